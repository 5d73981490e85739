# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_057_060
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 57-60, amplitude 60%, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0275, head_tilt: -0.1139, l_shoulder_pitch: 0.5083, l_shoulder_roll: 0.4283, l_elbow: 1.2094, r_shoulder_pitch: 0.8778, r_shoulder_roll: -0.3829, r_elbow: 1.5047, l_hip_yaw: 0.0867,
    l_hip_roll: 0.2738, l_hip_pitch: 0.3026, l_knee: 0.73, l_ankle_pitch: 0.554, l_ankle_roll: -0.2342, r_hip_yaw: 0.0348, r_hip_roll: -0.142, r_hip_pitch: 0.6812, r_knee: 0.5485, r_ankle_pitch: -0.0096,
    r_ankle_roll: 0.1847}
- beat: 0.125
  pose: {head_pan: -0.0279, head_tilt: -0.113, l_shoulder_pitch: 0.5064, l_shoulder_roll: 0.4221, l_elbow: 1.2085, r_shoulder_pitch: 0.8719, r_shoulder_roll: -0.3888, r_elbow: 1.5075, l_hip_yaw: 0.1007,
    l_hip_roll: 0.2661, l_hip_pitch: 0.3021, l_knee: 0.7319, l_ankle_pitch: 0.5573, l_ankle_roll: -0.2313, r_hip_yaw: 0.0483, r_hip_roll: -0.1501, r_hip_pitch: 0.6843, r_knee: 0.5461, r_ankle_pitch: -0.0138,
    r_ankle_roll: 0.1881}
- beat: 0.25
  pose: {head_pan: -0.0285, head_tilt: -0.1113, l_shoulder_pitch: 0.5048, l_shoulder_roll: 0.4122, l_elbow: 1.2101, r_shoulder_pitch: 0.8645, r_shoulder_roll: -0.3968, r_elbow: 1.5108, l_hip_yaw: 0.1234,
    l_hip_roll: 0.2539, l_hip_pitch: 0.3023, l_knee: 0.7354, l_ankle_pitch: 0.5625, l_ankle_roll: -0.2267, r_hip_yaw: 0.07, r_hip_roll: -0.1632, r_hip_pitch: 0.6897, r_knee: 0.5417, r_ankle_pitch: -0.021,
    r_ankle_roll: 0.1937}
- beat: 0.375
  pose: {head_pan: -0.0294, head_tilt: -0.1087, l_shoulder_pitch: 0.5067, l_shoulder_roll: 0.3993, l_elbow: 1.2162, r_shoulder_pitch: 0.8591, r_shoulder_roll: -0.4028, r_elbow: 1.5132, l_hip_yaw: 0.1574,
    l_hip_roll: 0.2384, l_hip_pitch: 0.3055, l_knee: 0.7424, l_ankle_pitch: 0.5704, l_ankle_roll: -0.2211, r_hip_yaw: 0.1018, r_hip_roll: -0.1804, r_hip_pitch: 0.6985, r_knee: 0.5333, r_ankle_pitch: -0.0333,
    r_ankle_roll: 0.2013}
- beat: 0.5
  pose: {head_pan: -0.0298, head_tilt: -0.1071, l_shoulder_pitch: 0.5137, l_shoulder_roll: 0.3872, l_elbow: 1.2204, r_shoulder_pitch: 0.8615, r_shoulder_roll: -0.3948, r_elbow: 1.5135, l_hip_yaw: 0.1958,
    l_hip_roll: 0.2256, l_hip_pitch: 0.307, l_knee: 0.7507, l_ankle_pitch: 0.5802, l_ankle_roll: -0.2169, r_hip_yaw: 0.1386, r_hip_roll: -0.1958, r_hip_pitch: 0.7066, r_knee: 0.5248, r_ankle_pitch: -0.046,
    r_ankle_roll: 0.2084}
- beat: 0.625
  pose: {head_pan: -0.03, head_tilt: -0.1084, l_shoulder_pitch: 0.5181, l_shoulder_roll: 0.3755, l_elbow: 1.2172, r_shoulder_pitch: 0.8649, r_shoulder_roll: -0.3789, r_elbow: 1.515, l_hip_yaw: 0.2284, l_hip_roll: 0.2174,
    l_hip_pitch: 0.2972, l_knee: 0.7537, l_ankle_pitch: 0.5895, l_ankle_roll: -0.2144, r_hip_yaw: 0.1721, r_hip_roll: -0.2071, r_hip_pitch: 0.7077, r_knee: 0.5236, r_ankle_pitch: -0.0512, r_ankle_roll: 0.2138}
- beat: 0.75
  pose: {head_pan: -0.0298, head_tilt: -0.1112, l_shoulder_pitch: 0.5164, l_shoulder_roll: 0.3648, l_elbow: 1.2156, r_shoulder_pitch: 0.8664, r_shoulder_roll: -0.3725, r_elbow: 1.5177, l_hip_yaw: 0.2456,
    l_hip_roll: 0.2116, l_hip_pitch: 0.2846, l_knee: 0.7517, l_ankle_pitch: 0.5947, l_ankle_roll: -0.2125, r_hip_yaw: 0.1912, r_hip_roll: -0.215, r_hip_pitch: 0.7051, r_knee: 0.527, r_ankle_pitch: -0.0504,
    r_ankle_roll: 0.2175}
- beat: 0.875
  pose: {head_pan: -0.0293, head_tilt: -0.1135, l_shoulder_pitch: 0.5143, l_shoulder_roll: 0.3581, l_elbow: 1.2164, r_shoulder_pitch: 0.8687, r_shoulder_roll: -0.3731, r_elbow: 1.5191, l_hip_yaw: 0.2503,
    l_hip_roll: 0.207, l_hip_pitch: 0.2777, l_knee: 0.7492, l_ankle_pitch: 0.596, l_ankle_roll: -0.2107, r_hip_yaw: 0.1971, r_hip_roll: -0.2203, r_hip_pitch: 0.7033, r_knee: 0.5299, r_ankle_pitch: -0.0486,
    r_ankle_roll: 0.2197}
- beat: 1
  pose: {head_pan: -0.0289, head_tilt: -0.1149, l_shoulder_pitch: 0.5135, l_shoulder_roll: 0.3546, l_elbow: 1.2175, r_shoulder_pitch: 0.8706, r_shoulder_roll: -0.3744, r_elbow: 1.5196, l_hip_yaw: 0.2506,
    l_hip_roll: 0.2042, l_hip_pitch: 0.2748, l_knee: 0.7476, l_ankle_pitch: 0.596, l_ankle_roll: -0.2096, r_hip_yaw: 0.198, r_hip_roll: -0.2231, r_hip_pitch: 0.7025, r_knee: 0.5314, r_ankle_pitch: -0.0474,
    r_ankle_roll: 0.2209}
- beat: 1.125
  pose: {head_pan: -0.0286, head_tilt: -0.1161, l_shoulder_pitch: 0.5133, l_shoulder_roll: 0.3516, l_elbow: 1.2189, r_shoulder_pitch: 0.8726, r_shoulder_roll: -0.3761, r_elbow: 1.52, l_hip_yaw: 0.2492,
    l_hip_roll: 0.2017, l_hip_pitch: 0.2729, l_knee: 0.7461, l_ankle_pitch: 0.5954, l_ankle_roll: -0.2086, r_hip_yaw: 0.197, r_hip_roll: -0.2256, r_hip_pitch: 0.7018, r_knee: 0.5327, r_ankle_pitch: -0.0462,
    r_ankle_roll: 0.2218}
- beat: 1.25
  pose: {head_pan: -0.0281, head_tilt: -0.1174, l_shoulder_pitch: 0.5151, l_shoulder_roll: 0.3484, l_elbow: 1.2226, r_shoulder_pitch: 0.8753, r_shoulder_roll: -0.3784, r_elbow: 1.5204, l_hip_yaw: 0.2425,
    l_hip_roll: 0.1992, l_hip_pitch: 0.2732, l_knee: 0.7443, l_ankle_pitch: 0.5933, l_ankle_roll: -0.2075, r_hip_yaw: 0.1904, r_hip_roll: -0.2274, r_hip_pitch: 0.7014, r_knee: 0.5339, r_ankle_pitch: -0.0446,
    r_ankle_roll: 0.2222}
- beat: 1.375
  pose: {head_pan: -0.0272, head_tilt: -0.1175, l_shoulder_pitch: 0.5202, l_shoulder_roll: 0.3475, l_elbow: 1.2316, r_shoulder_pitch: 0.8775, r_shoulder_roll: -0.3792, r_elbow: 1.5199, l_hip_yaw: 0.2243,
    l_hip_roll: 0.2003, l_hip_pitch: 0.2789, l_knee: 0.7428, l_ankle_pitch: 0.5879, l_ankle_roll: -0.2075, r_hip_yaw: 0.1716, r_hip_roll: -0.2243, r_hip_pitch: 0.7013, r_knee: 0.5345, r_ankle_pitch: -0.0421,
    r_ankle_roll: 0.2203}
- beat: 1.5
  pose: {head_pan: -0.0254, head_tilt: -0.1161, l_shoulder_pitch: 0.5258, l_shoulder_roll: 0.3512, l_elbow: 1.2428, r_shoulder_pitch: 0.881, r_shoulder_roll: -0.3806, r_elbow: 1.5182, l_hip_yaw: 0.1944,
    l_hip_roll: 0.2075, l_hip_pitch: 0.2864, l_knee: 0.7401, l_ankle_pitch: 0.5796, l_ankle_roll: -0.2097, r_hip_yaw: 0.1413, r_hip_roll: -0.2144, r_hip_pitch: 0.6995, r_knee: 0.5365, r_ankle_pitch: -0.0368,
    r_ankle_roll: 0.2155}
- beat: 1.625
  pose: {head_pan: -0.0246, head_tilt: -0.1141, l_shoulder_pitch: 0.5346, l_shoulder_roll: 0.355, l_elbow: 1.2433, r_shoulder_pitch: 0.8845, r_shoulder_roll: -0.3841, r_elbow: 1.52, l_hip_yaw: 0.1655, l_hip_roll: 0.217,
    l_hip_pitch: 0.292, l_knee: 0.7372, l_ankle_pitch: 0.572, l_ankle_roll: -0.2128, r_hip_yaw: 0.1124, r_hip_roll: -0.2026, r_hip_pitch: 0.6964, r_knee: 0.5393, r_ankle_pitch: -0.0307, r_ankle_roll: 0.2101}
- beat: 1.75
  pose: {head_pan: -0.0249, head_tilt: -0.1121, l_shoulder_pitch: 0.545, l_shoulder_roll: 0.3542, l_elbow: 1.2281, r_shoulder_pitch: 0.8813, r_shoulder_roll: -0.3818, r_elbow: 1.518, l_hip_yaw: 0.1469,
    l_hip_roll: 0.2238, l_hip_pitch: 0.2961, l_knee: 0.7356, l_ankle_pitch: 0.567, l_ankle_roll: -0.2151, r_hip_yaw: 0.0938, r_hip_roll: -0.1944, r_hip_pitch: 0.6946, r_knee: 0.5408, r_ankle_pitch: -0.027,
    r_ankle_roll: 0.2064}
- beat: 1.875
  pose: {head_pan: -0.0253, head_tilt: -0.1106, l_shoulder_pitch: 0.5523, l_shoulder_roll: 0.3509, l_elbow: 1.2061, r_shoulder_pitch: 0.8735, r_shoulder_roll: -0.3769, r_elbow: 1.5089, l_hip_yaw: 0.1369,
    l_hip_roll: 0.2273, l_hip_pitch: 0.2973, l_knee: 0.7345, l_ankle_pitch: 0.5645, l_ankle_roll: -0.2163, r_hip_yaw: 0.084, r_hip_roll: -0.1903, r_hip_pitch: 0.693, r_knee: 0.5421, r_ankle_pitch: -0.0246,
    r_ankle_roll: 0.2046}
