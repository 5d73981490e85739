# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_073_076
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 73-76, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0197, head_tilt: 0.0782, l_shoulder_pitch: 0.8051, l_shoulder_roll: -0.0199, l_elbow: 1.2738, r_shoulder_pitch: 0.584, r_shoulder_roll: -0.2756, r_elbow: 1.9358, l_hip_yaw: 0.0204,
    l_hip_roll: 0.0781, l_hip_pitch: 1.2168, l_knee: 0.5854, l_ankle_pitch: 0.0116, l_ankle_roll: 0.0005, r_hip_yaw: 0.0616, r_hip_roll: 0.1326, r_hip_pitch: 1.0997, r_knee: 0.3472, r_ankle_pitch: -0.1051,
    r_ankle_roll: -0.0677}
- beat: 0.125
  pose: {head_pan: -0.0116, head_tilt: 0.0764, l_shoulder_pitch: 0.8053, l_shoulder_roll: -0.0201, l_elbow: 1.2743, r_shoulder_pitch: 0.5841, r_shoulder_roll: -0.2753, r_elbow: 1.9362, l_hip_yaw: 0.0212,
    l_hip_roll: 0.0797, l_hip_pitch: 1.2187, l_knee: 0.5873, l_ankle_pitch: 0.0122, l_ankle_roll: -0.0001, r_hip_yaw: 0.0625, r_hip_roll: 0.1341, r_hip_pitch: 1.1, r_knee: 0.3462, r_ankle_pitch: -0.1058,
    r_ankle_roll: -0.0682}
- beat: 0.25
  pose: {head_pan: -0.0, head_tilt: 0.072, l_shoulder_pitch: 0.8065, l_shoulder_roll: -0.0198, l_elbow: 1.2733, r_shoulder_pitch: 0.5845, r_shoulder_roll: -0.2738, r_elbow: 1.9363, l_hip_yaw: 0.0228, l_hip_roll: 0.0814,
    l_hip_pitch: 1.2222, l_knee: 0.5901, l_ankle_pitch: 0.0129, l_ankle_roll: -0.0007, r_hip_yaw: 0.0641, r_hip_roll: 0.1358, r_hip_pitch: 1.101, r_knee: 0.3444, r_ankle_pitch: -0.1072, r_ankle_roll: -0.0688}
- beat: 0.375
  pose: {head_pan: 0.0126, head_tilt: 0.0644, l_shoulder_pitch: 0.8108, l_shoulder_roll: -0.0189, l_elbow: 1.266, r_shoulder_pitch: 0.586, r_shoulder_roll: -0.2693, r_elbow: 1.9354, l_hip_yaw: 0.0247, l_hip_roll: 0.0808,
    l_hip_pitch: 1.2266, l_knee: 0.5916, l_ankle_pitch: 0.0126, l_ankle_roll: -0.0005, r_hip_yaw: 0.0662, r_hip_roll: 0.135, r_hip_pitch: 1.1042, r_knee: 0.3425, r_ankle_pitch: -0.1096, r_ankle_roll: -0.0687}
- beat: 0.5
  pose: {head_pan: 0.0204, head_tilt: 0.0564, l_shoulder_pitch: 0.8172, l_shoulder_roll: -0.0172, l_elbow: 1.2545, r_shoulder_pitch: 0.5901, r_shoulder_roll: -0.2644, r_elbow: 1.934, l_hip_yaw: 0.0257,
    l_hip_roll: 0.0738, l_hip_pitch: 1.2287, l_knee: 0.5879, l_ankle_pitch: 0.0101, l_ankle_roll: 0.002, r_hip_yaw: 0.0674, r_hip_roll: 0.1281, r_hip_pitch: 1.1096, r_knee: 0.3422, r_ankle_pitch: -0.1123,
    r_ankle_roll: -0.0663}
- beat: 0.625
  pose: {head_pan: 0.02, head_tilt: 0.0497, l_shoulder_pitch: 0.8218, l_shoulder_roll: -0.0095, l_elbow: 1.249, r_shoulder_pitch: 0.598, r_shoulder_roll: -0.262, r_elbow: 1.9334, l_hip_yaw: 0.0274, l_hip_roll: 0.0596,
    l_hip_pitch: 1.2276, l_knee: 0.5816, l_ankle_pitch: 0.0076, l_ankle_roll: 0.0072, r_hip_yaw: 0.0695, r_hip_roll: 0.1141, r_hip_pitch: 1.1153, r_knee: 0.3432, r_ankle_pitch: -0.115, r_ankle_roll: -0.0615}
- beat: 0.75
  pose: {head_pan: 0.017, head_tilt: 0.0465, l_shoulder_pitch: 0.8275, l_shoulder_roll: 0.0045, l_elbow: 1.2436, r_shoulder_pitch: 0.6038, r_shoulder_roll: -0.2598, r_elbow: 1.9341, l_hip_yaw: 0.03, l_hip_roll: 0.0454,
    l_hip_pitch: 1.2254, l_knee: 0.577, l_ankle_pitch: 0.0065, l_ankle_roll: 0.0124, r_hip_yaw: 0.0723, r_hip_roll: 0.1002, r_hip_pitch: 1.1195, r_knee: 0.3442, r_ankle_pitch: -0.1173, r_ankle_roll: -0.0567}
- beat: 0.875
  pose: {head_pan: 0.0149, head_tilt: 0.046, l_shoulder_pitch: 0.8336, l_shoulder_roll: 0.0179, l_elbow: 1.2372, r_shoulder_pitch: 0.6055, r_shoulder_roll: -0.2581, r_elbow: 1.9356, l_hip_yaw: 0.0319, l_hip_roll: 0.0364,
    l_hip_pitch: 1.2239, l_knee: 0.5743, l_ankle_pitch: 0.006, l_ankle_roll: 0.0155, r_hip_yaw: 0.0743, r_hip_roll: 0.0912, r_hip_pitch: 1.1219, r_knee: 0.3449, r_ankle_pitch: -0.1187, r_ankle_roll: -0.0537}
- beat: 1
  pose: {head_pan: 0.0138, head_tilt: 0.046, l_shoulder_pitch: 0.8377, l_shoulder_roll: 0.0266, l_elbow: 1.2326, r_shoulder_pitch: 0.6056, r_shoulder_roll: -0.2573, r_elbow: 1.9367, l_hip_yaw: 0.0329, l_hip_roll: 0.0312,
    l_hip_pitch: 1.2228, l_knee: 0.5725, l_ankle_pitch: 0.0056, l_ankle_roll: 0.0173, r_hip_yaw: 0.0753, r_hip_roll: 0.0861, r_hip_pitch: 1.1232, r_knee: 0.3454, r_ankle_pitch: -0.1194, r_ankle_roll: -0.052}
- beat: 1.125
  pose: {head_pan: 0.0128, head_tilt: 0.046, l_shoulder_pitch: 0.8415, l_shoulder_roll: 0.0351, l_elbow: 1.2282, r_shoulder_pitch: 0.6047, r_shoulder_roll: -0.2571, r_elbow: 1.9381, l_hip_yaw: 0.0334, l_hip_roll: 0.0263,
    l_hip_pitch: 1.2213, l_knee: 0.5703, l_ankle_pitch: 0.0051, l_ankle_roll: 0.019, r_hip_yaw: 0.0758, r_hip_roll: 0.0812, r_hip_pitch: 1.1244, r_knee: 0.3463, r_ankle_pitch: -0.1197, r_ankle_roll: -0.0504}
- beat: 1.25
  pose: {head_pan: 0.0116, head_tilt: 0.0458, l_shoulder_pitch: 0.8465, l_shoulder_roll: 0.0481, l_elbow: 1.2221, r_shoulder_pitch: 0.6018, r_shoulder_roll: -0.2582, r_elbow: 1.9402, l_hip_yaw: 0.0332,
    l_hip_roll: 0.0184, l_hip_pitch: 1.2178, l_knee: 0.5653, l_ankle_pitch: 0.0036, l_ankle_roll: 0.0217, r_hip_yaw: 0.0757, r_hip_roll: 0.0735, r_hip_pitch: 1.126, r_knee: 0.3484, r_ankle_pitch: -0.1196,
    r_ankle_roll: -0.0478}
- beat: 1.375
  pose: {head_pan: 0.0102, head_tilt: 0.0447, l_shoulder_pitch: 0.85, l_shoulder_roll: 0.0629, l_elbow: 1.2189, r_shoulder_pitch: 0.5955, r_shoulder_roll: -0.2627, r_elbow: 1.9407, l_hip_yaw: 0.03, l_hip_roll: 0.0078,
    l_hip_pitch: 1.2093, l_knee: 0.5544, l_ankle_pitch: -0.0001, l_ankle_roll: 0.0254, r_hip_yaw: 0.0725, r_hip_roll: 0.063, r_hip_pitch: 1.1274, r_knee: 0.3539, r_ankle_pitch: -0.1171, r_ankle_roll: -0.0443}
- beat: 1.5
  pose: {head_pan: 0.0071, head_tilt: 0.0436, l_shoulder_pitch: 0.8512, l_shoulder_roll: 0.0787, l_elbow: 1.2191, r_shoulder_pitch: 0.594, r_shoulder_roll: -0.2669, r_elbow: 1.9324, l_hip_yaw: 0.0249, l_hip_roll: -0.0026,
    l_hip_pitch: 1.1972, l_knee: 0.5408, l_ankle_pitch: -0.0047, l_ankle_roll: 0.0289, r_hip_yaw: 0.0673, r_hip_roll: 0.0529, r_hip_pitch: 1.1271, r_knee: 0.3617, r_ankle_pitch: -0.1126, r_ankle_roll: -0.0409}
- beat: 1.625
  pose: {head_pan: 0.0026, head_tilt: 0.0426, l_shoulder_pitch: 0.8522, l_shoulder_roll: 0.0969, l_elbow: 1.2112, r_shoulder_pitch: 0.6011, r_shoulder_roll: -0.265, r_elbow: 1.9211, l_hip_yaw: 0.0233, l_hip_roll: -0.0113,
    l_hip_pitch: 1.1868, l_knee: 0.5337, l_ankle_pitch: -0.0057, l_ankle_roll: 0.0317, r_hip_yaw: 0.0655, r_hip_roll: 0.0444, r_hip_pitch: 1.1248, r_knee: 0.3675, r_ankle_pitch: -0.1091, r_ankle_roll: -0.0381}
- beat: 1.75
  pose: {head_pan: -0.0001, head_tilt: 0.0417, l_shoulder_pitch: 0.8524, l_shoulder_roll: 0.1087, l_elbow: 1.2018, r_shoulder_pitch: 0.6032, r_shoulder_roll: -0.2589, r_elbow: 1.9179, l_hip_yaw: 0.0238,
    l_hip_roll: -0.0161, l_hip_pitch: 1.181, l_knee: 0.5318, l_ankle_pitch: -0.0048, l_ankle_roll: 0.0332, r_hip_yaw: 0.0658, r_hip_roll: 0.0397, r_hip_pitch: 1.1224, r_knee: 0.3702, r_ankle_pitch: -0.1072,
    r_ankle_roll: -0.0367}
- beat: 1.875
  pose: {head_pan: -0.0015, head_tilt: 0.0417, l_shoulder_pitch: 0.8527, l_shoulder_roll: 0.1145, l_elbow: 1.1981, r_shoulder_pitch: 0.6026, r_shoulder_roll: -0.2533, r_elbow: 1.9173, l_hip_yaw: 0.0243,
    l_hip_roll: -0.0179, l_hip_pitch: 1.1791, l_knee: 0.5314, l_ankle_pitch: -0.0043, l_ankle_roll: 0.0337, r_hip_yaw: 0.0662, r_hip_roll: 0.0379, r_hip_pitch: 1.1216, r_knee: 0.3709, r_ankle_pitch: -0.1068,
    r_ankle_roll: -0.0362}
