# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_133_136
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 133-136, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0152, head_tilt: -0.029, l_shoulder_pitch: 0.1835, l_shoulder_roll: 0.2526, l_elbow: 1.1837, r_shoulder_pitch: -0.0082, r_shoulder_roll: -0.4808, r_elbow: 1.5845, l_hip_yaw: -0.1371,
    l_hip_roll: -0.0015, l_hip_pitch: 0.9004, l_knee: 0.5987, l_ankle_pitch: -0.2055, l_ankle_roll: 0.0363, r_hip_yaw: -0.1271, r_hip_roll: 0.1021, r_hip_pitch: -0.073, r_knee: 0.6197, r_ankle_pitch: 0.7895,
    r_ankle_roll: -0.0678}
- beat: 0.125
  pose: {head_pan: -0.0123, head_tilt: -0.0282, l_shoulder_pitch: 0.1997, l_shoulder_roll: 0.2602, l_elbow: 1.1695, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.4875, r_elbow: 1.5848, l_hip_yaw: -0.1466,
    l_hip_roll: 0.0053, l_hip_pitch: 0.9046, l_knee: 0.5995, l_ankle_pitch: -0.2078, l_ankle_roll: 0.0336, r_hip_yaw: -0.1365, r_hip_roll: 0.1085, r_hip_pitch: -0.0742, r_knee: 0.6175, r_ankle_pitch: 0.7895,
    r_ankle_roll: -0.07}
- beat: 0.25
  pose: {head_pan: -0.0115, head_tilt: -0.0288, l_shoulder_pitch: 0.2131, l_shoulder_roll: 0.2707, l_elbow: 1.158, r_shoulder_pitch: -0.036, r_shoulder_roll: -0.4877, r_elbow: 1.584, l_hip_yaw: -0.1513,
    l_hip_roll: 0.0118, l_hip_pitch: 0.9074, l_knee: 0.6063, l_ankle_pitch: -0.2052, l_ankle_roll: 0.031, r_hip_yaw: -0.1413, r_hip_roll: 0.1146, r_hip_pitch: -0.0798, r_knee: 0.6119, r_ankle_pitch: 0.7881,
    r_ankle_roll: -0.0723}
- beat: 0.375
  pose: {head_pan: -0.0113, head_tilt: -0.0304, l_shoulder_pitch: 0.225, l_shoulder_roll: 0.2857, l_elbow: 1.1482, r_shoulder_pitch: -0.0593, r_shoulder_roll: -0.4785, r_elbow: 1.5806, l_hip_yaw: -0.1515,
    l_hip_roll: 0.0198, l_hip_pitch: 0.9098, l_knee: 0.6196, l_ankle_pitch: -0.1978, l_ankle_roll: 0.0277, r_hip_yaw: -0.142, r_hip_roll: 0.1225, r_hip_pitch: -0.0894, r_knee: 0.6026, r_ankle_pitch: 0.785,
    r_ankle_roll: -0.0754}
- beat: 0.5
  pose: {head_pan: -0.0113, head_tilt: -0.0336, l_shoulder_pitch: 0.2324, l_shoulder_roll: 0.3, l_elbow: 1.14, r_shoulder_pitch: -0.0844, r_shoulder_roll: -0.4615, r_elbow: 1.5735, l_hip_yaw: -0.1471, l_hip_roll: 0.0275,
    l_hip_pitch: 0.9114, l_knee: 0.6379, l_ankle_pitch: -0.1863, l_ankle_roll: 0.0245, r_hip_yaw: -0.138, r_hip_roll: 0.1303, r_hip_pitch: -0.1018, r_knee: 0.5913, r_ankle_pitch: 0.7809, r_ankle_roll: -0.0786}
- beat: 0.625
  pose: {head_pan: -0.0121, head_tilt: -0.0376, l_shoulder_pitch: 0.2313, l_shoulder_roll: 0.3091, l_elbow: 1.1362, r_shoulder_pitch: -0.1036, r_shoulder_roll: -0.4413, r_elbow: 1.565, l_hip_yaw: -0.1346,
    l_hip_roll: 0.0331, l_hip_pitch: 0.9114, l_knee: 0.6559, l_ankle_pitch: -0.1733, l_ankle_roll: 0.0224, r_hip_yaw: -0.126, r_hip_roll: 0.1364, r_hip_pitch: -0.1116, r_knee: 0.5815, r_ankle_pitch: 0.776,
    r_ankle_roll: -0.0812}
- beat: 0.75
  pose: {head_pan: -0.0145, head_tilt: -0.0402, l_shoulder_pitch: 0.2236, l_shoulder_roll: 0.3126, l_elbow: 1.1367, r_shoulder_pitch: -0.1111, r_shoulder_roll: -0.4238, r_elbow: 1.5594, l_hip_yaw: -0.1123,
    l_hip_roll: 0.0355, l_hip_pitch: 0.9101, l_knee: 0.6654, l_ankle_pitch: -0.1639, l_ankle_roll: 0.0217, r_hip_yaw: -0.1039, r_hip_roll: 0.1394, r_hip_pitch: -0.1117, r_knee: 0.5769, r_ankle_pitch: 0.7701,
    r_ankle_roll: -0.0826}
- beat: 0.875
  pose: {head_pan: -0.0181, head_tilt: -0.0405, l_shoulder_pitch: 0.2105, l_shoulder_roll: 0.311, l_elbow: 1.1387, r_shoulder_pitch: -0.105, r_shoulder_roll: -0.4154, r_elbow: 1.5605, l_hip_yaw: -0.0791,
    l_hip_roll: 0.0318, l_hip_pitch: 0.9064, l_knee: 0.6616, l_ankle_pitch: -0.1605, l_ankle_roll: 0.0233, r_hip_yaw: -0.0701, r_hip_roll: 0.1365, r_hip_pitch: -0.0986, r_knee: 0.5801, r_ankle_pitch: 0.7637,
    r_ankle_roll: -0.0817}
- beat: 1
  pose: {head_pan: -0.023, head_tilt: -0.0409, l_shoulder_pitch: 0.1963, l_shoulder_roll: 0.3072, l_elbow: 1.1381, r_shoulder_pitch: -0.0951, r_shoulder_roll: -0.4144, r_elbow: 1.566, l_hip_yaw: -0.04,
    l_hip_roll: 0.0233, l_hip_pitch: 0.9006, l_knee: 0.6507, l_ankle_pitch: -0.1599, l_ankle_roll: 0.0268, r_hip_yaw: -0.0305, r_hip_roll: 0.1285, r_hip_pitch: -0.0792, r_knee: 0.5876, r_ankle_pitch: 0.7575,
    r_ankle_roll: -0.0789}
- beat: 1.125
  pose: {head_pan: -0.0303, head_tilt: -0.0434, l_shoulder_pitch: 0.1861, l_shoulder_roll: 0.3021, l_elbow: 1.1365, r_shoulder_pitch: -0.0965, r_shoulder_roll: -0.416, r_elbow: 1.5727, l_hip_yaw: -0.0025,
    l_hip_roll: 0.0129, l_hip_pitch: 0.8943, l_knee: 0.6398, l_ankle_pitch: -0.1593, l_ankle_roll: 0.0307, r_hip_yaw: 0.0076, r_hip_roll: 0.1182, r_hip_pitch: -0.0607, r_knee: 0.5956, r_ankle_pitch: 0.7522,
    r_ankle_roll: -0.0751}
- beat: 1.25
  pose: {head_pan: -0.0392, head_tilt: -0.0462, l_shoulder_pitch: 0.1822, l_shoulder_roll: 0.2976, l_elbow: 1.1403, r_shoulder_pitch: -0.1116, r_shoulder_roll: -0.4166, r_elbow: 1.579, l_hip_yaw: 0.0281,
    l_hip_roll: 0.0036, l_hip_pitch: 0.889, l_knee: 0.631, l_ankle_pitch: -0.1584, l_ankle_roll: 0.0342, r_hip_yaw: 0.0386, r_hip_roll: 0.1086, r_hip_pitch: -0.0457, r_knee: 0.6023, r_ankle_pitch: 0.7482,
    r_ankle_roll: -0.0714}
- beat: 1.375
  pose: {head_pan: -0.0475, head_tilt: -0.0469, l_shoulder_pitch: 0.1897, l_shoulder_roll: 0.2965, l_elbow: 1.1506, r_shoulder_pitch: -0.135, r_shoulder_roll: -0.4143, r_elbow: 1.5838, l_hip_yaw: 0.0477,
    l_hip_roll: -0.004, l_hip_pitch: 0.8858, l_knee: 0.6221, l_ankle_pitch: -0.16, l_ankle_roll: 0.0368, r_hip_yaw: 0.0587, r_hip_roll: 0.1007, r_hip_pitch: -0.033, r_knee: 0.6088, r_ankle_pitch: 0.7461,
    r_ankle_roll: -0.0684}
- beat: 1.5
  pose: {head_pan: -0.0536, head_tilt: -0.0455, l_shoulder_pitch: 0.2066, l_shoulder_roll: 0.2963, l_elbow: 1.1617, r_shoulder_pitch: -0.1574, r_shoulder_roll: -0.4082, r_elbow: 1.5866, l_hip_yaw: 0.0583,
    l_hip_roll: -0.0106, l_hip_pitch: 0.8842, l_knee: 0.6117, l_ankle_pitch: -0.1643, l_ankle_roll: 0.039, r_hip_yaw: 0.0697, r_hip_roll: 0.0938, r_hip_pitch: -0.0212, r_knee: 0.616, r_ankle_pitch: 0.7459,
    r_ankle_roll: -0.066}
- beat: 1.625
  pose: {head_pan: -0.0568, head_tilt: -0.0433, l_shoulder_pitch: 0.2279, l_shoulder_roll: 0.293, l_elbow: 1.1728, r_shoulder_pitch: -0.1745, r_shoulder_roll: -0.3974, r_elbow: 1.5888, l_hip_yaw: 0.0591,
    l_hip_roll: -0.0157, l_hip_pitch: 0.8838, l_knee: 0.6016, l_ankle_pitch: -0.1703, l_ankle_roll: 0.0407, r_hip_yaw: 0.0708, r_hip_roll: 0.0887, r_hip_pitch: -0.0124, r_knee: 0.6229, r_ankle_pitch: 0.7476,
    r_ankle_roll: -0.0644}
- beat: 1.75
  pose: {head_pan: -0.0582, head_tilt: -0.0422, l_shoulder_pitch: 0.2461, l_shoulder_roll: 0.2855, l_elbow: 1.1846, r_shoulder_pitch: -0.1834, r_shoulder_roll: -0.386, r_elbow: 1.5926, l_hip_yaw: 0.053,
    l_hip_roll: -0.0201, l_hip_pitch: 0.8834, l_knee: 0.5938, l_ankle_pitch: -0.1759, l_ankle_roll: 0.0422, r_hip_yaw: 0.065, r_hip_roll: 0.0844, r_hip_pitch: -0.008, r_knee: 0.6288, r_ankle_pitch: 0.7509,
    r_ankle_roll: -0.063}
- beat: 1.875
  pose: {head_pan: -0.0586, head_tilt: -0.0436, l_shoulder_pitch: 0.2569, l_shoulder_roll: 0.2728, l_elbow: 1.1939, r_shoulder_pitch: -0.1793, r_shoulder_roll: -0.3789, r_elbow: 1.5958, l_hip_yaw: 0.0413,
    l_hip_roll: -0.0263, l_hip_pitch: 0.881, l_knee: 0.5887, l_ankle_pitch: -0.1799, l_ankle_roll: 0.0446, r_hip_yaw: 0.0532, r_hip_roll: 0.0786, r_hip_pitch: -0.0097, r_knee: 0.6339, r_ankle_pitch: 0.7563,
    r_ankle_roll: -0.061}
