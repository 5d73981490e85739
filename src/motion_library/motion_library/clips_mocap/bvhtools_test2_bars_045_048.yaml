# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_045_048
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 45-48, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0318, head_tilt: 0.0509, l_shoulder_pitch: 0.2298, l_shoulder_roll: 0.263, l_elbow: 1.855, r_shoulder_pitch: -0.4185, r_shoulder_roll: -0.7234, r_elbow: 1.3412, l_hip_yaw: -0.1832,
    l_hip_roll: 0.2774, l_hip_pitch: 0.6963, l_knee: 0.9112, l_ankle_pitch: 0.4939, l_ankle_roll: -0.0596, r_hip_yaw: -0.1609, r_hip_roll: 0.3503, r_hip_pitch: 0.7112, r_knee: 0.4202, r_ankle_pitch: -0.0052,
    r_ankle_roll: -0.1356}
- beat: 0.125
  pose: {head_pan: -0.0153, head_tilt: 0.0315, l_shoulder_pitch: 0.1922, l_shoulder_roll: 0.2375, l_elbow: 1.9589, r_shoulder_pitch: -0.3792, r_shoulder_roll: -0.6288, r_elbow: 1.3507, l_hip_yaw: -0.124,
    l_hip_roll: 0.2535, l_hip_pitch: 0.7196, l_knee: 0.9236, l_ankle_pitch: 0.5025, l_ankle_roll: -0.0505, r_hip_yaw: -0.0987, r_hip_roll: 0.3308, r_hip_pitch: 0.7428, r_knee: 0.4076, r_ankle_pitch: -0.0296,
    r_ankle_roll: -0.1315}
- beat: 0.25
  pose: {head_pan: -0.0046, head_tilt: 0.006, l_shoulder_pitch: 0.2621, l_shoulder_roll: 0.2083, l_elbow: 1.9653, r_shoulder_pitch: -0.2626, r_shoulder_roll: -0.5178, r_elbow: 1.442, l_hip_yaw: -0.058,
    l_hip_roll: 0.2255, l_hip_pitch: 0.7392, l_knee: 0.942, l_ankle_pitch: 0.5141, l_ankle_roll: -0.0413, r_hip_yaw: -0.0305, r_hip_roll: 0.3069, r_hip_pitch: 0.7716, r_knee: 0.3963, r_ankle_pitch: -0.0567,
    r_ankle_roll: -0.127}
- beat: 0.375
  pose: {head_pan: -0.0103, head_tilt: -0.0104, l_shoulder_pitch: 0.3933, l_shoulder_roll: 0.1162, l_elbow: 1.8733, r_shoulder_pitch: -0.1174, r_shoulder_roll: -0.3829, r_elbow: 1.5224, l_hip_yaw: 0.0074,
    l_hip_roll: 0.2044, l_hip_pitch: 0.7619, l_knee: 0.9698, l_ankle_pitch: 0.5293, l_ankle_roll: -0.0347, r_hip_yaw: 0.0365, r_hip_roll: 0.2881, r_hip_pitch: 0.7978, r_knee: 0.3843, r_ankle_pitch: -0.085,
    r_ankle_roll: -0.123}
- beat: 0.5
  pose: {head_pan: -0.03, head_tilt: -0.0262, l_shoulder_pitch: 0.5422, l_shoulder_roll: -0.0142, l_elbow: 1.733, r_shoulder_pitch: 0.0332, r_shoulder_roll: -0.235, r_elbow: 1.5202, l_hip_yaw: 0.0663, l_hip_roll: 0.1949,
    l_hip_pitch: 0.7825, l_knee: 1.0032, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0319, r_hip_yaw: 0.0959, r_hip_roll: 0.2789, r_hip_pitch: 0.8171, r_knee: 0.3738, r_ankle_pitch: -0.1096, r_ankle_roll: -0.1207}
- beat: 0.625
  pose: {head_pan: -0.059, head_tilt: -0.0586, l_shoulder_pitch: 0.6911, l_shoulder_roll: -0.1245, l_elbow: 1.5826, r_shoulder_pitch: 0.1838, r_shoulder_roll: -0.0873, r_elbow: 1.4269, l_hip_yaw: 0.1137,
    l_hip_roll: 0.2062, l_hip_pitch: 0.7883, l_knee: 1.0399, l_ankle_pitch: 0.5714, l_ankle_roll: -0.0368, r_hip_yaw: 0.1422, r_hip_roll: 0.2886, r_hip_pitch: 0.818, r_knee: 0.3682, r_ankle_pitch: -0.1231,
    r_ankle_roll: -0.1237}
- beat: 0.75
  pose: {head_pan: -0.0761, head_tilt: -0.0938, l_shoulder_pitch: 0.8239, l_shoulder_roll: -0.1796, l_elbow: 1.4321, r_shoulder_pitch: 0.3272, r_shoulder_roll: 0.0358, r_elbow: 1.3007, l_hip_yaw: 0.1399,
    l_hip_roll: 0.2326, l_hip_pitch: 0.7759, l_knee: 1.0695, l_ankle_pitch: 0.5943, l_ankle_roll: -0.0477, r_hip_yaw: 0.1661, r_hip_roll: 0.3127, r_hip_pitch: 0.8003, r_knee: 0.369, r_ankle_pitch: -0.1236,
    r_ankle_roll: -0.1317}
- beat: 0.875
  pose: {head_pan: -0.0716, head_tilt: -0.1106, l_shoulder_pitch: 0.9058, l_shoulder_roll: -0.184, l_elbow: 1.2889, r_shoulder_pitch: 0.433, r_shoulder_roll: 0.0834, r_elbow: 1.2108, l_hip_yaw: 0.1335,
    l_hip_roll: 0.2597, l_hip_pitch: 0.7544, l_knee: 1.0809, l_ankle_pitch: 0.6055, l_ankle_roll: -0.0586, r_hip_yaw: 0.1574, r_hip_roll: 0.3384, r_hip_pitch: 0.7739, r_knee: 0.3748, r_ankle_pitch: -0.1131,
    r_ankle_roll: -0.1405}
- beat: 1
  pose: {head_pan: -0.06, head_tilt: -0.1051, l_shoulder_pitch: 0.907, l_shoulder_roll: -0.1391, l_elbow: 1.1833, r_shoulder_pitch: 0.4505, r_shoulder_roll: 0.0248, r_elbow: 1.2197, l_hip_yaw: 0.1057, l_hip_roll: 0.2822,
    l_hip_pitch: 0.7429, l_knee: 1.0807, l_ankle_pitch: 0.6052, l_ankle_roll: -0.0667, r_hip_yaw: 0.1285, r_hip_roll: 0.3602, r_hip_pitch: 0.7546, r_knee: 0.3797, r_ankle_pitch: -0.1003, r_ankle_roll: -0.1476}
- beat: 1.125
  pose: {head_pan: -0.0512, head_tilt: -0.0822, l_shoulder_pitch: 0.8263, l_shoulder_roll: -0.0405, l_elbow: 1.1803, r_shoulder_pitch: 0.3614, r_shoulder_roll: -0.0983, r_elbow: 1.3292, l_hip_yaw: 0.0876,
    l_hip_roll: 0.2968, l_hip_pitch: 0.7521, l_knee: 1.0815, l_ankle_pitch: 0.6025, l_ankle_roll: -0.0718, r_hip_yaw: 0.1108, r_hip_roll: 0.3739, r_hip_pitch: 0.7546, r_knee: 0.3782, r_ankle_pitch: -0.0956,
    r_ankle_roll: -0.1519}
- beat: 1.25
  pose: {head_pan: -0.0375, head_tilt: -0.0581, l_shoulder_pitch: 0.7072, l_shoulder_roll: 0.056, l_elbow: 1.2777, r_shoulder_pitch: 0.2244, r_shoulder_roll: -0.2066, r_elbow: 1.4736, l_hip_yaw: 0.0828,
    l_hip_roll: 0.2989, l_hip_pitch: 0.7681, l_knee: 1.0796, l_ankle_pitch: 0.5989, l_ankle_roll: -0.0726, r_hip_yaw: 0.1072, r_hip_roll: 0.3756, r_hip_pitch: 0.7661, r_knee: 0.3739, r_ankle_pitch: -0.0968,
    r_ankle_roll: -0.1526}
- beat: 1.375
  pose: {head_pan: -0.0216, head_tilt: -0.0498, l_shoulder_pitch: 0.6123, l_shoulder_roll: 0.0948, l_elbow: 1.4191, r_shoulder_pitch: 0.083, r_shoulder_roll: -0.2738, r_elbow: 1.6237, l_hip_yaw: 0.0768,
    l_hip_roll: 0.2916, l_hip_pitch: 0.7783, l_knee: 1.0703, l_ankle_pitch: 0.5919, l_ankle_roll: -0.0696, r_hip_yaw: 0.1024, r_hip_roll: 0.3687, r_hip_pitch: 0.7768, r_knee: 0.3712, r_ankle_pitch: -0.0973,
    r_ankle_roll: -0.1505}
- beat: 1.5
  pose: {head_pan: -0.0162, head_tilt: -0.0642, l_shoulder_pitch: 0.5844, l_shoulder_roll: 0.1063, l_elbow: 1.5695, r_shoulder_pitch: -0.0371, r_shoulder_roll: -0.3406, r_elbow: 1.769, l_hip_yaw: 0.0665,
    l_hip_roll: 0.2891, l_hip_pitch: 0.7773, l_knee: 1.061, l_ankle_pitch: 0.587, l_ankle_roll: -0.0682, r_hip_yaw: 0.0924, r_hip_roll: 0.3665, r_hip_pitch: 0.7761, r_knee: 0.3703, r_ankle_pitch: -0.0942,
    r_ankle_roll: -0.1494}
- beat: 1.625
  pose: {head_pan: -0.029, head_tilt: -0.0925, l_shoulder_pitch: 0.5729, l_shoulder_roll: 0.1799, l_elbow: 1.7205, r_shoulder_pitch: -0.1211, r_shoulder_roll: -0.4559, r_elbow: 1.8775, l_hip_yaw: 0.056,
    l_hip_roll: 0.3021, l_hip_pitch: 0.7698, l_knee: 1.0587, l_ankle_pitch: 0.5882, l_ankle_roll: -0.072, r_hip_yaw: 0.0813, r_hip_roll: 0.3781, r_hip_pitch: 0.7615, r_knee: 0.3625, r_ankle_pitch: -0.0913,
    r_ankle_roll: -0.1517}
- beat: 1.75
  pose: {head_pan: -0.0517, head_tilt: -0.1236, l_shoulder_pitch: 0.5103, l_shoulder_roll: 0.3101, l_elbow: 1.8701, r_shoulder_pitch: -0.1652, r_shoulder_roll: -0.5993, r_elbow: 1.8925, l_hip_yaw: 0.0458,
    l_hip_roll: 0.3169, l_hip_pitch: 0.7583, l_knee: 1.055, l_ankle_pitch: 0.5901, l_ankle_roll: -0.0753, r_hip_yaw: 0.0701, r_hip_roll: 0.391, r_hip_pitch: 0.7395, r_knee: 0.3466, r_ankle_pitch: -0.091,
    r_ankle_roll: -0.1528}
- beat: 1.875
  pose: {head_pan: -0.0644, head_tilt: -0.1525, l_shoulder_pitch: 0.4381, l_shoulder_roll: 0.4582, l_elbow: 2.0065, r_shoulder_pitch: -0.1465, r_shoulder_roll: -0.7495, r_elbow: 1.8078, l_hip_yaw: 0.0326,
    l_hip_roll: 0.3187, l_hip_pitch: 0.7384, l_knee: 1.0445, l_ankle_pitch: 0.5891, l_ankle_roll: -0.0747, r_hip_yaw: 0.0559, r_hip_roll: 0.3927, r_hip_pitch: 0.7206, r_knee: 0.3454, r_ankle_pitch: -0.0839,
    r_ankle_roll: -0.1518}
