# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_025_028
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 25-28
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0158, head_tilt: -0.156, l_shoulder_pitch: 0.0017, l_shoulder_roll: 0.1263, l_elbow: 0.2615, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1694, r_elbow: 0.3087, l_hip_yaw: -0.011,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1887, l_knee: 0.6725, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0504, r_hip_yaw: -0.0136, r_hip_roll: -0.0018, r_hip_pitch: 0.3233, r_knee: 0.7578, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0236}
- beat: 0.125
  pose: {head_pan: 0.0168, head_tilt: -0.1583, l_shoulder_pitch: -0.0017, l_shoulder_roll: 0.1249, l_elbow: 0.266, r_shoulder_pitch: -0.0204, r_shoulder_roll: -0.1695, r_elbow: 0.3071, l_hip_yaw: -0.0135,
    l_hip_roll: -0.0775, l_hip_pitch: 0.1869, l_knee: 0.672, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0511, r_hip_yaw: -0.0162, r_hip_roll: -0.0036, r_hip_pitch: 0.3217, r_knee: 0.7595, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0229}
- beat: 0.25
  pose: {head_pan: 0.0174, head_tilt: -0.1607, l_shoulder_pitch: -0.0078, l_shoulder_roll: 0.1238, l_elbow: 0.2725, r_shoulder_pitch: -0.0266, r_shoulder_roll: -0.171, r_elbow: 0.3124, l_hip_yaw: -0.0167,
    l_hip_roll: -0.0792, l_hip_pitch: 0.1849, l_knee: 0.6717, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0517, r_hip_yaw: -0.0195, r_hip_roll: -0.0053, r_hip_pitch: 0.3194, r_knee: 0.7611, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0223}
- beat: 0.375
  pose: {head_pan: 0.0179, head_tilt: -0.1629, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1236, l_elbow: 0.2801, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.173, r_elbow: 0.3189, l_hip_yaw: -0.0203,
    l_hip_roll: -0.0805, l_hip_pitch: 0.1828, l_knee: 0.6717, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0522, r_hip_yaw: -0.0233, r_hip_roll: -0.0066, r_hip_pitch: 0.3166, r_knee: 0.7624, r_ankle_pitch: 0.4057,
    r_ankle_roll: -0.0218}
- beat: 0.5
  pose: {head_pan: 0.0186, head_tilt: -0.1648, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1243, l_elbow: 0.2877, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.1744, r_elbow: 0.322, l_hip_yaw: -0.0238,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1809, l_knee: 0.6719, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0525, r_hip_yaw: -0.0269, r_hip_roll: -0.0075, r_hip_pitch: 0.3137, r_knee: 0.7634, r_ankle_pitch: 0.408,
    r_ankle_roll: -0.0214}
- beat: 0.625
  pose: {head_pan: 0.0195, head_tilt: -0.1666, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.1256, l_elbow: 0.2948, r_shoulder_pitch: -0.0406, r_shoulder_roll: -0.174, r_elbow: 0.3177, l_hip_yaw: -0.0269,
    l_hip_roll: -0.0818, l_hip_pitch: 0.1795, l_knee: 0.6722, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0526, r_hip_yaw: -0.0301, r_hip_roll: -0.008, r_hip_pitch: 0.3113, r_knee: 0.7639, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.0212}
- beat: 0.75
  pose: {head_pan: 0.0203, head_tilt: -0.1683, l_shoulder_pitch: -0.0376, l_shoulder_roll: 0.1277, l_elbow: 0.3036, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.1716, r_elbow: 0.3048, l_hip_yaw: -0.0302,
    l_hip_roll: -0.082, l_hip_pitch: 0.179, l_knee: 0.6726, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0526, r_hip_yaw: -0.0334, r_hip_roll: -0.0082, r_hip_pitch: 0.3096, r_knee: 0.7641, r_ankle_pitch: 0.4108,
    r_ankle_roll: -0.0212}
- beat: 0.875
  pose: {head_pan: 0.0205, head_tilt: -0.1702, l_shoulder_pitch: -0.0431, l_shoulder_roll: 0.1305, l_elbow: 0.3161, r_shoulder_pitch: -0.0353, r_shoulder_roll: -0.169, r_elbow: 0.2862, l_hip_yaw: -0.0345,
    l_hip_roll: -0.0821, l_hip_pitch: 0.1794, l_knee: 0.6729, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0525, r_hip_yaw: -0.0377, r_hip_roll: -0.0084, r_hip_pitch: 0.3081, r_knee: 0.7639, r_ankle_pitch: 0.4118,
    r_ankle_roll: -0.0212}
- beat: 1
  pose: {head_pan: 0.0205, head_tilt: -0.1723, l_shoulder_pitch: -0.0487, l_shoulder_roll: 0.1337, l_elbow: 0.3316, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.1676, r_elbow: 0.2673, l_hip_yaw: -0.04,
    l_hip_roll: -0.0827, l_hip_pitch: 0.1799, l_knee: 0.6732, l_ankle_pitch: 0.4488, l_ankle_roll: 0.0527, r_hip_yaw: -0.0433, r_hip_roll: -0.009, r_hip_pitch: 0.3065, r_knee: 0.7639, r_ankle_pitch: 0.4131,
    r_ankle_roll: -0.021}
- beat: 1.125
  pose: {head_pan: 0.0205, head_tilt: -0.1745, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.1368, l_elbow: 0.3477, r_shoulder_pitch: -0.0304, r_shoulder_roll: -0.1673, r_elbow: 0.2508, l_hip_yaw: -0.0454,
    l_hip_roll: -0.0836, l_hip_pitch: 0.1803, l_knee: 0.6731, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0529, r_hip_yaw: -0.0487, r_hip_roll: -0.0101, r_hip_pitch: 0.305, r_knee: 0.7641, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0207}
- beat: 1.25
  pose: {head_pan: 0.0206, head_tilt: -0.1766, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.1396, l_elbow: 0.3626, r_shoulder_pitch: -0.0266, r_shoulder_roll: -0.1669, r_elbow: 0.2357, l_hip_yaw: -0.0495,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1807, l_knee: 0.673, l_ankle_pitch: 0.4474, l_ankle_roll: 0.0532, r_hip_yaw: -0.0528, r_hip_roll: -0.0111, r_hip_pitch: 0.3042, r_knee: 0.7645, r_ankle_pitch: 0.4155,
    r_ankle_roll: -0.0203}
- beat: 1.375
  pose: {head_pan: 0.0206, head_tilt: -0.1784, l_shoulder_pitch: -0.0649, l_shoulder_roll: 0.142, l_elbow: 0.3754, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.166, r_elbow: 0.2228, l_hip_yaw: -0.0527,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1817, l_knee: 0.673, l_ankle_pitch: 0.4466, l_ankle_roll: 0.0532, r_hip_yaw: -0.056, r_hip_roll: -0.0116, r_hip_pitch: 0.304, r_knee: 0.7643, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0202}
- beat: 1.5
  pose: {head_pan: 0.0203, head_tilt: -0.1795, l_shoulder_pitch: -0.0684, l_shoulder_roll: 0.1439, l_elbow: 0.385, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.1649, r_elbow: 0.2156, l_hip_yaw: -0.0558,
    l_hip_roll: -0.0847, l_hip_pitch: 0.1837, l_knee: 0.6731, l_ankle_pitch: 0.4456, l_ankle_roll: 0.0531, r_hip_yaw: -0.059, r_hip_roll: -0.0114, r_hip_pitch: 0.3044, r_knee: 0.7635, r_ankle_pitch: 0.4154,
    r_ankle_roll: -0.0203}
- beat: 1.625
  pose: {head_pan: 0.0196, head_tilt: -0.18, l_shoulder_pitch: -0.0677, l_shoulder_roll: 0.1455, l_elbow: 0.3904, r_shoulder_pitch: -0.0086, r_shoulder_roll: -0.1642, r_elbow: 0.2181, l_hip_yaw: -0.0589,
    l_hip_roll: -0.0839, l_hip_pitch: 0.1863, l_knee: 0.6736, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0528, r_hip_yaw: -0.0621, r_hip_roll: -0.0107, r_hip_pitch: 0.3051, r_knee: 0.7621, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0205}
- beat: 1.75
  pose: {head_pan: 0.0187, head_tilt: -0.1805, l_shoulder_pitch: -0.0638, l_shoulder_roll: 0.1469, l_elbow: 0.3935, r_shoulder_pitch: -0.009, r_shoulder_roll: -0.1642, r_elbow: 0.2278, l_hip_yaw: -0.0617,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1882, l_knee: 0.6741, l_ankle_pitch: 0.4438, l_ankle_roll: 0.0525, r_hip_yaw: -0.0648, r_hip_roll: -0.01, r_hip_pitch: 0.3052, r_knee: 0.761, r_ankle_pitch: 0.4138,
    r_ankle_roll: -0.0207}
- beat: 1.875
  pose: {head_pan: 0.0177, head_tilt: -0.1808, l_shoulder_pitch: -0.0588, l_shoulder_roll: 0.1481, l_elbow: 0.3966, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1645, r_elbow: 0.2377, l_hip_yaw: -0.0639,
    l_hip_roll: -0.0827, l_hip_pitch: 0.1896, l_knee: 0.6745, l_ankle_pitch: 0.4432, l_ankle_roll: 0.0523, r_hip_yaw: -0.0669, r_hip_roll: -0.0096, r_hip_pitch: 0.3052, r_knee: 0.7602, r_ankle_pitch: 0.4135,
    r_ankle_roll: -0.0208}
- beat: 2
  pose: {head_pan: 0.0169, head_tilt: -0.1803, l_shoulder_pitch: -0.0538, l_shoulder_roll: 0.1488, l_elbow: 0.3998, r_shoulder_pitch: -0.0137, r_shoulder_roll: -0.1642, r_elbow: 0.2436, l_hip_yaw: -0.0653,
    l_hip_roll: -0.0825, l_hip_pitch: 0.1909, l_knee: 0.6746, l_ankle_pitch: 0.4426, l_ankle_roll: 0.0523, r_hip_yaw: -0.0683, r_hip_roll: -0.0094, r_hip_pitch: 0.3057, r_knee: 0.7597, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.0209}
- beat: 2.125
  pose: {head_pan: 0.0166, head_tilt: -0.1791, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.149, l_elbow: 0.403, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1632, r_elbow: 0.2472, l_hip_yaw: -0.0656,
    l_hip_roll: -0.0827, l_hip_pitch: 0.1924, l_knee: 0.6742, l_ankle_pitch: 0.4416, l_ankle_roll: 0.0523, r_hip_yaw: -0.0686, r_hip_roll: -0.0096, r_hip_pitch: 0.3072, r_knee: 0.7594, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0209}