- beat: 2
  pose: {head_pan: -0.0257, head_tilt: -0.1096, l_shoulder_pitch: 0.5567, l_shoulder_roll: 0.348, l_elbow: 1.1888, r_shoulder_pitch: 0.8667, r_shoulder_roll: -0.3731, r_elbow: 1.5001, l_hip_yaw: 0.1313,
    l_hip_roll: 0.2294, l_hip_pitch: 0.2971, l_knee: 0.7336, l_ankle_pitch: 0.5632, l_ankle_roll: -0.217, r_hip_yaw: 0.0788, r_hip_roll: -0.1879, r_hip_pitch: 0.6918, r_knee: 0.5433, r_ankle_pitch: -0.0228,
    r_ankle_roll: 0.2035}
- beat: 2.125
  pose: {head_pan: -0.0262, head_tilt: -0.1084, l_shoulder_pitch: 0.5609, l_shoulder_roll: 0.3438, l_elbow: 1.1656, r_shoulder_pitch: 0.856, r_shoulder_roll: -0.3683, r_elbow: 1.4856, l_hip_yaw: 0.1259,
    l_hip_roll: 0.2321, l_hip_pitch: 0.2956, l_knee: 0.7325, l_ankle_pitch: 0.5623, l_ankle_roll: -0.218, r_hip_yaw: 0.074, r_hip_roll: -0.185, r_hip_pitch: 0.6897, r_knee: 0.5451, r_ankle_pitch: -0.0204,
    r_ankle_roll: 0.2023}
- beat: 2.25
  pose: {head_pan: -0.0275, head_tilt: -0.1062, l_shoulder_pitch: 0.5673, l_shoulder_roll: 0.3348, l_elbow: 1.1199, r_shoulder_pitch: 0.8315, r_shoulder_roll: -0.3596, r_elbow: 1.4537, l_hip_yaw: 0.1166,
    l_hip_roll: 0.2384, l_hip_pitch: 0.2916, l_knee: 0.7306, l_ankle_pitch: 0.5611, l_ankle_roll: -0.2201, r_hip_yaw: 0.0661, r_hip_roll: -0.1785, r_hip_pitch: 0.6849, r_knee: 0.5488, r_ankle_pitch: -0.0155,
    r_ankle_roll: 0.1997}
- beat: 2.375
  pose: {head_pan: -0.0302, head_tilt: -0.1009, l_shoulder_pitch: 0.568, l_shoulder_roll: 0.315, l_elbow: 1.0379, r_shoulder_pitch: 0.7695, r_shoulder_roll: -0.3475, r_elbow: 1.3853, l_hip_yaw: 0.0996,
    l_hip_roll: 0.2535, l_hip_pitch: 0.282, l_knee: 0.7272, l_ankle_pitch: 0.5603, l_ankle_roll: -0.2253, r_hip_yaw: 0.0522, r_hip_roll: -0.1631, r_hip_pitch: 0.6742, r_knee: 0.5562, r_ankle_pitch: -0.005,
    r_ankle_roll: 0.194}
- beat: 2.5
  pose: {head_pan: -0.033, head_tilt: -0.0904, l_shoulder_pitch: 0.5312, l_shoulder_roll: 0.2868, l_elbow: 0.9532, r_shoulder_pitch: 0.6613, r_shoulder_roll: -0.3378, r_elbow: 1.294, l_hip_yaw: 0.0781,
    l_hip_roll: 0.2736, l_hip_pitch: 0.2661, l_knee: 0.7215, l_ankle_pitch: 0.5607, l_ankle_roll: -0.2319, r_hip_yaw: 0.0348, r_hip_roll: -0.1429, r_hip_pitch: 0.6588, r_knee: 0.5675, r_ankle_pitch: 0.0112,
    r_ankle_roll: 0.1868}
- beat: 2.625
  pose: {head_pan: -0.0353, head_tilt: -0.078, l_shoulder_pitch: 0.4449, l_shoulder_roll: 0.2613, l_elbow: 0.903, r_shoulder_pitch: 0.5397, r_shoulder_roll: -0.331, r_elbow: 1.228, l_hip_yaw: 0.0684, l_hip_roll: 0.2895,
    l_hip_pitch: 0.251, l_knee: 0.7158, l_ankle_pitch: 0.5636, l_ankle_roll: -0.237, r_hip_yaw: 0.0279, r_hip_roll: -0.1272, r_hip_pitch: 0.6472, r_knee: 0.5764, r_ankle_pitch: 0.0246, r_ankle_roll: 0.1816}
- beat: 2.75
  pose: {head_pan: -0.0371, head_tilt: -0.0678, l_shoulder_pitch: 0.363, l_shoulder_roll: 0.2406, l_elbow: 0.8709, r_shoulder_pitch: 0.4482, r_shoulder_roll: -0.3272, r_elbow: 1.1995, l_hip_yaw: 0.0705,
    l_hip_roll: 0.2968, l_hip_pitch: 0.244, l_knee: 0.7126, l_ankle_pitch: 0.5667, l_ankle_roll: -0.2392, r_hip_yaw: 0.0303, r_hip_roll: -0.1201, r_hip_pitch: 0.6437, r_knee: 0.5795, r_ankle_pitch: 0.0303,
    r_ankle_roll: 0.1795}
- beat: 2.875
  pose: {head_pan: -0.0387, head_tilt: -0.0619, l_shoulder_pitch: 0.3155, l_shoulder_roll: 0.2265, l_elbow: 0.8471, r_shoulder_pitch: 0.3955, r_shoulder_roll: -0.3273, r_elbow: 1.1912, l_hip_yaw: 0.0734,
    l_hip_roll: 0.2988, l_hip_pitch: 0.2413, l_knee: 0.7108, l_ankle_pitch: 0.5684, l_ankle_roll: -0.2397, r_hip_yaw: 0.0329, r_hip_roll: -0.1182, r_hip_pitch: 0.6433, r_knee: 0.5805, r_ankle_pitch: 0.0325,
    r_ankle_roll: 0.1792}
- beat: 3
  pose: {head_pan: -0.04, head_tilt: -0.0587, l_shoulder_pitch: 0.2907, l_shoulder_roll: 0.2179, l_elbow: 0.8307, r_shoulder_pitch: 0.3655, r_shoulder_roll: -0.3287, r_elbow: 1.1888, l_hip_yaw: 0.0746,
    l_hip_roll: 0.2994, l_hip_pitch: 0.2397, l_knee: 0.7096, l_ankle_pitch: 0.5693, l_ankle_roll: -0.2397, r_hip_yaw: 0.0339, r_hip_roll: -0.1175, r_hip_pitch: 0.643, r_knee: 0.5812, r_ankle_pitch: 0.0339,
    r_ankle_roll: 0.1792}
- beat: 3.125
  pose: {head_pan: -0.0415, head_tilt: -0.0559, l_shoulder_pitch: 0.269, l_shoulder_roll: 0.2094, l_elbow: 0.8126, r_shoulder_pitch: 0.3363, r_shoulder_roll: -0.3313, r_elbow: 1.1879, l_hip_yaw: 0.0748,
    l_hip_roll: 0.3, l_hip_pitch: 0.2382, l_knee: 0.7083, l_ankle_pitch: 0.5699, l_ankle_roll: -0.2397, r_hip_yaw: 0.034, r_hip_roll: -0.1169, r_hip_pitch: 0.6425, r_knee: 0.5821, r_ankle_pitch: 0.0356,
    r_ankle_roll: 0.1792}
- beat: 3.25
  pose: {head_pan: -0.0441, head_tilt: -0.0515, l_shoulder_pitch: 0.2387, l_shoulder_roll: 0.1957, l_elbow: 0.7803, r_shoulder_pitch: 0.2884, r_shoulder_roll: -0.3384, r_elbow: 1.1895, l_hip_yaw: 0.073,
    l_hip_roll: 0.3009, l_hip_pitch: 0.2363, l_knee: 0.7062, l_ankle_pitch: 0.5703, l_ankle_roll: -0.2396, r_hip_yaw: 0.0319, r_hip_roll: -0.1159, r_hip_pitch: 0.6415, r_knee: 0.5836, r_ankle_pitch: 0.0386,
    r_ankle_roll: 0.1791}
- beat: 3.375
  pose: {head_pan: -0.0477, head_tilt: -0.0441, l_shoulder_pitch: 0.2072, l_shoulder_roll: 0.1788, l_elbow: 0.735, r_shoulder_pitch: 0.2192, r_shoulder_roll: -0.3556, r_elbow: 1.1975, l_hip_yaw: 0.0639,
    l_hip_roll: 0.3022, l_hip_pitch: 0.2386, l_knee: 0.7038, l_ankle_pitch: 0.5687, l_ankle_roll: -0.2394, r_hip_yaw: 0.0216, r_hip_roll: -0.1141, r_hip_pitch: 0.6413, r_knee: 0.5841, r_ankle_pitch: 0.0422,
    r_ankle_roll: 0.179}
- beat: 3.5
  pose: {head_pan: -0.0501, head_tilt: -0.0349, l_shoulder_pitch: 0.1875, l_shoulder_roll: 0.1694, l_elbow: 0.7078, r_shoulder_pitch: 0.1483, r_shoulder_roll: -0.3778, r_elbow: 1.2092, l_hip_yaw: 0.044,
    l_hip_roll: 0.304, l_hip_pitch: 0.2528, l_knee: 0.7029, l_ankle_pitch: 0.5625, l_ankle_roll: -0.2394, r_hip_yaw: -0.0018, r_hip_roll: -0.1112, r_hip_pitch: 0.6453, r_knee: 0.5803, r_ankle_pitch: 0.0429,
    r_ankle_roll: 0.1783}
- beat: 3.625
  pose: {head_pan: -0.0508, head_tilt: -0.0293, l_shoulder_pitch: 0.1787, l_shoulder_roll: 0.175, l_elbow: 0.7135, r_shoulder_pitch: 0.1024, r_shoulder_roll: -0.3932, r_elbow: 1.2226, l_hip_yaw: 0.0223,
    l_hip_roll: 0.3041, l_hip_pitch: 0.2692, l_knee: 0.7018, l_ankle_pitch: 0.5544, l_ankle_roll: -0.2392, r_hip_yaw: -0.0272, r_hip_roll: -0.1101, r_hip_pitch: 0.6507, r_knee: 0.5764, r_ankle_pitch: 0.0425,
    r_ankle_roll: 0.1778}
- beat: 3.75
  pose: {head_pan: -0.0511, head_tilt: -0.0284, l_shoulder_pitch: 0.1738, l_shoulder_roll: 0.1895, l_elbow: 0.73, r_shoulder_pitch: 0.0956, r_shoulder_roll: -0.4001, r_elbow: 1.2321, l_hip_yaw: 0.0133,
    l_hip_roll: 0.3001, l_hip_pitch: 0.2733, l_knee: 0.6996, l_ankle_pitch: 0.5504, l_ankle_roll: -0.2379, r_hip_yaw: -0.0372, r_hip_roll: -0.1136, r_hip_pitch: 0.6529, r_knee: 0.577, r_ankle_pitch: 0.0434,
    r_ankle_roll: 0.1788}
- beat: 3.875
  pose: {head_pan: -0.0516, head_tilt: -0.0298, l_shoulder_pitch: 0.1689, l_shoulder_roll: 0.201, l_elbow: 0.7425, r_shoulder_pitch: 0.1043, r_shoulder_roll: -0.4019, r_elbow: 1.2349, l_hip_yaw: 0.0125,
    l_hip_roll: 0.296, l_hip_pitch: 0.269, l_knee: 0.6974, l_ankle_pitch: 0.5502, l_ankle_roll: -0.2367, r_hip_yaw: -0.037, r_hip_roll: -0.1177, r_hip_pitch: 0.6518, r_knee: 0.5801, r_ankle_pitch: 0.0456,
    r_ankle_roll: 0.1799}