- beat: 2
  pose: {head_pan: -0.054, head_tilt: -0.1764, l_shoulder_pitch: 0.4231, l_shoulder_roll: 0.6062, l_elbow: 2.0921, r_shoulder_pitch: -0.0865, r_shoulder_roll: -0.9006, r_elbow: 1.6846, l_hip_yaw: 0.0165,
    l_hip_roll: 0.3012, l_hip_pitch: 0.7102, l_knee: 1.0263, l_ankle_pitch: 0.5839, l_ankle_roll: -0.0697, r_hip_yaw: 0.0391, r_hip_roll: 0.3777, r_hip_pitch: 0.7123, r_knee: 0.3715, r_ankle_pitch: -0.0653,
    r_ankle_roll: -0.1491}
- beat: 2.125
  pose: {head_pan: -0.0373, head_tilt: -0.1985, l_shoulder_pitch: 0.4382, l_shoulder_roll: 0.7295, l_elbow: 2.0686, r_shoulder_pitch: -0.0865, r_shoulder_roll: -1.0511, r_elbow: 1.6178, l_hip_yaw: 0.0088,
    l_hip_roll: 0.269, l_hip_pitch: 0.6849, l_knee: 1.0022, l_ankle_pitch: 0.5747, l_ankle_roll: -0.0597, r_hip_yaw: 0.0313, r_hip_roll: 0.3493, r_hip_pitch: 0.713, r_knee: 0.3976, r_ankle_pitch: -0.0512,
    r_ankle_roll: -0.1427}
- beat: 2.25
  pose: {head_pan: -0.0335, head_tilt: -0.221, l_shoulder_pitch: 0.3918, l_shoulder_roll: 0.7759, l_elbow: 1.9603, r_shoulder_pitch: -0.1525, r_shoulder_roll: -1.1939, r_elbow: 1.6597, l_hip_yaw: 0.0083,
    l_hip_roll: 0.2375, l_hip_pitch: 0.6731, l_knee: 0.9792, l_ankle_pitch: 0.5632, l_ankle_roll: -0.0488, r_hip_yaw: 0.0314, r_hip_roll: 0.3206, r_hip_pitch: 0.7203, r_knee: 0.4083, r_ankle_pitch: -0.0485,
    r_ankle_roll: -0.1348}
- beat: 2.375
  pose: {head_pan: -0.0374, head_tilt: -0.2311, l_shoulder_pitch: 0.3074, l_shoulder_roll: 0.7179, l_elbow: 1.8239, r_shoulder_pitch: -0.1835, r_shoulder_roll: -1.2974, r_elbow: 1.7769, l_hip_yaw: -0.0084,
    l_hip_roll: 0.205, l_hip_pitch: 0.6727, l_knee: 0.9473, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0369, r_hip_yaw: 0.0158, r_hip_roll: 0.2901, r_hip_pitch: 0.7345, r_knee: 0.4144, r_ankle_pitch: -0.0486,
    r_ankle_roll: -0.1251}
- beat: 2.5
  pose: {head_pan: -0.0338, head_tilt: -0.2174, l_shoulder_pitch: 0.2711, l_shoulder_roll: 0.5899, l_elbow: 1.7002, r_shoulder_pitch: -0.1148, r_shoulder_roll: -1.3092, r_elbow: 1.8985, l_hip_yaw: -0.055,
    l_hip_roll: 0.1592, l_hip_pitch: 0.6752, l_knee: 0.8898, l_ankle_pitch: 0.4951, l_ankle_roll: -0.0202, r_hip_yaw: -0.0292, r_hip_roll: 0.2457, r_hip_pitch: 0.7577, r_knee: 0.4267, r_ankle_pitch: -0.0453,
    r_ankle_roll: -0.1102}
- beat: 2.625
  pose: {head_pan: -0.0125, head_tilt: -0.1902, l_shoulder_pitch: 0.3257, l_shoulder_roll: 0.4412, l_elbow: 1.595, r_shoulder_pitch: 0.0208, r_shoulder_roll: -1.2136, r_elbow: 1.9421, l_hip_yaw: -0.1211,
    l_hip_roll: 0.0969, l_hip_pitch: 0.6714, l_knee: 0.8045, l_ankle_pitch: 0.4314, l_ankle_roll: 0.002, r_hip_yaw: -0.094, r_hip_roll: 0.1836, r_hip_pitch: 0.79, r_knee: 0.4509, r_ankle_pitch: -0.0371,
    r_ankle_roll: -0.0887}
- beat: 2.75
  pose: {head_pan: 0.0153, head_tilt: -0.1719, l_shoulder_pitch: 0.4145, l_shoulder_roll: 0.292, l_elbow: 1.477, r_shoulder_pitch: 0.1701, r_shoulder_roll: -1.0739, r_elbow: 1.8804, l_hip_yaw: -0.1814,
    l_hip_roll: 0.0292, l_hip_pitch: 0.6619, l_knee: 0.7136, l_ankle_pitch: 0.3668, l_ankle_roll: 0.0256, r_hip_yaw: -0.1534, r_hip_roll: 0.1145, r_hip_pitch: 0.8272, r_knee: 0.4828, r_ankle_pitch: -0.0273,
    r_ankle_roll: -0.0642}
- beat: 2.875
  pose: {head_pan: 0.0358, head_tilt: -0.1738, l_shoulder_pitch: 0.4807, l_shoulder_roll: 0.1524, l_elbow: 1.3376, r_shoulder_pitch: 0.321, r_shoulder_roll: -0.9239, r_elbow: 1.752, l_hip_yaw: -0.2152,
    l_hip_roll: -0.0416, l_hip_pitch: 0.6428, l_knee: 0.635, l_ankle_pitch: 0.3173, l_ankle_roll: 0.0501, r_hip_yaw: -0.1868, r_hip_roll: 0.0423, r_hip_pitch: 0.8623, r_knee: 0.5213, r_ankle_pitch: -0.0158,
    r_ankle_roll: -0.0384}
- beat: 3
  pose: {head_pan: 0.0433, head_tilt: -0.195, l_shoulder_pitch: 0.5128, l_shoulder_roll: 0.0427, l_elbow: 1.1886, r_shoulder_pitch: 0.4706, r_shoulder_roll: -0.7729, r_elbow: 1.6035, l_hip_yaw: -0.2126,
    l_hip_roll: -0.1149, l_hip_pitch: 0.6052, l_knee: 0.579, l_ankle_pitch: 0.2935, l_ankle_roll: 0.0754, r_hip_yaw: -0.1849, r_hip_roll: -0.0314, r_hip_pitch: 0.8838, r_knee: 0.5672, r_ankle_pitch: 0.0012,
    r_ankle_roll: -0.0124}
- beat: 3.125
  pose: {head_pan: 0.0399, head_tilt: -0.215, l_shoulder_pitch: 0.5419, l_shoulder_roll: -0.0063, l_elbow: 1.0433, r_shoulder_pitch: 0.606, r_shoulder_roll: -0.6219, r_elbow: 1.4559, l_hip_yaw: -0.1754,
    l_hip_roll: -0.1752, l_hip_pitch: 0.559, l_knee: 0.5544, l_ankle_pitch: 0.2967, l_ankle_roll: 0.0959, r_hip_yaw: -0.149, r_hip_roll: -0.0907, r_hip_pitch: 0.8862, r_knee: 0.6048, r_ankle_pitch: 0.0165,
    r_ankle_roll: 0.0075}
- beat: 3.25
  pose: {head_pan: 0.0336, head_tilt: -0.2099, l_shoulder_pitch: 0.5729, l_shoulder_roll: -0.0011, l_elbow: 0.9311, r_shoulder_pitch: 0.6902, r_shoulder_roll: -0.4733, r_elbow: 1.3342, l_hip_yaw: -0.1229,
    l_hip_roll: -0.2078, l_hip_pitch: 0.5328, l_knee: 0.5553, l_ankle_pitch: 0.3116, l_ankle_roll: 0.1063, r_hip_yaw: -0.0972, r_hip_roll: -0.1217, r_hip_pitch: 0.883, r_knee: 0.6122, r_ankle_pitch: 0.0141,
    r_ankle_roll: 0.0165}
- beat: 3.375
  pose: {head_pan: 0.0298, head_tilt: -0.1824, l_shoulder_pitch: 0.5812, l_shoulder_roll: 0.0273, l_elbow: 0.9032, r_shoulder_pitch: 0.6851, r_shoulder_roll: -0.3441, r_elbow: 1.2905, l_hip_yaw: -0.0804,
    l_hip_roll: -0.2174, l_hip_pitch: 0.539, l_knee: 0.5655, l_ankle_pitch: 0.3223, l_ankle_roll: 0.1084, r_hip_yaw: -0.0536, r_hip_roll: -0.1302, r_hip_pitch: 0.8893, r_knee: 0.5926, r_ankle_pitch: -0.0055,
    r_ankle_roll: 0.0173}
- beat: 3.5
  pose: {head_pan: 0.0301, head_tilt: -0.1556, l_shoulder_pitch: 0.543, l_shoulder_roll: 0.0574, l_elbow: 0.9814, r_shoulder_pitch: 0.5919, r_shoulder_roll: -0.2832, r_elbow: 1.3572, l_hip_yaw: -0.0602,
    l_hip_roll: -0.219, l_hip_pitch: 0.5666, l_knee: 0.5713, l_ankle_pitch: 0.3228, l_ankle_roll: 0.1081, r_hip_yaw: -0.0313, r_hip_roll: -0.1319, r_hip_pitch: 0.9083, r_knee: 0.566, r_ankle_pitch: -0.0293,
    r_ankle_roll: 0.0164}
- beat: 3.625
  pose: {head_pan: 0.0347, head_tilt: -0.1398, l_shoulder_pitch: 0.4591, l_shoulder_roll: 0.1012, l_elbow: 1.1188, r_shoulder_pitch: 0.4533, r_shoulder_roll: -0.34, r_elbow: 1.489, l_hip_yaw: -0.0527, l_hip_roll: -0.2273,
    l_hip_pitch: 0.596, l_knee: 0.5675, l_ankle_pitch: 0.317, l_ankle_roll: 0.111, r_hip_yaw: -0.0216, r_hip_roll: -0.1414, r_hip_pitch: 0.9349, r_knee: 0.5474, r_ankle_pitch: -0.0478, r_ankle_roll: 0.0197}
- beat: 3.75
  pose: {head_pan: 0.043, head_tilt: -0.1271, l_shoulder_pitch: 0.352, l_shoulder_roll: 0.1858, l_elbow: 1.2679, r_shoulder_pitch: 0.3099, r_shoulder_roll: -0.4671, r_elbow: 1.614, l_hip_yaw: -0.046, l_hip_roll: -0.2469,
    l_hip_pitch: 0.6182, l_knee: 0.5553, l_ankle_pitch: 0.309, l_ankle_roll: 0.1178, r_hip_yaw: -0.013, r_hip_roll: -0.163, r_hip_pitch: 0.9648, r_knee: 0.539, r_ankle_pitch: -0.0606, r_ankle_roll: 0.0278}
- beat: 3.875
  pose: {head_pan: 0.0521, head_tilt: -0.1201, l_shoulder_pitch: 0.2275, l_shoulder_roll: 0.3126, l_elbow: 1.4123, r_shoulder_pitch: 0.1942, r_shoulder_roll: -0.6153, r_elbow: 1.6716, l_hip_yaw: -0.0382,
    l_hip_roll: -0.2764, l_hip_pitch: 0.6275, l_knee: 0.5357, l_ankle_pitch: 0.3007, l_ankle_roll: 0.1274, r_hip_yaw: -0.0041, r_hip_roll: -0.1952, r_hip_pitch: 0.9935, r_knee: 0.5435, r_ankle_pitch: -0.0655,
    r_ankle_roll: 0.0396}
