# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_025_028
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 25-28, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0158, head_tilt: -0.156, l_shoulder_pitch: 0.0017, l_shoulder_roll: 0.1263, l_elbow: 0.2615, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1694, r_elbow: 0.3087, l_hip_yaw: -0.011,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1887, l_knee: 0.6725, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0504, r_hip_yaw: -0.0136, r_hip_roll: -0.0018, r_hip_pitch: 0.3233, r_knee: 0.7578, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0236}
- beat: 0.125
  pose: {head_pan: 0.0163, head_tilt: -0.157, l_shoulder_pitch: 0.0003, l_shoulder_roll: 0.1257, l_elbow: 0.2634, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.1693, r_elbow: 0.3073, l_hip_yaw: -0.0121,
    l_hip_roll: -0.0766, l_hip_pitch: 0.1879, l_knee: 0.6723, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0507, r_hip_yaw: -0.0147, r_hip_roll: -0.0026, r_hip_pitch: 0.3226, r_knee: 0.7586, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0233}
- beat: 0.25
  pose: {head_pan: 0.0169, head_tilt: -0.1588, l_shoulder_pitch: -0.003, l_shoulder_roll: 0.1246, l_elbow: 0.2675, r_shoulder_pitch: -0.0217, r_shoulder_roll: -0.1698, r_elbow: 0.3081, l_hip_yaw: -0.0142,
    l_hip_roll: -0.0779, l_hip_pitch: 0.1864, l_knee: 0.6719, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0512, r_hip_yaw: -0.017, r_hip_roll: -0.004, r_hip_pitch: 0.3212, r_knee: 0.7599, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0228}
- beat: 0.375
  pose: {head_pan: 0.0176, head_tilt: -0.1618, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1235, l_elbow: 0.2759, r_shoulder_pitch: -0.0299, r_shoulder_roll: -0.1719, r_elbow: 0.3157, l_hip_yaw: -0.0183,
    l_hip_roll: -0.0799, l_hip_pitch: 0.1839, l_knee: 0.6716, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0519, r_hip_yaw: -0.0212, r_hip_roll: -0.006, r_hip_pitch: 0.3182, r_knee: 0.7617, r_ankle_pitch: 0.4044,
    r_ankle_roll: -0.022}
- beat: 0.5
  pose: {head_pan: 0.0186, head_tilt: -0.1648, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1243, l_elbow: 0.2877, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.1744, r_elbow: 0.322, l_hip_yaw: -0.0238,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1809, l_knee: 0.6719, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0525, r_hip_yaw: -0.0269, r_hip_roll: -0.0075, r_hip_pitch: 0.3137, r_knee: 0.7634, r_ankle_pitch: 0.408,
    r_ankle_roll: -0.0214}
- beat: 0.625
  pose: {head_pan: 0.02, head_tilt: -0.1675, l_shoulder_pitch: -0.035, l_shoulder_roll: 0.1266, l_elbow: 0.2991, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1728, r_elbow: 0.3119, l_hip_yaw: -0.0286, l_hip_roll: -0.0819,
    l_hip_pitch: 0.1791, l_knee: 0.6724, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0526, r_hip_yaw: -0.0318, r_hip_roll: -0.0081, r_hip_pitch: 0.3103, r_knee: 0.7641, r_ankle_pitch: 0.4104, r_ankle_roll: -0.0212}
- beat: 0.75
  pose: {head_pan: 0.0205, head_tilt: -0.1697, l_shoulder_pitch: -0.0418, l_shoulder_roll: 0.1298, l_elbow: 0.3128, r_shoulder_pitch: -0.0361, r_shoulder_roll: -0.1695, r_elbow: 0.2909, l_hip_yaw: -0.0333,
    l_hip_roll: -0.0821, l_hip_pitch: 0.1792, l_knee: 0.6728, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0526, r_hip_yaw: -0.0366, r_hip_roll: -0.0083, r_hip_pitch: 0.3084, r_knee: 0.7639, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0212}
- beat: 0.875
  pose: {head_pan: 0.0205, head_tilt: -0.1713, l_shoulder_pitch: -0.0461, l_shoulder_roll: 0.1322, l_elbow: 0.3242, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.168, r_elbow: 0.2759, l_hip_yaw: -0.0374,
    l_hip_roll: -0.0824, l_hip_pitch: 0.1796, l_knee: 0.6731, l_ankle_pitch: 0.4491, l_ankle_roll: 0.0526, r_hip_yaw: -0.0406, r_hip_roll: -0.0087, r_hip_pitch: 0.3072, r_knee: 0.7638, r_ankle_pitch: 0.4125,
    r_ankle_roll: -0.0211}
- beat: 1
  pose: {head_pan: 0.0205, head_tilt: -0.1723, l_shoulder_pitch: -0.0487, l_shoulder_roll: 0.1337, l_elbow: 0.3316, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.1676, r_elbow: 0.2673, l_hip_yaw: -0.04,
    l_hip_roll: -0.0827, l_hip_pitch: 0.1799, l_knee: 0.6732, l_ankle_pitch: 0.4488, l_ankle_roll: 0.0527, r_hip_yaw: -0.0433, r_hip_roll: -0.009, r_hip_pitch: 0.3065, r_knee: 0.7639, r_ankle_pitch: 0.4131,
    r_ankle_roll: -0.021}
- beat: 1.125
  pose: {head_pan: 0.0205, head_tilt: -0.1733, l_shoulder_pitch: -0.0512, l_shoulder_roll: 0.1351, l_elbow: 0.3391, r_shoulder_pitch: -0.0316, r_shoulder_roll: -0.1674, r_elbow: 0.2596, l_hip_yaw: -0.0426,
    l_hip_roll: -0.0831, l_hip_pitch: 0.1801, l_knee: 0.6732, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0528, r_hip_yaw: -0.0458, r_hip_roll: -0.0095, r_hip_pitch: 0.3058, r_knee: 0.764, r_ankle_pitch: 0.4137,
    r_ankle_roll: -0.0209}
- beat: 1.25
  pose: {head_pan: 0.0205, head_tilt: -0.175, l_shoulder_pitch: -0.0554, l_shoulder_roll: 0.1375, l_elbow: 0.3513, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1673, r_elbow: 0.2472, l_hip_yaw: -0.0464,
    l_hip_roll: -0.0839, l_hip_pitch: 0.1804, l_knee: 0.6731, l_ankle_pitch: 0.4479, l_ankle_roll: 0.053, r_hip_yaw: -0.0497, r_hip_roll: -0.0104, r_hip_pitch: 0.3048, r_knee: 0.7642, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0206}
- beat: 1.375
  pose: {head_pan: 0.0207, head_tilt: -0.1775, l_shoulder_pitch: -0.0621, l_shoulder_roll: 0.1408, l_elbow: 0.369, r_shoulder_pitch: -0.0242, r_shoulder_roll: -0.1666, r_elbow: 0.229, l_hip_yaw: -0.051,
    l_hip_roll: -0.0848, l_hip_pitch: 0.181, l_knee: 0.6729, l_ankle_pitch: 0.447, l_ankle_roll: 0.0532, r_hip_yaw: -0.0543, r_hip_roll: -0.0114, r_hip_pitch: 0.304, r_knee: 0.7645, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0202}
- beat: 1.5
  pose: {head_pan: 0.0203, head_tilt: -0.1795, l_shoulder_pitch: -0.0684, l_shoulder_roll: 0.1439, l_elbow: 0.385, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.1649, r_elbow: 0.2156, l_hip_yaw: -0.0558,
    l_hip_roll: -0.0847, l_hip_pitch: 0.1837, l_knee: 0.6731, l_ankle_pitch: 0.4456, l_ankle_roll: 0.0531, r_hip_yaw: -0.059, r_hip_roll: -0.0114, r_hip_pitch: 0.3044, r_knee: 0.7635, r_ankle_pitch: 0.4154,
    r_ankle_roll: -0.0203}
- beat: 1.625
  pose: {head_pan: 0.0191, head_tilt: -0.1803, l_shoulder_pitch: -0.0659, l_shoulder_roll: 0.1463, l_elbow: 0.3922, r_shoulder_pitch: -0.0082, r_shoulder_roll: -0.1641, r_elbow: 0.223, l_hip_yaw: -0.0605,
    l_hip_roll: -0.0835, l_hip_pitch: 0.1875, l_knee: 0.6739, l_ankle_pitch: 0.4441, l_ankle_roll: 0.0526, r_hip_yaw: -0.0636, r_hip_roll: -0.0103, r_hip_pitch: 0.3052, r_knee: 0.7615, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.0206}
- beat: 1.75
  pose: {head_pan: 0.018, head_tilt: -0.1808, l_shoulder_pitch: -0.06, l_shoulder_roll: 0.1478, l_elbow: 0.3958, r_shoulder_pitch: -0.0113, r_shoulder_roll: -0.1645, r_elbow: 0.2357, l_hip_yaw: -0.0634,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1893, l_knee: 0.6744, l_ankle_pitch: 0.4434, l_ankle_roll: 0.0524, r_hip_yaw: -0.0665, r_hip_roll: -0.0097, r_hip_pitch: 0.3052, r_knee: 0.7604, r_ankle_pitch: 0.4135,
    r_ankle_roll: -0.0208}
- beat: 1.875
  pose: {head_pan: 0.0173, head_tilt: -0.1807, l_shoulder_pitch: -0.056, l_shoulder_roll: 0.1485, l_elbow: 0.3983, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.1644, r_elbow: 0.2414, l_hip_yaw: -0.0647,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1902, l_knee: 0.6746, l_ankle_pitch: 0.4429, l_ankle_roll: 0.0523, r_hip_yaw: -0.0678, r_hip_roll: -0.0095, r_hip_pitch: 0.3054, r_knee: 0.7599, r_ankle_pitch: 0.4132,
    r_ankle_roll: -0.0209}
- beat: 2
  pose: {head_pan: 0.0169, head_tilt: -0.1803, l_shoulder_pitch: -0.0538, l_shoulder_roll: 0.1488, l_elbow: 0.3998, r_shoulder_pitch: -0.0137, r_shoulder_roll: -0.1642, r_elbow: 0.2436, l_hip_yaw: -0.0653,
    l_hip_roll: -0.0825, l_hip_pitch: 0.1909, l_knee: 0.6746, l_ankle_pitch: 0.4426, l_ankle_roll: 0.0523, r_hip_yaw: -0.0683, r_hip_roll: -0.0094, r_hip_pitch: 0.3057, r_knee: 0.7597, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.0209}