- beat: 2
  pose: {head_pan: -0.0586, head_tilt: -0.0479, l_shoulder_pitch: 0.2581, l_shoulder_roll: 0.2554, l_elbow: 1.197, r_shoulder_pitch: -0.166, r_shoulder_roll: -0.3758, r_elbow: 1.5946, l_hip_yaw: 0.026,
    l_hip_roll: -0.0352, l_hip_pitch: 0.8759, l_knee: 0.5871, l_ankle_pitch: -0.1812, l_ankle_roll: 0.0481, r_hip_yaw: 0.0374, r_hip_roll: 0.0703, r_hip_pitch: -0.018, r_knee: 0.6377, r_ankle_pitch: 0.7635,
    r_ankle_roll: -0.058}
- beat: 2.125
  pose: {head_pan: -0.0583, head_tilt: -0.0543, l_shoulder_pitch: 0.2501, l_shoulder_roll: 0.2361, l_elbow: 1.1916, r_shoulder_pitch: -0.1526, r_shoulder_roll: -0.3737, r_elbow: 1.5896, l_hip_yaw: 0.0067,
    l_hip_roll: -0.0453, l_hip_pitch: 0.8693, l_knee: 0.5896, l_ankle_pitch: -0.1798, l_ankle_roll: 0.052, r_hip_yaw: 0.0173, r_hip_roll: 0.0606, r_hip_pitch: -0.0329, r_knee: 0.6391, r_ankle_pitch: 0.7719,
    r_ankle_roll: -0.0545}
- beat: 2.25
  pose: {head_pan: -0.0581, head_tilt: -0.061, l_shoulder_pitch: 0.2412, l_shoulder_roll: 0.219, l_elbow: 1.1815, r_shoulder_pitch: -0.1436, r_shoulder_roll: -0.3741, r_elbow: 1.5855, l_hip_yaw: -0.0172,
    l_hip_roll: -0.0547, l_hip_pitch: 0.8637, l_knee: 0.5927, l_ankle_pitch: -0.1789, l_ankle_roll: 0.0556, r_hip_yaw: -0.0074, r_hip_roll: 0.0516, r_hip_pitch: -0.0494, r_knee: 0.6395, r_ankle_pitch: 0.7808,
    r_ankle_roll: -0.0512}
- beat: 2.375
  pose: {head_pan: -0.0584, head_tilt: -0.0667, l_shoulder_pitch: 0.2384, l_shoulder_roll: 0.2086, l_elbow: 1.1715, r_shoulder_pitch: -0.1367, r_shoulder_roll: -0.3803, r_elbow: 1.5839, l_hip_yaw: -0.0442,
    l_hip_roll: -0.0608, l_hip_pitch: 0.8608, l_knee: 0.595, l_ankle_pitch: -0.1801, l_ankle_roll: 0.0579, r_hip_yaw: -0.035, r_hip_roll: 0.0455, r_hip_pitch: -0.0643, r_knee: 0.6392, r_ankle_pitch: 0.7891,
    r_ankle_roll: -0.0489}
- beat: 2.5
  pose: {head_pan: -0.0581, head_tilt: -0.0712, l_shoulder_pitch: 0.2422, l_shoulder_roll: 0.2087, l_elbow: 1.1614, r_shoulder_pitch: -0.1299, r_shoulder_roll: -0.3908, r_elbow: 1.5812, l_hip_yaw: -0.0701,
    l_hip_roll: -0.0615, l_hip_pitch: 0.8607, l_knee: 0.5998, l_ankle_pitch: -0.1807, l_ankle_roll: 0.0581, r_hip_yaw: -0.0615, r_hip_roll: 0.0446, r_hip_pitch: -0.0788, r_knee: 0.636, r_ankle_pitch: 0.795,
    r_ankle_roll: -0.0485}
- beat: 2.625
  pose: {head_pan: -0.0552, head_tilt: -0.0747, l_shoulder_pitch: 0.2463, l_shoulder_roll: 0.2189, l_elbow: 1.1514, r_shoulder_pitch: -0.1259, r_shoulder_roll: -0.4021, r_elbow: 1.5773, l_hip_yaw: -0.0893,
    l_hip_roll: -0.0581, l_hip_pitch: 0.8616, l_knee: 0.6097, l_ankle_pitch: -0.1776, l_ankle_roll: 0.0567, r_hip_yaw: -0.0814, r_hip_roll: 0.0478, r_hip_pitch: -0.0946, r_knee: 0.6288, r_ankle_pitch: 0.7976,
    r_ankle_roll: -0.0496}
- beat: 2.75
  pose: {head_pan: -0.0485, head_tilt: -0.0762, l_shoulder_pitch: 0.2448, l_shoulder_roll: 0.236, l_elbow: 1.1457, r_shoulder_pitch: -0.128, r_shoulder_roll: -0.4133, r_elbow: 1.5779, l_hip_yaw: -0.0978,
    l_hip_roll: -0.0532, l_hip_pitch: 0.8618, l_knee: 0.6247, l_ankle_pitch: -0.1696, l_ankle_roll: 0.0547, r_hip_yaw: -0.0907, r_hip_roll: 0.0527, r_hip_pitch: -0.1109, r_knee: 0.6189, r_ankle_pitch: 0.7973,
    r_ankle_roll: -0.0515}
- beat: 2.875
  pose: {head_pan: -0.0387, head_tilt: -0.0754, l_shoulder_pitch: 0.2407, l_shoulder_roll: 0.2554, l_elbow: 1.1449, r_shoulder_pitch: -0.1364, r_shoulder_roll: -0.4245, r_elbow: 1.5849, l_hip_yaw: -0.0964,
    l_hip_roll: -0.0481, l_hip_pitch: 0.861, l_knee: 0.6423, l_ankle_pitch: -0.1582, l_ankle_roll: 0.0527, r_hip_yaw: -0.09, r_hip_roll: 0.058, r_hip_pitch: -0.1261, r_knee: 0.6082, r_ankle_pitch: 0.7949,
    r_ankle_roll: -0.0535}
- beat: 3
  pose: {head_pan: -0.027, head_tilt: -0.073, l_shoulder_pitch: 0.2396, l_shoulder_roll: 0.2737, l_elbow: 1.1464, r_shoulder_pitch: -0.1507, r_shoulder_roll: -0.4345, r_elbow: 1.5943, l_hip_yaw: -0.0862,
    l_hip_roll: -0.0438, l_hip_pitch: 0.8589, l_knee: 0.6603, l_ankle_pitch: -0.1449, l_ankle_roll: 0.0511, r_hip_yaw: -0.0804, r_hip_roll: 0.0627, r_hip_pitch: -0.1389, r_knee: 0.5987, r_ankle_pitch: 0.7913,
    r_ankle_roll: -0.0555}
- beat: 3.125
  pose: {head_pan: -0.0157, head_tilt: -0.0707, l_shoulder_pitch: 0.2417, l_shoulder_roll: 0.2895, l_elbow: 1.148, r_shoulder_pitch: -0.1681, r_shoulder_roll: -0.4431, r_elbow: 1.6016, l_hip_yaw: -0.0691,
    l_hip_roll: -0.0408, l_hip_pitch: 0.8553, l_knee: 0.6777, l_ankle_pitch: -0.1306, l_ankle_roll: 0.05, r_hip_yaw: -0.0641, r_hip_roll: 0.0661, r_hip_pitch: -0.1494, r_knee: 0.5909, r_ankle_pitch: 0.7873,
    r_ankle_roll: -0.0569}
- beat: 3.25
  pose: {head_pan: -0.0069, head_tilt: -0.0692, l_shoulder_pitch: 0.2477, l_shoulder_roll: 0.3044, l_elbow: 1.1475, r_shoulder_pitch: -0.1852, r_shoulder_roll: -0.4499, r_elbow: 1.6059, l_hip_yaw: -0.0447,
    l_hip_roll: -0.0383, l_hip_pitch: 0.8502, l_knee: 0.6939, l_ankle_pitch: -0.1156, l_ankle_roll: 0.0491, r_hip_yaw: -0.0404, r_hip_roll: 0.0689, r_hip_pitch: -0.157, r_knee: 0.5848, r_ankle_pitch: 0.7825,
    r_ankle_roll: -0.0581}
- beat: 3.375
  pose: {head_pan: -0.0011, head_tilt: -0.0687, l_shoulder_pitch: 0.2605, l_shoulder_roll: 0.3201, l_elbow: 1.1432, r_shoulder_pitch: -0.199, r_shoulder_roll: -0.4516, r_elbow: 1.6069, l_hip_yaw: -0.0158,
    l_hip_roll: -0.0341, l_hip_pitch: 0.8454, l_knee: 0.708, l_ankle_pitch: -0.1016, l_ankle_roll: 0.0475, r_hip_yaw: -0.0119, r_hip_roll: 0.0732, r_hip_pitch: -0.1607, r_knee: 0.5801, r_ankle_pitch: 0.7767,
    r_ankle_roll: -0.0598}
- beat: 3.5
  pose: {head_pan: 0.0021, head_tilt: -0.0692, l_shoulder_pitch: 0.2808, l_shoulder_roll: 0.332, l_elbow: 1.1361, r_shoulder_pitch: -0.2123, r_shoulder_roll: -0.443, r_elbow: 1.603, l_hip_yaw: 0.0147, l_hip_roll: -0.0283,
    l_hip_pitch: 0.8415, l_knee: 0.7188, l_ankle_pitch: -0.0898, l_ankle_roll: 0.0451, r_hip_yaw: 0.0182, r_hip_roll: 0.0786, r_hip_pitch: -0.1604, r_knee: 0.5769, r_ankle_pitch: 0.7702, r_ankle_roll: -0.0619}
- beat: 3.625
  pose: {head_pan: 0.0046, head_tilt: -0.0705, l_shoulder_pitch: 0.2982, l_shoulder_roll: 0.3337, l_elbow: 1.1336, r_shoulder_pitch: -0.2264, r_shoulder_roll: -0.4313, r_elbow: 1.5979, l_hip_yaw: 0.0448,
    l_hip_roll: -0.0252, l_hip_pitch: 0.8365, l_knee: 0.7263, l_ankle_pitch: -0.0797, l_ankle_roll: 0.0437, r_hip_yaw: 0.0481, r_hip_roll: 0.0812, r_hip_pitch: -0.1584, r_knee: 0.5755, r_ankle_pitch: 0.7645,
    r_ankle_roll: -0.0627}
- beat: 3.75
  pose: {head_pan: 0.0072, head_tilt: -0.0724, l_shoulder_pitch: 0.3039, l_shoulder_roll: 0.3219, l_elbow: 1.1412, r_shoulder_pitch: -0.2344, r_shoulder_roll: -0.4228, r_elbow: 1.5943, l_hip_yaw: 0.0762,
    l_hip_roll: -0.0267, l_hip_pitch: 0.8299, l_knee: 0.7277, l_ankle_pitch: -0.0725, l_ankle_roll: 0.0441, r_hip_yaw: 0.0793, r_hip_roll: 0.0786, r_hip_pitch: -0.1528, r_knee: 0.5772, r_ankle_pitch: 0.7598,
    r_ankle_roll: -0.0612}
- beat: 3.875
  pose: {head_pan: 0.0097, head_tilt: -0.0742, l_shoulder_pitch: 0.3033, l_shoulder_roll: 0.3059, l_elbow: 1.1525, r_shoulder_pitch: -0.2345, r_shoulder_roll: -0.4134, r_elbow: 1.5919, l_hip_yaw: 0.1089,
    l_hip_roll: -0.0291, l_hip_pitch: 0.8242, l_knee: 0.7235, l_ankle_pitch: -0.0689, l_ankle_roll: 0.0448, r_hip_yaw: 0.1122, r_hip_roll: 0.0747, r_hip_pitch: -0.1416, r_knee: 0.5809, r_ankle_pitch: 0.7544,
    r_ankle_roll: -0.059}
