# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_149_152
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 149-152, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0289, head_tilt: 0.0121, l_shoulder_pitch: 1.0962, l_shoulder_roll: 0.1632, l_elbow: 1.0185, r_shoulder_pitch: 0.8812, r_shoulder_roll: -0.3152, r_elbow: 2.28, l_hip_yaw: 0.1229, l_hip_roll: -0.0277,
    l_hip_pitch: 0.1149, l_knee: 0.6911, l_ankle_pitch: 0.5598, l_ankle_roll: 0.0437, r_hip_yaw: 0.1213, r_hip_roll: 0.0681, r_hip_pitch: 0.5113, r_knee: 0.7019, r_ankle_pitch: 0.1742, r_ankle_roll: -0.0522}
- beat: 0.125
  pose: {head_pan: -0.033, head_tilt: 0.0127, l_shoulder_pitch: 1.0977, l_shoulder_roll: 0.1664, l_elbow: 1.0281, r_shoulder_pitch: 0.8838, r_shoulder_roll: -0.3135, r_elbow: 2.2811, l_hip_yaw: 0.1304,
    l_hip_roll: -0.0307, l_hip_pitch: 0.1192, l_knee: 0.6898, l_ankle_pitch: 0.5584, l_ankle_roll: 0.0447, r_hip_yaw: 0.1293, r_hip_roll: 0.0648, r_hip_pitch: 0.518, r_knee: 0.6999, r_ankle_pitch: 0.1697,
    r_ankle_roll: -0.0508}
- beat: 0.25
  pose: {head_pan: -0.0365, head_tilt: 0.0125, l_shoulder_pitch: 1.0965, l_shoulder_roll: 0.1695, l_elbow: 1.0359, r_shoulder_pitch: 0.8807, r_shoulder_roll: -0.3102, r_elbow: 2.282, l_hip_yaw: 0.1395,
    l_hip_roll: -0.0333, l_hip_pitch: 0.1252, l_knee: 0.6891, l_ankle_pitch: 0.557, l_ankle_roll: 0.0455, r_hip_yaw: 0.1388, r_hip_roll: 0.0617, r_hip_pitch: 0.5258, r_knee: 0.6965, r_ankle_pitch: 0.1638,
    r_ankle_roll: -0.0495}
- beat: 0.375
  pose: {head_pan: -0.04, head_tilt: 0.012, l_shoulder_pitch: 1.0942, l_shoulder_roll: 0.1722, l_elbow: 1.0381, r_shoulder_pitch: 0.8826, r_shoulder_roll: -0.3066, r_elbow: 2.2801, l_hip_yaw: 0.1509, l_hip_roll: -0.0375,
    l_hip_pitch: 0.1306, l_knee: 0.6875, l_ankle_pitch: 0.5554, l_ankle_roll: 0.0469, r_hip_yaw: 0.1507, r_hip_roll: 0.0569, r_hip_pitch: 0.5347, r_knee: 0.6939, r_ankle_pitch: 0.1577, r_ankle_roll: -0.0475}
- beat: 0.5
  pose: {head_pan: -0.0452, head_tilt: 0.0109, l_shoulder_pitch: 1.0917, l_shoulder_roll: 0.1759, l_elbow: 1.0382, r_shoulder_pitch: 0.8936, r_shoulder_roll: -0.3022, r_elbow: 2.2756, l_hip_yaw: 0.1657,
    l_hip_roll: -0.0438, l_hip_pitch: 0.1341, l_knee: 0.6844, l_ankle_pitch: 0.5537, l_ankle_roll: 0.049, r_hip_yaw: 0.166, r_hip_roll: 0.0498, r_hip_pitch: 0.5446, r_knee: 0.693, r_ankle_pitch: 0.1519,
    r_ankle_roll: -0.0446}
- beat: 0.625
  pose: {head_pan: -0.0527, head_tilt: 0.009, l_shoulder_pitch: 1.0927, l_shoulder_roll: 0.1834, l_elbow: 1.0356, r_shoulder_pitch: 0.907, r_shoulder_roll: -0.2959, r_elbow: 2.2719, l_hip_yaw: 0.1845, l_hip_roll: -0.0506,
    l_hip_pitch: 0.1368, l_knee: 0.681, l_ankle_pitch: 0.5526, l_ankle_roll: 0.0511, r_hip_yaw: 0.1853, r_hip_roll: 0.0417, r_hip_pitch: 0.5553, r_knee: 0.6922, r_ankle_pitch: 0.1454, r_ankle_roll: -0.0412}
- beat: 0.75
  pose: {head_pan: -0.0611, head_tilt: 0.0064, l_shoulder_pitch: 1.1015, l_shoulder_roll: 0.1931, l_elbow: 1.027, r_shoulder_pitch: 0.9134, r_shoulder_roll: -0.2877, r_elbow: 2.2702, l_hip_yaw: 0.2044,
    l_hip_roll: -0.0559, l_hip_pitch: 0.1414, l_knee: 0.6792, l_ankle_pitch: 0.5521, l_ankle_roll: 0.0527, r_hip_yaw: 0.2057, r_hip_roll: 0.035, r_hip_pitch: 0.5662, r_knee: 0.689, r_ankle_pitch: 0.1371,
    r_ankle_roll: -0.0383}
- beat: 0.875
  pose: {head_pan: -0.0678, head_tilt: 0.0037, l_shoulder_pitch: 1.1158, l_shoulder_roll: 0.2018, l_elbow: 1.018, r_shoulder_pitch: 0.9114, r_shoulder_roll: -0.279, r_elbow: 2.2677, l_hip_yaw: 0.2191, l_hip_roll: -0.0602,
    l_hip_pitch: 0.1488, l_knee: 0.6788, l_ankle_pitch: 0.551, l_ankle_roll: 0.0538, r_hip_yaw: 0.221, r_hip_roll: 0.0296, r_hip_pitch: 0.5764, r_knee: 0.6839, r_ankle_pitch: 0.1284, r_ankle_roll: -0.036}
- beat: 1
  pose: {head_pan: -0.0722, head_tilt: 0.0019, l_shoulder_pitch: 1.1286, l_shoulder_roll: 0.211, l_elbow: 1.02, r_shoulder_pitch: 0.9131, r_shoulder_roll: -0.2713, r_elbow: 2.2603, l_hip_yaw: 0.2246, l_hip_roll: -0.0668,
    l_hip_pitch: 0.1564, l_knee: 0.6769, l_ankle_pitch: 0.5476, l_ankle_roll: 0.0559, r_hip_yaw: 0.227, r_hip_roll: 0.0225, r_hip_pitch: 0.5856, r_knee: 0.6811, r_ankle_pitch: 0.1226, r_ankle_roll: -0.0334}
- beat: 1.125
  pose: {head_pan: -0.0758, head_tilt: 0.002, l_shoulder_pitch: 1.1374, l_shoulder_roll: 0.2229, l_elbow: 1.0352, r_shoulder_pitch: 0.9247, r_shoulder_roll: -0.2631, r_elbow: 2.2499, l_hip_yaw: 0.2203,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1647, l_knee: 0.6735, l_ankle_pitch: 0.5418, l_ankle_roll: 0.0586, r_hip_yaw: 0.2232, r_hip_roll: 0.0142, r_hip_pitch: 0.5936, r_knee: 0.6803, r_ankle_pitch: 0.1196,
    r_ankle_roll: -0.0309}
- beat: 1.25
  pose: {head_pan: -0.0791, head_tilt: 0.004, l_shoulder_pitch: 1.1414, l_shoulder_roll: 0.2331, l_elbow: 1.0555, r_shoulder_pitch: 0.9335, r_shoulder_roll: -0.2522, r_elbow: 2.2434, l_hip_yaw: 0.2051,
    l_hip_roll: -0.0812, l_hip_pitch: 0.1751, l_knee: 0.6713, l_ankle_pitch: 0.5349, l_ankle_roll: 0.0604, r_hip_yaw: 0.2087, r_hip_roll: 0.0092, r_hip_pitch: 0.599, r_knee: 0.6787, r_ankle_pitch: 0.1183,
    r_ankle_roll: -0.03}
- beat: 1.375
  pose: {head_pan: -0.0807, head_tilt: 0.007, l_shoulder_pitch: 1.1367, l_shoulder_roll: 0.2382, l_elbow: 1.0705, r_shoulder_pitch: 0.9288, r_shoulder_roll: -0.242, r_elbow: 2.2435, l_hip_yaw: 0.1808, l_hip_roll: -0.0832,
    l_hip_pitch: 0.1845, l_knee: 0.6706, l_ankle_pitch: 0.5284, l_ankle_roll: 0.061, r_hip_yaw: 0.1847, r_hip_roll: 0.0087, r_hip_pitch: 0.5995, r_knee: 0.6776, r_ankle_pitch: 0.1202, r_ankle_roll: -0.031}
- beat: 1.5
  pose: {head_pan: -0.08, head_tilt: 0.0102, l_shoulder_pitch: 1.1184, l_shoulder_roll: 0.2398, l_elbow: 1.0742, r_shoulder_pitch: 0.9138, r_shoulder_roll: -0.2373, r_elbow: 2.247, l_hip_yaw: 0.1486, l_hip_roll: -0.0818,
    l_hip_pitch: 0.1868, l_knee: 0.67, l_ankle_pitch: 0.5234, l_ankle_roll: 0.0603, r_hip_yaw: 0.1524, r_hip_roll: 0.0119, r_hip_pitch: 0.5924, r_knee: 0.681, r_ankle_pitch: 0.1287, r_ankle_roll: -0.0335}
- beat: 1.625
  pose: {head_pan: -0.0794, head_tilt: 0.0131, l_shoulder_pitch: 1.09, l_shoulder_roll: 0.2407, l_elbow: 1.0687, r_shoulder_pitch: 0.8985, r_shoulder_roll: -0.2376, r_elbow: 2.2476, l_hip_yaw: 0.1124, l_hip_roll: -0.0784,
    l_hip_pitch: 0.181, l_knee: 0.6693, l_ankle_pitch: 0.5206, l_ankle_roll: 0.0589, r_hip_yaw: 0.1155, r_hip_roll: 0.0171, r_hip_pitch: 0.5779, r_knee: 0.6891, r_ankle_pitch: 0.1435, r_ankle_roll: -0.0366}
- beat: 1.75
  pose: {head_pan: -0.0805, head_tilt: 0.015, l_shoulder_pitch: 1.0559, l_shoulder_roll: 0.2411, l_elbow: 1.0583, r_shoulder_pitch: 0.8853, r_shoulder_roll: -0.241, r_elbow: 2.2424, l_hip_yaw: 0.0746, l_hip_roll: -0.0764,
    l_hip_pitch: 0.1663, l_knee: 0.6673, l_ankle_pitch: 0.5198, l_ankle_roll: 0.0579, r_hip_yaw: 0.0764, r_hip_roll: 0.0204, r_hip_pitch: 0.5577, r_knee: 0.7034, r_ankle_pitch: 0.1644, r_ankle_roll: -0.0389}
- beat: 1.875
  pose: {head_pan: -0.0824, head_tilt: 0.0147, l_shoulder_pitch: 1.025, l_shoulder_roll: 0.2431, l_elbow: 1.0472, r_shoulder_pitch: 0.8709, r_shoulder_roll: -0.2447, r_elbow: 2.2357, l_hip_yaw: 0.0379,
    l_hip_roll: -0.0781, l_hip_pitch: 0.1467, l_knee: 0.6636, l_ankle_pitch: 0.5195, l_ankle_roll: 0.058, r_hip_yaw: 0.0381, r_hip_roll: 0.0195, r_hip_pitch: 0.5359, r_knee: 0.7218, r_ankle_pitch: 0.1885,
    r_ankle_roll: -0.0396}
