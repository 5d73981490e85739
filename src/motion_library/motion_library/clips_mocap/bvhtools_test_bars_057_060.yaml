# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_057_060
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 57-60, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0443, head_tilt: -0.1923, l_shoulder_pitch: 0.8721, l_shoulder_roll: 0.4877, l_elbow: 1.5394, r_shoulder_pitch: 1.6003, r_shoulder_roll: -0.348, r_elbow: 1.972, l_hip_yaw: 0.0872,
    l_hip_roll: 0.2773, l_hip_pitch: 0.3, l_knee: 0.7245, l_ankle_pitch: 0.5513, l_ankle_roll: -0.2378, r_hip_yaw: 0.0352, r_hip_roll: -0.1384, r_hip_pitch: 0.6828, r_knee: 0.5519, r_ankle_pitch: -0.0079,
    r_ankle_roll: 0.1811}
- beat: 0.125
  pose: {head_pan: -0.0456, head_tilt: -0.1891, l_shoulder_pitch: 0.8632, l_shoulder_roll: 0.4695, l_elbow: 1.5417, r_shoulder_pitch: 1.5817, r_shoulder_roll: -0.3666, r_elbow: 1.971, l_hip_yaw: 0.1171,
    l_hip_roll: 0.2605, l_hip_pitch: 0.3002, l_knee: 0.7298, l_ankle_pitch: 0.5584, l_ankle_roll: -0.2312, r_hip_yaw: 0.064, r_hip_roll: -0.1562, r_hip_pitch: 0.6896, r_knee: 0.5458, r_ankle_pitch: -0.0177,
    r_ankle_roll: 0.1889}
- beat: 0.25
  pose: {head_pan: -0.0469, head_tilt: -0.1857, l_shoulder_pitch: 0.8616, l_shoulder_roll: 0.4536, l_elbow: 1.5488, r_shoulder_pitch: 1.5731, r_shoulder_roll: -0.377, r_elbow: 1.9721, l_hip_yaw: 0.1453,
    l_hip_roll: 0.2466, l_hip_pitch: 0.3028, l_knee: 0.7359, l_ankle_pitch: 0.5651, l_ankle_roll: -0.2259, r_hip_yaw: 0.0906, r_hip_roll: -0.1715, r_hip_pitch: 0.6967, r_knee: 0.5388, r_ankle_pitch: -0.028,
    r_ankle_roll: 0.1956}
- beat: 0.375
  pose: {head_pan: -0.0478, head_tilt: -0.183, l_shoulder_pitch: 0.8653, l_shoulder_roll: 0.4402, l_elbow: 1.5554, r_shoulder_pitch: 1.5718, r_shoulder_roll: -0.3778, r_elbow: 1.9749, l_hip_yaw: 0.1718,
    l_hip_roll: 0.236, l_hip_pitch: 0.3061, l_knee: 0.7423, l_ankle_pitch: 0.5715, l_ankle_roll: -0.2221, r_hip_yaw: 0.1154, r_hip_roll: -0.1836, r_hip_pitch: 0.7035, r_knee: 0.5316, r_ankle_pitch: -0.0381,
    r_ankle_roll: 0.2012}
- beat: 0.5
  pose: {head_pan: -0.0481, head_tilt: -0.182, l_shoulder_pitch: 0.8713, l_shoulder_roll: 0.4282, l_elbow: 1.5572, r_shoulder_pitch: 1.5753, r_shoulder_roll: -0.3684, r_elbow: 1.9782, l_hip_yaw: 0.1962,
    l_hip_roll: 0.2284, l_hip_pitch: 0.3061, l_knee: 0.7474, l_ankle_pitch: 0.5779, l_ankle_roll: -0.2196, r_hip_yaw: 0.139, r_hip_roll: -0.193, r_hip_pitch: 0.7079, r_knee: 0.5267, r_ankle_pitch: -0.0457,
    r_ankle_roll: 0.2056}
- beat: 0.625
  pose: {head_pan: -0.0483, head_tilt: -0.1829, l_shoulder_pitch: 0.8755, l_shoulder_roll: 0.4162, l_elbow: 1.5552, r_shoulder_pitch: 1.5786, r_shoulder_roll: -0.3545, r_elbow: 1.9822, l_hip_yaw: 0.2184,
    l_hip_roll: 0.2226, l_hip_pitch: 0.301, l_knee: 0.7502, l_ankle_pitch: 0.5842, l_ankle_roll: -0.2178, r_hip_yaw: 0.1614, r_hip_roll: -0.2009, r_hip_pitch: 0.7094, r_knee: 0.5249, r_ankle_pitch: -0.05,
    r_ankle_roll: 0.2094}
- beat: 0.75
  pose: {head_pan: -0.0483, head_tilt: -0.1855, l_shoulder_pitch: 0.8741, l_shoulder_roll: 0.4034, l_elbow: 1.5535, r_shoulder_pitch: 1.5805, r_shoulder_roll: -0.3433, r_elbow: 1.9889, l_hip_yaw: 0.2364,
    l_hip_roll: 0.218, l_hip_pitch: 0.2916, l_knee: 0.7501, l_ankle_pitch: 0.5897, l_ankle_roll: -0.2164, r_hip_yaw: 0.1808, r_hip_roll: -0.2074, r_hip_pitch: 0.7082, r_knee: 0.5264, r_ankle_pitch: -0.0509,
    r_ankle_roll: 0.2126}
- beat: 0.875
  pose: {head_pan: -0.0477, head_tilt: -0.1896, l_shoulder_pitch: 0.8681, l_shoulder_roll: 0.3898, l_elbow: 1.5551, r_shoulder_pitch: 1.5848, r_shoulder_roll: -0.339, r_elbow: 1.9969, l_hip_yaw: 0.248,
    l_hip_roll: 0.2128, l_hip_pitch: 0.2811, l_knee: 0.7477, l_ankle_pitch: 0.5933, l_ankle_roll: -0.2145, r_hip_yaw: 0.1941, r_hip_roll: -0.2141, r_hip_pitch: 0.7057, r_knee: 0.5298, r_ankle_pitch: -0.0493,
    r_ankle_roll: 0.2157}
- beat: 1
  pose: {head_pan: -0.0465, head_tilt: -0.1944, l_shoulder_pitch: 0.8625, l_shoulder_roll: 0.3776, l_elbow: 1.5596, r_shoulder_pitch: 1.593, r_shoulder_roll: -0.34, r_elbow: 2.0009, l_hip_yaw: 0.2509, l_hip_roll: 0.2066,
    l_hip_pitch: 0.2734, l_knee: 0.7442, l_ankle_pitch: 0.594, l_ankle_roll: -0.212, r_hip_yaw: 0.1983, r_hip_roll: -0.2207, r_hip_pitch: 0.7036, r_knee: 0.5334, r_ankle_pitch: -0.0465, r_ankle_roll: 0.2184}
- beat: 1.125
  pose: {head_pan: -0.0454, head_tilt: -0.1979, l_shoulder_pitch: 0.8629, l_shoulder_roll: 0.3696, l_elbow: 1.565, r_shoulder_pitch: 1.5996, r_shoulder_roll: -0.3423, r_elbow: 1.9978, l_hip_yaw: 0.2451,
    l_hip_roll: 0.2021, l_hip_pitch: 0.2715, l_knee: 0.7414, l_ankle_pitch: 0.5922, l_ankle_roll: -0.2101, r_hip_yaw: 0.193, r_hip_roll: -0.2247, r_hip_pitch: 0.7026, r_knee: 0.5357, r_ankle_pitch: -0.0441,
    r_ankle_roll: 0.2198}
- beat: 1.25
  pose: {head_pan: -0.0444, head_tilt: -0.1988, l_shoulder_pitch: 0.8688, l_shoulder_roll: 0.3664, l_elbow: 1.5722, r_shoulder_pitch: 1.6011, r_shoulder_roll: -0.3431, r_elbow: 1.9896, l_hip_yaw: 0.2322,
    l_hip_roll: 0.2015, l_hip_pitch: 0.2749, l_knee: 0.74, l_ankle_pitch: 0.5883, l_ankle_roll: -0.2095, r_hip_yaw: 0.1798, r_hip_roll: -0.2239, r_hip_pitch: 0.7024, r_knee: 0.5363, r_ankle_pitch: -0.0422,
    r_ankle_roll: 0.219}
- beat: 1.375
  pose: {head_pan: -0.0428, head_tilt: -0.1979, l_shoulder_pitch: 0.8756, l_shoulder_roll: 0.3676, l_elbow: 1.5811, r_shoulder_pitch: 1.6011, r_shoulder_roll: -0.3424, r_elbow: 1.9808, l_hip_yaw: 0.2145,
    l_hip_roll: 0.2046, l_hip_pitch: 0.2804, l_knee: 0.7387, l_ankle_pitch: 0.5833, l_ankle_roll: -0.2103, r_hip_yaw: 0.1616, r_hip_roll: -0.219, r_hip_pitch: 0.702, r_knee: 0.537, r_ankle_pitch: -0.0396,
    r_ankle_roll: 0.2165}
- beat: 1.5
  pose: {head_pan: -0.0409, head_tilt: -0.1961, l_shoulder_pitch: 0.8822, l_shoulder_roll: 0.3714, l_elbow: 1.588, r_shoulder_pitch: 1.6041, r_shoulder_roll: -0.3431, r_elbow: 1.975, l_hip_yaw: 0.1947,
    l_hip_roll: 0.2097, l_hip_pitch: 0.2848, l_knee: 0.7366, l_ankle_pitch: 0.5778, l_ankle_roll: -0.2119, r_hip_yaw: 0.1416, r_hip_roll: -0.2121, r_hip_pitch: 0.7005, r_knee: 0.5387, r_ankle_pitch: -0.0357,
    r_ankle_roll: 0.2131}
- beat: 1.625
  pose: {head_pan: -0.0398, head_tilt: -0.194, l_shoulder_pitch: 0.8909, l_shoulder_roll: 0.3747, l_elbow: 1.5887, r_shoulder_pitch: 1.6086, r_shoulder_roll: -0.3452, r_elbow: 1.9723, l_hip_yaw: 0.1753,
    l_hip_roll: 0.2159, l_hip_pitch: 0.2882, l_knee: 0.7343, l_ankle_pitch: 0.5727, l_ankle_roll: -0.214, r_hip_yaw: 0.1223, r_hip_roll: -0.2043, r_hip_pitch: 0.6985, r_knee: 0.5408, r_ankle_pitch: -0.0314,
    r_ankle_roll: 0.2095}
- beat: 1.75
  pose: {head_pan: -0.0397, head_tilt: -0.1916, l_shoulder_pitch: 0.9025, l_shoulder_roll: 0.3747, l_elbow: 1.5802, r_shoulder_pitch: 1.6086, r_shoulder_roll: -0.3458, r_elbow: 1.9697, l_hip_yaw: 0.1582,
    l_hip_roll: 0.2221, l_hip_pitch: 0.2918, l_knee: 0.7328, l_ankle_pitch: 0.5681, l_ankle_roll: -0.2161, r_hip_yaw: 0.1052, r_hip_roll: -0.1968, r_hip_pitch: 0.6967, r_knee: 0.5422, r_ankle_pitch: -0.028,
    r_ankle_roll: 0.2061}
- beat: 1.875
  pose: {head_pan: -0.0403, head_tilt: -0.1887, l_shoulder_pitch: 0.9163, l_shoulder_roll: 0.3694, l_elbow: 1.5553, r_shoulder_pitch: 1.5974, r_shoulder_roll: -0.3436, r_elbow: 1.9635, l_hip_yaw: 0.144,
    l_hip_roll: 0.2272, l_hip_pitch: 0.2953, l_knee: 0.7321, l_ankle_pitch: 0.5644, l_ankle_roll: -0.2178, r_hip_yaw: 0.091, r_hip_roll: -0.1908, r_hip_pitch: 0.6953, r_knee: 0.5431, r_ankle_pitch: -0.0256,
    r_ankle_roll: 0.2035}