- beat: 4
  pose: {head_pan: 0.0121, head_tilt: -0.0743, l_shoulder_pitch: 0.3024, l_shoulder_roll: 0.294, l_elbow: 1.1616, r_shoulder_pitch: -0.2281, r_shoulder_roll: -0.3969, r_elbow: 1.5905, l_hip_yaw: 0.1426,
    l_hip_roll: -0.0308, l_hip_pitch: 0.8213, l_knee: 0.7126, l_ankle_pitch: -0.0703, l_ankle_roll: 0.0448, r_hip_yaw: 0.1465, r_hip_roll: 0.0708, r_hip_pitch: -0.1225, r_knee: 0.5866, r_ankle_pitch: 0.7475,
    r_ankle_roll: -0.0569}
- beat: 4.125
  pose: {head_pan: 0.0139, head_tilt: -0.0721, l_shoulder_pitch: 0.3022, l_shoulder_roll: 0.2864, l_elbow: 1.1672, r_shoulder_pitch: -0.2201, r_shoulder_roll: -0.3757, r_elbow: 1.5902, l_hip_yaw: 0.1769,
    l_hip_roll: -0.0333, l_hip_pitch: 0.8202, l_knee: 0.6967, l_ankle_pitch: -0.0755, l_ankle_roll: 0.0448, r_hip_yaw: 0.1816, r_hip_roll: 0.0657, r_hip_pitch: -0.0977, r_knee: 0.5942, r_ankle_pitch: 0.7401,
    r_ankle_roll: -0.0543}
- beat: 4.25
  pose: {head_pan: 0.0138, head_tilt: -0.069, l_shoulder_pitch: 0.302, l_shoulder_roll: 0.2777, l_elbow: 1.1664, r_shoulder_pitch: -0.2169, r_shoulder_roll: -0.3553, r_elbow: 1.5903, l_hip_yaw: 0.2096,
    l_hip_roll: -0.0376, l_hip_pitch: 0.8198, l_knee: 0.6793, l_ankle_pitch: -0.0819, l_ankle_roll: 0.0453, r_hip_yaw: 0.2152, r_hip_roll: 0.0585, r_hip_pitch: -0.0718, r_knee: 0.6027, r_ankle_pitch: 0.7331,
    r_ankle_roll: -0.0509}
- beat: 4.375
  pose: {head_pan: 0.0113, head_tilt: -0.0667, l_shoulder_pitch: 0.3005, l_shoulder_roll: 0.2642, l_elbow: 1.1613, r_shoulder_pitch: -0.2225, r_shoulder_roll: -0.3401, r_elbow: 1.5903, l_hip_yaw: 0.238,
    l_hip_roll: -0.0424, l_hip_pitch: 0.8196, l_knee: 0.665, l_ankle_pitch: -0.0869, l_ankle_roll: 0.0462, r_hip_yaw: 0.2443, r_hip_roll: 0.0509, r_hip_pitch: -0.0498, r_knee: 0.6098, r_ankle_pitch: 0.7273,
    r_ankle_roll: -0.0473}
- beat: 4.5
  pose: {head_pan: 0.007, head_tilt: -0.0645, l_shoulder_pitch: 0.2951, l_shoulder_roll: 0.249, l_elbow: 1.1617, r_shoulder_pitch: -0.2333, r_shoulder_roll: -0.3333, r_elbow: 1.5917, l_hip_yaw: 0.2605,
    l_hip_roll: -0.0468, l_hip_pitch: 0.8195, l_knee: 0.6552, l_ankle_pitch: -0.0897, l_ankle_roll: 0.0471, r_hip_yaw: 0.2673, r_hip_roll: 0.0441, r_hip_pitch: -0.0336, r_knee: 0.6148, r_ankle_pitch: 0.7229,
    r_ankle_roll: -0.044}
- beat: 4.625
  pose: {head_pan: 0.0014, head_tilt: -0.0619, l_shoulder_pitch: 0.2884, l_shoulder_roll: 0.2381, l_elbow: 1.1713, r_shoulder_pitch: -0.2404, r_shoulder_roll: -0.3322, r_elbow: 1.5937, l_hip_yaw: 0.2768,
    l_hip_roll: -0.0497, l_hip_pitch: 0.82, l_knee: 0.6486, l_ankle_pitch: -0.0917, l_ankle_roll: 0.0477, r_hip_yaw: 0.2839, r_hip_roll: 0.0393, r_hip_pitch: -0.0216, r_knee: 0.6181, r_ankle_pitch: 0.7194,
    r_ankle_roll: -0.0416}
- beat: 4.75
  pose: {head_pan: -0.0058, head_tilt: -0.0611, l_shoulder_pitch: 0.2853, l_shoulder_roll: 0.2328, l_elbow: 1.1836, r_shoulder_pitch: -0.2398, r_shoulder_roll: -0.3314, r_elbow: 1.5931, l_hip_yaw: 0.2853,
    l_hip_roll: -0.0507, l_hip_pitch: 0.8215, l_knee: 0.6438, l_ankle_pitch: -0.094, l_ankle_roll: 0.0479, r_hip_yaw: 0.2927, r_hip_roll: 0.0374, r_hip_pitch: -0.0133, r_knee: 0.6202, r_ankle_pitch: 0.7171,
    r_ankle_roll: -0.0404}
- beat: 4.875
  pose: {head_pan: -0.0143, head_tilt: -0.0639, l_shoulder_pitch: 0.2872, l_shoulder_roll: 0.2293, l_elbow: 1.1902, r_shoulder_pitch: -0.2339, r_shoulder_roll: -0.3302, r_elbow: 1.5904, l_hip_yaw: 0.2838,
    l_hip_roll: -0.0514, l_hip_pitch: 0.8226, l_knee: 0.6408, l_ankle_pitch: -0.0965, l_ankle_roll: 0.0483, r_hip_yaw: 0.2914, r_hip_roll: 0.0367, r_hip_pitch: -0.0104, r_knee: 0.6217, r_ankle_pitch: 0.7172,
    r_ankle_roll: -0.0402}
- beat: 5
  pose: {head_pan: -0.0231, head_tilt: -0.0703, l_shoulder_pitch: 0.2899, l_shoulder_roll: 0.2238, l_elbow: 1.1885, r_shoulder_pitch: -0.2262, r_shoulder_roll: -0.3327, r_elbow: 1.5872, l_hip_yaw: 0.2726,
    l_hip_roll: -0.0543, l_hip_pitch: 0.8214, l_knee: 0.6398, l_ankle_pitch: -0.0982, l_ankle_roll: 0.0499, r_hip_yaw: 0.28, r_hip_roll: 0.0351, r_hip_pitch: -0.0145, r_knee: 0.623, r_ankle_pitch: 0.7208,
    r_ankle_roll: -0.0398}
- beat: 5.125
  pose: {head_pan: -0.031, head_tilt: -0.0793, l_shoulder_pitch: 0.2874, l_shoulder_roll: 0.2171, l_elbow: 1.1809, r_shoulder_pitch: -0.2171, r_shoulder_roll: -0.3388, r_elbow: 1.5826, l_hip_yaw: 0.2521,
    l_hip_roll: -0.0588, l_hip_pitch: 0.8185, l_knee: 0.6413, l_ankle_pitch: -0.0989, l_ankle_roll: 0.0523, r_hip_yaw: 0.2592, r_hip_roll: 0.0329, r_hip_pitch: -0.0256, r_knee: 0.6236, r_ankle_pitch: 0.7274,
    r_ankle_roll: -0.0396}
- beat: 5.25
  pose: {head_pan: -0.0367, head_tilt: -0.0891, l_shoulder_pitch: 0.2825, l_shoulder_roll: 0.2113, l_elbow: 1.1698, r_shoulder_pitch: -0.2074, r_shoulder_roll: -0.3436, r_elbow: 1.5752, l_hip_yaw: 0.2234,
    l_hip_roll: -0.0628, l_hip_pitch: 0.8171, l_knee: 0.6424, l_ankle_pitch: -0.1013, l_ankle_roll: 0.0548, r_hip_yaw: 0.2303, r_hip_roll: 0.0316, r_hip_pitch: -0.0383, r_knee: 0.6239, r_ankle_pitch: 0.7354,
    r_ankle_roll: -0.0399}
- beat: 5.375
  pose: {head_pan: -0.0395, head_tilt: -0.0976, l_shoulder_pitch: 0.283, l_shoulder_roll: 0.2041, l_elbow: 1.1564, r_shoulder_pitch: -0.1979, r_shoulder_roll: -0.3471, r_elbow: 1.5652, l_hip_yaw: 0.1847,
    l_hip_roll: -0.0662, l_hip_pitch: 0.8199, l_knee: 0.6379, l_ankle_pitch: -0.1101, l_ankle_roll: 0.0571, r_hip_yaw: 0.1917, r_hip_roll: 0.0315, r_hip_pitch: -0.0466, r_knee: 0.626, r_ankle_pitch: 0.7444,
    r_ankle_roll: -0.0408}
- beat: 5.5
  pose: {head_pan: -0.0409, head_tilt: -0.1032, l_shoulder_pitch: 0.2862, l_shoulder_roll: 0.1939, l_elbow: 1.1484, r_shoulder_pitch: -0.1892, r_shoulder_roll: -0.3572, r_elbow: 1.5579, l_hip_yaw: 0.1398,
    l_hip_roll: -0.0684, l_hip_pitch: 0.8266, l_knee: 0.6286, l_ankle_pitch: -0.1239, l_ankle_roll: 0.0592, r_hip_yaw: 0.1472, r_hip_roll: 0.0324, r_hip_pitch: -0.0502, r_knee: 0.6297, r_ankle_pitch: 0.7537,
    r_ankle_roll: -0.0419}
- beat: 5.625
  pose: {head_pan: -0.0418, head_tilt: -0.1059, l_shoulder_pitch: 0.2845, l_shoulder_roll: 0.1847, l_elbow: 1.1531, r_shoulder_pitch: -0.1797, r_shoulder_roll: -0.3807, r_elbow: 1.5571, l_hip_yaw: 0.0941,
    l_hip_roll: -0.067, l_hip_pitch: 0.8361, l_knee: 0.6189, l_ankle_pitch: -0.1392, l_ankle_roll: 0.06, r_hip_yaw: 0.1022, r_hip_roll: 0.0364, r_hip_pitch: -0.0515, r_knee: 0.6325, r_ankle_pitch: 0.7618,
    r_ankle_roll: -0.0437}
- beat: 5.75
  pose: {head_pan: -0.0425, head_tilt: -0.1074, l_shoulder_pitch: 0.2763, l_shoulder_roll: 0.1791, l_elbow: 1.1656, r_shoulder_pitch: -0.1693, r_shoulder_roll: -0.4115, r_elbow: 1.5595, l_hip_yaw: 0.0533,
    l_hip_roll: -0.0625, l_hip_pitch: 0.846, l_knee: 0.6113, l_ankle_pitch: -0.1527, l_ankle_roll: 0.0595, r_hip_yaw: 0.062, r_hip_roll: 0.0425, r_hip_pitch: -0.0525, r_knee: 0.6336, r_ankle_pitch: 0.7681,
    r_ankle_roll: -0.0459}
- beat: 5.875
  pose: {head_pan: -0.043, head_tilt: -0.1073, l_shoulder_pitch: 0.2632, l_shoulder_roll: 0.1771, l_elbow: 1.1807, r_shoulder_pitch: -0.1618, r_shoulder_roll: -0.4428, r_elbow: 1.5656, l_hip_yaw: 0.0207,
    l_hip_roll: -0.056, l_hip_pitch: 0.8555, l_knee: 0.6059, l_ankle_pitch: -0.1635, l_ankle_roll: 0.0579, r_hip_yaw: 0.0298, r_hip_roll: 0.0498, r_hip_pitch: -0.0529, r_knee: 0.6335, r_ankle_pitch: 0.7724,
    r_ankle_roll: -0.0484}
