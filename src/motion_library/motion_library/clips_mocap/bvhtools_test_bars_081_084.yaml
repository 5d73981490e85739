# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_081_084
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 81-84, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0622, head_tilt: -0.0651, l_shoulder_pitch: 1.42, l_shoulder_roll: 0.6581, l_elbow: 1.4436, r_shoulder_pitch: 1.5805, r_shoulder_roll: -0.1631, r_elbow: 2.0468, l_hip_yaw: -0.0125,
    l_hip_roll: 0.0818, l_hip_pitch: 1.1927, l_knee: 1.1904, l_ankle_pitch: 0.5774, l_ankle_roll: -0.0068, r_hip_yaw: 0.0462, r_hip_roll: 0.1699, r_hip_pitch: 1.2493, r_knee: 0.2413, r_ankle_pitch: -0.4209,
    r_ankle_roll: -0.1124}
- beat: 0.125
  pose: {head_pan: -0.0622, head_tilt: -0.0657, l_shoulder_pitch: 1.4201, l_shoulder_roll: 0.657, l_elbow: 1.4447, r_shoulder_pitch: 1.579, r_shoulder_roll: -0.1635, r_elbow: 2.0466, l_hip_yaw: -0.0095,
    l_hip_roll: 0.075, l_hip_pitch: 1.192, l_knee: 1.1909, l_ankle_pitch: 0.5787, l_ankle_roll: -0.0038, r_hip_yaw: 0.0492, r_hip_roll: 0.1634, r_hip_pitch: 1.2503, r_knee: 0.2411, r_ankle_pitch: -0.4225,
    r_ankle_roll: -0.1097}
- beat: 0.25
  pose: {head_pan: -0.0621, head_tilt: -0.0668, l_shoulder_pitch: 1.4198, l_shoulder_roll: 0.6547, l_elbow: 1.4461, r_shoulder_pitch: 1.5762, r_shoulder_roll: -0.1643, r_elbow: 2.0461, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0633, l_hip_pitch: 1.19, l_knee: 1.1913, l_ankle_pitch: 0.5807, l_ankle_roll: 0.0012, r_hip_yaw: 0.0541, r_hip_roll: 0.1522, r_hip_pitch: 1.2517, r_knee: 0.241, r_ankle_pitch: -0.4248,
    r_ankle_roll: -0.1052}
- beat: 0.375
  pose: {head_pan: -0.0605, head_tilt: -0.0671, l_shoulder_pitch: 1.4181, l_shoulder_roll: 0.65, l_elbow: 1.446, r_shoulder_pitch: 1.5737, r_shoulder_roll: -0.1644, r_elbow: 2.0438, l_hip_yaw: 0.0013, l_hip_roll: 0.0435,
    l_hip_pitch: 1.1862, l_knee: 1.1897, l_ankle_pitch: 0.5827, l_ankle_roll: 0.0097, r_hip_yaw: 0.0603, r_hip_roll: 0.133, r_hip_pitch: 1.2539, r_knee: 0.241, r_ankle_pitch: -0.4284, r_ankle_roll: -0.0973}
- beat: 0.5
  pose: {head_pan: -0.0568, head_tilt: -0.0645, l_shoulder_pitch: 1.4151, l_shoulder_roll: 0.6459, l_elbow: 1.4422, r_shoulder_pitch: 1.5747, r_shoulder_roll: -0.1601, r_elbow: 2.0397, l_hip_yaw: 0.006,
    l_hip_roll: 0.0173, l_hip_pitch: 1.1825, l_knee: 1.1851, l_ankle_pitch: 0.5829, l_ankle_roll: 0.0207, r_hip_yaw: 0.0653, r_hip_roll: 0.1073, r_hip_pitch: 1.2581, r_knee: 0.2408, r_ankle_pitch: -0.4332,
    r_ankle_roll: -0.087}
- beat: 0.625
  pose: {head_pan: -0.0539, head_tilt: -0.0614, l_shoulder_pitch: 1.4085, l_shoulder_roll: 0.6421, l_elbow: 1.444, r_shoulder_pitch: 1.5802, r_shoulder_roll: -0.1521, r_elbow: 2.037, l_hip_yaw: 0.0079,
    l_hip_roll: -0.0071, l_hip_pitch: 1.1798, l_knee: 1.1788, l_ankle_pitch: 0.5815, l_ankle_roll: 0.0308, r_hip_yaw: 0.0675, r_hip_roll: 0.0831, r_hip_pitch: 1.2631, r_knee: 0.2405, r_ankle_pitch: -0.4377,
    r_ankle_roll: -0.0773}
- beat: 0.75
  pose: {head_pan: -0.0531, head_tilt: -0.0607, l_shoulder_pitch: 1.4029, l_shoulder_roll: 0.6345, l_elbow: 1.449, r_shoulder_pitch: 1.5854, r_shoulder_roll: -0.1481, r_elbow: 2.0357, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0231, l_hip_pitch: 1.1782, l_knee: 1.1735, l_ankle_pitch: 0.5797, l_ankle_roll: 0.0374, r_hip_yaw: 0.0675, r_hip_roll: 0.0672, r_hip_pitch: 1.2665, r_knee: 0.2403, r_ankle_pitch: -0.4404,
    r_ankle_roll: -0.0708}
- beat: 0.875
  pose: {head_pan: -0.053, head_tilt: -0.061, l_shoulder_pitch: 1.4007, l_shoulder_roll: 0.6266, l_elbow: 1.4508, r_shoulder_pitch: 1.586, r_shoulder_roll: -0.148, r_elbow: 2.0352, l_hip_yaw: 0.0065, l_hip_roll: -0.0304,
    l_hip_pitch: 1.1762, l_knee: 1.1696, l_ankle_pitch: 0.5782, l_ankle_roll: 0.0406, r_hip_yaw: 0.0663, r_hip_roll: 0.0599, r_hip_pitch: 1.2673, r_knee: 0.2404, r_ankle_pitch: -0.4412, r_ankle_roll: -0.0677}
- beat: 1
  pose: {head_pan: -0.0528, head_tilt: -0.061, l_shoulder_pitch: 1.3998, l_shoulder_roll: 0.6209, l_elbow: 1.451, r_shoulder_pitch: 1.5852, r_shoulder_roll: -0.1491, r_elbow: 2.0351, l_hip_yaw: 0.0053,
    l_hip_roll: -0.0336, l_hip_pitch: 1.1741, l_knee: 1.1668, l_ankle_pitch: 0.5771, l_ankle_roll: 0.0419, r_hip_yaw: 0.0651, r_hip_roll: 0.0568, r_hip_pitch: 1.2669, r_knee: 0.2407, r_ankle_pitch: -0.441,
    r_ankle_roll: -0.0664}
- beat: 1.125
  pose: {head_pan: -0.0527, head_tilt: -0.0609, l_shoulder_pitch: 1.3987, l_shoulder_roll: 0.6149, l_elbow: 1.4509, r_shoulder_pitch: 1.5841, r_shoulder_roll: -0.1507, r_elbow: 2.0353, l_hip_yaw: 0.0039,
    l_hip_roll: -0.0361, l_hip_pitch: 1.1714, l_knee: 1.1637, l_ankle_pitch: 0.576, l_ankle_roll: 0.043, r_hip_yaw: 0.0636, r_hip_roll: 0.0542, r_hip_pitch: 1.2659, r_knee: 0.2412, r_ankle_pitch: -0.4405,
    r_ankle_roll: -0.0652}
- beat: 1.25
  pose: {head_pan: -0.0524, head_tilt: -0.0607, l_shoulder_pitch: 1.3967, l_shoulder_roll: 0.6046, l_elbow: 1.4505, r_shoulder_pitch: 1.5818, r_shoulder_roll: -0.1546, r_elbow: 2.0361, l_hip_yaw: 0.0013,
    l_hip_roll: -0.0388, l_hip_pitch: 1.1648, l_knee: 1.1578, l_ankle_pitch: 0.5742, l_ankle_roll: 0.0442, r_hip_yaw: 0.0607, r_hip_roll: 0.0517, r_hip_pitch: 1.2625, r_knee: 0.2424, r_ankle_pitch: -0.4385,
    r_ankle_roll: -0.0639}
- beat: 1.375
  pose: {head_pan: -0.0527, head_tilt: -0.0612, l_shoulder_pitch: 1.3927, l_shoulder_roll: 0.5898, l_elbow: 1.4504, r_shoulder_pitch: 1.5776, r_shoulder_roll: -0.1613, r_elbow: 2.0386, l_hip_yaw: -0.0024,
    l_hip_roll: -0.0387, l_hip_pitch: 1.1502, l_knee: 1.1481, l_ankle_pitch: 0.5722, l_ankle_roll: 0.0443, r_hip_yaw: 0.0562, r_hip_roll: 0.0519, r_hip_pitch: 1.253, r_knee: 0.2455, r_ankle_pitch: -0.4329,
    r_ankle_roll: -0.0636}
- beat: 1.5
  pose: {head_pan: -0.0533, head_tilt: -0.06, l_shoulder_pitch: 1.3871, l_shoulder_roll: 0.5742, l_elbow: 1.4521, r_shoulder_pitch: 1.5725, r_shoulder_roll: -0.1678, r_elbow: 2.0429, l_hip_yaw: -0.0059,
    l_hip_roll: -0.0348, l_hip_pitch: 1.1282, l_knee: 1.1364, l_ankle_pitch: 0.571, l_ankle_roll: 0.0428, r_hip_yaw: 0.0515, r_hip_roll: 0.0561, r_hip_pitch: 1.2377, r_knee: 0.2504, r_ankle_pitch: -0.4238,
    r_ankle_roll: -0.0647}
- beat: 1.625
  pose: {head_pan: -0.0547, head_tilt: -0.0544, l_shoulder_pitch: 1.3815, l_shoulder_roll: 0.5631, l_elbow: 1.4549, r_shoulder_pitch: 1.5689, r_shoulder_roll: -0.1727, r_elbow: 2.0488, l_hip_yaw: -0.0082,
    l_hip_roll: -0.034, l_hip_pitch: 1.1087, l_knee: 1.1258, l_ankle_pitch: 0.5702, l_ankle_roll: 0.0424, r_hip_yaw: 0.0482, r_hip_roll: 0.0573, r_hip_pitch: 1.2248, r_knee: 0.2548, r_ankle_pitch: -0.4162,
    r_ankle_roll: -0.0648}
- beat: 1.75
  pose: {head_pan: -0.0577, head_tilt: -0.0518, l_shoulder_pitch: 1.3772, l_shoulder_roll: 0.5574, l_elbow: 1.4574, r_shoulder_pitch: 1.5658, r_shoulder_roll: -0.1768, r_elbow: 2.0537, l_hip_yaw: -0.0082,
    l_hip_roll: -0.0384, l_hip_pitch: 1.0964, l_knee: 1.1185, l_ankle_pitch: 0.5698, l_ankle_roll: 0.0443, r_hip_yaw: 0.0476, r_hip_roll: 0.053, r_hip_pitch: 1.2182, r_knee: 0.2574, r_ankle_pitch: -0.4126,
    r_ankle_roll: -0.0628}
- beat: 1.875
  pose: {head_pan: -0.0595, head_tilt: -0.052, l_shoulder_pitch: 1.3755, l_shoulder_roll: 0.5549, l_elbow: 1.459, r_shoulder_pitch: 1.5638, r_shoulder_roll: -0.1796, r_elbow: 2.056, l_hip_yaw: -0.0073,
    l_hip_roll: -0.0434, l_hip_pitch: 1.0898, l_knee: 1.1143, l_ankle_pitch: 0.5698, l_ankle_roll: 0.0463, r_hip_yaw: 0.0481, r_hip_roll: 0.0481, r_hip_pitch: 1.2153, r_knee: 0.2587, r_ankle_pitch: -0.4112,
    r_ankle_roll: -0.0606}
