# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_049_052
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 49-52, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.1099, head_tilt: -0.0536, l_shoulder_pitch: 0.5709, l_shoulder_roll: 0.1274, l_elbow: 1.1144, r_shoulder_pitch: 0.8291, r_shoulder_roll: -0.4101, r_elbow: 1.8683, l_hip_yaw: 0.0905,
    l_hip_roll: 0.107, l_hip_pitch: 0.8378, l_knee: 0.9939, l_ankle_pitch: 0.5197, l_ankle_roll: -0.0005, r_hip_yaw: 0.1248, r_hip_roll: 0.1954, r_hip_pitch: 0.8917, r_knee: 0.3578, r_ankle_pitch: -0.1651,
    r_ankle_roll: -0.0952}
- beat: 0.125
  pose: {head_pan: -0.11, head_tilt: -0.0547, l_shoulder_pitch: 0.5715, l_shoulder_roll: 0.1232, l_elbow: 1.1143, r_shoulder_pitch: 0.8266, r_shoulder_roll: -0.4129, r_elbow: 1.8694, l_hip_yaw: 0.0879,
    l_hip_roll: 0.1093, l_hip_pitch: 0.838, l_knee: 0.9939, l_ankle_pitch: 0.5193, l_ankle_roll: -0.0013, r_hip_yaw: 0.1222, r_hip_roll: 0.1976, r_hip_pitch: 0.8909, r_knee: 0.358, r_ankle_pitch: -0.1643,
    r_ankle_roll: -0.0959}
- beat: 0.25
  pose: {head_pan: -0.1099, head_tilt: -0.0566, l_shoulder_pitch: 0.5701, l_shoulder_roll: 0.1135, l_elbow: 1.1155, r_shoulder_pitch: 0.8246, r_shoulder_roll: -0.4205, r_elbow: 1.8715, l_hip_yaw: 0.0829,
    l_hip_roll: 0.1109, l_hip_pitch: 0.834, l_knee: 0.9909, l_ankle_pitch: 0.518, l_ankle_roll: -0.0016, r_hip_yaw: 0.1169, r_hip_roll: 0.1993, r_hip_pitch: 0.8875, r_knee: 0.3595, r_ankle_pitch: -0.1615,
    r_ankle_roll: -0.0962}
- beat: 0.375
  pose: {head_pan: -0.1096, head_tilt: -0.0585, l_shoulder_pitch: 0.5621, l_shoulder_roll: 0.0949, l_elbow: 1.1215, r_shoulder_pitch: 0.8273, r_shoulder_roll: -0.4344, r_elbow: 1.873, l_hip_yaw: 0.0753,
    l_hip_roll: 0.1081, l_hip_pitch: 0.8214, l_knee: 0.9811, l_ankle_pitch: 0.5151, l_ankle_roll: -0.0001, r_hip_yaw: 0.1089, r_hip_roll: 0.197, r_hip_pitch: 0.88, r_knee: 0.3639, r_ankle_pitch: -0.1556,
    r_ankle_roll: -0.095}
- beat: 0.5
  pose: {head_pan: -0.1102, head_tilt: -0.0604, l_shoulder_pitch: 0.5474, l_shoulder_roll: 0.0762, l_elbow: 1.1289, r_shoulder_pitch: 0.828, r_shoulder_roll: -0.4461, r_elbow: 1.8716, l_hip_yaw: 0.069,
    l_hip_roll: 0.1026, l_hip_pitch: 0.8072, l_knee: 0.9698, l_ankle_pitch: 0.5121, l_ankle_roll: 0.0024, r_hip_yaw: 0.1022, r_hip_roll: 0.192, r_hip_pitch: 0.8726, r_knee: 0.3687, r_ankle_pitch: -0.1496,
    r_ankle_roll: -0.0928}
- beat: 0.625
  pose: {head_pan: -0.1124, head_tilt: -0.0632, l_shoulder_pitch: 0.5361, l_shoulder_roll: 0.0657, l_elbow: 1.1276, r_shoulder_pitch: 0.8208, r_shoulder_roll: -0.4542, r_elbow: 1.8716, l_hip_yaw: 0.0635,
    l_hip_roll: 0.1013, l_hip_pitch: 0.8005, l_knee: 0.9637, l_ankle_pitch: 0.5099, l_ankle_roll: 0.0032, r_hip_yaw: 0.0965, r_hip_roll: 0.1908, r_hip_pitch: 0.8686, r_knee: 0.3712, r_ankle_pitch: -0.146,
    r_ankle_roll: -0.0922}
- beat: 0.75
  pose: {head_pan: -0.1149, head_tilt: -0.0669, l_shoulder_pitch: 0.5296, l_shoulder_roll: 0.0623, l_elbow: 1.1208, r_shoulder_pitch: 0.8249, r_shoulder_roll: -0.46, r_elbow: 1.8711, l_hip_yaw: 0.059, l_hip_roll: 0.1017,
    l_hip_pitch: 0.7954, l_knee: 0.9599, l_ankle_pitch: 0.5086, l_ankle_roll: 0.0031, r_hip_yaw: 0.0917, r_hip_roll: 0.1914, r_hip_pitch: 0.865, r_knee: 0.3731, r_ankle_pitch: -0.1429, r_ankle_roll: -0.0923}
- beat: 0.875
  pose: {head_pan: -0.1167, head_tilt: -0.0707, l_shoulder_pitch: 0.5266, l_shoulder_roll: 0.0629, l_elbow: 1.1138, r_shoulder_pitch: 0.8382, r_shoulder_roll: -0.4609, r_elbow: 1.8683, l_hip_yaw: 0.0565,
    l_hip_roll: 0.1014, l_hip_pitch: 0.7896, l_knee: 0.9566, l_ankle_pitch: 0.5081, l_ankle_roll: 0.0032, r_hip_yaw: 0.089, r_hip_roll: 0.1912, r_hip_pitch: 0.8611, r_knee: 0.3751, r_ankle_pitch: -0.1403,
    r_ankle_roll: -0.0922}
- beat: 1
  pose: {head_pan: -0.1181, head_tilt: -0.0736, l_shoulder_pitch: 0.5255, l_shoulder_roll: 0.0649, l_elbow: 1.1091, r_shoulder_pitch: 0.8513, r_shoulder_roll: -0.459, r_elbow: 1.8653, l_hip_yaw: 0.0554,
    l_hip_roll: 0.1008, l_hip_pitch: 0.7848, l_knee: 0.9544, l_ankle_pitch: 0.5079, l_ankle_roll: 0.0033, r_hip_yaw: 0.0876, r_hip_roll: 0.1907, r_hip_pitch: 0.8581, r_knee: 0.3767, r_ankle_pitch: -0.1383,
    r_ankle_roll: -0.0921}
- beat: 1.125
  pose: {head_pan: -0.1196, head_tilt: -0.0768, l_shoulder_pitch: 0.525, l_shoulder_roll: 0.0679, l_elbow: 1.1043, r_shoulder_pitch: 0.8673, r_shoulder_roll: -0.4555, r_elbow: 1.8617, l_hip_yaw: 0.0546,
    l_hip_roll: 0.1, l_hip_pitch: 0.7794, l_knee: 0.9519, l_ankle_pitch: 0.5079, l_ankle_roll: 0.0035, r_hip_yaw: 0.0866, r_hip_roll: 0.19, r_hip_pitch: 0.8548, r_knee: 0.3785, r_ankle_pitch: -0.1363, r_ankle_roll: -0.0919}
- beat: 1.25
  pose: {head_pan: -0.1224, head_tilt: -0.0824, l_shoulder_pitch: 0.527, l_shoulder_roll: 0.0765, l_elbow: 1.0979, r_shoulder_pitch: 0.9023, r_shoulder_roll: -0.4434, r_elbow: 1.8543, l_hip_yaw: 0.0542,
    l_hip_roll: 0.0976, l_hip_pitch: 0.7692, l_knee: 0.9474, l_ankle_pitch: 0.508, l_ankle_roll: 0.0041, r_hip_yaw: 0.0857, r_hip_roll: 0.1879, r_hip_pitch: 0.8489, r_knee: 0.3818, r_ankle_pitch: -0.1328,
    r_ankle_roll: -0.0914}
- beat: 1.375
  pose: {head_pan: -0.1257, head_tilt: -0.0892, l_shoulder_pitch: 0.5377, l_shoulder_roll: 0.0948, l_elbow: 1.0984, r_shoulder_pitch: 0.9669, r_shoulder_roll: -0.4132, r_elbow: 1.8434, l_hip_yaw: 0.0554,
    l_hip_roll: 0.0905, l_hip_pitch: 0.7542, l_knee: 0.9393, l_ankle_pitch: 0.5072, l_ankle_roll: 0.0059, r_hip_yaw: 0.0862, r_hip_roll: 0.1812, r_hip_pitch: 0.8419, r_knee: 0.3867, r_ankle_pitch: -0.1289,
    r_ankle_roll: -0.0898}
- beat: 1.5
  pose: {head_pan: -0.1257, head_tilt: -0.0923, l_shoulder_pitch: 0.5618, l_shoulder_roll: 0.1269, l_elbow: 1.1257, r_shoulder_pitch: 1.0574, r_shoulder_roll: -0.363, r_elbow: 1.8364, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0741, l_hip_pitch: 0.7436, l_knee: 0.9287, l_ankle_pitch: 0.5038, l_ankle_roll: 0.0106, r_hip_yaw: 0.0921, r_hip_roll: 0.1653, r_hip_pitch: 0.842, r_knee: 0.3901, r_ankle_pitch: -0.1295,
    r_ankle_roll: -0.0855}
- beat: 1.625
  pose: {head_pan: -0.1197, head_tilt: -0.0964, l_shoulder_pitch: 0.5994, l_shoulder_roll: 0.1826, l_elbow: 1.1618, r_shoulder_pitch: 1.1693, r_shoulder_roll: -0.3059, r_elbow: 1.8369, l_hip_yaw: 0.0744,
    l_hip_roll: 0.052, l_hip_pitch: 0.7356, l_knee: 0.918, l_ankle_pitch: 0.5002, l_ankle_roll: 0.0169, r_hip_yaw: 0.1048, r_hip_roll: 0.1437, r_hip_pitch: 0.8468, r_knee: 0.3925, r_ankle_pitch: -0.1335,
    r_ankle_roll: -0.0797}
- beat: 1.75
  pose: {head_pan: -0.1115, head_tilt: -0.1085, l_shoulder_pitch: 0.6476, l_shoulder_roll: 0.2453, l_elbow: 1.1862, r_shoulder_pitch: 1.2819, r_shoulder_roll: -0.2672, r_elbow: 1.8539, l_hip_yaw: 0.0858,
    l_hip_roll: 0.0314, l_hip_pitch: 0.7224, l_knee: 0.9055, l_ankle_pitch: 0.4972, l_ankle_roll: 0.0226, r_hip_yaw: 0.1159, r_hip_roll: 0.1233, r_hip_pitch: 0.8478, r_knee: 0.3968, r_ankle_pitch: -0.1345,
    r_ankle_roll: -0.074}
- beat: 1.875
  pose: {head_pan: -0.1052, head_tilt: -0.1205, l_shoulder_pitch: 0.6899, l_shoulder_roll: 0.2913, l_elbow: 1.2042, r_shoulder_pitch: 1.3641, r_shoulder_roll: -0.2498, r_elbow: 1.8752, l_hip_yaw: 0.0919,
    l_hip_roll: 0.0171, l_hip_pitch: 0.7104, l_knee: 0.8944, l_ankle_pitch: 0.4945, l_ankle_roll: 0.0267, r_hip_yaw: 0.1216, r_hip_roll: 0.1091, r_hip_pitch: 0.8469, r_knee: 0.4011, r_ankle_pitch: -0.1335,
    r_ankle_roll: -0.07}
