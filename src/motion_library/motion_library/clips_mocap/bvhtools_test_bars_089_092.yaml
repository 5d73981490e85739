# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_089_092
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 89-92, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0535, head_tilt: -0.0547, l_shoulder_pitch: 0.3316, l_shoulder_roll: 0.2385, l_elbow: 0.6319, r_shoulder_pitch: 0.0069, r_shoulder_roll: -0.1941, r_elbow: 0.7974, l_hip_yaw: -0.0519,
    l_hip_roll: 0.0632, l_hip_pitch: 0.185, l_knee: 0.7939, l_ankle_pitch: 0.7594, l_ankle_roll: 0.0115, r_hip_yaw: -0.0365, r_hip_roll: 0.1633, r_hip_pitch: 0.8105, r_knee: 0.4809, r_ankle_pitch: -0.1773,
    r_ankle_roll: -0.0898}
- beat: 0.125
  pose: {head_pan: -0.0563, head_tilt: -0.0505, l_shoulder_pitch: 0.3629, l_shoulder_roll: 0.2318, l_elbow: 0.6791, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.1915, r_elbow: 0.8415, l_hip_yaw: -0.0563,
    l_hip_roll: 0.0675, l_hip_pitch: 0.1851, l_knee: 0.7975, l_ankle_pitch: 0.7605, l_ankle_roll: 0.0099, r_hip_yaw: -0.0412, r_hip_roll: 0.1674, r_hip_pitch: 0.807, r_knee: 0.4804, r_ankle_pitch: -0.1766,
    r_ankle_roll: -0.0911}
- beat: 0.25
  pose: {head_pan: -0.0593, head_tilt: -0.0446, l_shoulder_pitch: 0.3829, l_shoulder_roll: 0.2258, l_elbow: 0.7236, r_shoulder_pitch: -0.0272, r_shoulder_roll: -0.198, r_elbow: 0.903, l_hip_yaw: -0.0595,
    l_hip_roll: 0.0735, l_hip_pitch: 0.1876, l_knee: 0.8032, l_ankle_pitch: 0.7628, l_ankle_roll: 0.0079, r_hip_yaw: -0.0446, r_hip_roll: 0.1731, r_hip_pitch: 0.8044, r_knee: 0.4784, r_ankle_pitch: -0.177,
    r_ankle_roll: -0.0928}
- beat: 0.375
  pose: {head_pan: -0.0629, head_tilt: -0.038, l_shoulder_pitch: 0.3906, l_shoulder_roll: 0.2197, l_elbow: 0.7558, r_shoulder_pitch: -0.0522, r_shoulder_roll: -0.2219, r_elbow: 0.9775, l_hip_yaw: -0.0605,
    l_hip_roll: 0.0794, l_hip_pitch: 0.1889, l_knee: 0.8084, l_ankle_pitch: 0.7657, l_ankle_roll: 0.0063, r_hip_yaw: -0.0457, r_hip_roll: 0.1788, r_hip_pitch: 0.802, r_knee: 0.4766, r_ankle_pitch: -0.1773,
    r_ankle_roll: -0.0942}
- beat: 0.5
  pose: {head_pan: -0.0677, head_tilt: -0.0321, l_shoulder_pitch: 0.3859, l_shoulder_roll: 0.2144, l_elbow: 0.771, r_shoulder_pitch: -0.0768, r_shoulder_roll: -0.2678, r_elbow: 1.0611, l_hip_yaw: -0.0586,
    l_hip_roll: 0.0835, l_hip_pitch: 0.1856, l_knee: 0.8105, l_ankle_pitch: 0.7686, l_ankle_roll: 0.0058, r_hip_yaw: -0.044, r_hip_roll: 0.1828, r_hip_pitch: 0.7987, r_knee: 0.477, r_ankle_pitch: -0.176,
    r_ankle_roll: -0.0946}
- beat: 0.625
  pose: {head_pan: -0.073, head_tilt: -0.0277, l_shoulder_pitch: 0.3691, l_shoulder_roll: 0.2112, l_elbow: 0.776, r_shoulder_pitch: -0.0985, r_shoulder_roll: -0.3291, r_elbow: 1.1554, l_hip_yaw: -0.0546,
    l_hip_roll: 0.0849, l_hip_pitch: 0.1746, l_knee: 0.8072, l_ankle_pitch: 0.7707, l_ankle_roll: 0.0063, r_hip_yaw: -0.0406, r_hip_roll: 0.1843, r_hip_pitch: 0.7933, r_knee: 0.4815, r_ankle_pitch: -0.1717,
    r_ankle_roll: -0.0941}
- beat: 0.75
  pose: {head_pan: -0.0773, head_tilt: -0.0262, l_shoulder_pitch: 0.341, l_shoulder_roll: 0.2112, l_elbow: 0.7812, r_shoulder_pitch: -0.1118, r_shoulder_roll: -0.3974, r_elbow: 1.2634, l_hip_yaw: -0.0505,
    l_hip_roll: 0.0827, l_hip_pitch: 0.154, l_knee: 0.7962, l_ankle_pitch: 0.7707, l_ankle_roll: 0.0081, r_hip_yaw: -0.0375, r_hip_roll: 0.1824, r_hip_pitch: 0.7849, r_knee: 0.4917, r_ankle_pitch: -0.1629,
    r_ankle_roll: -0.0924}
- beat: 0.875
  pose: {head_pan: -0.0803, head_tilt: -0.0275, l_shoulder_pitch: 0.3114, l_shoulder_roll: 0.2125, l_elbow: 0.7943, r_shoulder_pitch: -0.1021, r_shoulder_roll: -0.469, r_elbow: 1.381, l_hip_yaw: -0.0475,
    l_hip_roll: 0.077, l_hip_pitch: 0.1293, l_knee: 0.7811, l_ankle_pitch: 0.7686, l_ankle_roll: 0.0108, r_hip_yaw: -0.0355, r_hip_roll: 0.1771, r_hip_pitch: 0.7756, r_knee: 0.5051, r_ankle_pitch: -0.1522,
    r_ankle_roll: -0.0899}
- beat: 1
  pose: {head_pan: -0.0836, head_tilt: -0.0318, l_shoulder_pitch: 0.2928, l_shoulder_roll: 0.2139, l_elbow: 0.8267, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.5435, r_elbow: 1.5043, l_hip_yaw: -0.0435,
    l_hip_roll: 0.0689, l_hip_pitch: 0.1097, l_knee: 0.769, l_ankle_pitch: 0.7662, l_ankle_roll: 0.0143, r_hip_yaw: -0.0326, r_hip_roll: 0.1694, r_hip_pitch: 0.7692, r_knee: 0.516, r_ankle_pitch: -0.145,
    r_ankle_roll: -0.0868}
- beat: 1.125
  pose: {head_pan: -0.0885, head_tilt: -0.0397, l_shoulder_pitch: 0.2916, l_shoulder_roll: 0.2161, l_elbow: 0.8859, r_shoulder_pitch: 0.058, r_shoulder_roll: -0.6065, r_elbow: 1.6222, l_hip_yaw: -0.0371,
    l_hip_roll: 0.0613, l_hip_pitch: 0.0976, l_knee: 0.763, l_ankle_pitch: 0.7652, l_ankle_roll: 0.0173, r_hip_yaw: -0.0268, r_hip_roll: 0.1623, r_hip_pitch: 0.7657, r_knee: 0.522, r_ankle_pitch: -0.1428,
    r_ankle_roll: -0.0842}
- beat: 1.25
  pose: {head_pan: -0.0936, head_tilt: -0.0541, l_shoulder_pitch: 0.3167, l_shoulder_roll: 0.2186, l_elbow: 0.9824, r_shoulder_pitch: 0.181, r_shoulder_roll: -0.6186, r_elbow: 1.705, l_hip_yaw: -0.0282,
    l_hip_roll: 0.055, l_hip_pitch: 0.0901, l_knee: 0.7615, l_ankle_pitch: 0.7656, l_ankle_roll: 0.0194, r_hip_yaw: -0.0185, r_hip_roll: 0.1565, r_hip_pitch: 0.7641, r_knee: 0.5249, r_ankle_pitch: -0.144,
    r_ankle_roll: -0.0826}
- beat: 1.375
  pose: {head_pan: -0.0969, head_tilt: -0.072, l_shoulder_pitch: 0.3657, l_shoulder_roll: 0.2157, l_elbow: 1.0994, r_shoulder_pitch: 0.3078, r_shoulder_roll: -0.5697, r_elbow: 1.731, l_hip_yaw: -0.0191,
    l_hip_roll: 0.0484, l_hip_pitch: 0.0834, l_knee: 0.7607, l_ankle_pitch: 0.7659, l_ankle_roll: 0.0211, r_hip_yaw: -0.0099, r_hip_roll: 0.1503, r_hip_pitch: 0.7628, r_knee: 0.5275, r_ankle_pitch: -0.1459,
    r_ankle_roll: -0.0812}
- beat: 1.5
  pose: {head_pan: -0.0988, head_tilt: -0.0888, l_shoulder_pitch: 0.4471, l_shoulder_roll: 0.1988, l_elbow: 1.2254, r_shoulder_pitch: 0.4352, r_shoulder_roll: -0.4653, r_elbow: 1.6776, l_hip_yaw: -0.0107,
    l_hip_roll: 0.0418, l_hip_pitch: 0.0794, l_knee: 0.762, l_ankle_pitch: 0.7662, l_ankle_roll: 0.0226, r_hip_yaw: -0.0021, r_hip_roll: 0.1441, r_hip_pitch: 0.7621, r_knee: 0.5283, r_ankle_pitch: -0.1494,
    r_ankle_roll: -0.0801}
- beat: 1.625
  pose: {head_pan: -0.1017, head_tilt: -0.102, l_shoulder_pitch: 0.5528, l_shoulder_roll: 0.1691, l_elbow: 1.3518, r_shoulder_pitch: 0.5626, r_shoulder_roll: -0.3426, r_elbow: 1.5768, l_hip_yaw: -0.0021,
    l_hip_roll: 0.0365, l_hip_pitch: 0.0792, l_knee: 0.7665, l_ankle_pitch: 0.7673, l_ankle_roll: 0.0236, r_hip_yaw: 0.0062, r_hip_roll: 0.1391, r_hip_pitch: 0.7624, r_knee: 0.5265, r_ankle_pitch: -0.1551,
    r_ankle_roll: -0.0793}
- beat: 1.75
  pose: {head_pan: -0.1064, head_tilt: -0.111, l_shoulder_pitch: 0.6688, l_shoulder_roll: 0.1312, l_elbow: 1.4701, r_shoulder_pitch: 0.69, r_shoulder_roll: -0.2156, r_elbow: 1.4539, l_hip_yaw: 0.0095, l_hip_roll: 0.0327,
    l_hip_pitch: 0.0825, l_knee: 0.7739, l_ankle_pitch: 0.77, l_ankle_roll: 0.0241, r_hip_yaw: 0.0177, r_hip_roll: 0.1355, r_hip_pitch: 0.7646, r_knee: 0.5219, r_ankle_pitch: -0.1633, r_ankle_roll: -0.0791}
- beat: 1.875
  pose: {head_pan: -0.1119, head_tilt: -0.1172, l_shoulder_pitch: 0.7731, l_shoulder_roll: 0.0951, l_elbow: 1.5623, r_shoulder_pitch: 0.8174, r_shoulder_roll: -0.0887, r_elbow: 1.327, l_hip_yaw: 0.025,
    l_hip_roll: 0.0296, l_hip_pitch: 0.0863, l_knee: 0.7815, l_ankle_pitch: 0.7737, l_ankle_roll: 0.024, r_hip_yaw: 0.0331, r_hip_roll: 0.1326, r_hip_pitch: 0.7682, r_knee: 0.5166, r_ankle_pitch: -0.1724,
    r_ankle_roll: -0.0794}
