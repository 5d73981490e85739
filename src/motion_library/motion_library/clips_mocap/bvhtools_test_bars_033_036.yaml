# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_033_036
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 33-36, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0613, head_tilt: -0.1224, l_shoulder_pitch: 0.4014, l_shoulder_roll: 0.1553, l_elbow: 0.8018, r_shoulder_pitch: 0.7393, r_shoulder_roll: -0.4948, r_elbow: 1.8293, l_hip_yaw: -0.0428,
    l_hip_roll: 0.1021, l_hip_pitch: 0.561, l_knee: 0.6598, l_ankle_pitch: 0.2253, l_ankle_roll: -0.0688, r_hip_yaw: -0.0569, r_hip_roll: -0.0086, r_hip_pitch: 0.4344, r_knee: 0.6432, r_ankle_pitch: 0.3347,
    r_ankle_roll: 0.0429}
- beat: 0.125
  pose: {head_pan: -0.0628, head_tilt: -0.1246, l_shoulder_pitch: 0.3918, l_shoulder_roll: 0.1521, l_elbow: 0.7996, r_shoulder_pitch: 0.7402, r_shoulder_roll: -0.5001, r_elbow: 1.8231, l_hip_yaw: -0.0726,
    l_hip_roll: 0.1104, l_hip_pitch: 0.5641, l_knee: 0.6593, l_ankle_pitch: 0.2205, l_ankle_roll: -0.0721, r_hip_yaw: -0.0867, r_hip_roll: -0.0012, r_hip_pitch: 0.4274, r_knee: 0.6444, r_ankle_pitch: 0.3415,
    r_ankle_roll: 0.0404}
- beat: 0.25
  pose: {head_pan: -0.0647, head_tilt: -0.1253, l_shoulder_pitch: 0.3746, l_shoulder_roll: 0.1532, l_elbow: 0.796, r_shoulder_pitch: 0.7458, r_shoulder_roll: -0.5002, r_elbow: 1.8213, l_hip_yaw: -0.097,
    l_hip_roll: 0.1203, l_hip_pitch: 0.5649, l_knee: 0.6622, l_ankle_pitch: 0.2194, l_ankle_roll: -0.0761, r_hip_yaw: -0.1107, r_hip_roll: 0.0078, r_hip_pitch: 0.4175, r_knee: 0.6438, r_ankle_pitch: 0.3476,
    r_ankle_roll: 0.0373}
- beat: 0.375
  pose: {head_pan: -0.0667, head_tilt: -0.1259, l_shoulder_pitch: 0.3593, l_shoulder_roll: 0.1564, l_elbow: 0.7823, r_shoulder_pitch: 0.7531, r_shoulder_roll: -0.498, r_elbow: 1.8237, l_hip_yaw: -0.1182,
    l_hip_roll: 0.1304, l_hip_pitch: 0.5614, l_knee: 0.6685, l_ankle_pitch: 0.2224, l_ankle_roll: -0.0802, r_hip_yaw: -0.1313, r_hip_roll: 0.0167, r_hip_pitch: 0.4026, r_knee: 0.6428, r_ankle_pitch: 0.3545,
    r_ankle_roll: 0.0343}
- beat: 0.5
  pose: {head_pan: -0.0687, head_tilt: -0.1272, l_shoulder_pitch: 0.3478, l_shoulder_roll: 0.1575, l_elbow: 0.765, r_shoulder_pitch: 0.757, r_shoulder_roll: -0.4968, r_elbow: 1.8278, l_hip_yaw: -0.1389,
    l_hip_roll: 0.1391, l_hip_pitch: 0.5549, l_knee: 0.6764, l_ankle_pitch: 0.2274, l_ankle_roll: -0.0838, r_hip_yaw: -0.1511, r_hip_roll: 0.024, r_hip_pitch: 0.3845, r_knee: 0.6423, r_ankle_pitch: 0.3627,
    r_ankle_roll: 0.0319}
- beat: 0.625
  pose: {head_pan: -0.0704, head_tilt: -0.1279, l_shoulder_pitch: 0.3359, l_shoulder_roll: 0.1584, l_elbow: 0.7548, r_shoulder_pitch: 0.7572, r_shoulder_roll: -0.4922, r_elbow: 1.8299, l_hip_yaw: -0.1569,
    l_hip_roll: 0.1462, l_hip_pitch: 0.5471, l_knee: 0.6848, l_ankle_pitch: 0.2337, l_ankle_roll: -0.0868, r_hip_yaw: -0.1681, r_hip_roll: 0.0298, r_hip_pitch: 0.366, r_knee: 0.6418, r_ankle_pitch: 0.3708,
    r_ankle_roll: 0.0301}
- beat: 0.75
  pose: {head_pan: -0.0716, head_tilt: -0.1274, l_shoulder_pitch: 0.3243, l_shoulder_roll: 0.1603, l_elbow: 0.7487, r_shoulder_pitch: 0.7557, r_shoulder_roll: -0.4826, r_elbow: 1.8294, l_hip_yaw: -0.1708,
    l_hip_roll: 0.1516, l_hip_pitch: 0.5395, l_knee: 0.6926, l_ankle_pitch: 0.2399, l_ankle_roll: -0.0893, r_hip_yaw: -0.181, r_hip_roll: 0.0342, r_hip_pitch: 0.3497, r_knee: 0.6414, r_ankle_pitch: 0.3776,
    r_ankle_roll: 0.0286}
- beat: 0.875
  pose: {head_pan: -0.0724, head_tilt: -0.126, l_shoulder_pitch: 0.3171, l_shoulder_roll: 0.1619, l_elbow: 0.7407, r_shoulder_pitch: 0.7533, r_shoulder_roll: -0.4699, r_elbow: 1.8288, l_hip_yaw: -0.18,
    l_hip_roll: 0.1546, l_hip_pitch: 0.533, l_knee: 0.6984, l_ankle_pitch: 0.245, l_ankle_roll: -0.0908, r_hip_yaw: -0.1894, r_hip_roll: 0.0364, r_hip_pitch: 0.3373, r_knee: 0.6414, r_ankle_pitch: 0.3828,
    r_ankle_roll: 0.0278}
- beat: 1
  pose: {head_pan: -0.0732, head_tilt: -0.1251, l_shoulder_pitch: 0.3157, l_shoulder_roll: 0.1643, l_elbow: 0.7313, r_shoulder_pitch: 0.7519, r_shoulder_roll: -0.4546, r_elbow: 1.8283, l_hip_yaw: -0.1849,
    l_hip_roll: 0.1565, l_hip_pitch: 0.529, l_knee: 0.702, l_ankle_pitch: 0.2482, l_ankle_roll: -0.0918, r_hip_yaw: -0.1938, r_hip_roll: 0.0379, r_hip_pitch: 0.3299, r_knee: 0.6414, r_ankle_pitch: 0.3858,
    r_ankle_roll: 0.0271}
- beat: 1.125
  pose: {head_pan: -0.0741, head_tilt: -0.1259, l_shoulder_pitch: 0.3226, l_shoulder_roll: 0.1714, l_elbow: 0.7214, r_shoulder_pitch: 0.7563, r_shoulder_roll: -0.4353, r_elbow: 1.8251, l_hip_yaw: -0.186,
    l_hip_roll: 0.1586, l_hip_pitch: 0.5283, l_knee: 0.7032, l_ankle_pitch: 0.249, l_ankle_roll: -0.093, r_hip_yaw: -0.1948, r_hip_roll: 0.0398, r_hip_pitch: 0.3281, r_knee: 0.6411, r_ankle_pitch: 0.3862,
    r_ankle_roll: 0.0261}
- beat: 1.25
  pose: {head_pan: -0.0742, head_tilt: -0.1284, l_shoulder_pitch: 0.3401, l_shoulder_roll: 0.1859, l_elbow: 0.7115, r_shoulder_pitch: 0.7757, r_shoulder_roll: -0.4144, r_elbow: 1.8218, l_hip_yaw: -0.185,
    l_hip_roll: 0.1591, l_hip_pitch: 0.5303, l_knee: 0.7009, l_ankle_pitch: 0.2465, l_ankle_roll: -0.0938, r_hip_yaw: -0.194, r_hip_roll: 0.0404, r_hip_pitch: 0.3318, r_knee: 0.6417, r_ankle_pitch: 0.385,
    r_ankle_roll: 0.0252}
- beat: 1.375
  pose: {head_pan: -0.0725, head_tilt: -0.1321, l_shoulder_pitch: 0.3713, l_shoulder_roll: 0.2079, l_elbow: 0.7052, r_shoulder_pitch: 0.817, r_shoulder_roll: -0.3948, r_elbow: 1.8232, l_hip_yaw: -0.1831,
    l_hip_roll: 0.1552, l_hip_pitch: 0.5339, l_knee: 0.6935, l_ankle_pitch: 0.2401, l_ankle_roll: -0.0932, r_hip_yaw: -0.1926, r_hip_roll: 0.0368, r_hip_pitch: 0.3413, r_knee: 0.6449, r_ankle_pitch: 0.3832,
    r_ankle_roll: 0.0255}
- beat: 1.5
  pose: {head_pan: -0.0688, head_tilt: -0.1366, l_shoulder_pitch: 0.4148, l_shoulder_roll: 0.2375, l_elbow: 0.7087, r_shoulder_pitch: 0.8759, r_shoulder_roll: -0.3741, r_elbow: 1.8272, l_hip_yaw: -0.1804,
    l_hip_roll: 0.1467, l_hip_pitch: 0.5379, l_knee: 0.6819, l_ankle_pitch: 0.2305, l_ankle_roll: -0.0913, r_hip_yaw: -0.1906, r_hip_roll: 0.0288, r_hip_pitch: 0.3551, r_knee: 0.6507, r_ankle_pitch: 0.3813,
    r_ankle_roll: 0.027}
- beat: 1.625
  pose: {head_pan: -0.0641, head_tilt: -0.1412, l_shoulder_pitch: 0.4664, l_shoulder_roll: 0.2769, l_elbow: 0.7267, r_shoulder_pitch: 0.9436, r_shoulder_roll: -0.3492, r_elbow: 1.8318, l_hip_yaw: -0.1762,
    l_hip_roll: 0.1366, l_hip_pitch: 0.5418, l_knee: 0.669, l_ankle_pitch: 0.2203, l_ankle_roll: -0.089, r_hip_yaw: -0.1872, r_hip_roll: 0.0193, r_hip_pitch: 0.3706, r_knee: 0.6577, r_ankle_pitch: 0.3794,
    r_ankle_roll: 0.0288}
- beat: 1.75
  pose: {head_pan: -0.0587, head_tilt: -0.1464, l_shoulder_pitch: 0.5283, l_shoulder_roll: 0.3283, l_elbow: 0.7564, r_shoulder_pitch: 1.0186, r_shoulder_roll: -0.3225, r_elbow: 1.8438, l_hip_yaw: -0.1701,
    l_hip_roll: 0.1271, l_hip_pitch: 0.5459, l_knee: 0.6565, l_ankle_pitch: 0.2105, l_ankle_roll: -0.087, r_hip_yaw: -0.1818, r_hip_roll: 0.0105, r_hip_pitch: 0.3867, r_knee: 0.6645, r_ankle_pitch: 0.3769,
    r_ankle_roll: 0.0302}
- beat: 1.875
  pose: {head_pan: -0.0524, head_tilt: -0.1534, l_shoulder_pitch: 0.6008, l_shoulder_roll: 0.3881, l_elbow: 0.792, r_shoulder_pitch: 1.1017, r_shoulder_roll: -0.2993, r_elbow: 1.8682, l_hip_yaw: -0.1617,
    l_hip_roll: 0.1184, l_hip_pitch: 0.5514, l_knee: 0.6444, l_ankle_pitch: 0.2009, l_ankle_roll: -0.0853, r_hip_yaw: -0.1742, r_hip_roll: 0.0027, r_hip_pitch: 0.4045, r_knee: 0.6706, r_ankle_pitch: 0.3732,
    r_ankle_roll: 0.0311}
