# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_021_024
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 21-24, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.001, head_tilt: -0.1602, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.1421, l_elbow: 0.2829, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.2023, r_elbow: 0.3746, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1817, l_knee: 0.6659, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0534, r_hip_yaw: 0.0036, r_hip_roll: -0.0104, r_hip_pitch: 0.3299, r_knee: 0.7664, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0206}
- beat: 0.125
  pose: {head_pan: -0.0012, head_tilt: -0.1603, l_shoulder_pitch: -0.0167, l_shoulder_roll: 0.1412, l_elbow: 0.2803, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.2026, r_elbow: 0.3755, l_hip_yaw: 0.0055,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1818, l_knee: 0.6659, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0535, r_hip_yaw: 0.0028, r_hip_roll: -0.0105, r_hip_pitch: 0.3297, r_knee: 0.7663, r_ankle_pitch: 0.4007,
    r_ankle_roll: -0.0205}
- beat: 0.25
  pose: {head_pan: -0.0016, head_tilt: -0.1604, l_shoulder_pitch: -0.0157, l_shoulder_roll: 0.1394, l_elbow: 0.2763, r_shoulder_pitch: -0.0375, r_shoulder_roll: -0.2028, r_elbow: 0.3768, l_hip_yaw: 0.0044,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1819, l_knee: 0.666, l_ankle_pitch: 0.448, l_ankle_roll: 0.0536, r_hip_yaw: 0.0017, r_hip_roll: -0.0106, r_hip_pitch: 0.3294, r_knee: 0.7663, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0204}
- beat: 0.375
  pose: {head_pan: -0.0024, head_tilt: -0.1605, l_shoulder_pitch: -0.0163, l_shoulder_roll: 0.1369, l_elbow: 0.2724, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.2027, r_elbow: 0.3785, l_hip_yaw: 0.003,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1816, l_knee: 0.6662, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0536, r_hip_yaw: 0.0003, r_hip_roll: -0.0106, r_hip_pitch: 0.3285, r_knee: 0.7663, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0203}
- beat: 0.5
  pose: {head_pan: -0.0033, head_tilt: -0.161, l_shoulder_pitch: -0.0168, l_shoulder_roll: 0.1357, l_elbow: 0.2716, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.2021, r_elbow: 0.3831, l_hip_yaw: 0.0007,
    l_hip_roll: -0.0846, l_hip_pitch: 0.1806, l_knee: 0.6667, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0537, r_hip_yaw: -0.002, r_hip_roll: -0.0107, r_hip_pitch: 0.3265, r_knee: 0.7666, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0203}
- beat: 0.625
  pose: {head_pan: -0.003, head_tilt: -0.1613, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.1358, l_elbow: 0.2761, r_shoulder_pitch: -0.043, r_shoulder_roll: -0.2014, r_elbow: 0.3845, l_hip_yaw: -0.002,
    l_hip_roll: -0.0859, l_hip_pitch: 0.1788, l_knee: 0.6665, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0541, r_hip_yaw: -0.0049, r_hip_roll: -0.012, r_hip_pitch: 0.3245, r_knee: 0.768, r_ankle_pitch: 0.4046,
    r_ankle_roll: -0.0198}
- beat: 0.75
  pose: {head_pan: -0.0018, head_tilt: -0.1607, l_shoulder_pitch: -0.0238, l_shoulder_roll: 0.1366, l_elbow: 0.2848, r_shoulder_pitch: -0.0415, r_shoulder_roll: -0.2005, r_elbow: 0.3773, l_hip_yaw: -0.0045,
    l_hip_roll: -0.0876, l_hip_pitch: 0.1772, l_knee: 0.666, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0546, r_hip_yaw: -0.0074, r_hip_roll: -0.0138, r_hip_pitch: 0.323, r_knee: 0.7696, r_ankle_pitch: 0.4065,
    r_ankle_roll: -0.0193}
- beat: 0.875
  pose: {head_pan: -0.0008, head_tilt: -0.1599, l_shoulder_pitch: -0.0275, l_shoulder_roll: 0.1371, l_elbow: 0.2907, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1994, r_elbow: 0.3681, l_hip_yaw: -0.0062,
    l_hip_roll: -0.0887, l_hip_pitch: 0.1763, l_knee: 0.6656, l_ankle_pitch: 0.4484, l_ankle_roll: 0.055, r_hip_yaw: -0.0093, r_hip_roll: -0.0149, r_hip_pitch: 0.322, r_knee: 0.7706, r_ankle_pitch: 0.4078,
    r_ankle_roll: -0.0189}
- beat: 1
  pose: {head_pan: -0.0002, head_tilt: -0.1594, l_shoulder_pitch: -0.0294, l_shoulder_roll: 0.1374, l_elbow: 0.2937, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.1984, r_elbow: 0.3611, l_hip_yaw: -0.0075,
    l_hip_roll: -0.0893, l_hip_pitch: 0.1758, l_knee: 0.6655, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0552, r_hip_yaw: -0.0105, r_hip_roll: -0.0155, r_hip_pitch: 0.3214, r_knee: 0.7712, r_ankle_pitch: 0.4085,
    r_ankle_roll: -0.0187}
- beat: 1.125
  pose: {head_pan: 0.0005, head_tilt: -0.159, l_shoulder_pitch: -0.0307, l_shoulder_roll: 0.1376, l_elbow: 0.296, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.1971, r_elbow: 0.3523, l_hip_yaw: -0.0091,
    l_hip_roll: -0.09, l_hip_pitch: 0.1754, l_knee: 0.6653, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0553, r_hip_yaw: -0.0122, r_hip_roll: -0.0161, r_hip_pitch: 0.3208, r_knee: 0.7717, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0185}
- beat: 1.25
  pose: {head_pan: 0.0016, head_tilt: -0.1588, l_shoulder_pitch: -0.0322, l_shoulder_roll: 0.1379, l_elbow: 0.2994, r_shoulder_pitch: -0.0289, r_shoulder_roll: -0.195, r_elbow: 0.3364, l_hip_yaw: -0.0128,
    l_hip_roll: -0.0911, l_hip_pitch: 0.175, l_knee: 0.6652, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0557, r_hip_yaw: -0.0159, r_hip_roll: -0.0173, r_hip_pitch: 0.3195, r_knee: 0.7724, r_ankle_pitch: 0.4106,
    r_ankle_roll: -0.0182}
- beat: 1.375
  pose: {head_pan: 0.0033, head_tilt: -0.16, l_shoulder_pitch: -0.0335, l_shoulder_roll: 0.138, l_elbow: 0.3038, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.1922, r_elbow: 0.3112, l_hip_yaw: -0.0214,
    l_hip_roll: -0.0929, l_hip_pitch: 0.1748, l_knee: 0.6652, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0563, r_hip_yaw: -0.0246, r_hip_roll: -0.0192, r_hip_pitch: 0.3165, r_knee: 0.7734, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.0175}
- beat: 1.5
  pose: {head_pan: 0.0048, head_tilt: -0.1623, l_shoulder_pitch: -0.035, l_shoulder_roll: 0.1379, l_elbow: 0.3071, r_shoulder_pitch: -0.0204, r_shoulder_roll: -0.1886, r_elbow: 0.2816, l_hip_yaw: -0.0348,
    l_hip_roll: -0.0942, l_hip_pitch: 0.1752, l_knee: 0.6662, l_ankle_pitch: 0.4457, l_ankle_roll: 0.0567, r_hip_yaw: -0.0381, r_hip_roll: -0.0207, r_hip_pitch: 0.3116, r_knee: 0.7734, r_ankle_pitch: 0.4167,
    r_ankle_roll: -0.0169}
- beat: 1.625
  pose: {head_pan: 0.0059, head_tilt: -0.1618, l_shoulder_pitch: -0.0375, l_shoulder_roll: 0.1394, l_elbow: 0.3098, r_shoulder_pitch: -0.0141, r_shoulder_roll: -0.1823, r_elbow: 0.2541, l_hip_yaw: -0.0458,
    l_hip_roll: -0.0935, l_hip_pitch: 0.1767, l_knee: 0.6679, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0563, r_hip_yaw: -0.0492, r_hip_roll: -0.0201, r_hip_pitch: 0.3075, r_knee: 0.7719, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0171}
- beat: 1.75
  pose: {head_pan: 0.0061, head_tilt: -0.1606, l_shoulder_pitch: -0.0405, l_shoulder_roll: 0.1416, l_elbow: 0.3142, r_shoulder_pitch: -0.0088, r_shoulder_roll: -0.1762, r_elbow: 0.2389, l_hip_yaw: -0.0529,
    l_hip_roll: -0.0919, l_hip_pitch: 0.178, l_knee: 0.6696, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0557, r_hip_yaw: -0.0563, r_hip_roll: -0.0187, r_hip_pitch: 0.3046, r_knee: 0.7702, r_ankle_pitch: 0.4191,
    r_ankle_roll: -0.0176}
- beat: 1.875
  pose: {head_pan: 0.0059, head_tilt: -0.1601, l_shoulder_pitch: -0.0435, l_shoulder_roll: 0.1429, l_elbow: 0.3173, r_shoulder_pitch: -0.0053, r_shoulder_roll: -0.1719, r_elbow: 0.2319, l_hip_yaw: -0.0565,
    l_hip_roll: -0.0908, l_hip_pitch: 0.1788, l_knee: 0.6707, l_ankle_pitch: 0.445, l_ankle_roll: 0.0552, r_hip_yaw: -0.06, r_hip_roll: -0.0176, r_hip_pitch: 0.303, r_knee: 0.769, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0181}
- beat: 2
  pose: {head_pan: 0.0057, head_tilt: -0.1599, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.1436, l_elbow: 0.3189, r_shoulder_pitch: -0.0033, r_shoulder_roll: -0.1694, r_elbow: 0.2285, l_hip_yaw: -0.0583,
    l_hip_roll: -0.0901, l_hip_pitch: 0.1792, l_knee: 0.6713, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0549, r_hip_yaw: -0.0618, r_hip_roll: -0.0169, r_hip_pitch: 0.3021, r_knee: 0.7683, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0183}