- beat: 6
  pose: {head_pan: -0.0435, head_tilt: -0.1062, l_shoulder_pitch: 0.2529, l_shoulder_roll: 0.1772, l_elbow: 1.193, r_shoulder_pitch: -0.1565, r_shoulder_roll: -0.4707, r_elbow: 1.5738, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0488, l_hip_pitch: 0.8643, l_knee: 0.601, l_ankle_pitch: -0.1732, l_ankle_roll: 0.0558, r_hip_yaw: 0.003, r_hip_roll: 0.0575, r_hip_pitch: -0.0522, r_knee: 0.6332, r_ankle_pitch: 0.7755,
    r_ankle_roll: -0.0509}
- beat: 6.125
  pose: {head_pan: -0.0437, head_tilt: -0.1056, l_shoulder_pitch: 0.2503, l_shoulder_roll: 0.1777, l_elbow: 1.1982, r_shoulder_pitch: -0.1488, r_shoulder_roll: -0.4916, r_elbow: 1.5779, l_hip_yaw: -0.0291,
    l_hip_roll: -0.0415, l_hip_pitch: 0.8718, l_knee: 0.5971, l_ankle_pitch: -0.1813, l_ankle_roll: 0.0535, r_hip_yaw: -0.0191, r_hip_roll: 0.0648, r_hip_pitch: -0.0516, r_knee: 0.6329, r_ankle_pitch: 0.7779,
    r_ankle_roll: -0.0533}
- beat: 6.25
  pose: {head_pan: -0.0435, head_tilt: -0.1066, l_shoulder_pitch: 0.2502, l_shoulder_roll: 0.176, l_elbow: 1.1994, r_shoulder_pitch: -0.1383, r_shoulder_roll: -0.5052, r_elbow: 1.577, l_hip_yaw: -0.0476,
    l_hip_roll: -0.0341, l_hip_pitch: 0.8776, l_knee: 0.5966, l_ankle_pitch: -0.1864, l_ankle_roll: 0.0511, r_hip_yaw: -0.0375, r_hip_roll: 0.0721, r_hip_pitch: -0.0537, r_knee: 0.631, r_ankle_pitch: 0.7794,
    r_ankle_roll: -0.0556}
- beat: 6.375
  pose: {head_pan: -0.0436, head_tilt: -0.1083, l_shoulder_pitch: 0.248, l_shoulder_roll: 0.1742, l_elbow: 1.2007, r_shoulder_pitch: -0.1269, r_shoulder_roll: -0.5101, r_elbow: 1.5751, l_hip_yaw: -0.0615,
    l_hip_roll: -0.0243, l_hip_pitch: 0.8826, l_knee: 0.6037, l_ankle_pitch: -0.186, l_ankle_roll: 0.0476, r_hip_yaw: -0.0516, r_hip_roll: 0.0817, r_hip_pitch: -0.0614, r_knee: 0.6243, r_ankle_pitch: 0.7789,
    r_ankle_roll: -0.0589}
- beat: 6.5
  pose: {head_pan: -0.044, head_tilt: -0.1094, l_shoulder_pitch: 0.2459, l_shoulder_roll: 0.1766, l_elbow: 1.2007, r_shoulder_pitch: -0.1161, r_shoulder_roll: -0.505, r_elbow: 1.5731, l_hip_yaw: -0.073,
    l_hip_roll: -0.01, l_hip_pitch: 0.8884, l_knee: 0.6187, l_ankle_pitch: -0.1807, l_ankle_roll: 0.0423, r_hip_yaw: -0.0636, r_hip_roll: 0.0958, r_hip_pitch: -0.0742, r_knee: 0.6125, r_ankle_pitch: 0.7762,
    r_ankle_roll: -0.0639}
- beat: 6.625
  pose: {head_pan: -0.0439, head_tilt: -0.1093, l_shoulder_pitch: 0.2447, l_shoulder_roll: 0.1819, l_elbow: 1.1982, r_shoulder_pitch: -0.1079, r_shoulder_roll: -0.49, r_elbow: 1.5674, l_hip_yaw: -0.0838,
    l_hip_roll: 0.0074, l_hip_pitch: 0.8952, l_knee: 0.639, l_ankle_pitch: -0.1723, l_ankle_roll: 0.0357, r_hip_yaw: -0.0749, r_hip_roll: 0.1128, r_hip_pitch: -0.0903, r_knee: 0.5978, r_ankle_pitch: 0.7725,
    r_ankle_roll: -0.07}
- beat: 6.75
  pose: {head_pan: -0.0432, head_tilt: -0.1086, l_shoulder_pitch: 0.2408, l_shoulder_roll: 0.185, l_elbow: 1.1955, r_shoulder_pitch: -0.1002, r_shoulder_roll: -0.4729, r_elbow: 1.5581, l_hip_yaw: -0.0925,
    l_hip_roll: 0.0236, l_hip_pitch: 0.9018, l_knee: 0.6589, l_ankle_pitch: -0.1637, l_ankle_roll: 0.0295, r_hip_yaw: -0.0841, r_hip_roll: 0.1286, r_hip_pitch: -0.1048, r_knee: 0.5845, r_ankle_pitch: 0.7691,
    r_ankle_roll: -0.0758}
- beat: 6.875
  pose: {head_pan: -0.0427, head_tilt: -0.1078, l_shoulder_pitch: 0.2342, l_shoulder_roll: 0.1861, l_elbow: 1.1914, r_shoulder_pitch: -0.0892, r_shoulder_roll: -0.4583, r_elbow: 1.547, l_hip_yaw: -0.0962,
    l_hip_roll: 0.0374, l_hip_pitch: 0.9079, l_knee: 0.6727, l_ankle_pitch: -0.1581, l_ankle_roll: 0.0243, r_hip_yaw: -0.088, r_hip_roll: 0.142, r_hip_pitch: -0.1125, r_knee: 0.5753, r_ankle_pitch: 0.7657,
    r_ankle_roll: -0.0805}
- beat: 7
  pose: {head_pan: -0.0428, head_tilt: -0.1059, l_shoulder_pitch: 0.2282, l_shoulder_roll: 0.1895, l_elbow: 1.184, r_shoulder_pitch: -0.0758, r_shoulder_roll: -0.4452, r_elbow: 1.5372, l_hip_yaw: -0.0937,
    l_hip_roll: 0.0491, l_hip_pitch: 0.9141, l_knee: 0.6772, l_ankle_pitch: -0.1574, l_ankle_roll: 0.0199, r_hip_yaw: -0.0853, r_hip_roll: 0.1533, r_hip_pitch: -0.1103, r_knee: 0.5708, r_ankle_pitch: 0.7614,
    r_ankle_roll: -0.0846}
- beat: 7.125
  pose: {head_pan: -0.0424, head_tilt: -0.1011, l_shoulder_pitch: 0.2241, l_shoulder_roll: 0.1981, l_elbow: 1.1769, r_shoulder_pitch: -0.0652, r_shoulder_roll: -0.4331, r_elbow: 1.5336, l_hip_yaw: -0.0863,
    l_hip_roll: 0.0579, l_hip_pitch: 0.9199, l_knee: 0.6732, l_ankle_pitch: -0.161, l_ankle_roll: 0.0165, r_hip_yaw: -0.0773, r_hip_roll: 0.1619, r_hip_pitch: -0.0997, r_knee: 0.5704, r_ankle_pitch: 0.7568,
    r_ankle_roll: -0.0879}
- beat: 7.25
  pose: {head_pan: -0.0401, head_tilt: -0.0931, l_shoulder_pitch: 0.2211, l_shoulder_roll: 0.2108, l_elbow: 1.1745, r_shoulder_pitch: -0.0633, r_shoulder_roll: -0.4233, r_elbow: 1.5374, l_hip_yaw: -0.0765,
    l_hip_roll: 0.0634, l_hip_pitch: 0.9244, l_knee: 0.6647, l_ankle_pitch: -0.1665, l_ankle_roll: 0.0142, r_hip_yaw: -0.0667, r_hip_roll: 0.1672, r_hip_pitch: -0.0858, r_knee: 0.5725, r_ankle_pitch: 0.7525,
    r_ankle_roll: -0.0901}
- beat: 7.375
  pose: {head_pan: -0.0358, head_tilt: -0.0835, l_shoulder_pitch: 0.2189, l_shoulder_roll: 0.2234, l_elbow: 1.1781, r_shoulder_pitch: -0.072, r_shoulder_roll: -0.417, r_elbow: 1.5437, l_hip_yaw: -0.0679,
    l_hip_roll: 0.0656, l_hip_pitch: 0.9272, l_knee: 0.6568, l_ankle_pitch: -0.1709, l_ankle_roll: 0.0132, r_hip_yaw: -0.0574, r_hip_roll: 0.1694, r_hip_pitch: -0.074, r_knee: 0.5749, r_ankle_pitch: 0.7495,
    r_ankle_roll: -0.0911}
- beat: 7.5
  pose: {head_pan: -0.0297, head_tilt: -0.0739, l_shoulder_pitch: 0.2182, l_shoulder_roll: 0.2334, l_elbow: 1.1885, r_shoulder_pitch: -0.0896, r_shoulder_roll: -0.4166, r_elbow: 1.5499, l_hip_yaw: -0.0624,
    l_hip_roll: 0.064, l_hip_pitch: 0.9279, l_knee: 0.6502, l_ankle_pitch: -0.1741, l_ankle_roll: 0.0136, r_hip_yaw: -0.0514, r_hip_roll: 0.1679, r_hip_pitch: -0.0661, r_knee: 0.5776, r_ankle_pitch: 0.7485,
    r_ankle_roll: -0.0908}
- beat: 7.625
  pose: {head_pan: -0.0231, head_tilt: -0.0655, l_shoulder_pitch: 0.2213, l_shoulder_roll: 0.2419, l_elbow: 1.2015, r_shoulder_pitch: -0.1078, r_shoulder_roll: -0.4211, r_elbow: 1.5554, l_hip_yaw: -0.06,
    l_hip_roll: 0.0593, l_hip_pitch: 0.9266, l_knee: 0.6432, l_ankle_pitch: -0.1773, l_ankle_roll: 0.0153, r_hip_yaw: -0.0488, r_hip_roll: 0.1633, r_hip_pitch: -0.0605, r_knee: 0.5816, r_ankle_pitch: 0.7494,
    r_ankle_roll: -0.0893}
- beat: 7.75
  pose: {head_pan: -0.0165, head_tilt: -0.0607, l_shoulder_pitch: 0.2307, l_shoulder_roll: 0.2512, l_elbow: 1.2115, r_shoulder_pitch: -0.1212, r_shoulder_roll: -0.427, r_elbow: 1.5566, l_hip_yaw: -0.0612,
    l_hip_roll: 0.0522, l_hip_pitch: 0.9235, l_knee: 0.6374, l_ankle_pitch: -0.1798, l_ankle_roll: 0.0177, r_hip_yaw: -0.05, r_hip_roll: 0.1565, r_hip_pitch: -0.0587, r_knee: 0.5859, r_ankle_pitch: 0.752,
    r_ankle_roll: -0.0871}
- beat: 7.875
  pose: {head_pan: -0.0103, head_tilt: -0.0605, l_shoulder_pitch: 0.2425, l_shoulder_roll: 0.2614, l_elbow: 1.2171, r_shoulder_pitch: -0.13, r_shoulder_roll: -0.431, r_elbow: 1.5523, l_hip_yaw: -0.0653,
    l_hip_roll: 0.0442, l_hip_pitch: 0.9184, l_knee: 0.6368, l_ankle_pitch: -0.1788, l_ankle_roll: 0.0204, r_hip_yaw: -0.0544, r_hip_roll: 0.1487, r_hip_pitch: -0.0637, r_knee: 0.5882, r_ankle_pitch: 0.7557,
    r_ankle_roll: -0.0847}
