# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_105_108
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 105-108, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0858, head_tilt: -0.1477, l_shoulder_pitch: 0.9028, l_shoulder_roll: 0.1061, l_elbow: 1.4917, r_shoulder_pitch: 1.4889, r_shoulder_roll: 0.1143, r_elbow: 1.0085, l_hip_yaw: 0.3841,
    l_hip_roll: -0.0555, l_hip_pitch: 0.2746, l_knee: 0.755, l_ankle_pitch: 0.5764, l_ankle_roll: 0.0492, r_hip_yaw: 0.391, r_hip_roll: 0.0161, r_hip_pitch: 0.668, r_knee: 0.5627, r_ankle_pitch: -0.0094,
    r_ankle_roll: -0.0227}
- beat: 0.125
  pose: {head_pan: -0.0862, head_tilt: -0.1482, l_shoulder_pitch: 0.9055, l_shoulder_roll: 0.106, l_elbow: 1.4923, r_shoulder_pitch: 1.4911, r_shoulder_roll: 0.1139, r_elbow: 1.0097, l_hip_yaw: 0.3863,
    l_hip_roll: -0.053, l_hip_pitch: 0.2756, l_knee: 0.7574, l_ankle_pitch: 0.578, l_ankle_roll: 0.0483, r_hip_yaw: 0.3932, r_hip_roll: 0.0184, r_hip_pitch: 0.6677, r_knee: 0.5611, r_ankle_pitch: -0.0105,
    r_ankle_roll: -0.0234}
- beat: 0.25
  pose: {head_pan: -0.0869, head_tilt: -0.1492, l_shoulder_pitch: 0.9089, l_shoulder_roll: 0.1052, l_elbow: 1.4933, r_shoulder_pitch: 1.4935, r_shoulder_roll: 0.1128, r_elbow: 1.0121, l_hip_yaw: 0.3885,
    l_hip_roll: -0.049, l_hip_pitch: 0.2766, l_knee: 0.7608, l_ankle_pitch: 0.5802, l_ankle_roll: 0.0469, r_hip_yaw: 0.3953, r_hip_roll: 0.0221, r_hip_pitch: 0.6667, r_knee: 0.5591, r_ankle_pitch: -0.0116,
    r_ankle_roll: -0.0245}
- beat: 0.375
  pose: {head_pan: -0.088, head_tilt: -0.1507, l_shoulder_pitch: 0.9095, l_shoulder_roll: 0.1029, l_elbow: 1.495, r_shoulder_pitch: 1.4944, r_shoulder_roll: 0.1098, r_elbow: 1.016, l_hip_yaw: 0.3888, l_hip_roll: -0.0432,
    l_hip_pitch: 0.2764, l_knee: 0.7643, l_ankle_pitch: 0.5828, l_ankle_roll: 0.0449, r_hip_yaw: 0.3955, r_hip_roll: 0.0279, r_hip_pitch: 0.6641, r_knee: 0.5577, r_ankle_pitch: -0.0115, r_ankle_roll: -0.0265}
- beat: 0.5
  pose: {head_pan: -0.09, head_tilt: -0.1518, l_shoulder_pitch: 0.9044, l_shoulder_roll: 0.0988, l_elbow: 1.497, r_shoulder_pitch: 1.4922, r_shoulder_roll: 0.1038, r_elbow: 1.02, l_hip_yaw: 0.3816, l_hip_roll: -0.0374,
    l_hip_pitch: 0.2705, l_knee: 0.7638, l_ankle_pitch: 0.5836, l_ankle_roll: 0.0432, r_hip_yaw: 0.3881, r_hip_roll: 0.0348, r_hip_pitch: 0.6578, r_knee: 0.5613, r_ankle_pitch: -0.0062, r_ankle_roll: -0.0293}
- beat: 0.625
  pose: {head_pan: -0.0925, head_tilt: -0.1518, l_shoulder_pitch: 0.9037, l_shoulder_roll: 0.0952, l_elbow: 1.4968, r_shoulder_pitch: 1.493, r_shoulder_roll: 0.0978, r_elbow: 1.026, l_hip_yaw: 0.3648, l_hip_roll: -0.0397,
    l_hip_pitch: 0.2579, l_knee: 0.7538, l_ankle_pitch: 0.5792, l_ankle_roll: 0.0444, r_hip_yaw: 0.371, r_hip_roll: 0.0346, r_hip_pitch: 0.6505, r_knee: 0.5728, r_ankle_pitch: 0.0057, r_ankle_roll: -0.0302}
- beat: 0.75
  pose: {head_pan: -0.0939, head_tilt: -0.1524, l_shoulder_pitch: 0.9056, l_shoulder_roll: 0.0925, l_elbow: 1.4967, r_shoulder_pitch: 1.4963, r_shoulder_roll: 0.096, r_elbow: 1.03, l_hip_yaw: 0.344, l_hip_roll: -0.0519,
    l_hip_pitch: 0.245, l_knee: 0.7372, l_ankle_pitch: 0.5698, l_ankle_roll: 0.0491, r_hip_yaw: 0.3499, r_hip_roll: 0.0249, r_hip_pitch: 0.6468, r_knee: 0.5887, r_ankle_pitch: 0.0193, r_ankle_roll: -0.028}
- beat: 0.875
  pose: {head_pan: -0.0936, head_tilt: -0.1538, l_shoulder_pitch: 0.9045, l_shoulder_roll: 0.0912, l_elbow: 1.4978, r_shoulder_pitch: 1.4978, r_shoulder_roll: 0.0965, r_elbow: 1.0321, l_hip_yaw: 0.327,
    l_hip_roll: -0.0639, l_hip_pitch: 0.2369, l_knee: 0.7239, l_ankle_pitch: 0.5614, l_ankle_roll: 0.0535, r_hip_yaw: 0.3328, r_hip_roll: 0.0149, r_hip_pitch: 0.646, r_knee: 0.601, r_ankle_pitch: 0.0293,
    r_ankle_roll: -0.0255}
- beat: 1
  pose: {head_pan: -0.0929, head_tilt: -0.1549, l_shoulder_pitch: 0.9021, l_shoulder_roll: 0.0911, l_elbow: 1.4992, r_shoulder_pitch: 1.498, r_shoulder_roll: 0.0973, r_elbow: 1.0333, l_hip_yaw: 0.3158,
    l_hip_roll: -0.0714, l_hip_pitch: 0.2327, l_knee: 0.7159, l_ankle_pitch: 0.5561, l_ankle_roll: 0.0562, r_hip_yaw: 0.3216, r_hip_roll: 0.0086, r_hip_pitch: 0.6458, r_knee: 0.6085, r_ankle_pitch: 0.0354,
    r_ankle_roll: -0.024}
- beat: 1.125
  pose: {head_pan: -0.0917, head_tilt: -0.1563, l_shoulder_pitch: 0.8978, l_shoulder_roll: 0.0915, l_elbow: 1.5016, r_shoulder_pitch: 1.4972, r_shoulder_roll: 0.0986, r_elbow: 1.0346, l_hip_yaw: 0.3038,
    l_hip_roll: -0.0785, l_hip_pitch: 0.2292, l_knee: 0.7083, l_ankle_pitch: 0.5507, l_ankle_roll: 0.0587, r_hip_yaw: 0.3096, r_hip_roll: 0.0027, r_hip_pitch: 0.6457, r_knee: 0.6158, r_ankle_pitch: 0.0414,
    r_ankle_roll: -0.0227}
- beat: 1.25
  pose: {head_pan: -0.0891, head_tilt: -0.1585, l_shoulder_pitch: 0.8865, l_shoulder_roll: 0.0929, l_elbow: 1.5073, r_shoulder_pitch: 1.4936, r_shoulder_roll: 0.1007, r_elbow: 1.0372, l_hip_yaw: 0.2818,
    l_hip_roll: -0.0879, l_hip_pitch: 0.2254, l_knee: 0.6979, l_ankle_pitch: 0.5422, l_ankle_roll: 0.0621, r_hip_yaw: 0.2876, r_hip_roll: -0.0045, r_hip_pitch: 0.6449, r_knee: 0.6261, r_ankle_pitch: 0.0507,
    r_ankle_roll: -0.0215}
- beat: 1.375
  pose: {head_pan: -0.0852, head_tilt: -0.1611, l_shoulder_pitch: 0.8622, l_shoulder_roll: 0.0949, l_elbow: 1.5212, r_shoulder_pitch: 1.4846, r_shoulder_roll: 0.1012, r_elbow: 1.0437, l_hip_yaw: 0.2425,
    l_hip_roll: -0.0926, l_hip_pitch: 0.2271, l_knee: 0.6899, l_ankle_pitch: 0.5317, l_ankle_roll: 0.0638, r_hip_yaw: 0.2485, r_hip_roll: -0.0057, r_hip_pitch: 0.6412, r_knee: 0.6347, r_ankle_pitch: 0.062,
    r_ankle_roll: -0.0233}
- beat: 1.5
  pose: {head_pan: -0.0823, head_tilt: -0.1629, l_shoulder_pitch: 0.8371, l_shoulder_roll: 0.1011, l_elbow: 1.5446, r_shoulder_pitch: 1.4794, r_shoulder_roll: 0.1007, r_elbow: 1.049, l_hip_yaw: 0.1902,
    l_hip_roll: -0.0841, l_hip_pitch: 0.2412, l_knee: 0.6924, l_ankle_pitch: 0.5225, l_ankle_roll: 0.0607, r_hip_yaw: 0.1967, r_hip_roll: 0.0068, r_hip_pitch: 0.6343, r_knee: 0.6323, r_ankle_pitch: 0.0691,
    r_ankle_roll: -0.0304}
- beat: 1.625
  pose: {head_pan: -0.0811, head_tilt: -0.1648, l_shoulder_pitch: 0.8181, l_shoulder_roll: 0.106, l_elbow: 1.5744, r_shoulder_pitch: 1.4817, r_shoulder_roll: 0.1094, r_elbow: 1.0419, l_hip_yaw: 0.1416,
    l_hip_roll: -0.065, l_hip_pitch: 0.2626, l_knee: 0.7043, l_ankle_pitch: 0.5176, l_ankle_roll: 0.0536, r_hip_yaw: 0.1487, r_hip_roll: 0.0289, r_hip_pitch: 0.626, r_knee: 0.6204, r_ankle_pitch: 0.0703,
    r_ankle_roll: -0.0406}
- beat: 1.75
  pose: {head_pan: -0.081, head_tilt: -0.1674, l_shoulder_pitch: 0.8087, l_shoulder_roll: 0.1051, l_elbow: 1.5979, r_shoulder_pitch: 1.4844, r_shoulder_roll: 0.1217, r_elbow: 1.0321, l_hip_yaw: 0.1088,
    l_hip_roll: -0.0458, l_hip_pitch: 0.2798, l_knee: 0.7172, l_ankle_pitch: 0.5167, l_ankle_roll: 0.0463, r_hip_yaw: 0.1164, r_hip_roll: 0.0496, r_hip_pitch: 0.6187, r_knee: 0.6087, r_ankle_pitch: 0.0693,
    r_ankle_roll: -0.0494}
- beat: 1.875
  pose: {head_pan: -0.0813, head_tilt: -0.1688, l_shoulder_pitch: 0.8102, l_shoulder_roll: 0.1035, l_elbow: 1.607, r_shoulder_pitch: 1.4875, r_shoulder_roll: 0.1314, r_elbow: 1.0264, l_hip_yaw: 0.0927,
    l_hip_roll: -0.0328, l_hip_pitch: 0.2907, l_knee: 0.7268, l_ankle_pitch: 0.5176, l_ankle_roll: 0.0414, r_hip_yaw: 0.1006, r_hip_roll: 0.0632, r_hip_pitch: 0.6146, r_knee: 0.6003, r_ankle_pitch: 0.0674,
    r_ankle_roll: -0.0548}