- beat: 2
  pose: {head_pan: -0.0831, head_tilt: 0.0128, l_shoulder_pitch: 1.0111, l_shoulder_roll: 0.2487, l_elbow: 1.0336, r_shoulder_pitch: 0.8546, r_shoulder_roll: -0.2436, r_elbow: 2.2317, l_hip_yaw: 0.0029,
    l_hip_roll: -0.0808, l_hip_pitch: 0.1276, l_knee: 0.6609, l_ankle_pitch: 0.52, l_ankle_roll: 0.0582, r_hip_yaw: 0.0016, r_hip_roll: 0.017, r_hip_pitch: 0.514, r_knee: 0.739, r_ankle_pitch: 0.2117, r_ankle_roll: -0.0396}
- beat: 2.125
  pose: {head_pan: -0.0813, head_tilt: 0.0113, l_shoulder_pitch: 1.011, l_shoulder_roll: 0.2527, l_elbow: 1.0222, r_shoulder_pitch: 0.839, r_shoulder_roll: -0.2354, r_elbow: 2.2301, l_hip_yaw: -0.0314,
    l_hip_roll: -0.0826, l_hip_pitch: 0.1134, l_knee: 0.6603, l_ankle_pitch: 0.5202, l_ankle_roll: 0.058, r_hip_yaw: -0.034, r_hip_roll: 0.0151, r_hip_pitch: 0.4941, r_knee: 0.7517, r_ankle_pitch: 0.2312,
    r_ankle_roll: -0.0397}
- beat: 2.25
  pose: {head_pan: -0.0781, head_tilt: 0.0096, l_shoulder_pitch: 1.0136, l_shoulder_roll: 0.2519, l_elbow: 1.0221, r_shoulder_pitch: 0.8262, r_shoulder_roll: -0.226, r_elbow: 2.2308, l_hip_yaw: -0.0652,
    l_hip_roll: -0.0847, l_hip_pitch: 0.1064, l_knee: 0.6604, l_ankle_pitch: 0.5187, l_ankle_roll: 0.0578, r_hip_yaw: -0.0686, r_hip_roll: 0.0123, r_hip_pitch: 0.4786, r_knee: 0.7597, r_ankle_pitch: 0.2459,
    r_ankle_roll: -0.0393}
- beat: 2.375
  pose: {head_pan: -0.0753, head_tilt: 0.0071, l_shoulder_pitch: 1.012, l_shoulder_roll: 0.2502, l_elbow: 1.0304, r_shoulder_pitch: 0.8181, r_shoulder_roll: -0.2223, r_elbow: 2.2314, l_hip_yaw: -0.0982,
    l_hip_roll: -0.0871, l_hip_pitch: 0.1045, l_knee: 0.6607, l_ankle_pitch: 0.5157, l_ankle_roll: 0.0577, r_hip_yaw: -0.102, r_hip_roll: 0.0089, r_hip_pitch: 0.4671, r_knee: 0.7646, r_ankle_pitch: 0.2572,
    r_ankle_roll: -0.0383}
- beat: 2.5
  pose: {head_pan: -0.0735, head_tilt: 0.0047, l_shoulder_pitch: 1.0082, l_shoulder_roll: 0.2496, l_elbow: 1.04, r_shoulder_pitch: 0.8153, r_shoulder_roll: -0.2239, r_elbow: 2.2301, l_hip_yaw: -0.1283,
    l_hip_roll: -0.0882, l_hip_pitch: 0.1073, l_knee: 0.6616, l_ankle_pitch: 0.5119, l_ankle_roll: 0.0571, r_hip_yaw: -0.1323, r_hip_roll: 0.0064, r_hip_pitch: 0.4592, r_knee: 0.766, r_ankle_pitch: 0.2646,
    r_ankle_roll: -0.0375}
- beat: 2.625
  pose: {head_pan: -0.072, head_tilt: 0.0037, l_shoulder_pitch: 1.0054, l_shoulder_roll: 0.2497, l_elbow: 1.0479, r_shoulder_pitch: 0.8145, r_shoulder_roll: -0.2261, r_elbow: 2.2291, l_hip_yaw: -0.1531,
    l_hip_roll: -0.0876, l_hip_pitch: 0.1132, l_knee: 0.663, l_ankle_pitch: 0.5081, l_ankle_roll: 0.0561, r_hip_yaw: -0.157, r_hip_roll: 0.0058, r_hip_pitch: 0.4547, r_knee: 0.7644, r_ankle_pitch: 0.2681,
    r_ankle_roll: -0.0373}
- beat: 2.75
  pose: {head_pan: -0.0703, head_tilt: 0.0029, l_shoulder_pitch: 1.0056, l_shoulder_roll: 0.251, l_elbow: 1.0539, r_shoulder_pitch: 0.8133, r_shoulder_roll: -0.2265, r_elbow: 2.23, l_hip_yaw: -0.1685, l_hip_roll: -0.0846,
    l_hip_pitch: 0.121, l_knee: 0.665, l_ankle_pitch: 0.5051, l_ankle_roll: 0.0545, r_hip_yaw: -0.172, r_hip_roll: 0.0079, r_hip_pitch: 0.4539, r_knee: 0.7599, r_ankle_pitch: 0.2674, r_ankle_roll: -0.038}
- beat: 2.875
  pose: {head_pan: -0.0684, head_tilt: -0.0002, l_shoulder_pitch: 1.0098, l_shoulder_roll: 0.2527, l_elbow: 1.0572, r_shoulder_pitch: 0.8108, r_shoulder_roll: -0.2254, r_elbow: 2.2317, l_hip_yaw: -0.1718,
    l_hip_roll: -0.0788, l_hip_pitch: 0.1293, l_knee: 0.6679, l_ankle_pitch: 0.5041, l_ankle_roll: 0.0524, r_hip_yaw: -0.175, r_hip_roll: 0.0135, r_hip_pitch: 0.4561, r_knee: 0.7529, r_ankle_pitch: 0.2624,
    r_ankle_roll: -0.04}
- beat: 3
  pose: {head_pan: -0.0656, head_tilt: -0.0056, l_shoulder_pitch: 1.0169, l_shoulder_roll: 0.2518, l_elbow: 1.0585, r_shoulder_pitch: 0.8081, r_shoulder_roll: -0.2248, r_elbow: 2.2329, l_hip_yaw: -0.1619,
    l_hip_roll: -0.0704, l_hip_pitch: 0.1368, l_knee: 0.6722, l_ankle_pitch: 0.5056, l_ankle_roll: 0.0499, r_hip_yaw: -0.1647, r_hip_roll: 0.0225, r_hip_pitch: 0.4604, r_knee: 0.7436, r_ankle_pitch: 0.2534,
    r_ankle_roll: -0.0431}
- beat: 3.125
  pose: {head_pan: -0.0621, head_tilt: -0.0106, l_shoulder_pitch: 1.0235, l_shoulder_roll: 0.2468, l_elbow: 1.0601, r_shoulder_pitch: 0.8083, r_shoulder_roll: -0.2278, r_elbow: 2.2348, l_hip_yaw: -0.1403,
    l_hip_roll: -0.0614, l_hip_pitch: 0.1429, l_knee: 0.6768, l_ankle_pitch: 0.5092, l_ankle_roll: 0.0476, r_hip_yaw: -0.1427, r_hip_roll: 0.0327, r_hip_pitch: 0.4669, r_knee: 0.7333, r_ankle_pitch: 0.2417,
    r_ankle_roll: -0.0465}
- beat: 3.25
  pose: {head_pan: -0.0586, head_tilt: -0.0136, l_shoulder_pitch: 1.0284, l_shoulder_roll: 0.239, l_elbow: 1.0625, r_shoulder_pitch: 0.8132, r_shoulder_roll: -0.2339, r_elbow: 2.238, l_hip_yaw: -0.1104,
    l_hip_roll: -0.0536, l_hip_pitch: 0.1474, l_knee: 0.6809, l_ankle_pitch: 0.5139, l_ankle_roll: 0.0461, r_hip_yaw: -0.1123, r_hip_roll: 0.0419, r_hip_pitch: 0.4753, r_knee: 0.7236, r_ankle_pitch: 0.2287,
    r_ankle_roll: -0.0494}
- beat: 3.375
  pose: {head_pan: -0.0565, head_tilt: -0.0142, l_shoulder_pitch: 1.0357, l_shoulder_roll: 0.2315, l_elbow: 1.0646, r_shoulder_pitch: 0.8239, r_shoulder_roll: -0.2396, r_elbow: 2.242, l_hip_yaw: -0.076,
    l_hip_roll: -0.0472, l_hip_pitch: 0.1513, l_knee: 0.6845, l_ankle_pitch: 0.519, l_ankle_roll: 0.0451, r_hip_yaw: -0.0774, r_hip_roll: 0.0495, r_hip_pitch: 0.4852, r_knee: 0.7143, r_ankle_pitch: 0.2149,
    r_ankle_roll: -0.0516}
- beat: 3.5
  pose: {head_pan: -0.056, head_tilt: -0.0125, l_shoulder_pitch: 1.0505, l_shoulder_roll: 0.2261, l_elbow: 1.0667, r_shoulder_pitch: 0.8383, r_shoulder_roll: -0.2425, r_elbow: 2.2457, l_hip_yaw: -0.0422,
    l_hip_roll: -0.0409, l_hip_pitch: 0.1573, l_knee: 0.6885, l_ankle_pitch: 0.5237, l_ankle_roll: 0.044, r_hip_yaw: -0.0429, r_hip_roll: 0.0566, r_hip_pitch: 0.4961, r_knee: 0.7038, r_ankle_pitch: 0.2002,
    r_ankle_roll: -0.0535}
- beat: 3.625
  pose: {head_pan: -0.0567, head_tilt: -0.0097, l_shoulder_pitch: 1.0726, l_shoulder_roll: 0.2219, l_elbow: 1.069, r_shoulder_pitch: 0.8518, r_shoulder_roll: -0.2447, r_elbow: 2.2483, l_hip_yaw: -0.0128,
    l_hip_roll: -0.0351, l_hip_pitch: 0.1657, l_knee: 0.693, l_ankle_pitch: 0.5273, l_ankle_roll: 0.0427, r_hip_yaw: -0.0128, r_hip_roll: 0.0628, r_hip_pitch: 0.5071, r_knee: 0.6924, r_ankle_pitch: 0.1853,
    r_ankle_roll: -0.0552}
- beat: 3.75
  pose: {head_pan: -0.058, head_tilt: -0.0077, l_shoulder_pitch: 1.0932, l_shoulder_roll: 0.2167, l_elbow: 1.0717, r_shoulder_pitch: 0.8597, r_shoulder_roll: -0.2484, r_elbow: 2.25, l_hip_yaw: 0.0119, l_hip_roll: -0.0319,
    l_hip_pitch: 0.1745, l_knee: 0.6962, l_ankle_pitch: 0.5294, l_ankle_roll: 0.0422, r_hip_yaw: 0.0127, r_hip_roll: 0.0661, r_hip_pitch: 0.5183, r_knee: 0.6827, r_ankle_pitch: 0.172, r_ankle_roll: -0.0557}
- beat: 3.875
  pose: {head_pan: -0.06, head_tilt: -0.0076, l_shoulder_pitch: 1.1023, l_shoulder_roll: 0.2122, l_elbow: 1.0756, r_shoulder_pitch: 0.8563, r_shoulder_roll: -0.25, r_elbow: 2.2506, l_hip_yaw: 0.0333, l_hip_roll: -0.033,
    l_hip_pitch: 0.1817, l_knee: 0.6966, l_ankle_pitch: 0.5297, l_ankle_roll: 0.0431, r_hip_yaw: 0.0348, r_hip_roll: 0.0647, r_hip_pitch: 0.5298, r_knee: 0.6763, r_ankle_pitch: 0.1613, r_ankle_roll: -0.0547}
