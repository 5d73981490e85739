# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_065_068
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 65-68, amplitude 60%, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0019, head_tilt: 0.0004, l_shoulder_pitch: -0.0862, l_shoulder_roll: 0.3867, l_elbow: 0.8522, r_shoulder_pitch: 0.0452, r_shoulder_roll: -0.2842, r_elbow: 1.1017, l_hip_yaw: -0.0824,
    l_hip_roll: -0.03, l_hip_pitch: 0.7372, l_knee: 0.5484, l_ankle_pitch: 0.1498, l_ankle_roll: 0.0401, r_hip_yaw: -0.051, r_hip_roll: 0.059, r_hip_pitch: 0.7424, r_knee: 0.5937, r_ankle_pitch: 0.1903,
    r_ankle_roll: -0.0543}
- beat: 0.125
  pose: {head_pan: 0.0018, head_tilt: 0.0009, l_shoulder_pitch: -0.0778, l_shoulder_roll: 0.3781, l_elbow: 0.8482, r_shoulder_pitch: 0.0301, r_shoulder_roll: -0.3063, r_elbow: 1.1109, l_hip_yaw: -0.076,
    l_hip_roll: -0.0432, l_hip_pitch: 0.744, l_knee: 0.5377, l_ankle_pitch: 0.1423, l_ankle_roll: 0.045, r_hip_yaw: -0.0437, r_hip_roll: 0.0457, r_hip_pitch: 0.7603, r_knee: 0.5977, r_ankle_pitch: 0.186,
    r_ankle_roll: -0.0495}
- beat: 0.25
  pose: {head_pan: -0.0037, head_tilt: 0.0009, l_shoulder_pitch: -0.066, l_shoulder_roll: 0.3492, l_elbow: 0.846, r_shoulder_pitch: 0.0026, r_shoulder_roll: -0.3541, r_elbow: 1.1123, l_hip_yaw: -0.0634,
    l_hip_roll: -0.0666, l_hip_pitch: 0.7515, l_knee: 0.5226, l_ankle_pitch: 0.1332, l_ankle_roll: 0.0543, r_hip_yaw: -0.0299, r_hip_roll: 0.022, r_hip_pitch: 0.7857, r_knee: 0.6045, r_ankle_pitch: 0.18,
    r_ankle_roll: -0.0405}
- beat: 0.375
  pose: {head_pan: -0.0277, head_tilt: -0.0072, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.3161, l_elbow: 0.8513, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.4048, r_elbow: 1.071, l_hip_yaw: -0.0442,
    l_hip_roll: -0.0876, l_hip_pitch: 0.7598, l_knee: 0.5138, l_ankle_pitch: 0.1286, l_ankle_roll: 0.0629, r_hip_yaw: -0.0095, r_hip_roll: 0.0008, r_hip_pitch: 0.8073, r_knee: 0.6047, r_ankle_pitch: 0.1705,
    r_ankle_roll: -0.0319}
- beat: 0.5
  pose: {head_pan: -0.0358, head_tilt: -0.0247, l_shoulder_pitch: 0.0327, l_shoulder_roll: 0.3156, l_elbow: 0.8523, r_shoulder_pitch: -0.0585, r_shoulder_roll: -0.3561, r_elbow: 0.9866, l_hip_yaw: -0.0445,
    l_hip_roll: -0.0833, l_hip_pitch: 0.7646, l_knee: 0.5153, l_ankle_pitch: 0.1274, l_ankle_roll: 0.0609, r_hip_yaw: -0.0096, r_hip_roll: 0.005, r_hip_pitch: 0.8092, r_knee: 0.6014, r_ankle_pitch: 0.1676,
    r_ankle_roll: -0.0341}
- beat: 0.625
  pose: {head_pan: -0.0157, head_tilt: -0.0289, l_shoulder_pitch: 0.0917, l_shoulder_roll: 0.2735, l_elbow: 0.8554, r_shoulder_pitch: -0.0933, r_shoulder_roll: -0.2809, r_elbow: 0.9785, l_hip_yaw: -0.0817,
    l_hip_roll: -0.0976, l_hip_pitch: 0.7591, l_knee: 0.4882, l_ankle_pitch: 0.108, l_ankle_roll: 0.0647, r_hip_yaw: -0.0469, r_hip_roll: -0.0101, r_hip_pitch: 0.8272, r_knee: 0.6402, r_ankle_pitch: 0.1901,
    r_ankle_roll: -0.0295}
- beat: 0.75
  pose: {head_pan: -0.0234, head_tilt: -0.0344, l_shoulder_pitch: 0.1119, l_shoulder_roll: 0.2398, l_elbow: 0.8953, r_shoulder_pitch: -0.0901, r_shoulder_roll: -0.2696, r_elbow: 0.999, l_hip_yaw: -0.1102,
    l_hip_roll: -0.0987, l_hip_pitch: 0.7639, l_knee: 0.4725, l_ankle_pitch: 0.0926, l_ankle_roll: 0.0653, r_hip_yaw: -0.0751, r_hip_roll: -0.0119, r_hip_pitch: 0.8413, r_knee: 0.6598, r_ankle_pitch: 0.2005,
    r_ankle_roll: -0.0283}
- beat: 0.875
  pose: {head_pan: -0.0332, head_tilt: -0.0416, l_shoulder_pitch: 0.1268, l_shoulder_roll: 0.2422, l_elbow: 0.9212, r_shoulder_pitch: -0.0549, r_shoulder_roll: -0.2733, r_elbow: 1.0068, l_hip_yaw: -0.1217,
    l_hip_roll: -0.0863, l_hip_pitch: 0.7708, l_knee: 0.4731, l_ankle_pitch: 0.0877, l_ankle_roll: 0.0611, r_hip_yaw: -0.0866, r_hip_roll: 0.0003, r_hip_pitch: 0.8414, r_knee: 0.6565, r_ankle_pitch: 0.199,
    r_ankle_roll: -0.0323}
- beat: 1
  pose: {head_pan: -0.0362, head_tilt: -0.0456, l_shoulder_pitch: 0.1357, l_shoulder_roll: 0.2475, l_elbow: 0.9301, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.2754, r_elbow: 1.0108, l_hip_yaw: -0.1269,
    l_hip_roll: -0.078, l_hip_pitch: 0.7753, l_knee: 0.4744, l_ankle_pitch: 0.0853, l_ankle_roll: 0.0582, r_hip_yaw: -0.0918, r_hip_roll: 0.0085, r_hip_pitch: 0.8408, r_knee: 0.6527, r_ankle_pitch: 0.1969,
    r_ankle_roll: -0.0351}
- beat: 1.125
  pose: {head_pan: -0.0358, head_tilt: -0.0487, l_shoulder_pitch: 0.1435, l_shoulder_roll: 0.2532, l_elbow: 0.931, r_shoulder_pitch: 0.0092, r_shoulder_roll: -0.2762, r_elbow: 1.0154, l_hip_yaw: -0.1313,
    l_hip_roll: -0.0703, l_hip_pitch: 0.78, l_knee: 0.4754, l_ankle_pitch: 0.0827, l_ankle_roll: 0.0554, r_hip_yaw: -0.0961, r_hip_roll: 0.0161, r_hip_pitch: 0.8408, r_knee: 0.6489, r_ankle_pitch: 0.1944,
    r_ankle_roll: -0.0378}
- beat: 1.25
  pose: {head_pan: -0.0265, head_tilt: -0.0507, l_shoulder_pitch: 0.1509, l_shoulder_roll: 0.2576, l_elbow: 0.9036, r_shoulder_pitch: 0.0597, r_shoulder_roll: -0.2736, r_elbow: 1.0335, l_hip_yaw: -0.1403,
    l_hip_roll: -0.0618, l_hip_pitch: 0.7872, l_knee: 0.4734, l_ankle_pitch: 0.0768, l_ankle_roll: 0.0522, r_hip_yaw: -0.1049, r_hip_roll: 0.0241, r_hip_pitch: 0.8449, r_knee: 0.6478, r_ankle_pitch: 0.1928,
    r_ankle_roll: -0.0407}
- beat: 1.375
  pose: {head_pan: -0.0062, head_tilt: -0.0466, l_shoulder_pitch: 0.149, l_shoulder_roll: 0.2551, l_elbow: 0.8116, r_shoulder_pitch: 0.0931, r_shoulder_roll: -0.2754, r_elbow: 1.0961, l_hip_yaw: -0.1624,
    l_hip_roll: -0.0604, l_hip_pitch: 0.7914, l_knee: 0.4625, l_ankle_pitch: 0.0657, l_ankle_roll: 0.0511, r_hip_yaw: -0.1271, r_hip_roll: 0.0245, r_hip_pitch: 0.8558, r_knee: 0.6634, r_ankle_pitch: 0.2014,
    r_ankle_roll: -0.0408}
- beat: 1.5
  pose: {head_pan: 0.0002, head_tilt: -0.0339, l_shoulder_pitch: 0.1049, l_shoulder_roll: 0.2604, l_elbow: 0.6966, r_shoulder_pitch: 0.0817, r_shoulder_roll: -0.3008, r_elbow: 1.1978, l_hip_yaw: -0.1845,
    l_hip_roll: -0.075, l_hip_pitch: 0.7722, l_knee: 0.454, l_ankle_pitch: 0.0654, l_ankle_roll: 0.0555, r_hip_yaw: -0.1506, r_hip_roll: 0.0091, r_hip_pitch: 0.8511, r_knee: 0.6949, r_ankle_pitch: 0.2263,
    r_ankle_roll: -0.0352}
- beat: 1.625
  pose: {head_pan: -0.0141, head_tilt: -0.0334, l_shoulder_pitch: 0.0238, l_shoulder_roll: 0.2857, l_elbow: 0.649, r_shoulder_pitch: 0.0949, r_shoulder_roll: -0.2925, r_elbow: 1.2011, l_hip_yaw: -0.153,
    l_hip_roll: -0.0882, l_hip_pitch: 0.7394, l_knee: 0.4734, l_ankle_pitch: 0.0933, l_ankle_roll: 0.0597, r_hip_yaw: -0.1208, r_hip_roll: -0.0022, r_hip_pitch: 0.8149, r_knee: 0.688, r_ankle_pitch: 0.231,
    r_ankle_roll: -0.0322}
- beat: 1.75
  pose: {head_pan: -0.0113, head_tilt: -0.0388, l_shoulder_pitch: 0.0041, l_shoulder_roll: 0.2984, l_elbow: 0.603, r_shoulder_pitch: 0.104, r_shoulder_roll: -0.2531, r_elbow: 1.1253, l_hip_yaw: -0.1048,
    l_hip_roll: -0.0976, l_hip_pitch: 0.7272, l_knee: 0.49, l_ankle_pitch: 0.1145, l_ankle_roll: 0.0625, r_hip_yaw: -0.0726, r_hip_roll: -0.0098, r_hip_pitch: 0.7985, r_knee: 0.6653, r_ankle_pitch: 0.2168,
    r_ankle_roll: -0.031}
- beat: 1.875
  pose: {head_pan: -0.0026, head_tilt: -0.044, l_shoulder_pitch: 0.0219, l_shoulder_roll: 0.2993, l_elbow: 0.5725, r_shoulder_pitch: 0.1042, r_shoulder_roll: -0.2424, r_elbow: 1.0698, l_hip_yaw: -0.0752,
    l_hip_roll: -0.1121, l_hip_pitch: 0.7211, l_knee: 0.4936, l_ankle_pitch: 0.1228, l_ankle_roll: 0.0672, r_hip_yaw: -0.043, r_hip_roll: -0.0239, r_hip_pitch: 0.7988, r_knee: 0.6599, r_ankle_pitch: 0.2093,
    r_ankle_roll: -0.0267}