- beat: 2
  pose: {head_pan: -0.0815, head_tilt: -0.1694, l_shoulder_pitch: 0.8128, l_shoulder_roll: 0.1028, l_elbow: 1.6108, r_shoulder_pitch: 1.4901, r_shoulder_roll: 0.1378, r_elbow: 1.0231, l_hip_yaw: 0.0849,
    l_hip_roll: -0.0253, l_hip_pitch: 0.2972, l_knee: 0.7326, l_ankle_pitch: 0.5183, l_ankle_roll: 0.0386, r_hip_yaw: 0.0929, r_hip_roll: 0.0709, r_hip_pitch: 0.6127, r_knee: 0.5953, r_ankle_pitch: 0.0657,
    r_ankle_roll: -0.0579}
- beat: 2.125
  pose: {head_pan: -0.0816, head_tilt: -0.1697, l_shoulder_pitch: 0.8162, l_shoulder_roll: 0.1031, l_elbow: 1.614, r_shoulder_pitch: 1.4935, r_shoulder_roll: 0.1447, r_elbow: 1.0199, l_hip_yaw: 0.0794,
    l_hip_roll: -0.0185, l_hip_pitch: 0.3035, l_knee: 0.7382, l_ankle_pitch: 0.5193, l_ankle_roll: 0.036, r_hip_yaw: 0.0876, r_hip_roll: 0.0778, r_hip_pitch: 0.6115, r_knee: 0.5904, r_ankle_pitch: 0.0637,
    r_ankle_roll: -0.0607}
- beat: 2.25
  pose: {head_pan: -0.0818, head_tilt: -0.1698, l_shoulder_pitch: 0.8212, l_shoulder_roll: 0.105, l_elbow: 1.6202, r_shoulder_pitch: 1.4996, r_shoulder_roll: 0.1554, r_elbow: 1.0151, l_hip_yaw: 0.0726,
    l_hip_roll: -0.0085, l_hip_pitch: 0.3131, l_knee: 0.7467, l_ankle_pitch: 0.521, l_ankle_roll: 0.0321, r_hip_yaw: 0.0811, r_hip_roll: 0.0879, r_hip_pitch: 0.6104, r_knee: 0.5828, r_ankle_pitch: 0.0601,
    r_ankle_roll: -0.0646}
- beat: 2.375
  pose: {head_pan: -0.0826, head_tilt: -0.1705, l_shoulder_pitch: 0.8248, l_shoulder_roll: 0.1119, l_elbow: 1.6308, r_shoulder_pitch: 1.5062, r_shoulder_roll: 0.1669, r_elbow: 1.0099, l_hip_yaw: 0.0692,
    l_hip_roll: 0.0018, l_hip_pitch: 0.3225, l_knee: 0.756, l_ankle_pitch: 0.5236, l_ankle_roll: 0.0281, r_hip_yaw: 0.0779, r_hip_roll: 0.0981, r_hip_pitch: 0.6099, r_knee: 0.575, r_ankle_pitch: 0.0558,
    r_ankle_roll: -0.0686}
- beat: 2.5
  pose: {head_pan: -0.084, head_tilt: -0.1733, l_shoulder_pitch: 0.8194, l_shoulder_roll: 0.1184, l_elbow: 1.6377, r_shoulder_pitch: 1.5056, r_shoulder_roll: 0.1754, r_elbow: 1.0013, l_hip_yaw: 0.0742,
    l_hip_roll: 0.0048, l_hip_pitch: 0.3194, l_knee: 0.7583, l_ankle_pitch: 0.5269, l_ankle_roll: 0.0269, r_hip_yaw: 0.0827, r_hip_roll: 0.101, r_hip_pitch: 0.6074, r_knee: 0.575, r_ankle_pitch: 0.0561,
    r_ankle_roll: -0.0697}
- beat: 2.625
  pose: {head_pan: -0.0847, head_tilt: -0.1764, l_shoulder_pitch: 0.8051, l_shoulder_roll: 0.119, l_elbow: 1.6382, r_shoulder_pitch: 1.4954, r_shoulder_roll: 0.1843, r_elbow: 0.9926, l_hip_yaw: 0.0891,
    l_hip_roll: -0.0009, l_hip_pitch: 0.301, l_knee: 0.7518, l_ankle_pitch: 0.5306, l_ankle_roll: 0.0289, r_hip_yaw: 0.0968, r_hip_roll: 0.0951, r_hip_pitch: 0.6026, r_knee: 0.5842, r_ankle_pitch: 0.0619,
    r_ankle_roll: -0.0673}
- beat: 2.75
  pose: {head_pan: -0.0839, head_tilt: -0.1781, l_shoulder_pitch: 0.793, l_shoulder_roll: 0.1225, l_elbow: 1.6415, r_shoulder_pitch: 1.4834, r_shoulder_roll: 0.1899, r_elbow: 0.9929, l_hip_yaw: 0.1075,
    l_hip_roll: -0.0076, l_hip_pitch: 0.2855, l_knee: 0.7453, l_ankle_pitch: 0.5338, l_ankle_roll: 0.0314, r_hip_yaw: 0.1146, r_hip_roll: 0.0878, r_hip_pitch: 0.6009, r_knee: 0.5918, r_ankle_pitch: 0.0652,
    r_ankle_roll: -0.0643}
- beat: 2.875
  pose: {head_pan: -0.0827, head_tilt: -0.1789, l_shoulder_pitch: 0.7862, l_shoulder_roll: 0.1268, l_elbow: 1.6452, r_shoulder_pitch: 1.4779, r_shoulder_roll: 0.1927, r_elbow: 0.9934, l_hip_yaw: 0.1219,
    l_hip_roll: -0.0127, l_hip_pitch: 0.2777, l_knee: 0.7415, l_ankle_pitch: 0.5356, l_ankle_roll: 0.0332, r_hip_yaw: 0.1287, r_hip_roll: 0.0822, r_hip_pitch: 0.6022, r_knee: 0.5955, r_ankle_pitch: 0.0654,
    r_ankle_roll: -0.062}
- beat: 3
  pose: {head_pan: -0.0819, head_tilt: -0.1791, l_shoulder_pitch: 0.7832, l_shoulder_roll: 0.1302, l_elbow: 1.6476, r_shoulder_pitch: 1.4763, r_shoulder_roll: 0.1945, r_elbow: 0.9928, l_hip_yaw: 0.1315,
    l_hip_roll: -0.0158, l_hip_pitch: 0.2743, l_knee: 0.7396, l_ankle_pitch: 0.5366, l_ankle_roll: 0.0343, r_hip_yaw: 0.1383, r_hip_roll: 0.0787, r_hip_pitch: 0.6039, r_knee: 0.5968, r_ankle_pitch: 0.0645,
    r_ankle_roll: -0.0605}
- beat: 3.125
  pose: {head_pan: -0.0814, head_tilt: -0.1792, l_shoulder_pitch: 0.7812, l_shoulder_roll: 0.1337, l_elbow: 1.6497, r_shoulder_pitch: 1.476, r_shoulder_roll: 0.1961, r_elbow: 0.9916, l_hip_yaw: 0.1416,
    l_hip_roll: -0.0187, l_hip_pitch: 0.2716, l_knee: 0.7381, l_ankle_pitch: 0.5377, l_ankle_roll: 0.0353, r_hip_yaw: 0.1483, r_hip_roll: 0.0754, r_hip_pitch: 0.606, r_knee: 0.5976, r_ankle_pitch: 0.0631,
    r_ankle_roll: -0.059}
- beat: 3.25
  pose: {head_pan: -0.0811, head_tilt: -0.179, l_shoulder_pitch: 0.7799, l_shoulder_roll: 0.1395, l_elbow: 1.6523, r_shoulder_pitch: 1.478, r_shoulder_roll: 0.1984, r_elbow: 0.9885, l_hip_yaw: 0.1592, l_hip_roll: -0.0229,
    l_hip_pitch: 0.2687, l_knee: 0.7366, l_ankle_pitch: 0.5398, l_ankle_roll: 0.0368, r_hip_yaw: 0.166, r_hip_roll: 0.0703, r_hip_pitch: 0.6102, r_knee: 0.5977, r_ankle_pitch: 0.0596, r_ankle_roll: -0.0567}
- beat: 3.375
  pose: {head_pan: -0.082, head_tilt: -0.1784, l_shoulder_pitch: 0.7811, l_shoulder_roll: 0.144, l_elbow: 1.6536, r_shoulder_pitch: 1.4857, r_shoulder_roll: 0.1998, r_elbow: 0.9834, l_hip_yaw: 0.1858, l_hip_roll: -0.028,
    l_hip_pitch: 0.2659, l_knee: 0.7357, l_ankle_pitch: 0.5433, l_ankle_roll: 0.0386, r_hip_yaw: 0.1925, r_hip_roll: 0.0636, r_hip_pitch: 0.6167, r_knee: 0.5964, r_ankle_pitch: 0.0533, r_ankle_roll: -0.0533}
- beat: 3.5
  pose: {head_pan: -0.0839, head_tilt: -0.1772, l_shoulder_pitch: 0.782, l_shoulder_roll: 0.1412, l_elbow: 1.6545, r_shoulder_pitch: 1.4933, r_shoulder_roll: 0.2, r_elbow: 0.9819, l_hip_yaw: 0.2122, l_hip_roll: -0.0325,
    l_hip_pitch: 0.2628, l_knee: 0.7353, l_ankle_pitch: 0.5473, l_ankle_roll: 0.0402, r_hip_yaw: 0.219, r_hip_roll: 0.0574, r_hip_pitch: 0.6226, r_knee: 0.595, r_ankle_pitch: 0.0473, r_ankle_roll: -0.0498}
- beat: 3.625
  pose: {head_pan: -0.0856, head_tilt: -0.1757, l_shoulder_pitch: 0.7803, l_shoulder_roll: 0.1369, l_elbow: 1.6584, r_shoulder_pitch: 1.4947, r_shoulder_roll: 0.1994, r_elbow: 0.9848, l_hip_yaw: 0.2278,
    l_hip_roll: -0.0338, l_hip_pitch: 0.2631, l_knee: 0.7367, l_ankle_pitch: 0.5501, l_ankle_roll: 0.0408, r_hip_yaw: 0.2346, r_hip_roll: 0.0549, r_hip_pitch: 0.6264, r_knee: 0.5924, r_ankle_pitch: 0.0426,
    r_ankle_roll: -0.0481}
- beat: 3.75
  pose: {head_pan: -0.0866, head_tilt: -0.1746, l_shoulder_pitch: 0.7769, l_shoulder_roll: 0.1344, l_elbow: 1.6624, r_shoulder_pitch: 1.4938, r_shoulder_roll: 0.1982, r_elbow: 0.9874, l_hip_yaw: 0.2296,
    l_hip_roll: -0.0335, l_hip_pitch: 0.2663, l_knee: 0.7383, l_ankle_pitch: 0.5503, l_ankle_roll: 0.0407, r_hip_yaw: 0.2365, r_hip_roll: 0.055, r_hip_pitch: 0.6282, r_knee: 0.5901, r_ankle_pitch: 0.0403,
    r_ankle_roll: -0.048}
- beat: 3.875
  pose: {head_pan: -0.0872, head_tilt: -0.1738, l_shoulder_pitch: 0.773, l_shoulder_roll: 0.1327, l_elbow: 1.6653, r_shoulder_pitch: 1.4922, r_shoulder_roll: 0.1977, r_elbow: 0.989, l_hip_yaw: 0.2257, l_hip_roll: -0.0332,
    l_hip_pitch: 0.2687, l_knee: 0.7387, l_ankle_pitch: 0.5494, l_ankle_roll: 0.0407, r_hip_yaw: 0.2327, r_hip_roll: 0.0555, r_hip_pitch: 0.6285, r_knee: 0.5892, r_ankle_pitch: 0.0401, r_ankle_roll: -0.0484}
