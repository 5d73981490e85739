# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_009_012
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 9-12, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0156, head_tilt: -0.132, l_shoulder_pitch: -0.0773, l_shoulder_roll: 0.1357, l_elbow: 0.3675, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1626, r_elbow: 0.2874, l_hip_yaw: -0.083,
    l_hip_roll: -0.0851, l_hip_pitch: 0.1856, l_knee: 0.6765, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0534, r_hip_yaw: -0.0863, r_hip_roll: -0.0125, r_hip_pitch: 0.2938, r_knee: 0.7614, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0192}
- beat: 0.125
  pose: {head_pan: 0.0157, head_tilt: -0.1322, l_shoulder_pitch: -0.0801, l_shoulder_roll: 0.1349, l_elbow: 0.3681, r_shoulder_pitch: -0.0373, r_shoulder_roll: -0.163, r_elbow: 0.2864, l_hip_yaw: -0.0842,
    l_hip_roll: -0.0854, l_hip_pitch: 0.186, l_knee: 0.6763, l_ankle_pitch: 0.4441, l_ankle_roll: 0.0536, r_hip_yaw: -0.0876, r_hip_roll: -0.0129, r_hip_pitch: 0.2939, r_knee: 0.7613, r_ankle_pitch: 0.4215,
    r_ankle_roll: -0.019}
- beat: 0.25
  pose: {head_pan: 0.0158, head_tilt: -0.1324, l_shoulder_pitch: -0.084, l_shoulder_roll: 0.1336, l_elbow: 0.3683, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.1636, r_elbow: 0.2844, l_hip_yaw: -0.0861,
    l_hip_roll: -0.0859, l_hip_pitch: 0.1868, l_knee: 0.6761, l_ankle_pitch: 0.4436, l_ankle_roll: 0.0538, r_hip_yaw: -0.0894, r_hip_roll: -0.0134, r_hip_pitch: 0.2941, r_knee: 0.7613, r_ankle_pitch: 0.4217,
    r_ankle_roll: -0.0188}
- beat: 0.375
  pose: {head_pan: 0.0161, head_tilt: -0.1325, l_shoulder_pitch: -0.0874, l_shoulder_roll: 0.1321, l_elbow: 0.3666, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.1646, r_elbow: 0.2813, l_hip_yaw: -0.0881,
    l_hip_roll: -0.0865, l_hip_pitch: 0.1877, l_knee: 0.6758, l_ankle_pitch: 0.4429, l_ankle_roll: 0.054, r_hip_yaw: -0.0914, r_hip_roll: -0.0141, r_hip_pitch: 0.2944, r_knee: 0.7613, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0185}
- beat: 0.5
  pose: {head_pan: 0.0167, head_tilt: -0.1324, l_shoulder_pitch: -0.0871, l_shoulder_roll: 0.1326, l_elbow: 0.3639, r_shoulder_pitch: -0.0344, r_shoulder_roll: -0.1662, r_elbow: 0.2823, l_hip_yaw: -0.0894,
    l_hip_roll: -0.0869, l_hip_pitch: 0.1884, l_knee: 0.6754, l_ankle_pitch: 0.4423, l_ankle_roll: 0.0542, r_hip_yaw: -0.0926, r_hip_roll: -0.0146, r_hip_pitch: 0.2949, r_knee: 0.7614, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0182}
- beat: 0.625
  pose: {head_pan: 0.0169, head_tilt: -0.1324, l_shoulder_pitch: -0.0848, l_shoulder_roll: 0.1348, l_elbow: 0.3641, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.1675, r_elbow: 0.287, l_hip_yaw: -0.0905,
    l_hip_roll: -0.0873, l_hip_pitch: 0.1892, l_knee: 0.6752, l_ankle_pitch: 0.4417, l_ankle_roll: 0.0542, r_hip_yaw: -0.0937, r_hip_roll: -0.0149, r_hip_pitch: 0.2954, r_knee: 0.7614, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0181}
- beat: 0.75
  pose: {head_pan: 0.0167, head_tilt: -0.1327, l_shoulder_pitch: -0.0824, l_shoulder_roll: 0.1361, l_elbow: 0.3638, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1679, r_elbow: 0.2899, l_hip_yaw: -0.0916,
    l_hip_roll: -0.0875, l_hip_pitch: 0.1898, l_knee: 0.6751, l_ankle_pitch: 0.4413, l_ankle_roll: 0.0543, r_hip_yaw: -0.0948, r_hip_roll: -0.0152, r_hip_pitch: 0.2956, r_knee: 0.7613, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.018}
- beat: 0.875
  pose: {head_pan: 0.0165, head_tilt: -0.1329, l_shoulder_pitch: -0.0808, l_shoulder_roll: 0.1365, l_elbow: 0.3634, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1677, r_elbow: 0.2913, l_hip_yaw: -0.0923,
    l_hip_roll: -0.0876, l_hip_pitch: 0.1902, l_knee: 0.675, l_ankle_pitch: 0.441, l_ankle_roll: 0.0543, r_hip_yaw: -0.0955, r_hip_roll: -0.0154, r_hip_pitch: 0.2958, r_knee: 0.7613, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.018}
- beat: 1
  pose: {head_pan: 0.0164, head_tilt: -0.133, l_shoulder_pitch: -0.0798, l_shoulder_roll: 0.1365, l_elbow: 0.3634, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1674, r_elbow: 0.2922, l_hip_yaw: -0.0927,
    l_hip_roll: -0.0877, l_hip_pitch: 0.1905, l_knee: 0.6748, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0543, r_hip_yaw: -0.0959, r_hip_roll: -0.0155, r_hip_pitch: 0.296, r_knee: 0.7613, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0179}
- beat: 1.125
  pose: {head_pan: 0.0163, head_tilt: -0.1331, l_shoulder_pitch: -0.0788, l_shoulder_roll: 0.1364, l_elbow: 0.3639, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1669, r_elbow: 0.2932, l_hip_yaw: -0.0931,
    l_hip_roll: -0.0879, l_hip_pitch: 0.1911, l_knee: 0.6746, l_ankle_pitch: 0.4403, l_ankle_roll: 0.0544, r_hip_yaw: -0.0963, r_hip_roll: -0.0157, r_hip_pitch: 0.2965, r_knee: 0.7613, r_ankle_pitch: 0.4217,
    r_ankle_roll: -0.0179}
- beat: 1.25
  pose: {head_pan: 0.0161, head_tilt: -0.1331, l_shoulder_pitch: -0.0768, l_shoulder_roll: 0.1362, l_elbow: 0.3655, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.1659, r_elbow: 0.295, l_hip_yaw: -0.0938,
    l_hip_roll: -0.0881, l_hip_pitch: 0.1922, l_knee: 0.6742, l_ankle_pitch: 0.4396, l_ankle_roll: 0.0544, r_hip_yaw: -0.0968, r_hip_roll: -0.016, r_hip_pitch: 0.2976, r_knee: 0.7612, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0178}
- beat: 1.375
  pose: {head_pan: 0.016, head_tilt: -0.1329, l_shoulder_pitch: -0.0733, l_shoulder_roll: 0.136, l_elbow: 0.3691, r_shoulder_pitch: -0.0432, r_shoulder_roll: -0.1637, r_elbow: 0.2978, l_hip_yaw: -0.0945,
    l_hip_roll: -0.0883, l_hip_pitch: 0.1944, l_knee: 0.6737, l_ankle_pitch: 0.4384, l_ankle_roll: 0.0544, r_hip_yaw: -0.0975, r_hip_roll: -0.0161, r_hip_pitch: 0.2996, r_knee: 0.7608, r_ankle_pitch: 0.4204,
    r_ankle_roll: -0.0178}
- beat: 1.5
  pose: {head_pan: 0.0156, head_tilt: -0.1326, l_shoulder_pitch: -0.07, l_shoulder_roll: 0.1371, l_elbow: 0.3732, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.1609, r_elbow: 0.2989, l_hip_yaw: -0.0938,
    l_hip_roll: -0.0871, l_hip_pitch: 0.1965, l_knee: 0.6738, l_ankle_pitch: 0.4378, l_ankle_roll: 0.0539, r_hip_yaw: -0.0966, r_hip_roll: -0.0149, r_hip_pitch: 0.3014, r_knee: 0.7596, r_ankle_pitch: 0.4188,
    r_ankle_roll: -0.0183}
- beat: 1.625
  pose: {head_pan: 0.0146, head_tilt: -0.1322, l_shoulder_pitch: -0.0692, l_shoulder_roll: 0.139, l_elbow: 0.3784, r_shoulder_pitch: -0.0386, r_shoulder_roll: -0.1597, r_elbow: 0.3019, l_hip_yaw: -0.0898,
    l_hip_roll: -0.0846, l_hip_pitch: 0.1973, l_knee: 0.6747, l_ankle_pitch: 0.4385, l_ankle_roll: 0.0531, r_hip_yaw: -0.0926, r_hip_roll: -0.0122, r_hip_pitch: 0.3025, r_knee: 0.7579, r_ankle_pitch: 0.4167,
    r_ankle_roll: -0.0193}
- beat: 1.75
  pose: {head_pan: 0.0134, head_tilt: -0.1323, l_shoulder_pitch: -0.0688, l_shoulder_roll: 0.1399, l_elbow: 0.3818, r_shoulder_pitch: -0.0375, r_shoulder_roll: -0.1609, r_elbow: 0.3082, l_hip_yaw: -0.0854,
    l_hip_roll: -0.0826, l_hip_pitch: 0.197, l_knee: 0.6756, l_ankle_pitch: 0.4397, l_ankle_roll: 0.0524, r_hip_yaw: -0.0882, r_hip_roll: -0.01, r_hip_pitch: 0.3028, r_knee: 0.7568, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0201}
- beat: 1.875
  pose: {head_pan: 0.0123, head_tilt: -0.1326, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.1398, l_elbow: 0.3818, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1623, r_elbow: 0.3126, l_hip_yaw: -0.0829,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1963, l_knee: 0.6763, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0521, r_hip_yaw: -0.0858, r_hip_roll: -0.0088, r_hip_pitch: 0.3024, r_knee: 0.7563, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0206}