- beat: 2
  pose: {head_pan: -0.0602, head_tilt: -0.0524, l_shoulder_pitch: 1.3754, l_shoulder_roll: 0.5544, l_elbow: 1.4604, r_shoulder_pitch: 1.5636, r_shoulder_roll: -0.1811, r_elbow: 2.0571, l_hip_yaw: -0.0065,
    l_hip_roll: -0.047, l_hip_pitch: 1.0871, l_knee: 1.1125, l_ankle_pitch: 0.5698, l_ankle_roll: 0.0478, r_hip_yaw: 0.0489, r_hip_roll: 0.0444, r_hip_pitch: 1.2146, r_knee: 0.2592, r_ankle_pitch: -0.411,
    r_ankle_roll: -0.0591}
- beat: 2.125
  pose: {head_pan: -0.0608, head_tilt: -0.0527, l_shoulder_pitch: 1.376, l_shoulder_roll: 0.5544, l_elbow: 1.4622, r_shoulder_pitch: 1.5642, r_shoulder_roll: -0.1822, r_elbow: 2.058, l_hip_yaw: -0.0054,
    l_hip_roll: -0.0509, l_hip_pitch: 1.0855, l_knee: 1.1113, l_ankle_pitch: 0.57, l_ankle_roll: 0.0494, r_hip_yaw: 0.0499, r_hip_roll: 0.0405, r_hip_pitch: 1.2147, r_knee: 0.2595, r_ankle_pitch: -0.4113,
    r_ankle_roll: -0.0575}
- beat: 2.25
  pose: {head_pan: -0.0614, head_tilt: -0.0526, l_shoulder_pitch: 1.3801, l_shoulder_roll: 0.5567, l_elbow: 1.467, r_shoulder_pitch: 1.5677, r_shoulder_roll: -0.1824, r_elbow: 2.0595, l_hip_yaw: -0.0027,
    l_hip_roll: -0.0577, l_hip_pitch: 1.088, l_knee: 1.1124, l_ankle_pitch: 0.5708, l_ankle_roll: 0.0522, r_hip_yaw: 0.0528, r_hip_roll: 0.0337, r_hip_pitch: 1.2183, r_knee: 0.2588, r_ankle_pitch: -0.4138,
    r_ankle_roll: -0.0547}
- beat: 2.375
  pose: {head_pan: -0.0626, head_tilt: -0.0535, l_shoulder_pitch: 1.3931, l_shoulder_roll: 0.5617, l_elbow: 1.4773, r_shoulder_pitch: 1.5739, r_shoulder_roll: -0.1774, r_elbow: 2.0599, l_hip_yaw: 0.0039,
    l_hip_roll: -0.0663, l_hip_pitch: 1.1043, l_knee: 1.123, l_ankle_pitch: 0.5738, l_ankle_roll: 0.0559, r_hip_yaw: 0.0603, r_hip_roll: 0.0248, r_hip_pitch: 1.2311, r_knee: 0.2552, r_ankle_pitch: -0.4219,
    r_ankle_roll: -0.0512}
- beat: 2.5
  pose: {head_pan: -0.0645, head_tilt: -0.0587, l_shoulder_pitch: 1.4128, l_shoulder_roll: 0.5627, l_elbow: 1.4894, r_shoulder_pitch: 1.5725, r_shoulder_roll: -0.1655, r_elbow: 2.0556, l_hip_yaw: 0.0152,
    l_hip_roll: -0.0689, l_hip_pitch: 1.1392, l_knee: 1.1489, l_ankle_pitch: 0.5807, l_ankle_roll: 0.0575, r_hip_yaw: 0.0733, r_hip_roll: 0.0218, r_hip_pitch: 1.2536, r_knee: 0.2479, r_ankle_pitch: -0.436,
    r_ankle_roll: -0.0502}
- beat: 2.625
  pose: {head_pan: -0.0662, head_tilt: -0.0628, l_shoulder_pitch: 1.4413, l_shoulder_roll: 0.5569, l_elbow: 1.4919, r_shoulder_pitch: 1.5724, r_shoulder_roll: -0.156, r_elbow: 2.053, l_hip_yaw: 0.0262,
    l_hip_roll: -0.0614, l_hip_pitch: 1.1805, l_knee: 1.181, l_ankle_pitch: 0.5885, l_ankle_roll: 0.0551, r_hip_yaw: 0.0863, r_hip_roll: 0.0289, r_hip_pitch: 1.2771, r_knee: 0.2397, r_ankle_pitch: -0.4503,
    r_ankle_roll: -0.0533}
- beat: 2.75
  pose: {head_pan: -0.0663, head_tilt: -0.0661, l_shoulder_pitch: 1.4588, l_shoulder_roll: 0.5416, l_elbow: 1.4896, r_shoulder_pitch: 1.5733, r_shoulder_roll: -0.1526, r_elbow: 2.0511, l_hip_yaw: 0.031,
    l_hip_roll: -0.0524, l_hip_pitch: 1.2051, l_knee: 1.1998, l_ankle_pitch: 0.5924, l_ankle_roll: 0.052, r_hip_yaw: 0.0922, r_hip_roll: 0.0376, r_hip_pitch: 1.2897, r_knee: 0.2346, r_ankle_pitch: -0.4579,
    r_ankle_roll: -0.0568}
- beat: 2.875
  pose: {head_pan: -0.0661, head_tilt: -0.0684, l_shoulder_pitch: 1.4589, l_shoulder_roll: 0.5297, l_elbow: 1.4904, r_shoulder_pitch: 1.5714, r_shoulder_roll: -0.1524, r_elbow: 2.049, l_hip_yaw: 0.0317,
    l_hip_roll: -0.0476, l_hip_pitch: 1.2111, l_knee: 1.2048, l_ankle_pitch: 0.5932, l_ankle_roll: 0.0503, r_hip_yaw: 0.0931, r_hip_roll: 0.0424, r_hip_pitch: 1.2918, r_knee: 0.2331, r_ankle_pitch: -0.4594,
    r_ankle_roll: -0.0586}
- beat: 3
  pose: {head_pan: -0.0661, head_tilt: -0.0696, l_shoulder_pitch: 1.4552, l_shoulder_roll: 0.5241, l_elbow: 1.492, r_shoulder_pitch: 1.5692, r_shoulder_roll: -0.1527, r_elbow: 2.0477, l_hip_yaw: 0.0316,
    l_hip_roll: -0.0451, l_hip_pitch: 1.2113, l_knee: 1.2055, l_ankle_pitch: 0.5934, l_ankle_roll: 0.0494, r_hip_yaw: 0.093, r_hip_roll: 0.0448, r_hip_pitch: 1.291, r_knee: 0.2328, r_ankle_pitch: -0.4591,
    r_ankle_roll: -0.0596}
- beat: 3.125
  pose: {head_pan: -0.0663, head_tilt: -0.0708, l_shoulder_pitch: 1.4494, l_shoulder_roll: 0.5202, l_elbow: 1.4942, r_shoulder_pitch: 1.5665, r_shoulder_roll: -0.153, r_elbow: 2.0465, l_hip_yaw: 0.0313,
    l_hip_roll: -0.0429, l_hip_pitch: 1.2093, l_knee: 1.205, l_ankle_pitch: 0.5935, l_ankle_roll: 0.0485, r_hip_yaw: 0.0926, r_hip_roll: 0.0471, r_hip_pitch: 1.2891, r_knee: 0.233, r_ankle_pitch: -0.458,
    r_ankle_roll: -0.0604}
- beat: 3.25
  pose: {head_pan: -0.0671, head_tilt: -0.0724, l_shoulder_pitch: 1.439, l_shoulder_roll: 0.5191, l_elbow: 1.4974, r_shoulder_pitch: 1.561, r_shoulder_roll: -0.1541, r_elbow: 2.0457, l_hip_yaw: 0.0309,
    l_hip_roll: -0.0389, l_hip_pitch: 1.203, l_knee: 1.2026, l_ankle_pitch: 0.5937, l_ankle_roll: 0.0468, r_hip_yaw: 0.0918, r_hip_roll: 0.0513, r_hip_pitch: 1.2837, r_knee: 0.2342, r_ankle_pitch: -0.455,
    r_ankle_roll: -0.062}
- beat: 3.375
  pose: {head_pan: -0.0688, head_tilt: -0.0733, l_shoulder_pitch: 1.4286, l_shoulder_roll: 0.5242, l_elbow: 1.4992, r_shoulder_pitch: 1.5536, r_shoulder_roll: -0.1577, r_elbow: 2.0472, l_hip_yaw: 0.0305,
    l_hip_roll: -0.0305, l_hip_pitch: 1.1925, l_knee: 1.1995, l_ankle_pitch: 0.5946, l_ankle_roll: 0.0432, r_hip_yaw: 0.0908, r_hip_roll: 0.0598, r_hip_pitch: 1.2746, r_knee: 0.2366, r_ankle_pitch: -0.4495,
    r_ankle_roll: -0.0654}
- beat: 3.5
  pose: {head_pan: -0.07, head_tilt: -0.0712, l_shoulder_pitch: 1.4246, l_shoulder_roll: 0.5266, l_elbow: 1.4991, r_shoulder_pitch: 1.5492, r_shoulder_roll: -0.1646, r_elbow: 2.0498, l_hip_yaw: 0.0292,
    l_hip_roll: -0.0186, l_hip_pitch: 1.1839, l_knee: 1.1976, l_ankle_pitch: 0.5952, l_ankle_roll: 0.0382, r_hip_yaw: 0.0888, r_hip_roll: 0.0719, r_hip_pitch: 1.2658, r_knee: 0.2389, r_ankle_pitch: -0.4438,
    r_ankle_roll: -0.0701}
- beat: 3.625
  pose: {head_pan: -0.0699, head_tilt: -0.068, l_shoulder_pitch: 1.4187, l_shoulder_roll: 0.5214, l_elbow: 1.5017, r_shoulder_pitch: 1.5494, r_shoulder_roll: -0.1683, r_elbow: 2.0509, l_hip_yaw: 0.027,
    l_hip_roll: -0.0121, l_hip_pitch: 1.1794, l_knee: 1.1956, l_ankle_pitch: 0.5947, l_ankle_roll: 0.0356, r_hip_yaw: 0.0863, r_hip_roll: 0.0785, r_hip_pitch: 1.2612, r_knee: 0.2401, r_ankle_pitch: -0.4406,
    r_ankle_roll: -0.0726}
- beat: 3.75
  pose: {head_pan: -0.0697, head_tilt: -0.0654, l_shoulder_pitch: 1.4087, l_shoulder_roll: 0.5195, l_elbow: 1.5053, r_shoulder_pitch: 1.5525, r_shoulder_roll: -0.1669, r_elbow: 2.051, l_hip_yaw: 0.0264,
    l_hip_roll: -0.0147, l_hip_pitch: 1.1769, l_knee: 1.1932, l_ankle_pitch: 0.5941, l_ankle_roll: 0.0366, r_hip_yaw: 0.0856, r_hip_roll: 0.0759, r_hip_pitch: 1.2604, r_knee: 0.2406, r_ankle_pitch: -0.4402,
    r_ankle_roll: -0.0716}
- beat: 3.875
  pose: {head_pan: -0.0703, head_tilt: -0.0642, l_shoulder_pitch: 1.402, l_shoulder_roll: 0.5211, l_elbow: 1.5071, r_shoulder_pitch: 1.5552, r_shoulder_roll: -0.1649, r_elbow: 2.0516, l_hip_yaw: 0.0276,
    l_hip_roll: -0.0193, l_hip_pitch: 1.1756, l_knee: 1.1922, l_ankle_pitch: 0.5944, l_ankle_roll: 0.0385, r_hip_yaw: 0.0868, r_hip_roll: 0.0713, r_hip_pitch: 1.2608, r_knee: 0.2407, r_ankle_pitch: -0.4407,
    r_ankle_roll: -0.0697}