- beat: 2
  pose: {head_pan: -0.0455, head_tilt: -0.164, l_shoulder_pitch: 0.6773, l_shoulder_roll: 0.4524, l_elbow: 0.8352, r_shoulder_pitch: 1.194, r_shoulder_roll: -0.2819, r_elbow: 1.9056, l_hip_yaw: -0.1493,
    l_hip_roll: 0.1101, l_hip_pitch: 0.5591, l_knee: 0.6322, l_ankle_pitch: 0.1911, l_ankle_roll: -0.0835, r_hip_yaw: -0.1628, r_hip_roll: -0.0046, r_hip_pitch: 0.4254, r_knee: 0.6755, r_ankle_pitch: 0.3674,
    r_ankle_roll: 0.0321}
- beat: 2.125
  pose: {head_pan: -0.0388, head_tilt: -0.1764, l_shoulder_pitch: 0.7485, l_shoulder_roll: 0.5165, l_elbow: 0.8848, r_shoulder_pitch: 1.2875, r_shoulder_roll: -0.2697, r_elbow: 1.9463, l_hip_yaw: -0.133,
    l_hip_roll: 0.102, l_hip_pitch: 0.569, l_knee: 0.6204, l_ankle_pitch: 0.1816, l_ankle_roll: -0.0814, r_hip_yaw: -0.1478, r_hip_roll: -0.0116, r_hip_pitch: 0.4488, r_knee: 0.6789, r_ankle_pitch: 0.3596,
    r_ankle_roll: 0.0332}
- beat: 2.25
  pose: {head_pan: -0.0339, head_tilt: -0.1875, l_shoulder_pitch: 0.8093, l_shoulder_roll: 0.5773, l_elbow: 0.9334, r_shoulder_pitch: 1.3641, r_shoulder_roll: -0.2632, r_elbow: 1.9743, l_hip_yaw: -0.1134,
    l_hip_roll: 0.0948, l_hip_pitch: 0.581, l_knee: 0.6097, l_ankle_pitch: 0.1726, l_ankle_roll: -0.0793, r_hip_yaw: -0.1296, r_hip_roll: -0.0177, r_hip_pitch: 0.4737, r_knee: 0.6799, r_ankle_pitch: 0.3494,
    r_ankle_roll: 0.0342}
- beat: 2.375
  pose: {head_pan: -0.0307, head_tilt: -0.1949, l_shoulder_pitch: 0.8626, l_shoulder_roll: 0.631, l_elbow: 0.9732, r_shoulder_pitch: 1.4195, r_shoulder_roll: -0.2606, r_elbow: 1.9885, l_hip_yaw: -0.0931,
    l_hip_roll: 0.0882, l_hip_pitch: 0.594, l_knee: 0.6002, l_ankle_pitch: 0.1642, l_ankle_roll: -0.0773, r_hip_yaw: -0.1108, r_hip_roll: -0.023, r_hip_pitch: 0.4985, r_knee: 0.6793, r_ankle_pitch: 0.3382,
    r_ankle_roll: 0.0354}
- beat: 2.5
  pose: {head_pan: -0.0288, head_tilt: -0.1976, l_shoulder_pitch: 0.9071, l_shoulder_roll: 0.6674, l_elbow: 0.998, r_shoulder_pitch: 1.4546, r_shoulder_roll: -0.2624, r_elbow: 1.9924, l_hip_yaw: -0.0748,
    l_hip_roll: 0.0804, l_hip_pitch: 0.6072, l_knee: 0.5908, l_ankle_pitch: 0.1556, l_ankle_roll: -0.0745, r_hip_yaw: -0.0939, r_hip_roll: -0.03, r_hip_pitch: 0.523, r_knee: 0.6788, r_ankle_pitch: 0.3273,
    r_ankle_roll: 0.0375}
- beat: 2.625
  pose: {head_pan: -0.0274, head_tilt: -0.1984, l_shoulder_pitch: 0.9401, l_shoulder_roll: 0.6872, l_elbow: 1.0129, r_shoulder_pitch: 1.4776, r_shoulder_roll: -0.2661, r_elbow: 1.9914, l_hip_yaw: -0.0591,
    l_hip_roll: 0.0697, l_hip_pitch: 0.6196, l_knee: 0.5806, l_ankle_pitch: 0.1465, l_ankle_roll: -0.0706, r_hip_yaw: -0.0796, r_hip_roll: -0.0399, r_hip_pitch: 0.5473, r_knee: 0.6798, r_ankle_pitch: 0.3176,
    r_ankle_roll: 0.0409}
- beat: 2.75
  pose: {head_pan: -0.0267, head_tilt: -0.1989, l_shoulder_pitch: 0.9579, l_shoulder_roll: 0.6938, l_elbow: 1.0202, r_shoulder_pitch: 1.4927, r_shoulder_roll: -0.2686, r_elbow: 1.9873, l_hip_yaw: -0.0458,
    l_hip_roll: 0.0566, l_hip_pitch: 0.6306, l_knee: 0.5701, l_ankle_pitch: 0.1374, l_ankle_roll: -0.0657, r_hip_yaw: -0.0676, r_hip_roll: -0.0524, r_hip_pitch: 0.5707, r_knee: 0.6823, r_ankle_pitch: 0.3095,
    r_ankle_roll: 0.0455}
- beat: 2.875
  pose: {head_pan: -0.0266, head_tilt: -0.1986, l_shoulder_pitch: 0.9683, l_shoulder_roll: 0.6946, l_elbow: 1.023, r_shoulder_pitch: 1.5049, r_shoulder_roll: -0.2679, r_elbow: 1.9831, l_hip_yaw: -0.0344,
    l_hip_roll: 0.0441, l_hip_pitch: 0.6409, l_knee: 0.5604, l_ankle_pitch: 0.1289, l_ankle_roll: -0.0611, r_hip_yaw: -0.0575, r_hip_roll: -0.0644, r_hip_pitch: 0.5923, r_knee: 0.6848, r_ankle_pitch: 0.3021,
    r_ankle_roll: 0.0499}
- beat: 3
  pose: {head_pan: -0.0271, head_tilt: -0.1974, l_shoulder_pitch: 0.975, l_shoulder_roll: 0.6897, l_elbow: 1.0242, r_shoulder_pitch: 1.5145, r_shoulder_roll: -0.2632, r_elbow: 1.9802, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0344, l_hip_pitch: 0.6502, l_knee: 0.5527, l_ankle_pitch: 0.1217, l_ankle_roll: -0.0575, r_hip_yaw: -0.0497, r_hip_roll: -0.0738, r_hip_pitch: 0.6103, r_knee: 0.6862, r_ankle_pitch: 0.2956,
    r_ankle_roll: 0.0534}
- beat: 3.125
  pose: {head_pan: -0.0276, head_tilt: -0.1957, l_shoulder_pitch: 0.9781, l_shoulder_roll: 0.6808, l_elbow: 1.0268, r_shoulder_pitch: 1.5216, r_shoulder_roll: -0.2543, r_elbow: 1.9772, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0277, l_hip_pitch: 0.6581, l_knee: 0.5473, l_ankle_pitch: 0.1163, l_ankle_roll: -0.055, r_hip_yaw: -0.0432, r_hip_roll: -0.0803, r_hip_pitch: 0.6243, r_knee: 0.6863, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0559}
- beat: 3.25
  pose: {head_pan: -0.0281, head_tilt: -0.1937, l_shoulder_pitch: 0.9791, l_shoulder_roll: 0.6727, l_elbow: 1.0295, r_shoulder_pitch: 1.5269, r_shoulder_roll: -0.2409, r_elbow: 1.9729, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0251, l_hip_pitch: 0.6652, l_knee: 0.5444, l_ankle_pitch: 0.1127, l_ankle_roll: -0.054, r_hip_yaw: -0.037, r_hip_roll: -0.0827, r_hip_pitch: 0.6345, r_knee: 0.6842, r_ankle_pitch: 0.2839,
    r_ankle_roll: 0.0568}
- beat: 3.375
  pose: {head_pan: -0.0289, head_tilt: -0.1922, l_shoulder_pitch: 0.9827, l_shoulder_roll: 0.6679, l_elbow: 1.0283, r_shoulder_pitch: 1.5319, r_shoulder_roll: -0.2268, r_elbow: 1.9685, l_hip_yaw: -0.005,
    l_hip_roll: 0.0265, l_hip_pitch: 0.6718, l_knee: 0.5438, l_ankle_pitch: 0.1106, l_ankle_roll: -0.0545, r_hip_yaw: -0.0312, r_hip_roll: -0.0811, r_hip_pitch: 0.6413, r_knee: 0.68, r_ankle_pitch: 0.278,
    r_ankle_roll: 0.0562}
- beat: 3.5
  pose: {head_pan: -0.0296, head_tilt: -0.1916, l_shoulder_pitch: 0.9891, l_shoulder_roll: 0.6653, l_elbow: 1.0229, r_shoulder_pitch: 1.5395, r_shoulder_roll: -0.2162, r_elbow: 1.966, l_hip_yaw: -0.0004,
    l_hip_roll: 0.0298, l_hip_pitch: 0.677, l_knee: 0.5445, l_ankle_pitch: 0.1096, l_ankle_roll: -0.0557, r_hip_yaw: -0.0269, r_hip_roll: -0.0776, r_hip_pitch: 0.645, r_knee: 0.6755, r_ankle_pitch: 0.2732,
    r_ankle_roll: 0.0549}
- beat: 3.625
  pose: {head_pan: -0.0298, head_tilt: -0.1915, l_shoulder_pitch: 0.9939, l_shoulder_roll: 0.6642, l_elbow: 1.0187, r_shoulder_pitch: 1.5503, r_shoulder_roll: -0.2096, r_elbow: 1.966, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0326, l_hip_pitch: 0.6807, l_knee: 0.545, l_ankle_pitch: 0.1089, l_ankle_roll: -0.0567, r_hip_yaw: -0.0244, r_hip_roll: -0.0747, r_hip_pitch: 0.6474, r_knee: 0.6722, r_ankle_pitch: 0.2699,
    r_ankle_roll: 0.0539}
- beat: 3.75
  pose: {head_pan: -0.0301, head_tilt: -0.1914, l_shoulder_pitch: 0.9938, l_shoulder_roll: 0.6627, l_elbow: 1.0195, r_shoulder_pitch: 1.5608, r_shoulder_roll: -0.2059, r_elbow: 1.9677, l_hip_yaw: 0.0037,
    l_hip_roll: 0.033, l_hip_pitch: 0.6832, l_knee: 0.5444, l_ankle_pitch: 0.1078, l_ankle_roll: -0.0569, r_hip_yaw: -0.0233, r_hip_roll: -0.0742, r_hip_pitch: 0.65, r_knee: 0.671, r_ankle_pitch: 0.2681,
    r_ankle_roll: 0.0537}
- beat: 3.875
  pose: {head_pan: -0.0316, head_tilt: -0.1908, l_shoulder_pitch: 0.9897, l_shoulder_roll: 0.6602, l_elbow: 1.0247, r_shoulder_pitch: 1.5689, r_shoulder_roll: -0.2055, r_elbow: 1.9701, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0309, l_hip_pitch: 0.6846, l_knee: 0.5427, l_ankle_pitch: 0.1063, l_ankle_roll: -0.0561, r_hip_yaw: -0.0233, r_hip_roll: -0.0763, r_hip_pitch: 0.653, r_knee: 0.6718, r_ankle_pitch: 0.2676,
    r_ankle_roll: 0.0545}