- beat: 2.125
  pose: {head_pan: 0.0167, head_tilt: -0.1798, l_shoulder_pitch: -0.0522, l_shoulder_roll: 0.1489, l_elbow: 0.4013, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.1637, r_elbow: 0.2453, l_hip_yaw: -0.0656,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1916, l_knee: 0.6744, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0523, r_hip_yaw: -0.0685, r_hip_roll: -0.0095, r_hip_pitch: 0.3064, r_knee: 0.7596, r_ankle_pitch: 0.4126,
    r_ankle_roll: -0.0209}
- beat: 2.25
  pose: {head_pan: 0.0166, head_tilt: -0.1788, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.149, l_elbow: 0.4036, r_shoulder_pitch: -0.0112, r_shoulder_roll: -0.1629, r_elbow: 0.2481, l_hip_yaw: -0.0655,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1927, l_knee: 0.674, l_ankle_pitch: 0.4414, l_ankle_roll: 0.0523, r_hip_yaw: -0.0684, r_hip_roll: -0.0097, r_hip_pitch: 0.3077, r_knee: 0.7594, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0208}
- beat: 2.375
  pose: {head_pan: 0.0174, head_tilt: -0.1775, l_shoulder_pitch: -0.0514, l_shoulder_roll: 0.1484, l_elbow: 0.4053, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.1617, r_elbow: 0.2518, l_hip_yaw: -0.0643,
    l_hip_roll: -0.0835, l_hip_pitch: 0.1945, l_knee: 0.6729, l_ankle_pitch: 0.4401, l_ankle_roll: 0.0525, r_hip_yaw: -0.0671, r_hip_roll: -0.0104, r_hip_pitch: 0.3106, r_knee: 0.7596, r_ankle_pitch: 0.4109,
    r_ankle_roll: -0.0207}
- beat: 2.5
  pose: {head_pan: 0.0206, head_tilt: -0.1769, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1472, l_elbow: 0.4019, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.1601, r_elbow: 0.2497, l_hip_yaw: -0.064,
    l_hip_roll: -0.0848, l_hip_pitch: 0.1978, l_knee: 0.6712, l_ankle_pitch: 0.4377, l_ankle_roll: 0.0528, r_hip_yaw: -0.0666, r_hip_roll: -0.0118, r_hip_pitch: 0.3149, r_knee: 0.7597, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0203}
- beat: 2.625
  pose: {head_pan: 0.0245, head_tilt: -0.1786, l_shoulder_pitch: -0.0396, l_shoulder_roll: 0.1482, l_elbow: 0.403, r_shoulder_pitch: 0.0073, r_shoulder_roll: -0.1596, r_elbow: 0.2519, l_hip_yaw: -0.0691,
    l_hip_roll: -0.0869, l_hip_pitch: 0.2017, l_knee: 0.6695, l_ankle_pitch: 0.4345, l_ankle_roll: 0.0534, r_hip_yaw: -0.0715, r_hip_roll: -0.014, r_hip_pitch: 0.318, r_knee: 0.7601, r_ankle_pitch: 0.4088,
    r_ankle_roll: -0.0195}
- beat: 2.75
  pose: {head_pan: 0.0275, head_tilt: -0.1806, l_shoulder_pitch: -0.0324, l_shoulder_roll: 0.1506, l_elbow: 0.4023, r_shoulder_pitch: 0.0008, r_shoulder_roll: -0.1609, r_elbow: 0.2553, l_hip_yaw: -0.0767,
    l_hip_roll: -0.0893, l_hip_pitch: 0.2051, l_knee: 0.668, l_ankle_pitch: 0.4315, l_ankle_roll: 0.0541, r_hip_yaw: -0.079, r_hip_roll: -0.0167, r_hip_pitch: 0.3197, r_knee: 0.7606, r_ankle_pitch: 0.4095,
    r_ankle_roll: -0.0185}
- beat: 2.875
  pose: {head_pan: 0.0297, head_tilt: -0.1809, l_shoulder_pitch: -0.0276, l_shoulder_roll: 0.1524, l_elbow: 0.3985, r_shoulder_pitch: -0.0009, r_shoulder_roll: -0.1622, r_elbow: 0.2558, l_hip_yaw: -0.0817,
    l_hip_roll: -0.0908, l_hip_pitch: 0.2074, l_knee: 0.667, l_ankle_pitch: 0.4294, l_ankle_roll: 0.0546, r_hip_yaw: -0.0839, r_hip_roll: -0.0184, r_hip_pitch: 0.3209, r_knee: 0.7609, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0179}
- beat: 3
  pose: {head_pan: 0.0312, head_tilt: -0.1806, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1536, l_elbow: 0.3957, r_shoulder_pitch: -0.0006, r_shoulder_roll: -0.163, r_elbow: 0.2556, l_hip_yaw: -0.0845,
    l_hip_roll: -0.0917, l_hip_pitch: 0.2088, l_knee: 0.6664, l_ankle_pitch: 0.4282, l_ankle_roll: 0.0548, r_hip_yaw: -0.0867, r_hip_roll: -0.0193, r_hip_pitch: 0.3216, r_knee: 0.7611, r_ankle_pitch: 0.4101,
    r_ankle_roll: -0.0176}
- beat: 3.125
  pose: {head_pan: 0.0327, head_tilt: -0.1797, l_shoulder_pitch: -0.0232, l_shoulder_roll: 0.1547, l_elbow: 0.394, r_shoulder_pitch: 0.0006, r_shoulder_roll: -0.1639, r_elbow: 0.256, l_hip_yaw: -0.0872,
    l_hip_roll: -0.0923, l_hip_pitch: 0.21, l_knee: 0.666, l_ankle_pitch: 0.4271, l_ankle_roll: 0.055, r_hip_yaw: -0.0893, r_hip_roll: -0.0201, r_hip_pitch: 0.3222, r_knee: 0.7611, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0173}
- beat: 3.25
  pose: {head_pan: 0.0351, head_tilt: -0.1778, l_shoulder_pitch: -0.0222, l_shoulder_roll: 0.1562, l_elbow: 0.3936, r_shoulder_pitch: 0.0029, r_shoulder_roll: -0.1658, r_elbow: 0.2578, l_hip_yaw: -0.0918,
    l_hip_roll: -0.0933, l_hip_pitch: 0.2118, l_knee: 0.6655, l_ankle_pitch: 0.4256, l_ankle_roll: 0.0553, r_hip_yaw: -0.0938, r_hip_roll: -0.0212, r_hip_pitch: 0.3226, r_knee: 0.7613, r_ankle_pitch: 0.4106,
    r_ankle_roll: -0.0168}
- beat: 3.375
  pose: {head_pan: 0.0381, head_tilt: -0.1753, l_shoulder_pitch: -0.0274, l_shoulder_roll: 0.1571, l_elbow: 0.4006, r_shoulder_pitch: 0.0042, r_shoulder_roll: -0.1693, r_elbow: 0.2653, l_hip_yaw: -0.0995,
    l_hip_roll: -0.0947, l_hip_pitch: 0.2129, l_knee: 0.6653, l_ankle_pitch: 0.4242, l_ankle_roll: 0.0557, r_hip_yaw: -0.1015, r_hip_roll: -0.0229, r_hip_pitch: 0.3212, r_knee: 0.7616, r_ankle_pitch: 0.4123,
    r_ankle_roll: -0.0161}
- beat: 3.5
  pose: {head_pan: 0.0406, head_tilt: -0.1747, l_shoulder_pitch: -0.051, l_shoulder_roll: 0.1584, l_elbow: 0.4194, r_shoulder_pitch: 0.0006, r_shoulder_roll: -0.1751, r_elbow: 0.2826, l_hip_yaw: -0.1084,
    l_hip_roll: -0.0968, l_hip_pitch: 0.2109, l_knee: 0.6656, l_ankle_pitch: 0.4242, l_ankle_roll: 0.0565, r_hip_yaw: -0.1106, r_hip_roll: -0.0254, r_hip_pitch: 0.3165, r_knee: 0.763, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.015}
- beat: 3.625
  pose: {head_pan: 0.0423, head_tilt: -0.1737, l_shoulder_pitch: -0.0846, l_shoulder_roll: 0.1634, l_elbow: 0.4432, r_shoulder_pitch: 0.0061, r_shoulder_roll: -0.1819, r_elbow: 0.2973, l_hip_yaw: -0.1148,
    l_hip_roll: -0.0987, l_hip_pitch: 0.2087, l_knee: 0.6657, l_ankle_pitch: 0.4245, l_ankle_roll: 0.0572, r_hip_yaw: -0.1171, r_hip_roll: -0.0276, r_hip_pitch: 0.3126, r_knee: 0.7644, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.014}
- beat: 3.75
  pose: {head_pan: 0.0434, head_tilt: -0.1717, l_shoulder_pitch: -0.0999, l_shoulder_roll: 0.1649, l_elbow: 0.4447, r_shoulder_pitch: 0.0216, r_shoulder_roll: -0.1859, r_elbow: 0.3011, l_hip_yaw: -0.1176,
    l_hip_roll: -0.0997, l_hip_pitch: 0.2075, l_knee: 0.6658, l_ankle_pitch: 0.4246, l_ankle_roll: 0.0575, r_hip_yaw: -0.12, r_hip_roll: -0.0288, r_hip_pitch: 0.3106, r_knee: 0.7652, r_ankle_pitch: 0.421,
    r_ankle_roll: -0.0135}
- beat: 3.875
  pose: {head_pan: 0.0441, head_tilt: -0.1704, l_shoulder_pitch: -0.1045, l_shoulder_roll: 0.1635, l_elbow: 0.4372, r_shoulder_pitch: 0.0326, r_shoulder_roll: -0.1867, r_elbow: 0.3016, l_hip_yaw: -0.1184,
    l_hip_roll: -0.1002, l_hip_pitch: 0.2064, l_knee: 0.6661, l_ankle_pitch: 0.4249, l_ankle_roll: 0.0577, r_hip_yaw: -0.1209, r_hip_roll: -0.0292, r_hip_pitch: 0.3093, r_knee: 0.7657, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0133}
- beat: 4
  pose: {head_pan: 0.0445, head_tilt: -0.1697, l_shoulder_pitch: -0.1067, l_shoulder_roll: 0.1622, l_elbow: 0.432, r_shoulder_pitch: 0.0385, r_shoulder_roll: -0.1864, r_elbow: 0.3021, l_hip_yaw: -0.1187,
    l_hip_roll: -0.1004, l_hip_pitch: 0.2057, l_knee: 0.6663, l_ankle_pitch: 0.4252, l_ankle_roll: 0.0578, r_hip_yaw: -0.1213, r_hip_roll: -0.0294, r_hip_pitch: 0.3085, r_knee: 0.766, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0132}