- beat: 2
  pose: {head_pan: -0.0414, head_tilt: -0.1853, l_shoulder_pitch: 0.93, l_shoulder_roll: 0.3587, l_elbow: 1.5102, r_shoulder_pitch: 1.5712, r_shoulder_roll: -0.3401, r_elbow: 1.9508, l_hip_yaw: 0.1316,
    l_hip_roll: 0.2316, l_hip_pitch: 0.2968, l_knee: 0.7314, l_ankle_pitch: 0.5614, l_ankle_roll: -0.2192, r_hip_yaw: 0.079, r_hip_roll: -0.1857, r_hip_pitch: 0.693, r_knee: 0.5446, r_ankle_pitch: -0.0229,
    r_ankle_roll: 0.2013}
- beat: 2.125
  pose: {head_pan: -0.0437, head_tilt: -0.1808, l_shoulder_pitch: 0.9416, l_shoulder_roll: 0.3412, l_elbow: 1.4377, r_shoulder_pitch: 1.5178, r_shoulder_roll: -0.3381, r_elbow: 1.926, l_hip_yaw: 0.1197,
    l_hip_roll: 0.2383, l_hip_pitch: 0.2944, l_knee: 0.7308, l_ankle_pitch: 0.5597, l_ankle_roll: -0.2214, r_hip_yaw: 0.0688, r_hip_roll: -0.1787, r_hip_pitch: 0.688, r_knee: 0.5475, r_ankle_pitch: -0.0187,
    r_ankle_roll: 0.1987}
- beat: 2.25
  pose: {head_pan: -0.0471, head_tilt: -0.1748, l_shoulder_pitch: 0.9467, l_shoulder_roll: 0.3185, l_elbow: 1.3491, r_shoulder_pitch: 1.4366, r_shoulder_roll: -0.3406, r_elbow: 1.8907, l_hip_yaw: 0.1067,
    l_hip_roll: 0.249, l_hip_pitch: 0.2899, l_knee: 0.7307, l_ankle_pitch: 0.5587, l_ankle_roll: -0.2249, r_hip_yaw: 0.058, r_hip_roll: -0.1678, r_hip_pitch: 0.6805, r_knee: 0.5513, r_ankle_pitch: -0.0131,
    r_ankle_roll: 0.1947}
- beat: 2.375
  pose: {head_pan: -0.0506, head_tilt: -0.1654, l_shoulder_pitch: 0.9282, l_shoulder_roll: 0.293, l_elbow: 1.2629, r_shoulder_pitch: 1.3267, r_shoulder_roll: -0.3496, r_elbow: 1.8432, l_hip_yaw: 0.0918,
    l_hip_roll: 0.2623, l_hip_pitch: 0.2838, l_knee: 0.7305, l_ankle_pitch: 0.5584, l_ankle_roll: -0.2292, r_hip_yaw: 0.0458, r_hip_roll: -0.1544, r_hip_pitch: 0.6711, r_knee: 0.556, r_ankle_pitch: -0.006,
    r_ankle_roll: 0.19}
- beat: 2.5
  pose: {head_pan: -0.0534, head_tilt: -0.1533, l_shoulder_pitch: 0.8781, l_shoulder_roll: 0.2702, l_elbow: 1.196, r_shoulder_pitch: 1.2045, r_shoulder_roll: -0.3605, r_elbow: 1.7906, l_hip_yaw: 0.0782,
    l_hip_roll: 0.2748, l_hip_pitch: 0.2764, l_knee: 0.7297, l_ankle_pitch: 0.5587, l_ankle_roll: -0.2331, r_hip_yaw: 0.0349, r_hip_roll: -0.1419, r_hip_pitch: 0.6617, r_knee: 0.5611, r_ankle_pitch: 0.0019,
    r_ankle_roll: 0.1858}
- beat: 2.625
  pose: {head_pan: -0.056, head_tilt: -0.14, l_shoulder_pitch: 0.7914, l_shoulder_roll: 0.2517, l_elbow: 1.1532, r_shoulder_pitch: 1.0777, r_shoulder_roll: -0.3706, r_elbow: 1.7508, l_hip_yaw: 0.0702, l_hip_roll: 0.2854,
    l_hip_pitch: 0.2686, l_knee: 0.7284, l_ankle_pitch: 0.5602, l_ankle_roll: -0.2363, r_hip_yaw: 0.0291, r_hip_roll: -0.1315, r_hip_pitch: 0.6538, r_knee: 0.5655, r_ankle_pitch: 0.0089, r_ankle_roll: 0.1825}
- beat: 2.75
  pose: {head_pan: -0.0587, head_tilt: -0.1263, l_shoulder_pitch: 0.6848, l_shoulder_roll: 0.2335, l_elbow: 1.1204, r_shoulder_pitch: 0.9504, r_shoulder_roll: -0.3796, r_elbow: 1.7301, l_hip_yaw: 0.0684,
    l_hip_roll: 0.2935, l_hip_pitch: 0.2625, l_knee: 0.7272, l_ankle_pitch: 0.5627, l_ankle_roll: -0.2387, r_hip_yaw: 0.0283, r_hip_roll: -0.1236, r_hip_pitch: 0.6488, r_knee: 0.5682, r_ankle_pitch: 0.014,
    r_ankle_roll: 0.1803}
- beat: 2.875
  pose: {head_pan: -0.0614, head_tilt: -0.1128, l_shoulder_pitch: 0.5759, l_shoulder_roll: 0.212, l_elbow: 1.0848, r_shoulder_pitch: 0.823, r_shoulder_roll: -0.389, r_elbow: 1.7257, l_hip_yaw: 0.0714, l_hip_roll: 0.2977,
    l_hip_pitch: 0.2587, l_knee: 0.7258, l_ankle_pitch: 0.5654, l_ankle_roll: -0.2396, r_hip_yaw: 0.0311, r_hip_roll: -0.1196, r_hip_pitch: 0.647, r_knee: 0.5693, r_ankle_pitch: 0.017, r_ankle_roll: 0.1795}
- beat: 3
  pose: {head_pan: -0.0654, head_tilt: -0.1009, l_shoulder_pitch: 0.4803, l_shoulder_roll: 0.1869, l_elbow: 1.037, r_shoulder_pitch: 0.6958, r_shoulder_roll: -0.4017, r_elbow: 1.7304, l_hip_yaw: 0.0746,
    l_hip_roll: 0.2992, l_hip_pitch: 0.2551, l_knee: 0.7236, l_ankle_pitch: 0.5678, l_ankle_roll: -0.2395, r_hip_yaw: 0.0339, r_hip_roll: -0.1181, r_hip_pitch: 0.646, r_knee: 0.5705, r_ankle_pitch: 0.0201,
    r_ankle_roll: 0.1797}
- beat: 3.125
  pose: {head_pan: -0.071, head_tilt: -0.0913, l_shoulder_pitch: 0.4074, l_shoulder_roll: 0.16, l_elbow: 0.9757, r_shoulder_pitch: 0.5707, r_shoulder_roll: -0.4216, r_elbow: 1.7411, l_hip_yaw: 0.0738, l_hip_roll: 0.2999,
    l_hip_pitch: 0.2514, l_knee: 0.7206, l_ankle_pitch: 0.5693, l_ankle_roll: -0.2389, r_hip_yaw: 0.0328, r_hip_roll: -0.1173, r_hip_pitch: 0.6444, r_knee: 0.5726, r_ankle_pitch: 0.0245, r_ankle_roll: 0.1802}
- beat: 3.25
  pose: {head_pan: -0.0765, head_tilt: -0.0819, l_shoulder_pitch: 0.3571, l_shoulder_roll: 0.1364, l_elbow: 0.9147, r_shoulder_pitch: 0.4542, r_shoulder_roll: -0.4491, r_elbow: 1.7556, l_hip_yaw: 0.0681,
    l_hip_roll: 0.3005, l_hip_pitch: 0.2504, l_knee: 0.7177, l_ankle_pitch: 0.5691, l_ankle_roll: -0.2383, r_hip_yaw: 0.0264, r_hip_roll: -0.1163, r_hip_pitch: 0.6432, r_knee: 0.5741, r_ankle_pitch: 0.0288,
    r_ankle_roll: 0.1805}
- beat: 3.375
  pose: {head_pan: -0.0803, head_tilt: -0.0716, l_shoulder_pitch: 0.326, l_shoulder_roll: 0.1207, l_elbow: 0.8722, r_shoulder_pitch: 0.3555, r_shoulder_roll: -0.4791, r_elbow: 1.769, l_hip_yaw: 0.0577,
    l_hip_roll: 0.3014, l_hip_pitch: 0.2551, l_knee: 0.7159, l_ankle_pitch: 0.5667, l_ankle_roll: -0.238, r_hip_yaw: 0.0144, r_hip_roll: -0.1148, r_hip_pitch: 0.644, r_knee: 0.5735, r_ankle_pitch: 0.0314,
    r_ankle_roll: 0.1804}
- beat: 3.5
  pose: {head_pan: -0.0826, head_tilt: -0.0624, l_shoulder_pitch: 0.3076, l_shoulder_roll: 0.1145, l_elbow: 0.8578, r_shoulder_pitch: 0.2773, r_shoulder_roll: -0.5049, r_elbow: 1.7786, l_hip_yaw: 0.0438,
    l_hip_roll: 0.3025, l_hip_pitch: 0.265, l_knee: 0.715, l_ankle_pitch: 0.5622, l_ankle_roll: -0.2379, r_hip_yaw: -0.0019, r_hip_roll: -0.113, r_hip_pitch: 0.6469, r_knee: 0.571, r_ankle_pitch: 0.032,
    r_ankle_roll: 0.18}
- beat: 3.625
  pose: {head_pan: -0.0837, head_tilt: -0.0558, l_shoulder_pitch: 0.2965, l_shoulder_roll: 0.1187, l_elbow: 0.8674, r_shoulder_pitch: 0.2189, r_shoulder_roll: -0.5242, r_elbow: 1.7881, l_hip_yaw: 0.0292,
    l_hip_roll: 0.3031, l_hip_pitch: 0.2758, l_knee: 0.7139, l_ankle_pitch: 0.5569, l_ankle_roll: -0.2379, r_hip_yaw: -0.0191, r_hip_roll: -0.1116, r_hip_pitch: 0.6505, r_knee: 0.5686, r_ankle_pitch: 0.0321,
    r_ankle_roll: 0.1795}
- beat: 3.75
  pose: {head_pan: -0.084, head_tilt: -0.0522, l_shoulder_pitch: 0.2898, l_shoulder_roll: 0.1338, l_elbow: 0.8931, r_shoulder_pitch: 0.1881, r_shoulder_roll: -0.5377, r_elbow: 1.8, l_hip_yaw: 0.0177, l_hip_roll: 0.3017,
    l_hip_pitch: 0.2831, l_knee: 0.712, l_ankle_pitch: 0.552, l_ankle_roll: -0.2375, r_hip_yaw: -0.0324, r_hip_roll: -0.1125, r_hip_pitch: 0.6536, r_knee: 0.5678, r_ankle_pitch: 0.0326, r_ankle_roll: 0.1795}
- beat: 3.875
  pose: {head_pan: -0.0847, head_tilt: -0.0522, l_shoulder_pitch: 0.2822, l_shoulder_roll: 0.1566, l_elbow: 0.9263, r_shoulder_pitch: 0.1893, r_shoulder_roll: -0.546, r_elbow: 1.8108, l_hip_yaw: 0.0124,
    l_hip_roll: 0.298, l_hip_pitch: 0.2838, l_knee: 0.7094, l_ankle_pitch: 0.5494, l_ankle_roll: -0.2366, r_hip_yaw: -0.0379, r_hip_roll: -0.1159, r_hip_pitch: 0.6547, r_knee: 0.5695, r_ankle_pitch: 0.0339,
    r_ankle_roll: 0.1803}
