# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_149_152
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 149-152, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0289, head_tilt: 0.0121, l_shoulder_pitch: 1.0962, l_shoulder_roll: 0.1632, l_elbow: 1.0185, r_shoulder_pitch: 0.8812, r_shoulder_roll: -0.3152, r_elbow: 2.28, l_hip_yaw: 0.1229, l_hip_roll: -0.0277,
    l_hip_pitch: 0.1149, l_knee: 0.6911, l_ankle_pitch: 0.5598, l_ankle_roll: 0.0437, r_hip_yaw: 0.1213, r_hip_roll: 0.0681, r_hip_pitch: 0.5113, r_knee: 0.7019, r_ankle_pitch: 0.1742, r_ankle_roll: -0.0522}
- beat: 0.125
  pose: {head_pan: -0.0309, head_tilt: 0.0125, l_shoulder_pitch: 1.0973, l_shoulder_roll: 0.1647, l_elbow: 1.0228, r_shoulder_pitch: 0.8834, r_shoulder_roll: -0.3147, r_elbow: 2.2804, l_hip_yaw: 0.1262,
    l_hip_roll: -0.0292, l_hip_pitch: 0.1166, l_knee: 0.6904, l_ankle_pitch: 0.5592, l_ankle_roll: 0.0442, r_hip_yaw: 0.1248, r_hip_roll: 0.0665, r_hip_pitch: 0.5142, r_knee: 0.7012, r_ankle_pitch: 0.1724,
    r_ankle_roll: -0.0515}
- beat: 0.25
  pose: {head_pan: -0.0339, head_tilt: 0.0127, l_shoulder_pitch: 1.0976, l_shoulder_roll: 0.1672, l_elbow: 1.0304, r_shoulder_pitch: 0.8833, r_shoulder_roll: -0.3128, r_elbow: 2.2814, l_hip_yaw: 0.1324,
    l_hip_roll: -0.0313, l_hip_pitch: 0.1206, l_knee: 0.6897, l_ankle_pitch: 0.5581, l_ankle_roll: 0.0449, r_hip_yaw: 0.1313, r_hip_roll: 0.0641, r_hip_pitch: 0.5197, r_knee: 0.6992, r_ankle_pitch: 0.1684,
    r_ankle_roll: -0.0505}
- beat: 0.375
  pose: {head_pan: -0.038, head_tilt: 0.0123, l_shoulder_pitch: 1.0955, l_shoulder_roll: 0.1707, l_elbow: 1.0373, r_shoulder_pitch: 0.8806, r_shoulder_roll: -0.3086, r_elbow: 2.2815, l_hip_yaw: 0.1444,
    l_hip_roll: -0.035, l_hip_pitch: 0.1278, l_knee: 0.6885, l_ankle_pitch: 0.5563, l_ankle_roll: 0.0461, r_hip_yaw: 0.144, r_hip_roll: 0.0598, r_hip_pitch: 0.5298, r_knee: 0.6951, r_ankle_pitch: 0.1609,
    r_ankle_roll: -0.0487}
- beat: 0.5
  pose: {head_pan: -0.0452, head_tilt: 0.0109, l_shoulder_pitch: 1.0917, l_shoulder_roll: 0.1759, l_elbow: 1.0382, r_shoulder_pitch: 0.8936, r_shoulder_roll: -0.3022, r_elbow: 2.2756, l_hip_yaw: 0.1657,
    l_hip_roll: -0.0438, l_hip_pitch: 0.1341, l_knee: 0.6844, l_ankle_pitch: 0.5537, l_ankle_roll: 0.049, r_hip_yaw: 0.166, r_hip_roll: 0.0498, r_hip_pitch: 0.5446, r_knee: 0.693, r_ankle_pitch: 0.1519,
    r_ankle_roll: -0.0446}
- beat: 0.625
  pose: {head_pan: -0.0573, head_tilt: 0.0077, l_shoulder_pitch: 1.0961, l_shoulder_roll: 0.1887, l_elbow: 1.0319, r_shoulder_pitch: 0.9121, r_shoulder_roll: -0.2917, r_elbow: 2.2708, l_hip_yaw: 0.1956,
    l_hip_roll: -0.0538, l_hip_pitch: 0.1388, l_knee: 0.6797, l_ankle_pitch: 0.5523, l_ankle_roll: 0.0521, r_hip_yaw: 0.1966, r_hip_roll: 0.0378, r_hip_pitch: 0.5612, r_knee: 0.691, r_ankle_pitch: 0.1412,
    r_ankle_roll: -0.0395}
- beat: 0.75
  pose: {head_pan: -0.0665, head_tilt: 0.0043, l_shoulder_pitch: 1.1124, l_shoulder_roll: 0.1999, l_elbow: 1.0193, r_shoulder_pitch: 0.912, r_shoulder_roll: -0.281, r_elbow: 2.2687, l_hip_yaw: 0.2165, l_hip_roll: -0.059,
    l_hip_pitch: 0.1469, l_knee: 0.679, l_ankle_pitch: 0.5514, l_ankle_roll: 0.0535, r_hip_yaw: 0.2183, r_hip_roll: 0.031, r_hip_pitch: 0.5741, r_knee: 0.685, r_ankle_pitch: 0.1303, r_ankle_roll: -0.0365}
- beat: 0.875
  pose: {head_pan: -0.0705, head_tilt: 0.0024, l_shoulder_pitch: 1.1234, l_shoulder_roll: 0.2063, l_elbow: 1.0165, r_shoulder_pitch: 0.9104, r_shoulder_roll: -0.2747, r_elbow: 2.2646, l_hip_yaw: 0.2237,
    l_hip_roll: -0.0631, l_hip_pitch: 0.153, l_knee: 0.6782, l_ankle_pitch: 0.5496, l_ankle_roll: 0.0547, r_hip_yaw: 0.2259, r_hip_roll: 0.0262, r_hip_pitch: 0.5815, r_knee: 0.6818, r_ankle_pitch: 0.1246,
    r_ankle_roll: -0.0347}
- beat: 1
  pose: {head_pan: -0.0722, head_tilt: 0.0019, l_shoulder_pitch: 1.1286, l_shoulder_roll: 0.211, l_elbow: 1.02, r_shoulder_pitch: 0.9131, r_shoulder_roll: -0.2713, r_elbow: 2.2603, l_hip_yaw: 0.2246, l_hip_roll: -0.0668,
    l_hip_pitch: 0.1564, l_knee: 0.6769, l_ankle_pitch: 0.5476, l_ankle_roll: 0.0559, r_hip_yaw: 0.227, r_hip_roll: 0.0225, r_hip_pitch: 0.5856, r_knee: 0.6811, r_ankle_pitch: 0.1226, r_ankle_roll: -0.0334}
- beat: 1.125
  pose: {head_pan: -0.0739, head_tilt: 0.0017, l_shoulder_pitch: 1.1331, l_shoulder_roll: 0.2163, l_elbow: 1.0257, r_shoulder_pitch: 0.9176, r_shoulder_roll: -0.2677, r_elbow: 2.2556, l_hip_yaw: 0.2237,
    l_hip_roll: -0.0706, l_hip_pitch: 0.16, l_knee: 0.6753, l_ankle_pitch: 0.5451, l_ankle_roll: 0.0571, r_hip_yaw: 0.2264, r_hip_roll: 0.0186, r_hip_pitch: 0.5894, r_knee: 0.6806, r_ankle_pitch: 0.121,
    r_ankle_roll: -0.0322}
- beat: 1.25
  pose: {head_pan: -0.0766, head_tilt: 0.0024, l_shoulder_pitch: 1.1388, l_shoulder_roll: 0.2257, l_elbow: 1.0401, r_shoulder_pitch: 0.9276, r_shoulder_roll: -0.2606, r_elbow: 2.2479, l_hip_yaw: 0.2174,
    l_hip_roll: -0.0769, l_hip_pitch: 0.1671, l_knee: 0.6728, l_ankle_pitch: 0.5402, l_ankle_roll: 0.0591, r_hip_yaw: 0.2205, r_hip_roll: 0.0127, r_hip_pitch: 0.5952, r_knee: 0.68, r_ankle_pitch: 0.1191,
    r_ankle_roll: -0.0306}
- beat: 1.375
  pose: {head_pan: -0.0801, head_tilt: 0.0053, l_shoulder_pitch: 1.1405, l_shoulder_roll: 0.2361, l_elbow: 1.0633, r_shoulder_pitch: 0.933, r_shoulder_roll: -0.2472, r_elbow: 2.2427, l_hip_yaw: 0.195, l_hip_roll: -0.0826,
    l_hip_pitch: 0.1798, l_knee: 0.6709, l_ankle_pitch: 0.5318, l_ankle_roll: 0.0608, r_hip_yaw: 0.1987, r_hip_roll: 0.0085, r_hip_pitch: 0.5999, r_knee: 0.678, r_ankle_pitch: 0.1186, r_ankle_roll: -0.0303}
- beat: 1.5
  pose: {head_pan: -0.08, head_tilt: 0.0102, l_shoulder_pitch: 1.1184, l_shoulder_roll: 0.2398, l_elbow: 1.0742, r_shoulder_pitch: 0.9138, r_shoulder_roll: -0.2373, r_elbow: 2.247, l_hip_yaw: 0.1486, l_hip_roll: -0.0818,
    l_hip_pitch: 0.1868, l_knee: 0.67, l_ankle_pitch: 0.5234, l_ankle_roll: 0.0603, r_hip_yaw: 0.1524, r_hip_roll: 0.0119, r_hip_pitch: 0.5924, r_knee: 0.681, r_ankle_pitch: 0.1287, r_ankle_roll: -0.0335}
- beat: 1.625
  pose: {head_pan: -0.0798, head_tilt: 0.0144, l_shoulder_pitch: 1.0716, l_shoulder_roll: 0.2409, l_elbow: 1.0632, r_shoulder_pitch: 0.8914, r_shoulder_roll: -0.2392, r_elbow: 2.2453, l_hip_yaw: 0.0919,
    l_hip_roll: -0.0767, l_hip_pitch: 0.1739, l_knee: 0.6685, l_ankle_pitch: 0.5201, l_ankle_roll: 0.0582, r_hip_yaw: 0.0943, r_hip_roll: 0.0195, r_hip_pitch: 0.5674, r_knee: 0.6961, r_ankle_pitch: 0.1542,
    r_ankle_roll: -0.0381}
- beat: 1.75
  pose: {head_pan: -0.0819, head_tilt: 0.0149, l_shoulder_pitch: 1.0319, l_shoulder_roll: 0.2424, l_elbow: 1.0499, r_shoulder_pitch: 0.8744, r_shoulder_roll: -0.2439, r_elbow: 2.2373, l_hip_yaw: 0.0464,
    l_hip_roll: -0.0775, l_hip_pitch: 0.1516, l_knee: 0.6646, l_ankle_pitch: 0.5196, l_ankle_roll: 0.0579, r_hip_yaw: 0.0471, r_hip_roll: 0.02, r_hip_pitch: 0.5411, r_knee: 0.7173, r_ankle_pitch: 0.1827,
    r_ankle_roll: -0.0395}
- beat: 1.875
  pose: {head_pan: -0.0831, head_tilt: 0.0136, l_shoulder_pitch: 1.0153, l_shoulder_roll: 0.246, l_elbow: 1.04, r_shoulder_pitch: 0.8621, r_shoulder_roll: -0.2451, r_elbow: 2.2332, l_hip_yaw: 0.0188, l_hip_roll: -0.0797,
    l_hip_pitch: 0.1358, l_knee: 0.6619, l_ankle_pitch: 0.5198, l_ankle_roll: 0.0582, r_hip_yaw: 0.0182, r_hip_roll: 0.0181, r_hip_pitch: 0.5239, r_knee: 0.7317, r_ankle_pitch: 0.2015, r_ankle_roll: -0.0396}
