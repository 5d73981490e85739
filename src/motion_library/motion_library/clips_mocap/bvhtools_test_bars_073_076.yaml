# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_073_076
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 73-76, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0197, head_tilt: 0.0782, l_shoulder_pitch: 0.8051, l_shoulder_roll: -0.0199, l_elbow: 1.2738, r_shoulder_pitch: 0.584, r_shoulder_roll: -0.2756, r_elbow: 1.9358, l_hip_yaw: 0.0204,
    l_hip_roll: 0.0781, l_hip_pitch: 1.2168, l_knee: 0.5854, l_ankle_pitch: 0.0116, l_ankle_roll: 0.0005, r_hip_yaw: 0.0616, r_hip_roll: 0.1326, r_hip_pitch: 1.0997, r_knee: 0.3472, r_ankle_pitch: -0.1051,
    r_ankle_roll: -0.0677}
- beat: 0.125
  pose: {head_pan: -0.0034, head_tilt: 0.0734, l_shoulder_pitch: 0.8061, l_shoulder_roll: -0.0199, l_elbow: 1.2737, r_shoulder_pitch: 0.5843, r_shoulder_roll: -0.2743, r_elbow: 1.9363, l_hip_yaw: 0.0223,
    l_hip_roll: 0.0809, l_hip_pitch: 1.2211, l_knee: 0.5893, l_ankle_pitch: 0.0127, l_ankle_roll: -0.0005, r_hip_yaw: 0.0636, r_hip_roll: 0.1353, r_hip_pitch: 1.1007, r_knee: 0.345, r_ankle_pitch: -0.1067,
    r_ankle_roll: -0.0687}
- beat: 0.25
  pose: {head_pan: 0.0087, head_tilt: 0.0671, l_shoulder_pitch: 0.8089, l_shoulder_roll: -0.0192, l_elbow: 1.2695, r_shoulder_pitch: 0.5853, r_shoulder_roll: -0.2711, r_elbow: 1.9358, l_hip_yaw: 0.0242,
    l_hip_roll: 0.0816, l_hip_pitch: 1.2252, l_knee: 0.5916, l_ankle_pitch: 0.013, l_ankle_roll: -0.0008, r_hip_yaw: 0.0656, r_hip_roll: 0.1358, r_hip_pitch: 1.1029, r_knee: 0.343, r_ankle_pitch: -0.1088,
    r_ankle_roll: -0.0689}
- beat: 0.375
  pose: {head_pan: 0.0163, head_tilt: 0.0615, l_shoulder_pitch: 0.8131, l_shoulder_roll: -0.0185, l_elbow: 1.2617, r_shoulder_pitch: 0.5871, r_shoulder_roll: -0.2673, r_elbow: 1.9348, l_hip_yaw: 0.0252,
    l_hip_roll: 0.079, l_hip_pitch: 1.2278, l_knee: 0.5909, l_ankle_pitch: 0.0119, l_ankle_roll: 0.0001, r_hip_yaw: 0.0667, r_hip_roll: 0.1333, r_hip_pitch: 1.106, r_knee: 0.3422, r_ankle_pitch: -0.1106,
    r_ankle_roll: -0.0681}
- beat: 0.5
  pose: {head_pan: 0.0204, head_tilt: 0.0564, l_shoulder_pitch: 0.8172, l_shoulder_roll: -0.0172, l_elbow: 1.2545, r_shoulder_pitch: 0.5901, r_shoulder_roll: -0.2644, r_elbow: 1.934, l_hip_yaw: 0.0257,
    l_hip_roll: 0.0738, l_hip_pitch: 1.2287, l_knee: 0.5879, l_ankle_pitch: 0.0101, l_ankle_roll: 0.002, r_hip_yaw: 0.0674, r_hip_roll: 0.1281, r_hip_pitch: 1.1096, r_knee: 0.3422, r_ankle_pitch: -0.1123,
    r_ankle_roll: -0.0663}
- beat: 0.625
  pose: {head_pan: 0.0207, head_tilt: 0.0518, l_shoulder_pitch: 0.8202, l_shoulder_roll: -0.0132, l_elbow: 1.2506, r_shoulder_pitch: 0.595, r_shoulder_roll: -0.2627, r_elbow: 1.9335, l_hip_yaw: 0.0266,
    l_hip_roll: 0.0652, l_hip_pitch: 1.2282, l_knee: 0.5839, l_ankle_pitch: 0.0083, l_ankle_roll: 0.0052, r_hip_yaw: 0.0686, r_hip_roll: 0.1196, r_hip_pitch: 1.1133, r_knee: 0.3428, r_ankle_pitch: -0.114,
    r_ankle_roll: -0.0634}
- beat: 0.75
  pose: {head_pan: 0.019, head_tilt: 0.0482, l_shoulder_pitch: 0.8234, l_shoulder_roll: -0.0054, l_elbow: 1.2476, r_shoulder_pitch: 0.6005, r_shoulder_roll: -0.2613, r_elbow: 1.9335, l_hip_yaw: 0.0283,
    l_hip_roll: 0.0545, l_hip_pitch: 1.2269, l_knee: 0.5798, l_ankle_pitch: 0.007, l_ankle_roll: 0.0091, r_hip_yaw: 0.0704, r_hip_roll: 0.109, r_hip_pitch: 1.1169, r_knee: 0.3436, r_ankle_pitch: -0.1158,
    r_ankle_roll: -0.0597}
- beat: 0.875
  pose: {head_pan: 0.0163, head_tilt: 0.0463, l_shoulder_pitch: 0.8293, l_shoulder_roll: 0.0085, l_elbow: 1.2417, r_shoulder_pitch: 0.6044, r_shoulder_roll: -0.2593, r_elbow: 1.9345, l_hip_yaw: 0.0306,
    l_hip_roll: 0.0427, l_hip_pitch: 1.225, l_knee: 0.5762, l_ankle_pitch: 0.0063, l_ankle_roll: 0.0133, r_hip_yaw: 0.0729, r_hip_roll: 0.0974, r_hip_pitch: 1.1202, r_knee: 0.3444, r_ankle_pitch: -0.1177,
    r_ankle_roll: -0.0558}
- beat: 1
  pose: {head_pan: 0.0138, head_tilt: 0.046, l_shoulder_pitch: 0.8377, l_shoulder_roll: 0.0266, l_elbow: 1.2326, r_shoulder_pitch: 0.6056, r_shoulder_roll: -0.2573, r_elbow: 1.9367, l_hip_yaw: 0.0329, l_hip_roll: 0.0312,
    l_hip_pitch: 1.2228, l_knee: 0.5725, l_ankle_pitch: 0.0056, l_ankle_roll: 0.0173, r_hip_yaw: 0.0753, r_hip_roll: 0.0861, r_hip_pitch: 1.1232, r_knee: 0.3454, r_ankle_pitch: -0.1194, r_ankle_roll: -0.052}
- beat: 1.125
  pose: {head_pan: 0.0119, head_tilt: 0.0459, l_shoulder_pitch: 0.8452, l_shoulder_roll: 0.0444, l_elbow: 1.2237, r_shoulder_pitch: 0.6029, r_shoulder_roll: -0.2577, r_elbow: 1.9396, l_hip_yaw: 0.0334,
    l_hip_roll: 0.0207, l_hip_pitch: 1.219, l_knee: 0.567, l_ankle_pitch: 0.0041, l_ankle_roll: 0.0209, r_hip_yaw: 0.0759, r_hip_roll: 0.0758, r_hip_pitch: 1.1256, r_knee: 0.3477, r_ankle_pitch: -0.1197,
    r_ankle_roll: -0.0486}
- beat: 1.25
  pose: {head_pan: 0.0108, head_tilt: 0.0451, l_shoulder_pitch: 0.8493, l_shoulder_roll: 0.0581, l_elbow: 1.2192, r_shoulder_pitch: 0.5977, r_shoulder_roll: -0.2608, r_elbow: 1.9412, l_hip_yaw: 0.0316,
    l_hip_roll: 0.0115, l_hip_pitch: 1.2128, l_knee: 0.5588, l_ankle_pitch: 0.0014, l_ankle_roll: 0.0241, r_hip_yaw: 0.0741, r_hip_roll: 0.0666, r_hip_pitch: 1.127, r_knee: 0.3516, r_ankle_pitch: -0.1183,
    r_ankle_roll: -0.0455}
- beat: 1.375
  pose: {head_pan: 0.0094, head_tilt: 0.0442, l_shoulder_pitch: 0.8505, l_shoulder_roll: 0.0683, l_elbow: 1.2192, r_shoulder_pitch: 0.5937, r_shoulder_roll: -0.2648, r_elbow: 1.939, l_hip_yaw: 0.0281, l_hip_roll: 0.0038,
    l_hip_pitch: 1.205, l_knee: 0.5492, l_ankle_pitch: -0.0019, l_ankle_roll: 0.0268, r_hip_yaw: 0.0705, r_hip_roll: 0.0592, r_hip_pitch: 1.1275, r_knee: 0.3567, r_ankle_pitch: -0.1156, r_ankle_roll: -0.043}
- beat: 1.5
  pose: {head_pan: 0.0071, head_tilt: 0.0436, l_shoulder_pitch: 0.8512, l_shoulder_roll: 0.0787, l_elbow: 1.2191, r_shoulder_pitch: 0.594, r_shoulder_roll: -0.2669, r_elbow: 1.9324, l_hip_yaw: 0.0249, l_hip_roll: -0.0026,
    l_hip_pitch: 1.1972, l_knee: 0.5408, l_ankle_pitch: -0.0047, l_ankle_roll: 0.0289, r_hip_yaw: 0.0673, r_hip_roll: 0.0529, r_hip_pitch: 1.1271, r_knee: 0.3617, r_ankle_pitch: -0.1126, r_ankle_roll: -0.0409}
- beat: 1.625
  pose: {head_pan: 0.0042, head_tilt: 0.043, l_shoulder_pitch: 0.852, l_shoulder_roll: 0.0905, l_elbow: 1.215, r_shoulder_pitch: 0.5985, r_shoulder_roll: -0.2663, r_elbow: 1.9245, l_hip_yaw: 0.0235, l_hip_roll: -0.0084,
    l_hip_pitch: 1.1902, l_knee: 0.5355, l_ankle_pitch: -0.0057, l_ankle_roll: 0.0308, r_hip_yaw: 0.0657, r_hip_roll: 0.0472, r_hip_pitch: 1.1258, r_knee: 0.3657, r_ankle_pitch: -0.1102, r_ankle_roll: -0.039}
- beat: 1.75
  pose: {head_pan: 0.0015, head_tilt: 0.0422, l_shoulder_pitch: 0.8522, l_shoulder_roll: 0.1017, l_elbow: 1.2075, r_shoulder_pitch: 0.6024, r_shoulder_roll: -0.2632, r_elbow: 1.9194, l_hip_yaw: 0.0235,
    l_hip_roll: -0.0134, l_hip_pitch: 1.1843, l_knee: 0.5328, l_ankle_pitch: -0.0053, l_ankle_roll: 0.0324, r_hip_yaw: 0.0656, r_hip_roll: 0.0424, r_hip_pitch: 1.1238, r_knee: 0.3687, r_ankle_pitch: -0.1083,
    r_ankle_roll: -0.0375}
- beat: 1.875
  pose: {head_pan: -0.0006, head_tilt: 0.0417, l_shoulder_pitch: 0.8525, l_shoulder_roll: 0.1106, l_elbow: 1.2005, r_shoulder_pitch: 0.6031, r_shoulder_roll: -0.2573, r_elbow: 1.9177, l_hip_yaw: 0.024,
    l_hip_roll: -0.0167, l_hip_pitch: 1.1803, l_knee: 0.5316, l_ankle_pitch: -0.0046, l_ankle_roll: 0.0334, r_hip_yaw: 0.0659, r_hip_roll: 0.0391, r_hip_pitch: 1.1221, r_knee: 0.3705, r_ankle_pitch: -0.107,
    r_ankle_roll: -0.0365}
