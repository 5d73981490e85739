# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_125_128
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 125-128, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0641, head_tilt: -0.0848, l_shoulder_pitch: 0.3188, l_shoulder_roll: 0.1354, l_elbow: 1.4103, r_shoulder_pitch: 0.8054, r_shoulder_roll: 0.1575, r_elbow: 0.7399, l_hip_yaw: -0.1098,
    l_hip_roll: 0.1188, l_hip_pitch: 0.9312, l_knee: 0.5473, l_ankle_pitch: -0.2395, l_ankle_roll: -0.0177, r_hip_yaw: -0.0952, r_hip_roll: 0.217, r_hip_pitch: 0.0694, r_knee: 0.6477, r_ankle_pitch: 0.7251,
    r_ankle_roll: -0.117}
- beat: 0.125
  pose: {head_pan: -0.062, head_tilt: -0.0864, l_shoulder_pitch: 0.3317, l_shoulder_roll: 0.1342, l_elbow: 1.4031, r_shoulder_pitch: 0.8078, r_shoulder_roll: 0.1512, r_elbow: 0.7402, l_hip_yaw: -0.1139,
    l_hip_roll: 0.1149, l_hip_pitch: 0.9278, l_knee: 0.549, l_ankle_pitch: -0.238, l_ankle_roll: -0.0163, r_hip_yaw: -0.0997, r_hip_roll: 0.2133, r_hip_pitch: 0.0638, r_knee: 0.6482, r_ankle_pitch: 0.7274,
    r_ankle_roll: -0.1156}
- beat: 0.25
  pose: {head_pan: -0.0571, head_tilt: -0.0875, l_shoulder_pitch: 0.3541, l_shoulder_roll: 0.1344, l_elbow: 1.3891, r_shoulder_pitch: 0.8113, r_shoulder_roll: 0.1388, r_elbow: 0.7409, l_hip_yaw: -0.1219,
    l_hip_roll: 0.1037, l_hip_pitch: 0.9215, l_knee: 0.5455, l_ankle_pitch: -0.2392, l_ankle_roll: -0.0122, r_hip_yaw: -0.1081, r_hip_roll: 0.2024, r_hip_pitch: 0.0603, r_knee: 0.6556, r_ankle_pitch: 0.7342,
    r_ankle_roll: -0.1119}
- beat: 0.375
  pose: {head_pan: -0.0472, head_tilt: -0.0836, l_shoulder_pitch: 0.386, l_shoulder_roll: 0.1386, l_elbow: 1.3683, r_shoulder_pitch: 0.8188, r_shoulder_roll: 0.1175, r_elbow: 0.7433, l_hip_yaw: -0.1342,
    l_hip_roll: 0.0755, l_hip_pitch: 0.9119, l_knee: 0.5255, l_ankle_pitch: -0.2501, l_ankle_roll: -0.0021, r_hip_yaw: -0.1203, r_hip_roll: 0.1752, r_hip_pitch: 0.0703, r_knee: 0.6834, r_ankle_pitch: 0.7511,
    r_ankle_roll: -0.1027}
- beat: 0.5
  pose: {head_pan: -0.0371, head_tilt: -0.0708, l_shoulder_pitch: 0.4061, l_shoulder_roll: 0.1438, l_elbow: 1.3573, r_shoulder_pitch: 0.8324, r_shoulder_roll: 0.1, r_elbow: 0.7528, l_hip_yaw: -0.1427, l_hip_roll: 0.032,
    l_hip_pitch: 0.9065, l_knee: 0.4844, l_ankle_pitch: -0.2748, l_ankle_roll: 0.0137, r_hip_yaw: -0.1276, r_hip_roll: 0.133, r_hip_pitch: 0.1111, r_knee: 0.7412, r_ankle_pitch: 0.7785, r_ankle_roll: -0.0884}
- beat: 0.625
  pose: {head_pan: -0.0362, head_tilt: -0.0573, l_shoulder_pitch: 0.4059, l_shoulder_roll: 0.1471, l_elbow: 1.3578, r_shoulder_pitch: 0.8383, r_shoulder_roll: 0.104, r_elbow: 0.7603, l_hip_yaw: -0.1457,
    l_hip_roll: 0.0075, l_hip_pitch: 0.9146, l_knee: 0.45, l_ankle_pitch: -0.2993, l_ankle_roll: 0.0224, r_hip_yaw: -0.1287, r_hip_roll: 0.1092, r_hip_pitch: 0.1602, r_knee: 0.793, r_ankle_pitch: 0.799,
    r_ankle_roll: -0.0807}
- beat: 0.75
  pose: {head_pan: -0.0394, head_tilt: -0.0498, l_shoulder_pitch: 0.4049, l_shoulder_roll: 0.152, l_elbow: 1.3548, r_shoulder_pitch: 0.8302, r_shoulder_roll: 0.108, r_elbow: 0.7631, l_hip_yaw: -0.1545,
    l_hip_roll: 0.0143, l_hip_pitch: 0.9271, l_knee: 0.4369, l_ankle_pitch: -0.3129, l_ankle_roll: 0.0194, r_hip_yaw: -0.1363, r_hip_roll: 0.1154, r_hip_pitch: 0.183, r_knee: 0.8089, r_ankle_pitch: 0.8043,
    r_ankle_roll: -0.0833}
- beat: 0.875
  pose: {head_pan: -0.041, head_tilt: -0.047, l_shoulder_pitch: 0.4023, l_shoulder_roll: 0.1548, l_elbow: 1.3525, r_shoulder_pitch: 0.8205, r_shoulder_roll: 0.1072, r_elbow: 0.7637, l_hip_yaw: -0.164, l_hip_roll: 0.0261,
    l_hip_pitch: 0.9338, l_knee: 0.4353, l_ankle_pitch: -0.3174, l_ankle_roll: 0.0148, r_hip_yaw: -0.1455, r_hip_roll: 0.1264, r_hip_pitch: 0.1856, r_knee: 0.8069, r_ankle_pitch: 0.8039, r_ankle_roll: -0.0872}
- beat: 1
  pose: {head_pan: -0.0415, head_tilt: -0.0459, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.1554, l_elbow: 1.3517, r_shoulder_pitch: 0.8141, r_shoulder_roll: 0.1061, r_elbow: 0.7636, l_hip_yaw: -0.1704,
    l_hip_roll: 0.0333, l_hip_pitch: 0.9367, l_knee: 0.436, l_ankle_pitch: -0.3187, l_ankle_roll: 0.0119, r_hip_yaw: -0.1519, r_hip_roll: 0.1331, r_hip_pitch: 0.1837, r_knee: 0.8031, r_ankle_pitch: 0.803,
    r_ankle_roll: -0.0895}
- beat: 1.125
  pose: {head_pan: -0.0416, head_tilt: -0.0451, l_shoulder_pitch: 0.3945, l_shoulder_roll: 0.1548, l_elbow: 1.3516, r_shoulder_pitch: 0.8075, r_shoulder_roll: 0.1047, r_elbow: 0.7634, l_hip_yaw: -0.1769,
    l_hip_roll: 0.0401, l_hip_pitch: 0.9385, l_knee: 0.4378, l_ankle_pitch: -0.3189, l_ankle_roll: 0.0092, r_hip_yaw: -0.1585, r_hip_roll: 0.1393, r_hip_pitch: 0.1795, r_knee: 0.7979, r_ankle_pitch: 0.8019,
    r_ankle_roll: -0.0916}
- beat: 1.25
  pose: {head_pan: -0.0414, head_tilt: -0.045, l_shoulder_pitch: 0.3838, l_shoulder_roll: 0.151, l_elbow: 1.3521, r_shoulder_pitch: 0.7977, r_shoulder_roll: 0.1025, r_elbow: 0.7629, l_hip_yaw: -0.1867,
    l_hip_roll: 0.0489, l_hip_pitch: 0.939, l_knee: 0.4431, l_ankle_pitch: -0.3167, l_ankle_roll: 0.0057, r_hip_yaw: -0.1687, r_hip_roll: 0.1472, r_hip_pitch: 0.1682, r_knee: 0.7868, r_ankle_pitch: 0.7996,
    r_ankle_roll: -0.0942}
- beat: 1.375
  pose: {head_pan: -0.0421, head_tilt: -0.0492, l_shoulder_pitch: 0.3694, l_shoulder_roll: 0.1429, l_elbow: 1.3506, r_shoulder_pitch: 0.7869, r_shoulder_roll: 0.0989, r_elbow: 0.7617, l_hip_yaw: -0.1964,
    l_hip_roll: 0.0558, l_hip_pitch: 0.9343, l_knee: 0.4558, l_ankle_pitch: -0.3079, l_ankle_roll: 0.0031, r_hip_yaw: -0.1795, r_hip_roll: 0.1533, r_hip_pitch: 0.1438, r_knee: 0.7666, r_ankle_pitch: 0.7951,
    r_ankle_roll: -0.0958}
- beat: 1.5
  pose: {head_pan: -0.0443, head_tilt: -0.0571, l_shoulder_pitch: 0.3682, l_shoulder_roll: 0.1391, l_elbow: 1.3453, r_shoulder_pitch: 0.7787, r_shoulder_roll: 0.0936, r_elbow: 0.7648, l_hip_yaw: -0.1949,
    l_hip_roll: 0.0566, l_hip_pitch: 0.9258, l_knee: 0.4711, l_ankle_pitch: -0.2951, l_ankle_roll: 0.0031, r_hip_yaw: -0.179, r_hip_roll: 0.1541, r_hip_pitch: 0.1188, r_knee: 0.7461, r_ankle_pitch: 0.7886,
    r_ankle_roll: -0.0956}
- beat: 1.625
  pose: {head_pan: -0.0468, head_tilt: -0.0595, l_shoulder_pitch: 0.3821, l_shoulder_roll: 0.141, l_elbow: 1.3435, r_shoulder_pitch: 0.7844, r_shoulder_roll: 0.092, r_elbow: 0.7735, l_hip_yaw: -0.1749,
    l_hip_roll: 0.0546, l_hip_pitch: 0.924, l_knee: 0.4726, l_ankle_pitch: -0.2915, l_ankle_roll: 0.0046, r_hip_yaw: -0.1588, r_hip_roll: 0.1533, r_hip_pitch: 0.1231, r_knee: 0.744, r_ankle_pitch: 0.7825,
    r_ankle_roll: -0.0953}
- beat: 1.75
  pose: {head_pan: -0.0486, head_tilt: -0.0566, l_shoulder_pitch: 0.3996, l_shoulder_roll: 0.141, l_elbow: 1.3433, r_shoulder_pitch: 0.7991, r_shoulder_roll: 0.0967, r_elbow: 0.7754, l_hip_yaw: -0.1485,
    l_hip_roll: 0.0525, l_hip_pitch: 0.9308, l_knee: 0.4601, l_ankle_pitch: -0.2991, l_ankle_roll: 0.0062, r_hip_yaw: -0.131, r_hip_roll: 0.1524, r_hip_pitch: 0.1535, r_knee: 0.7593, r_ankle_pitch: 0.7792,
    r_ankle_roll: -0.0952}
- beat: 1.875
  pose: {head_pan: -0.0489, head_tilt: -0.0524, l_shoulder_pitch: 0.41, l_shoulder_roll: 0.143, l_elbow: 1.3449, r_shoulder_pitch: 0.8096, r_shoulder_roll: 0.1048, r_elbow: 0.771, l_hip_yaw: -0.1281, l_hip_roll: 0.0518,
    l_hip_pitch: 0.9396, l_knee: 0.4474, l_ankle_pitch: -0.3081, l_ankle_roll: 0.0069, r_hip_yaw: -0.1092, r_hip_roll: 0.1525, r_hip_pitch: 0.1839, r_knee: 0.7753, r_ankle_pitch: 0.7774, r_ankle_roll: -0.0955}
