# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_093_096
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 93-96, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0273, head_tilt: -0.1318, l_shoulder_pitch: 0.741, l_shoulder_roll: 0.0278, l_elbow: 1.7252, r_shoulder_pitch: 0.6596, r_shoulder_roll: -0.1947, r_elbow: 2.0265, l_hip_yaw: -0.0219,
    l_hip_roll: 0.0682, l_hip_pitch: 0.5013, l_knee: 0.6937, l_ankle_pitch: 0.2186, l_ankle_roll: -0.0601, r_hip_yaw: -0.025, r_hip_roll: -0.0487, r_hip_pitch: 0.2361, r_knee: 0.6788, r_ankle_pitch: 0.4688,
    r_ankle_roll: 0.0569}
- beat: 0.125
  pose: {head_pan: -0.0302, head_tilt: -0.1383, l_shoulder_pitch: 0.7264, l_shoulder_roll: 0.0554, l_elbow: 1.7587, r_shoulder_pitch: 0.7705, r_shoulder_roll: -0.1712, r_elbow: 1.9399, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0631, l_hip_pitch: 0.4945, l_knee: 0.6927, l_ankle_pitch: 0.2198, l_ankle_roll: -0.0588, r_hip_yaw: -0.0207, r_hip_roll: -0.0539, r_hip_pitch: 0.2334, r_knee: 0.683, r_ankle_pitch: 0.4712,
    r_ankle_roll: 0.0582}
- beat: 0.25
  pose: {head_pan: -0.0337, head_tilt: -0.1452, l_shoulder_pitch: 0.7038, l_shoulder_roll: 0.0842, l_elbow: 1.803, r_shoulder_pitch: 0.8937, r_shoulder_roll: -0.1271, r_elbow: 1.8306, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0571, l_hip_pitch: 0.4886, l_knee: 0.6906, l_ankle_pitch: 0.219, l_ankle_roll: -0.0578, r_hip_yaw: -0.0257, r_hip_roll: -0.06, r_hip_pitch: 0.2292, r_knee: 0.6881, r_ankle_pitch: 0.4759,
    r_ankle_roll: 0.0594}
- beat: 0.375
  pose: {head_pan: -0.0388, head_tilt: -0.1503, l_shoulder_pitch: 0.676, l_shoulder_roll: 0.1118, l_elbow: 1.8556, r_shoulder_pitch: 1.0207, r_shoulder_roll: -0.0579, r_elbow: 1.7079, l_hip_yaw: -0.0401,
    l_hip_roll: 0.0522, l_hip_pitch: 0.4851, l_knee: 0.6878, l_ankle_pitch: 0.2158, l_ankle_roll: -0.0577, r_hip_yaw: -0.0416, r_hip_roll: -0.0652, r_hip_pitch: 0.2238, r_knee: 0.6932, r_ankle_pitch: 0.4825,
    r_ankle_roll: 0.0598}
- beat: 0.5
  pose: {head_pan: -0.0453, head_tilt: -0.1533, l_shoulder_pitch: 0.649, l_shoulder_roll: 0.1384, l_elbow: 1.9067, r_shoulder_pitch: 1.147, r_shoulder_roll: 0.0269, r_elbow: 1.5814, l_hip_yaw: -0.0631,
    l_hip_roll: 0.0499, l_hip_pitch: 0.4843, l_knee: 0.6851, l_ankle_pitch: 0.2114, l_ankle_roll: -0.059, r_hip_yaw: -0.0644, r_hip_roll: -0.0681, r_hip_pitch: 0.218, r_knee: 0.6971, r_ankle_pitch: 0.4896,
    r_ankle_roll: 0.059}
- beat: 0.625
  pose: {head_pan: -0.0531, head_tilt: -0.1541, l_shoulder_pitch: 0.6252, l_shoulder_roll: 0.1631, l_elbow: 1.9474, r_shoulder_pitch: 1.2651, r_shoulder_roll: 0.1113, r_elbow: 1.4547, l_hip_yaw: -0.0894,
    l_hip_roll: 0.0512, l_hip_pitch: 0.4867, l_knee: 0.6831, l_ankle_pitch: 0.2061, l_ankle_roll: -0.0618, r_hip_yaw: -0.0905, r_hip_roll: -0.0676, r_hip_pitch: 0.213, r_knee: 0.699, r_ankle_pitch: 0.4958,
    r_ankle_roll: 0.057}
- beat: 0.75
  pose: {head_pan: -0.0615, head_tilt: -0.1543, l_shoulder_pitch: 0.6036, l_shoulder_roll: 0.1833, l_elbow: 1.9764, r_shoulder_pitch: 1.3614, r_shoulder_roll: 0.1719, r_elbow: 1.3319, l_hip_yaw: -0.1159,
    l_hip_roll: 0.0551, l_hip_pitch: 0.4912, l_knee: 0.6819, l_ankle_pitch: 0.2008, l_ankle_roll: -0.0653, r_hip_yaw: -0.1172, r_hip_roll: -0.0648, r_hip_pitch: 0.2087, r_knee: 0.6993, r_ankle_pitch: 0.5007,
    r_ankle_roll: 0.0546}
- beat: 0.875
  pose: {head_pan: -0.0699, head_tilt: -0.1558, l_shoulder_pitch: 0.5849, l_shoulder_roll: 0.1959, l_elbow: 1.9913, r_shoulder_pitch: 1.4149, r_shoulder_roll: 0.1941, r_elbow: 1.2267, l_hip_yaw: -0.1425,
    l_hip_roll: 0.0612, l_hip_pitch: 0.4974, l_knee: 0.682, l_ankle_pitch: 0.1957, l_ankle_roll: -0.0689, r_hip_yaw: -0.1438, r_hip_roll: -0.0599, r_hip_pitch: 0.2045, r_knee: 0.6977, r_ankle_pitch: 0.5043,
    r_ankle_roll: 0.0522}
- beat: 1
  pose: {head_pan: -0.0771, head_tilt: -0.1591, l_shoulder_pitch: 0.568, l_shoulder_roll: 0.2032, l_elbow: 1.9978, r_shoulder_pitch: 1.4385, r_shoulder_roll: 0.1995, r_elbow: 1.147, l_hip_yaw: -0.1684,
    l_hip_roll: 0.0681, l_hip_pitch: 0.5039, l_knee: 0.6828, l_ankle_pitch: 0.191, l_ankle_roll: -0.0726, r_hip_yaw: -0.1699, r_hip_roll: -0.0546, r_hip_pitch: 0.2002, r_knee: 0.6955, r_ankle_pitch: 0.5074,
    r_ankle_roll: 0.0501}
- beat: 1.125
  pose: {head_pan: -0.0817, head_tilt: -0.164, l_shoulder_pitch: 0.5517, l_shoulder_roll: 0.2053, l_elbow: 1.9986, r_shoulder_pitch: 1.4417, r_shoulder_roll: 0.2, r_elbow: 1.0973, l_hip_yaw: -0.1915, l_hip_roll: 0.0743,
    l_hip_pitch: 0.5094, l_knee: 0.6837, l_ankle_pitch: 0.1871, l_ankle_roll: -0.0758, r_hip_yaw: -0.1931, r_hip_roll: -0.0499, r_hip_pitch: 0.196, r_knee: 0.6934, r_ankle_pitch: 0.5102, r_ankle_roll: 0.0484}
- beat: 1.25
  pose: {head_pan: -0.0842, head_tilt: -0.1694, l_shoulder_pitch: 0.5361, l_shoulder_roll: 0.2021, l_elbow: 1.9973, r_shoulder_pitch: 1.4367, r_shoulder_roll: 0.2, r_elbow: 1.066, l_hip_yaw: -0.2104, l_hip_roll: 0.0795,
    l_hip_pitch: 0.5137, l_knee: 0.6849, l_ankle_pitch: 0.1843, l_ankle_roll: -0.0784, r_hip_yaw: -0.2121, r_hip_roll: -0.0461, r_hip_pitch: 0.1919, r_knee: 0.6914, r_ankle_pitch: 0.5125, r_ankle_roll: 0.0472}
- beat: 1.375
  pose: {head_pan: -0.0854, head_tilt: -0.1738, l_shoulder_pitch: 0.5235, l_shoulder_roll: 0.1921, l_elbow: 1.9951, r_shoulder_pitch: 1.4292, r_shoulder_roll: 0.2, r_elbow: 1.0502, l_hip_yaw: -0.2231, l_hip_roll: 0.0841,
    l_hip_pitch: 0.5165, l_knee: 0.6868, l_ankle_pitch: 0.1831, l_ankle_roll: -0.0805, r_hip_yaw: -0.2247, r_hip_roll: -0.0425, r_hip_pitch: 0.1883, r_knee: 0.6894, r_ankle_pitch: 0.5138, r_ankle_roll: 0.0461}
- beat: 1.5
  pose: {head_pan: -0.0862, head_tilt: -0.1763, l_shoulder_pitch: 0.5145, l_shoulder_roll: 0.1783, l_elbow: 1.9924, r_shoulder_pitch: 1.4231, r_shoulder_roll: 0.2, r_elbow: 1.0427, l_hip_yaw: -0.2303, l_hip_roll: 0.0883,
    l_hip_pitch: 0.5184, l_knee: 0.6889, l_ankle_pitch: 0.183, l_ankle_roll: -0.0822, r_hip_yaw: -0.2319, r_hip_roll: -0.0389, r_hip_pitch: 0.1856, r_knee: 0.6873, r_ankle_pitch: 0.5142, r_ankle_roll: 0.0451}
- beat: 1.625
  pose: {head_pan: -0.0865, head_tilt: -0.1769, l_shoulder_pitch: 0.5096, l_shoulder_roll: 0.1664, l_elbow: 1.9888, r_shoulder_pitch: 1.4199, r_shoulder_roll: 0.2, r_elbow: 1.0379, l_hip_yaw: -0.2331, l_hip_roll: 0.0915,
    l_hip_pitch: 0.5197, l_knee: 0.6905, l_ankle_pitch: 0.1832, l_ankle_roll: -0.0833, r_hip_yaw: -0.2347, r_hip_roll: -0.036, r_hip_pitch: 0.1843, r_knee: 0.6857, r_ankle_pitch: 0.5138, r_ankle_roll: 0.0442}
- beat: 1.75
  pose: {head_pan: -0.0862, head_tilt: -0.1769, l_shoulder_pitch: 0.5082, l_shoulder_roll: 0.16, l_elbow: 1.9852, r_shoulder_pitch: 1.4192, r_shoulder_roll: 0.2, r_elbow: 1.0339, l_hip_yaw: -0.2328, l_hip_roll: 0.0936,
    l_hip_pitch: 0.5204, l_knee: 0.6914, l_ankle_pitch: 0.1836, l_ankle_roll: -0.084, r_hip_yaw: -0.2344, r_hip_roll: -0.0339, r_hip_pitch: 0.1842, r_knee: 0.6847, r_ankle_pitch: 0.5131, r_ankle_roll: 0.0435}
- beat: 1.875
  pose: {head_pan: -0.0859, head_tilt: -0.1775, l_shoulder_pitch: 0.5095, l_shoulder_roll: 0.1585, l_elbow: 1.9836, r_shoulder_pitch: 1.4206, r_shoulder_roll: 0.2, r_elbow: 1.0318, l_hip_yaw: -0.2298, l_hip_roll: 0.0949,
    l_hip_pitch: 0.5205, l_knee: 0.6921, l_ankle_pitch: 0.1843, l_ankle_roll: -0.0843, r_hip_yaw: -0.2314, r_hip_roll: -0.0323, r_hip_pitch: 0.1846, r_knee: 0.6841, r_ankle_pitch: 0.5121, r_ankle_roll: 0.0429}
