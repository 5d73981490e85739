# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_065_068
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 65-68, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0492, head_tilt: -0.1297, l_shoulder_pitch: 0.8101, l_shoulder_roll: 0.5459, l_elbow: 1.6767, r_shoulder_pitch: 1.7861, r_shoulder_roll: -0.2647, r_elbow: 2.0437, l_hip_yaw: -0.1855,
    l_hip_roll: 0.1389, l_hip_pitch: 0.801, l_knee: 0.8962, l_ankle_pitch: 0.4764, l_ankle_roll: -0.0284, r_hip_yaw: -0.1514, r_hip_roll: 0.2219, r_hip_pitch: 0.9409, r_knee: 0.3646, r_ankle_pitch: -0.189,
    r_ankle_roll: -0.118}
- beat: 0.125
  pose: {head_pan: -0.0492, head_tilt: -0.1297, l_shoulder_pitch: 0.8099, l_shoulder_roll: 0.5531, l_elbow: 1.6733, r_shoulder_pitch: 1.7941, r_shoulder_roll: -0.2611, r_elbow: 2.0425, l_hip_yaw: -0.1912,
    l_hip_roll: 0.1527, l_hip_pitch: 0.7991, l_knee: 0.9, l_ankle_pitch: 0.4787, l_ankle_roll: -0.0341, r_hip_yaw: -0.1577, r_hip_roll: 0.2347, r_hip_pitch: 0.9342, r_knee: 0.3654, r_ankle_pitch: -0.1846,
    r_ankle_roll: -0.1224}
- beat: 0.25
  pose: {head_pan: -0.0493, head_tilt: -0.1293, l_shoulder_pitch: 0.8117, l_shoulder_roll: 0.5623, l_elbow: 1.6702, r_shoulder_pitch: 1.7991, r_shoulder_roll: -0.2546, r_elbow: 2.0405, l_hip_yaw: -0.1941,
    l_hip_roll: 0.1611, l_hip_pitch: 0.7993, l_knee: 0.9029, l_ankle_pitch: 0.4802, l_ankle_roll: -0.0376, r_hip_yaw: -0.1609, r_hip_roll: 0.2425, r_hip_pitch: 0.9311, r_knee: 0.3654, r_ankle_pitch: -0.1826,
    r_ankle_roll: -0.1253}
- beat: 0.375
  pose: {head_pan: -0.0498, head_tilt: -0.1295, l_shoulder_pitch: 0.8164, l_shoulder_roll: 0.5713, l_elbow: 1.6672, r_shoulder_pitch: 1.7984, r_shoulder_roll: -0.2489, r_elbow: 2.0387, l_hip_yaw: -0.1946,
    l_hip_roll: 0.1647, l_hip_pitch: 0.8, l_knee: 0.9048, l_ankle_pitch: 0.481, l_ankle_roll: -0.0392, r_hip_yaw: -0.1615, r_hip_roll: 0.2459, r_hip_pitch: 0.9303, r_knee: 0.3651, r_ankle_pitch: -0.1821,
    r_ankle_roll: -0.1267}
- beat: 0.5
  pose: {head_pan: -0.0501, head_tilt: -0.1304, l_shoulder_pitch: 0.8221, l_shoulder_roll: 0.5785, l_elbow: 1.6642, r_shoulder_pitch: 1.793, r_shoulder_roll: -0.2476, r_elbow: 2.0376, l_hip_yaw: -0.194,
    l_hip_roll: 0.164, l_hip_pitch: 0.7995, l_knee: 0.9047, l_ankle_pitch: 0.4812, l_ankle_roll: -0.0391, r_hip_yaw: -0.1609, r_hip_roll: 0.2453, r_hip_pitch: 0.9301, r_knee: 0.3652, r_ankle_pitch: -0.1822,
    r_ankle_roll: -0.1266}
- beat: 0.625
  pose: {head_pan: -0.0495, head_tilt: -0.1311, l_shoulder_pitch: 0.8276, l_shoulder_roll: 0.5834, l_elbow: 1.6611, r_shoulder_pitch: 1.786, r_shoulder_roll: -0.2511, r_elbow: 2.0371, l_hip_yaw: -0.1928,
    l_hip_roll: 0.1595, l_hip_pitch: 0.7967, l_knee: 0.9024, l_ankle_pitch: 0.4808, l_ankle_roll: -0.0374, r_hip_yaw: -0.1597, r_hip_roll: 0.2412, r_hip_pitch: 0.9298, r_knee: 0.3661, r_ankle_pitch: -0.182,
    r_ankle_roll: -0.1252}
- beat: 0.75
  pose: {head_pan: -0.0483, head_tilt: -0.1311, l_shoulder_pitch: 0.8328, l_shoulder_roll: 0.5855, l_elbow: 1.6592, r_shoulder_pitch: 1.7802, r_shoulder_roll: -0.2577, r_elbow: 2.0377, l_hip_yaw: -0.1904,
    l_hip_roll: 0.1528, l_hip_pitch: 0.7917, l_knee: 0.8992, l_ankle_pitch: 0.4807, l_ankle_roll: -0.0346, r_hip_yaw: -0.1573, r_hip_roll: 0.235, r_hip_pitch: 0.9288, r_knee: 0.3677, r_ankle_pitch: -0.1815,
    r_ankle_roll: -0.123}
- beat: 0.875
  pose: {head_pan: -0.0472, head_tilt: -0.131, l_shoulder_pitch: 0.8369, l_shoulder_roll: 0.5845, l_elbow: 1.6591, r_shoulder_pitch: 1.7778, r_shoulder_roll: -0.2657, r_elbow: 2.0398, l_hip_yaw: -0.186,
    l_hip_roll: 0.1442, l_hip_pitch: 0.7841, l_knee: 0.8959, l_ankle_pitch: 0.4817, l_ankle_roll: -0.031, r_hip_yaw: -0.153, r_hip_roll: 0.2272, r_hip_pitch: 0.9264, r_knee: 0.3698, r_ankle_pitch: -0.1806,
    r_ankle_roll: -0.1201}
- beat: 1
  pose: {head_pan: -0.0465, head_tilt: -0.1319, l_shoulder_pitch: 0.8398, l_shoulder_roll: 0.5824, l_elbow: 1.6586, r_shoulder_pitch: 1.7788, r_shoulder_roll: -0.274, r_elbow: 2.043, l_hip_yaw: -0.1797,
    l_hip_roll: 0.1346, l_hip_pitch: 0.7743, l_knee: 0.8929, l_ankle_pitch: 0.4838, l_ankle_roll: -0.027, r_hip_yaw: -0.1468, r_hip_roll: 0.2186, r_hip_pitch: 0.9227, r_knee: 0.3725, r_ankle_pitch: -0.1791,
    r_ankle_roll: -0.117}
- beat: 1.125
  pose: {head_pan: -0.0461, head_tilt: -0.1339, l_shoulder_pitch: 0.8418, l_shoulder_roll: 0.5832, l_elbow: 1.6553, r_shoulder_pitch: 1.7826, r_shoulder_roll: -0.2815, r_elbow: 2.0469, l_hip_yaw: -0.1715,
    l_hip_roll: 0.1248, l_hip_pitch: 0.7638, l_knee: 0.8906, l_ankle_pitch: 0.487, l_ankle_roll: -0.0228, r_hip_yaw: -0.1387, r_hip_roll: 0.2098, r_hip_pitch: 0.9186, r_knee: 0.3752, r_ankle_pitch: -0.1777,
    r_ankle_roll: -0.1138}
- beat: 1.25
  pose: {head_pan: -0.0456, head_tilt: -0.1358, l_shoulder_pitch: 0.844, l_shoulder_roll: 0.5879, l_elbow: 1.6493, r_shoulder_pitch: 1.7876, r_shoulder_roll: -0.2874, r_elbow: 2.0508, l_hip_yaw: -0.1615,
    l_hip_roll: 0.1144, l_hip_pitch: 0.7548, l_knee: 0.8892, l_ankle_pitch: 0.4905, l_ankle_roll: -0.0185, r_hip_yaw: -0.1288, r_hip_roll: 0.2006, r_hip_pitch: 0.9159, r_knee: 0.3772, r_ankle_pitch: -0.1774,
    r_ankle_roll: -0.1106}
- beat: 1.375
  pose: {head_pan: -0.0452, head_tilt: -0.1368, l_shoulder_pitch: 0.8495, l_shoulder_roll: 0.5952, l_elbow: 1.6398, r_shoulder_pitch: 1.7925, r_shoulder_roll: -0.2905, r_elbow: 2.0544, l_hip_yaw: -0.1492,
    l_hip_roll: 0.1028, l_hip_pitch: 0.7485, l_knee: 0.8888, l_ankle_pitch: 0.4941, l_ankle_roll: -0.0138, r_hip_yaw: -0.1163, r_hip_roll: 0.1902, r_hip_pitch: 0.9156, r_knee: 0.3781, r_ankle_pitch: -0.1789,
    r_ankle_roll: -0.1071}
- beat: 1.5
  pose: {head_pan: -0.0456, head_tilt: -0.1373, l_shoulder_pitch: 0.8617, l_shoulder_roll: 0.6037, l_elbow: 1.6257, r_shoulder_pitch: 1.7972, r_shoulder_roll: -0.2914, r_elbow: 2.0577, l_hip_yaw: -0.1344,
    l_hip_roll: 0.0895, l_hip_pitch: 0.7435, l_knee: 0.8891, l_ankle_pitch: 0.4979, l_ankle_roll: -0.0085, r_hip_yaw: -0.1013, r_hip_roll: 0.1781, r_hip_pitch: 0.917, r_knee: 0.3784, r_ankle_pitch: -0.1819,
    r_ankle_roll: -0.103}
- beat: 1.625
  pose: {head_pan: -0.0471, head_tilt: -0.1374, l_shoulder_pitch: 0.883, l_shoulder_roll: 0.6135, l_elbow: 1.6055, r_shoulder_pitch: 1.8052, r_shoulder_roll: -0.2911, r_elbow: 2.0615, l_hip_yaw: -0.1168,
    l_hip_roll: 0.0721, l_hip_pitch: 0.7402, l_knee: 0.8891, l_ankle_pitch: 0.5014, l_ankle_roll: -0.0017, r_hip_yaw: -0.0832, r_hip_roll: 0.1622, r_hip_pitch: 0.9212, r_knee: 0.3779, r_ankle_pitch: -0.1869,
    r_ankle_roll: -0.0976}
- beat: 1.75
  pose: {head_pan: -0.0496, head_tilt: -0.1375, l_shoulder_pitch: 0.9099, l_shoulder_roll: 0.6227, l_elbow: 1.5819, r_shoulder_pitch: 1.8168, r_shoulder_roll: -0.2914, r_elbow: 2.0657, l_hip_yaw: -0.0973,
    l_hip_roll: 0.0507, l_hip_pitch: 0.7391, l_knee: 0.8881, l_ankle_pitch: 0.5038, l_ankle_roll: 0.0067, r_hip_yaw: -0.0631, r_hip_roll: 0.1421, r_hip_pitch: 0.9287, r_knee: 0.3766, r_ankle_pitch: -0.194,
    r_ankle_roll: -0.0907}
- beat: 1.875
  pose: {head_pan: -0.053, head_tilt: -0.1387, l_shoulder_pitch: 0.9369, l_shoulder_roll: 0.6246, l_elbow: 1.5596, r_shoulder_pitch: 1.8265, r_shoulder_roll: -0.2942, r_elbow: 2.0682, l_hip_yaw: -0.078,
    l_hip_roll: 0.026, l_hip_pitch: 0.7391, l_knee: 0.8852, l_ankle_pitch: 0.5047, l_ankle_roll: 0.0164, r_hip_yaw: -0.0432, r_hip_roll: 0.1185, r_hip_pitch: 0.9383, r_knee: 0.3751, r_ankle_pitch: -0.2021,
    r_ankle_roll: -0.0823}