- beat: 4.125
  pose: {head_pan: 0.0448, head_tilt: -0.1692, l_shoulder_pitch: -0.1097, l_shoulder_roll: 0.1611, l_elbow: 0.4298, r_shoulder_pitch: 0.042, r_shoulder_roll: -0.1852, r_elbow: 0.305, l_hip_yaw: -0.1191,
    l_hip_roll: -0.1004, l_hip_pitch: 0.205, l_knee: 0.6666, l_ankle_pitch: 0.4255, l_ankle_roll: 0.0578, r_hip_yaw: -0.1216, r_hip_roll: -0.0294, r_hip_pitch: 0.3075, r_knee: 0.7661, r_ankle_pitch: 0.4226,
    r_ankle_roll: -0.0132}
- beat: 4.25
  pose: {head_pan: 0.0452, head_tilt: -0.1685, l_shoulder_pitch: -0.1156, l_shoulder_roll: 0.1599, l_elbow: 0.4306, r_shoulder_pitch: 0.0452, r_shoulder_roll: -0.1823, r_elbow: 0.3137, l_hip_yaw: -0.1198,
    l_hip_roll: -0.1001, l_hip_pitch: 0.2039, l_knee: 0.6672, l_ankle_pitch: 0.4262, l_ankle_roll: 0.0576, r_hip_yaw: -0.1225, r_hip_roll: -0.0292, r_hip_pitch: 0.3059, r_knee: 0.7661, r_ankle_pitch: 0.4233,
    r_ankle_roll: -0.0133}
- beat: 4.375
  pose: {head_pan: 0.045, head_tilt: -0.1681, l_shoulder_pitch: -0.1244, l_shoulder_roll: 0.1609, l_elbow: 0.4419, r_shoulder_pitch: 0.0457, r_shoulder_roll: -0.1765, r_elbow: 0.335, l_hip_yaw: -0.1215,
    l_hip_roll: -0.0989, l_hip_pitch: 0.2031, l_knee: 0.6685, l_ankle_pitch: 0.4271, l_ankle_roll: 0.0571, r_hip_yaw: -0.1242, r_hip_roll: -0.0281, r_hip_pitch: 0.3035, r_knee: 0.7654, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.0138}
- beat: 4.5
  pose: {head_pan: 0.0436, head_tilt: -0.1682, l_shoulder_pitch: -0.127, l_shoulder_roll: 0.1639, l_elbow: 0.4498, r_shoulder_pitch: 0.0532, r_shoulder_roll: -0.1721, r_elbow: 0.3466, l_hip_yaw: -0.1245,
    l_hip_roll: -0.0971, l_hip_pitch: 0.2035, l_knee: 0.6701, l_ankle_pitch: 0.4274, l_ankle_roll: 0.0563, r_hip_yaw: -0.1273, r_hip_roll: -0.0264, r_hip_pitch: 0.3014, r_knee: 0.764, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0145}
- beat: 4.625
  pose: {head_pan: 0.0419, head_tilt: -0.169, l_shoulder_pitch: -0.125, l_shoulder_roll: 0.1652, l_elbow: 0.446, r_shoulder_pitch: 0.0619, r_shoulder_roll: -0.1698, r_elbow: 0.3413, l_hip_yaw: -0.1277,
    l_hip_roll: -0.096, l_hip_pitch: 0.204, l_knee: 0.6713, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0559, r_hip_yaw: -0.1305, r_hip_roll: -0.0254, r_hip_pitch: 0.2997, r_knee: 0.763, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.0148}
- beat: 4.75
  pose: {head_pan: 0.0409, head_tilt: -0.17, l_shoulder_pitch: -0.124, l_shoulder_roll: 0.164, l_elbow: 0.4456, r_shoulder_pitch: 0.0603, r_shoulder_roll: -0.1664, r_elbow: 0.341, l_hip_yaw: -0.1287, l_hip_roll: -0.0959,
    l_hip_pitch: 0.2032, l_knee: 0.6717, l_ankle_pitch: 0.428, l_ankle_roll: 0.0558, r_hip_yaw: -0.1316, r_hip_roll: -0.0254, r_hip_pitch: 0.2982, r_knee: 0.763, r_ankle_pitch: 0.4244, r_ankle_roll: -0.0148}
- beat: 4.875
  pose: {head_pan: 0.0406, head_tilt: -0.1706, l_shoulder_pitch: -0.1235, l_shoulder_roll: 0.162, l_elbow: 0.4465, r_shoulder_pitch: 0.0549, r_shoulder_roll: -0.1635, r_elbow: 0.3442, l_hip_yaw: -0.1286,
    l_hip_roll: -0.0962, l_hip_pitch: 0.2022, l_knee: 0.6718, l_ankle_pitch: 0.4284, l_ankle_roll: 0.0559, r_hip_yaw: -0.1315, r_hip_roll: -0.0256, r_hip_pitch: 0.2974, r_knee: 0.7634, r_ankle_pitch: 0.425,
    r_ankle_roll: -0.0148}
- beat: 5
  pose: {head_pan: 0.0404, head_tilt: -0.1709, l_shoulder_pitch: -0.1232, l_shoulder_roll: 0.1606, l_elbow: 0.4468, r_shoulder_pitch: 0.0503, r_shoulder_roll: -0.1617, r_elbow: 0.3472, l_hip_yaw: -0.1284,
    l_hip_roll: -0.0964, l_hip_pitch: 0.2015, l_knee: 0.6718, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0559, r_hip_yaw: -0.1313, r_hip_roll: -0.0258, r_hip_pitch: 0.2969, r_knee: 0.7637, r_ankle_pitch: 0.4254,
    r_ankle_roll: -0.0147}
- beat: 5.125
  pose: {head_pan: 0.0404, head_tilt: -0.171, l_shoulder_pitch: -0.1226, l_shoulder_roll: 0.1589, l_elbow: 0.4459, r_shoulder_pitch: 0.0449, r_shoulder_roll: -0.1599, r_elbow: 0.3505, l_hip_yaw: -0.1281,
    l_hip_roll: -0.0967, l_hip_pitch: 0.2009, l_knee: 0.6717, l_ankle_pitch: 0.4289, l_ankle_roll: 0.056, r_hip_yaw: -0.1311, r_hip_roll: -0.0261, r_hip_pitch: 0.2967, r_knee: 0.764, r_ankle_pitch: 0.4258,
    r_ankle_roll: -0.0146}
- beat: 5.25
  pose: {head_pan: 0.0404, head_tilt: -0.1711, l_shoulder_pitch: -0.1211, l_shoulder_roll: 0.1564, l_elbow: 0.4435, r_shoulder_pitch: 0.0359, r_shoulder_roll: -0.1571, r_elbow: 0.3548, l_hip_yaw: -0.1278,
    l_hip_roll: -0.0972, l_hip_pitch: 0.2003, l_knee: 0.6714, l_ankle_pitch: 0.4291, l_ankle_roll: 0.0562, r_hip_yaw: -0.1308, r_hip_roll: -0.0266, r_hip_pitch: 0.2965, r_knee: 0.7645, r_ankle_pitch: 0.4263,
    r_ankle_roll: -0.0144}
- beat: 5.375
  pose: {head_pan: 0.0407, head_tilt: -0.1709, l_shoulder_pitch: -0.1183, l_shoulder_roll: 0.1535, l_elbow: 0.4399, r_shoulder_pitch: 0.0259, r_shoulder_roll: -0.1543, r_elbow: 0.3539, l_hip_yaw: -0.1273,
    l_hip_roll: -0.0979, l_hip_pitch: 0.2002, l_knee: 0.6707, l_ankle_pitch: 0.429, l_ankle_roll: 0.0565, r_hip_yaw: -0.1303, r_hip_roll: -0.0273, r_hip_pitch: 0.2972, r_knee: 0.765, r_ankle_pitch: 0.4265,
    r_ankle_roll: -0.0142}
- beat: 5.5
  pose: {head_pan: 0.0404, head_tilt: -0.1697, l_shoulder_pitch: -0.1172, l_shoulder_roll: 0.1521, l_elbow: 0.4377, r_shoulder_pitch: 0.0204, r_shoulder_roll: -0.154, r_elbow: 0.3383, l_hip_yaw: -0.1265,
    l_hip_roll: -0.0977, l_hip_pitch: 0.2014, l_knee: 0.6702, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0564, r_hip_yaw: -0.1293, r_hip_roll: -0.027, r_hip_pitch: 0.2988, r_knee: 0.7647, r_ankle_pitch: 0.4259,
    r_ankle_roll: -0.0143}
- beat: 5.625
  pose: {head_pan: 0.0381, head_tilt: -0.1687, l_shoulder_pitch: -0.1176, l_shoulder_roll: 0.1535, l_elbow: 0.4262, r_shoulder_pitch: 0.0137, r_shoulder_roll: -0.1546, r_elbow: 0.3178, l_hip_yaw: -0.1267,
    l_hip_roll: -0.096, l_hip_pitch: 0.2033, l_knee: 0.6706, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0559, r_hip_yaw: -0.1294, r_hip_roll: -0.0253, r_hip_pitch: 0.2996, r_knee: 0.763, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0148}
- beat: 5.75
  pose: {head_pan: 0.034, head_tilt: -0.1685, l_shoulder_pitch: -0.113, l_shoulder_roll: 0.1563, l_elbow: 0.4181, r_shoulder_pitch: 0.0093, r_shoulder_roll: -0.1572, r_elbow: 0.3029, l_hip_yaw: -0.1278,
    l_hip_roll: -0.0938, l_hip_pitch: 0.2062, l_knee: 0.6713, l_ankle_pitch: 0.4282, l_ankle_roll: 0.0553, r_hip_yaw: -0.1304, r_hip_roll: -0.0232, r_hip_pitch: 0.3008, r_knee: 0.7608, r_ankle_pitch: 0.4233,
    r_ankle_roll: -0.0154}
- beat: 5.875
  pose: {head_pan: 0.0303, head_tilt: -0.1684, l_shoulder_pitch: -0.1065, l_shoulder_roll: 0.1573, l_elbow: 0.416, r_shoulder_pitch: 0.0055, r_shoulder_roll: -0.1601, r_elbow: 0.2982, l_hip_yaw: -0.1285,
    l_hip_roll: -0.0921, l_hip_pitch: 0.2086, l_knee: 0.6719, l_ankle_pitch: 0.4278, l_ankle_roll: 0.0548, r_hip_yaw: -0.131, r_hip_roll: -0.0215, r_hip_pitch: 0.3019, r_knee: 0.759, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0159}