- beat: 2.25
  pose: {head_pan: 0.017, head_tilt: -0.178, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.1487, l_elbow: 0.405, r_shoulder_pitch: -0.0075, r_shoulder_roll: -0.1622, r_elbow: 0.2506, l_hip_yaw: -0.0648,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1938, l_knee: 0.6734, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0524, r_hip_yaw: -0.0677, r_hip_roll: -0.0101, r_hip_pitch: 0.3094, r_knee: 0.7595, r_ankle_pitch: 0.4113,
    r_ankle_roll: -0.0207}
- beat: 2.375
  pose: {head_pan: 0.0184, head_tilt: -0.1772, l_shoulder_pitch: -0.0511, l_shoulder_roll: 0.1479, l_elbow: 0.4043, r_shoulder_pitch: 0.0, r_shoulder_roll: -0.1612, r_elbow: 0.2514, l_hip_yaw: -0.0638,
    l_hip_roll: -0.0839, l_hip_pitch: 0.1955, l_knee: 0.6723, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0526, r_hip_yaw: -0.0666, r_hip_roll: -0.0108, r_hip_pitch: 0.3121, r_knee: 0.7596, r_ankle_pitch: 0.4103,
    r_ankle_roll: -0.0205}
- beat: 2.5
  pose: {head_pan: 0.0206, head_tilt: -0.1769, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1472, l_elbow: 0.4019, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.1601, r_elbow: 0.2497, l_hip_yaw: -0.064,
    l_hip_roll: -0.0848, l_hip_pitch: 0.1978, l_knee: 0.6712, l_ankle_pitch: 0.4377, l_ankle_roll: 0.0528, r_hip_yaw: -0.0666, r_hip_roll: -0.0118, r_hip_pitch: 0.3149, r_knee: 0.7597, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0203}
- beat: 2.625
  pose: {head_pan: 0.0232, head_tilt: -0.1778, l_shoulder_pitch: -0.0427, l_shoulder_roll: 0.1475, l_elbow: 0.402, r_shoulder_pitch: 0.0094, r_shoulder_roll: -0.1595, r_elbow: 0.2501, l_hip_yaw: -0.0666,
    l_hip_roll: -0.0861, l_hip_pitch: 0.2003, l_knee: 0.6701, l_ankle_pitch: 0.4357, l_ankle_roll: 0.0532, r_hip_yaw: -0.069, r_hip_roll: -0.0131, r_hip_pitch: 0.3171, r_knee: 0.7599, r_ankle_pitch: 0.4087,
    r_ankle_roll: -0.0198}
- beat: 2.75
  pose: {head_pan: 0.0256, head_tilt: -0.1794, l_shoulder_pitch: -0.0369, l_shoulder_roll: 0.149, l_elbow: 0.4034, r_shoulder_pitch: 0.0048, r_shoulder_roll: -0.16, r_elbow: 0.2534, l_hip_yaw: -0.0717,
    l_hip_roll: -0.0878, l_hip_pitch: 0.2029, l_knee: 0.669, l_ankle_pitch: 0.4334, l_ankle_roll: 0.0537, r_hip_yaw: -0.0741, r_hip_roll: -0.015, r_hip_pitch: 0.3186, r_knee: 0.7602, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.0192}
- beat: 2.875
  pose: {head_pan: 0.0281, head_tilt: -0.1808, l_shoulder_pitch: -0.0309, l_shoulder_roll: 0.1511, l_elbow: 0.4013, r_shoulder_pitch: -0.0, r_shoulder_roll: -0.1613, r_elbow: 0.2556, l_hip_yaw: -0.0783,
    l_hip_roll: -0.0898, l_hip_pitch: 0.2058, l_knee: 0.6677, l_ankle_pitch: 0.4308, l_ankle_roll: 0.0543, r_hip_yaw: -0.0805, r_hip_roll: -0.0172, r_hip_pitch: 0.32, r_knee: 0.7607, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.0184}
- beat: 3
  pose: {head_pan: 0.0312, head_tilt: -0.1806, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1536, l_elbow: 0.3957, r_shoulder_pitch: -0.0006, r_shoulder_roll: -0.163, r_elbow: 0.2556, l_hip_yaw: -0.0845,
    l_hip_roll: -0.0917, l_hip_pitch: 0.2088, l_knee: 0.6664, l_ankle_pitch: 0.4282, l_ankle_roll: 0.0548, r_hip_yaw: -0.0867, r_hip_roll: -0.0193, r_hip_pitch: 0.3216, r_knee: 0.7611, r_ankle_pitch: 0.4101,
    r_ankle_roll: -0.0176}
- beat: 3.125
  pose: {head_pan: 0.0344, head_tilt: -0.1784, l_shoulder_pitch: -0.022, l_shoulder_roll: 0.1558, l_elbow: 0.393, r_shoulder_pitch: 0.0022, r_shoulder_roll: -0.1651, r_elbow: 0.2569, l_hip_yaw: -0.0903,
    l_hip_roll: -0.093, l_hip_pitch: 0.2113, l_knee: 0.6656, l_ankle_pitch: 0.426, l_ankle_roll: 0.0552, r_hip_yaw: -0.0924, r_hip_roll: -0.0209, r_hip_pitch: 0.3227, r_knee: 0.7612, r_ankle_pitch: 0.4104,
    r_ankle_roll: -0.017}
- beat: 3.25
  pose: {head_pan: 0.0371, head_tilt: -0.1761, l_shoulder_pitch: -0.0246, l_shoulder_roll: 0.1569, l_elbow: 0.3972, r_shoulder_pitch: 0.0041, r_shoulder_roll: -0.1679, r_elbow: 0.2619, l_hip_yaw: -0.0965,
    l_hip_roll: -0.0942, l_hip_pitch: 0.2127, l_knee: 0.6653, l_ankle_pitch: 0.4246, l_ankle_roll: 0.0555, r_hip_yaw: -0.0985, r_hip_roll: -0.0223, r_hip_pitch: 0.322, r_knee: 0.7614, r_ankle_pitch: 0.4115,
    r_ankle_roll: -0.0164}
- beat: 3.375
  pose: {head_pan: 0.039, head_tilt: -0.1749, l_shoulder_pitch: -0.034, l_shoulder_roll: 0.1573, l_elbow: 0.4062, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.1712, r_elbow: 0.2709, l_hip_yaw: -0.1028,
    l_hip_roll: -0.0954, l_hip_pitch: 0.2124, l_knee: 0.6654, l_ankle_pitch: 0.4241, l_ankle_roll: 0.056, r_hip_yaw: -0.1049, r_hip_roll: -0.0237, r_hip_pitch: 0.3196, r_knee: 0.762, r_ankle_pitch: 0.4136,
    r_ankle_roll: -0.0157}
- beat: 3.5
  pose: {head_pan: 0.0406, head_tilt: -0.1747, l_shoulder_pitch: -0.051, l_shoulder_roll: 0.1584, l_elbow: 0.4194, r_shoulder_pitch: 0.0006, r_shoulder_roll: -0.1751, r_elbow: 0.2826, l_hip_yaw: -0.1084,
    l_hip_roll: -0.0968, l_hip_pitch: 0.2109, l_knee: 0.6656, l_ankle_pitch: 0.4242, l_ankle_roll: 0.0565, r_hip_yaw: -0.1106, r_hip_roll: -0.0254, r_hip_pitch: 0.3165, r_knee: 0.763, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.015}
- beat: 3.625
  pose: {head_pan: 0.0418, head_tilt: -0.1743, l_shoulder_pitch: -0.0734, l_shoulder_roll: 0.1615, l_elbow: 0.4357, r_shoulder_pitch: 0.0022, r_shoulder_roll: -0.1796, r_elbow: 0.2932, l_hip_yaw: -0.1129,
    l_hip_roll: -0.0981, l_hip_pitch: 0.2093, l_knee: 0.6656, l_ankle_pitch: 0.4245, l_ankle_roll: 0.057, r_hip_yaw: -0.1151, r_hip_roll: -0.0269, r_hip_pitch: 0.3138, r_knee: 0.764, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0143}
- beat: 3.75
  pose: {head_pan: 0.0427, head_tilt: -0.173, l_shoulder_pitch: -0.0917, l_shoulder_roll: 0.1645, l_elbow: 0.4459, r_shoulder_pitch: 0.0112, r_shoulder_roll: -0.1837, r_elbow: 0.2994, l_hip_yaw: -0.1161,
    l_hip_roll: -0.0991, l_hip_pitch: 0.2083, l_knee: 0.6657, l_ankle_pitch: 0.4245, l_ankle_roll: 0.0573, r_hip_yaw: -0.1184, r_hip_roll: -0.0281, r_hip_pitch: 0.3118, r_knee: 0.7647, r_ankle_pitch: 0.4202,
    r_ankle_roll: -0.0138}
- beat: 3.875
  pose: {head_pan: 0.0436, head_tilt: -0.1713, l_shoulder_pitch: -0.1014, l_shoulder_roll: 0.1646, l_elbow: 0.4426, r_shoulder_pitch: 0.0252, r_shoulder_roll: -0.1863, r_elbow: 0.3011, l_hip_yaw: -0.1179,
    l_hip_roll: -0.0999, l_hip_pitch: 0.2072, l_knee: 0.6659, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0576, r_hip_yaw: -0.1203, r_hip_roll: -0.0289, r_hip_pitch: 0.3103, r_knee: 0.7654, r_ankle_pitch: 0.4212,
    r_ankle_roll: -0.0134}
- beat: 4
  pose: {head_pan: 0.0445, head_tilt: -0.1697, l_shoulder_pitch: -0.1067, l_shoulder_roll: 0.1622, l_elbow: 0.432, r_shoulder_pitch: 0.0385, r_shoulder_roll: -0.1864, r_elbow: 0.3021, l_hip_yaw: -0.1187,
    l_hip_roll: -0.1004, l_hip_pitch: 0.2057, l_knee: 0.6663, l_ankle_pitch: 0.4252, l_ankle_roll: 0.0578, r_hip_yaw: -0.1213, r_hip_roll: -0.0294, r_hip_pitch: 0.3085, r_knee: 0.766, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0132}
- beat: 4.125
  pose: {head_pan: 0.0452, head_tilt: -0.1686, l_shoulder_pitch: -0.1136, l_shoulder_roll: 0.16, l_elbow: 0.4291, r_shoulder_pitch: 0.0449, r_shoulder_roll: -0.1834, r_elbow: 0.31, l_hip_yaw: -0.1196, l_hip_roll: -0.1003,
    l_hip_pitch: 0.2042, l_knee: 0.667, l_ankle_pitch: 0.426, l_ankle_roll: 0.0577, r_hip_yaw: -0.1222, r_hip_roll: -0.0293, r_hip_pitch: 0.3064, r_knee: 0.7661, r_ankle_pitch: 0.4231, r_ankle_roll: -0.0132}