- beat: 4
  pose: {head_pan: -0.0352, head_tilt: -0.1895, l_shoulder_pitch: 0.9842, l_shoulder_roll: 0.6585, l_elbow: 1.032, r_shoulder_pitch: 1.5762, r_shoulder_roll: -0.2082, r_elbow: 1.9726, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0277, l_hip_pitch: 0.6852, l_knee: 0.5408, l_ankle_pitch: 0.1051, l_ankle_roll: -0.0549, r_hip_yaw: -0.0234, r_hip_roll: -0.0795, r_hip_pitch: 0.6558, r_knee: 0.6733, r_ankle_pitch: 0.2677,
    r_ankle_roll: 0.0558}
- beat: 4.125
  pose: {head_pan: -0.0405, head_tilt: -0.1878, l_shoulder_pitch: 0.978, l_shoulder_roll: 0.6584, l_elbow: 1.0413, r_shoulder_pitch: 1.5845, r_shoulder_roll: -0.2133, r_elbow: 1.974, l_hip_yaw: 0.0046,
    l_hip_roll: 0.025, l_hip_pitch: 0.685, l_knee: 0.5398, l_ankle_pitch: 0.1047, l_ankle_roll: -0.0538, r_hip_yaw: -0.0229, r_hip_roll: -0.0822, r_hip_pitch: 0.6572, r_knee: 0.6744, r_ankle_pitch: 0.2679,
    r_ankle_roll: 0.0569}
- beat: 4.25
  pose: {head_pan: -0.0459, head_tilt: -0.1868, l_shoulder_pitch: 0.9701, l_shoulder_roll: 0.6581, l_elbow: 1.0514, r_shoulder_pitch: 1.5928, r_shoulder_roll: -0.2188, r_elbow: 1.9734, l_hip_yaw: 0.0056,
    l_hip_roll: 0.0237, l_hip_pitch: 0.6837, l_knee: 0.5403, l_ankle_pitch: 0.1057, l_ankle_roll: -0.0532, r_hip_yaw: -0.0217, r_hip_roll: -0.0836, r_hip_pitch: 0.6563, r_knee: 0.6746, r_ankle_pitch: 0.2682,
    r_ankle_roll: 0.0575}
- beat: 4.375
  pose: {head_pan: -0.0497, head_tilt: -0.1869, l_shoulder_pitch: 0.9597, l_shoulder_roll: 0.658, l_elbow: 1.0594, r_shoulder_pitch: 1.5984, r_shoulder_roll: -0.2224, r_elbow: 1.9707, l_hip_yaw: 0.0075,
    l_hip_roll: 0.0237, l_hip_pitch: 0.6798, l_knee: 0.5429, l_ankle_pitch: 0.109, l_ankle_roll: -0.053, r_hip_yaw: -0.0195, r_hip_roll: -0.0837, r_hip_pitch: 0.6514, r_knee: 0.6741, r_ankle_pitch: 0.2694,
    r_ankle_roll: 0.0576}
- beat: 4.5
  pose: {head_pan: -0.052, head_tilt: -0.1876, l_shoulder_pitch: 0.949, l_shoulder_roll: 0.6602, l_elbow: 1.0621, r_shoulder_pitch: 1.6013, r_shoulder_roll: -0.2235, r_elbow: 1.9683, l_hip_yaw: 0.0109,
    l_hip_roll: 0.0235, l_hip_pitch: 0.6732, l_knee: 0.547, l_ankle_pitch: 0.1144, l_ankle_roll: -0.0529, r_hip_yaw: -0.0155, r_hip_roll: -0.0839, r_hip_pitch: 0.6435, r_knee: 0.6736, r_ankle_pitch: 0.2714,
    r_ankle_roll: 0.0577}
- beat: 4.625
  pose: {head_pan: -0.0536, head_tilt: -0.188, l_shoulder_pitch: 0.9401, l_shoulder_roll: 0.6639, l_elbow: 1.0578, r_shoulder_pitch: 1.6023, r_shoulder_roll: -0.2231, r_elbow: 1.9684, l_hip_yaw: 0.0163,
    l_hip_roll: 0.0211, l_hip_pitch: 0.6641, l_knee: 0.5515, l_ankle_pitch: 0.1211, l_ankle_roll: -0.052, r_hip_yaw: -0.0094, r_hip_roll: -0.0866, r_hip_pitch: 0.6344, r_knee: 0.674, r_ankle_pitch: 0.2741,
    r_ankle_roll: 0.0587}
- beat: 4.75
  pose: {head_pan: -0.0554, head_tilt: -0.1882, l_shoulder_pitch: 0.9312, l_shoulder_roll: 0.6658, l_elbow: 1.0523, r_shoulder_pitch: 1.6036, r_shoulder_roll: -0.2236, r_elbow: 1.9712, l_hip_yaw: 0.0223,
    l_hip_roll: 0.0151, l_hip_pitch: 0.6545, l_knee: 0.5543, l_ankle_pitch: 0.127, l_ankle_roll: -0.0498, r_hip_yaw: -0.0027, r_hip_roll: -0.0928, r_hip_pitch: 0.6273, r_knee: 0.6763, r_ankle_pitch: 0.2772,
    r_ankle_roll: 0.061}
- beat: 4.875
  pose: {head_pan: -0.0575, head_tilt: -0.1883, l_shoulder_pitch: 0.9158, l_shoulder_roll: 0.6613, l_elbow: 1.0536, r_shoulder_pitch: 1.6057, r_shoulder_roll: -0.2267, r_elbow: 1.975, l_hip_yaw: 0.0271,
    l_hip_roll: 0.0036, l_hip_pitch: 0.6458, l_knee: 0.5534, l_ankle_pitch: 0.1303, l_ankle_roll: -0.0456, r_hip_yaw: 0.0025, r_hip_roll: -0.1046, r_hip_pitch: 0.6248, r_knee: 0.6821, r_ankle_pitch: 0.2812,
    r_ankle_roll: 0.0654}
- beat: 5
  pose: {head_pan: -0.0596, head_tilt: -0.1885, l_shoulder_pitch: 0.89, l_shoulder_roll: 0.6493, l_elbow: 1.0633, r_shoulder_pitch: 1.6067, r_shoulder_roll: -0.2313, r_elbow: 1.9766, l_hip_yaw: 0.0294,
    l_hip_roll: -0.0114, l_hip_pitch: 0.6373, l_knee: 0.55, l_ankle_pitch: 0.1316, l_ankle_roll: -0.04, r_hip_yaw: 0.0051, r_hip_roll: -0.12, r_hip_pitch: 0.6248, r_knee: 0.6907, r_ankle_pitch: 0.2865,
    r_ankle_roll: 0.0713}
- beat: 5.125
  pose: {head_pan: -0.0614, head_tilt: -0.1884, l_shoulder_pitch: 0.859, l_shoulder_roll: 0.6306, l_elbow: 1.076, r_shoulder_pitch: 1.605, r_shoulder_roll: -0.2366, r_elbow: 1.9757, l_hip_yaw: 0.0278, l_hip_roll: -0.0261,
    l_hip_pitch: 0.6294, l_knee: 0.5456, l_ankle_pitch: 0.1318, l_ankle_roll: -0.0345, r_hip_yaw: 0.0037, r_hip_roll: -0.1352, r_hip_pitch: 0.6252, r_knee: 0.7007, r_ankle_pitch: 0.293, r_ankle_roll: 0.0771}
- beat: 5.25
  pose: {head_pan: -0.0627, head_tilt: -0.1875, l_shoulder_pitch: 0.8369, l_shoulder_roll: 0.6138, l_elbow: 1.0816, r_shoulder_pitch: 1.6028, r_shoulder_roll: -0.2402, r_elbow: 1.9749, l_hip_yaw: 0.024,
    l_hip_roll: -0.0366, l_hip_pitch: 0.6239, l_knee: 0.542, l_ankle_pitch: 0.1312, l_ankle_roll: -0.0306, r_hip_yaw: 0.0001, r_hip_roll: -0.146, r_hip_pitch: 0.6254, r_knee: 0.709, r_ankle_pitch: 0.2988,
    r_ankle_roll: 0.0813}
- beat: 5.375
  pose: {head_pan: -0.0631, head_tilt: -0.1867, l_shoulder_pitch: 0.831, l_shoulder_roll: 0.6069, l_elbow: 1.0766, r_shoulder_pitch: 1.6012, r_shoulder_roll: -0.2391, r_elbow: 1.9739, l_hip_yaw: 0.0209,
    l_hip_roll: -0.0405, l_hip_pitch: 0.6217, l_knee: 0.5403, l_ankle_pitch: 0.1305, l_ankle_roll: -0.0292, r_hip_yaw: -0.0029, r_hip_roll: -0.1501, r_hip_pitch: 0.6255, r_knee: 0.713, r_ankle_pitch: 0.3017,
    r_ankle_roll: 0.0828}
- beat: 5.5
  pose: {head_pan: -0.0628, head_tilt: -0.1869, l_shoulder_pitch: 0.8353, l_shoulder_roll: 0.6082, l_elbow: 1.067, r_shoulder_pitch: 1.5994, r_shoulder_roll: -0.2353, r_elbow: 1.9729, l_hip_yaw: 0.02, l_hip_roll: -0.0393,
    l_hip_pitch: 0.6217, l_knee: 0.5407, l_ankle_pitch: 0.1306, l_ankle_roll: -0.0298, r_hip_yaw: -0.0037, r_hip_roll: -0.1489, r_hip_pitch: 0.6248, r_knee: 0.713, r_ankle_pitch: 0.302, r_ankle_roll: 0.0823}
- beat: 5.625
  pose: {head_pan: -0.062, head_tilt: -0.188, l_shoulder_pitch: 0.8445, l_shoulder_roll: 0.614, l_elbow: 1.0575, r_shoulder_pitch: 1.5982, r_shoulder_roll: -0.232, r_elbow: 1.9727, l_hip_yaw: 0.0208, l_hip_roll: -0.0354,
    l_hip_pitch: 0.6222, l_knee: 0.5425, l_ankle_pitch: 0.1315, l_ankle_roll: -0.0313, r_hip_yaw: -0.0029, r_hip_roll: -0.1448, r_hip_pitch: 0.623, r_knee: 0.7105, r_ankle_pitch: 0.3009, r_ankle_roll: 0.0807}
- beat: 5.75
  pose: {head_pan: -0.0613, head_tilt: -0.189, l_shoulder_pitch: 0.8592, l_shoulder_roll: 0.6219, l_elbow: 1.045, r_shoulder_pitch: 1.5984, r_shoulder_roll: -0.2293, r_elbow: 1.9717, l_hip_yaw: 0.0221,
    l_hip_roll: -0.0308, l_hip_pitch: 0.6227, l_knee: 0.5447, l_ankle_pitch: 0.1328, l_ankle_roll: -0.033, r_hip_yaw: -0.0014, r_hip_roll: -0.1401, r_hip_pitch: 0.6208, r_knee: 0.7075, r_ankle_pitch: 0.2995,
    r_ankle_roll: 0.0788}
- beat: 5.875
  pose: {head_pan: -0.0601, head_tilt: -0.1898, l_shoulder_pitch: 0.8785, l_shoulder_roll: 0.6296, l_elbow: 1.0286, r_shoulder_pitch: 1.5992, r_shoulder_roll: -0.2255, r_elbow: 1.9689, l_hip_yaw: 0.0233,
    l_hip_roll: -0.0277, l_hip_pitch: 0.6223, l_knee: 0.5465, l_ankle_pitch: 0.134, l_ankle_roll: -0.0343, r_hip_yaw: -0.0001, r_hip_roll: -0.137, r_hip_pitch: 0.6186, r_knee: 0.7057, r_ankle_pitch: 0.2987,
    r_ankle_roll: 0.0774}
