# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_049_052
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 49-52, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.1099, head_tilt: -0.0536, l_shoulder_pitch: 0.5709, l_shoulder_roll: 0.1274, l_elbow: 1.1144, r_shoulder_pitch: 0.8291, r_shoulder_roll: -0.4101, r_elbow: 1.8683, l_hip_yaw: 0.0905,
    l_hip_roll: 0.107, l_hip_pitch: 0.8378, l_knee: 0.9939, l_ankle_pitch: 0.5197, l_ankle_roll: -0.0005, r_hip_yaw: 0.1248, r_hip_roll: 0.1954, r_hip_pitch: 0.8917, r_knee: 0.3578, r_ankle_pitch: -0.1651,
    r_ankle_roll: -0.0952}
- beat: 0.125
  pose: {head_pan: -0.11, head_tilt: -0.0561, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1169, l_elbow: 1.1148, r_shoulder_pitch: 0.8247, r_shoulder_roll: -0.4178, r_elbow: 1.871, l_hip_yaw: 0.0845, l_hip_roll: 0.1109,
    l_hip_pitch: 0.836, l_knee: 0.9923, l_ankle_pitch: 0.5185, l_ankle_roll: -0.0017, r_hip_yaw: 0.1186, r_hip_roll: 0.1993, r_hip_pitch: 0.8888, r_knee: 0.3588, r_ankle_pitch: -0.1626, r_ankle_roll: -0.0963}
- beat: 0.25
  pose: {head_pan: -0.1097, head_tilt: -0.0579, l_shoulder_pitch: 0.5658, l_shoulder_roll: 0.1019, l_elbow: 1.1188, r_shoulder_pitch: 0.8258, r_shoulder_roll: -0.4294, r_elbow: 1.8728, l_hip_yaw: 0.0779,
    l_hip_roll: 0.1097, l_hip_pitch: 0.8265, l_knee: 0.9851, l_ankle_pitch: 0.5162, l_ankle_roll: -0.0009, r_hip_yaw: 0.1117, r_hip_roll: 0.1984, r_hip_pitch: 0.8828, r_knee: 0.3622, r_ankle_pitch: -0.1578,
    r_ankle_roll: -0.0956}
- beat: 0.375
  pose: {head_pan: -0.1096, head_tilt: -0.059, l_shoulder_pitch: 0.5569, l_shoulder_roll: 0.0871, l_elbow: 1.125, r_shoulder_pitch: 0.829, r_shoulder_roll: -0.4395, r_elbow: 1.8728, l_hip_yaw: 0.0727, l_hip_roll: 0.1059,
    l_hip_pitch: 0.8155, l_knee: 0.9765, l_ankle_pitch: 0.5139, l_ankle_roll: 0.0009, r_hip_yaw: 0.1061, r_hip_roll: 0.195, r_hip_pitch: 0.8769, r_knee: 0.3659, r_ankle_pitch: -0.1531, r_ankle_roll: -0.0941}
- beat: 0.5
  pose: {head_pan: -0.1102, head_tilt: -0.0604, l_shoulder_pitch: 0.5474, l_shoulder_roll: 0.0762, l_elbow: 1.1289, r_shoulder_pitch: 0.828, r_shoulder_roll: -0.4461, r_elbow: 1.8716, l_hip_yaw: 0.069,
    l_hip_roll: 0.1026, l_hip_pitch: 0.8072, l_knee: 0.9698, l_ankle_pitch: 0.5121, l_ankle_roll: 0.0024, r_hip_yaw: 0.1022, r_hip_roll: 0.192, r_hip_pitch: 0.8726, r_knee: 0.3687, r_ankle_pitch: -0.1496,
    r_ankle_roll: -0.0928}
- beat: 0.625
  pose: {head_pan: -0.1115, head_tilt: -0.0621, l_shoulder_pitch: 0.5396, l_shoulder_roll: 0.0685, l_elbow: 1.129, r_shoulder_pitch: 0.8231, r_shoulder_roll: -0.4513, r_elbow: 1.8712, l_hip_yaw: 0.0655,
    l_hip_roll: 0.1012, l_hip_pitch: 0.8022, l_knee: 0.9653, l_ankle_pitch: 0.5106, l_ankle_roll: 0.0031, r_hip_yaw: 0.0985, r_hip_roll: 0.1907, r_hip_pitch: 0.8698, r_knee: 0.3705, r_ankle_pitch: -0.1471,
    r_ankle_roll: -0.0922}
- beat: 0.75
  pose: {head_pan: -0.1133, head_tilt: -0.0644, l_shoulder_pitch: 0.5334, l_shoulder_roll: 0.064, l_elbow: 1.1256, r_shoulder_pitch: 0.8206, r_shoulder_roll: -0.4567, r_elbow: 1.8718, l_hip_yaw: 0.0618,
    l_hip_roll: 0.1015, l_hip_pitch: 0.7989, l_knee: 0.9623, l_ankle_pitch: 0.5094, l_ankle_roll: 0.0031, r_hip_yaw: 0.0947, r_hip_roll: 0.1911, r_hip_pitch: 0.8675, r_knee: 0.3718, r_ankle_pitch: -0.1449,
    r_ankle_roll: -0.0922}
- beat: 0.875
  pose: {head_pan: -0.1154, head_tilt: -0.0678, l_shoulder_pitch: 0.5285, l_shoulder_roll: 0.0621, l_elbow: 1.1191, r_shoulder_pitch: 0.8272, r_shoulder_roll: -0.4609, r_elbow: 1.8707, l_hip_yaw: 0.0581,
    l_hip_roll: 0.1018, l_hip_pitch: 0.7941, l_knee: 0.959, l_ankle_pitch: 0.5084, l_ankle_roll: 0.0031, r_hip_yaw: 0.0908, r_hip_roll: 0.1915, r_hip_pitch: 0.8641, r_knee: 0.3736, r_ankle_pitch: -0.1423,
    r_ankle_roll: -0.0923}
- beat: 1
  pose: {head_pan: -0.1181, head_tilt: -0.0736, l_shoulder_pitch: 0.5255, l_shoulder_roll: 0.0649, l_elbow: 1.1091, r_shoulder_pitch: 0.8513, r_shoulder_roll: -0.459, r_elbow: 1.8653, l_hip_yaw: 0.0554,
    l_hip_roll: 0.1008, l_hip_pitch: 0.7848, l_knee: 0.9544, l_ankle_pitch: 0.5079, l_ankle_roll: 0.0033, r_hip_yaw: 0.0876, r_hip_roll: 0.1907, r_hip_pitch: 0.8581, r_knee: 0.3767, r_ankle_pitch: -0.1383,
    r_ankle_roll: -0.0921}
- beat: 1.125
  pose: {head_pan: -0.1216, head_tilt: -0.0808, l_shoulder_pitch: 0.5258, l_shoulder_roll: 0.0735, l_elbow: 1.0993, r_shoulder_pitch: 0.8908, r_shoulder_roll: -0.448, r_elbow: 1.8566, l_hip_yaw: 0.0542,
    l_hip_roll: 0.0986, l_hip_pitch: 0.7723, l_knee: 0.9489, l_ankle_pitch: 0.508, l_ankle_roll: 0.0038, r_hip_yaw: 0.0858, r_hip_roll: 0.1888, r_hip_pitch: 0.8506, r_knee: 0.3808, r_ankle_pitch: -0.1338,
    r_ankle_roll: -0.0916}
- beat: 1.25
  pose: {head_pan: -0.1247, head_tilt: -0.087, l_shoulder_pitch: 0.5327, l_shoulder_roll: 0.0875, l_elbow: 1.0965, r_shoulder_pitch: 0.9419, r_shoulder_roll: -0.4257, r_elbow: 1.8472, l_hip_yaw: 0.0547,
    l_hip_roll: 0.0937, l_hip_pitch: 0.7595, l_knee: 0.9425, l_ankle_pitch: 0.5077, l_ankle_roll: 0.0051, r_hip_yaw: 0.0857, r_hip_roll: 0.1842, r_hip_pitch: 0.8441, r_knee: 0.3849, r_ankle_pitch: -0.1301,
    r_ankle_roll: -0.0905}
- beat: 1.375
  pose: {head_pan: -0.1263, head_tilt: -0.0908, l_shoulder_pitch: 0.5451, l_shoulder_roll: 0.1043, l_elbow: 1.1051, r_shoulder_pitch: 0.9971, r_shoulder_roll: -0.3967, r_elbow: 1.8401, l_hip_yaw: 0.0568,
    l_hip_roll: 0.0855, l_hip_pitch: 0.7494, l_knee: 0.9354, l_ankle_pitch: 0.5062, l_ankle_roll: 0.0073, r_hip_yaw: 0.0874, r_hip_roll: 0.1764, r_hip_pitch: 0.8409, r_knee: 0.3883, r_ankle_pitch: -0.1284,
    r_ankle_roll: -0.0885}
- beat: 1.5
  pose: {head_pan: -0.1257, head_tilt: -0.0923, l_shoulder_pitch: 0.5618, l_shoulder_roll: 0.1269, l_elbow: 1.1257, r_shoulder_pitch: 1.0574, r_shoulder_roll: -0.363, r_elbow: 1.8364, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0741, l_hip_pitch: 0.7436, l_knee: 0.9287, l_ankle_pitch: 0.5038, l_ankle_roll: 0.0106, r_hip_yaw: 0.0921, r_hip_roll: 0.1653, r_hip_pitch: 0.842, r_knee: 0.3901, r_ankle_pitch: -0.1295,
    r_ankle_roll: -0.0855}
- beat: 1.625
  pose: {head_pan: -0.1225, head_tilt: -0.094, l_shoulder_pitch: 0.5837, l_shoulder_roll: 0.1596, l_elbow: 1.15, r_shoulder_pitch: 1.1265, r_shoulder_roll: -0.3259, r_elbow: 1.8352, l_hip_yaw: 0.0693, l_hip_roll: 0.0603,
    l_hip_pitch: 0.7392, l_knee: 0.9221, l_ankle_pitch: 0.5014, l_ankle_roll: 0.0145, r_hip_yaw: 0.0998, r_hip_roll: 0.1519, r_hip_pitch: 0.8453, r_knee: 0.3914, r_ankle_pitch: -0.1322, r_ankle_roll: -0.0819}
- beat: 1.75
  pose: {head_pan: -0.1169, head_tilt: -0.0998, l_shoulder_pitch: 0.615, l_shoulder_roll: 0.2044, l_elbow: 1.1711, r_shoulder_pitch: 1.2087, r_shoulder_roll: -0.2899, r_elbow: 1.8406, l_hip_yaw: 0.0788,
    l_hip_roll: 0.0446, l_hip_pitch: 0.7316, l_knee: 0.914, l_ankle_pitch: 0.4992, l_ankle_roll: 0.0189, r_hip_yaw: 0.1091, r_hip_roll: 0.1364, r_hip_pitch: 0.8476, r_knee: 0.3937, r_ankle_pitch: -0.1343,
    r_ankle_roll: -0.0777}
- beat: 1.875
  pose: {head_pan: -0.1096, head_tilt: -0.1119, l_shoulder_pitch: 0.6592, l_shoulder_roll: 0.2589, l_elbow: 1.1911, r_shoulder_pitch: 1.3061, r_shoulder_roll: -0.2612, r_elbow: 1.8598, l_hip_yaw: 0.0878,
    l_hip_roll: 0.0272, l_hip_pitch: 0.719, l_knee: 0.9024, l_ankle_pitch: 0.4965, l_ankle_roll: 0.0238, r_hip_yaw: 0.1178, r_hip_roll: 0.1191, r_hip_pitch: 0.8476, r_knee: 0.398, r_ankle_pitch: -0.1343,
    r_ankle_roll: -0.0729}