- beat: 2
  pose: {head_pan: -0.0488, head_tilt: -0.0493, l_shoulder_pitch: 0.4149, l_shoulder_roll: 0.1459, l_elbow: 1.3468, r_shoulder_pitch: 0.8156, r_shoulder_roll: 0.1115, r_elbow: 0.7663, l_hip_yaw: -0.1154,
    l_hip_roll: 0.0518, l_hip_pitch: 0.9458, l_knee: 0.4393, l_ankle_pitch: -0.314, l_ankle_roll: 0.0072, r_hip_yaw: -0.0954, r_hip_roll: 0.1529, r_hip_pitch: 0.2038, r_knee: 0.7855, r_ankle_pitch: 0.7762,
    r_ankle_roll: -0.0959}
- beat: 2.125
  pose: {head_pan: -0.0483, head_tilt: -0.0459, l_shoulder_pitch: 0.4174, l_shoulder_roll: 0.1514, l_elbow: 1.3499, r_shoulder_pitch: 0.8205, r_shoulder_roll: 0.1201, r_elbow: 0.7589, l_hip_yaw: -0.1026,
    l_hip_roll: 0.0521, l_hip_pitch: 0.9524, l_knee: 0.4318, l_ankle_pitch: -0.3197, l_ankle_roll: 0.0072, r_hip_yaw: -0.0817, r_hip_roll: 0.1535, r_hip_pitch: 0.2235, r_knee: 0.7951, r_ankle_pitch: 0.7746,
    r_ankle_roll: -0.0963}
- beat: 2.25
  pose: {head_pan: -0.0476, head_tilt: -0.0406, l_shoulder_pitch: 0.4182, l_shoulder_roll: 0.1627, l_elbow: 1.356, r_shoulder_pitch: 0.8262, r_shoulder_roll: 0.1349, r_elbow: 0.7449, l_hip_yaw: -0.0822,
    l_hip_roll: 0.0525, l_hip_pitch: 0.9624, l_knee: 0.4214, l_ankle_pitch: -0.3274, l_ankle_roll: 0.0071, r_hip_yaw: -0.0599, r_hip_roll: 0.1542, r_hip_pitch: 0.2526, r_knee: 0.8083, r_ankle_pitch: 0.7716,
    r_ankle_roll: -0.097}
- beat: 2.375
  pose: {head_pan: -0.0481, head_tilt: -0.0355, l_shoulder_pitch: 0.405, l_shoulder_roll: 0.1772, l_elbow: 1.3663, r_shoulder_pitch: 0.8232, r_shoulder_roll: 0.1512, r_elbow: 0.7301, l_hip_yaw: -0.0556,
    l_hip_roll: 0.0524, l_hip_pitch: 0.9698, l_knee: 0.4159, l_ankle_pitch: -0.3299, l_ankle_roll: 0.0074, r_hip_yaw: -0.0321, r_hip_roll: 0.1544, r_hip_pitch: 0.2754, r_knee: 0.8135, r_ankle_pitch: 0.7645,
    r_ankle_roll: -0.0973}
- beat: 2.5
  pose: {head_pan: -0.0521, head_tilt: -0.0348, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.1781, l_elbow: 1.3783, r_shoulder_pitch: 0.8048, r_shoulder_roll: 0.1553, r_elbow: 0.7369, l_hip_yaw: -0.0289,
    l_hip_roll: 0.0527, l_hip_pitch: 0.9648, l_knee: 0.4267, l_ankle_pitch: -0.3173, l_ankle_roll: 0.0079, r_hip_yaw: -0.0058, r_hip_roll: 0.1547, r_hip_pitch: 0.2664, r_knee: 0.7941, r_ankle_pitch: 0.7508,
    r_ankle_roll: -0.0966}
- beat: 2.625
  pose: {head_pan: -0.0559, head_tilt: -0.0383, l_shoulder_pitch: 0.3496, l_shoulder_roll: 0.1688, l_elbow: 1.3791, r_shoulder_pitch: 0.793, r_shoulder_roll: 0.1506, r_elbow: 0.7444, l_hip_yaw: -0.0075,
    l_hip_roll: 0.0546, l_hip_pitch: 0.9543, l_knee: 0.444, l_ankle_pitch: -0.2998, l_ankle_roll: 0.008, r_hip_yaw: 0.0145, r_hip_roll: 0.1563, r_hip_pitch: 0.2431, r_knee: 0.767, r_ankle_pitch: 0.7368,
    r_ankle_roll: -0.096}
- beat: 2.75
  pose: {head_pan: -0.0577, head_tilt: -0.042, l_shoulder_pitch: 0.3536, l_shoulder_roll: 0.1605, l_elbow: 1.3725, r_shoulder_pitch: 0.7938, r_shoulder_roll: 0.1433, r_elbow: 0.7466, l_hip_yaw: 0.0065,
    l_hip_roll: 0.0541, l_hip_pitch: 0.9456, l_knee: 0.4565, l_ankle_pitch: -0.2872, l_ankle_roll: 0.0088, r_hip_yaw: 0.0276, r_hip_roll: 0.1557, r_hip_pitch: 0.2259, r_knee: 0.7507, r_ankle_pitch: 0.7288,
    r_ankle_roll: -0.095}
- beat: 2.875
  pose: {head_pan: -0.0581, head_tilt: -0.0453, l_shoulder_pitch: 0.3603, l_shoulder_roll: 0.1554, l_elbow: 1.3681, r_shoulder_pitch: 0.7974, r_shoulder_roll: 0.1391, r_elbow: 0.7484, l_hip_yaw: 0.0148,
    l_hip_roll: 0.0522, l_hip_pitch: 0.9393, l_knee: 0.4645, l_ankle_pitch: -0.2792, l_ankle_roll: 0.0098, r_hip_yaw: 0.0351, r_hip_roll: 0.1538, r_hip_pitch: 0.2148, r_knee: 0.7422, r_ankle_pitch: 0.7251,
    r_ankle_roll: -0.0938}
- beat: 3
  pose: {head_pan: -0.0579, head_tilt: -0.0476, l_shoulder_pitch: 0.3648, l_shoulder_roll: 0.1532, l_elbow: 1.366, r_shoulder_pitch: 0.8001, r_shoulder_roll: 0.1378, r_elbow: 0.7485, l_hip_yaw: 0.0194,
    l_hip_roll: 0.0506, l_hip_pitch: 0.9353, l_knee: 0.4691, l_ankle_pitch: -0.2744, l_ankle_roll: 0.0105, r_hip_yaw: 0.0394, r_hip_roll: 0.1522, r_hip_pitch: 0.2083, r_knee: 0.7377, r_ankle_pitch: 0.7232,
    r_ankle_roll: -0.093}
- beat: 3.125
  pose: {head_pan: -0.0572, head_tilt: -0.0499, l_shoulder_pitch: 0.3693, l_shoulder_roll: 0.1519, l_elbow: 1.3645, r_shoulder_pitch: 0.803, r_shoulder_roll: 0.1377, r_elbow: 0.7476, l_hip_yaw: 0.0238,
    l_hip_roll: 0.0485, l_hip_pitch: 0.9313, l_knee: 0.4733, l_ankle_pitch: -0.2699, l_ankle_roll: 0.0114, r_hip_yaw: 0.0433, r_hip_roll: 0.1502, r_hip_pitch: 0.2021, r_knee: 0.734, r_ankle_pitch: 0.7218,
    r_ankle_roll: -0.0921}
- beat: 3.25
  pose: {head_pan: -0.0551, head_tilt: -0.0534, l_shoulder_pitch: 0.376, l_shoulder_roll: 0.1513, l_elbow: 1.3637, r_shoulder_pitch: 0.8086, r_shoulder_roll: 0.1391, r_elbow: 0.7443, l_hip_yaw: 0.0304,
    l_hip_roll: 0.0436, l_hip_pitch: 0.9248, l_knee: 0.4787, l_ankle_pitch: -0.2636, l_ankle_roll: 0.0132, r_hip_yaw: 0.0493, r_hip_roll: 0.1453, r_hip_pitch: 0.1939, r_knee: 0.7303, r_ankle_pitch: 0.7207,
    r_ankle_roll: -0.0902}
- beat: 3.375
  pose: {head_pan: -0.0503, head_tilt: -0.0541, l_shoulder_pitch: 0.3835, l_shoulder_roll: 0.15, l_elbow: 1.3677, r_shoulder_pitch: 0.8205, r_shoulder_roll: 0.141, r_elbow: 0.7399, l_hip_yaw: 0.0382, l_hip_roll: 0.0294,
    l_hip_pitch: 0.9176, l_knee: 0.4769, l_ankle_pitch: -0.2613, l_ankle_roll: 0.0184, r_hip_yaw: 0.0568, r_hip_roll: 0.1314, r_hip_pitch: 0.195, r_knee: 0.7383, r_ankle_pitch: 0.7243, r_ankle_roll: -0.0853}
- beat: 3.5
  pose: {head_pan: -0.0458, head_tilt: -0.0463, l_shoulder_pitch: 0.3916, l_shoulder_roll: 0.1399, l_elbow: 1.3744, r_shoulder_pitch: 0.8427, r_shoulder_roll: 0.1385, r_elbow: 0.739, l_hip_yaw: 0.0455,
    l_hip_roll: 0.0019, l_hip_pitch: 0.9198, l_knee: 0.4538, l_ankle_pitch: -0.2755, l_ankle_roll: 0.0287, r_hip_yaw: 0.0654, r_hip_roll: 0.1043, r_hip_pitch: 0.2307, r_knee: 0.7768, r_ankle_pitch: 0.7375,
    r_ankle_roll: -0.0756}
- beat: 3.625
  pose: {head_pan: -0.049, head_tilt: -0.041, l_shoulder_pitch: 0.4052, l_shoulder_roll: 0.1251, l_elbow: 1.3652, r_shoulder_pitch: 0.858, r_shoulder_roll: 0.1271, r_elbow: 0.7405, l_hip_yaw: 0.0462, l_hip_roll: -0.0155,
    l_hip_pitch: 0.9356, l_knee: 0.4258, l_ankle_pitch: -0.2987, l_ankle_roll: 0.0356, r_hip_yaw: 0.0683, r_hip_roll: 0.0872, r_hip_pitch: 0.2821, r_knee: 0.8211, r_ankle_pitch: 0.7507, r_ankle_roll: -0.0694}
- beat: 3.75
  pose: {head_pan: -0.0551, head_tilt: -0.0418, l_shoulder_pitch: 0.4131, l_shoulder_roll: 0.1195, l_elbow: 1.3522, r_shoulder_pitch: 0.8566, r_shoulder_roll: 0.1163, r_elbow: 0.7437, l_hip_yaw: 0.037,
    l_hip_roll: -0.0077, l_hip_pitch: 0.9521, l_knee: 0.413, l_ankle_pitch: -0.314, l_ankle_roll: 0.0331, r_hip_yaw: 0.0606, r_hip_roll: 0.095, r_hip_pitch: 0.3084, r_knee: 0.8366, r_ankle_pitch: 0.7543,
    r_ankle_roll: -0.0723}
- beat: 3.875
  pose: {head_pan: -0.0578, head_tilt: -0.0426, l_shoulder_pitch: 0.4139, l_shoulder_roll: 0.1176, l_elbow: 1.3471, r_shoulder_pitch: 0.8521, r_shoulder_roll: 0.1108, r_elbow: 0.7468, l_hip_yaw: 0.0268,
    l_hip_roll: 0.0027, l_hip_pitch: 0.9606, l_knee: 0.4093, l_ankle_pitch: -0.3208, l_ankle_roll: 0.0294, r_hip_yaw: 0.051, r_hip_roll: 0.1054, r_hip_pitch: 0.315, r_knee: 0.8382, r_ankle_pitch: 0.755,
    r_ankle_roll: -0.0761}