- beat: 4
  pose: {head_pan: -0.0626, head_tilt: -0.0102, l_shoulder_pitch: 1.1002, l_shoulder_roll: 0.2127, l_elbow: 1.0788, r_shoulder_pitch: 0.8431, r_shoulder_roll: -0.2469, r_elbow: 2.2512, l_hip_yaw: 0.0546,
    l_hip_roll: -0.0367, l_hip_pitch: 0.1859, l_knee: 0.6951, l_ankle_pitch: 0.5299, l_ankle_roll: 0.0446, r_hip_yaw: 0.0566, r_hip_roll: 0.0607, r_hip_pitch: 0.5407, r_knee: 0.6729, r_ankle_pitch: 0.1529,
    r_ankle_roll: -0.0528}
- beat: 4.125
  pose: {head_pan: -0.0662, head_tilt: -0.0134, l_shoulder_pitch: 1.095, l_shoulder_roll: 0.2203, l_elbow: 1.0786, r_shoulder_pitch: 0.8305, r_shoulder_roll: -0.2439, r_elbow: 2.2542, l_hip_yaw: 0.0776,
    l_hip_roll: -0.0419, l_hip_pitch: 0.1878, l_knee: 0.6926, l_ankle_pitch: 0.5303, l_ankle_roll: 0.0465, r_hip_yaw: 0.0801, r_hip_roll: 0.0549, r_hip_pitch: 0.5513, r_knee: 0.6711, r_ankle_pitch: 0.1454,
    r_ankle_roll: -0.0504}
- beat: 4.25
  pose: {head_pan: -0.0718, head_tilt: -0.0143, l_shoulder_pitch: 1.0943, l_shoulder_roll: 0.2303, l_elbow: 1.0789, r_shoulder_pitch: 0.8259, r_shoulder_roll: -0.2437, r_elbow: 2.259, l_hip_yaw: 0.103,
    l_hip_roll: -0.0478, l_hip_pitch: 0.1926, l_knee: 0.6906, l_ankle_pitch: 0.5304, l_ankle_roll: 0.0486, r_hip_yaw: 0.1061, r_hip_roll: 0.0482, r_hip_pitch: 0.5643, r_knee: 0.6673, r_ankle_pitch: 0.1354,
    r_ankle_roll: -0.0475}
- beat: 4.375
  pose: {head_pan: -0.0799, head_tilt: -0.0139, l_shoulder_pitch: 1.0956, l_shoulder_roll: 0.2398, l_elbow: 1.0849, r_shoulder_pitch: 0.8199, r_shoulder_roll: -0.2429, r_elbow: 2.2655, l_hip_yaw: 0.1311,
    l_hip_roll: -0.0528, l_hip_pitch: 0.2042, l_knee: 0.6912, l_ankle_pitch: 0.5304, l_ankle_roll: 0.0503, r_hip_yaw: 0.1352, r_hip_roll: 0.042, r_hip_pitch: 0.5809, r_knee: 0.6579, r_ankle_pitch: 0.1204,
    r_ankle_roll: -0.0446}
- beat: 4.5
  pose: {head_pan: -0.0883, head_tilt: -0.0144, l_shoulder_pitch: 1.0944, l_shoulder_roll: 0.2488, l_elbow: 1.092, r_shoulder_pitch: 0.8028, r_shoulder_roll: -0.2417, r_elbow: 2.2736, l_hip_yaw: 0.1584,
    l_hip_roll: -0.0555, l_hip_pitch: 0.2189, l_knee: 0.6944, l_ankle_pitch: 0.5311, l_ankle_roll: 0.0511, r_hip_yaw: 0.1636, r_hip_roll: 0.0378, r_hip_pitch: 0.5973, r_knee: 0.6451, r_ankle_pitch: 0.1034,
    r_ankle_roll: -0.0423}
- beat: 4.625
  pose: {head_pan: -0.094, head_tilt: -0.0159, l_shoulder_pitch: 1.0893, l_shoulder_roll: 0.2552, l_elbow: 1.0908, r_shoulder_pitch: 0.782, r_shoulder_roll: -0.2457, r_elbow: 2.2813, l_hip_yaw: 0.1799,
    l_hip_roll: -0.0571, l_hip_pitch: 0.2303, l_knee: 0.6978, l_ankle_pitch: 0.5324, l_ankle_roll: 0.0515, r_hip_yaw: 0.1859, r_hip_roll: 0.0349, r_hip_pitch: 0.6093, r_knee: 0.6348, r_ankle_pitch: 0.0902,
    r_ankle_roll: -0.0406}
- beat: 4.75
  pose: {head_pan: -0.0973, head_tilt: -0.0177, l_shoulder_pitch: 1.0816, l_shoulder_roll: 0.2572, l_elbow: 1.0808, r_shoulder_pitch: 0.7719, r_shoulder_roll: -0.2539, r_elbow: 2.2868, l_hip_yaw: 0.1942,
    l_hip_roll: -0.0592, l_hip_pitch: 0.2339, l_knee: 0.6986, l_ankle_pitch: 0.5336, l_ankle_roll: 0.0523, r_hip_yaw: 0.2005, r_hip_roll: 0.0318, r_hip_pitch: 0.6156, r_knee: 0.6307, r_ankle_pitch: 0.0839,
    r_ankle_roll: -0.039}
- beat: 4.875
  pose: {head_pan: -0.0993, head_tilt: -0.0192, l_shoulder_pitch: 1.0708, l_shoulder_roll: 0.2556, l_elbow: 1.0681, r_shoulder_pitch: 0.7752, r_shoulder_roll: -0.2593, r_elbow: 2.2912, l_hip_yaw: 0.2014,
    l_hip_roll: -0.0608, l_hip_pitch: 0.2258, l_knee: 0.696, l_ankle_pitch: 0.5354, l_ankle_roll: 0.0529, r_hip_yaw: 0.2073, r_hip_roll: 0.0297, r_hip_pitch: 0.6138, r_knee: 0.6356, r_ankle_pitch: 0.0869,
    r_ankle_roll: -0.0379}
- beat: 5
  pose: {head_pan: -0.0998, head_tilt: -0.0191, l_shoulder_pitch: 1.0584, l_shoulder_roll: 0.2518, l_elbow: 1.0582, r_shoulder_pitch: 0.7824, r_shoulder_roll: -0.261, r_elbow: 2.2968, l_hip_yaw: 0.2038,
    l_hip_roll: -0.0618, l_hip_pitch: 0.206, l_knee: 0.6903, l_ankle_pitch: 0.5385, l_ankle_roll: 0.0533, r_hip_yaw: 0.2087, r_hip_roll: 0.0287, r_hip_pitch: 0.6046, r_knee: 0.6489, r_ankle_pitch: 0.0984,
    r_ankle_roll: -0.0374}
- beat: 5.125
  pose: {head_pan: -0.0981, head_tilt: -0.0161, l_shoulder_pitch: 1.0482, l_shoulder_roll: 0.2452, l_elbow: 1.0532, r_shoulder_pitch: 0.7869, r_shoulder_roll: -0.2633, r_elbow: 2.3024, l_hip_yaw: 0.203,
    l_hip_roll: -0.0639, l_hip_pitch: 0.178, l_knee: 0.6818, l_ankle_pitch: 0.5421, l_ankle_roll: 0.0541, r_hip_yaw: 0.2064, r_hip_roll: 0.0269, r_hip_pitch: 0.5908, r_knee: 0.6692, r_ankle_pitch: 0.1165,
    r_ankle_roll: -0.0368}
- beat: 5.25
  pose: {head_pan: -0.0951, head_tilt: -0.0118, l_shoulder_pitch: 1.0426, l_shoulder_roll: 0.2376, l_elbow: 1.0542, r_shoulder_pitch: 0.7879, r_shoulder_roll: -0.267, r_elbow: 2.3046, l_hip_yaw: 0.2016,
    l_hip_roll: -0.0692, l_hip_pitch: 0.1475, l_knee: 0.6713, l_ankle_pitch: 0.545, l_ankle_roll: 0.0561, r_hip_yaw: 0.2035, r_hip_roll: 0.0219, r_hip_pitch: 0.5775, r_knee: 0.6934, r_ankle_pitch: 0.1371,
    r_ankle_roll: -0.035}
- beat: 5.375
  pose: {head_pan: -0.0933, head_tilt: -0.0096, l_shoulder_pitch: 1.0433, l_shoulder_roll: 0.234, l_elbow: 1.0575, r_shoulder_pitch: 0.787, r_shoulder_roll: -0.2679, r_elbow: 2.3026, l_hip_yaw: 0.2039,
    l_hip_roll: -0.0769, l_hip_pitch: 0.1195, l_knee: 0.6607, l_ankle_pitch: 0.5473, l_ankle_roll: 0.0588, r_hip_yaw: 0.2045, r_hip_roll: 0.0141, r_hip_pitch: 0.5677, r_knee: 0.7172, r_ankle_pitch: 0.1557,
    r_ankle_roll: -0.0322}
- beat: 5.5
  pose: {head_pan: -0.0931, head_tilt: -0.0093, l_shoulder_pitch: 1.0487, l_shoulder_roll: 0.2339, l_elbow: 1.0575, r_shoulder_pitch: 0.7856, r_shoulder_roll: -0.264, r_elbow: 2.2989, l_hip_yaw: 0.2118,
    l_hip_roll: -0.0834, l_hip_pitch: 0.0979, l_knee: 0.6527, l_ankle_pitch: 0.55, l_ankle_roll: 0.061, r_hip_yaw: 0.2113, r_hip_roll: 0.0071, r_hip_pitch: 0.5621, r_knee: 0.7355, r_ankle_pitch: 0.1686,
    r_ankle_roll: -0.0295}
- beat: 5.625
  pose: {head_pan: -0.0928, head_tilt: -0.0095, l_shoulder_pitch: 1.0511, l_shoulder_roll: 0.2322, l_elbow: 1.0579, r_shoulder_pitch: 0.7845, r_shoulder_roll: -0.259, r_elbow: 2.2961, l_hip_yaw: 0.2236,
    l_hip_roll: -0.0872, l_hip_pitch: 0.0841, l_knee: 0.648, l_ankle_pitch: 0.5527, l_ankle_roll: 0.0622, r_hip_yaw: 0.2226, r_hip_roll: 0.0025, r_hip_pitch: 0.5604, r_knee: 0.7463, r_ankle_pitch: 0.1748,
    r_ankle_roll: -0.0274}
- beat: 5.75
  pose: {head_pan: -0.0921, head_tilt: -0.0096, l_shoulder_pitch: 1.0441, l_shoulder_roll: 0.2287, l_elbow: 1.0638, r_shoulder_pitch: 0.7835, r_shoulder_roll: -0.258, r_elbow: 2.296, l_hip_yaw: 0.239, l_hip_roll: -0.0895,
    l_hip_pitch: 0.0771, l_knee: 0.6453, l_ankle_pitch: 0.5551, l_ankle_roll: 0.0629, r_hip_yaw: 0.2378, r_hip_roll: -0.0012, r_hip_pitch: 0.5625, r_knee: 0.751, r_ankle_pitch: 0.1754, r_ankle_roll: -0.0254}
- beat: 5.875
  pose: {head_pan: -0.0921, head_tilt: -0.0094, l_shoulder_pitch: 1.0324, l_shoulder_roll: 0.2268, l_elbow: 1.0699, r_shoulder_pitch: 0.7834, r_shoulder_roll: -0.2606, r_elbow: 2.2971, l_hip_yaw: 0.258,
    l_hip_roll: -0.0907, l_hip_pitch: 0.0741, l_knee: 0.6439, l_ankle_pitch: 0.5575, l_ankle_roll: 0.0632, r_hip_yaw: 0.2569, r_hip_roll: -0.004, r_hip_pitch: 0.5672, r_knee: 0.7516, r_ankle_pitch: 0.1721,
    r_ankle_roll: -0.0235}