- beat: 4
  pose: {head_pan: 0.0625, head_tilt: -0.13, l_shoulder_pitch: 0.0903, l_shoulder_roll: 0.4595, l_elbow: 1.5219, r_shoulder_pitch: 0.1584, r_shoulder_roll: -0.7663, r_elbow: 1.6206, l_hip_yaw: -0.0315,
    l_hip_roll: -0.3146, l_hip_pitch: 0.617, l_knee: 0.5065, l_ankle_pitch: 0.2912, l_ankle_roll: 0.1391, r_hip_yaw: 0.0025, r_hip_roll: -0.2369, r_hip_pitch: 1.0165, r_knee: 0.5656, r_ankle_pitch: -0.0583,
    r_ankle_roll: 0.0548}
- beat: 4.125
  pose: {head_pan: 0.0821, head_tilt: -0.1599, l_shoulder_pitch: -0.0239, l_shoulder_roll: 0.6103, l_elbow: 1.531, r_shoulder_pitch: 0.2326, r_shoulder_roll: -0.9173, r_elbow: 1.494, l_hip_yaw: -0.0219,
    l_hip_roll: -0.3566, l_hip_pitch: 0.5786, l_knee: 0.4614, l_ankle_pitch: 0.2782, l_ankle_roll: 0.1499, r_hip_yaw: 0.0101, r_hip_roll: -0.283, r_hip_pitch: 1.025, r_knee: 0.5983, r_ankle_pitch: -0.0413,
    r_ankle_roll: 0.0704}
- beat: 4.25
  pose: {head_pan: 0.1073, head_tilt: -0.1919, l_shoulder_pitch: -0.0609, l_shoulder_roll: 0.7613, l_elbow: 1.4398, r_shoulder_pitch: 0.3628, r_shoulder_roll: -1.0668, r_elbow: 1.3557, l_hip_yaw: -0.0046,
    l_hip_roll: -0.3862, l_hip_pitch: 0.5247, l_knee: 0.4111, l_ankle_pitch: 0.2647, l_ankle_roll: 0.1545, r_hip_yaw: 0.0248, r_hip_roll: -0.3162, r_hip_pitch: 1.0136, r_knee: 0.618, r_ankle_pitch: -0.0274,
    r_ankle_roll: 0.0793}
- beat: 4.375
  pose: {head_pan: 0.1229, head_tilt: -0.2094, l_shoulder_pitch: -0.0354, l_shoulder_roll: 0.9124, l_elbow: 1.306, r_shoulder_pitch: 0.4911, r_shoulder_roll: -1.2032, r_elbow: 1.2573, l_hip_yaw: 0.0159,
    l_hip_roll: -0.3975, l_hip_pitch: 0.4825, l_knee: 0.3822, l_ankle_pitch: 0.2597, l_ankle_roll: 0.1542, r_hip_yaw: 0.0431, r_hip_roll: -0.3292, r_hip_pitch: 0.9938, r_knee: 0.6223, r_ankle_pitch: -0.0212,
    r_ankle_roll: 0.0813}
- beat: 4.5
  pose: {head_pan: 0.1183, head_tilt: -0.2113, l_shoulder_pitch: -0.0513, l_shoulder_roll: 1.063, l_elbow: 1.1969, r_shoulder_pitch: 0.5531, r_shoulder_roll: -1.2855, r_elbow: 1.2594, l_hip_yaw: 0.0184,
    l_hip_roll: -0.3974, l_hip_pitch: 0.4773, l_knee: 0.3919, l_ankle_pitch: 0.2665, l_ankle_roll: 0.1546, r_hip_yaw: 0.0452, r_hip_roll: -0.3286, r_hip_pitch: 0.9895, r_knee: 0.6327, r_ankle_pitch: -0.0143,
    r_ankle_roll: 0.0814}
- beat: 4.625
  pose: {head_pan: 0.099, head_tilt: -0.217, l_shoulder_pitch: -0.1568, l_shoulder_roll: 1.207, l_elbow: 1.1865, r_shoulder_pitch: 0.4989, r_shoulder_roll: -1.2586, r_elbow: 1.3638, l_hip_yaw: -0.0155,
    l_hip_roll: -0.3897, l_hip_pitch: 0.5086, l_knee: 0.4247, l_ankle_pitch: 0.2735, l_ankle_roll: 0.1555, r_hip_yaw: 0.0123, r_hip_roll: -0.3191, r_hip_pitch: 1.0079, r_knee: 0.6591, r_ankle_pitch: -0.001,
    r_ankle_roll: 0.0802}
- beat: 4.75
  pose: {head_pan: 0.0825, head_tilt: -0.2422, l_shoulder_pitch: -0.2997, l_shoulder_roll: 1.3143, l_elbow: 1.2772, r_shoulder_pitch: 0.3729, r_shoulder_roll: -1.1476, r_elbow: 1.5055, l_hip_yaw: -0.0672,
    l_hip_roll: -0.3797, l_hip_pitch: 0.5414, l_knee: 0.444, l_ankle_pitch: 0.27, l_ankle_roll: 0.154, r_hip_yaw: -0.0383, r_hip_roll: -0.3078, r_hip_pitch: 1.0309, r_knee: 0.6892, r_ankle_pitch: 0.0159,
    r_ankle_roll: 0.0771}
- beat: 4.875
  pose: {head_pan: 0.0753, head_tilt: -0.2795, l_shoulder_pitch: -0.4485, l_shoulder_roll: 1.3372, l_elbow: 1.4171, r_shoulder_pitch: 0.225, r_shoulder_roll: -1.0029, r_elbow: 1.6439, l_hip_yaw: -0.1155,
    l_hip_roll: -0.3781, l_hip_pitch: 0.5545, l_knee: 0.4353, l_ankle_pitch: 0.2566, l_ankle_roll: 0.152, r_hip_yaw: -0.0862, r_hip_roll: -0.3072, r_hip_pitch: 1.0509, r_knee: 0.7208, r_ankle_pitch: 0.0359,
    r_ankle_roll: 0.0759}
- beat: 5
  pose: {head_pan: 0.0785, head_tilt: -0.3118, l_shoulder_pitch: -0.5888, l_shoulder_roll: 1.2721, l_elbow: 1.5668, r_shoulder_pitch: 0.078, r_shoulder_roll: -0.8523, r_elbow: 1.7349, l_hip_yaw: -0.1508,
    l_hip_roll: -0.3877, l_hip_pitch: 0.5455, l_knee: 0.4012, l_ankle_pitch: 0.2375, l_ankle_roll: 0.1503, r_hip_yaw: -0.1222, r_hip_roll: -0.3199, r_hip_pitch: 1.0664, r_knee: 0.7527, r_ankle_pitch: 0.0582,
    r_ankle_roll: 0.0773}
- beat: 5.125
  pose: {head_pan: 0.0933, head_tilt: -0.3342, l_shoulder_pitch: -0.7051, l_shoulder_roll: 1.2077, l_elbow: 1.7106, r_shoulder_pitch: -0.0384, r_shoulder_roll: -0.703, r_elbow: 1.7224, l_hip_yaw: -0.1716,
    l_hip_roll: -0.3964, l_hip_pitch: 0.5228, l_knee: 0.3547, l_ankle_pitch: 0.2162, l_ankle_roll: 0.1456, r_hip_yaw: -0.144, r_hip_roll: -0.3319, r_hip_pitch: 1.0722, r_knee: 0.7731, r_ankle_pitch: 0.0753,
    r_ankle_roll: 0.0762}
- beat: 5.25
  pose: {head_pan: 0.1114, head_tilt: -0.35, l_shoulder_pitch: -0.7995, l_shoulder_roll: 1.211, l_elbow: 1.8271, r_shoulder_pitch: -0.0698, r_shoulder_roll: -0.5688, r_elbow: 1.6222, l_hip_yaw: -0.1764,
    l_hip_roll: -0.3995, l_hip_pitch: 0.5011, l_knee: 0.3188, l_ankle_pitch: 0.2006, l_ankle_roll: 0.1394, r_hip_yaw: -0.1496, r_hip_roll: -0.337, r_hip_pitch: 1.0697, r_knee: 0.7785, r_ankle_pitch: 0.082,
    r_ankle_roll: 0.0722}
- beat: 5.375
  pose: {head_pan: 0.1231, head_tilt: -0.3572, l_shoulder_pitch: -0.8715, l_shoulder_roll: 1.2864, l_elbow: 1.9025, r_shoulder_pitch: -0.0045, r_shoulder_roll: -0.4908, r_elbow: 1.4935, l_hip_yaw: -0.1699,
    l_hip_roll: -0.4, l_hip_pitch: 0.49, l_knee: 0.3016, l_ankle_pitch: 0.1926, l_ankle_roll: 0.1353, r_hip_yaw: -0.1433, r_hip_roll: -0.338, r_hip_pitch: 1.0654, r_knee: 0.7716, r_ankle_pitch: 0.0777,
    r_ankle_roll: 0.0687}
- beat: 5.5
  pose: {head_pan: 0.1222, head_tilt: -0.3524, l_shoulder_pitch: -0.9078, l_shoulder_roll: 1.3998, l_elbow: 1.9572, r_shoulder_pitch: 0.0756, r_shoulder_roll: -0.5193, r_elbow: 1.4084, l_hip_yaw: -0.1669,
    l_hip_roll: -0.4, l_hip_pitch: 0.4979, l_knee: 0.2983, l_ankle_pitch: 0.1866, l_ankle_roll: 0.1358, r_hip_yaw: -0.14, r_hip_roll: -0.3381, r_hip_pitch: 1.0694, r_knee: 0.7577, r_ankle_pitch: 0.0649,
    r_ankle_roll: 0.0692}
- beat: 5.625
  pose: {head_pan: 0.1086, head_tilt: -0.3447, l_shoulder_pitch: -0.9319, l_shoulder_roll: 1.482, l_elbow: 2.0159, r_shoulder_pitch: 0.0649, r_shoulder_roll: -0.6348, r_elbow: 1.4292, l_hip_yaw: -0.1693,
    l_hip_roll: -0.3999, l_hip_pitch: 0.5219, l_knee: 0.306, l_ankle_pitch: 0.184, l_ankle_roll: 0.1405, r_hip_yaw: -0.1413, r_hip_roll: -0.338, r_hip_pitch: 1.0826, r_knee: 0.7423, r_ankle_pitch: 0.0495,
    r_ankle_roll: 0.0733}
- beat: 5.75
  pose: {head_pan: 0.0865, head_tilt: -0.3409, l_shoulder_pitch: -0.9833, l_shoulder_roll: 1.4953, l_elbow: 2.0822, r_shoulder_pitch: -0.0363, r_shoulder_roll: -0.7784, r_elbow: 1.5368, l_hip_yaw: -0.1616,
    l_hip_roll: -0.3987, l_hip_pitch: 0.5482, l_knee: 0.3298, l_ankle_pitch: 0.1937, l_ankle_roll: 0.1473, r_hip_yaw: -0.1322, r_hip_roll: -0.3355, r_hip_pitch: 1.0923, r_knee: 0.7263, r_ankle_pitch: 0.0356,
    r_ankle_roll: 0.0784}
- beat: 5.875
  pose: {head_pan: 0.0594, head_tilt: -0.3348, l_shoulder_pitch: -1.0797, l_shoulder_roll: 1.474, l_elbow: 2.1419, r_shoulder_pitch: -0.1757, r_shoulder_roll: -0.9145, r_elbow: 1.6783, l_hip_yaw: -0.1406,
    l_hip_roll: -0.3916, l_hip_pitch: 0.5755, l_knee: 0.3729, l_ankle_pitch: 0.2171, l_ankle_roll: 0.1532, r_hip_yaw: -0.1095, r_hip_roll: -0.3256, r_hip_pitch: 1.0934, r_knee: 0.7056, r_ankle_pitch: 0.021,
    r_ankle_roll: 0.0811}