- beat: 2
  pose: {head_pan: -0.0022, head_tilt: 0.0419, l_shoulder_pitch: 0.8526, l_shoulder_roll: 0.117, l_elbow: 1.1976, r_shoulder_pitch: 0.6024, r_shoulder_roll: -0.25, r_elbow: 1.9168, l_hip_yaw: 0.0249, l_hip_roll: -0.0188,
    l_hip_pitch: 1.1792, l_knee: 0.5316, l_ankle_pitch: -0.004, l_ankle_roll: 0.0339, r_hip_yaw: 0.0668, r_hip_roll: 0.037, r_hip_pitch: 1.1218, r_knee: 0.3708, r_ankle_pitch: -0.107, r_ankle_roll: -0.0359}
- beat: 2.125
  pose: {head_pan: -0.0041, head_tilt: 0.0423, l_shoulder_pitch: 0.8508, l_shoulder_roll: 0.1207, l_elbow: 1.1985, r_shoulder_pitch: 0.6031, r_shoulder_roll: -0.2451, r_elbow: 1.9155, l_hip_yaw: 0.0272,
    l_hip_roll: -0.0212, l_hip_pitch: 1.1806, l_knee: 0.5333, l_ankle_pitch: -0.0029, l_ankle_roll: 0.0347, r_hip_yaw: 0.0691, r_hip_roll: 0.0346, r_hip_pitch: 1.1226, r_knee: 0.3694, r_ankle_pitch: -0.1085,
    r_ankle_roll: -0.0351}
- beat: 2.25
  pose: {head_pan: -0.0069, head_tilt: 0.0419, l_shoulder_pitch: 0.8453, l_shoulder_roll: 0.1205, l_elbow: 1.1998, r_shoulder_pitch: 0.6039, r_shoulder_roll: -0.2455, r_elbow: 1.915, l_hip_yaw: 0.0311,
    l_hip_roll: -0.0253, l_hip_pitch: 1.182, l_knee: 0.5366, l_ankle_pitch: -0.0005, l_ankle_roll: 0.0363, r_hip_yaw: 0.073, r_hip_roll: 0.0304, r_hip_pitch: 1.1231, r_knee: 0.3674, r_ankle_pitch: -0.1105,
    r_ankle_roll: -0.0334}
- beat: 2.375
  pose: {head_pan: -0.0099, head_tilt: 0.0413, l_shoulder_pitch: 0.8372, l_shoulder_roll: 0.1166, l_elbow: 1.1991, r_shoulder_pitch: 0.6024, r_shoulder_roll: -0.2497, r_elbow: 1.9152, l_hip_yaw: 0.0355,
    l_hip_roll: -0.0328, l_hip_pitch: 1.1802, l_knee: 0.5392, l_ankle_pitch: 0.0029, l_ankle_roll: 0.0392, r_hip_yaw: 0.0773, r_hip_roll: 0.0229, r_hip_pitch: 1.1222, r_knee: 0.3669, r_ankle_pitch: -0.1115,
    r_ankle_roll: -0.0304}
- beat: 2.5
  pose: {head_pan: -0.0121, head_tilt: 0.0415, l_shoulder_pitch: 0.8269, l_shoulder_roll: 0.1104, l_elbow: 1.1988, r_shoulder_pitch: 0.5983, r_shoulder_roll: -0.2546, r_elbow: 1.9162, l_hip_yaw: 0.0401,
    l_hip_roll: -0.0454, l_hip_pitch: 1.1745, l_knee: 0.5391, l_ankle_pitch: 0.0063, l_ankle_roll: 0.0441, r_hip_yaw: 0.0817, r_hip_roll: 0.0103, r_hip_pitch: 1.1208, r_knee: 0.3686, r_ankle_pitch: -0.1113,
    r_ankle_roll: -0.0254}
- beat: 2.625
  pose: {head_pan: -0.0136, head_tilt: 0.042, l_shoulder_pitch: 0.8156, l_shoulder_roll: 0.1053, l_elbow: 1.2008, r_shoulder_pitch: 0.5927, r_shoulder_roll: -0.2572, r_elbow: 1.918, l_hip_yaw: 0.0444, l_hip_roll: -0.0614,
    l_hip_pitch: 1.1671, l_knee: 0.5362, l_ankle_pitch: 0.0088, l_ankle_roll: 0.0501, r_hip_yaw: 0.0857, r_hip_roll: -0.0059, r_hip_pitch: 1.1205, r_knee: 0.3715, r_ankle_pitch: -0.1107, r_ankle_roll: -0.0191}
- beat: 2.75
  pose: {head_pan: -0.0149, head_tilt: 0.0407, l_shoulder_pitch: 0.8051, l_shoulder_roll: 0.1018, l_elbow: 1.2044, r_shoulder_pitch: 0.5859, r_shoulder_roll: -0.2568, r_elbow: 1.9205, l_hip_yaw: 0.0476,
    l_hip_roll: -0.079, l_hip_pitch: 1.1589, l_knee: 0.5303, l_ankle_pitch: 0.0098, l_ankle_roll: 0.0565, r_hip_yaw: 0.0886, r_hip_roll: -0.0236, r_hip_pitch: 1.1217, r_knee: 0.3756, r_ankle_pitch: -0.1097,
    r_ankle_roll: -0.0124}
- beat: 2.875
  pose: {head_pan: -0.0171, head_tilt: 0.0373, l_shoulder_pitch: 0.7967, l_shoulder_roll: 0.0978, l_elbow: 1.208, r_shoulder_pitch: 0.5789, r_shoulder_roll: -0.2556, r_elbow: 1.9231, l_hip_yaw: 0.0491,
    l_hip_roll: -0.0958, l_hip_pitch: 1.1499, l_knee: 0.5221, l_ankle_pitch: 0.0094, l_ankle_roll: 0.0625, r_hip_yaw: 0.0898, r_hip_roll: -0.0407, r_hip_pitch: 1.1233, r_knee: 0.3811, r_ankle_pitch: -0.1078,
    r_ankle_roll: -0.0059}
- beat: 3
  pose: {head_pan: -0.0219, head_tilt: 0.0311, l_shoulder_pitch: 0.7909, l_shoulder_roll: 0.0906, l_elbow: 1.209, r_shoulder_pitch: 0.5735, r_shoulder_roll: -0.2552, r_elbow: 1.9249, l_hip_yaw: 0.0476,
    l_hip_roll: -0.1113, l_hip_pitch: 1.1388, l_knee: 0.5106, l_ankle_pitch: 0.007, l_ankle_roll: 0.0681, r_hip_yaw: 0.088, r_hip_roll: -0.0565, r_hip_pitch: 1.125, r_knee: 0.3896, r_ankle_pitch: -0.1036,
    r_ankle_roll: 0.0}
- beat: 3.125
  pose: {head_pan: -0.0289, head_tilt: 0.0224, l_shoulder_pitch: 0.7868, l_shoulder_roll: 0.0806, l_elbow: 1.2064, r_shoulder_pitch: 0.57, r_shoulder_roll: -0.2554, r_elbow: 1.9256, l_hip_yaw: 0.0426, l_hip_roll: -0.1263,
    l_hip_pitch: 1.1249, l_knee: 0.4948, l_ankle_pitch: 0.0023, l_ankle_roll: 0.0734, r_hip_yaw: 0.0827, r_hip_roll: -0.0716, r_hip_pitch: 1.1273, r_knee: 0.4022, r_ankle_pitch: -0.0967, r_ankle_roll: 0.0057}
- beat: 3.25
  pose: {head_pan: -0.0356, head_tilt: 0.0133, l_shoulder_pitch: 0.7835, l_shoulder_roll: 0.07, l_elbow: 1.2034, r_shoulder_pitch: 0.5676, r_shoulder_roll: -0.2532, r_elbow: 1.9254, l_hip_yaw: 0.0334, l_hip_roll: -0.1396,
    l_hip_pitch: 1.109, l_knee: 0.475, l_ankle_pitch: -0.005, l_ankle_roll: 0.078, r_hip_yaw: 0.0732, r_hip_roll: -0.085, r_hip_pitch: 1.1308, r_knee: 0.4198, r_ankle_pitch: -0.0865, r_ankle_roll: 0.0106}
- beat: 3.375
  pose: {head_pan: -0.0402, head_tilt: 0.0064, l_shoulder_pitch: 0.7801, l_shoulder_roll: 0.0623, l_elbow: 1.2049, r_shoulder_pitch: 0.566, r_shoulder_roll: -0.2468, r_elbow: 1.9245, l_hip_yaw: 0.022, l_hip_roll: -0.1491,
    l_hip_pitch: 1.094, l_knee: 0.4554, l_ankle_pitch: -0.0131, l_ankle_roll: 0.0812, r_hip_yaw: 0.0615, r_hip_roll: -0.0945, r_hip_pitch: 1.1348, r_knee: 0.4393, r_ankle_pitch: -0.0749, r_ankle_roll: 0.014}
- beat: 3.5
  pose: {head_pan: -0.0419, head_tilt: 0.0025, l_shoulder_pitch: 0.7766, l_shoulder_roll: 0.0593, l_elbow: 1.2104, r_shoulder_pitch: 0.5657, r_shoulder_roll: -0.237, r_elbow: 1.9228, l_hip_yaw: 0.0105,
    l_hip_roll: -0.1529, l_hip_pitch: 1.0813, l_knee: 0.4401, l_ankle_pitch: -0.0199, l_ankle_roll: 0.0821, r_hip_yaw: 0.0498, r_hip_roll: -0.0982, r_hip_pitch: 1.1372, r_knee: 0.4576, r_ankle_pitch: -0.0632,
    r_ankle_roll: 0.0149}
- beat: 3.625
  pose: {head_pan: -0.0418, head_tilt: 0.0005, l_shoulder_pitch: 0.7738, l_shoulder_roll: 0.0605, l_elbow: 1.2151, r_shoulder_pitch: 0.5657, r_shoulder_roll: -0.2275, r_elbow: 1.9216, l_hip_yaw: -0.0002,
    l_hip_roll: -0.1515, l_hip_pitch: 1.0704, l_knee: 0.4297, l_ankle_pitch: -0.0247, l_ankle_roll: 0.0811, r_hip_yaw: 0.0389, r_hip_roll: -0.0964, r_hip_pitch: 1.1368, r_knee: 0.4737, r_ankle_pitch: -0.0519,
    r_ankle_roll: 0.0138}
- beat: 3.75
  pose: {head_pan: -0.0401, head_tilt: -0.0001, l_shoulder_pitch: 0.7719, l_shoulder_roll: 0.0642, l_elbow: 1.2154, r_shoulder_pitch: 0.5644, r_shoulder_roll: -0.2217, r_elbow: 1.9217, l_hip_yaw: -0.0106,
    l_hip_roll: -0.1466, l_hip_pitch: 1.0603, l_knee: 0.4227, l_ankle_pitch: -0.0279, l_ankle_roll: 0.079, r_hip_yaw: 0.0282, r_hip_roll: -0.0911, r_hip_pitch: 1.134, r_knee: 0.4883, r_ankle_pitch: -0.0407,
    r_ankle_roll: 0.0114}
- beat: 3.875
  pose: {head_pan: -0.0378, head_tilt: 0.0005, l_shoulder_pitch: 0.7683, l_shoulder_roll: 0.0672, l_elbow: 1.2132, r_shoulder_pitch: 0.5621, r_shoulder_roll: -0.2207, r_elbow: 1.9224, l_hip_yaw: -0.0209,
    l_hip_roll: -0.1415, l_hip_pitch: 1.0502, l_knee: 0.4168, l_ankle_pitch: -0.0304, l_ankle_roll: 0.0768, r_hip_yaw: 0.0176, r_hip_roll: -0.0856, r_hip_pitch: 1.1307, r_knee: 0.503, r_ankle_pitch: -0.0292,
    r_ankle_roll: 0.009}
