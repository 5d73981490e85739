# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_105_108
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 105-108, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0858, head_tilt: -0.1477, l_shoulder_pitch: 0.9028, l_shoulder_roll: 0.1061, l_elbow: 1.4917, r_shoulder_pitch: 1.4889, r_shoulder_roll: 0.1143, r_elbow: 1.0085, l_hip_yaw: 0.3841,
    l_hip_roll: -0.0555, l_hip_pitch: 0.2746, l_knee: 0.755, l_ankle_pitch: 0.5764, l_ankle_roll: 0.0492, r_hip_yaw: 0.391, r_hip_roll: 0.0161, r_hip_pitch: 0.668, r_knee: 0.5627, r_ankle_pitch: -0.0094,
    r_ankle_roll: -0.0227}
- beat: 0.125
  pose: {head_pan: -0.0867, head_tilt: -0.1489, l_shoulder_pitch: 0.9082, l_shoulder_roll: 0.1055, l_elbow: 1.493, r_shoulder_pitch: 1.493, r_shoulder_roll: 0.1132, r_elbow: 1.0114, l_hip_yaw: 0.388, l_hip_roll: -0.0502,
    l_hip_pitch: 0.2764, l_knee: 0.7598, l_ankle_pitch: 0.5796, l_ankle_roll: 0.0473, r_hip_yaw: 0.3949, r_hip_roll: 0.0209, r_hip_pitch: 0.6671, r_knee: 0.5596, r_ankle_pitch: -0.0114, r_ankle_roll: -0.0242}
- beat: 0.25
  pose: {head_pan: -0.0875, head_tilt: -0.1502, l_shoulder_pitch: 0.9099, l_shoulder_roll: 0.1039, l_elbow: 1.4943, r_shoulder_pitch: 1.4944, r_shoulder_roll: 0.111, r_elbow: 1.0146, l_hip_yaw: 0.3891,
    l_hip_roll: -0.0453, l_hip_pitch: 0.2768, l_knee: 0.7632, l_ankle_pitch: 0.5819, l_ankle_roll: 0.0456, r_hip_yaw: 0.3959, r_hip_roll: 0.0257, r_hip_pitch: 0.6653, r_knee: 0.558, r_ankle_pitch: -0.0118,
    r_ankle_roll: -0.0257}
- beat: 0.375
  pose: {head_pan: -0.0886, head_tilt: -0.1512, l_shoulder_pitch: 0.9078, l_shoulder_roll: 0.1015, l_elbow: 1.4959, r_shoulder_pitch: 1.4936, r_shoulder_roll: 0.1079, r_elbow: 1.0173, l_hip_yaw: 0.3872,
    l_hip_roll: -0.0407, l_hip_pitch: 0.2751, l_knee: 0.7649, l_ankle_pitch: 0.5835, l_ankle_roll: 0.0441, r_hip_yaw: 0.3939, r_hip_roll: 0.0306, r_hip_pitch: 0.6622, r_knee: 0.5582, r_ankle_pitch: -0.0104,
    r_ankle_roll: -0.0275}
- beat: 0.5
  pose: {head_pan: -0.09, head_tilt: -0.1518, l_shoulder_pitch: 0.9044, l_shoulder_roll: 0.0988, l_elbow: 1.497, r_shoulder_pitch: 1.4922, r_shoulder_roll: 0.1038, r_elbow: 1.02, l_hip_yaw: 0.3816, l_hip_roll: -0.0374,
    l_hip_pitch: 0.2705, l_knee: 0.7638, l_ankle_pitch: 0.5836, l_ankle_roll: 0.0432, r_hip_yaw: 0.3881, r_hip_roll: 0.0348, r_hip_pitch: 0.6578, r_knee: 0.5613, r_ankle_pitch: -0.0062, r_ankle_roll: -0.0293}
- beat: 0.625
  pose: {head_pan: -0.0916, head_tilt: -0.1518, l_shoulder_pitch: 0.9032, l_shoulder_roll: 0.0964, l_elbow: 1.497, r_shoulder_pitch: 1.4921, r_shoulder_roll: 0.0995, r_elbow: 1.0239, l_hip_yaw: 0.3719,
    l_hip_roll: -0.0373, l_hip_pitch: 0.263, l_knee: 0.7587, l_ankle_pitch: 0.5816, l_ankle_roll: 0.0434, r_hip_yaw: 0.3782, r_hip_roll: 0.0361, r_hip_pitch: 0.6528, r_knee: 0.5676, r_ankle_pitch: 0.0007,
    r_ankle_roll: -0.0303}
- beat: 0.75
  pose: {head_pan: -0.0932, head_tilt: -0.1519, l_shoulder_pitch: 0.9045, l_shoulder_roll: 0.0942, l_elbow: 1.4966, r_shoulder_pitch: 1.4941, r_shoulder_roll: 0.0967, r_elbow: 1.0277, l_hip_yaw: 0.3579,
    l_hip_roll: -0.043, l_hip_pitch: 0.2532, l_knee: 0.7485, l_ankle_pitch: 0.5763, l_ankle_roll: 0.0457, r_hip_yaw: 0.364, r_hip_roll: 0.0322, r_hip_pitch: 0.6487, r_knee: 0.578, r_ankle_pitch: 0.0103,
    r_ankle_roll: -0.0297}
- beat: 0.875
  pose: {head_pan: -0.0939, head_tilt: -0.1527, l_shoulder_pitch: 0.9056, l_shoulder_roll: 0.092, l_elbow: 1.4968, r_shoulder_pitch: 1.497, r_shoulder_roll: 0.096, r_elbow: 1.0306, l_hip_yaw: 0.3391, l_hip_roll: -0.0554,
    l_hip_pitch: 0.2424, l_knee: 0.7333, l_ankle_pitch: 0.5674, l_ankle_roll: 0.0503, r_hip_yaw: 0.345, r_hip_roll: 0.0221, r_hip_pitch: 0.6465, r_knee: 0.5923, r_ankle_pitch: 0.0223, r_ankle_roll: -0.0273}
- beat: 1
  pose: {head_pan: -0.0929, head_tilt: -0.1549, l_shoulder_pitch: 0.9021, l_shoulder_roll: 0.0911, l_elbow: 1.4992, r_shoulder_pitch: 1.498, r_shoulder_roll: 0.0973, r_elbow: 1.0333, l_hip_yaw: 0.3158,
    l_hip_roll: -0.0714, l_hip_pitch: 0.2327, l_knee: 0.7159, l_ankle_pitch: 0.5561, l_ankle_roll: 0.0562, r_hip_yaw: 0.3216, r_hip_roll: 0.0086, r_hip_pitch: 0.6458, r_knee: 0.6085, r_ankle_pitch: 0.0354,
    r_ankle_roll: -0.024}
- beat: 1.125
  pose: {head_pan: -0.0899, head_tilt: -0.1578, l_shoulder_pitch: 0.8901, l_shoulder_roll: 0.0924, l_elbow: 1.5054, r_shoulder_pitch: 1.4948, r_shoulder_roll: 0.1, r_elbow: 1.0364, l_hip_yaw: 0.2885, l_hip_roll: -0.0851,
    l_hip_pitch: 0.2264, l_knee: 0.701, l_ankle_pitch: 0.5448, l_ankle_roll: 0.0611, r_hip_yaw: 0.2943, r_hip_roll: -0.0024, r_hip_pitch: 0.6451, r_knee: 0.6231, r_ankle_pitch: 0.0479, r_ankle_roll: -0.0218}
- beat: 1.25
  pose: {head_pan: -0.0865, head_tilt: -0.1602, l_shoulder_pitch: 0.8716, l_shoulder_roll: 0.094, l_elbow: 1.5153, r_shoulder_pitch: 1.488, r_shoulder_roll: 0.1015, r_elbow: 1.041, l_hip_yaw: 0.2578, l_hip_roll: -0.0922,
    l_hip_pitch: 0.2254, l_knee: 0.6917, l_ankle_pitch: 0.5352, l_ankle_roll: 0.0637, r_hip_yaw: 0.2637, r_hip_roll: -0.0067, r_hip_pitch: 0.6429, r_knee: 0.6327, r_ankle_pitch: 0.0584, r_ankle_roll: -0.0221}
- beat: 1.375
  pose: {head_pan: -0.0839, head_tilt: -0.1619, l_shoulder_pitch: 0.8523, l_shoulder_roll: 0.0967, l_elbow: 1.5289, r_shoulder_pitch: 1.4817, r_shoulder_roll: 0.1007, r_elbow: 1.0465, l_hip_yaw: 0.2242,
    l_hip_roll: -0.0911, l_hip_pitch: 0.2308, l_knee: 0.6895, l_ankle_pitch: 0.528, l_ankle_roll: 0.0633, r_hip_yaw: 0.2303, r_hip_roll: -0.0027, r_hip_pitch: 0.6389, r_knee: 0.6353, r_ankle_pitch: 0.0654,
    r_ankle_roll: -0.0253}
- beat: 1.5
  pose: {head_pan: -0.0823, head_tilt: -0.1629, l_shoulder_pitch: 0.8371, l_shoulder_roll: 0.1011, l_elbow: 1.5446, r_shoulder_pitch: 1.4794, r_shoulder_roll: 0.1007, r_elbow: 1.049, l_hip_yaw: 0.1902,
    l_hip_roll: -0.0841, l_hip_pitch: 0.2412, l_knee: 0.6924, l_ankle_pitch: 0.5225, l_ankle_roll: 0.0607, r_hip_yaw: 0.1967, r_hip_roll: 0.0068, r_hip_pitch: 0.6343, r_knee: 0.6323, r_ankle_pitch: 0.0691,
    r_ankle_roll: -0.0304}
- beat: 1.625
  pose: {head_pan: -0.0814, head_tilt: -0.1639, l_shoulder_pitch: 0.8245, l_shoulder_roll: 0.105, l_elbow: 1.5632, r_shoulder_pitch: 1.4806, r_shoulder_roll: 0.1053, r_elbow: 1.0455, l_hip_yaw: 0.1579,
    l_hip_roll: -0.0725, l_hip_pitch: 0.2549, l_knee: 0.6995, l_ankle_pitch: 0.5189, l_ankle_roll: 0.0564, r_hip_yaw: 0.1648, r_hip_roll: 0.0205, r_hip_pitch: 0.6291, r_knee: 0.6251, r_ankle_pitch: 0.0702,
    r_ankle_roll: -0.0369}
- beat: 1.75
  pose: {head_pan: -0.0809, head_tilt: -0.1657, l_shoulder_pitch: 0.8129, l_shoulder_roll: 0.1063, l_elbow: 1.5842, r_shoulder_pitch: 1.4826, r_shoulder_roll: 0.1136, r_elbow: 1.0382, l_hip_yaw: 0.1283,
    l_hip_roll: -0.0582, l_hip_pitch: 0.2691, l_knee: 0.7087, l_ankle_pitch: 0.5169, l_ankle_roll: 0.051, r_hip_yaw: 0.1357, r_hip_roll: 0.0364, r_hip_pitch: 0.6233, r_knee: 0.6162, r_ankle_pitch: 0.0702,
    r_ankle_roll: -0.0439}
- beat: 1.875
  pose: {head_pan: -0.0811, head_tilt: -0.1679, l_shoulder_pitch: 0.8089, l_shoulder_roll: 0.1046, l_elbow: 1.6009, r_shoulder_pitch: 1.4852, r_shoulder_roll: 0.1245, r_elbow: 1.0304, l_hip_yaw: 0.1037,
    l_hip_roll: -0.0418, l_hip_pitch: 0.2831, l_knee: 0.7201, l_ankle_pitch: 0.5169, l_ankle_roll: 0.0448, r_hip_yaw: 0.1113, r_hip_roll: 0.0538, r_hip_pitch: 0.6174, r_knee: 0.6062, r_ankle_pitch: 0.0688,
    r_ankle_roll: -0.0511}