- beat: 2
  pose: {head_pan: -0.117, head_tilt: -0.1211, l_shoulder_pitch: 0.8461, l_shoulder_roll: 0.069, l_elbow: 1.6041, r_shoulder_pitch: 0.9448, r_shoulder_roll: 0.0319, r_elbow: 1.1998, l_hip_yaw: 0.0422, l_hip_roll: 0.0268,
    l_hip_pitch: 0.0876, l_knee: 0.7869, l_ankle_pitch: 0.7774, l_ankle_roll: 0.0236, r_hip_yaw: 0.0504, r_hip_roll: 0.1299, r_hip_pitch: 0.7717, r_knee: 0.5128, r_ankle_pitch: -0.1801, r_ankle_roll: -0.0798}
- beat: 2.125
  pose: {head_pan: -0.1208, head_tilt: -0.1231, l_shoulder_pitch: 0.8862, l_shoulder_roll: 0.0561, l_elbow: 1.6105, r_shoulder_pitch: 1.0721, r_shoulder_roll: 0.1293, r_elbow: 1.0746, l_hip_yaw: 0.0582,
    l_hip_roll: 0.0246, l_hip_pitch: 0.0865, l_knee: 0.7901, l_ankle_pitch: 0.7807, l_ankle_roll: 0.0229, r_hip_yaw: 0.0662, r_hip_roll: 0.1276, r_hip_pitch: 0.7743, r_knee: 0.5107, r_ankle_pitch: -0.1859,
    r_ankle_roll: -0.0804}
- beat: 2.25
  pose: {head_pan: -0.1225, head_tilt: -0.1242, l_shoulder_pitch: 0.8966, l_shoulder_roll: 0.0568, l_elbow: 1.6151, r_shoulder_pitch: 1.1994, r_shoulder_roll: 0.1814, r_elbow: 0.9624, l_hip_yaw: 0.0709,
    l_hip_roll: 0.0239, l_hip_pitch: 0.0841, l_knee: 0.792, l_ankle_pitch: 0.7836, l_ankle_roll: 0.0222, r_hip_yaw: 0.0788, r_hip_roll: 0.1268, r_hip_pitch: 0.7754, r_knee: 0.5097, r_ankle_pitch: -0.1894,
    r_ankle_roll: -0.0809}
- beat: 2.375
  pose: {head_pan: -0.1218, head_tilt: -0.1264, l_shoulder_pitch: 0.8851, l_shoulder_roll: 0.0639, l_elbow: 1.632, r_shoulder_pitch: 1.3245, r_shoulder_roll: 0.1972, r_elbow: 0.8825, l_hip_yaw: 0.0786,
    l_hip_roll: 0.0246, l_hip_pitch: 0.0788, l_knee: 0.7912, l_ankle_pitch: 0.7854, l_ankle_roll: 0.0216, r_hip_yaw: 0.0862, r_hip_roll: 0.1273, r_hip_pitch: 0.7743, r_knee: 0.5111, r_ankle_pitch: -0.1895,
    r_ankle_roll: -0.0814}
- beat: 2.5
  pose: {head_pan: -0.1195, head_tilt: -0.1301, l_shoulder_pitch: 0.8649, l_shoulder_roll: 0.0702, l_elbow: 1.6507, r_shoulder_pitch: 1.4363, r_shoulder_roll: 0.1998, r_elbow: 0.8408, l_hip_yaw: 0.0796,
    l_hip_roll: 0.0265, l_hip_pitch: 0.0709, l_knee: 0.7874, l_ankle_pitch: 0.7857, l_ankle_roll: 0.0206, r_hip_yaw: 0.0868, r_hip_roll: 0.1292, r_hip_pitch: 0.7707, r_knee: 0.5153, r_ankle_pitch: -0.1856,
    r_ankle_roll: -0.0823}
- beat: 2.625
  pose: {head_pan: -0.1167, head_tilt: -0.1337, l_shoulder_pitch: 0.8488, l_shoulder_roll: 0.0758, l_elbow: 1.6632, r_shoulder_pitch: 1.5121, r_shoulder_roll: 0.2, r_elbow: 0.8227, l_hip_yaw: 0.0747, l_hip_roll: 0.0299,
    l_hip_pitch: 0.0648, l_knee: 0.7843, l_ankle_pitch: 0.7851, l_ankle_roll: 0.019, r_hip_yaw: 0.0815, r_hip_roll: 0.1326, r_hip_pitch: 0.7661, r_knee: 0.519, r_ankle_pitch: -0.1808, r_ankle_roll: -0.0839}
- beat: 2.75
  pose: {head_pan: -0.1139, head_tilt: -0.1359, l_shoulder_pitch: 0.8416, l_shoulder_roll: 0.0829, l_elbow: 1.6729, r_shoulder_pitch: 1.5471, r_shoulder_roll: 0.2, r_elbow: 0.8151, l_hip_yaw: 0.0662, l_hip_roll: 0.0334,
    l_hip_pitch: 0.0635, l_knee: 0.7836, l_ankle_pitch: 0.7842, l_ankle_roll: 0.0174, r_hip_yaw: 0.0729, r_hip_roll: 0.1362, r_hip_pitch: 0.7627, r_knee: 0.5206, r_ankle_pitch: -0.1774, r_ankle_roll: -0.0856}
- beat: 2.875
  pose: {head_pan: -0.1111, head_tilt: -0.1374, l_shoulder_pitch: 0.8413, l_shoulder_roll: 0.09, l_elbow: 1.684, r_shoulder_pitch: 1.5585, r_shoulder_roll: 0.2, r_elbow: 0.815, l_hip_yaw: 0.055, l_hip_roll: 0.0352,
    l_hip_pitch: 0.0658, l_knee: 0.7837, l_ankle_pitch: 0.7821, l_ankle_roll: 0.0164, r_hip_yaw: 0.0617, r_hip_roll: 0.1381, r_hip_pitch: 0.7608, r_knee: 0.5211, r_ankle_pitch: -0.1749, r_ankle_roll: -0.0867}
- beat: 3
  pose: {head_pan: -0.109, head_tilt: -0.1402, l_shoulder_pitch: 0.8421, l_shoulder_roll: 0.0946, l_elbow: 1.6955, r_shoulder_pitch: 1.5646, r_shoulder_roll: 0.2, r_elbow: 0.8196, l_hip_yaw: 0.0406, l_hip_roll: 0.0352,
    l_hip_pitch: 0.0675, l_knee: 0.7818, l_ankle_pitch: 0.7784, l_ankle_roll: 0.016, r_hip_yaw: 0.0473, r_hip_roll: 0.1382, r_hip_pitch: 0.7589, r_knee: 0.523, r_ankle_pitch: -0.1711, r_ankle_roll: -0.0872}
- beat: 3.125
  pose: {head_pan: -0.1078, head_tilt: -0.1442, l_shoulder_pitch: 0.8419, l_shoulder_roll: 0.0963, l_elbow: 1.7041, r_shoulder_pitch: 1.5695, r_shoulder_roll: 0.2, r_elbow: 0.8257, l_hip_yaw: 0.0213, l_hip_roll: 0.0337,
    l_hip_pitch: 0.0665, l_knee: 0.7764, l_ankle_pitch: 0.7726, l_ankle_roll: 0.0161, r_hip_yaw: 0.0278, r_hip_roll: 0.1368, r_hip_pitch: 0.7555, r_knee: 0.5281, r_ankle_pitch: -0.1642, r_ankle_roll: -0.0872}
- beat: 3.25
  pose: {head_pan: -0.1071, head_tilt: -0.1471, l_shoulder_pitch: 0.8432, l_shoulder_roll: 0.0962, l_elbow: 1.7088, r_shoulder_pitch: 1.5756, r_shoulder_roll: 0.2, r_elbow: 0.8296, l_hip_yaw: -0.0023, l_hip_roll: 0.031,
    l_hip_pitch: 0.0649, l_knee: 0.7692, l_ankle_pitch: 0.7651, l_ankle_roll: 0.0165, r_hip_yaw: 0.004, r_hip_roll: 0.134, r_hip_pitch: 0.7516, r_knee: 0.5346, r_ankle_pitch: -0.1556, r_ankle_roll: -0.0867}
- beat: 3.375
  pose: {head_pan: -0.1064, head_tilt: -0.148, l_shoulder_pitch: 0.8484, l_shoulder_roll: 0.0937, l_elbow: 1.7107, r_shoulder_pitch: 1.5832, r_shoulder_roll: 0.2, r_elbow: 0.8322, l_hip_yaw: -0.0308, l_hip_roll: 0.0276,
    l_hip_pitch: 0.0655, l_knee: 0.7618, l_ankle_pitch: 0.7561, l_ankle_roll: 0.017, r_hip_yaw: -0.0246, r_hip_roll: 0.1302, r_hip_pitch: 0.7481, r_knee: 0.5411, r_ankle_pitch: -0.1466, r_ankle_roll: -0.0858}
- beat: 3.5
  pose: {head_pan: -0.1053, head_tilt: -0.1481, l_shoulder_pitch: 0.8542, l_shoulder_roll: 0.091, l_elbow: 1.7128, r_shoulder_pitch: 1.5905, r_shoulder_roll: 0.2, r_elbow: 0.8364, l_hip_yaw: -0.0629, l_hip_roll: 0.0244,
    l_hip_pitch: 0.0683, l_knee: 0.755, l_ankle_pitch: 0.7464, l_ankle_roll: 0.0172, r_hip_yaw: -0.0568, r_hip_roll: 0.1264, r_hip_pitch: 0.7448, r_knee: 0.5472, r_ankle_pitch: -0.1375, r_ankle_roll: -0.0849}
- beat: 3.625
  pose: {head_pan: -0.104, head_tilt: -0.1475, l_shoulder_pitch: 0.8569, l_shoulder_roll: 0.0902, l_elbow: 1.7172, r_shoulder_pitch: 1.5956, r_shoulder_roll: 0.2, r_elbow: 0.8441, l_hip_yaw: -0.0984, l_hip_roll: 0.0232,
    l_hip_pitch: 0.0717, l_knee: 0.7489, l_ankle_pitch: 0.7366, l_ankle_roll: 0.0165, r_hip_yaw: -0.0923, r_hip_roll: 0.1237, r_hip_pitch: 0.7407, r_knee: 0.5533, r_ankle_pitch: -0.1276, r_ankle_roll: -0.0843}
- beat: 3.75
  pose: {head_pan: -0.103, head_tilt: -0.1469, l_shoulder_pitch: 0.8556, l_shoulder_roll: 0.0906, l_elbow: 1.7231, r_shoulder_pitch: 1.5976, r_shoulder_roll: 0.2, r_elbow: 0.8544, l_hip_yaw: -0.1347, l_hip_roll: 0.0243,
    l_hip_pitch: 0.0735, l_knee: 0.7434, l_ankle_pitch: 0.7278, l_ankle_roll: 0.0146, r_hip_yaw: -0.1289, r_hip_roll: 0.1231, r_hip_pitch: 0.7348, r_knee: 0.5599, r_ankle_pitch: -0.1166, r_ankle_roll: -0.0842}
- beat: 3.875
  pose: {head_pan: -0.1031, head_tilt: -0.1475, l_shoulder_pitch: 0.8502, l_shoulder_roll: 0.0929, l_elbow: 1.7288, r_shoulder_pitch: 1.5952, r_shoulder_roll: 0.2, r_elbow: 0.8656, l_hip_yaw: -0.17, l_hip_roll: 0.0299,
    l_hip_pitch: 0.072, l_knee: 0.7394, l_ankle_pitch: 0.7216, l_ankle_roll: 0.0111, r_hip_yaw: -0.1648, r_hip_roll: 0.1263, r_hip_pitch: 0.7255, r_knee: 0.5668, r_ankle_pitch: -0.1042, r_ankle_roll: -0.0854}