- beat: 2
  pose: {head_pan: -0.0022, head_tilt: 0.0419, l_shoulder_pitch: 0.8526, l_shoulder_roll: 0.117, l_elbow: 1.1976, r_shoulder_pitch: 0.6024, r_shoulder_roll: -0.25, r_elbow: 1.9168, l_hip_yaw: 0.0249, l_hip_roll: -0.0188,
    l_hip_pitch: 1.1792, l_knee: 0.5316, l_ankle_pitch: -0.004, l_ankle_roll: 0.0339, r_hip_yaw: 0.0668, r_hip_roll: 0.037, r_hip_pitch: 1.1218, r_knee: 0.3708, r_ankle_pitch: -0.107, r_ankle_roll: -0.0359}
- beat: 2.125
  pose: {head_pan: -0.003, head_tilt: 0.0421, l_shoulder_pitch: 0.8521, l_shoulder_roll: 0.1191, l_elbow: 1.1977, r_shoulder_pitch: 0.6025, r_shoulder_roll: -0.2474, r_elbow: 1.9162, l_hip_yaw: 0.0258,
    l_hip_roll: -0.0198, l_hip_pitch: 1.1796, l_knee: 0.5322, l_ankle_pitch: -0.0036, l_ankle_roll: 0.0342, r_hip_yaw: 0.0677, r_hip_roll: 0.036, r_hip_pitch: 1.1221, r_knee: 0.3703, r_ankle_pitch: -0.1076,
    r_ankle_roll: -0.0356}
- beat: 2.25
  pose: {head_pan: -0.0047, head_tilt: 0.0422, l_shoulder_pitch: 0.8497, l_shoulder_roll: 0.1209, l_elbow: 1.199, r_shoulder_pitch: 0.6034, r_shoulder_roll: -0.2449, r_elbow: 1.9153, l_hip_yaw: 0.0281,
    l_hip_roll: -0.022, l_hip_pitch: 1.1811, l_knee: 0.534, l_ankle_pitch: -0.0024, l_ankle_roll: 0.035, r_hip_yaw: 0.07, r_hip_roll: 0.0338, r_hip_pitch: 1.1228, r_knee: 0.3689, r_ankle_pitch: -0.1091,
    r_ankle_roll: -0.0348}
- beat: 2.375
  pose: {head_pan: -0.0083, head_tilt: 0.0416, l_shoulder_pitch: 0.8418, l_shoulder_roll: 0.1191, l_elbow: 1.1997, r_shoulder_pitch: 0.6035, r_shoulder_roll: -0.2471, r_elbow: 1.915, l_hip_yaw: 0.0331,
    l_hip_roll: -0.0283, l_hip_pitch: 1.1817, l_knee: 0.538, l_ankle_pitch: 0.001, l_ankle_roll: 0.0375, r_hip_yaw: 0.075, r_hip_roll: 0.0274, r_hip_pitch: 1.1228, r_knee: 0.367, r_ankle_pitch: -0.1112,
    r_ankle_roll: -0.0322}
- beat: 2.5
  pose: {head_pan: -0.0121, head_tilt: 0.0415, l_shoulder_pitch: 0.8269, l_shoulder_roll: 0.1104, l_elbow: 1.1988, r_shoulder_pitch: 0.5983, r_shoulder_roll: -0.2546, r_elbow: 1.9162, l_hip_yaw: 0.0401,
    l_hip_roll: -0.0454, l_hip_pitch: 1.1745, l_knee: 0.5391, l_ankle_pitch: 0.0063, l_ankle_roll: 0.0441, r_hip_yaw: 0.0817, r_hip_roll: 0.0103, r_hip_pitch: 1.1208, r_knee: 0.3686, r_ankle_pitch: -0.1113,
    r_ankle_roll: -0.0254}
- beat: 2.625
  pose: {head_pan: -0.0142, head_tilt: 0.0416, l_shoulder_pitch: 0.8097, l_shoulder_roll: 0.1034, l_elbow: 1.2027, r_shoulder_pitch: 0.5891, r_shoulder_roll: -0.2572, r_elbow: 1.9193, l_hip_yaw: 0.0463,
    l_hip_roll: -0.0709, l_hip_pitch: 1.1627, l_knee: 0.5333, l_ankle_pitch: 0.0096, l_ankle_roll: 0.0535, r_hip_yaw: 0.0875, r_hip_roll: -0.0155, r_hip_pitch: 1.121, r_knee: 0.3736, r_ankle_pitch: -0.1103,
    r_ankle_roll: -0.0155}
- beat: 2.75
  pose: {head_pan: -0.0165, head_tilt: 0.0383, l_shoulder_pitch: 0.7986, l_shoulder_roll: 0.0988, l_elbow: 1.2072, r_shoulder_pitch: 0.5805, r_shoulder_roll: -0.2559, r_elbow: 1.9225, l_hip_yaw: 0.0489,
    l_hip_roll: -0.0919, l_hip_pitch: 1.1521, l_knee: 0.5242, l_ankle_pitch: 0.0096, l_ankle_roll: 0.0611, r_hip_yaw: 0.0897, r_hip_roll: -0.0368, r_hip_pitch: 1.1229, r_knee: 0.3797, r_ankle_pitch: -0.1083,
    r_ankle_roll: -0.0074}
- beat: 2.875
  pose: {head_pan: -0.0194, head_tilt: 0.0343, l_shoulder_pitch: 0.7934, l_shoulder_roll: 0.0943, l_elbow: 1.209, r_shoulder_pitch: 0.5757, r_shoulder_roll: -0.2553, r_elbow: 1.9242, l_hip_yaw: 0.0487,
    l_hip_roll: -0.1043, l_hip_pitch: 1.1443, l_knee: 0.5164, l_ankle_pitch: 0.0083, l_ankle_roll: 0.0656, r_hip_yaw: 0.0893, r_hip_roll: -0.0493, r_hip_pitch: 1.1242, r_knee: 0.3852, r_ankle_pitch: -0.1059,
    r_ankle_roll: -0.0027}
- beat: 3
  pose: {head_pan: -0.0219, head_tilt: 0.0311, l_shoulder_pitch: 0.7909, l_shoulder_roll: 0.0906, l_elbow: 1.209, r_shoulder_pitch: 0.5735, r_shoulder_roll: -0.2552, r_elbow: 1.9249, l_hip_yaw: 0.0476,
    l_hip_roll: -0.1113, l_hip_pitch: 1.1388, l_knee: 0.5106, l_ankle_pitch: 0.007, l_ankle_roll: 0.0681, r_hip_yaw: 0.088, r_hip_roll: -0.0565, r_hip_pitch: 1.125, r_knee: 0.3896, r_ankle_pitch: -0.1036,
    r_ankle_roll: 0.0}
- beat: 3.125
  pose: {head_pan: -0.0249, head_tilt: 0.0274, l_shoulder_pitch: 0.7888, l_shoulder_roll: 0.0864, l_elbow: 1.2084, r_shoulder_pitch: 0.5717, r_shoulder_roll: -0.2553, r_elbow: 1.9254, l_hip_yaw: 0.0458,
    l_hip_roll: -0.1183, l_hip_pitch: 1.1329, l_knee: 0.504, l_ankle_pitch: 0.0052, l_ankle_roll: 0.0706, r_hip_yaw: 0.0861, r_hip_roll: -0.0635, r_hip_pitch: 1.126, r_knee: 0.3947, r_ankle_pitch: -0.1009,
    r_ankle_roll: 0.0027}
- beat: 3.25
  pose: {head_pan: -0.0306, head_tilt: 0.0202, l_shoulder_pitch: 0.786, l_shoulder_roll: 0.078, l_elbow: 1.2056, r_shoulder_pitch: 0.5694, r_shoulder_roll: -0.2551, r_elbow: 1.9256, l_hip_yaw: 0.0407, l_hip_roll: -0.1296,
    l_hip_pitch: 1.1212, l_knee: 0.4903, l_ankle_pitch: 0.0007, l_ankle_roll: 0.0746, r_hip_yaw: 0.0807, r_hip_roll: -0.075, r_hip_pitch: 1.1281, r_knee: 0.4061, r_ankle_pitch: -0.0944, r_ankle_roll: 0.007}
- beat: 3.375
  pose: {head_pan: -0.0382, head_tilt: 0.0097, l_shoulder_pitch: 0.782, l_shoulder_roll: 0.0658, l_elbow: 1.2032, r_shoulder_pitch: 0.5667, r_shoulder_roll: -0.251, r_elbow: 1.9251, l_hip_yaw: 0.0283, l_hip_roll: -0.1447,
    l_hip_pitch: 1.1018, l_knee: 0.4657, l_ankle_pitch: -0.0087, l_ankle_roll: 0.0798, r_hip_yaw: 0.068, r_hip_roll: -0.0901, r_hip_pitch: 1.1327, r_knee: 0.4287, r_ankle_pitch: -0.0812, r_ankle_roll: 0.0125}
- beat: 3.5
  pose: {head_pan: -0.0419, head_tilt: 0.0025, l_shoulder_pitch: 0.7766, l_shoulder_roll: 0.0593, l_elbow: 1.2104, r_shoulder_pitch: 0.5657, r_shoulder_roll: -0.237, r_elbow: 1.9228, l_hip_yaw: 0.0105,
    l_hip_roll: -0.1529, l_hip_pitch: 1.0813, l_knee: 0.4401, l_ankle_pitch: -0.0199, l_ankle_roll: 0.0821, r_hip_yaw: 0.0498, r_hip_roll: -0.0982, r_hip_pitch: 1.1372, r_knee: 0.4576, r_ankle_pitch: -0.0632,
    r_ankle_roll: 0.0149}
- beat: 3.625
  pose: {head_pan: -0.041, head_tilt: 0.0001, l_shoulder_pitch: 0.7728, l_shoulder_roll: 0.0624, l_elbow: 1.2157, r_shoulder_pitch: 0.5652, r_shoulder_roll: -0.2239, r_elbow: 1.9215, l_hip_yaw: -0.0058,
    l_hip_roll: -0.149, l_hip_pitch: 1.0649, l_knee: 0.4257, l_ankle_pitch: -0.0265, l_ankle_roll: 0.08, r_hip_yaw: 0.0331, r_hip_roll: -0.0937, r_hip_pitch: 1.1355, r_knee: 0.4816, r_ankle_pitch: -0.0459,
    r_ankle_roll: 0.0126}
- beat: 3.75
  pose: {head_pan: -0.0383, head_tilt: 0.0003, l_shoulder_pitch: 0.7694, l_shoulder_roll: 0.0666, l_elbow: 1.2138, r_shoulder_pitch: 0.5627, r_shoulder_roll: -0.2206, r_elbow: 1.9222, l_hip_yaw: -0.0185,
    l_hip_roll: -0.1426, l_hip_pitch: 1.0525, l_knee: 0.4182, l_ankle_pitch: -0.0299, l_ankle_roll: 0.0773, r_hip_yaw: 0.0201, r_hip_roll: -0.0868, r_hip_pitch: 1.1315, r_knee: 0.4995, r_ankle_pitch: -0.0319,
    r_ankle_roll: 0.0095}
- beat: 3.875
  pose: {head_pan: -0.0369, head_tilt: 0.0013, l_shoulder_pitch: 0.7655, l_shoulder_roll: 0.0681, l_elbow: 1.2122, r_shoulder_pitch: 0.5609, r_shoulder_roll: -0.2213, r_elbow: 1.9229, l_hip_yaw: -0.0264,
    l_hip_roll: -0.139, l_hip_pitch: 1.0454, l_knee: 0.4139, l_ankle_pitch: -0.0318, l_ankle_roll: 0.0757, r_hip_yaw: 0.012, r_hip_roll: -0.0829, r_hip_pitch: 1.1294, r_knee: 0.5105, r_ankle_pitch: -0.0234,
    r_ankle_roll: 0.0079}
