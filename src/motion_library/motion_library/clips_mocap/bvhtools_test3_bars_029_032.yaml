# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_029_032
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 29-32
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.009, head_tilt: -0.1718, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.1364, l_elbow: 0.2941, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1594, r_elbow: 0.2721, l_hip_yaw: -0.0244,
    l_hip_roll: -0.0649, l_hip_pitch: 0.1731, l_knee: 0.6843, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0467, r_hip_yaw: -0.0282, r_hip_roll: 0.0092, r_hip_pitch: 0.2955, r_knee: 0.7547, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0274}
- beat: 0.125
  pose: {head_pan: 0.0088, head_tilt: -0.1704, l_shoulder_pitch: -0.0544, l_shoulder_roll: 0.1343, l_elbow: 0.2961, r_shoulder_pitch: -0.0243, r_shoulder_roll: -0.1569, r_elbow: 0.2744, l_hip_yaw: -0.0183,
    l_hip_roll: -0.0626, l_hip_pitch: 0.1727, l_knee: 0.6849, l_ankle_pitch: 0.462, l_ankle_roll: 0.046, r_hip_yaw: -0.022, r_hip_roll: 0.0115, r_hip_pitch: 0.2965, r_knee: 0.7537, r_ankle_pitch: 0.4069,
    r_ankle_roll: -0.0282}
- beat: 0.25
  pose: {head_pan: 0.0085, head_tilt: -0.1693, l_shoulder_pitch: -0.0576, l_shoulder_roll: 0.1331, l_elbow: 0.301, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.155, r_elbow: 0.2775, l_hip_yaw: -0.0123,
    l_hip_roll: -0.0605, l_hip_pitch: 0.172, l_knee: 0.6855, l_ankle_pitch: 0.4634, l_ankle_roll: 0.0452, r_hip_yaw: -0.016, r_hip_roll: 0.0137, r_hip_pitch: 0.2973, r_knee: 0.7528, r_ankle_pitch: 0.4054,
    r_ankle_roll: -0.029}
- beat: 0.375
  pose: {head_pan: 0.0084, head_tilt: -0.1686, l_shoulder_pitch: -0.062, l_shoulder_roll: 0.1324, l_elbow: 0.3082, r_shoulder_pitch: -0.0313, r_shoulder_roll: -0.1534, r_elbow: 0.2828, l_hip_yaw: -0.007,
    l_hip_roll: -0.0585, l_hip_pitch: 0.1711, l_knee: 0.6861, l_ankle_pitch: 0.4648, l_ankle_roll: 0.0446, r_hip_yaw: -0.0107, r_hip_roll: 0.0157, r_hip_pitch: 0.2978, r_knee: 0.7521, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0297}
- beat: 0.5
  pose: {head_pan: 0.0087, head_tilt: -0.1684, l_shoulder_pitch: -0.0657, l_shoulder_roll: 0.1318, l_elbow: 0.316, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1525, r_elbow: 0.2915, l_hip_yaw: -0.003,
    l_hip_roll: -0.0568, l_hip_pitch: 0.1704, l_knee: 0.6867, l_ankle_pitch: 0.4661, l_ankle_roll: 0.044, r_hip_yaw: -0.0068, r_hip_roll: 0.0174, r_hip_pitch: 0.2978, r_knee: 0.7514, r_ankle_pitch: 0.4034,
    r_ankle_roll: -0.0303}
- beat: 0.625
  pose: {head_pan: 0.0092, head_tilt: -0.1689, l_shoulder_pitch: -0.0673, l_shoulder_roll: 0.1317, l_elbow: 0.3235, r_shoulder_pitch: -0.0442, r_shoulder_roll: -0.1523, r_elbow: 0.3039, l_hip_yaw: -0.0007,
    l_hip_roll: -0.0551, l_hip_pitch: 0.1701, l_knee: 0.6875, l_ankle_pitch: 0.4671, l_ankle_roll: 0.0434, r_hip_yaw: -0.0044, r_hip_roll: 0.0192, r_hip_pitch: 0.2976, r_knee: 0.7504, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0309}
- beat: 0.75
  pose: {head_pan: 0.0099, head_tilt: -0.1693, l_shoulder_pitch: -0.0677, l_shoulder_roll: 0.1331, l_elbow: 0.3317, r_shoulder_pitch: -0.0503, r_shoulder_roll: -0.1528, r_elbow: 0.3173, l_hip_yaw: 0.0007,
    l_hip_roll: -0.0533, l_hip_pitch: 0.1706, l_knee: 0.6884, l_ankle_pitch: 0.4677, l_ankle_roll: 0.0428, r_hip_yaw: -0.0031, r_hip_roll: 0.0209, r_hip_pitch: 0.2975, r_knee: 0.7492, r_ankle_pitch: 0.4017,
    r_ankle_roll: -0.0315}
- beat: 0.875
  pose: {head_pan: 0.0106, head_tilt: -0.1684, l_shoulder_pitch: -0.0679, l_shoulder_roll: 0.1358, l_elbow: 0.3402, r_shoulder_pitch: -0.0533, r_shoulder_roll: -0.1535, r_elbow: 0.3281, l_hip_yaw: 0.0019,
    l_hip_roll: -0.0515, l_hip_pitch: 0.1718, l_knee: 0.6893, l_ankle_pitch: 0.468, l_ankle_roll: 0.0422, r_hip_yaw: -0.0018, r_hip_roll: 0.0227, r_hip_pitch: 0.2981, r_knee: 0.7477, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0322}
- beat: 1
  pose: {head_pan: 0.0113, head_tilt: -0.1654, l_shoulder_pitch: -0.0672, l_shoulder_roll: 0.139, l_elbow: 0.3472, r_shoulder_pitch: -0.0527, r_shoulder_roll: -0.1538, r_elbow: 0.3335, l_hip_yaw: 0.0031,
    l_hip_roll: -0.0495, l_hip_pitch: 0.1738, l_knee: 0.6901, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0414, r_hip_yaw: -0.0005, r_hip_roll: 0.0247, r_hip_pitch: 0.2992, r_knee: 0.7459, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0329}
- beat: 1.125
  pose: {head_pan: 0.0116, head_tilt: -0.1616, l_shoulder_pitch: -0.0651, l_shoulder_roll: 0.1415, l_elbow: 0.3516, r_shoulder_pitch: -0.0496, r_shoulder_roll: -0.1537, r_elbow: 0.3329, l_hip_yaw: 0.0033,
    l_hip_roll: -0.0476, l_hip_pitch: 0.1762, l_knee: 0.691, l_ankle_pitch: 0.4678, l_ankle_roll: 0.0408, r_hip_yaw: -0.0002, r_hip_roll: 0.0266, r_hip_pitch: 0.3003, r_knee: 0.7439, r_ankle_pitch: 0.3966,
    r_ankle_roll: -0.0336}
- beat: 1.25
  pose: {head_pan: 0.0117, head_tilt: -0.1587, l_shoulder_pitch: -0.0626, l_shoulder_roll: 0.1428, l_elbow: 0.3549, r_shoulder_pitch: -0.0467, r_shoulder_roll: -0.1536, r_elbow: 0.3294, l_hip_yaw: 0.0014,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1782, l_knee: 0.692, l_ankle_pitch: 0.4675, l_ankle_roll: 0.0403, r_hip_yaw: -0.002, r_hip_roll: 0.028, r_hip_pitch: 0.3005, r_knee: 0.7423, r_ankle_pitch: 0.3956,
    r_ankle_roll: -0.034}
- beat: 1.375
  pose: {head_pan: 0.0119, head_tilt: -0.1571, l_shoulder_pitch: -0.0612, l_shoulder_roll: 0.1428, l_elbow: 0.3569, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.1536, r_elbow: 0.3242, l_hip_yaw: -0.0023,
    l_hip_roll: -0.0454, l_hip_pitch: 0.1798, l_knee: 0.6929, l_ankle_pitch: 0.4672, l_ankle_roll: 0.0401, r_hip_yaw: -0.0057, r_hip_roll: 0.0289, r_hip_pitch: 0.2996, r_knee: 0.7411, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0342}
- beat: 1.5
  pose: {head_pan: 0.0123, head_tilt: -0.1562, l_shoulder_pitch: -0.0611, l_shoulder_roll: 0.1419, l_elbow: 0.3573, r_shoulder_pitch: -0.044, r_shoulder_roll: -0.153, r_elbow: 0.3165, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0444, l_hip_pitch: 0.1814, l_knee: 0.6943, l_ankle_pitch: 0.4669, l_ankle_roll: 0.0398, r_hip_yaw: -0.0113, r_hip_roll: 0.0299, r_hip_pitch: 0.2979, r_knee: 0.7396, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0345}
- beat: 1.625
  pose: {head_pan: 0.0127, head_tilt: -0.1563, l_shoulder_pitch: -0.0613, l_shoulder_roll: 0.1419, l_elbow: 0.3569, r_shoulder_pitch: -0.0426, r_shoulder_roll: -0.152, r_elbow: 0.3067, l_hip_yaw: -0.0157,
    l_hip_roll: -0.0431, l_hip_pitch: 0.1833, l_knee: 0.696, l_ankle_pitch: 0.4665, l_ankle_roll: 0.0395, r_hip_yaw: -0.0191, r_hip_roll: 0.0311, r_hip_pitch: 0.2953, r_knee: 0.7378, r_ankle_pitch: 0.3964,
    r_ankle_roll: -0.0348}
- beat: 1.75
  pose: {head_pan: 0.0133, head_tilt: -0.1587, l_shoulder_pitch: -0.0621, l_shoulder_roll: 0.1438, l_elbow: 0.3574, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.1514, r_elbow: 0.2962, l_hip_yaw: -0.0251,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1846, l_knee: 0.6978, l_ankle_pitch: 0.4662, l_ankle_roll: 0.0392, r_hip_yaw: -0.0286, r_hip_roll: 0.0317, r_hip_pitch: 0.2917, r_knee: 0.7365, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0349}
- beat: 1.875
  pose: {head_pan: 0.014, head_tilt: -0.1636, l_shoulder_pitch: -0.0641, l_shoulder_roll: 0.1473, l_elbow: 0.3597, r_shoulder_pitch: -0.0395, r_shoulder_roll: -0.1514, r_elbow: 0.2843, l_hip_yaw: -0.0358,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1851, l_knee: 0.6993, l_ankle_pitch: 0.4658, l_ankle_roll: 0.0392, r_hip_yaw: -0.0393, r_hip_roll: 0.0316, r_hip_pitch: 0.2873, r_knee: 0.7359, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0348}
- beat: 2
  pose: {head_pan: 0.0141, head_tilt: -0.1696, l_shoulder_pitch: -0.0661, l_shoulder_roll: 0.1521, l_elbow: 0.3635, r_shoulder_pitch: -0.035, r_shoulder_roll: -0.1517, r_elbow: 0.2695, l_hip_yaw: -0.0482,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1868, l_knee: 0.7009, l_ankle_pitch: 0.4648, l_ankle_roll: 0.0392, r_hip_yaw: -0.0518, r_hip_roll: 0.0314, r_hip_pitch: 0.2832, r_knee: 0.7348, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0347}
