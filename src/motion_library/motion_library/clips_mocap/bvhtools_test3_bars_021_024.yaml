# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_021_024
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 21-24
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.001, head_tilt: -0.1602, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.1421, l_elbow: 0.2829, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.2023, r_elbow: 0.3746, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1817, l_knee: 0.6659, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0534, r_hip_yaw: 0.0036, r_hip_roll: -0.0104, r_hip_pitch: 0.3299, r_knee: 0.7664, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0206}
- beat: 0.125
  pose: {head_pan: -0.0015, head_tilt: -0.1603, l_shoulder_pitch: -0.0158, l_shoulder_roll: 0.1399, l_elbow: 0.2773, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.2028, r_elbow: 0.3765, l_hip_yaw: 0.0047,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1819, l_knee: 0.666, l_ankle_pitch: 0.448, l_ankle_roll: 0.0535, r_hip_yaw: 0.002, r_hip_roll: -0.0106, r_hip_pitch: 0.3295, r_knee: 0.7663, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0204}
- beat: 0.25
  pose: {head_pan: -0.0021, head_tilt: -0.1605, l_shoulder_pitch: -0.0159, l_shoulder_roll: 0.1377, l_elbow: 0.2735, r_shoulder_pitch: -0.0377, r_shoulder_roll: -0.2028, r_elbow: 0.3779, l_hip_yaw: 0.0035,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1818, l_knee: 0.6661, l_ankle_pitch: 0.448, l_ankle_roll: 0.0536, r_hip_yaw: 0.0008, r_hip_roll: -0.0106, r_hip_pitch: 0.3289, r_knee: 0.7663, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0203}
- beat: 0.375
  pose: {head_pan: -0.0028, head_tilt: -0.1606, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1363, l_elbow: 0.2718, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.2025, r_elbow: 0.3799, l_hip_yaw: 0.0023,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1813, l_knee: 0.6664, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0536, r_hip_yaw: -0.0004, r_hip_roll: -0.0106, r_hip_pitch: 0.3279, r_knee: 0.7664, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0203}
- beat: 0.5
  pose: {head_pan: -0.0033, head_tilt: -0.161, l_shoulder_pitch: -0.0168, l_shoulder_roll: 0.1357, l_elbow: 0.2716, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.2021, r_elbow: 0.3831, l_hip_yaw: 0.0007,
    l_hip_roll: -0.0846, l_hip_pitch: 0.1806, l_knee: 0.6667, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0537, r_hip_yaw: -0.002, r_hip_roll: -0.0107, r_hip_pitch: 0.3265, r_knee: 0.7666, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0203}
- beat: 0.625
  pose: {head_pan: -0.0032, head_tilt: -0.1613, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.1357, l_elbow: 0.2736, r_shoulder_pitch: -0.0427, r_shoulder_roll: -0.2016, r_elbow: 0.385, l_hip_yaw: -0.001,
    l_hip_roll: -0.0853, l_hip_pitch: 0.1795, l_knee: 0.6667, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0539, r_hip_yaw: -0.0039, r_hip_roll: -0.0114, r_hip_pitch: 0.3251, r_knee: 0.7674, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.02}
- beat: 0.75
  pose: {head_pan: -0.0026, head_tilt: -0.1612, l_shoulder_pitch: -0.0203, l_shoulder_roll: 0.1361, l_elbow: 0.2791, r_shoulder_pitch: -0.0428, r_shoulder_roll: -0.2011, r_elbow: 0.3827, l_hip_yaw: -0.0029,
    l_hip_roll: -0.0865, l_hip_pitch: 0.1782, l_knee: 0.6663, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0543, r_hip_yaw: -0.0058, r_hip_roll: -0.0126, r_hip_pitch: 0.3239, r_knee: 0.7686, r_ankle_pitch: 0.4053,
    r_ankle_roll: -0.0196}
- beat: 0.875
  pose: {head_pan: -0.0015, head_tilt: -0.1604, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1367, l_elbow: 0.2867, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.2002, r_elbow: 0.3749, l_hip_yaw: -0.005,
    l_hip_roll: -0.088, l_hip_pitch: 0.1769, l_knee: 0.6659, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0547, r_hip_yaw: -0.008, r_hip_roll: -0.0141, r_hip_pitch: 0.3227, r_knee: 0.7699, r_ankle_pitch: 0.4069,
    r_ankle_roll: -0.0192}
- beat: 1
  pose: {head_pan: -0.0002, head_tilt: -0.1594, l_shoulder_pitch: -0.0294, l_shoulder_roll: 0.1374, l_elbow: 0.2937, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.1984, r_elbow: 0.3611, l_hip_yaw: -0.0075,
    l_hip_roll: -0.0893, l_hip_pitch: 0.1758, l_knee: 0.6655, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0552, r_hip_yaw: -0.0105, r_hip_roll: -0.0155, r_hip_pitch: 0.3214, r_knee: 0.7712, r_ankle_pitch: 0.4085,
    r_ankle_roll: -0.0187}
- beat: 1.125
  pose: {head_pan: 0.0013, head_tilt: -0.1588, l_shoulder_pitch: -0.0319, l_shoulder_roll: 0.1378, l_elbow: 0.2985, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1956, r_elbow: 0.3414, l_hip_yaw: -0.0114,
    l_hip_roll: -0.0907, l_hip_pitch: 0.1751, l_knee: 0.6652, l_ankle_pitch: 0.4478, l_ankle_roll: 0.0556, r_hip_yaw: -0.0145, r_hip_roll: -0.0169, r_hip_pitch: 0.3199, r_knee: 0.7722, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0183}
- beat: 1.25
  pose: {head_pan: 0.0027, head_tilt: -0.1594, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.138, l_elbow: 0.3022, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1931, r_elbow: 0.3205, l_hip_yaw: -0.0178,
    l_hip_roll: -0.0922, l_hip_pitch: 0.1749, l_knee: 0.6652, l_ankle_pitch: 0.4471, l_ankle_roll: 0.056, r_hip_yaw: -0.021, r_hip_roll: -0.0185, r_hip_pitch: 0.3177, r_knee: 0.773, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0178}
- beat: 1.375
  pose: {head_pan: 0.0038, head_tilt: -0.1609, l_shoulder_pitch: -0.0339, l_shoulder_roll: 0.1379, l_elbow: 0.3052, r_shoulder_pitch: -0.0228, r_shoulder_roll: -0.1912, r_elbow: 0.3009, l_hip_yaw: -0.0262,
    l_hip_roll: -0.0936, l_hip_pitch: 0.1749, l_knee: 0.6655, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0565, r_hip_yaw: -0.0294, r_hip_roll: -0.0199, r_hip_pitch: 0.3148, r_knee: 0.7735, r_ankle_pitch: 0.4146,
    r_ankle_roll: -0.0172}
- beat: 1.5
  pose: {head_pan: 0.0048, head_tilt: -0.1623, l_shoulder_pitch: -0.035, l_shoulder_roll: 0.1379, l_elbow: 0.3071, r_shoulder_pitch: -0.0204, r_shoulder_roll: -0.1886, r_elbow: 0.2816, l_hip_yaw: -0.0348,
    l_hip_roll: -0.0942, l_hip_pitch: 0.1752, l_knee: 0.6662, l_ankle_pitch: 0.4457, l_ankle_roll: 0.0567, r_hip_yaw: -0.0381, r_hip_roll: -0.0207, r_hip_pitch: 0.3116, r_knee: 0.7734, r_ankle_pitch: 0.4167,
    r_ankle_roll: -0.0169}
- beat: 1.625
  pose: {head_pan: 0.0056, head_tilt: -0.1623, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1387, l_elbow: 0.3086, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.1848, r_elbow: 0.2629, l_hip_yaw: -0.0423,
    l_hip_roll: -0.094, l_hip_pitch: 0.1761, l_knee: 0.6672, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0565, r_hip_yaw: -0.0456, r_hip_roll: -0.0205, r_hip_pitch: 0.3088, r_knee: 0.7726, r_ankle_pitch: 0.418,
    r_ankle_roll: -0.017}
- beat: 1.75
  pose: {head_pan: 0.0061, head_tilt: -0.1613, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.1402, l_elbow: 0.3113, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1801, r_elbow: 0.2478, l_hip_yaw: -0.0486,
    l_hip_roll: -0.0929, l_hip_pitch: 0.1772, l_knee: 0.6685, l_ankle_pitch: 0.445, l_ankle_roll: 0.0561, r_hip_yaw: -0.052, r_hip_roll: -0.0196, r_hip_pitch: 0.3064, r_knee: 0.7713, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0173}
- beat: 1.875
  pose: {head_pan: 0.0061, head_tilt: -0.1604, l_shoulder_pitch: -0.0413, l_shoulder_roll: 0.1421, l_elbow: 0.3152, r_shoulder_pitch: -0.0077, r_shoulder_roll: -0.1749, r_elbow: 0.2365, l_hip_yaw: -0.0541,
    l_hip_roll: -0.0916, l_hip_pitch: 0.1783, l_knee: 0.6699, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0555, r_hip_yaw: -0.0575, r_hip_roll: -0.0184, r_hip_pitch: 0.3041, r_knee: 0.7698, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0178}
- beat: 2
  pose: {head_pan: 0.0057, head_tilt: -0.1599, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.1436, l_elbow: 0.3189, r_shoulder_pitch: -0.0033, r_shoulder_roll: -0.1694, r_elbow: 0.2285, l_hip_yaw: -0.0583,
    l_hip_roll: -0.0901, l_hip_pitch: 0.1792, l_knee: 0.6713, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0549, r_hip_yaw: -0.0618, r_hip_roll: -0.0169, r_hip_pitch: 0.3021, r_knee: 0.7683, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0183}
- beat: 2.125
  pose: {head_pan: 0.0051, head_tilt: -0.1596, l_shoulder_pitch: -0.0516, l_shoulder_roll: 0.1446, l_elbow: 0.3216, r_shoulder_pitch: -0.0009, r_shoulder_roll: -0.1653, r_elbow: 0.2261, l_hip_yaw: -0.0613,
    l_hip_roll: -0.0886, l_hip_pitch: 0.1803, l_knee: 0.6724, l_ankle_pitch: 0.4452, l_ankle_roll: 0.0543, r_hip_yaw: -0.0648, r_hip_roll: -0.0154, r_hip_pitch: 0.3009, r_knee: 0.7668, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0189}