- beat: 2
  pose: {head_pan: -0.0562, head_tilt: -0.14, l_shoulder_pitch: 0.957, l_shoulder_roll: 0.6167, l_elbow: 1.5442, r_shoulder_pitch: 1.8312, r_shoulder_roll: -0.2988, r_elbow: 2.0679, l_hip_yaw: -0.061, l_hip_roll: 0.0011,
    l_hip_pitch: 0.7385, l_knee: 0.8806, l_ankle_pitch: 0.5044, l_ankle_roll: 0.0263, r_hip_yaw: -0.0256, r_hip_roll: 0.0943, r_hip_pitch: 0.9477, r_knee: 0.3741, r_ankle_pitch: -0.2097, r_ankle_roll: -0.0734}
- beat: 2.125
  pose: {head_pan: -0.059, head_tilt: -0.1393, l_shoulder_pitch: 0.9683, l_shoulder_roll: 0.6034, l_elbow: 1.5383, r_shoulder_pitch: 1.8337, r_shoulder_roll: -0.3024, r_elbow: 2.066, l_hip_yaw: -0.0461,
    l_hip_roll: -0.0205, l_hip_pitch: 0.7391, l_knee: 0.8773, l_ankle_pitch: 0.5044, l_ankle_roll: 0.0349, r_hip_yaw: -0.0102, r_hip_roll: 0.0731, r_hip_pitch: 0.9564, r_knee: 0.3726, r_ankle_pitch: -0.2167,
    r_ankle_roll: -0.0654}
- beat: 2.25
  pose: {head_pan: -0.0612, head_tilt: -0.1377, l_shoulder_pitch: 0.9782, l_shoulder_roll: 0.5918, l_elbow: 1.5358, r_shoulder_pitch: 1.8372, r_shoulder_roll: -0.304, r_elbow: 2.0641, l_hip_yaw: -0.0322,
    l_hip_roll: -0.0358, l_hip_pitch: 0.7426, l_knee: 0.8786, l_ankle_pitch: 0.5062, l_ankle_roll: 0.0411, r_hip_yaw: 0.0042, r_hip_roll: 0.058, r_hip_pitch: 0.9643, r_knee: 0.3701, r_ankle_pitch: -0.2237,
    r_ankle_roll: -0.0596}
- beat: 2.375
  pose: {head_pan: -0.0628, head_tilt: -0.1365, l_shoulder_pitch: 0.9903, l_shoulder_roll: 0.5857, l_elbow: 1.5311, r_shoulder_pitch: 1.8429, r_shoulder_roll: -0.305, r_elbow: 2.0632, l_hip_yaw: -0.0199,
    l_hip_roll: -0.0441, l_hip_pitch: 0.7475, l_knee: 0.8842, l_ankle_pitch: 0.5099, l_ankle_roll: 0.0445, r_hip_yaw: 0.0169, r_hip_roll: 0.0498, r_hip_pitch: 0.97, r_knee: 0.367, r_ankle_pitch: -0.2297,
    r_ankle_roll: -0.0564}
- beat: 2.5
  pose: {head_pan: -0.0638, head_tilt: -0.1353, l_shoulder_pitch: 0.9991, l_shoulder_roll: 0.5858, l_elbow: 1.5258, r_shoulder_pitch: 1.8518, r_shoulder_roll: -0.3048, r_elbow: 2.0629, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0486, l_hip_pitch: 0.7513, l_knee: 0.8904, l_ankle_pitch: 0.5142, l_ankle_roll: 0.0464, r_hip_yaw: 0.0278, r_hip_roll: 0.0454, r_hip_pitch: 0.9736, r_knee: 0.3645, r_ankle_pitch: -0.2341,
    r_ankle_roll: -0.0546}
- beat: 2.625
  pose: {head_pan: -0.0651, head_tilt: -0.1337, l_shoulder_pitch: 1.0008, l_shoulder_roll: 0.5911, l_elbow: 1.5229, r_shoulder_pitch: 1.8616, r_shoulder_roll: -0.3037, r_elbow: 2.0634, l_hip_yaw: 0.0002,
    l_hip_roll: -0.0517, l_hip_pitch: 0.7536, l_knee: 0.8957, l_ankle_pitch: 0.5182, l_ankle_roll: 0.0476, r_hip_yaw: 0.0373, r_hip_roll: 0.0423, r_hip_pitch: 0.976, r_knee: 0.3626, r_ankle_pitch: -0.2373,
    r_ankle_roll: -0.0534}
- beat: 2.75
  pose: {head_pan: -0.0671, head_tilt: -0.1321, l_shoulder_pitch: 0.9982, l_shoulder_roll: 0.5992, l_elbow: 1.5204, r_shoulder_pitch: 1.8682, r_shoulder_roll: -0.3029, r_elbow: 2.0645, l_hip_yaw: 0.0082,
    l_hip_roll: -0.0542, l_hip_pitch: 0.7549, l_knee: 0.9, l_ankle_pitch: 0.5219, l_ankle_roll: 0.0486, r_hip_yaw: 0.0454, r_hip_roll: 0.0398, r_hip_pitch: 0.9775, r_knee: 0.3612, r_ankle_pitch: -0.2397,
    r_ankle_roll: -0.0525}
- beat: 2.875
  pose: {head_pan: -0.0689, head_tilt: -0.1305, l_shoulder_pitch: 0.9947, l_shoulder_roll: 0.6062, l_elbow: 1.5161, r_shoulder_pitch: 1.8704, r_shoulder_roll: -0.3032, r_elbow: 2.0659, l_hip_yaw: 0.0152,
    l_hip_roll: -0.0567, l_hip_pitch: 0.755, l_knee: 0.9031, l_ankle_pitch: 0.5249, l_ankle_roll: 0.0495, r_hip_yaw: 0.0524, r_hip_roll: 0.0373, r_hip_pitch: 0.9784, r_knee: 0.3604, r_ankle_pitch: -0.2415,
    r_ankle_roll: -0.0516}
- beat: 3
  pose: {head_pan: -0.0704, head_tilt: -0.1283, l_shoulder_pitch: 0.9914, l_shoulder_roll: 0.6086, l_elbow: 1.5114, r_shoulder_pitch: 1.8696, r_shoulder_roll: -0.3046, r_elbow: 2.068, l_hip_yaw: 0.0217,
    l_hip_roll: -0.0601, l_hip_pitch: 0.7539, l_knee: 0.9048, l_ankle_pitch: 0.5273, l_ankle_roll: 0.0508, r_hip_yaw: 0.0588, r_hip_roll: 0.0338, r_hip_pitch: 0.9789, r_knee: 0.3601, r_ankle_pitch: -0.2428,
    r_ankle_roll: -0.0502}
- beat: 3.125
  pose: {head_pan: -0.0721, head_tilt: -0.1263, l_shoulder_pitch: 0.9906, l_shoulder_roll: 0.6062, l_elbow: 1.5078, r_shoulder_pitch: 1.8676, r_shoulder_roll: -0.3064, r_elbow: 2.0708, l_hip_yaw: 0.0286,
    l_hip_roll: -0.0646, l_hip_pitch: 0.7528, l_knee: 0.9061, l_ankle_pitch: 0.5297, l_ankle_roll: 0.0526, r_hip_yaw: 0.0656, r_hip_roll: 0.0292, r_hip_pitch: 0.9797, r_knee: 0.3597, r_ankle_pitch: -0.2443,
    r_ankle_roll: -0.0483}
- beat: 3.25
  pose: {head_pan: -0.0744, head_tilt: -0.1253, l_shoulder_pitch: 0.9965, l_shoulder_roll: 0.5994, l_elbow: 1.5038, r_shoulder_pitch: 1.8646, r_shoulder_roll: -0.3089, r_elbow: 2.0736, l_hip_yaw: 0.0367,
    l_hip_roll: -0.0695, l_hip_pitch: 0.7523, l_knee: 0.9085, l_ankle_pitch: 0.5325, l_ankle_roll: 0.0546, r_hip_yaw: 0.0737, r_hip_roll: 0.0242, r_hip_pitch: 0.981, r_knee: 0.359, r_ankle_pitch: -0.2465,
    r_ankle_roll: -0.0461}
- beat: 3.375
  pose: {head_pan: -0.0768, head_tilt: -0.1253, l_shoulder_pitch: 1.0091, l_shoulder_roll: 0.5897, l_elbow: 1.4973, r_shoulder_pitch: 1.8613, r_shoulder_roll: -0.3116, r_elbow: 2.0759, l_hip_yaw: 0.0458,
    l_hip_roll: -0.0742, l_hip_pitch: 0.7514, l_knee: 0.9116, l_ankle_pitch: 0.5361, l_ankle_roll: 0.0566, r_hip_yaw: 0.0827, r_hip_roll: 0.0194, r_hip_pitch: 0.9819, r_knee: 0.3583, r_ankle_pitch: -0.2487,
    r_ankle_roll: -0.044}
- beat: 3.5
  pose: {head_pan: -0.0787, head_tilt: -0.126, l_shoulder_pitch: 1.0244, l_shoulder_roll: 0.5775, l_elbow: 1.4887, r_shoulder_pitch: 1.8604, r_shoulder_roll: -0.314, r_elbow: 2.0774, l_hip_yaw: 0.0555,
    l_hip_roll: -0.0793, l_hip_pitch: 0.7471, l_knee: 0.9132, l_ankle_pitch: 0.5398, l_ankle_roll: 0.0588, r_hip_yaw: 0.0921, r_hip_roll: 0.0142, r_hip_pitch: 0.9809, r_knee: 0.3586, r_ankle_pitch: -0.2497,
    r_ankle_roll: -0.0416}
- beat: 3.625
  pose: {head_pan: -0.0803, head_tilt: -0.1267, l_shoulder_pitch: 1.0369, l_shoulder_roll: 0.5661, l_elbow: 1.4822, r_shoulder_pitch: 1.8632, r_shoulder_roll: -0.3145, r_elbow: 2.0783, l_hip_yaw: 0.0659,
    l_hip_roll: -0.0854, l_hip_pitch: 0.7392, l_knee: 0.9125, l_ankle_pitch: 0.5434, l_ankle_roll: 0.0613, r_hip_yaw: 0.102, r_hip_roll: 0.0079, r_hip_pitch: 0.9782, r_knee: 0.3601, r_ankle_pitch: -0.2494,
    r_ankle_roll: -0.0388}
- beat: 3.75
  pose: {head_pan: -0.0814, head_tilt: -0.1276, l_shoulder_pitch: 1.0426, l_shoulder_roll: 0.5614, l_elbow: 1.4804, r_shoulder_pitch: 1.8692, r_shoulder_roll: -0.3103, r_elbow: 2.0777, l_hip_yaw: 0.0777,
    l_hip_roll: -0.0933, l_hip_pitch: 0.7277, l_knee: 0.9094, l_ankle_pitch: 0.5469, l_ankle_roll: 0.0642, r_hip_yaw: 0.1132, r_hip_roll: -0.0003, r_hip_pitch: 0.9744, r_knee: 0.3626, r_ankle_pitch: -0.2483,
    r_ankle_roll: -0.0353}
- beat: 3.875
  pose: {head_pan: -0.0818, head_tilt: -0.129, l_shoulder_pitch: 1.0434, l_shoulder_roll: 0.5648, l_elbow: 1.481, r_shoulder_pitch: 1.8761, r_shoulder_roll: -0.3024, r_elbow: 2.0767, l_hip_yaw: 0.0911,
    l_hip_roll: -0.1028, l_hip_pitch: 0.7147, l_knee: 0.9051, l_ankle_pitch: 0.5504, l_ankle_roll: 0.0675, r_hip_yaw: 0.1259, r_hip_roll: -0.0102, r_hip_pitch: 0.9706, r_knee: 0.3655, r_ankle_pitch: -0.247,
    r_ankle_roll: -0.0313}