- beat: 4
  pose: {head_pan: -0.0366, head_tilt: 0.0022, l_shoulder_pitch: 0.7634, l_shoulder_roll: 0.0686, l_elbow: 1.2113, r_shoulder_pitch: 0.56, r_shoulder_roll: -0.2217, r_elbow: 1.9232, l_hip_yaw: -0.0311,
    l_hip_roll: -0.1367, l_hip_pitch: 1.0421, l_knee: 0.4114, l_ankle_pitch: -0.0331, l_ankle_roll: 0.0748, r_hip_yaw: 0.0073, r_hip_roll: -0.0805, r_hip_pitch: 1.1288, r_knee: 0.5165, r_ankle_pitch: -0.0189,
    r_ankle_roll: 0.0069}
- beat: 4.125
  pose: {head_pan: -0.0367, head_tilt: 0.0034, l_shoulder_pitch: 0.7623, l_shoulder_roll: 0.0688, l_elbow: 1.2104, r_shoulder_pitch: 0.5595, r_shoulder_roll: -0.2216, r_elbow: 1.9234, l_hip_yaw: -0.0357,
    l_hip_roll: -0.1342, l_hip_pitch: 1.0398, l_knee: 0.4089, l_ankle_pitch: -0.0348, l_ankle_roll: 0.0738, r_hip_yaw: 0.0026, r_hip_roll: -0.0779, r_hip_pitch: 1.1288, r_knee: 0.5219, r_ankle_pitch: -0.0149,
    r_ankle_roll: 0.0058}
- beat: 4.25
  pose: {head_pan: -0.0372, head_tilt: 0.006, l_shoulder_pitch: 0.7644, l_shoulder_roll: 0.0682, l_elbow: 1.2079, r_shoulder_pitch: 0.5597, r_shoulder_roll: -0.2196, r_elbow: 1.9226, l_hip_yaw: -0.0438,
    l_hip_roll: -0.1296, l_hip_pitch: 1.0385, l_knee: 0.4044, l_ankle_pitch: -0.0386, l_ankle_roll: 0.0719, r_hip_yaw: -0.0055, r_hip_roll: -0.0731, r_hip_pitch: 1.131, r_knee: 0.5299, r_ankle_pitch: -0.0095,
    r_ankle_roll: 0.0038}
- beat: 4.375
  pose: {head_pan: -0.0362, head_tilt: 0.0128, l_shoulder_pitch: 0.7718, l_shoulder_roll: 0.0651, l_elbow: 1.2082, r_shoulder_pitch: 0.5653, r_shoulder_roll: -0.2145, r_elbow: 1.922, l_hip_yaw: -0.0552,
    l_hip_roll: -0.1248, l_hip_pitch: 1.0414, l_knee: 0.3963, l_ankle_pitch: -0.0463, l_ankle_roll: 0.0701, r_hip_yaw: -0.0167, r_hip_roll: -0.0684, r_hip_pitch: 1.1398, r_knee: 0.5401, r_ankle_pitch: -0.0046,
    r_ankle_roll: 0.0019}
- beat: 4.5
  pose: {head_pan: -0.032, head_tilt: 0.0278, l_shoulder_pitch: 0.7774, l_shoulder_roll: 0.0636, l_elbow: 1.2316, r_shoulder_pitch: 0.5911, r_shoulder_roll: -0.2113, r_elbow: 1.9277, l_hip_yaw: -0.0613,
    l_hip_roll: -0.1272, l_hip_pitch: 1.0523, l_knee: 0.3873, l_ankle_pitch: -0.0557, l_ankle_roll: 0.071, r_hip_yaw: -0.0223, r_hip_roll: -0.0713, r_hip_pitch: 1.1569, r_knee: 0.5446, r_ankle_pitch: -0.0069,
    r_ankle_roll: 0.0029}
- beat: 4.625
  pose: {head_pan: -0.0309, head_tilt: 0.0409, l_shoulder_pitch: 0.7899, l_shoulder_roll: 0.0644, l_elbow: 1.2536, r_shoulder_pitch: 0.6189, r_shoulder_roll: -0.2079, r_elbow: 1.9276, l_hip_yaw: -0.061,
    l_hip_roll: -0.1283, l_hip_pitch: 1.0637, l_knee: 0.3841, l_ankle_pitch: -0.0611, l_ankle_roll: 0.0715, r_hip_yaw: -0.0214, r_hip_roll: -0.0727, r_hip_pitch: 1.1683, r_knee: 0.54, r_ankle_pitch: -0.0138,
    r_ankle_roll: 0.0034}
- beat: 4.75
  pose: {head_pan: -0.0301, head_tilt: 0.0445, l_shoulder_pitch: 0.8018, l_shoulder_roll: 0.063, l_elbow: 1.2612, r_shoulder_pitch: 0.6254, r_shoulder_roll: -0.2064, r_elbow: 1.9237, l_hip_yaw: -0.0596,
    l_hip_roll: -0.1248, l_hip_pitch: 1.0651, l_knee: 0.3864, l_ankle_pitch: -0.0606, l_ankle_roll: 0.0704, r_hip_yaw: -0.02, r_hip_roll: -0.0691, r_hip_pitch: 1.1661, r_knee: 0.5359, r_ankle_pitch: -0.016,
    r_ankle_roll: 0.0021}
- beat: 4.875
  pose: {head_pan: -0.0292, head_tilt: 0.0453, l_shoulder_pitch: 0.8056, l_shoulder_roll: 0.0622, l_elbow: 1.268, r_shoulder_pitch: 0.6245, r_shoulder_roll: -0.2076, r_elbow: 1.923, l_hip_yaw: -0.0573,
    l_hip_roll: -0.1217, l_hip_pitch: 1.0628, l_knee: 0.3906, l_ankle_pitch: -0.0575, l_ankle_roll: 0.0693, r_hip_yaw: -0.0178, r_hip_roll: -0.0657, r_hip_pitch: 1.1596, r_knee: 0.5322, r_ankle_pitch: -0.0164,
    r_ankle_roll: 0.001}
- beat: 5
  pose: {head_pan: -0.0287, head_tilt: 0.0456, l_shoulder_pitch: 0.8067, l_shoulder_roll: 0.0622, l_elbow: 1.273, r_shoulder_pitch: 0.6233, r_shoulder_roll: -0.2087, r_elbow: 1.9231, l_hip_yaw: -0.0553,
    l_hip_roll: -0.1196, l_hip_pitch: 1.061, l_knee: 0.3938, l_ankle_pitch: -0.055, l_ankle_roll: 0.0686, r_hip_yaw: -0.0159, r_hip_roll: -0.0635, r_hip_pitch: 1.1547, r_knee: 0.5293, r_ankle_pitch: -0.0168,
    r_ankle_roll: 0.0002}
- beat: 5.125
  pose: {head_pan: -0.0284, head_tilt: 0.046, l_shoulder_pitch: 0.8076, l_shoulder_roll: 0.0632, l_elbow: 1.2784, r_shoulder_pitch: 0.6218, r_shoulder_roll: -0.2099, r_elbow: 1.9234, l_hip_yaw: -0.0525,
    l_hip_roll: -0.1172, l_hip_pitch: 1.0592, l_knee: 0.3979, l_ankle_pitch: -0.0519, l_ankle_roll: 0.0677, r_hip_yaw: -0.0133, r_hip_roll: -0.0609, r_hip_pitch: 1.1489, r_knee: 0.5255, r_ankle_pitch: -0.0175,
    r_ankle_roll: -0.0008}
- beat: 5.25
  pose: {head_pan: -0.0277, head_tilt: 0.0465, l_shoulder_pitch: 0.8101, l_shoulder_roll: 0.0664, l_elbow: 1.2858, r_shoulder_pitch: 0.6188, r_shoulder_roll: -0.2115, r_elbow: 1.9236, l_hip_yaw: -0.0476,
    l_hip_roll: -0.1127, l_hip_pitch: 1.0564, l_knee: 0.4054, l_ankle_pitch: -0.0465, l_ankle_roll: 0.0662, r_hip_yaw: -0.0085, r_hip_roll: -0.0561, r_hip_pitch: 1.1388, r_knee: 0.5183, r_ankle_pitch: -0.0192,
    r_ankle_roll: -0.0025}
- beat: 5.375
  pose: {head_pan: -0.0251, head_tilt: 0.0461, l_shoulder_pitch: 0.8201, l_shoulder_roll: 0.0746, l_elbow: 1.2884, r_shoulder_pitch: 0.6131, r_shoulder_roll: -0.2117, r_elbow: 1.9214, l_hip_yaw: -0.0403,
    l_hip_roll: -0.1057, l_hip_pitch: 1.0531, l_knee: 0.4165, l_ankle_pitch: -0.0386, l_ankle_roll: 0.0636, r_hip_yaw: -0.0016, r_hip_roll: -0.0487, r_hip_pitch: 1.1246, r_knee: 0.5077, r_ankle_pitch: -0.022,
    r_ankle_roll: -0.0052}
- beat: 5.5
  pose: {head_pan: -0.0198, head_tilt: 0.0423, l_shoulder_pitch: 0.8343, l_shoulder_roll: 0.0894, l_elbow: 1.2814, r_shoulder_pitch: 0.6066, r_shoulder_roll: -0.2079, r_elbow: 1.9161, l_hip_yaw: -0.0324,
    l_hip_roll: -0.1006, l_hip_pitch: 1.0486, l_knee: 0.4279, l_ankle_pitch: -0.0301, l_ankle_roll: 0.0616, r_hip_yaw: 0.006, r_hip_roll: -0.0433, r_hip_pitch: 1.1104, r_knee: 0.4985, r_ankle_pitch: -0.0241,
    r_ankle_roll: -0.0074}
- beat: 5.625
  pose: {head_pan: -0.0161, head_tilt: 0.0374, l_shoulder_pitch: 0.8377, l_shoulder_roll: 0.1105, l_elbow: 1.2777, r_shoulder_pitch: 0.6074, r_shoulder_roll: -0.2, r_elbow: 1.9134, l_hip_yaw: -0.021, l_hip_roll: -0.1026,
    l_hip_pitch: 1.0437, l_knee: 0.4392, l_ankle_pitch: -0.0204, l_ankle_roll: 0.0619, r_hip_yaw: 0.017, r_hip_roll: -0.0451, r_hip_pitch: 1.0985, r_knee: 0.49, r_ankle_pitch: -0.0273, r_ankle_roll: -0.007}
- beat: 5.75
  pose: {head_pan: -0.015, head_tilt: 0.0366, l_shoulder_pitch: 0.8351, l_shoulder_roll: 0.1266, l_elbow: 1.2761, r_shoulder_pitch: 0.6129, r_shoulder_roll: -0.1936, r_elbow: 1.9126, l_hip_yaw: -0.0085,
    l_hip_roll: -0.1088, l_hip_pitch: 1.042, l_knee: 0.4489, l_ankle_pitch: -0.0121, l_ankle_roll: 0.0639, r_hip_yaw: 0.0293, r_hip_roll: -0.0513, r_hip_pitch: 1.0916, r_knee: 0.4812, r_ankle_pitch: -0.0324,
    r_ankle_roll: -0.0048}
- beat: 5.875
  pose: {head_pan: -0.0144, head_tilt: 0.0375, l_shoulder_pitch: 0.8322, l_shoulder_roll: 0.1329, l_elbow: 1.2728, r_shoulder_pitch: 0.6157, r_shoulder_roll: -0.1907, r_elbow: 1.9115, l_hip_yaw: 0.0001,
    l_hip_roll: -0.115, l_hip_pitch: 1.0416, l_knee: 0.4542, l_ankle_pitch: -0.0072, l_ankle_roll: 0.0661, r_hip_yaw: 0.0376, r_hip_roll: -0.0577, r_hip_pitch: 1.0891, r_knee: 0.4759, r_ankle_pitch: -0.0362,
    r_ankle_roll: -0.0024}