- beat: 2.25
  pose: {head_pan: 0.0048, head_tilt: -0.1593, l_shoulder_pitch: -0.0584, l_shoulder_roll: 0.1453, l_elbow: 0.3247, r_shoulder_pitch: -0.002, r_shoulder_roll: -0.164, r_elbow: 0.2294, l_hip_yaw: -0.0637,
    l_hip_roll: -0.0876, l_hip_pitch: 0.1813, l_knee: 0.6731, l_ankle_pitch: 0.4452, l_ankle_roll: 0.054, r_hip_yaw: -0.0671, r_hip_roll: -0.0145, r_hip_pitch: 0.3002, r_knee: 0.7657, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.0192}
- beat: 2.375
  pose: {head_pan: 0.0048, head_tilt: -0.1597, l_shoulder_pitch: -0.0664, l_shoulder_roll: 0.145, l_elbow: 0.3304, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.1647, r_elbow: 0.2347, l_hip_yaw: -0.066,
    l_hip_roll: -0.0875, l_hip_pitch: 0.182, l_knee: 0.6732, l_ankle_pitch: 0.445, l_ankle_roll: 0.054, r_hip_yaw: -0.0694, r_hip_roll: -0.0144, r_hip_pitch: 0.2997, r_knee: 0.7652, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0191}
- beat: 2.5
  pose: {head_pan: 0.0051, head_tilt: -0.1608, l_shoulder_pitch: -0.076, l_shoulder_roll: 0.1436, l_elbow: 0.3391, r_shoulder_pitch: -0.0061, r_shoulder_roll: -0.1661, r_elbow: 0.2386, l_hip_yaw: -0.0685,
    l_hip_roll: -0.0881, l_hip_pitch: 0.1824, l_knee: 0.6731, l_ankle_pitch: 0.4446, l_ankle_roll: 0.0543, r_hip_yaw: -0.0719, r_hip_roll: -0.0151, r_hip_pitch: 0.2993, r_knee: 0.7653, r_ankle_pitch: 0.4201,
    r_ankle_roll: -0.0188}
- beat: 2.625
  pose: {head_pan: 0.0055, head_tilt: -0.162, l_shoulder_pitch: -0.0853, l_shoulder_roll: 0.142, l_elbow: 0.3476, r_shoulder_pitch: -0.0061, r_shoulder_roll: -0.1672, r_elbow: 0.2416, l_hip_yaw: -0.0711,
    l_hip_roll: -0.0887, l_hip_pitch: 0.1825, l_knee: 0.673, l_ankle_pitch: 0.4443, l_ankle_roll: 0.0545, r_hip_yaw: -0.0745, r_hip_roll: -0.0158, r_hip_pitch: 0.2987, r_knee: 0.7655, r_ankle_pitch: 0.4208,
    r_ankle_roll: -0.0184}
- beat: 2.75
  pose: {head_pan: 0.0057, head_tilt: -0.1626, l_shoulder_pitch: -0.0917, l_shoulder_roll: 0.1414, l_elbow: 0.3521, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.168, r_elbow: 0.2461, l_hip_yaw: -0.0735,
    l_hip_roll: -0.0888, l_hip_pitch: 0.1825, l_knee: 0.6733, l_ankle_pitch: 0.4443, l_ankle_roll: 0.0546, r_hip_yaw: -0.0769, r_hip_roll: -0.016, r_hip_pitch: 0.2975, r_knee: 0.7653, r_ankle_pitch: 0.4215,
    r_ankle_roll: -0.0183}
- beat: 2.875
  pose: {head_pan: 0.0057, head_tilt: -0.1628, l_shoulder_pitch: -0.0943, l_shoulder_roll: 0.1415, l_elbow: 0.3529, r_shoulder_pitch: -0.0087, r_shoulder_roll: -0.1686, r_elbow: 0.2532, l_hip_yaw: -0.0755,
    l_hip_roll: -0.0882, l_hip_pitch: 0.1824, l_knee: 0.674, l_ankle_pitch: 0.4446, l_ankle_roll: 0.0545, r_hip_yaw: -0.079, r_hip_roll: -0.0155, r_hip_pitch: 0.2962, r_knee: 0.7648, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0184}
- beat: 3
  pose: {head_pan: 0.0057, head_tilt: -0.1626, l_shoulder_pitch: -0.0942, l_shoulder_roll: 0.1415, l_elbow: 0.3517, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.169, r_elbow: 0.2624, l_hip_yaw: -0.0774,
    l_hip_roll: -0.0874, l_hip_pitch: 0.1825, l_knee: 0.6749, l_ankle_pitch: 0.445, l_ankle_roll: 0.0542, r_hip_yaw: -0.0808, r_hip_roll: -0.0146, r_hip_pitch: 0.2948, r_knee: 0.764, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0186}
- beat: 3.125
  pose: {head_pan: 0.0058, head_tilt: -0.1622, l_shoulder_pitch: -0.0929, l_shoulder_roll: 0.141, l_elbow: 0.3499, r_shoulder_pitch: -0.0196, r_shoulder_roll: -0.1691, r_elbow: 0.2718, l_hip_yaw: -0.079,
    l_hip_roll: -0.0864, l_hip_pitch: 0.1828, l_knee: 0.6757, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0539, r_hip_yaw: -0.0824, r_hip_roll: -0.0138, r_hip_pitch: 0.2937, r_knee: 0.7632, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0189}
- beat: 3.25
  pose: {head_pan: 0.006, head_tilt: -0.1618, l_shoulder_pitch: -0.0914, l_shoulder_roll: 0.1405, l_elbow: 0.349, r_shoulder_pitch: -0.0261, r_shoulder_roll: -0.1686, r_elbow: 0.2794, l_hip_yaw: -0.0801,
    l_hip_roll: -0.0857, l_hip_pitch: 0.183, l_knee: 0.6763, l_ankle_pitch: 0.4456, l_ankle_roll: 0.0537, r_hip_yaw: -0.0835, r_hip_roll: -0.013, r_hip_pitch: 0.2928, r_knee: 0.7625, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0191}
- beat: 3.375
  pose: {head_pan: 0.0066, head_tilt: -0.1617, l_shoulder_pitch: -0.0905, l_shoulder_roll: 0.1407, l_elbow: 0.3497, r_shoulder_pitch: -0.0318, r_shoulder_roll: -0.1679, r_elbow: 0.2838, l_hip_yaw: -0.0805,
    l_hip_roll: -0.0852, l_hip_pitch: 0.1829, l_knee: 0.6767, l_ankle_pitch: 0.4459, l_ankle_roll: 0.0535, r_hip_yaw: -0.084, r_hip_roll: -0.0125, r_hip_pitch: 0.2923, r_knee: 0.7622, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0192}
- beat: 3.5
  pose: {head_pan: 0.0076, head_tilt: -0.1618, l_shoulder_pitch: -0.09, l_shoulder_roll: 0.1412, l_elbow: 0.3517, r_shoulder_pitch: -0.0363, r_shoulder_roll: -0.1671, r_elbow: 0.285, l_hip_yaw: -0.0803,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1826, l_knee: 0.6769, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0534, r_hip_yaw: -0.0838, r_hip_roll: -0.0123, r_hip_pitch: 0.2919, r_knee: 0.7621, r_ankle_pitch: 0.4223,
    r_ankle_roll: -0.0194}
- beat: 3.625
  pose: {head_pan: 0.0088, head_tilt: -0.1619, l_shoulder_pitch: -0.0898, l_shoulder_roll: 0.1414, l_elbow: 0.3535, r_shoulder_pitch: -0.0401, r_shoulder_roll: -0.1662, r_elbow: 0.2842, l_hip_yaw: -0.0797,
    l_hip_roll: -0.0849, l_hip_pitch: 0.182, l_knee: 0.6769, l_ankle_pitch: 0.4466, l_ankle_roll: 0.0534, r_hip_yaw: -0.0832, r_hip_roll: -0.0122, r_hip_pitch: 0.2916, r_knee: 0.7622, r_ankle_pitch: 0.4225,
    r_ankle_roll: -0.0194}
- beat: 3.75
  pose: {head_pan: 0.0098, head_tilt: -0.1621, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.1409, l_elbow: 0.3536, r_shoulder_pitch: -0.0437, r_shoulder_roll: -0.1655, r_elbow: 0.283, l_hip_yaw: -0.0789,
    l_hip_roll: -0.085, l_hip_pitch: 0.1812, l_knee: 0.6768, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0534, r_hip_yaw: -0.0824, r_hip_roll: -0.0123, r_hip_pitch: 0.2913, r_knee: 0.7626, r_ankle_pitch: 0.4228,
    r_ankle_roll: -0.0194}
- beat: 3.875
  pose: {head_pan: 0.0106, head_tilt: -0.1626, l_shoulder_pitch: -0.0881, l_shoulder_roll: 0.1395, l_elbow: 0.3519, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1651, r_elbow: 0.2821, l_hip_yaw: -0.0778,
    l_hip_roll: -0.0853, l_hip_pitch: 0.1803, l_knee: 0.6766, l_ankle_pitch: 0.4473, l_ankle_roll: 0.0535, r_hip_yaw: -0.0814, r_hip_roll: -0.0126, r_hip_pitch: 0.291, r_knee: 0.7631, r_ankle_pitch: 0.4232,
    r_ankle_roll: -0.0193}
- beat: 4
  pose: {head_pan: 0.0114, head_tilt: -0.1636, l_shoulder_pitch: -0.0872, l_shoulder_roll: 0.1376, l_elbow: 0.3498, r_shoulder_pitch: -0.0511, r_shoulder_roll: -0.1649, r_elbow: 0.282, l_hip_yaw: -0.0765,
    l_hip_roll: -0.0856, l_hip_pitch: 0.1792, l_knee: 0.6765, l_ankle_pitch: 0.4478, l_ankle_roll: 0.0537, r_hip_yaw: -0.0801, r_hip_roll: -0.0128, r_hip_pitch: 0.2907, r_knee: 0.7636, r_ankle_pitch: 0.4236,
    r_ankle_roll: -0.0192}