- beat: 4
  pose: {head_pan: -0.0816, head_tilt: -0.1311, l_shoulder_pitch: 1.0416, l_shoulder_roll: 0.5772, l_elbow: 1.4819, r_shoulder_pitch: 1.8817, r_shoulder_roll: -0.2935, r_elbow: 2.0767, l_hip_yaw: 0.1056,
    l_hip_roll: -0.1138, l_hip_pitch: 0.7026, l_knee: 0.9005, l_ankle_pitch: 0.5537, l_ankle_roll: 0.0712, r_hip_yaw: 0.1397, r_hip_roll: -0.0219, r_hip_pitch: 0.968, r_knee: 0.368, r_ankle_pitch: -0.2465,
    r_ankle_roll: -0.0267}
- beat: 4.125
  pose: {head_pan: -0.0811, head_tilt: -0.1341, l_shoulder_pitch: 1.0403, l_shoulder_roll: 0.5934, l_elbow: 1.4819, r_shoulder_pitch: 1.8837, r_shoulder_roll: -0.2864, r_elbow: 2.0767, l_hip_yaw: 0.1196,
    l_hip_roll: -0.1254, l_hip_pitch: 0.6939, l_knee: 0.897, l_ankle_pitch: 0.5565, l_ankle_roll: 0.0752, r_hip_yaw: 0.1532, r_hip_roll: -0.0344, r_hip_pitch: 0.9677, r_knee: 0.3694, r_ankle_pitch: -0.2475,
    r_ankle_roll: -0.0219}
- beat: 4.25
  pose: {head_pan: -0.0799, head_tilt: -0.138, l_shoulder_pitch: 1.0381, l_shoulder_roll: 0.6085, l_elbow: 1.4829, r_shoulder_pitch: 1.8814, r_shoulder_roll: -0.2804, r_elbow: 2.0745, l_hip_yaw: 0.1319,
    l_hip_roll: -0.1374, l_hip_pitch: 0.6905, l_knee: 0.8951, l_ankle_pitch: 0.5585, l_ankle_roll: 0.0792, r_hip_yaw: 0.1652, r_hip_roll: -0.0472, r_hip_pitch: 0.9705, r_knee: 0.3692, r_ankle_pitch: -0.2505,
    r_ankle_roll: -0.0168}
- beat: 4.375
  pose: {head_pan: -0.0783, head_tilt: -0.1418, l_shoulder_pitch: 1.0344, l_shoulder_roll: 0.62, l_elbow: 1.4866, r_shoulder_pitch: 1.877, r_shoulder_roll: -0.2755, r_elbow: 2.0709, l_hip_yaw: 0.1414, l_hip_roll: -0.1488,
    l_hip_pitch: 0.6921, l_knee: 0.8949, l_ankle_pitch: 0.5596, l_ankle_roll: 0.0832, r_hip_yaw: 0.1747, r_hip_roll: -0.0595, r_hip_pitch: 0.9758, r_knee: 0.3675, r_ankle_pitch: -0.2549, r_ankle_roll: -0.012}
- beat: 4.5
  pose: {head_pan: -0.0768, head_tilt: -0.1448, l_shoulder_pitch: 1.0319, l_shoulder_roll: 0.6266, l_elbow: 1.4927, r_shoulder_pitch: 1.8724, r_shoulder_roll: -0.2721, r_elbow: 2.0663, l_hip_yaw: 0.146,
    l_hip_roll: -0.1581, l_hip_pitch: 0.699, l_knee: 0.8962, l_ankle_pitch: 0.5593, l_ankle_roll: 0.0866, r_hip_yaw: 0.1796, r_hip_roll: -0.0695, r_hip_pitch: 0.9832, r_knee: 0.3646, r_ankle_pitch: -0.2603,
    r_ankle_roll: -0.0081}
- beat: 4.625
  pose: {head_pan: -0.075, head_tilt: -0.1465, l_shoulder_pitch: 1.0319, l_shoulder_roll: 0.6295, l_elbow: 1.4996, r_shoulder_pitch: 1.8683, r_shoulder_roll: -0.2685, r_elbow: 2.0593, l_hip_yaw: 0.1443,
    l_hip_roll: -0.1647, l_hip_pitch: 0.71, l_knee: 0.8979, l_ankle_pitch: 0.5569, l_ankle_roll: 0.0891, r_hip_yaw: 0.1785, r_hip_roll: -0.0764, r_hip_pitch: 0.9917, r_knee: 0.3611, r_ankle_pitch: -0.2657,
    r_ankle_roll: -0.0055}
- beat: 4.75
  pose: {head_pan: -0.0729, head_tilt: -0.1462, l_shoulder_pitch: 1.0333, l_shoulder_roll: 0.629, l_elbow: 1.507, r_shoulder_pitch: 1.8638, r_shoulder_roll: -0.2645, r_elbow: 2.0516, l_hip_yaw: 0.1356,
    l_hip_roll: -0.168, l_hip_pitch: 0.7234, l_knee: 0.8984, l_ankle_pitch: 0.552, l_ankle_roll: 0.0904, r_hip_yaw: 0.1707, r_hip_roll: -0.0796, r_hip_pitch: 1.0006, r_knee: 0.3576, r_ankle_pitch: -0.2703,
    r_ankle_roll: -0.0045}
- beat: 4.875
  pose: {head_pan: -0.071, head_tilt: -0.1442, l_shoulder_pitch: 1.0358, l_shoulder_roll: 0.6256, l_elbow: 1.5153, r_shoulder_pitch: 1.8573, r_shoulder_roll: -0.2622, r_elbow: 2.0467, l_hip_yaw: 0.1209,
    l_hip_roll: -0.1669, l_hip_pitch: 0.7384, l_knee: 0.8983, l_ankle_pitch: 0.5451, l_ankle_roll: 0.0902, r_hip_yaw: 0.1569, r_hip_roll: -0.0781, r_hip_pitch: 1.0088, r_knee: 0.3543, r_ankle_pitch: -0.2737,
    r_ankle_roll: -0.0055}
- beat: 5
  pose: {head_pan: -0.0695, head_tilt: -0.1417, l_shoulder_pitch: 1.039, l_shoulder_roll: 0.6217, l_elbow: 1.5239, r_shoulder_pitch: 1.8495, r_shoulder_roll: -0.2623, r_elbow: 2.0454, l_hip_yaw: 0.1025,
    l_hip_roll: -0.1604, l_hip_pitch: 0.7542, l_knee: 0.8992, l_ankle_pitch: 0.5379, l_ankle_roll: 0.088, r_hip_yaw: 0.1397, r_hip_roll: -0.0709, r_hip_pitch: 1.0158, r_knee: 0.3512, r_ankle_pitch: -0.2759,
    r_ankle_roll: -0.0088}
- beat: 5.125
  pose: {head_pan: -0.0685, head_tilt: -0.1394, l_shoulder_pitch: 1.0416, l_shoulder_roll: 0.6207, l_elbow: 1.532, r_shoulder_pitch: 1.8427, r_shoulder_roll: -0.2629, r_elbow: 2.0457, l_hip_yaw: 0.083,
    l_hip_roll: -0.1483, l_hip_pitch: 0.7701, l_knee: 0.902, l_ankle_pitch: 0.5316, l_ankle_roll: 0.0837, r_hip_yaw: 0.1212, r_hip_roll: -0.0579, r_hip_pitch: 1.0209, r_knee: 0.3482, r_ankle_pitch: -0.2769,
    r_ankle_roll: -0.0143}
- beat: 5.25
  pose: {head_pan: -0.0677, head_tilt: -0.1381, l_shoulder_pitch: 1.0428, l_shoulder_roll: 0.6232, l_elbow: 1.539, r_shoulder_pitch: 1.8386, r_shoulder_roll: -0.2624, r_elbow: 2.0458, l_hip_yaw: 0.0639,
    l_hip_roll: -0.132, l_hip_pitch: 0.7851, l_knee: 0.9066, l_ankle_pitch: 0.5265, l_ankle_roll: 0.0777, r_hip_yaw: 0.103, r_hip_roll: -0.0407, r_hip_pitch: 1.0241, r_knee: 0.3456, r_ankle_pitch: -0.2769,
    r_ankle_roll: -0.0215}
- beat: 5.375
  pose: {head_pan: -0.067, head_tilt: -0.1387, l_shoulder_pitch: 1.0428, l_shoulder_roll: 0.6282, l_elbow: 1.5436, r_shoulder_pitch: 1.8368, r_shoulder_roll: -0.2614, r_elbow: 2.0448, l_hip_yaw: 0.0458,
    l_hip_roll: -0.1118, l_hip_pitch: 0.7983, l_knee: 0.9126, l_ankle_pitch: 0.5228, l_ankle_roll: 0.0701, r_hip_yaw: 0.0855, r_hip_roll: -0.0198, r_hip_pitch: 1.0249, r_knee: 0.3434, r_ankle_pitch: -0.2755,
    r_ankle_roll: -0.0301}
- beat: 5.5
  pose: {head_pan: -0.0664, head_tilt: -0.1405, l_shoulder_pitch: 1.0433, l_shoulder_roll: 0.633, l_elbow: 1.5449, r_shoulder_pitch: 1.8351, r_shoulder_roll: -0.2611, r_elbow: 2.0431, l_hip_yaw: 0.0279,
    l_hip_roll: -0.0889, l_hip_pitch: 0.8095, l_knee: 0.9189, l_ankle_pitch: 0.5199, l_ankle_roll: 0.0614, r_hip_yaw: 0.0681, r_hip_roll: 0.0037, r_hip_pitch: 1.0236, r_knee: 0.3419, r_ankle_pitch: -0.2729,
    r_ankle_roll: -0.0396}
- beat: 5.625
  pose: {head_pan: -0.066, head_tilt: -0.1423, l_shoulder_pitch: 1.0459, l_shoulder_roll: 0.6364, l_elbow: 1.5423, r_shoulder_pitch: 1.8327, r_shoulder_roll: -0.2625, r_elbow: 2.041, l_hip_yaw: 0.0101,
    l_hip_roll: -0.0636, l_hip_pitch: 0.8187, l_knee: 0.9253, l_ankle_pitch: 0.5177, l_ankle_roll: 0.0516, r_hip_yaw: 0.0506, r_hip_roll: 0.0294, r_hip_pitch: 1.0202, r_knee: 0.341, r_ankle_pitch: -0.269,
    r_ankle_roll: -0.0498}
- beat: 5.75
  pose: {head_pan: -0.0657, head_tilt: -0.1428, l_shoulder_pitch: 1.0514, l_shoulder_roll: 0.6396, l_elbow: 1.5383, r_shoulder_pitch: 1.8296, r_shoulder_roll: -0.2641, r_elbow: 2.0389, l_hip_yaw: -0.0068,
    l_hip_roll: -0.0365, l_hip_pitch: 0.8269, l_knee: 0.9328, l_ankle_pitch: 0.5165, l_ankle_roll: 0.0412, r_hip_yaw: 0.0338, r_hip_roll: 0.0567, r_hip_pitch: 1.0157, r_knee: 0.3402, r_ankle_pitch: -0.2644,
    r_ankle_roll: -0.0604}
- beat: 5.875
  pose: {head_pan: -0.0648, head_tilt: -0.1415, l_shoulder_pitch: 1.0625, l_shoulder_roll: 0.6454, l_elbow: 1.533, r_shoulder_pitch: 1.8256, r_shoulder_roll: -0.2639, r_elbow: 2.036, l_hip_yaw: -0.0202,
    l_hip_roll: -0.0079, l_hip_pitch: 0.8339, l_knee: 0.9427, l_ankle_pitch: 0.5177, l_ankle_roll: 0.03, r_hip_yaw: 0.0202, r_hip_roll: 0.0851, r_hip_pitch: 1.0096, r_knee: 0.3394, r_ankle_pitch: -0.2597,
    r_ankle_roll: -0.0714}