- beat: 2
  pose: {head_pan: -0.1015, head_tilt: -0.128, l_shoulder_pitch: 0.7191, l_shoulder_roll: 0.3196, l_elbow: 1.217, r_shoulder_pitch: 1.4143, r_shoulder_roll: -0.2417, r_elbow: 1.8885, l_hip_yaw: 0.095, l_hip_roll: 0.0082,
    l_hip_pitch: 0.7025, l_knee: 0.887, l_ankle_pitch: 0.4924, l_ankle_roll: 0.0292, r_hip_yaw: 0.1244, r_hip_roll: 0.1004, r_hip_pitch: 0.8461, r_knee: 0.4041, r_ankle_pitch: -0.1324, r_ankle_roll: -0.0675}
- beat: 2.125
  pose: {head_pan: -0.0978, head_tilt: -0.1354, l_shoulder_pitch: 0.7516, l_shoulder_roll: 0.3484, l_elbow: 1.2317, r_shoulder_pitch: 1.4639, r_shoulder_roll: -0.2351, r_elbow: 1.9005, l_hip_yaw: 0.0975,
    l_hip_roll: -0.0007, l_hip_pitch: 0.6943, l_knee: 0.8789, l_ankle_pitch: 0.4901, l_ankle_roll: 0.0319, r_hip_yaw: 0.1267, r_hip_roll: 0.0915, r_hip_pitch: 0.8451, r_knee: 0.4073, r_ankle_pitch: -0.131,
    r_ankle_roll: -0.0648}
- beat: 2.25
  pose: {head_pan: -0.0923, head_tilt: -0.1464, l_shoulder_pitch: 0.8111, l_shoulder_roll: 0.3963, l_elbow: 1.2598, r_shoulder_pitch: 1.5392, r_shoulder_roll: -0.2264, r_elbow: 1.9134, l_hip_yaw: 0.1005,
    l_hip_roll: -0.016, l_hip_pitch: 0.6796, l_knee: 0.8641, l_ankle_pitch: 0.4855, l_ankle_roll: 0.0364, r_hip_yaw: 0.1292, r_hip_roll: 0.0763, r_hip_pitch: 0.8433, r_knee: 0.4134, r_ankle_pitch: -0.128,
    r_ankle_roll: -0.0603}
- beat: 2.375
  pose: {head_pan: -0.0853, head_tilt: -0.1598, l_shoulder_pitch: 0.9035, l_shoulder_roll: 0.4639, l_elbow: 1.3132, r_shoulder_pitch: 1.6281, r_shoulder_roll: -0.2165, r_elbow: 1.919, l_hip_yaw: 0.1025,
    l_hip_roll: -0.0389, l_hip_pitch: 0.6538, l_knee: 0.8384, l_ankle_pitch: 0.4775, l_ankle_roll: 0.0434, r_hip_yaw: 0.1304, r_hip_roll: 0.0535, r_hip_pitch: 0.8388, r_knee: 0.425, r_ankle_pitch: -0.1206,
    r_ankle_roll: -0.0531}
- beat: 2.5
  pose: {head_pan: -0.0787, head_tilt: -0.1735, l_shoulder_pitch: 0.9818, l_shoulder_roll: 0.521, l_elbow: 1.4053, r_shoulder_pitch: 1.6982, r_shoulder_roll: -0.2112, r_elbow: 1.9167, l_hip_yaw: 0.1008,
    l_hip_roll: -0.0619, l_hip_pitch: 0.6181, l_knee: 0.8062, l_ankle_pitch: 0.4685, l_ankle_roll: 0.0507, r_hip_yaw: 0.1275, r_hip_roll: 0.0306, r_hip_pitch: 0.8292, r_knee: 0.4423, r_ankle_pitch: -0.1069,
    r_ankle_roll: -0.0456}
- beat: 2.625
  pose: {head_pan: -0.0746, head_tilt: -0.1828, l_shoulder_pitch: 0.9995, l_shoulder_roll: 0.5374, l_elbow: 1.5068, r_shoulder_pitch: 1.7326, r_shoulder_roll: -0.2156, r_elbow: 1.9151, l_hip_yaw: 0.0949,
    l_hip_roll: -0.073, l_hip_pitch: 0.5849, l_knee: 0.7816, l_ankle_pitch: 0.4634, l_ankle_roll: 0.0546, r_hip_yaw: 0.1203, r_hip_roll: 0.0198, r_hip_pitch: 0.8156, r_knee: 0.459, r_ankle_pitch: -0.0906,
    r_ankle_roll: -0.0416}
- beat: 2.75
  pose: {head_pan: -0.0724, head_tilt: -0.1868, l_shoulder_pitch: 1.0003, l_shoulder_roll: 0.5341, l_elbow: 1.5525, r_shoulder_pitch: 1.7443, r_shoulder_roll: -0.2232, r_elbow: 1.9153, l_hip_yaw: 0.088,
    l_hip_roll: -0.0714, l_hip_pitch: 0.5668, l_knee: 0.7724, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0541, r_hip_yaw: 0.1125, r_hip_roll: 0.0218, r_hip_pitch: 0.8041, r_knee: 0.4679, r_ankle_pitch: -0.0797,
    r_ankle_roll: -0.0423}
- beat: 2.875
  pose: {head_pan: -0.0716, head_tilt: -0.1877, l_shoulder_pitch: 1.007, l_shoulder_roll: 0.5302, l_elbow: 1.5566, r_shoulder_pitch: 1.7467, r_shoulder_roll: -0.2275, r_elbow: 1.9152, l_hip_yaw: 0.0828,
    l_hip_roll: -0.0663, l_hip_pitch: 0.5619, l_knee: 0.772, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0524, r_hip_yaw: 0.107, r_hip_roll: 0.0272, r_hip_pitch: 0.7984, r_knee: 0.4702, r_ankle_pitch: -0.0755,
    r_ankle_roll: -0.0442}
- beat: 3
  pose: {head_pan: -0.0713, head_tilt: -0.1879, l_shoulder_pitch: 1.0133, l_shoulder_roll: 0.5279, l_elbow: 1.5533, r_shoulder_pitch: 1.7471, r_shoulder_roll: -0.2292, r_elbow: 1.915, l_hip_yaw: 0.0797,
    l_hip_roll: -0.0626, l_hip_pitch: 0.561, l_knee: 0.773, l_ankle_pitch: 0.4638, l_ankle_roll: 0.0511, r_hip_yaw: 0.1038, r_hip_roll: 0.031, r_hip_pitch: 0.7959, r_knee: 0.4705, r_ankle_pitch: -0.074,
    r_ankle_roll: -0.0456}
- beat: 3.125
  pose: {head_pan: -0.0713, head_tilt: -0.1876, l_shoulder_pitch: 1.0212, l_shoulder_roll: 0.5248, l_elbow: 1.5452, r_shoulder_pitch: 1.7467, r_shoulder_roll: -0.23, r_elbow: 1.9151, l_hip_yaw: 0.0766,
    l_hip_roll: -0.0587, l_hip_pitch: 0.5622, l_knee: 0.775, l_ankle_pitch: 0.4642, l_ankle_roll: 0.0497, r_hip_yaw: 0.1006, r_hip_roll: 0.0351, r_hip_pitch: 0.7944, r_knee: 0.4699, r_ankle_pitch: -0.0734,
    r_ankle_roll: -0.0472}
- beat: 3.25
  pose: {head_pan: -0.0716, head_tilt: -0.1869, l_shoulder_pitch: 1.035, l_shoulder_roll: 0.5177, l_elbow: 1.5289, r_shoulder_pitch: 1.7463, r_shoulder_roll: -0.2309, r_elbow: 1.9159, l_hip_yaw: 0.0712,
    l_hip_roll: -0.0526, l_hip_pitch: 0.5651, l_knee: 0.7784, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0475, r_hip_yaw: 0.0953, r_hip_roll: 0.0413, r_hip_pitch: 0.7927, r_knee: 0.4686, r_ankle_pitch: -0.073,
    r_ankle_roll: -0.0495}
- beat: 3.375
  pose: {head_pan: -0.0731, head_tilt: -0.1858, l_shoulder_pitch: 1.0541, l_shoulder_roll: 0.5009, l_elbow: 1.5019, r_shoulder_pitch: 1.7483, r_shoulder_roll: -0.2336, r_elbow: 1.9195, l_hip_yaw: 0.0616,
    l_hip_roll: -0.0459, l_hip_pitch: 0.5678, l_knee: 0.7805, l_ankle_pitch: 0.4635, l_ankle_roll: 0.0452, r_hip_yaw: 0.0858, r_hip_roll: 0.0484, r_hip_pitch: 0.7904, r_knee: 0.4682, r_ankle_pitch: -0.0714,
    r_ankle_roll: -0.0521}
- beat: 3.5
  pose: {head_pan: -0.0751, head_tilt: -0.1852, l_shoulder_pitch: 1.0682, l_shoulder_roll: 0.4839, l_elbow: 1.4827, r_shoulder_pitch: 1.7538, r_shoulder_roll: -0.236, r_elbow: 1.9231, l_hip_yaw: 0.0508,
    l_hip_roll: -0.0439, l_hip_pitch: 0.5646, l_knee: 0.7763, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0446, r_hip_yaw: 0.0748, r_hip_roll: 0.0506, r_hip_pitch: 0.7871, r_knee: 0.4717, r_ankle_pitch: -0.0668,
    r_ankle_roll: -0.0529}
- beat: 3.625
  pose: {head_pan: -0.0752, head_tilt: -0.1853, l_shoulder_pitch: 1.0688, l_shoulder_roll: 0.4805, l_elbow: 1.4806, r_shoulder_pitch: 1.7551, r_shoulder_roll: -0.2363, r_elbow: 1.9252, l_hip_yaw: 0.0459,
    l_hip_roll: -0.0489, l_hip_pitch: 0.5533, l_knee: 0.7666, l_ankle_pitch: 0.4571, l_ankle_roll: 0.0463, r_hip_yaw: 0.0695, r_hip_roll: 0.0458, r_hip_pitch: 0.783, r_knee: 0.4789, r_ankle_pitch: -0.0602,
    r_ankle_roll: -0.0512}
- beat: 3.75
  pose: {head_pan: -0.0744, head_tilt: -0.185, l_shoulder_pitch: 1.0628, l_shoulder_roll: 0.4809, l_elbow: 1.4813, r_shoulder_pitch: 1.7555, r_shoulder_roll: -0.2429, r_elbow: 1.9308, l_hip_yaw: 0.0438,
    l_hip_roll: -0.0565, l_hip_pitch: 0.5396, l_knee: 0.7553, l_ankle_pitch: 0.4542, l_ankle_roll: 0.049, r_hip_yaw: 0.0668, r_hip_roll: 0.0382, r_hip_pitch: 0.779, r_knee: 0.4875, r_ankle_pitch: -0.0532,
    r_ankle_roll: -0.0485}
- beat: 3.875
  pose: {head_pan: -0.0737, head_tilt: -0.1843, l_shoulder_pitch: 1.0582, l_shoulder_roll: 0.4804, l_elbow: 1.4804, r_shoulder_pitch: 1.7555, r_shoulder_roll: -0.2495, r_elbow: 1.934, l_hip_yaw: 0.0424,
    l_hip_roll: -0.0625, l_hip_pitch: 0.5299, l_knee: 0.7469, l_ankle_pitch: 0.452, l_ankle_roll: 0.0512, r_hip_yaw: 0.065, r_hip_roll: 0.0322, r_hip_pitch: 0.7766, r_knee: 0.4938, r_ankle_pitch: -0.0482,
    r_ankle_roll: -0.0462}