- beat: 4.125
  pose: {head_pan: 0.0121, head_tilt: -0.1653, l_shoulder_pitch: -0.0863, l_shoulder_roll: 0.1359, l_elbow: 0.3486, r_shoulder_pitch: -0.0543, r_shoulder_roll: -0.1647, r_elbow: 0.2827, l_hip_yaw: -0.0753,
    l_hip_roll: -0.0857, l_hip_pitch: 0.1783, l_knee: 0.6765, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0537, r_hip_yaw: -0.0789, r_hip_roll: -0.0128, r_hip_pitch: 0.2904, r_knee: 0.7639, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.0192}
- beat: 4.25
  pose: {head_pan: 0.0127, head_tilt: -0.1668, l_shoulder_pitch: -0.0839, l_shoulder_roll: 0.1352, l_elbow: 0.3475, r_shoulder_pitch: -0.0563, r_shoulder_roll: -0.1648, r_elbow: 0.2837, l_hip_yaw: -0.0744,
    l_hip_roll: -0.0854, l_hip_pitch: 0.1779, l_knee: 0.6767, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0536, r_hip_yaw: -0.0781, r_hip_roll: -0.0125, r_hip_pitch: 0.2902, r_knee: 0.7639, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0193}
- beat: 4.375
  pose: {head_pan: 0.0132, head_tilt: -0.1677, l_shoulder_pitch: -0.0789, l_shoulder_roll: 0.1358, l_elbow: 0.3451, r_shoulder_pitch: -0.0572, r_shoulder_roll: -0.1653, r_elbow: 0.2847, l_hip_yaw: -0.0737,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1779, l_knee: 0.677, l_ankle_pitch: 0.4488, l_ankle_roll: 0.0535, r_hip_yaw: -0.0774, r_hip_roll: -0.012, r_hip_pitch: 0.2901, r_knee: 0.7636, r_ankle_pitch: 0.4233,
    r_ankle_roll: -0.0195}
- beat: 4.5
  pose: {head_pan: 0.0135, head_tilt: -0.1681, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.1371, l_elbow: 0.341, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.1662, r_elbow: 0.2855, l_hip_yaw: -0.0732,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1781, l_knee: 0.6773, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0533, r_hip_yaw: -0.0769, r_hip_roll: -0.0114, r_hip_pitch: 0.2902, r_knee: 0.7632, r_ankle_pitch: 0.4229,
    r_ankle_roll: -0.0197}
- beat: 4.625
  pose: {head_pan: 0.0137, head_tilt: -0.1682, l_shoulder_pitch: -0.0649, l_shoulder_roll: 0.1385, l_elbow: 0.3368, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.1668, r_elbow: 0.2861, l_hip_yaw: -0.0727,
    l_hip_roll: -0.0837, l_hip_pitch: 0.1783, l_knee: 0.6777, l_ankle_pitch: 0.449, l_ankle_roll: 0.0531, r_hip_yaw: -0.0764, r_hip_roll: -0.0108, r_hip_pitch: 0.2903, r_knee: 0.7628, r_ankle_pitch: 0.4224,
    r_ankle_roll: -0.02}
- beat: 4.75
  pose: {head_pan: 0.0139, head_tilt: -0.1679, l_shoulder_pitch: -0.0602, l_shoulder_roll: 0.1392, l_elbow: 0.3342, r_shoulder_pitch: -0.0569, r_shoulder_roll: -0.1668, r_elbow: 0.2871, l_hip_yaw: -0.0721,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1787, l_knee: 0.6779, l_ankle_pitch: 0.449, l_ankle_roll: 0.0529, r_hip_yaw: -0.0758, r_hip_roll: -0.0102, r_hip_pitch: 0.2905, r_knee: 0.7624, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0202}
- beat: 4.875
  pose: {head_pan: 0.0142, head_tilt: -0.1671, l_shoulder_pitch: -0.058, l_shoulder_roll: 0.1395, l_elbow: 0.3334, r_shoulder_pitch: -0.0556, r_shoulder_roll: -0.1664, r_elbow: 0.2897, l_hip_yaw: -0.0711,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1793, l_knee: 0.678, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0526, r_hip_yaw: -0.0748, r_hip_roll: -0.0096, r_hip_pitch: 0.2912, r_knee: 0.762, r_ankle_pitch: 0.4211,
    r_ankle_roll: -0.0204}
- beat: 5
  pose: {head_pan: 0.0144, head_tilt: -0.1661, l_shoulder_pitch: -0.0571, l_shoulder_roll: 0.1396, l_elbow: 0.3336, r_shoulder_pitch: -0.0546, r_shoulder_roll: -0.1663, r_elbow: 0.2947, l_hip_yaw: -0.07,
    l_hip_roll: -0.0817, l_hip_pitch: 0.1802, l_knee: 0.6782, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0523, r_hip_yaw: -0.0736, r_hip_roll: -0.0086, r_hip_pitch: 0.2921, r_knee: 0.7612, r_ankle_pitch: 0.4201,
    r_ankle_roll: -0.0208}
- beat: 5.125
  pose: {head_pan: 0.0143, head_tilt: -0.1653, l_shoulder_pitch: -0.0558, l_shoulder_roll: 0.1405, l_elbow: 0.3344, r_shoulder_pitch: -0.0547, r_shoulder_roll: -0.1669, r_elbow: 0.3015, l_hip_yaw: -0.0696,
    l_hip_roll: -0.0801, l_hip_pitch: 0.1815, l_knee: 0.679, l_ankle_pitch: 0.449, l_ankle_roll: 0.0518, r_hip_yaw: -0.0732, r_hip_roll: -0.007, r_hip_pitch: 0.2925, r_knee: 0.7598, r_ankle_pitch: 0.4189,
    r_ankle_roll: -0.0213}
- beat: 5.25
  pose: {head_pan: 0.0136, head_tilt: -0.1651, l_shoulder_pitch: -0.0539, l_shoulder_roll: 0.1421, l_elbow: 0.3356, r_shoulder_pitch: -0.0555, r_shoulder_roll: -0.1678, r_elbow: 0.3085, l_hip_yaw: -0.0697,
    l_hip_roll: -0.078, l_hip_pitch: 0.1826, l_knee: 0.6802, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0511, r_hip_yaw: -0.0733, r_hip_roll: -0.0049, r_hip_pitch: 0.2922, r_knee: 0.7581, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.022}
- beat: 5.375
  pose: {head_pan: 0.0125, head_tilt: -0.1652, l_shoulder_pitch: -0.052, l_shoulder_roll: 0.1439, l_elbow: 0.3373, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.1685, r_elbow: 0.3139, l_hip_yaw: -0.0694,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1836, l_knee: 0.6816, l_ankle_pitch: 0.4499, l_ankle_roll: 0.0504, r_hip_yaw: -0.0729, r_hip_roll: -0.0026, r_hip_pitch: 0.2919, r_knee: 0.7563, r_ankle_pitch: 0.4166,
    r_ankle_roll: -0.0228}
- beat: 5.5
  pose: {head_pan: 0.0115, head_tilt: -0.1652, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.1453, l_elbow: 0.3395, r_shoulder_pitch: -0.0532, r_shoulder_roll: -0.1683, r_elbow: 0.3166, l_hip_yaw: -0.0679,
    l_hip_roll: -0.0735, l_hip_pitch: 0.1844, l_knee: 0.6828, l_ankle_pitch: 0.4506, l_ankle_roll: 0.0496, r_hip_yaw: -0.0714, r_hip_roll: -0.0003, r_hip_pitch: 0.2918, r_knee: 0.7547, r_ankle_pitch: 0.4152,
    r_ankle_roll: -0.0236}
- beat: 5.625
  pose: {head_pan: 0.0104, head_tilt: -0.165, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.146, l_elbow: 0.3429, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.1669, r_elbow: 0.3163, l_hip_yaw: -0.0654,
    l_hip_roll: -0.0713, l_hip_pitch: 0.185, l_knee: 0.6838, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0489, r_hip_yaw: -0.0688, r_hip_roll: 0.002, r_hip_pitch: 0.2922, r_knee: 0.7533, r_ankle_pitch: 0.4137,
    r_ankle_roll: -0.0244}
- beat: 5.75
  pose: {head_pan: 0.0093, head_tilt: -0.1645, l_shoulder_pitch: -0.0497, l_shoulder_roll: 0.1466, l_elbow: 0.3474, r_shoulder_pitch: -0.0447, r_shoulder_roll: -0.165, r_elbow: 0.3148, l_hip_yaw: -0.0625,
    l_hip_roll: -0.0691, l_hip_pitch: 0.1857, l_knee: 0.6847, l_ankle_pitch: 0.452, l_ankle_roll: 0.0481, r_hip_yaw: -0.066, r_hip_roll: 0.0043, r_hip_pitch: 0.2928, r_knee: 0.7518, r_ankle_pitch: 0.4121,
    r_ankle_roll: -0.0253}
- beat: 5.875
  pose: {head_pan: 0.0079, head_tilt: -0.1639, l_shoulder_pitch: -0.049, l_shoulder_roll: 0.1477, l_elbow: 0.3515, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1632, r_elbow: 0.3138, l_hip_yaw: -0.0596,
    l_hip_roll: -0.0668, l_hip_pitch: 0.1866, l_knee: 0.6857, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0473, r_hip_yaw: -0.063, r_hip_roll: 0.0066, r_hip_pitch: 0.2935, r_knee: 0.7502, r_ankle_pitch: 0.4103,
    r_ankle_roll: -0.0262}
- beat: 6
  pose: {head_pan: 0.0063, head_tilt: -0.1631, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1491, l_elbow: 0.3528, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.1614, r_elbow: 0.3136, l_hip_yaw: -0.056,
    l_hip_roll: -0.0645, l_hip_pitch: 0.1875, l_knee: 0.6865, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0465, r_hip_yaw: -0.0593, r_hip_roll: 0.009, r_hip_pitch: 0.2946, r_knee: 0.7487, r_ankle_pitch: 0.4084,
    r_ankle_roll: -0.0271}