- beat: 2
  pose: {head_pan: -0.0831, head_tilt: 0.0128, l_shoulder_pitch: 1.0111, l_shoulder_roll: 0.2487, l_elbow: 1.0336, r_shoulder_pitch: 0.8546, r_shoulder_roll: -0.2436, r_elbow: 2.2317, l_hip_yaw: 0.0029,
    l_hip_roll: -0.0808, l_hip_pitch: 0.1276, l_knee: 0.6609, l_ankle_pitch: 0.52, l_ankle_roll: 0.0582, r_hip_yaw: 0.0016, r_hip_roll: 0.017, r_hip_pitch: 0.514, r_knee: 0.739, r_ankle_pitch: 0.2117, r_ankle_roll: -0.0396}
- beat: 2.125
  pose: {head_pan: -0.0826, head_tilt: 0.012, l_shoulder_pitch: 1.0096, l_shoulder_roll: 0.2511, l_elbow: 1.0276, r_shoulder_pitch: 0.8473, r_shoulder_roll: -0.2408, r_elbow: 2.2306, l_hip_yaw: -0.0129,
    l_hip_roll: -0.0817, l_hip_pitch: 0.1202, l_knee: 0.6604, l_ankle_pitch: 0.5202, l_ankle_roll: 0.0582, r_hip_yaw: -0.0149, r_hip_roll: 0.0161, r_hip_pitch: 0.5044, r_knee: 0.7456, r_ankle_pitch: 0.2213,
    r_ankle_roll: -0.0397}
- beat: 2.25
  pose: {head_pan: -0.0806, head_tilt: 0.011, l_shoulder_pitch: 1.0118, l_shoulder_roll: 0.2527, l_elbow: 1.0214, r_shoulder_pitch: 0.8357, r_shoulder_roll: -0.233, r_elbow: 2.2302, l_hip_yaw: -0.0394,
    l_hip_roll: -0.083, l_hip_pitch: 0.1114, l_knee: 0.6603, l_ankle_pitch: 0.52, l_ankle_roll: 0.0579, r_hip_yaw: -0.0422, r_hip_roll: 0.0145, r_hip_pitch: 0.4901, r_knee: 0.7539, r_ankle_pitch: 0.2349,
    r_ankle_roll: -0.0397}
- beat: 2.375
  pose: {head_pan: -0.0767, head_tilt: 0.0086, l_shoulder_pitch: 1.0135, l_shoulder_roll: 0.251, l_elbow: 1.025, r_shoulder_pitch: 0.8216, r_shoulder_roll: -0.2233, r_elbow: 2.2312, l_hip_yaw: -0.0805,
    l_hip_roll: -0.0858, l_hip_pitch: 0.1048, l_knee: 0.6605, l_ankle_pitch: 0.5175, l_ankle_roll: 0.0577, r_hip_yaw: -0.0842, r_hip_roll: 0.0107, r_hip_pitch: 0.4728, r_knee: 0.7625, r_ankle_pitch: 0.2517,
    r_ankle_roll: -0.0389}
- beat: 2.5
  pose: {head_pan: -0.0735, head_tilt: 0.0047, l_shoulder_pitch: 1.0082, l_shoulder_roll: 0.2496, l_elbow: 1.04, r_shoulder_pitch: 0.8153, r_shoulder_roll: -0.2239, r_elbow: 2.2301, l_hip_yaw: -0.1283,
    l_hip_roll: -0.0882, l_hip_pitch: 0.1073, l_knee: 0.6616, l_ankle_pitch: 0.5119, l_ankle_roll: 0.0571, r_hip_yaw: -0.1323, r_hip_roll: 0.0064, r_hip_pitch: 0.4592, r_knee: 0.766, r_ankle_pitch: 0.2646,
    r_ankle_roll: -0.0375}
- beat: 2.625
  pose: {head_pan: -0.0711, head_tilt: 0.0034, l_shoulder_pitch: 1.0051, l_shoulder_roll: 0.2502, l_elbow: 1.0514, r_shoulder_pitch: 0.814, r_shoulder_roll: -0.2265, r_elbow: 2.2294, l_hip_yaw: -0.1627,
    l_hip_roll: -0.0862, l_hip_pitch: 0.1173, l_knee: 0.664, l_ankle_pitch: 0.5063, l_ankle_roll: 0.0553, r_hip_yaw: -0.1664, r_hip_roll: 0.0066, r_hip_pitch: 0.4539, r_knee: 0.7623, r_ankle_pitch: 0.2682,
    r_ankle_roll: -0.0376}
- beat: 2.75
  pose: {head_pan: -0.0689, head_tilt: 0.0007, l_shoulder_pitch: 1.0085, l_shoulder_roll: 0.2524, l_elbow: 1.0567, r_shoulder_pitch: 0.8115, r_shoulder_roll: -0.2257, r_elbow: 2.2313, l_hip_yaw: -0.172,
    l_hip_roll: -0.0804, l_hip_pitch: 0.1274, l_knee: 0.6671, l_ankle_pitch: 0.5041, l_ankle_roll: 0.0529, r_hip_yaw: -0.1753, r_hip_roll: 0.0119, r_hip_pitch: 0.4554, r_knee: 0.7547, r_ankle_pitch: 0.2639,
    r_ankle_roll: -0.0394}
- beat: 2.875
  pose: {head_pan: -0.067, head_tilt: -0.0031, l_shoulder_pitch: 1.0135, l_shoulder_roll: 0.2527, l_elbow: 1.058, r_shoulder_pitch: 0.8092, r_shoulder_roll: -0.2248, r_elbow: 2.2323, l_hip_yaw: -0.1678,
    l_hip_roll: -0.0745, l_hip_pitch: 0.1335, l_knee: 0.6701, l_ankle_pitch: 0.5046, l_ankle_roll: 0.051, r_hip_yaw: -0.1708, r_hip_roll: 0.0181, r_hip_pitch: 0.4582, r_knee: 0.748, r_ankle_pitch: 0.2579,
    r_ankle_roll: -0.0416}
- beat: 3
  pose: {head_pan: -0.0656, head_tilt: -0.0056, l_shoulder_pitch: 1.0169, l_shoulder_roll: 0.2518, l_elbow: 1.0585, r_shoulder_pitch: 0.8081, r_shoulder_roll: -0.2248, r_elbow: 2.2329, l_hip_yaw: -0.1619,
    l_hip_roll: -0.0704, l_hip_pitch: 0.1368, l_knee: 0.6722, l_ankle_pitch: 0.5056, l_ankle_roll: 0.0499, r_hip_yaw: -0.1647, r_hip_roll: 0.0225, r_hip_pitch: 0.4604, r_knee: 0.7436, r_ankle_pitch: 0.2534,
    r_ankle_roll: -0.0431}
- beat: 3.125
  pose: {head_pan: -0.0641, head_tilt: -0.0082, l_shoulder_pitch: 1.0203, l_shoulder_roll: 0.2501, l_elbow: 1.059, r_shoulder_pitch: 0.8076, r_shoulder_roll: -0.2255, r_elbow: 2.2335, l_hip_yaw: -0.1536,
    l_hip_roll: -0.0662, l_hip_pitch: 0.1398, l_knee: 0.6743, l_ankle_pitch: 0.507, l_ankle_roll: 0.0487, r_hip_yaw: -0.1561, r_hip_roll: 0.0272, r_hip_pitch: 0.4631, r_knee: 0.7388, r_ankle_pitch: 0.2483,
    r_ankle_roll: -0.0447}
- beat: 3.25
  pose: {head_pan: -0.0612, head_tilt: -0.0116, l_shoulder_pitch: 1.0249, l_shoulder_roll: 0.2452, l_elbow: 1.0606, r_shoulder_pitch: 0.8088, r_shoulder_roll: -0.2289, r_elbow: 2.2354, l_hip_yaw: -0.1342,
    l_hip_roll: -0.0594, l_hip_pitch: 0.1442, l_knee: 0.6779, l_ankle_pitch: 0.5102, l_ankle_roll: 0.0472, r_hip_yaw: -0.1364, r_hip_roll: 0.0351, r_hip_pitch: 0.4687, r_knee: 0.7309, r_ankle_pitch: 0.2387,
    r_ankle_roll: -0.0473}
- beat: 3.375
  pose: {head_pan: -0.0574, head_tilt: -0.0142, l_shoulder_pitch: 1.0309, l_shoulder_roll: 0.2353, l_elbow: 1.0635, r_shoulder_pitch: 0.8173, r_shoulder_roll: -0.2369, r_elbow: 2.2398, l_hip_yaw: -0.0948,
    l_hip_roll: -0.0506, l_hip_pitch: 0.1491, l_knee: 0.6825, l_ankle_pitch: 0.5162, l_ankle_roll: 0.0457, r_hip_yaw: -0.0965, r_hip_roll: 0.0455, r_hip_pitch: 0.4797, r_knee: 0.7194, r_ankle_pitch: 0.2225,
    r_ankle_roll: -0.0504}
- beat: 3.5
  pose: {head_pan: -0.056, head_tilt: -0.0125, l_shoulder_pitch: 1.0505, l_shoulder_roll: 0.2261, l_elbow: 1.0667, r_shoulder_pitch: 0.8383, r_shoulder_roll: -0.2425, r_elbow: 2.2457, l_hip_yaw: -0.0422,
    l_hip_roll: -0.0409, l_hip_pitch: 0.1573, l_knee: 0.6885, l_ankle_pitch: 0.5237, l_ankle_roll: 0.044, r_hip_yaw: -0.0429, r_hip_roll: 0.0566, r_hip_pitch: 0.4961, r_knee: 0.7038, r_ankle_pitch: 0.2002,
    r_ankle_roll: -0.0535}
- beat: 3.625
  pose: {head_pan: -0.0573, head_tilt: -0.0085, l_shoulder_pitch: 1.0843, l_shoulder_roll: 0.2192, l_elbow: 1.0704, r_shoulder_pitch: 0.8569, r_shoulder_roll: -0.2466, r_elbow: 2.2493, l_hip_yaw: 0.001,
    l_hip_roll: -0.0329, l_hip_pitch: 0.1705, l_knee: 0.695, l_ankle_pitch: 0.5286, l_ankle_roll: 0.0423, r_hip_yaw: 0.0015, r_hip_roll: 0.065, r_hip_pitch: 0.5131, r_knee: 0.6869, r_ankle_pitch: 0.1779,
    r_ankle_roll: -0.0556}
- beat: 3.75
  pose: {head_pan: -0.0594, head_tilt: -0.0074, l_shoulder_pitch: 1.1015, l_shoulder_roll: 0.2129, l_elbow: 1.0746, r_shoulder_pitch: 0.8584, r_shoulder_roll: -0.2502, r_elbow: 2.2505, l_hip_yaw: 0.0284,
    l_hip_roll: -0.0324, l_hip_pitch: 0.1803, l_knee: 0.6968, l_ankle_pitch: 0.5297, l_ankle_roll: 0.0428, r_hip_yaw: 0.0296, r_hip_roll: 0.0654, r_hip_pitch: 0.5271, r_knee: 0.6774, r_ankle_pitch: 0.1636,
    r_ankle_roll: -0.055}
- beat: 3.875
  pose: {head_pan: -0.0613, head_tilt: -0.0087, l_shoulder_pitch: 1.1022, l_shoulder_roll: 0.2118, l_elbow: 1.0776, r_shoulder_pitch: 0.85, r_shoulder_roll: -0.2488, r_elbow: 2.2508, l_hip_yaw: 0.0447,
    l_hip_roll: -0.0348, l_hip_pitch: 0.1844, l_knee: 0.696, l_ankle_pitch: 0.5298, l_ankle_roll: 0.0439, r_hip_yaw: 0.0465, r_hip_roll: 0.0628, r_hip_pitch: 0.5358, r_knee: 0.6741, r_ankle_pitch: 0.1565,
    r_ankle_roll: -0.0537}