- beat: 2.125
  pose: {head_pan: 0.0054, head_tilt: -0.1598, l_shoulder_pitch: -0.0484, l_shoulder_roll: 0.1441, l_elbow: 0.3202, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.1673, r_elbow: 0.2269, l_hip_yaw: -0.0598,
    l_hip_roll: -0.0894, l_hip_pitch: 0.1797, l_knee: 0.6718, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0546, r_hip_yaw: -0.0632, r_hip_roll: -0.0162, r_hip_pitch: 0.3015, r_knee: 0.7676, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0186}
- beat: 2.25
  pose: {head_pan: 0.005, head_tilt: -0.1595, l_shoulder_pitch: -0.0532, l_shoulder_roll: 0.1448, l_elbow: 0.3222, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.1648, r_elbow: 0.2266, l_hip_yaw: -0.0619,
    l_hip_roll: -0.0883, l_hip_pitch: 0.1805, l_knee: 0.6726, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0542, r_hip_yaw: -0.0653, r_hip_roll: -0.0152, r_hip_pitch: 0.3007, r_knee: 0.7665, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.019}
- beat: 2.375
  pose: {head_pan: 0.0047, head_tilt: -0.1593, l_shoulder_pitch: -0.0617, l_shoulder_roll: 0.1454, l_elbow: 0.3266, r_shoulder_pitch: -0.0031, r_shoulder_roll: -0.1641, r_elbow: 0.2319, l_hip_yaw: -0.0647,
    l_hip_roll: -0.0873, l_hip_pitch: 0.1817, l_knee: 0.6733, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0539, r_hip_yaw: -0.0681, r_hip_roll: -0.0143, r_hip_pitch: 0.2999, r_knee: 0.7653, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0192}
- beat: 2.5
  pose: {head_pan: 0.0051, head_tilt: -0.1608, l_shoulder_pitch: -0.076, l_shoulder_roll: 0.1436, l_elbow: 0.3391, r_shoulder_pitch: -0.0061, r_shoulder_roll: -0.1661, r_elbow: 0.2386, l_hip_yaw: -0.0685,
    l_hip_roll: -0.0881, l_hip_pitch: 0.1824, l_knee: 0.6731, l_ankle_pitch: 0.4446, l_ankle_roll: 0.0543, r_hip_yaw: -0.0719, r_hip_roll: -0.0151, r_hip_pitch: 0.2993, r_knee: 0.7653, r_ankle_pitch: 0.4201,
    r_ankle_roll: -0.0188}
- beat: 2.625
  pose: {head_pan: 0.0056, head_tilt: -0.1624, l_shoulder_pitch: -0.0893, l_shoulder_roll: 0.1415, l_elbow: 0.3507, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.1676, r_elbow: 0.2437, l_hip_yaw: -0.0725,
    l_hip_roll: -0.0888, l_hip_pitch: 0.1825, l_knee: 0.6731, l_ankle_pitch: 0.4443, l_ankle_roll: 0.0546, r_hip_yaw: -0.0758, r_hip_roll: -0.016, r_hip_pitch: 0.2981, r_knee: 0.7655, r_ankle_pitch: 0.4212,
    r_ankle_roll: -0.0183}
- beat: 2.75
  pose: {head_pan: 0.0057, head_tilt: -0.1628, l_shoulder_pitch: -0.094, l_shoulder_roll: 0.1414, l_elbow: 0.353, r_shoulder_pitch: -0.0079, r_shoulder_roll: -0.1685, r_elbow: 0.2513, l_hip_yaw: -0.0751,
    l_hip_roll: -0.0884, l_hip_pitch: 0.1824, l_knee: 0.6738, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0545, r_hip_yaw: -0.0785, r_hip_roll: -0.0156, r_hip_pitch: 0.2965, r_knee: 0.765, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0183}
- beat: 2.875
  pose: {head_pan: 0.0057, head_tilt: -0.1627, l_shoulder_pitch: -0.0945, l_shoulder_roll: 0.1415, l_elbow: 0.3524, r_shoulder_pitch: -0.0109, r_shoulder_roll: -0.1689, r_elbow: 0.258, l_hip_yaw: -0.0765,
    l_hip_roll: -0.0878, l_hip_pitch: 0.1825, l_knee: 0.6745, l_ankle_pitch: 0.4448, l_ankle_roll: 0.0543, r_hip_yaw: -0.08, r_hip_roll: -0.0151, r_hip_pitch: 0.2954, r_knee: 0.7644, r_ankle_pitch: 0.422,
    r_ankle_roll: -0.0185}
- beat: 3
  pose: {head_pan: 0.0057, head_tilt: -0.1626, l_shoulder_pitch: -0.0942, l_shoulder_roll: 0.1415, l_elbow: 0.3517, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.169, r_elbow: 0.2624, l_hip_yaw: -0.0774,
    l_hip_roll: -0.0874, l_hip_pitch: 0.1825, l_knee: 0.6749, l_ankle_pitch: 0.445, l_ankle_roll: 0.0542, r_hip_yaw: -0.0808, r_hip_roll: -0.0146, r_hip_pitch: 0.2948, r_knee: 0.764, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0186}
- beat: 3.125
  pose: {head_pan: 0.0057, head_tilt: -0.1625, l_shoulder_pitch: -0.0936, l_shoulder_roll: 0.1413, l_elbow: 0.3509, r_shoulder_pitch: -0.0161, r_shoulder_roll: -0.1691, r_elbow: 0.2668, l_hip_yaw: -0.0781,
    l_hip_roll: -0.0869, l_hip_pitch: 0.1826, l_knee: 0.6753, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0541, r_hip_yaw: -0.0816, r_hip_roll: -0.0142, r_hip_pitch: 0.2942, r_knee: 0.7637, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0187}
- beat: 3.25
  pose: {head_pan: 0.0058, head_tilt: -0.1621, l_shoulder_pitch: -0.0925, l_shoulder_roll: 0.1408, l_elbow: 0.3496, r_shoulder_pitch: -0.0211, r_shoulder_roll: -0.169, r_elbow: 0.2738, l_hip_yaw: -0.0793,
    l_hip_roll: -0.0863, l_hip_pitch: 0.1828, l_knee: 0.6759, l_ankle_pitch: 0.4454, l_ankle_roll: 0.0539, r_hip_yaw: -0.0827, r_hip_roll: -0.0136, r_hip_pitch: 0.2934, r_knee: 0.763, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0189}
- beat: 3.375
  pose: {head_pan: 0.0062, head_tilt: -0.1617, l_shoulder_pitch: -0.0909, l_shoulder_roll: 0.1405, l_elbow: 0.3489, r_shoulder_pitch: -0.029, r_shoulder_roll: -0.1683, r_elbow: 0.2821, l_hip_yaw: -0.0804,
    l_hip_roll: -0.0854, l_hip_pitch: 0.183, l_knee: 0.6765, l_ankle_pitch: 0.4458, l_ankle_roll: 0.0536, r_hip_yaw: -0.0839, r_hip_roll: -0.0128, r_hip_pitch: 0.2925, r_knee: 0.7623, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0192}
- beat: 3.5
  pose: {head_pan: 0.0076, head_tilt: -0.1618, l_shoulder_pitch: -0.09, l_shoulder_roll: 0.1412, l_elbow: 0.3517, r_shoulder_pitch: -0.0363, r_shoulder_roll: -0.1671, r_elbow: 0.285, l_hip_yaw: -0.0803,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1826, l_knee: 0.6769, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0534, r_hip_yaw: -0.0838, r_hip_roll: -0.0123, r_hip_pitch: 0.2919, r_knee: 0.7621, r_ankle_pitch: 0.4223,
    r_ankle_roll: -0.0194}
- beat: 3.625
  pose: {head_pan: 0.0093, head_tilt: -0.162, l_shoulder_pitch: -0.0895, l_shoulder_roll: 0.1413, l_elbow: 0.3538, r_shoulder_pitch: -0.042, r_shoulder_roll: -0.1658, r_elbow: 0.2836, l_hip_yaw: -0.0793,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1816, l_knee: 0.6769, l_ankle_pitch: 0.4468, l_ankle_roll: 0.0534, r_hip_yaw: -0.0828, r_hip_roll: -0.0122, r_hip_pitch: 0.2914, r_knee: 0.7624, r_ankle_pitch: 0.4227,
    r_ankle_roll: -0.0194}
- beat: 3.75
  pose: {head_pan: 0.0104, head_tilt: -0.1624, l_shoulder_pitch: -0.0884, l_shoulder_roll: 0.1399, l_elbow: 0.3524, r_shoulder_pitch: -0.0465, r_shoulder_roll: -0.1652, r_elbow: 0.2823, l_hip_yaw: -0.0781,
    l_hip_roll: -0.0853, l_hip_pitch: 0.1805, l_knee: 0.6767, l_ankle_pitch: 0.4472, l_ankle_roll: 0.0535, r_hip_yaw: -0.0816, r_hip_roll: -0.0125, r_hip_pitch: 0.2911, r_knee: 0.763, r_ankle_pitch: 0.4231,
    r_ankle_roll: -0.0193}
- beat: 3.875
  pose: {head_pan: 0.0111, head_tilt: -0.1631, l_shoulder_pitch: -0.0876, l_shoulder_roll: 0.1385, l_elbow: 0.3507, r_shoulder_pitch: -0.0494, r_shoulder_roll: -0.165, r_elbow: 0.2819, l_hip_yaw: -0.0771,
    l_hip_roll: -0.0855, l_hip_pitch: 0.1797, l_knee: 0.6765, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0536, r_hip_yaw: -0.0807, r_hip_roll: -0.0127, r_hip_pitch: 0.2909, r_knee: 0.7634, r_ankle_pitch: 0.4234,
    r_ankle_roll: -0.0192}
- beat: 4
  pose: {head_pan: 0.0114, head_tilt: -0.1636, l_shoulder_pitch: -0.0872, l_shoulder_roll: 0.1376, l_elbow: 0.3498, r_shoulder_pitch: -0.0511, r_shoulder_roll: -0.1649, r_elbow: 0.282, l_hip_yaw: -0.0765,
    l_hip_roll: -0.0856, l_hip_pitch: 0.1792, l_knee: 0.6765, l_ankle_pitch: 0.4478, l_ankle_roll: 0.0537, r_hip_yaw: -0.0801, r_hip_roll: -0.0128, r_hip_pitch: 0.2907, r_knee: 0.7636, r_ankle_pitch: 0.4236,
    r_ankle_roll: -0.0192}
