# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_041_044
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 41-44, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0556, head_tilt: -0.1284, l_shoulder_pitch: 0.9712, l_shoulder_roll: 0.5545, l_elbow: 1.5309, r_shoulder_pitch: 1.823, r_shoulder_roll: -0.3168, r_elbow: 2.0118, l_hip_yaw: -0.0649,
    l_hip_roll: 0.0928, l_hip_pitch: 0.5779, l_knee: 0.9267, l_ankle_pitch: 0.6124, l_ankle_roll: -0.0075, r_hip_yaw: -0.0391, r_hip_roll: 0.1868, r_hip_pitch: 0.8456, r_knee: 0.4024, r_ankle_pitch: -0.176,
    r_ankle_roll: -0.1049}
- beat: 0.125
  pose: {head_pan: -0.0557, head_tilt: -0.1273, l_shoulder_pitch: 0.9829, l_shoulder_roll: 0.5501, l_elbow: 1.5249, r_shoulder_pitch: 1.8194, r_shoulder_roll: -0.329, r_elbow: 2.0134, l_hip_yaw: -0.0426,
    l_hip_roll: 0.0818, l_hip_pitch: 0.5798, l_knee: 0.9319, l_ankle_pitch: 0.618, l_ankle_roll: -0.0027, r_hip_yaw: -0.0163, r_hip_roll: 0.1767, r_hip_pitch: 0.8524, r_knee: 0.3995, r_ankle_pitch: -0.1835,
    r_ankle_roll: -0.101}
- beat: 0.25
  pose: {head_pan: -0.0592, head_tilt: -0.1283, l_shoulder_pitch: 0.9981, l_shoulder_roll: 0.5445, l_elbow: 1.5204, r_shoulder_pitch: 1.8199, r_shoulder_roll: -0.3464, r_elbow: 2.016, l_hip_yaw: -0.0131,
    l_hip_roll: 0.0677, l_hip_pitch: 0.5795, l_knee: 0.9377, l_ankle_pitch: 0.6259, l_ankle_roll: 0.0035, r_hip_yaw: 0.0135, r_hip_roll: 0.1633, r_hip_pitch: 0.8594, r_knee: 0.3966, r_ankle_pitch: -0.1922,
    r_ankle_roll: -0.0958}
- beat: 0.375
  pose: {head_pan: -0.0638, head_tilt: -0.1299, l_shoulder_pitch: 1.0168, l_shoulder_roll: 0.5365, l_elbow: 1.5197, r_shoulder_pitch: 1.8237, r_shoulder_roll: -0.3658, r_elbow: 2.0197, l_hip_yaw: 0.0218,
    l_hip_roll: 0.0486, l_hip_pitch: 0.5779, l_knee: 0.9425, l_ankle_pitch: 0.6343, l_ankle_roll: 0.0115, r_hip_yaw: 0.0487, r_hip_roll: 0.1448, r_hip_pitch: 0.8681, r_knee: 0.3936, r_ankle_pitch: -0.2021,
    r_ankle_roll: -0.0883}
- beat: 0.5
  pose: {head_pan: -0.0673, head_tilt: -0.1314, l_shoulder_pitch: 1.0381, l_shoulder_roll: 0.5235, l_elbow: 1.5214, r_shoulder_pitch: 1.8277, r_shoulder_roll: -0.3829, r_elbow: 2.0231, l_hip_yaw: 0.0591,
    l_hip_roll: 0.0239, l_hip_pitch: 0.5749, l_knee: 0.9441, l_ankle_pitch: 0.6415, l_ankle_roll: 0.0216, r_hip_yaw: 0.0861, r_hip_roll: 0.1202, r_hip_pitch: 0.8783, r_knee: 0.3911, r_ankle_pitch: -0.2129,
    r_ankle_roll: -0.0784}
- beat: 0.625
  pose: {head_pan: -0.0692, head_tilt: -0.1332, l_shoulder_pitch: 1.061, l_shoulder_roll: 0.5057, l_elbow: 1.5229, r_shoulder_pitch: 1.8303, r_shoulder_roll: -0.3935, r_elbow: 2.0245, l_hip_yaw: 0.0966,
    l_hip_roll: -0.0055, l_hip_pitch: 0.5693, l_knee: 0.9414, l_ankle_pitch: 0.6469, l_ankle_roll: 0.0333, r_hip_yaw: 0.1236, r_hip_roll: 0.0902, r_hip_pitch: 0.8888, r_knee: 0.3897, r_ankle_pitch: -0.2233,
    r_ankle_roll: -0.0662}
- beat: 0.75
  pose: {head_pan: -0.0704, head_tilt: -0.1356, l_shoulder_pitch: 1.0843, l_shoulder_roll: 0.4854, l_elbow: 1.5232, r_shoulder_pitch: 1.8336, r_shoulder_roll: -0.3958, r_elbow: 2.0234, l_hip_yaw: 0.1331,
    l_hip_roll: -0.0382, l_hip_pitch: 0.5591, l_knee: 0.9335, l_ankle_pitch: 0.6502, l_ankle_roll: 0.0459, r_hip_yaw: 0.1598, r_hip_roll: 0.0562, r_hip_pitch: 0.898, r_knee: 0.39, r_ankle_pitch: -0.2319,
    r_ankle_roll: -0.0522}
- beat: 0.875
  pose: {head_pan: -0.0714, head_tilt: -0.1386, l_shoulder_pitch: 1.1066, l_shoulder_roll: 0.4661, l_elbow: 1.5231, r_shoulder_pitch: 1.84, r_shoulder_roll: -0.3916, r_elbow: 2.0212, l_hip_yaw: 0.1678,
    l_hip_roll: -0.0718, l_hip_pitch: 0.5432, l_knee: 0.9204, l_ankle_pitch: 0.6519, l_ankle_roll: 0.0586, r_hip_yaw: 0.1939, r_hip_roll: 0.0206, r_hip_pitch: 0.9046, r_knee: 0.3926, r_ankle_pitch: -0.2379,
    r_ankle_roll: -0.0375}
- beat: 1
  pose: {head_pan: -0.0722, head_tilt: -0.1425, l_shoulder_pitch: 1.1267, l_shoulder_roll: 0.4504, l_elbow: 1.5228, r_shoulder_pitch: 1.8484, r_shoulder_roll: -0.3844, r_elbow: 2.0195, l_hip_yaw: 0.2, l_hip_roll: -0.1027,
    l_hip_pitch: 0.5223, l_knee: 0.9039, l_ankle_pitch: 0.6526, l_ankle_roll: 0.0698, r_hip_yaw: 0.225, r_hip_roll: -0.0127, r_hip_pitch: 0.9075, r_knee: 0.3973, r_ankle_pitch: -0.2406, r_ankle_roll: -0.0235}
- beat: 1.125
  pose: {head_pan: -0.0721, head_tilt: -0.1475, l_shoulder_pitch: 1.143, l_shoulder_roll: 0.4391, l_elbow: 1.5213, r_shoulder_pitch: 1.8533, r_shoulder_roll: -0.3787, r_elbow: 2.0182, l_hip_yaw: 0.2287,
    l_hip_roll: -0.1276, l_hip_pitch: 0.4983, l_knee: 0.8866, l_ankle_pitch: 0.6532, l_ankle_roll: 0.0787, r_hip_yaw: 0.2524, r_hip_roll: -0.0402, r_hip_pitch: 0.9067, r_knee: 0.4037, r_ankle_pitch: -0.2401,
    r_ankle_roll: -0.0118}
- beat: 1.25
  pose: {head_pan: -0.0709, head_tilt: -0.1538, l_shoulder_pitch: 1.1508, l_shoulder_roll: 0.4329, l_elbow: 1.5179, r_shoulder_pitch: 1.8498, r_shoulder_roll: -0.3766, r_elbow: 2.0153, l_hip_yaw: 0.2522,
    l_hip_roll: -0.1433, l_hip_pitch: 0.4721, l_knee: 0.8702, l_ankle_pitch: 0.6541, l_ankle_roll: 0.0841, r_hip_yaw: 0.2745, r_hip_roll: -0.0583, r_hip_pitch: 0.9015, r_knee: 0.4116, r_ankle_pitch: -0.2362,
    r_ankle_roll: -0.0038}
- beat: 1.375
  pose: {head_pan: -0.0696, head_tilt: -0.1595, l_shoulder_pitch: 1.1497, l_shoulder_roll: 0.4307, l_elbow: 1.5143, r_shoulder_pitch: 1.8402, r_shoulder_roll: -0.3778, r_elbow: 2.0113, l_hip_yaw: 0.27,
    l_hip_roll: -0.1504, l_hip_pitch: 0.4469, l_knee: 0.8566, l_ankle_pitch: 0.6556, l_ankle_roll: 0.0863, r_hip_yaw: 0.2909, r_hip_roll: -0.067, r_hip_pitch: 0.8936, r_knee: 0.4197, r_ankle_pitch: -0.2302,
    r_ankle_roll: 0.0004}
- beat: 1.5
  pose: {head_pan: -0.0689, head_tilt: -0.1625, l_shoulder_pitch: 1.141, l_shoulder_roll: 0.4324, l_elbow: 1.5115, r_shoulder_pitch: 1.8295, r_shoulder_roll: -0.381, r_elbow: 2.0088, l_hip_yaw: 0.28, l_hip_roll: -0.1478,
    l_hip_pitch: 0.4275, l_knee: 0.8488, l_ankle_pitch: 0.658, l_ankle_roll: 0.0851, r_hip_yaw: 0.2999, r_hip_roll: -0.0652, r_hip_pitch: 0.8844, r_knee: 0.4262, r_ankle_pitch: -0.2237, r_ankle_roll: 0.0002}
- beat: 1.625
  pose: {head_pan: -0.0684, head_tilt: -0.1634, l_shoulder_pitch: 1.1296, l_shoulder_roll: 0.4364, l_elbow: 1.51, r_shoulder_pitch: 1.8229, r_shoulder_roll: -0.3828, r_elbow: 2.0089, l_hip_yaw: 0.2838,
    l_hip_roll: -0.1409, l_hip_pitch: 0.414, l_knee: 0.845, l_ankle_pitch: 0.6602, l_ankle_roll: 0.0824, r_hip_yaw: 0.3031, r_hip_roll: -0.0584, r_hip_pitch: 0.876, r_knee: 0.4309, r_ankle_pitch: -0.2178,
    r_ankle_roll: -0.0023}
- beat: 1.75
  pose: {head_pan: -0.067, head_tilt: -0.163, l_shoulder_pitch: 1.1184, l_shoulder_roll: 0.4422, l_elbow: 1.511, r_shoulder_pitch: 1.8238, r_shoulder_roll: -0.3803, r_elbow: 2.012, l_hip_yaw: 0.2819, l_hip_roll: -0.1352,
    l_hip_pitch: 0.4066, l_knee: 0.8423, l_ankle_pitch: 0.6604, l_ankle_roll: 0.0802, r_hip_yaw: 0.3008, r_hip_roll: -0.0522, r_hip_pitch: 0.8705, r_knee: 0.4342, r_ankle_pitch: -0.2133, r_ankle_roll: -0.0049}
- beat: 1.875
  pose: {head_pan: -0.0653, head_tilt: -0.162, l_shoulder_pitch: 1.11, l_shoulder_roll: 0.4496, l_elbow: 1.515, r_shoulder_pitch: 1.8289, r_shoulder_roll: -0.3745, r_elbow: 2.0167, l_hip_yaw: 0.2776, l_hip_roll: -0.1345,
    l_hip_pitch: 0.4034, l_knee: 0.8385, l_ankle_pitch: 0.6584, l_ankle_roll: 0.0797, r_hip_yaw: 0.2965, r_hip_roll: -0.051, r_hip_pitch: 0.8686, r_knee: 0.4363, r_ankle_pitch: -0.2107, r_ankle_roll: -0.0058}