- beat: 2
  pose: {head_pan: 0.0019, head_tilt: -0.0465, l_shoulder_pitch: 0.0358, l_shoulder_roll: 0.2985, l_elbow: 0.5617, r_shoulder_pitch: 0.1047, r_shoulder_roll: -0.2443, r_elbow: 1.0431, l_hip_yaw: -0.0578,
    l_hip_roll: -0.1228, l_hip_pitch: 0.7166, l_knee: 0.4947, l_ankle_pitch: 0.1273, l_ankle_roll: 0.0708, r_hip_yaw: -0.0257, r_hip_roll: -0.0346, r_hip_pitch: 0.7999, r_knee: 0.659, r_ankle_pitch: 0.2058,
    r_ankle_roll: -0.0231}
- beat: 2.125
  pose: {head_pan: 0.0044, head_tilt: -0.0476, l_shoulder_pitch: 0.0491, l_shoulder_roll: 0.2971, l_elbow: 0.5595, r_shoulder_pitch: 0.1055, r_shoulder_roll: -0.2528, r_elbow: 1.0249, l_hip_yaw: -0.0397,
    l_hip_roll: -0.1342, l_hip_pitch: 0.7113, l_knee: 0.496, l_ankle_pitch: 0.1322, l_ankle_roll: 0.0747, r_hip_yaw: -0.0078, r_hip_roll: -0.046, r_hip_pitch: 0.8006, r_knee: 0.6586, r_ankle_pitch: 0.2026,
    r_ankle_roll: -0.019}
- beat: 2.25
  pose: {head_pan: 0.0025, head_tilt: -0.0438, l_shoulder_pitch: 0.0618, l_shoulder_roll: 0.2957, l_elbow: 0.5748, r_shoulder_pitch: 0.1042, r_shoulder_roll: -0.28, r_elbow: 1.0183, l_hip_yaw: -0.0054,
    l_hip_roll: -0.1521, l_hip_pitch: 0.7005, l_knee: 0.501, l_ankle_pitch: 0.1432, l_ankle_roll: 0.081, r_hip_yaw: 0.0259, r_hip_roll: -0.0643, r_hip_pitch: 0.7985, r_knee: 0.6557, r_ankle_pitch: 0.1965,
    r_ankle_roll: -0.0122}
- beat: 2.375
  pose: {head_pan: -0.0076, head_tilt: -0.0287, l_shoulder_pitch: 0.0575, l_shoulder_roll: 0.3036, l_elbow: 0.624, r_shoulder_pitch: 0.0909, r_shoulder_roll: -0.3417, r_elbow: 1.0462, l_hip_yaw: 0.0572,
    l_hip_roll: -0.1804, l_hip_pitch: 0.6763, l_knee: 0.5121, l_ankle_pitch: 0.1661, l_ankle_roll: 0.0905, r_hip_yaw: 0.0868, r_hip_roll: -0.0943, r_hip_pitch: 0.7885, r_knee: 0.6506, r_ankle_pitch: 0.1884,
    r_ankle_roll: -0.0005}
- beat: 2.5
  pose: {head_pan: -0.0191, head_tilt: -0.0034, l_shoulder_pitch: 0.0454, l_shoulder_roll: 0.3553, l_elbow: 0.7104, r_shoulder_pitch: 0.0724, r_shoulder_roll: -0.4005, r_elbow: 1.0919, l_hip_yaw: 0.1304,
    l_hip_roll: -0.2142, l_hip_pitch: 0.6339, l_knee: 0.5237, l_ankle_pitch: 0.196, l_ankle_roll: 0.1002, r_hip_yaw: 0.1568, r_hip_roll: -0.1313, r_hip_pitch: 0.7691, r_knee: 0.6565, r_ankle_pitch: 0.189,
    r_ankle_roll: 0.0134}
- beat: 2.625
  pose: {head_pan: -0.0229, head_tilt: 0.0105, l_shoulder_pitch: 0.0862, l_shoulder_roll: 0.4238, l_elbow: 0.7644, r_shoulder_pitch: 0.0782, r_shoulder_roll: -0.3731, r_elbow: 1.0777, l_hip_yaw: 0.1616,
    l_hip_roll: -0.2152, l_hip_pitch: 0.6025, l_knee: 0.5376, l_ankle_pitch: 0.2161, l_ankle_roll: 0.0985, r_hip_yaw: 0.1854, r_hip_roll: -0.1331, r_hip_pitch: 0.742, r_knee: 0.6603, r_ankle_pitch: 0.1952,
    r_ankle_roll: 0.0131}
- beat: 2.75
  pose: {head_pan: -0.026, head_tilt: 0.0079, l_shoulder_pitch: 0.1349, l_shoulder_roll: 0.4082, l_elbow: 0.7757, r_shoulder_pitch: 0.0764, r_shoulder_roll: -0.3366, r_elbow: 1.0654, l_hip_yaw: 0.1522,
    l_hip_roll: -0.2088, l_hip_pitch: 0.5841, l_knee: 0.5412, l_ankle_pitch: 0.2213, l_ankle_roll: 0.0964, r_hip_yaw: 0.1749, r_hip_roll: -0.1254, r_hip_pitch: 0.7229, r_knee: 0.671, r_ankle_pitch: 0.2087,
    r_ankle_roll: 0.01}
- beat: 2.875
  pose: {head_pan: -0.0342, head_tilt: 0.0025, l_shoulder_pitch: 0.1466, l_shoulder_roll: 0.3617, l_elbow: 0.8122, r_shoulder_pitch: 0.0675, r_shoulder_roll: -0.3304, r_elbow: 1.0912, l_hip_yaw: 0.14, l_hip_roll: -0.2077,
    l_hip_pitch: 0.5788, l_knee: 0.5394, l_ankle_pitch: 0.2201, l_ankle_roll: 0.0971, r_hip_yaw: 0.1625, r_hip_roll: -0.1234, r_hip_pitch: 0.7178, r_knee: 0.6784, r_ankle_pitch: 0.2163, r_ankle_roll: 0.0099}
- beat: 3
  pose: {head_pan: -0.0402, head_tilt: -0.0014, l_shoulder_pitch: 0.1471, l_shoulder_roll: 0.3311, l_elbow: 0.8494, r_shoulder_pitch: 0.0657, r_shoulder_roll: -0.3298, r_elbow: 1.1189, l_hip_yaw: 0.1331,
    l_hip_roll: -0.206, l_hip_pitch: 0.5793, l_knee: 0.539, l_ankle_pitch: 0.2186, l_ankle_roll: 0.0973, r_hip_yaw: 0.1557, r_hip_roll: -0.1211, r_hip_pitch: 0.7167, r_knee: 0.6797, r_ankle_pitch: 0.2182,
    r_ankle_roll: 0.0096}
- beat: 3.125
  pose: {head_pan: -0.0457, head_tilt: -0.0058, l_shoulder_pitch: 0.1444, l_shoulder_roll: 0.3023, l_elbow: 0.8989, r_shoulder_pitch: 0.0712, r_shoulder_roll: -0.3288, r_elbow: 1.1563, l_hip_yaw: 0.1268,
    l_hip_roll: -0.2023, l_hip_pitch: 0.5826, l_knee: 0.5397, l_ankle_pitch: 0.2169, l_ankle_roll: 0.0969, r_hip_yaw: 0.1496, r_hip_roll: -0.117, r_hip_pitch: 0.7164, r_knee: 0.6778, r_ankle_pitch: 0.2176,
    r_ankle_roll: 0.0087}
- beat: 3.25
  pose: {head_pan: -0.0501, head_tilt: -0.013, l_shoulder_pitch: 0.1431, l_shoulder_roll: 0.2631, l_elbow: 0.9958, r_shoulder_pitch: 0.1006, r_shoulder_roll: -0.3169, r_elbow: 1.2289, l_hip_yaw: 0.1147,
    l_hip_roll: -0.1925, l_hip_pitch: 0.5897, l_knee: 0.5426, l_ankle_pitch: 0.2137, l_ankle_roll: 0.0947, r_hip_yaw: 0.1378, r_hip_roll: -0.1062, r_hip_pitch: 0.7143, r_knee: 0.6721, r_ankle_pitch: 0.2151,
    r_ankle_roll: 0.0055}
- beat: 3.375
  pose: {head_pan: -0.045, head_tilt: -0.0228, l_shoulder_pitch: 0.1602, l_shoulder_roll: 0.2175, l_elbow: 1.1414, r_shoulder_pitch: 0.17, r_shoulder_roll: -0.2729, r_elbow: 1.3202, l_hip_yaw: 0.085, l_hip_roll: -0.1725,
    l_hip_pitch: 0.5916, l_knee: 0.5488, l_ankle_pitch: 0.2103, l_ankle_roll: 0.0891, r_hip_yaw: 0.1079, r_hip_roll: -0.0841, r_hip_pitch: 0.7, r_knee: 0.6694, r_ankle_pitch: 0.2195, r_ankle_roll: -0.0021}
- beat: 3.5
  pose: {head_pan: -0.0329, head_tilt: -0.0334, l_shoulder_pitch: 0.1908, l_shoulder_roll: 0.1842, l_elbow: 1.2803, r_shoulder_pitch: 0.227, r_shoulder_roll: -0.2206, r_elbow: 1.3386, l_hip_yaw: 0.032,
    l_hip_roll: -0.1391, l_hip_pitch: 0.5763, l_knee: 0.5626, l_ankle_pitch: 0.214, l_ankle_roll: 0.0786, r_hip_yaw: 0.0531, r_hip_roll: -0.0478, r_hip_pitch: 0.6584, r_knee: 0.6734, r_ankle_pitch: 0.2407,
    r_ankle_roll: -0.0151}
- beat: 3.625
  pose: {head_pan: -0.0221, head_tilt: -0.0374, l_shoulder_pitch: 0.187, l_shoulder_roll: 0.187, l_elbow: 1.3695, r_shoulder_pitch: 0.2232, r_shoulder_roll: -0.2206, r_elbow: 1.3305, l_hip_yaw: -0.0263,
    l_hip_roll: -0.11, l_hip_pitch: 0.553, l_knee: 0.5772, l_ankle_pitch: 0.2224, l_ankle_roll: 0.0688, r_hip_yaw: -0.0076, r_hip_roll: -0.017, r_hip_pitch: 0.6083, r_knee: 0.6807, r_ankle_pitch: 0.2693,
    r_ankle_roll: -0.026}
- beat: 3.75
  pose: {head_pan: -0.0153, head_tilt: -0.0349, l_shoulder_pitch: 0.161, l_shoulder_roll: 0.1989, l_elbow: 1.4124, r_shoulder_pitch: 0.1913, r_shoulder_roll: -0.2395, r_elbow: 1.3784, l_hip_yaw: -0.0705,
    l_hip_roll: -0.0997, l_hip_pitch: 0.5355, l_knee: 0.5816, l_ankle_pitch: 0.2258, l_ankle_roll: 0.0651, r_hip_yaw: -0.0536, r_hip_roll: -0.0067, r_hip_pitch: 0.5776, r_knee: 0.6919, r_ankle_pitch: 0.2931,
    r_ankle_roll: -0.0295}
- beat: 3.875
  pose: {head_pan: -0.014, head_tilt: -0.0307, l_shoulder_pitch: 0.1449, l_shoulder_roll: 0.2025, l_elbow: 1.4261, r_shoulder_pitch: 0.1723, r_shoulder_roll: -0.2467, r_elbow: 1.4112, l_hip_yaw: -0.091,
    l_hip_roll: -0.094, l_hip_pitch: 0.5296, l_knee: 0.5842, l_ankle_pitch: 0.2273, l_ankle_roll: 0.0629, r_hip_yaw: -0.0749, r_hip_roll: -0.0011, r_hip_pitch: 0.5642, r_knee: 0.695, r_ankle_pitch: 0.3027,
    r_ankle_roll: -0.0313}