- beat: 2
  pose: {head_pan: -0.0856, head_tilt: -0.1787, l_shoulder_pitch: 0.5132, l_shoulder_roll: 0.1584, l_elbow: 1.9848, r_shoulder_pitch: 1.4235, r_shoulder_roll: 0.2, r_elbow: 1.032, l_hip_yaw: -0.2248, l_hip_roll: 0.0961,
    l_hip_pitch: 0.52, l_knee: 0.6931, l_ankle_pitch: 0.1856, l_ankle_roll: -0.0845, r_hip_yaw: -0.2263, r_hip_roll: -0.0308, r_hip_pitch: 0.185, r_knee: 0.6833, r_ankle_pitch: 0.5108, r_ankle_roll: 0.0423}
- beat: 2.125
  pose: {head_pan: -0.0854, head_tilt: -0.1799, l_shoulder_pitch: 0.518, l_shoulder_roll: 0.1582, l_elbow: 1.9875, r_shoulder_pitch: 1.4276, r_shoulder_roll: 0.2, r_elbow: 1.0331, l_hip_yaw: -0.2191, l_hip_roll: 0.0974,
    l_hip_pitch: 0.5193, l_knee: 0.6945, l_ankle_pitch: 0.1874, l_ankle_roll: -0.0847, r_hip_yaw: -0.2207, r_hip_roll: -0.029, r_hip_pitch: 0.1851, r_knee: 0.6825, r_ankle_pitch: 0.5094, r_ankle_roll: 0.0416}
- beat: 2.25
  pose: {head_pan: -0.0852, head_tilt: -0.1805, l_shoulder_pitch: 0.5228, l_shoulder_roll: 0.1588, l_elbow: 1.9902, r_shoulder_pitch: 1.4319, r_shoulder_roll: 0.2, r_elbow: 1.0342, l_hip_yaw: -0.2141, l_hip_roll: 0.0989,
    l_hip_pitch: 0.5188, l_knee: 0.6957, l_ankle_pitch: 0.1889, l_ankle_roll: -0.085, r_hip_yaw: -0.2156, r_hip_roll: -0.0271, r_hip_pitch: 0.1854, r_knee: 0.6816, r_ankle_pitch: 0.5081, r_ankle_roll: 0.0409}
- beat: 2.375
  pose: {head_pan: -0.0849, head_tilt: -0.1804, l_shoulder_pitch: 0.5262, l_shoulder_roll: 0.161, l_elbow: 1.9916, r_shoulder_pitch: 1.4351, r_shoulder_roll: 0.2, r_elbow: 1.0342, l_hip_yaw: -0.2099, l_hip_roll: 0.1001,
    l_hip_pitch: 0.5188, l_knee: 0.6964, l_ankle_pitch: 0.1897, l_ankle_roll: -0.0853, r_hip_yaw: -0.2114, r_hip_roll: -0.0255, r_hip_pitch: 0.1862, r_knee: 0.681, r_ankle_pitch: 0.5069, r_ankle_roll: 0.0403}
- beat: 2.5
  pose: {head_pan: -0.0844, head_tilt: -0.18, l_shoulder_pitch: 0.5283, l_shoulder_roll: 0.1642, l_elbow: 1.9911, r_shoulder_pitch: 1.4368, r_shoulder_roll: 0.2, r_elbow: 1.0327, l_hip_yaw: -0.2065, l_hip_roll: 0.101,
    l_hip_pitch: 0.5193, l_knee: 0.6962, l_ankle_pitch: 0.1898, l_ankle_roll: -0.0855, r_hip_yaw: -0.2081, r_hip_roll: -0.0244, r_hip_pitch: 0.1878, r_knee: 0.6807, r_ankle_pitch: 0.5057, r_ankle_roll: 0.0399}
- beat: 2.625
  pose: {head_pan: -0.084, head_tilt: -0.1798, l_shoulder_pitch: 0.5303, l_shoulder_roll: 0.1668, l_elbow: 1.9892, r_shoulder_pitch: 1.4377, r_shoulder_roll: 0.2, r_elbow: 1.0301, l_hip_yaw: -0.2033, l_hip_roll: 0.1015,
    l_hip_pitch: 0.5201, l_knee: 0.6954, l_ankle_pitch: 0.1893, l_ankle_roll: -0.0856, r_hip_yaw: -0.205, r_hip_roll: -0.0237, r_hip_pitch: 0.1902, r_knee: 0.6807, r_ankle_pitch: 0.5045, r_ankle_roll: 0.0395}
- beat: 2.75
  pose: {head_pan: -0.0838, head_tilt: -0.18, l_shoulder_pitch: 0.5324, l_shoulder_roll: 0.1679, l_elbow: 1.9861, r_shoulder_pitch: 1.4383, r_shoulder_roll: 0.2, r_elbow: 1.0268, l_hip_yaw: -0.1996, l_hip_roll: 0.1017,
    l_hip_pitch: 0.5211, l_knee: 0.6942, l_ankle_pitch: 0.1885, l_ankle_roll: -0.0856, r_hip_yaw: -0.2015, r_hip_roll: -0.0232, r_hip_pitch: 0.1931, r_knee: 0.681, r_ankle_pitch: 0.5032, r_ankle_roll: 0.0393}
- beat: 2.875
  pose: {head_pan: -0.0838, head_tilt: -0.1803, l_shoulder_pitch: 0.5342, l_shoulder_roll: 0.1682, l_elbow: 1.982, r_shoulder_pitch: 1.4386, r_shoulder_roll: 0.2, r_elbow: 1.0228, l_hip_yaw: -0.1954, l_hip_roll: 0.1018,
    l_hip_pitch: 0.522, l_knee: 0.6929, l_ankle_pitch: 0.1877, l_ankle_roll: -0.0855, r_hip_yaw: -0.1975, r_hip_roll: -0.0227, r_hip_pitch: 0.1963, r_knee: 0.6812, r_ankle_pitch: 0.5017, r_ankle_roll: 0.0391}
- beat: 3
  pose: {head_pan: -0.0839, head_tilt: -0.1804, l_shoulder_pitch: 0.5352, l_shoulder_roll: 0.1684, l_elbow: 1.9777, r_shoulder_pitch: 1.4382, r_shoulder_roll: 0.2, r_elbow: 1.0187, l_hip_yaw: -0.1904, l_hip_roll: 0.1024,
    l_hip_pitch: 0.523, l_knee: 0.692, l_ankle_pitch: 0.1873, l_ankle_roll: -0.0855, r_hip_yaw: -0.1927, r_hip_roll: -0.0218, r_hip_pitch: 0.1994, r_knee: 0.6812, r_ankle_pitch: 0.4999, r_ankle_roll: 0.0387}
- beat: 3.125
  pose: {head_pan: -0.0838, head_tilt: -0.1803, l_shoulder_pitch: 0.5351, l_shoulder_roll: 0.1684, l_elbow: 1.974, r_shoulder_pitch: 1.4371, r_shoulder_roll: 0.2, r_elbow: 1.0153, l_hip_yaw: -0.1852, l_hip_roll: 0.1034,
    l_hip_pitch: 0.524, l_knee: 0.6914, l_ankle_pitch: 0.187, l_ankle_roll: -0.0856, r_hip_yaw: -0.1876, r_hip_roll: -0.0204, r_hip_pitch: 0.2024, r_knee: 0.6809, r_ankle_pitch: 0.498, r_ankle_roll: 0.0382}
- beat: 3.25
  pose: {head_pan: -0.0836, head_tilt: -0.1803, l_shoulder_pitch: 0.5339, l_shoulder_roll: 0.1677, l_elbow: 1.9721, r_shoulder_pitch: 1.4358, r_shoulder_roll: 0.2, r_elbow: 1.0131, l_hip_yaw: -0.1802, l_hip_roll: 0.1045,
    l_hip_pitch: 0.525, l_knee: 0.691, l_ankle_pitch: 0.1869, l_ankle_roll: -0.0858, r_hip_yaw: -0.1828, r_hip_roll: -0.0189, r_hip_pitch: 0.2051, r_knee: 0.6805, r_ankle_pitch: 0.4961, r_ankle_roll: 0.0377}
- beat: 3.375
  pose: {head_pan: -0.0833, head_tilt: -0.1808, l_shoulder_pitch: 0.5324, l_shoulder_roll: 0.1666, l_elbow: 1.972, r_shoulder_pitch: 1.4348, r_shoulder_roll: 0.2, r_elbow: 1.0123, l_hip_yaw: -0.1758, l_hip_roll: 0.1055,
    l_hip_pitch: 0.5258, l_knee: 0.6908, l_ankle_pitch: 0.1869, l_ankle_roll: -0.086, r_hip_yaw: -0.1785, r_hip_roll: -0.0177, r_hip_pitch: 0.2074, r_knee: 0.6801, r_ankle_pitch: 0.4945, r_ankle_roll: 0.0372}
- beat: 3.5
  pose: {head_pan: -0.0831, head_tilt: -0.1819, l_shoulder_pitch: 0.5316, l_shoulder_roll: 0.1665, l_elbow: 1.9733, r_shoulder_pitch: 1.4348, r_shoulder_roll: 0.2, r_elbow: 1.0131, l_hip_yaw: -0.1725, l_hip_roll: 0.1062,
    l_hip_pitch: 0.5263, l_knee: 0.6907, l_ankle_pitch: 0.187, l_ankle_roll: -0.0861, r_hip_yaw: -0.1753, r_hip_roll: -0.0168, r_hip_pitch: 0.2089, r_knee: 0.6797, r_ankle_pitch: 0.4934, r_ankle_roll: 0.0369}
- beat: 3.625
  pose: {head_pan: -0.0831, head_tilt: -0.1833, l_shoulder_pitch: 0.5322, l_shoulder_roll: 0.1674, l_elbow: 1.9745, r_shoulder_pitch: 1.436, r_shoulder_roll: 0.2, r_elbow: 1.0141, l_hip_yaw: -0.1706, l_hip_roll: 0.1067,
    l_hip_pitch: 0.5265, l_knee: 0.6908, l_ankle_pitch: 0.1872, l_ankle_roll: -0.0862, r_hip_yaw: -0.1734, r_hip_roll: -0.0161, r_hip_pitch: 0.2096, r_knee: 0.6795, r_ankle_pitch: 0.4927, r_ankle_roll: 0.0366}
- beat: 3.75
  pose: {head_pan: -0.0832, head_tilt: -0.1848, l_shoulder_pitch: 0.5346, l_shoulder_roll: 0.169, l_elbow: 1.9749, r_shoulder_pitch: 1.4386, r_shoulder_roll: 0.2, r_elbow: 1.0144, l_hip_yaw: -0.1702, l_hip_roll: 0.1071,
    l_hip_pitch: 0.5266, l_knee: 0.6909, l_ankle_pitch: 0.1874, l_ankle_roll: -0.0864, r_hip_yaw: -0.1731, r_hip_roll: -0.0158, r_hip_pitch: 0.2096, r_knee: 0.6793, r_ankle_pitch: 0.4926, r_ankle_roll: 0.0365}
- beat: 3.875
  pose: {head_pan: -0.0831, head_tilt: -0.1866, l_shoulder_pitch: 0.5374, l_shoulder_roll: 0.1708, l_elbow: 1.9755, r_shoulder_pitch: 1.4423, r_shoulder_roll: 0.2, r_elbow: 1.0142, l_hip_yaw: -0.1711, l_hip_roll: 0.1073,
    l_hip_pitch: 0.5266, l_knee: 0.6911, l_ankle_pitch: 0.1873, l_ankle_roll: -0.0865, r_hip_yaw: -0.1739, r_hip_roll: -0.0156, r_hip_pitch: 0.2092, r_knee: 0.6793, r_ankle_pitch: 0.4928, r_ankle_roll: 0.0364}