- beat: 4
  pose: {head_pan: -0.1038, head_tilt: -0.1487, l_shoulder_pitch: 0.8428, l_shoulder_roll: 0.0981, l_elbow: 1.7305, r_shoulder_pitch: 1.589, r_shoulder_roll: 0.2, r_elbow: 0.8736, l_hip_yaw: -0.2044, l_hip_roll: 0.0402,
    l_hip_pitch: 0.0678, l_knee: 0.7378, l_ankle_pitch: 0.7181, l_ankle_roll: 0.0057, r_hip_yaw: -0.1999, r_hip_roll: 0.1338, r_hip_pitch: 0.7128, r_knee: 0.5733, r_ankle_pitch: -0.091, r_ankle_roll: -0.088}
- beat: 4.125
  pose: {head_pan: -0.104, head_tilt: -0.1495, l_shoulder_pitch: 0.8356, l_shoulder_roll: 0.1019, l_elbow: 1.7242, r_shoulder_pitch: 1.5798, r_shoulder_roll: 0.2, r_elbow: 0.8753, l_hip_yaw: -0.2388, l_hip_roll: 0.0541,
    l_hip_pitch: 0.0626, l_knee: 0.7386, l_ankle_pitch: 0.7167, l_ankle_roll: -0.0012, r_hip_yaw: -0.235, r_hip_roll: 0.1442, r_hip_pitch: 0.6977, r_knee: 0.579, r_ankle_pitch: -0.0776, r_ankle_roll: -0.0914}
- beat: 4.25
  pose: {head_pan: -0.1034, head_tilt: -0.1501, l_shoulder_pitch: 0.8296, l_shoulder_roll: 0.0985, l_elbow: 1.7133, r_shoulder_pitch: 1.5717, r_shoulder_roll: 0.2, r_elbow: 0.8739, l_hip_yaw: -0.2726, l_hip_roll: 0.068,
    l_hip_pitch: 0.0604, l_knee: 0.7409, l_ankle_pitch: 0.7154, l_ankle_roll: -0.0081, r_hip_yaw: -0.2695, r_hip_roll: 0.1545, r_hip_pitch: 0.684, r_knee: 0.5825, r_ankle_pitch: -0.0662, r_ankle_roll: -0.0946}
- beat: 4.375
  pose: {head_pan: -0.1026, head_tilt: -0.1503, l_shoulder_pitch: 0.8247, l_shoulder_roll: 0.0883, l_elbow: 1.7016, r_shoulder_pitch: 1.5683, r_shoulder_roll: 0.2, r_elbow: 0.8732, l_hip_yaw: -0.3045, l_hip_roll: 0.0802,
    l_hip_pitch: 0.0642, l_knee: 0.7443, l_ankle_pitch: 0.713, l_ankle_roll: -0.0143, r_hip_yaw: -0.3018, r_hip_roll: 0.1627, r_hip_pitch: 0.6748, r_knee: 0.5829, r_ankle_pitch: -0.0587, r_ankle_roll: -0.0968}
- beat: 4.5
  pose: {head_pan: -0.1018, head_tilt: -0.1494, l_shoulder_pitch: 0.8214, l_shoulder_roll: 0.0764, l_elbow: 1.6895, r_shoulder_pitch: 1.5661, r_shoulder_roll: 0.2, r_elbow: 0.8736, l_hip_yaw: -0.335, l_hip_roll: 0.0905,
    l_hip_pitch: 0.0724, l_knee: 0.748, l_ankle_pitch: 0.7093, l_ankle_roll: -0.0197, r_hip_yaw: -0.3323, r_hip_roll: 0.1691, r_hip_pitch: 0.6694, r_knee: 0.5812, r_ankle_pitch: -0.0541, r_ankle_roll: -0.0983}
- beat: 4.625
  pose: {head_pan: -0.1005, head_tilt: -0.1472, l_shoulder_pitch: 0.8181, l_shoulder_roll: 0.068, l_elbow: 1.6791, r_shoulder_pitch: 1.5598, r_shoulder_roll: 0.2, r_elbow: 0.875, l_hip_yaw: -0.3634, l_hip_roll: 0.0981,
    l_hip_pitch: 0.0818, l_knee: 0.7502, l_ankle_pitch: 0.7044, l_ankle_roll: -0.0242, r_hip_yaw: -0.3606, r_hip_roll: 0.1727, r_hip_pitch: 0.6669, r_knee: 0.5796, r_ankle_pitch: -0.0507, r_ankle_roll: -0.0988}
- beat: 4.75
  pose: {head_pan: -0.0984, head_tilt: -0.1438, l_shoulder_pitch: 0.8138, l_shoulder_roll: 0.0675, l_elbow: 1.6752, r_shoulder_pitch: 1.5517, r_shoulder_roll: 0.2, r_elbow: 0.8779, l_hip_yaw: -0.3873, l_hip_roll: 0.1022,
    l_hip_pitch: 0.0908, l_knee: 0.7502, l_ankle_pitch: 0.6988, l_ankle_roll: -0.0272, r_hip_yaw: -0.3844, r_hip_roll: 0.1734, r_hip_pitch: 0.6669, r_knee: 0.5789, r_ankle_pitch: -0.0482, r_ankle_roll: -0.0984}
- beat: 4.875
  pose: {head_pan: -0.0966, head_tilt: -0.1394, l_shoulder_pitch: 0.8115, l_shoulder_roll: 0.0743, l_elbow: 1.6779, r_shoulder_pitch: 1.5477, r_shoulder_roll: 0.2, r_elbow: 0.8797, l_hip_yaw: -0.4054, l_hip_roll: 0.1031,
    l_hip_pitch: 0.0987, l_knee: 0.7485, l_ankle_pitch: 0.693, l_ankle_roll: -0.0288, r_hip_yaw: -0.4024, r_hip_roll: 0.1717, r_hip_pitch: 0.6689, r_knee: 0.5788, r_ankle_pitch: -0.0466, r_ankle_roll: -0.0974}
- beat: 5
  pose: {head_pan: -0.0958, head_tilt: -0.1351, l_shoulder_pitch: 0.8136, l_shoulder_roll: 0.0824, l_elbow: 1.6839, r_shoulder_pitch: 1.5496, r_shoulder_roll: 0.2, r_elbow: 0.8777, l_hip_yaw: -0.4183, l_hip_roll: 0.1008,
    l_hip_pitch: 0.1056, l_knee: 0.7454, l_ankle_pitch: 0.687, l_ankle_roll: -0.0289, r_hip_yaw: -0.4151, r_hip_roll: 0.1675, r_hip_pitch: 0.6729, r_knee: 0.5792, r_ankle_pitch: -0.046, r_ankle_roll: -0.0957}
- beat: 5.125
  pose: {head_pan: -0.0956, head_tilt: -0.132, l_shoulder_pitch: 0.8175, l_shoulder_roll: 0.0875, l_elbow: 1.6909, r_shoulder_pitch: 1.554, r_shoulder_roll: 0.2, r_elbow: 0.8741, l_hip_yaw: -0.427, l_hip_roll: 0.095,
    l_hip_pitch: 0.1121, l_knee: 0.741, l_ankle_pitch: 0.6807, l_ankle_roll: -0.0274, r_hip_yaw: -0.4235, r_hip_roll: 0.1606, r_hip_pitch: 0.6789, r_knee: 0.5801, r_ankle_pitch: -0.0465, r_ankle_roll: -0.0931}
- beat: 5.25
  pose: {head_pan: -0.0958, head_tilt: -0.131, l_shoulder_pitch: 0.8209, l_shoulder_roll: 0.0925, l_elbow: 1.6981, r_shoulder_pitch: 1.5582, r_shoulder_roll: 0.2, r_elbow: 0.8732, l_hip_yaw: -0.4296, l_hip_roll: 0.0871,
    l_hip_pitch: 0.1172, l_knee: 0.7361, l_ankle_pitch: 0.6752, l_ankle_roll: -0.0247, r_hip_yaw: -0.4259, r_hip_roll: 0.1526, r_hip_pitch: 0.6858, r_knee: 0.5811, r_ankle_pitch: -0.0479, r_ankle_roll: -0.0903}
- beat: 5.375
  pose: {head_pan: -0.0962, head_tilt: -0.1316, l_shoulder_pitch: 0.8266, l_shoulder_roll: 0.1021, l_elbow: 1.7037, r_shoulder_pitch: 1.5634, r_shoulder_roll: 0.2, r_elbow: 0.8751, l_hip_yaw: -0.4254, l_hip_roll: 0.0815,
    l_hip_pitch: 0.1198, l_knee: 0.7337, l_ankle_pitch: 0.6731, l_ankle_roll: -0.0225, r_hip_yaw: -0.4214, r_hip_roll: 0.1478, r_hip_pitch: 0.6908, r_knee: 0.5809, r_ankle_pitch: -0.0502, r_ankle_roll: -0.0889}
- beat: 5.5
  pose: {head_pan: -0.0966, head_tilt: -0.1335, l_shoulder_pitch: 0.8371, l_shoulder_roll: 0.1161, l_elbow: 1.7059, r_shoulder_pitch: 1.5709, r_shoulder_roll: 0.2, r_elbow: 0.8771, l_hip_yaw: -0.4116, l_hip_roll: 0.0829,
    l_hip_pitch: 0.1191, l_knee: 0.7372, l_ankle_pitch: 0.6773, l_ankle_roll: -0.0223, r_hip_yaw: -0.4076, r_hip_roll: 0.1512, r_hip_pitch: 0.6914, r_knee: 0.5777, r_ankle_pitch: -0.0541, r_ankle_roll: -0.0907}
- beat: 5.625
  pose: {head_pan: -0.0966, head_tilt: -0.1354, l_shoulder_pitch: 0.847, l_shoulder_roll: 0.1296, l_elbow: 1.706, r_shoulder_pitch: 1.5764, r_shoulder_roll: 0.2, r_elbow: 0.8775, l_hip_yaw: -0.3894, l_hip_roll: 0.0896,
    l_hip_pitch: 0.1156, l_knee: 0.7455, l_ankle_pitch: 0.6867, l_ankle_roll: -0.0235, r_hip_yaw: -0.3854, r_hip_roll: 0.1609, r_hip_pitch: 0.6889, r_knee: 0.5721, r_ankle_pitch: -0.0594, r_ankle_roll: -0.0949}
- beat: 5.75
  pose: {head_pan: -0.0957, head_tilt: -0.136, l_shoulder_pitch: 0.8503, l_shoulder_roll: 0.1397, l_elbow: 1.7048, r_shoulder_pitch: 1.5755, r_shoulder_roll: 0.2, r_elbow: 0.8764, l_hip_yaw: -0.3564, l_hip_roll: 0.0991,
    l_hip_pitch: 0.1096, l_knee: 0.7573, l_ankle_pitch: 0.7008, l_ankle_roll: -0.0252, r_hip_yaw: -0.3523, r_hip_roll: 0.1744, r_hip_pitch: 0.6852, r_knee: 0.5647, r_ankle_pitch: -0.0669, r_ankle_roll: -0.1006}
- beat: 5.875
  pose: {head_pan: -0.0945, head_tilt: -0.1345, l_shoulder_pitch: 0.8497, l_shoulder_roll: 0.147, l_elbow: 1.7014, r_shoulder_pitch: 1.5722, r_shoulder_roll: 0.2, r_elbow: 0.8734, l_hip_yaw: -0.315, l_hip_roll: 0.1076,
    l_hip_pitch: 0.1042, l_knee: 0.7705, l_ankle_pitch: 0.7166, l_ankle_roll: -0.0261, r_hip_yaw: -0.3109, r_hip_roll: 0.1877, r_hip_pitch: 0.6839, r_knee: 0.5557, r_ankle_pitch: -0.0773, r_ankle_roll: -0.1062}