- beat: 4
  pose: {head_pan: -0.0626, head_tilt: -0.0102, l_shoulder_pitch: 1.1002, l_shoulder_roll: 0.2127, l_elbow: 1.0788, r_shoulder_pitch: 0.8431, r_shoulder_roll: -0.2469, r_elbow: 2.2512, l_hip_yaw: 0.0546,
    l_hip_roll: -0.0367, l_hip_pitch: 0.1859, l_knee: 0.6951, l_ankle_pitch: 0.5299, l_ankle_roll: 0.0446, r_hip_yaw: 0.0566, r_hip_roll: 0.0607, r_hip_pitch: 0.5407, r_knee: 0.6729, r_ankle_pitch: 0.1529,
    r_ankle_roll: -0.0528}
- beat: 4.125
  pose: {head_pan: -0.0641, head_tilt: -0.0119, l_shoulder_pitch: 1.0974, l_shoulder_roll: 0.2157, l_elbow: 1.0789, r_shoulder_pitch: 0.8363, r_shoulder_roll: -0.2452, r_elbow: 2.2523, l_hip_yaw: 0.065,
    l_hip_roll: -0.039, l_hip_pitch: 0.1867, l_knee: 0.694, l_ankle_pitch: 0.5301, l_ankle_roll: 0.0455, r_hip_yaw: 0.0672, r_hip_roll: 0.0582, r_hip_pitch: 0.5454, r_knee: 0.6722, r_ankle_pitch: 0.1496,
    r_ankle_roll: -0.0518}
- beat: 4.25
  pose: {head_pan: -0.0672, head_tilt: -0.0139, l_shoulder_pitch: 1.0943, l_shoulder_roll: 0.2226, l_elbow: 1.0783, r_shoulder_pitch: 0.8285, r_shoulder_roll: -0.2436, r_elbow: 2.2552, l_hip_yaw: 0.0833,
    l_hip_roll: -0.0433, l_hip_pitch: 0.1884, l_knee: 0.692, l_ankle_pitch: 0.5304, l_ankle_roll: 0.047, r_hip_yaw: 0.0859, r_hip_roll: 0.0534, r_hip_pitch: 0.554, r_knee: 0.6706, r_ankle_pitch: 0.1435,
    r_ankle_roll: -0.0498}
- beat: 4.375
  pose: {head_pan: -0.0754, head_tilt: -0.0141, l_shoulder_pitch: 1.0951, l_shoulder_roll: 0.2347, l_elbow: 1.0812, r_shoulder_pitch: 0.8242, r_shoulder_roll: -0.2436, r_elbow: 2.2618, l_hip_yaw: 0.1159,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1974, l_knee: 0.6905, l_ankle_pitch: 0.5303, l_ankle_roll: 0.0495, r_hip_yaw: 0.1194, r_hip_roll: 0.0451, r_hip_pitch: 0.5718, r_knee: 0.6635, r_ankle_pitch: 0.1289,
    r_ankle_roll: -0.0461}
- beat: 4.5
  pose: {head_pan: -0.0883, head_tilt: -0.0144, l_shoulder_pitch: 1.0944, l_shoulder_roll: 0.2488, l_elbow: 1.092, r_shoulder_pitch: 0.8028, r_shoulder_roll: -0.2417, r_elbow: 2.2736, l_hip_yaw: 0.1584,
    l_hip_roll: -0.0555, l_hip_pitch: 0.2189, l_knee: 0.6944, l_ankle_pitch: 0.5311, l_ankle_roll: 0.0511, r_hip_yaw: 0.1636, r_hip_roll: 0.0378, r_hip_pitch: 0.5973, r_knee: 0.6451, r_ankle_pitch: 0.1034,
    r_ankle_roll: -0.0423}
- beat: 4.625
  pose: {head_pan: -0.096, head_tilt: -0.0168, l_shoulder_pitch: 1.0855, l_shoulder_roll: 0.2569, l_elbow: 1.0864, r_shoulder_pitch: 0.7745, r_shoulder_roll: -0.2499, r_elbow: 2.2846, l_hip_yaw: 0.1887,
    l_hip_roll: -0.0582, l_hip_pitch: 0.2335, l_knee: 0.6987, l_ankle_pitch: 0.533, l_ankle_roll: 0.0519, r_hip_yaw: 0.1949, r_hip_roll: 0.0332, r_hip_pitch: 0.6136, r_knee: 0.6315, r_ankle_pitch: 0.0857,
    r_ankle_roll: -0.0397}
- beat: 4.75
  pose: {head_pan: -0.0989, head_tilt: -0.019, l_shoulder_pitch: 1.0736, l_shoulder_roll: 0.2562, l_elbow: 1.0708, r_shoulder_pitch: 0.7735, r_shoulder_roll: -0.2586, r_elbow: 2.29, l_hip_yaw: 0.2004, l_hip_roll: -0.0606,
    l_hip_pitch: 0.2293, l_knee: 0.6971, l_ankle_pitch: 0.5348, l_ankle_roll: 0.0528, r_hip_yaw: 0.2065, r_hip_roll: 0.0301, r_hip_pitch: 0.6153, r_knee: 0.6333, r_ankle_pitch: 0.085, r_ankle_roll: -0.038}
- beat: 4.875
  pose: {head_pan: -0.0998, head_tilt: -0.0195, l_shoulder_pitch: 1.0641, l_shoulder_roll: 0.2538, l_elbow: 1.0622, r_shoulder_pitch: 0.7791, r_shoulder_roll: -0.2605, r_elbow: 2.294, l_hip_yaw: 0.2033,
    l_hip_roll: -0.0614, l_hip_pitch: 0.2167, l_knee: 0.6934, l_ankle_pitch: 0.5369, l_ankle_roll: 0.0531, r_hip_yaw: 0.2088, r_hip_roll: 0.0291, r_hip_pitch: 0.6099, r_knee: 0.6416, r_ankle_pitch: 0.0919,
    r_ankle_roll: -0.0376}
- beat: 5
  pose: {head_pan: -0.0998, head_tilt: -0.0191, l_shoulder_pitch: 1.0584, l_shoulder_roll: 0.2518, l_elbow: 1.0582, r_shoulder_pitch: 0.7824, r_shoulder_roll: -0.261, r_elbow: 2.2968, l_hip_yaw: 0.2038,
    l_hip_roll: -0.0618, l_hip_pitch: 0.206, l_knee: 0.6903, l_ankle_pitch: 0.5385, l_ankle_roll: 0.0533, r_hip_yaw: 0.2087, r_hip_roll: 0.0287, r_hip_pitch: 0.6046, r_knee: 0.6489, r_ankle_pitch: 0.0984,
    r_ankle_roll: -0.0374}
- beat: 5.125
  pose: {head_pan: -0.0992, head_tilt: -0.018, l_shoulder_pitch: 1.0533, l_shoulder_roll: 0.249, l_elbow: 1.0553, r_shoulder_pitch: 0.7848, r_shoulder_roll: -0.2618, r_elbow: 2.2996, l_hip_yaw: 0.2037,
    l_hip_roll: -0.0625, l_hip_pitch: 0.1937, l_knee: 0.6867, l_ankle_pitch: 0.5401, l_ankle_roll: 0.0535, r_hip_yaw: 0.2079, r_hip_roll: 0.0281, r_hip_pitch: 0.5985, r_knee: 0.6577, r_ankle_pitch: 0.1063,
    r_ankle_roll: -0.0372}
- beat: 5.25
  pose: {head_pan: -0.0973, head_tilt: -0.0151, l_shoulder_pitch: 1.0464, l_shoulder_roll: 0.2432, l_elbow: 1.0529, r_shoulder_pitch: 0.7873, r_shoulder_roll: -0.2642, r_elbow: 2.3033, l_hip_yaw: 0.2025,
    l_hip_roll: -0.0648, l_hip_pitch: 0.1708, l_knee: 0.6795, l_ankle_pitch: 0.5428, l_ankle_roll: 0.0544, r_hip_yaw: 0.2056, r_hip_roll: 0.0261, r_hip_pitch: 0.5875, r_knee: 0.6748, r_ankle_pitch: 0.1214,
    r_ankle_roll: -0.0365}
- beat: 5.375
  pose: {head_pan: -0.0941, head_tilt: -0.0105, l_shoulder_pitch: 1.0422, l_shoulder_roll: 0.2354, l_elbow: 1.0558, r_shoulder_pitch: 0.7876, r_shoulder_roll: -0.2679, r_elbow: 2.3041, l_hip_yaw: 0.2021,
    l_hip_roll: -0.0726, l_hip_pitch: 0.1342, l_knee: 0.6663, l_ankle_pitch: 0.5461, l_ankle_roll: 0.0573, r_hip_yaw: 0.2034, r_hip_roll: 0.0184, r_hip_pitch: 0.5725, r_knee: 0.7047, r_ankle_pitch: 0.1461,
    r_ankle_roll: -0.0338}
- beat: 5.5
  pose: {head_pan: -0.0931, head_tilt: -0.0093, l_shoulder_pitch: 1.0487, l_shoulder_roll: 0.2339, l_elbow: 1.0575, r_shoulder_pitch: 0.7856, r_shoulder_roll: -0.264, r_elbow: 2.2989, l_hip_yaw: 0.2118,
    l_hip_roll: -0.0834, l_hip_pitch: 0.0979, l_knee: 0.6527, l_ankle_pitch: 0.55, l_ankle_roll: 0.061, r_hip_yaw: 0.2113, r_hip_roll: 0.0071, r_hip_pitch: 0.5621, r_knee: 0.7355, r_ankle_pitch: 0.1686,
    r_ankle_roll: -0.0295}
- beat: 5.625
  pose: {head_pan: -0.0924, head_tilt: -0.0096, l_shoulder_pitch: 1.0487, l_shoulder_roll: 0.2303, l_elbow: 1.0604, r_shoulder_pitch: 0.7839, r_shoulder_roll: -0.2576, r_elbow: 2.2957, l_hip_yaw: 0.2314,
    l_hip_roll: -0.0885, l_hip_pitch: 0.0795, l_knee: 0.6463, l_ankle_pitch: 0.554, l_ankle_roll: 0.0626, r_hip_yaw: 0.2302, r_hip_roll: 0.0005, r_hip_pitch: 0.561, r_knee: 0.7496, r_ankle_pitch: 0.1758,
    r_ankle_roll: -0.0264}
- beat: 5.75
  pose: {head_pan: -0.092, head_tilt: -0.0095, l_shoulder_pitch: 1.0351, l_shoulder_roll: 0.2271, l_elbow: 1.0688, r_shoulder_pitch: 0.7833, r_shoulder_roll: -0.2599, r_elbow: 2.2969, l_hip_yaw: 0.2531,
    l_hip_roll: -0.0906, l_hip_pitch: 0.0745, l_knee: 0.6441, l_ankle_pitch: 0.5569, l_ankle_roll: 0.0632, r_hip_yaw: 0.252, r_hip_roll: -0.0035, r_hip_pitch: 0.566, r_knee: 0.7518, r_ankle_pitch: 0.1732,
    r_ankle_roll: -0.0239}
- beat: 5.875
  pose: {head_pan: -0.0927, head_tilt: -0.0092, l_shoulder_pitch: 1.0275, l_shoulder_roll: 0.2268, l_elbow: 1.0702, r_shoulder_pitch: 0.7842, r_shoulder_roll: -0.2621, r_elbow: 2.2975, l_hip_yaw: 0.2703,
    l_hip_roll: -0.0902, l_hip_pitch: 0.0741, l_knee: 0.644, l_ankle_pitch: 0.5591, l_ankle_roll: 0.0628, r_hip_yaw: 0.2694, r_hip_roll: -0.0048, r_hip_pitch: 0.5706, r_knee: 0.7497, r_ankle_pitch: 0.1684,
    r_ankle_roll: -0.0226}