- beat: 4
  pose: {head_pan: -0.0708, head_tilt: -0.0636, l_shoulder_pitch: 1.3989, l_shoulder_roll: 0.5228, l_elbow: 1.5078, r_shoulder_pitch: 1.5569, r_shoulder_roll: -0.1638, r_elbow: 2.0524, l_hip_yaw: 0.0288,
    l_hip_roll: -0.0224, l_hip_pitch: 1.1752, l_knee: 1.192, l_ankle_pitch: 0.5949, l_ankle_roll: 0.0398, r_hip_yaw: 0.088, r_hip_roll: 0.0682, r_hip_pitch: 1.2613, r_knee: 0.2406, r_ankle_pitch: -0.4413,
    r_ankle_roll: -0.0684}
- beat: 4.125
  pose: {head_pan: -0.0714, head_tilt: -0.0631, l_shoulder_pitch: 1.3975, l_shoulder_roll: 0.5247, l_elbow: 1.5081, r_shoulder_pitch: 1.5589, r_shoulder_roll: -0.1631, r_elbow: 2.0537, l_hip_yaw: 0.0305,
    l_hip_roll: -0.0256, l_hip_pitch: 1.1755, l_knee: 1.1926, l_ankle_pitch: 0.5956, l_ankle_roll: 0.0411, r_hip_yaw: 0.0897, r_hip_roll: 0.065, r_hip_pitch: 1.2624, r_knee: 0.2405, r_ankle_pitch: -0.4422,
    r_ankle_roll: -0.0671}
- beat: 4.25
  pose: {head_pan: -0.0723, head_tilt: -0.0624, l_shoulder_pitch: 1.3974, l_shoulder_roll: 0.5273, l_elbow: 1.5083, r_shoulder_pitch: 1.5622, r_shoulder_roll: -0.1622, r_elbow: 2.056, l_hip_yaw: 0.0335,
    l_hip_roll: -0.0311, l_hip_pitch: 1.1774, l_knee: 1.1944, l_ankle_pitch: 0.597, l_ankle_roll: 0.0434, r_hip_yaw: 0.0929, r_hip_roll: 0.0595, r_hip_pitch: 1.2649, r_knee: 0.2399, r_ankle_pitch: -0.4442,
    r_ankle_roll: -0.0649}
- beat: 4.375
  pose: {head_pan: -0.0725, head_tilt: -0.0622, l_shoulder_pitch: 1.402, l_shoulder_roll: 0.5281, l_elbow: 1.5085, r_shoulder_pitch: 1.5667, r_shoulder_roll: -0.1617, r_elbow: 2.058, l_hip_yaw: 0.038, l_hip_roll: -0.0391,
    l_hip_pitch: 1.1831, l_knee: 1.1986, l_ankle_pitch: 0.5989, l_ankle_roll: 0.0468, r_hip_yaw: 0.0978, r_hip_roll: 0.0514, r_hip_pitch: 1.2706, r_knee: 0.2385, r_ankle_pitch: -0.4483, r_ankle_roll: -0.0616}
- beat: 4.5
  pose: {head_pan: -0.0712, head_tilt: -0.0628, l_shoulder_pitch: 1.4103, l_shoulder_roll: 0.5262, l_elbow: 1.51, r_shoulder_pitch: 1.5696, r_shoulder_roll: -0.1608, r_elbow: 2.0563, l_hip_yaw: 0.0421,
    l_hip_roll: -0.0475, l_hip_pitch: 1.192, l_knee: 1.2041, l_ankle_pitch: 0.6006, l_ankle_roll: 0.0505, r_hip_yaw: 0.1024, r_hip_roll: 0.0428, r_hip_pitch: 1.2784, r_knee: 0.2363, r_ankle_pitch: -0.4536,
    r_ankle_roll: -0.058}
- beat: 4.625
  pose: {head_pan: -0.0696, head_tilt: -0.0636, l_shoulder_pitch: 1.4135, l_shoulder_roll: 0.5225, l_elbow: 1.5161, r_shoulder_pitch: 1.5717, r_shoulder_roll: -0.16, r_elbow: 2.055, l_hip_yaw: 0.0438, l_hip_roll: -0.0553,
    l_hip_pitch: 1.1995, l_knee: 1.207, l_ankle_pitch: 0.6009, l_ankle_roll: 0.0539, r_hip_yaw: 0.1045, r_hip_roll: 0.0348, r_hip_pitch: 1.2852, r_knee: 0.2344, r_ankle_pitch: -0.458, r_ankle_roll: -0.0547}
- beat: 4.75
  pose: {head_pan: -0.0686, head_tilt: -0.0651, l_shoulder_pitch: 1.4101, l_shoulder_roll: 0.516, l_elbow: 1.5233, r_shoulder_pitch: 1.5744, r_shoulder_roll: -0.1611, r_elbow: 2.0559, l_hip_yaw: 0.0432,
    l_hip_roll: -0.0614, l_hip_pitch: 1.2027, l_knee: 1.2064, l_ankle_pitch: 0.6, l_ankle_roll: 0.0566, r_hip_yaw: 0.1042, r_hip_roll: 0.0285, r_hip_pitch: 1.2889, r_knee: 0.2334, r_ankle_pitch: -0.4603,
    r_ankle_roll: -0.052}
- beat: 4.875
  pose: {head_pan: -0.0678, head_tilt: -0.0662, l_shoulder_pitch: 1.4042, l_shoulder_roll: 0.5107, l_elbow: 1.5281, r_shoulder_pitch: 1.5777, r_shoulder_roll: -0.1624, r_elbow: 2.0568, l_hip_yaw: 0.042,
    l_hip_roll: -0.0657, l_hip_pitch: 1.2022, l_knee: 1.204, l_ankle_pitch: 0.5988, l_ankle_roll: 0.0585, r_hip_yaw: 0.103, r_hip_roll: 0.0242, r_hip_pitch: 1.2899, r_knee: 0.2332, r_ankle_pitch: -0.4609,
    r_ankle_roll: -0.0501}
- beat: 5
  pose: {head_pan: -0.0673, head_tilt: -0.0667, l_shoulder_pitch: 1.3997, l_shoulder_roll: 0.5074, l_elbow: 1.5309, r_shoulder_pitch: 1.5802, r_shoulder_roll: -0.1633, r_elbow: 2.0577, l_hip_yaw: 0.0412,
    l_hip_roll: -0.0683, l_hip_pitch: 1.2011, l_knee: 1.2021, l_ankle_pitch: 0.5981, l_ankle_roll: 0.0596, r_hip_yaw: 0.1021, r_hip_roll: 0.0216, r_hip_pitch: 1.29, r_knee: 0.2333, r_ankle_pitch: -0.461,
    r_ankle_roll: -0.049}
- beat: 5.125
  pose: {head_pan: -0.0671, head_tilt: -0.067, l_shoulder_pitch: 1.3947, l_shoulder_roll: 0.5042, l_elbow: 1.5339, r_shoulder_pitch: 1.5826, r_shoulder_roll: -0.1642, r_elbow: 2.059, l_hip_yaw: 0.0403,
    l_hip_roll: -0.0705, l_hip_pitch: 1.1998, l_knee: 1.2001, l_ankle_pitch: 0.5973, l_ankle_roll: 0.0605, r_hip_yaw: 0.1013, r_hip_roll: 0.0193, r_hip_pitch: 1.2898, r_knee: 0.2334, r_ankle_pitch: -0.4609,
    r_ankle_roll: -0.048}
- beat: 5.25
  pose: {head_pan: -0.0672, head_tilt: -0.0673, l_shoulder_pitch: 1.3862, l_shoulder_roll: 0.4991, l_elbow: 1.5392, r_shoulder_pitch: 1.5863, r_shoulder_roll: -0.1659, r_elbow: 2.062, l_hip_yaw: 0.039,
    l_hip_roll: -0.0734, l_hip_pitch: 1.1975, l_knee: 1.1971, l_ankle_pitch: 0.5962, l_ankle_roll: 0.0618, r_hip_yaw: 0.0999, r_hip_roll: 0.0165, r_hip_pitch: 1.2892, r_knee: 0.2338, r_ankle_pitch: -0.4605,
    r_ankle_roll: -0.0467}
- beat: 5.375
  pose: {head_pan: -0.0694, head_tilt: -0.0674, l_shoulder_pitch: 1.3754, l_shoulder_roll: 0.4929, l_elbow: 1.5479, r_shoulder_pitch: 1.5894, r_shoulder_roll: -0.1687, r_elbow: 2.0675, l_hip_yaw: 0.0374,
    l_hip_roll: -0.0729, l_hip_pitch: 1.1968, l_knee: 1.1955, l_ankle_pitch: 0.5954, l_ankle_roll: 0.0617, r_hip_yaw: 0.0983, r_hip_roll: 0.017, r_hip_pitch: 1.2889, r_knee: 0.2342, r_ankle_pitch: -0.4597,
    r_ankle_roll: -0.0468}
- beat: 5.5
  pose: {head_pan: -0.0729, head_tilt: -0.0669, l_shoulder_pitch: 1.3724, l_shoulder_roll: 0.4897, l_elbow: 1.5527, r_shoulder_pitch: 1.5927, r_shoulder_roll: -0.1706, r_elbow: 2.0707, l_hip_yaw: 0.035,
    l_hip_roll: -0.0635, l_hip_pitch: 1.2006, l_knee: 1.198, l_ankle_pitch: 0.5947, l_ankle_roll: 0.0579, r_hip_yaw: 0.0961, r_hip_roll: 0.0264, r_hip_pitch: 1.289, r_knee: 0.234, r_ankle_pitch: -0.4588,
    r_ankle_roll: -0.0507}
- beat: 5.625
  pose: {head_pan: -0.0734, head_tilt: -0.0661, l_shoulder_pitch: 1.3744, l_shoulder_roll: 0.4937, l_elbow: 1.5475, r_shoulder_pitch: 1.5999, r_shoulder_roll: -0.1691, r_elbow: 2.0684, l_hip_yaw: 0.0293,
    l_hip_roll: -0.0522, l_hip_pitch: 1.2023, l_knee: 1.1971, l_ankle_pitch: 0.5919, l_ankle_roll: 0.0531, r_hip_yaw: 0.0904, r_hip_roll: 0.0378, r_hip_pitch: 1.2874, r_knee: 0.2341, r_ankle_pitch: -0.4567,
    r_ankle_roll: -0.0557}
- beat: 5.75
  pose: {head_pan: -0.0726, head_tilt: -0.0666, l_shoulder_pitch: 1.3705, l_shoulder_roll: 0.5043, l_elbow: 1.5437, r_shoulder_pitch: 1.601, r_shoulder_roll: -0.1654, r_elbow: 2.0658, l_hip_yaw: 0.0236,
    l_hip_roll: -0.0438, l_hip_pitch: 1.1992, l_knee: 1.1928, l_ankle_pitch: 0.5888, l_ankle_roll: 0.0492, r_hip_yaw: 0.0845, r_hip_roll: 0.0462, r_hip_pitch: 1.2837, r_knee: 0.235, r_ankle_pitch: -0.4534,
    r_ankle_roll: -0.0595}
- beat: 5.875
  pose: {head_pan: -0.072, head_tilt: -0.0675, l_shoulder_pitch: 1.3666, l_shoulder_roll: 0.5134, l_elbow: 1.5437, r_shoulder_pitch: 1.5985, r_shoulder_roll: -0.1639, r_elbow: 2.0653, l_hip_yaw: 0.0199,
    l_hip_roll: -0.0375, l_hip_pitch: 1.1966, l_knee: 1.19, l_ankle_pitch: 0.5869, l_ankle_roll: 0.0463, r_hip_yaw: 0.0807, r_hip_roll: 0.0526, r_hip_pitch: 1.2806, r_knee: 0.2358, r_ankle_pitch: -0.4508,
    r_ankle_roll: -0.0623}
