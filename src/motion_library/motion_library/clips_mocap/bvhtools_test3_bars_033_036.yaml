# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_033_036
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 33-36, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0012, head_tilt: -0.159, l_shoulder_pitch: 0.0251, l_shoulder_roll: 0.1392, l_elbow: 0.2829, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.1687, r_elbow: 0.3714, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1881, l_knee: 0.6905, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0421, r_hip_yaw: -0.0132, r_hip_roll: 0.0238, r_hip_pitch: 0.3063, r_knee: 0.7412, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0321}
- beat: 0.125
  pose: {head_pan: 0.0013, head_tilt: -0.1595, l_shoulder_pitch: 0.018, l_shoulder_roll: 0.1358, l_elbow: 0.287, r_shoulder_pitch: -0.0473, r_shoulder_roll: -0.1692, r_elbow: 0.3718, l_hip_yaw: -0.0136,
    l_hip_roll: -0.0524, l_hip_pitch: 0.1861, l_knee: 0.69, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0429, r_hip_yaw: -0.0168, r_hip_roll: 0.0218, r_hip_pitch: 0.3042, r_knee: 0.7429, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0313}
- beat: 0.25
  pose: {head_pan: 0.0016, head_tilt: -0.1601, l_shoulder_pitch: 0.0057, l_shoulder_roll: 0.1306, l_elbow: 0.2927, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.1694, r_elbow: 0.3705, l_hip_yaw: -0.0189,
    l_hip_roll: -0.0558, l_hip_pitch: 0.1828, l_knee: 0.6889, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0441, r_hip_yaw: -0.0223, r_hip_roll: 0.0184, r_hip_pitch: 0.3008, r_knee: 0.7458, r_ankle_pitch: 0.399,
    r_ankle_roll: -0.0301}
- beat: 0.375
  pose: {head_pan: 0.0027, head_tilt: -0.1606, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1254, l_elbow: 0.2969, r_shoulder_pitch: -0.05, r_shoulder_roll: -0.1684, r_elbow: 0.36, l_hip_yaw: -0.0252,
    l_hip_roll: -0.0606, l_hip_pitch: 0.1779, l_knee: 0.6873, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0458, r_hip_yaw: -0.0288, r_hip_roll: 0.0135, r_hip_pitch: 0.2964, r_knee: 0.7501, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0283}
- beat: 0.5
  pose: {head_pan: 0.0052, head_tilt: -0.1627, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.1275, l_elbow: 0.2999, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.1668, r_elbow: 0.3344, l_hip_yaw: -0.0301,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1731, l_knee: 0.6854, l_ankle_pitch: 0.4599, l_ankle_roll: 0.0474, r_hip_yaw: -0.0339, r_hip_roll: 0.0083, r_hip_pitch: 0.2929, r_knee: 0.7547, r_ankle_pitch: 0.4095,
    r_ankle_roll: -0.0267}
- beat: 0.625
  pose: {head_pan: 0.0079, head_tilt: -0.164, l_shoulder_pitch: -0.0359, l_shoulder_roll: 0.1345, l_elbow: 0.3069, r_shoulder_pitch: -0.0349, r_shoulder_roll: -0.1647, r_elbow: 0.3132, l_hip_yaw: -0.0334,
    l_hip_roll: -0.0689, l_hip_pitch: 0.1701, l_knee: 0.6841, l_ankle_pitch: 0.4597, l_ankle_roll: 0.0482, r_hip_yaw: -0.0374, r_hip_roll: 0.005, r_hip_pitch: 0.2907, r_knee: 0.7577, r_ankle_pitch: 0.4129,
    r_ankle_roll: -0.0258}
- beat: 0.75
  pose: {head_pan: 0.0094, head_tilt: -0.1625, l_shoulder_pitch: -0.0416, l_shoulder_roll: 0.1375, l_elbow: 0.3094, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1624, r_elbow: 0.3034, l_hip_yaw: -0.0348,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1696, l_knee: 0.6831, l_ankle_pitch: 0.4591, l_ankle_roll: 0.0487, r_hip_yaw: -0.0389, r_hip_roll: 0.0033, r_hip_pitch: 0.2907, r_knee: 0.759, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0253}
- beat: 0.875
  pose: {head_pan: 0.0101, head_tilt: -0.1611, l_shoulder_pitch: -0.043, l_shoulder_roll: 0.1381, l_elbow: 0.3099, r_shoulder_pitch: -0.0276, r_shoulder_roll: -0.1616, r_elbow: 0.3, l_hip_yaw: -0.0355,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1701, l_knee: 0.6823, l_ankle_pitch: 0.4584, l_ankle_roll: 0.049, r_hip_yaw: -0.0395, r_hip_roll: 0.0022, r_hip_pitch: 0.2917, r_knee: 0.7595, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.025}
- beat: 1
  pose: {head_pan: 0.0105, head_tilt: -0.1601, l_shoulder_pitch: -0.0432, l_shoulder_roll: 0.1382, l_elbow: 0.3104, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.1614, r_elbow: 0.2988, l_hip_yaw: -0.0358,
    l_hip_roll: -0.0723, l_hip_pitch: 0.1707, l_knee: 0.6818, l_ankle_pitch: 0.4578, l_ankle_roll: 0.0492, r_hip_yaw: -0.0398, r_hip_roll: 0.0016, r_hip_pitch: 0.2925, r_knee: 0.7597, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.0248}
- beat: 1.125
  pose: {head_pan: 0.0108, head_tilt: -0.1593, l_shoulder_pitch: -0.0426, l_shoulder_roll: 0.1386, l_elbow: 0.3124, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.1615, r_elbow: 0.2984, l_hip_yaw: -0.0362,
    l_hip_roll: -0.0726, l_hip_pitch: 0.1715, l_knee: 0.6815, l_ankle_pitch: 0.4572, l_ankle_roll: 0.0493, r_hip_yaw: -0.0401, r_hip_roll: 0.0012, r_hip_pitch: 0.2934, r_knee: 0.7597, r_ankle_pitch: 0.4137,
    r_ankle_roll: -0.0247}
- beat: 1.25
  pose: {head_pan: 0.0111, head_tilt: -0.158, l_shoulder_pitch: -0.041, l_shoulder_roll: 0.1395, l_elbow: 0.3176, r_shoulder_pitch: -0.0216, r_shoulder_roll: -0.1618, r_elbow: 0.2982, l_hip_yaw: -0.0366,
    l_hip_roll: -0.0729, l_hip_pitch: 0.173, l_knee: 0.6811, l_ankle_pitch: 0.4563, l_ankle_roll: 0.0493, r_hip_yaw: -0.0404, r_hip_roll: 0.0009, r_hip_pitch: 0.2948, r_knee: 0.7595, r_ankle_pitch: 0.4131,
    r_ankle_roll: -0.0246}
- beat: 1.375
  pose: {head_pan: 0.0114, head_tilt: -0.1562, l_shoulder_pitch: -0.0378, l_shoulder_roll: 0.1418, l_elbow: 0.3299, r_shoulder_pitch: -0.0194, r_shoulder_roll: -0.1623, r_elbow: 0.2989, l_hip_yaw: -0.0369,
    l_hip_roll: -0.0725, l_hip_pitch: 0.1751, l_knee: 0.681, l_ankle_pitch: 0.4554, l_ankle_roll: 0.0492, r_hip_yaw: -0.0406, r_hip_roll: 0.0013, r_hip_pitch: 0.2964, r_knee: 0.7587, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.0247}
- beat: 1.5
  pose: {head_pan: 0.0119, head_tilt: -0.1548, l_shoulder_pitch: -0.0348, l_shoulder_roll: 0.1427, l_elbow: 0.3443, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1647, r_elbow: 0.3048, l_hip_yaw: -0.0366,
    l_hip_roll: -0.0725, l_hip_pitch: 0.1756, l_knee: 0.681, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0492, r_hip_yaw: -0.0403, r_hip_roll: 0.0013, r_hip_pitch: 0.297, r_knee: 0.7585, r_ankle_pitch: 0.4114,
    r_ankle_roll: -0.0247}
- beat: 1.625
  pose: {head_pan: 0.0124, head_tilt: -0.1546, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.1403, l_elbow: 0.3579, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.1697, r_elbow: 0.3165, l_hip_yaw: -0.0357,
    l_hip_roll: -0.0737, l_hip_pitch: 0.1748, l_knee: 0.6803, l_ankle_pitch: 0.455, l_ankle_roll: 0.0497, r_hip_yaw: -0.0395, r_hip_roll: 0.0001, r_hip_pitch: 0.2972, r_knee: 0.7595, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.0242}
- beat: 1.75
  pose: {head_pan: 0.0127, head_tilt: -0.1548, l_shoulder_pitch: -0.0329, l_shoulder_roll: 0.1388, l_elbow: 0.3745, r_shoulder_pitch: -0.0371, r_shoulder_roll: -0.1731, r_elbow: 0.3232, l_hip_yaw: -0.0344,
    l_hip_roll: -0.0746, l_hip_pitch: 0.1738, l_knee: 0.6798, l_ankle_pitch: 0.455, l_ankle_roll: 0.0501, r_hip_yaw: -0.0381, r_hip_roll: -0.0008, r_hip_pitch: 0.2975, r_knee: 0.7604, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0238}
- beat: 1.875
  pose: {head_pan: 0.0128, head_tilt: -0.1549, l_shoulder_pitch: -0.0326, l_shoulder_roll: 0.1385, l_elbow: 0.3879, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1742, r_elbow: 0.3248, l_hip_yaw: -0.0333,
    l_hip_roll: -0.075, l_hip_pitch: 0.1733, l_knee: 0.6795, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0503, r_hip_yaw: -0.0371, r_hip_roll: -0.0011, r_hip_pitch: 0.2977, r_knee: 0.7609, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0237}
- beat: 2
  pose: {head_pan: 0.0128, head_tilt: -0.1549, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.1385, l_elbow: 0.3966, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1744, r_elbow: 0.3251, l_hip_yaw: -0.0326,
    l_hip_roll: -0.0751, l_hip_pitch: 0.1731, l_knee: 0.6794, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0503, r_hip_yaw: -0.0363, r_hip_roll: -0.0013, r_hip_pitch: 0.2979, r_knee: 0.7611, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0236}
- beat: 2.125
  pose: {head_pan: 0.0128, head_tilt: -0.1548, l_shoulder_pitch: -0.0314, l_shoulder_roll: 0.1386, l_elbow: 0.4062, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.1742, r_elbow: 0.3254, l_hip_yaw: -0.0318,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1729, l_knee: 0.6793, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0503, r_hip_yaw: -0.0356, r_hip_roll: -0.0014, r_hip_pitch: 0.2981, r_knee: 0.7613, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0236}
- beat: 2.25
  pose: {head_pan: 0.0128, head_tilt: -0.1544, l_shoulder_pitch: -0.0293, l_shoulder_roll: 0.1386, l_elbow: 0.4234, r_shoulder_pitch: -0.039, r_shoulder_roll: -0.1734, r_elbow: 0.3271, l_hip_yaw: -0.0305,
    l_hip_roll: -0.0754, l_hip_pitch: 0.1727, l_knee: 0.6791, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0504, r_hip_yaw: -0.0343, r_hip_roll: -0.0015, r_hip_pitch: 0.2986, r_knee: 0.7616, r_ankle_pitch: 0.4117,
    r_ankle_roll: -0.0236}
