# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_033_036
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 33-36, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0388, head_tilt: -0.0826, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.1087, l_elbow: 1.8251, r_shoulder_pitch: -0.3428, r_shoulder_roll: -0.0819, r_elbow: 1.6599, l_hip_yaw: -0.0849,
    l_hip_roll: 0.0849, l_hip_pitch: 0.3683, l_knee: 0.7867, l_ankle_pitch: 0.4532, l_ankle_roll: 0.0037, r_hip_yaw: -0.0816, r_hip_roll: 0.1776, r_hip_pitch: 0.344, r_knee: 0.6078, r_ankle_pitch: 0.299,
    r_ankle_roll: -0.0891}
- beat: 0.125
  pose: {head_pan: -0.042, head_tilt: -0.0572, l_shoulder_pitch: -0.0662, l_shoulder_roll: 0.2056, l_elbow: 1.8081, r_shoulder_pitch: -0.3339, r_shoulder_roll: -0.1598, r_elbow: 1.7097, l_hip_yaw: -0.0807,
    l_hip_roll: 0.063, l_hip_pitch: 0.4109, l_knee: 0.7544, l_ankle_pitch: 0.4186, l_ankle_roll: 0.0108, r_hip_yaw: -0.0736, r_hip_roll: 0.1558, r_hip_pitch: 0.4019, r_knee: 0.6044, r_ankle_pitch: 0.2781,
    r_ankle_roll: -0.0825}
- beat: 0.25
  pose: {head_pan: -0.0543, head_tilt: -0.023, l_shoulder_pitch: -0.117, l_shoulder_roll: 0.3216, l_elbow: 1.7299, r_shoulder_pitch: -0.2973, r_shoulder_roll: -0.279, r_elbow: 1.7404, l_hip_yaw: -0.0739,
    l_hip_roll: 0.0171, l_hip_pitch: 0.4646, l_knee: 0.6963, l_ankle_pitch: 0.3641, l_ankle_roll: 0.026, r_hip_yaw: -0.0614, r_hip_roll: 0.1101, r_hip_pitch: 0.4904, r_knee: 0.609, r_ankle_pitch: 0.2514,
    r_ankle_roll: -0.0681}
- beat: 0.375
  pose: {head_pan: -0.075, head_tilt: 0.0081, l_shoulder_pitch: -0.1377, l_shoulder_roll: 0.4001, l_elbow: 1.6059, r_shoulder_pitch: -0.2084, r_shoulder_roll: -0.4054, r_elbow: 1.7289, l_hip_yaw: -0.067,
    l_hip_roll: -0.0451, l_hip_pitch: 0.5205, l_knee: 0.626, l_ankle_pitch: 0.3008, l_ankle_roll: 0.047, r_hip_yaw: -0.0486, r_hip_roll: 0.0474, r_hip_pitch: 0.5952, r_knee: 0.6251, r_ankle_pitch: 0.2249,
    r_ankle_roll: -0.0476}
- beat: 0.5
  pose: {head_pan: -0.0858, head_tilt: 0.024, l_shoulder_pitch: -0.1158, l_shoulder_roll: 0.3869, l_elbow: 1.4755, r_shoulder_pitch: -0.0787, r_shoulder_roll: -0.4696, r_elbow: 1.6549, l_hip_yaw: -0.0634,
    l_hip_roll: -0.0991, l_hip_pitch: 0.5605, l_knee: 0.5731, l_ankle_pitch: 0.2535, l_ankle_roll: 0.0655, r_hip_yaw: -0.0409, r_hip_roll: -0.0075, r_hip_pitch: 0.6782, r_knee: 0.6471, r_ankle_pitch: 0.2085,
    r_ankle_roll: -0.0288}
- beat: 0.625
  pose: {head_pan: -0.0662, head_tilt: 0.0334, l_shoulder_pitch: -0.0715, l_shoulder_roll: 0.3159, l_elbow: 1.3889, r_shoulder_pitch: 0.0372, r_shoulder_roll: -0.4309, r_elbow: 1.542, l_hip_yaw: -0.0655,
    l_hip_roll: -0.1228, l_hip_pitch: 0.582, l_knee: 0.5505, l_ankle_pitch: 0.2306, l_ankle_roll: 0.0737, r_hip_yaw: -0.0412, r_hip_roll: -0.0319, r_hip_pitch: 0.7185, r_knee: 0.6589, r_ankle_pitch: 0.2006,
    r_ankle_roll: -0.0204}
- beat: 0.75
  pose: {head_pan: -0.0252, head_tilt: 0.0435, l_shoulder_pitch: 0.0102, l_shoulder_roll: 0.2514, l_elbow: 1.3776, r_shoulder_pitch: 0.0951, r_shoulder_roll: -0.3399, r_elbow: 1.4306, l_hip_yaw: -0.0715,
    l_hip_roll: -0.1168, l_hip_pitch: 0.6031, l_knee: 0.5492, l_ankle_pitch: 0.2206, l_ankle_roll: 0.0715, r_hip_yaw: -0.046, r_hip_roll: -0.0262, r_hip_pitch: 0.7339, r_knee: 0.6505, r_ankle_pitch: 0.1892,
    r_ankle_roll: -0.0226}
- beat: 0.875
  pose: {head_pan: 0.0105, head_tilt: 0.0499, l_shoulder_pitch: 0.1351, l_shoulder_roll: 0.2185, l_elbow: 1.4281, r_shoulder_pitch: 0.0957, r_shoulder_roll: -0.2852, r_elbow: 1.343, l_hip_yaw: -0.0721,
    l_hip_roll: -0.0944, l_hip_pitch: 0.6375, l_knee: 0.5595, l_ankle_pitch: 0.2139, l_ankle_roll: 0.0642, r_hip_yaw: -0.0449, r_hip_roll: -0.0039, r_hip_pitch: 0.747, r_knee: 0.6217, r_ankle_pitch: 0.1654,
    r_ankle_roll: -0.0303}
- beat: 1
  pose: {head_pan: 0.0203, head_tilt: 0.044, l_shoulder_pitch: 0.2748, l_shoulder_roll: 0.1851, l_elbow: 1.4827, r_shoulder_pitch: 0.0935, r_shoulder_roll: -0.3056, r_elbow: 1.2837, l_hip_yaw: -0.0557,
    l_hip_roll: -0.0772, l_hip_pitch: 0.6748, l_knee: 0.5744, l_ankle_pitch: 0.2111, l_ankle_roll: 0.0601, r_hip_yaw: -0.0267, r_hip_roll: 0.0131, r_hip_pitch: 0.7632, r_knee: 0.5863, r_ankle_pitch: 0.1338,
    r_ankle_roll: -0.0348}
- beat: 1.125
  pose: {head_pan: 0.0074, head_tilt: 0.0326, l_shoulder_pitch: 0.3823, l_shoulder_roll: 0.1432, l_elbow: 1.4871, r_shoulder_pitch: 0.124, r_shoulder_roll: -0.3427, r_elbow: 1.2774, l_hip_yaw: -0.0188,
    l_hip_roll: -0.0862, l_hip_pitch: 0.6951, l_knee: 0.5836, l_ankle_pitch: 0.2135, l_ankle_roll: 0.0649, r_hip_yaw: 0.0114, r_hip_roll: 0.0036, r_hip_pitch: 0.7808, r_knee: 0.5639, r_ankle_pitch: 0.1069,
    r_ankle_roll: -0.0299}
- beat: 1.25
  pose: {head_pan: -0.0167, head_tilt: 0.0247, l_shoulder_pitch: 0.4125, l_shoulder_roll: 0.1368, l_elbow: 1.4237, r_shoulder_pitch: 0.1859, r_shoulder_roll: -0.3595, r_elbow: 1.3437, l_hip_yaw: 0.0386,
    l_hip_roll: -0.126, l_hip_pitch: 0.6932, l_knee: 0.5817, l_ankle_pitch: 0.2201, l_ankle_roll: 0.0784, r_hip_yaw: 0.0689, r_hip_roll: -0.0382, r_hip_pitch: 0.8006, r_knee: 0.56, r_ankle_pitch: 0.0887,
    r_ankle_roll: -0.0144}
- beat: 1.375
  pose: {head_pan: -0.0403, head_tilt: 0.0209, l_shoulder_pitch: 0.3601, l_shoulder_roll: 0.1894, l_elbow: 1.304, r_shoulder_pitch: 0.2641, r_shoulder_roll: -0.3592, r_elbow: 1.4496, l_hip_yaw: 0.1101,
    l_hip_roll: -0.1856, l_hip_pitch: 0.6716, l_knee: 0.5711, l_ankle_pitch: 0.2311, l_ankle_roll: 0.0962, r_hip_yaw: 0.139, r_hip_roll: -0.1021, r_hip_pitch: 0.819, r_knee: 0.5714, r_ankle_pitch: 0.0799,
    r_ankle_roll: 0.008}
- beat: 1.5
  pose: {head_pan: -0.0507, head_tilt: 0.0165, l_shoulder_pitch: 0.2726, l_shoulder_roll: 0.2561, l_elbow: 1.1615, r_shoulder_pitch: 0.3121, r_shoulder_roll: -0.3448, r_elbow: 1.5426, l_hip_yaw: 0.1745,
    l_hip_roll: -0.2381, l_hip_pitch: 0.6364, l_knee: 0.5594, l_ankle_pitch: 0.2453, l_ankle_roll: 0.1103, r_hip_yaw: 0.201, r_hip_roll: -0.16, r_hip_pitch: 0.8252, r_knee: 0.5905, r_ankle_pitch: 0.0825,
    r_ankle_roll: 0.0279}
- beat: 1.625
  pose: {head_pan: -0.0402, head_tilt: 0.0094, l_shoulder_pitch: 0.1957, l_shoulder_roll: 0.2692, l_elbow: 1.0409, r_shoulder_pitch: 0.2841, r_shoulder_roll: -0.3118, r_elbow: 1.5956, l_hip_yaw: 0.2004,
    l_hip_roll: -0.259, l_hip_pitch: 0.6077, l_knee: 0.5507, l_ankle_pitch: 0.2544, l_ankle_roll: 0.1148, r_hip_yaw: 0.2252, r_hip_roll: -0.1831, r_hip_pitch: 0.8192, r_knee: 0.6069, r_ankle_pitch: 0.0937,
    r_ankle_roll: 0.0351}
- beat: 1.75
  pose: {head_pan: -0.0131, head_tilt: -0.0017, l_shoulder_pitch: 0.1692, l_shoulder_roll: 0.2297, l_elbow: 0.9987, r_shoulder_pitch: 0.1978, r_shoulder_roll: -0.2797, r_elbow: 1.5801, l_hip_yaw: 0.172,
    l_hip_roll: -0.2448, l_hip_pitch: 0.6059, l_knee: 0.5445, l_ankle_pitch: 0.2488, l_ankle_roll: 0.1102, r_hip_yaw: 0.1975, r_hip_roll: -0.1665, r_hip_pitch: 0.8129, r_knee: 0.6127, r_ankle_pitch: 0.1049,
    r_ankle_roll: 0.0281}
- beat: 1.875
  pose: {head_pan: 0.0106, head_tilt: -0.0249, l_shoulder_pitch: 0.2279, l_shoulder_roll: 0.1831, l_elbow: 1.0662, r_shoulder_pitch: 0.1268, r_shoulder_roll: -0.2777, r_elbow: 1.4875, l_hip_yaw: 0.1093,
    l_hip_roll: -0.2025, l_hip_pitch: 0.637, l_knee: 0.548, l_ankle_pitch: 0.2321, l_ankle_roll: 0.0987, r_hip_yaw: 0.1372, r_hip_roll: -0.1193, r_hip_pitch: 0.8119, r_knee: 0.6003, r_ankle_pitch: 0.1052,
    r_ankle_roll: 0.0111}