- beat: 2
  pose: {head_pan: -0.0815, head_tilt: -0.1694, l_shoulder_pitch: 0.8128, l_shoulder_roll: 0.1028, l_elbow: 1.6108, r_shoulder_pitch: 1.4901, r_shoulder_roll: 0.1378, r_elbow: 1.0231, l_hip_yaw: 0.0849,
    l_hip_roll: -0.0253, l_hip_pitch: 0.2972, l_knee: 0.7326, l_ankle_pitch: 0.5183, l_ankle_roll: 0.0386, r_hip_yaw: 0.0929, r_hip_roll: 0.0709, r_hip_pitch: 0.6127, r_knee: 0.5953, r_ankle_pitch: 0.0657,
    r_ankle_roll: -0.0579}
- beat: 2.125
  pose: {head_pan: -0.0818, head_tilt: -0.1698, l_shoulder_pitch: 0.8198, l_shoulder_roll: 0.1042, l_elbow: 1.6182, r_shoulder_pitch: 1.4977, r_shoulder_roll: 0.1523, r_elbow: 1.0165, l_hip_yaw: 0.0743,
    l_hip_roll: -0.0113, l_hip_pitch: 0.3103, l_knee: 0.7443, l_ankle_pitch: 0.5205, l_ankle_roll: 0.0332, r_hip_yaw: 0.0827, r_hip_roll: 0.0851, r_hip_pitch: 0.6106, r_knee: 0.585, r_ankle_pitch: 0.0612,
    r_ankle_roll: -0.0635}
- beat: 2.25
  pose: {head_pan: -0.0823, head_tilt: -0.17, l_shoulder_pitch: 0.8244, l_shoulder_roll: 0.109, l_elbow: 1.6271, r_shoulder_pitch: 1.5046, r_shoulder_roll: 0.1635, r_elbow: 1.0117, l_hip_yaw: 0.0695, l_hip_roll: -0.0011,
    l_hip_pitch: 0.3202, l_knee: 0.7533, l_ankle_pitch: 0.5226, l_ankle_roll: 0.0293, r_hip_yaw: 0.0781, r_hip_roll: 0.0953, r_hip_pitch: 0.6101, r_knee: 0.5771, r_ankle_pitch: 0.057, r_ankle_roll: -0.0675}
- beat: 2.375
  pose: {head_pan: -0.0831, head_tilt: -0.1713, l_shoulder_pitch: 0.8242, l_shoulder_roll: 0.1149, l_elbow: 1.6344, r_shoulder_pitch: 1.5072, r_shoulder_roll: 0.1702, r_elbow: 1.0075, l_hip_yaw: 0.0698,
    l_hip_roll: 0.0041, l_hip_pitch: 0.3236, l_knee: 0.758, l_ankle_pitch: 0.5248, l_ankle_roll: 0.0272, r_hip_yaw: 0.0786, r_hip_roll: 0.1004, r_hip_pitch: 0.6094, r_knee: 0.5737, r_ankle_pitch: 0.055,
    r_ankle_roll: -0.0695}
- beat: 2.5
  pose: {head_pan: -0.084, head_tilt: -0.1733, l_shoulder_pitch: 0.8194, l_shoulder_roll: 0.1184, l_elbow: 1.6377, r_shoulder_pitch: 1.5056, r_shoulder_roll: 0.1754, r_elbow: 1.0013, l_hip_yaw: 0.0742,
    l_hip_roll: 0.0048, l_hip_pitch: 0.3194, l_knee: 0.7583, l_ankle_pitch: 0.5269, l_ankle_roll: 0.0269, r_hip_yaw: 0.0827, r_hip_roll: 0.101, r_hip_pitch: 0.6074, r_knee: 0.575, r_ankle_pitch: 0.0561,
    r_ankle_roll: -0.0697}
- beat: 2.625
  pose: {head_pan: -0.0846, head_tilt: -0.1754, l_shoulder_pitch: 0.8105, l_shoulder_roll: 0.1188, l_elbow: 1.638, r_shoulder_pitch: 1.4999, r_shoulder_roll: 0.1812, r_elbow: 0.9947, l_hip_yaw: 0.0829,
    l_hip_roll: 0.0016, l_hip_pitch: 0.3083, l_knee: 0.7545, l_ankle_pitch: 0.5292, l_ankle_roll: 0.028, r_hip_yaw: 0.0909, r_hip_roll: 0.0977, r_hip_pitch: 0.6043, r_knee: 0.5805, r_ankle_pitch: 0.0597,
    r_ankle_roll: -0.0684}
- beat: 2.75
  pose: {head_pan: -0.0846, head_tilt: -0.1771, l_shoulder_pitch: 0.8005, l_shoulder_roll: 0.1198, l_elbow: 1.639, r_shoulder_pitch: 1.4908, r_shoulder_roll: 0.1867, r_elbow: 0.9922, l_hip_yaw: 0.0955,
    l_hip_roll: -0.0033, l_hip_pitch: 0.2949, l_knee: 0.7493, l_ankle_pitch: 0.5318, l_ankle_roll: 0.0298, r_hip_yaw: 0.1029, r_hip_roll: 0.0925, r_hip_pitch: 0.6015, r_knee: 0.5873, r_ankle_pitch: 0.0635,
    r_ankle_roll: -0.0663}
- beat: 2.875
  pose: {head_pan: -0.0836, head_tilt: -0.1784, l_shoulder_pitch: 0.7909, l_shoulder_roll: 0.1237, l_elbow: 1.6426, r_shoulder_pitch: 1.4816, r_shoulder_roll: 0.1908, r_elbow: 0.9931, l_hip_yaw: 0.1117,
    l_hip_roll: -0.0091, l_hip_pitch: 0.283, l_knee: 0.7441, l_ankle_pitch: 0.5344, l_ankle_roll: 0.0319, r_hip_yaw: 0.1187, r_hip_roll: 0.0862, r_hip_pitch: 0.6012, r_knee: 0.593, r_ankle_pitch: 0.0654,
    r_ankle_roll: -0.0636}
- beat: 3
  pose: {head_pan: -0.0819, head_tilt: -0.1791, l_shoulder_pitch: 0.7832, l_shoulder_roll: 0.1302, l_elbow: 1.6476, r_shoulder_pitch: 1.4763, r_shoulder_roll: 0.1945, r_elbow: 0.9928, l_hip_yaw: 0.1315,
    l_hip_roll: -0.0158, l_hip_pitch: 0.2743, l_knee: 0.7396, l_ankle_pitch: 0.5366, l_ankle_roll: 0.0343, r_hip_yaw: 0.1383, r_hip_roll: 0.0787, r_hip_pitch: 0.6039, r_knee: 0.5968, r_ankle_pitch: 0.0645,
    r_ankle_roll: -0.0605}
- beat: 3.125
  pose: {head_pan: -0.081, head_tilt: -0.1791, l_shoulder_pitch: 0.7799, l_shoulder_roll: 0.1379, l_elbow: 1.6517, r_shoulder_pitch: 1.477, r_shoulder_roll: 0.1978, r_elbow: 0.9896, l_hip_yaw: 0.1538, l_hip_roll: -0.0217,
    l_hip_pitch: 0.2693, l_knee: 0.7369, l_ankle_pitch: 0.5392, l_ankle_roll: 0.0364, r_hip_yaw: 0.1606, r_hip_roll: 0.0717, r_hip_pitch: 0.6088, r_knee: 0.5978, r_ankle_pitch: 0.0608, r_ankle_roll: -0.0573}
- beat: 3.25
  pose: {head_pan: -0.0815, head_tilt: -0.1786, l_shoulder_pitch: 0.7805, l_shoulder_roll: 0.1432, l_elbow: 1.6534, r_shoulder_pitch: 1.4825, r_shoulder_roll: 0.1995, r_elbow: 0.9851, l_hip_yaw: 0.1762,
    l_hip_roll: -0.0263, l_hip_pitch: 0.2669, l_knee: 0.7359, l_ankle_pitch: 0.542, l_ankle_roll: 0.038, r_hip_yaw: 0.183, r_hip_roll: 0.0659, r_hip_pitch: 0.6144, r_knee: 0.5969, r_ankle_pitch: 0.0556,
    r_ankle_roll: -0.0545}
- beat: 3.375
  pose: {head_pan: -0.0826, head_tilt: -0.1781, l_shoulder_pitch: 0.7817, l_shoulder_roll: 0.1439, l_elbow: 1.6537, r_shoulder_pitch: 1.4892, r_shoulder_roll: 0.2, r_elbow: 0.982, l_hip_yaw: 0.1962, l_hip_roll: -0.0299,
    l_hip_pitch: 0.2647, l_knee: 0.7354, l_ankle_pitch: 0.5448, l_ankle_roll: 0.0393, r_hip_yaw: 0.2029, r_hip_roll: 0.061, r_hip_pitch: 0.6191, r_knee: 0.5959, r_ankle_pitch: 0.051, r_ankle_roll: -0.0519}
- beat: 3.5
  pose: {head_pan: -0.0839, head_tilt: -0.1772, l_shoulder_pitch: 0.782, l_shoulder_roll: 0.1412, l_elbow: 1.6545, r_shoulder_pitch: 1.4933, r_shoulder_roll: 0.2, r_elbow: 0.9819, l_hip_yaw: 0.2122, l_hip_roll: -0.0325,
    l_hip_pitch: 0.2628, l_knee: 0.7353, l_ankle_pitch: 0.5473, l_ankle_roll: 0.0402, r_hip_yaw: 0.219, r_hip_roll: 0.0574, r_hip_pitch: 0.6226, r_knee: 0.595, r_ankle_pitch: 0.0473, r_ankle_roll: -0.0498}
- beat: 3.625
  pose: {head_pan: -0.0851, head_tilt: -0.1762, l_shoulder_pitch: 0.7812, l_shoulder_roll: 0.1382, l_elbow: 1.6567, r_shoulder_pitch: 1.4947, r_shoulder_roll: 0.1998, r_elbow: 0.9836, l_hip_yaw: 0.2239,
    l_hip_roll: -0.0336, l_hip_pitch: 0.2624, l_knee: 0.736, l_ankle_pitch: 0.5493, l_ankle_roll: 0.0407, r_hip_yaw: 0.2307, r_hip_roll: 0.0553, r_hip_pitch: 0.6252, r_knee: 0.5935, r_ankle_pitch: 0.0441,
    r_ankle_roll: -0.0485}
- beat: 3.75
  pose: {head_pan: -0.086, head_tilt: -0.1753, l_shoulder_pitch: 0.7792, l_shoulder_roll: 0.1359, l_elbow: 1.6599, r_shoulder_pitch: 1.4945, r_shoulder_roll: 0.199, r_elbow: 0.9858, l_hip_yaw: 0.2295, l_hip_roll: -0.0337,
    l_hip_pitch: 0.2641, l_knee: 0.7374, l_ankle_pitch: 0.5504, l_ankle_roll: 0.0408, r_hip_yaw: 0.2363, r_hip_roll: 0.0548, r_hip_pitch: 0.6272, r_knee: 0.5915, r_ankle_pitch: 0.0415, r_ankle_roll: -0.048}
- beat: 3.875
  pose: {head_pan: -0.0867, head_tilt: -0.1744, l_shoulder_pitch: 0.776, l_shoulder_roll: 0.1339, l_elbow: 1.6632, r_shoulder_pitch: 1.4935, r_shoulder_roll: 0.198, r_elbow: 0.9879, l_hip_yaw: 0.2291, l_hip_roll: -0.0334,
    l_hip_pitch: 0.267, l_knee: 0.7385, l_ankle_pitch: 0.5502, l_ankle_roll: 0.0407, r_hip_yaw: 0.236, r_hip_roll: 0.0551, r_hip_pitch: 0.6284, r_knee: 0.5897, r_ankle_pitch: 0.04, r_ankle_roll: -0.0481}
