# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_001_004
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 1-4
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.001, head_tilt: -0.1608, l_shoulder_pitch: -0.0222, l_shoulder_roll: 0.17, l_elbow: 0.2866, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1196, r_elbow: 0.322, l_hip_yaw: 0.0301,
    l_hip_roll: 0.0355, l_hip_pitch: 0.2239, l_knee: 0.7418, l_ankle_pitch: 0.4896, l_ankle_roll: 0.0122, r_hip_yaw: 0.028, r_hip_roll: 0.1087, r_hip_pitch: 0.3025, r_knee: 0.6797, r_ankle_pitch: 0.3488,
    r_ankle_roll: -0.061}
- beat: 0.125
  pose: {head_pan: -0.0011, head_tilt: -0.1615, l_shoulder_pitch: -0.0275, l_shoulder_roll: 0.1682, l_elbow: 0.2794, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.1199, r_elbow: 0.3209, l_hip_yaw: 0.028,
    l_hip_roll: 0.0351, l_hip_pitch: 0.2235, l_knee: 0.7419, l_ankle_pitch: 0.4898, l_ankle_roll: 0.0124, r_hip_yaw: 0.0259, r_hip_roll: 0.1084, r_hip_pitch: 0.3014, r_knee: 0.68, r_ankle_pitch: 0.3498,
    r_ankle_roll: -0.0609}
- beat: 0.25
  pose: {head_pan: -0.0012, head_tilt: -0.1624, l_shoulder_pitch: -0.0357, l_shoulder_roll: 0.1685, l_elbow: 0.2758, r_shoulder_pitch: -0.0279, r_shoulder_roll: -0.121, r_elbow: 0.3196, l_hip_yaw: 0.024,
    l_hip_roll: 0.0347, l_hip_pitch: 0.2232, l_knee: 0.742, l_ankle_pitch: 0.4897, l_ankle_roll: 0.0126, r_hip_yaw: 0.0219, r_hip_roll: 0.1079, r_hip_pitch: 0.2997, r_knee: 0.6803, r_ankle_pitch: 0.3512,
    r_ankle_roll: -0.0607}
- beat: 0.375
  pose: {head_pan: -0.0014, head_tilt: -0.1638, l_shoulder_pitch: -0.0461, l_shoulder_roll: 0.1713, l_elbow: 0.2782, r_shoulder_pitch: -0.0261, r_shoulder_roll: -0.1227, r_elbow: 0.316, l_hip_yaw: 0.0185,
    l_hip_roll: 0.0337, l_hip_pitch: 0.2235, l_knee: 0.7418, l_ankle_pitch: 0.489, l_ankle_roll: 0.013, r_hip_yaw: 0.0163, r_hip_roll: 0.107, r_hip_pitch: 0.2983, r_knee: 0.6807, r_ankle_pitch: 0.3528,
    r_ankle_roll: -0.0604}
- beat: 0.5
  pose: {head_pan: -0.0015, head_tilt: -0.1652, l_shoulder_pitch: -0.0586, l_shoulder_roll: 0.1761, l_elbow: 0.2875, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.1238, r_elbow: 0.3104, l_hip_yaw: 0.0122,
    l_hip_roll: 0.0318, l_hip_pitch: 0.2244, l_knee: 0.741, l_ankle_pitch: 0.4875, l_ankle_roll: 0.0136, r_hip_yaw: 0.01, r_hip_roll: 0.1052, r_hip_pitch: 0.2977, r_knee: 0.6813, r_ankle_pitch: 0.3544,
    r_ankle_roll: -0.0599}
- beat: 0.625
  pose: {head_pan: -0.001, head_tilt: -0.1656, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.1826, l_elbow: 0.3008, r_shoulder_pitch: -0.0203, r_shoulder_roll: -0.1229, r_elbow: 0.3043, l_hip_yaw: 0.0061,
    l_hip_roll: 0.0289, l_hip_pitch: 0.2254, l_knee: 0.7391, l_ankle_pitch: 0.4854, l_ankle_roll: 0.0144, r_hip_yaw: 0.004, r_hip_roll: 0.1024, r_hip_pitch: 0.298, r_knee: 0.6825, r_ankle_pitch: 0.356,
    r_ankle_roll: -0.0591}
- beat: 0.75
  pose: {head_pan: -0.0001, head_tilt: -0.1646, l_shoulder_pitch: -0.0827, l_shoulder_roll: 0.1903, l_elbow: 0.3131, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.1208, r_elbow: 0.2989, l_hip_yaw: -0.0,
    l_hip_roll: 0.0253, l_hip_pitch: 0.2265, l_knee: 0.7367, l_ankle_pitch: 0.4828, l_ankle_roll: 0.0155, r_hip_yaw: -0.0021, r_hip_roll: 0.0988, r_hip_pitch: 0.2988, r_knee: 0.6842, r_ankle_pitch: 0.3578,
    r_ankle_roll: -0.0581}
- beat: 0.875
  pose: {head_pan: 0.0005, head_tilt: -0.1625, l_shoulder_pitch: -0.0887, l_shoulder_roll: 0.1989, l_elbow: 0.3225, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1206, r_elbow: 0.2936, l_hip_yaw: -0.0075,
    l_hip_roll: 0.021, l_hip_pitch: 0.2276, l_knee: 0.7339, l_ankle_pitch: 0.4797, l_ankle_roll: 0.0167, r_hip_yaw: -0.0095, r_hip_roll: 0.0946, r_hip_pitch: 0.2996, r_knee: 0.6862, r_ankle_pitch: 0.36,
    r_ankle_roll: -0.0569}
- beat: 1
  pose: {head_pan: -0.0001, head_tilt: -0.1603, l_shoulder_pitch: -0.0908, l_shoulder_roll: 0.2076, l_elbow: 0.3282, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1238, r_elbow: 0.2881, l_hip_yaw: -0.0168,
    l_hip_roll: 0.0163, l_hip_pitch: 0.2287, l_knee: 0.7311, l_ankle_pitch: 0.4764, l_ankle_roll: 0.0182, r_hip_yaw: -0.0188, r_hip_roll: 0.0899, r_hip_pitch: 0.2997, r_knee: 0.6884, r_ankle_pitch: 0.3626,
    r_ankle_roll: -0.0555}
- beat: 1.125
  pose: {head_pan: -0.0021, head_tilt: -0.1591, l_shoulder_pitch: -0.0918, l_shoulder_roll: 0.2139, l_elbow: 0.3285, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1289, r_elbow: 0.2845, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0116, l_hip_pitch: 0.2288, l_knee: 0.7286, l_ankle_pitch: 0.4736, l_ankle_roll: 0.0198, r_hip_yaw: -0.0282, r_hip_roll: 0.0852, r_hip_pitch: 0.2988, r_knee: 0.691, r_ankle_pitch: 0.3658,
    r_ankle_roll: -0.0539}
- beat: 1.25
  pose: {head_pan: -0.0046, head_tilt: -0.1589, l_shoulder_pitch: -0.0942, l_shoulder_roll: 0.2156, l_elbow: 0.3247, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.133, r_elbow: 0.2852, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0071, l_hip_pitch: 0.2268, l_knee: 0.7263, l_ankle_pitch: 0.472, l_ankle_roll: 0.0213, r_hip_yaw: -0.0344, r_hip_roll: 0.0808, r_hip_pitch: 0.2972, r_knee: 0.694, r_ankle_pitch: 0.3692,
    r_ankle_roll: -0.0523}
- beat: 1.375
  pose: {head_pan: -0.007, head_tilt: -0.1589, l_shoulder_pitch: -0.0984, l_shoulder_roll: 0.2122, l_elbow: 0.3212, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.1347, r_elbow: 0.2898, l_hip_yaw: -0.0336,
    l_hip_roll: 0.003, l_hip_pitch: 0.2229, l_knee: 0.724, l_ankle_pitch: 0.4715, l_ankle_roll: 0.0228, r_hip_yaw: -0.0358, r_hip_roll: 0.0767, r_hip_pitch: 0.2957, r_knee: 0.6976, r_ankle_pitch: 0.3722,
    r_ankle_roll: -0.0509}
- beat: 1.5
  pose: {head_pan: -0.0092, head_tilt: -0.1579, l_shoulder_pitch: -0.1036, l_shoulder_roll: 0.2053, l_elbow: 0.3213, r_shoulder_pitch: -0.0136, r_shoulder_roll: -0.1341, r_elbow: 0.2963, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0011, l_hip_pitch: 0.2181, l_knee: 0.7214, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0243, r_hip_yaw: -0.0331, r_hip_roll: 0.0727, r_hip_pitch: 0.2951, r_knee: 0.7014, r_ankle_pitch: 0.3746,
    r_ankle_roll: -0.0495}
- beat: 1.625
  pose: {head_pan: -0.0114, head_tilt: -0.1549, l_shoulder_pitch: -0.1082, l_shoulder_roll: 0.1963, l_elbow: 0.3246, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.1324, r_elbow: 0.3046, l_hip_yaw: -0.026,
    l_hip_roll: -0.0054, l_hip_pitch: 0.2138, l_knee: 0.7184, l_ankle_pitch: 0.4715, l_ankle_roll: 0.0258, r_hip_yaw: -0.0284, r_hip_roll: 0.0685, r_hip_pitch: 0.2958, r_knee: 0.7054, r_ankle_pitch: 0.3764,
    r_ankle_roll: -0.0481}
- beat: 1.75
  pose: {head_pan: -0.0131, head_tilt: -0.1506, l_shoulder_pitch: -0.1094, l_shoulder_roll: 0.1853, l_elbow: 0.3272, r_shoulder_pitch: -0.0072, r_shoulder_roll: -0.1317, r_elbow: 0.3166, l_hip_yaw: -0.0211,
    l_hip_roll: -0.0103, l_hip_pitch: 0.21, l_knee: 0.7148, l_ankle_pitch: 0.4708, l_ankle_roll: 0.0276, r_hip_yaw: -0.0236, r_hip_roll: 0.0637, r_hip_pitch: 0.2975, r_knee: 0.7095, r_ankle_pitch: 0.3779,
    r_ankle_roll: -0.0465}