- beat: 4
  pose: {head_pan: -0.0876, head_tilt: -0.1733, l_shoulder_pitch: 0.7693, l_shoulder_roll: 0.1314, l_elbow: 1.6677, r_shoulder_pitch: 1.4907, r_shoulder_roll: 0.1978, r_elbow: 0.9903, l_hip_yaw: 0.2212,
    l_hip_roll: -0.033, l_hip_pitch: 0.2699, l_knee: 0.7386, l_ankle_pitch: 0.5484, l_ankle_roll: 0.0406, r_hip_yaw: 0.2283, r_hip_roll: 0.0561, r_hip_pitch: 0.6282, r_knee: 0.5892, r_ankle_pitch: 0.0408,
    r_ankle_roll: -0.0488}
- beat: 4.125
  pose: {head_pan: -0.0879, head_tilt: -0.1729, l_shoulder_pitch: 0.7644, l_shoulder_roll: 0.1298, l_elbow: 1.6706, r_shoulder_pitch: 1.4888, r_shoulder_roll: 0.1981, r_elbow: 0.9919, l_hip_yaw: 0.2156,
    l_hip_roll: -0.0327, l_hip_pitch: 0.271, l_knee: 0.7383, l_ankle_pitch: 0.5472, l_ankle_roll: 0.0405, r_hip_yaw: 0.2228, r_hip_roll: 0.0568, r_hip_pitch: 0.6276, r_knee: 0.5895, r_ankle_pitch: 0.0419,
    r_ankle_roll: -0.0492}
- beat: 4.25
  pose: {head_pan: -0.0885, head_tilt: -0.1724, l_shoulder_pitch: 0.7514, l_shoulder_roll: 0.1253, l_elbow: 1.6773, r_shoulder_pitch: 1.4844, r_shoulder_roll: 0.1988, r_elbow: 0.9954, l_hip_yaw: 0.2023,
    l_hip_roll: -0.0319, l_hip_pitch: 0.2716, l_knee: 0.737, l_ankle_pitch: 0.5447, l_ankle_roll: 0.0403, r_hip_yaw: 0.2095, r_hip_roll: 0.0585, r_hip_pitch: 0.625, r_knee: 0.5913, r_ankle_pitch: 0.0456,
    r_ankle_roll: -0.0504}
- beat: 4.375
  pose: {head_pan: -0.0884, head_tilt: -0.1723, l_shoulder_pitch: 0.7194, l_shoulder_roll: 0.1132, l_elbow: 1.6918, r_shoulder_pitch: 1.4739, r_shoulder_roll: 0.1996, r_elbow: 1.0012, l_hip_yaw: 0.1731,
    l_hip_roll: -0.0293, l_hip_pitch: 0.2678, l_knee: 0.7333, l_ankle_pitch: 0.5403, l_ankle_roll: 0.0394, r_hip_yaw: 0.18, r_hip_roll: 0.063, r_hip_pitch: 0.6161, r_knee: 0.5979, r_ankle_pitch: 0.0568,
    r_ankle_roll: -0.0531}
- beat: 4.5
  pose: {head_pan: -0.0871, head_tilt: -0.1724, l_shoulder_pitch: 0.6704, l_shoulder_roll: 0.0984, l_elbow: 1.7175, r_shoulder_pitch: 1.4526, r_shoulder_roll: 0.2, r_elbow: 1.007, l_hip_yaw: 0.1227, l_hip_roll: -0.0237,
    l_hip_pitch: 0.2535, l_knee: 0.7264, l_ankle_pitch: 0.535, l_ankle_roll: 0.0372, r_hip_yaw: 0.1286, r_hip_roll: 0.0712, r_hip_pitch: 0.595, r_knee: 0.6132, r_ankle_pitch: 0.0805, r_ankle_roll: -0.0578}
- beat: 4.625
  pose: {head_pan: -0.0858, head_tilt: -0.172, l_shoulder_pitch: 0.6331, l_shoulder_roll: 0.0928, l_elbow: 1.7506, r_shoulder_pitch: 1.4311, r_shoulder_roll: 0.2, r_elbow: 1.0175, l_hip_yaw: 0.0639, l_hip_roll: -0.0181,
    l_hip_pitch: 0.2424, l_knee: 0.7206, l_ankle_pitch: 0.5284, l_ankle_roll: 0.0346, r_hip_yaw: 0.0688, r_hip_roll: 0.0786, r_hip_pitch: 0.573, r_knee: 0.6276, r_ankle_pitch: 0.1049, r_ankle_roll: -0.0622}
- beat: 4.75
  pose: {head_pan: -0.0855, head_tilt: -0.1723, l_shoulder_pitch: 0.6127, l_shoulder_roll: 0.0894, l_elbow: 1.783, r_shoulder_pitch: 1.4272, r_shoulder_roll: 0.2, r_elbow: 1.0322, l_hip_yaw: 0.0181, l_hip_roll: -0.0145,
    l_hip_pitch: 0.2448, l_knee: 0.7183, l_ankle_pitch: 0.521, l_ankle_roll: 0.0326, r_hip_yaw: 0.0228, r_hip_roll: 0.0829, r_hip_pitch: 0.5625, r_knee: 0.6325, r_ankle_pitch: 0.1177, r_ankle_roll: -0.0648}
- beat: 4.875
  pose: {head_pan: -0.086, head_tilt: -0.1724, l_shoulder_pitch: 0.6033, l_shoulder_roll: 0.0866, l_elbow: 1.8035, r_shoulder_pitch: 1.4309, r_shoulder_roll: 0.2, r_elbow: 1.0414, l_hip_yaw: -0.009, l_hip_roll: -0.0105,
    l_hip_pitch: 0.2511, l_knee: 0.719, l_ankle_pitch: 0.5165, l_ankle_roll: 0.0307, r_hip_yaw: -0.0043, r_hip_roll: 0.0868, r_hip_pitch: 0.5583, r_knee: 0.6321, r_ankle_pitch: 0.1224, r_ankle_roll: -0.0667}
- beat: 5
  pose: {head_pan: -0.0866, head_tilt: -0.1722, l_shoulder_pitch: 0.5992, l_shoulder_roll: 0.085, l_elbow: 1.8148, r_shoulder_pitch: 1.434, r_shoulder_roll: 0.2, r_elbow: 1.0462, l_hip_yaw: -0.0242, l_hip_roll: -0.0073,
    l_hip_pitch: 0.256, l_knee: 0.7203, l_ankle_pitch: 0.514, l_ankle_roll: 0.0293, r_hip_yaw: -0.0193, r_hip_roll: 0.0899, r_hip_pitch: 0.5563, r_knee: 0.6306, r_ankle_pitch: 0.1242, r_ankle_roll: -0.068}
- beat: 5.125
  pose: {head_pan: -0.0873, head_tilt: -0.172, l_shoulder_pitch: 0.596, l_shoulder_roll: 0.0837, l_elbow: 1.8256, r_shoulder_pitch: 1.4372, r_shoulder_roll: 0.2, r_elbow: 1.0505, l_hip_yaw: -0.0386, l_hip_roll: -0.0034,
    l_hip_pitch: 0.2616, l_knee: 0.7222, l_ankle_pitch: 0.5118, l_ankle_roll: 0.0276, r_hip_yaw: -0.0336, r_hip_roll: 0.0935, r_hip_pitch: 0.5547, r_knee: 0.6284, r_ankle_pitch: 0.1252, r_ankle_roll: -0.0695}
- beat: 5.25
  pose: {head_pan: -0.0885, head_tilt: -0.1712, l_shoulder_pitch: 0.5903, l_shoulder_roll: 0.0837, l_elbow: 1.8427, r_shoulder_pitch: 1.4414, r_shoulder_roll: 0.2, r_elbow: 1.0569, l_hip_yaw: -0.0599, l_hip_roll: 0.0036,
    l_hip_pitch: 0.2721, l_knee: 0.726, l_ankle_pitch: 0.5085, l_ankle_roll: 0.0246, r_hip_yaw: -0.0546, r_hip_roll: 0.1001, r_hip_pitch: 0.5531, r_knee: 0.6236, r_ankle_pitch: 0.1255, r_ankle_roll: -0.072}
- beat: 5.375
  pose: {head_pan: -0.0895, head_tilt: -0.171, l_shoulder_pitch: 0.5746, l_shoulder_roll: 0.0897, l_elbow: 1.8693, r_shoulder_pitch: 1.4441, r_shoulder_roll: 0.2, r_elbow: 1.0667, l_hip_yaw: -0.0855, l_hip_roll: 0.0134,
    l_hip_pitch: 0.2874, l_knee: 0.7312, l_ankle_pitch: 0.5042, l_ankle_roll: 0.0204, r_hip_yaw: -0.0797, r_hip_roll: 0.1091, r_hip_pitch: 0.5526, r_knee: 0.6164, r_ankle_pitch: 0.1245, r_ankle_roll: -0.0754}
- beat: 5.5
  pose: {head_pan: -0.0901, head_tilt: -0.174, l_shoulder_pitch: 0.5445, l_shoulder_roll: 0.1035, l_elbow: 1.9058, r_shoulder_pitch: 1.438, r_shoulder_roll: 0.2, r_elbow: 1.0865, l_hip_yaw: -0.1061, l_hip_roll: 0.0195,
    l_hip_pitch: 0.2978, l_knee: 0.7331, l_ankle_pitch: 0.5001, l_ankle_roll: 0.0175, r_hip_yaw: -0.0999, r_hip_roll: 0.1143, r_hip_pitch: 0.5526, r_knee: 0.6127, r_ankle_pitch: 0.1252, r_ankle_roll: -0.0774}
- beat: 5.625
  pose: {head_pan: -0.0906, head_tilt: -0.1782, l_shoulder_pitch: 0.5149, l_shoulder_roll: 0.1108, l_elbow: 1.9414, r_shoulder_pitch: 1.4244, r_shoulder_roll: 0.2, r_elbow: 1.1161, l_hip_yaw: -0.1227, l_hip_roll: 0.0191,
    l_hip_pitch: 0.298, l_knee: 0.7299, l_ankle_pitch: 0.4965, l_ankle_roll: 0.0172, r_hip_yaw: -0.1166, r_hip_roll: 0.1132, r_hip_pitch: 0.5502, r_knee: 0.6158, r_ankle_pitch: 0.1307, r_ankle_roll: -0.0771}
- beat: 5.75
  pose: {head_pan: -0.0904, head_tilt: -0.18, l_shoulder_pitch: 0.4995, l_shoulder_roll: 0.1104, l_elbow: 1.9576, r_shoulder_pitch: 1.4125, r_shoulder_roll: 0.2, r_elbow: 1.1338, l_hip_yaw: -0.1406, l_hip_roll: 0.02,
    l_hip_pitch: 0.2961, l_knee: 0.7278, l_ankle_pitch: 0.494, l_ankle_roll: 0.0163, r_hip_yaw: -0.1347, r_hip_roll: 0.1131, r_hip_pitch: 0.5448, r_knee: 0.6194, r_ankle_pitch: 0.1374, r_ankle_roll: -0.077}
- beat: 5.875
  pose: {head_pan: -0.0899, head_tilt: -0.1799, l_shoulder_pitch: 0.4935, l_shoulder_roll: 0.1091, l_elbow: 1.9609, r_shoulder_pitch: 1.4068, r_shoulder_roll: 0.2, r_elbow: 1.1371, l_hip_yaw: -0.1553, l_hip_roll: 0.022,
    l_hip_pitch: 0.2954, l_knee: 0.7274, l_ankle_pitch: 0.4925, l_ankle_roll: 0.0151, r_hip_yaw: -0.1497, r_hip_roll: 0.1144, r_hip_pitch: 0.54, r_knee: 0.6214, r_ankle_pitch: 0.1422, r_ankle_roll: -0.0774}