- beat: 4
  pose: {head_pan: -0.0518, head_tilt: -0.0313, l_shoulder_pitch: 0.1649, l_shoulder_roll: 0.208, l_elbow: 0.75, r_shoulder_pitch: 0.1126, r_shoulder_roll: -0.4017, r_elbow: 1.2354, l_hip_yaw: 0.0131, l_hip_roll: 0.2931,
    l_hip_pitch: 0.2626, l_knee: 0.6954, l_ankle_pitch: 0.551, l_ankle_roll: -0.2358, r_hip_yaw: -0.0349, r_hip_roll: -0.1208, r_hip_pitch: 0.6493, r_knee: 0.584, r_ankle_pitch: 0.0486, r_ankle_roll: 0.1808}
- beat: 4.125
  pose: {head_pan: -0.052, head_tilt: -0.0331, l_shoulder_pitch: 0.1607, l_shoulder_roll: 0.2149, l_elbow: 0.7575, r_shoulder_pitch: 0.1209, r_shoulder_roll: -0.401, r_elbow: 1.2358, l_hip_yaw: 0.0135,
    l_hip_roll: 0.2898, l_hip_pitch: 0.2544, l_knee: 0.693, l_ankle_pitch: 0.5521, l_ankle_roll: -0.2348, r_hip_yaw: -0.0327, r_hip_roll: -0.1242, r_hip_pitch: 0.6459, r_knee: 0.5888, r_ankle_pitch: 0.0524,
    r_ankle_roll: 0.1818}
- beat: 4.25
  pose: {head_pan: -0.0518, head_tilt: -0.036, l_shoulder_pitch: 0.1538, l_shoulder_roll: 0.2251, l_elbow: 0.7696, r_shoulder_pitch: 0.1326, r_shoulder_roll: -0.3989, r_elbow: 1.2367, l_hip_yaw: 0.0119,
    l_hip_roll: 0.2833, l_hip_pitch: 0.2367, l_knee: 0.6878, l_ankle_pitch: 0.5542, l_ankle_roll: -0.2327, r_hip_yaw: -0.0301, r_hip_roll: -0.1312, r_hip_pitch: 0.6378, r_knee: 0.5997, r_ankle_pitch: 0.0617,
    r_ankle_roll: 0.1839}
- beat: 4.375
  pose: {head_pan: -0.0509, head_tilt: -0.0385, l_shoulder_pitch: 0.149, l_shoulder_roll: 0.2362, l_elbow: 0.7837, r_shoulder_pitch: 0.141, r_shoulder_roll: -0.3967, r_elbow: 1.2382, l_hip_yaw: 0.0005,
    l_hip_roll: 0.2711, l_hip_pitch: 0.2092, l_knee: 0.6784, l_ankle_pitch: 0.5556, l_ankle_roll: -0.2286, r_hip_yaw: -0.0348, r_hip_roll: -0.144, r_hip_pitch: 0.6239, r_knee: 0.6187, r_ankle_pitch: 0.0789,
    r_ankle_roll: 0.188}
- beat: 4.5
  pose: {head_pan: -0.0493, head_tilt: -0.0359, l_shoulder_pitch: 0.1618, l_shoulder_roll: 0.2405, l_elbow: 0.7804, r_shoulder_pitch: 0.1402, r_shoulder_roll: -0.3976, r_elbow: 1.2337, l_hip_yaw: -0.0309,
    l_hip_roll: 0.2594, l_hip_pitch: 0.1895, l_knee: 0.6699, l_ankle_pitch: 0.5524, l_ankle_roll: -0.2247, r_hip_yaw: -0.0604, r_hip_roll: -0.1563, r_hip_pitch: 0.609, r_knee: 0.6369, r_ankle_pitch: 0.0984,
    r_ankle_roll: 0.192}
- beat: 4.625
  pose: {head_pan: -0.0442, head_tilt: -0.0264, l_shoulder_pitch: 0.1846, l_shoulder_roll: 0.2391, l_elbow: 0.7577, r_shoulder_pitch: 0.1397, r_shoulder_roll: -0.4016, r_elbow: 1.2253, l_hip_yaw: -0.0737,
    l_hip_roll: 0.2575, l_hip_pitch: 0.1807, l_knee: 0.6659, l_ankle_pitch: 0.5471, l_ankle_roll: -0.2242, r_hip_yaw: -0.0992, r_hip_roll: -0.159, r_hip_pitch: 0.5944, r_knee: 0.6491, r_ankle_pitch: 0.1154,
    r_ankle_roll: 0.1931}
- beat: 4.75
  pose: {head_pan: -0.0359, head_tilt: -0.014, l_shoulder_pitch: 0.1959, l_shoulder_roll: 0.2395, l_elbow: 0.7465, r_shoulder_pitch: 0.1486, r_shoulder_roll: -0.4086, r_elbow: 1.2226, l_hip_yaw: -0.1056,
    l_hip_roll: 0.261, l_hip_pitch: 0.1802, l_knee: 0.6651, l_ankle_pitch: 0.5427, l_ankle_roll: -0.2257, r_hip_yaw: -0.1293, r_hip_roll: -0.1565, r_hip_pitch: 0.5856, r_knee: 0.6538, r_ankle_pitch: 0.1246,
    r_ankle_roll: 0.1924}
- beat: 4.875
  pose: {head_pan: -0.0296, head_tilt: -0.005, l_shoulder_pitch: 0.1984, l_shoulder_roll: 0.2415, l_elbow: 0.7492, r_shoulder_pitch: 0.159, r_shoulder_roll: -0.4136, r_elbow: 1.2239, l_hip_yaw: -0.1224,
    l_hip_roll: 0.2659, l_hip_pitch: 0.1839, l_knee: 0.6657, l_ankle_pitch: 0.5396, l_ankle_roll: -0.2276, r_hip_yaw: -0.1462, r_hip_roll: -0.1522, r_hip_pitch: 0.5827, r_knee: 0.6537, r_ankle_pitch: 0.1274,
    r_ankle_roll: 0.1911}
- beat: 5
  pose: {head_pan: -0.0259, head_tilt: 0.0001, l_shoulder_pitch: 0.1985, l_shoulder_roll: 0.2427, l_elbow: 0.7545, r_shoulder_pitch: 0.1658, r_shoulder_roll: -0.4161, r_elbow: 1.2253, l_hip_yaw: -0.1311,
    l_hip_roll: 0.27, l_hip_pitch: 0.1875, l_knee: 0.6665, l_ankle_pitch: 0.5377, l_ankle_roll: -0.2292, r_hip_yaw: -0.1553, r_hip_roll: -0.1483, r_hip_pitch: 0.5819, r_knee: 0.6525, r_ankle_pitch: 0.1278,
    r_ankle_roll: 0.1898}
- beat: 5.125
  pose: {head_pan: -0.0224, head_tilt: 0.0049, l_shoulder_pitch: 0.198, l_shoulder_roll: 0.2436, l_elbow: 0.7615, r_shoulder_pitch: 0.1726, r_shoulder_roll: -0.418, r_elbow: 1.2269, l_hip_yaw: -0.1392,
    l_hip_roll: 0.2749, l_hip_pitch: 0.1919, l_knee: 0.6674, l_ankle_pitch: 0.5358, l_ankle_roll: -0.231, r_hip_yaw: -0.164, r_hip_roll: -0.1438, r_hip_pitch: 0.5816, r_knee: 0.6507, r_ankle_pitch: 0.1277,
    r_ankle_roll: 0.1884}
- beat: 5.25
  pose: {head_pan: -0.0169, head_tilt: 0.0111, l_shoulder_pitch: 0.1973, l_shoulder_roll: 0.2431, l_elbow: 0.7759, r_shoulder_pitch: 0.1802, r_shoulder_roll: -0.419, r_elbow: 1.2293, l_hip_yaw: -0.1516,
    l_hip_roll: 0.2846, l_hip_pitch: 0.2009, l_knee: 0.6693, l_ankle_pitch: 0.5323, l_ankle_roll: -0.2346, r_hip_yaw: -0.1779, r_hip_roll: -0.1347, r_hip_pitch: 0.5822, r_knee: 0.6466, r_ankle_pitch: 0.1264,
    r_ankle_roll: 0.1854}
- beat: 5.375
  pose: {head_pan: -0.0091, head_tilt: 0.0162, l_shoulder_pitch: 0.1991, l_shoulder_roll: 0.238, l_elbow: 0.7975, r_shoulder_pitch: 0.1799, r_shoulder_roll: -0.4167, r_elbow: 1.2341, l_hip_yaw: -0.1696,
    l_hip_roll: 0.3, l_hip_pitch: 0.2157, l_knee: 0.672, l_ankle_pitch: 0.5269, l_ankle_roll: -0.2403, r_hip_yaw: -0.1986, r_hip_roll: -0.1202, r_hip_pitch: 0.5841, r_knee: 0.6399, r_ankle_pitch: 0.1238,
    r_ankle_roll: 0.1808}
- beat: 5.5
  pose: {head_pan: -0.0014, head_tilt: 0.016, l_shoulder_pitch: 0.2047, l_shoulder_roll: 0.2302, l_elbow: 0.8184, r_shoulder_pitch: 0.1708, r_shoulder_roll: -0.412, r_elbow: 1.2429, l_hip_yaw: -0.1827,
    l_hip_roll: 0.3134, l_hip_pitch: 0.2319, l_knee: 0.6742, l_ankle_pitch: 0.5212, l_ankle_roll: -0.2452, r_hip_yaw: -0.2152, r_hip_roll: -0.1075, r_hip_pitch: 0.5887, r_knee: 0.6326, r_ankle_pitch: 0.1194,
    r_ankle_roll: 0.1769}
- beat: 5.625
  pose: {head_pan: 0.0024, head_tilt: 0.0128, l_shoulder_pitch: 0.2077, l_shoulder_roll: 0.2253, l_elbow: 0.8292, r_shoulder_pitch: 0.1696, r_shoulder_roll: -0.4048, r_elbow: 1.2475, l_hip_yaw: -0.1766,
    l_hip_roll: 0.3215, l_hip_pitch: 0.2445, l_knee: 0.6768, l_ankle_pitch: 0.5193, l_ankle_roll: -0.248, r_hip_yaw: -0.2124, r_hip_roll: -0.0989, r_hip_pitch: 0.5963, r_knee: 0.6246, r_ankle_pitch: 0.1113,
    r_ankle_roll: 0.1739}
- beat: 5.75
  pose: {head_pan: 0.0029, head_tilt: 0.0084, l_shoulder_pitch: 0.2022, l_shoulder_roll: 0.2226, l_elbow: 0.8291, r_shoulder_pitch: 0.1646, r_shoulder_roll: -0.3955, r_elbow: 1.2472, l_hip_yaw: -0.16, l_hip_roll: 0.3247,
    l_hip_pitch: 0.2461, l_knee: 0.679, l_ankle_pitch: 0.5225, l_ankle_roll: -0.2489, r_hip_yaw: -0.1968, r_hip_roll: -0.0949, r_hip_pitch: 0.5999, r_knee: 0.6206, r_ankle_pitch: 0.1059, r_ankle_roll: 0.1723}
- beat: 5.875
  pose: {head_pan: 0.0027, head_tilt: 0.0049, l_shoulder_pitch: 0.1932, l_shoulder_roll: 0.2215, l_elbow: 0.8273, r_shoulder_pitch: 0.1576, r_shoulder_roll: -0.389, r_elbow: 1.246, l_hip_yaw: -0.1437, l_hip_roll: 0.324,
    l_hip_pitch: 0.2428, l_knee: 0.6802, l_ankle_pitch: 0.5266, l_ankle_roll: -0.2484, r_hip_yaw: -0.1803, r_hip_roll: -0.0949, r_hip_pitch: 0.6014, r_knee: 0.6194, r_ankle_pitch: 0.103, r_ankle_roll: 0.172}