- beat: 2
  pose: {head_pan: -0.0644, head_tilt: -0.1607, l_shoulder_pitch: 1.107, l_shoulder_roll: 0.4579, l_elbow: 1.5218, r_shoulder_pitch: 1.8314, r_shoulder_roll: -0.367, r_elbow: 2.0215, l_hip_yaw: 0.2731,
    l_hip_roll: -0.1388, l_hip_pitch: 0.4063, l_knee: 0.8358, l_ankle_pitch: 0.6552, l_ankle_roll: 0.0811, r_hip_yaw: 0.2923, r_hip_roll: -0.0552, r_hip_pitch: 0.8713, r_knee: 0.4361, r_ankle_pitch: -0.2114,
    r_ankle_roll: -0.0047}
- beat: 2.125
  pose: {head_pan: -0.0645, head_tilt: -0.1603, l_shoulder_pitch: 1.108, l_shoulder_roll: 0.4653, l_elbow: 1.5291, r_shoulder_pitch: 1.8269, r_shoulder_roll: -0.3598, r_elbow: 2.0247, l_hip_yaw: 0.2696,
    l_hip_roll: -0.1443, l_hip_pitch: 0.4141, l_knee: 0.8364, l_ankle_pitch: 0.6526, l_ankle_roll: 0.083, r_hip_yaw: 0.2893, r_hip_roll: -0.0605, r_hip_pitch: 0.8766, r_knee: 0.4335, r_ankle_pitch: -0.2148,
    r_ankle_roll: -0.003}
- beat: 2.25
  pose: {head_pan: -0.0648, head_tilt: -0.1614, l_shoulder_pitch: 1.1097, l_shoulder_roll: 0.4707, l_elbow: 1.5358, r_shoulder_pitch: 1.8169, r_shoulder_roll: -0.3536, r_elbow: 2.0254, l_hip_yaw: 0.2668,
    l_hip_roll: -0.1473, l_hip_pitch: 0.4248, l_knee: 0.8408, l_ankle_pitch: 0.6517, l_ankle_roll: 0.0841, r_hip_yaw: 0.2869, r_hip_roll: -0.0634, r_hip_pitch: 0.8822, r_knee: 0.4292, r_ankle_pitch: -0.2194,
    r_ankle_roll: -0.0021}
- beat: 2.375
  pose: {head_pan: -0.065, head_tilt: -0.163, l_shoulder_pitch: 1.1086, l_shoulder_roll: 0.475, l_elbow: 1.5429, r_shoulder_pitch: 1.8087, r_shoulder_roll: -0.3479, r_elbow: 2.024, l_hip_yaw: 0.2634, l_hip_roll: -0.1463,
    l_hip_pitch: 0.4371, l_knee: 0.8485, l_ankle_pitch: 0.6524, l_ankle_roll: 0.0838, r_hip_yaw: 0.2841, r_hip_roll: -0.0622, r_hip_pitch: 0.8872, r_knee: 0.4242, r_ankle_pitch: -0.2241, r_ankle_roll: -0.0028}
- beat: 2.5
  pose: {head_pan: -0.0654, head_tilt: -0.1643, l_shoulder_pitch: 1.1027, l_shoulder_roll: 0.4789, l_elbow: 1.5509, r_shoulder_pitch: 1.8069, r_shoulder_roll: -0.3411, r_elbow: 2.0202, l_hip_yaw: 0.2578,
    l_hip_roll: -0.1406, l_hip_pitch: 0.451, l_knee: 0.8592, l_ankle_pitch: 0.6541, l_ankle_roll: 0.0818, r_hip_yaw: 0.2791, r_hip_roll: -0.0558, r_hip_pitch: 0.891, r_knee: 0.4187, r_ankle_pitch: -0.2284,
    r_ankle_roll: -0.0056}
- beat: 2.625
  pose: {head_pan: -0.0663, head_tilt: -0.1654, l_shoulder_pitch: 1.0899, l_shoulder_roll: 0.4825, l_elbow: 1.5583, r_shoulder_pitch: 1.8101, r_shoulder_roll: -0.3321, r_elbow: 2.0139, l_hip_yaw: 0.2489,
    l_hip_roll: -0.1305, l_hip_pitch: 0.4645, l_knee: 0.8706, l_ankle_pitch: 0.656, l_ankle_roll: 0.0783, r_hip_yaw: 0.2708, r_hip_roll: -0.0447, r_hip_pitch: 0.8929, r_knee: 0.4138, r_ankle_pitch: -0.2311,
    r_ankle_roll: -0.0103}
- beat: 2.75
  pose: {head_pan: -0.0682, head_tilt: -0.1661, l_shoulder_pitch: 1.0712, l_shoulder_roll: 0.488, l_elbow: 1.5632, r_shoulder_pitch: 1.8151, r_shoulder_roll: -0.3213, r_elbow: 2.0071, l_hip_yaw: 0.2358,
    l_hip_roll: -0.1161, l_hip_pitch: 0.4761, l_knee: 0.8812, l_ankle_pitch: 0.6573, l_ankle_roll: 0.0731, r_hip_yaw: 0.2583, r_hip_roll: -0.0287, r_hip_pitch: 0.8922, r_knee: 0.4102, r_ankle_pitch: -0.2313,
    r_ankle_roll: -0.0171}
- beat: 2.875
  pose: {head_pan: -0.0705, head_tilt: -0.1659, l_shoulder_pitch: 1.0534, l_shoulder_roll: 0.497, l_elbow: 1.5628, r_shoulder_pitch: 1.821, r_shoulder_roll: -0.3093, r_elbow: 2.0006, l_hip_yaw: 0.2185,
    l_hip_roll: -0.0975, l_hip_pitch: 0.4869, l_knee: 0.8918, l_ankle_pitch: 0.6582, l_ankle_roll: 0.0662, r_hip_yaw: 0.2415, r_hip_roll: -0.0084, r_hip_pitch: 0.8893, r_knee: 0.4075, r_ankle_pitch: -0.2296,
    r_ankle_roll: -0.0258}
- beat: 3
  pose: {head_pan: -0.0724, head_tilt: -0.1655, l_shoulder_pitch: 1.0433, l_shoulder_roll: 0.5077, l_elbow: 1.5557, r_shoulder_pitch: 1.8276, r_shoulder_roll: -0.2957, r_elbow: 1.993, l_hip_yaw: 0.1972,
    l_hip_roll: -0.0759, l_hip_pitch: 0.4982, l_knee: 0.9026, l_ankle_pitch: 0.6585, l_ankle_roll: 0.0582, r_hip_yaw: 0.2208, r_hip_roll: 0.0151, r_hip_pitch: 0.8852, r_knee: 0.405, r_ankle_pitch: -0.2268,
    r_ankle_roll: -0.0358}
- beat: 3.125
  pose: {head_pan: -0.0732, head_tilt: -0.1661, l_shoulder_pitch: 1.0435, l_shoulder_roll: 0.5159, l_elbow: 1.5433, r_shoulder_pitch: 1.8333, r_shoulder_roll: -0.2811, r_elbow: 1.9837, l_hip_yaw: 0.1714,
    l_hip_roll: -0.052, l_hip_pitch: 0.5102, l_knee: 0.9132, l_ankle_pitch: 0.6577, l_ankle_roll: 0.0492, r_hip_yaw: 0.1956, r_hip_roll: 0.0408, r_hip_pitch: 0.8803, r_knee: 0.4029, r_ankle_pitch: -0.2229,
    r_ankle_roll: -0.0467}
- beat: 3.25
  pose: {head_pan: -0.0738, head_tilt: -0.1671, l_shoulder_pitch: 1.0491, l_shoulder_roll: 0.5183, l_elbow: 1.532, r_shoulder_pitch: 1.8361, r_shoulder_roll: -0.2686, r_elbow: 1.9751, l_hip_yaw: 0.1412,
    l_hip_roll: -0.0276, l_hip_pitch: 0.5233, l_knee: 0.9227, l_ankle_pitch: 0.6551, l_ankle_roll: 0.04, r_hip_yaw: 0.166, r_hip_roll: 0.0668, r_hip_pitch: 0.8755, r_knee: 0.4009, r_ankle_pitch: -0.2183,
    r_ankle_roll: -0.0576}
- beat: 3.375
  pose: {head_pan: -0.075, head_tilt: -0.1672, l_shoulder_pitch: 1.0552, l_shoulder_roll: 0.5149, l_elbow: 1.5271, r_shoulder_pitch: 1.8354, r_shoulder_roll: -0.2613, r_elbow: 1.9708, l_hip_yaw: 0.108,
    l_hip_roll: -0.0046, l_hip_pitch: 0.5398, l_knee: 0.9313, l_ankle_pitch: 0.6505, l_ankle_roll: 0.0314, r_hip_yaw: 0.1334, r_hip_roll: 0.0911, r_hip_pitch: 0.873, r_knee: 0.3983, r_ankle_pitch: -0.2145,
    r_ankle_roll: -0.0676}
- beat: 3.5
  pose: {head_pan: -0.0766, head_tilt: -0.1668, l_shoulder_pitch: 1.0596, l_shoulder_roll: 0.5099, l_elbow: 1.5248, r_shoulder_pitch: 1.8309, r_shoulder_roll: -0.2594, r_elbow: 1.9705, l_hip_yaw: 0.0755,
    l_hip_roll: 0.0175, l_hip_pitch: 0.5587, l_knee: 0.9402, l_ankle_pitch: 0.6454, l_ankle_roll: 0.023, r_hip_yaw: 0.1016, r_hip_roll: 0.1138, r_hip_pitch: 0.8725, r_knee: 0.3949, r_ankle_pitch: -0.2119,
    r_ankle_roll: -0.0768}
- beat: 3.625
  pose: {head_pan: -0.0781, head_tilt: -0.167, l_shoulder_pitch: 1.0589, l_shoulder_roll: 0.5008, l_elbow: 1.5172, r_shoulder_pitch: 1.8167, r_shoulder_roll: -0.263, r_elbow: 1.9718, l_hip_yaw: 0.0466,
    l_hip_roll: 0.0381, l_hip_pitch: 0.5764, l_knee: 0.9487, l_ankle_pitch: 0.641, l_ankle_roll: 0.0152, r_hip_yaw: 0.0734, r_hip_roll: 0.1346, r_hip_pitch: 0.8723, r_knee: 0.3916, r_ankle_pitch: -0.2098,
    r_ankle_roll: -0.0849}
- beat: 3.75
  pose: {head_pan: -0.0799, head_tilt: -0.1668, l_shoulder_pitch: 1.0446, l_shoulder_roll: 0.4813, l_elbow: 1.5032, r_shoulder_pitch: 1.789, r_shoulder_roll: -0.2719, r_elbow: 1.9743, l_hip_yaw: 0.022,
    l_hip_roll: 0.0559, l_hip_pitch: 0.5905, l_knee: 0.9553, l_ankle_pitch: 0.637, l_ankle_roll: 0.0086, r_hip_yaw: 0.0492, r_hip_roll: 0.1521, r_hip_pitch: 0.8718, r_knee: 0.3891, r_ankle_pitch: -0.2076,
    r_ankle_roll: -0.0914}
- beat: 3.875
  pose: {head_pan: -0.0838, head_tilt: -0.1629, l_shoulder_pitch: 1.0029, l_shoulder_roll: 0.4441, l_elbow: 1.4838, r_shoulder_pitch: 1.7435, r_shoulder_roll: -0.2932, r_elbow: 1.9803, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0703, l_hip_pitch: 0.602, l_knee: 0.9606, l_ankle_pitch: 0.6338, l_ankle_roll: 0.0037, r_hip_yaw: 0.0297, r_hip_roll: 0.1661, r_hip_pitch: 0.8714, r_knee: 0.3872, r_ankle_pitch: -0.2057,
    r_ankle_roll: -0.0959}