- beat: 1.875
  pose: {head_pan: -0.0139, head_tilt: -0.147, l_shoulder_pitch: -0.1056, l_shoulder_roll: 0.1714, l_elbow: 0.3251, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.1329, r_elbow: 0.3339, l_hip_yaw: -0.0164,
    l_hip_roll: -0.0161, l_hip_pitch: 0.2058, l_knee: 0.7109, l_ankle_pitch: 0.4698, l_ankle_roll: 0.0297, r_hip_yaw: -0.019, r_hip_roll: 0.058, r_hip_pitch: 0.2992, r_knee: 0.7143, r_ankle_pitch: 0.3798,
    r_ankle_roll: -0.0444}
- beat: 2
  pose: {head_pan: -0.0139, head_tilt: -0.1458, l_shoulder_pitch: -0.0976, l_shoulder_roll: 0.156, l_elbow: 0.3155, r_shoulder_pitch: -0.0094, r_shoulder_roll: -0.1358, r_elbow: 0.3551, l_hip_yaw: -0.0121,
    l_hip_roll: -0.0227, l_hip_pitch: 0.2001, l_knee: 0.7067, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0322, r_hip_yaw: -0.0149, r_hip_roll: 0.0514, r_hip_pitch: 0.2998, r_knee: 0.7201, r_ankle_pitch: 0.3828,
    r_ankle_roll: -0.042}
- beat: 2.125
  pose: {head_pan: -0.0133, head_tilt: -0.1474, l_shoulder_pitch: -0.0895, l_shoulder_roll: 0.1444, l_elbow: 0.3001, r_shoulder_pitch: -0.0149, r_shoulder_roll: -0.1386, r_elbow: 0.3728, l_hip_yaw: -0.0086,
    l_hip_roll: -0.0292, l_hip_pitch: 0.1926, l_knee: 0.703, l_ankle_pitch: 0.4693, l_ankle_roll: 0.0346, r_hip_yaw: -0.0116, r_hip_roll: 0.045, r_hip_pitch: 0.2984, r_knee: 0.7265, r_ankle_pitch: 0.387,
    r_ankle_roll: -0.0397}
- beat: 2.25
  pose: {head_pan: -0.0123, head_tilt: -0.1501, l_shoulder_pitch: -0.0854, l_shoulder_roll: 0.1399, l_elbow: 0.2882, r_shoulder_pitch: -0.0179, r_shoulder_roll: -0.1392, r_elbow: 0.3788, l_hip_yaw: -0.0043,
    l_hip_roll: -0.0348, l_hip_pitch: 0.184, l_knee: 0.6999, l_ankle_pitch: 0.4704, l_ankle_roll: 0.0365, r_hip_yaw: -0.0077, r_hip_roll: 0.0394, r_hip_pitch: 0.2959, r_knee: 0.733, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0378}
- beat: 2.375
  pose: {head_pan: -0.0108, head_tilt: -0.1525, l_shoulder_pitch: -0.0853, l_shoulder_roll: 0.1404, l_elbow: 0.2862, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.1388, r_elbow: 0.3743, l_hip_yaw: 0.0019,
    l_hip_roll: -0.0398, l_hip_pitch: 0.1751, l_knee: 0.6968, l_ankle_pitch: 0.4719, l_ankle_roll: 0.038, r_hip_yaw: -0.0018, r_hip_roll: 0.0345, r_hip_pitch: 0.2938, r_knee: 0.7394, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0363}
- beat: 2.5
  pose: {head_pan: -0.0086, head_tilt: -0.1541, l_shoulder_pitch: -0.0861, l_shoulder_roll: 0.1426, l_elbow: 0.2928, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.1412, r_elbow: 0.3694, l_hip_yaw: 0.0099,
    l_hip_roll: -0.0447, l_hip_pitch: 0.1669, l_knee: 0.6934, l_ankle_pitch: 0.4731, l_ankle_roll: 0.0395, r_hip_yaw: 0.0059, r_hip_roll: 0.0295, r_hip_pitch: 0.2931, r_knee: 0.7458, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0349}
- beat: 2.625
  pose: {head_pan: -0.006, head_tilt: -0.155, l_shoulder_pitch: -0.0842, l_shoulder_roll: 0.1442, l_elbow: 0.3027, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1503, r_elbow: 0.3754, l_hip_yaw: 0.0185,
    l_hip_roll: -0.0495, l_hip_pitch: 0.1601, l_knee: 0.69, l_ankle_pitch: 0.4739, l_ankle_roll: 0.0411, r_hip_yaw: 0.0144, r_hip_roll: 0.0247, r_hip_pitch: 0.2938, r_knee: 0.7515, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0332}
- beat: 2.75
  pose: {head_pan: -0.0041, head_tilt: -0.1551, l_shoulder_pitch: -0.0791, l_shoulder_roll: 0.1443, l_elbow: 0.311, r_shoulder_pitch: -0.03, r_shoulder_roll: -0.1645, r_elbow: 0.3916, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0533, l_hip_pitch: 0.1553, l_knee: 0.687, l_ankle_pitch: 0.4743, l_ankle_roll: 0.0425, r_hip_yaw: 0.0226, r_hip_roll: 0.0208, r_hip_pitch: 0.2955, r_knee: 0.756, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0317}
- beat: 2.875
  pose: {head_pan: -0.0032, head_tilt: -0.1548, l_shoulder_pitch: -0.0728, l_shoulder_roll: 0.1428, l_elbow: 0.3175, r_shoulder_pitch: -0.039, r_shoulder_roll: -0.1801, r_elbow: 0.4088, l_hip_yaw: 0.0347,
    l_hip_roll: -0.0558, l_hip_pitch: 0.1516, l_knee: 0.6849, l_ankle_pitch: 0.4749, l_ankle_roll: 0.0436, r_hip_yaw: 0.0304, r_hip_roll: 0.0183, r_hip_pitch: 0.2972, r_knee: 0.7591, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0306}
- beat: 3
  pose: {head_pan: -0.0029, head_tilt: -0.1545, l_shoulder_pitch: -0.0673, l_shoulder_roll: 0.1398, l_elbow: 0.3244, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.194, r_elbow: 0.4181, l_hip_yaw: 0.0419,
    l_hip_roll: -0.0572, l_hip_pitch: 0.1486, l_knee: 0.6836, l_ankle_pitch: 0.4758, l_ankle_roll: 0.0443, r_hip_yaw: 0.0375, r_hip_roll: 0.0168, r_hip_pitch: 0.2985, r_knee: 0.7613, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0298}
- beat: 3.125
  pose: {head_pan: -0.0025, head_tilt: -0.1542, l_shoulder_pitch: -0.0632, l_shoulder_roll: 0.136, l_elbow: 0.3341, r_shoulder_pitch: -0.0488, r_shoulder_roll: -0.2045, r_elbow: 0.4146, l_hip_yaw: 0.048,
    l_hip_roll: -0.0583, l_hip_pitch: 0.1462, l_knee: 0.6824, l_ankle_pitch: 0.4765, l_ankle_roll: 0.0449, r_hip_yaw: 0.0436, r_hip_roll: 0.0156, r_hip_pitch: 0.2997, r_knee: 0.7631, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0291}
- beat: 3.25
  pose: {head_pan: -0.002, head_tilt: -0.1532, l_shoulder_pitch: -0.0589, l_shoulder_roll: 0.1318, l_elbow: 0.3461, r_shoulder_pitch: -0.0503, r_shoulder_roll: -0.212, r_elbow: 0.403, l_hip_yaw: 0.0528,
    l_hip_roll: -0.0597, l_hip_pitch: 0.1449, l_knee: 0.6811, l_ankle_pitch: 0.4765, l_ankle_roll: 0.0456, r_hip_yaw: 0.0484, r_hip_roll: 0.0141, r_hip_pitch: 0.3014, r_knee: 0.7647, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0284}
- beat: 3.375
  pose: {head_pan: -0.0019, head_tilt: -0.1513, l_shoulder_pitch: -0.0528, l_shoulder_roll: 0.1277, l_elbow: 0.3585, r_shoulder_pitch: -0.0502, r_shoulder_roll: -0.2174, r_elbow: 0.3882, l_hip_yaw: 0.0557,
    l_hip_roll: -0.061, l_hip_pitch: 0.1449, l_knee: 0.68, l_ankle_pitch: 0.4761, l_ankle_roll: 0.0462, r_hip_yaw: 0.0513, r_hip_roll: 0.0128, r_hip_pitch: 0.3034, r_knee: 0.7656, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0277}
- beat: 3.5
  pose: {head_pan: -0.0022, head_tilt: -0.1498, l_shoulder_pitch: -0.0446, l_shoulder_roll: 0.1245, l_elbow: 0.3692, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.2219, r_elbow: 0.3721, l_hip_yaw: 0.0562,
    l_hip_roll: -0.0619, l_hip_pitch: 0.1457, l_knee: 0.6795, l_ankle_pitch: 0.4753, l_ankle_roll: 0.0467, r_hip_yaw: 0.0519, r_hip_roll: 0.0118, r_hip_pitch: 0.3048, r_knee: 0.7658, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0272}
- beat: 3.625
  pose: {head_pan: -0.0027, head_tilt: -0.1492, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.1223, l_elbow: 0.3762, r_shoulder_pitch: -0.0492, r_shoulder_roll: -0.2263, r_elbow: 0.3559, l_hip_yaw: 0.0543,
    l_hip_roll: -0.0629, l_hip_pitch: 0.1464, l_knee: 0.6792, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0472, r_hip_yaw: 0.05, r_hip_roll: 0.0109, r_hip_pitch: 0.305, r_knee: 0.7659, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0267}
- beat: 3.75
  pose: {head_pan: -0.0028, head_tilt: -0.1494, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.1217, l_elbow: 0.3782, r_shoulder_pitch: -0.0521, r_shoulder_roll: -0.2306, r_elbow: 0.3415, l_hip_yaw: 0.0515,
    l_hip_roll: -0.0646, l_hip_pitch: 0.1463, l_knee: 0.6787, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0479, r_hip_yaw: 0.0472, r_hip_roll: 0.0092, r_hip_pitch: 0.3046, r_knee: 0.7669, r_ankle_pitch: 0.4039,
    r_ankle_roll: -0.0261}
- beat: 3.875
  pose: {head_pan: -0.0027, head_tilt: -0.1497, l_shoulder_pitch: -0.0266, l_shoulder_roll: 0.1227, l_elbow: 0.3763, r_shoulder_pitch: -0.0572, r_shoulder_roll: -0.2342, r_elbow: 0.3303, l_hip_yaw: 0.0486,
    l_hip_roll: -0.067, l_hip_pitch: 0.1455, l_knee: 0.6777, l_ankle_pitch: 0.4732, l_ankle_roll: 0.0487, r_hip_yaw: 0.0442, r_hip_roll: 0.0069, r_hip_pitch: 0.304, r_knee: 0.7685, r_ankle_pitch: 0.4057,
    r_ankle_roll: -0.0253}