- beat: 6
  pose: {head_pan: -0.0142, head_tilt: 0.0384, l_shoulder_pitch: 0.8301, l_shoulder_roll: 0.1352, l_elbow: 1.2705, r_shoulder_pitch: 0.6172, r_shoulder_roll: -0.1895, r_elbow: 1.9109, l_hip_yaw: 0.0052,
    l_hip_roll: -0.1196, l_hip_pitch: 1.0419, l_knee: 0.4569, l_ankle_pitch: -0.0046, l_ankle_roll: 0.0677, r_hip_yaw: 0.0427, r_hip_roll: -0.0624, r_hip_pitch: 1.0885, r_knee: 0.4728, r_ankle_pitch: -0.0387,
    r_ankle_roll: -0.0006}
- beat: 6.125
  pose: {head_pan: -0.0142, head_tilt: 0.0393, l_shoulder_pitch: 0.8281, l_shoulder_roll: 0.137, l_elbow: 1.2684, r_shoulder_pitch: 0.619, r_shoulder_roll: -0.1886, r_elbow: 1.9102, l_hip_yaw: 0.0103, l_hip_roll: -0.1245,
    l_hip_pitch: 1.0429, l_knee: 0.4594, l_ankle_pitch: -0.0023, l_ankle_roll: 0.0695, r_hip_yaw: 0.0477, r_hip_roll: -0.0675, r_hip_pitch: 1.0888, r_knee: 0.4695, r_ankle_pitch: -0.0417, r_ankle_roll: 0.0014}
- beat: 6.25
  pose: {head_pan: -0.015, head_tilt: 0.041, l_shoulder_pitch: 0.8253, l_shoulder_roll: 0.1395, l_elbow: 1.2654, r_shoulder_pitch: 0.6223, r_shoulder_roll: -0.1874, r_elbow: 1.9086, l_hip_yaw: 0.0189, l_hip_roll: -0.1331,
    l_hip_pitch: 1.0467, l_knee: 0.4633, l_ankle_pitch: 0.0008, l_ankle_roll: 0.0726, r_hip_yaw: 0.0563, r_hip_roll: -0.0765, r_hip_pitch: 1.0911, r_knee: 0.463, r_ankle_pitch: -0.0477, r_ankle_roll: 0.0049}
- beat: 6.375
  pose: {head_pan: -0.0182, head_tilt: 0.0425, l_shoulder_pitch: 0.8245, l_shoulder_roll: 0.1434, l_elbow: 1.2595, r_shoulder_pitch: 0.6243, r_shoulder_roll: -0.1867, r_elbow: 1.9056, l_hip_yaw: 0.031,
    l_hip_roll: -0.1454, l_hip_pitch: 1.0574, l_knee: 0.4685, l_ankle_pitch: 0.0036, l_ankle_roll: 0.0772, r_hip_yaw: 0.0686, r_hip_roll: -0.0896, r_hip_pitch: 1.0985, r_knee: 0.4512, r_ankle_pitch: -0.0592,
    r_ankle_roll: 0.0101}
- beat: 6.5
  pose: {head_pan: -0.0214, head_tilt: 0.0411, l_shoulder_pitch: 0.83, l_shoulder_roll: 0.1438, l_elbow: 1.2454, r_shoulder_pitch: 0.6157, r_shoulder_roll: -0.1923, r_elbow: 1.9048, l_hip_yaw: 0.0401, l_hip_roll: -0.158,
    l_hip_pitch: 1.0695, l_knee: 0.4707, l_ankle_pitch: 0.004, l_ankle_roll: 0.082, r_hip_yaw: 0.078, r_hip_roll: -0.1031, r_hip_pitch: 1.1091, r_knee: 0.4408, r_ankle_pitch: -0.0703, r_ankle_roll: 0.0155}
- beat: 6.625
  pose: {head_pan: -0.0214, head_tilt: 0.0382, l_shoulder_pitch: 0.8322, l_shoulder_roll: 0.1305, l_elbow: 1.2395, r_shoulder_pitch: 0.6063, r_shoulder_roll: -0.2074, r_elbow: 1.9095, l_hip_yaw: 0.0428,
    l_hip_roll: -0.1727, l_hip_pitch: 1.0692, l_knee: 0.4654, l_ankle_pitch: 0.0029, l_ankle_roll: 0.0876, r_hip_yaw: 0.0806, r_hip_roll: -0.1185, r_hip_pitch: 1.116, r_knee: 0.4428, r_ankle_pitch: -0.072,
    r_ankle_roll: 0.0218}
- beat: 6.75
  pose: {head_pan: -0.0212, head_tilt: 0.0372, l_shoulder_pitch: 0.8298, l_shoulder_roll: 0.1146, l_elbow: 1.2464, r_shoulder_pitch: 0.606, r_shoulder_roll: -0.2148, r_elbow: 1.9124, l_hip_yaw: 0.0435,
    l_hip_roll: -0.1867, l_hip_pitch: 1.0625, l_knee: 0.4585, l_ankle_pitch: 0.0022, l_ankle_roll: 0.0928, r_hip_yaw: 0.0809, r_hip_roll: -0.1331, r_hip_pitch: 1.1192, r_knee: 0.4499, r_ankle_pitch: -0.0691,
    r_ankle_roll: 0.0277}
- beat: 6.875
  pose: {head_pan: -0.0214, head_tilt: 0.037, l_shoulder_pitch: 0.8293, l_shoulder_roll: 0.1051, l_elbow: 1.2504, r_shoulder_pitch: 0.6055, r_shoulder_roll: -0.2145, r_elbow: 1.9137, l_hip_yaw: 0.0431,
    l_hip_roll: -0.1953, l_hip_pitch: 1.0572, l_knee: 0.4534, l_ankle_pitch: 0.0014, l_ankle_roll: 0.0959, r_hip_yaw: 0.0802, r_hip_roll: -0.142, r_hip_pitch: 1.1211, r_knee: 0.4559, r_ankle_pitch: -0.0662,
    r_ankle_roll: 0.0313}
- beat: 7
  pose: {head_pan: -0.0214, head_tilt: 0.0368, l_shoulder_pitch: 0.8299, l_shoulder_roll: 0.1001, l_elbow: 1.2514, r_shoulder_pitch: 0.6045, r_shoulder_roll: -0.2128, r_elbow: 1.9145, l_hip_yaw: 0.0424,
    l_hip_roll: -0.2, l_hip_pitch: 1.0538, l_knee: 0.45, l_ankle_pitch: 0.0007, l_ankle_roll: 0.0975, r_hip_yaw: 0.0793, r_hip_roll: -0.1469, r_hip_pitch: 1.1222, r_knee: 0.4601, r_ankle_pitch: -0.0639,
    r_ankle_roll: 0.0332}
- beat: 7.125
  pose: {head_pan: -0.0214, head_tilt: 0.0365, l_shoulder_pitch: 0.8307, l_shoulder_roll: 0.0954, l_elbow: 1.2519, r_shoulder_pitch: 0.6032, r_shoulder_roll: -0.2107, r_elbow: 1.9153, l_hip_yaw: 0.0414,
    l_hip_roll: -0.2045, l_hip_pitch: 1.0502, l_knee: 0.4465, l_ankle_pitch: -0.0, l_ankle_roll: 0.0991, r_hip_yaw: 0.0782, r_hip_roll: -0.1515, r_hip_pitch: 1.1233, r_knee: 0.4646, r_ankle_pitch: -0.0615,
    r_ankle_roll: 0.0349}
- beat: 7.25
  pose: {head_pan: -0.0211, head_tilt: 0.0355, l_shoulder_pitch: 0.8326, l_shoulder_roll: 0.0892, l_elbow: 1.2516, r_shoulder_pitch: 0.601, r_shoulder_roll: -0.2065, r_elbow: 1.9164, l_hip_yaw: 0.0391,
    l_hip_roll: -0.2109, l_hip_pitch: 1.044, l_knee: 0.4408, l_ankle_pitch: -0.0014, l_ankle_roll: 0.1013, r_hip_yaw: 0.0757, r_hip_roll: -0.1582, r_hip_pitch: 1.1248, r_knee: 0.4727, r_ankle_pitch: -0.0569,
    r_ankle_roll: 0.0374}
- beat: 7.375
  pose: {head_pan: -0.0206, head_tilt: 0.0333, l_shoulder_pitch: 0.8363, l_shoulder_roll: 0.0837, l_elbow: 1.2511, r_shoulder_pitch: 0.5994, r_shoulder_roll: -0.1995, r_elbow: 1.9168, l_hip_yaw: 0.0346,
    l_hip_roll: -0.2175, l_hip_pitch: 1.0349, l_knee: 0.433, l_ankle_pitch: -0.0036, l_ankle_roll: 0.1033, r_hip_yaw: 0.0709, r_hip_roll: -0.1649, r_hip_pitch: 1.126, r_knee: 0.4852, r_ankle_pitch: -0.0494,
    r_ankle_roll: 0.0398}
- beat: 7.5
  pose: {head_pan: -0.0199, head_tilt: 0.0292, l_shoulder_pitch: 0.846, l_shoulder_roll: 0.0859, l_elbow: 1.2484, r_shoulder_pitch: 0.6042, r_shoulder_roll: -0.1904, r_elbow: 1.9152, l_hip_yaw: 0.028, l_hip_roll: -0.2177,
    l_hip_pitch: 1.0254, l_knee: 0.427, l_ankle_pitch: -0.0058, l_ankle_roll: 0.103, r_hip_yaw: 0.064, r_hip_roll: -0.1648, r_hip_pitch: 1.1245, r_knee: 0.4982, r_ankle_pitch: -0.0404, r_ankle_roll: 0.0394}
- beat: 7.625
  pose: {head_pan: -0.0198, head_tilt: 0.0254, l_shoulder_pitch: 0.8681, l_shoulder_roll: 0.1059, l_elbow: 1.2305, r_shoulder_pitch: 0.614, r_shoulder_roll: -0.1789, r_elbow: 1.912, l_hip_yaw: 0.0226, l_hip_roll: -0.2061,
    l_hip_pitch: 1.0184, l_knee: 0.4284, l_ankle_pitch: -0.0055, l_ankle_roll: 0.0984, r_hip_yaw: 0.0585, r_hip_roll: -0.1523, r_hip_pitch: 1.1159, r_knee: 0.504, r_ankle_pitch: -0.0338, r_ankle_roll: 0.034}
- beat: 7.75
  pose: {head_pan: -0.0198, head_tilt: 0.0248, l_shoulder_pitch: 0.8978, l_shoulder_roll: 0.1349, l_elbow: 1.2008, r_shoulder_pitch: 0.6194, r_shoulder_roll: -0.1678, r_elbow: 1.9089, l_hip_yaw: 0.0187,
    l_hip_roll: -0.1873, l_hip_pitch: 1.0151, l_knee: 0.435, l_ankle_pitch: -0.0037, l_ankle_roll: 0.0911, r_hip_yaw: 0.0547, r_hip_roll: -0.1324, r_hip_pitch: 1.1039, r_knee: 0.5027, r_ankle_pitch: -0.0305,
    r_ankle_roll: 0.0257}
- beat: 7.875
  pose: {head_pan: -0.0197, head_tilt: 0.0257, l_shoulder_pitch: 0.918, l_shoulder_roll: 0.1538, l_elbow: 1.1808, r_shoulder_pitch: 0.622, r_shoulder_roll: -0.162, r_elbow: 1.9071, l_hip_yaw: 0.0161, l_hip_roll: -0.1728,
    l_hip_pitch: 1.0145, l_knee: 0.4404, l_ankle_pitch: -0.0024, l_ankle_roll: 0.0855, r_hip_yaw: 0.0522, r_hip_roll: -0.117, r_hip_pitch: 1.0957, r_knee: 0.4999, r_ankle_pitch: -0.0292, r_ankle_roll: 0.0194}