- beat: 4
  pose: {head_pan: -0.0826, head_tilt: -0.1892, l_shoulder_pitch: 0.5393, l_shoulder_roll: 0.173, l_elbow: 1.977, r_shoulder_pitch: 1.4461, r_shoulder_roll: 0.2, r_elbow: 1.0144, l_hip_yaw: -0.1727, l_hip_roll: 0.1071,
    l_hip_pitch: 0.5265, l_knee: 0.691, l_ankle_pitch: 0.1872, l_ankle_roll: -0.0865, r_hip_yaw: -0.1754, r_hip_roll: -0.0159, r_hip_pitch: 0.2087, r_knee: 0.6794, r_ankle_pitch: 0.4932, r_ankle_roll: 0.0365}
- beat: 4.125
  pose: {head_pan: -0.0818, head_tilt: -0.1921, l_shoulder_pitch: 0.5397, l_shoulder_roll: 0.1757, l_elbow: 1.9791, r_shoulder_pitch: 1.449, r_shoulder_roll: 0.2, r_elbow: 1.0152, l_hip_yaw: -0.1745, l_hip_roll: 0.1065,
    l_hip_pitch: 0.5262, l_knee: 0.6909, l_ankle_pitch: 0.187, l_ankle_roll: -0.0864, r_hip_yaw: -0.1772, r_hip_roll: -0.0166, r_hip_pitch: 0.208, r_knee: 0.6797, r_ankle_pitch: 0.4939, r_ankle_roll: 0.0367}
- beat: 4.25
  pose: {head_pan: -0.0813, head_tilt: -0.1948, l_shoulder_pitch: 0.5381, l_shoulder_roll: 0.178, l_elbow: 1.9807, r_shoulder_pitch: 1.4498, r_shoulder_roll: 0.2, r_elbow: 1.0157, l_hip_yaw: -0.1765, l_hip_roll: 0.1052,
    l_hip_pitch: 0.5255, l_knee: 0.6907, l_ankle_pitch: 0.1869, l_ankle_roll: -0.0861, r_hip_yaw: -0.1792, r_hip_roll: -0.018, r_hip_pitch: 0.207, r_knee: 0.6803, r_ankle_pitch: 0.4949, r_ankle_roll: 0.0372}
- beat: 4.375
  pose: {head_pan: -0.0812, head_tilt: -0.1966, l_shoulder_pitch: 0.5346, l_shoulder_roll: 0.1781, l_elbow: 1.9809, r_shoulder_pitch: 1.448, r_shoulder_roll: 0.2, r_elbow: 1.015, l_hip_yaw: -0.1784, l_hip_roll: 0.1029,
    l_hip_pitch: 0.5242, l_knee: 0.6902, l_ankle_pitch: 0.1869, l_ankle_roll: -0.0853, r_hip_yaw: -0.181, r_hip_roll: -0.0204, r_hip_pitch: 0.2058, r_knee: 0.6813, r_ankle_pitch: 0.4963, r_ankle_roll: 0.0381}
- beat: 4.5
  pose: {head_pan: -0.0815, head_tilt: -0.1974, l_shoulder_pitch: 0.5295, l_shoulder_roll: 0.1749, l_elbow: 1.9801, r_shoulder_pitch: 1.4442, r_shoulder_roll: 0.2, r_elbow: 1.0136, l_hip_yaw: -0.18, l_hip_roll: 0.0989,
    l_hip_pitch: 0.5225, l_knee: 0.689, l_ankle_pitch: 0.1865, l_ankle_roll: -0.0839, r_hip_yaw: -0.1825, r_hip_roll: -0.0245, r_hip_pitch: 0.2051, r_knee: 0.6831, r_ankle_pitch: 0.4979, r_ankle_roll: 0.0395}
- beat: 4.625
  pose: {head_pan: -0.0816, head_tilt: -0.1972, l_shoulder_pitch: 0.5232, l_shoulder_roll: 0.1695, l_elbow: 1.9791, r_shoulder_pitch: 1.4394, r_shoulder_roll: 0.2, r_elbow: 1.0128, l_hip_yaw: -0.1807, l_hip_roll: 0.0926,
    l_hip_pitch: 0.5207, l_knee: 0.686, l_ankle_pitch: 0.1851, l_ankle_roll: -0.0816, r_hip_yaw: -0.1831, r_hip_roll: -0.0308, r_hip_pitch: 0.2062, r_knee: 0.6861, r_ankle_pitch: 0.4998, r_ankle_roll: 0.0418}
- beat: 4.75
  pose: {head_pan: -0.0815, head_tilt: -0.1961, l_shoulder_pitch: 0.5178, l_shoulder_roll: 0.1644, l_elbow: 1.9784, r_shoulder_pitch: 1.4358, r_shoulder_roll: 0.2, r_elbow: 1.0125, l_hip_yaw: -0.1802, l_hip_roll: 0.0842,
    l_hip_pitch: 0.5193, l_knee: 0.681, l_ankle_pitch: 0.1825, l_ankle_roll: -0.0785, r_hip_yaw: -0.1827, r_hip_roll: -0.0392, r_hip_pitch: 0.2096, r_knee: 0.6905, r_ankle_pitch: 0.5015, r_ankle_roll: 0.0448}
- beat: 4.875
  pose: {head_pan: -0.0811, head_tilt: -0.1946, l_shoulder_pitch: 0.5165, l_shoulder_roll: 0.1607, l_elbow: 1.9783, r_shoulder_pitch: 1.4357, r_shoulder_roll: 0.2, r_elbow: 1.0121, l_hip_yaw: -0.1782, l_hip_roll: 0.0742,
    l_hip_pitch: 0.5185, l_knee: 0.6741, l_ankle_pitch: 0.1785, l_ankle_roll: -0.0748, r_hip_yaw: -0.181, r_hip_roll: -0.049, r_hip_pitch: 0.2158, r_knee: 0.696, r_ankle_pitch: 0.5029, r_ankle_roll: 0.0483}
- beat: 5
  pose: {head_pan: -0.0807, head_tilt: -0.1933, l_shoulder_pitch: 0.5203, l_shoulder_roll: 0.1572, l_elbow: 1.9783, r_shoulder_pitch: 1.4394, r_shoulder_roll: 0.2, r_elbow: 1.0118, l_hip_yaw: -0.1752, l_hip_roll: 0.0637,
    l_hip_pitch: 0.5186, l_knee: 0.666, l_ankle_pitch: 0.1734, l_ankle_roll: -0.071, r_hip_yaw: -0.1784, r_hip_roll: -0.0592, r_hip_pitch: 0.2242, r_knee: 0.7021, r_ankle_pitch: 0.5039, r_ankle_roll: 0.052}
- beat: 5.125
  pose: {head_pan: -0.0796, head_tilt: -0.1933, l_shoulder_pitch: 0.5266, l_shoulder_roll: 0.1523, l_elbow: 1.9768, r_shoulder_pitch: 1.445, r_shoulder_roll: 0.2, r_elbow: 1.0109, l_hip_yaw: -0.1721, l_hip_roll: 0.0526,
    l_hip_pitch: 0.5202, l_knee: 0.6562, l_ankle_pitch: 0.1667, l_ankle_roll: -0.0669, r_hip_yaw: -0.1759, r_hip_roll: -0.0701, r_hip_pitch: 0.2356, r_knee: 0.7092, r_ankle_pitch: 0.5044, r_ankle_roll: 0.0559}
- beat: 5.25
  pose: {head_pan: -0.0772, head_tilt: -0.1952, l_shoulder_pitch: 0.5305, l_shoulder_roll: 0.1462, l_elbow: 1.9734, r_shoulder_pitch: 1.4501, r_shoulder_roll: 0.2, r_elbow: 1.0089, l_hip_yaw: -0.1698, l_hip_roll: 0.0403,
    l_hip_pitch: 0.5228, l_knee: 0.6447, l_ankle_pitch: 0.1585, l_ankle_roll: -0.0624, r_hip_yaw: -0.1743, r_hip_roll: -0.0823, r_hip_pitch: 0.2492, r_knee: 0.7176, r_ankle_pitch: 0.5051, r_ankle_roll: 0.0603}
- beat: 5.375
  pose: {head_pan: -0.0735, head_tilt: -0.1979, l_shoulder_pitch: 0.5306, l_shoulder_roll: 0.1406, l_elbow: 1.9699, r_shoulder_pitch: 1.454, r_shoulder_roll: 0.2, r_elbow: 1.0073, l_hip_yaw: -0.1668, l_hip_roll: 0.027,
    l_hip_pitch: 0.5266, l_knee: 0.632, l_ankle_pitch: 0.1493, l_ankle_roll: -0.0576, r_hip_yaw: -0.1721, r_hip_roll: -0.0955, r_hip_pitch: 0.2655, r_knee: 0.7271, r_ankle_pitch: 0.5056, r_ankle_roll: 0.065}
- beat: 5.5
  pose: {head_pan: -0.0704, head_tilt: -0.1998, l_shoulder_pitch: 0.5302, l_shoulder_roll: 0.1355, l_elbow: 1.9675, r_shoulder_pitch: 1.4555, r_shoulder_roll: 0.2, r_elbow: 1.0075, l_hip_yaw: -0.1603, l_hip_roll: 0.0156,
    l_hip_pitch: 0.5312, l_knee: 0.6202, l_ankle_pitch: 0.1407, l_ankle_roll: -0.0533, r_hip_yaw: -0.1666, r_hip_roll: -0.1067, r_hip_pitch: 0.283, r_knee: 0.7356, r_ankle_pitch: 0.5046, r_ankle_roll: 0.0691}
- beat: 5.625
  pose: {head_pan: -0.0697, head_tilt: -0.1999, l_shoulder_pitch: 0.5282, l_shoulder_roll: 0.1302, l_elbow: 1.9645, r_shoulder_pitch: 1.4505, r_shoulder_roll: 0.2, r_elbow: 1.0084, l_hip_yaw: -0.1469, l_hip_roll: 0.0096,
    l_hip_pitch: 0.5362, l_knee: 0.612, l_ankle_pitch: 0.1351, l_ankle_roll: -0.0507, r_hip_yaw: -0.1542, r_hip_roll: -0.1119, r_hip_pitch: 0.2994, r_knee: 0.7402, r_ankle_pitch: 0.5004, r_ankle_roll: 0.0711}
- beat: 5.75
  pose: {head_pan: -0.0709, head_tilt: -0.1984, l_shoulder_pitch: 0.5217, l_shoulder_roll: 0.1249, l_elbow: 1.9583, r_shoulder_pitch: 1.4392, r_shoulder_roll: 0.2, r_elbow: 1.0071, l_hip_yaw: -0.1281, l_hip_roll: 0.0097,
    l_hip_pitch: 0.5404, l_knee: 0.6089, l_ankle_pitch: 0.1336, l_ankle_roll: -0.05, r_hip_yaw: -0.1359, r_hip_roll: -0.1108, r_hip_pitch: 0.312, r_knee: 0.74, r_ankle_pitch: 0.4935, r_ankle_roll: 0.0707}
- beat: 5.875
  pose: {head_pan: -0.0733, head_tilt: -0.1941, l_shoulder_pitch: 0.5093, l_shoulder_roll: 0.1194, l_elbow: 1.948, r_shoulder_pitch: 1.4232, r_shoulder_roll: 0.2, r_elbow: 1.0027, l_hip_yaw: -0.106, l_hip_roll: 0.0163,
    l_hip_pitch: 0.5428, l_knee: 0.6118, l_ankle_pitch: 0.1371, l_ankle_roll: -0.0515, r_hip_yaw: -0.1141, r_hip_roll: -0.103, r_hip_pitch: 0.3179, r_knee: 0.7344, r_ankle_pitch: 0.4849, r_ankle_roll: 0.068}