- beat: 4
  pose: {head_pan: -0.0584, head_tilt: -0.0428, l_shoulder_pitch: 0.4127, l_shoulder_roll: 0.116, l_elbow: 1.3458, r_shoulder_pitch: 0.8491, r_shoulder_roll: 0.1079, r_elbow: 0.7497, l_hip_yaw: 0.0193,
    l_hip_roll: 0.0088, l_hip_pitch: 0.9638, l_knee: 0.4086, l_ankle_pitch: -0.3234, l_ankle_roll: 0.0271, r_hip_yaw: 0.0437, r_hip_roll: 0.1115, r_hip_pitch: 0.3149, r_knee: 0.8371, r_ankle_pitch: 0.7555,
    r_ankle_roll: -0.0784}
- beat: 4.125
  pose: {head_pan: -0.0587, head_tilt: -0.0429, l_shoulder_pitch: 0.4109, l_shoulder_roll: 0.1142, l_elbow: 1.345, r_shoulder_pitch: 0.8463, r_shoulder_roll: 0.1054, r_elbow: 0.7528, l_hip_yaw: 0.0115,
    l_hip_roll: 0.0145, l_hip_pitch: 0.9662, l_knee: 0.4084, l_ankle_pitch: -0.3253, l_ankle_roll: 0.025, r_hip_yaw: 0.036, r_hip_roll: 0.1172, r_hip_pitch: 0.3134, r_knee: 0.8356, r_ankle_pitch: 0.7562,
    r_ankle_roll: -0.0806}
- beat: 4.25
  pose: {head_pan: -0.0581, head_tilt: -0.0431, l_shoulder_pitch: 0.4073, l_shoulder_roll: 0.1109, l_elbow: 1.3448, r_shoulder_pitch: 0.8429, r_shoulder_roll: 0.1027, r_elbow: 0.7582, l_hip_yaw: -0.0014,
    l_hip_roll: 0.0215, l_hip_pitch: 0.9673, l_knee: 0.4095, l_ankle_pitch: -0.3267, l_ankle_roll: 0.0223, r_hip_yaw: 0.0229, r_hip_roll: 0.1243, r_hip_pitch: 0.307, r_knee: 0.832, r_ankle_pitch: 0.7579,
    r_ankle_roll: -0.0833}
- beat: 4.375
  pose: {head_pan: -0.0576, head_tilt: -0.0447, l_shoulder_pitch: 0.4035, l_shoulder_roll: 0.1093, l_elbow: 1.3451, r_shoulder_pitch: 0.8412, r_shoulder_roll: 0.1035, r_elbow: 0.7629, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0272, l_hip_pitch: 0.9643, l_knee: 0.4138, l_ankle_pitch: -0.3248, l_ankle_roll: 0.0199, r_hip_yaw: 0.0065, r_hip_roll: 0.1301, r_hip_pitch: 0.2921, r_knee: 0.8248, r_ankle_pitch: 0.7602,
    r_ankle_roll: -0.0857}
- beat: 4.5
  pose: {head_pan: -0.0599, head_tilt: -0.0512, l_shoulder_pitch: 0.4029, l_shoulder_roll: 0.1163, l_elbow: 1.344, r_shoulder_pitch: 0.8397, r_shoulder_roll: 0.1086, r_elbow: 0.7632, l_hip_yaw: -0.0235,
    l_hip_roll: 0.0278, l_hip_pitch: 0.9546, l_knee: 0.4235, l_ankle_pitch: -0.316, l_ankle_roll: 0.0193, r_hip_yaw: -0.0008, r_hip_roll: 0.1308, r_hip_pitch: 0.269, r_knee: 0.8114, r_ankle_pitch: 0.7592,
    r_ankle_roll: -0.0861}
- beat: 4.625
  pose: {head_pan: -0.0639, head_tilt: -0.0614, l_shoulder_pitch: 0.4015, l_shoulder_roll: 0.1191, l_elbow: 1.3347, r_shoulder_pitch: 0.8288, r_shoulder_roll: 0.106, r_elbow: 0.7638, l_hip_yaw: -0.0171,
    l_hip_roll: 0.0229, l_hip_pitch: 0.9419, l_knee: 0.4356, l_ankle_pitch: -0.3029, l_ankle_roll: 0.0212, r_hip_yaw: 0.0043, r_hip_roll: 0.126, r_hip_pitch: 0.2459, r_knee: 0.7959, r_ankle_pitch: 0.755,
    r_ankle_roll: -0.0841}
- beat: 4.75
  pose: {head_pan: -0.0689, head_tilt: -0.0677, l_shoulder_pitch: 0.3972, l_shoulder_roll: 0.1136, l_elbow: 1.319, r_shoulder_pitch: 0.81, r_shoulder_roll: 0.0914, r_elbow: 0.7716, l_hip_yaw: -0.0107, l_hip_roll: 0.0159,
    l_hip_pitch: 0.933, l_knee: 0.4429, l_ankle_pitch: -0.294, l_ankle_roll: 0.0243, r_hip_yaw: 0.01, r_hip_roll: 0.1192, r_hip_pitch: 0.2325, r_knee: 0.788, r_ankle_pitch: 0.753, r_ankle_roll: -0.081}
- beat: 4.875
  pose: {head_pan: -0.0733, head_tilt: -0.0699, l_shoulder_pitch: 0.3938, l_shoulder_roll: 0.1103, l_elbow: 1.3063, r_shoulder_pitch: 0.7944, r_shoulder_roll: 0.0788, r_elbow: 0.7793, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0108, l_hip_pitch: 0.9288, l_knee: 0.4454, l_ankle_pitch: -0.2905, l_ankle_roll: 0.0265, r_hip_yaw: 0.01, r_hip_roll: 0.1143, r_hip_pitch: 0.2265, r_knee: 0.7863, r_ankle_pitch: 0.7539,
    r_ankle_roll: -0.0789}
- beat: 5
  pose: {head_pan: -0.076, head_tilt: -0.0706, l_shoulder_pitch: 0.3919, l_shoulder_roll: 0.1099, l_elbow: 1.2986, r_shoulder_pitch: 0.7849, r_shoulder_roll: 0.0725, r_elbow: 0.7828, l_hip_yaw: -0.0122,
    l_hip_roll: 0.008, l_hip_pitch: 0.9267, l_knee: 0.4462, l_ankle_pitch: -0.2893, l_ankle_roll: 0.0276, r_hip_yaw: 0.0079, r_hip_roll: 0.1116, r_hip_pitch: 0.2235, r_knee: 0.7863, r_ankle_pitch: 0.7553,
    r_ankle_roll: -0.0778}
- beat: 5.125
  pose: {head_pan: -0.0788, head_tilt: -0.071, l_shoulder_pitch: 0.3901, l_shoulder_roll: 0.1106, l_elbow: 1.2911, r_shoulder_pitch: 0.7756, r_shoulder_roll: 0.0677, r_elbow: 0.785, l_hip_yaw: -0.0155,
    l_hip_roll: 0.0055, l_hip_pitch: 0.925, l_knee: 0.4466, l_ankle_pitch: -0.2886, l_ankle_roll: 0.0286, r_hip_yaw: 0.0045, r_hip_roll: 0.1091, r_hip_pitch: 0.2207, r_knee: 0.7869, r_ankle_pitch: 0.7571,
    r_ankle_roll: -0.077}
- beat: 5.25
  pose: {head_pan: -0.0819, head_tilt: -0.0705, l_shoulder_pitch: 0.3863, l_shoulder_roll: 0.1178, l_elbow: 1.2828, r_shoulder_pitch: 0.7642, r_shoulder_roll: 0.0697, r_elbow: 0.7814, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0033, l_hip_pitch: 0.9236, l_knee: 0.4465, l_ankle_pitch: -0.2891, l_ankle_roll: 0.029, r_hip_yaw: -0.0058, r_hip_roll: 0.107, r_hip_pitch: 0.2163, r_knee: 0.7885, r_ankle_pitch: 0.7614,
    r_ankle_roll: -0.0766}
- beat: 5.375
  pose: {head_pan: -0.0828, head_tilt: -0.0683, l_shoulder_pitch: 0.3739, l_shoulder_roll: 0.1393, l_elbow: 1.287, r_shoulder_pitch: 0.7608, r_shoulder_roll: 0.0938, r_elbow: 0.767, l_hip_yaw: -0.0477,
    l_hip_roll: 0.0063, l_hip_pitch: 0.9251, l_knee: 0.4449, l_ankle_pitch: -0.2929, l_ankle_roll: 0.0264, r_hip_yaw: -0.0279, r_hip_roll: 0.11, r_hip_pitch: 0.2109, r_knee: 0.7908, r_ankle_pitch: 0.7683,
    r_ankle_roll: -0.0791}
- beat: 5.5
  pose: {head_pan: -0.0832, head_tilt: -0.0681, l_shoulder_pitch: 0.3507, l_shoulder_roll: 0.1709, l_elbow: 1.3268, r_shoulder_pitch: 0.7926, r_shoulder_roll: 0.1399, r_elbow: 0.7585, l_hip_yaw: -0.0794,
    l_hip_roll: 0.0257, l_hip_pitch: 0.9327, l_knee: 0.4447, l_ankle_pitch: -0.2997, l_ankle_roll: 0.017, r_hip_yaw: -0.0596, r_hip_roll: 0.1285, r_hip_pitch: 0.2032, r_knee: 0.7857, r_ankle_pitch: 0.7722,
    r_ankle_roll: -0.0877}
- beat: 5.625
  pose: {head_pan: -0.0908, head_tilt: -0.0774, l_shoulder_pitch: 0.35, l_shoulder_roll: 0.2006, l_elbow: 1.3903, r_shoulder_pitch: 0.8585, r_shoulder_roll: 0.177, r_elbow: 0.7687, l_hip_yaw: -0.108, l_hip_roll: 0.0596,
    l_hip_pitch: 0.9404, l_knee: 0.4539, l_ankle_pitch: -0.3014, l_ankle_roll: 0.0023, r_hip_yaw: -0.0888, r_hip_roll: 0.1606, r_hip_pitch: 0.1836, r_knee: 0.7636, r_ankle_pitch: 0.7672, r_ankle_roll: -0.1005}
- beat: 5.75
  pose: {head_pan: -0.1003, head_tilt: -0.0896, l_shoulder_pitch: 0.3801, l_shoulder_roll: 0.2234, l_elbow: 1.4449, r_shoulder_pitch: 0.9323, r_shoulder_roll: 0.1935, r_elbow: 0.7848, l_hip_yaw: -0.1243,
    l_hip_roll: 0.0867, l_hip_pitch: 0.9427, l_knee: 0.467, l_ankle_pitch: -0.2975, l_ankle_roll: -0.0092, r_hip_yaw: -0.1061, r_hip_roll: 0.1861, r_hip_pitch: 0.1608, r_knee: 0.7398, r_ankle_pitch: 0.7596,
    r_ankle_roll: -0.1102}
- beat: 5.875
  pose: {head_pan: -0.106, head_tilt: -0.0963, l_shoulder_pitch: 0.4168, l_shoulder_roll: 0.2338, l_elbow: 1.4747, r_shoulder_pitch: 0.9906, r_shoulder_roll: 0.1979, r_elbow: 0.7952, l_hip_yaw: -0.1311,
    l_hip_roll: 0.0996, l_hip_pitch: 0.9421, l_knee: 0.4751, l_ankle_pitch: -0.2943, l_ankle_roll: -0.0147, r_hip_yaw: -0.1136, r_hip_roll: 0.1982, r_hip_pitch: 0.1471, r_knee: 0.7272, r_ankle_pitch: 0.7554,
    r_ankle_roll: -0.1148}
- beat: 6
  pose: {head_pan: -0.1088, head_tilt: -0.0994, l_shoulder_pitch: 0.4437, l_shoulder_roll: 0.238, l_elbow: 1.4898, r_shoulder_pitch: 1.0281, r_shoulder_roll: 0.1992, r_elbow: 0.8005, l_hip_yaw: -0.1341,
    l_hip_roll: 0.1051, l_hip_pitch: 0.9412, l_knee: 0.4792, l_ankle_pitch: -0.2925, l_ankle_roll: -0.0171, r_hip_yaw: -0.1169, r_hip_roll: 0.2034, r_hip_pitch: 0.14, r_knee: 0.7215, r_ankle_pitch: 0.7535,
    r_ankle_roll: -0.1168}