- beat: 2
  pose: {head_pan: 0.0115, head_tilt: -0.0647, l_shoulder_pitch: 0.345, l_shoulder_roll: 0.1464, l_elbow: 1.2013, r_shoulder_pitch: 0.1212, r_shoulder_roll: -0.2939, r_elbow: 1.357, l_hip_yaw: 0.0522, l_hip_roll: -0.1381,
    l_hip_pitch: 0.6875, l_knee: 0.5737, l_ankle_pitch: 0.2211, l_ankle_roll: 0.0802, r_hip_yaw: 0.0826, r_hip_roll: -0.051, r_hip_pitch: 0.8075, r_knee: 0.566, r_ankle_pitch: 0.0908, r_ankle_roll: -0.012}
- beat: 2.125
  pose: {head_pan: 0.0012, head_tilt: -0.0978, l_shoulder_pitch: 0.4442, l_shoulder_roll: 0.1076, l_elbow: 1.3489, r_shoulder_pitch: 0.129, r_shoulder_roll: -0.309, r_elbow: 1.2575, l_hip_yaw: 0.0144, l_hip_roll: -0.0707,
    l_hip_pitch: 0.7419, l_knee: 0.6097, l_ankle_pitch: 0.2177, l_ankle_roll: 0.0599, r_hip_yaw: 0.0469, r_hip_roll: 0.0182, r_hip_pitch: 0.8033, r_knee: 0.524, r_ankle_pitch: 0.0699, r_ankle_roll: -0.0347}
- beat: 2.25
  pose: {head_pan: -0.0034, head_tilt: -0.1089, l_shoulder_pitch: 0.4758, l_shoulder_roll: 0.1013, l_elbow: 1.4846, r_shoulder_pitch: 0.1045, r_shoulder_roll: -0.347, r_elbow: 1.2483, l_hip_yaw: -0.0059,
    l_hip_roll: -0.0166, l_hip_pitch: 0.7917, l_knee: 0.6427, l_ankle_pitch: 0.2182, l_ankle_roll: 0.043, r_hip_yaw: 0.0285, r_hip_roll: 0.0724, r_hip_pitch: 0.8057, r_knee: 0.4878, r_ankle_pitch: 0.0504,
    r_ankle_roll: -0.0524}
- beat: 2.375
  pose: {head_pan: 0.0005, head_tilt: -0.1004, l_shoulder_pitch: 0.4374, l_shoulder_roll: 0.1652, l_elbow: 1.5663, r_shoulder_pitch: 0.0512, r_shoulder_roll: -0.424, r_elbow: 1.3396, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0187, l_hip_pitch: 0.8291, l_knee: 0.6633, l_ankle_pitch: 0.218, l_ankle_roll: 0.0311, r_hip_yaw: 0.0192, r_hip_roll: 0.1069, r_hip_pitch: 0.8134, r_knee: 0.4645, r_ankle_pitch: 0.0372,
    r_ankle_roll: -0.0641}
- beat: 2.5
  pose: {head_pan: 0.0017, head_tilt: -0.0786, l_shoulder_pitch: 0.3589, l_shoulder_roll: 0.2732, l_elbow: 1.538, r_shoulder_pitch: 0.0, r_shoulder_roll: -0.5023, r_elbow: 1.4781, l_hip_yaw: -0.0271, l_hip_roll: 0.0305,
    l_hip_pitch: 0.8433, l_knee: 0.6624, l_ankle_pitch: 0.2129, l_ankle_roll: 0.026, r_hip_yaw: 0.0096, r_hip_roll: 0.1182, r_hip_pitch: 0.8208, r_knee: 0.4595, r_ankle_pitch: 0.0352, r_ankle_roll: -0.069}
- beat: 2.625
  pose: {head_pan: -0.0054, head_tilt: -0.0522, l_shoulder_pitch: 0.2524, l_shoulder_roll: 0.3559, l_elbow: 1.4348, r_shoulder_pitch: -0.0281, r_shoulder_roll: -0.5183, r_elbow: 1.6069, l_hip_yaw: -0.0331,
    l_hip_roll: 0.0205, l_hip_pitch: 0.8269, l_knee: 0.6473, l_ankle_pitch: 0.2102, l_ankle_roll: 0.0277, r_hip_yaw: 0.0032, r_hip_roll: 0.1083, r_hip_pitch: 0.8177, r_knee: 0.4716, r_ankle_pitch: 0.0461,
    r_ankle_roll: -0.0673}
- beat: 2.75
  pose: {head_pan: -0.016, head_tilt: -0.0264, l_shoulder_pitch: 0.1212, l_shoulder_roll: 0.3636, l_elbow: 1.3395, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.4488, r_elbow: 1.6754, l_hip_yaw: -0.0326,
    l_hip_roll: -0.0016, l_hip_pitch: 0.7844, l_knee: 0.6307, l_ankle_pitch: 0.2164, l_ankle_roll: 0.0336, r_hip_yaw: 0.002, r_hip_roll: 0.0872, r_hip_pitch: 0.7986, r_knee: 0.4958, r_ankle_pitch: 0.0688,
    r_ankle_roll: -0.0616}
- beat: 2.875
  pose: {head_pan: -0.0186, head_tilt: -0.0014, l_shoulder_pitch: -0.0083, l_shoulder_roll: 0.2955, l_elbow: 1.3284, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.3333, r_elbow: 1.6462, l_hip_yaw: -0.0421,
    l_hip_roll: -0.0189, l_hip_pitch: 0.7328, l_knee: 0.6173, l_ankle_pitch: 0.2258, l_ankle_roll: 0.0388, r_hip_yaw: -0.0102, r_hip_roll: 0.0707, r_hip_pitch: 0.7681, r_knee: 0.5262, r_ankle_pitch: 0.1003,
    r_ankle_roll: -0.0563}
- beat: 3
  pose: {head_pan: -0.0089, head_tilt: 0.0195, l_shoulder_pitch: -0.0712, l_shoulder_roll: 0.2222, l_elbow: 1.3982, r_shoulder_pitch: 0.0178, r_shoulder_roll: -0.258, r_elbow: 1.5504, l_hip_yaw: -0.0759,
    l_hip_roll: -0.0216, l_hip_pitch: 0.6873, l_knee: 0.6071, l_ankle_pitch: 0.2305, l_ankle_roll: 0.0397, r_hip_yaw: -0.047, r_hip_roll: 0.0682, r_hip_pitch: 0.7327, r_knee: 0.5575, r_ankle_pitch: 0.1363,
    r_ankle_roll: -0.0546}
- beat: 3.125
  pose: {head_pan: 0.001, head_tilt: 0.0185, l_shoulder_pitch: -0.0289, l_shoulder_roll: 0.1863, l_elbow: 1.4958, r_shoulder_pitch: 0.0237, r_shoulder_roll: -0.2526, r_elbow: 1.4767, l_hip_yaw: -0.1057,
    l_hip_roll: -0.0191, l_hip_pitch: 0.6376, l_knee: 0.6094, l_ankle_pitch: 0.243, l_ankle_roll: 0.0392, r_hip_yaw: -0.0806, r_hip_roll: 0.071, r_hip_pitch: 0.6856, r_knee: 0.5857, r_ankle_pitch: 0.1719,
    r_ankle_roll: -0.0545}
- beat: 3.25
  pose: {head_pan: -0.001, head_tilt: -0.0139, l_shoulder_pitch: 0.0775, l_shoulder_roll: 0.1746, l_elbow: 1.6159, r_shoulder_pitch: -0.0013, r_shoulder_roll: -0.2543, r_elbow: 1.4957, l_hip_yaw: -0.1027,
    l_hip_roll: -0.0156, l_hip_pitch: 0.5698, l_knee: 0.6344, l_ankle_pitch: 0.2792, l_ankle_roll: 0.0382, r_hip_yaw: -0.0828, r_hip_roll: 0.076, r_hip_pitch: 0.617, r_knee: 0.6081, r_ankle_pitch: 0.2064,
    r_ankle_roll: -0.0557}
- beat: 3.375
  pose: {head_pan: -0.0191, head_tilt: -0.0722, l_shoulder_pitch: 0.1561, l_shoulder_roll: 0.1663, l_elbow: 1.7576, r_shoulder_pitch: -0.053, r_shoulder_roll: -0.2169, r_elbow: 1.607, l_hip_yaw: -0.0693,
    l_hip_roll: -0.0114, l_hip_pitch: 0.4748, l_knee: 0.6748, l_ankle_pitch: 0.3392, l_ankle_roll: 0.0367, r_hip_yaw: -0.0563, r_hip_roll: 0.0824, r_hip_pitch: 0.5249, r_knee: 0.6328, r_ankle_pitch: 0.2476,
    r_ankle_roll: -0.0584}
- beat: 3.5
  pose: {head_pan: -0.0408, head_tilt: -0.1347, l_shoulder_pitch: 0.1429, l_shoulder_roll: 0.1527, l_elbow: 1.905, r_shoulder_pitch: -0.1054, r_shoulder_roll: -0.1804, r_elbow: 1.7509, l_hip_yaw: -0.0286,
    l_hip_roll: -0.015, l_hip_pitch: 0.3537, l_knee: 0.7062, l_ankle_pitch: 0.405, l_ankle_roll: 0.0379, r_hip_yaw: -0.0237, r_hip_roll: 0.0808, r_hip_pitch: 0.4215, r_knee: 0.6718, r_ankle_pitch: 0.3031,
    r_ankle_roll: -0.0584}
- beat: 3.625
  pose: {head_pan: -0.0583, head_tilt: -0.1745, l_shoulder_pitch: 0.0921, l_shoulder_roll: 0.1375, l_elbow: 2.0379, r_shoulder_pitch: -0.1364, r_shoulder_roll: -0.1591, r_elbow: 1.8856, l_hip_yaw: 0.0061,
    l_hip_roll: -0.0243, l_hip_pitch: 0.2352, l_knee: 0.7196, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0412, r_hip_yaw: 0.0036, r_hip_roll: 0.0726, r_hip_pitch: 0.3296, r_knee: 0.7144, r_ankle_pitch: 0.3587,
    r_ankle_roll: -0.056}
- beat: 3.75
  pose: {head_pan: -0.072, head_tilt: -0.1826, l_shoulder_pitch: 0.0774, l_shoulder_roll: 0.1241, l_elbow: 2.1273, r_shoulder_pitch: -0.1322, r_shoulder_roll: -0.1415, r_elbow: 1.9767, l_hip_yaw: 0.033,
    l_hip_roll: -0.0315, l_hip_pitch: 0.1567, l_knee: 0.7195, l_ankle_pitch: 0.4879, l_ankle_roll: 0.0436, r_hip_yaw: 0.0257, r_hip_roll: 0.0656, r_hip_pitch: 0.274, r_knee: 0.7416, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0539}
- beat: 3.875
  pose: {head_pan: -0.0792, head_tilt: -0.1723, l_shoulder_pitch: 0.1046, l_shoulder_roll: 0.1208, l_elbow: 2.1564, r_shoulder_pitch: -0.1092, r_shoulder_roll: -0.1308, r_elbow: 2.0037, l_hip_yaw: 0.0522,
    l_hip_roll: -0.0342, l_hip_pitch: 0.1355, l_knee: 0.7139, l_ankle_pitch: 0.4931, l_ankle_roll: 0.0444, r_hip_yaw: 0.0439, r_hip_roll: 0.0627, r_hip_pitch: 0.2652, r_knee: 0.7477, r_ankle_pitch: 0.3969,
    r_ankle_roll: -0.0529}
- beat: 4
  pose: {head_pan: -0.0797, head_tilt: -0.1638, l_shoulder_pitch: 0.1267, l_shoulder_roll: 0.1297, l_elbow: 2.1545, r_shoulder_pitch: -0.1026, r_shoulder_roll: -0.1325, r_elbow: 1.9962, l_hip_yaw: 0.0636,
    l_hip_roll: -0.035, l_hip_pitch: 0.1488, l_knee: 0.7089, l_ankle_pitch: 0.4864, l_ankle_roll: 0.0444, r_hip_yaw: 0.0564, r_hip_roll: 0.0617, r_hip_pitch: 0.2825, r_knee: 0.7424, r_ankle_pitch: 0.386,
    r_ankle_roll: -0.0526}