- beat: 2.375
  pose: {head_pan: 0.0127, head_tilt: -0.1534, l_shoulder_pitch: -0.0242, l_shoulder_roll: 0.1389, l_elbow: 0.4536, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.1713, r_elbow: 0.3367, l_hip_yaw: -0.0286,
    l_hip_roll: -0.0755, l_hip_pitch: 0.1727, l_knee: 0.679, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0503, r_hip_yaw: -0.0324, r_hip_roll: -0.0016, r_hip_pitch: 0.2995, r_knee: 0.7619, r_ankle_pitch: 0.411,
    r_ankle_roll: -0.0236}
- beat: 2.5
  pose: {head_pan: 0.0124, head_tilt: -0.1521, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1405, l_elbow: 0.4996, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1686, r_elbow: 0.3735, l_hip_yaw: -0.0263,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1726, l_knee: 0.6792, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0501, r_hip_yaw: -0.0302, r_hip_roll: -0.0013, r_hip_pitch: 0.3002, r_knee: 0.762, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0239}
- beat: 2.625
  pose: {head_pan: 0.0124, head_tilt: -0.1511, l_shoulder_pitch: -0.0069, l_shoulder_roll: 0.1407, l_elbow: 0.5591, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.1641, r_elbow: 0.4343, l_hip_yaw: -0.0225,
    l_hip_roll: -0.0748, l_hip_pitch: 0.1715, l_knee: 0.6796, l_ankle_pitch: 0.4546, l_ankle_roll: 0.0499, r_hip_yaw: -0.0264, r_hip_roll: -0.0009, r_hip_pitch: 0.3006, r_knee: 0.7625, r_ankle_pitch: 0.4087,
    r_ankle_roll: -0.0242}
- beat: 2.75
  pose: {head_pan: 0.0127, head_tilt: -0.1488, l_shoulder_pitch: 0.0047, l_shoulder_roll: 0.1361, l_elbow: 0.6102, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.1554, r_elbow: 0.4817, l_hip_yaw: -0.0189,
    l_hip_roll: -0.074, l_hip_pitch: 0.1715, l_knee: 0.6803, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0495, r_hip_yaw: -0.0229, r_hip_roll: -0.0, r_hip_pitch: 0.3014, r_knee: 0.7624, r_ankle_pitch: 0.4069,
    r_ankle_roll: -0.0246}
- beat: 2.875
  pose: {head_pan: 0.0128, head_tilt: -0.1462, l_shoulder_pitch: 0.0143, l_shoulder_roll: 0.1307, l_elbow: 0.6394, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1463, r_elbow: 0.5024, l_hip_yaw: -0.0171,
    l_hip_roll: -0.0729, l_hip_pitch: 0.1724, l_knee: 0.6809, l_ankle_pitch: 0.4542, l_ankle_roll: 0.0491, r_hip_yaw: -0.0211, r_hip_roll: 0.0011, r_hip_pitch: 0.3023, r_knee: 0.7616, r_ankle_pitch: 0.4052,
    r_ankle_roll: -0.025}
- beat: 3
  pose: {head_pan: 0.0127, head_tilt: -0.1445, l_shoulder_pitch: 0.0204, l_shoulder_roll: 0.1268, l_elbow: 0.6547, r_shoulder_pitch: -0.0113, r_shoulder_roll: -0.1396, r_elbow: 0.5103, l_hip_yaw: -0.0163,
    l_hip_roll: -0.0721, l_hip_pitch: 0.1732, l_knee: 0.6814, l_ankle_pitch: 0.454, l_ankle_roll: 0.0487, r_hip_yaw: -0.0203, r_hip_roll: 0.0019, r_hip_pitch: 0.3029, r_knee: 0.7609, r_ankle_pitch: 0.404,
    r_ankle_roll: -0.0254}
- beat: 3.125
  pose: {head_pan: 0.0125, head_tilt: -0.1426, l_shoulder_pitch: 0.026, l_shoulder_roll: 0.1223, l_elbow: 0.6666, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.132, r_elbow: 0.5125, l_hip_yaw: -0.0157,
    l_hip_roll: -0.0711, l_hip_pitch: 0.1744, l_knee: 0.6819, l_ankle_pitch: 0.4537, l_ankle_roll: 0.0483, r_hip_yaw: -0.0197, r_hip_roll: 0.003, r_hip_pitch: 0.3036, r_knee: 0.76, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0258}
- beat: 3.25
  pose: {head_pan: 0.0119, head_tilt: -0.1397, l_shoulder_pitch: 0.034, l_shoulder_roll: 0.1145, l_elbow: 0.6819, r_shoulder_pitch: 0.0098, r_shoulder_roll: -0.1191, r_elbow: 0.5114, l_hip_yaw: -0.0148,
    l_hip_roll: -0.0691, l_hip_pitch: 0.1764, l_knee: 0.683, l_ankle_pitch: 0.4534, l_ankle_roll: 0.0476, r_hip_yaw: -0.0187, r_hip_roll: 0.0049, r_hip_pitch: 0.3046, r_knee: 0.7583, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0265}
- beat: 3.375
  pose: {head_pan: 0.0104, head_tilt: -0.1365, l_shoulder_pitch: 0.0414, l_shoulder_roll: 0.1027, l_elbow: 0.6904, r_shoulder_pitch: 0.0277, r_shoulder_roll: -0.1028, r_elbow: 0.5043, l_hip_yaw: -0.0132,
    l_hip_roll: -0.0657, l_hip_pitch: 0.1793, l_knee: 0.6848, l_ankle_pitch: 0.4534, l_ankle_roll: 0.0464, r_hip_yaw: -0.0171, r_hip_roll: 0.0083, r_hip_pitch: 0.3058, r_knee: 0.7553, r_ankle_pitch: 0.3975,
    r_ankle_roll: -0.0278}
- beat: 3.5
  pose: {head_pan: 0.0077, head_tilt: -0.1371, l_shoulder_pitch: 0.0445, l_shoulder_roll: 0.0897, l_elbow: 0.6758, r_shoulder_pitch: 0.04, r_shoulder_roll: -0.0952, r_elbow: 0.5012, l_hip_yaw: -0.0127,
    l_hip_roll: -0.061, l_hip_pitch: 0.1814, l_knee: 0.6878, l_ankle_pitch: 0.4546, l_ankle_roll: 0.045, r_hip_yaw: -0.0165, r_hip_roll: 0.0131, r_hip_pitch: 0.3049, r_knee: 0.7515, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0292}
- beat: 3.625
  pose: {head_pan: 0.0042, head_tilt: -0.1421, l_shoulder_pitch: 0.0459, l_shoulder_roll: 0.0796, l_elbow: 0.6566, r_shoulder_pitch: 0.0437, r_shoulder_roll: -0.0951, r_elbow: 0.4961, l_hip_yaw: -0.0151,
    l_hip_roll: -0.0558, l_hip_pitch: 0.1823, l_knee: 0.6919, l_ankle_pitch: 0.4568, l_ankle_roll: 0.0436, r_hip_yaw: -0.019, r_hip_roll: 0.0184, r_hip_pitch: 0.301, r_knee: 0.7475, r_ankle_pitch: 0.3938,
    r_ankle_roll: -0.0307}
- beat: 3.75
  pose: {head_pan: 0.0021, head_tilt: -0.1491, l_shoulder_pitch: 0.044, l_shoulder_roll: 0.0779, l_elbow: 0.6422, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.0993, r_elbow: 0.4909, l_hip_yaw: -0.0157,
    l_hip_roll: -0.0514, l_hip_pitch: 0.1816, l_knee: 0.6952, l_ankle_pitch: 0.4593, l_ankle_roll: 0.0423, r_hip_yaw: -0.0197, r_hip_roll: 0.0227, r_hip_pitch: 0.2972, r_knee: 0.7447, r_ankle_pitch: 0.3934,
    r_ankle_roll: -0.0319}
- beat: 3.875
  pose: {head_pan: 0.0013, head_tilt: -0.1552, l_shoulder_pitch: 0.0411, l_shoulder_roll: 0.0807, l_elbow: 0.6298, r_shoulder_pitch: 0.0396, r_shoulder_roll: -0.1035, r_elbow: 0.4878, l_hip_yaw: -0.0143,
    l_hip_roll: -0.0485, l_hip_pitch: 0.1807, l_knee: 0.6972, l_ankle_pitch: 0.4613, l_ankle_roll: 0.0414, r_hip_yaw: -0.0184, r_hip_roll: 0.0257, r_hip_pitch: 0.295, r_knee: 0.7431, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0329}
- beat: 4
  pose: {head_pan: 0.001, head_tilt: -0.1594, l_shoulder_pitch: 0.0389, l_shoulder_roll: 0.0837, l_elbow: 0.621, r_shoulder_pitch: 0.038, r_shoulder_roll: -0.1062, r_elbow: 0.4857, l_hip_yaw: -0.0131, l_hip_roll: -0.0467,
    l_hip_pitch: 0.1801, l_knee: 0.6983, l_ankle_pitch: 0.4625, l_ankle_roll: 0.0408, r_hip_yaw: -0.0172, r_hip_roll: 0.0274, r_hip_pitch: 0.2939, r_knee: 0.7422, r_ankle_pitch: 0.3927, r_ankle_roll: -0.0334}
- beat: 4.125
  pose: {head_pan: 0.0011, head_tilt: -0.1644, l_shoulder_pitch: 0.0363, l_shoulder_roll: 0.0881, l_elbow: 0.611, r_shoulder_pitch: 0.0361, r_shoulder_roll: -0.1088, r_elbow: 0.4824, l_hip_yaw: -0.0116,
    l_hip_roll: -0.0451, l_hip_pitch: 0.1794, l_knee: 0.6992, l_ankle_pitch: 0.4637, l_ankle_roll: 0.0403, r_hip_yaw: -0.0158, r_hip_roll: 0.0291, r_hip_pitch: 0.293, r_knee: 0.7414, r_ankle_pitch: 0.3924,
    r_ankle_roll: -0.034}
- beat: 4.25
  pose: {head_pan: 0.0016, head_tilt: -0.1739, l_shoulder_pitch: 0.0316, l_shoulder_roll: 0.0967, l_elbow: 0.5941, r_shoulder_pitch: 0.0322, r_shoulder_roll: -0.113, r_elbow: 0.475, l_hip_yaw: -0.0093,
    l_hip_roll: -0.0426, l_hip_pitch: 0.1782, l_knee: 0.7006, l_ankle_pitch: 0.4656, l_ankle_roll: 0.0394, r_hip_yaw: -0.0135, r_hip_roll: 0.0316, r_hip_pitch: 0.2914, r_knee: 0.7403, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.035}
- beat: 4.375
  pose: {head_pan: 0.0034, head_tilt: -0.1916, l_shoulder_pitch: 0.024, l_shoulder_roll: 0.1118, l_elbow: 0.5691, r_shoulder_pitch: 0.0225, r_shoulder_roll: -0.1196, r_elbow: 0.4602, l_hip_yaw: -0.0075,
    l_hip_roll: -0.0395, l_hip_pitch: 0.1764, l_knee: 0.7024, l_ankle_pitch: 0.4682, l_ankle_roll: 0.0382, r_hip_yaw: -0.0118, r_hip_roll: 0.0347, r_hip_pitch: 0.2888, r_knee: 0.7391, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0362}