- beat: 6
  pose: {head_pan: -0.0896, head_tilt: -0.1795, l_shoulder_pitch: 0.4908, l_shoulder_roll: 0.1081, l_elbow: 1.9615, r_shoulder_pitch: 1.4043, r_shoulder_roll: 0.2, r_elbow: 1.1368, l_hip_yaw: -0.1649, l_hip_roll: 0.0235,
    l_hip_pitch: 0.2951, l_knee: 0.7273, l_ankle_pitch: 0.4915, l_ankle_roll: 0.0142, r_hip_yaw: -0.1594, r_hip_roll: 0.1152, r_hip_pitch: 0.5369, r_knee: 0.6225, r_ankle_pitch: 0.1452, r_ankle_roll: -0.0777}
- beat: 6.125
  pose: {head_pan: -0.0892, head_tilt: -0.1787, l_shoulder_pitch: 0.4886, l_shoulder_roll: 0.1067, l_elbow: 1.9612, r_shoulder_pitch: 1.4031, r_shoulder_roll: 0.2, r_elbow: 1.135, l_hip_yaw: -0.1752, l_hip_roll: 0.025,
    l_hip_pitch: 0.295, l_knee: 0.7272, l_ankle_pitch: 0.4903, l_ankle_roll: 0.0133, r_hip_yaw: -0.1699, r_hip_roll: 0.1161, r_hip_pitch: 0.5337, r_knee: 0.6236, r_ankle_pitch: 0.1483, r_ankle_roll: -0.0779}
- beat: 6.25
  pose: {head_pan: -0.0888, head_tilt: -0.1772, l_shoulder_pitch: 0.4849, l_shoulder_roll: 0.1042, l_elbow: 1.9611, r_shoulder_pitch: 1.4019, r_shoulder_roll: 0.2, r_elbow: 1.1318, l_hip_yaw: -0.1928, l_hip_roll: 0.0273,
    l_hip_pitch: 0.2948, l_knee: 0.7269, l_ankle_pitch: 0.4882, l_ankle_roll: 0.0118, r_hip_yaw: -0.1878, r_hip_roll: 0.1172, r_hip_pitch: 0.5286, r_knee: 0.6256, r_ankle_pitch: 0.1536, r_ankle_roll: -0.0782}
- beat: 6.375
  pose: {head_pan: -0.0886, head_tilt: -0.1762, l_shoulder_pitch: 0.4775, l_shoulder_roll: 0.1026, l_elbow: 1.964, r_shoulder_pitch: 1.401, r_shoulder_roll: 0.2, r_elbow: 1.1285, l_hip_yaw: -0.2174, l_hip_roll: 0.0288,
    l_hip_pitch: 0.2933, l_knee: 0.7251, l_ankle_pitch: 0.4849, l_ankle_roll: 0.0103, r_hip_yaw: -0.2127, r_hip_roll: 0.1169, r_hip_pitch: 0.5215, r_knee: 0.6297, r_ankle_pitch: 0.1618, r_ankle_roll: -0.0779}
- beat: 6.5
  pose: {head_pan: -0.0887, head_tilt: -0.1791, l_shoulder_pitch: 0.4661, l_shoulder_roll: 0.1046, l_elbow: 1.9741, r_shoulder_pitch: 1.4026, r_shoulder_roll: 0.2, r_elbow: 1.1271, l_hip_yaw: -0.236, l_hip_roll: 0.0252,
    l_hip_pitch: 0.2895, l_knee: 0.7201, l_ankle_pitch: 0.481, l_ankle_roll: 0.0108, r_hip_yaw: -0.2316, r_hip_roll: 0.1119, r_hip_pitch: 0.517, r_knee: 0.6363, r_ankle_pitch: 0.17, r_ankle_roll: -0.076}
- beat: 6.625
  pose: {head_pan: -0.0888, head_tilt: -0.1837, l_shoulder_pitch: 0.4595, l_shoulder_roll: 0.1107, l_elbow: 1.9893, r_shoulder_pitch: 1.4093, r_shoulder_roll: 0.2, r_elbow: 1.128, l_hip_yaw: -0.2366, l_hip_roll: 0.0188,
    l_hip_pitch: 0.2843, l_knee: 0.7153, l_ankle_pitch: 0.4796, l_ankle_roll: 0.013, r_hip_yaw: -0.2324, r_hip_roll: 0.1056, r_hip_pitch: 0.5168, r_knee: 0.6416, r_ankle_pitch: 0.1737, r_ankle_roll: -0.0739}
- beat: 6.75
  pose: {head_pan: -0.0894, head_tilt: -0.1854, l_shoulder_pitch: 0.4649, l_shoulder_roll: 0.1143, l_elbow: 1.998, r_shoulder_pitch: 1.4142, r_shoulder_roll: 0.2, r_elbow: 1.1297, l_hip_yaw: -0.2294, l_hip_roll: 0.0174,
    l_hip_pitch: 0.2792, l_knee: 0.7155, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0138, r_hip_yaw: -0.2254, r_hip_roll: 0.1049, r_hip_pitch: 0.5148, r_knee: 0.6431, r_ankle_pitch: 0.1744, r_ankle_roll: -0.0738}
- beat: 6.875
  pose: {head_pan: -0.0898, head_tilt: -0.1844, l_shoulder_pitch: 0.4721, l_shoulder_roll: 0.112, l_elbow: 2.0001, r_shoulder_pitch: 1.4184, r_shoulder_roll: 0.2, r_elbow: 1.1299, l_hip_yaw: -0.2235, l_hip_roll: 0.0183,
    l_hip_pitch: 0.2776, l_knee: 0.7171, l_ankle_pitch: 0.4845, l_ankle_roll: 0.0137, r_hip_yaw: -0.2195, r_hip_roll: 0.1062, r_hip_pitch: 0.5141, r_knee: 0.6422, r_ankle_pitch: 0.1733, r_ankle_roll: -0.0742}
- beat: 7
  pose: {head_pan: -0.09, head_tilt: -0.1832, l_shoulder_pitch: 0.4761, l_shoulder_roll: 0.109, l_elbow: 2.0006, r_shoulder_pitch: 1.4213, r_shoulder_roll: 0.2, r_elbow: 1.1295, l_hip_yaw: -0.2196, l_hip_roll: 0.0188,
    l_hip_pitch: 0.2778, l_knee: 0.718, l_ankle_pitch: 0.4854, l_ankle_roll: 0.0137, r_hip_yaw: -0.2156, r_hip_roll: 0.107, r_hip_pitch: 0.5146, r_knee: 0.6412, r_ankle_pitch: 0.172, r_ankle_roll: -0.0745}
- beat: 7.125
  pose: {head_pan: -0.0899, head_tilt: -0.1818, l_shoulder_pitch: 0.4792, l_shoulder_roll: 0.1053, l_elbow: 2.0004, r_shoulder_pitch: 1.4238, r_shoulder_roll: 0.2, r_elbow: 1.1284, l_hip_yaw: -0.2154, l_hip_roll: 0.0188,
    l_hip_pitch: 0.2787, l_knee: 0.7185, l_ankle_pitch: 0.4858, l_ankle_roll: 0.014, r_hip_yaw: -0.2113, r_hip_roll: 0.1073, r_hip_pitch: 0.5163, r_knee: 0.6401, r_ankle_pitch: 0.1702, r_ankle_roll: -0.0746}
- beat: 7.25
  pose: {head_pan: -0.0896, head_tilt: -0.1794, l_shoulder_pitch: 0.4822, l_shoulder_roll: 0.0987, l_elbow: 1.9991, r_shoulder_pitch: 1.4265, r_shoulder_roll: 0.2, r_elbow: 1.1256, l_hip_yaw: -0.2078, l_hip_roll: 0.0175,
    l_hip_pitch: 0.2811, l_knee: 0.7181, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0148, r_hip_yaw: -0.2034, r_hip_roll: 0.1066, r_hip_pitch: 0.5207, r_knee: 0.6385, r_ankle_pitch: 0.1666, r_ankle_roll: -0.0744}
- beat: 7.375
  pose: {head_pan: -0.0887, head_tilt: -0.1771, l_shoulder_pitch: 0.4821, l_shoulder_roll: 0.0917, l_elbow: 1.9939, r_shoulder_pitch: 1.4259, r_shoulder_roll: 0.2, r_elbow: 1.1197, l_hip_yaw: -0.1944, l_hip_roll: 0.0115,
    l_hip_pitch: 0.2853, l_knee: 0.7146, l_ankle_pitch: 0.4831, l_ankle_roll: 0.0176, r_hip_yaw: -0.1895, r_hip_roll: 0.1016, r_hip_pitch: 0.5309, r_knee: 0.6375, r_ankle_pitch: 0.1608, r_ankle_roll: -0.0727}
- beat: 7.5
  pose: {head_pan: -0.088, head_tilt: -0.1752, l_shoulder_pitch: 0.4832, l_shoulder_roll: 0.0915, l_elbow: 1.9853, r_shoulder_pitch: 1.4273, r_shoulder_roll: 0.2, r_elbow: 1.1133, l_hip_yaw: -0.1768, l_hip_roll: -0.0003,
    l_hip_pitch: 0.2903, l_knee: 0.7071, l_ankle_pitch: 0.4782, l_ankle_roll: 0.0223, r_hip_yaw: -0.1711, r_hip_roll: 0.0912, r_hip_pitch: 0.5463, r_knee: 0.6384, r_ankle_pitch: 0.1537, r_ankle_roll: -0.0693}
- beat: 7.625
  pose: {head_pan: -0.0873, head_tilt: -0.1735, l_shoulder_pitch: 0.4914, l_shoulder_roll: 0.0927, l_elbow: 1.981, r_shoulder_pitch: 1.4361, r_shoulder_roll: 0.2, r_elbow: 1.1113, l_hip_yaw: -0.1576, l_hip_roll: -0.0127,
    l_hip_pitch: 0.2929, l_knee: 0.6997, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0274, r_hip_yaw: -0.1513, r_hip_roll: 0.08, r_hip_pitch: 0.5605, r_knee: 0.6401, r_ankle_pitch: 0.1474, r_ankle_roll: -0.0655}
- beat: 7.75
  pose: {head_pan: -0.0869, head_tilt: -0.1737, l_shoulder_pitch: 0.4975, l_shoulder_roll: 0.0923, l_elbow: 1.9833, r_shoulder_pitch: 1.4431, r_shoulder_roll: 0.2, r_elbow: 1.1136, l_hip_yaw: -0.1383, l_hip_roll: -0.021,
    l_hip_pitch: 0.2909, l_knee: 0.6957, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0309, r_hip_yaw: -0.1317, r_hip_roll: 0.0728, r_hip_pitch: 0.5682, r_knee: 0.6416, r_ankle_pitch: 0.1432, r_ankle_roll: -0.063}
- beat: 7.875
  pose: {head_pan: -0.0869, head_tilt: -0.1749, l_shoulder_pitch: 0.5, l_shoulder_roll: 0.0924, l_elbow: 1.9858, r_shoulder_pitch: 1.4463, r_shoulder_roll: 0.2, r_elbow: 1.1151, l_hip_yaw: -0.1241, l_hip_roll: -0.0248,
    l_hip_pitch: 0.288, l_knee: 0.6945, l_ankle_pitch: 0.4762, l_ankle_roll: 0.0328, r_hip_yaw: -0.1175, r_hip_roll: 0.0696, r_hip_pitch: 0.5713, r_knee: 0.6423, r_ankle_pitch: 0.1408, r_ankle_roll: -0.0619}