- beat: 4.25
  pose: {head_pan: 0.0452, head_tilt: -0.1682, l_shoulder_pitch: -0.1214, l_shoulder_roll: 0.1602, l_elbow: 0.4369, r_shoulder_pitch: 0.0458, r_shoulder_roll: -0.1787, r_elbow: 0.3265, l_hip_yaw: -0.1208,
    l_hip_roll: -0.0995, l_hip_pitch: 0.2033, l_knee: 0.668, l_ankle_pitch: 0.4268, l_ankle_roll: 0.0573, r_hip_yaw: -0.1235, r_hip_roll: -0.0286, r_hip_pitch: 0.3043, r_knee: 0.7658, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0136}
- beat: 4.375
  pose: {head_pan: 0.0446, head_tilt: -0.1681, l_shoulder_pitch: -0.1261, l_shoulder_roll: 0.162, l_elbow: 0.4462, r_shoulder_pitch: 0.0474, r_shoulder_roll: -0.1745, r_elbow: 0.3416, l_hip_yaw: -0.1224,
    l_hip_roll: -0.0983, l_hip_pitch: 0.2031, l_knee: 0.6691, l_ankle_pitch: 0.4273, l_ankle_roll: 0.0568, r_hip_yaw: -0.1252, r_hip_roll: -0.0275, r_hip_pitch: 0.3027, r_knee: 0.7649, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.014}
- beat: 4.5
  pose: {head_pan: 0.0436, head_tilt: -0.1682, l_shoulder_pitch: -0.127, l_shoulder_roll: 0.1639, l_elbow: 0.4498, r_shoulder_pitch: 0.0532, r_shoulder_roll: -0.1721, r_elbow: 0.3466, l_hip_yaw: -0.1245,
    l_hip_roll: -0.0971, l_hip_pitch: 0.2035, l_knee: 0.6701, l_ankle_pitch: 0.4274, l_ankle_roll: 0.0563, r_hip_yaw: -0.1273, r_hip_roll: -0.0264, r_hip_pitch: 0.3014, r_knee: 0.764, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0145}
- beat: 4.625
  pose: {head_pan: 0.0425, head_tilt: -0.1686, l_shoulder_pitch: -0.1258, l_shoulder_roll: 0.165, l_elbow: 0.4476, r_shoulder_pitch: 0.0598, r_shoulder_roll: -0.1708, r_elbow: 0.3433, l_hip_yaw: -0.1267,
    l_hip_roll: -0.0963, l_hip_pitch: 0.204, l_knee: 0.6709, l_ankle_pitch: 0.4275, l_ankle_roll: 0.056, r_hip_yaw: -0.1295, r_hip_roll: -0.0257, r_hip_pitch: 0.3003, r_knee: 0.7632, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0147}
- beat: 4.75
  pose: {head_pan: 0.0415, head_tilt: -0.1694, l_shoulder_pitch: -0.1245, l_shoulder_roll: 0.1649, l_elbow: 0.4454, r_shoulder_pitch: 0.0622, r_shoulder_roll: -0.1687, r_elbow: 0.3405, l_hip_yaw: -0.1283,
    l_hip_roll: -0.0959, l_hip_pitch: 0.2038, l_knee: 0.6715, l_ankle_pitch: 0.4276, l_ankle_roll: 0.0558, r_hip_yaw: -0.1311, r_hip_roll: -0.0253, r_hip_pitch: 0.2991, r_knee: 0.7629, r_ankle_pitch: 0.424,
    r_ankle_roll: -0.0148}
- beat: 4.875
  pose: {head_pan: 0.0408, head_tilt: -0.1702, l_shoulder_pitch: -0.1238, l_shoulder_roll: 0.1635, l_elbow: 0.446, r_shoulder_pitch: 0.059, r_shoulder_roll: -0.1656, r_elbow: 0.3417, l_hip_yaw: -0.1287,
    l_hip_roll: -0.096, l_hip_pitch: 0.2029, l_knee: 0.6718, l_ankle_pitch: 0.4281, l_ankle_roll: 0.0558, r_hip_yaw: -0.1316, r_hip_roll: -0.0254, r_hip_pitch: 0.298, r_knee: 0.7631, r_ankle_pitch: 0.4246,
    r_ankle_roll: -0.0148}
- beat: 5
  pose: {head_pan: 0.0404, head_tilt: -0.1709, l_shoulder_pitch: -0.1232, l_shoulder_roll: 0.1606, l_elbow: 0.4468, r_shoulder_pitch: 0.0503, r_shoulder_roll: -0.1617, r_elbow: 0.3472, l_hip_yaw: -0.1284,
    l_hip_roll: -0.0964, l_hip_pitch: 0.2015, l_knee: 0.6718, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0559, r_hip_yaw: -0.1313, r_hip_roll: -0.0258, r_hip_pitch: 0.2969, r_knee: 0.7637, r_ankle_pitch: 0.4254,
    r_ankle_roll: -0.0147}
- beat: 5.125
  pose: {head_pan: 0.0404, head_tilt: -0.1711, l_shoulder_pitch: -0.1217, l_shoulder_roll: 0.1571, l_elbow: 0.4444, r_shoulder_pitch: 0.0384, r_shoulder_roll: -0.1579, r_elbow: 0.3539, l_hip_yaw: -0.1279,
    l_hip_roll: -0.0971, l_hip_pitch: 0.2004, l_knee: 0.6715, l_ankle_pitch: 0.4291, l_ankle_roll: 0.0562, r_hip_yaw: -0.1308, r_hip_roll: -0.0265, r_hip_pitch: 0.2965, r_knee: 0.7644, r_ankle_pitch: 0.4262,
    r_ankle_roll: -0.0145}
- beat: 5.25
  pose: {head_pan: 0.0406, head_tilt: -0.171, l_shoulder_pitch: -0.1194, l_shoulder_roll: 0.1544, l_elbow: 0.441, r_shoulder_pitch: 0.029, r_shoulder_roll: -0.1552, r_elbow: 0.3553, l_hip_yaw: -0.1275,
    l_hip_roll: -0.0977, l_hip_pitch: 0.2001, l_knee: 0.671, l_ankle_pitch: 0.4291, l_ankle_roll: 0.0564, r_hip_yaw: -0.1304, r_hip_roll: -0.0271, r_hip_pitch: 0.2968, r_knee: 0.7649, r_ankle_pitch: 0.4265,
    r_ankle_roll: -0.0143}
- beat: 5.375
  pose: {head_pan: 0.0407, head_tilt: -0.1705, l_shoulder_pitch: -0.1176, l_shoulder_roll: 0.1528, l_elbow: 0.4396, r_shoulder_pitch: 0.0239, r_shoulder_roll: -0.1541, r_elbow: 0.3492, l_hip_yaw: -0.127,
    l_hip_roll: -0.098, l_hip_pitch: 0.2006, l_knee: 0.6705, l_ankle_pitch: 0.4288, l_ankle_roll: 0.0565, r_hip_yaw: -0.1299, r_hip_roll: -0.0273, r_hip_pitch: 0.2978, r_knee: 0.765, r_ankle_pitch: 0.4263,
    r_ankle_roll: -0.0142}
- beat: 5.5
  pose: {head_pan: 0.0404, head_tilt: -0.1697, l_shoulder_pitch: -0.1172, l_shoulder_roll: 0.1521, l_elbow: 0.4377, r_shoulder_pitch: 0.0204, r_shoulder_roll: -0.154, r_elbow: 0.3383, l_hip_yaw: -0.1265,
    l_hip_roll: -0.0977, l_hip_pitch: 0.2014, l_knee: 0.6702, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0564, r_hip_yaw: -0.1293, r_hip_roll: -0.027, r_hip_pitch: 0.2988, r_knee: 0.7647, r_ankle_pitch: 0.4259,
    r_ankle_roll: -0.0143}
- beat: 5.625
  pose: {head_pan: 0.0392, head_tilt: -0.1689, l_shoulder_pitch: -0.1177, l_shoulder_roll: 0.1526, l_elbow: 0.4311, r_shoulder_pitch: 0.016, r_shoulder_roll: -0.1542, r_elbow: 0.3253, l_hip_yaw: -0.1264,
    l_hip_roll: -0.0967, l_hip_pitch: 0.2025, l_knee: 0.6704, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0562, r_hip_yaw: -0.1292, r_hip_roll: -0.026, r_hip_pitch: 0.2994, r_knee: 0.7637, r_ankle_pitch: 0.4252,
    r_ankle_roll: -0.0146}
- beat: 5.75
  pose: {head_pan: 0.0368, head_tilt: -0.1686, l_shoulder_pitch: -0.1165, l_shoulder_roll: 0.1546, l_elbow: 0.4226, r_shoulder_pitch: 0.012, r_shoulder_roll: -0.1553, r_elbow: 0.3117, l_hip_yaw: -0.127,
    l_hip_roll: -0.0952, l_hip_pitch: 0.2042, l_knee: 0.6709, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0557, r_hip_yaw: -0.1297, r_hip_roll: -0.0246, r_hip_pitch: 0.3, r_knee: 0.7623, r_ankle_pitch: 0.4244,
    r_ankle_roll: -0.015}
- beat: 5.875
  pose: {head_pan: 0.033, head_tilt: -0.1684, l_shoulder_pitch: -0.1113, l_shoulder_roll: 0.1568, l_elbow: 0.4173, r_shoulder_pitch: 0.0084, r_shoulder_roll: -0.158, r_elbow: 0.3008, l_hip_yaw: -0.128,
    l_hip_roll: -0.0933, l_hip_pitch: 0.2069, l_knee: 0.6715, l_ankle_pitch: 0.4281, l_ankle_roll: 0.0551, r_hip_yaw: -0.1306, r_hip_roll: -0.0227, r_hip_pitch: 0.3011, r_knee: 0.7603, r_ankle_pitch: 0.4229,
    r_ankle_roll: -0.0156}
- beat: 6
  pose: {head_pan: 0.0278, head_tilt: -0.1685, l_shoulder_pitch: -0.1016, l_shoulder_roll: 0.1571, l_elbow: 0.4154, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.162, r_elbow: 0.2977, l_hip_yaw: -0.1287,
    l_hip_roll: -0.091, l_hip_pitch: 0.2101, l_knee: 0.6723, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0545, r_hip_yaw: -0.1311, r_hip_roll: -0.0203, r_hip_pitch: 0.3025, r_knee: 0.7579, r_ankle_pitch: 0.4208,
    r_ankle_roll: -0.0162}