- beat: 4.5
  pose: {head_pan: 0.0055, head_tilt: -0.2151, l_shoulder_pitch: 0.0167, l_shoulder_roll: 0.1261, l_elbow: 0.5355, r_shoulder_pitch: -0.0021, r_shoulder_roll: -0.1298, r_elbow: 0.449, l_hip_yaw: -0.0084,
    l_hip_roll: -0.0362, l_hip_pitch: 0.1756, l_knee: 0.7044, l_ankle_pitch: 0.4705, l_ankle_roll: 0.0371, r_hip_yaw: -0.0127, r_hip_roll: 0.038, r_hip_pitch: 0.2858, r_knee: 0.7372, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0373}
- beat: 4.625
  pose: {head_pan: 0.0072, head_tilt: -0.2357, l_shoulder_pitch: 0.0104, l_shoulder_roll: 0.1344, l_elbow: 0.4948, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1395, r_elbow: 0.4393, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0335, l_hip_pitch: 0.1759, l_knee: 0.7058, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0362, r_hip_yaw: -0.0135, r_hip_roll: 0.0407, r_hip_pitch: 0.2841, r_knee: 0.7351, r_ankle_pitch: 0.3934,
    r_ankle_roll: -0.0381}
- beat: 4.75
  pose: {head_pan: 0.0093, head_tilt: -0.2503, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.1397, l_elbow: 0.462, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1455, r_elbow: 0.4204, l_hip_yaw: -0.0096,
    l_hip_roll: -0.0321, l_hip_pitch: 0.1753, l_knee: 0.7065, l_ankle_pitch: 0.4737, l_ankle_roll: 0.0358, r_hip_yaw: -0.0139, r_hip_roll: 0.0421, r_hip_pitch: 0.2828, r_knee: 0.7343, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0386}
- beat: 4.875
  pose: {head_pan: 0.0105, head_tilt: -0.2582, l_shoulder_pitch: -0.0057, l_shoulder_roll: 0.1428, l_elbow: 0.4412, r_shoulder_pitch: -0.0528, r_shoulder_roll: -0.1494, r_elbow: 0.4037, l_hip_yaw: -0.0098,
    l_hip_roll: -0.0313, l_hip_pitch: 0.1751, l_knee: 0.7068, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0356, r_hip_yaw: -0.0141, r_hip_roll: 0.0429, r_hip_pitch: 0.282, r_knee: 0.7337, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0388}
- beat: 5
  pose: {head_pan: 0.0111, head_tilt: -0.2624, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.1446, l_elbow: 0.4287, r_shoulder_pitch: -0.0564, r_shoulder_roll: -0.1519, r_elbow: 0.393, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0307, l_hip_pitch: 0.1752, l_knee: 0.7071, l_ankle_pitch: 0.475, l_ankle_roll: 0.0354, r_hip_yaw: -0.0141, r_hip_roll: 0.0436, r_hip_pitch: 0.2818, r_knee: 0.7332, r_ankle_pitch: 0.3945,
    r_ankle_roll: -0.039}
- beat: 5.125
  pose: {head_pan: 0.0114, head_tilt: -0.2658, l_shoulder_pitch: -0.0187, l_shoulder_roll: 0.1469, l_elbow: 0.4174, r_shoulder_pitch: -0.0602, r_shoulder_roll: -0.1546, r_elbow: 0.3827, l_hip_yaw: -0.0095,
    l_hip_roll: -0.0295, l_hip_pitch: 0.176, l_knee: 0.7075, l_ankle_pitch: 0.4754, l_ankle_roll: 0.035, r_hip_yaw: -0.0136, r_hip_roll: 0.0447, r_hip_pitch: 0.282, r_knee: 0.7322, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.0394}
- beat: 5.25
  pose: {head_pan: 0.0119, head_tilt: -0.2708, l_shoulder_pitch: -0.0344, l_shoulder_roll: 0.1516, l_elbow: 0.4012, r_shoulder_pitch: -0.0671, r_shoulder_roll: -0.1589, r_elbow: 0.3674, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0267, l_hip_pitch: 0.178, l_knee: 0.7085, l_ankle_pitch: 0.4764, l_ankle_roll: 0.0341, r_hip_yaw: -0.0119, r_hip_roll: 0.0475, r_hip_pitch: 0.283, r_knee: 0.7298, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0403}
- beat: 5.375
  pose: {head_pan: 0.0126, head_tilt: -0.2777, l_shoulder_pitch: -0.0686, l_shoulder_roll: 0.163, l_elbow: 0.3875, r_shoulder_pitch: -0.0794, r_shoulder_roll: -0.1637, r_elbow: 0.3513, l_hip_yaw: -0.003,
    l_hip_roll: -0.0199, l_hip_pitch: 0.1827, l_knee: 0.7109, l_ankle_pitch: 0.4784, l_ankle_roll: 0.0317, r_hip_yaw: -0.0067, r_hip_roll: 0.0543, r_hip_pitch: 0.2856, r_knee: 0.7241, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0426}
- beat: 5.5
  pose: {head_pan: 0.0152, head_tilt: -0.288, l_shoulder_pitch: -0.1177, l_shoulder_roll: 0.1793, l_elbow: 0.38, r_shoulder_pitch: -0.0941, r_shoulder_roll: -0.1639, r_elbow: 0.341, l_hip_yaw: 0.006, l_hip_roll: -0.0088,
    l_hip_pitch: 0.1891, l_knee: 0.7154, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0276, r_hip_yaw: 0.0027, r_hip_roll: 0.0654, r_hip_pitch: 0.2891, r_knee: 0.7155, r_ankle_pitch: 0.3822, r_ankle_roll: -0.0465}
- beat: 5.625
  pose: {head_pan: 0.0195, head_tilt: -0.2986, l_shoulder_pitch: -0.1534, l_shoulder_roll: 0.1867, l_elbow: 0.3538, r_shoulder_pitch: -0.1014, r_shoulder_roll: -0.1647, r_elbow: 0.325, l_hip_yaw: 0.0142,
    l_hip_roll: 0.0022, l_hip_pitch: 0.1989, l_knee: 0.72, l_ankle_pitch: 0.4843, l_ankle_roll: 0.0238, r_hip_yaw: 0.0115, r_hip_roll: 0.0762, r_hip_pitch: 0.295, r_knee: 0.7058, r_ankle_pitch: 0.374, r_ankle_roll: -0.0502}
- beat: 5.75
  pose: {head_pan: 0.0223, head_tilt: -0.3059, l_shoulder_pitch: -0.1719, l_shoulder_roll: 0.1888, l_elbow: 0.3167, r_shoulder_pitch: -0.1119, r_shoulder_roll: -0.1694, r_elbow: 0.3239, l_hip_yaw: 0.0171,
    l_hip_roll: 0.0107, l_hip_pitch: 0.2103, l_knee: 0.7239, l_ankle_pitch: 0.4846, l_ankle_roll: 0.021, r_hip_yaw: 0.015, r_hip_roll: 0.0845, r_hip_pitch: 0.3011, r_knee: 0.6968, r_ankle_pitch: 0.3666,
    r_ankle_roll: -0.0528}
- beat: 5.875
  pose: {head_pan: 0.0231, head_tilt: -0.31, l_shoulder_pitch: -0.1812, l_shoulder_roll: 0.1906, l_elbow: 0.2929, r_shoulder_pitch: -0.1261, r_shoulder_roll: -0.1734, r_elbow: 0.3359, l_hip_yaw: 0.0171,
    l_hip_roll: 0.0164, l_hip_pitch: 0.2183, l_knee: 0.7268, l_ankle_pitch: 0.4846, l_ankle_roll: 0.0192, r_hip_yaw: 0.0153, r_hip_roll: 0.0901, r_hip_pitch: 0.3047, r_knee: 0.6906, r_ankle_pitch: 0.362,
    r_ankle_roll: -0.0545}
- beat: 6
  pose: {head_pan: 0.0233, head_tilt: -0.3122, l_shoulder_pitch: -0.1862, l_shoulder_roll: 0.192, l_elbow: 0.2806, r_shoulder_pitch: -0.137, r_shoulder_roll: -0.176, r_elbow: 0.347, l_hip_yaw: 0.0167, l_hip_roll: 0.0198,
    l_hip_pitch: 0.2232, l_knee: 0.7287, l_ankle_pitch: 0.4847, l_ankle_roll: 0.0181, r_hip_yaw: 0.0152, r_hip_roll: 0.0935, r_hip_pitch: 0.3067, r_knee: 0.6869, r_ankle_pitch: 0.3593, r_ankle_roll: -0.0556}
- beat: 6.125
  pose: {head_pan: 0.0233, head_tilt: -0.3141, l_shoulder_pitch: -0.19, l_shoulder_roll: 0.1939, l_elbow: 0.2721, r_shoulder_pitch: -0.1482, r_shoulder_roll: -0.1784, r_elbow: 0.3593, l_hip_yaw: 0.0168,
    l_hip_roll: 0.0234, l_hip_pitch: 0.2281, l_knee: 0.7307, l_ankle_pitch: 0.4848, l_ankle_roll: 0.0169, r_hip_yaw: 0.0154, r_hip_roll: 0.0969, r_hip_pitch: 0.3087, r_knee: 0.6831, r_ankle_pitch: 0.3565,
    r_ankle_roll: -0.0566}
- beat: 6.25
  pose: {head_pan: 0.0233, head_tilt: -0.3167, l_shoulder_pitch: -0.1946, l_shoulder_roll: 0.1979, l_elbow: 0.2616, r_shoulder_pitch: -0.1647, r_shoulder_roll: -0.1822, r_elbow: 0.378, l_hip_yaw: 0.0179,
    l_hip_roll: 0.0294, l_hip_pitch: 0.2361, l_knee: 0.734, l_ankle_pitch: 0.485, l_ankle_roll: 0.0149, r_hip_yaw: 0.0169, r_hip_roll: 0.1028, r_hip_pitch: 0.3125, r_knee: 0.6769, r_ankle_pitch: 0.3515,
    r_ankle_roll: -0.0585}
- beat: 6.375
  pose: {head_pan: 0.0239, head_tilt: -0.3201, l_shoulder_pitch: -0.1961, l_shoulder_roll: 0.2066, l_elbow: 0.2524, r_shoulder_pitch: -0.1789, r_shoulder_roll: -0.1874, r_elbow: 0.3965, l_hip_yaw: 0.0236,
    l_hip_roll: 0.0388, l_hip_pitch: 0.248, l_knee: 0.7393, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0116, r_hip_yaw: 0.0232, r_hip_roll: 0.1119, r_hip_pitch: 0.3192, r_knee: 0.6676, r_ankle_pitch: 0.3428,
    r_ankle_roll: -0.0615}