- beat: 8
  pose: {head_pan: -0.0871, head_tilt: -0.1758, l_shoulder_pitch: 0.5014, l_shoulder_roll: 0.0928, l_elbow: 1.9869, r_shoulder_pitch: 1.4476, r_shoulder_roll: 0.2, r_elbow: 1.1156, l_hip_yaw: -0.1152, l_hip_roll: -0.0263,
    l_hip_pitch: 0.2858, l_knee: 0.6946, l_ankle_pitch: 0.478, l_ankle_roll: 0.0335, r_hip_yaw: -0.1086, r_hip_roll: 0.0686, r_hip_pitch: 0.5723, r_knee: 0.6423, r_ankle_pitch: 0.1394, r_ankle_roll: -0.0615}
- beat: 8.125
  pose: {head_pan: -0.0874, head_tilt: -0.1766, l_shoulder_pitch: 0.5028, l_shoulder_roll: 0.0932, l_elbow: 1.9878, r_shoulder_pitch: 1.4488, r_shoulder_roll: 0.2, r_elbow: 1.1158, l_hip_yaw: -0.1062, l_hip_roll: -0.0272,
    l_hip_pitch: 0.2836, l_knee: 0.695, l_ankle_pitch: 0.48, l_ankle_roll: 0.0342, r_hip_yaw: -0.0997, r_hip_roll: 0.068, r_hip_pitch: 0.573, r_knee: 0.6421, r_ankle_pitch: 0.1379, r_ankle_roll: -0.0613}
- beat: 8.25
  pose: {head_pan: -0.0882, head_tilt: -0.1775, l_shoulder_pitch: 0.5057, l_shoulder_roll: 0.0943, l_elbow: 1.9886, r_shoulder_pitch: 1.4506, r_shoulder_roll: 0.2, r_elbow: 1.1154, l_hip_yaw: -0.0912, l_hip_roll: -0.0274,
    l_hip_pitch: 0.2799, l_knee: 0.6966, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0347, r_hip_yaw: -0.0847, r_hip_roll: 0.0684, r_hip_pitch: 0.5734, r_knee: 0.6411, r_ankle_pitch: 0.1353, r_ankle_roll: -0.0613}
- beat: 8.375
  pose: {head_pan: -0.0898, head_tilt: -0.177, l_shoulder_pitch: 0.5118, l_shoulder_roll: 0.0969, l_elbow: 1.9883, r_shoulder_pitch: 1.4538, r_shoulder_roll: 0.2, r_elbow: 1.114, l_hip_yaw: -0.0695, l_hip_roll: -0.0249,
    l_hip_pitch: 0.2753, l_knee: 0.7011, l_ankle_pitch: 0.4911, l_ankle_roll: 0.0344, r_hip_yaw: -0.0632, r_hip_roll: 0.0716, r_hip_pitch: 0.5727, r_knee: 0.638, r_ankle_pitch: 0.1308, r_ankle_roll: -0.0623}
- beat: 8.5
  pose: {head_pan: -0.0919, head_tilt: -0.1746, l_shoulder_pitch: 0.5221, l_shoulder_roll: 0.1025, l_elbow: 1.986, r_shoulder_pitch: 1.4592, r_shoulder_roll: 0.2, r_elbow: 1.1121, l_hip_yaw: -0.0485, l_hip_roll: -0.0192,
    l_hip_pitch: 0.2728, l_knee: 0.7079, l_ankle_pitch: 0.4989, l_ankle_roll: 0.0329, r_hip_yaw: -0.0423, r_hip_roll: 0.0777, r_hip_pitch: 0.5715, r_knee: 0.6324, r_ankle_pitch: 0.1249, r_ankle_roll: -0.0642}
- beat: 8.625
  pose: {head_pan: -0.0928, head_tilt: -0.1725, l_shoulder_pitch: 0.5328, l_shoulder_roll: 0.1114, l_elbow: 1.9823, r_shoulder_pitch: 1.4638, r_shoulder_roll: 0.2, r_elbow: 1.1102, l_hip_yaw: -0.0349, l_hip_roll: -0.0161,
    l_hip_pitch: 0.2721, l_knee: 0.7119, l_ankle_pitch: 0.5033, l_ankle_roll: 0.032, r_hip_yaw: -0.0288, r_hip_roll: 0.0811, r_hip_pitch: 0.5718, r_knee: 0.6288, r_ankle_pitch: 0.1208, r_ankle_roll: -0.0654}
- beat: 8.75
  pose: {head_pan: -0.0927, head_tilt: -0.1714, l_shoulder_pitch: 0.5407, l_shoulder_roll: 0.1185, l_elbow: 1.9797, r_shoulder_pitch: 1.4669, r_shoulder_roll: 0.2, r_elbow: 1.109, l_hip_yaw: -0.0279, l_hip_roll: -0.0176,
    l_hip_pitch: 0.27, l_knee: 0.7114, l_ankle_pitch: 0.5045, l_ankle_roll: 0.0326, r_hip_yaw: -0.0218, r_hip_roll: 0.0797, r_hip_pitch: 0.5728, r_knee: 0.6294, r_ankle_pitch: 0.1199, r_ankle_roll: -0.0649}
- beat: 8.875
  pose: {head_pan: -0.0925, head_tilt: -0.1708, l_shoulder_pitch: 0.5458, l_shoulder_roll: 0.1211, l_elbow: 1.9786, r_shoulder_pitch: 1.4693, r_shoulder_roll: 0.2, r_elbow: 1.1086, l_hip_yaw: -0.0242, l_hip_roll: -0.0204,
    l_hip_pitch: 0.2676, l_knee: 0.7096, l_ankle_pitch: 0.5044, l_ankle_roll: 0.0337, r_hip_yaw: -0.0181, r_hip_roll: 0.077, r_hip_pitch: 0.5737, r_knee: 0.6313, r_ankle_pitch: 0.1203, r_ankle_roll: -0.0639}
- beat: 9
  pose: {head_pan: -0.0923, head_tilt: -0.1706, l_shoulder_pitch: 0.5489, l_shoulder_roll: 0.122, l_elbow: 1.9781, r_shoulder_pitch: 1.4708, r_shoulder_roll: 0.2, r_elbow: 1.1086, l_hip_yaw: -0.0221, l_hip_roll: -0.0226,
    l_hip_pitch: 0.2659, l_knee: 0.708, l_ankle_pitch: 0.5042, l_ankle_roll: 0.0345, r_hip_yaw: -0.016, r_hip_roll: 0.0748, r_hip_pitch: 0.5743, r_knee: 0.6329, r_ankle_pitch: 0.1208, r_ankle_roll: -0.0631}
- beat: 9.125
  pose: {head_pan: -0.0922, head_tilt: -0.1706, l_shoulder_pitch: 0.552, l_shoulder_roll: 0.1227, l_elbow: 1.9777, r_shoulder_pitch: 1.4722, r_shoulder_roll: 0.2, r_elbow: 1.1089, l_hip_yaw: -0.0199, l_hip_roll: -0.0251,
    l_hip_pitch: 0.264, l_knee: 0.7062, l_ankle_pitch: 0.5038, l_ankle_roll: 0.0354, r_hip_yaw: -0.0139, r_hip_roll: 0.0724, r_hip_pitch: 0.5751, r_knee: 0.6347, r_ankle_pitch: 0.1214, r_ankle_roll: -0.0623}
- beat: 9.25
  pose: {head_pan: -0.0918, head_tilt: -0.1713, l_shoulder_pitch: 0.5563, l_shoulder_roll: 0.1243, l_elbow: 1.9774, r_shoulder_pitch: 1.474, r_shoulder_roll: 0.2, r_elbow: 1.1093, l_hip_yaw: -0.016, l_hip_roll: -0.03,
    l_hip_pitch: 0.2607, l_knee: 0.7027, l_ankle_pitch: 0.503, l_ankle_roll: 0.0371, r_hip_yaw: -0.0101, r_hip_roll: 0.0676, r_hip_pitch: 0.5767, r_knee: 0.6382, r_ankle_pitch: 0.1225, r_ankle_roll: -0.0606}
- beat: 9.375
  pose: {head_pan: -0.091, head_tilt: -0.1733, l_shoulder_pitch: 0.5586, l_shoulder_roll: 0.1283, l_elbow: 1.9778, r_shoulder_pitch: 1.4739, r_shoulder_roll: 0.2, r_elbow: 1.1092, l_hip_yaw: -0.0083, l_hip_roll: -0.0385,
    l_hip_pitch: 0.2559, l_knee: 0.6968, l_ankle_pitch: 0.5014, l_ankle_roll: 0.0402, r_hip_yaw: -0.0024, r_hip_roll: 0.0591, r_hip_pitch: 0.5806, r_knee: 0.6435, r_ankle_pitch: 0.1236, r_ankle_roll: -0.0576}
- beat: 9.5
  pose: {head_pan: -0.0909, head_tilt: -0.1748, l_shoulder_pitch: 0.557, l_shoulder_roll: 0.132, l_elbow: 1.9805, r_shoulder_pitch: 1.4734, r_shoulder_roll: 0.2, r_elbow: 1.1102, l_hip_yaw: 0.0037, l_hip_roll: -0.0463,
    l_hip_pitch: 0.2593, l_knee: 0.6927, l_ankle_pitch: 0.499, l_ankle_roll: 0.0431, r_hip_yaw: 0.0101, r_hip_roll: 0.0513, r_hip_pitch: 0.5902, r_knee: 0.6432, r_ankle_pitch: 0.1186, r_ankle_roll: -0.0547}
- beat: 9.625
  pose: {head_pan: -0.0926, head_tilt: -0.1754, l_shoulder_pitch: 0.5584, l_shoulder_roll: 0.1361, l_elbow: 1.981, r_shoulder_pitch: 1.476, r_shoulder_roll: 0.2, r_elbow: 1.1122, l_hip_yaw: 0.0162, l_hip_roll: -0.0453,
    l_hip_pitch: 0.274, l_knee: 0.6968, l_ankle_pitch: 0.4982, l_ankle_roll: 0.043, r_hip_yaw: 0.0235, r_hip_roll: 0.0521, r_hip_pitch: 0.6017, r_knee: 0.632, r_ankle_pitch: 0.1058, r_ankle_roll: -0.0547}
- beat: 9.75
  pose: {head_pan: -0.0944, head_tilt: -0.1765, l_shoulder_pitch: 0.5597, l_shoulder_roll: 0.1412, l_elbow: 1.9778, r_shoulder_pitch: 1.4772, r_shoulder_roll: 0.2, r_elbow: 1.1124, l_hip_yaw: 0.0251, l_hip_roll: -0.0386,
    l_hip_pitch: 0.2873, l_knee: 0.705, l_ankle_pitch: 0.5002, l_ankle_roll: 0.0408, r_hip_yaw: 0.0332, r_hip_roll: 0.0587, r_hip_pitch: 0.6076, r_knee: 0.6196, r_ankle_pitch: 0.0946, r_ankle_roll: -0.0569}
- beat: 9.875
  pose: {head_pan: -0.0954, head_tilt: -0.1766, l_shoulder_pitch: 0.5604, l_shoulder_roll: 0.1446, l_elbow: 1.9751, r_shoulder_pitch: 1.4781, r_shoulder_roll: 0.2, r_elbow: 1.1123, l_hip_yaw: 0.0298, l_hip_roll: -0.0331,
    l_hip_pitch: 0.2952, l_knee: 0.7111, l_ankle_pitch: 0.5022, l_ankle_roll: 0.0389, r_hip_yaw: 0.0382, r_hip_roll: 0.0641, r_hip_pitch: 0.6101, r_knee: 0.6119, r_ankle_pitch: 0.0882, r_ankle_roll: -0.0587}