- beat: 4
  pose: {head_pan: -0.0366, head_tilt: 0.0022, l_shoulder_pitch: 0.7634, l_shoulder_roll: 0.0686, l_elbow: 1.2113, r_shoulder_pitch: 0.56, r_shoulder_roll: -0.2217, r_elbow: 1.9232, l_hip_yaw: -0.0311,
    l_hip_roll: -0.1367, l_hip_pitch: 1.0421, l_knee: 0.4114, l_ankle_pitch: -0.0331, l_ankle_roll: 0.0748, r_hip_yaw: 0.0073, r_hip_roll: -0.0805, r_hip_pitch: 1.1288, r_knee: 0.5165, r_ankle_pitch: -0.0189,
    r_ankle_roll: 0.0069}
- beat: 4.125
  pose: {head_pan: -0.037, head_tilt: 0.0052, l_shoulder_pitch: 0.7636, l_shoulder_roll: 0.0684, l_elbow: 1.2086, r_shoulder_pitch: 0.5595, r_shoulder_roll: -0.2203, r_elbow: 1.9229, l_hip_yaw: -0.0413,
    l_hip_roll: -0.131, l_hip_pitch: 1.0388, l_knee: 0.4058, l_ankle_pitch: -0.0374, l_ankle_roll: 0.0725, r_hip_yaw: -0.0031, r_hip_roll: -0.0746, r_hip_pitch: 1.1303, r_knee: 0.5275, r_ankle_pitch: -0.0111,
    r_ankle_roll: 0.0044}
- beat: 4.25
  pose: {head_pan: -0.037, head_tilt: 0.0098, l_shoulder_pitch: 0.7692, l_shoulder_roll: 0.0664, l_elbow: 1.2066, r_shoulder_pitch: 0.5621, r_shoulder_roll: -0.2163, r_elbow: 1.9218, l_hip_yaw: -0.0513,
    l_hip_roll: -0.126, l_hip_pitch: 1.0398, l_knee: 0.3994, l_ankle_pitch: -0.0434, l_ankle_roll: 0.0705, r_hip_yaw: -0.0129, r_hip_roll: -0.0695, r_hip_pitch: 1.1358, r_knee: 0.5367, r_ankle_pitch: -0.0059,
    r_ankle_roll: 0.0023}
- beat: 4.375
  pose: {head_pan: -0.0347, head_tilt: 0.0174, l_shoulder_pitch: 0.774, l_shoulder_roll: 0.0641, l_elbow: 1.2141, r_shoulder_pitch: 0.5722, r_shoulder_roll: -0.213, r_elbow: 1.9235, l_hip_yaw: -0.0584,
    l_hip_roll: -0.1249, l_hip_pitch: 1.0445, l_knee: 0.3928, l_ankle_pitch: -0.0498, l_ankle_roll: 0.0701, r_hip_yaw: -0.0197, r_hip_roll: -0.0687, r_hip_pitch: 1.1454, r_knee: 0.543, r_ankle_pitch: -0.0043,
    r_ankle_roll: 0.0019}
- beat: 4.5
  pose: {head_pan: -0.032, head_tilt: 0.0278, l_shoulder_pitch: 0.7774, l_shoulder_roll: 0.0636, l_elbow: 1.2316, r_shoulder_pitch: 0.5911, r_shoulder_roll: -0.2113, r_elbow: 1.9277, l_hip_yaw: -0.0613,
    l_hip_roll: -0.1272, l_hip_pitch: 1.0523, l_knee: 0.3873, l_ankle_pitch: -0.0557, l_ankle_roll: 0.071, r_hip_yaw: -0.0223, r_hip_roll: -0.0713, r_hip_pitch: 1.1569, r_knee: 0.5446, r_ankle_pitch: -0.0069,
    r_ankle_roll: 0.0029}
- beat: 4.625
  pose: {head_pan: -0.031, head_tilt: 0.0374, l_shoulder_pitch: 0.7844, l_shoulder_roll: 0.0643, l_elbow: 1.2481, r_shoulder_pitch: 0.6114, r_shoulder_roll: -0.2092, r_elbow: 1.9288, l_hip_yaw: -0.0613,
    l_hip_roll: -0.1287, l_hip_pitch: 1.0606, l_knee: 0.3844, l_ankle_pitch: -0.0599, l_ankle_roll: 0.0716, r_hip_yaw: -0.0219, r_hip_roll: -0.073, r_hip_pitch: 1.1659, r_knee: 0.5419, r_ankle_pitch: -0.0117,
    r_ankle_roll: 0.0035}
- beat: 4.75
  pose: {head_pan: -0.0308, head_tilt: 0.043, l_shoulder_pitch: 0.795, l_shoulder_roll: 0.0641, l_elbow: 1.2567, r_shoulder_pitch: 0.6233, r_shoulder_roll: -0.2068, r_elbow: 1.926, l_hip_yaw: -0.0607, l_hip_roll: -0.1273,
    l_hip_pitch: 1.0653, l_knee: 0.3843, l_ankle_pitch: -0.0617, l_ankle_roll: 0.0712, r_hip_yaw: -0.021, r_hip_roll: -0.0717, r_hip_pitch: 1.169, r_knee: 0.5384, r_ankle_pitch: -0.0151, r_ankle_roll: 0.0031}
- beat: 4.875
  pose: {head_pan: -0.0298, head_tilt: 0.0448, l_shoulder_pitch: 0.8032, l_shoulder_roll: 0.0626, l_elbow: 1.263, r_shoulder_pitch: 0.6252, r_shoulder_roll: -0.2067, r_elbow: 1.9234, l_hip_yaw: -0.0591,
    l_hip_roll: -0.1239, l_hip_pitch: 1.0645, l_knee: 0.3875, l_ankle_pitch: -0.0598, l_ankle_roll: 0.0701, r_hip_yaw: -0.0195, r_hip_roll: -0.0681, r_hip_pitch: 1.1644, r_knee: 0.5349, r_ankle_pitch: -0.0161,
    r_ankle_roll: 0.0018}
- beat: 5
  pose: {head_pan: -0.0287, head_tilt: 0.0456, l_shoulder_pitch: 0.8067, l_shoulder_roll: 0.0622, l_elbow: 1.273, r_shoulder_pitch: 0.6233, r_shoulder_roll: -0.2087, r_elbow: 1.9231, l_hip_yaw: -0.0553,
    l_hip_roll: -0.1196, l_hip_pitch: 1.061, l_knee: 0.3938, l_ankle_pitch: -0.055, l_ankle_roll: 0.0686, r_hip_yaw: -0.0159, r_hip_roll: -0.0635, r_hip_pitch: 1.1547, r_knee: 0.5293, r_ankle_pitch: -0.0168,
    r_ankle_roll: 0.0002}
- beat: 5.125
  pose: {head_pan: -0.0279, head_tilt: 0.0464, l_shoulder_pitch: 0.8092, l_shoulder_roll: 0.0653, l_elbow: 1.2837, r_shoulder_pitch: 0.6198, r_shoulder_roll: -0.2111, r_elbow: 1.9236, l_hip_yaw: -0.0491,
    l_hip_roll: -0.1141, l_hip_pitch: 1.0572, l_knee: 0.403, l_ankle_pitch: -0.0481, l_ankle_roll: 0.0667, r_hip_yaw: -0.01, r_hip_roll: -0.0576, r_hip_pitch: 1.1419, r_knee: 0.5206, r_ankle_pitch: -0.0187,
    r_ankle_roll: -0.0019}
- beat: 5.25
  pose: {head_pan: -0.0264, head_tilt: 0.0466, l_shoulder_pitch: 0.8155, l_shoulder_roll: 0.0711, l_elbow: 1.2891, r_shoulder_pitch: 0.6154, r_shoulder_roll: -0.2121, r_elbow: 1.9227, l_hip_yaw: -0.0428,
    l_hip_roll: -0.1081, l_hip_pitch: 1.0542, l_knee: 0.4126, l_ankle_pitch: -0.0413, l_ankle_roll: 0.0645, r_hip_yaw: -0.0039, r_hip_roll: -0.0513, r_hip_pitch: 1.1295, r_knee: 0.5113, r_ankle_pitch: -0.0211,
    r_ankle_roll: -0.0043}
- beat: 5.375
  pose: {head_pan: -0.0233, head_tilt: 0.0452, l_shoulder_pitch: 0.8257, l_shoulder_roll: 0.0792, l_elbow: 1.2865, r_shoulder_pitch: 0.6105, r_shoulder_roll: -0.2109, r_elbow: 1.9196, l_hip_yaw: -0.0376,
    l_hip_roll: -0.1033, l_hip_pitch: 1.0516, l_knee: 0.4207, l_ankle_pitch: -0.0356, l_ankle_roll: 0.0627, r_hip_yaw: 0.0011, r_hip_roll: -0.0461, r_hip_pitch: 1.1193, r_knee: 0.504, r_ankle_pitch: -0.0229,
    r_ankle_roll: -0.0062}
- beat: 5.5
  pose: {head_pan: -0.0198, head_tilt: 0.0423, l_shoulder_pitch: 0.8343, l_shoulder_roll: 0.0894, l_elbow: 1.2814, r_shoulder_pitch: 0.6066, r_shoulder_roll: -0.2079, r_elbow: 1.9161, l_hip_yaw: -0.0324,
    l_hip_roll: -0.1006, l_hip_pitch: 1.0486, l_knee: 0.4279, l_ankle_pitch: -0.0301, l_ankle_roll: 0.0616, r_hip_yaw: 0.006, r_hip_roll: -0.0433, r_hip_pitch: 1.1104, r_knee: 0.4985, r_ankle_pitch: -0.0241,
    r_ankle_roll: -0.0074}
- beat: 5.625
  pose: {head_pan: -0.0171, head_tilt: 0.0388, l_shoulder_pitch: 0.8377, l_shoulder_roll: 0.1027, l_elbow: 1.2783, r_shoulder_pitch: 0.6062, r_shoulder_roll: -0.203, r_elbow: 1.914, l_hip_yaw: -0.0256,
    l_hip_roll: -0.1012, l_hip_pitch: 1.0452, l_knee: 0.4351, l_ankle_pitch: -0.024, l_ankle_roll: 0.0615, r_hip_yaw: 0.0126, r_hip_roll: -0.0437, r_hip_pitch: 1.1024, r_knee: 0.4933, r_ankle_pitch: -0.0258,
    r_ankle_roll: -0.0074}
- beat: 5.75
  pose: {head_pan: -0.0156, head_tilt: 0.0367, l_shoulder_pitch: 0.837, l_shoulder_roll: 0.1171, l_elbow: 1.2775, r_shoulder_pitch: 0.6094, r_shoulder_roll: -0.1974, r_elbow: 1.9132, l_hip_yaw: -0.0165,
    l_hip_roll: -0.1045, l_hip_pitch: 1.0429, l_knee: 0.4429, l_ankle_pitch: -0.0173, l_ankle_roll: 0.0625, r_hip_yaw: 0.0214, r_hip_roll: -0.0469, r_hip_pitch: 1.0956, r_knee: 0.4868, r_ankle_pitch: -0.029,
    r_ankle_roll: -0.0064}
- beat: 5.875
  pose: {head_pan: -0.0148, head_tilt: 0.0369, l_shoulder_pitch: 0.8342, l_shoulder_roll: 0.1287, l_elbow: 1.2752, r_shoulder_pitch: 0.6138, r_shoulder_roll: -0.1926, r_elbow: 1.9123, l_hip_yaw: -0.0059,
    l_hip_roll: -0.1106, l_hip_pitch: 1.0418, l_knee: 0.4505, l_ankle_pitch: -0.0106, l_ankle_roll: 0.0645, r_hip_yaw: 0.0318, r_hip_roll: -0.0532, r_hip_pitch: 1.0908, r_knee: 0.4796, r_ankle_pitch: -0.0335,
    r_ankle_roll: -0.0041}