- beat: 6.125
  pose: {head_pan: 0.0222, head_tilt: -0.1689, l_shoulder_pitch: -0.0889, l_shoulder_roll: 0.1546, l_elbow: 0.4121, r_shoulder_pitch: -0.0069, r_shoulder_roll: -0.1661, r_elbow: 0.3038, l_hip_yaw: -0.128,
    l_hip_roll: -0.0885, l_hip_pitch: 0.2126, l_knee: 0.6734, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0538, r_hip_yaw: -0.1303, r_hip_roll: -0.0177, r_hip_pitch: 0.3037, r_knee: 0.7555, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.017}
- beat: 6.25
  pose: {head_pan: 0.0169, head_tilt: -0.1697, l_shoulder_pitch: -0.0773, l_shoulder_roll: 0.151, l_elbow: 0.4037, r_shoulder_pitch: -0.0144, r_shoulder_roll: -0.1696, r_elbow: 0.3113, l_hip_yaw: -0.1259,
    l_hip_roll: -0.086, l_hip_pitch: 0.2143, l_knee: 0.6744, l_ankle_pitch: 0.4278, l_ankle_roll: 0.0532, r_hip_yaw: -0.1282, r_hip_roll: -0.0152, r_hip_pitch: 0.3047, r_knee: 0.7535, r_ankle_pitch: 0.4165,
    r_ankle_roll: -0.0177}
- beat: 6.375
  pose: {head_pan: 0.012, head_tilt: -0.1703, l_shoulder_pitch: -0.0685, l_shoulder_roll: 0.1479, l_elbow: 0.3915, r_shoulder_pitch: -0.0175, r_shoulder_roll: -0.1724, r_elbow: 0.3145, l_hip_yaw: -0.1233,
    l_hip_roll: -0.0838, l_hip_pitch: 0.2159, l_knee: 0.6753, l_ankle_pitch: 0.4281, l_ankle_roll: 0.0527, r_hip_yaw: -0.1255, r_hip_roll: -0.0128, r_hip_pitch: 0.306, r_knee: 0.7516, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0184}
- beat: 6.5
  pose: {head_pan: 0.0078, head_tilt: -0.1712, l_shoulder_pitch: -0.0607, l_shoulder_roll: 0.1455, l_elbow: 0.3785, r_shoulder_pitch: -0.0175, r_shoulder_roll: -0.1747, r_elbow: 0.3149, l_hip_yaw: -0.1212,
    l_hip_roll: -0.0817, l_hip_pitch: 0.218, l_knee: 0.676, l_ankle_pitch: 0.4281, l_ankle_roll: 0.0521, r_hip_yaw: -0.1233, r_hip_roll: -0.0106, r_hip_pitch: 0.3076, r_knee: 0.7497, r_ankle_pitch: 0.4123,
    r_ankle_roll: -0.0191}
- beat: 6.625
  pose: {head_pan: 0.0045, head_tilt: -0.1727, l_shoulder_pitch: -0.0515, l_shoulder_roll: 0.1439, l_elbow: 0.367, r_shoulder_pitch: -0.0166, r_shoulder_roll: -0.1759, r_elbow: 0.3158, l_hip_yaw: -0.1193,
    l_hip_roll: -0.0795, l_hip_pitch: 0.2202, l_knee: 0.6767, l_ankle_pitch: 0.428, l_ankle_roll: 0.0515, r_hip_yaw: -0.1214, r_hip_roll: -0.0083, r_hip_pitch: 0.3092, r_knee: 0.7478, r_ankle_pitch: 0.4101,
    r_ankle_roll: -0.0198}
- beat: 6.75
  pose: {head_pan: 0.0025, head_tilt: -0.1744, l_shoulder_pitch: -0.043, l_shoulder_roll: 0.1437, l_elbow: 0.3568, r_shoulder_pitch: -0.0149, r_shoulder_roll: -0.175, r_elbow: 0.3152, l_hip_yaw: -0.1163,
    l_hip_roll: -0.077, l_hip_pitch: 0.222, l_knee: 0.6777, l_ankle_pitch: 0.4283, l_ankle_roll: 0.0506, r_hip_yaw: -0.1182, r_hip_roll: -0.0056, r_hip_pitch: 0.3107, r_knee: 0.7458, r_ankle_pitch: 0.4078,
    r_ankle_roll: -0.0208}
- beat: 6.875
  pose: {head_pan: 0.0015, head_tilt: -0.1754, l_shoulder_pitch: -0.038, l_shoulder_roll: 0.1451, l_elbow: 0.3484, r_shoulder_pitch: -0.0113, r_shoulder_roll: -0.1717, r_elbow: 0.3091, l_hip_yaw: -0.112,
    l_hip_roll: -0.074, l_hip_pitch: 0.2236, l_knee: 0.6788, l_ankle_pitch: 0.429, l_ankle_roll: 0.0496, r_hip_yaw: -0.1139, r_hip_roll: -0.0024, r_hip_pitch: 0.3122, r_knee: 0.7436, r_ankle_pitch: 0.4052,
    r_ankle_roll: -0.022}
- beat: 7
  pose: {head_pan: 0.001, head_tilt: -0.1757, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1476, l_elbow: 0.3437, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.1667, r_elbow: 0.295, l_hip_yaw: -0.1082,
    l_hip_roll: -0.0709, l_hip_pitch: 0.225, l_knee: 0.68, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0485, r_hip_yaw: -0.11, r_hip_roll: 0.0009, r_hip_pitch: 0.3134, r_knee: 0.7413, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0234}
- beat: 7.125
  pose: {head_pan: 0.0007, head_tilt: -0.1757, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1497, l_elbow: 0.3446, r_shoulder_pitch: 0.0013, r_shoulder_roll: -0.1609, r_elbow: 0.2721, l_hip_yaw: -0.1061,
    l_hip_roll: -0.068, l_hip_pitch: 0.226, l_knee: 0.6815, l_ankle_pitch: 0.4308, l_ankle_roll: 0.0474, r_hip_yaw: -0.1079, r_hip_roll: 0.0039, r_hip_pitch: 0.3134, r_knee: 0.7393, r_ankle_pitch: 0.4013,
    r_ankle_roll: -0.0245}
- beat: 7.25
  pose: {head_pan: 0.0003, head_tilt: -0.176, l_shoulder_pitch: -0.0378, l_shoulder_roll: 0.1498, l_elbow: 0.3477, r_shoulder_pitch: 0.0055, r_shoulder_roll: -0.1561, r_elbow: 0.2481, l_hip_yaw: -0.1036,
    l_hip_roll: -0.0653, l_hip_pitch: 0.2251, l_knee: 0.6832, l_ankle_pitch: 0.4326, l_ankle_roll: 0.0465, r_hip_yaw: -0.1054, r_hip_roll: 0.0067, r_hip_pitch: 0.3119, r_knee: 0.7379, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0256}
- beat: 7.375
  pose: {head_pan: -0.0, head_tilt: -0.1768, l_shoulder_pitch: -0.0408, l_shoulder_roll: 0.1481, l_elbow: 0.3476, r_shoulder_pitch: 0.0033, r_shoulder_roll: -0.1533, r_elbow: 0.2331, l_hip_yaw: -0.0973,
    l_hip_roll: -0.0629, l_hip_pitch: 0.2215, l_knee: 0.6851, l_ankle_pitch: 0.436, l_ankle_roll: 0.0457, r_hip_yaw: -0.0993, r_hip_roll: 0.0094, r_hip_pitch: 0.3093, r_knee: 0.7373, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0266}
- beat: 7.5
  pose: {head_pan: -0.0001, head_tilt: -0.1787, l_shoulder_pitch: -0.044, l_shoulder_roll: 0.1454, l_elbow: 0.3432, r_shoulder_pitch: -0.0067, r_shoulder_roll: -0.1525, r_elbow: 0.2331, l_hip_yaw: -0.0864,
    l_hip_roll: -0.0608, l_hip_pitch: 0.2148, l_knee: 0.6868, l_ankle_pitch: 0.4409, l_ankle_roll: 0.0452, r_hip_yaw: -0.0887, r_hip_roll: 0.0119, r_hip_pitch: 0.3059, r_knee: 0.7378, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0275}
- beat: 7.625
  pose: {head_pan: -0.0006, head_tilt: -0.1821, l_shoulder_pitch: -0.0459, l_shoulder_roll: 0.143, l_elbow: 0.3394, r_shoulder_pitch: -0.0223, r_shoulder_roll: -0.1534, r_elbow: 0.2468, l_hip_yaw: -0.0729,
    l_hip_roll: -0.059, l_hip_pitch: 0.2067, l_knee: 0.6881, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0447, r_hip_yaw: -0.0754, r_hip_roll: 0.0141, r_hip_pitch: 0.3026, r_knee: 0.7391, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0284}
- beat: 7.75
  pose: {head_pan: -0.0019, head_tilt: -0.1852, l_shoulder_pitch: -0.046, l_shoulder_roll: 0.1413, l_elbow: 0.3395, r_shoulder_pitch: -0.0377, r_shoulder_roll: -0.1553, r_elbow: 0.265, l_hip_yaw: -0.0596,
    l_hip_roll: -0.0576, l_hip_pitch: 0.1998, l_knee: 0.6889, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0444, r_hip_yaw: -0.0624, r_hip_roll: 0.0159, r_hip_pitch: 0.3007, r_knee: 0.7404, r_ankle_pitch: 0.4016,
    r_ankle_roll: -0.0291}
- beat: 7.875
  pose: {head_pan: -0.0039, head_tilt: -0.1854, l_shoulder_pitch: -0.0437, l_shoulder_roll: 0.1394, l_elbow: 0.3407, r_shoulder_pitch: -0.0473, r_shoulder_roll: -0.1578, r_elbow: 0.2794, l_hip_yaw: -0.0466,
    l_hip_roll: -0.0564, l_hip_pitch: 0.1957, l_knee: 0.6888, l_ankle_pitch: 0.4538, l_ankle_roll: 0.0441, r_hip_yaw: -0.0495, r_hip_roll: 0.0173, r_hip_pitch: 0.3017, r_knee: 0.7413, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0297}
- beat: 8
  pose: {head_pan: -0.0058, head_tilt: -0.1811, l_shoulder_pitch: -0.0385, l_shoulder_roll: 0.1365, l_elbow: 0.3383, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1603, r_elbow: 0.2851, l_hip_yaw: -0.0323,
    l_hip_roll: -0.0554, l_hip_pitch: 0.1941, l_knee: 0.6879, l_ankle_pitch: 0.4553, l_ankle_roll: 0.0438, r_hip_yaw: -0.0352, r_hip_roll: 0.0185, r_hip_pitch: 0.3058, r_knee: 0.7416, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0302}