- beat: 4.125
  pose: {head_pan: -0.0784, head_tilt: -0.1617, l_shoulder_pitch: 0.1345, l_shoulder_roll: 0.1425, l_elbow: 2.1505, r_shoulder_pitch: -0.1078, r_shoulder_roll: -0.1358, r_elbow: 1.9846, l_hip_yaw: 0.0692,
    l_hip_roll: -0.0334, l_hip_pitch: 0.1737, l_knee: 0.7064, l_ankle_pitch: 0.477, l_ankle_roll: 0.0437, r_hip_yaw: 0.0639, r_hip_roll: 0.0631, r_hip_pitch: 0.3057, r_knee: 0.732, r_ankle_pitch: 0.3705,
    r_ankle_roll: -0.053}
- beat: 4.25
  pose: {head_pan: -0.0748, head_tilt: -0.1603, l_shoulder_pitch: 0.1364, l_shoulder_roll: 0.1671, l_elbow: 2.148, r_shoulder_pitch: -0.1094, r_shoulder_roll: -0.141, r_elbow: 1.9889, l_hip_yaw: 0.0704,
    l_hip_roll: -0.0291, l_hip_pitch: 0.2058, l_knee: 0.706, l_ankle_pitch: 0.4664, l_ankle_roll: 0.0419, r_hip_yaw: 0.0671, r_hip_roll: 0.0672, r_hip_pitch: 0.3312, r_knee: 0.7169, r_ankle_pitch: 0.3519,
    r_ankle_roll: -0.0545}
- beat: 4.375
  pose: {head_pan: -0.0625, head_tilt: -0.1531, l_shoulder_pitch: 0.1266, l_shoulder_roll: 0.2203, l_elbow: 2.1331, r_shoulder_pitch: -0.0896, r_shoulder_roll: -0.1641, r_elbow: 2.0403, l_hip_yaw: 0.068,
    l_hip_roll: -0.0204, l_hip_pitch: 0.24, l_knee: 0.7094, l_ankle_pitch: 0.4571, l_ankle_roll: 0.0385, r_hip_yaw: 0.0669, r_hip_roll: 0.0757, r_hip_pitch: 0.3539, r_knee: 0.6985, r_ankle_pitch: 0.3323,
    r_ankle_roll: -0.0576}
- beat: 4.5
  pose: {head_pan: -0.0353, head_tilt: -0.1404, l_shoulder_pitch: 0.0894, l_shoulder_roll: 0.2982, l_elbow: 2.0874, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.2315, r_elbow: 2.1365, l_hip_yaw: 0.0632,
    l_hip_roll: -0.0087, l_hip_pitch: 0.2653, l_knee: 0.7164, l_ankle_pitch: 0.4528, l_ankle_roll: 0.0342, r_hip_yaw: 0.0633, r_hip_roll: 0.0873, r_hip_pitch: 0.3659, r_knee: 0.6822, r_ankle_pitch: 0.3179,
    r_ankle_roll: -0.0618}
- beat: 4.625
  pose: {head_pan: 0.0005, head_tilt: -0.1254, l_shoulder_pitch: 0.0351, l_shoulder_roll: 0.3682, l_elbow: 2.0574, r_shoulder_pitch: 0.0898, r_shoulder_roll: -0.347, r_elbow: 2.2057, l_hip_yaw: 0.0545,
    l_hip_roll: -0.0002, l_hip_pitch: 0.2858, l_knee: 0.722, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0316, r_hip_yaw: 0.0556, r_hip_roll: 0.0957, r_hip_pitch: 0.3744, r_knee: 0.6698, r_ankle_pitch: 0.3076,
    r_ankle_roll: -0.0644}
- beat: 4.75
  pose: {head_pan: 0.026, head_tilt: -0.1145, l_shoulder_pitch: 0.0055, l_shoulder_roll: 0.3964, l_elbow: 2.1045, r_shoulder_pitch: 0.2318, r_shoulder_roll: -0.4899, r_elbow: 2.1802, l_hip_yaw: 0.0393,
    l_hip_roll: 0.0031, l_hip_pitch: 0.3124, l_knee: 0.7239, l_ankle_pitch: 0.4382, l_ankle_roll: 0.0318, r_hip_yaw: 0.0419, r_hip_roll: 0.099, r_hip_pitch: 0.3888, r_knee: 0.6584, r_ankle_pitch: 0.2964,
    r_ankle_roll: -0.0642}
- beat: 4.875
  pose: {head_pan: 0.0199, head_tilt: -0.1198, l_shoulder_pitch: 0.0532, l_shoulder_roll: 0.388, l_elbow: 2.2116, r_shoulder_pitch: 0.3818, r_shoulder_roll: -0.6402, r_elbow: 2.0656, l_hip_yaw: 0.0156,
    l_hip_roll: 0.0061, l_hip_pitch: 0.345, l_knee: 0.7256, l_ankle_pitch: 0.4239, l_ankle_roll: 0.0329, r_hip_yaw: 0.0198, r_hip_roll: 0.102, r_hip_pitch: 0.4057, r_knee: 0.646, r_ankle_pitch: 0.2838,
    r_ankle_roll: -0.0631}
- beat: 5
  pose: {head_pan: -0.0154, head_tilt: -0.1463, l_shoulder_pitch: 0.1718, l_shoulder_roll: 0.3985, l_elbow: 2.3003, r_shoulder_pitch: 0.5298, r_shoulder_roll: -0.7902, r_elbow: 1.9311, l_hip_yaw: -0.0096,
    l_hip_roll: 0.0158, l_hip_pitch: 0.373, l_knee: 0.7331, l_ankle_pitch: 0.4145, l_ankle_roll: 0.0315, r_hip_yaw: -0.0044, r_hip_roll: 0.1114, r_hip_pitch: 0.4142, r_knee: 0.6329, r_ankle_pitch: 0.2735,
    r_ankle_roll: -0.0643}
- beat: 5.125
  pose: {head_pan: -0.0581, head_tilt: -0.1836, l_shoulder_pitch: 0.3172, l_shoulder_roll: 0.4607, l_elbow: 2.3424, r_shoulder_pitch: 0.6546, r_shoulder_roll: -0.9294, r_elbow: 1.8429, l_hip_yaw: -0.0241,
    l_hip_roll: 0.0288, l_hip_pitch: 0.3933, l_knee: 0.7432, l_ankle_pitch: 0.4111, l_ankle_roll: 0.028, r_hip_yaw: -0.0182, r_hip_roll: 0.1241, r_hip_pitch: 0.4178, r_knee: 0.6207, r_ankle_pitch: 0.2646,
    r_ankle_roll: -0.0675}
- beat: 5.25
  pose: {head_pan: -0.0898, head_tilt: -0.22, l_shoulder_pitch: 0.4679, l_shoulder_roll: 0.5727, l_elbow: 2.3341, r_shoulder_pitch: 0.7064, r_shoulder_roll: -1.0246, r_elbow: 1.856, l_hip_yaw: -0.026, l_hip_roll: 0.0333,
    l_hip_pitch: 0.4098, l_knee: 0.7446, l_ankle_pitch: 0.4055, l_ankle_roll: 0.026, r_hip_yaw: -0.0193, r_hip_roll: 0.1284, r_hip_pitch: 0.4291, r_knee: 0.6136, r_ankle_pitch: 0.2557, r_ankle_roll: -0.0694}
- beat: 5.375
  pose: {head_pan: -0.0974, head_tilt: -0.2467, l_shoulder_pitch: 0.6189, l_shoulder_roll: 0.7056, l_elbow: 2.2569, r_shoulder_pitch: 0.649, r_shoulder_roll: -1.032, r_elbow: 1.9644, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0222, l_hip_pitch: 0.4239, l_knee: 0.7306, l_ankle_pitch: 0.391, l_ankle_roll: 0.0278, r_hip_yaw: -0.0181, r_hip_roll: 0.1173, r_hip_pitch: 0.4511, r_knee: 0.6154, r_ankle_pitch: 0.2491,
    r_ankle_roll: -0.0677}
- beat: 5.5
  pose: {head_pan: -0.0778, head_tilt: -0.2647, l_shoulder_pitch: 0.7699, l_shoulder_roll: 0.8184, l_elbow: 2.1281, r_shoulder_pitch: 0.5595, r_shoulder_roll: -0.9933, r_elbow: 2.0884, l_hip_yaw: -0.031,
    l_hip_roll: 0.0027, l_hip_pitch: 0.4313, l_knee: 0.709, l_ankle_pitch: 0.3733, l_ankle_roll: 0.0322, r_hip_yaw: -0.0218, r_hip_roll: 0.0979, r_hip_pitch: 0.4727, r_knee: 0.6247, r_ankle_pitch: 0.2481,
    r_ankle_roll: -0.0636}
- beat: 5.625
  pose: {head_pan: -0.0442, head_tilt: -0.2767, l_shoulder_pitch: 0.9189, l_shoulder_roll: 0.9071, l_elbow: 1.992, r_shoulder_pitch: 0.5412, r_shoulder_roll: -0.99, r_elbow: 2.1603, l_hip_yaw: -0.033, l_hip_roll: -0.0138,
    l_hip_pitch: 0.4386, l_knee: 0.6909, l_ankle_pitch: 0.3585, l_ankle_roll: 0.036, r_hip_yaw: -0.0229, r_hip_roll: 0.0815, r_hip_pitch: 0.4923, r_knee: 0.6319, r_ankle_pitch: 0.2461, r_ankle_roll: -0.0598}
- beat: 5.75
  pose: {head_pan: -0.0155, head_tilt: -0.281, l_shoulder_pitch: 1.0518, l_shoulder_roll: 0.9869, l_elbow: 1.8986, r_shoulder_pitch: 0.6235, r_shoulder_roll: -1.0468, r_elbow: 2.1454, l_hip_yaw: -0.0288,
    l_hip_roll: -0.019, l_hip_pitch: 0.4567, l_knee: 0.6826, l_ankle_pitch: 0.3475, l_ankle_roll: 0.0371, r_hip_yaw: -0.0171, r_hip_roll: 0.0762, r_hip_pitch: 0.514, r_knee: 0.6276, r_ankle_pitch: 0.2355,
    r_ankle_roll: -0.0588}
- beat: 5.875
  pose: {head_pan: -0.0045, head_tilt: -0.2785, l_shoulder_pitch: 1.1167, l_shoulder_roll: 1.0282, l_elbow: 1.9094, r_shoulder_pitch: 0.7622, r_shoulder_roll: -1.1152, r_elbow: 2.0503, l_hip_yaw: -0.0238,
    l_hip_roll: -0.0121, l_hip_pitch: 0.4859, l_knee: 0.6848, l_ankle_pitch: 0.3396, l_ankle_roll: 0.0353, r_hip_yaw: -0.0103, r_hip_roll: 0.0828, r_hip_pitch: 0.5357, r_knee: 0.6121, r_ankle_pitch: 0.2175,
    r_ankle_roll: -0.0605}
- beat: 6
  pose: {head_pan: -0.0144, head_tilt: -0.2768, l_shoulder_pitch: 1.0694, l_shoulder_roll: 1.002, l_elbow: 2.014, r_shoulder_pitch: 0.912, r_shoulder_roll: -1.1198, r_elbow: 1.9144, l_hip_yaw: -0.0236,
    l_hip_roll: 0.0044, l_hip_pitch: 0.5223, l_knee: 0.6952, l_ankle_pitch: 0.3333, l_ankle_roll: 0.031, r_hip_yaw: -0.0083, r_hip_roll: 0.0987, r_hip_pitch: 0.5551, r_knee: 0.5903, r_ankle_pitch: 0.1965,
    r_ankle_roll: -0.0645}