- beat: 6
  pose: {head_pan: -0.0142, head_tilt: 0.0384, l_shoulder_pitch: 0.8301, l_shoulder_roll: 0.1352, l_elbow: 1.2705, r_shoulder_pitch: 0.6172, r_shoulder_roll: -0.1895, r_elbow: 1.9109, l_hip_yaw: 0.0052,
    l_hip_roll: -0.1196, l_hip_pitch: 1.0419, l_knee: 0.4569, l_ankle_pitch: -0.0046, l_ankle_roll: 0.0677, r_hip_yaw: 0.0427, r_hip_roll: -0.0624, r_hip_pitch: 1.0885, r_knee: 0.4728, r_ankle_pitch: -0.0387,
    r_ankle_roll: -0.0006}
- beat: 6.125
  pose: {head_pan: -0.0146, head_tilt: 0.0405, l_shoulder_pitch: 0.826, l_shoulder_roll: 0.1388, l_elbow: 1.2662, r_shoulder_pitch: 0.6213, r_shoulder_roll: -0.1877, r_elbow: 1.9092, l_hip_yaw: 0.0163,
    l_hip_roll: -0.1304, l_hip_pitch: 1.0452, l_knee: 0.4621, l_ankle_pitch: 0.0, l_ankle_roll: 0.0717, r_hip_yaw: 0.0537, r_hip_roll: -0.0737, r_hip_pitch: 1.0901, r_knee: 0.4652, r_ankle_pitch: -0.0457,
    r_ankle_roll: 0.0038}
- beat: 6.25
  pose: {head_pan: -0.0169, head_tilt: 0.0423, l_shoulder_pitch: 0.8241, l_shoulder_roll: 0.1419, l_elbow: 1.2622, r_shoulder_pitch: 0.6245, r_shoulder_roll: -0.1866, r_elbow: 1.9067, l_hip_yaw: 0.0268,
    l_hip_roll: -0.1411, l_hip_pitch: 1.0529, l_knee: 0.4667, l_ankle_pitch: 0.0029, l_ankle_roll: 0.0756, r_hip_yaw: 0.0644, r_hip_roll: -0.085, r_hip_pitch: 1.0954, r_knee: 0.4557, r_ankle_pitch: -0.0548,
    r_ankle_roll: 0.0082}
- beat: 6.375
  pose: {head_pan: -0.0197, head_tilt: 0.0425, l_shoulder_pitch: 0.8258, l_shoulder_roll: 0.1447, l_elbow: 1.2552, r_shoulder_pitch: 0.6227, r_shoulder_roll: -0.1874, r_elbow: 1.9046, l_hip_yaw: 0.0352,
    l_hip_roll: -0.15, l_hip_pitch: 1.0626, l_knee: 0.4701, l_ankle_pitch: 0.0042, l_ankle_roll: 0.0789, r_hip_yaw: 0.073, r_hip_roll: -0.0946, r_hip_pitch: 1.1024, r_knee: 0.4463, r_ankle_pitch: -0.0641,
    r_ankle_roll: 0.012}
- beat: 6.5
  pose: {head_pan: -0.0214, head_tilt: 0.0411, l_shoulder_pitch: 0.83, l_shoulder_roll: 0.1438, l_elbow: 1.2454, r_shoulder_pitch: 0.6157, r_shoulder_roll: -0.1923, r_elbow: 1.9048, l_hip_yaw: 0.0401, l_hip_roll: -0.158,
    l_hip_pitch: 1.0695, l_knee: 0.4707, l_ankle_pitch: 0.004, l_ankle_roll: 0.082, r_hip_yaw: 0.078, r_hip_roll: -0.1031, r_hip_pitch: 1.1091, r_knee: 0.4408, r_ankle_pitch: -0.0703, r_ankle_roll: 0.0155}
- beat: 6.625
  pose: {head_pan: -0.0216, head_tilt: 0.0391, l_shoulder_pitch: 0.8324, l_shoulder_roll: 0.1367, l_elbow: 1.2392, r_shoulder_pitch: 0.6084, r_shoulder_roll: -0.2016, r_elbow: 1.9076, l_hip_yaw: 0.0423,
    l_hip_roll: -0.167, l_hip_pitch: 1.0708, l_knee: 0.4679, l_ankle_pitch: 0.0033, l_ankle_roll: 0.0854, r_hip_yaw: 0.0801, r_hip_roll: -0.1126, r_hip_pitch: 1.1141, r_knee: 0.4408, r_ankle_pitch: -0.0724,
    r_ankle_roll: 0.0194}
- beat: 6.75
  pose: {head_pan: -0.0212, head_tilt: 0.0377, l_shoulder_pitch: 0.8312, l_shoulder_roll: 0.1246, l_elbow: 1.2417, r_shoulder_pitch: 0.6059, r_shoulder_roll: -0.2111, r_elbow: 1.9108, l_hip_yaw: 0.0432,
    l_hip_roll: -0.1779, l_hip_pitch: 1.067, l_knee: 0.4629, l_ankle_pitch: 0.0026, l_ankle_roll: 0.0896, r_hip_yaw: 0.0808, r_hip_roll: -0.124, r_hip_pitch: 1.1173, r_knee: 0.4452, r_ankle_pitch: -0.0711,
    r_ankle_roll: 0.0241}
- beat: 6.875
  pose: {head_pan: -0.0213, head_tilt: 0.0372, l_shoulder_pitch: 0.8294, l_shoulder_roll: 0.1116, l_elbow: 1.2479, r_shoulder_pitch: 0.606, r_shoulder_roll: -0.2152, r_elbow: 1.9128, l_hip_yaw: 0.0435,
    l_hip_roll: -0.1893, l_hip_pitch: 1.061, l_knee: 0.457, l_ankle_pitch: 0.002, l_ankle_roll: 0.0938, r_hip_yaw: 0.0808, r_hip_roll: -0.1358, r_hip_pitch: 1.1198, r_knee: 0.4515, r_ankle_pitch: -0.0683,
    r_ankle_roll: 0.0288}
- beat: 7
  pose: {head_pan: -0.0214, head_tilt: 0.0368, l_shoulder_pitch: 0.8299, l_shoulder_roll: 0.1001, l_elbow: 1.2514, r_shoulder_pitch: 0.6045, r_shoulder_roll: -0.2128, r_elbow: 1.9145, l_hip_yaw: 0.0424,
    l_hip_roll: -0.2, l_hip_pitch: 1.0538, l_knee: 0.45, l_ankle_pitch: 0.0007, l_ankle_roll: 0.0975, r_hip_yaw: 0.0793, r_hip_roll: -0.1469, r_hip_pitch: 1.1222, r_knee: 0.4601, r_ankle_pitch: -0.0639,
    r_ankle_roll: 0.0332}
- beat: 7.125
  pose: {head_pan: -0.0212, head_tilt: 0.0359, l_shoulder_pitch: 0.8319, l_shoulder_roll: 0.0907, l_elbow: 1.2518, r_shoulder_pitch: 0.6016, r_shoulder_roll: -0.2078, r_elbow: 1.9162, l_hip_yaw: 0.0399,
    l_hip_roll: -0.2092, l_hip_pitch: 1.0458, l_knee: 0.4424, l_ankle_pitch: -0.001, l_ankle_roll: 0.1007, r_hip_yaw: 0.0765, r_hip_roll: -0.1565, r_hip_pitch: 1.1244, r_knee: 0.4702, r_ankle_pitch: -0.0584,
    r_ankle_roll: 0.0368}
- beat: 7.25
  pose: {head_pan: -0.0208, head_tilt: 0.0343, l_shoulder_pitch: 0.8348, l_shoulder_roll: 0.0851, l_elbow: 1.2512, r_shoulder_pitch: 0.5996, r_shoulder_roll: -0.2022, r_elbow: 1.9168, l_hip_yaw: 0.0364,
    l_hip_roll: -0.2155, l_hip_pitch: 1.0382, l_knee: 0.4357, l_ankle_pitch: -0.0028, l_ankle_roll: 0.1027, r_hip_yaw: 0.0728, r_hip_roll: -0.1629, r_hip_pitch: 1.1257, r_knee: 0.4806, r_ankle_pitch: -0.0522,
    r_ankle_roll: 0.0392}
- beat: 7.375
  pose: {head_pan: -0.0203, head_tilt: 0.032, l_shoulder_pitch: 0.8387, l_shoulder_roll: 0.0829, l_elbow: 1.251, r_shoulder_pitch: 0.5999, r_shoulder_roll: -0.1963, r_elbow: 1.9164, l_hip_yaw: 0.0323, l_hip_roll: -0.2187,
    l_hip_pitch: 1.0313, l_knee: 0.4302, l_ankle_pitch: -0.0045, l_ankle_roll: 0.1037, r_hip_yaw: 0.0685, r_hip_roll: -0.1661, r_hip_pitch: 1.126, r_knee: 0.4903, r_ankle_pitch: -0.0461, r_ankle_roll: 0.0402}
- beat: 7.5
  pose: {head_pan: -0.0199, head_tilt: 0.0292, l_shoulder_pitch: 0.846, l_shoulder_roll: 0.0859, l_elbow: 1.2484, r_shoulder_pitch: 0.6042, r_shoulder_roll: -0.1904, r_elbow: 1.9152, l_hip_yaw: 0.028, l_hip_roll: -0.2177,
    l_hip_pitch: 1.0254, l_knee: 0.427, l_ankle_pitch: -0.0058, l_ankle_roll: 0.103, r_hip_yaw: 0.064, r_hip_roll: -0.1648, r_hip_pitch: 1.1245, r_knee: 0.4982, r_ankle_pitch: -0.0404, r_ankle_roll: 0.0394}
- beat: 7.625
  pose: {head_pan: -0.0197, head_tilt: 0.0264, l_shoulder_pitch: 0.8581, l_shoulder_roll: 0.0959, l_elbow: 1.2398, r_shoulder_pitch: 0.6106, r_shoulder_roll: -0.1836, r_elbow: 1.9134, l_hip_yaw: 0.0242,
    l_hip_roll: -0.2121, l_hip_pitch: 1.0205, l_knee: 0.4267, l_ankle_pitch: -0.006, l_ankle_roll: 0.1007, r_hip_yaw: 0.0602, r_hip_roll: -0.1587, r_hip_pitch: 1.1201, r_knee: 0.5032, r_ankle_pitch: -0.0358,
    r_ankle_roll: 0.0367}
- beat: 7.75
  pose: {head_pan: -0.0198, head_tilt: 0.0248, l_shoulder_pitch: 0.8783, l_shoulder_roll: 0.116, l_elbow: 1.2205, r_shoulder_pitch: 0.6164, r_shoulder_roll: -0.1747, r_elbow: 1.9108, l_hip_yaw: 0.0212,
    l_hip_roll: -0.1999, l_hip_pitch: 1.0169, l_knee: 0.4305, l_ankle_pitch: -0.0049, l_ankle_roll: 0.0959, r_hip_yaw: 0.0571, r_hip_roll: -0.1457, r_hip_pitch: 1.1117, r_knee: 0.504, r_ankle_pitch: -0.0324,
    r_ankle_roll: 0.0312}
- beat: 7.875
  pose: {head_pan: -0.0198, head_tilt: 0.025, l_shoulder_pitch: 0.9042, l_shoulder_roll: 0.1409, l_elbow: 1.1943, r_shoulder_pitch: 0.6202, r_shoulder_roll: -0.1658, r_elbow: 1.9084, l_hip_yaw: 0.0179,
    l_hip_roll: -0.1831, l_hip_pitch: 1.0147, l_knee: 0.4365, l_ankle_pitch: -0.0033, l_ankle_roll: 0.0895, r_hip_yaw: 0.0539, r_hip_roll: -0.1279, r_hip_pitch: 1.1014, r_knee: 0.5021, r_ankle_pitch: -0.03,
    r_ankle_roll: 0.0238}
