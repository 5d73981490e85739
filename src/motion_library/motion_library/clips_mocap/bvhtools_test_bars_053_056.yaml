# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_053_056
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 53-56, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0627, head_tilt: -0.148, l_shoulder_pitch: 0.7049, l_shoulder_roll: 0.4711, l_elbow: 1.6464, r_shoulder_pitch: 1.7184, r_shoulder_roll: -0.2416, r_elbow: 1.981, l_hip_yaw: -0.0478,
    l_hip_roll: -0.0362, l_hip_pitch: 0.8975, l_knee: 0.4172, l_ankle_pitch: -0.2355, l_ankle_roll: 0.0417, r_hip_yaw: -0.023, r_hip_roll: 0.0634, r_hip_pitch: 0.4386, r_knee: 0.8617, r_ankle_pitch: 0.6682,
    r_ankle_roll: -0.061}
- beat: 0.125
  pose: {head_pan: -0.0629, head_tilt: -0.1488, l_shoulder_pitch: 0.7097, l_shoulder_roll: 0.4734, l_elbow: 1.6449, r_shoulder_pitch: 1.7167, r_shoulder_roll: -0.2417, r_elbow: 1.9795, l_hip_yaw: -0.0482,
    l_hip_roll: -0.0322, l_hip_pitch: 0.8935, l_knee: 0.422, l_ankle_pitch: -0.2312, l_ankle_roll: 0.0402, r_hip_yaw: -0.0237, r_hip_roll: 0.0674, r_hip_pitch: 0.4278, r_knee: 0.8531, r_ankle_pitch: 0.6661,
    r_ankle_roll: -0.0624}
- beat: 0.25
  pose: {head_pan: -0.063, head_tilt: -0.1505, l_shoulder_pitch: 0.7189, l_shoulder_roll: 0.4762, l_elbow: 1.6421, r_shoulder_pitch: 1.714, r_shoulder_roll: -0.2419, r_elbow: 1.9776, l_hip_yaw: -0.0492,
    l_hip_roll: -0.0245, l_hip_pitch: 0.8877, l_knee: 0.4301, l_ankle_pitch: -0.2244, l_ankle_roll: 0.0372, r_hip_yaw: -0.0255, r_hip_roll: 0.0751, r_hip_pitch: 0.4099, r_knee: 0.8383, r_ankle_pitch: 0.6622,
    r_ankle_roll: -0.0651}
- beat: 0.375
  pose: {head_pan: -0.0632, head_tilt: -0.1531, l_shoulder_pitch: 0.734, l_shoulder_roll: 0.4733, l_elbow: 1.6389, r_shoulder_pitch: 1.7114, r_shoulder_roll: -0.2453, r_elbow: 1.9789, l_hip_yaw: -0.0531,
    l_hip_roll: -0.0111, l_hip_pitch: 0.8824, l_knee: 0.4405, l_ankle_pitch: -0.2167, l_ankle_roll: 0.0322, r_hip_yaw: -0.0303, r_hip_roll: 0.0882, r_hip_pitch: 0.3876, r_knee: 0.8184, r_ankle_pitch: 0.6568,
    r_ankle_roll: -0.0698}
- beat: 0.5
  pose: {head_pan: -0.0637, head_tilt: -0.1529, l_shoulder_pitch: 0.7502, l_shoulder_roll: 0.4633, l_elbow: 1.6422, r_shoulder_pitch: 1.7164, r_shoulder_roll: -0.2555, r_elbow: 1.9883, l_hip_yaw: -0.0597,
    l_hip_roll: 0.0041, l_hip_pitch: 0.8841, l_knee: 0.4457, l_ankle_pitch: -0.2152, l_ankle_roll: 0.0266, r_hip_yaw: -0.0371, r_hip_roll: 0.1031, r_hip_pitch: 0.3768, r_knee: 0.8045, r_ankle_pitch: 0.6521,
    r_ankle_roll: -0.0749}
- beat: 0.625
  pose: {head_pan: -0.0631, head_tilt: -0.1503, l_shoulder_pitch: 0.7609, l_shoulder_roll: 0.4631, l_elbow: 1.6487, r_shoulder_pitch: 1.7156, r_shoulder_roll: -0.2578, r_elbow: 1.9914, l_hip_yaw: -0.0618,
    l_hip_roll: 0.0163, l_hip_pitch: 0.8929, l_knee: 0.443, l_ankle_pitch: -0.2206, l_ankle_roll: 0.0221, r_hip_yaw: -0.0387, r_hip_roll: 0.1149, r_hip_pitch: 0.3842, r_knee: 0.8015, r_ankle_pitch: 0.648,
    r_ankle_roll: -0.0791}
- beat: 0.75
  pose: {head_pan: -0.0619, head_tilt: -0.1492, l_shoulder_pitch: 0.7636, l_shoulder_roll: 0.4677, l_elbow: 1.6508, r_shoulder_pitch: 1.7083, r_shoulder_roll: -0.2544, r_elbow: 1.9882, l_hip_yaw: -0.0604,
    l_hip_roll: 0.0224, l_hip_pitch: 0.8992, l_knee: 0.4401, l_ankle_pitch: -0.2248, l_ankle_roll: 0.0198, r_hip_yaw: -0.0368, r_hip_roll: 0.1208, r_hip_pitch: 0.3924, r_knee: 0.8017, r_ankle_pitch: 0.6454,
    r_ankle_roll: -0.0814}
- beat: 0.875
  pose: {head_pan: -0.0615, head_tilt: -0.1486, l_shoulder_pitch: 0.7639, l_shoulder_roll: 0.4716, l_elbow: 1.6518, r_shoulder_pitch: 1.706, r_shoulder_roll: -0.2531, r_elbow: 1.9868, l_hip_yaw: -0.0589,
    l_hip_roll: 0.0248, l_hip_pitch: 0.9023, l_knee: 0.4385, l_ankle_pitch: -0.2268, l_ankle_roll: 0.0189, r_hip_yaw: -0.035, r_hip_roll: 0.1231, r_hip_pitch: 0.3969, r_knee: 0.8021, r_ankle_pitch: 0.644,
    r_ankle_roll: -0.0823}
- beat: 1
  pose: {head_pan: -0.0613, head_tilt: -0.1481, l_shoulder_pitch: 0.7643, l_shoulder_roll: 0.4742, l_elbow: 1.6523, r_shoulder_pitch: 1.7056, r_shoulder_roll: -0.2525, r_elbow: 1.9862, l_hip_yaw: -0.0578,
    l_hip_roll: 0.0259, l_hip_pitch: 0.9039, l_knee: 0.4376, l_ankle_pitch: -0.2278, l_ankle_roll: 0.0184, r_hip_yaw: -0.0338, r_hip_roll: 0.1242, r_hip_pitch: 0.3994, r_knee: 0.8024, r_ankle_pitch: 0.6432,
    r_ankle_roll: -0.0827}
- beat: 1.125
  pose: {head_pan: -0.0612, head_tilt: -0.1476, l_shoulder_pitch: 0.7651, l_shoulder_roll: 0.477, l_elbow: 1.6527, r_shoulder_pitch: 1.7056, r_shoulder_roll: -0.252, r_elbow: 1.9857, l_hip_yaw: -0.0567,
    l_hip_roll: 0.0268, l_hip_pitch: 0.9053, l_knee: 0.4368, l_ankle_pitch: -0.2287, l_ankle_roll: 0.0181, r_hip_yaw: -0.0326, r_hip_roll: 0.125, r_hip_pitch: 0.4018, r_knee: 0.8028, r_ankle_pitch: 0.6426,
    r_ankle_roll: -0.0831}
- beat: 1.25
  pose: {head_pan: -0.0608, head_tilt: -0.1467, l_shoulder_pitch: 0.7672, l_shoulder_roll: 0.4814, l_elbow: 1.6527, r_shoulder_pitch: 1.7056, r_shoulder_roll: -0.2506, r_elbow: 1.985, l_hip_yaw: -0.0552,
    l_hip_roll: 0.0275, l_hip_pitch: 0.9072, l_knee: 0.4356, l_ankle_pitch: -0.2301, l_ankle_roll: 0.0178, r_hip_yaw: -0.0308, r_hip_roll: 0.1257, r_hip_pitch: 0.4053, r_knee: 0.8037, r_ankle_pitch: 0.6418,
    r_ankle_roll: -0.0834}
- beat: 1.375
  pose: {head_pan: -0.06, head_tilt: -0.1459, l_shoulder_pitch: 0.7706, l_shoulder_roll: 0.4863, l_elbow: 1.6509, r_shoulder_pitch: 1.7039, r_shoulder_roll: -0.247, r_elbow: 1.9843, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0269, l_hip_pitch: 0.908, l_knee: 0.4346, l_ankle_pitch: -0.2308, l_ankle_roll: 0.0179, r_hip_yaw: -0.0293, r_hip_roll: 0.1251, r_hip_pitch: 0.4078, r_knee: 0.8051, r_ankle_pitch: 0.6417,
    r_ankle_roll: -0.0833}
- beat: 1.5
  pose: {head_pan: -0.0588, head_tilt: -0.1469, l_shoulder_pitch: 0.7739, l_shoulder_roll: 0.4912, l_elbow: 1.6456, r_shoulder_pitch: 1.7011, r_shoulder_roll: -0.2412, r_elbow: 1.984, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0254, l_hip_pitch: 0.9049, l_knee: 0.4369, l_ankle_pitch: -0.2282, l_ankle_roll: 0.0183, r_hip_yaw: -0.0296, r_hip_roll: 0.1237, r_hip_pitch: 0.4028, r_knee: 0.8034, r_ankle_pitch: 0.6422,
    r_ankle_roll: -0.0829}
- beat: 1.625
  pose: {head_pan: -0.0567, head_tilt: -0.1503, l_shoulder_pitch: 0.7845, l_shoulder_roll: 0.5031, l_elbow: 1.6334, r_shoulder_pitch: 1.6928, r_shoulder_roll: -0.2361, r_elbow: 1.9826, l_hip_yaw: -0.0542,
    l_hip_roll: 0.0319, l_hip_pitch: 0.8995, l_knee: 0.4462, l_ankle_pitch: -0.2207, l_ankle_roll: 0.0156, r_hip_yaw: -0.0307, r_hip_roll: 0.13, r_hip_pitch: 0.3857, r_knee: 0.7899, r_ankle_pitch: 0.6387,
    r_ankle_roll: -0.0853}
- beat: 1.75
  pose: {head_pan: -0.0548, head_tilt: -0.1521, l_shoulder_pitch: 0.804, l_shoulder_roll: 0.5192, l_elbow: 1.6224, r_shoulder_pitch: 1.6833, r_shoulder_roll: -0.2357, r_elbow: 1.9841, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0495, l_hip_pitch: 0.8986, l_knee: 0.4583, l_ankle_pitch: -0.213, l_ankle_roll: 0.0087, r_hip_yaw: -0.0313, r_hip_roll: 0.1471, r_hip_pitch: 0.367, r_knee: 0.7676, r_ankle_pitch: 0.63,
    r_ankle_roll: -0.0915}
- beat: 1.875
  pose: {head_pan: -0.054, head_tilt: -0.1525, l_shoulder_pitch: 0.8187, l_shoulder_roll: 0.5285, l_elbow: 1.618, r_shoulder_pitch: 1.6816, r_shoulder_roll: -0.2374, r_elbow: 1.9867, l_hip_yaw: -0.054,
    l_hip_roll: 0.0634, l_hip_pitch: 0.9004, l_knee: 0.4654, l_ankle_pitch: -0.2094, l_ankle_roll: 0.0033, r_hip_yaw: -0.0315, r_hip_roll: 0.1605, r_hip_pitch: 0.3574, r_knee: 0.7528, r_ankle_pitch: 0.6234,
    r_ankle_roll: -0.0963}