- beat: 6
  pose: {head_pan: 0.0278, head_tilt: -0.1685, l_shoulder_pitch: -0.1016, l_shoulder_roll: 0.1571, l_elbow: 0.4154, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.162, r_elbow: 0.2977, l_hip_yaw: -0.1287,
    l_hip_roll: -0.091, l_hip_pitch: 0.2101, l_knee: 0.6723, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0545, r_hip_yaw: -0.1311, r_hip_roll: -0.0203, r_hip_pitch: 0.3025, r_knee: 0.7579, r_ankle_pitch: 0.4208,
    r_ankle_roll: -0.0162}
- beat: 6.125
  pose: {head_pan: 0.0252, head_tilt: -0.1686, l_shoulder_pitch: -0.0958, l_shoulder_roll: 0.1561, l_elbow: 0.4142, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.1639, r_elbow: 0.3001, l_hip_yaw: -0.1285,
    l_hip_roll: -0.0898, l_hip_pitch: 0.2113, l_knee: 0.6728, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0542, r_hip_yaw: -0.1309, r_hip_roll: -0.0191, r_hip_pitch: 0.3031, r_knee: 0.7568, r_ankle_pitch: 0.4198,
    r_ankle_roll: -0.0166}
- beat: 6.25
  pose: {head_pan: 0.0209, head_tilt: -0.1691, l_shoulder_pitch: -0.086, l_shoulder_roll: 0.1537, l_elbow: 0.4104, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.167, r_elbow: 0.3058, l_hip_yaw: -0.1276,
    l_hip_roll: -0.0879, l_hip_pitch: 0.213, l_knee: 0.6736, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0537, r_hip_yaw: -0.1299, r_hip_roll: -0.0171, r_hip_pitch: 0.3039, r_knee: 0.755, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0171}
- beat: 6.375
  pose: {head_pan: 0.0146, head_tilt: -0.17, l_shoulder_pitch: -0.0728, l_shoulder_roll: 0.1494, l_elbow: 0.3985, r_shoulder_pitch: -0.0167, r_shoulder_roll: -0.171, r_elbow: 0.3138, l_hip_yaw: -0.1247,
    l_hip_roll: -0.085, l_hip_pitch: 0.215, l_knee: 0.6749, l_ankle_pitch: 0.428, l_ankle_roll: 0.053, r_hip_yaw: -0.1269, r_hip_roll: -0.0141, r_hip_pitch: 0.3052, r_knee: 0.7526, r_ankle_pitch: 0.4156,
    r_ankle_roll: -0.018}
- beat: 6.5
  pose: {head_pan: 0.0078, head_tilt: -0.1712, l_shoulder_pitch: -0.0607, l_shoulder_roll: 0.1455, l_elbow: 0.3785, r_shoulder_pitch: -0.0175, r_shoulder_roll: -0.1747, r_elbow: 0.3149, l_hip_yaw: -0.1212,
    l_hip_roll: -0.0817, l_hip_pitch: 0.218, l_knee: 0.676, l_ankle_pitch: 0.4281, l_ankle_roll: 0.0521, r_hip_yaw: -0.1233, r_hip_roll: -0.0106, r_hip_pitch: 0.3076, r_knee: 0.7497, r_ankle_pitch: 0.4123,
    r_ankle_roll: -0.0191}
- beat: 6.625
  pose: {head_pan: 0.0032, head_tilt: -0.1737, l_shoulder_pitch: -0.0465, l_shoulder_roll: 0.1435, l_elbow: 0.3613, r_shoulder_pitch: -0.0159, r_shoulder_roll: -0.1757, r_elbow: 0.3161, l_hip_yaw: -0.1179,
    l_hip_roll: -0.0782, l_hip_pitch: 0.2213, l_knee: 0.6772, l_ankle_pitch: 0.4281, l_ankle_roll: 0.0511, r_hip_yaw: -0.1199, r_hip_roll: -0.0069, r_hip_pitch: 0.31, r_knee: 0.7467, r_ankle_pitch: 0.4089,
    r_ankle_roll: -0.0203}
- beat: 6.75
  pose: {head_pan: 0.0016, head_tilt: -0.1753, l_shoulder_pitch: -0.0388, l_shoulder_roll: 0.1446, l_elbow: 0.3502, r_shoulder_pitch: -0.0124, r_shoulder_roll: -0.1727, r_elbow: 0.3112, l_hip_yaw: -0.1131,
    l_hip_roll: -0.0748, l_hip_pitch: 0.2232, l_knee: 0.6785, l_ankle_pitch: 0.4288, l_ankle_roll: 0.0499, r_hip_yaw: -0.1149, r_hip_roll: -0.0032, r_hip_pitch: 0.3119, r_knee: 0.7441, r_ankle_pitch: 0.4058,
    r_ankle_roll: -0.0217}
- beat: 6.875
  pose: {head_pan: 0.0012, head_tilt: -0.1756, l_shoulder_pitch: -0.0368, l_shoulder_roll: 0.1464, l_elbow: 0.3454, r_shoulder_pitch: -0.0084, r_shoulder_roll: -0.1691, r_elbow: 0.3024, l_hip_yaw: -0.1098,
    l_hip_roll: -0.0723, l_hip_pitch: 0.2244, l_knee: 0.6794, l_ankle_pitch: 0.4294, l_ankle_roll: 0.049, r_hip_yaw: -0.1116, r_hip_roll: -0.0006, r_hip_pitch: 0.3129, r_knee: 0.7424, r_ankle_pitch: 0.4039,
    r_ankle_roll: -0.0227}
- beat: 7
  pose: {head_pan: 0.001, head_tilt: -0.1757, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1476, l_elbow: 0.3437, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.1667, r_elbow: 0.295, l_hip_yaw: -0.1082,
    l_hip_roll: -0.0709, l_hip_pitch: 0.225, l_knee: 0.68, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0485, r_hip_yaw: -0.11, r_hip_roll: 0.0009, r_hip_pitch: 0.3134, r_knee: 0.7413, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0234}
- beat: 7.125
  pose: {head_pan: 0.0009, head_tilt: -0.1757, l_shoulder_pitch: -0.0363, l_shoulder_roll: 0.1486, l_elbow: 0.3437, r_shoulder_pitch: -0.0023, r_shoulder_roll: -0.164, r_elbow: 0.2849, l_hip_yaw: -0.1072,
    l_hip_roll: -0.0695, l_hip_pitch: 0.2256, l_knee: 0.6807, l_ankle_pitch: 0.4302, l_ankle_roll: 0.048, r_hip_yaw: -0.109, r_hip_roll: 0.0023, r_hip_pitch: 0.3135, r_knee: 0.7404, r_ankle_pitch: 0.402,
    r_ankle_roll: -0.0239}
- beat: 7.25
  pose: {head_pan: 0.0006, head_tilt: -0.1758, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1498, l_elbow: 0.3454, r_shoulder_pitch: 0.0026, r_shoulder_roll: -0.1597, r_elbow: 0.2661, l_hip_yaw: -0.1057,
    l_hip_roll: -0.0673, l_hip_pitch: 0.2259, l_knee: 0.6819, l_ankle_pitch: 0.4311, l_ankle_roll: 0.0472, r_hip_yaw: -0.1075, r_hip_roll: 0.0046, r_hip_pitch: 0.3131, r_knee: 0.7389, r_ankle_pitch: 0.401,
    r_ankle_roll: -0.0248}
- beat: 7.375
  pose: {head_pan: 0.0001, head_tilt: -0.1762, l_shoulder_pitch: -0.0389, l_shoulder_roll: 0.1494, l_elbow: 0.3488, r_shoulder_pitch: 0.0061, r_shoulder_roll: -0.1544, r_elbow: 0.2384, l_hip_yaw: -0.1017,
    l_hip_roll: -0.0642, l_hip_pitch: 0.2241, l_knee: 0.6841, l_ankle_pitch: 0.4338, l_ankle_roll: 0.0461, r_hip_yaw: -0.1036, r_hip_roll: 0.0079, r_hip_pitch: 0.3109, r_knee: 0.7374, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.026}
- beat: 7.5
  pose: {head_pan: -0.0001, head_tilt: -0.1787, l_shoulder_pitch: -0.044, l_shoulder_roll: 0.1454, l_elbow: 0.3432, r_shoulder_pitch: -0.0067, r_shoulder_roll: -0.1525, r_elbow: 0.2331, l_hip_yaw: -0.0864,
    l_hip_roll: -0.0608, l_hip_pitch: 0.2148, l_knee: 0.6868, l_ankle_pitch: 0.4409, l_ankle_roll: 0.0452, r_hip_yaw: -0.0887, r_hip_roll: 0.0119, r_hip_pitch: 0.3059, r_knee: 0.7378, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0275}
- beat: 7.625
  pose: {head_pan: -0.0012, head_tilt: -0.184, l_shoulder_pitch: -0.0462, l_shoulder_roll: 0.142, l_elbow: 0.3391, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.1543, r_elbow: 0.2569, l_hip_yaw: -0.0655,
    l_hip_roll: -0.0582, l_hip_pitch: 0.2026, l_knee: 0.6887, l_ankle_pitch: 0.449, l_ankle_roll: 0.0445, r_hip_yaw: -0.0682, r_hip_roll: 0.0151, r_hip_pitch: 0.3012, r_knee: 0.7399, r_ankle_pitch: 0.4017,
    r_ankle_roll: -0.0288}
- beat: 7.75
  pose: {head_pan: -0.0034, head_tilt: -0.1857, l_shoulder_pitch: -0.0445, l_shoulder_roll: 0.1399, l_elbow: 0.3405, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1572, r_elbow: 0.2767, l_hip_yaw: -0.0497,
    l_hip_roll: -0.0567, l_hip_pitch: 0.1964, l_knee: 0.6889, l_ankle_pitch: 0.4532, l_ankle_roll: 0.0441, r_hip_yaw: -0.0526, r_hip_roll: 0.017, r_hip_pitch: 0.3011, r_knee: 0.7411, r_ankle_pitch: 0.4008,
    r_ankle_roll: -0.0296}
- beat: 7.875
  pose: {head_pan: -0.005, head_tilt: -0.1836, l_shoulder_pitch: -0.0412, l_shoulder_roll: 0.138, l_elbow: 0.3399, r_shoulder_pitch: -0.0483, r_shoulder_roll: -0.1592, r_elbow: 0.2835, l_hip_yaw: -0.0391,
    l_hip_roll: -0.0559, l_hip_pitch: 0.1946, l_knee: 0.6884, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0439, r_hip_yaw: -0.042, r_hip_roll: 0.0179, r_hip_pitch: 0.3036, r_knee: 0.7415, r_ankle_pitch: 0.3989,
    r_ankle_roll: -0.0299}