- beat: 4.125
  pose: {head_pan: 0.0117, head_tilt: -0.1644, l_shoulder_pitch: -0.0868, l_shoulder_roll: 0.1367, l_elbow: 0.3491, r_shoulder_pitch: -0.0526, r_shoulder_roll: -0.1648, r_elbow: 0.2823, l_hip_yaw: -0.0759,
    l_hip_roll: -0.0857, l_hip_pitch: 0.1788, l_knee: 0.6765, l_ankle_pitch: 0.448, l_ankle_roll: 0.0537, r_hip_yaw: -0.0795, r_hip_roll: -0.0129, r_hip_pitch: 0.2906, r_knee: 0.7638, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0192}
- beat: 4.25
  pose: {head_pan: 0.0123, head_tilt: -0.1656, l_shoulder_pitch: -0.0859, l_shoulder_roll: 0.1357, l_elbow: 0.3484, r_shoulder_pitch: -0.0548, r_shoulder_roll: -0.1647, r_elbow: 0.283, l_hip_yaw: -0.0751,
    l_hip_roll: -0.0856, l_hip_pitch: 0.1782, l_knee: 0.6765, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0537, r_hip_yaw: -0.0787, r_hip_roll: -0.0128, r_hip_pitch: 0.2903, r_knee: 0.7639, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.0192}
- beat: 4.375
  pose: {head_pan: 0.013, head_tilt: -0.1673, l_shoulder_pitch: -0.0822, l_shoulder_roll: 0.1353, l_elbow: 0.3468, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.1649, r_elbow: 0.2842, l_hip_yaw: -0.0741,
    l_hip_roll: -0.0852, l_hip_pitch: 0.1778, l_knee: 0.6768, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0536, r_hip_yaw: -0.0777, r_hip_roll: -0.0123, r_hip_pitch: 0.2901, r_knee: 0.7638, r_ankle_pitch: 0.4236,
    r_ankle_roll: -0.0194}
- beat: 4.5
  pose: {head_pan: 0.0135, head_tilt: -0.1681, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.1371, l_elbow: 0.341, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.1662, r_elbow: 0.2855, l_hip_yaw: -0.0732,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1781, l_knee: 0.6773, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0533, r_hip_yaw: -0.0769, r_hip_roll: -0.0114, r_hip_pitch: 0.2902, r_knee: 0.7632, r_ankle_pitch: 0.4229,
    r_ankle_roll: -0.0197}
- beat: 4.625
  pose: {head_pan: 0.0138, head_tilt: -0.1681, l_shoulder_pitch: -0.0619, l_shoulder_roll: 0.139, l_elbow: 0.3351, r_shoulder_pitch: -0.0573, r_shoulder_roll: -0.1669, r_elbow: 0.2865, l_hip_yaw: -0.0725,
    l_hip_roll: -0.0834, l_hip_pitch: 0.1785, l_knee: 0.6778, l_ankle_pitch: 0.449, l_ankle_roll: 0.0529, r_hip_yaw: -0.0761, r_hip_roll: -0.0105, r_hip_pitch: 0.2903, r_knee: 0.7626, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0201}
- beat: 4.75
  pose: {head_pan: 0.0141, head_tilt: -0.1673, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.1394, l_elbow: 0.3335, r_shoulder_pitch: -0.056, r_shoulder_roll: -0.1665, r_elbow: 0.2889, l_hip_yaw: -0.0714,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1791, l_knee: 0.678, l_ankle_pitch: 0.449, l_ankle_roll: 0.0527, r_hip_yaw: -0.075, r_hip_roll: -0.0098, r_hip_pitch: 0.291, r_knee: 0.7621, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0204}
- beat: 4.875
  pose: {head_pan: 0.0143, head_tilt: -0.1665, l_shoulder_pitch: -0.0574, l_shoulder_roll: 0.1395, l_elbow: 0.3334, r_shoulder_pitch: -0.055, r_shoulder_roll: -0.1663, r_elbow: 0.2921, l_hip_yaw: -0.0705,
    l_hip_roll: -0.0821, l_hip_pitch: 0.1798, l_knee: 0.6781, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0525, r_hip_yaw: -0.0741, r_hip_roll: -0.0091, r_hip_pitch: 0.2917, r_knee: 0.7616, r_ankle_pitch: 0.4206,
    r_ankle_roll: -0.0206}
- beat: 5
  pose: {head_pan: 0.0144, head_tilt: -0.1661, l_shoulder_pitch: -0.0571, l_shoulder_roll: 0.1396, l_elbow: 0.3336, r_shoulder_pitch: -0.0546, r_shoulder_roll: -0.1663, r_elbow: 0.2947, l_hip_yaw: -0.07,
    l_hip_roll: -0.0817, l_hip_pitch: 0.1802, l_knee: 0.6782, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0523, r_hip_yaw: -0.0736, r_hip_roll: -0.0086, r_hip_pitch: 0.2921, r_knee: 0.7612, r_ankle_pitch: 0.4201,
    r_ankle_roll: -0.0208}
- beat: 5.125
  pose: {head_pan: 0.0144, head_tilt: -0.1657, l_shoulder_pitch: -0.0566, l_shoulder_roll: 0.14, l_elbow: 0.3339, r_shoulder_pitch: -0.0546, r_shoulder_roll: -0.1666, r_elbow: 0.2978, l_hip_yaw: -0.0698,
    l_hip_roll: -0.081, l_hip_pitch: 0.1808, l_knee: 0.6786, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0521, r_hip_yaw: -0.0734, r_hip_roll: -0.0079, r_hip_pitch: 0.2923, r_knee: 0.7606, r_ankle_pitch: 0.4196,
    r_ankle_roll: -0.021}
- beat: 5.25
  pose: {head_pan: 0.0141, head_tilt: -0.1653, l_shoulder_pitch: -0.0554, l_shoulder_roll: 0.1409, l_elbow: 0.3346, r_shoulder_pitch: -0.0549, r_shoulder_roll: -0.1671, r_elbow: 0.3032, l_hip_yaw: -0.0697,
    l_hip_roll: -0.0796, l_hip_pitch: 0.1818, l_knee: 0.6793, l_ankle_pitch: 0.4491, l_ankle_roll: 0.0517, r_hip_yaw: -0.0732, r_hip_roll: -0.0066, r_hip_pitch: 0.2925, r_knee: 0.7594, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0215}
- beat: 5.375
  pose: {head_pan: 0.0131, head_tilt: -0.1652, l_shoulder_pitch: -0.0529, l_shoulder_roll: 0.143, l_elbow: 0.3363, r_shoulder_pitch: -0.0558, r_shoulder_roll: -0.1683, r_elbow: 0.3114, l_hip_yaw: -0.0698,
    l_hip_roll: -0.077, l_hip_pitch: 0.1832, l_knee: 0.6808, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0508, r_hip_yaw: -0.0733, r_hip_roll: -0.0039, r_hip_pitch: 0.292, r_knee: 0.7573, r_ankle_pitch: 0.4173,
    r_ankle_roll: -0.0224}
- beat: 5.5
  pose: {head_pan: 0.0115, head_tilt: -0.1652, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.1453, l_elbow: 0.3395, r_shoulder_pitch: -0.0532, r_shoulder_roll: -0.1683, r_elbow: 0.3166, l_hip_yaw: -0.0679,
    l_hip_roll: -0.0735, l_hip_pitch: 0.1844, l_knee: 0.6828, l_ankle_pitch: 0.4506, l_ankle_roll: 0.0496, r_hip_yaw: -0.0714, r_hip_roll: -0.0003, r_hip_pitch: 0.2918, r_knee: 0.7547, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0236}
- beat: 5.625
  pose: {head_pan: 0.0099, head_tilt: -0.1648, l_shoulder_pitch: -0.0499, l_shoulder_roll: 0.1463, l_elbow: 0.3453, r_shoulder_pitch: -0.0467, r_shoulder_roll: -0.1659, r_elbow: 0.3155, l_hip_yaw: -0.0638,
    l_hip_roll: -0.0701, l_hip_pitch: 0.1854, l_knee: 0.6843, l_ankle_pitch: 0.4517, l_ankle_roll: 0.0485, r_hip_yaw: -0.0673, r_hip_roll: 0.0032, r_hip_pitch: 0.2925, r_knee: 0.7525, r_ankle_pitch: 0.4128,
    r_ankle_roll: -0.0249}
- beat: 5.75
  pose: {head_pan: 0.0082, head_tilt: -0.1641, l_shoulder_pitch: -0.0492, l_shoulder_roll: 0.1474, l_elbow: 0.3507, r_shoulder_pitch: -0.0418, r_shoulder_roll: -0.1636, r_elbow: 0.3139, l_hip_yaw: -0.0603,
    l_hip_roll: -0.0673, l_hip_pitch: 0.1864, l_knee: 0.6855, l_ankle_pitch: 0.4525, l_ankle_roll: 0.0475, r_hip_yaw: -0.0637, r_hip_roll: 0.0061, r_hip_pitch: 0.2933, r_knee: 0.7506, r_ankle_pitch: 0.4107,
    r_ankle_roll: -0.026}
- beat: 5.875
  pose: {head_pan: 0.007, head_tilt: -0.1634, l_shoulder_pitch: -0.0486, l_shoulder_roll: 0.1485, l_elbow: 0.3526, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1622, r_elbow: 0.3136, l_hip_yaw: -0.0577,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1871, l_knee: 0.6862, l_ankle_pitch: 0.453, l_ankle_roll: 0.0469, r_hip_yaw: -0.0611, r_hip_roll: 0.0079, r_hip_pitch: 0.2941, r_knee: 0.7494, r_ankle_pitch: 0.4093,
    r_ankle_roll: -0.0267}