- beat: 2.125
  pose: {head_pan: 0.013, head_tilt: -0.1745, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.1572, l_elbow: 0.3675, r_shoulder_pitch: -0.0272, r_shoulder_roll: -0.1519, r_elbow: 0.2558, l_hip_yaw: -0.0624,
    l_hip_roll: -0.0415, l_hip_pitch: 0.1917, l_knee: 0.7028, l_ankle_pitch: 0.4626, l_ankle_roll: 0.0388, r_hip_yaw: -0.0659, r_hip_roll: 0.0319, r_hip_pitch: 0.2809, r_knee: 0.7323, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0347}
- beat: 2.25
  pose: {head_pan: 0.0117, head_tilt: -0.1776, l_shoulder_pitch: -0.0615, l_shoulder_roll: 0.1613, l_elbow: 0.3693, r_shoulder_pitch: -0.0183, r_shoulder_roll: -0.1515, r_elbow: 0.2499, l_hip_yaw: -0.0751,
    l_hip_roll: -0.0403, l_hip_pitch: 0.1983, l_knee: 0.7043, l_ankle_pitch: 0.4598, l_ankle_roll: 0.0383, r_hip_yaw: -0.0784, r_hip_roll: 0.0328, r_hip_pitch: 0.2807, r_knee: 0.7292, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0349}
- beat: 2.375
  pose: {head_pan: 0.0112, head_tilt: -0.1791, l_shoulder_pitch: -0.058, l_shoulder_roll: 0.164, l_elbow: 0.3694, r_shoulder_pitch: -0.0103, r_shoulder_roll: -0.1498, r_elbow: 0.2534, l_hip_yaw: -0.084,
    l_hip_roll: -0.0395, l_hip_pitch: 0.204, l_knee: 0.705, l_ankle_pitch: 0.4571, l_ankle_roll: 0.038, r_hip_yaw: -0.0872, r_hip_roll: 0.0334, r_hip_pitch: 0.2818, r_knee: 0.7268, r_ankle_pitch: 0.4011,
    r_ankle_roll: -0.035}
- beat: 2.5
  pose: {head_pan: 0.0114, head_tilt: -0.1798, l_shoulder_pitch: -0.0577, l_shoulder_roll: 0.1659, l_elbow: 0.3697, r_shoulder_pitch: -0.004, r_shoulder_roll: -0.1472, r_elbow: 0.2628, l_hip_yaw: -0.0898,
    l_hip_roll: -0.0393, l_hip_pitch: 0.2083, l_knee: 0.7051, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0378, r_hip_yaw: -0.0929, r_hip_roll: 0.0334, r_hip_pitch: 0.2833, r_knee: 0.7255, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.035}
- beat: 2.625
  pose: {head_pan: 0.0117, head_tilt: -0.1807, l_shoulder_pitch: -0.0612, l_shoulder_roll: 0.1673, l_elbow: 0.3721, r_shoulder_pitch: -0.0001, r_shoulder_roll: -0.1448, r_elbow: 0.2739, l_hip_yaw: -0.095,
    l_hip_roll: -0.0394, l_hip_pitch: 0.2116, l_knee: 0.7049, l_ankle_pitch: 0.4529, l_ankle_roll: 0.0377, r_hip_yaw: -0.0979, r_hip_roll: 0.0331, r_hip_pitch: 0.2845, r_knee: 0.7246, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.0349}
- beat: 2.75
  pose: {head_pan: 0.0115, head_tilt: -0.1826, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.1679, l_elbow: 0.376, r_shoulder_pitch: 0.0006, r_shoulder_roll: -0.144, r_elbow: 0.2865, l_hip_yaw: -0.1003,
    l_hip_roll: -0.0397, l_hip_pitch: 0.2142, l_knee: 0.7048, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0377, r_hip_yaw: -0.1032, r_hip_roll: 0.0326, r_hip_pitch: 0.2848, r_knee: 0.7239, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.0346}
- beat: 2.875
  pose: {head_pan: 0.011, head_tilt: -0.185, l_shoulder_pitch: -0.0676, l_shoulder_roll: 0.1674, l_elbow: 0.3784, r_shoulder_pitch: -0.0013, r_shoulder_roll: -0.1446, r_elbow: 0.3011, l_hip_yaw: -0.1047,
    l_hip_roll: -0.0402, l_hip_pitch: 0.2157, l_knee: 0.7048, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0379, r_hip_yaw: -0.1075, r_hip_roll: 0.032, r_hip_pitch: 0.2847, r_knee: 0.7236, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0343}
- beat: 3
  pose: {head_pan: 0.0106, head_tilt: -0.1866, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.1662, l_elbow: 0.3763, r_shoulder_pitch: -0.0037, r_shoulder_roll: -0.146, r_elbow: 0.3165, l_hip_yaw: -0.1066,
    l_hip_roll: -0.0407, l_hip_pitch: 0.2163, l_knee: 0.7046, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0381, r_hip_yaw: -0.1094, r_hip_roll: 0.0314, r_hip_pitch: 0.2848, r_knee: 0.7237, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0341}
- beat: 3.125
  pose: {head_pan: 0.0104, head_tilt: -0.187, l_shoulder_pitch: -0.0665, l_shoulder_roll: 0.1646, l_elbow: 0.3695, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.1479, r_elbow: 0.332, l_hip_yaw: -0.1056,
    l_hip_roll: -0.0411, l_hip_pitch: 0.2161, l_knee: 0.7042, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0383, r_hip_yaw: -0.1084, r_hip_roll: 0.031, r_hip_pitch: 0.2853, r_knee: 0.7241, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0339}
- beat: 3.25
  pose: {head_pan: 0.0101, head_tilt: -0.1871, l_shoulder_pitch: -0.0642, l_shoulder_roll: 0.1626, l_elbow: 0.3623, r_shoulder_pitch: -0.0095, r_shoulder_roll: -0.1502, r_elbow: 0.3471, l_hip_yaw: -0.1036,
    l_hip_roll: -0.0417, l_hip_pitch: 0.2154, l_knee: 0.7038, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0386, r_hip_yaw: -0.1064, r_hip_roll: 0.0305, r_hip_pitch: 0.2857, r_knee: 0.7247, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0337}
- beat: 3.375
  pose: {head_pan: 0.0096, head_tilt: -0.1877, l_shoulder_pitch: -0.0608, l_shoulder_roll: 0.1601, l_elbow: 0.3569, r_shoulder_pitch: -0.0147, r_shoulder_roll: -0.1528, r_elbow: 0.36, l_hip_yaw: -0.1019,
    l_hip_roll: -0.0425, l_hip_pitch: 0.2142, l_knee: 0.7033, l_ankle_pitch: 0.4499, l_ankle_roll: 0.0389, r_hip_yaw: -0.1047, r_hip_roll: 0.0297, r_hip_pitch: 0.2858, r_knee: 0.7255, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0334}
- beat: 3.5
  pose: {head_pan: 0.0092, head_tilt: -0.1884, l_shoulder_pitch: -0.0573, l_shoulder_roll: 0.1571, l_elbow: 0.3539, r_shoulder_pitch: -0.0202, r_shoulder_roll: -0.1552, r_elbow: 0.3689, l_hip_yaw: -0.1006,
    l_hip_roll: -0.0437, l_hip_pitch: 0.213, l_knee: 0.7026, l_ankle_pitch: 0.45, l_ankle_roll: 0.0394, r_hip_yaw: -0.1034, r_hip_roll: 0.0286, r_hip_pitch: 0.2859, r_knee: 0.7265, r_ankle_pitch: 0.4011,
    r_ankle_roll: -0.0329}
- beat: 3.625
  pose: {head_pan: 0.009, head_tilt: -0.1888, l_shoulder_pitch: -0.0558, l_shoulder_roll: 0.1542, l_elbow: 0.3553, r_shoulder_pitch: -0.0248, r_shoulder_roll: -0.1569, r_elbow: 0.3731, l_hip_yaw: -0.0995,
    l_hip_roll: -0.0451, l_hip_pitch: 0.212, l_knee: 0.7017, l_ankle_pitch: 0.4499, l_ankle_roll: 0.04, r_hip_yaw: -0.1024, r_hip_roll: 0.0272, r_hip_pitch: 0.2862, r_knee: 0.7276, r_ankle_pitch: 0.4016,
    r_ankle_roll: -0.0324}
- beat: 3.75
  pose: {head_pan: 0.0088, head_tilt: -0.189, l_shoulder_pitch: -0.0567, l_shoulder_roll: 0.1522, l_elbow: 0.3617, r_shoulder_pitch: -0.0283, r_shoulder_roll: -0.1576, r_elbow: 0.3741, l_hip_yaw: -0.0982,
    l_hip_roll: -0.0467, l_hip_pitch: 0.211, l_knee: 0.7006, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0406, r_hip_yaw: -0.1011, r_hip_roll: 0.0257, r_hip_pitch: 0.2868, r_knee: 0.7289, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0318}
- beat: 3.875
  pose: {head_pan: 0.0087, head_tilt: -0.1892, l_shoulder_pitch: -0.0582, l_shoulder_roll: 0.151, l_elbow: 0.3692, r_shoulder_pitch: -0.0309, r_shoulder_roll: -0.1577, r_elbow: 0.3731, l_hip_yaw: -0.0963,
    l_hip_roll: -0.0484, l_hip_pitch: 0.2099, l_knee: 0.6993, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0412, r_hip_yaw: -0.0992, r_hip_roll: 0.024, r_hip_pitch: 0.2877, r_knee: 0.7304, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0313}
- beat: 4
  pose: {head_pan: 0.0089, head_tilt: -0.1893, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.1505, l_elbow: 0.3729, r_shoulder_pitch: -0.0321, r_shoulder_roll: -0.1574, r_elbow: 0.3702, l_hip_yaw: -0.0931,
    l_hip_roll: -0.0503, l_hip_pitch: 0.2085, l_knee: 0.6977, l_ankle_pitch: 0.4491, l_ankle_roll: 0.0418, r_hip_yaw: -0.096, r_hip_roll: 0.0222, r_hip_pitch: 0.289, r_knee: 0.7321, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0308}
- beat: 4.125
  pose: {head_pan: 0.0093, head_tilt: -0.1895, l_shoulder_pitch: -0.0562, l_shoulder_roll: 0.1506, l_elbow: 0.3714, r_shoulder_pitch: -0.0308, r_shoulder_roll: -0.1566, r_elbow: 0.3646, l_hip_yaw: -0.0891,
    l_hip_roll: -0.0523, l_hip_pitch: 0.207, l_knee: 0.696, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0424, r_hip_yaw: -0.0921, r_hip_roll: 0.0204, r_hip_pitch: 0.2906, r_knee: 0.734, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.0303}
