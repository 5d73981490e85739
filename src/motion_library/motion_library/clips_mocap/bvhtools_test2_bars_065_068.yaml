# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_065_068
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 65-68, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0033, head_tilt: -0.0029, l_shoulder_pitch: 0.4127, l_shoulder_roll: 0.4816, l_elbow: 1.0992, r_shoulder_pitch: 0.0811, r_shoulder_roll: -0.327, r_elbow: 1.4884, l_hip_yaw: -0.0815,
    l_hip_roll: -0.0274, l_hip_pitch: 0.7527, l_knee: 0.5461, l_ankle_pitch: 0.1319, l_ankle_roll: 0.0373, r_hip_yaw: -0.0501, r_hip_roll: 0.0618, r_hip_pitch: 0.7583, r_knee: 0.592, r_ankle_pitch: 0.1726,
    r_ankle_roll: -0.0573}
- beat: 0.125
  pose: {head_pan: -0.0006, head_tilt: -0.0016, l_shoulder_pitch: 0.2634, l_shoulder_roll: 0.4282, l_elbow: 1.0792, r_shoulder_pitch: 0.0189, r_shoulder_roll: -0.4054, r_elbow: 1.5129, l_hip_yaw: -0.0669,
    l_hip_roll: -0.0586, l_hip_pitch: 0.7611, l_knee: 0.5246, l_ankle_pitch: 0.1221, l_ankle_roll: 0.0501, r_hip_yaw: -0.0337, r_hip_roll: 0.0302, r_hip_pitch: 0.7909, r_knee: 0.6015, r_ankle_pitch: 0.1686,
    r_ankle_roll: -0.0447}
- beat: 0.25
  pose: {head_pan: -0.0303, head_tilt: -0.009, l_shoulder_pitch: 0.1314, l_shoulder_roll: 0.3744, l_elbow: 1.093, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.4953, r_elbow: 1.4811, l_hip_yaw: -0.0505,
    l_hip_roll: -0.0833, l_hip_pitch: 0.7647, l_knee: 0.5133, l_ankle_pitch: 0.1199, l_ankle_roll: 0.0611, r_hip_yaw: -0.0161, r_hip_roll: 0.0052, r_hip_pitch: 0.8105, r_knee: 0.6057, r_ankle_pitch: 0.1651,
    r_ankle_roll: -0.0338}
- beat: 0.375
  pose: {head_pan: -0.0599, head_tilt: -0.0289, l_shoulder_pitch: 0.0598, l_shoulder_roll: 0.3625, l_elbow: 1.1172, r_shoulder_pitch: -0.0696, r_shoulder_roll: -0.5111, r_elbow: 1.397, l_hip_yaw: -0.0398,
    l_hip_roll: -0.0881, l_hip_pitch: 0.7678, l_knee: 0.5145, l_ankle_pitch: 0.1232, l_ankle_roll: 0.0636, r_hip_yaw: -0.0049, r_hip_roll: 0.0003, r_hip_pitch: 0.8144, r_knee: 0.6005, r_ankle_pitch: 0.1611,
    r_ankle_roll: -0.0314}
- beat: 0.5
  pose: {head_pan: -0.0594, head_tilt: -0.0469, l_shoulder_pitch: 0.075, l_shoulder_roll: 0.3674, l_elbow: 1.124, r_shoulder_pitch: -0.0989, r_shoulder_roll: -0.4398, r_elbow: 1.3135, l_hip_yaw: -0.0446,
    l_hip_roll: -0.0836, l_hip_pitch: 0.7685, l_knee: 0.5147, l_ankle_pitch: 0.123, l_ankle_roll: 0.0612, r_hip_yaw: -0.0097, r_hip_roll: 0.0047, r_hip_pitch: 0.8132, r_knee: 0.601, r_ankle_pitch: 0.1632,
    r_ankle_roll: -0.0338}
- beat: 0.625
  pose: {head_pan: -0.0347, head_tilt: -0.0522, l_shoulder_pitch: 0.131, l_shoulder_roll: 0.3317, l_elbow: 1.1105, r_shoulder_pitch: -0.1374, r_shoulder_roll: -0.3418, r_elbow: 1.2873, l_hip_yaw: -0.0667,
    l_hip_roll: -0.0901, l_hip_pitch: 0.7641, l_knee: 0.4996, l_ankle_pitch: 0.1126, l_ankle_roll: 0.0621, r_hip_yaw: -0.032, r_hip_roll: -0.0022, r_hip_pitch: 0.8216, r_knee: 0.6233, r_ankle_pitch: 0.1772,
    r_ankle_roll: -0.0324}
- beat: 0.75
  pose: {head_pan: -0.027, head_tilt: -0.0545, l_shoulder_pitch: 0.1655, l_shoulder_roll: 0.2651, l_elbow: 1.1244, r_shoulder_pitch: -0.1625, r_shoulder_roll: -0.289, r_elbow: 1.3092, l_hip_yaw: -0.0934,
    l_hip_roll: -0.1007, l_hip_pitch: 0.7631, l_knee: 0.4796, l_ankle_pitch: 0.0975, l_ankle_roll: 0.0656, r_hip_yaw: -0.0585, r_hip_roll: -0.0135, r_hip_pitch: 0.8377, r_knee: 0.6506, r_ankle_pitch: 0.1919,
    r_ankle_roll: -0.0283}
- beat: 0.875
  pose: {head_pan: -0.0446, head_tilt: -0.0659, l_shoulder_pitch: 0.1931, l_shoulder_roll: 0.2355, l_elbow: 1.1728, r_shoulder_pitch: -0.1398, r_shoulder_roll: -0.2816, r_elbow: 1.3321, l_hip_yaw: -0.1139,
    l_hip_roll: -0.095, l_hip_pitch: 0.7695, l_knee: 0.4718, l_ankle_pitch: 0.0868, l_ankle_roll: 0.0639, r_hip_yaw: -0.0788, r_hip_roll: -0.0082, r_hip_pitch: 0.8455, r_knee: 0.659, r_ankle_pitch: 0.1962,
    r_ankle_roll: -0.0296}
- beat: 1
  pose: {head_pan: -0.06, head_tilt: -0.0814, l_shoulder_pitch: 0.2258, l_shoulder_roll: 0.2479, l_elbow: 1.2122, r_shoulder_pitch: -0.0579, r_shoulder_roll: -0.2907, r_elbow: 1.3446, l_hip_yaw: -0.1268,
    l_hip_roll: -0.0777, l_hip_pitch: 0.7797, l_knee: 0.4735, l_ankle_pitch: 0.08, l_ankle_roll: 0.0579, r_hip_yaw: -0.0917, r_hip_roll: 0.0088, r_hip_pitch: 0.8456, r_knee: 0.6526, r_ankle_pitch: 0.1919,
    r_ankle_roll: -0.0354}
- beat: 1.125
  pose: {head_pan: -0.0501, head_tilt: -0.0895, l_shoulder_pitch: 0.2489, l_shoulder_roll: 0.2631, l_elbow: 1.1917, r_shoulder_pitch: 0.0553, r_shoulder_roll: -0.2917, r_elbow: 1.3653, l_hip_yaw: -0.1368,
    l_hip_roll: -0.0631, l_hip_pitch: 0.7906, l_knee: 0.4737, l_ankle_pitch: 0.0725, l_ankle_roll: 0.0524, r_hip_yaw: -0.1015, r_hip_roll: 0.0231, r_hip_pitch: 0.8491, r_knee: 0.6469, r_ankle_pitch: 0.1865,
    r_ankle_roll: -0.0407}
- beat: 1.25
  pose: {head_pan: -0.0225, head_tilt: -0.0867, l_shoulder_pitch: 0.2523, l_shoulder_roll: 0.261, l_elbow: 1.0965, r_shoulder_pitch: 0.1338, r_shoulder_roll: -0.291, r_elbow: 1.4274, l_hip_yaw: -0.1527,
    l_hip_roll: -0.0583, l_hip_pitch: 0.7975, l_knee: 0.4662, l_ankle_pitch: 0.0624, l_ankle_roll: 0.05, r_hip_yaw: -0.1172, r_hip_roll: 0.0272, r_hip_pitch: 0.8587, r_knee: 0.6549, r_ankle_pitch: 0.1894,
    r_ankle_roll: -0.0425}
- beat: 1.375
  pose: {head_pan: -0.0009, head_tilt: -0.0744, l_shoulder_pitch: 0.2309, l_shoulder_roll: 0.2564, l_elbow: 0.9689, r_shoulder_pitch: 0.1507, r_shoulder_roll: -0.3134, r_elbow: 1.5322, l_hip_yaw: -0.1729,
    l_hip_roll: -0.0633, l_hip_pitch: 0.7939, l_knee: 0.456, l_ankle_pitch: 0.0554, l_ankle_roll: 0.0512, r_hip_yaw: -0.1379, r_hip_roll: 0.0212, r_hip_pitch: 0.865, r_knee: 0.6754, r_ankle_pitch: 0.2031,
    r_ankle_roll: -0.0403}
- beat: 1.5
  pose: {head_pan: -0.0004, head_tilt: -0.0604, l_shoulder_pitch: 0.1722, l_shoulder_roll: 0.2669, l_elbow: 0.8572, r_shoulder_pitch: 0.1409, r_shoulder_roll: -0.3495, r_elbow: 1.639, l_hip_yaw: -0.1841,
    l_hip_roll: -0.0741, l_hip_pitch: 0.7771, l_knee: 0.453, l_ankle_pitch: 0.0594, l_ankle_roll: 0.0545, r_hip_yaw: -0.1502, r_hip_roll: 0.0102, r_hip_pitch: 0.8568, r_knee: 0.6949, r_ankle_pitch: 0.2206,
    r_ankle_roll: -0.0363}
- beat: 1.625
  pose: {head_pan: -0.0168, head_tilt: -0.0572, l_shoulder_pitch: 0.0819, l_shoulder_roll: 0.2949, l_elbow: 0.7941, r_shoulder_pitch: 0.1514, r_shoulder_roll: -0.3585, r_elbow: 1.6808, l_hip_yaw: -0.1705,
    l_hip_roll: -0.0838, l_hip_pitch: 0.7534, l_knee: 0.4636, l_ankle_pitch: 0.0771, l_ankle_roll: 0.0576, r_hip_yaw: -0.1378, r_hip_roll: 0.0014, r_hip_pitch: 0.8326, r_knee: 0.6961, r_ankle_pitch: 0.2291,
    r_ankle_roll: -0.0337}
- beat: 1.75
  pose: {head_pan: -0.0255, head_tilt: -0.0626, l_shoulder_pitch: 0.0141, l_shoulder_roll: 0.3209, l_elbow: 0.7513, r_shoulder_pitch: 0.1709, r_shoulder_roll: -0.3147, r_elbow: 1.6256, l_hip_yaw: -0.1347,
    l_hip_roll: -0.0895, l_hip_pitch: 0.7371, l_knee: 0.4804, l_ankle_pitch: 0.0985, l_ankle_roll: 0.0591, r_hip_yaw: -0.1026, r_hip_roll: -0.0027, r_hip_pitch: 0.8099, r_knee: 0.6784, r_ankle_pitch: 0.2221,
    r_ankle_roll: -0.0336}
- beat: 1.875
  pose: {head_pan: -0.0148, head_tilt: -0.0712, l_shoulder_pitch: 0.0115, l_shoulder_roll: 0.3326, l_elbow: 0.6951, r_shoulder_pitch: 0.1743, r_shoulder_roll: -0.2612, r_elbow: 1.5161, l_hip_yaw: -0.0951,
    l_hip_roll: -0.1, l_hip_pitch: 0.7291, l_knee: 0.4912, l_ankle_pitch: 0.1133, l_ankle_roll: 0.0621, r_hip_yaw: -0.0629, r_hip_roll: -0.012, r_hip_pitch: 0.8018, r_knee: 0.6624, r_ankle_pitch: 0.21,
    r_ankle_roll: -0.0316}