- beat: 6
  pose: {head_pan: -0.0715, head_tilt: -0.0683, l_shoulder_pitch: 1.3633, l_shoulder_roll: 0.519, l_elbow: 1.5448, r_shoulder_pitch: 1.5963, r_shoulder_roll: -0.1637, r_elbow: 2.0653, l_hip_yaw: 0.0177,
    l_hip_roll: -0.0332, l_hip_pitch: 1.1947, l_knee: 1.1883, l_ankle_pitch: 0.5859, l_ankle_roll: 0.0444, r_hip_yaw: 0.0784, r_hip_roll: 0.0569, r_hip_pitch: 1.2784, r_knee: 0.2364, r_ankle_pitch: -0.449,
    r_ankle_roll: -0.0642}
- beat: 6.125
  pose: {head_pan: -0.0708, head_tilt: -0.0692, l_shoulder_pitch: 1.359, l_shoulder_roll: 0.5241, l_elbow: 1.5465, r_shoulder_pitch: 1.594, r_shoulder_roll: -0.164, r_elbow: 2.0652, l_hip_yaw: 0.0155, l_hip_roll: -0.0289,
    l_hip_pitch: 1.1924, l_knee: 1.1864, l_ankle_pitch: 0.5849, l_ankle_roll: 0.0425, r_hip_yaw: 0.076, r_hip_roll: 0.0612, r_hip_pitch: 1.276, r_knee: 0.237, r_ankle_pitch: -0.4471, r_ankle_roll: -0.066}
- beat: 6.25
  pose: {head_pan: -0.0692, head_tilt: -0.0714, l_shoulder_pitch: 1.3478, l_shoulder_roll: 0.5312, l_elbow: 1.5507, r_shoulder_pitch: 1.5901, r_shoulder_roll: -0.1656, r_elbow: 2.0646, l_hip_yaw: 0.0117,
    l_hip_roll: -0.022, l_hip_pitch: 1.1869, l_knee: 1.1824, l_ankle_pitch: 0.5832, l_ankle_roll: 0.0395, r_hip_yaw: 0.0718, r_hip_roll: 0.0682, r_hip_pitch: 1.2709, r_knee: 0.2383, r_ankle_pitch: -0.4433,
    r_ankle_roll: -0.069}
- beat: 6.375
  pose: {head_pan: -0.0659, head_tilt: -0.0765, l_shoulder_pitch: 1.3221, l_shoulder_roll: 0.5377, l_elbow: 1.5579, r_shoulder_pitch: 1.5842, r_shoulder_roll: -0.1696, r_elbow: 2.0634, l_hip_yaw: 0.006,
    l_hip_roll: -0.0118, l_hip_pitch: 1.1739, l_knee: 1.1743, l_ankle_pitch: 0.5811, l_ankle_roll: 0.035, r_hip_yaw: 0.0654, r_hip_roll: 0.0785, r_hip_pitch: 1.26, r_knee: 0.2413, r_ankle_pitch: -0.436,
    r_ankle_roll: -0.0731}
- beat: 6.5
  pose: {head_pan: -0.0622, head_tilt: -0.0834, l_shoulder_pitch: 1.2923, l_shoulder_roll: 0.5389, l_elbow: 1.5634, r_shoulder_pitch: 1.5764, r_shoulder_roll: -0.1741, r_elbow: 2.0666, l_hip_yaw: -0.0007,
    l_hip_roll: 0.0027, l_hip_pitch: 1.1569, l_knee: 1.1651, l_ankle_pitch: 0.5792, l_ankle_roll: 0.0289, r_hip_yaw: 0.0576, r_hip_roll: 0.0931, r_hip_pitch: 1.2454, r_knee: 0.2456, r_ankle_pitch: -0.426,
    r_ankle_roll: -0.0787}
- beat: 6.625
  pose: {head_pan: -0.0589, head_tilt: -0.0855, l_shoulder_pitch: 1.2724, l_shoulder_roll: 0.5325, l_elbow: 1.5687, r_shoulder_pitch: 1.5722, r_shoulder_roll: -0.1714, r_elbow: 2.072, l_hip_yaw: -0.0089,
    l_hip_roll: 0.0187, l_hip_pitch: 1.1493, l_knee: 1.1596, l_ankle_pitch: 0.5762, l_ankle_roll: 0.0221, r_hip_yaw: 0.0488, r_hip_roll: 0.109, r_hip_pitch: 1.2367, r_knee: 0.2481, r_ankle_pitch: -0.4188,
    r_ankle_roll: -0.0849}
- beat: 6.75
  pose: {head_pan: -0.056, head_tilt: -0.0845, l_shoulder_pitch: 1.2542, l_shoulder_roll: 0.5262, l_elbow: 1.5754, r_shoulder_pitch: 1.5715, r_shoulder_roll: -0.162, r_elbow: 2.0722, l_hip_yaw: -0.0159,
    l_hip_roll: 0.0319, l_hip_pitch: 1.15, l_knee: 1.1578, l_ankle_pitch: 0.5733, l_ankle_roll: 0.0165, r_hip_yaw: 0.0416, r_hip_roll: 0.1219, r_hip_pitch: 1.2341, r_knee: 0.2488, r_ankle_pitch: -0.4154,
    r_ankle_roll: -0.0901}
- beat: 6.875
  pose: {head_pan: -0.054, head_tilt: -0.0835, l_shoulder_pitch: 1.2406, l_shoulder_roll: 0.5246, l_elbow: 1.5798, r_shoulder_pitch: 1.5722, r_shoulder_roll: -0.1542, r_elbow: 2.0711, l_hip_yaw: -0.0198,
    l_hip_roll: 0.0413, l_hip_pitch: 1.1527, l_knee: 1.1582, l_ankle_pitch: 0.5718, l_ankle_roll: 0.0125, r_hip_yaw: 0.0377, r_hip_roll: 0.1309, r_hip_pitch: 1.2338, r_knee: 0.2487, r_ankle_pitch: -0.4138,
    r_ankle_roll: -0.0938}
- beat: 7
  pose: {head_pan: -0.0529, head_tilt: -0.0829, l_shoulder_pitch: 1.2323, l_shoulder_roll: 0.5252, l_elbow: 1.5821, r_shoulder_pitch: 1.5729, r_shoulder_roll: -0.1494, r_elbow: 2.0705, l_hip_yaw: -0.0218,
    l_hip_roll: 0.0473, l_hip_pitch: 1.155, l_knee: 1.1591, l_ankle_pitch: 0.5711, l_ankle_roll: 0.0099, r_hip_yaw: 0.0357, r_hip_roll: 0.1367, r_hip_pitch: 1.234, r_knee: 0.2485, r_ankle_pitch: -0.4131,
    r_ankle_roll: -0.0962}
- beat: 7.125
  pose: {head_pan: -0.0519, head_tilt: -0.0824, l_shoulder_pitch: 1.2239, l_shoulder_roll: 0.5265, l_elbow: 1.5841, r_shoulder_pitch: 1.5737, r_shoulder_roll: -0.1448, r_elbow: 2.0699, l_hip_yaw: -0.0236,
    l_hip_roll: 0.0536, l_hip_pitch: 1.1575, l_knee: 1.1602, l_ankle_pitch: 0.5705, l_ankle_roll: 0.0072, r_hip_yaw: 0.0339, r_hip_roll: 0.1428, r_hip_pitch: 1.2341, r_knee: 0.2482, r_ankle_pitch: -0.4124,
    r_ankle_roll: -0.0988}
- beat: 7.25
  pose: {head_pan: -0.0506, head_tilt: -0.0817, l_shoulder_pitch: 1.2101, l_shoulder_roll: 0.531, l_elbow: 1.5865, r_shoulder_pitch: 1.5749, r_shoulder_roll: -0.1381, r_elbow: 2.0697, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0654, l_hip_pitch: 1.1615, l_knee: 1.1627, l_ankle_pitch: 0.57, l_ankle_roll: 0.0021, r_hip_yaw: 0.0313, r_hip_roll: 0.1541, r_hip_pitch: 1.2339, r_knee: 0.2478, r_ankle_pitch: -0.411,
    r_ankle_roll: -0.1034}
- beat: 7.375
  pose: {head_pan: -0.0494, head_tilt: -0.081, l_shoulder_pitch: 1.1896, l_shoulder_roll: 0.5414, l_elbow: 1.5902, r_shoulder_pitch: 1.5751, r_shoulder_roll: -0.1299, r_elbow: 2.0708, l_hip_yaw: -0.0293,
    l_hip_roll: 0.0866, l_hip_pitch: 1.1662, l_knee: 1.1673, l_ankle_pitch: 0.5703, l_ankle_roll: -0.007, r_hip_yaw: 0.0279, r_hip_roll: 0.1745, r_hip_pitch: 1.2316, r_knee: 0.2474, r_ankle_pitch: -0.4076,
    r_ankle_roll: -0.1116}
- beat: 7.5
  pose: {head_pan: -0.0483, head_tilt: -0.08, l_shoulder_pitch: 1.169, l_shoulder_roll: 0.5549, l_elbow: 1.597, r_shoulder_pitch: 1.5726, r_shoulder_roll: -0.1231, r_elbow: 2.0721, l_hip_yaw: -0.0336, l_hip_roll: 0.1159,
    l_hip_pitch: 1.172, l_knee: 1.1731, l_ankle_pitch: 0.5706, l_ankle_roll: -0.0195, r_hip_yaw: 0.0231, r_hip_roll: 0.2025, r_hip_pitch: 1.2281, r_knee: 0.247, r_ankle_pitch: -0.4026, r_ankle_roll: -0.1227}
- beat: 7.625
  pose: {head_pan: -0.0478, head_tilt: -0.0811, l_shoulder_pitch: 1.1473, l_shoulder_roll: 0.5559, l_elbow: 1.6014, r_shoulder_pitch: 1.5682, r_shoulder_roll: -0.1194, r_elbow: 2.0646, l_hip_yaw: -0.041,
    l_hip_roll: 0.1395, l_hip_pitch: 1.1748, l_knee: 1.1738, l_ankle_pitch: 0.5685, l_ankle_roll: -0.0296, r_hip_yaw: 0.0152, r_hip_roll: 0.2249, r_hip_pitch: 1.2243, r_knee: 0.2469, r_ankle_pitch: -0.3977,
    r_ankle_roll: -0.1313}
- beat: 7.75
  pose: {head_pan: -0.0505, head_tilt: -0.0844, l_shoulder_pitch: 1.1183, l_shoulder_roll: 0.5459, l_elbow: 1.6052, r_shoulder_pitch: 1.5646, r_shoulder_roll: -0.1206, r_elbow: 2.0553, l_hip_yaw: -0.048,
    l_hip_roll: 0.1509, l_hip_pitch: 1.1694, l_knee: 1.169, l_ankle_pitch: 0.5662, l_ankle_roll: -0.0343, r_hip_yaw: 0.0075, r_hip_roll: 0.2356, r_hip_pitch: 1.218, r_knee: 0.2482, r_ankle_pitch: -0.3925,
    r_ankle_roll: -0.135}
- beat: 7.875
  pose: {head_pan: -0.0529, head_tilt: -0.0871, l_shoulder_pitch: 1.092, l_shoulder_roll: 0.5368, l_elbow: 1.6095, r_shoulder_pitch: 1.5636, r_shoulder_roll: -0.1239, r_elbow: 2.0517, l_hip_yaw: -0.0526,
    l_hip_roll: 0.1541, l_hip_pitch: 1.1614, l_knee: 1.1634, l_ankle_pitch: 0.5647, l_ankle_roll: -0.0354, r_hip_yaw: 0.0024, r_hip_roll: 0.2386, r_hip_pitch: 1.2119, r_knee: 0.2499, r_ankle_pitch: -0.3885,
    r_ankle_roll: -0.1357}