- beat: 8
  pose: {head_pan: -0.0058, head_tilt: -0.1811, l_shoulder_pitch: -0.0385, l_shoulder_roll: 0.1365, l_elbow: 0.3383, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1603, r_elbow: 0.2851, l_hip_yaw: -0.0323,
    l_hip_roll: -0.0554, l_hip_pitch: 0.1941, l_knee: 0.6879, l_ankle_pitch: 0.4553, l_ankle_roll: 0.0438, r_hip_yaw: -0.0352, r_hip_roll: 0.0185, r_hip_pitch: 0.3058, r_knee: 0.7416, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0302}
- beat: 8.125
  pose: {head_pan: -0.0067, head_tilt: -0.1777, l_shoulder_pitch: -0.0347, l_shoulder_roll: 0.1344, l_elbow: 0.3337, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.1613, r_elbow: 0.2849, l_hip_yaw: -0.025,
    l_hip_roll: -0.0549, l_hip_pitch: 0.1939, l_knee: 0.6874, l_ankle_pitch: 0.4558, l_ankle_roll: 0.0437, r_hip_yaw: -0.0278, r_hip_roll: 0.0191, r_hip_pitch: 0.3086, r_knee: 0.7415, r_ankle_pitch: 0.3954,
    r_ankle_roll: -0.0304}
- beat: 8.25
  pose: {head_pan: -0.0082, head_tilt: -0.1721, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.1304, l_elbow: 0.3218, r_shoulder_pitch: -0.0365, r_shoulder_roll: -0.1632, r_elbow: 0.286, l_hip_yaw: -0.0125,
    l_hip_roll: -0.0539, l_hip_pitch: 0.1937, l_knee: 0.6866, l_ankle_pitch: 0.4566, l_ankle_roll: 0.0434, r_hip_yaw: -0.0152, r_hip_roll: 0.0202, r_hip_pitch: 0.3131, r_knee: 0.7413, r_ankle_pitch: 0.392,
    r_ankle_roll: -0.0308}
- beat: 8.375
  pose: {head_pan: -0.0109, head_tilt: -0.1661, l_shoulder_pitch: -0.0122, l_shoulder_roll: 0.1241, l_elbow: 0.2931, r_shoulder_pitch: -0.0301, r_shoulder_roll: -0.1684, r_elbow: 0.3017, l_hip_yaw: 0.0057,
    l_hip_roll: -0.0519, l_hip_pitch: 0.193, l_knee: 0.6859, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0428, r_hip_yaw: 0.0031, r_hip_roll: 0.0222, r_hip_pitch: 0.319, r_knee: 0.7407, r_ankle_pitch: 0.3872,
    r_ankle_roll: -0.0313}
- beat: 8.5
  pose: {head_pan: -0.0133, head_tilt: -0.1665, l_shoulder_pitch: -0.0027, l_shoulder_roll: 0.125, l_elbow: 0.2655, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1788, r_elbow: 0.3521, l_hip_yaw: 0.0281,
    l_hip_roll: -0.0487, l_hip_pitch: 0.1901, l_knee: 0.6858, l_ankle_pitch: 0.4618, l_ankle_roll: 0.0418, r_hip_yaw: 0.0256, r_hip_roll: 0.0253, r_hip_pitch: 0.324, r_knee: 0.7402, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0323}
- beat: 8.625
  pose: {head_pan: -0.013, head_tilt: -0.1691, l_shoulder_pitch: -0.0151, l_shoulder_roll: 0.1372, l_elbow: 0.279, r_shoulder_pitch: -0.0421, r_shoulder_roll: -0.1836, r_elbow: 0.3882, l_hip_yaw: 0.0551,
    l_hip_roll: -0.0448, l_hip_pitch: 0.1858, l_knee: 0.6854, l_ankle_pitch: 0.4662, l_ankle_roll: 0.04, r_hip_yaw: 0.0526, r_hip_roll: 0.0289, r_hip_pitch: 0.3296, r_knee: 0.7401, r_ankle_pitch: 0.3771,
    r_ankle_roll: -0.0337}
- beat: 8.75
  pose: {head_pan: -0.0134, head_tilt: -0.171, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.1472, l_elbow: 0.3043, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1826, r_elbow: 0.4028, l_hip_yaw: 0.0741,
    l_hip_roll: -0.0404, l_hip_pitch: 0.1835, l_knee: 0.6859, l_ankle_pitch: 0.4697, l_ankle_roll: 0.038, r_hip_yaw: 0.0717, r_hip_roll: 0.0328, r_hip_pitch: 0.3333, r_knee: 0.7387, r_ankle_pitch: 0.3728,
    r_ankle_roll: -0.0353}
- beat: 8.875
  pose: {head_pan: -0.0144, head_tilt: -0.172, l_shoulder_pitch: -0.0386, l_shoulder_roll: 0.1518, l_elbow: 0.3188, r_shoulder_pitch: -0.0392, r_shoulder_roll: -0.1809, r_elbow: 0.4076, l_hip_yaw: 0.0831,
    l_hip_roll: -0.037, l_hip_pitch: 0.183, l_knee: 0.687, l_ankle_pitch: 0.4718, l_ankle_roll: 0.0366, r_hip_yaw: 0.0807, r_hip_roll: 0.036, r_hip_pitch: 0.3347, r_knee: 0.7371, r_ankle_pitch: 0.3701,
    r_ankle_roll: -0.0364}
- beat: 9
  pose: {head_pan: -0.0152, head_tilt: -0.1726, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.1541, l_elbow: 0.3264, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1797, r_elbow: 0.4085, l_hip_yaw: 0.0874,
    l_hip_roll: -0.0349, l_hip_pitch: 0.183, l_knee: 0.6879, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0358, r_hip_yaw: 0.085, r_hip_roll: 0.038, r_hip_pitch: 0.3353, r_knee: 0.7359, r_ankle_pitch: 0.3686,
    r_ankle_roll: -0.0371}
- beat: 9.125
  pose: {head_pan: -0.016, head_tilt: -0.1731, l_shoulder_pitch: -0.0466, l_shoulder_roll: 0.1562, l_elbow: 0.3338, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.1781, r_elbow: 0.4055, l_hip_yaw: 0.0908,
    l_hip_roll: -0.0331, l_hip_pitch: 0.1833, l_knee: 0.6887, l_ankle_pitch: 0.4737, l_ankle_roll: 0.0351, r_hip_yaw: 0.0885, r_hip_roll: 0.0397, r_hip_pitch: 0.3359, r_knee: 0.7347, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0378}
- beat: 9.25
  pose: {head_pan: -0.0172, head_tilt: -0.1739, l_shoulder_pitch: -0.0515, l_shoulder_roll: 0.1597, l_elbow: 0.3465, r_shoulder_pitch: -0.0259, r_shoulder_roll: -0.1751, r_elbow: 0.3966, l_hip_yaw: 0.0963,
    l_hip_roll: -0.0304, l_hip_pitch: 0.1839, l_knee: 0.6897, l_ankle_pitch: 0.4748, l_ankle_roll: 0.034, r_hip_yaw: 0.0941, r_hip_roll: 0.0422, r_hip_pitch: 0.337, r_knee: 0.7329, r_ankle_pitch: 0.3648,
    r_ankle_roll: -0.0387}
- beat: 9.375
  pose: {head_pan: -0.0185, head_tilt: -0.175, l_shoulder_pitch: -0.055, l_shoulder_roll: 0.1647, l_elbow: 0.3653, r_shoulder_pitch: -0.0124, r_shoulder_roll: -0.171, r_elbow: 0.3789, l_hip_yaw: 0.1045,
    l_hip_roll: -0.0279, l_hip_pitch: 0.1842, l_knee: 0.6904, l_ankle_pitch: 0.4759, l_ankle_roll: 0.0329, r_hip_yaw: 0.1023, r_hip_roll: 0.0444, r_hip_pitch: 0.3393, r_knee: 0.7315, r_ankle_pitch: 0.3619,
    r_ankle_roll: -0.0395}
- beat: 9.5
  pose: {head_pan: -0.02, head_tilt: -0.1751, l_shoulder_pitch: -0.0481, l_shoulder_roll: 0.1662, l_elbow: 0.3705, r_shoulder_pitch: -0.0083, r_shoulder_roll: -0.1702, r_elbow: 0.3734, l_hip_yaw: 0.1123,
    l_hip_roll: -0.0265, l_hip_pitch: 0.1831, l_knee: 0.6906, l_ankle_pitch: 0.4771, l_ankle_roll: 0.0322, r_hip_yaw: 0.1101, r_hip_roll: 0.0455, r_hip_pitch: 0.3408, r_knee: 0.7313, r_ankle_pitch: 0.3601,
    r_ankle_roll: -0.0398}
- beat: 9.625
  pose: {head_pan: -0.0216, head_tilt: -0.1742, l_shoulder_pitch: -0.0314, l_shoulder_roll: 0.1606, l_elbow: 0.3565, r_shoulder_pitch: -0.0153, r_shoulder_roll: -0.1701, r_elbow: 0.3798, l_hip_yaw: 0.1164,
    l_hip_roll: -0.025, l_hip_pitch: 0.183, l_knee: 0.6913, l_ankle_pitch: 0.478, l_ankle_roll: 0.0318, r_hip_yaw: 0.1142, r_hip_roll: 0.0469, r_hip_pitch: 0.3414, r_knee: 0.7303, r_ankle_pitch: 0.3586,
    r_ankle_roll: -0.0401}
- beat: 9.75
  pose: {head_pan: -0.0213, head_tilt: -0.1747, l_shoulder_pitch: -0.015, l_shoulder_roll: 0.1539, l_elbow: 0.3434, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1701, r_elbow: 0.3877, l_hip_yaw: 0.1211,
    l_hip_roll: -0.024, l_hip_pitch: 0.1823, l_knee: 0.6916, l_ankle_pitch: 0.4789, l_ankle_roll: 0.0315, r_hip_yaw: 0.1189, r_hip_roll: 0.0476, r_hip_pitch: 0.342, r_knee: 0.7301, r_ankle_pitch: 0.3576,
    r_ankle_roll: -0.0402}
- beat: 9.875
  pose: {head_pan: -0.0202, head_tilt: -0.1761, l_shoulder_pitch: -0.005, l_shoulder_roll: 0.1505, l_elbow: 0.3353, r_shoulder_pitch: -0.0331, r_shoulder_roll: -0.1706, r_elbow: 0.3942, l_hip_yaw: 0.1258,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1806, l_knee: 0.6913, l_ankle_pitch: 0.4797, l_ankle_roll: 0.0314, r_hip_yaw: 0.1235, r_hip_roll: 0.0476, r_hip_pitch: 0.3425, r_knee: 0.7307, r_ankle_pitch: 0.3572,
    r_ankle_roll: -0.04}