- beat: 10
  pose: {head_pan: -0.0958, head_tilt: -0.1764, l_shoulder_pitch: 0.5612, l_shoulder_roll: 0.1465, l_elbow: 1.9735, r_shoulder_pitch: 1.4788, r_shoulder_roll: 0.2, r_elbow: 1.1123, l_hip_yaw: 0.0321, l_hip_roll: -0.0299,
    l_hip_pitch: 0.2997, l_knee: 0.7147, l_ankle_pitch: 0.5034, l_ankle_roll: 0.0378, r_hip_yaw: 0.0408, r_hip_roll: 0.0673, r_hip_pitch: 0.6113, r_knee: 0.6075, r_ankle_pitch: 0.0847, r_ankle_roll: -0.0598}
- beat: 10.125
  pose: {head_pan: -0.0961, head_tilt: -0.1759, l_shoulder_pitch: 0.5623, l_shoulder_roll: 0.148, l_elbow: 1.9718, r_shoulder_pitch: 1.4795, r_shoulder_roll: 0.2, r_elbow: 1.1124, l_hip_yaw: 0.0341, l_hip_roll: -0.0267,
    l_hip_pitch: 0.3039, l_knee: 0.7181, l_ankle_pitch: 0.5045, l_ankle_roll: 0.0367, r_hip_yaw: 0.0429, r_hip_roll: 0.0704, r_hip_pitch: 0.6124, r_knee: 0.6035, r_ankle_pitch: 0.0815, r_ankle_roll: -0.0608}
- beat: 10.25
  pose: {head_pan: -0.0965, head_tilt: -0.1748, l_shoulder_pitch: 0.5649, l_shoulder_roll: 0.1496, l_elbow: 1.9687, r_shoulder_pitch: 1.4809, r_shoulder_roll: 0.2, r_elbow: 1.1127, l_hip_yaw: 0.0368, l_hip_roll: -0.022,
    l_hip_pitch: 0.31, l_knee: 0.7233, l_ankle_pitch: 0.5062, l_ankle_roll: 0.0351, r_hip_yaw: 0.0458, r_hip_roll: 0.0751, r_hip_pitch: 0.6138, r_knee: 0.5976, r_ankle_pitch: 0.0769, r_ankle_roll: -0.0624}
- beat: 10.375
  pose: {head_pan: -0.0968, head_tilt: -0.1729, l_shoulder_pitch: 0.5691, l_shoulder_roll: 0.1503, l_elbow: 1.9637, r_shoulder_pitch: 1.483, r_shoulder_roll: 0.2, r_elbow: 1.1138, l_hip_yaw: 0.0394, l_hip_roll: -0.0163,
    l_hip_pitch: 0.3156, l_knee: 0.7292, l_ankle_pitch: 0.5085, l_ankle_roll: 0.0331, r_hip_yaw: 0.0487, r_hip_roll: 0.0806, r_hip_pitch: 0.6143, r_knee: 0.5919, r_ankle_pitch: 0.0727, r_ankle_roll: -0.0643}
- beat: 10.5
  pose: {head_pan: -0.0973, head_tilt: -0.1714, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1522, l_elbow: 1.9589, r_shoulder_pitch: 1.4831, r_shoulder_roll: 0.2, r_elbow: 1.1151, l_hip_yaw: 0.0426, l_hip_roll: -0.0106,
    l_hip_pitch: 0.3155, l_knee: 0.7342, l_ankle_pitch: 0.5123, l_ankle_roll: 0.0312, r_hip_yaw: 0.0517, r_hip_roll: 0.0862, r_hip_pitch: 0.6114, r_knee: 0.5892, r_ankle_pitch: 0.0716, r_ankle_roll: -0.0661}
- beat: 10.625
  pose: {head_pan: -0.0985, head_tilt: -0.1699, l_shoulder_pitch: 0.5671, l_shoulder_roll: 0.1547, l_elbow: 1.9566, r_shoulder_pitch: 1.4792, r_shoulder_roll: 0.2, r_elbow: 1.1159, l_hip_yaw: 0.0456, l_hip_roll: -0.0066,
    l_hip_pitch: 0.309, l_knee: 0.7364, l_ankle_pitch: 0.5164, l_ankle_roll: 0.0298, r_hip_yaw: 0.0543, r_hip_roll: 0.0902, r_hip_pitch: 0.6056, r_knee: 0.5905, r_ankle_pitch: 0.0742, r_ankle_roll: -0.0675}
- beat: 10.75
  pose: {head_pan: -0.1, head_tilt: -0.1676, l_shoulder_pitch: 0.5624, l_shoulder_roll: 0.1541, l_elbow: 1.9559, r_shoulder_pitch: 1.4759, r_shoulder_roll: 0.2, r_elbow: 1.1162, l_hip_yaw: 0.0473, l_hip_roll: -0.0073,
    l_hip_pitch: 0.3012, l_knee: 0.7346, l_ankle_pitch: 0.5181, l_ankle_roll: 0.03, r_hip_yaw: 0.0555, r_hip_roll: 0.0896, r_hip_pitch: 0.6015, r_knee: 0.5947, r_ankle_pitch: 0.0781, r_ankle_roll: -0.0672}
- beat: 10.875
  pose: {head_pan: -0.101, head_tilt: -0.1657, l_shoulder_pitch: 0.5601, l_shoulder_roll: 0.1524, l_elbow: 1.9557, r_shoulder_pitch: 1.474, r_shoulder_roll: 0.2, r_elbow: 1.1162, l_hip_yaw: 0.0482, l_hip_roll: -0.0105,
    l_hip_pitch: 0.2958, l_knee: 0.7313, l_ankle_pitch: 0.5178, l_ankle_roll: 0.0312, r_hip_yaw: 0.0562, r_hip_roll: 0.0865, r_hip_pitch: 0.6003, r_knee: 0.5987, r_ankle_pitch: 0.0811, r_ankle_roll: -0.0661}
- beat: 11
  pose: {head_pan: -0.1016, head_tilt: -0.1644, l_shoulder_pitch: 0.559, l_shoulder_roll: 0.151, l_elbow: 1.9557, r_shoulder_pitch: 1.4726, r_shoulder_roll: 0.2, r_elbow: 1.1162, l_hip_yaw: 0.0488, l_hip_roll: -0.0133,
    l_hip_pitch: 0.2927, l_knee: 0.7286, l_ankle_pitch: 0.5171, l_ankle_roll: 0.0322, r_hip_yaw: 0.0567, r_hip_roll: 0.0837, r_hip_pitch: 0.6001, r_knee: 0.6015, r_ankle_pitch: 0.0828, r_ankle_roll: -0.0651}
- beat: 11.125
  pose: {head_pan: -0.102, head_tilt: -0.1633, l_shoulder_pitch: 0.558, l_shoulder_roll: 0.149, l_elbow: 1.9555, r_shoulder_pitch: 1.4708, r_shoulder_roll: 0.2, r_elbow: 1.1163, l_hip_yaw: 0.0493, l_hip_roll: -0.0173,
    l_hip_pitch: 0.2897, l_knee: 0.7251, l_ankle_pitch: 0.5158, l_ankle_roll: 0.0336, r_hip_yaw: 0.0571, r_hip_roll: 0.0797, r_hip_pitch: 0.6007, r_knee: 0.6047, r_ankle_pitch: 0.0846, r_ankle_roll: -0.0637}
- beat: 11.25
  pose: {head_pan: -0.1023, head_tilt: -0.1615, l_shoulder_pitch: 0.5552, l_shoulder_roll: 0.1446, l_elbow: 1.9549, r_shoulder_pitch: 1.4671, r_shoulder_roll: 0.2, r_elbow: 1.1165, l_hip_yaw: 0.0494, l_hip_roll: -0.0259,
    l_hip_pitch: 0.2848, l_knee: 0.7178, l_ankle_pitch: 0.5126, l_ankle_roll: 0.0367, r_hip_yaw: 0.0572, r_hip_roll: 0.0711, r_hip_pitch: 0.6029, r_knee: 0.6111, r_ankle_pitch: 0.0879, r_ankle_roll: -0.0606}
- beat: 11.375
  pose: {head_pan: -0.1014, head_tilt: -0.1598, l_shoulder_pitch: 0.5463, l_shoulder_roll: 0.1333, l_elbow: 1.9518, r_shoulder_pitch: 1.461, r_shoulder_roll: 0.2, r_elbow: 1.1162, l_hip_yaw: 0.0468, l_hip_roll: -0.0445,
    l_hip_pitch: 0.2777, l_knee: 0.7024, l_ankle_pitch: 0.5043, l_ankle_roll: 0.0432, r_hip_yaw: 0.0545, r_hip_roll: 0.0526, r_hip_pitch: 0.6094, r_knee: 0.6239, r_ankle_pitch: 0.0941, r_ankle_roll: -0.0541}
- beat: 11.5
  pose: {head_pan: -0.0991, head_tilt: -0.1596, l_shoulder_pitch: 0.5353, l_shoulder_roll: 0.1159, l_elbow: 1.9408, r_shoulder_pitch: 1.4572, r_shoulder_roll: 0.2, r_elbow: 1.1138, l_hip_yaw: 0.035, l_hip_roll: -0.0673,
    l_hip_pitch: 0.2729, l_knee: 0.6833, l_ankle_pitch: 0.4917, l_ankle_roll: 0.0511, r_hip_yaw: 0.0429, r_hip_roll: 0.0298, r_hip_pitch: 0.6184, r_knee: 0.6398, r_ankle_pitch: 0.1025, r_ankle_roll: -0.0463}
- beat: 11.625
  pose: {head_pan: -0.0978, head_tilt: -0.1606, l_shoulder_pitch: 0.5421, l_shoulder_roll: 0.1091, l_elbow: 1.9234, r_shoulder_pitch: 1.4605, r_shoulder_roll: 0.2, r_elbow: 1.1091, l_hip_yaw: 0.0138, l_hip_roll: -0.0764,
    l_hip_pitch: 0.2754, l_knee: 0.6743, l_ankle_pitch: 0.4821, l_ankle_roll: 0.054, r_hip_yaw: 0.0219, r_hip_roll: 0.0208, r_hip_pitch: 0.6218, r_knee: 0.6472, r_ankle_pitch: 0.1084, r_ankle_roll: -0.0436}
- beat: 11.75
  pose: {head_pan: -0.0972, head_tilt: -0.1609, l_shoulder_pitch: 0.5532, l_shoulder_roll: 0.1126, l_elbow: 1.9158, r_shoulder_pitch: 1.4658, r_shoulder_roll: 0.2, r_elbow: 1.1057, l_hip_yaw: -0.0029, l_hip_roll: -0.0739,
    l_hip_pitch: 0.2807, l_knee: 0.6744, l_ankle_pitch: 0.4783, l_ankle_roll: 0.0527, r_hip_yaw: 0.0054, r_hip_roll: 0.0233, r_hip_pitch: 0.6207, r_knee: 0.6464, r_ankle_pitch: 0.1103, r_ankle_roll: -0.0448}
- beat: 11.875
  pose: {head_pan: -0.0967, head_tilt: -0.1613, l_shoulder_pitch: 0.557, l_shoulder_roll: 0.1161, l_elbow: 1.9153, r_shoulder_pitch: 1.4681, r_shoulder_roll: 0.2, r_elbow: 1.1041, l_hip_yaw: -0.0116, l_hip_roll: -0.0698,
    l_hip_pitch: 0.2841, l_knee: 0.6765, l_ankle_pitch: 0.4776, l_ankle_roll: 0.0511, r_hip_yaw: -0.0033, r_hip_roll: 0.0274, r_hip_pitch: 0.6187, r_knee: 0.6443, r_ankle_pitch: 0.1106, r_ankle_roll: -0.0465}