- beat: 6
  pose: {head_pan: 0.0353, head_tilt: -0.3203, l_shoulder_pitch: -1.1799, l_shoulder_roll: 1.4721, l_elbow: 2.164, r_shoulder_pitch: -0.3016, r_shoulder_roll: -0.9995, r_elbow: 1.8082, l_hip_yaw: -0.1148,
    l_hip_roll: -0.3695, l_hip_pitch: 0.6069, l_knee: 0.4225, l_ankle_pitch: 0.2423, l_ankle_roll: 0.1521, r_hip_yaw: -0.0815, r_hip_roll: -0.2996, r_hip_pitch: 1.0858, r_knee: 0.6678, r_ankle_pitch: -0.0021,
    r_ankle_roll: 0.0755}
- beat: 6.125
  pose: {head_pan: 0.0181, head_tilt: -0.3003, l_shoulder_pitch: -1.1931, l_shoulder_roll: 1.488, l_elbow: 2.1538, r_shoulder_pitch: -0.3524, r_shoulder_roll: -1.0008, r_elbow: 1.8679, l_hip_yaw: -0.097,
    l_hip_roll: -0.3325, l_hip_pitch: 0.6393, l_knee: 0.4612, l_ankle_pitch: 0.2572, l_ankle_roll: 0.1425, r_hip_yaw: -0.0615, r_hip_roll: -0.2585, r_hip_pitch: 1.0716, r_knee: 0.614, r_ankle_pitch: -0.0327,
    r_ankle_roll: 0.0611}
- beat: 6.25
  pose: {head_pan: 0.0021, head_tilt: -0.2806, l_shoulder_pitch: -1.1053, l_shoulder_roll: 1.4903, l_elbow: 2.1481, r_shoulder_pitch: -0.3027, r_shoulder_roll: -0.949, r_elbow: 1.8221, l_hip_yaw: -0.092,
    l_hip_roll: -0.2891, l_hip_pitch: 0.668, l_knee: 0.4926, l_ankle_pitch: 0.2655, l_ankle_roll: 0.129, r_hip_yaw: -0.0547, r_hip_roll: -0.2116, r_hip_pitch: 1.0542, r_knee: 0.563, r_ankle_pitch: -0.0595,
    r_ankle_roll: 0.0435}
- beat: 6.375
  pose: {head_pan: -0.0134, head_tilt: -0.2647, l_shoulder_pitch: -0.966, l_shoulder_roll: 1.466, l_elbow: 2.163, r_shoulder_pitch: -0.2065, r_shoulder_roll: -0.8673, r_elbow: 1.7, l_hip_yaw: -0.0938, l_hip_roll: -0.2417,
    l_hip_pitch: 0.6896, l_knee: 0.5254, l_ankle_pitch: 0.2754, l_ankle_roll: 0.1137, r_hip_yaw: -0.0555, r_hip_roll: -0.1612, r_hip_pitch: 1.0317, r_knee: 0.5231, r_ankle_pitch: -0.0766, r_ankle_roll: 0.0249}
- beat: 6.5
  pose: {head_pan: -0.0239, head_tilt: -0.2514, l_shoulder_pitch: -0.8157, l_shoulder_roll: 1.4192, l_elbow: 2.1809, r_shoulder_pitch: -0.1682, r_shoulder_roll: -0.7554, r_elbow: 1.5591, l_hip_yaw: -0.0965,
    l_hip_roll: -0.1948, l_hip_pitch: 0.703, l_knee: 0.5581, l_ankle_pitch: 0.2887, l_ankle_roll: 0.0979, r_hip_yaw: -0.0578, r_hip_roll: -0.1116, r_hip_pitch: 1.0068, r_knee: 0.4949, r_ankle_pitch: -0.0841,
    r_ankle_roll: 0.0063}
- beat: 6.625
  pose: {head_pan: -0.0273, head_tilt: -0.2428, l_shoulder_pitch: -0.6647, l_shoulder_roll: 1.3626, l_elbow: 2.1592, r_shoulder_pitch: -0.2339, r_shoulder_roll: -0.6396, r_elbow: 1.4544, l_hip_yaw: -0.0968,
    l_hip_roll: -0.1596, l_hip_pitch: 0.7083, l_knee: 0.5821, l_ankle_pitch: 0.3016, l_ankle_roll: 0.0852, r_hip_yaw: -0.058, r_hip_roll: -0.0746, r_hip_pitch: 0.9872, r_knee: 0.4793, r_ankle_pitch: -0.0846,
    r_ankle_roll: -0.008}
- beat: 6.75
  pose: {head_pan: -0.0262, head_tilt: -0.2449, l_shoulder_pitch: -0.5136, l_shoulder_roll: 1.3126, l_elbow: 2.0757, r_shoulder_pitch: -0.3516, r_shoulder_roll: -0.5553, r_elbow: 1.4402, l_hip_yaw: -0.0849,
    l_hip_roll: -0.1366, l_hip_pitch: 0.709, l_knee: 0.6055, l_ankle_pitch: 0.318, l_ankle_roll: 0.0762, r_hip_yaw: -0.0463, r_hip_roll: -0.0504, r_hip_pitch: 0.971, r_knee: 0.4679, r_ankle_pitch: -0.0852,
    r_ankle_roll: -0.0182}
- beat: 6.875
  pose: {head_pan: -0.0241, head_tilt: -0.2551, l_shoulder_pitch: -0.3626, l_shoulder_roll: 1.2666, l_elbow: 1.9453, r_shoulder_pitch: -0.4697, r_shoulder_roll: -0.5296, r_elbow: 1.5267, l_hip_yaw: -0.0551,
    l_hip_roll: -0.1188, l_hip_pitch: 0.7138, l_knee: 0.6414, l_ankle_pitch: 0.3427, l_ankle_roll: 0.0691, r_hip_yaw: -0.0166, r_hip_roll: -0.0313, r_hip_pitch: 0.9562, r_knee: 0.4508, r_ankle_pitch: -0.0932,
    r_ankle_roll: -0.0264}
- beat: 7
  pose: {head_pan: -0.0241, head_tilt: -0.2607, l_shoulder_pitch: -0.2115, l_shoulder_roll: 1.1974, l_elbow: 1.7972, r_shoulder_pitch: -0.5762, r_shoulder_roll: -0.5781, r_elbow: 1.666, l_hip_yaw: -0.0125,
    l_hip_roll: -0.1023, l_hip_pitch: 0.7308, l_knee: 0.6915, l_ankle_pitch: 0.3735, l_ankle_roll: 0.0632, r_hip_yaw: 0.0261, r_hip_roll: -0.014, r_hip_pitch: 0.9477, r_knee: 0.4268, r_ankle_pitch: -0.1103,
    r_ankle_roll: -0.0332}
- beat: 7.125
  pose: {head_pan: -0.0269, head_tilt: -0.2547, l_shoulder_pitch: -0.0604, l_shoulder_roll: 1.1075, l_elbow: 1.6463, r_shoulder_pitch: -0.6512, r_shoulder_roll: -0.6695, r_elbow: 1.8075, l_hip_yaw: 0.032,
    l_hip_roll: -0.0878, l_hip_pitch: 0.7594, l_knee: 0.7472, l_ankle_pitch: 0.4041, l_ankle_roll: 0.0585, r_hip_yaw: 0.0711, r_hip_roll: 0.0007, r_hip_pitch: 0.9486, r_knee: 0.4019, r_ankle_pitch: -0.132,
    r_ankle_roll: -0.0382}
- beat: 7.25
  pose: {head_pan: -0.0301, head_tilt: -0.2426, l_shoulder_pitch: 0.0906, l_shoulder_roll: 1.0287, l_elbow: 1.4953, r_shoulder_pitch: -0.6461, r_shoulder_roll: -0.748, r_elbow: 1.9096, l_hip_yaw: 0.0715,
    l_hip_roll: -0.0725, l_hip_pitch: 0.7943, l_knee: 0.8031, l_ankle_pitch: 0.4314, l_ankle_roll: 0.0535, r_hip_yaw: 0.1111, r_hip_roll: 0.0156, r_hip_pitch: 0.9556, r_knee: 0.38, r_ankle_pitch: -0.1541,
    r_ankle_roll: -0.0432}
- beat: 7.375
  pose: {head_pan: -0.0314, head_tilt: -0.2312, l_shoulder_pitch: 0.2415, l_shoulder_roll: 0.9694, l_elbow: 1.3442, r_shoulder_pitch: -0.5514, r_shoulder_roll: -0.7627, r_elbow: 1.9231, l_hip_yaw: 0.1022,
    l_hip_roll: -0.0542, l_hip_pitch: 0.8254, l_knee: 0.8533, l_ankle_pitch: 0.4545, l_ankle_roll: 0.047, r_hip_yaw: 0.142, r_hip_roll: 0.0335, r_hip_pitch: 0.9614, r_knee: 0.3638, r_ankle_pitch: -0.1714,
    r_ankle_roll: -0.0492}
- beat: 7.5
  pose: {head_pan: -0.0308, head_tilt: -0.2219, l_shoulder_pitch: 0.3886, l_shoulder_roll: 0.9058, l_elbow: 1.1931, r_shoulder_pitch: -0.4101, r_shoulder_roll: -0.6885, r_elbow: 1.8555, l_hip_yaw: 0.1273,
    l_hip_roll: -0.036, l_hip_pitch: 0.8407, l_knee: 0.8919, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0403, r_hip_yaw: 0.1666, r_hip_roll: 0.0512, r_hip_pitch: 0.9597, r_knee: 0.3557, r_ankle_pitch: -0.1805,
    r_ankle_roll: -0.0553}
- beat: 7.625
  pose: {head_pan: -0.0304, head_tilt: -0.2117, l_shoulder_pitch: 0.5065, l_shoulder_roll: 0.8128, l_elbow: 1.0421, r_shoulder_pitch: -0.2599, r_shoulder_roll: -0.5696, r_elbow: 1.8194, l_hip_yaw: 0.1505,
    l_hip_roll: -0.0248, l_hip_pitch: 0.8448, l_knee: 0.9192, l_ankle_pitch: 0.4908, l_ankle_roll: 0.0358, r_hip_yaw: 0.1888, r_hip_roll: 0.0618, r_hip_pitch: 0.955, r_knee: 0.3522, r_ankle_pitch: -0.1857,
    r_ankle_roll: -0.0588}
- beat: 7.75
  pose: {head_pan: -0.0284, head_tilt: -0.2035, l_shoulder_pitch: 0.5418, l_shoulder_roll: 0.6869, l_elbow: 0.892, r_shoulder_pitch: -0.1089, r_shoulder_roll: -0.4811, r_elbow: 1.8756, l_hip_yaw: 0.1672,
    l_hip_roll: -0.0269, l_hip_pitch: 0.8465, l_knee: 0.9322, l_ankle_pitch: 0.4993, l_ankle_roll: 0.0369, r_hip_yaw: 0.2049, r_hip_roll: 0.059, r_hip_pitch: 0.9551, r_knee: 0.3505, r_ankle_pitch: -0.1905,
    r_ankle_roll: -0.0569}
- beat: 7.875
  pose: {head_pan: -0.0236, head_tilt: -0.2093, l_shoulder_pitch: 0.4695, l_shoulder_roll: 0.5446, l_elbow: 0.7499, r_shoulder_pitch: 0.0421, r_shoulder_roll: -0.4905, r_elbow: 1.9878, l_hip_yaw: 0.1713,
    l_hip_roll: -0.0386, l_hip_pitch: 0.8438, l_knee: 0.9282, l_ankle_pitch: 0.4987, l_ankle_roll: 0.0428, r_hip_yaw: 0.2089, r_hip_roll: 0.0471, r_hip_pitch: 0.9574, r_knee: 0.3513, r_ankle_pitch: -0.1917,
    r_ankle_roll: -0.0508}