- beat: 4.25
  pose: {head_pan: 0.0101, head_tilt: -0.1906, l_shoulder_pitch: -0.0529, l_shoulder_roll: 0.1513, l_elbow: 0.3676, r_shoulder_pitch: -0.0271, r_shoulder_roll: -0.1555, r_elbow: 0.3562, l_hip_yaw: -0.0855,
    l_hip_roll: -0.0544, l_hip_pitch: 0.2053, l_knee: 0.6943, l_ankle_pitch: 0.4486, l_ankle_roll: 0.043, r_hip_yaw: -0.0885, r_hip_roll: 0.0184, r_hip_pitch: 0.2921, r_knee: 0.736, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0298}
- beat: 4.375
  pose: {head_pan: 0.011, head_tilt: -0.1926, l_shoulder_pitch: -0.0495, l_shoulder_roll: 0.1525, l_elbow: 0.3632, r_shoulder_pitch: -0.0225, r_shoulder_roll: -0.1547, r_elbow: 0.3473, l_hip_yaw: -0.0827,
    l_hip_roll: -0.0567, l_hip_pitch: 0.2037, l_knee: 0.6926, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0437, r_hip_yaw: -0.0857, r_hip_roll: 0.0161, r_hip_pitch: 0.2934, r_knee: 0.7381, r_ankle_pitch: 0.4042,
    r_ankle_roll: -0.0292}
- beat: 4.5
  pose: {head_pan: 0.012, head_tilt: -0.1945, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1536, l_elbow: 0.3614, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.1551, r_elbow: 0.3406, l_hip_yaw: -0.0806,
    l_hip_roll: -0.0593, l_hip_pitch: 0.2023, l_knee: 0.6907, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0445, r_hip_yaw: -0.0836, r_hip_roll: 0.0136, r_hip_pitch: 0.2946, r_knee: 0.7403, r_ankle_pitch: 0.405,
    r_ankle_roll: -0.0284}
- beat: 4.625
  pose: {head_pan: 0.0129, head_tilt: -0.195, l_shoulder_pitch: -0.0534, l_shoulder_roll: 0.1544, l_elbow: 0.3706, r_shoulder_pitch: -0.0173, r_shoulder_roll: -0.1569, r_elbow: 0.3384, l_hip_yaw: -0.0786,
    l_hip_roll: -0.0622, l_hip_pitch: 0.2012, l_knee: 0.6885, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0455, r_hip_yaw: -0.0816, r_hip_roll: 0.0107, r_hip_pitch: 0.2964, r_knee: 0.7427, r_ankle_pitch: 0.4058,
    r_ankle_roll: -0.0275}
- beat: 4.75
  pose: {head_pan: 0.014, head_tilt: -0.1941, l_shoulder_pitch: -0.0655, l_shoulder_roll: 0.1544, l_elbow: 0.3921, r_shoulder_pitch: -0.0186, r_shoulder_roll: -0.1596, r_elbow: 0.3419, l_hip_yaw: -0.0762,
    l_hip_roll: -0.0655, l_hip_pitch: 0.2001, l_knee: 0.686, l_ankle_pitch: 0.4458, l_ankle_roll: 0.0466, r_hip_yaw: -0.0792, r_hip_roll: 0.0075, r_hip_pitch: 0.2986, r_knee: 0.7452, r_ankle_pitch: 0.4066,
    r_ankle_roll: -0.0264}
- beat: 4.875
  pose: {head_pan: 0.0155, head_tilt: -0.1927, l_shoulder_pitch: -0.0785, l_shoulder_roll: 0.1527, l_elbow: 0.4152, r_shoulder_pitch: -0.0228, r_shoulder_roll: -0.1632, r_elbow: 0.3509, l_hip_yaw: -0.0733,
    l_hip_roll: -0.0691, l_hip_pitch: 0.1988, l_knee: 0.6832, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0479, r_hip_yaw: -0.0762, r_hip_roll: 0.0039, r_hip_pitch: 0.3011, r_knee: 0.748, r_ankle_pitch: 0.4075,
    r_ankle_roll: -0.0252}
- beat: 5
  pose: {head_pan: 0.0174, head_tilt: -0.1914, l_shoulder_pitch: -0.0866, l_shoulder_roll: 0.1489, l_elbow: 0.4289, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1672, r_elbow: 0.362, l_hip_yaw: -0.0701,
    l_hip_roll: -0.0731, l_hip_pitch: 0.1972, l_knee: 0.6803, l_ankle_pitch: 0.444, l_ankle_roll: 0.0493, r_hip_yaw: -0.0729, r_hip_roll: -0.0001, r_hip_pitch: 0.3035, r_knee: 0.7512, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0238}
- beat: 5.125
  pose: {head_pan: 0.0192, head_tilt: -0.1908, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.1447, l_elbow: 0.4325, r_shoulder_pitch: -0.032, r_shoulder_roll: -0.1712, r_elbow: 0.3684, l_hip_yaw: -0.0669,
    l_hip_roll: -0.0772, l_hip_pitch: 0.1951, l_knee: 0.6775, l_ankle_pitch: 0.4432, l_ankle_roll: 0.0508, r_hip_yaw: -0.0697, r_hip_roll: -0.0041, r_hip_pitch: 0.3056, r_knee: 0.7546, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0224}
- beat: 5.25
  pose: {head_pan: 0.0205, head_tilt: -0.1914, l_shoulder_pitch: -0.0901, l_shoulder_roll: 0.1426, l_elbow: 0.4332, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.1742, r_elbow: 0.3667, l_hip_yaw: -0.0642,
    l_hip_roll: -0.081, l_hip_pitch: 0.1928, l_knee: 0.6751, l_ankle_pitch: 0.4426, l_ankle_roll: 0.0521, r_hip_yaw: -0.0671, r_hip_roll: -0.0078, r_hip_pitch: 0.3069, r_knee: 0.7579, r_ankle_pitch: 0.4114,
    r_ankle_roll: -0.0211}
- beat: 5.375
  pose: {head_pan: 0.0213, head_tilt: -0.1939, l_shoulder_pitch: -0.09, l_shoulder_roll: 0.1436, l_elbow: 0.4331, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.1765, r_elbow: 0.3602, l_hip_yaw: -0.0623,
    l_hip_roll: -0.0841, l_hip_pitch: 0.1902, l_knee: 0.6733, l_ankle_pitch: 0.4424, l_ankle_roll: 0.0531, r_hip_yaw: -0.0652, r_hip_roll: -0.0109, r_hip_pitch: 0.3073, r_knee: 0.7608, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.0201}
- beat: 5.5
  pose: {head_pan: 0.0221, head_tilt: -0.1983, l_shoulder_pitch: -0.0887, l_shoulder_roll: 0.1466, l_elbow: 0.431, r_shoulder_pitch: -0.03, r_shoulder_roll: -0.1789, r_elbow: 0.3547, l_hip_yaw: -0.0604,
    l_hip_roll: -0.0866, l_hip_pitch: 0.1876, l_knee: 0.672, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0539, r_hip_yaw: -0.0635, r_hip_roll: -0.0134, r_hip_pitch: 0.3072, r_knee: 0.7634, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0193}
- beat: 5.625
  pose: {head_pan: 0.0231, head_tilt: -0.2042, l_shoulder_pitch: -0.0868, l_shoulder_roll: 0.1498, l_elbow: 0.4268, r_shoulder_pitch: -0.0293, r_shoulder_roll: -0.1817, r_elbow: 0.3533, l_hip_yaw: -0.0577,
    l_hip_roll: -0.0885, l_hip_pitch: 0.1847, l_knee: 0.671, l_ankle_pitch: 0.443, l_ankle_roll: 0.0545, r_hip_yaw: -0.0608, r_hip_roll: -0.0153, r_hip_pitch: 0.3069, r_knee: 0.7657, r_ankle_pitch: 0.4157,
    r_ankle_roll: -0.0188}
- beat: 5.75
  pose: {head_pan: 0.0238, head_tilt: -0.2099, l_shoulder_pitch: -0.0851, l_shoulder_roll: 0.1515, l_elbow: 0.4213, r_shoulder_pitch: -0.0279, r_shoulder_roll: -0.1844, r_elbow: 0.3527, l_hip_yaw: -0.054,
    l_hip_roll: -0.0896, l_hip_pitch: 0.1821, l_knee: 0.6704, l_ankle_pitch: 0.4438, l_ankle_roll: 0.0548, r_hip_yaw: -0.0572, r_hip_roll: -0.0164, r_hip_pitch: 0.3066, r_knee: 0.7674, r_ankle_pitch: 0.4165,
    r_ankle_roll: -0.0185}
- beat: 5.875
  pose: {head_pan: 0.024, head_tilt: -0.2143, l_shoulder_pitch: -0.0831, l_shoulder_roll: 0.1524, l_elbow: 0.4156, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.1866, r_elbow: 0.3494, l_hip_yaw: -0.0502,
    l_hip_roll: -0.09, l_hip_pitch: 0.1802, l_knee: 0.6701, l_ankle_pitch: 0.4446, l_ankle_roll: 0.055, r_hip_yaw: -0.0536, r_hip_roll: -0.0167, r_hip_pitch: 0.3067, r_knee: 0.7684, r_ankle_pitch: 0.4166,
    r_ankle_roll: -0.0184}
- beat: 6
  pose: {head_pan: 0.0239, head_tilt: -0.2171, l_shoulder_pitch: -0.0803, l_shoulder_roll: 0.1536, l_elbow: 0.4116, r_shoulder_pitch: -0.0226, r_shoulder_roll: -0.1885, r_elbow: 0.3436, l_hip_yaw: -0.0467,
    l_hip_roll: -0.0901, l_hip_pitch: 0.1792, l_knee: 0.6698, l_ankle_pitch: 0.4451, l_ankle_roll: 0.055, r_hip_yaw: -0.0501, r_hip_roll: -0.0168, r_hip_pitch: 0.3074, r_knee: 0.769, r_ankle_pitch: 0.4163,
    r_ankle_roll: -0.0184}
- beat: 6.125
  pose: {head_pan: 0.0242, head_tilt: -0.2181, l_shoulder_pitch: -0.0768, l_shoulder_roll: 0.1553, l_elbow: 0.4096, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.1896, r_elbow: 0.3369, l_hip_yaw: -0.0431,
    l_hip_roll: -0.0908, l_hip_pitch: 0.1788, l_knee: 0.6689, l_ankle_pitch: 0.445, l_ankle_roll: 0.0552, r_hip_yaw: -0.0464, r_hip_roll: -0.0174, r_hip_pitch: 0.3091, r_knee: 0.7698, r_ankle_pitch: 0.4157,
    r_ankle_roll: -0.0183}