- beat: 6.125
  pose: {head_pan: -0.1106, head_tilt: -0.1016, l_shoulder_pitch: 0.4748, l_shoulder_roll: 0.2402, l_elbow: 1.5022, r_shoulder_pitch: 1.0676, r_shoulder_roll: 0.1997, r_elbow: 0.8045, l_hip_yaw: -0.1358,
    l_hip_roll: 0.1078, l_hip_pitch: 0.9393, l_knee: 0.4826, l_ankle_pitch: -0.2907, l_ankle_roll: -0.0184, r_hip_yaw: -0.119, r_hip_roll: 0.2059, r_hip_pitch: 0.1341, r_knee: 0.7179, r_ankle_pitch: 0.7525,
    r_ankle_roll: -0.1179}
- beat: 6.25
  pose: {head_pan: -0.1124, head_tilt: -0.1044, l_shoulder_pitch: 0.5297, l_shoulder_roll: 0.2439, l_elbow: 1.5216, r_shoulder_pitch: 1.1345, r_shoulder_roll: 0.2, r_elbow: 0.8093, l_hip_yaw: -0.136, l_hip_roll: 0.1076,
    l_hip_pitch: 0.9346, l_knee: 0.4873, l_ankle_pitch: -0.2873, l_ankle_roll: -0.0186, r_hip_yaw: -0.1199, r_hip_roll: 0.2058, r_hip_pitch: 0.1253, r_knee: 0.7147, r_ankle_pitch: 0.7519, r_ankle_roll: -0.1181}
- beat: 6.375
  pose: {head_pan: -0.1124, head_tilt: -0.1075, l_shoulder_pitch: 0.6088, l_shoulder_roll: 0.259, l_elbow: 1.559, r_shoulder_pitch: 1.2342, r_shoulder_roll: 0.2, r_elbow: 0.8154, l_hip_yaw: -0.1268, l_hip_roll: 0.0934,
    l_hip_pitch: 0.9217, l_knee: 0.494, l_ankle_pitch: -0.2786, l_ankle_roll: -0.0135, r_hip_yaw: -0.1117, r_hip_roll: 0.1927, r_hip_pitch: 0.1132, r_knee: 0.7151, r_ankle_pitch: 0.7532, r_ankle_roll: -0.1139}
- beat: 6.5
  pose: {head_pan: -0.1097, head_tilt: -0.1132, l_shoulder_pitch: 0.6745, l_shoulder_roll: 0.2889, l_elbow: 1.6303, r_shoulder_pitch: 1.3413, r_shoulder_roll: 0.2, r_elbow: 0.8331, l_hip_yaw: -0.1019, l_hip_roll: 0.0543,
    l_hip_pitch: 0.897, l_knee: 0.5004, l_ankle_pitch: -0.2631, l_ankle_roll: 0.0016, r_hip_yaw: -0.0881, r_hip_roll: 0.156, r_hip_pitch: 0.1001, r_knee: 0.7241, r_ankle_pitch: 0.7589, r_ankle_roll: -0.1011}
- beat: 6.625
  pose: {head_pan: -0.1033, head_tilt: -0.1222, l_shoulder_pitch: 0.7041, l_shoulder_roll: 0.2965, l_elbow: 1.7013, r_shoulder_pitch: 1.4194, r_shoulder_roll: 0.2, r_elbow: 0.8611, l_hip_yaw: -0.0749, l_hip_roll: 0.0028,
    l_hip_pitch: 0.869, l_knee: 0.5011, l_ankle_pitch: -0.2488, l_ankle_roll: 0.0217, r_hip_yaw: -0.0624, r_hip_roll: 0.1069, r_hip_pitch: 0.092, r_knee: 0.7426, r_ankle_pitch: 0.7703, r_ankle_roll: -0.0831}
- beat: 6.75
  pose: {head_pan: -0.0985, head_tilt: -0.1293, l_shoulder_pitch: 0.7182, l_shoulder_roll: 0.2785, l_elbow: 1.7255, r_shoulder_pitch: 1.4556, r_shoulder_roll: 0.2, r_elbow: 0.8697, l_hip_yaw: -0.0632, l_hip_roll: -0.0272,
    l_hip_pitch: 0.851, l_knee: 0.5044, l_ankle_pitch: -0.2386, l_ankle_roll: 0.0335, r_hip_yaw: -0.0519, r_hip_roll: 0.0777, r_hip_pitch: 0.0811, r_knee: 0.7509, r_ankle_pitch: 0.7781, r_ankle_roll: -0.072}
- beat: 6.875
  pose: {head_pan: -0.0966, head_tilt: -0.1333, l_shoulder_pitch: 0.7206, l_shoulder_roll: 0.2615, l_elbow: 1.726, r_shoulder_pitch: 1.4627, r_shoulder_roll: 0.2, r_elbow: 0.8671, l_hip_yaw: -0.061, l_hip_roll: -0.0364,
    l_hip_pitch: 0.8426, l_knee: 0.5108, l_ankle_pitch: -0.2312, l_ankle_roll: 0.0372, r_hip_yaw: -0.0504, r_hip_roll: 0.0688, r_hip_pitch: 0.069, r_knee: 0.7483, r_ankle_pitch: 0.78, r_ankle_roll: -0.0684}
- beat: 7
  pose: {head_pan: -0.0958, head_tilt: -0.1357, l_shoulder_pitch: 0.7188, l_shoulder_roll: 0.2524, l_elbow: 1.7246, r_shoulder_pitch: 1.4629, r_shoulder_roll: 0.2, r_elbow: 0.8641, l_hip_yaw: -0.0602, l_hip_roll: -0.0388,
    l_hip_pitch: 0.8385, l_knee: 0.5161, l_ankle_pitch: -0.2263, l_ankle_roll: 0.0383, r_hip_yaw: -0.0501, r_hip_roll: 0.0664, r_hip_pitch: 0.0605, r_knee: 0.7442, r_ankle_pitch: 0.7799, r_ankle_roll: -0.0674}
- beat: 7.125
  pose: {head_pan: -0.0952, head_tilt: -0.1381, l_shoulder_pitch: 0.714, l_shoulder_roll: 0.2461, l_elbow: 1.7236, r_shoulder_pitch: 1.4611, r_shoulder_roll: 0.2, r_elbow: 0.8604, l_hip_yaw: -0.0589, l_hip_roll: -0.0388,
    l_hip_pitch: 0.8351, l_knee: 0.5227, l_ankle_pitch: -0.2208, l_ankle_roll: 0.0384, r_hip_yaw: -0.0493, r_hip_roll: 0.0664, r_hip_pitch: 0.0511, r_knee: 0.7379, r_ankle_pitch: 0.7785, r_ankle_roll: -0.0673}
- beat: 7.25
  pose: {head_pan: -0.0943, head_tilt: -0.1419, l_shoulder_pitch: 0.7036, l_shoulder_roll: 0.24, l_elbow: 1.7239, r_shoulder_pitch: 1.4575, r_shoulder_roll: 0.2, r_elbow: 0.8541, l_hip_yaw: -0.0557, l_hip_roll: -0.0357,
    l_hip_pitch: 0.8304, l_knee: 0.5357, l_ankle_pitch: -0.2105, l_ankle_roll: 0.0374, r_hip_yaw: -0.0468, r_hip_roll: 0.0696, r_hip_pitch: 0.0347, r_knee: 0.725, r_ankle_pitch: 0.7746, r_ankle_roll: -0.0682}
- beat: 7.375
  pose: {head_pan: -0.0934, head_tilt: -0.1462, l_shoulder_pitch: 0.6912, l_shoulder_roll: 0.2387, l_elbow: 1.7301, r_shoulder_pitch: 1.4556, r_shoulder_roll: 0.2, r_elbow: 0.8485, l_hip_yaw: -0.0475, l_hip_roll: -0.0254,
    l_hip_pitch: 0.8255, l_knee: 0.5585, l_ankle_pitch: -0.1935, l_ankle_roll: 0.0338, r_hip_yaw: -0.0397, r_hip_roll: 0.0799, r_hip_pitch: 0.01, r_knee: 0.702, r_ankle_pitch: 0.7658, r_ankle_roll: -0.0717}
- beat: 7.5
  pose: {head_pan: -0.093, head_tilt: -0.1483, l_shoulder_pitch: 0.6968, l_shoulder_roll: 0.2408, l_elbow: 1.7397, r_shoulder_pitch: 1.46, r_shoulder_roll: 0.2, r_elbow: 0.8488, l_hip_yaw: -0.0352, l_hip_roll: -0.0109,
    l_hip_pitch: 0.8228, l_knee: 0.5837, l_ankle_pitch: -0.1752, l_ankle_roll: 0.0288, r_hip_yaw: -0.0284, r_hip_roll: 0.0942, r_hip_pitch: -0.0129, r_knee: 0.6781, r_ankle_pitch: 0.7551, r_ankle_roll: -0.0765}
- beat: 7.625
  pose: {head_pan: -0.0937, head_tilt: -0.1469, l_shoulder_pitch: 0.7178, l_shoulder_roll: 0.2466, l_elbow: 1.7481, r_shoulder_pitch: 1.4682, r_shoulder_roll: 0.2, r_elbow: 0.8509, l_hip_yaw: -0.0239, l_hip_roll: -0.0031,
    l_hip_pitch: 0.8208, l_knee: 0.5984, l_ankle_pitch: -0.1641, l_ankle_roll: 0.0262, r_hip_yaw: -0.0177, r_hip_roll: 0.102, r_hip_pitch: -0.0243, r_knee: 0.6658, r_ankle_pitch: 0.7487, r_ankle_roll: -0.0791}
- beat: 7.75
  pose: {head_pan: -0.0943, head_tilt: -0.1445, l_shoulder_pitch: 0.7322, l_shoulder_roll: 0.2478, l_elbow: 1.7563, r_shoulder_pitch: 1.475, r_shoulder_roll: 0.2, r_elbow: 0.8564, l_hip_yaw: -0.0162, l_hip_roll: -0.0073,
    l_hip_pitch: 0.8173, l_knee: 0.5985, l_ankle_pitch: -0.1619, l_ankle_roll: 0.0279, r_hip_yaw: -0.0102, r_hip_roll: 0.0979, r_hip_pitch: -0.0242, r_knee: 0.6671, r_ankle_pitch: 0.7485, r_ankle_roll: -0.0775}
- beat: 7.875
  pose: {head_pan: -0.0942, head_tilt: -0.1437, l_shoulder_pitch: 0.7356, l_shoulder_roll: 0.2467, l_elbow: 1.7616, r_shoulder_pitch: 1.4776, r_shoulder_roll: 0.2, r_elbow: 0.8615, l_hip_yaw: -0.0105, l_hip_roll: -0.0147,
    l_hip_pitch: 0.8137, l_knee: 0.5944, l_ankle_pitch: -0.1624, l_ankle_roll: 0.0308, r_hip_yaw: -0.0045, r_hip_roll: 0.0905, r_hip_pitch: -0.0209, r_knee: 0.6723, r_ankle_pitch: 0.7503, r_ankle_roll: -0.0746}
- beat: 8
  pose: {head_pan: -0.0941, head_tilt: -0.1438, l_shoulder_pitch: 0.7359, l_shoulder_roll: 0.2469, l_elbow: 1.7641, r_shoulder_pitch: 1.4782, r_shoulder_roll: 0.2, r_elbow: 0.864, l_hip_yaw: -0.0065, l_hip_roll: -0.02,
    l_hip_pitch: 0.8115, l_knee: 0.5909, l_ankle_pitch: -0.1632, l_ankle_roll: 0.0328, r_hip_yaw: -0.0004, r_hip_roll: 0.0853, r_hip_pitch: -0.0178, r_knee: 0.6763, r_ankle_pitch: 0.7516, r_ankle_roll: -0.0726}