- beat: 6
  pose: {head_pan: 0.0026, head_tilt: 0.0027, l_shoulder_pitch: 0.1865, l_shoulder_roll: 0.2213, l_elbow: 0.826, r_shoulder_pitch: 0.1531, r_shoulder_roll: -0.3853, r_elbow: 1.2452, l_hip_yaw: -0.1318,
    l_hip_roll: 0.3227, l_hip_pitch: 0.2401, l_knee: 0.6808, l_ankle_pitch: 0.5296, l_ankle_roll: -0.2478, r_hip_yaw: -0.1682, r_hip_roll: -0.0957, r_hip_pitch: 0.6024, r_knee: 0.6188, r_ankle_pitch: 0.1011,
    r_ankle_roll: 0.1722}
- beat: 6.125
  pose: {head_pan: 0.0023, head_tilt: 0.0005, l_shoulder_pitch: 0.1791, l_shoulder_roll: 0.2217, l_elbow: 0.8245, r_shoulder_pitch: 0.1488, r_shoulder_roll: -0.382, r_elbow: 1.2448, l_hip_yaw: -0.1176,
    l_hip_roll: 0.3205, l_hip_pitch: 0.237, l_knee: 0.6814, l_ankle_pitch: 0.533, l_ankle_roll: -0.2469, r_hip_yaw: -0.1538, r_hip_roll: -0.0974, r_hip_pitch: 0.604, r_knee: 0.618, r_ankle_pitch: 0.0986,
    r_ankle_roll: 0.1725}
- beat: 6.25
  pose: {head_pan: 0.0015, head_tilt: -0.003, l_shoulder_pitch: 0.1669, l_shoulder_roll: 0.2233, l_elbow: 0.8214, r_shoulder_pitch: 0.1438, r_shoulder_roll: -0.3779, r_elbow: 1.2457, l_hip_yaw: -0.0894,
    l_hip_roll: 0.3152, l_hip_pitch: 0.2317, l_knee: 0.6823, l_ankle_pitch: 0.5392, l_ankle_roll: -0.2448, r_hip_yaw: -0.1256, r_hip_roll: -0.1017, r_hip_pitch: 0.6079, r_knee: 0.6165, r_ankle_pitch: 0.0933,
    r_ankle_roll: 0.1737}
- beat: 6.375
  pose: {head_pan: -0.0012, head_tilt: -0.0073, l_shoulder_pitch: 0.1528, l_shoulder_roll: 0.2281, l_elbow: 0.8138, r_shoulder_pitch: 0.1423, r_shoulder_roll: -0.3789, r_elbow: 1.2531, l_hip_yaw: -0.0367,
    l_hip_roll: 0.3019, l_hip_pitch: 0.2228, l_knee: 0.6832, l_ankle_pitch: 0.5496, l_ankle_roll: -0.2398, r_hip_yaw: -0.0731, r_hip_roll: -0.114, r_hip_pitch: 0.6168, r_knee: 0.6136, r_ankle_pitch: 0.0826,
    r_ankle_roll: 0.1776}
- beat: 6.5
  pose: {head_pan: -0.0088, head_tilt: -0.0112, l_shoulder_pitch: 0.1466, l_shoulder_roll: 0.2356, l_elbow: 0.8025, r_shoulder_pitch: 0.1448, r_shoulder_roll: -0.3904, r_elbow: 1.2668, l_hip_yaw: 0.0318,
    l_hip_roll: 0.2819, l_hip_pitch: 0.2086, l_knee: 0.6831, l_ankle_pitch: 0.5629, l_ankle_roll: -0.2329, r_hip_yaw: -0.0043, r_hip_roll: -0.1342, r_hip_pitch: 0.6278, r_knee: 0.6117, r_ankle_pitch: 0.0696,
    r_ankle_roll: 0.1847}
- beat: 6.625
  pose: {head_pan: -0.0192, head_tilt: -0.0131, l_shoulder_pitch: 0.1456, l_shoulder_roll: 0.2432, l_elbow: 0.8065, r_shoulder_pitch: 0.148, r_shoulder_roll: -0.4032, r_elbow: 1.2756, l_hip_yaw: 0.0941,
    l_hip_roll: 0.2629, l_hip_pitch: 0.1937, l_knee: 0.6821, l_ankle_pitch: 0.5749, l_ankle_roll: -0.2268, r_hip_yaw: 0.0584, r_hip_roll: -0.1549, r_hip_pitch: 0.6372, r_knee: 0.6112, r_ankle_pitch: 0.0585,
    r_ankle_roll: 0.1925}
- beat: 6.75
  pose: {head_pan: -0.0259, head_tilt: -0.0129, l_shoulder_pitch: 0.147, l_shoulder_roll: 0.2467, l_elbow: 0.8212, r_shoulder_pitch: 0.1495, r_shoulder_roll: -0.4089, r_elbow: 1.2793, l_hip_yaw: 0.1349,
    l_hip_roll: 0.2477, l_hip_pitch: 0.1853, l_knee: 0.6809, l_ankle_pitch: 0.5819, l_ankle_roll: -0.222, r_hip_yaw: 0.0991, r_hip_roll: -0.172, r_hip_pitch: 0.6448, r_knee: 0.6103, r_ankle_pitch: 0.0505,
    r_ankle_roll: 0.1991}
- beat: 6.875
  pose: {head_pan: -0.029, head_tilt: -0.0122, l_shoulder_pitch: 0.1492, l_shoulder_roll: 0.2471, l_elbow: 0.8324, r_shoulder_pitch: 0.148, r_shoulder_roll: -0.4092, r_elbow: 1.2812, l_hip_yaw: 0.1547,
    l_hip_roll: 0.2382, l_hip_pitch: 0.1822, l_knee: 0.68, l_ankle_pitch: 0.5848, l_ankle_roll: -0.2191, r_hip_yaw: 0.1185, r_hip_roll: -0.1826, r_hip_pitch: 0.6494, r_knee: 0.6096, r_ankle_pitch: 0.0461,
    r_ankle_roll: 0.2032}
- beat: 7
  pose: {head_pan: -0.0305, head_tilt: -0.0116, l_shoulder_pitch: 0.1508, l_shoulder_roll: 0.2468, l_elbow: 0.8389, r_shoulder_pitch: 0.1462, r_shoulder_roll: -0.4083, r_elbow: 1.2824, l_hip_yaw: 0.1645,
    l_hip_roll: 0.2327, l_hip_pitch: 0.1809, l_knee: 0.6795, l_ankle_pitch: 0.5861, l_ankle_roll: -0.2173, r_hip_yaw: 0.128, r_hip_roll: -0.1887, r_hip_pitch: 0.652, r_knee: 0.6092, r_ankle_pitch: 0.0438,
    r_ankle_roll: 0.2055}
- beat: 7.125
  pose: {head_pan: -0.0317, head_tilt: -0.0111, l_shoulder_pitch: 0.1525, l_shoulder_roll: 0.246, l_elbow: 0.8449, r_shoulder_pitch: 0.1438, r_shoulder_roll: -0.4067, r_elbow: 1.284, l_hip_yaw: 0.1723,
    l_hip_roll: 0.2271, l_hip_pitch: 0.1799, l_knee: 0.6788, l_ankle_pitch: 0.5869, l_ankle_roll: -0.2156, r_hip_yaw: 0.1355, r_hip_roll: -0.1948, r_hip_pitch: 0.6544, r_knee: 0.609, r_ankle_pitch: 0.042,
    r_ankle_roll: 0.2078}
- beat: 7.25
  pose: {head_pan: -0.0334, head_tilt: -0.0108, l_shoulder_pitch: 0.1552, l_shoulder_roll: 0.2441, l_elbow: 0.8536, r_shoulder_pitch: 0.1396, r_shoulder_roll: -0.4036, r_elbow: 1.2869, l_hip_yaw: 0.1828,
    l_hip_roll: 0.2174, l_hip_pitch: 0.1779, l_knee: 0.6773, l_ankle_pitch: 0.5878, l_ankle_roll: -0.2124, r_hip_yaw: 0.1457, r_hip_roll: -0.2051, r_hip_pitch: 0.6578, r_knee: 0.6094, r_ankle_pitch: 0.0398,
    r_ankle_roll: 0.2117}
- beat: 7.375
  pose: {head_pan: -0.0351, head_tilt: -0.0133, l_shoulder_pitch: 0.1571, l_shoulder_roll: 0.2401, l_elbow: 0.8612, r_shoulder_pitch: 0.1339, r_shoulder_roll: -0.3978, r_elbow: 1.2903, l_hip_yaw: 0.1925,
    l_hip_roll: 0.2027, l_hip_pitch: 0.1689, l_knee: 0.6723, l_ankle_pitch: 0.5886, l_ankle_roll: -0.2076, r_hip_yaw: 0.1566, r_hip_roll: -0.2209, r_hip_pitch: 0.659, r_knee: 0.6154, r_ankle_pitch: 0.042,
    r_ankle_roll: 0.2174}
- beat: 7.5
  pose: {head_pan: -0.0366, head_tilt: -0.0211, l_shoulder_pitch: 0.1503, l_shoulder_roll: 0.2346, l_elbow: 0.8596, r_shoulder_pitch: 0.1206, r_shoulder_roll: -0.387, r_elbow: 1.2925, l_hip_yaw: 0.1906,
    l_hip_roll: 0.1914, l_hip_pitch: 0.1389, l_knee: 0.6601, l_ankle_pitch: 0.5905, l_ankle_roll: -0.2038, r_hip_yaw: 0.1612, r_hip_roll: -0.2332, r_hip_pitch: 0.6481, r_knee: 0.6384, r_ankle_pitch: 0.0601,
    r_ankle_roll: 0.2218}
- beat: 7.625
  pose: {head_pan: -0.0373, head_tilt: -0.0276, l_shoulder_pitch: 0.1421, l_shoulder_roll: 0.2262, l_elbow: 0.8467, r_shoulder_pitch: 0.0974, r_shoulder_roll: -0.3715, r_elbow: 1.294, l_hip_yaw: 0.1615,
    l_hip_roll: 0.1877, l_hip_pitch: 0.1069, l_knee: 0.6475, l_ankle_pitch: 0.5896, l_ankle_roll: -0.2022, r_hip_yaw: 0.1408, r_hip_roll: -0.2362, r_hip_pitch: 0.6287, r_knee: 0.6675, r_ankle_pitch: 0.0883,
    r_ankle_roll: 0.2222}
- beat: 7.75
  pose: {head_pan: -0.0376, head_tilt: -0.0298, l_shoulder_pitch: 0.1439, l_shoulder_roll: 0.2162, l_elbow: 0.8338, r_shoulder_pitch: 0.086, r_shoulder_roll: -0.3589, r_elbow: 1.2926, l_hip_yaw: 0.1159,
    l_hip_roll: 0.1859, l_hip_pitch: 0.1029, l_knee: 0.6435, l_ankle_pitch: 0.5827, l_ankle_roll: -0.2009, r_hip_yaw: 0.0981, r_hip_roll: -0.2356, r_hip_pitch: 0.6167, r_knee: 0.6791, r_ankle_pitch: 0.105,
    r_ankle_roll: 0.221}
- beat: 7.875
  pose: {head_pan: -0.0378, head_tilt: -0.0306, l_shoulder_pitch: 0.148, l_shoulder_roll: 0.2109, l_elbow: 0.8292, r_shoulder_pitch: 0.0842, r_shoulder_roll: -0.3548, r_elbow: 1.2934, l_hip_yaw: 0.0788,
    l_hip_roll: 0.1865, l_hip_pitch: 0.1105, l_knee: 0.6437, l_ankle_pitch: 0.5756, l_ankle_roll: -0.2005, r_hip_yaw: 0.061, r_hip_roll: -0.2333, r_hip_pitch: 0.6114, r_knee: 0.6804, r_ankle_pitch: 0.112,
    r_ankle_roll: 0.2196}
- beat: 8
  pose: {head_pan: -0.0378, head_tilt: -0.0313, l_shoulder_pitch: 0.1505, l_shoulder_roll: 0.2088, l_elbow: 0.8299, r_shoulder_pitch: 0.0862, r_shoulder_roll: -0.3562, r_elbow: 1.2948, l_hip_yaw: 0.0548,
    l_hip_roll: 0.1876, l_hip_pitch: 0.1182, l_knee: 0.6446, l_ankle_pitch: 0.5706, l_ankle_roll: -0.2006, r_hip_yaw: 0.0363, r_hip_roll: -0.2312, r_hip_pitch: 0.609, r_knee: 0.6792, r_ankle_pitch: 0.1148,
    r_ankle_roll: 0.2186}