- beat: 6
  pose: {head_pan: -0.0937, head_tilt: -0.009, l_shoulder_pitch: 1.0259, l_shoulder_roll: 0.2275, l_elbow: 1.0684, r_shoulder_pitch: 0.7855, r_shoulder_roll: -0.2625, r_elbow: 2.2977, l_hip_yaw: 0.2822,
    l_hip_roll: -0.089, l_hip_pitch: 0.0748, l_knee: 0.6448, l_ankle_pitch: 0.5608, l_ankle_roll: 0.0622, r_hip_yaw: 0.2814, r_hip_roll: -0.0048, r_hip_pitch: 0.5736, r_knee: 0.7469, r_ankle_pitch: 0.1641,
    r_ankle_roll: -0.022}
- beat: 6.125
  pose: {head_pan: -0.0961, head_tilt: -0.0084, l_shoulder_pitch: 1.0286, l_shoulder_roll: 0.2302, l_elbow: 1.0624, r_shoulder_pitch: 0.7901, r_shoulder_roll: -0.2618, r_elbow: 2.2978, l_hip_yaw: 0.3109,
    l_hip_roll: -0.0851, l_hip_pitch: 0.0775, l_knee: 0.6474, l_ankle_pitch: 0.5652, l_ankle_roll: 0.0604, r_hip_yaw: 0.3105, r_hip_roll: -0.0039, r_hip_pitch: 0.5809, r_knee: 0.7386, r_ankle_pitch: 0.153,
    r_ankle_roll: -0.0209}
- beat: 6.25
  pose: {head_pan: -0.0971, head_tilt: -0.0083, l_shoulder_pitch: 1.0372, l_shoulder_roll: 0.2335, l_elbow: 1.0598, r_shoulder_pitch: 0.7959, r_shoulder_roll: -0.2609, r_elbow: 2.2983, l_hip_yaw: 0.3427,
    l_hip_roll: -0.0807, l_hip_pitch: 0.0797, l_knee: 0.6503, l_ankle_pitch: 0.5702, l_ankle_roll: 0.0582, r_hip_yaw: 0.3427, r_hip_roll: -0.0032, r_hip_pitch: 0.5882, r_knee: 0.7299, r_ankle_pitch: 0.1412,
    r_ankle_roll: -0.0193}
- beat: 6.375
  pose: {head_pan: -0.0962, head_tilt: -0.0088, l_shoulder_pitch: 1.0449, l_shoulder_roll: 0.2348, l_elbow: 1.0619, r_shoulder_pitch: 0.7993, r_shoulder_roll: -0.2608, r_elbow: 2.299, l_hip_yaw: 0.3746,
    l_hip_roll: -0.0774, l_hip_pitch: 0.0793, l_knee: 0.6521, l_ankle_pitch: 0.5753, l_ankle_roll: 0.0562, r_hip_yaw: 0.3748, r_hip_roll: -0.0039, r_hip_pitch: 0.5948, r_knee: 0.7238, r_ankle_pitch: 0.1316,
    r_ankle_roll: -0.0173}
- beat: 6.5
  pose: {head_pan: -0.0944, head_tilt: -0.0097, l_shoulder_pitch: 1.046, l_shoulder_roll: 0.2308, l_elbow: 1.0653, r_shoulder_pitch: 0.7976, r_shoulder_roll: -0.2611, r_elbow: 2.2985, l_hip_yaw: 0.4037,
    l_hip_roll: -0.0757, l_hip_pitch: 0.0743, l_knee: 0.6516, l_ankle_pitch: 0.5802, l_ankle_roll: 0.055, r_hip_yaw: 0.4039, r_hip_roll: -0.0062, r_hip_pitch: 0.5994, r_knee: 0.7229, r_ankle_pitch: 0.1263,
    r_ankle_roll: -0.0146}
- beat: 6.625
  pose: {head_pan: -0.0937, head_tilt: -0.0103, l_shoulder_pitch: 1.0406, l_shoulder_roll: 0.2231, l_elbow: 1.0669, r_shoulder_pitch: 0.7935, r_shoulder_roll: -0.2617, r_elbow: 2.2967, l_hip_yaw: 0.4294,
    l_hip_roll: -0.0754, l_hip_pitch: 0.0658, l_knee: 0.6493, l_ankle_pitch: 0.5845, l_ankle_roll: 0.0542, r_hip_yaw: 0.4295, r_hip_roll: -0.0095, r_hip_pitch: 0.6024, r_knee: 0.7263, r_ankle_pitch: 0.1249,
    r_ankle_roll: -0.0116}
- beat: 6.75
  pose: {head_pan: -0.095, head_tilt: -0.0104, l_shoulder_pitch: 1.0323, l_shoulder_roll: 0.2173, l_elbow: 1.067, r_shoulder_pitch: 0.7913, r_shoulder_roll: -0.2618, r_elbow: 2.2942, l_hip_yaw: 0.451, l_hip_roll: -0.0759,
    l_hip_pitch: 0.0551, l_knee: 0.6458, l_ankle_pitch: 0.5883, l_ankle_roll: 0.0538, r_hip_yaw: 0.4509, r_hip_roll: -0.0133, r_hip_pitch: 0.604, r_knee: 0.7328, r_ankle_pitch: 0.1264, r_ankle_roll: -0.0087}
- beat: 6.875
  pose: {head_pan: -0.0969, head_tilt: -0.0101, l_shoulder_pitch: 1.0281, l_shoulder_roll: 0.2166, l_elbow: 1.0666, r_shoulder_pitch: 0.7929, r_shoulder_roll: -0.2603, r_elbow: 2.2922, l_hip_yaw: 0.4688,
    l_hip_roll: -0.0762, l_hip_pitch: 0.0463, l_knee: 0.6429, l_ankle_pitch: 0.5913, l_ankle_roll: 0.0533, r_hip_yaw: 0.4685, r_hip_roll: -0.0165, r_hip_pitch: 0.6053, r_knee: 0.7382, r_ankle_pitch: 0.1276,
    r_ankle_roll: -0.0064}
- beat: 7
  pose: {head_pan: -0.0973, head_tilt: -0.0099, l_shoulder_pitch: 1.0313, l_shoulder_roll: 0.2186, l_elbow: 1.0675, r_shoulder_pitch: 0.7958, r_shoulder_roll: -0.258, r_elbow: 2.2922, l_hip_yaw: 0.4799,
    l_hip_roll: -0.0764, l_hip_pitch: 0.0433, l_knee: 0.6419, l_ankle_pitch: 0.5929, l_ankle_roll: 0.0529, r_hip_yaw: 0.4796, r_hip_roll: -0.0185, r_hip_pitch: 0.6071, r_knee: 0.7394, r_ankle_pitch: 0.1266,
    r_ankle_roll: -0.005}
- beat: 7.125
  pose: {head_pan: -0.0959, head_tilt: -0.0111, l_shoulder_pitch: 1.0357, l_shoulder_roll: 0.2198, l_elbow: 1.0721, r_shoulder_pitch: 0.7951, r_shoulder_roll: -0.2569, r_elbow: 2.2932, l_hip_yaw: 0.4829,
    l_hip_roll: -0.0771, l_hip_pitch: 0.0452, l_knee: 0.6422, l_ankle_pitch: 0.5928, l_ankle_roll: 0.053, r_hip_yaw: 0.4826, r_hip_roll: -0.0198, r_hip_pitch: 0.6089, r_knee: 0.7377, r_ankle_pitch: 0.1246,
    r_ankle_roll: -0.0043}
- beat: 7.25
  pose: {head_pan: -0.0937, head_tilt: -0.0134, l_shoulder_pitch: 1.0352, l_shoulder_roll: 0.2207, l_elbow: 1.0794, r_shoulder_pitch: 0.7902, r_shoulder_roll: -0.2568, r_elbow: 2.2928, l_hip_yaw: 0.4768,
    l_hip_roll: -0.0788, l_hip_pitch: 0.0501, l_knee: 0.643, l_ankle_pitch: 0.591, l_ankle_roll: 0.0538, r_hip_yaw: 0.4767, r_hip_roll: -0.0205, r_hip_pitch: 0.6099, r_knee: 0.7349, r_ankle_pitch: 0.123,
    r_ankle_roll: -0.0045}
- beat: 7.375
  pose: {head_pan: -0.0928, head_tilt: -0.015, l_shoulder_pitch: 1.0309, l_shoulder_roll: 0.221, l_elbow: 1.0854, r_shoulder_pitch: 0.7857, r_shoulder_roll: -0.2568, r_elbow: 2.2904, l_hip_yaw: 0.4626,
    l_hip_roll: -0.081, l_hip_pitch: 0.0574, l_knee: 0.6443, l_ankle_pitch: 0.5878, l_ankle_roll: 0.0551, r_hip_yaw: 0.4626, r_hip_roll: -0.0205, r_hip_pitch: 0.6102, r_knee: 0.7314, r_ankle_pitch: 0.1222,
    r_ankle_roll: -0.0055}
- beat: 7.5
  pose: {head_pan: -0.0939, head_tilt: -0.0154, l_shoulder_pitch: 1.027, l_shoulder_roll: 0.2197, l_elbow: 1.0883, r_shoulder_pitch: 0.7868, r_shoulder_roll: -0.2573, r_elbow: 2.2881, l_hip_yaw: 0.4403,
    l_hip_roll: -0.0842, l_hip_pitch: 0.0668, l_knee: 0.6455, l_ankle_pitch: 0.5829, l_ankle_roll: 0.057, r_hip_yaw: 0.4405, r_hip_roll: -0.0203, r_hip_pitch: 0.6098, r_knee: 0.728, r_ankle_pitch: 0.1224,
    r_ankle_roll: -0.007}
- beat: 7.625
  pose: {head_pan: -0.0962, head_tilt: -0.0158, l_shoulder_pitch: 1.0259, l_shoulder_roll: 0.2183, l_elbow: 1.0909, r_shoulder_pitch: 0.7939, r_shoulder_roll: -0.2589, r_elbow: 2.2877, l_hip_yaw: 0.4101,
    l_hip_roll: -0.089, l_hip_pitch: 0.0769, l_knee: 0.6459, l_ankle_pitch: 0.5762, l_ankle_roll: 0.0596, r_hip_yaw: 0.4106, r_hip_roll: -0.0207, r_hip_pitch: 0.6087, r_knee: 0.7261, r_ankle_pitch: 0.1246,
    r_ankle_roll: -0.0088}
- beat: 7.75
  pose: {head_pan: -0.0983, head_tilt: -0.0165, l_shoulder_pitch: 1.0291, l_shoulder_roll: 0.2192, l_elbow: 1.0958, r_shoulder_pitch: 0.8031, r_shoulder_roll: -0.2603, r_elbow: 2.2896, l_hip_yaw: 0.3729,
    l_hip_roll: -0.0953, l_hip_pitch: 0.0875, l_knee: 0.6452, l_ankle_pitch: 0.5677, l_ankle_roll: 0.0627, r_hip_yaw: 0.3737, r_hip_roll: -0.0221, r_hip_pitch: 0.6071, r_knee: 0.7261, r_ankle_pitch: 0.1291,
    r_ankle_roll: -0.0105}
- beat: 7.875
  pose: {head_pan: -0.0998, head_tilt: -0.0171, l_shoulder_pitch: 1.0376, l_shoulder_roll: 0.2225, l_elbow: 1.1024, r_shoulder_pitch: 0.8113, r_shoulder_roll: -0.2603, r_elbow: 2.292, l_hip_yaw: 0.3298,
    l_hip_roll: -0.1027, l_hip_pitch: 0.0994, l_knee: 0.6437, l_ankle_pitch: 0.5575, l_ankle_roll: 0.0662, r_hip_yaw: 0.3309, r_hip_roll: -0.0244, r_hip_pitch: 0.6055, r_knee: 0.7272, r_ankle_pitch: 0.1349,
    r_ankle_roll: -0.0122}