- beat: 4
  pose: {head_pan: -0.0028, head_tilt: -0.1502, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1251, l_elbow: 0.3727, r_shoulder_pitch: -0.0641, r_shoulder_roll: -0.2366, r_elbow: 0.3241, l_hip_yaw: 0.0459,
    l_hip_roll: -0.0693, l_hip_pitch: 0.1443, l_knee: 0.6766, l_ankle_pitch: 0.4727, l_ankle_roll: 0.0495, r_hip_yaw: 0.0415, r_hip_roll: 0.0045, r_hip_pitch: 0.3031, r_knee: 0.7703, r_ankle_pitch: 0.4076,
    r_ankle_roll: -0.0245}
- beat: 4.125
  pose: {head_pan: -0.0032, head_tilt: -0.1512, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1275, l_elbow: 0.3684, r_shoulder_pitch: -0.072, r_shoulder_roll: -0.237, r_elbow: 0.3229, l_hip_yaw: 0.0436,
    l_hip_roll: -0.0713, l_hip_pitch: 0.1427, l_knee: 0.6758, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0501, r_hip_yaw: 0.0391, r_hip_roll: 0.0026, r_hip_pitch: 0.3019, r_knee: 0.7721, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.0239}
- beat: 4.25
  pose: {head_pan: -0.0037, head_tilt: -0.1526, l_shoulder_pitch: -0.0241, l_shoulder_roll: 0.1292, l_elbow: 0.3614, r_shoulder_pitch: -0.0788, r_shoulder_roll: -0.2348, r_elbow: 0.3224, l_hip_yaw: 0.0417,
    l_hip_roll: -0.0728, l_hip_pitch: 0.1411, l_knee: 0.6753, l_ankle_pitch: 0.4726, l_ankle_roll: 0.0505, r_hip_yaw: 0.0372, r_hip_roll: 0.0011, r_hip_pitch: 0.3005, r_knee: 0.7736, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0235}
- beat: 4.375
  pose: {head_pan: -0.0039, head_tilt: -0.1537, l_shoulder_pitch: -0.023, l_shoulder_roll: 0.1304, l_elbow: 0.3503, r_shoulder_pitch: -0.0824, r_shoulder_roll: -0.2307, r_elbow: 0.3197, l_hip_yaw: 0.0403,
    l_hip_roll: -0.0738, l_hip_pitch: 0.1398, l_knee: 0.6749, l_ankle_pitch: 0.4726, l_ankle_roll: 0.0508, r_hip_yaw: 0.0357, r_hip_roll: 0.0001, r_hip_pitch: 0.2995, r_knee: 0.7747, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.0233}
- beat: 4.5
  pose: {head_pan: -0.0039, head_tilt: -0.1545, l_shoulder_pitch: -0.022, l_shoulder_roll: 0.1315, l_elbow: 0.3359, r_shoulder_pitch: -0.0826, r_shoulder_roll: -0.2257, r_elbow: 0.3175, l_hip_yaw: 0.0393,
    l_hip_roll: -0.0745, l_hip_pitch: 0.1394, l_knee: 0.6745, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0508, r_hip_yaw: 0.0347, r_hip_roll: -0.0005, r_hip_pitch: 0.2991, r_knee: 0.7754, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0232}
- beat: 4.625
  pose: {head_pan: -0.0038, head_tilt: -0.1545, l_shoulder_pitch: -0.0222, l_shoulder_roll: 0.1321, l_elbow: 0.3203, r_shoulder_pitch: -0.0809, r_shoulder_roll: -0.2208, r_elbow: 0.3216, l_hip_yaw: 0.0387,
    l_hip_roll: -0.0748, l_hip_pitch: 0.1396, l_knee: 0.6742, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0508, r_hip_yaw: 0.0341, r_hip_roll: -0.0009, r_hip_pitch: 0.2994, r_knee: 0.7756, r_ankle_pitch: 0.4139,
    r_ankle_roll: -0.0233}
- beat: 4.75
  pose: {head_pan: -0.0036, head_tilt: -0.1538, l_shoulder_pitch: -0.0238, l_shoulder_roll: 0.1322, l_elbow: 0.305, r_shoulder_pitch: -0.0791, r_shoulder_roll: -0.2165, r_elbow: 0.3332, l_hip_yaw: 0.0382,
    l_hip_roll: -0.0753, l_hip_pitch: 0.1403, l_knee: 0.6739, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0509, r_hip_yaw: 0.0336, r_hip_roll: -0.0013, r_hip_pitch: 0.3001, r_knee: 0.7757, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0232}
- beat: 4.875
  pose: {head_pan: -0.0034, head_tilt: -0.1525, l_shoulder_pitch: -0.0261, l_shoulder_roll: 0.1319, l_elbow: 0.2912, r_shoulder_pitch: -0.0771, r_shoulder_roll: -0.213, r_elbow: 0.3471, l_hip_yaw: 0.0375,
    l_hip_roll: -0.0761, l_hip_pitch: 0.141, l_knee: 0.6732, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0511, r_hip_yaw: 0.033, r_hip_roll: -0.0022, r_hip_pitch: 0.3011, r_knee: 0.776, r_ankle_pitch: 0.4139,
    r_ankle_roll: -0.023}
- beat: 5
  pose: {head_pan: -0.0029, head_tilt: -0.1508, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1315, l_elbow: 0.28, r_shoulder_pitch: -0.0742, r_shoulder_roll: -0.2106, r_elbow: 0.3573, l_hip_yaw: 0.0362,
    l_hip_roll: -0.0776, l_hip_pitch: 0.1419, l_knee: 0.6723, l_ankle_pitch: 0.4699, l_ankle_roll: 0.0515, r_hip_yaw: 0.0317, r_hip_roll: -0.0036, r_hip_pitch: 0.3022, r_knee: 0.7766, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0226}
- beat: 5.125
  pose: {head_pan: -0.0023, head_tilt: -0.1486, l_shoulder_pitch: -0.0291, l_shoulder_roll: 0.1311, l_elbow: 0.2718, r_shoulder_pitch: -0.0704, r_shoulder_roll: -0.2098, r_elbow: 0.3603, l_hip_yaw: 0.0339,
    l_hip_roll: -0.0793, l_hip_pitch: 0.1432, l_knee: 0.6714, l_ankle_pitch: 0.4685, l_ankle_roll: 0.052, r_hip_yaw: 0.0295, r_hip_roll: -0.0054, r_hip_pitch: 0.3034, r_knee: 0.7772, r_ankle_pitch: 0.4143,
    r_ankle_roll: -0.022}
- beat: 5.25
  pose: {head_pan: -0.0013, head_tilt: -0.146, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.1307, l_elbow: 0.2662, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.2106, r_elbow: 0.3581, l_hip_yaw: 0.0305,
    l_hip_roll: -0.0811, l_hip_pitch: 0.1449, l_knee: 0.6705, l_ankle_pitch: 0.4669, l_ankle_roll: 0.0527, r_hip_yaw: 0.0262, r_hip_roll: -0.0072, r_hip_pitch: 0.3045, r_knee: 0.7776, r_ankle_pitch: 0.4146,
    r_ankle_roll: -0.0214}
- beat: 5.375
  pose: {head_pan: -0.0001, head_tilt: -0.1432, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.1306, l_elbow: 0.2634, r_shoulder_pitch: -0.0628, r_shoulder_roll: -0.2127, r_elbow: 0.3541, l_hip_yaw: 0.0259,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1471, l_knee: 0.6699, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0533, r_hip_yaw: 0.0216, r_hip_roll: -0.0088, r_hip_pitch: 0.3053, r_knee: 0.7777, r_ankle_pitch: 0.4149,
    r_ankle_roll: -0.0208}
- beat: 5.5
  pose: {head_pan: 0.0011, head_tilt: -0.1404, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1312, l_elbow: 0.2639, r_shoulder_pitch: -0.0623, r_shoulder_roll: -0.2152, r_elbow: 0.3521, l_hip_yaw: 0.0198,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1498, l_knee: 0.6695, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0539, r_hip_yaw: 0.0156, r_hip_roll: -0.0102, r_hip_pitch: 0.3058, r_knee: 0.7773, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0202}
- beat: 5.625
  pose: {head_pan: 0.002, head_tilt: -0.138, l_shoulder_pitch: -0.021, l_shoulder_roll: 0.1322, l_elbow: 0.2665, r_shoulder_pitch: -0.0664, r_shoulder_roll: -0.2178, r_elbow: 0.3559, l_hip_yaw: 0.0125,
    l_hip_roll: -0.0854, l_hip_pitch: 0.1528, l_knee: 0.6694, l_ankle_pitch: 0.4613, l_ankle_roll: 0.0544, r_hip_yaw: 0.0084, r_hip_roll: -0.0115, r_hip_pitch: 0.306, r_knee: 0.7766, r_ankle_pitch: 0.4155,
    r_ankle_roll: -0.0197}
- beat: 5.75
  pose: {head_pan: 0.0027, head_tilt: -0.1356, l_shoulder_pitch: -0.0182, l_shoulder_roll: 0.1329, l_elbow: 0.2683, r_shoulder_pitch: -0.0734, r_shoulder_roll: -0.2197, r_elbow: 0.3645, l_hip_yaw: 0.0055,
    l_hip_roll: -0.0865, l_hip_pitch: 0.1553, l_knee: 0.6693, l_ankle_pitch: 0.4597, l_ankle_roll: 0.0548, r_hip_yaw: 0.0015, r_hip_roll: -0.0126, r_hip_pitch: 0.3057, r_knee: 0.776, r_ankle_pitch: 0.4161,
    r_ankle_roll: -0.0193}
- beat: 5.875
  pose: {head_pan: 0.0034, head_tilt: -0.1336, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.1334, l_elbow: 0.2692, r_shoulder_pitch: -0.0795, r_shoulder_roll: -0.22, r_elbow: 0.373, l_hip_yaw: 0.0, l_hip_roll: -0.0875,
    l_hip_pitch: 0.1568, l_knee: 0.6693, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0551, r_hip_yaw: -0.004, r_hip_roll: -0.0136, r_hip_pitch: 0.3052, r_knee: 0.7758, r_ankle_pitch: 0.4169, r_ankle_roll: -0.0189}