- beat: 6.125
  pose: {head_pan: 0.0049, head_tilt: -0.1627, l_shoulder_pitch: -0.049, l_shoulder_roll: 0.1503, l_elbow: 0.3506, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.1592, r_elbow: 0.3128, l_hip_yaw: -0.0506,
    l_hip_roll: -0.0623, l_hip_pitch: 0.1877, l_knee: 0.6871, l_ankle_pitch: 0.4542, l_ankle_roll: 0.0457, r_hip_yaw: -0.0539, r_hip_roll: 0.0113, r_hip_pitch: 0.296, r_knee: 0.7475, r_ankle_pitch: 0.4065,
    r_ankle_roll: -0.028}
- beat: 6.25
  pose: {head_pan: 0.0037, head_tilt: -0.1634, l_shoulder_pitch: -0.0526, l_shoulder_roll: 0.1509, l_elbow: 0.3469, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.1566, r_elbow: 0.3106, l_hip_yaw: -0.0436,
    l_hip_roll: -0.0604, l_hip_pitch: 0.1867, l_knee: 0.6876, l_ankle_pitch: 0.4558, l_ankle_roll: 0.045, r_hip_yaw: -0.0469, r_hip_roll: 0.0134, r_hip_pitch: 0.2969, r_knee: 0.7469, r_ankle_pitch: 0.405,
    r_ankle_roll: -0.0288}
- beat: 6.375
  pose: {head_pan: 0.0026, head_tilt: -0.165, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.1504, l_elbow: 0.3432, r_shoulder_pitch: -0.0291, r_shoulder_roll: -0.1539, r_elbow: 0.3082, l_hip_yaw: -0.0362,
    l_hip_roll: -0.0584, l_hip_pitch: 0.1846, l_knee: 0.6881, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0443, r_hip_yaw: -0.0396, r_hip_roll: 0.0155, r_hip_pitch: 0.2971, r_knee: 0.7467, r_ankle_pitch: 0.4039,
    r_ankle_roll: -0.0297}
- beat: 6.5
  pose: {head_pan: 0.0013, head_tilt: -0.1667, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1486, l_elbow: 0.3396, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.1509, r_elbow: 0.3064, l_hip_yaw: -0.0291,
    l_hip_roll: -0.0564, l_hip_pitch: 0.1822, l_knee: 0.6889, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0436, r_hip_yaw: -0.0326, r_hip_roll: 0.0177, r_hip_pitch: 0.2968, r_knee: 0.7463, r_ankle_pitch: 0.4031,
    r_ankle_roll: -0.0305}
- beat: 6.625
  pose: {head_pan: -0.0003, head_tilt: -0.1674, l_shoulder_pitch: -0.0693, l_shoulder_roll: 0.1452, l_elbow: 0.3354, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.1469, r_elbow: 0.3034, l_hip_yaw: -0.0221,
    l_hip_roll: -0.0539, l_hip_pitch: 0.1806, l_knee: 0.6897, l_ankle_pitch: 0.4623, l_ankle_roll: 0.0428, r_hip_yaw: -0.0256, r_hip_roll: 0.0202, r_hip_pitch: 0.2969, r_knee: 0.7456, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0314}
- beat: 6.75
  pose: {head_pan: -0.0021, head_tilt: -0.1673, l_shoulder_pitch: -0.0722, l_shoulder_roll: 0.1414, l_elbow: 0.33, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.1425, r_elbow: 0.2983, l_hip_yaw: -0.0147,
    l_hip_roll: -0.0513, l_hip_pitch: 0.1797, l_knee: 0.6906, l_ankle_pitch: 0.4641, l_ankle_roll: 0.0419, r_hip_yaw: -0.0182, r_hip_roll: 0.0229, r_hip_pitch: 0.2978, r_knee: 0.7445, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.0324}
- beat: 6.875
  pose: {head_pan: -0.0037, head_tilt: -0.1666, l_shoulder_pitch: -0.0726, l_shoulder_roll: 0.138, l_elbow: 0.3218, r_shoulder_pitch: -0.0207, r_shoulder_roll: -0.1395, r_elbow: 0.2943, l_hip_yaw: -0.0075,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1795, l_knee: 0.6911, l_ankle_pitch: 0.4655, l_ankle_roll: 0.0411, r_hip_yaw: -0.0109, r_hip_roll: 0.0253, r_hip_pitch: 0.2994, r_knee: 0.7433, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.0332}
- beat: 7
  pose: {head_pan: -0.0049, head_tilt: -0.1651, l_shoulder_pitch: -0.0686, l_shoulder_roll: 0.1352, l_elbow: 0.3083, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1392, r_elbow: 0.2951, l_hip_yaw: -0.0013,
    l_hip_roll: -0.0472, l_hip_pitch: 0.1798, l_knee: 0.6913, l_ankle_pitch: 0.4663, l_ankle_roll: 0.0405, r_hip_yaw: -0.0047, r_hip_roll: 0.027, r_hip_pitch: 0.3014, r_knee: 0.7423, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0338}
- beat: 7.125
  pose: {head_pan: -0.0055, head_tilt: -0.163, l_shoulder_pitch: -0.0581, l_shoulder_roll: 0.1327, l_elbow: 0.2889, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.1413, r_elbow: 0.3005, l_hip_yaw: 0.0032,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1809, l_knee: 0.6911, l_ankle_pitch: 0.4663, l_ankle_roll: 0.0403, r_hip_yaw: -0.0001, r_hip_roll: 0.0278, r_hip_pitch: 0.3038, r_knee: 0.7416, r_ankle_pitch: 0.3938,
    r_ankle_roll: -0.034}
- beat: 7.25
  pose: {head_pan: -0.0056, head_tilt: -0.1612, l_shoulder_pitch: -0.0453, l_shoulder_roll: 0.1305, l_elbow: 0.2704, r_shoulder_pitch: -0.0264, r_shoulder_roll: -0.144, r_elbow: 0.306, l_hip_yaw: 0.0066,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1821, l_knee: 0.6906, l_ankle_pitch: 0.4659, l_ankle_roll: 0.0404, r_hip_yaw: 0.0034, r_hip_roll: 0.028, r_hip_pitch: 0.3063, r_knee: 0.7412, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.034}
- beat: 7.375
  pose: {head_pan: -0.0055, head_tilt: -0.1599, l_shoulder_pitch: -0.0349, l_shoulder_roll: 0.1293, l_elbow: 0.2586, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.1463, r_elbow: 0.3093, l_hip_yaw: 0.0096,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1829, l_knee: 0.6901, l_ankle_pitch: 0.4655, l_ankle_roll: 0.0404, r_hip_yaw: 0.0065, r_hip_roll: 0.0279, r_hip_pitch: 0.3084, r_knee: 0.741, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0339}
- beat: 7.5
  pose: {head_pan: -0.0054, head_tilt: -0.1591, l_shoulder_pitch: -0.0278, l_shoulder_roll: 0.1293, l_elbow: 0.254, r_shoulder_pitch: -0.0305, r_shoulder_roll: -0.148, r_elbow: 0.3117, l_hip_yaw: 0.012,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1833, l_knee: 0.6897, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0405, r_hip_yaw: 0.009, r_hip_roll: 0.0278, r_hip_pitch: 0.3099, r_knee: 0.741, r_ankle_pitch: 0.3901,
    r_ankle_roll: -0.0338}
- beat: 7.625
  pose: {head_pan: -0.0053, head_tilt: -0.1585, l_shoulder_pitch: -0.0221, l_shoulder_roll: 0.1301, l_elbow: 0.253, r_shoulder_pitch: -0.0338, r_shoulder_roll: -0.1494, r_elbow: 0.3145, l_hip_yaw: 0.0135,
    l_hip_roll: -0.0465, l_hip_pitch: 0.1836, l_knee: 0.6895, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0405, r_hip_yaw: 0.0105, r_hip_roll: 0.0277, r_hip_pitch: 0.3109, r_knee: 0.741, r_ankle_pitch: 0.3895,
    r_ankle_roll: -0.0338}
- beat: 7.75
  pose: {head_pan: -0.005, head_tilt: -0.1578, l_shoulder_pitch: -0.0171, l_shoulder_roll: 0.1308, l_elbow: 0.2533, r_shoulder_pitch: -0.0373, r_shoulder_roll: -0.1502, r_elbow: 0.3166, l_hip_yaw: 0.0139,
    l_hip_roll: -0.0465, l_hip_pitch: 0.1839, l_knee: 0.6894, l_ankle_pitch: 0.4651, l_ankle_roll: 0.0405, r_hip_yaw: 0.0109, r_hip_roll: 0.0277, r_hip_pitch: 0.3113, r_knee: 0.7409, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0338}
- beat: 7.875
  pose: {head_pan: -0.0048, head_tilt: -0.1569, l_shoulder_pitch: -0.0136, l_shoulder_roll: 0.1312, l_elbow: 0.2549, r_shoulder_pitch: -0.0394, r_shoulder_roll: -0.1498, r_elbow: 0.3162, l_hip_yaw: 0.0135,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1841, l_knee: 0.6894, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0404, r_hip_yaw: 0.0105, r_hip_roll: 0.0278, r_hip_pitch: 0.3113, r_knee: 0.7408, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0338}
- beat: 8
  pose: {head_pan: -0.0044, head_tilt: -0.1559, l_shoulder_pitch: -0.0115, l_shoulder_roll: 0.1314, l_elbow: 0.2576, r_shoulder_pitch: -0.0394, r_shoulder_roll: -0.148, r_elbow: 0.3128, l_hip_yaw: 0.0128,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1844, l_knee: 0.6896, l_ankle_pitch: 0.4648, l_ankle_roll: 0.0404, r_hip_yaw: 0.0098, r_hip_roll: 0.0279, r_hip_pitch: 0.3112, r_knee: 0.7407, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0339}