- beat: 6.125
  pose: {head_pan: -0.0412, head_tilt: -0.2815, l_shoulder_pitch: 0.9542, l_shoulder_roll: 0.9549, l_elbow: 2.1462, r_shoulder_pitch: 1.0613, r_shoulder_roll: -1.0906, r_elbow: 1.7678, l_hip_yaw: -0.026,
    l_hip_roll: 0.0328, l_hip_pitch: 0.5698, l_knee: 0.7153, l_ankle_pitch: 0.329, l_ankle_roll: 0.0226, r_hip_yaw: -0.0086, r_hip_roll: 0.126, r_hip_pitch: 0.575, r_knee: 0.5613, r_ankle_pitch: 0.1713,
    r_ankle_roll: -0.0722}
- beat: 6.25
  pose: {head_pan: -0.0718, head_tilt: -0.2918, l_shoulder_pitch: 0.8531, l_shoulder_roll: 0.9512, l_elbow: 2.2461, r_shoulder_pitch: 1.197, r_shoulder_roll: -1.1154, r_elbow: 1.6345, l_hip_yaw: -0.0266,
    l_hip_roll: 0.0711, l_hip_pitch: 0.627, l_knee: 0.744, l_ankle_pitch: 0.328, l_ankle_roll: 0.0103, r_hip_yaw: -0.0067, r_hip_roll: 0.1626, r_hip_pitch: 0.5971, r_knee: 0.5268, r_ankle_pitch: 0.1431,
    r_ankle_roll: -0.0833}
- beat: 6.375
  pose: {head_pan: -0.0888, head_tilt: -0.2969, l_shoulder_pitch: 0.8512, l_shoulder_roll: 1.0024, l_elbow: 2.2566, r_shoulder_pitch: 1.2708, r_shoulder_roll: -1.2053, r_elbow: 1.569, l_hip_yaw: -0.0279,
    l_hip_roll: 0.1104, l_hip_pitch: 0.6842, l_knee: 0.7719, l_ankle_pitch: 0.3269, l_ankle_roll: -0.0034, r_hip_yaw: -0.0056, r_hip_roll: 0.1999, r_hip_pitch: 0.6203, r_knee: 0.4956, r_ankle_pitch: 0.1181,
    r_ankle_roll: -0.0955}
- beat: 6.5
  pose: {head_pan: -0.0794, head_tilt: -0.288, l_shoulder_pitch: 0.95, l_shoulder_roll: 1.0404, l_elbow: 2.1753, r_shoulder_pitch: 1.2358, r_shoulder_roll: -1.2576, r_elbow: 1.6156, l_hip_yaw: -0.039, l_hip_roll: 0.141,
    l_hip_pitch: 0.732, l_knee: 0.786, l_ankle_pitch: 0.318, l_ankle_roll: -0.0156, r_hip_yaw: -0.0148, r_hip_roll: 0.2284, r_hip_pitch: 0.6435, r_knee: 0.4751, r_ankle_pitch: 0.1001, r_ankle_roll: -0.1062}
- beat: 6.625
  pose: {head_pan: -0.0386, head_tilt: -0.2723, l_shoulder_pitch: 1.0914, l_shoulder_roll: 1.0253, l_elbow: 2.0437, r_shoulder_pitch: 1.1196, r_shoulder_roll: -1.2188, r_elbow: 1.7383, l_hip_yaw: -0.0626,
    l_hip_roll: 0.1518, l_hip_pitch: 0.7644, l_knee: 0.7743, l_ankle_pitch: 0.2952, l_ankle_roll: -0.0216, r_hip_yaw: -0.0367, r_hip_roll: 0.2378, r_hip_pitch: 0.6688, r_knee: 0.4686, r_ankle_pitch: 0.0901,
    r_ankle_roll: -0.1112}
- beat: 6.75
  pose: {head_pan: 0.0194, head_tilt: -0.2609, l_shoulder_pitch: 1.2369, l_shoulder_roll: 0.9969, l_elbow: 1.8985, r_shoulder_pitch: 0.9736, r_shoulder_roll: -1.1411, r_elbow: 1.8837, l_hip_yaw: -0.0901,
    l_hip_roll: 0.1412, l_hip_pitch: 0.7826, l_knee: 0.7395, l_ankle_pitch: 0.2622, l_ankle_roll: -0.0201, r_hip_yaw: -0.0624, r_hip_roll: 0.2266, r_hip_pitch: 0.6978, r_knee: 0.4727, r_ankle_pitch: 0.0851,
    r_ankle_roll: -0.1097}
- beat: 6.875
  pose: {head_pan: 0.0606, head_tilt: -0.2533, l_shoulder_pitch: 1.3493, l_shoulder_roll: 1.0195, l_elbow: 1.7745, r_shoulder_pitch: 0.8265, r_shoulder_roll: -1.1352, r_elbow: 2.0122, l_hip_yaw: -0.1028,
    l_hip_roll: 0.1205, l_hip_pitch: 0.7956, l_knee: 0.7035, l_ankle_pitch: 0.2336, l_ankle_roll: -0.0143, r_hip_yaw: -0.0733, r_hip_roll: 0.206, r_hip_pitch: 0.7287, r_knee: 0.4773, r_ankle_pitch: 0.0791,
    r_ankle_roll: -0.1046}
- beat: 7
  pose: {head_pan: 0.0626, head_tilt: -0.2429, l_shoulder_pitch: 1.3686, l_shoulder_roll: 1.0417, l_elbow: 1.7264, r_shoulder_pitch: 0.7071, r_shoulder_roll: -1.2157, r_elbow: 2.07, l_hip_yaw: -0.0938,
    l_hip_roll: 0.0963, l_hip_pitch: 0.812, l_knee: 0.6805, l_ankle_pitch: 0.2156, l_ankle_roll: -0.0054, r_hip_yaw: -0.0621, r_hip_roll: 0.1824, r_hip_pitch: 0.7608, r_knee: 0.4757, r_ankle_pitch: 0.0663,
    r_ankle_roll: -0.0971}
- beat: 7.125
  pose: {head_pan: 0.0274, head_tilt: -0.2313, l_shoulder_pitch: 1.2846, l_shoulder_roll: 0.9879, l_elbow: 1.7726, r_shoulder_pitch: 0.6691, r_shoulder_roll: -1.2971, r_elbow: 2.0236, l_hip_yaw: -0.0678,
    l_hip_roll: 0.0725, l_hip_pitch: 0.839, l_knee: 0.6732, l_ankle_pitch: 0.2052, l_ankle_roll: 0.0052, r_hip_yaw: -0.0336, r_hip_roll: 0.1593, r_hip_pitch: 0.7962, r_knee: 0.4648, r_ankle_pitch: 0.0435,
    r_ankle_roll: -0.088}
- beat: 7.25
  pose: {head_pan: -0.0274, head_tilt: -0.2214, l_shoulder_pitch: 1.1461, l_shoulder_roll: 0.8639, l_elbow: 1.8543, r_shoulder_pitch: 0.7384, r_shoulder_roll: -1.3054, r_elbow: 1.9051, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0591, l_hip_pitch: 0.8814, l_knee: 0.6857, l_ankle_pitch: 0.2024, l_ankle_roll: 0.0131, r_hip_yaw: 0.0046, r_hip_roll: 0.1459, r_hip_pitch: 0.8328, r_knee: 0.4426, r_ankle_pitch: 0.0117,
    r_ankle_roll: -0.0812}
- beat: 7.375
  pose: {head_pan: -0.068, head_tilt: -0.2056, l_shoulder_pitch: 0.9959, l_shoulder_roll: 0.7157, l_elbow: 1.9053, r_shoulder_pitch: 0.861, r_shoulder_roll: -1.282, r_elbow: 1.7952, l_hip_yaw: -0.0023,
    l_hip_roll: 0.0585, l_hip_pitch: 0.9294, l_knee: 0.7082, l_ankle_pitch: 0.2037, l_ankle_roll: 0.0162, r_hip_yaw: 0.0371, r_hip_roll: 0.1447, r_hip_pitch: 0.8651, r_knee: 0.4173, r_ankle_pitch: -0.0188,
    r_ankle_roll: -0.0786}
- beat: 7.5
  pose: {head_pan: -0.0723, head_tilt: -0.1752, l_shoulder_pitch: 0.8471, l_shoulder_roll: 0.565, l_elbow: 1.96, r_shoulder_pitch: 0.939, r_shoulder_roll: -1.3205, r_elbow: 1.7738, l_hip_yaw: 0.0102, l_hip_roll: 0.0566,
    l_hip_pitch: 0.966, l_knee: 0.7161, l_ankle_pitch: 0.1991, l_ankle_roll: 0.0192, r_hip_yaw: 0.0518, r_hip_roll: 0.1421, r_hip_pitch: 0.8928, r_knee: 0.4013, r_ankle_pitch: -0.0385, r_ankle_roll: -0.0758}
- beat: 7.625
  pose: {head_pan: -0.053, head_tilt: -0.1419, l_shoulder_pitch: 0.7155, l_shoulder_roll: 0.4171, l_elbow: 2.031, r_shoulder_pitch: 0.9136, r_shoulder_roll: -1.3875, r_elbow: 1.8459, l_hip_yaw: 0.0061,
    l_hip_roll: 0.0492, l_hip_pitch: 0.9872, l_knee: 0.7042, l_ankle_pitch: 0.1862, l_ankle_roll: 0.0237, r_hip_yaw: 0.0495, r_hip_roll: 0.1341, r_hip_pitch: 0.9165, r_knee: 0.3955, r_ankle_pitch: -0.048,
    r_ankle_roll: -0.0715}
- beat: 7.75
  pose: {head_pan: -0.0383, head_tilt: -0.1231, l_shoulder_pitch: 0.6452, l_shoulder_roll: 0.2885, l_elbow: 2.0536, r_shoulder_pitch: 0.7999, r_shoulder_roll: -1.3971, r_elbow: 1.9298, l_hip_yaw: -0.0106,
    l_hip_roll: 0.0461, l_hip_pitch: 0.995, l_knee: 0.6837, l_ankle_pitch: 0.1698, l_ankle_roll: 0.0259, r_hip_yaw: 0.0338, r_hip_roll: 0.1305, r_hip_pitch: 0.9309, r_knee: 0.3972, r_ankle_pitch: -0.0488,
    r_ankle_roll: -0.0694}
- beat: 7.875
  pose: {head_pan: -0.034, head_tilt: -0.121, l_shoulder_pitch: 0.6891, l_shoulder_roll: 0.2349, l_elbow: 1.9732, r_shoulder_pitch: 0.6602, r_shoulder_roll: -1.3082, r_elbow: 1.9193, l_hip_yaw: -0.034,
    l_hip_roll: 0.0489, l_hip_pitch: 0.9857, l_knee: 0.6633, l_ankle_pitch: 0.156, l_ankle_roll: 0.0249, r_hip_yaw: 0.0101, r_hip_roll: 0.1333, r_hip_pitch: 0.9298, r_knee: 0.407, r_ankle_pitch: -0.0404,
    r_ankle_roll: -0.0702}
- beat: 8
  pose: {head_pan: -0.0171, head_tilt: -0.1192, l_shoulder_pitch: 0.808, l_shoulder_roll: 0.2871, l_elbow: 1.8383, r_shoulder_pitch: 0.5396, r_shoulder_roll: -1.171, r_elbow: 1.8164, l_hip_yaw: -0.0558,
    l_hip_roll: 0.0421, l_hip_pitch: 0.9599, l_knee: 0.6378, l_ankle_pitch: 0.1441, l_ankle_roll: 0.0258, r_hip_yaw: -0.0128, r_hip_roll: 0.1268, r_hip_pitch: 0.9217, r_knee: 0.4265, r_ankle_pitch: -0.0253,
    r_ankle_roll: -0.069}