- beat: 8
  pose: {head_pan: -0.0198, head_tilt: 0.0265, l_shoulder_pitch: 0.9283, l_shoulder_roll: 0.1637, l_elbow: 1.1711, r_shoulder_pitch: 0.6236, r_shoulder_roll: -0.1594, r_elbow: 1.906, l_hip_yaw: 0.0147,
    l_hip_roll: -0.1636, l_hip_pitch: 1.0149, l_knee: 0.4441, l_ankle_pitch: -0.0015, l_ankle_roll: 0.0821, r_hip_yaw: 0.0508, r_hip_roll: -0.1075, r_hip_pitch: 1.0908, r_knee: 0.4974, r_ankle_pitch: -0.029,
    r_ankle_roll: 0.0155}
- beat: 8.125
  pose: {head_pan: -0.02, head_tilt: 0.0274, l_shoulder_pitch: 0.9372, l_shoulder_roll: 0.1726, l_elbow: 1.1632, r_shoulder_pitch: 0.6252, r_shoulder_roll: -0.1571, r_elbow: 1.9048, l_hip_yaw: 0.0135, l_hip_roll: -0.1542,
    l_hip_pitch: 1.0157, l_knee: 0.4481, l_ankle_pitch: -0.0004, l_ankle_roll: 0.0786, r_hip_yaw: 0.0496, r_hip_roll: -0.0976, r_hip_pitch: 1.086, r_knee: 0.4944, r_ankle_pitch: -0.029, r_ankle_roll: 0.0116}
- beat: 8.25
  pose: {head_pan: -0.0208, head_tilt: 0.0298, l_shoulder_pitch: 0.9455, l_shoulder_roll: 0.1837, l_elbow: 1.1577, r_shoulder_pitch: 0.6266, r_shoulder_roll: -0.1549, r_elbow: 1.903, l_hip_yaw: 0.012, l_hip_roll: -0.138,
    l_hip_pitch: 1.0184, l_knee: 0.4558, l_ankle_pitch: 0.0017, l_ankle_roll: 0.0727, r_hip_yaw: 0.0483, r_hip_roll: -0.0808, r_hip_pitch: 1.078, r_knee: 0.4877, r_ankle_pitch: -0.0299, r_ankle_roll: 0.0051}
- beat: 8.375
  pose: {head_pan: -0.0221, head_tilt: 0.0355, l_shoulder_pitch: 0.9473, l_shoulder_roll: 0.1933, l_elbow: 1.1622, r_shoulder_pitch: 0.6267, r_shoulder_roll: -0.1556, r_elbow: 1.9028, l_hip_yaw: 0.0109,
    l_hip_roll: -0.1146, l_hip_pitch: 1.0252, l_knee: 0.4681, l_ankle_pitch: 0.0051, l_ankle_roll: 0.0643, r_hip_yaw: 0.0474, r_hip_roll: -0.0567, r_hip_pitch: 1.0679, r_knee: 0.4758, r_ankle_pitch: -0.033,
    r_ankle_roll: -0.0041}
- beat: 8.5
  pose: {head_pan: -0.023, head_tilt: 0.041, l_shoulder_pitch: 0.9412, l_shoulder_roll: 0.1888, l_elbow: 1.1746, r_shoulder_pitch: 0.6289, r_shoulder_roll: -0.1634, r_elbow: 1.9047, l_hip_yaw: 0.01, l_hip_roll: -0.0947,
    l_hip_pitch: 1.0385, l_knee: 0.4779, l_ankle_pitch: 0.0057, l_ankle_roll: 0.0575, r_hip_yaw: 0.047, r_hip_roll: -0.0365, r_hip_pitch: 1.0655, r_knee: 0.4623, r_ankle_pitch: -0.0394, r_ankle_roll: -0.0114}
- beat: 8.625
  pose: {head_pan: -0.0222, head_tilt: 0.0396, l_shoulder_pitch: 0.9332, l_shoulder_roll: 0.1765, l_elbow: 1.1799, r_shoulder_pitch: 0.6276, r_shoulder_roll: -0.1638, r_elbow: 1.9016, l_hip_yaw: 0.0089,
    l_hip_roll: -0.0832, l_hip_pitch: 1.0511, l_knee: 0.4826, l_ankle_pitch: 0.0041, l_ankle_roll: 0.0538, r_hip_yaw: 0.0464, r_hip_roll: -0.025, r_hip_pitch: 1.0687, r_knee: 0.4528, r_ankle_pitch: -0.0454,
    r_ankle_roll: -0.0154}
- beat: 8.75
  pose: {head_pan: -0.0202, head_tilt: 0.0384, l_shoulder_pitch: 0.9244, l_shoulder_roll: 0.1708, l_elbow: 1.184, r_shoulder_pitch: 0.6244, r_shoulder_roll: -0.1575, r_elbow: 1.9007, l_hip_yaw: 0.0095,
    l_hip_roll: -0.0773, l_hip_pitch: 1.0583, l_knee: 0.486, l_ankle_pitch: 0.0039, l_ankle_roll: 0.0518, r_hip_yaw: 0.0472, r_hip_roll: -0.0192, r_hip_pitch: 1.0703, r_knee: 0.447, r_ankle_pitch: -0.049,
    r_ankle_roll: -0.0175}
- beat: 8.875
  pose: {head_pan: -0.0191, head_tilt: 0.038, l_shoulder_pitch: 0.9181, l_shoulder_roll: 0.1695, l_elbow: 1.1872, r_shoulder_pitch: 0.6253, r_shoulder_roll: -0.1541, r_elbow: 1.9006, l_hip_yaw: 0.011, l_hip_roll: -0.075,
    l_hip_pitch: 1.0612, l_knee: 0.4889, l_ankle_pitch: 0.0048, l_ankle_roll: 0.051, r_hip_yaw: 0.0488, r_hip_roll: -0.0169, r_hip_pitch: 1.0701, r_knee: 0.4438, r_ankle_pitch: -0.0509, r_ankle_roll: -0.0183}
- beat: 9
  pose: {head_pan: -0.0186, head_tilt: 0.0379, l_shoulder_pitch: 0.9141, l_shoulder_roll: 0.1691, l_elbow: 1.1894, r_shoulder_pitch: 0.6268, r_shoulder_roll: -0.1526, r_elbow: 1.9004, l_hip_yaw: 0.0122,
    l_hip_roll: -0.074, l_hip_pitch: 1.0624, l_knee: 0.4908, l_ankle_pitch: 0.0058, l_ankle_roll: 0.0506, r_hip_yaw: 0.05, r_hip_roll: -0.0159, r_hip_pitch: 1.0695, r_knee: 0.4419, r_ankle_pitch: -0.0519,
    r_ankle_roll: -0.0187}
- beat: 9.125
  pose: {head_pan: -0.0183, head_tilt: 0.0381, l_shoulder_pitch: 0.9099, l_shoulder_roll: 0.1692, l_elbow: 1.1922, r_shoulder_pitch: 0.6287, r_shoulder_roll: -0.1516, r_elbow: 1.8999, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0733, l_hip_pitch: 1.0633, l_knee: 0.4931, l_ankle_pitch: 0.0071, l_ankle_roll: 0.0504, r_hip_yaw: 0.0515, r_hip_roll: -0.0151, r_hip_pitch: 1.0686, r_knee: 0.4402, r_ankle_pitch: -0.0528,
    r_ankle_roll: -0.0189}
- beat: 9.25
  pose: {head_pan: -0.0178, head_tilt: 0.0397, l_shoulder_pitch: 0.9025, l_shoulder_roll: 0.1698, l_elbow: 1.1983, r_shoulder_pitch: 0.6312, r_shoulder_roll: -0.1498, r_elbow: 1.8992, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0723, l_hip_pitch: 1.0645, l_knee: 0.4973, l_ankle_pitch: 0.0097, l_ankle_roll: 0.05, r_hip_yaw: 0.0544, r_hip_roll: -0.0141, r_hip_pitch: 1.0667, r_knee: 0.4371, r_ankle_pitch: -0.0543,
    r_ankle_roll: -0.0193}
- beat: 9.375
  pose: {head_pan: -0.0169, head_tilt: 0.0449, l_shoulder_pitch: 0.892, l_shoulder_roll: 0.1716, l_elbow: 1.2122, r_shoulder_pitch: 0.6312, r_shoulder_roll: -0.1444, r_elbow: 1.8986, l_hip_yaw: 0.023, l_hip_roll: -0.0709,
    l_hip_pitch: 1.068, l_knee: 0.5057, l_ankle_pitch: 0.0146, l_ankle_roll: 0.0496, r_hip_yaw: 0.0608, r_hip_roll: -0.0129, r_hip_pitch: 1.064, r_knee: 0.4307, r_ankle_pitch: -0.0579, r_ankle_roll: -0.0197}
- beat: 9.5
  pose: {head_pan: -0.0165, head_tilt: 0.0525, l_shoulder_pitch: 0.8882, l_shoulder_roll: 0.1756, l_elbow: 1.2277, r_shoulder_pitch: 0.6266, r_shoulder_roll: -0.1329, r_elbow: 1.8994, l_hip_yaw: 0.0327,
    l_hip_roll: -0.0675, l_hip_pitch: 1.0769, l_knee: 0.5192, l_ankle_pitch: 0.0213, l_ankle_roll: 0.0483, r_hip_yaw: 0.0705, r_hip_roll: -0.0096, r_hip_pitch: 1.0622, r_knee: 0.4197, r_ankle_pitch: -0.065,
    r_ankle_roll: -0.0208}
- beat: 9.625
  pose: {head_pan: -0.0191, head_tilt: 0.0584, l_shoulder_pitch: 0.8983, l_shoulder_roll: 0.1797, l_elbow: 1.2298, r_shoulder_pitch: 0.6237, r_shoulder_roll: -0.1247, r_elbow: 1.9001, l_hip_yaw: 0.0398,
    l_hip_roll: -0.0621, l_hip_pitch: 1.0862, l_knee: 0.5314, l_ankle_pitch: 0.0263, l_ankle_roll: 0.0463, r_hip_yaw: 0.0778, r_hip_roll: -0.0043, r_hip_pitch: 1.0613, r_knee: 0.4102, r_ankle_pitch: -0.0712,
    r_ankle_roll: -0.0228}
- beat: 9.75
  pose: {head_pan: -0.0246, head_tilt: 0.0648, l_shoulder_pitch: 0.9108, l_shoulder_roll: 0.1816, l_elbow: 1.2274, r_shoulder_pitch: 0.6315, r_shoulder_roll: -0.1237, r_elbow: 1.897, l_hip_yaw: 0.0434,
    l_hip_roll: -0.0596, l_hip_pitch: 1.0938, l_knee: 0.5373, l_ankle_pitch: 0.0277, l_ankle_roll: 0.0455, r_hip_yaw: 0.0815, r_hip_roll: -0.0019, r_hip_pitch: 1.0634, r_knee: 0.4045, r_ankle_pitch: -0.0759,
    r_ankle_roll: -0.0236}
- beat: 9.875
  pose: {head_pan: -0.0303, head_tilt: 0.0703, l_shoulder_pitch: 0.9188, l_shoulder_roll: 0.1829, l_elbow: 1.2263, r_shoulder_pitch: 0.6414, r_shoulder_roll: -0.1252, r_elbow: 1.8946, l_hip_yaw: 0.0455,
    l_hip_roll: -0.0591, l_hip_pitch: 1.1002, l_knee: 0.5401, l_ankle_pitch: 0.0275, l_ankle_roll: 0.0454, r_hip_yaw: 0.0838, r_hip_roll: -0.0016, r_hip_pitch: 1.0668, r_knee: 0.4006, r_ankle_pitch: -0.0798,
    r_ankle_roll: -0.0236}