- beat: 6
  pose: {head_pan: 0.0063, head_tilt: -0.1631, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1491, l_elbow: 0.3528, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.1614, r_elbow: 0.3136, l_hip_yaw: -0.056,
    l_hip_roll: -0.0645, l_hip_pitch: 0.1875, l_knee: 0.6865, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0465, r_hip_yaw: -0.0593, r_hip_roll: 0.009, r_hip_pitch: 0.2946, r_knee: 0.7487, r_ankle_pitch: 0.4084,
    r_ankle_roll: -0.0271}
- beat: 6.125
  pose: {head_pan: 0.0056, head_tilt: -0.1628, l_shoulder_pitch: -0.0484, l_shoulder_roll: 0.1497, l_elbow: 0.352, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.1604, r_elbow: 0.3133, l_hip_yaw: -0.0536,
    l_hip_roll: -0.0635, l_hip_pitch: 0.1877, l_knee: 0.6868, l_ankle_pitch: 0.4537, l_ankle_roll: 0.0461, r_hip_yaw: -0.057, r_hip_roll: 0.0101, r_hip_pitch: 0.2952, r_knee: 0.7481, r_ankle_pitch: 0.4075,
    r_ankle_roll: -0.0275}
- beat: 6.25
  pose: {head_pan: 0.0046, head_tilt: -0.1628, l_shoulder_pitch: -0.0497, l_shoulder_roll: 0.1505, l_elbow: 0.3498, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.1586, r_elbow: 0.3123, l_hip_yaw: -0.049,
    l_hip_roll: -0.0619, l_hip_pitch: 0.1875, l_knee: 0.6872, l_ankle_pitch: 0.4546, l_ankle_roll: 0.0456, r_hip_yaw: -0.0523, r_hip_roll: 0.0118, r_hip_pitch: 0.2962, r_knee: 0.7474, r_ankle_pitch: 0.4061,
    r_ankle_roll: -0.0282}
- beat: 6.375
  pose: {head_pan: 0.0032, head_tilt: -0.164, l_shoulder_pitch: -0.0549, l_shoulder_roll: 0.1509, l_elbow: 0.3452, r_shoulder_pitch: -0.0298, r_shoulder_roll: -0.1554, r_elbow: 0.3094, l_hip_yaw: -0.0402,
    l_hip_roll: -0.0595, l_hip_pitch: 0.1858, l_knee: 0.6878, l_ankle_pitch: 0.4567, l_ankle_roll: 0.0447, r_hip_yaw: -0.0435, r_hip_roll: 0.0144, r_hip_pitch: 0.2972, r_knee: 0.7468, r_ankle_pitch: 0.4044,
    r_ankle_roll: -0.0292}
- beat: 6.5
  pose: {head_pan: 0.0013, head_tilt: -0.1667, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1486, l_elbow: 0.3396, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.1509, r_elbow: 0.3064, l_hip_yaw: -0.0291,
    l_hip_roll: -0.0564, l_hip_pitch: 0.1822, l_knee: 0.6889, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0436, r_hip_yaw: -0.0326, r_hip_roll: 0.0177, r_hip_pitch: 0.2968, r_knee: 0.7463, r_ankle_pitch: 0.4031,
    r_ankle_roll: -0.0305}
- beat: 6.625
  pose: {head_pan: -0.0013, head_tilt: -0.1674, l_shoulder_pitch: -0.0711, l_shoulder_roll: 0.1431, l_elbow: 0.3328, r_shoulder_pitch: -0.0252, r_shoulder_roll: -0.1445, r_elbow: 0.3007, l_hip_yaw: -0.0182,
    l_hip_roll: -0.0525, l_hip_pitch: 0.18, l_knee: 0.6902, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0423, r_hip_yaw: -0.0216, r_hip_roll: 0.0217, r_hip_pitch: 0.2973, r_knee: 0.745, r_ankle_pitch: 0.4008,
    r_ankle_roll: -0.0319}
- beat: 6.75
  pose: {head_pan: -0.0034, head_tilt: -0.1668, l_shoulder_pitch: -0.0728, l_shoulder_roll: 0.1387, l_elbow: 0.3241, r_shoulder_pitch: -0.0211, r_shoulder_roll: -0.14, r_elbow: 0.2949, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0494, l_hip_pitch: 0.1795, l_knee: 0.691, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0413, r_hip_yaw: -0.0126, r_hip_roll: 0.0248, r_hip_pitch: 0.299, r_knee: 0.7436, r_ankle_pitch: 0.3983,
    r_ankle_roll: -0.033}
- beat: 6.875
  pose: {head_pan: -0.0044, head_tilt: -0.1659, l_shoulder_pitch: -0.071, l_shoulder_roll: 0.1364, l_elbow: 0.3152, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.139, r_elbow: 0.2941, l_hip_yaw: -0.004,
    l_hip_roll: -0.0479, l_hip_pitch: 0.1796, l_knee: 0.6913, l_ankle_pitch: 0.466, l_ankle_roll: 0.0408, r_hip_yaw: -0.0074, r_hip_roll: 0.0263, r_hip_pitch: 0.3004, r_knee: 0.7428, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0336}
- beat: 7
  pose: {head_pan: -0.0049, head_tilt: -0.1651, l_shoulder_pitch: -0.0686, l_shoulder_roll: 0.1352, l_elbow: 0.3083, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1392, r_elbow: 0.2951, l_hip_yaw: -0.0013,
    l_hip_roll: -0.0472, l_hip_pitch: 0.1798, l_knee: 0.6913, l_ankle_pitch: 0.4663, l_ankle_roll: 0.0405, r_hip_yaw: -0.0047, r_hip_roll: 0.027, r_hip_pitch: 0.3014, r_knee: 0.7423, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0338}
- beat: 7.125
  pose: {head_pan: -0.0052, head_tilt: -0.1642, l_shoulder_pitch: -0.0641, l_shoulder_roll: 0.134, l_elbow: 0.2996, r_shoulder_pitch: -0.0223, r_shoulder_roll: -0.14, r_elbow: 0.2974, l_hip_yaw: 0.0008,
    l_hip_roll: -0.0468, l_hip_pitch: 0.1803, l_knee: 0.6913, l_ankle_pitch: 0.4663, l_ankle_roll: 0.0404, r_hip_yaw: -0.0025, r_hip_roll: 0.0275, r_hip_pitch: 0.3025, r_knee: 0.742, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0339}
- beat: 7.25
  pose: {head_pan: -0.0056, head_tilt: -0.1626, l_shoulder_pitch: -0.055, l_shoulder_roll: 0.1321, l_elbow: 0.2842, r_shoulder_pitch: -0.0245, r_shoulder_roll: -0.142, r_elbow: 0.302, l_hip_yaw: 0.004,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1812, l_knee: 0.691, l_ankle_pitch: 0.4662, l_ankle_roll: 0.0403, r_hip_yaw: 0.0008, r_hip_roll: 0.0279, r_hip_pitch: 0.3044, r_knee: 0.7415, r_ankle_pitch: 0.3934,
    r_ankle_roll: -0.034}
- beat: 7.375
  pose: {head_pan: -0.0056, head_tilt: -0.1605, l_shoulder_pitch: -0.0397, l_shoulder_roll: 0.1297, l_elbow: 0.2633, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.1452, r_elbow: 0.3079, l_hip_yaw: 0.008,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1826, l_knee: 0.6904, l_ankle_pitch: 0.4657, l_ankle_roll: 0.0404, r_hip_yaw: 0.0049, r_hip_roll: 0.028, r_hip_pitch: 0.3074, r_knee: 0.7411, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0339}
- beat: 7.5
  pose: {head_pan: -0.0054, head_tilt: -0.1591, l_shoulder_pitch: -0.0278, l_shoulder_roll: 0.1293, l_elbow: 0.254, r_shoulder_pitch: -0.0305, r_shoulder_roll: -0.148, r_elbow: 0.3117, l_hip_yaw: 0.012,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1833, l_knee: 0.6897, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0405, r_hip_yaw: 0.009, r_hip_roll: 0.0278, r_hip_pitch: 0.3099, r_knee: 0.741, r_ankle_pitch: 0.3901,
    r_ankle_roll: -0.0338}
- beat: 7.625
  pose: {head_pan: -0.0052, head_tilt: -0.1581, l_shoulder_pitch: -0.0192, l_shoulder_roll: 0.1306, l_elbow: 0.253, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.15, r_elbow: 0.3159, l_hip_yaw: 0.0138,
    l_hip_roll: -0.0465, l_hip_pitch: 0.1838, l_knee: 0.6894, l_ankle_pitch: 0.4651, l_ankle_roll: 0.0405, r_hip_yaw: 0.0108, r_hip_roll: 0.0277, r_hip_pitch: 0.3112, r_knee: 0.741, r_ankle_pitch: 0.3893,
    r_ankle_roll: -0.0338}
- beat: 7.75
  pose: {head_pan: -0.0048, head_tilt: -0.1572, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1311, l_elbow: 0.2544, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.15, r_elbow: 0.3166, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1841, l_knee: 0.6894, l_ankle_pitch: 0.465, l_ankle_roll: 0.0404, r_hip_yaw: 0.0107, r_hip_roll: 0.0278, r_hip_pitch: 0.3113, r_knee: 0.7409, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0338}
- beat: 7.875
  pose: {head_pan: -0.0046, head_tilt: -0.1564, l_shoulder_pitch: -0.0123, l_shoulder_roll: 0.1313, l_elbow: 0.2563, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.149, r_elbow: 0.3146, l_hip_yaw: 0.0132,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1843, l_knee: 0.6895, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0404, r_hip_yaw: 0.0102, r_hip_roll: 0.0278, r_hip_pitch: 0.3113, r_knee: 0.7408, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0339}
- beat: 8
  pose: {head_pan: -0.0044, head_tilt: -0.1559, l_shoulder_pitch: -0.0115, l_shoulder_roll: 0.1314, l_elbow: 0.2576, r_shoulder_pitch: -0.0394, r_shoulder_roll: -0.148, r_elbow: 0.3128, l_hip_yaw: 0.0128,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1844, l_knee: 0.6896, l_ankle_pitch: 0.4648, l_ankle_roll: 0.0404, r_hip_yaw: 0.0098, r_hip_roll: 0.0279, r_hip_pitch: 0.3112, r_knee: 0.7407, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0339}