- beat: 6
  pose: {head_pan: -0.0934, head_tilt: -0.1312, l_shoulder_pitch: 0.8515, l_shoulder_roll: 0.1516, l_elbow: 1.6917, r_shoulder_pitch: 1.5704, r_shoulder_roll: 0.2, r_elbow: 0.8658, l_hip_yaw: -0.2662, l_hip_roll: 0.1114,
    l_hip_pitch: 0.1019, l_knee: 0.7833, l_ankle_pitch: 0.7318, l_ankle_roll: -0.025, r_hip_yaw: -0.2618, r_hip_roll: 0.1966, r_hip_pitch: 0.6882, r_knee: 0.5455, r_ankle_pitch: -0.0916, r_ankle_roll: -0.1102}
- beat: 6.125
  pose: {head_pan: -0.0929, head_tilt: -0.1286, l_shoulder_pitch: 0.8592, l_shoulder_roll: 0.1542, l_elbow: 1.6746, r_shoulder_pitch: 1.5696, r_shoulder_roll: 0.2, r_elbow: 0.8546, l_hip_yaw: -0.2149, l_hip_roll: 0.1092,
    l_hip_pitch: 0.1023, l_knee: 0.7937, l_ankle_pitch: 0.7446, l_ankle_roll: -0.0217, r_hip_yaw: -0.2099, r_hip_roll: 0.1993, r_hip_pitch: 0.6974, r_knee: 0.5354, r_ankle_pitch: -0.108, r_ankle_roll: -0.1119}
- beat: 6.25
  pose: {head_pan: -0.0933, head_tilt: -0.128, l_shoulder_pitch: 0.8706, l_shoulder_roll: 0.1555, l_elbow: 1.6521, r_shoulder_pitch: 1.5673, r_shoulder_roll: 0.2, r_elbow: 0.844, l_hip_yaw: -0.1648, l_hip_roll: 0.1003,
    l_hip_pitch: 0.1039, l_knee: 0.8001, l_ankle_pitch: 0.7541, l_ankle_roll: -0.0162, r_hip_yaw: -0.1592, r_hip_roll: 0.1945, r_hip_pitch: 0.7103, r_knee: 0.527, r_ankle_pitch: -0.1246, r_ankle_roll: -0.1106}
- beat: 6.375
  pose: {head_pan: -0.0944, head_tilt: -0.1284, l_shoulder_pitch: 0.8794, l_shoulder_roll: 0.157, l_elbow: 1.6308, r_shoulder_pitch: 1.5643, r_shoulder_roll: 0.2, r_elbow: 0.8354, l_hip_yaw: -0.1166, l_hip_roll: 0.0865,
    l_hip_pitch: 0.1042, l_knee: 0.8023, l_ankle_pitch: 0.7609, l_ankle_roll: -0.0091, r_hip_yaw: -0.1104, r_hip_roll: 0.1842, r_hip_pitch: 0.7245, r_knee: 0.5209, r_ankle_pitch: -0.14, r_ankle_roll: -0.107}
- beat: 6.5
  pose: {head_pan: -0.096, head_tilt: -0.129, l_shoulder_pitch: 0.8853, l_shoulder_roll: 0.1586, l_elbow: 1.614, r_shoulder_pitch: 1.5648, r_shoulder_roll: 0.2, r_elbow: 0.828, l_hip_yaw: -0.0702, l_hip_roll: 0.07,
    l_hip_pitch: 0.1025, l_knee: 0.8013, l_ankle_pitch: 0.766, l_ankle_roll: -0.0013, r_hip_yaw: -0.0634, r_hip_roll: 0.1702, r_hip_pitch: 0.7388, r_knee: 0.5169, r_ankle_pitch: -0.1539, r_ankle_roll: -0.1017}
- beat: 6.625
  pose: {head_pan: -0.0982, head_tilt: -0.1297, l_shoulder_pitch: 0.8935, l_shoulder_roll: 0.1591, l_elbow: 1.6001, r_shoulder_pitch: 1.5702, r_shoulder_roll: 0.2, r_elbow: 0.8214, l_hip_yaw: -0.0259, l_hip_roll: 0.0536,
    l_hip_pitch: 0.1006, l_knee: 0.7998, l_ankle_pitch: 0.7708, l_ankle_roll: 0.0062, r_hip_yaw: -0.0185, r_hip_roll: 0.1555, r_hip_pitch: 0.7526, r_knee: 0.513, r_ankle_pitch: -0.1672, r_ankle_roll: -0.0959}
- beat: 6.75
  pose: {head_pan: -0.1007, head_tilt: -0.1307, l_shoulder_pitch: 0.9066, l_shoulder_roll: 0.1599, l_elbow: 1.5882, r_shoulder_pitch: 1.5783, r_shoulder_roll: 0.2, r_elbow: 0.8174, l_hip_yaw: 0.0147, l_hip_roll: 0.0393,
    l_hip_pitch: 0.1001, l_knee: 0.7996, l_ankle_pitch: 0.7756, l_ankle_roll: 0.0127, r_hip_yaw: 0.0226, r_hip_roll: 0.142, r_hip_pitch: 0.7655, r_knee: 0.5086, r_ankle_pitch: -0.1801, r_ankle_roll: -0.0904}
- beat: 6.875
  pose: {head_pan: -0.1024, head_tilt: -0.1324, l_shoulder_pitch: 0.9205, l_shoulder_roll: 0.163, l_elbow: 1.5789, r_shoulder_pitch: 1.5857, r_shoulder_roll: 0.2, r_elbow: 0.8163, l_hip_yaw: 0.0504, l_hip_roll: 0.0274,
    l_hip_pitch: 0.0988, l_knee: 0.7994, l_ankle_pitch: 0.7802, l_ankle_roll: 0.0179, r_hip_yaw: 0.0587, r_hip_roll: 0.1303, r_hip_pitch: 0.7763, r_knee: 0.505, r_ankle_pitch: -0.1911, r_ankle_roll: -0.0854}
- beat: 7
  pose: {head_pan: -0.1029, head_tilt: -0.1347, l_shoulder_pitch: 0.9292, l_shoulder_roll: 0.168, l_elbow: 1.5736, r_shoulder_pitch: 1.5893, r_shoulder_roll: 0.2, r_elbow: 0.8167, l_hip_yaw: 0.0813, l_hip_roll: 0.0175,
    l_hip_pitch: 0.0933, l_knee: 0.7966, l_ankle_pitch: 0.7839, l_ankle_roll: 0.0221, r_hip_yaw: 0.0896, r_hip_roll: 0.1201, r_hip_pitch: 0.7837, r_knee: 0.5043, r_ankle_pitch: -0.1983, r_ankle_roll: -0.0809}
- beat: 7.125
  pose: {head_pan: -0.1031, head_tilt: -0.1375, l_shoulder_pitch: 0.9287, l_shoulder_roll: 0.1723, l_elbow: 1.5734, r_shoulder_pitch: 1.5871, r_shoulder_roll: 0.2, r_elbow: 0.8179, l_hip_yaw: 0.1073, l_hip_roll: 0.0091,
    l_hip_pitch: 0.0829, l_knee: 0.7903, l_ankle_pitch: 0.7863, l_ankle_roll: 0.0256, r_hip_yaw: 0.1154, r_hip_roll: 0.1112, r_hip_pitch: 0.7878, r_knee: 0.5071, r_ankle_pitch: -0.2013, r_ankle_roll: -0.0768}
- beat: 7.25
  pose: {head_pan: -0.1035, head_tilt: -0.1412, l_shoulder_pitch: 0.9207, l_shoulder_roll: 0.1721, l_elbow: 1.5751, r_shoulder_pitch: 1.5804, r_shoulder_roll: 0.2, r_elbow: 0.8189, l_hip_yaw: 0.1279, l_hip_roll: 0.0017,
    l_hip_pitch: 0.0695, l_knee: 0.7812, l_ankle_pitch: 0.7871, l_ankle_roll: 0.0287, r_hip_yaw: 0.1356, r_hip_roll: 0.1031, r_hip_pitch: 0.7894, r_knee: 0.5127, r_ankle_pitch: -0.201, r_ankle_roll: -0.0731}
- beat: 7.375
  pose: {head_pan: -0.104, head_tilt: -0.1455, l_shoulder_pitch: 0.9107, l_shoulder_roll: 0.1657, l_elbow: 1.5752, r_shoulder_pitch: 1.5734, r_shoulder_roll: 0.2, r_elbow: 0.8195, l_hip_yaw: 0.1409, l_hip_roll: -0.006,
    l_hip_pitch: 0.056, l_knee: 0.7703, l_ankle_pitch: 0.7857, l_ankle_roll: 0.0318, r_hip_yaw: 0.1481, r_hip_roll: 0.095, r_hip_pitch: 0.7899, r_knee: 0.5201, r_ankle_pitch: -0.1981, r_ankle_roll: -0.0695}
- beat: 7.5
  pose: {head_pan: -0.1046, head_tilt: -0.1489, l_shoulder_pitch: 0.9047, l_shoulder_roll: 0.1568, l_elbow: 1.5735, r_shoulder_pitch: 1.5703, r_shoulder_roll: 0.2, r_elbow: 0.8205, l_hip_yaw: 0.1475, l_hip_roll: -0.0139,
    l_hip_pitch: 0.046, l_knee: 0.7602, l_ankle_pitch: 0.7828, l_ankle_roll: 0.0349, r_hip_yaw: 0.1544, r_hip_roll: 0.0869, r_hip_pitch: 0.7906, r_knee: 0.5268, r_ankle_pitch: -0.1949, r_ankle_roll: -0.0661}
- beat: 7.625
  pose: {head_pan: -0.1047, head_tilt: -0.15, l_shoulder_pitch: 0.9042, l_shoulder_roll: 0.149, l_elbow: 1.5712, r_shoulder_pitch: 1.571, r_shoulder_roll: 0.2, r_elbow: 0.8218, l_hip_yaw: 0.149, l_hip_roll: -0.0206,
    l_hip_pitch: 0.0412, l_knee: 0.7534, l_ankle_pitch: 0.7797, l_ankle_roll: 0.0375, r_hip_yaw: 0.1559, r_hip_roll: 0.0802, r_hip_pitch: 0.7918, r_knee: 0.5311, r_ankle_pitch: -0.1929, r_ankle_roll: -0.0635}
- beat: 7.75
  pose: {head_pan: -0.1039, head_tilt: -0.1497, l_shoulder_pitch: 0.9034, l_shoulder_roll: 0.1448, l_elbow: 1.5715, r_shoulder_pitch: 1.5719, r_shoulder_roll: 0.2, r_elbow: 0.8217, l_hip_yaw: 0.149, l_hip_roll: -0.0252,
    l_hip_pitch: 0.0386, l_knee: 0.7489, l_ankle_pitch: 0.7774, l_ankle_roll: 0.0393, r_hip_yaw: 0.1558, r_hip_roll: 0.0755, r_hip_pitch: 0.7928, r_knee: 0.5339, r_ankle_pitch: -0.1915, r_ankle_roll: -0.0617}
- beat: 7.875
  pose: {head_pan: -0.1023, head_tilt: -0.1475, l_shoulder_pitch: 0.8982, l_shoulder_roll: 0.1443, l_elbow: 1.5782, r_shoulder_pitch: 1.5738, r_shoulder_roll: 0.2, r_elbow: 0.8213, l_hip_yaw: 0.1496, l_hip_roll: -0.0273,
    l_hip_pitch: 0.0363, l_knee: 0.7461, l_ankle_pitch: 0.7763, l_ankle_roll: 0.0401, r_hip_yaw: 0.1564, r_hip_roll: 0.0734, r_hip_pitch: 0.7931, r_knee: 0.5359, r_ankle_pitch: -0.1904, r_ankle_roll: -0.0609}