- beat: 4
  pose: {head_pan: -0.0731, head_tilt: -0.1836, l_shoulder_pitch: 1.056, l_shoulder_roll: 0.4796, l_elbow: 1.4791, r_shoulder_pitch: 1.7549, r_shoulder_roll: -0.2535, r_elbow: 1.9346, l_hip_yaw: 0.0415,
    l_hip_roll: -0.0662, l_hip_pitch: 0.5241, l_knee: 0.7419, l_ankle_pitch: 0.4506, l_ankle_roll: 0.0525, r_hip_yaw: 0.0639, r_hip_roll: 0.0285, r_hip_pitch: 0.7752, r_knee: 0.4977, r_ankle_pitch: -0.0451,
    r_ankle_roll: -0.0448}
- beat: 4.125
  pose: {head_pan: -0.0724, head_tilt: -0.1824, l_shoulder_pitch: 1.0543, l_shoulder_roll: 0.4783, l_elbow: 1.4773, r_shoulder_pitch: 1.7538, r_shoulder_roll: -0.2573, r_elbow: 1.9343, l_hip_yaw: 0.0407,
    l_hip_roll: -0.07, l_hip_pitch: 0.5184, l_knee: 0.7369, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0539, r_hip_yaw: 0.0629, r_hip_roll: 0.0248, r_hip_pitch: 0.7739, r_knee: 0.5016, r_ankle_pitch: -0.0422,
    r_ankle_roll: -0.0434}
- beat: 4.25
  pose: {head_pan: -0.0707, head_tilt: -0.1797, l_shoulder_pitch: 1.0526, l_shoulder_roll: 0.4752, l_elbow: 1.4738, r_shoulder_pitch: 1.7512, r_shoulder_roll: -0.2634, r_elbow: 1.9323, l_hip_yaw: 0.0399,
    l_hip_roll: -0.0765, l_hip_pitch: 0.5089, l_knee: 0.7287, l_ankle_pitch: 0.447, l_ankle_roll: 0.0562, r_hip_yaw: 0.0618, r_hip_roll: 0.0183, r_hip_pitch: 0.772, r_knee: 0.5082, r_ankle_pitch: -0.0373,
    r_ankle_roll: -0.041}
- beat: 4.375
  pose: {head_pan: -0.068, head_tilt: -0.1742, l_shoulder_pitch: 1.0524, l_shoulder_roll: 0.4687, l_elbow: 1.4704, r_shoulder_pitch: 1.7462, r_shoulder_roll: -0.2706, r_elbow: 1.9274, l_hip_yaw: 0.0421,
    l_hip_roll: -0.0863, l_hip_pitch: 0.495, l_knee: 0.718, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0599, r_hip_yaw: 0.0634, r_hip_roll: 0.0084, r_hip_pitch: 0.7694, r_knee: 0.5172, r_ankle_pitch: -0.0311,
    r_ankle_roll: -0.0372}
- beat: 4.5
  pose: {head_pan: -0.0676, head_tilt: -0.1698, l_shoulder_pitch: 1.0543, l_shoulder_roll: 0.464, l_elbow: 1.4751, r_shoulder_pitch: 1.7378, r_shoulder_roll: -0.2727, r_elbow: 1.9221, l_hip_yaw: 0.0562,
    l_hip_roll: -0.0935, l_hip_pitch: 0.4836, l_knee: 0.7148, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0627, r_hip_yaw: 0.077, r_hip_roll: 0.0008, r_hip_pitch: 0.767, r_knee: 0.5213, r_ankle_pitch: -0.0294,
    r_ankle_roll: -0.034}
- beat: 4.625
  pose: {head_pan: -0.0722, head_tilt: -0.1701, l_shoulder_pitch: 1.0601, l_shoulder_roll: 0.47, l_elbow: 1.487, r_shoulder_pitch: 1.7293, r_shoulder_roll: -0.2687, r_elbow: 1.9194, l_hip_yaw: 0.0831, l_hip_roll: -0.0915,
    l_hip_pitch: 0.4879, l_knee: 0.7287, l_ankle_pitch: 0.4594, l_ankle_roll: 0.0622, r_hip_yaw: 0.1038, r_hip_roll: 0.0022, r_hip_pitch: 0.7687, r_knee: 0.5116, r_ankle_pitch: -0.0394, r_ankle_roll: -0.0338}
- beat: 4.75
  pose: {head_pan: -0.0758, head_tilt: -0.1716, l_shoulder_pitch: 1.0649, l_shoulder_roll: 0.4778, l_elbow: 1.4955, r_shoulder_pitch: 1.7299, r_shoulder_roll: -0.2636, r_elbow: 1.9185, l_hip_yaw: 0.108,
    l_hip_roll: -0.0895, l_hip_pitch: 0.5045, l_knee: 0.7464, l_ankle_pitch: 0.4686, l_ankle_roll: 0.0616, r_hip_yaw: 0.1293, r_hip_roll: 0.0034, r_hip_pitch: 0.7774, r_knee: 0.4965, r_ankle_pitch: -0.0551,
    r_ankle_roll: -0.0337}
- beat: 4.875
  pose: {head_pan: -0.0769, head_tilt: -0.1723, l_shoulder_pitch: 1.0659, l_shoulder_roll: 0.4809, l_elbow: 1.4969, r_shoulder_pitch: 1.7331, r_shoulder_roll: -0.2595, r_elbow: 1.9173, l_hip_yaw: 0.1231,
    l_hip_roll: -0.0909, l_hip_pitch: 0.5169, l_knee: 0.7565, l_ankle_pitch: 0.473, l_ankle_roll: 0.0621, r_hip_yaw: 0.145, r_hip_roll: 0.0012, r_hip_pitch: 0.7854, r_knee: 0.4871, r_ankle_pitch: -0.0659,
    r_ankle_roll: -0.0325}
- beat: 5
  pose: {head_pan: -0.0772, head_tilt: -0.1726, l_shoulder_pitch: 1.0648, l_shoulder_roll: 0.4812, l_elbow: 1.4953, r_shoulder_pitch: 1.7345, r_shoulder_roll: -0.2571, r_elbow: 1.9164, l_hip_yaw: 0.1314,
    l_hip_roll: -0.093, l_hip_pitch: 0.5233, l_knee: 0.761, l_ankle_pitch: 0.4749, l_ankle_roll: 0.0629, r_hip_yaw: 0.1535, r_hip_roll: -0.0014, r_hip_pitch: 0.7903, r_knee: 0.4825, r_ankle_pitch: -0.0716,
    r_ankle_roll: -0.0313}
- beat: 5.125
  pose: {head_pan: -0.0773, head_tilt: -0.173, l_shoulder_pitch: 1.0628, l_shoulder_roll: 0.4809, l_elbow: 1.4929, r_shoulder_pitch: 1.7351, r_shoulder_roll: -0.2548, r_elbow: 1.9155, l_hip_yaw: 0.1393,
    l_hip_roll: -0.0955, l_hip_pitch: 0.5289, l_knee: 0.7649, l_ankle_pitch: 0.4766, l_ankle_roll: 0.0638, r_hip_yaw: 0.1616, r_hip_roll: -0.0043, r_hip_pitch: 0.7948, r_knee: 0.4786, r_ankle_pitch: -0.0767,
    r_ankle_roll: -0.03}
- beat: 5.25
  pose: {head_pan: -0.0772, head_tilt: -0.1738, l_shoulder_pitch: 1.056, l_shoulder_roll: 0.4786, l_elbow: 1.4872, r_shoulder_pitch: 1.733, r_shoulder_roll: -0.252, r_elbow: 1.9144, l_hip_yaw: 0.151, l_hip_roll: -0.1002,
    l_hip_pitch: 0.5344, l_knee: 0.7689, l_ankle_pitch: 0.479, l_ankle_roll: 0.0655, r_hip_yaw: 0.1735, r_hip_roll: -0.0098, r_hip_pitch: 0.8006, r_knee: 0.4743, r_ankle_pitch: -0.083, r_ankle_roll: -0.0276}
- beat: 5.375
  pose: {head_pan: -0.077, head_tilt: -0.175, l_shoulder_pitch: 1.0392, l_shoulder_roll: 0.4734, l_elbow: 1.4809, r_shoulder_pitch: 1.7248, r_shoulder_roll: -0.2504, r_elbow: 1.9147, l_hip_yaw: 0.1646,
    l_hip_roll: -0.1061, l_hip_pitch: 0.5345, l_knee: 0.7708, l_ankle_pitch: 0.482, l_ankle_roll: 0.0677, r_hip_yaw: 0.187, r_hip_roll: -0.0165, r_hip_pitch: 0.8039, r_knee: 0.4726, r_ankle_pitch: -0.087,
    r_ankle_roll: -0.0247}
- beat: 5.5
  pose: {head_pan: -0.0762, head_tilt: -0.1753, l_shoulder_pitch: 1.0142, l_shoulder_roll: 0.4672, l_elbow: 1.4847, r_shoulder_pitch: 1.7181, r_shoulder_roll: -0.247, r_elbow: 1.9174, l_hip_yaw: 0.1682,
    l_hip_roll: -0.1058, l_hip_pitch: 0.5267, l_knee: 0.7692, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0676, r_hip_yaw: 0.1902, r_hip_roll: -0.0164, r_hip_pitch: 0.7998, r_knee: 0.4757, r_ankle_pitch: -0.0839,
    r_ankle_roll: -0.0245}
- beat: 5.625
  pose: {head_pan: -0.0747, head_tilt: -0.1742, l_shoulder_pitch: 0.9873, l_shoulder_roll: 0.4688, l_elbow: 1.496, r_shoulder_pitch: 1.7248, r_shoulder_roll: -0.2314, r_elbow: 1.9179, l_hip_yaw: 0.1568,
    l_hip_roll: -0.0966, l_hip_pitch: 0.52, l_knee: 0.7677, l_ankle_pitch: 0.4839, l_ankle_roll: 0.064, r_hip_yaw: 0.1785, r_hip_roll: -0.0062, r_hip_pitch: 0.7913, r_knee: 0.4798, r_ankle_pitch: -0.0766,
    r_ankle_roll: -0.0289}
- beat: 5.75
  pose: {head_pan: -0.0741, head_tilt: -0.1723, l_shoulder_pitch: 0.9619, l_shoulder_roll: 0.4821, l_elbow: 1.5084, r_shoulder_pitch: 1.7381, r_shoulder_roll: -0.2106, r_elbow: 1.9191, l_hip_yaw: 0.1406,
    l_hip_roll: -0.0838, l_hip_pitch: 0.5176, l_knee: 0.7685, l_ankle_pitch: 0.4831, l_ankle_roll: 0.059, r_hip_yaw: 0.1622, r_hip_roll: 0.0076, r_hip_pitch: 0.7833, r_knee: 0.4821, r_ankle_pitch: -0.0698,
    r_ankle_roll: -0.0349}
- beat: 5.875
  pose: {head_pan: -0.0744, head_tilt: -0.1703, l_shoulder_pitch: 0.9407, l_shoulder_roll: 0.4953, l_elbow: 1.5199, r_shoulder_pitch: 1.7476, r_shoulder_roll: -0.1962, r_elbow: 1.921, l_hip_yaw: 0.1273,
    l_hip_roll: -0.0734, l_hip_pitch: 0.5175, l_knee: 0.77, l_ankle_pitch: 0.4826, l_ankle_roll: 0.0549, r_hip_yaw: 0.1489, r_hip_roll: 0.0188, r_hip_pitch: 0.7777, r_knee: 0.483, r_ankle_pitch: -0.0652,
    r_ankle_roll: -0.0398}