- beat: 8.125
  pose: {head_pan: -0.0043, head_tilt: -0.1554, l_shoulder_pitch: -0.0108, l_shoulder_roll: 0.1314, l_elbow: 0.2588, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1466, r_elbow: 0.3103, l_hip_yaw: 0.0123,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1846, l_knee: 0.6896, l_ankle_pitch: 0.4647, l_ankle_roll: 0.0403, r_hip_yaw: 0.0093, r_hip_roll: 0.0279, r_hip_pitch: 0.3111, r_knee: 0.7406, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.034}
- beat: 8.25
  pose: {head_pan: -0.0041, head_tilt: -0.1546, l_shoulder_pitch: -0.0098, l_shoulder_roll: 0.1316, l_elbow: 0.2602, r_shoulder_pitch: -0.0369, r_shoulder_roll: -0.1442, r_elbow: 0.3059, l_hip_yaw: 0.0114,
    l_hip_roll: -0.0461, l_hip_pitch: 0.185, l_knee: 0.6898, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0402, r_hip_yaw: 0.0084, r_hip_roll: 0.0281, r_hip_pitch: 0.311, r_knee: 0.7404, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0341}
- beat: 8.375
  pose: {head_pan: -0.0038, head_tilt: -0.1532, l_shoulder_pitch: -0.0081, l_shoulder_roll: 0.1321, l_elbow: 0.2609, r_shoulder_pitch: -0.0332, r_shoulder_roll: -0.1402, r_elbow: 0.3001, l_hip_yaw: 0.0094,
    l_hip_roll: -0.0458, l_hip_pitch: 0.186, l_knee: 0.6902, l_ankle_pitch: 0.4642, l_ankle_roll: 0.04, r_hip_yaw: 0.0064, r_hip_roll: 0.0285, r_hip_pitch: 0.3108, r_knee: 0.7398, r_ankle_pitch: 0.389,
    r_ankle_roll: -0.0343}
- beat: 8.5
  pose: {head_pan: -0.0038, head_tilt: -0.1514, l_shoulder_pitch: -0.0091, l_shoulder_roll: 0.1341, l_elbow: 0.2648, r_shoulder_pitch: -0.0276, r_shoulder_roll: -0.136, r_elbow: 0.297, l_hip_yaw: 0.0063,
    l_hip_roll: -0.0451, l_hip_pitch: 0.1875, l_knee: 0.6908, l_ankle_pitch: 0.4636, l_ankle_roll: 0.0397, r_hip_yaw: 0.0033, r_hip_roll: 0.0291, r_hip_pitch: 0.3105, r_knee: 0.7389, r_ankle_pitch: 0.3887,
    r_ankle_roll: -0.0346}
- beat: 8.625
  pose: {head_pan: -0.0038, head_tilt: -0.1499, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1373, l_elbow: 0.2778, r_shoulder_pitch: -0.0234, r_shoulder_roll: -0.134, r_elbow: 0.2963, l_hip_yaw: 0.0034,
    l_hip_roll: -0.0449, l_hip_pitch: 0.1882, l_knee: 0.6911, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0396, r_hip_yaw: 0.0004, r_hip_roll: 0.0293, r_hip_pitch: 0.3098, r_knee: 0.7385, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0347}
- beat: 8.75
  pose: {head_pan: -0.0036, head_tilt: -0.1494, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.1398, l_elbow: 0.2876, r_shoulder_pitch: -0.0228, r_shoulder_roll: -0.1341, r_elbow: 0.2976, l_hip_yaw: 0.0009,
    l_hip_roll: -0.0452, l_hip_pitch: 0.1879, l_knee: 0.6912, l_ankle_pitch: 0.4632, l_ankle_roll: 0.0396, r_hip_yaw: -0.0021, r_hip_roll: 0.029, r_hip_pitch: 0.3087, r_knee: 0.7387, r_ankle_pitch: 0.39,
    r_ankle_roll: -0.0346}
- beat: 8.875
  pose: {head_pan: -0.0035, head_tilt: -0.1495, l_shoulder_pitch: -0.0339, l_shoulder_roll: 0.141, l_elbow: 0.2913, r_shoulder_pitch: -0.0237, r_shoulder_roll: -0.1347, r_elbow: 0.2993, l_hip_yaw: -0.0011,
    l_hip_roll: -0.0456, l_hip_pitch: 0.1875, l_knee: 0.6912, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0398, r_hip_yaw: -0.0041, r_hip_roll: 0.0286, r_hip_pitch: 0.3077, r_knee: 0.739, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0345}
- beat: 9
  pose: {head_pan: -0.0034, head_tilt: -0.1496, l_shoulder_pitch: -0.037, l_shoulder_roll: 0.1416, l_elbow: 0.2928, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.1351, r_elbow: 0.3004, l_hip_yaw: -0.0025,
    l_hip_roll: -0.0459, l_hip_pitch: 0.1872, l_knee: 0.6912, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0399, r_hip_yaw: -0.0056, r_hip_roll: 0.0283, r_hip_pitch: 0.3069, r_knee: 0.7392, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0344}
- beat: 9.125
  pose: {head_pan: -0.0033, head_tilt: -0.1499, l_shoulder_pitch: -0.0395, l_shoulder_roll: 0.142, l_elbow: 0.2935, r_shoulder_pitch: -0.0256, r_shoulder_roll: -0.1357, r_elbow: 0.3016, l_hip_yaw: -0.0041,
    l_hip_roll: -0.0462, l_hip_pitch: 0.1868, l_knee: 0.6913, l_ankle_pitch: 0.4633, l_ankle_roll: 0.04, r_hip_yaw: -0.0071, r_hip_roll: 0.0281, r_hip_pitch: 0.3061, r_knee: 0.7395, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0343}
- beat: 9.25
  pose: {head_pan: -0.0031, head_tilt: -0.1503, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.1426, l_elbow: 0.2944, r_shoulder_pitch: -0.0274, r_shoulder_roll: -0.1366, r_elbow: 0.3035, l_hip_yaw: -0.0067,
    l_hip_roll: -0.0467, l_hip_pitch: 0.1862, l_knee: 0.6914, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0402, r_hip_yaw: -0.0098, r_hip_roll: 0.0276, r_hip_pitch: 0.3047, r_knee: 0.7398, r_ankle_pitch: 0.3934,
    r_ankle_roll: -0.0341}
- beat: 9.375
  pose: {head_pan: -0.0028, head_tilt: -0.1506, l_shoulder_pitch: -0.0469, l_shoulder_roll: 0.1434, l_elbow: 0.2956, r_shoulder_pitch: -0.0297, r_shoulder_roll: -0.1383, r_elbow: 0.3061, l_hip_yaw: -0.0107,
    l_hip_roll: -0.0473, l_hip_pitch: 0.1855, l_knee: 0.6916, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0404, r_hip_yaw: -0.0138, r_hip_roll: 0.0269, r_hip_pitch: 0.3027, r_knee: 0.7403, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0338}
- beat: 9.5
  pose: {head_pan: -0.0023, head_tilt: -0.1505, l_shoulder_pitch: -0.0502, l_shoulder_roll: 0.1441, l_elbow: 0.2975, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1409, r_elbow: 0.3084, l_hip_yaw: -0.015,
    l_hip_roll: -0.0478, l_hip_pitch: 0.185, l_knee: 0.692, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0407, r_hip_yaw: -0.0182, r_hip_roll: 0.0264, r_hip_pitch: 0.3005, r_knee: 0.7406, r_ankle_pitch: 0.3964,
    r_ankle_roll: -0.0336}
- beat: 9.625
  pose: {head_pan: -0.0018, head_tilt: -0.1504, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.144, l_elbow: 0.2991, r_shoulder_pitch: -0.029, r_shoulder_roll: -0.1439, r_elbow: 0.3096, l_hip_yaw: -0.0185,
    l_hip_roll: -0.0481, l_hip_pitch: 0.1846, l_knee: 0.6925, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0409, r_hip_yaw: -0.0219, r_hip_roll: 0.0261, r_hip_pitch: 0.2986, r_knee: 0.7407, r_ankle_pitch: 0.3975,
    r_ankle_roll: -0.0334}
- beat: 9.75
  pose: {head_pan: -0.0014, head_tilt: -0.1499, l_shoulder_pitch: -0.0518, l_shoulder_roll: 0.1433, l_elbow: 0.2999, r_shoulder_pitch: -0.0279, r_shoulder_roll: -0.1455, r_elbow: 0.3105, l_hip_yaw: -0.0214,
    l_hip_roll: -0.0484, l_hip_pitch: 0.1847, l_knee: 0.6928, l_ankle_pitch: 0.463, l_ankle_roll: 0.041, r_hip_yaw: -0.0248, r_hip_roll: 0.0257, r_hip_pitch: 0.2975, r_knee: 0.7407, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.0332}
- beat: 9.875
  pose: {head_pan: -0.0011, head_tilt: -0.1496, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.1426, l_elbow: 0.2993, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.146, r_elbow: 0.3108, l_hip_yaw: -0.0234,
    l_hip_roll: -0.0487, l_hip_pitch: 0.185, l_knee: 0.6929, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0412, r_hip_yaw: -0.0268, r_hip_roll: 0.0254, r_hip_pitch: 0.297, r_knee: 0.7407, r_ankle_pitch: 0.3985,
    r_ankle_roll: -0.033}
- beat: 10
  pose: {head_pan: -0.0009, head_tilt: -0.1494, l_shoulder_pitch: -0.0486, l_shoulder_roll: 0.142, l_elbow: 0.2984, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.1462, r_elbow: 0.3108, l_hip_yaw: -0.0246,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1851, l_knee: 0.6929, l_ankle_pitch: 0.4625, l_ankle_roll: 0.0412, r_hip_yaw: -0.0279, r_hip_roll: 0.0252, r_hip_pitch: 0.2967, r_knee: 0.7407, r_ankle_pitch: 0.3987,
    r_ankle_roll: -0.0329}