- beat: 4
  pose: {head_pan: -0.0856, head_tilt: -0.0567, l_shoulder_pitch: 0.2698, l_shoulder_roll: 0.1832, l_elbow: 0.961, r_shoulder_pitch: 0.2178, r_shoulder_roll: -0.5472, r_elbow: 1.8164, l_hip_yaw: 0.013,
    l_hip_roll: 0.2923, l_hip_pitch: 0.2733, l_knee: 0.7053, l_ankle_pitch: 0.5501, l_ankle_roll: -0.235, r_hip_yaw: -0.035, r_hip_roll: -0.1217, r_hip_pitch: 0.6511, r_knee: 0.576, r_ankle_pitch: 0.0388,
    r_ankle_roll: 0.1818}
- beat: 4.125
  pose: {head_pan: -0.0856, head_tilt: -0.0628, l_shoulder_pitch: 0.2549, l_shoulder_roll: 0.2083, l_elbow: 0.993, r_shoulder_pitch: 0.2489, r_shoulder_roll: -0.5434, r_elbow: 1.8192, l_hip_yaw: 0.013,
    l_hip_roll: 0.285, l_hip_pitch: 0.2528, l_knee: 0.6989, l_ankle_pitch: 0.5525, l_ankle_roll: -0.2329, r_hip_yaw: -0.0304, r_hip_roll: -0.1296, r_hip_pitch: 0.6424, r_knee: 0.5881, r_ankle_pitch: 0.0487,
    r_ankle_roll: 0.1839}
- beat: 4.25
  pose: {head_pan: -0.0845, head_tilt: -0.067, l_shoulder_pitch: 0.2452, l_shoulder_roll: 0.2265, l_elbow: 1.0173, r_shoulder_pitch: 0.2651, r_shoulder_roll: -0.5391, r_elbow: 1.8199, l_hip_yaw: 0.0061,
    l_hip_roll: 0.2753, l_hip_pitch: 0.2287, l_knee: 0.6906, l_ankle_pitch: 0.5541, l_ankle_roll: -0.2298, r_hip_yaw: -0.0316, r_hip_roll: -0.1397, r_hip_pitch: 0.6307, r_knee: 0.6039, r_ankle_pitch: 0.0628,
    r_ankle_roll: 0.187}
- beat: 4.375
  pose: {head_pan: -0.0831, head_tilt: -0.0676, l_shoulder_pitch: 0.2473, l_shoulder_roll: 0.2367, l_elbow: 1.0281, r_shoulder_pitch: 0.269, r_shoulder_roll: -0.5373, r_elbow: 1.8161, l_hip_yaw: -0.0082,
    l_hip_roll: 0.2654, l_hip_pitch: 0.2098, l_knee: 0.683, l_ankle_pitch: 0.5535, l_ankle_roll: -0.2264, r_hip_yaw: -0.0411, r_hip_roll: -0.15, r_hip_pitch: 0.6201, r_knee: 0.6182, r_ankle_pitch: 0.0766,
    r_ankle_roll: 0.1902}
- beat: 4.5
  pose: {head_pan: -0.0813, head_tilt: -0.0629, l_shoulder_pitch: 0.266, l_shoulder_roll: 0.2385, l_elbow: 1.0168, r_shoulder_pitch: 0.2656, r_shoulder_roll: -0.5379, r_elbow: 1.8064, l_hip_yaw: -0.0309,
    l_hip_roll: 0.259, l_hip_pitch: 0.1993, l_knee: 0.6779, l_ankle_pitch: 0.5506, l_ankle_roll: -0.2243, r_hip_yaw: -0.0604, r_hip_roll: -0.1567, r_hip_pitch: 0.6108, r_knee: 0.6289, r_ankle_pitch: 0.0885,
    r_ankle_roll: 0.1924}
- beat: 4.625
  pose: {head_pan: -0.0773, head_tilt: -0.0538, l_shoulder_pitch: 0.2913, l_shoulder_roll: 0.236, l_elbow: 0.9912, r_shoulder_pitch: 0.2625, r_shoulder_roll: -0.5407, r_elbow: 1.7965, l_hip_yaw: -0.0584,
    l_hip_roll: 0.2568, l_hip_pitch: 0.1928, l_knee: 0.6747, l_ankle_pitch: 0.5469, l_ankle_roll: -0.2237, r_hip_yaw: -0.085, r_hip_roll: -0.1593, r_hip_pitch: 0.6013, r_knee: 0.6373, r_ankle_pitch: 0.0997,
    r_ankle_roll: 0.1933}
- beat: 4.75
  pose: {head_pan: -0.0686, head_tilt: -0.0392, l_shoulder_pitch: 0.3125, l_shoulder_roll: 0.2329, l_elbow: 0.9641, r_shoulder_pitch: 0.2688, r_shoulder_roll: -0.5477, r_elbow: 1.7926, l_hip_yaw: -0.0864,
    l_hip_roll: 0.2582, l_hip_pitch: 0.1897, l_knee: 0.6731, l_ankle_pitch: 0.5431, l_ankle_roll: -0.2244, r_hip_yaw: -0.1109, r_hip_roll: -0.1587, r_hip_pitch: 0.5927, r_knee: 0.6434, r_ankle_pitch: 0.1093,
    r_ankle_roll: 0.1931}
- beat: 4.875
  pose: {head_pan: -0.0563, head_tilt: -0.0205, l_shoulder_pitch: 0.3248, l_shoulder_roll: 0.2338, l_elbow: 0.9515, r_shoulder_pitch: 0.2875, r_shoulder_roll: -0.5583, r_elbow: 1.7968, l_hip_yaw: -0.1112,
    l_hip_roll: 0.262, l_hip_pitch: 0.1907, l_knee: 0.6725, l_ankle_pitch: 0.5391, l_ankle_roll: -0.2262, r_hip_yaw: -0.1348, r_hip_roll: -0.1556, r_hip_pitch: 0.5867, r_knee: 0.6464, r_ankle_pitch: 0.1157,
    r_ankle_roll: 0.1921}
- beat: 5
  pose: {head_pan: -0.043, head_tilt: -0.001, l_shoulder_pitch: 0.3273, l_shoulder_roll: 0.2382, l_elbow: 0.9617, r_shoulder_pitch: 0.3159, r_shoulder_roll: -0.5683, r_elbow: 1.8069, l_hip_yaw: -0.1311,
    l_hip_roll: 0.2703, l_hip_pitch: 0.1972, l_knee: 0.6733, l_ankle_pitch: 0.5349, l_ankle_roll: -0.2295, r_hip_yaw: -0.1553, r_hip_roll: -0.1481, r_hip_pitch: 0.5845, r_knee: 0.6452, r_ankle_pitch: 0.1179,
    r_ankle_roll: 0.1896}
- beat: 5.125
  pose: {head_pan: -0.0307, head_tilt: 0.0149, l_shoulder_pitch: 0.3259, l_shoulder_roll: 0.2397, l_elbow: 0.9848, r_shoulder_pitch: 0.3402, r_shoulder_roll: -0.573, r_elbow: 1.8155, l_hip_yaw: -0.1478,
    l_hip_roll: 0.282, l_hip_pitch: 0.2075, l_knee: 0.6752, l_ankle_pitch: 0.5304, l_ankle_roll: -0.234, r_hip_yaw: -0.1737, r_hip_roll: -0.1371, r_hip_pitch: 0.5847, r_knee: 0.6411, r_ankle_pitch: 0.1172,
    r_ankle_roll: 0.1859}
- beat: 5.25
  pose: {head_pan: -0.0197, head_tilt: 0.0241, l_shoulder_pitch: 0.3271, l_shoulder_roll: 0.2346, l_elbow: 1.0099, r_shoulder_pitch: 0.3458, r_shoulder_roll: -0.5714, r_elbow: 1.8207, l_hip_yaw: -0.163,
    l_hip_roll: 0.295, l_hip_pitch: 0.2195, l_knee: 0.6773, l_ankle_pitch: 0.5258, l_ankle_roll: -0.2389, r_hip_yaw: -0.191, r_hip_roll: -0.1249, r_hip_pitch: 0.5862, r_knee: 0.6359, r_ankle_pitch: 0.1153,
    r_ankle_roll: 0.1819}
- beat: 5.375
  pose: {head_pan: -0.01, head_tilt: 0.0269, l_shoulder_pitch: 0.3321, l_shoulder_roll: 0.2261, l_elbow: 1.0325, r_shoulder_pitch: 0.3359, r_shoulder_roll: -0.5672, r_elbow: 1.8267, l_hip_yaw: -0.1759,
    l_hip_roll: 0.3063, l_hip_pitch: 0.2308, l_knee: 0.6789, l_ankle_pitch: 0.5215, l_ankle_roll: -0.2431, r_hip_yaw: -0.2061, r_hip_roll: -0.1143, r_hip_pitch: 0.5883, r_knee: 0.6311, r_ankle_pitch: 0.1133,
    r_ankle_roll: 0.1786}
- beat: 5.5
  pose: {head_pan: -0.0021, head_tilt: 0.0258, l_shoulder_pitch: 0.3382, l_shoulder_roll: 0.2182, l_elbow: 1.0517, r_shoulder_pitch: 0.3262, r_shoulder_roll: -0.5629, r_elbow: 1.8346, l_hip_yaw: -0.1826,
    l_hip_roll: 0.3141, l_hip_pitch: 0.2411, l_knee: 0.6802, l_ankle_pitch: 0.518, l_ankle_roll: -0.246, r_hip_yaw: -0.2151, r_hip_roll: -0.1068, r_hip_pitch: 0.5918, r_knee: 0.6264, r_ankle_pitch: 0.1101,
    r_ankle_roll: 0.1762}
- beat: 5.625
  pose: {head_pan: 0.0029, head_tilt: 0.0227, l_shoulder_pitch: 0.3426, l_shoulder_roll: 0.2125, l_elbow: 1.0641, r_shoulder_pitch: 0.3242, r_shoulder_roll: -0.5567, r_elbow: 1.8408, l_hip_yaw: -0.1808,
    l_hip_roll: 0.3198, l_hip_pitch: 0.2504, l_knee: 0.6819, l_ankle_pitch: 0.5161, l_ankle_roll: -0.248, r_hip_yaw: -0.2157, r_hip_roll: -0.101, r_hip_pitch: 0.5969, r_knee: 0.6212, r_ankle_pitch: 0.105,
    r_ankle_roll: 0.1742}
- beat: 5.75
  pose: {head_pan: 0.0048, head_tilt: 0.0179, l_shoulder_pitch: 0.3417, l_shoulder_roll: 0.2082, l_elbow: 1.0666, r_shoulder_pitch: 0.3214, r_shoulder_roll: -0.5466, r_elbow: 1.8422, l_hip_yaw: -0.1716,
    l_hip_roll: 0.324, l_hip_pitch: 0.2558, l_knee: 0.684, l_ankle_pitch: 0.5168, l_ankle_roll: -0.2493, r_hip_yaw: -0.208, r_hip_roll: -0.0962, r_hip_pitch: 0.6012, r_knee: 0.6165, r_ankle_pitch: 0.0997,
    r_ankle_roll: 0.1724}
- beat: 5.875
  pose: {head_pan: 0.005, head_tilt: 0.0112, l_shoulder_pitch: 0.33, l_shoulder_roll: 0.2046, l_elbow: 1.0614, r_shoulder_pitch: 0.3087, r_shoulder_roll: -0.5333, r_elbow: 1.8386, l_hip_yaw: -0.1556, l_hip_roll: 0.3254,
    l_hip_pitch: 0.2548, l_knee: 0.6859, l_ankle_pitch: 0.5207, l_ankle_roll: -0.2495, r_hip_yaw: -0.1923, r_hip_roll: -0.0941, r_hip_pitch: 0.6034, r_knee: 0.6139, r_ankle_pitch: 0.0957, r_ankle_roll: 0.1716}