- beat: 2
  pose: {head_pan: -0.1015, head_tilt: -0.128, l_shoulder_pitch: 0.7191, l_shoulder_roll: 0.3196, l_elbow: 1.217, r_shoulder_pitch: 1.4143, r_shoulder_roll: -0.2417, r_elbow: 1.8885, l_hip_yaw: 0.095, l_hip_roll: 0.0082,
    l_hip_pitch: 0.7025, l_knee: 0.887, l_ankle_pitch: 0.4924, l_ankle_roll: 0.0292, r_hip_yaw: 0.1244, r_hip_roll: 0.1004, r_hip_pitch: 0.8461, r_knee: 0.4041, r_ankle_pitch: -0.1324, r_ankle_roll: -0.0675}
- beat: 2.125
  pose: {head_pan: -0.094, head_tilt: -0.1432, l_shoulder_pitch: 0.7928, l_shoulder_roll: 0.3819, l_elbow: 1.2511, r_shoulder_pitch: 1.5168, r_shoulder_roll: -0.2289, r_elbow: 1.9099, l_hip_yaw: 0.0997,
    l_hip_roll: -0.0113, l_hip_pitch: 0.6841, l_knee: 0.8686, l_ankle_pitch: 0.4869, l_ankle_roll: 0.035, r_hip_yaw: 0.1285, r_hip_roll: 0.0809, r_hip_pitch: 0.8439, r_knee: 0.4115, r_ankle_pitch: -0.129,
    r_ankle_roll: -0.0617}
- beat: 2.25
  pose: {head_pan: -0.0877, head_tilt: -0.1552, l_shoulder_pitch: 0.8703, l_shoulder_roll: 0.4401, l_elbow: 1.2917, r_shoulder_pitch: 1.5985, r_shoulder_roll: -0.2197, r_elbow: 1.9183, l_hip_yaw: 0.1021,
    l_hip_roll: -0.0306, l_hip_pitch: 0.6639, l_knee: 0.8483, l_ankle_pitch: 0.4805, l_ankle_roll: 0.0408, r_hip_yaw: 0.1303, r_hip_roll: 0.0618, r_hip_pitch: 0.8408, r_knee: 0.4204, r_ankle_pitch: -0.1238,
    r_ankle_roll: -0.0558}
- beat: 2.375
  pose: {head_pan: -0.0827, head_tilt: -0.1649, l_shoulder_pitch: 0.9371, l_shoulder_roll: 0.4879, l_elbow: 1.3423, r_shoulder_pitch: 1.657, r_shoulder_roll: -0.2137, r_elbow: 1.9187, l_hip_yaw: 0.1024,
    l_hip_roll: -0.0479, l_hip_pitch: 0.6415, l_knee: 0.8268, l_ankle_pitch: 0.4741, l_ankle_roll: 0.0462, r_hip_yaw: 0.1298, r_hip_roll: 0.0446, r_hip_pitch: 0.8359, r_knee: 0.4309, r_ankle_pitch: -0.1163,
    r_ankle_roll: -0.0502}
- beat: 2.5
  pose: {head_pan: -0.0787, head_tilt: -0.1735, l_shoulder_pitch: 0.9818, l_shoulder_roll: 0.521, l_elbow: 1.4053, r_shoulder_pitch: 1.6982, r_shoulder_roll: -0.2112, r_elbow: 1.9167, l_hip_yaw: 0.1008,
    l_hip_roll: -0.0619, l_hip_pitch: 0.6181, l_knee: 0.8062, l_ankle_pitch: 0.4685, l_ankle_roll: 0.0507, r_hip_yaw: 0.1275, r_hip_roll: 0.0306, r_hip_pitch: 0.8292, r_knee: 0.4423, r_ankle_pitch: -0.1069,
    r_ankle_roll: -0.0456}
- beat: 2.625
  pose: {head_pan: -0.0758, head_tilt: -0.1801, l_shoulder_pitch: 0.9978, l_shoulder_roll: 0.5352, l_elbow: 1.4742, r_shoulder_pitch: 1.7234, r_shoulder_roll: -0.2131, r_elbow: 1.9153, l_hip_yaw: 0.0974,
    l_hip_roll: -0.0707, l_hip_pitch: 0.5957, l_knee: 0.7888, l_ankle_pitch: 0.4646, l_ankle_roll: 0.0537, r_hip_yaw: 0.1232, r_hip_roll: 0.022, r_hip_pitch: 0.8206, r_knee: 0.4535, r_ankle_pitch: -0.0962,
    r_ankle_roll: -0.0425}
- beat: 2.75
  pose: {head_pan: -0.0736, head_tilt: -0.1847, l_shoulder_pitch: 0.9992, l_shoulder_roll: 0.5372, l_elbow: 1.5306, r_shoulder_pitch: 1.7386, r_shoulder_roll: -0.2182, r_elbow: 1.9151, l_hip_yaw: 0.0926,
    l_hip_roll: -0.0737, l_hip_pitch: 0.5766, l_knee: 0.7766, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0549, r_hip_yaw: 0.1176, r_hip_roll: 0.0192, r_hip_pitch: 0.8112, r_knee: 0.4631, r_ankle_pitch: -0.086,
    r_ankle_roll: -0.0414}
- beat: 2.875
  pose: {head_pan: -0.0721, head_tilt: -0.1871, l_shoulder_pitch: 1.0019, l_shoulder_roll: 0.533, l_elbow: 1.5549, r_shoulder_pitch: 1.7453, r_shoulder_roll: -0.2247, r_elbow: 1.9152, l_hip_yaw: 0.0864,
    l_hip_roll: -0.07, l_hip_pitch: 0.5649, l_knee: 0.772, l_ankle_pitch: 0.4629, l_ankle_roll: 0.0536, r_hip_yaw: 0.1108, r_hip_roll: 0.0233, r_hip_pitch: 0.8022, r_knee: 0.4688, r_ankle_pitch: -0.0782,
    r_ankle_roll: -0.0428}
- beat: 3
  pose: {head_pan: -0.0713, head_tilt: -0.1879, l_shoulder_pitch: 1.0133, l_shoulder_roll: 0.5279, l_elbow: 1.5533, r_shoulder_pitch: 1.7471, r_shoulder_roll: -0.2292, r_elbow: 1.915, l_hip_yaw: 0.0797,
    l_hip_roll: -0.0626, l_hip_pitch: 0.561, l_knee: 0.773, l_ankle_pitch: 0.4638, l_ankle_roll: 0.0511, r_hip_yaw: 0.1038, r_hip_roll: 0.031, r_hip_pitch: 0.7959, r_knee: 0.4705, r_ankle_pitch: -0.074,
    r_ankle_roll: -0.0456}
- beat: 3.125
  pose: {head_pan: -0.0715, head_tilt: -0.1871, l_shoulder_pitch: 1.0308, l_shoulder_roll: 0.5201, l_elbow: 1.5342, r_shoulder_pitch: 1.7464, r_shoulder_roll: -0.2307, r_elbow: 1.9156, l_hip_yaw: 0.0728,
    l_hip_roll: -0.0544, l_hip_pitch: 0.5641, l_knee: 0.7774, l_ankle_pitch: 0.4644, l_ankle_roll: 0.0481, r_hip_yaw: 0.0969, r_hip_roll: 0.0395, r_hip_pitch: 0.7931, r_knee: 0.469, r_ankle_pitch: -0.0731,
    r_ankle_roll: -0.0488}
- beat: 3.25
  pose: {head_pan: -0.0724, head_tilt: -0.1861, l_shoulder_pitch: 1.0477, l_shoulder_roll: 0.5077, l_elbow: 1.5113, r_shoulder_pitch: 1.7469, r_shoulder_roll: -0.2323, r_elbow: 1.9179, l_hip_yaw: 0.0654,
    l_hip_roll: -0.0478, l_hip_pitch: 0.5675, l_knee: 0.7805, l_ankle_pitch: 0.4641, l_ankle_roll: 0.0458, r_hip_yaw: 0.0895, r_hip_roll: 0.0463, r_hip_pitch: 0.7913, r_knee: 0.4679, r_ankle_pitch: -0.0723,
    r_ankle_roll: -0.0513}
- beat: 3.375
  pose: {head_pan: -0.0739, head_tilt: -0.1855, l_shoulder_pitch: 1.0605, l_shoulder_roll: 0.4936, l_elbow: 1.4927, r_shoulder_pitch: 1.7502, r_shoulder_roll: -0.2349, r_elbow: 1.9212, l_hip_yaw: 0.0574,
    l_hip_roll: -0.0443, l_hip_pitch: 0.5675, l_knee: 0.7798, l_ankle_pitch: 0.4625, l_ankle_roll: 0.0447, r_hip_yaw: 0.0815, r_hip_roll: 0.0501, r_hip_pitch: 0.7892, r_knee: 0.469, r_ankle_pitch: -0.07,
    r_ankle_roll: -0.0527}
- beat: 3.5
  pose: {head_pan: -0.0751, head_tilt: -0.1852, l_shoulder_pitch: 1.0682, l_shoulder_roll: 0.4839, l_elbow: 1.4827, r_shoulder_pitch: 1.7538, r_shoulder_roll: -0.236, r_elbow: 1.9231, l_hip_yaw: 0.0508,
    l_hip_roll: -0.0439, l_hip_pitch: 0.5646, l_knee: 0.7763, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0446, r_hip_yaw: 0.0748, r_hip_roll: 0.0506, r_hip_pitch: 0.7871, r_knee: 0.4717, r_ankle_pitch: -0.0668,
    r_ankle_roll: -0.0529}
- beat: 3.625
  pose: {head_pan: -0.0754, head_tilt: -0.1853, l_shoulder_pitch: 1.0698, l_shoulder_roll: 0.4808, l_elbow: 1.4805, r_shoulder_pitch: 1.755, r_shoulder_roll: -0.2357, r_elbow: 1.924, l_hip_yaw: 0.0471,
    l_hip_roll: -0.0465, l_hip_pitch: 0.5581, l_knee: 0.7705, l_ankle_pitch: 0.4582, l_ankle_roll: 0.0455, r_hip_yaw: 0.0709, r_hip_roll: 0.0481, r_hip_pitch: 0.7846, r_knee: 0.476, r_ankle_pitch: -0.0628,
    r_ankle_roll: -0.052}
- beat: 3.75
  pose: {head_pan: -0.075, head_tilt: -0.1852, l_shoulder_pitch: 1.0669, l_shoulder_roll: 0.4807, l_elbow: 1.481, r_shoulder_pitch: 1.7552, r_shoulder_roll: -0.238, r_elbow: 1.927, l_hip_yaw: 0.0451, l_hip_roll: -0.0514,
    l_hip_pitch: 0.5485, l_knee: 0.7627, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0472, r_hip_yaw: 0.0685, r_hip_roll: 0.0433, r_hip_pitch: 0.7815, r_knee: 0.4819, r_ankle_pitch: -0.0577, r_ankle_roll: -0.0503}
- beat: 3.875
  pose: {head_pan: -0.0742, head_tilt: -0.1848, l_shoulder_pitch: 1.0614, l_shoulder_roll: 0.4808, l_elbow: 1.4811, r_shoulder_pitch: 1.7555, r_shoulder_roll: -0.2448, r_elbow: 1.9318, l_hip_yaw: 0.0434,
    l_hip_roll: -0.0583, l_hip_pitch: 0.5366, l_knee: 0.7528, l_ankle_pitch: 0.4536, l_ankle_roll: 0.0496, r_hip_yaw: 0.0663, r_hip_roll: 0.0364, r_hip_pitch: 0.7783, r_knee: 0.4894, r_ankle_pitch: -0.0516,
    r_ankle_roll: -0.0478}