- beat: 10.125
  pose: {head_pan: -0.0008, head_tilt: -0.1493, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.1415, l_elbow: 0.2969, r_shoulder_pitch: -0.0271, r_shoulder_roll: -0.1463, r_elbow: 0.3105, l_hip_yaw: -0.0258,
    l_hip_roll: -0.0491, l_hip_pitch: 0.1854, l_knee: 0.693, l_ankle_pitch: 0.4623, l_ankle_roll: 0.0413, r_hip_yaw: -0.0291, r_hip_roll: 0.025, r_hip_pitch: 0.2965, r_knee: 0.7407, r_ankle_pitch: 0.3989,
    r_ankle_roll: -0.0328}
- beat: 10.25
  pose: {head_pan: -0.0005, head_tilt: -0.1491, l_shoulder_pitch: -0.0433, l_shoulder_roll: 0.1405, l_elbow: 0.2938, r_shoulder_pitch: -0.0267, r_shoulder_roll: -0.1464, r_elbow: 0.3098, l_hip_yaw: -0.0278,
    l_hip_roll: -0.0495, l_hip_pitch: 0.1858, l_knee: 0.693, l_ankle_pitch: 0.4619, l_ankle_roll: 0.0415, r_hip_yaw: -0.0311, r_hip_roll: 0.0246, r_hip_pitch: 0.2962, r_knee: 0.7407, r_ankle_pitch: 0.3992,
    r_ankle_roll: -0.0327}
- beat: 10.375
  pose: {head_pan: 0.0, head_tilt: -0.1485, l_shoulder_pitch: -0.0379, l_shoulder_roll: 0.1392, l_elbow: 0.2886, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.1466, r_elbow: 0.3083, l_hip_yaw: -0.0308,
    l_hip_roll: -0.05, l_hip_pitch: 0.1866, l_knee: 0.693, l_ankle_pitch: 0.4612, l_ankle_roll: 0.0417, r_hip_yaw: -0.0342, r_hip_roll: 0.024, r_hip_pitch: 0.2959, r_knee: 0.7406, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0324}
- beat: 10.5
  pose: {head_pan: 0.0005, head_tilt: -0.1477, l_shoulder_pitch: -0.0327, l_shoulder_roll: 0.1381, l_elbow: 0.2847, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.1474, r_elbow: 0.3075, l_hip_yaw: -0.0342,
    l_hip_roll: -0.0505, l_hip_pitch: 0.1877, l_knee: 0.693, l_ankle_pitch: 0.4603, l_ankle_roll: 0.0419, r_hip_yaw: -0.0375, r_hip_roll: 0.0235, r_hip_pitch: 0.2957, r_knee: 0.7405, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.0321}
- beat: 10.625
  pose: {head_pan: 0.0005, head_tilt: -0.1477, l_shoulder_pitch: -0.0296, l_shoulder_roll: 0.1383, l_elbow: 0.2848, r_shoulder_pitch: -0.0265, r_shoulder_roll: -0.1486, r_elbow: 0.3085, l_hip_yaw: -0.0368,
    l_hip_roll: -0.0508, l_hip_pitch: 0.1887, l_knee: 0.6931, l_ankle_pitch: 0.4596, l_ankle_roll: 0.042, r_hip_yaw: -0.0401, r_hip_roll: 0.0232, r_hip_pitch: 0.2956, r_knee: 0.7402, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.032}
- beat: 10.75
  pose: {head_pan: -0.0002, head_tilt: -0.1482, l_shoulder_pitch: -0.028, l_shoulder_roll: 0.1395, l_elbow: 0.2873, r_shoulder_pitch: -0.0268, r_shoulder_roll: -0.1496, r_elbow: 0.3086, l_hip_yaw: -0.0388,
    l_hip_roll: -0.0507, l_hip_pitch: 0.1896, l_knee: 0.6933, l_ankle_pitch: 0.4592, l_ankle_roll: 0.042, r_hip_yaw: -0.0421, r_hip_roll: 0.0232, r_hip_pitch: 0.2955, r_knee: 0.7398, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.032}
- beat: 10.875
  pose: {head_pan: -0.0009, head_tilt: -0.1484, l_shoulder_pitch: -0.0264, l_shoulder_roll: 0.1401, l_elbow: 0.2866, r_shoulder_pitch: -0.0266, r_shoulder_roll: -0.1501, r_elbow: 0.3078, l_hip_yaw: -0.0396,
    l_hip_roll: -0.0505, l_hip_pitch: 0.1902, l_knee: 0.6935, l_ankle_pitch: 0.459, l_ankle_roll: 0.0419, r_hip_yaw: -0.0429, r_hip_roll: 0.0234, r_hip_pitch: 0.2956, r_knee: 0.7395, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.032}
- beat: 11
  pose: {head_pan: -0.0014, head_tilt: -0.1484, l_shoulder_pitch: -0.0248, l_shoulder_roll: 0.1402, l_elbow: 0.2845, r_shoulder_pitch: -0.0263, r_shoulder_roll: -0.1504, r_elbow: 0.3073, l_hip_yaw: -0.0399,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1907, l_knee: 0.6935, l_ankle_pitch: 0.4589, l_ankle_roll: 0.0419, r_hip_yaw: -0.0432, r_hip_roll: 0.0236, r_hip_pitch: 0.2957, r_knee: 0.7392, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0321}
- beat: 11.125
  pose: {head_pan: -0.002, head_tilt: -0.1481, l_shoulder_pitch: -0.0221, l_shoulder_roll: 0.1399, l_elbow: 0.2792, r_shoulder_pitch: -0.0259, r_shoulder_roll: -0.1507, r_elbow: 0.307, l_hip_yaw: -0.0397,
    l_hip_roll: -0.0501, l_hip_pitch: 0.1911, l_knee: 0.6936, l_ankle_pitch: 0.4587, l_ankle_roll: 0.0418, r_hip_yaw: -0.043, r_hip_roll: 0.0238, r_hip_pitch: 0.2962, r_knee: 0.739, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0321}
- beat: 11.25
  pose: {head_pan: -0.003, head_tilt: -0.1474, l_shoulder_pitch: -0.0164, l_shoulder_roll: 0.1392, l_elbow: 0.2675, r_shoulder_pitch: -0.0252, r_shoulder_roll: -0.1514, r_elbow: 0.3071, l_hip_yaw: -0.0388,
    l_hip_roll: -0.0499, l_hip_pitch: 0.192, l_knee: 0.6935, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0418, r_hip_yaw: -0.042, r_hip_roll: 0.024, r_hip_pitch: 0.2972, r_knee: 0.7386, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0322}
- beat: 11.375
  pose: {head_pan: -0.0044, head_tilt: -0.1455, l_shoulder_pitch: -0.0065, l_shoulder_roll: 0.1376, l_elbow: 0.2471, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.1535, r_elbow: 0.3092, l_hip_yaw: -0.0356,
    l_hip_roll: -0.0495, l_hip_pitch: 0.1934, l_knee: 0.6931, l_ankle_pitch: 0.458, l_ankle_roll: 0.0417, r_hip_yaw: -0.0387, r_hip_roll: 0.0244, r_hip_pitch: 0.2997, r_knee: 0.738, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0323}
- beat: 11.5
  pose: {head_pan: -0.0056, head_tilt: -0.143, l_shoulder_pitch: -0.0008, l_shoulder_roll: 0.136, l_elbow: 0.2366, r_shoulder_pitch: -0.0201, r_shoulder_roll: -0.1577, r_elbow: 0.3141, l_hip_yaw: -0.0284,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1947, l_knee: 0.6923, l_ankle_pitch: 0.4578, l_ankle_roll: 0.0416, r_hip_yaw: -0.0313, r_hip_roll: 0.0251, r_hip_pitch: 0.3037, r_knee: 0.7375, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0325}
- beat: 11.625
  pose: {head_pan: -0.0059, head_tilt: -0.1421, l_shoulder_pitch: 0.0011, l_shoulder_roll: 0.1355, l_elbow: 0.2423, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1615, r_elbow: 0.3213, l_hip_yaw: -0.0187,
    l_hip_roll: -0.0483, l_hip_pitch: 0.195, l_knee: 0.6915, l_ankle_pitch: 0.4582, l_ankle_roll: 0.0414, r_hip_yaw: -0.0216, r_hip_roll: 0.0258, r_hip_pitch: 0.3078, r_knee: 0.7373, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.0327}
- beat: 11.75
  pose: {head_pan: -0.0061, head_tilt: -0.143, l_shoulder_pitch: 0.0021, l_shoulder_roll: 0.1369, l_elbow: 0.2525, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.164, r_elbow: 0.3299, l_hip_yaw: -0.0094,
    l_hip_roll: -0.0473, l_hip_pitch: 0.1944, l_knee: 0.6911, l_ankle_pitch: 0.4591, l_ankle_roll: 0.0411, r_hip_yaw: -0.0122, r_hip_roll: 0.0269, r_hip_pitch: 0.3108, r_knee: 0.7371, r_ankle_pitch: 0.3889,
    r_ankle_roll: -0.0331}
- beat: 11.875
  pose: {head_pan: -0.0064, head_tilt: -0.1439, l_shoulder_pitch: 0.0013, l_shoulder_roll: 0.1384, l_elbow: 0.2587, r_shoulder_pitch: -0.0211, r_shoulder_roll: -0.1663, r_elbow: 0.3382, l_hip_yaw: -0.0028,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1937, l_knee: 0.691, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0407, r_hip_yaw: -0.0056, r_hip_roll: 0.0279, r_hip_pitch: 0.3124, r_knee: 0.7369, r_ankle_pitch: 0.3873,
    r_ankle_roll: -0.0335}
- beat: 12
  pose: {head_pan: -0.0066, head_tilt: -0.1444, l_shoulder_pitch: 0.0002, l_shoulder_roll: 0.1394, l_elbow: 0.2618, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1681, r_elbow: 0.3442, l_hip_yaw: 0.0013,
    l_hip_roll: -0.0456, l_hip_pitch: 0.1933, l_knee: 0.6909, l_ankle_pitch: 0.4607, l_ankle_roll: 0.0405, r_hip_yaw: -0.0015, r_hip_roll: 0.0286, r_hip_pitch: 0.3134, r_knee: 0.7368, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0337}