- beat: 2
  pose: {head_pan: 0.0026, head_tilt: -0.0812, l_shoulder_pitch: 0.0557, l_shoulder_roll: 0.3317, l_elbow: 0.6562, r_shoulder_pitch: 0.174, r_shoulder_roll: -0.2495, r_elbow: 1.4098, l_hip_yaw: -0.0572,
    l_hip_roll: -0.1214, l_hip_pitch: 0.7209, l_knee: 0.4946, l_ankle_pitch: 0.1229, l_ankle_roll: 0.0692, r_hip_yaw: -0.0251, r_hip_roll: -0.033, r_hip_pitch: 0.8039, r_knee: 0.6579, r_ankle_pitch: 0.2007,
    r_ankle_roll: -0.0247}
- beat: 2.125
  pose: {head_pan: 0.0057, head_tilt: -0.0797, l_shoulder_pitch: 0.0959, l_shoulder_roll: 0.327, l_elbow: 0.6673, r_shoulder_pitch: 0.1762, r_shoulder_roll: -0.2899, r_elbow: 1.3597, l_hip_yaw: -0.0162,
    l_hip_roll: -0.146, l_hip_pitch: 0.7091, l_knee: 0.499, l_ankle_pitch: 0.1343, l_ankle_roll: 0.0782, r_hip_yaw: 0.0154, r_hip_roll: -0.0579, r_hip_pitch: 0.8041, r_knee: 0.6557, r_ankle_pitch: 0.1927,
    r_ankle_roll: -0.0153}
- beat: 2.25
  pose: {head_pan: -0.0062, head_tilt: -0.0624, l_shoulder_pitch: 0.1004, l_shoulder_roll: 0.3312, l_elbow: 0.7158, r_shoulder_pitch: 0.1654, r_shoulder_roll: -0.3674, r_elbow: 1.3761, l_hip_yaw: 0.0329,
    l_hip_roll: -0.1692, l_hip_pitch: 0.6918, l_knee: 0.5079, l_ankle_pitch: 0.1518, l_ankle_roll: 0.0867, r_hip_yaw: 0.0633, r_hip_roll: -0.0823, r_hip_pitch: 0.7975, r_knee: 0.6503, r_ankle_pitch: 0.1849,
    r_ankle_roll: -0.0053}
- beat: 2.375
  pose: {head_pan: -0.0207, head_tilt: -0.037, l_shoulder_pitch: 0.0829, l_shoulder_roll: 0.3615, l_elbow: 0.7942, r_shoulder_pitch: 0.1439, r_shoulder_roll: -0.4554, r_elbow: 1.4252, l_hip_yaw: 0.0852,
    l_hip_roll: -0.1943, l_hip_pitch: 0.6669, l_knee: 0.5164, l_ankle_pitch: 0.1722, l_ankle_roll: 0.0952, r_hip_yaw: 0.1138, r_hip_roll: -0.1093, r_hip_pitch: 0.7868, r_knee: 0.6499, r_ankle_pitch: 0.1816,
    r_ankle_roll: 0.0056}
- beat: 2.5
  pose: {head_pan: -0.0323, head_tilt: -0.0094, l_shoulder_pitch: 0.0753, l_shoulder_roll: 0.4293, l_elbow: 0.8948, r_shoulder_pitch: 0.1281, r_shoulder_roll: -0.5068, r_elbow: 1.4622, l_hip_yaw: 0.1302,
    l_hip_roll: -0.2148, l_hip_pitch: 0.639, l_knee: 0.5239, l_ankle_pitch: 0.1911, l_ankle_roll: 0.1008, r_hip_yaw: 0.1566, r_hip_roll: -0.1319, r_hip_pitch: 0.7734, r_knee: 0.6548, r_ankle_pitch: 0.1831,
    r_ankle_roll: 0.014}
- beat: 2.625
  pose: {head_pan: -0.038, head_tilt: 0.0099, l_shoulder_pitch: 0.1117, l_shoulder_roll: 0.5144, l_elbow: 0.9732, r_shoulder_pitch: 0.1304, r_shoulder_roll: -0.4866, r_elbow: 1.4541, l_hip_yaw: 0.1569,
    l_hip_roll: -0.2188, l_hip_pitch: 0.6176, l_knee: 0.5333, l_ankle_pitch: 0.2052, l_ankle_roll: 0.1004, r_hip_yaw: 0.1815, r_hip_roll: -0.1368, r_hip_pitch: 0.7568, r_knee: 0.657, r_ankle_pitch: 0.1854,
    r_ankle_roll: 0.0149}
- beat: 2.75
  pose: {head_pan: -0.0392, head_tilt: 0.014, l_shoulder_pitch: 0.1851, l_shoulder_roll: 0.5485, l_elbow: 0.9877, r_shoulder_pitch: 0.138, r_shoulder_roll: -0.4258, r_elbow: 1.4251, l_hip_yaw: 0.1605, l_hip_roll: -0.2117,
    l_hip_pitch: 0.6021, l_knee: 0.541, l_ankle_pitch: 0.213, l_ankle_roll: 0.0969, r_hip_yaw: 0.1839, r_hip_roll: -0.1291, r_hip_pitch: 0.7391, r_knee: 0.6604, r_ankle_pitch: 0.1914, r_ankle_roll: 0.0112}
- beat: 2.875
  pose: {head_pan: -0.0473, head_tilt: 0.0068, l_shoulder_pitch: 0.2418, l_shoulder_roll: 0.4944, l_elbow: 0.9855, r_shoulder_pitch: 0.1259, r_shoulder_roll: -0.3862, r_elbow: 1.4302, l_hip_yaw: 0.1486,
    l_hip_roll: -0.2084, l_hip_pitch: 0.589, l_knee: 0.5413, l_ankle_pitch: 0.2147, l_ankle_roll: 0.0964, r_hip_yaw: 0.1712, r_hip_roll: -0.1246, r_hip_pitch: 0.7265, r_knee: 0.6711, r_ankle_pitch: 0.2033,
    r_ankle_roll: 0.0097}
- beat: 3
  pose: {head_pan: -0.067, head_tilt: -0.0072, l_shoulder_pitch: 0.253, l_shoulder_roll: 0.3871, l_elbow: 1.041, r_shoulder_pitch: 0.1134, r_shoulder_roll: -0.3828, r_elbow: 1.4974, l_hip_yaw: 0.133, l_hip_roll: -0.2064,
    l_hip_pitch: 0.5856, l_knee: 0.5393, l_ankle_pitch: 0.2126, l_ankle_roll: 0.0978, r_hip_yaw: 0.1556, r_hip_roll: -0.1216, r_hip_pitch: 0.722, r_knee: 0.6776, r_ankle_pitch: 0.2108, r_ankle_roll: 0.01}
- beat: 3.125
  pose: {head_pan: -0.0825, head_tilt: -0.0238, l_shoulder_pitch: 0.2457, l_shoulder_roll: 0.2889, l_elbow: 1.1647, r_shoulder_pitch: 0.1545, r_shoulder_roll: -0.3757, r_elbow: 1.6167, l_hip_yaw: 0.1186,
    l_hip_roll: -0.197, l_hip_pitch: 0.5936, l_knee: 0.5416, l_ankle_pitch: 0.2089, l_ankle_roll: 0.0968, r_hip_yaw: 0.1416, r_hip_roll: -0.111, r_hip_pitch: 0.7206, r_knee: 0.6721, r_ankle_pitch: 0.2089,
    r_ankle_roll: 0.0079}
- beat: 3.25
  pose: {head_pan: -0.0799, head_tilt: -0.0376, l_shoulder_pitch: 0.2618, l_shoulder_roll: 0.22, l_elbow: 1.312, r_shoulder_pitch: 0.246, r_shoulder_roll: -0.3291, r_elbow: 1.7401, l_hip_yaw: 0.0976, l_hip_roll: -0.182,
    l_hip_pitch: 0.5984, l_knee: 0.546, l_ankle_pitch: 0.2053, l_ankle_roll: 0.093, r_hip_yaw: 0.1207, r_hip_roll: -0.0945, r_hip_pitch: 0.7126, r_knee: 0.6679, r_ankle_pitch: 0.2097, r_ankle_roll: 0.0026}
- beat: 3.375
  pose: {head_pan: -0.0675, head_tilt: -0.0492, l_shoulder_pitch: 0.2966, l_shoulder_roll: 0.1717, l_elbow: 1.4628, r_shoulder_pitch: 0.333, r_shoulder_roll: -0.264, r_elbow: 1.8171, l_hip_yaw: 0.0673,
    l_hip_roll: -0.163, l_hip_pitch: 0.5934, l_knee: 0.5524, l_ankle_pitch: 0.2045, l_ankle_roll: 0.0872, r_hip_yaw: 0.0897, r_hip_roll: -0.0736, r_hip_pitch: 0.6933, r_knee: 0.6697, r_ankle_pitch: 0.2193,
    r_ankle_roll: -0.005}
- beat: 3.5
  pose: {head_pan: -0.0547, head_tilt: -0.0595, l_shoulder_pitch: 0.3262, l_shoulder_roll: 0.1472, l_elbow: 1.6128, r_shoulder_pitch: 0.3836, r_shoulder_roll: -0.2189, r_elbow: 1.8318, l_hip_yaw: 0.0318,
    l_hip_roll: -0.1402, l_hip_pitch: 0.5818, l_knee: 0.5622, l_ankle_pitch: 0.208, l_ankle_roll: 0.0797, r_hip_yaw: 0.0529, r_hip_roll: -0.0489, r_hip_pitch: 0.6639, r_knee: 0.6727, r_ankle_pitch: 0.2344,
    r_ankle_roll: -0.014}
- beat: 3.625
  pose: {head_pan: -0.0431, head_tilt: -0.0649, l_shoulder_pitch: 0.3285, l_shoulder_roll: 0.1498, l_elbow: 1.7553, r_shoulder_pitch: 0.3921, r_shoulder_roll: -0.2152, r_elbow: 1.8276, l_hip_yaw: -0.0056,
    l_hip_roll: -0.119, l_hip_pitch: 0.5665, l_knee: 0.5727, l_ankle_pitch: 0.2143, l_ankle_roll: 0.0725, r_hip_yaw: 0.0139, r_hip_roll: -0.0264, r_hip_pitch: 0.6301, r_knee: 0.6765, r_ankle_pitch: 0.253,
    r_ankle_roll: -0.0221}
- beat: 3.75
  pose: {head_pan: -0.0319, head_tilt: -0.0641, l_shoulder_pitch: 0.3013, l_shoulder_roll: 0.1671, l_elbow: 1.869, r_shoulder_pitch: 0.3641, r_shoulder_roll: -0.2382, r_elbow: 1.8634, l_hip_yaw: -0.0438,
    l_hip_roll: -0.106, l_hip_pitch: 0.5499, l_knee: 0.5788, l_ankle_pitch: 0.2194, l_ankle_roll: 0.0679, r_hip_yaw: -0.0259, r_hip_roll: -0.0129, r_hip_pitch: 0.5998, r_knee: 0.6847, r_ankle_pitch: 0.2743,
    r_ankle_roll: -0.0269}
- beat: 3.875
  pose: {head_pan: -0.0246, head_tilt: -0.0586, l_shoulder_pitch: 0.2618, l_shoulder_roll: 0.1801, l_elbow: 1.9369, r_shoulder_pitch: 0.3188, r_shoulder_roll: -0.2628, r_elbow: 1.9283, l_hip_yaw: -0.0774,
    l_hip_roll: -0.0989, l_hip_pitch: 0.5361, l_knee: 0.5817, l_ankle_pitch: 0.2229, l_ankle_roll: 0.0652, r_hip_yaw: -0.0608, r_hip_roll: -0.0059, r_hip_pitch: 0.5764, r_knee: 0.6933, r_ankle_pitch: 0.2933,
    r_ankle_roll: -0.0292}