- beat: 6
  pose: {head_pan: -0.0762, head_tilt: -0.1873, l_shoulder_pitch: 0.4937, l_shoulder_roll: 0.1115, l_elbow: 1.9363, r_shoulder_pitch: 1.4049, r_shoulder_roll: 0.2, r_elbow: 0.9975, l_hip_yaw: -0.0842, l_hip_roll: 0.0267,
    l_hip_pitch: 0.5441, l_knee: 0.6183, l_ankle_pitch: 0.1433, l_ankle_roll: -0.0544, r_hip_yaw: -0.0924, r_hip_roll: -0.0916, r_hip_pitch: 0.3191, r_knee: 0.7258, r_ankle_pitch: 0.476, r_ankle_roll: 0.0641}
- beat: 6.125
  pose: {head_pan: -0.0791, head_tilt: -0.179, l_shoulder_pitch: 0.4775, l_shoulder_roll: 0.1015, l_elbow: 1.9271, r_shoulder_pitch: 1.386, r_shoulder_roll: 0.2, r_elbow: 0.9947, l_hip_yaw: -0.0648, l_hip_roll: 0.0383,
    l_hip_pitch: 0.5454, l_knee: 0.626, l_ankle_pitch: 0.15, l_ankle_roll: -0.0578, r_hip_yaw: -0.073, r_hip_roll: -0.0793, r_hip_pitch: 0.3184, r_knee: 0.7164, r_ankle_pitch: 0.4675, r_ankle_roll: 0.06}
- beat: 6.25
  pose: {head_pan: -0.0821, head_tilt: -0.171, l_shoulder_pitch: 0.4634, l_shoulder_roll: 0.0934, l_elbow: 1.9221, r_shoulder_pitch: 1.3701, r_shoulder_roll: 0.2, r_elbow: 0.9948, l_hip_yaw: -0.0485, l_hip_roll: 0.0495,
    l_hip_pitch: 0.5477, l_knee: 0.6328, l_ankle_pitch: 0.1555, l_ankle_roll: -0.0612, r_hip_yaw: -0.0567, r_hip_roll: -0.0675, r_hip_pitch: 0.3184, r_knee: 0.7076, r_ankle_pitch: 0.4597, r_ankle_roll: 0.0561}
- beat: 6.375
  pose: {head_pan: -0.0848, head_tilt: -0.165, l_shoulder_pitch: 0.4546, l_shoulder_roll: 0.0901, l_elbow: 1.9205, r_shoulder_pitch: 1.36, r_shoulder_roll: 0.2, r_elbow: 0.9954, l_hip_yaw: -0.0359, l_hip_roll: 0.0595,
    l_hip_pitch: 0.5511, l_knee: 0.6379, l_ankle_pitch: 0.1591, l_ankle_roll: -0.0643, r_hip_yaw: -0.0444, r_hip_roll: -0.0571, r_hip_pitch: 0.3197, r_knee: 0.7003, r_ankle_pitch: 0.4529, r_ankle_roll: 0.0527}
- beat: 6.5
  pose: {head_pan: -0.0866, head_tilt: -0.1622, l_shoulder_pitch: 0.4514, l_shoulder_roll: 0.0903, l_elbow: 1.9205, r_shoulder_pitch: 1.3561, r_shoulder_roll: 0.2, r_elbow: 0.9954, l_hip_yaw: -0.0279, l_hip_roll: 0.0664,
    l_hip_pitch: 0.5536, l_knee: 0.6413, l_ankle_pitch: 0.1613, l_ankle_roll: -0.0665, r_hip_yaw: -0.0364, r_hip_roll: -0.0501, r_hip_pitch: 0.3207, r_knee: 0.6955, r_ankle_pitch: 0.4483, r_ankle_roll: 0.0503}
- beat: 6.625
  pose: {head_pan: -0.0869, head_tilt: -0.1619, l_shoulder_pitch: 0.4525, l_shoulder_roll: 0.0924, l_elbow: 1.9214, r_shoulder_pitch: 1.3571, r_shoulder_roll: 0.2, r_elbow: 0.9955, l_hip_yaw: -0.0248, l_hip_roll: 0.0678,
    l_hip_pitch: 0.5536, l_knee: 0.6424, l_ankle_pitch: 0.1624, l_ankle_roll: -0.067, r_hip_yaw: -0.0333, r_hip_roll: -0.0486, r_hip_pitch: 0.3206, r_knee: 0.6943, r_ankle_pitch: 0.4472, r_ankle_roll: 0.0498}
- beat: 6.75
  pose: {head_pan: -0.0862, head_tilt: -0.1622, l_shoulder_pitch: 0.4573, l_shoulder_roll: 0.0971, l_elbow: 1.9215, r_shoulder_pitch: 1.3612, r_shoulder_roll: 0.2, r_elbow: 0.9956, l_hip_yaw: -0.0272, l_hip_roll: 0.0631,
    l_hip_pitch: 0.551, l_knee: 0.6407, l_ankle_pitch: 0.1619, l_ankle_roll: -0.0654, r_hip_yaw: -0.0356, r_hip_roll: -0.0534, r_hip_pitch: 0.3197, r_knee: 0.6973, r_ankle_pitch: 0.4497, r_ankle_roll: 0.0514}
- beat: 6.875
  pose: {head_pan: -0.0848, head_tilt: -0.1627, l_shoulder_pitch: 0.4647, l_shoulder_roll: 0.1061, l_elbow: 1.9189, r_shoulder_pitch: 1.3662, r_shoulder_roll: 0.2, r_elbow: 0.9941, l_hip_yaw: -0.0339, l_hip_roll: 0.0547,
    l_hip_pitch: 0.5471, l_knee: 0.6371, l_ankle_pitch: 0.1601, l_ankle_roll: -0.0628, r_hip_yaw: -0.0421, r_hip_roll: -0.0619, r_hip_pitch: 0.3183, r_knee: 0.7029, r_ankle_pitch: 0.4548, r_ankle_roll: 0.0542}
- beat: 7
  pose: {head_pan: -0.0829, head_tilt: -0.1635, l_shoulder_pitch: 0.4737, l_shoulder_roll: 0.1206, l_elbow: 1.9138, r_shoulder_pitch: 1.3728, r_shoulder_roll: 0.2, r_elbow: 0.9904, l_hip_yaw: -0.0432, l_hip_roll: 0.0452,
    l_hip_pitch: 0.5427, l_knee: 0.6329, l_ankle_pitch: 0.1578, l_ankle_roll: -0.0599, r_hip_yaw: -0.0512, r_hip_roll: -0.0717, r_hip_pitch: 0.3163, r_knee: 0.7097, r_ankle_pitch: 0.461, r_ankle_roll: 0.0573}
- beat: 7.125
  pose: {head_pan: -0.0808, head_tilt: -0.1644, l_shoulder_pitch: 0.4844, l_shoulder_roll: 0.138, l_elbow: 1.908, r_shoulder_pitch: 1.3818, r_shoulder_roll: 0.2, r_elbow: 0.9861, l_hip_yaw: -0.0528, l_hip_roll: 0.0361,
    l_hip_pitch: 0.5393, l_knee: 0.6283, l_ankle_pitch: 0.1549, l_ankle_roll: -0.0572, r_hip_yaw: -0.0605, r_hip_roll: -0.0811, r_hip_pitch: 0.3155, r_knee: 0.7164, r_ankle_pitch: 0.4669, r_ankle_roll: 0.0603}
- beat: 7.25
  pose: {head_pan: -0.079, head_tilt: -0.1656, l_shoulder_pitch: 0.4959, l_shoulder_roll: 0.1572, l_elbow: 1.9038, r_shoulder_pitch: 1.3913, r_shoulder_roll: 0.2, r_elbow: 0.9829, l_hip_yaw: -0.0595, l_hip_roll: 0.0289,
    l_hip_pitch: 0.5394, l_knee: 0.6227, l_ankle_pitch: 0.1503, l_ankle_roll: -0.0551, r_hip_yaw: -0.0674, r_hip_roll: -0.0885, r_hip_pitch: 0.3191, r_knee: 0.7221, r_ankle_pitch: 0.4702, r_ankle_roll: 0.0626}
- beat: 7.375
  pose: {head_pan: -0.0777, head_tilt: -0.1674, l_shoulder_pitch: 0.5046, l_shoulder_roll: 0.1786, l_elbow: 1.9029, r_shoulder_pitch: 1.3992, r_shoulder_roll: 0.2, r_elbow: 0.9813, l_hip_yaw: -0.061, l_hip_roll: 0.0253,
    l_hip_pitch: 0.5436, l_knee: 0.6168, l_ankle_pitch: 0.1449, l_ankle_roll: -0.0542, r_hip_yaw: -0.0694, r_hip_roll: -0.0921, r_hip_pitch: 0.3276, r_knee: 0.7256, r_ankle_pitch: 0.4699, r_ankle_roll: 0.0636}
- beat: 7.5
  pose: {head_pan: -0.0777, head_tilt: -0.1698, l_shoulder_pitch: 0.5079, l_shoulder_roll: 0.2003, l_elbow: 1.9049, r_shoulder_pitch: 1.4059, r_shoulder_roll: 0.2, r_elbow: 0.9812, l_hip_yaw: -0.0559, l_hip_roll: 0.028,
    l_hip_pitch: 0.551, l_knee: 0.6131, l_ankle_pitch: 0.1405, l_ankle_roll: -0.0553, r_hip_yaw: -0.0652, r_hip_roll: -0.0892, r_hip_pitch: 0.3383, r_knee: 0.7248, r_ankle_pitch: 0.4651, r_ankle_roll: 0.0623}
- beat: 7.625
  pose: {head_pan: -0.079, head_tilt: -0.172, l_shoulder_pitch: 0.5095, l_shoulder_roll: 0.2171, l_elbow: 1.9056, r_shoulder_pitch: 1.4126, r_shoulder_roll: 0.2, r_elbow: 0.9818, l_hip_yaw: -0.048, l_hip_roll: 0.0357,
    l_hip_pitch: 0.5586, l_knee: 0.6129, l_ankle_pitch: 0.1385, l_ankle_roll: -0.058, r_hip_yaw: -0.0578, r_hip_roll: -0.0812, r_hip_pitch: 0.3464, r_knee: 0.7203, r_ankle_pitch: 0.4583, r_ankle_roll: 0.0593}
- beat: 7.75
  pose: {head_pan: -0.0812, head_tilt: -0.1727, l_shoulder_pitch: 0.5151, l_shoulder_roll: 0.2246, l_elbow: 1.9029, r_shoulder_pitch: 1.4205, r_shoulder_roll: 0.2, r_elbow: 0.983, l_hip_yaw: -0.0399, l_hip_roll: 0.0476,
    l_hip_pitch: 0.5651, l_knee: 0.6165, l_ankle_pitch: 0.1394, l_ankle_roll: -0.062, r_hip_yaw: -0.0502, r_hip_roll: -0.069, r_hip_pitch: 0.3497, r_knee: 0.7127, r_ankle_pitch: 0.4511, r_ankle_roll: 0.055}
- beat: 7.875
  pose: {head_pan: -0.0836, head_tilt: -0.1718, l_shoulder_pitch: 0.5262, l_shoulder_roll: 0.2259, l_elbow: 1.8983, r_shoulder_pitch: 1.4295, r_shoulder_roll: 0.2, r_elbow: 0.9848, l_hip_yaw: -0.0338, l_hip_roll: 0.0607,
    l_hip_pitch: 0.5706, l_knee: 0.6216, l_ankle_pitch: 0.1413, l_ankle_roll: -0.0665, r_hip_yaw: -0.0443, r_hip_roll: -0.0557, r_hip_pitch: 0.3502, r_knee: 0.7045, r_ankle_pitch: 0.4446, r_ankle_roll: 0.0504}
- beat: 8
  pose: {head_pan: -0.0855, head_tilt: -0.1704, l_shoulder_pitch: 0.5396, l_shoulder_roll: 0.2255, l_elbow: 1.8935, r_shoulder_pitch: 1.4386, r_shoulder_roll: 0.2, r_elbow: 0.987, l_hip_yaw: -0.0304, l_hip_roll: 0.0728,
    l_hip_pitch: 0.5748, l_knee: 0.627, l_ankle_pitch: 0.1435, l_ankle_roll: -0.0707, r_hip_yaw: -0.0411, r_hip_roll: -0.0435, r_hip_pitch: 0.3487, r_knee: 0.6971, r_ankle_pitch: 0.4397, r_ankle_roll: 0.0461}