- beat: 8
  pose: {head_pan: -0.1003, head_tilt: -0.0176, l_shoulder_pitch: 1.0487, l_shoulder_roll: 0.2268, l_elbow: 1.1085, r_shoulder_pitch: 0.8166, r_shoulder_roll: -0.2588, r_elbow: 2.2929, l_hip_yaw: 0.2835,
    l_hip_roll: -0.1099, l_hip_pitch: 0.112, l_knee: 0.6419, l_ankle_pitch: 0.5464, l_ankle_roll: 0.0693, r_hip_yaw: 0.2849, r_hip_roll: -0.0267, r_hip_pitch: 0.6036, r_knee: 0.7285, r_ankle_pitch: 0.1413,
    r_ankle_roll: -0.0139}
- beat: 8.125
  pose: {head_pan: -0.0998, head_tilt: -0.0187, l_shoulder_pitch: 1.0564, l_shoulder_roll: 0.2318, l_elbow: 1.1142, r_shoulder_pitch: 0.8179, r_shoulder_roll: -0.257, r_elbow: 2.2915, l_hip_yaw: 0.2368,
    l_hip_roll: -0.1152, l_hip_pitch: 0.1231, l_knee: 0.6403, l_ankle_pitch: 0.5359, l_ankle_roll: 0.0716, r_hip_yaw: 0.2384, r_hip_roll: -0.0278, r_hip_pitch: 0.6003, r_knee: 0.7308, r_ankle_pitch: 0.1491,
    r_ankle_roll: -0.0158}
- beat: 8.25
  pose: {head_pan: -0.0986, head_tilt: -0.0201, l_shoulder_pitch: 1.0572, l_shoulder_roll: 0.2372, l_elbow: 1.1198, r_shoulder_pitch: 0.816, r_shoulder_roll: -0.2559, r_elbow: 2.2889, l_hip_yaw: 0.1925,
    l_hip_roll: -0.1181, l_hip_pitch: 0.131, l_knee: 0.639, l_ankle_pitch: 0.527, l_ankle_roll: 0.0728, r_hip_yaw: 0.1942, r_hip_roll: -0.0274, r_hip_pitch: 0.5948, r_knee: 0.7339, r_ankle_pitch: 0.158,
    r_ankle_roll: -0.0179}
- beat: 8.375
  pose: {head_pan: -0.0971, head_tilt: -0.021, l_shoulder_pitch: 1.0519, l_shoulder_roll: 0.2415, l_elbow: 1.1231, r_shoulder_pitch: 0.8116, r_shoulder_roll: -0.2556, r_elbow: 2.2868, l_hip_yaw: 0.1537,
    l_hip_roll: -0.1177, l_hip_pitch: 0.1358, l_knee: 0.639, l_ankle_pitch: 0.5207, l_ankle_roll: 0.0726, r_hip_yaw: 0.1553, r_hip_roll: -0.0245, r_hip_pitch: 0.5871, r_knee: 0.7367, r_ankle_pitch: 0.167,
    r_ankle_roll: -0.0206}
- beat: 8.5
  pose: {head_pan: -0.0955, head_tilt: -0.0214, l_shoulder_pitch: 1.0459, l_shoulder_roll: 0.2442, l_elbow: 1.1239, r_shoulder_pitch: 0.8063, r_shoulder_roll: -0.2545, r_elbow: 2.286, l_hip_yaw: 0.1201,
    l_hip_roll: -0.114, l_hip_pitch: 0.1405, l_knee: 0.6409, l_ankle_pitch: 0.5164, l_ankle_roll: 0.0712, r_hip_yaw: 0.1217, r_hip_roll: -0.0191, r_hip_pitch: 0.5788, r_knee: 0.7369, r_ankle_pitch: 0.174,
    r_ankle_roll: -0.0237}
- beat: 8.625
  pose: {head_pan: -0.0937, head_tilt: -0.023, l_shoulder_pitch: 1.0435, l_shoulder_roll: 0.2456, l_elbow: 1.1244, r_shoulder_pitch: 0.8019, r_shoulder_roll: -0.2516, r_elbow: 2.2858, l_hip_yaw: 0.0924,
    l_hip_roll: -0.1076, l_hip_pitch: 0.1489, l_knee: 0.6449, l_ankle_pitch: 0.5131, l_ankle_roll: 0.0688, r_hip_yaw: 0.0941, r_hip_roll: -0.0115, r_hip_pitch: 0.5726, r_knee: 0.7318, r_ankle_pitch: 0.1762,
    r_ankle_roll: -0.0273}
- beat: 8.75
  pose: {head_pan: -0.0919, head_tilt: -0.0263, l_shoulder_pitch: 1.0439, l_shoulder_roll: 0.2458, l_elbow: 1.1256, r_shoulder_pitch: 0.7997, r_shoulder_roll: -0.2494, r_elbow: 2.2846, l_hip_yaw: 0.0685,
    l_hip_roll: -0.1012, l_hip_pitch: 0.1605, l_knee: 0.6493, l_ankle_pitch: 0.5093, l_ankle_roll: 0.0664, r_hip_yaw: 0.0705, r_hip_roll: -0.0044, r_hip_pitch: 0.5695, r_knee: 0.7241, r_ankle_pitch: 0.1751,
    r_ankle_roll: -0.0305}
- beat: 8.875
  pose: {head_pan: -0.0901, head_tilt: -0.0309, l_shoulder_pitch: 1.042, l_shoulder_roll: 0.2434, l_elbow: 1.1265, r_shoulder_pitch: 0.7979, r_shoulder_roll: -0.2492, r_elbow: 2.2814, l_hip_yaw: 0.0488,
    l_hip_roll: -0.097, l_hip_pitch: 0.1711, l_knee: 0.6523, l_ankle_pitch: 0.5054, l_ankle_roll: 0.0648, r_hip_yaw: 0.0512, r_hip_roll: 0.0002, r_hip_pitch: 0.5683, r_knee: 0.7179, r_ankle_pitch: 0.1737,
    r_ankle_roll: -0.0325}
- beat: 9
  pose: {head_pan: -0.0886, head_tilt: -0.0342, l_shoulder_pitch: 1.0344, l_shoulder_roll: 0.2403, l_elbow: 1.1264, r_shoulder_pitch: 0.7929, r_shoulder_roll: -0.2485, r_elbow: 2.2788, l_hip_yaw: 0.0321,
    l_hip_roll: -0.0948, l_hip_pitch: 0.1776, l_knee: 0.6537, l_ankle_pitch: 0.5022, l_ankle_roll: 0.0638, r_hip_yaw: 0.0347, r_hip_roll: 0.0027, r_hip_pitch: 0.5667, r_knee: 0.7151, r_ankle_pitch: 0.1745,
    r_ankle_roll: -0.0337}
- beat: 9.125
  pose: {head_pan: -0.0877, head_tilt: -0.0346, l_shoulder_pitch: 1.0256, l_shoulder_roll: 0.2395, l_elbow: 1.1231, r_shoulder_pitch: 0.7884, r_shoulder_roll: -0.2471, r_elbow: 2.28, l_hip_yaw: 0.0183,
    l_hip_roll: -0.0946, l_hip_pitch: 0.1797, l_knee: 0.6534, l_ankle_pitch: 0.4998, l_ankle_roll: 0.0635, r_hip_yaw: 0.0208, r_hip_roll: 0.003, r_hip_pitch: 0.5643, r_knee: 0.716, r_ankle_pitch: 0.1776,
    r_ankle_roll: -0.0341}
- beat: 9.25
  pose: {head_pan: -0.0874, head_tilt: -0.0336, l_shoulder_pitch: 1.0232, l_shoulder_roll: 0.2407, l_elbow: 1.1153, r_shoulder_pitch: 0.7904, r_shoulder_roll: -0.2465, r_elbow: 2.2826, l_hip_yaw: 0.0058,
    l_hip_roll: -0.0956, l_hip_pitch: 0.1802, l_knee: 0.6524, l_ankle_pitch: 0.4974, l_ankle_roll: 0.0636, r_hip_yaw: 0.0082, r_hip_roll: 0.002, r_hip_pitch: 0.562, r_knee: 0.7184, r_ankle_pitch: 0.1814,
    r_ankle_roll: -0.034}
- beat: 9.375
  pose: {head_pan: -0.0875, head_tilt: -0.0332, l_shoulder_pitch: 1.0281, l_shoulder_roll: 0.2414, l_elbow: 1.1077, r_shoulder_pitch: 0.7982, r_shoulder_roll: -0.2461, r_elbow: 2.2834, l_hip_yaw: -0.0074,
    l_hip_roll: -0.097, l_hip_pitch: 0.1798, l_knee: 0.6512, l_ankle_pitch: 0.4951, l_ankle_roll: 0.0638, r_hip_yaw: -0.0051, r_hip_roll: 0.0005, r_hip_pitch: 0.559, r_knee: 0.7215, r_ankle_pitch: 0.186,
    r_ankle_roll: -0.0338}
- beat: 9.5
  pose: {head_pan: -0.0874, head_tilt: -0.0334, l_shoulder_pitch: 1.0333, l_shoulder_roll: 0.241, l_elbow: 1.1076, r_shoulder_pitch: 0.8048, r_shoulder_roll: -0.2445, r_elbow: 2.2812, l_hip_yaw: -0.0234,
    l_hip_roll: -0.0982, l_hip_pitch: 0.178, l_knee: 0.6502, l_ankle_pitch: 0.493, l_ankle_roll: 0.0638, r_hip_yaw: -0.0213, r_hip_roll: -0.0008, r_hip_pitch: 0.5541, r_knee: 0.7257, r_ankle_pitch: 0.1923,
    r_ankle_roll: -0.0336}
- beat: 9.625
  pose: {head_pan: -0.0867, head_tilt: -0.0329, l_shoulder_pitch: 1.034, l_shoulder_roll: 0.2401, l_elbow: 1.1157, r_shoulder_pitch: 0.8073, r_shoulder_roll: -0.2412, r_elbow: 2.2764, l_hip_yaw: -0.0434,
    l_hip_roll: -0.099, l_hip_pitch: 0.1752, l_knee: 0.6494, l_ankle_pitch: 0.4909, l_ankle_roll: 0.0636, r_hip_yaw: -0.0418, r_hip_roll: -0.0019, r_hip_pitch: 0.5469, r_knee: 0.7306, r_ankle_pitch: 0.2005,
    r_ankle_roll: -0.0335}
- beat: 9.75
  pose: {head_pan: -0.0865, head_tilt: -0.0313, l_shoulder_pitch: 1.0286, l_shoulder_roll: 0.2411, l_elbow: 1.1268, r_shoulder_pitch: 0.8061, r_shoulder_roll: -0.2354, r_elbow: 2.2714, l_hip_yaw: -0.0658,
    l_hip_roll: -0.0983, l_hip_pitch: 0.1736, l_knee: 0.6495, l_ankle_pitch: 0.489, l_ankle_roll: 0.0628, r_hip_yaw: -0.0645, r_hip_roll: -0.0017, r_hip_pitch: 0.5389, r_knee: 0.7344, r_ankle_pitch: 0.2084,
    r_ankle_roll: -0.0338}
- beat: 9.875
  pose: {head_pan: -0.0874, head_tilt: -0.029, l_shoulder_pitch: 1.0212, l_shoulder_roll: 0.2471, l_elbow: 1.1349, r_shoulder_pitch: 0.803, r_shoulder_roll: -0.2261, r_elbow: 2.2692, l_hip_yaw: -0.0869,
    l_hip_roll: -0.0938, l_hip_pitch: 0.1753, l_knee: 0.6519, l_ankle_pitch: 0.4877, l_ankle_roll: 0.0605, r_hip_yaw: -0.0858, r_hip_roll: 0.0023, r_hip_pitch: 0.5314, r_knee: 0.7337, r_ankle_pitch: 0.2133,
    r_ankle_roll: -0.0356}