- beat: 4
  pose: {head_pan: -0.0731, head_tilt: -0.1836, l_shoulder_pitch: 1.056, l_shoulder_roll: 0.4796, l_elbow: 1.4791, r_shoulder_pitch: 1.7549, r_shoulder_roll: -0.2535, r_elbow: 1.9346, l_hip_yaw: 0.0415,
    l_hip_roll: -0.0662, l_hip_pitch: 0.5241, l_knee: 0.7419, l_ankle_pitch: 0.4506, l_ankle_roll: 0.0525, r_hip_yaw: 0.0639, r_hip_roll: 0.0285, r_hip_pitch: 0.7752, r_knee: 0.4977, r_ankle_pitch: -0.0451,
    r_ankle_roll: -0.0448}
- beat: 4.125
  pose: {head_pan: -0.0713, head_tilt: -0.1807, l_shoulder_pitch: 1.0529, l_shoulder_roll: 0.4763, l_elbow: 1.4748, r_shoulder_pitch: 1.7521, r_shoulder_roll: -0.2616, r_elbow: 1.9331, l_hip_yaw: 0.04,
    l_hip_roll: -0.0745, l_hip_pitch: 0.5117, l_knee: 0.7311, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0555, r_hip_yaw: 0.062, r_hip_roll: 0.0203, r_hip_pitch: 0.7725, r_knee: 0.5062, r_ankle_pitch: -0.0387,
    r_ankle_roll: -0.0417}
- beat: 4.25
  pose: {head_pan: -0.0689, head_tilt: -0.1762, l_shoulder_pitch: 1.0522, l_shoulder_roll: 0.4712, l_elbow: 1.471, r_shoulder_pitch: 1.7482, r_shoulder_roll: -0.2684, r_elbow: 1.9292, l_hip_yaw: 0.0405,
    l_hip_roll: -0.0828, l_hip_pitch: 0.4999, l_knee: 0.7214, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0586, r_hip_yaw: 0.062, r_hip_roll: 0.0119, r_hip_pitch: 0.7703, r_knee: 0.5142, r_ankle_pitch: -0.0331,
    r_ankle_roll: -0.0385}
- beat: 4.375
  pose: {head_pan: -0.0672, head_tilt: -0.172, l_shoulder_pitch: 1.0527, l_shoulder_roll: 0.4661, l_elbow: 1.4708, r_shoulder_pitch: 1.7437, r_shoulder_roll: -0.2724, r_elbow: 1.9253, l_hip_yaw: 0.0452,
    l_hip_roll: -0.0899, l_hip_pitch: 0.4898, l_knee: 0.715, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0612, r_hip_yaw: 0.0663, r_hip_roll: 0.0047, r_hip_pitch: 0.7685, r_knee: 0.52, r_ankle_pitch: -0.0294,
    r_ankle_roll: -0.0357}
- beat: 4.5
  pose: {head_pan: -0.0676, head_tilt: -0.1698, l_shoulder_pitch: 1.0543, l_shoulder_roll: 0.464, l_elbow: 1.4751, r_shoulder_pitch: 1.7378, r_shoulder_roll: -0.2727, r_elbow: 1.9221, l_hip_yaw: 0.0562,
    l_hip_roll: -0.0935, l_hip_pitch: 0.4836, l_knee: 0.7148, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0627, r_hip_yaw: 0.077, r_hip_roll: 0.0008, r_hip_pitch: 0.767, r_knee: 0.5213, r_ankle_pitch: -0.0294,
    r_ankle_roll: -0.034}
- beat: 4.625
  pose: {head_pan: -0.0702, head_tilt: -0.1696, l_shoulder_pitch: 1.0576, l_shoulder_roll: 0.4668, l_elbow: 1.4824, r_shoulder_pitch: 1.7317, r_shoulder_roll: -0.2704, r_elbow: 1.92, l_hip_yaw: 0.0726,
    l_hip_roll: -0.093, l_hip_pitch: 0.484, l_knee: 0.722, l_ankle_pitch: 0.455, l_ankle_roll: 0.0626, r_hip_yaw: 0.0932, r_hip_roll: 0.001, r_hip_pitch: 0.7672, r_knee: 0.5167, r_ankle_pitch: -0.0344,
    r_ankle_roll: -0.0336}
- beat: 4.75
  pose: {head_pan: -0.0738, head_tilt: -0.1707, l_shoulder_pitch: 1.0622, l_shoulder_roll: 0.4731, l_elbow: 1.4907, r_shoulder_pitch: 1.7287, r_shoulder_roll: -0.2669, r_elbow: 1.9191, l_hip_yaw: 0.0924,
    l_hip_roll: -0.0903, l_hip_pitch: 0.4934, l_knee: 0.7353, l_ankle_pitch: 0.4631, l_ankle_roll: 0.0618, r_hip_yaw: 0.1134, r_hip_roll: 0.0031, r_hip_pitch: 0.7713, r_knee: 0.5062, r_ankle_pitch: -0.045,
    r_ankle_roll: -0.0339}
- beat: 4.875
  pose: {head_pan: -0.0763, head_tilt: -0.1718, l_shoulder_pitch: 1.0656, l_shoulder_roll: 0.4791, l_elbow: 1.4965, r_shoulder_pitch: 1.7306, r_shoulder_roll: -0.2625, r_elbow: 1.9183, l_hip_yaw: 0.1127,
    l_hip_roll: -0.0895, l_hip_pitch: 0.5082, l_knee: 0.7498, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0616, r_hip_yaw: 0.1342, r_hip_roll: 0.0031, r_hip_pitch: 0.7796, r_knee: 0.4935, r_ankle_pitch: -0.0584,
    r_ankle_roll: -0.0335}
- beat: 5
  pose: {head_pan: -0.0772, head_tilt: -0.1726, l_shoulder_pitch: 1.0648, l_shoulder_roll: 0.4812, l_elbow: 1.4953, r_shoulder_pitch: 1.7345, r_shoulder_roll: -0.2571, r_elbow: 1.9164, l_hip_yaw: 0.1314,
    l_hip_roll: -0.093, l_hip_pitch: 0.5233, l_knee: 0.761, l_ankle_pitch: 0.4749, l_ankle_roll: 0.0629, r_hip_yaw: 0.1535, r_hip_roll: -0.0014, r_hip_pitch: 0.7903, r_knee: 0.4825, r_ankle_pitch: -0.0716,
    r_ankle_roll: -0.0313}
- beat: 5.125
  pose: {head_pan: -0.0773, head_tilt: -0.1735, l_shoulder_pitch: 1.0588, l_shoulder_roll: 0.4796, l_elbow: 1.4889, r_shoulder_pitch: 1.7343, r_shoulder_roll: -0.2526, r_elbow: 1.9146, l_hip_yaw: 0.1478,
    l_hip_roll: -0.0988, l_hip_pitch: 0.5336, l_knee: 0.7682, l_ankle_pitch: 0.4784, l_ankle_roll: 0.065, r_hip_yaw: 0.1703, r_hip_roll: -0.0082, r_hip_pitch: 0.7993, r_knee: 0.4751, r_ankle_pitch: -0.0817,
    r_ankle_roll: -0.0283}
- beat: 5.25
  pose: {head_pan: -0.0771, head_tilt: -0.1746, l_shoulder_pitch: 1.0461, l_shoulder_roll: 0.4754, l_elbow: 1.4825, r_shoulder_pitch: 1.7282, r_shoulder_roll: -0.2507, r_elbow: 1.9143, l_hip_yaw: 0.1603,
    l_hip_roll: -0.1043, l_hip_pitch: 0.5355, l_knee: 0.7706, l_ankle_pitch: 0.481, l_ankle_roll: 0.067, r_hip_yaw: 0.1828, r_hip_roll: -0.0144, r_hip_pitch: 0.8034, r_knee: 0.4726, r_ankle_pitch: -0.0863,
    r_ankle_roll: -0.0256}
- beat: 5.375
  pose: {head_pan: -0.0768, head_tilt: -0.1753, l_shoulder_pitch: 1.0305, l_shoulder_roll: 0.4711, l_elbow: 1.4807, r_shoulder_pitch: 1.7211, r_shoulder_roll: -0.25, r_elbow: 1.9156, l_hip_yaw: 0.168, l_hip_roll: -0.1073,
    l_hip_pitch: 0.5322, l_knee: 0.7705, l_ankle_pitch: 0.483, l_ankle_roll: 0.0681, r_hip_yaw: 0.1903, r_hip_roll: -0.0179, r_hip_pitch: 0.8034, r_knee: 0.4732, r_ankle_pitch: -0.0868, r_ankle_roll: -0.024}
- beat: 5.5
  pose: {head_pan: -0.0762, head_tilt: -0.1753, l_shoulder_pitch: 1.0142, l_shoulder_roll: 0.4672, l_elbow: 1.4847, r_shoulder_pitch: 1.7181, r_shoulder_roll: -0.247, r_elbow: 1.9174, l_hip_yaw: 0.1682,
    l_hip_roll: -0.1058, l_hip_pitch: 0.5267, l_knee: 0.7692, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0676, r_hip_yaw: 0.1902, r_hip_roll: -0.0164, r_hip_pitch: 0.7998, r_knee: 0.4757, r_ankle_pitch: -0.0839,
    r_ankle_roll: -0.0245}
- beat: 5.625
  pose: {head_pan: -0.0752, head_tilt: -0.1747, l_shoulder_pitch: 0.9972, l_shoulder_roll: 0.4664, l_elbow: 1.4916, r_shoulder_pitch: 1.7207, r_shoulder_roll: -0.2388, r_elbow: 1.918, l_hip_yaw: 0.1623,
    l_hip_roll: -0.1008, l_hip_pitch: 0.5219, l_knee: 0.768, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0657, r_hip_yaw: 0.1841, r_hip_roll: -0.0109, r_hip_pitch: 0.7946, r_knee: 0.4784, r_ankle_pitch: -0.0794,
    r_ankle_roll: -0.0269}
- beat: 5.75
  pose: {head_pan: -0.0743, head_tilt: -0.1737, l_shoulder_pitch: 0.9784, l_shoulder_roll: 0.4726, l_elbow: 1.5002, r_shoulder_pitch: 1.7293, r_shoulder_roll: -0.2241, r_elbow: 1.9181, l_hip_yaw: 0.1513,
    l_hip_roll: -0.0923, l_hip_pitch: 0.5188, l_knee: 0.7678, l_ankle_pitch: 0.4836, l_ankle_roll: 0.0624, r_hip_yaw: 0.173, r_hip_roll: -0.0016, r_hip_pitch: 0.7884, r_knee: 0.4808, r_ankle_pitch: -0.0741,
    r_ankle_roll: -0.0309}
- beat: 5.875
  pose: {head_pan: -0.0741, head_tilt: -0.1718, l_shoulder_pitch: 0.9563, l_shoulder_roll: 0.4857, l_elbow: 1.5113, r_shoulder_pitch: 1.7411, r_shoulder_roll: -0.2063, r_elbow: 1.9196, l_hip_yaw: 0.1369,
    l_hip_roll: -0.0809, l_hip_pitch: 0.5175, l_knee: 0.7689, l_ankle_pitch: 0.483, l_ankle_roll: 0.0579, r_hip_yaw: 0.1585, r_hip_roll: 0.0108, r_hip_pitch: 0.7817, r_knee: 0.4824, r_ankle_pitch: -0.0685,
    r_ankle_roll: -0.0363}