- beat: 8
  pose: {head_pan: -0.0198, head_tilt: 0.0265, l_shoulder_pitch: 0.9283, l_shoulder_roll: 0.1637, l_elbow: 1.1711, r_shoulder_pitch: 0.6236, r_shoulder_roll: -0.1594, r_elbow: 1.906, l_hip_yaw: 0.0147,
    l_hip_roll: -0.1636, l_hip_pitch: 1.0149, l_knee: 0.4441, l_ankle_pitch: -0.0015, l_ankle_roll: 0.0821, r_hip_yaw: 0.0508, r_hip_roll: -0.1075, r_hip_pitch: 1.0908, r_knee: 0.4974, r_ankle_pitch: -0.029,
    r_ankle_roll: 0.0155}
- beat: 8.125
  pose: {head_pan: -0.0206, head_tilt: 0.029, l_shoulder_pitch: 0.9435, l_shoulder_roll: 0.1806, l_elbow: 1.1588, r_shoulder_pitch: 0.6263, r_shoulder_roll: -0.1555, r_elbow: 1.9035, l_hip_yaw: 0.0124,
    l_hip_roll: -0.1429, l_hip_pitch: 1.0175, l_knee: 0.4534, l_ankle_pitch: 0.001, l_ankle_roll: 0.0745, r_hip_yaw: 0.0486, r_hip_roll: -0.0859, r_hip_pitch: 1.0803, r_knee: 0.4898, r_ankle_pitch: -0.0296,
    r_ankle_roll: 0.007}
- beat: 8.25
  pose: {head_pan: -0.0217, head_tilt: 0.0331, l_shoulder_pitch: 0.9478, l_shoulder_roll: 0.1907, l_elbow: 1.1591, r_shoulder_pitch: 0.6268, r_shoulder_roll: -0.1547, r_elbow: 1.9024, l_hip_yaw: 0.0112,
    l_hip_roll: -0.1229, l_hip_pitch: 1.0223, l_knee: 0.4636, l_ankle_pitch: 0.004, l_ankle_roll: 0.0673, r_hip_yaw: 0.0476, r_hip_roll: -0.0653, r_hip_pitch: 1.0712, r_knee: 0.4804, r_ankle_pitch: -0.0316,
    r_ankle_roll: -0.0008}
- beat: 8.375
  pose: {head_pan: -0.0225, head_tilt: 0.0382, l_shoulder_pitch: 0.9453, l_shoulder_roll: 0.1936, l_elbow: 1.167, r_shoulder_pitch: 0.6271, r_shoulder_roll: -0.158, r_elbow: 1.9038, l_hip_yaw: 0.0107, l_hip_roll: -0.1065,
    l_hip_pitch: 1.0295, l_knee: 0.4723, l_ankle_pitch: 0.0058, l_ankle_roll: 0.0615, r_hip_yaw: 0.0473, r_hip_roll: -0.0484, r_hip_pitch: 1.0659, r_knee: 0.4707, r_ankle_pitch: -0.0351, r_ankle_roll: -0.0071}
- beat: 8.5
  pose: {head_pan: -0.023, head_tilt: 0.041, l_shoulder_pitch: 0.9412, l_shoulder_roll: 0.1888, l_elbow: 1.1746, r_shoulder_pitch: 0.6289, r_shoulder_roll: -0.1634, r_elbow: 1.9047, l_hip_yaw: 0.01, l_hip_roll: -0.0947,
    l_hip_pitch: 1.0385, l_knee: 0.4779, l_ankle_pitch: 0.0057, l_ankle_roll: 0.0575, r_hip_yaw: 0.047, r_hip_roll: -0.0365, r_hip_pitch: 1.0655, r_knee: 0.4623, r_ankle_pitch: -0.0394, r_ankle_roll: -0.0114}
- beat: 8.625
  pose: {head_pan: -0.0228, head_tilt: 0.0404, l_shoulder_pitch: 0.9364, l_shoulder_roll: 0.1804, l_elbow: 1.1784, r_shoulder_pitch: 0.629, r_shoulder_roll: -0.1652, r_elbow: 1.9028, l_hip_yaw: 0.0092,
    l_hip_roll: -0.0866, l_hip_pitch: 1.0471, l_knee: 0.4812, l_ankle_pitch: 0.0046, l_ankle_roll: 0.0549, r_hip_yaw: 0.0465, r_hip_roll: -0.0284, r_hip_pitch: 1.0675, r_knee: 0.4557, r_ankle_pitch: -0.0435,
    r_ankle_roll: -0.0142}
- beat: 8.75
  pose: {head_pan: -0.0215, head_tilt: 0.039, l_shoulder_pitch: 0.9301, l_shoulder_roll: 0.1737, l_elbow: 1.1812, r_shoulder_pitch: 0.6261, r_shoulder_roll: -0.1618, r_elbow: 1.9009, l_hip_yaw: 0.0089,
    l_hip_roll: -0.0806, l_hip_pitch: 1.0542, l_knee: 0.4838, l_ankle_pitch: 0.0038, l_ankle_roll: 0.0529, r_hip_yaw: 0.0465, r_hip_roll: -0.0224, r_hip_pitch: 1.0695, r_knee: 0.4505, r_ankle_pitch: -0.0468,
    r_ankle_roll: -0.0163}
- beat: 8.875
  pose: {head_pan: -0.0198, head_tilt: 0.0383, l_shoulder_pitch: 0.9225, l_shoulder_roll: 0.1703, l_elbow: 1.1849, r_shoulder_pitch: 0.6244, r_shoulder_roll: -0.1564, r_elbow: 1.9007, l_hip_yaw: 0.0099,
    l_hip_roll: -0.0765, l_hip_pitch: 1.0593, l_knee: 0.4868, l_ankle_pitch: 0.0041, l_ankle_roll: 0.0515, r_hip_yaw: 0.0476, r_hip_roll: -0.0184, r_hip_pitch: 1.0703, r_knee: 0.446, r_ankle_pitch: -0.0496,
    r_ankle_roll: -0.0178}
- beat: 9
  pose: {head_pan: -0.0186, head_tilt: 0.0379, l_shoulder_pitch: 0.9141, l_shoulder_roll: 0.1691, l_elbow: 1.1894, r_shoulder_pitch: 0.6268, r_shoulder_roll: -0.1526, r_elbow: 1.9004, l_hip_yaw: 0.0122,
    l_hip_roll: -0.074, l_hip_pitch: 1.0624, l_knee: 0.4908, l_ankle_pitch: 0.0058, l_ankle_roll: 0.0506, r_hip_yaw: 0.05, r_hip_roll: -0.0159, r_hip_pitch: 1.0695, r_knee: 0.4419, r_ankle_pitch: -0.0519,
    r_ankle_roll: -0.0187}
- beat: 9.125
  pose: {head_pan: -0.018, head_tilt: 0.0391, l_shoulder_pitch: 0.9047, l_shoulder_roll: 0.1696, l_elbow: 1.1964, r_shoulder_pitch: 0.6305, r_shoulder_roll: -0.1504, r_elbow: 1.8995, l_hip_yaw: 0.0157,
    l_hip_roll: -0.0725, l_hip_pitch: 1.0642, l_knee: 0.496, l_ankle_pitch: 0.0088, l_ankle_roll: 0.0501, r_hip_yaw: 0.0535, r_hip_roll: -0.0144, r_hip_pitch: 1.0673, r_knee: 0.438, r_ankle_pitch: -0.0539,
    r_ankle_roll: -0.0192}
- beat: 9.25
  pose: {head_pan: -0.0173, head_tilt: 0.0426, l_shoulder_pitch: 0.8955, l_shoulder_roll: 0.1708, l_elbow: 1.2066, r_shoulder_pitch: 0.6318, r_shoulder_roll: -0.147, r_elbow: 1.8987, l_hip_yaw: 0.0204,
    l_hip_roll: -0.0715, l_hip_pitch: 1.0663, l_knee: 0.5022, l_ankle_pitch: 0.0126, l_ankle_roll: 0.0498, r_hip_yaw: 0.0581, r_hip_roll: -0.0134, r_hip_pitch: 1.0649, r_knee: 0.4335, r_ankle_pitch: -0.0563,
    r_ankle_roll: -0.0195}
- beat: 9.375
  pose: {head_pan: -0.0166, head_tilt: 0.0477, l_shoulder_pitch: 0.8892, l_shoulder_roll: 0.1728, l_elbow: 1.2185, r_shoulder_pitch: 0.6301, r_shoulder_roll: -0.1407, r_elbow: 1.8986, l_hip_yaw: 0.0264,
    l_hip_roll: -0.07, l_hip_pitch: 1.0707, l_knee: 0.5102, l_ankle_pitch: 0.017, l_ankle_roll: 0.0492, r_hip_yaw: 0.0641, r_hip_roll: -0.012, r_hip_pitch: 1.0632, r_knee: 0.4271, r_ankle_pitch: -0.0602,
    r_ankle_roll: -0.02}
- beat: 9.5
  pose: {head_pan: -0.0165, head_tilt: 0.0525, l_shoulder_pitch: 0.8882, l_shoulder_roll: 0.1756, l_elbow: 1.2277, r_shoulder_pitch: 0.6266, r_shoulder_roll: -0.1329, r_elbow: 1.8994, l_hip_yaw: 0.0327,
    l_hip_roll: -0.0675, l_hip_pitch: 1.0769, l_knee: 0.5192, l_ankle_pitch: 0.0213, l_ankle_roll: 0.0483, r_hip_yaw: 0.0705, r_hip_roll: -0.0096, r_hip_pitch: 1.0622, r_knee: 0.4197, r_ankle_pitch: -0.065,
    r_ankle_roll: -0.0208}
- beat: 9.625
  pose: {head_pan: -0.0177, head_tilt: 0.0563, l_shoulder_pitch: 0.8938, l_shoulder_roll: 0.1784, l_elbow: 1.2302, r_shoulder_pitch: 0.6237, r_shoulder_roll: -0.1268, r_elbow: 1.9003, l_hip_yaw: 0.0377,
    l_hip_roll: -0.0639, l_hip_pitch: 1.0831, l_knee: 0.5276, l_ankle_pitch: 0.0249, l_ankle_roll: 0.047, r_hip_yaw: 0.0756, r_hip_roll: -0.0061, r_hip_pitch: 1.0614, r_knee: 0.4131, r_ankle_pitch: -0.0692,
    r_ankle_roll: -0.0221}
- beat: 9.75
  pose: {head_pan: -0.0207, head_tilt: 0.0603, l_shoulder_pitch: 0.9028, l_shoulder_roll: 0.1805, l_elbow: 1.2288, r_shoulder_pitch: 0.6251, r_shoulder_roll: -0.1237, r_elbow: 1.8994, l_hip_yaw: 0.0413,
    l_hip_roll: -0.0608, l_hip_pitch: 1.0888, l_knee: 0.5341, l_ankle_pitch: 0.0272, l_ankle_roll: 0.0459, r_hip_yaw: 0.0793, r_hip_roll: -0.003, r_hip_pitch: 1.0615, r_knee: 0.408, r_ankle_pitch: -0.0728,
    r_ankle_roll: -0.0232}
- beat: 9.875
  pose: {head_pan: -0.0262, head_tilt: 0.0665, l_shoulder_pitch: 0.9133, l_shoulder_roll: 0.182, l_elbow: 1.2271, r_shoulder_pitch: 0.6345, r_shoulder_roll: -0.1241, r_elbow: 1.8962, l_hip_yaw: 0.044, l_hip_roll: -0.0595,
    l_hip_pitch: 1.0957, l_knee: 0.5382, l_ankle_pitch: 0.0277, l_ankle_roll: 0.0455, r_hip_yaw: 0.0822, r_hip_roll: -0.0018, r_hip_pitch: 1.0644, r_knee: 0.4033, r_ankle_pitch: -0.077, r_ankle_roll: -0.0236}