- beat: 12
  pose: {head_pan: -0.0964, head_tilt: -0.1617, l_shoulder_pitch: 0.5573, l_shoulder_roll: 0.1183, l_elbow: 1.9164, r_shoulder_pitch: 1.4687, r_shoulder_roll: 0.2, r_elbow: 1.1035, l_hip_yaw: -0.0159, l_hip_roll: -0.0667,
    l_hip_pitch: 0.2858, l_knee: 0.6783, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0499, r_hip_yaw: -0.0076, r_hip_roll: 0.0305, r_hip_pitch: 0.6171, r_knee: 0.6427, r_ankle_pitch: 0.1107, r_ankle_roll: -0.0476}
- beat: 12.125
  pose: {head_pan: -0.0962, head_tilt: -0.162, l_shoulder_pitch: 0.5572, l_shoulder_roll: 0.1207, l_elbow: 1.9178, r_shoulder_pitch: 1.4692, r_shoulder_roll: 0.2, r_elbow: 1.1032, l_hip_yaw: -0.0198, l_hip_roll: -0.0635,
    l_hip_pitch: 0.2874, l_knee: 0.6802, l_ankle_pitch: 0.478, l_ankle_roll: 0.0487, r_hip_yaw: -0.0115, r_hip_roll: 0.0337, r_hip_pitch: 0.6153, r_knee: 0.641, r_ankle_pitch: 0.1108, r_ankle_roll: -0.0489}
- beat: 12.25
  pose: {head_pan: -0.096, head_tilt: -0.1623, l_shoulder_pitch: 0.5568, l_shoulder_roll: 0.125, l_elbow: 1.9205, r_shoulder_pitch: 1.4696, r_shoulder_roll: 0.2, r_elbow: 1.1034, l_hip_yaw: -0.0255, l_hip_roll: -0.0575,
    l_hip_pitch: 0.2899, l_knee: 0.6839, l_ankle_pitch: 0.479, l_ankle_roll: 0.0464, r_hip_yaw: -0.0172, r_hip_roll: 0.0396, r_hip_pitch: 0.6122, r_knee: 0.6379, r_ankle_pitch: 0.1106, r_ankle_roll: -0.0511}
- beat: 12.375
  pose: {head_pan: -0.0965, head_tilt: -0.162, l_shoulder_pitch: 0.5595, l_shoulder_roll: 0.1309, l_elbow: 1.9234, r_shoulder_pitch: 1.4687, r_shoulder_roll: 0.2, r_elbow: 1.1051, l_hip_yaw: -0.0325, l_hip_roll: -0.0468,
    l_hip_pitch: 0.2941, l_knee: 0.6912, l_ankle_pitch: 0.4817, l_ankle_roll: 0.0425, r_hip_yaw: -0.0243, r_hip_roll: 0.0503, r_hip_pitch: 0.6069, r_knee: 0.6317, r_ankle_pitch: 0.1094, r_ankle_roll: -0.055}
- beat: 12.5
  pose: {head_pan: -0.0978, head_tilt: -0.1615, l_shoulder_pitch: 0.5663, l_shoulder_roll: 0.1326, l_elbow: 1.9243, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 1.1087, l_hip_yaw: -0.0395, l_hip_roll: -0.0337,
    l_hip_pitch: 0.2987, l_knee: 0.7006, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0377, r_hip_yaw: -0.0313, r_hip_roll: 0.0633, r_hip_pitch: 0.6002, r_knee: 0.6242, r_ankle_pitch: 0.1078, r_ankle_roll: -0.0596}
- beat: 12.625
  pose: {head_pan: -0.0987, head_tilt: -0.1599, l_shoulder_pitch: 0.5712, l_shoulder_roll: 0.1287, l_elbow: 1.9229, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 1.1125, l_hip_yaw: -0.0485, l_hip_roll: -0.0259,
    l_hip_pitch: 0.2996, l_knee: 0.7054, l_ankle_pitch: 0.4875, l_ankle_roll: 0.0349, r_hip_yaw: -0.0406, r_hip_roll: 0.0709, r_hip_pitch: 0.5941, r_knee: 0.6219, r_ankle_pitch: 0.1096, r_ankle_roll: -0.0623}
- beat: 12.75
  pose: {head_pan: -0.0986, head_tilt: -0.1585, l_shoulder_pitch: 0.5762, l_shoulder_roll: 0.1288, l_elbow: 1.9194, r_shoulder_pitch: 1.4643, r_shoulder_roll: 0.2, r_elbow: 1.1132, l_hip_yaw: -0.0591, l_hip_roll: -0.0248,
    l_hip_pitch: 0.2983, l_knee: 0.7046, l_ankle_pitch: 0.4861, l_ankle_roll: 0.0342, r_hip_yaw: -0.0513, r_hip_roll: 0.0718, r_hip_pitch: 0.5906, r_knee: 0.6242, r_ankle_pitch: 0.1136, r_ankle_roll: -0.0628}
- beat: 12.875
  pose: {head_pan: -0.0979, head_tilt: -0.1583, l_shoulder_pitch: 0.5782, l_shoulder_roll: 0.1308, l_elbow: 1.9174, r_shoulder_pitch: 1.4602, r_shoulder_roll: 0.2, r_elbow: 1.1126, l_hip_yaw: -0.0669, l_hip_roll: -0.0263,
    l_hip_pitch: 0.2972, l_knee: 0.7023, l_ankle_pitch: 0.484, l_ankle_roll: 0.0344, r_hip_yaw: -0.0592, r_hip_roll: 0.0702, r_hip_pitch: 0.5894, r_knee: 0.6271, r_ankle_pitch: 0.1168, r_ankle_roll: -0.0623}
- beat: 13
  pose: {head_pan: -0.0972, head_tilt: -0.1587, l_shoulder_pitch: 0.5775, l_shoulder_roll: 0.132, l_elbow: 1.9168, r_shoulder_pitch: 1.4565, r_shoulder_roll: 0.2, r_elbow: 1.1122, l_hip_yaw: -0.0717, l_hip_roll: -0.0279,
    l_hip_pitch: 0.2965, l_knee: 0.7003, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0348, r_hip_yaw: -0.0641, r_hip_roll: 0.0685, r_hip_pitch: 0.589, r_knee: 0.6293, r_ankle_pitch: 0.1189, r_ankle_roll: -0.0618}
- beat: 13.125
  pose: {head_pan: -0.0964, head_tilt: -0.1594, l_shoulder_pitch: 0.5756, l_shoulder_roll: 0.1329, l_elbow: 1.9165, r_shoulder_pitch: 1.4521, r_shoulder_roll: 0.2, r_elbow: 1.1118, l_hip_yaw: -0.0766, l_hip_roll: -0.0297,
    l_hip_pitch: 0.2957, l_knee: 0.6982, l_ankle_pitch: 0.4806, l_ankle_roll: 0.0353, r_hip_yaw: -0.0691, r_hip_roll: 0.0665, r_hip_pitch: 0.5888, r_knee: 0.6316, r_ankle_pitch: 0.1211, r_ankle_roll: -0.0612}
- beat: 13.25
  pose: {head_pan: -0.0951, head_tilt: -0.1612, l_shoulder_pitch: 0.5688, l_shoulder_roll: 0.1334, l_elbow: 1.9171, r_shoulder_pitch: 1.4438, r_shoulder_roll: 0.2, r_elbow: 1.1111, l_hip_yaw: -0.0852, l_hip_roll: -0.0327,
    l_hip_pitch: 0.295, l_knee: 0.6945, l_ankle_pitch: 0.4774, l_ankle_roll: 0.0361, r_hip_yaw: -0.0777, r_hip_roll: 0.0633, r_hip_pitch: 0.5887, r_knee: 0.6352, r_ankle_pitch: 0.1245, r_ankle_roll: -0.0602}
- beat: 13.375
  pose: {head_pan: -0.0936, head_tilt: -0.1633, l_shoulder_pitch: 0.5561, l_shoulder_roll: 0.1327, l_elbow: 1.9195, r_shoulder_pitch: 1.435, r_shoulder_roll: 0.2, r_elbow: 1.1104, l_hip_yaw: -0.0998, l_hip_roll: -0.0345,
    l_hip_pitch: 0.2976, l_knee: 0.6909, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0363, r_hip_yaw: -0.0922, r_hip_roll: 0.061, r_hip_pitch: 0.5893, r_knee: 0.6378, r_ankle_pitch: 0.1279, r_ankle_roll: -0.0595}
- beat: 13.5
  pose: {head_pan: -0.0935, head_tilt: -0.1622, l_shoulder_pitch: 0.5534, l_shoulder_roll: 0.1331, l_elbow: 1.9216, r_shoulder_pitch: 1.4367, r_shoulder_roll: 0.2, r_elbow: 1.1112, l_hip_yaw: -0.1221, l_hip_roll: -0.0277,
    l_hip_pitch: 0.3082, l_knee: 0.6927, l_ankle_pitch: 0.4677, l_ankle_roll: 0.0332, r_hip_yaw: -0.1143, r_hip_roll: 0.0668, r_hip_pitch: 0.5889, r_knee: 0.6338, r_ankle_pitch: 0.1283, r_ankle_roll: -0.0616}
- beat: 13.625
  pose: {head_pan: -0.0934, head_tilt: -0.1613, l_shoulder_pitch: 0.5645, l_shoulder_roll: 0.1356, l_elbow: 1.9181, r_shoulder_pitch: 1.4391, r_shoulder_roll: 0.2, r_elbow: 1.1123, l_hip_yaw: -0.1503, l_hip_roll: -0.0138,
    l_hip_pitch: 0.3171, l_knee: 0.6992, l_ankle_pitch: 0.4657, l_ankle_roll: 0.0273, r_hip_yaw: -0.1425, r_hip_roll: 0.0791, r_hip_pitch: 0.5814, r_knee: 0.6285, r_ankle_pitch: 0.1309, r_ankle_roll: -0.066}
- beat: 13.75
  pose: {head_pan: -0.0913, head_tilt: -0.1599, l_shoulder_pitch: 0.5703, l_shoulder_roll: 0.1383, l_elbow: 1.9174, r_shoulder_pitch: 1.4419, r_shoulder_roll: 0.2, r_elbow: 1.1128, l_hip_yaw: -0.1731, l_hip_roll: -0.0039,
    l_hip_pitch: 0.3193, l_knee: 0.7033, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0229, r_hip_yaw: -0.1657, r_hip_roll: 0.0876, r_hip_pitch: 0.5726, r_knee: 0.6272, r_ankle_pitch: 0.136, r_ankle_roll: -0.0689}
- beat: 13.875
  pose: {head_pan: -0.0896, head_tilt: -0.1585, l_shoulder_pitch: 0.5721, l_shoulder_roll: 0.1398, l_elbow: 1.9199, r_shoulder_pitch: 1.4445, r_shoulder_roll: 0.2, r_elbow: 1.1128, l_hip_yaw: -0.1844, l_hip_roll: 0.0012,
    l_hip_pitch: 0.3197, l_knee: 0.7055, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0207, r_hip_yaw: -0.1772, r_hip_roll: 0.0919, r_hip_pitch: 0.5677, r_knee: 0.6268, r_ankle_pitch: 0.1389, r_ankle_roll: -0.0704}
- beat: 14
  pose: {head_pan: -0.0885, head_tilt: -0.1576, l_shoulder_pitch: 0.573, l_shoulder_roll: 0.14, l_elbow: 1.9221, r_shoulder_pitch: 1.4461, r_shoulder_roll: 0.2, r_elbow: 1.1126, l_hip_yaw: -0.1894, l_hip_roll: 0.0038,
    l_hip_pitch: 0.32, l_knee: 0.7068, l_ankle_pitch: 0.4656, l_ankle_roll: 0.0196, r_hip_yaw: -0.1823, r_hip_roll: 0.0942, r_hip_pitch: 0.5653, r_knee: 0.6264, r_ankle_pitch: 0.1401, r_ankle_roll: -0.0711}