- beat: 10
  pose: {head_pan: -0.0192, head_tilt: -0.1773, l_shoulder_pitch: 0.0005, l_shoulder_roll: 0.149, l_elbow: 0.3305, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.1712, r_elbow: 0.3983, l_hip_yaw: 0.1291,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1793, l_knee: 0.691, l_ankle_pitch: 0.4804, l_ankle_roll: 0.0314, r_hip_yaw: 0.1268, r_hip_roll: 0.0475, r_hip_pitch: 0.3428, r_knee: 0.7313, r_ankle_pitch: 0.3571,
    r_ankle_roll: -0.0399}
- beat: 10.125
  pose: {head_pan: -0.0181, head_tilt: -0.1786, l_shoulder_pitch: 0.0052, l_shoulder_roll: 0.148, l_elbow: 0.3261, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.1716, r_elbow: 0.4013, l_hip_yaw: 0.1325,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1778, l_knee: 0.6907, l_ankle_pitch: 0.481, l_ankle_roll: 0.0314, r_hip_yaw: 0.1302, r_hip_roll: 0.0473, r_hip_pitch: 0.3431, r_knee: 0.732, r_ankle_pitch: 0.357,
    r_ankle_roll: -0.0398}
- beat: 10.25
  pose: {head_pan: -0.0163, head_tilt: -0.1805, l_shoulder_pitch: 0.0119, l_shoulder_roll: 0.1469, l_elbow: 0.3195, r_shoulder_pitch: -0.0449, r_shoulder_roll: -0.1719, r_elbow: 0.4037, l_hip_yaw: 0.1379,
    l_hip_roll: -0.0239, l_hip_pitch: 0.1757, l_knee: 0.6902, l_ankle_pitch: 0.4819, l_ankle_roll: 0.0313, r_hip_yaw: 0.1356, r_hip_roll: 0.047, r_hip_pitch: 0.3436, r_knee: 0.733, r_ankle_pitch: 0.3568,
    r_ankle_roll: -0.0397}
- beat: 10.375
  pose: {head_pan: -0.0145, head_tilt: -0.1821, l_shoulder_pitch: 0.0187, l_shoulder_roll: 0.1457, l_elbow: 0.3128, r_shoulder_pitch: -0.0453, r_shoulder_roll: -0.1709, r_elbow: 0.3996, l_hip_yaw: 0.1436,
    l_hip_roll: -0.0236, l_hip_pitch: 0.1736, l_knee: 0.6897, l_ankle_pitch: 0.4829, l_ankle_roll: 0.0311, r_hip_yaw: 0.1413, r_hip_roll: 0.047, r_hip_pitch: 0.3442, r_knee: 0.7339, r_ankle_pitch: 0.3564,
    r_ankle_roll: -0.0396}
- beat: 10.5
  pose: {head_pan: -0.0138, head_tilt: -0.1815, l_shoulder_pitch: 0.0198, l_shoulder_roll: 0.1441, l_elbow: 0.311, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1682, r_elbow: 0.387, l_hip_yaw: 0.1446,
    l_hip_roll: -0.0233, l_hip_pitch: 0.1733, l_knee: 0.6899, l_ankle_pitch: 0.4832, l_ankle_roll: 0.0309, r_hip_yaw: 0.1422, r_hip_roll: 0.0473, r_hip_pitch: 0.3442, r_knee: 0.7338, r_ankle_pitch: 0.3563,
    r_ankle_roll: -0.0397}
- beat: 10.625
  pose: {head_pan: -0.0133, head_tilt: -0.1788, l_shoulder_pitch: 0.0158, l_shoulder_roll: 0.1448, l_elbow: 0.3164, r_shoulder_pitch: -0.0386, r_shoulder_roll: -0.1656, r_elbow: 0.3708, l_hip_yaw: 0.1397,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1738, l_knee: 0.69, l_ankle_pitch: 0.4826, l_ankle_roll: 0.0311, r_hip_yaw: 0.1374, r_hip_roll: 0.047, r_hip_pitch: 0.343, r_knee: 0.7339, r_ankle_pitch: 0.3574,
    r_ankle_roll: -0.0397}
- beat: 10.75
  pose: {head_pan: -0.0126, head_tilt: -0.1737, l_shoulder_pitch: 0.0099, l_shoulder_roll: 0.1483, l_elbow: 0.3332, r_shoulder_pitch: -0.0344, r_shoulder_roll: -0.1642, r_elbow: 0.3542, l_hip_yaw: 0.1293,
    l_hip_roll: -0.0255, l_hip_pitch: 0.1756, l_knee: 0.69, l_ankle_pitch: 0.4808, l_ankle_roll: 0.0318, r_hip_yaw: 0.1269, r_hip_roll: 0.0458, r_hip_pitch: 0.3411, r_knee: 0.734, r_ankle_pitch: 0.3594,
    r_ankle_roll: -0.0395}
- beat: 10.875
  pose: {head_pan: -0.0121, head_tilt: -0.1687, l_shoulder_pitch: 0.0049, l_shoulder_roll: 0.1521, l_elbow: 0.3494, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1641, r_elbow: 0.3429, l_hip_yaw: 0.1194,
    l_hip_roll: -0.0273, l_hip_pitch: 0.1779, l_knee: 0.6898, l_ankle_pitch: 0.4787, l_ankle_roll: 0.0325, r_hip_yaw: 0.1171, r_hip_roll: 0.0444, r_hip_pitch: 0.3399, r_knee: 0.7341, r_ankle_pitch: 0.361,
    r_ankle_roll: -0.0392}
- beat: 11
  pose: {head_pan: -0.0117, head_tilt: -0.1652, l_shoulder_pitch: 0.0018, l_shoulder_roll: 0.1547, l_elbow: 0.3599, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.1643, r_elbow: 0.336, l_hip_yaw: 0.1126,
    l_hip_roll: -0.0286, l_hip_pitch: 0.1796, l_knee: 0.6896, l_ankle_pitch: 0.4772, l_ankle_roll: 0.033, r_hip_yaw: 0.1103, r_hip_roll: 0.0434, r_hip_pitch: 0.3393, r_knee: 0.7341, r_ankle_pitch: 0.362,
    r_ankle_roll: -0.039}
- beat: 11.125
  pose: {head_pan: -0.0113, head_tilt: -0.1613, l_shoulder_pitch: -0.0009, l_shoulder_roll: 0.1579, l_elbow: 0.3694, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.1651, r_elbow: 0.3292, l_hip_yaw: 0.1052,
    l_hip_roll: -0.0303, l_hip_pitch: 0.1818, l_knee: 0.6892, l_ankle_pitch: 0.4753, l_ankle_roll: 0.0337, r_hip_yaw: 0.1028, r_hip_roll: 0.042, r_hip_pitch: 0.339, r_knee: 0.7341, r_ankle_pitch: 0.3631,
    r_ankle_roll: -0.0386}
- beat: 11.25
  pose: {head_pan: -0.0105, head_tilt: -0.1549, l_shoulder_pitch: -0.0043, l_shoulder_roll: 0.1634, l_elbow: 0.382, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1669, r_elbow: 0.3186, l_hip_yaw: 0.0923,
    l_hip_roll: -0.0332, l_hip_pitch: 0.1857, l_knee: 0.6885, l_ankle_pitch: 0.472, l_ankle_roll: 0.0348, r_hip_yaw: 0.0901, r_hip_roll: 0.0395, r_hip_pitch: 0.3386, r_knee: 0.7342, r_ankle_pitch: 0.3648,
    r_ankle_roll: -0.0379}
- beat: 11.375
  pose: {head_pan: -0.0089, head_tilt: -0.1467, l_shoulder_pitch: -0.0062, l_shoulder_roll: 0.1711, l_elbow: 0.3889, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.1718, r_elbow: 0.3086, l_hip_yaw: 0.0729,
    l_hip_roll: -0.038, l_hip_pitch: 0.1914, l_knee: 0.687, l_ankle_pitch: 0.4668, l_ankle_roll: 0.0366, r_hip_yaw: 0.0707, r_hip_roll: 0.0353, r_hip_pitch: 0.3382, r_knee: 0.7346, r_ankle_pitch: 0.3675,
    r_ankle_roll: -0.0367}
- beat: 11.5
  pose: {head_pan: -0.0061, head_tilt: -0.1427, l_shoulder_pitch: -0.0058, l_shoulder_roll: 0.1751, l_elbow: 0.3748, r_shoulder_pitch: -0.012, r_shoulder_roll: -0.1785, r_elbow: 0.3166, l_hip_yaw: 0.0516,
    l_hip_roll: -0.0436, l_hip_pitch: 0.1955, l_knee: 0.6853, l_ankle_pitch: 0.4618, l_ankle_roll: 0.0388, r_hip_yaw: 0.0496, r_hip_roll: 0.0301, r_hip_pitch: 0.3363, r_knee: 0.7362, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.035}
- beat: 11.625
  pose: {head_pan: -0.0029, head_tilt: -0.1442, l_shoulder_pitch: -0.0059, l_shoulder_roll: 0.1716, l_elbow: 0.3486, r_shoulder_pitch: -0.0217, r_shoulder_roll: -0.1828, r_elbow: 0.335, l_hip_yaw: 0.0321,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1959, l_knee: 0.683, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0413, r_hip_yaw: 0.0299, r_hip_roll: 0.0236, r_hip_pitch: 0.3325, r_knee: 0.7399, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0327}
- beat: 11.75
  pose: {head_pan: 0.0002, head_tilt: -0.1475, l_shoulder_pitch: -0.0092, l_shoulder_roll: 0.1631, l_elbow: 0.3254, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1866, r_elbow: 0.3498, l_hip_yaw: 0.016,
    l_hip_roll: -0.0575, l_hip_pitch: 0.194, l_knee: 0.6804, l_ankle_pitch: 0.455, l_ankle_roll: 0.044, r_hip_yaw: 0.0137, r_hip_roll: 0.0166, r_hip_pitch: 0.3285, r_knee: 0.7447, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0301}
- beat: 11.875
  pose: {head_pan: 0.0021, head_tilt: -0.1493, l_shoulder_pitch: -0.0128, l_shoulder_roll: 0.157, l_elbow: 0.3109, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.1891, r_elbow: 0.3573, l_hip_yaw: 0.0053,
    l_hip_roll: -0.0624, l_hip_pitch: 0.1925, l_knee: 0.6786, l_ankle_pitch: 0.4532, l_ankle_roll: 0.0458, r_hip_yaw: 0.0029, r_hip_roll: 0.0116, r_hip_pitch: 0.3255, r_knee: 0.7481, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0283}