- beat: 6
  pose: {head_pan: -0.0937, head_tilt: -0.009, l_shoulder_pitch: 1.0259, l_shoulder_roll: 0.2275, l_elbow: 1.0684, r_shoulder_pitch: 0.7855, r_shoulder_roll: -0.2625, r_elbow: 2.2977, l_hip_yaw: 0.2822,
    l_hip_roll: -0.089, l_hip_pitch: 0.0748, l_knee: 0.6448, l_ankle_pitch: 0.5608, l_ankle_roll: 0.0622, r_hip_yaw: 0.2814, r_hip_roll: -0.0048, r_hip_pitch: 0.5736, r_knee: 0.7469, r_ankle_pitch: 0.1641,
    r_ankle_roll: -0.022}
- beat: 6.125
  pose: {head_pan: -0.0948, head_tilt: -0.0087, l_shoulder_pitch: 1.026, l_shoulder_roll: 0.2286, l_elbow: 1.0659, r_shoulder_pitch: 0.7873, r_shoulder_roll: -0.2625, r_elbow: 2.2977, l_hip_yaw: 0.2949,
    l_hip_roll: -0.0874, l_hip_pitch: 0.0759, l_knee: 0.6458, l_ankle_pitch: 0.5627, l_ankle_roll: 0.0615, r_hip_yaw: 0.2942, r_hip_roll: -0.0045, r_hip_pitch: 0.5769, r_knee: 0.7434, r_ankle_pitch: 0.1593,
    r_ankle_roll: -0.0215}
- beat: 6.25
  pose: {head_pan: -0.0965, head_tilt: -0.0083, l_shoulder_pitch: 1.0306, l_shoulder_roll: 0.2311, l_elbow: 1.0615, r_shoulder_pitch: 0.7916, r_shoulder_roll: -0.2615, r_elbow: 2.2978, l_hip_yaw: 0.3183,
    l_hip_roll: -0.084, l_hip_pitch: 0.0782, l_knee: 0.6481, l_ankle_pitch: 0.5663, l_ankle_roll: 0.0598, r_hip_yaw: 0.318, r_hip_roll: -0.0036, r_hip_pitch: 0.5826, r_knee: 0.7364, r_ankle_pitch: 0.1502,
    r_ankle_roll: -0.0205}
- beat: 6.375
  pose: {head_pan: -0.0969, head_tilt: -0.0084, l_shoulder_pitch: 1.0412, l_shoulder_roll: 0.2345, l_elbow: 1.0602, r_shoulder_pitch: 0.7979, r_shoulder_roll: -0.2607, r_elbow: 2.2987, l_hip_yaw: 0.3575,
    l_hip_roll: -0.079, l_hip_pitch: 0.08, l_knee: 0.6513, l_ankle_pitch: 0.5726, l_ankle_roll: 0.0572, r_hip_yaw: 0.3576, r_hip_roll: -0.0033, r_hip_pitch: 0.5914, r_knee: 0.7266, r_ankle_pitch: 0.1364,
    r_ankle_roll: -0.0185}
- beat: 6.5
  pose: {head_pan: -0.0944, head_tilt: -0.0097, l_shoulder_pitch: 1.046, l_shoulder_roll: 0.2308, l_elbow: 1.0653, r_shoulder_pitch: 0.7976, r_shoulder_roll: -0.2611, r_elbow: 2.2985, l_hip_yaw: 0.4037,
    l_hip_roll: -0.0757, l_hip_pitch: 0.0743, l_knee: 0.6516, l_ankle_pitch: 0.5802, l_ankle_roll: 0.055, r_hip_yaw: 0.4039, r_hip_roll: -0.0062, r_hip_pitch: 0.5994, r_knee: 0.7229, r_ankle_pitch: 0.1263,
    r_ankle_roll: -0.0146}
- beat: 6.625
  pose: {head_pan: -0.0942, head_tilt: -0.0104, l_shoulder_pitch: 1.0359, l_shoulder_roll: 0.2193, l_elbow: 1.0671, r_shoulder_pitch: 0.7918, r_shoulder_roll: -0.2619, r_elbow: 2.2954, l_hip_yaw: 0.4415,
    l_hip_roll: -0.0756, l_hip_pitch: 0.06, l_knee: 0.6474, l_ankle_pitch: 0.5866, l_ankle_roll: 0.054, r_hip_yaw: 0.4415, r_hip_roll: -0.0116, r_hip_pitch: 0.6033, r_knee: 0.7297, r_ankle_pitch: 0.1256,
    r_ankle_roll: -0.01}
- beat: 6.75
  pose: {head_pan: -0.0964, head_tilt: -0.0102, l_shoulder_pitch: 1.0286, l_shoulder_roll: 0.2164, l_elbow: 1.0667, r_shoulder_pitch: 0.7923, r_shoulder_roll: -0.2608, r_elbow: 2.2926, l_hip_yaw: 0.4649,
    l_hip_roll: -0.0762, l_hip_pitch: 0.0481, l_knee: 0.6435, l_ankle_pitch: 0.5906, l_ankle_roll: 0.0534, r_hip_yaw: 0.4646, r_hip_roll: -0.0158, r_hip_pitch: 0.605, r_knee: 0.7371, r_ankle_pitch: 0.1274,
    r_ankle_roll: -0.0069}
- beat: 6.875
  pose: {head_pan: -0.0973, head_tilt: -0.0099, l_shoulder_pitch: 1.0294, l_shoulder_roll: 0.2177, l_elbow: 1.0668, r_shoulder_pitch: 0.7948, r_shoulder_roll: -0.259, r_elbow: 2.2919, l_hip_yaw: 0.4757,
    l_hip_roll: -0.0762, l_hip_pitch: 0.0441, l_knee: 0.6422, l_ankle_pitch: 0.5923, l_ankle_roll: 0.053, r_hip_yaw: 0.4753, r_hip_roll: -0.0177, r_hip_pitch: 0.6062, r_knee: 0.7393, r_ankle_pitch: 0.1273,
    r_ankle_roll: -0.0055}
- beat: 7
  pose: {head_pan: -0.0973, head_tilt: -0.0099, l_shoulder_pitch: 1.0313, l_shoulder_roll: 0.2186, l_elbow: 1.0675, r_shoulder_pitch: 0.7958, r_shoulder_roll: -0.258, r_elbow: 2.2922, l_hip_yaw: 0.4799,
    l_hip_roll: -0.0764, l_hip_pitch: 0.0433, l_knee: 0.6419, l_ankle_pitch: 0.5929, l_ankle_roll: 0.0529, r_hip_yaw: 0.4796, r_hip_roll: -0.0185, r_hip_pitch: 0.6071, r_knee: 0.7394, r_ankle_pitch: 0.1266,
    r_ankle_roll: -0.005}
- beat: 7.125
  pose: {head_pan: -0.097, head_tilt: -0.0102, l_shoulder_pitch: 1.0338, l_shoulder_roll: 0.2193, l_elbow: 1.0689, r_shoulder_pitch: 0.7964, r_shoulder_roll: -0.2572, r_elbow: 2.2927, l_hip_yaw: 0.4827,
    l_hip_roll: -0.0766, l_hip_pitch: 0.0435, l_knee: 0.6419, l_ankle_pitch: 0.5931, l_ankle_roll: 0.0529, r_hip_yaw: 0.4824, r_hip_roll: -0.0192, r_hip_pitch: 0.608, r_knee: 0.7389, r_ankle_pitch: 0.1257,
    r_ankle_roll: -0.0045}
- beat: 7.25
  pose: {head_pan: -0.0954, head_tilt: -0.0116, l_shoulder_pitch: 1.0361, l_shoulder_roll: 0.22, l_elbow: 1.0736, r_shoulder_pitch: 0.7943, r_shoulder_roll: -0.2568, r_elbow: 2.2933, l_hip_yaw: 0.4823,
    l_hip_roll: -0.0775, l_hip_pitch: 0.0461, l_knee: 0.6424, l_ankle_pitch: 0.5925, l_ankle_roll: 0.0532, r_hip_yaw: 0.4821, r_hip_roll: -0.02, r_hip_pitch: 0.6092, r_knee: 0.7371, r_ankle_pitch: 0.1241,
    r_ankle_roll: -0.0043}
- beat: 7.375
  pose: {head_pan: -0.093, head_tilt: -0.0143, l_shoulder_pitch: 1.0334, l_shoulder_roll: 0.221, l_elbow: 1.0827, r_shoulder_pitch: 0.7875, r_shoulder_roll: -0.2568, r_elbow: 2.2919, l_hip_yaw: 0.4716,
    l_hip_roll: -0.0797, l_hip_pitch: 0.053, l_knee: 0.6435, l_ankle_pitch: 0.5898, l_ankle_roll: 0.0543, r_hip_yaw: 0.4715, r_hip_roll: -0.0206, r_hip_pitch: 0.6102, r_knee: 0.7334, r_ankle_pitch: 0.1225,
    r_ankle_roll: -0.0049}
- beat: 7.5
  pose: {head_pan: -0.0939, head_tilt: -0.0154, l_shoulder_pitch: 1.027, l_shoulder_roll: 0.2197, l_elbow: 1.0883, r_shoulder_pitch: 0.7868, r_shoulder_roll: -0.2573, r_elbow: 2.2881, l_hip_yaw: 0.4403,
    l_hip_roll: -0.0842, l_hip_pitch: 0.0668, l_knee: 0.6455, l_ankle_pitch: 0.5829, l_ankle_roll: 0.057, r_hip_yaw: 0.4405, r_hip_roll: -0.0203, r_hip_pitch: 0.6098, r_knee: 0.728, r_ankle_pitch: 0.1224,
    r_ankle_roll: -0.007}
- beat: 7.625
  pose: {head_pan: -0.0974, head_tilt: -0.0162, l_shoulder_pitch: 1.0271, l_shoulder_roll: 0.2185, l_elbow: 1.0932, r_shoulder_pitch: 0.7988, r_shoulder_roll: -0.2598, r_elbow: 2.2885, l_hip_yaw: 0.3907,
    l_hip_roll: -0.0923, l_hip_pitch: 0.0826, l_knee: 0.6456, l_ankle_pitch: 0.5718, l_ankle_roll: 0.0612, r_hip_yaw: 0.3914, r_hip_roll: -0.0213, r_hip_pitch: 0.6078, r_knee: 0.7259, r_ankle_pitch: 0.1268,
    r_ankle_roll: -0.0097}
- beat: 7.75
  pose: {head_pan: -0.0995, head_tilt: -0.017, l_shoulder_pitch: 1.0352, l_shoulder_roll: 0.2216, l_elbow: 1.1008, r_shoulder_pitch: 0.8096, r_shoulder_roll: -0.2604, r_elbow: 2.2915, l_hip_yaw: 0.3404,
    l_hip_roll: -0.1009, l_hip_pitch: 0.0965, l_knee: 0.6441, l_ankle_pitch: 0.56, l_ankle_roll: 0.0654, r_hip_yaw: 0.3414, r_hip_roll: -0.0238, r_hip_pitch: 0.6058, r_knee: 0.7269, r_ankle_pitch: 0.1334,
    r_ankle_roll: -0.0118}
- beat: 7.875
  pose: {head_pan: -0.1002, head_tilt: -0.0173, l_shoulder_pitch: 1.0436, l_shoulder_roll: 0.2248, l_elbow: 1.1058, r_shoulder_pitch: 0.8145, r_shoulder_roll: -0.2596, r_elbow: 2.2927, l_hip_yaw: 0.305,
    l_hip_roll: -0.1067, l_hip_pitch: 0.1062, l_knee: 0.6428, l_ankle_pitch: 0.5515, l_ankle_roll: 0.0679, r_hip_yaw: 0.3063, r_hip_roll: -0.0257, r_hip_pitch: 0.6045, r_knee: 0.7279, r_ankle_pitch: 0.1383,
    r_ankle_roll: -0.0131}