- beat: 10
  pose: {head_pan: -0.0345, head_tilt: 0.0733, l_shoulder_pitch: 0.9233, l_shoulder_roll: 0.1836, l_elbow: 1.2252, r_shoulder_pitch: 0.6475, r_shoulder_roll: -0.1266, r_elbow: 1.8936, l_hip_yaw: 0.0467,
    l_hip_roll: -0.0587, l_hip_pitch: 1.1044, l_knee: 0.5417, l_ankle_pitch: 0.0272, l_ankle_roll: 0.0454, r_hip_yaw: 0.0851, r_hip_roll: -0.0013, r_hip_pitch: 1.0691, r_knee: 0.3981, r_ankle_pitch: -0.0822,
    r_ankle_roll: -0.0237}
- beat: 10.125
  pose: {head_pan: -0.0393, head_tilt: 0.0755, l_shoulder_pitch: 0.9274, l_shoulder_roll: 0.1838, l_elbow: 1.2232, r_shoulder_pitch: 0.6522, r_shoulder_roll: -0.1283, r_elbow: 1.8934, l_hip_yaw: 0.0475,
    l_hip_roll: -0.0579, l_hip_pitch: 1.1085, l_knee: 0.5431, l_ankle_pitch: 0.0268, l_ankle_roll: 0.0451, r_hip_yaw: 0.086, r_hip_roll: -0.0005, r_hip_pitch: 1.0713, r_knee: 0.3959, r_ankle_pitch: -0.0844,
    r_ankle_roll: -0.0239}
- beat: 10.25
  pose: {head_pan: -0.0477, head_tilt: 0.0777, l_shoulder_pitch: 0.9334, l_shoulder_roll: 0.1834, l_elbow: 1.2188, r_shoulder_pitch: 0.6575, r_shoulder_roll: -0.1316, r_elbow: 1.8941, l_hip_yaw: 0.048,
    l_hip_roll: -0.0557, l_hip_pitch: 1.1145, l_knee: 0.545, l_ankle_pitch: 0.026, l_ankle_roll: 0.0445, r_hip_yaw: 0.0868, r_hip_roll: 0.0015, r_hip_pitch: 1.0745, r_knee: 0.3926, r_ankle_pitch: -0.0874,
    r_ankle_roll: -0.0246}
- beat: 10.375
  pose: {head_pan: -0.0595, head_tilt: 0.078, l_shoulder_pitch: 0.9382, l_shoulder_roll: 0.1816, l_elbow: 1.2129, r_shoulder_pitch: 0.6603, r_shoulder_roll: -0.1375, r_elbow: 1.8965, l_hip_yaw: 0.0474,
    l_hip_roll: -0.0506, l_hip_pitch: 1.1214, l_knee: 0.5473, l_ankle_pitch: 0.0248, l_ankle_roll: 0.0428, r_hip_yaw: 0.0864, r_hip_roll: 0.0066, r_hip_pitch: 1.0773, r_knee: 0.3892, r_ankle_pitch: -0.09,
    r_ankle_roll: -0.0264}
- beat: 10.5
  pose: {head_pan: -0.0707, head_tilt: 0.0754, l_shoulder_pitch: 0.9332, l_shoulder_roll: 0.179, l_elbow: 1.2113, r_shoulder_pitch: 0.6611, r_shoulder_roll: -0.1474, r_elbow: 1.9003, l_hip_yaw: 0.0467,
    l_hip_roll: -0.0444, l_hip_pitch: 1.1233, l_knee: 0.5508, l_ankle_pitch: 0.0259, l_ankle_roll: 0.0407, r_hip_yaw: 0.0857, r_hip_roll: 0.0129, r_hip_pitch: 1.0753, r_knee: 0.3877, r_ankle_pitch: -0.0898,
    r_ankle_roll: -0.0285}
- beat: 10.625
  pose: {head_pan: -0.0787, head_tilt: 0.0689, l_shoulder_pitch: 0.9156, l_shoulder_roll: 0.1759, l_elbow: 1.2189, r_shoulder_pitch: 0.6595, r_shoulder_roll: -0.1583, r_elbow: 1.9073, l_hip_yaw: 0.0474,
    l_hip_roll: -0.0433, l_hip_pitch: 1.1159, l_knee: 0.5535, l_ankle_pitch: 0.03, l_ankle_roll: 0.0405, r_hip_yaw: 0.086, r_hip_roll: 0.0142, r_hip_pitch: 1.0678, r_knee: 0.3902, r_ankle_pitch: -0.0858,
    r_ankle_roll: -0.0287}
- beat: 10.75
  pose: {head_pan: -0.0846, head_tilt: 0.0631, l_shoulder_pitch: 0.9037, l_shoulder_roll: 0.1749, l_elbow: 1.2292, r_shoulder_pitch: 0.6558, r_shoulder_roll: -0.1584, r_elbow: 1.9116, l_hip_yaw: 0.0475,
    l_hip_roll: -0.0449, l_hip_pitch: 1.1107, l_knee: 0.553, l_ankle_pitch: 0.0316, l_ankle_roll: 0.0411, r_hip_yaw: 0.0859, r_hip_roll: 0.0126, r_hip_pitch: 1.0644, r_knee: 0.3925, r_ankle_pitch: -0.0833,
    r_ankle_roll: -0.0281}
- beat: 10.875
  pose: {head_pan: -0.088, head_tilt: 0.0595, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.1734, l_elbow: 1.2336, r_shoulder_pitch: 0.6517, r_shoulder_roll: -0.1549, r_elbow: 1.9129, l_hip_yaw: 0.0461, l_hip_roll: -0.0458,
    l_hip_pitch: 1.1087, l_knee: 0.5506, l_ankle_pitch: 0.0307, l_ankle_roll: 0.0414, r_hip_yaw: 0.0845, r_hip_roll: 0.0117, r_hip_pitch: 1.0643, r_knee: 0.3942, r_ankle_pitch: -0.082, r_ankle_roll: -0.0278}
- beat: 11
  pose: {head_pan: -0.0897, head_tilt: 0.0575, l_shoulder_pitch: 0.8994, l_shoulder_roll: 0.1714, l_elbow: 1.2347, r_shoulder_pitch: 0.6486, r_shoulder_roll: -0.1521, r_elbow: 1.9133, l_hip_yaw: 0.0442,
    l_hip_roll: -0.0459, l_hip_pitch: 1.1076, l_knee: 0.5481, l_ankle_pitch: 0.0293, l_ankle_roll: 0.0414, r_hip_yaw: 0.0827, r_hip_roll: 0.0117, r_hip_pitch: 1.0648, r_knee: 0.3956, r_ankle_pitch: -0.081,
    r_ankle_roll: -0.0279}
- beat: 11.125
  pose: {head_pan: -0.091, head_tilt: 0.0558, l_shoulder_pitch: 0.8993, l_shoulder_roll: 0.1687, l_elbow: 1.2352, r_shoulder_pitch: 0.6453, r_shoulder_roll: -0.1495, r_elbow: 1.9135, l_hip_yaw: 0.0418,
    l_hip_roll: -0.0457, l_hip_pitch: 1.1064, l_knee: 0.545, l_ankle_pitch: 0.0275, l_ankle_roll: 0.0412, r_hip_yaw: 0.0803, r_hip_roll: 0.0119, r_hip_pitch: 1.0654, r_knee: 0.3973, r_ankle_pitch: -0.0798,
    r_ankle_roll: -0.028}
- beat: 11.25
  pose: {head_pan: -0.0923, head_tilt: 0.0537, l_shoulder_pitch: 0.9004, l_shoulder_roll: 0.1624, l_elbow: 1.2351, r_shoulder_pitch: 0.6394, r_shoulder_roll: -0.1457, r_elbow: 1.9139, l_hip_yaw: 0.036,
    l_hip_roll: -0.0443, l_hip_pitch: 1.104, l_knee: 0.5382, l_ankle_pitch: 0.0234, l_ankle_roll: 0.0407, r_hip_yaw: 0.0745, r_hip_roll: 0.0134, r_hip_pitch: 1.0667, r_knee: 0.4012, r_ankle_pitch: -0.077,
    r_ankle_roll: -0.0286}
- beat: 11.375
  pose: {head_pan: -0.0907, head_tilt: 0.0537, l_shoulder_pitch: 0.9022, l_shoulder_roll: 0.1501, l_elbow: 1.2352, r_shoulder_pitch: 0.6313, r_shoulder_roll: -0.1426, r_elbow: 1.9149, l_hip_yaw: 0.0231,
    l_hip_roll: -0.0401, l_hip_pitch: 1.0985, l_knee: 0.5244, l_ankle_pitch: 0.0148, l_ankle_roll: 0.0391, r_hip_yaw: 0.0617, r_hip_roll: 0.0177, r_hip_pitch: 1.0687, r_knee: 0.4099, r_ankle_pitch: -0.0703,
    r_ankle_roll: -0.0304}
- beat: 11.5
  pose: {head_pan: -0.0836, head_tilt: 0.0552, l_shoulder_pitch: 0.8998, l_shoulder_roll: 0.1394, l_elbow: 1.2382, r_shoulder_pitch: 0.6292, r_shoulder_roll: -0.1418, r_elbow: 1.9147, l_hip_yaw: 0.0045,
    l_hip_roll: -0.0317, l_hip_pitch: 1.0881, l_knee: 0.5069, l_ankle_pitch: 0.0044, l_ankle_roll: 0.0359, r_hip_yaw: 0.043, r_hip_roll: 0.0264, r_hip_pitch: 1.0681, r_knee: 0.4238, r_ankle_pitch: -0.0588,
    r_ankle_roll: -0.0339}
- beat: 11.625
  pose: {head_pan: -0.0774, head_tilt: 0.0514, l_shoulder_pitch: 0.8894, l_shoulder_roll: 0.1415, l_elbow: 1.2407, r_shoulder_pitch: 0.6341, r_shoulder_roll: -0.1397, r_elbow: 1.9121, l_hip_yaw: -0.0088,
    l_hip_roll: -0.0178, l_hip_pitch: 1.0748, l_knee: 0.5019, l_ankle_pitch: 0.0028, l_ankle_roll: 0.0304, r_hip_yaw: 0.0291, r_hip_roll: 0.0407, r_hip_pitch: 1.0568, r_knee: 0.4341, r_ankle_pitch: -0.0465,
    r_ankle_roll: -0.0393}
- beat: 11.75
  pose: {head_pan: -0.0774, head_tilt: 0.0459, l_shoulder_pitch: 0.8793, l_shoulder_roll: 0.152, l_elbow: 1.243, r_shoulder_pitch: 0.6352, r_shoulder_roll: -0.1352, r_elbow: 1.911, l_hip_yaw: -0.0122, l_hip_roll: 0.0012,
    l_hip_pitch: 1.0673, l_knee: 0.5133, l_ankle_pitch: 0.0106, l_ankle_roll: 0.0231, r_hip_yaw: 0.025, r_hip_roll: 0.06, r_hip_pitch: 1.0389, r_knee: 0.4335, r_ankle_pitch: -0.0397, r_ankle_roll: -0.0465}
- beat: 11.875
  pose: {head_pan: -0.0793, head_tilt: 0.0429, l_shoulder_pitch: 0.875, l_shoulder_roll: 0.1613, l_elbow: 1.2441, r_shoulder_pitch: 0.6344, r_shoulder_roll: -0.1317, r_elbow: 1.9102, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0164, l_hip_pitch: 1.0659, l_knee: 0.5264, l_ankle_pitch: 0.0183, l_ankle_roll: 0.0173, r_hip_yaw: 0.0254, r_hip_roll: 0.0752, r_hip_pitch: 1.0261, r_knee: 0.429, r_ankle_pitch: -0.0376,
    r_ankle_roll: -0.052}