- beat: 4
  pose: {head_pan: -0.09, head_tilt: -0.1555, l_shoulder_pitch: 0.9401, l_shoulder_roll: 0.3964, l_elbow: 1.4588, r_shoulder_pitch: 1.6845, r_shoulder_roll: -0.3287, r_elbow: 1.989, l_hip_yaw: -0.0147,
    l_hip_roll: 0.0842, l_hip_pitch: 0.6134, l_knee: 0.9664, l_ankle_pitch: 0.6316, l_ankle_roll: -0.0007, r_hip_yaw: 0.0129, r_hip_roll: 0.1794, r_hip_pitch: 0.8716, r_knee: 0.385, r_ankle_pitch: -0.2043,
    r_ankle_roll: -0.0997}
- beat: 4.125
  pose: {head_pan: -0.098, head_tilt: -0.1456, l_shoulder_pitch: 0.8617, l_shoulder_roll: 0.3453, l_elbow: 1.4233, r_shoulder_pitch: 1.6085, r_shoulder_roll: -0.3802, r_elbow: 1.9982, l_hip_yaw: -0.0289,
    l_hip_roll: 0.0979, l_hip_pitch: 0.6246, l_knee: 0.9728, l_ankle_pitch: 0.6305, l_ankle_roll: -0.0046, r_hip_yaw: -0.001, r_hip_roll: 0.1924, r_hip_pitch: 0.8722, r_knee: 0.3826, r_ankle_pitch: -0.2033,
    r_ankle_roll: -0.103}
- beat: 4.25
  pose: {head_pan: -0.1054, head_tilt: -0.1353, l_shoulder_pitch: 0.7768, l_shoulder_roll: 0.2953, l_elbow: 1.3797, r_shoulder_pitch: 1.5205, r_shoulder_roll: -0.4414, r_elbow: 2.0072, l_hip_yaw: -0.0401,
    l_hip_roll: 0.1092, l_hip_pitch: 0.6348, l_knee: 0.9782, l_ankle_pitch: 0.6297, l_ankle_roll: -0.0074, r_hip_yaw: -0.012, r_hip_roll: 0.2029, r_hip_pitch: 0.8736, r_knee: 0.3802, r_ankle_pitch: -0.2026,
    r_ankle_roll: -0.1051}
- beat: 4.375
  pose: {head_pan: -0.1103, head_tilt: -0.1258, l_shoulder_pitch: 0.6888, l_shoulder_roll: 0.2493, l_elbow: 1.3353, r_shoulder_pitch: 1.4304, r_shoulder_roll: -0.5052, r_elbow: 2.0181, l_hip_yaw: -0.0462,
    l_hip_roll: 0.1159, l_hip_pitch: 0.6429, l_knee: 0.9817, l_ankle_pitch: 0.6296, l_ankle_roll: -0.0083, r_hip_yaw: -0.0177, r_hip_roll: 0.2091, r_hip_pitch: 0.8761, r_knee: 0.3781, r_ankle_pitch: -0.2026,
    r_ankle_roll: -0.1056}
- beat: 4.5
  pose: {head_pan: -0.1135, head_tilt: -0.117, l_shoulder_pitch: 0.6031, l_shoulder_roll: 0.2108, l_elbow: 1.3005, r_shoulder_pitch: 1.3502, r_shoulder_roll: -0.5592, r_elbow: 2.0309, l_hip_yaw: -0.0456,
    l_hip_roll: 0.1198, l_hip_pitch: 0.6492, l_knee: 0.9856, l_ankle_pitch: 0.6314, l_ankle_roll: -0.0083, r_hip_yaw: -0.0168, r_hip_roll: 0.2127, r_hip_pitch: 0.8791, r_knee: 0.3759, r_ankle_pitch: -0.2034,
    r_ankle_roll: -0.1054}
- beat: 4.625
  pose: {head_pan: -0.1162, head_tilt: -0.1078, l_shoulder_pitch: 0.5275, l_shoulder_roll: 0.1812, l_elbow: 1.2831, r_shoulder_pitch: 1.2876, r_shoulder_roll: -0.5902, r_elbow: 2.0425, l_hip_yaw: -0.0374,
    l_hip_roll: 0.1234, l_hip_pitch: 0.6539, l_knee: 0.9926, l_ankle_pitch: 0.6369, l_ankle_roll: -0.0084, r_hip_yaw: -0.0082, r_hip_roll: 0.2162, r_hip_pitch: 0.8818, r_knee: 0.3733, r_ankle_pitch: -0.2054,
    r_ankle_roll: -0.1055}
- beat: 4.75
  pose: {head_pan: -0.1173, head_tilt: -0.0974, l_shoulder_pitch: 0.4691, l_shoulder_roll: 0.1566, l_elbow: 1.2774, r_shoulder_pitch: 1.2395, r_shoulder_roll: -0.5987, r_elbow: 2.0497, l_hip_yaw: -0.0249,
    l_hip_roll: 0.1272, l_hip_pitch: 0.6558, l_knee: 1.0009, l_ankle_pitch: 0.6445, l_ankle_roll: -0.0089, r_hip_yaw: 0.0044, r_hip_roll: 0.2199, r_hip_pitch: 0.8829, r_knee: 0.3711, r_ankle_pitch: -0.2073,
    r_ankle_roll: -0.106}
- beat: 4.875
  pose: {head_pan: -0.1122, head_tilt: -0.0857, l_shoulder_pitch: 0.4334, l_shoulder_roll: 0.1364, l_elbow: 1.2744, r_shoulder_pitch: 1.1984, r_shoulder_roll: -0.5931, r_elbow: 2.0509, l_hip_yaw: -0.0124,
    l_hip_roll: 0.1311, l_hip_pitch: 0.6524, l_knee: 1.0077, l_ankle_pitch: 0.6526, l_ankle_roll: -0.0098, r_hip_yaw: 0.0167, r_hip_roll: 0.2238, r_hip_pitch: 0.8805, r_knee: 0.3705, r_ankle_pitch: -0.2075,
    r_ankle_roll: -0.1067}
- beat: 5
  pose: {head_pan: -0.0984, head_tilt: -0.0729, l_shoulder_pitch: 0.418, l_shoulder_roll: 0.1249, l_elbow: 1.2719, r_shoulder_pitch: 1.1562, r_shoulder_roll: -0.5837, r_elbow: 2.0469, l_hip_yaw: -0.001,
    l_hip_roll: 0.1369, l_hip_pitch: 0.647, l_knee: 1.0145, l_ankle_pitch: 0.6609, l_ankle_roll: -0.0116, r_hip_yaw: 0.0276, r_hip_roll: 0.2294, r_hip_pitch: 0.876, r_knee: 0.3706, r_ankle_pitch: -0.2067,
    r_ankle_roll: -0.1083}
- beat: 5.125
  pose: {head_pan: -0.078, head_tilt: -0.063, l_shoulder_pitch: 0.4178, l_shoulder_roll: 0.1233, l_elbow: 1.2708, r_shoulder_pitch: 1.1072, r_shoulder_roll: -0.578, r_elbow: 2.0335, l_hip_yaw: 0.0105, l_hip_roll: 0.1445,
    l_hip_pitch: 0.6458, l_knee: 1.0242, l_ankle_pitch: 0.6694, l_ankle_roll: -0.0143, r_hip_yaw: 0.0389, r_hip_roll: 0.2366, r_hip_pitch: 0.8734, r_knee: 0.3695, r_ankle_pitch: -0.2074, r_ankle_roll: -0.1106}
- beat: 5.25
  pose: {head_pan: -0.0567, head_tilt: -0.0601, l_shoulder_pitch: 0.4247, l_shoulder_roll: 0.1267, l_elbow: 1.2739, r_shoulder_pitch: 1.0542, r_shoulder_roll: -0.5781, r_elbow: 2.0079, l_hip_yaw: 0.0239,
    l_hip_roll: 0.149, l_hip_pitch: 0.6509, l_knee: 1.0358, l_ankle_pitch: 0.6773, l_ankle_roll: -0.0158, r_hip_yaw: 0.0523, r_hip_roll: 0.2409, r_hip_pitch: 0.8761, r_knee: 0.3666, r_ankle_pitch: -0.2116,
    r_ankle_roll: -0.1118}
- beat: 5.375
  pose: {head_pan: -0.0391, head_tilt: -0.0615, l_shoulder_pitch: 0.4286, l_shoulder_roll: 0.1301, l_elbow: 1.2836, r_shoulder_pitch: 1.0178, r_shoulder_roll: -0.5821, r_elbow: 1.9874, l_hip_yaw: 0.0407,
    l_hip_roll: 0.1454, l_hip_pitch: 0.6597, l_knee: 1.0457, l_ankle_pitch: 0.6832, l_ankle_roll: -0.0142, r_hip_yaw: 0.0696, r_hip_roll: 0.2372, r_hip_pitch: 0.8843, r_knee: 0.3625, r_ankle_pitch: -0.219,
    r_ankle_roll: -0.1104}
- beat: 5.5
  pose: {head_pan: -0.0272, head_tilt: -0.0628, l_shoulder_pitch: 0.4282, l_shoulder_roll: 0.1319, l_elbow: 1.2951, r_shoulder_pitch: 1.0073, r_shoulder_roll: -0.5871, r_elbow: 1.9826, l_hip_yaw: 0.0602,
    l_hip_roll: 0.1304, l_hip_pitch: 0.6684, l_knee: 1.0504, l_ankle_pitch: 0.6863, l_ankle_roll: -0.0084, r_hip_yaw: 0.0899, r_hip_roll: 0.2226, r_hip_pitch: 0.8966, r_knee: 0.3585, r_ankle_pitch: -0.2286,
    r_ankle_roll: -0.1051}
- beat: 5.625
  pose: {head_pan: -0.0197, head_tilt: -0.0629, l_shoulder_pitch: 0.4273, l_shoulder_roll: 0.1307, l_elbow: 1.3012, r_shoulder_pitch: 1.0056, r_shoulder_roll: -0.5898, r_elbow: 1.9812, l_hip_yaw: 0.0797,
    l_hip_roll: 0.1067, l_hip_pitch: 0.6721, l_knee: 1.0479, l_ankle_pitch: 0.6865, l_ankle_roll: 0.0007, r_hip_yaw: 0.1101, r_hip_roll: 0.1996, r_hip_pitch: 0.9089, r_knee: 0.356, r_ankle_pitch: -0.2376,
    r_ankle_roll: -0.0968}
- beat: 5.75
  pose: {head_pan: -0.0158, head_tilt: -0.0628, l_shoulder_pitch: 0.4258, l_shoulder_roll: 0.1265, l_elbow: 1.3031, r_shoulder_pitch: 1.0023, r_shoulder_roll: -0.587, r_elbow: 1.977, l_hip_yaw: 0.0981,
    l_hip_roll: 0.0778, l_hip_pitch: 0.6676, l_knee: 1.0382, l_ankle_pitch: 0.6845, l_ankle_roll: 0.0117, r_hip_yaw: 0.1288, r_hip_roll: 0.1711, r_hip_pitch: 0.9178, r_knee: 0.356, r_ankle_pitch: -0.2441,
    r_ankle_roll: -0.0865}
- beat: 5.875
  pose: {head_pan: -0.0136, head_tilt: -0.0632, l_shoulder_pitch: 0.4234, l_shoulder_roll: 0.122, l_elbow: 1.3062, r_shoulder_pitch: 0.996, r_shoulder_roll: -0.5802, r_elbow: 1.9733, l_hip_yaw: 0.1156,
    l_hip_roll: 0.0487, l_hip_pitch: 0.6579, l_knee: 1.0253, l_ankle_pitch: 0.6821, l_ankle_roll: 0.0226, r_hip_yaw: 0.1464, r_hip_roll: 0.1424, r_hip_pitch: 0.9236, r_knee: 0.3576, r_ankle_pitch: -0.2484,
    r_ankle_roll: -0.0759}