- beat: 6
  pose: {head_pan: 0.0045, head_tilt: 0.0035, l_shoulder_pitch: 0.308, l_shoulder_roll: 0.2031, l_elbow: 1.054, r_shoulder_pitch: 0.2896, r_shoulder_roll: -0.5197, r_elbow: 1.8326, l_hip_yaw: -0.1318, l_hip_roll: 0.3231,
    l_hip_pitch: 0.2495, l_knee: 0.6875, l_ankle_pitch: 0.527, l_ankle_roll: -0.2482, r_hip_yaw: -0.1682, r_hip_roll: -0.0953, r_hip_pitch: 0.6052, r_knee: 0.6124, r_ankle_pitch: 0.0919, r_ankle_roll: 0.1718}
- beat: 6.125
  pose: {head_pan: 0.0031, head_tilt: -0.0043, l_shoulder_pitch: 0.2818, l_shoulder_roll: 0.2056, l_elbow: 1.0457, r_shoulder_pitch: 0.2742, r_shoulder_roll: -0.5092, r_elbow: 1.8292, l_hip_yaw: -0.0982,
    l_hip_roll: 0.3172, l_hip_pitch: 0.2426, l_knee: 0.689, l_ankle_pitch: 0.535, l_ankle_roll: -0.2457, r_hip_yaw: -0.1344, r_hip_roll: -0.1001, r_hip_pitch: 0.6091, r_knee: 0.6105, r_ankle_pitch: 0.086,
    r_ankle_roll: 0.1731}
- beat: 6.25
  pose: {head_pan: 0.0003, head_tilt: -0.0108, l_shoulder_pitch: 0.2593, l_shoulder_roll: 0.2111, l_elbow: 1.036, r_shoulder_pitch: 0.2683, r_shoulder_roll: -0.5064, r_elbow: 1.8333, l_hip_yaw: -0.0573,
    l_hip_roll: 0.3076, l_hip_pitch: 0.2355, l_knee: 0.6902, l_ankle_pitch: 0.5437, l_ankle_roll: -0.2419, r_hip_yaw: -0.0936, r_hip_roll: -0.1087, r_hip_pitch: 0.6154, r_knee: 0.608, r_ankle_pitch: 0.0779,
    r_ankle_roll: 0.1759}
- beat: 6.375
  pose: {head_pan: -0.0054, head_tilt: -0.0157, l_shoulder_pitch: 0.2471, l_shoulder_roll: 0.2187, l_elbow: 1.0237, r_shoulder_pitch: 0.2712, r_shoulder_roll: -0.5146, r_elbow: 1.8454, l_hip_yaw: -0.0125,
    l_hip_roll: 0.2947, l_hip_pitch: 0.2273, l_knee: 0.6909, l_ankle_pitch: 0.5528, l_ankle_roll: -0.2372, r_hip_yaw: -0.0488, r_hip_roll: -0.1211, r_hip_pitch: 0.6227, r_knee: 0.6058, r_ankle_pitch: 0.069,
    r_ankle_roll: 0.1802}
- beat: 6.5
  pose: {head_pan: -0.0145, head_tilt: -0.0197, l_shoulder_pitch: 0.2424, l_shoulder_roll: 0.2272, l_elbow: 1.0134, r_shoulder_pitch: 0.276, r_shoulder_roll: -0.5285, r_elbow: 1.8583, l_hip_yaw: 0.0318,
    l_hip_roll: 0.2815, l_hip_pitch: 0.2177, l_knee: 0.6911, l_ankle_pitch: 0.5618, l_ankle_roll: -0.2325, r_hip_yaw: -0.0043, r_hip_roll: -0.1347, r_hip_pitch: 0.6293, r_knee: 0.6045, r_ankle_pitch: 0.0608,
    r_ankle_roll: 0.1852}
- beat: 6.625
  pose: {head_pan: -0.0258, head_tilt: -0.0224, l_shoulder_pitch: 0.2412, l_shoulder_roll: 0.2358, l_elbow: 1.0156, r_shoulder_pitch: 0.2812, r_shoulder_roll: -0.5427, r_elbow: 1.8669, l_hip_yaw: 0.0732,
    l_hip_roll: 0.2689, l_hip_pitch: 0.2077, l_knee: 0.6908, l_ankle_pitch: 0.5701, l_ankle_roll: -0.2283, r_hip_yaw: 0.0374, r_hip_roll: -0.1483, r_hip_pitch: 0.6352, r_knee: 0.6038, r_ankle_pitch: 0.0535,
    r_ankle_roll: 0.1904}
- beat: 6.75
  pose: {head_pan: -0.0365, head_tilt: -0.0235, l_shoulder_pitch: 0.2413, l_shoulder_roll: 0.2432, l_elbow: 1.03, r_shoulder_pitch: 0.2861, r_shoulder_roll: -0.5539, r_elbow: 1.8714, l_hip_yaw: 0.1107,
    l_hip_roll: 0.2564, l_hip_pitch: 0.1992, l_knee: 0.6904, l_ankle_pitch: 0.5773, l_ankle_roll: -0.2242, r_hip_yaw: 0.0751, r_hip_roll: -0.1622, r_hip_pitch: 0.6411, r_knee: 0.6031, r_ankle_pitch: 0.0465,
    r_ankle_roll: 0.1959}
- beat: 6.875
  pose: {head_pan: -0.0446, head_tilt: -0.023, l_shoulder_pitch: 0.2445, l_shoulder_roll: 0.2468, l_elbow: 1.0526, r_shoulder_pitch: 0.2867, r_shoulder_roll: -0.5585, r_elbow: 1.8728, l_hip_yaw: 0.1411,
    l_hip_roll: 0.2438, l_hip_pitch: 0.1936, l_knee: 0.6897, l_ankle_pitch: 0.5825, l_ankle_roll: -0.2201, r_hip_yaw: 0.1052, r_hip_roll: -0.1763, r_hip_pitch: 0.647, r_knee: 0.6019, r_ankle_pitch: 0.0401,
    r_ankle_roll: 0.2015}
- beat: 7
  pose: {head_pan: -0.0506, head_tilt: -0.0214, l_shoulder_pitch: 0.2499, l_shoulder_roll: 0.247, l_elbow: 1.076, r_shoulder_pitch: 0.2809, r_shoulder_roll: -0.5568, r_elbow: 1.8737, l_hip_yaw: 0.1644,
    l_hip_roll: 0.2315, l_hip_pitch: 0.1904, l_knee: 0.689, l_ankle_pitch: 0.586, l_ankle_roll: -0.2161, r_hip_yaw: 0.1279, r_hip_roll: -0.19, r_hip_pitch: 0.6526, r_knee: 0.6006, r_ankle_pitch: 0.0347,
    r_ankle_roll: 0.2068}
- beat: 7.125
  pose: {head_pan: -0.0546, head_tilt: -0.0203, l_shoulder_pitch: 0.2559, l_shoulder_roll: 0.2439, l_elbow: 1.096, r_shoulder_pitch: 0.2703, r_shoulder_roll: -0.5505, r_elbow: 1.8758, l_hip_yaw: 0.1799,
    l_hip_roll: 0.219, l_hip_pitch: 0.1882, l_knee: 0.6875, l_ankle_pitch: 0.5876, l_ankle_roll: -0.212, r_hip_yaw: 0.1428, r_hip_roll: -0.2034, r_hip_pitch: 0.6572, r_knee: 0.6003, r_ankle_pitch: 0.0311,
    r_ankle_roll: 0.212}
- beat: 7.25
  pose: {head_pan: -0.0574, head_tilt: -0.0219, l_shoulder_pitch: 0.2603, l_shoulder_roll: 0.239, l_elbow: 1.1099, r_shoulder_pitch: 0.2608, r_shoulder_roll: -0.5431, r_elbow: 1.8782, l_hip_yaw: 0.1898,
    l_hip_roll: 0.2063, l_hip_pitch: 0.1835, l_knee: 0.6846, l_ankle_pitch: 0.5885, l_ankle_roll: -0.2077, r_hip_yaw: 0.153, r_hip_roll: -0.2169, r_hip_pitch: 0.6597, r_knee: 0.6027, r_ankle_pitch: 0.0306,
    r_ankle_roll: 0.2171}
- beat: 7.375
  pose: {head_pan: -0.0592, head_tilt: -0.0283, l_shoulder_pitch: 0.2582, l_shoulder_roll: 0.2334, l_elbow: 1.1146, r_shoulder_pitch: 0.2503, r_shoulder_roll: -0.5338, r_elbow: 1.8782, l_hip_yaw: 0.1939,
    l_hip_roll: 0.1957, l_hip_pitch: 0.1702, l_knee: 0.6785, l_ankle_pitch: 0.5894, l_ankle_roll: -0.2041, r_hip_yaw: 0.1596, r_hip_roll: -0.2283, r_hip_pitch: 0.6569, r_knee: 0.612, r_ankle_pitch: 0.0368,
    r_ankle_roll: 0.2212}
- beat: 7.5
  pose: {head_pan: -0.0606, head_tilt: -0.037, l_shoulder_pitch: 0.2486, l_shoulder_roll: 0.2277, l_elbow: 1.1112, r_shoulder_pitch: 0.2307, r_shoulder_roll: -0.5208, r_elbow: 1.8769, l_hip_yaw: 0.1905,
    l_hip_roll: 0.1896, l_hip_pitch: 0.148, l_knee: 0.6695, l_ankle_pitch: 0.5906, l_ankle_roll: -0.202, r_hip_yaw: 0.1611, r_hip_roll: -0.235, r_hip_pitch: 0.6479, r_knee: 0.6288, r_ankle_pitch: 0.0508,
    r_ankle_roll: 0.2236}
- beat: 7.625
  pose: {head_pan: -0.0615, head_tilt: -0.0444, l_shoulder_pitch: 0.2381, l_shoulder_roll: 0.2197, l_elbow: 1.0992, r_shoulder_pitch: 0.2018, r_shoulder_roll: -0.504, r_elbow: 1.8739, l_hip_yaw: 0.1749,
    l_hip_roll: 0.1869, l_hip_pitch: 0.1248, l_knee: 0.66, l_ankle_pitch: 0.5905, l_ankle_roll: -0.2009, r_hip_yaw: 0.1514, r_hip_roll: -0.2374, r_hip_pitch: 0.6351, r_knee: 0.6486, r_ankle_pitch: 0.0694,
    r_ankle_roll: 0.2241}
- beat: 7.75
  pose: {head_pan: -0.062, head_tilt: -0.0489, l_shoulder_pitch: 0.2343, l_shoulder_roll: 0.2072, l_elbow: 1.0811, r_shoulder_pitch: 0.1758, r_shoulder_roll: -0.4847, r_elbow: 1.8661, l_hip_yaw: 0.1462,
    l_hip_roll: 0.185, l_hip_pitch: 0.1115, l_knee: 0.6535, l_ankle_pitch: 0.5873, l_ankle_roll: -0.1998, r_hip_yaw: 0.127, r_hip_roll: -0.2381, r_hip_pitch: 0.6233, r_knee: 0.6638, r_ankle_pitch: 0.0863,
    r_ankle_roll: 0.2236}
- beat: 7.875
  pose: {head_pan: -0.0623, head_tilt: -0.0512, l_shoulder_pitch: 0.239, l_shoulder_roll: 0.1935, l_elbow: 1.0645, r_shoulder_pitch: 0.1613, r_shoulder_roll: -0.4679, r_elbow: 1.8575, l_hip_yaw: 0.105,
    l_hip_roll: 0.1842, l_hip_pitch: 0.1131, l_knee: 0.6512, l_ankle_pitch: 0.5801, l_ankle_roll: -0.199, r_hip_yaw: 0.0873, r_hip_roll: -0.2367, r_hip_pitch: 0.6148, r_knee: 0.6705, r_ankle_pitch: 0.0982,
    r_ankle_roll: 0.2223}