- beat: 2
  pose: {head_pan: -0.0539, head_tilt: -0.1526, l_shoulder_pitch: 0.826, l_shoulder_roll: 0.5322, l_elbow: 1.617, r_shoulder_pitch: 1.6825, r_shoulder_roll: -0.2385, r_elbow: 1.9882, l_hip_yaw: -0.0537,
    l_hip_roll: 0.0707, l_hip_pitch: 0.9022, l_knee: 0.4684, l_ankle_pitch: -0.2083, l_ankle_roll: 0.0005, r_hip_yaw: -0.0313, r_hip_roll: 0.1675, r_hip_pitch: 0.354, r_knee: 0.7458, r_ankle_pitch: 0.6199,
    r_ankle_roll: -0.0988}
- beat: 2.125
  pose: {head_pan: -0.054, head_tilt: -0.1527, l_shoulder_pitch: 0.8317, l_shoulder_roll: 0.5349, l_elbow: 1.6168, r_shoulder_pitch: 1.6835, r_shoulder_roll: -0.239, r_elbow: 1.9894, l_hip_yaw: -0.0531,
    l_hip_roll: 0.077, l_hip_pitch: 0.9039, l_knee: 0.4707, l_ankle_pitch: -0.2075, l_ankle_roll: -0.0019, r_hip_yaw: -0.0307, r_hip_roll: 0.1735, r_hip_pitch: 0.3516, r_knee: 0.7399, r_ankle_pitch: 0.6168,
    r_ankle_roll: -0.1009}
- beat: 2.25
  pose: {head_pan: -0.0545, head_tilt: -0.1534, l_shoulder_pitch: 0.8356, l_shoulder_roll: 0.5362, l_elbow: 1.6183, r_shoulder_pitch: 1.6844, r_shoulder_roll: -0.2381, r_elbow: 1.99, l_hip_yaw: -0.0507,
    l_hip_roll: 0.0839, l_hip_pitch: 0.9065, l_knee: 0.4728, l_ankle_pitch: -0.2069, l_ankle_roll: -0.0045, r_hip_yaw: -0.0282, r_hip_roll: 0.1801, r_hip_pitch: 0.3506, r_knee: 0.7336, r_ankle_pitch: 0.6127,
    r_ankle_roll: -0.1032}
- beat: 2.375
  pose: {head_pan: -0.056, head_tilt: -0.1553, l_shoulder_pitch: 0.8302, l_shoulder_roll: 0.5326, l_elbow: 1.6218, r_shoulder_pitch: 1.6832, r_shoulder_roll: -0.2341, r_elbow: 1.9896, l_hip_yaw: -0.0432,
    l_hip_roll: 0.0854, l_hip_pitch: 0.9082, l_knee: 0.4731, l_ankle_pitch: -0.2066, l_ankle_roll: -0.0049, r_hip_yaw: -0.0205, r_hip_roll: 0.1815, r_hip_pitch: 0.3535, r_knee: 0.7309, r_ankle_pitch: 0.609,
    r_ankle_roll: -0.1036}
- beat: 2.5
  pose: {head_pan: -0.0577, head_tilt: -0.1582, l_shoulder_pitch: 0.8178, l_shoulder_roll: 0.522, l_elbow: 1.6228, r_shoulder_pitch: 1.6803, r_shoulder_roll: -0.234, r_elbow: 1.9905, l_hip_yaw: -0.031,
    l_hip_roll: 0.0757, l_hip_pitch: 0.9071, l_knee: 0.4693, l_ankle_pitch: -0.207, l_ankle_roll: -0.0008, r_hip_yaw: -0.008, r_hip_roll: 0.1722, r_hip_pitch: 0.3624, r_knee: 0.737, r_ankle_pitch: 0.6083,
    r_ankle_roll: -0.1}
- beat: 2.625
  pose: {head_pan: -0.0578, head_tilt: -0.1601, l_shoulder_pitch: 0.8104, l_shoulder_roll: 0.511, l_elbow: 1.6211, r_shoulder_pitch: 1.6772, r_shoulder_roll: -0.2397, r_elbow: 1.9906, l_hip_yaw: -0.0225,
    l_hip_roll: 0.0623, l_hip_pitch: 0.9056, l_knee: 0.4631, l_ankle_pitch: -0.2092, l_ankle_roll: 0.0046, r_hip_yaw: 0.0009, r_hip_roll: 0.1594, r_hip_pitch: 0.3733, r_knee: 0.7484, r_ankle_pitch: 0.6109,
    r_ankle_roll: -0.0952}
- beat: 2.75
  pose: {head_pan: -0.0567, head_tilt: -0.1604, l_shoulder_pitch: 0.8071, l_shoulder_roll: 0.5055, l_elbow: 1.6211, r_shoulder_pitch: 1.6793, r_shoulder_roll: -0.2433, r_elbow: 1.9894, l_hip_yaw: -0.0205,
    l_hip_roll: 0.0516, l_hip_pitch: 0.9046, l_knee: 0.4573, l_ankle_pitch: -0.2122, l_ankle_roll: 0.0088, r_hip_yaw: 0.0031, r_hip_roll: 0.1491, r_hip_pitch: 0.3821, r_knee: 0.7596, r_ankle_pitch: 0.615,
    r_ankle_roll: -0.0914}
- beat: 2.875
  pose: {head_pan: -0.0555, head_tilt: -0.1603, l_shoulder_pitch: 0.8061, l_shoulder_roll: 0.5038, l_elbow: 1.622, r_shoulder_pitch: 1.683, r_shoulder_roll: -0.2443, r_elbow: 1.989, l_hip_yaw: -0.0212,
    l_hip_roll: 0.0452, l_hip_pitch: 0.9043, l_knee: 0.4533, l_ankle_pitch: -0.2146, l_ankle_roll: 0.0112, r_hip_yaw: 0.0026, r_hip_roll: 0.1429, r_hip_pitch: 0.3876, r_knee: 0.7674, r_ankle_pitch: 0.6184,
    r_ankle_roll: -0.0893}
- beat: 3
  pose: {head_pan: -0.0547, head_tilt: -0.1601, l_shoulder_pitch: 0.8064, l_shoulder_roll: 0.5038, l_elbow: 1.6224, r_shoulder_pitch: 1.6853, r_shoulder_roll: -0.2443, r_elbow: 1.989, l_hip_yaw: -0.0223,
    l_hip_roll: 0.0419, l_hip_pitch: 0.9042, l_knee: 0.4511, l_ankle_pitch: -0.216, l_ankle_roll: 0.0125, r_hip_yaw: 0.0015, r_hip_roll: 0.1397, r_hip_pitch: 0.3905, r_knee: 0.7718, r_ankle_pitch: 0.6205,
    r_ankle_roll: -0.0882}
- beat: 3.125
  pose: {head_pan: -0.0539, head_tilt: -0.1599, l_shoulder_pitch: 0.8072, l_shoulder_roll: 0.5043, l_elbow: 1.6226, r_shoulder_pitch: 1.6877, r_shoulder_roll: -0.2442, r_elbow: 1.9892, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0388, l_hip_pitch: 0.9041, l_knee: 0.449, l_ankle_pitch: -0.2174, l_ankle_roll: 0.0136, r_hip_yaw: 0.0002, r_hip_roll: 0.1367, r_hip_pitch: 0.3932, r_knee: 0.7761, r_ankle_pitch: 0.6227,
    r_ankle_roll: -0.0872}
- beat: 3.25
  pose: {head_pan: -0.0524, head_tilt: -0.159, l_shoulder_pitch: 0.8103, l_shoulder_roll: 0.5069, l_elbow: 1.6223, r_shoulder_pitch: 1.691, r_shoulder_roll: -0.2433, r_elbow: 1.9896, l_hip_yaw: -0.027,
    l_hip_roll: 0.0347, l_hip_pitch: 0.9036, l_knee: 0.4466, l_ankle_pitch: -0.2191, l_ankle_roll: 0.015, r_hip_yaw: -0.003, r_hip_roll: 0.1328, r_hip_pitch: 0.3956, r_knee: 0.7817, r_ankle_pitch: 0.626,
    r_ankle_roll: -0.0859}
- beat: 3.375
  pose: {head_pan: -0.0502, head_tilt: -0.1569, l_shoulder_pitch: 0.8158, l_shoulder_roll: 0.5125, l_elbow: 1.6205, r_shoulder_pitch: 1.6952, r_shoulder_roll: -0.2408, r_elbow: 1.9893, l_hip_yaw: -0.0326,
    l_hip_roll: 0.0307, l_hip_pitch: 0.9009, l_knee: 0.4463, l_ankle_pitch: -0.2188, l_ankle_roll: 0.0163, r_hip_yaw: -0.0089, r_hip_roll: 0.129, r_hip_pitch: 0.393, r_knee: 0.7857, r_ankle_pitch: 0.6302,
    r_ankle_roll: -0.0848}
- beat: 3.5
  pose: {head_pan: -0.049, head_tilt: -0.1565, l_shoulder_pitch: 0.8195, l_shoulder_roll: 0.5194, l_elbow: 1.6162, r_shoulder_pitch: 1.6975, r_shoulder_roll: -0.2348, r_elbow: 1.9839, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0291, l_hip_pitch: 0.8922, l_knee: 0.4535, l_ankle_pitch: -0.2119, l_ankle_roll: 0.0165, r_hip_yaw: -0.0167, r_hip_roll: 0.1275, r_hip_pitch: 0.3755, r_knee: 0.7801, r_ankle_pitch: 0.6332,
    r_ankle_roll: -0.0845}
- beat: 3.625
  pose: {head_pan: -0.0476, head_tilt: -0.1596, l_shoulder_pitch: 0.8159, l_shoulder_roll: 0.5248, l_elbow: 1.6137, r_shoulder_pitch: 1.6955, r_shoulder_roll: -0.2268, r_elbow: 1.9776, l_hip_yaw: -0.0469,
    l_hip_roll: 0.0266, l_hip_pitch: 0.8808, l_knee: 0.4631, l_ankle_pitch: -0.2025, l_ankle_roll: 0.0171, r_hip_yaw: -0.0252, r_hip_roll: 0.1252, r_hip_pitch: 0.3528, r_knee: 0.7722, r_ankle_pitch: 0.6363,
    r_ankle_roll: -0.0838}
- beat: 3.75
  pose: {head_pan: -0.047, head_tilt: -0.164, l_shoulder_pitch: 0.8102, l_shoulder_roll: 0.5245, l_elbow: 1.6153, r_shoulder_pitch: 1.6936, r_shoulder_roll: -0.2279, r_elbow: 1.9795, l_hip_yaw: -0.0536,
    l_hip_roll: 0.0235, l_hip_pitch: 0.8728, l_knee: 0.4691, l_ankle_pitch: -0.1964, l_ankle_roll: 0.0181, r_hip_yaw: -0.0328, r_hip_roll: 0.1223, r_hip_pitch: 0.3374, r_knee: 0.7682, r_ankle_pitch: 0.6395,
    r_ankle_roll: -0.0828}
- beat: 3.875
  pose: {head_pan: -0.0475, head_tilt: -0.1664, l_shoulder_pitch: 0.8097, l_shoulder_roll: 0.5219, l_elbow: 1.6188, r_shoulder_pitch: 1.6951, r_shoulder_roll: -0.2344, r_elbow: 1.9847, l_hip_yaw: -0.0579,
    l_hip_roll: 0.0226, l_hip_pitch: 0.8701, l_knee: 0.4711, l_ankle_pitch: -0.1946, l_ankle_roll: 0.0185, r_hip_yaw: -0.0373, r_hip_roll: 0.1214, r_hip_pitch: 0.3315, r_knee: 0.7669, r_ankle_pitch: 0.6413,
    r_ankle_roll: -0.0824}