- beat: 8.125
  pose: {head_pan: -0.0866, head_tilt: -0.1693, l_shoulder_pitch: 0.5496, l_shoulder_roll: 0.2279, l_elbow: 1.89, r_shoulder_pitch: 1.4462, r_shoulder_roll: 0.2, r_elbow: 0.9887, l_hip_yaw: -0.0291, l_hip_roll: 0.0824,
    l_hip_pitch: 0.577, l_knee: 0.632, l_ankle_pitch: 0.1461, l_ankle_roll: -0.0741, r_hip_yaw: -0.0397, r_hip_roll: -0.0339, r_hip_pitch: 0.3456, r_knee: 0.6914, r_ankle_pitch: 0.4367, r_ankle_roll: 0.0427}
- beat: 8.25
  pose: {head_pan: -0.087, head_tilt: -0.1682, l_shoulder_pitch: 0.5531, l_shoulder_roll: 0.234, l_elbow: 1.8886, r_shoulder_pitch: 1.451, r_shoulder_roll: 0.2, r_elbow: 0.9898, l_hip_yaw: -0.0289, l_hip_roll: 0.0885,
    l_hip_pitch: 0.5764, l_knee: 0.6366, l_ankle_pitch: 0.1492, l_ankle_roll: -0.0763, r_hip_yaw: -0.0393, r_hip_roll: -0.0278, r_hip_pitch: 0.3407, r_knee: 0.6879, r_ankle_pitch: 0.436, r_ankle_roll: 0.0405}
- beat: 8.375
  pose: {head_pan: -0.0872, head_tilt: -0.1667, l_shoulder_pitch: 0.5521, l_shoulder_roll: 0.2406, l_elbow: 1.8883, r_shoulder_pitch: 1.4531, r_shoulder_roll: 0.2, r_elbow: 0.9898, l_hip_yaw: -0.0295, l_hip_roll: 0.091,
    l_hip_pitch: 0.5729, l_knee: 0.6406, l_ankle_pitch: 0.1531, l_ankle_roll: -0.0773, r_hip_yaw: -0.0394, r_hip_roll: -0.0255, r_hip_pitch: 0.3341, r_knee: 0.6864, r_ankle_pitch: 0.4373, r_ankle_roll: 0.0396}
- beat: 8.5
  pose: {head_pan: -0.0875, head_tilt: -0.1652, l_shoulder_pitch: 0.5485, l_shoulder_roll: 0.2437, l_elbow: 1.8882, r_shoulder_pitch: 1.4522, r_shoulder_roll: 0.2, r_elbow: 0.9888, l_hip_yaw: -0.0307, l_hip_roll: 0.0885,
    l_hip_pitch: 0.5658, l_knee: 0.6439, l_ankle_pitch: 0.1576, l_ankle_roll: -0.0765, r_hip_yaw: -0.0399, r_hip_roll: -0.028, r_hip_pitch: 0.3257, r_knee: 0.6875, r_ankle_pitch: 0.441, r_ankle_roll: 0.0404}
- beat: 8.625
  pose: {head_pan: -0.0879, head_tilt: -0.1644, l_shoulder_pitch: 0.5432, l_shoulder_roll: 0.2403, l_elbow: 1.8883, r_shoulder_pitch: 1.4482, r_shoulder_roll: 0.2, r_elbow: 0.9879, l_hip_yaw: -0.0324, l_hip_roll: 0.0802,
    l_hip_pitch: 0.5564, l_knee: 0.6447, l_ankle_pitch: 0.1613, l_ankle_roll: -0.0735, r_hip_yaw: -0.0409, r_hip_roll: -0.0364, r_hip_pitch: 0.3178, r_knee: 0.6917, r_ankle_pitch: 0.4467, r_ankle_roll: 0.0434}
- beat: 8.75
  pose: {head_pan: -0.0881, head_tilt: -0.1648, l_shoulder_pitch: 0.5359, l_shoulder_roll: 0.2308, l_elbow: 1.8893, r_shoulder_pitch: 1.4428, r_shoulder_roll: 0.2, r_elbow: 0.9882, l_hip_yaw: -0.0343, l_hip_roll: 0.0668,
    l_hip_pitch: 0.5472, l_knee: 0.6422, l_ankle_pitch: 0.1627, l_ankle_roll: -0.0687, r_hip_yaw: -0.0422, r_hip_roll: -0.0498, r_hip_pitch: 0.3132, r_knee: 0.6989, r_ankle_pitch: 0.4533, r_ankle_roll: 0.0482}
- beat: 8.875
  pose: {head_pan: -0.0881, head_tilt: -0.167, l_shoulder_pitch: 0.5297, l_shoulder_roll: 0.2197, l_elbow: 1.8886, r_shoulder_pitch: 1.4395, r_shoulder_roll: 0.2, r_elbow: 0.9877, l_hip_yaw: -0.0369, l_hip_roll: 0.0527,
    l_hip_pitch: 0.5397, l_knee: 0.6379, l_ankle_pitch: 0.1623, l_ankle_roll: -0.0636, r_hip_yaw: -0.0444, r_hip_roll: -0.064, r_hip_pitch: 0.3114, r_knee: 0.7066, r_ankle_pitch: 0.4594, r_ankle_roll: 0.0534}
- beat: 9
  pose: {head_pan: -0.0881, head_tilt: -0.1696, l_shoulder_pitch: 0.5311, l_shoulder_roll: 0.2127, l_elbow: 1.8838, r_shoulder_pitch: 1.442, r_shoulder_roll: 0.2, r_elbow: 0.9842, l_hip_yaw: -0.0417, l_hip_roll: 0.0427,
    l_hip_pitch: 0.5343, l_knee: 0.635, l_ankle_pitch: 0.1617, l_ankle_roll: -0.0602, r_hip_yaw: -0.0489, r_hip_roll: -0.0742, r_hip_pitch: 0.3089, r_knee: 0.7125, r_ankle_pitch: 0.4648, r_ankle_roll: 0.057}
- beat: 9.125
  pose: {head_pan: -0.0879, head_tilt: -0.1708, l_shoulder_pitch: 0.5428, l_shoulder_roll: 0.2119, l_elbow: 1.8779, r_shoulder_pitch: 1.4508, r_shoulder_roll: 0.2, r_elbow: 0.9799, l_hip_yaw: -0.0483, l_hip_roll: 0.038,
    l_hip_pitch: 0.5307, l_knee: 0.6341, l_ankle_pitch: 0.1615, l_ankle_roll: -0.0587, r_hip_yaw: -0.0552, r_hip_roll: -0.0792, r_hip_pitch: 0.3052, r_knee: 0.7158, r_ankle_pitch: 0.4689, r_ankle_roll: 0.0587}
- beat: 9.25
  pose: {head_pan: -0.0876, head_tilt: -0.171, l_shoulder_pitch: 0.5586, l_shoulder_roll: 0.216, l_elbow: 1.8753, r_shoulder_pitch: 1.4619, r_shoulder_roll: 0.2, r_elbow: 0.9771, l_hip_yaw: -0.0544, l_hip_roll: 0.0366,
    l_hip_pitch: 0.5284, l_knee: 0.6346, l_ankle_pitch: 0.1619, l_ankle_roll: -0.0584, r_hip_yaw: -0.061, r_hip_roll: -0.0807, r_hip_pitch: 0.301, r_knee: 0.7171, r_ankle_pitch: 0.4719, r_ankle_roll: 0.0591}
- beat: 9.375
  pose: {head_pan: -0.0875, head_tilt: -0.1722, l_shoulder_pitch: 0.5734, l_shoulder_roll: 0.226, l_elbow: 1.8755, r_shoulder_pitch: 1.4726, r_shoulder_roll: 0.2, r_elbow: 0.974, l_hip_yaw: -0.0584, l_hip_roll: 0.0384,
    l_hip_pitch: 0.5258, l_knee: 0.6374, l_ankle_pitch: 0.1641, l_ankle_roll: -0.0593, r_hip_yaw: -0.0646, r_hip_roll: -0.079, r_hip_pitch: 0.2952, r_knee: 0.7164, r_ankle_pitch: 0.4738, r_ankle_roll: 0.0583}
- beat: 9.5
  pose: {head_pan: -0.0879, head_tilt: -0.1739, l_shoulder_pitch: 0.5858, l_shoulder_roll: 0.2394, l_elbow: 1.8763, r_shoulder_pitch: 1.4829, r_shoulder_roll: 0.2, r_elbow: 0.9698, l_hip_yaw: -0.0605, l_hip_roll: 0.0422,
    l_hip_pitch: 0.5226, l_knee: 0.642, l_ankle_pitch: 0.1679, l_ankle_roll: -0.0608, r_hip_yaw: -0.0662, r_hip_roll: -0.0753, r_hip_pitch: 0.2877, r_knee: 0.7142, r_ankle_pitch: 0.4751, r_ankle_roll: 0.0568}
- beat: 9.625
  pose: {head_pan: -0.0887, head_tilt: -0.1743, l_shoulder_pitch: 0.5952, l_shoulder_roll: 0.2505, l_elbow: 1.8783, r_shoulder_pitch: 1.4924, r_shoulder_roll: 0.2, r_elbow: 0.9683, l_hip_yaw: -0.0608, l_hip_roll: 0.0465,
    l_hip_pitch: 0.5193, l_knee: 0.6472, l_ankle_pitch: 0.1724, l_ankle_roll: -0.0625, r_hip_yaw: -0.066, r_hip_roll: -0.071, r_hip_pitch: 0.2802, r_knee: 0.7114, r_ankle_pitch: 0.4758, r_ankle_roll: 0.0551}
- beat: 9.75
  pose: {head_pan: -0.0896, head_tilt: -0.1736, l_shoulder_pitch: 0.6012, l_shoulder_roll: 0.2557, l_elbow: 1.8824, r_shoulder_pitch: 1.4991, r_shoulder_roll: 0.2, r_elbow: 0.9708, l_hip_yaw: -0.0594, l_hip_roll: 0.0494,
    l_hip_pitch: 0.5163, l_knee: 0.6513, l_ankle_pitch: 0.1762, l_ankle_roll: -0.0635, r_hip_yaw: -0.0643, r_hip_roll: -0.0681, r_hip_pitch: 0.2746, r_knee: 0.7093, r_ankle_pitch: 0.4761, r_ankle_roll: 0.0541}
- beat: 9.875
  pose: {head_pan: -0.0906, head_tilt: -0.1739, l_shoulder_pitch: 0.6017, l_shoulder_roll: 0.2558, l_elbow: 1.8896, r_shoulder_pitch: 1.5012, r_shoulder_roll: 0.2, r_elbow: 0.9748, l_hip_yaw: -0.0555, l_hip_roll: 0.0497,
    l_hip_pitch: 0.5133, l_knee: 0.6536, l_ankle_pitch: 0.1793, l_ankle_roll: -0.0635, r_hip_yaw: -0.0601, r_hip_roll: -0.0678, r_hip_pitch: 0.2714, r_knee: 0.7086, r_ankle_pitch: 0.4762, r_ankle_roll: 0.054}
- beat: 10
  pose: {head_pan: -0.0915, head_tilt: -0.1763, l_shoulder_pitch: 0.5984, l_shoulder_roll: 0.2546, l_elbow: 1.8988, r_shoulder_pitch: 1.4998, r_shoulder_roll: 0.2, r_elbow: 0.9784, l_hip_yaw: -0.0495, l_hip_roll: 0.0484,
    l_hip_pitch: 0.5097, l_knee: 0.6554, l_ankle_pitch: 0.1825, l_ankle_roll: -0.0628, r_hip_yaw: -0.0538, r_hip_roll: -0.0689, r_hip_pitch: 0.269, r_knee: 0.7085, r_ankle_pitch: 0.4763, r_ankle_roll: 0.0546}