- beat: 6
  pose: {head_pan: -0.0626, head_tilt: -0.1388, l_shoulder_pitch: 1.078, l_shoulder_roll: 0.6532, l_elbow: 1.5256, r_shoulder_pitch: 1.823, r_shoulder_roll: -0.2618, r_elbow: 2.0323, l_hip_yaw: -0.03, l_hip_roll: 0.0196,
    l_hip_pitch: 0.8381, l_knee: 0.9533, l_ankle_pitch: 0.521, l_ankle_roll: 0.0192, r_hip_yaw: 0.0101, r_hip_roll: 0.1123, r_hip_pitch: 1.0021, r_knee: 0.3391, r_ankle_pitch: -0.2545, r_ankle_roll: -0.0818}
- beat: 6.125
  pose: {head_pan: -0.0587, head_tilt: -0.1343, l_shoulder_pitch: 1.0949, l_shoulder_roll: 0.6607, l_elbow: 1.5172, r_shoulder_pitch: 1.8244, r_shoulder_roll: -0.2585, r_elbow: 2.0283, l_hip_yaw: -0.0344,
    l_hip_roll: 0.0422, l_hip_pitch: 0.8373, l_knee: 0.9629, l_ankle_pitch: 0.5262, l_ankle_roll: 0.0102, r_hip_yaw: 0.0051, r_hip_roll: 0.1346, r_hip_pitch: 0.993, r_knee: 0.3396, r_ankle_pitch: -0.2492,
    r_ankle_roll: -0.0902}
- beat: 6.25
  pose: {head_pan: -0.0545, head_tilt: -0.1291, l_shoulder_pitch: 1.1102, l_shoulder_roll: 0.6663, l_elbow: 1.5106, r_shoulder_pitch: 1.8272, r_shoulder_roll: -0.2549, r_elbow: 2.0248, l_hip_yaw: -0.0335,
    l_hip_roll: 0.059, l_hip_pitch: 0.8329, l_knee: 0.9716, l_ankle_pitch: 0.533, l_ankle_roll: 0.0036, r_hip_yaw: 0.0053, r_hip_roll: 0.1513, r_hip_pitch: 0.9835, r_knee: 0.3407, r_ankle_pitch: -0.2444,
    r_ankle_roll: -0.0964}
- beat: 6.375
  pose: {head_pan: -0.0517, head_tilt: -0.1252, l_shoulder_pitch: 1.1234, l_shoulder_roll: 0.6666, l_elbow: 1.5073, r_shoulder_pitch: 1.8271, r_shoulder_roll: -0.2533, r_elbow: 2.022, l_hip_yaw: -0.0266,
    l_hip_roll: 0.0691, l_hip_pitch: 0.8259, l_knee: 0.9798, l_ankle_pitch: 0.5413, l_ankle_roll: -0.0003, r_hip_yaw: 0.0115, r_hip_roll: 0.1613, r_hip_pitch: 0.9746, r_knee: 0.342, r_ankle_pitch: -0.2409,
    r_ankle_roll: -0.1}
- beat: 6.5
  pose: {head_pan: -0.0503, head_tilt: -0.1233, l_shoulder_pitch: 1.1362, l_shoulder_roll: 0.6605, l_elbow: 1.5054, r_shoulder_pitch: 1.8221, r_shoulder_roll: -0.2555, r_elbow: 2.02, l_hip_yaw: -0.0157,
    l_hip_roll: 0.0746, l_hip_pitch: 0.818, l_knee: 0.9879, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0022, r_hip_yaw: 0.0217, r_hip_roll: 0.167, r_hip_pitch: 0.9668, r_knee: 0.3432, r_ankle_pitch: -0.2386,
    r_ankle_roll: -0.1017}
- beat: 6.625
  pose: {head_pan: -0.0497, head_tilt: -0.1232, l_shoulder_pitch: 1.1491, l_shoulder_roll: 0.6485, l_elbow: 1.5025, r_shoulder_pitch: 1.8135, r_shoulder_roll: -0.2622, r_elbow: 2.0195, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0773, l_hip_pitch: 0.8095, l_knee: 0.9956, l_ankle_pitch: 0.5598, l_ankle_roll: -0.0028, r_hip_yaw: 0.0342, r_hip_roll: 0.1699, r_hip_pitch: 0.9598, r_knee: 0.3443, r_ankle_pitch: -0.2371,
    r_ankle_roll: -0.1023}
- beat: 6.75
  pose: {head_pan: -0.0486, head_tilt: -0.1228, l_shoulder_pitch: 1.1602, l_shoulder_roll: 0.6321, l_elbow: 1.4976, r_shoulder_pitch: 1.8065, r_shoulder_roll: -0.2713, r_elbow: 2.0205, l_hip_yaw: 0.0102,
    l_hip_roll: 0.0773, l_hip_pitch: 0.8003, l_knee: 1.0011, l_ankle_pitch: 0.5681, l_ankle_roll: -0.0023, r_hip_yaw: 0.0464, r_hip_roll: 0.1701, r_hip_pitch: 0.9534, r_knee: 0.3457, r_ankle_pitch: -0.2359,
    r_ankle_roll: -0.1018}
- beat: 6.875
  pose: {head_pan: -0.0461, head_tilt: -0.1204, l_shoulder_pitch: 1.1662, l_shoulder_roll: 0.6119, l_elbow: 1.4926, r_shoulder_pitch: 1.8054, r_shoulder_roll: -0.2801, r_elbow: 2.0231, l_hip_yaw: 0.021,
    l_hip_roll: 0.0729, l_hip_pitch: 0.7904, l_knee: 1.0022, l_ankle_pitch: 0.5736, l_ankle_roll: -0.0001, r_hip_yaw: 0.0567, r_hip_roll: 0.166, r_hip_pitch: 0.9483, r_knee: 0.3476, r_ankle_pitch: -0.2347,
    r_ankle_roll: -0.0996}
- beat: 7
  pose: {head_pan: -0.043, head_tilt: -0.1169, l_shoulder_pitch: 1.1675, l_shoulder_roll: 0.5914, l_elbow: 1.4897, r_shoulder_pitch: 1.8083, r_shoulder_roll: -0.2873, r_elbow: 2.0277, l_hip_yaw: 0.031,
    l_hip_roll: 0.0641, l_hip_pitch: 0.7813, l_knee: 1.0002, l_ankle_pitch: 0.5768, l_ankle_roll: 0.0038, r_hip_yaw: 0.0663, r_hip_roll: 0.1574, r_hip_pitch: 0.9456, r_knee: 0.3493, r_ankle_pitch: -0.2345,
    r_ankle_roll: -0.0959}
- beat: 7.125
  pose: {head_pan: -0.0407, head_tilt: -0.1149, l_shoulder_pitch: 1.1693, l_shoulder_roll: 0.5758, l_elbow: 1.488, r_shoulder_pitch: 1.8105, r_shoulder_roll: -0.2922, r_elbow: 2.0328, l_hip_yaw: 0.0426,
    l_hip_roll: 0.0524, l_hip_pitch: 0.775, l_knee: 0.9984, l_ankle_pitch: 0.5794, l_ankle_roll: 0.0087, r_hip_yaw: 0.0777, r_hip_roll: 0.146, r_hip_pitch: 0.946, r_knee: 0.3502, r_ankle_pitch: -0.2363,
    r_ankle_roll: -0.0912}
- beat: 7.25
  pose: {head_pan: -0.0395, head_tilt: -0.1157, l_shoulder_pitch: 1.1759, l_shoulder_roll: 0.5661, l_elbow: 1.4849, r_shoulder_pitch: 1.8102, r_shoulder_roll: -0.2942, r_elbow: 2.0359, l_hip_yaw: 0.0574,
    l_hip_roll: 0.0392, l_hip_pitch: 0.7719, l_knee: 0.9989, l_ankle_pitch: 0.5829, l_ankle_roll: 0.0141, r_hip_yaw: 0.0925, r_hip_roll: 0.1329, r_hip_pitch: 0.949, r_knee: 0.3498, r_ankle_pitch: -0.2402,
    r_ankle_roll: -0.0859}
- beat: 7.375
  pose: {head_pan: -0.0398, head_tilt: -0.1191, l_shoulder_pitch: 1.1877, l_shoulder_roll: 0.5603, l_elbow: 1.4793, r_shoulder_pitch: 1.8079, r_shoulder_roll: -0.2938, r_elbow: 2.0357, l_hip_yaw: 0.0756,
    l_hip_roll: 0.0256, l_hip_pitch: 0.7705, l_knee: 1.0018, l_ankle_pitch: 0.5879, l_ankle_roll: 0.0195, r_hip_yaw: 0.1107, r_hip_roll: 0.1192, r_hip_pitch: 0.9532, r_knee: 0.3486, r_ankle_pitch: -0.2455,
    r_ankle_roll: -0.0804}
- beat: 7.5
  pose: {head_pan: -0.0418, head_tilt: -0.1238, l_shoulder_pitch: 1.2035, l_shoulder_roll: 0.5557, l_elbow: 1.471, r_shoulder_pitch: 1.8051, r_shoulder_roll: -0.2925, r_elbow: 2.0337, l_hip_yaw: 0.0965,
    l_hip_roll: 0.0126, l_hip_pitch: 0.7693, l_knee: 1.0069, l_ankle_pitch: 0.5945, l_ankle_roll: 0.0246, r_hip_yaw: 0.1314, r_hip_roll: 0.1059, r_hip_pitch: 0.9575, r_knee: 0.3472, r_ankle_pitch: -0.2513,
    r_ankle_roll: -0.075}
- beat: 7.625
  pose: {head_pan: -0.0443, head_tilt: -0.1282, l_shoulder_pitch: 1.2197, l_shoulder_roll: 0.5513, l_elbow: 1.4622, r_shoulder_pitch: 1.8049, r_shoulder_roll: -0.2907, r_elbow: 2.0322, l_hip_yaw: 0.1184,
    l_hip_roll: -0.001, l_hip_pitch: 0.7669, l_knee: 1.0114, l_ankle_pitch: 0.6013, l_ankle_roll: 0.0299, r_hip_yaw: 0.153, r_hip_roll: 0.0917, r_hip_pitch: 0.9613, r_knee: 0.3459, r_ankle_pitch: -0.257,
    r_ankle_roll: -0.069}
- beat: 7.75
  pose: {head_pan: -0.0464, head_tilt: -0.1311, l_shoulder_pitch: 1.2321, l_shoulder_roll: 0.5494, l_elbow: 1.4571, r_shoulder_pitch: 1.808, r_shoulder_roll: -0.2867, r_elbow: 2.0323, l_hip_yaw: 0.1409,
    l_hip_roll: -0.0189, l_hip_pitch: 0.7625, l_knee: 1.0127, l_ankle_pitch: 0.6071, l_ankle_roll: 0.0367, r_hip_yaw: 0.1752, r_hip_roll: 0.073, r_hip_pitch: 0.9655, r_knee: 0.3451, r_ankle_pitch: -0.2626,
    r_ankle_roll: -0.0613}
- beat: 7.875
  pose: {head_pan: -0.0485, head_tilt: -0.1331, l_shoulder_pitch: 1.2404, l_shoulder_roll: 0.5509, l_elbow: 1.456, r_shoulder_pitch: 1.8095, r_shoulder_roll: -0.2803, r_elbow: 2.0334, l_hip_yaw: 0.1638,
    l_hip_roll: -0.0419, l_hip_pitch: 0.7566, l_knee: 1.0104, l_ankle_pitch: 0.6112, l_ankle_roll: 0.0454, r_hip_yaw: 0.1977, r_hip_roll: 0.0488, r_hip_pitch: 0.9708, r_knee: 0.3447, r_ankle_pitch: -0.2686,
    r_ankle_roll: -0.0514}