- beat: 6
  pose: {head_pan: -0.0747, head_tilt: -0.1688, l_shoulder_pitch: 0.925, l_shoulder_roll: 0.5037, l_elbow: 1.5289, r_shoulder_pitch: 1.7529, r_shoulder_roll: -0.1876, r_elbow: 1.9221, l_hip_yaw: 0.1182,
    l_hip_roll: -0.0664, l_hip_pitch: 0.5176, l_knee: 0.771, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0521, r_hip_yaw: 0.1398, r_hip_roll: 0.0262, r_hip_pitch: 0.774, r_knee: 0.4836, r_ankle_pitch: -0.0621,
    r_ankle_roll: -0.043}
- beat: 6.125
  pose: {head_pan: -0.0752, head_tilt: -0.1671, l_shoulder_pitch: 0.9071, l_shoulder_roll: 0.5122, l_elbow: 1.5393, r_shoulder_pitch: 1.7579, r_shoulder_roll: -0.179, r_elbow: 1.9231, l_hip_yaw: 0.1083,
    l_hip_roll: -0.0591, l_hip_pitch: 0.5178, l_knee: 0.772, l_ankle_pitch: 0.4816, l_ankle_roll: 0.0493, r_hip_yaw: 0.1298, r_hip_roll: 0.034, r_hip_pitch: 0.7701, r_knee: 0.4842, r_ankle_pitch: -0.0588,
    r_ankle_roll: -0.0463}
- beat: 6.25
  pose: {head_pan: -0.0757, head_tilt: -0.1638, l_shoulder_pitch: 0.87, l_shoulder_roll: 0.5222, l_elbow: 1.5617, r_shoulder_pitch: 1.7644, r_shoulder_roll: -0.1645, r_elbow: 1.9246, l_hip_yaw: 0.0885,
    l_hip_roll: -0.0462, l_hip_pitch: 0.5181, l_knee: 0.7729, l_ankle_pitch: 0.4798, l_ankle_roll: 0.0443, r_hip_yaw: 0.11, r_hip_roll: 0.0476, r_hip_pitch: 0.7631, r_knee: 0.4857, r_ankle_pitch: -0.0523,
    r_ankle_roll: -0.052}
- beat: 6.375
  pose: {head_pan: -0.077, head_tilt: -0.1588, l_shoulder_pitch: 0.8052, l_shoulder_roll: 0.5202, l_elbow: 1.6017, r_shoulder_pitch: 1.7691, r_shoulder_roll: -0.1445, r_elbow: 1.9302, l_hip_yaw: 0.0504,
    l_hip_roll: -0.0267, l_hip_pitch: 0.5201, l_knee: 0.7716, l_ankle_pitch: 0.474, l_ankle_roll: 0.0368, r_hip_yaw: 0.0719, r_hip_roll: 0.068, r_hip_pitch: 0.7528, r_knee: 0.4889, r_ankle_pitch: -0.0409,
    r_ankle_roll: -0.0603}
- beat: 6.5
  pose: {head_pan: -0.0802, head_tilt: -0.1564, l_shoulder_pitch: 0.7275, l_shoulder_roll: 0.4896, l_elbow: 1.6442, r_shoulder_pitch: 1.7677, r_shoulder_roll: -0.1345, r_elbow: 1.9515, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0048, l_hip_pitch: 0.5289, l_knee: 0.7656, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0286, r_hip_yaw: 0.0139, r_hip_roll: 0.09, r_hip_pitch: 0.7447, r_knee: 0.4926, r_ankle_pitch: -0.0274,
    r_ankle_roll: -0.0686}
- beat: 6.625
  pose: {head_pan: -0.0826, head_tilt: -0.159, l_shoulder_pitch: 0.6714, l_shoulder_roll: 0.4626, l_elbow: 1.6598, r_shoulder_pitch: 1.7665, r_shoulder_roll: -0.1422, r_elbow: 1.9778, l_hip_yaw: -0.0684,
    l_hip_roll: 0.0183, l_hip_pitch: 0.5402, l_knee: 0.7595, l_ankle_pitch: 0.4458, l_ankle_roll: 0.0196, r_hip_yaw: -0.0468, r_hip_roll: 0.1118, r_hip_pitch: 0.7378, r_knee: 0.4954, r_ankle_pitch: -0.0145,
    r_ankle_roll: -0.0764}
- beat: 6.75
  pose: {head_pan: -0.0823, head_tilt: -0.1618, l_shoulder_pitch: 0.6478, l_shoulder_roll: 0.4546, l_elbow: 1.6556, r_shoulder_pitch: 1.7674, r_shoulder_roll: -0.1515, r_elbow: 1.9909, l_hip_yaw: -0.1139,
    l_hip_roll: 0.0368, l_hip_pitch: 0.5444, l_knee: 0.7549, l_ankle_pitch: 0.436, l_ankle_roll: 0.0121, r_hip_yaw: -0.0927, r_hip_roll: 0.1286, r_hip_pitch: 0.7292, r_knee: 0.4993, r_ankle_pitch: -0.0027,
    r_ankle_roll: -0.0821}
- beat: 6.875
  pose: {head_pan: -0.0815, head_tilt: -0.1628, l_shoulder_pitch: 0.6396, l_shoulder_roll: 0.4544, l_elbow: 1.6524, r_shoulder_pitch: 1.7683, r_shoulder_roll: -0.155, r_elbow: 1.9947, l_hip_yaw: -0.1405,
    l_hip_roll: 0.0479, l_hip_pitch: 0.5442, l_knee: 0.752, l_ankle_pitch: 0.4311, l_ankle_roll: 0.0074, r_hip_yaw: -0.1198, r_hip_roll: 0.1383, r_hip_pitch: 0.7224, r_knee: 0.5026, r_ankle_pitch: 0.0055,
    r_ankle_roll: -0.0853}
- beat: 7
  pose: {head_pan: -0.081, head_tilt: -0.1629, l_shoulder_pitch: 0.6359, l_shoulder_roll: 0.4555, l_elbow: 1.6517, r_shoulder_pitch: 1.7687, r_shoulder_roll: -0.1559, r_elbow: 1.9961, l_hip_yaw: -0.1554,
    l_hip_roll: 0.0543, l_hip_pitch: 0.5437, l_knee: 0.7504, l_ankle_pitch: 0.4285, l_ankle_roll: 0.0046, r_hip_yaw: -0.135, r_hip_roll: 0.1438, r_hip_pitch: 0.7181, r_knee: 0.5046, r_ankle_pitch: 0.0103,
    r_ankle_roll: -0.0871}
- beat: 7.125
  pose: {head_pan: -0.0804, head_tilt: -0.1625, l_shoulder_pitch: 0.6331, l_shoulder_roll: 0.4578, l_elbow: 1.6525, r_shoulder_pitch: 1.7691, r_shoulder_roll: -0.1555, r_elbow: 1.9968, l_hip_yaw: -0.1692,
    l_hip_roll: 0.0604, l_hip_pitch: 0.543, l_knee: 0.7491, l_ankle_pitch: 0.4263, l_ankle_roll: 0.0019, r_hip_yaw: -0.1492, r_hip_roll: 0.149, r_hip_pitch: 0.7139, r_knee: 0.5065, r_ankle_pitch: 0.0149,
    r_ankle_roll: -0.0888}
- beat: 7.25
  pose: {head_pan: -0.0793, head_tilt: -0.1611, l_shoulder_pitch: 0.6285, l_shoulder_roll: 0.4632, l_elbow: 1.6557, r_shoulder_pitch: 1.7697, r_shoulder_roll: -0.1531, r_elbow: 1.9973, l_hip_yaw: -0.1905,
    l_hip_roll: 0.0703, l_hip_pitch: 0.5418, l_knee: 0.7473, l_ankle_pitch: 0.4231, l_ankle_roll: -0.0024, r_hip_yaw: -0.171, r_hip_roll: 0.1573, r_hip_pitch: 0.7072, r_knee: 0.5093, r_ankle_pitch: 0.022,
    r_ankle_roll: -0.0916}
- beat: 7.375
  pose: {head_pan: -0.0774, head_tilt: -0.1585, l_shoulder_pitch: 0.6198, l_shoulder_roll: 0.4737, l_elbow: 1.6627, r_shoulder_pitch: 1.772, r_shoulder_roll: -0.1466, r_elbow: 1.9975, l_hip_yaw: -0.2165,
    l_hip_roll: 0.0828, l_hip_pitch: 0.5397, l_knee: 0.7456, l_ankle_pitch: 0.4199, l_ankle_roll: -0.008, r_hip_yaw: -0.1978, r_hip_roll: 0.1677, r_hip_pitch: 0.6981, r_knee: 0.5129, r_ankle_pitch: 0.031,
    r_ankle_roll: -0.0949}
- beat: 7.5
  pose: {head_pan: -0.0757, head_tilt: -0.159, l_shoulder_pitch: 0.6063, l_shoulder_roll: 0.4818, l_elbow: 1.6703, r_shoulder_pitch: 1.7768, r_shoulder_roll: -0.1413, r_elbow: 1.9989, l_hip_yaw: -0.2354,
    l_hip_roll: 0.0904, l_hip_pitch: 0.5336, l_knee: 0.7434, l_ankle_pitch: 0.4185, l_ankle_roll: -0.0116, r_hip_yaw: -0.2175, r_hip_roll: 0.1737, r_hip_pitch: 0.6888, r_knee: 0.5177, r_ankle_pitch: 0.04,
    r_ankle_roll: -0.0968}
- beat: 7.625
  pose: {head_pan: -0.0758, head_tilt: -0.1633, l_shoulder_pitch: 0.5935, l_shoulder_roll: 0.4809, l_elbow: 1.6788, r_shoulder_pitch: 1.7769, r_shoulder_roll: -0.1428, r_elbow: 1.9992, l_hip_yaw: -0.2387,
    l_hip_roll: 0.0881, l_hip_pitch: 0.522, l_knee: 0.7408, l_ankle_pitch: 0.4206, l_ankle_roll: -0.0108, r_hip_yaw: -0.2215, r_hip_roll: 0.1713, r_hip_pitch: 0.6806, r_knee: 0.5235, r_ankle_pitch: 0.047,
    r_ankle_roll: -0.0957}
- beat: 7.75
  pose: {head_pan: -0.0762, head_tilt: -0.1668, l_shoulder_pitch: 0.5871, l_shoulder_roll: 0.4764, l_elbow: 1.6863, r_shoulder_pitch: 1.7725, r_shoulder_roll: -0.1458, r_elbow: 1.9988, l_hip_yaw: -0.2322,
    l_hip_roll: 0.0819, l_hip_pitch: 0.5122, l_knee: 0.7392, l_ankle_pitch: 0.4237, l_ankle_roll: -0.0082, r_hip_yaw: -0.2153, r_hip_roll: 0.1659, r_hip_pitch: 0.6763, r_knee: 0.5275, r_ankle_pitch: 0.05,
    r_ankle_roll: -0.0938}
- beat: 7.875
  pose: {head_pan: -0.0765, head_tilt: -0.1688, l_shoulder_pitch: 0.587, l_shoulder_roll: 0.4727, l_elbow: 1.6896, r_shoulder_pitch: 1.7679, r_shoulder_roll: -0.1481, r_elbow: 1.9991, l_hip_yaw: -0.2244,
    l_hip_roll: 0.0776, l_hip_pitch: 0.5085, l_knee: 0.7392, l_ankle_pitch: 0.4258, l_ankle_roll: -0.0062, r_hip_yaw: -0.2075, r_hip_roll: 0.1624, r_hip_pitch: 0.6759, r_knee: 0.5283, r_ankle_pitch: 0.0495,
    r_ankle_roll: -0.0927}