- beat: 2
  pose: {head_pan: 0.0115, head_tilt: -0.1329, l_shoulder_pitch: -0.0668, l_shoulder_roll: 0.1395, l_elbow: 0.3808, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.1632, r_elbow: 0.3151, l_hip_yaw: -0.0817,
    l_hip_roll: -0.0807, l_hip_pitch: 0.1958, l_knee: 0.6768, l_ankle_pitch: 0.4412, l_ankle_roll: 0.0519, r_hip_yaw: -0.0846, r_hip_roll: -0.008, r_hip_pitch: 0.3019, r_knee: 0.756, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0208}
- beat: 2.125
  pose: {head_pan: 0.0106, head_tilt: -0.1336, l_shoulder_pitch: -0.0657, l_shoulder_roll: 0.1392, l_elbow: 0.3786, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1637, r_elbow: 0.317, l_hip_yaw: -0.0805,
    l_hip_roll: -0.08, l_hip_pitch: 0.195, l_knee: 0.6774, l_ankle_pitch: 0.442, l_ankle_roll: 0.0517, r_hip_yaw: -0.0835, r_hip_roll: -0.0073, r_hip_pitch: 0.3011, r_knee: 0.7558, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.021}
- beat: 2.25
  pose: {head_pan: 0.009, head_tilt: -0.1349, l_shoulder_pitch: -0.064, l_shoulder_roll: 0.1384, l_elbow: 0.3739, r_shoulder_pitch: -0.0421, r_shoulder_roll: -0.164, r_elbow: 0.32, l_hip_yaw: -0.0784, l_hip_roll: -0.0787,
    l_hip_pitch: 0.1933, l_knee: 0.6784, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0513, r_hip_yaw: -0.0814, r_hip_roll: -0.0059, r_hip_pitch: 0.2995, r_knee: 0.7554, r_ankle_pitch: 0.4144, r_ankle_roll: -0.0215}
- beat: 2.375
  pose: {head_pan: 0.0066, head_tilt: -0.1378, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.137, l_elbow: 0.3653, r_shoulder_pitch: -0.0454, r_shoulder_roll: -0.1626, r_elbow: 0.3246, l_hip_yaw: -0.0738,
    l_hip_roll: -0.0763, l_hip_pitch: 0.19, l_knee: 0.6803, l_ankle_pitch: 0.4464, l_ankle_roll: 0.0506, r_hip_yaw: -0.077, r_hip_roll: -0.0033, r_hip_pitch: 0.2966, r_knee: 0.7548, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0224}
- beat: 2.5
  pose: {head_pan: 0.0043, head_tilt: -0.1418, l_shoulder_pitch: -0.0635, l_shoulder_roll: 0.1363, l_elbow: 0.3574, r_shoulder_pitch: -0.0492, r_shoulder_roll: -0.161, r_elbow: 0.3342, l_hip_yaw: -0.0666,
    l_hip_roll: -0.0729, l_hip_pitch: 0.1862, l_knee: 0.6824, l_ankle_pitch: 0.4501, l_ankle_roll: 0.0495, r_hip_yaw: -0.07, r_hip_roll: 0.0002, r_hip_pitch: 0.2939, r_knee: 0.7539, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0237}
- beat: 2.625
  pose: {head_pan: 0.0026, head_tilt: -0.1458, l_shoulder_pitch: -0.0622, l_shoulder_roll: 0.1402, l_elbow: 0.3522, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.1612, r_elbow: 0.3449, l_hip_yaw: -0.0585,
    l_hip_roll: -0.0689, l_hip_pitch: 0.1831, l_knee: 0.6848, l_ankle_pitch: 0.4536, l_ankle_roll: 0.0481, r_hip_yaw: -0.0621, r_hip_roll: 0.0046, r_hip_pitch: 0.2919, r_knee: 0.7525, r_ankle_pitch: 0.4127,
    r_ankle_roll: -0.0254}
- beat: 2.75
  pose: {head_pan: 0.0014, head_tilt: -0.1478, l_shoulder_pitch: -0.062, l_shoulder_roll: 0.1446, l_elbow: 0.3475, r_shoulder_pitch: -0.0496, r_shoulder_roll: -0.1586, r_elbow: 0.3466, l_hip_yaw: -0.0487,
    l_hip_roll: -0.0641, l_hip_pitch: 0.1813, l_knee: 0.6869, l_ankle_pitch: 0.4568, l_ankle_roll: 0.0464, r_hip_yaw: -0.0523, r_hip_roll: 0.0095, r_hip_pitch: 0.2917, r_knee: 0.7505, r_ankle_pitch: 0.4101,
    r_ankle_roll: -0.0273}
- beat: 2.875
  pose: {head_pan: 0.0006, head_tilt: -0.1475, l_shoulder_pitch: -0.0625, l_shoulder_roll: 0.1464, l_elbow: 0.3442, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1556, r_elbow: 0.3436, l_hip_yaw: -0.0413,
    l_hip_roll: -0.0606, l_hip_pitch: 0.181, l_knee: 0.6881, l_ankle_pitch: 0.4587, l_ankle_roll: 0.0452, r_hip_yaw: -0.0449, r_hip_roll: 0.0132, r_hip_pitch: 0.2926, r_knee: 0.7487, r_ankle_pitch: 0.4077,
    r_ankle_roll: -0.0287}
- beat: 3
  pose: {head_pan: 0.0002, head_tilt: -0.1468, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.147, l_elbow: 0.3422, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.1536, r_elbow: 0.3409, l_hip_yaw: -0.0368,
    l_hip_roll: -0.0585, l_hip_pitch: 0.1811, l_knee: 0.6888, l_ankle_pitch: 0.4597, l_ankle_roll: 0.0444, r_hip_yaw: -0.0403, r_hip_roll: 0.0154, r_hip_pitch: 0.2935, r_knee: 0.7476, r_ankle_pitch: 0.4061,
    r_ankle_roll: -0.0295}
- beat: 3.125
  pose: {head_pan: -0.0002, head_tilt: -0.1456, l_shoulder_pitch: -0.0632, l_shoulder_roll: 0.1471, l_elbow: 0.3402, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.1518, r_elbow: 0.3382, l_hip_yaw: -0.0324,
    l_hip_roll: -0.0565, l_hip_pitch: 0.1816, l_knee: 0.6894, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0437, r_hip_yaw: -0.0359, r_hip_roll: 0.0175, r_hip_pitch: 0.2947, r_knee: 0.7464, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0303}
- beat: 3.25
  pose: {head_pan: -0.0008, head_tilt: -0.1436, l_shoulder_pitch: -0.0636, l_shoulder_roll: 0.1469, l_elbow: 0.3367, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1492, r_elbow: 0.3345, l_hip_yaw: -0.0253,
    l_hip_roll: -0.0533, l_hip_pitch: 0.1824, l_knee: 0.6903, l_ankle_pitch: 0.4617, l_ankle_roll: 0.0426, r_hip_yaw: -0.0288, r_hip_roll: 0.0208, r_hip_pitch: 0.2967, r_knee: 0.7444, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0315}
- beat: 3.375
  pose: {head_pan: -0.0017, head_tilt: -0.1418, l_shoulder_pitch: -0.0635, l_shoulder_roll: 0.1452, l_elbow: 0.3311, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.1466, r_elbow: 0.3317, l_hip_yaw: -0.0159,
    l_hip_roll: -0.049, l_hip_pitch: 0.1831, l_knee: 0.6918, l_ankle_pitch: 0.4636, l_ankle_roll: 0.0411, r_hip_yaw: -0.0193, r_hip_roll: 0.0252, r_hip_pitch: 0.2989, r_knee: 0.7418, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0331}
- beat: 3.5
  pose: {head_pan: -0.0035, head_tilt: -0.1436, l_shoulder_pitch: -0.0603, l_shoulder_roll: 0.1415, l_elbow: 0.3234, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.1458, r_elbow: 0.3307, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0448, l_hip_pitch: 0.1827, l_knee: 0.694, l_ankle_pitch: 0.466, l_ankle_roll: 0.0398, r_hip_yaw: -0.0135, r_hip_roll: 0.0295, r_hip_pitch: 0.2984, r_knee: 0.7394, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0345}
- beat: 3.625
  pose: {head_pan: -0.0057, head_tilt: -0.1464, l_shoulder_pitch: -0.054, l_shoulder_roll: 0.1376, l_elbow: 0.3169, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.1475, r_elbow: 0.3305, l_hip_yaw: -0.0095,
    l_hip_roll: -0.0418, l_hip_pitch: 0.1824, l_knee: 0.6963, l_ankle_pitch: 0.4676, l_ankle_roll: 0.039, r_hip_yaw: -0.013, r_hip_roll: 0.0325, r_hip_pitch: 0.2963, r_knee: 0.7375, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0353}
- beat: 3.75
  pose: {head_pan: -0.0067, head_tilt: -0.1481, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.1357, l_elbow: 0.312, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1498, r_elbow: 0.3345, l_hip_yaw: -0.0086,
    l_hip_roll: -0.0396, l_hip_pitch: 0.1823, l_knee: 0.6978, l_ankle_pitch: 0.4688, l_ankle_roll: 0.0384, r_hip_yaw: -0.012, r_hip_roll: 0.0347, r_hip_pitch: 0.2952, r_knee: 0.7362, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0359}
- beat: 3.875
  pose: {head_pan: -0.007, head_tilt: -0.1491, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1348, l_elbow: 0.3075, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1511, r_elbow: 0.3393, l_hip_yaw: -0.0076,
    l_hip_roll: -0.0381, l_hip_pitch: 0.1821, l_knee: 0.6988, l_ankle_pitch: 0.4696, l_ankle_roll: 0.038, r_hip_yaw: -0.0111, r_hip_roll: 0.0361, r_hip_pitch: 0.2945, r_knee: 0.7353, r_ankle_pitch: 0.3937,
    r_ankle_roll: -0.0364}
- beat: 4
  pose: {head_pan: -0.0071, head_tilt: -0.1497, l_shoulder_pitch: -0.0472, l_shoulder_roll: 0.1343, l_elbow: 0.3041, r_shoulder_pitch: -0.0412, r_shoulder_roll: -0.1517, r_elbow: 0.3426, l_hip_yaw: -0.007,
    l_hip_roll: -0.0372, l_hip_pitch: 0.182, l_knee: 0.6994, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0377, r_hip_yaw: -0.0105, r_hip_roll: 0.037, r_hip_pitch: 0.2941, r_knee: 0.7347, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0366}