- beat: 12
  pose: {head_pan: 0.0031, head_tilt: -0.1503, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.1537, l_elbow: 0.3025, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.1902, r_elbow: 0.3611, l_hip_yaw: -0.0011,
    l_hip_roll: -0.0653, l_hip_pitch: 0.1916, l_knee: 0.6776, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0469, r_hip_yaw: -0.0036, r_hip_roll: 0.0087, r_hip_pitch: 0.3237, r_knee: 0.7501, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0272}
- beat: 12.125
  pose: {head_pan: 0.0038, head_tilt: -0.1512, l_shoulder_pitch: -0.0178, l_shoulder_roll: 0.1513, l_elbow: 0.294, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1906, r_elbow: 0.3644, l_hip_yaw: -0.0071,
    l_hip_roll: -0.0677, l_hip_pitch: 0.1907, l_knee: 0.6769, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0478, r_hip_yaw: -0.0097, r_hip_roll: 0.0063, r_hip_pitch: 0.3218, r_knee: 0.7517, r_ankle_pitch: 0.3951,
    r_ankle_roll: -0.0263}
- beat: 12.25
  pose: {head_pan: 0.0044, head_tilt: -0.153, l_shoulder_pitch: -0.023, l_shoulder_roll: 0.1482, l_elbow: 0.28, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.1903, r_elbow: 0.37, l_hip_yaw: -0.0164, l_hip_roll: -0.0709,
    l_hip_pitch: 0.1894, l_knee: 0.6761, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0489, r_hip_yaw: -0.0191, r_hip_roll: 0.0031, r_hip_pitch: 0.3185, r_knee: 0.7539, r_ankle_pitch: 0.399, r_ankle_roll: -0.0251}
- beat: 12.375
  pose: {head_pan: 0.0044, head_tilt: -0.157, l_shoulder_pitch: -0.0339, l_shoulder_roll: 0.1462, l_elbow: 0.2635, r_shoulder_pitch: -0.0471, r_shoulder_roll: -0.1868, r_elbow: 0.378, l_hip_yaw: -0.0286,
    l_hip_roll: -0.0734, l_hip_pitch: 0.1881, l_knee: 0.6762, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0498, r_hip_yaw: -0.0314, r_hip_roll: 0.0004, r_hip_pitch: 0.3135, r_knee: 0.7555, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0241}
- beat: 12.5
  pose: {head_pan: 0.0039, head_tilt: -0.1625, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1466, l_elbow: 0.2714, r_shoulder_pitch: -0.0464, r_shoulder_roll: -0.1814, r_elbow: 0.3811, l_hip_yaw: -0.0427,
    l_hip_roll: -0.0745, l_hip_pitch: 0.1885, l_knee: 0.6771, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0501, r_hip_yaw: -0.0457, r_hip_roll: -0.0009, r_hip_pitch: 0.3084, r_knee: 0.7555, r_ankle_pitch: 0.4074,
    r_ankle_roll: -0.0236}
- beat: 12.625
  pose: {head_pan: 0.004, head_tilt: -0.1668, l_shoulder_pitch: -0.0766, l_shoulder_roll: 0.1477, l_elbow: 0.2992, r_shoulder_pitch: -0.0467, r_shoulder_roll: -0.1809, r_elbow: 0.3818, l_hip_yaw: -0.0585,
    l_hip_roll: -0.0768, l_hip_pitch: 0.1895, l_knee: 0.6775, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0509, r_hip_yaw: -0.0615, r_hip_roll: -0.0035, r_hip_pitch: 0.3036, r_knee: 0.756, r_ankle_pitch: 0.4114,
    r_ankle_roll: -0.0225}
- beat: 12.75
  pose: {head_pan: 0.0039, head_tilt: -0.1693, l_shoulder_pitch: -0.0877, l_shoulder_roll: 0.1488, l_elbow: 0.3163, r_shoulder_pitch: -0.0476, r_shoulder_roll: -0.1829, r_elbow: 0.3836, l_hip_yaw: -0.0692,
    l_hip_roll: -0.0789, l_hip_pitch: 0.19, l_knee: 0.6775, l_ankle_pitch: 0.4456, l_ankle_roll: 0.0516, r_hip_yaw: -0.0723, r_hip_roll: -0.0059, r_hip_pitch: 0.3005, r_knee: 0.7567, r_ankle_pitch: 0.4143,
    r_ankle_roll: -0.0215}
- beat: 12.875
  pose: {head_pan: 0.0038, head_tilt: -0.1703, l_shoulder_pitch: -0.0922, l_shoulder_roll: 0.1497, l_elbow: 0.324, r_shoulder_pitch: -0.0449, r_shoulder_roll: -0.1836, r_elbow: 0.3804, l_hip_yaw: -0.0745,
    l_hip_roll: -0.08, l_hip_pitch: 0.1904, l_knee: 0.6775, l_ankle_pitch: 0.4447, l_ankle_roll: 0.0519, r_hip_yaw: -0.0776, r_hip_roll: -0.0071, r_hip_pitch: 0.2992, r_knee: 0.757, r_ankle_pitch: 0.4156,
    r_ankle_roll: -0.021}
- beat: 13
  pose: {head_pan: 0.0038, head_tilt: -0.1708, l_shoulder_pitch: -0.0944, l_shoulder_roll: 0.1503, l_elbow: 0.3279, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1837, r_elbow: 0.3759, l_hip_yaw: -0.0773,
    l_hip_roll: -0.0805, l_hip_pitch: 0.1908, l_knee: 0.6775, l_ankle_pitch: 0.4442, l_ankle_roll: 0.0521, r_hip_yaw: -0.0804, r_hip_roll: -0.0077, r_hip_pitch: 0.2986, r_knee: 0.7572, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.0208}
- beat: 13.125
  pose: {head_pan: 0.0038, head_tilt: -0.1715, l_shoulder_pitch: -0.0958, l_shoulder_roll: 0.151, l_elbow: 0.3316, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.1833, r_elbow: 0.368, l_hip_yaw: -0.0799,
    l_hip_roll: -0.0811, l_hip_pitch: 0.191, l_knee: 0.6775, l_ankle_pitch: 0.4438, l_ankle_roll: 0.0522, r_hip_yaw: -0.083, r_hip_roll: -0.0083, r_hip_pitch: 0.298, r_knee: 0.7573, r_ankle_pitch: 0.4168,
    r_ankle_roll: -0.0205}
- beat: 13.25
  pose: {head_pan: 0.0039, head_tilt: -0.1729, l_shoulder_pitch: -0.0975, l_shoulder_roll: 0.1524, l_elbow: 0.3377, r_shoulder_pitch: -0.0295, r_shoulder_roll: -0.1824, r_elbow: 0.3521, l_hip_yaw: -0.0842,
    l_hip_roll: -0.0819, l_hip_pitch: 0.1913, l_knee: 0.6775, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0525, r_hip_yaw: -0.0873, r_hip_roll: -0.0093, r_hip_pitch: 0.2969, r_knee: 0.7576, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.0202}
- beat: 13.375
  pose: {head_pan: 0.0041, head_tilt: -0.1757, l_shoulder_pitch: -0.0975, l_shoulder_roll: 0.1561, l_elbow: 0.3469, r_shoulder_pitch: -0.0198, r_shoulder_roll: -0.1807, r_elbow: 0.3261, l_hip_yaw: -0.0905,
    l_hip_roll: -0.083, l_hip_pitch: 0.1911, l_knee: 0.6778, l_ankle_pitch: 0.4424, l_ankle_roll: 0.0527, r_hip_yaw: -0.0937, r_hip_roll: -0.0107, r_hip_pitch: 0.2945, r_knee: 0.7581, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.0197}
- beat: 13.5
  pose: {head_pan: 0.0042, head_tilt: -0.1777, l_shoulder_pitch: -0.0924, l_shoulder_roll: 0.1627, l_elbow: 0.3535, r_shoulder_pitch: -0.013, r_shoulder_roll: -0.1789, r_elbow: 0.3034, l_hip_yaw: -0.0949,
    l_hip_roll: -0.0833, l_hip_pitch: 0.191, l_knee: 0.6783, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0526, r_hip_yaw: -0.0981, r_hip_roll: -0.0111, r_hip_pitch: 0.2926, r_knee: 0.7583, r_ankle_pitch: 0.4206,
    r_ankle_roll: -0.0197}
- beat: 13.625
  pose: {head_pan: 0.0043, head_tilt: -0.1777, l_shoulder_pitch: -0.0872, l_shoulder_roll: 0.1665, l_elbow: 0.3541, r_shoulder_pitch: -0.0071, r_shoulder_roll: -0.1781, r_elbow: 0.2893, l_hip_yaw: -0.0935,
    l_hip_roll: -0.0828, l_hip_pitch: 0.1906, l_knee: 0.6786, l_ankle_pitch: 0.4424, l_ankle_roll: 0.0523, r_hip_yaw: -0.0968, r_hip_roll: -0.0106, r_hip_pitch: 0.2926, r_knee: 0.7582, r_ankle_pitch: 0.4203,
    r_ankle_roll: -0.02}
- beat: 13.75
  pose: {head_pan: 0.0046, head_tilt: -0.1768, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.1672, l_elbow: 0.3536, r_shoulder_pitch: -0.0033, r_shoulder_roll: -0.1773, r_elbow: 0.2808, l_hip_yaw: -0.0905,
    l_hip_roll: -0.0823, l_hip_pitch: 0.1903, l_knee: 0.6786, l_ankle_pitch: 0.4429, l_ankle_roll: 0.0521, r_hip_yaw: -0.0938, r_hip_roll: -0.0099, r_hip_pitch: 0.2933, r_knee: 0.7581, r_ankle_pitch: 0.4196,
    r_ankle_roll: -0.0203}
- beat: 13.875
  pose: {head_pan: 0.0047, head_tilt: -0.1758, l_shoulder_pitch: -0.0849, l_shoulder_roll: 0.1674, l_elbow: 0.3534, r_shoulder_pitch: -0.0012, r_shoulder_roll: -0.1766, r_elbow: 0.2758, l_hip_yaw: -0.0888,
    l_hip_roll: -0.0819, l_hip_pitch: 0.1903, l_knee: 0.6786, l_ankle_pitch: 0.443, l_ankle_roll: 0.052, r_hip_yaw: -0.0921, r_hip_roll: -0.0094, r_hip_pitch: 0.2938, r_knee: 0.758, r_ankle_pitch: 0.4191,
    r_ankle_roll: -0.0205}