- beat: 6
  pose: {head_pan: 0.0043, head_tilt: -0.1319, l_shoulder_pitch: -0.0188, l_shoulder_roll: 0.134, l_elbow: 0.2716, r_shoulder_pitch: -0.0824, r_shoulder_roll: -0.218, r_elbow: 0.3774, l_hip_yaw: -0.004,
    l_hip_roll: -0.0883, l_hip_pitch: 0.1576, l_knee: 0.6691, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0554, r_hip_yaw: -0.008, r_hip_roll: -0.0144, r_hip_pitch: 0.3047, r_knee: 0.7759, r_ankle_pitch: 0.4177,
    r_ankle_roll: -0.0187}
- beat: 6.125
  pose: {head_pan: 0.0053, head_tilt: -0.1307, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.1351, l_elbow: 0.2762, r_shoulder_pitch: -0.0826, r_shoulder_roll: -0.2136, r_elbow: 0.3768, l_hip_yaw: -0.0076,
    l_hip_roll: -0.0887, l_hip_pitch: 0.1584, l_knee: 0.6692, l_ankle_pitch: 0.4571, l_ankle_roll: 0.0554, r_hip_yaw: -0.0115, r_hip_roll: -0.0148, r_hip_pitch: 0.3041, r_knee: 0.7758, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0186}
- beat: 6.25
  pose: {head_pan: 0.0064, head_tilt: -0.13, l_shoulder_pitch: -0.0238, l_shoulder_roll: 0.1367, l_elbow: 0.2806, r_shoulder_pitch: -0.0822, r_shoulder_roll: -0.2077, r_elbow: 0.3736, l_hip_yaw: -0.0115,
    l_hip_roll: -0.0887, l_hip_pitch: 0.1594, l_knee: 0.6695, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0553, r_hip_yaw: -0.0154, r_hip_roll: -0.0148, r_hip_pitch: 0.3033, r_knee: 0.7753, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0187}
- beat: 6.375
  pose: {head_pan: 0.0075, head_tilt: -0.1298, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.1381, l_elbow: 0.2835, r_shoulder_pitch: -0.0817, r_shoulder_roll: -0.2011, r_elbow: 0.3706, l_hip_yaw: -0.0157,
    l_hip_roll: -0.0884, l_hip_pitch: 0.1605, l_knee: 0.67, l_ankle_pitch: 0.4561, l_ankle_roll: 0.055, r_hip_yaw: -0.0196, r_hip_roll: -0.0145, r_hip_pitch: 0.3023, r_knee: 0.7746, r_ankle_pitch: 0.4191,
    r_ankle_roll: -0.0189}
- beat: 6.5
  pose: {head_pan: 0.0086, head_tilt: -0.1298, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.1386, l_elbow: 0.2852, r_shoulder_pitch: -0.081, r_shoulder_roll: -0.1944, r_elbow: 0.3696, l_hip_yaw: -0.0193,
    l_hip_roll: -0.0879, l_hip_pitch: 0.1615, l_knee: 0.6706, l_ankle_pitch: 0.4557, l_ankle_roll: 0.0547, r_hip_yaw: -0.0232, r_hip_roll: -0.014, r_hip_pitch: 0.3013, r_knee: 0.7738, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0192}
- beat: 6.625
  pose: {head_pan: 0.0095, head_tilt: -0.1295, l_shoulder_pitch: -0.0277, l_shoulder_roll: 0.138, l_elbow: 0.2863, r_shoulder_pitch: -0.0796, r_shoulder_roll: -0.1887, r_elbow: 0.3697, l_hip_yaw: -0.0218,
    l_hip_roll: -0.0874, l_hip_pitch: 0.1623, l_knee: 0.671, l_ankle_pitch: 0.4555, l_ankle_roll: 0.0545, r_hip_yaw: -0.0258, r_hip_roll: -0.0136, r_hip_pitch: 0.3007, r_knee: 0.7732, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0194}
- beat: 6.75
  pose: {head_pan: 0.0102, head_tilt: -0.1289, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.1369, l_elbow: 0.287, r_shoulder_pitch: -0.0769, r_shoulder_roll: -0.1841, r_elbow: 0.3661, l_hip_yaw: -0.0237,
    l_hip_roll: -0.0872, l_hip_pitch: 0.1629, l_knee: 0.6714, l_ankle_pitch: 0.4552, l_ankle_roll: 0.0543, r_hip_yaw: -0.0277, r_hip_roll: -0.0134, r_hip_pitch: 0.3002, r_knee: 0.7727, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.0196}
- beat: 6.875
  pose: {head_pan: 0.0109, head_tilt: -0.1285, l_shoulder_pitch: -0.0298, l_shoulder_roll: 0.136, l_elbow: 0.2878, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.1807, r_elbow: 0.3574, l_hip_yaw: -0.0254,
    l_hip_roll: -0.0871, l_hip_pitch: 0.1633, l_knee: 0.6716, l_ankle_pitch: 0.455, l_ankle_roll: 0.0543, r_hip_yaw: -0.0294, r_hip_roll: -0.0133, r_hip_pitch: 0.2998, r_knee: 0.7725, r_ankle_pitch: 0.4196,
    r_ankle_roll: -0.0196}
- beat: 7
  pose: {head_pan: 0.0116, head_tilt: -0.1287, l_shoulder_pitch: -0.0308, l_shoulder_roll: 0.1357, l_elbow: 0.2895, r_shoulder_pitch: -0.067, r_shoulder_roll: -0.1784, r_elbow: 0.3465, l_hip_yaw: -0.0269,
    l_hip_roll: -0.087, l_hip_pitch: 0.1637, l_knee: 0.6718, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0542, r_hip_yaw: -0.0308, r_hip_roll: -0.0132, r_hip_pitch: 0.2994, r_knee: 0.7722, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0197}
- beat: 7.125
  pose: {head_pan: 0.0121, head_tilt: -0.1292, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.1363, l_elbow: 0.2925, r_shoulder_pitch: -0.0621, r_shoulder_roll: -0.1777, r_elbow: 0.3378, l_hip_yaw: -0.0281,
    l_hip_roll: -0.0867, l_hip_pitch: 0.1641, l_knee: 0.6721, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0541, r_hip_yaw: -0.032, r_hip_roll: -0.0129, r_hip_pitch: 0.2991, r_knee: 0.7718, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0198}
- beat: 7.25
  pose: {head_pan: 0.0123, head_tilt: -0.1293, l_shoulder_pitch: -0.0324, l_shoulder_roll: 0.1374, l_elbow: 0.2962, r_shoulder_pitch: -0.0594, r_shoulder_roll: -0.1784, r_elbow: 0.3323, l_hip_yaw: -0.0292,
    l_hip_roll: -0.0861, l_hip_pitch: 0.1651, l_knee: 0.6725, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0539, r_hip_yaw: -0.0331, r_hip_roll: -0.0124, r_hip_pitch: 0.2991, r_knee: 0.7711, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0199}
- beat: 7.375
  pose: {head_pan: 0.0122, head_tilt: -0.129, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.1386, l_elbow: 0.2993, r_shoulder_pitch: -0.0585, r_shoulder_roll: -0.1793, r_elbow: 0.3277, l_hip_yaw: -0.0308,
    l_hip_roll: -0.0853, l_hip_pitch: 0.1665, l_knee: 0.6729, l_ankle_pitch: 0.4541, l_ankle_roll: 0.0537, r_hip_yaw: -0.0347, r_hip_roll: -0.0116, r_hip_pitch: 0.2993, r_knee: 0.77, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0202}
- beat: 7.5
  pose: {head_pan: 0.012, head_tilt: -0.1286, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.1396, l_elbow: 0.3009, r_shoulder_pitch: -0.0582, r_shoulder_roll: -0.1794, r_elbow: 0.3207, l_hip_yaw: -0.0328,
    l_hip_roll: -0.0846, l_hip_pitch: 0.1683, l_knee: 0.6734, l_ankle_pitch: 0.4536, l_ankle_roll: 0.0534, r_hip_yaw: -0.0366, r_hip_roll: -0.0109, r_hip_pitch: 0.2996, r_knee: 0.7688, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0204}
- beat: 7.625
  pose: {head_pan: 0.012, head_tilt: -0.1288, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.1401, l_elbow: 0.3004, r_shoulder_pitch: -0.0571, r_shoulder_roll: -0.1783, r_elbow: 0.31, l_hip_yaw: -0.035,
    l_hip_roll: -0.0841, l_hip_pitch: 0.1699, l_knee: 0.6736, l_ankle_pitch: 0.4531, l_ankle_roll: 0.0532, r_hip_yaw: -0.0388, r_hip_roll: -0.0104, r_hip_pitch: 0.2999, r_knee: 0.7679, r_ankle_pitch: 0.4176,
    r_ankle_roll: -0.0206}
- beat: 7.75
  pose: {head_pan: 0.0122, head_tilt: -0.1295, l_shoulder_pitch: -0.029, l_shoulder_roll: 0.14, l_elbow: 0.2985, r_shoulder_pitch: -0.0559, r_shoulder_roll: -0.1771, r_elbow: 0.2999, l_hip_yaw: -0.037,
    l_hip_roll: -0.084, l_hip_pitch: 0.171, l_knee: 0.6737, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0532, r_hip_yaw: -0.0407, r_hip_roll: -0.0103, r_hip_pitch: 0.2999, r_knee: 0.7674, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0206}
- beat: 7.875
  pose: {head_pan: 0.0124, head_tilt: -0.1304, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.1395, l_elbow: 0.296, r_shoulder_pitch: -0.056, r_shoulder_roll: -0.1768, r_elbow: 0.2946, l_hip_yaw: -0.0386,
    l_hip_roll: -0.0841, l_hip_pitch: 0.1715, l_knee: 0.6738, l_ankle_pitch: 0.4523, l_ankle_roll: 0.0532, r_hip_yaw: -0.0423, r_hip_roll: -0.0104, r_hip_pitch: 0.2997, r_knee: 0.7672, r_ankle_pitch: 0.4177,
    r_ankle_roll: -0.0205}
- beat: 8
  pose: {head_pan: 0.0127, head_tilt: -0.1312, l_shoulder_pitch: -0.0273, l_shoulder_roll: 0.1392, l_elbow: 0.294, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.1774, r_elbow: 0.2941, l_hip_yaw: -0.0401,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1718, l_knee: 0.6739, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0533, r_hip_yaw: -0.0438, r_hip_roll: -0.0106, r_hip_pitch: 0.2994, r_knee: 0.7671, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0204}