- beat: 10
  pose: {head_pan: -0.0888, head_tilt: -0.0256, l_shoulder_pitch: 1.019, l_shoulder_roll: 0.2553, l_elbow: 1.1373, r_shoulder_pitch: 0.8022, r_shoulder_roll: -0.2161, r_elbow: 2.2703, l_hip_yaw: -0.1049,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1821, l_knee: 0.6574, l_ankle_pitch: 0.4871, l_ankle_roll: 0.0565, r_hip_yaw: -0.1038, r_hip_roll: 0.0112, r_hip_pitch: 0.5256, r_knee: 0.7268, r_ankle_pitch: 0.2131,
    r_ankle_roll: -0.039}
- beat: 10.125
  pose: {head_pan: -0.09, head_tilt: -0.0218, l_shoulder_pitch: 1.0232, l_shoulder_roll: 0.26, l_elbow: 1.1395, r_shoulder_pitch: 0.8053, r_shoulder_roll: -0.2127, r_elbow: 2.2734, l_hip_yaw: -0.1211, l_hip_roll: -0.0732,
    l_hip_pitch: 0.1939, l_knee: 0.6638, l_ankle_pitch: 0.4857, l_ankle_roll: 0.0521, r_hip_yaw: -0.1196, r_hip_roll: 0.0217, r_hip_pitch: 0.523, r_knee: 0.7163, r_ankle_pitch: 0.2092, r_ankle_roll: -0.0429}
- beat: 10.25
  pose: {head_pan: -0.0908, head_tilt: -0.02, l_shoulder_pitch: 1.0273, l_shoulder_roll: 0.2596, l_elbow: 1.147, r_shoulder_pitch: 0.8068, r_shoulder_roll: -0.2183, r_elbow: 2.2758, l_hip_yaw: -0.1364,
    l_hip_roll: -0.0649, l_hip_pitch: 0.2073, l_knee: 0.6682, l_ankle_pitch: 0.4825, l_ankle_roll: 0.0488, r_hip_yaw: -0.1344, r_hip_roll: 0.0293, r_hip_pitch: 0.524, r_knee: 0.7069, r_ankle_pitch: 0.2045,
    r_ankle_roll: -0.0454}
- beat: 10.375
  pose: {head_pan: -0.0912, head_tilt: -0.0207, l_shoulder_pitch: 1.0246, l_shoulder_roll: 0.2581, l_elbow: 1.1565, r_shoulder_pitch: 0.801, r_shoulder_roll: -0.2244, r_elbow: 2.2748, l_hip_yaw: -0.1505,
    l_hip_roll: -0.0613, l_hip_pitch: 0.2169, l_knee: 0.6696, l_ankle_pitch: 0.4787, l_ankle_roll: 0.0472, r_hip_yaw: -0.148, r_hip_roll: 0.0322, r_hip_pitch: 0.5254, r_knee: 0.702, r_ankle_pitch: 0.2026,
    r_ankle_roll: -0.0463}
- beat: 10.5
  pose: {head_pan: -0.0911, head_tilt: -0.0219, l_shoulder_pitch: 1.0141, l_shoulder_roll: 0.2587, l_elbow: 1.1598, r_shoulder_pitch: 0.7885, r_shoulder_roll: -0.2227, r_elbow: 2.271, l_hip_yaw: -0.1622,
    l_hip_roll: -0.0615, l_hip_pitch: 0.2196, l_knee: 0.6688, l_ankle_pitch: 0.476, l_ankle_roll: 0.0468, r_hip_yaw: -0.1597, r_hip_roll: 0.0313, r_hip_pitch: 0.5247, r_knee: 0.7027, r_ankle_pitch: 0.2048,
    r_ankle_roll: -0.046}
- beat: 10.625
  pose: {head_pan: -0.0905, head_tilt: -0.0221, l_shoulder_pitch: 1.004, l_shoulder_roll: 0.2596, l_elbow: 1.1544, r_shoulder_pitch: 0.779, r_shoulder_roll: -0.216, r_elbow: 2.2688, l_hip_yaw: -0.173, l_hip_roll: -0.0621,
    l_hip_pitch: 0.2188, l_knee: 0.6679, l_ankle_pitch: 0.4745, l_ankle_roll: 0.0466, r_hip_yaw: -0.1706, r_hip_roll: 0.03, r_hip_pitch: 0.5217, r_knee: 0.7051, r_ankle_pitch: 0.2087, r_ankle_roll: -0.0456}
- beat: 10.75
  pose: {head_pan: -0.0896, head_tilt: -0.0212, l_shoulder_pitch: 1.0028, l_shoulder_roll: 0.2571, l_elbow: 1.1438, r_shoulder_pitch: 0.7826, r_shoulder_roll: -0.2122, r_elbow: 2.2711, l_hip_yaw: -0.185,
    l_hip_roll: -0.0623, l_hip_pitch: 0.2181, l_knee: 0.6676, l_ankle_pitch: 0.4731, l_ankle_roll: 0.0461, r_hip_yaw: -0.1828, r_hip_roll: 0.029, r_hip_pitch: 0.518, r_knee: 0.7072, r_ankle_pitch: 0.2129,
    r_ankle_roll: -0.0452}
- beat: 10.875
  pose: {head_pan: -0.0881, head_tilt: -0.0196, l_shoulder_pitch: 1.0078, l_shoulder_roll: 0.2515, l_elbow: 1.137, r_shoulder_pitch: 0.7968, r_shoulder_roll: -0.2143, r_elbow: 2.2742, l_hip_yaw: -0.1978,
    l_hip_roll: -0.0638, l_hip_pitch: 0.2178, l_knee: 0.6664, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0462, r_hip_yaw: -0.1958, r_hip_roll: 0.0266, r_hip_pitch: 0.5151, r_knee: 0.71, r_ankle_pitch: 0.2171,
    r_ankle_roll: -0.0442}
- beat: 11
  pose: {head_pan: -0.0861, head_tilt: -0.0177, l_shoulder_pitch: 1.0124, l_shoulder_roll: 0.2464, l_elbow: 1.1408, r_shoulder_pitch: 0.8104, r_shoulder_roll: -0.2174, r_elbow: 2.274, l_hip_yaw: -0.2077,
    l_hip_roll: -0.0669, l_hip_pitch: 0.2164, l_knee: 0.6645, l_ankle_pitch: 0.4688, l_ankle_roll: 0.047, r_hip_yaw: -0.2058, r_hip_roll: 0.0228, r_hip_pitch: 0.5131, r_knee: 0.7137, r_ankle_pitch: 0.2213,
    r_ankle_roll: -0.0427}
- beat: 11.125
  pose: {head_pan: -0.0844, head_tilt: -0.0159, l_shoulder_pitch: 1.0129, l_shoulder_roll: 0.2454, l_elbow: 1.1511, r_shoulder_pitch: 0.8126, r_shoulder_roll: -0.2176, r_elbow: 2.2722, l_hip_yaw: -0.2125,
    l_hip_roll: -0.0695, l_hip_pitch: 0.2136, l_knee: 0.663, l_ankle_pitch: 0.4682, l_ankle_roll: 0.0477, r_hip_yaw: -0.2108, r_hip_roll: 0.0198, r_hip_pitch: 0.5111, r_knee: 0.7171, r_ankle_pitch: 0.2249,
    r_ankle_roll: -0.0416}
- beat: 11.25
  pose: {head_pan: -0.083, head_tilt: -0.0142, l_shoulder_pitch: 1.0105, l_shoulder_roll: 0.2503, l_elbow: 1.161, r_shoulder_pitch: 0.8069, r_shoulder_roll: -0.2184, r_elbow: 2.2707, l_hip_yaw: -0.2099,
    l_hip_roll: -0.0721, l_hip_pitch: 0.2105, l_knee: 0.6616, l_ankle_pitch: 0.4687, l_ankle_roll: 0.0486, r_hip_yaw: -0.2084, r_hip_roll: 0.0174, r_hip_pitch: 0.5109, r_knee: 0.7198, r_ankle_pitch: 0.2265,
    r_ankle_roll: -0.0409}
- beat: 11.375
  pose: {head_pan: -0.0821, head_tilt: -0.0131, l_shoulder_pitch: 1.0094, l_shoulder_roll: 0.2584, l_elbow: 1.1646, r_shoulder_pitch: 0.8055, r_shoulder_roll: -0.2228, r_elbow: 2.2682, l_hip_yaw: -0.2009,
    l_hip_roll: -0.0749, l_hip_pitch: 0.2093, l_knee: 0.6599, l_ankle_pitch: 0.469, l_ankle_roll: 0.0499, r_hip_yaw: -0.1992, r_hip_roll: 0.0153, r_hip_pitch: 0.5144, r_knee: 0.721, r_ankle_pitch: 0.225,
    r_ankle_roll: -0.0403}
- beat: 11.5
  pose: {head_pan: -0.0819, head_tilt: -0.0123, l_shoulder_pitch: 1.0094, l_shoulder_roll: 0.2694, l_elbow: 1.1624, r_shoulder_pitch: 0.8084, r_shoulder_roll: -0.2304, r_elbow: 2.259, l_hip_yaw: -0.1861,
    l_hip_roll: -0.0769, l_hip_pitch: 0.213, l_knee: 0.6583, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0511, r_hip_yaw: -0.184, r_hip_roll: 0.0142, r_hip_pitch: 0.5231, r_knee: 0.7188, r_ankle_pitch: 0.2187,
    r_ankle_roll: -0.0401}
- beat: 11.625
  pose: {head_pan: -0.0813, head_tilt: -0.0102, l_shoulder_pitch: 1.0036, l_shoulder_roll: 0.2846, l_elbow: 1.1587, r_shoulder_pitch: 0.8042, r_shoulder_roll: -0.242, r_elbow: 2.2334, l_hip_yaw: -0.1685,
    l_hip_roll: -0.0786, l_hip_pitch: 0.222, l_knee: 0.6566, l_ankle_pitch: 0.4662, l_ankle_roll: 0.0522, r_hip_yaw: -0.1655, r_hip_roll: 0.0136, r_hip_pitch: 0.5367, r_knee: 0.7134, r_ankle_pitch: 0.2083,
    r_ankle_roll: -0.0401}
- beat: 11.75
  pose: {head_pan: -0.078, head_tilt: -0.005, l_shoulder_pitch: 0.9794, l_shoulder_roll: 0.3057, l_elbow: 1.1556, r_shoulder_pitch: 0.783, r_shoulder_roll: -0.2606, r_elbow: 2.1769, l_hip_yaw: -0.1486,
    l_hip_roll: -0.0821, l_hip_pitch: 0.2356, l_knee: 0.6536, l_ankle_pitch: 0.462, l_ankle_roll: 0.054, r_hip_yaw: -0.1445, r_hip_roll: 0.0111, r_hip_pitch: 0.5555, r_knee: 0.7064, r_ankle_pitch: 0.1947,
    r_ankle_roll: -0.0393}
- beat: 11.875
  pose: {head_pan: -0.0715, head_tilt: 0.0027, l_shoulder_pitch: 0.929, l_shoulder_roll: 0.3316, l_elbow: 1.1528, r_shoulder_pitch: 0.7442, r_shoulder_roll: -0.2843, r_elbow: 2.0866, l_hip_yaw: -0.1262,
    l_hip_roll: -0.0882, l_hip_pitch: 0.2515, l_knee: 0.6493, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0567, r_hip_yaw: -0.1207, r_hip_roll: 0.0059, r_hip_pitch: 0.578, r_knee: 0.6988, r_ankle_pitch: 0.1793,
    r_ankle_roll: -0.0376}
- beat: 12
  pose: {head_pan: -0.0631, head_tilt: 0.0104, l_shoulder_pitch: 0.8517, l_shoulder_roll: 0.3575, l_elbow: 1.145, r_shoulder_pitch: 0.6913, r_shoulder_roll: -0.3072, r_elbow: 1.9721, l_hip_yaw: -0.1018,
    l_hip_roll: -0.0955, l_hip_pitch: 0.2681, l_knee: 0.6447, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0599, r_hip_yaw: -0.0947, r_hip_roll: -0.0006, r_hip_pitch: 0.6018, r_knee: 0.6905, r_ankle_pitch: 0.163,
    r_ankle_roll: -0.0353}