- beat: 4
  pose: {head_pan: -0.024, head_tilt: -0.0478, l_shoulder_pitch: 0.2322, l_shoulder_roll: 0.1854, l_elbow: 1.9639, r_shoulder_pitch: 0.2847, r_shoulder_roll: -0.2718, r_elbow: 1.9755, l_hip_yaw: -0.1001,
    l_hip_roll: -0.09, l_hip_pitch: 0.5308, l_knee: 0.586, l_ankle_pitch: 0.2255, l_ankle_roll: 0.062, r_hip_yaw: -0.0842, r_hip_roll: 0.0027, r_hip_pitch: 0.5608, r_knee: 0.6945, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0321}
- beat: 4.125
  pose: {head_pan: -0.0271, head_tilt: -0.0335, l_shoulder_pitch: 0.2347, l_shoulder_roll: 0.1975, l_elbow: 1.9721, r_shoulder_pitch: 0.2849, r_shoulder_roll: -0.2671, r_elbow: 1.9647, l_hip_yaw: -0.1098,
    l_hip_roll: -0.078, l_hip_pitch: 0.5351, l_knee: 0.5919, l_ankle_pitch: 0.2266, l_ankle_roll: 0.0576, r_hip_yaw: -0.094, r_hip_roll: 0.0146, r_hip_pitch: 0.5545, r_knee: 0.6871, r_ankle_pitch: 0.3019,
    r_ankle_roll: -0.0363}
- beat: 4.25
  pose: {head_pan: -0.0292, head_tilt: -0.023, l_shoulder_pitch: 0.2641, l_shoulder_roll: 0.2194, l_elbow: 1.9764, r_shoulder_pitch: 0.3178, r_shoulder_roll: -0.2721, r_elbow: 1.9075, l_hip_yaw: -0.1089,
    l_hip_roll: -0.072, l_hip_pitch: 0.5401, l_knee: 0.5949, l_ankle_pitch: 0.226, l_ankle_roll: 0.0555, r_hip_yaw: -0.0929, r_hip_roll: 0.0207, r_hip_pitch: 0.5552, r_knee: 0.6814, r_ankle_pitch: 0.2971,
    r_ankle_roll: -0.0385}
- beat: 4.375
  pose: {head_pan: -0.0311, head_tilt: -0.0173, l_shoulder_pitch: 0.2886, l_shoulder_roll: 0.2384, l_elbow: 1.9667, r_shoulder_pitch: 0.3463, r_shoulder_roll: -0.2915, r_elbow: 1.8527, l_hip_yaw: -0.1016,
    l_hip_roll: -0.0751, l_hip_pitch: 0.5401, l_knee: 0.594, l_ankle_pitch: 0.2256, l_ankle_roll: 0.0567, r_hip_yaw: -0.0855, r_hip_roll: 0.0178, r_hip_pitch: 0.5586, r_knee: 0.6818, r_ankle_pitch: 0.2945,
    r_ankle_roll: -0.0375}
- beat: 4.5
  pose: {head_pan: -0.0355, head_tilt: -0.0128, l_shoulder_pitch: 0.2758, l_shoulder_roll: 0.2502, l_elbow: 1.9314, r_shoulder_pitch: 0.3264, r_shoulder_roll: -0.3078, r_elbow: 1.825, l_hip_yaw: -0.0915,
    l_hip_roll: -0.0836, l_hip_pitch: 0.5345, l_knee: 0.5912, l_ankle_pitch: 0.2272, l_ankle_roll: 0.0598, r_hip_yaw: -0.0755, r_hip_roll: 0.0095, r_hip_pitch: 0.5607, r_knee: 0.6866, r_ankle_pitch: 0.2959,
    r_ankle_roll: -0.0347}
- beat: 4.625
  pose: {head_pan: -0.0435, head_tilt: -0.0072, l_shoulder_pitch: 0.2222, l_shoulder_roll: 0.2585, l_elbow: 1.8786, r_shoulder_pitch: 0.2647, r_shoulder_roll: -0.3023, r_elbow: 1.8098, l_hip_yaw: -0.0804,
    l_hip_roll: -0.0945, l_hip_pitch: 0.5246, l_knee: 0.5877, l_ankle_pitch: 0.231, l_ankle_roll: 0.0634, r_hip_yaw: -0.0646, r_hip_roll: -0.0012, r_hip_pitch: 0.5606, r_knee: 0.6941, r_ankle_pitch: 0.3006,
    r_ankle_roll: -0.0313}
- beat: 4.75
  pose: {head_pan: -0.0513, head_tilt: 0.0022, l_shoulder_pitch: 0.1735, l_shoulder_roll: 0.2627, l_elbow: 1.8364, r_shoulder_pitch: 0.2242, r_shoulder_roll: -0.2841, r_elbow: 1.7949, l_hip_yaw: -0.0712,
    l_hip_roll: -0.1055, l_hip_pitch: 0.5165, l_knee: 0.5833, l_ankle_pitch: 0.2331, l_ankle_roll: 0.0668, r_hip_yaw: -0.0556, r_hip_roll: -0.0122, r_hip_pitch: 0.5623, r_knee: 0.7021, r_ankle_pitch: 0.3051,
    r_ankle_roll: -0.0279}
- beat: 4.875
  pose: {head_pan: -0.0545, head_tilt: 0.0141, l_shoulder_pitch: 0.1665, l_shoulder_roll: 0.2612, l_elbow: 1.8179, r_shoulder_pitch: 0.2273, r_shoulder_roll: -0.276, r_elbow: 1.7818, l_hip_yaw: -0.0707,
    l_hip_roll: -0.1124, l_hip_pitch: 0.5149, l_knee: 0.5787, l_ankle_pitch: 0.2308, l_ankle_roll: 0.0689, r_hip_yaw: -0.055, r_hip_roll: -0.0191, r_hip_pitch: 0.5666, r_knee: 0.708, r_ankle_pitch: 0.3074,
    r_ankle_roll: -0.0257}
- beat: 5
  pose: {head_pan: -0.0522, head_tilt: 0.0221, l_shoulder_pitch: 0.1948, l_shoulder_roll: 0.2549, l_elbow: 1.8138, r_shoulder_pitch: 0.248, r_shoulder_roll: -0.2889, r_elbow: 1.7721, l_hip_yaw: -0.0838,
    l_hip_roll: -0.1122, l_hip_pitch: 0.5186, l_knee: 0.5757, l_ankle_pitch: 0.2255, l_ankle_roll: 0.0689, r_hip_yaw: -0.0681, r_hip_roll: -0.0193, r_hip_pitch: 0.5688, r_knee: 0.7109, r_ankle_pitch: 0.3095,
    r_ankle_roll: -0.0253}
- beat: 5.125
  pose: {head_pan: -0.0483, head_tilt: 0.0202, l_shoulder_pitch: 0.2123, l_shoulder_roll: 0.2417, l_elbow: 1.8209, r_shoulder_pitch: 0.2416, r_shoulder_roll: -0.3125, r_elbow: 1.7773, l_hip_yaw: -0.1072,
    l_hip_roll: -0.1063, l_hip_pitch: 0.5234, l_knee: 0.5748, l_ankle_pitch: 0.2202, l_ankle_roll: 0.067, r_hip_yaw: -0.0915, r_hip_roll: -0.014, r_hip_pitch: 0.5661, r_knee: 0.7116, r_ankle_pitch: 0.3135,
    r_ankle_roll: -0.0265}
- beat: 5.25
  pose: {head_pan: -0.0465, head_tilt: 0.0089, l_shoulder_pitch: 0.1977, l_shoulder_roll: 0.2249, l_elbow: 1.8649, r_shoulder_pitch: 0.2096, r_shoulder_roll: -0.3261, r_elbow: 1.8035, l_hip_yaw: -0.1287,
    l_hip_roll: -0.0984, l_hip_pitch: 0.5286, l_knee: 0.5751, l_ankle_pitch: 0.2168, l_ankle_roll: 0.0645, r_hip_yaw: -0.1129, r_hip_roll: -0.0068, r_hip_pitch: 0.5624, r_knee: 0.7099, r_ankle_pitch: 0.3169,
    r_ankle_roll: -0.0284}
- beat: 5.375
  pose: {head_pan: -0.0449, head_tilt: -0.0058, l_shoulder_pitch: 0.1805, l_shoulder_roll: 0.2181, l_elbow: 1.9576, r_shoulder_pitch: 0.1873, r_shoulder_roll: -0.3216, r_elbow: 1.8382, l_hip_yaw: -0.144,
    l_hip_roll: -0.0891, l_hip_pitch: 0.535, l_knee: 0.5765, l_ankle_pitch: 0.2144, l_ankle_roll: 0.0614, r_hip_yaw: -0.1281, r_hip_roll: 0.0019, r_hip_pitch: 0.5602, r_knee: 0.7055, r_ankle_pitch: 0.3174,
    r_ankle_roll: -0.031}
- beat: 5.5
  pose: {head_pan: -0.039, head_tilt: -0.0167, l_shoulder_pitch: 0.1901, l_shoulder_roll: 0.2384, l_elbow: 2.0665, r_shoulder_pitch: 0.197, r_shoulder_roll: -0.3077, r_elbow: 1.8568, l_hip_yaw: -0.1548,
    l_hip_roll: -0.0792, l_hip_pitch: 0.5426, l_knee: 0.5785, l_ankle_pitch: 0.2119, l_ankle_roll: 0.0577, r_hip_yaw: -0.1387, r_hip_roll: 0.0113, r_hip_pitch: 0.5598, r_knee: 0.6997, r_ankle_pitch: 0.3153,
    r_ankle_roll: -0.0343}
- beat: 5.625
  pose: {head_pan: -0.0285, head_tilt: -0.0211, l_shoulder_pitch: 0.2042, l_shoulder_roll: 0.2918, l_elbow: 2.129, r_shoulder_pitch: 0.2366, r_shoulder_roll: -0.3109, r_elbow: 1.8316, l_hip_yaw: -0.1601,
    l_hip_roll: -0.0709, l_hip_pitch: 0.5503, l_knee: 0.5801, l_ankle_pitch: 0.2092, l_ankle_roll: 0.0543, r_hip_yaw: -0.1437, r_hip_roll: 0.0193, r_hip_pitch: 0.5618, r_knee: 0.6941, r_ankle_pitch: 0.3112,
    r_ankle_roll: -0.0374}
- beat: 5.75
  pose: {head_pan: -0.0212, head_tilt: -0.0196, l_shoulder_pitch: 0.1795, l_shoulder_roll: 0.3524, l_elbow: 2.1167, r_shoulder_pitch: 0.2795, r_shoulder_roll: -0.34, r_elbow: 1.7633, l_hip_yaw: -0.1587,
    l_hip_roll: -0.0645, l_hip_pitch: 0.5569, l_knee: 0.5823, l_ankle_pitch: 0.2082, l_ankle_roll: 0.052, r_hip_yaw: -0.142, r_hip_roll: 0.0258, r_hip_pitch: 0.5644, r_knee: 0.6878, r_ankle_pitch: 0.3058,
    r_ankle_roll: -0.0399}
- beat: 5.875
  pose: {head_pan: -0.0217, head_tilt: -0.0158, l_shoulder_pitch: 0.1144, l_shoulder_roll: 0.3891, l_elbow: 2.0457, r_shoulder_pitch: 0.3078, r_shoulder_roll: -0.3721, r_elbow: 1.6758, l_hip_yaw: -0.152,
    l_hip_roll: -0.0604, l_hip_pitch: 0.561, l_knee: 0.585, l_ankle_pitch: 0.2094, l_ankle_roll: 0.0508, r_hip_yaw: -0.135, r_hip_roll: 0.0302, r_hip_pitch: 0.5663, r_knee: 0.6817, r_ankle_pitch: 0.3006,
    r_ankle_roll: -0.0414}