- beat: 8
  pose: {head_pan: -0.021, head_tilt: -0.2315, l_shoulder_pitch: 0.333, l_shoulder_roll: 0.4216, l_elbow: 0.6532, r_shoulder_pitch: 0.1925, r_shoulder_roll: -0.6001, r_elbow: 2.0648, l_hip_yaw: 0.1578,
    l_hip_roll: -0.0435, l_hip_pitch: 0.8327, l_knee: 0.9124, l_ankle_pitch: 0.492, l_ankle_roll: 0.0475, r_hip_yaw: 0.1955, r_hip_roll: 0.0428, r_hip_pitch: 0.9528, r_knee: 0.356, r_ankle_pitch: -0.1845,
    r_ankle_roll: -0.0466}
- beat: 8.125
  pose: {head_pan: -0.0259, head_tilt: -0.2486, l_shoulder_pitch: 0.1835, l_shoulder_roll: 0.3711, l_elbow: 0.6557, r_shoulder_pitch: 0.3328, r_shoulder_roll: -0.7445, r_elbow: 2.0429, l_hip_yaw: 0.1275,
    l_hip_roll: -0.0352, l_hip_pitch: 0.8218, l_knee: 0.8931, l_ankle_pitch: 0.4802, l_ankle_roll: 0.0472, r_hip_yaw: 0.1654, r_hip_roll: 0.0523, r_hip_pitch: 0.9438, r_knee: 0.3623, r_ankle_pitch: -0.1722,
    r_ankle_roll: -0.0482}
- beat: 8.25
  pose: {head_pan: -0.0352, head_tilt: -0.2511, l_shoulder_pitch: 0.0325, l_shoulder_roll: 0.4066, l_elbow: 0.7518, r_shoulder_pitch: 0.4258, r_shoulder_roll: -0.8951, r_elbow: 1.9373, l_hip_yaw: 0.0829,
    l_hip_roll: -0.0191, l_hip_pitch: 0.8158, l_knee: 0.8707, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0429, r_hip_yaw: 0.1213, r_hip_roll: 0.0697, r_hip_pitch: 0.9359, r_knee: 0.3689, r_ankle_pitch: -0.1584,
    r_ankle_roll: -0.0537}
- beat: 8.375
  pose: {head_pan: -0.0423, head_tilt: -0.2468, l_shoulder_pitch: -0.1176, l_shoulder_roll: 0.4732, l_elbow: 0.8849, r_shoulder_pitch: 0.4226, r_shoulder_roll: -1.0458, r_elbow: 1.7946, l_hip_yaw: 0.0312,
    l_hip_roll: -0.0049, l_hip_pitch: 0.8089, l_knee: 0.8408, l_ankle_pitch: 0.4396, l_ankle_roll: 0.0389, r_hip_yaw: 0.07, r_hip_roll: 0.0845, r_hip_pitch: 0.9297, r_knee: 0.3776, r_ankle_pitch: -0.1428,
    r_ankle_roll: -0.0586}
- beat: 8.5
  pose: {head_pan: -0.044, head_tilt: -0.2488, l_shoulder_pitch: -0.2563, l_shoulder_roll: 0.5034, l_elbow: 0.9893, r_shoulder_pitch: 0.3509, r_shoulder_roll: -1.191, r_elbow: 1.6442, l_hip_yaw: -0.0201,
    l_hip_roll: -0.0022, l_hip_pitch: 0.7956, l_knee: 0.8003, l_ankle_pitch: 0.413, l_ankle_roll: 0.0393, r_hip_yaw: 0.0186, r_hip_roll: 0.0872, r_hip_pitch: 0.926, r_knee: 0.3907, r_ankle_pitch: -0.1254,
    r_ankle_roll: -0.0581}
- beat: 8.625
  pose: {head_pan: -0.0435, head_tilt: -0.2635, l_shoulder_pitch: -0.3403, l_shoulder_roll: 0.4906, l_elbow: 1.0322, r_shoulder_pitch: 0.3263, r_shoulder_roll: -1.3041, r_elbow: 1.4933, l_hip_yaw: -0.0764,
    l_hip_roll: -0.0099, l_hip_pitch: 0.7745, l_knee: 0.7475, l_ankle_pitch: 0.38, l_ankle_roll: 0.0433, r_hip_yaw: -0.0382, r_hip_roll: 0.0783, r_hip_pitch: 0.9246, r_knee: 0.4117, r_ankle_pitch: -0.1045,
    r_ankle_roll: -0.0527}
- beat: 8.75
  pose: {head_pan: -0.0424, head_tilt: -0.2848, l_shoulder_pitch: -0.322, l_shoulder_roll: 0.4433, l_elbow: 1.0571, r_shoulder_pitch: 0.3522, r_shoulder_roll: -1.3384, r_elbow: 1.344, l_hip_yaw: -0.1426,
    l_hip_roll: -0.0196, l_hip_pitch: 0.7477, l_knee: 0.6871, l_ankle_pitch: 0.3411, l_ankle_roll: 0.0475, r_hip_yaw: -0.1061, r_hip_roll: 0.0662, r_hip_pitch: 0.923, r_knee: 0.4417, r_ankle_pitch: -0.0788,
    r_ankle_roll: -0.0457}
- beat: 8.875
  pose: {head_pan: -0.0401, head_tilt: -0.293, l_shoulder_pitch: -0.2126, l_shoulder_roll: 0.3738, l_elbow: 1.1314, r_shoulder_pitch: 0.3329, r_shoulder_roll: -1.2726, r_elbow: 1.2089, l_hip_yaw: -0.2112,
    l_hip_roll: -0.0204, l_hip_pitch: 0.7274, l_knee: 0.6345, l_ankle_pitch: 0.3031, l_ankle_roll: 0.0477, r_hip_yaw: -0.1767, r_hip_roll: 0.0617, r_hip_pitch: 0.9226, r_knee: 0.4714, r_ankle_pitch: -0.0544,
    r_ankle_roll: -0.0414}
- beat: 9
  pose: {head_pan: -0.033, head_tilt: -0.2694, l_shoulder_pitch: -0.0668, l_shoulder_roll: 0.3222, l_elbow: 1.2625, r_shoulder_pitch: 0.2232, r_shoulder_roll: -1.1408, r_elbow: 1.1415, l_hip_yaw: -0.2664,
    l_hip_roll: -0.0088, l_hip_pitch: 0.7326, l_knee: 0.5998, l_ankle_pitch: 0.2704, l_ankle_roll: 0.0422, r_hip_yaw: -0.2332, r_hip_roll: 0.0692, r_hip_pitch: 0.9348, r_knee: 0.4866, r_ankle_pitch: -0.0441,
    r_ankle_roll: -0.0425}
- beat: 9.125
  pose: {head_pan: -0.0194, head_tilt: -0.2265, l_shoulder_pitch: 0.0838, l_shoulder_roll: 0.3251, l_elbow: 1.4102, r_shoulder_pitch: 0.0792, r_shoulder_roll: -0.9925, r_elbow: 1.184, l_hip_yaw: -0.3018,
    l_hip_roll: 0.0001, l_hip_pitch: 0.7582, l_knee: 0.5722, l_ankle_pitch: 0.2397, l_ankle_roll: 0.0363, r_hip_yaw: -0.2682, r_hip_roll: 0.0744, r_hip_pitch: 0.9656, r_knee: 0.4903, r_ankle_pitch: -0.0484,
    r_ankle_roll: -0.0452}
- beat: 9.25
  pose: {head_pan: -0.0012, head_tilt: -0.182, l_shoulder_pitch: 0.2349, l_shoulder_roll: 0.3889, l_elbow: 1.556, r_shoulder_pitch: -0.069, r_shoulder_roll: -0.843, r_elbow: 1.3052, l_hip_yaw: -0.3146,
    l_hip_roll: -0.0085, l_hip_pitch: 0.7865, l_knee: 0.5452, l_ankle_pitch: 0.2135, l_ankle_roll: 0.036, r_hip_yaw: -0.2792, r_hip_roll: 0.0638, r_hip_pitch: 1.0068, r_knee: 0.4909, r_ankle_pitch: -0.0602,
    r_ankle_roll: -0.0445}
- beat: 9.375
  pose: {head_pan: 0.0178, head_tilt: -0.1406, l_shoulder_pitch: 0.3859, l_shoulder_roll: 0.5024, l_elbow: 1.6751, r_shoulder_pitch: -0.2043, r_shoulder_roll: -0.7033, r_elbow: 1.4519, l_hip_yaw: -0.3052,
    l_hip_roll: -0.0341, l_hip_pitch: 0.81, l_knee: 0.5239, l_ankle_pitch: 0.1966, l_ankle_roll: 0.042, r_hip_yaw: -0.2673, r_hip_roll: 0.0382, r_hip_pitch: 1.0473, r_knee: 0.4877, r_ankle_pitch: -0.0769,
    r_ankle_roll: -0.0396}
- beat: 9.5
  pose: {head_pan: 0.0395, head_tilt: -0.1053, l_shoulder_pitch: 0.537, l_shoulder_roll: 0.6419, l_elbow: 1.7052, r_shoulder_pitch: -0.2865, r_shoulder_roll: -0.6088, r_elbow: 1.5897, l_hip_yaw: -0.2798,
    l_hip_roll: -0.0733, l_hip_pitch: 0.8275, l_knee: 0.511, l_ankle_pitch: 0.1891, l_ankle_roll: 0.0534, r_hip_yaw: -0.2391, r_hip_roll: 0.0002, r_hip_pitch: 1.0822, r_knee: 0.481, r_ankle_pitch: -0.0971,
    r_ankle_roll: -0.0305}
- beat: 9.625
  pose: {head_pan: 0.065, head_tilt: -0.0887, l_shoulder_pitch: 0.6878, l_shoulder_roll: 0.7678, l_elbow: 1.6318, r_shoulder_pitch: -0.2811, r_shoulder_roll: -0.5656, r_elbow: 1.6716, l_hip_yaw: -0.2448,
    l_hip_roll: -0.1193, l_hip_pitch: 0.8241, l_knee: 0.5069, l_ankle_pitch: 0.1935, l_ankle_roll: 0.0677, r_hip_yaw: -0.2027, r_hip_roll: -0.0441, r_hip_pitch: 1.0976, r_knee: 0.4807, r_ankle_pitch: -0.1098,
    r_ankle_roll: -0.0184}
- beat: 9.75
  pose: {head_pan: 0.0827, head_tilt: -0.0933, l_shoulder_pitch: 0.835, l_shoulder_roll: 0.8408, l_elbow: 1.4994, r_shoulder_pitch: -0.1964, r_shoulder_roll: -0.5145, r_elbow: 1.652, l_hip_yaw: -0.204,
    l_hip_roll: -0.1489, l_hip_pitch: 0.7906, l_knee: 0.5222, l_ankle_pitch: 0.2172, l_ankle_roll: 0.0765, r_hip_yaw: -0.1628, r_hip_roll: -0.0707, r_hip_pitch: 1.0742, r_knee: 0.487, r_ankle_pitch: -0.1061,
    r_ankle_roll: -0.0119}
- beat: 9.875
  pose: {head_pan: 0.0802, head_tilt: -0.1004, l_shoulder_pitch: 0.9598, l_shoulder_roll: 0.8523, l_elbow: 1.3547, r_shoulder_pitch: -0.0918, r_shoulder_roll: -0.4186, r_elbow: 1.5598, l_hip_yaw: -0.1741,
    l_hip_roll: -0.1384, l_hip_pitch: 0.7486, l_knee: 0.5562, l_ankle_pitch: 0.2514, l_ankle_roll: 0.0711, r_hip_yaw: -0.1352, r_hip_roll: -0.0566, r_hip_pitch: 1.021, r_knee: 0.4892, r_ankle_pitch: -0.0918,
    r_ankle_roll: -0.0195}