- beat: 8
  pose: {head_pan: -0.0766, head_tilt: -0.1699, l_shoulder_pitch: 0.5885, l_shoulder_roll: 0.4708, l_elbow: 1.6906, r_shoulder_pitch: 1.7647, r_shoulder_roll: -0.1495, r_elbow: 1.9995, l_hip_yaw: -0.219,
    l_hip_roll: 0.0753, l_hip_pitch: 0.5077, l_knee: 0.7397, l_ankle_pitch: 0.427, l_ankle_roll: -0.0052, r_hip_yaw: -0.2019, r_hip_roll: 0.1606, r_hip_pitch: 0.6767, r_knee: 0.5279, r_ankle_pitch: 0.0482,
    r_ankle_roll: -0.0921}
- beat: 8.125
  pose: {head_pan: -0.0767, head_tilt: -0.1705, l_shoulder_pitch: 0.5911, l_shoulder_roll: 0.4694, l_elbow: 1.6904, r_shoulder_pitch: 1.7616, r_shoulder_roll: -0.1508, r_elbow: 1.9998, l_hip_yaw: -0.213,
    l_hip_roll: 0.0734, l_hip_pitch: 0.5085, l_knee: 0.7407, l_ankle_pitch: 0.428, l_ankle_roll: -0.0042, r_hip_yaw: -0.1958, r_hip_roll: 0.1592, r_hip_pitch: 0.6784, r_knee: 0.5267, r_ankle_pitch: 0.046,
    r_ankle_roll: -0.0917}
- beat: 8.25
  pose: {head_pan: -0.0768, head_tilt: -0.1709, l_shoulder_pitch: 0.5966, l_shoulder_roll: 0.468, l_elbow: 1.6882, r_shoulder_pitch: 1.7578, r_shoulder_roll: -0.1529, r_elbow: 1.9999, l_hip_yaw: -0.2026,
    l_hip_roll: 0.0706, l_hip_pitch: 0.512, l_knee: 0.7428, l_ankle_pitch: 0.4292, l_ankle_roll: -0.0028, r_hip_yaw: -0.1849, r_hip_roll: 0.1572, r_hip_pitch: 0.6831, r_knee: 0.5236, r_ankle_pitch: 0.041,
    r_ankle_roll: -0.0911}
- beat: 8.375
  pose: {head_pan: -0.0761, head_tilt: -0.1689, l_shoulder_pitch: 0.6043, l_shoulder_roll: 0.466, l_elbow: 1.683, r_shoulder_pitch: 1.7594, r_shoulder_roll: -0.1545, r_elbow: 1.9989, l_hip_yaw: -0.186,
    l_hip_roll: 0.0645, l_hip_pitch: 0.5215, l_knee: 0.7446, l_ankle_pitch: 0.429, l_ankle_roll: -0.0, r_hip_yaw: -0.1674, r_hip_roll: 0.1523, r_hip_pitch: 0.6946, r_knee: 0.5177, r_ankle_pitch: 0.0311,
    r_ankle_roll: -0.0897}
- beat: 8.5
  pose: {head_pan: -0.0747, head_tilt: -0.1657, l_shoulder_pitch: 0.6082, l_shoulder_roll: 0.4604, l_elbow: 1.6807, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.1533, r_elbow: 1.9956, l_hip_yaw: -0.1654,
    l_hip_roll: 0.0521, l_hip_pitch: 0.5312, l_knee: 0.743, l_ankle_pitch: 0.4271, l_ankle_roll: 0.0052, r_hip_yaw: -0.1457, r_hip_roll: 0.1413, r_hip_pitch: 0.7101, r_knee: 0.5126, r_ankle_pitch: 0.0196,
    r_ankle_roll: -0.0862}
- beat: 8.625
  pose: {head_pan: -0.0744, head_tilt: -0.1646, l_shoulder_pitch: 0.6075, l_shoulder_roll: 0.4559, l_elbow: 1.6839, r_shoulder_pitch: 1.7577, r_shoulder_roll: -0.1544, r_elbow: 1.9924, l_hip_yaw: -0.1459,
    l_hip_roll: 0.04, l_hip_pitch: 0.5328, l_knee: 0.7416, l_ankle_pitch: 0.4278, l_ankle_roll: 0.0102, r_hip_yaw: -0.1255, r_hip_roll: 0.1306, r_hip_pitch: 0.7189, r_knee: 0.5107, r_ankle_pitch: 0.0126,
    r_ankle_roll: -0.0825}
- beat: 8.75
  pose: {head_pan: -0.0746, head_tilt: -0.1643, l_shoulder_pitch: 0.6047, l_shoulder_roll: 0.454, l_elbow: 1.6879, r_shoulder_pitch: 1.7481, r_shoulder_roll: -0.1602, r_elbow: 1.9938, l_hip_yaw: -0.1319,
    l_hip_roll: 0.0335, l_hip_pitch: 0.5305, l_knee: 0.7423, l_ankle_pitch: 0.4307, l_ankle_roll: 0.0131, r_hip_yaw: -0.1114, r_hip_roll: 0.1249, r_hip_pitch: 0.7212, r_knee: 0.5101, r_ankle_pitch: 0.0095,
    r_ankle_roll: -0.0805}
- beat: 8.875
  pose: {head_pan: -0.0747, head_tilt: -0.1644, l_shoulder_pitch: 0.604, l_shoulder_roll: 0.453, l_elbow: 1.6893, r_shoulder_pitch: 1.7436, r_shoulder_roll: -0.1645, r_elbow: 1.9953, l_hip_yaw: -0.1237,
    l_hip_roll: 0.0316, l_hip_pitch: 0.5289, l_knee: 0.7443, l_ankle_pitch: 0.4336, l_ankle_roll: 0.0141, r_hip_yaw: -0.1032, r_hip_roll: 0.1234, r_hip_pitch: 0.7211, r_knee: 0.5093, r_ankle_pitch: 0.008,
    r_ankle_roll: -0.08}
- beat: 9
  pose: {head_pan: -0.0747, head_tilt: -0.1645, l_shoulder_pitch: 0.6047, l_shoulder_roll: 0.4529, l_elbow: 1.6892, r_shoulder_pitch: 1.7421, r_shoulder_roll: -0.1665, r_elbow: 1.9957, l_hip_yaw: -0.1192,
    l_hip_roll: 0.0316, l_hip_pitch: 0.528, l_knee: 0.7462, l_ankle_pitch: 0.4357, l_ankle_roll: 0.0142, r_hip_yaw: -0.0988, r_hip_roll: 0.1236, r_hip_pitch: 0.7205, r_knee: 0.5086, r_ankle_pitch: 0.0072,
    r_ankle_roll: -0.08}
- beat: 9.125
  pose: {head_pan: -0.0748, head_tilt: -0.1645, l_shoulder_pitch: 0.606, l_shoulder_roll: 0.453, l_elbow: 1.6888, r_shoulder_pitch: 1.7412, r_shoulder_roll: -0.1679, r_elbow: 1.9958, l_hip_yaw: -0.115,
    l_hip_roll: 0.032, l_hip_pitch: 0.5272, l_knee: 0.7485, l_ankle_pitch: 0.4379, l_ankle_roll: 0.0142, r_hip_yaw: -0.0945, r_hip_roll: 0.1243, r_hip_pitch: 0.7196, r_knee: 0.5078, r_ankle_pitch: 0.0064,
    r_ankle_roll: -0.0802}
- beat: 9.25
  pose: {head_pan: -0.0747, head_tilt: -0.1641, l_shoulder_pitch: 0.6097, l_shoulder_roll: 0.4541, l_elbow: 1.6879, r_shoulder_pitch: 1.7419, r_shoulder_roll: -0.1688, r_elbow: 1.9952, l_hip_yaw: -0.1085,
    l_hip_roll: 0.0339, l_hip_pitch: 0.5261, l_knee: 0.7528, l_ankle_pitch: 0.4419, l_ankle_roll: 0.0137, r_hip_yaw: -0.0882, r_hip_roll: 0.1263, r_hip_pitch: 0.7177, r_knee: 0.5063, r_ankle_pitch: 0.0053,
    r_ankle_roll: -0.0809}
- beat: 9.375
  pose: {head_pan: -0.0746, head_tilt: -0.163, l_shoulder_pitch: 0.6188, l_shoulder_roll: 0.4564, l_elbow: 1.6867, r_shoulder_pitch: 1.7468, r_shoulder_roll: -0.1674, r_elbow: 1.9945, l_hip_yaw: -0.1008,
    l_hip_roll: 0.0381, l_hip_pitch: 0.5254, l_knee: 0.7598, l_ankle_pitch: 0.4475, l_ankle_roll: 0.0123, r_hip_yaw: -0.0806, r_hip_roll: 0.1308, r_hip_pitch: 0.7148, r_knee: 0.5037, r_ankle_pitch: 0.0038,
    r_ankle_roll: -0.0825}
- beat: 9.5
  pose: {head_pan: -0.0742, head_tilt: -0.1615, l_shoulder_pitch: 0.6313, l_shoulder_roll: 0.4596, l_elbow: 1.6855, r_shoulder_pitch: 1.7516, r_shoulder_roll: -0.1623, r_elbow: 1.9946, l_hip_yaw: -0.0954,
    l_hip_roll: 0.0424, l_hip_pitch: 0.5273, l_knee: 0.7661, l_ankle_pitch: 0.4516, l_ankle_roll: 0.0108, r_hip_yaw: -0.0752, r_hip_roll: 0.1352, r_hip_pitch: 0.7136, r_knee: 0.5006, r_ankle_pitch: 0.0016,
    r_ankle_roll: -0.0842}
- beat: 9.625
  pose: {head_pan: -0.0735, head_tilt: -0.1602, l_shoulder_pitch: 0.6435, l_shoulder_roll: 0.4626, l_elbow: 1.6807, r_shoulder_pitch: 1.7512, r_shoulder_roll: -0.1577, r_elbow: 1.9928, l_hip_yaw: -0.0926,
    l_hip_roll: 0.0426, l_hip_pitch: 0.5328, l_knee: 0.7683, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0106, r_hip_yaw: -0.0721, r_hip_roll: 0.1355, r_hip_pitch: 0.7175, r_knee: 0.4978, r_ankle_pitch: -0.002,
    r_ankle_roll: -0.0845}
- beat: 9.75
  pose: {head_pan: -0.0725, head_tilt: -0.1592, l_shoulder_pitch: 0.6494, l_shoulder_roll: 0.4589, l_elbow: 1.6759, r_shoulder_pitch: 1.7469, r_shoulder_roll: -0.1586, r_elbow: 1.9897, l_hip_yaw: -0.0915,
    l_hip_roll: 0.0385, l_hip_pitch: 0.5401, l_knee: 0.7664, l_ankle_pitch: 0.4477, l_ankle_roll: 0.0122, r_hip_yaw: -0.0704, r_hip_roll: 0.1314, r_hip_pitch: 0.7251, r_knee: 0.4955, r_ankle_pitch: -0.0064,
    r_ankle_roll: -0.083}
- beat: 9.875
  pose: {head_pan: -0.0717, head_tilt: -0.1585, l_shoulder_pitch: 0.6485, l_shoulder_roll: 0.4549, l_elbow: 1.6746, r_shoulder_pitch: 1.7438, r_shoulder_roll: -0.162, r_elbow: 1.9887, l_hip_yaw: -0.0909,
    l_hip_roll: 0.0347, l_hip_pitch: 0.5456, l_knee: 0.7642, l_ankle_pitch: 0.4444, l_ankle_roll: 0.0137, r_hip_yaw: -0.0694, r_hip_roll: 0.1276, r_hip_pitch: 0.7313, r_knee: 0.494, r_ankle_pitch: -0.0097,
    r_ankle_roll: -0.0817}