- beat: 8
  pose: {head_pan: -0.1003, head_tilt: -0.0176, l_shoulder_pitch: 1.0487, l_shoulder_roll: 0.2268, l_elbow: 1.1085, r_shoulder_pitch: 0.8166, r_shoulder_roll: -0.2588, r_elbow: 2.2929, l_hip_yaw: 0.2835,
    l_hip_roll: -0.1099, l_hip_pitch: 0.112, l_knee: 0.6419, l_ankle_pitch: 0.5464, l_ankle_roll: 0.0693, r_hip_yaw: 0.2849, r_hip_roll: -0.0267, r_hip_pitch: 0.6036, r_knee: 0.7285, r_ankle_pitch: 0.1413,
    r_ankle_roll: -0.0139}
- beat: 8.125
  pose: {head_pan: -0.1002, head_tilt: -0.018, l_shoulder_pitch: 1.0531, l_shoulder_roll: 0.229, l_elbow: 1.1111, r_shoulder_pitch: 0.8177, r_shoulder_roll: -0.2579, r_elbow: 2.2925, l_hip_yaw: 0.2618,
    l_hip_roll: -0.1126, l_hip_pitch: 0.1175, l_knee: 0.6411, l_ankle_pitch: 0.5414, l_ankle_roll: 0.0705, r_hip_yaw: 0.2634, r_hip_roll: -0.0274, r_hip_pitch: 0.6023, r_knee: 0.7294, r_ankle_pitch: 0.1447,
    r_ankle_roll: -0.0147}
- beat: 8.25
  pose: {head_pan: -0.0996, head_tilt: -0.019, l_shoulder_pitch: 1.0575, l_shoulder_roll: 0.233, l_elbow: 1.1156, r_shoulder_pitch: 0.8179, r_shoulder_roll: -0.2566, r_elbow: 2.291, l_hip_yaw: 0.2259, l_hip_roll: -0.1162,
    l_hip_pitch: 0.1254, l_knee: 0.6399, l_ankle_pitch: 0.5335, l_ankle_roll: 0.072, r_hip_yaw: 0.2276, r_hip_roll: -0.028, r_hip_pitch: 0.5993, r_knee: 0.7314, r_ankle_pitch: 0.151, r_ankle_roll: -0.0162}
- beat: 8.375
  pose: {head_pan: -0.098, head_tilt: -0.0206, l_shoulder_pitch: 1.0551, l_shoulder_roll: 0.2394, l_elbow: 1.1216, r_shoulder_pitch: 0.8142, r_shoulder_roll: -0.2558, r_elbow: 2.2878, l_hip_yaw: 0.174,
    l_hip_roll: -0.1183, l_hip_pitch: 0.1334, l_knee: 0.6388, l_ankle_pitch: 0.5238, l_ankle_roll: 0.0728, r_hip_yaw: 0.1757, r_hip_roll: -0.0264, r_hip_pitch: 0.5914, r_knee: 0.7354, r_ankle_pitch: 0.1623,
    r_ankle_roll: -0.0191}
- beat: 8.5
  pose: {head_pan: -0.0955, head_tilt: -0.0214, l_shoulder_pitch: 1.0459, l_shoulder_roll: 0.2442, l_elbow: 1.1239, r_shoulder_pitch: 0.8063, r_shoulder_roll: -0.2545, r_elbow: 2.286, l_hip_yaw: 0.1201,
    l_hip_roll: -0.114, l_hip_pitch: 0.1405, l_knee: 0.6409, l_ankle_pitch: 0.5164, l_ankle_roll: 0.0712, r_hip_yaw: 0.1217, r_hip_roll: -0.0191, r_hip_pitch: 0.5788, r_knee: 0.7369, r_ankle_pitch: 0.174,
    r_ankle_roll: -0.0237}
- beat: 8.625
  pose: {head_pan: -0.0928, head_tilt: -0.0245, l_shoulder_pitch: 1.0435, l_shoulder_roll: 0.2459, l_elbow: 1.125, r_shoulder_pitch: 0.8004, r_shoulder_roll: -0.2501, r_elbow: 2.2854, l_hip_yaw: 0.0791,
    l_hip_roll: -0.104, l_hip_pitch: 0.1549, l_knee: 0.6474, l_ankle_pitch: 0.5111, l_ankle_roll: 0.0674, r_hip_yaw: 0.0809, r_hip_roll: -0.0075, r_hip_pitch: 0.5705, r_knee: 0.7278, r_ankle_pitch: 0.1759,
    r_ankle_roll: -0.0291}
- beat: 8.75
  pose: {head_pan: -0.0905, head_tilt: -0.0298, l_shoulder_pitch: 1.0432, l_shoulder_roll: 0.2442, l_elbow: 1.1264, r_shoulder_pitch: 0.7986, r_shoulder_roll: -0.2492, r_elbow: 2.2822, l_hip_yaw: 0.053,
    l_hip_roll: -0.0977, l_hip_pitch: 0.1691, l_knee: 0.6518, l_ankle_pitch: 0.5063, l_ankle_roll: 0.065, r_hip_yaw: 0.0553, r_hip_roll: -0.0006, r_hip_pitch: 0.5686, r_knee: 0.7189, r_ankle_pitch: 0.1738,
    r_ankle_roll: -0.0321}
- beat: 8.875
  pose: {head_pan: -0.0893, head_tilt: -0.033, l_shoulder_pitch: 1.0387, l_shoulder_roll: 0.2417, l_elbow: 1.1266, r_shoulder_pitch: 0.7957, r_shoulder_roll: -0.249, r_elbow: 2.2797, l_hip_yaw: 0.0394,
    l_hip_roll: -0.0956, l_hip_pitch: 0.1753, l_knee: 0.6533, l_ankle_pitch: 0.5036, l_ankle_roll: 0.0642, r_hip_yaw: 0.0419, r_hip_roll: 0.0018, r_hip_pitch: 0.5676, r_knee: 0.7159, r_ankle_pitch: 0.1738,
    r_ankle_roll: -0.0332}
- beat: 9
  pose: {head_pan: -0.0886, head_tilt: -0.0342, l_shoulder_pitch: 1.0344, l_shoulder_roll: 0.2403, l_elbow: 1.1264, r_shoulder_pitch: 0.7929, r_shoulder_roll: -0.2485, r_elbow: 2.2788, l_hip_yaw: 0.0321,
    l_hip_roll: -0.0948, l_hip_pitch: 0.1776, l_knee: 0.6537, l_ankle_pitch: 0.5022, l_ankle_roll: 0.0638, r_hip_yaw: 0.0347, r_hip_roll: 0.0027, r_hip_pitch: 0.5667, r_knee: 0.7151, r_ankle_pitch: 0.1745,
    r_ankle_roll: -0.0337}
- beat: 9.125
  pose: {head_pan: -0.0881, head_tilt: -0.0347, l_shoulder_pitch: 1.0299, l_shoulder_roll: 0.2396, l_elbow: 1.1254, r_shoulder_pitch: 0.7903, r_shoulder_roll: -0.2478, r_elbow: 2.2791, l_hip_yaw: 0.0256,
    l_hip_roll: -0.0945, l_hip_pitch: 0.1788, l_knee: 0.6537, l_ankle_pitch: 0.5011, l_ankle_roll: 0.0636, r_hip_yaw: 0.0281, r_hip_roll: 0.003, r_hip_pitch: 0.5656, r_knee: 0.7153, r_ankle_pitch: 0.1758,
    r_ankle_roll: -0.0339}
- beat: 9.25
  pose: {head_pan: -0.0876, head_tilt: -0.0344, l_shoulder_pitch: 1.0242, l_shoulder_roll: 0.2397, l_elbow: 1.1217, r_shoulder_pitch: 0.7881, r_shoulder_roll: -0.2469, r_elbow: 2.2806, l_hip_yaw: 0.0153,
    l_hip_roll: -0.0948, l_hip_pitch: 0.1799, l_knee: 0.6532, l_ankle_pitch: 0.4992, l_ankle_roll: 0.0635, r_hip_yaw: 0.0178, r_hip_roll: 0.0028, r_hip_pitch: 0.5637, r_knee: 0.7164, r_ankle_pitch: 0.1784,
    r_ankle_roll: -0.0341}
- beat: 9.375
  pose: {head_pan: -0.0875, head_tilt: -0.0334, l_shoulder_pitch: 1.0251, l_shoulder_roll: 0.2412, l_elbow: 1.1113, r_shoulder_pitch: 0.7938, r_shoulder_roll: -0.2464, r_elbow: 2.2833, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0963, l_hip_pitch: 0.1801, l_knee: 0.6519, l_ankle_pitch: 0.4963, l_ankle_roll: 0.0637, r_hip_yaw: 0.0023, r_hip_roll: 0.0013, r_hip_pitch: 0.5608, r_knee: 0.7197, r_ankle_pitch: 0.1834,
    r_ankle_roll: -0.0339}
- beat: 9.5
  pose: {head_pan: -0.0874, head_tilt: -0.0334, l_shoulder_pitch: 1.0333, l_shoulder_roll: 0.241, l_elbow: 1.1076, r_shoulder_pitch: 0.8048, r_shoulder_roll: -0.2445, r_elbow: 2.2812, l_hip_yaw: -0.0234,
    l_hip_roll: -0.0982, l_hip_pitch: 0.178, l_knee: 0.6502, l_ankle_pitch: 0.493, l_ankle_roll: 0.0638, r_hip_yaw: -0.0213, r_hip_roll: -0.0008, r_hip_pitch: 0.5541, r_knee: 0.7257, r_ankle_pitch: 0.1923,
    r_ankle_roll: -0.0336}
- beat: 9.625
  pose: {head_pan: -0.0864, head_tilt: -0.0321, l_shoulder_pitch: 1.032, l_shoulder_roll: 0.24, l_elbow: 1.1217, r_shoulder_pitch: 0.8072, r_shoulder_roll: -0.2386, r_elbow: 2.2735, l_hip_yaw: -0.0554,
    l_hip_roll: -0.099, l_hip_pitch: 0.174, l_knee: 0.6492, l_ankle_pitch: 0.4898, l_ankle_roll: 0.0633, r_hip_yaw: -0.054, r_hip_roll: -0.0021, r_hip_pitch: 0.5426, r_knee: 0.7331, r_ankle_pitch: 0.205,
    r_ankle_roll: -0.0335}
- beat: 9.75
  pose: {head_pan: -0.0871, head_tilt: -0.0296, l_shoulder_pitch: 1.0226, l_shoulder_roll: 0.2453, l_elbow: 1.1335, r_shoulder_pitch: 0.8036, r_shoulder_roll: -0.2285, r_elbow: 2.2694, l_hip_yaw: -0.0822,
    l_hip_roll: -0.0954, l_hip_pitch: 0.1744, l_knee: 0.651, l_ankle_pitch: 0.4879, l_ankle_roll: 0.0612, r_hip_yaw: -0.0811, r_hip_roll: 0.0008, r_hip_pitch: 0.5331, r_knee: 0.7345, r_ankle_pitch: 0.2126,
    r_ankle_roll: -0.035}
- beat: 9.875
  pose: {head_pan: -0.0882, head_tilt: -0.0274, l_shoulder_pitch: 1.0186, l_shoulder_roll: 0.2518, l_elbow: 1.1368, r_shoulder_pitch: 0.8018, r_shoulder_roll: -0.2202, r_elbow: 2.2693, l_hip_yaw: -0.0971,
    l_hip_roll: -0.0894, l_hip_pitch: 0.178, l_knee: 0.6545, l_ankle_pitch: 0.4874, l_ankle_roll: 0.0586, r_hip_yaw: -0.096, r_hip_roll: 0.0064, r_hip_pitch: 0.5278, r_knee: 0.7309, r_ankle_pitch: 0.214,
    r_ankle_roll: -0.0372}