- beat: 6
  pose: {head_pan: -0.0277, head_tilt: -0.014, l_shoulder_pitch: 0.0246, l_shoulder_roll: 0.3831, l_elbow: 1.962, r_shoulder_pitch: 0.3132, r_shoulder_roll: -0.3831, r_elbow: 1.5982, l_hip_yaw: -0.1406,
    l_hip_roll: -0.0609, l_hip_pitch: 0.5618, l_knee: 0.5866, l_ankle_pitch: 0.2123, l_ankle_roll: 0.0515, r_hip_yaw: -0.1233, r_hip_roll: 0.0302, r_hip_pitch: 0.5684, r_knee: 0.6779, r_ankle_pitch: 0.2968,
    r_ankle_roll: -0.0412}
- beat: 6.125
  pose: {head_pan: -0.0328, head_tilt: -0.0186, l_shoulder_pitch: -0.0766, l_shoulder_roll: 0.3367, l_elbow: 1.9093, r_shoulder_pitch: 0.2859, r_shoulder_roll: -0.3704, r_elbow: 1.5499, l_hip_yaw: -0.1223,
    l_hip_roll: -0.0658, l_hip_pitch: 0.56, l_knee: 0.5872, l_ankle_pitch: 0.2172, l_ankle_roll: 0.054, r_hip_yaw: -0.1047, r_hip_roll: 0.0259, r_hip_pitch: 0.5716, r_knee: 0.6754, r_ankle_pitch: 0.2935,
    r_ankle_roll: -0.0394}
- beat: 6.25
  pose: {head_pan: -0.0339, head_tilt: -0.0302, l_shoulder_pitch: -0.1685, l_shoulder_roll: 0.2821, l_elbow: 1.8863, r_shoulder_pitch: 0.2243, r_shoulder_roll: -0.3505, r_elbow: 1.5252, l_hip_yaw: -0.0974,
    l_hip_roll: -0.0685, l_hip_pitch: 0.5594, l_knee: 0.5907, l_ankle_pitch: 0.2249, l_ankle_roll: 0.0559, r_hip_yaw: -0.0793, r_hip_roll: 0.0239, r_hip_pitch: 0.5747, r_knee: 0.6687, r_ankle_pitch: 0.2872,
    r_ankle_roll: -0.0383}
- beat: 6.375
  pose: {head_pan: -0.0313, head_tilt: -0.0461, l_shoulder_pitch: -0.2191, l_shoulder_roll: 0.259, l_elbow: 1.8807, r_shoulder_pitch: 0.1402, r_shoulder_roll: -0.3327, r_elbow: 1.5065, l_hip_yaw: -0.0689,
    l_hip_roll: -0.0662, l_hip_pitch: 0.5623, l_knee: 0.5979, l_ankle_pitch: 0.234, l_ankle_roll: 0.0556, r_hip_yaw: -0.0503, r_hip_roll: 0.0268, r_hip_pitch: 0.5776, r_knee: 0.6566, r_ankle_pitch: 0.2771,
    r_ankle_roll: -0.0393}
- beat: 6.5
  pose: {head_pan: -0.0249, head_tilt: -0.0634, l_shoulder_pitch: -0.2048, l_shoulder_roll: 0.2904, l_elbow: 1.8839, r_shoulder_pitch: 0.0599, r_shoulder_roll: -0.3273, r_elbow: 1.486, l_hip_yaw: -0.0406,
    l_hip_roll: -0.0662, l_hip_pitch: 0.5639, l_knee: 0.6033, l_ankle_pitch: 0.2414, l_ankle_roll: 0.0554, r_hip_yaw: -0.0214, r_hip_roll: 0.0272, r_hip_pitch: 0.5816, r_knee: 0.6472, r_ankle_pitch: 0.2672,
    r_ankle_roll: -0.0399}
- beat: 6.625
  pose: {head_pan: -0.0178, head_tilt: -0.079, l_shoulder_pitch: -0.1264, l_shoulder_roll: 0.365, l_elbow: 1.8843, r_shoulder_pitch: 0.0101, r_shoulder_roll: -0.3422, r_elbow: 1.4748, l_hip_yaw: -0.0139,
    l_hip_roll: -0.0758, l_hip_pitch: 0.5592, l_knee: 0.6025, l_ankle_pitch: 0.2453, l_ankle_roll: 0.0579, r_hip_yaw: 0.0052, r_hip_roll: 0.0177, r_hip_pitch: 0.5874, r_knee: 0.6479, r_ankle_pitch: 0.262,
    r_ankle_roll: -0.0375}
- beat: 6.75
  pose: {head_pan: -0.015, head_tilt: -0.0902, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.4448, l_elbow: 1.8699, r_shoulder_pitch: -0.0148, r_shoulder_roll: -0.3558, r_elbow: 1.4636, l_hip_yaw: 0.0104,
    l_hip_roll: -0.089, l_hip_pitch: 0.5495, l_knee: 0.5996, l_ankle_pitch: 0.2486, l_ankle_roll: 0.0614, r_hip_yaw: 0.0292, r_hip_roll: 0.0044, r_hip_pitch: 0.5913, r_knee: 0.654, r_ankle_pitch: 0.2604,
    r_ankle_roll: -0.0338}
- beat: 6.875
  pose: {head_pan: -0.0167, head_tilt: -0.0963, l_shoulder_pitch: 0.0615, l_shoulder_roll: 0.508, l_elbow: 1.8487, r_shoulder_pitch: -0.0333, r_shoulder_roll: -0.3502, r_elbow: 1.447, l_hip_yaw: 0.0308,
    l_hip_roll: -0.1023, l_hip_pitch: 0.5358, l_knee: 0.5966, l_ankle_pitch: 0.2527, l_ankle_roll: 0.0648, r_hip_yaw: 0.0488, r_hip_roll: -0.0092, r_hip_pitch: 0.5913, r_knee: 0.6631, r_ankle_pitch: 0.2627,
    r_ankle_roll: -0.0301}
- beat: 7
  pose: {head_pan: -0.0204, head_tilt: -0.0958, l_shoulder_pitch: 0.1223, l_shoulder_roll: 0.5485, l_elbow: 1.8372, r_shoulder_pitch: -0.0569, r_shoulder_roll: -0.3277, r_elbow: 1.4398, l_hip_yaw: 0.0431,
    l_hip_roll: -0.1147, l_hip_pitch: 0.5221, l_knee: 0.5924, l_ankle_pitch: 0.2556, l_ankle_roll: 0.0679, r_hip_yaw: 0.0605, r_hip_roll: -0.0217, r_hip_pitch: 0.59, r_knee: 0.6741, r_ankle_pitch: 0.2682,
    r_ankle_roll: -0.0266}
- beat: 7.125
  pose: {head_pan: -0.0248, head_tilt: -0.0887, l_shoulder_pitch: 0.1677, l_shoulder_roll: 0.5604, l_elbow: 1.8294, r_shoulder_pitch: -0.0811, r_shoulder_roll: -0.3, r_elbow: 1.4432, l_hip_yaw: 0.0415,
    l_hip_roll: -0.122, l_hip_pitch: 0.517, l_knee: 0.5872, l_ankle_pitch: 0.2537, l_ankle_roll: 0.0697, r_hip_yaw: 0.0588, r_hip_roll: -0.0292, r_hip_pitch: 0.5916, r_knee: 0.6824, r_ankle_pitch: 0.273,
    r_ankle_roll: -0.0247}
- beat: 7.25
  pose: {head_pan: -0.0292, head_tilt: -0.0809, l_shoulder_pitch: 0.2, l_shoulder_roll: 0.5313, l_elbow: 1.8007, r_shoulder_pitch: -0.095, r_shoulder_roll: -0.2821, r_elbow: 1.4362, l_hip_yaw: 0.0246, l_hip_roll: -0.1232,
    l_hip_pitch: 0.5219, l_knee: 0.5816, l_ankle_pitch: 0.2464, l_ankle_roll: 0.0701, r_hip_yaw: 0.0422, r_hip_roll: -0.0303, r_hip_pitch: 0.596, r_knee: 0.687, r_ankle_pitch: 0.2764, r_ankle_roll: -0.0245}
- beat: 7.375
  pose: {head_pan: -0.033, head_tilt: -0.0765, l_shoulder_pitch: 0.1998, l_shoulder_roll: 0.4523, l_elbow: 1.7471, r_shoulder_pitch: -0.092, r_shoulder_roll: -0.2905, r_elbow: 1.4129, l_hip_yaw: -0.0048,
    l_hip_roll: -0.1217, l_hip_pitch: 0.5317, l_knee: 0.5747, l_ankle_pitch: 0.2354, l_ankle_roll: 0.0706, r_hip_yaw: 0.0133, r_hip_roll: -0.0287, r_hip_pitch: 0.6013, r_knee: 0.6911, r_ankle_pitch: 0.2809,
    r_ankle_roll: -0.0241}
- beat: 7.5
  pose: {head_pan: -0.0365, head_tilt: -0.0747, l_shoulder_pitch: 0.1577, l_shoulder_roll: 0.3453, l_elbow: 1.6862, r_shoulder_pitch: -0.0744, r_shoulder_roll: -0.3274, r_elbow: 1.3903, l_hip_yaw: -0.0411,
    l_hip_roll: -0.1173, l_hip_pitch: 0.5424, l_knee: 0.5685, l_ankle_pitch: 0.2239, l_ankle_roll: 0.0709, r_hip_yaw: -0.0225, r_hip_roll: -0.0245, r_hip_pitch: 0.6045, r_knee: 0.6948, r_ankle_pitch: 0.2869,
    r_ankle_roll: -0.0237}
- beat: 7.625
  pose: {head_pan: -0.0391, head_tilt: -0.0702, l_shoulder_pitch: 0.1093, l_shoulder_roll: 0.2763, l_elbow: 1.6426, r_shoulder_pitch: -0.0508, r_shoulder_roll: -0.3721, r_elbow: 1.3866, l_hip_yaw: -0.0826,
    l_hip_roll: -0.1051, l_hip_pitch: 0.555, l_knee: 0.5654, l_ankle_pitch: 0.2129, l_ankle_roll: 0.0681, r_hip_yaw: -0.0637, r_hip_roll: -0.0131, r_hip_pitch: 0.6038, r_knee: 0.6947, r_ankle_pitch: 0.2923,
    r_ankle_roll: -0.0258}
- beat: 7.75
  pose: {head_pan: -0.0389, head_tilt: -0.0597, l_shoulder_pitch: 0.0783, l_shoulder_roll: 0.2749, l_elbow: 1.6201, r_shoulder_pitch: -0.0242, r_shoulder_roll: -0.4057, r_elbow: 1.3875, l_hip_yaw: -0.1265,
    l_hip_roll: -0.0881, l_hip_pitch: 0.5683, l_knee: 0.5639, l_ankle_pitch: 0.202, l_ankle_roll: 0.0625, r_hip_yaw: -0.1075, r_hip_roll: 0.0027, r_hip_pitch: 0.601, r_knee: 0.6928, r_ankle_pitch: 0.2975,
    r_ankle_roll: -0.0302}
- beat: 7.875
  pose: {head_pan: -0.0351, head_tilt: -0.0453, l_shoulder_pitch: 0.044, l_shoulder_roll: 0.3118, l_elbow: 1.6105, r_shoulder_pitch: 0.0027, r_shoulder_roll: -0.418, r_elbow: 1.3824, l_hip_yaw: -0.1668,
    l_hip_roll: -0.0697, l_hip_pitch: 0.5776, l_knee: 0.5651, l_ankle_pitch: 0.1948, l_ankle_roll: 0.0554, r_hip_yaw: -0.1481, r_hip_roll: 0.0194, r_hip_pitch: 0.5934, r_knee: 0.6902, r_ankle_pitch: 0.3035,
    r_ankle_roll: -0.0356}