- beat: 6
  pose: {head_pan: -0.0121, head_tilt: -0.0652, l_shoulder_pitch: 0.422, l_shoulder_roll: 0.1197, l_elbow: 1.3112, r_shoulder_pitch: 0.9895, r_shoulder_roll: -0.5725, r_elbow: 1.9737, l_hip_yaw: 0.1316,
    l_hip_roll: 0.0228, l_hip_pitch: 0.6452, l_knee: 1.0115, l_ankle_pitch: 0.6799, l_ankle_roll: 0.0321, r_hip_yaw: 0.1621, r_hip_roll: 0.1164, r_hip_pitch: 0.9266, r_knee: 0.3601, r_ankle_pitch: -0.2507,
    r_ankle_roll: -0.0663}
- beat: 6.125
  pose: {head_pan: -0.0107, head_tilt: -0.0688, l_shoulder_pitch: 0.4227, l_shoulder_roll: 0.1206, l_elbow: 1.3165, r_shoulder_pitch: 0.9864, r_shoulder_roll: -0.5651, r_elbow: 1.9757, l_hip_yaw: 0.146,
    l_hip_roll: 0.0004, l_hip_pitch: 0.6328, l_knee: 0.9989, l_ankle_pitch: 0.678, l_ankle_roll: 0.0402, r_hip_yaw: 0.1762, r_hip_roll: 0.0938, r_hip_pitch: 0.9285, r_knee: 0.3627, r_ankle_pitch: -0.2524,
    r_ankle_roll: -0.0578}
- beat: 6.25
  pose: {head_pan: -0.0096, head_tilt: -0.0726, l_shoulder_pitch: 0.425, l_shoulder_roll: 0.1272, l_elbow: 1.3226, r_shoulder_pitch: 0.9908, r_shoulder_roll: -0.5544, r_elbow: 1.9748, l_hip_yaw: 0.1596,
    l_hip_roll: -0.0179, l_hip_pitch: 0.6235, l_knee: 0.9898, l_ankle_pitch: 0.6772, l_ankle_roll: 0.0466, r_hip_yaw: 0.1895, r_hip_roll: 0.0749, r_hip_pitch: 0.9307, r_knee: 0.3644, r_ankle_pitch: -0.2545,
    r_ankle_roll: -0.0509}
- beat: 6.375
  pose: {head_pan: -0.0088, head_tilt: -0.0749, l_shoulder_pitch: 0.4286, l_shoulder_roll: 0.1375, l_elbow: 1.3286, r_shoulder_pitch: 1.0011, r_shoulder_roll: -0.5398, r_elbow: 1.9717, l_hip_yaw: 0.1729,
    l_hip_roll: -0.0333, l_hip_pitch: 0.6181, l_knee: 0.9844, l_ankle_pitch: 0.6774, l_ankle_roll: 0.0518, r_hip_yaw: 0.2025, r_hip_roll: 0.0588, r_hip_pitch: 0.9341, r_knee: 0.3649, r_ankle_pitch: -0.2577,
    r_ankle_roll: -0.0449}
- beat: 6.5
  pose: {head_pan: -0.0082, head_tilt: -0.0758, l_shoulder_pitch: 0.4344, l_shoulder_roll: 0.1487, l_elbow: 1.3328, r_shoulder_pitch: 1.0146, r_shoulder_roll: -0.5242, r_elbow: 1.9699, l_hip_yaw: 0.1846,
    l_hip_roll: -0.0454, l_hip_pitch: 0.6161, l_knee: 0.9821, l_ankle_pitch: 0.6782, l_ankle_roll: 0.0558, r_hip_yaw: 0.214, r_hip_roll: 0.046, r_hip_pitch: 0.9381, r_knee: 0.3644, r_ankle_pitch: -0.2614,
    r_ankle_roll: -0.0402}
- beat: 6.625
  pose: {head_pan: -0.0081, head_tilt: -0.0768, l_shoulder_pitch: 0.4429, l_shoulder_roll: 0.1586, l_elbow: 1.3355, r_shoulder_pitch: 1.0256, r_shoulder_roll: -0.5104, r_elbow: 1.9698, l_hip_yaw: 0.1932,
    l_hip_roll: -0.0542, l_hip_pitch: 0.6166, l_knee: 0.9818, l_ankle_pitch: 0.679, l_ankle_roll: 0.0586, r_hip_yaw: 0.2226, r_hip_roll: 0.0366, r_hip_pitch: 0.9419, r_knee: 0.3635, r_ankle_pitch: -0.2649,
    r_ankle_roll: -0.0368}
- beat: 6.75
  pose: {head_pan: -0.0091, head_tilt: -0.0779, l_shoulder_pitch: 0.4548, l_shoulder_roll: 0.1658, l_elbow: 1.3377, r_shoulder_pitch: 1.0301, r_shoulder_roll: -0.4988, r_elbow: 1.9682, l_hip_yaw: 0.1977,
    l_hip_roll: -0.0606, l_hip_pitch: 0.6212, l_knee: 0.9836, l_ankle_pitch: 0.6792, l_ankle_roll: 0.0607, r_hip_yaw: 0.2273, r_hip_roll: 0.0298, r_hip_pitch: 0.9468, r_knee: 0.3617, r_ankle_pitch: -0.2688,
    r_ankle_roll: -0.0344}
- beat: 6.875
  pose: {head_pan: -0.0111, head_tilt: -0.0775, l_shoulder_pitch: 0.4672, l_shoulder_roll: 0.1687, l_elbow: 1.3415, r_shoulder_pitch: 1.0307, r_shoulder_roll: -0.4887, r_elbow: 1.9639, l_hip_yaw: 0.2, l_hip_roll: -0.0676,
    l_hip_pitch: 0.6317, l_knee: 0.9877, l_ankle_pitch: 0.6788, l_ankle_roll: 0.0632, r_hip_yaw: 0.2301, r_hip_roll: 0.0225, r_hip_pitch: 0.955, r_knee: 0.3583, r_ankle_pitch: -0.2746, r_ankle_roll: -0.0317}
- beat: 7
  pose: {head_pan: -0.0139, head_tilt: -0.0754, l_shoulder_pitch: 0.4756, l_shoulder_roll: 0.1671, l_elbow: 1.3483, r_shoulder_pitch: 1.032, r_shoulder_roll: -0.481, r_elbow: 1.96, l_hip_yaw: 0.2026, l_hip_roll: -0.0773,
    l_hip_pitch: 0.6468, l_knee: 0.9933, l_ankle_pitch: 0.6782, l_ankle_roll: 0.0669, r_hip_yaw: 0.2335, r_hip_roll: 0.0123, r_hip_pitch: 0.9667, r_knee: 0.3535, r_ankle_pitch: -0.2825, r_ankle_roll: -0.0279}
- beat: 7.125
  pose: {head_pan: -0.0169, head_tilt: -0.0743, l_shoulder_pitch: 0.4805, l_shoulder_roll: 0.1603, l_elbow: 1.3533, r_shoulder_pitch: 1.0352, r_shoulder_roll: -0.4799, r_elbow: 1.9604, l_hip_yaw: 0.2049,
    l_hip_roll: -0.0899, l_hip_pitch: 0.6581, l_knee: 0.9947, l_ankle_pitch: 0.6762, l_ankle_roll: 0.0716, r_hip_yaw: 0.2363, r_hip_roll: -0.0007, r_hip_pitch: 0.9773, r_knee: 0.3498, r_ankle_pitch: -0.2892,
    r_ankle_roll: -0.0229}
- beat: 7.25
  pose: {head_pan: -0.0194, head_tilt: -0.0763, l_shoulder_pitch: 0.485, l_shoulder_roll: 0.1475, l_elbow: 1.3532, r_shoulder_pitch: 1.0385, r_shoulder_roll: -0.4878, r_elbow: 1.9648, l_hip_yaw: 0.2046,
    l_hip_roll: -0.105, l_hip_pitch: 0.6577, l_knee: 0.9858, l_ankle_pitch: 0.6711, l_ankle_roll: 0.0773, r_hip_yaw: 0.2363, r_hip_roll: -0.0163, r_hip_pitch: 0.9822, r_knee: 0.35, r_ankle_pitch: -0.2912,
    r_ankle_roll: -0.0168}
- beat: 7.375
  pose: {head_pan: -0.0212, head_tilt: -0.0799, l_shoulder_pitch: 0.4886, l_shoulder_roll: 0.131, l_elbow: 1.351, r_shoulder_pitch: 1.0388, r_shoulder_roll: -0.5001, r_elbow: 1.9706, l_hip_yaw: 0.2023,
    l_hip_roll: -0.1219, l_hip_pitch: 0.6459, l_knee: 0.9675, l_ankle_pitch: 0.6631, l_ankle_roll: 0.0836, r_hip_yaw: 0.2337, r_hip_roll: -0.0335, r_hip_pitch: 0.9816, r_knee: 0.354, r_ankle_pitch: -0.2886,
    r_ankle_roll: -0.0101}
- beat: 7.5
  pose: {head_pan: -0.0223, head_tilt: -0.0827, l_shoulder_pitch: 0.4903, l_shoulder_roll: 0.1149, l_elbow: 1.3477, r_shoulder_pitch: 1.033, r_shoulder_roll: -0.5118, r_elbow: 1.9767, l_hip_yaw: 0.1985,
    l_hip_roll: -0.1385, l_hip_pitch: 0.6284, l_knee: 0.9445, l_ankle_pitch: 0.6537, l_ankle_roll: 0.0897, r_hip_yaw: 0.2295, r_hip_roll: -0.0504, r_hip_pitch: 0.9781, r_knee: 0.3602, r_ankle_pitch: -0.2833,
    r_ankle_roll: -0.0036}
- beat: 7.625
  pose: {head_pan: -0.0225, head_tilt: -0.0843, l_shoulder_pitch: 0.492, l_shoulder_roll: 0.1005, l_elbow: 1.3384, r_shoulder_pitch: 1.0231, r_shoulder_roll: -0.5227, r_elbow: 1.9824, l_hip_yaw: 0.1917,
    l_hip_roll: -0.1546, l_hip_pitch: 0.6075, l_knee: 0.9174, l_ankle_pitch: 0.6422, l_ankle_roll: 0.0954, r_hip_yaw: 0.222, r_hip_roll: -0.0666, r_hip_pitch: 0.973, r_knee: 0.3684, r_ankle_pitch: -0.2757,
    r_ankle_roll: 0.0024}
- beat: 7.75
  pose: {head_pan: -0.0225, head_tilt: -0.0845, l_shoulder_pitch: 0.4957, l_shoulder_roll: 0.0886, l_elbow: 1.3206, r_shoulder_pitch: 1.0137, r_shoulder_roll: -0.5333, r_elbow: 1.9862, l_hip_yaw: 0.1803,
    l_hip_roll: -0.1698, l_hip_pitch: 0.5844, l_knee: 0.8868, l_ankle_pitch: 0.6282, l_ankle_roll: 0.1007, r_hip_yaw: 0.2101, r_hip_roll: -0.0817, r_hip_pitch: 0.9666, r_knee: 0.3787, r_ankle_pitch: -0.2659,
    r_ankle_roll: 0.0078}
- beat: 7.875
  pose: {head_pan: -0.0235, head_tilt: -0.082, l_shoulder_pitch: 0.502, l_shoulder_roll: 0.081, l_elbow: 1.2943, r_shoulder_pitch: 1.0058, r_shoulder_roll: -0.5425, r_elbow: 1.9857, l_hip_yaw: 0.1628, l_hip_roll: -0.181,
    l_hip_pitch: 0.5595, l_knee: 0.8542, l_ankle_pitch: 0.6124, l_ankle_roll: 0.1045, r_hip_yaw: 0.192, r_hip_roll: -0.0924, r_hip_pitch: 0.9582, r_knee: 0.3914, r_ankle_pitch: -0.2531, r_ankle_roll: 0.0113}