- beat: 8.125
  pose: {head_pan: 0.0136, head_tilt: -0.1048, l_shoulder_pitch: 0.9393, l_shoulder_roll: 0.401, l_elbow: 1.689, r_shoulder_pitch: 0.4464, r_shoulder_roll: -1.0214, r_elbow: 1.6754, l_hip_yaw: -0.0743,
    l_hip_roll: 0.0176, l_hip_pitch: 0.9267, l_knee: 0.6007, l_ankle_pitch: 0.1292, l_ankle_roll: 0.032, r_hip_yaw: -0.0324, r_hip_roll: 0.1028, r_hip_pitch: 0.9202, r_knee: 0.4554, r_ankle_pitch: -0.0071,
    r_ankle_roll: -0.0629}
- beat: 8.25
  pose: {head_pan: 0.0369, head_tilt: -0.0732, l_shoulder_pitch: 1.0224, l_shoulder_roll: 0.4966, l_elbow: 1.5382, r_shoulder_pitch: 0.3605, r_shoulder_roll: -0.8704, r_elbow: 1.5376, l_hip_yaw: -0.0892,
    l_hip_roll: -0.0221, l_hip_pitch: 0.8943, l_knee: 0.5549, l_ankle_pitch: 0.1109, l_ankle_roll: 0.0433, r_hip_yaw: -0.0478, r_hip_roll: 0.0633, r_hip_pitch: 0.9312, r_knee: 0.4923, r_ankle_pitch: 0.0123,
    r_ankle_roll: -0.0515}
- beat: 8.375
  pose: {head_pan: 0.0294, head_tilt: -0.0317, l_shoulder_pitch: 0.9944, l_shoulder_roll: 0.4944, l_elbow: 1.3914, r_shoulder_pitch: 0.2635, r_shoulder_roll: -0.7194, r_elbow: 1.4483, l_hip_yaw: -0.0915,
    l_hip_roll: -0.0656, l_hip_pitch: 0.8639, l_knee: 0.5192, l_ankle_pitch: 0.1015, l_ankle_roll: 0.0568, r_hip_yaw: -0.0507, r_hip_roll: 0.0198, r_hip_pitch: 0.9419, r_knee: 0.5271, r_ankle_pitch: 0.0305,
    r_ankle_roll: -0.0379}
- beat: 8.5
  pose: {head_pan: 0.0026, head_tilt: 0.0008, l_shoulder_pitch: 0.8826, l_shoulder_roll: 0.4067, l_elbow: 1.2716, r_shoulder_pitch: 0.1672, r_shoulder_roll: -0.5701, r_elbow: 1.435, l_hip_yaw: -0.069, l_hip_roll: -0.0967,
    l_hip_pitch: 0.8368, l_knee: 0.5149, l_ankle_pitch: 0.114, l_ankle_roll: 0.067, r_hip_yaw: -0.0291, r_hip_roll: -0.0109, r_hip_pitch: 0.9343, r_knee: 0.5403, r_ankle_pitch: 0.0398, r_ankle_roll: -0.0276}
- beat: 8.625
  pose: {head_pan: -0.013, head_tilt: 0.0176, l_shoulder_pitch: 0.7394, l_shoulder_roll: 0.2994, l_elbow: 1.2172, r_shoulder_pitch: 0.1101, r_shoulder_roll: -0.4358, r_elbow: 1.4753, l_hip_yaw: -0.0309,
    l_hip_roll: -0.1086, l_hip_pitch: 0.8165, l_knee: 0.5366, l_ankle_pitch: 0.1416, l_ankle_roll: 0.0712, r_hip_yaw: 0.0079, r_hip_roll: -0.022, r_hip_pitch: 0.9108, r_knee: 0.5311, r_ankle_pitch: 0.0392,
    r_ankle_roll: -0.0237}
- beat: 8.75
  pose: {head_pan: -0.0033, head_tilt: 0.017, l_shoulder_pitch: 0.6016, l_shoulder_roll: 0.2372, l_elbow: 1.2156, r_shoulder_pitch: 0.1161, r_shoulder_roll: -0.3563, r_elbow: 1.5343, l_hip_yaw: -0.0019,
    l_hip_roll: -0.1099, l_hip_pitch: 0.7941, l_knee: 0.5582, l_ankle_pitch: 0.1672, l_ankle_roll: 0.0715, r_hip_yaw: 0.0353, r_hip_roll: -0.0225, r_hip_pitch: 0.8822, r_knee: 0.5242, r_ankle_pitch: 0.0425,
    r_ankle_roll: -0.0235}
- beat: 8.875
  pose: {head_pan: 0.0082, head_tilt: -0.0019, l_shoulder_pitch: 0.5124, l_shoulder_roll: 0.2329, l_elbow: 1.1722, r_shoulder_pitch: 0.1801, r_shoulder_roll: -0.3865, r_elbow: 1.6202, l_hip_yaw: 0.0191,
    l_hip_roll: -0.1181, l_hip_pitch: 0.758, l_knee: 0.5681, l_ankle_pitch: 0.1875, l_ankle_roll: 0.0742, r_hip_yaw: 0.0538, r_hip_roll: -0.0303, r_hip_pitch: 0.8532, r_knee: 0.5344, r_ankle_pitch: 0.056,
    r_ankle_roll: -0.0202}
- beat: 9
  pose: {head_pan: -0.0035, head_tilt: -0.0132, l_shoulder_pitch: 0.4804, l_shoulder_roll: 0.2438, l_elbow: 1.0645, r_shoulder_pitch: 0.2891, r_shoulder_roll: -0.4971, r_elbow: 1.7232, l_hip_yaw: 0.0529,
    l_hip_roll: -0.1395, l_hip_pitch: 0.724, l_knee: 0.5748, l_ankle_pitch: 0.2064, l_ankle_roll: 0.0821, r_hip_yaw: 0.0853, r_hip_roll: -0.0523, r_hip_pitch: 0.8337, r_knee: 0.5449, r_ankle_pitch: 0.0638,
    r_ankle_roll: -0.0109}
- beat: 9.125
  pose: {head_pan: -0.0463, head_tilt: -0.0011, l_shoulder_pitch: 0.4584, l_shoulder_roll: 0.2614, l_elbow: 0.9388, r_shoulder_pitch: 0.4277, r_shoulder_roll: -0.6387, r_elbow: 1.778, l_hip_yaw: 0.0978,
    l_hip_roll: -0.1685, l_hip_pitch: 0.7078, l_knee: 0.5806, l_ankle_pitch: 0.2214, l_ankle_roll: 0.0928, r_hip_yaw: 0.1288, r_hip_roll: -0.0833, r_hip_pitch: 0.8316, r_knee: 0.5447, r_ankle_pitch: 0.0579,
    r_ankle_roll: 0.0023}
- beat: 9.25
  pose: {head_pan: -0.1163, head_tilt: 0.0172, l_shoulder_pitch: 0.4082, l_shoulder_roll: 0.2926, l_elbow: 0.8414, r_shoulder_pitch: 0.577, r_shoulder_roll: -0.7769, r_elbow: 1.7412, l_hip_yaw: 0.1406,
    l_hip_roll: -0.19, l_hip_pitch: 0.7114, l_knee: 0.5905, l_ankle_pitch: 0.2334, l_ankle_roll: 0.1009, r_hip_yaw: 0.1712, r_hip_roll: -0.1075, r_hip_pitch: 0.8394, r_knee: 0.5316, r_ankle_pitch: 0.042,
    r_ankle_roll: 0.0131}
- beat: 9.375
  pose: {head_pan: -0.1731, head_tilt: 0.0222, l_shoulder_pitch: 0.3321, l_shoulder_roll: 0.3282, l_elbow: 0.7996, r_shoulder_pitch: 0.728, r_shoulder_roll: -0.8937, r_elbow: 1.687, l_hip_yaw: 0.1692, l_hip_roll: -0.1947,
    l_hip_pitch: 0.7152, l_knee: 0.6041, l_ankle_pitch: 0.2458, l_ankle_roll: 0.1029, r_hip_yaw: 0.1994, r_hip_roll: -0.1139, r_hip_pitch: 0.8392, r_knee: 0.5185, r_ankle_pitch: 0.0315, r_ankle_roll: 0.0168}
- beat: 9.5
  pose: {head_pan: -0.1778, head_tilt: 0.0234, l_shoulder_pitch: 0.2366, l_shoulder_roll: 0.3551, l_elbow: 0.8212, r_shoulder_pitch: 0.8791, r_shoulder_roll: -1.0072, r_elbow: 1.716, l_hip_yaw: 0.1794,
    l_hip_roll: -0.1892, l_hip_pitch: 0.6976, l_knee: 0.6108, l_ankle_pitch: 0.2581, l_ankle_roll: 0.1009, r_hip_yaw: 0.2085, r_hip_roll: -0.1084, r_hip_pitch: 0.8227, r_knee: 0.5224, r_ankle_pitch: 0.0403,
    r_ankle_roll: 0.0151}
- beat: 9.625
  pose: {head_pan: -0.148, head_tilt: 0.0215, l_shoulder_pitch: 0.1158, l_shoulder_roll: 0.3675, l_elbow: 0.9087, r_shoulder_pitch: 1.0301, r_shoulder_roll: -1.1348, r_elbow: 1.8179, l_hip_yaw: 0.1771,
    l_hip_roll: -0.1814, l_hip_pitch: 0.6656, l_knee: 0.6092, l_ankle_pitch: 0.2688, l_ankle_roll: 0.0977, r_hip_yaw: 0.2048, r_hip_roll: -0.0995, r_hip_pitch: 0.7982, r_knee: 0.5392, r_ankle_pitch: 0.0623,
    r_ankle_roll: 0.0113}
- beat: 9.75
  pose: {head_pan: -0.129, head_tilt: 0.0136, l_shoulder_pitch: -0.0264, l_shoulder_roll: 0.361, l_elbow: 1.0416, r_shoulder_pitch: 1.1804, r_shoulder_roll: -1.2539, r_elbow: 1.9098, l_hip_yaw: 0.1778,
    l_hip_roll: -0.1755, l_hip_pitch: 0.6423, l_knee: 0.6085, l_ankle_pitch: 0.2787, l_ankle_roll: 0.0953, r_hip_yaw: 0.2045, r_hip_roll: -0.0931, r_hip_pitch: 0.7804, r_knee: 0.5501, r_ankle_pitch: 0.0786,
    r_ankle_roll: 0.0087}
- beat: 9.875
  pose: {head_pan: -0.1307, head_tilt: -0.0042, l_shoulder_pitch: -0.1743, l_shoulder_roll: 0.3437, l_elbow: 1.1888, r_shoulder_pitch: 1.3196, r_shoulder_roll: -1.3039, r_elbow: 1.9041, l_hip_yaw: 0.1969,
    l_hip_roll: -0.1747, l_hip_pitch: 0.6327, l_knee: 0.6153, l_ankle_pitch: 0.2912, l_ankle_roll: 0.0946, r_hip_yaw: 0.2228, r_hip_roll: -0.0936, r_hip_pitch: 0.7723, r_knee: 0.5479, r_ankle_pitch: 0.0807,
    r_ankle_roll: 0.0096}
- beat: 10
  pose: {head_pan: -0.1257, head_tilt: -0.0308, l_shoulder_pitch: -0.3125, l_shoulder_roll: 0.3387, l_elbow: 1.3266, r_shoulder_pitch: 1.4135, r_shoulder_roll: -1.2796, r_elbow: 1.825, l_hip_yaw: 0.2375,
    l_hip_roll: -0.185, l_hip_pitch: 0.6212, l_knee: 0.6234, l_ankle_pitch: 0.307, l_ankle_roll: 0.097, r_hip_yaw: 0.262, r_hip_roll: -0.1077, r_hip_pitch: 0.7686, r_knee: 0.544, r_ankle_pitch: 0.0767,
    r_ankle_roll: 0.016}