- beat: 8.125
  pose: {head_pan: -0.0941, head_tilt: -0.1441, l_shoulder_pitch: 0.7366, l_shoulder_roll: 0.2483, l_elbow: 1.7662, r_shoulder_pitch: 1.4787, r_shoulder_roll: 0.2, r_elbow: 0.866, l_hip_yaw: -0.0022, l_hip_roll: -0.0247,
    l_hip_pitch: 0.8096, l_knee: 0.5872, l_ankle_pitch: -0.1644, l_ankle_roll: 0.0346, r_hip_yaw: 0.0039, r_hip_roll: 0.0806, r_hip_pitch: -0.014, r_knee: 0.6805, r_ankle_pitch: 0.7527, r_ankle_roll: -0.0708}
- beat: 8.25
  pose: {head_pan: -0.094, head_tilt: -0.1447, l_shoulder_pitch: 0.7395, l_shoulder_roll: 0.2541, l_elbow: 1.7687, r_shoulder_pitch: 1.4795, r_shoulder_roll: 0.2, r_elbow: 0.8675, l_hip_yaw: 0.0054, l_hip_roll: -0.0304,
    l_hip_pitch: 0.8083, l_knee: 0.5803, l_ankle_pitch: -0.1673, l_ankle_roll: 0.0368, r_hip_yaw: 0.0118, r_hip_roll: 0.0748, r_hip_pitch: -0.0054, r_knee: 0.6874, r_ankle_pitch: 0.7535, r_ankle_roll: -0.0686}
- beat: 8.375
  pose: {head_pan: -0.0944, head_tilt: -0.1466, l_shoulder_pitch: 0.7466, l_shoulder_roll: 0.2691, l_elbow: 1.772, r_shoulder_pitch: 1.4825, r_shoulder_roll: 0.2, r_elbow: 0.8658, l_hip_yaw: 0.0177, l_hip_roll: -0.0314,
    l_hip_pitch: 0.8112, l_knee: 0.57, l_ankle_pitch: -0.1734, l_ankle_roll: 0.0372, r_hip_yaw: 0.0248, r_hip_roll: 0.0736, r_hip_pitch: 0.0118, r_knee: 0.6955, r_ankle_pitch: 0.7516, r_ankle_roll: -0.068}
- beat: 8.5
  pose: {head_pan: -0.0972, head_tilt: -0.1534, l_shoulder_pitch: 0.7457, l_shoulder_roll: 0.2813, l_elbow: 1.7761, r_shoulder_pitch: 1.4883, r_shoulder_roll: 0.2, r_elbow: 0.8616, l_hip_yaw: 0.0331, l_hip_roll: -0.0207,
    l_hip_pitch: 0.8192, l_knee: 0.5658, l_ankle_pitch: -0.1773, l_ankle_roll: 0.0334, r_hip_yaw: 0.0411, r_hip_roll: 0.0838, r_hip_pitch: 0.0279, r_knee: 0.6954, r_ankle_pitch: 0.7438, r_ankle_roll: -0.0714}
- beat: 8.625
  pose: {head_pan: -0.1011, head_tilt: -0.1589, l_shoulder_pitch: 0.7436, l_shoulder_roll: 0.2808, l_elbow: 1.7747, r_shoulder_pitch: 1.4999, r_shoulder_roll: 0.2, r_elbow: 0.8575, l_hip_yaw: 0.0429, l_hip_roll: -0.0065,
    l_hip_pitch: 0.8252, l_knee: 0.5716, l_ankle_pitch: -0.1748, l_ankle_roll: 0.0284, r_hip_yaw: 0.0512, r_hip_roll: 0.0975, r_hip_pitch: 0.0304, r_knee: 0.6866, r_ankle_pitch: 0.7353, r_ankle_roll: -0.076}
- beat: 8.75
  pose: {head_pan: -0.103, head_tilt: -0.1576, l_shoulder_pitch: 0.756, l_shoulder_roll: 0.2798, l_elbow: 1.7701, r_shoulder_pitch: 1.5162, r_shoulder_roll: 0.2, r_elbow: 0.8541, l_hip_yaw: 0.0454, l_hip_roll: 0.0007,
    l_hip_pitch: 0.8279, l_knee: 0.5752, l_ankle_pitch: -0.1734, l_ankle_roll: 0.0258, r_hip_yaw: 0.0537, r_hip_roll: 0.1045, r_hip_pitch: 0.0297, r_knee: 0.6817, r_ankle_pitch: 0.7317, r_ankle_roll: -0.0784}
- beat: 8.875
  pose: {head_pan: -0.1036, head_tilt: -0.1564, l_shoulder_pitch: 0.7664, l_shoulder_roll: 0.2795, l_elbow: 1.7692, r_shoulder_pitch: 1.5264, r_shoulder_roll: 0.2, r_elbow: 0.8541, l_hip_yaw: 0.0467, l_hip_roll: 0.002,
    l_hip_pitch: 0.8283, l_knee: 0.5758, l_ankle_pitch: -0.1731, l_ankle_roll: 0.0253, r_hip_yaw: 0.055, r_hip_roll: 0.1058, r_hip_pitch: 0.0299, r_knee: 0.6808, r_ankle_pitch: 0.7307, r_ankle_roll: -0.0788}
- beat: 9
  pose: {head_pan: -0.1039, head_tilt: -0.1563, l_shoulder_pitch: 0.7707, l_shoulder_roll: 0.2797, l_elbow: 1.7707, r_shoulder_pitch: 1.5307, r_shoulder_roll: 0.2, r_elbow: 0.856, l_hip_yaw: 0.0485, l_hip_roll: 0.0014,
    l_hip_pitch: 0.8277, l_knee: 0.576, l_ankle_pitch: -0.1725, l_ankle_roll: 0.0256, r_hip_yaw: 0.0568, r_hip_roll: 0.1051, r_hip_pitch: 0.0299, r_knee: 0.6809, r_ankle_pitch: 0.7306, r_ankle_roll: -0.0785}
- beat: 9.125
  pose: {head_pan: -0.1041, head_tilt: -0.1566, l_shoulder_pitch: 0.7735, l_shoulder_roll: 0.2802, l_elbow: 1.7734, r_shoulder_pitch: 1.5338, r_shoulder_roll: 0.2, r_elbow: 0.8589, l_hip_yaw: 0.0512, l_hip_roll: -0.0,
    l_hip_pitch: 0.8264, l_knee: 0.5764, l_ankle_pitch: -0.1715, l_ankle_roll: 0.0261, r_hip_yaw: 0.0593, r_hip_roll: 0.1037, r_hip_pitch: 0.0296, r_knee: 0.6811, r_ankle_pitch: 0.7305, r_ankle_roll: -0.0779}
- beat: 9.25
  pose: {head_pan: -0.1045, head_tilt: -0.1583, l_shoulder_pitch: 0.7717, l_shoulder_roll: 0.2818, l_elbow: 1.7814, r_shoulder_pitch: 1.5342, r_shoulder_roll: 0.2, r_elbow: 0.8666, l_hip_yaw: 0.0591, l_hip_roll: -0.0049,
    l_hip_pitch: 0.8221, l_knee: 0.5779, l_ankle_pitch: -0.1678, l_ankle_roll: 0.028, r_hip_yaw: 0.067, r_hip_roll: 0.0986, r_hip_pitch: 0.0278, r_knee: 0.6819, r_ankle_pitch: 0.7307, r_ankle_roll: -0.0758}
- beat: 9.375
  pose: {head_pan: -0.1047, head_tilt: -0.1614, l_shoulder_pitch: 0.7609, l_shoulder_roll: 0.2821, l_elbow: 1.7912, r_shoulder_pitch: 1.5269, r_shoulder_roll: 0.2, r_elbow: 0.8777, l_hip_yaw: 0.0767, l_hip_roll: -0.0169,
    l_hip_pitch: 0.8109, l_knee: 0.5824, l_ankle_pitch: -0.1587, l_ankle_roll: 0.0327, r_hip_yaw: 0.084, r_hip_roll: 0.0862, r_hip_pitch: 0.0218, r_knee: 0.6834, r_ankle_pitch: 0.7316, r_ankle_roll: -0.0706}
- beat: 9.5
  pose: {head_pan: -0.1032, head_tilt: -0.1616, l_shoulder_pitch: 0.7514, l_shoulder_roll: 0.2638, l_elbow: 1.7807, r_shoulder_pitch: 1.5117, r_shoulder_roll: 0.2, r_elbow: 0.8793, l_hip_yaw: 0.0968, l_hip_roll: -0.0392,
    l_hip_pitch: 0.7922, l_knee: 0.5862, l_ankle_pitch: -0.1471, l_ankle_roll: 0.0414, r_hip_yaw: 0.1028, r_hip_roll: 0.0633, r_hip_pitch: 0.0115, r_knee: 0.6894, r_ankle_pitch: 0.7369, r_ankle_roll: -0.0614}
- beat: 9.625
  pose: {head_pan: -0.0997, head_tilt: -0.1585, l_shoulder_pitch: 0.7473, l_shoulder_roll: 0.2317, l_elbow: 1.7573, r_shoulder_pitch: 1.498, r_shoulder_roll: 0.2, r_elbow: 0.8817, l_hip_yaw: 0.1087, l_hip_roll: -0.0665,
    l_hip_pitch: 0.7756, l_knee: 0.5801, l_ankle_pitch: -0.1434, l_ankle_roll: 0.0518, r_hip_yaw: 0.114, r_hip_roll: 0.0355, r_hip_pitch: 0.0093, r_knee: 0.7037, r_ankle_pitch: 0.7463, r_ankle_roll: -0.0504}
- beat: 9.75
  pose: {head_pan: -0.0965, head_tilt: -0.1561, l_shoulder_pitch: 0.7389, l_shoulder_roll: 0.2041, l_elbow: 1.7349, r_shoulder_pitch: 1.482, r_shoulder_roll: 0.2, r_elbow: 0.8826, l_hip_yaw: 0.1137, l_hip_roll: -0.0843,
    l_hip_pitch: 0.7665, l_knee: 0.5736, l_ankle_pitch: -0.1437, l_ankle_roll: 0.0587, r_hip_yaw: 0.1187, r_hip_roll: 0.0174, r_hip_pitch: 0.0109, r_knee: 0.715, r_ankle_pitch: 0.7531, r_ankle_roll: -0.0432}
- beat: 9.875
  pose: {head_pan: -0.0948, head_tilt: -0.1551, l_shoulder_pitch: 0.7255, l_shoulder_roll: 0.1857, l_elbow: 1.719, r_shoulder_pitch: 1.4646, r_shoulder_roll: 0.2, r_elbow: 0.8792, l_hip_yaw: 0.1164, l_hip_roll: -0.0916,
    l_hip_pitch: 0.7628, l_knee: 0.5712, l_ankle_pitch: -0.1435, l_ankle_roll: 0.0615, r_hip_yaw: 0.1213, r_hip_roll: 0.01, r_hip_pitch: 0.0115, r_knee: 0.7194, r_ankle_pitch: 0.7557, r_ankle_roll: -0.0401}
- beat: 10
  pose: {head_pan: -0.094, head_tilt: -0.1545, l_shoulder_pitch: 0.7137, l_shoulder_roll: 0.1746, l_elbow: 1.709, r_shoulder_pitch: 1.4508, r_shoulder_roll: 0.2, r_elbow: 0.8751, l_hip_yaw: 0.1187, l_hip_roll: -0.0943,
    l_hip_pitch: 0.7612, l_knee: 0.5706, l_ankle_pitch: -0.1431, l_ankle_roll: 0.0627, r_hip_yaw: 0.1235, r_hip_roll: 0.0071, r_hip_pitch: 0.0118, r_knee: 0.721, r_ankle_pitch: 0.7565, r_ankle_roll: -0.0388}