- beat: 8
  pose: {head_pan: -0.0051, head_tilt: -0.0634, l_shoulder_pitch: 0.2556, l_shoulder_roll: 0.2697, l_elbow: 1.2171, r_shoulder_pitch: -0.1351, r_shoulder_roll: -0.4341, r_elbow: 1.5432, l_hip_yaw: -0.0718,
    l_hip_roll: 0.0338, l_hip_pitch: 0.9107, l_knee: 0.6416, l_ankle_pitch: -0.174, l_ankle_roll: 0.024, r_hip_yaw: -0.0617, r_hip_roll: 0.1386, r_hip_pitch: -0.0761, r_knee: 0.5889, r_ankle_pitch: 0.7609,
    r_ankle_roll: -0.0814}
- beat: 8.125
  pose: {head_pan: -0.0019, head_tilt: -0.0653, l_shoulder_pitch: 0.273, l_shoulder_roll: 0.2748, l_elbow: 1.211, r_shoulder_pitch: -0.1359, r_shoulder_roll: -0.4375, r_elbow: 1.5301, l_hip_yaw: -0.078,
    l_hip_roll: 0.021, l_hip_pitch: 0.9019, l_knee: 0.6435, l_ankle_pitch: -0.1707, l_ankle_roll: 0.0284, r_hip_yaw: -0.0687, r_hip_roll: 0.1262, r_hip_pitch: -0.0869, r_knee: 0.5916, r_ankle_pitch: 0.7669,
    r_ankle_roll: -0.0772}
- beat: 8.25
  pose: {head_pan: -0.0017, head_tilt: -0.0649, l_shoulder_pitch: 0.302, l_shoulder_roll: 0.2858, l_elbow: 1.194, r_shoulder_pitch: -0.1293, r_shoulder_roll: -0.4386, r_elbow: 1.5083, l_hip_yaw: -0.0803,
    l_hip_roll: 0.0087, l_hip_pitch: 0.8936, l_knee: 0.6408, l_ankle_pitch: -0.1701, l_ankle_roll: 0.0326, r_hip_yaw: -0.0715, r_hip_roll: 0.1142, r_hip_pitch: -0.0921, r_knee: 0.5966, r_ankle_pitch: 0.772,
    r_ankle_roll: -0.0733}
- beat: 8.375
  pose: {head_pan: -0.0032, head_tilt: -0.0635, l_shoulder_pitch: 0.3531, l_shoulder_roll: 0.313, l_elbow: 1.1647, r_shoulder_pitch: -0.1148, r_shoulder_roll: -0.4389, r_elbow: 1.478, l_hip_yaw: -0.0781,
    l_hip_roll: -0.0017, l_hip_pitch: 0.8853, l_knee: 0.6379, l_ankle_pitch: -0.1694, l_ankle_roll: 0.0358, r_hip_yaw: -0.0698, r_hip_roll: 0.1041, r_hip_pitch: -0.0954, r_knee: 0.6019, r_ankle_pitch: 0.7756,
    r_ankle_roll: -0.0703}
- beat: 8.5
  pose: {head_pan: -0.0039, head_tilt: -0.0615, l_shoulder_pitch: 0.4421, l_shoulder_roll: 0.357, l_elbow: 1.122, r_shoulder_pitch: -0.0835, r_shoulder_roll: -0.4452, r_elbow: 1.434, l_hip_yaw: -0.0707,
    l_hip_roll: -0.0125, l_hip_pitch: 0.8746, l_knee: 0.6356, l_ankle_pitch: -0.1676, l_ankle_roll: 0.0389, r_hip_yaw: -0.0631, r_hip_roll: 0.0937, r_hip_pitch: -0.099, r_knee: 0.6082, r_ankle_pitch: 0.7789,
    r_ankle_roll: -0.0675}
- beat: 8.625
  pose: {head_pan: -0.0037, head_tilt: -0.0586, l_shoulder_pitch: 0.5569, l_shoulder_roll: 0.4004, l_elbow: 1.0694, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.4571, r_elbow: 1.3685, l_hip_yaw: -0.0569,
    l_hip_roll: -0.0256, l_hip_pitch: 0.8603, l_knee: 0.6339, l_ankle_pitch: -0.164, l_ankle_roll: 0.043, r_hip_yaw: -0.0502, r_hip_roll: 0.0809, r_hip_pitch: -0.1034, r_knee: 0.616, r_ankle_pitch: 0.782,
    r_ankle_roll: -0.0637}
- beat: 8.75
  pose: {head_pan: -0.0026, head_tilt: -0.0529, l_shoulder_pitch: 0.6823, l_shoulder_roll: 0.4212, l_elbow: 0.9985, r_shoulder_pitch: 0.0674, r_shoulder_roll: -0.4626, r_elbow: 1.2725, l_hip_yaw: -0.0347,
    l_hip_roll: -0.0422, l_hip_pitch: 0.8419, l_knee: 0.6319, l_ankle_pitch: -0.1587, l_ankle_roll: 0.0489, r_hip_yaw: -0.0292, r_hip_roll: 0.0647, r_hip_pitch: -0.1075, r_knee: 0.6262, r_ankle_pitch: 0.785,
    r_ankle_roll: -0.0581}
- beat: 8.875
  pose: {head_pan: -0.0005, head_tilt: -0.0423, l_shoulder_pitch: 0.8095, l_shoulder_roll: 0.4106, l_elbow: 0.9017, r_shoulder_pitch: 0.1801, r_shoulder_roll: -0.4514, r_elbow: 1.1562, l_hip_yaw: -0.0061,
    l_hip_roll: -0.0629, l_hip_pitch: 0.8202, l_knee: 0.6273, l_ankle_pitch: -0.1533, l_ankle_roll: 0.0566, r_hip_yaw: -0.0018, r_hip_roll: 0.0439, r_hip_pitch: -0.1095, r_knee: 0.6398, r_ankle_pitch: 0.7888,
    r_ankle_roll: -0.0503}
- beat: 9
  pose: {head_pan: 0.0032, head_tilt: -0.0273, l_shoulder_pitch: 0.9352, l_shoulder_roll: 0.3753, l_elbow: 0.7849, r_shoulder_pitch: 0.2832, r_shoulder_roll: -0.4277, r_elbow: 1.0415, l_hip_yaw: 0.0271,
    l_hip_roll: -0.0872, l_hip_pitch: 0.7966, l_knee: 0.6207, l_ankle_pitch: -0.1477, l_ankle_roll: 0.0659, r_hip_yaw: 0.0301, r_hip_roll: 0.019, r_hip_pitch: -0.1096, r_knee: 0.6558, r_ankle_pitch: 0.7935,
    r_ankle_roll: -0.0403}
- beat: 9.125
  pose: {head_pan: 0.0074, head_tilt: -0.0149, l_shoulder_pitch: 1.051, l_shoulder_roll: 0.3386, l_elbow: 0.6705, r_shoulder_pitch: 0.3388, r_shoulder_roll: -0.4096, r_elbow: 0.9673, l_hip_yaw: 0.0628,
    l_hip_roll: -0.1104, l_hip_pitch: 0.7735, l_knee: 0.6174, l_ankle_pitch: -0.1391, l_ankle_roll: 0.0748, r_hip_yaw: 0.0646, r_hip_roll: -0.0054, r_hip_pitch: -0.1115, r_knee: 0.6691, r_ankle_pitch: 0.7975,
    r_ankle_roll: -0.0301}
- beat: 9.25
  pose: {head_pan: 0.0104, head_tilt: -0.0127, l_shoulder_pitch: 1.1332, l_shoulder_roll: 0.3231, l_elbow: 0.5991, r_shoulder_pitch: 0.3196, r_shoulder_roll: -0.415, r_elbow: 0.9775, l_hip_yaw: 0.0982,
    l_hip_roll: -0.1281, l_hip_pitch: 0.7529, l_knee: 0.6228, l_ankle_pitch: -0.1244, l_ankle_roll: 0.0815, r_hip_yaw: 0.0988, r_hip_roll: -0.0249, r_hip_pitch: -0.1198, r_knee: 0.6738, r_ankle_pitch: 0.7993,
    r_ankle_roll: -0.0218}
- beat: 9.375
  pose: {head_pan: 0.0122, head_tilt: -0.0214, l_shoulder_pitch: 1.1614, l_shoulder_roll: 0.3284, l_elbow: 0.6127, r_shoulder_pitch: 0.2336, r_shoulder_roll: -0.4492, r_elbow: 1.0668, l_hip_yaw: 0.13, l_hip_roll: -0.141,
    l_hip_pitch: 0.7351, l_knee: 0.6357, l_ankle_pitch: -0.1052, l_ankle_roll: 0.0861, r_hip_yaw: 0.1295, r_hip_roll: -0.0396, r_hip_pitch: -0.1345, r_knee: 0.6708, r_ankle_pitch: 0.7995, r_ankle_roll: -0.0153}
- beat: 9.5
  pose: {head_pan: 0.0136, head_tilt: -0.0349, l_shoulder_pitch: 1.1523, l_shoulder_roll: 0.3262, l_elbow: 0.6834, r_shoulder_pitch: 0.1182, r_shoulder_roll: -0.4932, r_elbow: 1.1843, l_hip_yaw: 0.1565,
    l_hip_roll: -0.1509, l_hip_pitch: 0.7213, l_knee: 0.6486, l_ankle_pitch: -0.0873, l_ankle_roll: 0.0898, r_hip_yaw: 0.1551, r_hip_roll: -0.0514, r_hip_pitch: -0.1481, r_knee: 0.6656, r_ankle_pitch: 0.7993,
    r_ankle_roll: -0.0097}
- beat: 9.625
  pose: {head_pan: 0.0137, head_tilt: -0.0486, l_shoulder_pitch: 1.1389, l_shoulder_roll: 0.29, l_elbow: 0.7279, r_shoulder_pitch: 0.0049, r_shoulder_roll: -0.5136, r_elbow: 1.2894, l_hip_yaw: 0.1796, l_hip_roll: -0.1557,
    l_hip_pitch: 0.714, l_knee: 0.656, l_ankle_pitch: -0.0756, l_ankle_roll: 0.0918, r_hip_yaw: 0.1778, r_hip_roll: -0.058, r_hip_pitch: -0.1525, r_knee: 0.6621, r_ankle_pitch: 0.7972, r_ankle_roll: -0.0059}
- beat: 9.75
  pose: {head_pan: 0.0116, head_tilt: -0.06, l_shoulder_pitch: 1.1397, l_shoulder_roll: 0.2317, l_elbow: 0.6968, r_shoulder_pitch: -0.0747, r_shoulder_roll: -0.4946, r_elbow: 1.3416, l_hip_yaw: 0.206, l_hip_roll: -0.1542,
    l_hip_pitch: 0.713, l_knee: 0.6561, l_ankle_pitch: -0.0709, l_ankle_roll: 0.0914, r_hip_yaw: 0.2046, r_hip_roll: -0.0588, r_hip_pitch: -0.1434, r_knee: 0.6617, r_ankle_pitch: 0.7913, r_ankle_roll: -0.004}
- beat: 9.875
  pose: {head_pan: 0.0092, head_tilt: -0.0657, l_shoulder_pitch: 1.14, l_shoulder_roll: 0.1848, l_elbow: 0.6242, r_shoulder_pitch: -0.102, r_shoulder_roll: -0.4489, r_elbow: 1.3278, l_hip_yaw: 0.2411, l_hip_roll: -0.1499,
    l_hip_pitch: 0.7161, l_knee: 0.6474, l_ankle_pitch: -0.0725, l_ankle_roll: 0.0894, r_hip_yaw: 0.2407, r_hip_roll: -0.0579, r_hip_pitch: -0.1195, r_knee: 0.6664, r_ankle_pitch: 0.7821, r_ankle_roll: -0.0026}