- beat: 12.125
  pose: {head_pan: -0.0542, head_tilt: 0.0175, l_shoulder_pitch: 0.7572, l_shoulder_roll: 0.3752, l_elbow: 1.1197, r_shoulder_pitch: 0.6297, r_shoulder_roll: -0.3249, r_elbow: 1.8471, l_hip_yaw: -0.0773,
    l_hip_roll: -0.102, l_hip_pitch: 0.2849, l_knee: 0.6414, l_ankle_pitch: 0.4473, l_ankle_roll: 0.0628, r_hip_yaw: -0.0686, r_hip_roll: -0.0065, r_hip_pitch: 0.6245, r_knee: 0.6806, r_ankle_pitch: 0.1465,
    r_ankle_roll: -0.033}
- beat: 12.25
  pose: {head_pan: -0.0461, head_tilt: 0.0252, l_shoulder_pitch: 0.6604, l_shoulder_roll: 0.3769, l_elbow: 1.0649, r_shoulder_pitch: 0.5648, r_shoulder_roll: -0.3364, r_elbow: 1.72, l_hip_yaw: -0.0551,
    l_hip_roll: -0.106, l_hip_pitch: 0.302, l_knee: 0.64, l_ankle_pitch: 0.4447, l_ankle_roll: 0.0649, r_hip_yaw: -0.0448, r_hip_roll: -0.0103, r_hip_pitch: 0.6446, r_knee: 0.6688, r_ankle_pitch: 0.1303,
    r_ankle_roll: -0.0314}
- beat: 12.375
  pose: {head_pan: -0.0393, head_tilt: 0.033, l_shoulder_pitch: 0.5701, l_shoulder_roll: 0.3563, l_elbow: 0.9769, r_shoulder_pitch: 0.4996, r_shoulder_roll: -0.3438, r_elbow: 1.5926, l_hip_yaw: -0.0365,
    l_hip_roll: -0.1071, l_hip_pitch: 0.3173, l_knee: 0.6407, l_ankle_pitch: 0.4441, l_ankle_roll: 0.0662, r_hip_yaw: -0.0249, r_hip_roll: -0.0112, r_hip_pitch: 0.6601, r_knee: 0.6564, r_ankle_pitch: 0.1162,
    r_ankle_roll: -0.0304}
- beat: 12.5
  pose: {head_pan: -0.0334, head_tilt: 0.0399, l_shoulder_pitch: 0.4848, l_shoulder_roll: 0.3152, l_elbow: 0.8665, r_shoulder_pitch: 0.4324, r_shoulder_roll: -0.3499, r_elbow: 1.4652, l_hip_yaw: -0.021,
    l_hip_roll: -0.1061, l_hip_pitch: 0.3278, l_knee: 0.6425, l_ankle_pitch: 0.4458, l_ankle_roll: 0.067, r_hip_yaw: -0.0083, r_hip_roll: -0.0102, r_hip_pitch: 0.6701, r_knee: 0.6459, r_ankle_pitch: 0.1062,
    r_ankle_roll: -0.0297}
- beat: 12.625
  pose: {head_pan: -0.0283, head_tilt: 0.0448, l_shoulder_pitch: 0.3966, l_shoulder_roll: 0.2588, l_elbow: 0.7448, r_shoulder_pitch: 0.358, r_shoulder_roll: -0.3537, r_elbow: 1.3378, l_hip_yaw: -0.0077,
    l_hip_roll: -0.1038, l_hip_pitch: 0.3309, l_knee: 0.644, l_ankle_pitch: 0.4503, l_ankle_roll: 0.0677, r_hip_yaw: 0.0056, r_hip_roll: -0.0079, r_hip_pitch: 0.6739, r_knee: 0.6396, r_ankle_pitch: 0.1022,
    r_ankle_roll: -0.0291}
- beat: 12.75
  pose: {head_pan: -0.0248, head_tilt: 0.0476, l_shoulder_pitch: 0.2999, l_shoulder_roll: 0.203, l_elbow: 0.6306, r_shoulder_pitch: 0.2735, r_shoulder_roll: -0.3545, r_elbow: 1.2105, l_hip_yaw: 0.0049,
    l_hip_roll: -0.0997, l_hip_pitch: 0.3285, l_knee: 0.6455, l_ankle_pitch: 0.4573, l_ankle_roll: 0.0677, r_hip_yaw: 0.0185, r_hip_roll: -0.0038, r_hip_pitch: 0.6733, r_knee: 0.6361, r_ankle_pitch: 0.1024,
    r_ankle_roll: -0.0292}
- beat: 12.875
  pose: {head_pan: -0.0241, head_tilt: 0.0482, l_shoulder_pitch: 0.1945, l_shoulder_roll: 0.1638, l_elbow: 0.5606, r_shoulder_pitch: 0.174, r_shoulder_roll: -0.3512, r_elbow: 1.0831, l_hip_yaw: 0.0166,
    l_hip_roll: -0.0903, l_hip_pitch: 0.3246, l_knee: 0.6493, l_ankle_pitch: 0.4669, l_ankle_roll: 0.0655, r_hip_yaw: 0.0304, r_hip_roll: 0.0056, r_hip_pitch: 0.669, r_knee: 0.6314, r_ankle_pitch: 0.1041,
    r_ankle_roll: -0.0314}
- beat: 13
  pose: {head_pan: -0.0246, head_tilt: 0.0475, l_shoulder_pitch: 0.0886, l_shoulder_roll: 0.142, l_elbow: 0.5502, r_shoulder_pitch: 0.0623, r_shoulder_roll: -0.343, r_elbow: 0.9558, l_hip_yaw: 0.026, l_hip_roll: -0.0757,
    l_hip_pitch: 0.3237, l_knee: 0.6563, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0613, r_hip_yaw: 0.04, r_hip_roll: 0.0202, r_hip_pitch: 0.6632, r_knee: 0.6232, r_ankle_pitch: 0.1048, r_ankle_roll: -0.0357}
- beat: 13.125
  pose: {head_pan: -0.0231, head_tilt: 0.0467, l_shoulder_pitch: 0.0026, l_shoulder_roll: 0.1336, l_elbow: 0.5862, r_shoulder_pitch: -0.0552, r_shoulder_roll: -0.3242, r_elbow: 0.8313, l_hip_yaw: 0.0303,
    l_hip_roll: -0.0587, l_hip_pitch: 0.3288, l_knee: 0.6649, l_ankle_pitch: 0.4868, l_ankle_roll: 0.0557, r_hip_yaw: 0.0449, r_hip_roll: 0.0372, r_hip_pitch: 0.6592, r_knee: 0.612, r_ankle_pitch: 0.1034,
    r_ankle_roll: -0.0413}
- beat: 13.25
  pose: {head_pan: -0.0183, head_tilt: 0.0471, l_shoulder_pitch: -0.0518, l_shoulder_roll: 0.1322, l_elbow: 0.6208, r_shoulder_pitch: -0.1606, r_shoulder_roll: -0.2938, r_elbow: 0.7196, l_hip_yaw: 0.0312,
    l_hip_roll: -0.0428, l_hip_pitch: 0.3397, l_knee: 0.6738, l_ankle_pitch: 0.493, l_ankle_roll: 0.05, r_hip_yaw: 0.0466, r_hip_roll: 0.053, r_hip_pitch: 0.6587, r_knee: 0.5991, r_ankle_pitch: 0.0993,
    r_ankle_roll: -0.047}
- beat: 13.375
  pose: {head_pan: -0.0117, head_tilt: 0.0469, l_shoulder_pitch: -0.0705, l_shoulder_roll: 0.1428, l_elbow: 0.638, r_shoulder_pitch: -0.2279, r_shoulder_roll: -0.2553, r_elbow: 0.6464, l_hip_yaw: 0.032,
    l_hip_roll: -0.0284, l_hip_pitch: 0.3547, l_knee: 0.684, l_ankle_pitch: 0.4972, l_ankle_roll: 0.0444, r_hip_yaw: 0.0482, r_hip_roll: 0.0671, r_hip_pitch: 0.6612, r_knee: 0.5849, r_ankle_pitch: 0.0919,
    r_ankle_roll: -0.0525}
- beat: 13.5
  pose: {head_pan: -0.006, head_tilt: 0.0433, l_shoulder_pitch: -0.0708, l_shoulder_roll: 0.169, l_elbow: 0.6425, r_shoulder_pitch: -0.2543, r_shoulder_roll: -0.2243, r_elbow: 0.6058, l_hip_yaw: 0.0347,
    l_hip_roll: -0.0153, l_hip_pitch: 0.3666, l_knee: 0.6951, l_ankle_pitch: 0.5017, l_ankle_roll: 0.0389, r_hip_yaw: 0.0514, r_hip_roll: 0.08, r_hip_pitch: 0.6618, r_knee: 0.5728, r_ankle_pitch: 0.0847,
    r_ankle_roll: -0.0579}
- beat: 13.625
  pose: {head_pan: -0.0012, head_tilt: 0.0365, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.2177, l_elbow: 0.634, r_shoulder_pitch: -0.2459, r_shoulder_roll: -0.2164, r_elbow: 0.5799, l_hip_yaw: 0.0365,
    l_hip_roll: -0.0047, l_hip_pitch: 0.3684, l_knee: 0.7039, l_ankle_pitch: 0.5068, l_ankle_roll: 0.0343, r_hip_yaw: 0.053, r_hip_roll: 0.0905, r_hip_pitch: 0.6569, r_knee: 0.5674, r_ankle_pitch: 0.0826,
    r_ankle_roll: -0.0624}
- beat: 13.75
  pose: {head_pan: 0.0042, head_tilt: 0.0305, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.2882, l_elbow: 0.6209, r_shoulder_pitch: -0.2251, r_shoulder_roll: -0.2313, r_elbow: 0.5647, l_hip_yaw: 0.0336,
    l_hip_roll: 0.0027, l_hip_pitch: 0.361, l_knee: 0.7084, l_ankle_pitch: 0.5108, l_ankle_roll: 0.0307, r_hip_yaw: 0.0494, r_hip_roll: 0.098, r_hip_pitch: 0.6469, r_knee: 0.5693, r_ankle_pitch: 0.0865,
    r_ankle_roll: -0.0659}
- beat: 13.875
  pose: {head_pan: 0.0107, head_tilt: 0.0275, l_shoulder_pitch: -0.0053, l_shoulder_roll: 0.3802, l_elbow: 0.6139, r_shoulder_pitch: -0.2008, r_shoulder_roll: -0.2698, r_elbow: 0.5665, l_hip_yaw: 0.0249,
    l_hip_roll: 0.007, l_hip_pitch: 0.3483, l_knee: 0.7092, l_ankle_pitch: 0.5129, l_ankle_roll: 0.0284, r_hip_yaw: 0.0396, r_hip_roll: 0.1025, r_hip_pitch: 0.6343, r_knee: 0.5761, r_ankle_pitch: 0.0947,
    r_ankle_roll: -0.0683}
- beat: 14
  pose: {head_pan: 0.0163, head_tilt: 0.027, l_shoulder_pitch: 0.0327, l_shoulder_roll: 0.4856, l_elbow: 0.6131, r_shoulder_pitch: -0.1686, r_shoulder_roll: -0.3291, r_elbow: 0.579, l_hip_yaw: 0.0139, l_hip_roll: 0.0087,
    l_hip_pitch: 0.3362, l_knee: 0.7083, l_ankle_pitch: 0.5131, l_ankle_roll: 0.027, r_hip_yaw: 0.0275, r_hip_roll: 0.1045, r_hip_pitch: 0.6227, r_knee: 0.5839, r_ankle_pitch: 0.1029, r_ankle_roll: -0.0698}