- beat: 8
  pose: {head_pan: -0.054, head_tilt: -0.0887, l_shoulder_pitch: 1.0747, l_shoulder_roll: 0.5315, l_elbow: 1.6126, r_shoulder_pitch: 1.5636, r_shoulder_roll: -0.1262, r_elbow: 2.0507, l_hip_yaw: -0.0552,
    l_hip_roll: 0.1547, l_hip_pitch: 1.1554, l_knee: 1.1593, l_ankle_pitch: 0.5639, l_ankle_roll: -0.0355, r_hip_yaw: -0.0006, r_hip_roll: 0.2392, r_hip_pitch: 1.2077, r_knee: 0.2512, r_ankle_pitch: -0.3858,
    r_ankle_roll: -0.1356}
- beat: 8.125
  pose: {head_pan: -0.0546, head_tilt: -0.0902, l_shoulder_pitch: 1.0565, l_shoulder_roll: 0.5268, l_elbow: 1.6162, r_shoulder_pitch: 1.5641, r_shoulder_roll: -0.1286, r_elbow: 2.0506, l_hip_yaw: -0.0578,
    l_hip_roll: 0.1542, l_hip_pitch: 1.1484, l_knee: 1.1547, l_ankle_pitch: 0.5631, l_ankle_roll: -0.0352, r_hip_yaw: -0.0035, r_hip_roll: 0.2388, r_hip_pitch: 1.2031, r_knee: 0.2527, r_ankle_pitch: -0.383,
    r_ankle_roll: -0.1351}
- beat: 8.25
  pose: {head_pan: -0.0545, head_tilt: -0.0929, l_shoulder_pitch: 1.0262, l_shoulder_roll: 0.5204, l_elbow: 1.6228, r_shoulder_pitch: 1.5657, r_shoulder_roll: -0.1318, r_elbow: 2.0512, l_hip_yaw: -0.0616,
    l_hip_roll: 0.1519, l_hip_pitch: 1.135, l_knee: 1.1464, l_ankle_pitch: 0.5621, l_ankle_roll: -0.034, r_hip_yaw: -0.0079, r_hip_roll: 0.2367, r_hip_pitch: 1.1948, r_knee: 0.2555, r_ankle_pitch: -0.3782,
    r_ankle_roll: -0.1338}
- beat: 8.375
  pose: {head_pan: -0.0526, head_tilt: -0.0973, l_shoulder_pitch: 0.9814, l_shoulder_roll: 0.5155, l_elbow: 1.6349, r_shoulder_pitch: 1.5689, r_shoulder_roll: -0.1341, r_elbow: 2.0529, l_hip_yaw: -0.0655,
    l_hip_roll: 0.1439, l_hip_pitch: 1.1112, l_knee: 1.1328, l_ankle_pitch: 0.5615, l_ankle_roll: -0.0304, r_hip_yaw: -0.0128, r_hip_roll: 0.2294, r_hip_pitch: 1.1809, r_knee: 0.2606, r_ankle_pitch: -0.3706,
    r_ankle_roll: -0.1303}
- beat: 8.5
  pose: {head_pan: -0.0504, head_tilt: -0.1008, l_shoulder_pitch: 0.9304, l_shoulder_roll: 0.5165, l_elbow: 1.6515, r_shoulder_pitch: 1.5756, r_shoulder_roll: -0.1358, r_elbow: 2.0555, l_hip_yaw: -0.0664,
    l_hip_roll: 0.1273, l_hip_pitch: 1.0818, l_knee: 1.1165, l_ankle_pitch: 0.5617, l_ankle_roll: -0.0233, r_hip_yaw: -0.0148, r_hip_roll: 0.2139, r_hip_pitch: 1.1656, r_knee: 0.2669, r_ankle_pitch: -0.3629,
    r_ankle_roll: -0.1238}
- beat: 8.625
  pose: {head_pan: -0.0521, head_tilt: -0.0987, l_shoulder_pitch: 0.8908, l_shoulder_roll: 0.5216, l_elbow: 1.6623, r_shoulder_pitch: 1.5828, r_shoulder_roll: -0.136, r_elbow: 2.0563, l_hip_yaw: -0.0625,
    l_hip_roll: 0.1058, l_hip_pitch: 1.0614, l_knee: 1.1048, l_ankle_pitch: 0.5625, l_ankle_roll: -0.0144, r_hip_yaw: -0.0112, r_hip_roll: 0.1937, r_hip_pitch: 1.1579, r_knee: 0.2711, r_ankle_pitch: -0.36,
    r_ankle_roll: -0.1158}
- beat: 8.75
  pose: {head_pan: -0.0547, head_tilt: -0.0954, l_shoulder_pitch: 0.8687, l_shoulder_roll: 0.5232, l_elbow: 1.6614, r_shoulder_pitch: 1.5857, r_shoulder_roll: -0.1339, r_elbow: 2.055, l_hip_yaw: -0.058,
    l_hip_roll: 0.0867, l_hip_pitch: 1.0511, l_knee: 1.0975, l_ankle_pitch: 0.5627, l_ankle_roll: -0.0065, r_hip_yaw: -0.0067, r_hip_roll: 0.1755, r_hip_pitch: 1.1565, r_knee: 0.2729, r_ankle_pitch: -0.3606,
    r_ankle_roll: -0.1088}
- beat: 8.875
  pose: {head_pan: -0.0559, head_tilt: -0.0943, l_shoulder_pitch: 0.857, l_shoulder_roll: 0.5217, l_elbow: 1.658, r_shoulder_pitch: 1.5847, r_shoulder_roll: -0.1313, r_elbow: 2.0541, l_hip_yaw: -0.0547,
    l_hip_roll: 0.0737, l_hip_pitch: 1.0449, l_knee: 1.0929, l_ankle_pitch: 0.5628, l_ankle_roll: -0.0012, r_hip_yaw: -0.0034, r_hip_roll: 0.1632, r_hip_pitch: 1.1561, r_knee: 0.2739, r_ankle_pitch: -0.3614,
    r_ankle_roll: -0.1041}
- beat: 9
  pose: {head_pan: -0.0563, head_tilt: -0.0941, l_shoulder_pitch: 0.8503, l_shoulder_roll: 0.5201, l_elbow: 1.6559, r_shoulder_pitch: 1.5833, r_shoulder_roll: -0.1296, r_elbow: 2.0538, l_hip_yaw: -0.0525,
    l_hip_roll: 0.066, l_hip_pitch: 1.0409, l_knee: 1.0901, l_ankle_pitch: 0.5629, l_ankle_roll: 0.0019, r_hip_yaw: -0.0013, r_hip_roll: 0.1558, r_hip_pitch: 1.1557, r_knee: 0.2745, r_ankle_pitch: -0.3618,
    r_ankle_roll: -0.1013}
- beat: 9.125
  pose: {head_pan: -0.0567, head_tilt: -0.0942, l_shoulder_pitch: 0.8436, l_shoulder_roll: 0.518, l_elbow: 1.6548, r_shoulder_pitch: 1.5817, r_shoulder_roll: -0.1279, r_elbow: 2.0539, l_hip_yaw: -0.05,
    l_hip_roll: 0.0584, l_hip_pitch: 1.0367, l_knee: 1.0875, l_ankle_pitch: 0.5633, l_ankle_roll: 0.005, r_hip_yaw: 0.0012, r_hip_roll: 0.1485, r_hip_pitch: 1.1551, r_knee: 0.2752, r_ankle_pitch: -0.3621,
    r_ankle_roll: -0.0984}
- beat: 9.25
  pose: {head_pan: -0.0572, head_tilt: -0.0947, l_shoulder_pitch: 0.8324, l_shoulder_roll: 0.5142, l_elbow: 1.6544, r_shoulder_pitch: 1.5795, r_shoulder_roll: -0.1254, r_elbow: 2.055, l_hip_yaw: -0.0452,
    l_hip_roll: 0.0462, l_hip_pitch: 1.0298, l_knee: 1.0839, l_ankle_pitch: 0.5645, l_ankle_roll: 0.0101, r_hip_yaw: 0.006, r_hip_roll: 0.1367, r_hip_pitch: 1.154, r_knee: 0.2763, r_ankle_pitch: -0.3626,
    r_ankle_roll: -0.0938}
- beat: 9.375
  pose: {head_pan: -0.0582, head_tilt: -0.096, l_shoulder_pitch: 0.8194, l_shoulder_roll: 0.5094, l_elbow: 1.6572, r_shoulder_pitch: 1.5781, r_shoulder_roll: -0.1242, r_elbow: 2.0582, l_hip_yaw: -0.0361,
    l_hip_roll: 0.0304, l_hip_pitch: 1.0228, l_knee: 1.0821, l_ankle_pitch: 0.5676, l_ankle_roll: 0.0166, r_hip_yaw: 0.015, r_hip_roll: 0.1216, r_hip_pitch: 1.1536, r_knee: 0.2772, r_ankle_pitch: -0.3643,
    r_ankle_roll: -0.0878}
- beat: 9.5
  pose: {head_pan: -0.0591, head_tilt: -0.0979, l_shoulder_pitch: 0.8175, l_shoulder_roll: 0.5092, l_elbow: 1.6604, r_shoulder_pitch: 1.575, r_shoulder_roll: -0.127, r_elbow: 2.061, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0194, l_hip_pitch: 1.0243, l_knee: 1.0871, l_ankle_pitch: 0.5723, l_ankle_roll: 0.0213, r_hip_yaw: 0.026, r_hip_roll: 0.1109, r_hip_pitch: 1.1573, r_knee: 0.2762, r_ankle_pitch: -0.3683,
    r_ankle_roll: -0.0836}
- beat: 9.625
  pose: {head_pan: -0.0585, head_tilt: -0.0987, l_shoulder_pitch: 0.8256, l_shoulder_roll: 0.5143, l_elbow: 1.6635, r_shoulder_pitch: 1.5704, r_shoulder_roll: -0.129, r_elbow: 2.0612, l_hip_yaw: -0.018,
    l_hip_roll: 0.0154, l_hip_pitch: 1.0362, l_knee: 1.0968, l_ankle_pitch: 0.5757, l_ankle_roll: 0.0231, r_hip_yaw: 0.0341, r_hip_roll: 0.1069, r_hip_pitch: 1.1659, r_knee: 0.2732, r_ankle_pitch: -0.3744,
    r_ankle_roll: -0.0822}
- beat: 9.75
  pose: {head_pan: -0.0586, head_tilt: -0.0995, l_shoulder_pitch: 0.834, l_shoulder_roll: 0.5177, l_elbow: 1.6671, r_shoulder_pitch: 1.5715, r_shoulder_roll: -0.1307, r_elbow: 2.0619, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0149, l_hip_pitch: 1.0508, l_knee: 1.1061, l_ankle_pitch: 0.5774, l_ankle_roll: 0.0234, r_hip_yaw: 0.0386, r_hip_roll: 0.1063, r_hip_pitch: 1.1754, r_knee: 0.2698, r_ankle_pitch: -0.3803,
    r_ankle_roll: -0.0821}
- beat: 9.875
  pose: {head_pan: -0.0589, head_tilt: -0.1003, l_shoulder_pitch: 0.8399, l_shoulder_roll: 0.5189, l_elbow: 1.6686, r_shoulder_pitch: 1.5742, r_shoulder_roll: -0.1323, r_elbow: 2.0619, l_hip_yaw: -0.0127,
    l_hip_roll: 0.0153, l_hip_pitch: 1.0608, l_knee: 1.1119, l_ankle_pitch: 0.578, l_ankle_roll: 0.0233, r_hip_yaw: 0.0407, r_hip_roll: 0.1066, r_hip_pitch: 1.1818, r_knee: 0.2675, r_ankle_pitch: -0.3841,
    r_ankle_roll: -0.0824}
- beat: 10
  pose: {head_pan: -0.059, head_tilt: -0.1006, l_shoulder_pitch: 0.8432, l_shoulder_roll: 0.5193, l_elbow: 1.6692, r_shoulder_pitch: 1.5763, r_shoulder_roll: -0.1334, r_elbow: 2.0617, l_hip_yaw: -0.012,
    l_hip_roll: 0.0154, l_hip_pitch: 1.0665, l_knee: 1.115, l_ankle_pitch: 0.5782, l_ankle_roll: 0.0233, r_hip_yaw: 0.0416, r_hip_roll: 0.1066, r_hip_pitch: 1.1854, r_knee: 0.2662, r_ankle_pitch: -0.3863,
    r_ankle_roll: -0.0824}