- beat: 6
  pose: {head_pan: -0.0747, head_tilt: -0.1688, l_shoulder_pitch: 0.925, l_shoulder_roll: 0.5037, l_elbow: 1.5289, r_shoulder_pitch: 1.7529, r_shoulder_roll: -0.1876, r_elbow: 1.9221, l_hip_yaw: 0.1182,
    l_hip_roll: -0.0664, l_hip_pitch: 0.5176, l_knee: 0.771, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0521, r_hip_yaw: 0.1398, r_hip_roll: 0.0262, r_hip_pitch: 0.774, r_knee: 0.4836, r_ankle_pitch: -0.0621,
    r_ankle_roll: -0.043}
- beat: 6.125
  pose: {head_pan: -0.0756, head_tilt: -0.1648, l_shoulder_pitch: 0.8816, l_shoulder_roll: 0.5198, l_elbow: 1.5546, r_shoulder_pitch: 1.7626, r_shoulder_roll: -0.1688, r_elbow: 1.9241, l_hip_yaw: 0.0948,
    l_hip_roll: -0.0501, l_hip_pitch: 0.518, l_knee: 0.7727, l_ankle_pitch: 0.4804, l_ankle_roll: 0.0458, r_hip_yaw: 0.1163, r_hip_roll: 0.0435, r_hip_pitch: 0.7652, r_knee: 0.4852, r_ankle_pitch: -0.0544,
    r_ankle_roll: -0.0503}
- beat: 6.25
  pose: {head_pan: -0.0764, head_tilt: -0.1606, l_shoulder_pitch: 0.8298, l_shoulder_roll: 0.5236, l_elbow: 1.5865, r_shoulder_pitch: 1.7681, r_shoulder_roll: -0.1513, r_elbow: 1.9274, l_hip_yaw: 0.0656,
    l_hip_roll: -0.0338, l_hip_pitch: 0.519, l_knee: 0.7725, l_ankle_pitch: 0.4767, l_ankle_roll: 0.0395, r_hip_yaw: 0.0871, r_hip_roll: 0.0606, r_hip_pitch: 0.7564, r_knee: 0.4877, r_ankle_pitch: -0.0453,
    r_ankle_roll: -0.0573}
- beat: 6.375
  pose: {head_pan: -0.078, head_tilt: -0.1573, l_shoulder_pitch: 0.7768, l_shoulder_roll: 0.5112, l_elbow: 1.6186, r_shoulder_pitch: 1.769, r_shoulder_roll: -0.1389, r_elbow: 1.9361, l_hip_yaw: 0.0308,
    l_hip_roll: -0.0189, l_hip_pitch: 0.5224, l_knee: 0.7698, l_ankle_pitch: 0.4698, l_ankle_roll: 0.0339, r_hip_yaw: 0.0523, r_hip_roll: 0.076, r_hip_pitch: 0.7495, r_knee: 0.4904, r_ankle_pitch: -0.036,
    r_ankle_roll: -0.0634}
- beat: 6.5
  pose: {head_pan: -0.0802, head_tilt: -0.1564, l_shoulder_pitch: 0.7275, l_shoulder_roll: 0.4896, l_elbow: 1.6442, r_shoulder_pitch: 1.7677, r_shoulder_roll: -0.1345, r_elbow: 1.9515, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0048, l_hip_pitch: 0.5289, l_knee: 0.7656, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0286, r_hip_yaw: 0.0139, r_hip_roll: 0.09, r_hip_pitch: 0.7447, r_knee: 0.4926, r_ankle_pitch: -0.0274,
    r_ankle_roll: -0.0686}
- beat: 6.625
  pose: {head_pan: -0.0821, head_tilt: -0.1577, l_shoulder_pitch: 0.6875, l_shoulder_roll: 0.4699, l_elbow: 1.6579, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.1382, r_elbow: 1.9694, l_hip_yaw: -0.0474,
    l_hip_roll: 0.01, l_hip_pitch: 0.5367, l_knee: 0.7615, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0229, r_hip_yaw: -0.0257, r_hip_roll: 0.1041, r_hip_pitch: 0.7406, r_knee: 0.4943, r_ankle_pitch: -0.0191,
    r_ankle_roll: -0.0737}
- beat: 6.75
  pose: {head_pan: -0.0827, head_tilt: -0.1602, l_shoulder_pitch: 0.6603, l_shoulder_roll: 0.4581, l_elbow: 1.6594, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.1459, r_elbow: 1.984, l_hip_yaw: -0.086,
    l_hip_roll: 0.0254, l_hip_pitch: 0.5426, l_knee: 0.7578, l_ankle_pitch: 0.4418, l_ankle_roll: 0.0168, r_hip_yaw: -0.0645, r_hip_roll: 0.1184, r_hip_pitch: 0.735, r_knee: 0.4965, r_ankle_pitch: -0.0103,
    r_ankle_roll: -0.0786}
- beat: 6.875
  pose: {head_pan: -0.0821, head_tilt: -0.1622, l_shoulder_pitch: 0.645, l_shoulder_roll: 0.4542, l_elbow: 1.6544, r_shoulder_pitch: 1.7677, r_shoulder_roll: -0.1529, r_elbow: 1.9923, l_hip_yaw: -0.1222,
    l_hip_roll: 0.0403, l_hip_pitch: 0.5445, l_knee: 0.754, l_ankle_pitch: 0.4344, l_ankle_roll: 0.0106, r_hip_yaw: -0.1011, r_hip_roll: 0.1316, r_hip_pitch: 0.7272, r_knee: 0.5003, r_ankle_pitch: -0.0002,
    r_ankle_roll: -0.0831}
- beat: 7
  pose: {head_pan: -0.081, head_tilt: -0.1629, l_shoulder_pitch: 0.6359, l_shoulder_roll: 0.4555, l_elbow: 1.6517, r_shoulder_pitch: 1.7687, r_shoulder_roll: -0.1559, r_elbow: 1.9961, l_hip_yaw: -0.1554,
    l_hip_roll: 0.0543, l_hip_pitch: 0.5437, l_knee: 0.7504, l_ankle_pitch: 0.4285, l_ankle_roll: 0.0046, r_hip_yaw: -0.135, r_hip_roll: 0.1438, r_hip_pitch: 0.7181, r_knee: 0.5046, r_ankle_pitch: 0.0103,
    r_ankle_roll: -0.0871}
- beat: 7.125
  pose: {head_pan: -0.0797, head_tilt: -0.1616, l_shoulder_pitch: 0.6298, l_shoulder_roll: 0.4614, l_elbow: 1.6546, r_shoulder_pitch: 1.7695, r_shoulder_roll: -0.1539, r_elbow: 1.9972, l_hip_yaw: -0.1842,
    l_hip_roll: 0.0673, l_hip_pitch: 0.5422, l_knee: 0.7478, l_ankle_pitch: 0.424, l_ankle_roll: -0.0011, r_hip_yaw: -0.1645, r_hip_roll: 0.1548, r_hip_pitch: 0.7092, r_knee: 0.5085, r_ankle_pitch: 0.0199,
    r_ankle_roll: -0.0907}
- beat: 7.25
  pose: {head_pan: -0.0781, head_tilt: -0.1593, l_shoulder_pitch: 0.6234, l_shoulder_roll: 0.4698, l_elbow: 1.6601, r_shoulder_pitch: 1.7708, r_shoulder_roll: -0.1491, r_elbow: 1.9974, l_hip_yaw: -0.208,
    l_hip_roll: 0.0787, l_hip_pitch: 0.5406, l_knee: 0.7462, l_ankle_pitch: 0.4208, l_ankle_roll: -0.0062, r_hip_yaw: -0.1891, r_hip_roll: 0.1644, r_hip_pitch: 0.7013, r_knee: 0.5116, r_ankle_pitch: 0.028,
    r_ankle_roll: -0.0939}
- beat: 7.375
  pose: {head_pan: -0.0766, head_tilt: -0.1581, l_shoulder_pitch: 0.6152, l_shoulder_roll: 0.4775, l_elbow: 1.6655, r_shoulder_pitch: 1.7737, r_shoulder_roll: -0.1441, r_elbow: 1.9978, l_hip_yaw: -0.2248,
    l_hip_roll: 0.0865, l_hip_pitch: 0.5381, l_knee: 0.7449, l_ankle_pitch: 0.4191, l_ankle_roll: -0.0098, r_hip_yaw: -0.2064, r_hip_roll: 0.1707, r_hip_pitch: 0.6947, r_knee: 0.5145, r_ankle_pitch: 0.0344,
    r_ankle_roll: -0.0959}
- beat: 7.5
  pose: {head_pan: -0.0757, head_tilt: -0.159, l_shoulder_pitch: 0.6063, l_shoulder_roll: 0.4818, l_elbow: 1.6703, r_shoulder_pitch: 1.7768, r_shoulder_roll: -0.1413, r_elbow: 1.9989, l_hip_yaw: -0.2354,
    l_hip_roll: 0.0904, l_hip_pitch: 0.5336, l_knee: 0.7434, l_ankle_pitch: 0.4185, l_ankle_roll: -0.0116, r_hip_yaw: -0.2175, r_hip_roll: 0.1737, r_hip_pitch: 0.6888, r_knee: 0.5177, r_ankle_pitch: 0.04,
    r_ankle_roll: -0.0968}
- beat: 7.625
  pose: {head_pan: -0.0757, head_tilt: -0.1617, l_shoulder_pitch: 0.5977, l_shoulder_roll: 0.4819, l_elbow: 1.6756, r_shoulder_pitch: 1.7776, r_shoulder_roll: -0.1418, r_elbow: 1.9994, l_hip_yaw: -0.239,
    l_hip_roll: 0.0897, l_hip_pitch: 0.5264, l_knee: 0.7417, l_ankle_pitch: 0.4196, l_ankle_roll: -0.0115, r_hip_yaw: -0.2215, r_hip_roll: 0.1728, r_hip_pitch: 0.6833, r_knee: 0.5214, r_ankle_pitch: 0.0448,
    r_ankle_roll: -0.0963}
- beat: 7.75
  pose: {head_pan: -0.076, head_tilt: -0.1647, l_shoulder_pitch: 0.5904, l_shoulder_roll: 0.4796, l_elbow: 1.6817, r_shoulder_pitch: 1.7757, r_shoulder_roll: -0.1439, r_elbow: 1.999, l_hip_yaw: -0.2372,
    l_hip_roll: 0.0861, l_hip_pitch: 0.518, l_knee: 0.7401, l_ankle_pitch: 0.4217, l_ankle_roll: -0.01, r_hip_yaw: -0.2201, r_hip_roll: 0.1695, r_hip_pitch: 0.6785, r_knee: 0.5253, r_ankle_pitch: 0.0485,
    r_ankle_roll: -0.0951}
- beat: 7.875
  pose: {head_pan: -0.0763, head_tilt: -0.1675, l_shoulder_pitch: 0.5869, l_shoulder_roll: 0.4753, l_elbow: 1.6874, r_shoulder_pitch: 1.7712, r_shoulder_roll: -0.1465, r_elbow: 1.9989, l_hip_yaw: -0.2299,
    l_hip_roll: 0.0805, l_hip_pitch: 0.5109, l_knee: 0.7392, l_ankle_pitch: 0.4243, l_ankle_roll: -0.0076, r_hip_yaw: -0.213, r_hip_roll: 0.1648, r_hip_pitch: 0.6761, r_knee: 0.5278, r_ankle_pitch: 0.0499,
    r_ankle_roll: -0.0935}
- beat: 8
  pose: {head_pan: -0.0766, head_tilt: -0.1699, l_shoulder_pitch: 0.5885, l_shoulder_roll: 0.4708, l_elbow: 1.6906, r_shoulder_pitch: 1.7647, r_shoulder_roll: -0.1495, r_elbow: 1.9995, l_hip_yaw: -0.219,
    l_hip_roll: 0.0753, l_hip_pitch: 0.5077, l_knee: 0.7397, l_ankle_pitch: 0.427, l_ankle_roll: -0.0052, r_hip_yaw: -0.2019, r_hip_roll: 0.1606, r_hip_pitch: 0.6767, r_knee: 0.5279, r_ankle_pitch: 0.0482,
    r_ankle_roll: -0.0921}