- beat: 8
  pose: {head_pan: -0.0297, head_tilt: -0.0317, l_shoulder_pitch: -0.015, l_shoulder_roll: 0.3515, l_elbow: 1.6139, r_shoulder_pitch: 0.0204, r_shoulder_roll: -0.4074, r_elbow: 1.3823, l_hip_yaw: -0.2008,
    l_hip_roll: -0.0521, l_hip_pitch: 0.5797, l_knee: 0.5701, l_ankle_pitch: 0.1936, l_ankle_roll: 0.0483, r_hip_yaw: -0.1828, r_hip_roll: 0.0352, r_hip_pitch: 0.5787, r_knee: 0.6869, r_ankle_pitch: 0.3113,
    r_ankle_roll: -0.0408}
- beat: 8.125
  pose: {head_pan: -0.0246, head_tilt: -0.0226, l_shoulder_pitch: -0.0941, l_shoulder_roll: 0.3772, l_elbow: 1.6328, r_shoulder_pitch: 0.0295, r_shoulder_roll: -0.3895, r_elbow: 1.3923, l_hip_yaw: -0.2279,
    l_hip_roll: -0.0404, l_hip_pitch: 0.5752, l_knee: 0.5757, l_ankle_pitch: 0.1963, l_ankle_roll: 0.0433, r_hip_yaw: -0.2109, r_hip_roll: 0.0452, r_hip_pitch: 0.5606, r_knee: 0.686, r_ankle_pitch: 0.3211,
    r_ankle_roll: -0.0439}
- beat: 8.25
  pose: {head_pan: -0.0202, head_tilt: -0.0181, l_shoulder_pitch: -0.1742, l_shoulder_roll: 0.3761, l_elbow: 1.6547, r_shoulder_pitch: 0.048, r_shoulder_roll: -0.3803, r_elbow: 1.3969, l_hip_yaw: -0.2446,
    l_hip_roll: -0.0376, l_hip_pitch: 0.5667, l_knee: 0.5794, l_ankle_pitch: 0.2003, l_ankle_roll: 0.0421, r_hip_yaw: -0.2286, r_hip_roll: 0.0468, r_hip_pitch: 0.5453, r_knee: 0.6885, r_ankle_pitch: 0.3308,
    r_ankle_roll: -0.0439}
- beat: 8.375
  pose: {head_pan: -0.0153, head_tilt: -0.0163, l_shoulder_pitch: -0.2369, l_shoulder_roll: 0.3419, l_elbow: 1.6688, r_shoulder_pitch: 0.0794, r_shoulder_roll: -0.3741, r_elbow: 1.3915, l_hip_yaw: -0.246,
    l_hip_roll: -0.039, l_hip_pitch: 0.5576, l_knee: 0.5841, l_ankle_pitch: 0.2064, l_ankle_roll: 0.043, r_hip_yaw: -0.2306, r_hip_roll: 0.0454, r_hip_pitch: 0.5338, r_knee: 0.6896, r_ankle_pitch: 0.3358,
    r_ankle_roll: -0.0428}
- beat: 8.5
  pose: {head_pan: -0.0101, head_tilt: -0.0153, l_shoulder_pitch: -0.2662, l_shoulder_roll: 0.2915, l_elbow: 1.6819, r_shoulder_pitch: 0.1015, r_shoulder_roll: -0.3482, r_elbow: 1.39, l_hip_yaw: -0.2304,
    l_hip_roll: -0.0326, l_hip_pitch: 0.554, l_knee: 0.5962, l_ankle_pitch: 0.2172, l_ankle_roll: 0.0416, r_hip_yaw: -0.2152, r_hip_roll: 0.0531, r_hip_pitch: 0.5237, r_knee: 0.6794, r_ankle_pitch: 0.3309,
    r_ankle_roll: -0.0453}
- beat: 8.625
  pose: {head_pan: -0.0081, head_tilt: -0.0161, l_shoulder_pitch: -0.2581, l_shoulder_roll: 0.2581, l_elbow: 1.713, r_shoulder_pitch: 0.0894, r_shoulder_roll: -0.2998, r_elbow: 1.4023, l_hip_yaw: -0.2019,
    l_hip_roll: -0.0139, l_hip_pitch: 0.5598, l_knee: 0.6162, l_ankle_pitch: 0.2315, l_ankle_roll: 0.0359, r_hip_yaw: -0.1864, r_hip_roll: 0.0735, r_hip_pitch: 0.5165, r_knee: 0.6563, r_ankle_pitch: 0.3153,
    r_ankle_roll: -0.0528}
- beat: 8.75
  pose: {head_pan: -0.0104, head_tilt: -0.0214, l_shoulder_pitch: -0.227, l_shoulder_roll: 0.2517, l_elbow: 1.7618, r_shoulder_pitch: 0.0573, r_shoulder_roll: -0.2656, r_elbow: 1.4213, l_hip_yaw: -0.1646,
    l_hip_roll: 0.0019, l_hip_pitch: 0.5681, l_knee: 0.6347, l_ankle_pitch: 0.245, l_ankle_roll: 0.0311, r_hip_yaw: -0.1484, r_hip_roll: 0.0912, r_hip_pitch: 0.516, r_knee: 0.6333, r_ankle_pitch: 0.2965,
    r_ankle_roll: -0.0597}
- beat: 8.875
  pose: {head_pan: -0.0136, head_tilt: -0.0296, l_shoulder_pitch: -0.1791, l_shoulder_roll: 0.2684, l_elbow: 1.8063, r_shoulder_pitch: 0.0315, r_shoulder_roll: -0.2659, r_elbow: 1.44, l_hip_yaw: -0.1213,
    l_hip_roll: 0.0045, l_hip_pitch: 0.5724, l_knee: 0.6454, l_ankle_pitch: 0.2552, l_ankle_roll: 0.0307, r_hip_yaw: -0.1044, r_hip_roll: 0.0957, r_hip_pitch: 0.5226, r_knee: 0.6193, r_ankle_pitch: 0.2797,
    r_ankle_roll: -0.062}
- beat: 9
  pose: {head_pan: -0.0157, head_tilt: -0.0342, l_shoulder_pitch: -0.1202, l_shoulder_roll: 0.2983, l_elbow: 1.8208, r_shoulder_pitch: 0.0224, r_shoulder_roll: -0.2809, r_elbow: 1.4414, l_hip_yaw: -0.0763,
    l_hip_roll: -0.0037, l_hip_pitch: 0.5714, l_knee: 0.6492, l_ankle_pitch: 0.2627, l_ankle_roll: 0.0337, r_hip_yaw: -0.0589, r_hip_roll: 0.0889, r_hip_pitch: 0.5328, r_knee: 0.6135, r_ankle_pitch: 0.2664,
    r_ankle_roll: -0.0606}
- beat: 9.125
  pose: {head_pan: -0.0187, head_tilt: -0.0332, l_shoulder_pitch: -0.0748, l_shoulder_roll: 0.3218, l_elbow: 1.8077, r_shoulder_pitch: 0.0201, r_shoulder_roll: -0.284, r_elbow: 1.412, l_hip_yaw: -0.0314,
    l_hip_roll: -0.0179, l_hip_pitch: 0.564, l_knee: 0.6493, l_ankle_pitch: 0.2702, l_ankle_roll: 0.0384, r_hip_yaw: -0.0138, r_hip_roll: 0.0756, r_hip_pitch: 0.5416, r_knee: 0.6134, r_ankle_pitch: 0.2573,
    r_ankle_roll: -0.0567}
- beat: 9.25
  pose: {head_pan: -0.0228, head_tilt: -0.03, l_shoulder_pitch: -0.0547, l_shoulder_roll: 0.3355, l_elbow: 1.7876, r_shoulder_pitch: 0.0138, r_shoulder_roll: -0.2807, r_elbow: 1.378, l_hip_yaw: 0.0126,
    l_hip_roll: -0.0364, l_hip_pitch: 0.5518, l_knee: 0.6462, l_ankle_pitch: 0.2776, l_ankle_roll: 0.0443, r_hip_yaw: 0.0299, r_hip_roll: 0.0573, r_hip_pitch: 0.5493, r_knee: 0.6176, r_ankle_pitch: 0.2518,
    r_ankle_roll: -0.0509}
- beat: 9.375
  pose: {head_pan: -0.0274, head_tilt: -0.0252, l_shoulder_pitch: -0.0535, l_shoulder_roll: 0.3504, l_elbow: 1.7718, r_shoulder_pitch: -0.0056, r_shoulder_roll: -0.2816, r_elbow: 1.3643, l_hip_yaw: 0.0517,
    l_hip_roll: -0.0558, l_hip_pitch: 0.539, l_knee: 0.6407, l_ankle_pitch: 0.2836, l_ankle_roll: 0.0504, r_hip_yaw: 0.0689, r_hip_roll: 0.0375, r_hip_pitch: 0.557, r_knee: 0.624, r_ankle_pitch: 0.2488,
    r_ankle_roll: -0.0445}
- beat: 9.5
  pose: {head_pan: -0.032, head_tilt: -0.0211, l_shoulder_pitch: -0.0625, l_shoulder_roll: 0.3746, l_elbow: 1.7625, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.2845, r_elbow: 1.3695, l_hip_yaw: 0.0819,
    l_hip_roll: -0.0709, l_hip_pitch: 0.5275, l_knee: 0.6359, l_ankle_pitch: 0.2888, l_ankle_roll: 0.0547, r_hip_yaw: 0.0988, r_hip_roll: 0.0217, r_hip_pitch: 0.5621, r_knee: 0.63, r_ankle_pitch: 0.2478,
    r_ankle_roll: -0.0394}
- beat: 9.625
  pose: {head_pan: -0.036, head_tilt: -0.0215, l_shoulder_pitch: -0.0759, l_shoulder_roll: 0.3998, l_elbow: 1.7543, r_shoulder_pitch: -0.0945, r_shoulder_roll: -0.2744, r_elbow: 1.3803, l_hip_yaw: 0.1002,
    l_hip_roll: -0.0784, l_hip_pitch: 0.5186, l_knee: 0.634, l_ankle_pitch: 0.2937, l_ankle_roll: 0.0563, r_hip_yaw: 0.1168, r_hip_roll: 0.0136, r_hip_pitch: 0.5627, r_knee: 0.6336, r_ankle_pitch: 0.2487,
    r_ankle_roll: -0.0372}
- beat: 9.75
  pose: {head_pan: -0.0393, head_tilt: -0.025, l_shoulder_pitch: -0.0937, l_shoulder_roll: 0.4039, l_elbow: 1.739, r_shoulder_pitch: -0.1475, r_shoulder_roll: -0.2477, r_elbow: 1.388, l_hip_yaw: 0.1061,
    l_hip_roll: -0.0819, l_hip_pitch: 0.512, l_knee: 0.6324, l_ankle_pitch: 0.2967, l_ankle_roll: 0.0567, r_hip_yaw: 0.1225, r_hip_roll: 0.0099, r_hip_pitch: 0.5609, r_knee: 0.6371, r_ankle_pitch: 0.2519,
    r_ankle_roll: -0.0366}
- beat: 9.875
  pose: {head_pan: -0.0421, head_tilt: -0.032, l_shoulder_pitch: -0.115, l_shoulder_roll: 0.3707, l_elbow: 1.7091, r_shoulder_pitch: -0.1869, r_shoulder_roll: -0.2179, r_elbow: 1.3879, l_hip_yaw: 0.1012,
    l_hip_roll: -0.087, l_hip_pitch: 0.5054, l_knee: 0.6277, l_ankle_pitch: 0.2963, l_ankle_roll: 0.0582, r_hip_yaw: 0.1173, r_hip_roll: 0.005, r_hip_pitch: 0.5587, r_knee: 0.6441, r_ankle_pitch: 0.2588,
    r_ankle_roll: -0.0352}