- beat: 10.125
  pose: {head_pan: -0.0935, head_tilt: -0.1539, l_shoulder_pitch: 0.6982, l_shoulder_roll: 0.1634, l_elbow: 1.6984, r_shoulder_pitch: 1.434, r_shoulder_roll: 0.2, r_elbow: 0.8688, l_hip_yaw: 0.1217, l_hip_roll: -0.0958,
    l_hip_pitch: 0.76, l_knee: 0.5706, l_ankle_pitch: -0.1423, l_ankle_roll: 0.0634, r_hip_yaw: 0.1265, r_hip_roll: 0.0054, r_hip_pitch: 0.012, r_knee: 0.7216, r_ankle_pitch: 0.7564, r_ankle_roll: -0.038}
- beat: 10.25
  pose: {head_pan: -0.0933, head_tilt: -0.1516, l_shoulder_pitch: 0.6646, l_shoulder_roll: 0.1447, l_elbow: 1.6778, r_shoulder_pitch: 1.3983, r_shoulder_roll: 0.2, r_elbow: 0.8531, l_hip_yaw: 0.1292, l_hip_roll: -0.0957,
    l_hip_pitch: 0.7589, l_knee: 0.5721, l_ankle_pitch: -0.14, l_ankle_roll: 0.0636, r_hip_yaw: 0.1339, r_hip_roll: 0.0051, r_hip_pitch: 0.0125, r_knee: 0.7206, r_ankle_pitch: 0.7547, r_ankle_roll: -0.0373}
- beat: 10.375
  pose: {head_pan: -0.0947, head_tilt: -0.1442, l_shoulder_pitch: 0.599, l_shoulder_roll: 0.1193, l_elbow: 1.6331, r_shoulder_pitch: 1.3238, r_shoulder_roll: 0.1999, r_elbow: 0.8212, l_hip_yaw: 0.1453,
    l_hip_roll: -0.0891, l_hip_pitch: 0.7601, l_knee: 0.5771, l_ankle_pitch: -0.135, l_ankle_roll: 0.0615, r_hip_yaw: 0.1501, r_hip_roll: 0.0107, r_hip_pitch: 0.0144, r_knee: 0.7145, r_ankle_pitch: 0.7479,
    r_ankle_roll: -0.0384}
- beat: 10.5
  pose: {head_pan: -0.0979, head_tilt: -0.1304, l_shoulder_pitch: 0.5205, l_shoulder_roll: 0.0974, l_elbow: 1.5485, r_shoulder_pitch: 1.2046, r_shoulder_roll: 0.1969, r_elbow: 0.7918, l_hip_yaw: 0.1634,
    l_hip_roll: -0.0739, l_hip_pitch: 0.768, l_knee: 0.5831, l_ankle_pitch: -0.1311, l_ankle_roll: 0.0563, r_hip_yaw: 0.1687, r_hip_roll: 0.0247, r_hip_pitch: 0.0211, r_knee: 0.7037, r_ankle_pitch: 0.7363,
    r_ankle_roll: -0.0425}
- beat: 10.625
  pose: {head_pan: -0.0964, head_tilt: -0.1141, l_shoulder_pitch: 0.4705, l_shoulder_roll: 0.0782, l_elbow: 1.4483, r_shoulder_pitch: 1.0822, r_shoulder_roll: 0.1764, r_elbow: 0.7777, l_hip_yaw: 0.1737,
    l_hip_roll: -0.0624, l_hip_pitch: 0.781, l_knee: 0.5794, l_ankle_pitch: -0.1357, l_ankle_roll: 0.0528, r_hip_yaw: 0.1801, r_hip_roll: 0.0354, r_hip_pitch: 0.0384, r_knee: 0.6995, r_ankle_pitch: 0.7269,
    r_ankle_roll: -0.0453}
- beat: 10.75
  pose: {head_pan: -0.0915, head_tilt: -0.1041, l_shoulder_pitch: 0.4437, l_shoulder_roll: 0.0587, l_elbow: 1.3823, r_shoulder_pitch: 1.0026, r_shoulder_roll: 0.1498, r_elbow: 0.7687, l_hip_yaw: 0.183,
    l_hip_roll: -0.0615, l_hip_pitch: 0.7916, l_knee: 0.5679, l_ankle_pitch: -0.1445, l_ankle_roll: 0.0531, r_hip_yaw: 0.1906, r_hip_roll: 0.0354, r_hip_pitch: 0.0613, r_knee: 0.7042, r_ankle_pitch: 0.7221,
    r_ankle_roll: -0.0441}
- beat: 10.875
  pose: {head_pan: -0.0884, head_tilt: -0.1011, l_shoulder_pitch: 0.4298, l_shoulder_roll: 0.0488, l_elbow: 1.3477, r_shoulder_pitch: 0.9614, r_shoulder_roll: 0.1359, r_elbow: 0.7621, l_hip_yaw: 0.1901,
    l_hip_roll: -0.0638, l_hip_pitch: 0.7978, l_knee: 0.5587, l_ankle_pitch: -0.1509, l_ankle_roll: 0.0543, r_hip_yaw: 0.1986, r_hip_roll: 0.0325, r_hip_pitch: 0.0779, r_knee: 0.7098, r_ankle_pitch: 0.72,
    r_ankle_roll: -0.0423}
- beat: 11
  pose: {head_pan: -0.0867, head_tilt: -0.1001, l_shoulder_pitch: 0.4234, l_shoulder_roll: 0.0452, l_elbow: 1.328, r_shoulder_pitch: 0.9394, r_shoulder_roll: 0.1295, r_elbow: 0.757, l_hip_yaw: 0.1942, l_hip_roll: -0.0654,
    l_hip_pitch: 0.8015, l_knee: 0.5529, l_ankle_pitch: -0.1549, l_ankle_roll: 0.055, r_hip_yaw: 0.2032, r_hip_roll: 0.0304, r_hip_pitch: 0.0882, r_knee: 0.7136, r_ankle_pitch: 0.7189, r_ankle_roll: -0.0413}
- beat: 11.125
  pose: {head_pan: -0.0852, head_tilt: -0.0991, l_shoulder_pitch: 0.4205, l_shoulder_roll: 0.0459, l_elbow: 1.3086, r_shoulder_pitch: 0.9202, r_shoulder_roll: 0.1268, r_elbow: 0.7488, l_hip_yaw: 0.1978,
    l_hip_roll: -0.0667, l_hip_pitch: 0.8058, l_knee: 0.5466, l_ankle_pitch: -0.1596, l_ankle_roll: 0.0554, r_hip_yaw: 0.2073, r_hip_roll: 0.0287, r_hip_pitch: 0.0994, r_knee: 0.7179, r_ankle_pitch: 0.7179,
    r_ankle_roll: -0.0405}
- beat: 11.25
  pose: {head_pan: -0.0826, head_tilt: -0.0966, l_shoulder_pitch: 0.4189, l_shoulder_roll: 0.0528, l_elbow: 1.2768, r_shoulder_pitch: 0.8912, r_shoulder_roll: 0.1272, r_elbow: 0.73, l_hip_yaw: 0.2025, l_hip_roll: -0.0679,
    l_hip_pitch: 0.8143, l_knee: 0.5353, l_ankle_pitch: -0.1687, l_ankle_roll: 0.0556, r_hip_yaw: 0.213, r_hip_roll: 0.027, r_hip_pitch: 0.1195, r_knee: 0.7256, r_ankle_pitch: 0.7162, r_ankle_roll: -0.0399}
- beat: 11.375
  pose: {head_pan: -0.0799, head_tilt: -0.0907, l_shoulder_pitch: 0.4207, l_shoulder_roll: 0.0754, l_elbow: 1.2334, r_shoulder_pitch: 0.854, r_shoulder_roll: 0.1404, r_elbow: 0.6894, l_hip_yaw: 0.2047,
    l_hip_roll: -0.0654, l_hip_pitch: 0.8306, l_knee: 0.5179, l_ankle_pitch: -0.1845, l_ankle_roll: 0.0539, r_hip_yaw: 0.2169, r_hip_roll: 0.0291, r_hip_pitch: 0.1513, r_knee: 0.7367, r_ankle_pitch: 0.7133,
    r_ankle_roll: -0.0413}
- beat: 11.5
  pose: {head_pan: -0.0818, head_tilt: -0.0879, l_shoulder_pitch: 0.4155, l_shoulder_roll: 0.0971, l_elbow: 1.1914, r_shoulder_pitch: 0.8076, r_shoulder_roll: 0.1502, r_elbow: 0.6566, l_hip_yaw: 0.1966,
    l_hip_roll: -0.0548, l_hip_pitch: 0.8497, l_knee: 0.5053, l_ankle_pitch: -0.1994, l_ankle_roll: 0.0496, r_hip_yaw: 0.2105, r_hip_roll: 0.0401, r_hip_pitch: 0.1761, r_knee: 0.7411, r_ankle_pitch: 0.7098,
    r_ankle_roll: -0.0463}
- beat: 11.625
  pose: {head_pan: -0.0885, head_tilt: -0.0875, l_shoulder_pitch: 0.3988, l_shoulder_roll: 0.1018, l_elbow: 1.1752, r_shoulder_pitch: 0.7678, r_shoulder_roll: 0.1416, r_elbow: 0.6652, l_hip_yaw: 0.1835,
    l_hip_roll: -0.0389, l_hip_pitch: 0.8656, l_knee: 0.5013, l_ankle_pitch: -0.2084, l_ankle_roll: 0.0441, r_hip_yaw: 0.1985, r_hip_roll: 0.0568, r_hip_pitch: 0.1864, r_knee: 0.7359, r_ankle_pitch: 0.7054,
    r_ankle_roll: -0.0528}
- beat: 11.75
  pose: {head_pan: -0.0934, head_tilt: -0.0859, l_shoulder_pitch: 0.3981, l_shoulder_roll: 0.0985, l_elbow: 1.1725, r_shoulder_pitch: 0.7589, r_shoulder_roll: 0.1341, r_elbow: 0.6763, l_hip_yaw: 0.1719,
    l_hip_roll: -0.0263, l_hip_pitch: 0.8795, l_knee: 0.4947, l_ankle_pitch: -0.2188, l_ankle_roll: 0.04, r_hip_yaw: 0.1881, r_hip_roll: 0.0701, r_hip_pitch: 0.199, r_knee: 0.7355, r_ankle_pitch: 0.7028,
    r_ankle_roll: -0.0577}
- beat: 11.875
  pose: {head_pan: -0.0957, head_tilt: -0.0848, l_shoulder_pitch: 0.4071, l_shoulder_roll: 0.0906, l_elbow: 1.1705, r_shoulder_pitch: 0.7644, r_shoulder_roll: 0.1294, r_elbow: 0.6804, l_hip_yaw: 0.1621,
    l_hip_roll: -0.0201, l_hip_pitch: 0.8886, l_knee: 0.4875, l_ankle_pitch: -0.228, l_ankle_roll: 0.0382, r_hip_yaw: 0.1791, r_hip_roll: 0.0768, r_hip_pitch: 0.2099, r_knee: 0.7397, r_ankle_pitch: 0.7033,
    r_ankle_roll: -0.0602}
- beat: 12
  pose: {head_pan: -0.0969, head_tilt: -0.0842, l_shoulder_pitch: 0.4142, l_shoulder_roll: 0.0835, l_elbow: 1.1692, r_shoulder_pitch: 0.7705, r_shoulder_roll: 0.1262, r_elbow: 0.6822, l_hip_yaw: 0.1551,
    l_hip_roll: -0.0177, l_hip_pitch: 0.8935, l_knee: 0.4828, l_ankle_pitch: -0.2338, l_ankle_roll: 0.0376, r_hip_yaw: 0.1725, r_hip_roll: 0.0797, r_hip_pitch: 0.2164, r_knee: 0.7436, r_ankle_pitch: 0.7047,
    r_ankle_roll: -0.0613}