- beat: 10
  pose: {head_pan: -0.0888, head_tilt: -0.0256, l_shoulder_pitch: 1.019, l_shoulder_roll: 0.2553, l_elbow: 1.1373, r_shoulder_pitch: 0.8022, r_shoulder_roll: -0.2161, r_elbow: 2.2703, l_hip_yaw: -0.1049,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1821, l_knee: 0.6574, l_ankle_pitch: 0.4871, l_ankle_roll: 0.0565, r_hip_yaw: -0.1038, r_hip_roll: 0.0112, r_hip_pitch: 0.5256, r_knee: 0.7268, r_ankle_pitch: 0.2131,
    r_ankle_roll: -0.039}
- beat: 10.125
  pose: {head_pan: -0.0894, head_tilt: -0.0238, l_shoulder_pitch: 1.0204, l_shoulder_roll: 0.2581, l_elbow: 1.138, r_shoulder_pitch: 0.8034, r_shoulder_roll: -0.2135, r_elbow: 2.2716, l_hip_yaw: -0.1125,
    l_hip_roll: -0.0792, l_hip_pitch: 0.1871, l_knee: 0.6604, l_ankle_pitch: 0.4867, l_ankle_roll: 0.0544, r_hip_yaw: -0.1112, r_hip_roll: 0.016, r_hip_pitch: 0.524, r_knee: 0.7222, r_ankle_pitch: 0.2116,
    r_ankle_roll: -0.0408}
- beat: 10.25
  pose: {head_pan: -0.0902, head_tilt: -0.0212, l_shoulder_pitch: 1.0245, l_shoulder_roll: 0.2601, l_elbow: 1.1409, r_shoulder_pitch: 0.8061, r_shoulder_roll: -0.2136, r_elbow: 2.2742, l_hip_yaw: -0.1248,
    l_hip_roll: -0.071, l_hip_pitch: 0.1972, l_knee: 0.665, l_ankle_pitch: 0.4851, l_ankle_roll: 0.0512, r_hip_yaw: -0.1232, r_hip_roll: 0.0238, r_hip_pitch: 0.5231, r_knee: 0.7138, r_ankle_pitch: 0.208,
    r_ankle_roll: -0.0436}
- beat: 10.375
  pose: {head_pan: -0.091, head_tilt: -0.0201, l_shoulder_pitch: 1.0271, l_shoulder_roll: 0.2588, l_elbow: 1.1515, r_shoulder_pitch: 0.8051, r_shoulder_roll: -0.2215, r_elbow: 2.2758, l_hip_yaw: -0.1431,
    l_hip_roll: -0.0627, l_hip_pitch: 0.2124, l_knee: 0.6692, l_ankle_pitch: 0.4808, l_ankle_roll: 0.0479, r_hip_yaw: -0.1408, r_hip_roll: 0.0312, r_hip_pitch: 0.5247, r_knee: 0.704, r_ankle_pitch: 0.2032,
    r_ankle_roll: -0.046}
- beat: 10.5
  pose: {head_pan: -0.0911, head_tilt: -0.0219, l_shoulder_pitch: 1.0141, l_shoulder_roll: 0.2587, l_elbow: 1.1598, r_shoulder_pitch: 0.7885, r_shoulder_roll: -0.2227, r_elbow: 2.271, l_hip_yaw: -0.1622,
    l_hip_roll: -0.0615, l_hip_pitch: 0.2196, l_knee: 0.6688, l_ankle_pitch: 0.476, l_ankle_roll: 0.0468, r_hip_yaw: -0.1597, r_hip_roll: 0.0313, r_hip_pitch: 0.5247, r_knee: 0.7027, r_ankle_pitch: 0.2048,
    r_ankle_roll: -0.046}
- beat: 10.625
  pose: {head_pan: -0.09, head_tilt: -0.0217, l_shoulder_pitch: 1.0022, l_shoulder_roll: 0.2588, l_elbow: 1.1485, r_shoulder_pitch: 0.7792, r_shoulder_roll: -0.2131, r_elbow: 2.2696, l_hip_yaw: -0.1792,
    l_hip_roll: -0.0621, l_hip_pitch: 0.2183, l_knee: 0.6678, l_ankle_pitch: 0.4739, l_ankle_roll: 0.0463, r_hip_yaw: -0.177, r_hip_roll: 0.0296, r_hip_pitch: 0.5196, r_knee: 0.7062, r_ankle_pitch: 0.211,
    r_ankle_roll: -0.0455}
- beat: 10.75
  pose: {head_pan: -0.0885, head_tilt: -0.02, l_shoulder_pitch: 1.0064, l_shoulder_roll: 0.2529, l_elbow: 1.1382, r_shoulder_pitch: 0.793, r_shoulder_roll: -0.2135, r_elbow: 2.2735, l_hip_yaw: -0.1948,
    l_hip_roll: -0.0634, l_hip_pitch: 0.2179, l_knee: 0.6668, l_ankle_pitch: 0.4715, l_ankle_roll: 0.0462, r_hip_yaw: -0.1927, r_hip_roll: 0.0273, r_hip_pitch: 0.5157, r_knee: 0.7093, r_ankle_pitch: 0.2161,
    r_ankle_roll: -0.0445}
- beat: 10.875
  pose: {head_pan: -0.087, head_tilt: -0.0186, l_shoulder_pitch: 1.0108, l_shoulder_roll: 0.2483, l_elbow: 1.1379, r_shoulder_pitch: 0.8054, r_shoulder_roll: -0.2164, r_elbow: 2.2744, l_hip_yaw: -0.2037,
    l_hip_roll: -0.0655, l_hip_pitch: 0.2172, l_knee: 0.6653, l_ankle_pitch: 0.4696, l_ankle_roll: 0.0466, r_hip_yaw: -0.2018, r_hip_roll: 0.0245, r_hip_pitch: 0.514, r_knee: 0.712, r_ankle_pitch: 0.2195,
    r_ankle_roll: -0.0434}
- beat: 11
  pose: {head_pan: -0.0861, head_tilt: -0.0177, l_shoulder_pitch: 1.0124, l_shoulder_roll: 0.2464, l_elbow: 1.1408, r_shoulder_pitch: 0.8104, r_shoulder_roll: -0.2174, r_elbow: 2.274, l_hip_yaw: -0.2077,
    l_hip_roll: -0.0669, l_hip_pitch: 0.2164, l_knee: 0.6645, l_ankle_pitch: 0.4688, l_ankle_roll: 0.047, r_hip_yaw: -0.2058, r_hip_roll: 0.0228, r_hip_pitch: 0.5131, r_knee: 0.7137, r_ankle_pitch: 0.2213,
    r_ankle_roll: -0.0427}
- beat: 11.125
  pose: {head_pan: -0.0853, head_tilt: -0.0168, l_shoulder_pitch: 1.0132, l_shoulder_roll: 0.2452, l_elbow: 1.1448, r_shoulder_pitch: 0.8134, r_shoulder_roll: -0.2179, r_elbow: 2.2733, l_hip_yaw: -0.2107,
    l_hip_roll: -0.0682, l_hip_pitch: 0.2153, l_knee: 0.6637, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0473, r_hip_yaw: -0.2089, r_hip_roll: 0.0213, r_hip_pitch: 0.5121, r_knee: 0.7154, r_ankle_pitch: 0.2231,
    r_ankle_roll: -0.0422}
- beat: 11.25
  pose: {head_pan: -0.0841, head_tilt: -0.0154, l_shoulder_pitch: 1.0124, l_shoulder_roll: 0.2462, l_elbow: 1.1537, r_shoulder_pitch: 0.8114, r_shoulder_roll: -0.2176, r_elbow: 2.2719, l_hip_yaw: -0.2124,
    l_hip_roll: -0.0701, l_hip_pitch: 0.2128, l_knee: 0.6627, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0479, r_hip_yaw: -0.2107, r_hip_roll: 0.0193, r_hip_pitch: 0.5108, r_knee: 0.7178, r_ankle_pitch: 0.2254,
    r_ankle_roll: -0.0414}
- beat: 11.375
  pose: {head_pan: -0.0825, head_tilt: -0.0136, l_shoulder_pitch: 1.0096, l_shoulder_roll: 0.2536, l_elbow: 1.1638, r_shoulder_pitch: 0.805, r_shoulder_roll: -0.2199, r_elbow: 2.2699, l_hip_yaw: -0.2068,
    l_hip_roll: -0.0734, l_hip_pitch: 0.2094, l_knee: 0.6608, l_ankle_pitch: 0.4689, l_ankle_roll: 0.0492, r_hip_yaw: -0.2052, r_hip_roll: 0.0164, r_hip_pitch: 0.5118, r_knee: 0.7207, r_ankle_pitch: 0.2264,
    r_ankle_roll: -0.0405}
- beat: 11.5
  pose: {head_pan: -0.0819, head_tilt: -0.0123, l_shoulder_pitch: 1.0094, l_shoulder_roll: 0.2694, l_elbow: 1.1624, r_shoulder_pitch: 0.8084, r_shoulder_roll: -0.2304, r_elbow: 2.259, l_hip_yaw: -0.1861,
    l_hip_roll: -0.0769, l_hip_pitch: 0.213, l_knee: 0.6583, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0511, r_hip_yaw: -0.184, r_hip_roll: 0.0142, r_hip_pitch: 0.5231, r_knee: 0.7188, r_ankle_pitch: 0.2187,
    r_ankle_roll: -0.0401}
- beat: 11.625
  pose: {head_pan: -0.0799, head_tilt: -0.0077, l_shoulder_pitch: 0.9931, l_shoulder_roll: 0.2953, l_elbow: 1.157, r_shoulder_pitch: 0.7947, r_shoulder_roll: -0.2513, r_elbow: 2.2067, l_hip_yaw: -0.158,
    l_hip_roll: -0.0802, l_hip_pitch: 0.229, l_knee: 0.6551, l_ankle_pitch: 0.4641, l_ankle_roll: 0.0531, r_hip_yaw: -0.1545, r_hip_roll: 0.0126, r_hip_pitch: 0.5463, r_knee: 0.7097, r_ankle_pitch: 0.2012,
    r_ankle_roll: -0.0398}
- beat: 11.75
  pose: {head_pan: -0.0733, head_tilt: 0.0008, l_shoulder_pitch: 0.9432, l_shoulder_roll: 0.3252, l_elbow: 1.1535, r_shoulder_pitch: 0.7547, r_shoulder_roll: -0.2785, r_elbow: 2.1104, l_hip_yaw: -0.1317,
    l_hip_roll: -0.0866, l_hip_pitch: 0.2476, l_knee: 0.6504, l_ankle_pitch: 0.4578, l_ankle_roll: 0.056, r_hip_yaw: -0.1265, r_hip_roll: 0.0073, r_hip_pitch: 0.5725, r_knee: 0.7007, r_ankle_pitch: 0.1831,
    r_ankle_roll: -0.0381}
- beat: 11.875
  pose: {head_pan: -0.0671, head_tilt: 0.0069, l_shoulder_pitch: 0.8897, l_shoulder_roll: 0.3461, l_elbow: 1.1497, r_shoulder_pitch: 0.7169, r_shoulder_roll: -0.297, r_elbow: 2.0265, l_hip_yaw: -0.1132,
    l_hip_roll: -0.0922, l_hip_pitch: 0.2604, l_knee: 0.6468, l_ankle_pitch: 0.4536, l_ankle_roll: 0.0584, r_hip_yaw: -0.1068, r_hip_roll: 0.0024, r_hip_pitch: 0.5909, r_knee: 0.6945, r_ankle_pitch: 0.1706,
    r_ankle_roll: -0.0364}