- beat: 10
  pose: {head_pan: 0.0607, head_tilt: -0.0879, l_shoulder_pitch: 1.0032, l_shoulder_roll: 0.8201, l_elbow: 1.2329, r_shoulder_pitch: -0.0403, r_shoulder_roll: -0.3373, r_elbow: 1.5089, l_hip_yaw: -0.174,
    l_hip_roll: -0.0914, l_hip_pitch: 0.7358, l_knee: 0.5929, l_ankle_pitch: 0.2749, l_ankle_roll: 0.0534, r_hip_yaw: -0.1369, r_hip_roll: -0.0077, r_hip_pitch: 0.9766, r_knee: 0.4784, r_ankle_pitch: -0.0823,
    r_ankle_roll: -0.0381}
- beat: 10.125
  pose: {head_pan: 0.0404, head_tilt: -0.0742, l_shoulder_pitch: 0.9414, l_shoulder_roll: 0.7392, l_elbow: 1.1499, r_shoulder_pitch: -0.0082, r_shoulder_roll: -0.3234, r_elbow: 1.5608, l_hip_yaw: -0.1851,
    l_hip_roll: -0.0389, l_hip_pitch: 0.7483, l_knee: 0.6282, l_ankle_pitch: 0.2891, l_ankle_roll: 0.0353, r_hip_yaw: -0.1487, r_hip_roll: 0.045, r_hip_pitch: 0.9515, r_knee: 0.4599, r_ankle_pitch: -0.0823,
    r_ankle_roll: -0.0562}
- beat: 10.25
  pose: {head_pan: 0.0306, head_tilt: -0.0907, l_shoulder_pitch: 0.8129, l_shoulder_roll: 0.616, l_elbow: 1.0708, r_shoulder_pitch: 0.0733, r_shoulder_roll: -0.3446, r_elbow: 1.6838, l_hip_yaw: -0.1934,
    l_hip_roll: -0.0019, l_hip_pitch: 0.7591, l_knee: 0.6562, l_ankle_pitch: 0.3002, l_ankle_roll: 0.0236, r_hip_yaw: -0.1576, r_hip_roll: 0.0817, r_hip_pitch: 0.9344, r_knee: 0.4467, r_ankle_pitch: -0.0831,
    r_ankle_roll: -0.0674}
- beat: 10.375
  pose: {head_pan: 0.0352, head_tilt: -0.1364, l_shoulder_pitch: 0.6643, l_shoulder_roll: 0.4911, l_elbow: 0.9624, r_shoulder_pitch: 0.2062, r_shoulder_roll: -0.367, r_elbow: 1.8166, l_hip_yaw: -0.2006,
    l_hip_roll: 0.0193, l_hip_pitch: 0.7556, l_knee: 0.6719, l_ankle_pitch: 0.3089, l_ankle_roll: 0.0174, r_hip_yaw: -0.1659, r_hip_roll: 0.1026, r_hip_pitch: 0.9172, r_knee: 0.445, r_ankle_pitch: -0.0775,
    r_ankle_roll: -0.0728}
- beat: 10.5
  pose: {head_pan: 0.0486, head_tilt: -0.1644, l_shoulder_pitch: 0.5133, l_shoulder_roll: 0.4344, l_elbow: 0.8782, r_shoulder_pitch: 0.3554, r_shoulder_roll: -0.4281, r_elbow: 1.8866, l_hip_yaw: -0.2033,
    l_hip_roll: 0.051, l_hip_pitch: 0.7609, l_knee: 0.698, l_ankle_pitch: 0.3228, l_ankle_roll: 0.0074, r_hip_yaw: -0.1695, r_hip_roll: 0.1335, r_hip_pitch: 0.9011, r_knee: 0.4376, r_ankle_pitch: -0.0747,
    r_ankle_roll: -0.0817}
- beat: 10.625
  pose: {head_pan: 0.0676, head_tilt: -0.1477, l_shoulder_pitch: 0.3623, l_shoulder_roll: 0.4634, l_elbow: 0.8884, r_shoulder_pitch: 0.5064, r_shoulder_roll: -0.5434, r_elbow: 1.8494, l_hip_yaw: -0.2021,
    l_hip_roll: 0.1029, l_hip_pitch: 0.7831, l_knee: 0.7432, l_ankle_pitch: 0.3441, l_ankle_roll: -0.0099, r_hip_yaw: -0.1689, r_hip_roll: 0.1837, r_hip_pitch: 0.8861, r_knee: 0.4198, r_ankle_pitch: -0.0776,
    r_ankle_roll: -0.0972}
- beat: 10.75
  pose: {head_pan: 0.0947, head_tilt: -0.1053, l_shoulder_pitch: 0.2112, l_shoulder_roll: 0.5056, l_elbow: 0.9899, r_shoulder_pitch: 0.6574, r_shoulder_roll: -0.6843, r_elbow: 1.7312, l_hip_yaw: -0.2077,
    l_hip_roll: 0.1464, l_hip_pitch: 0.793, l_knee: 0.7774, l_ankle_pitch: 0.3618, l_ankle_roll: -0.024, r_hip_yaw: -0.1756, r_hip_roll: 0.2253, r_hip_pitch: 0.8678, r_knee: 0.4108, r_ankle_pitch: -0.0736,
    r_ankle_roll: -0.1089}
- beat: 10.875
  pose: {head_pan: 0.1202, head_tilt: -0.0721, l_shoulder_pitch: 0.0601, l_shoulder_roll: 0.4776, l_elbow: 1.1324, r_shoulder_pitch: 0.8077, r_shoulder_roll: -0.8178, r_elbow: 1.5882, l_hip_yaw: -0.2174,
    l_hip_roll: 0.1469, l_hip_pitch: 0.7637, l_knee: 0.7757, l_ankle_pitch: 0.3695, l_ankle_roll: -0.0213, r_hip_yaw: -0.1873, r_hip_roll: 0.2256, r_hip_pitch: 0.8432, r_knee: 0.4242, r_ankle_pitch: -0.0558,
    r_ankle_roll: -0.1054}
- beat: 11
  pose: {head_pan: 0.1168, head_tilt: -0.06, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.3956, l_elbow: 1.2758, r_shoulder_pitch: 0.9462, r_shoulder_roll: -0.922, r_elbow: 1.4731, l_hip_yaw: -0.2182,
    l_hip_roll: 0.1076, l_hip_pitch: 0.7035, l_knee: 0.7486, l_ankle_pitch: 0.3733, l_ankle_roll: -0.0034, r_hip_yaw: -0.1902, r_hip_roll: 0.1886, r_hip_pitch: 0.8154, r_knee: 0.4532, r_ankle_pitch: -0.0299,
    r_ankle_roll: -0.0891}
- beat: 11.125
  pose: {head_pan: 0.0813, head_tilt: -0.0497, l_shoulder_pitch: -0.2319, l_shoulder_roll: 0.3443, l_elbow: 1.3905, r_shoulder_pitch: 1.0309, r_shoulder_roll: -1.0071, r_elbow: 1.4433, l_hip_yaw: -0.2173,
    l_hip_roll: 0.0634, l_hip_pitch: 0.6462, l_knee: 0.7148, l_ankle_pitch: 0.3727, l_ankle_roll: 0.015, r_hip_yaw: -0.1909, r_hip_roll: 0.1466, r_hip_pitch: 0.7951, r_knee: 0.4833, r_ankle_pitch: -0.0049,
    r_ankle_roll: -0.0722}
- beat: 11.25
  pose: {head_pan: 0.037, head_tilt: -0.0375, l_shoulder_pitch: -0.3303, l_shoulder_roll: 0.333, l_elbow: 1.4603, r_shoulder_pitch: 1.0123, r_shoulder_roll: -1.0545, r_elbow: 1.5006, l_hip_yaw: -0.2193,
    l_hip_roll: 0.0281, l_hip_pitch: 0.6111, l_knee: 0.6822, l_ankle_pitch: 0.3653, l_ankle_roll: 0.0283, r_hip_yaw: -0.1937, r_hip_roll: 0.1122, r_hip_pitch: 0.7908, r_knee: 0.5065, r_ankle_pitch: 0.0118,
    r_ankle_roll: -0.0596}
- beat: 11.375
  pose: {head_pan: 0.0115, head_tilt: -0.0317, l_shoulder_pitch: -0.328, l_shoulder_roll: 0.311, l_elbow: 1.5223, r_shoulder_pitch: 0.9, r_shoulder_roll: -1.0129, r_elbow: 1.5491, l_hip_yaw: -0.2084, l_hip_roll: 0.0055,
    l_hip_pitch: 0.6013, l_knee: 0.6678, l_ankle_pitch: 0.3611, l_ankle_roll: 0.0364, r_hip_yaw: -0.1824, r_hip_roll: 0.0908, r_hip_pitch: 0.7972, r_knee: 0.5133, r_ankle_pitch: 0.012, r_ankle_roll: -0.0527}
- beat: 11.5
  pose: {head_pan: 0.0106, head_tilt: -0.0191, l_shoulder_pitch: -0.2233, l_shoulder_roll: 0.3017, l_elbow: 1.6299, r_shoulder_pitch: 0.754, r_shoulder_roll: -0.8919, r_elbow: 1.4996, l_hip_yaw: -0.1681,
    l_hip_roll: -0.0044, l_hip_pitch: 0.6056, l_knee: 0.6824, l_ankle_pitch: 0.3728, l_ankle_roll: 0.0399, r_hip_yaw: -0.1414, r_hip_roll: 0.0832, r_hip_pitch: 0.8024, r_knee: 0.5016, r_ankle_pitch: -0.0038,
    r_ankle_roll: -0.0517}
- beat: 11.625
  pose: {head_pan: 0.0128, head_tilt: 0.0067, l_shoulder_pitch: -0.0802, l_shoulder_roll: 0.3647, l_elbow: 1.761, r_shoulder_pitch: 0.6033, r_shoulder_roll: -0.746, r_elbow: 1.4131, l_hip_yaw: -0.1031,
    l_hip_roll: -0.0179, l_hip_pitch: 0.5952, l_knee: 0.7037, l_ankle_pitch: 0.3968, l_ankle_roll: 0.0437, r_hip_yaw: -0.0763, r_hip_roll: 0.0724, r_hip_pitch: 0.8, r_knee: 0.4931, r_ankle_pitch: -0.0179,
    r_ankle_roll: -0.0505}
- beat: 11.75
  pose: {head_pan: 0.0002, head_tilt: 0.0235, l_shoulder_pitch: 0.0702, l_shoulder_roll: 0.4888, l_elbow: 1.8592, r_shoulder_pitch: 0.4523, r_shoulder_roll: -0.6016, r_elbow: 1.3889, l_hip_yaw: -0.0182,
    l_hip_roll: -0.0405, l_hip_pitch: 0.547, l_knee: 0.716, l_ankle_pitch: 0.4306, l_ankle_roll: 0.0493, r_hip_yaw: 0.0065, r_hip_roll: 0.0519, r_hip_pitch: 0.7823, r_knee: 0.5042, r_ankle_pitch: -0.0163,
    r_ankle_roll: -0.0464}
- beat: 11.875
  pose: {head_pan: -0.0242, head_tilt: -0.001, l_shoulder_pitch: 0.2213, l_shoulder_roll: 0.6297, l_elbow: 1.8577, r_shoulder_pitch: 0.3018, r_shoulder_roll: -0.4911, r_elbow: 1.4688, l_hip_yaw: 0.0736,
    l_hip_roll: -0.0558, l_hip_pitch: 0.4599, l_knee: 0.7199, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0512, r_hip_yaw: 0.0937, r_hip_roll: 0.037, r_hip_pitch: 0.7426, r_knee: 0.5354, r_ankle_pitch: 0.0052,
    r_ankle_roll: -0.0438}
- beat: 12
  pose: {head_pan: -0.0341, head_tilt: -0.0697, l_shoulder_pitch: 0.3724, l_shoulder_roll: 0.7471, l_elbow: 1.7571, r_shoulder_pitch: 0.1594, r_shoulder_roll: -0.4756, r_elbow: 1.6059, l_hip_yaw: 0.1464,
    l_hip_roll: -0.0523, l_hip_pitch: 0.3587, l_knee: 0.7174, l_ankle_pitch: 0.5123, l_ankle_roll: 0.0473, r_hip_yaw: 0.1607, r_hip_roll: 0.0394, r_hip_pitch: 0.6891, r_knee: 0.5756, r_ankle_pitch: 0.04,
    r_ankle_roll: -0.0458}