- beat: 8.125
  pose: {head_pan: -0.0768, head_tilt: -0.1709, l_shoulder_pitch: 0.5948, l_shoulder_roll: 0.4683, l_elbow: 1.6891, r_shoulder_pitch: 1.7587, r_shoulder_roll: -0.1523, r_elbow: 1.9999, l_hip_yaw: -0.2058,
    l_hip_roll: 0.0714, l_hip_pitch: 0.5106, l_knee: 0.7421, l_ankle_pitch: 0.429, l_ankle_roll: -0.0032, r_hip_yaw: -0.1883, r_hip_roll: 0.1578, r_hip_pitch: 0.6814, r_knee: 0.5247, r_ankle_pitch: 0.0427,
    r_ankle_roll: -0.0913}
- beat: 8.25
  pose: {head_pan: -0.0765, head_tilt: -0.1699, l_shoulder_pitch: 0.6019, l_shoulder_roll: 0.467, l_elbow: 1.6848, r_shoulder_pitch: 1.7576, r_shoulder_roll: -0.1543, r_elbow: 1.9995, l_hip_yaw: -0.1922,
    l_hip_roll: 0.0673, l_hip_pitch: 0.5177, l_knee: 0.7443, l_ankle_pitch: 0.4294, l_ankle_roll: -0.0013, r_hip_yaw: -0.174, r_hip_roll: 0.1546, r_hip_pitch: 0.6898, r_knee: 0.5198, r_ankle_pitch: 0.0349,
    r_ankle_roll: -0.0904}
- beat: 8.375
  pose: {head_pan: -0.0755, head_tilt: -0.1676, l_shoulder_pitch: 0.6063, l_shoulder_roll: 0.4643, l_elbow: 1.6815, r_shoulder_pitch: 1.7623, r_shoulder_roll: -0.1543, r_elbow: 1.998, l_hip_yaw: -0.1787,
    l_hip_roll: 0.0606, l_hip_pitch: 0.5256, l_knee: 0.7444, l_ankle_pitch: 0.4283, l_ankle_roll: 0.0016, r_hip_yaw: -0.1597, r_hip_roll: 0.1489, r_hip_pitch: 0.7004, r_knee: 0.5155, r_ankle_pitch: 0.0267,
    r_ankle_roll: -0.0886}
- beat: 8.5
  pose: {head_pan: -0.0747, head_tilt: -0.1657, l_shoulder_pitch: 0.6082, l_shoulder_roll: 0.4604, l_elbow: 1.6807, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.1533, r_elbow: 1.9956, l_hip_yaw: -0.1654,
    l_hip_roll: 0.0521, l_hip_pitch: 0.5312, l_knee: 0.743, l_ankle_pitch: 0.4271, l_ankle_roll: 0.0052, r_hip_yaw: -0.1457, r_hip_roll: 0.1413, r_hip_pitch: 0.7101, r_knee: 0.5126, r_ankle_pitch: 0.0196,
    r_ankle_roll: -0.0862}
- beat: 8.625
  pose: {head_pan: -0.0744, head_tilt: -0.1648, l_shoulder_pitch: 0.6082, l_shoulder_roll: 0.4571, l_elbow: 1.6823, r_shoulder_pitch: 1.7619, r_shoulder_roll: -0.1534, r_elbow: 1.9932, l_hip_yaw: -0.1525,
    l_hip_roll: 0.0439, l_hip_pitch: 0.533, l_knee: 0.7419, l_ankle_pitch: 0.4272, l_ankle_roll: 0.0086, r_hip_yaw: -0.1323, r_hip_roll: 0.1341, r_hip_pitch: 0.7167, r_knee: 0.5111, r_ankle_pitch: 0.0146,
    r_ankle_roll: -0.0837}
- beat: 8.75
  pose: {head_pan: -0.0745, head_tilt: -0.1644, l_shoulder_pitch: 0.6064, l_shoulder_roll: 0.4551, l_elbow: 1.6855, r_shoulder_pitch: 1.7538, r_shoulder_roll: -0.1563, r_elbow: 1.9926, l_hip_yaw: -0.1405,
    l_hip_roll: 0.0372, l_hip_pitch: 0.532, l_knee: 0.7416, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0114, r_hip_yaw: -0.1201, r_hip_roll: 0.1281, r_hip_pitch: 0.7201, r_knee: 0.5105, r_ankle_pitch: 0.0113,
    r_ankle_roll: -0.0817}
- beat: 8.875
  pose: {head_pan: -0.0746, head_tilt: -0.1644, l_shoulder_pitch: 0.6043, l_shoulder_roll: 0.4537, l_elbow: 1.6885, r_shoulder_pitch: 1.7466, r_shoulder_roll: -0.1615, r_elbow: 1.9942, l_hip_yaw: -0.1293,
    l_hip_roll: 0.0328, l_hip_pitch: 0.53, l_knee: 0.7427, l_ankle_pitch: 0.4315, l_ankle_roll: 0.0135, r_hip_yaw: -0.1088, r_hip_roll: 0.1243, r_hip_pitch: 0.7213, r_knee: 0.5099, r_ankle_pitch: 0.009,
    r_ankle_roll: -0.0803}
- beat: 9
  pose: {head_pan: -0.0747, head_tilt: -0.1645, l_shoulder_pitch: 0.6047, l_shoulder_roll: 0.4529, l_elbow: 1.6892, r_shoulder_pitch: 1.7421, r_shoulder_roll: -0.1665, r_elbow: 1.9957, l_hip_yaw: -0.1192,
    l_hip_roll: 0.0316, l_hip_pitch: 0.528, l_knee: 0.7462, l_ankle_pitch: 0.4357, l_ankle_roll: 0.0142, r_hip_yaw: -0.0988, r_hip_roll: 0.1236, r_hip_pitch: 0.7205, r_knee: 0.5086, r_ankle_pitch: 0.0072,
    r_ankle_roll: -0.08}
- beat: 9.125
  pose: {head_pan: -0.0747, head_tilt: -0.1643, l_shoulder_pitch: 0.6083, l_shoulder_roll: 0.4537, l_elbow: 1.6882, r_shoulder_pitch: 1.7413, r_shoulder_roll: -0.1688, r_elbow: 1.9954, l_hip_yaw: -0.1103,
    l_hip_roll: 0.0331, l_hip_pitch: 0.5263, l_knee: 0.7514, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0139, r_hip_yaw: -0.0899, r_hip_roll: 0.1255, r_hip_pitch: 0.7183, r_knee: 0.5067, r_ankle_pitch: 0.0056,
    r_ankle_roll: -0.0807}
- beat: 9.25
  pose: {head_pan: -0.0746, head_tilt: -0.1635, l_shoulder_pitch: 0.6151, l_shoulder_roll: 0.4555, l_elbow: 1.687, r_shoulder_pitch: 1.7447, r_shoulder_roll: -0.1683, r_elbow: 1.9946, l_hip_yaw: -0.1033,
    l_hip_roll: 0.0364, l_hip_pitch: 0.5255, l_knee: 0.7573, l_ankle_pitch: 0.4456, l_ankle_roll: 0.0129, r_hip_yaw: -0.083, r_hip_roll: 0.1291, r_hip_pitch: 0.7158, r_knee: 0.5046, r_ankle_pitch: 0.0043,
    r_ankle_roll: -0.0819}
- beat: 9.375
  pose: {head_pan: -0.0745, head_tilt: -0.1624, l_shoulder_pitch: 0.6234, l_shoulder_roll: 0.4573, l_elbow: 1.6864, r_shoulder_pitch: 1.7492, r_shoulder_roll: -0.166, r_elbow: 1.9945, l_hip_yaw: -0.0984,
    l_hip_roll: 0.0399, l_hip_pitch: 0.5257, l_knee: 0.7625, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0117, r_hip_yaw: -0.0782, r_hip_roll: 0.1327, r_hip_pitch: 0.7139, r_knee: 0.5026, r_ankle_pitch: 0.0031,
    r_ankle_roll: -0.0832}
- beat: 9.5
  pose: {head_pan: -0.0742, head_tilt: -0.1615, l_shoulder_pitch: 0.6313, l_shoulder_roll: 0.4596, l_elbow: 1.6855, r_shoulder_pitch: 1.7516, r_shoulder_roll: -0.1623, r_elbow: 1.9946, l_hip_yaw: -0.0954,
    l_hip_roll: 0.0424, l_hip_pitch: 0.5273, l_knee: 0.7661, l_ankle_pitch: 0.4516, l_ankle_roll: 0.0108, r_hip_yaw: -0.0752, r_hip_roll: 0.1352, r_hip_pitch: 0.7136, r_knee: 0.5006, r_ankle_pitch: 0.0016,
    r_ankle_roll: -0.0842}
- beat: 9.625
  pose: {head_pan: -0.0738, head_tilt: -0.1606, l_shoulder_pitch: 0.6392, l_shoulder_roll: 0.4623, l_elbow: 1.683, r_shoulder_pitch: 1.752, r_shoulder_roll: -0.1588, r_elbow: 1.9939, l_hip_yaw: -0.0934,
    l_hip_roll: 0.0433, l_hip_pitch: 0.5303, l_knee: 0.7682, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0104, r_hip_yaw: -0.073, r_hip_roll: 0.1361, r_hip_pitch: 0.7153, r_knee: 0.4988, r_ankle_pitch: -0.0004,
    r_ankle_roll: -0.0846}
- beat: 9.75
  pose: {head_pan: -0.0732, head_tilt: -0.1598, l_shoulder_pitch: 0.6465, l_shoulder_roll: 0.4619, l_elbow: 1.6787, r_shoulder_pitch: 1.7499, r_shoulder_roll: -0.1575, r_elbow: 1.9917, l_hip_yaw: -0.0921,
    l_hip_roll: 0.0415, l_hip_pitch: 0.5353, l_knee: 0.7679, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0111, r_hip_yaw: -0.0714, r_hip_roll: 0.1344, r_hip_pitch: 0.7199, r_knee: 0.4969, r_ankle_pitch: -0.0035,
    r_ankle_roll: -0.0841}
- beat: 9.875
  pose: {head_pan: -0.0722, head_tilt: -0.1589, l_shoulder_pitch: 0.6498, l_shoulder_roll: 0.4577, l_elbow: 1.6752, r_shoulder_pitch: 1.7458, r_shoulder_roll: -0.1592, r_elbow: 1.9892, l_hip_yaw: -0.0913,
    l_hip_roll: 0.0374, l_hip_pitch: 0.5417, l_knee: 0.7658, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0126, r_hip_yaw: -0.0701, r_hip_roll: 0.1303, r_hip_pitch: 0.7268, r_knee: 0.4951, r_ankle_pitch: -0.0074,
    r_ankle_roll: -0.0827}
- beat: 10
  pose: {head_pan: -0.0714, head_tilt: -0.1581, l_shoulder_pitch: 0.6467, l_shoulder_roll: 0.4531, l_elbow: 1.6743, r_shoulder_pitch: 1.7428, r_shoulder_roll: -0.1652, r_elbow: 1.9887, l_hip_yaw: -0.0906,
    l_hip_roll: 0.0326, l_hip_pitch: 0.5491, l_knee: 0.7631, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0145, r_hip_yaw: -0.0688, r_hip_roll: 0.1255, r_hip_pitch: 0.735, r_knee: 0.4929, r_ankle_pitch: -0.0118,
    r_ankle_roll: -0.0809}