- beat: 4
  pose: {head_pan: -0.048, head_tilt: -0.1672, l_shoulder_pitch: 0.811, l_shoulder_roll: 0.5199, l_elbow: 1.6217, r_shoulder_pitch: 1.6972, r_shoulder_roll: -0.2391, r_elbow: 1.9883, l_hip_yaw: -0.0602,
    l_hip_roll: 0.0226, l_hip_pitch: 0.8697, l_knee: 0.4712, l_ankle_pitch: -0.1946, l_ankle_roll: 0.0186, r_hip_yaw: -0.0397, r_hip_roll: 0.1213, r_hip_pitch: 0.3303, r_knee: 0.767, r_ankle_pitch: 0.6421,
    r_ankle_roll: -0.0823}
- beat: 4.125
  pose: {head_pan: -0.0484, head_tilt: -0.1675, l_shoulder_pitch: 0.8138, l_shoulder_roll: 0.5176, l_elbow: 1.6252, r_shoulder_pitch: 1.7001, r_shoulder_roll: -0.2439, r_elbow: 1.9916, l_hip_yaw: -0.0621,
    l_hip_roll: 0.0229, l_hip_pitch: 0.8705, l_knee: 0.4702, l_ankle_pitch: -0.1957, l_ankle_roll: 0.0185, r_hip_yaw: -0.0415, r_hip_roll: 0.1216, r_hip_pitch: 0.3314, r_knee: 0.768, r_ankle_pitch: 0.6427,
    r_ankle_roll: -0.0823}
- beat: 4.25
  pose: {head_pan: -0.0488, head_tilt: -0.1671, l_shoulder_pitch: 0.8198, l_shoulder_roll: 0.5141, l_elbow: 1.6312, r_shoulder_pitch: 1.7042, r_shoulder_roll: -0.2498, r_elbow: 1.9947, l_hip_yaw: -0.0643,
    l_hip_roll: 0.0239, l_hip_pitch: 0.874, l_knee: 0.4665, l_ankle_pitch: -0.1996, l_ankle_roll: 0.0182, r_hip_yaw: -0.0434, r_hip_roll: 0.1225, r_hip_pitch: 0.3375, r_knee: 0.7716, r_ankle_pitch: 0.6434,
    r_ankle_roll: -0.0825}
- beat: 4.375
  pose: {head_pan: -0.0485, head_tilt: -0.1654, l_shoulder_pitch: 0.8288, l_shoulder_roll: 0.5118, l_elbow: 1.6388, r_shoulder_pitch: 1.7051, r_shoulder_roll: -0.253, r_elbow: 1.9947, l_hip_yaw: -0.0652,
    l_hip_roll: 0.026, l_hip_pitch: 0.8832, l_knee: 0.4573, l_ankle_pitch: -0.209, l_ankle_roll: 0.0175, r_hip_yaw: -0.0433, r_hip_roll: 0.1244, r_hip_pitch: 0.3556, r_knee: 0.7809, r_ankle_pitch: 0.6439,
    r_ankle_roll: -0.0833}
- beat: 4.5
  pose: {head_pan: -0.0486, head_tilt: -0.1608, l_shoulder_pitch: 0.8434, l_shoulder_roll: 0.52, l_elbow: 1.6426, r_shoulder_pitch: 1.7057, r_shoulder_roll: -0.2538, r_elbow: 1.9956, l_hip_yaw: -0.063,
    l_hip_roll: 0.0291, l_hip_pitch: 0.8985, l_knee: 0.443, l_ankle_pitch: -0.2235, l_ankle_roll: 0.0164, r_hip_yaw: -0.0397, r_hip_roll: 0.1273, r_hip_pitch: 0.3861, r_knee: 0.796, r_ankle_pitch: 0.6437,
    r_ankle_roll: -0.0846}
- beat: 4.625
  pose: {head_pan: -0.0493, head_tilt: -0.1508, l_shoulder_pitch: 0.8685, l_shoulder_roll: 0.5327, l_elbow: 1.64, r_shoulder_pitch: 1.7115, r_shoulder_roll: -0.2527, r_elbow: 1.9956, l_hip_yaw: -0.0603,
    l_hip_roll: 0.0311, l_hip_pitch: 0.9149, l_knee: 0.4281, l_ankle_pitch: -0.2387, l_ankle_roll: 0.0155, r_hip_yaw: -0.0353, r_hip_roll: 0.1292, r_hip_pitch: 0.4193, r_knee: 0.8135, r_ankle_pitch: 0.6442,
    r_ankle_roll: -0.0857}
- beat: 4.75
  pose: {head_pan: -0.0493, head_tilt: -0.1403, l_shoulder_pitch: 0.8863, l_shoulder_roll: 0.535, l_elbow: 1.6383, r_shoulder_pitch: 1.7128, r_shoulder_roll: -0.251, r_elbow: 1.9933, l_hip_yaw: -0.0615,
    l_hip_roll: 0.0291, l_hip_pitch: 0.9246, l_knee: 0.4179, l_ankle_pitch: -0.249, l_ankle_roll: 0.0162, r_hip_yaw: -0.0354, r_hip_roll: 0.1271, r_hip_pitch: 0.4413, r_knee: 0.8289, r_ankle_pitch: 0.6474,
    r_ankle_roll: -0.0852}
- beat: 4.875
  pose: {head_pan: -0.0487, head_tilt: -0.1342, l_shoulder_pitch: 0.8927, l_shoulder_roll: 0.5316, l_elbow: 1.6376, r_shoulder_pitch: 1.71, r_shoulder_roll: -0.2509, r_elbow: 1.9908, l_hip_yaw: -0.0649,
    l_hip_roll: 0.0265, l_hip_pitch: 0.9276, l_knee: 0.4137, l_ankle_pitch: -0.2532, l_ankle_roll: 0.0171, r_hip_yaw: -0.0385, r_hip_roll: 0.1246, r_hip_pitch: 0.4493, r_knee: 0.8372, r_ankle_pitch: 0.6507,
    r_ankle_roll: -0.0844}
- beat: 5
  pose: {head_pan: -0.0481, head_tilt: -0.1312, l_shoulder_pitch: 0.8952, l_shoulder_roll: 0.5288, l_elbow: 1.6371, r_shoulder_pitch: 1.7074, r_shoulder_roll: -0.2514, r_elbow: 1.9892, l_hip_yaw: -0.0677,
    l_hip_roll: 0.0252, l_hip_pitch: 0.9283, l_knee: 0.4122, l_ankle_pitch: -0.2547, l_ankle_roll: 0.0176, r_hip_yaw: -0.0413, r_hip_roll: 0.1233, r_hip_pitch: 0.4514, r_knee: 0.8409, r_ankle_pitch: 0.6527,
    r_ankle_roll: -0.0839}
- beat: 5.125
  pose: {head_pan: -0.0473, head_tilt: -0.1291, l_shoulder_pitch: 0.897, l_shoulder_roll: 0.5259, l_elbow: 1.6359, r_shoulder_pitch: 1.7046, r_shoulder_roll: -0.2525, r_elbow: 1.9877, l_hip_yaw: -0.0713,
    l_hip_roll: 0.025, l_hip_pitch: 0.9279, l_knee: 0.4121, l_ankle_pitch: -0.2551, l_ankle_roll: 0.0177, r_hip_yaw: -0.045, r_hip_roll: 0.123, r_hip_pitch: 0.4503, r_knee: 0.8422, r_ankle_pitch: 0.6544,
    r_ankle_roll: -0.0838}
- beat: 5.25
  pose: {head_pan: -0.0457, head_tilt: -0.1269, l_shoulder_pitch: 0.9012, l_shoulder_roll: 0.5216, l_elbow: 1.6331, r_shoulder_pitch: 1.7011, r_shoulder_roll: -0.2554, r_elbow: 1.9859, l_hip_yaw: -0.0782,
    l_hip_roll: 0.0269, l_hip_pitch: 0.9263, l_knee: 0.4136, l_ankle_pitch: -0.2545, l_ankle_roll: 0.0168, r_hip_yaw: -0.0522, r_hip_roll: 0.1248, r_hip_pitch: 0.4448, r_knee: 0.841, r_ankle_pitch: 0.6564,
    r_ankle_roll: -0.0845}
- beat: 5.375
  pose: {head_pan: -0.0433, head_tilt: -0.1258, l_shoulder_pitch: 0.9161, l_shoulder_roll: 0.5172, l_elbow: 1.6259, r_shoulder_pitch: 1.7023, r_shoulder_roll: -0.2615, r_elbow: 1.9857, l_hip_yaw: -0.0911,
    l_hip_roll: 0.0382, l_hip_pitch: 0.9244, l_knee: 0.4186, l_ankle_pitch: -0.2524, l_ankle_roll: 0.0123, r_hip_yaw: -0.0657, r_hip_roll: 0.1355, r_hip_pitch: 0.4301, r_knee: 0.8311, r_ankle_pitch: 0.6565,
    r_ankle_roll: -0.0883}
- beat: 5.5
  pose: {head_pan: -0.0412, head_tilt: -0.1274, l_shoulder_pitch: 0.9433, l_shoulder_roll: 0.513, l_elbow: 1.6156, r_shoulder_pitch: 1.7098, r_shoulder_roll: -0.2617, r_elbow: 1.9805, l_hip_yaw: -0.1071,
    l_hip_roll: 0.059, l_hip_pitch: 0.9263, l_knee: 0.4239, l_ankle_pitch: -0.2521, l_ankle_roll: 0.004, r_hip_yaw: -0.0822, r_hip_roll: 0.1553, r_hip_pitch: 0.4152, r_knee: 0.8164, r_ankle_pitch: 0.6541,
    r_ankle_roll: -0.0954}
- beat: 5.625
  pose: {head_pan: -0.041, head_tilt: -0.1322, l_shoulder_pitch: 0.9498, l_shoulder_roll: 0.5098, l_elbow: 1.6101, r_shoulder_pitch: 1.7085, r_shoulder_roll: -0.2457, r_elbow: 1.9656, l_hip_yaw: -0.113,
    l_hip_roll: 0.0714, l_hip_pitch: 0.9272, l_knee: 0.4277, l_ankle_pitch: -0.2511, l_ankle_roll: -0.0011, r_hip_yaw: -0.0884, r_hip_roll: 0.1671, r_hip_pitch: 0.4065, r_knee: 0.8062, r_ankle_pitch: 0.651,
    r_ankle_roll: -0.0998}
- beat: 5.75
  pose: {head_pan: -0.0425, head_tilt: -0.1374, l_shoulder_pitch: 0.9403, l_shoulder_roll: 0.5073, l_elbow: 1.6088, r_shoulder_pitch: 1.7047, r_shoulder_roll: -0.2385, r_elbow: 1.9591, l_hip_yaw: -0.1116,
    l_hip_roll: 0.0734, l_hip_pitch: 0.9267, l_knee: 0.4293, l_ankle_pitch: -0.2499, l_ankle_roll: -0.0019, r_hip_yaw: -0.0871, r_hip_roll: 0.1691, r_hip_pitch: 0.4038, r_knee: 0.8025, r_ankle_pitch: 0.6492,
    r_ankle_roll: -0.1005}
- beat: 5.875
  pose: {head_pan: -0.0435, head_tilt: -0.1401, l_shoulder_pitch: 0.932, l_shoulder_roll: 0.5056, l_elbow: 1.6078, r_shoulder_pitch: 1.7015, r_shoulder_roll: -0.2394, r_elbow: 1.9576, l_hip_yaw: -0.1107,
    l_hip_roll: 0.0722, l_hip_pitch: 0.9265, l_knee: 0.4288, l_ankle_pitch: -0.25, l_ankle_roll: -0.0013, r_hip_yaw: -0.0862, r_hip_roll: 0.1679, r_hip_pitch: 0.4047, r_knee: 0.8035, r_ankle_pitch: 0.6494,
    r_ankle_roll: -0.1001}