- beat: 10
  pose: {head_pan: -0.0345, head_tilt: 0.0733, l_shoulder_pitch: 0.9233, l_shoulder_roll: 0.1836, l_elbow: 1.2252, r_shoulder_pitch: 0.6475, r_shoulder_roll: -0.1266, r_elbow: 1.8936, l_hip_yaw: 0.0467,
    l_hip_roll: -0.0587, l_hip_pitch: 1.1044, l_knee: 0.5417, l_ankle_pitch: 0.0272, l_ankle_roll: 0.0454, r_hip_yaw: 0.0851, r_hip_roll: -0.0013, r_hip_pitch: 1.0691, r_knee: 0.3981, r_ankle_pitch: -0.0822,
    r_ankle_roll: -0.0237}
- beat: 10.125
  pose: {head_pan: -0.0451, head_tilt: 0.0773, l_shoulder_pitch: 0.9317, l_shoulder_roll: 0.1837, l_elbow: 1.2202, r_shoulder_pitch: 0.6563, r_shoulder_roll: -0.1305, r_elbow: 1.8937, l_hip_yaw: 0.048,
    l_hip_roll: -0.0565, l_hip_pitch: 1.1128, l_knee: 0.5445, l_ankle_pitch: 0.0263, l_ankle_roll: 0.0447, r_hip_yaw: 0.0867, r_hip_roll: 0.0008, r_hip_pitch: 1.0736, r_knee: 0.3935, r_ankle_pitch: -0.0866,
    r_ankle_roll: -0.0244}
- beat: 10.25
  pose: {head_pan: -0.0554, head_tilt: 0.0782, l_shoulder_pitch: 0.9372, l_shoulder_roll: 0.1823, l_elbow: 1.2146, r_shoulder_pitch: 0.6597, r_shoulder_roll: -0.1352, r_elbow: 1.8956, l_hip_yaw: 0.0477,
    l_hip_roll: -0.0527, l_hip_pitch: 1.1193, l_knee: 0.5465, l_ankle_pitch: 0.0251, l_ankle_roll: 0.0435, r_hip_yaw: 0.0866, r_hip_roll: 0.0045, r_hip_pitch: 1.0766, r_knee: 0.3903, r_ankle_pitch: -0.0893,
    r_ankle_roll: -0.0257}
- beat: 10.375
  pose: {head_pan: -0.0639, head_tilt: 0.0775, l_shoulder_pitch: 0.9381, l_shoulder_roll: 0.1808, l_elbow: 1.2115, r_shoulder_pitch: 0.6608, r_shoulder_roll: -0.1405, r_elbow: 1.8976, l_hip_yaw: 0.047,
    l_hip_roll: -0.0481, l_hip_pitch: 1.1232, l_knee: 0.5485, l_ankle_pitch: 0.0248, l_ankle_roll: 0.042, r_hip_yaw: 0.086, r_hip_roll: 0.0091, r_hip_pitch: 1.0774, r_knee: 0.3882, r_ankle_pitch: -0.0904,
    r_ankle_roll: -0.0273}
- beat: 10.5
  pose: {head_pan: -0.0707, head_tilt: 0.0754, l_shoulder_pitch: 0.9332, l_shoulder_roll: 0.179, l_elbow: 1.2113, r_shoulder_pitch: 0.6611, r_shoulder_roll: -0.1474, r_elbow: 1.9003, l_hip_yaw: 0.0467,
    l_hip_roll: -0.0444, l_hip_pitch: 1.1233, l_knee: 0.5508, l_ankle_pitch: 0.0259, l_ankle_roll: 0.0407, r_hip_yaw: 0.0857, r_hip_roll: 0.0129, r_hip_pitch: 1.0753, r_knee: 0.3877, r_ankle_pitch: -0.0898,
    r_ankle_roll: -0.0285}
- beat: 10.625
  pose: {head_pan: -0.0761, head_tilt: 0.0715, l_shoulder_pitch: 0.9225, l_shoulder_roll: 0.1768, l_elbow: 1.2151, r_shoulder_pitch: 0.6603, r_shoulder_roll: -0.155, r_elbow: 1.9047, l_hip_yaw: 0.047, l_hip_roll: -0.0431,
    l_hip_pitch: 1.119, l_knee: 0.5528, l_ankle_pitch: 0.0285, l_ankle_roll: 0.0404, r_hip_yaw: 0.0858, r_hip_roll: 0.0143, r_hip_pitch: 1.0706, r_knee: 0.3891, r_ankle_pitch: -0.0873, r_ankle_roll: -0.0289}
- beat: 10.75
  pose: {head_pan: -0.0809, head_tilt: 0.0667, l_shoulder_pitch: 0.9104, l_shoulder_roll: 0.1755, l_elbow: 1.2229, r_shoulder_pitch: 0.6584, r_shoulder_roll: -0.1592, r_elbow: 1.9092, l_hip_yaw: 0.0476,
    l_hip_roll: -0.0438, l_hip_pitch: 1.1136, l_knee: 0.5537, l_ankle_pitch: 0.0309, l_ankle_roll: 0.0407, r_hip_yaw: 0.0861, r_hip_roll: 0.0137, r_hip_pitch: 1.0661, r_knee: 0.3911, r_ankle_pitch: -0.0847,
    r_ankle_roll: -0.0285}
- beat: 10.875
  pose: {head_pan: -0.0856, head_tilt: 0.062, l_shoulder_pitch: 0.9023, l_shoulder_roll: 0.1746, l_elbow: 1.2308, r_shoulder_pitch: 0.6547, r_shoulder_roll: -0.1576, r_elbow: 1.9121, l_hip_yaw: 0.0472,
    l_hip_roll: -0.0452, l_hip_pitch: 1.11, l_knee: 0.5525, l_ankle_pitch: 0.0315, l_ankle_roll: 0.0412, r_hip_yaw: 0.0856, r_hip_roll: 0.0123, r_hip_pitch: 1.0642, r_knee: 0.393, r_ankle_pitch: -0.0829,
    r_ankle_roll: -0.028}
- beat: 11
  pose: {head_pan: -0.0897, head_tilt: 0.0575, l_shoulder_pitch: 0.8994, l_shoulder_roll: 0.1714, l_elbow: 1.2347, r_shoulder_pitch: 0.6486, r_shoulder_roll: -0.1521, r_elbow: 1.9133, l_hip_yaw: 0.0442,
    l_hip_roll: -0.0459, l_hip_pitch: 1.1076, l_knee: 0.5481, l_ankle_pitch: 0.0293, l_ankle_roll: 0.0414, r_hip_yaw: 0.0827, r_hip_roll: 0.0117, r_hip_pitch: 1.0648, r_knee: 0.3956, r_ankle_pitch: -0.081,
    r_ankle_roll: -0.0279}
- beat: 11.125
  pose: {head_pan: -0.0921, head_tilt: 0.0541, l_shoulder_pitch: 0.8999, l_shoulder_roll: 0.1646, l_elbow: 1.2352, r_shoulder_pitch: 0.6412, r_shoulder_roll: -0.1467, r_elbow: 1.9138, l_hip_yaw: 0.0381,
    l_hip_roll: -0.0449, l_hip_pitch: 1.1048, l_knee: 0.5406, l_ankle_pitch: 0.0248, l_ankle_roll: 0.0409, r_hip_yaw: 0.0766, r_hip_roll: 0.0127, r_hip_pitch: 1.0663, r_knee: 0.3998, r_ankle_pitch: -0.078,
    r_ankle_roll: -0.0284}
- beat: 11.25
  pose: {head_pan: -0.0918, head_tilt: 0.0533, l_shoulder_pitch: 0.9017, l_shoulder_roll: 0.1548, l_elbow: 1.2349, r_shoulder_pitch: 0.6339, r_shoulder_roll: -0.1434, r_elbow: 1.9145, l_hip_yaw: 0.0284,
    l_hip_roll: -0.0419, l_hip_pitch: 1.1008, l_knee: 0.5299, l_ankle_pitch: 0.0182, l_ankle_roll: 0.0398, r_hip_yaw: 0.067, r_hip_roll: 0.0158, r_hip_pitch: 1.068, r_knee: 0.4063, r_ankle_pitch: -0.0731,
    r_ankle_roll: -0.0297}
- beat: 11.375
  pose: {head_pan: -0.0886, head_tilt: 0.0545, l_shoulder_pitch: 0.9023, l_shoulder_roll: 0.145, l_elbow: 1.2361, r_shoulder_pitch: 0.6291, r_shoulder_roll: -0.1422, r_elbow: 1.9152, l_hip_yaw: 0.0165,
    l_hip_roll: -0.0376, l_hip_pitch: 1.0953, l_knee: 0.5176, l_ankle_pitch: 0.0107, l_ankle_roll: 0.0382, r_hip_yaw: 0.0551, r_hip_roll: 0.0203, r_hip_pitch: 1.0693, r_knee: 0.4147, r_ankle_pitch: -0.0666,
    r_ankle_roll: -0.0314}
- beat: 11.5
  pose: {head_pan: -0.0836, head_tilt: 0.0552, l_shoulder_pitch: 0.8998, l_shoulder_roll: 0.1394, l_elbow: 1.2382, r_shoulder_pitch: 0.6292, r_shoulder_roll: -0.1418, r_elbow: 1.9147, l_hip_yaw: 0.0045,
    l_hip_roll: -0.0317, l_hip_pitch: 1.0881, l_knee: 0.5069, l_ankle_pitch: 0.0044, l_ankle_roll: 0.0359, r_hip_yaw: 0.043, r_hip_roll: 0.0264, r_hip_pitch: 1.0681, r_knee: 0.4238, r_ankle_pitch: -0.0588,
    r_ankle_roll: -0.0339}
- beat: 11.625
  pose: {head_pan: -0.0789, head_tilt: 0.0535, l_shoulder_pitch: 0.894, l_shoulder_roll: 0.139, l_elbow: 1.2398, r_shoulder_pitch: 0.6324, r_shoulder_roll: -0.1409, r_elbow: 1.913, l_hip_yaw: -0.0054, l_hip_roll: -0.0238,
    l_hip_pitch: 1.0796, l_knee: 0.5011, l_ankle_pitch: 0.0017, l_ankle_roll: 0.0327, r_hip_yaw: 0.0329, r_hip_roll: 0.0346, r_hip_pitch: 1.0626, r_knee: 0.4316, r_ankle_pitch: -0.0506, r_ankle_roll: -0.037}
- beat: 11.75
  pose: {head_pan: -0.0769, head_tilt: 0.0493, l_shoulder_pitch: 0.8853, l_shoulder_roll: 0.1447, l_elbow: 1.2415, r_shoulder_pitch: 0.635, r_shoulder_roll: -0.1383, r_elbow: 1.9116, l_hip_yaw: -0.0108,
    l_hip_roll: -0.0115, l_hip_pitch: 1.0714, l_knee: 0.5047, l_ankle_pitch: 0.005, l_ankle_roll: 0.028, r_hip_yaw: 0.0269, r_hip_roll: 0.0471, r_hip_pitch: 1.0506, r_knee: 0.4348, r_ankle_pitch: -0.0435,
    r_ankle_roll: -0.0417}
- beat: 11.875
  pose: {head_pan: -0.0778, head_tilt: 0.0449, l_shoulder_pitch: 0.8776, l_shoulder_roll: 0.1546, l_elbow: 1.2434, r_shoulder_pitch: 0.6351, r_shoulder_roll: -0.1341, r_elbow: 1.9109, l_hip_yaw: -0.0124,
    l_hip_roll: 0.0055, l_hip_pitch: 1.0664, l_knee: 0.5166, l_ankle_pitch: 0.0126, l_ankle_roll: 0.0214, r_hip_yaw: 0.0248, r_hip_roll: 0.0643, r_hip_pitch: 1.035, r_knee: 0.4326, r_ankle_pitch: -0.0387,
    r_ankle_roll: -0.0481}