- beat: 10.125
  pose: {head_pan: -0.0922, head_tilt: -0.1802, l_shoulder_pitch: 0.5901, l_shoulder_roll: 0.2516, l_elbow: 1.9089, r_shoulder_pitch: 1.4937, r_shoulder_roll: 0.2, r_elbow: 0.9823, l_hip_yaw: -0.0427, l_hip_roll: 0.0462,
    l_hip_pitch: 0.505, l_knee: 0.6573, l_ankle_pitch: 0.1862, l_ankle_roll: -0.0618, r_hip_yaw: -0.0467, r_hip_roll: -0.071, r_hip_pitch: 0.266, r_knee: 0.7089, r_ankle_pitch: 0.4768, r_ankle_roll: 0.0555}
- beat: 10.25
  pose: {head_pan: -0.0925, head_tilt: -0.1833, l_shoulder_pitch: 0.5771, l_shoulder_roll: 0.247, l_elbow: 1.9175, r_shoulder_pitch: 1.4837, r_shoulder_roll: 0.2, r_elbow: 0.9855, l_hip_yaw: -0.0371, l_hip_roll: 0.0438,
    l_hip_pitch: 0.5, l_knee: 0.6592, l_ankle_pitch: 0.1899, l_ankle_roll: -0.0608, r_hip_yaw: -0.0407, r_hip_roll: -0.0734, r_hip_pitch: 0.2623, r_knee: 0.7094, r_ankle_pitch: 0.4778, r_ankle_roll: 0.0565}
- beat: 10.375
  pose: {head_pan: -0.0924, head_tilt: -0.1832, l_shoulder_pitch: 0.5632, l_shoulder_roll: 0.2433, l_elbow: 1.9231, r_shoulder_pitch: 1.4743, r_shoulder_roll: 0.2, r_elbow: 0.9858, l_hip_yaw: -0.0342, l_hip_roll: 0.0419,
    l_hip_pitch: 0.4967, l_knee: 0.6603, l_ankle_pitch: 0.1921, l_ankle_roll: -0.06, r_hip_yaw: -0.0376, r_hip_roll: -0.0752, r_hip_pitch: 0.2599, r_knee: 0.7099, r_ankle_pitch: 0.4787, r_ankle_roll: 0.0572}
- beat: 10.5
  pose: {head_pan: -0.0922, head_tilt: -0.1793, l_shoulder_pitch: 0.5552, l_shoulder_roll: 0.243, l_elbow: 1.9278, r_shoulder_pitch: 1.4716, r_shoulder_roll: 0.2, r_elbow: 0.9856, l_hip_yaw: -0.0338, l_hip_roll: 0.0413,
    l_hip_pitch: 0.4975, l_knee: 0.6594, l_ankle_pitch: 0.1914, l_ankle_roll: -0.0597, r_hip_yaw: -0.0373, r_hip_roll: -0.0759, r_hip_pitch: 0.2613, r_knee: 0.7102, r_ankle_pitch: 0.4785, r_ankle_roll: 0.0574}
- beat: 10.625
  pose: {head_pan: -0.092, head_tilt: -0.1732, l_shoulder_pitch: 0.5578, l_shoulder_roll: 0.2491, l_elbow: 1.9329, r_shoulder_pitch: 1.476, r_shoulder_roll: 0.2, r_elbow: 0.9872, l_hip_yaw: -0.0352, l_hip_roll: 0.0434,
    l_hip_pitch: 0.503, l_knee: 0.6569, l_ankle_pitch: 0.1878, l_ankle_roll: -0.0606, r_hip_yaw: -0.0392, r_hip_roll: -0.0737, r_hip_pitch: 0.2673, r_knee: 0.7095, r_ankle_pitch: 0.4762, r_ankle_roll: 0.0566}
- beat: 10.75
  pose: {head_pan: -0.0915, head_tilt: -0.1684, l_shoulder_pitch: 0.5669, l_shoulder_roll: 0.262, l_elbow: 1.9365, r_shoulder_pitch: 1.4808, r_shoulder_roll: 0.2, r_elbow: 0.9891, l_hip_yaw: -0.0377, l_hip_roll: 0.0489,
    l_hip_pitch: 0.5107, l_knee: 0.6552, l_ankle_pitch: 0.1837, l_ankle_roll: -0.0627, r_hip_yaw: -0.0423, r_hip_roll: -0.0681, r_hip_pitch: 0.2737, r_knee: 0.7072, r_ankle_pitch: 0.4728, r_ankle_roll: 0.0544}
- beat: 10.875
  pose: {head_pan: -0.0908, head_tilt: -0.167, l_shoulder_pitch: 0.5746, l_shoulder_roll: 0.2768, l_elbow: 1.9364, r_shoulder_pitch: 1.4811, r_shoulder_roll: 0.2, r_elbow: 0.9895, l_hip_yaw: -0.042, l_hip_roll: 0.0576,
    l_hip_pitch: 0.5165, l_knee: 0.6568, l_ankle_pitch: 0.1823, l_ankle_roll: -0.0661, r_hip_yaw: -0.0469, r_hip_roll: -0.0595, r_hip_pitch: 0.2749, r_knee: 0.7032, r_ankle_pitch: 0.4702, r_ankle_roll: 0.0511}
- beat: 11
  pose: {head_pan: -0.0899, head_tilt: -0.1671, l_shoulder_pitch: 0.5766, l_shoulder_roll: 0.2865, l_elbow: 1.9333, r_shoulder_pitch: 1.4772, r_shoulder_roll: 0.2, r_elbow: 0.9891, l_hip_yaw: -0.0489, l_hip_roll: 0.0681,
    l_hip_pitch: 0.5186, l_knee: 0.6625, l_ankle_pitch: 0.1845, l_ankle_roll: -0.0701, r_hip_yaw: -0.0536, r_hip_roll: -0.0492, r_hip_pitch: 0.269, r_knee: 0.698, r_ankle_pitch: 0.4696, r_ankle_roll: 0.0472}
- beat: 11.125
  pose: {head_pan: -0.089, head_tilt: -0.166, l_shoulder_pitch: 0.5753, l_shoulder_roll: 0.2881, l_elbow: 1.9302, r_shoulder_pitch: 1.4713, r_shoulder_roll: 0.2, r_elbow: 0.9887, l_hip_yaw: -0.0575, l_hip_roll: 0.0781,
    l_hip_pitch: 0.5179, l_knee: 0.6702, l_ankle_pitch: 0.1888, l_ankle_roll: -0.0739, r_hip_yaw: -0.0617, r_hip_roll: -0.0394, r_hip_pitch: 0.2586, r_knee: 0.6928, r_ankle_pitch: 0.4707, r_ankle_roll: 0.0437}
- beat: 11.25
  pose: {head_pan: -0.0882, head_tilt: -0.1642, l_shoulder_pitch: 0.5727, l_shoulder_roll: 0.2843, l_elbow: 1.9293, r_shoulder_pitch: 1.4647, r_shoulder_roll: 0.2, r_elbow: 0.9887, l_hip_yaw: -0.0651, l_hip_roll: 0.0861,
    l_hip_pitch: 0.5158, l_knee: 0.6778, l_ankle_pitch: 0.1937, l_ankle_roll: -0.0769, r_hip_yaw: -0.0689, r_hip_roll: -0.0316, r_hip_pitch: 0.2477, r_knee: 0.6885, r_ankle_pitch: 0.4724, r_ankle_roll: 0.0409}
- beat: 11.375
  pose: {head_pan: -0.0879, head_tilt: -0.1638, l_shoulder_pitch: 0.5681, l_shoulder_roll: 0.2812, l_elbow: 1.9316, r_shoulder_pitch: 1.4588, r_shoulder_roll: 0.2, r_elbow: 0.9894, l_hip_yaw: -0.0692, l_hip_roll: 0.0918,
    l_hip_pitch: 0.5136, l_knee: 0.6838, l_ankle_pitch: 0.1979, l_ankle_roll: -0.079, r_hip_yaw: -0.0725, r_hip_roll: -0.0261, r_hip_pitch: 0.2394, r_knee: 0.6853, r_ankle_pitch: 0.4735, r_ankle_roll: 0.039}
- beat: 11.5
  pose: {head_pan: -0.0884, head_tilt: -0.1653, l_shoulder_pitch: 0.5622, l_shoulder_roll: 0.2815, l_elbow: 1.9357, r_shoulder_pitch: 1.4549, r_shoulder_roll: 0.2, r_elbow: 0.9906, l_hip_yaw: -0.0691, l_hip_roll: 0.0957,
    l_hip_pitch: 0.5121, l_knee: 0.6878, l_ankle_pitch: 0.2011, l_ankle_roll: -0.0804, r_hip_yaw: -0.0721, r_hip_roll: -0.0223, r_hip_pitch: 0.2349, r_knee: 0.6831, r_ankle_pitch: 0.4736, r_ankle_roll: 0.0376}
- beat: 11.625
  pose: {head_pan: -0.0894, head_tilt: -0.167, l_shoulder_pitch: 0.5596, l_shoulder_roll: 0.2832, l_elbow: 1.9383, r_shoulder_pitch: 1.4534, r_shoulder_roll: 0.2, r_elbow: 0.9913, l_hip_yaw: -0.0672, l_hip_roll: 0.0989,
    l_hip_pitch: 0.5121, l_knee: 0.6902, l_ankle_pitch: 0.203, l_ankle_roll: -0.0815, r_hip_yaw: -0.0701, r_hip_roll: -0.0191, r_hip_pitch: 0.2333, r_knee: 0.6812, r_ankle_pitch: 0.4727, r_ankle_roll: 0.0365}
- beat: 11.75
  pose: {head_pan: -0.091, head_tilt: -0.168, l_shoulder_pitch: 0.5626, l_shoulder_roll: 0.2837, l_elbow: 1.9383, r_shoulder_pitch: 1.4537, r_shoulder_roll: 0.2, r_elbow: 0.9915, l_hip_yaw: -0.0652, l_hip_roll: 0.1022,
    l_hip_pitch: 0.5139, l_knee: 0.6912, l_ankle_pitch: 0.2031, l_ankle_roll: -0.0826, r_hip_yaw: -0.0683, r_hip_roll: -0.0158, r_hip_pitch: 0.2345, r_knee: 0.6796, r_ankle_pitch: 0.4709, r_ankle_roll: 0.0354}
- beat: 11.875
  pose: {head_pan: -0.0927, head_tilt: -0.1692, l_shoulder_pitch: 0.5672, l_shoulder_roll: 0.2824, l_elbow: 1.9372, r_shoulder_pitch: 1.4543, r_shoulder_roll: 0.2, r_elbow: 0.9918, l_hip_yaw: -0.0639, l_hip_roll: 0.1055,
    l_hip_pitch: 0.5167, l_knee: 0.6914, l_ankle_pitch: 0.2024, l_ankle_roll: -0.0838, r_hip_yaw: -0.0672, r_hip_roll: -0.0124, r_hip_pitch: 0.2368, r_knee: 0.678, r_ankle_pitch: 0.4688, r_ankle_roll: 0.0342}
- beat: 12
  pose: {head_pan: -0.094, head_tilt: -0.1707, l_shoulder_pitch: 0.5713, l_shoulder_roll: 0.2805, l_elbow: 1.9349, r_shoulder_pitch: 1.4545, r_shoulder_roll: 0.2, r_elbow: 0.9916, l_hip_yaw: -0.0641, l_hip_roll: 0.1087,
    l_hip_pitch: 0.5198, l_knee: 0.6915, l_ankle_pitch: 0.2013, l_ankle_roll: -0.0849, r_hip_yaw: -0.0676, r_hip_roll: -0.0093, r_hip_pitch: 0.2389, r_knee: 0.6766, r_ankle_pitch: 0.4671, r_ankle_roll: 0.0331}