- beat: 8.125
  pose: {head_pan: -0.0077, head_tilt: -0.1737, l_shoulder_pitch: -0.0297, l_shoulder_roll: 0.1317, l_elbow: 0.3265, r_shoulder_pitch: -0.0386, r_shoulder_roll: -0.1625, r_elbow: 0.285, l_hip_yaw: -0.0163,
    l_hip_roll: -0.0542, l_hip_pitch: 0.1938, l_knee: 0.6868, l_ankle_pitch: 0.4563, l_ankle_roll: 0.0435, r_hip_yaw: -0.019, r_hip_roll: 0.0198, r_hip_pitch: 0.3118, r_knee: 0.7414, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0306}
- beat: 8.25
  pose: {head_pan: -0.0098, head_tilt: -0.1679, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1263, l_elbow: 0.3048, r_shoulder_pitch: -0.0315, r_shoulder_roll: -0.1661, r_elbow: 0.2936, l_hip_yaw: -0.0009,
    l_hip_roll: -0.0527, l_hip_pitch: 0.1933, l_knee: 0.6861, l_ankle_pitch: 0.4576, l_ankle_roll: 0.0431, r_hip_yaw: -0.0035, r_hip_roll: 0.0214, r_hip_pitch: 0.317, r_knee: 0.741, r_ankle_pitch: 0.3889,
    r_ankle_roll: -0.0311}
- beat: 8.375
  pose: {head_pan: -0.012, head_tilt: -0.1658, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1232, l_elbow: 0.2805, r_shoulder_pitch: -0.0322, r_shoulder_roll: -0.1721, r_elbow: 0.3184, l_hip_yaw: 0.0132,
    l_hip_roll: -0.0509, l_hip_pitch: 0.1922, l_knee: 0.6859, l_ankle_pitch: 0.4594, l_ankle_roll: 0.0425, r_hip_yaw: 0.0106, r_hip_roll: 0.0233, r_hip_pitch: 0.3208, r_knee: 0.7405, r_ankle_pitch: 0.3854,
    r_ankle_roll: -0.0316}
- beat: 8.5
  pose: {head_pan: -0.0133, head_tilt: -0.1665, l_shoulder_pitch: -0.0027, l_shoulder_roll: 0.125, l_elbow: 0.2655, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1788, r_elbow: 0.3521, l_hip_yaw: 0.0281,
    l_hip_roll: -0.0487, l_hip_pitch: 0.1901, l_knee: 0.6858, l_ankle_pitch: 0.4618, l_ankle_roll: 0.0418, r_hip_yaw: 0.0256, r_hip_roll: 0.0253, r_hip_pitch: 0.324, r_knee: 0.7402, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0323}
- beat: 8.625
  pose: {head_pan: -0.0133, head_tilt: -0.1682, l_shoulder_pitch: -0.0089, l_shoulder_roll: 0.1322, l_elbow: 0.2699, r_shoulder_pitch: -0.0418, r_shoulder_roll: -0.1829, r_elbow: 0.3786, l_hip_yaw: 0.0454,
    l_hip_roll: -0.0463, l_hip_pitch: 0.1873, l_knee: 0.6855, l_ankle_pitch: 0.4646, l_ankle_roll: 0.0407, r_hip_yaw: 0.0429, r_hip_roll: 0.0275, r_hip_pitch: 0.3276, r_knee: 0.7402, r_ankle_pitch: 0.379,
    r_ankle_roll: -0.0332}
- beat: 8.75
  pose: {head_pan: -0.013, head_tilt: -0.1698, l_shoulder_pitch: -0.0208, l_shoulder_roll: 0.1413, l_elbow: 0.2883, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.1835, r_elbow: 0.3945, l_hip_yaw: 0.0628,
    l_hip_roll: -0.0433, l_hip_pitch: 0.1847, l_knee: 0.6854, l_ankle_pitch: 0.4676, l_ankle_roll: 0.0393, r_hip_yaw: 0.0603, r_hip_roll: 0.0302, r_hip_pitch: 0.3312, r_knee: 0.7397, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0343}
- beat: 8.875
  pose: {head_pan: -0.0136, head_tilt: -0.1713, l_shoulder_pitch: -0.0329, l_shoulder_roll: 0.1488, l_elbow: 0.3089, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.1822, r_elbow: 0.4048, l_hip_yaw: 0.0771,
    l_hip_roll: -0.0394, l_hip_pitch: 0.1832, l_knee: 0.6862, l_ankle_pitch: 0.4704, l_ankle_roll: 0.0376, r_hip_yaw: 0.0747, r_hip_roll: 0.0338, r_hip_pitch: 0.3338, r_knee: 0.7383, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.0356}
- beat: 9
  pose: {head_pan: -0.0152, head_tilt: -0.1726, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.1541, l_elbow: 0.3264, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1797, r_elbow: 0.4085, l_hip_yaw: 0.0874,
    l_hip_roll: -0.0349, l_hip_pitch: 0.183, l_knee: 0.6879, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0358, r_hip_yaw: 0.085, r_hip_roll: 0.038, r_hip_pitch: 0.3353, r_knee: 0.7359, r_ankle_pitch: 0.3686,
    r_ankle_roll: -0.0371}
- beat: 9.125
  pose: {head_pan: -0.0169, head_tilt: -0.1737, l_shoulder_pitch: -0.0503, l_shoulder_roll: 0.1586, l_elbow: 0.3426, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.1761, r_elbow: 0.4002, l_hip_yaw: 0.0947,
    l_hip_roll: -0.0311, l_hip_pitch: 0.1837, l_knee: 0.6895, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0343, r_hip_yaw: 0.0924, r_hip_roll: 0.0416, r_hip_pitch: 0.3366, r_knee: 0.7334, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0384}
- beat: 9.25
  pose: {head_pan: -0.0181, head_tilt: -0.1746, l_shoulder_pitch: -0.0543, l_shoulder_roll: 0.1629, l_elbow: 0.3586, r_shoulder_pitch: -0.0173, r_shoulder_roll: -0.1724, r_elbow: 0.3854, l_hip_yaw: 0.1014,
    l_hip_roll: -0.0286, l_hip_pitch: 0.1842, l_knee: 0.6903, l_ankle_pitch: 0.4756, l_ankle_roll: 0.0332, r_hip_yaw: 0.0992, r_hip_roll: 0.0438, r_hip_pitch: 0.3384, r_knee: 0.7319, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0393}
- beat: 9.375
  pose: {head_pan: -0.019, head_tilt: -0.1752, l_shoulder_pitch: -0.0536, l_shoulder_roll: 0.1658, l_elbow: 0.3695, r_shoulder_pitch: -0.0095, r_shoulder_roll: -0.1704, r_elbow: 0.3751, l_hip_yaw: 0.1076,
    l_hip_roll: -0.0274, l_hip_pitch: 0.1838, l_knee: 0.6904, l_ankle_pitch: 0.4763, l_ankle_roll: 0.0326, r_hip_yaw: 0.1054, r_hip_roll: 0.0448, r_hip_pitch: 0.34, r_knee: 0.7314, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.0396}
- beat: 9.5
  pose: {head_pan: -0.02, head_tilt: -0.1751, l_shoulder_pitch: -0.0481, l_shoulder_roll: 0.1662, l_elbow: 0.3705, r_shoulder_pitch: -0.0083, r_shoulder_roll: -0.1702, r_elbow: 0.3734, l_hip_yaw: 0.1123,
    l_hip_roll: -0.0265, l_hip_pitch: 0.1831, l_knee: 0.6906, l_ankle_pitch: 0.4771, l_ankle_roll: 0.0322, r_hip_yaw: 0.1101, r_hip_roll: 0.0455, r_hip_pitch: 0.3408, r_knee: 0.7313, r_ankle_pitch: 0.3601,
    r_ankle_roll: -0.0398}
- beat: 9.625
  pose: {head_pan: -0.0211, head_tilt: -0.1745, l_shoulder_pitch: -0.0381, l_shoulder_roll: 0.1633, l_elbow: 0.3624, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.1703, r_elbow: 0.3772, l_hip_yaw: 0.1151,
    l_hip_roll: -0.0256, l_hip_pitch: 0.1829, l_knee: 0.691, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0319, r_hip_yaw: 0.1129, r_hip_roll: 0.0463, r_hip_pitch: 0.3412, r_knee: 0.7308, r_ankle_pitch: 0.3591,
    r_ankle_roll: -0.04}
- beat: 9.75
  pose: {head_pan: -0.0217, head_tilt: -0.1742, l_shoulder_pitch: -0.0254, l_shoulder_roll: 0.1581, l_elbow: 0.3515, r_shoulder_pitch: -0.0187, r_shoulder_roll: -0.17, r_elbow: 0.3824, l_hip_yaw: 0.1178,
    l_hip_roll: -0.0246, l_hip_pitch: 0.1829, l_knee: 0.6915, l_ankle_pitch: 0.4782, l_ankle_roll: 0.0317, r_hip_yaw: 0.1157, r_hip_roll: 0.0472, r_hip_pitch: 0.3416, r_knee: 0.7301, r_ankle_pitch: 0.3582,
    r_ankle_roll: -0.0401}
- beat: 9.875
  pose: {head_pan: -0.0211, head_tilt: -0.175, l_shoulder_pitch: -0.0119, l_shoulder_roll: 0.1527, l_elbow: 0.3409, r_shoulder_pitch: -0.0277, r_shoulder_roll: -0.1702, r_elbow: 0.3896, l_hip_yaw: 0.1223,
    l_hip_roll: -0.0239, l_hip_pitch: 0.1819, l_knee: 0.6915, l_ankle_pitch: 0.4791, l_ankle_roll: 0.0315, r_hip_yaw: 0.1202, r_hip_roll: 0.0477, r_hip_pitch: 0.3422, r_knee: 0.7302, r_ankle_pitch: 0.3574,
    r_ankle_roll: -0.0401}
- beat: 10
  pose: {head_pan: -0.0192, head_tilt: -0.1773, l_shoulder_pitch: 0.0005, l_shoulder_roll: 0.149, l_elbow: 0.3305, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.1712, r_elbow: 0.3983, l_hip_yaw: 0.1291,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1793, l_knee: 0.691, l_ankle_pitch: 0.4804, l_ankle_roll: 0.0314, r_hip_yaw: 0.1268, r_hip_roll: 0.0475, r_hip_pitch: 0.3428, r_knee: 0.7313, r_ankle_pitch: 0.3571,
    r_ankle_roll: -0.0399}