- beat: 14
  pose: {head_pan: 0.0048, head_tilt: -0.1751, l_shoulder_pitch: -0.0844, l_shoulder_roll: 0.1675, l_elbow: 0.3534, r_shoulder_pitch: -0.0001, r_shoulder_roll: -0.1762, r_elbow: 0.2729, l_hip_yaw: -0.0879,
    l_hip_roll: -0.0816, l_hip_pitch: 0.1904, l_knee: 0.6785, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0519, r_hip_yaw: -0.0912, r_hip_roll: -0.0092, r_hip_pitch: 0.2942, r_knee: 0.7578, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0206}
- beat: 14.125
  pose: {head_pan: 0.0049, head_tilt: -0.1745, l_shoulder_pitch: -0.0838, l_shoulder_roll: 0.1677, l_elbow: 0.3533, r_shoulder_pitch: 0.0008, r_shoulder_roll: -0.1757, r_elbow: 0.2704, l_hip_yaw: -0.0871,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1905, l_knee: 0.6785, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0518, r_hip_yaw: -0.0903, r_hip_roll: -0.0089, r_hip_pitch: 0.2946, r_knee: 0.7577, r_ankle_pitch: 0.4184,
    r_ankle_roll: -0.0208}
- beat: 14.25
  pose: {head_pan: 0.005, head_tilt: -0.1736, l_shoulder_pitch: -0.0829, l_shoulder_roll: 0.168, l_elbow: 0.3533, r_shoulder_pitch: 0.0019, r_shoulder_roll: -0.175, r_elbow: 0.2672, l_hip_yaw: -0.0856,
    l_hip_roll: -0.0811, l_hip_pitch: 0.1905, l_knee: 0.6785, l_ankle_pitch: 0.4433, l_ankle_roll: 0.0517, r_hip_yaw: -0.0889, r_hip_roll: -0.0086, r_hip_pitch: 0.2951, r_knee: 0.7576, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0209}
- beat: 14.375
  pose: {head_pan: 0.0054, head_tilt: -0.1724, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.1681, l_elbow: 0.3531, r_shoulder_pitch: 0.0016, r_shoulder_roll: -0.174, r_elbow: 0.2652, l_hip_yaw: -0.083,
    l_hip_roll: -0.0808, l_hip_pitch: 0.1901, l_knee: 0.6784, l_ankle_pitch: 0.4437, l_ankle_roll: 0.0516, r_hip_yaw: -0.0862, r_hip_roll: -0.0082, r_hip_pitch: 0.2958, r_knee: 0.7577, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0211}
- beat: 14.5
  pose: {head_pan: 0.0065, head_tilt: -0.1709, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.1669, l_elbow: 0.3518, r_shoulder_pitch: -0.0027, r_shoulder_roll: -0.1732, r_elbow: 0.266, l_hip_yaw: -0.0794,
    l_hip_roll: -0.081, l_hip_pitch: 0.1885, l_knee: 0.678, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0516, r_hip_yaw: -0.0826, r_hip_roll: -0.0083, r_hip_pitch: 0.2959, r_knee: 0.7584, r_ankle_pitch: 0.4176,
    r_ankle_roll: -0.0212}
- beat: 14.625
  pose: {head_pan: 0.0075, head_tilt: -0.1698, l_shoulder_pitch: -0.0843, l_shoulder_roll: 0.1642, l_elbow: 0.3517, r_shoulder_pitch: -0.0104, r_shoulder_roll: -0.1718, r_elbow: 0.2647, l_hip_yaw: -0.0762,
    l_hip_roll: -0.0816, l_hip_pitch: 0.1854, l_knee: 0.6778, l_ankle_pitch: 0.4459, l_ankle_roll: 0.0519, r_hip_yaw: -0.0795, r_hip_roll: -0.0088, r_hip_pitch: 0.2947, r_knee: 0.7598, r_ankle_pitch: 0.4188,
    r_ankle_roll: -0.021}
- beat: 14.75
  pose: {head_pan: 0.0075, head_tilt: -0.17, l_shoulder_pitch: -0.087, l_shoulder_roll: 0.1608, l_elbow: 0.3523, r_shoulder_pitch: -0.0171, r_shoulder_roll: -0.1701, r_elbow: 0.2621, l_hip_yaw: -0.0734,
    l_hip_roll: -0.0816, l_hip_pitch: 0.1824, l_knee: 0.678, l_ankle_pitch: 0.4476, l_ankle_roll: 0.052, r_hip_yaw: -0.0769, r_hip_roll: -0.0087, r_hip_pitch: 0.2929, r_knee: 0.7607, r_ankle_pitch: 0.4198,
    r_ankle_roll: -0.021}
- beat: 14.875
  pose: {head_pan: 0.0071, head_tilt: -0.1704, l_shoulder_pitch: -0.0875, l_shoulder_roll: 0.1584, l_elbow: 0.3509, r_shoulder_pitch: -0.0209, r_shoulder_roll: -0.1695, r_elbow: 0.2611, l_hip_yaw: -0.0714,
    l_hip_roll: -0.0812, l_hip_pitch: 0.1807, l_knee: 0.6784, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0519, r_hip_yaw: -0.075, r_hip_roll: -0.0082, r_hip_pitch: 0.2919, r_knee: 0.7609, r_ankle_pitch: 0.4202,
    r_ankle_roll: -0.0212}
- beat: 15
  pose: {head_pan: 0.0069, head_tilt: -0.1706, l_shoulder_pitch: -0.087, l_shoulder_roll: 0.1568, l_elbow: 0.3492, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1695, r_elbow: 0.2608, l_hip_yaw: -0.07,
    l_hip_roll: -0.0808, l_hip_pitch: 0.1799, l_knee: 0.6787, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0518, r_hip_yaw: -0.0736, r_hip_roll: -0.0078, r_hip_pitch: 0.2914, r_knee: 0.7609, r_ankle_pitch: 0.4202,
    r_ankle_roll: -0.0213}
- beat: 15.125
  pose: {head_pan: 0.0066, head_tilt: -0.1707, l_shoulder_pitch: -0.0855, l_shoulder_roll: 0.1554, l_elbow: 0.346, r_shoulder_pitch: -0.0242, r_shoulder_roll: -0.1698, r_elbow: 0.2611, l_hip_yaw: -0.0684,
    l_hip_roll: -0.0803, l_hip_pitch: 0.1792, l_knee: 0.679, l_ankle_pitch: 0.45, l_ankle_roll: 0.0517, r_hip_yaw: -0.072, r_hip_roll: -0.0072, r_hip_pitch: 0.2911, r_knee: 0.7608, r_ankle_pitch: 0.4201,
    r_ankle_roll: -0.0215}
- beat: 15.25
  pose: {head_pan: 0.0062, head_tilt: -0.1707, l_shoulder_pitch: -0.082, l_shoulder_roll: 0.1532, l_elbow: 0.3393, r_shoulder_pitch: -0.0256, r_shoulder_roll: -0.1706, r_elbow: 0.262, l_hip_yaw: -0.0653,
    l_hip_roll: -0.0791, l_hip_pitch: 0.1782, l_knee: 0.6796, l_ankle_pitch: 0.4511, l_ankle_roll: 0.0514, r_hip_yaw: -0.069, r_hip_roll: -0.006, r_hip_pitch: 0.2908, r_knee: 0.7604, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.0219}
- beat: 15.375
  pose: {head_pan: 0.0059, head_tilt: -0.1708, l_shoulder_pitch: -0.0749, l_shoulder_roll: 0.1497, l_elbow: 0.3269, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1722, r_elbow: 0.2648, l_hip_yaw: -0.0597,
    l_hip_roll: -0.077, l_hip_pitch: 0.1774, l_knee: 0.6805, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0508, r_hip_yaw: -0.0634, r_hip_roll: -0.0037, r_hip_pitch: 0.291, r_knee: 0.7594, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.0226}
- beat: 15.5
  pose: {head_pan: 0.0064, head_tilt: -0.1712, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.145, l_elbow: 0.313, r_shoulder_pitch: -0.0219, r_shoulder_roll: -0.1727, r_elbow: 0.2681, l_hip_yaw: -0.0509,
    l_hip_roll: -0.0741, l_hip_pitch: 0.1769, l_knee: 0.6814, l_ankle_pitch: 0.4542, l_ankle_roll: 0.05, r_hip_yaw: -0.0546, r_hip_roll: -0.0006, r_hip_pitch: 0.2927, r_knee: 0.7581, r_ankle_pitch: 0.4153,
    r_ankle_roll: -0.0237}
- beat: 15.625
  pose: {head_pan: 0.0076, head_tilt: -0.1722, l_shoulder_pitch: -0.0558, l_shoulder_roll: 0.1417, l_elbow: 0.3014, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1693, r_elbow: 0.269, l_hip_yaw: -0.0403,
    l_hip_roll: -0.0708, l_hip_pitch: 0.1756, l_knee: 0.6824, l_ankle_pitch: 0.4564, l_ankle_roll: 0.0488, r_hip_yaw: -0.044, r_hip_roll: 0.003, r_hip_pitch: 0.2942, r_knee: 0.7569, r_ankle_pitch: 0.4124,
    r_ankle_roll: -0.025}
- beat: 15.75
  pose: {head_pan: 0.0085, head_tilt: -0.1728, l_shoulder_pitch: -0.0524, l_shoulder_roll: 0.1394, l_elbow: 0.2956, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1641, r_elbow: 0.2699, l_hip_yaw: -0.0321,
    l_hip_roll: -0.0678, l_hip_pitch: 0.1742, l_knee: 0.6834, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0478, r_hip_yaw: -0.0359, r_hip_roll: 0.0061, r_hip_pitch: 0.2947, r_knee: 0.7559, r_ankle_pitch: 0.4105,
    r_ankle_roll: -0.0262}
- beat: 15.875
  pose: {head_pan: 0.0089, head_tilt: -0.1723, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.1375, l_elbow: 0.2942, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.161, r_elbow: 0.2711, l_hip_yaw: -0.0272,
    l_hip_roll: -0.0659, l_hip_pitch: 0.1734, l_knee: 0.684, l_ankle_pitch: 0.4598, l_ankle_roll: 0.0471, r_hip_yaw: -0.031, r_hip_roll: 0.0081, r_hip_pitch: 0.2952, r_knee: 0.7552, r_ankle_pitch: 0.4093,
    r_ankle_roll: -0.027}
- beat: 16
  pose: {head_pan: 0.009, head_tilt: -0.1718, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.1364, l_elbow: 0.2941, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1594, r_elbow: 0.2721, l_hip_yaw: -0.0244,
    l_hip_roll: -0.0649, l_hip_pitch: 0.1731, l_knee: 0.6843, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0467, r_hip_yaw: -0.0282, r_hip_roll: 0.0092, r_hip_pitch: 0.2955, r_knee: 0.7547, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0274}