- beat: 6
  pose: {head_pan: -0.0578, head_tilt: -0.1908, l_shoulder_pitch: 0.8825, l_shoulder_roll: 0.6302, l_elbow: 1.0334, r_shoulder_pitch: 1.5983, r_shoulder_roll: -0.2278, r_elbow: 1.9753, l_hip_yaw: 0.0242,
    l_hip_roll: -0.0283, l_hip_pitch: 0.6198, l_knee: 0.5474, l_ankle_pitch: 0.1355, l_ankle_roll: -0.034, r_hip_yaw: 0.001, r_hip_roll: -0.1376, r_hip_pitch: 0.6161, r_knee: 0.706, r_ankle_pitch: 0.2997,
    r_ankle_roll: 0.0777}
- beat: 6.125
  pose: {head_pan: -0.0546, head_tilt: -0.192, l_shoulder_pitch: 0.8414, l_shoulder_roll: 0.6122, l_elbow: 1.0927, r_shoulder_pitch: 1.5933, r_shoulder_roll: -0.2494, r_elbow: 2.0038, l_hip_yaw: 0.0236,
    l_hip_roll: -0.0344, l_hip_pitch: 0.6135, l_knee: 0.5474, l_ankle_pitch: 0.1383, l_ankle_roll: -0.0313, r_hip_yaw: 0.0007, r_hip_roll: -0.144, r_hip_pitch: 0.6119, r_knee: 0.7096, r_ankle_pitch: 0.3041,
    r_ankle_roll: 0.0806}
- beat: 6.25
  pose: {head_pan: -0.0513, head_tilt: -0.1933, l_shoulder_pitch: 0.7597, l_shoulder_roll: 0.5734, l_elbow: 1.2005, r_shoulder_pitch: 1.585, r_shoulder_roll: -0.2851, r_elbow: 2.037, l_hip_yaw: 0.0202,
    l_hip_roll: -0.0465, l_hip_pitch: 0.6016, l_knee: 0.5469, l_ankle_pitch: 0.1427, l_ankle_roll: -0.0259, r_hip_yaw: -0.002, r_hip_roll: -0.1566, r_hip_pitch: 0.6041, r_knee: 0.7176, r_ankle_pitch: 0.3133,
    r_ankle_roll: 0.0864}
- beat: 6.375
  pose: {head_pan: -0.0486, head_tilt: -0.1941, l_shoulder_pitch: 0.7012, l_shoulder_roll: 0.5374, l_elbow: 1.3112, r_shoulder_pitch: 1.5779, r_shoulder_roll: -0.3015, r_elbow: 2.035, l_hip_yaw: 0.0148,
    l_hip_roll: -0.0603, l_hip_pitch: 0.586, l_knee: 0.5466, l_ankle_pitch: 0.1479, l_ankle_roll: -0.0202, r_hip_yaw: -0.0064, r_hip_roll: -0.1711, r_hip_pitch: 0.5931, r_knee: 0.7286, r_ankle_pitch: 0.3253,
    r_ankle_roll: 0.0926}
- beat: 6.5
  pose: {head_pan: -0.0464, head_tilt: -0.1928, l_shoulder_pitch: 0.7224, l_shoulder_roll: 0.5288, l_elbow: 1.3703, r_shoulder_pitch: 1.574, r_shoulder_roll: -0.2732, r_elbow: 1.9823, l_hip_yaw: 0.0096,
    l_hip_roll: -0.0711, l_hip_pitch: 0.5719, l_knee: 0.5464, l_ankle_pitch: 0.1515, l_ankle_roll: -0.0164, r_hip_yaw: -0.0106, r_hip_roll: -0.1825, r_hip_pitch: 0.5833, r_knee: 0.7396, r_ankle_pitch: 0.3359,
    r_ankle_roll: 0.0969}
- beat: 6.625
  pose: {head_pan: -0.0448, head_tilt: -0.1891, l_shoulder_pitch: 0.7917, l_shoulder_roll: 0.5473, l_elbow: 1.3475, r_shoulder_pitch: 1.5732, r_shoulder_roll: -0.223, r_elbow: 1.9155, l_hip_yaw: 0.0078,
    l_hip_roll: -0.0765, l_hip_pitch: 0.5648, l_knee: 0.5456, l_ankle_pitch: 0.1522, l_ankle_roll: -0.0153, r_hip_yaw: -0.0119, r_hip_roll: -0.1884, r_hip_pitch: 0.5798, r_knee: 0.7467, r_ankle_pitch: 0.3408,
    r_ankle_roll: 0.0982}
- beat: 6.75
  pose: {head_pan: -0.0436, head_tilt: -0.1847, l_shoulder_pitch: 0.8454, l_shoulder_roll: 0.581, l_elbow: 1.2655, r_shoulder_pitch: 1.5774, r_shoulder_roll: -0.195, r_elbow: 1.8825, l_hip_yaw: 0.0134,
    l_hip_roll: -0.0759, l_hip_pitch: 0.5677, l_knee: 0.5448, l_ankle_pitch: 0.1506, l_ankle_roll: -0.0165, r_hip_yaw: -0.0065, r_hip_roll: -0.1878, r_hip_pitch: 0.5848, r_knee: 0.7459, r_ankle_pitch: 0.3372,
    r_ankle_roll: 0.0971}
- beat: 6.875
  pose: {head_pan: -0.0428, head_tilt: -0.1812, l_shoulder_pitch: 0.8403, l_shoulder_roll: 0.5973, l_elbow: 1.2169, r_shoulder_pitch: 1.5862, r_shoulder_roll: -0.2203, r_elbow: 1.9062, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0733, l_hip_pitch: 0.5767, l_knee: 0.5442, l_ankle_pitch: 0.1486, l_ankle_roll: -0.0174, r_hip_yaw: 0.0025, r_hip_roll: -0.1849, r_hip_pitch: 0.5944, r_knee: 0.7393, r_ankle_pitch: 0.3287,
    r_ankle_roll: 0.096}
- beat: 7
  pose: {head_pan: -0.044, head_tilt: -0.1765, l_shoulder_pitch: 0.7641, l_shoulder_roll: 0.5692, l_elbow: 1.2655, r_shoulder_pitch: 1.5963, r_shoulder_roll: -0.3015, r_elbow: 1.9748, l_hip_yaw: 0.0294,
    l_hip_roll: -0.0728, l_hip_pitch: 0.5885, l_knee: 0.5423, l_ankle_pitch: 0.1455, l_ankle_roll: -0.0161, r_hip_yaw: 0.0075, r_hip_roll: -0.184, r_hip_pitch: 0.6059, r_knee: 0.7315, r_ankle_pitch: 0.3202,
    r_ankle_roll: 0.0972}
- beat: 7.125
  pose: {head_pan: -0.0476, head_tilt: -0.1701, l_shoulder_pitch: 0.6806, l_shoulder_roll: 0.5263, l_elbow: 1.3567, r_shoulder_pitch: 1.6047, r_shoulder_roll: -0.3731, r_elbow: 2.0237, l_hip_yaw: 0.0294,
    l_hip_roll: -0.0745, l_hip_pitch: 0.5987, l_knee: 0.5389, l_ankle_pitch: 0.1415, l_ankle_roll: -0.014, r_hip_yaw: 0.0064, r_hip_roll: -0.1855, r_hip_pitch: 0.6161, r_knee: 0.7272, r_ankle_pitch: 0.3152,
    r_ankle_roll: 0.0993}
- beat: 7.25
  pose: {head_pan: -0.052, head_tilt: -0.1633, l_shoulder_pitch: 0.6623, l_shoulder_roll: 0.507, l_elbow: 1.4084, r_shoulder_pitch: 1.615, r_shoulder_roll: -0.3751, r_elbow: 2.0161, l_hip_yaw: 0.0238, l_hip_roll: -0.0774,
    l_hip_pitch: 0.605, l_knee: 0.5343, l_ankle_pitch: 0.136, l_ankle_roll: -0.0126, r_hip_yaw: 0.0002, r_hip_roll: -0.1883, r_hip_pitch: 0.6244, r_knee: 0.7289, r_ankle_pitch: 0.3144, r_ankle_roll: 0.1008}
- beat: 7.375
  pose: {head_pan: -0.0554, head_tilt: -0.1563, l_shoulder_pitch: 0.7136, l_shoulder_roll: 0.5158, l_elbow: 1.3783, r_shoulder_pitch: 1.6255, r_shoulder_roll: -0.3265, r_elbow: 1.9798, l_hip_yaw: 0.0153,
    l_hip_roll: -0.0793, l_hip_pitch: 0.6087, l_knee: 0.5294, l_ankle_pitch: 0.1298, l_ankle_roll: -0.0127, r_hip_yaw: -0.0087, r_hip_roll: -0.1903, r_hip_pitch: 0.6309, r_knee: 0.7345, r_ankle_pitch: 0.316,
    r_ankle_roll: 0.1009}
- beat: 7.5
  pose: {head_pan: -0.0581, head_tilt: -0.1508, l_shoulder_pitch: 0.7926, l_shoulder_roll: 0.5423, l_elbow: 1.2776, r_shoulder_pitch: 1.6277, r_shoulder_roll: -0.2667, r_elbow: 1.9432, l_hip_yaw: 0.0075,
    l_hip_roll: -0.0775, l_hip_pitch: 0.6093, l_knee: 0.527, l_ankle_pitch: 0.1259, l_ankle_roll: -0.0147, r_hip_yaw: -0.0163, r_hip_roll: -0.1885, r_hip_pitch: 0.6323, r_knee: 0.7394, r_ankle_pitch: 0.3185,
    r_ankle_roll: 0.0989}
- beat: 7.625
  pose: {head_pan: -0.0604, head_tilt: -0.1484, l_shoulder_pitch: 0.8563, l_shoulder_roll: 0.5764, l_elbow: 1.1555, r_shoulder_pitch: 1.6215, r_shoulder_roll: -0.2173, r_elbow: 1.9154, l_hip_yaw: 0.005,
    l_hip_roll: -0.072, l_hip_pitch: 0.6057, l_knee: 0.5291, l_ankle_pitch: 0.1271, l_ankle_roll: -0.018, r_hip_yaw: -0.0183, r_hip_roll: -0.183, r_hip_pitch: 0.6267, r_knee: 0.7408, r_ankle_pitch: 0.3208,
    r_ankle_roll: 0.0954}
- beat: 7.75
  pose: {head_pan: -0.0613, head_tilt: -0.151, l_shoulder_pitch: 0.8867, l_shoulder_roll: 0.616, l_elbow: 1.0438, r_shoulder_pitch: 1.6115, r_shoulder_roll: -0.1888, r_elbow: 1.9005, l_hip_yaw: 0.0111,
    l_hip_roll: -0.0637, l_hip_pitch: 0.5966, l_knee: 0.5367, l_ankle_pitch: 0.1352, l_ankle_roll: -0.0221, r_hip_yaw: -0.0111, r_hip_roll: -0.1746, r_hip_pitch: 0.6129, r_knee: 0.7374, r_ankle_pitch: 0.3222,
    r_ankle_roll: 0.091}
- beat: 7.875
  pose: {head_pan: -0.0601, head_tilt: -0.1589, l_shoulder_pitch: 0.8707, l_shoulder_roll: 0.6507, l_elbow: 0.9839, r_shoulder_pitch: 1.6018, r_shoulder_roll: -0.2002, r_elbow: 1.9149, l_hip_yaw: 0.0253,
    l_hip_roll: -0.0553, l_hip_pitch: 0.583, l_knee: 0.5485, l_ankle_pitch: 0.1492, l_ankle_roll: -0.0254, r_hip_yaw: 0.0044, r_hip_roll: -0.1661, r_hip_pitch: 0.5932, r_knee: 0.7303, r_ankle_pitch: 0.3231,
    r_ankle_roll: 0.0874}