- beat: 10.125
  pose: {head_pan: -0.0168, head_tilt: -0.18, l_shoulder_pitch: 0.0102, l_shoulder_roll: 0.1472, l_elbow: 0.3213, r_shoulder_pitch: -0.0443, r_shoulder_roll: -0.1719, r_elbow: 0.4037, l_hip_yaw: 0.1364,
    l_hip_roll: -0.0239, l_hip_pitch: 0.1762, l_knee: 0.6903, l_ankle_pitch: 0.4817, l_ankle_roll: 0.0313, r_hip_yaw: 0.1341, r_hip_roll: 0.0471, r_hip_pitch: 0.3434, r_knee: 0.7328, r_ankle_pitch: 0.3569,
    r_ankle_roll: -0.0397}
- beat: 10.25
  pose: {head_pan: -0.0151, head_tilt: -0.1817, l_shoulder_pitch: 0.0166, l_shoulder_roll: 0.1461, l_elbow: 0.3149, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1715, r_elbow: 0.402, l_hip_yaw: 0.1418,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1742, l_knee: 0.6898, l_ankle_pitch: 0.4826, l_ankle_roll: 0.0312, r_hip_yaw: 0.1395, r_hip_roll: 0.047, r_hip_pitch: 0.344, r_knee: 0.7337, r_ankle_pitch: 0.3566,
    r_ankle_roll: -0.0396}
- beat: 10.375
  pose: {head_pan: -0.0141, head_tilt: -0.1821, l_shoulder_pitch: 0.0197, l_shoulder_roll: 0.1451, l_elbow: 0.3117, r_shoulder_pitch: -0.044, r_shoulder_roll: -0.17, r_elbow: 0.3954, l_hip_yaw: 0.1444,
    l_hip_roll: -0.0235, l_hip_pitch: 0.1734, l_knee: 0.6898, l_ankle_pitch: 0.4831, l_ankle_roll: 0.031, r_hip_yaw: 0.1421, r_hip_roll: 0.0471, r_hip_pitch: 0.3443, r_knee: 0.7339, r_ankle_pitch: 0.3563,
    r_ankle_roll: -0.0396}
- beat: 10.5
  pose: {head_pan: -0.0138, head_tilt: -0.1815, l_shoulder_pitch: 0.0198, l_shoulder_roll: 0.1441, l_elbow: 0.311, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1682, r_elbow: 0.387, l_hip_yaw: 0.1446,
    l_hip_roll: -0.0233, l_hip_pitch: 0.1733, l_knee: 0.6899, l_ankle_pitch: 0.4832, l_ankle_roll: 0.0309, r_hip_yaw: 0.1422, r_hip_roll: 0.0473, r_hip_pitch: 0.3442, r_knee: 0.7338, r_ankle_pitch: 0.3563,
    r_ankle_roll: -0.0397}
- beat: 10.625
  pose: {head_pan: -0.0135, head_tilt: -0.1801, l_shoulder_pitch: 0.0176, l_shoulder_roll: 0.1441, l_elbow: 0.3131, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.1664, r_elbow: 0.3771, l_hip_yaw: 0.1422,
    l_hip_roll: -0.0235, l_hip_pitch: 0.1736, l_knee: 0.6899, l_ankle_pitch: 0.4829, l_ankle_roll: 0.031, r_hip_yaw: 0.1399, r_hip_roll: 0.0472, r_hip_pitch: 0.3436, r_knee: 0.7339, r_ankle_pitch: 0.3568,
    r_ankle_roll: -0.0397}
- beat: 10.75
  pose: {head_pan: -0.0131, head_tilt: -0.1773, l_shoulder_pitch: 0.0139, l_shoulder_roll: 0.1458, l_elbow: 0.3214, r_shoulder_pitch: -0.0373, r_shoulder_roll: -0.165, r_elbow: 0.3648, l_hip_yaw: 0.1365,
    l_hip_roll: -0.0243, l_hip_pitch: 0.1743, l_knee: 0.69, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0313, r_hip_yaw: 0.1341, r_hip_roll: 0.0467, r_hip_pitch: 0.3423, r_knee: 0.734, r_ankle_pitch: 0.3581,
    r_ankle_roll: -0.0397}
- beat: 10.875
  pose: {head_pan: -0.0125, head_tilt: -0.1724, l_shoulder_pitch: 0.0085, l_shoulder_roll: 0.1493, l_elbow: 0.3379, r_shoulder_pitch: -0.0333, r_shoulder_roll: -0.1641, r_elbow: 0.3508, l_hip_yaw: 0.1266,
    l_hip_roll: -0.026, l_hip_pitch: 0.1762, l_knee: 0.6899, l_ankle_pitch: 0.4803, l_ankle_roll: 0.032, r_hip_yaw: 0.1242, r_hip_roll: 0.0455, r_hip_pitch: 0.3407, r_knee: 0.7341, r_ankle_pitch: 0.3599,
    r_ankle_roll: -0.0395}
- beat: 11
  pose: {head_pan: -0.0117, head_tilt: -0.1652, l_shoulder_pitch: 0.0018, l_shoulder_roll: 0.1547, l_elbow: 0.3599, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.1643, r_elbow: 0.336, l_hip_yaw: 0.1126,
    l_hip_roll: -0.0286, l_hip_pitch: 0.1796, l_knee: 0.6896, l_ankle_pitch: 0.4772, l_ankle_roll: 0.033, r_hip_yaw: 0.1103, r_hip_roll: 0.0434, r_hip_pitch: 0.3393, r_knee: 0.7341, r_ankle_pitch: 0.362,
    r_ankle_roll: -0.039}
- beat: 11.125
  pose: {head_pan: -0.0108, head_tilt: -0.1567, l_shoulder_pitch: -0.0036, l_shoulder_roll: 0.1617, l_elbow: 0.3792, r_shoulder_pitch: -0.0196, r_shoulder_roll: -0.1662, r_elbow: 0.3215, l_hip_yaw: 0.0962,
    l_hip_roll: -0.0323, l_hip_pitch: 0.1845, l_knee: 0.6887, l_ankle_pitch: 0.473, l_ankle_roll: 0.0344, r_hip_yaw: 0.094, r_hip_roll: 0.0403, r_hip_pitch: 0.3387, r_knee: 0.7341, r_ankle_pitch: 0.3642,
    r_ankle_roll: -0.0382}
- beat: 11.25
  pose: {head_pan: -0.0095, head_tilt: -0.1495, l_shoulder_pitch: -0.0058, l_shoulder_roll: 0.1684, l_elbow: 0.3879, r_shoulder_pitch: -0.0128, r_shoulder_roll: -0.1698, r_elbow: 0.3113, l_hip_yaw: 0.08,
    l_hip_roll: -0.0362, l_hip_pitch: 0.1893, l_knee: 0.6876, l_ankle_pitch: 0.4687, l_ankle_roll: 0.0359, r_hip_yaw: 0.0778, r_hip_roll: 0.0368, r_hip_pitch: 0.3384, r_knee: 0.7344, r_ankle_pitch: 0.3665,
    r_ankle_roll: -0.0372}
- beat: 11.375
  pose: {head_pan: -0.008, head_tilt: -0.1448, l_shoulder_pitch: -0.0062, l_shoulder_roll: 0.1731, l_elbow: 0.3856, r_shoulder_pitch: -0.01, r_shoulder_roll: -0.1744, r_elbow: 0.3098, l_hip_yaw: 0.0652,
    l_hip_roll: -0.04, l_hip_pitch: 0.1931, l_knee: 0.6864, l_ankle_pitch: 0.4649, l_ankle_roll: 0.0374, r_hip_yaw: 0.0631, r_hip_roll: 0.0335, r_hip_pitch: 0.3377, r_knee: 0.735, r_ankle_pitch: 0.3689,
    r_ankle_roll: -0.0361}
- beat: 11.5
  pose: {head_pan: -0.0061, head_tilt: -0.1427, l_shoulder_pitch: -0.0058, l_shoulder_roll: 0.1751, l_elbow: 0.3748, r_shoulder_pitch: -0.012, r_shoulder_roll: -0.1785, r_elbow: 0.3166, l_hip_yaw: 0.0516,
    l_hip_roll: -0.0436, l_hip_pitch: 0.1955, l_knee: 0.6853, l_ankle_pitch: 0.4618, l_ankle_roll: 0.0388, r_hip_yaw: 0.0496, r_hip_roll: 0.0301, r_hip_pitch: 0.3363, r_knee: 0.7362, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.035}
- beat: 11.625
  pose: {head_pan: -0.0041, head_tilt: -0.1431, l_shoulder_pitch: -0.0056, l_shoulder_roll: 0.1738, l_elbow: 0.3585, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1813, r_elbow: 0.3281, l_hip_yaw: 0.0389,
    l_hip_roll: -0.0477, l_hip_pitch: 0.1961, l_knee: 0.6839, l_ankle_pitch: 0.4592, l_ankle_roll: 0.0403, r_hip_yaw: 0.0368, r_hip_roll: 0.0262, r_hip_pitch: 0.3341, r_knee: 0.7383, r_ankle_pitch: 0.3757,
    r_ankle_roll: -0.0336}
- beat: 11.75
  pose: {head_pan: -0.0017, head_tilt: -0.1454, l_shoulder_pitch: -0.0068, l_shoulder_roll: 0.1687, l_elbow: 0.3399, r_shoulder_pitch: -0.0251, r_shoulder_roll: -0.1841, r_elbow: 0.3408, l_hip_yaw: 0.0262,
    l_hip_roll: -0.0529, l_hip_pitch: 0.1953, l_knee: 0.682, l_ankle_pitch: 0.4568, l_ankle_roll: 0.0423, r_hip_yaw: 0.0239, r_hip_roll: 0.0212, r_hip_pitch: 0.3311, r_knee: 0.7416, r_ankle_pitch: 0.3806,
    r_ankle_roll: -0.0318}
- beat: 11.875
  pose: {head_pan: 0.0008, head_tilt: -0.1481, l_shoulder_pitch: -0.0102, l_shoulder_roll: 0.1611, l_elbow: 0.3209, r_shoulder_pitch: -0.0321, r_shoulder_roll: -0.1875, r_elbow: 0.3523, l_hip_yaw: 0.0128,
    l_hip_roll: -0.059, l_hip_pitch: 0.1936, l_knee: 0.6798, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0446, r_hip_yaw: 0.0104, r_hip_roll: 0.0151, r_hip_pitch: 0.3276, r_knee: 0.7458, r_ankle_pitch: 0.3864,
    r_ankle_roll: -0.0295}