- beat: 12.125
  pose: {head_pan: -0.0257, head_tilt: -0.1283, l_shoulder_pitch: 0.5234, l_shoulder_roll: 0.8342, l_elbow: 1.6417, r_shoulder_pitch: 0.0499, r_shoulder_roll: -0.5429, r_elbow: 1.7553, l_hip_yaw: 0.187,
    l_hip_roll: -0.0481, l_hip_pitch: 0.2771, l_knee: 0.7051, l_ankle_pitch: 0.5355, l_ankle_roll: 0.0442, r_hip_yaw: 0.1969, r_hip_roll: 0.0427, r_hip_pitch: 0.6461, r_knee: 0.6113, r_ankle_pitch: 0.0727,
    r_ankle_roll: -0.0471}
- beat: 12.25
  pose: {head_pan: -0.0199, head_tilt: -0.1376, l_shoulder_pitch: 0.6743, l_shoulder_roll: 0.9188, l_elbow: 1.5934, r_shoulder_pitch: -0.0148, r_shoulder_roll: -0.6117, r_elbow: 1.9039, l_hip_yaw: 0.1993,
    l_hip_roll: -0.0518, l_hip_pitch: 0.2417, l_knee: 0.6913, l_ankle_pitch: 0.5396, l_ankle_roll: 0.0445, r_hip_yaw: 0.2075, r_hip_roll: 0.0386, r_hip_pitch: 0.6305, r_knee: 0.6281, r_ankle_pitch: 0.0877,
    r_ankle_roll: -0.0462}
- beat: 12.375
  pose: {head_pan: -0.0266, head_tilt: -0.1104, l_shoulder_pitch: 0.8214, l_shoulder_roll: 0.9886, l_elbow: 1.6541, r_shoulder_pitch: -0.0745, r_shoulder_roll: -0.6466, r_elbow: 2.035, l_hip_yaw: 0.1937,
    l_hip_roll: -0.0532, l_hip_pitch: 0.2503, l_knee: 0.6888, l_ankle_pitch: 0.5355, l_ankle_roll: 0.0444, r_hip_yaw: 0.2025, r_hip_roll: 0.0373, r_hip_pitch: 0.6352, r_knee: 0.6223, r_ankle_pitch: 0.084,
    r_ankle_roll: -0.0466}
- beat: 12.5
  pose: {head_pan: -0.0333, head_tilt: -0.0828, l_shoulder_pitch: 0.9381, l_shoulder_roll: 0.9694, l_elbow: 1.7524, r_shoulder_pitch: -0.1303, r_shoulder_roll: -0.715, r_elbow: 2.0958, l_hip_yaw: 0.1797,
    l_hip_roll: -0.0523, l_hip_pitch: 0.2657, l_knee: 0.6914, l_ankle_pitch: 0.5313, l_ankle_roll: 0.0453, r_hip_yaw: 0.1894, r_hip_roll: 0.039, r_hip_pitch: 0.64, r_knee: 0.6139, r_ankle_pitch: 0.0795,
    r_ankle_roll: -0.0466}
- beat: 12.625
  pose: {head_pan: -0.0344, head_tilt: -0.0689, l_shoulder_pitch: 0.9694, l_shoulder_roll: 0.864, l_elbow: 1.7815, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.8367, r_elbow: 2.0525, l_hip_yaw: 0.1692,
    l_hip_roll: -0.0533, l_hip_pitch: 0.2587, l_knee: 0.6903, l_ankle_pitch: 0.5311, l_ankle_roll: 0.0484, r_hip_yaw: 0.1784, r_hip_roll: 0.0388, r_hip_pitch: 0.6328, r_knee: 0.6196, r_ankle_pitch: 0.0863,
    r_ankle_roll: -0.0442}
- beat: 12.75
  pose: {head_pan: -0.033, head_tilt: -0.0568, l_shoulder_pitch: 0.8942, l_shoulder_roll: 0.7206, l_elbow: 1.7062, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.983, r_elbow: 1.9462, l_hip_yaw: 0.1663,
    l_hip_roll: -0.0597, l_hip_pitch: 0.2247, l_knee: 0.6817, l_ankle_pitch: 0.5345, l_ankle_roll: 0.0538, r_hip_yaw: 0.1735, r_hip_roll: 0.0329, r_hip_pitch: 0.6147, r_knee: 0.6442, r_ankle_pitch: 0.1069,
    r_ankle_roll: -0.0391}
- beat: 12.875
  pose: {head_pan: -0.0386, head_tilt: -0.0233, l_shoulder_pitch: 0.7573, l_shoulder_roll: 0.5704, l_elbow: 1.5699, r_shoulder_pitch: 0.1369, r_shoulder_roll: -1.1334, r_elbow: 1.8731, l_hip_yaw: 0.1754,
    l_hip_roll: -0.0804, l_hip_pitch: 0.1785, l_knee: 0.6618, l_ankle_pitch: 0.5363, l_ankle_roll: 0.0636, r_hip_yaw: 0.1803, r_hip_roll: 0.0116, r_hip_pitch: 0.6019, r_knee: 0.6833, r_ankle_pitch: 0.1344,
    r_ankle_roll: -0.0287}
- beat: 13
  pose: {head_pan: -0.0636, head_tilt: 0.0211, l_shoulder_pitch: 0.6075, l_shoulder_roll: 0.4254, l_elbow: 1.4269, r_shoulder_pitch: 0.2758, r_shoulder_roll: -1.2782, r_elbow: 1.8942, l_hip_yaw: 0.2045,
    l_hip_roll: -0.11, l_hip_pitch: 0.1425, l_knee: 0.6383, l_ankle_pitch: 0.5365, l_ankle_roll: 0.0752, r_hip_yaw: 0.2082, r_hip_roll: -0.0202, r_hip_pitch: 0.6065, r_knee: 0.7192, r_ankle_pitch: 0.1532,
    r_ankle_roll: -0.0146}
- beat: 13.125
  pose: {head_pan: -0.0966, head_tilt: 0.0385, l_shoulder_pitch: 0.4565, l_shoulder_roll: 0.3118, l_elbow: 1.3078, r_shoulder_pitch: 0.3643, r_shoulder_roll: -1.3929, r_elbow: 1.9536, l_hip_yaw: 0.2412,
    l_hip_roll: -0.1271, l_hip_pitch: 0.122, l_knee: 0.6242, l_ankle_pitch: 0.54, l_ankle_roll: 0.0815, r_hip_yaw: 0.2445, r_hip_roll: -0.0405, r_hip_pitch: 0.6158, r_knee: 0.7378, r_ankle_pitch: 0.1596,
    r_ankle_roll: -0.0052}
- beat: 13.25
  pose: {head_pan: -0.1107, head_tilt: 0.0249, l_shoulder_pitch: 0.3055, l_shoulder_roll: 0.2754, l_elbow: 1.2393, r_shoulder_pitch: 0.3511, r_shoulder_roll: -1.4438, r_elbow: 1.9809, l_hip_yaw: 0.2625,
    l_hip_roll: -0.1164, l_hip_pitch: 0.1067, l_knee: 0.6253, l_ankle_pitch: 0.5505, l_ankle_roll: 0.0774, r_hip_yaw: 0.2652, r_hip_roll: -0.0313, r_hip_pitch: 0.6088, r_knee: 0.7406, r_ankle_pitch: 0.1635,
    r_ankle_roll: -0.0078}
- beat: 13.375
  pose: {head_pan: -0.0966, head_tilt: 0.0054, l_shoulder_pitch: 0.1545, l_shoulder_roll: 0.3377, l_elbow: 1.2293, r_shoulder_pitch: 0.2441, r_shoulder_roll: -1.4397, r_elbow: 1.9868, l_hip_yaw: 0.2537,
    l_hip_roll: -0.0765, l_hip_pitch: 0.0849, l_knee: 0.6399, l_ankle_pitch: 0.5687, l_ankle_roll: 0.0625, r_hip_yaw: 0.2548, r_hip_roll: 0.01, r_hip_pitch: 0.5745, r_knee: 0.7369, r_ankle_pitch: 0.1759,
    r_ankle_roll: -0.024}
- beat: 13.5
  pose: {head_pan: -0.0718, head_tilt: -0.0077, l_shoulder_pitch: 0.0054, l_shoulder_roll: 0.441, l_elbow: 1.2564, r_shoulder_pitch: 0.1316, r_shoulder_roll: -1.4337, r_elbow: 2.0303, l_hip_yaw: 0.2184,
    l_hip_roll: -0.0202, l_hip_pitch: 0.065, l_knee: 0.665, l_ankle_pitch: 0.5905, l_ankle_roll: 0.0417, r_hip_yaw: 0.2175, r_hip_roll: 0.069, r_hip_pitch: 0.5242, r_knee: 0.7254, r_ankle_pitch: 0.1916,
    r_ankle_roll: -0.0475}
- beat: 13.625
  pose: {head_pan: -0.0498, head_tilt: -0.0138, l_shoulder_pitch: -0.1283, l_shoulder_roll: 0.523, l_elbow: 1.298, r_shoulder_pitch: 0.0898, r_shoulder_roll: -1.4352, r_elbow: 2.0822, l_hip_yaw: 0.162,
    l_hip_roll: 0.038, l_hip_pitch: 0.0587, l_knee: 0.6981, l_ankle_pitch: 0.6109, l_ankle_roll: 0.0207, r_hip_yaw: 0.1593, r_hip_roll: 0.1296, r_hip_pitch: 0.4714, r_knee: 0.7038, r_ankle_pitch: 0.2035,
    r_ankle_roll: -0.0709}
- beat: 13.75
  pose: {head_pan: -0.0325, head_tilt: -0.0193, l_shoulder_pitch: -0.214, l_shoulder_roll: 0.5596, l_elbow: 1.3374, r_shoulder_pitch: 0.1152, r_shoulder_roll: -1.4544, r_elbow: 2.0632, l_hip_yaw: 0.0878,
    l_hip_roll: 0.0914, l_hip_pitch: 0.0616, l_knee: 0.7369, l_ankle_pitch: 0.6294, l_ankle_roll: 0.0025, r_hip_yaw: 0.0834, r_hip_roll: 0.1841, r_hip_pitch: 0.4177, r_knee: 0.6783, r_ankle_pitch: 0.2141,
    r_ankle_roll: -0.0902}
- beat: 13.875
  pose: {head_pan: -0.016, head_tilt: -0.0314, l_shoulder_pitch: -0.2344, l_shoulder_roll: 0.5561, l_elbow: 1.3749, r_shoulder_pitch: 0.1019, r_shoulder_roll: -1.4904, r_elbow: 1.9609, l_hip_yaw: 0.0088,
    l_hip_roll: 0.1387, l_hip_pitch: 0.0635, l_knee: 0.7782, l_ankle_pitch: 0.6485, l_ankle_roll: -0.0129, r_hip_yaw: 0.0026, r_hip_roll: 0.2303, r_hip_pitch: 0.3629, r_knee: 0.6572, r_ankle_pitch: 0.2268,
    r_ankle_roll: -0.1048}
- beat: 14
  pose: {head_pan: 0.0022, head_tilt: -0.0403, l_shoulder_pitch: -0.2444, l_shoulder_roll: 0.5353, l_elbow: 1.4235, r_shoulder_pitch: 0.0006, r_shoulder_roll: -1.5066, r_elbow: 1.8542, l_hip_yaw: -0.0565,
    l_hip_roll: 0.1793, l_hip_pitch: 0.0633, l_knee: 0.8161, l_ankle_pitch: 0.6674, l_ankle_roll: -0.0263, r_hip_yaw: -0.0643, r_hip_roll: 0.2681, r_hip_pitch: 0.3161, r_knee: 0.6415, r_ankle_pitch: 0.2383,
    r_ankle_roll: -0.1155}