- beat: 4.125
  pose: {head_pan: -0.0071, head_tilt: -0.1504, l_shoulder_pitch: -0.0461, l_shoulder_roll: 0.1338, l_elbow: 0.3003, r_shoulder_pitch: -0.0429, r_shoulder_roll: -0.152, r_elbow: 0.3456, l_hip_yaw: -0.0067,
    l_hip_roll: -0.0364, l_hip_pitch: 0.1819, l_knee: 0.7, l_ankle_pitch: 0.4706, l_ankle_roll: 0.0374, r_hip_yaw: -0.0102, r_hip_roll: 0.0379, r_hip_pitch: 0.2935, r_knee: 0.7342, r_ankle_pitch: 0.3933,
    r_ankle_roll: -0.0369}
- beat: 4.25
  pose: {head_pan: -0.0071, head_tilt: -0.1517, l_shoulder_pitch: -0.0445, l_shoulder_roll: 0.133, l_elbow: 0.2937, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1523, r_elbow: 0.3499, l_hip_yaw: -0.0064,
    l_hip_roll: -0.035, l_hip_pitch: 0.1818, l_knee: 0.7009, l_ankle_pitch: 0.4714, l_ankle_roll: 0.037, r_hip_yaw: -0.01, r_hip_roll: 0.0393, r_hip_pitch: 0.2926, r_knee: 0.7334, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0373}
- beat: 4.375
  pose: {head_pan: -0.007, head_tilt: -0.1534, l_shoulder_pitch: -0.0423, l_shoulder_roll: 0.1316, l_elbow: 0.2838, r_shoulder_pitch: -0.0497, r_shoulder_roll: -0.1528, r_elbow: 0.3532, l_hip_yaw: -0.007,
    l_hip_roll: -0.0333, l_hip_pitch: 0.182, l_knee: 0.7022, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0365, r_hip_yaw: -0.0105, r_hip_roll: 0.041, r_hip_pitch: 0.2915, r_knee: 0.7322, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0378}
- beat: 4.5
  pose: {head_pan: -0.0067, head_tilt: -0.1545, l_shoulder_pitch: -0.0408, l_shoulder_roll: 0.1299, l_elbow: 0.2752, r_shoulder_pitch: -0.0514, r_shoulder_roll: -0.1553, r_elbow: 0.3544, l_hip_yaw: -0.0094,
    l_hip_roll: -0.0321, l_hip_pitch: 0.1835, l_knee: 0.7032, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0362, r_hip_yaw: -0.0129, r_hip_roll: 0.0422, r_hip_pitch: 0.291, r_knee: 0.7307, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0381}
- beat: 4.625
  pose: {head_pan: -0.0063, head_tilt: -0.154, l_shoulder_pitch: -0.0404, l_shoulder_roll: 0.1295, l_elbow: 0.2705, r_shoulder_pitch: -0.0507, r_shoulder_roll: -0.1568, r_elbow: 0.3545, l_hip_yaw: -0.0107,
    l_hip_roll: -0.0313, l_hip_pitch: 0.1857, l_knee: 0.7036, l_ankle_pitch: 0.4716, l_ankle_roll: 0.0361, r_hip_yaw: -0.0141, r_hip_roll: 0.0429, r_hip_pitch: 0.2919, r_knee: 0.7295, r_ankle_pitch: 0.3913,
    r_ankle_roll: -0.0382}
- beat: 4.75
  pose: {head_pan: -0.006, head_tilt: -0.1526, l_shoulder_pitch: -0.0397, l_shoulder_roll: 0.1294, l_elbow: 0.2669, r_shoulder_pitch: -0.0488, r_shoulder_roll: -0.1561, r_elbow: 0.3528, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0305, l_hip_pitch: 0.1878, l_knee: 0.7039, l_ankle_pitch: 0.4711, l_ankle_roll: 0.0358, r_hip_yaw: -0.014, r_hip_roll: 0.0438, r_hip_pitch: 0.2933, r_knee: 0.7283, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.0385}
- beat: 4.875
  pose: {head_pan: -0.006, head_tilt: -0.1518, l_shoulder_pitch: -0.0389, l_shoulder_roll: 0.1294, l_elbow: 0.2648, r_shoulder_pitch: -0.0477, r_shoulder_roll: -0.1552, r_elbow: 0.351, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0299, l_hip_pitch: 0.1891, l_knee: 0.7041, l_ankle_pitch: 0.4708, l_ankle_roll: 0.0355, r_hip_yaw: -0.0138, r_hip_roll: 0.0443, r_hip_pitch: 0.2941, r_knee: 0.7275, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0387}
- beat: 5
  pose: {head_pan: -0.0059, head_tilt: -0.1514, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.1295, l_elbow: 0.2638, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1545, r_elbow: 0.3497, l_hip_yaw: -0.0105,
    l_hip_roll: -0.0296, l_hip_pitch: 0.1897, l_knee: 0.7042, l_ankle_pitch: 0.4707, l_ankle_roll: 0.0354, r_hip_yaw: -0.0138, r_hip_roll: 0.0446, r_hip_pitch: 0.2946, r_knee: 0.7271, r_ankle_pitch: 0.3888,
    r_ankle_roll: -0.0389}
- beat: 5.125
  pose: {head_pan: -0.0058, head_tilt: -0.1512, l_shoulder_pitch: -0.0383, l_shoulder_roll: 0.1299, l_elbow: 0.2633, r_shoulder_pitch: -0.0466, r_shoulder_roll: -0.1535, r_elbow: 0.3479, l_hip_yaw: -0.0104,
    l_hip_roll: -0.0293, l_hip_pitch: 0.1902, l_knee: 0.7042, l_ankle_pitch: 0.4706, l_ankle_roll: 0.0353, r_hip_yaw: -0.0136, r_hip_roll: 0.0449, r_hip_pitch: 0.2949, r_knee: 0.7268, r_ankle_pitch: 0.3885,
    r_ankle_roll: -0.039}
- beat: 5.25
  pose: {head_pan: -0.0054, head_tilt: -0.1509, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.1308, l_elbow: 0.2628, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.1518, r_elbow: 0.3447, l_hip_yaw: -0.0099,
    l_hip_roll: -0.029, l_hip_pitch: 0.1908, l_knee: 0.7042, l_ankle_pitch: 0.4704, l_ankle_roll: 0.0352, r_hip_yaw: -0.0131, r_hip_roll: 0.0452, r_hip_pitch: 0.2956, r_knee: 0.7265, r_ankle_pitch: 0.388,
    r_ankle_roll: -0.0391}
- beat: 5.375
  pose: {head_pan: -0.0046, head_tilt: -0.1502, l_shoulder_pitch: -0.0393, l_shoulder_roll: 0.1327, l_elbow: 0.2626, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.1494, r_elbow: 0.3405, l_hip_yaw: -0.0086,
    l_hip_roll: -0.0287, l_hip_pitch: 0.1916, l_knee: 0.704, l_ankle_pitch: 0.4702, l_ankle_roll: 0.0349, r_hip_yaw: -0.0118, r_hip_roll: 0.0455, r_hip_pitch: 0.2968, r_knee: 0.7261, r_ankle_pitch: 0.3872,
    r_ankle_roll: -0.0393}
- beat: 5.5
  pose: {head_pan: -0.0035, head_tilt: -0.1497, l_shoulder_pitch: -0.0393, l_shoulder_roll: 0.1349, l_elbow: 0.2604, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1482, r_elbow: 0.34, l_hip_yaw: -0.007,
    l_hip_roll: -0.0282, l_hip_pitch: 0.1926, l_knee: 0.7038, l_ankle_pitch: 0.47, l_ankle_roll: 0.0347, r_hip_yaw: -0.0101, r_hip_roll: 0.046, r_hip_pitch: 0.2981, r_knee: 0.7257, r_ankle_pitch: 0.3862,
    r_ankle_roll: -0.0396}
- beat: 5.625
  pose: {head_pan: -0.0031, head_tilt: -0.1502, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.1363, l_elbow: 0.254, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1465, r_elbow: 0.3402, l_hip_yaw: -0.0057,
    l_hip_roll: -0.0274, l_hip_pitch: 0.1936, l_knee: 0.7041, l_ankle_pitch: 0.47, l_ankle_roll: 0.0343, r_hip_yaw: -0.0087, r_hip_roll: 0.0468, r_hip_pitch: 0.2992, r_knee: 0.7249, r_ankle_pitch: 0.3852,
    r_ankle_roll: -0.0399}
- beat: 5.75
  pose: {head_pan: -0.0031, head_tilt: -0.1504, l_shoulder_pitch: -0.0342, l_shoulder_roll: 0.1363, l_elbow: 0.2484, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.1454, r_elbow: 0.34, l_hip_yaw: -0.004,
    l_hip_roll: -0.0263, l_hip_pitch: 0.1948, l_knee: 0.7044, l_ankle_pitch: 0.47, l_ankle_roll: 0.0339, r_hip_yaw: -0.0069, r_hip_roll: 0.0479, r_hip_pitch: 0.3004, r_knee: 0.7239, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.0403}
- beat: 5.875
  pose: {head_pan: -0.003, head_tilt: -0.1504, l_shoulder_pitch: -0.0341, l_shoulder_roll: 0.1357, l_elbow: 0.2453, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.1453, r_elbow: 0.3402, l_hip_yaw: -0.0025,
    l_hip_roll: -0.0257, l_hip_pitch: 0.1955, l_knee: 0.7045, l_ankle_pitch: 0.47, l_ankle_roll: 0.0338, r_hip_yaw: -0.0054, r_hip_roll: 0.0485, r_hip_pitch: 0.3013, r_knee: 0.7234, r_ankle_pitch: 0.383,
    r_ankle_roll: -0.0405}
- beat: 6
  pose: {head_pan: -0.0029, head_tilt: -0.1504, l_shoulder_pitch: -0.0346, l_shoulder_roll: 0.1352, l_elbow: 0.2435, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.1454, r_elbow: 0.3403, l_hip_yaw: -0.0015,
    l_hip_roll: -0.0254, l_hip_pitch: 0.1958, l_knee: 0.7045, l_ankle_pitch: 0.47, l_ankle_roll: 0.0337, r_hip_yaw: -0.0044, r_hip_roll: 0.0488, r_hip_pitch: 0.3018, r_knee: 0.7231, r_ankle_pitch: 0.3825,
    r_ankle_roll: -0.0406}