- beat: 10.125
  pose: {head_pan: -0.0712, head_tilt: -0.158, l_shoulder_pitch: 0.6423, l_shoulder_roll: 0.4517, l_elbow: 1.6734, r_shoulder_pitch: 1.7434, r_shoulder_roll: -0.1744, r_elbow: 1.9894, l_hip_yaw: -0.09,
    l_hip_roll: 0.0291, l_hip_pitch: 0.5561, l_knee: 0.7613, l_ankle_pitch: 0.4391, l_ankle_roll: 0.0159, r_hip_yaw: -0.0677, r_hip_roll: 0.122, r_hip_pitch: 0.742, r_knee: 0.4906, r_ankle_pitch: -0.0157,
    r_ankle_roll: -0.0796}
- beat: 10.25
  pose: {head_pan: -0.0713, head_tilt: -0.1587, l_shoulder_pitch: 0.6393, l_shoulder_roll: 0.4537, l_elbow: 1.6714, r_shoulder_pitch: 1.7483, r_shoulder_roll: -0.1846, r_elbow: 1.9893, l_hip_yaw: -0.0898,
    l_hip_roll: 0.0281, l_hip_pitch: 0.5601, l_knee: 0.7611, l_ankle_pitch: 0.4377, l_ankle_roll: 0.0164, r_hip_yaw: -0.0673, r_hip_roll: 0.121, r_hip_pitch: 0.7454, r_knee: 0.4891, r_ankle_pitch: -0.0179,
    r_ankle_roll: -0.0792}
- beat: 10.375
  pose: {head_pan: -0.0715, head_tilt: -0.1595, l_shoulder_pitch: 0.6364, l_shoulder_roll: 0.4585, l_elbow: 1.6696, r_shoulder_pitch: 1.755, r_shoulder_roll: -0.1923, r_elbow: 1.9888, l_hip_yaw: -0.0899,
    l_hip_roll: 0.0289, l_hip_pitch: 0.5604, l_knee: 0.7617, l_ankle_pitch: 0.4381, l_ankle_roll: 0.0161, r_hip_yaw: -0.0673, r_hip_roll: 0.1218, r_hip_pitch: 0.7452, r_knee: 0.4888, r_ankle_pitch: -0.0179,
    r_ankle_roll: -0.0794}
- beat: 10.5
  pose: {head_pan: -0.0717, head_tilt: -0.1593, l_shoulder_pitch: 0.634, l_shoulder_roll: 0.4654, l_elbow: 1.6681, r_shoulder_pitch: 1.7609, r_shoulder_roll: -0.1965, r_elbow: 1.9891, l_hip_yaw: -0.0905,
    l_hip_roll: 0.0308, l_hip_pitch: 0.5579, l_knee: 0.7625, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0154, r_hip_yaw: -0.0681, r_hip_roll: 0.1236, r_hip_pitch: 0.7424, r_knee: 0.4896, r_ankle_pitch: -0.0162,
    r_ankle_roll: -0.0801}
- beat: 10.625
  pose: {head_pan: -0.0718, head_tilt: -0.1583, l_shoulder_pitch: 0.6333, l_shoulder_roll: 0.4718, l_elbow: 1.6662, r_shoulder_pitch: 1.7646, r_shoulder_roll: -0.1984, r_elbow: 1.9896, l_hip_yaw: -0.0917,
    l_hip_roll: 0.0324, l_hip_pitch: 0.5544, l_knee: 0.7627, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0148, r_hip_yaw: -0.0696, r_hip_roll: 0.1252, r_hip_pitch: 0.7391, r_knee: 0.491, r_ankle_pitch: -0.0139,
    r_ankle_roll: -0.0806}
- beat: 10.75
  pose: {head_pan: -0.0719, head_tilt: -0.1579, l_shoulder_pitch: 0.6343, l_shoulder_roll: 0.4751, l_elbow: 1.6644, r_shoulder_pitch: 1.7662, r_shoulder_roll: -0.1995, r_elbow: 1.9886, l_hip_yaw: -0.0932,
    l_hip_roll: 0.0328, l_hip_pitch: 0.5504, l_knee: 0.7618, l_ankle_pitch: 0.4413, l_ankle_roll: 0.0145, r_hip_yaw: -0.0713, r_hip_roll: 0.1256, r_hip_pitch: 0.7359, r_knee: 0.493, r_ankle_pitch: -0.0114,
    r_ankle_roll: -0.0808}
- beat: 10.875
  pose: {head_pan: -0.0722, head_tilt: -0.1582, l_shoulder_pitch: 0.6361, l_shoulder_roll: 0.4757, l_elbow: 1.6634, r_shoulder_pitch: 1.7667, r_shoulder_roll: -0.2016, r_elbow: 1.9866, l_hip_yaw: -0.0947,
    l_hip_roll: 0.0322, l_hip_pitch: 0.5453, l_knee: 0.7601, l_ankle_pitch: 0.4417, l_ankle_roll: 0.0147, r_hip_yaw: -0.0731, r_hip_roll: 0.1251, r_hip_pitch: 0.7326, r_knee: 0.4956, r_ankle_pitch: -0.0085,
    r_ankle_roll: -0.0806}
- beat: 11
  pose: {head_pan: -0.0727, head_tilt: -0.1587, l_shoulder_pitch: 0.6388, l_shoulder_roll: 0.4752, l_elbow: 1.6632, r_shoulder_pitch: 1.7668, r_shoulder_roll: -0.2057, r_elbow: 1.985, l_hip_yaw: -0.0964,
    l_hip_roll: 0.0312, l_hip_pitch: 0.5395, l_knee: 0.7579, l_ankle_pitch: 0.442, l_ankle_roll: 0.0151, r_hip_yaw: -0.0751, r_hip_roll: 0.124, r_hip_pitch: 0.729, r_knee: 0.4987, r_ankle_pitch: -0.0051,
    r_ankle_roll: -0.0801}
- beat: 11.125
  pose: {head_pan: -0.0729, head_tilt: -0.1592, l_shoulder_pitch: 0.6431, l_shoulder_roll: 0.4744, l_elbow: 1.6634, r_shoulder_pitch: 1.7659, r_shoulder_roll: -0.2116, r_elbow: 1.9845, l_hip_yaw: -0.0986,
    l_hip_roll: 0.03, l_hip_pitch: 0.533, l_knee: 0.7552, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0155, r_hip_yaw: -0.0777, r_hip_roll: 0.1228, r_hip_pitch: 0.725, r_knee: 0.5022, r_ankle_pitch: -0.0013,
    r_ankle_roll: -0.0796}
- beat: 11.25
  pose: {head_pan: -0.0729, head_tilt: -0.16, l_shoulder_pitch: 0.6489, l_shoulder_roll: 0.4733, l_elbow: 1.6636, r_shoulder_pitch: 1.7637, r_shoulder_roll: -0.2174, r_elbow: 1.9838, l_hip_yaw: -0.1012,
    l_hip_roll: 0.0284, l_hip_pitch: 0.5265, l_knee: 0.7522, l_ankle_pitch: 0.442, l_ankle_roll: 0.0161, r_hip_yaw: -0.0806, r_hip_roll: 0.1212, r_hip_pitch: 0.7212, r_knee: 0.506, r_ankle_pitch: 0.0026,
    r_ankle_roll: -0.0789}
- beat: 11.375
  pose: {head_pan: -0.0727, head_tilt: -0.1611, l_shoulder_pitch: 0.6558, l_shoulder_roll: 0.4725, l_elbow: 1.6637, r_shoulder_pitch: 1.7607, r_shoulder_roll: -0.2214, r_elbow: 1.9821, l_hip_yaw: -0.1032,
    l_hip_roll: 0.0263, l_hip_pitch: 0.5212, l_knee: 0.7491, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0169, r_hip_yaw: -0.083, r_hip_roll: 0.1192, r_hip_pitch: 0.7185, r_knee: 0.5092, r_ankle_pitch: 0.0058,
    r_ankle_roll: -0.0782}
- beat: 11.5
  pose: {head_pan: -0.0726, head_tilt: -0.1622, l_shoulder_pitch: 0.6629, l_shoulder_roll: 0.4719, l_elbow: 1.6632, r_shoulder_pitch: 1.756, r_shoulder_roll: -0.2233, r_elbow: 1.9799, l_hip_yaw: -0.1039,
    l_hip_roll: 0.0243, l_hip_pitch: 0.5186, l_knee: 0.7469, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0176, r_hip_yaw: -0.0838, r_hip_roll: 0.1171, r_hip_pitch: 0.7178, r_knee: 0.511, r_ankle_pitch: 0.0071,
    r_ankle_roll: -0.0774}
- beat: 11.625
  pose: {head_pan: -0.0721, head_tilt: -0.1625, l_shoulder_pitch: 0.6692, l_shoulder_roll: 0.4714, l_elbow: 1.661, r_shoulder_pitch: 1.7504, r_shoulder_roll: -0.2238, r_elbow: 1.9782, l_hip_yaw: -0.1032,
    l_hip_roll: 0.0224, l_hip_pitch: 0.5195, l_knee: 0.7459, l_ankle_pitch: 0.4397, l_ankle_roll: 0.0183, r_hip_yaw: -0.0829, r_hip_roll: 0.1154, r_hip_pitch: 0.7195, r_knee: 0.5109, r_ankle_pitch: 0.0061,
    r_ankle_roll: -0.0768}
- beat: 11.75
  pose: {head_pan: -0.0709, head_tilt: -0.1618, l_shoulder_pitch: 0.6748, l_shoulder_roll: 0.472, l_elbow: 1.6575, r_shoulder_pitch: 1.7473, r_shoulder_roll: -0.2235, r_elbow: 1.9769, l_hip_yaw: -0.1018,
    l_hip_roll: 0.0206, l_hip_pitch: 0.522, l_knee: 0.7453, l_ankle_pitch: 0.4386, l_ankle_roll: 0.0189, r_hip_yaw: -0.0813, r_hip_roll: 0.1136, r_hip_pitch: 0.7224, r_knee: 0.51, r_ankle_pitch: 0.0043,
    r_ankle_roll: -0.0762}
- beat: 11.875
  pose: {head_pan: -0.069, head_tilt: -0.1604, l_shoulder_pitch: 0.6768, l_shoulder_roll: 0.4746, l_elbow: 1.6547, r_shoulder_pitch: 1.7455, r_shoulder_roll: -0.2216, r_elbow: 1.9752, l_hip_yaw: -0.0993,
    l_hip_roll: 0.0186, l_hip_pitch: 0.5237, l_knee: 0.7448, l_ankle_pitch: 0.438, l_ankle_roll: 0.0197, r_hip_yaw: -0.0787, r_hip_roll: 0.1117, r_hip_pitch: 0.725, r_knee: 0.5092, r_ankle_pitch: 0.0025,
    r_ankle_roll: -0.0757}
- beat: 12
  pose: {head_pan: -0.0673, head_tilt: -0.1593, l_shoulder_pitch: 0.6731, l_shoulder_roll: 0.4774, l_elbow: 1.6543, r_shoulder_pitch: 1.742, r_shoulder_roll: -0.2191, r_elbow: 1.974, l_hip_yaw: -0.0954,
    l_hip_roll: 0.0164, l_hip_pitch: 0.5235, l_knee: 0.7446, l_ankle_pitch: 0.4384, l_ankle_roll: 0.0205, r_hip_yaw: -0.0747, r_hip_roll: 0.1097, r_hip_pitch: 0.7263, r_knee: 0.509, r_ankle_pitch: 0.0014,
    r_ankle_roll: -0.075}