- beat: 10.125
  pose: {head_pan: -0.1054, head_tilt: -0.0485, l_shoulder_pitch: -0.4231, l_shoulder_roll: 0.3538, l_elbow: 1.4277, r_shoulder_pitch: 1.4475, r_shoulder_roll: -1.2487, r_elbow: 1.769, l_hip_yaw: 0.2924,
    l_hip_roll: -0.2072, l_hip_pitch: 0.6002, l_knee: 0.6265, l_ankle_pitch: 0.324, l_ankle_roll: 0.102, r_hip_yaw: 0.3145, r_hip_roll: -0.1358, r_hip_pitch: 0.7665, r_knee: 0.5462, r_ankle_pitch: 0.0738,
    r_ankle_roll: 0.0274}
- beat: 10.25
  pose: {head_pan: -0.0873, head_tilt: -0.0442, l_shoulder_pitch: -0.4887, l_shoulder_roll: 0.3808, l_elbow: 1.4737, r_shoulder_pitch: 1.4887, r_shoulder_roll: -1.2482, r_elbow: 1.8074, l_hip_yaw: 0.3441,
    l_hip_roll: -0.2323, l_hip_pitch: 0.5735, l_knee: 0.6231, l_ankle_pitch: 0.3381, l_ankle_roll: 0.1068, r_hip_yaw: 0.3636, r_hip_roll: -0.1674, r_hip_pitch: 0.7644, r_knee: 0.555, r_ankle_pitch: 0.0754,
    r_ankle_roll: 0.0392}
- beat: 10.375
  pose: {head_pan: -0.0942, head_tilt: -0.0358, l_shoulder_pitch: -0.4987, l_shoulder_roll: 0.4195, l_elbow: 1.4905, r_shoulder_pitch: 1.5979, r_shoulder_roll: -1.2082, r_elbow: 1.8892, l_hip_yaw: 0.3742,
    l_hip_roll: -0.2421, l_hip_pitch: 0.5517, l_knee: 0.6218, l_ankle_pitch: 0.3478, l_ankle_roll: 0.1073, r_hip_yaw: 0.3919, r_hip_roll: -0.181, r_hip_pitch: 0.7577, r_knee: 0.5635, r_ankle_pitch: 0.0797,
    r_ankle_roll: 0.0438}
- beat: 10.5
  pose: {head_pan: -0.1091, head_tilt: -0.0419, l_shoulder_pitch: -0.486, l_shoulder_roll: 0.4646, l_elbow: 1.5088, r_shoulder_pitch: 1.7325, r_shoulder_roll: -1.1265, r_elbow: 1.9066, l_hip_yaw: 0.3799,
    l_hip_roll: -0.2255, l_hip_pitch: 0.5404, l_knee: 0.6318, l_ankle_pitch: 0.3567, l_ankle_roll: 0.1008, r_hip_yaw: 0.3968, r_hip_roll: -0.164, r_hip_pitch: 0.7422, r_knee: 0.5643, r_ankle_pitch: 0.084,
    r_ankle_roll: 0.0371}
- beat: 10.625
  pose: {head_pan: -0.1063, head_tilt: -0.0516, l_shoulder_pitch: -0.5134, l_shoulder_roll: 0.4959, l_elbow: 1.538, r_shoulder_pitch: 1.8373, r_shoulder_roll: -1.0743, r_elbow: 1.8433, l_hip_yaw: 0.3627,
    l_hip_roll: -0.1852, l_hip_pitch: 0.5432, l_knee: 0.6537, l_ankle_pitch: 0.3662, l_ankle_roll: 0.0883, r_hip_yaw: 0.3799, r_hip_roll: -0.1196, r_hip_pitch: 0.7206, r_knee: 0.5545, r_ankle_pitch: 0.0871,
    r_ankle_roll: 0.0205}
- beat: 10.75
  pose: {head_pan: -0.082, head_tilt: -0.0409, l_shoulder_pitch: -0.5952, l_shoulder_roll: 0.5013, l_elbow: 1.5693, r_shoulder_pitch: 1.8742, r_shoulder_roll: -1.0989, r_elbow: 1.7907, l_hip_yaw: 0.3159,
    l_hip_roll: -0.1375, l_hip_pitch: 0.5574, l_knee: 0.6738, l_ankle_pitch: 0.3692, l_ankle_roll: 0.0746, r_hip_yaw: 0.3346, r_hip_roll: -0.0651, r_hip_pitch: 0.7001, r_knee: 0.5424, r_ankle_pitch: 0.0934,
    r_ankle_roll: -0.0002}
- beat: 10.875
  pose: {head_pan: -0.0545, head_tilt: -0.016, l_shoulder_pitch: -0.6533, l_shoulder_roll: 0.4945, l_elbow: 1.5736, r_shoulder_pitch: 1.8936, r_shoulder_roll: -1.1687, r_elbow: 1.8194, l_hip_yaw: 0.2336,
    l_hip_roll: -0.0977, l_hip_pitch: 0.5665, l_knee: 0.6765, l_ankle_pitch: 0.3591, l_ankle_roll: 0.0642, r_hip_yaw: 0.2541, r_hip_roll: -0.0172, r_hip_pitch: 0.6789, r_knee: 0.5441, r_ankle_pitch: 0.1133,
    r_ankle_roll: -0.0188}
- beat: 11
  pose: {head_pan: -0.0374, head_tilt: -0.005, l_shoulder_pitch: -0.6521, l_shoulder_roll: 0.4927, l_elbow: 1.5547, r_shoulder_pitch: 1.9433, r_shoulder_roll: -1.2114, r_elbow: 1.8479, l_hip_yaw: 0.1324,
    l_hip_roll: -0.0652, l_hip_pitch: 0.5642, l_knee: 0.669, l_ankle_pitch: 0.343, l_ankle_roll: 0.0562, r_hip_yaw: 0.1536, r_hip_roll: 0.0224, r_hip_pitch: 0.6518, r_knee: 0.5588, r_ankle_pitch: 0.1448,
    r_ankle_roll: -0.0339}
- beat: 11.125
  pose: {head_pan: -0.0292, head_tilt: -0.0171, l_shoulder_pitch: -0.6452, l_shoulder_roll: 0.4831, l_elbow: 1.5398, r_shoulder_pitch: 1.9906, r_shoulder_roll: -1.2283, r_elbow: 1.8053, l_hip_yaw: 0.0419,
    l_hip_roll: -0.0348, l_hip_pitch: 0.555, l_knee: 0.6673, l_ankle_pitch: 0.3338, l_ankle_roll: 0.0485, r_hip_yaw: 0.0626, r_hip_roll: 0.057, r_hip_pitch: 0.6183, r_knee: 0.5733, r_ankle_pitch: 0.1767,
    r_ankle_roll: -0.0455}
- beat: 11.25
  pose: {head_pan: -0.0238, head_tilt: -0.0297, l_shoulder_pitch: -0.6893, l_shoulder_roll: 0.4489, l_elbow: 1.5393, r_shoulder_pitch: 1.971, r_shoulder_roll: -1.2718, r_elbow: 1.7406, l_hip_yaw: -0.0148,
    l_hip_roll: -0.0021, l_hip_pitch: 0.5475, l_knee: 0.6809, l_ankle_pitch: 0.3387, l_ankle_roll: 0.0394, r_hip_yaw: 0.0046, r_hip_roll: 0.0908, r_hip_pitch: 0.5835, r_knee: 0.5748, r_ankle_pitch: 0.1974,
    r_ankle_roll: -0.0555}
- beat: 11.375
  pose: {head_pan: -0.0241, head_tilt: -0.0105, l_shoulder_pitch: -0.7331, l_shoulder_roll: 0.4158, l_elbow: 1.5306, r_shoulder_pitch: 1.8651, r_shoulder_roll: -1.3225, r_elbow: 1.7497, l_hip_yaw: -0.0473,
    l_hip_roll: 0.0374, l_hip_pitch: 0.5514, l_knee: 0.7082, l_ankle_pitch: 0.3516, l_ankle_roll: 0.0266, r_hip_yaw: -0.029, r_hip_roll: 0.1296, r_hip_pitch: 0.5544, r_knee: 0.5629, r_ankle_pitch: 0.2048,
    r_ankle_roll: -0.0673}
- beat: 11.5
  pose: {head_pan: -0.0341, head_tilt: 0.0222, l_shoulder_pitch: -0.7129, l_shoulder_roll: 0.4253, l_elbow: 1.5225, r_shoulder_pitch: 1.7223, r_shoulder_roll: -1.3424, r_elbow: 1.7934, l_hip_yaw: -0.0721,
    l_hip_roll: 0.0866, l_hip_pitch: 0.5685, l_knee: 0.7461, l_ankle_pitch: 0.3663, l_ankle_roll: 0.0091, r_hip_yaw: -0.0546, r_hip_roll: 0.1768, r_hip_pitch: 0.5312, r_knee: 0.543, r_ankle_pitch: 0.2027,
    r_ankle_roll: -0.0828}
- beat: 11.625
  pose: {head_pan: -0.0411, head_tilt: 0.041, l_shoulder_pitch: -0.6531, l_shoulder_roll: 0.466, l_elbow: 1.5432, r_shoulder_pitch: 1.5718, r_shoulder_roll: -1.3472, r_elbow: 1.7816, l_hip_yaw: -0.0758,
    l_hip_roll: 0.1313, l_hip_pitch: 0.5982, l_knee: 0.7847, l_ankle_pitch: 0.3786, l_ankle_roll: -0.0074, r_hip_yaw: -0.0583, r_hip_roll: 0.2192, r_hip_pitch: 0.5249, r_knee: 0.518, r_ankle_pitch: 0.1882,
    r_ankle_roll: -0.097}
- beat: 11.75
  pose: {head_pan: -0.0319, head_tilt: 0.0473, l_shoulder_pitch: -0.6252, l_shoulder_roll: 0.4714, l_elbow: 1.5912, r_shoulder_pitch: 1.4207, r_shoulder_roll: -1.3177, r_elbow: 1.7262, l_hip_yaw: -0.0248,
    l_hip_roll: 0.14, l_hip_pitch: 0.6379, l_knee: 0.8067, l_ankle_pitch: 0.3838, l_ankle_roll: -0.0107, r_hip_yaw: -0.0053, r_hip_roll: 0.227, r_hip_pitch: 0.5558, r_knee: 0.4908, r_ankle_pitch: 0.1535,
    r_ankle_roll: -0.0999}
- beat: 11.875
  pose: {head_pan: -0.0206, head_tilt: 0.0607, l_shoulder_pitch: -0.6296, l_shoulder_roll: 0.4486, l_elbow: 1.6361, r_shoulder_pitch: 1.2697, r_shoulder_roll: -1.2428, r_elbow: 1.7293, l_hip_yaw: 0.066,
    l_hip_roll: 0.1035, l_hip_pitch: 0.6782, l_knee: 0.8058, l_ankle_pitch: 0.3796, l_ankle_roll: 0.0014, r_hip_yaw: 0.0888, r_hip_roll: 0.1902, r_hip_pitch: 0.6176, r_knee: 0.4697, r_ankle_pitch: 0.1073,
    r_ankle_roll: -0.0882}
- beat: 12
  pose: {head_pan: -0.0189, head_tilt: 0.0813, l_shoulder_pitch: -0.6167, l_shoulder_roll: 0.4565, l_elbow: 1.6643, r_shoulder_pitch: 1.1186, r_shoulder_roll: -1.201, r_elbow: 1.769, l_hip_yaw: 0.141, l_hip_roll: 0.0514,
    l_hip_pitch: 0.7159, l_knee: 0.7925, l_ankle_pitch: 0.3672, l_ankle_roll: 0.0185, r_hip_yaw: 0.1669, r_hip_roll: 0.1372, r_hip_pitch: 0.6829, r_knee: 0.457, r_ankle_pitch: 0.067, r_ankle_roll: -0.0711}