- beat: 12
  pose: {head_pan: -0.0804, head_tilt: 0.0417, l_shoulder_pitch: 0.8732, l_shoulder_roll: 0.1669, l_elbow: 1.2444, r_shoulder_pitch: 0.6337, r_shoulder_roll: -0.1302, r_elbow: 1.9096, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0254, l_hip_pitch: 1.0662, l_knee: 0.5355, l_ankle_pitch: 0.0235, l_ankle_roll: 0.0139, r_hip_yaw: 0.0268, r_hip_roll: 0.0843, r_hip_pitch: 1.0187, r_knee: 0.4254, r_ankle_pitch: -0.0371,
    r_ankle_roll: -0.0553}
- beat: 12.125
  pose: {head_pan: -0.0824, head_tilt: 0.0404, l_shoulder_pitch: 0.87, l_shoulder_roll: 0.1774, l_elbow: 1.2448, r_shoulder_pitch: 0.6321, r_shoulder_roll: -0.1294, r_elbow: 1.9083, l_hip_yaw: -0.0045,
    l_hip_roll: 0.0435, l_hip_pitch: 1.0688, l_knee: 0.5564, l_ankle_pitch: 0.0352, l_ankle_roll: 0.0072, r_hip_yaw: 0.0316, r_hip_roll: 0.1023, r_hip_pitch: 1.0045, r_knee: 0.4166, r_ankle_pitch: -0.0376,
    r_ankle_roll: -0.0617}
- beat: 12.25
  pose: {head_pan: -0.0841, head_tilt: 0.0412, l_shoulder_pitch: 0.8663, l_shoulder_roll: 0.1822, l_elbow: 1.2455, r_shoulder_pitch: 0.6271, r_shoulder_roll: -0.1334, r_elbow: 1.909, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0577, l_hip_pitch: 1.0736, l_knee: 0.5759, l_ankle_pitch: 0.046, l_ankle_roll: 0.0021, r_hip_yaw: 0.0379, r_hip_roll: 0.1163, r_hip_pitch: 0.9943, r_knee: 0.4082, r_ankle_pitch: -0.0394,
    r_ankle_roll: -0.0665}
- beat: 12.375
  pose: {head_pan: -0.0861, head_tilt: 0.0425, l_shoulder_pitch: 0.8634, l_shoulder_roll: 0.1823, l_elbow: 1.2468, r_shoulder_pitch: 0.617, r_shoulder_roll: -0.1394, r_elbow: 1.91, l_hip_yaw: 0.0083, l_hip_roll: 0.07,
    l_hip_pitch: 1.0804, l_knee: 0.5927, l_ankle_pitch: 0.0545, l_ankle_roll: -0.0023, r_hip_yaw: 0.0437, r_hip_roll: 0.1283, r_hip_pitch: 0.9881, r_knee: 0.4005, r_ankle_pitch: -0.0419, r_ankle_roll: -0.0704}
- beat: 12.5
  pose: {head_pan: -0.0873, head_tilt: 0.0434, l_shoulder_pitch: 0.8614, l_shoulder_roll: 0.1798, l_elbow: 1.2484, r_shoulder_pitch: 0.6057, r_shoulder_roll: -0.1442, r_elbow: 1.9081, l_hip_yaw: 0.0128,
    l_hip_roll: 0.0805, l_hip_pitch: 1.0889, l_knee: 0.6055, l_ankle_pitch: 0.06, l_ankle_roll: -0.006, r_hip_yaw: 0.0482, r_hip_roll: 0.1385, r_hip_pitch: 0.9859, r_knee: 0.3938, r_ankle_pitch: -0.0449,
    r_ankle_roll: -0.0738}
- beat: 12.625
  pose: {head_pan: -0.0873, head_tilt: 0.0441, l_shoulder_pitch: 0.8588, l_shoulder_roll: 0.1771, l_elbow: 1.2493, r_shoulder_pitch: 0.5982, r_shoulder_roll: -0.146, r_elbow: 1.9044, l_hip_yaw: 0.0163,
    l_hip_roll: 0.0886, l_hip_pitch: 1.0978, l_knee: 0.6146, l_ankle_pitch: 0.063, l_ankle_roll: -0.0088, r_hip_yaw: 0.0518, r_hip_roll: 0.1463, r_hip_pitch: 0.9868, r_knee: 0.3882, r_ankle_pitch: -0.0482,
    r_ankle_roll: -0.0764}
- beat: 12.75
  pose: {head_pan: -0.0866, head_tilt: 0.0452, l_shoulder_pitch: 0.8556, l_shoulder_roll: 0.1742, l_elbow: 1.2481, r_shoulder_pitch: 0.5942, r_shoulder_roll: -0.144, r_elbow: 1.9021, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0947, l_hip_pitch: 1.1058, l_knee: 0.62, l_ankle_pitch: 0.064, l_ankle_roll: -0.011, r_hip_yaw: 0.0539, r_hip_roll: 0.152, r_hip_pitch: 0.9891, r_knee: 0.3839, r_ankle_pitch: -0.0511,
    r_ankle_roll: -0.0783}
- beat: 12.875
  pose: {head_pan: -0.0858, head_tilt: 0.0472, l_shoulder_pitch: 0.8521, l_shoulder_roll: 0.1714, l_elbow: 1.2466, r_shoulder_pitch: 0.5917, r_shoulder_roll: -0.1396, r_elbow: 1.902, l_hip_yaw: 0.0187,
    l_hip_roll: 0.0993, l_hip_pitch: 1.1115, l_knee: 0.6226, l_ankle_pitch: 0.0637, l_ankle_roll: -0.0127, r_hip_yaw: 0.0544, r_hip_roll: 0.1564, r_hip_pitch: 0.9914, r_knee: 0.3813, r_ankle_pitch: -0.0529,
    r_ankle_roll: -0.0799}
- beat: 13
  pose: {head_pan: -0.085, head_tilt: 0.0503, l_shoulder_pitch: 0.8488, l_shoulder_roll: 0.1695, l_elbow: 1.247, r_shoulder_pitch: 0.5904, r_shoulder_roll: -0.1345, r_elbow: 1.9035, l_hip_yaw: 0.0181, l_hip_roll: 0.103,
    l_hip_pitch: 1.1154, l_knee: 0.6236, l_ankle_pitch: 0.063, l_ankle_roll: -0.0142, r_hip_yaw: 0.0539, r_hip_roll: 0.1599, r_hip_pitch: 0.9931, r_knee: 0.3798, r_ankle_pitch: -0.0538, r_ankle_roll: -0.0812}
- beat: 13.125
  pose: {head_pan: -0.0846, head_tilt: 0.0538, l_shoulder_pitch: 0.8483, l_shoulder_roll: 0.1689, l_elbow: 1.2478, r_shoulder_pitch: 0.59, r_shoulder_roll: -0.1307, r_elbow: 1.9057, l_hip_yaw: 0.0166, l_hip_roll: 0.1063,
    l_hip_pitch: 1.1182, l_knee: 0.6232, l_ankle_pitch: 0.0616, l_ankle_roll: -0.0155, r_hip_yaw: 0.0525, r_hip_roll: 0.1631, r_hip_pitch: 0.9947, r_knee: 0.3789, r_ankle_pitch: -0.0543, r_ankle_roll: -0.0824}
- beat: 13.25
  pose: {head_pan: -0.0841, head_tilt: 0.0569, l_shoulder_pitch: 0.8521, l_shoulder_roll: 0.1695, l_elbow: 1.247, r_shoulder_pitch: 0.5897, r_shoulder_roll: -0.1286, r_elbow: 1.907, l_hip_yaw: 0.0138, l_hip_roll: 0.1092,
    l_hip_pitch: 1.1201, l_knee: 0.6207, l_ankle_pitch: 0.0591, l_ankle_roll: -0.0167, r_hip_yaw: 0.0497, r_hip_roll: 0.1658, r_hip_pitch: 0.9965, r_knee: 0.3789, r_ankle_pitch: -0.0542, r_ankle_roll: -0.0835}
- beat: 13.375
  pose: {head_pan: -0.0833, head_tilt: 0.0588, l_shoulder_pitch: 0.8584, l_shoulder_roll: 0.1711, l_elbow: 1.2452, r_shoulder_pitch: 0.5893, r_shoulder_roll: -0.1273, r_elbow: 1.9057, l_hip_yaw: 0.0096,
    l_hip_roll: 0.1105, l_hip_pitch: 1.1202, l_knee: 0.6156, l_ankle_pitch: 0.0553, l_ankle_roll: -0.0173, r_hip_yaw: 0.0456, r_hip_roll: 0.167, r_hip_pitch: 0.9985, r_knee: 0.3803, r_ankle_pitch: -0.0534,
    r_ankle_roll: -0.0841}
- beat: 13.5
  pose: {head_pan: -0.0826, head_tilt: 0.0596, l_shoulder_pitch: 0.8641, l_shoulder_roll: 0.1732, l_elbow: 1.245, r_shoulder_pitch: 0.5908, r_shoulder_roll: -0.1266, r_elbow: 1.9031, l_hip_yaw: 0.0053,
    l_hip_roll: 0.1094, l_hip_pitch: 1.1189, l_knee: 0.6087, l_ankle_pitch: 0.0509, l_ankle_roll: -0.017, r_hip_yaw: 0.0414, r_hip_roll: 0.1659, r_hip_pitch: 1.0009, r_knee: 0.3825, r_ankle_pitch: -0.0524,
    r_ankle_roll: -0.0839}
- beat: 13.625
  pose: {head_pan: -0.0826, head_tilt: 0.0596, l_shoulder_pitch: 0.8694, l_shoulder_roll: 0.1758, l_elbow: 1.2482, r_shoulder_pitch: 0.5977, r_shoulder_roll: -0.1264, r_elbow: 1.9012, l_hip_yaw: 0.0026,
    l_hip_roll: 0.1055, l_hip_pitch: 1.1183, l_knee: 0.6015, l_ankle_pitch: 0.0463, l_ankle_roll: -0.0157, r_hip_yaw: 0.0389, r_hip_roll: 0.1621, r_hip_pitch: 1.0049, r_knee: 0.3843, r_ankle_pitch: -0.0526,
    r_ankle_roll: -0.0827}
- beat: 13.75
  pose: {head_pan: -0.0834, head_tilt: 0.0591, l_shoulder_pitch: 0.8753, l_shoulder_roll: 0.1785, l_elbow: 1.2516, r_shoulder_pitch: 0.6079, r_shoulder_roll: -0.1253, r_elbow: 1.8995, l_hip_yaw: 0.0021,
    l_hip_roll: 0.1013, l_hip_pitch: 1.1195, l_knee: 0.5967, l_ankle_pitch: 0.0429, l_ankle_roll: -0.0142, r_hip_yaw: 0.0386, r_hip_roll: 0.158, r_hip_pitch: 1.0094, r_knee: 0.3848, r_ankle_pitch: -0.0542,
    r_ankle_roll: -0.0814}
- beat: 13.875
  pose: {head_pan: -0.0849, head_tilt: 0.0573, l_shoulder_pitch: 0.8809, l_shoulder_roll: 0.1811, l_elbow: 1.2523, r_shoulder_pitch: 0.6165, r_shoulder_roll: -0.1235, r_elbow: 1.8974, l_hip_yaw: 0.0036,
    l_hip_roll: 0.0989, l_hip_pitch: 1.1217, l_knee: 0.596, l_ankle_pitch: 0.0419, l_ankle_roll: -0.0134, r_hip_yaw: 0.0402, r_hip_roll: 0.1557, r_hip_pitch: 1.0122, r_knee: 0.3839, r_ankle_pitch: -0.0561,
    r_ankle_roll: -0.0807}