- beat: 12
  pose: {head_pan: -0.0631, head_tilt: 0.0104, l_shoulder_pitch: 0.8517, l_shoulder_roll: 0.3575, l_elbow: 1.145, r_shoulder_pitch: 0.6913, r_shoulder_roll: -0.3072, r_elbow: 1.9721, l_hip_yaw: -0.1018,
    l_hip_roll: -0.0955, l_hip_pitch: 0.2681, l_knee: 0.6447, l_ankle_pitch: 0.4513, l_ankle_roll: 0.0599, r_hip_yaw: -0.0947, r_hip_roll: -0.0006, r_hip_pitch: 0.6018, r_knee: 0.6905, r_ankle_pitch: 0.163,
    r_ankle_roll: -0.0353}
- beat: 12.125
  pose: {head_pan: -0.059, head_tilt: 0.0137, l_shoulder_pitch: 0.8096, l_shoulder_roll: 0.3676, l_elbow: 1.1372, r_shoulder_pitch: 0.6638, r_shoulder_roll: -0.3163, r_elbow: 1.9152, l_hip_yaw: -0.0903,
    l_hip_roll: -0.0988, l_hip_pitch: 0.2758, l_knee: 0.6429, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0613, r_hip_yaw: -0.0825, r_hip_roll: -0.0036, r_hip_pitch: 0.6126, r_knee: 0.6862, r_ankle_pitch: 0.1554,
    r_ankle_roll: -0.0342}
- beat: 12.25
  pose: {head_pan: -0.0522, head_tilt: 0.0192, l_shoulder_pitch: 0.7341, l_shoulder_roll: 0.3779, l_elbow: 1.1109, r_shoulder_pitch: 0.6146, r_shoulder_roll: -0.3284, r_elbow: 1.8172, l_hip_yaw: -0.0717,
    l_hip_roll: -0.1033, l_hip_pitch: 0.289, l_knee: 0.6407, l_ankle_pitch: 0.4465, l_ankle_roll: 0.0634, r_hip_yaw: -0.0626, r_hip_roll: -0.0077, r_hip_pitch: 0.6297, r_knee: 0.678, r_ankle_pitch: 0.1425,
    r_ankle_roll: -0.0326}
- beat: 12.375
  pose: {head_pan: -0.0428, head_tilt: 0.0288, l_shoulder_pitch: 0.6178, l_shoulder_roll: 0.3705, l_elbow: 1.0283, r_shoulder_pitch: 0.5349, r_shoulder_roll: -0.34, r_elbow: 1.6614, l_hip_yaw: -0.046, l_hip_roll: -0.1069,
    l_hip_pitch: 0.3095, l_knee: 0.6401, l_ankle_pitch: 0.4441, l_ankle_roll: 0.0656, r_hip_yaw: -0.0351, r_hip_roll: -0.0111, r_hip_pitch: 0.6525, r_knee: 0.6629, r_ankle_pitch: 0.1233, r_ankle_roll: -0.0308}
- beat: 12.5
  pose: {head_pan: -0.0334, head_tilt: 0.0399, l_shoulder_pitch: 0.4848, l_shoulder_roll: 0.3152, l_elbow: 0.8665, r_shoulder_pitch: 0.4324, r_shoulder_roll: -0.3499, r_elbow: 1.4652, l_hip_yaw: -0.021,
    l_hip_roll: -0.1061, l_hip_pitch: 0.3278, l_knee: 0.6425, l_ankle_pitch: 0.4458, l_ankle_roll: 0.067, r_hip_yaw: -0.0083, r_hip_roll: -0.0102, r_hip_pitch: 0.6701, r_knee: 0.6459, r_ankle_pitch: 0.1062,
    r_ankle_roll: -0.0297}
- beat: 12.625
  pose: {head_pan: -0.0262, head_tilt: 0.0465, l_shoulder_pitch: 0.3454, l_shoulder_roll: 0.228, l_elbow: 0.6813, r_shoulder_pitch: 0.3136, r_shoulder_roll: -0.3545, r_elbow: 1.269, l_hip_yaw: -0.0008,
    l_hip_roll: -0.1019, l_hip_pitch: 0.33, l_knee: 0.6447, l_ankle_pitch: 0.4538, l_ankle_roll: 0.0678, r_hip_yaw: 0.0126, r_hip_roll: -0.0059, r_hip_pitch: 0.674, r_knee: 0.6376, r_ankle_pitch: 0.1019,
    r_ankle_roll: -0.0291}
- beat: 12.75
  pose: {head_pan: -0.024, head_tilt: 0.0483, l_shoulder_pitch: 0.2199, l_shoulder_roll: 0.1709, l_elbow: 0.5705, r_shoulder_pitch: 0.199, r_shoulder_roll: -0.3524, r_elbow: 1.1131, l_hip_yaw: 0.0141, l_hip_roll: -0.0932,
    l_hip_pitch: 0.3253, l_knee: 0.648, l_ankle_pitch: 0.4644, l_ankle_roll: 0.0663, r_hip_yaw: 0.0277, r_hip_roll: 0.0028, r_hip_pitch: 0.6703, r_knee: 0.6329, r_ankle_pitch: 0.1038, r_ankle_roll: -0.0306}
- beat: 12.875
  pose: {head_pan: -0.0243, head_tilt: 0.048, l_shoulder_pitch: 0.1369, l_shoulder_roll: 0.1502, l_elbow: 0.5481, r_shoulder_pitch: 0.1149, r_shoulder_roll: -0.3474, r_elbow: 1.0143, l_hip_yaw: 0.022, l_hip_roll: -0.083,
    l_hip_pitch: 0.3237, l_knee: 0.6527, l_ankle_pitch: 0.4727, l_ankle_roll: 0.0634, r_hip_yaw: 0.0359, r_hip_roll: 0.013, r_hip_pitch: 0.6659, r_knee: 0.6274, r_ankle_pitch: 0.1046, r_ankle_roll: -0.0335}
- beat: 13
  pose: {head_pan: -0.0246, head_tilt: 0.0475, l_shoulder_pitch: 0.0886, l_shoulder_roll: 0.142, l_elbow: 0.5502, r_shoulder_pitch: 0.0623, r_shoulder_roll: -0.343, r_elbow: 0.9558, l_hip_yaw: 0.026, l_hip_roll: -0.0757,
    l_hip_pitch: 0.3237, l_knee: 0.6563, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0613, r_hip_yaw: 0.04, r_hip_roll: 0.0202, r_hip_pitch: 0.6632, r_knee: 0.6232, r_ankle_pitch: 0.1048, r_ankle_roll: -0.0357}
- beat: 13.125
  pose: {head_pan: -0.0243, head_tilt: 0.047, l_shoulder_pitch: 0.0459, l_shoulder_roll: 0.1374, l_elbow: 0.5658, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.3356, r_elbow: 0.8978, l_hip_yaw: 0.0284,
    l_hip_roll: -0.0679, l_hip_pitch: 0.3254, l_knee: 0.6602, l_ankle_pitch: 0.4822, l_ankle_roll: 0.0587, r_hip_yaw: 0.0427, r_hip_roll: 0.0281, r_hip_pitch: 0.661, r_knee: 0.6183, r_ankle_pitch: 0.1044,
    r_ankle_roll: -0.0383}
- beat: 13.25
  pose: {head_pan: -0.0223, head_tilt: 0.0467, l_shoulder_pitch: -0.0142, l_shoulder_roll: 0.1325, l_elbow: 0.5957, r_shoulder_pitch: -0.0823, r_shoulder_roll: -0.3184, r_elbow: 0.8028, l_hip_yaw: 0.0308,
    l_hip_roll: -0.0548, l_hip_pitch: 0.3307, l_knee: 0.667, l_ankle_pitch: 0.4886, l_ankle_roll: 0.0543, r_hip_yaw: 0.0455, r_hip_roll: 0.0411, r_hip_pitch: 0.6586, r_knee: 0.6091, r_ankle_pitch: 0.1027,
    r_ankle_roll: -0.0427}
- beat: 13.375
  pose: {head_pan: -0.0152, head_tilt: 0.0473, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.1356, l_elbow: 0.6303, r_shoulder_pitch: -0.1961, r_shoulder_roll: -0.2759, r_elbow: 0.6817, l_hip_yaw: 0.0314,
    l_hip_roll: -0.0361, l_hip_pitch: 0.3466, l_knee: 0.6783, l_ankle_pitch: 0.4949, l_ankle_roll: 0.0474, r_hip_yaw: 0.0471, r_hip_roll: 0.0596, r_hip_pitch: 0.6599, r_knee: 0.5925, r_ankle_pitch: 0.0961,
    r_ankle_roll: -0.0495}
- beat: 13.5
  pose: {head_pan: -0.006, head_tilt: 0.0433, l_shoulder_pitch: -0.0708, l_shoulder_roll: 0.169, l_elbow: 0.6425, r_shoulder_pitch: -0.2543, r_shoulder_roll: -0.2243, r_elbow: 0.6058, l_hip_yaw: 0.0347,
    l_hip_roll: -0.0153, l_hip_pitch: 0.3666, l_knee: 0.6951, l_ankle_pitch: 0.5017, l_ankle_roll: 0.0389, r_hip_yaw: 0.0514, r_hip_roll: 0.08, r_hip_pitch: 0.6618, r_knee: 0.5728, r_ankle_pitch: 0.0847,
    r_ankle_roll: -0.0579}
- beat: 13.625
  pose: {head_pan: 0.0015, head_tilt: 0.0329, l_shoulder_pitch: -0.0476, l_shoulder_roll: 0.2527, l_elbow: 0.6268, r_shoulder_pitch: -0.2354, r_shoulder_roll: -0.2213, r_elbow: 0.5696, l_hip_yaw: 0.0358,
    l_hip_roll: -0.0003, l_hip_pitch: 0.3656, l_knee: 0.707, l_ankle_pitch: 0.5092, l_ankle_roll: 0.0322, r_hip_yaw: 0.052, r_hip_roll: 0.095, r_hip_pitch: 0.6521, r_knee: 0.5674, r_ankle_pitch: 0.0839,
    r_ankle_roll: -0.0644}
- beat: 13.75
  pose: {head_pan: 0.0091, head_tilt: 0.0279, l_shoulder_pitch: -0.0136, l_shoulder_roll: 0.3563, l_elbow: 0.6146, r_shoulder_pitch: -0.2072, r_shoulder_roll: -0.2579, r_elbow: 0.5644, l_hip_yaw: 0.0274,
    l_hip_roll: 0.0063, l_hip_pitch: 0.3514, l_knee: 0.7092, l_ankle_pitch: 0.5126, l_ankle_roll: 0.0288, r_hip_yaw: 0.0424, r_hip_roll: 0.1018, r_hip_pitch: 0.6373, r_knee: 0.5742, r_ankle_pitch: 0.0926,
    r_ankle_roll: -0.0679}
- beat: 13.875
  pose: {head_pan: 0.014, head_tilt: 0.027, l_shoulder_pitch: 0.0144, l_shoulder_roll: 0.4359, l_elbow: 0.6129, r_shoulder_pitch: -0.1853, r_shoulder_roll: -0.2988, r_elbow: 0.5722, l_hip_yaw: 0.019, l_hip_roll: 0.0083,
    l_hip_pitch: 0.3413, l_knee: 0.7088, l_ankle_pitch: 0.5133, l_ankle_roll: 0.0274, r_hip_yaw: 0.0331, r_hip_roll: 0.1041, r_hip_pitch: 0.6275, r_knee: 0.5804, r_ankle_pitch: 0.0994, r_ankle_roll: -0.0693}
- beat: 14
  pose: {head_pan: 0.0163, head_tilt: 0.027, l_shoulder_pitch: 0.0327, l_shoulder_roll: 0.4856, l_elbow: 0.6131, r_shoulder_pitch: -0.1686, r_shoulder_roll: -0.3291, r_elbow: 0.579, l_hip_yaw: 0.0139, l_hip_roll: 0.0087,
    l_hip_pitch: 0.3362, l_knee: 0.7083, l_ankle_pitch: 0.5131, l_ankle_roll: 0.027, r_hip_yaw: 0.0275, r_hip_roll: 0.1045, r_hip_pitch: 0.6227, r_knee: 0.5839, r_ankle_pitch: 0.1029, r_ankle_roll: -0.0698}