- beat: 12
  pose: {head_pan: -0.0804, head_tilt: 0.0417, l_shoulder_pitch: 0.8732, l_shoulder_roll: 0.1669, l_elbow: 1.2444, r_shoulder_pitch: 0.6337, r_shoulder_roll: -0.1302, r_elbow: 1.9096, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0254, l_hip_pitch: 1.0662, l_knee: 0.5355, l_ankle_pitch: 0.0235, l_ankle_roll: 0.0139, r_hip_yaw: 0.0268, r_hip_roll: 0.0843, r_hip_pitch: 1.0187, r_knee: 0.4254, r_ankle_pitch: -0.0371,
    r_ankle_roll: -0.0553}
- beat: 12.125
  pose: {head_pan: -0.0815, head_tilt: 0.0407, l_shoulder_pitch: 0.8717, l_shoulder_roll: 0.1723, l_elbow: 1.2446, r_shoulder_pitch: 0.6331, r_shoulder_roll: -0.1292, r_elbow: 1.9089, l_hip_yaw: -0.0077,
    l_hip_roll: 0.0343, l_hip_pitch: 1.0671, l_knee: 0.545, l_ankle_pitch: 0.0289, l_ankle_roll: 0.0106, r_hip_yaw: 0.0286, r_hip_roll: 0.0931, r_hip_pitch: 1.0117, r_knee: 0.4214, r_ankle_pitch: -0.0371,
    r_ankle_roll: -0.0585}
- beat: 12.25
  pose: {head_pan: -0.0828, head_tilt: 0.0404, l_shoulder_pitch: 0.8692, l_shoulder_roll: 0.179, l_elbow: 1.2449, r_shoulder_pitch: 0.6313, r_shoulder_roll: -0.1301, r_elbow: 1.9083, l_hip_yaw: -0.0029,
    l_hip_roll: 0.0471, l_hip_pitch: 1.0698, l_knee: 0.5612, l_ankle_pitch: 0.0379, l_ankle_roll: 0.0059, r_hip_yaw: 0.033, r_hip_roll: 0.1058, r_hip_pitch: 1.0018, r_knee: 0.4146, r_ankle_pitch: -0.0379,
    r_ankle_roll: -0.0629}
- beat: 12.375
  pose: {head_pan: -0.085, head_tilt: 0.0418, l_shoulder_pitch: 0.8648, l_shoulder_roll: 0.1829, l_elbow: 1.2461, r_shoulder_pitch: 0.6232, r_shoulder_roll: -0.1361, r_elbow: 1.9096, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0635, l_hip_pitch: 1.0764, l_knee: 0.5842, l_ankle_pitch: 0.0503, r_hip_yaw: 0.0408, r_hip_roll: 0.122, r_hip_pitch: 0.9908, r_knee: 0.4045, r_ankle_pitch: -0.0405, r_ankle_roll: -0.0684}
- beat: 12.5
  pose: {head_pan: -0.0873, head_tilt: 0.0434, l_shoulder_pitch: 0.8614, l_shoulder_roll: 0.1798, l_elbow: 1.2484, r_shoulder_pitch: 0.6057, r_shoulder_roll: -0.1442, r_elbow: 1.9081, l_hip_yaw: 0.0128,
    l_hip_roll: 0.0805, l_hip_pitch: 1.0889, l_knee: 0.6055, l_ankle_pitch: 0.06, l_ankle_roll: -0.006, r_hip_yaw: 0.0482, r_hip_roll: 0.1385, r_hip_pitch: 0.9859, r_knee: 0.3938, r_ankle_pitch: -0.0449,
    r_ankle_roll: -0.0738}
- beat: 12.625
  pose: {head_pan: -0.0869, head_tilt: 0.0447, l_shoulder_pitch: 0.8571, l_shoulder_roll: 0.1756, l_elbow: 1.2488, r_shoulder_pitch: 0.5958, r_shoulder_roll: -0.1453, r_elbow: 1.9029, l_hip_yaw: 0.0176,
    l_hip_roll: 0.0921, l_hip_pitch: 1.1023, l_knee: 0.6179, l_ankle_pitch: 0.0637, l_ankle_roll: -0.01, r_hip_yaw: 0.0531, r_hip_roll: 0.1496, r_hip_pitch: 0.988, r_knee: 0.3857, r_ankle_pitch: -0.0498,
    r_ankle_roll: -0.0775}
- beat: 12.75
  pose: {head_pan: -0.086, head_tilt: 0.0466, l_shoulder_pitch: 0.853, l_shoulder_roll: 0.172, l_elbow: 1.2468, r_shoulder_pitch: 0.5922, r_shoulder_roll: -0.1408, r_elbow: 1.9018, l_hip_yaw: 0.0187, l_hip_roll: 0.0983,
    l_hip_pitch: 1.1104, l_knee: 0.6222, l_ankle_pitch: 0.0639, l_ankle_roll: -0.0123, r_hip_yaw: 0.0544, r_hip_roll: 0.1554, r_hip_pitch: 0.9909, r_knee: 0.3818, r_ankle_pitch: -0.0525, r_ankle_roll: -0.0796}
- beat: 12.875
  pose: {head_pan: -0.0854, head_tilt: 0.0487, l_shoulder_pitch: 0.8502, l_shoulder_roll: 0.1702, l_elbow: 1.2467, r_shoulder_pitch: 0.5909, r_shoulder_roll: -0.1368, r_elbow: 1.9027, l_hip_yaw: 0.0185,
    l_hip_roll: 0.1013, l_hip_pitch: 1.1138, l_knee: 0.6233, l_ankle_pitch: 0.0634, l_ankle_roll: -0.0135, r_hip_yaw: 0.0542, r_hip_roll: 0.1583, r_hip_pitch: 0.9924, r_knee: 0.3804, r_ankle_pitch: -0.0535,
    r_ankle_roll: -0.0806}
- beat: 13
  pose: {head_pan: -0.085, head_tilt: 0.0503, l_shoulder_pitch: 0.8488, l_shoulder_roll: 0.1695, l_elbow: 1.247, r_shoulder_pitch: 0.5904, r_shoulder_roll: -0.1345, r_elbow: 1.9035, l_hip_yaw: 0.0181, l_hip_roll: 0.103,
    l_hip_pitch: 1.1154, l_knee: 0.6236, l_ankle_pitch: 0.063, l_ankle_roll: -0.0142, r_hip_yaw: 0.0539, r_hip_roll: 0.1599, r_hip_pitch: 0.9931, r_knee: 0.3798, r_ankle_pitch: -0.0538, r_ankle_roll: -0.0812}
- beat: 13.125
  pose: {head_pan: -0.0848, head_tilt: 0.0519, l_shoulder_pitch: 0.848, l_shoulder_roll: 0.169, l_elbow: 1.2475, r_shoulder_pitch: 0.5902, r_shoulder_roll: -0.1325, r_elbow: 1.9045, l_hip_yaw: 0.0176, l_hip_roll: 0.1046,
    l_hip_pitch: 1.1168, l_knee: 0.6236, l_ankle_pitch: 0.0625, l_ankle_roll: -0.0148, r_hip_yaw: 0.0534, r_hip_roll: 0.1614, r_hip_pitch: 0.9938, r_knee: 0.3793, r_ankle_pitch: -0.0541, r_ankle_roll: -0.0818}
- beat: 13.25
  pose: {head_pan: -0.0845, head_tilt: 0.0546, l_shoulder_pitch: 0.8487, l_shoulder_roll: 0.1689, l_elbow: 1.2478, r_shoulder_pitch: 0.59, r_shoulder_roll: -0.13, r_elbow: 1.9062, l_hip_yaw: 0.0162, l_hip_roll: 0.1071,
    l_hip_pitch: 1.1188, l_knee: 0.6229, l_ankle_pitch: 0.0612, l_ankle_roll: -0.0158, r_hip_yaw: 0.052, r_hip_roll: 0.1638, r_hip_pitch: 0.995, r_knee: 0.3788, r_ankle_pitch: -0.0543, r_ankle_roll: -0.0827}
- beat: 13.375
  pose: {head_pan: -0.0838, head_tilt: 0.0579, l_shoulder_pitch: 0.855, l_shoulder_roll: 0.1701, l_elbow: 1.2461, r_shoulder_pitch: 0.5894, r_shoulder_roll: -0.128, r_elbow: 1.9068, l_hip_yaw: 0.012, l_hip_roll: 0.1101,
    l_hip_pitch: 1.1204, l_knee: 0.6187, l_ankle_pitch: 0.0574, l_ankle_roll: -0.0171, r_hip_yaw: 0.0479, r_hip_roll: 0.1666, r_hip_pitch: 0.9974, r_knee: 0.3794, r_ankle_pitch: -0.0539, r_ankle_roll: -0.0839}
- beat: 13.5
  pose: {head_pan: -0.0826, head_tilt: 0.0596, l_shoulder_pitch: 0.8641, l_shoulder_roll: 0.1732, l_elbow: 1.245, r_shoulder_pitch: 0.5908, r_shoulder_roll: -0.1266, r_elbow: 1.9031, l_hip_yaw: 0.0053,
    l_hip_roll: 0.1094, l_hip_pitch: 1.1189, l_knee: 0.6087, l_ankle_pitch: 0.0509, l_ankle_roll: -0.017, r_hip_yaw: 0.0414, r_hip_roll: 0.1659, r_hip_pitch: 1.0009, r_knee: 0.3825, r_ankle_pitch: -0.0524,
    r_ankle_roll: -0.0839}
- beat: 13.625
  pose: {head_pan: -0.0829, head_tilt: 0.0594, l_shoulder_pitch: 0.8725, l_shoulder_roll: 0.1772, l_elbow: 1.2502, r_shoulder_pitch: 0.6031, r_shoulder_roll: -0.126, r_elbow: 1.9004, l_hip_yaw: 0.0021,
    l_hip_roll: 0.1031, l_hip_pitch: 1.1188, l_knee: 0.5985, l_ankle_pitch: 0.0443, l_ankle_roll: -0.0148, r_hip_yaw: 0.0385, r_hip_roll: 0.1598, r_hip_pitch: 1.0073, r_knee: 0.3847, r_ankle_pitch: -0.0533,
    r_ankle_roll: -0.082}
- beat: 13.75
  pose: {head_pan: -0.0845, head_tilt: 0.0578, l_shoulder_pitch: 0.8797, l_shoulder_roll: 0.1805, l_elbow: 1.2523, r_shoulder_pitch: 0.6147, r_shoulder_roll: -0.1237, r_elbow: 1.8977, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0994, l_hip_pitch: 1.1212, l_knee: 0.5958, l_ankle_pitch: 0.0419, l_ankle_roll: -0.0135, r_hip_yaw: 0.0397, r_hip_roll: 0.1561, r_hip_pitch: 1.0117, r_knee: 0.3841, r_ankle_pitch: -0.0557,
    r_ankle_roll: -0.0809}
- beat: 13.875
  pose: {head_pan: -0.0859, head_tilt: 0.0561, l_shoulder_pitch: 0.8833, l_shoulder_roll: 0.1824, l_elbow: 1.2524, r_shoulder_pitch: 0.6208, r_shoulder_roll: -0.1235, r_elbow: 1.897, l_hip_yaw: 0.0048,
    l_hip_roll: 0.098, l_hip_pitch: 1.1228, l_knee: 0.5967, l_ankle_pitch: 0.042, l_ankle_roll: -0.013, r_hip_yaw: 0.0415, r_hip_roll: 0.1547, r_hip_pitch: 1.013, r_knee: 0.3832, r_ankle_pitch: -0.0571,
    r_ankle_roll: -0.0804}
- beat: 14
  pose: {head_pan: -0.0867, head_tilt: 0.055, l_shoulder_pitch: 0.885, l_shoulder_roll: 0.1834, l_elbow: 1.2525, r_shoulder_pitch: 0.6246, r_shoulder_roll: -0.1245, r_elbow: 1.8972, l_hip_yaw: 0.006, l_hip_roll: 0.0971,
    l_hip_pitch: 1.1236, l_knee: 0.5975, l_ankle_pitch: 0.0424, l_ankle_roll: -0.0127, r_hip_yaw: 0.0427, r_hip_roll: 0.1538, r_hip_pitch: 1.0136, r_knee: 0.3826, r_ankle_pitch: -0.0579, r_ankle_roll: -0.0801}