- beat: 12.125
  pose: {head_pan: -0.0219, head_tilt: 0.1028, l_shoulder_pitch: -0.5868, l_shoulder_roll: 0.4857, l_elbow: 1.6779, r_shoulder_pitch: 0.9676, r_shoulder_roll: -1.2124, r_elbow: 1.7558, l_hip_yaw: 0.1728,
    l_hip_roll: 0.0174, l_hip_pitch: 0.7604, l_knee: 0.783, l_ankle_pitch: 0.35, l_ankle_roll: 0.0299, r_hip_yaw: 0.2017, r_hip_roll: 0.102, r_hip_pitch: 0.7373, r_knee: 0.4444, r_ankle_pitch: 0.0362, r_ankle_roll: -0.0595}
- beat: 12.25
  pose: {head_pan: -0.0239, head_tilt: 0.1202, l_shoulder_pitch: -0.569, l_shoulder_roll: 0.5053, l_elbow: 1.6743, r_shoulder_pitch: 0.8173, r_shoulder_roll: -1.1937, r_elbow: 1.6962, l_hip_yaw: 0.1678,
    l_hip_roll: 0.0249, l_hip_pitch: 0.8188, l_knee: 0.7932, l_ankle_pitch: 0.3358, l_ankle_roll: 0.0277, r_hip_yaw: 0.1996, r_hip_roll: 0.1087, r_hip_pitch: 0.7761, r_knee: 0.4247, r_ankle_pitch: 0.0122,
    r_ankle_roll: -0.062}
- beat: 12.375
  pose: {head_pan: -0.0217, head_tilt: 0.1309, l_shoulder_pitch: -0.535, l_shoulder_roll: 0.5334, l_elbow: 1.6518, r_shoulder_pitch: 0.6776, r_shoulder_roll: -1.1225, r_elbow: 1.6982, l_hip_yaw: 0.1301,
    l_hip_roll: 0.0637, l_hip_pitch: 0.8765, l_knee: 0.8048, l_ankle_pitch: 0.3176, l_ankle_roll: 0.014, r_hip_yaw: 0.1647, r_hip_roll: 0.147, r_hip_pitch: 0.8018, r_knee: 0.4082, r_ankle_pitch: -0.0006,
    r_ankle_roll: -0.0761}
- beat: 12.5
  pose: {head_pan: -0.0107, head_tilt: 0.1414, l_shoulder_pitch: -0.4457, l_shoulder_roll: 0.5575, l_elbow: 1.6123, r_shoulder_pitch: 0.5883, r_shoulder_roll: -1.088, r_elbow: 1.7583, l_hip_yaw: 0.0585,
    l_hip_roll: 0.1008, l_hip_pitch: 0.9187, l_knee: 0.7819, l_ankle_pitch: 0.278, l_ankle_roll: 0.0009, r_hip_yaw: 0.0957, r_hip_roll: 0.1838, r_hip_pitch: 0.8261, r_knee: 0.4049, r_ankle_pitch: -0.0009,
    r_ankle_roll: -0.09}
- beat: 12.625
  pose: {head_pan: 0.0018, head_tilt: 0.1551, l_shoulder_pitch: -0.3118, l_shoulder_roll: 0.536, l_elbow: 1.5602, r_shoulder_pitch: 0.5994, r_shoulder_roll: -1.1191, r_elbow: 1.7818, l_hip_yaw: -0.0252,
    l_hip_roll: 0.1214, l_hip_pitch: 0.9456, l_knee: 0.7266, l_ankle_pitch: 0.2216, l_ankle_roll: -0.006, r_hip_yaw: 0.0144, r_hip_roll: 0.2036, r_hip_pitch: 0.8546, r_knee: 0.411, r_ankle_pitch: 0.0034,
    r_ankle_roll: -0.097}
- beat: 12.75
  pose: {head_pan: -0.0027, head_tilt: 0.1579, l_shoulder_pitch: -0.1661, l_shoulder_roll: 0.4607, l_elbow: 1.5033, r_shoulder_pitch: 0.6959, r_shoulder_roll: -1.1536, r_elbow: 1.7158, l_hip_yaw: -0.0829,
    l_hip_roll: 0.1351, l_hip_pitch: 0.9605, l_knee: 0.6835, l_ankle_pitch: 0.1797, l_ankle_roll: -0.0097, r_hip_yaw: -0.0423, r_hip_roll: 0.2158, r_hip_pitch: 0.8737, r_knee: 0.4156, r_ankle_pitch: 0.0058,
    r_ankle_roll: -0.0998}
- beat: 12.875
  pose: {head_pan: -0.0114, head_tilt: 0.1483, l_shoulder_pitch: -0.036, l_shoulder_roll: 0.3662, l_elbow: 1.4409, r_shoulder_pitch: 0.7663, r_shoulder_roll: -1.1374, r_elbow: 1.642, l_hip_yaw: -0.1138,
    l_hip_roll: 0.137, l_hip_pitch: 0.9567, l_knee: 0.6579, l_ankle_pitch: 0.1587, l_ankle_roll: -0.0094, r_hip_yaw: -0.0735, r_hip_roll: 0.2168, r_hip_pitch: 0.8781, r_knee: 0.4256, r_ankle_pitch: 0.012,
    r_ankle_roll: -0.0986}
- beat: 13
  pose: {head_pan: -0.0063, head_tilt: 0.1396, l_shoulder_pitch: 0.0549, l_shoulder_roll: 0.2789, l_elbow: 1.3769, r_shoulder_pitch: 0.7363, r_shoulder_roll: -1.0547, r_elbow: 1.6146, l_hip_yaw: -0.1417,
    l_hip_roll: 0.1109, l_hip_pitch: 0.9258, l_knee: 0.6176, l_ankle_pitch: 0.1392, l_ankle_roll: 0.0, r_hip_yaw: -0.1024, r_hip_roll: 0.1911, r_hip_pitch: 0.8786, r_knee: 0.4562, r_ankle_pitch: 0.031,
    r_ankle_roll: -0.089}
- beat: 13.125
  pose: {head_pan: -0.0062, head_tilt: 0.1315, l_shoulder_pitch: 0.0928, l_shoulder_roll: 0.2159, l_elbow: 1.3511, r_shoulder_pitch: 0.6202, r_shoulder_roll: -0.9229, r_elbow: 1.5886, l_hip_yaw: -0.1672,
    l_hip_roll: 0.0613, l_hip_pitch: 0.8792, l_knee: 0.5636, l_ankle_pitch: 0.1186, l_ankle_roll: 0.0171, r_hip_yaw: -0.1291, r_hip_roll: 0.1425, r_hip_pitch: 0.8825, r_knee: 0.5032, r_ankle_pitch: 0.0588,
    r_ankle_roll: -0.0725}
- beat: 13.25
  pose: {head_pan: -0.0387, head_tilt: 0.1196, l_shoulder_pitch: 0.0873, l_shoulder_roll: 0.2144, l_elbow: 1.417, r_shoulder_pitch: 0.4731, r_shoulder_roll: -0.7785, r_elbow: 1.5507, l_hip_yaw: -0.1723,
    l_hip_roll: 0.0123, l_hip_pitch: 0.8461, l_knee: 0.5245, l_ankle_pitch: 0.1068, l_ankle_roll: 0.0333, r_hip_yaw: -0.1345, r_hip_roll: 0.0947, r_hip_pitch: 0.8928, r_knee: 0.5398, r_ankle_pitch: 0.0773,
    r_ankle_roll: -0.0574}
- beat: 13.375
  pose: {head_pan: -0.0755, head_tilt: 0.1062, l_shoulder_pitch: 0.0611, l_shoulder_roll: 0.2945, l_elbow: 1.5431, r_shoulder_pitch: 0.3223, r_shoulder_roll: -0.6637, r_elbow: 1.578, l_hip_yaw: -0.1496,
    l_hip_roll: -0.0272, l_hip_pitch: 0.832, l_knee: 0.5091, l_ankle_pitch: 0.1079, l_ankle_roll: 0.0452, r_hip_yaw: -0.1112, r_hip_roll: 0.0564, r_hip_pitch: 0.9052, r_knee: 0.5527, r_ankle_pitch: 0.0788,
    r_ankle_roll: -0.0468}
- beat: 13.5
  pose: {head_pan: -0.081, head_tilt: 0.094, l_shoulder_pitch: -0.0034, l_shoulder_roll: 0.426, l_elbow: 1.6651, r_shoulder_pitch: 0.1712, r_shoulder_roll: -0.6328, r_elbow: 1.6543, l_hip_yaw: -0.1044,
    l_hip_roll: -0.0724, l_hip_pitch: 0.8147, l_knee: 0.5061, l_ankle_pitch: 0.1215, l_ankle_roll: 0.0591, r_hip_yaw: -0.0655, r_hip_roll: 0.0123, r_hip_pitch: 0.9115, r_knee: 0.5581, r_ankle_pitch: 0.0755,
    r_ankle_roll: -0.0341}
- beat: 13.625
  pose: {head_pan: -0.0564, head_tilt: 0.0756, l_shoulder_pitch: -0.1056, l_shoulder_roll: 0.5745, l_elbow: 1.7173, r_shoulder_pitch: 0.0202, r_shoulder_roll: -0.7008, r_elbow: 1.7036, l_hip_yaw: -0.0457,
    l_hip_roll: -0.1301, l_hip_pitch: 0.7745, l_knee: 0.506, l_ankle_pitch: 0.1462, l_ankle_roll: 0.0774, r_hip_yaw: -0.0081, r_hip_roll: -0.045, r_hip_pitch: 0.9047, r_knee: 0.5754, r_ankle_pitch: 0.0824,
    r_ankle_roll: -0.0155}
- beat: 13.75
  pose: {head_pan: -0.0374, head_tilt: 0.0422, l_shoulder_pitch: -0.1799, l_shoulder_roll: 0.7247, l_elbow: 1.6545, r_shoulder_pitch: -0.1305, r_shoulder_roll: -0.7895, r_elbow: 1.7018, l_hip_yaw: 0.0254,
    l_hip_roll: -0.1862, l_hip_pitch: 0.7119, l_knee: 0.513, l_ankle_pitch: 0.1827, l_ankle_roll: 0.0941, r_hip_yaw: 0.0594, r_hip_roll: -0.1022, r_hip_pitch: 0.8797, r_knee: 0.6024, r_ankle_pitch: 0.0996,
    r_ankle_roll: 0.0036}
- beat: 13.875
  pose: {head_pan: -0.0536, head_tilt: 0.0061, l_shoulder_pitch: -0.2058, l_shoulder_roll: 0.8652, l_elbow: 1.5353, r_shoulder_pitch: -0.2756, r_shoulder_roll: -0.7934, r_elbow: 1.6955, l_hip_yaw: 0.0984,
    l_hip_roll: -0.2205, l_hip_pitch: 0.6451, l_knee: 0.5285, l_ankle_pitch: 0.224, l_ankle_roll: 0.1019, r_hip_yaw: 0.1279, r_hip_roll: -0.1382, r_hip_pitch: 0.8409, r_knee: 0.6231, r_ankle_pitch: 0.1176,
    r_ankle_roll: 0.0146}
- beat: 14
  pose: {head_pan: -0.0828, head_tilt: -0.0157, l_shoulder_pitch: -0.2555, l_shoulder_roll: 0.9608, l_elbow: 1.4469, r_shoulder_pitch: -0.3913, r_shoulder_roll: -0.7012, r_elbow: 1.6994, l_hip_yaw: 0.1415,
    l_hip_roll: -0.2272, l_hip_pitch: 0.5838, l_knee: 0.5415, l_ankle_pitch: 0.2575, l_ankle_roll: 0.1003, r_hip_yaw: 0.167, r_hip_roll: -0.1454, r_hip_pitch: 0.7952, r_knee: 0.6414, r_ankle_pitch: 0.1412,
    r_ankle_roll: 0.0147}