- beat: 12
  pose: {head_pan: 0.0031, head_tilt: -0.1503, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.1537, l_elbow: 0.3025, r_shoulder_pitch: -0.0379, r_shoulder_roll: -0.1902, r_elbow: 0.3611, l_hip_yaw: -0.0011,
    l_hip_roll: -0.0653, l_hip_pitch: 0.1916, l_knee: 0.6776, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0469, r_hip_yaw: -0.0036, r_hip_roll: 0.0087, r_hip_pitch: 0.3237, r_knee: 0.7501, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0272}
- beat: 12.125
  pose: {head_pan: 0.0044, head_tilt: -0.1523, l_shoulder_pitch: -0.0212, l_shoulder_roll: 0.1489, l_elbow: 0.2841, r_shoulder_pitch: -0.0424, r_shoulder_roll: -0.1907, r_elbow: 0.3683, l_hip_yaw: -0.0138,
    l_hip_roll: -0.0702, l_hip_pitch: 0.1898, l_knee: 0.6762, l_ankle_pitch: 0.4505, l_ankle_roll: 0.0487, r_hip_yaw: -0.0165, r_hip_roll: 0.0038, r_hip_pitch: 0.3195, r_knee: 0.7534, r_ankle_pitch: 0.398,
    r_ankle_roll: -0.0254}
- beat: 12.25
  pose: {head_pan: 0.0045, head_tilt: -0.1554, l_shoulder_pitch: -0.0294, l_shoulder_roll: 0.1467, l_elbow: 0.2687, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1884, r_elbow: 0.3752, l_hip_yaw: -0.0243,
    l_hip_roll: -0.0727, l_hip_pitch: 0.1885, l_knee: 0.676, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0496, r_hip_yaw: -0.0271, r_hip_roll: 0.0012, r_hip_pitch: 0.3153, r_knee: 0.7551, r_ankle_pitch: 0.4021,
    r_ankle_roll: -0.0244}
- beat: 12.375
  pose: {head_pan: 0.0042, head_tilt: -0.1591, l_shoulder_pitch: -0.0408, l_shoulder_roll: 0.1462, l_elbow: 0.2631, r_shoulder_pitch: -0.0473, r_shoulder_roll: -0.1847, r_elbow: 0.3799, l_hip_yaw: -0.0334,
    l_hip_roll: -0.0738, l_hip_pitch: 0.1881, l_knee: 0.6765, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0499, r_hip_yaw: -0.0363, r_hip_roll: 0.0, r_hip_pitch: 0.3116, r_knee: 0.7556, r_ankle_pitch: 0.405,
    r_ankle_roll: -0.024}
- beat: 12.5
  pose: {head_pan: 0.0039, head_tilt: -0.1625, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1466, l_elbow: 0.2714, r_shoulder_pitch: -0.0464, r_shoulder_roll: -0.1814, r_elbow: 0.3811, l_hip_yaw: -0.0427,
    l_hip_roll: -0.0745, l_hip_pitch: 0.1885, l_knee: 0.6771, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0501, r_hip_yaw: -0.0457, r_hip_roll: -0.0009, r_hip_pitch: 0.3084, r_knee: 0.7555, r_ankle_pitch: 0.4074,
    r_ankle_roll: -0.0236}
- beat: 12.625
  pose: {head_pan: 0.0039, head_tilt: -0.1654, l_shoulder_pitch: -0.0698, l_shoulder_roll: 0.1473, l_elbow: 0.2893, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1804, r_elbow: 0.381, l_hip_yaw: -0.0529,
    l_hip_roll: -0.0758, l_hip_pitch: 0.1893, l_knee: 0.6774, l_ankle_pitch: 0.4475, l_ankle_roll: 0.0505, r_hip_yaw: -0.0559, r_hip_roll: -0.0024, r_hip_pitch: 0.3053, r_knee: 0.7557, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.023}
- beat: 12.75
  pose: {head_pan: 0.004, head_tilt: -0.1679, l_shoulder_pitch: -0.0813, l_shoulder_roll: 0.1481, l_elbow: 0.3064, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.1816, r_elbow: 0.3828, l_hip_yaw: -0.0628,
    l_hip_roll: -0.0776, l_hip_pitch: 0.1897, l_knee: 0.6775, l_ankle_pitch: 0.4464, l_ankle_roll: 0.0511, r_hip_yaw: -0.0658, r_hip_roll: -0.0044, r_hip_pitch: 0.3024, r_knee: 0.7562, r_ankle_pitch: 0.4126,
    r_ankle_roll: -0.0221}
- beat: 12.875
  pose: {head_pan: 0.0039, head_tilt: -0.1696, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.149, l_elbow: 0.3188, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1832, r_elbow: 0.3834, l_hip_yaw: -0.0709,
    l_hip_roll: -0.0793, l_hip_pitch: 0.1901, l_knee: 0.6775, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0517, r_hip_yaw: -0.074, r_hip_roll: -0.0063, r_hip_pitch: 0.3001, r_knee: 0.7568, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0214}
- beat: 13
  pose: {head_pan: 0.0038, head_tilt: -0.1708, l_shoulder_pitch: -0.0944, l_shoulder_roll: 0.1503, l_elbow: 0.3279, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1837, r_elbow: 0.3759, l_hip_yaw: -0.0773,
    l_hip_roll: -0.0805, l_hip_pitch: 0.1908, l_knee: 0.6775, l_ankle_pitch: 0.4442, l_ankle_roll: 0.0521, r_hip_yaw: -0.0804, r_hip_roll: -0.0077, r_hip_pitch: 0.2986, r_knee: 0.7572, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.0208}
- beat: 13.125
  pose: {head_pan: 0.0038, head_tilt: -0.1724, l_shoulder_pitch: -0.0972, l_shoulder_roll: 0.1519, l_elbow: 0.3359, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1828, r_elbow: 0.3574, l_hip_yaw: -0.0829,
    l_hip_roll: -0.0816, l_hip_pitch: 0.1913, l_knee: 0.6775, l_ankle_pitch: 0.4433, l_ankle_roll: 0.0524, r_hip_yaw: -0.086, r_hip_roll: -0.009, r_hip_pitch: 0.2973, r_knee: 0.7575, r_ankle_pitch: 0.4174,
    r_ankle_roll: -0.0203}
- beat: 13.25
  pose: {head_pan: 0.004, head_tilt: -0.1746, l_shoulder_pitch: -0.0978, l_shoulder_roll: 0.1546, l_elbow: 0.3435, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1813, r_elbow: 0.3356, l_hip_yaw: -0.0882,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1912, l_knee: 0.6777, l_ankle_pitch: 0.4427, l_ankle_roll: 0.0526, r_hip_yaw: -0.0914, r_hip_roll: -0.0102, r_hip_pitch: 0.2954, r_knee: 0.7579, r_ankle_pitch: 0.4189,
    r_ankle_roll: -0.0199}
- beat: 13.375
  pose: {head_pan: 0.0042, head_tilt: -0.1766, l_shoulder_pitch: -0.0961, l_shoulder_roll: 0.1585, l_elbow: 0.3499, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.18, r_elbow: 0.3172, l_hip_yaw: -0.0925,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1911, l_knee: 0.678, l_ankle_pitch: 0.4423, l_ankle_roll: 0.0527, r_hip_yaw: -0.0957, r_hip_roll: -0.011, r_hip_pitch: 0.2937, r_knee: 0.7582, r_ankle_pitch: 0.4201,
    r_ankle_roll: -0.0197}
- beat: 13.5
  pose: {head_pan: 0.0042, head_tilt: -0.1777, l_shoulder_pitch: -0.0924, l_shoulder_roll: 0.1627, l_elbow: 0.3535, r_shoulder_pitch: -0.013, r_shoulder_roll: -0.1789, r_elbow: 0.3034, l_hip_yaw: -0.0949,
    l_hip_roll: -0.0833, l_hip_pitch: 0.191, l_knee: 0.6783, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0526, r_hip_yaw: -0.0981, r_hip_roll: -0.0111, r_hip_pitch: 0.2926, r_knee: 0.7583, r_ankle_pitch: 0.4206,
    r_ankle_roll: -0.0197}
- beat: 13.625
  pose: {head_pan: 0.0042, head_tilt: -0.1778, l_shoulder_pitch: -0.0886, l_shoulder_roll: 0.1656, l_elbow: 0.3542, r_shoulder_pitch: -0.0091, r_shoulder_roll: -0.1783, r_elbow: 0.2935, l_hip_yaw: -0.0945,
    l_hip_roll: -0.083, l_hip_pitch: 0.1909, l_knee: 0.6785, l_ankle_pitch: 0.4422, l_ankle_roll: 0.0524, r_hip_yaw: -0.0978, r_hip_roll: -0.0108, r_hip_pitch: 0.2925, r_knee: 0.7582, r_ankle_pitch: 0.4205,
    r_ankle_roll: -0.0199}
- beat: 13.75
  pose: {head_pan: 0.0044, head_tilt: -0.1774, l_shoulder_pitch: -0.0865, l_shoulder_roll: 0.1669, l_elbow: 0.3539, r_shoulder_pitch: -0.0056, r_shoulder_roll: -0.1778, r_elbow: 0.286, l_hip_yaw: -0.0924,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1905, l_knee: 0.6786, l_ankle_pitch: 0.4426, l_ankle_roll: 0.0522, r_hip_yaw: -0.0957, r_hip_roll: -0.0103, r_hip_pitch: 0.2928, r_knee: 0.7582, r_ankle_pitch: 0.42,
    r_ankle_roll: -0.0201}
- beat: 13.875
  pose: {head_pan: 0.0047, head_tilt: -0.1765, l_shoulder_pitch: -0.0855, l_shoulder_roll: 0.1673, l_elbow: 0.3535, r_shoulder_pitch: -0.0027, r_shoulder_roll: -0.1771, r_elbow: 0.2793, l_hip_yaw: -0.0899,
    l_hip_roll: -0.0821, l_hip_pitch: 0.1903, l_knee: 0.6786, l_ankle_pitch: 0.4429, l_ankle_roll: 0.0521, r_hip_yaw: -0.0932, r_hip_roll: -0.0097, r_hip_pitch: 0.2934, r_knee: 0.7581, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0204}
- beat: 14
  pose: {head_pan: 0.0048, head_tilt: -0.1751, l_shoulder_pitch: -0.0844, l_shoulder_roll: 0.1675, l_elbow: 0.3534, r_shoulder_pitch: -0.0001, r_shoulder_roll: -0.1762, r_elbow: 0.2729, l_hip_yaw: -0.0879,
    l_hip_roll: -0.0816, l_hip_pitch: 0.1904, l_knee: 0.6785, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0519, r_hip_yaw: -0.0912, r_hip_roll: -0.0092, r_hip_pitch: 0.2942, r_knee: 0.7578, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0206}