- beat: 10
  pose: {head_pan: -0.0714, head_tilt: -0.1581, l_shoulder_pitch: 0.6467, l_shoulder_roll: 0.4531, l_elbow: 1.6743, r_shoulder_pitch: 1.7428, r_shoulder_roll: -0.1652, r_elbow: 1.9887, l_hip_yaw: -0.0906,
    l_hip_roll: 0.0326, l_hip_pitch: 0.5491, l_knee: 0.7631, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0145, r_hip_yaw: -0.0688, r_hip_roll: 0.1255, r_hip_pitch: 0.735, r_knee: 0.4929, r_ankle_pitch: -0.0118,
    r_ankle_roll: -0.0809}
- beat: 10.125
  pose: {head_pan: -0.0712, head_tilt: -0.1579, l_shoulder_pitch: 0.6446, l_shoulder_roll: 0.4519, l_elbow: 1.674, r_shoulder_pitch: 1.7424, r_shoulder_roll: -0.169, r_elbow: 1.989, l_hip_yaw: -0.0903,
    l_hip_roll: 0.0306, l_hip_pitch: 0.5525, l_knee: 0.762, l_ankle_pitch: 0.4408, l_ankle_roll: 0.0153, r_hip_yaw: -0.0682, r_hip_roll: 0.1236, r_hip_pitch: 0.7385, r_knee: 0.4919, r_ankle_pitch: -0.0137,
    r_ankle_roll: -0.0802}
- beat: 10.25
  pose: {head_pan: -0.0712, head_tilt: -0.1581, l_shoulder_pitch: 0.6415, l_shoulder_roll: 0.4519, l_elbow: 1.673, r_shoulder_pitch: 1.7443, r_shoulder_roll: -0.1769, r_elbow: 1.9895, l_hip_yaw: -0.0899,
    l_hip_roll: 0.0287, l_hip_pitch: 0.5573, l_knee: 0.7612, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0161, r_hip_yaw: -0.0676, r_hip_roll: 0.1216, r_hip_pitch: 0.7431, r_knee: 0.4902, r_ankle_pitch: -0.0164,
    r_ankle_roll: -0.0794}
- beat: 10.375
  pose: {head_pan: -0.0714, head_tilt: -0.1592, l_shoulder_pitch: 0.638, l_shoulder_roll: 0.4555, l_elbow: 1.6705, r_shoulder_pitch: 1.7513, r_shoulder_roll: -0.1887, r_elbow: 1.989, l_hip_yaw: -0.0898,
    l_hip_roll: 0.0282, l_hip_pitch: 0.5608, l_knee: 0.7612, l_ankle_pitch: 0.4376, l_ankle_roll: 0.0164, r_hip_yaw: -0.0672, r_hip_roll: 0.1211, r_hip_pitch: 0.7459, r_knee: 0.4888, r_ankle_pitch: -0.0182,
    r_ankle_roll: -0.0792}
- beat: 10.5
  pose: {head_pan: -0.0717, head_tilt: -0.1593, l_shoulder_pitch: 0.634, l_shoulder_roll: 0.4654, l_elbow: 1.6681, r_shoulder_pitch: 1.7609, r_shoulder_roll: -0.1965, r_elbow: 1.9891, l_hip_yaw: -0.0905,
    l_hip_roll: 0.0308, l_hip_pitch: 0.5579, l_knee: 0.7625, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0154, r_hip_yaw: -0.0681, r_hip_roll: 0.1236, r_hip_pitch: 0.7424, r_knee: 0.4896, r_ankle_pitch: -0.0162,
    r_ankle_roll: -0.0801}
- beat: 10.625
  pose: {head_pan: -0.0718, head_tilt: -0.158, l_shoulder_pitch: 0.6337, l_shoulder_roll: 0.474, l_elbow: 1.6652, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.199, r_elbow: 1.9893, l_hip_yaw: -0.0925,
    l_hip_roll: 0.0327, l_hip_pitch: 0.5523, l_knee: 0.7623, l_ankle_pitch: 0.441, l_ankle_roll: 0.0146, r_hip_yaw: -0.0705, r_hip_roll: 0.1255, r_hip_pitch: 0.7374, r_knee: 0.492, r_ankle_pitch: -0.0126,
    r_ankle_roll: -0.0808}
- beat: 10.75
  pose: {head_pan: -0.0721, head_tilt: -0.1581, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.4757, l_elbow: 1.6635, r_shoulder_pitch: 1.7667, r_shoulder_roll: -0.2009, r_elbow: 1.9871, l_hip_yaw: -0.0943,
    l_hip_roll: 0.0324, l_hip_pitch: 0.5466, l_knee: 0.7606, l_ankle_pitch: 0.4416, l_ankle_roll: 0.0146, r_hip_yaw: -0.0727, r_hip_roll: 0.1252, r_hip_pitch: 0.7334, r_knee: 0.4949, r_ankle_pitch: -0.0092,
    r_ankle_roll: -0.0807}
- beat: 10.875
  pose: {head_pan: -0.0725, head_tilt: -0.1585, l_shoulder_pitch: 0.6374, l_shoulder_roll: 0.4755, l_elbow: 1.6632, r_shoulder_pitch: 1.7668, r_shoulder_roll: -0.2036, r_elbow: 1.9856, l_hip_yaw: -0.0955,
    l_hip_roll: 0.0317, l_hip_pitch: 0.5422, l_knee: 0.759, l_ankle_pitch: 0.4419, l_ankle_roll: 0.0149, r_hip_yaw: -0.0741, r_hip_roll: 0.1245, r_hip_pitch: 0.7307, r_knee: 0.4972, r_ankle_pitch: -0.0067,
    r_ankle_roll: -0.0804}
- beat: 11
  pose: {head_pan: -0.0727, head_tilt: -0.1587, l_shoulder_pitch: 0.6388, l_shoulder_roll: 0.4752, l_elbow: 1.6632, r_shoulder_pitch: 1.7668, r_shoulder_roll: -0.2057, r_elbow: 1.985, l_hip_yaw: -0.0964,
    l_hip_roll: 0.0312, l_hip_pitch: 0.5395, l_knee: 0.7579, l_ankle_pitch: 0.442, l_ankle_roll: 0.0151, r_hip_yaw: -0.0751, r_hip_roll: 0.124, r_hip_pitch: 0.729, r_knee: 0.4987, r_ankle_pitch: -0.0051,
    r_ankle_roll: -0.0801}
- beat: 11.125
  pose: {head_pan: -0.0728, head_tilt: -0.1589, l_shoulder_pitch: 0.6405, l_shoulder_roll: 0.4749, l_elbow: 1.6633, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.2083, r_elbow: 1.9847, l_hip_yaw: -0.0973,
    l_hip_roll: 0.0307, l_hip_pitch: 0.5365, l_knee: 0.7567, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0153, r_hip_yaw: -0.0762, r_hip_roll: 0.1235, r_hip_pitch: 0.7272, r_knee: 0.5003, r_ankle_pitch: -0.0034,
    r_ankle_roll: -0.0799}
- beat: 11.25
  pose: {head_pan: -0.073, head_tilt: -0.1593, l_shoulder_pitch: 0.6443, l_shoulder_roll: 0.4742, l_elbow: 1.6635, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.2131, r_elbow: 1.9844, l_hip_yaw: -0.0992,
    l_hip_roll: 0.0296, l_hip_pitch: 0.5315, l_knee: 0.7546, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0157, r_hip_yaw: -0.0784, r_hip_roll: 0.1225, r_hip_pitch: 0.7241, r_knee: 0.5031, r_ankle_pitch: -0.0003,
    r_ankle_roll: -0.0795}
- beat: 11.375
  pose: {head_pan: -0.0728, head_tilt: -0.1604, l_shoulder_pitch: 0.652, l_shoulder_roll: 0.4729, l_elbow: 1.6637, r_shoulder_pitch: 1.7624, r_shoulder_roll: -0.2196, r_elbow: 1.9831, l_hip_yaw: -0.1023,
    l_hip_roll: 0.0275, l_hip_pitch: 0.5238, l_knee: 0.7507, l_ankle_pitch: 0.4418, l_ankle_roll: 0.0165, r_hip_yaw: -0.0819, r_hip_roll: 0.1203, r_hip_pitch: 0.7197, r_knee: 0.5076, r_ankle_pitch: 0.0043,
    r_ankle_roll: -0.0786}
- beat: 11.5
  pose: {head_pan: -0.0726, head_tilt: -0.1622, l_shoulder_pitch: 0.6629, l_shoulder_roll: 0.4719, l_elbow: 1.6632, r_shoulder_pitch: 1.756, r_shoulder_roll: -0.2233, r_elbow: 1.9799, l_hip_yaw: -0.1039,
    l_hip_roll: 0.0243, l_hip_pitch: 0.5186, l_knee: 0.7469, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0176, r_hip_yaw: -0.0838, r_hip_roll: 0.1171, r_hip_pitch: 0.7178, r_knee: 0.511, r_ankle_pitch: 0.0071,
    r_ankle_roll: -0.0774}
- beat: 11.625
  pose: {head_pan: -0.0716, head_tilt: -0.1622, l_shoulder_pitch: 0.6724, l_shoulder_roll: 0.4715, l_elbow: 1.6592, r_shoulder_pitch: 1.7484, r_shoulder_roll: -0.2237, r_elbow: 1.9775, l_hip_yaw: -0.1025,
    l_hip_roll: 0.0215, l_hip_pitch: 0.5208, l_knee: 0.7456, l_ankle_pitch: 0.4391, l_ankle_roll: 0.0186, r_hip_yaw: -0.0821, r_hip_roll: 0.1144, r_hip_pitch: 0.721, r_knee: 0.5104, r_ankle_pitch: 0.0052,
    r_ankle_roll: -0.0765}
- beat: 11.75
  pose: {head_pan: -0.0695, head_tilt: -0.1607, l_shoulder_pitch: 0.6769, l_shoulder_roll: 0.4738, l_elbow: 1.6551, r_shoulder_pitch: 1.7461, r_shoulder_roll: -0.2222, r_elbow: 1.9757, l_hip_yaw: -0.1,
    l_hip_roll: 0.0191, l_hip_pitch: 0.5235, l_knee: 0.7449, l_ankle_pitch: 0.438, l_ankle_roll: 0.0195, r_hip_yaw: -0.0794, r_hip_roll: 0.1121, r_hip_pitch: 0.7245, r_knee: 0.5093, r_ankle_pitch: 0.0028,
    r_ankle_roll: -0.0758}
- beat: 11.875
  pose: {head_pan: -0.068, head_tilt: -0.1598, l_shoulder_pitch: 0.6755, l_shoulder_roll: 0.4762, l_elbow: 1.6541, r_shoulder_pitch: 1.7438, r_shoulder_roll: -0.2202, r_elbow: 1.9744, l_hip_yaw: -0.0973,
    l_hip_roll: 0.0174, l_hip_pitch: 0.5239, l_knee: 0.7447, l_ankle_pitch: 0.438, l_ankle_roll: 0.0201, r_hip_yaw: -0.0767, r_hip_roll: 0.1106, r_hip_pitch: 0.7258, r_knee: 0.509, r_ankle_pitch: 0.0018,
    r_ankle_roll: -0.0753}
- beat: 12
  pose: {head_pan: -0.0673, head_tilt: -0.1593, l_shoulder_pitch: 0.6731, l_shoulder_roll: 0.4774, l_elbow: 1.6543, r_shoulder_pitch: 1.742, r_shoulder_roll: -0.2191, r_elbow: 1.974, l_hip_yaw: -0.0954,
    l_hip_roll: 0.0164, l_hip_pitch: 0.5235, l_knee: 0.7446, l_ankle_pitch: 0.4384, l_ankle_roll: 0.0205, r_hip_yaw: -0.0747, r_hip_roll: 0.1097, r_hip_pitch: 0.7263, r_knee: 0.509, r_ankle_pitch: 0.0014,
    r_ankle_roll: -0.075}