- beat: 14.125
  pose: {head_pan: -0.082, head_tilt: -0.0138, l_shoulder_pitch: -0.3453, l_shoulder_roll: 0.9763, l_elbow: 1.4546, r_shoulder_pitch: -0.4403, r_shoulder_roll: -0.5647, r_elbow: 1.6941, l_hip_yaw: 0.1355,
    l_hip_roll: -0.2155, l_hip_pitch: 0.5385, l_knee: 0.5461, l_ankle_pitch: 0.2746, l_ankle_roll: 0.0944, r_hip_yaw: 0.1585, r_hip_roll: -0.1318, r_hip_pitch: 0.7543, r_knee: 0.6635, r_ankle_pitch: 0.1723,
    r_ankle_roll: 0.0076}
- beat: 14.25
  pose: {head_pan: -0.0387, head_tilt: -0.0022, l_shoulder_pitch: -0.3909, l_shoulder_roll: 0.9673, l_elbow: 1.5409, r_shoulder_pitch: -0.4208, r_shoulder_roll: -0.4477, r_elbow: 1.6938, l_hip_yaw: 0.0921,
    l_hip_roll: -0.1955, l_hip_pitch: 0.524, l_knee: 0.5459, l_ankle_pitch: 0.2738, l_ankle_roll: 0.0876, r_hip_yaw: 0.1145, r_hip_roll: -0.1088, r_hip_pitch: 0.7308, r_knee: 0.6785, r_ankle_pitch: 0.1962,
    r_ankle_roll: -0.0019}
- beat: 14.375
  pose: {head_pan: 0.0203, head_tilt: -0.0109, l_shoulder_pitch: -0.3372, l_shoulder_roll: 1.0316, l_elbow: 1.5917, r_shoulder_pitch: -0.3631, r_shoulder_roll: -0.4158, r_elbow: 1.7527, l_hip_yaw: 0.0345,
    l_hip_roll: -0.1715, l_hip_pitch: 0.5368, l_knee: 0.5444, l_ankle_pitch: 0.2594, l_ankle_roll: 0.08, r_hip_yaw: 0.0575, r_hip_roll: -0.0825, r_hip_pitch: 0.7245, r_knee: 0.6811, r_ankle_pitch: 0.2055,
    r_ankle_roll: -0.0119}
- beat: 14.5
  pose: {head_pan: 0.0707, head_tilt: -0.0425, l_shoulder_pitch: -0.2155, l_shoulder_roll: 1.1582, l_elbow: 1.5649, r_shoulder_pitch: -0.2678, r_shoulder_roll: -0.4877, r_elbow: 1.8317, l_hip_yaw: -0.0267,
    l_hip_roll: -0.1518, l_hip_pitch: 0.5671, l_knee: 0.5363, l_ankle_pitch: 0.2335, l_ankle_roll: 0.074, r_hip_yaw: -0.0023, r_hip_roll: -0.0619, r_hip_pitch: 0.7374, r_knee: 0.6805, r_ankle_pitch: 0.2049,
    r_ankle_roll: -0.0191}
- beat: 14.625
  pose: {head_pan: 0.0957, head_tilt: -0.0781, l_shoulder_pitch: -0.0841, l_shoulder_roll: 1.2994, l_elbow: 1.5324, r_shoulder_pitch: -0.1761, r_shoulder_roll: -0.62, r_elbow: 1.8413, l_hip_yaw: -0.0863,
    l_hip_roll: -0.1307, l_hip_pitch: 0.6073, l_knee: 0.5249, l_ankle_pitch: 0.2025, l_ankle_roll: 0.0678, r_hip_yaw: -0.0603, r_hip_roll: -0.0416, r_hip_pitch: 0.7607, r_knee: 0.6765, r_ankle_pitch: 0.1985,
    r_ankle_roll: -0.025}
- beat: 14.75
  pose: {head_pan: 0.1002, head_tilt: -0.1014, l_shoulder_pitch: -0.0171, l_shoulder_roll: 1.409, l_elbow: 1.5785, r_shoulder_pitch: -0.1775, r_shoulder_roll: -0.7549, r_elbow: 1.7574, l_hip_yaw: -0.1431,
    l_hip_roll: -0.0903, l_hip_pitch: 0.6474, l_knee: 0.5236, l_ankle_pitch: 0.1795, l_ankle_roll: 0.0556, r_hip_yaw: -0.1158, r_hip_roll: -0.0031, r_hip_pitch: 0.7714, r_knee: 0.6594, r_ankle_pitch: 0.1901,
    r_ankle_roll: -0.0358}
- beat: 14.875
  pose: {head_pan: 0.1081, head_tilt: -0.1262, l_shoulder_pitch: -0.0601, l_shoulder_roll: 1.4485, l_elbow: 1.6303, r_shoulder_pitch: -0.2753, r_shoulder_roll: -0.8359, r_elbow: 1.6765, l_hip_yaw: -0.1982,
    l_hip_roll: -0.0393, l_hip_pitch: 0.674, l_knee: 0.5309, l_ankle_pitch: 0.1687, l_ankle_roll: 0.0391, r_hip_yaw: -0.171, r_hip_roll: 0.045, r_hip_pitch: 0.7622, r_knee: 0.64, r_ankle_pitch: 0.1895,
    r_ankle_roll: -0.0495}
- beat: 15
  pose: {head_pan: 0.1179, head_tilt: -0.1602, l_shoulder_pitch: -0.1816, l_shoulder_roll: 1.4284, l_elbow: 1.617, r_shoulder_pitch: -0.409, r_shoulder_roll: -0.8393, r_elbow: 1.668, l_hip_yaw: -0.2532,
    l_hip_roll: 0.0038, l_hip_pitch: 0.6797, l_knee: 0.538, l_ankle_pitch: 0.1663, l_ankle_roll: 0.0236, r_hip_yaw: -0.2275, r_hip_roll: 0.0841, r_hip_pitch: 0.7393, r_knee: 0.6336, r_ankle_pitch: 0.2033,
    r_ankle_roll: -0.0607}
- beat: 15.125
  pose: {head_pan: 0.1184, head_tilt: -0.1904, l_shoulder_pitch: -0.3292, l_shoulder_roll: 1.4172, l_elbow: 1.5891, r_shoulder_pitch: -0.5161, r_shoulder_roll: -0.8282, r_elbow: 1.7099, l_hip_yaw: -0.2993,
    l_hip_roll: 0.0257, l_hip_pitch: 0.6661, l_knee: 0.5426, l_ankle_pitch: 0.1699, l_ankle_roll: 0.0148, r_hip_yaw: -0.276, r_hip_roll: 0.1023, r_hip_pitch: 0.7099, r_knee: 0.6414, r_ankle_pitch: 0.2263,
    r_ankle_roll: -0.0653}
- beat: 15.25
  pose: {head_pan: 0.108, head_tilt: -0.201, l_shoulder_pitch: -0.4802, l_shoulder_roll: 1.4625, l_elbow: 1.6378, r_shoulder_pitch: -0.5307, r_shoulder_roll: -0.8702, r_elbow: 1.7382, l_hip_yaw: -0.3236,
    l_hip_roll: 0.0281, l_hip_pitch: 0.6411, l_knee: 0.5513, l_ankle_pitch: 0.1807, l_ankle_roll: 0.0137, r_hip_yaw: -0.3027, r_hip_roll: 0.1029, r_hip_pitch: 0.6767, r_knee: 0.6512, r_ankle_pitch: 0.2464,
    r_ankle_roll: -0.0639}
- beat: 15.375
  pose: {head_pan: 0.1003, head_tilt: -0.1984, l_shoulder_pitch: -0.6312, l_shoulder_roll: 1.4924, l_elbow: 1.6959, r_shoulder_pitch: -0.4791, r_shoulder_roll: -0.9035, r_elbow: 1.7596, l_hip_yaw: -0.3335,
    l_hip_roll: 0.0228, l_hip_pitch: 0.6226, l_knee: 0.5564, l_ankle_pitch: 0.1886, l_ankle_roll: 0.0157, r_hip_yaw: -0.3141, r_hip_roll: 0.0969, r_hip_pitch: 0.6565, r_knee: 0.6595, r_ankle_pitch: 0.259,
    r_ankle_roll: -0.0609}
- beat: 15.5
  pose: {head_pan: 0.1013, head_tilt: -0.193, l_shoulder_pitch: -0.782, l_shoulder_roll: 1.4584, l_elbow: 1.6718, r_shoulder_pitch: -0.4383, r_shoulder_roll: -0.9017, r_elbow: 1.7827, l_hip_yaw: -0.3373,
    l_hip_roll: 0.0042, l_hip_pitch: 0.622, l_knee: 0.5411, l_ankle_pitch: 0.1801, l_ankle_roll: 0.022, r_hip_yaw: -0.3176, r_hip_roll: 0.0779, r_hip_pitch: 0.6733, r_knee: 0.6775, r_ankle_pitch: 0.2658,
    r_ankle_roll: -0.0544}
- beat: 15.625
  pose: {head_pan: 0.1002, head_tilt: -0.1843, l_shoulder_pitch: -0.9288, l_shoulder_roll: 1.3985, l_elbow: 1.5734, r_shoulder_pitch: -0.4284, r_shoulder_roll: -0.9026, r_elbow: 1.7861, l_hip_yaw: -0.3327,
    l_hip_roll: -0.0309, l_hip_pitch: 0.638, l_knee: 0.5066, l_ankle_pitch: 0.1561, l_ankle_roll: 0.0341, r_hip_yaw: -0.3107, r_hip_roll: 0.0431, r_hip_pitch: 0.7275, r_knee: 0.7068, r_ankle_pitch: 0.2669,
    r_ankle_roll: -0.0432}
- beat: 15.75
  pose: {head_pan: 0.0811, head_tilt: -0.1639, l_shoulder_pitch: -1.0431, l_shoulder_roll: 1.4005, l_elbow: 1.506, r_shoulder_pitch: -0.4041, r_shoulder_roll: -0.9021, r_elbow: 1.7617, l_hip_yaw: -0.3128,
    l_hip_roll: -0.0549, l_hip_pitch: 0.6663, l_knee: 0.4809, l_ankle_pitch: 0.1344, l_ankle_roll: 0.0428, r_hip_yaw: -0.2877, r_hip_roll: 0.0207, r_hip_pitch: 0.7851, r_knee: 0.7188, r_ankle_pitch: 0.2529,
    r_ankle_roll: -0.0369}
- beat: 15.875
  pose: {head_pan: 0.0624, head_tilt: -0.1409, l_shoulder_pitch: -1.0723, l_shoulder_roll: 1.4368, l_elbow: 1.522, r_shoulder_pitch: -0.3738, r_shoulder_roll: -0.859, r_elbow: 1.7401, l_hip_yaw: -0.2883,
    l_hip_roll: -0.0568, l_hip_pitch: 0.6964, l_knee: 0.4719, l_ankle_pitch: 0.1218, l_ankle_roll: 0.0439, r_hip_yaw: -0.2603, r_hip_roll: 0.0206, r_hip_pitch: 0.8236, r_knee: 0.7074, r_ankle_pitch: 0.2296,
    r_ankle_roll: -0.0385}
- beat: 16
  pose: {head_pan: 0.066, head_tilt: -0.1271, l_shoulder_pitch: -1.0193, l_shoulder_roll: 1.4371, l_elbow: 1.5617, r_shoulder_pitch: -0.3754, r_shoulder_roll: -0.7822, r_elbow: 1.7407, l_hip_yaw: -0.2724,
    l_hip_roll: -0.0526, l_hip_pitch: 0.7189, l_knee: 0.4673, l_ankle_pitch: 0.1139, l_ankle_roll: 0.0425, r_hip_yaw: -0.2423, r_hip_roll: 0.0259, r_hip_pitch: 0.8476, r_knee: 0.6942, r_ankle_pitch: 0.2117,
    r_ankle_roll: -0.0416}