- beat: 10.125
  pose: {head_pan: -0.059, head_tilt: -0.1008, l_shoulder_pitch: 0.8462, l_shoulder_roll: 0.5197, l_elbow: 1.6698, r_shoulder_pitch: 1.5785, r_shoulder_roll: -0.1346, r_elbow: 2.0615, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0153, l_hip_pitch: 1.072, l_knee: 1.1177, l_ankle_pitch: 0.5782, l_ankle_roll: 0.0234, r_hip_yaw: 0.0424, r_hip_roll: 0.1064, r_hip_pitch: 1.189, r_knee: 0.2649, r_ankle_pitch: -0.3884,
    r_ankle_roll: -0.0824}
- beat: 10.25
  pose: {head_pan: -0.0589, head_tilt: -0.1006, l_shoulder_pitch: 0.8504, l_shoulder_roll: 0.5202, l_elbow: 1.6712, r_shoulder_pitch: 1.5827, r_shoulder_roll: -0.1368, r_elbow: 2.0615, l_hip_yaw: -0.0112,
    l_hip_roll: 0.0141, l_hip_pitch: 1.0805, l_knee: 1.1213, l_ankle_pitch: 0.5778, l_ankle_roll: 0.024, r_hip_yaw: 0.0432, r_hip_roll: 0.1051, r_hip_pitch: 1.195, r_knee: 0.2629, r_ankle_pitch: -0.3918,
    r_ankle_roll: -0.082}
- beat: 10.375
  pose: {head_pan: -0.059, head_tilt: -0.0994, l_shoulder_pitch: 0.8557, l_shoulder_roll: 0.521, l_elbow: 1.6743, r_shoulder_pitch: 1.5891, r_shoulder_roll: -0.1398, r_elbow: 2.0623, l_hip_yaw: -0.011,
    l_hip_roll: 0.0087, l_hip_pitch: 1.093, l_knee: 1.1251, l_ankle_pitch: 0.5765, l_ankle_roll: 0.0262, r_hip_yaw: 0.0442, r_hip_roll: 0.0996, r_hip_pitch: 1.2049, r_knee: 0.2599, r_ankle_pitch: -0.3975,
    r_ankle_roll: -0.08}
- beat: 10.5
  pose: {head_pan: -0.0597, head_tilt: -0.0992, l_shoulder_pitch: 0.8646, l_shoulder_roll: 0.5217, l_elbow: 1.6776, r_shoulder_pitch: 1.5926, r_shoulder_roll: -0.1417, r_elbow: 2.0628, l_hip_yaw: -0.0098,
    l_hip_roll: -0.0041, l_hip_pitch: 1.1071, l_knee: 1.1279, l_ankle_pitch: 0.5746, l_ankle_roll: 0.0315, r_hip_yaw: 0.0465, r_hip_roll: 0.0866, r_hip_pitch: 1.218, r_knee: 0.2563, r_ankle_pitch: -0.4055,
    r_ankle_roll: -0.0751}
- beat: 10.625
  pose: {head_pan: -0.0605, head_tilt: -0.1005, l_shoulder_pitch: 0.8814, l_shoulder_roll: 0.5176, l_elbow: 1.6794, r_shoulder_pitch: 1.5914, r_shoulder_roll: -0.1458, r_elbow: 2.0642, l_hip_yaw: -0.0081,
    l_hip_roll: -0.0197, l_hip_pitch: 1.1183, l_knee: 1.1293, l_ankle_pitch: 0.573, l_ankle_roll: 0.038, r_hip_yaw: 0.049, r_hip_roll: 0.0708, r_hip_pitch: 1.2298, r_knee: 0.2533, r_ankle_pitch: -0.4131,
    r_ankle_roll: -0.069}
- beat: 10.75
  pose: {head_pan: -0.061, head_tilt: -0.1003, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.5118, l_elbow: 1.6826, r_shoulder_pitch: 1.5907, r_shoulder_roll: -0.1492, r_elbow: 2.065, l_hip_yaw: -0.0073, l_hip_roll: -0.0301,
    l_hip_pitch: 1.1249, l_knee: 1.1299, l_ankle_pitch: 0.5718, l_ankle_roll: 0.0424, r_hip_yaw: 0.0503, r_hip_roll: 0.0603, r_hip_pitch: 1.2371, r_knee: 0.2514, r_ankle_pitch: -0.4179, r_ankle_roll: -0.0648}
- beat: 10.875
  pose: {head_pan: -0.0609, head_tilt: -0.0997, l_shoulder_pitch: 0.9101, l_shoulder_roll: 0.5076, l_elbow: 1.686, r_shoulder_pitch: 1.5912, r_shoulder_roll: -0.1497, r_elbow: 2.0644, l_hip_yaw: -0.0071,
    l_hip_roll: -0.0363, l_hip_pitch: 1.1259, l_knee: 1.1286, l_ankle_pitch: 0.5711, l_ankle_roll: 0.045, r_hip_yaw: 0.0507, r_hip_roll: 0.0541, r_hip_pitch: 1.2394, r_knee: 0.2509, r_ankle_pitch: -0.4196,
    r_ankle_roll: -0.0622}
- beat: 11
  pose: {head_pan: -0.0606, head_tilt: -0.0995, l_shoulder_pitch: 0.9137, l_shoulder_roll: 0.5052, l_elbow: 1.6885, r_shoulder_pitch: 1.5915, r_shoulder_roll: -0.1493, r_elbow: 2.0635, l_hip_yaw: -0.0069,
    l_hip_roll: -0.0402, l_hip_pitch: 1.1239, l_knee: 1.1266, l_ankle_pitch: 0.5707, l_ankle_roll: 0.0466, r_hip_yaw: 0.0508, r_hip_roll: 0.0502, r_hip_pitch: 1.2392, r_knee: 0.251, r_ankle_pitch: -0.4198,
    r_ankle_roll: -0.0607}
- beat: 11.125
  pose: {head_pan: -0.0601, head_tilt: -0.0994, l_shoulder_pitch: 0.9158, l_shoulder_roll: 0.5031, l_elbow: 1.6911, r_shoulder_pitch: 1.5915, r_shoulder_roll: -0.1486, r_elbow: 2.0624, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0441, l_hip_pitch: 1.1203, l_knee: 1.1238, l_ankle_pitch: 0.5703, l_ankle_roll: 0.0482, r_hip_yaw: 0.051, r_hip_roll: 0.0463, r_hip_pitch: 1.2379, r_knee: 0.2515, r_ankle_pitch: -0.4195,
    r_ankle_roll: -0.059}
- beat: 11.25
  pose: {head_pan: -0.059, head_tilt: -0.0993, l_shoulder_pitch: 0.9136, l_shoulder_roll: 0.501, l_elbow: 1.6957, r_shoulder_pitch: 1.5896, r_shoulder_roll: -0.1467, r_elbow: 2.06, l_hip_yaw: -0.0052, l_hip_roll: -0.0508,
    l_hip_pitch: 1.108, l_knee: 1.1168, l_ankle_pitch: 0.5704, l_ankle_roll: 0.0507, r_hip_yaw: 0.0518, r_hip_roll: 0.0398, r_hip_pitch: 1.2317, r_knee: 0.2537, r_ankle_pitch: -0.4167, r_ankle_roll: -0.0563}
- beat: 11.375
  pose: {head_pan: -0.0567, head_tilt: -0.0982, l_shoulder_pitch: 0.8981, l_shoulder_roll: 0.4986, l_elbow: 1.7021, r_shoulder_pitch: 1.5821, r_shoulder_roll: -0.144, r_elbow: 2.0552, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0609, l_hip_pitch: 1.0745, l_knee: 1.1007, l_ankle_pitch: 0.5722, l_ankle_roll: 0.0545, r_hip_yaw: 0.0551, r_hip_roll: 0.0302, r_hip_pitch: 1.2126, r_knee: 0.2602, r_ankle_pitch: -0.4072,
    r_ankle_roll: -0.052}
- beat: 11.5
  pose: {head_pan: -0.053, head_tilt: -0.0944, l_shoulder_pitch: 0.8498, l_shoulder_roll: 0.4867, l_elbow: 1.7131, r_shoulder_pitch: 1.5677, r_shoulder_roll: -0.1469, r_elbow: 2.0492, l_hip_yaw: 0.011,
    l_hip_roll: -0.0756, l_hip_pitch: 1.0065, l_knee: 1.0691, l_ankle_pitch: 0.5763, l_ankle_roll: 0.0599, r_hip_yaw: 0.0628, r_hip_roll: 0.0162, r_hip_pitch: 1.1732, r_knee: 0.2747, r_ankle_pitch: -0.3863,
    r_ankle_roll: -0.0455}
- beat: 11.625
  pose: {head_pan: -0.0511, head_tilt: -0.0921, l_shoulder_pitch: 0.7772, l_shoulder_roll: 0.4746, l_elbow: 1.7234, r_shoulder_pitch: 1.5406, r_shoulder_roll: -0.1622, r_elbow: 2.0447, l_hip_yaw: 0.0226,
    l_hip_roll: -0.0916, l_hip_pitch: 0.9228, l_knee: 1.0265, l_ankle_pitch: 0.5785, l_ankle_roll: 0.0657, r_hip_yaw: 0.0701, r_hip_roll: 0.0009, r_hip_pitch: 1.126, r_knee: 0.2943, r_ankle_pitch: -0.3589,
    r_ankle_roll: -0.0384}
- beat: 11.75
  pose: {head_pan: -0.051, head_tilt: -0.0909, l_shoulder_pitch: 0.7279, l_shoulder_roll: 0.4704, l_elbow: 1.7176, r_shoulder_pitch: 1.5079, r_shoulder_roll: -0.1815, r_elbow: 2.043, l_hip_yaw: 0.0275,
    l_hip_roll: -0.1012, l_hip_pitch: 0.8566, l_knee: 0.9894, l_ankle_pitch: 0.5772, l_ankle_roll: 0.0689, r_hip_yaw: 0.0717, r_hip_roll: -0.0082, r_hip_pitch: 1.089, r_knee: 0.3115, r_ankle_pitch: -0.3355,
    r_ankle_roll: -0.0341}
- beat: 11.875
  pose: {head_pan: -0.0512, head_tilt: -0.0901, l_shoulder_pitch: 0.7094, l_shoulder_roll: 0.4668, l_elbow: 1.7077, r_shoulder_pitch: 1.4862, r_shoulder_roll: -0.193, r_elbow: 2.0434, l_hip_yaw: 0.0287,
    l_hip_roll: -0.1045, l_hip_pitch: 0.8185, l_knee: 0.9677, l_ankle_pitch: 0.5757, l_ankle_roll: 0.0698, r_hip_yaw: 0.0711, r_hip_roll: -0.0112, r_hip_pitch: 1.0674, r_knee: 0.3222, r_ankle_pitch: -0.3212,
    r_ankle_roll: -0.0327}
- beat: 12
  pose: {head_pan: -0.0514, head_tilt: -0.0898, l_shoulder_pitch: 0.7042, l_shoulder_roll: 0.4634, l_elbow: 1.7005, r_shoulder_pitch: 1.4748, r_shoulder_roll: -0.1985, r_elbow: 2.044, l_hip_yaw: 0.0291,
    l_hip_roll: -0.1054, l_hip_pitch: 0.7978, l_knee: 0.9563, l_ankle_pitch: 0.5749, l_ankle_roll: 0.07, r_hip_yaw: 0.0704, r_hip_roll: -0.0119, r_hip_pitch: 1.0554, r_knee: 0.3282, r_ankle_pitch: -0.3132,
    r_ankle_roll: -0.0322}