- beat: 8.125
  pose: {head_pan: -0.0376, head_tilt: -0.032, l_shoulder_pitch: 0.1526, l_shoulder_roll: 0.2072, l_elbow: 0.8325, r_shoulder_pitch: 0.0899, r_shoulder_roll: -0.3598, r_elbow: 1.296, l_hip_yaw: 0.0309,
    l_hip_roll: 0.189, l_hip_pitch: 0.1267, l_knee: 0.6457, l_ankle_pitch: 0.5654, l_ankle_roll: -0.2008, r_hip_yaw: 0.0116, r_hip_roll: -0.2289, r_hip_pitch: 0.6072, r_knee: 0.6774, r_ankle_pitch: 0.117,
    r_ankle_roll: 0.2176}
- beat: 8.25
  pose: {head_pan: -0.0369, head_tilt: -0.0334, l_shoulder_pitch: 0.1548, l_shoulder_roll: 0.2056, l_elbow: 0.8413, r_shoulder_pitch: 0.1005, r_shoulder_roll: -0.3716, r_elbow: 1.2976, l_hip_yaw: -0.0082,
    l_hip_roll: 0.192, l_hip_pitch: 0.1429, l_knee: 0.6478, l_ankle_pitch: 0.5563, l_ankle_roll: -0.2014, r_hip_yaw: -0.0295, r_hip_roll: -0.2249, r_hip_pitch: 0.6054, r_knee: 0.6729, r_ankle_pitch: 0.1193,
    r_ankle_roll: 0.2161}
- beat: 8.375
  pose: {head_pan: -0.0349, head_tilt: -0.0355, l_shoulder_pitch: 0.1555, l_shoulder_roll: 0.2046, l_elbow: 0.8593, r_shoulder_pitch: 0.1229, r_shoulder_roll: -0.3969, r_elbow: 1.2966, l_hip_yaw: -0.0622,
    l_hip_roll: 0.1992, l_hip_pitch: 0.1707, l_knee: 0.6514, l_ankle_pitch: 0.5422, l_ankle_roll: -0.2035, r_hip_yaw: -0.0877, r_hip_roll: -0.2171, r_hip_pitch: 0.6059, r_knee: 0.6637, r_ankle_pitch: 0.1195,
    r_ankle_roll: 0.2136}
- beat: 8.5
  pose: {head_pan: -0.0332, head_tilt: -0.0375, l_shoulder_pitch: 0.1551, l_shoulder_roll: 0.2033, l_elbow: 0.8744, r_shoulder_pitch: 0.1437, r_shoulder_roll: -0.4168, r_elbow: 1.2915, l_hip_yaw: -0.1144,
    l_hip_roll: 0.2154, l_hip_pitch: 0.203, l_knee: 0.6555, l_ankle_pitch: 0.5273, l_ankle_roll: -0.2092, r_hip_yaw: -0.1453, r_hip_roll: -0.2013, r_hip_pitch: 0.6091, r_knee: 0.6515, r_ankle_pitch: 0.1169,
    r_ankle_roll: 0.2086}
- beat: 8.625
  pose: {head_pan: -0.0314, head_tilt: -0.0385, l_shoulder_pitch: 0.1513, l_shoulder_roll: 0.1988, l_elbow: 0.8822, r_shoulder_pitch: 0.1478, r_shoulder_roll: -0.412, r_elbow: 1.2872, l_hip_yaw: -0.1507,
    l_hip_roll: 0.2338, l_hip_pitch: 0.226, l_knee: 0.6579, l_ankle_pitch: 0.5166, l_ankle_roll: -0.216, r_hip_yaw: -0.1857, r_hip_roll: -0.1838, r_hip_pitch: 0.6116, r_knee: 0.6431, r_ankle_pitch: 0.1153,
    r_ankle_roll: 0.2031}
- beat: 8.75
  pose: {head_pan: -0.0289, head_tilt: -0.038, l_shoulder_pitch: 0.1458, l_shoulder_roll: 0.1956, l_elbow: 0.8891, r_shoulder_pitch: 0.1464, r_shoulder_roll: -0.3985, r_elbow: 1.2865, l_hip_yaw: -0.17,
    l_hip_roll: 0.2458, l_hip_pitch: 0.2377, l_knee: 0.6586, l_ankle_pitch: 0.5109, l_ankle_roll: -0.2206, r_hip_yaw: -0.2072, r_hip_roll: -0.1726, r_hip_pitch: 0.6129, r_knee: 0.6393, r_ankle_pitch: 0.1151,
    r_ankle_roll: 0.1994}
- beat: 8.875
  pose: {head_pan: -0.0273, head_tilt: -0.0376, l_shoulder_pitch: 0.1441, l_shoulder_roll: 0.1962, l_elbow: 0.8921, r_shoulder_pitch: 0.1469, r_shoulder_roll: -0.3888, r_elbow: 1.2863, l_hip_yaw: -0.1791,
    l_hip_roll: 0.254, l_hip_pitch: 0.2426, l_knee: 0.6592, l_ankle_pitch: 0.5086, l_ankle_roll: -0.2238, r_hip_yaw: -0.2171, r_hip_roll: -0.1649, r_hip_pitch: 0.6127, r_knee: 0.6376, r_ankle_pitch: 0.1153,
    r_ankle_roll: 0.1968}
- beat: 9
  pose: {head_pan: -0.0265, head_tilt: -0.0375, l_shoulder_pitch: 0.1442, l_shoulder_roll: 0.1979, l_elbow: 0.8927, r_shoulder_pitch: 0.1474, r_shoulder_roll: -0.3826, r_elbow: 1.2859, l_hip_yaw: -0.1836,
    l_hip_roll: 0.2598, l_hip_pitch: 0.2441, l_knee: 0.6599, l_ankle_pitch: 0.508, l_ankle_roll: -0.2261, r_hip_yaw: -0.2217, r_hip_roll: -0.1595, r_hip_pitch: 0.6115, r_knee: 0.637, r_ankle_pitch: 0.1158,
    r_ankle_roll: 0.1949}
- beat: 9.125
  pose: {head_pan: -0.0258, head_tilt: -0.0376, l_shoulder_pitch: 0.1447, l_shoulder_roll: 0.2001, l_elbow: 0.8927, r_shoulder_pitch: 0.1476, r_shoulder_roll: -0.3762, r_elbow: 1.2853, l_hip_yaw: -0.1877,
    l_hip_roll: 0.266, l_hip_pitch: 0.2447, l_knee: 0.6607, l_ankle_pitch: 0.5079, l_ankle_roll: -0.2285, r_hip_yaw: -0.2257, r_hip_roll: -0.1536, r_hip_pitch: 0.6097, r_knee: 0.6366, r_ankle_pitch: 0.1167,
    r_ankle_roll: 0.1928}
- beat: 9.25
  pose: {head_pan: -0.0249, head_tilt: -0.0383, l_shoulder_pitch: 0.1452, l_shoulder_roll: 0.2047, l_elbow: 0.892, r_shoulder_pitch: 0.1468, r_shoulder_roll: -0.3645, r_elbow: 1.2831, l_hip_yaw: -0.1922,
    l_hip_roll: 0.2772, l_hip_pitch: 0.2426, l_knee: 0.6623, l_ankle_pitch: 0.5092, l_ankle_roll: -0.2327, r_hip_yaw: -0.2292, r_hip_roll: -0.143, r_hip_pitch: 0.6049, r_knee: 0.6369, r_ankle_pitch: 0.119,
    r_ankle_roll: 0.189}
- beat: 9.375
  pose: {head_pan: -0.0233, head_tilt: -0.0396, l_shoulder_pitch: 0.1416, l_shoulder_roll: 0.2123, l_elbow: 0.8918, r_shoulder_pitch: 0.1448, r_shoulder_roll: -0.3443, r_elbow: 1.2785, l_hip_yaw: -0.1879,
    l_hip_roll: 0.2934, l_hip_pitch: 0.2357, l_knee: 0.6657, l_ankle_pitch: 0.5146, l_ankle_roll: -0.2388, r_hip_yaw: -0.2228, r_hip_roll: -0.1271, r_hip_pitch: 0.5975, r_knee: 0.6371, r_ankle_pitch: 0.1211,
    r_ankle_roll: 0.1831}
- beat: 9.5
  pose: {head_pan: -0.0206, head_tilt: -0.0406, l_shoulder_pitch: 0.1342, l_shoulder_roll: 0.2212, l_elbow: 0.8864, r_shoulder_pitch: 0.1447, r_shoulder_roll: -0.3214, r_elbow: 1.2769, l_hip_yaw: -0.1517,
    l_hip_roll: 0.306, l_hip_pitch: 0.2311, l_knee: 0.6712, l_ankle_pitch: 0.5244, l_ankle_roll: -0.2431, r_hip_yaw: -0.1863, r_hip_roll: -0.113, r_hip_pitch: 0.5992, r_knee: 0.6311, r_ankle_pitch: 0.1129,
    r_ankle_roll: 0.1773}
- beat: 9.625
  pose: {head_pan: -0.0164, head_tilt: -0.0419, l_shoulder_pitch: 0.1297, l_shoulder_roll: 0.2265, l_elbow: 0.8767, r_shoulder_pitch: 0.1428, r_shoulder_roll: -0.3152, r_elbow: 1.2825, l_hip_yaw: -0.0917,
    l_hip_roll: 0.302, l_hip_pitch: 0.2279, l_knee: 0.6756, l_ankle_pitch: 0.536, l_ankle_roll: -0.2411, r_hip_yaw: -0.1278, r_hip_roll: -0.1146, r_hip_pitch: 0.6106, r_knee: 0.6227, r_ankle_pitch: 0.0969,
    r_ankle_roll: 0.177}
- beat: 9.75
  pose: {head_pan: -0.0147, head_tilt: -0.0427, l_shoulder_pitch: 0.1286, l_shoulder_roll: 0.2273, l_elbow: 0.8744, r_shoulder_pitch: 0.1325, r_shoulder_roll: -0.3234, r_elbow: 1.2904, l_hip_yaw: -0.0425,
    l_hip_roll: 0.2921, l_hip_pitch: 0.2221, l_knee: 0.6778, l_ankle_pitch: 0.5456, l_ankle_roll: -0.2372, r_hip_yaw: -0.0791, r_hip_roll: -0.1235, r_hip_pitch: 0.6194, r_knee: 0.6181, r_ankle_pitch: 0.0854,
    r_ankle_roll: 0.1799}
- beat: 9.875
  pose: {head_pan: -0.0148, head_tilt: -0.0423, l_shoulder_pitch: 0.1296, l_shoulder_roll: 0.227, l_elbow: 0.877, r_shoulder_pitch: 0.1215, r_shoulder_roll: -0.3318, r_elbow: 1.2963, l_hip_yaw: -0.0153,
    l_hip_roll: 0.2855, l_hip_pitch: 0.2169, l_knee: 0.6786, l_ankle_pitch: 0.5513, l_ankle_roll: -0.2347, r_hip_yaw: -0.0518, r_hip_roll: -0.1298, r_hip_pitch: 0.6234, r_knee: 0.6166, r_ankle_pitch: 0.08,
    r_ankle_roll: 0.1822}
- beat: 10
  pose: {head_pan: -0.0152, head_tilt: -0.0418, l_shoulder_pitch: 0.131, l_shoulder_roll: 0.2268, l_elbow: 0.8796, r_shoulder_pitch: 0.1146, r_shoulder_roll: -0.3372, r_elbow: 1.2997, l_hip_yaw: -0.001,
    l_hip_roll: 0.2817, l_hip_pitch: 0.2137, l_knee: 0.6788, l_ankle_pitch: 0.5544, l_ankle_roll: -0.2333, r_hip_yaw: -0.0374, r_hip_roll: -0.1336, r_hip_pitch: 0.6253, r_knee: 0.6162, r_ankle_pitch: 0.0774,
    r_ankle_roll: 0.1835}