- beat: 8
  pose: {head_pan: -0.0625, head_tilt: -0.0533, l_shoulder_pitch: 0.2479, l_shoulder_roll: 0.1837, l_elbow: 1.06, r_shoulder_pitch: 0.1623, r_shoulder_roll: -0.4646, r_elbow: 1.8552, l_hip_yaw: 0.0547,
    l_hip_roll: 0.186, l_hip_pitch: 0.1266, l_knee: 0.6522, l_ankle_pitch: 0.5698, l_ankle_roll: -0.199, r_hip_yaw: 0.0363, r_hip_roll: -0.2327, r_hip_pitch: 0.6091, r_knee: 0.6701, r_ankle_pitch: 0.1056,
    r_ankle_roll: 0.2201}
- beat: 8.125
  pose: {head_pan: -0.0615, head_tilt: -0.0562, l_shoulder_pitch: 0.2543, l_shoulder_roll: 0.1788, l_elbow: 1.072, r_shoulder_pitch: 0.1817, r_shoulder_roll: -0.4824, r_elbow: 1.8588, l_hip_yaw: 0.0032,
    l_hip_roll: 0.1896, l_hip_pitch: 0.1463, l_knee: 0.6546, l_ankle_pitch: 0.558, l_ankle_roll: -0.1997, r_hip_yaw: -0.0174, r_hip_roll: -0.2275, r_hip_pitch: 0.6061, r_knee: 0.6657, r_ankle_pitch: 0.1097,
    r_ankle_roll: 0.2179}
- beat: 8.25
  pose: {head_pan: -0.059, head_tilt: -0.0593, l_shoulder_pitch: 0.2561, l_shoulder_roll: 0.177, l_elbow: 1.0939, r_shoulder_pitch: 0.2165, r_shoulder_roll: -0.5168, r_elbow: 1.8638, l_hip_yaw: -0.0432,
    l_hip_roll: 0.1947, l_hip_pitch: 0.1689, l_knee: 0.6575, l_ankle_pitch: 0.546, l_ankle_roll: -0.2012, r_hip_yaw: -0.0671, r_hip_roll: -0.2217, r_hip_pitch: 0.606, r_knee: 0.6588, r_ankle_pitch: 0.1105,
    r_ankle_roll: 0.2158}
- beat: 8.375
  pose: {head_pan: -0.0564, head_tilt: -0.0619, l_shoulder_pitch: 0.2563, l_shoulder_roll: 0.1761, l_elbow: 1.1135, r_shoulder_pitch: 0.2519, r_shoulder_roll: -0.55, r_elbow: 1.8669, l_hip_yaw: -0.0828,
    l_hip_roll: 0.2028, l_hip_pitch: 0.1918, l_knee: 0.6603, l_ankle_pitch: 0.5349, l_ankle_roll: -0.2039, r_hip_yaw: -0.1102, r_hip_roll: -0.2135, r_hip_pitch: 0.608, r_knee: 0.6509, r_ankle_pitch: 0.1093,
    r_ankle_roll: 0.2132}
- beat: 8.5
  pose: {head_pan: -0.0548, head_tilt: -0.0642, l_shoulder_pitch: 0.2558, l_shoulder_roll: 0.174, l_elbow: 1.1243, r_shoulder_pitch: 0.2746, r_shoulder_roll: -0.5669, r_elbow: 1.8668, l_hip_yaw: -0.1144,
    l_hip_roll: 0.2145, l_hip_pitch: 0.212, l_knee: 0.6628, l_ankle_pitch: 0.5255, l_ankle_roll: -0.2082, r_hip_yaw: -0.1453, r_hip_roll: -0.2022, r_hip_pitch: 0.6105, r_knee: 0.6435, r_ankle_pitch: 0.1075,
    r_ankle_roll: 0.2096}
- beat: 8.625
  pose: {head_pan: -0.0533, head_tilt: -0.0657, l_shoulder_pitch: 0.253, l_shoulder_roll: 0.1693, l_elbow: 1.1299, r_shoulder_pitch: 0.2828, r_shoulder_roll: -0.5666, r_elbow: 1.8654, l_hip_yaw: -0.1398,
    l_hip_roll: 0.227, l_hip_pitch: 0.2282, l_knee: 0.6645, l_ankle_pitch: 0.518, l_ankle_roll: -0.213, r_hip_yaw: -0.1736, r_hip_roll: -0.1903, r_hip_pitch: 0.6125, r_knee: 0.6378, r_ankle_pitch: 0.1063,
    r_ankle_roll: 0.2056}
- beat: 8.75
  pose: {head_pan: -0.0505, head_tilt: -0.0657, l_shoulder_pitch: 0.2461, l_shoulder_roll: 0.1629, l_elbow: 1.136, r_shoulder_pitch: 0.28, r_shoulder_roll: -0.5524, r_elbow: 1.8652, l_hip_yaw: -0.1588,
    l_hip_roll: 0.2378, l_hip_pitch: 0.2399, l_knee: 0.6652, l_ankle_pitch: 0.5122, l_ankle_roll: -0.2171, r_hip_yaw: -0.1947, r_hip_roll: -0.1802, r_hip_pitch: 0.614, r_knee: 0.6341, r_ankle_pitch: 0.106,
    r_ankle_roll: 0.2023}
- beat: 8.875
  pose: {head_pan: -0.0469, head_tilt: -0.0647, l_shoulder_pitch: 0.2391, l_shoulder_roll: 0.1592, l_elbow: 1.1432, r_shoulder_pitch: 0.2771, r_shoulder_roll: -0.5335, r_elbow: 1.8658, l_hip_yaw: -0.1732,
    l_hip_roll: 0.2475, l_hip_pitch: 0.2484, l_knee: 0.6655, l_ankle_pitch: 0.5079, l_ankle_roll: -0.221, r_hip_yaw: -0.2108, r_hip_roll: -0.1711, r_hip_pitch: 0.6149, r_knee: 0.6316, r_ankle_pitch: 0.1061,
    r_ankle_roll: 0.1992}
- beat: 9
  pose: {head_pan: -0.0438, head_tilt: -0.0641, l_shoulder_pitch: 0.238, l_shoulder_roll: 0.1633, l_elbow: 1.1462, r_shoulder_pitch: 0.277, r_shoulder_roll: -0.5119, r_elbow: 1.8639, l_hip_yaw: -0.1836,
    l_hip_roll: 0.2595, l_hip_pitch: 0.2528, l_knee: 0.6663, l_ankle_pitch: 0.5057, l_ankle_roll: -0.2258, r_hip_yaw: -0.2218, r_hip_roll: -0.1598, r_hip_pitch: 0.6135, r_knee: 0.6302, r_ankle_pitch: 0.107,
    r_ankle_roll: 0.1952}
- beat: 9.125
  pose: {head_pan: -0.0415, head_tilt: -0.0649, l_shoulder_pitch: 0.2402, l_shoulder_roll: 0.1719, l_elbow: 1.1449, r_shoulder_pitch: 0.2744, r_shoulder_roll: -0.4877, r_elbow: 1.858, l_hip_yaw: -0.1915,
    l_hip_roll: 0.2738, l_hip_pitch: 0.2522, l_knee: 0.6678, l_ankle_pitch: 0.5061, l_ankle_roll: -0.2314, r_hip_yaw: -0.2289, r_hip_roll: -0.1462, r_hip_pitch: 0.6088, r_knee: 0.6303, r_ankle_pitch: 0.1096,
    r_ankle_roll: 0.1902}
- beat: 9.25
  pose: {head_pan: -0.0394, head_tilt: -0.0666, l_shoulder_pitch: 0.2373, l_shoulder_roll: 0.1818, l_elbow: 1.1442, r_shoulder_pitch: 0.2685, r_shoulder_roll: -0.4602, r_elbow: 1.8483, l_hip_yaw: -0.1914,
    l_hip_roll: 0.2878, l_hip_pitch: 0.2467, l_knee: 0.6701, l_ankle_pitch: 0.5097, l_ankle_roll: -0.2368, r_hip_yaw: -0.227, r_hip_roll: -0.1327, r_hip_pitch: 0.6023, r_knee: 0.6312, r_ankle_pitch: 0.1124,
    r_ankle_roll: 0.1851}
- beat: 9.375
  pose: {head_pan: -0.0371, head_tilt: -0.068, l_shoulder_pitch: 0.2295, l_shoulder_roll: 0.1919, l_elbow: 1.1431, r_shoulder_pitch: 0.2644, r_shoulder_roll: -0.4315, r_elbow: 1.8387, l_hip_yaw: -0.179,
    l_hip_roll: 0.2997, l_hip_pitch: 0.2415, l_knee: 0.6732, l_ankle_pitch: 0.5152, l_ankle_roll: -0.2412, r_hip_yaw: -0.2134, r_hip_roll: -0.1205, r_hip_pitch: 0.5989, r_knee: 0.63, r_ankle_pitch: 0.1115,
    r_ankle_roll: 0.1803}
- beat: 9.5
  pose: {head_pan: -0.0339, head_tilt: -0.069, l_shoulder_pitch: 0.2223, l_shoulder_roll: 0.2011, l_elbow: 1.1356, r_shoulder_pitch: 0.2627, r_shoulder_roll: -0.408, r_elbow: 1.8343, l_hip_yaw: -0.1517,
    l_hip_roll: 0.3064, l_hip_pitch: 0.2392, l_knee: 0.6768, l_ankle_pitch: 0.5219, l_ankle_roll: -0.2435, r_hip_yaw: -0.1863, r_hip_roll: -0.1126, r_hip_pitch: 0.6017, r_knee: 0.6255, r_ankle_pitch: 0.1048,
    r_ankle_roll: 0.1769}
- beat: 9.625
  pose: {head_pan: -0.0293, head_tilt: -0.0703, l_shoulder_pitch: 0.2169, l_shoulder_roll: 0.2079, l_elbow: 1.1249, r_shoulder_pitch: 0.2614, r_shoulder_roll: -0.3968, r_elbow: 1.8363, l_hip_yaw: -0.1142,
    l_hip_roll: 0.3057, l_hip_pitch: 0.2376, l_knee: 0.6801, l_ankle_pitch: 0.5295, l_ankle_roll: -0.2429, r_hip_yaw: -0.1497, r_hip_roll: -0.1118, r_hip_pitch: 0.6084, r_knee: 0.6197, r_ankle_pitch: 0.0947,
    r_ankle_roll: 0.1761}
- beat: 9.75
  pose: {head_pan: -0.0254, head_tilt: -0.0717, l_shoulder_pitch: 0.2137, l_shoulder_roll: 0.2112, l_elbow: 1.1178, r_shoulder_pitch: 0.2544, r_shoulder_roll: -0.4008, r_elbow: 1.8439, l_hip_yaw: -0.0726,
    l_hip_roll: 0.2988, l_hip_pitch: 0.2344, l_knee: 0.6829, l_ankle_pitch: 0.5376, l_ankle_roll: -0.2399, r_hip_yaw: -0.109, r_hip_roll: -0.1174, r_hip_pitch: 0.6162, r_knee: 0.6146, r_ankle_pitch: 0.0841,
    r_ankle_roll: 0.1778}
- beat: 9.875
  pose: {head_pan: -0.024, head_tilt: -0.0724, l_shoulder_pitch: 0.2134, l_shoulder_roll: 0.2116, l_elbow: 1.1179, r_shoulder_pitch: 0.2366, r_shoulder_roll: -0.4155, r_elbow: 1.8549, l_hip_yaw: -0.0337,
    l_hip_roll: 0.29, l_hip_pitch: 0.2289, l_knee: 0.6848, l_ankle_pitch: 0.5458, l_ankle_roll: -0.2364, r_hip_yaw: -0.0703, r_hip_roll: -0.1255, r_hip_pitch: 0.6225, r_knee: 0.6112, r_ankle_pitch: 0.0755,
    r_ankle_roll: 0.1807}
- beat: 10
  pose: {head_pan: -0.0249, head_tilt: -0.0709, l_shoulder_pitch: 0.2171, l_shoulder_roll: 0.2113, l_elbow: 1.1263, r_shoulder_pitch: 0.212, r_shoulder_roll: -0.4348, r_elbow: 1.8671, l_hip_yaw: -0.001,
    l_hip_roll: 0.2814, l_hip_pitch: 0.2219, l_knee: 0.6858, l_ankle_pitch: 0.5531, l_ankle_roll: -0.233, r_hip_yaw: -0.0375, r_hip_roll: -0.1339, r_hip_pitch: 0.6268, r_knee: 0.6096, r_ankle_pitch: 0.0694,
    r_ankle_roll: 0.1839}