- beat: 12.125
  pose: {head_pan: -0.0516, head_tilt: -0.0897, l_shoulder_pitch: 0.7034, l_shoulder_roll: 0.4588, l_elbow: 1.6926, r_shoulder_pitch: 1.4653, r_shoulder_roll: -0.2027, r_elbow: 2.0444, l_hip_yaw: 0.0294,
    l_hip_roll: -0.1056, l_hip_pitch: 0.7785, l_knee: 0.946, l_ankle_pitch: 0.5743, l_ankle_roll: 0.07, r_hip_yaw: 0.0697, r_hip_roll: -0.0118, r_hip_pitch: 1.044, r_knee: 0.3339, r_ankle_pitch: -0.3055,
    r_ankle_roll: -0.032}
- beat: 12.25
  pose: {head_pan: -0.0522, head_tilt: -0.0901, l_shoulder_pitch: 0.7132, l_shoulder_roll: 0.4484, l_elbow: 1.6795, r_shoulder_pitch: 1.4562, r_shoulder_roll: -0.2057, r_elbow: 2.0441, l_hip_yaw: 0.0303,
    l_hip_roll: -0.1042, l_hip_pitch: 0.7496, l_knee: 0.9319, l_ankle_pitch: 0.5742, l_ankle_roll: 0.0693, r_hip_yaw: 0.0691, r_hip_roll: -0.0101, r_hip_pitch: 1.0262, r_knee: 0.3428, r_ankle_pitch: -0.2938,
    r_ankle_roll: -0.0324}
- beat: 12.375
  pose: {head_pan: -0.0534, head_tilt: -0.0915, l_shoulder_pitch: 0.7464, l_shoulder_roll: 0.4325, l_elbow: 1.6656, r_shoulder_pitch: 1.4571, r_shoulder_roll: -0.2037, r_elbow: 2.0418, l_hip_yaw: 0.0327,
    l_hip_roll: -0.0985, l_hip_pitch: 0.7096, l_knee: 0.9161, l_ankle_pitch: 0.5761, l_ankle_roll: 0.0671, r_hip_yaw: 0.0694, r_hip_roll: -0.0039, r_hip_pitch: 1.0003, r_knee: 0.3555, r_ankle_pitch: -0.277,
    r_ankle_roll: -0.0344}
- beat: 12.5
  pose: {head_pan: -0.0544, head_tilt: -0.0926, l_shoulder_pitch: 0.7981, l_shoulder_roll: 0.4271, l_elbow: 1.6619, r_shoulder_pitch: 1.4694, r_shoulder_roll: -0.1995, r_elbow: 2.0418, l_hip_yaw: 0.0345,
    l_hip_roll: -0.0892, l_hip_pitch: 0.6598, l_knee: 0.8972, l_ankle_pitch: 0.5789, l_ankle_roll: 0.0634, r_hip_yaw: 0.0683, r_hip_roll: 0.0062, r_hip_pitch: 0.9675, r_knee: 0.3722, r_ankle_pitch: -0.2551,
    r_ankle_roll: -0.0379}
- beat: 12.625
  pose: {head_pan: -0.0532, head_tilt: -0.093, l_shoulder_pitch: 0.8381, l_shoulder_roll: 0.4427, l_elbow: 1.6583, r_shoulder_pitch: 1.4682, r_shoulder_roll: -0.1961, r_elbow: 2.0448, l_hip_yaw: 0.033,
    l_hip_roll: -0.0819, l_hip_pitch: 0.6002, l_knee: 0.8698, l_ankle_pitch: 0.5793, l_ankle_roll: 0.06, r_hip_yaw: 0.0637, r_hip_roll: 0.0142, r_hip_pitch: 0.9308, r_knee: 0.3943, r_ankle_pitch: -0.2277,
    r_ankle_roll: -0.0409}
- beat: 12.75
  pose: {head_pan: -0.0513, head_tilt: -0.0954, l_shoulder_pitch: 0.8475, l_shoulder_roll: 0.4596, l_elbow: 1.6447, r_shoulder_pitch: 1.4529, r_shoulder_roll: -0.1961, r_elbow: 2.046, l_hip_yaw: 0.0326,
    l_hip_roll: -0.0792, l_hip_pitch: 0.5413, l_knee: 0.8407, l_ankle_pitch: 0.5789, l_ankle_roll: 0.0583, r_hip_yaw: 0.0603, r_hip_roll: 0.0174, r_hip_pitch: 0.8972, r_knee: 0.4181, r_ankle_pitch: -0.2005,
    r_ankle_roll: -0.0422}
- beat: 12.875
  pose: {head_pan: -0.0504, head_tilt: -0.0991, l_shoulder_pitch: 0.8429, l_shoulder_roll: 0.4671, l_elbow: 1.627, r_shoulder_pitch: 1.439, r_shoulder_roll: -0.2026, r_elbow: 2.0473, l_hip_yaw: 0.0328,
    l_hip_roll: -0.0787, l_hip_pitch: 0.4992, l_knee: 0.8197, l_ankle_pitch: 0.5786, l_ankle_roll: 0.0578, r_hip_yaw: 0.0583, r_hip_roll: 0.0182, r_hip_pitch: 0.8743, r_knee: 0.4363, r_ankle_pitch: -0.1806,
    r_ankle_roll: -0.0425}
- beat: 13
  pose: {head_pan: -0.0499, head_tilt: -0.102, l_shoulder_pitch: 0.8381, l_shoulder_roll: 0.4699, l_elbow: 1.6135, r_shoulder_pitch: 1.4299, r_shoulder_roll: -0.2093, r_elbow: 2.0485, l_hip_yaw: 0.0326,
    l_hip_roll: -0.0787, l_hip_pitch: 0.4735, l_knee: 0.8068, l_ankle_pitch: 0.5784, l_ankle_roll: 0.0576, r_hip_yaw: 0.0569, r_hip_roll: 0.0184, r_hip_pitch: 0.8606, r_knee: 0.4479, r_ankle_pitch: -0.1683,
    r_ankle_roll: -0.0425}
- beat: 13.125
  pose: {head_pan: -0.0493, head_tilt: -0.1054, l_shoulder_pitch: 0.8311, l_shoulder_roll: 0.4695, l_elbow: 1.5972, r_shoulder_pitch: 1.4191, r_shoulder_roll: -0.2196, r_elbow: 2.0506, l_hip_yaw: 0.0317,
    l_hip_roll: -0.0791, l_hip_pitch: 0.448, l_knee: 0.7937, l_ankle_pitch: 0.5779, l_ankle_roll: 0.0577, r_hip_yaw: 0.0547, r_hip_roll: 0.0182, r_hip_pitch: 0.8473, r_knee: 0.4603, r_ankle_pitch: -0.1554,
    r_ankle_roll: -0.0423}
- beat: 13.25
  pose: {head_pan: -0.0478, head_tilt: -0.1107, l_shoulder_pitch: 0.8154, l_shoulder_roll: 0.4636, l_elbow: 1.5694, r_shoulder_pitch: 1.3987, r_shoulder_roll: -0.2402, r_elbow: 2.0548, l_hip_yaw: 0.0286,
    l_hip_roll: -0.0811, l_hip_pitch: 0.4065, l_knee: 0.7713, l_ankle_pitch: 0.5762, l_ankle_roll: 0.0584, r_hip_yaw: 0.0495, r_hip_roll: 0.0165, r_hip_pitch: 0.8264, r_knee: 0.4818, r_ankle_pitch: -0.1337,
    r_ankle_roll: -0.0414}
- beat: 13.375
  pose: {head_pan: -0.0431, head_tilt: -0.115, l_shoulder_pitch: 0.7789, l_shoulder_roll: 0.4368, l_elbow: 1.537, r_shoulder_pitch: 1.3625, r_shoulder_roll: -0.2733, r_elbow: 2.061, l_hip_yaw: 0.0193, l_hip_roll: -0.0885,
    l_hip_pitch: 0.3502, l_knee: 0.7372, l_ankle_pitch: 0.5709, l_ankle_roll: 0.0612, r_hip_yaw: 0.0375, r_hip_roll: 0.0093, r_hip_pitch: 0.8006, r_knee: 0.5157, r_ankle_pitch: -0.1016, r_ankle_roll: -0.0383}
- beat: 13.5
  pose: {head_pan: -0.0376, head_tilt: -0.1137, l_shoulder_pitch: 0.7346, l_shoulder_roll: 0.3854, l_elbow: 1.5187, r_shoulder_pitch: 1.3235, r_shoulder_roll: -0.2957, r_elbow: 2.0581, l_hip_yaw: 0.0013,
    l_hip_roll: -0.0979, l_hip_pitch: 0.2967, l_knee: 0.7031, l_ankle_pitch: 0.5636, l_ankle_roll: 0.0649, r_hip_yaw: 0.0168, r_hip_roll: 0.0001, r_hip_pitch: 0.7767, r_knee: 0.5538, r_ankle_pitch: -0.0665,
    r_ankle_roll: -0.0343}
- beat: 13.625
  pose: {head_pan: -0.0386, head_tilt: -0.1122, l_shoulder_pitch: 0.7203, l_shoulder_roll: 0.3506, l_elbow: 1.5142, r_shoulder_pitch: 1.31, r_shoulder_roll: -0.2881, r_elbow: 2.0463, l_hip_yaw: -0.0199,
    l_hip_roll: -0.0951, l_hip_pitch: 0.2606, l_knee: 0.687, l_ankle_pitch: 0.5618, l_ankle_roll: 0.0638, r_hip_yaw: -0.0065, r_hip_roll: 0.0031, r_hip_pitch: 0.7541, r_knee: 0.5802, r_ankle_pitch: -0.0389,
    r_ankle_roll: -0.0353}
- beat: 13.75
  pose: {head_pan: -0.0407, head_tilt: -0.1145, l_shoulder_pitch: 0.7277, l_shoulder_roll: 0.3515, l_elbow: 1.5112, r_shoulder_pitch: 1.3136, r_shoulder_roll: -0.2753, r_elbow: 2.043, l_hip_yaw: -0.036,
    l_hip_roll: -0.0826, l_hip_pitch: 0.2395, l_knee: 0.6856, l_ankle_pitch: 0.5657, l_ankle_roll: 0.0589, r_hip_yaw: -0.0242, r_hip_roll: 0.0158, r_hip_pitch: 0.7336, r_knee: 0.5928, r_ankle_pitch: -0.0216,
    r_ankle_roll: -0.0402}
- beat: 13.875
  pose: {head_pan: -0.041, head_tilt: -0.1163, l_shoulder_pitch: 0.7383, l_shoulder_roll: 0.3647, l_elbow: 1.506, r_shoulder_pitch: 1.3186, r_shoulder_roll: -0.2706, r_elbow: 2.0454, l_hip_yaw: -0.0457,
    l_hip_roll: -0.0718, l_hip_pitch: 0.2274, l_knee: 0.6876, l_ankle_pitch: 0.5699, l_ankle_roll: 0.0546, r_hip_yaw: -0.0349, r_hip_roll: 0.0267, r_hip_pitch: 0.7195, r_knee: 0.5985, r_ankle_pitch: -0.0116,
    r_ankle_roll: -0.0444}
- beat: 14
  pose: {head_pan: -0.0409, head_tilt: -0.1167, l_shoulder_pitch: 0.7463, l_shoulder_roll: 0.3756, l_elbow: 1.5019, r_shoulder_pitch: 1.3217, r_shoulder_roll: -0.2693, r_elbow: 2.0478, l_hip_yaw: -0.0512,
    l_hip_roll: -0.0649, l_hip_pitch: 0.2207, l_knee: 0.6894, l_ankle_pitch: 0.5726, l_ankle_roll: 0.0519, r_hip_yaw: -0.0409, r_hip_roll: 0.0335, r_hip_pitch: 0.7111, r_knee: 0.6012, r_ankle_pitch: -0.0062,
    r_ankle_roll: -0.0471}