- beat: 8
  pose: {head_pan: -0.026, head_tilt: -0.0772, l_shoulder_pitch: 0.5102, l_shoulder_roll: 0.0764, l_elbow: 1.2638, r_shoulder_pitch: 0.9968, r_shoulder_roll: -0.5508, r_elbow: 1.9825, l_hip_yaw: 0.1395,
    l_hip_roll: -0.1861, l_hip_pitch: 0.5336, l_knee: 0.8221, l_ankle_pitch: 0.5959, l_ankle_roll: 0.106, r_hip_yaw: 0.168, r_hip_roll: -0.0965, r_hip_pitch: 0.947, r_knee: 0.4063, r_ankle_pitch: -0.2372,
    r_ankle_roll: 0.0121}
- beat: 8.125
  pose: {head_pan: -0.0296, head_tilt: -0.0716, l_shoulder_pitch: 0.5184, l_shoulder_roll: 0.0725, l_elbow: 1.2336, r_shoulder_pitch: 0.986, r_shoulder_roll: -0.5583, r_elbow: 1.979, l_hip_yaw: 0.1108,
    l_hip_roll: -0.1832, l_hip_pitch: 0.5082, l_knee: 0.7934, l_ankle_pitch: 0.5806, l_ankle_roll: 0.1047, r_hip_yaw: 0.1385, r_hip_roll: -0.0922, r_hip_pitch: 0.9328, r_knee: 0.4227, r_ankle_pitch: -0.2185,
    r_ankle_roll: 0.0096}
- beat: 8.25
  pose: {head_pan: -0.0333, head_tilt: -0.0674, l_shoulder_pitch: 0.5244, l_shoulder_roll: 0.0697, l_elbow: 1.2087, r_shoulder_pitch: 0.9749, r_shoulder_roll: -0.5634, r_elbow: 1.9749, l_hip_yaw: 0.0806,
    l_hip_roll: -0.1738, l_hip_pitch: 0.487, l_knee: 0.7719, l_ankle_pitch: 0.5682, l_ankle_roll: 0.1011, r_hip_yaw: 0.1076, r_hip_roll: -0.0812, r_hip_pitch: 0.9177, r_knee: 0.4375, r_ankle_pitch: -0.2002,
    r_ankle_roll: 0.0047}
- beat: 8.375
  pose: {head_pan: -0.0373, head_tilt: -0.066, l_shoulder_pitch: 0.5273, l_shoulder_roll: 0.0712, l_elbow: 1.1964, r_shoulder_pitch: 0.9648, r_shoulder_roll: -0.5638, r_elbow: 1.9701, l_hip_yaw: 0.0532,
    l_hip_roll: -0.1563, l_hip_pitch: 0.4788, l_knee: 0.7657, l_ankle_pitch: 0.5621, l_ankle_roll: 0.0947, r_hip_yaw: 0.0798, r_hip_roll: -0.0623, r_hip_pitch: 0.9049, r_knee: 0.4448, r_ankle_pitch: -0.1877,
    r_ankle_roll: -0.0029}
- beat: 8.5
  pose: {head_pan: -0.0425, head_tilt: -0.0656, l_shoulder_pitch: 0.5303, l_shoulder_roll: 0.0775, l_elbow: 1.1942, r_shoulder_pitch: 0.9548, r_shoulder_roll: -0.5625, r_elbow: 1.9662, l_hip_yaw: 0.03,
    l_hip_roll: -0.1341, l_hip_pitch: 0.4846, l_knee: 0.773, l_ankle_pitch: 0.5611, l_ankle_roll: 0.0867, r_hip_yaw: 0.0566, r_hip_roll: -0.0389, r_hip_pitch: 0.8967, r_knee: 0.4438, r_ankle_pitch: -0.1824,
    r_ankle_roll: -0.0121}
- beat: 8.625
  pose: {head_pan: -0.0491, head_tilt: -0.0644, l_shoulder_pitch: 0.5338, l_shoulder_roll: 0.0871, l_elbow: 1.2004, r_shoulder_pitch: 0.9452, r_shoulder_roll: -0.5627, r_elbow: 1.965, l_hip_yaw: 0.0117,
    l_hip_roll: -0.1112, l_hip_pitch: 0.5041, l_knee: 0.7902, l_ankle_pitch: 0.5631, l_ankle_roll: 0.0785, r_hip_yaw: 0.0389, r_hip_roll: -0.0153, r_hip_pitch: 0.8956, r_knee: 0.4355, r_ankle_pitch: -0.1847,
    r_ankle_roll: -0.0212}
- beat: 8.75
  pose: {head_pan: -0.056, head_tilt: -0.0608, l_shoulder_pitch: 0.5333, l_shoulder_roll: 0.0961, l_elbow: 1.2139, r_shoulder_pitch: 0.9406, r_shoulder_roll: -0.563, r_elbow: 1.9647, l_hip_yaw: -0.0022,
    l_hip_roll: -0.0938, l_hip_pitch: 0.5284, l_knee: 0.8078, l_ankle_pitch: 0.5647, l_ankle_roll: 0.0723, r_hip_yaw: 0.026, r_hip_roll: 0.0024, r_hip_pitch: 0.9002, r_knee: 0.4254, r_ankle_pitch: -0.1907,
    r_ankle_roll: -0.028}
- beat: 8.875
  pose: {head_pan: -0.0644, head_tilt: -0.0559, l_shoulder_pitch: 0.525, l_shoulder_roll: 0.1033, l_elbow: 1.2349, r_shoulder_pitch: 0.9454, r_shoulder_roll: -0.5586, r_elbow: 1.9635, l_hip_yaw: -0.0094,
    l_hip_roll: -0.0857, l_hip_pitch: 0.5514, l_knee: 0.821, l_ankle_pitch: 0.565, l_ankle_roll: 0.0693, r_hip_yaw: 0.0199, r_hip_roll: 0.0105, r_hip_pitch: 0.9092, r_knee: 0.4162, r_ankle_pitch: -0.1986,
    r_ankle_roll: -0.0312}
- beat: 9
  pose: {head_pan: -0.0759, head_tilt: -0.0534, l_shoulder_pitch: 0.5135, l_shoulder_roll: 0.1083, l_elbow: 1.2568, r_shoulder_pitch: 0.9531, r_shoulder_roll: -0.5484, r_elbow: 1.9613, l_hip_yaw: -0.0107,
    l_hip_roll: -0.0827, l_hip_pitch: 0.5711, l_knee: 0.8318, l_ankle_pitch: 0.5658, l_ankle_roll: 0.0683, r_hip_yaw: 0.0195, r_hip_roll: 0.0134, r_hip_pitch: 0.919, r_knee: 0.4081, r_ankle_pitch: -0.2068,
    r_ankle_roll: -0.0325}
- beat: 9.125
  pose: {head_pan: -0.0892, head_tilt: -0.0564, l_shoulder_pitch: 0.5035, l_shoulder_roll: 0.11, l_elbow: 1.2764, r_shoulder_pitch: 0.9553, r_shoulder_roll: -0.536, r_elbow: 1.9603, l_hip_yaw: -0.0083,
    l_hip_roll: -0.0801, l_hip_pitch: 0.5874, l_knee: 0.8428, l_ankle_pitch: 0.5682, l_ankle_roll: 0.0674, r_hip_yaw: 0.0227, r_hip_roll: 0.0159, r_hip_pitch: 0.9272, r_knee: 0.4011, r_ankle_pitch: -0.2143,
    r_ankle_roll: -0.0335}
- beat: 9.25
  pose: {head_pan: -0.1011, head_tilt: -0.063, l_shoulder_pitch: 0.4948, l_shoulder_roll: 0.1093, l_elbow: 1.2981, r_shoulder_pitch: 0.9545, r_shoulder_roll: -0.525, r_elbow: 1.9615, l_hip_yaw: -0.0034,
    l_hip_roll: -0.0758, l_hip_pitch: 0.6016, l_knee: 0.8554, l_ankle_pitch: 0.5727, l_ankle_roll: 0.066, r_hip_yaw: 0.0282, r_hip_roll: 0.0202, r_hip_pitch: 0.9335, r_knee: 0.3946, r_ankle_pitch: -0.2209,
    r_ankle_roll: -0.0351}
- beat: 9.375
  pose: {head_pan: -0.1084, head_tilt: -0.0706, l_shoulder_pitch: 0.4876, l_shoulder_roll: 0.1081, l_elbow: 1.3234, r_shoulder_pitch: 0.9586, r_shoulder_roll: -0.5168, r_elbow: 1.9636, l_hip_yaw: 0.0041,
    l_hip_roll: -0.0695, l_hip_pitch: 0.6153, l_knee: 0.8709, l_ankle_pitch: 0.5794, l_ankle_roll: 0.064, r_hip_yaw: 0.0363, r_hip_roll: 0.0265, r_hip_pitch: 0.9387, r_knee: 0.388, r_ankle_pitch: -0.2275,
    r_ankle_roll: -0.0373}
- beat: 9.5
  pose: {head_pan: -0.1102, head_tilt: -0.0772, l_shoulder_pitch: 0.4853, l_shoulder_roll: 0.1071, l_elbow: 1.3464, r_shoulder_pitch: 0.9691, r_shoulder_roll: -0.511, r_elbow: 1.964, l_hip_yaw: 0.0135,
    l_hip_roll: -0.0616, l_hip_pitch: 0.629, l_knee: 0.8887, l_ankle_pitch: 0.5878, l_ankle_roll: 0.0614, r_hip_yaw: 0.0462, r_hip_roll: 0.0345, r_hip_pitch: 0.9432, r_knee: 0.3815, r_ankle_pitch: -0.2342,
    r_ankle_roll: -0.04}
- beat: 9.625
  pose: {head_pan: -0.1076, head_tilt: -0.0818, l_shoulder_pitch: 0.489, l_shoulder_roll: 0.1062, l_elbow: 1.3612, r_shoulder_pitch: 0.9815, r_shoulder_roll: -0.5066, r_elbow: 1.9618, l_hip_yaw: 0.0239,
    l_hip_roll: -0.0528, l_hip_pitch: 0.6403, l_knee: 0.9067, l_ankle_pitch: 0.597, l_ankle_roll: 0.0586, r_hip_yaw: 0.0568, r_hip_roll: 0.0433, r_hip_pitch: 0.9461, r_knee: 0.3758, r_ankle_pitch: -0.2398,
    r_ankle_roll: -0.043}
- beat: 9.75
  pose: {head_pan: -0.1037, head_tilt: -0.0842, l_shoulder_pitch: 0.4963, l_shoulder_roll: 0.1069, l_elbow: 1.3668, r_shoulder_pitch: 0.9906, r_shoulder_roll: -0.5027, r_elbow: 1.9591, l_hip_yaw: 0.0342,
    l_hip_roll: -0.0432, l_hip_pitch: 0.6474, l_knee: 0.923, l_ankle_pitch: 0.6064, l_ankle_roll: 0.0553, r_hip_yaw: 0.0672, r_hip_roll: 0.053, r_hip_pitch: 0.9463, r_knee: 0.3719, r_ankle_pitch: -0.2434,
    r_ankle_roll: -0.0464}
- beat: 9.875
  pose: {head_pan: -0.1013, head_tilt: -0.0857, l_shoulder_pitch: 0.5063, l_shoulder_roll: 0.1121, l_elbow: 1.3665, r_shoulder_pitch: 0.9933, r_shoulder_roll: -0.4991, r_elbow: 1.9581, l_hip_yaw: 0.043,
    l_hip_roll: -0.0324, l_hip_pitch: 0.6511, l_knee: 0.9371, l_ankle_pitch: 0.6153, l_ankle_roll: 0.0514, r_hip_yaw: 0.0759, r_hip_roll: 0.0638, r_hip_pitch: 0.9442, r_knee: 0.3693, r_ankle_pitch: -0.2451,
    r_ankle_roll: -0.0502}
- beat: 10
  pose: {head_pan: -0.1014, head_tilt: -0.0869, l_shoulder_pitch: 0.5233, l_shoulder_roll: 0.1251, l_elbow: 1.3621, r_shoulder_pitch: 0.9901, r_shoulder_roll: -0.4957, r_elbow: 1.9572, l_hip_yaw: 0.0484,
    l_hip_roll: -0.0213, l_hip_pitch: 0.6552, l_knee: 0.9496, l_ankle_pitch: 0.6223, l_ankle_roll: 0.0472, r_hip_yaw: 0.0811, r_hip_roll: 0.0748, r_hip_pitch: 0.9423, r_knee: 0.3672, r_ankle_pitch: -0.2463,
    r_ankle_roll: -0.0543}