- beat: 4
  pose: {head_pan: -0.0143, head_tilt: -0.0274, l_shoulder_pitch: 0.1384, l_shoulder_roll: 0.204, l_elbow: 1.4304, r_shoulder_pitch: 0.1647, r_shoulder_roll: -0.2479, r_elbow: 1.4234, l_hip_yaw: -0.1, l_hip_roll: -0.0893,
    l_hip_pitch: 0.5286, l_knee: 0.5865, l_ankle_pitch: 0.2281, l_ankle_roll: 0.0613, r_hip_yaw: -0.0841, r_hip_roll: 0.0034, r_hip_pitch: 0.5583, r_knee: 0.6943, r_ankle_pitch: 0.3055, r_ankle_roll: -0.0328}
- beat: 4.125
  pose: {head_pan: -0.0151, head_tilt: -0.0234, l_shoulder_pitch: 0.1362, l_shoulder_roll: 0.206, l_elbow: 1.4323, r_shoulder_pitch: 0.1618, r_shoulder_roll: -0.2467, r_elbow: 1.4252, l_hip_yaw: -0.1059,
    l_hip_roll: -0.0837, l_hip_pitch: 0.53, l_knee: 0.5893, l_ankle_pitch: 0.2288, l_ankle_roll: 0.0593, r_hip_yaw: -0.0901, r_hip_roll: 0.0089, r_hip_pitch: 0.5543, r_knee: 0.6913, r_ankle_pitch: 0.3058,
    r_ankle_roll: -0.0347}
- beat: 4.25
  pose: {head_pan: -0.0165, head_tilt: -0.017, l_shoulder_pitch: 0.1419, l_shoulder_roll: 0.212, l_elbow: 1.4334, r_shoulder_pitch: 0.1678, r_shoulder_roll: -0.244, r_elbow: 1.4044, l_hip_yaw: -0.1103,
    l_hip_roll: -0.0753, l_hip_pitch: 0.5343, l_knee: 0.5935, l_ankle_pitch: 0.2293, l_ankle_roll: 0.0564, r_hip_yaw: -0.0944, r_hip_roll: 0.0173, r_hip_pitch: 0.5515, r_knee: 0.6852, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0376}
- beat: 4.375
  pose: {head_pan: -0.0179, head_tilt: -0.0106, l_shoulder_pitch: 0.1625, l_shoulder_roll: 0.2243, l_elbow: 1.4292, r_shoulder_pitch: 0.1922, r_shoulder_roll: -0.2494, r_elbow: 1.3394, l_hip_yaw: -0.106,
    l_hip_roll: -0.072, l_hip_pitch: 0.5379, l_knee: 0.5955, l_ankle_pitch: 0.2293, l_ankle_roll: 0.0553, r_hip_yaw: -0.09, r_hip_roll: 0.0207, r_hip_pitch: 0.5533, r_knee: 0.6807, r_ankle_pitch: 0.2987,
    r_ankle_roll: -0.0388}
- beat: 4.5
  pose: {head_pan: -0.0212, head_tilt: -0.0062, l_shoulder_pitch: 0.1605, l_shoulder_roll: 0.236, l_elbow: 1.3949, r_shoulder_pitch: 0.1864, r_shoulder_roll: -0.2651, r_elbow: 1.2919, l_hip_yaw: -0.0915,
    l_hip_roll: -0.0831, l_hip_pitch: 0.5311, l_knee: 0.5918, l_ankle_pitch: 0.2313, l_ankle_roll: 0.0593, r_hip_yaw: -0.0755, r_hip_roll: 0.01, r_hip_pitch: 0.5568, r_knee: 0.6865, r_ankle_pitch: 0.2997,
    r_ankle_roll: -0.0352}
- beat: 4.625
  pose: {head_pan: -0.0287, head_tilt: 0.0, l_shoulder_pitch: 0.112, l_shoulder_roll: 0.2448, l_elbow: 1.3371, r_shoulder_pitch: 0.1362, r_shoulder_roll: -0.2583, r_elbow: 1.2847, l_hip_yaw: -0.0747, l_hip_roll: -0.1003,
    l_hip_pitch: 0.5163, l_knee: 0.586, l_ankle_pitch: 0.2363, l_ankle_roll: 0.0648, r_hip_yaw: -0.059, r_hip_roll: -0.0069, r_hip_pitch: 0.5575, r_knee: 0.6985, r_ankle_pitch: 0.3068, r_ankle_roll: -0.0298}
- beat: 4.75
  pose: {head_pan: -0.0325, head_tilt: 0.0088, l_shoulder_pitch: 0.0948, l_shoulder_roll: 0.2445, l_elbow: 1.3103, r_shoulder_pitch: 0.1285, r_shoulder_roll: -0.2482, r_elbow: 1.2739, l_hip_yaw: -0.0693,
    l_hip_roll: -0.1111, l_hip_pitch: 0.5112, l_knee: 0.5801, l_ankle_pitch: 0.2356, l_ankle_roll: 0.0682, r_hip_yaw: -0.0536, r_hip_roll: -0.0178, r_hip_pitch: 0.562, r_knee: 0.7069, r_ankle_pitch: 0.3106,
    r_ankle_roll: -0.0264}
- beat: 4.875
  pose: {head_pan: -0.032, head_tilt: 0.0134, l_shoulder_pitch: 0.1044, l_shoulder_roll: 0.2409, l_elbow: 1.3044, r_shoulder_pitch: 0.1375, r_shoulder_roll: -0.2502, r_elbow: 1.2629, l_hip_yaw: -0.0761,
    l_hip_roll: -0.1127, l_hip_pitch: 0.513, l_knee: 0.5773, l_ankle_pitch: 0.2322, l_ankle_roll: 0.0687, r_hip_yaw: -0.0604, r_hip_roll: -0.0196, r_hip_pitch: 0.5644, r_knee: 0.7098, r_ankle_pitch: 0.3122,
    r_ankle_roll: -0.0257}
- beat: 5
  pose: {head_pan: -0.0311, head_tilt: 0.0151, l_shoulder_pitch: 0.1131, l_shoulder_roll: 0.2383, l_elbow: 1.303, r_shoulder_pitch: 0.1422, r_shoulder_roll: -0.2543, r_elbow: 1.2567, l_hip_yaw: -0.0838,
    l_hip_roll: -0.1117, l_hip_pitch: 0.5149, l_knee: 0.5763, l_ankle_pitch: 0.2297, l_ankle_roll: 0.0684, r_hip_yaw: -0.068, r_hip_roll: -0.0188, r_hip_pitch: 0.5647, r_knee: 0.7108, r_ankle_pitch: 0.3135,
    r_ankle_roll: -0.0258}
- beat: 5.125
  pose: {head_pan: -0.0299, head_tilt: 0.0153, l_shoulder_pitch: 0.1203, l_shoulder_roll: 0.2352, l_elbow: 1.3044, r_shoulder_pitch: 0.1428, r_shoulder_roll: -0.2604, r_elbow: 1.2538, l_hip_yaw: -0.094,
    l_hip_roll: -0.1093, l_hip_pitch: 0.5171, l_knee: 0.5757, l_ankle_pitch: 0.2273, l_ankle_roll: 0.0676, r_hip_yaw: -0.0783, r_hip_roll: -0.0167, r_hip_pitch: 0.5637, r_knee: 0.7113, r_ankle_pitch: 0.3152,
    r_ankle_roll: -0.0263}
- beat: 5.25
  pose: {head_pan: -0.0284, head_tilt: 0.0127, l_shoulder_pitch: 0.1236, l_shoulder_roll: 0.2295, l_elbow: 1.3176, r_shoulder_pitch: 0.134, r_shoulder_roll: -0.2708, r_elbow: 1.2597, l_hip_yaw: -0.1126,
    l_hip_roll: -0.1039, l_hip_pitch: 0.521, l_knee: 0.5754, l_ankle_pitch: 0.2235, l_ankle_roll: 0.0659, r_hip_yaw: -0.0969, r_hip_roll: -0.0118, r_hip_pitch: 0.5611, r_knee: 0.7112, r_ankle_pitch: 0.3183,
    r_ankle_roll: -0.0275}
- beat: 5.375
  pose: {head_pan: -0.0275, head_tilt: 0.0029, l_shoulder_pitch: 0.1109, l_shoulder_roll: 0.2238, l_elbow: 1.3826, r_shoulder_pitch: 0.1117, r_shoulder_roll: -0.2785, r_elbow: 1.2942, l_hip_yaw: -0.1363,
    l_hip_roll: -0.0935, l_hip_pitch: 0.5287, l_knee: 0.5763, l_ankle_pitch: 0.219, l_ankle_roll: 0.0624, r_hip_yaw: -0.1205, r_hip_roll: -0.0022, r_hip_pitch: 0.5579, r_knee: 0.7078, r_ankle_pitch: 0.3205,
    r_ankle_roll: -0.0302}
- beat: 5.5
  pose: {head_pan: -0.0232, head_tilt: -0.0085, l_shoulder_pitch: 0.1132, l_shoulder_roll: 0.2413, l_elbow: 1.5086, r_shoulder_pitch: 0.1143, r_shoulder_roll: -0.2727, r_elbow: 1.3367, l_hip_yaw: -0.1547,
    l_hip_roll: -0.0785, l_hip_pitch: 0.541, l_knee: 0.579, l_ankle_pitch: 0.214, l_ankle_roll: 0.0569, r_hip_yaw: -0.1386, r_hip_roll: 0.0121, r_hip_pitch: 0.5577, r_knee: 0.6994, r_ankle_pitch: 0.3171,
    r_ankle_roll: -0.035}
- beat: 5.625
  pose: {head_pan: -0.014, head_tilt: -0.0112, l_shoulder_pitch: 0.1153, l_shoulder_roll: 0.2919, l_elbow: 1.5487, r_shoulder_pitch: 0.1522, r_shoulder_roll: -0.2845, r_elbow: 1.3021, l_hip_yaw: -0.16,
    l_hip_roll: -0.0668, l_hip_pitch: 0.5523, l_knee: 0.5817, l_ankle_pitch: 0.2107, l_ankle_roll: 0.0524, r_hip_yaw: -0.1435, r_hip_roll: 0.0235, r_hip_pitch: 0.561, r_knee: 0.6905, r_ankle_pitch: 0.3104,
    r_ankle_roll: -0.0393}
- beat: 5.75
  pose: {head_pan: -0.0123, head_tilt: -0.0087, l_shoulder_pitch: 0.0754, l_shoulder_roll: 0.3225, l_elbow: 1.4874, r_shoulder_pitch: 0.1758, r_shoulder_roll: -0.3079, r_elbow: 1.2224, l_hip_yaw: -0.154,
    l_hip_roll: -0.0606, l_hip_pitch: 0.5577, l_knee: 0.5852, l_ankle_pitch: 0.2124, l_ankle_roll: 0.0505, r_hip_yaw: -0.1371, r_hip_roll: 0.0299, r_hip_pitch: 0.5626, r_knee: 0.6826, r_ankle_pitch: 0.3047,
    r_ankle_roll: -0.0415}
- beat: 5.875
  pose: {head_pan: -0.0146, head_tilt: -0.0073, l_shoulder_pitch: 0.0366, l_shoulder_roll: 0.3246, l_elbow: 1.4319, r_shoulder_pitch: 0.1815, r_shoulder_roll: -0.316, r_elbow: 1.1708, l_hip_yaw: -0.1463,
    l_hip_roll: -0.0597, l_hip_pitch: 0.5587, l_knee: 0.5869, l_ankle_pitch: 0.2148, l_ankle_roll: 0.0506, r_hip_yaw: -0.1292, r_hip_roll: 0.0312, r_hip_pitch: 0.5635, r_knee: 0.679, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0419}