- beat: 12.125
  pose: {head_pan: -0.0667, head_tilt: -0.1591, l_shoulder_pitch: 0.6688, l_shoulder_roll: 0.4782, l_elbow: 1.6552, r_shoulder_pitch: 1.7397, r_shoulder_roll: -0.2189, r_elbow: 1.9743, l_hip_yaw: -0.093,
    l_hip_roll: 0.0153, l_hip_pitch: 0.5225, l_knee: 0.7444, l_ankle_pitch: 0.439, l_ankle_roll: 0.0209, r_hip_yaw: -0.0724, r_hip_roll: 0.1086, r_hip_pitch: 0.7263, r_knee: 0.5093, r_ankle_pitch: 0.0013,
    r_ankle_roll: -0.0747}
- beat: 12.25
  pose: {head_pan: -0.066, head_tilt: -0.1589, l_shoulder_pitch: 0.66, l_shoulder_roll: 0.479, l_elbow: 1.6573, r_shoulder_pitch: 1.736, r_shoulder_roll: -0.2201, r_elbow: 1.9758, l_hip_yaw: -0.0887, l_hip_roll: 0.0133,
    l_hip_pitch: 0.5199, l_knee: 0.7442, l_ankle_pitch: 0.4403, l_ankle_roll: 0.0218, r_hip_yaw: -0.0681, r_hip_roll: 0.1068, r_hip_pitch: 0.7258, r_knee: 0.5099, r_ankle_pitch: 0.0013, r_ankle_roll: -0.074}
- beat: 12.375
  pose: {head_pan: -0.0654, head_tilt: -0.159, l_shoulder_pitch: 0.6463, l_shoulder_roll: 0.4796, l_elbow: 1.6605, r_shoulder_pitch: 1.731, r_shoulder_roll: -0.2256, r_elbow: 1.9799, l_hip_yaw: -0.081,
    l_hip_roll: 0.0106, l_hip_pitch: 0.5155, l_knee: 0.7445, l_ankle_pitch: 0.4431, l_ankle_roll: 0.023, r_hip_yaw: -0.0605, r_hip_roll: 0.1044, r_hip_pitch: 0.7246, r_knee: 0.5108, r_ankle_pitch: 0.0015,
    r_ankle_roll: -0.073}
- beat: 12.5
  pose: {head_pan: -0.0644, head_tilt: -0.1579, l_shoulder_pitch: 0.638, l_shoulder_roll: 0.4791, l_elbow: 1.6617, r_shoulder_pitch: 1.7283, r_shoulder_roll: -0.2327, r_elbow: 1.9827, l_hip_yaw: -0.0714,
    l_hip_roll: 0.008, l_hip_pitch: 0.5133, l_knee: 0.7462, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0242, r_hip_yaw: -0.0509, r_hip_roll: 0.1022, r_hip_pitch: 0.7248, r_knee: 0.5101, r_ankle_pitch: -0.0001,
    r_ankle_roll: -0.0721}
- beat: 12.625
  pose: {head_pan: -0.0642, head_tilt: -0.155, l_shoulder_pitch: 0.6429, l_shoulder_roll: 0.4776, l_elbow: 1.6638, r_shoulder_pitch: 1.7303, r_shoulder_roll: -0.2362, r_elbow: 1.981, l_hip_yaw: -0.0628,
    l_hip_roll: 0.0066, l_hip_pitch: 0.5169, l_knee: 0.7492, l_ankle_pitch: 0.448, l_ankle_roll: 0.025, r_hip_yaw: -0.042, r_hip_roll: 0.1009, r_hip_pitch: 0.7283, r_knee: 0.5069, r_ankle_pitch: -0.0046,
    r_ankle_roll: -0.0716}
- beat: 12.75
  pose: {head_pan: -0.0648, head_tilt: -0.1535, l_shoulder_pitch: 0.6553, l_shoulder_roll: 0.476, l_elbow: 1.6658, r_shoulder_pitch: 1.7291, r_shoulder_roll: -0.237, r_elbow: 1.9772, l_hip_yaw: -0.0572,
    l_hip_roll: 0.0067, l_hip_pitch: 0.5225, l_knee: 0.7528, l_ankle_pitch: 0.449, l_ankle_roll: 0.0251, r_hip_yaw: -0.0362, r_hip_roll: 0.1011, r_hip_pitch: 0.732, r_knee: 0.503, r_ankle_pitch: -0.0091,
    r_ankle_roll: -0.0716}
- beat: 12.875
  pose: {head_pan: -0.0649, head_tilt: -0.1533, l_shoulder_pitch: 0.6654, l_shoulder_roll: 0.4742, l_elbow: 1.665, r_shoulder_pitch: 1.7259, r_shoulder_roll: -0.2375, r_elbow: 1.9742, l_hip_yaw: -0.0554,
    l_hip_roll: 0.0066, l_hip_pitch: 0.526, l_knee: 0.7543, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0252, r_hip_yaw: -0.0342, r_hip_roll: 0.101, r_hip_pitch: 0.7344, r_knee: 0.5011, r_ankle_pitch: -0.0115,
    r_ankle_roll: -0.0715}
- beat: 13
  pose: {head_pan: -0.0648, head_tilt: -0.1533, l_shoulder_pitch: 0.6716, l_shoulder_roll: 0.4727, l_elbow: 1.6638, r_shoulder_pitch: 1.7242, r_shoulder_roll: -0.2379, r_elbow: 1.9726, l_hip_yaw: -0.0553,
    l_hip_roll: 0.006, l_hip_pitch: 0.5279, l_knee: 0.7544, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0255, r_hip_yaw: -0.0339, r_hip_roll: 0.1005, r_hip_pitch: 0.7359, r_knee: 0.5004, r_ankle_pitch: -0.0126,
    r_ankle_roll: -0.0713}
- beat: 13.125
  pose: {head_pan: -0.0646, head_tilt: -0.1533, l_shoulder_pitch: 0.6774, l_shoulder_roll: 0.4713, l_elbow: 1.6625, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.238, r_elbow: 1.9712, l_hip_yaw: -0.0556,
    l_hip_roll: 0.005, l_hip_pitch: 0.5297, l_knee: 0.7538, l_ankle_pitch: 0.4472, l_ankle_roll: 0.0258, r_hip_yaw: -0.0341, r_hip_roll: 0.0994, r_hip_pitch: 0.7377, r_knee: 0.5, r_ankle_pitch: -0.0136,
    r_ankle_roll: -0.071}
- beat: 13.25
  pose: {head_pan: -0.0641, head_tilt: -0.1532, l_shoulder_pitch: 0.686, l_shoulder_roll: 0.4688, l_elbow: 1.6608, r_shoulder_pitch: 1.7224, r_shoulder_roll: -0.2372, r_elbow: 1.9691, l_hip_yaw: -0.0567,
    l_hip_roll: 0.002, l_hip_pitch: 0.5326, l_knee: 0.7515, l_ankle_pitch: 0.4444, l_ankle_roll: 0.0269, r_hip_yaw: -0.0349, r_hip_roll: 0.0964, r_hip_pitch: 0.7415, r_knee: 0.4997, r_ankle_pitch: -0.0151,
    r_ankle_roll: -0.0699}
- beat: 13.375
  pose: {head_pan: -0.0633, head_tilt: -0.1529, l_shoulder_pitch: 0.695, l_shoulder_roll: 0.4632, l_elbow: 1.6608, r_shoulder_pitch: 1.7227, r_shoulder_roll: -0.2336, r_elbow: 1.967, l_hip_yaw: -0.0579,
    l_hip_roll: -0.0061, l_hip_pitch: 0.5386, l_knee: 0.7453, l_ankle_pitch: 0.4382, l_ankle_roll: 0.0298, r_hip_yaw: -0.0357, r_hip_roll: 0.0882, r_hip_pitch: 0.7503, r_knee: 0.4994, r_ankle_pitch: -0.0186,
    r_ankle_roll: -0.0671}
- beat: 13.5
  pose: {head_pan: -0.0634, head_tilt: -0.1522, l_shoulder_pitch: 0.7, l_shoulder_roll: 0.4551, l_elbow: 1.665, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.2308, r_elbow: 1.9667, l_hip_yaw: -0.0557, l_hip_roll: -0.0182,
    l_hip_pitch: 0.5515, l_knee: 0.7387, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0343, r_hip_yaw: -0.0323, r_hip_roll: 0.076, r_hip_pitch: 0.7663, r_knee: 0.4959, r_ankle_pitch: -0.0271, r_ankle_roll: -0.0628}
- beat: 13.625
  pose: {head_pan: -0.0656, head_tilt: -0.152, l_shoulder_pitch: 0.7029, l_shoulder_roll: 0.4552, l_elbow: 1.6657, r_shoulder_pitch: 1.7195, r_shoulder_roll: -0.2351, r_elbow: 1.9649, l_hip_yaw: -0.0492,
    l_hip_roll: -0.0239, l_hip_pitch: 0.5673, l_knee: 0.74, l_ankle_pitch: 0.4263, l_ankle_roll: 0.0366, r_hip_yaw: -0.0248, r_hip_roll: 0.0703, r_hip_pitch: 0.7801, r_knee: 0.4884, r_ankle_pitch: -0.0377,
    r_ankle_roll: -0.0607}
- beat: 13.75
  pose: {head_pan: -0.0674, head_tilt: -0.1523, l_shoulder_pitch: 0.7013, l_shoulder_roll: 0.4589, l_elbow: 1.6634, r_shoulder_pitch: 1.718, r_shoulder_roll: -0.2407, r_elbow: 1.9624, l_hip_yaw: -0.0439,
    l_hip_roll: -0.0232, l_hip_pitch: 0.5756, l_knee: 0.7449, l_ankle_pitch: 0.4273, l_ankle_roll: 0.0365, r_hip_yaw: -0.019, r_hip_roll: 0.071, r_hip_pitch: 0.7851, r_knee: 0.4832, r_ankle_pitch: -0.0433,
    r_ankle_roll: -0.0609}
- beat: 13.875
  pose: {head_pan: -0.0681, head_tilt: -0.1524, l_shoulder_pitch: 0.6983, l_shoulder_roll: 0.461, l_elbow: 1.6627, r_shoulder_pitch: 1.7198, r_shoulder_roll: -0.2433, r_elbow: 1.962, l_hip_yaw: -0.0413,
    l_hip_roll: -0.0219, l_hip_pitch: 0.5785, l_knee: 0.7479, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0361, r_hip_yaw: -0.0162, r_hip_roll: 0.0723, r_hip_pitch: 0.7863, r_knee: 0.481, r_ankle_pitch: -0.0454,
    r_ankle_roll: -0.0613}
- beat: 14
  pose: {head_pan: -0.0684, head_tilt: -0.1523, l_shoulder_pitch: 0.696, l_shoulder_roll: 0.4615, l_elbow: 1.6628, r_shoulder_pitch: 1.7216, r_shoulder_roll: -0.2441, r_elbow: 1.9623, l_hip_yaw: -0.0401,
    l_hip_roll: -0.0212, l_hip_pitch: 0.5793, l_knee: 0.7491, l_ankle_pitch: 0.4294, l_ankle_roll: 0.0359, r_hip_yaw: -0.0151, r_hip_roll: 0.0729, r_hip_pitch: 0.7864, r_knee: 0.4802, r_ankle_pitch: -0.046,
    r_ankle_roll: -0.0616}