- beat: 10
  pose: {head_pan: 0.0079, head_tilt: -0.0665, l_shoulder_pitch: 1.1245, l_shoulder_roll: 0.1654, l_elbow: 0.5836, r_shoulder_pitch: -0.1121, r_shoulder_roll: -0.406, r_elbow: 1.3112, l_hip_yaw: 0.2808,
    l_hip_roll: -0.1476, l_hip_pitch: 0.7194, l_knee: 0.6352, l_ankle_pitch: -0.0759, l_ankle_roll: 0.0872, r_hip_yaw: 0.2815, r_hip_roll: -0.06, r_hip_pitch: -0.0905, r_knee: 0.6738, r_ankle_pitch: 0.7726,
    r_ankle_roll: -0.0004}
- beat: 10.125
  pose: {head_pan: 0.0058, head_tilt: -0.0648, l_shoulder_pitch: 1.0988, l_shoulder_roll: 0.1655, l_elbow: 0.5859, r_shoulder_pitch: -0.1275, r_shoulder_roll: -0.3792, r_elbow: 1.3197, l_hip_yaw: 0.3207,
    l_hip_roll: -0.1471, l_hip_pitch: 0.7212, l_knee: 0.6258, l_ankle_pitch: -0.0769, l_ankle_roll: 0.0852, r_hip_yaw: 0.3221, r_hip_roll: -0.0644, r_hip_pitch: -0.0655, r_knee: 0.6798, r_ankle_pitch: 0.7637,
    r_ankle_roll: 0.0026}
- beat: 10.25
  pose: {head_pan: 0.0028, head_tilt: -0.0627, l_shoulder_pitch: 1.077, l_shoulder_roll: 0.1658, l_elbow: 0.5854, r_shoulder_pitch: -0.1404, r_shoulder_roll: -0.3665, r_elbow: 1.3276, l_hip_yaw: 0.3589,
    l_hip_roll: -0.1466, l_hip_pitch: 0.7213, l_knee: 0.6208, l_ankle_pitch: -0.0749, l_ankle_roll: 0.0834, r_hip_yaw: 0.3608, r_hip_roll: -0.0692, r_hip_pitch: -0.0469, r_knee: 0.6832, r_ankle_pitch: 0.7555,
    r_ankle_roll: 0.006}
- beat: 10.375
  pose: {head_pan: -0.0004, head_tilt: -0.0611, l_shoulder_pitch: 1.0629, l_shoulder_roll: 0.1628, l_elbow: 0.5691, r_shoulder_pitch: -0.1428, r_shoulder_roll: -0.3659, r_elbow: 1.3216, l_hip_yaw: 0.3937,
    l_hip_roll: -0.1457, l_hip_pitch: 0.7197, l_knee: 0.62, l_ankle_pitch: -0.0704, l_ankle_roll: 0.0818, r_hip_yaw: 0.3958, r_hip_roll: -0.0735, r_hip_pitch: -0.035, r_knee: 0.6841, r_ankle_pitch: 0.7482,
    r_ankle_roll: 0.0095}
- beat: 10.5
  pose: {head_pan: -0.0033, head_tilt: -0.0611, l_shoulder_pitch: 1.0528, l_shoulder_roll: 0.1586, l_elbow: 0.5518, r_shoulder_pitch: -0.144, r_shoulder_roll: -0.3685, r_elbow: 1.3126, l_hip_yaw: 0.4225,
    l_hip_roll: -0.1437, l_hip_pitch: 0.7179, l_knee: 0.6218, l_ankle_pitch: -0.0649, l_ankle_roll: 0.08, r_hip_yaw: 0.4246, r_hip_roll: -0.0759, r_hip_pitch: -0.0281, r_knee: 0.6831, r_ankle_pitch: 0.742,
    r_ankle_roll: 0.0122}
- beat: 10.625
  pose: {head_pan: -0.0051, head_tilt: -0.0629, l_shoulder_pitch: 1.0453, l_shoulder_roll: 0.1529, l_elbow: 0.5398, r_shoulder_pitch: -0.1512, r_shoulder_roll: -0.3715, r_elbow: 1.3099, l_hip_yaw: 0.442,
    l_hip_roll: -0.1401, l_hip_pitch: 0.7165, l_knee: 0.626, l_ankle_pitch: -0.0593, l_ankle_roll: 0.078, r_hip_yaw: 0.4441, r_hip_roll: -0.0753, r_hip_pitch: -0.0263, r_knee: 0.68, r_ankle_pitch: 0.7373,
    r_ankle_roll: 0.0132}
- beat: 10.75
  pose: {head_pan: -0.0059, head_tilt: -0.0644, l_shoulder_pitch: 1.0397, l_shoulder_roll: 0.1462, l_elbow: 0.5323, r_shoulder_pitch: -0.1596, r_shoulder_roll: -0.3757, r_elbow: 1.3113, l_hip_yaw: 0.4541,
    l_hip_roll: -0.1355, l_hip_pitch: 0.7157, l_knee: 0.6312, l_ankle_pitch: -0.0541, l_ankle_roll: 0.076, r_hip_yaw: 0.456, r_hip_roll: -0.0726, r_hip_pitch: -0.0277, r_knee: 0.6761, r_ankle_pitch: 0.7339,
    r_ankle_roll: 0.0131}
- beat: 10.875
  pose: {head_pan: -0.0062, head_tilt: -0.0629, l_shoulder_pitch: 1.0365, l_shoulder_roll: 0.1398, l_elbow: 0.5304, r_shoulder_pitch: -0.1622, r_shoulder_roll: -0.3817, r_elbow: 1.3109, l_hip_yaw: 0.4592,
    l_hip_roll: -0.1309, l_hip_pitch: 0.7157, l_knee: 0.6361, l_ankle_pitch: -0.0503, l_ankle_roll: 0.0744, r_hip_yaw: 0.4611, r_hip_roll: -0.0688, r_hip_pitch: -0.0303, r_knee: 0.6723, r_ankle_pitch: 0.7317,
    r_ankle_roll: 0.0123}
- beat: 11
  pose: {head_pan: -0.0077, head_tilt: -0.0589, l_shoulder_pitch: 1.0359, l_shoulder_roll: 0.1325, l_elbow: 0.5326, r_shoulder_pitch: -0.1584, r_shoulder_roll: -0.3885, r_elbow: 1.308, l_hip_yaw: 0.4577,
    l_hip_roll: -0.1272, l_hip_pitch: 0.7168, l_knee: 0.6393, l_ankle_pitch: -0.0488, l_ankle_roll: 0.0736, r_hip_yaw: 0.4595, r_hip_roll: -0.0647, r_hip_pitch: -0.0328, r_knee: 0.6695, r_ankle_pitch: 0.7308,
    r_ankle_roll: 0.011}
- beat: 11.125
  pose: {head_pan: -0.0115, head_tilt: -0.0558, l_shoulder_pitch: 1.0376, l_shoulder_roll: 0.1216, l_elbow: 0.5361, r_shoulder_pitch: -0.1514, r_shoulder_roll: -0.3951, r_elbow: 1.3049, l_hip_yaw: 0.447,
    l_hip_roll: -0.1254, l_hip_pitch: 0.7193, l_knee: 0.6402, l_ankle_pitch: -0.0504, l_ankle_roll: 0.0738, r_hip_yaw: 0.4488, r_hip_roll: -0.061, r_hip_pitch: -0.0353, r_knee: 0.6679, r_ankle_pitch: 0.7317,
    r_ankle_roll: 0.0094}
- beat: 11.25
  pose: {head_pan: -0.017, head_tilt: -0.057, l_shoulder_pitch: 1.0392, l_shoulder_roll: 0.108, l_elbow: 0.5403, r_shoulder_pitch: -0.1452, r_shoulder_roll: -0.4021, r_elbow: 1.302, l_hip_yaw: 0.4257, l_hip_roll: -0.1252,
    l_hip_pitch: 0.7228, l_knee: 0.6394, l_ankle_pitch: -0.0546, l_ankle_roll: 0.0752, r_hip_yaw: 0.4276, r_hip_roll: -0.0573, r_hip_pitch: -0.039, r_knee: 0.6673, r_ankle_pitch: 0.7348, r_ankle_roll: 0.0073}
- beat: 11.375
  pose: {head_pan: -0.0226, head_tilt: -0.0623, l_shoulder_pitch: 1.04, l_shoulder_roll: 0.0949, l_elbow: 0.5443, r_shoulder_pitch: -0.1431, r_shoulder_roll: -0.412, r_elbow: 1.2993, l_hip_yaw: 0.3943,
    l_hip_roll: -0.1263, l_hip_pitch: 0.7268, l_knee: 0.6382, l_ankle_pitch: -0.0605, l_ankle_roll: 0.0774, r_hip_yaw: 0.3964, r_hip_roll: -0.0535, r_hip_pitch: -0.0456, r_knee: 0.6669, r_ankle_pitch: 0.7403,
    r_ankle_roll: 0.0046}
- beat: 11.5
  pose: {head_pan: -0.0268, head_tilt: -0.0673, l_shoulder_pitch: 1.0427, l_shoulder_roll: 0.0857, l_elbow: 0.5444, r_shoulder_pitch: -0.1448, r_shoulder_roll: -0.4274, r_elbow: 1.2978, l_hip_yaw: 0.3562,
    l_hip_roll: -0.1279, l_hip_pitch: 0.7308, l_knee: 0.6375, l_ankle_pitch: -0.067, l_ankle_roll: 0.0799, r_hip_yaw: 0.3582, r_hip_roll: -0.0496, r_hip_pitch: -0.0552, r_knee: 0.6662, r_ankle_pitch: 0.7474,
    r_ankle_roll: 0.0015}
- beat: 11.625
  pose: {head_pan: -0.0301, head_tilt: -0.0691, l_shoulder_pitch: 1.0495, l_shoulder_roll: 0.0819, l_elbow: 0.5386, r_shoulder_pitch: -0.146, r_shoulder_roll: -0.4477, r_elbow: 1.2979, l_hip_yaw: 0.3162,
    l_hip_roll: -0.1296, l_hip_pitch: 0.7346, l_knee: 0.6373, l_ankle_pitch: -0.0735, l_ankle_roll: 0.0823, r_hip_yaw: 0.3182, r_hip_roll: -0.0459, r_hip_pitch: -0.0663, r_knee: 0.6652, r_ankle_pitch: 0.7551,
    r_ankle_roll: -0.0015}
- beat: 11.75
  pose: {head_pan: -0.0333, head_tilt: -0.069, l_shoulder_pitch: 1.0599, l_shoulder_roll: 0.0842, l_elbow: 0.5294, r_shoulder_pitch: -0.1426, r_shoulder_roll: -0.4691, r_elbow: 1.2996, l_hip_yaw: 0.2785,
    l_hip_roll: -0.1304, l_hip_pitch: 0.7382, l_knee: 0.6378, l_ankle_pitch: -0.0794, l_ankle_roll: 0.084, r_hip_yaw: 0.2804, r_hip_roll: -0.0421, r_hip_pitch: -0.0776, r_knee: 0.6637, r_ankle_pitch: 0.7622,
    r_ankle_roll: -0.0043}
- beat: 11.875
  pose: {head_pan: -0.0374, head_tilt: -0.0713, l_shoulder_pitch: 1.0707, l_shoulder_roll: 0.0907, l_elbow: 0.5216, r_shoulder_pitch: -0.1354, r_shoulder_roll: -0.4868, r_elbow: 1.3033, l_hip_yaw: 0.2447,
    l_hip_roll: -0.1297, l_hip_pitch: 0.7416, l_knee: 0.6399, l_ankle_pitch: -0.0838, l_ankle_roll: 0.0849, r_hip_yaw: 0.2464, r_hip_roll: -0.0375, r_hip_pitch: -0.0893, r_knee: 0.6612, r_ankle_pitch: 0.7682,
    r_ankle_roll: -0.0073}