- beat: 6.125
  pose: {head_pan: -0.0027, head_tilt: -0.1504, l_shoulder_pitch: -0.0354, l_shoulder_roll: 0.1345, l_elbow: 0.2416, r_shoulder_pitch: -0.035, r_shoulder_roll: -0.1457, r_elbow: 0.3402, l_hip_yaw: -0.0005,
    l_hip_roll: -0.0252, l_hip_pitch: 0.1959, l_knee: 0.7045, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0336, r_hip_yaw: -0.0033, r_hip_roll: 0.049, r_hip_pitch: 0.3022, r_knee: 0.7229, r_ankle_pitch: 0.3822,
    r_ankle_roll: -0.0406}
- beat: 6.25
  pose: {head_pan: -0.0025, head_tilt: -0.1506, l_shoulder_pitch: -0.0371, l_shoulder_roll: 0.1332, l_elbow: 0.2386, r_shoulder_pitch: -0.0343, r_shoulder_roll: -0.1462, r_elbow: 0.3396, l_hip_yaw: 0.0013,
    l_hip_roll: -0.0249, l_hip_pitch: 0.196, l_knee: 0.7045, l_ankle_pitch: 0.4703, l_ankle_roll: 0.0335, r_hip_yaw: -0.0016, r_hip_roll: 0.0493, r_hip_pitch: 0.3029, r_knee: 0.7227, r_ankle_pitch: 0.3817,
    r_ankle_roll: -0.0407}
- beat: 6.375
  pose: {head_pan: -0.0023, head_tilt: -0.1513, l_shoulder_pitch: -0.0406, l_shoulder_roll: 0.1313, l_elbow: 0.2363, r_shoulder_pitch: -0.0342, r_shoulder_roll: -0.1467, r_elbow: 0.3383, l_hip_yaw: 0.0038,
    l_hip_roll: -0.0243, l_hip_pitch: 0.1958, l_knee: 0.7046, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0334, r_hip_yaw: 0.001, r_hip_roll: 0.0499, r_hip_pitch: 0.3034, r_knee: 0.7224, r_ankle_pitch: 0.3811,
    r_ankle_roll: -0.0409}
- beat: 6.5
  pose: {head_pan: -0.0021, head_tilt: -0.1527, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.1296, l_elbow: 0.2449, r_shoulder_pitch: -0.0351, r_shoulder_roll: -0.1475, r_elbow: 0.3382, l_hip_yaw: 0.0069,
    l_hip_roll: -0.0231, l_hip_pitch: 0.1956, l_knee: 0.705, l_ankle_pitch: 0.4717, l_ankle_roll: 0.033, r_hip_yaw: 0.0041, r_hip_roll: 0.0511, r_hip_pitch: 0.3038, r_knee: 0.7218, r_ankle_pitch: 0.3803,
    r_ankle_roll: -0.0412}
- beat: 6.625
  pose: {head_pan: -0.0014, head_tilt: -0.1541, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.1293, l_elbow: 0.2551, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.1493, r_elbow: 0.3371, l_hip_yaw: 0.0108,
    l_hip_roll: -0.0222, l_hip_pitch: 0.1948, l_knee: 0.7053, l_ankle_pitch: 0.4726, l_ankle_roll: 0.0327, r_hip_yaw: 0.008, r_hip_roll: 0.052, r_hip_pitch: 0.3042, r_knee: 0.7216, r_ankle_pitch: 0.3795,
    r_ankle_roll: -0.0415}
- beat: 6.75
  pose: {head_pan: -0.0012, head_tilt: -0.1546, l_shoulder_pitch: -0.0418, l_shoulder_roll: 0.1298, l_elbow: 0.252, r_shoulder_pitch: -0.0309, r_shoulder_roll: -0.1505, r_elbow: 0.3314, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0218, l_hip_pitch: 0.1943, l_knee: 0.7053, l_ankle_pitch: 0.473, l_ankle_roll: 0.0326, r_hip_yaw: 0.0109, r_hip_roll: 0.0524, r_hip_pitch: 0.3047, r_knee: 0.7217, r_ankle_pitch: 0.3788,
    r_ankle_roll: -0.0416}
- beat: 6.875
  pose: {head_pan: -0.0013, head_tilt: -0.1544, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.13, l_elbow: 0.2456, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1505, r_elbow: 0.3261, l_hip_yaw: 0.015,
    l_hip_roll: -0.0216, l_hip_pitch: 0.1945, l_knee: 0.7053, l_ankle_pitch: 0.473, l_ankle_roll: 0.0325, r_hip_yaw: 0.0121, r_hip_roll: 0.0526, r_hip_pitch: 0.3053, r_knee: 0.7215, r_ankle_pitch: 0.3783,
    r_ankle_roll: -0.0417}
- beat: 7
  pose: {head_pan: -0.0015, head_tilt: -0.1542, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.13, l_elbow: 0.241, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.1502, r_elbow: 0.3227, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0215, l_hip_pitch: 0.1948, l_knee: 0.7053, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0324, r_hip_yaw: 0.0127, r_hip_roll: 0.0527, r_hip_pitch: 0.3057, r_knee: 0.7214, r_ankle_pitch: 0.3779,
    r_ankle_roll: -0.0418}
- beat: 7.125
  pose: {head_pan: -0.0016, head_tilt: -0.1537, l_shoulder_pitch: -0.0292, l_shoulder_roll: 0.1299, l_elbow: 0.2363, r_shoulder_pitch: -0.0256, r_shoulder_roll: -0.1496, r_elbow: 0.3197, l_hip_yaw: 0.0161,
    l_hip_roll: -0.0213, l_hip_pitch: 0.1952, l_knee: 0.7053, l_ankle_pitch: 0.4728, l_ankle_roll: 0.0324, r_hip_yaw: 0.0133, r_hip_roll: 0.0528, r_hip_pitch: 0.3063, r_knee: 0.7212, r_ankle_pitch: 0.3775,
    r_ankle_roll: -0.0418}
- beat: 7.25
  pose: {head_pan: -0.0019, head_tilt: -0.1529, l_shoulder_pitch: -0.0223, l_shoulder_roll: 0.1299, l_elbow: 0.2287, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.1483, r_elbow: 0.3155, l_hip_yaw: 0.0172,
    l_hip_roll: -0.0211, l_hip_pitch: 0.196, l_knee: 0.7053, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0323, r_hip_yaw: 0.0145, r_hip_roll: 0.053, r_hip_pitch: 0.3073, r_knee: 0.7208, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0419}
- beat: 7.375
  pose: {head_pan: -0.0023, head_tilt: -0.1519, l_shoulder_pitch: -0.0122, l_shoulder_roll: 0.1304, l_elbow: 0.2192, r_shoulder_pitch: -0.0208, r_shoulder_roll: -0.1454, r_elbow: 0.3115, l_hip_yaw: 0.0195,
    l_hip_roll: -0.0207, l_hip_pitch: 0.1968, l_knee: 0.7052, l_ankle_pitch: 0.4723, l_ankle_roll: 0.032, r_hip_yaw: 0.0168, r_hip_roll: 0.0534, r_hip_pitch: 0.3088, r_knee: 0.7204, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0421}
- beat: 7.5
  pose: {head_pan: -0.0023, head_tilt: -0.1528, l_shoulder_pitch: -0.0042, l_shoulder_roll: 0.1335, l_elbow: 0.2168, r_shoulder_pitch: -0.0184, r_shoulder_roll: -0.141, r_elbow: 0.3083, l_hip_yaw: 0.0223,
    l_hip_roll: -0.0202, l_hip_pitch: 0.1966, l_knee: 0.7051, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0317, r_hip_yaw: 0.0196, r_hip_roll: 0.0539, r_hip_pitch: 0.3096, r_knee: 0.7204, r_ankle_pitch: 0.3747,
    r_ankle_roll: -0.0425}
- beat: 7.625
  pose: {head_pan: -0.0023, head_tilt: -0.1535, l_shoulder_pitch: -0.0002, l_shoulder_roll: 0.1384, l_elbow: 0.2235, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.1376, r_elbow: 0.3051, l_hip_yaw: 0.0241,
    l_hip_roll: -0.0201, l_hip_pitch: 0.1962, l_knee: 0.7049, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0314, r_hip_yaw: 0.0214, r_hip_roll: 0.0539, r_hip_pitch: 0.3101, r_knee: 0.7207, r_ankle_pitch: 0.3743,
    r_ankle_roll: -0.0427}
- beat: 7.75
  pose: {head_pan: -0.0025, head_tilt: -0.1526, l_shoulder_pitch: 0.0022, l_shoulder_roll: 0.1439, l_elbow: 0.2316, r_shoulder_pitch: -0.0143, r_shoulder_roll: -0.1382, r_elbow: 0.3044, l_hip_yaw: 0.0253,
    l_hip_roll: -0.02, l_hip_pitch: 0.1966, l_knee: 0.7048, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0313, r_hip_yaw: 0.0226, r_hip_roll: 0.0541, r_hip_pitch: 0.311, r_knee: 0.7206, r_ankle_pitch: 0.3736,
    r_ankle_roll: -0.0428}
- beat: 7.875
  pose: {head_pan: -0.0028, head_tilt: -0.1517, l_shoulder_pitch: 0.0036, l_shoulder_roll: 0.1479, l_elbow: 0.237, r_shoulder_pitch: -0.0117, r_shoulder_roll: -0.1396, r_elbow: 0.3043, l_hip_yaw: 0.026,
    l_hip_roll: -0.0198, l_hip_pitch: 0.1973, l_knee: 0.7048, l_ankle_pitch: 0.472, l_ankle_roll: 0.0312, r_hip_yaw: 0.0234, r_hip_roll: 0.0542, r_hip_pitch: 0.3118, r_knee: 0.7203, r_ankle_pitch: 0.373,
    r_ankle_roll: -0.0429}
- beat: 8
  pose: {head_pan: -0.003, head_tilt: -0.151, l_shoulder_pitch: 0.0044, l_shoulder_roll: 0.1501, l_elbow: 0.24, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.1406, r_elbow: 0.3041, l_hip_yaw: 0.0264, l_hip_roll: -0.0197,
    l_hip_pitch: 0.1978, l_knee: 0.7048, l_ankle_pitch: 0.4718, l_ankle_roll: 0.0311, r_hip_yaw: 0.0238, r_hip_roll: 0.0543, r_hip_pitch: 0.3124, r_knee: 0.7201, r_ankle_pitch: 0.3725, r_ankle_roll: -0.043}