- beat: 12.125
  pose: {head_pan: -0.0067, head_tilt: -0.1449, l_shoulder_pitch: -0.0016, l_shoulder_roll: 0.1401, l_elbow: 0.2644, r_shoulder_pitch: -0.0249, r_shoulder_roll: -0.1702, r_elbow: 0.3509, l_hip_yaw: 0.0052,
    l_hip_roll: -0.045, l_hip_pitch: 0.1927, l_knee: 0.6909, l_ankle_pitch: 0.4614, l_ankle_roll: 0.0403, r_hip_yaw: 0.0025, r_hip_roll: 0.0292, r_hip_pitch: 0.3142, r_knee: 0.7366, r_ankle_pitch: 0.3856,
    r_ankle_roll: -0.034}
- beat: 12.25
  pose: {head_pan: -0.007, head_tilt: -0.1457, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.141, l_elbow: 0.2684, r_shoulder_pitch: -0.0278, r_shoulder_roll: -0.1738, r_elbow: 0.3611, l_hip_yaw: 0.0114,
    l_hip_roll: -0.044, l_hip_pitch: 0.1918, l_knee: 0.691, l_ankle_pitch: 0.4625, l_ankle_roll: 0.04, r_hip_yaw: 0.0087, r_hip_roll: 0.0302, r_hip_pitch: 0.3154, r_knee: 0.7364, r_ankle_pitch: 0.3844,
    r_ankle_roll: -0.0343}
- beat: 12.375
  pose: {head_pan: -0.0074, head_tilt: -0.1469, l_shoulder_pitch: -0.0101, l_shoulder_roll: 0.1408, l_elbow: 0.2753, r_shoulder_pitch: -0.0292, r_shoulder_roll: -0.1778, r_elbow: 0.3693, l_hip_yaw: 0.0196,
    l_hip_roll: -0.0428, l_hip_pitch: 0.1905, l_knee: 0.6909, l_ankle_pitch: 0.4639, l_ankle_roll: 0.0396, r_hip_yaw: 0.0169, r_hip_roll: 0.0314, r_hip_pitch: 0.317, r_knee: 0.7363, r_ankle_pitch: 0.3828,
    r_ankle_roll: -0.0346}
- beat: 12.5
  pose: {head_pan: -0.0081, head_tilt: -0.1485, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.1387, l_elbow: 0.2858, r_shoulder_pitch: -0.024, r_shoulder_roll: -0.1784, r_elbow: 0.3631, l_hip_yaw: 0.0282,
    l_hip_roll: -0.0418, l_hip_pitch: 0.1901, l_knee: 0.6905, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0393, r_hip_yaw: 0.0255, r_hip_roll: 0.0323, r_hip_pitch: 0.3197, r_knee: 0.736, r_ankle_pitch: 0.3807,
    r_ankle_roll: -0.0349}
- beat: 12.625
  pose: {head_pan: -0.0083, head_tilt: -0.1494, l_shoulder_pitch: -0.0173, l_shoulder_roll: 0.1391, l_elbow: 0.2962, r_shoulder_pitch: -0.0195, r_shoulder_roll: -0.1788, r_elbow: 0.3562, l_hip_yaw: 0.0366,
    l_hip_roll: -0.0414, l_hip_pitch: 0.1901, l_knee: 0.6897, l_ankle_pitch: 0.4653, l_ankle_roll: 0.039, r_hip_yaw: 0.034, r_hip_roll: 0.0326, r_hip_pitch: 0.3232, r_knee: 0.7359, r_ankle_pitch: 0.3784,
    r_ankle_roll: -0.035}
- beat: 12.75
  pose: {head_pan: -0.0083, head_tilt: -0.1499, l_shoulder_pitch: -0.0159, l_shoulder_roll: 0.1421, l_elbow: 0.3045, r_shoulder_pitch: -0.0185, r_shoulder_roll: -0.1793, r_elbow: 0.3551, l_hip_yaw: 0.0417,
    l_hip_roll: -0.0411, l_hip_pitch: 0.1903, l_knee: 0.6892, l_ankle_pitch: 0.4654, l_ankle_roll: 0.0388, r_hip_yaw: 0.0393, r_hip_roll: 0.0328, r_hip_pitch: 0.3255, r_knee: 0.7359, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0351}
- beat: 12.875
  pose: {head_pan: -0.0083, head_tilt: -0.1501, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1445, l_elbow: 0.31, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.1798, r_elbow: 0.3567, l_hip_yaw: 0.0442,
    l_hip_roll: -0.0411, l_hip_pitch: 0.1904, l_knee: 0.6889, l_ankle_pitch: 0.4654, l_ankle_roll: 0.0388, r_hip_yaw: 0.0417, r_hip_roll: 0.0328, r_hip_pitch: 0.3267, r_knee: 0.7359, r_ankle_pitch: 0.3762,
    r_ankle_roll: -0.0352}
- beat: 13
  pose: {head_pan: -0.0083, head_tilt: -0.1503, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.1459, l_elbow: 0.3135, r_shoulder_pitch: -0.0194, r_shoulder_roll: -0.1802, r_elbow: 0.3587, l_hip_yaw: 0.0454,
    l_hip_roll: -0.0412, l_hip_pitch: 0.1905, l_knee: 0.6887, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0387, r_hip_yaw: 0.0429, r_hip_roll: 0.0327, r_hip_pitch: 0.3273, r_knee: 0.7359, r_ankle_pitch: 0.3758,
    r_ankle_roll: -0.0352}
- beat: 13.125
  pose: {head_pan: -0.0082, head_tilt: -0.1505, l_shoulder_pitch: -0.0138, l_shoulder_roll: 0.1473, l_elbow: 0.3167, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.1808, r_elbow: 0.3615, l_hip_yaw: 0.0464,
    l_hip_roll: -0.0413, l_hip_pitch: 0.1905, l_knee: 0.6884, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0388, r_hip_yaw: 0.044, r_hip_roll: 0.0325, r_hip_pitch: 0.3278, r_knee: 0.7361, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0351}
- beat: 13.25
  pose: {head_pan: -0.0078, head_tilt: -0.151, l_shoulder_pitch: -0.0142, l_shoulder_roll: 0.1494, l_elbow: 0.3218, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.1816, r_elbow: 0.3666, l_hip_yaw: 0.0479,
    l_hip_roll: -0.0417, l_hip_pitch: 0.1902, l_knee: 0.688, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0388, r_hip_yaw: 0.0455, r_hip_roll: 0.0321, r_hip_pitch: 0.3285, r_knee: 0.7365, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.035}
- beat: 13.375
  pose: {head_pan: -0.0068, head_tilt: -0.1522, l_shoulder_pitch: -0.0165, l_shoulder_roll: 0.1524, l_elbow: 0.3275, r_shoulder_pitch: -0.0259, r_shoulder_roll: -0.1822, r_elbow: 0.3728, l_hip_yaw: 0.0497,
    l_hip_roll: -0.0426, l_hip_pitch: 0.1892, l_knee: 0.6872, l_ankle_pitch: 0.4652, l_ankle_roll: 0.039, r_hip_yaw: 0.0472, r_hip_roll: 0.0312, r_hip_pitch: 0.329, r_knee: 0.7375, r_ankle_pitch: 0.3758,
    r_ankle_roll: -0.0348}
- beat: 13.5
  pose: {head_pan: -0.0054, head_tilt: -0.1536, l_shoulder_pitch: -0.019, l_shoulder_roll: 0.1541, l_elbow: 0.3292, r_shoulder_pitch: -0.0281, r_shoulder_roll: -0.1818, r_elbow: 0.3746, l_hip_yaw: 0.0499,
    l_hip_roll: -0.0443, l_hip_pitch: 0.1879, l_knee: 0.6861, l_ankle_pitch: 0.465, l_ankle_roll: 0.0395, r_hip_yaw: 0.0475, r_hip_roll: 0.0295, r_hip_pitch: 0.3291, r_knee: 0.7391, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0343}
- beat: 13.625
  pose: {head_pan: -0.0042, head_tilt: -0.1534, l_shoulder_pitch: -0.0202, l_shoulder_roll: 0.1533, l_elbow: 0.3271, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.1833, r_elbow: 0.3796, l_hip_yaw: 0.0482,
    l_hip_roll: -0.0462, l_hip_pitch: 0.1878, l_knee: 0.6849, l_ankle_pitch: 0.4641, l_ankle_roll: 0.0402, r_hip_yaw: 0.0457, r_hip_roll: 0.0276, r_hip_pitch: 0.3295, r_knee: 0.7403, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.0337}
- beat: 13.75
  pose: {head_pan: -0.0035, head_tilt: -0.1524, l_shoulder_pitch: -0.0226, l_shoulder_roll: 0.1519, l_elbow: 0.3243, r_shoulder_pitch: -0.0328, r_shoulder_roll: -0.1863, r_elbow: 0.3849, l_hip_yaw: 0.0469,
    l_hip_roll: -0.0478, l_hip_pitch: 0.1881, l_knee: 0.684, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0408, r_hip_yaw: 0.0445, r_hip_roll: 0.026, r_hip_pitch: 0.3302, r_knee: 0.7411, r_ankle_pitch: 0.3784,
    r_ankle_roll: -0.0331}
- beat: 13.875
  pose: {head_pan: -0.0028, head_tilt: -0.1518, l_shoulder_pitch: -0.0246, l_shoulder_roll: 0.151, l_elbow: 0.3223, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.1885, r_elbow: 0.3866, l_hip_yaw: 0.0462,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1883, l_knee: 0.6833, l_ankle_pitch: 0.4627, l_ankle_roll: 0.0412, r_hip_yaw: 0.0438, r_hip_roll: 0.0249, r_hip_pitch: 0.3307, r_knee: 0.7417, r_ankle_pitch: 0.3788,
    r_ankle_roll: -0.0327}