- beat: 8.125
  pose: {head_pan: 0.0131, head_tilt: -0.1318, l_shoulder_pitch: -0.0267, l_shoulder_roll: 0.1391, l_elbow: 0.2929, r_shoulder_pitch: -0.0594, r_shoulder_roll: -0.1787, r_elbow: 0.2957, l_hip_yaw: -0.0416,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1721, l_knee: 0.6739, l_ankle_pitch: 0.4518, l_ankle_roll: 0.0534, r_hip_yaw: -0.0453, r_hip_roll: -0.0109, r_hip_pitch: 0.2992, r_knee: 0.767, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0203}
- beat: 8.25
  pose: {head_pan: 0.0136, head_tilt: -0.1319, l_shoulder_pitch: -0.0266, l_shoulder_roll: 0.139, l_elbow: 0.2928, r_shoulder_pitch: -0.0604, r_shoulder_roll: -0.18, r_elbow: 0.297, l_hip_yaw: -0.0429,
    l_hip_roll: -0.0848, l_hip_pitch: 0.1728, l_knee: 0.6737, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0536, r_hip_yaw: -0.0466, r_hip_roll: -0.0112, r_hip_pitch: 0.2994, r_knee: 0.767, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0201}
- beat: 8.375
  pose: {head_pan: 0.0143, head_tilt: -0.1317, l_shoulder_pitch: -0.0272, l_shoulder_roll: 0.1383, l_elbow: 0.2931, r_shoulder_pitch: -0.061, r_shoulder_roll: -0.1811, r_elbow: 0.2979, l_hip_yaw: -0.0439,
    l_hip_roll: -0.0853, l_hip_pitch: 0.1735, l_knee: 0.6734, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0538, r_hip_yaw: -0.0475, r_hip_roll: -0.0118, r_hip_pitch: 0.2999, r_knee: 0.7671, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0199}
- beat: 8.5
  pose: {head_pan: 0.0151, head_tilt: -0.1313, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1369, l_elbow: 0.2933, r_shoulder_pitch: -0.0616, r_shoulder_roll: -0.1817, r_elbow: 0.2989, l_hip_yaw: -0.0447,
    l_hip_roll: -0.0859, l_hip_pitch: 0.1739, l_knee: 0.673, l_ankle_pitch: 0.4504, l_ankle_roll: 0.054, r_hip_yaw: -0.0483, r_hip_roll: -0.0124, r_hip_pitch: 0.3003, r_knee: 0.7672, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.0196}