- beat: 8.125
  pose: {head_pan: -0.0032, head_tilt: -0.1504, l_shoulder_pitch: 0.005, l_shoulder_roll: 0.1519, l_elbow: 0.2424, r_shoulder_pitch: -0.0088, r_shoulder_roll: -0.1412, r_elbow: 0.3035, l_hip_yaw: 0.0267,
    l_hip_roll: -0.0198, l_hip_pitch: 0.1985, l_knee: 0.7046, l_ankle_pitch: 0.4715, l_ankle_roll: 0.0311, r_hip_yaw: 0.0241, r_hip_roll: 0.0543, r_hip_pitch: 0.3131, r_knee: 0.7199, r_ankle_pitch: 0.3721,
    r_ankle_roll: -0.043}
- beat: 8.25
  pose: {head_pan: -0.0037, head_tilt: -0.1493, l_shoulder_pitch: 0.0056, l_shoulder_roll: 0.1543, l_elbow: 0.2453, r_shoulder_pitch: -0.0072, r_shoulder_roll: -0.142, r_elbow: 0.3024, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0201, l_hip_pitch: 0.1995, l_knee: 0.7042, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0311, r_hip_yaw: 0.0244, r_hip_roll: 0.054, r_hip_pitch: 0.3143, r_knee: 0.7197, r_ankle_pitch: 0.3715,
    r_ankle_roll: -0.0429}
- beat: 8.375
  pose: {head_pan: -0.0042, head_tilt: -0.1482, l_shoulder_pitch: 0.0056, l_shoulder_roll: 0.156, l_elbow: 0.2477, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.143, r_elbow: 0.3003, l_hip_yaw: 0.0264,
    l_hip_roll: -0.0213, l_hip_pitch: 0.2007, l_knee: 0.7033, l_ankle_pitch: 0.4697, l_ankle_roll: 0.0315, r_hip_yaw: 0.0239, r_hip_roll: 0.0528, r_hip_pitch: 0.3159, r_knee: 0.72, r_ankle_pitch: 0.3713,
    r_ankle_roll: -0.0426}
- beat: 8.5
  pose: {head_pan: -0.0042, head_tilt: -0.1481, l_shoulder_pitch: 0.0036, l_shoulder_roll: 0.1573, l_elbow: 0.2502, r_shoulder_pitch: -0.0041, r_shoulder_roll: -0.1466, r_elbow: 0.2956, l_hip_yaw: 0.0244,
    l_hip_roll: -0.0238, l_hip_pitch: 0.2008, l_knee: 0.7017, l_ankle_pitch: 0.4684, l_ankle_roll: 0.0324, r_hip_yaw: 0.0219, r_hip_roll: 0.0503, r_hip_pitch: 0.3167, r_knee: 0.7215, r_ankle_pitch: 0.3722,
    r_ankle_roll: -0.0417}
- beat: 8.625
  pose: {head_pan: -0.0035, head_tilt: -0.1472, l_shoulder_pitch: 0.0021, l_shoulder_roll: 0.1593, l_elbow: 0.2584, r_shoulder_pitch: 0.0007, r_shoulder_roll: -0.154, r_elbow: 0.292, l_hip_yaw: 0.0216,
    l_hip_roll: -0.0279, l_hip_pitch: 0.2004, l_knee: 0.6993, l_ankle_pitch: 0.4664, l_ankle_roll: 0.0339, r_hip_yaw: 0.0192, r_hip_roll: 0.0462, r_hip_pitch: 0.3178, r_knee: 0.7241, r_ankle_pitch: 0.3739,
    r_ankle_roll: -0.0403}
- beat: 8.75
  pose: {head_pan: -0.0027, head_tilt: -0.1464, l_shoulder_pitch: -0.0007, l_shoulder_roll: 0.1625, l_elbow: 0.2708, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.1598, r_elbow: 0.2934, l_hip_yaw: 0.0203,
    l_hip_roll: -0.0316, l_hip_pitch: 0.1997, l_knee: 0.697, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0351, r_hip_yaw: 0.0179, r_hip_roll: 0.0425, r_hip_pitch: 0.3189, r_knee: 0.7265, r_ankle_pitch: 0.3752,
    r_ankle_roll: -0.039}
- beat: 8.875
  pose: {head_pan: -0.0021, head_tilt: -0.1465, l_shoulder_pitch: -0.0043, l_shoulder_roll: 0.1654, l_elbow: 0.2788, r_shoulder_pitch: 0.0032, r_shoulder_roll: -0.1621, r_elbow: 0.2954, l_hip_yaw: 0.0207,
    l_hip_roll: -0.0334, l_hip_pitch: 0.199, l_knee: 0.6957, l_ankle_pitch: 0.4643, l_ankle_roll: 0.0357, r_hip_yaw: 0.0183, r_hip_roll: 0.0408, r_hip_pitch: 0.3196, r_knee: 0.728, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0385}
- beat: 9
  pose: {head_pan: -0.0018, head_tilt: -0.1468, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1671, l_elbow: 0.2827, r_shoulder_pitch: 0.0031, r_shoulder_roll: -0.1629, r_elbow: 0.2967, l_hip_yaw: 0.0213,
    l_hip_roll: -0.0342, l_hip_pitch: 0.1983, l_knee: 0.6951, l_ankle_pitch: 0.4642, l_ankle_roll: 0.0359, r_hip_yaw: 0.0189, r_hip_roll: 0.0399, r_hip_pitch: 0.3198, r_knee: 0.7288, r_ankle_pitch: 0.3763,
    r_ankle_roll: -0.0382}
- beat: 9.125
  pose: {head_pan: -0.0014, head_tilt: -0.1477, l_shoulder_pitch: -0.0099, l_shoulder_roll: 0.1681, l_elbow: 0.2846, r_shoulder_pitch: 0.0026, r_shoulder_roll: -0.1632, r_elbow: 0.2973, l_hip_yaw: 0.0222,
    l_hip_roll: -0.035, l_hip_pitch: 0.1973, l_knee: 0.6946, l_ankle_pitch: 0.4643, l_ankle_roll: 0.0361, r_hip_yaw: 0.0198, r_hip_roll: 0.0391, r_hip_pitch: 0.3198, r_knee: 0.7296, r_ankle_pitch: 0.3768,
    r_ankle_roll: -0.038}
- beat: 9.25
  pose: {head_pan: -0.0005, head_tilt: -0.1496, l_shoulder_pitch: -0.0145, l_shoulder_roll: 0.1687, l_elbow: 0.285, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.163, r_elbow: 0.2975, l_hip_yaw: 0.0236,
    l_hip_roll: -0.0363, l_hip_pitch: 0.1952, l_knee: 0.6936, l_ankle_pitch: 0.4646, l_ankle_roll: 0.0365, r_hip_yaw: 0.0211, r_hip_roll: 0.0378, r_hip_pitch: 0.3194, r_knee: 0.7313, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.0376}
- beat: 9.375
  pose: {head_pan: 0.0015, head_tilt: -0.1538, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.1658, l_elbow: 0.2795, r_shoulder_pitch: -0.0021, r_shoulder_roll: -0.1615, r_elbow: 0.2961, l_hip_yaw: 0.0248,
    l_hip_roll: -0.0387, l_hip_pitch: 0.1909, l_knee: 0.6923, l_ankle_pitch: 0.4654, l_ankle_roll: 0.0373, r_hip_yaw: 0.0221, r_hip_roll: 0.0354, r_hip_pitch: 0.3177, r_knee: 0.7343, r_ankle_pitch: 0.3807,
    r_ankle_roll: -0.0369}
- beat: 9.5
  pose: {head_pan: 0.0034, head_tilt: -0.1581, l_shoulder_pitch: -0.0234, l_shoulder_roll: 0.1588, l_elbow: 0.2705, r_shoulder_pitch: -0.0071, r_shoulder_roll: -0.1598, r_elbow: 0.2971, l_hip_yaw: 0.0237,
    l_hip_roll: -0.0415, l_hip_pitch: 0.1871, l_knee: 0.6909, l_ankle_pitch: 0.4658, l_ankle_roll: 0.0383, r_hip_yaw: 0.0209, r_hip_roll: 0.0326, r_hip_pitch: 0.3156, r_knee: 0.7373, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0359}
- beat: 9.625
  pose: {head_pan: 0.0037, head_tilt: -0.159, l_shoulder_pitch: -0.0251, l_shoulder_roll: 0.1495, l_elbow: 0.2652, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.1593, r_elbow: 0.298, l_hip_yaw: 0.0217,
    l_hip_roll: -0.0448, l_hip_pitch: 0.1868, l_knee: 0.6891, l_ankle_pitch: 0.4644, l_ankle_roll: 0.0396, r_hip_yaw: 0.0189, r_hip_roll: 0.0294, r_hip_pitch: 0.3165, r_knee: 0.7393, r_ankle_pitch: 0.3851,
    r_ankle_roll: -0.0346}
- beat: 9.75
  pose: {head_pan: 0.0031, head_tilt: -0.1587, l_shoulder_pitch: -0.0255, l_shoulder_roll: 0.1418, l_elbow: 0.2622, r_shoulder_pitch: -0.0033, r_shoulder_roll: -0.1588, r_elbow: 0.2906, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0479, l_hip_pitch: 0.1875, l_knee: 0.6873, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0408, r_hip_yaw: 0.0166, r_hip_roll: 0.0263, r_hip_pitch: 0.3179, r_knee: 0.7409, r_ankle_pitch: 0.3859,
    r_ankle_roll: -0.0334}
- beat: 9.875
  pose: {head_pan: 0.0026, head_tilt: -0.1588, l_shoulder_pitch: -0.0252, l_shoulder_roll: 0.1388, l_elbow: 0.2612, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.1588, r_elbow: 0.2846, l_hip_yaw: 0.0178,
    l_hip_roll: -0.0496, l_hip_pitch: 0.1877, l_knee: 0.6863, l_ankle_pitch: 0.4618, l_ankle_roll: 0.0414, r_hip_yaw: 0.015, r_hip_roll: 0.0246, r_hip_pitch: 0.3184, r_knee: 0.7418, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0328}
- beat: 10
  pose: {head_pan: 0.0023, head_tilt: -0.159, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.1378, l_elbow: 0.2612, r_shoulder_pitch: 0.0004, r_shoulder_roll: -0.159, r_elbow: 0.2818, l_hip_yaw: 0.0169,
    l_hip_roll: -0.0504, l_hip_pitch: 0.1877, l_knee: 0.6859, l_ankle_pitch: 0.4613, l_ankle_roll: 0.0417, r_hip_yaw: 0.0142, r_hip_roll: 0.0237, r_hip_pitch: 0.3186, r_knee: 0.7423, r_ankle_pitch: 0.3869,
    r_ankle_roll: -0.0325}