- beat: 6.5
  pose: {head_pan: 0.0247, head_tilt: -0.3264, l_shoulder_pitch: -0.1883, l_shoulder_roll: 0.2211, l_elbow: 0.2488, r_shoulder_pitch: -0.1816, r_shoulder_roll: -0.1918, r_elbow: 0.4123, l_hip_yaw: 0.0347,
    l_hip_roll: 0.0503, l_hip_pitch: 0.2604, l_knee: 0.7459, l_ankle_pitch: 0.4873, l_ankle_roll: 0.0074, r_hip_yaw: 0.0348, r_hip_roll: 0.1229, r_hip_pitch: 0.3271, r_knee: 0.6573, r_ankle_pitch: 0.3319,
    r_ankle_roll: -0.0652}
- beat: 6.625
  pose: {head_pan: 0.024, head_tilt: -0.332, l_shoulder_pitch: -0.1703, l_shoulder_roll: 0.2333, l_elbow: 0.2527, r_shoulder_pitch: -0.1778, r_shoulder_roll: -0.1936, r_elbow: 0.4285, l_hip_yaw: 0.0441,
    l_hip_roll: 0.059, l_hip_pitch: 0.2722, l_knee: 0.7513, l_ankle_pitch: 0.4875, l_ankle_roll: 0.0042, r_hip_yaw: 0.0447, r_hip_roll: 0.1312, r_hip_pitch: 0.3352, r_knee: 0.6487, r_ankle_pitch: 0.3219,
    r_ankle_roll: -0.0681}
- beat: 6.75
  pose: {head_pan: 0.0233, head_tilt: -0.3342, l_shoulder_pitch: -0.1517, l_shoulder_roll: 0.2384, l_elbow: 0.2667, r_shoulder_pitch: -0.1703, r_shoulder_roll: -0.1933, r_elbow: 0.4349, l_hip_yaw: 0.0507,
    l_hip_roll: 0.0633, l_hip_pitch: 0.2807, l_knee: 0.754, l_ankle_pitch: 0.4867, l_ankle_roll: 0.0025, r_hip_yaw: 0.0516, r_hip_roll: 0.1352, r_hip_pitch: 0.3419, r_knee: 0.6434, r_ankle_pitch: 0.3149,
    r_ankle_roll: -0.0694}
- beat: 6.875
  pose: {head_pan: 0.0231, head_tilt: -0.3353, l_shoulder_pitch: -0.1404, l_shoulder_roll: 0.2397, l_elbow: 0.2851, r_shoulder_pitch: -0.1671, r_shoulder_roll: -0.1923, r_elbow: 0.4384, l_hip_yaw: 0.0545,
    l_hip_roll: 0.0654, l_hip_pitch: 0.2846, l_knee: 0.7555, l_ankle_pitch: 0.4864, l_ankle_roll: 0.0017, r_hip_yaw: 0.0557, r_hip_roll: 0.1372, r_hip_pitch: 0.3452, r_knee: 0.6409, r_ankle_pitch: 0.3113,
    r_ankle_roll: -0.0701}
- beat: 7
  pose: {head_pan: 0.023, head_tilt: -0.3361, l_shoulder_pitch: -0.134, l_shoulder_roll: 0.2399, l_elbow: 0.2989, r_shoulder_pitch: -0.1663, r_shoulder_roll: -0.1915, r_elbow: 0.4408, l_hip_yaw: 0.0566,
    l_hip_roll: 0.0666, l_hip_pitch: 0.2863, l_knee: 0.7564, l_ankle_pitch: 0.4864, l_ankle_roll: 0.0013, r_hip_yaw: 0.0578, r_hip_roll: 0.1384, r_hip_pitch: 0.3466, r_knee: 0.6397, r_ankle_pitch: 0.3095,
    r_ankle_roll: -0.0704}
- beat: 7.125
  pose: {head_pan: 0.0229, head_tilt: -0.3368, l_shoulder_pitch: -0.1268, l_shoulder_roll: 0.2397, l_elbow: 0.3119, r_shoulder_pitch: -0.1662, r_shoulder_roll: -0.1902, r_elbow: 0.4427, l_hip_yaw: 0.0584,
    l_hip_roll: 0.0678, l_hip_pitch: 0.2875, l_knee: 0.7573, l_ankle_pitch: 0.4866, l_ankle_roll: 0.0009, r_hip_yaw: 0.0596, r_hip_roll: 0.1395, r_hip_pitch: 0.3474, r_knee: 0.6387, r_ankle_pitch: 0.3081,
    r_ankle_roll: -0.0708}
- beat: 7.25
  pose: {head_pan: 0.0227, head_tilt: -0.3377, l_shoulder_pitch: -0.1121, l_shoulder_roll: 0.239, l_elbow: 0.3283, r_shoulder_pitch: -0.1657, r_shoulder_roll: -0.1874, r_elbow: 0.4436, l_hip_yaw: 0.0609,
    l_hip_roll: 0.0699, l_hip_pitch: 0.2891, l_knee: 0.759, l_ankle_pitch: 0.487, l_ankle_roll: 0.0001, r_hip_yaw: 0.0622, r_hip_roll: 0.1414, r_hip_pitch: 0.3484, r_knee: 0.6372, r_ankle_pitch: 0.3061,
    r_ankle_roll: -0.0714}
- beat: 7.375
  pose: {head_pan: 0.0221, head_tilt: -0.3382, l_shoulder_pitch: -0.0798, l_shoulder_roll: 0.2381, l_elbow: 0.3316, r_shoulder_pitch: -0.1605, r_shoulder_roll: -0.1811, r_elbow: 0.4359, l_hip_yaw: 0.0646,
    l_hip_roll: 0.0729, l_hip_pitch: 0.2911, l_knee: 0.7616, l_ankle_pitch: 0.4877, l_ankle_roll: -0.001, r_hip_yaw: 0.0658, r_hip_roll: 0.1443, r_hip_pitch: 0.3493, r_knee: 0.6351, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0724}
- beat: 7.5
  pose: {head_pan: 0.0218, head_tilt: -0.3367, l_shoulder_pitch: -0.0344, l_shoulder_roll: 0.2389, l_elbow: 0.3246, r_shoulder_pitch: -0.1456, r_shoulder_roll: -0.1718, r_elbow: 0.4159, l_hip_yaw: 0.0704,
    l_hip_roll: 0.0757, l_hip_pitch: 0.2931, l_knee: 0.764, l_ankle_pitch: 0.4882, l_ankle_roll: -0.0022, r_hip_yaw: 0.0716, r_hip_roll: 0.1469, r_hip_pitch: 0.3513, r_knee: 0.6331, r_ankle_pitch: 0.2994,
    r_ankle_roll: -0.0733}
- beat: 7.625
  pose: {head_pan: 0.0212, head_tilt: -0.3331, l_shoulder_pitch: -0.0074, l_shoulder_roll: 0.2421, l_elbow: 0.3405, r_shoulder_pitch: -0.1327, r_shoulder_roll: -0.167, r_elbow: 0.4102, l_hip_yaw: 0.0762,
    l_hip_roll: 0.0766, l_hip_pitch: 0.2949, l_knee: 0.7647, l_ankle_pitch: 0.4879, l_ankle_roll: -0.0027, r_hip_yaw: 0.0775, r_hip_roll: 0.1476, r_hip_pitch: 0.3541, r_knee: 0.6321, r_ankle_pitch: 0.2962,
    r_ankle_roll: -0.0736}
- beat: 7.75
  pose: {head_pan: 0.0202, head_tilt: -0.3293, l_shoulder_pitch: -0.0023, l_shoulder_roll: 0.2462, l_elbow: 0.3537, r_shoulder_pitch: -0.1267, r_shoulder_roll: -0.1675, r_elbow: 0.4193, l_hip_yaw: 0.0822,
    l_hip_roll: 0.0761, l_hip_pitch: 0.2954, l_knee: 0.7641, l_ankle_pitch: 0.4877, l_ankle_roll: -0.0027, r_hip_yaw: 0.0836, r_hip_roll: 0.1469, r_hip_pitch: 0.357, r_knee: 0.6319, r_ankle_pitch: 0.2941,
    r_ankle_roll: -0.0735}
- beat: 7.875
  pose: {head_pan: 0.0194, head_tilt: -0.3264, l_shoulder_pitch: -0.0047, l_shoulder_roll: 0.2494, l_elbow: 0.3601, r_shoulder_pitch: -0.1237, r_shoulder_roll: -0.1682, r_elbow: 0.4258, l_hip_yaw: 0.087,
    l_hip_roll: 0.0754, l_hip_pitch: 0.2952, l_knee: 0.7632, l_ankle_pitch: 0.4876, l_ankle_roll: -0.0026, r_hip_yaw: 0.0884, r_hip_roll: 0.1461, r_hip_pitch: 0.359, r_knee: 0.6321, r_ankle_pitch: 0.2929,
    r_ankle_roll: -0.0732}
- beat: 8
  pose: {head_pan: 0.019, head_tilt: -0.3246, l_shoulder_pitch: -0.0074, l_shoulder_roll: 0.2514, l_elbow: 0.3634, r_shoulder_pitch: -0.1221, r_shoulder_roll: -0.1686, r_elbow: 0.4289, l_hip_yaw: 0.09,
    l_hip_roll: 0.0748, l_hip_pitch: 0.2949, l_knee: 0.7626, l_ankle_pitch: 0.4876, l_ankle_roll: -0.0025, r_hip_yaw: 0.0914, r_hip_roll: 0.1454, r_hip_pitch: 0.3602, r_knee: 0.6324, r_ankle_pitch: 0.2923,
    r_ankle_roll: -0.0731}
- beat: 8.125
  pose: {head_pan: 0.0185, head_tilt: -0.3231, l_shoulder_pitch: -0.0106, l_shoulder_roll: 0.2533, l_elbow: 0.3655, r_shoulder_pitch: -0.1208, r_shoulder_roll: -0.1688, r_elbow: 0.4306, l_hip_yaw: 0.0924,
    l_hip_roll: 0.074, l_hip_pitch: 0.2943, l_knee: 0.7617, l_ankle_pitch: 0.4875, l_ankle_roll: -0.0023, r_hip_yaw: 0.0938, r_hip_roll: 0.1445, r_hip_pitch: 0.3611, r_knee: 0.6329, r_ankle_pitch: 0.2921,
    r_ankle_roll: -0.0728}
- beat: 8.25
  pose: {head_pan: 0.0175, head_tilt: -0.3212, l_shoulder_pitch: -0.0158, l_shoulder_roll: 0.2564, l_elbow: 0.3672, r_shoulder_pitch: -0.1201, r_shoulder_roll: -0.1695, r_elbow: 0.433, l_hip_yaw: 0.0955,
    l_hip_roll: 0.0721, l_hip_pitch: 0.2927, l_knee: 0.7599, l_ankle_pitch: 0.4873, l_ankle_roll: -0.0018, r_hip_yaw: 0.0969, r_hip_roll: 0.1426, r_hip_pitch: 0.3622, r_knee: 0.6343, r_ankle_pitch: 0.2923,
    r_ankle_roll: -0.0723}
- beat: 8.375
  pose: {head_pan: 0.0156, head_tilt: -0.3212, l_shoulder_pitch: -0.0231, l_shoulder_roll: 0.2597, l_elbow: 0.3638, r_shoulder_pitch: -0.1257, r_shoulder_roll: -0.1722, r_elbow: 0.4383, l_hip_yaw: 0.0967,
    l_hip_roll: 0.0676, l_hip_pitch: 0.2885, l_knee: 0.7561, l_ankle_pitch: 0.4865, l_ankle_roll: -0.0004, r_hip_yaw: 0.098, r_hip_roll: 0.1383, r_hip_pitch: 0.3621, r_knee: 0.6378, r_ankle_pitch: 0.2948,
    r_ankle_roll: -0.071}