- beat: 6
  pose: {head_pan: -0.0439, head_tilt: -0.1413, l_shoulder_pitch: 0.9271, l_shoulder_roll: 0.5052, l_elbow: 1.6068, r_shoulder_pitch: 1.6991, r_shoulder_roll: -0.2412, r_elbow: 1.9569, l_hip_yaw: -0.1105,
    l_hip_roll: 0.0706, l_hip_pitch: 0.9266, l_knee: 0.4279, l_ankle_pitch: -0.2505, l_ankle_roll: -0.0007, r_hip_yaw: -0.0859, r_hip_roll: 0.1663, r_hip_pitch: 0.4063, r_knee: 0.8054, r_ankle_pitch: 0.6501,
    r_ankle_roll: -0.0995}
- beat: 6.125
  pose: {head_pan: -0.0442, head_tilt: -0.1421, l_shoulder_pitch: 0.9225, l_shoulder_roll: 0.5051, l_elbow: 1.6057, r_shoulder_pitch: 1.6969, r_shoulder_roll: -0.2432, r_elbow: 1.9563, l_hip_yaw: -0.1104,
    l_hip_roll: 0.0686, l_hip_pitch: 0.9268, l_knee: 0.4268, l_ankle_pitch: -0.2513, l_ankle_roll: 0.0001, r_hip_yaw: -0.0857, r_hip_roll: 0.1645, r_hip_pitch: 0.4084, r_knee: 0.8079, r_ankle_pitch: 0.651,
    r_ankle_roll: -0.0988}
- beat: 6.25
  pose: {head_pan: -0.0442, head_tilt: -0.1431, l_shoulder_pitch: 0.9158, l_shoulder_roll: 0.5061, l_elbow: 1.6038, r_shoulder_pitch: 1.6944, r_shoulder_roll: -0.2466, r_elbow: 1.9559, l_hip_yaw: -0.1107,
    l_hip_roll: 0.0647, l_hip_pitch: 0.9271, l_knee: 0.4245, l_ankle_pitch: -0.2528, l_ankle_roll: 0.0016, r_hip_yaw: -0.086, r_hip_roll: 0.1607, r_hip_pitch: 0.4125, r_knee: 0.8131, r_ankle_pitch: 0.6532,
    r_ankle_roll: -0.0975}
- beat: 6.375
  pose: {head_pan: -0.0437, head_tilt: -0.1442, l_shoulder_pitch: 0.9099, l_shoulder_roll: 0.5101, l_elbow: 1.6014, r_shoulder_pitch: 1.6966, r_shoulder_roll: -0.2503, r_elbow: 1.9573, l_hip_yaw: -0.1123,
    l_hip_roll: 0.0584, l_hip_pitch: 0.9273, l_knee: 0.4211, l_ankle_pitch: -0.255, l_ankle_roll: 0.004, r_hip_yaw: -0.0873, r_hip_roll: 0.1546, r_hip_pitch: 0.4181, r_knee: 0.8214, r_ankle_pitch: 0.6571,
    r_ankle_roll: -0.0954}
- beat: 6.5
  pose: {head_pan: -0.043, head_tilt: -0.1466, l_shoulder_pitch: 0.9117, l_shoulder_roll: 0.5195, l_elbow: 1.5978, r_shoulder_pitch: 1.7104, r_shoulder_roll: -0.2499, r_elbow: 1.9612, l_hip_yaw: -0.1166,
    l_hip_roll: 0.0531, l_hip_pitch: 0.9252, l_knee: 0.4202, l_ankle_pitch: -0.2551, l_ankle_roll: 0.0057, r_hip_yaw: -0.0918, r_hip_roll: 0.1494, r_hip_pitch: 0.4176, r_knee: 0.8265, r_ankle_pitch: 0.6613,
    r_ankle_roll: -0.0937}
- beat: 6.625
  pose: {head_pan: -0.0437, head_tilt: -0.1532, l_shoulder_pitch: 0.9237, l_shoulder_roll: 0.5333, l_elbow: 1.5822, r_shoulder_pitch: 1.7232, r_shoulder_roll: -0.2451, r_elbow: 1.9624, l_hip_yaw: -0.1253,
    l_hip_roll: 0.0541, l_hip_pitch: 0.917, l_knee: 0.4283, l_ankle_pitch: -0.2479, l_ankle_roll: 0.0048, r_hip_yaw: -0.1015, r_hip_roll: 0.1502, r_hip_pitch: 0.3976, r_knee: 0.8173, r_ankle_pitch: 0.6629,
    r_ankle_roll: -0.0942}
- beat: 6.75
  pose: {head_pan: -0.0456, head_tilt: -0.1611, l_shoulder_pitch: 0.9386, l_shoulder_roll: 0.5486, l_elbow: 1.5592, r_shoulder_pitch: 1.7275, r_shoulder_roll: -0.2408, r_elbow: 1.9616, l_hip_yaw: -0.1363,
    l_hip_roll: 0.0611, l_hip_pitch: 0.9045, l_knee: 0.4447, l_ankle_pitch: -0.2343, l_ankle_roll: 0.0014, r_hip_yaw: -0.1141, r_hip_roll: 0.1566, r_hip_pitch: 0.3618, r_knee: 0.795, r_ankle_pitch: 0.6612,
    r_ankle_roll: -0.0966}
- beat: 6.875
  pose: {head_pan: -0.0466, head_tilt: -0.1666, l_shoulder_pitch: 0.9481, l_shoulder_roll: 0.5578, l_elbow: 1.5444, r_shoulder_pitch: 1.7304, r_shoulder_roll: -0.2388, r_elbow: 1.9619, l_hip_yaw: -0.1449,
    l_hip_roll: 0.0668, l_hip_pitch: 0.8958, l_knee: 0.4573, l_ankle_pitch: -0.224, l_ankle_roll: -0.0013, r_hip_yaw: -0.1239, r_hip_roll: 0.1619, r_hip_pitch: 0.335, r_knee: 0.7779, r_ankle_pitch: 0.6596,
    r_ankle_roll: -0.0985}
- beat: 7
  pose: {head_pan: -0.047, head_tilt: -0.1699, l_shoulder_pitch: 0.953, l_shoulder_roll: 0.5616, l_elbow: 1.5373, r_shoulder_pitch: 1.733, r_shoulder_roll: -0.2384, r_elbow: 1.9631, l_hip_yaw: -0.1503,
    l_hip_roll: 0.07, l_hip_pitch: 0.8911, l_knee: 0.4645, l_ankle_pitch: -0.2183, l_ankle_roll: -0.0027, r_hip_yaw: -0.13, r_hip_roll: 0.1647, r_hip_pitch: 0.32, r_knee: 0.7684, r_ankle_pitch: 0.659, r_ankle_roll: -0.0996}
- beat: 7.125
  pose: {head_pan: -0.0474, head_tilt: -0.1732, l_shoulder_pitch: 0.9573, l_shoulder_roll: 0.5641, l_elbow: 1.5316, r_shoulder_pitch: 1.7361, r_shoulder_roll: -0.2387, r_elbow: 1.9649, l_hip_yaw: -0.1558,
    l_hip_roll: 0.073, l_hip_pitch: 0.8867, l_knee: 0.4714, l_ankle_pitch: -0.213, l_ankle_roll: -0.0041, r_hip_yaw: -0.1361, r_hip_roll: 0.1674, r_hip_pitch: 0.3059, r_knee: 0.7597, r_ankle_pitch: 0.6585,
    r_ankle_roll: -0.1005}
- beat: 7.25
  pose: {head_pan: -0.0481, head_tilt: -0.1784, l_shoulder_pitch: 0.9626, l_shoulder_roll: 0.5643, l_elbow: 1.5266, r_shoulder_pitch: 1.7423, r_shoulder_roll: -0.242, r_elbow: 1.97, l_hip_yaw: -0.1646,
    l_hip_roll: 0.0774, l_hip_pitch: 0.8811, l_knee: 0.4811, l_ankle_pitch: -0.2057, l_ankle_roll: -0.006, r_hip_yaw: -0.1459, r_hip_roll: 0.1712, r_hip_pitch: 0.286, r_knee: 0.7476, r_ankle_pitch: 0.6581,
    r_ankle_roll: -0.1017}
- beat: 7.375
  pose: {head_pan: -0.0493, head_tilt: -0.184, l_shoulder_pitch: 0.9663, l_shoulder_roll: 0.5589, l_elbow: 1.5283, r_shoulder_pitch: 1.7535, r_shoulder_roll: -0.252, r_elbow: 1.9808, l_hip_yaw: -0.1758,
    l_hip_roll: 0.0838, l_hip_pitch: 0.8766, l_knee: 0.4913, l_ankle_pitch: -0.1988, l_ankle_roll: -0.0086, r_hip_yaw: -0.158, r_hip_roll: 0.1768, r_hip_pitch: 0.2657, r_knee: 0.7345, r_ankle_pitch: 0.6576,
    r_ankle_roll: -0.1033}
- beat: 7.5
  pose: {head_pan: -0.0488, head_tilt: -0.1851, l_shoulder_pitch: 0.9605, l_shoulder_roll: 0.5531, l_elbow: 1.5393, r_shoulder_pitch: 1.7671, r_shoulder_roll: -0.2582, r_elbow: 1.9904, l_hip_yaw: -0.1791,
    l_hip_roll: 0.0887, l_hip_pitch: 0.8787, l_knee: 0.4916, l_ankle_pitch: -0.1996, l_ankle_roll: -0.0104, r_hip_yaw: -0.1613, r_hip_roll: 0.1813, r_hip_pitch: 0.2648, r_knee: 0.7314, r_ankle_pitch: 0.6566,
    r_ankle_roll: -0.1047}
- beat: 7.625
  pose: {head_pan: -0.0481, head_tilt: -0.1853, l_shoulder_pitch: 0.9498, l_shoulder_roll: 0.5539, l_elbow: 1.5415, r_shoulder_pitch: 1.7742, r_shoulder_roll: -0.2553, r_elbow: 1.9947, l_hip_yaw: -0.1685,
    l_hip_roll: 0.0866, l_hip_pitch: 0.883, l_knee: 0.4845, l_ankle_pitch: -0.2044, l_ankle_roll: -0.0093, r_hip_yaw: -0.1499, r_hip_roll: 0.1798, r_hip_pitch: 0.2798, r_knee: 0.738, r_ankle_pitch: 0.6547,
    r_ankle_roll: -0.1043}
- beat: 7.75
  pose: {head_pan: -0.0486, head_tilt: -0.1865, l_shoulder_pitch: 0.9479, l_shoulder_roll: 0.5599, l_elbow: 1.5347, r_shoulder_pitch: 1.7823, r_shoulder_roll: -0.2548, r_elbow: 1.9986, l_hip_yaw: -0.1532,
    l_hip_roll: 0.0799, l_hip_pitch: 0.8858, l_knee: 0.4774, l_ankle_pitch: -0.2081, l_ankle_roll: -0.0063, r_hip_yaw: -0.1338, r_hip_roll: 0.1741, r_hip_pitch: 0.2962, r_knee: 0.7464, r_ankle_pitch: 0.6529,
    r_ankle_roll: -0.1024}
- beat: 7.875
  pose: {head_pan: -0.0491, head_tilt: -0.1873, l_shoulder_pitch: 0.9506, l_shoulder_roll: 0.5664, l_elbow: 1.53, r_shoulder_pitch: 1.79, r_shoulder_roll: -0.2549, r_elbow: 2.0008, l_hip_yaw: -0.1415, l_hip_roll: 0.0741,
    l_hip_pitch: 0.8872, l_knee: 0.4726, l_ankle_pitch: -0.2102, l_ankle_roll: -0.0039, r_hip_yaw: -0.1216, r_hip_roll: 0.1689, r_hip_pitch: 0.3077, r_knee: 0.7527, r_ankle_pitch: 0.6517, r_ankle_roll: -0.1007}
- beat: 8
  pose: {head_pan: -0.0493, head_tilt: -0.1877, l_shoulder_pitch: 0.9531, l_shoulder_roll: 0.5707, l_elbow: 1.5278, r_shoulder_pitch: 1.7953, r_shoulder_roll: -0.2547, r_elbow: 2.0018, l_hip_yaw: -0.1342,
    l_hip_roll: 0.07, l_hip_pitch: 0.888, l_knee: 0.4697, l_ankle_pitch: -0.2115, l_ankle_roll: -0.0022, r_hip_yaw: -0.1139, r_hip_roll: 0.1653, r_hip_pitch: 0.3149, r_knee: 0.7568, r_ankle_pitch: 0.6511,
    r_ankle_roll: -0.0995}