- beat: 14.125
  pose: {head_pan: -0.0876, head_tilt: -0.1567, l_shoulder_pitch: 0.5741, l_shoulder_roll: 0.1395, l_elbow: 1.9246, r_shoulder_pitch: 1.4475, r_shoulder_roll: 0.2, r_elbow: 1.1123, l_hip_yaw: -0.1931, l_hip_roll: 0.0062,
    l_hip_pitch: 0.3202, l_knee: 0.7081, l_ankle_pitch: 0.466, l_ankle_roll: 0.0186, r_hip_yaw: -0.1861, r_hip_roll: 0.0963, r_hip_pitch: 0.5633, r_knee: 0.6258, r_ankle_pitch: 0.141, r_ankle_roll: -0.0719}
- beat: 14.25
  pose: {head_pan: -0.0857, head_tilt: -0.1551, l_shoulder_pitch: 0.5758, l_shoulder_roll: 0.1371, l_elbow: 1.9287, r_shoulder_pitch: 1.4498, r_shoulder_roll: 0.2, r_elbow: 1.1116, l_hip_yaw: -0.1955, l_hip_roll: 0.0095,
    l_hip_pitch: 0.3208, l_knee: 0.7104, l_ankle_pitch: 0.4671, l_ankle_roll: 0.0173, r_hip_yaw: -0.1885, r_hip_roll: 0.0994, r_hip_pitch: 0.5611, r_knee: 0.6244, r_ankle_pitch: 0.1411, r_ankle_roll: -0.0729}
- beat: 14.375
  pose: {head_pan: -0.0817, head_tilt: -0.1526, l_shoulder_pitch: 0.5772, l_shoulder_roll: 0.1319, l_elbow: 1.9322, r_shoulder_pitch: 1.4513, r_shoulder_roll: 0.2, r_elbow: 1.1109, l_hip_yaw: -0.1901, l_hip_roll: 0.0132,
    l_hip_pitch: 0.3212, l_knee: 0.7143, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0163, r_hip_yaw: -0.1832, r_hip_roll: 0.1034, r_hip_pitch: 0.5599, r_knee: 0.6214, r_ankle_pitch: 0.1389, r_ankle_roll: -0.0742}
- beat: 14.5
  pose: {head_pan: -0.0749, head_tilt: -0.1501, l_shoulder_pitch: 0.5757, l_shoulder_roll: 0.1288, l_elbow: 1.9245, r_shoulder_pitch: 1.4443, r_shoulder_roll: 0.2, r_elbow: 1.1045, l_hip_yaw: -0.1686, l_hip_roll: 0.016,
    l_hip_pitch: 0.3189, l_knee: 0.7203, l_ankle_pitch: 0.4773, l_ankle_roll: 0.0162, r_hip_yaw: -0.1616, r_hip_roll: 0.1076, r_hip_pitch: 0.5598, r_knee: 0.6168, r_ankle_pitch: 0.1333, r_ankle_roll: -0.0756}
- beat: 14.625
  pose: {head_pan: -0.0685, head_tilt: -0.1501, l_shoulder_pitch: 0.5733, l_shoulder_roll: 0.1261, l_elbow: 1.8978, r_shoulder_pitch: 1.4266, r_shoulder_roll: 0.2, r_elbow: 1.0864, l_hip_yaw: -0.1311, l_hip_roll: 0.0175,
    l_hip_pitch: 0.3132, l_knee: 0.7278, l_ankle_pitch: 0.4883, l_ankle_roll: 0.017, r_hip_yaw: -0.1242, r_hip_roll: 0.111, r_hip_pitch: 0.561, r_knee: 0.6115, r_ankle_pitch: 0.1245, r_ankle_roll: -0.0768}
- beat: 14.75
  pose: {head_pan: -0.0642, head_tilt: -0.1508, l_shoulder_pitch: 0.573, l_shoulder_roll: 0.1211, l_elbow: 1.8684, r_shoulder_pitch: 1.4157, r_shoulder_roll: 0.2, r_elbow: 1.0654, l_hip_yaw: -0.0913, l_hip_roll: 0.0182,
    l_hip_pitch: 0.3086, l_knee: 0.7349, l_ankle_pitch: 0.4989, l_ankle_roll: 0.018, r_hip_yaw: -0.0844, r_hip_roll: 0.1132, r_hip_pitch: 0.5643, r_knee: 0.6058, r_ankle_pitch: 0.1146, r_ankle_roll: -0.0773}
- beat: 14.875
  pose: {head_pan: -0.0616, head_tilt: -0.1502, l_shoulder_pitch: 0.5756, l_shoulder_roll: 0.1196, l_elbow: 1.8505, r_shoulder_pitch: 1.4137, r_shoulder_roll: 0.2, r_elbow: 1.0509, l_hip_yaw: -0.0616, l_hip_roll: 0.019,
    l_hip_pitch: 0.3062, l_knee: 0.7401, l_ankle_pitch: 0.5064, l_ankle_roll: 0.0186, r_hip_yaw: -0.0546, r_hip_roll: 0.1148, r_hip_pitch: 0.5677, r_knee: 0.6012, r_ankle_pitch: 0.1066, r_ankle_roll: -0.0775}
- beat: 15
  pose: {head_pan: -0.0601, head_tilt: -0.1494, l_shoulder_pitch: 0.5783, l_shoulder_roll: 0.1196, l_elbow: 1.8411, r_shoulder_pitch: 1.4136, r_shoulder_roll: 0.2, r_elbow: 1.0428, l_hip_yaw: -0.0428, l_hip_roll: 0.0197,
    l_hip_pitch: 0.3049, l_knee: 0.7435, l_ankle_pitch: 0.5113, l_ankle_roll: 0.0188, r_hip_yaw: -0.0358, r_hip_roll: 0.1159, r_hip_pitch: 0.5698, r_knee: 0.5981, r_ankle_pitch: 0.1014, r_ankle_roll: -0.0777}
- beat: 15.125
  pose: {head_pan: -0.059, head_tilt: -0.1485, l_shoulder_pitch: 0.5824, l_shoulder_roll: 0.1207, l_elbow: 1.8334, r_shoulder_pitch: 1.414, r_shoulder_roll: 0.2, r_elbow: 1.0362, l_hip_yaw: -0.0228, l_hip_roll: 0.0208,
    l_hip_pitch: 0.3035, l_knee: 0.7474, l_ankle_pitch: 0.5166, l_ankle_roll: 0.0189, r_hip_yaw: -0.0157, r_hip_roll: 0.1172, r_hip_pitch: 0.5721, r_knee: 0.5948, r_ankle_pitch: 0.096, r_ankle_roll: -0.0778}
- beat: 15.25
  pose: {head_pan: -0.0578, head_tilt: -0.1471, l_shoulder_pitch: 0.5905, l_shoulder_roll: 0.1222, l_elbow: 1.823, r_shoulder_pitch: 1.4151, r_shoulder_roll: 0.2, r_elbow: 1.0282, l_hip_yaw: 0.0122, l_hip_roll: 0.0228,
    l_hip_pitch: 0.3011, l_knee: 0.754, l_ankle_pitch: 0.5258, l_ankle_roll: 0.0189, r_hip_yaw: 0.0193, r_hip_roll: 0.1193, r_hip_pitch: 0.5761, r_knee: 0.5891, r_ankle_pitch: 0.0865, r_ankle_roll: -0.0779}
- beat: 15.375
  pose: {head_pan: -0.058, head_tilt: -0.1458, l_shoulder_pitch: 0.6028, l_shoulder_roll: 0.1189, l_elbow: 1.813, r_shoulder_pitch: 1.419, r_shoulder_roll: 0.2, r_elbow: 1.0248, l_hip_yaw: 0.0691, l_hip_roll: 0.0239,
    l_hip_pitch: 0.2975, l_knee: 0.7629, l_ankle_pitch: 0.5396, l_ankle_roll: 0.0195, r_hip_yaw: 0.0763, r_hip_roll: 0.1196, r_hip_pitch: 0.5844, r_knee: 0.5809, r_ankle_pitch: 0.0712, r_ankle_roll: -0.0765}
- beat: 15.5
  pose: {head_pan: -0.0591, head_tilt: -0.146, l_shoulder_pitch: 0.6095, l_shoulder_roll: 0.1046, l_elbow: 1.8043, r_shoulder_pitch: 1.4246, r_shoulder_roll: 0.2, r_elbow: 1.0275, l_hip_yaw: 0.1397, l_hip_roll: 0.0167,
    l_hip_pitch: 0.2923, l_knee: 0.7669, l_ankle_pitch: 0.5524, l_ankle_roll: 0.0229, r_hip_yaw: 0.147, r_hip_roll: 0.1101, r_hip_pitch: 0.5993, r_knee: 0.5743, r_ankle_pitch: 0.0533, r_ankle_roll: -0.0707}
- beat: 15.625
  pose: {head_pan: -0.0586, head_tilt: -0.1476, l_shoulder_pitch: 0.6082, l_shoulder_roll: 0.0953, l_elbow: 1.7974, r_shoulder_pitch: 1.4237, r_shoulder_roll: 0.2, r_elbow: 1.0272, l_hip_yaw: 0.2085, l_hip_roll: 0.001,
    l_hip_pitch: 0.2845, l_knee: 0.7634, l_ankle_pitch: 0.5609, l_ankle_roll: 0.0287, r_hip_yaw: 0.2159, r_hip_roll: 0.0904, r_hip_pitch: 0.6168, r_knee: 0.5722, r_ankle_pitch: 0.0377, r_ankle_roll: -0.061}
- beat: 15.75
  pose: {head_pan: -0.0586, head_tilt: -0.1489, l_shoulder_pitch: 0.6091, l_shoulder_roll: 0.0973, l_elbow: 1.7961, r_shoulder_pitch: 1.4237, r_shoulder_roll: 0.2, r_elbow: 1.0246, l_hip_yaw: 0.2641, l_hip_roll: -0.0138,
    l_hip_pitch: 0.2776, l_knee: 0.7589, l_ankle_pitch: 0.5668, l_ankle_roll: 0.0337, r_hip_yaw: 0.2713, r_hip_roll: 0.0712, r_hip_pitch: 0.6315, r_knee: 0.5713, r_ankle_pitch: 0.0255, r_ankle_roll: -0.0516}
- beat: 15.875
  pose: {head_pan: -0.0596, head_tilt: -0.15, l_shoulder_pitch: 0.6116, l_shoulder_roll: 0.1005, l_elbow: 1.7968, r_shoulder_pitch: 1.425, r_shoulder_roll: 0.2, r_elbow: 1.023, l_hip_yaw: 0.2959, l_hip_roll: -0.0219,
    l_hip_pitch: 0.2742, l_knee: 0.7569, l_ankle_pitch: 0.5703, l_ankle_roll: 0.0362, r_hip_yaw: 0.3031, r_hip_roll: 0.06, r_hip_pitch: 0.6398, r_knee: 0.5703, r_ankle_pitch: 0.0183, r_ankle_roll: -0.0461}
- beat: 16
  pose: {head_pan: -0.0603, head_tilt: -0.1506, l_shoulder_pitch: 0.6132, l_shoulder_roll: 0.1021, l_elbow: 1.7974, r_shoulder_pitch: 1.4258, r_shoulder_roll: 0.2, r_elbow: 1.0223, l_hip_yaw: 0.3109, l_hip_roll: -0.0256,
    l_hip_pitch: 0.2726, l_knee: 0.7561, l_ankle_pitch: 0.5721, l_ankle_roll: 0.0373, r_hip_yaw: 0.3181, r_hip_roll: 0.0549, r_hip_pitch: 0.6436, r_knee: 0.5697, r_ankle_pitch: 0.0149, r_ankle_roll: -0.0435}