- beat: 10.125
  pose: {head_pan: 0.0021, head_tilt: -0.1592, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1375, l_elbow: 0.2618, r_shoulder_pitch: 0.0017, r_shoulder_roll: -0.16, r_elbow: 0.2813, l_hip_yaw: 0.0164,
    l_hip_roll: -0.0512, l_hip_pitch: 0.1878, l_knee: 0.6854, l_ankle_pitch: 0.4609, l_ankle_roll: 0.042, r_hip_yaw: 0.0136, r_hip_roll: 0.0229, r_hip_pitch: 0.319, r_knee: 0.7428, r_ankle_pitch: 0.3872,
    r_ankle_roll: -0.0322}
- beat: 10.25
  pose: {head_pan: 0.0018, head_tilt: -0.1594, l_shoulder_pitch: -0.0234, l_shoulder_roll: 0.137, l_elbow: 0.2633, r_shoulder_pitch: 0.004, r_shoulder_roll: -0.1626, r_elbow: 0.2832, l_hip_yaw: 0.0159,
    l_hip_roll: -0.0526, l_hip_pitch: 0.1882, l_knee: 0.6846, l_ankle_pitch: 0.46, l_ankle_roll: 0.0425, r_hip_yaw: 0.0132, r_hip_roll: 0.0215, r_hip_pitch: 0.3199, r_knee: 0.7435, r_ankle_pitch: 0.3873,
    r_ankle_roll: -0.0317}
- beat: 10.375
  pose: {head_pan: 0.0018, head_tilt: -0.1591, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.135, l_elbow: 0.265, r_shoulder_pitch: 0.0088, r_shoulder_roll: -0.1682, r_elbow: 0.2901, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0553, l_hip_pitch: 0.1889, l_knee: 0.6827, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0435, r_hip_yaw: 0.0141, r_hip_roll: 0.0189, r_hip_pitch: 0.3225, r_knee: 0.745, r_ankle_pitch: 0.3872,
    r_ankle_roll: -0.0307}
- beat: 10.5
  pose: {head_pan: 0.0022, head_tilt: -0.1584, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1314, l_elbow: 0.2686, r_shoulder_pitch: 0.0152, r_shoulder_roll: -0.1732, r_elbow: 0.2936, l_hip_yaw: 0.0187,
    l_hip_roll: -0.0584, l_hip_pitch: 0.1896, l_knee: 0.6805, l_ankle_pitch: 0.4567, l_ankle_roll: 0.0447, r_hip_yaw: 0.0162, r_hip_roll: 0.0157, r_hip_pitch: 0.3259, r_knee: 0.7467, r_ankle_pitch: 0.3867,
    r_ankle_roll: -0.0295}
- beat: 10.625
  pose: {head_pan: 0.0025, head_tilt: -0.1577, l_shoulder_pitch: -0.0172, l_shoulder_roll: 0.1304, l_elbow: 0.2813, r_shoulder_pitch: 0.0178, r_shoulder_roll: -0.1735, r_elbow: 0.2941, l_hip_yaw: 0.0201,
    l_hip_roll: -0.0595, l_hip_pitch: 0.1911, l_knee: 0.6794, l_ankle_pitch: 0.4555, l_ankle_roll: 0.0451, r_hip_yaw: 0.0176, r_hip_roll: 0.0146, r_hip_pitch: 0.3286, r_knee: 0.747, r_ankle_pitch: 0.3857,
    r_ankle_roll: -0.0291}
- beat: 10.75
  pose: {head_pan: 0.0028, head_tilt: -0.1572, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1292, l_elbow: 0.2918, r_shoulder_pitch: 0.0157, r_shoulder_roll: -0.1738, r_elbow: 0.2998, l_hip_yaw: 0.0203,
    l_hip_roll: -0.0601, l_hip_pitch: 0.1918, l_knee: 0.6789, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0453, r_hip_yaw: 0.0179, r_hip_roll: 0.014, r_hip_pitch: 0.3297, r_knee: 0.7471, r_ankle_pitch: 0.3854,
    r_ankle_roll: -0.0288}
- beat: 10.875
  pose: {head_pan: 0.0027, head_tilt: -0.1567, l_shoulder_pitch: -0.0189, l_shoulder_roll: 0.1281, l_elbow: 0.2965, r_shoulder_pitch: 0.0112, r_shoulder_roll: -0.1754, r_elbow: 0.3081, l_hip_yaw: 0.0202,
    l_hip_roll: -0.0606, l_hip_pitch: 0.1917, l_knee: 0.6785, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0455, r_hip_yaw: 0.0178, r_hip_roll: 0.0134, r_hip_pitch: 0.3298, r_knee: 0.7474, r_ankle_pitch: 0.3856,
    r_ankle_roll: -0.0286}
- beat: 11
  pose: {head_pan: 0.0026, head_tilt: -0.1563, l_shoulder_pitch: -0.0196, l_shoulder_roll: 0.1275, l_elbow: 0.2986, r_shoulder_pitch: 0.0075, r_shoulder_roll: -0.177, r_elbow: 0.3146, l_hip_yaw: 0.02, l_hip_roll: -0.061,
    l_hip_pitch: 0.1915, l_knee: 0.6784, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0457, r_hip_yaw: 0.0176, r_hip_roll: 0.0131, r_hip_pitch: 0.3298, r_knee: 0.7477, r_ankle_pitch: 0.3859, r_ankle_roll: -0.0284}
- beat: 11.125
  pose: {head_pan: 0.0024, head_tilt: -0.1558, l_shoulder_pitch: -0.0203, l_shoulder_roll: 0.1271, l_elbow: 0.3, r_shoulder_pitch: 0.0032, r_shoulder_roll: -0.1791, r_elbow: 0.3222, l_hip_yaw: 0.0198, l_hip_roll: -0.0613,
    l_hip_pitch: 0.1912, l_knee: 0.6782, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0458, r_hip_yaw: 0.0174, r_hip_roll: 0.0127, r_hip_pitch: 0.3296, r_knee: 0.748, r_ankle_pitch: 0.3862, r_ankle_roll: -0.0283}
- beat: 11.25
  pose: {head_pan: 0.0021, head_tilt: -0.155, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.1266, l_elbow: 0.3018, r_shoulder_pitch: -0.0041, r_shoulder_roll: -0.1826, r_elbow: 0.3347, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0619, l_hip_pitch: 0.1906, l_knee: 0.6779, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0461, r_hip_yaw: 0.017, r_hip_roll: 0.0121, r_hip_pitch: 0.3293, r_knee: 0.7485, r_ankle_pitch: 0.3868,
    r_ankle_roll: -0.028}
- beat: 11.375
  pose: {head_pan: 0.0021, head_tilt: -0.154, l_shoulder_pitch: -0.0217, l_shoulder_roll: 0.1264, l_elbow: 0.3027, r_shoulder_pitch: -0.0134, r_shoulder_roll: -0.1867, r_elbow: 0.35, l_hip_yaw: 0.0189,
    l_hip_roll: -0.0631, l_hip_pitch: 0.1895, l_knee: 0.6774, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0466, r_hip_yaw: 0.0165, r_hip_roll: 0.0109, r_hip_pitch: 0.3288, r_knee: 0.7496, r_ankle_pitch: 0.3878,
    r_ankle_roll: -0.0275}
- beat: 11.5
  pose: {head_pan: 0.0035, head_tilt: -0.1533, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1257, l_elbow: 0.3017, r_shoulder_pitch: -0.0189, r_shoulder_roll: -0.1857, r_elbow: 0.3546, l_hip_yaw: 0.0182,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1884, l_knee: 0.6759, l_ankle_pitch: 0.4541, l_ankle_roll: 0.0474, r_hip_yaw: 0.0157, r_hip_roll: 0.0085, r_hip_pitch: 0.329, r_knee: 0.7516, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0267}
- beat: 11.625
  pose: {head_pan: 0.0049, head_tilt: -0.1524, l_shoulder_pitch: -0.0127, l_shoulder_roll: 0.1246, l_elbow: 0.2987, r_shoulder_pitch: -0.0225, r_shoulder_roll: -0.1813, r_elbow: 0.3494, l_hip_yaw: 0.0158,
    l_hip_roll: -0.0681, l_hip_pitch: 0.1881, l_knee: 0.6745, l_ankle_pitch: 0.4529, l_ankle_roll: 0.0481, r_hip_yaw: 0.0133, r_hip_roll: 0.0059, r_hip_pitch: 0.3295, r_knee: 0.7534, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.026}
- beat: 11.75
  pose: {head_pan: 0.0055, head_tilt: -0.1524, l_shoulder_pitch: -0.0081, l_shoulder_roll: 0.1232, l_elbow: 0.2941, r_shoulder_pitch: -0.0277, r_shoulder_roll: -0.1798, r_elbow: 0.3465, l_hip_yaw: 0.0118,
    l_hip_roll: -0.0702, l_hip_pitch: 0.1877, l_knee: 0.6736, l_ankle_pitch: 0.452, l_ankle_roll: 0.0488, r_hip_yaw: 0.0093, r_hip_roll: 0.0039, r_hip_pitch: 0.3288, r_knee: 0.7549, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0253}
- beat: 11.875
  pose: {head_pan: 0.0058, head_tilt: -0.1529, l_shoulder_pitch: -0.0054, l_shoulder_roll: 0.1219, l_elbow: 0.291, r_shoulder_pitch: -0.031, r_shoulder_roll: -0.1797, r_elbow: 0.3457, l_hip_yaw: 0.0089,
    l_hip_roll: -0.0716, l_hip_pitch: 0.1874, l_knee: 0.6731, l_ankle_pitch: 0.4515, l_ankle_roll: 0.0493, r_hip_yaw: 0.0064, r_hip_roll: 0.0025, r_hip_pitch: 0.328, r_knee: 0.7558, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0248}
- beat: 12
  pose: {head_pan: 0.0059, head_tilt: -0.1533, l_shoulder_pitch: -0.0041, l_shoulder_roll: 0.1212, l_elbow: 0.2895, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.1797, r_elbow: 0.345, l_hip_yaw: 0.0072,
    l_hip_roll: -0.0724, l_hip_pitch: 0.1871, l_knee: 0.6728, l_ankle_pitch: 0.4511, l_ankle_roll: 0.0496, r_hip_yaw: 0.0046, r_hip_roll: 0.0016, r_hip_pitch: 0.3276, r_knee: 0.7564, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0245}