- beat: 12
  pose: {head_pan: -0.0424, head_tilt: -0.0791, l_shoulder_pitch: 1.078, l_shoulder_roll: 0.0983, l_elbow: 0.5181, r_shoulder_pitch: -0.1281, r_shoulder_roll: -0.4978, r_elbow: 1.3083, l_hip_yaw: 0.215,
    l_hip_roll: -0.1279, l_hip_pitch: 0.7436, l_knee: 0.6455, l_ankle_pitch: -0.0853, l_ankle_roll: 0.085, r_hip_yaw: 0.2162, r_hip_roll: -0.0327, r_hip_pitch: -0.1038, r_knee: 0.6569, r_ankle_pitch: 0.7734,
    r_ankle_roll: -0.0102}
- beat: 12.125
  pose: {head_pan: -0.0466, head_tilt: -0.0902, l_shoulder_pitch: 1.0796, l_shoulder_roll: 0.1036, l_elbow: 0.5184, r_shoulder_pitch: -0.1228, r_shoulder_roll: -0.5027, r_elbow: 1.3107, l_hip_yaw: 0.1877,
    l_hip_roll: -0.127, l_hip_pitch: 0.7436, l_knee: 0.6539, l_ankle_pitch: -0.0839, l_ankle_roll: 0.0852, r_hip_yaw: 0.1883, r_hip_roll: -0.0293, r_hip_pitch: -0.1216, r_knee: 0.6515, r_ankle_pitch: 0.7789,
    r_ankle_roll: -0.0125}
- beat: 12.25
  pose: {head_pan: -0.0477, head_tilt: -0.0995, l_shoulder_pitch: 1.0759, l_shoulder_roll: 0.1047, l_elbow: 0.5216, r_shoulder_pitch: -0.1201, r_shoulder_roll: -0.4992, r_elbow: 1.3063, l_hip_yaw: 0.1626,
    l_hip_roll: -0.1282, l_hip_pitch: 0.7421, l_knee: 0.6629, l_ankle_pitch: -0.0813, l_ankle_roll: 0.0859, r_hip_yaw: 0.1623, r_hip_roll: -0.0284, r_hip_pitch: -0.1406, r_knee: 0.6463, r_ankle_pitch: 0.7847,
    r_ankle_roll: -0.0138}
- beat: 12.375
  pose: {head_pan: -0.0462, head_tilt: -0.1037, l_shoulder_pitch: 1.0721, l_shoulder_roll: 0.1034, l_elbow: 0.5272, r_shoulder_pitch: -0.1185, r_shoulder_roll: -0.4883, r_elbow: 1.2972, l_hip_yaw: 0.1391,
    l_hip_roll: -0.1305, l_hip_pitch: 0.7415, l_knee: 0.6685, l_ankle_pitch: -0.0809, l_ankle_roll: 0.0869, r_hip_yaw: 0.1383, r_hip_roll: -0.0291, r_hip_pitch: -0.1552, r_knee: 0.6429, r_ankle_pitch: 0.7903,
    r_ankle_roll: -0.0145}
- beat: 12.5
  pose: {head_pan: -0.0431, head_tilt: -0.1025, l_shoulder_pitch: 1.0725, l_shoulder_roll: 0.1016, l_elbow: 0.5339, r_shoulder_pitch: -0.1142, r_shoulder_roll: -0.4729, r_elbow: 1.2893, l_hip_yaw: 0.1191,
    l_hip_roll: -0.1341, l_hip_pitch: 0.7438, l_knee: 0.6643, l_ankle_pitch: -0.0869, l_ankle_roll: 0.088, r_hip_yaw: 0.1184, r_hip_roll: -0.0316, r_hip_pitch: -0.1575, r_knee: 0.6448, r_ankle_pitch: 0.7949,
    r_ankle_roll: -0.0144}
- beat: 12.625
  pose: {head_pan: -0.0406, head_tilt: -0.0999, l_shoulder_pitch: 1.0771, l_shoulder_roll: 0.1004, l_elbow: 0.539, r_shoulder_pitch: -0.1043, r_shoulder_roll: -0.4588, r_elbow: 1.2871, l_hip_yaw: 0.1034,
    l_hip_roll: -0.1382, l_hip_pitch: 0.7489, l_knee: 0.6501, l_ankle_pitch: -0.0996, l_ankle_roll: 0.0893, r_hip_yaw: 0.1034, r_hip_roll: -0.0351, r_hip_pitch: -0.1468, r_knee: 0.6524, r_ankle_pitch: 0.7983,
    r_ankle_roll: -0.0138}
- beat: 12.75
  pose: {head_pan: -0.0399, head_tilt: -0.0993, l_shoulder_pitch: 1.0867, l_shoulder_roll: 0.1021, l_elbow: 0.542, r_shoulder_pitch: -0.0876, r_shoulder_roll: -0.4469, r_elbow: 1.2906, l_hip_yaw: 0.094,
    l_hip_roll: -0.1396, l_hip_pitch: 0.7581, l_knee: 0.6277, l_ankle_pitch: -0.1181, l_ankle_roll: 0.0896, r_hip_yaw: 0.0952, r_hip_roll: -0.0362, r_hip_pitch: -0.1225, r_knee: 0.6649, r_ankle_pitch: 0.7995,
    r_ankle_roll: -0.0138}
- beat: 12.875
  pose: {head_pan: -0.0407, head_tilt: -0.1014, l_shoulder_pitch: 1.0972, l_shoulder_roll: 0.1073, l_elbow: 0.5424, r_shoulder_pitch: -0.0697, r_shoulder_roll: -0.4347, r_elbow: 1.2954, l_hip_yaw: 0.0905,
    l_hip_roll: -0.1365, l_hip_pitch: 0.7697, l_knee: 0.6057, l_ankle_pitch: -0.1365, l_ankle_roll: 0.0882, r_hip_yaw: 0.0934, r_hip_roll: -0.033, r_hip_pitch: -0.0936, r_knee: 0.6773, r_ankle_pitch: 0.7982,
    r_ankle_roll: -0.0153}
- beat: 13
  pose: {head_pan: -0.0419, head_tilt: -0.1045, l_shoulder_pitch: 1.1006, l_shoulder_roll: 0.1138, l_elbow: 0.5391, r_shoulder_pitch: -0.0599, r_shoulder_roll: -0.4217, r_elbow: 1.2999, l_hip_yaw: 0.0938,
    l_hip_roll: -0.13, l_hip_pitch: 0.7802, l_knee: 0.5908, l_ankle_pitch: -0.149, l_ankle_roll: 0.0856, r_hip_yaw: 0.098, r_hip_roll: -0.0266, r_hip_pitch: -0.0695, r_knee: 0.6852, r_ankle_pitch: 0.7946,
    r_ankle_roll: -0.0178}
- beat: 13.125
  pose: {head_pan: -0.0428, head_tilt: -0.1061, l_shoulder_pitch: 1.0934, l_shoulder_roll: 0.1183, l_elbow: 0.5347, r_shoulder_pitch: -0.0628, r_shoulder_roll: -0.4102, r_elbow: 1.3044, l_hip_yaw: 0.101,
    l_hip_roll: -0.124, l_hip_pitch: 0.7871, l_knee: 0.5838, l_ankle_pitch: -0.1547, l_ankle_roll: 0.0832, r_hip_yaw: 0.106, r_hip_roll: -0.0209, r_hip_pitch: -0.054, r_knee: 0.6882, r_ankle_pitch: 0.7905,
    r_ankle_roll: -0.02}
- beat: 13.25
  pose: {head_pan: -0.0439, head_tilt: -0.1053, l_shoulder_pitch: 1.0785, l_shoulder_roll: 0.1183, l_elbow: 0.5324, r_shoulder_pitch: -0.0755, r_shoulder_roll: -0.4039, r_elbow: 1.308, l_hip_yaw: 0.1093,
    l_hip_roll: -0.1211, l_hip_pitch: 0.7896, l_knee: 0.5827, l_ankle_pitch: -0.1548, l_ankle_roll: 0.082, r_hip_yaw: 0.1146, r_hip_roll: -0.0184, r_hip_pitch: -0.0478, r_knee: 0.6879, r_ankle_pitch: 0.7874,
    r_ankle_roll: -0.0208}
- beat: 13.375
  pose: {head_pan: -0.0453, head_tilt: -0.1033, l_shoulder_pitch: 1.0632, l_shoulder_roll: 0.1144, l_elbow: 0.5324, r_shoulder_pitch: -0.0894, r_shoulder_roll: -0.4046, r_elbow: 1.3099, l_hip_yaw: 0.1167,
    l_hip_roll: -0.1215, l_hip_pitch: 0.788, l_knee: 0.5855, l_ankle_pitch: -0.1512, l_ankle_roll: 0.0821, r_hip_yaw: 0.122, r_hip_roll: -0.0193, r_hip_pitch: -0.0489, r_knee: 0.686, r_ankle_pitch: 0.7858,
    r_ankle_roll: -0.0202}
- beat: 13.5
  pose: {head_pan: -0.0464, head_tilt: -0.101, l_shoulder_pitch: 1.0538, l_shoulder_roll: 0.1087, l_elbow: 0.5333, r_shoulder_pitch: -0.0987, r_shoulder_roll: -0.4119, r_elbow: 1.312, l_hip_yaw: 0.1232,
    l_hip_roll: -0.1248, l_hip_pitch: 0.7826, l_knee: 0.5915, l_ankle_pitch: -0.1445, l_ankle_roll: 0.0834, r_hip_yaw: 0.128, r_hip_roll: -0.023, r_hip_pitch: -0.0566, r_knee: 0.683, r_ankle_pitch: 0.7859,
    r_ankle_roll: -0.0185}
- beat: 13.625
  pose: {head_pan: -0.0469, head_tilt: -0.0988, l_shoulder_pitch: 1.0522, l_shoulder_roll: 0.1036, l_elbow: 0.5339, r_shoulder_pitch: -0.1018, r_shoulder_roll: -0.4226, r_elbow: 1.3153, l_hip_yaw: 0.1292,
    l_hip_roll: -0.1293, l_hip_pitch: 0.7744, l_knee: 0.6008, l_ankle_pitch: -0.1351, l_ankle_roll: 0.0853, r_hip_yaw: 0.1331, r_hip_roll: -0.0279, r_hip_pitch: -0.0699, r_knee: 0.6789, r_ankle_pitch: 0.787,
    r_ankle_roll: -0.0163}
- beat: 13.75
  pose: {head_pan: -0.0469, head_tilt: -0.0975, l_shoulder_pitch: 1.0545, l_shoulder_roll: 0.1001, l_elbow: 0.5339, r_shoulder_pitch: -0.1003, r_shoulder_roll: -0.4318, r_elbow: 1.3175, l_hip_yaw: 0.1344,
    l_hip_roll: -0.1331, l_hip_pitch: 0.7644, l_knee: 0.6141, l_ankle_pitch: -0.1228, l_ankle_roll: 0.0868, r_hip_yaw: 0.1372, r_hip_roll: -0.032, r_hip_pitch: -0.0886, r_knee: 0.6725, r_ankle_pitch: 0.7884,
    r_ankle_roll: -0.0144}
- beat: 13.875
  pose: {head_pan: -0.047, head_tilt: -0.0982, l_shoulder_pitch: 1.0547, l_shoulder_roll: 0.0978, l_elbow: 0.5349, r_shoulder_pitch: -0.0979, r_shoulder_roll: -0.4352, r_elbow: 1.3171, l_hip_yaw: 0.1377,
    l_hip_roll: -0.1343, l_hip_pitch: 0.7541, l_knee: 0.6329, l_ankle_pitch: -0.1074, l_ankle_roll: 0.0873, r_hip_yaw: 0.1391, r_hip_roll: -0.0331, r_hip_pitch: -0.1133, r_knee: 0.6628, r_ankle_pitch: 0.7897,
    r_ankle_roll: -0.0138}