- beat: 12.125
  pose: {head_pan: -0.0982, head_tilt: -0.0836, l_shoulder_pitch: 0.4216, l_shoulder_roll: 0.0756, l_elbow: 1.168, r_shoulder_pitch: 0.7777, r_shoulder_roll: 0.123, r_elbow: 0.6836, l_hip_yaw: 0.1473, l_hip_roll: -0.0162,
    l_hip_pitch: 0.8976, l_knee: 0.4782, l_ankle_pitch: -0.2392, l_ankle_roll: 0.0373, r_hip_yaw: 0.1652, r_hip_roll: 0.0816, r_hip_pitch: 0.2219, r_knee: 0.748, r_ankle_pitch: 0.7068, r_ankle_roll: -0.0621}
- beat: 12.25
  pose: {head_pan: -0.1004, head_tilt: -0.0823, l_shoulder_pitch: 0.434, l_shoulder_roll: 0.0614, l_elbow: 1.1657, r_shoulder_pitch: 0.7914, r_shoulder_roll: 0.1176, r_elbow: 0.685, l_hip_yaw: 0.1328, l_hip_roll: -0.016,
    l_hip_pitch: 0.902, l_knee: 0.4713, l_ankle_pitch: -0.2472, l_ankle_roll: 0.0377, r_hip_yaw: 0.1511, r_hip_roll: 0.0827, r_hip_pitch: 0.2283, r_knee: 0.7563, r_ankle_pitch: 0.7121, r_ankle_roll: -0.0627}
- beat: 12.375
  pose: {head_pan: -0.1026, head_tilt: -0.0809, l_shoulder_pitch: 0.4511, l_shoulder_roll: 0.0441, l_elbow: 1.1614, r_shoulder_pitch: 0.8121, r_shoulder_roll: 0.1115, r_elbow: 0.6837, l_hip_yaw: 0.1071,
    l_hip_roll: -0.0221, l_hip_pitch: 0.9015, l_knee: 0.4644, l_ankle_pitch: -0.255, l_ankle_roll: 0.0403, r_hip_yaw: 0.1256, r_hip_roll: 0.0782, r_hip_pitch: 0.2281, r_knee: 0.7698, r_ankle_pitch: 0.7243,
    r_ankle_roll: -0.0617}
- beat: 12.5
  pose: {head_pan: -0.1006, head_tilt: -0.083, l_shoulder_pitch: 0.4632, l_shoulder_roll: 0.0384, l_elbow: 1.1597, r_shoulder_pitch: 0.8301, r_shoulder_roll: 0.1106, r_elbow: 0.6831, l_hip_yaw: 0.0717,
    l_hip_roll: -0.0374, l_hip_pitch: 0.8928, l_knee: 0.4603, l_ankle_pitch: -0.259, l_ankle_roll: 0.0456, r_hip_yaw: 0.0896, r_hip_roll: 0.0649, r_hip_pitch: 0.2158, r_knee: 0.786, r_ankle_pitch: 0.7437,
    r_ankle_roll: -0.0583}
- beat: 12.625
  pose: {head_pan: -0.0976, head_tilt: -0.0894, l_shoulder_pitch: 0.4615, l_shoulder_roll: 0.0374, l_elbow: 1.1633, r_shoulder_pitch: 0.8378, r_shoulder_roll: 0.1094, r_elbow: 0.6921, l_hip_yaw: 0.0287,
    l_hip_roll: -0.0468, l_hip_pitch: 0.8859, l_knee: 0.459, l_ankle_pitch: -0.2627, l_ankle_roll: 0.0483, r_hip_yaw: 0.0459, r_hip_roll: 0.057, r_hip_pitch: 0.1978, r_knee: 0.796, r_ankle_pitch: 0.7624,
    r_ankle_roll: -0.0569}
- beat: 12.75
  pose: {head_pan: -0.0976, head_tilt: -0.0919, l_shoulder_pitch: 0.4505, l_shoulder_roll: 0.0314, l_elbow: 1.1685, r_shoulder_pitch: 0.835, r_shoulder_roll: 0.1072, r_elbow: 0.7, l_hip_yaw: -0.014, l_hip_roll: -0.04,
    l_hip_pitch: 0.8863, l_knee: 0.4616, l_ankle_pitch: -0.2664, l_ankle_roll: 0.0452, r_hip_yaw: 0.0027, r_hip_roll: 0.0645, r_hip_pitch: 0.1785, r_knee: 0.7926, r_ankle_pitch: 0.7726, r_ankle_roll: -0.0605}
- beat: 12.875
  pose: {head_pan: -0.0975, head_tilt: -0.0916, l_shoulder_pitch: 0.4374, l_shoulder_roll: 0.0297, l_elbow: 1.1771, r_shoulder_pitch: 0.8304, r_shoulder_roll: 0.1095, r_elbow: 0.7022, l_hip_yaw: -0.0419,
    l_hip_roll: -0.0299, l_hip_pitch: 0.8884, l_knee: 0.4653, l_ankle_pitch: -0.2681, l_ankle_roll: 0.041, r_hip_yaw: -0.0256, r_hip_roll: 0.0746, r_hip_pitch: 0.164, r_knee: 0.7849, r_ankle_pitch: 0.7762,
    r_ankle_roll: -0.0647}
- beat: 13
  pose: {head_pan: -0.0971, head_tilt: -0.0909, l_shoulder_pitch: 0.4277, l_shoulder_roll: 0.0311, l_elbow: 1.1852, r_shoulder_pitch: 0.8278, r_shoulder_roll: 0.1127, r_elbow: 0.7029, l_hip_yaw: -0.0576,
    l_hip_roll: -0.0224, l_hip_pitch: 0.8902, l_knee: 0.4681, l_ankle_pitch: -0.2688, l_ankle_roll: 0.0378, r_hip_yaw: -0.0414, r_hip_roll: 0.0819, r_hip_pitch: 0.1552, r_knee: 0.7787, r_ankle_pitch: 0.7773,
    r_ankle_roll: -0.0677}
- beat: 13.125
  pose: {head_pan: -0.0966, head_tilt: -0.0899, l_shoulder_pitch: 0.4179, l_shoulder_roll: 0.0335, l_elbow: 1.1943, r_shoulder_pitch: 0.8258, r_shoulder_roll: 0.1166, r_elbow: 0.7036, l_hip_yaw: -0.0725,
    l_hip_roll: -0.0144, l_hip_pitch: 0.8922, l_knee: 0.471, l_ankle_pitch: -0.2694, l_ankle_roll: 0.0345, r_hip_yaw: -0.0566, r_hip_roll: 0.0896, r_hip_pitch: 0.1467, r_knee: 0.7723, r_ankle_pitch: 0.7779,
    r_ankle_roll: -0.0707}
- beat: 13.25
  pose: {head_pan: -0.0952, head_tilt: -0.0877, l_shoulder_pitch: 0.4043, l_shoulder_roll: 0.0398, l_elbow: 1.2106, r_shoulder_pitch: 0.8255, r_shoulder_roll: 0.1244, r_elbow: 0.7049, l_hip_yaw: -0.0953,
    l_hip_roll: -0.0004, l_hip_pitch: 0.8961, l_knee: 0.4754, l_ankle_pitch: -0.2708, l_ankle_roll: 0.0285, r_hip_yaw: -0.0796, r_hip_roll: 0.1029, r_hip_pitch: 0.1343, r_knee: 0.7618, r_ankle_pitch: 0.7782,
    r_ankle_roll: -0.076}
- beat: 13.375
  pose: {head_pan: -0.0927, head_tilt: -0.0843, l_shoulder_pitch: 0.3959, l_shoulder_roll: 0.0487, l_elbow: 1.2304, r_shoulder_pitch: 0.8314, r_shoulder_roll: 0.1365, r_elbow: 0.7033, l_hip_yaw: -0.125,
    l_hip_roll: 0.0206, l_hip_pitch: 0.9037, l_knee: 0.4792, l_ankle_pitch: -0.2748, l_ankle_roll: 0.0195, r_hip_yaw: -0.1095, r_hip_roll: 0.1226, r_hip_pitch: 0.1222, r_knee: 0.7495, r_ankle_pitch: 0.7782,
    r_ankle_roll: -0.0837}
- beat: 13.5
  pose: {head_pan: -0.0904, head_tilt: -0.083, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.0505, l_elbow: 1.2402, r_shoulder_pitch: 0.8412, r_shoulder_roll: 0.1454, r_elbow: 0.6911, l_hip_yaw: -0.15, l_hip_roll: 0.0421,
    l_hip_pitch: 0.9128, l_knee: 0.4807, l_ankle_pitch: -0.2804, l_ankle_roll: 0.0105, r_hip_yaw: -0.1346, r_hip_roll: 0.1425, r_hip_pitch: 0.1159, r_knee: 0.7404, r_ankle_pitch: 0.7775, r_ankle_roll: -0.0911}
- beat: 13.625
  pose: {head_pan: -0.0894, head_tilt: -0.0836, l_shoulder_pitch: 0.405, l_shoulder_roll: 0.0474, l_elbow: 1.2376, r_shoulder_pitch: 0.8464, r_shoulder_roll: 0.1439, r_elbow: 0.678, l_hip_yaw: -0.1625,
    l_hip_roll: 0.0627, l_hip_pitch: 0.9195, l_knee: 0.4877, l_ankle_pitch: -0.2803, l_ankle_roll: 0.0025, r_hip_yaw: -0.1472, r_hip_roll: 0.1618, r_hip_pitch: 0.1068, r_knee: 0.7258, r_ankle_pitch: 0.7722,
    r_ankle_roll: -0.0977}
- beat: 13.75
  pose: {head_pan: -0.0891, head_tilt: -0.084, l_shoulder_pitch: 0.4093, l_shoulder_roll: 0.046, l_elbow: 1.2311, r_shoulder_pitch: 0.8436, r_shoulder_roll: 0.1394, r_elbow: 0.676, l_hip_yaw: -0.1636, l_hip_roll: 0.0829,
    l_hip_pitch: 0.9251, l_knee: 0.4982, l_ankle_pitch: -0.2762, l_ankle_roll: -0.0048, r_hip_yaw: -0.1485, r_hip_roll: 0.1809, r_hip_pitch: 0.0975, r_knee: 0.7076, r_ankle_pitch: 0.7628, r_ankle_roll: -0.104}
- beat: 13.875
  pose: {head_pan: -0.0885, head_tilt: -0.0847, l_shoulder_pitch: 0.4091, l_shoulder_roll: 0.0464, l_elbow: 1.2275, r_shoulder_pitch: 0.8386, r_shoulder_roll: 0.1383, r_elbow: 0.6746, l_hip_yaw: -0.1591,
    l_hip_roll: 0.0945, l_hip_pitch: 0.9284, l_knee: 0.5055, l_ankle_pitch: -0.2724, l_ankle_roll: -0.0089, r_hip_yaw: -0.1441, r_hip_roll: 0.1922, r_hip_pitch: 0.0928, r_knee: 0.6958, r_ankle_pitch: 0.7557,
    r_ankle_roll: -0.1077}
- beat: 14
  pose: {head_pan: -0.0879, head_tilt: -0.0852, l_shoulder_pitch: 0.4081, l_shoulder_roll: 0.0475, l_elbow: 1.2255, r_shoulder_pitch: 0.8354, r_shoulder_roll: 0.1388, r_elbow: 0.6726, l_hip_yaw: -0.1542,
    l_hip_roll: 0.0997, l_hip_pitch: 0.9299, l_knee: 0.5092, l_ankle_pitch: -0.27, l_ankle_roll: -0.0106, r_hip_yaw: -0.1392, r_hip_roll: 0.1973, r_hip_pitch: 0.0913, r_knee: 0.6899, r_ankle_pitch: 0.7515,
    r_ankle_roll: -0.1093}