- beat: 8
  pose: {head_pan: -0.0504, head_tilt: -0.135, l_shoulder_pitch: 1.2455, l_shoulder_roll: 0.555, l_elbow: 1.4555, r_shoulder_pitch: 1.8074, r_shoulder_roll: -0.2735, r_elbow: 2.0334, l_hip_yaw: 0.1859,
    l_hip_roll: -0.0711, l_hip_pitch: 0.7479, l_knee: 1.0025, l_ankle_pitch: 0.6128, l_ankle_roll: 0.0561, r_hip_yaw: 0.2192, r_hip_roll: 0.018, r_hip_pitch: 0.9766, r_knee: 0.3451, r_ankle_pitch: -0.2742,
    r_ankle_roll: -0.039}
- beat: 8.125
  pose: {head_pan: -0.0519, head_tilt: -0.1371, l_shoulder_pitch: 1.249, l_shoulder_roll: 0.5608, l_elbow: 1.4533, r_shoulder_pitch: 1.8052, r_shoulder_roll: -0.267, r_elbow: 2.0297, l_hip_yaw: 0.2065,
    l_hip_roll: -0.105, l_hip_pitch: 0.7353, l_knee: 0.9886, l_ankle_pitch: 0.6117, l_ankle_roll: 0.0684, r_hip_yaw: 0.2391, r_hip_roll: -0.018, r_hip_pitch: 0.9819, r_knee: 0.3467, r_ankle_pitch: -0.2787,
    r_ankle_roll: -0.0245}
- beat: 8.25
  pose: {head_pan: -0.0532, head_tilt: -0.1385, l_shoulder_pitch: 1.2504, l_shoulder_roll: 0.5688, l_elbow: 1.4517, r_shoulder_pitch: 1.8041, r_shoulder_roll: -0.2602, r_elbow: 2.0221, l_hip_yaw: 0.2251,
    l_hip_roll: -0.1425, l_hip_pitch: 0.7193, l_knee: 0.9693, l_ankle_pitch: 0.6082, l_ankle_roll: 0.0819, r_hip_yaw: 0.2568, r_hip_roll: -0.058, r_hip_pitch: 0.9866, r_knee: 0.3495, r_ankle_pitch: -0.282,
    r_ankle_roll: -0.0083}
- beat: 8.375
  pose: {head_pan: -0.0547, head_tilt: -0.1384, l_shoulder_pitch: 1.2508, l_shoulder_roll: 0.5765, l_elbow: 1.4523, r_shoulder_pitch: 1.801, r_shoulder_roll: -0.2545, r_elbow: 2.015, l_hip_yaw: 0.241, l_hip_roll: -0.1797,
    l_hip_pitch: 0.7043, l_knee: 0.9489, l_ankle_pitch: 0.6034, l_ankle_roll: 0.0951, r_hip_yaw: 0.2717, r_hip_roll: -0.098, r_hip_pitch: 0.9918, r_knee: 0.3522, r_ankle_pitch: -0.2849, r_ankle_roll: 0.0079}
- beat: 8.5
  pose: {head_pan: -0.0557, head_tilt: -0.136, l_shoulder_pitch: 1.2503, l_shoulder_roll: 0.5827, l_elbow: 1.4547, r_shoulder_pitch: 1.7964, r_shoulder_roll: -0.2513, r_elbow: 2.0116, l_hip_yaw: 0.2516,
    l_hip_roll: -0.2129, l_hip_pitch: 0.692, l_knee: 0.9288, l_ankle_pitch: 0.5973, l_ankle_roll: 0.1068, r_hip_yaw: 0.2816, r_hip_roll: -0.1339, r_hip_pitch: 0.9973, r_knee: 0.3548, r_ankle_pitch: -0.2871,
    r_ankle_roll: 0.0224}
- beat: 8.625
  pose: {head_pan: -0.0554, head_tilt: -0.1334, l_shoulder_pitch: 1.2461, l_shoulder_roll: 0.5897, l_elbow: 1.4589, r_shoulder_pitch: 1.7942, r_shoulder_roll: -0.2487, r_elbow: 2.0108, l_hip_yaw: 0.2584,
    l_hip_roll: -0.2411, l_hip_pitch: 0.6803, l_knee: 0.9093, l_ankle_pitch: 0.5907, l_ankle_roll: 0.1165, r_hip_yaw: 0.2878, r_hip_roll: -0.1644, r_hip_pitch: 1.0014, r_knee: 0.3576, r_ankle_pitch: -0.2879,
    r_ankle_roll: 0.0346}
- beat: 8.75
  pose: {head_pan: -0.0546, head_tilt: -0.1329, l_shoulder_pitch: 1.2371, l_shoulder_roll: 0.5989, l_elbow: 1.4643, r_shoulder_pitch: 1.7957, r_shoulder_roll: -0.2456, r_elbow: 2.0113, l_hip_yaw: 0.264,
    l_hip_roll: -0.2623, l_hip_pitch: 0.6692, l_knee: 0.8929, l_ankle_pitch: 0.5854, l_ankle_roll: 0.1236, r_hip_yaw: 0.2927, r_hip_roll: -0.1877, r_hip_pitch: 1.0035, r_knee: 0.3606, r_ankle_pitch: -0.2876,
    r_ankle_roll: 0.0439}
- beat: 8.875
  pose: {head_pan: -0.0543, head_tilt: -0.1344, l_shoulder_pitch: 1.2274, l_shoulder_roll: 0.6071, l_elbow: 1.4677, r_shoulder_pitch: 1.7985, r_shoulder_roll: -0.2432, r_elbow: 2.0124, l_hip_yaw: 0.2697,
    l_hip_roll: -0.2771, l_hip_pitch: 0.6603, l_knee: 0.8817, l_ankle_pitch: 0.5826, l_ankle_roll: 0.1285, r_hip_yaw: 0.2978, r_hip_roll: -0.2041, r_hip_pitch: 1.0045, r_knee: 0.3628, r_ankle_pitch: -0.2872,
    r_ankle_roll: 0.0506}
- beat: 9
  pose: {head_pan: -0.0546, head_tilt: -0.1361, l_shoulder_pitch: 1.2205, l_shoulder_roll: 0.6122, l_elbow: 1.4672, r_shoulder_pitch: 1.8012, r_shoulder_roll: -0.2429, r_elbow: 2.0136, l_hip_yaw: 0.2753,
    l_hip_roll: -0.2857, l_hip_pitch: 0.6544, l_knee: 0.876, l_ankle_pitch: 0.582, l_ankle_roll: 0.1313, r_hip_yaw: 0.3029, r_hip_roll: -0.2138, r_hip_pitch: 1.0047, r_knee: 0.3641, r_ankle_pitch: -0.287,
    r_ankle_roll: 0.0546}
- beat: 9.125
  pose: {head_pan: -0.0551, head_tilt: -0.137, l_shoulder_pitch: 1.2177, l_shoulder_roll: 0.6151, l_elbow: 1.4637, r_shoulder_pitch: 1.8044, r_shoulder_roll: -0.2439, r_elbow: 2.0144, l_hip_yaw: 0.2796,
    l_hip_roll: -0.2895, l_hip_pitch: 0.6508, l_knee: 0.8739, l_ankle_pitch: 0.5825, l_ankle_roll: 0.1325, r_hip_yaw: 0.3069, r_hip_roll: -0.2183, r_hip_pitch: 1.0043, r_knee: 0.3648, r_ankle_pitch: -0.2869,
    r_ankle_roll: 0.0566}
- beat: 9.25
  pose: {head_pan: -0.0555, head_tilt: -0.1375, l_shoulder_pitch: 1.2187, l_shoulder_roll: 0.6159, l_elbow: 1.4603, r_shoulder_pitch: 1.8079, r_shoulder_roll: -0.2451, r_elbow: 2.0146, l_hip_yaw: 0.2818,
    l_hip_roll: -0.2893, l_hip_pitch: 0.6493, l_knee: 0.8742, l_ankle_pitch: 0.5834, l_ankle_roll: 0.1323, r_hip_yaw: 0.3089, r_hip_roll: -0.2184, r_hip_pitch: 1.0034, r_knee: 0.365, r_ankle_pitch: -0.2866,
    r_ankle_roll: 0.0567}
- beat: 9.375
  pose: {head_pan: -0.0561, head_tilt: -0.1384, l_shoulder_pitch: 1.2219, l_shoulder_roll: 0.6138, l_elbow: 1.4605, r_shoulder_pitch: 1.8106, r_shoulder_roll: -0.2457, r_elbow: 2.0145, l_hip_yaw: 0.2814,
    l_hip_roll: -0.2848, l_hip_pitch: 0.6503, l_knee: 0.8772, l_ankle_pitch: 0.5848, l_ankle_roll: 0.1308, r_hip_yaw: 0.3087, r_hip_roll: -0.2134, r_hip_pitch: 1.0022, r_knee: 0.3648, r_ankle_pitch: -0.2863,
    r_ankle_roll: 0.0547}
- beat: 9.5
  pose: {head_pan: -0.057, head_tilt: -0.1399, l_shoulder_pitch: 1.2251, l_shoulder_roll: 0.6093, l_elbow: 1.4655, r_shoulder_pitch: 1.8119, r_shoulder_roll: -0.2459, r_elbow: 2.0146, l_hip_yaw: 0.2773,
    l_hip_roll: -0.2747, l_hip_pitch: 0.654, l_knee: 0.8831, l_ankle_pitch: 0.5863, l_ankle_roll: 0.1275, r_hip_yaw: 0.3049, r_hip_roll: -0.2021, r_hip_pitch: 1.0004, r_knee: 0.364, r_ankle_pitch: -0.2857,
    r_ankle_roll: 0.0501}
- beat: 9.625
  pose: {head_pan: -0.0582, head_tilt: -0.1416, l_shoulder_pitch: 1.2255, l_shoulder_roll: 0.603, l_elbow: 1.4747, r_shoulder_pitch: 1.8124, r_shoulder_roll: -0.2462, r_elbow: 2.0147, l_hip_yaw: 0.2666,
    l_hip_roll: -0.2578, l_hip_pitch: 0.6615, l_knee: 0.8913, l_ankle_pitch: 0.587, l_ankle_roll: 0.1218, r_hip_yaw: 0.295, r_hip_roll: -0.1831, r_hip_pitch: 0.9981, r_knee: 0.3628, r_ankle_pitch: -0.2842,
    r_ankle_roll: 0.0421}
- beat: 9.75
  pose: {head_pan: -0.059, head_tilt: -0.143, l_shoulder_pitch: 1.2229, l_shoulder_roll: 0.5957, l_elbow: 1.4845, r_shoulder_pitch: 1.8129, r_shoulder_roll: -0.246, r_elbow: 2.0141, l_hip_yaw: 0.2473, l_hip_roll: -0.2351,
    l_hip_pitch: 0.6734, l_knee: 0.9004, l_ankle_pitch: 0.5855, l_ankle_roll: 0.1142, r_hip_yaw: 0.2768, r_hip_roll: -0.1572, r_hip_pitch: 0.996, r_knee: 0.3611, r_ankle_pitch: -0.2821, r_ankle_roll: 0.0311}
- beat: 9.875
  pose: {head_pan: -0.0591, head_tilt: -0.1437, l_shoulder_pitch: 1.2159, l_shoulder_roll: 0.5893, l_elbow: 1.4918, r_shoulder_pitch: 1.8127, r_shoulder_roll: -0.2432, r_elbow: 2.0126, l_hip_yaw: 0.2179,
    l_hip_roll: -0.2072, l_hip_pitch: 0.69, l_knee: 0.9093, l_ankle_pitch: 0.5807, l_ankle_roll: 0.1047, r_hip_yaw: 0.249, r_hip_roll: -0.1255, r_hip_pitch: 0.9946, r_knee: 0.3591, r_ankle_pitch: -0.2791,
    r_ankle_roll: 0.0174}
- beat: 10
  pose: {head_pan: -0.0591, head_tilt: -0.1439, l_shoulder_pitch: 1.2039, l_shoulder_roll: 0.5868, l_elbow: 1.4973, r_shoulder_pitch: 1.8105, r_shoulder_roll: -0.2387, r_elbow: 2.0129, l_hip_yaw: 0.1816,
    l_hip_roll: -0.1753, l_hip_pitch: 0.7091, l_knee: 0.9172, l_ankle_pitch: 0.5735, l_ankle_roll: 0.0935, r_hip_yaw: 0.2145, r_hip_roll: -0.0898, r_hip_pitch: 0.9933, r_knee: 0.3571, r_ankle_pitch: -0.2751,
    r_ankle_roll: 0.0019}