- beat: 10.125
  pose: {head_pan: -0.1036, head_tilt: -0.0886, l_shoulder_pitch: 0.55, l_shoulder_roll: 0.1445, l_elbow: 1.3557, r_shoulder_pitch: 0.9842, r_shoulder_roll: -0.4909, r_elbow: 1.9522, l_hip_yaw: 0.0517,
    l_hip_roll: -0.0113, l_hip_pitch: 0.6651, l_knee: 0.9632, l_ankle_pitch: 0.6279, l_ankle_roll: 0.0433, r_hip_yaw: 0.0846, r_hip_roll: 0.0848, r_hip_pitch: 0.9442, r_knee: 0.3636, r_ankle_pitch: -0.2496,
    r_ankle_roll: -0.0583}
- beat: 10.25
  pose: {head_pan: -0.1068, head_tilt: -0.0922, l_shoulder_pitch: 0.5819, l_shoulder_roll: 0.1646, l_elbow: 1.3452, r_shoulder_pitch: 0.9769, r_shoulder_roll: -0.4832, r_elbow: 1.942, l_hip_yaw: 0.0563,
    l_hip_roll: -0.0018, l_hip_pitch: 0.6841, l_knee: 0.9818, l_ankle_pitch: 0.6338, l_ankle_roll: 0.0396, r_hip_yaw: 0.0899, r_hip_roll: 0.0941, r_hip_pitch: 0.9519, r_knee: 0.3573, r_ankle_pitch: -0.2569,
    r_ankle_roll: -0.062}
- beat: 10.375
  pose: {head_pan: -0.1093, head_tilt: -0.0973, l_shoulder_pitch: 0.6101, l_shoulder_roll: 0.1779, l_elbow: 1.3251, r_shoulder_pitch: 0.9673, r_shoulder_roll: -0.4776, r_elbow: 1.9326, l_hip_yaw: 0.062,
    l_hip_roll: 0.0073, l_hip_pitch: 0.7044, l_knee: 1.0013, l_ankle_pitch: 0.6402, l_ankle_roll: 0.0362, r_hip_yaw: 0.0963, r_hip_roll: 0.103, r_hip_pitch: 0.9606, r_knee: 0.3506, r_ankle_pitch: -0.2649,
    r_ankle_roll: -0.0654}
- beat: 10.5
  pose: {head_pan: -0.1107, head_tilt: -0.1021, l_shoulder_pitch: 0.6299, l_shoulder_roll: 0.18, l_elbow: 1.2918, r_shoulder_pitch: 0.9549, r_shoulder_roll: -0.4824, r_elbow: 1.9294, l_hip_yaw: 0.065, l_hip_roll: 0.013,
    l_hip_pitch: 0.7151, l_knee: 1.0122, l_ankle_pitch: 0.6439, l_ankle_roll: 0.0342, r_hip_yaw: 0.0996, r_hip_roll: 0.1085, r_hip_pitch: 0.9649, r_knee: 0.347, r_ankle_pitch: -0.2689, r_ankle_roll: -0.0674}
- beat: 10.625
  pose: {head_pan: -0.1119, head_tilt: -0.1043, l_shoulder_pitch: 0.641, l_shoulder_roll: 0.1747, l_elbow: 1.2554, r_shoulder_pitch: 0.9417, r_shoulder_roll: -0.4945, r_elbow: 1.9306, l_hip_yaw: 0.0641,
    l_hip_roll: 0.0142, l_hip_pitch: 0.7166, l_knee: 1.0133, l_ankle_pitch: 0.644, l_ankle_roll: 0.034, r_hip_yaw: 0.0988, r_hip_roll: 0.1097, r_hip_pitch: 0.9652, r_knee: 0.3466, r_ankle_pitch: -0.2691,
    r_ankle_roll: -0.0676}
- beat: 10.75
  pose: {head_pan: -0.1129, head_tilt: -0.1029, l_shoulder_pitch: 0.6431, l_shoulder_roll: 0.1624, l_elbow: 1.2239, r_shoulder_pitch: 0.9307, r_shoulder_roll: -0.5087, r_elbow: 1.9343, l_hip_yaw: 0.0576,
    l_hip_roll: 0.0112, l_hip_pitch: 0.7125, l_knee: 1.0058, l_ankle_pitch: 0.6396, l_ankle_roll: 0.0353, r_hip_yaw: 0.0922, r_hip_roll: 0.1068, r_hip_pitch: 0.9635, r_knee: 0.3485, r_ankle_pitch: -0.2667,
    r_ankle_roll: -0.0663}
- beat: 10.875
  pose: {head_pan: -0.1136, head_tilt: -0.1002, l_shoulder_pitch: 0.6416, l_shoulder_roll: 0.1461, l_elbow: 1.1984, r_shoulder_pitch: 0.9244, r_shoulder_roll: -0.521, r_elbow: 1.9377, l_hip_yaw: 0.0458,
    l_hip_roll: 0.0069, l_hip_pitch: 0.7066, l_knee: 0.9936, l_ankle_pitch: 0.6321, l_ankle_roll: 0.0371, r_hip_yaw: 0.0803, r_hip_roll: 0.1027, r_hip_pitch: 0.9611, r_knee: 0.3514, r_ankle_pitch: -0.2626,
    r_ankle_roll: -0.0647}
- beat: 11
  pose: {head_pan: -0.1143, head_tilt: -0.098, l_shoulder_pitch: 0.6389, l_shoulder_roll: 0.1284, l_elbow: 1.1805, r_shoulder_pitch: 0.9261, r_shoulder_roll: -0.529, r_elbow: 1.9394, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0039, l_hip_pitch: 0.6994, l_knee: 0.9785, l_ankle_pitch: 0.6222, l_ankle_roll: 0.0383, r_hip_yaw: 0.0631, r_hip_roll: 0.0998, r_hip_pitch: 0.9573, r_knee: 0.3554, r_ankle_pitch: -0.2569,
    r_ankle_roll: -0.0636}
- beat: 11.125
  pose: {head_pan: -0.1154, head_tilt: -0.0958, l_shoulder_pitch: 0.6365, l_shoulder_roll: 0.1117, l_elbow: 1.1691, r_shoulder_pitch: 0.933, r_shoulder_roll: -0.5331, r_elbow: 1.9402, l_hip_yaw: 0.0081,
    l_hip_roll: 0.0045, l_hip_pitch: 0.6923, l_knee: 0.9636, l_ankle_pitch: 0.6118, l_ankle_roll: 0.0381, r_hip_yaw: 0.0422, r_hip_roll: 0.1004, r_hip_pitch: 0.952, r_knee: 0.3598, r_ankle_pitch: -0.2499,
    r_ankle_roll: -0.0638}
- beat: 11.25
  pose: {head_pan: -0.1168, head_tilt: -0.0931, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.0972, l_elbow: 1.1623, r_shoulder_pitch: 0.9404, r_shoulder_roll: -0.5348, r_elbow: 1.9408, l_hip_yaw: -0.0158,
    l_hip_roll: 0.0102, l_hip_pitch: 0.6851, l_knee: 0.95, l_ankle_pitch: 0.6016, l_ankle_roll: 0.0357, r_hip_yaw: 0.0178, r_hip_roll: 0.106, r_hip_pitch: 0.9448, r_knee: 0.3647, r_ankle_pitch: -0.2414,
    r_ankle_roll: -0.0658}
- beat: 11.375
  pose: {head_pan: -0.1172, head_tilt: -0.0897, l_shoulder_pitch: 0.6357, l_shoulder_roll: 0.0854, l_elbow: 1.1561, r_shoulder_pitch: 0.9461, r_shoulder_roll: -0.5351, r_elbow: 1.9404, l_hip_yaw: -0.0417,
    l_hip_roll: 0.0197, l_hip_pitch: 0.6771, l_knee: 0.9374, l_ankle_pitch: 0.592, l_ankle_roll: 0.0318, r_hip_yaw: -0.0087, r_hip_roll: 0.115, r_hip_pitch: 0.9356, r_knee: 0.3701, r_ankle_pitch: -0.2315,
    r_ankle_roll: -0.0691}
- beat: 11.5
  pose: {head_pan: -0.116, head_tilt: -0.0853, l_shoulder_pitch: 0.635, l_shoulder_roll: 0.0784, l_elbow: 1.1495, r_shoulder_pitch: 0.9501, r_shoulder_roll: -0.5333, r_elbow: 1.9381, l_hip_yaw: -0.0667,
    l_hip_roll: 0.0314, l_hip_pitch: 0.6681, l_knee: 0.9265, l_ankle_pitch: 0.584, l_ankle_roll: 0.0269, r_hip_yaw: -0.0346, r_hip_roll: 0.126, r_hip_pitch: 0.9247, r_knee: 0.3757, r_ankle_pitch: -0.2209,
    r_ankle_roll: -0.073}
- beat: 11.625
  pose: {head_pan: -0.1137, head_tilt: -0.0798, l_shoulder_pitch: 0.6342, l_shoulder_roll: 0.0792, l_elbow: 1.1439, r_shoulder_pitch: 0.9524, r_shoulder_roll: -0.5283, r_elbow: 1.935, l_hip_yaw: -0.0877,
    l_hip_roll: 0.0455, l_hip_pitch: 0.6596, l_knee: 0.9199, l_ankle_pitch: 0.5792, l_ankle_roll: 0.021, r_hip_yaw: -0.0564, r_hip_roll: 0.1393, r_hip_pitch: 0.9133, r_knee: 0.3806, r_ankle_pitch: -0.2109,
    r_ankle_roll: -0.0778}
- beat: 11.75
  pose: {head_pan: -0.11, head_tilt: -0.0722, l_shoulder_pitch: 0.6371, l_shoulder_roll: 0.089, l_elbow: 1.1411, r_shoulder_pitch: 0.9538, r_shoulder_roll: -0.52, r_elbow: 1.9331, l_hip_yaw: -0.1023, l_hip_roll: 0.0635,
    l_hip_pitch: 0.6565, l_knee: 0.9217, l_ankle_pitch: 0.5792, l_ankle_roll: 0.0136, r_hip_yaw: -0.0718, r_hip_roll: 0.1564, r_hip_pitch: 0.9037, r_knee: 0.3827, r_ankle_pitch: -0.2038, r_ankle_roll: -0.0841}
- beat: 11.875
  pose: {head_pan: -0.1029, head_tilt: -0.0627, l_shoulder_pitch: 0.6475, l_shoulder_roll: 0.1035, l_elbow: 1.1393, r_shoulder_pitch: 0.955, r_shoulder_roll: -0.5113, r_elbow: 1.9329, l_hip_yaw: -0.1102,
    l_hip_roll: 0.0853, l_hip_pitch: 0.662, l_knee: 0.9332, l_ankle_pitch: 0.5834, l_ankle_roll: 0.0048, r_hip_yaw: -0.0801, r_hip_roll: 0.1771, r_hip_pitch: 0.8983, r_knee: 0.3809, r_ankle_pitch: -0.2012,
    r_ankle_roll: -0.0917}
- beat: 12
  pose: {head_pan: -0.0899, head_tilt: -0.0547, l_shoulder_pitch: 0.6627, l_shoulder_roll: 0.1154, l_elbow: 1.1365, r_shoulder_pitch: 0.9568, r_shoulder_roll: -0.5058, r_elbow: 1.9344, l_hip_yaw: -0.1132,
    l_hip_roll: 0.1065, l_hip_pitch: 0.673, l_knee: 0.9491, l_ankle_pitch: 0.5893, l_ankle_roll: -0.0035, r_hip_yaw: -0.0832, r_hip_roll: 0.1974, r_hip_pitch: 0.8967, r_knee: 0.377, r_ankle_pitch: -0.2019,
    r_ankle_roll: -0.0992}