- beat: 10
  pose: {head_pan: -0.044, head_tilt: -0.0444, l_shoulder_pitch: -0.1325, l_shoulder_roll: 0.3082, l_elbow: 1.6567, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.2041, r_elbow: 1.3854, l_hip_yaw: 0.0884,
    l_hip_roll: -0.0959, l_hip_pitch: 0.4986, l_knee: 0.6192, l_ankle_pitch: 0.2923, l_ankle_roll: 0.0617, r_hip_yaw: 0.1044, r_hip_roll: -0.0036, r_hip_pitch: 0.5579, r_knee: 0.6555, r_ankle_pitch: 0.2686,
    r_ankle_roll: -0.0321}
- beat: 10.125
  pose: {head_pan: -0.0449, head_tilt: -0.057, l_shoulder_pitch: -0.131, l_shoulder_roll: 0.2558, l_elbow: 1.5764, r_shoulder_pitch: -0.1806, r_shoulder_roll: -0.2156, r_elbow: 1.3849, l_hip_yaw: 0.0703,
    l_hip_roll: -0.1057, l_hip_pitch: 0.4951, l_knee: 0.6093, l_ankle_pitch: 0.2848, l_ankle_roll: 0.0658, r_hip_yaw: 0.0863, r_hip_roll: -0.013, r_hip_pitch: 0.5597, r_knee: 0.6678, r_ankle_pitch: 0.2778,
    r_ankle_roll: -0.0283}
- beat: 10.25
  pose: {head_pan: -0.0434, head_tilt: -0.0643, l_shoulder_pitch: -0.106, l_shoulder_roll: 0.2406, l_elbow: 1.4665, r_shoulder_pitch: -0.1306, r_shoulder_roll: -0.2522, r_elbow: 1.3715, l_hip_yaw: 0.0479,
    l_hip_roll: -0.1127, l_hip_pitch: 0.4957, l_knee: 0.6005, l_ankle_pitch: 0.2754, l_ankle_roll: 0.0689, r_hip_yaw: 0.0639, r_hip_roll: -0.0196, r_hip_pitch: 0.5626, r_knee: 0.6783, r_ankle_pitch: 0.2852,
    r_ankle_roll: -0.0255}
- beat: 10.375
  pose: {head_pan: -0.0396, head_tilt: -0.0666, l_shoulder_pitch: -0.07, l_shoulder_roll: 0.2585, l_elbow: 1.3321, r_shoulder_pitch: -0.0645, r_shoulder_roll: -0.3079, r_elbow: 1.3371, l_hip_yaw: 0.0232,
    l_hip_roll: -0.1156, l_hip_pitch: 0.4968, l_knee: 0.5947, l_ankle_pitch: 0.2669, l_ankle_roll: 0.0705, r_hip_yaw: 0.0391, r_hip_roll: -0.0221, r_hip_pitch: 0.5622, r_knee: 0.6866, r_ankle_pitch: 0.2922,
    r_ankle_roll: -0.0243}
- beat: 10.5
  pose: {head_pan: -0.035, head_tilt: -0.0637, l_shoulder_pitch: -0.0393, l_shoulder_roll: 0.2896, l_elbow: 1.1847, r_shoulder_pitch: -0.0038, r_shoulder_roll: -0.3696, r_elbow: 1.2915, l_hip_yaw: -0.001,
    l_hip_roll: -0.1143, l_hip_pitch: 0.4966, l_knee: 0.5925, l_ankle_pitch: 0.2615, l_ankle_roll: 0.0705, r_hip_yaw: 0.0147, r_hip_roll: -0.0205, r_hip_pitch: 0.5574, r_knee: 0.6922, r_ankle_pitch: 0.2993,
    r_ankle_roll: -0.0246}
- beat: 10.625
  pose: {head_pan: -0.0303, head_tilt: -0.0536, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.3194, l_elbow: 1.0341, r_shoulder_pitch: 0.0413, r_shoulder_roll: -0.4267, r_elbow: 1.2405, l_hip_yaw: -0.0215,
    l_hip_roll: -0.1114, l_hip_pitch: 0.4968, l_knee: 0.5918, l_ankle_pitch: 0.258, l_ankle_roll: 0.0698, r_hip_yaw: -0.006, r_hip_roll: -0.0174, r_hip_pitch: 0.5522, r_knee: 0.6953, r_ankle_pitch: 0.3051,
    r_ankle_roll: -0.0254}
- beat: 10.75
  pose: {head_pan: -0.0252, head_tilt: -0.0389, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.3419, l_elbow: 0.8844, r_shoulder_pitch: 0.0732, r_shoulder_roll: -0.4733, r_elbow: 1.1765, l_hip_yaw: -0.0358,
    l_hip_roll: -0.1102, l_hip_pitch: 0.4969, l_knee: 0.5906, l_ankle_pitch: 0.2557, l_ankle_roll: 0.0696, r_hip_yaw: -0.0205, r_hip_roll: -0.0163, r_hip_pitch: 0.5491, r_knee: 0.6979, r_ankle_pitch: 0.3098,
    r_ankle_roll: -0.0255}
- beat: 10.875
  pose: {head_pan: -0.0197, head_tilt: -0.0254, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.3566, l_elbow: 0.7419, r_shoulder_pitch: 0.0945, r_shoulder_roll: -0.4989, r_elbow: 1.0966, l_hip_yaw: -0.0408,
    l_hip_roll: -0.1111, l_hip_pitch: 0.4952, l_knee: 0.5894, l_ankle_pitch: 0.2559, l_ankle_roll: 0.07, r_hip_yaw: -0.0255, r_hip_roll: -0.0173, r_hip_pitch: 0.5474, r_knee: 0.7001, r_ankle_pitch: 0.3134,
    r_ankle_roll: -0.0251}
- beat: 11
  pose: {head_pan: -0.0141, head_tilt: -0.0156, l_shoulder_pitch: -0.0637, l_shoulder_roll: 0.366, l_elbow: 0.6221, r_shoulder_pitch: 0.1024, r_shoulder_roll: -0.4867, r_elbow: 1.01, l_hip_yaw: -0.0325,
    l_hip_roll: -0.1104, l_hip_pitch: 0.4921, l_knee: 0.5914, l_ankle_pitch: 0.2608, l_ankle_roll: 0.0694, r_hip_yaw: -0.0172, r_hip_roll: -0.0165, r_hip_pitch: 0.545, r_knee: 0.6981, r_ankle_pitch: 0.3136,
    r_ankle_roll: -0.0257}
- beat: 11.125
  pose: {head_pan: -0.0093, head_tilt: -0.0075, l_shoulder_pitch: -0.1012, l_shoulder_roll: 0.3699, l_elbow: 0.5365, r_shoulder_pitch: 0.0866, r_shoulder_roll: -0.4396, r_elbow: 0.9254, l_hip_yaw: -0.0131,
    l_hip_roll: -0.1058, l_hip_pitch: 0.4891, l_knee: 0.5975, l_ankle_pitch: 0.27, l_ankle_roll: 0.067, r_hip_yaw: 0.0022, r_hip_roll: -0.0118, r_hip_pitch: 0.5418, r_knee: 0.6907, r_ankle_pitch: 0.3095,
    r_ankle_roll: -0.0282}
- beat: 11.25
  pose: {head_pan: -0.0058, head_tilt: -0.0009, l_shoulder_pitch: -0.1258, l_shoulder_roll: 0.3657, l_elbow: 0.486, r_shoulder_pitch: 0.0449, r_shoulder_roll: -0.3844, r_elbow: 0.84, l_hip_yaw: 0.0118,
    l_hip_roll: -0.1015, l_hip_pitch: 0.4842, l_knee: 0.6044, l_ankle_pitch: 0.2811, l_ankle_roll: 0.0646, r_hip_yaw: 0.0271, r_hip_roll: -0.0075, r_hip_pitch: 0.538, r_knee: 0.6829, r_ankle_pitch: 0.3049,
    r_ankle_roll: -0.0306}
- beat: 11.375
  pose: {head_pan: -0.0045, head_tilt: 0.0042, l_shoulder_pitch: -0.1294, l_shoulder_roll: 0.3565, l_elbow: 0.4734, r_shoulder_pitch: -0.0108, r_shoulder_roll: -0.3419, r_elbow: 0.7521, l_hip_yaw: 0.0394,
    l_hip_roll: -0.1005, l_hip_pitch: 0.4757, l_knee: 0.6102, l_ankle_pitch: 0.2925, l_ankle_roll: 0.0635, r_hip_yaw: 0.0543, r_hip_roll: -0.0068, r_hip_pitch: 0.5338, r_knee: 0.6784, r_ankle_pitch: 0.3019,
    r_ankle_roll: -0.0314}
- beat: 11.5
  pose: {head_pan: -0.0055, head_tilt: 0.0095, l_shoulder_pitch: -0.1044, l_shoulder_roll: 0.3504, l_elbow: 0.4946, r_shoulder_pitch: -0.0615, r_shoulder_roll: -0.3122, r_elbow: 0.6649, l_hip_yaw: 0.0681,
    l_hip_roll: -0.1017, l_hip_pitch: 0.467, l_knee: 0.6146, l_ankle_pitch: 0.3025, l_ankle_roll: 0.0631, r_hip_yaw: 0.0827, r_hip_roll: -0.0086, r_hip_pitch: 0.5315, r_knee: 0.6759, r_ankle_pitch: 0.2984,
    r_ankle_roll: -0.0312}
- beat: 11.625
  pose: {head_pan: -0.0088, head_tilt: 0.0151, l_shoulder_pitch: -0.0526, l_shoulder_roll: 0.3466, l_elbow: 0.5281, r_shoulder_pitch: -0.0982, r_shoulder_roll: -0.288, r_elbow: 0.5822, l_hip_yaw: 0.0972,
    l_hip_roll: -0.1045, l_hip_pitch: 0.4587, l_knee: 0.6176, l_ankle_pitch: 0.3105, l_ankle_roll: 0.0631, r_hip_yaw: 0.1113, r_hip_roll: -0.0123, r_hip_pitch: 0.5313, r_knee: 0.6749, r_ankle_pitch: 0.2943,
    r_ankle_roll: -0.0301}
- beat: 11.75
  pose: {head_pan: -0.0144, head_tilt: 0.021, l_shoulder_pitch: 0.0111, l_shoulder_roll: 0.3404, l_elbow: 0.5714, r_shoulder_pitch: -0.1236, r_shoulder_roll: -0.268, r_elbow: 0.519, l_hip_yaw: 0.1266, l_hip_roll: -0.1095,
    l_hip_pitch: 0.4489, l_knee: 0.6193, l_ankle_pitch: 0.3176, l_ankle_roll: 0.064, r_hip_yaw: 0.1401, r_hip_roll: -0.0185, r_hip_pitch: 0.5318, r_knee: 0.6764, r_ankle_pitch: 0.2909, r_ankle_roll: -0.028}
- beat: 11.875
  pose: {head_pan: -0.0223, head_tilt: 0.0286, l_shoulder_pitch: 0.073, l_shoulder_roll: 0.3332, l_elbow: 0.6377, r_shoulder_pitch: -0.1417, r_shoulder_roll: -0.252, r_elbow: 0.4933, l_hip_yaw: 0.1549,
    l_hip_roll: -0.1151, l_hip_pitch: 0.4397, l_knee: 0.6202, l_ankle_pitch: 0.3234, l_ankle_roll: 0.0652, r_hip_yaw: 0.1677, r_hip_roll: -0.0256, r_hip_pitch: 0.5331, r_knee: 0.6786, r_ankle_pitch: 0.2874,
    r_ankle_roll: -0.0253}
- beat: 12
  pose: {head_pan: -0.0297, head_tilt: 0.038, l_shoulder_pitch: 0.1285, l_shoulder_roll: 0.3282, l_elbow: 0.7338, r_shoulder_pitch: -0.1526, r_shoulder_roll: -0.2379, r_elbow: 0.5049, l_hip_yaw: 0.1773,
    l_hip_roll: -0.1192, l_hip_pitch: 0.4359, l_knee: 0.6211, l_ankle_pitch: 0.3264, l_ankle_roll: 0.0661, r_hip_yaw: 0.1899, r_hip_roll: -0.0311, r_hip_pitch: 0.5368, r_knee: 0.6786, r_ankle_pitch: 0.2821,
    r_ankle_roll: -0.0229}