- beat: 14.125
  pose: {head_pan: -0.0877, head_tilt: 0.0539, l_shoulder_pitch: 0.8863, l_shoulder_roll: 0.184, l_elbow: 1.2529, r_shoulder_pitch: 0.6289, r_shoulder_roll: -0.1273, r_elbow: 1.8983, l_hip_yaw: 0.0071,
    l_hip_roll: 0.096, l_hip_pitch: 1.124, l_knee: 0.598, l_ankle_pitch: 0.0427, l_ankle_roll: -0.0122, r_hip_yaw: 0.0438, r_hip_roll: 0.1527, r_hip_pitch: 1.014, r_knee: 0.3823, r_ankle_pitch: -0.0585,
    r_ankle_roll: -0.0797}
- beat: 14.25
  pose: {head_pan: -0.0892, head_tilt: 0.0518, l_shoulder_pitch: 0.8889, l_shoulder_roll: 0.1842, l_elbow: 1.2536, r_shoulder_pitch: 0.6364, r_shoulder_roll: -0.134, r_elbow: 1.9011, l_hip_yaw: 0.008, l_hip_roll: 0.0936,
    l_hip_pitch: 1.1237, l_knee: 0.5978, l_ankle_pitch: 0.0427, l_ankle_roll: -0.0112, r_hip_yaw: 0.0447, r_hip_roll: 0.1505, r_hip_pitch: 1.0145, r_knee: 0.3825, r_ankle_pitch: -0.059, r_ankle_roll: -0.0788}
- beat: 14.375
  pose: {head_pan: -0.0907, head_tilt: 0.0492, l_shoulder_pitch: 0.8967, l_shoulder_roll: 0.1849, l_elbow: 1.2571, r_shoulder_pitch: 0.6478, r_shoulder_roll: -0.1471, r_elbow: 1.9082, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0895, l_hip_pitch: 1.1205, l_knee: 0.5929, l_ankle_pitch: 0.0403, l_ankle_roll: -0.0096, r_hip_yaw: 0.0427, r_hip_roll: 0.1465, r_hip_pitch: 1.0154, r_knee: 0.3851, r_ankle_pitch: -0.0581,
    r_ankle_roll: -0.0773}
- beat: 14.5
  pose: {head_pan: -0.0897, head_tilt: 0.05, l_shoulder_pitch: 0.9149, l_shoulder_roll: 0.1926, l_elbow: 1.2752, r_shoulder_pitch: 0.6619, r_shoulder_roll: -0.1583, r_elbow: 1.9217, l_hip_yaw: -0.001, l_hip_roll: 0.0863,
    l_hip_pitch: 1.1169, l_knee: 0.581, l_ankle_pitch: 0.0331, l_ankle_roll: -0.0086, r_hip_yaw: 0.0359, r_hip_roll: 0.1434, r_hip_pitch: 1.0192, r_knee: 0.3899, r_ankle_pitch: -0.056, r_ankle_roll: -0.0764}
- beat: 14.625
  pose: {head_pan: -0.0845, head_tilt: 0.0553, l_shoulder_pitch: 0.9383, l_shoulder_roll: 0.2066, l_elbow: 1.3082, r_shoulder_pitch: 0.6806, r_shoulder_roll: -0.1605, r_elbow: 1.9341, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0848, l_hip_pitch: 1.1168, l_knee: 0.5652, l_ankle_pitch: 0.022, l_ankle_roll: -0.0085, r_hip_yaw: 0.0269, r_hip_roll: 0.1418, r_hip_pitch: 1.0275, r_knee: 0.3948, r_ankle_pitch: -0.0549,
    r_ankle_roll: -0.0764}
- beat: 14.75
  pose: {head_pan: -0.0747, head_tilt: 0.0619, l_shoulder_pitch: 0.9536, l_shoulder_roll: 0.2162, l_elbow: 1.3357, r_shoulder_pitch: 0.6992, r_shoulder_roll: -0.1581, r_elbow: 1.9386, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0828, l_hip_pitch: 1.1163, l_knee: 0.5514, l_ankle_pitch: 0.0125, l_ankle_roll: -0.0082, r_hip_yaw: 0.0193, r_hip_roll: 0.1397, r_hip_pitch: 1.0348, r_knee: 0.3997, r_ankle_pitch: -0.0536,
    r_ankle_roll: -0.0762}
- beat: 14.875
  pose: {head_pan: -0.0606, head_tilt: 0.0677, l_shoulder_pitch: 0.9566, l_shoulder_roll: 0.2186, l_elbow: 1.3501, r_shoulder_pitch: 0.71, r_shoulder_roll: -0.1551, r_elbow: 1.9382, l_hip_yaw: -0.023, l_hip_roll: 0.0799,
    l_hip_pitch: 1.1135, l_knee: 0.5424, l_ankle_pitch: 0.0073, l_ankle_roll: -0.0073, r_hip_yaw: 0.0145, r_hip_roll: 0.1368, r_hip_pitch: 1.0382, r_knee: 0.4041, r_ankle_pitch: -0.0516, r_ankle_roll: -0.0753}
- beat: 15
  pose: {head_pan: -0.0476, head_tilt: 0.0713, l_shoulder_pitch: 0.9539, l_shoulder_roll: 0.2183, l_elbow: 1.3569, r_shoulder_pitch: 0.7148, r_shoulder_roll: -0.1527, r_elbow: 1.9367, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0771, l_hip_pitch: 1.1106, l_knee: 0.5373, l_ankle_pitch: 0.0048, l_ankle_roll: -0.0063, r_hip_yaw: 0.0119, r_hip_roll: 0.1341, r_hip_pitch: 1.0393, r_knee: 0.4073, r_ankle_pitch: -0.05,
    r_ankle_roll: -0.0745}
- beat: 15.125
  pose: {head_pan: -0.0319, head_tilt: 0.0742, l_shoulder_pitch: 0.9477, l_shoulder_roll: 0.2173, l_elbow: 1.3628, r_shoulder_pitch: 0.7179, r_shoulder_roll: -0.15, r_elbow: 1.9344, l_hip_yaw: -0.0279,
    l_hip_roll: 0.0739, l_hip_pitch: 1.1071, l_knee: 0.5327, l_ankle_pitch: 0.003, l_ankle_roll: -0.0052, r_hip_yaw: 0.0097, r_hip_roll: 0.131, r_hip_pitch: 1.0399, r_knee: 0.4105, r_ankle_pitch: -0.0481,
    r_ankle_roll: -0.0734}
- beat: 15.25
  pose: {head_pan: -0.0018, head_tilt: 0.0759, l_shoulder_pitch: 0.9292, l_shoulder_roll: 0.2149, l_elbow: 1.3711, r_shoulder_pitch: 0.7192, r_shoulder_roll: -0.1446, r_elbow: 1.9293, l_hip_yaw: -0.0303,
    l_hip_roll: 0.0682, l_hip_pitch: 1.1005, l_knee: 0.5269, l_ankle_pitch: 0.0017, l_ankle_roll: -0.0032, r_hip_yaw: 0.0072, r_hip_roll: 0.1255, r_hip_pitch: 1.0393, r_knee: 0.4156, r_ankle_pitch: -0.0448,
    r_ankle_roll: -0.0715}
- beat: 15.375
  pose: {head_pan: 0.0402, head_tilt: 0.0676, l_shoulder_pitch: 0.8827, l_shoulder_roll: 0.2131, l_elbow: 1.3816, r_shoulder_pitch: 0.7117, r_shoulder_roll: -0.1351, r_elbow: 1.9212, l_hip_yaw: -0.0287,
    l_hip_roll: 0.0625, l_hip_pitch: 1.0922, l_knee: 0.5277, l_ankle_pitch: 0.0058, l_ankle_roll: -0.0011, r_hip_yaw: 0.0085, r_hip_roll: 0.1201, r_hip_pitch: 1.0336, r_knee: 0.4185, r_ankle_pitch: -0.0413,
    r_ankle_roll: -0.0696}
- beat: 15.5
  pose: {head_pan: 0.0662, head_tilt: 0.0516, l_shoulder_pitch: 0.812, l_shoulder_roll: 0.2151, l_elbow: 1.3893, r_shoulder_pitch: 0.6937, r_shoulder_roll: -0.1255, r_elbow: 1.9166, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0684, l_hip_pitch: 1.0918, l_knee: 0.5467, l_ankle_pitch: 0.0197, l_ankle_roll: -0.0031, r_hip_yaw: 0.0179, r_hip_roll: 0.126, r_hip_pitch: 1.0211, r_knee: 0.4109, r_ankle_pitch: -0.0418,
    r_ankle_roll: -0.0714}
- beat: 15.625
  pose: {head_pan: 0.0739, head_tilt: 0.0438, l_shoulder_pitch: 0.7474, l_shoulder_roll: 0.2146, l_elbow: 1.3931, r_shoulder_pitch: 0.6734, r_shoulder_roll: -0.1178, r_elbow: 1.9171, l_hip_yaw: -0.0077,
    l_hip_roll: 0.0927, l_hip_pitch: 1.1071, l_knee: 0.5771, l_ankle_pitch: 0.0352, l_ankle_roll: -0.012, r_hip_yaw: 0.0288, r_hip_roll: 0.1496, r_hip_pitch: 1.0111, r_knee: 0.3946, r_ankle_pitch: -0.0469,
    r_ankle_roll: -0.0794}
- beat: 15.75
  pose: {head_pan: 0.0772, head_tilt: 0.0383, l_shoulder_pitch: 0.7282, l_shoulder_roll: 0.2066, l_elbow: 1.3912, r_shoulder_pitch: 0.664, r_shoulder_roll: -0.1093, r_elbow: 1.9157, l_hip_yaw: -0.0046,
    l_hip_roll: 0.1235, l_hip_pitch: 1.1336, l_knee: 0.5963, l_ankle_pitch: 0.0384, l_ankle_roll: -0.0235, r_hip_yaw: 0.032, r_hip_roll: 0.1789, r_hip_pitch: 1.0148, r_knee: 0.3794, r_ankle_pitch: -0.0543,
    r_ankle_roll: -0.0897}
- beat: 15.875
  pose: {head_pan: 0.08, head_tilt: 0.0341, l_shoulder_pitch: 0.7343, l_shoulder_roll: 0.1971, l_elbow: 1.3852, r_shoulder_pitch: 0.6625, r_shoulder_roll: -0.1063, r_elbow: 1.9139, l_hip_yaw: -0.0069, l_hip_roll: 0.1409,
    l_hip_pitch: 1.1512, l_knee: 0.5996, l_ankle_pitch: 0.034, l_ankle_roll: -0.0301, r_hip_yaw: 0.03, r_hip_roll: 0.1953, r_hip_pitch: 1.0231, r_knee: 0.3722, r_ankle_pitch: -0.0591, r_ankle_roll: -0.0955}
- beat: 16
  pose: {head_pan: 0.0817, head_tilt: 0.032, l_shoulder_pitch: 0.7413, l_shoulder_roll: 0.1913, l_elbow: 1.3808, r_shoulder_pitch: 0.6628, r_shoulder_roll: -0.1061, r_elbow: 1.9129, l_hip_yaw: -0.0091,
    l_hip_roll: 0.1479, l_hip_pitch: 1.1593, l_knee: 0.5984, l_ankle_pitch: 0.0302, l_ankle_roll: -0.0327, r_hip_yaw: 0.028, r_hip_roll: 0.2019, r_hip_pitch: 1.0284, r_knee: 0.3697, r_ankle_pitch: -0.0612,
    r_ankle_roll: -0.0979}