- beat: 6
  pose: {head_pan: -0.0165, head_tilt: -0.007, l_shoulder_pitch: 0.0112, l_shoulder_roll: 0.3196, l_elbow: 1.4024, r_shoulder_pitch: 0.1812, r_shoulder_roll: -0.3168, r_elbow: 1.1446, l_hip_yaw: -0.1405,
    l_hip_roll: -0.0605, l_hip_pitch: 0.5585, l_knee: 0.5874, l_ankle_pitch: 0.2165, l_ankle_roll: 0.0511, r_hip_yaw: -0.1232, r_hip_roll: 0.0306, r_hip_pitch: 0.5644, r_knee: 0.6776, r_ankle_pitch: 0.3005,
    r_ankle_roll: -0.0416}
- beat: 6.125
  pose: {head_pan: -0.0181, head_tilt: -0.0077, l_shoulder_pitch: -0.0157, l_shoulder_roll: 0.3091, l_elbow: 1.3805, r_shoulder_pitch: 0.1765, r_shoulder_roll: -0.3141, r_elbow: 1.1248, l_hip_yaw: -0.133,
    l_hip_roll: -0.0625, l_hip_pitch: 0.5577, l_knee: 0.5876, l_ankle_pitch: 0.2184, l_ankle_roll: 0.0521, r_hip_yaw: -0.1155, r_hip_roll: 0.0289, r_hip_pitch: 0.5658, r_knee: 0.6766, r_ankle_pitch: 0.2991,
    r_ankle_roll: -0.0409}
- beat: 6.25
  pose: {head_pan: -0.02, head_tilt: -0.0109, l_shoulder_pitch: -0.0618, l_shoulder_roll: 0.2861, l_elbow: 1.3565, r_shoulder_pitch: 0.1595, r_shoulder_roll: -0.3062, r_elbow: 1.1025, l_hip_yaw: -0.1169,
    l_hip_roll: -0.0662, l_hip_pitch: 0.5565, l_knee: 0.5884, l_ankle_pitch: 0.2226, l_ankle_roll: 0.0539, r_hip_yaw: -0.0992, r_hip_roll: 0.0257, r_hip_pitch: 0.5687, r_knee: 0.6741, r_ankle_pitch: 0.2958,
    r_ankle_roll: -0.0397}
- beat: 6.375
  pose: {head_pan: -0.0198, head_tilt: -0.0208, l_shoulder_pitch: -0.1203, l_shoulder_roll: 0.2548, l_elbow: 1.3433, r_shoulder_pitch: 0.1091, r_shoulder_roll: -0.2921, r_elbow: 1.0894, l_hip_yaw: -0.0843,
    l_hip_roll: -0.0669, l_hip_pitch: 0.5582, l_knee: 0.5944, l_ankle_pitch: 0.232, l_ankle_roll: 0.0549, r_hip_yaw: -0.0659, r_hip_roll: 0.0259, r_hip_pitch: 0.5732, r_knee: 0.6632, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0396}
- beat: 6.5
  pose: {head_pan: -0.015, head_tilt: -0.0366, l_shoulder_pitch: -0.1235, l_shoulder_roll: 0.2702, l_elbow: 1.3437, r_shoulder_pitch: 0.035, r_shoulder_roll: -0.2861, r_elbow: 1.0802, l_hip_yaw: -0.0404,
    l_hip_roll: -0.0652, l_hip_pitch: 0.5624, l_knee: 0.6038, l_ankle_pitch: 0.2434, l_ankle_roll: 0.0545, r_hip_yaw: -0.0213, r_hip_roll: 0.0282, r_hip_pitch: 0.5798, r_knee: 0.647, r_ankle_pitch: 0.2689,
    r_ankle_roll: -0.0409}
- beat: 6.625
  pose: {head_pan: -0.0094, head_tilt: -0.05, l_shoulder_pitch: -0.0453, l_shoulder_roll: 0.3366, l_elbow: 1.3398, r_shoulder_pitch: -0.0034, r_shoulder_roll: -0.303, r_elbow: 1.0772, l_hip_yaw: -0.0003,
    l_hip_roll: -0.0823, l_hip_pitch: 0.5526, l_knee: 0.6012, l_ankle_pitch: 0.2492, l_ankle_roll: 0.0592, r_hip_yaw: 0.0187, r_hip_roll: 0.0112, r_hip_pitch: 0.5879, r_knee: 0.6509, r_ankle_pitch: 0.2629,
    r_ankle_roll: -0.0361}
- beat: 6.75
  pose: {head_pan: -0.0096, head_tilt: -0.056, l_shoulder_pitch: 0.0207, l_shoulder_roll: 0.3846, l_elbow: 1.3226, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.3066, r_elbow: 1.0701, l_hip_yaw: 0.0266,
    l_hip_roll: -0.099, l_hip_pitch: 0.5366, l_knee: 0.5975, l_ankle_pitch: 0.2545, l_ankle_roll: 0.0638, r_hip_yaw: 0.0449, r_hip_roll: -0.0058, r_hip_pitch: 0.589, r_knee: 0.661, r_ankle_pitch: 0.2647,
    r_ankle_roll: -0.0312}
- beat: 6.875
  pose: {head_pan: -0.0112, head_tilt: -0.0569, l_shoulder_pitch: 0.0501, l_shoulder_roll: 0.4052, l_elbow: 1.313, r_shoulder_pitch: -0.0272, r_shoulder_roll: -0.2999, r_elbow: 1.067, l_hip_yaw: 0.0387,
    l_hip_roll: -0.1092, l_hip_pitch: 0.5251, l_knee: 0.5946, l_ankle_pitch: 0.2575, l_ankle_roll: 0.0666, r_hip_yaw: 0.0563, r_hip_roll: -0.0162, r_hip_pitch: 0.5878, r_knee: 0.6695, r_ankle_pitch: 0.2686,
    r_ankle_roll: -0.0281}
- beat: 7
  pose: {head_pan: -0.0123, head_tilt: -0.0562, l_shoulder_pitch: 0.0639, l_shoulder_roll: 0.4141, l_elbow: 1.3095, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.2939, r_elbow: 1.0673, l_hip_yaw: 0.0431,
    l_hip_roll: -0.1148, l_hip_pitch: 0.5192, l_knee: 0.5924, l_ankle_pitch: 0.2585, l_ankle_roll: 0.0681, r_hip_yaw: 0.0605, r_hip_roll: -0.0218, r_hip_pitch: 0.5873, r_knee: 0.6746, r_ankle_pitch: 0.2714,
    r_ankle_roll: -0.0265}
- beat: 7.125
  pose: {head_pan: -0.0135, head_tilt: -0.0545, l_shoulder_pitch: 0.0758, l_shoulder_roll: 0.4191, l_elbow: 1.3069, r_shoulder_pitch: -0.0412, r_shoulder_roll: -0.2872, r_elbow: 1.0692, l_hip_yaw: 0.0441,
    l_hip_roll: -0.1191, l_hip_pitch: 0.5156, l_knee: 0.59, l_ankle_pitch: 0.2582, l_ankle_roll: 0.0692, r_hip_yaw: 0.0613, r_hip_roll: -0.0262, r_hip_pitch: 0.5877, r_knee: 0.679, r_ankle_pitch: 0.2739,
    r_ankle_roll: -0.0252}
- beat: 7.25
  pose: {head_pan: -0.0155, head_tilt: -0.0507, l_shoulder_pitch: 0.0943, l_shoulder_roll: 0.419, l_elbow: 1.2997, r_shoulder_pitch: -0.0515, r_shoulder_roll: -0.2762, r_elbow: 1.071, l_hip_yaw: 0.0391,
    l_hip_roll: -0.1233, l_hip_pitch: 0.5143, l_knee: 0.5859, l_ankle_pitch: 0.2554, l_ankle_roll: 0.0704, r_hip_yaw: 0.0564, r_hip_roll: -0.0305, r_hip_pitch: 0.5897, r_knee: 0.6844, r_ankle_pitch: 0.2772,
    r_ankle_roll: -0.024}
- beat: 7.375
  pose: {head_pan: -0.0186, head_tilt: -0.0456, l_shoulder_pitch: 0.1128, l_shoulder_roll: 0.3846, l_elbow: 1.271, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.2696, r_elbow: 1.0611, l_hip_yaw: 0.0123,
    l_hip_roll: -0.1231, l_hip_pitch: 0.5231, l_knee: 0.5786, l_ankle_pitch: 0.2448, l_ankle_roll: 0.0708, r_hip_yaw: 0.03, r_hip_roll: -0.0302, r_hip_pitch: 0.5956, r_knee: 0.6893, r_ankle_pitch: 0.2816,
    r_ankle_roll: -0.0239}
- beat: 7.5
  pose: {head_pan: -0.0219, head_tilt: -0.0433, l_shoulder_pitch: 0.0906, l_shoulder_roll: 0.2927, l_elbow: 1.2186, r_shoulder_pitch: -0.0445, r_shoulder_roll: -0.2948, r_elbow: 1.0374, l_hip_yaw: -0.041,
    l_hip_roll: -0.117, l_hip_pitch: 0.5393, l_knee: 0.5689, l_ankle_pitch: 0.2274, l_ankle_roll: 0.0706, r_hip_yaw: -0.0224, r_hip_roll: -0.0243, r_hip_pitch: 0.6012, r_knee: 0.695, r_ankle_pitch: 0.2903,
    r_ankle_roll: -0.024}
- beat: 7.625
  pose: {head_pan: -0.0236, head_tilt: -0.0375, l_shoulder_pitch: 0.0535, l_shoulder_roll: 0.2499, l_elbow: 1.1823, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.3308, r_elbow: 1.0326, l_hip_yaw: -0.1062,
    l_hip_roll: -0.0954, l_hip_pitch: 0.5592, l_knee: 0.5651, l_ankle_pitch: 0.2108, l_ankle_roll: 0.0644, r_hip_yaw: -0.0872, r_hip_roll: -0.0039, r_hip_pitch: 0.5988, r_knee: 0.6935, r_ankle_pitch: 0.2985,
    r_ankle_roll: -0.0289}
- beat: 7.75
  pose: {head_pan: -0.0216, head_tilt: -0.0277, l_shoulder_pitch: 0.0313, l_shoulder_roll: 0.2703, l_elbow: 1.1664, r_shoulder_pitch: -0.002, r_shoulder_roll: -0.3445, r_elbow: 1.0278, l_hip_yaw: -0.1577,
    l_hip_roll: -0.0734, l_hip_pitch: 0.5727, l_knee: 0.5654, l_ankle_pitch: 0.2001, l_ankle_roll: 0.0565, r_hip_yaw: -0.1389, r_hip_roll: 0.0162, r_hip_pitch: 0.5919, r_knee: 0.6904, r_ankle_pitch: 0.3055,
    r_ankle_roll: -0.035}
- beat: 7.875
  pose: {head_pan: -0.0192, head_tilt: -0.021, l_shoulder_pitch: 0.0082, l_shoulder_roll: 0.2892, l_elbow: 1.1621, r_shoulder_pitch: 0.008, r_shoulder_roll: -0.3426, r_elbow: 1.0257, l_hip_yaw: -0.1859,
    l_hip_roll: -0.0595, l_hip_pitch: 0.5765, l_knee: 0.5683, l_ankle_pitch: 0.1975, l_ankle_roll: 0.0511, r_hip_yaw: -0.1675, r_hip_roll: 0.0286, r_hip_pitch: 0.5823, r_knee: 0.6879, r_ankle_pitch: 0.3108,
    r_ankle_roll: -0.0389}
- beat: 8
  pose: {head_pan: -0.0177, head_tilt: -0.0175, l_shoulder_pitch: -0.0098, l_shoulder_roll: 0.2996, l_elbow: 1.1627, r_shoulder_pitch: 0.0118, r_shoulder_roll: -0.3384, r_elbow: 1.027, l_hip_yaw: -0.2008,
    l_hip_roll: -0.0519, l_hip_pitch: 0.5767, l_knee: 0.5709, l_ankle_pitch: 0.1974, l_ankle_roll: 0.0481, r_hip_yaw: -0.1828, r_hip_roll: 0.0354, r_hip_pitch: 0.575, r_knee: 0.6864, r_ankle_pitch: 0.3145,
    r_ankle_roll: -0.041}