- beat: 8.5
  pose: {head_pan: 0.0125, head_tilt: -0.3267, l_shoulder_pitch: -0.031, l_shoulder_roll: 0.2593, l_elbow: 0.3527, r_shoulder_pitch: -0.1471, r_shoulder_roll: -0.1766, r_elbow: 0.4488, l_hip_yaw: 0.092,
    l_hip_roll: 0.0596, l_hip_pitch: 0.2822, l_knee: 0.7498, l_ankle_pitch: 0.4844, l_ankle_roll: 0.0024, r_hip_yaw: 0.0932, r_hip_roll: 0.1306, r_hip_pitch: 0.3604, r_knee: 0.6441, r_ankle_pitch: 0.3006,
    r_ankle_roll: -0.0686}
- beat: 8.625
  pose: {head_pan: 0.008, head_tilt: -0.3344, l_shoulder_pitch: -0.0439, l_shoulder_roll: 0.2518, l_elbow: 0.3299, r_shoulder_pitch: -0.1693, r_shoulder_roll: -0.1761, r_elbow: 0.4529, l_hip_yaw: 0.0834,
    l_hip_roll: 0.0491, l_hip_pitch: 0.279, l_knee: 0.7416, l_ankle_pitch: 0.4798, l_ankle_roll: 0.0061, r_hip_yaw: 0.0847, r_hip_roll: 0.1207, r_hip_pitch: 0.3614, r_knee: 0.6505, r_ankle_pitch: 0.3064,
    r_ankle_roll: -0.0654}
- beat: 8.75
  pose: {head_pan: 0.0031, head_tilt: -0.3402, l_shoulder_pitch: -0.0649, l_shoulder_roll: 0.2394, l_elbow: 0.3038, r_shoulder_pitch: -0.1818, r_shoulder_roll: -0.1736, r_elbow: 0.4485, l_hip_yaw: 0.0755,
    l_hip_roll: 0.0395, l_hip_pitch: 0.2786, l_knee: 0.734, l_ankle_pitch: 0.4748, l_ankle_roll: 0.0096, r_hip_yaw: 0.0769, r_hip_roll: 0.1115, r_hip_pitch: 0.3643, r_knee: 0.6556, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0624}
- beat: 8.875
  pose: {head_pan: -0.0, head_tilt: -0.3436, l_shoulder_pitch: -0.0816, l_shoulder_roll: 0.2297, l_elbow: 0.2885, r_shoulder_pitch: -0.1862, r_shoulder_roll: -0.1719, r_elbow: 0.439, l_hip_yaw: 0.0704,
    l_hip_roll: 0.0328, l_hip_pitch: 0.2785, l_knee: 0.7288, l_ankle_pitch: 0.4713, l_ankle_roll: 0.012, r_hip_yaw: 0.0719, r_hip_roll: 0.1051, r_hip_pitch: 0.3667, r_knee: 0.659, r_ankle_pitch: 0.3134,
    r_ankle_roll: -0.0603}
- beat: 9
  pose: {head_pan: -0.0018, head_tilt: -0.3455, l_shoulder_pitch: -0.0918, l_shoulder_roll: 0.224, l_elbow: 0.2807, r_shoulder_pitch: -0.1873, r_shoulder_roll: -0.1708, r_elbow: 0.4305, l_hip_yaw: 0.0673,
    l_hip_roll: 0.0287, l_hip_pitch: 0.2785, l_knee: 0.7256, l_ankle_pitch: 0.4692, l_ankle_roll: 0.0135, r_hip_yaw: 0.0689, r_hip_roll: 0.1011, r_hip_pitch: 0.3682, r_knee: 0.6611, r_ankle_pitch: 0.3151,
    r_ankle_roll: -0.0589}
- beat: 9.125
  pose: {head_pan: -0.0031, head_tilt: -0.347, l_shoulder_pitch: -0.102, l_shoulder_roll: 0.219, l_elbow: 0.2754, r_shoulder_pitch: -0.1868, r_shoulder_roll: -0.1693, r_elbow: 0.4194, l_hip_yaw: 0.0645,
    l_hip_roll: 0.0242, l_hip_pitch: 0.2784, l_knee: 0.7221, l_ankle_pitch: 0.4669, l_ankle_roll: 0.0151, r_hip_yaw: 0.0661, r_hip_roll: 0.0967, r_hip_pitch: 0.37, r_knee: 0.6636, r_ankle_pitch: 0.3168,
    r_ankle_roll: -0.0575}
- beat: 9.25
  pose: {head_pan: -0.0048, head_tilt: -0.3492, l_shoulder_pitch: -0.1192, l_shoulder_roll: 0.212, l_elbow: 0.2694, r_shoulder_pitch: -0.1852, r_shoulder_roll: -0.1663, r_elbow: 0.4007, l_hip_yaw: 0.0602,
    l_hip_roll: 0.0164, l_hip_pitch: 0.2779, l_knee: 0.7159, l_ankle_pitch: 0.4629, l_ankle_roll: 0.0178, r_hip_yaw: 0.062, r_hip_roll: 0.0892, r_hip_pitch: 0.3732, r_knee: 0.668, r_ankle_pitch: 0.3197,
    r_ankle_roll: -0.055}
- beat: 9.375
  pose: {head_pan: -0.006, head_tilt: -0.3513, l_shoulder_pitch: -0.1475, l_shoulder_roll: 0.2051, l_elbow: 0.268, r_shoulder_pitch: -0.186, r_shoulder_roll: -0.1616, r_elbow: 0.3834, l_hip_yaw: 0.0558,
    l_hip_roll: 0.0043, l_hip_pitch: 0.2763, l_knee: 0.7063, l_ankle_pitch: 0.4572, l_ankle_roll: 0.0218, r_hip_yaw: 0.0578, r_hip_roll: 0.0773, r_hip_pitch: 0.3784, r_knee: 0.6753, r_ankle_pitch: 0.3242,
    r_ankle_roll: -0.0512}
- beat: 9.5
  pose: {head_pan: -0.006, head_tilt: -0.3543, l_shoulder_pitch: -0.1803, l_shoulder_roll: 0.1957, l_elbow: 0.2758, r_shoulder_pitch: -0.196, r_shoulder_roll: -0.1594, r_elbow: 0.403, l_hip_yaw: 0.0546,
    l_hip_roll: -0.0086, l_hip_pitch: 0.2722, l_knee: 0.6963, l_ankle_pitch: 0.4525, l_ankle_roll: 0.0261, r_hip_yaw: 0.0566, r_hip_roll: 0.0646, r_hip_pitch: 0.3832, r_knee: 0.6841, r_ankle_pitch: 0.3293,
    r_ankle_roll: -0.0471}
- beat: 9.625
  pose: {head_pan: -0.0069, head_tilt: -0.3604, l_shoulder_pitch: -0.1951, l_shoulder_roll: 0.1809, l_elbow: 0.2905, r_shoulder_pitch: -0.1899, r_shoulder_roll: -0.1587, r_elbow: 0.4341, l_hip_yaw: 0.0493,
    l_hip_roll: -0.0229, l_hip_pitch: 0.2673, l_knee: 0.6866, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0311, r_hip_yaw: 0.0513, r_hip_roll: 0.0505, r_hip_pitch: 0.3865, r_knee: 0.6947, r_ankle_pitch: 0.3357,
    r_ankle_roll: -0.0423}
- beat: 9.75
  pose: {head_pan: -0.0081, head_tilt: -0.367, l_shoulder_pitch: -0.1924, l_shoulder_roll: 0.1717, l_elbow: 0.3134, r_shoulder_pitch: -0.1734, r_shoulder_roll: -0.1654, r_elbow: 0.4507, l_hip_yaw: 0.0418,
    l_hip_roll: -0.0389, l_hip_pitch: 0.2635, l_knee: 0.6763, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0367, r_hip_yaw: 0.0437, r_hip_roll: 0.0346, r_hip_pitch: 0.391, r_knee: 0.7064, r_ankle_pitch: 0.3421,
    r_ankle_roll: -0.0368}
- beat: 9.875
  pose: {head_pan: -0.0087, head_tilt: -0.371, l_shoulder_pitch: -0.1862, l_shoulder_roll: 0.1667, l_elbow: 0.3344, r_shoulder_pitch: -0.163, r_shoulder_roll: -0.1743, r_elbow: 0.4595, l_hip_yaw: 0.0385,
    l_hip_roll: -0.0505, l_hip_pitch: 0.262, l_knee: 0.6687, l_ankle_pitch: 0.434, l_ankle_roll: 0.0408, r_hip_yaw: 0.0405, r_hip_roll: 0.0231, r_hip_pitch: 0.3961, r_knee: 0.7144, r_ankle_pitch: 0.3455,
    r_ankle_roll: -0.0328}
- beat: 10
  pose: {head_pan: -0.0091, head_tilt: -0.3731, l_shoulder_pitch: -0.1814, l_shoulder_roll: 0.1637, l_elbow: 0.3491, r_shoulder_pitch: -0.1572, r_shoulder_roll: -0.1806, r_elbow: 0.4645, l_hip_yaw: 0.0374,
    l_hip_roll: -0.0574, l_hip_pitch: 0.2617, l_knee: 0.6641, l_ankle_pitch: 0.4305, l_ankle_roll: 0.0432, r_hip_yaw: 0.0395, r_hip_roll: 0.0161, r_hip_pitch: 0.4001, r_knee: 0.719, r_ankle_pitch: 0.347,
    r_ankle_roll: -0.0303}
- beat: 10.125
  pose: {head_pan: -0.0095, head_tilt: -0.3744, l_shoulder_pitch: -0.1752, l_shoulder_roll: 0.1609, l_elbow: 0.366, r_shoulder_pitch: -0.1516, r_shoulder_roll: -0.1862, r_elbow: 0.469, l_hip_yaw: 0.0375,
    l_hip_roll: -0.064, l_hip_pitch: 0.2626, l_knee: 0.6596, l_ankle_pitch: 0.4268, l_ankle_roll: 0.0455, r_hip_yaw: 0.0397, r_hip_roll: 0.0095, r_hip_pitch: 0.4052, r_knee: 0.7229, r_ankle_pitch: 0.3474,
    r_ankle_roll: -0.028}
- beat: 10.25
  pose: {head_pan: -0.0103, head_tilt: -0.3757, l_shoulder_pitch: -0.1638, l_shoulder_roll: 0.1569, l_elbow: 0.397, r_shoulder_pitch: -0.1426, r_shoulder_roll: -0.1937, r_elbow: 0.4754, l_hip_yaw: 0.0382,
    l_hip_roll: -0.0742, l_hip_pitch: 0.2655, l_knee: 0.6525, l_ankle_pitch: 0.4206, l_ankle_roll: 0.049, r_hip_yaw: 0.0406, r_hip_roll: -0.0009, r_hip_pitch: 0.4148, r_knee: 0.7285, r_ankle_pitch: 0.3472,
    r_ankle_roll: -0.0244}