- beat: 14.125
  pose: {head_pan: 0.0194, head_tilt: 0.0275, l_shoulder_pitch: 0.0721, l_shoulder_roll: 0.5915, l_elbow: 0.614, r_shoulder_pitch: -0.1222, r_shoulder_roll: -0.4075, r_elbow: 0.5989, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0071, l_hip_pitch: 0.3271, l_knee: 0.7065, l_ankle_pitch: 0.5116, l_ankle_roll: 0.0271, r_hip_yaw: 0.0175, r_hip_roll: 0.1032, r_hip_pitch: 0.615, r_knee: 0.5909, r_ankle_pitch: 0.1088,
    r_ankle_roll: -0.0698}
- beat: 14.25
  pose: {head_pan: 0.0198, head_tilt: 0.0274, l_shoulder_pitch: 0.1054, l_shoulder_roll: 0.6915, l_elbow: 0.6147, r_shoulder_pitch: -0.0653, r_shoulder_roll: -0.5014, r_elbow: 0.6296, l_hip_yaw: -0.0006,
    l_hip_roll: 0.0032, l_hip_pitch: 0.3195, l_knee: 0.7042, l_ankle_pitch: 0.5098, l_ankle_roll: 0.0284, r_hip_yaw: 0.0115, r_hip_roll: 0.0994, r_hip_pitch: 0.6099, r_knee: 0.5972, r_ankle_pitch: 0.1129,
    r_ankle_roll: -0.0686}
- beat: 14.375
  pose: {head_pan: 0.018, head_tilt: 0.0262, l_shoulder_pitch: 0.1355, l_shoulder_roll: 0.7918, l_elbow: 0.6126, r_shoulder_pitch: -0.0047, r_shoulder_roll: -0.6049, r_elbow: 0.6674, l_hip_yaw: -0.003,
    l_hip_roll: 0.0005, l_hip_pitch: 0.3116, l_knee: 0.7034, l_ankle_pitch: 0.5095, l_ankle_roll: 0.0294, r_hip_yaw: 0.0084, r_hip_roll: 0.0969, r_hip_pitch: 0.6044, r_knee: 0.6024, r_ankle_pitch: 0.1163,
    r_ankle_roll: -0.0676}
- beat: 14.5
  pose: {head_pan: 0.0149, head_tilt: 0.024, l_shoulder_pitch: 0.1703, l_shoulder_roll: 0.8939, l_elbow: 0.6086, r_shoulder_pitch: 0.057, r_shoulder_roll: -0.7114, r_elbow: 0.7004, l_hip_yaw: -0.0041, l_hip_roll: 0.0003,
    l_hip_pitch: 0.3035, l_knee: 0.7044, l_ankle_pitch: 0.511, l_ankle_roll: 0.0296, r_hip_yaw: 0.0066, r_hip_roll: 0.0968, r_hip_pitch: 0.5976, r_knee: 0.6064, r_ankle_pitch: 0.1195, r_ankle_roll: -0.0675}
- beat: 14.625
  pose: {head_pan: 0.0129, head_tilt: 0.0211, l_shoulder_pitch: 0.2108, l_shoulder_roll: 0.9886, l_elbow: 0.6091, r_shoulder_pitch: 0.1166, r_shoulder_roll: -0.8153, r_elbow: 0.7222, l_hip_yaw: -0.0053,
    l_hip_roll: 0.0004, l_hip_pitch: 0.2953, l_knee: 0.7054, l_ankle_pitch: 0.5128, l_ankle_roll: 0.0298, r_hip_yaw: 0.0047, r_hip_roll: 0.097, r_hip_pitch: 0.5906, r_knee: 0.6104, r_ankle_pitch: 0.1231,
    r_ankle_roll: -0.0674}
- beat: 14.75
  pose: {head_pan: 0.013, head_tilt: 0.0171, l_shoulder_pitch: 0.2557, l_shoulder_roll: 1.0689, l_elbow: 0.6147, r_shoulder_pitch: 0.1727, r_shoulder_roll: -0.9141, r_elbow: 0.7311, l_hip_yaw: -0.0072,
    l_hip_roll: -0.0007, l_hip_pitch: 0.2868, l_knee: 0.705, l_ankle_pitch: 0.5141, l_ankle_roll: 0.0305, r_hip_yaw: 0.0021, r_hip_roll: 0.096, r_hip_pitch: 0.5841, r_knee: 0.6153, r_ankle_pitch: 0.1275,
    r_ankle_roll: -0.0667}
- beat: 14.875
  pose: {head_pan: 0.0144, head_tilt: 0.0122, l_shoulder_pitch: 0.3035, l_shoulder_roll: 1.1389, l_elbow: 0.6186, r_shoulder_pitch: 0.23, r_shoulder_roll: -1.0073, r_elbow: 0.7283, l_hip_yaw: -0.0092, l_hip_roll: -0.0022,
    l_hip_pitch: 0.2782, l_knee: 0.7038, l_ankle_pitch: 0.5153, l_ankle_roll: 0.0314, r_hip_yaw: -0.0004, r_hip_roll: 0.0946, r_hip_pitch: 0.5782, r_knee: 0.6205, r_ankle_pitch: 0.1324, r_ankle_roll: -0.0659}
- beat: 15
  pose: {head_pan: 0.0159, head_tilt: 0.0075, l_shoulder_pitch: 0.3516, l_shoulder_roll: 1.2013, l_elbow: 0.6148, r_shoulder_pitch: 0.2939, r_shoulder_roll: -1.092, r_elbow: 0.7149, l_hip_yaw: -0.0102,
    l_hip_roll: -0.0037, l_hip_pitch: 0.2703, l_knee: 0.7024, l_ankle_pitch: 0.5165, l_ankle_roll: 0.0321, r_hip_yaw: -0.002, r_hip_roll: 0.0932, r_hip_pitch: 0.5732, r_knee: 0.6253, r_ankle_pitch: 0.1369,
    r_ankle_roll: -0.0651}
- beat: 15.125
  pose: {head_pan: 0.0171, head_tilt: 0.0038, l_shoulder_pitch: 0.3936, l_shoulder_roll: 1.2581, l_elbow: 0.6046, r_shoulder_pitch: 0.3639, r_shoulder_roll: -1.1679, r_elbow: 0.6973, l_hip_yaw: -0.0103,
    l_hip_roll: -0.0051, l_hip_pitch: 0.2636, l_knee: 0.7007, l_ankle_pitch: 0.5177, l_ankle_roll: 0.0329, r_hip_yaw: -0.0025, r_hip_roll: 0.0919, r_hip_pitch: 0.5694, r_knee: 0.6294, r_ankle_pitch: 0.1409,
    r_ankle_roll: -0.0644}
- beat: 15.25
  pose: {head_pan: 0.0179, head_tilt: 0.0005, l_shoulder_pitch: 0.4175, l_shoulder_roll: 1.308, l_elbow: 0.5905, r_shoulder_pitch: 0.4361, r_shoulder_roll: -1.232, r_elbow: 0.6782, l_hip_yaw: -0.0094, l_hip_roll: -0.0066,
    l_hip_pitch: 0.2577, l_knee: 0.6988, l_ankle_pitch: 0.5187, l_ankle_roll: 0.0335, r_hip_yaw: -0.0019, r_hip_roll: 0.0904, r_hip_pitch: 0.5667, r_knee: 0.6331, r_ankle_pitch: 0.1443, r_ankle_roll: -0.0638}
- beat: 15.375
  pose: {head_pan: 0.0178, head_tilt: -0.0038, l_shoulder_pitch: 0.4206, l_shoulder_roll: 1.3524, l_elbow: 0.5772, r_shoulder_pitch: 0.5027, r_shoulder_roll: -1.2857, r_elbow: 0.6596, l_hip_yaw: -0.0081,
    l_hip_roll: -0.0077, l_hip_pitch: 0.2522, l_knee: 0.697, l_ankle_pitch: 0.52, l_ankle_roll: 0.034, r_hip_yaw: -0.0007, r_hip_roll: 0.0894, r_hip_pitch: 0.5643, r_knee: 0.6364, r_ankle_pitch: 0.1476,
    r_ankle_roll: -0.0634}
- beat: 15.5
  pose: {head_pan: 0.0169, head_tilt: -0.0087, l_shoulder_pitch: 0.3924, l_shoulder_roll: 1.3886, l_elbow: 0.5683, r_shoulder_pitch: 0.5542, r_shoulder_roll: -1.3263, r_elbow: 0.6444, l_hip_yaw: -0.0065,
    l_hip_roll: -0.0078, l_hip_pitch: 0.247, l_knee: 0.6958, l_ankle_pitch: 0.5217, l_ankle_roll: 0.0341, r_hip_yaw: 0.0006, r_hip_roll: 0.0893, r_hip_pitch: 0.5617, r_knee: 0.639, r_ankle_pitch: 0.1506,
    r_ankle_roll: -0.0633}
- beat: 15.625
  pose: {head_pan: 0.0161, head_tilt: -0.0125, l_shoulder_pitch: 0.3349, l_shoulder_roll: 1.4156, l_elbow: 0.5629, r_shoulder_pitch: 0.5916, r_shoulder_roll: -1.3568, r_elbow: 0.6319, l_hip_yaw: -0.0051,
    l_hip_roll: -0.0078, l_hip_pitch: 0.2425, l_knee: 0.6948, l_ankle_pitch: 0.5233, l_ankle_roll: 0.0342, r_hip_yaw: 0.0018, r_hip_roll: 0.0894, r_hip_pitch: 0.5593, r_knee: 0.6413, r_ankle_pitch: 0.1533,
    r_ankle_roll: -0.0632}
- beat: 15.75
  pose: {head_pan: 0.0161, head_tilt: -0.0142, l_shoulder_pitch: 0.2561, l_shoulder_roll: 1.4295, l_elbow: 0.5574, r_shoulder_pitch: 0.615, r_shoulder_roll: -1.3773, r_elbow: 0.6195, l_hip_yaw: -0.004,
    l_hip_roll: -0.0082, l_hip_pitch: 0.2395, l_knee: 0.6936, l_ankle_pitch: 0.5242, l_ankle_roll: 0.0344, r_hip_yaw: 0.0028, r_hip_roll: 0.0889, r_hip_pitch: 0.5582, r_knee: 0.6431, r_ankle_pitch: 0.1552,
    r_ankle_roll: -0.063}
- beat: 15.875
  pose: {head_pan: 0.0167, head_tilt: -0.0151, l_shoulder_pitch: 0.1888, l_shoulder_roll: 1.4316, l_elbow: 0.5479, r_shoulder_pitch: 0.6291, r_shoulder_roll: -1.3901, r_elbow: 0.6053, l_hip_yaw: -0.0035,
    l_hip_roll: -0.0094, l_hip_pitch: 0.2379, l_knee: 0.6922, l_ankle_pitch: 0.5243, l_ankle_roll: 0.0348, r_hip_yaw: 0.0033, r_hip_roll: 0.0878, r_hip_pitch: 0.5582, r_knee: 0.6445, r_ankle_pitch: 0.1565,
    r_ankle_roll: -0.0626}
- beat: 16
  pose: {head_pan: 0.0171, head_tilt: -0.0164, l_shoulder_pitch: 0.1585, l_shoulder_roll: 1.4258, l_elbow: 0.5351, r_shoulder_pitch: 0.6375, r_shoulder_roll: -1.3949, r_elbow: 0.5906, l_hip_yaw: -0.0035,
    l_hip_roll: -0.0106, l_hip_pitch: 0.2373, l_knee: 0.691, l_ankle_pitch: 0.5238, l_ankle_roll: 0.0353, r_hip_yaw: 0.0034, r_hip_roll: 0.0866, r_hip_pitch: 0.5588, r_knee: 0.6455, r_ankle_pitch: 0.1571,
    r_ankle_roll: -0.0621}