- beat: 14
  pose: {head_pan: -0.0024, head_tilt: -0.1516, l_shoulder_pitch: -0.0257, l_shoulder_roll: 0.1505, l_elbow: 0.3211, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1897, r_elbow: 0.3868, l_hip_yaw: 0.0457,
    l_hip_roll: -0.0497, l_hip_pitch: 0.1883, l_knee: 0.6829, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0415, r_hip_yaw: 0.0434, r_hip_roll: 0.0242, r_hip_pitch: 0.331, r_knee: 0.7422, r_ankle_pitch: 0.379,
    r_ankle_roll: -0.0324}
- beat: 14.125
  pose: {head_pan: -0.0019, head_tilt: -0.1514, l_shoulder_pitch: -0.0264, l_shoulder_roll: 0.1501, l_elbow: 0.3198, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1907, r_elbow: 0.3864, l_hip_yaw: 0.0451,
    l_hip_roll: -0.0505, l_hip_pitch: 0.1884, l_knee: 0.6823, l_ankle_pitch: 0.4619, l_ankle_roll: 0.0418, r_hip_yaw: 0.0427, r_hip_roll: 0.0233, r_hip_pitch: 0.3314, r_knee: 0.7426, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0321}
- beat: 14.25
  pose: {head_pan: -0.001, head_tilt: -0.1511, l_shoulder_pitch: -0.0267, l_shoulder_roll: 0.1494, l_elbow: 0.3177, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.1925, r_elbow: 0.3857, l_hip_yaw: 0.0436,
    l_hip_roll: -0.0521, l_hip_pitch: 0.1887, l_knee: 0.6814, l_ankle_pitch: 0.461, l_ankle_roll: 0.0424, r_hip_yaw: 0.0413, r_hip_roll: 0.0218, r_hip_pitch: 0.332, r_knee: 0.7435, r_ankle_pitch: 0.3798,
    r_ankle_roll: -0.0315}
- beat: 14.375
  pose: {head_pan: 0.0005, head_tilt: -0.1506, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1485, l_elbow: 0.315, r_shoulder_pitch: -0.0264, r_shoulder_roll: -0.1953, r_elbow: 0.3849, l_hip_yaw: 0.0399,
    l_hip_roll: -0.0548, l_hip_pitch: 0.1898, l_knee: 0.68, l_ankle_pitch: 0.4592, l_ankle_roll: 0.0434, r_hip_yaw: 0.0376, r_hip_roll: 0.0191, r_hip_pitch: 0.333, r_knee: 0.7447, r_ankle_pitch: 0.3807,
    r_ankle_roll: -0.0306}
- beat: 14.5
  pose: {head_pan: 0.0018, head_tilt: -0.1489, l_shoulder_pitch: -0.0209, l_shoulder_roll: 0.1459, l_elbow: 0.3124, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.1979, r_elbow: 0.3799, l_hip_yaw: 0.0318,
    l_hip_roll: -0.058, l_hip_pitch: 0.192, l_knee: 0.6786, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0446, r_hip_yaw: 0.0296, r_hip_roll: 0.016, r_hip_pitch: 0.3335, r_knee: 0.7458, r_ankle_pitch: 0.3822,
    r_ankle_roll: -0.0294}
- beat: 14.625
  pose: {head_pan: 0.003, head_tilt: -0.1467, l_shoulder_pitch: -0.017, l_shoulder_roll: 0.1408, l_elbow: 0.3095, r_shoulder_pitch: -0.0249, r_shoulder_roll: -0.1964, r_elbow: 0.3676, l_hip_yaw: 0.0222,
    l_hip_roll: -0.0609, l_hip_pitch: 0.1941, l_knee: 0.6776, l_ankle_pitch: 0.4539, l_ankle_roll: 0.0457, r_hip_yaw: 0.02, r_hip_roll: 0.0131, r_hip_pitch: 0.3331, r_knee: 0.7467, r_ankle_pitch: 0.3841,
    r_ankle_roll: -0.0284}
- beat: 14.75
  pose: {head_pan: 0.0045, head_tilt: -0.1462, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.1366, l_elbow: 0.3055, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1929, r_elbow: 0.3574, l_hip_yaw: 0.0154,
    l_hip_roll: -0.0633, l_hip_pitch: 0.1949, l_knee: 0.6767, l_ankle_pitch: 0.4523, l_ankle_roll: 0.0466, r_hip_yaw: 0.0133, r_hip_roll: 0.0108, r_hip_pitch: 0.3324, r_knee: 0.7478, r_ankle_pitch: 0.386,
    r_ankle_roll: -0.0275}
- beat: 14.875
  pose: {head_pan: 0.0056, head_tilt: -0.1465, l_shoulder_pitch: -0.0123, l_shoulder_roll: 0.1344, l_elbow: 0.3017, r_shoulder_pitch: -0.0252, r_shoulder_roll: -0.1903, r_elbow: 0.3518, l_hip_yaw: 0.0117,
    l_hip_roll: -0.0648, l_hip_pitch: 0.195, l_knee: 0.6761, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0471, r_hip_yaw: 0.0095, r_hip_roll: 0.0093, r_hip_pitch: 0.3318, r_knee: 0.7487, r_ankle_pitch: 0.3872,
    r_ankle_roll: -0.027}
- beat: 15
  pose: {head_pan: 0.0063, head_tilt: -0.1469, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1334, l_elbow: 0.2992, r_shoulder_pitch: -0.0252, r_shoulder_roll: -0.1888, r_elbow: 0.3488, l_hip_yaw: 0.0096,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1949, l_knee: 0.6758, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0473, r_hip_yaw: 0.0074, r_hip_roll: 0.0085, r_hip_pitch: 0.3315, r_knee: 0.7492, r_ankle_pitch: 0.3879,
    r_ankle_roll: -0.0268}
- beat: 15.125
  pose: {head_pan: 0.0069, head_tilt: -0.1472, l_shoulder_pitch: -0.0104, l_shoulder_roll: 0.1326, l_elbow: 0.2964, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1872, r_elbow: 0.346, l_hip_yaw: 0.0078,
    l_hip_roll: -0.0663, l_hip_pitch: 0.1949, l_knee: 0.6755, l_ankle_pitch: 0.4505, l_ankle_roll: 0.0476, r_hip_yaw: 0.0056, r_hip_roll: 0.0077, r_hip_pitch: 0.3311, r_knee: 0.7497, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0265}
- beat: 15.25
  pose: {head_pan: 0.008, head_tilt: -0.1479, l_shoulder_pitch: -0.0092, l_shoulder_roll: 0.1315, l_elbow: 0.2918, r_shoulder_pitch: -0.0243, r_shoulder_roll: -0.1847, r_elbow: 0.3414, l_hip_yaw: 0.005,
    l_hip_roll: -0.0675, l_hip_pitch: 0.1947, l_knee: 0.675, l_ankle_pitch: 0.4499, l_ankle_roll: 0.0479, r_hip_yaw: 0.0027, r_hip_roll: 0.0065, r_hip_pitch: 0.3306, r_knee: 0.7505, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0262}
- beat: 15.375
  pose: {head_pan: 0.0096, head_tilt: -0.1487, l_shoulder_pitch: -0.0078, l_shoulder_roll: 0.1306, l_elbow: 0.2845, r_shoulder_pitch: -0.0226, r_shoulder_roll: -0.181, r_elbow: 0.3347, l_hip_yaw: 0.0015,
    l_hip_roll: -0.0691, l_hip_pitch: 0.1944, l_knee: 0.6744, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0484, r_hip_yaw: -0.0008, r_hip_roll: 0.005, r_hip_pitch: 0.3298, r_knee: 0.7517, r_ankle_pitch: 0.3911,
    r_ankle_roll: -0.0257}
- beat: 15.5
  pose: {head_pan: 0.0115, head_tilt: -0.1492, l_shoulder_pitch: -0.0051, l_shoulder_roll: 0.1301, l_elbow: 0.2743, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1769, r_elbow: 0.3302, l_hip_yaw: -0.0017,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1936, l_knee: 0.6739, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0488, r_hip_yaw: -0.004, r_hip_roll: 0.0035, r_hip_pitch: 0.3288, r_knee: 0.7529, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0253}
- beat: 15.625
  pose: {head_pan: 0.0131, head_tilt: -0.151, l_shoulder_pitch: -0.0004, l_shoulder_roll: 0.129, l_elbow: 0.2646, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1738, r_elbow: 0.3282, l_hip_yaw: -0.0054,
    l_hip_roll: -0.0721, l_hip_pitch: 0.1921, l_knee: 0.6736, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0493, r_hip_yaw: -0.0078, r_hip_roll: 0.0019, r_hip_pitch: 0.3268, r_knee: 0.7544, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0248}
- beat: 15.75
  pose: {head_pan: 0.0144, head_tilt: -0.1535, l_shoulder_pitch: 0.0022, l_shoulder_roll: 0.1278, l_elbow: 0.2606, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1714, r_elbow: 0.3198, l_hip_yaw: -0.0083,
    l_hip_roll: -0.0737, l_hip_pitch: 0.1905, l_knee: 0.6732, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0498, r_hip_yaw: -0.0109, r_hip_roll: 0.0003, r_hip_pitch: 0.3249, r_knee: 0.7559, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0243}
- beat: 15.875
  pose: {head_pan: 0.0153, head_tilt: -0.1551, l_shoulder_pitch: 0.0022, l_shoulder_roll: 0.1269, l_elbow: 0.2606, r_shoulder_pitch: -0.0186, r_shoulder_roll: -0.17, r_elbow: 0.3125, l_hip_yaw: -0.01, l_hip_roll: -0.0749,
    l_hip_pitch: 0.1894, l_knee: 0.6728, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0502, r_hip_yaw: -0.0126, r_hip_roll: -0.001, r_hip_pitch: 0.3239, r_knee: 0.7571, r_ankle_pitch: 0.398, r_ankle_roll: -0.0239}
- beat: 16
  pose: {head_pan: 0.0158, head_tilt: -0.156, l_shoulder_pitch: 0.0017, l_shoulder_roll: 0.1263, l_elbow: 0.2615, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1694, r_elbow: 0.3087, l_hip_yaw: -0.011,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1887, l_knee: 0.6725, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0504, r_hip_yaw: -0.0136, r_hip_roll: -0.0018, r_hip_pitch: 0.3233, r_knee: 0.7578, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0236}