- beat: 14
  pose: {head_pan: -0.0867, head_tilt: 0.055, l_shoulder_pitch: 0.885, l_shoulder_roll: 0.1834, l_elbow: 1.2525, r_shoulder_pitch: 0.6246, r_shoulder_roll: -0.1245, r_elbow: 1.8972, l_hip_yaw: 0.006, l_hip_roll: 0.0971,
    l_hip_pitch: 1.1236, l_knee: 0.5975, l_ankle_pitch: 0.0424, l_ankle_roll: -0.0127, r_hip_yaw: 0.0427, r_hip_roll: 0.1538, r_hip_pitch: 1.0136, r_knee: 0.3826, r_ankle_pitch: -0.0579, r_ankle_roll: -0.0801}
- beat: 14.125
  pose: {head_pan: -0.0887, head_tilt: 0.0525, l_shoulder_pitch: 0.8881, l_shoulder_roll: 0.1842, l_elbow: 1.2534, r_shoulder_pitch: 0.6341, r_shoulder_roll: -0.1317, r_elbow: 1.9002, l_hip_yaw: 0.0078,
    l_hip_roll: 0.0944, l_hip_pitch: 1.1239, l_knee: 0.598, l_ankle_pitch: 0.0428, l_ankle_roll: -0.0116, r_hip_yaw: 0.0446, r_hip_roll: 0.1512, r_hip_pitch: 1.0144, r_knee: 0.3823, r_ankle_pitch: -0.059,
    r_ankle_roll: -0.0791}
- beat: 14.25
  pose: {head_pan: -0.0904, head_tilt: 0.0499, l_shoulder_pitch: 0.8929, l_shoulder_roll: 0.1842, l_elbow: 1.2549, r_shoulder_pitch: 0.6436, r_shoulder_roll: -0.1423, r_elbow: 1.905, l_hip_yaw: 0.0073,
    l_hip_roll: 0.091, l_hip_pitch: 1.1219, l_knee: 0.5955, l_ankle_pitch: 0.0417, l_ankle_roll: -0.0102, r_hip_yaw: 0.0441, r_hip_roll: 0.1479, r_hip_pitch: 1.0149, r_knee: 0.3838, r_ankle_pitch: -0.0586,
    r_ankle_roll: -0.0778}
- beat: 14.375
  pose: {head_pan: -0.0908, head_tilt: 0.0489, l_shoulder_pitch: 0.9021, l_shoulder_roll: 0.1866, l_elbow: 1.2614, r_shoulder_pitch: 0.6526, r_shoulder_roll: -0.1521, r_elbow: 1.9125, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0881, l_hip_pitch: 1.1189, l_knee: 0.5893, l_ankle_pitch: 0.0383, l_ankle_roll: -0.0091, r_hip_yaw: 0.0407, r_hip_roll: 0.1452, r_hip_pitch: 1.0163, r_knee: 0.3868, r_ankle_pitch: -0.0573,
    r_ankle_roll: -0.0768}
- beat: 14.5
  pose: {head_pan: -0.0897, head_tilt: 0.05, l_shoulder_pitch: 0.9149, l_shoulder_roll: 0.1926, l_elbow: 1.2752, r_shoulder_pitch: 0.6619, r_shoulder_roll: -0.1583, r_elbow: 1.9217, l_hip_yaw: -0.001, l_hip_roll: 0.0863,
    l_hip_pitch: 1.1169, l_knee: 0.581, l_ankle_pitch: 0.0331, l_ankle_roll: -0.0086, r_hip_yaw: 0.0359, r_hip_roll: 0.1434, r_hip_pitch: 1.0192, r_knee: 0.3899, r_ankle_pitch: -0.056, r_ankle_roll: -0.0764}
- beat: 14.625
  pose: {head_pan: -0.0868, head_tilt: 0.0531, l_shoulder_pitch: 0.9301, l_shoulder_roll: 0.2016, l_elbow: 1.2957, r_shoulder_pitch: 0.6734, r_shoulder_roll: -0.1604, r_elbow: 1.9303, l_hip_yaw: -0.0069,
    l_hip_roll: 0.0854, l_hip_pitch: 1.1166, l_knee: 0.5711, l_ankle_pitch: 0.0262, l_ankle_roll: -0.0085, r_hip_yaw: 0.0302, r_hip_roll: 0.1424, r_hip_pitch: 1.0242, r_knee: 0.3931, r_ankle_pitch: -0.0552,
    r_ankle_roll: -0.0764}
- beat: 14.75
  pose: {head_pan: -0.0819, head_tilt: 0.0575, l_shoulder_pitch: 0.9449, l_shoulder_roll: 0.2107, l_elbow: 1.3189, r_shoulder_pitch: 0.6874, r_shoulder_roll: -0.1599, r_elbow: 1.9364, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0843, l_hip_pitch: 1.1169, l_knee: 0.5601, l_ankle_pitch: 0.0183, l_ankle_roll: -0.0085, r_hip_yaw: 0.0241, r_hip_roll: 0.1412, r_hip_pitch: 1.0304, r_knee: 0.3965, r_ankle_pitch: -0.0545,
    r_ankle_roll: -0.0764}
- beat: 14.875
  pose: {head_pan: -0.0708, head_tilt: 0.0636, l_shoulder_pitch: 0.9549, l_shoulder_roll: 0.2171, l_elbow: 1.3403, r_shoulder_pitch: 0.7026, r_shoulder_roll: -0.1573, r_elbow: 1.9387, l_hip_yaw: -0.0196,
    l_hip_roll: 0.082, l_hip_pitch: 1.1156, l_knee: 0.5487, l_ankle_pitch: 0.0109, l_ankle_roll: -0.0079, r_hip_yaw: 0.0179, r_hip_roll: 0.1389, r_hip_pitch: 1.0359, r_knee: 0.401, r_ankle_pitch: -0.053,
    r_ankle_roll: -0.0759}
- beat: 15
  pose: {head_pan: -0.0476, head_tilt: 0.0713, l_shoulder_pitch: 0.9539, l_shoulder_roll: 0.2183, l_elbow: 1.3569, r_shoulder_pitch: 0.7148, r_shoulder_roll: -0.1527, r_elbow: 1.9367, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0771, l_hip_pitch: 1.1106, l_knee: 0.5373, l_ankle_pitch: 0.0048, l_ankle_roll: -0.0063, r_hip_yaw: 0.0119, r_hip_roll: 0.1341, r_hip_pitch: 1.0393, r_knee: 0.4073, r_ankle_pitch: -0.05,
    r_ankle_roll: -0.0745}
- beat: 15.125
  pose: {head_pan: -0.0113, head_tilt: 0.0761, l_shoulder_pitch: 0.9362, l_shoulder_roll: 0.2156, l_elbow: 1.3688, r_shoulder_pitch: 0.7195, r_shoulder_roll: -0.1464, r_elbow: 1.931, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0699, l_hip_pitch: 1.1026, l_knee: 0.5282, l_ankle_pitch: 0.0018, l_ankle_roll: -0.0038, r_hip_yaw: 0.0077, r_hip_roll: 0.1271, r_hip_pitch: 1.0398, r_knee: 0.4142, r_ankle_pitch: -0.0457,
    r_ankle_roll: -0.0721}
- beat: 15.25
  pose: {head_pan: 0.0264, head_tilt: 0.0721, l_shoulder_pitch: 0.902, l_shoulder_roll: 0.2133, l_elbow: 1.378, r_shoulder_pitch: 0.7156, r_shoulder_roll: -0.1387, r_elbow: 1.924, l_hip_yaw: -0.0302, l_hip_roll: 0.0637,
    l_hip_pitch: 1.0947, l_knee: 0.5257, l_ankle_pitch: 0.0033, l_ankle_roll: -0.0015, r_hip_yaw: 0.0072, r_hip_roll: 0.1212, r_hip_pitch: 1.0364, r_knee: 0.4184, r_ankle_pitch: -0.0422, r_ankle_roll: -0.07}
- beat: 15.375
  pose: {head_pan: 0.053, head_tilt: 0.0615, l_shoulder_pitch: 0.8585, l_shoulder_roll: 0.2135, l_elbow: 1.3852, r_shoulder_pitch: 0.7061, r_shoulder_roll: -0.1311, r_elbow: 1.9186, l_hip_yaw: -0.026, l_hip_roll: 0.0626,
    l_hip_pitch: 1.0905, l_knee: 0.5322, l_ankle_pitch: 0.0098, l_ankle_roll: -0.0011, r_hip_yaw: 0.0111, r_hip_roll: 0.1203, r_hip_pitch: 1.0296, r_knee: 0.4172, r_ankle_pitch: -0.0409, r_ankle_roll: -0.0696}
- beat: 15.5
  pose: {head_pan: 0.0662, head_tilt: 0.0516, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2151, l_elbow: 1.3893, r_shoulder_pitch: 0.6937, r_shoulder_roll: -0.1255, r_elbow: 1.9166, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0684, l_hip_pitch: 1.0918, l_knee: 0.5467, l_ankle_pitch: 0.0197, l_ankle_roll: -0.0031, r_hip_yaw: 0.0179, r_hip_roll: 0.126, r_hip_pitch: 1.0211, r_knee: 0.4109, r_ankle_pitch: -0.0418,
    r_ankle_roll: -0.0714}
- beat: 15.625
  pose: {head_pan: 0.0723, head_tilt: 0.0458, l_shoulder_pitch: 0.7676, l_shoulder_roll: 0.2155, l_elbow: 1.3919, r_shoulder_pitch: 0.6801, r_shoulder_roll: -0.1209, r_elbow: 1.9168, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0817, l_hip_pitch: 1.0994, l_knee: 0.5658, l_ankle_pitch: 0.0302, l_ankle_roll: -0.0079, r_hip_yaw: 0.0253, r_hip_roll: 0.139, r_hip_pitch: 1.0136, r_knee: 0.4012, r_ankle_pitch: -0.0446,
    r_ankle_roll: -0.0758}
- beat: 15.75
  pose: {head_pan: 0.075, head_tilt: 0.042, l_shoulder_pitch: 0.7361, l_shoulder_roll: 0.2125, l_elbow: 1.3933, r_shoulder_pitch: 0.669, r_shoulder_roll: -0.1145, r_elbow: 1.9168, l_hip_yaw: -0.0057, l_hip_roll: 0.1039,
    l_hip_pitch: 1.1162, l_knee: 0.5858, l_ankle_pitch: 0.0377, l_ankle_roll: -0.0162, r_hip_yaw: 0.0308, r_hip_roll: 0.1604, r_hip_pitch: 1.0111, r_knee: 0.3887, r_ankle_pitch: -0.0495, r_ankle_roll: -0.0832}
- beat: 15.875
  pose: {head_pan: 0.0779, head_tilt: 0.0371, l_shoulder_pitch: 0.728, l_shoulder_roll: 0.2042, l_elbow: 1.39, r_shoulder_pitch: 0.663, r_shoulder_roll: -0.1079, r_elbow: 1.9152, l_hip_yaw: -0.0048, l_hip_roll: 0.1294,
    l_hip_pitch: 1.1391, l_knee: 0.5986, l_ankle_pitch: 0.0378, l_ankle_roll: -0.0257, r_hip_yaw: 0.0319, r_hip_roll: 0.1845, r_hip_pitch: 1.0167, r_knee: 0.3768, r_ankle_pitch: -0.0558, r_ankle_roll: -0.0917}
- beat: 16
  pose: {head_pan: 0.0817, head_tilt: 0.032, l_shoulder_pitch: 0.7413, l_shoulder_roll: 0.1913, l_elbow: 1.3808, r_shoulder_pitch: 0.6628, r_shoulder_roll: -0.1061, r_elbow: 1.9129, l_hip_yaw: -0.0091,
    l_hip_roll: 0.1479, l_hip_pitch: 1.1593, l_knee: 0.5984, l_ankle_pitch: 0.0302, l_ankle_roll: -0.0327, r_hip_yaw: 0.028, r_hip_roll: 0.2019, r_hip_pitch: 1.0284, r_knee: 0.3697, r_ankle_pitch: -0.0612,
    r_ankle_roll: -0.0979}