- beat: 8
  pose: {head_pan: -0.0573, head_tilt: -0.1685, l_shoulder_pitch: 0.7979, l_shoulder_roll: 0.6579, l_elbow: 1.0164, r_shoulder_pitch: 1.5989, r_shoulder_roll: -0.2672, r_elbow: 1.9704, l_hip_yaw: 0.0417,
    l_hip_roll: -0.053, l_hip_pitch: 0.5679, l_knee: 0.5593, l_ankle_pitch: 0.1643, l_ankle_roll: -0.0254, r_hip_yaw: 0.022, r_hip_roll: -0.1641, r_hip_pitch: 0.5745, r_knee: 0.7243, r_ankle_pitch: 0.3247,
    r_ankle_roll: 0.0874}
- beat: 8.125
  pose: {head_pan: -0.0537, head_tilt: -0.1741, l_shoulder_pitch: 0.698, l_shoulder_roll: 0.6351, l_elbow: 1.1152, r_shoulder_pitch: 1.6081, r_shoulder_roll: -0.3615, r_elbow: 2.0344, l_hip_yaw: 0.0541,
    l_hip_roll: -0.0614, l_hip_pitch: 0.5563, l_knee: 0.5634, l_ankle_pitch: 0.174, l_ankle_roll: -0.0208, r_hip_yaw: 0.035, r_hip_roll: -0.173, r_hip_pitch: 0.5653, r_knee: 0.7238, r_ankle_pitch: 0.3276,
    r_ankle_roll: 0.0924}
- beat: 8.25
  pose: {head_pan: -0.0508, head_tilt: -0.1738, l_shoulder_pitch: 0.6349, l_shoulder_roll: 0.6157, l_elbow: 1.2111, r_shoulder_pitch: 1.623, r_shoulder_roll: -0.4202, r_elbow: 2.0566, l_hip_yaw: 0.061,
    l_hip_roll: -0.0764, l_hip_pitch: 0.5527, l_knee: 0.5598, l_ankle_pitch: 0.175, l_ankle_roll: -0.0145, r_hip_yaw: 0.0417, r_hip_roll: -0.1886, r_hip_pitch: 0.5695, r_knee: 0.7283, r_ankle_pitch: 0.3293,
    r_ankle_roll: 0.0994}
- beat: 8.375
  pose: {head_pan: -0.0496, head_tilt: -0.1703, l_shoulder_pitch: 0.6594, l_shoulder_roll: 0.6291, l_elbow: 1.2401, r_shoulder_pitch: 1.6267, r_shoulder_roll: -0.3992, r_elbow: 2.025, l_hip_yaw: 0.0609,
    l_hip_roll: -0.0883, l_hip_pitch: 0.5593, l_knee: 0.5512, l_ankle_pitch: 0.167, l_ankle_roll: -0.0106, r_hip_yaw: 0.0406, r_hip_roll: -0.2009, r_hip_pitch: 0.5849, r_knee: 0.7343, r_ankle_pitch: 0.3274,
    r_ankle_roll: 0.1038}
- beat: 8.5
  pose: {head_pan: -0.0492, head_tilt: -0.168, l_shoulder_pitch: 0.7497, l_shoulder_roll: 0.6662, l_elbow: 1.1849, r_shoulder_pitch: 1.6152, r_shoulder_roll: -0.3219, r_elbow: 1.9658, l_hip_yaw: 0.0556,
    l_hip_roll: -0.0912, l_hip_pitch: 0.5733, l_knee: 0.5424, l_ankle_pitch: 0.1547, l_ankle_roll: -0.011, r_hip_yaw: 0.0341, r_hip_roll: -0.2036, r_hip_pitch: 0.6041, r_knee: 0.7376, r_ankle_pitch: 0.3222,
    r_ankle_roll: 0.1034}
- beat: 8.625
  pose: {head_pan: -0.0474, head_tilt: -0.1687, l_shoulder_pitch: 0.8505, l_shoulder_roll: 0.7052, l_elbow: 1.0782, r_shoulder_pitch: 1.6038, r_shoulder_roll: -0.2287, r_elbow: 1.9001, l_hip_yaw: 0.0518,
    l_hip_roll: -0.0856, l_hip_pitch: 0.591, l_knee: 0.5361, l_ankle_pitch: 0.1426, l_ankle_roll: -0.0148, r_hip_yaw: 0.029, r_hip_roll: -0.1975, r_hip_pitch: 0.6229, r_knee: 0.7355, r_ankle_pitch: 0.3133,
    r_ankle_roll: 0.0994}
- beat: 8.75
  pose: {head_pan: -0.0431, head_tilt: -0.1731, l_shoulder_pitch: 0.905, l_shoulder_roll: 0.733, l_elbow: 0.9857, r_shoulder_pitch: 1.6068, r_shoulder_roll: -0.1617, r_elbow: 1.8539, l_hip_yaw: 0.0548,
    l_hip_roll: -0.0769, l_hip_pitch: 0.608, l_knee: 0.5333, l_ankle_pitch: 0.1343, l_ankle_roll: -0.0192, r_hip_yaw: 0.0308, r_hip_roll: -0.1882, r_hip_pitch: 0.6384, r_knee: 0.728, r_ankle_pitch: 0.3019,
    r_ankle_roll: 0.0946}
- beat: 8.875
  pose: {head_pan: -0.0373, head_tilt: -0.181, l_shoulder_pitch: 0.8694, l_shoulder_roll: 0.7359, l_elbow: 0.9762, r_shoulder_pitch: 1.6247, r_shoulder_roll: -0.1664, r_elbow: 1.8677, l_hip_yaw: 0.0672,
    l_hip_roll: -0.0681, l_hip_pitch: 0.622, l_knee: 0.5355, l_ankle_pitch: 0.1328, l_ankle_roll: -0.0223, r_hip_yaw: 0.0421, r_hip_roll: -0.179, r_hip_pitch: 0.6479, r_knee: 0.714, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0914}
- beat: 9
  pose: {head_pan: -0.0342, head_tilt: -0.1871, l_shoulder_pitch: 0.7742, l_shoulder_roll: 0.7105, l_elbow: 1.0483, r_shoulder_pitch: 1.6463, r_shoulder_roll: -0.2339, r_elbow: 1.9331, l_hip_yaw: 0.0838,
    l_hip_roll: -0.0611, l_hip_pitch: 0.633, l_knee: 0.541, l_ankle_pitch: 0.1357, l_ankle_roll: -0.0234, r_hip_yaw: 0.0579, r_hip_roll: -0.1717, r_hip_pitch: 0.6527, r_knee: 0.697, r_ankle_pitch: 0.2751,
    r_ankle_roll: 0.0902}
- beat: 9.125
  pose: {head_pan: -0.0345, head_tilt: -0.1874, l_shoulder_pitch: 0.6554, l_shoulder_roll: 0.6758, l_elbow: 1.1662, r_shoulder_pitch: 1.6665, r_shoulder_roll: -0.3181, r_elbow: 1.9966, l_hip_yaw: 0.0997,
    l_hip_roll: -0.0588, l_hip_pitch: 0.6379, l_knee: 0.5468, l_ankle_pitch: 0.1414, l_ankle_roll: -0.0224, r_hip_yaw: 0.0732, r_hip_roll: -0.1695, r_hip_pitch: 0.653, r_knee: 0.6835, r_ankle_pitch: 0.2661,
    r_ankle_roll: 0.0914}
- beat: 9.25
  pose: {head_pan: -0.0349, head_tilt: -0.1846, l_shoulder_pitch: 0.5561, l_shoulder_roll: 0.6685, l_elbow: 1.2806, r_shoulder_pitch: 1.6817, r_shoulder_roll: -0.3535, r_elbow: 2.0116, l_hip_yaw: 0.1106,
    l_hip_roll: -0.0619, l_hip_pitch: 0.6372, l_knee: 0.5493, l_ankle_pitch: 0.1459, l_ankle_roll: -0.0205, r_hip_yaw: 0.0838, r_hip_roll: -0.1729, r_hip_pitch: 0.6524, r_knee: 0.6784, r_ankle_pitch: 0.2629,
    r_ankle_roll: 0.0937}
- beat: 9.375
  pose: {head_pan: -0.0351, head_tilt: -0.1795, l_shoulder_pitch: 0.5365, l_shoulder_roll: 0.7012, l_elbow: 1.3422, r_shoulder_pitch: 1.6843, r_shoulder_roll: -0.315, r_elbow: 1.9844, l_hip_yaw: 0.1115,
    l_hip_roll: -0.0712, l_hip_pitch: 0.6322, l_knee: 0.5457, l_ankle_pitch: 0.1455, l_ankle_roll: -0.0179, r_hip_yaw: 0.0847, r_hip_roll: -0.1826, r_hip_pitch: 0.6541, r_knee: 0.6851, r_ankle_pitch: 0.2665,
    r_ankle_roll: 0.0967}
- beat: 9.5
  pose: {head_pan: -0.036, head_tilt: -0.1744, l_shoulder_pitch: 0.5939, l_shoulder_roll: 0.7453, l_elbow: 1.3213, r_shoulder_pitch: 1.6759, r_shoulder_roll: -0.2555, r_elbow: 1.9582, l_hip_yaw: 0.1067,
    l_hip_roll: -0.0836, l_hip_pitch: 0.6242, l_knee: 0.5392, l_ankle_pitch: 0.1429, l_ankle_roll: -0.0148, r_hip_yaw: 0.0803, r_hip_roll: -0.1957, r_hip_pitch: 0.656, r_knee: 0.6988, r_ankle_pitch: 0.2744,
    r_ankle_roll: 0.1003}
- beat: 9.625
  pose: {head_pan: -0.0373, head_tilt: -0.1727, l_shoulder_pitch: 0.6722, l_shoulder_roll: 0.7755, l_elbow: 1.2241, r_shoulder_pitch: 1.6633, r_shoulder_roll: -0.2143, r_elbow: 1.9489, l_hip_yaw: 0.1016,
    l_hip_roll: -0.0969, l_hip_pitch: 0.611, l_knee: 0.5345, l_ankle_pitch: 0.1429, l_ankle_roll: -0.0114, r_hip_yaw: 0.0759, r_hip_roll: -0.2097, r_hip_pitch: 0.6527, r_knee: 0.7149, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.1042}
- beat: 9.75
  pose: {head_pan: -0.0388, head_tilt: -0.1742, l_shoulder_pitch: 0.7211, l_shoulder_roll: 0.7897, l_elbow: 1.1057, r_shoulder_pitch: 1.6544, r_shoulder_roll: -0.1975, r_elbow: 1.9491, l_hip_yaw: 0.0978,
    l_hip_roll: -0.1074, l_hip_pitch: 0.5949, l_knee: 0.5329, l_ankle_pitch: 0.1466, l_ankle_roll: -0.0087, r_hip_yaw: 0.0732, r_hip_roll: -0.221, r_hip_pitch: 0.6438, r_knee: 0.729, r_ankle_pitch: 0.2978,
    r_ankle_roll: 0.1075}
- beat: 9.875
  pose: {head_pan: -0.0401, head_tilt: -0.1765, l_shoulder_pitch: 0.7408, l_shoulder_roll: 0.7952, l_elbow: 1.0057, r_shoulder_pitch: 1.6512, r_shoulder_roll: -0.197, r_elbow: 1.9483, l_hip_yaw: 0.0939,
    l_hip_roll: -0.1123, l_hip_pitch: 0.5814, l_knee: 0.5337, l_ankle_pitch: 0.1511, l_ankle_roll: -0.0075, r_hip_yaw: 0.0704, r_hip_roll: -0.2264, r_hip_pitch: 0.6333, r_knee: 0.7384, r_ankle_pitch: 0.3078,
    r_ankle_roll: 0.1089}