- beat: 12.125
  pose: {head_pan: -0.0721, head_tilt: -0.0508, l_shoulder_pitch: 0.6753, l_shoulder_roll: 0.1196, l_elbow: 1.1379, r_shoulder_pitch: 0.961, r_shoulder_roll: -0.5057, r_elbow: 1.9396, l_hip_yaw: -0.1116,
    l_hip_roll: 0.1209, l_hip_pitch: 0.6856, l_knee: 0.9637, l_ankle_pitch: 0.5946, l_ankle_roll: -0.009, r_hip_yaw: -0.0814, r_hip_roll: 0.2112, r_hip_pitch: 0.8992, r_knee: 0.3724, r_ankle_pitch: -0.2052,
    r_ankle_roll: -0.1042}
- beat: 12.25
  pose: {head_pan: -0.0551, head_tilt: -0.0498, l_shoulder_pitch: 0.6798, l_shoulder_roll: 0.1162, l_elbow: 1.1488, r_shoulder_pitch: 0.9662, r_shoulder_roll: -0.508, r_elbow: 1.9484, l_hip_yaw: -0.1046,
    l_hip_roll: 0.126, l_hip_pitch: 0.6998, l_knee: 0.976, l_ankle_pitch: 0.5989, l_ankle_roll: -0.0107, r_hip_yaw: -0.0737, r_hip_roll: 0.2163, r_hip_pitch: 0.9067, r_knee: 0.3672, r_ankle_pitch: -0.2115,
    r_ankle_roll: -0.106}
- beat: 12.375
  pose: {head_pan: -0.0428, head_tilt: -0.0498, l_shoulder_pitch: 0.6741, l_shoulder_roll: 0.106, l_elbow: 1.168, r_shoulder_pitch: 0.968, r_shoulder_roll: -0.5093, r_elbow: 1.9572, l_hip_yaw: -0.0906,
    l_hip_roll: 0.1214, l_hip_pitch: 0.7151, l_knee: 0.9868, l_ankle_pitch: 0.6029, l_ankle_roll: -0.0084, r_hip_yaw: -0.0587, r_hip_roll: 0.2122, r_hip_pitch: 0.9189, r_knee: 0.3613, r_ankle_pitch: -0.221,
    r_ankle_roll: -0.1046}
- beat: 12.5
  pose: {head_pan: -0.0346, head_tilt: -0.049, l_shoulder_pitch: 0.6628, l_shoulder_roll: 0.0932, l_elbow: 1.1879, r_shoulder_pitch: 0.9661, r_shoulder_roll: -0.509, r_elbow: 1.9632, l_hip_yaw: -0.0712,
    l_hip_roll: 0.1104, l_hip_pitch: 0.7287, l_knee: 0.9966, l_ankle_pitch: 0.6078, l_ankle_roll: -0.0035, r_hip_yaw: -0.0381, r_hip_roll: 0.2022, r_hip_pitch: 0.9325, r_knee: 0.3555, r_ankle_pitch: -0.2318,
    r_ankle_roll: -0.1009}
- beat: 12.625
  pose: {head_pan: -0.03, head_tilt: -0.0468, l_shoulder_pitch: 0.6501, l_shoulder_roll: 0.0824, l_elbow: 1.2051, r_shoulder_pitch: 0.9635, r_shoulder_roll: -0.5077, r_elbow: 1.9655, l_hip_yaw: -0.0464,
    l_hip_roll: 0.0958, l_hip_pitch: 0.7395, l_knee: 1.0068, l_ankle_pitch: 0.6148, l_ankle_roll: 0.0029, r_hip_yaw: -0.0122, r_hip_roll: 0.1886, r_hip_pitch: 0.9456, r_knee: 0.3502, r_ankle_pitch: -0.243,
    r_ankle_roll: -0.0959}
- beat: 12.75
  pose: {head_pan: -0.0278, head_tilt: -0.0439, l_shoulder_pitch: 0.639, l_shoulder_roll: 0.0764, l_elbow: 1.2197, r_shoulder_pitch: 0.963, r_shoulder_roll: -0.5053, r_elbow: 1.9652, l_hip_yaw: -0.0184,
    l_hip_roll: 0.0814, l_hip_pitch: 0.7487, l_knee: 1.0188, l_ankle_pitch: 0.6241, l_ankle_roll: 0.0091, r_hip_yaw: 0.0168, r_hip_roll: 0.1751, r_hip_pitch: 0.9576, r_knee: 0.3451, r_ankle_pitch: -0.2541,
    r_ankle_roll: -0.0909}
- beat: 12.875
  pose: {head_pan: -0.0273, head_tilt: -0.041, l_shoulder_pitch: 0.63, l_shoulder_roll: 0.0772, l_elbow: 1.2292, r_shoulder_pitch: 0.9639, r_shoulder_roll: -0.5004, r_elbow: 1.9623, l_hip_yaw: 0.0122, l_hip_roll: 0.0686,
    l_hip_pitch: 0.7548, l_knee: 1.0322, l_ankle_pitch: 0.6356, l_ankle_roll: 0.0144, r_hip_yaw: 0.0479, r_hip_roll: 0.1628, r_hip_pitch: 0.9672, r_knee: 0.3406, r_ankle_pitch: -0.2642, r_ankle_roll: -0.0862}
- beat: 13
  pose: {head_pan: -0.0277, head_tilt: -0.038, l_shoulder_pitch: 0.6201, l_shoulder_roll: 0.0828, l_elbow: 1.234, r_shoulder_pitch: 0.9645, r_shoulder_roll: -0.4934, r_elbow: 1.9592, l_hip_yaw: 0.0439,
    l_hip_roll: 0.0572, l_hip_pitch: 0.7568, l_knee: 1.045, l_ankle_pitch: 0.6483, l_ankle_roll: 0.0191, r_hip_yaw: 0.0798, r_hip_roll: 0.1516, r_hip_pitch: 0.9739, r_knee: 0.3372, r_ankle_pitch: -0.2727,
    r_ankle_roll: -0.0819}
- beat: 13.125
  pose: {head_pan: -0.0295, head_tilt: -0.0347, l_shoulder_pitch: 0.6081, l_shoulder_roll: 0.0932, l_elbow: 1.2343, r_shoulder_pitch: 0.9631, r_shoulder_roll: -0.4861, r_elbow: 1.9592, l_hip_yaw: 0.0759,
    l_hip_roll: 0.0483, l_hip_pitch: 0.7536, l_knee: 1.0566, l_ankle_pitch: 0.662, l_ankle_roll: 0.0225, r_hip_yaw: 0.1116, r_hip_roll: 0.1425, r_hip_pitch: 0.9767, r_knee: 0.3352, r_ankle_pitch: -0.2789,
    r_ankle_roll: -0.0781}
- beat: 13.25
  pose: {head_pan: -0.0334, head_tilt: -0.0312, l_shoulder_pitch: 0.5983, l_shoulder_roll: 0.1067, l_elbow: 1.2304, r_shoulder_pitch: 0.9587, r_shoulder_roll: -0.4805, r_elbow: 1.9619, l_hip_yaw: 0.1057,
    l_hip_roll: 0.0434, l_hip_pitch: 0.7482, l_knee: 1.0676, l_ankle_pitch: 0.6757, l_ankle_roll: 0.0243, r_hip_yaw: 0.1409, r_hip_roll: 0.137, r_hip_pitch: 0.9769, r_knee: 0.334, r_ankle_pitch: -0.2833,
    r_ankle_roll: -0.0757}
- beat: 13.375
  pose: {head_pan: -0.0392, head_tilt: -0.0276, l_shoulder_pitch: 0.5969, l_shoulder_roll: 0.1211, l_elbow: 1.2207, r_shoulder_pitch: 0.9502, r_shoulder_roll: -0.477, r_elbow: 1.9638, l_hip_yaw: 0.1294,
    l_hip_roll: 0.0437, l_hip_pitch: 0.7434, l_knee: 1.0779, l_ankle_pitch: 0.6877, l_ankle_roll: 0.0239, r_hip_yaw: 0.1639, r_hip_roll: 0.1366, r_hip_pitch: 0.9756, r_knee: 0.3333, r_ankle_pitch: -0.286,
    r_ankle_roll: -0.0751}
- beat: 13.5
  pose: {head_pan: -0.0455, head_tilt: -0.0236, l_shoulder_pitch: 0.6038, l_shoulder_roll: 0.1339, l_elbow: 1.2085, r_shoulder_pitch: 0.9394, r_shoulder_roll: -0.4738, r_elbow: 1.9636, l_hip_yaw: 0.1454,
    l_hip_roll: 0.0481, l_hip_pitch: 0.7411, l_knee: 1.0876, l_ankle_pitch: 0.6971, l_ankle_roll: 0.022, r_hip_yaw: 0.1794, r_hip_roll: 0.1403, r_hip_pitch: 0.9739, r_knee: 0.3325, r_ankle_pitch: -0.2876,
    r_ankle_roll: -0.0762}
- beat: 13.625
  pose: {head_pan: -0.0518, head_tilt: -0.0186, l_shoulder_pitch: 0.6158, l_shoulder_roll: 0.1422, l_elbow: 1.1992, r_shoulder_pitch: 0.9302, r_shoulder_roll: -0.4693, r_elbow: 1.963, l_hip_yaw: 0.1534,
    l_hip_roll: 0.0561, l_hip_pitch: 0.7431, l_knee: 1.0971, l_ankle_pitch: 0.7036, l_ankle_roll: 0.0188, r_hip_yaw: 0.1872, r_hip_roll: 0.1478, r_hip_pitch: 0.9731, r_knee: 0.3313, r_ankle_pitch: -0.2887,
    r_ankle_roll: -0.0788}
- beat: 13.75
  pose: {head_pan: -0.058, head_tilt: -0.0138, l_shoulder_pitch: 0.6266, l_shoulder_roll: 0.143, l_elbow: 1.1949, r_shoulder_pitch: 0.925, r_shoulder_roll: -0.4629, r_elbow: 1.9628, l_hip_yaw: 0.155, l_hip_roll: 0.0662,
    l_hip_pitch: 0.7469, l_knee: 1.1052, l_ankle_pitch: 0.7076, l_ankle_roll: 0.0149, r_hip_yaw: 0.1887, r_hip_roll: 0.1575, r_hip_pitch: 0.9723, r_knee: 0.3302, r_ankle_pitch: -0.2889, r_ankle_roll: -0.0823}
- beat: 13.875
  pose: {head_pan: -0.0636, head_tilt: -0.0118, l_shoulder_pitch: 0.6298, l_shoulder_roll: 0.1357, l_elbow: 1.1964, r_shoulder_pitch: 0.924, r_shoulder_roll: -0.4565, r_elbow: 1.9622, l_hip_yaw: 0.1516,
    l_hip_roll: 0.0754, l_hip_pitch: 0.7468, l_knee: 1.1082, l_ankle_pitch: 0.7089, l_ankle_roll: 0.0115, r_hip_yaw: 0.1851, r_hip_roll: 0.1667, r_hip_pitch: 0.9689, r_knee: 0.3304, r_ankle_pitch: -0.2869,
    r_ankle_roll: -0.0856}
- beat: 14
  pose: {head_pan: -0.0681, head_tilt: -0.0138, l_shoulder_pitch: 0.6247, l_shoulder_roll: 0.1216, l_elbow: 1.2027, r_shoulder_pitch: 0.9292, r_shoulder_roll: -0.4531, r_elbow: 1.9607, l_hip_yaw: 0.1451,
    l_hip_roll: 0.0802, l_hip_pitch: 0.7399, l_knee: 1.1038, l_ankle_pitch: 0.7073, l_ankle_roll: 0.0099, r_hip_yaw: 0.1783, r_hip_roll: 0.1716, r_hip_pitch: 0.9625, r_knee: 0.3326, r_ankle_pitch: -0.2823,
    r_ankle_roll: -0.0872}