- beat: 8.125
  pose: {head_pan: -0.0494, head_tilt: -0.188, l_shoulder_pitch: 0.9559, l_shoulder_roll: 0.5751, l_elbow: 1.5262, r_shoulder_pitch: 1.8008, r_shoulder_roll: -0.2543, r_elbow: 2.0028, l_hip_yaw: -0.1266,
    l_hip_roll: 0.0655, l_hip_pitch: 0.8887, l_knee: 0.4666, l_ankle_pitch: -0.2128, l_ankle_roll: -0.0003, r_hip_yaw: -0.1061, r_hip_roll: 0.1612, r_hip_pitch: 0.3222, r_knee: 0.7612, r_ankle_pitch: 0.6506,
    r_ankle_roll: -0.0982}
- beat: 8.25
  pose: {head_pan: -0.0494, head_tilt: -0.1881, l_shoulder_pitch: 0.9604, l_shoulder_roll: 0.581, l_elbow: 1.5246, r_shoulder_pitch: 1.809, r_shoulder_roll: -0.2534, r_elbow: 2.0043, l_hip_yaw: -0.114,
    l_hip_roll: 0.0567, l_hip_pitch: 0.8895, l_knee: 0.4614, l_ankle_pitch: -0.2148, l_ankle_roll: 0.0033, r_hip_yaw: -0.0929, r_hip_roll: 0.1531, r_hip_pitch: 0.3347, r_knee: 0.7694, r_ankle_pitch: 0.6502,
    r_ankle_roll: -0.0954}
- beat: 8.375
  pose: {head_pan: -0.0491, head_tilt: -0.1876, l_shoulder_pitch: 0.9669, l_shoulder_roll: 0.5847, l_elbow: 1.5211, r_shoulder_pitch: 1.8142, r_shoulder_roll: -0.2538, r_elbow: 2.0057, l_hip_yaw: -0.0958,
    l_hip_roll: 0.0417, l_hip_pitch: 0.8888, l_knee: 0.4551, l_ankle_pitch: -0.2163, l_ankle_roll: 0.0094, r_hip_yaw: -0.0741, r_hip_roll: 0.1392, r_hip_pitch: 0.3505, r_knee: 0.7815, r_ankle_pitch: 0.6504,
    r_ankle_roll: -0.0904}
- beat: 8.5
  pose: {head_pan: -0.0489, head_tilt: -0.1868, l_shoulder_pitch: 0.9757, l_shoulder_roll: 0.5845, l_elbow: 1.51, r_shoulder_pitch: 1.801, r_shoulder_roll: -0.2589, r_elbow: 2.0014, l_hip_yaw: -0.0765,
    l_hip_roll: 0.0289, l_hip_pitch: 0.8822, l_knee: 0.4575, l_ankle_pitch: -0.2102, l_ankle_roll: 0.0147, r_hip_yaw: -0.0549, r_hip_roll: 0.1272, r_hip_pitch: 0.3512, r_knee: 0.7831, r_ankle_pitch: 0.6481,
    r_ankle_roll: -0.0859}
- beat: 8.625
  pose: {head_pan: -0.0484, head_tilt: -0.1848, l_shoulder_pitch: 0.9826, l_shoulder_roll: 0.5871, l_elbow: 1.501, r_shoulder_pitch: 1.7838, r_shoulder_roll: -0.2672, r_elbow: 1.9967, l_hip_yaw: -0.0582,
    l_hip_roll: 0.0273, l_hip_pitch: 0.8722, l_knee: 0.471, l_ankle_pitch: -0.196, l_ankle_roll: 0.0157, r_hip_yaw: -0.0376, r_hip_roll: 0.1259, r_hip_pitch: 0.3333, r_knee: 0.7668, r_ankle_pitch: 0.6403,
    r_ankle_roll: -0.085}
- beat: 8.75
  pose: {head_pan: -0.0482, head_tilt: -0.1827, l_shoulder_pitch: 0.9829, l_shoulder_roll: 0.5911, l_elbow: 1.5034, r_shoulder_pitch: 1.7759, r_shoulder_roll: -0.2715, r_elbow: 1.9963, l_hip_yaw: -0.0415,
    l_hip_roll: 0.0288, l_hip_pitch: 0.8678, l_knee: 0.4796, l_ankle_pitch: -0.187, l_ankle_roll: 0.0155, r_hip_yaw: -0.0213, r_hip_roll: 0.1274, r_hip_pitch: 0.3245, r_knee: 0.7542, r_ankle_pitch: 0.6325,
    r_ankle_roll: -0.0852}
- beat: 8.875
  pose: {head_pan: -0.0483, head_tilt: -0.1815, l_shoulder_pitch: 0.978, l_shoulder_roll: 0.5939, l_elbow: 1.5098, r_shoulder_pitch: 1.7722, r_shoulder_roll: -0.2708, r_elbow: 1.9957, l_hip_yaw: -0.028,
    l_hip_roll: 0.0266, l_hip_pitch: 0.8669, l_knee: 0.4808, l_ankle_pitch: -0.1843, l_ankle_roll: 0.0165, r_hip_yaw: -0.0077, r_hip_roll: 0.1253, r_hip_pitch: 0.3268, r_knee: 0.7516, r_ankle_pitch: 0.6281,
    r_ankle_roll: -0.0842}
- beat: 9
  pose: {head_pan: -0.0483, head_tilt: -0.1809, l_shoulder_pitch: 0.974, l_shoulder_roll: 0.5953, l_elbow: 1.5141, r_shoulder_pitch: 1.7702, r_shoulder_roll: -0.2695, r_elbow: 1.9952, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0239, l_hip_pitch: 0.8667, l_knee: 0.4803, l_ankle_pitch: -0.1834, l_ankle_roll: 0.0177, r_hip_yaw: 0.0015, r_hip_roll: 0.1226, r_hip_pitch: 0.3306, r_knee: 0.7519, r_ankle_pitch: 0.6258,
    r_ankle_roll: -0.0831}
- beat: 9.125
  pose: {head_pan: -0.0486, head_tilt: -0.1805, l_shoulder_pitch: 0.9701, l_shoulder_roll: 0.5959, l_elbow: 1.5178, r_shoulder_pitch: 1.7688, r_shoulder_roll: -0.2682, r_elbow: 1.9949, l_hip_yaw: -0.0089,
    l_hip_roll: 0.0196, l_hip_pitch: 0.8667, l_knee: 0.4785, l_ankle_pitch: -0.1834, l_ankle_roll: 0.0194, r_hip_yaw: 0.0117, r_hip_roll: 0.1183, r_hip_pitch: 0.3366, r_knee: 0.7542, r_ankle_pitch: 0.6239,
    r_ankle_roll: -0.0814}
- beat: 9.25
  pose: {head_pan: -0.0492, head_tilt: -0.1803, l_shoulder_pitch: 0.9654, l_shoulder_roll: 0.5948, l_elbow: 1.521, r_shoulder_pitch: 1.7668, r_shoulder_roll: -0.2667, r_elbow: 1.9947, l_hip_yaw: 0.0084,
    l_hip_roll: 0.0105, l_hip_pitch: 0.8669, l_knee: 0.4743, l_ankle_pitch: -0.184, l_ankle_roll: 0.023, r_hip_yaw: 0.0294, r_hip_roll: 0.1092, r_hip_pitch: 0.3485, r_knee: 0.76, r_ankle_pitch: 0.6213,
    r_ankle_roll: -0.0778}
- beat: 9.375
  pose: {head_pan: -0.0508, head_tilt: -0.1801, l_shoulder_pitch: 0.9632, l_shoulder_roll: 0.588, l_elbow: 1.5169, r_shoulder_pitch: 1.7641, r_shoulder_roll: -0.2666, r_elbow: 1.995, l_hip_yaw: 0.0349,
    l_hip_roll: -0.0079, l_hip_pitch: 0.8664, l_knee: 0.4663, l_ankle_pitch: -0.1856, l_ankle_roll: 0.0303, r_hip_yaw: 0.0564, r_hip_roll: 0.0906, r_hip_pitch: 0.3692, r_knee: 0.7733, r_ankle_pitch: 0.6194,
    r_ankle_roll: -0.0705}
- beat: 9.5
  pose: {head_pan: -0.0529, head_tilt: -0.1797, l_shoulder_pitch: 0.9645, l_shoulder_roll: 0.5768, l_elbow: 1.5054, r_shoulder_pitch: 1.7642, r_shoulder_roll: -0.2685, r_elbow: 1.9966, l_hip_yaw: 0.0638,
    l_hip_roll: -0.0336, l_hip_pitch: 0.8646, l_knee: 0.4563, l_ankle_pitch: -0.1876, l_ankle_roll: 0.0402, r_hip_yaw: 0.0858, r_hip_roll: 0.0643, r_hip_pitch: 0.3936, r_knee: 0.7923, r_ankle_pitch: 0.6197,
    r_ankle_roll: -0.0602}
- beat: 9.625
  pose: {head_pan: -0.0541, head_tilt: -0.1796, l_shoulder_pitch: 0.9689, l_shoulder_roll: 0.569, l_elbow: 1.4976, r_shoulder_pitch: 1.7702, r_shoulder_roll: -0.2708, r_elbow: 1.9979, l_hip_yaw: 0.0865,
    l_hip_roll: -0.0567, l_hip_pitch: 0.8622, l_knee: 0.4488, l_ankle_pitch: -0.1885, l_ankle_roll: 0.0489, r_hip_yaw: 0.1087, r_hip_roll: 0.0404, r_hip_pitch: 0.4125, r_knee: 0.8087, r_ankle_pitch: 0.621,
    r_ankle_roll: -0.0507}
- beat: 9.75
  pose: {head_pan: -0.0544, head_tilt: -0.1794, l_shoulder_pitch: 0.9725, l_shoulder_roll: 0.5641, l_elbow: 1.4981, r_shoulder_pitch: 1.7765, r_shoulder_roll: -0.2711, r_elbow: 2.0, l_hip_yaw: 0.1016, l_hip_roll: -0.0717,
    l_hip_pitch: 0.8595, l_knee: 0.4454, l_ankle_pitch: -0.1875, l_ankle_roll: 0.0545, r_hip_yaw: 0.1238, r_hip_roll: 0.0247, r_hip_pitch: 0.4222, r_knee: 0.8178, r_ankle_pitch: 0.6217, r_ankle_roll: -0.0445}
- beat: 9.875
  pose: {head_pan: -0.0549, head_tilt: -0.1796, l_shoulder_pitch: 0.9745, l_shoulder_roll: 0.5607, l_elbow: 1.5006, r_shoulder_pitch: 1.7806, r_shoulder_roll: -0.271, r_elbow: 2.0024, l_hip_yaw: 0.1102,
    l_hip_roll: -0.0791, l_hip_pitch: 0.8567, l_knee: 0.4452, l_ankle_pitch: -0.1854, l_ankle_roll: 0.0572, r_hip_yaw: 0.1323, r_hip_roll: 0.0169, r_hip_pitch: 0.4243, r_knee: 0.8205, r_ankle_pitch: 0.6216,
    r_ankle_roll: -0.0413}
- beat: 10
  pose: {head_pan: -0.0553, head_tilt: -0.1801, l_shoulder_pitch: 0.9755, l_shoulder_roll: 0.5584, l_elbow: 1.5022, r_shoulder_pitch: 1.7824, r_shoulder_roll: -0.271, r_elbow: 2.0038, l_hip_yaw: 0.1151,
    l_hip_roll: -0.0824, l_hip_pitch: 0.8543, l_knee: 0.446, l_ankle_pitch: -0.1834, l_ankle_roll: 0.0585, r_hip_yaw: 0.137, r_hip_roll: 0.0134, r_hip_pitch: 0.4235, r_knee: 0.8207, r_ankle_pitch: 0.6213,
    r_ankle_roll: -0.0398}