- beat: 12.125
  pose: {head_pan: -0.0322, head_tilt: 0.0468, l_shoulder_pitch: 0.1741, l_shoulder_roll: 0.325, l_elbow: 0.8501, r_shoulder_pitch: -0.1527, r_shoulder_roll: -0.2225, r_elbow: 0.528, l_hip_yaw: 0.1898,
    l_hip_roll: -0.1204, l_hip_pitch: 0.4386, l_knee: 0.6223, l_ankle_pitch: 0.3263, l_ankle_roll: 0.0664, r_hip_yaw: 0.2024, r_hip_roll: -0.0331, r_hip_pitch: 0.5419, r_knee: 0.6757, r_ankle_pitch: 0.2755,
    r_ankle_roll: -0.0218}
- beat: 12.25
  pose: {head_pan: -0.0304, head_tilt: 0.0538, l_shoulder_pitch: 0.2018, l_shoulder_roll: 0.3235, l_elbow: 0.9824, r_shoulder_pitch: -0.1396, r_shoulder_roll: -0.2075, r_elbow: 0.5485, l_hip_yaw: 0.1907,
    l_hip_roll: -0.1186, l_hip_pitch: 0.4466, l_knee: 0.6238, l_ankle_pitch: 0.3235, l_ankle_roll: 0.066, r_hip_yaw: 0.2035, r_hip_roll: -0.0313, r_hip_pitch: 0.5469, r_knee: 0.6707, r_ankle_pitch: 0.2691,
    r_ankle_roll: -0.0222}
- beat: 12.375
  pose: {head_pan: -0.0272, head_tilt: 0.0611, l_shoulder_pitch: 0.2106, l_shoulder_roll: 0.3186, l_elbow: 1.1271, r_shoulder_pitch: -0.1158, r_shoulder_roll: -0.2029, r_elbow: 0.5686, l_hip_yaw: 0.1795,
    l_hip_roll: -0.1166, l_hip_pitch: 0.4577, l_knee: 0.6233, l_ankle_pitch: 0.3173, l_ankle_roll: 0.0661, r_hip_yaw: 0.193, r_hip_roll: -0.0287, r_hip_pitch: 0.5524, r_knee: 0.6665, r_ankle_pitch: 0.2648,
    r_ankle_roll: -0.0228}
- beat: 12.5
  pose: {head_pan: -0.0237, head_tilt: 0.0688, l_shoulder_pitch: 0.2187, l_shoulder_roll: 0.3029, l_elbow: 1.2773, r_shoulder_pitch: -0.09, r_shoulder_roll: -0.2205, r_elbow: 0.6014, l_hip_yaw: 0.1569,
    l_hip_roll: -0.1172, l_hip_pitch: 0.4698, l_knee: 0.6192, l_ankle_pitch: 0.3071, l_ankle_roll: 0.0679, r_hip_yaw: 0.1711, r_hip_roll: -0.0281, r_hip_pitch: 0.5587, r_knee: 0.6661, r_ankle_pitch: 0.2641,
    r_ankle_roll: -0.0223}
- beat: 12.625
  pose: {head_pan: -0.0207, head_tilt: 0.0724, l_shoulder_pitch: 0.2636, l_shoulder_roll: 0.2811, l_elbow: 1.4283, r_shoulder_pitch: -0.0731, r_shoulder_roll: -0.256, r_elbow: 0.6558, l_hip_yaw: 0.1249,
    l_hip_roll: -0.1172, l_hip_pitch: 0.4841, l_knee: 0.6133, l_ankle_pitch: 0.2938, l_ankle_roll: 0.07, r_hip_yaw: 0.1399, r_hip_roll: -0.0267, r_hip_pitch: 0.5655, r_knee: 0.667, r_ankle_pitch: 0.2649,
    r_ankle_roll: -0.0217}
- beat: 12.75
  pose: {head_pan: -0.0177, head_tilt: 0.0685, l_shoulder_pitch: 0.3632, l_shoulder_roll: 0.25, l_elbow: 1.5793, r_shoulder_pitch: -0.0671, r_shoulder_roll: -0.3021, r_elbow: 0.7183, l_hip_yaw: 0.0849,
    l_hip_roll: -0.1165, l_hip_pitch: 0.4994, l_knee: 0.6061, l_ankle_pitch: 0.2777, l_ankle_roll: 0.0721, r_hip_yaw: 0.1008, r_hip_roll: -0.0246, r_hip_pitch: 0.5723, r_knee: 0.6697, r_ankle_pitch: 0.2673,
    r_ankle_roll: -0.0212}
- beat: 12.875
  pose: {head_pan: -0.0137, head_tilt: 0.0554, l_shoulder_pitch: 0.4997, l_shoulder_roll: 0.1995, l_elbow: 1.7304, r_shoulder_pitch: -0.0673, r_shoulder_roll: -0.3544, r_elbow: 0.7623, l_hip_yaw: 0.0424,
    l_hip_roll: -0.1174, l_hip_pitch: 0.5101, l_knee: 0.5976, l_ankle_pitch: 0.262, l_ankle_roll: 0.0748, r_hip_yaw: 0.0588, r_hip_roll: -0.0245, r_hip_pitch: 0.5762, r_knee: 0.6767, r_ankle_pitch: 0.2738,
    r_ankle_roll: -0.0195}
- beat: 13
  pose: {head_pan: -0.0095, head_tilt: 0.0348, l_shoulder_pitch: 0.6388, l_shoulder_roll: 0.141, l_elbow: 1.8805, r_shoulder_pitch: -0.0691, r_shoulder_roll: -0.4018, r_elbow: 0.7771, l_hip_yaw: 0.0052,
    l_hip_roll: -0.1189, l_hip_pitch: 0.5121, l_knee: 0.5912, l_ankle_pitch: 0.2516, l_ankle_roll: 0.0773, r_hip_yaw: 0.0214, r_hip_roll: -0.0255, r_hip_pitch: 0.5734, r_knee: 0.6863, r_ankle_pitch: 0.2842,
    r_ankle_roll: -0.0175}
- beat: 13.125
  pose: {head_pan: -0.0068, head_tilt: 0.0136, l_shoulder_pitch: 0.7484, l_shoulder_roll: 0.1046, l_elbow: 2.0221, r_shoulder_pitch: -0.0753, r_shoulder_roll: -0.4303, r_elbow: 0.783, l_hip_yaw: -0.0241,
    l_hip_roll: -0.1169, l_hip_pitch: 0.508, l_knee: 0.5901, l_ankle_pitch: 0.2481, l_ankle_roll: 0.0778, r_hip_yaw: -0.0084, r_hip_roll: -0.0231, r_hip_pitch: 0.5628, r_knee: 0.6933, r_ankle_pitch: 0.2953,
    r_ankle_roll: -0.0172}
- beat: 13.25
  pose: {head_pan: -0.0046, head_tilt: -0.0029, l_shoulder_pitch: 0.8119, l_shoulder_roll: 0.0995, l_elbow: 2.1333, r_shoulder_pitch: -0.0904, r_shoulder_roll: -0.4362, r_elbow: 0.796, l_hip_yaw: -0.0473,
    l_hip_roll: -0.1103, l_hip_pitch: 0.5011, l_knee: 0.5941, l_ankle_pitch: 0.25, l_ankle_roll: 0.0758, r_hip_yaw: -0.0324, r_hip_roll: -0.0165, r_hip_pitch: 0.5466, r_knee: 0.6961, r_ankle_pitch: 0.3056,
    r_ankle_roll: -0.0192}
- beat: 13.375
  pose: {head_pan: -0.0028, head_tilt: -0.0138, l_shoulder_pitch: 0.8381, l_shoulder_roll: 0.1145, l_elbow: 2.191, r_shoulder_pitch: -0.1134, r_shoulder_roll: -0.4248, r_elbow: 0.8175, l_hip_yaw: -0.0661,
    l_hip_roll: -0.1005, l_hip_pitch: 0.4939, l_knee: 0.6014, l_ankle_pitch: 0.255, l_ankle_roll: 0.072, r_hip_yaw: -0.0522, r_hip_roll: -0.0066, r_hip_pitch: 0.5279, r_knee: 0.6953, r_ankle_pitch: 0.3141,
    r_ankle_roll: -0.0229}
- beat: 13.5
  pose: {head_pan: -0.0036, head_tilt: -0.0201, l_shoulder_pitch: 0.8446, l_shoulder_roll: 0.1337, l_elbow: 2.1989, r_shoulder_pitch: -0.1347, r_shoulder_roll: -0.402, r_elbow: 0.8393, l_hip_yaw: -0.0798,
    l_hip_roll: -0.0874, l_hip_pitch: 0.4887, l_knee: 0.6118, l_ankle_pitch: 0.2618, l_ankle_roll: 0.0669, r_hip_yaw: -0.0667, r_hip_roll: 0.0065, r_hip_pitch: 0.5091, r_knee: 0.6901, r_ankle_pitch: 0.3191,
    r_ankle_roll: -0.0279}
- beat: 13.625
  pose: {head_pan: -0.008, head_tilt: -0.023, l_shoulder_pitch: 0.8357, l_shoulder_roll: 0.1544, l_elbow: 2.1859, r_shoulder_pitch: -0.1458, r_shoulder_roll: -0.3705, r_elbow: 0.8581, l_hip_yaw: -0.0882,
    l_hip_roll: -0.0709, l_hip_pitch: 0.4882, l_knee: 0.6242, l_ankle_pitch: 0.2689, l_ankle_roll: 0.0605, r_hip_yaw: -0.0756, r_hip_roll: 0.0229, r_hip_pitch: 0.4936, r_knee: 0.6803, r_ankle_pitch: 0.3192,
    r_ankle_roll: -0.0342}
- beat: 13.75
  pose: {head_pan: -0.0148, head_tilt: -0.0227, l_shoulder_pitch: 0.7997, l_shoulder_roll: 0.185, l_elbow: 2.1625, r_shoulder_pitch: -0.1464, r_shoulder_roll: -0.3327, r_elbow: 0.8769, l_hip_yaw: -0.0925,
    l_hip_roll: -0.0522, l_hip_pitch: 0.4945, l_knee: 0.6366, l_ankle_pitch: 0.2742, l_ankle_roll: 0.0532, r_hip_yaw: -0.0801, r_hip_roll: 0.0416, r_hip_pitch: 0.4847, r_knee: 0.6669, r_ankle_pitch: 0.3143,
    r_ankle_roll: -0.0415}
- beat: 13.875
  pose: {head_pan: -0.0209, head_tilt: -0.0199, l_shoulder_pitch: 0.723, l_shoulder_roll: 0.2321, l_elbow: 2.121, r_shoulder_pitch: -0.1422, r_shoulder_roll: -0.2953, r_elbow: 0.8967, l_hip_yaw: -0.0953,
    l_hip_roll: -0.0338, l_hip_pitch: 0.5066, l_knee: 0.6466, l_ankle_pitch: 0.2766, l_ankle_roll: 0.0457, r_hip_yaw: -0.0824, r_hip_roll: 0.0598, r_hip_pitch: 0.4831, r_knee: 0.6526, r_ankle_pitch: 0.3063,
    r_ankle_roll: -0.0488}
- beat: 14
  pose: {head_pan: -0.0249, head_tilt: -0.0167, l_shoulder_pitch: 0.6029, l_shoulder_roll: 0.2891, l_elbow: 2.036, r_shoulder_pitch: -0.1396, r_shoulder_roll: -0.271, r_elbow: 0.9056, l_hip_yaw: -0.0987,
    l_hip_roll: -0.0193, l_hip_pitch: 0.5201, l_knee: 0.6526, l_ankle_pitch: 0.2762, l_ankle_roll: 0.0396, r_hip_yaw: -0.0852, r_hip_roll: 0.0741, r_hip_pitch: 0.486, r_knee: 0.6411, r_ankle_pitch: 0.2991,
    r_ankle_roll: -0.0547}