- beat: 8.125
  pose: {head_pan: -0.0162, head_tilt: -0.0147, l_shoulder_pitch: -0.0306, l_shoulder_roll: 0.3083, l_elbow: 1.1663, r_shoulder_pitch: 0.0143, r_shoulder_roll: -0.3333, r_elbow: 1.0302, l_hip_yaw: -0.2141,
    l_hip_roll: -0.0457, l_hip_pitch: 0.5755, l_knee: 0.5736, l_ankle_pitch: 0.1981, l_ankle_roll: 0.0456, r_hip_yaw: -0.1966, r_hip_roll: 0.0408, r_hip_pitch: 0.5669, r_knee: 0.6855, r_ankle_pitch: 0.3186,
    r_ankle_roll: -0.0427}
- beat: 8.25
  pose: {head_pan: -0.0139, head_tilt: -0.0113, l_shoulder_pitch: -0.068, l_shoulder_roll: 0.3181, l_elbow: 1.1763, r_shoulder_pitch: 0.0188, r_shoulder_roll: -0.3259, r_elbow: 1.036, l_hip_yaw: -0.2332,
    l_hip_roll: -0.0388, l_hip_pitch: 0.5712, l_knee: 0.5775, l_ankle_pitch: 0.2002, l_ankle_roll: 0.0426, r_hip_yaw: -0.2165, r_hip_roll: 0.0464, r_hip_pitch: 0.5536, r_knee: 0.6858, r_ankle_pitch: 0.3261,
    r_ankle_roll: -0.0442}
- beat: 8.375
  pose: {head_pan: -0.0107, head_tilt: -0.0091, l_shoulder_pitch: -0.123, l_shoulder_roll: 0.3114, l_elbow: 1.1942, r_shoulder_pitch: 0.0361, r_shoulder_roll: -0.3214, r_elbow: 1.037, l_hip_yaw: -0.2474,
    l_hip_roll: -0.0382, l_hip_pitch: 0.5604, l_knee: 0.5817, l_ankle_pitch: 0.2052, l_ankle_roll: 0.0423, r_hip_yaw: -0.2318, r_hip_roll: 0.0461, r_hip_pitch: 0.5372, r_knee: 0.6893, r_ankle_pitch: 0.336,
    r_ankle_roll: -0.0435}
- beat: 8.5
  pose: {head_pan: -0.0059, head_tilt: -0.0081, l_shoulder_pitch: -0.1595, l_shoulder_roll: 0.2723, l_elbow: 1.2127, r_shoulder_pitch: 0.0601, r_shoulder_roll: -0.3038, r_elbow: 1.0353, l_hip_yaw: -0.2303,
    l_hip_roll: -0.032, l_hip_pitch: 0.5524, l_knee: 0.5968, l_ankle_pitch: 0.2195, l_ankle_roll: 0.0411, r_hip_yaw: -0.2151, r_hip_roll: 0.0536, r_hip_pitch: 0.5215, r_knee: 0.6789, r_ankle_pitch: 0.3326,
    r_ankle_roll: -0.0459}
- beat: 8.625
  pose: {head_pan: -0.0053, head_tilt: -0.0099, l_shoulder_pitch: -0.1464, l_shoulder_roll: 0.25, l_elbow: 1.2516, r_shoulder_pitch: 0.0434, r_shoulder_roll: -0.2629, r_elbow: 1.0523, l_hip_yaw: -0.1826,
    l_hip_roll: -0.0037, l_hip_pitch: 0.5631, l_knee: 0.6275, l_ankle_pitch: 0.241, l_ankle_roll: 0.0325, r_hip_yaw: -0.1668, r_hip_roll: 0.0847, r_hip_pitch: 0.5135, r_knee: 0.6428, r_ankle_pitch: 0.3066,
    r_ankle_roll: -0.0573}
- beat: 8.75
  pose: {head_pan: -0.0078, head_tilt: -0.0155, l_shoulder_pitch: -0.1154, l_shoulder_roll: 0.2562, l_elbow: 1.291, r_shoulder_pitch: 0.0216, r_shoulder_roll: -0.2552, r_elbow: 1.0681, l_hip_yaw: -0.1317,
    l_hip_roll: 0.0052, l_hip_pitch: 0.5705, l_knee: 0.644, l_ankle_pitch: 0.2548, l_ankle_roll: 0.0302, r_hip_yaw: -0.115, r_hip_roll: 0.096, r_hip_pitch: 0.519, r_knee: 0.6216, r_ankle_pitch: 0.2849,
    r_ankle_roll: -0.0621}
- beat: 8.875
  pose: {head_pan: -0.009, head_tilt: -0.0185, l_shoulder_pitch: -0.0888, l_shoulder_roll: 0.2679, l_elbow: 1.3053, r_shoulder_pitch: 0.0149, r_shoulder_roll: -0.2619, r_elbow: 1.0731, l_hip_yaw: -0.0969,
    l_hip_roll: 0.0012, l_hip_pitch: 0.571, l_knee: 0.6483, l_ankle_pitch: 0.2613, l_ankle_roll: 0.0319, r_hip_yaw: -0.0797, r_hip_roll: 0.0932, r_hip_pitch: 0.5264, r_knee: 0.6153, r_ankle_pitch: 0.2737,
    r_ankle_roll: -0.0618}
- beat: 9
  pose: {head_pan: -0.0095, head_tilt: -0.0193, l_shoulder_pitch: -0.0724, l_shoulder_roll: 0.2758, l_elbow: 1.3074, r_shoulder_pitch: 0.0134, r_shoulder_roll: -0.2659, r_elbow: 1.0712, l_hip_yaw: -0.0762,
    l_hip_roll: -0.0035, l_hip_pitch: 0.5697, l_knee: 0.6495, l_ankle_pitch: 0.2647, l_ankle_roll: 0.0335, r_hip_yaw: -0.0588, r_hip_roll: 0.0891, r_hip_pitch: 0.531, r_knee: 0.6135, r_ankle_pitch: 0.2682,
    r_ankle_roll: -0.0608}
- beat: 9.125
  pose: {head_pan: -0.0102, head_tilt: -0.0193, l_shoulder_pitch: -0.0582, l_shoulder_roll: 0.2827, l_elbow: 1.3053, r_shoulder_pitch: 0.0127, r_shoulder_roll: -0.268, r_elbow: 1.0646, l_hip_yaw: -0.0556,
    l_hip_roll: -0.0095, l_hip_pitch: 0.5669, l_knee: 0.6498, l_ankle_pitch: 0.2682, l_ankle_roll: 0.0355, r_hip_yaw: -0.0381, r_hip_roll: 0.0836, r_hip_pitch: 0.5351, r_knee: 0.6129, r_ankle_pitch: 0.2637,
    r_ankle_roll: -0.0592}
- beat: 9.25
  pose: {head_pan: -0.0118, head_tilt: -0.0183, l_shoulder_pitch: -0.0406, l_shoulder_roll: 0.2913, l_elbow: 1.2976, r_shoulder_pitch: 0.0116, r_shoulder_roll: -0.2685, r_elbow: 1.0481, l_hip_yaw: -0.0207,
    l_hip_roll: -0.0217, l_hip_pitch: 0.5594, l_knee: 0.6492, l_ankle_pitch: 0.2744, l_ankle_roll: 0.0395, r_hip_yaw: -0.0032, r_hip_roll: 0.0719, r_hip_pitch: 0.5413, r_knee: 0.6141, r_ankle_pitch: 0.2579,
    r_ankle_roll: -0.0557}
- beat: 9.375
  pose: {head_pan: -0.015, head_tilt: -0.0155, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.3, l_elbow: 1.2823, r_shoulder_pitch: 0.0041, r_shoulder_roll: -0.2678, r_elbow: 1.0268, l_hip_yaw: 0.0315, l_hip_roll: -0.0453,
    l_hip_pitch: 0.5436, l_knee: 0.6439, l_ankle_pitch: 0.2829, l_ankle_roll: 0.047, r_hip_yaw: 0.0488, r_hip_roll: 0.0483, r_hip_pitch: 0.5508, r_knee: 0.6207, r_ankle_pitch: 0.2525, r_ankle_roll: -0.0481}
- beat: 9.5
  pose: {head_pan: -0.0192, head_tilt: -0.0113, l_shoulder_pitch: -0.038, l_shoulder_roll: 0.3182, l_elbow: 1.2683, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.2712, r_elbow: 1.0268, l_hip_yaw: 0.0819,
    l_hip_roll: -0.0708, l_hip_pitch: 0.5256, l_knee: 0.6358, l_ankle_pitch: 0.2906, l_ankle_roll: 0.0546, r_hip_yaw: 0.0988, r_hip_roll: 0.0218, r_hip_pitch: 0.5604, r_knee: 0.6303, r_ankle_pitch: 0.2499,
    r_ankle_roll: -0.0395}
- beat: 9.625
  pose: {head_pan: -0.0228, head_tilt: -0.0124, l_shoulder_pitch: -0.0514, l_shoulder_roll: 0.335, l_elbow: 1.2539, r_shoulder_pitch: -0.0746, r_shoulder_roll: -0.2584, r_elbow: 1.035, l_hip_yaw: 0.1049,
    l_hip_roll: -0.0808, l_hip_pitch: 0.5136, l_knee: 0.6332, l_ankle_pitch: 0.2968, l_ankle_roll: 0.0569, r_hip_yaw: 0.1213, r_hip_roll: 0.0111, r_hip_pitch: 0.5609, r_knee: 0.6356, r_ankle_pitch: 0.2514,
    r_ankle_roll: -0.0365}
- beat: 9.75
  pose: {head_pan: -0.025, head_tilt: -0.0165, l_shoulder_pitch: -0.0662, l_shoulder_roll: 0.3206, l_elbow: 1.2341, r_shoulder_pitch: -0.1082, r_shoulder_roll: -0.2368, r_elbow: 1.0358, l_hip_yaw: 0.103,
    l_hip_roll: -0.0861, l_hip_pitch: 0.5064, l_knee: 0.6289, l_ankle_pitch: 0.2972, l_ankle_roll: 0.0583, r_hip_yaw: 0.1192, r_hip_roll: 0.0058, r_hip_pitch: 0.5587, r_knee: 0.6424, r_ankle_pitch: 0.2576,
    r_ankle_roll: -0.0351}
- beat: 9.875
  pose: {head_pan: -0.026, head_tilt: -0.0214, l_shoulder_pitch: -0.0756, l_shoulder_roll: 0.2961, l_elbow: 1.2143, r_shoulder_pitch: -0.1194, r_shoulder_roll: -0.2272, r_elbow: 1.034, l_hip_yaw: 0.095,
    l_hip_roll: -0.092, l_hip_pitch: 0.5012, l_knee: 0.6233, l_ankle_pitch: 0.2948, l_ankle_roll: 0.0604, r_hip_yaw: 0.111, r_hip_roll: 0.0001, r_hip_pitch: 0.5578, r_knee: 0.6501, r_ankle_pitch: 0.2644,
    r_ankle_roll: -0.0331}
- beat: 10
  pose: {head_pan: -0.0265, head_tilt: -0.0251, l_shoulder_pitch: -0.0796, l_shoulder_roll: 0.2788, l_elbow: 1.1985, r_shoulder_pitch: -0.1207, r_shoulder_roll: -0.2252, r_elbow: 1.0335, l_hip_yaw: 0.0884,
    l_hip_roll: -0.0964, l_hip_pitch: 0.4982, l_knee: 0.6191, l_ankle_pitch: 0.2925, l_ankle_roll: 0.0621, r_hip_yaw: 0.1043, r_hip_roll: -0.0041, r_hip_pitch: 0.5577, r_knee: 0.6557, r_ankle_pitch: 0.2689,
    r_ankle_roll: -0.0316}