- beat: 12.125
  pose: {head_pan: -0.0945, head_tilt: -0.1722, l_shoulder_pitch: 0.5745, l_shoulder_roll: 0.2794, l_elbow: 1.9317, r_shoulder_pitch: 1.4538, r_shoulder_roll: 0.2, r_elbow: 0.9908, l_hip_yaw: -0.0658, l_hip_roll: 0.1116,
    l_hip_pitch: 0.5226, l_knee: 0.6915, l_ankle_pitch: 0.2001, l_ankle_roll: -0.086, r_hip_yaw: -0.0694, r_hip_roll: -0.0065, r_hip_pitch: 0.2404, r_knee: 0.6754, r_ankle_pitch: 0.466, r_ankle_roll: 0.0322}
- beat: 12.25
  pose: {head_pan: -0.094, head_tilt: -0.173, l_shoulder_pitch: 0.575, l_shoulder_roll: 0.279, l_elbow: 1.9295, r_shoulder_pitch: 1.4524, r_shoulder_roll: 0.2, r_elbow: 0.9901, l_hip_yaw: -0.0678, l_hip_roll: 0.1133,
    l_hip_pitch: 0.5248, l_knee: 0.6911, l_ankle_pitch: 0.1988, l_ankle_roll: -0.0866, r_hip_yaw: -0.0716, r_hip_roll: -0.0048, r_hip_pitch: 0.2418, r_knee: 0.6748, r_ankle_pitch: 0.4653, r_ankle_roll: 0.0315}
- beat: 12.375
  pose: {head_pan: -0.093, head_tilt: -0.1731, l_shoulder_pitch: 0.5734, l_shoulder_roll: 0.2792, l_elbow: 1.9296, r_shoulder_pitch: 1.4507, r_shoulder_roll: 0.2, r_elbow: 0.9907, l_hip_yaw: -0.0686, l_hip_roll: 0.1139,
    l_hip_pitch: 0.5264, l_knee: 0.6903, l_ankle_pitch: 0.1976, l_ankle_roll: -0.0869, r_hip_yaw: -0.0726, r_hip_roll: -0.0042, r_hip_pitch: 0.2433, r_knee: 0.6746, r_ankle_pitch: 0.4648, r_ankle_roll: 0.0313}
- beat: 12.5
  pose: {head_pan: -0.0913, head_tilt: -0.1718, l_shoulder_pitch: 0.5713, l_shoulder_roll: 0.2803, l_elbow: 1.9313, r_shoulder_pitch: 1.4491, r_shoulder_roll: 0.2, r_elbow: 0.9922, l_hip_yaw: -0.0671, l_hip_roll: 0.1141,
    l_hip_pitch: 0.5274, l_knee: 0.6897, l_ankle_pitch: 0.1971, l_ankle_roll: -0.0869, r_hip_yaw: -0.0712, r_hip_roll: -0.004, r_hip_pitch: 0.245, r_knee: 0.6744, r_ankle_pitch: 0.464, r_ankle_roll: 0.0313}
- beat: 12.625
  pose: {head_pan: -0.0885, head_tilt: -0.1686, l_shoulder_pitch: 0.57, l_shoulder_roll: 0.2813, l_elbow: 1.9322, r_shoulder_pitch: 1.4485, r_shoulder_roll: 0.2, r_elbow: 0.9926, l_hip_yaw: -0.0637, l_hip_roll: 0.1144,
    l_hip_pitch: 0.5276, l_knee: 0.6896, l_ankle_pitch: 0.1974, l_ankle_roll: -0.0869, r_hip_yaw: -0.0679, r_hip_roll: -0.0036, r_hip_pitch: 0.2463, r_knee: 0.6741, r_ankle_pitch: 0.4629, r_ankle_roll: 0.0311}
- beat: 12.75
  pose: {head_pan: -0.084, head_tilt: -0.1639, l_shoulder_pitch: 0.5697, l_shoulder_roll: 0.2807, l_elbow: 1.9318, r_shoulder_pitch: 1.449, r_shoulder_roll: 0.2, r_elbow: 0.9922, l_hip_yaw: -0.0594, l_hip_roll: 0.1146,
    l_hip_pitch: 0.5272, l_knee: 0.6901, l_ankle_pitch: 0.1983, l_ankle_roll: -0.0869, r_hip_yaw: -0.0636, r_hip_roll: -0.0033, r_hip_pitch: 0.247, r_knee: 0.6738, r_ankle_pitch: 0.4619, r_ankle_roll: 0.0311}
- beat: 12.875
  pose: {head_pan: -0.0789, head_tilt: -0.1592, l_shoulder_pitch: 0.5695, l_shoulder_roll: 0.2782, l_elbow: 1.9309, r_shoulder_pitch: 1.45, r_shoulder_roll: 0.2, r_elbow: 0.9922, l_hip_yaw: -0.0551, l_hip_roll: 0.1142,
    l_hip_pitch: 0.5264, l_knee: 0.6904, l_ankle_pitch: 0.1993, l_ankle_roll: -0.0866, r_hip_yaw: -0.0592, r_hip_roll: -0.0036, r_hip_pitch: 0.2475, r_knee: 0.6737, r_ankle_pitch: 0.4611, r_ankle_roll: 0.0312}
- beat: 13
  pose: {head_pan: -0.0744, head_tilt: -0.1555, l_shoulder_pitch: 0.5694, l_shoulder_roll: 0.2756, l_elbow: 1.93, r_shoulder_pitch: 1.4503, r_shoulder_roll: 0.2, r_elbow: 0.9925, l_hip_yaw: -0.0511, l_hip_roll: 0.1129,
    l_hip_pitch: 0.5253, l_knee: 0.6903, l_ankle_pitch: 0.2, l_ankle_roll: -0.086, r_hip_yaw: -0.0553, r_hip_roll: -0.0048, r_hip_pitch: 0.2481, r_knee: 0.6741, r_ankle_pitch: 0.4607, r_ankle_roll: 0.0317}
- beat: 13.125
  pose: {head_pan: -0.0712, head_tilt: -0.1524, l_shoulder_pitch: 0.5686, l_shoulder_roll: 0.2748, l_elbow: 1.9293, r_shoulder_pitch: 1.4499, r_shoulder_roll: 0.2, r_elbow: 0.9924, l_hip_yaw: -0.0474, l_hip_roll: 0.1107,
    l_hip_pitch: 0.524, l_knee: 0.6896, l_ankle_pitch: 0.2004, l_ankle_roll: -0.0852, r_hip_yaw: -0.0515, r_hip_roll: -0.0069, r_hip_pitch: 0.249, r_knee: 0.675, r_ankle_pitch: 0.4605, r_ankle_roll: 0.0325}
- beat: 13.25
  pose: {head_pan: -0.0695, head_tilt: -0.1497, l_shoulder_pitch: 0.5669, l_shoulder_roll: 0.2755, l_elbow: 1.9288, r_shoulder_pitch: 1.4492, r_shoulder_roll: 0.2, r_elbow: 0.9917, l_hip_yaw: -0.0436, l_hip_roll: 0.1078,
    l_hip_pitch: 0.5225, l_knee: 0.6885, l_ankle_pitch: 0.2007, l_ankle_roll: -0.084, r_hip_yaw: -0.0477, r_hip_roll: -0.0096, r_hip_pitch: 0.2502, r_knee: 0.6762, r_ankle_pitch: 0.4605, r_ankle_roll: 0.0335}
- beat: 13.375
  pose: {head_pan: -0.0694, head_tilt: -0.148, l_shoulder_pitch: 0.565, l_shoulder_roll: 0.2758, l_elbow: 1.9284, r_shoulder_pitch: 1.4489, r_shoulder_roll: 0.2, r_elbow: 0.9906, l_hip_yaw: -0.0399, l_hip_roll: 0.1047,
    l_hip_pitch: 0.5209, l_knee: 0.6873, l_ankle_pitch: 0.2009, l_ankle_roll: -0.0828, r_hip_yaw: -0.0439, r_hip_roll: -0.0127, r_hip_pitch: 0.2512, r_knee: 0.6776, r_ankle_pitch: 0.4606, r_ankle_roll: 0.0346}
- beat: 13.5
  pose: {head_pan: -0.0707, head_tilt: -0.1478, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.2751, l_elbow: 1.9278, r_shoulder_pitch: 1.4488, r_shoulder_roll: 0.2, r_elbow: 0.9895, l_hip_yaw: -0.0365, l_hip_roll: 0.1019,
    l_hip_pitch: 0.5191, l_knee: 0.6865, l_ankle_pitch: 0.2014, l_ankle_roll: -0.0817, r_hip_yaw: -0.0405, r_hip_roll: -0.0154, r_hip_pitch: 0.2517, r_knee: 0.6788, r_ankle_pitch: 0.4609, r_ankle_roll: 0.0356}
- beat: 13.625
  pose: {head_pan: -0.0728, head_tilt: -0.1494, l_shoulder_pitch: 0.564, l_shoulder_roll: 0.2744, l_elbow: 1.9273, r_shoulder_pitch: 1.4493, r_shoulder_roll: 0.2, r_elbow: 0.9886, l_hip_yaw: -0.0334, l_hip_roll: 0.0996,
    l_hip_pitch: 0.517, l_knee: 0.6863, l_ankle_pitch: 0.2023, l_ankle_roll: -0.0808, r_hip_yaw: -0.0373, r_hip_roll: -0.0177, r_hip_pitch: 0.2514, r_knee: 0.6798, r_ankle_pitch: 0.4612, r_ankle_roll: 0.0365}
- beat: 13.75
  pose: {head_pan: -0.0752, head_tilt: -0.152, l_shoulder_pitch: 0.5646, l_shoulder_roll: 0.2737, l_elbow: 1.927, r_shoulder_pitch: 1.45, r_shoulder_roll: 0.2, r_elbow: 0.9883, l_hip_yaw: -0.031, l_hip_roll: 0.0976,
    l_hip_pitch: 0.5147, l_knee: 0.6864, l_ankle_pitch: 0.2034, l_ankle_roll: -0.08, r_hip_yaw: -0.0347, r_hip_roll: -0.0196, r_hip_pitch: 0.2504, r_knee: 0.6807, r_ankle_pitch: 0.4618, r_ankle_roll: 0.0372}
- beat: 13.875
  pose: {head_pan: -0.0778, head_tilt: -0.1548, l_shoulder_pitch: 0.5656, l_shoulder_roll: 0.2726, l_elbow: 1.9269, r_shoulder_pitch: 1.4509, r_shoulder_roll: 0.2, r_elbow: 0.9885, l_hip_yaw: -0.0298, l_hip_roll: 0.0957,
    l_hip_pitch: 0.5126, l_knee: 0.6865, l_ankle_pitch: 0.2043, l_ankle_roll: -0.0793, r_hip_yaw: -0.0334, r_hip_roll: -0.0214, r_hip_pitch: 0.2492, r_knee: 0.6815, r_ankle_pitch: 0.4626, r_ankle_roll: 0.0379}
- beat: 14
  pose: {head_pan: -0.0806, head_tilt: -0.1575, l_shoulder_pitch: 0.567, l_shoulder_roll: 0.2714, l_elbow: 1.9266, r_shoulder_pitch: 1.4517, r_shoulder_roll: 0.2, r_elbow: 0.9889, l_hip_yaw: -0.0303, l_hip_roll: 0.0938,
    l_hip_pitch: 0.511, l_knee: 0.6863, l_ankle_pitch: 0.2047, l_ankle_roll: -0.0786, r_hip_yaw: -0.0337, r_hip_roll: -0.0234, r_hip_pitch: 0.2481, r_knee: 0.6825, r_ankle_pitch: 0.4637, r_ankle_roll: 0.0386}