- beat: 8
  pose: {head_pan: -0.1009, head_tilt: -0.1429, l_shoulder_pitch: 0.8933, l_shoulder_roll: 0.1443, l_elbow: 1.5887, r_shoulder_pitch: 1.579, r_shoulder_roll: 0.2, r_elbow: 0.8234, l_hip_yaw: 0.1511, l_hip_roll: -0.0277,
    l_hip_pitch: 0.0353, l_knee: 0.7452, l_ankle_pitch: 0.7764, l_ankle_roll: 0.0402, r_hip_yaw: 0.1579, r_hip_roll: 0.073, r_hip_pitch: 0.7933, r_knee: 0.5364, r_ankle_pitch: -0.1902, r_ankle_roll: -0.0607}
- beat: 8.125
  pose: {head_pan: -0.1004, head_tilt: -0.1363, l_shoulder_pitch: 0.895, l_shoulder_roll: 0.1449, l_elbow: 1.5986, r_shoulder_pitch: 1.5871, r_shoulder_roll: 0.2, r_elbow: 0.8285, l_hip_yaw: 0.1531, l_hip_roll: -0.0269,
    l_hip_pitch: 0.0385, l_knee: 0.7478, l_ankle_pitch: 0.7775, l_ankle_roll: 0.0399, r_hip_yaw: 0.16, r_hip_roll: 0.0737, r_hip_pitch: 0.7945, r_knee: 0.5336, r_ankle_pitch: -0.1925, r_ankle_roll: -0.0609}
- beat: 8.25
  pose: {head_pan: -0.1004, head_tilt: -0.1296, l_shoulder_pitch: 0.9012, l_shoulder_roll: 0.1477, l_elbow: 1.6056, r_shoulder_pitch: 1.5937, r_shoulder_roll: 0.2, r_elbow: 0.8344, l_hip_yaw: 0.1551, l_hip_roll: -0.0265,
    l_hip_pitch: 0.0453, l_knee: 0.7528, l_ankle_pitch: 0.779, l_ankle_roll: 0.0397, r_hip_yaw: 0.1623, r_hip_roll: 0.074, r_hip_pitch: 0.7971, r_knee: 0.5285, r_ankle_pitch: -0.1969, r_ankle_roll: -0.061}
- beat: 8.375
  pose: {head_pan: -0.1011, head_tilt: -0.1231, l_shoulder_pitch: 0.9056, l_shoulder_roll: 0.1518, l_elbow: 1.6097, r_shoulder_pitch: 1.5946, r_shoulder_roll: 0.2, r_elbow: 0.8401, l_hip_yaw: 0.1567, l_hip_roll: -0.0276,
    l_hip_pitch: 0.0535, l_knee: 0.7578, l_ankle_pitch: 0.78, l_ankle_roll: 0.0401, r_hip_yaw: 0.1643, r_hip_roll: 0.0727, r_hip_pitch: 0.8008, r_knee: 0.5231, r_ankle_pitch: -0.2018, r_ankle_roll: -0.0605}
- beat: 8.5
  pose: {head_pan: -0.1025, head_tilt: -0.1176, l_shoulder_pitch: 0.9051, l_shoulder_roll: 0.1541, l_elbow: 1.6127, r_shoulder_pitch: 1.5906, r_shoulder_roll: 0.2, r_elbow: 0.8446, l_hip_yaw: 0.1576, l_hip_roll: -0.0294,
    l_hip_pitch: 0.0605, l_knee: 0.7616, l_ankle_pitch: 0.7804, l_ankle_roll: 0.0408, r_hip_yaw: 0.1655, r_hip_roll: 0.0709, r_hip_pitch: 0.8042, r_knee: 0.5189, r_ankle_pitch: -0.2058, r_ankle_roll: -0.0598}
- beat: 8.625
  pose: {head_pan: -0.1045, head_tilt: -0.115, l_shoulder_pitch: 0.8998, l_shoulder_roll: 0.1534, l_elbow: 1.6162, r_shoulder_pitch: 1.5844, r_shoulder_roll: 0.2, r_elbow: 0.8467, l_hip_yaw: 0.1581, l_hip_roll: -0.0297,
    l_hip_pitch: 0.0656, l_knee: 0.7649, l_ankle_pitch: 0.7811, l_ankle_roll: 0.0409, r_hip_yaw: 0.1663, r_hip_roll: 0.0705, r_hip_pitch: 0.8063, r_knee: 0.5157, r_ankle_pitch: -0.2087, r_ankle_roll: -0.0597}
- beat: 8.75
  pose: {head_pan: -0.1065, head_tilt: -0.1164, l_shoulder_pitch: 0.8878, l_shoulder_roll: 0.1509, l_elbow: 1.6239, r_shoulder_pitch: 1.5766, r_shoulder_roll: 0.2, r_elbow: 0.849, l_hip_yaw: 0.159, l_hip_roll: -0.0284,
    l_hip_pitch: 0.0682, l_knee: 0.7676, l_ankle_pitch: 0.7823, l_ankle_roll: 0.0405, r_hip_yaw: 0.1674, r_hip_roll: 0.0718, r_hip_pitch: 0.807, r_knee: 0.5136, r_ankle_pitch: -0.2103, r_ankle_roll: -0.06}
- beat: 8.875
  pose: {head_pan: -0.1078, head_tilt: -0.1221, l_shoulder_pitch: 0.8647, l_shoulder_roll: 0.1496, l_elbow: 1.6414, r_shoulder_pitch: 1.5646, r_shoulder_roll: 0.2, r_elbow: 0.8547, l_hip_yaw: 0.1624, l_hip_roll: -0.0253,
    l_hip_pitch: 0.0661, l_knee: 0.7683, l_ankle_pitch: 0.7842, l_ankle_roll: 0.0394, r_hip_yaw: 0.1706, r_hip_roll: 0.0747, r_hip_pitch: 0.8058, r_knee: 0.5137, r_ankle_pitch: -0.21, r_ankle_roll: -0.0609}
- beat: 9
  pose: {head_pan: -0.1087, head_tilt: -0.1298, l_shoulder_pitch: 0.8352, l_shoulder_roll: 0.1525, l_elbow: 1.668, r_shoulder_pitch: 1.5521, r_shoulder_roll: 0.2, r_elbow: 0.8611, l_hip_yaw: 0.1691, l_hip_roll: -0.0202,
    l_hip_pitch: 0.0616, l_knee: 0.769, l_ankle_pitch: 0.7874, l_ankle_roll: 0.0375, r_hip_yaw: 0.1771, r_hip_roll: 0.0794, r_hip_pitch: 0.8037, r_knee: 0.514, r_ankle_pitch: -0.2095, r_ankle_roll: -0.0624}
- beat: 9.125
  pose: {head_pan: -0.1099, head_tilt: -0.1353, l_shoulder_pitch: 0.8119, l_shoulder_roll: 0.1566, l_elbow: 1.696, r_shoulder_pitch: 1.5473, r_shoulder_roll: 0.2, r_elbow: 0.8627, l_hip_yaw: 0.1772, l_hip_roll: -0.0143,
    l_hip_pitch: 0.0604, l_knee: 0.7728, l_ankle_pitch: 0.7918, l_ankle_roll: 0.0353, r_hip_yaw: 0.1851, r_hip_roll: 0.0848, r_hip_pitch: 0.8027, r_knee: 0.5118, r_ankle_pitch: -0.2112, r_ankle_roll: -0.0641}
- beat: 9.25
  pose: {head_pan: -0.1117, head_tilt: -0.1385, l_shoulder_pitch: 0.8006, l_shoulder_roll: 0.1568, l_elbow: 1.7195, r_shoulder_pitch: 1.5518, r_shoulder_roll: 0.2, r_elbow: 0.8601, l_hip_yaw: 0.1844, l_hip_roll: -0.01,
    l_hip_pitch: 0.0632, l_knee: 0.7784, l_ankle_pitch: 0.796, l_ankle_roll: 0.0337, r_hip_yaw: 0.1925, r_hip_roll: 0.0886, r_hip_pitch: 0.8036, r_knee: 0.5077, r_ankle_pitch: -0.2147, r_ankle_roll: -0.0652}
- beat: 9.375
  pose: {head_pan: -0.1137, head_tilt: -0.1432, l_shoulder_pitch: 0.797, l_shoulder_roll: 0.153, l_elbow: 1.7367, r_shoulder_pitch: 1.5603, r_shoulder_roll: 0.2, r_elbow: 0.8578, l_hip_yaw: 0.1903, l_hip_roll: -0.0078,
    l_hip_pitch: 0.0649, l_knee: 0.7819, l_ankle_pitch: 0.7987, l_ankle_roll: 0.033, r_hip_yaw: 0.1983, r_hip_roll: 0.0903, r_hip_pitch: 0.8046, r_knee: 0.5051, r_ankle_pitch: -0.2173, r_ankle_roll: -0.0655}
- beat: 9.5
  pose: {head_pan: -0.1158, head_tilt: -0.1515, l_shoulder_pitch: 0.7977, l_shoulder_roll: 0.1501, l_elbow: 1.7462, r_shoulder_pitch: 1.57, r_shoulder_roll: 0.2, r_elbow: 0.8569, l_hip_yaw: 0.1942, l_hip_roll: -0.007,
    l_hip_pitch: 0.0618, l_knee: 0.7809, l_ankle_pitch: 0.7997, l_ankle_roll: 0.0328, r_hip_yaw: 0.2021, r_hip_roll: 0.0909, r_hip_pitch: 0.804, r_knee: 0.5062, r_ankle_pitch: -0.2168, r_ankle_roll: -0.0654}
- beat: 9.625
  pose: {head_pan: -0.1176, head_tilt: -0.1601, l_shoulder_pitch: 0.8036, l_shoulder_roll: 0.1513, l_elbow: 1.749, r_shoulder_pitch: 1.5813, r_shoulder_roll: 0.2, r_elbow: 0.8565, l_hip_yaw: 0.1962, l_hip_roll: -0.0073,
    l_hip_pitch: 0.0556, l_knee: 0.7768, l_ankle_pitch: 0.7992, l_ankle_roll: 0.0329, r_hip_yaw: 0.2039, r_hip_roll: 0.0905, r_hip_pitch: 0.8023, r_knee: 0.5097, r_ankle_pitch: -0.2142, r_ankle_roll: -0.0652}
- beat: 9.75
  pose: {head_pan: -0.1188, head_tilt: -0.1654, l_shoulder_pitch: 0.815, l_shoulder_roll: 0.1533, l_elbow: 1.7482, r_shoulder_pitch: 1.5931, r_shoulder_roll: 0.2, r_elbow: 0.8576, l_hip_yaw: 0.196, l_hip_roll: -0.0094,
    l_hip_pitch: 0.0493, l_knee: 0.7711, l_ankle_pitch: 0.7972, l_ankle_roll: 0.0336, r_hip_yaw: 0.2035, r_hip_roll: 0.0884, r_hip_pitch: 0.8008, r_knee: 0.5142, r_ankle_pitch: -0.2109, r_ankle_roll: -0.0645}
- beat: 9.875
  pose: {head_pan: -0.1194, head_tilt: -0.1684, l_shoulder_pitch: 0.8263, l_shoulder_roll: 0.1513, l_elbow: 1.748, r_shoulder_pitch: 1.6029, r_shoulder_roll: 0.2, r_elbow: 0.8608, l_hip_yaw: 0.1935, l_hip_roll: -0.0123,
    l_hip_pitch: 0.0444, l_knee: 0.7655, l_ankle_pitch: 0.7946, l_ankle_roll: 0.0347, r_hip_yaw: 0.2007, r_hip_roll: 0.0857, r_hip_pitch: 0.7997, r_knee: 0.5185, r_ankle_pitch: -0.2075, r_ankle_roll: -0.0636}
- beat: 10
  pose: {head_pan: -0.1194, head_tilt: -0.1706, l_shoulder_pitch: 0.8329, l_shoulder_roll: 0.1452, l_elbow: 1.7491, r_shoulder_pitch: 1.6096, r_shoulder_roll: 0.2, r_elbow: 0.8647, l_hip_yaw: 0.1866, l_hip_roll: -0.0141,
    l_hip_pitch: 0.041, l_knee: 0.7608, l_ankle_pitch: 0.7915, l_ankle_roll: 0.0354, r_hip_yaw: 0.1937, r_hip_roll: 0.0844, r_hip_pitch: 0.7979, r_knee: 0.5224, r_ankle_pitch: -0.2035, r_ankle_roll: -0.0633}