- beat: 10.125
  pose: {head_pan: -0.0269, head_tilt: -0.0289, l_shoulder_pitch: -0.0809, l_shoulder_roll: 0.2633, l_elbow: 1.1788, r_shoulder_pitch: -0.1177, r_shoulder_roll: -0.2266, r_elbow: 1.0336, l_hip_yaw: 0.0806,
    l_hip_roll: -0.1009, l_hip_pitch: 0.4961, l_knee: 0.6146, l_ankle_pitch: 0.2895, l_ankle_roll: 0.0639, r_hip_yaw: 0.0966, r_hip_roll: -0.0084, r_hip_pitch: 0.5581, r_knee: 0.6615, r_ankle_pitch: 0.2734,
    r_ankle_roll: -0.03}
- beat: 10.25
  pose: {head_pan: -0.027, head_tilt: -0.0342, l_shoulder_pitch: -0.0768, l_shoulder_roll: 0.2444, l_elbow: 1.1373, r_shoulder_pitch: -0.104, r_shoulder_roll: -0.2355, r_elbow: 1.0329, l_hip_yaw: 0.0655,
    l_hip_roll: -0.1079, l_hip_pitch: 0.4942, l_knee: 0.6069, l_ankle_pitch: 0.2833, l_ankle_roll: 0.0667, r_hip_yaw: 0.0815, r_hip_roll: -0.015, r_hip_pitch: 0.5598, r_knee: 0.6707, r_ankle_pitch: 0.2804,
    r_ankle_roll: -0.0274}
- beat: 10.375
  pose: {head_pan: -0.0252, head_tilt: -0.0381, l_shoulder_pitch: -0.0535, l_shoulder_roll: 0.2446, l_elbow: 1.0446, r_shoulder_pitch: -0.061, r_shoulder_roll: -0.2677, r_elbow: 1.0186, l_hip_yaw: 0.0367,
    l_hip_roll: -0.1143, l_hip_pitch: 0.4948, l_knee: 0.5975, l_ankle_pitch: 0.2729, l_ankle_roll: 0.0696, r_hip_yaw: 0.0527, r_hip_roll: -0.021, r_hip_pitch: 0.5615, r_knee: 0.6825, r_ankle_pitch: 0.2901,
    r_ankle_roll: -0.0251}
- beat: 10.5
  pose: {head_pan: -0.021, head_tilt: -0.037, l_shoulder_pitch: -0.0224, l_shoulder_roll: 0.2715, l_elbow: 0.8991, r_shoulder_pitch: -0.0031, r_shoulder_roll: -0.3225, r_elbow: 0.9815, l_hip_yaw: -0.0009,
    l_hip_roll: -0.1138, l_hip_pitch: 0.4938, l_knee: 0.5928, l_ankle_pitch: 0.2646, l_ankle_roll: 0.07, r_hip_yaw: 0.0148, r_hip_roll: -0.02, r_hip_pitch: 0.5545, r_knee: 0.6923, r_ankle_pitch: 0.3023,
    r_ankle_roll: -0.0251}
- beat: 10.625
  pose: {head_pan: -0.0164, head_tilt: -0.0264, l_shoulder_pitch: -0.0081, l_shoulder_roll: 0.2983, l_elbow: 0.7536, r_shoulder_pitch: 0.034, r_shoulder_roll: -0.372, r_elbow: 0.9342, l_hip_yaw: -0.0301,
    l_hip_roll: -0.1098, l_hip_pitch: 0.4938, l_knee: 0.5916, l_ankle_pitch: 0.2602, l_ankle_roll: 0.069, r_hip_yaw: -0.0147, r_hip_roll: -0.0159, r_hip_pitch: 0.5469, r_knee: 0.6967, r_ankle_pitch: 0.3112,
    r_ankle_roll: -0.0262}
- beat: 10.75
  pose: {head_pan: -0.0124, head_tilt: -0.016, l_shoulder_pitch: -0.0137, l_shoulder_roll: 0.3115, l_elbow: 0.6494, r_shoulder_pitch: 0.0514, r_shoulder_roll: -0.3966, r_elbow: 0.8799, l_hip_yaw: -0.0404,
    l_hip_roll: -0.1102, l_hip_pitch: 0.493, l_knee: 0.5899, l_ankle_pitch: 0.2588, l_ankle_roll: 0.0693, r_hip_yaw: -0.0251, r_hip_roll: -0.0164, r_hip_pitch: 0.5448, r_knee: 0.6997, r_ankle_pitch: 0.3158,
    r_ankle_roll: -0.0258}
- beat: 10.875
  pose: {head_pan: -0.0098, head_tilt: -0.0108, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.3171, l_elbow: 0.5927, r_shoulder_pitch: 0.0578, r_shoulder_roll: -0.3985, r_elbow: 0.8391, l_hip_yaw: -0.038,
    l_hip_roll: -0.1107, l_hip_pitch: 0.4913, l_knee: 0.5902, l_ankle_pitch: 0.2605, l_ankle_roll: 0.0693, r_hip_yaw: -0.0227, r_hip_roll: -0.0168, r_hip_pitch: 0.5438, r_knee: 0.6998, r_ankle_pitch: 0.3166,
    r_ankle_roll: -0.0258}
- beat: 11
  pose: {head_pan: -0.0083, head_tilt: -0.0084, l_shoulder_pitch: -0.0369, l_shoulder_roll: 0.3196, l_elbow: 0.5641, r_shoulder_pitch: 0.0586, r_shoulder_roll: -0.3918, r_elbow: 0.8141, l_hip_yaw: -0.0324,
    l_hip_roll: -0.1099, l_hip_pitch: 0.4902, l_knee: 0.5917, l_ankle_pitch: 0.263, l_ankle_roll: 0.0689, r_hip_yaw: -0.0171, r_hip_roll: -0.016, r_hip_pitch: 0.543, r_knee: 0.6981, r_ankle_pitch: 0.3156,
    r_ankle_roll: -0.0262}
- beat: 11.125
  pose: {head_pan: -0.0069, head_tilt: -0.0061, l_shoulder_pitch: -0.0475, l_shoulder_roll: 0.3213, l_elbow: 0.539, r_shoulder_pitch: 0.0566, r_shoulder_roll: -0.3806, r_elbow: 0.7894, l_hip_yaw: -0.0245,
    l_hip_roll: -0.1082, l_hip_pitch: 0.4893, l_knee: 0.5941, l_ankle_pitch: 0.2663, l_ankle_roll: 0.0681, r_hip_yaw: -0.0092, r_hip_roll: -0.0142, r_hip_pitch: 0.542, r_knee: 0.6951, r_ankle_pitch: 0.3136,
    r_ankle_roll: -0.0271}
- beat: 11.25
  pose: {head_pan: -0.0048, head_tilt: -0.0025, l_shoulder_pitch: -0.0638, l_shoulder_roll: 0.3225, l_elbow: 0.5034, r_shoulder_pitch: 0.0462, r_shoulder_roll: -0.3558, r_elbow: 0.7478, l_hip_yaw: -0.0078,
    l_hip_roll: -0.1045, l_hip_pitch: 0.4877, l_knee: 0.5992, l_ankle_pitch: 0.2731, l_ankle_roll: 0.0664, r_hip_yaw: 0.0076, r_hip_roll: -0.0104, r_hip_pitch: 0.5403, r_knee: 0.6886, r_ankle_pitch: 0.3091,
    r_ankle_roll: -0.0289}
- beat: 11.375
  pose: {head_pan: -0.0028, head_tilt: 0.0018, l_shoulder_pitch: -0.0762, l_shoulder_roll: 0.3177, l_elbow: 0.4722, r_shoulder_pitch: 0.0114, r_shoulder_roll: -0.3176, r_elbow: 0.6815, l_hip_yaw: 0.0242,
    l_hip_roll: -0.1011, l_hip_pitch: 0.4813, l_knee: 0.6071, l_ankle_pitch: 0.2857, l_ankle_roll: 0.0644, r_hip_yaw: 0.0393, r_hip_roll: -0.0072, r_hip_pitch: 0.5367, r_knee: 0.6804, r_ankle_pitch: 0.3027,
    r_ankle_roll: -0.0307}
- beat: 11.5
  pose: {head_pan: -0.0032, head_tilt: 0.0066, l_shoulder_pitch: -0.0603, l_shoulder_roll: 0.3106, l_elbow: 0.4784, r_shoulder_pitch: -0.0368, r_shoulder_roll: -0.2874, r_elbow: 0.5993, l_hip_yaw: 0.068,
    l_hip_roll: -0.1024, l_hip_pitch: 0.4684, l_knee: 0.6145, l_ankle_pitch: 0.3009, l_ankle_roll: 0.0638, r_hip_yaw: 0.0825, r_hip_roll: -0.0093, r_hip_pitch: 0.533, r_knee: 0.6758, r_ankle_pitch: 0.2968,
    r_ankle_roll: -0.0304}
- beat: 11.625
  pose: {head_pan: -0.0068, head_tilt: 0.0118, l_shoulder_pitch: -0.0093, l_shoulder_roll: 0.3062, l_elbow: 0.5099, r_shoulder_pitch: -0.0677, r_shoulder_roll: -0.2664, r_elbow: 0.5266, l_hip_yaw: 0.1129,
    l_hip_roll: -0.108, l_hip_pitch: 0.4548, l_knee: 0.6185, l_ankle_pitch: 0.313, l_ankle_roll: 0.0645, r_hip_yaw: 0.1267, r_hip_roll: -0.0164, r_hip_pitch: 0.5329, r_knee: 0.6755, r_ankle_pitch: 0.291,
    r_ankle_roll: -0.0281}
- beat: 11.75
  pose: {head_pan: -0.0121, head_tilt: 0.0169, l_shoulder_pitch: 0.0363, l_shoulder_roll: 0.3008, l_elbow: 0.5563, r_shoulder_pitch: -0.0827, r_shoulder_roll: -0.2539, r_elbow: 0.4978, l_hip_yaw: 0.1483,
    l_hip_roll: -0.1148, l_hip_pitch: 0.4423, l_knee: 0.6198, l_ankle_pitch: 0.3213, l_ankle_roll: 0.0659, r_hip_yaw: 0.1613, r_hip_roll: -0.0249, r_hip_pitch: 0.5335, r_knee: 0.6782, r_ankle_pitch: 0.2876,
    r_ankle_roll: -0.0249}
- beat: 11.875
  pose: {head_pan: -0.016, head_tilt: 0.0212, l_shoulder_pitch: 0.0628, l_shoulder_roll: 0.2981, l_elbow: 0.6, r_shoulder_pitch: -0.0894, r_shoulder_roll: -0.2473, r_elbow: 0.4975, l_hip_yaw: 0.1681, l_hip_roll: -0.1186,
    l_hip_pitch: 0.4368, l_knee: 0.6204, l_ankle_pitch: 0.3252, l_ankle_roll: 0.0667, r_hip_yaw: 0.1807, r_hip_roll: -0.0298, r_hip_pitch: 0.5351, r_knee: 0.6792, r_ankle_pitch: 0.2847, r_ankle_roll: -0.0229}
- beat: 12
  pose: {head_pan: -0.0177, head_tilt: 0.0239, l_shoulder_pitch: 0.0772, l_shoulder_roll: 0.297, l_elbow: 0.6312, r_shoulder_pitch: -0.0917, r_shoulder_roll: -0.2434, r_elbow: 0.5027, l_hip_yaw: 0.1772,
    l_hip_roll: -0.1201, l_hip_pitch: 0.4356, l_knee: 0.6208, l_ankle_pitch: 0.3264, l_ankle_roll: 0.067, r_hip_yaw: 0.1897, r_hip_roll: -0.032, r_hip_pitch: 0.5368, r_knee: 0.6789, r_ankle_pitch: 0.2824,
    r_ankle_roll: -0.022}