- beat: 10.375
  pose: {head_pan: -0.0117, head_tilt: -0.3761, l_shoulder_pitch: -0.1452, l_shoulder_roll: 0.1543, l_elbow: 0.4517, r_shoulder_pitch: -0.1314, r_shoulder_roll: -0.1985, r_elbow: 0.4801, l_hip_yaw: 0.0396,
    l_hip_roll: -0.0879, l_hip_pitch: 0.2722, l_knee: 0.6424, l_ankle_pitch: 0.411, l_ankle_roll: 0.0535, r_hip_yaw: 0.0426, r_hip_roll: -0.0149, r_hip_pitch: 0.4307, r_knee: 0.7352, r_ankle_pitch: 0.3452,
    r_ankle_roll: -0.0196}
- beat: 10.5
  pose: {head_pan: -0.0115, head_tilt: -0.3783, l_shoulder_pitch: -0.1328, l_shoulder_roll: 0.1577, l_elbow: 0.5342, r_shoulder_pitch: -0.1224, r_shoulder_roll: -0.1979, r_elbow: 0.4759, l_hip_yaw: 0.0438,
    l_hip_roll: -0.103, l_hip_pitch: 0.2801, l_knee: 0.6313, l_ankle_pitch: 0.4007, l_ankle_roll: 0.0581, r_hip_yaw: 0.0474, r_hip_roll: -0.0304, r_hip_pitch: 0.4497, r_knee: 0.7425, r_ankle_pitch: 0.3422,
    r_ankle_roll: -0.0146}
- beat: 10.625
  pose: {head_pan: -0.0098, head_tilt: -0.3814, l_shoulder_pitch: -0.129, l_shoulder_roll: 0.1629, l_elbow: 0.6194, r_shoulder_pitch: -0.1132, r_shoulder_roll: -0.1989, r_elbow: 0.4709, l_hip_yaw: 0.0518,
    l_hip_roll: -0.1137, l_hip_pitch: 0.2897, l_knee: 0.623, l_ankle_pitch: 0.3926, l_ankle_roll: 0.0613, r_hip_yaw: 0.056, r_hip_roll: -0.0415, r_hip_pitch: 0.4683, r_knee: 0.7456, r_ankle_pitch: 0.3362,
    r_ankle_roll: -0.011}
- beat: 10.75
  pose: {head_pan: -0.0102, head_tilt: -0.3824, l_shoulder_pitch: -0.1261, l_shoulder_roll: 0.1662, l_elbow: 0.6694, r_shoulder_pitch: -0.1123, r_shoulder_roll: -0.2008, r_elbow: 0.4689, l_hip_yaw: 0.0578,
    l_hip_roll: -0.1172, l_hip_pitch: 0.2989, l_knee: 0.6195, l_ankle_pitch: 0.3878, l_ankle_roll: 0.0623, r_hip_yaw: 0.0626, r_hip_roll: -0.0453, r_hip_pitch: 0.4808, r_knee: 0.7436, r_ankle_pitch: 0.3297,
    r_ankle_roll: -0.0097}
- beat: 10.875
  pose: {head_pan: -0.0113, head_tilt: -0.3826, l_shoulder_pitch: -0.1252, l_shoulder_roll: 0.1678, l_elbow: 0.6927, r_shoulder_pitch: -0.1161, r_shoulder_roll: -0.2011, r_elbow: 0.4636, l_hip_yaw: 0.0611,
    l_hip_roll: -0.118, l_hip_pitch: 0.3051, l_knee: 0.618, l_ankle_pitch: 0.3853, l_ankle_roll: 0.0625, r_hip_yaw: 0.0663, r_hip_roll: -0.0463, r_hip_pitch: 0.4879, r_knee: 0.7411, r_ankle_pitch: 0.3253,
    r_ankle_roll: -0.0094}
- beat: 11
  pose: {head_pan: -0.0122, head_tilt: -0.3827, l_shoulder_pitch: -0.1253, l_shoulder_roll: 0.1686, l_elbow: 0.7044, r_shoulder_pitch: -0.1198, r_shoulder_roll: -0.2009, r_elbow: 0.4583, l_hip_yaw: 0.0629,
    l_hip_roll: -0.1183, l_hip_pitch: 0.3089, l_knee: 0.6172, l_ankle_pitch: 0.3839, l_ankle_roll: 0.0625, r_hip_yaw: 0.0683, r_hip_roll: -0.0467, r_hip_pitch: 0.4919, r_knee: 0.7395, r_ankle_pitch: 0.3227,
    r_ankle_roll: -0.0093}
- beat: 11.125
  pose: {head_pan: -0.0132, head_tilt: -0.3829, l_shoulder_pitch: -0.126, l_shoulder_roll: 0.1693, l_elbow: 0.7141, r_shoulder_pitch: -0.1246, r_shoulder_roll: -0.2, r_elbow: 0.4509, l_hip_yaw: 0.0643,
    l_hip_roll: -0.1186, l_hip_pitch: 0.3126, l_knee: 0.6164, l_ankle_pitch: 0.3825, l_ankle_roll: 0.0626, r_hip_yaw: 0.07, r_hip_roll: -0.0471, r_hip_pitch: 0.4959, r_knee: 0.7379, r_ankle_pitch: 0.3203,
    r_ankle_roll: -0.0092}
- beat: 11.25
  pose: {head_pan: -0.015, head_tilt: -0.3834, l_shoulder_pitch: -0.1278, l_shoulder_roll: 0.1706, l_elbow: 0.7271, r_shoulder_pitch: -0.1335, r_shoulder_roll: -0.1981, r_elbow: 0.4381, l_hip_yaw: 0.0662,
    l_hip_roll: -0.1194, l_hip_pitch: 0.3188, l_knee: 0.6148, l_ankle_pitch: 0.3801, l_ankle_roll: 0.0627, r_hip_yaw: 0.0723, r_hip_roll: -0.048, r_hip_pitch: 0.5025, r_knee: 0.7355, r_ankle_pitch: 0.3165,
    r_ankle_roll: -0.009}
- beat: 11.375
  pose: {head_pan: -0.0178, head_tilt: -0.3848, l_shoulder_pitch: -0.1314, l_shoulder_roll: 0.1728, l_elbow: 0.7369, r_shoulder_pitch: -0.1475, r_shoulder_roll: -0.1946, r_elbow: 0.4229, l_hip_yaw: 0.0683,
    l_hip_roll: -0.1218, l_hip_pitch: 0.3268, l_knee: 0.6117, l_ankle_pitch: 0.3764, l_ankle_roll: 0.0633, r_hip_yaw: 0.0749, r_hip_roll: -0.0505, r_hip_pitch: 0.5121, r_knee: 0.7333, r_ankle_pitch: 0.3121,
    r_ankle_roll: -0.0082}
- beat: 11.5
  pose: {head_pan: -0.0198, head_tilt: -0.3874, l_shoulder_pitch: -0.1323, l_shoulder_roll: 0.1765, l_elbow: 0.7248, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.19, r_elbow: 0.4202, l_hip_yaw: 0.07,
    l_hip_roll: -0.127, l_hip_pitch: 0.3316, l_knee: 0.6072, l_ankle_pitch: 0.3726, l_ankle_roll: 0.0646, r_hip_yaw: 0.0769, r_hip_roll: -0.0561, r_hip_pitch: 0.5209, r_knee: 0.7348, r_ankle_pitch: 0.3103,
    r_ankle_roll: -0.0066}
- beat: 11.625
  pose: {head_pan: -0.0204, head_tilt: -0.3902, l_shoulder_pitch: -0.1299, l_shoulder_roll: 0.1749, l_elbow: 0.6759, r_shoulder_pitch: -0.1644, r_shoulder_roll: -0.1866, r_elbow: 0.4235, l_hip_yaw: 0.0699,
    l_hip_roll: -0.134, l_hip_pitch: 0.3309, l_knee: 0.6024, l_ankle_pitch: 0.37, l_ankle_roll: 0.0667, r_hip_yaw: 0.0769, r_hip_roll: -0.0633, r_hip_pitch: 0.5255, r_knee: 0.7404, r_ankle_pitch: 0.3127,
    r_ankle_roll: -0.0044}
- beat: 11.75
  pose: {head_pan: -0.0203, head_tilt: -0.3916, l_shoulder_pitch: -0.1321, l_shoulder_roll: 0.1681, l_elbow: 0.6141, r_shoulder_pitch: -0.1684, r_shoulder_roll: -0.1861, r_elbow: 0.4257, l_hip_yaw: 0.069,
    l_hip_roll: -0.1403, l_hip_pitch: 0.3282, l_knee: 0.5985, l_ankle_pitch: 0.3688, l_ankle_roll: 0.0687, r_hip_yaw: 0.0759, r_hip_roll: -0.0697, r_hip_pitch: 0.5277, r_knee: 0.7463, r_ankle_pitch: 0.3165,
    r_ankle_roll: -0.0023}
- beat: 11.875
  pose: {head_pan: -0.02, head_tilt: -0.3917, l_shoulder_pitch: -0.1352, l_shoulder_roll: 0.1628, l_elbow: 0.574, r_shoulder_pitch: -0.1714, r_shoulder_roll: -0.1868, r_elbow: 0.427, l_hip_yaw: 0.0682,
    l_hip_roll: -0.1442, l_hip_pitch: 0.3264, l_knee: 0.5961, l_ankle_pitch: 0.3681, l_ankle_roll: 0.0699, r_hip_yaw: 0.0752, r_hip_roll: -0.0737, r_hip_pitch: 0.5288, r_knee: 0.7502, r_ankle_pitch: 0.319,
    r_ankle_roll: -0.0009}
- beat: 12
  pose: {head_pan: -0.0199, head_tilt: -0.3915, l_shoulder_pitch: -0.1373, l_shoulder_roll: 0.1597, l_elbow: 0.5519, r_shoulder_pitch: -0.1732, r_shoulder_roll: -0.1875, r_elbow: 0.4276, l_hip_yaw: 0.0678,
    l_hip_roll: -0.1464, l_hip_pitch: 0.3253, l_knee: 0.5947, l_ankle_pitch: 0.3677, l_ankle_roll: 0.0707, r_hip_yaw: 0.0747, r_hip_roll: -0.076, r_hip_pitch: 0.5294, r_knee: 0.7524, r_ankle_pitch: 0.3206,
    r_ankle_roll: -0.0001}
- beat: 12.125
  pose: {head_pan: -0.0198, head_tilt: -0.3911, l_shoulder_pitch: -0.1397, l_shoulder_roll: 0.157, l_elbow: 0.5334, r_shoulder_pitch: -0.1748, r_shoulder_roll: -0.1886, r_elbow: 0.4274, l_hip_yaw: 0.0673,
    l_hip_roll: -0.1484, l_hip_pitch: 0.3243, l_knee: 0.5935, l_ankle_pitch: 0.3674, l_ankle_roll: 0.0714, r_hip_yaw: 0.0742, r_hip_roll: -0.078, r_hip_pitch: 0.5298, r_knee: 0.7544, r_ankle_pitch: 0.322,
    r_ankle_roll: 0.0007}