- beat: 10.125
  pose: {head_pan: -0.0265, head_tilt: -0.0674, l_shoulder_pitch: 0.2268, l_shoulder_roll: 0.2109, l_elbow: 1.1384, r_shoulder_pitch: 0.1887, r_shoulder_roll: -0.4527, r_elbow: 1.877, l_hip_yaw: 0.0245,
    l_hip_roll: 0.2731, l_hip_pitch: 0.2152, l_knee: 0.6859, l_ankle_pitch: 0.5587, l_ankle_roll: -0.2298, r_hip_yaw: -0.0115, r_hip_roll: -0.1424, r_hip_pitch: 0.6298, r_knee: 0.6093, r_ankle_pitch: 0.0652,
    r_ankle_roll: 0.1872}
- beat: 10.25
  pose: {head_pan: -0.0272, head_tilt: -0.0626, l_shoulder_pitch: 0.2413, l_shoulder_roll: 0.2097, l_elbow: 1.1484, r_shoulder_pitch: 0.1711, r_shoulder_roll: -0.4643, r_elbow: 1.8824, l_hip_yaw: 0.0435,
    l_hip_roll: 0.2648, l_hip_pitch: 0.2096, l_knee: 0.6854, l_ankle_pitch: 0.5626, l_ankle_roll: -0.2268, r_hip_yaw: 0.0079, r_hip_roll: -0.1511, r_hip_pitch: 0.6323, r_knee: 0.6097, r_ankle_pitch: 0.0623,
    r_ankle_roll: 0.1905}
- beat: 10.375
  pose: {head_pan: -0.0268, head_tilt: -0.0575, l_shoulder_pitch: 0.2556, l_shoulder_roll: 0.207, l_elbow: 1.1544, r_shoulder_pitch: 0.1617, r_shoulder_roll: -0.4681, r_elbow: 1.8837, l_hip_yaw: 0.0575,
    l_hip_roll: 0.2562, l_hip_pitch: 0.2043, l_knee: 0.6841, l_ankle_pitch: 0.5653, l_ankle_roll: -0.2237, r_hip_yaw: 0.0225, r_hip_roll: -0.16, r_hip_pitch: 0.6341, r_knee: 0.6111, r_ankle_pitch: 0.0607,
    r_ankle_roll: 0.1939}
- beat: 10.5
  pose: {head_pan: -0.0258, head_tilt: -0.0539, l_shoulder_pitch: 0.2641, l_shoulder_roll: 0.2033, l_elbow: 1.1573, r_shoulder_pitch: 0.1621, r_shoulder_roll: -0.467, r_elbow: 1.8829, l_hip_yaw: 0.0686,
    l_hip_roll: 0.2471, l_hip_pitch: 0.1967, l_knee: 0.6819, l_ankle_pitch: 0.5676, l_ankle_roll: -0.2205, r_hip_yaw: 0.0348, r_hip_roll: -0.1695, r_hip_pitch: 0.6344, r_knee: 0.6146, r_ankle_pitch: 0.0612,
    r_ankle_roll: 0.1974}
- beat: 10.625
  pose: {head_pan: -0.0252, head_tilt: -0.0532, l_shoulder_pitch: 0.2624, l_shoulder_roll: 0.1972, l_elbow: 1.1569, r_shoulder_pitch: 0.1722, r_shoulder_roll: -0.462, r_elbow: 1.8794, l_hip_yaw: 0.0777,
    l_hip_roll: 0.2371, l_hip_pitch: 0.1842, l_knee: 0.6779, l_ankle_pitch: 0.5702, l_ankle_roll: -0.217, r_hip_yaw: 0.0462, r_hip_roll: -0.18, r_hip_pitch: 0.632, r_knee: 0.6216, r_ankle_pitch: 0.0651,
    r_ankle_roll: 0.2013}
- beat: 10.75
  pose: {head_pan: -0.0255, head_tilt: -0.0554, l_shoulder_pitch: 0.2504, l_shoulder_roll: 0.189, l_elbow: 1.1531, r_shoulder_pitch: 0.1837, r_shoulder_roll: -0.4523, r_elbow: 1.8725, l_hip_yaw: 0.0844,
    l_hip_roll: 0.2273, l_hip_pitch: 0.1668, l_knee: 0.6724, l_ankle_pitch: 0.5732, l_ankle_roll: -0.2136, r_hip_yaw: 0.0564, r_hip_roll: -0.1906, r_hip_pitch: 0.6268, r_knee: 0.6325, r_ankle_pitch: 0.0727,
    r_ankle_roll: 0.2052}
- beat: 10.875
  pose: {head_pan: -0.0255, head_tilt: -0.0595, l_shoulder_pitch: 0.2337, l_shoulder_roll: 0.1794, l_elbow: 1.1438, r_shoulder_pitch: 0.1843, r_shoulder_roll: -0.436, r_elbow: 1.8632, l_hip_yaw: 0.0846,
    l_hip_roll: 0.2187, l_hip_pitch: 0.1478, l_knee: 0.666, l_ankle_pitch: 0.5755, l_ankle_roll: -0.2107, r_hip_yaw: 0.0608, r_hip_roll: -0.1997, r_hip_pitch: 0.6194, r_knee: 0.6457, r_ankle_pitch: 0.0834,
    r_ankle_roll: 0.2085}
- beat: 11
  pose: {head_pan: -0.0232, head_tilt: -0.0637, l_shoulder_pitch: 0.2223, l_shoulder_roll: 0.1695, l_elbow: 1.1308, r_shoulder_pitch: 0.1719, r_shoulder_roll: -0.416, r_elbow: 1.8547, l_hip_yaw: 0.0755,
    l_hip_roll: 0.2123, l_hip_pitch: 0.1344, l_knee: 0.6605, l_ankle_pitch: 0.5755, l_ankle_roll: -0.2084, r_hip_yaw: 0.055, r_hip_roll: -0.2063, r_hip_pitch: 0.6123, r_knee: 0.6571, r_ankle_pitch: 0.0941,
    r_ankle_roll: 0.2107}
- beat: 11.125
  pose: {head_pan: -0.0163, head_tilt: -0.0676, l_shoulder_pitch: 0.2213, l_shoulder_roll: 0.1611, l_elbow: 1.1242, r_shoulder_pitch: 0.1511, r_shoulder_roll: -0.3975, r_elbow: 1.85, l_hip_yaw: 0.0536,
    l_hip_roll: 0.2098, l_hip_pitch: 0.1318, l_knee: 0.6577, l_ankle_pitch: 0.5719, l_ankle_roll: -0.2075, r_hip_yaw: 0.0345, r_hip_roll: -0.2083, r_hip_pitch: 0.6067, r_knee: 0.6633, r_ankle_pitch: 0.1026,
    r_ankle_roll: 0.2109}
- beat: 11.25
  pose: {head_pan: -0.0056, head_tilt: -0.0719, l_shoulder_pitch: 0.2257, l_shoulder_roll: 0.157, l_elbow: 1.1312, r_shoulder_pitch: 0.1345, r_shoulder_roll: -0.3876, r_elbow: 1.8499, l_hip_yaw: 0.0241,
    l_hip_roll: 0.2109, l_hip_pitch: 0.1369, l_knee: 0.6571, l_ankle_pitch: 0.5662, l_ankle_roll: -0.2079, r_hip_yaw: 0.0051, r_hip_roll: -0.2064, r_hip_pitch: 0.6024, r_knee: 0.6652, r_ankle_pitch: 0.1089,
    r_ankle_roll: 0.2098}
- beat: 11.375
  pose: {head_pan: 0.008, head_tilt: -0.0774, l_shoulder_pitch: 0.2318, l_shoulder_roll: 0.159, l_elbow: 1.1518, r_shoulder_pitch: 0.1325, r_shoulder_roll: -0.395, r_elbow: 1.8525, l_hip_yaw: -0.0068, l_hip_roll: 0.215,
    l_hip_pitch: 0.1475, l_knee: 0.6583, l_ankle_pitch: 0.5594, l_ankle_roll: -0.2092, r_hip_yaw: -0.0269, r_hip_roll: -0.2017, r_hip_pitch: 0.5997, r_knee: 0.6633, r_ankle_pitch: 0.1121, r_ankle_roll: 0.2079}
- beat: 11.5
  pose: {head_pan: 0.0221, head_tilt: -0.083, l_shoulder_pitch: 0.2359, l_shoulder_roll: 0.1645, l_elbow: 1.1747, r_shoulder_pitch: 0.1435, r_shoulder_roll: -0.4155, r_elbow: 1.854, l_hip_yaw: -0.0325,
    l_hip_roll: 0.2198, l_hip_pitch: 0.1593, l_knee: 0.6603, l_ankle_pitch: 0.5534, l_ankle_roll: -0.2108, r_hip_yaw: -0.0541, r_hip_roll: -0.1965, r_hip_pitch: 0.5987, r_knee: 0.6596, r_ankle_pitch: 0.113,
    r_ankle_roll: 0.206}
- beat: 11.625
  pose: {head_pan: 0.0341, head_tilt: -0.087, l_shoulder_pitch: 0.2374, l_shoulder_roll: 0.1716, l_elbow: 1.1883, r_shoulder_pitch: 0.1614, r_shoulder_roll: -0.4422, r_elbow: 1.8546, l_hip_yaw: -0.0478,
    l_hip_roll: 0.2253, l_hip_pitch: 0.1695, l_knee: 0.6627, l_ankle_pitch: 0.5494, l_ankle_roll: -0.2126, r_hip_yaw: -0.071, r_hip_roll: -0.1907, r_hip_pitch: 0.5992, r_knee: 0.655, r_ankle_pitch: 0.1116,
    r_ankle_roll: 0.2041}
- beat: 11.75
  pose: {head_pan: 0.0424, head_tilt: -0.0884, l_shoulder_pitch: 0.2384, l_shoulder_roll: 0.1782, l_elbow: 1.1876, r_shoulder_pitch: 0.1768, r_shoulder_roll: -0.4653, r_elbow: 1.8558, l_hip_yaw: -0.0534,
    l_hip_roll: 0.2324, l_hip_pitch: 0.1767, l_knee: 0.6654, l_ankle_pitch: 0.5479, l_ankle_roll: -0.215, r_hip_yaw: -0.0777, r_hip_roll: -0.1836, r_hip_pitch: 0.6001, r_knee: 0.6503, r_ankle_pitch: 0.1089,
    r_ankle_roll: 0.2017}
- beat: 11.875
  pose: {head_pan: 0.0463, head_tilt: -0.0867, l_shoulder_pitch: 0.2376, l_shoulder_roll: 0.1823, l_elbow: 1.1742, r_shoulder_pitch: 0.184, r_shoulder_roll: -0.4795, r_elbow: 1.8583, l_hip_yaw: -0.0484,
    l_hip_roll: 0.2401, l_hip_pitch: 0.1797, l_knee: 0.6681, l_ankle_pitch: 0.5494, l_ankle_roll: -0.2176, r_hip_yaw: -0.0734, r_hip_roll: -0.1758, r_hip_pitch: 0.6009, r_knee: 0.6463, r_ankle_pitch: 0.1055,
    r_ankle_roll: 0.1991}
- beat: 12
  pose: {head_pan: 0.0467, head_tilt: -0.0831, l_shoulder_pitch: 0.2325, l_shoulder_roll: 0.1846, l_elbow: 1.1571, r_shoulder_pitch: 0.1839, r_shoulder_roll: -0.4857, r_elbow: 1.8623, l_hip_yaw: -0.0339,
    l_hip_roll: 0.2468, l_hip_pitch: 0.1782, l_knee: 0.6703, l_ankle_pitch: 0.5533, l_ankle_roll: -0.2199, r_hip_yaw: -0.059, r_hip_roll: -0.1692, r_hip_pitch: 0.6018, r_knee: 0.6435, r_ankle_pitch: 0.1019,
    r_ankle_roll: 0.1969}