- beat: 6.25
  pose: {head_pan: 0.025, head_tilt: -0.2175, l_shoulder_pitch: -0.0733, l_shoulder_roll: 0.156, l_elbow: 0.4077, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.1892, r_elbow: 0.3295, l_hip_yaw: -0.0389,
    l_hip_roll: -0.0922, l_hip_pitch: 0.1787, l_knee: 0.6674, l_ankle_pitch: 0.4444, l_ankle_roll: 0.0556, r_hip_yaw: -0.0422, r_hip_roll: -0.0187, r_hip_pitch: 0.3119, r_knee: 0.7711, r_ankle_pitch: 0.4151,
    r_ankle_roll: -0.018}
- beat: 6.375
  pose: {head_pan: 0.026, head_tilt: -0.2163, l_shoulder_pitch: -0.0712, l_shoulder_roll: 0.1561, l_elbow: 0.4066, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.1878, r_elbow: 0.3214, l_hip_yaw: -0.0345,
    l_hip_roll: -0.0937, l_hip_pitch: 0.1786, l_knee: 0.6657, l_ankle_pitch: 0.4438, l_ankle_roll: 0.056, r_hip_yaw: -0.0377, r_hip_roll: -0.0202, r_hip_pitch: 0.3149, r_knee: 0.7725, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0176}
- beat: 6.5
  pose: {head_pan: 0.0266, head_tilt: -0.2159, l_shoulder_pitch: -0.0718, l_shoulder_roll: 0.1566, l_elbow: 0.4096, r_shoulder_pitch: -0.0108, r_shoulder_roll: -0.1866, r_elbow: 0.3143, l_hip_yaw: -0.0309,
    l_hip_roll: -0.0949, l_hip_pitch: 0.1781, l_knee: 0.6644, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0563, r_hip_yaw: -0.034, r_hip_roll: -0.0213, r_hip_pitch: 0.3169, r_knee: 0.7737, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0173}
- beat: 6.625
  pose: {head_pan: 0.0266, head_tilt: -0.2168, l_shoulder_pitch: -0.0752, l_shoulder_roll: 0.1583, l_elbow: 0.4183, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.187, r_elbow: 0.3104, l_hip_yaw: -0.029,
    l_hip_roll: -0.0957, l_hip_pitch: 0.1773, l_knee: 0.6638, l_ankle_pitch: 0.4436, l_ankle_roll: 0.0566, r_hip_yaw: -0.0321, r_hip_roll: -0.0221, r_hip_pitch: 0.3177, r_knee: 0.7747, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0171}
- beat: 6.75
  pose: {head_pan: 0.0267, head_tilt: -0.2179, l_shoulder_pitch: -0.0793, l_shoulder_roll: 0.1602, l_elbow: 0.427, r_shoulder_pitch: -0.0102, r_shoulder_roll: -0.1892, r_elbow: 0.3098, l_hip_yaw: -0.0284,
    l_hip_roll: -0.0967, l_hip_pitch: 0.177, l_knee: 0.6631, l_ankle_pitch: 0.4433, l_ankle_roll: 0.0569, r_hip_yaw: -0.0315, r_hip_roll: -0.0232, r_hip_pitch: 0.3183, r_knee: 0.7755, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0167}
- beat: 6.875
  pose: {head_pan: 0.0274, head_tilt: -0.2181, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.1611, l_elbow: 0.4293, r_shoulder_pitch: -0.0097, r_shoulder_roll: -0.192, r_elbow: 0.3099, l_hip_yaw: -0.0278,
    l_hip_roll: -0.0983, l_hip_pitch: 0.1772, l_knee: 0.6619, l_ankle_pitch: 0.4426, l_ankle_roll: 0.0574, r_hip_yaw: -0.0309, r_hip_roll: -0.0247, r_hip_pitch: 0.3198, r_knee: 0.7766, r_ankle_pitch: 0.4149,
    r_ankle_roll: -0.0162}
- beat: 7
  pose: {head_pan: 0.0287, head_tilt: -0.2177, l_shoulder_pitch: -0.0824, l_shoulder_roll: 0.1612, l_elbow: 0.4244, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.1946, r_elbow: 0.3078, l_hip_yaw: -0.0269,
    l_hip_roll: -0.1002, l_hip_pitch: 0.1775, l_knee: 0.6604, l_ankle_pitch: 0.4416, l_ankle_roll: 0.0581, r_hip_yaw: -0.03, r_hip_roll: -0.0267, r_hip_pitch: 0.3218, r_knee: 0.7779, r_ankle_pitch: 0.415,
    r_ankle_roll: -0.0155}
- beat: 7.125
  pose: {head_pan: 0.0305, head_tilt: -0.2172, l_shoulder_pitch: -0.0805, l_shoulder_roll: 0.161, l_elbow: 0.4171, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.1966, r_elbow: 0.3025, l_hip_yaw: -0.0266,
    l_hip_roll: -0.1021, l_hip_pitch: 0.1778, l_knee: 0.6591, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0587, r_hip_yaw: -0.0296, r_hip_roll: -0.0287, r_hip_pitch: 0.3234, r_knee: 0.7792, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0148}
- beat: 7.25
  pose: {head_pan: 0.0322, head_tilt: -0.2168, l_shoulder_pitch: -0.0792, l_shoulder_roll: 0.1614, l_elbow: 0.4141, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.1986, r_elbow: 0.2985, l_hip_yaw: -0.0279,
    l_hip_roll: -0.1036, l_hip_pitch: 0.1779, l_knee: 0.6583, l_ankle_pitch: 0.4398, l_ankle_roll: 0.0592, r_hip_yaw: -0.0308, r_hip_roll: -0.0302, r_hip_pitch: 0.3239, r_knee: 0.7802, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0143}
- beat: 7.375
  pose: {head_pan: 0.0342, head_tilt: -0.2161, l_shoulder_pitch: -0.0808, l_shoulder_roll: 0.1627, l_elbow: 0.4178, r_shoulder_pitch: -0.0005, r_shoulder_roll: -0.2008, r_elbow: 0.2983, l_hip_yaw: -0.0308,
    l_hip_roll: -0.105, l_hip_pitch: 0.1779, l_knee: 0.6579, l_ankle_pitch: 0.4391, l_ankle_roll: 0.0597, r_hip_yaw: -0.0338, r_hip_roll: -0.0316, r_hip_pitch: 0.3235, r_knee: 0.781, r_ankle_pitch: 0.4169,
    r_ankle_roll: -0.0138}
- beat: 7.5
  pose: {head_pan: 0.0365, head_tilt: -0.2146, l_shoulder_pitch: -0.085, l_shoulder_roll: 0.1644, l_elbow: 0.4272, r_shoulder_pitch: 0.0004, r_shoulder_roll: -0.2025, r_elbow: 0.2991, l_hip_yaw: -0.0347,
    l_hip_roll: -0.1065, l_hip_pitch: 0.1781, l_knee: 0.6574, l_ankle_pitch: 0.4383, l_ankle_roll: 0.0602, r_hip_yaw: -0.0377, r_hip_roll: -0.0332, r_hip_pitch: 0.3229, r_knee: 0.7818, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0132}
- beat: 7.625
  pose: {head_pan: 0.0392, head_tilt: -0.2115, l_shoulder_pitch: -0.0904, l_shoulder_roll: 0.1654, l_elbow: 0.4392, r_shoulder_pitch: 0.0053, r_shoulder_roll: -0.2026, r_elbow: 0.2954, l_hip_yaw: -0.0388,
    l_hip_roll: -0.1082, l_hip_pitch: 0.179, l_knee: 0.6567, l_ankle_pitch: 0.437, l_ankle_roll: 0.0607, r_hip_yaw: -0.0418, r_hip_roll: -0.035, r_hip_pitch: 0.323, r_knee: 0.7825, r_ankle_pitch: 0.419,
    r_ankle_roll: -0.0126}
- beat: 7.75
  pose: {head_pan: 0.042, head_tilt: -0.2064, l_shoulder_pitch: -0.0969, l_shoulder_roll: 0.1655, l_elbow: 0.4513, r_shoulder_pitch: 0.014, r_shoulder_roll: -0.2014, r_elbow: 0.2866, l_hip_yaw: -0.0432,
    l_hip_roll: -0.1097, l_hip_pitch: 0.1808, l_knee: 0.6559, l_ankle_pitch: 0.4353, l_ankle_roll: 0.0611, r_hip_yaw: -0.0461, r_hip_roll: -0.0366, r_hip_pitch: 0.3238, r_knee: 0.7829, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.012}
- beat: 7.875
  pose: {head_pan: 0.0447, head_tilt: -0.1998, l_shoulder_pitch: -0.1046, l_shoulder_roll: 0.1647, l_elbow: 0.462, r_shoulder_pitch: 0.0239, r_shoulder_roll: -0.2004, r_elbow: 0.277, l_hip_yaw: -0.0491,
    l_hip_roll: -0.1107, l_hip_pitch: 0.1835, l_knee: 0.6554, l_ankle_pitch: 0.4334, l_ankle_roll: 0.0614, r_hip_yaw: -0.0519, r_hip_roll: -0.0378, r_hip_pitch: 0.3245, r_knee: 0.7826, r_ankle_pitch: 0.4198,
    r_ankle_roll: -0.0115}
- beat: 8
  pose: {head_pan: 0.047, head_tilt: -0.193, l_shoulder_pitch: -0.1115, l_shoulder_roll: 0.1631, l_elbow: 0.4688, r_shoulder_pitch: 0.0316, r_shoulder_roll: -0.2, r_elbow: 0.2725, l_hip_yaw: -0.0569, l_hip_roll: -0.1111,
    l_hip_pitch: 0.1867, l_knee: 0.6555, l_ankle_pitch: 0.4315, l_ankle_roll: 0.0616, r_hip_yaw: -0.0596, r_hip_roll: -0.0384, r_hip_pitch: 0.3244, r_knee: 0.7816, r_ankle_pitch: 0.4201, r_ankle_roll: -0.0112}
- beat: 8.125
  pose: {head_pan: 0.0483, head_tilt: -0.1882, l_shoulder_pitch: -0.1153, l_shoulder_roll: 0.1615, l_elbow: 0.4681, r_shoulder_pitch: 0.0332, r_shoulder_roll: -0.1988, r_elbow: 0.278, l_hip_yaw: -0.0667,
    l_hip_roll: -0.1107, l_hip_pitch: 0.1898, l_knee: 0.6563, l_ankle_pitch: 0.4299, l_ankle_roll: 0.0615, r_hip_yaw: -0.0693, r_hip_roll: -0.0382, r_hip_pitch: 0.3229, r_knee: 0.78, r_ankle_pitch: 0.4207,
    r_ankle_roll: -0.0111}