- beat: 4
  pose: {head_pan: -0.0876, head_tilt: -0.1733, l_shoulder_pitch: 0.7693, l_shoulder_roll: 0.1314, l_elbow: 1.6677, r_shoulder_pitch: 1.4907, r_shoulder_roll: 0.1978, r_elbow: 0.9903, l_hip_yaw: 0.2212,
    l_hip_roll: -0.033, l_hip_pitch: 0.2699, l_knee: 0.7386, l_ankle_pitch: 0.5484, l_ankle_roll: 0.0406, r_hip_yaw: 0.2283, r_hip_roll: 0.0561, r_hip_pitch: 0.6282, r_knee: 0.5892, r_ankle_pitch: 0.0408,
    r_ankle_roll: -0.0488}
- beat: 4.125
  pose: {head_pan: -0.0884, head_tilt: -0.1725, l_shoulder_pitch: 0.7565, l_shoulder_roll: 0.1271, l_elbow: 1.6749, r_shoulder_pitch: 1.486, r_shoulder_roll: 0.1986, r_elbow: 0.9942, l_hip_yaw: 0.2071,
    l_hip_roll: -0.0322, l_hip_pitch: 0.2717, l_knee: 0.7376, l_ankle_pitch: 0.5455, l_ankle_roll: 0.0404, r_hip_yaw: 0.2143, r_hip_roll: 0.0579, r_hip_pitch: 0.6262, r_knee: 0.5904, r_ankle_pitch: 0.0441,
    r_ankle_roll: -0.05}
- beat: 4.25
  pose: {head_pan: -0.0885, head_tilt: -0.1722, l_shoulder_pitch: 0.7328, l_shoulder_roll: 0.1183, l_elbow: 1.6858, r_shoulder_pitch: 1.4784, r_shoulder_roll: 0.1994, r_elbow: 0.9991, l_hip_yaw: 0.1851,
    l_hip_roll: -0.0305, l_hip_pitch: 0.27, l_knee: 0.7349, l_ankle_pitch: 0.5419, l_ankle_roll: 0.0398, r_hip_yaw: 0.1922, r_hip_roll: 0.0611, r_hip_pitch: 0.6202, r_knee: 0.5949, r_ankle_pitch: 0.0518,
    r_ankle_roll: -0.052}
- beat: 4.375
  pose: {head_pan: -0.088, head_tilt: -0.1724, l_shoulder_pitch: 0.702, l_shoulder_roll: 0.107, l_elbow: 1.6999, r_shoulder_pitch: 1.4674, r_shoulder_roll: 0.1998, r_elbow: 1.0033, l_hip_yaw: 0.157, l_hip_roll: -0.0276,
    l_hip_pitch: 0.2637, l_knee: 0.731, l_ankle_pitch: 0.5384, l_ankle_roll: 0.0388, r_hip_yaw: 0.1636, r_hip_roll: 0.0656, r_hip_pitch: 0.6098, r_knee: 0.6026, r_ankle_pitch: 0.0641, r_ankle_roll: -0.0547}
- beat: 4.5
  pose: {head_pan: -0.0871, head_tilt: -0.1724, l_shoulder_pitch: 0.6704, l_shoulder_roll: 0.0984, l_elbow: 1.7175, r_shoulder_pitch: 1.4526, r_shoulder_roll: 0.2, r_elbow: 1.007, l_hip_yaw: 0.1227, l_hip_roll: -0.0237,
    l_hip_pitch: 0.2535, l_knee: 0.7264, l_ankle_pitch: 0.535, l_ankle_roll: 0.0372, r_hip_yaw: 0.1286, r_hip_roll: 0.0712, r_hip_pitch: 0.595, r_knee: 0.6132, r_ankle_pitch: 0.0805, r_ankle_roll: -0.0578}
- beat: 4.625
  pose: {head_pan: -0.0862, head_tilt: -0.172, l_shoulder_pitch: 0.6442, l_shoulder_roll: 0.094, l_elbow: 1.7379, r_shoulder_pitch: 1.4371, r_shoulder_roll: 0.2, r_elbow: 1.0126, l_hip_yaw: 0.0848, l_hip_roll: -0.0198,
    l_hip_pitch: 0.2446, l_knee: 0.7223, l_ankle_pitch: 0.5311, l_ankle_roll: 0.0355, r_hip_yaw: 0.09, r_hip_roll: 0.0765, r_hip_pitch: 0.5797, r_knee: 0.6234, r_ankle_pitch: 0.0972, r_ankle_roll: -0.0609}
- beat: 4.75
  pose: {head_pan: -0.0855, head_tilt: -0.172, l_shoulder_pitch: 0.6248, l_shoulder_roll: 0.0917, l_elbow: 1.7623, r_shoulder_pitch: 1.4278, r_shoulder_roll: 0.2, r_elbow: 1.0226, l_hip_yaw: 0.0463, l_hip_roll: -0.0169,
    l_hip_pitch: 0.2421, l_knee: 0.7193, l_ankle_pitch: 0.5257, l_ankle_roll: 0.0339, r_hip_yaw: 0.0511, r_hip_roll: 0.0802, r_hip_pitch: 0.5683, r_knee: 0.6303, r_ankle_pitch: 0.1106, r_ankle_roll: -0.0633}
- beat: 4.875
  pose: {head_pan: -0.0856, head_tilt: -0.1723, l_shoulder_pitch: 0.6094, l_shoulder_roll: 0.0886, l_elbow: 1.7894, r_shoulder_pitch: 1.4279, r_shoulder_roll: 0.2, r_elbow: 1.0352, l_hip_yaw: 0.0096, l_hip_roll: -0.0136,
    l_hip_pitch: 0.2463, l_knee: 0.7182, l_ankle_pitch: 0.5196, l_ankle_roll: 0.0322, r_hip_yaw: 0.0143, r_hip_roll: 0.0838, r_hip_pitch: 0.5611, r_knee: 0.6328, r_ankle_pitch: 0.1195, r_ankle_roll: -0.0653}
- beat: 5
  pose: {head_pan: -0.0866, head_tilt: -0.1722, l_shoulder_pitch: 0.5992, l_shoulder_roll: 0.085, l_elbow: 1.8148, r_shoulder_pitch: 1.434, r_shoulder_roll: 0.2, r_elbow: 1.0462, l_hip_yaw: -0.0242, l_hip_roll: -0.0073,
    l_hip_pitch: 0.256, l_knee: 0.7203, l_ankle_pitch: 0.514, l_ankle_roll: 0.0293, r_hip_yaw: -0.0193, r_hip_roll: 0.0899, r_hip_pitch: 0.5563, r_knee: 0.6306, r_ankle_pitch: 0.1242, r_ankle_roll: -0.068}
- beat: 5.125
  pose: {head_pan: -0.0881, head_tilt: -0.1715, l_shoulder_pitch: 0.5922, l_shoulder_roll: 0.0835, l_elbow: 1.8376, r_shoulder_pitch: 1.4402, r_shoulder_roll: 0.2, r_elbow: 1.055, l_hip_yaw: -0.0537, l_hip_roll: 0.0015,
    l_hip_pitch: 0.2689, l_knee: 0.7248, l_ankle_pitch: 0.5095, l_ankle_roll: 0.0255, r_hip_yaw: -0.0485, r_hip_roll: 0.0981, r_hip_pitch: 0.5535, r_knee: 0.6251, r_ankle_pitch: 0.1255, r_ankle_roll: -0.0713}
- beat: 5.25
  pose: {head_pan: -0.0892, head_tilt: -0.1708, l_shoulder_pitch: 0.5815, l_shoulder_roll: 0.0866, l_elbow: 1.8593, r_shoulder_pitch: 1.4437, r_shoulder_roll: 0.2, r_elbow: 1.0629, l_hip_yaw: -0.0769, l_hip_roll: 0.0101,
    l_hip_pitch: 0.282, l_knee: 0.7294, l_ankle_pitch: 0.5057, l_ankle_roll: 0.0218, r_hip_yaw: -0.0713, r_hip_roll: 0.106, r_hip_pitch: 0.5526, r_knee: 0.6189, r_ankle_pitch: 0.1249, r_ankle_roll: -0.0742}
- beat: 5.375
  pose: {head_pan: -0.0897, head_tilt: -0.1717, l_shoulder_pitch: 0.5648, l_shoulder_roll: 0.0944, l_elbow: 1.8816, r_shoulder_pitch: 1.443, r_shoulder_roll: 0.2, r_elbow: 1.0723, l_hip_yaw: -0.0938, l_hip_roll: 0.0164,
    l_hip_pitch: 0.2922, l_knee: 0.7325, l_ankle_pitch: 0.5027, l_ankle_roll: 0.0191, r_hip_yaw: -0.0878, r_hip_roll: 0.1117, r_hip_pitch: 0.5527, r_knee: 0.6143, r_ankle_pitch: 0.1244, r_ankle_roll: -0.0764}
- beat: 5.5
  pose: {head_pan: -0.0901, head_tilt: -0.174, l_shoulder_pitch: 0.5445, l_shoulder_roll: 0.1035, l_elbow: 1.9058, r_shoulder_pitch: 1.438, r_shoulder_roll: 0.2, r_elbow: 1.0865, l_hip_yaw: -0.1061, l_hip_roll: 0.0195,
    l_hip_pitch: 0.2978, l_knee: 0.7331, l_ankle_pitch: 0.5001, l_ankle_roll: 0.0175, r_hip_yaw: -0.0999, r_hip_roll: 0.1143, r_hip_pitch: 0.5526, r_knee: 0.6127, r_ankle_pitch: 0.1252, r_ankle_roll: -0.0774}
- beat: 5.625
  pose: {head_pan: -0.0905, head_tilt: -0.1768, l_shoulder_pitch: 0.5243, l_shoulder_roll: 0.1095, l_elbow: 1.9302, r_shoulder_pitch: 1.4296, r_shoulder_roll: 0.2, r_elbow: 1.1056, l_hip_yaw: -0.1165, l_hip_roll: 0.0194,
    l_hip_pitch: 0.2986, l_knee: 0.7312, l_ankle_pitch: 0.4977, l_ankle_roll: 0.0172, r_hip_yaw: -0.1103, r_hip_roll: 0.1138, r_hip_pitch: 0.5516, r_knee: 0.6143, r_ankle_pitch: 0.1283, r_ankle_roll: -0.0773}
- beat: 5.75
  pose: {head_pan: -0.0906, head_tilt: -0.1791, l_shoulder_pitch: 0.508, l_shoulder_roll: 0.111, l_elbow: 1.9494, r_shoulder_pitch: 1.4198, r_shoulder_roll: 0.2, r_elbow: 1.1244, l_hip_yaw: -0.1285, l_hip_roll: 0.019,
    l_hip_pitch: 0.2973, l_knee: 0.7288, l_ankle_pitch: 0.4955, l_ankle_roll: 0.017, r_hip_yaw: -0.1225, r_hip_roll: 0.1128, r_hip_pitch: 0.5486, r_knee: 0.6173, r_ankle_pitch: 0.133, r_ankle_roll: -0.0769}
- beat: 5.875
  pose: {head_pan: -0.0903, head_tilt: -0.18, l_shoulder_pitch: 0.4975, l_shoulder_roll: 0.1101, l_elbow: 1.9589, r_shoulder_pitch: 1.4106, r_shoulder_roll: 0.2, r_elbow: 1.1353, l_hip_yaw: -0.1448, l_hip_roll: 0.0205,
    l_hip_pitch: 0.2959, l_knee: 0.7277, l_ankle_pitch: 0.4936, l_ankle_roll: 0.016, r_hip_yaw: -0.139, r_hip_roll: 0.1135, r_hip_pitch: 0.5434, r_knee: 0.62, r_ankle_pitch: 0.1388, r_ankle_roll: -0.0771}