- beat: 12.125
  pose: {head_pan: 0.044, head_tilt: -0.0794, l_shoulder_pitch: 0.2221, l_shoulder_roll: 0.1875, l_elbow: 1.1428, r_shoulder_pitch: 0.1803, r_shoulder_roll: -0.4858, r_elbow: 1.8661, l_hip_yaw: -0.0102,
    l_hip_roll: 0.2516, l_hip_pitch: 0.1722, l_knee: 0.6716, l_ankle_pitch: 0.5595, l_ankle_roll: -0.2216, r_hip_yaw: -0.0349, r_hip_roll: -0.1647, r_hip_pitch: 0.603, r_knee: 0.6422, r_ankle_pitch: 0.0981,
    r_ankle_roll: 0.1954}
- beat: 12.25
  pose: {head_pan: 0.039, head_tilt: -0.0767, l_shoulder_pitch: 0.2083, l_shoulder_roll: 0.1914, l_elbow: 1.1325, r_shoulder_pitch: 0.1727, r_shoulder_roll: -0.4796, r_elbow: 1.8654, l_hip_yaw: 0.0201,
    l_hip_roll: 0.2551, l_hip_pitch: 0.1623, l_knee: 0.672, l_ankle_pitch: 0.5672, l_ankle_roll: -0.223, r_hip_yaw: -0.0035, r_hip_roll: -0.1618, r_hip_pitch: 0.6043, r_knee: 0.6424, r_ankle_pitch: 0.0946,
    r_ankle_roll: 0.1946}
- beat: 12.375
  pose: {head_pan: 0.0317, head_tilt: -0.075, l_shoulder_pitch: 0.1893, l_shoulder_roll: 0.1943, l_elbow: 1.1255, r_shoulder_pitch: 0.1559, r_shoulder_roll: -0.4657, r_elbow: 1.8575, l_hip_yaw: 0.0543,
    l_hip_roll: 0.2586, l_hip_pitch: 0.1488, l_knee: 0.671, l_ankle_pitch: 0.576, l_ankle_roll: -0.2246, r_hip_yaw: 0.0322, r_hip_roll: -0.1595, r_hip_pitch: 0.6052, r_knee: 0.6446, r_ankle_pitch: 0.0921,
    r_ankle_roll: 0.1941}
- beat: 12.5
  pose: {head_pan: 0.0222, head_tilt: -0.0732, l_shoulder_pitch: 0.1608, l_shoulder_roll: 0.1942, l_elbow: 1.1246, r_shoulder_pitch: 0.1315, r_shoulder_roll: -0.4478, r_elbow: 1.8461, l_hip_yaw: 0.0913,
    l_hip_roll: 0.2616, l_hip_pitch: 0.1316, l_knee: 0.6684, l_ankle_pitch: 0.5853, l_ankle_roll: -0.2263, r_hip_yaw: 0.0712, r_hip_roll: -0.1584, r_hip_pitch: 0.6057, r_knee: 0.6492, r_ankle_pitch: 0.0911,
    r_ankle_roll: 0.1942}
- beat: 12.625
  pose: {head_pan: 0.0107, head_tilt: -0.0696, l_shoulder_pitch: 0.1247, l_shoulder_roll: 0.1907, l_elbow: 1.1328, r_shoulder_pitch: 0.1112, r_shoulder_roll: -0.4374, r_elbow: 1.8424, l_hip_yaw: 0.1311,
    l_hip_roll: 0.2614, l_hip_pitch: 0.1135, l_knee: 0.6643, l_ankle_pitch: 0.5945, l_ankle_roll: -0.2269, r_hip_yaw: 0.1129, r_hip_roll: -0.1612, r_hip_pitch: 0.6076, r_knee: 0.6548, r_ankle_pitch: 0.0901,
    r_ankle_roll: 0.1959}
- beat: 12.75
  pose: {head_pan: -0.0023, head_tilt: -0.0654, l_shoulder_pitch: 0.093, l_shoulder_roll: 0.1881, l_elbow: 1.1481, r_shoulder_pitch: 0.1086, r_shoulder_roll: -0.4424, r_elbow: 1.8517, l_hip_yaw: 0.1728,
    l_hip_roll: 0.2565, l_hip_pitch: 0.0997, l_knee: 0.6605, l_ankle_pitch: 0.6024, l_ankle_roll: -0.2261, r_hip_yaw: 0.1554, r_hip_roll: -0.1691, r_hip_pitch: 0.6128, r_knee: 0.6581, r_ankle_pitch: 0.0861,
    r_ankle_roll: 0.1998}
- beat: 12.875
  pose: {head_pan: -0.0152, head_tilt: -0.0646, l_shoulder_pitch: 0.0794, l_shoulder_roll: 0.1922, l_elbow: 1.1593, r_shoulder_pitch: 0.1243, r_shoulder_roll: -0.4548, r_elbow: 1.8626, l_hip_yaw: 0.2125,
    l_hip_roll: 0.2489, l_hip_pitch: 0.0925, l_knee: 0.6585, l_ankle_pitch: 0.6084, l_ankle_roll: -0.2244, r_hip_yaw: 0.1946, r_hip_roll: -0.1799, r_hip_pitch: 0.6207, r_knee: 0.6575, r_ankle_pitch: 0.0786,
    r_ankle_roll: 0.2048}
- beat: 13
  pose: {head_pan: -0.026, head_tilt: -0.0699, l_shoulder_pitch: 0.0904, l_shoulder_roll: 0.2024, l_elbow: 1.1585, r_shoulder_pitch: 0.145, r_shoulder_roll: -0.4621, r_elbow: 1.8639, l_hip_yaw: 0.2436,
    l_hip_roll: 0.24, l_hip_pitch: 0.0908, l_knee: 0.6582, l_ankle_pitch: 0.6121, l_ankle_roll: -0.2221, r_hip_yaw: 0.2245, r_hip_roll: -0.1916, r_hip_pitch: 0.6287, r_knee: 0.6544, r_ankle_pitch: 0.0699,
    r_ankle_roll: 0.2098}
- beat: 13.125
  pose: {head_pan: -0.0339, head_tilt: -0.0774, l_shoulder_pitch: 0.1143, l_shoulder_roll: 0.2094, l_elbow: 1.1517, r_shoulder_pitch: 0.1536, r_shoulder_roll: -0.4601, r_elbow: 1.8598, l_hip_yaw: 0.2631,
    l_hip_roll: 0.2308, l_hip_pitch: 0.0907, l_knee: 0.6581, l_ankle_pitch: 0.6139, l_ankle_roll: -0.2195, r_hip_yaw: 0.2432, r_hip_roll: -0.2026, r_hip_pitch: 0.6346, r_knee: 0.6519, r_ankle_pitch: 0.0637,
    r_ankle_roll: 0.2143}
- beat: 13.25
  pose: {head_pan: -0.038, head_tilt: -0.0829, l_shoulder_pitch: 0.1393, l_shoulder_roll: 0.2077, l_elbow: 1.1495, r_shoulder_pitch: 0.1472, r_shoulder_roll: -0.4504, r_elbow: 1.8577, l_hip_yaw: 0.2692,
    l_hip_roll: 0.2222, l_hip_pitch: 0.0909, l_knee: 0.6574, l_ankle_pitch: 0.6137, l_ankle_roll: -0.2167, r_hip_yaw: 0.2489, r_hip_roll: -0.2118, r_hip_pitch: 0.6373, r_knee: 0.6517, r_ankle_pitch: 0.0615,
    r_ankle_roll: 0.2178}
- beat: 13.375
  pose: {head_pan: -0.0394, head_tilt: -0.0858, l_shoulder_pitch: 0.1583, l_shoulder_roll: 0.2025, l_elbow: 1.1559, r_shoulder_pitch: 0.1389, r_shoulder_roll: -0.4375, r_elbow: 1.8579, l_hip_yaw: 0.2668,
    l_hip_roll: 0.2153, l_hip_pitch: 0.0909, l_knee: 0.6564, l_ankle_pitch: 0.6125, l_ankle_roll: -0.2141, r_hip_yaw: 0.2465, r_hip_roll: -0.2185, r_hip_pitch: 0.6378, r_knee: 0.6529, r_ankle_pitch: 0.0621,
    r_ankle_roll: 0.22}
- beat: 13.5
  pose: {head_pan: -0.0387, head_tilt: -0.0868, l_shoulder_pitch: 0.1706, l_shoulder_roll: 0.1996, l_elbow: 1.1687, r_shoulder_pitch: 0.1374, r_shoulder_roll: -0.4242, r_elbow: 1.8592, l_hip_yaw: 0.2551,
    l_hip_roll: 0.2118, l_hip_pitch: 0.0922, l_knee: 0.6559, l_ankle_pitch: 0.6099, l_ankle_roll: -0.2126, r_hip_yaw: 0.2352, r_hip_roll: -0.2207, r_hip_pitch: 0.6363, r_knee: 0.6546, r_ankle_pitch: 0.0647,
    r_ankle_roll: 0.2203}
- beat: 13.625
  pose: {head_pan: -0.0377, head_tilt: -0.0874, l_shoulder_pitch: 0.1827, l_shoulder_roll: 0.2007, l_elbow: 1.1812, r_shoulder_pitch: 0.1431, r_shoulder_roll: -0.4154, r_elbow: 1.8624, l_hip_yaw: 0.235,
    l_hip_roll: 0.2112, l_hip_pitch: 0.096, l_knee: 0.6562, l_ankle_pitch: 0.6061, l_ankle_roll: -0.2118, r_hip_yaw: 0.2153, r_hip_roll: -0.2193, r_hip_pitch: 0.6333, r_knee: 0.6556, r_ankle_pitch: 0.0683,
    r_ankle_roll: 0.219}
- beat: 13.75
  pose: {head_pan: -0.0379, head_tilt: -0.0896, l_shoulder_pitch: 0.1998, l_shoulder_roll: 0.2049, l_elbow: 1.1885, r_shoulder_pitch: 0.1559, r_shoulder_roll: -0.4186, r_elbow: 1.8656, l_hip_yaw: 0.2043,
    l_hip_roll: 0.2126, l_hip_pitch: 0.1033, l_knee: 0.6577, l_ankle_pitch: 0.6004, l_ankle_roll: -0.2114, r_hip_yaw: 0.1848, r_hip_roll: -0.215, r_hip_pitch: 0.6287, r_knee: 0.6555, r_ankle_pitch: 0.0729,
    r_ankle_roll: 0.2165}
- beat: 13.875
  pose: {head_pan: -0.0398, head_tilt: -0.0945, l_shoulder_pitch: 0.2187, l_shoulder_roll: 0.2072, l_elbow: 1.1895, r_shoulder_pitch: 0.1712, r_shoulder_roll: -0.4336, r_elbow: 1.8645, l_hip_yaw: 0.1662,
    l_hip_roll: 0.2144, l_hip_pitch: 0.1121, l_knee: 0.6597, l_ankle_pitch: 0.5936, l_ankle_roll: -0.211, r_hip_yaw: 0.1468, r_hip_roll: -0.2101, r_hip_pitch: 0.6227, r_knee: 0.6555, r_ankle_pitch: 0.0788,
    r_ankle_roll: 0.2139}
- beat: 14
  pose: {head_pan: -0.043, head_tilt: -0.1022, l_shoulder_pitch: 0.2311, l_shoulder_roll: 0.2052, l_elbow: 1.1878, r_shoulder_pitch: 0.1801, r_shoulder_roll: -0.4569, r_elbow: 1.8601, l_hip_yaw: 0.1221,
    l_hip_roll: 0.2166, l_hip_pitch: 0.1203, l_knee: 0.6611, l_ankle_pitch: 0.586, l_ankle_roll: -0.2107, r_hip_yaw: 0.1031, r_hip_roll: -0.2049, r_hip_pitch: 0.6149, r_knee: 0.6568, r_ankle_pitch: 0.087,
    r_ankle_roll: 0.2113}