- beat: 14.125
  pose: {head_pan: -0.0687, head_tilt: -0.1523, l_shoulder_pitch: 0.6938, l_shoulder_roll: 0.4617, l_elbow: 1.6629, r_shoulder_pitch: 1.7236, r_shoulder_roll: -0.2444, r_elbow: 1.963, l_hip_yaw: -0.0393,
    l_hip_roll: -0.0207, l_hip_pitch: 0.5797, l_knee: 0.7501, l_ankle_pitch: 0.43, l_ankle_roll: 0.0357, r_hip_yaw: -0.0142, r_hip_roll: 0.0735, r_hip_pitch: 0.7864, r_knee: 0.4797, r_ankle_pitch: -0.0463,
    r_ankle_roll: -0.0617}
- beat: 14.25
  pose: {head_pan: -0.0691, head_tilt: -0.1528, l_shoulder_pitch: 0.6902, l_shoulder_roll: 0.4605, l_elbow: 1.663, r_shoulder_pitch: 1.7263, r_shoulder_roll: -0.2442, r_elbow: 1.9645, l_hip_yaw: -0.0385,
    l_hip_roll: -0.0203, l_hip_pitch: 0.5792, l_knee: 0.7507, l_ankle_pitch: 0.4307, l_ankle_roll: 0.0356, r_hip_yaw: -0.0135, r_hip_roll: 0.0739, r_hip_pitch: 0.7858, r_knee: 0.4798, r_ankle_pitch: -0.0461,
    r_ankle_roll: -0.0619}
- beat: 14.375
  pose: {head_pan: -0.07, head_tilt: -0.1549, l_shoulder_pitch: 0.6862, l_shoulder_roll: 0.4575, l_elbow: 1.6621, r_shoulder_pitch: 1.7286, r_shoulder_roll: -0.2434, r_elbow: 1.9672, l_hip_yaw: -0.0386,
    l_hip_roll: -0.0205, l_hip_pitch: 0.5756, l_knee: 0.7497, l_ankle_pitch: 0.4313, l_ankle_roll: 0.0357, r_hip_yaw: -0.0138, r_hip_roll: 0.0738, r_hip_pitch: 0.7835, r_knee: 0.4815, r_ankle_pitch: -0.0442,
    r_ankle_roll: -0.0618}
- beat: 14.5
  pose: {head_pan: -0.0708, head_tilt: -0.1586, l_shoulder_pitch: 0.6845, l_shoulder_roll: 0.457, l_elbow: 1.6594, r_shoulder_pitch: 1.7311, r_shoulder_roll: -0.2435, r_elbow: 1.9706, l_hip_yaw: -0.0405,
    l_hip_roll: -0.0224, l_hip_pitch: 0.5669, l_knee: 0.7454, l_ankle_pitch: 0.4312, l_ankle_roll: 0.0363, r_hip_yaw: -0.0161, r_hip_roll: 0.0719, r_hip_pitch: 0.779, r_knee: 0.4864, r_ankle_pitch: -0.0393,
    r_ankle_roll: -0.0611}
- beat: 14.625
  pose: {head_pan: -0.0708, head_tilt: -0.1611, l_shoulder_pitch: 0.683, l_shoulder_roll: 0.4626, l_elbow: 1.658, r_shoulder_pitch: 1.7291, r_shoulder_roll: -0.2424, r_elbow: 1.9731, l_hip_yaw: -0.0426,
    l_hip_roll: -0.0239, l_hip_pitch: 0.5606, l_knee: 0.7416, l_ankle_pitch: 0.4306, l_ankle_roll: 0.0367, r_hip_yaw: -0.0186, r_hip_roll: 0.0705, r_hip_pitch: 0.7758, r_knee: 0.4901, r_ankle_pitch: -0.0356,
    r_ankle_roll: -0.0607}
- beat: 14.75
  pose: {head_pan: -0.07, head_tilt: -0.1608, l_shoulder_pitch: 0.6874, l_shoulder_roll: 0.4729, l_elbow: 1.6552, r_shoulder_pitch: 1.7244, r_shoulder_roll: -0.2402, r_elbow: 1.975, l_hip_yaw: -0.0442,
    l_hip_roll: -0.0211, l_hip_pitch: 0.564, l_knee: 0.7436, l_ankle_pitch: 0.4305, l_ankle_roll: 0.0355, r_hip_yaw: -0.02, r_hip_roll: 0.0732, r_hip_pitch: 0.7765, r_knee: 0.4881, r_ankle_pitch: -0.0368,
    r_ankle_roll: -0.0618}
- beat: 14.875
  pose: {head_pan: -0.0689, head_tilt: -0.1592, l_shoulder_pitch: 0.6929, l_shoulder_roll: 0.4799, l_elbow: 1.6524, r_shoulder_pitch: 1.7224, r_shoulder_roll: -0.2385, r_elbow: 1.9766, l_hip_yaw: -0.0452,
    l_hip_roll: -0.0187, l_hip_pitch: 0.5693, l_knee: 0.7461, l_ankle_pitch: 0.4302, l_ankle_roll: 0.0345, r_hip_yaw: -0.0208, r_hip_roll: 0.0755, r_hip_pitch: 0.7787, r_knee: 0.4854, r_ankle_pitch: -0.0392,
    r_ankle_roll: -0.0628}
- beat: 15
  pose: {head_pan: -0.0679, head_tilt: -0.1578, l_shoulder_pitch: 0.6957, l_shoulder_roll: 0.4829, l_elbow: 1.6511, r_shoulder_pitch: 1.7218, r_shoulder_roll: -0.2374, r_elbow: 1.978, l_hip_yaw: -0.0458,
    l_hip_roll: -0.0177, l_hip_pitch: 0.5726, l_knee: 0.7472, l_ankle_pitch: 0.4297, l_ankle_roll: 0.0341, r_hip_yaw: -0.0212, r_hip_roll: 0.0764, r_hip_pitch: 0.7803, r_knee: 0.4839, r_ankle_pitch: -0.0407,
    r_ankle_roll: -0.0632}
- beat: 15.125
  pose: {head_pan: -0.0669, head_tilt: -0.1563, l_shoulder_pitch: 0.6975, l_shoulder_roll: 0.4848, l_elbow: 1.6502, r_shoulder_pitch: 1.7216, r_shoulder_roll: -0.2363, r_elbow: 1.9796, l_hip_yaw: -0.0462,
    l_hip_roll: -0.0174, l_hip_pitch: 0.5757, l_knee: 0.7479, l_ankle_pitch: 0.4291, l_ankle_roll: 0.0339, r_hip_yaw: -0.0215, r_hip_roll: 0.0768, r_hip_pitch: 0.7822, r_knee: 0.4825, r_ankle_pitch: -0.0421,
    r_ankle_roll: -0.0634}
- beat: 15.25
  pose: {head_pan: -0.0653, head_tilt: -0.1537, l_shoulder_pitch: 0.6964, l_shoulder_roll: 0.4845, l_elbow: 1.6506, r_shoulder_pitch: 1.7225, r_shoulder_roll: -0.2347, r_elbow: 1.9833, l_hip_yaw: -0.0465,
    l_hip_roll: -0.0187, l_hip_pitch: 0.5789, l_knee: 0.7472, l_ankle_pitch: 0.4276, l_ankle_roll: 0.0344, r_hip_yaw: -0.0215, r_hip_roll: 0.0753, r_hip_pitch: 0.7853, r_knee: 0.4816, r_ankle_pitch: -0.0437,
    r_ankle_roll: -0.063}
- beat: 15.375
  pose: {head_pan: -0.064, head_tilt: -0.151, l_shoulder_pitch: 0.691, l_shoulder_roll: 0.4808, l_elbow: 1.6518, r_shoulder_pitch: 1.7241, r_shoulder_roll: -0.2338, r_elbow: 1.9891, l_hip_yaw: -0.0461,
    l_hip_roll: -0.0233, l_hip_pitch: 0.5804, l_knee: 0.7439, l_ankle_pitch: 0.4251, l_ankle_roll: 0.036, r_hip_yaw: -0.0209, r_hip_roll: 0.0708, r_hip_pitch: 0.789, r_knee: 0.4819, r_ankle_pitch: -0.0449,
    r_ankle_roll: -0.0613}
- beat: 15.5
  pose: {head_pan: -0.0632, head_tilt: -0.1498, l_shoulder_pitch: 0.6896, l_shoulder_roll: 0.4751, l_elbow: 1.6488, r_shoulder_pitch: 1.7237, r_shoulder_roll: -0.2353, r_elbow: 1.9911, l_hip_yaw: -0.0465,
    l_hip_roll: -0.0306, l_hip_pitch: 0.5789, l_knee: 0.7373, l_ankle_pitch: 0.4214, l_ankle_roll: 0.0387, r_hip_yaw: -0.0211, r_hip_roll: 0.0634, r_hip_pitch: 0.7925, r_knee: 0.4843, r_ankle_pitch: -0.0447,
    r_ankle_roll: -0.0586}
- beat: 15.625
  pose: {head_pan: -0.0625, head_tilt: -0.1497, l_shoulder_pitch: 0.6922, l_shoulder_roll: 0.4688, l_elbow: 1.6479, r_shoulder_pitch: 1.7241, r_shoulder_roll: -0.2384, r_elbow: 1.9883, l_hip_yaw: -0.0488,
    l_hip_roll: -0.038, l_hip_pitch: 0.5728, l_knee: 0.729, l_ankle_pitch: 0.4178, l_ankle_roll: 0.0414, r_hip_yaw: -0.0236, r_hip_roll: 0.056, r_hip_pitch: 0.7929, r_knee: 0.4895, r_ankle_pitch: -0.0416,
    r_ankle_roll: -0.0559}
- beat: 15.75
  pose: {head_pan: -0.0628, head_tilt: -0.1506, l_shoulder_pitch: 0.6962, l_shoulder_roll: 0.4669, l_elbow: 1.6486, r_shoulder_pitch: 1.7225, r_shoulder_roll: -0.2405, r_elbow: 1.985, l_hip_yaw: -0.0499,
    l_hip_roll: -0.0397, l_hip_pitch: 0.5624, l_knee: 0.7251, l_ankle_pitch: 0.4185, l_ankle_roll: 0.042, r_hip_yaw: -0.0253, r_hip_roll: 0.0544, r_hip_pitch: 0.787, r_knee: 0.495, r_ankle_pitch: -0.036,
    r_ankle_roll: -0.0552}
- beat: 15.875
  pose: {head_pan: -0.0632, head_tilt: -0.1516, l_shoulder_pitch: 0.7002, l_shoulder_roll: 0.4686, l_elbow: 1.6477, r_shoulder_pitch: 1.7201, r_shoulder_roll: -0.2415, r_elbow: 1.9826, l_hip_yaw: -0.05,
    l_hip_roll: -0.0378, l_hip_pitch: 0.5539, l_knee: 0.7251, l_ankle_pitch: 0.4212, l_ankle_roll: 0.0413, r_hip_yaw: -0.0259, r_hip_roll: 0.0565, r_hip_pitch: 0.78, r_knee: 0.4984, r_ankle_pitch: -0.0313,
    r_ankle_roll: -0.056}
- beat: 16
  pose: {head_pan: -0.0635, head_tilt: -0.1521, l_shoulder_pitch: 0.703, l_shoulder_roll: 0.4703, l_elbow: 1.6467, r_shoulder_pitch: 1.7185, r_shoulder_roll: -0.2419, r_elbow: 1.9812, l_hip_yaw: -0.05,
    l_hip_roll: -0.0359, l_hip_pitch: 0.5488, l_knee: 0.7257, l_ankle_pitch: 0.4233, l_ankle_roll: 0.0406, r_hip_yaw: -0.0262, r_hip_roll: 0.0584, r_hip_pitch: 0.7755, r_knee: 0.5003, r_ankle_pitch: -0.0285,
    r_ankle_roll: -0.0566}