- beat: 10.125
  pose: {head_pan: -0.1188, head_tilt: -0.1724, l_shoulder_pitch: 0.8349, l_shoulder_roll: 0.1382, l_elbow: 1.7487, r_shoulder_pitch: 1.6127, r_shoulder_roll: 0.2, r_elbow: 0.8661, l_hip_yaw: 0.1741, l_hip_roll: -0.0141,
    l_hip_pitch: 0.0371, l_knee: 0.7559, l_ankle_pitch: 0.7878, l_ankle_roll: 0.0355, r_hip_yaw: 0.181, r_hip_roll: 0.0851, r_hip_pitch: 0.7942, r_knee: 0.5275, r_ankle_pitch: -0.1974, r_ankle_roll: -0.064}
- beat: 10.25
  pose: {head_pan: -0.1172, head_tilt: -0.1742, l_shoulder_pitch: 0.8315, l_shoulder_roll: 0.1309, l_elbow: 1.7452, r_shoulder_pitch: 1.6085, r_shoulder_roll: 0.2, r_elbow: 0.8648, l_hip_yaw: 0.1522, l_hip_roll: -0.0117,
    l_hip_pitch: 0.0304, l_knee: 0.7491, l_ankle_pitch: 0.7825, l_ankle_roll: 0.0345, r_hip_yaw: 0.1587, r_hip_roll: 0.0886, r_hip_pitch: 0.7867, r_knee: 0.536, r_ankle_pitch: -0.1865, r_ankle_roll: -0.066}
- beat: 10.375
  pose: {head_pan: -0.1154, head_tilt: -0.1759, l_shoulder_pitch: 0.8237, l_shoulder_roll: 0.1243, l_elbow: 1.741, r_shoulder_pitch: 1.5988, r_shoulder_roll: 0.2, r_elbow: 0.8642, l_hip_yaw: 0.1217, l_hip_roll: -0.0077,
    l_hip_pitch: 0.0221, l_knee: 0.741, l_ankle_pitch: 0.7758, l_ankle_roll: 0.0328, r_hip_yaw: 0.1275, r_hip_roll: 0.0939, r_hip_pitch: 0.7762, r_knee: 0.547, r_ankle_pitch: -0.1719, r_ankle_roll: -0.069}
- beat: 10.5
  pose: {head_pan: -0.1145, head_tilt: -0.1769, l_shoulder_pitch: 0.813, l_shoulder_roll: 0.1189, l_elbow: 1.7385, r_shoulder_pitch: 1.5875, r_shoulder_roll: 0.2, r_elbow: 0.8658, l_hip_yaw: 0.0823, l_hip_roll: -0.003,
    l_hip_pitch: 0.0172, l_knee: 0.7342, l_ankle_pitch: 0.7678, l_ankle_roll: 0.0305, r_hip_yaw: 0.0875, r_hip_roll: 0.0997, r_hip_pitch: 0.7647, r_knee: 0.5574, r_ankle_pitch: -0.1562, r_ankle_roll: -0.0723}
- beat: 10.625
  pose: {head_pan: -0.1151, head_tilt: -0.1768, l_shoulder_pitch: 0.8023, l_shoulder_roll: 0.1162, l_elbow: 1.7386, r_shoulder_pitch: 1.5785, r_shoulder_roll: 0.2, r_elbow: 0.8668, l_hip_yaw: 0.0387, l_hip_roll: 0.0023,
    l_hip_pitch: 0.0193, l_knee: 0.7314, l_ankle_pitch: 0.7596, l_ankle_roll: 0.0278, r_hip_yaw: 0.0437, r_hip_roll: 0.1056, r_hip_pitch: 0.7547, r_knee: 0.5637, r_ankle_pitch: -0.1431, r_ankle_roll: -0.0756}
- beat: 10.75
  pose: {head_pan: -0.1169, head_tilt: -0.1762, l_shoulder_pitch: 0.7931, l_shoulder_roll: 0.1174, l_elbow: 1.7416, r_shoulder_pitch: 1.5734, r_shoulder_roll: 0.2, r_elbow: 0.8659, l_hip_yaw: -0.005, l_hip_roll: 0.0101,
    l_hip_pitch: 0.0285, l_knee: 0.7339, l_ankle_pitch: 0.7529, l_ankle_roll: 0.0239, r_hip_yaw: -0.0001, r_hip_roll: 0.1133, r_hip_pitch: 0.7463, r_knee: 0.5645, r_ankle_pitch: -0.134, r_ankle_roll: -0.0794}
- beat: 10.875
  pose: {head_pan: -0.1182, head_tilt: -0.1754, l_shoulder_pitch: 0.7853, l_shoulder_roll: 0.12, l_elbow: 1.7477, r_shoulder_pitch: 1.5716, r_shoulder_roll: 0.2, r_elbow: 0.8648, l_hip_yaw: -0.0469, l_hip_roll: 0.0203,
    l_hip_pitch: 0.0395, l_knee: 0.7389, l_ankle_pitch: 0.7476, l_ankle_roll: 0.0189, r_hip_yaw: -0.0419, r_hip_roll: 0.1227, r_hip_pitch: 0.7381, r_knee: 0.5631, r_ankle_pitch: -0.1265, r_ankle_roll: -0.0835}
- beat: 11
  pose: {head_pan: -0.118, head_tilt: -0.1739, l_shoulder_pitch: 0.7792, l_shoulder_roll: 0.1228, l_elbow: 1.7574, r_shoulder_pitch: 1.5728, r_shoulder_roll: 0.2, r_elbow: 0.8649, l_hip_yaw: -0.0856, l_hip_roll: 0.0307,
    l_hip_pitch: 0.0484, l_knee: 0.7431, l_ankle_pitch: 0.7429, l_ankle_roll: 0.0138, r_hip_yaw: -0.0807, r_hip_roll: 0.1316, r_hip_pitch: 0.73, r_knee: 0.5626, r_ankle_pitch: -0.1188, r_ankle_roll: -0.0872}
- beat: 11.125
  pose: {head_pan: -0.1167, head_tilt: -0.1715, l_shoulder_pitch: 0.7743, l_shoulder_roll: 0.1263, l_elbow: 1.7699, r_shoulder_pitch: 1.575, r_shoulder_roll: 0.2, r_elbow: 0.8662, l_hip_yaw: -0.1203, l_hip_roll: 0.0384,
    l_hip_pitch: 0.0543, l_knee: 0.7446, l_ankle_pitch: 0.7379, l_ankle_roll: 0.0097, r_hip_yaw: -0.1155, r_hip_roll: 0.1376, r_hip_pitch: 0.7229, r_knee: 0.564, r_ankle_pitch: -0.1107, r_ankle_roll: -0.0896}
- beat: 11.25
  pose: {head_pan: -0.1154, head_tilt: -0.1688, l_shoulder_pitch: 0.7693, l_shoulder_roll: 0.1318, l_elbow: 1.7841, r_shoulder_pitch: 1.5765, r_shoulder_roll: 0.2, r_elbow: 0.8698, l_hip_yaw: -0.1489, l_hip_roll: 0.0419,
    l_hip_pitch: 0.0589, l_knee: 0.7434, l_ankle_pitch: 0.7323, l_ankle_roll: 0.0073, r_hip_yaw: -0.1442, r_hip_roll: 0.1395, r_hip_pitch: 0.7184, r_knee: 0.5665, r_ankle_pitch: -0.1037, r_ankle_roll: -0.0904}
- beat: 11.375
  pose: {head_pan: -0.1148, head_tilt: -0.1668, l_shoulder_pitch: 0.7653, l_shoulder_roll: 0.1404, l_elbow: 1.7968, r_shoulder_pitch: 1.5766, r_shoulder_roll: 0.2, r_elbow: 0.8752, l_hip_yaw: -0.1709, l_hip_roll: 0.0428,
    l_hip_pitch: 0.0651, l_knee: 0.7421, l_ankle_pitch: 0.7267, l_ankle_roll: 0.006, r_hip_yaw: -0.1661, r_hip_roll: 0.1389, r_hip_pitch: 0.7174, r_knee: 0.5675, r_ankle_pitch: -0.0997, r_ankle_roll: -0.0903}
- beat: 11.5
  pose: {head_pan: -0.1148, head_tilt: -0.1656, l_shoulder_pitch: 0.7638, l_shoulder_roll: 0.1531, l_elbow: 1.8026, r_shoulder_pitch: 1.575, r_shoulder_roll: 0.2, r_elbow: 0.878, l_hip_yaw: -0.1874, l_hip_roll: 0.0441,
    l_hip_pitch: 0.0746, l_knee: 0.7433, l_ankle_pitch: 0.7224, l_ankle_roll: 0.0046, r_hip_yaw: -0.1823, r_hip_roll: 0.139, r_hip_pitch: 0.7188, r_knee: 0.5652, r_ankle_pitch: -0.0994, r_ankle_roll: -0.0905}
- beat: 11.625
  pose: {head_pan: -0.1142, head_tilt: -0.165, l_shoulder_pitch: 0.7635, l_shoulder_roll: 0.1686, l_elbow: 1.798, r_shoulder_pitch: 1.5711, r_shoulder_roll: 0.2, r_elbow: 0.8742, l_hip_yaw: -0.1999, l_hip_roll: 0.0466,
    l_hip_pitch: 0.0854, l_knee: 0.7466, l_ankle_pitch: 0.7195, l_ankle_roll: 0.0029, r_hip_yaw: -0.1944, r_hip_roll: 0.1405, r_hip_pitch: 0.7211, r_knee: 0.5609, r_ankle_pitch: -0.1013, r_ankle_roll: -0.0912}
- beat: 11.75
  pose: {head_pan: -0.1129, head_tilt: -0.166, l_shoulder_pitch: 0.7607, l_shoulder_roll: 0.1809, l_elbow: 1.7854, r_shoulder_pitch: 1.5637, r_shoulder_roll: 0.2, r_elbow: 0.8653, l_hip_yaw: -0.2087, l_hip_roll: 0.0485,
    l_hip_pitch: 0.0932, l_knee: 0.7491, l_ankle_pitch: 0.7175, l_ankle_roll: 0.0015, r_hip_yaw: -0.2029, r_hip_roll: 0.1417, r_hip_pitch: 0.7227, r_knee: 0.5579, r_ankle_pitch: -0.1027, r_ankle_roll: -0.0918}
- beat: 11.875
  pose: {head_pan: -0.1119, head_tilt: -0.1693, l_shoulder_pitch: 0.7528, l_shoulder_roll: 0.1853, l_elbow: 1.7692, r_shoulder_pitch: 1.5528, r_shoulder_roll: 0.2, r_elbow: 0.8547, l_hip_yaw: -0.2115, l_hip_roll: 0.0485,
    l_hip_pitch: 0.0935, l_knee: 0.7489, l_ankle_pitch: 0.7168, l_ankle_roll: 0.0013, r_hip_yaw: -0.2058, r_hip_roll: 0.1415, r_hip_pitch: 0.7223, r_knee: 0.5584, r_ankle_pitch: -0.102, r_ankle_roll: -0.0918}
- beat: 12
  pose: {head_pan: -0.1116, head_tilt: -0.1733, l_shoulder_pitch: 0.7441, l_shoulder_roll: 0.1832, l_elbow: 1.7551, r_shoulder_pitch: 1.5435, r_shoulder_roll: 0.2, r_elbow: 0.8446, l_hip_yaw: -0.2072, l_hip_roll: 0.0477,
    l_hip_pitch: 0.0873, l_knee: 0.7472, l_ankle_pitch: 0.7181, l_ankle_roll: 0.0018, r_hip_yaw: -0.2017, r_hip_roll: 0.1411, r_hip_pitch: 0.7201, r_knee: 0.5612, r_ankle_pitch: -0.1002, r_ankle_roll: -0.0917}