- beat: 12.25
  pose: {head_pan: -0.0198, head_tilt: -0.3903, l_shoulder_pitch: -0.1439, l_shoulder_roll: 0.1533, l_elbow: 0.5065, r_shoulder_pitch: -0.1773, r_shoulder_roll: -0.1907, r_elbow: 0.4258, l_hip_yaw: 0.0663,
    l_hip_roll: -0.1514, l_hip_pitch: 0.3225, l_knee: 0.5917, l_ankle_pitch: 0.3671, l_ankle_roll: 0.0724, r_hip_yaw: 0.0732, r_hip_roll: -0.0812, r_hip_pitch: 0.5303, r_knee: 0.7576, r_ankle_pitch: 0.3244,
    r_ankle_roll: 0.0018}
- beat: 12.375
  pose: {head_pan: -0.0199, head_tilt: -0.3889, l_shoulder_pitch: -0.1514, l_shoulder_roll: 0.1507, l_elbow: 0.4771, r_shoulder_pitch: -0.181, r_shoulder_roll: -0.195, r_elbow: 0.4201, l_hip_yaw: 0.0642,
    l_hip_roll: -0.1552, l_hip_pitch: 0.3199, l_knee: 0.5896, l_ankle_pitch: 0.3667, l_ankle_roll: 0.0737, r_hip_yaw: 0.071, r_hip_roll: -0.085, r_hip_pitch: 0.5302, r_knee: 0.7619, r_ankle_pitch: 0.3279,
    r_ankle_roll: 0.0031}
- beat: 12.5
  pose: {head_pan: -0.0192, head_tilt: -0.3889, l_shoulder_pitch: -0.1565, l_shoulder_roll: 0.1564, l_elbow: 0.4661, r_shoulder_pitch: -0.1863, r_shoulder_roll: -0.2022, r_elbow: 0.4142, l_hip_yaw: 0.0592,
    l_hip_roll: -0.1588, l_hip_pitch: 0.3164, l_knee: 0.5876, l_ankle_pitch: 0.3663, l_ankle_roll: 0.0749, r_hip_yaw: 0.0659, r_hip_roll: -0.0886, r_hip_pitch: 0.5284, r_knee: 0.7671, r_ankle_pitch: 0.3328,
    r_ankle_roll: 0.0044}
- beat: 12.625
  pose: {head_pan: -0.0148, head_tilt: -0.3911, l_shoulder_pitch: -0.1532, l_shoulder_roll: 0.1673, l_elbow: 0.4784, r_shoulder_pitch: -0.1849, r_shoulder_roll: -0.2102, r_elbow: 0.4127, l_hip_yaw: 0.0532,
    l_hip_roll: -0.1614, l_hip_pitch: 0.3116, l_knee: 0.5869, l_ankle_pitch: 0.3663, l_ankle_roll: 0.0758, r_hip_yaw: 0.0596, r_hip_roll: -0.0911, r_hip_pitch: 0.5244, r_knee: 0.7722, r_ankle_pitch: 0.338,
    r_ankle_roll: 0.0052}
- beat: 12.75
  pose: {head_pan: -0.0087, head_tilt: -0.3911, l_shoulder_pitch: -0.1504, l_shoulder_roll: 0.1734, l_elbow: 0.4993, r_shoulder_pitch: -0.1782, r_shoulder_roll: -0.2158, r_elbow: 0.4212, l_hip_yaw: 0.0487,
    l_hip_roll: -0.161, l_hip_pitch: 0.3091, l_knee: 0.5878, l_ankle_pitch: 0.3666, l_ankle_roll: 0.0757, r_hip_yaw: 0.0549, r_hip_roll: -0.0906, r_hip_pitch: 0.5204, r_knee: 0.7737, r_ankle_pitch: 0.3404,
    r_ankle_roll: 0.005}
- beat: 12.875
  pose: {head_pan: -0.0049, head_tilt: -0.3892, l_shoulder_pitch: -0.1494, l_shoulder_roll: 0.1759, l_elbow: 0.5176, r_shoulder_pitch: -0.1752, r_shoulder_roll: -0.219, r_elbow: 0.4344, l_hip_yaw: 0.0452,
    l_hip_roll: -0.1593, l_hip_pitch: 0.309, l_knee: 0.589, l_ankle_pitch: 0.3667, l_ankle_roll: 0.0753, r_hip_yaw: 0.0513, r_hip_roll: -0.0887, r_hip_pitch: 0.5179, r_knee: 0.7729, r_ankle_pitch: 0.3409,
    r_ankle_roll: 0.0045}
- beat: 13
  pose: {head_pan: -0.003, head_tilt: -0.3874, l_shoulder_pitch: -0.149, l_shoulder_roll: 0.1771, l_elbow: 0.5303, r_shoulder_pitch: -0.1746, r_shoulder_roll: -0.2207, r_elbow: 0.4446, l_hip_yaw: 0.0426,
    l_hip_roll: -0.1579, l_hip_pitch: 0.3094, l_knee: 0.5899, l_ankle_pitch: 0.3667, l_ankle_roll: 0.0749, r_hip_yaw: 0.0487, r_hip_roll: -0.0872, r_hip_pitch: 0.5165, r_knee: 0.772, r_ankle_pitch: 0.3409,
    r_ankle_roll: 0.004}
- beat: 13.125
  pose: {head_pan: -0.0015, head_tilt: -0.385, l_shoulder_pitch: -0.1487, l_shoulder_roll: 0.178, l_elbow: 0.5465, r_shoulder_pitch: -0.1761, r_shoulder_roll: -0.2224, r_elbow: 0.4558, l_hip_yaw: 0.0391,
    l_hip_roll: -0.1561, l_hip_pitch: 0.3103, l_knee: 0.5909, l_ankle_pitch: 0.3664, l_ankle_roll: 0.0745, r_hip_yaw: 0.0452, r_hip_roll: -0.0853, r_hip_pitch: 0.5149, r_knee: 0.7707, r_ankle_pitch: 0.3409,
    r_ankle_roll: 0.0034}
- beat: 13.25
  pose: {head_pan: 0.0005, head_tilt: -0.3807, l_shoulder_pitch: -0.1488, l_shoulder_roll: 0.1793, l_elbow: 0.5785, r_shoulder_pitch: -0.1807, r_shoulder_roll: -0.2252, r_elbow: 0.473, l_hip_yaw: 0.0315,
    l_hip_roll: -0.153, l_hip_pitch: 0.3121, l_knee: 0.5925, l_ankle_pitch: 0.3657, l_ankle_roll: 0.0737, r_hip_yaw: 0.0376, r_hip_roll: -0.082, r_hip_pitch: 0.5121, r_knee: 0.7686, r_ankle_pitch: 0.3411,
    r_ankle_roll: 0.0024}
- beat: 13.375
  pose: {head_pan: 0.0032, head_tilt: -0.3742, l_shoulder_pitch: -0.1526, l_shoulder_roll: 0.1794, l_elbow: 0.6418, r_shoulder_pitch: -0.1919, r_shoulder_roll: -0.2289, r_elbow: 0.4895, l_hip_yaw: 0.0154,
    l_hip_roll: -0.1483, l_hip_pitch: 0.315, l_knee: 0.5948, l_ankle_pitch: 0.3641, l_ankle_roll: 0.0726, r_hip_yaw: 0.0214, r_hip_roll: -0.077, r_hip_pitch: 0.5066, r_knee: 0.7659, r_ankle_pitch: 0.343,
    r_ankle_roll: 0.001}
- beat: 13.5
  pose: {head_pan: 0.0081, head_tilt: -0.3685, l_shoulder_pitch: -0.1639, l_shoulder_roll: 0.1747, l_elbow: 0.7246, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.2285, r_elbow: 0.479, l_hip_yaw: -0.0079,
    l_hip_roll: -0.1434, l_hip_pitch: 0.3168, l_knee: 0.5974, l_ankle_pitch: 0.3624, l_ankle_roll: 0.0715, r_hip_yaw: -0.002, r_hip_roll: -0.0719, r_hip_pitch: 0.4977, r_knee: 0.7642, r_ankle_pitch: 0.3477,
    r_ankle_roll: -0.0003}
- beat: 13.625
  pose: {head_pan: 0.0141, head_tilt: -0.3629, l_shoulder_pitch: -0.1704, l_shoulder_roll: 0.1703, l_elbow: 0.7718, r_shoulder_pitch: -0.186, r_shoulder_roll: -0.2211, r_elbow: 0.4288, l_hip_yaw: -0.0295,
    l_hip_roll: -0.1373, l_hip_pitch: 0.3174, l_knee: 0.6013, l_ankle_pitch: 0.3619, l_ankle_roll: 0.0698, r_hip_yaw: -0.0238, r_hip_roll: -0.0656, r_hip_pitch: 0.4872, r_knee: 0.7619, r_ankle_pitch: 0.3522,
    r_ankle_roll: -0.0021}
- beat: 13.75
  pose: {head_pan: 0.0189, head_tilt: -0.3589, l_shoulder_pitch: -0.172, l_shoulder_roll: 0.1729, l_elbow: 0.7729, r_shoulder_pitch: -0.1703, r_shoulder_roll: -0.2151, r_elbow: 0.3854, l_hip_yaw: -0.045,
    l_hip_roll: -0.1314, l_hip_pitch: 0.3166, l_knee: 0.6054, l_ankle_pitch: 0.3629, l_ankle_roll: 0.0679, r_hip_yaw: -0.0397, r_hip_roll: -0.0597, r_hip_pitch: 0.4772, r_knee: 0.7594, r_ankle_pitch: 0.3557,
    r_ankle_roll: -0.004}
- beat: 13.875
  pose: {head_pan: 0.0214, head_tilt: -0.3582, l_shoulder_pitch: -0.1721, l_shoulder_roll: 0.1771, l_elbow: 0.7582, r_shoulder_pitch: -0.1669, r_shoulder_roll: -0.2128, r_elbow: 0.3707, l_hip_yaw: -0.0545,
    l_hip_roll: -0.1276, l_hip_pitch: 0.3149, l_knee: 0.6082, l_ankle_pitch: 0.3642, l_ankle_roll: 0.0666, r_hip_yaw: -0.0494, r_hip_roll: -0.0559, r_hip_pitch: 0.4698, r_knee: 0.758, r_ankle_pitch: 0.3586,
    r_ankle_roll: -0.0052}
- beat: 14
  pose: {head_pan: 0.0225, head_tilt: -0.3584, l_shoulder_pitch: -0.1716, l_shoulder_roll: 0.1801, l_elbow: 0.7453, r_shoulder_pitch: -0.1679, r_shoulder_roll: -0.2119, r_elbow: 0.367, l_hip_yaw: -0.0602,
    l_hip_roll: -0.1254, l_hip_pitch: 0.3136, l_knee: 0.61, l_ankle_pitch: 0.3651, l_ankle_roll: 0.0659, r_hip_yaw: -0.0553, r_hip_roll: -0.0538, r_hip_pitch: 0.4651, r_knee: 0.7573, r_ankle_pitch: 0.3605,
    r_ankle_roll: -0.0059}
- beat: 14.125
  pose: {head_pan: 0.0229, head_tilt: -0.359, l_shoulder_pitch: -0.1697, l_shoulder_roll: 0.1828, l_elbow: 0.7292, r_shoulder_pitch: -0.1713, r_shoulder_roll: -0.2115, r_elbow: 0.3669, l_hip_yaw: -0.0664,
    l_hip_roll: -0.1232, l_hip_pitch: 0.3124, l_knee: 0.6118, l_ankle_pitch: 0.366, l_ankle_roll: 0.0652, r_hip_yaw: -0.0616, r_hip_roll: -0.0516, r_hip_pitch: 0.4603, r_knee: 0.7565, r_ankle_pitch: 0.3624,
    r_ankle_roll: -0.0066}