- beat: 12.125
  pose: {head_pan: 0.006, head_tilt: -0.1537, l_shoulder_pitch: -0.0032, l_shoulder_roll: 0.1204, l_elbow: 0.2887, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.1797, r_elbow: 0.3431, l_hip_yaw: 0.0057,
    l_hip_roll: -0.0733, l_hip_pitch: 0.1869, l_knee: 0.6725, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0499, r_hip_yaw: 0.0031, r_hip_roll: 0.0008, r_hip_pitch: 0.3272, r_knee: 0.757, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0242}
- beat: 12.25
  pose: {head_pan: 0.0064, head_tilt: -0.1545, l_shoulder_pitch: -0.0024, l_shoulder_roll: 0.1194, l_elbow: 0.2883, r_shoulder_pitch: -0.031, r_shoulder_roll: -0.1796, r_elbow: 0.3385, l_hip_yaw: 0.0034,
    l_hip_roll: -0.0747, l_hip_pitch: 0.1864, l_knee: 0.672, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0504, r_hip_yaw: 0.0008, r_hip_roll: -0.0007, r_hip_pitch: 0.3267, r_knee: 0.7581, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0237}
- beat: 12.375
  pose: {head_pan: 0.0075, head_tilt: -0.1562, l_shoulder_pitch: -0.0026, l_shoulder_roll: 0.1188, l_elbow: 0.2903, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.179, r_elbow: 0.3281, l_hip_yaw: 0.0007,
    l_hip_roll: -0.0771, l_hip_pitch: 0.1854, l_knee: 0.671, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0512, r_hip_yaw: -0.002, r_hip_roll: -0.0031, r_hip_pitch: 0.326, r_knee: 0.76, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0229}
- beat: 12.5
  pose: {head_pan: 0.0101, head_tilt: -0.1596, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.1204, l_elbow: 0.2963, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1778, r_elbow: 0.3159, l_hip_yaw: -0.0014,
    l_hip_roll: -0.0803, l_hip_pitch: 0.183, l_knee: 0.6695, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0522, r_hip_yaw: -0.0042, r_hip_roll: -0.0064, r_hip_pitch: 0.3251, r_knee: 0.763, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0218}
- beat: 12.625
  pose: {head_pan: 0.0128, head_tilt: -0.1636, l_shoulder_pitch: -0.0083, l_shoulder_roll: 0.125, l_elbow: 0.3024, r_shoulder_pitch: -0.0162, r_shoulder_roll: -0.1779, r_elbow: 0.3083, l_hip_yaw: -0.0038,
    l_hip_roll: -0.083, l_hip_pitch: 0.1807, l_knee: 0.6685, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0529, r_hip_yaw: -0.0066, r_hip_roll: -0.009, r_hip_pitch: 0.3236, r_knee: 0.7655, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0211}
- beat: 12.75
  pose: {head_pan: 0.0143, head_tilt: -0.166, l_shoulder_pitch: -0.0107, l_shoulder_roll: 0.1297, l_elbow: 0.3048, r_shoulder_pitch: -0.0156, r_shoulder_roll: -0.1795, r_elbow: 0.305, l_hip_yaw: -0.0069,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1798, l_knee: 0.6683, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0532, r_hip_yaw: -0.0099, r_hip_roll: -0.0103, r_hip_pitch: 0.3221, r_knee: 0.7666, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0207}
- beat: 12.875
  pose: {head_pan: 0.0151, head_tilt: -0.1668, l_shoulder_pitch: -0.0124, l_shoulder_roll: 0.1328, l_elbow: 0.3056, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.1805, r_elbow: 0.3015, l_hip_yaw: -0.0093,
    l_hip_roll: -0.0847, l_hip_pitch: 0.1794, l_knee: 0.6682, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0534, r_hip_yaw: -0.0123, r_hip_roll: -0.0108, r_hip_pitch: 0.3211, r_knee: 0.767, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0206}
- beat: 13
  pose: {head_pan: 0.0157, head_tilt: -0.1671, l_shoulder_pitch: -0.0138, l_shoulder_roll: 0.1346, l_elbow: 0.3062, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.181, r_elbow: 0.2984, l_hip_yaw: -0.0106,
    l_hip_roll: -0.085, l_hip_pitch: 0.1792, l_knee: 0.6682, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0535, r_hip_yaw: -0.0137, r_hip_roll: -0.0111, r_hip_pitch: 0.3205, r_knee: 0.7672, r_ankle_pitch: 0.406,
    r_ankle_roll: -0.0205}
- beat: 13.125
  pose: {head_pan: 0.0163, head_tilt: -0.1672, l_shoulder_pitch: -0.0159, l_shoulder_roll: 0.1366, l_elbow: 0.3075, r_shoulder_pitch: -0.0154, r_shoulder_roll: -0.1813, r_elbow: 0.2944, l_hip_yaw: -0.0118,
    l_hip_roll: -0.0853, l_hip_pitch: 0.179, l_knee: 0.6681, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0535, r_hip_yaw: -0.0148, r_hip_roll: -0.0114, r_hip_pitch: 0.3201, r_knee: 0.7675, r_ankle_pitch: 0.4065,
    r_ankle_roll: -0.0204}
- beat: 13.25
  pose: {head_pan: 0.0177, head_tilt: -0.1671, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.1398, l_elbow: 0.3106, r_shoulder_pitch: -0.0144, r_shoulder_roll: -0.1819, r_elbow: 0.2873, l_hip_yaw: -0.0134,
    l_hip_roll: -0.0859, l_hip_pitch: 0.1788, l_knee: 0.6679, l_ankle_pitch: 0.4479, l_ankle_roll: 0.0537, r_hip_yaw: -0.0164, r_hip_roll: -0.012, r_hip_pitch: 0.3196, r_knee: 0.7679, r_ankle_pitch: 0.4073,
    r_ankle_roll: -0.0202}
- beat: 13.375
  pose: {head_pan: 0.0203, head_tilt: -0.1664, l_shoulder_pitch: -0.0282, l_shoulder_roll: 0.1443, l_elbow: 0.3177, r_shoulder_pitch: -0.0119, r_shoulder_roll: -0.1833, r_elbow: 0.2763, l_hip_yaw: -0.0157,
    l_hip_roll: -0.087, l_hip_pitch: 0.1786, l_knee: 0.6674, l_ankle_pitch: 0.4474, l_ankle_roll: 0.054, r_hip_yaw: -0.0187, r_hip_roll: -0.0132, r_hip_pitch: 0.3192, r_knee: 0.7687, r_ankle_pitch: 0.4083,
    r_ankle_roll: -0.0199}
- beat: 13.5
  pose: {head_pan: 0.0238, head_tilt: -0.1654, l_shoulder_pitch: -0.0361, l_shoulder_roll: 0.1465, l_elbow: 0.3294, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.1862, r_elbow: 0.2632, l_hip_yaw: -0.0228,
    l_hip_roll: -0.0884, l_hip_pitch: 0.1792, l_knee: 0.6673, l_ankle_pitch: 0.4465, l_ankle_roll: 0.0545, r_hip_yaw: -0.0259, r_hip_roll: -0.0147, r_hip_pitch: 0.3173, r_knee: 0.7691, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0193}
- beat: 13.625
  pose: {head_pan: 0.0254, head_tilt: -0.165, l_shoulder_pitch: -0.045, l_shoulder_roll: 0.1448, l_elbow: 0.3478, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.1909, r_elbow: 0.2621, l_hip_yaw: -0.0379,
    l_hip_roll: -0.0872, l_hip_pitch: 0.1803, l_knee: 0.6701, l_ankle_pitch: 0.4464, l_ankle_roll: 0.0543, r_hip_yaw: -0.0411, r_hip_roll: -0.0137, r_hip_pitch: 0.3106, r_knee: 0.7669, r_ankle_pitch: 0.4131,
    r_ankle_roll: -0.0193}
- beat: 13.75
  pose: {head_pan: 0.0247, head_tilt: -0.1653, l_shoulder_pitch: -0.0528, l_shoulder_roll: 0.1427, l_elbow: 0.365, r_shoulder_pitch: -0.0328, r_shoulder_roll: -0.1944, r_elbow: 0.2672, l_hip_yaw: -0.0532,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1818, l_knee: 0.674, l_ankle_pitch: 0.447, l_ankle_roll: 0.0537, r_hip_yaw: -0.0566, r_hip_roll: -0.0111, r_hip_pitch: 0.303, r_knee: 0.7635, r_ankle_pitch: 0.4155,
    r_ankle_roll: -0.0197}
- beat: 13.875
  pose: {head_pan: 0.0238, head_tilt: -0.1651, l_shoulder_pitch: -0.0574, l_shoulder_roll: 0.1419, l_elbow: 0.3752, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.195, r_elbow: 0.2668, l_hip_yaw: -0.0634,
    l_hip_roll: -0.0824, l_hip_pitch: 0.1836, l_knee: 0.6765, l_ankle_pitch: 0.4471, l_ankle_roll: 0.0531, r_hip_yaw: -0.0667, r_hip_roll: -0.0092, r_hip_pitch: 0.2987, r_knee: 0.7609, r_ankle_pitch: 0.4165,
    r_ankle_roll: -0.0201}
- beat: 14
  pose: {head_pan: 0.0232, head_tilt: -0.1646, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1415, l_elbow: 0.3806, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1946, r_elbow: 0.2649, l_hip_yaw: -0.0693,
    l_hip_roll: -0.0812, l_hip_pitch: 0.1851, l_knee: 0.6779, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0527, r_hip_yaw: -0.0727, r_hip_roll: -0.0082, r_hip_pitch: 0.2966, r_knee: 0.7593, r_ankle_pitch: 0.4169,
    r_ankle_roll: -0.0203}
- beat: 14.125
  pose: {head_pan: 0.0226, head_tilt: -0.1634, l_shoulder_pitch: -0.0624, l_shoulder_roll: 0.1413, l_elbow: 0.3854, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.1935, r_elbow: 0.2618, l_hip_yaw: -0.0751,
    l_hip_roll: -0.08, l_hip_pitch: 0.1871, l_knee: 0.6791, l_ankle_pitch: 0.4464, l_ankle_roll: 0.0524, r_hip_yaw: -0.0784, r_hip_roll: -0.0072, r_hip_pitch: 0.2951, r_knee: 0.7577, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0206}