- beat: 14.125
  pose: {head_pan: -0.0462, head_tilt: -0.1097, l_shoulder_pitch: 0.2349, l_shoulder_roll: 0.2024, l_elbow: 1.1902, r_shoulder_pitch: 0.1809, r_shoulder_roll: -0.4835, r_elbow: 1.8588, l_hip_yaw: 0.0752,
    l_hip_roll: 0.2189, l_hip_pitch: 0.1289, l_knee: 0.6619, l_ankle_pitch: 0.5778, l_ankle_roll: -0.2105, r_hip_yaw: 0.0567, r_hip_roll: -0.2003, r_hip_pitch: 0.6069, r_knee: 0.6585, r_ankle_pitch: 0.0961,
    r_ankle_roll: 0.2091}
- beat: 14.25
  pose: {head_pan: -0.048, head_tilt: -0.1132, l_shoulder_pitch: 0.2336, l_shoulder_roll: 0.2014, l_elbow: 1.1998, r_shoulder_pitch: 0.1834, r_shoulder_roll: -0.5122, r_elbow: 1.863, l_hip_yaw: 0.0298,
    l_hip_roll: 0.2192, l_hip_pitch: 0.1427, l_knee: 0.6627, l_ankle_pitch: 0.568, l_ankle_roll: -0.21, r_hip_yaw: 0.01, r_hip_roll: -0.1984, r_hip_pitch: 0.603, r_knee: 0.6574, r_ankle_pitch: 0.1022, r_ankle_roll: 0.208}
- beat: 14.375
  pose: {head_pan: -0.0479, head_tilt: -0.1124, l_shoulder_pitch: 0.2314, l_shoulder_roll: 0.1997, l_elbow: 1.2115, r_shoulder_pitch: 0.1983, r_shoulder_roll: -0.5426, r_elbow: 1.8676, l_hip_yaw: -0.0109,
    l_hip_roll: 0.2165, l_hip_pitch: 0.1634, l_knee: 0.6637, l_ankle_pitch: 0.5564, l_ankle_roll: -0.2086, r_hip_yaw: -0.0341, r_hip_roll: -0.1999, r_hip_pitch: 0.605, r_knee: 0.6523, r_ankle_pitch: 0.1031,
    r_ankle_roll: 0.2084}
- beat: 14.5
  pose: {head_pan: -0.0469, head_tilt: -0.1106, l_shoulder_pitch: 0.2255, l_shoulder_roll: 0.1935, l_elbow: 1.2171, r_shoulder_pitch: 0.228, r_shoulder_roll: -0.571, r_elbow: 1.8642, l_hip_yaw: -0.0448,
    l_hip_roll: 0.2117, l_hip_pitch: 0.1858, l_knee: 0.6644, l_ankle_pitch: 0.5448, l_ankle_roll: -0.2066, r_hip_yaw: -0.0722, r_hip_roll: -0.204, r_hip_pitch: 0.6107, r_knee: 0.6456, r_ankle_pitch: 0.101,
    r_ankle_roll: 0.21}
- beat: 14.625
  pose: {head_pan: -0.0468, head_tilt: -0.1111, l_shoulder_pitch: 0.2092, l_shoulder_roll: 0.185, l_elbow: 1.2141, r_shoulder_pitch: 0.2614, r_shoulder_roll: -0.591, r_elbow: 1.8534, l_hip_yaw: -0.072,
    l_hip_roll: 0.2074, l_hip_pitch: 0.2024, l_knee: 0.6641, l_ankle_pitch: 0.5355, l_ankle_roll: -0.2049, r_hip_yaw: -0.1024, r_hip_roll: -0.2082, r_hip_pitch: 0.615, r_knee: 0.6415, r_ankle_pitch: 0.1003,
    r_ankle_roll: 0.2118}
- beat: 14.75
  pose: {head_pan: -0.0485, head_tilt: -0.1125, l_shoulder_pitch: 0.181, l_shoulder_roll: 0.1816, l_elbow: 1.2086, r_shoulder_pitch: 0.2817, r_shoulder_roll: -0.5969, r_elbow: 1.8458, l_hip_yaw: -0.0949,
    l_hip_roll: 0.2058, l_hip_pitch: 0.2091, l_knee: 0.6625, l_ankle_pitch: 0.5295, l_ankle_roll: -0.2044, r_hip_yaw: -0.1264, r_hip_roll: -0.2101, r_hip_pitch: 0.6145, r_knee: 0.6422, r_ankle_pitch: 0.1039,
    r_ankle_roll: 0.2127}
- beat: 14.875
  pose: {head_pan: -0.0508, head_tilt: -0.1121, l_shoulder_pitch: 0.1463, l_shoulder_roll: 0.1862, l_elbow: 1.2056, r_shoulder_pitch: 0.2824, r_shoulder_roll: -0.5868, r_elbow: 1.8468, l_hip_yaw: -0.1162,
    l_hip_roll: 0.2066, l_hip_pitch: 0.2073, l_knee: 0.6598, l_ankle_pitch: 0.5262, l_ankle_roll: -0.2051, r_hip_yaw: -0.1467, r_hip_roll: -0.21, r_hip_pitch: 0.6093, r_knee: 0.6475, r_ankle_pitch: 0.112,
    r_ankle_roll: 0.2126}
- beat: 15
  pose: {head_pan: -0.052, head_tilt: -0.1103, l_shoulder_pitch: 0.1145, l_shoulder_roll: 0.1931, l_elbow: 1.2034, r_shoulder_pitch: 0.2708, r_shoulder_roll: -0.5647, r_elbow: 1.8496, l_hip_yaw: -0.1379,
    l_hip_roll: 0.2075, l_hip_pitch: 0.2009, l_knee: 0.6566, l_ankle_pitch: 0.5242, l_ankle_roll: -0.2061, r_hip_yaw: -0.1664, r_hip_roll: -0.2102, r_hip_pitch: 0.6011, r_knee: 0.6554, r_ankle_pitch: 0.1228,
    r_ankle_roll: 0.2125}
- beat: 15.125
  pose: {head_pan: -0.0514, head_tilt: -0.1084, l_shoulder_pitch: 0.0934, l_shoulder_roll: 0.1956, l_elbow: 1.1989, r_shoulder_pitch: 0.251, r_shoulder_roll: -0.5332, r_elbow: 1.848, l_hip_yaw: -0.1626,
    l_hip_roll: 0.2085, l_hip_pitch: 0.1928, l_knee: 0.6538, l_ankle_pitch: 0.5227, l_ankle_roll: -0.2073, r_hip_yaw: -0.1882, r_hip_roll: -0.2107, r_hip_pitch: 0.5907, r_knee: 0.6643, r_ankle_pitch: 0.1352,
    r_ankle_roll: 0.2127}
- beat: 15.25
  pose: {head_pan: -0.0499, head_tilt: -0.1069, l_shoulder_pitch: 0.084, l_shoulder_roll: 0.1929, l_elbow: 1.1937, r_shoulder_pitch: 0.2262, r_shoulder_roll: -0.4971, r_elbow: 1.8434, l_hip_yaw: -0.1913,
    l_hip_roll: 0.211, l_hip_pitch: 0.1857, l_knee: 0.6519, l_ankle_pitch: 0.5207, l_ankle_roll: -0.2091, r_hip_yaw: -0.2141, r_hip_roll: -0.2101, r_hip_pitch: 0.5792, r_knee: 0.6725, r_ankle_pitch: 0.1479,
    r_ankle_roll: 0.2126}
- beat: 15.375
  pose: {head_pan: -0.0477, head_tilt: -0.1059, l_shoulder_pitch: 0.0847, l_shoulder_roll: 0.1883, l_elbow: 1.193, r_shoulder_pitch: 0.1994, r_shoulder_roll: -0.4619, r_elbow: 1.8398, l_hip_yaw: -0.2242,
    l_hip_roll: 0.2161, l_hip_pitch: 0.1807, l_knee: 0.6511, l_ankle_pitch: 0.5183, l_ankle_roll: -0.2121, r_hip_yaw: -0.2444, r_hip_roll: -0.2076, r_hip_pitch: 0.5668, r_knee: 0.6792, r_ankle_pitch: 0.1602,
    r_ankle_roll: 0.2121}
- beat: 15.5
  pose: {head_pan: -0.0446, head_tilt: -0.1054, l_shoulder_pitch: 0.0872, l_shoulder_roll: 0.1835, l_elbow: 1.1998, r_shoulder_pitch: 0.1781, r_shoulder_roll: -0.4352, r_elbow: 1.8401, l_hip_yaw: -0.2577,
    l_hip_roll: 0.2211, l_hip_pitch: 0.1773, l_knee: 0.6509, l_ankle_pitch: 0.5156, l_ankle_roll: -0.215, r_hip_yaw: -0.2754, r_hip_roll: -0.2053, r_hip_pitch: 0.5549, r_knee: 0.6847, r_ankle_pitch: 0.1716,
    r_ankle_roll: 0.2118}
- beat: 15.625
  pose: {head_pan: -0.0405, head_tilt: -0.1049, l_shoulder_pitch: 0.0876, l_shoulder_roll: 0.1765, l_elbow: 1.2133, r_shoulder_pitch: 0.1744, r_shoulder_roll: -0.4269, r_elbow: 1.845, l_hip_yaw: -0.2859,
    l_hip_roll: 0.2243, l_hip_pitch: 0.1771, l_knee: 0.6511, l_ankle_pitch: 0.5125, l_ankle_roll: -0.217, r_hip_yaw: -0.3022, r_hip_roll: -0.2048, r_hip_pitch: 0.5466, r_knee: 0.6877, r_ankle_pitch: 0.1794,
    r_ankle_roll: 0.2123}
- beat: 15.75
  pose: {head_pan: -0.0363, head_tilt: -0.1043, l_shoulder_pitch: 0.0879, l_shoulder_roll: 0.1676, l_elbow: 1.2252, r_shoulder_pitch: 0.1863, r_shoulder_roll: -0.4325, r_elbow: 1.8489, l_hip_yaw: -0.3066,
    l_hip_roll: 0.2266, l_hip_pitch: 0.1802, l_knee: 0.6516, l_ankle_pitch: 0.5092, l_ankle_roll: -0.2184, r_hip_yaw: -0.3227, r_hip_roll: -0.2044, r_hip_pitch: 0.5425, r_knee: 0.6881, r_ankle_pitch: 0.1831,
    r_ankle_roll: 0.2129}
- beat: 15.875
  pose: {head_pan: -0.033, head_tilt: -0.1042, l_shoulder_pitch: 0.088, l_shoulder_roll: 0.1591, l_elbow: 1.2308, r_shoulder_pitch: 0.207, r_shoulder_roll: -0.4458, r_elbow: 1.8471, l_hip_yaw: -0.3178,
    l_hip_roll: 0.2283, l_hip_pitch: 0.1846, l_knee: 0.6522, l_ankle_pitch: 0.5065, l_ankle_roll: -0.2192, r_hip_yaw: -0.3344, r_hip_roll: -0.2038, r_hip_pitch: 0.542, r_knee: 0.6867, r_ankle_pitch: 0.1834,
    r_ankle_roll: 0.2133}
- beat: 16
  pose: {head_pan: -0.0311, head_tilt: -0.1047, l_shoulder_pitch: 0.0865, l_shoulder_roll: 0.1532, l_elbow: 1.2327, r_shoulder_pitch: 0.2247, r_shoulder_roll: -0.4576, r_elbow: 1.843, l_hip_yaw: -0.3224,
    l_hip_roll: 0.2291, l_hip_pitch: 0.1877, l_knee: 0.6527, l_ankle_pitch: 0.505, l_ankle_roll: -0.2194, r_hip_yaw: -0.3395, r_hip_roll: -0.2035, r_hip_pitch: 0.5425, r_knee: 0.6855, r_ankle_pitch: 0.1827,
    r_ankle_roll: 0.2135}