- beat: 8.125
  pose: {head_pan: -0.0041, head_tilt: -0.1548, l_shoulder_pitch: -0.0101, l_shoulder_roll: 0.1315, l_elbow: 0.2599, r_shoulder_pitch: -0.0375, r_shoulder_roll: -0.145, r_elbow: 0.3072, l_hip_yaw: 0.0117,
    l_hip_roll: -0.0462, l_hip_pitch: 0.1848, l_knee: 0.6897, l_ankle_pitch: 0.4646, l_ankle_roll: 0.0403, r_hip_yaw: 0.0087, r_hip_roll: 0.028, r_hip_pitch: 0.311, r_knee: 0.7405, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.034}
- beat: 8.25
  pose: {head_pan: -0.0039, head_tilt: -0.1537, l_shoulder_pitch: -0.0087, l_shoulder_roll: 0.1319, l_elbow: 0.2608, r_shoulder_pitch: -0.0347, r_shoulder_roll: -0.1417, r_elbow: 0.302, l_hip_yaw: 0.0102,
    l_hip_roll: -0.0459, l_hip_pitch: 0.1855, l_knee: 0.69, l_ankle_pitch: 0.4643, l_ankle_roll: 0.0401, r_hip_yaw: 0.0072, r_hip_roll: 0.0283, r_hip_pitch: 0.3109, r_knee: 0.7401, r_ankle_pitch: 0.389,
    r_ankle_roll: -0.0342}
- beat: 8.375
  pose: {head_pan: -0.0038, head_tilt: -0.1525, l_shoulder_pitch: -0.0079, l_shoulder_roll: 0.1327, l_elbow: 0.2614, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.1386, r_elbow: 0.2987, l_hip_yaw: 0.0083,
    l_hip_roll: -0.0455, l_hip_pitch: 0.1865, l_knee: 0.6904, l_ankle_pitch: 0.464, l_ankle_roll: 0.0399, r_hip_yaw: 0.0054, r_hip_roll: 0.0287, r_hip_pitch: 0.3107, r_knee: 0.7395, r_ankle_pitch: 0.3889,
    r_ankle_roll: -0.0344}
- beat: 8.5
  pose: {head_pan: -0.0038, head_tilt: -0.1514, l_shoulder_pitch: -0.0091, l_shoulder_roll: 0.1341, l_elbow: 0.2648, r_shoulder_pitch: -0.0276, r_shoulder_roll: -0.136, r_elbow: 0.297, l_hip_yaw: 0.0063,
    l_hip_roll: -0.0451, l_hip_pitch: 0.1875, l_knee: 0.6908, l_ankle_pitch: 0.4636, l_ankle_roll: 0.0397, r_hip_yaw: 0.0033, r_hip_roll: 0.0291, r_hip_pitch: 0.3105, r_knee: 0.7389, r_ankle_pitch: 0.3887,
    r_ankle_roll: -0.0346}
- beat: 8.625
  pose: {head_pan: -0.0038, head_tilt: -0.1503, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.1361, l_elbow: 0.2726, r_shoulder_pitch: -0.0245, r_shoulder_roll: -0.1344, r_elbow: 0.2963, l_hip_yaw: 0.0043,
    l_hip_roll: -0.0449, l_hip_pitch: 0.1881, l_knee: 0.691, l_ankle_pitch: 0.4634, l_ankle_roll: 0.0396, r_hip_yaw: 0.0014, r_hip_roll: 0.0293, r_hip_pitch: 0.3101, r_knee: 0.7385, r_ankle_pitch: 0.3889,
    r_ankle_roll: -0.0347}
- beat: 8.75
  pose: {head_pan: -0.0037, head_tilt: -0.1496, l_shoulder_pitch: -0.0217, l_shoulder_roll: 0.1383, l_elbow: 0.2819, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1339, r_elbow: 0.2966, l_hip_yaw: 0.0025,
    l_hip_roll: -0.045, l_hip_pitch: 0.1882, l_knee: 0.6911, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0396, r_hip_yaw: -0.0004, r_hip_roll: 0.0292, r_hip_pitch: 0.3095, r_knee: 0.7385, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0347}
- beat: 8.875
  pose: {head_pan: -0.0036, head_tilt: -0.1494, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.1402, l_elbow: 0.289, r_shoulder_pitch: -0.023, r_shoulder_roll: -0.1343, r_elbow: 0.2981, l_hip_yaw: 0.0003,
    l_hip_roll: -0.0453, l_hip_pitch: 0.1878, l_knee: 0.6912, l_ankle_pitch: 0.4632, l_ankle_roll: 0.0397, r_hip_yaw: -0.0026, r_hip_roll: 0.0289, r_hip_pitch: 0.3084, r_knee: 0.7388, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0346}
- beat: 9
  pose: {head_pan: -0.0034, head_tilt: -0.1496, l_shoulder_pitch: -0.037, l_shoulder_roll: 0.1416, l_elbow: 0.2928, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.1351, r_elbow: 0.3004, l_hip_yaw: -0.0025,
    l_hip_roll: -0.0459, l_hip_pitch: 0.1872, l_knee: 0.6912, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0399, r_hip_yaw: -0.0056, r_hip_roll: 0.0283, r_hip_pitch: 0.3069, r_knee: 0.7392, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.0344}
- beat: 9.125
  pose: {head_pan: -0.0031, head_tilt: -0.1502, l_shoulder_pitch: -0.042, l_shoulder_roll: 0.1425, l_elbow: 0.2942, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.1363, r_elbow: 0.303, l_hip_yaw: -0.0059,
    l_hip_roll: -0.0465, l_hip_pitch: 0.1864, l_knee: 0.6913, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0401, r_hip_yaw: -0.009, r_hip_roll: 0.0277, r_hip_pitch: 0.3051, r_knee: 0.7397, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0342}
- beat: 9.25
  pose: {head_pan: -0.0029, head_tilt: -0.1505, l_shoulder_pitch: -0.0455, l_shoulder_roll: 0.1431, l_elbow: 0.2952, r_shoulder_pitch: -0.0289, r_shoulder_roll: -0.1376, r_elbow: 0.3052, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0471, l_hip_pitch: 0.1858, l_knee: 0.6915, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0403, r_hip_yaw: -0.0124, r_hip_roll: 0.0271, r_hip_pitch: 0.3034, r_knee: 0.7402, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0339}
- beat: 9.375
  pose: {head_pan: -0.0026, head_tilt: -0.1505, l_shoulder_pitch: -0.0481, l_shoulder_roll: 0.1437, l_elbow: 0.2963, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1392, r_elbow: 0.307, l_hip_yaw: -0.0123,
    l_hip_roll: -0.0475, l_hip_pitch: 0.1854, l_knee: 0.6917, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0405, r_hip_yaw: -0.0155, r_hip_roll: 0.0267, r_hip_pitch: 0.3019, r_knee: 0.7404, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0337}
- beat: 9.5
  pose: {head_pan: -0.0023, head_tilt: -0.1505, l_shoulder_pitch: -0.0502, l_shoulder_roll: 0.1441, l_elbow: 0.2975, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.1409, r_elbow: 0.3084, l_hip_yaw: -0.015,
    l_hip_roll: -0.0478, l_hip_pitch: 0.185, l_knee: 0.692, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0407, r_hip_yaw: -0.0182, r_hip_roll: 0.0264, r_hip_pitch: 0.3005, r_knee: 0.7406, r_ankle_pitch: 0.3964,
    r_ankle_roll: -0.0336}
- beat: 9.625
  pose: {head_pan: -0.002, head_tilt: -0.1505, l_shoulder_pitch: -0.0518, l_shoulder_roll: 0.1442, l_elbow: 0.2985, r_shoulder_pitch: -0.0297, r_shoulder_roll: -0.1429, r_elbow: 0.3092, l_hip_yaw: -0.0173,
    l_hip_roll: -0.048, l_hip_pitch: 0.1847, l_knee: 0.6923, l_ankle_pitch: 0.4633, l_ankle_roll: 0.0408, r_hip_yaw: -0.0206, r_hip_roll: 0.0262, r_hip_pitch: 0.2992, r_knee: 0.7407, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.0334}
- beat: 9.75
  pose: {head_pan: -0.0016, head_tilt: -0.1502, l_shoulder_pitch: -0.0524, l_shoulder_roll: 0.1438, l_elbow: 0.2995, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.1446, r_elbow: 0.3099, l_hip_yaw: -0.0196,
    l_hip_roll: -0.0482, l_hip_pitch: 0.1846, l_knee: 0.6926, l_ankle_pitch: 0.4632, l_ankle_roll: 0.0409, r_hip_yaw: -0.0229, r_hip_roll: 0.0259, r_hip_pitch: 0.2981, r_knee: 0.7407, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.0333}
- beat: 9.875
  pose: {head_pan: -0.0013, head_tilt: -0.1498, l_shoulder_pitch: -0.0514, l_shoulder_roll: 0.1431, l_elbow: 0.2998, r_shoulder_pitch: -0.0278, r_shoulder_roll: -0.1457, r_elbow: 0.3106, l_hip_yaw: -0.022,
    l_hip_roll: -0.0485, l_hip_pitch: 0.1848, l_knee: 0.6928, l_ankle_pitch: 0.463, l_ankle_roll: 0.0411, r_hip_yaw: -0.0254, r_hip_roll: 0.0256, r_hip_pitch: 0.2973, r_knee: 0.7407, r_ankle_pitch: 0.3983,
    r_ankle_roll: -0.0331}
- beat: 10
  pose: {head_pan: -0.0009, head_tilt: -0.1494, l_shoulder_pitch: -0.0486, l_shoulder_roll: 0.142, l_elbow: 0.2984, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.1462, r_elbow: 0.3108, l_hip_yaw: -0.0246,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1851, l_knee: 0.6929, l_ankle_pitch: 0.4625, l_ankle_roll: 0.0412, r_hip_yaw: -0.0279, r_hip_roll: 0.0252, r_hip_pitch: 0.2967, r_knee: 0.7407, r_ankle_pitch: 0.3987,
    r_ankle_roll: -0.0329}
- beat: 10.125
  pose: {head_pan: -0.0006, head_tilt: -0.1492, l_shoulder_pitch: -0.0444, l_shoulder_roll: 0.1408, l_elbow: 0.2948, r_shoulder_pitch: -0.0268, r_shoulder_roll: -0.1463, r_elbow: 0.3101, l_hip_yaw: -0.0272,
    l_hip_roll: -0.0493, l_hip_pitch: 0.1857, l_knee: 0.693, l_ankle_pitch: 0.462, l_ankle_roll: 0.0414, r_hip_yaw: -0.0305, r_hip_roll: 0.0247, r_hip_pitch: 0.2963, r_knee: 0.7407, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0327}