- beat: 14.25
  pose: {head_pan: 0.0227, head_tilt: -0.3597, l_shoulder_pitch: -0.1655, l_shoulder_roll: 0.1861, l_elbow: 0.7003, r_shoulder_pitch: -0.1772, r_shoulder_roll: -0.2112, r_elbow: 0.3679, l_hip_yaw: -0.0773,
    l_hip_roll: -0.1195, l_hip_pitch: 0.3112, l_knee: 0.6147, l_ankle_pitch: 0.3671, l_ankle_roll: 0.064, r_hip_yaw: -0.0728, r_hip_roll: -0.0481, r_hip_pitch: 0.4527, r_knee: 0.755, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0076}
- beat: 14.375
  pose: {head_pan: 0.0211, head_tilt: -0.3591, l_shoulder_pitch: -0.1577, l_shoulder_roll: 0.1866, l_elbow: 0.6529, r_shoulder_pitch: -0.1815, r_shoulder_roll: -0.2112, r_elbow: 0.3687, l_hip_yaw: -0.0941,
    l_hip_roll: -0.1139, l_hip_pitch: 0.312, l_knee: 0.6186, l_ankle_pitch: 0.3675, l_ankle_roll: 0.0622, r_hip_yaw: -0.0898, r_hip_roll: -0.0428, r_hip_pitch: 0.4438, r_knee: 0.7518, r_ankle_pitch: 0.3685,
    r_ankle_roll: -0.009}
- beat: 14.5
  pose: {head_pan: 0.0196, head_tilt: -0.3561, l_shoulder_pitch: -0.1529, l_shoulder_roll: 0.1838, l_elbow: 0.5965, r_shoulder_pitch: -0.1751, r_shoulder_roll: -0.2086, r_elbow: 0.3692, l_hip_yaw: -0.1086,
    l_hip_roll: -0.1076, l_hip_pitch: 0.3151, l_knee: 0.6223, l_ankle_pitch: 0.3673, l_ankle_roll: 0.0602, r_hip_yaw: -0.1043, r_hip_roll: -0.0369, r_hip_pitch: 0.4376, r_knee: 0.7473, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0106}
- beat: 14.625
  pose: {head_pan: 0.0194, head_tilt: -0.3537, l_shoulder_pitch: -0.1497, l_shoulder_roll: 0.1895, l_elbow: 0.5527, r_shoulder_pitch: -0.1565, r_shoulder_roll: -0.1986, r_elbow: 0.3494, l_hip_yaw: -0.1179,
    l_hip_roll: -0.1007, l_hip_pitch: 0.3161, l_knee: 0.627, l_ankle_pitch: 0.3689, l_ankle_roll: 0.0577, r_hip_yaw: -0.1138, r_hip_roll: -0.0302, r_hip_pitch: 0.4304, r_knee: 0.7427, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.0129}
- beat: 14.75
  pose: {head_pan: 0.0202, head_tilt: -0.3518, l_shoulder_pitch: -0.1437, l_shoulder_roll: 0.1973, l_elbow: 0.5133, r_shoulder_pitch: -0.1405, r_shoulder_roll: -0.1881, r_elbow: 0.3331, l_hip_yaw: -0.1228,
    l_hip_roll: -0.0941, l_hip_pitch: 0.316, l_knee: 0.6318, l_ankle_pitch: 0.3714, l_ankle_roll: 0.0552, r_hip_yaw: -0.1189, r_hip_roll: -0.0236, r_hip_pitch: 0.4238, r_knee: 0.7383, r_ankle_pitch: 0.3698,
    r_ankle_roll: -0.0154}
- beat: 14.875
  pose: {head_pan: 0.0211, head_tilt: -0.3506, l_shoulder_pitch: -0.139, l_shoulder_roll: 0.2011, l_elbow: 0.4857, r_shoulder_pitch: -0.1334, r_shoulder_roll: -0.1819, r_elbow: 0.331, l_hip_yaw: -0.1243,
    l_hip_roll: -0.0894, l_hip_pitch: 0.3158, l_knee: 0.6352, l_ankle_pitch: 0.3734, l_ankle_roll: 0.0535, r_hip_yaw: -0.1205, r_hip_roll: -0.019, r_hip_pitch: 0.4197, r_knee: 0.7352, r_ankle_pitch: 0.3692,
    r_ankle_roll: -0.0171}
- beat: 15
  pose: {head_pan: 0.0217, head_tilt: -0.3501, l_shoulder_pitch: -0.1361, l_shoulder_roll: 0.2027, l_elbow: 0.4697, r_shoulder_pitch: -0.1297, r_shoulder_roll: -0.1786, r_elbow: 0.3318, l_hip_yaw: -0.1246,
    l_hip_roll: -0.0867, l_hip_pitch: 0.3157, l_knee: 0.6372, l_ankle_pitch: 0.3747, l_ankle_roll: 0.0525, r_hip_yaw: -0.1209, r_hip_roll: -0.0162, r_hip_pitch: 0.4175, r_knee: 0.7332, r_ankle_pitch: 0.3687,
    r_ankle_roll: -0.0181}
- beat: 15.125
  pose: {head_pan: 0.0224, head_tilt: -0.3496, l_shoulder_pitch: -0.1332, l_shoulder_roll: 0.2035, l_elbow: 0.4561, r_shoulder_pitch: -0.1247, r_shoulder_roll: -0.1756, r_elbow: 0.3312, l_hip_yaw: -0.1242,
    l_hip_roll: -0.084, l_hip_pitch: 0.3154, l_knee: 0.6393, l_ankle_pitch: 0.3761, l_ankle_roll: 0.0515, r_hip_yaw: -0.1205, r_hip_roll: -0.0134, r_hip_pitch: 0.4153, r_knee: 0.7313, r_ankle_pitch: 0.368,
    r_ankle_roll: -0.0191}
- beat: 15.25
  pose: {head_pan: 0.0235, head_tilt: -0.349, l_shoulder_pitch: -0.1282, l_shoulder_roll: 0.2042, l_elbow: 0.4363, r_shoulder_pitch: -0.1143, r_shoulder_roll: -0.1709, r_elbow: 0.3266, l_hip_yaw: -0.1229,
    l_hip_roll: -0.0795, l_hip_pitch: 0.3149, l_knee: 0.6427, l_ankle_pitch: 0.3785, l_ankle_roll: 0.05, r_hip_yaw: -0.1193, r_hip_roll: -0.0089, r_hip_pitch: 0.4118, r_knee: 0.7282, r_ankle_pitch: 0.3668,
    r_ankle_roll: -0.0208}
- beat: 15.375
  pose: {head_pan: 0.025, head_tilt: -0.348, l_shoulder_pitch: -0.1211, l_shoulder_roll: 0.204, l_elbow: 0.4147, r_shoulder_pitch: -0.0957, r_shoulder_roll: -0.1647, r_elbow: 0.3112, l_hip_yaw: -0.1199,
    l_hip_roll: -0.0731, l_hip_pitch: 0.3134, l_knee: 0.6481, l_ankle_pitch: 0.3826, l_ankle_roll: 0.0478, r_hip_yaw: -0.1166, r_hip_roll: -0.0022, r_hip_pitch: 0.4064, r_knee: 0.7237, r_ankle_pitch: 0.365,
    r_ankle_roll: -0.0232}
- beat: 15.5
  pose: {head_pan: 0.0261, head_tilt: -0.3473, l_shoulder_pitch: -0.1166, l_shoulder_roll: 0.2035, l_elbow: 0.4048, r_shoulder_pitch: -0.0853, r_shoulder_roll: -0.1613, r_elbow: 0.3013, l_hip_yaw: -0.1165,
    l_hip_roll: -0.0663, l_hip_pitch: 0.3105, l_knee: 0.6542, l_ankle_pitch: 0.3877, l_ankle_roll: 0.0456, r_hip_yaw: -0.1134, r_hip_roll: 0.0049, r_hip_pitch: 0.3993, r_knee: 0.7192, r_ankle_pitch: 0.3638,
    r_ankle_roll: -0.0256}
- beat: 15.625
  pose: {head_pan: 0.0262, head_tilt: -0.3472, l_shoulder_pitch: -0.113, l_shoulder_roll: 0.2029, l_elbow: 0.4006, r_shoulder_pitch: -0.0859, r_shoulder_roll: -0.1621, r_elbow: 0.3023, l_hip_yaw: -0.1132,
    l_hip_roll: -0.06, l_hip_pitch: 0.3079, l_knee: 0.6599, l_ankle_pitch: 0.3926, l_ankle_roll: 0.0437, r_hip_yaw: -0.1103, r_hip_roll: 0.0113, r_hip_pitch: 0.3929, r_knee: 0.7152, r_ankle_pitch: 0.3628,
    r_ankle_roll: -0.0277}
- beat: 15.75
  pose: {head_pan: 0.0256, head_tilt: -0.3471, l_shoulder_pitch: -0.1077, l_shoulder_roll: 0.2021, l_elbow: 0.3934, r_shoulder_pitch: -0.0869, r_shoulder_roll: -0.1628, r_elbow: 0.2978, l_hip_yaw: -0.1104,
    l_hip_roll: -0.0543, l_hip_pitch: 0.3061, l_knee: 0.6649, l_ankle_pitch: 0.3968, l_ankle_roll: 0.0419, r_hip_yaw: -0.1076, r_hip_roll: 0.0173, r_hip_pitch: 0.3877, r_knee: 0.7114, r_ankle_pitch: 0.3616,
    r_ankle_roll: -0.0297}
- beat: 15.875
  pose: {head_pan: 0.0253, head_tilt: -0.3471, l_shoulder_pitch: -0.1045, l_shoulder_roll: 0.2014, l_elbow: 0.39, r_shoulder_pitch: -0.0872, r_shoulder_roll: -0.1634, r_elbow: 0.2928, l_hip_yaw: -0.1085,
    l_hip_roll: -0.0504, l_hip_pitch: 0.3049, l_knee: 0.6683, l_ankle_pitch: 0.3996, l_ankle_roll: 0.0407, r_hip_yaw: -0.1059, r_hip_roll: 0.0212, r_hip_pitch: 0.3841, r_knee: 0.7089, r_ankle_pitch: 0.3609,
    r_ankle_roll: -0.0309}
- beat: 16
  pose: {head_pan: 0.0252, head_tilt: -0.347, l_shoulder_pitch: -0.1031, l_shoulder_roll: 0.2011, l_elbow: 0.3893, r_shoulder_pitch: -0.0876, r_shoulder_roll: -0.164, r_elbow: 0.2899, l_hip_yaw: -0.1074,
    l_hip_roll: -0.0482, l_hip_pitch: 0.3041, l_knee: 0.6703, l_ankle_pitch: 0.4013, l_ankle_roll: 0.0401, r_hip_yaw: -0.1049, r_hip_roll: 0.0234, r_hip_pitch: 0.382, r_knee: 0.7075, r_ankle_pitch: 0.3606,
    r_ankle_roll: -0.0317}