- beat: 6
  pose: {head_pan: -0.0896, head_tilt: -0.1795, l_shoulder_pitch: 0.4908, l_shoulder_roll: 0.1081, l_elbow: 1.9615, r_shoulder_pitch: 1.4043, r_shoulder_roll: 0.2, r_elbow: 1.1368, l_hip_yaw: -0.1649, l_hip_roll: 0.0235,
    l_hip_pitch: 0.2951, l_knee: 0.7273, l_ankle_pitch: 0.4915, l_ankle_roll: 0.0142, r_hip_yaw: -0.1594, r_hip_roll: 0.1152, r_hip_pitch: 0.5369, r_knee: 0.6225, r_ankle_pitch: 0.1452, r_ankle_roll: -0.0777}
- beat: 6.125
  pose: {head_pan: -0.0889, head_tilt: -0.1777, l_shoulder_pitch: 0.486, l_shoulder_roll: 0.105, l_elbow: 1.9611, r_shoulder_pitch: 1.4022, r_shoulder_roll: 0.2, r_elbow: 1.1328, l_hip_yaw: -0.1875, l_hip_roll: 0.0267,
    l_hip_pitch: 0.2949, l_knee: 0.727, l_ankle_pitch: 0.4888, l_ankle_roll: 0.0123, r_hip_yaw: -0.1823, r_hip_roll: 0.1169, r_hip_pitch: 0.5301, r_knee: 0.625, r_ankle_pitch: 0.1519, r_ankle_roll: -0.0781}
- beat: 6.25
  pose: {head_pan: -0.0886, head_tilt: -0.1761, l_shoulder_pitch: 0.4807, l_shoulder_roll: 0.1027, l_elbow: 1.9623, r_shoulder_pitch: 1.4013, r_shoulder_roll: 0.2, r_elbow: 1.1294, l_hip_yaw: -0.2091, l_hip_roll: 0.0287,
    l_hip_pitch: 0.2942, l_knee: 0.726, l_ankle_pitch: 0.4861, l_ankle_roll: 0.0107, r_hip_yaw: -0.2043, r_hip_roll: 0.1174, r_hip_pitch: 0.5239, r_knee: 0.628, r_ankle_pitch: 0.1588, r_ankle_roll: -0.0781}
- beat: 6.375
  pose: {head_pan: -0.0886, head_tilt: -0.1767, l_shoulder_pitch: 0.4737, l_shoulder_roll: 0.1029, l_elbow: 1.9668, r_shoulder_pitch: 1.401, r_shoulder_roll: 0.2, r_elbow: 1.1277, l_hip_yaw: -0.2257, l_hip_roll: 0.0282,
    l_hip_pitch: 0.2921, l_knee: 0.7237, l_ankle_pitch: 0.4835, l_ankle_roll: 0.0102, r_hip_yaw: -0.2211, r_hip_roll: 0.1157, r_hip_pitch: 0.5192, r_knee: 0.6319, r_ankle_pitch: 0.165, r_ankle_roll: -0.0774}
- beat: 6.5
  pose: {head_pan: -0.0887, head_tilt: -0.1791, l_shoulder_pitch: 0.4661, l_shoulder_roll: 0.1046, l_elbow: 1.9741, r_shoulder_pitch: 1.4026, r_shoulder_roll: 0.2, r_elbow: 1.1271, l_hip_yaw: -0.236, l_hip_roll: 0.0252,
    l_hip_pitch: 0.2895, l_knee: 0.7201, l_ankle_pitch: 0.481, l_ankle_roll: 0.0108, r_hip_yaw: -0.2316, r_hip_roll: 0.1119, r_hip_pitch: 0.517, r_knee: 0.6363, r_ankle_pitch: 0.17, r_ankle_roll: -0.076}
- beat: 6.625
  pose: {head_pan: -0.0887, head_tilt: -0.1822, l_shoulder_pitch: 0.4606, l_shoulder_roll: 0.1082, l_elbow: 1.984, r_shoulder_pitch: 1.4068, r_shoulder_roll: 0.2, r_elbow: 1.1274, l_hip_yaw: -0.2379, l_hip_roll: 0.0208,
    l_hip_pitch: 0.2864, l_knee: 0.7166, l_ankle_pitch: 0.4795, l_ankle_roll: 0.0123, r_hip_yaw: -0.2337, r_hip_roll: 0.1074, r_hip_pitch: 0.5169, r_knee: 0.6401, r_ankle_pitch: 0.1728, r_ankle_roll: -0.0745}
- beat: 6.75
  pose: {head_pan: -0.0889, head_tilt: -0.1847, l_shoulder_pitch: 0.4603, l_shoulder_roll: 0.1128, l_elbow: 1.9933, r_shoulder_pitch: 1.4112, r_shoulder_roll: 0.2, r_elbow: 1.1286, l_hip_yaw: -0.2344, l_hip_roll: 0.0177,
    l_hip_pitch: 0.2823, l_knee: 0.7149, l_ankle_pitch: 0.4802, l_ankle_roll: 0.0134, r_hip_yaw: -0.2302, r_hip_roll: 0.1047, r_hip_pitch: 0.5162, r_knee: 0.6425, r_ankle_pitch: 0.1742, r_ankle_roll: -0.0736}
- beat: 6.875
  pose: {head_pan: -0.0895, head_tilt: -0.1851, l_shoulder_pitch: 0.4671, l_shoulder_roll: 0.1138, l_elbow: 1.9987, r_shoulder_pitch: 1.4155, r_shoulder_roll: 0.2, r_elbow: 1.1298, l_hip_yaw: -0.2277, l_hip_roll: 0.0177,
    l_hip_pitch: 0.2786, l_knee: 0.716, l_ankle_pitch: 0.483, l_ankle_roll: 0.0137, r_hip_yaw: -0.2237, r_hip_roll: 0.1053, r_hip_pitch: 0.5145, r_knee: 0.6428, r_ankle_pitch: 0.1741, r_ankle_roll: -0.0739}
- beat: 7
  pose: {head_pan: -0.09, head_tilt: -0.1832, l_shoulder_pitch: 0.4761, l_shoulder_roll: 0.109, l_elbow: 2.0006, r_shoulder_pitch: 1.4213, r_shoulder_roll: 0.2, r_elbow: 1.1295, l_hip_yaw: -0.2196, l_hip_roll: 0.0188,
    l_hip_pitch: 0.2778, l_knee: 0.718, l_ankle_pitch: 0.4854, l_ankle_roll: 0.0137, r_hip_yaw: -0.2156, r_hip_roll: 0.107, r_hip_pitch: 0.5146, r_knee: 0.6412, r_ankle_pitch: 0.172, r_ankle_roll: -0.0745}
- beat: 7.125
  pose: {head_pan: -0.0897, head_tilt: -0.1801, l_shoulder_pitch: 0.4816, l_shoulder_roll: 0.1007, l_elbow: 1.9997, r_shoulder_pitch: 1.426, r_shoulder_roll: 0.2, r_elbow: 1.1266, l_hip_yaw: -0.2102, l_hip_roll: 0.0181,
    l_hip_pitch: 0.2803, l_knee: 0.7184, l_ankle_pitch: 0.4858, l_ankle_roll: 0.0145, r_hip_yaw: -0.2059, r_hip_roll: 0.107, r_hip_pitch: 0.5191, r_knee: 0.6389, r_ankle_pitch: 0.1677, r_ankle_roll: -0.0745}
- beat: 7.25
  pose: {head_pan: -0.089, head_tilt: -0.1777, l_shoulder_pitch: 0.4825, l_shoulder_roll: 0.0935, l_elbow: 1.9962, r_shoulder_pitch: 1.4265, r_shoulder_roll: 0.2, r_elbow: 1.122, l_hip_yaw: -0.1995, l_hip_roll: 0.0143,
    l_hip_pitch: 0.2838, l_knee: 0.7163, l_ankle_pitch: 0.4843, l_ankle_roll: 0.0163, r_hip_yaw: -0.1949, r_hip_roll: 0.104, r_hip_pitch: 0.5267, r_knee: 0.6377, r_ankle_pitch: 0.1629, r_ankle_roll: -0.0735}
- beat: 7.375
  pose: {head_pan: -0.0884, head_tilt: -0.1764, l_shoulder_pitch: 0.4817, l_shoulder_roll: 0.0907, l_elbow: 1.9908, r_shoulder_pitch: 1.4254, r_shoulder_roll: 0.2, r_elbow: 1.1172, l_hip_yaw: -0.1883, l_hip_roll: 0.0077,
    l_hip_pitch: 0.2871, l_knee: 0.7122, l_ankle_pitch: 0.4815, l_ankle_roll: 0.0191, r_hip_yaw: -0.1831, r_hip_roll: 0.0983, r_hip_pitch: 0.5361, r_knee: 0.6377, r_ankle_pitch: 0.1582, r_ankle_roll: -0.0716}
- beat: 7.5
  pose: {head_pan: -0.088, head_tilt: -0.1752, l_shoulder_pitch: 0.4832, l_shoulder_roll: 0.0915, l_elbow: 1.9853, r_shoulder_pitch: 1.4273, r_shoulder_roll: 0.2, r_elbow: 1.1133, l_hip_yaw: -0.1768, l_hip_roll: -0.0003,
    l_hip_pitch: 0.2903, l_knee: 0.7071, l_ankle_pitch: 0.4782, l_ankle_roll: 0.0223, r_hip_yaw: -0.1711, r_hip_roll: 0.0912, r_hip_pitch: 0.5463, r_knee: 0.6384, r_ankle_pitch: 0.1537, r_ankle_roll: -0.0693}
- beat: 7.625
  pose: {head_pan: -0.0875, head_tilt: -0.174, l_shoulder_pitch: 0.4881, l_shoulder_roll: 0.0926, l_elbow: 1.9817, r_shoulder_pitch: 1.4326, r_shoulder_roll: 0.2, r_elbow: 1.1114, l_hip_yaw: -0.1647, l_hip_roll: -0.0084,
    l_hip_pitch: 0.2925, l_knee: 0.7021, l_ankle_pitch: 0.4753, l_ankle_roll: 0.0256, r_hip_yaw: -0.1586, r_hip_roll: 0.0838, r_hip_pitch: 0.5559, r_knee: 0.6394, r_ankle_pitch: 0.1495, r_ankle_roll: -0.0668}
- beat: 7.75
  pose: {head_pan: -0.0871, head_tilt: -0.1734, l_shoulder_pitch: 0.494, l_shoulder_roll: 0.0925, l_elbow: 1.9815, r_shoulder_pitch: 1.439, r_shoulder_roll: 0.2, r_elbow: 1.112, l_hip_yaw: -0.1507, l_hip_roll: -0.016,
    l_hip_pitch: 0.2925, l_knee: 0.6979, l_ankle_pitch: 0.474, l_ankle_roll: 0.0288, r_hip_yaw: -0.1443, r_hip_roll: 0.0771, r_hip_pitch: 0.5637, r_knee: 0.6407, r_ankle_pitch: 0.1458, r_ankle_roll: -0.0645}
- beat: 7.875
  pose: {head_pan: -0.0869, head_tilt: -0.174, l_shoulder_pitch: 0.4984, l_shoulder_roll: 0.0923, l_elbow: 1.984, r_shoulder_pitch: 1.4442, r_shoulder_roll: 0.2, r_elbow: 1.1141, l_hip_yaw: -0.1341, l_hip_roll: -0.0223,
    l_hip_pitch: 0.2902, l_knee: 0.6952, l_ankle_pitch: 0.4748, l_ankle_roll: 0.0315, r_hip_yaw: -0.1276, r_hip_roll: 0.0717, r_hip_pitch: 0.5693, r_knee: 0.6419, r_ankle_pitch: 0.1425, r_ankle_roll: -0.0627}