- beat: 12.125
  pose: {head_pan: -0.1119, head_tilt: -0.1754, l_shoulder_pitch: 0.7415, l_shoulder_roll: 0.1758, l_elbow: 1.7469, r_shoulder_pitch: 1.5403, r_shoulder_roll: 0.2, r_elbow: 0.8402, l_hip_yaw: -0.1953, l_hip_roll: 0.0474,
    l_hip_pitch: 0.0773, l_knee: 0.7457, l_ankle_pitch: 0.7219, l_ankle_roll: 0.0025, r_hip_yaw: -0.1902, r_hip_roll: 0.1417, r_hip_pitch: 0.717, r_knee: 0.5644, r_ankle_pitch: -0.0987, r_ankle_roll: -0.0919}
- beat: 12.25
  pose: {head_pan: -0.1121, head_tilt: -0.176, l_shoulder_pitch: 0.7429, l_shoulder_roll: 0.1665, l_elbow: 1.7436, r_shoulder_pitch: 1.5393, r_shoulder_roll: 0.2, r_elbow: 0.8438, l_hip_yaw: -0.1791, l_hip_roll: 0.0467,
    l_hip_pitch: 0.0668, l_knee: 0.7444, l_ankle_pitch: 0.7265, l_ankle_roll: 0.0036, r_hip_yaw: -0.1744, r_hip_roll: 0.1423, r_hip_pitch: 0.7147, r_knee: 0.5671, r_ankle_pitch: -0.0983, r_ankle_roll: -0.092}
- beat: 12.375
  pose: {head_pan: -0.1116, head_tilt: -0.1752, l_shoulder_pitch: 0.7434, l_shoulder_roll: 0.1617, l_elbow: 1.744, r_shoulder_pitch: 1.5368, r_shoulder_roll: 0.2, r_elbow: 0.8515, l_hip_yaw: -0.1587, l_hip_roll: 0.0436,
    l_hip_pitch: 0.0577, l_knee: 0.7424, l_ankle_pitch: 0.7306, l_ankle_roll: 0.0058, r_hip_yaw: -0.1542, r_hip_roll: 0.1406, r_hip_pitch: 0.7153, r_knee: 0.569, r_ankle_pitch: -0.0999, r_ankle_roll: -0.0913}
- beat: 12.5
  pose: {head_pan: -0.111, head_tilt: -0.1731, l_shoulder_pitch: 0.744, l_shoulder_roll: 0.163, l_elbow: 1.744, r_shoulder_pitch: 1.5346, r_shoulder_roll: 0.2, r_elbow: 0.8566, l_hip_yaw: -0.1362, l_hip_roll: 0.0379,
    l_hip_pitch: 0.0508, l_knee: 0.7397, l_ankle_pitch: 0.7338, l_ankle_roll: 0.0088, r_hip_yaw: -0.1318, r_hip_roll: 0.1364, r_hip_pitch: 0.7188, r_knee: 0.5703, r_ankle_pitch: -0.1033, r_ankle_roll: -0.0898}
- beat: 12.625
  pose: {head_pan: -0.111, head_tilt: -0.17, l_shoulder_pitch: 0.7478, l_shoulder_roll: 0.1658, l_elbow: 1.741, r_shoulder_pitch: 1.5331, r_shoulder_roll: 0.2, r_elbow: 0.8607, l_hip_yaw: -0.1139, l_hip_roll: 0.0296,
    l_hip_pitch: 0.0451, l_knee: 0.7358, l_ankle_pitch: 0.7356, l_ankle_roll: 0.0127, r_hip_yaw: -0.1093, r_hip_roll: 0.1295, r_hip_pitch: 0.7243, r_knee: 0.5718, r_ankle_pitch: -0.1072, r_ankle_roll: -0.0873}
- beat: 12.75
  pose: {head_pan: -0.1115, head_tilt: -0.1673, l_shoulder_pitch: 0.753, l_shoulder_roll: 0.166, l_elbow: 1.7362, r_shoulder_pitch: 1.5298, r_shoulder_roll: 0.2, r_elbow: 0.8704, l_hip_yaw: -0.0935, l_hip_roll: 0.0199,
    l_hip_pitch: 0.0374, l_knee: 0.7296, l_ankle_pitch: 0.7362, l_ankle_roll: 0.017, r_hip_yaw: -0.089, r_hip_roll: 0.1209, r_hip_pitch: 0.7293, r_knee: 0.5758, r_ankle_pitch: -0.1092, r_ankle_roll: -0.0842}
- beat: 12.875
  pose: {head_pan: -0.1119, head_tilt: -0.1639, l_shoulder_pitch: 0.7576, l_shoulder_roll: 0.1663, l_elbow: 1.733, r_shoulder_pitch: 1.5212, r_shoulder_roll: 0.2, r_elbow: 0.8935, l_hip_yaw: -0.0764, l_hip_roll: 0.0088,
    l_hip_pitch: 0.0246, l_knee: 0.7195, l_ankle_pitch: 0.7355, l_ankle_roll: 0.0217, r_hip_yaw: -0.0722, r_hip_roll: 0.1107, r_hip_pitch: 0.7325, r_knee: 0.5847, r_ankle_pitch: -0.1069, r_ankle_roll: -0.0804}
- beat: 13
  pose: {head_pan: -0.1116, head_tilt: -0.1575, l_shoulder_pitch: 0.7623, l_shoulder_roll: 0.1686, l_elbow: 1.7343, r_shoulder_pitch: 1.5057, r_shoulder_roll: 0.2, r_elbow: 0.9343, l_hip_yaw: -0.0622, l_hip_roll: -0.0037,
    l_hip_pitch: 0.0071, l_knee: 0.7057, l_ankle_pitch: 0.7337, l_ankle_roll: 0.0267, r_hip_yaw: -0.0585, r_hip_roll: 0.099, r_hip_pitch: 0.7343, r_knee: 0.5986, r_ankle_pitch: -0.1004, r_ankle_roll: -0.076}
- beat: 13.125
  pose: {head_pan: -0.1102, head_tilt: -0.1469, l_shoulder_pitch: 0.7691, l_shoulder_roll: 0.1718, l_elbow: 1.7434, r_shoulder_pitch: 1.4806, r_shoulder_roll: 0.2, r_elbow: 1.0024, l_hip_yaw: -0.0504, l_hip_roll: -0.0176,
    l_hip_pitch: -0.0141, l_knee: 0.689, l_ankle_pitch: 0.7309, l_ankle_roll: 0.0322, r_hip_yaw: -0.0475, r_hip_roll: 0.0856, r_hip_pitch: 0.7355, r_knee: 0.6174, r_ankle_pitch: -0.0902, r_ankle_roll: -0.071}
- beat: 13.25
  pose: {head_pan: -0.1084, head_tilt: -0.1345, l_shoulder_pitch: 0.7798, l_shoulder_roll: 0.1748, l_elbow: 1.7598, r_shoulder_pitch: 1.4474, r_shoulder_roll: 0.1995, r_elbow: 1.0956, l_hip_yaw: -0.0395,
    l_hip_roll: -0.0314, l_hip_pitch: -0.0365, l_knee: 0.6717, l_ankle_pitch: 0.7281, l_ankle_roll: 0.0377, r_hip_yaw: -0.0374, r_hip_roll: 0.0722, r_hip_pitch: 0.7367, r_knee: 0.6384, r_ankle_pitch: -0.0782,
    r_ankle_roll: -0.066}
- beat: 13.375
  pose: {head_pan: -0.1064, head_tilt: -0.1234, l_shoulder_pitch: 0.7966, l_shoulder_roll: 0.1769, l_elbow: 1.7776, r_shoulder_pitch: 1.4059, r_shoulder_roll: 0.1952, r_elbow: 1.2045, l_hip_yaw: -0.0289,
    l_hip_roll: -0.0426, l_hip_pitch: -0.0578, l_knee: 0.6568, l_ankle_pitch: 0.7267, l_ankle_roll: 0.0422, r_hip_yaw: -0.0276, r_hip_roll: 0.0614, r_hip_pitch: 0.7373, r_knee: 0.6587, r_ankle_pitch: -0.0665,
    r_ankle_roll: -0.0617}
- beat: 13.5
  pose: {head_pan: -0.104, head_tilt: -0.1148, l_shoulder_pitch: 0.818, l_shoulder_roll: 0.1739, l_elbow: 1.7898, r_shoulder_pitch: 1.354, r_shoulder_roll: 0.1773, r_elbow: 1.3216, l_hip_yaw: -0.0193, l_hip_roll: -0.0502,
    l_hip_pitch: -0.0764, l_knee: 0.6455, l_ankle_pitch: 0.7267, l_ankle_roll: 0.0458, r_hip_yaw: -0.0188, r_hip_roll: 0.054, r_hip_pitch: 0.737, r_knee: 0.6759, r_ankle_pitch: -0.0561, r_ankle_roll: -0.0585}
- beat: 13.625
  pose: {head_pan: -0.1002, head_tilt: -0.108, l_shoulder_pitch: 0.8368, l_shoulder_roll: 0.161, l_elbow: 1.7965, r_shoulder_pitch: 1.2884, r_shoulder_roll: 0.1367, r_elbow: 1.4444, l_hip_yaw: -0.0111,
    l_hip_roll: -0.0549, l_hip_pitch: -0.0912, l_knee: 0.6376, l_ankle_pitch: 0.7277, l_ankle_roll: 0.0487, r_hip_yaw: -0.0112, r_hip_roll: 0.0495, r_hip_pitch: 0.7362, r_knee: 0.6891, r_ankle_pitch: -0.0481,
    r_ankle_roll: -0.0557}
- beat: 13.75
  pose: {head_pan: -0.0947, head_tilt: -0.1033, l_shoulder_pitch: 0.8451, l_shoulder_roll: 0.1394, l_elbow: 1.7993, r_shoulder_pitch: 1.2111, r_shoulder_roll: 0.0792, r_elbow: 1.5679, l_hip_yaw: -0.0037,
    l_hip_roll: -0.0575, l_hip_pitch: -0.1012, l_knee: 0.6327, l_ankle_pitch: 0.7292, l_ankle_roll: 0.0512, r_hip_yaw: -0.0042, r_hip_roll: 0.0471, r_hip_pitch: 0.7358, r_knee: 0.6975, r_ankle_pitch: -0.043,
    r_ankle_roll: -0.0534}
- beat: 13.875
  pose: {head_pan: -0.0877, head_tilt: -0.101, l_shoulder_pitch: 0.839, l_shoulder_roll: 0.1169, l_elbow: 1.7967, r_shoulder_pitch: 1.1307, r_shoulder_roll: 0.0198, r_elbow: 1.6794, l_hip_yaw: 0.0039, l_hip_roll: -0.0585,
    l_hip_pitch: -0.1057, l_knee: 0.6304, l_ankle_pitch: 0.7307, l_ankle_roll: 0.053, r_hip_yaw: 0.0033, r_hip_roll: 0.0461, r_hip_pitch: 0.737, r_knee: 0.7004, r_ankle_pitch: -0.0419, r_ankle_roll: -0.0516}
- beat: 14
  pose: {head_pan: -0.0796, head_tilt: -0.1004, l_shoulder_pitch: 0.8175, l_shoulder_roll: 0.099, l_elbow: 1.7854, r_shoulder_pitch: 1.0561, r_shoulder_roll: -0.031, r_elbow: 1.759, l_hip_yaw: 0.0122, l_hip_roll: -0.0587,
    l_hip_pitch: -0.1032, l_knee: 0.631, l_ankle_pitch: 0.7319, l_ankle_roll: 0.0542, r_hip_yaw: 0.012, r_hip_roll: 0.0459, r_hip_pitch: 0.7403, r_knee: 0.6966, r_ankle_pitch: -0.046, r_ankle_roll: -0.0504}