- beat: 14.125
  pose: {head_pan: 0.0049, head_tilt: -0.1738, l_shoulder_pitch: -0.0832, l_shoulder_roll: 0.1679, l_elbow: 0.3533, r_shoulder_pitch: 0.0017, r_shoulder_roll: -0.1752, r_elbow: 0.2679, l_hip_yaw: -0.0861,
    l_hip_roll: -0.0812, l_hip_pitch: 0.1906, l_knee: 0.6785, l_ankle_pitch: 0.4432, l_ankle_roll: 0.0517, r_hip_yaw: -0.0894, r_hip_roll: -0.0087, r_hip_pitch: 0.295, r_knee: 0.7576, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0209}
- beat: 14.25
  pose: {head_pan: 0.0052, head_tilt: -0.1728, l_shoulder_pitch: -0.0823, l_shoulder_roll: 0.1681, l_elbow: 0.3533, r_shoulder_pitch: 0.002, r_shoulder_roll: -0.1744, r_elbow: 0.2656, l_hip_yaw: -0.084,
    l_hip_roll: -0.0809, l_hip_pitch: 0.1903, l_knee: 0.6784, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0516, r_hip_yaw: -0.0873, r_hip_roll: -0.0083, r_hip_pitch: 0.2955, r_knee: 0.7576, r_ankle_pitch: 0.4177,
    r_ankle_roll: -0.0211}
- beat: 14.375
  pose: {head_pan: 0.0058, head_tilt: -0.1719, l_shoulder_pitch: -0.082, l_shoulder_roll: 0.1678, l_elbow: 0.3527, r_shoulder_pitch: 0.0005, r_shoulder_roll: -0.1737, r_elbow: 0.2655, l_hip_yaw: -0.0817,
    l_hip_roll: -0.0808, l_hip_pitch: 0.1897, l_knee: 0.6782, l_ankle_pitch: 0.4439, l_ankle_roll: 0.0516, r_hip_yaw: -0.0849, r_hip_roll: -0.0081, r_hip_pitch: 0.2959, r_knee: 0.7579, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0212}
- beat: 14.5
  pose: {head_pan: 0.0065, head_tilt: -0.1709, l_shoulder_pitch: -0.0821, l_shoulder_roll: 0.1669, l_elbow: 0.3518, r_shoulder_pitch: -0.0027, r_shoulder_roll: -0.1732, r_elbow: 0.266, l_hip_yaw: -0.0794,
    l_hip_roll: -0.081, l_hip_pitch: 0.1885, l_knee: 0.678, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0516, r_hip_yaw: -0.0826, r_hip_roll: -0.0083, r_hip_pitch: 0.2959, r_knee: 0.7584, r_ankle_pitch: 0.4176,
    r_ankle_roll: -0.0212}
- beat: 14.625
  pose: {head_pan: 0.0072, head_tilt: -0.17, l_shoulder_pitch: -0.0832, l_shoulder_roll: 0.1653, l_elbow: 0.3514, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.1724, r_elbow: 0.2656, l_hip_yaw: -0.0773,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1866, l_knee: 0.6778, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0518, r_hip_yaw: -0.0806, r_hip_roll: -0.0086, r_hip_pitch: 0.2953, r_knee: 0.7593, r_ankle_pitch: 0.4183,
    r_ankle_roll: -0.0211}
- beat: 14.75
  pose: {head_pan: 0.0075, head_tilt: -0.1698, l_shoulder_pitch: -0.0854, l_shoulder_roll: 0.163, l_elbow: 0.3521, r_shoulder_pitch: -0.0129, r_shoulder_roll: -0.1711, r_elbow: 0.2637, l_hip_yaw: -0.0752,
    l_hip_roll: -0.0817, l_hip_pitch: 0.1842, l_knee: 0.6778, l_ankle_pitch: 0.4465, l_ankle_roll: 0.0519, r_hip_yaw: -0.0786, r_hip_roll: -0.0089, r_hip_pitch: 0.2941, r_knee: 0.7602, r_ankle_pitch: 0.4192,
    r_ankle_roll: -0.021}
- beat: 14.875
  pose: {head_pan: 0.0074, head_tilt: -0.1701, l_shoulder_pitch: -0.0873, l_shoulder_roll: 0.1601, l_elbow: 0.3522, r_shoulder_pitch: -0.0183, r_shoulder_roll: -0.1699, r_elbow: 0.2617, l_hip_yaw: -0.0729,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1818, l_knee: 0.6781, l_ankle_pitch: 0.4479, l_ankle_roll: 0.052, r_hip_yaw: -0.0764, r_hip_roll: -0.0086, r_hip_pitch: 0.2926, r_knee: 0.7608, r_ankle_pitch: 0.42,
    r_ankle_roll: -0.0211}
- beat: 15
  pose: {head_pan: 0.0069, head_tilt: -0.1706, l_shoulder_pitch: -0.087, l_shoulder_roll: 0.1568, l_elbow: 0.3492, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1695, r_elbow: 0.2608, l_hip_yaw: -0.07,
    l_hip_roll: -0.0808, l_hip_pitch: 0.1799, l_knee: 0.6787, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0518, r_hip_yaw: -0.0736, r_hip_roll: -0.0078, r_hip_pitch: 0.2914, r_knee: 0.7609, r_ankle_pitch: 0.4202,
    r_ankle_roll: -0.0213}
- beat: 15.125
  pose: {head_pan: 0.0063, head_tilt: -0.1707, l_shoulder_pitch: -0.0832, l_shoulder_roll: 0.1538, l_elbow: 0.3416, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1703, r_elbow: 0.2616, l_hip_yaw: -0.0663,
    l_hip_roll: -0.0795, l_hip_pitch: 0.1785, l_knee: 0.6794, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0515, r_hip_yaw: -0.07, r_hip_roll: -0.0064, r_hip_pitch: 0.2908, r_knee: 0.7605, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0218}
- beat: 15.25
  pose: {head_pan: 0.006, head_tilt: -0.1708, l_shoulder_pitch: -0.0776, l_shoulder_roll: 0.151, l_elbow: 0.3316, r_shoulder_pitch: -0.0257, r_shoulder_roll: -0.1716, r_elbow: 0.2636, l_hip_yaw: -0.0619,
    l_hip_roll: -0.0778, l_hip_pitch: 0.1776, l_knee: 0.6802, l_ankle_pitch: 0.452, l_ankle_roll: 0.051, r_hip_yaw: -0.0656, r_hip_roll: -0.0046, r_hip_pitch: 0.2909, r_knee: 0.7598, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0223}
- beat: 15.375
  pose: {head_pan: 0.006, head_tilt: -0.1709, l_shoulder_pitch: -0.0717, l_shoulder_roll: 0.148, l_elbow: 0.3218, r_shoulder_pitch: -0.0244, r_shoulder_roll: -0.1726, r_elbow: 0.2661, l_hip_yaw: -0.0568,
    l_hip_roll: -0.076, l_hip_pitch: 0.1772, l_knee: 0.6808, l_ankle_pitch: 0.4532, l_ankle_roll: 0.0505, r_hip_yaw: -0.0605, r_hip_roll: -0.0026, r_hip_pitch: 0.2915, r_knee: 0.759, r_ankle_pitch: 0.4171,
    r_ankle_roll: -0.023}
- beat: 15.5
  pose: {head_pan: 0.0064, head_tilt: -0.1712, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.145, l_elbow: 0.313, r_shoulder_pitch: -0.0219, r_shoulder_roll: -0.1727, r_elbow: 0.2681, l_hip_yaw: -0.0509,
    l_hip_roll: -0.0741, l_hip_pitch: 0.1769, l_knee: 0.6814, l_ankle_pitch: 0.4542, l_ankle_roll: 0.05, r_hip_yaw: -0.0546, r_hip_roll: -0.0006, r_hip_pitch: 0.2927, r_knee: 0.7581, r_ankle_pitch: 0.4153,
    r_ankle_roll: -0.0237}
- beat: 15.625
  pose: {head_pan: 0.0072, head_tilt: -0.1718, l_shoulder_pitch: -0.0588, l_shoulder_roll: 0.1427, l_elbow: 0.3052, r_shoulder_pitch: -0.0192, r_shoulder_roll: -0.1711, r_elbow: 0.2688, l_hip_yaw: -0.0441,
    l_hip_roll: -0.072, l_hip_pitch: 0.1762, l_knee: 0.682, l_ankle_pitch: 0.4555, l_ankle_roll: 0.0493, r_hip_yaw: -0.0478, r_hip_roll: 0.0017, r_hip_pitch: 0.2939, r_knee: 0.7573, r_ankle_pitch: 0.4134,
    r_ankle_roll: -0.0245}
- beat: 15.75
  pose: {head_pan: 0.008, head_tilt: -0.1725, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.1409, l_elbow: 0.2988, r_shoulder_pitch: -0.0177, r_shoulder_roll: -0.1675, r_elbow: 0.2692, l_hip_yaw: -0.0372,
    l_hip_roll: -0.0696, l_hip_pitch: 0.1751, l_knee: 0.6828, l_ankle_pitch: 0.4572, l_ankle_roll: 0.0484, r_hip_yaw: -0.0409, r_hip_roll: 0.0042, r_hip_pitch: 0.2945, r_knee: 0.7565, r_ankle_pitch: 0.4117,
    r_ankle_roll: -0.0255}
- beat: 15.875
  pose: {head_pan: 0.0087, head_tilt: -0.1727, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.1388, l_elbow: 0.295, r_shoulder_pitch: -0.0184, r_shoulder_roll: -0.1631, r_elbow: 0.2702, l_hip_yaw: -0.0306,
    l_hip_roll: -0.0672, l_hip_pitch: 0.1739, l_knee: 0.6836, l_ankle_pitch: 0.4589, l_ankle_roll: 0.0476, r_hip_yaw: -0.0344, r_hip_roll: 0.0067, r_hip_pitch: 0.2948, r_knee: 0.7557, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0265}
- beat: 16
  pose: {head_pan: 0.009, head_tilt: -0.1718, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.1364, l_elbow: 0.2941, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1594, r_elbow: 0.2721, l_hip_yaw: -0.0244,
    l_hip_roll: -0.0649, l_hip_pitch: 0.1731, l_knee: 0.6843, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0467, r_hip_yaw: -0.0282, r_hip_roll: 0.0092, r_hip_pitch: 0.2955, r_knee: 0.7547, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0274}