- beat: 14.125
  pose: {head_pan: -0.0407, head_tilt: -0.1164, l_shoulder_pitch: 0.7552, l_shoulder_roll: 0.3875, l_elbow: 1.4977, r_shoulder_pitch: 1.3245, r_shoulder_roll: -0.2688, r_elbow: 2.0505, l_hip_yaw: -0.0562,
    l_hip_roll: -0.058, l_hip_pitch: 0.2149, l_knee: 0.6916, l_ankle_pitch: 0.5755, l_ankle_roll: 0.0491, r_hip_yaw: -0.0464, r_hip_roll: 0.0404, r_hip_pitch: 0.7032, r_knee: 0.6032, r_ankle_pitch: -0.0014,
    r_ankle_roll: -0.0498}
- beat: 14.25
  pose: {head_pan: -0.0403, head_tilt: -0.1144, l_shoulder_pitch: 0.7706, l_shoulder_roll: 0.4077, l_elbow: 1.491, r_shoulder_pitch: 1.3281, r_shoulder_roll: -0.269, r_elbow: 2.0546, l_hip_yaw: -0.0638,
    l_hip_roll: -0.0464, l_hip_pitch: 0.2068, l_knee: 0.696, l_ankle_pitch: 0.5803, l_ankle_roll: 0.0445, r_hip_yaw: -0.0548, r_hip_roll: 0.052, r_hip_pitch: 0.691, r_knee: 0.6052, r_ankle_pitch: 0.0053,
    r_ankle_roll: -0.0542}
- beat: 14.375
  pose: {head_pan: -0.0401, head_tilt: -0.108, l_shoulder_pitch: 0.7912, l_shoulder_roll: 0.4305, l_elbow: 1.4852, r_shoulder_pitch: 1.3307, r_shoulder_roll: -0.2694, r_elbow: 2.0577, l_hip_yaw: -0.0737,
    l_hip_roll: -0.0295, l_hip_pitch: 0.1992, l_knee: 0.704, l_ankle_pitch: 0.5871, l_ankle_roll: 0.038, r_hip_yaw: -0.0656, r_hip_roll: 0.0686, r_hip_pitch: 0.6754, r_knee: 0.605, r_ankle_pitch: 0.012,
    r_ankle_roll: -0.0605}
- beat: 14.5
  pose: {head_pan: -0.0425, head_tilt: -0.0995, l_shoulder_pitch: 0.8071, l_shoulder_roll: 0.4285, l_elbow: 1.4867, r_shoulder_pitch: 1.3317, r_shoulder_roll: -0.2697, r_elbow: 2.0525, l_hip_yaw: -0.0851,
    l_hip_roll: -0.0116, l_hip_pitch: 0.1961, l_knee: 0.7143, l_ankle_pitch: 0.5939, l_ankle_roll: 0.0314, r_hip_yaw: -0.0777, r_hip_roll: 0.0862, r_hip_pitch: 0.6611, r_knee: 0.6016, r_ankle_pitch: 0.0164,
    r_ankle_roll: -0.0667}
- beat: 14.625
  pose: {head_pan: -0.0476, head_tilt: -0.0977, l_shoulder_pitch: 0.802, l_shoulder_roll: 0.3996, l_elbow: 1.4978, r_shoulder_pitch: 1.3223, r_shoulder_roll: -0.2737, r_elbow: 2.0411, l_hip_yaw: -0.0968,
    l_hip_roll: 0.0017, l_hip_pitch: 0.1915, l_knee: 0.7217, l_ankle_pitch: 0.599, l_ankle_roll: 0.0268, r_hip_yaw: -0.0901, r_hip_roll: 0.099, r_hip_pitch: 0.6483, r_knee: 0.6009, r_ankle_pitch: 0.0218,
    r_ankle_roll: -0.0706}
- beat: 14.75
  pose: {head_pan: -0.0504, head_tilt: -0.101, l_shoulder_pitch: 0.7673, l_shoulder_roll: 0.3833, l_elbow: 1.5156, r_shoulder_pitch: 1.3071, r_shoulder_roll: -0.2805, r_elbow: 2.0357, l_hip_yaw: -0.1029,
    l_hip_roll: 0.0044, l_hip_pitch: 0.1819, l_knee: 0.7205, l_ankle_pitch: 0.601, l_ankle_roll: 0.0261, r_hip_yaw: -0.0968, r_hip_roll: 0.1014, r_hip_pitch: 0.6399, r_knee: 0.6065, r_ankle_pitch: 0.0293,
    r_ankle_roll: -0.0711}
- beat: 14.875
  pose: {head_pan: -0.0515, head_tilt: -0.104, l_shoulder_pitch: 0.7358, l_shoulder_roll: 0.3836, l_elbow: 1.5272, r_shoulder_pitch: 1.3, r_shoulder_roll: -0.2842, r_elbow: 2.0339, l_hip_yaw: -0.1033, l_hip_roll: 0.0031,
    l_hip_pitch: 0.1764, l_knee: 0.718, l_ankle_pitch: 0.6013, l_ankle_roll: 0.0267, r_hip_yaw: -0.0975, r_hip_roll: 0.1002, r_hip_pitch: 0.6375, r_knee: 0.6103, r_ankle_pitch: 0.0328, r_ankle_roll: -0.0706}
- beat: 15
  pose: {head_pan: -0.0519, head_tilt: -0.106, l_shoulder_pitch: 0.7152, l_shoulder_roll: 0.3889, l_elbow: 1.5325, r_shoulder_pitch: 1.2991, r_shoulder_roll: -0.2847, r_elbow: 2.032, l_hip_yaw: -0.1015,
    l_hip_roll: 0.0017, l_hip_pitch: 0.1747, l_knee: 0.7165, l_ankle_pitch: 0.6012, l_ankle_roll: 0.0272, r_hip_yaw: -0.0957, r_hip_roll: 0.0988, r_hip_pitch: 0.6379, r_knee: 0.6116, r_ankle_pitch: 0.0335,
    r_ankle_roll: -0.0701}
- beat: 15.125
  pose: {head_pan: -0.0523, head_tilt: -0.1081, l_shoulder_pitch: 0.6943, l_shoulder_roll: 0.3965, l_elbow: 1.5368, r_shoulder_pitch: 1.3002, r_shoulder_roll: -0.2839, r_elbow: 2.0293, l_hip_yaw: -0.0985,
    l_hip_roll: -0.0001, l_hip_pitch: 0.174, l_knee: 0.7151, l_ankle_pitch: 0.6011, l_ankle_roll: 0.0278, r_hip_yaw: -0.0926, r_hip_roll: 0.0972, r_hip_pitch: 0.6393, r_knee: 0.6123, r_ankle_pitch: 0.0332,
    r_ankle_roll: -0.0696}
- beat: 15.25
  pose: {head_pan: -0.0531, head_tilt: -0.1119, l_shoulder_pitch: 0.6594, l_shoulder_roll: 0.4154, l_elbow: 1.54, r_shoulder_pitch: 1.3081, r_shoulder_roll: -0.2787, r_elbow: 2.0214, l_hip_yaw: -0.09, l_hip_roll: -0.0035,
    l_hip_pitch: 0.1751, l_knee: 0.7134, l_ankle_pitch: 0.6008, l_ankle_roll: 0.029, r_hip_yaw: -0.0839, r_hip_roll: 0.0941, r_hip_pitch: 0.644, r_knee: 0.6117, r_ankle_pitch: 0.0304, r_ankle_roll: -0.0688}
- beat: 15.375
  pose: {head_pan: -0.0556, head_tilt: -0.1184, l_shoulder_pitch: 0.6114, l_shoulder_roll: 0.4515, l_elbow: 1.5363, r_shoulder_pitch: 1.3285, r_shoulder_roll: -0.2658, r_elbow: 2.0061, l_hip_yaw: -0.0714,
    l_hip_roll: -0.009, l_hip_pitch: 0.1791, l_knee: 0.7118, l_ankle_pitch: 0.6009, l_ankle_roll: 0.0308, r_hip_yaw: -0.0647, r_hip_roll: 0.0892, r_hip_pitch: 0.6539, r_knee: 0.6083, r_ankle_pitch: 0.0229,
    r_ankle_roll: -0.0676}
- beat: 15.5
  pose: {head_pan: -0.0617, head_tilt: -0.1266, l_shoulder_pitch: 0.5782, l_shoulder_roll: 0.487, l_elbow: 1.5226, r_shoulder_pitch: 1.3564, r_shoulder_roll: -0.2603, r_elbow: 1.9993, l_hip_yaw: -0.0507,
    l_hip_roll: -0.015, l_hip_pitch: 0.1817, l_knee: 0.7101, l_ankle_pitch: 0.6017, l_ankle_roll: 0.0329, r_hip_yaw: -0.0435, r_hip_roll: 0.0837, r_hip_pitch: 0.6635, r_knee: 0.6055, r_ankle_pitch: 0.0156,
    r_ankle_roll: -0.0662}
- beat: 15.625
  pose: {head_pan: -0.0683, head_tilt: -0.1303, l_shoulder_pitch: 0.5833, l_shoulder_roll: 0.5099, l_elbow: 1.5115, r_shoulder_pitch: 1.39, r_shoulder_roll: -0.2709, r_elbow: 2.0073, l_hip_yaw: -0.0445,
    l_hip_roll: -0.0187, l_hip_pitch: 0.1841, l_knee: 0.7086, l_ankle_pitch: 0.6007, l_ankle_roll: 0.0341, r_hip_yaw: -0.0369, r_hip_roll: 0.0802, r_hip_pitch: 0.6684, r_knee: 0.6045, r_ankle_pitch: 0.0126,
    r_ankle_roll: -0.0651}
- beat: 15.75
  pose: {head_pan: -0.0712, head_tilt: -0.1303, l_shoulder_pitch: 0.6106, l_shoulder_roll: 0.5279, l_elbow: 1.5073, r_shoulder_pitch: 1.4159, r_shoulder_roll: -0.2814, r_elbow: 2.0141, l_hip_yaw: -0.0528,
    l_hip_roll: -0.019, l_hip_pitch: 0.19, l_knee: 0.7085, l_ankle_pitch: 0.5976, l_ankle_roll: 0.0339, r_hip_yaw: -0.045, r_hip_roll: 0.0796, r_hip_pitch: 0.6704, r_knee: 0.6029, r_ankle_pitch: 0.0119,
    r_ankle_roll: -0.0651}
- beat: 15.875
  pose: {head_pan: -0.0717, head_tilt: -0.1301, l_shoulder_pitch: 0.6316, l_shoulder_roll: 0.5391, l_elbow: 1.5061, r_shoulder_pitch: 1.4279, r_shoulder_roll: -0.2865, r_elbow: 2.0173, l_hip_yaw: -0.0624,
    l_hip_roll: -0.0181, l_hip_pitch: 0.195, l_knee: 0.709, l_ankle_pitch: 0.595, l_ankle_roll: 0.0332, r_hip_yaw: -0.0543, r_hip_roll: 0.0803, r_hip_pitch: 0.671, r_knee: 0.6016, r_ankle_pitch: 0.012,
    r_ankle_roll: -0.0655}
- beat: 16
  pose: {head_pan: -0.0716, head_tilt: -0.13, l_shoulder_pitch: 0.6426, l_shoulder_roll: 0.5448, l_elbow: 1.5058, r_shoulder_pitch: 1.433, r_shoulder_roll: -0.2886, r_elbow: 2.0189, l_hip_yaw: -0.0681,
    l_hip_roll: -0.0174, l_hip_pitch: 0.1977, l_knee: 0.7093, l_ankle_pitch: 0.5936, l_ankle_roll: 0.0328, r_hip_yaw: -0.06, r_hip_roll: 0.0808, r_hip_pitch: 0.6711, r_knee: 0.6009, r_ankle_pitch: 0.0122,
    r_ankle_roll: -0.0658}