- beat: 14.125
  pose: {head_pan: -0.0715, head_tilt: -0.1005, l_shoulder_pitch: 0.7865, l_shoulder_roll: 0.0842, l_elbow: 1.767, r_shoulder_pitch: 0.9882, r_shoulder_roll: -0.0705, r_elbow: 1.8049, l_hip_yaw: 0.019,
    l_hip_roll: -0.0581, l_hip_pitch: -0.0945, l_knee: 0.6343, l_ankle_pitch: 0.7326, l_ankle_roll: 0.0549, r_hip_yaw: 0.0194, r_hip_roll: 0.0464, r_hip_pitch: 0.745, r_knee: 0.6873, r_ankle_pitch: -0.0539,
    r_ankle_roll: -0.0496}
- beat: 14.25
  pose: {head_pan: -0.0644, head_tilt: -0.1005, l_shoulder_pitch: 0.754, l_shoulder_roll: 0.0674, l_elbow: 1.7459, r_shoulder_pitch: 0.9192, r_shoulder_roll: -0.1002, r_elbow: 1.8358, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0564, l_hip_pitch: -0.0802, l_knee: 0.64, l_ankle_pitch: 0.7323, l_ankle_roll: 0.055, r_hip_yaw: 0.0206, r_hip_roll: 0.0481, r_hip_pitch: 0.7495, r_knee: 0.6741, r_ankle_pitch: -0.0634,
    r_ankle_roll: -0.0495}
- beat: 14.375
  pose: {head_pan: -0.058, head_tilt: -0.0999, l_shoulder_pitch: 0.7301, l_shoulder_roll: 0.0466, l_elbow: 1.7261, r_shoulder_pitch: 0.8403, r_shoulder_roll: -0.1262, r_elbow: 1.8771, l_hip_yaw: 0.011,
    l_hip_roll: -0.0535, l_hip_pitch: -0.0622, l_knee: 0.6472, l_ankle_pitch: 0.7308, l_ankle_roll: 0.0543, r_hip_yaw: 0.0133, r_hip_roll: 0.0509, r_hip_pitch: 0.7531, r_knee: 0.6594, r_ankle_pitch: -0.0723,
    r_ankle_roll: -0.05}
- beat: 14.5
  pose: {head_pan: -0.0516, head_tilt: -0.0983, l_shoulder_pitch: 0.7237, l_shoulder_roll: 0.0252, l_elbow: 1.7079, r_shoulder_pitch: 0.7506, r_shoulder_roll: -0.151, r_elbow: 1.9369, l_hip_yaw: -0.007,
    l_hip_roll: -0.0496, l_hip_pitch: -0.0402, l_knee: 0.6555, l_ankle_pitch: 0.7277, l_ankle_roll: 0.0532, r_hip_yaw: -0.0037, r_hip_roll: 0.0545, r_hip_pitch: 0.7559, r_knee: 0.644, r_ankle_pitch: -0.0799,
    r_ankle_roll: -0.0509}
- beat: 14.625
  pose: {head_pan: -0.045, head_tilt: -0.0968, l_shoulder_pitch: 0.7286, l_shoulder_roll: 0.008, l_elbow: 1.691, r_shoulder_pitch: 0.6605, r_shoulder_roll: -0.1744, r_elbow: 2.0019, l_hip_yaw: -0.0289,
    l_hip_roll: -0.0455, l_hip_pitch: -0.0172, l_knee: 0.664, l_ankle_pitch: 0.7238, l_ankle_roll: 0.0518, r_hip_yaw: -0.0245, r_hip_roll: 0.0582, r_hip_pitch: 0.7586, r_knee: 0.6293, r_ankle_pitch: -0.0867,
    r_ankle_roll: -0.052}
- beat: 14.75
  pose: {head_pan: -0.0389, head_tilt: -0.0971, l_shoulder_pitch: 0.7383, l_shoulder_roll: -0.002, l_elbow: 1.6767, r_shoulder_pitch: 0.5801, r_shoulder_roll: -0.1927, r_elbow: 2.0573, l_hip_yaw: -0.0499,
    l_hip_roll: -0.0411, l_hip_pitch: 0.0024, l_knee: 0.6711, l_ankle_pitch: 0.7202, l_ankle_roll: 0.0501, r_hip_yaw: -0.0446, r_hip_roll: 0.0619, r_hip_pitch: 0.7606, r_knee: 0.6176, r_ankle_pitch: -0.0914,
    r_ankle_roll: -0.0531}
- beat: 14.875
  pose: {head_pan: -0.0342, head_tilt: -0.0989, l_shoulder_pitch: 0.7477, l_shoulder_roll: -0.0069, l_elbow: 1.6657, r_shoulder_pitch: 0.5133, r_shoulder_roll: -0.204, r_elbow: 2.0979, l_hip_yaw: -0.0672,
    l_hip_roll: -0.0363, l_hip_pitch: 0.016, l_knee: 0.6765, l_ankle_pitch: 0.7178, l_ankle_roll: 0.0482, r_hip_yaw: -0.0613, r_hip_roll: 0.0662, r_hip_pitch: 0.7608, r_knee: 0.6099, r_ankle_pitch: -0.0936,
    r_ankle_roll: -0.0546}
- beat: 15
  pose: {head_pan: -0.0312, head_tilt: -0.1018, l_shoulder_pitch: 0.7555, l_shoulder_roll: -0.0089, l_elbow: 1.6587, r_shoulder_pitch: 0.4677, r_shoulder_roll: -0.2075, r_elbow: 2.1219, l_hip_yaw: -0.0792,
    l_hip_roll: -0.0314, l_hip_pitch: 0.0206, l_knee: 0.6792, l_ankle_pitch: 0.717, l_ankle_roll: 0.0461, r_hip_yaw: -0.0733, r_hip_roll: 0.0707, r_hip_pitch: 0.7583, r_knee: 0.6076, r_ankle_pitch: -0.0923,
    r_ankle_roll: -0.0561}
- beat: 15.125
  pose: {head_pan: -0.0289, head_tilt: -0.1052, l_shoulder_pitch: 0.7606, l_shoulder_roll: -0.0109, l_elbow: 1.6552, r_shoulder_pitch: 0.4419, r_shoulder_roll: -0.2082, r_elbow: 2.1354, l_hip_yaw: -0.0875,
    l_hip_roll: -0.0274, l_hip_pitch: 0.018, l_knee: 0.6793, l_ankle_pitch: 0.7171, l_ankle_roll: 0.0445, r_hip_yaw: -0.0818, r_hip_roll: 0.0744, r_hip_pitch: 0.7538, r_knee: 0.6099, r_ankle_pitch: -0.088,
    r_ankle_roll: -0.0574}
- beat: 15.25
  pose: {head_pan: -0.0269, head_tilt: -0.109, l_shoulder_pitch: 0.7616, l_shoulder_roll: -0.0136, l_elbow: 1.6556, r_shoulder_pitch: 0.4356, r_shoulder_roll: -0.2094, r_elbow: 2.1408, l_hip_yaw: -0.0927,
    l_hip_roll: -0.0255, l_hip_pitch: 0.0104, l_knee: 0.6768, l_ankle_pitch: 0.7173, l_ankle_roll: 0.0438, r_hip_yaw: -0.0876, r_hip_roll: 0.0761, r_hip_pitch: 0.7486, r_knee: 0.616, r_ankle_pitch: -0.0816,
    r_ankle_roll: -0.058}
- beat: 15.375
  pose: {head_pan: -0.0251, head_tilt: -0.1129, l_shoulder_pitch: 0.7605, l_shoulder_roll: -0.016, l_elbow: 1.659, r_shoulder_pitch: 0.4432, r_shoulder_roll: -0.2113, r_elbow: 2.1408, l_hip_yaw: -0.0957,
    l_hip_roll: -0.0256, l_hip_pitch: 0.001, l_knee: 0.673, l_ankle_pitch: 0.7174, l_ankle_roll: 0.0438, r_hip_yaw: -0.091, r_hip_roll: 0.076, r_hip_pitch: 0.744, r_knee: 0.6235, r_ankle_pitch: -0.0749,
    r_ankle_roll: -0.0579}
- beat: 15.5
  pose: {head_pan: -0.0239, head_tilt: -0.1167, l_shoulder_pitch: 0.7589, l_shoulder_roll: -0.0159, l_elbow: 1.6655, r_shoulder_pitch: 0.4613, r_shoulder_roll: -0.2124, r_elbow: 2.136, l_hip_yaw: -0.0956,
    l_hip_roll: -0.0269, l_hip_pitch: -0.008, l_knee: 0.6692, l_ankle_pitch: 0.7176, l_ankle_roll: 0.0442, r_hip_yaw: -0.0914, r_hip_roll: 0.0748, r_hip_pitch: 0.7406, r_knee: 0.6307, r_ankle_pitch: -0.0694,
    r_ankle_roll: -0.0575}
- beat: 15.625
  pose: {head_pan: -0.0234, head_tilt: -0.1203, l_shoulder_pitch: 0.7565, l_shoulder_roll: -0.0125, l_elbow: 1.6743, r_shoulder_pitch: 0.4863, r_shoulder_roll: -0.2117, r_elbow: 2.1272, l_hip_yaw: -0.0923,
    l_hip_roll: -0.0288, l_hip_pitch: -0.0163, l_knee: 0.6656, l_ankle_pitch: 0.7182, l_ankle_roll: 0.0449, r_hip_yaw: -0.0886, r_hip_roll: 0.073, r_hip_pitch: 0.7385, r_knee: 0.6369, r_ankle_pitch: -0.0654,
    r_ankle_roll: -0.0569}
- beat: 15.75
  pose: {head_pan: -0.0238, head_tilt: -0.1236, l_shoulder_pitch: 0.7531, l_shoulder_roll: -0.0057, l_elbow: 1.6859, r_shoulder_pitch: 0.5209, r_shoulder_roll: -0.2093, r_elbow: 2.1121, l_hip_yaw: -0.0863,
    l_hip_roll: -0.0312, l_hip_pitch: -0.0239, l_knee: 0.6625, l_ankle_pitch: 0.719, l_ankle_roll: 0.0458, r_hip_yaw: -0.0829, r_hip_roll: 0.0709, r_hip_pitch: 0.7376, r_knee: 0.6422, r_ankle_pitch: -0.0627,
    r_ankle_roll: -0.0563}
- beat: 15.875
  pose: {head_pan: -0.0251, head_tilt: -0.1268, l_shoulder_pitch: 0.749, l_shoulder_roll: 0.0062, l_elbow: 1.7012, r_shoulder_pitch: 0.5727, r_shoulder_roll: -0.2054, r_elbow: 2.0847, l_hip_yaw: -0.0786,
    l_hip_roll: -0.0339, l_hip_pitch: -0.0309, l_knee: 0.6598, l_ankle_pitch: 0.72, l_ankle_roll: 0.0467, r_hip_yaw: -0.0756, r_hip_roll: 0.0686, r_hip_pitch: 0.7373, r_knee: 0.6467, r_ankle_pitch: -0.0611,
    r_ankle_roll: -0.0557}
- beat: 16
  pose: {head_pan: -0.0269, head_tilt: -0.13, l_shoulder_pitch: 0.7447, l_shoulder_roll: 0.022, l_elbow: 1.718, r_shoulder_pitch: 0.6368, r_shoulder_roll: -0.2005, r_elbow: 2.046, l_hip_yaw: -0.0719, l_hip_roll: -0.0366,
    l_hip_pitch: -0.0368, l_knee: 0.6575, l_ankle_pitch: 0.7207, l_ankle_roll: 0.0476, r_hip_yaw: -0.0692, r_hip_roll: 0.0661, r_hip_pitch: 0.7371, r_knee: 0.6507, r_ankle_pitch: -0.06, r_ankle_roll: -0.0551}