- beat: 8.625
  pose: {head_pan: 0.0159, head_tilt: -0.131, l_shoulder_pitch: -0.0297, l_shoulder_roll: 0.1353, l_elbow: 0.2928, r_shoulder_pitch: -0.0615, r_shoulder_roll: -0.1816, r_elbow: 0.2988, l_hip_yaw: -0.0457,
    l_hip_roll: -0.0863, l_hip_pitch: 0.1741, l_knee: 0.6729, l_ankle_pitch: 0.4501, l_ankle_roll: 0.0542, r_hip_yaw: -0.0493, r_hip_roll: -0.0128, r_hip_pitch: 0.3003, r_knee: 0.7674, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 8.75
  pose: {head_pan: 0.0168, head_tilt: -0.131, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.134, l_elbow: 0.2923, r_shoulder_pitch: -0.0596, r_shoulder_roll: -0.1806, r_elbow: 0.2967, l_hip_yaw: -0.0467,
    l_hip_roll: -0.0864, l_hip_pitch: 0.1744, l_knee: 0.6729, l_ankle_pitch: 0.4499, l_ankle_roll: 0.0542, r_hip_yaw: -0.0503, r_hip_roll: -0.0129, r_hip_pitch: 0.3003, r_knee: 0.7673, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0194}
- beat: 8.875
  pose: {head_pan: 0.0176, head_tilt: -0.1311, l_shoulder_pitch: -0.0337, l_shoulder_roll: 0.1334, l_elbow: 0.2932, r_shoulder_pitch: -0.0579, r_shoulder_roll: -0.1794, r_elbow: 0.2945, l_hip_yaw: -0.0478,
    l_hip_roll: -0.0863, l_hip_pitch: 0.175, l_knee: 0.673, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0542, r_hip_yaw: -0.0513, r_hip_roll: -0.0129, r_hip_pitch: 0.3003, r_knee: 0.767, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0194}
- beat: 9
  pose: {head_pan: 0.0185, head_tilt: -0.1312, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1338, l_elbow: 0.2974, r_shoulder_pitch: -0.0586, r_shoulder_roll: -0.1791, r_elbow: 0.295, l_hip_yaw: -0.0495,
    l_hip_roll: -0.0861, l_hip_pitch: 0.1759, l_knee: 0.6731, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0541, r_hip_yaw: -0.053, r_hip_roll: -0.0127, r_hip_pitch: 0.3002, r_knee: 0.7665, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 9.125
  pose: {head_pan: 0.0193, head_tilt: -0.1318, l_shoulder_pitch: -0.0396, l_shoulder_roll: 0.1352, l_elbow: 0.3057, r_shoulder_pitch: -0.0613, r_shoulder_roll: -0.1798, r_elbow: 0.2978, l_hip_yaw: -0.0524,
    l_hip_roll: -0.0859, l_hip_pitch: 0.1772, l_knee: 0.6734, l_ankle_pitch: 0.4488, l_ankle_roll: 0.054, r_hip_yaw: -0.0559, r_hip_roll: -0.0125, r_hip_pitch: 0.3, r_knee: 0.7658, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0194}
- beat: 9.25
  pose: {head_pan: 0.0199, head_tilt: -0.1329, l_shoulder_pitch: -0.0425, l_shoulder_roll: 0.137, l_elbow: 0.3152, r_shoulder_pitch: -0.0627, r_shoulder_roll: -0.1804, r_elbow: 0.2991, l_hip_yaw: -0.0565,
    l_hip_roll: -0.0855, l_hip_pitch: 0.1789, l_knee: 0.6738, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0539, r_hip_yaw: -0.06, r_hip_roll: -0.0122, r_hip_pitch: 0.2996, r_knee: 0.7648, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0195}
- beat: 9.375
  pose: {head_pan: 0.02, head_tilt: -0.1341, l_shoulder_pitch: -0.0444, l_shoulder_roll: 0.1381, l_elbow: 0.3232, r_shoulder_pitch: -0.0623, r_shoulder_roll: -0.1805, r_elbow: 0.2983, l_hip_yaw: -0.0617,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1812, l_knee: 0.6745, l_ankle_pitch: 0.4472, l_ankle_roll: 0.0537, r_hip_yaw: -0.0651, r_hip_roll: -0.0118, r_hip_pitch: 0.2991, r_knee: 0.7635, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0196}
- beat: 9.5
  pose: {head_pan: 0.0197, head_tilt: -0.135, l_shoulder_pitch: -0.0463, l_shoulder_roll: 0.1382, l_elbow: 0.3303, r_shoulder_pitch: -0.0621, r_shoulder_roll: -0.1807, r_elbow: 0.298, l_hip_yaw: -0.0674,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1837, l_knee: 0.6753, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0535, r_hip_yaw: -0.0707, r_hip_roll: -0.0112, r_hip_pitch: 0.2985, r_knee: 0.762, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.0196}
- beat: 9.625
  pose: {head_pan: 0.0193, head_tilt: -0.1353, l_shoulder_pitch: -0.0498, l_shoulder_roll: 0.1375, l_elbow: 0.3379, r_shoulder_pitch: -0.0633, r_shoulder_roll: -0.181, r_elbow: 0.3003, l_hip_yaw: -0.072,
    l_hip_roll: -0.0836, l_hip_pitch: 0.1857, l_knee: 0.6759, l_ankle_pitch: 0.4455, l_ankle_roll: 0.0533, r_hip_yaw: -0.0753, r_hip_roll: -0.0107, r_hip_pitch: 0.2979, r_knee: 0.7607, r_ankle_pitch: 0.4183,
    r_ankle_roll: -0.0197}
- beat: 9.75
  pose: {head_pan: 0.0194, head_tilt: -0.135, l_shoulder_pitch: -0.0539, l_shoulder_roll: 0.1365, l_elbow: 0.3457, r_shoulder_pitch: -0.0646, r_shoulder_roll: -0.1804, r_elbow: 0.304, l_hip_yaw: -0.0752,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1872, l_knee: 0.6763, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0532, r_hip_yaw: -0.0784, r_hip_roll: -0.0103, r_hip_pitch: 0.2976, r_knee: 0.7598, r_ankle_pitch: 0.4182,
    r_ankle_roll: -0.0197}
- beat: 9.875
  pose: {head_pan: 0.0197, head_tilt: -0.1345, l_shoulder_pitch: -0.0566, l_shoulder_roll: 0.1352, l_elbow: 0.3517, r_shoulder_pitch: -0.0648, r_shoulder_roll: -0.1785, r_elbow: 0.3064, l_hip_yaw: -0.0778,
    l_hip_roll: -0.0829, l_hip_pitch: 0.1887, l_knee: 0.6766, l_ankle_pitch: 0.4443, l_ankle_roll: 0.0531, r_hip_yaw: -0.081, r_hip_roll: -0.0101, r_hip_pitch: 0.2977, r_knee: 0.7591, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0198}
- beat: 10
  pose: {head_pan: 0.0199, head_tilt: -0.1344, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.1331, l_elbow: 0.3554, r_shoulder_pitch: -0.0633, r_shoulder_roll: -0.1756, r_elbow: 0.3057, l_hip_yaw: -0.0807,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1901, l_knee: 0.6767, l_ankle_pitch: 0.4436, l_ankle_roll: 0.053, r_hip_yaw: -0.0839, r_hip_roll: -0.0101, r_hip_pitch: 0.2977, r_knee: 0.7585, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0197}
- beat: 10.125
  pose: {head_pan: 0.0201, head_tilt: -0.1352, l_shoulder_pitch: -0.0563, l_shoulder_roll: 0.1302, l_elbow: 0.3573, r_shoulder_pitch: -0.0602, r_shoulder_roll: -0.1724, r_elbow: 0.3015, l_hip_yaw: -0.084,
    l_hip_roll: -0.0829, l_hip_pitch: 0.1912, l_knee: 0.6769, l_ankle_pitch: 0.4429, l_ankle_roll: 0.0531, r_hip_yaw: -0.0871, r_hip_roll: -0.0104, r_hip_pitch: 0.2974, r_knee: 0.7582, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0196}
- beat: 10.25
  pose: {head_pan: 0.0202, head_tilt: -0.1369, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1272, l_elbow: 0.3581, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.17, r_elbow: 0.2959, l_hip_yaw: -0.0873,
    l_hip_roll: -0.0831, l_hip_pitch: 0.192, l_knee: 0.6771, l_ankle_pitch: 0.4423, l_ankle_roll: 0.0531, r_hip_yaw: -0.0904, r_hip_roll: -0.0107, r_hip_pitch: 0.2967, r_knee: 0.7579, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0194}
- beat: 10.375
  pose: {head_pan: 0.0203, head_tilt: -0.1389, l_shoulder_pitch: -0.0539, l_shoulder_roll: 0.1249, l_elbow: 0.3582, r_shoulder_pitch: -0.0545, r_shoulder_roll: -0.1687, r_elbow: 0.2913, l_hip_yaw: -0.0907,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1926, l_knee: 0.6775, l_ankle_pitch: 0.4419, l_ankle_roll: 0.0532, r_hip_yaw: -0.0938, r_hip_roll: -0.0108, r_hip_pitch: 0.2958, r_knee: 0.7576, r_ankle_pitch: 0.4189,
    r_ankle_roll: -0.0193}
- beat: 10.5
  pose: {head_pan: 0.0203, head_tilt: -0.141, l_shoulder_pitch: -0.0522, l_shoulder_roll: 0.1234, l_elbow: 0.358, r_shoulder_pitch: -0.0532, r_shoulder_roll: -0.1683, r_elbow: 0.2888, l_hip_yaw: -0.0941,
    l_hip_roll: -0.083, l_hip_pitch: 0.1934, l_knee: 0.678, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0531, r_hip_yaw: -0.0972, r_hip_roll: -0.0108, r_hip_pitch: 0.2949, r_knee: 0.7571, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0192}
- beat: 10.625
  pose: {head_pan: 0.0201, head_tilt: -0.143, l_shoulder_pitch: -0.0507, l_shoulder_roll: 0.1225, l_elbow: 0.3585, r_shoulder_pitch: -0.052, r_shoulder_roll: -0.1681, r_elbow: 0.2878, l_hip_yaw: -0.0974,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1945, l_knee: 0.6785, l_ankle_pitch: 0.441, l_ankle_roll: 0.053, r_hip_yaw: -0.1005, r_hip_roll: -0.0106, r_hip_pitch: 0.2943, r_knee: 0.7564, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0191}
- beat: 10.75
  pose: {head_pan: 0.0198, head_tilt: -0.1446, l_shoulder_pitch: -0.0498, l_shoulder_roll: 0.1221, l_elbow: 0.3599, r_shoulder_pitch: -0.0496, r_shoulder_roll: -0.1676, r_elbow: 0.2861, l_hip_yaw: -0.1002,
    l_hip_roll: -0.0824, l_hip_pitch: 0.1959, l_knee: 0.6789, l_ankle_pitch: 0.4404, l_ankle_roll: 0.0529, r_hip_yaw: -0.1033, r_hip_roll: -0.0103, r_hip_pitch: 0.2941, r_knee: 0.7556, r_ankle_pitch: 0.4191,
    r_ankle_roll: -0.0192}
- beat: 10.875
  pose: {head_pan: 0.0195, head_tilt: -0.1455, l_shoulder_pitch: -0.0499, l_shoulder_roll: 0.1224, l_elbow: 0.362, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1668, r_elbow: 0.2824, l_hip_yaw: -0.1024,
    l_hip_roll: -0.0819, l_hip_pitch: 0.1973, l_knee: 0.6792, l_ankle_pitch: 0.4398, l_ankle_roll: 0.0527, r_hip_yaw: -0.1054, r_hip_roll: -0.0099, r_hip_pitch: 0.2943, r_knee: 0.7549, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0193}
- beat: 11
  pose: {head_pan: 0.0192, head_tilt: -0.146, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.1239, l_elbow: 0.3641, r_shoulder_pitch: -0.0422, r_shoulder_roll: -0.1656, r_elbow: 0.2772, l_hip_yaw: -0.1039,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1986, l_knee: 0.6794, l_ankle_pitch: 0.4393, l_ankle_roll: 0.0525, r_hip_yaw: -0.1069, r_hip_roll: -0.0095, r_hip_pitch: 0.2946, r_knee: 0.7542, r_ankle_pitch: 0.4183,
    r_ankle_roll: -0.0195}
- beat: 11.125
  pose: {head_pan: 0.0189, head_tilt: -0.1464, l_shoulder_pitch: -0.0526, l_shoulder_roll: 0.1265, l_elbow: 0.3649, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1645, r_elbow: 0.274, l_hip_yaw: -0.1047,
    l_hip_roll: -0.0807, l_hip_pitch: 0.1995, l_knee: 0.6796, l_ankle_pitch: 0.4391, l_ankle_roll: 0.0522, r_hip_yaw: -0.1076, r_hip_roll: -0.0089, r_hip_pitch: 0.2948, r_knee: 0.7536, r_ankle_pitch: 0.4179,
    r_ankle_roll: -0.0197}
- beat: 11.25
  pose: {head_pan: 0.0184, head_tilt: -0.147, l_shoulder_pitch: -0.0538, l_shoulder_roll: 0.129, l_elbow: 0.3636, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1636, r_elbow: 0.2746, l_hip_yaw: -0.1052,
    l_hip_roll: -0.08, l_hip_pitch: 0.2, l_knee: 0.68, l_ankle_pitch: 0.4392, l_ankle_roll: 0.0519, r_hip_yaw: -0.1082, r_hip_roll: -0.0082, r_hip_pitch: 0.2946, r_knee: 0.753, r_ankle_pitch: 0.4176, r_ankle_roll: -0.02}
- beat: 11.375
  pose: {head_pan: 0.0176, head_tilt: -0.1474, l_shoulder_pitch: -0.0537, l_shoulder_roll: 0.13, l_elbow: 0.3608, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.1629, r_elbow: 0.2772, l_hip_yaw: -0.1059,
    l_hip_roll: -0.0793, l_hip_pitch: 0.2006, l_knee: 0.6804, l_ankle_pitch: 0.4392, l_ankle_roll: 0.0516, r_hip_yaw: -0.1089, r_hip_roll: -0.0075, r_hip_pitch: 0.2945, r_knee: 0.7523, r_ankle_pitch: 0.4174,
    r_ankle_roll: -0.0203}
- beat: 11.5
  pose: {head_pan: 0.0167, head_tilt: -0.1473, l_shoulder_pitch: -0.0525, l_shoulder_roll: 0.1295, l_elbow: 0.358, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.1622, r_elbow: 0.2795, l_hip_yaw: -0.1067,
    l_hip_roll: -0.0788, l_hip_pitch: 0.2015, l_knee: 0.6807, l_ankle_pitch: 0.439, l_ankle_roll: 0.0514, r_hip_yaw: -0.1096, r_hip_roll: -0.007, r_hip_pitch: 0.2947, r_knee: 0.7517, r_ankle_pitch: 0.4169,
    r_ankle_roll: -0.0204}
- beat: 11.625
  pose: {head_pan: 0.016, head_tilt: -0.1468, l_shoulder_pitch: -0.0505, l_shoulder_roll: 0.1283, l_elbow: 0.3559, r_shoulder_pitch: -0.0386, r_shoulder_roll: -0.1611, r_elbow: 0.2796, l_hip_yaw: -0.1075,
    l_hip_roll: -0.0784, l_hip_pitch: 0.2028, l_knee: 0.6807, l_ankle_pitch: 0.4384, l_ankle_roll: 0.0513, r_hip_yaw: -0.1103, r_hip_roll: -0.0066, r_hip_pitch: 0.2955, r_knee: 0.7511, r_ankle_pitch: 0.4163,
    r_ankle_roll: -0.0205}
- beat: 11.75
  pose: {head_pan: 0.0153, head_tilt: -0.1464, l_shoulder_pitch: -0.0478, l_shoulder_roll: 0.1272, l_elbow: 0.3532, r_shoulder_pitch: -0.035, r_shoulder_roll: -0.1595, r_elbow: 0.2768, l_hip_yaw: -0.1083,
    l_hip_roll: -0.0779, l_hip_pitch: 0.2041, l_knee: 0.6809, l_ankle_pitch: 0.4379, l_ankle_roll: 0.0511, r_hip_yaw: -0.1111, r_hip_roll: -0.0061, r_hip_pitch: 0.2961, r_knee: 0.7504, r_ankle_pitch: 0.4157,
    r_ankle_roll: -0.0207}
- beat: 11.875
  pose: {head_pan: 0.0143, head_tilt: -0.1461, l_shoulder_pitch: -0.0451, l_shoulder_roll: 0.1269, l_elbow: 0.35, r_shoulder_pitch: -0.0302, r_shoulder_roll: -0.1579, r_elbow: 0.2722, l_hip_yaw: -0.109,
    l_hip_roll: -0.0766, l_hip_pitch: 0.205, l_knee: 0.6817, l_ankle_pitch: 0.438, l_ankle_roll: 0.0507, r_hip_yaw: -0.1118, r_hip_roll: -0.0049, r_hip_pitch: 0.2958, r_knee: 0.7494, r_ankle_pitch: 0.415,
    r_ankle_roll: -0.0211}
- beat: 12
  pose: {head_pan: 0.0129, head_tilt: -0.1459, l_shoulder_pitch: -0.044, l_shoulder_roll: 0.128, l_elbow: 0.348, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1565, r_elbow: 0.2684, l_hip_yaw: -0.1089,
    l_hip_roll: -0.0745, l_hip_pitch: 0.2054, l_knee: 0.6831, l_ankle_pitch: 0.4388, l_ankle_roll: 0.05, r_hip_yaw: -0.1117, r_hip_roll: -0.0027, r_hip_pitch: 0.2949, r_knee: 0.7479, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0219}
- beat: 12.125
  pose: {head_pan: 0.0115, head_tilt: -0.1458, l_shoulder_pitch: -0.0455, l_shoulder_roll: 0.1306, l_elbow: 0.3476, r_shoulder_pitch: -0.0224, r_shoulder_roll: -0.1555, r_elbow: 0.2677, l_hip_yaw: -0.1076,
    l_hip_roll: -0.072, l_hip_pitch: 0.2052, l_knee: 0.6848, l_ankle_pitch: 0.4401, l_ankle_roll: 0.0491, r_hip_yaw: -0.1104, r_hip_roll: -0.0001, r_hip_pitch: 0.2936, r_knee: 0.7463, r_ankle_pitch: 0.4134,
    r_ankle_roll: -0.0228}
- beat: 12.25
  pose: {head_pan: 0.0103, head_tilt: -0.1459, l_shoulder_pitch: -0.048, l_shoulder_roll: 0.1337, l_elbow: 0.3469, r_shoulder_pitch: -0.0218, r_shoulder_roll: -0.1548, r_elbow: 0.27, l_hip_yaw: -0.1056,
    l_hip_roll: -0.0695, l_hip_pitch: 0.2045, l_knee: 0.6864, l_ankle_pitch: 0.4418, l_ankle_roll: 0.0482, r_hip_yaw: -0.1085, r_hip_roll: 0.0024, r_hip_pitch: 0.2921, r_knee: 0.745, r_ankle_pitch: 0.4128,
    r_ankle_roll: -0.0238}
- beat: 12.375
  pose: {head_pan: 0.0092, head_tilt: -0.1462, l_shoulder_pitch: -0.0495, l_shoulder_roll: 0.1367, l_elbow: 0.3456, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.1545, r_elbow: 0.2753, l_hip_yaw: -0.1038,
    l_hip_roll: -0.0672, l_hip_pitch: 0.2035, l_knee: 0.6881, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0474, r_hip_yaw: -0.1067, r_hip_roll: 0.0049, r_hip_pitch: 0.2904, r_knee: 0.7437, r_ankle_pitch: 0.4123,
    r_ankle_roll: -0.0247}
- beat: 12.5
  pose: {head_pan: 0.0081, head_tilt: -0.1466, l_shoulder_pitch: -0.05, l_shoulder_roll: 0.1396, l_elbow: 0.3443, r_shoulder_pitch: -0.0262, r_shoulder_roll: -0.1545, r_elbow: 0.2836, l_hip_yaw: -0.1022,
    l_hip_roll: -0.0648, l_hip_pitch: 0.2023, l_knee: 0.6899, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0466, r_hip_yaw: -0.1052, r_hip_roll: 0.0073, r_hip_pitch: 0.2883, r_knee: 0.7425, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0256}
- beat: 12.625
  pose: {head_pan: 0.0071, head_tilt: -0.1474, l_shoulder_pitch: -0.0499, l_shoulder_roll: 0.1426, l_elbow: 0.3431, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.1538, r_elbow: 0.2937, l_hip_yaw: -0.1,
    l_hip_roll: -0.0622, l_hip_pitch: 0.2005, l_knee: 0.6918, l_ankle_pitch: 0.4475, l_ankle_roll: 0.0458, r_hip_yaw: -0.1032, r_hip_roll: 0.01, r_hip_pitch: 0.2858, r_knee: 0.7414, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.0265}
- beat: 12.75
  pose: {head_pan: 0.0062, head_tilt: -0.1486, l_shoulder_pitch: -0.0492, l_shoulder_roll: 0.1456, l_elbow: 0.3409, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1519, r_elbow: 0.3033, l_hip_yaw: -0.0964,
    l_hip_roll: -0.0595, l_hip_pitch: 0.1981, l_knee: 0.6938, l_ankle_pitch: 0.4501, l_ankle_roll: 0.0448, r_hip_yaw: -0.0997, r_hip_roll: 0.0129, r_hip_pitch: 0.2832, r_knee: 0.7404, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0277}
- beat: 12.875
  pose: {head_pan: 0.0053, head_tilt: -0.1499, l_shoulder_pitch: -0.0472, l_shoulder_roll: 0.1484, l_elbow: 0.3378, r_shoulder_pitch: -0.0429, r_shoulder_roll: -0.1498, r_elbow: 0.3114, l_hip_yaw: -0.0914,
    l_hip_roll: -0.0569, l_hip_pitch: 0.1958, l_knee: 0.6955, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0439, r_hip_yaw: -0.0948, r_hip_roll: 0.0157, r_hip_pitch: 0.2815, r_knee: 0.7396, r_ankle_pitch: 0.4111,
    r_ankle_roll: -0.0288}
- beat: 13
  pose: {head_pan: 0.0048, head_tilt: -0.1507, l_shoulder_pitch: -0.0443, l_shoulder_roll: 0.1511, l_elbow: 0.3346, r_shoulder_pitch: -0.0462, r_shoulder_roll: -0.1488, r_elbow: 0.3183, l_hip_yaw: -0.0852,
    l_hip_roll: -0.0545, l_hip_pitch: 0.194, l_knee: 0.6966, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0431, r_hip_yaw: -0.0887, r_hip_roll: 0.0183, r_hip_pitch: 0.2811, r_knee: 0.7388, r_ankle_pitch: 0.41,
    r_ankle_roll: -0.0298}
- beat: 13.125
  pose: {head_pan: 0.0045, head_tilt: -0.1506, l_shoulder_pitch: -0.0419, l_shoulder_roll: 0.1529, l_elbow: 0.3303, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1492, r_elbow: 0.3251, l_hip_yaw: -0.0779,
    l_hip_roll: -0.0523, l_hip_pitch: 0.1926, l_knee: 0.6974, l_ankle_pitch: 0.4566, l_ankle_roll: 0.0423, r_hip_yaw: -0.0814, r_hip_roll: 0.0207, r_hip_pitch: 0.2816, r_knee: 0.7382, r_ankle_pitch: 0.4084,
    r_ankle_roll: -0.0308}
- beat: 13.25
  pose: {head_pan: 0.0044, head_tilt: -0.1503, l_shoulder_pitch: -0.0404, l_shoulder_roll: 0.1534, l_elbow: 0.3239, r_shoulder_pitch: -0.0493, r_shoulder_roll: -0.1506, r_elbow: 0.3329, l_hip_yaw: -0.0701,
    l_hip_roll: -0.05, l_hip_pitch: 0.191, l_knee: 0.6982, l_ankle_pitch: 0.4586, l_ankle_roll: 0.0416, r_hip_yaw: -0.0737, r_hip_roll: 0.0232, r_hip_pitch: 0.2821, r_knee: 0.7375, r_ankle_pitch: 0.4069,
    r_ankle_roll: -0.0317}
- beat: 13.375
  pose: {head_pan: 0.0041, head_tilt: -0.1503, l_shoulder_pitch: -0.039, l_shoulder_roll: 0.1529, l_elbow: 0.3165, r_shoulder_pitch: -0.0542, r_shoulder_roll: -0.1527, r_elbow: 0.3418, l_hip_yaw: -0.0629,
    l_hip_roll: -0.0478, l_hip_pitch: 0.1894, l_knee: 0.699, l_ankle_pitch: 0.4606, l_ankle_roll: 0.0409, r_hip_yaw: -0.0665, r_hip_roll: 0.0257, r_hip_pitch: 0.2823, r_knee: 0.7368, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0326}
- beat: 13.5
  pose: {head_pan: 0.0036, head_tilt: -0.1512, l_shoulder_pitch: -0.0369, l_shoulder_roll: 0.1522, l_elbow: 0.3098, r_shoulder_pitch: -0.0618, r_shoulder_roll: -0.1553, r_elbow: 0.3508, l_hip_yaw: -0.0564,
    l_hip_roll: -0.0456, l_hip_pitch: 0.1878, l_knee: 0.6999, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0403, r_hip_yaw: -0.06, r_hip_roll: 0.0281, r_hip_pitch: 0.2823, r_knee: 0.7361, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0334}
- beat: 13.625
  pose: {head_pan: 0.0031, head_tilt: -0.1532, l_shoulder_pitch: -0.0344, l_shoulder_roll: 0.1519, l_elbow: 0.3051, r_shoulder_pitch: -0.0691, r_shoulder_roll: -0.1573, r_elbow: 0.3575, l_hip_yaw: -0.0501,
    l_hip_roll: -0.0434, l_hip_pitch: 0.1862, l_knee: 0.7008, l_ankle_pitch: 0.4647, l_ankle_roll: 0.0396, r_hip_yaw: -0.0538, r_hip_roll: 0.0304, r_hip_pitch: 0.2822, r_knee: 0.7354, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0342}
- beat: 13.75
  pose: {head_pan: 0.0027, head_tilt: -0.1555, l_shoulder_pitch: -0.0329, l_shoulder_roll: 0.152, l_elbow: 0.3026, r_shoulder_pitch: -0.0727, r_shoulder_roll: -0.1579, r_elbow: 0.3599, l_hip_yaw: -0.0434,
    l_hip_roll: -0.0411, l_hip_pitch: 0.1845, l_knee: 0.7017, l_ankle_pitch: 0.4667, l_ankle_roll: 0.0389, r_hip_yaw: -0.0471, r_hip_roll: 0.0328, r_hip_pitch: 0.2822, r_knee: 0.7348, r_ankle_pitch: 0.402,
    r_ankle_roll: -0.0351}
- beat: 13.875
  pose: {head_pan: 0.0023, head_tilt: -0.1569, l_shoulder_pitch: -0.0338, l_shoulder_roll: 0.1521, l_elbow: 0.302, r_shoulder_pitch: -0.0731, r_shoulder_roll: -0.157, r_elbow: 0.3586, l_hip_yaw: -0.0363,
    l_hip_roll: -0.0386, l_hip_pitch: 0.183, l_knee: 0.7026, l_ankle_pitch: 0.4687, l_ankle_roll: 0.0381, r_hip_yaw: -0.04, r_hip_roll: 0.0354, r_hip_pitch: 0.2825, r_knee: 0.7341, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.036}
- beat: 14
  pose: {head_pan: 0.0017, head_tilt: -0.1569, l_shoulder_pitch: -0.037, l_shoulder_roll: 0.1523, l_elbow: 0.3025, r_shoulder_pitch: -0.0714, r_shoulder_roll: -0.155, r_elbow: 0.3555, l_hip_yaw: -0.0291,
    l_hip_roll: -0.0359, l_hip_pitch: 0.182, l_knee: 0.7036, l_ankle_pitch: 0.4706, l_ankle_roll: 0.0371, r_hip_yaw: -0.0329, r_hip_roll: 0.0382, r_hip_pitch: 0.2832, r_knee: 0.733, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0371}
- beat: 14.125
  pose: {head_pan: 0.0009, head_tilt: -0.1558, l_shoulder_pitch: -0.0414, l_shoulder_roll: 0.1528, l_elbow: 0.3035, r_shoulder_pitch: -0.0681, r_shoulder_roll: -0.1528, r_elbow: 0.3519, l_hip_yaw: -0.022,
    l_hip_roll: -0.0328, l_hip_pitch: 0.1814, l_knee: 0.7046, l_ankle_pitch: 0.4724, l_ankle_roll: 0.036, r_hip_yaw: -0.0258, r_hip_roll: 0.0413, r_hip_pitch: 0.284, r_knee: 0.7317, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.0382}
- beat: 14.25
  pose: {head_pan: -0.0003, head_tilt: -0.1545, l_shoulder_pitch: -0.0461, l_shoulder_roll: 0.1536, l_elbow: 0.3049, r_shoulder_pitch: -0.063, r_shoulder_roll: -0.1509, r_elbow: 0.3473, l_hip_yaw: -0.0153,
    l_hip_roll: -0.0298, l_hip_pitch: 0.1811, l_knee: 0.7057, l_ankle_pitch: 0.4741, l_ankle_roll: 0.0349, r_hip_yaw: -0.019, r_hip_roll: 0.0444, r_hip_pitch: 0.285, r_knee: 0.7302, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0394}
- beat: 14.375
  pose: {head_pan: -0.0017, head_tilt: -0.1532, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.1541, l_elbow: 0.3063, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.1498, r_elbow: 0.3424, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0269, l_hip_pitch: 0.1812, l_knee: 0.7067, l_ankle_pitch: 0.4756, l_ankle_roll: 0.0339, r_hip_yaw: -0.0129, r_hip_roll: 0.0473, r_hip_pitch: 0.2861, r_knee: 0.7287, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0404}
- beat: 14.5
  pose: {head_pan: -0.0033, head_tilt: -0.1515, l_shoulder_pitch: -0.0548, l_shoulder_roll: 0.1539, l_elbow: 0.3066, r_shoulder_pitch: -0.0533, r_shoulder_roll: -0.149, r_elbow: 0.339, l_hip_yaw: -0.0038,
    l_hip_roll: -0.024, l_hip_pitch: 0.182, l_knee: 0.7078, l_ankle_pitch: 0.4767, l_ankle_roll: 0.0329, r_hip_yaw: -0.0074, r_hip_roll: 0.0502, r_hip_pitch: 0.2875, r_knee: 0.7269, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0414}
- beat: 14.625
  pose: {head_pan: -0.0046, head_tilt: -0.1496, l_shoulder_pitch: -0.0564, l_shoulder_roll: 0.1529, l_elbow: 0.3028, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.1484, r_elbow: 0.3378, l_hip_yaw: 0.0011,
    l_hip_roll: -0.0213, l_hip_pitch: 0.1832, l_knee: 0.7088, l_ankle_pitch: 0.4777, l_ankle_roll: 0.032, r_hip_yaw: -0.0025, r_hip_roll: 0.053, r_hip_pitch: 0.289, r_knee: 0.725, r_ankle_pitch: 0.388,
    r_ankle_roll: -0.0423}
- beat: 14.75
  pose: {head_pan: -0.0053, head_tilt: -0.148, l_shoulder_pitch: -0.0545, l_shoulder_roll: 0.1517, l_elbow: 0.2941, r_shoulder_pitch: -0.048, r_shoulder_roll: -0.1477, r_elbow: 0.3367, l_hip_yaw: 0.0054,
    l_hip_roll: -0.0189, l_hip_pitch: 0.1843, l_knee: 0.7097, l_ankle_pitch: 0.4785, l_ankle_roll: 0.0312, r_hip_yaw: 0.0019, r_hip_roll: 0.0553, r_hip_pitch: 0.2905, r_knee: 0.7233, r_ankle_pitch: 0.3858,
    r_ankle_roll: -0.0431}
- beat: 14.875
  pose: {head_pan: -0.0055, head_tilt: -0.1468, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.151, l_elbow: 0.282, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1469, r_elbow: 0.3348, l_hip_yaw: 0.0093,
    l_hip_roll: -0.0168, l_hip_pitch: 0.1851, l_knee: 0.7105, l_ankle_pitch: 0.4792, l_ankle_roll: 0.0305, r_hip_yaw: 0.0058, r_hip_roll: 0.0574, r_hip_pitch: 0.2916, r_knee: 0.7219, r_ankle_pitch: 0.384,
    r_ankle_roll: -0.0438}
- beat: 15
  pose: {head_pan: -0.0054, head_tilt: -0.1464, l_shoulder_pitch: -0.0444, l_shoulder_roll: 0.1511, l_elbow: 0.2688, r_shoulder_pitch: -0.0436, r_shoulder_roll: -0.1458, r_elbow: 0.3327, l_hip_yaw: 0.0129,
    l_hip_roll: -0.0149, l_hip_pitch: 0.1854, l_knee: 0.7113, l_ankle_pitch: 0.48, l_ankle_roll: 0.0298, r_hip_yaw: 0.0095, r_hip_roll: 0.0592, r_hip_pitch: 0.2924, r_knee: 0.7208, r_ankle_pitch: 0.3825,
    r_ankle_roll: -0.0444}
- beat: 15.125
  pose: {head_pan: -0.0052, head_tilt: -0.1473, l_shoulder_pitch: -0.0381, l_shoulder_roll: 0.1519, l_elbow: 0.2561, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1442, r_elbow: 0.331, l_hip_yaw: 0.0159,
    l_hip_roll: -0.0132, l_hip_pitch: 0.1855, l_knee: 0.712, l_ankle_pitch: 0.4807, l_ankle_roll: 0.0292, r_hip_yaw: 0.0125, r_hip_roll: 0.0609, r_hip_pitch: 0.2928, r_knee: 0.72, r_ankle_pitch: 0.3813,
    r_ankle_roll: -0.045}
- beat: 15.25
  pose: {head_pan: -0.0049, head_tilt: -0.1491, l_shoulder_pitch: -0.0319, l_shoulder_roll: 0.1531, l_elbow: 0.2454, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.1425, r_elbow: 0.3295, l_hip_yaw: 0.0185,
    l_hip_roll: -0.0119, l_hip_pitch: 0.1854, l_knee: 0.7127, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0286, r_hip_yaw: 0.015, r_hip_roll: 0.0623, r_hip_pitch: 0.293, r_knee: 0.7193, r_ankle_pitch: 0.3804,
    r_ankle_roll: -0.0455}
- beat: 15.375
  pose: {head_pan: -0.0045, head_tilt: -0.1511, l_shoulder_pitch: -0.0266, l_shoulder_roll: 0.1544, l_elbow: 0.2375, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.1412, r_elbow: 0.328, l_hip_yaw: 0.0206,
    l_hip_roll: -0.0107, l_hip_pitch: 0.1853, l_knee: 0.7133, l_ankle_pitch: 0.4819, l_ankle_roll: 0.0282, r_hip_yaw: 0.0172, r_hip_roll: 0.0634, r_hip_pitch: 0.2931, r_knee: 0.7188, r_ankle_pitch: 0.3796,
    r_ankle_roll: -0.046}
- beat: 15.5
  pose: {head_pan: -0.0042, head_tilt: -0.1526, l_shoulder_pitch: -0.0227, l_shoulder_roll: 0.1554, l_elbow: 0.2329, r_shoulder_pitch: -0.0304, r_shoulder_roll: -0.1403, r_elbow: 0.3272, l_hip_yaw: 0.0225,
    l_hip_roll: -0.0099, l_hip_pitch: 0.1852, l_knee: 0.7137, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0278, r_hip_yaw: 0.019, r_hip_roll: 0.0642, r_hip_pitch: 0.2933, r_knee: 0.7184, r_ankle_pitch: 0.3789,
    r_ankle_roll: -0.0463}
- beat: 15.625
  pose: {head_pan: -0.004, head_tilt: -0.1531, l_shoulder_pitch: -0.0203, l_shoulder_roll: 0.1555, l_elbow: 0.2308, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.1399, r_elbow: 0.328, l_hip_yaw: 0.0236,
    l_hip_roll: -0.0093, l_hip_pitch: 0.1854, l_knee: 0.7139, l_ankle_pitch: 0.4825, l_ankle_roll: 0.0276, r_hip_yaw: 0.0202, r_hip_roll: 0.0647, r_hip_pitch: 0.2937, r_knee: 0.7181, r_ankle_pitch: 0.3783,
    r_ankle_roll: -0.0465}
- beat: 15.75
  pose: {head_pan: -0.004, head_tilt: -0.153, l_shoulder_pitch: -0.0184, l_shoulder_roll: 0.1548, l_elbow: 0.2301, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.1399, r_elbow: 0.33, l_hip_yaw: 0.024, l_hip_roll: -0.009,
    l_hip_pitch: 0.1861, l_knee: 0.714, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0276, r_hip_yaw: 0.0207, r_hip_roll: 0.065, r_hip_pitch: 0.2943, r_knee: 0.7177, r_ankle_pitch: 0.3778, r_ankle_roll: -0.0466}
- beat: 15.875
  pose: {head_pan: -0.0043, head_tilt: -0.1525, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1539, l_elbow: 0.2296, r_shoulder_pitch: -0.0289, r_shoulder_roll: -0.1401, r_elbow: 0.3317, l_hip_yaw: 0.024,
    l_hip_roll: -0.0089, l_hip_pitch: 0.1869, l_knee: 0.714, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0275, r_hip_yaw: 0.0206, r_hip_roll: 0.0651, r_hip_pitch: 0.2949, r_knee: 0.7173, r_ankle_pitch: 0.3773,
    r_ankle_roll: -0.0466}
- beat: 16
  pose: {head_pan: -0.0045, head_tilt: -0.1522, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.153, l_elbow: 0.2285, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1406, r_elbow: 0.3321, l_hip_yaw: 0.0235,
    l_hip_roll: -0.009, l_hip_pitch: 0.1879, l_knee: 0.7139, l_ankle_pitch: 0.4816, l_ankle_roll: 0.0276, r_hip_yaw: 0.0202, r_hip_roll: 0.0651, r_hip_pitch: 0.2956, r_knee: 0.717, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0465}