- beat: 10.25
  pose: {head_pan: -0.0002, head_tilt: -0.1487, l_shoulder_pitch: -0.0399, l_shoulder_roll: 0.1396, l_elbow: 0.2905, r_shoulder_pitch: -0.0262, r_shoulder_roll: -0.1465, r_elbow: 0.3089, l_hip_yaw: -0.0297,
    l_hip_roll: -0.0498, l_hip_pitch: 0.1863, l_knee: 0.693, l_ankle_pitch: 0.4614, l_ankle_roll: 0.0416, r_hip_yaw: -0.033, r_hip_roll: 0.0243, r_hip_pitch: 0.296, r_knee: 0.7407, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.0325}
- beat: 10.375
  pose: {head_pan: 0.0002, head_tilt: -0.1481, l_shoulder_pitch: -0.0359, l_shoulder_roll: 0.1387, l_elbow: 0.2869, r_shoulder_pitch: -0.0259, r_shoulder_roll: -0.1468, r_elbow: 0.3078, l_hip_yaw: -0.0321,
    l_hip_roll: -0.0502, l_hip_pitch: 0.187, l_knee: 0.693, l_ankle_pitch: 0.4609, l_ankle_roll: 0.0418, r_hip_yaw: -0.0354, r_hip_roll: 0.0238, r_hip_pitch: 0.2958, r_knee: 0.7406, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0323}
- beat: 10.5
  pose: {head_pan: 0.0005, head_tilt: -0.1477, l_shoulder_pitch: -0.0327, l_shoulder_roll: 0.1381, l_elbow: 0.2847, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.1474, r_elbow: 0.3075, l_hip_yaw: -0.0342,
    l_hip_roll: -0.0505, l_hip_pitch: 0.1877, l_knee: 0.693, l_ankle_pitch: 0.4603, l_ankle_roll: 0.0419, r_hip_yaw: -0.0375, r_hip_roll: 0.0235, r_hip_pitch: 0.2957, r_knee: 0.7405, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.0321}
- beat: 10.625
  pose: {head_pan: 0.0005, head_tilt: -0.1476, l_shoulder_pitch: -0.0305, l_shoulder_roll: 0.1381, l_elbow: 0.2842, r_shoulder_pitch: -0.0262, r_shoulder_roll: -0.1481, r_elbow: 0.308, l_hip_yaw: -0.0359,
    l_hip_roll: -0.0507, l_hip_pitch: 0.1884, l_knee: 0.693, l_ankle_pitch: 0.4599, l_ankle_roll: 0.042, r_hip_yaw: -0.0392, r_hip_roll: 0.0232, r_hip_pitch: 0.2957, r_knee: 0.7403, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.032}
- beat: 10.75
  pose: {head_pan: 0.0003, head_tilt: -0.1479, l_shoulder_pitch: -0.029, l_shoulder_roll: 0.1387, l_elbow: 0.2858, r_shoulder_pitch: -0.0267, r_shoulder_roll: -0.149, r_elbow: 0.3087, l_hip_yaw: -0.0376,
    l_hip_roll: -0.0508, l_hip_pitch: 0.1891, l_knee: 0.6931, l_ankle_pitch: 0.4595, l_ankle_roll: 0.042, r_hip_yaw: -0.0409, r_hip_roll: 0.0231, r_hip_pitch: 0.2956, r_knee: 0.7401, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.032}
- beat: 10.875
  pose: {head_pan: -0.0004, head_tilt: -0.1483, l_shoulder_pitch: -0.0277, l_shoulder_roll: 0.1397, l_elbow: 0.2875, r_shoulder_pitch: -0.0268, r_shoulder_roll: -0.1498, r_elbow: 0.3084, l_hip_yaw: -0.0391,
    l_hip_roll: -0.0506, l_hip_pitch: 0.1898, l_knee: 0.6933, l_ankle_pitch: 0.4591, l_ankle_roll: 0.042, r_hip_yaw: -0.0424, r_hip_roll: 0.0233, r_hip_pitch: 0.2955, r_knee: 0.7397, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.032}
- beat: 11
  pose: {head_pan: -0.0014, head_tilt: -0.1484, l_shoulder_pitch: -0.0248, l_shoulder_roll: 0.1402, l_elbow: 0.2845, r_shoulder_pitch: -0.0263, r_shoulder_roll: -0.1504, r_elbow: 0.3073, l_hip_yaw: -0.0399,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1907, l_knee: 0.6935, l_ankle_pitch: 0.4589, l_ankle_roll: 0.0419, r_hip_yaw: -0.0432, r_hip_roll: 0.0236, r_hip_pitch: 0.2957, r_knee: 0.7392, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0321}
- beat: 11.125
  pose: {head_pan: -0.0027, head_tilt: -0.1477, l_shoulder_pitch: -0.0184, l_shoulder_roll: 0.1395, l_elbow: 0.2717, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.1511, r_elbow: 0.3069, l_hip_yaw: -0.0393,
    l_hip_roll: -0.0499, l_hip_pitch: 0.1917, l_knee: 0.6935, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0418, r_hip_yaw: -0.0425, r_hip_roll: 0.024, r_hip_pitch: 0.2968, r_knee: 0.7387, r_ankle_pitch: 0.3986,
    r_ankle_roll: -0.0322}
- beat: 11.25
  pose: {head_pan: -0.0039, head_tilt: -0.1463, l_shoulder_pitch: -0.0101, l_shoulder_roll: 0.1382, l_elbow: 0.2545, r_shoulder_pitch: -0.0244, r_shoulder_roll: -0.1526, r_elbow: 0.3082, l_hip_yaw: -0.037,
    l_hip_roll: -0.0496, l_hip_pitch: 0.1929, l_knee: 0.6933, l_ankle_pitch: 0.4582, l_ankle_roll: 0.0417, r_hip_yaw: -0.0401, r_hip_roll: 0.0243, r_hip_pitch: 0.2987, r_knee: 0.7382, r_ankle_pitch: 0.3974,
    r_ankle_roll: -0.0323}
- beat: 11.375
  pose: {head_pan: -0.0049, head_tilt: -0.1445, l_shoulder_pitch: -0.0037, l_shoulder_roll: 0.137, l_elbow: 0.2417, r_shoulder_pitch: -0.0226, r_shoulder_roll: -0.1549, r_elbow: 0.3107, l_hip_yaw: -0.0333,
    l_hip_roll: -0.0493, l_hip_pitch: 0.1939, l_knee: 0.6928, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0417, r_hip_yaw: -0.0364, r_hip_roll: 0.0246, r_hip_pitch: 0.3011, r_knee: 0.7378, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0323}
- beat: 11.5
  pose: {head_pan: -0.0056, head_tilt: -0.143, l_shoulder_pitch: -0.0008, l_shoulder_roll: 0.136, l_elbow: 0.2366, r_shoulder_pitch: -0.0201, r_shoulder_roll: -0.1577, r_elbow: 0.3141, l_hip_yaw: -0.0284,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1947, l_knee: 0.6923, l_ankle_pitch: 0.4578, l_ankle_roll: 0.0416, r_hip_yaw: -0.0313, r_hip_roll: 0.0251, r_hip_pitch: 0.3037, r_knee: 0.7375, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0325}
- beat: 11.625
  pose: {head_pan: -0.0059, head_tilt: -0.1421, l_shoulder_pitch: 0.0004, l_shoulder_roll: 0.1354, l_elbow: 0.2389, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1603, r_elbow: 0.3185, l_hip_yaw: -0.0223,
    l_hip_roll: -0.0485, l_hip_pitch: 0.195, l_knee: 0.6918, l_ankle_pitch: 0.458, l_ankle_roll: 0.0415, r_hip_yaw: -0.0252, r_hip_roll: 0.0256, r_hip_pitch: 0.3064, r_knee: 0.7373, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0326}
- beat: 11.75
  pose: {head_pan: -0.006, head_tilt: -0.1423, l_shoulder_pitch: 0.0017, l_shoulder_roll: 0.1358, l_elbow: 0.2459, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1624, r_elbow: 0.3241, l_hip_yaw: -0.0154,
    l_hip_roll: -0.048, l_hip_pitch: 0.1948, l_knee: 0.6913, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0413, r_hip_yaw: -0.0182, r_hip_roll: 0.0262, r_hip_pitch: 0.309, r_knee: 0.7372, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0329}
- beat: 11.875
  pose: {head_pan: -0.0062, head_tilt: -0.1432, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.1373, l_elbow: 0.2545, r_shoulder_pitch: -0.0194, r_shoulder_roll: -0.1646, r_elbow: 0.3321, l_hip_yaw: -0.0075,
    l_hip_roll: -0.047, l_hip_pitch: 0.1942, l_knee: 0.691, l_ankle_pitch: 0.4594, l_ankle_roll: 0.041, r_hip_yaw: -0.0102, r_hip_roll: 0.0272, r_hip_pitch: 0.3113, r_knee: 0.7371, r_ankle_pitch: 0.3884,
    r_ankle_roll: -0.0332}
- beat: 12
  pose: {head_pan: -0.0066, head_tilt: -0.1444, l_shoulder_pitch: 0.0002, l_shoulder_roll: 0.1394, l_elbow: 0.2618, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1681, r_elbow: 0.3442, l_hip_yaw: 0.0013,
    l_hip_roll: -0.0456, l_hip_pitch: 0.1933, l_knee: 0.6909, l_ankle_pitch: 0.4607, l_ankle_roll: 0.0405, r_hip_yaw: -0.0015, r_hip_roll: 0.0286, r_hip_pitch: 0.3134, r_knee: 0.7368, r_ankle_pitch: 0.3865,
    r_ankle_roll: -0.0337}