- beat: 10.125
  pose: {head_pan: -0.0156, head_tilt: -0.041, l_shoulder_pitch: 0.1331, l_shoulder_roll: 0.2267, l_elbow: 0.8829, r_shoulder_pitch: 0.1077, r_shoulder_roll: -0.3424, r_elbow: 1.3028, l_hip_yaw: 0.0118,
    l_hip_roll: 0.278, l_hip_pitch: 0.2104, l_knee: 0.6788, l_ankle_pitch: 0.5571, l_ankle_roll: -0.2319, r_hip_yaw: -0.0244, r_hip_roll: -0.1373, r_hip_pitch: 0.6269, r_knee: 0.616, r_ankle_pitch: 0.0752,
    r_ankle_roll: 0.185}
- beat: 10.25
  pose: {head_pan: -0.0163, head_tilt: -0.0391, l_shoulder_pitch: 0.1387, l_shoulder_roll: 0.2264, l_elbow: 0.8886, r_shoulder_pitch: 0.0976, r_shoulder_roll: -0.3499, r_elbow: 1.3069, l_hip_yaw: 0.0298,
    l_hip_roll: 0.2717, l_hip_pitch: 0.2055, l_knee: 0.6785, l_ankle_pitch: 0.5608, l_ankle_roll: -0.2296, r_hip_yaw: -0.0061, r_hip_roll: -0.1438, r_hip_pitch: 0.6292, r_knee: 0.6162, r_ankle_pitch: 0.0724,
    r_ankle_roll: 0.1874}
- beat: 10.375
  pose: {head_pan: -0.0165, head_tilt: -0.0354, l_shoulder_pitch: 0.15, l_shoulder_roll: 0.225, l_elbow: 0.8949, r_shoulder_pitch: 0.0869, r_shoulder_roll: -0.3562, r_elbow: 1.3095, l_hip_yaw: 0.0505, l_hip_roll: 0.2616,
    l_hip_pitch: 0.1989, l_knee: 0.6772, l_ankle_pitch: 0.5647, l_ankle_roll: -0.2261, r_hip_yaw: 0.0151, r_hip_roll: -0.1543, r_hip_pitch: 0.6322, r_knee: 0.6173, r_ankle_pitch: 0.0695, r_ankle_roll: 0.1913}
- beat: 10.5
  pose: {head_pan: -0.0156, head_tilt: -0.0317, l_shoulder_pitch: 0.1596, l_shoulder_roll: 0.2218, l_elbow: 0.8983, r_shoulder_pitch: 0.0849, r_shoulder_roll: -0.3561, r_elbow: 1.3084, l_hip_yaw: 0.0687,
    l_hip_roll: 0.248, l_hip_pitch: 0.188, l_knee: 0.6738, l_ankle_pitch: 0.5682, l_ankle_roll: -0.2215, r_hip_yaw: 0.0348, r_hip_roll: -0.1685, r_hip_pitch: 0.6336, r_knee: 0.6222, r_ankle_pitch: 0.0697,
    r_ankle_roll: 0.1964}
- beat: 10.625
  pose: {head_pan: -0.0154, head_tilt: -0.032, l_shoulder_pitch: 0.1553, l_shoulder_roll: 0.2156, l_elbow: 0.8973, r_shoulder_pitch: 0.0946, r_shoulder_roll: -0.3501, r_elbow: 1.3029, l_hip_yaw: 0.0818,
    l_hip_roll: 0.233, l_hip_pitch: 0.1666, l_knee: 0.6669, l_ankle_pitch: 0.5723, l_ankle_roll: -0.2164, r_hip_yaw: 0.052, r_hip_roll: -0.1846, r_hip_pitch: 0.629, r_knee: 0.6353, r_ankle_pitch: 0.0775,
    r_ankle_roll: 0.2022}
- beat: 10.75
  pose: {head_pan: -0.0156, head_tilt: -0.0349, l_shoulder_pitch: 0.1436, l_shoulder_roll: 0.2088, l_elbow: 0.8921, r_shoulder_pitch: 0.0993, r_shoulder_roll: -0.3403, r_elbow: 1.2972, l_hip_yaw: 0.0856,
    l_hip_roll: 0.222, l_hip_pitch: 0.1435, l_knee: 0.6594, l_ankle_pitch: 0.5756, l_ankle_roll: -0.2127, r_hip_yaw: 0.0608, r_hip_roll: -0.1964, r_hip_pitch: 0.621, r_knee: 0.6511, r_ankle_pitch: 0.0895,
    r_ankle_roll: 0.2064}
- beat: 10.875
  pose: {head_pan: -0.0149, head_tilt: -0.037, l_shoulder_pitch: 0.1372, l_shoulder_roll: 0.2041, l_elbow: 0.8862, r_shoulder_pitch: 0.0962, r_shoulder_roll: -0.3319, r_elbow: 1.2952, l_hip_yaw: 0.0809,
    l_hip_roll: 0.2165, l_hip_pitch: 0.1314, l_knee: 0.655, l_ankle_pitch: 0.5763, l_ankle_roll: -0.2109, r_hip_yaw: 0.059, r_hip_roll: -0.2022, r_hip_pitch: 0.6153, r_knee: 0.6608, r_ankle_pitch: 0.098,
    r_ankle_roll: 0.2084}
- beat: 11
  pose: {head_pan: -0.0141, head_tilt: -0.0382, l_shoulder_pitch: 0.1347, l_shoulder_roll: 0.2014, l_elbow: 0.8823, r_shoulder_pitch: 0.0927, r_shoulder_roll: -0.3266, r_elbow: 1.2947, l_hip_yaw: 0.0756,
    l_hip_roll: 0.2138, l_hip_pitch: 0.1262, l_knee: 0.6529, l_ankle_pitch: 0.5761, l_ankle_roll: -0.2099, r_hip_yaw: 0.0551, r_hip_roll: -0.2049, r_hip_pitch: 0.6122, r_knee: 0.6657, r_ankle_pitch: 0.1028,
    r_ankle_roll: 0.2092}
- beat: 11.125
  pose: {head_pan: -0.0125, head_tilt: -0.0393, l_shoulder_pitch: 0.134, l_shoulder_roll: 0.1988, l_elbow: 0.8795, r_shoulder_pitch: 0.0877, r_shoulder_roll: -0.3216, r_elbow: 1.2953, l_hip_yaw: 0.0666,
    l_hip_roll: 0.2122, l_hip_pitch: 0.1241, l_knee: 0.6515, l_ankle_pitch: 0.5748, l_ankle_roll: -0.2094, r_hip_yaw: 0.0468, r_hip_roll: -0.2063, r_hip_pitch: 0.6094, r_knee: 0.669, r_ankle_pitch: 0.1069,
    r_ankle_roll: 0.2095}
- beat: 11.25
  pose: {head_pan: -0.0087, head_tilt: -0.0412, l_shoulder_pitch: 0.1346, l_shoulder_roll: 0.1952, l_elbow: 0.8779, r_shoulder_pitch: 0.0791, r_shoulder_roll: -0.3146, r_elbow: 1.2973, l_hip_yaw: 0.0474,
    l_hip_roll: 0.2111, l_hip_pitch: 0.1243, l_knee: 0.6501, l_ankle_pitch: 0.5716, l_ankle_roll: -0.2089, r_hip_yaw: 0.0284, r_hip_roll: -0.2069, r_hip_pitch: 0.6053, r_knee: 0.6725, r_ankle_pitch: 0.1129,
    r_ankle_roll: 0.2095}
- beat: 11.375
  pose: {head_pan: 0.0002, head_tilt: -0.0447, l_shoulder_pitch: 0.1387, l_shoulder_roll: 0.1936, l_elbow: 0.8869, r_shoulder_pitch: 0.0714, r_shoulder_roll: -0.3127, r_elbow: 1.3017, l_hip_yaw: 0.0096,
    l_hip_roll: 0.2139, l_hip_pitch: 0.1337, l_knee: 0.6507, l_ankle_pitch: 0.5641, l_ankle_roll: -0.2096, r_hip_yaw: -0.0099, r_hip_roll: -0.2032, r_hip_pitch: 0.6005, r_knee: 0.6725, r_ankle_pitch: 0.119,
    r_ankle_roll: 0.2078}
- beat: 11.5
  pose: {head_pan: 0.0133, head_tilt: -0.0497, l_shoulder_pitch: 0.143, l_shoulder_roll: 0.1973, l_elbow: 0.9072, r_shoulder_pitch: 0.0772, r_shoulder_roll: -0.3281, r_elbow: 1.3013, l_hip_yaw: -0.0325,
    l_hip_roll: 0.2207, l_hip_pitch: 0.1514, l_knee: 0.6536, l_ankle_pitch: 0.5546, l_ankle_roll: -0.2117, r_hip_yaw: -0.0541, r_hip_roll: -0.1956, r_hip_pitch: 0.5979, r_knee: 0.6671, r_ankle_pitch: 0.1213,
    r_ankle_roll: 0.2051}
- beat: 11.625
  pose: {head_pan: 0.0237, head_tilt: -0.0525, l_shoulder_pitch: 0.1441, l_shoulder_roll: 0.2035, l_elbow: 0.916, r_shoulder_pitch: 0.0912, r_shoulder_roll: -0.351, r_elbow: 1.2959, l_hip_yaw: -0.0521,
    l_hip_roll: 0.2297, l_hip_pitch: 0.1657, l_knee: 0.6574, l_ankle_pitch: 0.5497, l_ankle_roll: -0.2146, r_hip_yaw: -0.076, r_hip_roll: -0.1863, r_hip_pitch: 0.5986, r_knee: 0.6598, r_ankle_pitch: 0.1187,
    r_ankle_roll: 0.2021}
- beat: 11.75
  pose: {head_pan: 0.0278, head_tilt: -0.0518, l_shoulder_pitch: 0.1443, l_shoulder_roll: 0.2075, l_elbow: 0.9089, r_shoulder_pitch: 0.0975, r_shoulder_roll: -0.3632, r_elbow: 1.2934, l_hip_yaw: -0.0508,
    l_hip_roll: 0.2391, l_hip_pitch: 0.1713, l_knee: 0.6607, l_ankle_pitch: 0.5501, l_ankle_roll: -0.2177, r_hip_yaw: -0.0758, r_hip_roll: -0.1769, r_hip_pitch: 0.5996, r_knee: 0.6545, r_ankle_pitch: 0.1148,
    r_ankle_roll: 0.199}
- beat: 11.875
  pose: {head_pan: 0.0284, head_tilt: -0.0503, l_shoulder_pitch: 0.1427, l_shoulder_roll: 0.2091, l_elbow: 0.9013, r_shoulder_pitch: 0.0978, r_shoulder_roll: -0.3668, r_elbow: 1.2934, l_hip_yaw: -0.0419,
    l_hip_roll: 0.2448, l_hip_pitch: 0.1713, l_knee: 0.6625, l_ankle_pitch: 0.5525, l_ankle_roll: -0.2197, r_hip_yaw: -0.0671, r_hip_roll: -0.1712, r_hip_pitch: 0.6003, r_knee: 0.6519, r_ankle_pitch: 0.112,
    r_ankle_roll: 0.1971}
- beat: 12
  pose: {head_pan: 0.0282, head_tilt: -0.0492, l_shoulder_pitch: 0.1407, l_shoulder_roll: 0.2098, l_elbow: 0.8969, r_shoulder_pitch: 0.0972, r_shoulder_roll: -0.3677, r_elbow: 1.2939, l_hip_yaw: -0.0338,
    l_hip_roll: 0.2476, l_hip_pitch: 0.17, l_knee: 0.6634, l_ankle_pitch: 0.5546, l_ankle_roll: -0.2207, r_hip_yaw: -0.059, r_hip_roll: -0.1684, r_hip_pitch: 0.6008, r_knee: 0.6508, r_ankle_pitch: 0.1103,
    r_ankle_roll: 0.1961}