- beat: 14.125
  pose: {head_pan: -0.0838, head_tilt: -0.1601, l_shoulder_pitch: 0.5682, l_shoulder_roll: 0.2707, l_elbow: 1.9261, r_shoulder_pitch: 1.4521, r_shoulder_roll: 0.2, r_elbow: 0.9894, l_hip_yaw: -0.0332, l_hip_roll: 0.0916,
    l_hip_pitch: 0.51, l_knee: 0.6855, l_ankle_pitch: 0.2042, l_ankle_roll: -0.0779, r_hip_yaw: -0.0365, r_hip_roll: -0.0256, r_hip_pitch: 0.247, r_knee: 0.6837, r_ankle_pitch: 0.4653, r_ankle_roll: 0.0393}
- beat: 14.25
  pose: {head_pan: -0.0874, head_tilt: -0.1629, l_shoulder_pitch: 0.5682, l_shoulder_roll: 0.2706, l_elbow: 1.9254, r_shoulder_pitch: 1.4516, r_shoulder_roll: 0.2, r_elbow: 0.9899, l_hip_yaw: -0.0379, l_hip_roll: 0.0891,
    l_hip_pitch: 0.5092, l_knee: 0.6843, l_ankle_pitch: 0.2031, l_ankle_roll: -0.0771, r_hip_yaw: -0.0412, r_hip_roll: -0.0282, r_hip_pitch: 0.246, r_knee: 0.6853, r_ankle_pitch: 0.4672, r_ankle_roll: 0.0402}
- beat: 14.375
  pose: {head_pan: -0.0905, head_tilt: -0.167, l_shoulder_pitch: 0.5667, l_shoulder_roll: 0.2709, l_elbow: 1.9239, r_shoulder_pitch: 1.4493, r_shoulder_roll: 0.2, r_elbow: 0.9899, l_hip_yaw: -0.0444, l_hip_roll: 0.0858,
    l_hip_pitch: 0.5087, l_knee: 0.6825, l_ankle_pitch: 0.2014, l_ankle_roll: -0.0761, r_hip_yaw: -0.0477, r_hip_roll: -0.0316, r_hip_pitch: 0.2451, r_knee: 0.6873, r_ankle_pitch: 0.4697, r_ankle_roll: 0.0413}
- beat: 14.5
  pose: {head_pan: -0.0916, head_tilt: -0.1718, l_shoulder_pitch: 0.5657, l_shoulder_roll: 0.2708, l_elbow: 1.9203, r_shoulder_pitch: 1.4457, r_shoulder_roll: 0.2, r_elbow: 0.9899, l_hip_yaw: -0.0525, l_hip_roll: 0.0821,
    l_hip_pitch: 0.5083, l_knee: 0.6803, l_ankle_pitch: 0.1992, l_ankle_roll: -0.075, r_hip_yaw: -0.0557, r_hip_roll: -0.0354, r_hip_pitch: 0.2441, r_knee: 0.6896, r_ankle_pitch: 0.4726, r_ankle_roll: 0.0425}
- beat: 14.625
  pose: {head_pan: -0.089, head_tilt: -0.1755, l_shoulder_pitch: 0.5678, l_shoulder_roll: 0.2691, l_elbow: 1.9127, r_shoulder_pitch: 1.4415, r_shoulder_roll: 0.2, r_elbow: 0.9894, l_hip_yaw: -0.0622, l_hip_roll: 0.0787,
    l_hip_pitch: 0.5083, l_knee: 0.678, l_ankle_pitch: 0.1966, l_ankle_roll: -0.0741, r_hip_yaw: -0.0654, r_hip_roll: -0.039, r_hip_pitch: 0.2429, r_knee: 0.6918, r_ankle_pitch: 0.4757, r_ankle_roll: 0.0437}
- beat: 14.75
  pose: {head_pan: -0.0832, head_tilt: -0.1768, l_shoulder_pitch: 0.5748, l_shoulder_roll: 0.2654, l_elbow: 1.8994, r_shoulder_pitch: 1.4375, r_shoulder_roll: 0.2, r_elbow: 0.9877, l_hip_yaw: -0.0736, l_hip_roll: 0.0764,
    l_hip_pitch: 0.5089, l_knee: 0.6762, l_ankle_pitch: 0.1938, l_ankle_roll: -0.0736, r_hip_yaw: -0.0767, r_hip_roll: -0.0416, r_hip_pitch: 0.2413, r_knee: 0.6937, r_ankle_pitch: 0.4788, r_ankle_roll: 0.0445}
- beat: 14.875
  pose: {head_pan: -0.0747, head_tilt: -0.1757, l_shoulder_pitch: 0.5901, l_shoulder_roll: 0.2592, l_elbow: 1.8758, r_shoulder_pitch: 1.434, r_shoulder_roll: 0.2, r_elbow: 0.9847, l_hip_yaw: -0.0877, l_hip_roll: 0.0759,
    l_hip_pitch: 0.5101, l_knee: 0.6753, l_ankle_pitch: 0.191, l_ankle_roll: -0.0738, r_hip_yaw: -0.0907, r_hip_roll: -0.0426, r_hip_pitch: 0.2385, r_knee: 0.6948, r_ankle_pitch: 0.482, r_ankle_roll: 0.0447}
- beat: 15
  pose: {head_pan: -0.0649, head_tilt: -0.1745, l_shoulder_pitch: 0.6152, l_shoulder_roll: 0.2517, l_elbow: 1.8398, r_shoulder_pitch: 1.431, r_shoulder_roll: 0.2, r_elbow: 0.9811, l_hip_yaw: -0.1051, l_hip_roll: 0.0773,
    l_hip_pitch: 0.5115, l_knee: 0.6755, l_ankle_pitch: 0.1884, l_ankle_roll: -0.0749, r_hip_yaw: -0.108, r_hip_roll: -0.0419, r_hip_pitch: 0.2337, r_knee: 0.6951, r_ankle_pitch: 0.4857, r_ankle_roll: 0.0443}
- beat: 15.125
  pose: {head_pan: -0.0552, head_tilt: -0.1746, l_shoulder_pitch: 0.6494, l_shoulder_roll: 0.2429, l_elbow: 1.7937, r_shoulder_pitch: 1.4278, r_shoulder_roll: 0.2, r_elbow: 0.9764, l_hip_yaw: -0.1252, l_hip_roll: 0.0802,
    l_hip_pitch: 0.5129, l_knee: 0.6769, l_ankle_pitch: 0.1861, l_ankle_roll: -0.0767, r_hip_yaw: -0.1279, r_hip_roll: -0.04, r_hip_pitch: 0.2271, r_knee: 0.6948, r_ankle_pitch: 0.4898, r_ankle_roll: 0.0435}
- beat: 15.25
  pose: {head_pan: -0.0463, head_tilt: -0.1755, l_shoulder_pitch: 0.6857, l_shoulder_roll: 0.2321, l_elbow: 1.7463, r_shoulder_pitch: 1.4244, r_shoulder_roll: 0.2, r_elbow: 0.9702, l_hip_yaw: -0.1455, l_hip_roll: 0.0834,
    l_hip_pitch: 0.5144, l_knee: 0.6785, l_ankle_pitch: 0.184, l_ankle_roll: -0.0786, r_hip_yaw: -0.1479, r_hip_roll: -0.0378, r_hip_pitch: 0.2203, r_knee: 0.6942, r_ankle_pitch: 0.4938, r_ankle_roll: 0.0426}
- beat: 15.375
  pose: {head_pan: -0.0384, head_tilt: -0.1762, l_shoulder_pitch: 0.7163, l_shoulder_roll: 0.2192, l_elbow: 1.7054, r_shoulder_pitch: 1.4212, r_shoulder_roll: 0.2, r_elbow: 0.9623, l_hip_yaw: -0.1634, l_hip_roll: 0.0861,
    l_hip_pitch: 0.5157, l_knee: 0.68, l_ankle_pitch: 0.1821, l_ankle_roll: -0.0803, r_hip_yaw: -0.1656, r_hip_roll: -0.0362, r_hip_pitch: 0.2142, r_knee: 0.6937, r_ankle_pitch: 0.4973, r_ankle_roll: 0.042}
- beat: 15.5
  pose: {head_pan: -0.0321, head_tilt: -0.1759, l_shoulder_pitch: 0.7368, l_shoulder_roll: 0.2063, l_elbow: 1.6751, r_shoulder_pitch: 1.419, r_shoulder_roll: 0.2, r_elbow: 0.9539, l_hip_yaw: -0.1779, l_hip_roll: 0.088,
    l_hip_pitch: 0.5164, l_knee: 0.6814, l_ankle_pitch: 0.1809, l_ankle_roll: -0.0815, r_hip_yaw: -0.1799, r_hip_roll: -0.0352, r_hip_pitch: 0.2088, r_knee: 0.6932, r_ankle_pitch: 0.5003, r_ankle_roll: 0.0417}
- beat: 15.625
  pose: {head_pan: -0.0279, head_tilt: -0.1744, l_shoulder_pitch: 0.7467, l_shoulder_roll: 0.1968, l_elbow: 1.6575, r_shoulder_pitch: 1.4175, r_shoulder_roll: 0.2, r_elbow: 0.9478, l_hip_yaw: -0.1889, l_hip_roll: 0.0894,
    l_hip_pitch: 0.5167, l_knee: 0.6829, l_ankle_pitch: 0.1804, l_ankle_roll: -0.0824, r_hip_yaw: -0.1906, r_hip_roll: -0.0345, r_hip_pitch: 0.2041, r_knee: 0.6926, r_ankle_pitch: 0.5027, r_ankle_roll: 0.0416}
- beat: 15.75
  pose: {head_pan: -0.0259, head_tilt: -0.1727, l_shoulder_pitch: 0.7461, l_shoulder_roll: 0.1936, l_elbow: 1.6529, r_shoulder_pitch: 1.4162, r_shoulder_roll: 0.2, r_elbow: 0.9451, l_hip_yaw: -0.196, l_hip_roll: 0.09,
    l_hip_pitch: 0.5163, l_knee: 0.6842, l_ankle_pitch: 0.1806, l_ankle_roll: -0.0829, r_hip_yaw: -0.1976, r_hip_roll: -0.0345, r_hip_pitch: 0.2004, r_knee: 0.6922, r_ankle_pitch: 0.5045, r_ankle_roll: 0.0416}
- beat: 15.875
  pose: {head_pan: -0.0254, head_tilt: -0.1722, l_shoulder_pitch: 0.7397, l_shoulder_roll: 0.1957, l_elbow: 1.6563, r_shoulder_pitch: 1.4144, r_shoulder_roll: 0.2, r_elbow: 0.9441, l_hip_yaw: -0.2, l_hip_roll: 0.0898,
    l_hip_pitch: 0.5154, l_knee: 0.6852, l_ankle_pitch: 0.1813, l_ankle_roll: -0.083, r_hip_yaw: -0.2014, r_hip_roll: -0.035, r_hip_pitch: 0.1974, r_knee: 0.692, r_ankle_pitch: 0.506, r_ankle_roll: 0.0418}
- beat: 16
  pose: {head_pan: -0.0257, head_tilt: -0.1728, l_shoulder_pitch: 0.7326, l_shoulder_roll: 0.2003, l_elbow: 1.6623, r_shoulder_pitch: 1.4127, r_shoulder_roll: 0.2, r_elbow: 0.9438, l_hip_yaw: -0.2016, l_hip_roll: 0.0893,
    l_hip_pitch: 0.5142, l_knee: 0.6861, l_ankle_pitch: 0.1822, l_ankle_roll: -0.083, r_hip_yaw: -0.2029, r_hip_roll: -0.0356, r_hip_pitch: 0.1953, r_knee: 0.6919, r_ankle_pitch: 0.5069, r_ankle_roll: 0.0419}