- beat: 12.125
  pose: {head_pan: -0.0662, head_tilt: -0.1589, l_shoulder_pitch: 0.6629, l_shoulder_roll: 0.4788, l_elbow: 1.6566, r_shoulder_pitch: 1.7371, r_shoulder_roll: -0.2195, r_elbow: 1.9752, l_hip_yaw: -0.0901,
    l_hip_roll: 0.0139, l_hip_pitch: 0.5208, l_knee: 0.7443, l_ankle_pitch: 0.4398, l_ankle_roll: 0.0215, r_hip_yaw: -0.0694, r_hip_roll: 0.1074, r_hip_pitch: 0.726, r_knee: 0.5097, r_ankle_pitch: 0.0013,
    r_ankle_roll: -0.0742}
- beat: 12.25
  pose: {head_pan: -0.0656, head_tilt: -0.159, l_shoulder_pitch: 0.6508, l_shoulder_roll: 0.4794, l_elbow: 1.6596, r_shoulder_pitch: 1.7327, r_shoulder_roll: -0.2232, r_elbow: 1.9784, l_hip_yaw: -0.084,
    l_hip_roll: 0.0115, l_hip_pitch: 0.517, l_knee: 0.7443, l_ankle_pitch: 0.442, l_ankle_roll: 0.0226, r_hip_yaw: -0.0634, r_hip_roll: 0.1052, r_hip_pitch: 0.725, r_knee: 0.5106, r_ankle_pitch: 0.0015,
    r_ankle_roll: -0.0734}
- beat: 12.375
  pose: {head_pan: -0.0651, head_tilt: -0.1588, l_shoulder_pitch: 0.642, l_shoulder_roll: 0.4796, l_elbow: 1.6612, r_shoulder_pitch: 1.7295, r_shoulder_roll: -0.2284, r_elbow: 1.9814, l_hip_yaw: -0.0775,
    l_hip_roll: 0.0096, l_hip_pitch: 0.5142, l_knee: 0.745, l_ankle_pitch: 0.4443, l_ankle_roll: 0.0235, r_hip_yaw: -0.0571, r_hip_roll: 0.1036, r_hip_pitch: 0.7243, r_knee: 0.5108, r_ankle_pitch: 0.0012,
    r_ankle_roll: -0.0727}
- beat: 12.5
  pose: {head_pan: -0.0644, head_tilt: -0.1579, l_shoulder_pitch: 0.638, l_shoulder_roll: 0.4791, l_elbow: 1.6617, r_shoulder_pitch: 1.7283, r_shoulder_roll: -0.2327, r_elbow: 1.9827, l_hip_yaw: -0.0714,
    l_hip_roll: 0.008, l_hip_pitch: 0.5133, l_knee: 0.7462, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0242, r_hip_yaw: -0.0509, r_hip_roll: 0.1022, r_hip_pitch: 0.7248, r_knee: 0.5101, r_ankle_pitch: -0.0001,
    r_ankle_roll: -0.0721}
- beat: 12.625
  pose: {head_pan: -0.0641, head_tilt: -0.156, l_shoulder_pitch: 0.6398, l_shoulder_roll: 0.4781, l_elbow: 1.6627, r_shoulder_pitch: 1.7295, r_shoulder_roll: -0.2353, r_elbow: 1.9819, l_hip_yaw: -0.0657,
    l_hip_roll: 0.0069, l_hip_pitch: 0.5151, l_knee: 0.7479, l_ankle_pitch: 0.4474, l_ankle_roll: 0.0248, r_hip_yaw: -0.0451, r_hip_roll: 0.1012, r_hip_pitch: 0.7268, r_knee: 0.5083, r_ankle_pitch: -0.0028,
    r_ankle_roll: -0.0717}
- beat: 12.75
  pose: {head_pan: -0.0644, head_tilt: -0.1542, l_shoulder_pitch: 0.6469, l_shoulder_roll: 0.4771, l_elbow: 1.6648, r_shoulder_pitch: 1.7305, r_shoulder_roll: -0.2366, r_elbow: 1.9798, l_hip_yaw: -0.0605,
    l_hip_roll: 0.0065, l_hip_pitch: 0.5189, l_knee: 0.7505, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0251, r_hip_yaw: -0.0396, r_hip_roll: 0.1009, r_hip_pitch: 0.7297, r_knee: 0.5054, r_ankle_pitch: -0.0063,
    r_ankle_roll: -0.0715}
- beat: 12.875
  pose: {head_pan: -0.0648, head_tilt: -0.1534, l_shoulder_pitch: 0.6583, l_shoulder_roll: 0.4755, l_elbow: 1.6656, r_shoulder_pitch: 1.7282, r_shoulder_roll: -0.2372, r_elbow: 1.9763, l_hip_yaw: -0.0566,
    l_hip_roll: 0.0067, l_hip_pitch: 0.5236, l_knee: 0.7533, l_ankle_pitch: 0.449, l_ankle_roll: 0.0252, r_hip_yaw: -0.0355, r_hip_roll: 0.1011, r_hip_pitch: 0.7327, r_knee: 0.5024, r_ankle_pitch: -0.0099,
    r_ankle_roll: -0.0716}
- beat: 13
  pose: {head_pan: -0.0648, head_tilt: -0.1533, l_shoulder_pitch: 0.6716, l_shoulder_roll: 0.4727, l_elbow: 1.6638, r_shoulder_pitch: 1.7242, r_shoulder_roll: -0.2379, r_elbow: 1.9726, l_hip_yaw: -0.0553,
    l_hip_roll: 0.006, l_hip_pitch: 0.5279, l_knee: 0.7544, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0255, r_hip_yaw: -0.0339, r_hip_roll: 0.1005, r_hip_pitch: 0.7359, r_knee: 0.5004, r_ankle_pitch: -0.0126,
    r_ankle_roll: -0.0713}
- beat: 13.125
  pose: {head_pan: -0.0643, head_tilt: -0.1532, l_shoulder_pitch: 0.6836, l_shoulder_roll: 0.4696, l_elbow: 1.6612, r_shoulder_pitch: 1.7224, r_shoulder_roll: -0.2377, r_elbow: 1.9697, l_hip_yaw: -0.0563,
    l_hip_roll: 0.0031, l_hip_pitch: 0.5317, l_knee: 0.7524, l_ankle_pitch: 0.4454, l_ankle_roll: 0.0265, r_hip_yaw: -0.0346, r_hip_roll: 0.0975, r_hip_pitch: 0.7402, r_knee: 0.4997, r_ankle_pitch: -0.0147,
    r_ankle_roll: -0.0703}
- beat: 13.25
  pose: {head_pan: -0.0635, head_tilt: -0.1531, l_shoulder_pitch: 0.6923, l_shoulder_roll: 0.4656, l_elbow: 1.6603, r_shoulder_pitch: 1.7225, r_shoulder_roll: -0.2352, r_elbow: 1.9675, l_hip_yaw: -0.0577,
    l_hip_roll: -0.0026, l_hip_pitch: 0.536, l_knee: 0.7479, l_ankle_pitch: 0.4408, l_ankle_roll: 0.0286, r_hip_yaw: -0.0356, r_hip_roll: 0.0917, r_hip_pitch: 0.7465, r_knee: 0.4996, r_ankle_pitch: -0.017,
    r_ankle_roll: -0.0683}
- beat: 13.375
  pose: {head_pan: -0.063, head_tilt: -0.1527, l_shoulder_pitch: 0.6973, l_shoulder_roll: 0.4599, l_elbow: 1.6619, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.232, r_elbow: 1.9666, l_hip_yaw: -0.0578,
    l_hip_roll: -0.0105, l_hip_pitch: 0.5423, l_knee: 0.7424, l_ankle_pitch: 0.435, l_ankle_roll: 0.0314, r_hip_yaw: -0.0352, r_hip_roll: 0.0837, r_hip_pitch: 0.7555, r_knee: 0.4988, r_ankle_pitch: -0.0209,
    r_ankle_roll: -0.0655}
- beat: 13.5
  pose: {head_pan: -0.0634, head_tilt: -0.1522, l_shoulder_pitch: 0.7, l_shoulder_roll: 0.4551, l_elbow: 1.665, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.2308, r_elbow: 1.9667, l_hip_yaw: -0.0557, l_hip_roll: -0.0182,
    l_hip_pitch: 0.5515, l_knee: 0.7387, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0343, r_hip_yaw: -0.0323, r_hip_roll: 0.076, r_hip_pitch: 0.7663, r_knee: 0.4959, r_ankle_pitch: -0.0271, r_ankle_roll: -0.0628}
- beat: 13.625
  pose: {head_pan: -0.0647, head_tilt: -0.152, l_shoulder_pitch: 0.7022, l_shoulder_roll: 0.4542, l_elbow: 1.6663, r_shoulder_pitch: 1.7211, r_shoulder_roll: -0.2328, r_elbow: 1.9659, l_hip_yaw: -0.0517,
    l_hip_roll: -0.0229, l_hip_pitch: 0.562, l_knee: 0.7386, l_ankle_pitch: 0.4268, l_ankle_roll: 0.0361, r_hip_yaw: -0.0276, r_hip_roll: 0.0713, r_hip_pitch: 0.7761, r_knee: 0.4912, r_ankle_pitch: -0.0341,
    r_ankle_roll: -0.0611}
- beat: 13.75
  pose: {head_pan: -0.0663, head_tilt: -0.1522, l_shoulder_pitch: 0.7028, l_shoulder_roll: 0.4565, l_elbow: 1.6648, r_shoulder_pitch: 1.7184, r_shoulder_roll: -0.2373, r_elbow: 1.9638, l_hip_yaw: -0.0471,
    l_hip_roll: -0.0239, l_hip_pitch: 0.5709, l_knee: 0.7418, l_ankle_pitch: 0.4265, l_ankle_roll: 0.0367, r_hip_yaw: -0.0225, r_hip_roll: 0.0703, r_hip_pitch: 0.7825, r_knee: 0.4862, r_ankle_pitch: -0.0401,
    r_ankle_roll: -0.0607}
- beat: 13.875
  pose: {head_pan: -0.0676, head_tilt: -0.1524, l_shoulder_pitch: 0.7006, l_shoulder_roll: 0.4596, l_elbow: 1.663, r_shoulder_pitch: 1.7182, r_shoulder_roll: -0.2417, r_elbow: 1.9621, l_hip_yaw: -0.043,
    l_hip_roll: -0.0228, l_hip_pitch: 0.5768, l_knee: 0.7459, l_ankle_pitch: 0.4277, l_ankle_roll: 0.0364, r_hip_yaw: -0.018, r_hip_roll: 0.0713, r_hip_pitch: 0.7857, r_knee: 0.4823, r_ankle_pitch: -0.0442,
    r_ankle_roll: -0.061}
- beat: 14
  pose: {head_pan: -0.0684, head_tilt: -0.1523, l_shoulder_pitch: 0.696, l_shoulder_roll: 0.4615, l_elbow: 1.6628, r_shoulder_pitch: 1.7216, r_shoulder_roll: -0.2441, r_elbow: 1.9623, l_hip_yaw: -0.0401,
    l_hip_roll: -0.0212, l_hip_pitch: 0.5793, l_knee: 0.7491, l_ankle_pitch: 0.4294, l_ankle_roll: 0.0359, r_hip_yaw: -0.0151, r_hip_roll: 0.0729, r_hip_pitch: 0.7864, r_knee: 0.4802, r_ankle_pitch: -0.046,
    r_ankle_roll: -0.0616}