- beat: 10.125
  pose: {head_pan: -0.0595, head_tilt: -0.1438, l_shoulder_pitch: 1.1872, l_shoulder_roll: 0.5899, l_elbow: 1.5022, r_shoulder_pitch: 1.8066, r_shoulder_roll: -0.2355, r_elbow: 2.0177, l_hip_yaw: 0.1395,
    l_hip_roll: -0.1394, l_hip_pitch: 0.7279, l_knee: 0.9227, l_ankle_pitch: 0.564, l_ankle_roll: 0.0804, r_hip_yaw: 0.174, r_hip_roll: -0.0504, r_hip_pitch: 0.9907, r_knee: 0.3557, r_ankle_pitch: -0.269,
    r_ankle_roll: -0.015}
- beat: 10.25
  pose: {head_pan: -0.06, head_tilt: -0.1436, l_shoulder_pitch: 1.1688, l_shoulder_roll: 0.5956, l_elbow: 1.5066, r_shoulder_pitch: 1.8029, r_shoulder_roll: -0.2353, r_elbow: 2.0246, l_hip_yaw: 0.0937,
    l_hip_roll: -0.1017, l_hip_pitch: 0.7433, l_knee: 0.9242, l_ankle_pitch: 0.5525, l_ankle_roll: 0.0663, r_hip_yaw: 0.1294, r_hip_roll: -0.0099, r_hip_pitch: 0.9858, r_knee: 0.3558, r_ankle_pitch: -0.2603,
    r_ankle_roll: -0.0322}
- beat: 10.375
  pose: {head_pan: -0.0605, head_tilt: -0.1433, l_shoulder_pitch: 1.1535, l_shoulder_roll: 0.6022, l_elbow: 1.5099, r_shoulder_pitch: 1.799, r_shoulder_roll: -0.2383, r_elbow: 2.0307, l_hip_yaw: 0.0448,
    l_hip_roll: -0.063, l_hip_pitch: 0.7537, l_knee: 0.9205, l_ankle_pitch: 0.539, l_ankle_roll: 0.0514, r_hip_yaw: 0.0812, r_hip_roll: 0.0302, r_hip_pitch: 0.9781, r_knee: 0.3577, r_ankle_pitch: -0.2487,
    r_ankle_roll: -0.0487}
- beat: 10.5
  pose: {head_pan: -0.061, head_tilt: -0.143, l_shoulder_pitch: 1.1447, l_shoulder_roll: 0.6079, l_elbow: 1.5122, r_shoulder_pitch: 1.7932, r_shoulder_roll: -0.2426, r_elbow: 2.0356, l_hip_yaw: -0.005,
    l_hip_roll: -0.0234, l_hip_pitch: 0.7618, l_knee: 0.9149, l_ankle_pitch: 0.5251, l_ankle_roll: 0.0358, r_hip_yaw: 0.0316, r_hip_roll: 0.0702, r_hip_pitch: 0.969, r_knee: 0.3602, r_ankle_pitch: -0.2358,
    r_ankle_roll: -0.0646}
- beat: 10.625
  pose: {head_pan: -0.0609, head_tilt: -0.1423, l_shoulder_pitch: 1.1416, l_shoulder_roll: 0.6122, l_elbow: 1.5142, r_shoulder_pitch: 1.7856, r_shoulder_roll: -0.2451, r_elbow: 2.0404, l_hip_yaw: -0.0532,
    l_hip_roll: 0.0167, l_hip_pitch: 0.7695, l_knee: 0.9094, l_ankle_pitch: 0.5118, l_ankle_roll: 0.0197, r_hip_yaw: -0.0169, r_hip_roll: 0.1092, r_hip_pitch: 0.9598, r_knee: 0.3626, r_ankle_pitch: -0.223,
    r_ankle_roll: -0.0797}
- beat: 10.75
  pose: {head_pan: -0.0601, head_tilt: -0.141, l_shoulder_pitch: 1.1394, l_shoulder_roll: 0.6174, l_elbow: 1.5155, r_shoulder_pitch: 1.7799, r_shoulder_roll: -0.2445, r_elbow: 2.0454, l_hip_yaw: -0.0977,
    l_hip_roll: 0.0559, l_hip_pitch: 0.7777, l_knee: 0.9051, l_ankle_pitch: 0.4999, l_ankle_roll: 0.0037, r_hip_yaw: -0.062, r_hip_roll: 0.1465, r_hip_pitch: 0.9516, r_knee: 0.3643, r_ankle_pitch: -0.2113,
    r_ankle_roll: -0.0936}
- beat: 10.875
  pose: {head_pan: -0.0587, head_tilt: -0.1396, l_shoulder_pitch: 1.1381, l_shoulder_roll: 0.6261, l_elbow: 1.5124, r_shoulder_pitch: 1.7784, r_shoulder_roll: -0.2408, r_elbow: 2.0488, l_hip_yaw: -0.1353,
    l_hip_roll: 0.093, l_hip_pitch: 0.7871, l_knee: 0.9034, l_ankle_pitch: 0.4904, l_ankle_roll: -0.0118, r_hip_yaw: -0.1002, r_hip_roll: 0.1808, r_hip_pitch: 0.9454, r_knee: 0.3647, r_ankle_pitch: -0.2018,
    r_ankle_roll: -0.1062}
- beat: 11
  pose: {head_pan: -0.0573, head_tilt: -0.139, l_shoulder_pitch: 1.1387, l_shoulder_roll: 0.638, l_elbow: 1.5033, r_shoulder_pitch: 1.7786, r_shoulder_roll: -0.2351, r_elbow: 2.0479, l_hip_yaw: -0.165,
    l_hip_roll: 0.127, l_hip_pitch: 0.7972, l_knee: 0.9044, l_ankle_pitch: 0.4836, l_ankle_roll: -0.0261, r_hip_yaw: -0.1307, r_hip_roll: 0.2119, r_hip_pitch: 0.9409, r_knee: 0.364, r_ankle_pitch: -0.1947,
    r_ankle_roll: -0.1174}
- beat: 11.125
  pose: {head_pan: -0.0564, head_tilt: -0.1391, l_shoulder_pitch: 1.1408, l_shoulder_roll: 0.6513, l_elbow: 1.4903, r_shoulder_pitch: 1.7776, r_shoulder_roll: -0.2285, r_elbow: 2.0422, l_hip_yaw: -0.185,
    l_hip_roll: 0.1557, l_hip_pitch: 0.8069, l_knee: 0.9085, l_ankle_pitch: 0.4804, l_ankle_roll: -0.0382, r_hip_yaw: -0.1513, r_hip_roll: 0.2379, r_hip_pitch: 0.9379, r_knee: 0.3624, r_ankle_pitch: -0.1902,
    r_ankle_roll: -0.1268}
- beat: 11.25
  pose: {head_pan: -0.0559, head_tilt: -0.1391, l_shoulder_pitch: 1.1423, l_shoulder_roll: 0.6609, l_elbow: 1.4794, r_shoulder_pitch: 1.7757, r_shoulder_roll: -0.2228, r_elbow: 2.0358, l_hip_yaw: -0.196,
    l_hip_roll: 0.1776, l_hip_pitch: 0.8149, l_knee: 0.9146, l_ankle_pitch: 0.4802, l_ankle_roll: -0.0474, r_hip_yaw: -0.1628, r_hip_roll: 0.2579, r_hip_pitch: 0.9359, r_knee: 0.3604, r_ankle_pitch: -0.1877,
    r_ankle_roll: -0.134}
- beat: 11.375
  pose: {head_pan: -0.056, head_tilt: -0.1391, l_shoulder_pitch: 1.1431, l_shoulder_roll: 0.6623, l_elbow: 1.4748, r_shoulder_pitch: 1.7742, r_shoulder_roll: -0.2193, r_elbow: 2.0331, l_hip_yaw: -0.1984,
    l_hip_roll: 0.192, l_hip_pitch: 0.8209, l_knee: 0.9225, l_ankle_pitch: 0.4829, l_ankle_roll: -0.0532, r_hip_yaw: -0.1654, r_hip_roll: 0.2713, r_hip_pitch: 0.9346, r_knee: 0.3584, r_ankle_pitch: -0.1872,
    r_ankle_roll: -0.1388}
- beat: 11.5
  pose: {head_pan: -0.0565, head_tilt: -0.1394, l_shoulder_pitch: 1.1453, l_shoulder_roll: 0.657, l_elbow: 1.4756, r_shoulder_pitch: 1.7738, r_shoulder_roll: -0.2172, r_elbow: 2.0338, l_hip_yaw: -0.1938,
    l_hip_roll: 0.1998, l_hip_pitch: 0.8259, l_knee: 0.9319, l_ankle_pitch: 0.4878, l_ankle_roll: -0.0561, r_hip_yaw: -0.1608, r_hip_roll: 0.2789, r_hip_pitch: 0.9344, r_knee: 0.3562, r_ankle_pitch: -0.1886,
    r_ankle_roll: -0.1415}
- beat: 11.625
  pose: {head_pan: -0.0568, head_tilt: -0.1397, l_shoulder_pitch: 1.1505, l_shoulder_roll: 0.6494, l_elbow: 1.4788, r_shoulder_pitch: 1.7738, r_shoulder_roll: -0.2155, r_elbow: 2.0348, l_hip_yaw: -0.185,
    l_hip_roll: 0.2021, l_hip_pitch: 0.8313, l_knee: 0.9414, l_ankle_pitch: 0.493, l_ankle_roll: -0.0567, r_hip_yaw: -0.1517, r_hip_roll: 0.2816, r_hip_pitch: 0.9365, r_knee: 0.3536, r_ankle_pitch: -0.1919,
    r_ankle_roll: -0.1426}
- beat: 11.75
  pose: {head_pan: -0.0569, head_tilt: -0.1395, l_shoulder_pitch: 1.1573, l_shoulder_roll: 0.6429, l_elbow: 1.4828, r_shoulder_pitch: 1.773, r_shoulder_roll: -0.2137, r_elbow: 2.035, l_hip_yaw: -0.1743,
    l_hip_roll: 0.1994, l_hip_pitch: 0.8378, l_knee: 0.9497, l_ankle_pitch: 0.4974, l_ankle_roll: -0.0553, r_hip_yaw: -0.1403, r_hip_roll: 0.2798, r_hip_pitch: 0.9411, r_knee: 0.3507, r_ankle_pitch: -0.1968,
    r_ankle_roll: -0.1421}
- beat: 11.875
  pose: {head_pan: -0.057, head_tilt: -0.1388, l_shoulder_pitch: 1.1628, l_shoulder_roll: 0.639, l_elbow: 1.4877, r_shoulder_pitch: 1.7709, r_shoulder_roll: -0.2122, r_elbow: 2.0352, l_hip_yaw: -0.1627,
    l_hip_roll: 0.1933, l_hip_pitch: 0.8445, l_knee: 0.9565, l_ankle_pitch: 0.5009, l_ankle_roll: -0.0525, r_hip_yaw: -0.128, r_hip_roll: 0.2746, r_hip_pitch: 0.9474, r_knee: 0.3478, r_ankle_pitch: -0.2027,
    r_ankle_roll: -0.1406}
- beat: 12
  pose: {head_pan: -0.057, head_tilt: -0.138, l_shoulder_pitch: 1.1655, l_shoulder_roll: 0.6373, l_elbow: 1.493, r_shoulder_pitch: 1.7687, r_shoulder_roll: -0.2118, r_elbow: 2.0351, l_hip_yaw: -0.1507,
    l_hip_roll: 0.1843, l_hip_pitch: 0.8504, l_knee: 0.962, l_ankle_pitch: 0.5038, l_ankle_roll: -0.0486, r_hip_yaw: -0.1153, r_hip_roll: 0.2668, r_hip_pitch: 0.9542, r_knee: 0.3452, r_ankle_pitch: -0.2088,
    r_ankle_roll: -0.1381}