- beat: 8
  pose: {head_pan: -0.0871, head_tilt: -0.1758, l_shoulder_pitch: 0.5014, l_shoulder_roll: 0.0928, l_elbow: 1.9869, r_shoulder_pitch: 1.4476, r_shoulder_roll: 0.2, r_elbow: 1.1156, l_hip_yaw: -0.1152, l_hip_roll: -0.0263,
    l_hip_pitch: 0.2858, l_knee: 0.6946, l_ankle_pitch: 0.478, l_ankle_roll: 0.0335, r_hip_yaw: -0.1086, r_hip_roll: 0.0686, r_hip_pitch: 0.5723, r_knee: 0.6423, r_ankle_pitch: 0.1394, r_ankle_roll: -0.0615}
- beat: 8.125
  pose: {head_pan: -0.0879, head_tilt: -0.1774, l_shoulder_pitch: 0.5047, l_shoulder_roll: 0.0939, l_elbow: 1.9885, r_shoulder_pitch: 1.4501, r_shoulder_roll: 0.2, r_elbow: 1.1156, l_hip_yaw: -0.0957, l_hip_roll: -0.0276,
    l_hip_pitch: 0.2809, l_knee: 0.6959, l_ankle_pitch: 0.4828, l_ankle_roll: 0.0346, r_hip_yaw: -0.0892, r_hip_roll: 0.068, r_hip_pitch: 0.5734, r_knee: 0.6416, r_ankle_pitch: 0.1361, r_ankle_roll: -0.0612}
- beat: 8.25
  pose: {head_pan: -0.0891, head_tilt: -0.1774, l_shoulder_pitch: 0.5093, l_shoulder_roll: 0.0958, l_elbow: 1.9886, r_shoulder_pitch: 1.4525, r_shoulder_roll: 0.2, r_elbow: 1.1146, l_hip_yaw: -0.0773, l_hip_roll: -0.0262,
    l_hip_pitch: 0.2768, l_knee: 0.6992, l_ankle_pitch: 0.4885, l_ankle_roll: 0.0347, r_hip_yaw: -0.0709, r_hip_roll: 0.0701, r_hip_pitch: 0.573, r_knee: 0.6394, r_ankle_pitch: 0.1325, r_ankle_roll: -0.0618}
- beat: 8.375
  pose: {head_pan: -0.0906, head_tilt: -0.1763, l_shoulder_pitch: 0.5152, l_shoulder_roll: 0.0985, l_elbow: 1.9877, r_shoulder_pitch: 1.4555, r_shoulder_roll: 0.2, r_elbow: 1.1133, l_hip_yaw: -0.0611, l_hip_roll: -0.023,
    l_hip_pitch: 0.2739, l_knee: 0.7035, l_ankle_pitch: 0.4941, l_ankle_roll: 0.034, r_hip_yaw: -0.0549, r_hip_roll: 0.0737, r_hip_pitch: 0.5722, r_knee: 0.6361, r_ankle_pitch: 0.1287, r_ankle_roll: -0.0629}
- beat: 8.5
  pose: {head_pan: -0.0919, head_tilt: -0.1746, l_shoulder_pitch: 0.5221, l_shoulder_roll: 0.1025, l_elbow: 1.986, r_shoulder_pitch: 1.4592, r_shoulder_roll: 0.2, r_elbow: 1.1121, l_hip_yaw: -0.0485, l_hip_roll: -0.0192,
    l_hip_pitch: 0.2728, l_knee: 0.7079, l_ankle_pitch: 0.4989, l_ankle_roll: 0.0329, r_hip_yaw: -0.0423, r_hip_roll: 0.0777, r_hip_pitch: 0.5715, r_knee: 0.6324, r_ankle_pitch: 0.1249, r_ankle_roll: -0.0642}
- beat: 8.625
  pose: {head_pan: -0.0927, head_tilt: -0.1731, l_shoulder_pitch: 0.5291, l_shoulder_roll: 0.1079, l_elbow: 1.9837, r_shoulder_pitch: 1.4625, r_shoulder_roll: 0.2, r_elbow: 1.1108, l_hip_yaw: -0.0388, l_hip_roll: -0.0165,
    l_hip_pitch: 0.2724, l_knee: 0.7111, l_ankle_pitch: 0.5023, l_ankle_roll: 0.0321, r_hip_yaw: -0.0326, r_hip_roll: 0.0806, r_hip_pitch: 0.5715, r_knee: 0.6295, r_ankle_pitch: 0.1219, r_ankle_roll: -0.0652}
- beat: 8.75
  pose: {head_pan: -0.0928, head_tilt: -0.1721, l_shoulder_pitch: 0.5358, l_shoulder_roll: 0.1143, l_elbow: 1.9812, r_shoulder_pitch: 1.4649, r_shoulder_roll: 0.2, r_elbow: 1.1097, l_hip_yaw: -0.0321, l_hip_roll: -0.0162,
    l_hip_pitch: 0.2715, l_knee: 0.7121, l_ankle_pitch: 0.504, l_ankle_roll: 0.0321, r_hip_yaw: -0.0259, r_hip_roll: 0.081, r_hip_pitch: 0.5721, r_knee: 0.6287, r_ankle_pitch: 0.1202, r_ankle_roll: -0.0653}
- beat: 8.875
  pose: {head_pan: -0.0926, head_tilt: -0.1711, l_shoulder_pitch: 0.5422, l_shoulder_roll: 0.1196, l_elbow: 1.9793, r_shoulder_pitch: 1.4675, r_shoulder_roll: 0.2, r_elbow: 1.1088, l_hip_yaw: -0.0267, l_hip_roll: -0.0182,
    l_hip_pitch: 0.2694, l_knee: 0.711, l_ankle_pitch: 0.5045, l_ankle_roll: 0.0329, r_hip_yaw: -0.0206, r_hip_roll: 0.0791, r_hip_pitch: 0.573, r_knee: 0.6298, r_ankle_pitch: 0.1199, r_ankle_roll: -0.0647}
- beat: 9
  pose: {head_pan: -0.0923, head_tilt: -0.1706, l_shoulder_pitch: 0.5489, l_shoulder_roll: 0.122, l_elbow: 1.9781, r_shoulder_pitch: 1.4708, r_shoulder_roll: 0.2, r_elbow: 1.1086, l_hip_yaw: -0.0221, l_hip_roll: -0.0226,
    l_hip_pitch: 0.2659, l_knee: 0.708, l_ankle_pitch: 0.5042, l_ankle_roll: 0.0345, r_hip_yaw: -0.016, r_hip_roll: 0.0748, r_hip_pitch: 0.5743, r_knee: 0.6329, r_ankle_pitch: 0.1208, r_ankle_roll: -0.0631}
- beat: 9.125
  pose: {head_pan: -0.092, head_tilt: -0.171, l_shoulder_pitch: 0.5552, l_shoulder_roll: 0.1237, l_elbow: 1.9774, r_shoulder_pitch: 1.4736, r_shoulder_roll: 0.2, r_elbow: 1.1092, l_hip_yaw: -0.0173, l_hip_roll: -0.0284,
    l_hip_pitch: 0.2617, l_knee: 0.7038, l_ankle_pitch: 0.5032, l_ankle_roll: 0.0366, r_hip_yaw: -0.0113, r_hip_roll: 0.0691, r_hip_pitch: 0.5762, r_knee: 0.6371, r_ankle_pitch: 0.1222, r_ankle_roll: -0.0611}
- beat: 9.25
  pose: {head_pan: -0.0913, head_tilt: -0.1725, l_shoulder_pitch: 0.5583, l_shoulder_roll: 0.1267, l_elbow: 1.9775, r_shoulder_pitch: 1.4743, r_shoulder_roll: 0.2, r_elbow: 1.1093, l_hip_yaw: -0.0114, l_hip_roll: -0.0352,
    l_hip_pitch: 0.2575, l_knee: 0.699, l_ankle_pitch: 0.502, l_ankle_roll: 0.039, r_hip_yaw: -0.0055, r_hip_roll: 0.0623, r_hip_pitch: 0.5789, r_knee: 0.6416, r_ankle_pitch: 0.1234, r_ankle_roll: -0.0587}
- beat: 9.375
  pose: {head_pan: -0.0908, head_tilt: -0.1741, l_shoulder_pitch: 0.558, l_shoulder_roll: 0.1299, l_elbow: 1.9786, r_shoulder_pitch: 1.4732, r_shoulder_roll: 0.2, r_elbow: 1.1092, l_hip_yaw: -0.0042, l_hip_roll: -0.0419,
    l_hip_pitch: 0.2556, l_knee: 0.6946, l_ankle_pitch: 0.5006, l_ankle_roll: 0.0414, r_hip_yaw: 0.0018, r_hip_roll: 0.0557, r_hip_pitch: 0.5833, r_knee: 0.6446, r_ankle_pitch: 0.1229, r_ankle_roll: -0.0563}
- beat: 9.5
  pose: {head_pan: -0.0909, head_tilt: -0.1748, l_shoulder_pitch: 0.557, l_shoulder_roll: 0.132, l_elbow: 1.9805, r_shoulder_pitch: 1.4734, r_shoulder_roll: 0.2, r_elbow: 1.1102, l_hip_yaw: 0.0037, l_hip_roll: -0.0463,
    l_hip_pitch: 0.2593, l_knee: 0.6927, l_ankle_pitch: 0.499, l_ankle_roll: 0.0431, r_hip_yaw: 0.0101, r_hip_roll: 0.0513, r_hip_pitch: 0.5902, r_knee: 0.6432, r_ankle_pitch: 0.1186, r_ankle_roll: -0.0547}
- beat: 9.625
  pose: {head_pan: -0.0918, head_tilt: -0.175, l_shoulder_pitch: 0.5575, l_shoulder_roll: 0.1342, l_elbow: 1.9815, r_shoulder_pitch: 1.4752, r_shoulder_roll: 0.2, r_elbow: 1.1117, l_hip_yaw: 0.0119, l_hip_roll: -0.0469,
    l_hip_pitch: 0.2682, l_knee: 0.6944, l_ankle_pitch: 0.498, l_ankle_roll: 0.0435, r_hip_yaw: 0.0189, r_hip_roll: 0.0506, r_hip_pitch: 0.598, r_knee: 0.6369, r_ankle_pitch: 0.1108, r_ankle_roll: -0.0543}
- beat: 9.75
  pose: {head_pan: -0.0933, head_tilt: -0.1758, l_shoulder_pitch: 0.559, l_shoulder_roll: 0.1379, l_elbow: 1.9801, r_shoulder_pitch: 1.4765, r_shoulder_roll: 0.2, r_elbow: 1.1124, l_hip_yaw: 0.0197, l_hip_roll: -0.0433,
    l_hip_pitch: 0.2791, l_knee: 0.6995, l_ankle_pitch: 0.4987, l_ankle_roll: 0.0423, r_hip_yaw: 0.0274, r_hip_roll: 0.0541, r_hip_pitch: 0.6043, r_knee: 0.6275, r_ankle_pitch: 0.1015, r_ankle_roll: -0.0554}
- beat: 9.875
  pose: {head_pan: -0.0947, head_tilt: -0.1766, l_shoulder_pitch: 0.5599, l_shoulder_roll: 0.1423, l_elbow: 1.977, r_shoulder_pitch: 1.4774, r_shoulder_roll: 0.2, r_elbow: 1.1124, l_hip_yaw: 0.0266, l_hip_roll: -0.037,
    l_hip_pitch: 0.2898, l_knee: 0.7069, l_ankle_pitch: 0.5008, l_ankle_roll: 0.0402, r_hip_yaw: 0.0348, r_hip_roll: 0.0603, r_hip_pitch: 0.6085, r_knee: 0.6172, r_ankle_pitch: 0.0926, r_ankle_roll: -0.0574}