- beat: 14.125
  pose: {head_pan: 0.0181, head_tilt: 0.0272, l_shoulder_pitch: 0.0511, l_shoulder_roll: 0.5348, l_elbow: 0.6134, r_shoulder_pitch: -0.1488, r_shoulder_roll: -0.3633, r_elbow: 0.5872, l_hip_yaw: 0.0093,
    l_hip_roll: 0.0084, l_hip_pitch: 0.3317, l_knee: 0.7076, l_ankle_pitch: 0.5125, l_ankle_roll: 0.0269, r_hip_yaw: 0.0225, r_hip_roll: 0.1043, r_hip_pitch: 0.6187, r_knee: 0.5872, r_ankle_pitch: 0.1059,
    r_ankle_roll: -0.0699}
- beat: 14.25
  pose: {head_pan: 0.0197, head_tilt: 0.0276, l_shoulder_pitch: 0.0805, l_shoulder_roll: 0.6154, l_elbow: 0.6142, r_shoulder_pitch: -0.1093, r_shoulder_roll: -0.4287, r_elbow: 0.6052, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0063, l_hip_pitch: 0.3253, l_knee: 0.7059, l_ankle_pitch: 0.5111, l_ankle_roll: 0.0274, r_hip_yaw: 0.0158, r_hip_roll: 0.1023, r_hip_pitch: 0.6137, r_knee: 0.5924, r_ankle_pitch: 0.1099,
    r_ankle_roll: -0.0695}
- beat: 14.375
  pose: {head_pan: 0.0192, head_tilt: 0.027, l_shoulder_pitch: 0.1192, l_shoulder_roll: 0.7373, l_elbow: 0.6141, r_shoulder_pitch: -0.0377, r_shoulder_roll: -0.5482, r_elbow: 0.6467, l_hip_yaw: -0.002,
    l_hip_roll: 0.0017, l_hip_pitch: 0.3159, l_knee: 0.7036, l_ankle_pitch: 0.5095, l_ankle_roll: 0.029, r_hip_yaw: 0.0099, r_hip_roll: 0.098, r_hip_pitch: 0.6075, r_knee: 0.5997, r_ankle_pitch: 0.1145,
    r_ankle_roll: -0.0681}
- beat: 14.5
  pose: {head_pan: 0.0149, head_tilt: 0.024, l_shoulder_pitch: 0.1703, l_shoulder_roll: 0.8939, l_elbow: 0.6086, r_shoulder_pitch: 0.057, r_shoulder_roll: -0.7114, r_elbow: 0.7004, l_hip_yaw: -0.0041, l_hip_roll: 0.0003,
    l_hip_pitch: 0.3035, l_knee: 0.7044, l_ankle_pitch: 0.511, l_ankle_roll: 0.0296, r_hip_yaw: 0.0066, r_hip_roll: 0.0968, r_hip_pitch: 0.5976, r_knee: 0.6064, r_ankle_pitch: 0.1195, r_ankle_roll: -0.0675}
- beat: 14.625
  pose: {head_pan: 0.0127, head_tilt: 0.0191, l_shoulder_pitch: 0.2345, l_shoulder_roll: 1.034, l_elbow: 0.6119, r_shoulder_pitch: 0.1472, r_shoulder_roll: -0.8695, r_elbow: 0.729, l_hip_yaw: -0.0063, l_hip_roll: -0.0001,
    l_hip_pitch: 0.2908, l_knee: 0.7054, l_ankle_pitch: 0.5136, l_ankle_roll: 0.0301, r_hip_yaw: 0.0033, r_hip_roll: 0.0966, r_hip_pitch: 0.587, r_knee: 0.613, r_ankle_pitch: 0.1254, r_ankle_roll: -0.0671}
- beat: 14.75
  pose: {head_pan: 0.014, head_tilt: 0.0134, l_shoulder_pitch: 0.292, l_shoulder_roll: 1.1229, l_elbow: 0.618, r_shoulder_pitch: 0.2161, r_shoulder_roll: -0.9858, r_elbow: 0.7298, l_hip_yaw: -0.0087, l_hip_roll: -0.0019,
    l_hip_pitch: 0.2802, l_knee: 0.7041, l_ankle_pitch: 0.515, l_ankle_roll: 0.0311, r_hip_yaw: 0.0001, r_hip_roll: 0.0949, r_hip_pitch: 0.5796, r_knee: 0.6193, r_ankle_pitch: 0.1312, r_ankle_roll: -0.0661}
- beat: 14.875
  pose: {head_pan: 0.0152, head_tilt: 0.0095, l_shoulder_pitch: 0.3299, l_shoulder_roll: 1.1734, l_elbow: 0.6176, r_shoulder_pitch: 0.2635, r_shoulder_roll: -1.0544, r_elbow: 0.7219, l_hip_yaw: -0.0099,
    l_hip_roll: -0.003, l_hip_pitch: 0.2738, l_knee: 0.7031, l_ankle_pitch: 0.5159, l_ankle_roll: 0.0318, r_hip_yaw: -0.0014, r_hip_roll: 0.0939, r_hip_pitch: 0.5753, r_knee: 0.6232, r_ankle_pitch: 0.1349,
    r_ankle_roll: -0.0655}
- beat: 15
  pose: {head_pan: 0.0159, head_tilt: 0.0075, l_shoulder_pitch: 0.3516, l_shoulder_roll: 1.2013, l_elbow: 0.6148, r_shoulder_pitch: 0.2939, r_shoulder_roll: -1.092, r_elbow: 0.7149, l_hip_yaw: -0.0102,
    l_hip_roll: -0.0037, l_hip_pitch: 0.2703, l_knee: 0.7024, l_ankle_pitch: 0.5165, l_ankle_roll: 0.0321, r_hip_yaw: -0.002, r_hip_roll: 0.0932, r_hip_pitch: 0.5732, r_knee: 0.6253, r_ankle_pitch: 0.1369,
    r_ankle_roll: -0.0651}
- beat: 15.125
  pose: {head_pan: 0.0165, head_tilt: 0.0057, l_shoulder_pitch: 0.3721, l_shoulder_roll: 1.2281, l_elbow: 0.6109, r_shoulder_pitch: 0.3254, r_shoulder_roll: -1.1281, r_elbow: 0.7072, l_hip_yaw: -0.0104,
    l_hip_roll: -0.0043, l_hip_pitch: 0.2671, l_knee: 0.7017, l_ankle_pitch: 0.5171, l_ankle_roll: 0.0325, r_hip_yaw: -0.0024, r_hip_roll: 0.0926, r_hip_pitch: 0.5712, r_knee: 0.6273, r_ankle_pitch: 0.1388,
    r_ankle_roll: -0.0648}
- beat: 15.25
  pose: {head_pan: 0.0173, head_tilt: 0.0031, l_shoulder_pitch: 0.4004, l_shoulder_roll: 1.2702, l_elbow: 0.6013, r_shoulder_pitch: 0.3811, r_shoulder_roll: -1.1836, r_elbow: 0.6928, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0055, l_hip_pitch: 0.2622, l_knee: 0.7003, l_ankle_pitch: 0.5179, l_ankle_roll: 0.033, r_hip_yaw: -0.0024, r_hip_roll: 0.0915, r_hip_pitch: 0.5687, r_knee: 0.6303, r_ankle_pitch: 0.1417,
    r_ankle_roll: -0.0643}
- beat: 15.375
  pose: {head_pan: 0.018, head_tilt: -0.0014, l_shoulder_pitch: 0.4221, l_shoulder_roll: 1.3292, l_elbow: 0.5841, r_shoulder_pitch: 0.4679, r_shoulder_roll: -1.2582, r_elbow: 0.6694, l_hip_yaw: -0.0088,
    l_hip_roll: -0.0072, l_hip_pitch: 0.2551, l_knee: 0.6979, l_ankle_pitch: 0.5193, l_ankle_roll: 0.0338, r_hip_yaw: -0.0014, r_hip_roll: 0.0899, r_hip_pitch: 0.5656, r_knee: 0.6347, r_ankle_pitch: 0.1459,
    r_ankle_roll: -0.0636}
- beat: 15.5
  pose: {head_pan: 0.0169, head_tilt: -0.0087, l_shoulder_pitch: 0.3924, l_shoulder_roll: 1.3886, l_elbow: 0.5683, r_shoulder_pitch: 0.5542, r_shoulder_roll: -1.3263, r_elbow: 0.6444, l_hip_yaw: -0.0065,
    l_hip_roll: -0.0078, l_hip_pitch: 0.247, l_knee: 0.6958, l_ankle_pitch: 0.5217, l_ankle_roll: 0.0341, r_hip_yaw: 0.0006, r_hip_roll: 0.0893, r_hip_pitch: 0.5617, r_knee: 0.639, r_ankle_pitch: 0.1506,
    r_ankle_roll: -0.0633}
- beat: 15.625
  pose: {head_pan: 0.016, head_tilt: -0.0136, l_shoulder_pitch: 0.2925, l_shoulder_roll: 1.4246, l_elbow: 0.5603, r_shoulder_pitch: 0.6055, r_shoulder_roll: -1.3689, r_elbow: 0.6254, l_hip_yaw: -0.0045,
    l_hip_roll: -0.0079, l_hip_pitch: 0.2407, l_knee: 0.6942, l_ankle_pitch: 0.5239, l_ankle_roll: 0.0343, r_hip_yaw: 0.0024, r_hip_roll: 0.0892, r_hip_pitch: 0.5585, r_knee: 0.6423, r_ankle_pitch: 0.1544,
    r_ankle_roll: -0.0632}
- beat: 15.75
  pose: {head_pan: 0.0166, head_tilt: -0.0149, l_shoulder_pitch: 0.2028, l_shoulder_roll: 1.4319, l_elbow: 0.5505, r_shoulder_pitch: 0.6263, r_shoulder_roll: -1.3876, r_elbow: 0.6088, l_hip_yaw: -0.0036,
    l_hip_roll: -0.0091, l_hip_pitch: 0.2382, l_knee: 0.6926, l_ankle_pitch: 0.5243, l_ankle_roll: 0.0347, r_hip_yaw: 0.0033, r_hip_roll: 0.0881, r_hip_pitch: 0.5581, r_knee: 0.6442, r_ankle_pitch: 0.1562,
    r_ankle_roll: -0.0627}
- beat: 15.875
  pose: {head_pan: 0.017, head_tilt: -0.0158, l_shoulder_pitch: 0.1687, l_shoulder_roll: 1.4288, l_elbow: 0.5409, r_shoulder_pitch: 0.6341, r_shoulder_roll: -1.3934, r_elbow: 0.597, l_hip_yaw: -0.0035,
    l_hip_roll: -0.0101, l_hip_pitch: 0.2375, l_knee: 0.6915, l_ankle_pitch: 0.524, l_ankle_roll: 0.0351, r_hip_yaw: 0.0034, r_hip_roll: 0.0871, r_hip_pitch: 0.5585, r_knee: 0.6451, r_ankle_pitch: 0.1569,
    r_ankle_roll: -0.0623}
- beat: 16
  pose: {head_pan: 0.0171, head_tilt: -0.0164, l_shoulder_pitch: 0.1585, l_shoulder_roll: 1.4258, l_elbow: 0.5351, r_shoulder_pitch: 0.6375, r_shoulder_roll: -1.3949, r_elbow: 0.5906, l_hip_yaw: -0.0035,
    l_hip_roll: -0.0106, l_hip_pitch: 0.2373, l_knee: 0.691, l_ankle_pitch: 0.5238, l_ankle_roll: 0.0353, r_hip_yaw: 0.0034, r_hip_roll: 0.0866, r_hip_pitch: 0.5588, r_knee: 0.6455, r_ankle_pitch: 0.1571,
    r_ankle_roll: -0.0621}