- beat: 8.25
  pose: {head_pan: 0.0483, head_tilt: -0.1861, l_shoulder_pitch: -0.116, l_shoulder_roll: 0.1622, l_elbow: 0.4608, r_shoulder_pitch: 0.0293, r_shoulder_roll: -0.1961, r_elbow: 0.2894, l_hip_yaw: -0.0793,
    l_hip_roll: -0.1098, l_hip_pitch: 0.1928, l_knee: 0.6579, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0611, r_hip_yaw: -0.082, r_hip_roll: -0.0376, r_hip_pitch: 0.3195, r_knee: 0.7778, r_ankle_pitch: 0.422,
    r_ankle_roll: -0.0111}
- beat: 8.375
  pose: {head_pan: 0.0472, head_tilt: -0.1855, l_shoulder_pitch: -0.1139, l_shoulder_roll: 0.1655, l_elbow: 0.4504, r_shoulder_pitch: 0.0249, r_shoulder_roll: -0.1928, r_elbow: 0.2974, l_hip_yaw: -0.095,
    l_hip_roll: -0.1086, l_hip_pitch: 0.1957, l_knee: 0.66, l_ankle_pitch: 0.4272, l_ankle_roll: 0.0605, r_hip_yaw: -0.0977, r_hip_roll: -0.0369, r_hip_pitch: 0.3146, r_knee: 0.7755, r_ankle_pitch: 0.424,
    r_ankle_roll: -0.0112}
- beat: 8.5
  pose: {head_pan: 0.0459, head_tilt: -0.1849, l_shoulder_pitch: -0.1098, l_shoulder_roll: 0.1694, l_elbow: 0.4426, r_shoulder_pitch: 0.0246, r_shoulder_roll: -0.1896, r_elbow: 0.2982, l_hip_yaw: -0.111,
    l_hip_roll: -0.1077, l_hip_pitch: 0.1987, l_knee: 0.6621, l_ankle_pitch: 0.4257, l_ankle_roll: 0.06, r_hip_yaw: -0.1136, r_hip_roll: -0.0366, r_hip_pitch: 0.3097, r_knee: 0.7733, r_ankle_pitch: 0.426,
    r_ankle_roll: -0.0111}
- beat: 8.625
  pose: {head_pan: 0.0458, head_tilt: -0.1834, l_shoulder_pitch: -0.1066, l_shoulder_roll: 0.1707, l_elbow: 0.4447, r_shoulder_pitch: 0.0286, r_shoulder_roll: -0.1875, r_elbow: 0.2978, l_hip_yaw: -0.1218,
    l_hip_roll: -0.1074, l_hip_pitch: 0.201, l_knee: 0.6632, l_ankle_pitch: 0.4243, l_ankle_roll: 0.0598, r_hip_yaw: -0.1245, r_hip_roll: -0.0368, r_hip_pitch: 0.307, r_knee: 0.772, r_ankle_pitch: 0.4272,
    r_ankle_roll: -0.0109}
- beat: 8.75
  pose: {head_pan: 0.047, head_tilt: -0.1814, l_shoulder_pitch: -0.1059, l_shoulder_roll: 0.169, l_elbow: 0.4552, r_shoulder_pitch: 0.0324, r_shoulder_roll: -0.187, r_elbow: 0.3033, l_hip_yaw: -0.1269,
    l_hip_roll: -0.1079, l_hip_pitch: 0.2022, l_knee: 0.6634, l_ankle_pitch: 0.4232, l_ankle_roll: 0.0599, r_hip_yaw: -0.1296, r_hip_roll: -0.0375, r_hip_pitch: 0.3062, r_knee: 0.7717, r_ankle_pitch: 0.4277,
    r_ankle_roll: -0.0105}
- beat: 8.875
  pose: {head_pan: 0.0483, head_tilt: -0.1798, l_shoulder_pitch: -0.1056, l_shoulder_roll: 0.1655, l_elbow: 0.4631, r_shoulder_pitch: 0.0334, r_shoulder_roll: -0.1875, r_elbow: 0.3136, l_hip_yaw: -0.13,
    l_hip_roll: -0.1085, l_hip_pitch: 0.2026, l_knee: 0.6635, l_ankle_pitch: 0.4226, l_ankle_roll: 0.0602, r_hip_yaw: -0.1327, r_hip_roll: -0.0382, r_hip_pitch: 0.3054, r_knee: 0.7718, r_ankle_pitch: 0.4283,
    r_ankle_roll: -0.0101}
- beat: 9
  pose: {head_pan: 0.0487, head_tilt: -0.1793, l_shoulder_pitch: -0.1031, l_shoulder_roll: 0.1615, l_elbow: 0.4593, r_shoulder_pitch: 0.0319, r_shoulder_roll: -0.1877, r_elbow: 0.3235, l_hip_yaw: -0.1344,
    l_hip_roll: -0.1088, l_hip_pitch: 0.2026, l_knee: 0.6641, l_ankle_pitch: 0.4223, l_ankle_roll: 0.0603, r_hip_yaw: -0.1371, r_hip_roll: -0.0388, r_hip_pitch: 0.3036, r_knee: 0.7717, r_ankle_pitch: 0.4293,
    r_ankle_roll: -0.0098}
- beat: 9.125
  pose: {head_pan: 0.0483, head_tilt: -0.18, l_shoulder_pitch: -0.0987, l_shoulder_roll: 0.1581, l_elbow: 0.4456, r_shoulder_pitch: 0.0297, r_shoulder_roll: -0.1866, r_elbow: 0.3293, l_hip_yaw: -0.1401,
    l_hip_roll: -0.1089, l_hip_pitch: 0.2027, l_knee: 0.665, l_ankle_pitch: 0.4222, l_ankle_roll: 0.0603, r_hip_yaw: -0.1429, r_hip_roll: -0.0391, r_hip_pitch: 0.3009, r_knee: 0.7713, r_ankle_pitch: 0.4305,
    r_ankle_roll: -0.0095}
- beat: 9.25
  pose: {head_pan: 0.0478, head_tilt: -0.1809, l_shoulder_pitch: -0.0953, l_shoulder_roll: 0.1559, l_elbow: 0.4344, r_shoulder_pitch: 0.0281, r_shoulder_roll: -0.1852, r_elbow: 0.3322, l_hip_yaw: -0.1455,
    l_hip_roll: -0.1088, l_hip_pitch: 0.2029, l_knee: 0.6658, l_ankle_pitch: 0.422, l_ankle_roll: 0.0603, r_hip_yaw: -0.1483, r_hip_roll: -0.0394, r_hip_pitch: 0.2985, r_knee: 0.7708, r_ankle_pitch: 0.4316,
    r_ankle_roll: -0.0092}
- beat: 9.375
  pose: {head_pan: 0.0475, head_tilt: -0.1817, l_shoulder_pitch: -0.0944, l_shoulder_roll: 0.1549, l_elbow: 0.4307, r_shoulder_pitch: 0.0273, r_shoulder_roll: -0.1849, r_elbow: 0.3336, l_hip_yaw: -0.1496,
    l_hip_roll: -0.1089, l_hip_pitch: 0.2032, l_knee: 0.6664, l_ankle_pitch: 0.4218, l_ankle_roll: 0.0603, r_hip_yaw: -0.1524, r_hip_roll: -0.0396, r_hip_pitch: 0.2969, r_knee: 0.7705, r_ankle_pitch: 0.4324,
    r_ankle_roll: -0.009}
- beat: 9.5
  pose: {head_pan: 0.0473, head_tilt: -0.1822, l_shoulder_pitch: -0.0952, l_shoulder_roll: 0.1544, l_elbow: 0.4296, r_shoulder_pitch: 0.0268, r_shoulder_roll: -0.1859, r_elbow: 0.3341, l_hip_yaw: -0.1529,
    l_hip_roll: -0.109, l_hip_pitch: 0.2035, l_knee: 0.6667, l_ankle_pitch: 0.4216, l_ankle_roll: 0.0603, r_hip_yaw: -0.1558, r_hip_roll: -0.0399, r_hip_pitch: 0.2957, r_knee: 0.7702, r_ankle_pitch: 0.4331,
    r_ankle_roll: -0.0088}
- beat: 9.625
  pose: {head_pan: 0.0468, head_tilt: -0.1829, l_shoulder_pitch: -0.0956, l_shoulder_roll: 0.1538, l_elbow: 0.4263, r_shoulder_pitch: 0.0266, r_shoulder_roll: -0.1872, r_elbow: 0.3333, l_hip_yaw: -0.156,
    l_hip_roll: -0.1089, l_hip_pitch: 0.2039, l_knee: 0.6672, l_ankle_pitch: 0.4214, l_ankle_roll: 0.0603, r_hip_yaw: -0.1589, r_hip_roll: -0.04, r_hip_pitch: 0.2945, r_knee: 0.7698, r_ankle_pitch: 0.4336,
    r_ankle_roll: -0.0087}
- beat: 9.75
  pose: {head_pan: 0.0458, head_tilt: -0.184, l_shoulder_pitch: -0.0955, l_shoulder_roll: 0.1524, l_elbow: 0.4238, r_shoulder_pitch: 0.0264, r_shoulder_roll: -0.1876, r_elbow: 0.331, l_hip_yaw: -0.1582,
    l_hip_roll: -0.1085, l_hip_pitch: 0.2042, l_knee: 0.6678, l_ankle_pitch: 0.4215, l_ankle_roll: 0.0602, r_hip_yaw: -0.1611, r_hip_roll: -0.0397, r_hip_pitch: 0.2935, r_knee: 0.7693, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.0086}
- beat: 9.875
  pose: {head_pan: 0.0446, head_tilt: -0.1855, l_shoulder_pitch: -0.0961, l_shoulder_roll: 0.1508, l_elbow: 0.4246, r_shoulder_pitch: 0.0245, r_shoulder_roll: -0.1862, r_elbow: 0.327, l_hip_yaw: -0.1588,
    l_hip_roll: -0.108, l_hip_pitch: 0.2042, l_knee: 0.6682, l_ankle_pitch: 0.4217, l_ankle_roll: 0.0601, r_hip_yaw: -0.1618, r_hip_roll: -0.0393, r_hip_pitch: 0.2929, r_knee: 0.7688, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.0087}
- beat: 10
  pose: {head_pan: 0.0436, head_tilt: -0.1874, l_shoulder_pitch: -0.0988, l_shoulder_roll: 0.15, l_elbow: 0.4271, r_shoulder_pitch: 0.0194, r_shoulder_roll: -0.1829, r_elbow: 0.3211, l_hip_yaw: -0.1575,
    l_hip_roll: -0.1075, l_hip_pitch: 0.2037, l_knee: 0.6684, l_ankle_pitch: 0.4224, l_ankle_roll: 0.0599, r_hip_yaw: -0.1605, r_hip_roll: -0.0387, r_hip_pitch: 0.2926, r_knee: 0.7687, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.009}