- beat: 14.125
  pose: {head_pan: 0.0171, head_tilt: -0.0354, l_shoulder_pitch: -0.2731, l_shoulder_roll: 0.5176, l_elbow: 1.476, r_shoulder_pitch: -0.1414, r_shoulder_roll: -1.5182, r_elbow: 1.7724, l_hip_yaw: -0.106,
    l_hip_roll: 0.2138, l_hip_pitch: 0.0636, l_knee: 0.8483, l_ankle_pitch: 0.6845, l_ankle_roll: -0.0381, r_hip_yaw: -0.1149, r_hip_roll: 0.2989, r_hip_pitch: 0.2799, r_knee: 0.6292, r_ankle_pitch: 0.2469,
    r_ankle_roll: -0.1237}
- beat: 14.25
  pose: {head_pan: 0.0245, head_tilt: -0.0221, l_shoulder_pitch: -0.301, l_shoulder_roll: 0.5153, l_elbow: 1.5144, r_shoulder_pitch: -0.2918, r_shoulder_roll: -1.5323, r_elbow: 1.7014, l_hip_yaw: -0.1459,
    l_hip_roll: 0.2415, l_hip_pitch: 0.0634, l_knee: 0.8742, l_ankle_pitch: 0.6988, l_ankle_roll: -0.048, r_hip_yaw: -0.1555, r_hip_roll: 0.3228, r_hip_pitch: 0.2512, r_knee: 0.6202, r_ankle_pitch: 0.2543,
    r_ankle_roll: -0.1298}
- beat: 14.375
  pose: {head_pan: 0.0246, head_tilt: -0.0128, l_shoulder_pitch: -0.3149, l_shoulder_roll: 0.5229, l_elbow: 1.5314, r_shoulder_pitch: -0.4422, r_shoulder_roll: -1.5219, r_elbow: 1.6696, l_hip_yaw: -0.1754,
    l_hip_roll: 0.26, l_hip_pitch: 0.0624, l_knee: 0.8915, l_ankle_pitch: 0.7085, l_ankle_roll: -0.0549, r_hip_yaw: -0.1854, r_hip_roll: 0.3381, r_hip_pitch: 0.2309, r_knee: 0.6149, r_ankle_pitch: 0.2605,
    r_ankle_roll: -0.1336}
- beat: 14.5
  pose: {head_pan: 0.0203, head_tilt: -0.0082, l_shoulder_pitch: -0.3238, l_shoulder_roll: 0.5224, l_elbow: 1.534, r_shoulder_pitch: -0.5851, r_shoulder_roll: -1.5044, r_elbow: 1.6765, l_hip_yaw: -0.1905,
    l_hip_roll: 0.2693, l_hip_pitch: 0.0628, l_knee: 0.9, l_ankle_pitch: 0.7133, l_ankle_roll: -0.0584, r_hip_yaw: -0.2006, r_hip_roll: 0.3457, r_hip_pitch: 0.2215, r_knee: 0.6121, r_ankle_pitch: 0.2637,
    r_ankle_roll: -0.1353}
- beat: 14.625
  pose: {head_pan: 0.0154, head_tilt: -0.0031, l_shoulder_pitch: -0.3212, l_shoulder_roll: 0.5122, l_elbow: 1.5142, r_shoulder_pitch: -0.7008, r_shoulder_roll: -1.4941, r_elbow: 1.6626, l_hip_yaw: -0.1917,
    l_hip_roll: 0.2681, l_hip_pitch: 0.07, l_knee: 0.8996, l_ankle_pitch: 0.7108, l_ankle_roll: -0.0574, r_hip_yaw: -0.2014, r_hip_roll: 0.3445, r_hip_pitch: 0.2269, r_knee: 0.6101, r_ankle_pitch: 0.2616,
    r_ankle_roll: -0.1344}
- beat: 14.75
  pose: {head_pan: 0.0084, head_tilt: 0.0064, l_shoulder_pitch: -0.3017, l_shoulder_roll: 0.491, l_elbow: 1.4562, r_shoulder_pitch: -0.7824, r_shoulder_roll: -1.4848, r_elbow: 1.6553, l_hip_yaw: -0.1765,
    l_hip_roll: 0.2561, l_hip_pitch: 0.0904, l_knee: 0.8904, l_ankle_pitch: 0.6991, l_ankle_roll: -0.0522, r_hip_yaw: -0.1848, r_hip_roll: 0.3344, r_hip_pitch: 0.2527, r_knee: 0.6066, r_ankle_pitch: 0.2505,
    r_ankle_roll: -0.131}
- beat: 14.875
  pose: {head_pan: -0.0107, head_tilt: 0.0272, l_shoulder_pitch: -0.2697, l_shoulder_roll: 0.456, l_elbow: 1.3602, r_shoulder_pitch: -0.8467, r_shoulder_roll: -1.4656, r_elbow: 1.7296, l_hip_yaw: -0.1373,
    l_hip_roll: 0.2346, l_hip_pitch: 0.1249, l_knee: 0.8726, l_ankle_pitch: 0.6794, l_ankle_roll: -0.0438, r_hip_yaw: -0.1431, r_hip_roll: 0.3166, r_hip_pitch: 0.3019, r_knee: 0.5997, r_ankle_pitch: 0.2278,
    r_ankle_roll: -0.1261}
- beat: 15
  pose: {head_pan: -0.0414, head_tilt: 0.061, l_shoulder_pitch: -0.22, l_shoulder_roll: 0.4241, l_elbow: 1.2481, r_shoulder_pitch: -0.8513, r_shoulder_roll: -1.4008, r_elbow: 1.8445, l_hip_yaw: -0.0802,
    l_hip_roll: 0.2045, l_hip_pitch: 0.172, l_knee: 0.8493, l_ankle_pitch: 0.6537, l_ankle_roll: -0.0329, r_hip_yaw: -0.0821, r_hip_roll: 0.2906, r_hip_pitch: 0.3695, r_knee: 0.5873, r_ankle_pitch: 0.1935,
    r_ankle_roll: -0.1193}
- beat: 15.125
  pose: {head_pan: -0.0668, head_tilt: 0.099, l_shoulder_pitch: -0.15, l_shoulder_roll: 0.4119, l_elbow: 1.1462, r_shoulder_pitch: -0.7652, r_shoulder_roll: -1.283, r_elbow: 1.9144, l_hip_yaw: -0.0209,
    l_hip_roll: 0.1643, l_hip_pitch: 0.234, l_knee: 0.8241, l_ankle_pitch: 0.6216, l_ankle_roll: -0.0192, r_hip_yaw: -0.0178, r_hip_roll: 0.2541, r_hip_pitch: 0.4507, r_knee: 0.5686, r_ankle_pitch: 0.1497,
    r_ankle_roll: -0.1092}
- beat: 15.25
  pose: {head_pan: -0.0677, head_tilt: 0.1292, l_shoulder_pitch: -0.0778, l_shoulder_roll: 0.4262, l_elbow: 1.0846, r_shoulder_pitch: -0.6266, r_shoulder_roll: -1.138, r_elbow: 1.8828, l_hip_yaw: 0.0235,
    l_hip_roll: 0.115, l_hip_pitch: 0.305, l_knee: 0.7991, l_ankle_pitch: 0.5845, l_ankle_roll: -0.0027, r_hip_yaw: 0.0322, r_hip_roll: 0.2073, r_hip_pitch: 0.5364, r_knee: 0.549, r_ankle_pitch: 0.1042,
    r_ankle_roll: -0.0956}
- beat: 15.375
  pose: {head_pan: -0.0434, head_tilt: 0.1376, l_shoulder_pitch: -0.0418, l_shoulder_roll: 0.4498, l_elbow: 1.0773, r_shoulder_pitch: -0.4773, r_shoulder_roll: -0.9873, r_elbow: 1.7636, l_hip_yaw: 0.0458,
    l_hip_roll: 0.0616, l_hip_pitch: 0.363, l_knee: 0.772, l_ankle_pitch: 0.5484, l_ankle_roll: 0.0149, r_hip_yaw: 0.0592, r_hip_roll: 0.1554, r_hip_pitch: 0.6093, r_knee: 0.5394, r_ankle_pitch: 0.0707,
    r_ankle_roll: -0.0798}
- beat: 15.5
  pose: {head_pan: -0.0182, head_tilt: 0.1259, l_shoulder_pitch: -0.0637, l_shoulder_roll: 0.4545, l_elbow: 1.1191, r_shoulder_pitch: -0.3358, r_shoulder_roll: -0.8363, r_elbow: 1.619, l_hip_yaw: 0.0584,
    l_hip_roll: 0.0111, l_hip_pitch: 0.3938, l_knee: 0.7414, l_ankle_pitch: 0.519, l_ankle_roll: 0.0315, r_hip_yaw: 0.0749, r_hip_roll: 0.1055, r_hip_pitch: 0.6609, r_knee: 0.5409, r_ankle_pitch: 0.0524,
    r_ankle_roll: -0.0643}
- beat: 15.625
  pose: {head_pan: -0.0023, head_tilt: 0.1105, l_shoulder_pitch: -0.1194, l_shoulder_roll: 0.4436, l_elbow: 1.2103, r_shoulder_pitch: -0.2282, r_shoulder_roll: -0.6862, r_elbow: 1.4825, l_hip_yaw: 0.0684,
    l_hip_roll: -0.0294, l_hip_pitch: 0.4103, l_knee: 0.7144, l_ankle_pitch: 0.4975, l_ankle_roll: 0.0444, r_hip_yaw: 0.0869, r_hip_roll: 0.0649, r_hip_pitch: 0.6972, r_knee: 0.5445, r_ankle_pitch: 0.0411,
    r_ankle_roll: -0.0517}
- beat: 15.75
  pose: {head_pan: 0.0068, head_tilt: 0.1047, l_shoulder_pitch: -0.1645, l_shoulder_roll: 0.4262, l_elbow: 1.3294, r_shoulder_pitch: -0.1833, r_shoulder_roll: -0.5431, r_elbow: 1.3868, l_hip_yaw: 0.0726,
    l_hip_roll: -0.056, l_hip_pitch: 0.4291, l_knee: 0.6969, l_ankle_pitch: 0.4813, l_ankle_roll: 0.0523, r_hip_yaw: 0.0929, r_hip_roll: 0.0378, r_hip_pitch: 0.7263, r_knee: 0.5427, r_ankle_pitch: 0.0298,
    r_ankle_roll: -0.0437}
- beat: 15.875
  pose: {head_pan: 0.0124, head_tilt: 0.1068, l_shoulder_pitch: -0.1777, l_shoulder_roll: 0.3981, l_elbow: 1.4326, r_shoulder_pitch: -0.1962, r_shoulder_roll: -0.4339, r_elbow: 1.3534, l_hip_yaw: 0.0681,
    l_hip_roll: -0.0696, l_hip_pitch: 0.4484, l_knee: 0.6875, l_ankle_pitch: 0.4693, l_ankle_roll: 0.0561, r_hip_yaw: 0.09, r_hip_roll: 0.0239, r_hip_pitch: 0.747, r_knee: 0.5383, r_ankle_pitch: 0.021,
    r_ankle_roll: -0.04}
- beat: 16
  pose: {head_pan: 0.016, head_tilt: 0.1088, l_shoulder_pitch: -0.1787, l_shoulder_roll: 0.3655, l_elbow: 1.4944, r_shoulder_pitch: -0.2224, r_shoulder_roll: -0.38, r_elbow: 1.3445, l_hip_yaw: 0.061, l_hip_roll: -0.0751,
    l_hip_pitch: 0.4583, l_knee: 0.682, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0578, r_hip_yaw: 0.0837, r_hip_roll: 0.0183, r_hip_pitch: 0.7567, r_knee: 0.5368, r_ankle_pitch: 0.0181, r_ankle_roll: -0.0384}