- beat: 12.125
  pose: {head_pan: -0.0188, head_tilt: 0.0265, l_shoulder_pitch: 0.0905, l_shoulder_roll: 0.296, l_elbow: 0.665, r_shoulder_pitch: -0.0927, r_shoulder_roll: -0.2393, r_elbow: 0.5089, l_hip_yaw: 0.1843,
    l_hip_roll: -0.121, l_hip_pitch: 0.4358, l_knee: 0.6213, l_ankle_pitch: 0.327, l_ankle_roll: 0.0672, r_hip_yaw: 0.1968, r_hip_roll: -0.0333, r_hip_pitch: 0.5388, r_knee: 0.678, r_ankle_pitch: 0.2798,
    r_ankle_roll: -0.0214}
- beat: 12.25
  pose: {head_pan: -0.0192, head_tilt: 0.0303, l_shoulder_pitch: 0.1091, l_shoulder_roll: 0.2947, l_elbow: 0.7287, r_shoulder_pitch: -0.0911, r_shoulder_roll: -0.2318, r_elbow: 0.5197, l_hip_yaw: 0.1914,
    l_hip_roll: -0.1211, l_hip_pitch: 0.4387, l_knee: 0.6223, l_ankle_pitch: 0.3268, l_ankle_roll: 0.0671, r_hip_yaw: 0.204, r_hip_roll: -0.0339, r_hip_pitch: 0.5423, r_knee: 0.6752, r_ankle_pitch: 0.2752,
    r_ankle_roll: -0.021}
- beat: 12.375
  pose: {head_pan: -0.0174, head_tilt: 0.0354, l_shoulder_pitch: 0.1216, l_shoulder_roll: 0.2927, l_elbow: 0.8591, r_shoulder_pitch: -0.0782, r_shoulder_roll: -0.2223, r_elbow: 0.534, l_hip_yaw: 0.187,
    l_hip_roll: -0.118, l_hip_pitch: 0.4497, l_knee: 0.6236, l_ankle_pitch: 0.3225, l_ankle_roll: 0.0665, r_hip_yaw: 0.2001, r_hip_roll: -0.0306, r_hip_pitch: 0.548, r_knee: 0.669, r_ankle_pitch: 0.2686,
    r_ankle_roll: -0.0219}
- beat: 12.5
  pose: {head_pan: -0.0142, head_tilt: 0.0426, l_shoulder_pitch: 0.1239, l_shoulder_roll: 0.2793, l_elbow: 1.0721, r_shoulder_pitch: -0.0542, r_shoulder_roll: -0.2325, r_elbow: 0.5607, l_hip_yaw: 0.1569,
    l_hip_roll: -0.1173, l_hip_pitch: 0.4678, l_knee: 0.6189, l_ankle_pitch: 0.3089, l_ankle_roll: 0.0681, r_hip_yaw: 0.1711, r_hip_roll: -0.0283, r_hip_pitch: 0.5571, r_knee: 0.6666, r_ankle_pitch: 0.2663,
    r_ankle_roll: -0.0221}
- beat: 12.625
  pose: {head_pan: -0.0115, head_tilt: 0.0441, l_shoulder_pitch: 0.181, l_shoulder_roll: 0.2559, l_elbow: 1.3031, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.2678, r_elbow: 0.6136, l_hip_yaw: 0.1041,
    l_hip_roll: -0.116, l_hip_pitch: 0.4903, l_knee: 0.6097, l_ankle_pitch: 0.2876, l_ankle_roll: 0.0703, r_hip_yaw: 0.1196, r_hip_roll: -0.0247, r_hip_pitch: 0.5672, r_knee: 0.6683, r_ankle_pitch: 0.2683,
    r_ankle_roll: -0.0223}
- beat: 12.75
  pose: {head_pan: -0.0087, head_tilt: 0.0367, l_shoulder_pitch: 0.2855, l_shoulder_roll: 0.2247, l_elbow: 1.4862, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.3048, r_elbow: 0.652, l_hip_yaw: 0.0527,
    l_hip_roll: -0.1153, l_hip_pitch: 0.5058, l_knee: 0.6001, l_ankle_pitch: 0.2683, l_ankle_roll: 0.0723, r_hip_yaw: 0.0689, r_hip_roll: -0.0226, r_hip_pitch: 0.573, r_knee: 0.6746, r_ankle_pitch: 0.2745,
    r_ankle_roll: -0.0218}
- beat: 12.875
  pose: {head_pan: -0.0066, head_tilt: 0.0281, l_shoulder_pitch: 0.3576, l_shoulder_roll: 0.1986, l_elbow: 1.5968, r_shoulder_pitch: -0.0402, r_shoulder_roll: -0.3287, r_elbow: 0.6643, l_hip_yaw: 0.0216,
    l_hip_roll: -0.1161, l_hip_pitch: 0.5101, l_knee: 0.5943, l_ankle_pitch: 0.2582, l_ankle_roll: 0.0739, r_hip_yaw: 0.038, r_hip_roll: -0.0228, r_hip_pitch: 0.573, r_knee: 0.6815, r_ankle_pitch: 0.2814,
    r_ankle_roll: -0.0208}
- beat: 13
  pose: {head_pan: -0.0056, head_tilt: 0.022, l_shoulder_pitch: 0.3945, l_shoulder_roll: 0.1841, l_elbow: 1.6548, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.3406, r_elbow: 0.6673, l_hip_yaw: 0.0057,
    l_hip_roll: -0.1161, l_hip_pitch: 0.5101, l_knee: 0.592, l_ankle_pitch: 0.2544, l_ankle_roll: 0.0745, r_hip_yaw: 0.0219, r_hip_roll: -0.0226, r_hip_pitch: 0.5707, r_knee: 0.6857, r_ankle_pitch: 0.2863,
    r_ankle_roll: -0.0204}
- beat: 13.125
  pose: {head_pan: -0.0047, head_tilt: 0.016, l_shoulder_pitch: 0.4256, l_shoulder_roll: 0.1726, l_elbow: 1.7049, r_shoulder_pitch: -0.0418, r_shoulder_roll: -0.3502, r_elbow: 0.6694, l_hip_yaw: -0.0086,
    l_hip_roll: -0.1154, l_hip_pitch: 0.5089, l_knee: 0.591, l_ankle_pitch: 0.2519, l_ankle_roll: 0.0747, r_hip_yaw: 0.0074, r_hip_roll: -0.0218, r_hip_pitch: 0.5667, r_knee: 0.6893, r_ankle_pitch: 0.2913,
    r_ankle_roll: -0.0203}
- beat: 13.25
  pose: {head_pan: -0.0036, head_tilt: 0.0064, l_shoulder_pitch: 0.4654, l_shoulder_roll: 0.161, l_elbow: 1.7686, r_shoulder_pitch: -0.0456, r_shoulder_roll: -0.3603, r_elbow: 0.6735, l_hip_yaw: -0.0296,
    l_hip_roll: -0.1124, l_hip_pitch: 0.5052, l_knee: 0.5916, l_ankle_pitch: 0.2504, l_ankle_roll: 0.0741, r_hip_yaw: -0.0141, r_hip_roll: -0.0186, r_hip_pitch: 0.5572, r_knee: 0.6936, r_ankle_pitch: 0.2994,
    r_ankle_roll: -0.021}
- beat: 13.375
  pose: {head_pan: -0.002, head_tilt: -0.0042, l_shoulder_pitch: 0.4961, l_shoulder_roll: 0.164, l_elbow: 1.8089, r_shoulder_pitch: -0.0591, r_shoulder_roll: -0.3597, r_elbow: 0.6862, l_hip_yaw: -0.056,
    l_hip_roll: -0.1028, l_hip_pitch: 0.4972, l_knee: 0.5981, l_ankle_pitch: 0.2535, l_ankle_roll: 0.0708, r_hip_yaw: -0.0415, r_hip_roll: -0.0089, r_hip_pitch: 0.5367, r_knee: 0.6952, r_ankle_pitch: 0.3104,
    r_ankle_roll: -0.0242}
- beat: 13.5
  pose: {head_pan: -0.002, head_tilt: -0.0112, l_shoulder_pitch: 0.5043, l_shoulder_roll: 0.1811, l_elbow: 1.7985, r_shoulder_pitch: -0.0796, r_shoulder_roll: -0.3418, r_elbow: 0.7055, l_hip_yaw: -0.0794,
    l_hip_roll: -0.0845, l_hip_pitch: 0.4887, l_knee: 0.6126, l_ankle_pitch: 0.2625, l_ankle_roll: 0.064, r_hip_yaw: -0.0663, r_hip_roll: 0.0094, r_hip_pitch: 0.5084, r_knee: 0.6892, r_ankle_pitch: 0.319,
    r_ankle_roll: -0.0309}
- beat: 13.625
  pose: {head_pan: -0.0069, head_tilt: -0.013, l_shoulder_pitch: 0.4881, l_shoulder_roll: 0.2018, l_elbow: 1.7481, r_shoulder_pitch: -0.0874, r_shoulder_roll: -0.3112, r_elbow: 0.7211, l_hip_yaw: -0.0906,
    l_hip_roll: -0.0588, l_hip_pitch: 0.4908, l_knee: 0.6317, l_ankle_pitch: 0.2726, l_ankle_roll: 0.0544, r_hip_yaw: -0.0781, r_hip_roll: 0.0351, r_hip_pitch: 0.4874, r_knee: 0.6727, r_ankle_pitch: 0.3169,
    r_ankle_roll: -0.0403}
- beat: 13.75
  pose: {head_pan: -0.0117, head_tilt: -0.0114, l_shoulder_pitch: 0.4394, l_shoulder_roll: 0.2311, l_elbow: 1.671, r_shoulder_pitch: -0.0856, r_shoulder_roll: -0.2833, r_elbow: 0.7342, l_hip_yaw: -0.0944,
    l_hip_roll: -0.0366, l_hip_pitch: 0.5034, l_knee: 0.6449, l_ankle_pitch: 0.2768, l_ankle_roll: 0.046, r_hip_yaw: -0.0817, r_hip_roll: 0.0571, r_hip_pitch: 0.4825, r_knee: 0.6555, r_ankle_pitch: 0.3085,
    r_ankle_roll: -0.0485}
- beat: 13.875
  pose: {head_pan: -0.014, head_tilt: -0.0098, l_shoulder_pitch: 0.3876, l_shoulder_roll: 0.2555, l_elbow: 1.5963, r_shoulder_pitch: -0.084, r_shoulder_roll: -0.2689, r_elbow: 0.7407, l_hip_yaw: -0.0968,
    l_hip_roll: -0.0244, l_hip_pitch: 0.5135, l_knee: 0.6507, l_ankle_pitch: 0.2775, l_ankle_roll: 0.0412, r_hip_yaw: -0.0836, r_hip_roll: 0.0691, r_hip_pitch: 0.4835, r_knee: 0.6457, r_ankle_pitch: 0.3027,
    r_ankle_roll: -0.0532}
- beat: 14
  pose: {head_pan: -0.015, head_tilt: -0.009, l_shoulder_pitch: 0.3499, l_shoulder_roll: 0.2705, l_elbow: 1.5402, r_shoulder_pitch: -0.0837, r_shoulder_roll: -0.2638, r_elbow: 0.7412, l_hip_yaw: -0.0986,
    l_hip_roll: -0.0185, l_hip_pitch: 0.5193, l_knee: 0.653, l_ankle_pitch: 0.2773, l_ankle_roll: 0.0389, r_hip_yaw: -0.0851, r_hip_roll: 0.0748, r_hip_pitch: 0.485, r_knee: 0.6409, r_ankle_pitch: 0.2999,
    r_ankle_roll: -0.0554}