- beat: 12.125
  pose: {head_pan: -0.057, head_tilt: -0.1373, l_shoulder_pitch: 1.1659, l_shoulder_roll: 0.6369, l_elbow: 1.4969, r_shoulder_pitch: 1.7677, r_shoulder_roll: -0.2128, r_elbow: 2.0338, l_hip_yaw: -0.1387,
    l_hip_roll: 0.1736, l_hip_pitch: 0.8549, l_knee: 0.9661, l_ankle_pitch: 0.5064, l_ankle_roll: -0.044, r_hip_yaw: -0.1026, r_hip_roll: 0.2573, r_hip_pitch: 0.9606, r_knee: 0.343, r_ankle_pitch: -0.2146,
    r_ankle_roll: -0.1349}
- beat: 12.25
  pose: {head_pan: -0.0568, head_tilt: -0.1366, l_shoulder_pitch: 1.1642, l_shoulder_roll: 0.6381, l_elbow: 1.4985, r_shoulder_pitch: 1.7688, r_shoulder_roll: -0.2141, r_elbow: 2.0307, l_hip_yaw: -0.1271,
    l_hip_roll: 0.1607, l_hip_pitch: 0.8573, l_knee: 0.9683, l_ankle_pitch: 0.5086, l_ankle_roll: -0.0387, r_hip_yaw: -0.0903, r_hip_roll: 0.2457, r_hip_pitch: 0.9664, r_knee: 0.3414, r_ankle_pitch: -0.2199,
    r_ankle_roll: -0.1309}
- beat: 12.375
  pose: {head_pan: -0.0567, head_tilt: -0.1359, l_shoulder_pitch: 1.1614, l_shoulder_roll: 0.6401, l_elbow: 1.499, r_shoulder_pitch: 1.7707, r_shoulder_roll: -0.2147, r_elbow: 2.027, l_hip_yaw: -0.1157,
    l_hip_roll: 0.146, l_hip_pitch: 0.8583, l_knee: 0.969, l_ankle_pitch: 0.5102, l_ankle_roll: -0.0326, r_hip_yaw: -0.0783, r_hip_roll: 0.2322, r_hip_pitch: 0.9719, r_knee: 0.3403, r_ankle_pitch: -0.225,
    r_ankle_roll: -0.1263}
- beat: 12.5
  pose: {head_pan: -0.0571, head_tilt: -0.1353, l_shoulder_pitch: 1.1591, l_shoulder_roll: 0.6411, l_elbow: 1.4997, r_shoulder_pitch: 1.7715, r_shoulder_roll: -0.2142, r_elbow: 2.0246, l_hip_yaw: -0.1045,
    l_hip_roll: 0.1296, l_hip_pitch: 0.8581, l_knee: 0.9682, l_ankle_pitch: 0.5113, l_ankle_roll: -0.0258, r_hip_yaw: -0.0665, r_hip_roll: 0.2171, r_hip_pitch: 0.9773, r_knee: 0.3395, r_ankle_pitch: -0.2299,
    r_ankle_roll: -0.1209}
- beat: 12.625
  pose: {head_pan: -0.0576, head_tilt: -0.1348, l_shoulder_pitch: 1.1585, l_shoulder_roll: 0.6407, l_elbow: 1.5008, r_shoulder_pitch: 1.7704, r_shoulder_roll: -0.2132, r_elbow: 2.0231, l_hip_yaw: -0.0937,
    l_hip_roll: 0.1127, l_hip_pitch: 0.8572, l_knee: 0.9666, l_ankle_pitch: 0.5121, l_ankle_roll: -0.0189, r_hip_yaw: -0.0552, r_hip_roll: 0.2013, r_hip_pitch: 0.9824, r_knee: 0.339, r_ankle_pitch: -0.2346,
    r_ankle_roll: -0.1153}
- beat: 12.75
  pose: {head_pan: -0.0579, head_tilt: -0.1344, l_shoulder_pitch: 1.1602, l_shoulder_roll: 0.6397, l_elbow: 1.5022, r_shoulder_pitch: 1.768, r_shoulder_roll: -0.2122, r_elbow: 2.022, l_hip_yaw: -0.0836,
    l_hip_roll: 0.0963, l_hip_pitch: 0.8561, l_knee: 0.9646, l_ankle_pitch: 0.5127, l_ankle_roll: -0.0123, r_hip_yaw: -0.0447, r_hip_roll: 0.1858, r_hip_pitch: 0.9873, r_knee: 0.3385, r_ankle_pitch: -0.239,
    r_ankle_roll: -0.1098}
- beat: 12.875
  pose: {head_pan: -0.0579, head_tilt: -0.1341, l_shoulder_pitch: 1.1632, l_shoulder_roll: 0.6385, l_elbow: 1.5038, r_shoulder_pitch: 1.7661, r_shoulder_roll: -0.2115, r_elbow: 2.0207, l_hip_yaw: -0.0742,
    l_hip_roll: 0.0812, l_hip_pitch: 0.855, l_knee: 0.963, l_ankle_pitch: 0.5134, l_ankle_roll: -0.0061, r_hip_yaw: -0.0348, r_hip_roll: 0.1716, r_hip_pitch: 0.9917, r_knee: 0.3381, r_ankle_pitch: -0.2431,
    r_ankle_roll: -0.1046}
- beat: 13
  pose: {head_pan: -0.0576, head_tilt: -0.1339, l_shoulder_pitch: 1.1664, l_shoulder_roll: 0.6372, l_elbow: 1.5058, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.2119, r_elbow: 2.0191, l_hip_yaw: -0.0655,
    l_hip_roll: 0.0684, l_hip_pitch: 0.8543, l_knee: 0.962, l_ankle_pitch: 0.5144, l_ankle_roll: -0.0009, r_hip_yaw: -0.0258, r_hip_roll: 0.1594, r_hip_pitch: 0.9956, r_knee: 0.3376, r_ankle_pitch: -0.2467,
    r_ankle_roll: -0.1001}
- beat: 13.125
  pose: {head_pan: -0.0572, head_tilt: -0.1337, l_shoulder_pitch: 1.1689, l_shoulder_roll: 0.6356, l_elbow: 1.5085, r_shoulder_pitch: 1.7659, r_shoulder_roll: -0.2129, r_elbow: 2.0174, l_hip_yaw: -0.0579,
    l_hip_roll: 0.0576, l_hip_pitch: 0.8542, l_knee: 0.9617, l_ankle_pitch: 0.5154, l_ankle_roll: 0.0035, r_hip_yaw: -0.0179, r_hip_roll: 0.1491, r_hip_pitch: 0.9991, r_knee: 0.337, r_ankle_pitch: -0.25,
    r_ankle_roll: -0.0963}
- beat: 13.25
  pose: {head_pan: -0.0566, head_tilt: -0.1336, l_shoulder_pitch: 1.17, l_shoulder_roll: 0.634, l_elbow: 1.5116, r_shoulder_pitch: 1.7662, r_shoulder_roll: -0.2136, r_elbow: 2.0159, l_hip_yaw: -0.0515,
    l_hip_roll: 0.049, l_hip_pitch: 0.8546, l_knee: 0.9618, l_ankle_pitch: 0.5163, l_ankle_roll: 0.007, r_hip_yaw: -0.0113, r_hip_roll: 0.1408, r_hip_pitch: 1.0022, r_knee: 0.3363, r_ankle_pitch: -0.2529,
    r_ankle_roll: -0.0932}
- beat: 13.375
  pose: {head_pan: -0.0561, head_tilt: -0.1331, l_shoulder_pitch: 1.1699, l_shoulder_roll: 0.6328, l_elbow: 1.5146, r_shoulder_pitch: 1.7665, r_shoulder_roll: -0.2143, r_elbow: 2.0149, l_hip_yaw: -0.0465,
    l_hip_roll: 0.0419, l_hip_pitch: 0.8552, l_knee: 0.9618, l_ankle_pitch: 0.5169, l_ankle_roll: 0.0099, r_hip_yaw: -0.0061, r_hip_roll: 0.134, r_hip_pitch: 1.005, r_knee: 0.3357, r_ankle_pitch: -0.2554,
    r_ankle_roll: -0.0906}
- beat: 13.5
  pose: {head_pan: -0.0556, head_tilt: -0.1318, l_shoulder_pitch: 1.1694, l_shoulder_roll: 0.6323, l_elbow: 1.5165, r_shoulder_pitch: 1.7675, r_shoulder_roll: -0.2147, r_elbow: 2.0142, l_hip_yaw: -0.0425,
    l_hip_roll: 0.036, l_hip_pitch: 0.8556, l_knee: 0.9615, l_ankle_pitch: 0.5173, l_ankle_roll: 0.0123, r_hip_yaw: -0.002, r_hip_roll: 0.1282, r_hip_pitch: 1.0073, r_knee: 0.3353, r_ankle_pitch: -0.2573,
    r_ankle_roll: -0.0884}
- beat: 13.625
  pose: {head_pan: -0.0552, head_tilt: -0.1304, l_shoulder_pitch: 1.1693, l_shoulder_roll: 0.6323, l_elbow: 1.5167, r_shoulder_pitch: 1.7696, r_shoulder_roll: -0.214, r_elbow: 2.0129, l_hip_yaw: -0.0392,
    l_hip_roll: 0.0306, l_hip_pitch: 0.8559, l_knee: 0.9611, l_ankle_pitch: 0.5175, l_ankle_roll: 0.0144, r_hip_yaw: 0.0015, r_hip_roll: 0.123, r_hip_pitch: 1.0093, r_knee: 0.3349, r_ankle_pitch: -0.259,
    r_ankle_roll: -0.0865}
- beat: 13.75
  pose: {head_pan: -0.055, head_tilt: -0.1297, l_shoulder_pitch: 1.1702, l_shoulder_roll: 0.6317, l_elbow: 1.515, r_shoulder_pitch: 1.7717, r_shoulder_roll: -0.2121, r_elbow: 2.0103, l_hip_yaw: -0.036,
    l_hip_roll: 0.0258, l_hip_pitch: 0.8562, l_knee: 0.9609, l_ankle_pitch: 0.5178, l_ankle_roll: 0.0163, r_hip_yaw: 0.0048, r_hip_roll: 0.1184, r_hip_pitch: 1.0112, r_knee: 0.3345, r_ankle_pitch: -0.2606,
    r_ankle_roll: -0.0848}
- beat: 13.875
  pose: {head_pan: -0.0549, head_tilt: -0.1294, l_shoulder_pitch: 1.1704, l_shoulder_roll: 0.6281, l_elbow: 1.5122, r_shoulder_pitch: 1.7722, r_shoulder_roll: -0.2107, r_elbow: 2.0071, l_hip_yaw: -0.0329,
    l_hip_roll: 0.0221, l_hip_pitch: 0.8572, l_knee: 0.9616, l_ankle_pitch: 0.5183, l_ankle_roll: 0.0179, r_hip_yaw: 0.008, r_hip_roll: 0.1147, r_hip_pitch: 1.013, r_knee: 0.334, r_ankle_pitch: -0.2623,
    r_ankle_roll: -0.0834}
- beat: 14
  pose: {head_pan: -0.0551, head_tilt: -0.1289, l_shoulder_pitch: 1.1628, l_shoulder_roll: 0.6158, l_elbow: 1.5113, r_shoulder_pitch: 1.7701, r_shoulder_roll: -0.2132, r_elbow: 2.0054, l_hip_yaw: -0.0303,
    l_hip_roll: 0.0198, l_hip_pitch: 0.8594, l_knee: 0.9633, l_ankle_pitch: 0.5191, l_ankle_roll: 0.019, r_hip_yaw: 0.0108, r_hip_roll: 0.1125, r_hip_pitch: 1.015, r_knee: 0.3331, r_ankle_pitch: -0.264,
    r_ankle_roll: -0.0823}