- beat: 10
  pose: {head_pan: -0.0958, head_tilt: -0.1764, l_shoulder_pitch: 0.5612, l_shoulder_roll: 0.1465, l_elbow: 1.9735, r_shoulder_pitch: 1.4788, r_shoulder_roll: 0.2, r_elbow: 1.1123, l_hip_yaw: 0.0321, l_hip_roll: -0.0299,
    l_hip_pitch: 0.2997, l_knee: 0.7147, l_ankle_pitch: 0.5034, l_ankle_roll: 0.0378, r_hip_yaw: 0.0408, r_hip_roll: 0.0673, r_hip_pitch: 0.6113, r_knee: 0.6075, r_ankle_pitch: 0.0847, r_ankle_roll: -0.0598}
- beat: 10.125
  pose: {head_pan: -0.0964, head_tilt: -0.1751, l_shoulder_pitch: 0.5641, l_shoulder_roll: 0.1492, l_elbow: 1.9696, r_shoulder_pitch: 1.4805, r_shoulder_roll: 0.2, r_elbow: 1.1126, l_hip_yaw: 0.036, l_hip_roll: -0.0234,
    l_hip_pitch: 0.3082, l_knee: 0.7218, l_ankle_pitch: 0.5057, l_ankle_roll: 0.0356, r_hip_yaw: 0.045, r_hip_roll: 0.0737, r_hip_pitch: 0.6134, r_knee: 0.5994, r_ankle_pitch: 0.0783, r_ankle_roll: -0.0619}
- beat: 10.25
  pose: {head_pan: -0.0967, head_tilt: -0.1736, l_shoulder_pitch: 0.5677, l_shoulder_roll: 0.1501, l_elbow: 1.9655, r_shoulder_pitch: 1.4823, r_shoulder_roll: 0.2, r_elbow: 1.1134, l_hip_yaw: 0.0385, l_hip_roll: -0.0182,
    l_hip_pitch: 0.3141, l_knee: 0.7273, l_ankle_pitch: 0.5077, l_ankle_roll: 0.0338, r_hip_yaw: 0.0477, r_hip_roll: 0.0788, r_hip_pitch: 0.6144, r_knee: 0.5936, r_ankle_pitch: 0.0739, r_ankle_roll: -0.0636}
- beat: 10.375
  pose: {head_pan: -0.0969, head_tilt: -0.1723, l_shoulder_pitch: 0.5703, l_shoulder_roll: 0.1507, l_elbow: 1.9617, r_shoulder_pitch: 1.4835, r_shoulder_roll: 0.2, r_elbow: 1.1143, l_hip_yaw: 0.0405, l_hip_roll: -0.0143,
    l_hip_pitch: 0.3163, l_knee: 0.7312, l_ankle_pitch: 0.5097, l_ankle_roll: 0.0324, r_hip_yaw: 0.0497, r_hip_roll: 0.0827, r_hip_pitch: 0.6137, r_knee: 0.5905, r_ankle_pitch: 0.0719, r_ankle_roll: -0.0649}
- beat: 10.5
  pose: {head_pan: -0.0973, head_tilt: -0.1714, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1522, l_elbow: 1.9589, r_shoulder_pitch: 1.4831, r_shoulder_roll: 0.2, r_elbow: 1.1151, l_hip_yaw: 0.0426, l_hip_roll: -0.0106,
    l_hip_pitch: 0.3155, l_knee: 0.7342, l_ankle_pitch: 0.5123, l_ankle_roll: 0.0312, r_hip_yaw: 0.0517, r_hip_roll: 0.0862, r_hip_pitch: 0.6114, r_knee: 0.5892, r_ankle_pitch: 0.0716, r_ankle_roll: -0.0661}
- beat: 10.625
  pose: {head_pan: -0.098, head_tilt: -0.1706, l_shoulder_pitch: 0.569, l_shoulder_roll: 0.1541, l_elbow: 1.9572, r_shoulder_pitch: 1.4807, r_shoulder_roll: 0.2, r_elbow: 1.1156, l_hip_yaw: 0.0447, l_hip_roll: -0.0076,
    l_hip_pitch: 0.3117, l_knee: 0.7361, l_ankle_pitch: 0.5151, l_ankle_roll: 0.0301, r_hip_yaw: 0.0535, r_hip_roll: 0.0892, r_hip_pitch: 0.6077, r_knee: 0.5896, r_ankle_pitch: 0.073, r_ankle_roll: -0.0671}
- beat: 10.75
  pose: {head_pan: -0.099, head_tilt: -0.1692, l_shoulder_pitch: 0.5653, l_shoulder_roll: 0.1549, l_elbow: 1.9563, r_shoulder_pitch: 1.4778, r_shoulder_roll: 0.2, r_elbow: 1.1161, l_hip_yaw: 0.0463, l_hip_roll: -0.0062,
    l_hip_pitch: 0.3063, l_knee: 0.7363, l_ankle_pitch: 0.5173, l_ankle_roll: 0.0296, r_hip_yaw: 0.0548, r_hip_roll: 0.0906, r_hip_pitch: 0.6039, r_knee: 0.5917, r_ankle_pitch: 0.0755, r_ankle_roll: -0.0676}
- beat: 10.875
  pose: {head_pan: -0.1003, head_tilt: -0.167, l_shoulder_pitch: 0.5616, l_shoulder_roll: 0.1536, l_elbow: 1.9558, r_shoulder_pitch: 1.4753, r_shoulder_roll: 0.2, r_elbow: 1.1162, l_hip_yaw: 0.0476, l_hip_roll: -0.0081,
    l_hip_pitch: 0.2996, l_knee: 0.7337, l_ankle_pitch: 0.518, l_ankle_roll: 0.0303, r_hip_yaw: 0.0557, r_hip_roll: 0.0888, r_hip_pitch: 0.6011, r_knee: 0.5958, r_ankle_pitch: 0.079, r_ankle_roll: -0.0669}
- beat: 11
  pose: {head_pan: -0.1016, head_tilt: -0.1644, l_shoulder_pitch: 0.559, l_shoulder_roll: 0.151, l_elbow: 1.9557, r_shoulder_pitch: 1.4726, r_shoulder_roll: 0.2, r_elbow: 1.1162, l_hip_yaw: 0.0488, l_hip_roll: -0.0133,
    l_hip_pitch: 0.2927, l_knee: 0.7286, l_ankle_pitch: 0.5171, l_ankle_roll: 0.0322, r_hip_yaw: 0.0567, r_hip_roll: 0.0837, r_hip_pitch: 0.6001, r_knee: 0.6015, r_ankle_pitch: 0.0828, r_ankle_roll: -0.0651}
- beat: 11.125
  pose: {head_pan: -0.1023, head_tilt: -0.162, l_shoulder_pitch: 0.5562, l_shoulder_roll: 0.1461, l_elbow: 1.9551, r_shoulder_pitch: 1.4683, r_shoulder_roll: 0.2, r_elbow: 1.1164, l_hip_yaw: 0.0495, l_hip_roll: -0.023,
    l_hip_pitch: 0.2862, l_knee: 0.7202, l_ankle_pitch: 0.5137, l_ankle_roll: 0.0357, r_hip_yaw: 0.0572, r_hip_roll: 0.074, r_hip_pitch: 0.6021, r_knee: 0.609, r_ankle_pitch: 0.0869, r_ankle_roll: -0.0616}
- beat: 11.25
  pose: {head_pan: -0.102, head_tilt: -0.1603, l_shoulder_pitch: 0.5504, l_shoulder_roll: 0.1382, l_elbow: 1.9534, r_shoulder_pitch: 1.4631, r_shoulder_roll: 0.2, r_elbow: 1.1164, l_hip_yaw: 0.0484, l_hip_roll: -0.037,
    l_hip_pitch: 0.2802, l_knee: 0.7086, l_ankle_pitch: 0.5079, l_ankle_roll: 0.0406, r_hip_yaw: 0.0561, r_hip_roll: 0.0601, r_hip_pitch: 0.6066, r_knee: 0.6187, r_ankle_pitch: 0.0916, r_ankle_roll: -0.0568}
- beat: 11.375
  pose: {head_pan: -0.1006, head_tilt: -0.1594, l_shoulder_pitch: 0.5415, l_shoulder_roll: 0.127, l_elbow: 1.9491, r_shoulder_pitch: 1.459, r_shoulder_roll: 0.2, r_elbow: 1.1156, l_hip_yaw: 0.0439, l_hip_roll: -0.0533,
    l_hip_pitch: 0.2753, l_knee: 0.6952, l_ankle_pitch: 0.5, l_ankle_roll: 0.0463, r_hip_yaw: 0.0517, r_hip_roll: 0.0438, r_hip_pitch: 0.6128, r_knee: 0.6299, r_ankle_pitch: 0.0971, r_ankle_roll: -0.0511}
- beat: 11.5
  pose: {head_pan: -0.0991, head_tilt: -0.1596, l_shoulder_pitch: 0.5353, l_shoulder_roll: 0.1159, l_elbow: 1.9408, r_shoulder_pitch: 1.4572, r_shoulder_roll: 0.2, r_elbow: 1.1138, l_hip_yaw: 0.035, l_hip_roll: -0.0673,
    l_hip_pitch: 0.2729, l_knee: 0.6833, l_ankle_pitch: 0.4917, l_ankle_roll: 0.0511, r_hip_yaw: 0.0429, r_hip_roll: 0.0298, r_hip_pitch: 0.6184, r_knee: 0.6398, r_ankle_pitch: 0.1025, r_ankle_roll: -0.0463}
- beat: 11.625
  pose: {head_pan: -0.0982, head_tilt: -0.1602, l_shoulder_pitch: 0.5379, l_shoulder_roll: 0.1098, l_elbow: 1.9294, r_shoulder_pitch: 1.4586, r_shoulder_roll: 0.2, r_elbow: 1.1109, l_hip_yaw: 0.0217, l_hip_roll: -0.0748,
    l_hip_pitch: 0.2738, l_knee: 0.6762, l_ankle_pitch: 0.485, l_ankle_roll: 0.0536, r_hip_yaw: 0.0297, r_hip_roll: 0.0223, r_hip_pitch: 0.6213, r_knee: 0.6457, r_ankle_pitch: 0.1068, r_ankle_roll: -0.0439}
- beat: 11.75
  pose: {head_pan: -0.0976, head_tilt: -0.1607, l_shoulder_pitch: 0.5466, l_shoulder_roll: 0.11, l_elbow: 1.9196, r_shoulder_pitch: 1.4626, r_shoulder_roll: 0.2, r_elbow: 1.1077, l_hip_yaw: 0.0072, l_hip_roll: -0.0761,
    l_hip_pitch: 0.2773, l_knee: 0.6738, l_ankle_pitch: 0.4803, l_ankle_roll: 0.0537, r_hip_yaw: 0.0153, r_hip_roll: 0.0211, r_hip_pitch: 0.6217, r_knee: 0.6474, r_ankle_pitch: 0.1094, r_ankle_roll: -0.0438}
- beat: 11.875
  pose: {head_pan: -0.0971, head_tilt: -0.161, l_shoulder_pitch: 0.5546, l_shoulder_roll: 0.1136, l_elbow: 1.9154, r_shoulder_pitch: 1.4666, r_shoulder_roll: 0.2, r_elbow: 1.1052, l_hip_yaw: -0.0056, l_hip_roll: -0.0727,
    l_hip_pitch: 0.2818, l_knee: 0.675, l_ankle_pitch: 0.478, l_ankle_roll: 0.0523, r_hip_yaw: 0.0026, r_hip_roll: 0.0245, r_hip_pitch: 0.6201, r_knee: 0.6459, r_ankle_pitch: 0.1104, r_ankle_roll: -0.0453}