- beat: 14.125
  pose: {head_pan: -0.0283, head_tilt: -0.0144, l_shoulder_pitch: 0.462, l_shoulder_roll: 0.3431, l_elbow: 1.9106, r_shoulder_pitch: -0.1414, r_shoulder_roll: -0.2703, r_elbow: 0.8902, l_hip_yaw: -0.1029,
    l_hip_roll: -0.0087, l_hip_pitch: 0.5318, l_knee: 0.6557, l_ankle_pitch: 0.2748, l_ankle_roll: 0.0353, r_hip_yaw: -0.0887, r_hip_roll: 0.0842, r_hip_pitch: 0.4902, r_knee: 0.6327, r_ankle_pitch: 0.2939,
    r_ankle_roll: -0.0587}
- beat: 14.25
  pose: {head_pan: -0.0325, head_tilt: -0.0127, l_shoulder_pitch: 0.3217, l_shoulder_roll: 0.3983, l_elbow: 1.765, r_shoulder_pitch: -0.148, r_shoulder_roll: -0.2987, r_elbow: 0.846, l_hip_yaw: -0.1055,
    l_hip_roll: -0.0014, l_hip_pitch: 0.5416, l_knee: 0.6573, l_ankle_pitch: 0.2737, l_ankle_roll: 0.0326, r_hip_yaw: -0.0907, r_hip_roll: 0.0913, r_hip_pitch: 0.4947, r_knee: 0.6261, r_ankle_pitch: 0.2901,
    r_ankle_roll: -0.0613}
- beat: 14.375
  pose: {head_pan: -0.0378, head_tilt: -0.011, l_shoulder_pitch: 0.1996, l_shoulder_roll: 0.4732, l_elbow: 1.6145, r_shoulder_pitch: -0.1605, r_shoulder_roll: -0.3585, r_elbow: 0.7817, l_hip_yaw: -0.1035,
    l_hip_roll: 0.0024, l_hip_pitch: 0.5492, l_knee: 0.6575, l_ankle_pitch: 0.2735, l_ankle_roll: 0.0313, r_hip_yaw: -0.088, r_hip_roll: 0.095, r_hip_pitch: 0.5002, r_knee: 0.6209, r_ankle_pitch: 0.2866,
    r_ankle_roll: -0.0625}
- beat: 14.5
  pose: {head_pan: -0.044, head_tilt: -0.0094, l_shoulder_pitch: 0.0996, l_shoulder_roll: 0.584, l_elbow: 1.4634, r_shoulder_pitch: -0.183, r_shoulder_roll: -0.4474, r_elbow: 0.72, l_hip_yaw: -0.0954, l_hip_roll: 0.0038,
    l_hip_pitch: 0.5548, l_knee: 0.6577, l_ankle_pitch: 0.2747, l_ankle_roll: 0.0309, r_hip_yaw: -0.0793, r_hip_roll: 0.0965, r_hip_pitch: 0.5062, r_knee: 0.6163, r_ankle_pitch: 0.2827, r_ankle_roll: -0.0631}
- beat: 14.625
  pose: {head_pan: -0.0493, head_tilt: -0.0075, l_shoulder_pitch: 0.0074, l_shoulder_roll: 0.7199, l_elbow: 1.3132, r_shoulder_pitch: -0.2181, r_shoulder_roll: -0.5494, r_elbow: 0.6811, l_hip_yaw: -0.0848,
    l_hip_roll: 0.0062, l_hip_pitch: 0.5593, l_knee: 0.6596, l_ankle_pitch: 0.2776, l_ankle_roll: 0.0299, r_hip_yaw: -0.0681, r_hip_roll: 0.099, r_hip_pitch: 0.5106, r_knee: 0.611, r_ankle_pitch: 0.2784,
    r_ankle_roll: -0.0644}
- beat: 14.75
  pose: {head_pan: -0.0503, head_tilt: -0.0072, l_shoulder_pitch: -0.0842, l_shoulder_roll: 0.862, l_elbow: 1.1707, r_shoulder_pitch: -0.2693, r_shoulder_roll: -0.65, r_elbow: 0.675, l_hip_yaw: -0.0754,
    l_hip_roll: 0.0079, l_hip_pitch: 0.5604, l_knee: 0.662, l_ankle_pitch: 0.2816, l_ankle_roll: 0.0288, r_hip_yaw: -0.0584, r_hip_roll: 0.1009, r_hip_pitch: 0.5119, r_knee: 0.6072, r_ankle_pitch: 0.2762,
    r_ankle_roll: -0.0657}
- beat: 14.875
  pose: {head_pan: -0.0463, head_tilt: -0.0118, l_shoulder_pitch: -0.18, l_shoulder_roll: 0.9876, l_elbow: 1.0617, r_shoulder_pitch: -0.3337, r_shoulder_roll: -0.7429, r_elbow: 0.7031, l_hip_yaw: -0.0676,
    l_hip_roll: 0.0043, l_hip_pitch: 0.5538, l_knee: 0.6617, l_ankle_pitch: 0.2859, l_ankle_roll: 0.0295, r_hip_yaw: -0.0508, r_hip_roll: 0.0975, r_hip_pitch: 0.5094, r_knee: 0.6093, r_ankle_pitch: 0.2788,
    r_ankle_roll: -0.0652}
- beat: 15
  pose: {head_pan: -0.04, head_tilt: -0.0204, l_shoulder_pitch: -0.2833, l_shoulder_roll: 1.0733, l_elbow: 1.0304, r_shoulder_pitch: -0.3973, r_shoulder_roll: -0.8279, r_elbow: 0.7579, l_hip_yaw: -0.0588,
    l_hip_roll: -0.0067, l_hip_pitch: 0.5392, l_knee: 0.6579, l_ankle_pitch: 0.2901, l_ankle_roll: 0.0332, r_hip_yaw: -0.0425, r_hip_roll: 0.0869, r_hip_pitch: 0.5045, r_knee: 0.6177, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0619}
- beat: 15.125
  pose: {head_pan: -0.0344, head_tilt: -0.0286, l_shoulder_pitch: -0.378, l_shoulder_roll: 1.1222, l_elbow: 1.0625, r_shoulder_pitch: -0.4477, r_shoulder_roll: -0.8997, r_elbow: 0.8221, l_hip_yaw: -0.0483,
    l_hip_roll: -0.02, l_hip_pitch: 0.522, l_knee: 0.6536, l_ankle_pitch: 0.2946, l_ankle_roll: 0.038, r_hip_yaw: -0.0328, r_hip_roll: 0.0741, r_hip_pitch: 0.4988, r_knee: 0.628, r_ankle_pitch: 0.2926,
    r_ankle_roll: -0.0574}
- beat: 15.25
  pose: {head_pan: -0.0302, head_tilt: -0.0336, l_shoulder_pitch: -0.4366, l_shoulder_roll: 1.1508, l_elbow: 1.1119, r_shoulder_pitch: -0.4805, r_shoulder_roll: -0.9482, r_elbow: 0.8815, l_hip_yaw: -0.0385,
    l_hip_roll: -0.0297, l_hip_pitch: 0.5066, l_knee: 0.6518, l_ankle_pitch: 0.2995, l_ankle_roll: 0.0416, r_hip_yaw: -0.0238, r_hip_roll: 0.0648, r_hip_pitch: 0.4922, r_knee: 0.6361, r_ankle_pitch: 0.2985,
    r_ankle_roll: -0.0541}
- beat: 15.375
  pose: {head_pan: -0.0272, head_tilt: -0.034, l_shoulder_pitch: -0.4467, l_shoulder_roll: 1.1716, l_elbow: 1.1496, r_shoulder_pitch: -0.4938, r_shoulder_roll: -0.9685, r_elbow: 0.9268, l_hip_yaw: -0.0313,
    l_hip_roll: -0.0326, l_hip_pitch: 0.4953, l_knee: 0.6542, l_ankle_pitch: 0.3052, l_ankle_roll: 0.0425, r_hip_yaw: -0.0173, r_hip_roll: 0.0622, r_hip_pitch: 0.4839, r_knee: 0.6397, r_ankle_pitch: 0.3023,
    r_ankle_roll: -0.0532}
- beat: 15.5
  pose: {head_pan: -0.0254, head_tilt: -0.032, l_shoulder_pitch: -0.4266, l_shoulder_roll: 1.1804, l_elbow: 1.178, r_shoulder_pitch: -0.4852, r_shoulder_roll: -0.9672, r_elbow: 0.9546, l_hip_yaw: -0.0259,
    l_hip_roll: -0.0299, l_hip_pitch: 0.4876, l_knee: 0.6602, l_ankle_pitch: 0.3116, l_ankle_roll: 0.0416, r_hip_yaw: -0.0127, r_hip_roll: 0.065, r_hip_pitch: 0.4748, r_knee: 0.6394, r_ankle_pitch: 0.3039,
    r_ankle_roll: -0.0543}
- beat: 15.625
  pose: {head_pan: -0.0245, head_tilt: -0.0295, l_shoulder_pitch: -0.3997, l_shoulder_roll: 1.1694, l_elbow: 1.2046, r_shoulder_pitch: -0.4632, r_shoulder_roll: -0.9597, r_elbow: 0.9645, l_hip_yaw: -0.0204,
    l_hip_roll: -0.0266, l_hip_pitch: 0.4825, l_knee: 0.6658, l_ankle_pitch: 0.3171, l_ankle_roll: 0.0405, r_hip_yaw: -0.0076, r_hip_roll: 0.0684, r_hip_pitch: 0.4679, r_knee: 0.6379, r_ankle_pitch: 0.3041,
    r_ankle_roll: -0.0553}
- beat: 15.75
  pose: {head_pan: -0.0253, head_tilt: -0.0269, l_shoulder_pitch: -0.378, l_shoulder_roll: 1.1432, l_elbow: 1.2262, r_shoulder_pitch: -0.4429, r_shoulder_roll: -0.9577, r_elbow: 0.9573, l_hip_yaw: -0.0139,
    l_hip_roll: -0.0261, l_hip_pitch: 0.4799, l_knee: 0.6682, l_ankle_pitch: 0.3201, l_ankle_roll: 0.0407, r_hip_yaw: -0.0013, r_hip_roll: 0.0689, r_hip_pitch: 0.4659, r_knee: 0.6371, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0552}
- beat: 15.875
  pose: {head_pan: -0.0286, head_tilt: -0.0241, l_shoulder_pitch: -0.3689, l_shoulder_roll: 1.1206, l_elbow: 1.2358, r_shoulder_pitch: -0.4356, r_shoulder_roll: -0.9627, r_elbow: 0.9416, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0273, l_hip_pitch: 0.4807, l_knee: 0.6681, l_ankle_pitch: 0.3205, l_ankle_roll: 0.0414, r_hip_yaw: 0.0051, r_hip_roll: 0.0678, r_hip_pitch: 0.4686, r_knee: 0.6362, r_ankle_pitch: 0.301,
    r_ankle_roll: -0.0545}
- beat: 16
  pose: {head_pan: -0.0332, head_tilt: -0.022, l_shoulder_pitch: -0.369, l_shoulder_roll: 1.1152, l_elbow: 1.2337, r_shoulder_pitch: -0.4388, r_shoulder_roll: -0.9668, r_elbow: 0.9305, l_hip_yaw: -0.0039,
    l_hip_roll: -0.0272, l_hip_pitch: 0.484, l_knee: 0.6678, l_ankle_pitch: 0.3198, l_ankle_roll: 0.0414, r_hip_yaw: 0.0092, r_hip_roll: 0.0678, r_hip_pitch: 0.4725, r_knee: 0.6344, r_ankle_pitch: 0.2982,
    r_ankle_roll: -0.0545}