- beat: 10
  pose: {head_pan: -0.0404, head_tilt: -0.1782, l_shoulder_pitch: 0.7499, l_shoulder_roll: 0.7983, l_elbow: 0.9507, r_shoulder_pitch: 1.6502, r_shoulder_roll: -0.197, r_elbow: 1.9411, l_hip_yaw: 0.0917,
    l_hip_roll: -0.1123, l_hip_pitch: 0.5738, l_knee: 0.5356, l_ankle_pitch: 0.1544, l_ankle_roll: -0.0078, r_hip_yaw: 0.0689, r_hip_roll: -0.2264, r_hip_pitch: 0.6255, r_knee: 0.7422, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.1086}
- beat: 10.125
  pose: {head_pan: -0.0399, head_tilt: -0.179, l_shoulder_pitch: 0.7594, l_shoulder_roll: 0.8038, l_elbow: 0.94, r_shoulder_pitch: 1.6504, r_shoulder_roll: -0.1905, r_elbow: 1.9323, l_hip_yaw: 0.0935, l_hip_roll: -0.1077,
    l_hip_pitch: 0.5744, l_knee: 0.5378, l_ankle_pitch: 0.1556, l_ankle_roll: -0.0095, r_hip_yaw: 0.0708, r_hip_roll: -0.2217, r_hip_pitch: 0.6236, r_knee: 0.7391, r_ankle_pitch: 0.3115, r_ankle_roll: 0.1067}
- beat: 10.25
  pose: {head_pan: -0.0396, head_tilt: -0.1783, l_shoulder_pitch: 0.7744, l_shoulder_roll: 0.8134, l_elbow: 0.9484, r_shoulder_pitch: 1.6551, r_shoulder_roll: -0.1804, r_elbow: 1.9299, l_hip_yaw: 0.0995,
    l_hip_roll: -0.1011, l_hip_pitch: 0.584, l_knee: 0.5389, l_ankle_pitch: 0.1536, l_ankle_roll: -0.0119, r_hip_yaw: 0.0761, r_hip_roll: -0.2147, r_hip_pitch: 0.6299, r_knee: 0.7303, r_ankle_pitch: 0.3027,
    r_ankle_roll: 0.1041}
- beat: 10.375
  pose: {head_pan: -0.0401, head_tilt: -0.1768, l_shoulder_pitch: 0.7928, l_shoulder_roll: 0.8229, l_elbow: 0.9612, r_shoulder_pitch: 1.6634, r_shoulder_roll: -0.1713, r_elbow: 1.9348, l_hip_yaw: 0.1088,
    l_hip_roll: -0.0957, l_hip_pitch: 0.6004, l_knee: 0.5383, l_ankle_pitch: 0.1486, l_ankle_roll: -0.0139, r_hip_yaw: 0.0841, r_hip_roll: -0.209, r_hip_pitch: 0.6439, r_knee: 0.7184, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.1021}
- beat: 10.5
  pose: {head_pan: -0.0416, head_tilt: -0.175, l_shoulder_pitch: 0.813, l_shoulder_roll: 0.826, l_elbow: 0.9749, r_shoulder_pitch: 1.6695, r_shoulder_roll: -0.1657, r_elbow: 1.9421, l_hip_yaw: 0.12, l_hip_roll: -0.0926,
    l_hip_pitch: 0.6198, l_knee: 0.5368, l_ankle_pitch: 0.1422, l_ankle_roll: -0.0149, r_hip_yaw: 0.0936, r_hip_roll: -0.2057, r_hip_pitch: 0.6617, r_knee: 0.7054, r_ankle_pitch: 0.2728, r_ankle_roll: 0.1011}
- beat: 10.625
  pose: {head_pan: -0.0435, head_tilt: -0.1722, l_shoulder_pitch: 0.8342, l_shoulder_roll: 0.819, l_elbow: 0.9894, r_shoulder_pitch: 1.6709, r_shoulder_roll: -0.1645, r_elbow: 1.9469, l_hip_yaw: 0.1307,
    l_hip_roll: -0.0912, l_hip_pitch: 0.6382, l_knee: 0.5353, l_ankle_pitch: 0.1361, l_ankle_roll: -0.0152, r_hip_yaw: 0.1026, r_hip_roll: -0.2042, r_hip_pitch: 0.6787, r_knee: 0.6931, r_ankle_pitch: 0.2574,
    r_ankle_roll: 0.1011}
- beat: 10.75
  pose: {head_pan: -0.0447, head_tilt: -0.1681, l_shoulder_pitch: 0.8528, l_shoulder_roll: 0.8019, l_elbow: 1.0058, r_shoulder_pitch: 1.6692, r_shoulder_roll: -0.1678, r_elbow: 1.9472, l_hip_yaw: 0.139,
    l_hip_roll: -0.0916, l_hip_pitch: 0.6509, l_knee: 0.5344, l_ankle_pitch: 0.132, l_ankle_roll: -0.0147, r_hip_yaw: 0.1098, r_hip_roll: -0.2046, r_hip_pitch: 0.6907, r_knee: 0.6841, r_ankle_pitch: 0.2463,
    r_ankle_roll: 0.1019}
- beat: 10.875
  pose: {head_pan: -0.0453, head_tilt: -0.1638, l_shoulder_pitch: 0.865, l_shoulder_roll: 0.7809, l_elbow: 1.0228, r_shoulder_pitch: 1.6675, r_shoulder_roll: -0.173, r_elbow: 1.9447, l_hip_yaw: 0.1452,
    l_hip_roll: -0.0941, l_hip_pitch: 0.6556, l_knee: 0.5343, l_ankle_pitch: 0.131, l_ankle_roll: -0.0134, r_hip_yaw: 0.1155, r_hip_roll: -0.2073, r_hip_pitch: 0.6958, r_knee: 0.6799, r_ankle_pitch: 0.2408,
    r_ankle_roll: 0.1035}
- beat: 11
  pose: {head_pan: -0.0458, head_tilt: -0.1603, l_shoulder_pitch: 0.8697, l_shoulder_roll: 0.7612, l_elbow: 1.0368, r_shoulder_pitch: 1.6666, r_shoulder_roll: -0.1783, r_elbow: 1.9429, l_hip_yaw: 0.1503,
    l_hip_roll: -0.099, l_hip_pitch: 0.6502, l_knee: 0.5355, l_ankle_pitch: 0.1341, l_ankle_roll: -0.0113, r_hip_yaw: 0.1208, r_hip_roll: -0.2128, r_hip_pitch: 0.6927, r_knee: 0.6813, r_ankle_pitch: 0.242,
    r_ankle_roll: 0.1061}
- beat: 11.125
  pose: {head_pan: -0.0466, head_tilt: -0.1577, l_shoulder_pitch: 0.8707, l_shoulder_roll: 0.7459, l_elbow: 1.0462, r_shoulder_pitch: 1.6654, r_shoulder_roll: -0.183, r_elbow: 1.9442, l_hip_yaw: 0.1558,
    l_hip_roll: -0.1058, l_hip_pitch: 0.6378, l_knee: 0.5375, l_ankle_pitch: 0.1402, l_ankle_roll: -0.0087, r_hip_yaw: 0.127, r_hip_roll: -0.2204, r_hip_pitch: 0.6841, r_knee: 0.6865, r_ankle_pitch: 0.2475,
    r_ankle_roll: 0.1094}
- beat: 11.25
  pose: {head_pan: -0.0477, head_tilt: -0.1561, l_shoulder_pitch: 0.8698, l_shoulder_roll: 0.7378, l_elbow: 1.0507, r_shoulder_pitch: 1.6636, r_shoulder_roll: -0.1868, r_elbow: 1.9488, l_hip_yaw: 0.163,
    l_hip_roll: -0.1145, l_hip_pitch: 0.6203, l_knee: 0.5401, l_ankle_pitch: 0.1488, l_ankle_roll: -0.0056, r_hip_yaw: 0.1354, r_hip_roll: -0.2303, r_hip_pitch: 0.6721, r_knee: 0.6942, r_ankle_pitch: 0.2558,
    r_ankle_roll: 0.1134}
- beat: 11.375
  pose: {head_pan: -0.0486, head_tilt: -0.1559, l_shoulder_pitch: 0.8687, l_shoulder_roll: 0.7328, l_elbow: 1.0532, r_shoulder_pitch: 1.6618, r_shoulder_roll: -0.1907, r_elbow: 1.9542, l_hip_yaw: 0.1716,
    l_hip_roll: -0.1242, l_hip_pitch: 0.6015, l_knee: 0.5427, l_ankle_pitch: 0.1579, l_ankle_roll: -0.0022, r_hip_yaw: 0.1451, r_hip_roll: -0.2414, r_hip_pitch: 0.6595, r_knee: 0.7026, r_ankle_pitch: 0.2645,
    r_ankle_roll: 0.1178}
- beat: 11.5
  pose: {head_pan: -0.0487, head_tilt: -0.1568, l_shoulder_pitch: 0.8712, l_shoulder_roll: 0.7262, l_elbow: 1.0589, r_shoulder_pitch: 1.6623, r_shoulder_roll: -0.1968, r_elbow: 1.959, l_hip_yaw: 0.1792,
    l_hip_roll: -0.1334, l_hip_pitch: 0.5866, l_knee: 0.5443, l_ankle_pitch: 0.1649, l_ankle_roll: 0.0011, r_hip_yaw: 0.1535, r_hip_roll: -0.2518, r_hip_pitch: 0.6505, r_knee: 0.7098, r_ankle_pitch: 0.2714,
    r_ankle_roll: 0.1222}
- beat: 11.625
  pose: {head_pan: -0.0478, head_tilt: -0.1579, l_shoulder_pitch: 0.8824, l_shoulder_roll: 0.7168, l_elbow: 1.0705, r_shoulder_pitch: 1.6641, r_shoulder_roll: -0.2058, r_elbow: 1.9614, l_hip_yaw: 0.1831,
    l_hip_roll: -0.1391, l_hip_pitch: 0.5804, l_knee: 0.5447, l_ankle_pitch: 0.1677, l_ankle_roll: 0.0033, r_hip_yaw: 0.1577, r_hip_roll: -0.2581, r_hip_pitch: 0.6475, r_knee: 0.7131, r_ankle_pitch: 0.274,
    r_ankle_roll: 0.1249}
- beat: 11.75
  pose: {head_pan: -0.0454, head_tilt: -0.1597, l_shoulder_pitch: 0.9013, l_shoulder_roll: 0.7029, l_elbow: 1.0867, r_shoulder_pitch: 1.6617, r_shoulder_roll: -0.2152, r_elbow: 1.9558, l_hip_yaw: 0.1815,
    l_hip_roll: -0.1363, l_hip_pitch: 0.5845, l_knee: 0.5452, l_ankle_pitch: 0.1662, l_ankle_roll: 0.0028, r_hip_yaw: 0.1559, r_hip_roll: -0.2551, r_hip_pitch: 0.6492, r_knee: 0.7102, r_ankle_pitch: 0.2715,
    r_ankle_roll: 0.1242}
- beat: 11.875
  pose: {head_pan: -0.0415, head_tilt: -0.1621, l_shoulder_pitch: 0.9157, l_shoulder_roll: 0.684, l_elbow: 1.1022, r_shoulder_pitch: 1.654, r_shoulder_roll: -0.2216, r_elbow: 1.9433, l_hip_yaw: 0.1759,
    l_hip_roll: -0.1263, l_hip_pitch: 0.593, l_knee: 0.547, l_ankle_pitch: 0.1635, l_ankle_roll: -0.0001, r_hip_yaw: 0.1501, r_hip_roll: -0.244, r_hip_pitch: 0.6507, r_knee: 0.7036, r_ankle_pitch: 0.2672,
    r_ankle_roll: 0.1203}
- beat: 12
  pose: {head_pan: -0.0373, head_tilt: -0.1645, l_shoulder_pitch: 0.9157, l_shoulder_roll: 0.662, l_elbow: 1.1104, r_shoulder_pitch: 1.6437, r_shoulder_roll: -0.2233, r_elbow: 1.9297, l_hip_yaw: 0.1647,
    l_hip_roll: -0.1103, l_hip_pitch: 0.602, l_knee: 0.5497, l_ankle_pitch: 0.1604, l_ankle_roll: -0.0051, r_hip_yaw: 0.139, r_hip_roll: -0.2265, r_hip_pitch: 0.6493, r_knee: 0.6963, r_ankle_pitch: 0.2641,
    r_ankle_roll: 0.1138}