- beat: 12.125
  pose: {head_pan: 0.0276, head_tilt: -0.0482, l_shoulder_pitch: 0.1381, l_shoulder_roll: 0.2107, l_elbow: 0.8929, r_shoulder_pitch: 0.0963, r_shoulder_roll: -0.368, r_elbow: 1.2947, l_hip_yaw: -0.0238,
    l_hip_roll: 0.25, l_hip_pitch: 0.1677, l_knee: 0.6641, l_ankle_pitch: 0.5572, l_ankle_roll: -0.2215, r_hip_yaw: -0.0488, r_hip_roll: -0.1661, r_hip_pitch: 0.6013, r_knee: 0.65, r_ankle_pitch: 0.1085,
    r_ankle_roll: 0.1953}
- beat: 12.25
  pose: {head_pan: 0.026, head_tilt: -0.0466, l_shoulder_pitch: 0.1326, l_shoulder_roll: 0.2125, l_elbow: 0.8873, r_shoulder_pitch: 0.0943, r_shoulder_roll: -0.367, r_elbow: 1.2959, l_hip_yaw: -0.0034,
    l_hip_roll: 0.2533, l_hip_pitch: 0.1621, l_knee: 0.6648, l_ankle_pitch: 0.5623, l_ankle_roll: -0.2227, r_hip_yaw: -0.0279, r_hip_roll: -0.1631, r_hip_pitch: 0.6024, r_knee: 0.6494, r_ankle_pitch: 0.1054,
    r_ankle_roll: 0.1944}
- beat: 12.375
  pose: {head_pan: 0.0216, head_tilt: -0.0451, l_shoulder_pitch: 0.1212, l_shoulder_roll: 0.2155, l_elbow: 0.8808, r_shoulder_pitch: 0.0875, r_shoulder_roll: -0.361, r_elbow: 1.2956, l_hip_yaw: 0.0356,
    l_hip_roll: 0.2576, l_hip_pitch: 0.1488, l_knee: 0.6648, l_ankle_pitch: 0.572, l_ankle_roll: -0.2246, r_hip_yaw: 0.0125, r_hip_roll: -0.1598, r_hip_pitch: 0.6041, r_knee: 0.6504, r_ankle_pitch: 0.1012,
    r_ankle_roll: 0.1934}
- beat: 12.5
  pose: {head_pan: 0.0133, head_tilt: -0.0438, l_shoulder_pitch: 0.0972, l_shoulder_roll: 0.2163, l_elbow: 0.8782, r_shoulder_pitch: 0.0694, r_shoulder_roll: -0.3469, r_elbow: 1.2916, l_hip_yaw: 0.0913,
    l_hip_roll: 0.2627, l_hip_pitch: 0.1246, l_knee: 0.6618, l_ankle_pitch: 0.5858, l_ankle_roll: -0.2274, r_hip_yaw: 0.0712, r_hip_roll: -0.1573, r_hip_pitch: 0.6054, r_knee: 0.6561, r_ankle_pitch: 0.0983,
    r_ankle_roll: 0.1931}
- beat: 12.625
  pose: {head_pan: 0.0021, head_tilt: -0.0404, l_shoulder_pitch: 0.0638, l_shoulder_roll: 0.2128, l_elbow: 0.8881, r_shoulder_pitch: 0.0558, r_shoulder_roll: -0.3421, r_elbow: 1.2959, l_hip_yaw: 0.1536,
    l_hip_roll: 0.2607, l_hip_pitch: 0.0989, l_knee: 0.656, l_ankle_pitch: 0.5991, l_ankle_roll: -0.228, r_hip_yaw: 0.1361, r_hip_roll: -0.1635, r_hip_pitch: 0.61, r_knee: 0.6637, r_ankle_pitch: 0.0949,
    r_ankle_roll: 0.1965}
- beat: 12.75
  pose: {head_pan: -0.0075, head_tilt: -0.0388, l_shoulder_pitch: 0.049, l_shoulder_roll: 0.2139, l_elbow: 0.898, r_shoulder_pitch: 0.0629, r_shoulder_roll: -0.3503, r_elbow: 1.3054, l_hip_yaw: 0.2036,
    l_hip_roll: 0.2524, l_hip_pitch: 0.088, l_knee: 0.6529, l_ankle_pitch: 0.6069, l_ankle_roll: -0.2264, r_hip_yaw: 0.1858, r_hip_roll: -0.1757, r_hip_pitch: 0.6192, r_knee: 0.6644, r_ankle_pitch: 0.0865,
    r_ankle_roll: 0.2021}
- beat: 12.875
  pose: {head_pan: -0.0131, head_tilt: -0.0401, l_shoulder_pitch: 0.05, l_shoulder_roll: 0.218, l_elbow: 0.8996, r_shoulder_pitch: 0.0724, r_shoulder_roll: -0.3551, r_elbow: 1.308, l_hip_yaw: 0.231, l_hip_roll: 0.2458,
    l_hip_pitch: 0.0854, l_knee: 0.6521, l_ankle_pitch: 0.6104, l_ankle_roll: -0.2249, r_hip_yaw: 0.2125, r_hip_roll: -0.1847, r_hip_pitch: 0.6259, r_knee: 0.6626, r_ankle_pitch: 0.0798, r_ankle_roll: 0.206}
- beat: 13
  pose: {head_pan: -0.0158, head_tilt: -0.0419, l_shoulder_pitch: 0.0547, l_shoulder_roll: 0.2208, l_elbow: 0.8983, r_shoulder_pitch: 0.0771, r_shoulder_roll: -0.3562, r_elbow: 1.3076, l_hip_yaw: 0.2437,
    l_hip_roll: 0.2417, l_hip_pitch: 0.0848, l_knee: 0.6518, l_ankle_pitch: 0.6118, l_ankle_roll: -0.2238, r_hip_yaw: 0.2246, r_hip_roll: -0.1899, r_hip_pitch: 0.6294, r_knee: 0.6614, r_ankle_pitch: 0.0763,
    r_ankle_roll: 0.2082}
- beat: 13.125
  pose: {head_pan: -0.0183, head_tilt: -0.0439, l_shoulder_pitch: 0.0607, l_shoulder_roll: 0.2231, l_elbow: 0.8965, r_shoulder_pitch: 0.0805, r_shoulder_roll: -0.3564, r_elbow: 1.3068, l_hip_yaw: 0.2542,
    l_hip_roll: 0.2375, l_hip_pitch: 0.0844, l_knee: 0.6515, l_ankle_pitch: 0.6128, l_ankle_roll: -0.2227, r_hip_yaw: 0.2347, r_hip_roll: -0.1951, r_hip_pitch: 0.6325, r_knee: 0.6603, r_ankle_pitch: 0.0732,
    r_ankle_roll: 0.2103}
- beat: 13.25
  pose: {head_pan: -0.0214, head_tilt: -0.0472, l_shoulder_pitch: 0.0729, l_shoulder_roll: 0.2249, l_elbow: 0.8935, r_shoulder_pitch: 0.0816, r_shoulder_roll: -0.354, r_elbow: 1.3053, l_hip_yaw: 0.2652,
    l_hip_roll: 0.2305, l_hip_pitch: 0.0841, l_knee: 0.6509, l_ankle_pitch: 0.6135, l_ankle_roll: -0.2206, r_hip_yaw: 0.2451, r_hip_roll: -0.2032, r_hip_pitch: 0.6361, r_knee: 0.6595, r_ankle_pitch: 0.07,
    r_ankle_roll: 0.2135}
- beat: 13.375
  pose: {head_pan: -0.0237, head_tilt: -0.0506, l_shoulder_pitch: 0.0901, l_shoulder_roll: 0.2228, l_elbow: 0.8943, r_shoulder_pitch: 0.0767, r_shoulder_roll: -0.3463, r_elbow: 1.3054, l_hip_yaw: 0.2692,
    l_hip_roll: 0.2206, l_hip_pitch: 0.0838, l_knee: 0.6495, l_ankle_pitch: 0.6129, l_ankle_roll: -0.2173, r_hip_yaw: 0.2489, r_hip_roll: -0.2134, r_hip_pitch: 0.6387, r_knee: 0.6604, r_ankle_pitch: 0.0689,
    r_ankle_roll: 0.2171}
- beat: 13.5
  pose: {head_pan: -0.0236, head_tilt: -0.052, l_shoulder_pitch: 0.1031, l_shoulder_roll: 0.2193, l_elbow: 0.9055, r_shoulder_pitch: 0.0739, r_shoulder_roll: -0.3338, r_elbow: 1.3069, l_hip_yaw: 0.2552,
    l_hip_roll: 0.2137, l_hip_pitch: 0.0849, l_knee: 0.6482, l_ankle_pitch: 0.6096, l_ankle_roll: -0.2145, r_hip_yaw: 0.2353, r_hip_roll: -0.2189, r_hip_pitch: 0.6371, r_knee: 0.6632, r_ankle_pitch: 0.0725,
    r_ankle_roll: 0.2185}
- beat: 13.625
  pose: {head_pan: -0.0229, head_tilt: -0.0528, l_shoulder_pitch: 0.1156, l_shoulder_roll: 0.2213, l_elbow: 0.9163, r_shoulder_pitch: 0.0807, r_shoulder_roll: -0.3282, r_elbow: 1.3096, l_hip_yaw: 0.2195,
    l_hip_roll: 0.2136, l_hip_pitch: 0.0921, l_knee: 0.6492, l_ankle_pitch: 0.6031, l_ankle_roll: -0.2134, r_hip_yaw: 0.2, r_hip_roll: -0.2154, r_hip_pitch: 0.6316, r_knee: 0.6642, r_ankle_pitch: 0.0787,
    r_ankle_roll: 0.216}
- beat: 13.75
  pose: {head_pan: -0.0239, head_tilt: -0.0557, l_shoulder_pitch: 0.1294, l_shoulder_roll: 0.2238, l_elbow: 0.9188, r_shoulder_pitch: 0.0905, r_shoulder_roll: -0.3359, r_elbow: 1.3076, l_hip_yaw: 0.1757,
    l_hip_roll: 0.2156, l_hip_pitch: 0.102, l_knee: 0.6514, l_ankle_pitch: 0.5955, l_ankle_roll: -0.2127, r_hip_yaw: 0.1563, r_hip_roll: -0.2097, r_hip_pitch: 0.6246, r_knee: 0.6642, r_ankle_pitch: 0.0857,
    r_ankle_roll: 0.2129}
- beat: 13.875
  pose: {head_pan: -0.0253, head_tilt: -0.0589, l_shoulder_pitch: 0.1368, l_shoulder_roll: 0.2235, l_elbow: 0.9181, r_shoulder_pitch: 0.0953, r_shoulder_roll: -0.3454, r_elbow: 1.3032, l_hip_yaw: 0.1429,
    l_hip_roll: 0.2171, l_hip_pitch: 0.1084, l_knee: 0.6526, l_ankle_pitch: 0.5899, l_ankle_roll: -0.2124, r_hip_yaw: 0.1237, r_hip_roll: -0.2058, r_hip_pitch: 0.6188, r_knee: 0.6648, r_ankle_pitch: 0.0916,
    r_ankle_roll: 0.2109}
- beat: 14
  pose: {head_pan: -0.0263, head_tilt: -0.0611, l_shoulder_pitch: 0.1396, l_shoulder_roll: 0.2229, l_elbow: 0.9178, r_shoulder_pitch: 0.0967, r_shoulder_roll: -0.352, r_elbow: 1.3004, l_hip_yaw: 0.1221,
    l_hip_roll: 0.2182, l_hip_pitch: 0.1119, l_knee: 0.6532, l_ankle_pitch: 0.5865, l_ankle_roll: -0.2122, r_hip_yaw: 0.1032, r_hip_roll: -0.2034, r_hip_pitch: 0.6149, r_knee: 0.6656, r_ankle_pitch: 0.0958,
    r_ankle_roll: 0.2098}