- beat: 10.125
  pose: {head_pan: -0.0557, head_tilt: -0.181, l_shoulder_pitch: 0.9759, l_shoulder_roll: 0.5561, l_elbow: 1.5037, r_shoulder_pitch: 1.7833, r_shoulder_roll: -0.271, r_elbow: 2.0047, l_hip_yaw: 0.1196,
    l_hip_roll: -0.0846, l_hip_pitch: 0.8513, l_knee: 0.4481, l_ankle_pitch: -0.1804, l_ankle_roll: 0.0593, r_hip_yaw: 0.1413, r_hip_roll: 0.011, r_hip_pitch: 0.4203, r_knee: 0.8191, r_ankle_pitch: 0.6207,
    r_ankle_roll: -0.0387}
- beat: 10.25
  pose: {head_pan: -0.0565, head_tilt: -0.1833, l_shoulder_pitch: 0.9755, l_shoulder_roll: 0.5523, l_elbow: 1.506, r_shoulder_pitch: 1.7829, r_shoulder_roll: -0.2712, r_elbow: 2.0051, l_hip_yaw: 0.1268,
    l_hip_roll: -0.086, l_hip_pitch: 0.8445, l_knee: 0.4538, l_ankle_pitch: -0.1735, l_ankle_roll: 0.0598, r_hip_yaw: 0.1478, r_hip_roll: 0.0092, r_hip_pitch: 0.4104, r_knee: 0.8133, r_ankle_pitch: 0.6193,
    r_ankle_roll: -0.0377}
- beat: 10.375
  pose: {head_pan: -0.0575, head_tilt: -0.1872, l_shoulder_pitch: 0.9709, l_shoulder_roll: 0.5487, l_elbow: 1.5104, r_shoulder_pitch: 1.7785, r_shoulder_roll: -0.2725, r_elbow: 2.0045, l_hip_yaw: 0.1356,
    l_hip_roll: -0.0824, l_hip_pitch: 0.8308, l_knee: 0.4682, l_ankle_pitch: -0.1586, l_ankle_roll: 0.0585, r_hip_yaw: 0.1552, r_hip_roll: 0.0125, r_hip_pitch: 0.3841, r_knee: 0.7968, r_ankle_pitch: 0.616,
    r_ankle_roll: -0.0385}
- beat: 10.5
  pose: {head_pan: -0.0575, head_tilt: -0.191, l_shoulder_pitch: 0.9628, l_shoulder_roll: 0.5444, l_elbow: 1.5196, r_shoulder_pitch: 1.7735, r_shoulder_roll: -0.2781, r_elbow: 2.0067, l_hip_yaw: 0.1391,
    l_hip_roll: -0.0734, l_hip_pitch: 0.8168, l_knee: 0.4857, l_ankle_pitch: -0.1421, l_ankle_roll: 0.0552, r_hip_yaw: 0.1572, r_hip_roll: 0.0215, r_hip_pitch: 0.3514, r_knee: 0.7757, r_ankle_pitch: 0.6127,
    r_ankle_roll: -0.0415}
- beat: 10.625
  pose: {head_pan: -0.0564, head_tilt: -0.1942, l_shoulder_pitch: 0.9609, l_shoulder_roll: 0.5357, l_elbow: 1.5258, r_shoulder_pitch: 1.7742, r_shoulder_roll: -0.2884, r_elbow: 2.0107, l_hip_yaw: 0.1308,
    l_hip_roll: -0.0642, l_hip_pitch: 0.814, l_knee: 0.493, l_ankle_pitch: -0.1376, l_ankle_roll: 0.0521, r_hip_yaw: 0.1485, r_hip_roll: 0.0313, r_hip_pitch: 0.3363, r_knee: 0.7652, r_ankle_pitch: 0.6119,
    r_ankle_roll: -0.045}
- beat: 10.75
  pose: {head_pan: -0.0556, head_tilt: -0.1933, l_shoulder_pitch: 0.9667, l_shoulder_roll: 0.5354, l_elbow: 1.5316, r_shoulder_pitch: 1.7783, r_shoulder_roll: -0.293, r_elbow: 2.0128, l_hip_yaw: 0.1178,
    l_hip_roll: -0.0545, l_hip_pitch: 0.8219, l_knee: 0.4906, l_ankle_pitch: -0.1436, l_ankle_roll: 0.0487, r_hip_yaw: 0.1361, r_hip_roll: 0.0417, r_hip_pitch: 0.3395, r_knee: 0.7633, r_ankle_pitch: 0.6114,
    r_ankle_roll: -0.0492}
- beat: 10.875
  pose: {head_pan: -0.0551, head_tilt: -0.1913, l_shoulder_pitch: 0.9728, l_shoulder_roll: 0.5393, l_elbow: 1.5374, r_shoulder_pitch: 1.78, r_shoulder_roll: -0.2927, r_elbow: 2.0131, l_hip_yaw: 0.1083,
    l_hip_roll: -0.0465, l_hip_pitch: 0.8301, l_knee: 0.487, l_ankle_pitch: -0.1501, l_ankle_roll: 0.0458, r_hip_yaw: 0.1271, r_hip_roll: 0.05, r_hip_pitch: 0.3458, r_knee: 0.7633, r_ankle_pitch: 0.6105,
    r_ankle_roll: -0.0526}
- beat: 11
  pose: {head_pan: -0.0548, head_tilt: -0.1896, l_shoulder_pitch: 0.9771, l_shoulder_roll: 0.5422, l_elbow: 1.5413, r_shoulder_pitch: 1.7804, r_shoulder_roll: -0.2915, r_elbow: 2.013, l_hip_yaw: 0.102,
    l_hip_roll: -0.0412, l_hip_pitch: 0.8359, l_knee: 0.4842, l_ankle_pitch: -0.1547, l_ankle_roll: 0.0438, r_hip_yaw: 0.1213, r_hip_roll: 0.0555, r_hip_pitch: 0.3508, r_knee: 0.7637, r_ankle_pitch: 0.61,
    r_ankle_roll: -0.0548}
- beat: 11.125
  pose: {head_pan: -0.0546, head_tilt: -0.1877, l_shoulder_pitch: 0.9815, l_shoulder_roll: 0.545, l_elbow: 1.5453, r_shoulder_pitch: 1.7806, r_shoulder_roll: -0.2902, r_elbow: 2.0127, l_hip_yaw: 0.0955,
    l_hip_roll: -0.0358, l_hip_pitch: 0.8419, l_knee: 0.4812, l_ankle_pitch: -0.1597, l_ankle_roll: 0.0418, r_hip_yaw: 0.1153, r_hip_roll: 0.0611, r_hip_pitch: 0.3561, r_knee: 0.7644, r_ankle_pitch: 0.6095,
    r_ankle_roll: -0.0571}
- beat: 11.25
  pose: {head_pan: -0.0544, head_tilt: -0.1839, l_shoulder_pitch: 0.9884, l_shoulder_roll: 0.5484, l_elbow: 1.552, r_shoulder_pitch: 1.7801, r_shoulder_roll: -0.2873, r_elbow: 2.012, l_hip_yaw: 0.0835,
    l_hip_roll: -0.0269, l_hip_pitch: 0.8525, l_knee: 0.4751, l_ankle_pitch: -0.1689, l_ankle_roll: 0.0385, r_hip_yaw: 0.1041, r_hip_roll: 0.0704, r_hip_pitch: 0.3663, r_knee: 0.7668, r_ankle_pitch: 0.6094,
    r_ankle_roll: -0.061}
- beat: 11.375
  pose: {head_pan: -0.0546, head_tilt: -0.1773, l_shoulder_pitch: 0.995, l_shoulder_roll: 0.5487, l_elbow: 1.5613, r_shoulder_pitch: 1.7758, r_shoulder_roll: -0.2823, r_elbow: 2.0108, l_hip_yaw: 0.0618,
    l_hip_roll: -0.0145, l_hip_pitch: 0.8692, l_knee: 0.4636, l_ankle_pitch: -0.1851, l_ankle_roll: 0.0338, r_hip_yaw: 0.0838, r_hip_roll: 0.0833, r_hip_pitch: 0.3843, r_knee: 0.7746, r_ankle_pitch: 0.6116,
    r_ankle_roll: -0.0664}
- beat: 11.5
  pose: {head_pan: -0.0551, head_tilt: -0.1699, l_shoulder_pitch: 0.993, l_shoulder_roll: 0.5426, l_elbow: 1.5681, r_shoulder_pitch: 1.7633, r_shoulder_roll: -0.2768, r_elbow: 2.0089, l_hip_yaw: 0.029,
    l_hip_roll: -0.0022, l_hip_pitch: 0.8881, l_knee: 0.448, l_ankle_pitch: -0.206, l_ankle_roll: 0.0291, r_hip_yaw: 0.0525, r_hip_roll: 0.0961, r_hip_pitch: 0.4061, r_knee: 0.7904, r_ankle_pitch: 0.6194,
    r_ankle_roll: -0.0719}
- beat: 11.625
  pose: {head_pan: -0.0542, head_tilt: -0.1659, l_shoulder_pitch: 0.9841, l_shoulder_roll: 0.5399, l_elbow: 1.5649, r_shoulder_pitch: 1.7505, r_shoulder_roll: -0.2694, r_elbow: 2.0041, l_hip_yaw: -0.0092,
    l_hip_roll: 0.0119, l_hip_pitch: 0.9002, l_knee: 0.4388, l_ankle_pitch: -0.221, l_ankle_roll: 0.0233, r_hip_yaw: 0.0151, r_hip_roll: 0.1104, r_hip_pitch: 0.4133, r_knee: 0.8013, r_ankle_pitch: 0.6298,
    r_ankle_roll: -0.0781}
- beat: 11.75
  pose: {head_pan: -0.0527, head_tilt: -0.1644, l_shoulder_pitch: 0.9816, l_shoulder_roll: 0.5432, l_elbow: 1.5556, r_shoulder_pitch: 1.7432, r_shoulder_roll: -0.2612, r_elbow: 1.9988, l_hip_yaw: -0.0419,
    l_hip_roll: 0.0303, l_hip_pitch: 0.9042, l_knee: 0.4405, l_ankle_pitch: -0.2256, l_ankle_roll: 0.0157, r_hip_yaw: -0.0179, r_hip_roll: 0.1284, r_hip_pitch: 0.4013, r_knee: 0.7969, r_ankle_pitch: 0.6356,
    r_ankle_roll: -0.0853}
- beat: 11.875
  pose: {head_pan: -0.0518, head_tilt: -0.1636, l_shoulder_pitch: 0.9844, l_shoulder_roll: 0.5455, l_elbow: 1.5489, r_shoulder_pitch: 1.739, r_shoulder_roll: -0.2569, r_elbow: 1.9965, l_hip_yaw: -0.0638,
    l_hip_roll: 0.0462, l_hip_pitch: 0.9057, l_knee: 0.4448, l_ankle_pitch: -0.2262, l_ankle_roll: 0.009, r_hip_yaw: -0.0402, r_hip_roll: 0.1437, r_hip_pitch: 0.3873, r_knee: 0.788, r_ankle_pitch: 0.6375,
    r_ankle_roll: -0.0912}
- beat: 12
  pose: {head_pan: -0.0513, head_tilt: -0.1632, l_shoulder_pitch: 0.9868, l_shoulder_roll: 0.5463, l_elbow: 1.5456, r_shoulder_pitch: 1.7363, r_shoulder_roll: -0.2549, r_elbow: 1.9954, l_hip_yaw: -0.0769,
    l_hip_roll: 0.0566, l_hip_pitch: 0.9065, l_knee: 0.448, l_ankle_pitch: -0.2262, l_ankle_roll: 0.0048, r_hip_yaw: -0.0538, r_hip_roll: 0.1535, r_hip_pitch: 0.378, r_knee: 0.7815, r_ankle_pitch: 0.6383,
    r_ankle_roll: -0.0948}