- beat: 12.125
  pose: {head_pan: -0.0342, head_tilt: -0.166, l_shoulder_pitch: 0.9003, l_shoulder_roll: 0.6444, l_elbow: 1.1099, r_shoulder_pitch: 1.6356, r_shoulder_roll: -0.2184, r_elbow: 1.9218, l_hip_yaw: 0.1459,
    l_hip_roll: -0.0906, l_hip_pitch: 0.6101, l_knee: 0.552, l_ankle_pitch: 0.1565, l_ankle_roll: -0.0117, r_hip_yaw: 0.1204, r_hip_roll: -0.205, r_hip_pitch: 0.6452, r_knee: 0.6913, r_ankle_pitch: 0.2645,
    r_ankle_roll: 0.1055}
- beat: 12.25
  pose: {head_pan: -0.0323, head_tilt: -0.1659, l_shoulder_pitch: 0.8736, l_shoulder_roll: 0.639, l_elbow: 1.1029, r_shoulder_pitch: 1.6353, r_shoulder_roll: -0.2039, r_elbow: 1.924, l_hip_yaw: 0.1165,
    l_hip_roll: -0.0697, l_hip_pitch: 0.6177, l_knee: 0.5515, l_ankle_pitch: 0.15, l_ankle_roll: -0.0191, r_hip_yaw: 0.0914, r_hip_roll: -0.1822, r_hip_pitch: 0.6405, r_knee: 0.6908, r_ankle_pitch: 0.2696,
    r_ankle_roll: 0.096}
- beat: 12.375
  pose: {head_pan: -0.0313, head_tilt: -0.1652, l_shoulder_pitch: 0.8438, l_shoulder_roll: 0.6455, l_elbow: 1.0938, r_shoulder_pitch: 1.6435, r_shoulder_roll: -0.182, r_elbow: 1.9357, l_hip_yaw: 0.0776,
    l_hip_roll: -0.0497, l_hip_pitch: 0.626, l_knee: 0.5472, l_ankle_pitch: 0.14, l_ankle_roll: -0.0267, r_hip_yaw: 0.0527, r_hip_roll: -0.1604, r_hip_pitch: 0.6378, r_knee: 0.695, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.0867}
- beat: 12.5
  pose: {head_pan: -0.0308, head_tilt: -0.1643, l_shoulder_pitch: 0.8126, l_shoulder_roll: 0.6615, l_elbow: 1.0871, r_shoulder_pitch: 1.6579, r_shoulder_roll: -0.1592, r_elbow: 1.9521, l_hip_yaw: 0.0336,
    l_hip_roll: -0.0323, l_hip_pitch: 0.6346, l_knee: 0.5399, l_ankle_pitch: 0.1276, l_ankle_roll: -0.0338, r_hip_yaw: 0.0086, r_hip_roll: -0.1418, r_hip_pitch: 0.6373, r_knee: 0.7031, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0785}
- beat: 12.625
  pose: {head_pan: -0.0306, head_tilt: -0.1631, l_shoulder_pitch: 0.7771, l_shoulder_roll: 0.6834, l_elbow: 1.0842, r_shoulder_pitch: 1.6729, r_shoulder_roll: -0.1442, r_elbow: 1.9685, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0184, l_hip_pitch: 0.6419, l_knee: 0.5314, l_ankle_pitch: 0.1153, l_ankle_roll: -0.0398, r_hip_yaw: -0.0351, r_hip_roll: -0.1276, r_hip_pitch: 0.6379, r_knee: 0.7133, r_ankle_pitch: 0.3031,
    r_ankle_roll: 0.0722}
- beat: 12.75
  pose: {head_pan: -0.0309, head_tilt: -0.162, l_shoulder_pitch: 0.7379, l_shoulder_roll: 0.7068, l_elbow: 1.0805, r_shoulder_pitch: 1.6813, r_shoulder_roll: -0.1425, r_elbow: 1.9817, l_hip_yaw: -0.0485,
    l_hip_roll: -0.0078, l_hip_pitch: 0.6463, l_knee: 0.5244, l_ankle_pitch: 0.1055, l_ankle_roll: -0.0446, r_hip_yaw: -0.074, r_hip_roll: -0.1172, r_hip_pitch: 0.6367, r_knee: 0.7237, r_ankle_pitch: 0.316,
    r_ankle_roll: 0.0677}
- beat: 12.875
  pose: {head_pan: -0.0317, head_tilt: -0.1617, l_shoulder_pitch: 0.7002, l_shoulder_roll: 0.7271, l_elbow: 1.072, r_shoulder_pitch: 1.6791, r_shoulder_roll: -0.1534, r_elbow: 1.9885, l_hip_yaw: -0.0801,
    l_hip_roll: 0.0004, l_hip_pitch: 0.6459, l_knee: 0.5208, l_ankle_pitch: 0.1004, l_ankle_roll: -0.0483, r_hip_yaw: -0.1055, r_hip_roll: -0.1098, r_hip_pitch: 0.6307, r_knee: 0.7323, r_ankle_pitch: 0.3285,
    r_ankle_roll: 0.0647}
- beat: 13
  pose: {head_pan: -0.0324, head_tilt: -0.1621, l_shoulder_pitch: 0.6701, l_shoulder_roll: 0.7407, l_elbow: 1.0629, r_shoulder_pitch: 1.6703, r_shoulder_roll: -0.1684, r_elbow: 1.988, l_hip_yaw: -0.1044,
    l_hip_roll: 0.0078, l_hip_pitch: 0.6406, l_knee: 0.5219, l_ankle_pitch: 0.1005, l_ankle_roll: -0.0515, r_hip_yaw: -0.1293, r_hip_roll: -0.1032, r_hip_pitch: 0.6182, r_knee: 0.7376, r_ankle_pitch: 0.3399,
    r_ankle_roll: 0.0623}
- beat: 13.125
  pose: {head_pan: -0.0334, head_tilt: -0.163, l_shoulder_pitch: 0.6553, l_shoulder_roll: 0.7453, l_elbow: 1.0613, r_shoulder_pitch: 1.6633, r_shoulder_roll: -0.1801, r_elbow: 1.9809, l_hip_yaw: -0.1203,
    l_hip_roll: 0.0165, l_hip_pitch: 0.6317, l_knee: 0.5279, l_ankle_pitch: 0.1058, l_ankle_roll: -0.0548, r_hip_yaw: -0.1441, r_hip_roll: -0.0953, r_hip_pitch: 0.5995, r_knee: 0.7376, r_ankle_pitch: 0.3485,
    r_ankle_roll: 0.0595}
- beat: 13.25
  pose: {head_pan: -0.0349, head_tilt: -0.1642, l_shoulder_pitch: 0.659, l_shoulder_roll: 0.746, l_elbow: 1.068, r_shoulder_pitch: 1.6653, r_shoulder_roll: -0.1856, r_elbow: 1.9714, l_hip_yaw: -0.1292,
    l_hip_roll: 0.0272, l_hip_pitch: 0.6242, l_knee: 0.536, l_ankle_pitch: 0.1124, l_ankle_roll: -0.0587, r_hip_yaw: -0.152, r_hip_roll: -0.085, r_hip_pitch: 0.5814, r_knee: 0.7332, r_ankle_pitch: 0.3531,
    r_ankle_roll: 0.0559}
- beat: 13.375
  pose: {head_pan: -0.0367, head_tilt: -0.1664, l_shoulder_pitch: 0.6819, l_shoulder_roll: 0.7459, l_elbow: 1.0794, r_shoulder_pitch: 1.6707, r_shoulder_roll: -0.1829, r_elbow: 1.9602, l_hip_yaw: -0.1308,
    l_hip_roll: 0.0391, l_hip_pitch: 0.6221, l_knee: 0.543, l_ankle_pitch: 0.117, l_ankle_roll: -0.0629, r_hip_yaw: -0.1531, r_hip_roll: -0.0731, r_hip_pitch: 0.5703, r_knee: 0.7259, r_ankle_pitch: 0.3521,
    r_ankle_roll: 0.0516}
- beat: 13.5
  pose: {head_pan: -0.0383, head_tilt: -0.1691, l_shoulder_pitch: 0.7088, l_shoulder_roll: 0.7439, l_elbow: 1.0913, r_shoulder_pitch: 1.6675, r_shoulder_roll: -0.1755, r_elbow: 1.9488, l_hip_yaw: -0.1273,
    l_hip_roll: 0.0489, l_hip_pitch: 0.6241, l_knee: 0.5475, l_ankle_pitch: 0.1191, l_ankle_roll: -0.0662, r_hip_yaw: -0.1495, r_hip_roll: -0.0631, r_hip_pitch: 0.5666, r_knee: 0.7185, r_ankle_pitch: 0.3479,
    r_ankle_roll: 0.0479}
- beat: 13.625
  pose: {head_pan: -0.0398, head_tilt: -0.1697, l_shoulder_pitch: 0.7295, l_shoulder_roll: 0.7385, l_elbow: 1.1024, r_shoulder_pitch: 1.6578, r_shoulder_roll: -0.1708, r_elbow: 1.9432, l_hip_yaw: -0.1192,
    l_hip_roll: 0.0535, l_hip_pitch: 0.629, l_knee: 0.5488, l_ankle_pitch: 0.1187, l_ankle_roll: -0.0676, r_hip_yaw: -0.1417, r_hip_roll: -0.058, r_hip_pitch: 0.5703, r_knee: 0.7129, r_ankle_pitch: 0.3416,
    r_ankle_roll: 0.0461}
- beat: 13.75
  pose: {head_pan: -0.0414, head_tilt: -0.1684, l_shoulder_pitch: 0.7464, l_shoulder_roll: 0.7318, l_elbow: 1.1094, r_shoulder_pitch: 1.6538, r_shoulder_roll: -0.1727, r_elbow: 1.9433, l_hip_yaw: -0.1096,
    l_hip_roll: 0.054, l_hip_pitch: 0.6348, l_knee: 0.5479, l_ankle_pitch: 0.117, l_ankle_roll: -0.0675, r_hip_yaw: -0.1326, r_hip_roll: -0.057, r_hip_pitch: 0.578, r_knee: 0.7092, r_ankle_pitch: 0.3351,
    r_ankle_roll: 0.0459}
- beat: 13.875
  pose: {head_pan: -0.0431, head_tilt: -0.1668, l_shoulder_pitch: 0.7612, l_shoulder_roll: 0.7251, l_elbow: 1.1101, r_shoulder_pitch: 1.6588, r_shoulder_roll: -0.1777, r_elbow: 1.9455, l_hip_yaw: -0.0996,
    l_hip_roll: 0.0509, l_hip_pitch: 0.64, l_knee: 0.5457, l_ankle_pitch: 0.1147, l_ankle_roll: -0.066, r_hip_yaw: -0.123, r_hip_roll: -0.0595, r_hip_pitch: 0.5872, r_knee: 0.7073, r_ankle_pitch: 0.3293,
    r_ankle_roll: 0.0469}
- beat: 14
  pose: {head_pan: -0.0451, head_tilt: -0.1656, l_shoulder_pitch: 0.7737, l_shoulder_roll: 0.7208, l_elbow: 1.1092, r_shoulder_pitch: 1.666, r_shoulder_roll: -0.1799, r_elbow: 1.9477, l_hip_yaw: -0.089,
    l_hip_roll: 0.0474, l_hip_pitch: 0.6442, l_knee: 0.5442, l_ankle_pitch: 0.1134, l_ankle_roll: -0.0644, r_hip_yaw: -0.1128, r_hip_roll: -0.0625, r_hip_pitch: 0.5951, r_knee: 0.7053, r_ankle_pitch: 0.3238,
    r_ankle_roll: 0.0481}