- beat: 14.125
  pose: {head_pan: -0.0273, head_tilt: -0.0633, l_shoulder_pitch: 0.1415, l_shoulder_roll: 0.222, l_elbow: 0.9178, r_shoulder_pitch: 0.097, r_shoulder_roll: -0.3588, r_elbow: 1.2978, l_hip_yaw: 0.1008,
    l_hip_roll: 0.2193, l_hip_pitch: 0.1155, l_knee: 0.6537, l_ankle_pitch: 0.583, l_ankle_roll: -0.2121, r_hip_yaw: 0.0821, r_hip_roll: -0.2011, r_hip_pitch: 0.6109, r_knee: 0.6664, r_ankle_pitch: 0.1001,
    r_ankle_roll: 0.2087}
- beat: 14.25
  pose: {head_pan: -0.0287, head_tilt: -0.0663, l_shoulder_pitch: 0.1419, l_shoulder_roll: 0.2209, l_elbow: 0.9203, r_shoulder_pitch: 0.0958, r_shoulder_roll: -0.3712, r_elbow: 1.2957, l_hip_yaw: 0.0643,
    l_hip_roll: 0.2207, l_hip_pitch: 0.1231, l_knee: 0.6544, l_ankle_pitch: 0.5764, l_ankle_roll: -0.2119, r_hip_yaw: 0.0456, r_hip_roll: -0.1982, r_hip_pitch: 0.6053, r_knee: 0.6671, r_ankle_pitch: 0.1068,
    r_ankle_roll: 0.2073}
- beat: 14.375
  pose: {head_pan: -0.0295, head_tilt: -0.0676, l_shoulder_pitch: 0.1406, l_shoulder_roll: 0.2202, l_elbow: 0.9288, r_shoulder_pitch: 0.0978, r_shoulder_roll: -0.3922, r_elbow: 1.296, l_hip_yaw: 0.0102,
    l_hip_roll: 0.2197, l_hip_pitch: 0.143, l_knee: 0.6558, l_ankle_pitch: 0.5638, l_ankle_roll: -0.2108, r_hip_yaw: -0.0109, r_hip_roll: -0.1972, r_hip_pitch: 0.6025, r_knee: 0.6638, r_ankle_pitch: 0.1122,
    r_ankle_roll: 0.2067}
- beat: 14.5
  pose: {head_pan: -0.0287, head_tilt: -0.0658, l_shoulder_pitch: 0.1363, l_shoulder_roll: 0.2156, l_elbow: 0.9362, r_shoulder_pitch: 0.1179, r_shoulder_roll: -0.419, r_elbow: 1.2903, l_hip_yaw: -0.0447,
    l_hip_roll: 0.2129, l_hip_pitch: 0.1773, l_knee: 0.657, l_ankle_pitch: 0.546, l_ankle_roll: -0.2078, r_hip_yaw: -0.0721, r_hip_roll: -0.2028, r_hip_pitch: 0.6099, r_knee: 0.6537, r_ankle_pitch: 0.1099,
    r_ankle_roll: 0.2088}
- beat: 14.625
  pose: {head_pan: -0.029, head_tilt: -0.0665, l_shoulder_pitch: 0.118, l_shoulder_roll: 0.209, l_elbow: 0.9326, r_shoulder_pitch: 0.1422, r_shoulder_roll: -0.4343, r_elbow: 1.2761, l_hip_yaw: -0.0846,
    l_hip_roll: 0.2074, l_hip_pitch: 0.1984, l_knee: 0.6559, l_ankle_pitch: 0.5331, l_ankle_roll: -0.2057, r_hip_yaw: -0.1159, r_hip_roll: -0.2083, r_hip_pitch: 0.6144, r_knee: 0.6494, r_ankle_pitch: 0.1107,
    r_ankle_roll: 0.2111}
- beat: 14.75
  pose: {head_pan: -0.0307, head_tilt: -0.0667, l_shoulder_pitch: 0.0936, l_shoulder_roll: 0.2102, l_elbow: 0.9288, r_shoulder_pitch: 0.1477, r_shoulder_roll: -0.431, r_elbow: 1.2738, l_hip_yaw: -0.1111,
    l_hip_roll: 0.2075, l_hip_pitch: 0.2002, l_knee: 0.6537, l_ankle_pitch: 0.5281, l_ankle_roll: -0.206, r_hip_yaw: -0.142, r_hip_roll: -0.209, r_hip_pitch: 0.6099, r_knee: 0.6535, r_ankle_pitch: 0.1183,
    r_ankle_roll: 0.2115}
- beat: 14.875
  pose: {head_pan: -0.0315, head_tilt: -0.066, l_shoulder_pitch: 0.0777, l_shoulder_roll: 0.2132, l_elbow: 0.9273, r_shoulder_pitch: 0.1448, r_shoulder_roll: -0.4222, r_elbow: 1.2761, l_hip_yaw: -0.1277,
    l_hip_roll: 0.2082, l_hip_pitch: 0.1966, l_knee: 0.6518, l_ankle_pitch: 0.5264, l_ankle_roll: -0.2067, r_hip_yaw: -0.1572, r_hip_roll: -0.209, r_hip_pitch: 0.6042, r_knee: 0.6586, r_ankle_pitch: 0.1256,
    r_ankle_roll: 0.2115}
- beat: 15
  pose: {head_pan: -0.0318, head_tilt: -0.0655, l_shoulder_pitch: 0.0693, l_shoulder_roll: 0.2149, l_elbow: 0.9263, r_shoulder_pitch: 0.1419, r_shoulder_roll: -0.4153, r_elbow: 1.2776, l_hip_yaw: -0.1378,
    l_hip_roll: 0.2085, l_hip_pitch: 0.1936, l_knee: 0.6507, l_ankle_pitch: 0.5257, l_ankle_roll: -0.2071, r_hip_yaw: -0.1663, r_hip_roll: -0.2092, r_hip_pitch: 0.6001, r_knee: 0.6621, r_ankle_pitch: 0.1306,
    r_ankle_roll: 0.2116}
- beat: 15.125
  pose: {head_pan: -0.0317, head_tilt: -0.065, l_shoulder_pitch: 0.0625, l_shoulder_roll: 0.216, l_elbow: 0.925, r_shoulder_pitch: 0.1381, r_shoulder_roll: -0.4071, r_elbow: 1.2787, l_hip_yaw: -0.1487,
    l_hip_roll: 0.2088, l_hip_pitch: 0.1901, l_knee: 0.6496, l_ankle_pitch: 0.525, l_ankle_roll: -0.2075, r_hip_yaw: -0.1759, r_hip_roll: -0.2096, r_hip_pitch: 0.5955, r_knee: 0.666, r_ankle_pitch: 0.1359,
    r_ankle_roll: 0.2118}
- beat: 15.25
  pose: {head_pan: -0.0312, head_tilt: -0.0642, l_shoulder_pitch: 0.0543, l_shoulder_roll: 0.2162, l_elbow: 0.9222, r_shoulder_pitch: 0.1302, r_shoulder_roll: -0.3917, r_elbow: 1.2798, l_hip_yaw: -0.1687,
    l_hip_roll: 0.2096, l_hip_pitch: 0.1842, l_knee: 0.648, l_ankle_pitch: 0.5238, l_ankle_roll: -0.2084, r_hip_yaw: -0.1937, r_hip_roll: -0.21, r_hip_pitch: 0.5871, r_knee: 0.6724, r_ankle_pitch: 0.1454,
    r_ankle_roll: 0.212}
- beat: 15.375
  pose: {head_pan: -0.03, head_tilt: -0.0633, l_shoulder_pitch: 0.0508, l_shoulder_roll: 0.2133, l_elbow: 0.919, r_shoulder_pitch: 0.1145, r_shoulder_roll: -0.3654, r_elbow: 1.282, l_hip_yaw: -0.2061, l_hip_roll: 0.2138,
    l_hip_pitch: 0.1769, l_knee: 0.6468, l_ankle_pitch: 0.5213, l_ankle_roll: -0.211, r_hip_yaw: -0.2277, r_hip_roll: -0.2085, r_hip_pitch: 0.5723, r_knee: 0.6813, r_ankle_pitch: 0.1604, r_ankle_roll: 0.2118}
- beat: 15.5
  pose: {head_pan: -0.0273, head_tilt: -0.063, l_shoulder_pitch: 0.0529, l_shoulder_roll: 0.209, l_elbow: 0.9236, r_shoulder_pitch: 0.0965, r_shoulder_roll: -0.3393, r_elbow: 1.2882, l_hip_yaw: -0.2577,
    l_hip_roll: 0.2215, l_hip_pitch: 0.1715, l_knee: 0.647, l_ankle_pitch: 0.5175, l_ankle_roll: -0.2154, r_hip_yaw: -0.2754, r_hip_roll: -0.2051, r_hip_pitch: 0.5535, r_knee: 0.6895, r_ankle_pitch: 0.1779,
    r_ankle_roll: 0.2115}
- beat: 15.625
  pose: {head_pan: -0.0234, head_tilt: -0.0626, l_shoulder_pitch: 0.0532, l_shoulder_roll: 0.2022, l_elbow: 0.9369, r_shoulder_pitch: 0.0973, r_shoulder_roll: -0.3354, r_elbow: 1.2948, l_hip_yaw: -0.298,
    l_hip_roll: 0.2259, l_hip_pitch: 0.1727, l_knee: 0.6477, l_ankle_pitch: 0.5127, l_ankle_roll: -0.2181, r_hip_yaw: -0.3141, r_hip_roll: -0.2044, r_hip_pitch: 0.5423, r_knee: 0.6928, r_ankle_pitch: 0.188,
    r_ankle_roll: 0.2124}
- beat: 15.75
  pose: {head_pan: -0.0206, head_tilt: -0.0624, l_shoulder_pitch: 0.0535, l_shoulder_roll: 0.1958, l_elbow: 0.9435, r_shoulder_pitch: 0.1098, r_shoulder_roll: -0.3436, r_elbow: 1.2932, l_hip_yaw: -0.3161,
    l_hip_roll: 0.2284, l_hip_pitch: 0.1779, l_knee: 0.6483, l_ankle_pitch: 0.509, l_ankle_roll: -0.2194, r_hip_yaw: -0.3326, r_hip_roll: -0.2037, r_hip_pitch: 0.5403, r_knee: 0.6918, r_ankle_pitch: 0.1898,
    r_ankle_roll: 0.2129}
- beat: 15.875
  pose: {head_pan: -0.0195, head_tilt: -0.0626, l_shoulder_pitch: 0.053, l_shoulder_roll: 0.1928, l_elbow: 0.9451, r_shoulder_pitch: 0.1182, r_shoulder_roll: -0.3496, r_elbow: 1.2894, l_hip_yaw: -0.3209,
    l_hip_roll: 0.2293, l_hip_pitch: 0.1805, l_knee: 0.6486, l_ankle_pitch: 0.5076, l_ankle_roll: -0.2198, r_hip_yaw: -0.3379, r_hip_roll: -0.2032, r_hip_pitch: 0.5406, r_knee: 0.6908, r_ankle_pitch: 0.1896,
    r_ankle_roll: 0.2131}
- beat: 16
  pose: {head_pan: -0.0191, head_tilt: -0.0627, l_shoulder_pitch: 0.0525, l_shoulder_roll: 0.1915, l_elbow: 0.9455, r_shoulder_pitch: 0.1221, r_shoulder_roll: -0.3524, r_elbow: 1.2873, l_hip_yaw: -0.3223,
    l_hip_roll: 0.2295, l_hip_pitch: 0.1816, l_knee: 0.6487, l_ankle_pitch: 0.5071, l_ankle_roll: -0.2198, r_hip_yaw: -0.3395, r_hip_roll: -0.2031, r_hip_pitch: 0.5408, r_knee: 0.6904, r_ankle_pitch: 0.1893,
    r_ankle_roll: 0.2131}