- beat: 12.125
  pose: {head_pan: -0.0069, head_tilt: -0.1455, l_shoulder_pitch: -0.0038, l_shoulder_roll: 0.1409, l_elbow: 0.2672, r_shoulder_pitch: -0.0271, r_shoulder_roll: -0.1728, r_elbow: 0.3584, l_hip_yaw: 0.0097,
    l_hip_roll: -0.0443, l_hip_pitch: 0.1921, l_knee: 0.691, l_ankle_pitch: 0.4622, l_ankle_roll: 0.0401, r_hip_yaw: 0.0069, r_hip_roll: 0.0299, r_hip_pitch: 0.3151, r_knee: 0.7365, r_ankle_pitch: 0.3847,
    r_ankle_roll: -0.0342}
- beat: 12.25
  pose: {head_pan: -0.0072, head_tilt: -0.1465, l_shoulder_pitch: -0.0082, l_shoulder_roll: 0.1411, l_elbow: 0.2726, r_shoulder_pitch: -0.0292, r_shoulder_roll: -0.1766, r_elbow: 0.3674, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0432, l_hip_pitch: 0.191, l_knee: 0.6909, l_ankle_pitch: 0.4635, l_ankle_roll: 0.0397, r_hip_yaw: 0.014, r_hip_roll: 0.031, r_hip_pitch: 0.3164, r_knee: 0.7363, r_ankle_pitch: 0.3834,
    r_ankle_roll: -0.0345}
- beat: 12.375
  pose: {head_pan: -0.0077, head_tilt: -0.1475, l_shoulder_pitch: -0.0121, l_shoulder_roll: 0.1401, l_elbow: 0.2789, r_shoulder_pitch: -0.0277, r_shoulder_roll: -0.1782, r_elbow: 0.368, l_hip_yaw: 0.0226,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1903, l_knee: 0.6908, l_ankle_pitch: 0.4643, l_ankle_roll: 0.0395, r_hip_yaw: 0.0199, r_hip_roll: 0.0318, r_hip_pitch: 0.3179, r_knee: 0.7362, r_ankle_pitch: 0.3821,
    r_ankle_roll: -0.0347}
- beat: 12.5
  pose: {head_pan: -0.0081, head_tilt: -0.1485, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.1387, l_elbow: 0.2858, r_shoulder_pitch: -0.024, r_shoulder_roll: -0.1784, r_elbow: 0.3631, l_hip_yaw: 0.0282,
    l_hip_roll: -0.0418, l_hip_pitch: 0.1901, l_knee: 0.6905, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0393, r_hip_yaw: 0.0255, r_hip_roll: 0.0323, r_hip_pitch: 0.3197, r_knee: 0.736, r_ankle_pitch: 0.3807,
    r_ankle_roll: -0.0349}
- beat: 12.625
  pose: {head_pan: -0.0083, head_tilt: -0.1491, l_shoulder_pitch: -0.017, l_shoulder_roll: 0.1385, l_elbow: 0.2926, r_shoulder_pitch: -0.0207, r_shoulder_roll: -0.1786, r_elbow: 0.3581, l_hip_yaw: 0.0337,
    l_hip_roll: -0.0415, l_hip_pitch: 0.1901, l_knee: 0.69, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0391, r_hip_yaw: 0.0312, r_hip_roll: 0.0326, r_hip_pitch: 0.322, r_knee: 0.7359, r_ankle_pitch: 0.3792,
    r_ankle_roll: -0.035}
- beat: 12.75
  pose: {head_pan: -0.0083, head_tilt: -0.1496, l_shoulder_pitch: -0.017, l_shoulder_roll: 0.1401, l_elbow: 0.2993, r_shoulder_pitch: -0.0189, r_shoulder_roll: -0.179, r_elbow: 0.3554, l_hip_yaw: 0.0387,
    l_hip_roll: -0.0413, l_hip_pitch: 0.1902, l_knee: 0.6895, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0389, r_hip_yaw: 0.0362, r_hip_roll: 0.0327, r_hip_pitch: 0.3241, r_knee: 0.7359, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.0351}
- beat: 12.875
  pose: {head_pan: -0.0083, head_tilt: -0.15, l_shoulder_pitch: -0.0155, l_shoulder_roll: 0.1428, l_elbow: 0.3061, r_shoulder_pitch: -0.0185, r_shoulder_roll: -0.1795, r_elbow: 0.3553, l_hip_yaw: 0.0426,
    l_hip_roll: -0.0411, l_hip_pitch: 0.1903, l_knee: 0.6891, l_ankle_pitch: 0.4654, l_ankle_roll: 0.0388, r_hip_yaw: 0.0401, r_hip_roll: 0.0328, r_hip_pitch: 0.3258, r_knee: 0.7359, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0352}
- beat: 13
  pose: {head_pan: -0.0083, head_tilt: -0.1503, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.1459, l_elbow: 0.3135, r_shoulder_pitch: -0.0194, r_shoulder_roll: -0.1802, r_elbow: 0.3587, l_hip_yaw: 0.0454,
    l_hip_roll: -0.0412, l_hip_pitch: 0.1905, l_knee: 0.6887, l_ankle_pitch: 0.4653, l_ankle_roll: 0.0387, r_hip_yaw: 0.0429, r_hip_roll: 0.0327, r_hip_pitch: 0.3273, r_knee: 0.7359, r_ankle_pitch: 0.3758,
    r_ankle_roll: -0.0352}
- beat: 13.125
  pose: {head_pan: -0.008, head_tilt: -0.1508, l_shoulder_pitch: -0.0139, l_shoulder_roll: 0.1488, l_elbow: 0.3204, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.1814, r_elbow: 0.365, l_hip_yaw: 0.0475,
    l_hip_roll: -0.0416, l_hip_pitch: 0.1904, l_knee: 0.6881, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0388, r_hip_yaw: 0.0451, r_hip_roll: 0.0323, r_hip_pitch: 0.3283, r_knee: 0.7363, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0351}
- beat: 13.25
  pose: {head_pan: -0.0073, head_tilt: -0.1517, l_shoulder_pitch: -0.0155, l_shoulder_roll: 0.1513, l_elbow: 0.3257, r_shoulder_pitch: -0.0248, r_shoulder_roll: -0.1821, r_elbow: 0.3708, l_hip_yaw: 0.0491,
    l_hip_roll: -0.0423, l_hip_pitch: 0.1897, l_knee: 0.6875, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0389, r_hip_yaw: 0.0467, r_hip_roll: 0.0315, r_hip_pitch: 0.3289, r_knee: 0.7371, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0349}
- beat: 13.375
  pose: {head_pan: -0.0063, head_tilt: -0.1528, l_shoulder_pitch: -0.0176, l_shoulder_roll: 0.1532, l_elbow: 0.3285, r_shoulder_pitch: -0.0267, r_shoulder_roll: -0.1821, r_elbow: 0.3736, l_hip_yaw: 0.05,
    l_hip_roll: -0.0432, l_hip_pitch: 0.1887, l_knee: 0.6868, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0392, r_hip_yaw: 0.0476, r_hip_roll: 0.0306, r_hip_pitch: 0.3291, r_knee: 0.7381, r_ankle_pitch: 0.3761,
    r_ankle_roll: -0.0347}
- beat: 13.5
  pose: {head_pan: -0.0054, head_tilt: -0.1536, l_shoulder_pitch: -0.019, l_shoulder_roll: 0.1541, l_elbow: 0.3292, r_shoulder_pitch: -0.0281, r_shoulder_roll: -0.1818, r_elbow: 0.3746, l_hip_yaw: 0.0499,
    l_hip_roll: -0.0443, l_hip_pitch: 0.1879, l_knee: 0.6861, l_ankle_pitch: 0.465, l_ankle_roll: 0.0395, r_hip_yaw: 0.0475, r_hip_roll: 0.0295, r_hip_pitch: 0.3291, r_knee: 0.7391, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0343}
- beat: 13.625
  pose: {head_pan: -0.0046, head_tilt: -0.1536, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.1538, l_elbow: 0.3281, r_shoulder_pitch: -0.03, r_shoulder_roll: -0.1824, r_elbow: 0.3772, l_hip_yaw: 0.0489,
    l_hip_roll: -0.0456, l_hip_pitch: 0.1877, l_knee: 0.6853, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0399, r_hip_yaw: 0.0464, r_hip_roll: 0.0283, r_hip_pitch: 0.3293, r_knee: 0.74, r_ankle_pitch: 0.3775,
    r_ankle_roll: -0.0339}
- beat: 13.75
  pose: {head_pan: -0.004, head_tilt: -0.153, l_shoulder_pitch: -0.0209, l_shoulder_roll: 0.1528, l_elbow: 0.3261, r_shoulder_pitch: -0.032, r_shoulder_roll: -0.1843, r_elbow: 0.3818, l_hip_yaw: 0.0476,
    l_hip_roll: -0.0468, l_hip_pitch: 0.1879, l_knee: 0.6846, l_ankle_pitch: 0.4638, l_ankle_roll: 0.0404, r_hip_yaw: 0.0452, r_hip_roll: 0.027, r_hip_pitch: 0.3298, r_knee: 0.7406, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.0335}
- beat: 13.875
  pose: {head_pan: -0.0033, head_tilt: -0.1522, l_shoulder_pitch: -0.0232, l_shoulder_roll: 0.1516, l_elbow: 0.3237, r_shoulder_pitch: -0.0328, r_shoulder_roll: -0.187, r_elbow: 0.3857, l_hip_yaw: 0.0467,
    l_hip_roll: -0.0481, l_hip_pitch: 0.1882, l_knee: 0.6838, l_ankle_pitch: 0.4631, l_ankle_roll: 0.0409, r_hip_yaw: 0.0443, r_hip_roll: 0.0257, r_hip_pitch: 0.3304, r_knee: 0.7413, r_ankle_pitch: 0.3785,
    r_ankle_roll: -0.033}
- beat: 14
  pose: {head_pan: -0.0024, head_tilt: -0.1516, l_shoulder_pitch: -0.0257, l_shoulder_roll: 0.1505, l_elbow: 0.3211, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1897, r_elbow: 0.3868, l_hip_yaw: 0.0457,
    l_hip_roll: -0.0497, l_hip_pitch: 0.1883, l_knee: 0.6829, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0415, r_hip_yaw: 0.0434, r_hip_roll: 0.0242, r_hip_pitch: 0.331, r_knee: 0.7422, r_ankle_pitch: 0.379,
    r_ankle_roll: -0.0324}