- beat: 14.125
  pose: {head_pan: -0.0475, head_tilt: -0.1633, l_shoulder_pitch: 0.7845, l_shoulder_roll: 0.7207, l_elbow: 1.1114, r_shoulder_pitch: 1.6746, r_shoulder_roll: -0.1778, r_elbow: 1.9507, l_hip_yaw: -0.0778,
    l_hip_roll: 0.0456, l_hip_pitch: 0.6474, l_knee: 0.5443, l_ankle_pitch: 0.1135, l_ankle_roll: -0.0635, r_hip_yaw: -0.1019, r_hip_roll: -0.0639, r_hip_pitch: 0.6007, r_knee: 0.702, r_ankle_pitch: 0.3182,
    r_ankle_roll: 0.0486}
- beat: 14.25
  pose: {head_pan: -0.0499, head_tilt: -0.1601, l_shoulder_pitch: 0.7971, l_shoulder_roll: 0.7237, l_elbow: 1.1165, r_shoulder_pitch: 1.6869, r_shoulder_roll: -0.1733, r_elbow: 1.9543, l_hip_yaw: -0.0663,
    l_hip_roll: 0.0448, l_hip_pitch: 0.6501, l_knee: 0.5454, l_ankle_pitch: 0.1145, l_ankle_roll: -0.063, r_hip_yaw: -0.0906, r_hip_roll: -0.0643, r_hip_pitch: 0.6047, r_knee: 0.6978, r_ankle_pitch: 0.3126,
    r_ankle_roll: 0.0487}
- beat: 14.375
  pose: {head_pan: -0.052, head_tilt: -0.1585, l_shoulder_pitch: 0.8122, l_shoulder_roll: 0.7278, l_elbow: 1.1225, r_shoulder_pitch: 1.6997, r_shoulder_roll: -0.1679, r_elbow: 1.9559, l_hip_yaw: -0.0545,
    l_hip_roll: 0.0439, l_hip_pitch: 0.6512, l_knee: 0.5475, l_ankle_pitch: 0.1167, l_ankle_roll: -0.0626, r_hip_yaw: -0.0788, r_hip_roll: -0.0648, r_hip_pitch: 0.6067, r_knee: 0.6936, r_ankle_pitch: 0.3076,
    r_ankle_roll: 0.0488}
- beat: 14.5
  pose: {head_pan: -0.0535, head_tilt: -0.1595, l_shoulder_pitch: 0.8249, l_shoulder_roll: 0.7308, l_elbow: 1.1279, r_shoulder_pitch: 1.707, r_shoulder_roll: -0.163, r_elbow: 1.9541, l_hip_yaw: -0.042,
    l_hip_roll: 0.0418, l_hip_pitch: 0.6487, l_knee: 0.5509, l_ankle_pitch: 0.1211, l_ankle_roll: -0.0616, r_hip_yaw: -0.0661, r_hip_roll: -0.0667, r_hip_pitch: 0.6052, r_knee: 0.69, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.0495}
- beat: 14.625
  pose: {head_pan: -0.0541, head_tilt: -0.161, l_shoulder_pitch: 0.8294, l_shoulder_roll: 0.7314, l_elbow: 1.1319, r_shoulder_pitch: 1.7082, r_shoulder_roll: -0.1619, r_elbow: 1.9507, l_hip_yaw: -0.0296,
    l_hip_roll: 0.0367, l_hip_pitch: 0.642, l_knee: 0.555, l_ankle_pitch: 0.1274, l_ankle_roll: -0.0596, r_hip_yaw: -0.0532, r_hip_roll: -0.0717, r_hip_pitch: 0.6003, r_knee: 0.6885, r_ankle_pitch: 0.3029,
    r_ankle_roll: 0.0514}
- beat: 14.75
  pose: {head_pan: -0.054, head_tilt: -0.1612, l_shoulder_pitch: 0.8262, l_shoulder_roll: 0.7277, l_elbow: 1.1322, r_shoulder_pitch: 1.7066, r_shoulder_roll: -0.1669, r_elbow: 1.948, l_hip_yaw: -0.0193,
    l_hip_roll: 0.0272, l_hip_pitch: 0.6321, l_knee: 0.5576, l_ankle_pitch: 0.1337, l_ankle_roll: -0.0559, r_hip_yaw: -0.0422, r_hip_roll: -0.0813, r_hip_pitch: 0.5948, r_knee: 0.6908, r_ankle_pitch: 0.3048,
    r_ankle_roll: 0.055}
- beat: 14.875
  pose: {head_pan: -0.0536, head_tilt: -0.1607, l_shoulder_pitch: 0.8215, l_shoulder_roll: 0.7189, l_elbow: 1.1241, r_shoulder_pitch: 1.7029, r_shoulder_roll: -0.1748, r_elbow: 1.9429, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0132, l_hip_pitch: 0.6216, l_knee: 0.557, l_ankle_pitch: 0.1377, l_ankle_roll: -0.0506, r_hip_yaw: -0.0353, r_hip_roll: -0.0955, r_hip_pitch: 0.5916, r_knee: 0.6974, r_ankle_pitch: 0.3091,
    r_ankle_roll: 0.0604}
- beat: 15
  pose: {head_pan: -0.053, head_tilt: -0.1607, l_shoulder_pitch: 0.8242, l_shoulder_roll: 0.7091, l_elbow: 1.1041, r_shoulder_pitch: 1.6972, r_shoulder_roll: -0.1784, r_elbow: 1.9309, l_hip_yaw: -0.0105,
    l_hip_roll: -0.003, l_hip_pitch: 0.6135, l_knee: 0.5529, l_ankle_pitch: 0.1381, l_ankle_roll: -0.0447, r_hip_yaw: -0.0326, r_hip_roll: -0.1121, r_hip_pitch: 0.5928, r_knee: 0.7071, r_ankle_pitch: 0.3143,
    r_ankle_roll: 0.0665}
- beat: 15.125
  pose: {head_pan: -0.0524, head_tilt: -0.1615, l_shoulder_pitch: 0.8387, l_shoulder_roll: 0.7033, l_elbow: 1.0758, r_shoulder_pitch: 1.6904, r_shoulder_roll: -0.175, r_elbow: 1.9137, l_hip_yaw: -0.0102,
    l_hip_roll: -0.0171, l_hip_pitch: 0.609, l_knee: 0.5476, l_ankle_pitch: 0.1362, l_ankle_roll: -0.0399, r_hip_yaw: -0.0323, r_hip_roll: -0.1265, r_hip_pitch: 0.5971, r_knee: 0.7164, r_ankle_pitch: 0.3184,
    r_ankle_roll: 0.0717}
- beat: 15.25
  pose: {head_pan: -0.0518, head_tilt: -0.1626, l_shoulder_pitch: 0.8593, l_shoulder_roll: 0.7029, l_elbow: 1.051, r_shoulder_pitch: 1.6849, r_shoulder_roll: -0.1672, r_elbow: 1.8994, l_hip_yaw: -0.0102,
    l_hip_roll: -0.0261, l_hip_pitch: 0.6074, l_knee: 0.5437, l_ankle_pitch: 0.134, l_ankle_roll: -0.0369, r_hip_yaw: -0.0323, r_hip_roll: -0.1357, r_hip_pitch: 0.6016, r_knee: 0.7225, r_ankle_pitch: 0.3205,
    r_ankle_roll: 0.075}
- beat: 15.375
  pose: {head_pan: -0.0509, head_tilt: -0.1637, l_shoulder_pitch: 0.8728, l_shoulder_roll: 0.7061, l_elbow: 1.04, r_shoulder_pitch: 1.6829, r_shoulder_roll: -0.1592, r_elbow: 1.8937, l_hip_yaw: -0.0083,
    l_hip_roll: -0.0315, l_hip_pitch: 0.6076, l_knee: 0.5412, l_ankle_pitch: 0.1325, l_ankle_roll: -0.0352, r_hip_yaw: -0.0306, r_hip_roll: -0.1413, r_hip_pitch: 0.6058, r_knee: 0.7255, r_ankle_pitch: 0.3206,
    r_ankle_roll: 0.0769}
- beat: 15.5
  pose: {head_pan: -0.0504, head_tilt: -0.1646, l_shoulder_pitch: 0.8735, l_shoulder_roll: 0.7096, l_elbow: 1.0427, r_shoulder_pitch: 1.6827, r_shoulder_roll: -0.1532, r_elbow: 1.8954, l_hip_yaw: -0.003,
    l_hip_roll: -0.034, l_hip_pitch: 0.6097, l_knee: 0.5401, l_ankle_pitch: 0.1317, l_ankle_roll: -0.0343, r_hip_yaw: -0.0256, r_hip_roll: -0.1438, r_hip_pitch: 0.6103, r_knee: 0.7249, r_ankle_pitch: 0.3179,
    r_ankle_roll: 0.0777}
- beat: 15.625
  pose: {head_pan: -0.0508, head_tilt: -0.1649, l_shoulder_pitch: 0.8701, l_shoulder_roll: 0.7101, l_elbow: 1.0465, r_shoulder_pitch: 1.6824, r_shoulder_roll: -0.1504, r_elbow: 1.8982, l_hip_yaw: 0.0041,
    l_hip_roll: -0.0346, l_hip_pitch: 0.6132, l_knee: 0.5399, l_ankle_pitch: 0.1313, l_ankle_roll: -0.0341, r_hip_yaw: -0.0188, r_hip_roll: -0.1443, r_hip_pitch: 0.615, r_knee: 0.722, r_ankle_pitch: 0.3135,
    r_ankle_roll: 0.078}
- beat: 15.75
  pose: {head_pan: -0.0518, head_tilt: -0.1637, l_shoulder_pitch: 0.8704, l_shoulder_roll: 0.7069, l_elbow: 1.0426, r_shoulder_pitch: 1.6837, r_shoulder_roll: -0.1509, r_elbow: 1.8982, l_hip_yaw: 0.0109,
    l_hip_roll: -0.0338, l_hip_pitch: 0.6177, l_knee: 0.54, l_ankle_pitch: 0.1305, l_ankle_roll: -0.0342, r_hip_yaw: -0.0124, r_hip_roll: -0.1433, r_hip_pitch: 0.6199, r_knee: 0.7179, r_ankle_pitch: 0.3083,
    r_ankle_roll: 0.0777}
- beat: 15.875
  pose: {head_pan: -0.0527, head_tilt: -0.1617, l_shoulder_pitch: 0.8753, l_shoulder_roll: 0.7033, l_elbow: 1.0319, r_shoulder_pitch: 1.6871, r_shoulder_roll: -0.1509, r_elbow: 1.8943, l_hip_yaw: 0.0162,
    l_hip_roll: -0.0329, l_hip_pitch: 0.6222, l_knee: 0.5398, l_ankle_pitch: 0.1293, l_ankle_roll: -0.0344, r_hip_yaw: -0.0076, r_hip_roll: -0.1423, r_hip_pitch: 0.6247, r_knee: 0.7145, r_ankle_pitch: 0.3037,
    r_ankle_roll: 0.0775}
- beat: 16
  pose: {head_pan: -0.0532, head_tilt: -0.1597, l_shoulder_pitch: 0.8823, l_shoulder_roll: 0.7017, l_elbow: 1.0179, r_shoulder_pitch: 1.6913, r_shoulder_roll: -0.148, r_elbow: 1.8865, l_hip_yaw: 0.019,
    l_hip_roll: -0.0331, l_hip_pitch: 0.6253, l_knee: 0.539, l_ankle_pitch: 0.128, l_ankle_roll: -0.0344, r_hip_yaw: -0.0049, r_hip_roll: -0.1424, r_hip_pitch: 0.6284, r_knee: 0.713, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.0775}