- beat: 12
  pose: {head_pan: -0.0964, head_tilt: -0.1617, l_shoulder_pitch: 0.5573, l_shoulder_roll: 0.1183, l_elbow: 1.9164, r_shoulder_pitch: 1.4687, r_shoulder_roll: 0.2, r_elbow: 1.1035, l_hip_yaw: -0.0159, l_hip_roll: -0.0667,
    l_hip_pitch: 0.2858, l_knee: 0.6783, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0499, r_hip_yaw: -0.0076, r_hip_roll: 0.0305, r_hip_pitch: 0.6171, r_knee: 0.6427, r_ankle_pitch: 0.1107, r_ankle_roll: -0.0476}
- beat: 12.125
  pose: {head_pan: -0.096, head_tilt: -0.1623, l_shoulder_pitch: 0.5568, l_shoulder_roll: 0.1237, l_elbow: 1.9198, r_shoulder_pitch: 1.4695, r_shoulder_roll: 0.2, r_elbow: 1.1032, l_hip_yaw: -0.0239, l_hip_roll: -0.0594,
    l_hip_pitch: 0.2891, l_knee: 0.6827, l_ankle_pitch: 0.4786, l_ankle_roll: 0.0471, r_hip_yaw: -0.0156, r_hip_roll: 0.0377, r_hip_pitch: 0.6132, r_knee: 0.6389, r_ankle_pitch: 0.1107, r_ankle_roll: -0.0504}
- beat: 12.25
  pose: {head_pan: -0.0962, head_tilt: -0.1622, l_shoulder_pitch: 0.5579, l_shoulder_roll: 0.129, l_elbow: 1.9226, r_shoulder_pitch: 1.4692, r_shoulder_roll: 0.2, r_elbow: 1.1043, l_hip_yaw: -0.0301, l_hip_roll: -0.051,
    l_hip_pitch: 0.2924, l_knee: 0.6883, l_ankle_pitch: 0.4806, l_ankle_roll: 0.044, r_hip_yaw: -0.0218, r_hip_roll: 0.0461, r_hip_pitch: 0.6089, r_knee: 0.6342, r_ankle_pitch: 0.11, r_ankle_roll: -0.0535}
- beat: 12.375
  pose: {head_pan: -0.097, head_tilt: -0.1619, l_shoulder_pitch: 0.562, l_shoulder_roll: 0.1325, l_elbow: 1.9239, r_shoulder_pitch: 1.4677, r_shoulder_roll: 0.2, r_elbow: 1.1062, l_hip_yaw: -0.0351, l_hip_roll: -0.0419,
    l_hip_pitch: 0.296, l_knee: 0.6948, l_ankle_pitch: 0.4831, l_ankle_roll: 0.0407, r_hip_yaw: -0.0269, r_hip_roll: 0.0552, r_hip_pitch: 0.6045, r_knee: 0.6288, r_ankle_pitch: 0.1087, r_ankle_roll: -0.0567}
- beat: 12.5
  pose: {head_pan: -0.0978, head_tilt: -0.1615, l_shoulder_pitch: 0.5663, l_shoulder_roll: 0.1326, l_elbow: 1.9243, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 1.1087, l_hip_yaw: -0.0395, l_hip_roll: -0.0337,
    l_hip_pitch: 0.2987, l_knee: 0.7006, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0377, r_hip_yaw: -0.0313, r_hip_roll: 0.0633, r_hip_pitch: 0.6002, r_knee: 0.6242, r_ankle_pitch: 0.1078, r_ankle_roll: -0.0596}
- beat: 12.625
  pose: {head_pan: -0.0984, head_tilt: -0.1606, l_shoulder_pitch: 0.5695, l_shoulder_roll: 0.1301, l_elbow: 1.9238, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 1.1114, l_hip_yaw: -0.0448, l_hip_roll: -0.0278,
    l_hip_pitch: 0.2998, l_knee: 0.7045, l_ankle_pitch: 0.4872, l_ankle_roll: 0.0356, r_hip_yaw: -0.0368, r_hip_roll: 0.0691, r_hip_pitch: 0.5962, r_knee: 0.622, r_ankle_pitch: 0.1085, r_ankle_roll: -0.0617}
- beat: 12.75
  pose: {head_pan: -0.0987, head_tilt: -0.1593, l_shoulder_pitch: 0.573, l_shoulder_roll: 0.1282, l_elbow: 1.9217, r_shoulder_pitch: 1.4661, r_shoulder_roll: 0.2, r_elbow: 1.113, l_hip_yaw: -0.0522, l_hip_roll: -0.0251,
    l_hip_pitch: 0.2992, l_knee: 0.7055, l_ankle_pitch: 0.4872, l_ankle_roll: 0.0345, r_hip_yaw: -0.0443, r_hip_roll: 0.0717, r_hip_pitch: 0.5926, r_knee: 0.6225, r_ankle_pitch: 0.1109, r_ankle_roll: -0.0626}
- beat: 12.875
  pose: {head_pan: -0.0985, head_tilt: -0.1583, l_shoulder_pitch: 0.5771, l_shoulder_roll: 0.1292, l_elbow: 1.9187, r_shoulder_pitch: 1.4635, r_shoulder_roll: 0.2, r_elbow: 1.1131, l_hip_yaw: -0.0613, l_hip_roll: -0.025,
    l_hip_pitch: 0.298, l_knee: 0.7042, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0342, r_hip_yaw: -0.0536, r_hip_roll: 0.0716, r_hip_pitch: 0.5901, r_knee: 0.6249, r_ankle_pitch: 0.1145, r_ankle_roll: -0.0627}
- beat: 13
  pose: {head_pan: -0.0972, head_tilt: -0.1587, l_shoulder_pitch: 0.5775, l_shoulder_roll: 0.132, l_elbow: 1.9168, r_shoulder_pitch: 1.4565, r_shoulder_roll: 0.2, r_elbow: 1.1122, l_hip_yaw: -0.0717, l_hip_roll: -0.0279,
    l_hip_pitch: 0.2965, l_knee: 0.7003, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0348, r_hip_yaw: -0.0641, r_hip_roll: 0.0685, r_hip_pitch: 0.589, r_knee: 0.6293, r_ankle_pitch: 0.1189, r_ankle_roll: -0.0618}
- beat: 13.125
  pose: {head_pan: -0.0955, head_tilt: -0.1606, l_shoulder_pitch: 0.5713, l_shoulder_roll: 0.1334, l_elbow: 1.9167, r_shoulder_pitch: 1.4462, r_shoulder_roll: 0.2, r_elbow: 1.1113, l_hip_yaw: -0.0825, l_hip_roll: -0.0319,
    l_hip_pitch: 0.295, l_knee: 0.6955, l_ankle_pitch: 0.4784, l_ankle_roll: 0.0359, r_hip_yaw: -0.075, r_hip_roll: 0.0641, r_hip_pitch: 0.5887, r_knee: 0.6343, r_ankle_pitch: 0.1236, r_ankle_roll: -0.0604}
- beat: 13.25
  pose: {head_pan: -0.0941, head_tilt: -0.1627, l_shoulder_pitch: 0.5607, l_shoulder_roll: 0.133, l_elbow: 1.9185, r_shoulder_pitch: 1.4373, r_shoulder_roll: 0.2, r_elbow: 1.1105, l_hip_yaw: -0.0941, l_hip_roll: -0.0343,
    l_hip_pitch: 0.296, l_knee: 0.6919, l_ankle_pitch: 0.4743, l_ankle_roll: 0.0364, r_hip_yaw: -0.0866, r_hip_roll: 0.0614, r_hip_pitch: 0.589, r_knee: 0.6373, r_ankle_pitch: 0.1269, r_ankle_roll: -0.0596}
- beat: 13.375
  pose: {head_pan: -0.0934, head_tilt: -0.1632, l_shoulder_pitch: 0.5526, l_shoulder_roll: 0.1324, l_elbow: 1.9208, r_shoulder_pitch: 1.4346, r_shoulder_roll: 0.2, r_elbow: 1.1105, l_hip_yaw: -0.107, l_hip_roll: -0.0334,
    l_hip_pitch: 0.3007, l_knee: 0.6906, l_ankle_pitch: 0.4705, l_ankle_roll: 0.0357, r_hip_yaw: -0.0993, r_hip_roll: 0.0618, r_hip_pitch: 0.5897, r_knee: 0.6372, r_ankle_pitch: 0.1283, r_ankle_roll: -0.0598}
- beat: 13.5
  pose: {head_pan: -0.0935, head_tilt: -0.1622, l_shoulder_pitch: 0.5534, l_shoulder_roll: 0.1331, l_elbow: 1.9216, r_shoulder_pitch: 1.4367, r_shoulder_roll: 0.2, r_elbow: 1.1112, l_hip_yaw: -0.1221, l_hip_roll: -0.0277,
    l_hip_pitch: 0.3082, l_knee: 0.6927, l_ankle_pitch: 0.4677, l_ankle_roll: 0.0332, r_hip_yaw: -0.1143, r_hip_roll: 0.0668, r_hip_pitch: 0.5889, r_knee: 0.6338, r_ankle_pitch: 0.1283, r_ankle_roll: -0.0616}
- beat: 13.625
  pose: {head_pan: -0.0937, head_tilt: -0.1615, l_shoulder_pitch: 0.5604, l_shoulder_roll: 0.1346, l_elbow: 1.9196, r_shoulder_pitch: 1.4385, r_shoulder_roll: 0.2, r_elbow: 1.112, l_hip_yaw: -0.1398, l_hip_roll: -0.0188,
    l_hip_pitch: 0.3149, l_knee: 0.6969, l_ankle_pitch: 0.4662, l_ankle_roll: 0.0294, r_hip_yaw: -0.1319, r_hip_roll: 0.0747, r_hip_pitch: 0.5849, r_knee: 0.6298, r_ankle_pitch: 0.1293, r_ankle_roll: -0.0644}
- beat: 13.75
  pose: {head_pan: -0.0928, head_tilt: -0.1609, l_shoulder_pitch: 0.5673, l_shoulder_roll: 0.1365, l_elbow: 1.9172, r_shoulder_pitch: 1.4399, r_shoulder_roll: 0.2, r_elbow: 1.1125, l_hip_yaw: -0.1593, l_hip_roll: -0.0098,
    l_hip_pitch: 0.3183, l_knee: 0.7009, l_ankle_pitch: 0.4655, l_ankle_roll: 0.0255, r_hip_yaw: -0.1516, r_hip_roll: 0.0826, r_hip_pitch: 0.5781, r_knee: 0.6277, r_ankle_pitch: 0.1327, r_ankle_roll: -0.0672}
- beat: 13.875
  pose: {head_pan: -0.0908, head_tilt: -0.1595, l_shoulder_pitch: 0.5709, l_shoulder_roll: 0.1389, l_elbow: 1.9179, r_shoulder_pitch: 1.4427, r_shoulder_roll: 0.2, r_elbow: 1.1128, l_hip_yaw: -0.177, l_hip_roll: -0.0023,
    l_hip_pitch: 0.3194, l_knee: 0.704, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0222, r_hip_yaw: -0.1696, r_hip_roll: 0.089, r_hip_pitch: 0.571, r_knee: 0.6271, r_ankle_pitch: 0.137, r_ankle_roll: -0.0694}
- beat: 14
  pose: {head_pan: -0.0885, head_tilt: -0.1576, l_shoulder_pitch: 0.573, l_shoulder_roll: 0.14, l_elbow: 1.9221, r_shoulder_pitch: 1.4461, r_shoulder_roll: 0.2, r_elbow: 1.1126, l_hip_yaw: -0.1894, l_hip_roll: 0.0038,
    l_hip_pitch: 0.32, l_knee: 0.7068, l_ankle_pitch: 0.4656, l_ankle_roll: 0.0196, r_hip_yaw: -0.1823, r_hip_roll: 0.0942, r_hip_pitch: 0.5653, r_knee: 0.6264, r_ankle_pitch: 0.1401, r_ankle_roll: -0.0711}