- beat: 10.125
  pose: {head_pan: 0.0427, head_tilt: -0.1903, l_shoulder_pitch: -0.1032, l_shoulder_roll: 0.1517, l_elbow: 0.4277, r_shoulder_pitch: 0.0124, r_shoulder_roll: -0.1792, r_elbow: 0.3136, l_hip_yaw: -0.1543,
    l_hip_roll: -0.1067, l_hip_pitch: 0.2018, l_knee: 0.6688, l_ankle_pitch: 0.4239, l_ankle_roll: 0.0596, r_hip_yaw: -0.1573, r_hip_roll: -0.0377, r_hip_pitch: 0.2917, r_knee: 0.7686, r_ankle_pitch: 0.4341,
    r_ankle_roll: -0.0095}
- beat: 10.25
  pose: {head_pan: 0.0412, head_tilt: -0.1943, l_shoulder_pitch: -0.1062, l_shoulder_roll: 0.1551, l_elbow: 0.4259, r_shoulder_pitch: 0.0066, r_shoulder_roll: -0.1773, r_elbow: 0.3064, l_hip_yaw: -0.1492,
    l_hip_roll: -0.105, l_hip_pitch: 0.1992, l_knee: 0.6699, l_ankle_pitch: 0.4263, l_ankle_roll: 0.0591, r_hip_yaw: -0.1523, r_hip_roll: -0.0357, r_hip_pitch: 0.2901, r_knee: 0.7683, r_ankle_pitch: 0.434,
    r_ankle_roll: -0.0104}
- beat: 10.375
  pose: {head_pan: 0.0388, head_tilt: -0.1989, l_shoulder_pitch: -0.1035, l_shoulder_roll: 0.1573, l_elbow: 0.4219, r_shoulder_pitch: 0.0037, r_shoulder_roll: -0.1771, r_elbow: 0.2985, l_hip_yaw: -0.1421,
    l_hip_roll: -0.1019, l_hip_pitch: 0.1969, l_knee: 0.6716, l_ankle_pitch: 0.4292, l_ankle_roll: 0.0581, r_hip_yaw: -0.1453, r_hip_roll: -0.0321, r_hip_pitch: 0.2889, r_knee: 0.767, r_ankle_pitch: 0.4328,
    r_ankle_roll: -0.0118}
- beat: 10.5
  pose: {head_pan: 0.0357, head_tilt: -0.2033, l_shoulder_pitch: -0.0932, l_shoulder_roll: 0.1557, l_elbow: 0.415, r_shoulder_pitch: 0.0059, r_shoulder_roll: -0.1774, r_elbow: 0.2861, l_hip_yaw: -0.1335,
    l_hip_roll: -0.0972, l_hip_pitch: 0.1958, l_knee: 0.674, l_ankle_pitch: 0.432, l_ankle_roll: 0.0567, r_hip_yaw: -0.1367, r_hip_roll: -0.0269, r_hip_pitch: 0.2886, r_knee: 0.7645, r_ankle_pitch: 0.43,
    r_ankle_roll: -0.0136}
- beat: 10.625
  pose: {head_pan: 0.032, head_tilt: -0.2068, l_shoulder_pitch: -0.0808, l_shoulder_roll: 0.151, l_elbow: 0.4074, r_shoulder_pitch: 0.0136, r_shoulder_roll: -0.177, r_elbow: 0.27, l_hip_yaw: -0.1246, l_hip_roll: -0.0915,
    l_hip_pitch: 0.1961, l_knee: 0.6768, l_ankle_pitch: 0.4346, l_ankle_roll: 0.0551, r_hip_yaw: -0.1278, r_hip_roll: -0.0206, r_hip_pitch: 0.289, r_knee: 0.761, r_ankle_pitch: 0.4261, r_ankle_roll: -0.0159}
- beat: 10.75
  pose: {head_pan: 0.028, head_tilt: -0.2092, l_shoulder_pitch: -0.0748, l_shoulder_roll: 0.1474, l_elbow: 0.4049, r_shoulder_pitch: 0.0209, r_shoulder_roll: -0.1764, r_elbow: 0.26, l_hip_yaw: -0.117, l_hip_roll: -0.0852,
    l_hip_pitch: 0.1972, l_knee: 0.6799, l_ankle_pitch: 0.4371, l_ankle_roll: 0.0532, r_hip_yaw: -0.1203, r_hip_roll: -0.0139, r_hip_pitch: 0.2894, r_knee: 0.7568, r_ankle_pitch: 0.422, r_ankle_roll: -0.0182}
- beat: 10.875
  pose: {head_pan: 0.0235, head_tilt: -0.2109, l_shoulder_pitch: -0.0751, l_shoulder_roll: 0.1468, l_elbow: 0.4088, r_shoulder_pitch: 0.0228, r_shoulder_roll: -0.1765, r_elbow: 0.2613, l_hip_yaw: -0.1122,
    l_hip_roll: -0.0785, l_hip_pitch: 0.1995, l_knee: 0.6833, l_ankle_pitch: 0.4392, l_ankle_roll: 0.0511, r_hip_yaw: -0.1154, r_hip_roll: -0.007, r_hip_pitch: 0.2895, r_knee: 0.752, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0205}
- beat: 11
  pose: {head_pan: 0.0186, head_tilt: -0.2128, l_shoulder_pitch: -0.0755, l_shoulder_roll: 0.1474, l_elbow: 0.4137, r_shoulder_pitch: 0.0185, r_shoulder_roll: -0.1774, r_elbow: 0.2714, l_hip_yaw: -0.1106,
    l_hip_roll: -0.0718, l_hip_pitch: 0.2029, l_knee: 0.687, l_ankle_pitch: 0.4409, l_ankle_roll: 0.049, r_hip_yaw: -0.1137, r_hip_roll: -0.0, r_hip_pitch: 0.2892, r_knee: 0.7467, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0228}
- beat: 11.125
  pose: {head_pan: 0.0138, head_tilt: -0.2155, l_shoulder_pitch: -0.0703, l_shoulder_roll: 0.1464, l_elbow: 0.4105, r_shoulder_pitch: 0.009, r_shoulder_roll: -0.1777, r_elbow: 0.2877, l_hip_yaw: -0.1107,
    l_hip_roll: -0.0653, l_hip_pitch: 0.2069, l_knee: 0.6906, l_ankle_pitch: 0.4421, l_ankle_roll: 0.047, r_hip_yaw: -0.1137, r_hip_roll: 0.0065, r_hip_pitch: 0.2889, r_knee: 0.7414, r_ankle_pitch: 0.4109,
    r_ankle_roll: -0.0248}
- beat: 11.25
  pose: {head_pan: 0.0101, head_tilt: -0.2186, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.1433, l_elbow: 0.3955, r_shoulder_pitch: -0.0017, r_shoulder_roll: -0.1766, r_elbow: 0.3079, l_hip_yaw: -0.1094,
    l_hip_roll: -0.0594, l_hip_pitch: 0.2108, l_knee: 0.6937, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0452, r_hip_yaw: -0.1123, r_hip_roll: 0.0124, r_hip_pitch: 0.2895, r_knee: 0.7365, r_ankle_pitch: 0.4073,
    r_ankle_roll: -0.0267}
- beat: 11.375
  pose: {head_pan: 0.0077, head_tilt: -0.221, l_shoulder_pitch: -0.047, l_shoulder_roll: 0.1405, l_elbow: 0.3717, r_shoulder_pitch: -0.008, r_shoulder_roll: -0.1744, r_elbow: 0.3234, l_hip_yaw: -0.1047,
    l_hip_roll: -0.0537, l_hip_pitch: 0.2145, l_knee: 0.6963, l_ankle_pitch: 0.4442, l_ankle_roll: 0.0434, r_hip_yaw: -0.1074, r_hip_roll: 0.0184, r_hip_pitch: 0.2915, r_knee: 0.732, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0288}
- beat: 11.5
  pose: {head_pan: 0.0061, head_tilt: -0.2218, l_shoulder_pitch: -0.0377, l_shoulder_roll: 0.1403, l_elbow: 0.3469, r_shoulder_pitch: -0.0058, r_shoulder_roll: -0.1703, r_elbow: 0.3252, l_hip_yaw: -0.0963,
    l_hip_roll: -0.0473, l_hip_pitch: 0.2182, l_knee: 0.6988, l_ankle_pitch: 0.4457, l_ankle_roll: 0.0412, r_hip_yaw: -0.0989, r_hip_roll: 0.0251, r_hip_pitch: 0.2948, r_knee: 0.7273, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0312}
- beat: 11.625
  pose: {head_pan: 0.0053, head_tilt: -0.221, l_shoulder_pitch: -0.0355, l_shoulder_roll: 0.1444, l_elbow: 0.3313, r_shoulder_pitch: 0.0033, r_shoulder_roll: -0.1631, r_elbow: 0.312, l_hip_yaw: -0.086,
    l_hip_roll: -0.0397, l_hip_pitch: 0.2219, l_knee: 0.7018, l_ankle_pitch: 0.4478, l_ankle_roll: 0.0386, r_hip_yaw: -0.0884, r_hip_roll: 0.033, r_hip_pitch: 0.2983, r_knee: 0.722, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0342}
- beat: 11.75
  pose: {head_pan: 0.0049, head_tilt: -0.2195, l_shoulder_pitch: -0.0374, l_shoulder_roll: 0.151, l_elbow: 0.3251, r_shoulder_pitch: 0.0122, r_shoulder_roll: -0.1546, r_elbow: 0.292, l_hip_yaw: -0.0766,
    l_hip_roll: -0.0317, l_hip_pitch: 0.2256, l_knee: 0.7054, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0357, r_hip_yaw: -0.0787, r_hip_roll: 0.0413, r_hip_pitch: 0.3009, r_knee: 0.7164, r_ankle_pitch: 0.3859,
    r_ankle_roll: -0.0373}
- beat: 11.875
  pose: {head_pan: 0.0047, head_tilt: -0.2178, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.1572, l_elbow: 0.3193, r_shoulder_pitch: 0.0165, r_shoulder_roll: -0.1479, r_elbow: 0.2702, l_hip_yaw: -0.0686,
    l_hip_roll: -0.0243, l_hip_pitch: 0.2283, l_knee: 0.709, l_ankle_pitch: 0.453, l_ankle_roll: 0.0331, r_hip_yaw: -0.0707, r_hip_roll: 0.0489, r_hip_pitch: 0.3023, r_knee: 0.7114, r_ankle_pitch: 0.3813,
    r_ankle_roll: -0.0401}
- beat: 12
  pose: {head_pan: 0.0044, head_tilt: -0.217, l_shoulder_pitch: -0.0395, l_shoulder_roll: 0.1628, l_elbow: 0.3111, r_shoulder_pitch: 0.0127, r_shoulder_roll: -0.1444, r_elbow: 0.2519, l_hip_yaw: -0.0614,
    l_hip_roll: -0.0183, l_hip_pitch: 0.2285, l_knee: 0.7123, l_ankle_pitch: 0.4564, l_ankle_roll: 0.031, r_hip_yaw: -0.0635, r_hip_roll: 0.055, r_hip_pitch: 0.3018, r_knee: 0.7078, r_ankle_pitch: 0.3785,
    r_ankle_roll: -0.0424}