- beat: 14.125
  pose: {head_pan: -0.069, head_tilt: -0.1525, l_shoulder_pitch: 0.6911, l_shoulder_roll: 0.4611, l_elbow: 1.6631, r_shoulder_pitch: 1.7257, r_shoulder_roll: -0.2443, r_elbow: 1.964, l_hip_yaw: -0.0386,
    l_hip_roll: -0.0203, l_hip_pitch: 0.5796, l_knee: 0.7507, l_ankle_pitch: 0.4305, l_ankle_roll: 0.0356, r_hip_yaw: -0.0136, r_hip_roll: 0.0739, r_hip_pitch: 0.7861, r_knee: 0.4796, r_ankle_pitch: -0.0463,
    r_ankle_roll: -0.0619}
- beat: 14.25
  pose: {head_pan: -0.0697, head_tilt: -0.1539, l_shoulder_pitch: 0.6874, l_shoulder_roll: 0.4586, l_elbow: 1.6626, r_shoulder_pitch: 1.7279, r_shoulder_roll: -0.2436, r_elbow: 1.9662, l_hip_yaw: -0.0384,
    l_hip_roll: -0.0203, l_hip_pitch: 0.5773, l_knee: 0.7503, l_ankle_pitch: 0.4311, l_ankle_roll: 0.0356, r_hip_yaw: -0.0135, r_hip_roll: 0.0739, r_hip_pitch: 0.7845, r_knee: 0.4807, r_ankle_pitch: -0.0451,
    r_ankle_roll: -0.0618}
- beat: 14.375
  pose: {head_pan: -0.0704, head_tilt: -0.1562, l_shoulder_pitch: 0.6854, l_shoulder_roll: 0.4566, l_elbow: 1.6611, r_shoulder_pitch: 1.7294, r_shoulder_roll: -0.2433, r_elbow: 1.9684, l_hip_yaw: -0.0391,
    l_hip_roll: -0.0209, l_hip_pitch: 0.5729, l_knee: 0.7486, l_ankle_pitch: 0.4314, l_ankle_roll: 0.0358, r_hip_yaw: -0.0144, r_hip_roll: 0.0734, r_hip_pitch: 0.7821, r_knee: 0.483, r_ankle_pitch: -0.0427,
    r_ankle_roll: -0.0616}
- beat: 14.5
  pose: {head_pan: -0.0708, head_tilt: -0.1586, l_shoulder_pitch: 0.6845, l_shoulder_roll: 0.457, l_elbow: 1.6594, r_shoulder_pitch: 1.7311, r_shoulder_roll: -0.2435, r_elbow: 1.9706, l_hip_yaw: -0.0405,
    l_hip_roll: -0.0224, l_hip_pitch: 0.5669, l_knee: 0.7454, l_ankle_pitch: 0.4312, l_ankle_roll: 0.0363, r_hip_yaw: -0.0161, r_hip_roll: 0.0719, r_hip_pitch: 0.779, r_knee: 0.4864, r_ankle_pitch: -0.0393,
    r_ankle_roll: -0.0611}
- beat: 14.625
  pose: {head_pan: -0.0709, head_tilt: -0.1606, l_shoulder_pitch: 0.6832, l_shoulder_roll: 0.4596, l_elbow: 1.6585, r_shoulder_pitch: 1.7309, r_shoulder_roll: -0.2431, r_elbow: 1.9724, l_hip_yaw: -0.0419,
    l_hip_roll: -0.0239, l_hip_pitch: 0.5616, l_knee: 0.7423, l_ankle_pitch: 0.4308, l_ankle_roll: 0.0368, r_hip_yaw: -0.0178, r_hip_roll: 0.0705, r_hip_pitch: 0.7764, r_knee: 0.4895, r_ankle_pitch: -0.0363,
    r_ankle_roll: -0.0606}
- beat: 14.75
  pose: {head_pan: -0.0706, head_tilt: -0.1613, l_shoulder_pitch: 0.6837, l_shoulder_roll: 0.466, l_elbow: 1.6573, r_shoulder_pitch: 1.7273, r_shoulder_roll: -0.2416, r_elbow: 1.9738, l_hip_yaw: -0.0432,
    l_hip_roll: -0.0233, l_hip_pitch: 0.5609, l_knee: 0.7418, l_ankle_pitch: 0.4306, l_ankle_roll: 0.0364, r_hip_yaw: -0.0191, r_hip_roll: 0.0711, r_hip_pitch: 0.7756, r_knee: 0.4899, r_ankle_pitch: -0.0356,
    r_ankle_roll: -0.061}
- beat: 14.875
  pose: {head_pan: -0.0698, head_tilt: -0.1604, l_shoulder_pitch: 0.689, l_shoulder_roll: 0.4752, l_elbow: 1.6544, r_shoulder_pitch: 1.7236, r_shoulder_roll: -0.2397, r_elbow: 1.9754, l_hip_yaw: -0.0445,
    l_hip_roll: -0.0203, l_hip_pitch: 0.5654, l_knee: 0.7444, l_ankle_pitch: 0.4305, l_ankle_roll: 0.0352, r_hip_yaw: -0.0202, r_hip_roll: 0.074, r_hip_pitch: 0.777, r_knee: 0.4874, r_ankle_pitch: -0.0374,
    r_ankle_roll: -0.0622}
- beat: 15
  pose: {head_pan: -0.0679, head_tilt: -0.1578, l_shoulder_pitch: 0.6957, l_shoulder_roll: 0.4829, l_elbow: 1.6511, r_shoulder_pitch: 1.7218, r_shoulder_roll: -0.2374, r_elbow: 1.978, l_hip_yaw: -0.0458,
    l_hip_roll: -0.0177, l_hip_pitch: 0.5726, l_knee: 0.7472, l_ankle_pitch: 0.4297, l_ankle_roll: 0.0341, r_hip_yaw: -0.0212, r_hip_roll: 0.0764, r_hip_pitch: 0.7803, r_knee: 0.4839, r_ankle_pitch: -0.0407,
    r_ankle_roll: -0.0632}
- beat: 15.125
  pose: {head_pan: -0.0658, head_tilt: -0.1544, l_shoulder_pitch: 0.697, l_shoulder_roll: 0.4847, l_elbow: 1.6504, r_shoulder_pitch: 1.7222, r_shoulder_roll: -0.2351, r_elbow: 1.9821, l_hip_yaw: -0.0465,
    l_hip_roll: -0.0182, l_hip_pitch: 0.5781, l_knee: 0.7475, l_ankle_pitch: 0.428, l_ankle_roll: 0.0342, r_hip_yaw: -0.0215, r_hip_roll: 0.0759, r_hip_pitch: 0.7844, r_knee: 0.4818, r_ankle_pitch: -0.0433,
    r_ankle_roll: -0.0631}
- beat: 15.25
  pose: {head_pan: -0.0643, head_tilt: -0.1518, l_shoulder_pitch: 0.693, l_shoulder_roll: 0.4823, l_elbow: 1.6516, r_shoulder_pitch: 1.7237, r_shoulder_roll: -0.234, r_elbow: 1.9871, l_hip_yaw: -0.0463,
    l_hip_roll: -0.0214, l_hip_pitch: 0.5802, l_knee: 0.7453, l_ankle_pitch: 0.426, l_ankle_roll: 0.0354, r_hip_yaw: -0.0212, r_hip_roll: 0.0726, r_hip_pitch: 0.7878, r_knee: 0.4816, r_ankle_pitch: -0.0446,
    r_ankle_roll: -0.062}
- beat: 15.375
  pose: {head_pan: -0.0637, head_tilt: -0.1504, l_shoulder_pitch: 0.6898, l_shoulder_roll: 0.4789, l_elbow: 1.6511, r_shoulder_pitch: 1.724, r_shoulder_roll: -0.2341, r_elbow: 1.9905, l_hip_yaw: -0.046,
    l_hip_roll: -0.0257, l_hip_pitch: 0.5802, l_knee: 0.7419, l_ankle_pitch: 0.424, l_ankle_roll: 0.0369, r_hip_yaw: -0.0207, r_hip_roll: 0.0684, r_hip_pitch: 0.7903, r_knee: 0.4825, r_ankle_pitch: -0.045,
    r_ankle_roll: -0.0605}
- beat: 15.5
  pose: {head_pan: -0.0632, head_tilt: -0.1498, l_shoulder_pitch: 0.6896, l_shoulder_roll: 0.4751, l_elbow: 1.6488, r_shoulder_pitch: 1.7237, r_shoulder_roll: -0.2353, r_elbow: 1.9911, l_hip_yaw: -0.0465,
    l_hip_roll: -0.0306, l_hip_pitch: 0.5789, l_knee: 0.7373, l_ankle_pitch: 0.4214, l_ankle_roll: 0.0387, r_hip_yaw: -0.0211, r_hip_roll: 0.0634, r_hip_pitch: 0.7925, r_knee: 0.4843, r_ankle_pitch: -0.0447,
    r_ankle_roll: -0.0586}
- beat: 15.625
  pose: {head_pan: -0.0627, head_tilt: -0.1497, l_shoulder_pitch: 0.6911, l_shoulder_roll: 0.4708, l_elbow: 1.6477, r_shoulder_pitch: 1.724, r_shoulder_roll: -0.2372, r_elbow: 1.9895, l_hip_yaw: -0.0479,
    l_hip_roll: -0.0358, l_hip_pitch: 0.5758, l_knee: 0.7318, l_ankle_pitch: 0.4187, l_ankle_roll: 0.0406, r_hip_yaw: -0.0226, r_hip_roll: 0.0582, r_hip_pitch: 0.7935, r_knee: 0.4874, r_ankle_pitch: -0.0431,
    r_ankle_roll: -0.0567}
- beat: 15.75
  pose: {head_pan: -0.0625, head_tilt: -0.1499, l_shoulder_pitch: 0.6934, l_shoulder_roll: 0.4674, l_elbow: 1.6483, r_shoulder_pitch: 1.724, r_shoulder_roll: -0.2393, r_elbow: 1.9872, l_hip_yaw: -0.0494,
    l_hip_roll: -0.0394, l_hip_pitch: 0.5696, l_knee: 0.7269, l_ankle_pitch: 0.4174, l_ankle_roll: 0.0419, r_hip_yaw: -0.0244, r_hip_roll: 0.0546, r_hip_pitch: 0.7916, r_knee: 0.4915, r_ankle_pitch: -0.0398,
    r_ankle_roll: -0.0554}
- beat: 15.875
  pose: {head_pan: -0.0629, head_tilt: -0.1509, l_shoulder_pitch: 0.6973, l_shoulder_roll: 0.4672, l_elbow: 1.6484, r_shoulder_pitch: 1.7218, r_shoulder_roll: -0.2408, r_elbow: 1.9843, l_hip_yaw: -0.05,
    l_hip_roll: -0.0393, l_hip_pitch: 0.5599, l_knee: 0.7249, l_ankle_pitch: 0.4192, l_ankle_roll: 0.0419, r_hip_yaw: -0.0255, r_hip_roll: 0.0548, r_hip_pitch: 0.785, r_knee: 0.4961, r_ankle_pitch: -0.0346,
    r_ankle_roll: -0.0554}
- beat: 16
  pose: {head_pan: -0.0635, head_tilt: -0.1521, l_shoulder_pitch: 0.703, l_shoulder_roll: 0.4703, l_elbow: 1.6467, r_shoulder_pitch: 1.7185, r_shoulder_roll: -0.2419, r_elbow: 1.9812, l_hip_yaw: -0.05,
    l_hip_roll: -0.0359, l_hip_pitch: 0.5488, l_knee: 0.7257, l_ankle_pitch: 0.4233, l_ankle_roll: 0.0406, r_hip_yaw: -0.0262, r_hip_roll: 0.0584, r_hip_pitch: 0.7755, r_knee: 0.5003, r_ankle_pitch: -0.0285,
    r_ankle_roll: -0.0566}