- beat: 14.125
  pose: {head_pan: -0.0559, head_tilt: -0.1274, l_shoulder_pitch: 1.1364, l_shoulder_roll: 0.5863, l_elbow: 1.5183, r_shoulder_pitch: 1.7657, r_shoulder_roll: -0.2247, r_elbow: 2.0082, l_hip_yaw: -0.0287,
    l_hip_roll: 0.0196, l_hip_pitch: 0.8629, l_knee: 0.9662, l_ankle_pitch: 0.5201, l_ankle_roll: 0.0197, r_hip_yaw: 0.0126, r_hip_roll: 0.1122, r_hip_pitch: 1.0171, r_knee: 0.332, r_ankle_pitch: -0.2656,
    r_ankle_roll: -0.0817}
- beat: 14.25
  pose: {head_pan: -0.0569, head_tilt: -0.1247, l_shoulder_pitch: 1.0892, l_shoulder_roll: 0.5389, l_elbow: 1.5344, r_shoulder_pitch: 1.7608, r_shoulder_roll: -0.2466, r_elbow: 2.0149, l_hip_yaw: -0.0276,
    l_hip_roll: 0.022, l_hip_pitch: 0.8684, l_knee: 0.9712, l_ankle_pitch: 0.5217, l_ankle_roll: 0.0199, r_hip_yaw: 0.0139, r_hip_roll: 0.1146, r_hip_pitch: 1.0194, r_knee: 0.3304, r_ankle_pitch: -0.2673,
    r_ankle_roll: -0.0815}
- beat: 14.375
  pose: {head_pan: -0.0579, head_tilt: -0.1205, l_shoulder_pitch: 1.0274, l_shoulder_roll: 0.4768, l_elbow: 1.5534, r_shoulder_pitch: 1.7523, r_shoulder_roll: -0.2792, r_elbow: 2.0227, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0286, l_hip_pitch: 0.8773, l_knee: 0.9802, l_ankle_pitch: 0.525, l_ankle_roll: 0.0188, r_hip_yaw: 0.0161, r_hip_roll: 0.121, r_hip_pitch: 1.0223, r_knee: 0.3278, r_ankle_pitch: -0.2693,
    r_ankle_roll: -0.0825}
- beat: 14.5
  pose: {head_pan: -0.0596, head_tilt: -0.1154, l_shoulder_pitch: 0.9662, l_shoulder_roll: 0.4072, l_elbow: 1.564, r_shoulder_pitch: 1.7323, r_shoulder_roll: -0.3193, r_elbow: 2.0285, l_hip_yaw: -0.0226,
    l_hip_roll: 0.0392, l_hip_pitch: 0.889, l_knee: 0.9936, l_ankle_pitch: 0.5302, l_ankle_roll: 0.0165, r_hip_yaw: 0.0196, r_hip_roll: 0.1313, r_hip_pitch: 1.0255, r_knee: 0.3245, r_ankle_pitch: -0.2718,
    r_ankle_roll: -0.0847}
- beat: 14.625
  pose: {head_pan: -0.0626, head_tilt: -0.1093, l_shoulder_pitch: 0.9155, l_shoulder_roll: 0.335, l_elbow: 1.5578, r_shoulder_pitch: 1.6874, r_shoulder_roll: -0.363, r_elbow: 2.0297, l_hip_yaw: -0.0175,
    l_hip_roll: 0.0539, l_hip_pitch: 0.9038, l_knee: 1.0117, l_ankle_pitch: 0.5375, l_ankle_roll: 0.0127, r_hip_yaw: 0.025, r_hip_roll: 0.1457, r_hip_pitch: 1.0292, r_knee: 0.3203, r_ankle_pitch: -0.275,
    r_ankle_roll: -0.0883}
- beat: 14.75
  pose: {head_pan: -0.0664, head_tilt: -0.1021, l_shoulder_pitch: 0.8752, l_shoulder_roll: 0.2676, l_elbow: 1.5382, r_shoulder_pitch: 1.6204, r_shoulder_roll: -0.404, r_elbow: 2.0267, l_hip_yaw: -0.0109,
    l_hip_roll: 0.071, l_hip_pitch: 0.9207, l_knee: 1.0327, l_ankle_pitch: 0.5461, l_ankle_roll: 0.0079, r_hip_yaw: 0.032, r_hip_roll: 0.1622, r_hip_pitch: 1.0335, r_knee: 0.3156, r_ankle_pitch: -0.2787,
    r_ankle_roll: -0.0928}
- beat: 14.875
  pose: {head_pan: -0.0705, head_tilt: -0.0931, l_shoulder_pitch: 0.8457, l_shoulder_roll: 0.2135, l_elbow: 1.5065, r_shoulder_pitch: 1.533, r_shoulder_roll: -0.4375, r_elbow: 2.0199, l_hip_yaw: -0.0029,
    l_hip_roll: 0.0893, l_hip_pitch: 0.9398, l_knee: 1.0553, l_ankle_pitch: 0.5551, l_ankle_roll: 0.0023, r_hip_yaw: 0.0403, r_hip_roll: 0.1798, r_hip_pitch: 1.039, r_knee: 0.3105, r_ankle_pitch: -0.2831,
    r_ankle_roll: -0.0979}
- beat: 15
  pose: {head_pan: -0.0743, head_tilt: -0.083, l_shoulder_pitch: 0.8224, l_shoulder_roll: 0.1724, l_elbow: 1.4693, r_shoulder_pitch: 1.4355, r_shoulder_roll: -0.4626, r_elbow: 2.0105, l_hip_yaw: 0.0056,
    l_hip_roll: 0.1076, l_hip_pitch: 0.9599, l_knee: 1.078, l_ankle_pitch: 0.5639, l_ankle_roll: -0.0036, r_hip_yaw: 0.0494, r_hip_roll: 0.1972, r_hip_pitch: 1.0457, r_knee: 0.3053, r_ankle_pitch: -0.2879,
    r_ankle_roll: -0.1031}
- beat: 15.125
  pose: {head_pan: -0.0774, head_tilt: -0.0723, l_shoulder_pitch: 0.8027, l_shoulder_roll: 0.1437, l_elbow: 1.4303, r_shoulder_pitch: 1.3311, r_shoulder_roll: -0.4764, r_elbow: 1.998, l_hip_yaw: 0.0147,
    l_hip_roll: 0.1237, l_hip_pitch: 0.9799, l_knee: 1.0991, l_ankle_pitch: 0.572, l_ankle_roll: -0.009, r_hip_yaw: 0.059, r_hip_roll: 0.2125, r_hip_pitch: 1.0534, r_knee: 0.3001, r_ankle_pitch: -0.2929,
    r_ankle_roll: -0.1078}
- beat: 15.25
  pose: {head_pan: -0.0796, head_tilt: -0.0612, l_shoulder_pitch: 0.7837, l_shoulder_roll: 0.1205, l_elbow: 1.3939, r_shoulder_pitch: 1.2223, r_shoulder_roll: -0.4817, r_elbow: 1.9818, l_hip_yaw: 0.0238,
    l_hip_roll: 0.1371, l_hip_pitch: 0.9987, l_knee: 1.1177, l_ankle_pitch: 0.5791, l_ankle_roll: -0.0134, r_hip_yaw: 0.0685, r_hip_roll: 0.225, r_hip_pitch: 1.0615, r_knee: 0.2953, r_ankle_pitch: -0.2979,
    r_ankle_roll: -0.1116}
- beat: 15.375
  pose: {head_pan: -0.0801, head_tilt: -0.048, l_shoulder_pitch: 0.7658, l_shoulder_roll: 0.0996, l_elbow: 1.3603, r_shoulder_pitch: 1.1083, r_shoulder_roll: -0.4805, r_elbow: 1.9593, l_hip_yaw: 0.0317,
    l_hip_roll: 0.1466, l_hip_pitch: 1.0153, l_knee: 1.1324, l_ankle_pitch: 0.5846, l_ankle_roll: -0.0164, r_hip_yaw: 0.077, r_hip_roll: 0.2338, r_hip_pitch: 1.0696, r_knee: 0.2911, r_ankle_pitch: -0.3024,
    r_ankle_roll: -0.1142}
- beat: 15.5
  pose: {head_pan: -0.0772, head_tilt: -0.0317, l_shoulder_pitch: 0.7498, l_shoulder_roll: 0.0807, l_elbow: 1.329, r_shoulder_pitch: 0.995, r_shoulder_roll: -0.476, r_elbow: 1.9369, l_hip_yaw: 0.0384, l_hip_roll: 0.1527,
    l_hip_pitch: 1.0294, l_knee: 1.1435, l_ankle_pitch: 0.5886, l_ankle_roll: -0.0182, r_hip_yaw: 0.0841, r_hip_roll: 0.2392, r_hip_pitch: 1.0774, r_knee: 0.2875, r_ankle_pitch: -0.3064, r_ankle_roll: -0.1156}
- beat: 15.625
  pose: {head_pan: -0.0679, head_tilt: -0.012, l_shoulder_pitch: 0.7349, l_shoulder_roll: 0.0658, l_elbow: 1.3072, r_shoulder_pitch: 0.8945, r_shoulder_roll: -0.4698, r_elbow: 1.9239, l_hip_yaw: 0.0444,
    l_hip_roll: 0.1555, l_hip_pitch: 1.0418, l_knee: 1.1518, l_ankle_pitch: 0.5916, l_ankle_roll: -0.0188, r_hip_yaw: 0.0908, r_hip_roll: 0.2415, r_hip_pitch: 1.0852, r_knee: 0.2842, r_ankle_pitch: -0.3103,
    r_ankle_roll: -0.116}
- beat: 15.75
  pose: {head_pan: -0.0524, head_tilt: 0.0071, l_shoulder_pitch: 0.7215, l_shoulder_roll: 0.0551, l_elbow: 1.3003, r_shoulder_pitch: 0.8108, r_shoulder_roll: -0.4625, r_elbow: 1.9187, l_hip_yaw: 0.0505,
    l_hip_roll: 0.156, l_hip_pitch: 1.054, l_knee: 1.159, l_ankle_pitch: 0.5939, l_ankle_roll: -0.0186, r_hip_yaw: 0.0975, r_hip_roll: 0.2416, r_hip_pitch: 1.0938, r_knee: 0.2811, r_ankle_pitch: -0.3144,
    r_ankle_roll: -0.1159}
- beat: 15.875
  pose: {head_pan: -0.0348, head_tilt: 0.0209, l_shoulder_pitch: 0.7128, l_shoulder_roll: 0.0483, l_elbow: 1.3066, r_shoulder_pitch: 0.7444, r_shoulder_roll: -0.4551, r_elbow: 1.9179, l_hip_yaw: 0.0559,
    l_hip_roll: 0.1549, l_hip_pitch: 1.0665, l_knee: 1.1653, l_ankle_pitch: 0.5954, l_ankle_roll: -0.018, r_hip_yaw: 0.1036, r_hip_roll: 0.2402, r_hip_pitch: 1.103, r_knee: 0.2779, r_ankle_pitch: -0.319,
    r_ankle_roll: -0.1154}
- beat: 16
  pose: {head_pan: -0.0212, head_tilt: 0.028, l_shoulder_pitch: 0.7099, l_shoulder_roll: 0.0449, l_elbow: 1.3165, r_shoulder_pitch: 0.6986, r_shoulder_roll: -0.4489, r_elbow: 1.9191, l_hip_yaw: 0.0597,
    l_hip_roll: 0.1532, l_hip_pitch: 1.077, l_knee: 1.17, l_ankle_pitch: 0.5961, l_ankle_roll: -0.0173, r_hip_yaw: 0.108, r_hip_roll: 0.2384, r_hip_pitch: 1.1109, r_knee: 0.2753, r_ankle_pitch: -0.323,
    r_ankle_roll: -0.1148}