- beat: 12.125
  pose: {head_pan: 0.0039, head_tilt: -0.2172, l_shoulder_pitch: -0.0452, l_shoulder_roll: 0.1685, l_elbow: 0.3089, r_shoulder_pitch: -0.002, r_shoulder_roll: -0.1436, r_elbow: 0.2473, l_hip_yaw: -0.0535,
    l_hip_roll: -0.0134, l_hip_pitch: 0.2255, l_knee: 0.7153, l_ankle_pitch: 0.4608, l_ankle_roll: 0.0293, r_hip_yaw: -0.0556, r_hip_roll: 0.0601, r_hip_pitch: 0.2993, r_knee: 0.7058, r_ankle_pitch: 0.3776,
    r_ankle_roll: -0.0442}
- beat: 12.25
  pose: {head_pan: 0.0038, head_tilt: -0.2169, l_shoulder_pitch: -0.0564, l_shoulder_roll: 0.1733, l_elbow: 0.3181, r_shoulder_pitch: -0.0234, r_shoulder_roll: -0.1443, r_elbow: 0.2611, l_hip_yaw: -0.0439,
    l_hip_roll: -0.0089, l_hip_pitch: 0.2217, l_knee: 0.7178, l_ankle_pitch: 0.4655, l_ankle_roll: 0.0277, r_hip_yaw: -0.0462, r_hip_roll: 0.0647, r_hip_pitch: 0.297, r_knee: 0.7043, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0459}
- beat: 12.375
  pose: {head_pan: 0.0043, head_tilt: -0.2151, l_shoulder_pitch: -0.0662, l_shoulder_roll: 0.1755, l_elbow: 0.3322, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.1455, r_elbow: 0.2851, l_hip_yaw: -0.0325,
    l_hip_roll: -0.0046, l_hip_pitch: 0.2196, l_knee: 0.7197, l_ankle_pitch: 0.4694, l_ankle_roll: 0.0263, r_hip_yaw: -0.0348, r_hip_roll: 0.0692, r_hip_pitch: 0.2972, r_knee: 0.7025, r_ankle_pitch: 0.3744,
    r_ankle_roll: -0.0475}
- beat: 12.5
  pose: {head_pan: 0.0055, head_tilt: -0.213, l_shoulder_pitch: -0.0681, l_shoulder_roll: 0.1762, l_elbow: 0.3421, r_shoulder_pitch: -0.0562, r_shoulder_roll: -0.1466, r_elbow: 0.3076, l_hip_yaw: -0.0195,
    l_hip_roll: -0.0006, l_hip_pitch: 0.2186, l_knee: 0.721, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0249, r_hip_yaw: -0.0217, r_hip_roll: 0.0732, r_hip_pitch: 0.2994, r_knee: 0.7007, r_ankle_pitch: 0.371,
    r_ankle_roll: -0.049}
- beat: 12.625
  pose: {head_pan: 0.0071, head_tilt: -0.2124, l_shoulder_pitch: -0.0602, l_shoulder_roll: 0.1776, l_elbow: 0.3436, r_shoulder_pitch: -0.0625, r_shoulder_roll: -0.1478, r_elbow: 0.322, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0027, l_hip_pitch: 0.2167, l_knee: 0.722, l_ankle_pitch: 0.4751, l_ankle_roll: 0.0237, r_hip_yaw: -0.0079, r_hip_roll: 0.0766, r_hip_pitch: 0.3015, r_knee: 0.6996, r_ankle_pitch: 0.3678,
    r_ankle_roll: -0.0502}
- beat: 12.75
  pose: {head_pan: 0.0088, head_tilt: -0.2135, l_shoulder_pitch: -0.0486, l_shoulder_roll: 0.1794, l_elbow: 0.3417, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.1496, r_elbow: 0.3317, l_hip_yaw: 0.0082,
    l_hip_roll: 0.0056, l_hip_pitch: 0.2131, l_knee: 0.723, l_ankle_pitch: 0.4784, l_ankle_roll: 0.0226, r_hip_yaw: 0.0059, r_hip_roll: 0.0794, r_hip_pitch: 0.3024, r_knee: 0.6995, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0513}
- beat: 12.875
  pose: {head_pan: 0.0102, head_tilt: -0.2153, l_shoulder_pitch: -0.0393, l_shoulder_roll: 0.1802, l_elbow: 0.3415, r_shoulder_pitch: -0.068, r_shoulder_roll: -0.1507, r_elbow: 0.3395, l_hip_yaw: 0.0218,
    l_hip_roll: 0.0084, l_hip_pitch: 0.2089, l_knee: 0.7239, l_ankle_pitch: 0.4818, l_ankle_roll: 0.0216, r_hip_yaw: 0.0193, r_hip_roll: 0.0821, r_hip_pitch: 0.3027, r_knee: 0.6996, r_ankle_pitch: 0.3635,
    r_ankle_roll: -0.0522}
- beat: 13
  pose: {head_pan: 0.0112, head_tilt: -0.2173, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.1794, l_elbow: 0.3404, r_shoulder_pitch: -0.0674, r_shoulder_roll: -0.15, r_elbow: 0.3441, l_hip_yaw: 0.0336,
    l_hip_roll: 0.011, l_hip_pitch: 0.2054, l_knee: 0.7247, l_ankle_pitch: 0.4847, l_ankle_roll: 0.0206, r_hip_yaw: 0.031, r_hip_roll: 0.0846, r_hip_pitch: 0.3031, r_knee: 0.6996, r_ankle_pitch: 0.3618,
    r_ankle_roll: -0.0531}
- beat: 13.125
  pose: {head_pan: 0.0114, head_tilt: -0.2183, l_shoulder_pitch: -0.0261, l_shoulder_roll: 0.1768, l_elbow: 0.3283, r_shoulder_pitch: -0.0648, r_shoulder_roll: -0.1482, r_elbow: 0.3433, l_hip_yaw: 0.0414,
    l_hip_roll: 0.0127, l_hip_pitch: 0.2036, l_knee: 0.7252, l_ankle_pitch: 0.4864, l_ankle_roll: 0.02, r_hip_yaw: 0.0388, r_hip_roll: 0.0862, r_hip_pitch: 0.3039, r_knee: 0.6994, r_ankle_pitch: 0.3603,
    r_ankle_roll: -0.0536}
- beat: 13.25
  pose: {head_pan: 0.011, head_tilt: -0.2181, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1724, l_elbow: 0.3038, r_shoulder_pitch: -0.0617, r_shoulder_roll: -0.1469, r_elbow: 0.3391, l_hip_yaw: 0.0457,
    l_hip_roll: 0.0133, l_hip_pitch: 0.2035, l_knee: 0.7251, l_ankle_pitch: 0.4869, l_ankle_roll: 0.0198, r_hip_yaw: 0.0432, r_hip_roll: 0.0867, r_hip_pitch: 0.3052, r_knee: 0.6991, r_ankle_pitch: 0.3591,
    r_ankle_roll: -0.0537}
- beat: 13.375
  pose: {head_pan: 0.0103, head_tilt: -0.218, l_shoulder_pitch: -0.0082, l_shoulder_roll: 0.1674, l_elbow: 0.2776, r_shoulder_pitch: -0.0581, r_shoulder_roll: -0.146, r_elbow: 0.334, l_hip_yaw: 0.0489,
    l_hip_roll: 0.0134, l_hip_pitch: 0.2036, l_knee: 0.7248, l_ankle_pitch: 0.487, l_ankle_roll: 0.0198, r_hip_yaw: 0.0464, r_hip_roll: 0.0868, r_hip_pitch: 0.3065, r_knee: 0.6991, r_ankle_pitch: 0.3582,
    r_ankle_roll: -0.0537}
- beat: 13.5
  pose: {head_pan: 0.0096, head_tilt: -0.2196, l_shoulder_pitch: -0.0053, l_shoulder_roll: 0.1636, l_elbow: 0.2589, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.1448, r_elbow: 0.328, l_hip_yaw: 0.0525,
    l_hip_roll: 0.0135, l_hip_pitch: 0.2024, l_knee: 0.7246, l_ankle_pitch: 0.4876, l_ankle_roll: 0.0198, r_hip_yaw: 0.05, r_hip_roll: 0.0868, r_hip_pitch: 0.3069, r_knee: 0.6995, r_ankle_pitch: 0.3579,
    r_ankle_roll: -0.0536}
- beat: 13.625
  pose: {head_pan: 0.0092, head_tilt: -0.2215, l_shoulder_pitch: -0.0079, l_shoulder_roll: 0.1614, l_elbow: 0.2483, r_shoulder_pitch: -0.0482, r_shoulder_roll: -0.143, r_elbow: 0.3209, l_hip_yaw: 0.0569,
    l_hip_roll: 0.0136, l_hip_pitch: 0.2003, l_knee: 0.7242, l_ankle_pitch: 0.4887, l_ankle_roll: 0.0196, r_hip_yaw: 0.0543, r_hip_roll: 0.0869, r_hip_pitch: 0.307, r_knee: 0.7002, r_ankle_pitch: 0.3579,
    r_ankle_roll: -0.0537}
- beat: 13.75
  pose: {head_pan: 0.0092, head_tilt: -0.2205, l_shoulder_pitch: -0.0126, l_shoulder_roll: 0.1598, l_elbow: 0.2409, r_shoulder_pitch: -0.0453, r_shoulder_roll: -0.1411, r_elbow: 0.3165, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0139, l_hip_pitch: 0.1991, l_knee: 0.7238, l_ankle_pitch: 0.4895, l_ankle_roll: 0.0195, r_hip_yaw: 0.059, r_hip_roll: 0.0871, r_hip_pitch: 0.3078, r_knee: 0.7006, r_ankle_pitch: 0.3573,
    r_ankle_roll: -0.0538}
- beat: 13.875
  pose: {head_pan: 0.0095, head_tilt: -0.216, l_shoulder_pitch: -0.0178, l_shoulder_roll: 0.1583, l_elbow: 0.2367, r_shoulder_pitch: -0.0465, r_shoulder_roll: -0.1403, r_elbow: 0.3193, l_hip_yaw: 0.0667,
    l_hip_roll: 0.0143, l_hip_pitch: 0.1992, l_knee: 0.7232, l_ankle_pitch: 0.4898, l_ankle_roll: 0.0193, r_hip_yaw: 0.0642, r_hip_roll: 0.0873, r_hip_pitch: 0.31, r_knee: 0.7003, r_ankle_pitch: 0.3561,
    r_ankle_roll: -0.0538}
- beat: 14
  pose: {head_pan: 0.0101, head_tilt: -0.2095, l_shoulder_pitch: -0.0241, l_shoulder_roll: 0.158, l_elbow: 0.2368, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.1425, r_elbow: 0.3305, l_hip_yaw: 0.072,
    l_hip_roll: 0.0144, l_hip_pitch: 0.2, l_knee: 0.7224, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0192, r_hip_yaw: 0.0696, r_hip_roll: 0.0873, r_hip_pitch: 0.3128, r_ankle_pitch: 0.3545, r_ankle_roll: -0.0538}