- beat: 12.125
  pose: {head_pan: -0.0507, head_tilt: -0.1628, l_shoulder_pitch: 0.989, l_shoulder_roll: 0.5468, l_elbow: 1.5429, r_shoulder_pitch: 1.7334, r_shoulder_roll: -0.253, r_elbow: 1.9941, l_hip_yaw: -0.0901,
    l_hip_roll: 0.067, l_hip_pitch: 0.9073, l_knee: 0.4514, l_ankle_pitch: -0.226, l_ankle_roll: 0.0004, r_hip_yaw: -0.0673, r_hip_roll: 0.1634, r_hip_pitch: 0.3684, r_knee: 0.7747, r_ankle_pitch: 0.6389,
    r_ankle_roll: -0.0985}
- beat: 12.25
  pose: {head_pan: -0.0497, head_tilt: -0.162, l_shoulder_pitch: 0.9884, l_shoulder_roll: 0.5476, l_elbow: 1.5419, r_shoulder_pitch: 1.7275, r_shoulder_roll: -0.2491, r_elbow: 1.9904, l_hip_yaw: -0.1105,
    l_hip_roll: 0.0827, l_hip_pitch: 0.9084, l_knee: 0.4565, l_ankle_pitch: -0.2257, l_ankle_roll: -0.0061, r_hip_yaw: -0.0882, r_hip_roll: 0.178, r_hip_pitch: 0.3535, r_knee: 0.7644, r_ankle_pitch: 0.6399,
    r_ankle_roll: -0.1039}
- beat: 12.375
  pose: {head_pan: -0.0487, head_tilt: -0.1606, l_shoulder_pitch: 0.9778, l_shoulder_roll: 0.5516, l_elbow: 1.546, r_shoulder_pitch: 1.7182, r_shoulder_roll: -0.2422, r_elbow: 1.9844, l_hip_yaw: -0.1353,
    l_hip_roll: 0.1006, l_hip_pitch: 0.9095, l_knee: 0.4626, l_ankle_pitch: -0.2252, l_ankle_roll: -0.0138, r_hip_yaw: -0.1138, r_hip_roll: 0.1943, r_hip_pitch: 0.3358, r_knee: 0.7526, r_ankle_pitch: 0.6416,
    r_ankle_roll: -0.1098}
- beat: 12.5
  pose: {head_pan: -0.0498, head_tilt: -0.1599, l_shoulder_pitch: 0.9656, l_shoulder_roll: 0.5552, l_elbow: 1.5484, r_shoulder_pitch: 1.7121, r_shoulder_roll: -0.2428, r_elbow: 1.9858, l_hip_yaw: -0.1547,
    l_hip_roll: 0.112, l_hip_pitch: 0.9102, l_knee: 0.466, l_ankle_pitch: -0.2254, l_ankle_roll: -0.0187, r_hip_yaw: -0.1338, r_hip_roll: 0.2044, r_hip_pitch: 0.3239, r_knee: 0.746, r_ankle_pitch: 0.6441,
    r_ankle_roll: -0.1134}
- beat: 12.625
  pose: {head_pan: -0.0503, head_tilt: -0.1603, l_shoulder_pitch: 0.9627, l_shoulder_roll: 0.5525, l_elbow: 1.548, r_shoulder_pitch: 1.7088, r_shoulder_roll: -0.2492, r_elbow: 1.9903, l_hip_yaw: -0.1699,
    l_hip_roll: 0.1154, l_hip_pitch: 0.9107, l_knee: 0.4647, l_ankle_pitch: -0.2282, l_ankle_roll: -0.0205, r_hip_yaw: -0.1493, r_hip_roll: 0.207, r_hip_pitch: 0.3203, r_knee: 0.7479, r_ankle_pitch: 0.6488,
    r_ankle_roll: -0.1142}
- beat: 12.75
  pose: {head_pan: -0.0495, head_tilt: -0.16, l_shoulder_pitch: 0.9639, l_shoulder_roll: 0.5484, l_elbow: 1.5479, r_shoulder_pitch: 1.7081, r_shoulder_roll: -0.2515, r_elbow: 1.9911, l_hip_yaw: -0.1816,
    l_hip_roll: 0.114, l_hip_pitch: 0.9107, l_knee: 0.4612, l_ankle_pitch: -0.2317, l_ankle_roll: -0.0202, r_hip_yaw: -0.1611, r_hip_roll: 0.205, r_hip_pitch: 0.3209, r_knee: 0.7545, r_ankle_pitch: 0.6546,
    r_ankle_roll: -0.1135}
- beat: 12.875
  pose: {head_pan: -0.0489, head_tilt: -0.1594, l_shoulder_pitch: 0.9651, l_shoulder_roll: 0.5454, l_elbow: 1.5479, r_shoulder_pitch: 1.7096, r_shoulder_roll: -0.2511, r_elbow: 1.9911, l_hip_yaw: -0.189,
    l_hip_roll: 0.1117, l_hip_pitch: 0.9103, l_knee: 0.4587, l_ankle_pitch: -0.2339, l_ankle_roll: -0.0197, r_hip_yaw: -0.1685, r_hip_roll: 0.2025, r_hip_pitch: 0.3216, r_knee: 0.7595, r_ankle_pitch: 0.6587,
    r_ankle_roll: -0.1126}
- beat: 13
  pose: {head_pan: -0.0485, head_tilt: -0.1588, l_shoulder_pitch: 0.9659, l_shoulder_roll: 0.5436, l_elbow: 1.5481, r_shoulder_pitch: 1.7113, r_shoulder_roll: -0.2506, r_elbow: 1.9912, l_hip_yaw: -0.1932,
    l_hip_roll: 0.1103, l_hip_pitch: 0.9099, l_knee: 0.4575, l_ankle_pitch: -0.235, l_ankle_roll: -0.0192, r_hip_yaw: -0.1728, r_hip_roll: 0.2009, r_hip_pitch: 0.3217, r_knee: 0.7624, r_ankle_pitch: 0.6612,
    r_ankle_roll: -0.112}
- beat: 13.125
  pose: {head_pan: -0.0482, head_tilt: -0.1579, l_shoulder_pitch: 0.9666, l_shoulder_roll: 0.5417, l_elbow: 1.5484, r_shoulder_pitch: 1.7138, r_shoulder_roll: -0.2501, r_elbow: 1.9917, l_hip_yaw: -0.1974,
    l_hip_roll: 0.1089, l_hip_pitch: 0.9094, l_knee: 0.4566, l_ankle_pitch: -0.2358, l_ankle_roll: -0.0189, r_hip_yaw: -0.1771, r_hip_roll: 0.1994, r_hip_pitch: 0.3212, r_knee: 0.7647, r_ankle_pitch: 0.6635,
    r_ankle_roll: -0.1115}
- beat: 13.25
  pose: {head_pan: -0.0476, head_tilt: -0.1558, l_shoulder_pitch: 0.968, l_shoulder_roll: 0.5383, l_elbow: 1.5491, r_shoulder_pitch: 1.7188, r_shoulder_roll: -0.2503, r_elbow: 1.9932, l_hip_yaw: -0.2042,
    l_hip_roll: 0.1074, l_hip_pitch: 0.9078, l_knee: 0.4568, l_ankle_pitch: -0.2359, l_ankle_roll: -0.0185, r_hip_yaw: -0.1841, r_hip_roll: 0.1975, r_hip_pitch: 0.3181, r_knee: 0.7665, r_ankle_pitch: 0.6667,
    r_ankle_roll: -0.1107}
- beat: 13.375
  pose: {head_pan: -0.0471, head_tilt: -0.1507, l_shoulder_pitch: 0.9703, l_shoulder_roll: 0.5322, l_elbow: 1.5482, r_shoulder_pitch: 1.7249, r_shoulder_roll: -0.2554, r_elbow: 1.9938, l_hip_yaw: -0.2146,
    l_hip_roll: 0.109, l_hip_pitch: 0.9021, l_knee: 0.4662, l_ankle_pitch: -0.2289, l_ankle_roll: -0.0194, r_hip_yaw: -0.1955, r_hip_roll: 0.1984, r_hip_pitch: 0.2992, r_knee: 0.7572, r_ankle_pitch: 0.6679,
    r_ankle_roll: -0.1107}
- beat: 13.5
  pose: {head_pan: -0.0481, head_tilt: -0.1433, l_shoulder_pitch: 0.9691, l_shoulder_roll: 0.5232, l_elbow: 1.5431, r_shoulder_pitch: 1.7263, r_shoulder_roll: -0.2671, r_elbow: 1.9857, l_hip_yaw: -0.2283,
    l_hip_roll: 0.1195, l_hip_pitch: 0.8873, l_knee: 0.5019, l_ankle_pitch: -0.2022, l_ankle_roll: -0.0236, r_hip_yaw: -0.2116, r_hip_roll: 0.2075, r_hip_pitch: 0.2423, r_knee: 0.7186, r_ankle_pitch: 0.6621,
    r_ankle_roll: -0.1131}
- beat: 13.625
  pose: {head_pan: -0.0495, head_tilt: -0.1408, l_shoulder_pitch: 0.9484, l_shoulder_roll: 0.5175, l_elbow: 1.5416, r_shoulder_pitch: 1.7284, r_shoulder_roll: -0.269, r_elbow: 1.9718, l_hip_yaw: -0.2405,
    l_hip_roll: 0.1328, l_hip_pitch: 0.8698, l_knee: 0.5568, l_ankle_pitch: -0.1622, l_ankle_roll: -0.0289, r_hip_yaw: -0.227, r_hip_roll: 0.2194, r_hip_pitch: 0.1673, r_knee: 0.6677, r_ankle_pitch: 0.6536,
    r_ankle_roll: -0.1165}
- beat: 13.75
  pose: {head_pan: -0.0501, head_tilt: -0.1433, l_shoulder_pitch: 0.9247, l_shoulder_roll: 0.5166, l_elbow: 1.5421, r_shoulder_pitch: 1.7347, r_shoulder_roll: -0.2662, r_elbow: 1.9703, l_hip_yaw: -0.2462,
    l_hip_roll: 0.1408, l_hip_pitch: 0.8606, l_knee: 0.5949, l_ankle_pitch: -0.135, l_ankle_roll: -0.0321, r_hip_yaw: -0.2346, r_hip_roll: 0.2266, r_hip_pitch: 0.1216, r_knee: 0.6379, r_ankle_pitch: 0.6492,
    r_ankle_roll: -0.1187}
- beat: 13.875
  pose: {head_pan: -0.0505, head_tilt: -0.1466, l_shoulder_pitch: 0.9119, l_shoulder_roll: 0.5161, l_elbow: 1.5414, r_shoulder_pitch: 1.7417, r_shoulder_roll: -0.2665, r_elbow: 1.9759, l_hip_yaw: -0.2471,
    l_hip_roll: 0.1441, l_hip_pitch: 0.8578, l_knee: 0.6105, l_ankle_pitch: -0.1241, l_ankle_roll: -0.0333, r_hip_yaw: -0.2362, r_hip_roll: 0.2297, r_hip_pitch: 0.105, r_knee: 0.627, r_ankle_pitch: 0.6474,
    r_ankle_roll: -0.1196}
- beat: 14
  pose: {head_pan: -0.0508, head_tilt: -0.1489, l_shoulder_pitch: 0.9053, l_shoulder_roll: 0.5155, l_elbow: 1.5408, r_shoulder_pitch: 1.7465, r_shoulder_roll: -0.2674, r_elbow: 1.9803, l_hip_yaw: -0.2466,
    l_hip_roll: 0.1454, l_hip_pitch: 0.8569, l_knee: 0.6166, l_ankle_pitch: -0.1197, l_ankle_roll: -0.0338, r_hip_yaw: -0.236, r_hip_roll: 0.231, r_hip_pitch: 0.0989, r_knee: 0.6229, r_ankle_pitch: 0.6465,
    r_ankle_roll: -0.12}