- beat: 14.125
  pose: {head_pan: -0.0863, head_tilt: -0.1556, l_shoulder_pitch: 0.5753, l_shoulder_roll: 0.1379, l_elbow: 1.9275, r_shoulder_pitch: 1.4491, r_shoulder_roll: 0.2, r_elbow: 1.1118, l_hip_yaw: -0.195, l_hip_roll: 0.0085,
    l_hip_pitch: 0.3206, l_knee: 0.7097, l_ankle_pitch: 0.4667, l_ankle_roll: 0.0177, r_hip_yaw: -0.188, r_hip_roll: 0.0985, r_hip_pitch: 0.5617, r_knee: 0.6249, r_ankle_pitch: 0.1412, r_ankle_roll: -0.0726}
- beat: 14.25
  pose: {head_pan: -0.0833, head_tilt: -0.1535, l_shoulder_pitch: 0.5769, l_shoulder_roll: 0.1338, l_elbow: 1.9314, r_shoulder_pitch: 1.4511, r_shoulder_roll: 0.2, r_elbow: 1.1112, l_hip_yaw: -0.1933, l_hip_roll: 0.012,
    l_hip_pitch: 0.3212, l_knee: 0.7128, l_ankle_pitch: 0.4688, l_ankle_roll: 0.0166, r_hip_yaw: -0.1863, r_hip_roll: 0.102, r_hip_pitch: 0.5601, r_knee: 0.6226, r_ankle_pitch: 0.14, r_ankle_roll: -0.0737}
- beat: 14.375
  pose: {head_pan: -0.0794, head_tilt: -0.1515, l_shoulder_pitch: 0.5769, l_shoulder_roll: 0.1303, l_elbow: 1.9313, r_shoulder_pitch: 1.4502, r_shoulder_roll: 0.2, r_elbow: 1.1098, l_hip_yaw: -0.1843, l_hip_roll: 0.0144,
    l_hip_pitch: 0.3208, l_knee: 0.7163, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0162, r_hip_yaw: -0.1773, r_hip_roll: 0.105, r_hip_pitch: 0.5598, r_knee: 0.6198, r_ankle_pitch: 0.1372, r_ankle_roll: -0.0747}
- beat: 14.5
  pose: {head_pan: -0.0749, head_tilt: -0.1501, l_shoulder_pitch: 0.5757, l_shoulder_roll: 0.1288, l_elbow: 1.9245, r_shoulder_pitch: 1.4443, r_shoulder_roll: 0.2, r_elbow: 1.1045, l_hip_yaw: -0.1686, l_hip_roll: 0.016,
    l_hip_pitch: 0.3189, l_knee: 0.7203, l_ankle_pitch: 0.4773, l_ankle_roll: 0.0162, r_hip_yaw: -0.1616, r_hip_roll: 0.1076, r_hip_pitch: 0.5598, r_knee: 0.6168, r_ankle_pitch: 0.1333, r_ankle_roll: -0.0756}
- beat: 14.625
  pose: {head_pan: -0.0705, head_tilt: -0.1498, l_shoulder_pitch: 0.5741, l_shoulder_roll: 0.1277, l_elbow: 1.9091, r_shoulder_pitch: 1.4331, r_shoulder_roll: 0.2, r_elbow: 1.094, l_hip_yaw: -0.1459, l_hip_roll: 0.0171,
    l_hip_pitch: 0.3153, l_knee: 0.725, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0166, r_hip_yaw: -0.139, r_hip_roll: 0.1099, r_hip_pitch: 0.5603, r_knee: 0.6135, r_ankle_pitch: 0.128, r_ankle_roll: -0.0764}
- beat: 14.75
  pose: {head_pan: -0.0669, head_tilt: -0.1506, l_shoulder_pitch: 0.5728, l_shoulder_roll: 0.1244, l_elbow: 1.8872, r_shoulder_pitch: 1.4213, r_shoulder_roll: 0.2, r_elbow: 1.0791, l_hip_yaw: -0.1174, l_hip_roll: 0.0178,
    l_hip_pitch: 0.3113, l_knee: 0.7303, l_ankle_pitch: 0.4921, l_ankle_roll: 0.0173, r_hip_yaw: -0.1104, r_hip_roll: 0.1119, r_hip_pitch: 0.5619, r_knee: 0.6096, r_ankle_pitch: 0.1212, r_ankle_roll: -0.077}
- beat: 14.875
  pose: {head_pan: -0.0634, head_tilt: -0.1507, l_shoulder_pitch: 0.5735, l_shoulder_roll: 0.1204, l_elbow: 1.8627, r_shoulder_pitch: 1.4149, r_shoulder_roll: 0.2, r_elbow: 1.0609, l_hip_yaw: -0.0826, l_hip_roll: 0.0184,
    l_hip_pitch: 0.3078, l_knee: 0.7364, l_ankle_pitch: 0.5011, l_ankle_roll: 0.0182, r_hip_yaw: -0.0756, r_hip_roll: 0.1137, r_hip_pitch: 0.5653, r_knee: 0.6045, r_ankle_pitch: 0.1122, r_ankle_roll: -0.0773}
- beat: 15
  pose: {head_pan: -0.0601, head_tilt: -0.1494, l_shoulder_pitch: 0.5783, l_shoulder_roll: 0.1196, l_elbow: 1.8411, r_shoulder_pitch: 1.4136, r_shoulder_roll: 0.2, r_elbow: 1.0428, l_hip_yaw: -0.0428, l_hip_roll: 0.0197,
    l_hip_pitch: 0.3049, l_knee: 0.7435, l_ankle_pitch: 0.5113, l_ankle_roll: 0.0188, r_hip_yaw: -0.0358, r_hip_roll: 0.1159, r_hip_pitch: 0.5698, r_knee: 0.5981, r_ankle_pitch: 0.1014, r_ankle_roll: -0.0777}
- beat: 15.125
  pose: {head_pan: -0.0581, head_tilt: -0.1475, l_shoulder_pitch: 0.5879, l_shoulder_roll: 0.1217, l_elbow: 1.826, r_shoulder_pitch: 1.4148, r_shoulder_roll: 0.2, r_elbow: 1.0303, l_hip_yaw: 0.0015, l_hip_roll: 0.0222,
    l_hip_pitch: 0.3019, l_knee: 0.752, l_ankle_pitch: 0.523, l_ankle_roll: 0.0189, r_hip_yaw: 0.0085, r_hip_roll: 0.1187, r_hip_pitch: 0.5749, r_knee: 0.5909, r_ankle_pitch: 0.0894, r_ankle_roll: -0.0779}
- beat: 15.25
  pose: {head_pan: -0.0576, head_tilt: -0.1461, l_shoulder_pitch: 0.5988, l_shoulder_roll: 0.1215, l_elbow: 1.816, r_shoulder_pitch: 1.4171, r_shoulder_roll: 0.2, r_elbow: 1.0248, l_hip_yaw: 0.0477, l_hip_roll: 0.0242,
    l_hip_pitch: 0.2988, l_knee: 0.7601, l_ankle_pitch: 0.5348, l_ankle_roll: 0.019, r_hip_yaw: 0.0548, r_hip_roll: 0.1204, r_hip_pitch: 0.5808, r_knee: 0.5837, r_ankle_pitch: 0.0769, r_ankle_roll: -0.0774}
- beat: 15.375
  pose: {head_pan: -0.0585, head_tilt: -0.1457, l_shoulder_pitch: 0.6064, l_shoulder_roll: 0.1147, l_elbow: 1.8098, r_shoulder_pitch: 1.4214, r_shoulder_roll: 0.2, r_elbow: 1.0255, l_hip_yaw: 0.0941, l_hip_roll: 0.0225,
    l_hip_pitch: 0.2958, l_knee: 0.7653, l_ankle_pitch: 0.5447, l_ankle_roll: 0.0203, r_hip_yaw: 0.1013, r_hip_roll: 0.1176, r_hip_pitch: 0.5892, r_knee: 0.5781, r_ankle_pitch: 0.0647, r_ankle_roll: -0.075}
- beat: 15.5
  pose: {head_pan: -0.0591, head_tilt: -0.146, l_shoulder_pitch: 0.6095, l_shoulder_roll: 0.1046, l_elbow: 1.8043, r_shoulder_pitch: 1.4246, r_shoulder_roll: 0.2, r_elbow: 1.0275, l_hip_yaw: 0.1397, l_hip_roll: 0.0167,
    l_hip_pitch: 0.2923, l_knee: 0.7669, l_ankle_pitch: 0.5524, l_ankle_roll: 0.0229, r_hip_yaw: 0.147, r_hip_roll: 0.1101, r_hip_pitch: 0.5993, r_knee: 0.5743, r_ankle_pitch: 0.0533, r_ankle_roll: -0.0707}
- beat: 15.625
  pose: {head_pan: -0.0589, head_tilt: -0.147, l_shoulder_pitch: 0.6088, l_shoulder_roll: 0.0972, l_elbow: 1.7994, r_shoulder_pitch: 1.4243, r_shoulder_roll: 0.2, r_elbow: 1.0279, l_hip_yaw: 0.1843, l_hip_roll: 0.0071,
    l_hip_pitch: 0.2875, l_knee: 0.7651, l_ankle_pitch: 0.5582, l_ankle_roll: 0.0266, r_hip_yaw: 0.1917, r_hip_roll: 0.0981, r_hip_pitch: 0.6106, r_knee: 0.5727, r_ankle_pitch: 0.043, r_ankle_roll: -0.0647}
- beat: 15.75
  pose: {head_pan: -0.0584, head_tilt: -0.1481, l_shoulder_pitch: 0.6081, l_shoulder_roll: 0.0952, l_elbow: 1.7964, r_shoulder_pitch: 1.4233, r_shoulder_roll: 0.2, r_elbow: 1.0263, l_hip_yaw: 0.2293, l_hip_roll: -0.0045,
    l_hip_pitch: 0.2818, l_knee: 0.7617, l_ankle_pitch: 0.5631, l_ankle_roll: 0.0306, r_hip_yaw: 0.2367, r_hip_roll: 0.0833, r_hip_pitch: 0.6223, r_knee: 0.5719, r_ankle_pitch: 0.0331, r_ankle_roll: -0.0575}
- beat: 15.875
  pose: {head_pan: -0.0589, head_tilt: -0.1492, l_shoulder_pitch: 0.6099, l_shoulder_roll: 0.0983, l_elbow: 1.7963, r_shoulder_pitch: 1.4241, r_shoulder_roll: 0.2, r_elbow: 1.0241, l_hip_yaw: 0.274, l_hip_roll: -0.0164,
    l_hip_pitch: 0.2765, l_knee: 0.7583, l_ankle_pitch: 0.5679, l_ankle_roll: 0.0345, r_hip_yaw: 0.2813, r_hip_roll: 0.0677, r_hip_pitch: 0.6341, r_knee: 0.571, r_ankle_pitch: 0.0232, r_ankle_roll: -0.0499}
- beat: 16
  pose: {head_pan: -0.0603, head_tilt: -0.1506, l_shoulder_pitch: 0.6132, l_shoulder_roll: 0.1021, l_elbow: 1.7974, r_shoulder_pitch: 1.4258, r_shoulder_roll: 0.2, r_elbow: 1.0223, l_hip_yaw: 0.3109, l_hip_roll: -0.0256,
    l_hip_pitch: 0.2726, l_knee: 0.7561, l_ankle_pitch: 0.5721, l_ankle_roll: 0.0373, r_hip_yaw: 0.3181, r_hip_roll: 0.0549, r_hip_pitch: 0.6436, r_knee: 0.5697, r_ankle_pitch: 0.0149, r_ankle_roll: -0.0435}