- beat: 14.25
  pose: {head_pan: 0.0217, head_tilt: -0.1606, l_shoulder_pitch: -0.0663, l_shoulder_roll: 0.1406, l_elbow: 0.3925, r_shoulder_pitch: -0.0401, r_shoulder_roll: -0.1911, r_elbow: 0.2566, l_hip_yaw: -0.0841,
    l_hip_roll: -0.0783, l_hip_pitch: 0.1907, l_knee: 0.6807, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0518, r_hip_yaw: -0.0874, r_hip_roll: -0.0057, r_hip_pitch: 0.2934, r_knee: 0.755, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0209}
- beat: 14.375
  pose: {head_pan: 0.0203, head_tilt: -0.1551, l_shoulder_pitch: -0.0716, l_shoulder_roll: 0.1388, l_elbow: 0.4014, r_shoulder_pitch: -0.0339, r_shoulder_roll: -0.1875, r_elbow: 0.2502, l_hip_yaw: -0.0962,
    l_hip_roll: -0.0764, l_hip_pitch: 0.1964, l_knee: 0.6824, l_ankle_pitch: 0.4432, l_ankle_roll: 0.0511, r_hip_yaw: -0.0993, r_hip_roll: -0.0042, r_hip_pitch: 0.2923, r_knee: 0.7516, r_ankle_pitch: 0.4165,
    r_ankle_roll: -0.0212}
- beat: 14.5
  pose: {head_pan: 0.0187, head_tilt: -0.1489, l_shoulder_pitch: -0.0754, l_shoulder_roll: 0.1365, l_elbow: 0.4093, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.1858, r_elbow: 0.2473, l_hip_yaw: -0.1073,
    l_hip_roll: -0.0764, l_hip_pitch: 0.2032, l_knee: 0.6823, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0511, r_hip_yaw: -0.1101, r_hip_roll: -0.0046, r_hip_pitch: 0.2943, r_knee: 0.7494, r_ankle_pitch: 0.4155,
    r_ankle_roll: -0.0208}
- beat: 14.625
  pose: {head_pan: 0.0167, head_tilt: -0.1433, l_shoulder_pitch: -0.0757, l_shoulder_roll: 0.1358, l_elbow: 0.413, r_shoulder_pitch: -0.0088, r_shoulder_roll: -0.184, r_elbow: 0.2543, l_hip_yaw: -0.1167,
    l_hip_roll: -0.0775, l_hip_pitch: 0.2113, l_knee: 0.6806, l_ankle_pitch: 0.4343, l_ankle_roll: 0.0513, r_hip_yaw: -0.1192, r_hip_roll: -0.0061, r_hip_pitch: 0.2993, r_knee: 0.7479, r_ankle_pitch: 0.4137,
    r_ankle_roll: -0.0201}
- beat: 14.75
  pose: {head_pan: 0.0146, head_tilt: -0.1389, l_shoulder_pitch: -0.0729, l_shoulder_roll: 0.1372, l_elbow: 0.4148, r_shoulder_pitch: 0.0034, r_shoulder_roll: -0.1798, r_elbow: 0.2638, l_hip_yaw: -0.124,
    l_hip_roll: -0.0775, l_hip_pitch: 0.2181, l_knee: 0.6797, l_ankle_pitch: 0.4302, l_ankle_roll: 0.0511, r_hip_yaw: -0.1262, r_hip_roll: -0.0064, r_hip_pitch: 0.3033, r_knee: 0.7463, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.02}
- beat: 14.875
  pose: {head_pan: 0.0133, head_tilt: -0.1364, l_shoulder_pitch: -0.0701, l_shoulder_roll: 0.1399, l_elbow: 0.416, r_shoulder_pitch: 0.0105, r_shoulder_roll: -0.1765, r_elbow: 0.2701, l_hip_yaw: -0.1281,
    l_hip_roll: -0.077, l_hip_pitch: 0.2219, l_knee: 0.6795, l_ankle_pitch: 0.4282, l_ankle_roll: 0.0507, r_hip_yaw: -0.1302, r_hip_roll: -0.0061, r_hip_pitch: 0.3051, r_knee: 0.7452, r_ankle_pitch: 0.4107,
    r_ankle_roll: -0.0202}
- beat: 15
  pose: {head_pan: 0.0125, head_tilt: -0.1353, l_shoulder_pitch: -0.0683, l_shoulder_roll: 0.142, l_elbow: 0.4165, r_shoulder_pitch: 0.0139, r_shoulder_roll: -0.1745, r_elbow: 0.274, l_hip_yaw: -0.1304,
    l_hip_roll: -0.0766, l_hip_pitch: 0.2237, l_knee: 0.6795, l_ankle_pitch: 0.4272, l_ankle_roll: 0.0505, r_hip_yaw: -0.1324, r_hip_roll: -0.0059, r_hip_pitch: 0.3059, r_knee: 0.7445, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0203}
- beat: 15.125
  pose: {head_pan: 0.012, head_tilt: -0.1347, l_shoulder_pitch: -0.0669, l_shoulder_roll: 0.1442, l_elbow: 0.4155, r_shoulder_pitch: 0.0157, r_shoulder_roll: -0.1723, r_elbow: 0.278, l_hip_yaw: -0.1319,
    l_hip_roll: -0.0763, l_hip_pitch: 0.2248, l_knee: 0.6796, l_ankle_pitch: 0.4267, l_ankle_roll: 0.0502, r_hip_yaw: -0.1338, r_hip_roll: -0.0056, r_hip_pitch: 0.3062, r_knee: 0.7441, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0205}
- beat: 15.25
  pose: {head_pan: 0.0112, head_tilt: -0.1345, l_shoulder_pitch: -0.0655, l_shoulder_roll: 0.1473, l_elbow: 0.4117, r_shoulder_pitch: 0.0171, r_shoulder_roll: -0.1683, r_elbow: 0.2843, l_hip_yaw: -0.1333,
    l_hip_roll: -0.0758, l_hip_pitch: 0.2258, l_knee: 0.6798, l_ankle_pitch: 0.4263, l_ankle_roll: 0.0499, r_hip_yaw: -0.1353, r_hip_roll: -0.0051, r_hip_pitch: 0.3063, r_knee: 0.7436, r_ankle_pitch: 0.4096,
    r_ankle_roll: -0.0208}
- beat: 15.375
  pose: {head_pan: 0.0107, head_tilt: -0.1357, l_shoulder_pitch: -0.0655, l_shoulder_roll: 0.1492, l_elbow: 0.3991, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.1601, r_elbow: 0.2903, l_hip_yaw: -0.1323,
    l_hip_roll: -0.0751, l_hip_pitch: 0.2251, l_knee: 0.6801, l_ankle_pitch: 0.4269, l_ankle_roll: 0.0495, r_hip_yaw: -0.1343, r_hip_roll: -0.0044, r_hip_pitch: 0.3057, r_knee: 0.7435, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.0212}
- beat: 15.5
  pose: {head_pan: 0.0109, head_tilt: -0.1366, l_shoulder_pitch: -0.0647, l_shoulder_roll: 0.1488, l_elbow: 0.3763, r_shoulder_pitch: 0.0161, r_shoulder_roll: -0.1475, r_elbow: 0.2912, l_hip_yaw: -0.127,
    l_hip_roll: -0.0735, l_hip_pitch: 0.2242, l_knee: 0.6805, l_ankle_pitch: 0.4283, l_ankle_roll: 0.0487, r_hip_yaw: -0.129, r_hip_roll: -0.0026, r_hip_pitch: 0.3063, r_knee: 0.743, r_ankle_pitch: 0.4087,
    r_ankle_roll: -0.0222}
- beat: 15.625
  pose: {head_pan: 0.0109, head_tilt: -0.1351, l_shoulder_pitch: -0.0633, l_shoulder_roll: 0.1491, l_elbow: 0.3577, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.1397, r_elbow: 0.2974, l_hip_yaw: -0.1191,
    l_hip_roll: -0.0706, l_hip_pitch: 0.2248, l_knee: 0.6812, l_ankle_pitch: 0.4296, l_ankle_roll: 0.0477, r_hip_yaw: -0.121, r_hip_roll: 0.0007, r_hip_pitch: 0.3086, r_knee: 0.7413, r_ankle_pitch: 0.4059,
    r_ankle_roll: -0.0237}
- beat: 15.75
  pose: {head_pan: 0.0108, head_tilt: -0.1332, l_shoulder_pitch: -0.0666, l_shoulder_roll: 0.1487, l_elbow: 0.3551, r_shoulder_pitch: 0.0161, r_shoulder_roll: -0.1381, r_elbow: 0.3014, l_hip_yaw: -0.1121,
    l_hip_roll: -0.0685, l_hip_pitch: 0.2251, l_knee: 0.6816, l_ankle_pitch: 0.4307, l_ankle_roll: 0.047, r_hip_yaw: -0.1139, r_hip_roll: 0.0032, r_hip_pitch: 0.3107, r_knee: 0.74, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0246}
- beat: 15.875
  pose: {head_pan: 0.011, head_tilt: -0.1321, l_shoulder_pitch: -0.0692, l_shoulder_roll: 0.1488, l_elbow: 0.3573, r_shoulder_pitch: 0.0158, r_shoulder_roll: -0.1383, r_elbow: 0.3008, l_hip_yaw: -0.1083,
    l_hip_roll: -0.0676, l_hip_pitch: 0.2249, l_knee: 0.6817, l_ankle_pitch: 0.4314, l_ankle_roll: 0.0468, r_hip_yaw: -0.1101, r_hip_roll: 0.0042, r_hip_pitch: 0.3115, r_knee: 0.7396, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0251}
- beat: 16
  pose: {head_pan: 0.011, head_tilt: -0.1316, l_shoulder_pitch: -0.0702, l_shoulder_roll: 0.1491, l_elbow: 0.3589, r_shoulder_pitch: 0.0154, r_shoulder_roll: -0.1386, r_elbow: 0.2993, l_hip_yaw: -0.1063,
    l_hip_roll: -0.0672, l_hip_pitch: 0.2246, l_knee: 0.6818, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0467, r_hip_yaw: -0.1082, r_hip_roll: 0.0047, r_hip_pitch: 0.3118, r_knee: 0.7394, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0253}