- beat: 14.125
  pose: {head_pan: -0.0722, head_tilt: -0.0195, l_shoulder_pitch: 0.6175, l_shoulder_roll: 0.104, l_elbow: 1.2091, r_shoulder_pitch: 0.941, r_shoulder_roll: -0.4546, r_elbow: 1.9585, l_hip_yaw: 0.1378,
    l_hip_roll: 0.0797, l_hip_pitch: 0.728, l_knee: 1.0941, l_ankle_pitch: 0.7038, l_ankle_roll: 0.0105, r_hip_yaw: 0.1706, r_hip_roll: 0.1715, r_hip_pitch: 0.9549, r_knee: 0.3363, r_ankle_pitch: -0.2767,
    r_ankle_roll: -0.087}
- beat: 14.25
  pose: {head_pan: -0.077, head_tilt: -0.0273, l_shoulder_pitch: 0.6177, l_shoulder_roll: 0.0881, l_elbow: 1.2112, r_shoulder_pitch: 0.9545, r_shoulder_roll: -0.4603, r_elbow: 1.9572, l_hip_yaw: 0.1305,
    l_hip_roll: 0.0763, l_hip_pitch: 0.7161, l_knee: 1.0829, l_ankle_pitch: 0.6993, l_ankle_roll: 0.0121, r_hip_yaw: 0.1629, r_hip_roll: 0.1686, r_hip_pitch: 0.948, r_knee: 0.3401, r_ankle_pitch: -0.2714,
    r_ankle_roll: -0.0857}
- beat: 14.375
  pose: {head_pan: -0.0821, head_tilt: -0.0348, l_shoulder_pitch: 0.6265, l_shoulder_roll: 0.0789, l_elbow: 1.2133, r_shoulder_pitch: 0.9682, r_shoulder_roll: -0.4655, r_elbow: 1.9566, l_hip_yaw: 0.1248,
    l_hip_roll: 0.0709, l_hip_pitch: 0.7085, l_knee: 1.0739, l_ankle_pitch: 0.6949, l_ankle_roll: 0.0144, r_hip_yaw: 0.157, r_hip_roll: 0.1637, r_hip_pitch: 0.9445, r_knee: 0.3427, r_ankle_pitch: -0.2685,
    r_ankle_roll: -0.0838}
- beat: 14.5
  pose: {head_pan: -0.0866, head_tilt: -0.0405, l_shoulder_pitch: 0.6381, l_shoulder_roll: 0.0806, l_elbow: 1.2214, r_shoulder_pitch: 0.9841, r_shoulder_roll: -0.4638, r_elbow: 1.9552, l_hip_yaw: 0.1243,
    l_hip_roll: 0.0628, l_hip_pitch: 0.7075, l_knee: 1.0693, l_ankle_pitch: 0.6919, l_ankle_roll: 0.0174, r_hip_yaw: 0.1566, r_hip_roll: 0.1559, r_hip_pitch: 0.9464, r_knee: 0.3431, r_ankle_pitch: -0.2695,
    r_ankle_roll: -0.0811}
- beat: 14.625
  pose: {head_pan: -0.0902, head_tilt: -0.045, l_shoulder_pitch: 0.6467, l_shoulder_roll: 0.091, l_elbow: 1.2334, r_shoulder_pitch: 0.9998, r_shoulder_roll: -0.455, r_elbow: 1.9539, l_hip_yaw: 0.1293, l_hip_roll: 0.053,
    l_hip_pitch: 0.7113, l_knee: 1.0689, l_ankle_pitch: 0.691, l_ankle_roll: 0.0208, r_hip_yaw: 0.1619, r_hip_roll: 0.1462, r_hip_pitch: 0.9522, r_knee: 0.3418, r_ankle_pitch: -0.2737, r_ankle_roll: -0.0778}
- beat: 14.75
  pose: {head_pan: -0.0937, head_tilt: -0.049, l_shoulder_pitch: 0.6505, l_shoulder_roll: 0.1064, l_elbow: 1.2453, r_shoulder_pitch: 1.0113, r_shoulder_roll: -0.4417, r_elbow: 1.9536, l_hip_yaw: 0.1388,
    l_hip_roll: 0.0429, l_hip_pitch: 0.7196, l_knee: 1.0729, l_ankle_pitch: 0.6922, l_ankle_roll: 0.0242, r_hip_yaw: 0.1719, r_hip_roll: 0.1358, r_hip_pitch: 0.9612, r_knee: 0.3388, r_ankle_pitch: -0.2804,
    r_ankle_roll: -0.0743}
- beat: 14.875
  pose: {head_pan: -0.0977, head_tilt: -0.0536, l_shoulder_pitch: 0.6515, l_shoulder_roll: 0.1211, l_elbow: 1.2552, r_shoulder_pitch: 1.0202, r_shoulder_roll: -0.4275, r_elbow: 1.9529, l_hip_yaw: 0.1499,
    l_hip_roll: 0.0332, l_hip_pitch: 0.7308, l_knee: 1.0795, l_ankle_pitch: 0.6945, l_ankle_roll: 0.0275, r_hip_yaw: 0.1835, r_hip_roll: 0.1257, r_hip_pitch: 0.9718, r_knee: 0.335, r_ankle_pitch: -0.2883,
    r_ankle_roll: -0.0708}
- beat: 15
  pose: {head_pan: -0.1021, head_tilt: -0.0594, l_shoulder_pitch: 0.6502, l_shoulder_roll: 0.1326, l_elbow: 1.2646, r_shoulder_pitch: 1.0301, r_shoulder_roll: -0.4134, r_elbow: 1.9507, l_hip_yaw: 0.1612,
    l_hip_roll: 0.0245, l_hip_pitch: 0.7438, l_knee: 1.088, l_ankle_pitch: 0.6975, l_ankle_roll: 0.0305, r_hip_yaw: 0.1954, r_hip_roll: 0.1165, r_hip_pitch: 0.9832, r_knee: 0.3307, r_ankle_pitch: -0.2967,
    r_ankle_roll: -0.0676}
- beat: 15.125
  pose: {head_pan: -0.1067, head_tilt: -0.0652, l_shoulder_pitch: 0.6472, l_shoulder_roll: 0.1408, l_elbow: 1.2767, r_shoulder_pitch: 1.042, r_shoulder_roll: -0.3999, r_elbow: 1.9488, l_hip_yaw: 0.1717,
    l_hip_roll: 0.0168, l_hip_pitch: 0.7572, l_knee: 1.097, l_ankle_pitch: 0.7006, l_ankle_roll: 0.0332, r_hip_yaw: 0.2064, r_hip_roll: 0.1082, r_hip_pitch: 0.9943, r_knee: 0.3264, r_ankle_pitch: -0.3049,
    r_ankle_roll: -0.0646}
- beat: 15.25
  pose: {head_pan: -0.1107, head_tilt: -0.0699, l_shoulder_pitch: 0.6438, l_shoulder_roll: 0.1443, l_elbow: 1.2909, r_shoulder_pitch: 1.0555, r_shoulder_roll: -0.3886, r_elbow: 1.948, l_hip_yaw: 0.1796,
    l_hip_roll: 0.0095, l_hip_pitch: 0.7696, l_knee: 1.1045, l_ankle_pitch: 0.7027, l_ankle_roll: 0.0358, r_hip_yaw: 0.2148, r_hip_roll: 0.1005, r_hip_pitch: 1.0045, r_knee: 0.3225, r_ankle_pitch: -0.3122,
    r_ankle_roll: -0.0617}
- beat: 15.375
  pose: {head_pan: -0.113, head_tilt: -0.0743, l_shoulder_pitch: 0.6411, l_shoulder_roll: 0.1443, l_elbow: 1.3006, r_shoulder_pitch: 1.0691, r_shoulder_roll: -0.3799, r_elbow: 1.9456, l_hip_yaw: 0.1842,
    l_hip_roll: 0.002, l_hip_pitch: 0.7773, l_knee: 1.1076, l_ankle_pitch: 0.7031, l_ankle_roll: 0.0386, r_hip_yaw: 0.2198, r_hip_roll: 0.0927, r_hip_pitch: 1.0116, r_knee: 0.32, r_ankle_pitch: -0.3171,
    r_ankle_roll: -0.0589}
- beat: 15.5
  pose: {head_pan: -0.1131, head_tilt: -0.0801, l_shoulder_pitch: 0.636, l_shoulder_roll: 0.1424, l_elbow: 1.2994, r_shoulder_pitch: 1.0802, r_shoulder_roll: -0.3748, r_elbow: 1.9397, l_hip_yaw: 0.1857,
    l_hip_roll: -0.0055, l_hip_pitch: 0.7735, l_knee: 1.1026, l_ankle_pitch: 0.7014, l_ankle_roll: 0.0414, r_hip_yaw: 0.2212, r_hip_roll: 0.0852, r_hip_pitch: 1.0118, r_knee: 0.3206, r_ankle_pitch: -0.3174,
    r_ankle_roll: -0.056}
- beat: 15.625
  pose: {head_pan: -0.1127, head_tilt: -0.0876, l_shoulder_pitch: 0.6264, l_shoulder_roll: 0.1405, l_elbow: 1.2904, r_shoulder_pitch: 1.0853, r_shoulder_roll: -0.3734, r_elbow: 1.9337, l_hip_yaw: 0.1858,
    l_hip_roll: -0.0113, l_hip_pitch: 0.761, l_knee: 1.0926, l_ankle_pitch: 0.6991, l_ankle_roll: 0.0435, r_hip_yaw: 0.2208, r_hip_roll: 0.0795, r_hip_pitch: 1.0063, r_knee: 0.3236, r_ankle_pitch: -0.3139,
    r_ankle_roll: -0.0538}
- beat: 15.75
  pose: {head_pan: -0.1128, head_tilt: -0.0946, l_shoulder_pitch: 0.615, l_shoulder_roll: 0.1407, l_elbow: 1.2777, r_shoulder_pitch: 1.0825, r_shoulder_roll: -0.3744, r_elbow: 1.9301, l_hip_yaw: 0.1847,
    l_hip_roll: -0.0135, l_hip_pitch: 0.749, l_knee: 1.0839, l_ankle_pitch: 0.6974, l_ankle_roll: 0.0443, r_hip_yaw: 0.2193, r_hip_roll: 0.0774, r_hip_pitch: 1.0, r_knee: 0.3268, r_ankle_pitch: -0.3096,
    r_ankle_roll: -0.053}
- beat: 15.875
  pose: {head_pan: -0.1118, head_tilt: -0.098, l_shoulder_pitch: 0.6056, l_shoulder_roll: 0.1434, l_elbow: 1.2646, r_shoulder_pitch: 1.0777, r_shoulder_roll: -0.3738, r_elbow: 1.9274, l_hip_yaw: 0.1824,
    l_hip_roll: -0.0148, l_hip_pitch: 0.7426, l_knee: 1.0781, l_ankle_pitch: 0.6955, l_ankle_roll: 0.0446, r_hip_yaw: 0.2168, r_hip_roll: 0.0764, r_hip_pitch: 0.9967, r_knee: 0.3287, r_ankle_pitch: -0.3069,
    r_ankle_roll: -0.0527}
- beat: 16
  pose: {head_pan: -0.109, head_tilt: -0.0973, l_shoulder_pitch: 0.5991, l_shoulder_roll: 0.147, l_elbow: 1.2545, r_shoulder_pitch: 1.0766, r_shoulder_roll: -0.3704, r_elbow: 1.925, l_hip_yaw: 0.1794, l_hip_roll: -0.0177,
    l_hip_pitch: 0.7411, l_knee: 1.0739, l_ankle_pitch: 0.6929, l_ankle_roll: 0.0456, r_hip_yaw: 0.2138, r_hip_roll: 0.0736, r_hip_pitch: 0.9967, r_knee: 0.3294, r_ankle_pitch: -0.3062, r_ankle_roll: -0.052}