- beat: 14.125
  pose: {head_pan: -0.051, head_tilt: -0.1515, l_shoulder_pitch: 0.9002, l_shoulder_roll: 0.5148, l_elbow: 1.5403, r_shoulder_pitch: 1.7512, r_shoulder_roll: -0.2682, r_elbow: 1.9843, l_hip_yaw: -0.2449,
    l_hip_roll: 0.1459, l_hip_pitch: 0.8566, l_knee: 0.6195, l_ankle_pitch: -0.1174, l_ankle_roll: -0.0339, r_hip_yaw: -0.2343, r_hip_roll: 0.2316, r_hip_pitch: 0.0966, r_knee: 0.6208, r_ankle_pitch: 0.6457,
    r_ankle_roll: -0.1202}
- beat: 14.25
  pose: {head_pan: -0.051, head_tilt: -0.1559, l_shoulder_pitch: 0.8939, l_shoulder_roll: 0.5134, l_elbow: 1.5394, r_shoulder_pitch: 1.758, r_shoulder_roll: -0.2691, r_elbow: 1.9894, l_hip_yaw: -0.2401,
    l_hip_roll: 0.1454, l_hip_pitch: 0.8561, l_knee: 0.6211, l_ankle_pitch: -0.1157, l_ankle_roll: -0.0334, r_hip_yaw: -0.2296, r_hip_roll: 0.2315, r_hip_pitch: 0.0966, r_knee: 0.6197, r_ankle_pitch: 0.6444,
    r_ankle_roll: -0.1201}
- beat: 14.375
  pose: {head_pan: -0.0497, head_tilt: -0.1616, l_shoulder_pitch: 0.8924, l_shoulder_roll: 0.511, l_elbow: 1.5378, r_shoulder_pitch: 1.7644, r_shoulder_roll: -0.2691, r_elbow: 1.9915, l_hip_yaw: -0.2289,
    l_hip_roll: 0.1391, l_hip_pitch: 0.8546, l_knee: 0.6152, l_ankle_pitch: -0.1176, l_ankle_roll: -0.0305, r_hip_yaw: -0.2179, r_hip_roll: 0.2263, r_hip_pitch: 0.1047, r_knee: 0.6242, r_ankle_pitch: 0.6433,
    r_ankle_roll: -0.1184}
- beat: 14.5
  pose: {head_pan: -0.0463, head_tilt: -0.1656, l_shoulder_pitch: 0.9054, l_shoulder_roll: 0.5112, l_elbow: 1.5396, r_shoulder_pitch: 1.7705, r_shoulder_roll: -0.269, r_elbow: 1.9898, l_hip_yaw: -0.2106,
    l_hip_roll: 0.1221, l_hip_pitch: 0.8504, l_knee: 0.5977, l_ankle_pitch: -0.1251, l_ankle_roll: -0.0233, r_hip_yaw: -0.1989, r_hip_roll: 0.2115, r_hip_pitch: 0.1239, r_knee: 0.6385, r_ankle_pitch: 0.6441,
    r_ankle_roll: -0.1135}
- beat: 14.625
  pose: {head_pan: -0.0433, head_tilt: -0.1679, l_shoulder_pitch: 0.9305, l_shoulder_roll: 0.5159, l_elbow: 1.548, r_shoulder_pitch: 1.7722, r_shoulder_roll: -0.2688, r_elbow: 1.986, l_hip_yaw: -0.1877,
    l_hip_roll: 0.099, l_hip_pitch: 0.8441, l_knee: 0.5776, l_ankle_pitch: -0.1329, l_ankle_roll: -0.0138, r_hip_yaw: -0.1751, r_hip_roll: 0.191, r_hip_pitch: 0.1466, r_knee: 0.6574, r_ankle_pitch: 0.6462,
    r_ankle_roll: -0.1066}
- beat: 14.75
  pose: {head_pan: -0.0411, head_tilt: -0.1683, l_shoulder_pitch: 0.9465, l_shoulder_roll: 0.517, l_elbow: 1.5601, r_shoulder_pitch: 1.7666, r_shoulder_roll: -0.2692, r_elbow: 1.9838, l_hip_yaw: -0.1675,
    l_hip_roll: 0.0786, l_hip_pitch: 0.8367, l_knee: 0.5662, l_ankle_pitch: -0.1351, l_ankle_roll: -0.0054, r_hip_yaw: -0.1545, r_hip_roll: 0.1725, r_hip_pitch: 0.1598, r_knee: 0.6712, r_ankle_pitch: 0.6482,
    r_ankle_roll: -0.1002}
- beat: 14.875
  pose: {head_pan: -0.04, head_tilt: -0.1686, l_shoulder_pitch: 0.9522, l_shoulder_roll: 0.5175, l_elbow: 1.5694, r_shoulder_pitch: 1.7591, r_shoulder_roll: -0.27, r_elbow: 1.9822, l_hip_yaw: -0.1537, l_hip_roll: 0.0663,
    l_hip_pitch: 0.8306, l_knee: 0.5637, l_ankle_pitch: -0.1329, l_ankle_roll: -0.0003, r_hip_yaw: -0.1407, r_hip_roll: 0.1615, r_hip_pitch: 0.1633, r_knee: 0.6768, r_ankle_pitch: 0.6489, r_ankle_roll: -0.0963}
- beat: 15
  pose: {head_pan: -0.0397, head_tilt: -0.1694, l_shoulder_pitch: 0.9543, l_shoulder_roll: 0.5186, l_elbow: 1.5746, r_shoulder_pitch: 1.7526, r_shoulder_roll: -0.2708, r_elbow: 1.9807, l_hip_yaw: -0.1446,
    l_hip_roll: 0.0605, l_hip_pitch: 0.8266, l_knee: 0.5651, l_ankle_pitch: -0.1296, l_ankle_roll: 0.0022, r_hip_yaw: -0.1318, r_hip_roll: 0.1563, r_hip_pitch: 0.1626, r_knee: 0.6777, r_ankle_pitch: 0.6485,
    r_ankle_roll: -0.0944}
- beat: 15.125
  pose: {head_pan: -0.0397, head_tilt: -0.171, l_shoulder_pitch: 0.9562, l_shoulder_roll: 0.5205, l_elbow: 1.5793, r_shoulder_pitch: 1.745, r_shoulder_roll: -0.272, r_elbow: 1.9791, l_hip_yaw: -0.135, l_hip_roll: 0.0559,
    l_hip_pitch: 0.8227, l_knee: 0.5681, l_ankle_pitch: -0.1251, l_ankle_roll: 0.0042, r_hip_yaw: -0.1223, r_hip_roll: 0.1523, r_hip_pitch: 0.1605, r_knee: 0.6771, r_ankle_pitch: 0.6474, r_ankle_roll: -0.093}
- beat: 15.25
  pose: {head_pan: -0.0402, head_tilt: -0.1756, l_shoulder_pitch: 0.9587, l_shoulder_roll: 0.525, l_elbow: 1.5859, r_shoulder_pitch: 1.7296, r_shoulder_roll: -0.275, r_elbow: 1.9764, l_hip_yaw: -0.1171,
    l_hip_roll: 0.0518, l_hip_pitch: 0.8167, l_knee: 0.5769, l_ankle_pitch: -0.1153, l_ankle_roll: 0.0063, r_hip_yaw: -0.1048, r_hip_roll: 0.149, r_hip_pitch: 0.1543, r_knee: 0.6724, r_ankle_pitch: 0.6438,
    r_ankle_roll: -0.0917}
- beat: 15.375
  pose: {head_pan: -0.0417, head_tilt: -0.1863, l_shoulder_pitch: 0.9573, l_shoulder_roll: 0.5322, l_elbow: 1.5929, r_shoulder_pitch: 1.7037, r_shoulder_roll: -0.2818, r_elbow: 1.9749, l_hip_yaw: -0.0852,
    l_hip_roll: 0.0534, l_hip_pitch: 0.8105, l_knee: 0.5948, l_ankle_pitch: -0.0982, l_ankle_roll: 0.0066, r_hip_yaw: -0.0736, r_hip_roll: 0.1515, r_hip_pitch: 0.1442, r_knee: 0.6596, r_ankle_pitch: 0.634,
    r_ankle_roll: -0.0922}
- beat: 15.5
  pose: {head_pan: -0.0415, head_tilt: -0.1962, l_shoulder_pitch: 0.936, l_shoulder_roll: 0.5352, l_elbow: 1.591, r_shoulder_pitch: 1.6812, r_shoulder_roll: -0.2889, r_elbow: 1.9743, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0555, l_hip_pitch: 0.8069, l_knee: 0.608, l_ankle_pitch: -0.0834, l_ankle_roll: 0.0068, r_hip_yaw: -0.0281, r_hip_roll: 0.1542, r_hip_pitch: 0.1455, r_knee: 0.6492, r_ankle_pitch: 0.6204,
    r_ankle_roll: -0.0925}
- beat: 15.625
  pose: {head_pan: -0.0413, head_tilt: -0.1977, l_shoulder_pitch: 0.9058, l_shoulder_roll: 0.5275, l_elbow: 1.569, r_shoulder_pitch: 1.6603, r_shoulder_roll: -0.2998, r_elbow: 1.9719, l_hip_yaw: 0.0112,
    l_hip_roll: 0.0447, l_hip_pitch: 0.8014, l_knee: 0.6055, l_ankle_pitch: -0.0772, l_ankle_roll: 0.0119, r_hip_yaw: 0.0231, r_hip_roll: 0.1435, r_hip_pitch: 0.1619, r_knee: 0.6523, r_ankle_pitch: 0.6102,
    r_ankle_roll: -0.0876}
- beat: 15.75
  pose: {head_pan: -0.0431, head_tilt: -0.1962, l_shoulder_pitch: 0.8879, l_shoulder_roll: 0.5103, l_elbow: 1.5479, r_shoulder_pitch: 1.6315, r_shoulder_roll: -0.3209, r_elbow: 1.9725, l_hip_yaw: 0.0504,
    l_hip_roll: 0.0289, l_hip_pitch: 0.7946, l_knee: 0.598, l_ankle_pitch: -0.0749, l_ankle_roll: 0.0187, r_hip_yaw: 0.0625, r_hip_roll: 0.1274, r_hip_pitch: 0.1781, r_knee: 0.6606, r_ankle_pitch: 0.6051,
    r_ankle_roll: -0.0805}
- beat: 15.875
  pose: {head_pan: -0.0442, head_tilt: -0.1948, l_shoulder_pitch: 0.8784, l_shoulder_roll: 0.4984, l_elbow: 1.5399, r_shoulder_pitch: 1.6129, r_shoulder_roll: -0.3361, r_elbow: 1.9726, l_hip_yaw: 0.072,
    l_hip_roll: 0.0179, l_hip_pitch: 0.7897, l_knee: 0.5928, l_ankle_pitch: -0.0739, l_ankle_roll: 0.0233, r_hip_yaw: 0.0842, r_hip_roll: 0.116, r_hip_pitch: 0.1872, r_knee: 0.6667, r_ankle_pitch: 0.6033,
    r_ankle_roll: -0.0756}
- beat: 16
  pose: {head_pan: -0.0447, head_tilt: -0.194, l_shoulder_pitch: 0.8738, l_shoulder_roll: 0.4928, l_elbow: 1.5376, r_shoulder_pitch: 1.6043, r_shoulder_roll: -0.3435, r_elbow: 1.9722, l_hip_yaw: 0.082,
    l_hip_roll: 0.0123, l_hip_pitch: 0.7872, l_knee: 0.5903, l_ankle_pitch: -0.0734, l_ankle_roll: 0.0256, r_hip_yaw: 0.0942, r_hip_roll: 0.1101, r_hip_pitch: 0.1914, r_knee: 0.6698, r_ankle_pitch: 0.6026,
    r_ankle_roll: -0.0731}