- beat: 14.125
  pose: {head_pan: 0.0108, head_tilt: -0.2037, l_shoulder_pitch: -0.0301, l_shoulder_roll: 0.1598, l_elbow: 0.2379, r_shoulder_pitch: -0.0585, r_shoulder_roll: -0.1484, r_elbow: 0.3481, l_hip_yaw: 0.0769,
    l_hip_roll: 0.0139, l_hip_pitch: 0.2, l_knee: 0.7212, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0193, r_hip_yaw: 0.0746, r_hip_roll: 0.0867, r_hip_pitch: 0.3153, r_knee: 0.7002, r_ankle_pitch: 0.3535,
    r_ankle_roll: -0.0535}
- beat: 14.25
  pose: {head_pan: 0.0109, head_tilt: -0.1997, l_shoulder_pitch: -0.0334, l_shoulder_roll: 0.1631, l_elbow: 0.2347, r_shoulder_pitch: -0.0634, r_shoulder_roll: -0.1554, r_elbow: 0.3653, l_hip_yaw: 0.0809,
    l_hip_roll: 0.0131, l_hip_pitch: 0.1992, l_knee: 0.7201, l_ankle_pitch: 0.49, l_ankle_roll: 0.0196, r_hip_yaw: 0.0786, r_hip_roll: 0.0858, r_hip_pitch: 0.3168, r_knee: 0.701, r_ankle_pitch: 0.3531,
    r_ankle_roll: -0.0532}
- beat: 14.375
  pose: {head_pan: 0.0105, head_tilt: -0.1964, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.1669, l_elbow: 0.2281, r_shoulder_pitch: -0.0646, r_shoulder_roll: -0.1609, r_elbow: 0.3761, l_hip_yaw: 0.0838,
    l_hip_roll: 0.0118, l_hip_pitch: 0.198, l_knee: 0.7189, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0199, r_hip_yaw: 0.0816, r_hip_roll: 0.0844, r_hip_pitch: 0.3178, r_knee: 0.7022, r_ankle_pitch: 0.3533,
    r_ankle_roll: -0.0527}
- beat: 14.5
  pose: {head_pan: 0.01, head_tilt: -0.1928, l_shoulder_pitch: -0.0299, l_shoulder_roll: 0.1714, l_elbow: 0.2238, r_shoulder_pitch: -0.0617, r_shoulder_roll: -0.1644, r_elbow: 0.3788, l_hip_yaw: 0.0855,
    l_hip_roll: 0.0092, l_hip_pitch: 0.1967, l_knee: 0.7169, l_ankle_pitch: 0.4891, l_ankle_roll: 0.0207, r_hip_yaw: 0.0832, r_hip_roll: 0.0819, r_hip_pitch: 0.319, r_knee: 0.7042, r_ankle_pitch: 0.3539,
    r_ankle_roll: -0.0519}
- beat: 14.625
  pose: {head_pan: 0.0097, head_tilt: -0.1882, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1757, l_elbow: 0.2267, r_shoulder_pitch: -0.0561, r_shoulder_roll: -0.1668, r_elbow: 0.3754, l_hip_yaw: 0.0856,
    l_hip_roll: 0.0051, l_hip_pitch: 0.1952, l_knee: 0.7142, l_ankle_pitch: 0.4875, l_ankle_roll: 0.022, r_hip_yaw: 0.0833, r_hip_roll: 0.0778, r_hip_pitch: 0.3204, r_knee: 0.7072, r_ankle_pitch: 0.3552,
    r_ankle_roll: -0.0507}
- beat: 14.75
  pose: {head_pan: 0.0091, head_tilt: -0.1831, l_shoulder_pitch: -0.0182, l_shoulder_roll: 0.1777, l_elbow: 0.2331, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.1686, r_elbow: 0.3705, l_hip_yaw: 0.0842,
    l_hip_roll: 0.0005, l_hip_pitch: 0.1936, l_knee: 0.7113, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0236, r_hip_yaw: 0.0819, r_hip_roll: 0.0733, r_hip_pitch: 0.3212, r_knee: 0.7106, r_ankle_pitch: 0.3571,
    r_ankle_roll: -0.0492}
- beat: 14.875
  pose: {head_pan: 0.008, head_tilt: -0.1776, l_shoulder_pitch: -0.0111, l_shoulder_roll: 0.1771, l_elbow: 0.2393, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1695, r_elbow: 0.3677, l_hip_yaw: 0.0813,
    l_hip_roll: -0.004, l_hip_pitch: 0.1921, l_knee: 0.7088, l_ankle_pitch: 0.4837, l_ankle_roll: 0.0252, r_hip_yaw: 0.0789, r_hip_roll: 0.0689, r_hip_pitch: 0.3215, r_knee: 0.7138, r_ankle_pitch: 0.3593,
    r_ankle_roll: -0.0478}
- beat: 15
  pose: {head_pan: 0.0067, head_tilt: -0.1721, l_shoulder_pitch: -0.0028, l_shoulder_roll: 0.1756, l_elbow: 0.2462, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1702, r_elbow: 0.3698, l_hip_yaw: 0.0755,
    l_hip_roll: -0.0089, l_hip_pitch: 0.1913, l_knee: 0.7063, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0269, r_hip_yaw: 0.0731, r_hip_roll: 0.0642, r_hip_pitch: 0.3212, r_knee: 0.7169, r_ankle_pitch: 0.3619,
    r_ankle_roll: -0.0463}
- beat: 15.125
  pose: {head_pan: 0.0055, head_tilt: -0.1671, l_shoulder_pitch: 0.008, l_shoulder_roll: 0.1755, l_elbow: 0.2552, r_shoulder_pitch: -0.0532, r_shoulder_roll: -0.1713, r_elbow: 0.377, l_hip_yaw: 0.0655,
    l_hip_roll: -0.0146, l_hip_pitch: 0.1914, l_knee: 0.7037, l_ankle_pitch: 0.4782, l_ankle_roll: 0.029, r_hip_yaw: 0.063, r_hip_roll: 0.0588, r_hip_pitch: 0.3206, r_knee: 0.7201, r_ankle_pitch: 0.3654,
    r_ankle_roll: -0.0445}
- beat: 15.25
  pose: {head_pan: 0.0051, head_tilt: -0.163, l_shoulder_pitch: 0.0207, l_shoulder_roll: 0.1763, l_elbow: 0.2635, r_shoulder_pitch: -0.0592, r_shoulder_roll: -0.1721, r_elbow: 0.3824, l_hip_yaw: 0.0527,
    l_hip_roll: -0.0212, l_hip_pitch: 0.1921, l_knee: 0.7008, l_ankle_pitch: 0.4742, l_ankle_roll: 0.0313, r_hip_yaw: 0.0501, r_hip_roll: 0.0525, r_hip_pitch: 0.3197, r_knee: 0.7236, r_ankle_pitch: 0.3693,
    r_ankle_roll: -0.0424}
- beat: 15.375
  pose: {head_pan: 0.0052, head_tilt: -0.1596, l_shoulder_pitch: 0.0326, l_shoulder_roll: 0.1749, l_elbow: 0.2678, r_shoulder_pitch: -0.0599, r_shoulder_roll: -0.1717, r_elbow: 0.3812, l_hip_yaw: 0.0399,
    l_hip_roll: -0.0281, l_hip_pitch: 0.1929, l_knee: 0.6977, l_ankle_pitch: 0.47, l_ankle_roll: 0.0337, r_hip_yaw: 0.0373, r_hip_roll: 0.0458, r_hip_pitch: 0.3191, r_knee: 0.7273, r_ankle_pitch: 0.3733,
    r_ankle_roll: -0.0403}
- beat: 15.5
  pose: {head_pan: 0.0054, head_tilt: -0.1569, l_shoulder_pitch: 0.0409, l_shoulder_roll: 0.1699, l_elbow: 0.2684, r_shoulder_pitch: -0.0553, r_shoulder_roll: -0.1701, r_elbow: 0.375, l_hip_yaw: 0.0281,
    l_hip_roll: -0.0344, l_hip_pitch: 0.1938, l_knee: 0.6949, l_ankle_pitch: 0.4661, l_ankle_roll: 0.036, r_hip_yaw: 0.0255, r_hip_roll: 0.0397, r_hip_pitch: 0.3187, r_knee: 0.7306, r_ankle_pitch: 0.3768,
    r_ankle_roll: -0.0381}
- beat: 15.625
  pose: {head_pan: 0.0047, head_tilt: -0.1552, l_shoulder_pitch: 0.044, l_shoulder_roll: 0.1622, l_elbow: 0.268, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.1683, r_elbow: 0.3695, l_hip_yaw: 0.0174,
    l_hip_roll: -0.0392, l_hip_pitch: 0.1944, l_knee: 0.6931, l_ankle_pitch: 0.4632, l_ankle_roll: 0.0378, r_hip_yaw: 0.0147, r_hip_roll: 0.0349, r_hip_pitch: 0.3175, r_knee: 0.7332, r_ankle_pitch: 0.3801,
    r_ankle_roll: -0.0364}
- beat: 15.75
  pose: {head_pan: 0.0032, head_tilt: -0.1554, l_shoulder_pitch: 0.0425, l_shoulder_roll: 0.1545, l_elbow: 0.2695, r_shoulder_pitch: -0.0447, r_shoulder_roll: -0.1673, r_elbow: 0.3678, l_hip_yaw: 0.0075,
    l_hip_roll: -0.0428, l_hip_pitch: 0.1937, l_knee: 0.6922, l_ankle_pitch: 0.4614, l_ankle_roll: 0.0392, r_hip_yaw: 0.0047, r_hip_roll: 0.0314, r_hip_pitch: 0.3148, r_knee: 0.7353, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0351}
- beat: 15.875
  pose: {head_pan: 0.0019, head_tilt: -0.1571, l_shoulder_pitch: 0.0365, l_shoulder_roll: 0.1469, l_elbow: 0.2745, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.1676, r_elbow: 0.369, l_hip_yaw: -0.0017,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1916, l_knee: 0.6915, l_ankle_pitch: 0.4606, l_ankle_roll: 0.0405, r_hip_yaw: -0.0046, r_hip_roll: 0.0279, r_hip_pitch: 0.3108, r_knee: 0.7378, r_ankle_pitch: 0.3877,
    r_ankle_roll: -0.0337}
- beat: 16
  pose: {head_pan: 0.0012, head_tilt: -0.159, l_shoulder_pitch: 0.0251, l_shoulder_roll: 0.1392, l_elbow: 0.2829, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.1687, r_elbow: 0.3714, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1881, l_knee: 0.6905, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0421, r_hip_yaw: -0.0132, r_hip_roll: 0.0238, r_hip_pitch: 0.3063, r_knee: 0.7412, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0321}