- beat: 14.125
  pose: {head_pan: -0.087, head_tilt: -0.0856, l_shoulder_pitch: 0.4069, l_shoulder_roll: 0.0492, l_elbow: 1.2236, r_shoulder_pitch: 0.8323, r_shoulder_roll: 0.14, r_elbow: 0.67, l_hip_yaw: -0.1479, l_hip_roll: 0.1037,
    l_hip_pitch: 0.931, l_knee: 0.5124, l_ankle_pitch: -0.2676, l_ankle_roll: -0.0119, r_hip_yaw: -0.1328, r_hip_roll: 0.2013, r_hip_pitch: 0.0908, r_knee: 0.685, r_ankle_pitch: 0.7474, r_ankle_roll: -0.1107}
- beat: 14.25
  pose: {head_pan: -0.0847, head_tilt: -0.0851, l_shoulder_pitch: 0.4056, l_shoulder_roll: 0.0533, l_elbow: 1.2204, r_shoulder_pitch: 0.8283, r_shoulder_roll: 0.1426, r_elbow: 0.6666, l_hip_yaw: -0.1325,
    l_hip_roll: 0.105, l_hip_pitch: 0.9315, l_knee: 0.5144, l_ankle_pitch: -0.2646, l_ankle_roll: -0.0119, r_hip_yaw: -0.1172, r_hip_roll: 0.2031, r_hip_pitch: 0.0945, r_knee: 0.6815, r_ankle_pitch: 0.7418,
    r_ankle_roll: -0.1112}
- beat: 14.375
  pose: {head_pan: -0.0792, head_tilt: -0.0812, l_shoulder_pitch: 0.4042, l_shoulder_roll: 0.0576, l_elbow: 1.2144, r_shoulder_pitch: 0.8217, r_shoulder_roll: 0.1418, r_elbow: 0.6698, l_hip_yaw: -0.1018,
    l_hip_roll: 0.0961, l_hip_pitch: 0.9289, l_knee: 0.512, l_ankle_pitch: -0.2613, l_ankle_roll: -0.0076, r_hip_yaw: -0.086, r_hip_roll: 0.1955, r_hip_pitch: 0.107, r_knee: 0.685, r_ankle_pitch: 0.7359,
    r_ankle_roll: -0.1083}
- beat: 14.5
  pose: {head_pan: -0.0697, head_tilt: -0.0736, l_shoulder_pitch: 0.397, l_shoulder_roll: 0.0524, l_elbow: 1.2035, r_shoulder_pitch: 0.8104, r_shoulder_roll: 0.1274, r_elbow: 0.6859, l_hip_yaw: -0.0615,
    l_hip_roll: 0.073, l_hip_pitch: 0.9193, l_knee: 0.5095, l_ankle_pitch: -0.2541, l_ankle_roll: 0.0025, r_hip_yaw: -0.0454, r_hip_roll: 0.1743, r_hip_pitch: 0.1192, r_knee: 0.6938, r_ankle_pitch: 0.7323,
    r_ankle_roll: -0.1}
- beat: 14.625
  pose: {head_pan: -0.0622, head_tilt: -0.0659, l_shoulder_pitch: 0.3937, l_shoulder_roll: 0.0486, l_elbow: 1.1979, r_shoulder_pitch: 0.812, r_shoulder_roll: 0.119, r_elbow: 0.6947, l_hip_yaw: -0.0234,
    l_hip_roll: 0.0521, l_hip_pitch: 0.9089, l_knee: 0.5096, l_ankle_pitch: -0.2455, l_ankle_roll: 0.0114, r_hip_yaw: -0.0074, r_hip_roll: 0.1545, r_hip_pitch: 0.1271, r_knee: 0.7001, r_ankle_pitch: 0.7285,
    r_ankle_roll: -0.0922}
- beat: 14.75
  pose: {head_pan: -0.0608, head_tilt: -0.058, l_shoulder_pitch: 0.4042, l_shoulder_roll: 0.0543, l_elbow: 1.2028, r_shoulder_pitch: 0.825, r_shoulder_roll: 0.1218, r_elbow: 0.6972, l_hip_yaw: 0.0029, l_hip_roll: 0.0425,
    l_hip_pitch: 0.9052, l_knee: 0.5067, l_ankle_pitch: -0.243, l_ankle_roll: 0.0152, r_hip_yaw: 0.0191, r_hip_roll: 0.145, r_hip_pitch: 0.138, r_knee: 0.7059, r_ankle_pitch: 0.7249, r_ankle_roll: -0.0885}
- beat: 14.875
  pose: {head_pan: -0.0618, head_tilt: -0.0522, l_shoulder_pitch: 0.4139, l_shoulder_roll: 0.0594, l_elbow: 1.2086, r_shoulder_pitch: 0.8352, r_shoulder_roll: 0.1256, r_elbow: 0.6977, l_hip_yaw: 0.0167,
    l_hip_roll: 0.039, l_hip_pitch: 0.9046, l_knee: 0.504, l_ankle_pitch: -0.243, l_ankle_roll: 0.0166, r_hip_yaw: 0.0331, r_hip_roll: 0.1414, r_hip_pitch: 0.1459, r_knee: 0.7095, r_ankle_pitch: 0.7226,
    r_ankle_roll: -0.0871}
- beat: 15
  pose: {head_pan: -0.0626, head_tilt: -0.0488, l_shoulder_pitch: 0.419, l_shoulder_roll: 0.0618, l_elbow: 1.2121, r_shoulder_pitch: 0.8409, r_shoulder_roll: 0.128, r_elbow: 0.6973, l_hip_yaw: 0.0241, l_hip_roll: 0.0371,
    l_hip_pitch: 0.9042, l_knee: 0.5027, l_ankle_pitch: -0.2429, l_ankle_roll: 0.0173, r_hip_yaw: 0.0406, r_hip_roll: 0.1394, r_hip_pitch: 0.15, r_knee: 0.7114, r_ankle_pitch: 0.7214, r_ankle_roll: -0.0864}
- beat: 15.125
  pose: {head_pan: -0.0634, head_tilt: -0.0458, l_shoulder_pitch: 0.422, l_shoulder_roll: 0.0629, l_elbow: 1.2151, r_shoulder_pitch: 0.8451, r_shoulder_roll: 0.1305, r_elbow: 0.6957, l_hip_yaw: 0.0308,
    l_hip_roll: 0.0346, l_hip_pitch: 0.9031, l_knee: 0.5022, l_ankle_pitch: -0.2421, l_ankle_roll: 0.0182, r_hip_yaw: 0.0473, r_hip_roll: 0.1369, r_hip_pitch: 0.1524, r_knee: 0.7128, r_ankle_pitch: 0.7206,
    r_ankle_roll: -0.0854}
- beat: 15.25
  pose: {head_pan: -0.064, head_tilt: -0.0418, l_shoulder_pitch: 0.4227, l_shoulder_roll: 0.0629, l_elbow: 1.2194, r_shoulder_pitch: 0.8489, r_shoulder_roll: 0.1343, r_elbow: 0.6921, l_hip_yaw: 0.0414,
    l_hip_roll: 0.0287, l_hip_pitch: 0.8995, l_knee: 0.5027, l_ankle_pitch: -0.2391, l_ankle_roll: 0.0204, r_hip_yaw: 0.0578, r_hip_roll: 0.1308, r_hip_pitch: 0.1536, r_knee: 0.7145, r_ankle_pitch: 0.7198,
    r_ankle_roll: -0.083}
- beat: 15.375
  pose: {head_pan: -0.0624, head_tilt: -0.0387, l_shoulder_pitch: 0.4122, l_shoulder_roll: 0.0591, l_elbow: 1.2225, r_shoulder_pitch: 0.8423, r_shoulder_roll: 0.1367, r_elbow: 0.6893, l_hip_yaw: 0.056,
    l_hip_roll: 0.0138, l_hip_pitch: 0.8888, l_knee: 0.5067, l_ankle_pitch: -0.2306, l_ankle_roll: 0.0259, r_hip_yaw: 0.0717, r_hip_roll: 0.116, r_hip_pitch: 0.1477, r_knee: 0.7163, r_ankle_pitch: 0.7211,
    r_ankle_roll: -0.0774}
- beat: 15.5
  pose: {head_pan: -0.0574, head_tilt: -0.0417, l_shoulder_pitch: 0.3966, l_shoulder_roll: 0.0483, l_elbow: 1.212, r_shoulder_pitch: 0.818, r_shoulder_roll: 0.1263, r_elbow: 0.6962, l_hip_yaw: 0.0635, l_hip_roll: -0.0082,
    l_hip_pitch: 0.873, l_knee: 0.5118, l_ankle_pitch: -0.22, l_ankle_roll: 0.0343, r_hip_yaw: 0.0781, r_hip_roll: 0.0943, r_hip_pitch: 0.1345, r_knee: 0.7199, r_ankle_pitch: 0.7272, r_ankle_roll: -0.0693}
- beat: 15.625
  pose: {head_pan: -0.0512, head_tilt: -0.0475, l_shoulder_pitch: 0.3926, l_shoulder_roll: 0.0308, l_elbow: 1.1869, r_shoulder_pitch: 0.7886, r_shoulder_roll: 0.1033, r_elbow: 0.7066, l_hip_yaw: 0.0509,
    l_hip_roll: -0.0219, l_hip_pitch: 0.862, l_knee: 0.5171, l_ankle_pitch: -0.2138, l_ankle_roll: 0.0398, r_hip_yaw: 0.0645, r_hip_roll: 0.0813, r_hip_pitch: 0.1165, r_knee: 0.7208, r_ankle_pitch: 0.7358,
    r_ankle_roll: -0.0644}
- beat: 15.75
  pose: {head_pan: -0.0453, head_tilt: -0.0492, l_shoulder_pitch: 0.3873, l_shoulder_roll: 0.024, l_elbow: 1.1762, r_shoulder_pitch: 0.769, r_shoulder_roll: 0.0925, r_elbow: 0.7098, l_hip_yaw: 0.0353, l_hip_roll: -0.0244,
    l_hip_pitch: 0.8571, l_knee: 0.5237, l_ankle_pitch: -0.2094, l_ankle_roll: 0.0408, r_hip_yaw: 0.0482, r_hip_roll: 0.0795, r_hip_pitch: 0.0999, r_knee: 0.716, r_ankle_pitch: 0.7404, r_ankle_roll: -0.0638}
- beat: 15.875
  pose: {head_pan: -0.0417, head_tilt: -0.0486, l_shoulder_pitch: 0.3802, l_shoulder_roll: 0.0261, l_elbow: 1.1784, r_shoulder_pitch: 0.7608, r_shoulder_roll: 0.0929, r_elbow: 0.7101, l_hip_yaw: 0.0286,
    l_hip_roll: -0.0239, l_hip_pitch: 0.8552, l_knee: 0.5279, l_ankle_pitch: -0.2067, l_ankle_roll: 0.0405, r_hip_yaw: 0.0412, r_hip_roll: 0.0801, r_hip_pitch: 0.0914, r_knee: 0.7121, r_ankle_pitch: 0.7416,
    r_ankle_roll: -0.0643}
- beat: 16
  pose: {head_pan: -0.0399, head_tilt: -0.0481, l_shoulder_pitch: 0.376, l_shoulder_roll: 0.0284, l_elbow: 1.1812, r_shoulder_pitch: 0.7576, r_shoulder_roll: 0.0944, r_elbow: 0.7101, l_hip_yaw: 0.0261,
    l_hip_roll: -0.0235, l_hip_pitch: 0.8545, l_knee: 0.5298, l_ankle_pitch: -0.2055, l_ankle_roll: 0.0402, r_hip_yaw: 0.0385, r_hip_roll: 0.0806, r_hip_pitch: 0.0878, r_knee: 0.7103, r_ankle_pitch: 0.742,
    r_ankle_roll: -0.0646}