- beat: 14.125
  pose: {head_pan: -0.0159, head_tilt: -0.0082, l_shoulder_pitch: 0.3101, l_shoulder_roll: 0.2852, l_elbow: 1.4788, r_shoulder_pitch: -0.0838, r_shoulder_roll: -0.2617, r_elbow: 0.7386, l_hip_yaw: -0.1005,
    l_hip_roll: -0.0135, l_hip_pitch: 0.5247, l_knee: 0.6546, l_ankle_pitch: 0.277, l_ankle_roll: 0.0369, r_hip_yaw: -0.0867, r_hip_roll: 0.0797, r_hip_pitch: 0.4866, r_knee: 0.6368, r_ankle_pitch: 0.2976,
    r_ankle_roll: -0.0573}
- beat: 14.25
  pose: {head_pan: -0.0175, head_tilt: -0.0072, l_shoulder_pitch: 0.2427, l_shoulder_roll: 0.3095, l_elbow: 1.3672, r_shoulder_pitch: -0.0852, r_shoulder_roll: -0.2655, r_elbow: 0.7262, l_hip_yaw: -0.1038,
    l_hip_roll: -0.0063, l_hip_pitch: 0.5329, l_knee: 0.6566, l_ankle_pitch: 0.2763, l_ankle_roll: 0.0341, r_hip_yaw: -0.0894, r_hip_roll: 0.0866, r_hip_pitch: 0.4895, r_knee: 0.6308, r_ankle_pitch: 0.2945,
    r_ankle_roll: -0.0599}
- beat: 14.375
  pose: {head_pan: -0.0209, head_tilt: -0.0059, l_shoulder_pitch: 0.1508, l_shoulder_roll: 0.3549, l_elbow: 1.184, r_shoulder_pitch: -0.0905, r_shoulder_roll: -0.2946, r_elbow: 0.686, l_hip_yaw: -0.1053,
    l_hip_roll: 0.0014, l_hip_pitch: 0.5438, l_knee: 0.658, l_ankle_pitch: 0.2756, l_ankle_roll: 0.0313, r_hip_yaw: -0.0902, r_hip_roll: 0.094, r_hip_pitch: 0.4951, r_knee: 0.6233, r_ankle_pitch: 0.2903,
    r_ankle_roll: -0.0625}
- beat: 14.5
  pose: {head_pan: -0.0265, head_tilt: -0.0041, l_shoulder_pitch: 0.0638, l_shoulder_roll: 0.4524, l_elbow: 0.9679, r_shoulder_pitch: -0.1057, r_shoulder_roll: -0.3706, r_elbow: 0.6281, l_hip_yaw: -0.0953,
    l_hip_roll: 0.0048, l_hip_pitch: 0.5533, l_knee: 0.6582, l_ankle_pitch: 0.2767, l_ankle_roll: 0.0299, r_hip_yaw: -0.0791, r_hip_roll: 0.0974, r_hip_pitch: 0.5043, r_knee: 0.616, r_ankle_pitch: 0.2843,
    r_ankle_roll: -0.0641}
- beat: 14.625
  pose: {head_pan: -0.0304, head_tilt: -0.0025, l_shoulder_pitch: -0.0137, l_shoulder_roll: 0.5865, l_elbow: 0.8461, r_shoulder_pitch: -0.1357, r_shoulder_roll: -0.4675, r_elbow: 0.605, l_hip_yaw: -0.0793,
    l_hip_roll: 0.0084, l_hip_pitch: 0.5599, l_knee: 0.6615, l_ankle_pitch: 0.2808, l_ankle_roll: 0.0283, r_hip_yaw: -0.0624, r_hip_roll: 0.1012, r_hip_pitch: 0.5108, r_knee: 0.6082, r_ankle_pitch: 0.2776,
    r_ankle_roll: -0.0661}
- beat: 14.75
  pose: {head_pan: -0.0286, head_tilt: -0.0046, l_shoulder_pitch: -0.0708, l_shoulder_roll: 0.6863, l_elbow: 0.8437, r_shoulder_pitch: -0.1713, r_shoulder_roll: -0.542, r_elbow: 0.6258, l_hip_yaw: -0.0694,
    l_hip_roll: 0.0059, l_hip_pitch: 0.5563, l_knee: 0.6621, l_ankle_pitch: 0.2846, l_ankle_roll: 0.0289, r_hip_yaw: -0.0525, r_hip_roll: 0.099, r_hip_pitch: 0.5104, r_knee: 0.6083, r_ankle_pitch: 0.2775,
    r_ankle_roll: -0.0658}
- beat: 14.875
  pose: {head_pan: -0.0259, head_tilt: -0.0083, l_shoulder_pitch: -0.1051, l_shoulder_roll: 0.7355, l_elbow: 0.8709, r_shoulder_pitch: -0.1945, r_shoulder_roll: -0.5868, r_elbow: 0.6567, l_hip_yaw: -0.0632,
    l_hip_roll: -0.0009, l_hip_pitch: 0.5477, l_knee: 0.6599, l_ankle_pitch: 0.2871, l_ankle_roll: 0.0312, r_hip_yaw: -0.0466, r_hip_roll: 0.0925, r_hip_pitch: 0.5079, r_knee: 0.6132, r_ankle_pitch: 0.281,
    r_ankle_roll: -0.0637}
- beat: 15
  pose: {head_pan: -0.0241, head_tilt: -0.0108, l_shoulder_pitch: -0.1247, l_shoulder_roll: 0.7576, l_elbow: 0.8946, r_shoulder_pitch: -0.2064, r_shoulder_roll: -0.6118, r_elbow: 0.6807, l_hip_yaw: -0.0588,
    l_hip_roll: -0.0067, l_hip_pitch: 0.5406, l_knee: 0.6578, l_ankle_pitch: 0.2886, l_ankle_roll: 0.0332, r_hip_yaw: -0.0426, r_hip_roll: 0.0869, r_hip_pitch: 0.5059, r_knee: 0.6177, r_ankle_pitch: 0.2839,
    r_ankle_roll: -0.0618}
- beat: 15.125
  pose: {head_pan: -0.0225, head_tilt: -0.0133, l_shoulder_pitch: -0.1429, l_shoulder_roll: 0.7758, l_elbow: 0.9209, r_shoulder_pitch: -0.2165, r_shoulder_roll: -0.6351, r_elbow: 0.7066, l_hip_yaw: -0.0541,
    l_hip_roll: -0.0129, l_hip_pitch: 0.533, l_knee: 0.6556, l_ankle_pitch: 0.2903, l_ankle_roll: 0.0354, r_hip_yaw: -0.0382, r_hip_roll: 0.081, r_hip_pitch: 0.5036, r_knee: 0.6224, r_ankle_pitch: 0.287,
    r_ankle_roll: -0.0598}
- beat: 15.25
  pose: {head_pan: -0.02, head_tilt: -0.0169, l_shoulder_pitch: -0.1683, l_shoulder_roll: 0.799, l_elbow: 0.9666, r_shoulder_pitch: -0.2294, r_shoulder_roll: -0.6691, r_elbow: 0.7511, l_hip_yaw: -0.0457,
    l_hip_roll: -0.0227, l_hip_pitch: 0.52, l_knee: 0.6526, l_ankle_pitch: 0.2935, l_ankle_roll: 0.0389, r_hip_yaw: -0.0304, r_hip_roll: 0.0715, r_hip_pitch: 0.4994, r_knee: 0.6302, r_ankle_pitch: 0.2921,
    r_ankle_roll: -0.0566}
- beat: 15.375
  pose: {head_pan: -0.0173, head_tilt: -0.0195, l_shoulder_pitch: -0.1835, l_shoulder_roll: 0.8224, l_elbow: 1.0243, r_shoulder_pitch: -0.24, r_shoulder_roll: -0.7009, r_elbow: 0.8098, l_hip_yaw: -0.0347,
    l_hip_roll: -0.0317, l_hip_pitch: 0.5031, l_knee: 0.6522, l_ankle_pitch: 0.2996, l_ankle_roll: 0.042, r_hip_yaw: -0.0204, r_hip_roll: 0.063, r_hip_pitch: 0.4909, r_knee: 0.6382, r_ankle_pitch: 0.2981,
    r_ankle_roll: -0.0537}
- beat: 15.5
  pose: {head_pan: -0.0153, head_tilt: -0.0183, l_shoulder_pitch: -0.1706, l_shoulder_roll: 0.833, l_elbow: 1.0645, r_shoulder_pitch: -0.2375, r_shoulder_roll: -0.7048, r_elbow: 0.8472, l_hip_yaw: -0.0259,
    l_hip_roll: -0.0295, l_hip_pitch: 0.4897, l_knee: 0.6601, l_ankle_pitch: 0.3095, l_ankle_roll: 0.0412, r_hip_yaw: -0.0126, r_hip_roll: 0.0654, r_hip_pitch: 0.4768, r_knee: 0.6392, r_ankle_pitch: 0.3016,
    r_ankle_roll: -0.0546}
- beat: 15.625
  pose: {head_pan: -0.0149, head_tilt: -0.016, l_shoulder_pitch: -0.1592, l_shoulder_roll: 0.8158, l_elbow: 1.085, r_shoulder_pitch: -0.2225, r_shoulder_roll: -0.6962, r_elbow: 0.8483, l_hip_yaw: -0.0169,
    l_hip_roll: -0.0256, l_hip_pitch: 0.4826, l_knee: 0.6675, l_ankle_pitch: 0.3173, l_ankle_roll: 0.0401, r_hip_yaw: -0.0043, r_hip_roll: 0.0694, r_hip_pitch: 0.4679, r_knee: 0.6371, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0558}
- beat: 15.75
  pose: {head_pan: -0.0167, head_tilt: -0.0139, l_shoulder_pitch: -0.1584, l_shoulder_roll: 0.7962, l_elbow: 1.0878, r_shoulder_pitch: -0.2147, r_shoulder_roll: -0.6968, r_elbow: 0.8364, l_hip_yaw: -0.009,
    l_hip_roll: -0.0264, l_hip_pitch: 0.482, l_knee: 0.6683, l_ankle_pitch: 0.3189, l_ankle_roll: 0.0406, r_hip_yaw: 0.0037, r_hip_roll: 0.0686, r_hip_pitch: 0.4693, r_knee: 0.6362, r_ankle_pitch: 0.2998,
    r_ankle_roll: -0.0553}
- beat: 15.875
  pose: {head_pan: -0.0188, head_tilt: -0.0127, l_shoulder_pitch: -0.1595, l_shoulder_roll: 0.7907, l_elbow: 1.0857, r_shoulder_pitch: -0.2142, r_shoulder_roll: -0.699, r_elbow: 0.8301, l_hip_yaw: -0.0051,
    l_hip_roll: -0.0268, l_hip_pitch: 0.4841, l_knee: 0.668, l_ankle_pitch: 0.3185, l_ankle_roll: 0.0408, r_hip_yaw: 0.0078, r_hip_roll: 0.0683, r_hip_pitch: 0.4723, r_knee: 0.635, r_ankle_pitch: 0.2976,
    r_ankle_roll: -0.0551}
- beat: 16
  pose: {head_pan: -0.02, head_tilt: -0.0122, l_shoulder_pitch: -0.1599, l_shoulder_roll: 0.7903, l_elbow: 1.0842, r_shoulder_pitch: -0.215, r_shoulder_roll: -0.6998, r_elbow: 0.8278, l_hip_yaw: -0.0038,
    l_hip_roll: -0.0265, l_hip_pitch: 0.4857, l_knee: 0.6679, l_ankle_pitch: 0.3182, l_ankle_roll: 0.0408, r_hip_yaw: 0.0092, r_hip_roll: 0.0685, r_hip_pitch: 0.474, r_knee: 0.6341, r_ankle_pitch: 0.2963,
    r_ankle_roll: -0.0551}