- beat: 14
  pose: {head_pan: -0.0469, head_tilt: -0.1006, l_shoulder_pitch: 1.0493, l_shoulder_roll: 0.0963, l_elbow: 0.5402, r_shoulder_pitch: -0.095, r_shoulder_roll: -0.4318, r_elbow: 1.314, l_hip_yaw: 0.1373,
    l_hip_roll: -0.1333, l_hip_pitch: 0.7452, l_knee: 0.6534, l_ankle_pitch: -0.0919, l_ankle_roll: 0.087, r_hip_yaw: 0.1373, r_hip_roll: -0.032, r_hip_pitch: -0.1393, r_knee: 0.6519, r_ankle_pitch: 0.7911,
    r_ankle_roll: -0.0143}
- beat: 14.125
  pose: {head_pan: -0.0463, head_tilt: -0.1034, l_shoulder_pitch: 1.0382, l_shoulder_roll: 0.0954, l_elbow: 0.5517, r_shoulder_pitch: -0.0873, r_shoulder_roll: -0.4236, r_elbow: 1.3064, l_hip_yaw: 0.1322,
    l_hip_roll: -0.1337, l_hip_pitch: 0.7396, l_knee: 0.6665, l_ankle_pitch: -0.0827, l_ankle_roll: 0.0871, r_hip_yaw: 0.1313, r_hip_roll: -0.0319, r_hip_pitch: -0.1577, r_knee: 0.6452, r_ankle_pitch: 0.7934,
    r_ankle_roll: -0.0147}
- beat: 14.25
  pose: {head_pan: -0.0458, head_tilt: -0.1054, l_shoulder_pitch: 1.0278, l_shoulder_roll: 0.094, l_elbow: 0.5635, r_shoulder_pitch: -0.0739, r_shoulder_roll: -0.4154, r_elbow: 1.2979, l_hip_yaw: 0.1235,
    l_hip_roll: -0.137, l_hip_pitch: 0.7384, l_knee: 0.6662, l_ankle_pitch: -0.0838, l_ankle_roll: 0.0882, r_hip_yaw: 0.1223, r_hip_roll: -0.0348, r_hip_pitch: -0.162, r_knee: 0.6459, r_ankle_pitch: 0.7964,
    r_ankle_roll: -0.014}
- beat: 14.375
  pose: {head_pan: -0.0474, head_tilt: -0.1055, l_shoulder_pitch: 1.0286, l_shoulder_roll: 0.0894, l_elbow: 0.5681, r_shoulder_pitch: -0.0566, r_shoulder_roll: -0.4122, r_elbow: 1.2951, l_hip_yaw: 0.1111,
    l_hip_roll: -0.1419, l_hip_pitch: 0.7438, l_knee: 0.6489, l_ankle_pitch: -0.0982, l_ankle_roll: 0.0901, r_hip_yaw: 0.1108, r_hip_roll: -0.0393, r_hip_pitch: -0.1469, r_knee: 0.6559, r_ankle_pitch: 0.7994,
    r_ankle_roll: -0.0126}
- beat: 14.5
  pose: {head_pan: -0.0514, head_tilt: -0.1046, l_shoulder_pitch: 1.0415, l_shoulder_roll: 0.082, l_elbow: 0.5677, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.4165, r_elbow: 1.2984, l_hip_yaw: 0.0972,
    l_hip_roll: -0.1462, l_hip_pitch: 0.7544, l_knee: 0.6216, l_ankle_pitch: -0.1208, l_ankle_roll: 0.0918, r_hip_yaw: 0.0985, r_hip_roll: -0.0432, r_hip_pitch: -0.1184, r_knee: 0.672, r_ankle_pitch: 0.8023,
    r_ankle_roll: -0.0112}
- beat: 14.625
  pose: {head_pan: -0.0559, head_tilt: -0.1049, l_shoulder_pitch: 1.0618, l_shoulder_roll: 0.0741, l_elbow: 0.5657, r_shoulder_pitch: -0.0216, r_shoulder_roll: -0.4284, r_elbow: 1.3041, l_hip_yaw: 0.0848,
    l_hip_roll: -0.1487, l_hip_pitch: 0.7687, l_knee: 0.5903, l_ankle_pitch: -0.1469, l_ankle_roll: 0.0931, r_hip_yaw: 0.0881, r_hip_roll: -0.0454, r_hip_pitch: -0.0814, r_knee: 0.6926, r_ankle_pitch: 0.8051,
    r_ankle_roll: -0.0102}
- beat: 14.75
  pose: {head_pan: -0.0586, head_tilt: -0.1067, l_shoulder_pitch: 1.0797, l_shoulder_roll: 0.0682, l_elbow: 0.5623, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.4422, r_elbow: 1.3078, l_hip_yaw: 0.0756,
    l_hip_roll: -0.15, l_hip_pitch: 0.7833, l_knee: 0.5613, l_ankle_pitch: -0.1712, l_ankle_roll: 0.094, r_hip_yaw: 0.0808, r_hip_roll: -0.0465, r_hip_pitch: -0.0441, r_knee: 0.7135, r_ankle_pitch: 0.8078,
    r_ankle_roll: -0.0096}
- beat: 14.875
  pose: {head_pan: -0.0592, head_tilt: -0.1091, l_shoulder_pitch: 1.0882, l_shoulder_roll: 0.0673, l_elbow: 0.5574, r_shoulder_pitch: -0.013, r_shoulder_roll: -0.4539, r_elbow: 1.3088, l_hip_yaw: 0.0717,
    l_hip_roll: -0.15, l_hip_pitch: 0.7955, l_knee: 0.5405, l_ankle_pitch: -0.1887, l_ankle_roll: 0.0943, r_hip_yaw: 0.0785, r_hip_roll: -0.0464, r_hip_pitch: -0.014, r_knee: 0.73, r_ankle_pitch: 0.8094,
    r_ankle_roll: -0.0095}
- beat: 15
  pose: {head_pan: -0.0594, head_tilt: -0.1105, l_shoulder_pitch: 1.0882, l_shoulder_roll: 0.0713, l_elbow: 0.552, r_shoulder_pitch: -0.0182, r_shoulder_roll: -0.4615, r_elbow: 1.3089, l_hip_yaw: 0.0728,
    l_hip_roll: -0.1487, l_hip_pitch: 0.8039, l_knee: 0.5282, l_ankle_pitch: -0.1989, l_ankle_roll: 0.0939, r_hip_yaw: 0.0808, r_hip_roll: -0.0453, r_hip_pitch: 0.0067, r_knee: 0.7401, r_ankle_pitch: 0.8094,
    r_ankle_roll: -0.0098}
- beat: 15.125
  pose: {head_pan: -0.0604, head_tilt: -0.1106, l_shoulder_pitch: 1.0804, l_shoulder_roll: 0.0784, l_elbow: 0.5458, r_shoulder_pitch: -0.0242, r_shoulder_roll: -0.4651, r_elbow: 1.3107, l_hip_yaw: 0.0784,
    l_hip_roll: -0.1468, l_hip_pitch: 0.807, l_knee: 0.5256, l_ankle_pitch: -0.2007, l_ankle_roll: 0.0931, r_hip_yaw: 0.0868, r_hip_roll: -0.0436, r_hip_pitch: 0.0144, r_knee: 0.7419, r_ankle_pitch: 0.8074,
    r_ankle_roll: -0.0104}
- beat: 15.25
  pose: {head_pan: -0.0623, head_tilt: -0.1104, l_shoulder_pitch: 1.0681, l_shoulder_roll: 0.0851, l_elbow: 0.5405, r_shoulder_pitch: -0.0302, r_shoulder_roll: -0.4676, r_elbow: 1.315, l_hip_yaw: 0.085,
    l_hip_roll: -0.1449, l_hip_pitch: 0.8051, l_knee: 0.5309, l_ankle_pitch: -0.1957, l_ankle_roll: 0.0923, r_hip_yaw: 0.0931, r_hip_roll: -0.0419, r_hip_pitch: 0.0097, r_knee: 0.7367, r_ankle_pitch: 0.8047,
    r_ankle_roll: -0.011}
- beat: 15.375
  pose: {head_pan: -0.0646, head_tilt: -0.1105, l_shoulder_pitch: 1.055, l_shoulder_roll: 0.0903, l_elbow: 0.5377, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.4706, r_elbow: 1.32, l_hip_yaw: 0.0887,
    l_hip_roll: -0.143, l_hip_pitch: 0.7986, l_knee: 0.5443, l_ankle_pitch: -0.1846, l_ankle_roll: 0.0915, r_hip_yaw: 0.0959, r_hip_roll: -0.04, r_hip_pitch: -0.0083, r_knee: 0.7249, r_ankle_pitch: 0.8023,
    r_ankle_roll: -0.0117}
- beat: 15.5
  pose: {head_pan: -0.0665, head_tilt: -0.1105, l_shoulder_pitch: 1.0453, l_shoulder_roll: 0.0937, l_elbow: 0.5338, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.474, r_elbow: 1.3232, l_hip_yaw: 0.0877,
    l_hip_roll: -0.1408, l_hip_pitch: 0.7894, l_knee: 0.5641, l_ankle_pitch: -0.1692, l_ankle_roll: 0.0907, r_hip_yaw: 0.0935, r_hip_roll: -0.0376, r_hip_pitch: -0.0367, r_knee: 0.7085, r_ankle_pitch: 0.8008,
    r_ankle_roll: -0.0127}
- beat: 15.625
  pose: {head_pan: -0.0672, head_tilt: -0.1093, l_shoulder_pitch: 1.0416, l_shoulder_roll: 0.0952, l_elbow: 0.5278, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.4775, r_elbow: 1.3241, l_hip_yaw: 0.0808,
    l_hip_roll: -0.1391, l_hip_pitch: 0.7793, l_knee: 0.5875, l_ankle_pitch: -0.1523, l_ankle_roll: 0.0901, r_hip_yaw: 0.0849, r_hip_roll: -0.0355, r_hip_pitch: -0.0712, r_knee: 0.6906, r_ankle_pitch: 0.801,
    r_ankle_roll: -0.0137}
- beat: 15.75
  pose: {head_pan: -0.0662, head_tilt: -0.1062, l_shoulder_pitch: 1.0436, l_shoulder_roll: 0.0958, l_elbow: 0.5224, r_shoulder_pitch: -0.0456, r_shoulder_roll: -0.4801, r_elbow: 1.3216, l_hip_yaw: 0.0691,
    l_hip_roll: -0.1389, l_hip_pitch: 0.7705, l_knee: 0.6091, l_ankle_pitch: -0.1376, l_ankle_roll: 0.09, r_hip_yaw: 0.0716, r_hip_roll: -0.0346, r_hip_pitch: -0.1042, r_knee: 0.6752, r_ankle_pitch: 0.803,
    r_ankle_roll: -0.0143}
- beat: 15.875
  pose: {head_pan: -0.0639, head_tilt: -0.1026, l_shoulder_pitch: 1.0494, l_shoulder_roll: 0.0971, l_elbow: 0.5193, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.4789, r_elbow: 1.3146, l_hip_yaw: 0.0561,
    l_hip_roll: -0.1396, l_hip_pitch: 0.7649, l_knee: 0.6242, l_ankle_pitch: -0.1282, l_ankle_roll: 0.0902, r_hip_yaw: 0.0574, r_hip_roll: -0.0347, r_hip_pitch: -0.1285, r_knee: 0.665, r_ankle_pitch: 0.8058,
    r_ankle_roll: -0.0146}
- beat: 16
  pose: {head_pan: -0.0614, head_tilt: -0.1005, l_shoulder_pitch: 1.055, l_shoulder_roll: 0.0985, l_elbow: 0.5182, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.4742, r_elbow: 1.3066, l_hip_yaw: 0.0454,
    l_hip_roll: -0.1401, l_hip_pitch: 0.7627, l_knee: 0.6321, l_ankle_pitch: -0.124, l_ankle_roll: 0.0903, r_hip_yaw: 0.0461, r_hip_roll: -0.0348, r_hip_pitch: -0.142, r_knee: 0.6597, r_ankle_pitch: 0.8081,
    r_ankle_roll: -0.0149}