- beat: 14.125
  pose: {head_pan: -0.0013, head_tilt: -0.1512, l_shoulder_pitch: -0.0268, l_shoulder_roll: 0.1496, l_elbow: 0.3183, r_shoulder_pitch: -0.0292, r_shoulder_roll: -0.1919, r_elbow: 0.3859, l_hip_yaw: 0.0442,
    l_hip_roll: -0.0516, l_hip_pitch: 0.1886, l_knee: 0.6817, l_ankle_pitch: 0.4613, l_ankle_roll: 0.0422, r_hip_yaw: 0.0418, r_hip_roll: 0.0223, r_hip_pitch: 0.3318, r_knee: 0.7432, r_ankle_pitch: 0.3797,
    r_ankle_roll: -0.0317}
- beat: 14.25
  pose: {head_pan: -0.0, head_tilt: -0.1508, l_shoulder_pitch: -0.0259, l_shoulder_roll: 0.1488, l_elbow: 0.3159, r_shoulder_pitch: -0.0271, r_shoulder_roll: -0.1942, r_elbow: 0.3851, l_hip_yaw: 0.0415,
    l_hip_roll: -0.0538, l_hip_pitch: 0.1893, l_knee: 0.6805, l_ankle_pitch: 0.4599, l_ankle_roll: 0.043, r_hip_yaw: 0.0392, r_hip_roll: 0.0201, r_hip_pitch: 0.3326, r_knee: 0.7443, r_ankle_pitch: 0.3804,
    r_ankle_roll: -0.0309}
- beat: 14.375
  pose: {head_pan: 0.0011, head_tilt: -0.1501, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.1478, l_elbow: 0.314, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.1965, r_elbow: 0.3838, l_hip_yaw: 0.0374,
    l_hip_roll: -0.056, l_hip_pitch: 0.1905, l_knee: 0.6795, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0438, r_hip_yaw: 0.0351, r_hip_roll: 0.018, r_hip_pitch: 0.3333, r_knee: 0.7451, r_ankle_pitch: 0.3812,
    r_ankle_roll: -0.0301}
- beat: 14.5
  pose: {head_pan: 0.0018, head_tilt: -0.1489, l_shoulder_pitch: -0.0209, l_shoulder_roll: 0.1459, l_elbow: 0.3124, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.1979, r_elbow: 0.3799, l_hip_yaw: 0.0318,
    l_hip_roll: -0.058, l_hip_pitch: 0.192, l_knee: 0.6786, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0446, r_hip_yaw: 0.0296, r_hip_roll: 0.016, r_hip_pitch: 0.3335, r_knee: 0.7458, r_ankle_pitch: 0.3822,
    r_ankle_roll: -0.0294}
- beat: 14.625
  pose: {head_pan: 0.0025, head_tilt: -0.1474, l_shoulder_pitch: -0.0183, l_shoulder_roll: 0.1428, l_elbow: 0.3107, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1974, r_elbow: 0.3724, l_hip_yaw: 0.0255,
    l_hip_roll: -0.0599, l_hip_pitch: 0.1935, l_knee: 0.6779, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0453, r_hip_yaw: 0.0233, r_hip_roll: 0.0141, r_hip_pitch: 0.3333, r_knee: 0.7463, r_ankle_pitch: 0.3834,
    r_ankle_roll: -0.0287}
- beat: 14.75
  pose: {head_pan: 0.0035, head_tilt: -0.1464, l_shoulder_pitch: -0.0159, l_shoulder_roll: 0.1392, l_elbow: 0.3082, r_shoulder_pitch: -0.0249, r_shoulder_roll: -0.1952, r_elbow: 0.3637, l_hip_yaw: 0.0195,
    l_hip_roll: -0.0618, l_hip_pitch: 0.1945, l_knee: 0.6772, l_ankle_pitch: 0.4533, l_ankle_roll: 0.046, r_hip_yaw: 0.0173, r_hip_roll: 0.0123, r_hip_pitch: 0.3329, r_knee: 0.7471, r_ankle_pitch: 0.3848,
    r_ankle_roll: -0.028}
- beat: 14.875
  pose: {head_pan: 0.0048, head_tilt: -0.1463, l_shoulder_pitch: -0.0135, l_shoulder_roll: 0.1359, l_elbow: 0.3044, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1921, r_elbow: 0.3556, l_hip_yaw: 0.0143,
    l_hip_roll: -0.0637, l_hip_pitch: 0.1949, l_knee: 0.6765, l_ankle_pitch: 0.452, l_ankle_roll: 0.0467, r_hip_yaw: 0.0121, r_hip_roll: 0.0103, r_hip_pitch: 0.3322, r_knee: 0.7481, r_ankle_pitch: 0.3863,
    r_ankle_roll: -0.0274}
- beat: 15
  pose: {head_pan: 0.0063, head_tilt: -0.1469, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1334, l_elbow: 0.2992, r_shoulder_pitch: -0.0252, r_shoulder_roll: -0.1888, r_elbow: 0.3488, l_hip_yaw: 0.0096,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1949, l_knee: 0.6758, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0473, r_hip_yaw: 0.0074, r_hip_roll: 0.0085, r_hip_pitch: 0.3315, r_knee: 0.7492, r_ankle_pitch: 0.3879,
    r_ankle_roll: -0.0268}
- beat: 15.125
  pose: {head_pan: 0.0077, head_tilt: -0.1477, l_shoulder_pitch: -0.0096, l_shoulder_roll: 0.1318, l_elbow: 0.2932, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.1855, r_elbow: 0.3428, l_hip_yaw: 0.0057,
    l_hip_roll: -0.0672, l_hip_pitch: 0.1948, l_knee: 0.6751, l_ankle_pitch: 0.4501, l_ankle_roll: 0.0478, r_hip_yaw: 0.0035, r_hip_roll: 0.0069, r_hip_pitch: 0.3307, r_knee: 0.7503, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0263}
- beat: 15.25
  pose: {head_pan: 0.009, head_tilt: -0.1484, l_shoulder_pitch: -0.0083, l_shoulder_roll: 0.1308, l_elbow: 0.2873, r_shoulder_pitch: -0.0233, r_shoulder_roll: -0.1824, r_elbow: 0.3371, l_hip_yaw: 0.0027,
    l_hip_roll: -0.0685, l_hip_pitch: 0.1945, l_knee: 0.6746, l_ankle_pitch: 0.4495, l_ankle_roll: 0.0482, r_hip_yaw: 0.0004, r_hip_roll: 0.0055, r_hip_pitch: 0.3301, r_knee: 0.7512, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0259}
- beat: 15.375
  pose: {head_pan: 0.0103, head_tilt: -0.1489, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1304, l_elbow: 0.2811, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.1795, r_elbow: 0.3326, l_hip_yaw: 0.0004,
    l_hip_roll: -0.0696, l_hip_pitch: 0.1942, l_knee: 0.6742, l_ankle_pitch: 0.449, l_ankle_roll: 0.0485, r_hip_yaw: -0.0019, r_hip_roll: 0.0044, r_hip_pitch: 0.3295, r_knee: 0.7521, r_ankle_pitch: 0.3917,
    r_ankle_roll: -0.0255}
- beat: 15.5
  pose: {head_pan: 0.0115, head_tilt: -0.1492, l_shoulder_pitch: -0.0051, l_shoulder_roll: 0.1301, l_elbow: 0.2743, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1769, r_elbow: 0.3302, l_hip_yaw: -0.0017,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1936, l_knee: 0.6739, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0488, r_hip_yaw: -0.004, r_hip_roll: 0.0035, r_hip_pitch: 0.3288, r_knee: 0.7529, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0253}
- beat: 15.625
  pose: {head_pan: 0.0126, head_tilt: -0.1501, l_shoulder_pitch: -0.0021, l_shoulder_roll: 0.1295, l_elbow: 0.2677, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1748, r_elbow: 0.3294, l_hip_yaw: -0.004,
    l_hip_roll: -0.0715, l_hip_pitch: 0.1928, l_knee: 0.6737, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0491, r_hip_yaw: -0.0064, r_hip_roll: 0.0025, r_hip_pitch: 0.3276, r_knee: 0.7538, r_ankle_pitch: 0.3939,
    r_ankle_roll: -0.025}
- beat: 15.75
  pose: {head_pan: 0.0136, head_tilt: -0.1519, l_shoulder_pitch: 0.0009, l_shoulder_roll: 0.1286, l_elbow: 0.2627, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1729, r_elbow: 0.3257, l_hip_yaw: -0.0065,
    l_hip_roll: -0.0727, l_hip_pitch: 0.1915, l_knee: 0.6735, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0495, r_hip_yaw: -0.009, r_hip_roll: 0.0013, r_hip_pitch: 0.326, r_knee: 0.7549, r_ankle_pitch: 0.3955,
    r_ankle_roll: -0.0246}
- beat: 15.875
  pose: {head_pan: 0.0146, head_tilt: -0.154, l_shoulder_pitch: 0.0024, l_shoulder_roll: 0.1275, l_elbow: 0.2604, r_shoulder_pitch: -0.0194, r_shoulder_roll: -0.1709, r_elbow: 0.3174, l_hip_yaw: -0.0089,
    l_hip_roll: -0.0741, l_hip_pitch: 0.1901, l_knee: 0.6731, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0499, r_hip_yaw: -0.0114, r_hip_roll: -0.0001, r_hip_pitch: 0.3246, r_knee: 0.7563, r_ankle_pitch: 0.3971,
    r_ankle_roll: -0.0241}
- beat: 16
  pose: {head_pan: 0.0158, head_tilt: -0.156, l_shoulder_pitch: 0.0017, l_shoulder_roll: 0.1263, l_elbow: 0.2615, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1694, r_elbow: 0.3087, l_hip_yaw: -0.011,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1887, l_knee: 0.6725, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0504, r_hip_yaw: -0.0136, r_hip_roll: -0.0018, r_hip_pitch: 0.3233, r_knee: 0.7578, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0236}
