# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_025_028
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 25-28, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0573, head_tilt: 0.0597, l_shoulder_pitch: 0.897, l_shoulder_roll: 0.1241, l_elbow: 1.2746, r_shoulder_pitch: -0.2276, r_shoulder_roll: -0.4623, r_elbow: 1.1019, l_hip_yaw: 0.0874,
    l_hip_roll: 0.1934, l_hip_pitch: 0.7322, l_knee: 0.8542, l_ankle_pitch: 0.3262, l_ankle_roll: -0.0286, r_hip_yaw: 0.1054, r_hip_roll: 0.2772, r_hip_pitch: 0.4958, r_knee: 0.4838, r_ankle_pitch: 0.1964,
    r_ankle_roll: -0.1143}
- beat: 0.125
  pose: {head_pan: -0.0524, head_tilt: 0.0525, l_shoulder_pitch: 0.9221, l_shoulder_roll: 0.1888, l_elbow: 1.1302, r_shoulder_pitch: -0.239, r_shoulder_roll: -0.4047, r_elbow: 1.2408, l_hip_yaw: 0.129,
    l_hip_roll: 0.1704, l_hip_pitch: 0.6877, l_knee: 0.8504, l_ankle_pitch: 0.3436, l_ankle_roll: -0.0231, r_hip_yaw: 0.1449, r_hip_roll: 0.2545, r_hip_pitch: 0.4779, r_knee: 0.4981, r_ankle_pitch: 0.2045,
    r_ankle_roll: -0.1088}
- beat: 0.25
  pose: {head_pan: -0.0338, head_tilt: 0.056, l_shoulder_pitch: 0.9388, l_shoulder_roll: 0.2859, l_elbow: 1.0075, r_shoulder_pitch: -0.1833, r_shoulder_roll: -0.3894, r_elbow: 1.3842, l_hip_yaw: 0.1528,
    l_hip_roll: 0.1296, l_hip_pitch: 0.6524, l_knee: 0.8206, l_ankle_pitch: 0.3381, l_ankle_roll: -0.0114, r_hip_yaw: 0.1678, r_hip_roll: 0.2151, r_hip_pitch: 0.4789, r_knee: 0.5172, r_ankle_pitch: 0.2108,
    r_ankle_roll: -0.0981}
- beat: 0.375
  pose: {head_pan: -0.0112, head_tilt: 0.0665, l_shoulder_pitch: 0.9338, l_shoulder_roll: 0.3987, l_elbow: 0.961, r_shoulder_pitch: -0.0718, r_shoulder_roll: -0.3857, r_elbow: 1.5036, l_hip_yaw: 0.1446,
    l_hip_roll: 0.0802, l_hip_pitch: 0.6415, l_knee: 0.7693, l_ankle_pitch: 0.3062, l_ankle_roll: 0.0035, r_hip_yaw: 0.1607, r_hip_roll: 0.1678, r_hip_pitch: 0.5047, r_knee: 0.5389, r_ankle_pitch: 0.2145,
    r_ankle_roll: -0.0856}
- beat: 0.5
  pose: {head_pan: 0.0099, head_tilt: 0.0735, l_shoulder_pitch: 0.8795, l_shoulder_roll: 0.5091, l_elbow: 1.0265, r_shoulder_pitch: 0.0688, r_shoulder_roll: -0.4023, r_elbow: 1.5595, l_hip_yaw: 0.1084,
    l_hip_roll: 0.0228, l_hip_pitch: 0.6473, l_knee: 0.7003, l_ankle_pitch: 0.2548, l_ankle_roll: 0.0217, r_hip_yaw: 0.127, r_hip_roll: 0.1129, r_hip_pitch: 0.5506, r_knee: 0.5681, r_ankle_pitch: 0.2203,
    r_ankle_roll: -0.0703}
- beat: 0.625
  pose: {head_pan: 0.0283, head_tilt: 0.0755, l_shoulder_pitch: 0.7675, l_shoulder_roll: 0.6016, l_elbow: 1.1599, r_shoulder_pitch: 0.2176, r_shoulder_roll: -0.4545, r_elbow: 1.5187, l_hip_yaw: 0.0692,
    l_hip_roll: -0.0322, l_hip_pitch: 0.652, l_knee: 0.6335, l_ankle_pitch: 0.206, l_ankle_roll: 0.0402, r_hip_yaw: 0.0901, r_hip_roll: 0.0594, r_hip_pitch: 0.5969, r_knee: 0.6031, r_ankle_pitch: 0.2309,
    r_ankle_roll: -0.0538}
- beat: 0.75
  pose: {head_pan: 0.0362, head_tilt: 0.082, l_shoulder_pitch: 0.626, l_shoulder_roll: 0.6478, l_elbow: 1.309, r_shoulder_pitch: 0.3603, r_shoulder_roll: -0.5393, r_elbow: 1.4055, l_hip_yaw: 0.031, l_hip_roll: -0.0616,
    l_hip_pitch: 0.6541, l_knee: 0.5926, l_ankle_pitch: 0.1751, l_ankle_roll: 0.0513, r_hip_yaw: 0.0532, r_hip_roll: 0.0306, r_hip_pitch: 0.6217, r_knee: 0.6289, r_ankle_pitch: 0.2434, r_ankle_roll: -0.0435}
- beat: 0.875
  pose: {head_pan: 0.034, head_tilt: 0.0922, l_shoulder_pitch: 0.4762, l_shoulder_roll: 0.6416, l_elbow: 1.46, r_shoulder_pitch: 0.464, r_shoulder_roll: -0.6425, r_elbow: 1.2612, l_hip_yaw: -0.0237, l_hip_roll: -0.0561,
    l_hip_pitch: 0.6546, l_knee: 0.5815, l_ankle_pitch: 0.1618, l_ankle_roll: 0.0514, r_hip_yaw: -0.0016, r_hip_roll: 0.036, r_hip_pitch: 0.6149, r_knee: 0.6409, r_ankle_pitch: 0.2607, r_ankle_roll: -0.0433}
- beat: 1
  pose: {head_pan: 0.0317, head_tilt: 0.0908, l_shoulder_pitch: 0.3291, l_shoulder_roll: 0.5946, l_elbow: 1.6109, r_shoulder_pitch: 0.4709, r_shoulder_roll: -0.7069, r_elbow: 1.1118, l_hip_yaw: -0.0978,
    l_hip_roll: -0.0361, l_hip_pitch: 0.6424, l_knee: 0.5857, l_ankle_pitch: 0.1609, l_ankle_roll: 0.0461, r_hip_yaw: -0.0776, r_hip_roll: 0.055, r_hip_pitch: 0.5788, r_knee: 0.6516, r_ankle_pitch: 0.2906,
    r_ankle_roll: -0.0472}
- beat: 1.125
  pose: {head_pan: 0.03, head_tilt: 0.0641, l_shoulder_pitch: 0.2126, l_shoulder_roll: 0.5051, l_elbow: 1.7582, r_shoulder_pitch: 0.3741, r_shoulder_roll: -0.6685, r_elbow: 0.976, l_hip_yaw: -0.1587, l_hip_roll: -0.0329,
    l_hip_pitch: 0.6107, l_knee: 0.5906, l_ankle_pitch: 0.1696, l_ankle_roll: 0.0454, r_hip_yaw: -0.1414, r_hip_roll: 0.0568, r_hip_pitch: 0.5316, r_knee: 0.6698, r_ankle_pitch: 0.3281, r_ankle_roll: -0.0459}
- beat: 1.25
  pose: {head_pan: 0.0219, head_tilt: 0.0266, l_shoulder_pitch: 0.1798, l_shoulder_roll: 0.411, l_elbow: 1.8796, r_shoulder_pitch: 0.234, r_shoulder_roll: -0.5541, r_elbow: 0.8971, l_hip_yaw: -0.1747, l_hip_roll: -0.0455,
    l_hip_pitch: 0.5712, l_knee: 0.5973, l_ankle_pitch: 0.1875, l_ankle_roll: 0.0494, r_hip_yaw: -0.1601, r_hip_roll: 0.044, r_hip_pitch: 0.4909, r_knee: 0.6855, r_ankle_pitch: 0.3561, r_ankle_roll: -0.0413}
- beat: 1.375
  pose: {head_pan: 0.008, head_tilt: 0.0064, l_shoulder_pitch: 0.2362, l_shoulder_roll: 0.3826, l_elbow: 1.9243, r_shoulder_pitch: 0.0898, r_shoulder_roll: -0.4239, r_elbow: 0.9212, l_hip_yaw: -0.1355,
    l_hip_roll: -0.0636, l_hip_pitch: 0.54, l_knee: 0.6039, l_ankle_pitch: 0.2086, l_ankle_roll: 0.0543, r_hip_yaw: -0.1223, r_hip_roll: 0.0274, r_hip_pitch: 0.4735, r_knee: 0.692, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0376}
- beat: 1.5
  pose: {head_pan: -0.0008, head_tilt: 0.0171, l_shoulder_pitch: 0.2878, l_shoulder_roll: 0.4531, l_elbow: 1.8569, r_shoulder_pitch: -0.0209, r_shoulder_roll: -0.3436, r_elbow: 1.0361, l_hip_yaw: -0.0535,
    l_hip_roll: -0.104, l_hip_pitch: 0.5229, l_knee: 0.5898, l_ankle_pitch: 0.2168, l_ankle_roll: 0.0656, r_hip_yaw: -0.0397, r_hip_roll: -0.0123, r_hip_pitch: 0.5021, r_knee: 0.7075, r_ankle_pitch: 0.3544,
    r_ankle_roll: -0.0272}
- beat: 1.625
  pose: {head_pan: -0.0005, head_tilt: 0.0429, l_shoulder_pitch: 0.2524, l_shoulder_roll: 0.5758, l_elbow: 1.7259, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.344, r_elbow: 1.1792, l_hip_yaw: 0.0397,
    l_hip_roll: -0.1827, l_hip_pitch: 0.5112, l_knee: 0.5507, l_ankle_pitch: 0.2085, l_ankle_roll: 0.0887, r_hip_yaw: 0.0548, r_hip_roll: -0.0943, r_hip_pitch: 0.5697, r_knee: 0.7516, r_ankle_pitch: 0.3487,
    r_ankle_roll: -0.0009}
- beat: 1.75
  pose: {head_pan: -0.0043, head_tilt: 0.0681, l_shoulder_pitch: 0.1708, l_shoulder_roll: 0.6872, l_elbow: 1.5976, r_shoulder_pitch: 0.0544, r_shoulder_roll: -0.3488, r_elbow: 1.3033, l_hip_yaw: 0.1279,
    l_hip_roll: -0.2681, l_hip_pitch: 0.4989, l_knee: 0.5149, l_ankle_pitch: 0.2008, l_ankle_roll: 0.1133, r_hip_yaw: 0.1432, r_hip_roll: -0.1871, r_hip_pitch: 0.6369, r_knee: 0.8021, r_ankle_pitch: 0.3465,
    r_ankle_roll: 0.0309}
- beat: 1.875
  pose: {head_pan: -0.0126, head_tilt: 0.0823, l_shoulder_pitch: 0.0699, l_shoulder_roll: 0.7395, l_elbow: 1.5306, r_shoulder_pitch: 0.1936, r_shoulder_roll: -0.2929, r_elbow: 1.3539, l_hip_yaw: 0.2077,
    l_hip_roll: -0.3268, l_hip_pitch: 0.4808, l_knee: 0.5, l_ankle_pitch: 0.2059, l_ankle_roll: 0.1287, r_hip_yaw: 0.2219, r_hip_roll: -0.2544, r_hip_pitch: 0.6731, r_knee: 0.8339, r_ankle_pitch: 0.3435,
    r_ankle_roll: 0.055}
- beat: 2
  pose: {head_pan: -0.0075, head_tilt: 0.0808, l_shoulder_pitch: -0.0573, l_shoulder_roll: 0.7218, l_elbow: 1.573, r_shoulder_pitch: 0.3395, r_shoulder_roll: -0.2221, r_elbow: 1.2927, l_hip_yaw: 0.271,
    l_hip_roll: -0.3441, l_hip_pitch: 0.4525, l_knee: 0.5061, l_ankle_pitch: 0.2248, l_ankle_roll: 0.1321, r_hip_yaw: 0.283, r_hip_roll: -0.2779, r_hip_pitch: 0.6666, r_knee: 0.8413, r_ankle_pitch: 0.3423,
    r_ankle_roll: 0.0649}
- beat: 2.125
  pose: {head_pan: 0.008, head_tilt: 0.0747, l_shoulder_pitch: -0.1713, l_shoulder_roll: 0.6725, l_elbow: 1.6858, r_shoulder_pitch: 0.4548, r_shoulder_roll: -0.228, r_elbow: 1.1855, l_hip_yaw: 0.295, l_hip_roll: -0.3147,
    l_hip_pitch: 0.4355, l_knee: 0.5284, l_ankle_pitch: 0.246, l_ankle_roll: 0.1238, r_hip_yaw: 0.3056, r_hip_roll: -0.2482, r_hip_pitch: 0.6326, r_knee: 0.82, r_ankle_pitch: 0.3377, r_ankle_roll: 0.0565}
- beat: 2.25
  pose: {head_pan: 0.0118, head_tilt: 0.0671, l_shoulder_pitch: -0.2042, l_shoulder_roll: 0.6028, l_elbow: 1.7806, r_shoulder_pitch: 0.4847, r_shoulder_roll: -0.2789, r_elbow: 1.1319, l_hip_yaw: 0.2644,
    l_hip_roll: -0.2438, l_hip_pitch: 0.4494, l_knee: 0.5625, l_ankle_pitch: 0.2591, l_ankle_roll: 0.1046, r_hip_yaw: 0.2755, r_hip_roll: -0.17, r_hip_pitch: 0.5889, r_knee: 0.7687, r_ankle_pitch: 0.3236,
    r_ankle_roll: 0.03}
- beat: 2.375
  pose: {head_pan: -0.0064, head_tilt: 0.0488, l_shoulder_pitch: -0.1303, l_shoulder_roll: 0.5, l_elbow: 1.7859, r_shoulder_pitch: 0.4088, r_shoulder_roll: -0.2937, r_elbow: 1.181, l_hip_yaw: 0.1951, l_hip_roll: -0.1562,
    l_hip_pitch: 0.4836, l_knee: 0.6011, l_ankle_pitch: 0.2642, l_ankle_roll: 0.0799, r_hip_yaw: 0.2075, r_hip_roll: -0.0725, r_hip_pitch: 0.5445, r_knee: 0.706, r_ankle_pitch: 0.3069, r_ankle_roll: -0.0047}
- beat: 2.5
  pose: {head_pan: -0.0391, head_tilt: 0.026, l_shoulder_pitch: 0.0058, l_shoulder_roll: 0.3951, l_elbow: 1.6888, r_shoulder_pitch: 0.2747, r_shoulder_roll: -0.2897, r_elbow: 1.307, l_hip_yaw: 0.128, l_hip_roll: -0.0931,
    l_hip_pitch: 0.5143, l_knee: 0.6284, l_ankle_pitch: 0.2633, l_ankle_roll: 0.0616, r_hip_yaw: 0.1416, r_hip_roll: -0.0029, r_hip_pitch: 0.5145, r_knee: 0.6638, r_ankle_pitch: 0.2979, r_ankle_roll: -0.0296}
- beat: 2.625
  pose: {head_pan: -0.0623, head_tilt: 0.0168, l_shoulder_pitch: 0.1479, l_shoulder_roll: 0.3697, l_elbow: 1.5482, r_shoulder_pitch: 0.1531, r_shoulder_roll: -0.3528, r_elbow: 1.4525, l_hip_yaw: 0.0821,
    l_hip_roll: -0.0719, l_hip_pitch: 0.5344, l_knee: 0.632, l_ankle_pitch: 0.2533, l_ankle_roll: 0.0559, r_hip_yaw: 0.0967, r_hip_roll: 0.021, r_hip_pitch: 0.5103, r_knee: 0.6522, r_ankle_pitch: 0.2972,
    r_ankle_roll: -0.0381}
- beat: 2.75
  pose: {head_pan: -0.0611, head_tilt: 0.0168, l_shoulder_pitch: 0.2534, l_shoulder_roll: 0.4448, l_elbow: 1.4064, r_shoulder_pitch: 0.1058, r_shoulder_roll: -0.4576, r_elbow: 1.5827, l_hip_yaw: 0.0437,
    l_hip_roll: -0.0671, l_hip_pitch: 0.5498, l_knee: 0.624, l_ankle_pitch: 0.2378, l_ankle_roll: 0.0541, r_hip_yaw: 0.0591, r_hip_roll: 0.0267, r_hip_pitch: 0.5172, r_knee: 0.654, r_ankle_pitch: 0.3001,
    r_ankle_roll: -0.0409}
- beat: 2.875
  pose: {head_pan: -0.0361, head_tilt: 0.0232, l_shoulder_pitch: 0.2705, l_shoulder_roll: 0.5677, l_elbow: 1.3028, r_shoulder_pitch: 0.1596, r_shoulder_roll: -0.5373, r_elbow: 1.6501, l_hip_yaw: -0.0045,
    l_hip_roll: -0.0486, l_hip_pitch: 0.571, l_knee: 0.6211, l_ankle_pitch: 0.2222, l_ankle_roll: 0.0462, r_hip_yaw: 0.0118, r_hip_roll: 0.0448, r_hip_pitch: 0.5208, r_knee: 0.6509, r_ankle_pitch: 0.3022,
    r_ankle_roll: -0.0486}
- beat: 3
  pose: {head_pan: -0.0021, head_tilt: 0.0461, l_shoulder_pitch: 0.185, l_shoulder_roll: 0.6611, l_elbow: 1.3013, r_shoulder_pitch: 0.2509, r_shoulder_roll: -0.5832, r_elbow: 1.6057, l_hip_yaw: -0.0851,
    l_hip_roll: 0.0121, l_hip_pitch: 0.6168, l_knee: 0.6348, l_ankle_pitch: 0.2057, l_ankle_roll: 0.0233, r_hip_yaw: -0.0681, r_hip_roll: 0.1018, r_hip_pitch: 0.5178, r_knee: 0.6297, r_ankle_pitch: 0.3006,
    r_ankle_roll: -0.068}
- beat: 3.125
  pose: {head_pan: 0.0276, head_tilt: 0.0826, l_shoulder_pitch: 0.0786, l_shoulder_roll: 0.6711, l_elbow: 1.4008, r_shoulder_pitch: 0.2655, r_shoulder_roll: -0.6369, r_elbow: 1.4838, l_hip_yaw: -0.2045,
    l_hip_roll: 0.1187, l_hip_pitch: 0.6863, l_knee: 0.6617, l_ankle_pitch: 0.186, l_ankle_roll: -0.0156, r_hip_yaw: -0.1875, r_hip_roll: 0.1977, r_hip_pitch: 0.5105, r_knee: 0.598, r_ankle_pitch: 0.3007,
    r_ankle_roll: -0.0963}
- beat: 3.25
  pose: {head_pan: 0.0416, head_tilt: 0.1173, l_shoulder_pitch: 0.0417, l_shoulder_roll: 0.5979, l_elbow: 1.5427, r_shoulder_pitch: 0.1798, r_shoulder_roll: -0.6569, r_elbow: 1.3374, l_hip_yaw: -0.3359,
    l_hip_roll: 0.2379, l_hip_pitch: 0.7448, l_knee: 0.6835, l_ankle_pitch: 0.1662, l_ankle_roll: -0.0581, r_hip_yaw: -0.3212, r_hip_roll: 0.2989, r_hip_pitch: 0.4889, r_knee: 0.5625, r_ankle_pitch: 0.3049,
    r_ankle_roll: -0.1208}
- beat: 3.375
  pose: {head_pan: 0.0304, head_tilt: 0.1316, l_shoulder_pitch: 0.0991, l_shoulder_roll: 0.4717, l_elbow: 1.693, r_shoulder_pitch: 0.0429, r_shoulder_roll: -0.5916, r_elbow: 1.1914, l_hip_yaw: -0.4397,
    l_hip_roll: 0.3232, l_hip_pitch: 0.7588, l_knee: 0.6938, l_ankle_pitch: 0.1579, l_ankle_roll: -0.0874, r_hip_yaw: -0.429, r_hip_roll: 0.3661, r_hip_pitch: 0.439, r_knee: 0.5219, r_ankle_pitch: 0.3093,
    r_ankle_roll: -0.1315}
- beat: 3.5
  pose: {head_pan: 0.0075, head_tilt: 0.1068, l_shoulder_pitch: 0.1892, l_shoulder_roll: 0.3297, l_elbow: 1.8423, r_shoulder_pitch: -0.0908, r_shoulder_roll: -0.4633, r_elbow: 1.0761, l_hip_yaw: -0.477,
    l_hip_roll: 0.3416, l_hip_pitch: 0.7369, l_knee: 0.7162, l_ankle_pitch: 0.177, l_ankle_roll: -0.0932, r_hip_yaw: -0.469, r_hip_roll: 0.3783, r_hip_pitch: 0.3855, r_knee: 0.5049, r_ankle_pitch: 0.3199,
    r_ankle_roll: -0.1307}
- beat: 3.625
  pose: {head_pan: -0.0066, head_tilt: 0.0584, l_shoulder_pitch: 0.2677, l_shoulder_roll: 0.2106, l_elbow: 1.9752, r_shoulder_pitch: -0.1739, r_shoulder_roll: -0.3402, r_elbow: 1.0478, l_hip_yaw: -0.4527,
    l_hip_roll: 0.3039, l_hip_pitch: 0.7093, l_knee: 0.7419, l_ankle_pitch: 0.206, l_ankle_roll: -0.0799, r_hip_yaw: -0.4447, r_hip_roll: 0.3476, r_hip_pitch: 0.3655, r_knee: 0.5251, r_ankle_pitch: 0.3356,
    r_ankle_roll: -0.1244}
- beat: 3.75
  pose: {head_pan: -0.0134, head_tilt: 0.0188, l_shoulder_pitch: 0.345, l_shoulder_roll: 0.1535, l_elbow: 2.0483, r_shoulder_pitch: -0.1727, r_shoulder_roll: -0.2816, r_elbow: 1.1217, l_hip_yaw: -0.3903,
    l_hip_roll: 0.2297, l_hip_pitch: 0.6826, l_knee: 0.7314, l_ankle_pitch: 0.2144, l_ankle_roll: -0.0529, r_hip_yaw: -0.3803, r_hip_roll: 0.2869, r_hip_pitch: 0.3848, r_knee: 0.5577, r_ankle_pitch: 0.3407,
    r_ankle_roll: -0.1109}
- beat: 3.875
  pose: {head_pan: -0.015, head_tilt: 0.0012, l_shoulder_pitch: 0.4261, l_shoulder_roll: 0.1812, l_elbow: 2.0181, r_shoulder_pitch: -0.0877, r_shoulder_roll: -0.3079, r_elbow: 1.2551, l_hip_yaw: -0.2962,
    l_hip_roll: 0.1264, l_hip_pitch: 0.6596, l_knee: 0.6724, l_ankle_pitch: 0.1929, l_ankle_roll: -0.0147, r_hip_yaw: -0.2826, r_hip_roll: 0.1982, r_hip_pitch: 0.4476, r_knee: 0.5954, r_ankle_pitch: 0.3296,
    r_ankle_roll: -0.0877}
- beat: 4
  pose: {head_pan: -0.0099, head_tilt: 0.0056, l_shoulder_pitch: 0.5174, l_shoulder_roll: 0.279, l_elbow: 1.8994, r_shoulder_pitch: 0.0478, r_shoulder_roll: -0.3594, r_elbow: 1.4011, l_hip_yaw: -0.1694,
    l_hip_roll: -0.0044, l_hip_pitch: 0.639, l_knee: 0.5872, l_ankle_pitch: 0.1583, l_ankle_roll: 0.0321, r_hip_yaw: -0.1518, r_hip_roll: 0.0781, r_hip_pitch: 0.5467, r_knee: 0.6456, r_ankle_pitch: 0.3092,
    r_ankle_roll: -0.0522}
- beat: 4.125
  pose: {head_pan: -0.0033, head_tilt: 0.0328, l_shoulder_pitch: 0.6066, l_shoulder_roll: 0.3745, l_elbow: 1.7533, r_shoulder_pitch: 0.1966, r_shoulder_roll: -0.3614, r_elbow: 1.5261, l_hip_yaw: -0.0266,
    l_hip_roll: -0.1448, l_hip_pitch: 0.6212, l_knee: 0.5207, l_ankle_pitch: 0.1387, l_ankle_roll: 0.0795, r_hip_yaw: -0.0064, r_hip_roll: -0.0602, r_hip_pitch: 0.6519, r_knee: 0.706, r_ankle_pitch: 0.2909,
    r_ankle_roll: -0.0074}
- beat: 4.25
  pose: {head_pan: -0.0024, head_tilt: 0.0762, l_shoulder_pitch: 0.6384, l_shoulder_roll: 0.4083, l_elbow: 1.6025, r_shoulder_pitch: 0.3461, r_shoulder_roll: -0.2917, r_elbow: 1.5838, l_hip_yaw: 0.1129,
    l_hip_roll: -0.2707, l_hip_pitch: 0.6023, l_knee: 0.4861, l_ankle_pitch: 0.1409, l_ankle_roll: 0.1186, r_hip_yaw: 0.1332, r_hip_roll: -0.1933, r_hip_pitch: 0.7348, r_knee: 0.7592, r_ankle_pitch: 0.2769,
    r_ankle_roll: 0.0388}
- beat: 4.375
  pose: {head_pan: -0.0085, head_tilt: 0.1162, l_shoulder_pitch: 0.5881, l_shoulder_roll: 0.3859, l_elbow: 1.4515, r_shoulder_pitch: 0.4853, r_shoulder_roll: -0.1713, r_elbow: 1.5396, l_hip_yaw: 0.218,
    l_hip_roll: -0.3559, l_hip_pitch: 0.5726, l_knee: 0.4632, l_ankle_pitch: 0.1495, l_ankle_roll: 0.1415, r_hip_yaw: 0.2363, r_hip_roll: -0.2894, r_hip_pitch: 0.7726, r_knee: 0.7871, r_ankle_pitch: 0.2677,
    r_ankle_roll: 0.0728}
- beat: 4.5
  pose: {head_pan: -0.0064, head_tilt: 0.1346, l_shoulder_pitch: 0.529, l_shoulder_roll: 0.3762, l_elbow: 1.3006, r_shoulder_pitch: 0.5764, r_shoulder_roll: -0.0592, r_elbow: 1.4158, l_hip_yaw: 0.2382,
    l_hip_roll: -0.3815, l_hip_pitch: 0.5464, l_knee: 0.4472, l_ankle_pitch: 0.1493, l_ankle_roll: 0.146, r_hip_yaw: 0.255, r_hip_roll: -0.3185, r_hip_pitch: 0.771, r_knee: 0.8042, r_ankle_pitch: 0.276,
    r_ankle_roll: 0.081}
- beat: 4.625
  pose: {head_pan: 0.0193, head_tilt: 0.1255, l_shoulder_pitch: 0.5355, l_shoulder_roll: 0.4221, l_elbow: 1.1539, r_shoulder_pitch: 0.5907, r_shoulder_roll: -0.0216, r_elbow: 1.2688, l_hip_yaw: 0.1785,
    l_hip_roll: -0.3595, l_hip_pitch: 0.5412, l_knee: 0.4553, l_ankle_pitch: 0.1469, l_ankle_roll: 0.1389, r_hip_yaw: 0.1954, r_hip_roll: -0.29, r_hip_pitch: 0.7508, r_knee: 0.8281, r_ankle_pitch: 0.3046,
    r_ankle_roll: 0.0676}
- beat: 4.75
  pose: {head_pan: 0.0542, head_tilt: 0.0961, l_shoulder_pitch: 0.5805, l_shoulder_roll: 0.4813, l_elbow: 1.0335, r_shoulder_pitch: 0.5471, r_shoulder_roll: -0.0757, r_elbow: 1.118, l_hip_yaw: 0.0852, l_hip_roll: -0.3056,
    l_hip_pitch: 0.5483, l_knee: 0.4759, l_ankle_pitch: 0.1443, l_ankle_roll: 0.1233, r_hip_yaw: 0.103, r_hip_roll: -0.2263, r_hip_pitch: 0.7148, r_knee: 0.8364, r_ankle_pitch: 0.3337, r_ankle_roll: 0.0422}
- beat: 4.875
  pose: {head_pan: 0.0742, head_tilt: 0.0728, l_shoulder_pitch: 0.6209, l_shoulder_roll: 0.4738, l_elbow: 0.989, r_shoulder_pitch: 0.4649, r_shoulder_roll: -0.1845, r_elbow: 0.9675, l_hip_yaw: -0.0028,
    l_hip_roll: -0.2342, l_hip_pitch: 0.5664, l_knee: 0.4977, l_ankle_pitch: 0.1408, l_ankle_roll: 0.1026, r_hip_yaw: 0.0158, r_hip_roll: -0.1476, r_hip_pitch: 0.6738, r_knee: 0.8122, r_ankle_pitch: 0.3444,
    r_ankle_roll: 0.0142}
- beat: 5
  pose: {head_pan: 0.0732, head_tilt: 0.0696, l_shoulder_pitch: 0.6694, l_shoulder_roll: 0.372, l_elbow: 1.0595, r_shoulder_pitch: 0.344, r_shoulder_roll: -0.2883, r_elbow: 0.8231, l_hip_yaw: -0.0705, l_hip_roll: -0.1441,
    l_hip_pitch: 0.603, l_knee: 0.5299, l_ankle_pitch: 0.141, l_ankle_roll: 0.0767, r_hip_yaw: -0.0509, r_hip_roll: -0.0545, r_hip_pitch: 0.6352, r_knee: 0.7533, r_ankle_pitch: 0.3304, r_ankle_roll: -0.015}
- beat: 5.125
  pose: {head_pan: 0.0584, head_tilt: 0.0791, l_shoulder_pitch: 0.7405, l_shoulder_roll: 0.2327, l_elbow: 1.1914, r_shoulder_pitch: 0.2012, r_shoulder_roll: -0.3528, r_elbow: 0.7046, l_hip_yaw: -0.1196,
    l_hip_roll: -0.0365, l_hip_pitch: 0.6576, l_knee: 0.577, l_ankle_pitch: 0.1471, l_ankle_roll: 0.0445, r_hip_yaw: -0.0988, r_hip_roll: 0.0527, r_hip_pitch: 0.6021, r_knee: 0.6742, r_ankle_pitch: 0.3001,
    r_ankle_roll: -0.047}
- beat: 5.25
  pose: {head_pan: 0.0349, head_tilt: 0.0956, l_shoulder_pitch: 0.7978, l_shoulder_roll: 0.1001, l_elbow: 1.3403, r_shoulder_pitch: 0.0513, r_shoulder_roll: -0.3866, r_elbow: 0.64, l_hip_yaw: -0.1424, l_hip_roll: 0.0722,
    l_hip_pitch: 0.7242, l_knee: 0.6348, l_ankle_pitch: 0.1596, l_ankle_roll: 0.0109, r_hip_yaw: -0.1202, r_hip_roll: 0.1583, r_hip_pitch: 0.5821, r_knee: 0.5919, r_ankle_pitch: 0.2615, r_ankle_roll: -0.078}
- beat: 5.375
  pose: {head_pan: 0.0067, head_tilt: 0.11, l_shoulder_pitch: 0.8095, l_shoulder_roll: 0.0235, l_elbow: 1.4903, r_shoulder_pitch: -0.0997, r_shoulder_roll: -0.4262, r_elbow: 0.6332, l_hip_yaw: -0.1292,
    l_hip_roll: 0.1602, l_hip_pitch: 0.791, l_knee: 0.6966, l_ankle_pitch: 0.1799, l_ankle_roll: -0.0168, r_hip_yaw: -0.1052, r_hip_roll: 0.2427, r_hip_pitch: 0.5793, r_knee: 0.5227, r_ankle_pitch: 0.2225,
    r_ankle_roll: -0.1026}
- beat: 5.5
  pose: {head_pan: -0.0246, head_tilt: 0.1118, l_shoulder_pitch: 0.7993, l_shoulder_roll: 0.0604, l_elbow: 1.6279, r_shoulder_pitch: -0.2506, r_shoulder_roll: -0.5137, r_elbow: 0.6615, l_hip_yaw: -0.0779,
    l_hip_roll: 0.2055, l_hip_pitch: 0.8394, l_knee: 0.751, l_ankle_pitch: 0.2067, l_ankle_roll: -0.031, r_hip_yaw: -0.0523, r_hip_roll: 0.2862, r_hip_pitch: 0.5897, r_knee: 0.4781, r_ankle_pitch: 0.1898,
    r_ankle_roll: -0.1154}
- beat: 5.625
  pose: {head_pan: -0.0554, head_tilt: 0.0928, l_shoulder_pitch: 0.8068, l_shoulder_roll: 0.1769, l_elbow: 1.7089, r_shoulder_pitch: -0.3994, r_shoulder_roll: -0.6427, r_elbow: 0.7288, l_hip_yaw: 0.0015,
    l_hip_roll: 0.2013, l_hip_pitch: 0.8486, l_knee: 0.7868, l_ankle_pitch: 0.2381, l_ankle_roll: -0.029, r_hip_yaw: 0.0276, r_hip_roll: 0.2822, r_hip_pitch: 0.598, r_knee: 0.46, r_ankle_pitch: 0.1683,
    r_ankle_roll: -0.1138}
- beat: 5.75
  pose: {head_pan: -0.0815, head_tilt: 0.051, l_shoulder_pitch: 0.8188, l_shoulder_roll: 0.322, l_elbow: 1.6857, r_shoulder_pitch: -0.5305, r_shoulder_roll: -0.789, r_elbow: 0.8448, l_hip_yaw: 0.1071, l_hip_roll: 0.1547,
    l_hip_pitch: 0.8083, l_knee: 0.8024, l_ankle_pitch: 0.276, l_ankle_roll: -0.0137, r_hip_yaw: 0.1314, r_hip_roll: 0.2357, r_hip_pitch: 0.5937, r_knee: 0.467, r_ankle_pitch: 0.1601, r_ankle_roll: -0.0983}
- beat: 5.875
  pose: {head_pan: -0.0987, head_tilt: 0.0035, l_shoulder_pitch: 0.7947, l_shoulder_roll: 0.4669, l_elbow: 1.5721, r_shoulder_pitch: -0.5983, r_shoulder_roll: -0.9337, r_elbow: 0.989, l_hip_yaw: 0.2316,
    l_hip_roll: 0.0877, l_hip_pitch: 0.7369, l_knee: 0.8011, l_ankle_pitch: 0.3149, l_ankle_roll: 0.0065, r_hip_yaw: 0.2521, r_hip_roll: 0.1652, r_hip_pitch: 0.5823, r_knee: 0.4878, r_ankle_pitch: 0.1591,
    r_ankle_roll: -0.0736}
- beat: 6
  pose: {head_pan: -0.106, head_tilt: -0.0176, l_shoulder_pitch: 0.7094, l_shoulder_roll: 0.5817, l_elbow: 1.4254, r_shoulder_pitch: -0.5503, r_shoulder_roll: -1.0546, r_elbow: 1.1395, l_hip_yaw: 0.3439,
    l_hip_roll: 0.0154, l_hip_pitch: 0.6736, l_knee: 0.7781, l_ankle_pitch: 0.3346, l_ankle_roll: 0.0268, r_hip_yaw: 0.3605, r_hip_roll: 0.0848, r_hip_pitch: 0.5852, r_knee: 0.5103, r_ankle_pitch: 0.1564,
    r_ankle_roll: -0.0446}
- beat: 6.125
  pose: {head_pan: -0.1002, head_tilt: -0.0132, l_shoulder_pitch: 0.5828, l_shoulder_roll: 0.6394, l_elbow: 1.2761, r_shoulder_pitch: -0.428, r_shoulder_roll: -1.1351, r_elbow: 1.2905, l_hip_yaw: 0.4176,
    l_hip_roll: -0.0695, l_hip_pitch: 0.6181, l_knee: 0.7281, l_ankle_pitch: 0.3298, l_ankle_roll: 0.0513, r_hip_yaw: 0.4314, r_hip_roll: -0.0087, r_hip_pitch: 0.6022, r_knee: 0.5454, r_ankle_pitch: 0.1626,
    r_ankle_roll: -0.0111}
- beat: 6.25
  pose: {head_pan: -0.0802, head_tilt: 0.0028, l_shoulder_pitch: 0.4432, l_shoulder_roll: 0.6567, l_elbow: 1.1389, r_shoulder_pitch: -0.2808, r_shoulder_roll: -1.1583, r_elbow: 1.4404, l_hip_yaw: 0.4546,
    l_hip_roll: -0.166, l_hip_pitch: 0.5559, l_knee: 0.6591, l_ankle_pitch: 0.311, l_ankle_roll: 0.0797, r_hip_yaw: 0.4661, r_hip_roll: -0.1125, r_hip_pitch: 0.6214, r_knee: 0.6025, r_ankle_pitch: 0.1875,
    r_ankle_roll: 0.025}
- beat: 6.375
  pose: {head_pan: -0.0563, head_tilt: 0.0231, l_shoulder_pitch: 0.3107, l_shoulder_roll: 0.6762, l_elbow: 1.0519, r_shoulder_pitch: -0.13, r_shoulder_roll: -1.1005, r_elbow: 1.5806, l_hip_yaw: 0.4664,
    l_hip_roll: -0.2561, l_hip_pitch: 0.4941, l_knee: 0.594, l_ankle_pitch: 0.2919, l_ankle_roll: 0.1058, r_hip_yaw: 0.476, r_hip_roll: -0.2084, r_hip_pitch: 0.6375, r_knee: 0.6743, r_ankle_pitch: 0.2267,
    r_ankle_roll: 0.0572}
- beat: 6.5
  pose: {head_pan: -0.0336, head_tilt: 0.0437, l_shoulder_pitch: 0.1874, l_shoulder_roll: 0.7069, l_elbow: 1.068, r_shoulder_pitch: 0.021, r_shoulder_roll: -0.9747, r_elbow: 1.6675, l_hip_yaw: 0.4576, l_hip_roll: -0.3229,
    l_hip_pitch: 0.4424, l_knee: 0.5508, l_ankle_pitch: 0.2803, l_ankle_roll: 0.1248, r_hip_yaw: 0.4657, r_hip_roll: -0.2781, r_hip_pitch: 0.6457, r_knee: 0.7493, r_ankle_pitch: 0.2732, r_ankle_roll: 0.0794}
- beat: 6.625
  pose: {head_pan: -0.0129, head_tilt: 0.0601, l_shoulder_pitch: 0.0906, l_shoulder_roll: 0.7299, l_elbow: 1.1369, r_shoulder_pitch: 0.1696, r_shoulder_roll: -0.8277, r_elbow: 1.6535, l_hip_yaw: 0.4264,
    l_hip_roll: -0.3594, l_hip_pitch: 0.405, l_knee: 0.5278, l_ankle_pitch: 0.2732, l_ankle_roll: 0.136, r_hip_yaw: 0.4337, r_hip_roll: -0.313, r_hip_pitch: 0.6421, r_knee: 0.8117, r_ankle_pitch: 0.3176,
    r_ankle_roll: 0.0891}
- beat: 6.75
  pose: {head_pan: -0.0007, head_tilt: 0.0665, l_shoulder_pitch: 0.0699, l_shoulder_roll: 0.7359, l_elbow: 1.1618, r_shoulder_pitch: 0.2994, r_shoulder_roll: -0.6789, r_elbow: 1.5493, l_hip_yaw: 0.3628,
    l_hip_roll: -0.3567, l_hip_pitch: 0.3906, l_knee: 0.5213, l_ankle_pitch: 0.2642, l_ankle_roll: 0.1366, r_hip_yaw: 0.3704, r_hip_roll: -0.302, r_hip_pitch: 0.6254, r_knee: 0.8444, r_ankle_pitch: 0.3501,
    r_ankle_roll: 0.0815}
- beat: 6.875
  pose: {head_pan: -0.0029, head_tilt: 0.0559, l_shoulder_pitch: 0.1473, l_shoulder_roll: 0.712, l_elbow: 1.1064, r_shoulder_pitch: 0.3608, r_shoulder_roll: -0.5403, r_elbow: 1.4065, l_hip_yaw: 0.2582,
    l_hip_roll: -0.3091, l_hip_pitch: 0.4026, l_knee: 0.5299, l_ankle_pitch: 0.2508, l_ankle_roll: 0.1238, r_hip_yaw: 0.2668, r_hip_roll: -0.2403, r_hip_pitch: 0.5917, r_knee: 0.8374, r_ankle_pitch: 0.3669,
    r_ankle_roll: 0.0544}
- beat: 7
  pose: {head_pan: -0.0115, head_tilt: 0.0249, l_shoulder_pitch: 0.2771, l_shoulder_roll: 0.6345, l_elbow: 1.0395, r_shoulder_pitch: 0.3075, r_shoulder_roll: -0.4322, r_elbow: 1.2684, l_hip_yaw: 0.1233,
    l_hip_roll: -0.2319, l_hip_pitch: 0.4305, l_knee: 0.5503, l_ankle_pitch: 0.237, l_ankle_roll: 0.101, r_hip_yaw: 0.1329, r_hip_roll: -0.1493, r_hip_pitch: 0.541, r_knee: 0.8007, r_ankle_pitch: 0.3751,
    r_ankle_roll: 0.0179}
- beat: 7.125
  pose: {head_pan: -0.0183, head_tilt: -0.0113, l_shoulder_pitch: 0.3927, l_shoulder_roll: 0.5141, l_elbow: 1.0284, r_shoulder_pitch: 0.2018, r_shoulder_roll: -0.3624, r_elbow: 1.1836, l_hip_yaw: -0.0136,
    l_hip_roll: -0.1482, l_hip_pitch: 0.4696, l_knee: 0.5783, l_ankle_pitch: 0.2251, l_ankle_roll: 0.0755, r_hip_yaw: -0.0031, r_hip_roll: -0.0585, r_hip_pitch: 0.4914, r_knee: 0.7537, r_ankle_pitch: 0.3776,
    r_ankle_roll: -0.0149}
- beat: 7.25
  pose: {head_pan: -0.0225, head_tilt: -0.025, l_shoulder_pitch: 0.4422, l_shoulder_roll: 0.3982, l_elbow: 1.088, r_shoulder_pitch: 0.1361, r_shoulder_roll: -0.3462, r_elbow: 1.2019, l_hip_yaw: -0.1287,
    l_hip_roll: -0.0639, l_hip_pitch: 0.5224, l_knee: 0.6098, l_ankle_pitch: 0.2137, l_ankle_roll: 0.0488, r_hip_yaw: -0.1173, r_hip_roll: 0.026, r_hip_pitch: 0.4599, r_knee: 0.7032, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0418}
- beat: 7.375
  pose: {head_pan: -0.0192, head_tilt: 0.0063, l_shoulder_pitch: 0.3991, l_shoulder_roll: 0.3559, l_elbow: 1.1863, r_shoulder_pitch: 0.1654, r_shoulder_roll: -0.4033, r_elbow: 1.3116, l_hip_yaw: -0.2084,
    l_hip_roll: 0.0168, l_hip_pitch: 0.58, l_knee: 0.639, l_ankle_pitch: 0.2035, l_ankle_roll: 0.022, r_hip_yaw: -0.1959, r_hip_roll: 0.1027, r_hip_pitch: 0.4479, r_knee: 0.6545, r_ankle_pitch: 0.3519,
    r_ankle_roll: -0.0648}
- beat: 7.5
  pose: {head_pan: -0.0071, head_tilt: 0.071, l_shoulder_pitch: 0.2864, l_shoulder_roll: 0.4239, l_elbow: 1.2478, r_shoulder_pitch: 0.2497, r_shoulder_roll: -0.5001, r_elbow: 1.4339, l_hip_yaw: -0.2537,
    l_hip_roll: 0.0879, l_hip_pitch: 0.6239, l_knee: 0.6717, l_ankle_pitch: 0.2049, l_ankle_roll: -0.0032, r_hip_yaw: -0.2407, r_hip_roll: 0.1688, r_hip_pitch: 0.4362, r_knee: 0.6132, r_ankle_pitch: 0.3358,
    r_ankle_roll: -0.0851}
- beat: 7.625
  pose: {head_pan: 0.0053, head_tilt: 0.1327, l_shoulder_pitch: 0.145, l_shoulder_roll: 0.5409, l_elbow: 1.2669, r_shoulder_pitch: 0.3173, r_shoulder_roll: -0.5791, r_elbow: 1.4912, l_hip_yaw: -0.2768,
    l_hip_roll: 0.1461, l_hip_pitch: 0.6432, l_knee: 0.7166, l_ankle_pitch: 0.2261, l_ankle_roll: -0.0245, r_hip_yaw: -0.2646, r_hip_roll: 0.2228, r_hip_pitch: 0.4064, r_knee: 0.5811, r_ankle_pitch: 0.3297,
    r_ankle_roll: -0.1021}
- beat: 7.75
  pose: {head_pan: 0.017, head_tilt: 0.1663, l_shoulder_pitch: -0.0048, l_shoulder_roll: 0.6301, l_elbow: 1.3086, r_shoulder_pitch: 0.3305, r_shoulder_roll: -0.6206, r_elbow: 1.4478, l_hip_yaw: -0.2921,
    l_hip_roll: 0.1856, l_hip_pitch: 0.6362, l_knee: 0.7687, l_ankle_pitch: 0.2625, l_ankle_roll: -0.0387, r_hip_yaw: -0.2821, r_hip_roll: 0.2591, r_hip_pitch: 0.3568, r_knee: 0.5614, r_ankle_pitch: 0.3368,
    r_ankle_roll: -0.1128}
- beat: 7.875
  pose: {head_pan: 0.0352, head_tilt: 0.1615, l_shoulder_pitch: -0.1555, l_shoulder_roll: 0.633, l_elbow: 1.4098, r_shoulder_pitch: 0.2715, r_shoulder_roll: -0.6251, r_elbow: 1.3428, l_hip_yaw: -0.3122,
    l_hip_roll: 0.1986, l_hip_pitch: 0.6106, l_knee: 0.8088, l_ankle_pitch: 0.2974, l_ankle_roll: -0.0423, r_hip_yaw: -0.3048, r_hip_roll: 0.2696, r_hip_pitch: 0.3024, r_knee: 0.557, r_ankle_pitch: 0.3555,
    r_ankle_roll: -0.1137}
- beat: 8
  pose: {head_pan: 0.0576, head_tilt: 0.127, l_shoulder_pitch: -0.301, l_shoulder_roll: 0.5461, l_elbow: 1.5317, r_shoulder_pitch: 0.1632, r_shoulder_roll: -0.5809, r_elbow: 1.2479, l_hip_yaw: -0.3346,
    l_hip_roll: 0.1865, l_hip_pitch: 0.5847, l_knee: 0.8194, l_ankle_pitch: 0.3136, l_ankle_roll: -0.0362, r_hip_yaw: -0.3289, r_hip_roll: 0.2561, r_hip_pitch: 0.2682, r_knee: 0.5637, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.106}
- beat: 8.125
  pose: {head_pan: 0.0672, head_tilt: 0.0867, l_shoulder_pitch: -0.415, l_shoulder_roll: 0.4146, l_elbow: 1.6357, r_shoulder_pitch: 0.0603, r_shoulder_roll: -0.4838, r_elbow: 1.1777, l_hip_yaw: -0.3488,
    l_hip_roll: 0.168, l_hip_pitch: 0.5708, l_knee: 0.8111, l_ankle_pitch: 0.3142, l_ankle_roll: -0.0281, r_hip_yaw: -0.3435, r_hip_roll: 0.2372, r_hip_pitch: 0.2586, r_knee: 0.5715, r_ankle_pitch: 0.388,
    r_ankle_roll: -0.0975}
- beat: 8.25
  pose: {head_pan: 0.0567, head_tilt: 0.0577, l_shoulder_pitch: -0.4467, l_shoulder_roll: 0.281, l_elbow: 1.7194, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.3686, r_elbow: 1.1361, l_hip_yaw: -0.3466,
    l_hip_roll: 0.1572, l_hip_pitch: 0.5687, l_knee: 0.8016, l_ankle_pitch: 0.3105, l_ankle_roll: -0.0232, r_hip_yaw: -0.341, r_hip_roll: 0.2272, r_hip_pitch: 0.2638, r_knee: 0.5748, r_ankle_pitch: 0.3896,
    r_ankle_roll: -0.0934}
- beat: 8.375
  pose: {head_pan: 0.0392, head_tilt: 0.0501, l_shoulder_pitch: -0.3697, l_shoulder_roll: 0.2003, l_elbow: 1.7912, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.2985, r_elbow: 1.1524, l_hip_yaw: -0.3209,
    l_hip_roll: 0.1558, l_hip_pitch: 0.5743, l_knee: 0.7981, l_ankle_pitch: 0.3088, l_ankle_roll: -0.022, r_hip_yaw: -0.3146, r_hip_roll: 0.2284, r_hip_pitch: 0.2785, r_knee: 0.5725, r_ankle_pitch: 0.3802,
    r_ankle_roll: -0.0949}
- beat: 8.5
  pose: {head_pan: 0.0283, head_tilt: 0.0627, l_shoulder_pitch: -0.2343, l_shoulder_roll: 0.2267, l_elbow: 1.8461, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.3109, r_elbow: 1.2415, l_hip_yaw: -0.271,
    l_hip_roll: 0.1527, l_hip_pitch: 0.5791, l_knee: 0.7959, l_ankle_pitch: 0.3098, l_ankle_roll: -0.0204, r_hip_yaw: -0.2636, r_hip_roll: 0.23, r_hip_pitch: 0.2997, r_knee: 0.5693, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.098}
- beat: 8.625
  pose: {head_pan: 0.0211, head_tilt: 0.0788, l_shoulder_pitch: -0.0937, l_shoulder_roll: 0.3301, l_elbow: 1.8842, r_shoulder_pitch: -0.0422, r_shoulder_roll: -0.3777, r_elbow: 1.3733, l_hip_yaw: -0.2055,
    l_hip_roll: 0.1324, l_hip_pitch: 0.5677, l_knee: 0.7867, l_ankle_pitch: 0.3132, l_ankle_roll: -0.013, r_hip_yaw: -0.1975, r_hip_roll: 0.2156, r_hip_pitch: 0.3188, r_knee: 0.5749, r_ankle_pitch: 0.3517,
    r_ankle_roll: -0.0966}
- beat: 8.75
  pose: {head_pan: 0.013, head_tilt: 0.0795, l_shoulder_pitch: 0.0091, l_shoulder_roll: 0.4308, l_elbow: 1.9078, r_shoulder_pitch: -0.0164, r_shoulder_roll: -0.4432, r_elbow: 1.511, l_hip_yaw: -0.134, l_hip_roll: 0.0897,
    l_hip_pitch: 0.5286, l_knee: 0.7683, l_ankle_pitch: 0.3211, l_ankle_roll: 0.0018, r_hip_yaw: -0.1267, r_hip_roll: 0.1788, r_hip_pitch: 0.3256, r_knee: 0.5959, r_ankle_pitch: 0.3527, r_ankle_roll: -0.0876}
- beat: 8.875
  pose: {head_pan: 0.003, head_tilt: 0.049, l_shoulder_pitch: 0.0215, l_shoulder_roll: 0.4424, l_elbow: 1.9017, r_shoulder_pitch: -0.0139, r_shoulder_roll: -0.4421, r_elbow: 1.6118, l_hip_yaw: -0.0718,
    l_hip_roll: 0.0355, l_hip_pitch: 0.461, l_knee: 0.7483, l_ankle_pitch: 0.3379, l_ankle_roll: 0.0205, r_hip_yaw: -0.0671, r_hip_roll: 0.1292, r_hip_pitch: 0.3091, r_knee: 0.6315, r_ankle_pitch: 0.3735,
    r_ankle_roll: -0.0733}
- beat: 9
  pose: {head_pan: -0.0058, head_tilt: -0.0068, l_shoulder_pitch: -0.0229, l_shoulder_roll: 0.3563, l_elbow: 1.8588, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.3714, r_elbow: 1.6452, l_hip_yaw: -0.0343,
    l_hip_roll: -0.0062, l_hip_pitch: 0.3859, l_knee: 0.7389, l_ankle_pitch: 0.3618, l_ankle_roll: 0.035, r_hip_yaw: -0.0335, r_hip_roll: 0.0898, r_hip_pitch: 0.2697, r_knee: 0.6657, r_ankle_pitch: 0.4051,
    r_ankle_roll: -0.0611}
- beat: 9.125
  pose: {head_pan: -0.0102, head_tilt: -0.0561, l_shoulder_pitch: -0.0427, l_shoulder_roll: 0.2503, l_elbow: 1.8063, r_shoulder_pitch: -0.0704, r_shoulder_roll: -0.3013, r_elbow: 1.639, l_hip_yaw: -0.0214,
    l_hip_roll: -0.024, l_hip_pitch: 0.335, l_knee: 0.7401, l_ankle_pitch: 0.3815, l_ankle_roll: 0.0415, r_hip_yaw: -0.0237, r_hip_roll: 0.0728, r_hip_pitch: 0.2314, r_knee: 0.6829, r_ankle_pitch: 0.4279,
    r_ankle_roll: -0.0554}
- beat: 9.25
  pose: {head_pan: -0.0091, head_tilt: -0.0731, l_shoulder_pitch: -0.0297, l_shoulder_roll: 0.1863, l_elbow: 1.7725, r_shoulder_pitch: -0.0959, r_shoulder_roll: -0.2798, r_elbow: 1.6291, l_hip_yaw: -0.022,
    l_hip_roll: -0.0266, l_hip_pitch: 0.3251, l_knee: 0.7407, l_ankle_pitch: 0.3852, l_ankle_roll: 0.043, r_hip_yaw: -0.025, r_hip_roll: 0.0704, r_hip_pitch: 0.2216, r_knee: 0.6841, r_ankle_pitch: 0.4321,
    r_ankle_roll: -0.0541}
- beat: 9.375
  pose: {head_pan: -0.005, head_tilt: -0.0605, l_shoulder_pitch: -0.0126, l_shoulder_roll: 0.1761, l_elbow: 1.7706, r_shoulder_pitch: -0.1016, r_shoulder_roll: -0.2977, r_elbow: 1.6377, l_hip_yaw: -0.0241,
    l_hip_roll: -0.0268, l_hip_pitch: 0.3467, l_knee: 0.7324, l_ankle_pitch: 0.3723, l_ankle_roll: 0.0434, r_hip_yaw: -0.0254, r_hip_roll: 0.07, r_hip_pitch: 0.2443, r_knee: 0.6793, r_ankle_pitch: 0.4215,
    r_ankle_roll: -0.0535}
- beat: 9.5
  pose: {head_pan: -0.0035, head_tilt: -0.0332, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.2079, l_elbow: 1.7956, r_shoulder_pitch: -0.0964, r_shoulder_roll: -0.3167, r_elbow: 1.683, l_hip_yaw: -0.0268,
    l_hip_roll: -0.0243, l_hip_pitch: 0.3833, l_knee: 0.7205, l_ankle_pitch: 0.352, l_ankle_roll: 0.0422, r_hip_yaw: -0.0254, r_hip_roll: 0.0722, r_hip_pitch: 0.282, r_knee: 0.6708, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0544}
- beat: 9.625
  pose: {head_pan: -0.0041, head_tilt: 0.0072, l_shoulder_pitch: -0.0063, l_shoulder_roll: 0.2868, l_elbow: 1.8314, r_shoulder_pitch: -0.0939, r_shoulder_roll: -0.354, r_elbow: 1.7568, l_hip_yaw: -0.0248,
    l_hip_roll: -0.0266, l_hip_pitch: 0.4219, l_knee: 0.703, l_ankle_pitch: 0.3285, l_ankle_roll: 0.0422, r_hip_yaw: -0.0203, r_hip_roll: 0.0695, r_hip_pitch: 0.3274, r_knee: 0.6646, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.0541}
- beat: 9.75
  pose: {head_pan: -0.0076, head_tilt: 0.0607, l_shoulder_pitch: -0.0693, l_shoulder_roll: 0.4064, l_elbow: 1.852, r_shoulder_pitch: -0.0808, r_shoulder_roll: -0.4418, r_elbow: 1.8232, l_hip_yaw: 0.0001,
    l_hip_roll: -0.0487, l_hip_pitch: 0.4424, l_knee: 0.6754, l_ankle_pitch: 0.3078, l_ankle_roll: 0.0486, r_hip_yaw: 0.0072, r_hip_roll: 0.0466, r_hip_pitch: 0.3755, r_knee: 0.6727, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.047}
- beat: 9.875
  pose: {head_pan: -0.0219, head_tilt: 0.1228, l_shoulder_pitch: -0.163, l_shoulder_roll: 0.5222, l_elbow: 1.8122, r_shoulder_pitch: -0.0155, r_shoulder_roll: -0.5608, r_elbow: 1.8215, l_hip_yaw: 0.0634,
    l_hip_roll: -0.0941, l_hip_pitch: 0.4344, l_knee: 0.6416, l_ankle_pitch: 0.2968, l_ankle_roll: 0.0627, r_hip_yaw: 0.0718, r_hip_roll: -0.001, r_hip_pitch: 0.4215, r_knee: 0.6992, r_ankle_pitch: 0.3669,
    r_ankle_roll: -0.0307}
- beat: 10
  pose: {head_pan: -0.0445, head_tilt: 0.1805, l_shoulder_pitch: -0.1939, l_shoulder_roll: 0.5627, l_elbow: 1.703, r_shoulder_pitch: 0.0969, r_shoulder_roll: -0.6306, r_elbow: 1.7321, l_hip_yaw: 0.1398,
    l_hip_roll: -0.1426, l_hip_pitch: 0.4185, l_knee: 0.6124, l_ankle_pitch: 0.2917, l_ankle_roll: 0.0778, r_hip_yaw: 0.1486, r_hip_roll: -0.0534, r_hip_pitch: 0.463, r_knee: 0.7281, r_ankle_pitch: 0.3621,
    r_ankle_roll: -0.0117}
- beat: 10.125
  pose: {head_pan: -0.0549, head_tilt: 0.2171, l_shoulder_pitch: -0.1251, l_shoulder_roll: 0.5069, l_elbow: 1.5607, r_shoulder_pitch: 0.1919, r_shoulder_roll: -0.5981, r_elbow: 1.5957, l_hip_yaw: 0.1749,
    l_hip_roll: -0.1645, l_hip_pitch: 0.4238, l_knee: 0.5966, l_ankle_pitch: 0.2824, l_ankle_roll: 0.0849, r_hip_yaw: 0.1845, r_hip_roll: -0.0777, r_hip_pitch: 0.4937, r_knee: 0.7363, r_ankle_pitch: 0.3511,
    r_ankle_roll: -0.0024}
- beat: 10.25
  pose: {head_pan: -0.0466, head_tilt: 0.2186, l_shoulder_pitch: 0.0067, l_shoulder_roll: 0.3891, l_elbow: 1.4116, r_shoulder_pitch: 0.2278, r_shoulder_roll: -0.4937, r_elbow: 1.4487, l_hip_yaw: 0.1378,
    l_hip_roll: -0.1451, l_hip_pitch: 0.4593, l_knee: 0.5976, l_ankle_pitch: 0.2649, l_ankle_roll: 0.0796, r_hip_yaw: 0.1492, r_hip_roll: -0.0564, r_hip_pitch: 0.5058, r_knee: 0.7161, r_ankle_pitch: 0.336,
    r_ankle_roll: -0.0097}
- beat: 10.375
  pose: {head_pan: -0.0359, head_tilt: 0.1834, l_shoulder_pitch: 0.1559, l_shoulder_roll: 0.2488, l_elbow: 1.2743, r_shoulder_pitch: 0.2486, r_shoulder_roll: -0.4155, r_elbow: 1.3209, l_hip_yaw: 0.0535,
    l_hip_roll: -0.1017, l_hip_pitch: 0.5041, l_knee: 0.61, l_ankle_pitch: 0.2453, l_ankle_roll: 0.0676, r_hip_yaw: 0.0665, r_hip_roll: -0.0095, r_hip_pitch: 0.4992, r_knee: 0.687, r_ankle_pitch: 0.3265,
    r_ankle_roll: -0.0255}
- beat: 10.5
  pose: {head_pan: -0.0268, head_tilt: 0.1333, l_shoulder_pitch: 0.3061, l_shoulder_roll: 0.1214, l_elbow: 1.1965, r_shoulder_pitch: 0.2955, r_shoulder_roll: -0.4373, r_elbow: 1.2655, l_hip_yaw: -0.0202,
    l_hip_roll: -0.0639, l_hip_pitch: 0.5337, l_knee: 0.6255, l_ankle_pitch: 0.2331, l_ankle_roll: 0.058, r_hip_yaw: -0.0069, r_hip_roll: 0.0301, r_hip_pitch: 0.4841, r_knee: 0.6676, r_ankle_pitch: 0.3245,
    r_ankle_roll: -0.037}
- beat: 10.625
  pose: {head_pan: -0.0217, head_tilt: 0.0948, l_shoulder_pitch: 0.4489, l_shoulder_roll: 0.0526, l_elbow: 1.2244, r_shoulder_pitch: 0.3345, r_shoulder_roll: -0.5279, r_elbow: 1.3148, l_hip_yaw: -0.055,
    l_hip_roll: -0.0365, l_hip_pitch: 0.5469, l_knee: 0.6438, l_ankle_pitch: 0.233, l_ankle_roll: 0.0512, r_hip_yaw: -0.042, r_hip_roll: 0.058, r_hip_pitch: 0.4675, r_knee: 0.6533, r_ankle_pitch: 0.322,
    r_ankle_roll: -0.0442}
- beat: 10.75
  pose: {head_pan: -0.0253, head_tilt: 0.0792, l_shoulder_pitch: 0.5576, l_shoulder_roll: 0.0728, l_elbow: 1.3396, r_shoulder_pitch: 0.3233, r_shoulder_roll: -0.5969, r_elbow: 1.4383, l_hip_yaw: -0.0552,
    l_hip_roll: -0.0115, l_hip_pitch: 0.5471, l_knee: 0.6687, l_ankle_pitch: 0.2475, l_ankle_roll: 0.0432, r_hip_yaw: -0.0432, r_hip_roll: 0.0831, r_hip_pitch: 0.4461, r_knee: 0.6375, r_ankle_pitch: 0.3176,
    r_ankle_roll: -0.0521}
- beat: 10.875
  pose: {head_pan: -0.0331, head_tilt: 0.0718, l_shoulder_pitch: 0.5771, l_shoulder_roll: 0.1648, l_elbow: 1.4833, r_shoulder_pitch: 0.2377, r_shoulder_roll: -0.5672, r_elbow: 1.5784, l_hip_yaw: -0.0421,
    l_hip_roll: 0.0141, l_hip_pitch: 0.5283, l_knee: 0.7022, l_ankle_pitch: 0.2781, l_ankle_roll: 0.0326, r_hip_yaw: -0.0321, r_hip_roll: 0.1088, r_hip_pitch: 0.4076, r_knee: 0.6245, r_ankle_pitch: 0.3216,
    r_ankle_roll: -0.0627}
- beat: 11
  pose: {head_pan: -0.0378, head_tilt: 0.0486, l_shoulder_pitch: 0.499, l_shoulder_roll: 0.2591, l_elbow: 1.6053, r_shoulder_pitch: 0.1102, r_shoulder_roll: -0.4602, r_elbow: 1.6795, l_hip_yaw: -0.0259,
    l_hip_roll: 0.0301, l_hip_pitch: 0.4828, l_knee: 0.7356, l_ankle_pitch: 0.3199, l_ankle_roll: 0.0245, r_hip_yaw: -0.0195, r_hip_roll: 0.1252, r_hip_pitch: 0.3508, r_knee: 0.6246, r_ankle_pitch: 0.3414,
    r_ankle_roll: -0.0709}
- beat: 11.125
  pose: {head_pan: -0.0362, head_tilt: -0.0007, l_shoulder_pitch: 0.3671, l_shoulder_roll: 0.2843, l_elbow: 1.6517, r_shoulder_pitch: -0.0115, r_shoulder_roll: -0.3367, r_elbow: 1.6918, l_hip_yaw: -0.0085,
    l_hip_roll: 0.0264, l_hip_pitch: 0.4118, l_knee: 0.7587, l_ankle_pitch: 0.364, l_ankle_roll: 0.024, r_hip_yaw: -0.0069, r_hip_roll: 0.1222, r_hip_pitch: 0.2839, r_knee: 0.6434, r_ankle_pitch: 0.3768,
    r_ankle_roll: -0.0719}
- beat: 11.25
  pose: {head_pan: -0.0289, head_tilt: -0.0614, l_shoulder_pitch: 0.2233, l_shoulder_roll: 0.2336, l_elbow: 1.6003, r_shoulder_pitch: -0.0916, r_shoulder_roll: -0.2598, r_elbow: 1.6222, l_hip_yaw: 0.0095,
    l_hip_roll: 0.0049, l_hip_pitch: 0.3304, l_knee: 0.7661, l_ankle_pitch: 0.4005, l_ankle_roll: 0.0312, r_hip_yaw: 0.006, r_hip_roll: 0.1014, r_hip_pitch: 0.2205, r_knee: 0.6743, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0655}
- beat: 11.375
  pose: {head_pan: -0.0223, head_tilt: -0.0921, l_shoulder_pitch: 0.106, l_shoulder_roll: 0.1904, l_elbow: 1.5197, r_shoulder_pitch: -0.1212, r_shoulder_roll: -0.2644, r_elbow: 1.5556, l_hip_yaw: 0.0247,
    l_hip_roll: -0.0167, l_hip_pitch: 0.2778, l_knee: 0.7596, l_ankle_pitch: 0.417, l_ankle_roll: 0.0393, r_hip_yaw: 0.0184, r_hip_roll: 0.0802, r_hip_pitch: 0.1869, r_knee: 0.6956, r_ankle_pitch: 0.4438,
    r_ankle_roll: -0.0579}
- beat: 11.5
  pose: {head_pan: -0.0211, head_tilt: -0.0847, l_shoulder_pitch: 0.0546, l_shoulder_roll: 0.1945, l_elbow: 1.4952, r_shoulder_pitch: -0.1186, r_shoulder_roll: -0.2915, r_elbow: 1.5438, l_hip_yaw: 0.0286,
    l_hip_roll: -0.0243, l_hip_pitch: 0.2791, l_knee: 0.7493, l_ankle_pitch: 0.411, l_ankle_roll: 0.0422, r_hip_yaw: 0.0228, r_hip_roll: 0.0727, r_hip_pitch: 0.195, r_knee: 0.6962, r_ankle_pitch: 0.4419,
    r_ankle_roll: -0.055}
- beat: 11.625
  pose: {head_pan: -0.0229, head_tilt: -0.0568, l_shoulder_pitch: 0.0568, l_shoulder_roll: 0.2189, l_elbow: 1.5388, r_shoulder_pitch: -0.0915, r_shoulder_roll: -0.3076, r_elbow: 1.5796, l_hip_yaw: 0.0214,
    l_hip_roll: -0.0241, l_hip_pitch: 0.3212, l_knee: 0.7356, l_ankle_pitch: 0.3871, l_ankle_roll: 0.0419, r_hip_yaw: 0.0187, r_hip_roll: 0.0727, r_hip_pitch: 0.2362, r_knee: 0.6849, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0551}
- beat: 11.75
  pose: {head_pan: -0.0216, head_tilt: -0.013, l_shoulder_pitch: 0.0615, l_shoulder_roll: 0.2599, l_elbow: 1.6316, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.3288, r_elbow: 1.6596, l_hip_yaw: 0.0103,
    l_hip_roll: -0.0256, l_hip_pitch: 0.3831, l_knee: 0.7139, l_ankle_pitch: 0.3507, l_ankle_roll: 0.0419, r_hip_yaw: 0.0122, r_hip_roll: 0.0709, r_hip_pitch: 0.2986, r_knee: 0.671, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0547}
- beat: 11.875
  pose: {head_pan: -0.0127, head_tilt: 0.0501, l_shoulder_pitch: 0.0464, l_shoulder_roll: 0.348, l_elbow: 1.7401, r_shoulder_pitch: 0.005, r_shoulder_roll: -0.381, r_elbow: 1.7748, l_hip_yaw: -0.0003, l_hip_roll: -0.0244,
    l_hip_pitch: 0.4504, l_knee: 0.6911, l_ankle_pitch: 0.3124, l_ankle_roll: 0.0408, r_hip_yaw: 0.0066, r_hip_roll: 0.0716, r_hip_pitch: 0.3662, r_knee: 0.6553, r_ankle_pitch: 0.361, r_ankle_roll: -0.0555}
- beat: 12
  pose: {head_pan: 0.0026, head_tilt: 0.1207, l_shoulder_pitch: 0.052, l_shoulder_roll: 0.4732, l_elbow: 1.8028, r_shoulder_pitch: 0.0556, r_shoulder_roll: -0.465, r_elbow: 1.8625, l_hip_yaw: -0.0121, l_hip_roll: -0.0111,
    l_hip_pitch: 0.51, l_knee: 0.6809, l_ankle_pitch: 0.2843, l_ankle_roll: 0.0355, r_hip_yaw: -0.0012, r_hip_roll: 0.084, r_hip_pitch: 0.417, r_knee: 0.636, r_ankle_pitch: 0.3328, r_ankle_roll: -0.0603}
- beat: 12.125
  pose: {head_pan: 0.0236, head_tilt: 0.1833, l_shoulder_pitch: 0.1073, l_shoulder_roll: 0.5867, l_elbow: 1.7729, r_shoulder_pitch: 0.1024, r_shoulder_roll: -0.5401, r_elbow: 1.8587, l_hip_yaw: -0.0312,
    l_hip_roll: 0.012, l_hip_pitch: 0.5513, l_knee: 0.6848, l_ankle_pitch: 0.2697, l_ankle_roll: 0.027, r_hip_yaw: -0.0183, r_hip_roll: 0.1063, r_hip_pitch: 0.4394, r_knee: 0.6171, r_ankle_pitch: 0.3147,
    r_ankle_roll: -0.0682}
- beat: 12.25
  pose: {head_pan: 0.0456, head_tilt: 0.2193, l_shoulder_pitch: 0.1714, l_shoulder_roll: 0.6246, l_elbow: 1.6616, r_shoulder_pitch: 0.1461, r_shoulder_roll: -0.5459, r_elbow: 1.7594, l_hip_yaw: -0.0574,
    l_hip_roll: 0.0296, l_hip_pitch: 0.5641, l_knee: 0.6932, l_ankle_pitch: 0.2662, l_ankle_roll: 0.0202, r_hip_yaw: -0.0444, r_hip_roll: 0.1232, r_hip_pitch: 0.4342, r_knee: 0.6093, r_ankle_pitch: 0.3133,
    r_ankle_roll: -0.0743}
- beat: 12.375
  pose: {head_pan: 0.0567, head_tilt: 0.2108, l_shoulder_pitch: 0.1628, l_shoulder_roll: 0.5504, l_elbow: 1.5171, r_shoulder_pitch: 0.1893, r_shoulder_roll: -0.4617, r_elbow: 1.6163, l_hip_yaw: -0.0722,
    l_hip_roll: 0.0223, l_hip_pitch: 0.5449, l_knee: 0.6923, l_ankle_pitch: 0.2696, l_ankle_roll: 0.0224, r_hip_yaw: -0.0606, r_hip_roll: 0.116, r_hip_pitch: 0.4161, r_knee: 0.6205, r_ankle_pitch: 0.3276,
    r_ankle_roll: -0.0721}
- beat: 12.5
  pose: {head_pan: 0.0529, head_tilt: 0.1769, l_shoulder_pitch: 0.1267, l_shoulder_roll: 0.4321, l_elbow: 1.377, r_shoulder_pitch: 0.2137, r_shoulder_roll: -0.354, r_elbow: 1.4688, l_hip_yaw: -0.0624, l_hip_roll: -0.0007,
    l_hip_pitch: 0.5213, l_knee: 0.6815, l_ankle_pitch: 0.2718, l_ankle_roll: 0.0304, r_hip_yaw: -0.0518, r_hip_roll: 0.0937, r_hip_pitch: 0.4107, r_knee: 0.6375, r_ankle_pitch: 0.339, r_ankle_roll: -0.0646}
- beat: 12.625
  pose: {head_pan: 0.0391, head_tilt: 0.1441, l_shoulder_pitch: 0.1574, l_shoulder_roll: 0.3465, l_elbow: 1.2825, r_shoulder_pitch: 0.2253, r_shoulder_roll: -0.2922, r_elbow: 1.3409, l_hip_yaw: -0.0327,
    l_hip_roll: -0.0213, l_hip_pitch: 0.5132, l_knee: 0.6689, l_ankle_pitch: 0.2693, l_ankle_roll: 0.0381, r_hip_yaw: -0.0218, r_hip_roll: 0.0737, r_hip_pitch: 0.425, r_knee: 0.6472, r_ankle_pitch: 0.336,
    r_ankle_roll: -0.0575}
- beat: 12.75
  pose: {head_pan: 0.02, head_tilt: 0.1165, l_shoulder_pitch: 0.268, l_shoulder_roll: 0.3485, l_elbow: 1.288, r_shoulder_pitch: 0.2567, r_shoulder_roll: -0.3153, r_elbow: 1.2823, l_hip_yaw: 0.0105, l_hip_roll: -0.0347,
    l_hip_pitch: 0.5111, l_knee: 0.6624, l_ankle_pitch: 0.2689, l_ankle_roll: 0.0433, r_hip_yaw: 0.0218, r_hip_roll: 0.0603, r_hip_pitch: 0.4434, r_knee: 0.65, r_ankle_pitch: 0.3244, r_ankle_roll: -0.0523}
- beat: 12.875
  pose: {head_pan: 0.004, head_tilt: 0.0902, l_shoulder_pitch: 0.3874, l_shoulder_roll: 0.4406, l_elbow: 1.3961, r_shoulder_pitch: 0.2883, r_shoulder_roll: -0.4112, r_elbow: 1.342, l_hip_yaw: 0.058, l_hip_roll: -0.0449,
    l_hip_pitch: 0.4982, l_knee: 0.6629, l_ankle_pitch: 0.2771, l_ankle_roll: 0.0472, r_hip_yaw: 0.0687, r_hip_roll: 0.0495, r_hip_pitch: 0.4488, r_knee: 0.6532, r_ankle_pitch: 0.3169, r_ankle_roll: -0.0479}
- beat: 13
  pose: {head_pan: -0.0024, head_tilt: 0.0768, l_shoulder_pitch: 0.4431, l_shoulder_roll: 0.5569, l_elbow: 1.5394, r_shoulder_pitch: 0.2707, r_shoulder_roll: -0.538, r_elbow: 1.4692, l_hip_yaw: 0.0987,
    l_hip_roll: -0.0574, l_hip_pitch: 0.4748, l_knee: 0.6626, l_ankle_pitch: 0.2894, l_ankle_roll: 0.0515, r_hip_yaw: 0.1083, r_hip_roll: 0.0361, r_hip_pitch: 0.4444, r_knee: 0.6621, r_ankle_pitch: 0.3192,
    r_ankle_roll: -0.0425}
- beat: 13.125
  pose: {head_pan: -0.0019, head_tilt: 0.0735, l_shoulder_pitch: 0.4022, l_shoulder_roll: 0.6322, l_elbow: 1.6833, r_shoulder_pitch: 0.1927, r_shoulder_roll: -0.6629, r_elbow: 1.6082, l_hip_yaw: 0.1332,
    l_hip_roll: -0.0753, l_hip_pitch: 0.4381, l_knee: 0.6583, l_ankle_pitch: 0.3049, l_ankle_roll: 0.0575, r_hip_yaw: 0.1411, r_hip_roll: 0.0169, r_hip_pitch: 0.4312, r_knee: 0.6802, r_ankle_pitch: 0.3335,
    r_ankle_roll: -0.035}
- beat: 13.25
  pose: {head_pan: -0.0024, head_tilt: 0.0604, l_shoulder_pitch: 0.2863, l_shoulder_roll: 0.6173, l_elbow: 1.7935, r_shoulder_pitch: 0.0698, r_shoulder_roll: -0.7348, r_elbow: 1.7091, l_hip_yaw: 0.1648,
    l_hip_roll: -0.0914, l_hip_pitch: 0.3867, l_knee: 0.6563, l_ankle_pitch: 0.3273, l_ankle_roll: 0.0631, r_hip_yaw: 0.17, r_hip_roll: -0.0007, r_hip_pitch: 0.4036, r_knee: 0.7044, r_ankle_pitch: 0.3582,
    r_ankle_roll: -0.0278}
- beat: 13.375
  pose: {head_pan: -0.0088, head_tilt: 0.0213, l_shoulder_pitch: 0.1537, l_shoulder_roll: 0.5149, l_elbow: 1.8063, r_shoulder_pitch: -0.0668, r_shoulder_roll: -0.6997, r_elbow: 1.7082, l_hip_yaw: 0.1873,
    l_hip_roll: -0.0868, l_hip_pitch: 0.3313, l_knee: 0.6691, l_ankle_pitch: 0.3594, l_ankle_roll: 0.0617, r_hip_yaw: 0.1893, r_hip_roll: 0.0031, r_hip_pitch: 0.3566, r_knee: 0.7199, r_ankle_pitch: 0.3848,
    r_ankle_roll: -0.0283}
- beat: 13.5
  pose: {head_pan: -0.0155, head_tilt: -0.0193, l_shoulder_pitch: 0.0584, l_shoulder_roll: 0.3915, l_elbow: 1.7347, r_shoulder_pitch: -0.1763, r_shoulder_roll: -0.5991, r_elbow: 1.6288, l_hip_yaw: 0.198,
    l_hip_roll: -0.0637, l_hip_pitch: 0.2947, l_knee: 0.6912, l_ankle_pitch: 0.3896, l_ankle_roll: 0.054, r_hip_yaw: 0.1974, r_hip_roll: 0.026, r_hip_pitch: 0.3112, r_knee: 0.7182, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.0357}
- beat: 13.625
  pose: {head_pan: -0.0155, head_tilt: -0.0305, l_shoulder_pitch: 0.0218, l_shoulder_roll: 0.3043, l_elbow: 1.6567, r_shoulder_pitch: -0.2316, r_shoulder_roll: -0.5085, r_elbow: 1.5548, l_hip_yaw: 0.2047,
    l_hip_roll: -0.0476, l_hip_pitch: 0.2877, l_knee: 0.7028, l_ankle_pitch: 0.4015, l_ankle_roll: 0.0485, r_hip_yaw: 0.2035, r_hip_roll: 0.0418, r_hip_pitch: 0.2963, r_knee: 0.7095, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.041}
- beat: 13.75
  pose: {head_pan: -0.0087, head_tilt: -0.0114, l_shoulder_pitch: 0.0236, l_shoulder_roll: 0.2825, l_elbow: 1.6355, r_shoulder_pitch: -0.2383, r_shoulder_roll: -0.467, r_elbow: 1.5521, l_hip_yaw: 0.2128,
    l_hip_roll: -0.0504, l_hip_pitch: 0.3051, l_knee: 0.6972, l_ankle_pitch: 0.3932, l_ankle_roll: 0.0488, r_hip_yaw: 0.2129, r_hip_roll: 0.0383, r_hip_pitch: 0.3166, r_knee: 0.7034, r_ankle_pitch: 0.3879,
    r_ankle_roll: -0.0399}
- beat: 13.875
  pose: {head_pan: -0.0022, head_tilt: 0.0141, l_shoulder_pitch: 0.0486, l_shoulder_roll: 0.3245, l_elbow: 1.675, r_shoulder_pitch: -0.222, r_shoulder_roll: -0.4414, r_elbow: 1.6318, l_hip_yaw: 0.2096,
    l_hip_roll: -0.0535, l_hip_pitch: 0.3407, l_knee: 0.69, l_ankle_pitch: 0.3759, l_ankle_roll: 0.0488, r_hip_yaw: 0.212, r_hip_roll: 0.0351, r_hip_pitch: 0.3493, r_knee: 0.6921, r_ankle_pitch: 0.3693,
    r_ankle_roll: -0.0398}
- beat: 14
  pose: {head_pan: -0.0004, head_tilt: 0.0285, l_shoulder_pitch: 0.0942, l_shoulder_roll: 0.4182, l_elbow: 1.7224, r_shoulder_pitch: -0.212, r_shoulder_roll: -0.4256, r_elbow: 1.7491, l_hip_yaw: 0.1833,
    l_hip_roll: -0.0467, l_hip_pitch: 0.379, l_knee: 0.6903, l_ankle_pitch: 0.3595, l_ankle_roll: 0.0455, r_hip_yaw: 0.1876, r_hip_roll: 0.0432, r_hip_pitch: 0.3706, r_knee: 0.6763, r_ankle_pitch: 0.3539,
    r_ankle_roll: -0.0445}
- beat: 14.125
  pose: {head_pan: -0.0052, head_tilt: 0.0284, l_shoulder_pitch: 0.1533, l_shoulder_roll: 0.5362, l_elbow: 1.7263, r_shoulder_pitch: -0.2135, r_shoulder_roll: -0.4615, r_elbow: 1.8368, l_hip_yaw: 0.1416,
    l_hip_roll: -0.0329, l_hip_pitch: 0.405, l_knee: 0.6977, l_ankle_pitch: 0.3499, l_ankle_roll: 0.0405, r_hip_yaw: 0.1469, r_hip_roll: 0.0592, r_hip_pitch: 0.3715, r_knee: 0.6628, r_ankle_pitch: 0.3486,
    r_ankle_roll: -0.0518}
- beat: 14.25
  pose: {head_pan: -0.0194, head_tilt: 0.0218, l_shoulder_pitch: 0.2291, l_shoulder_roll: 0.6149, l_elbow: 1.656, r_shoulder_pitch: -0.1814, r_shoulder_roll: -0.5405, r_elbow: 1.8258, l_hip_yaw: 0.1019,
    l_hip_roll: -0.0156, l_hip_pitch: 0.4226, l_knee: 0.7094, l_ankle_pitch: 0.3455, l_ankle_roll: 0.0353, r_hip_yaw: 0.1074, r_hip_roll: 0.0783, r_hip_pitch: 0.3632, r_knee: 0.6513, r_ankle_pitch: 0.3469,
    r_ankle_roll: -0.0588}
- beat: 14.375
  pose: {head_pan: -0.0424, head_tilt: 0.0245, l_shoulder_pitch: 0.3069, l_shoulder_roll: 0.5868, l_elbow: 1.5277, r_shoulder_pitch: -0.0817, r_shoulder_roll: -0.5656, r_elbow: 1.7171, l_hip_yaw: 0.0666,
    l_hip_roll: 0.0052, l_hip_pitch: 0.4488, l_knee: 0.7221, l_ankle_pitch: 0.3383, l_ankle_roll: 0.0294, r_hip_yaw: 0.0727, r_hip_roll: 0.0997, r_hip_pitch: 0.3626, r_knee: 0.6362, r_ankle_pitch: 0.3391,
    r_ankle_roll: -0.0654}
- beat: 14.5
  pose: {head_pan: -0.0625, head_tilt: 0.038, l_shoulder_pitch: 0.3524, l_shoulder_roll: 0.4778, l_elbow: 1.3805, r_shoulder_pitch: 0.0378, r_shoulder_roll: -0.4958, r_elbow: 1.5733, l_hip_yaw: 0.02, l_hip_roll: 0.0303,
    l_hip_pitch: 0.4831, l_knee: 0.7351, l_ankle_pitch: 0.3274, l_ankle_roll: 0.0216, r_hip_yaw: 0.0271, r_hip_roll: 0.1247, r_hip_pitch: 0.3647, r_knee: 0.6192, r_ankle_pitch: 0.3306, r_ankle_roll: -0.073}
- beat: 14.625
  pose: {head_pan: -0.0645, head_tilt: 0.0512, l_shoulder_pitch: 0.3552, l_shoulder_roll: 0.3522, l_elbow: 1.2317, r_shoulder_pitch: 0.1187, r_shoulder_roll: -0.3818, r_elbow: 1.423, l_hip_yaw: -0.0472,
    l_hip_roll: 0.0569, l_hip_pitch: 0.5128, l_knee: 0.7479, l_ankle_pitch: 0.3165, l_ankle_roll: 0.0125, r_hip_yaw: -0.0396, r_hip_roll: 0.1499, r_hip_pitch: 0.357, r_knee: 0.6063, r_ankle_pitch: 0.3316,
    r_ankle_roll: -0.0808}
- beat: 14.75
  pose: {head_pan: -0.0461, head_tilt: 0.0617, l_shoulder_pitch: 0.3352, l_shoulder_roll: 0.2778, l_elbow: 1.098, r_shoulder_pitch: 0.1412, r_shoulder_roll: -0.3085, r_elbow: 1.2759, l_hip_yaw: -0.1237,
    l_hip_roll: 0.0804, l_hip_pitch: 0.5316, l_knee: 0.7581, l_ankle_pitch: 0.3079, l_ankle_roll: 0.0036, r_hip_yaw: -0.1162, r_hip_roll: 0.1706, r_hip_pitch: 0.3395, r_knee: 0.5994, r_ankle_pitch: 0.3421,
    r_ankle_roll: -0.0869}
- beat: 14.875
  pose: {head_pan: -0.0242, head_tilt: 0.0785, l_shoulder_pitch: 0.306, l_shoulder_roll: 0.3025, l_elbow: 1.0317, r_shoulder_pitch: 0.1386, r_shoulder_roll: -0.3362, r_elbow: 1.1597, l_hip_yaw: -0.1778,
    l_hip_roll: 0.0958, l_hip_pitch: 0.5429, l_knee: 0.7631, l_ankle_pitch: 0.3017, l_ankle_roll: -0.0024, r_hip_yaw: -0.1705, r_hip_roll: 0.1832, r_hip_pitch: 0.3269, r_knee: 0.5953, r_ankle_pitch: 0.351,
    r_ankle_roll: -0.0901}
- beat: 15
  pose: {head_pan: -0.011, head_tilt: 0.0946, l_shoulder_pitch: 0.2755, l_shoulder_roll: 0.4047, l_elbow: 1.0722, r_shoulder_pitch: 0.1265, r_shoulder_roll: -0.4421, r_elbow: 1.1299, l_hip_yaw: -0.1967,
    l_hip_roll: 0.1002, l_hip_pitch: 0.5435, l_knee: 0.7656, l_ankle_pitch: 0.3019, l_ankle_roll: -0.0041, r_hip_yaw: -0.1897, r_hip_roll: 0.1866, r_hip_pitch: 0.319, r_knee: 0.5943, r_ankle_pitch: 0.3561,
    r_ankle_roll: -0.0908}
- beat: 15.125
  pose: {head_pan: -0.0095, head_tilt: 0.0978, l_shoulder_pitch: 0.2887, l_shoulder_roll: 0.5417, l_elbow: 1.1926, r_shoulder_pitch: 0.1251, r_shoulder_roll: -0.5833, r_elbow: 1.2062, l_hip_yaw: -0.1911,
    l_hip_roll: 0.0956, l_hip_pitch: 0.5271, l_knee: 0.7716, l_ankle_pitch: 0.3121, l_ankle_roll: -0.0026, r_hip_yaw: -0.1852, r_hip_roll: 0.1828, r_hip_pitch: 0.3036, r_knee: 0.5977, r_ankle_pitch: 0.3626,
    r_ankle_roll: -0.09}
- beat: 15.25
  pose: {head_pan: -0.017, head_tilt: 0.0908, l_shoulder_pitch: 0.3814, l_shoulder_roll: 0.6722, l_elbow: 1.3394, r_shoulder_pitch: 0.1839, r_shoulder_roll: -0.7332, r_elbow: 1.3424, l_hip_yaw: -0.1774,
    l_hip_roll: 0.0849, l_hip_pitch: 0.4926, l_knee: 0.7823, l_ankle_pitch: 0.3313, l_ankle_roll: 0.0009, r_hip_yaw: -0.1737, r_hip_roll: 0.1735, r_hip_pitch: 0.2736, r_knee: 0.6066, r_ankle_pitch: 0.375,
    r_ankle_roll: -0.0878}
- beat: 15.375
  pose: {head_pan: -0.0261, head_tilt: 0.0895, l_shoulder_pitch: 0.5206, l_shoulder_roll: 0.7448, l_elbow: 1.4784, r_shoulder_pitch: 0.3064, r_shoulder_roll: -0.881, r_elbow: 1.4804, l_hip_yaw: -0.1647,
    l_hip_roll: 0.0687, l_hip_pitch: 0.4508, l_knee: 0.7909, l_ankle_pitch: 0.3511, l_ankle_roll: 0.0068, r_hip_yaw: -0.1638, r_hip_roll: 0.1588, r_hip_pitch: 0.2391, r_knee: 0.6194, r_ankle_pitch: 0.3915,
    r_ankle_roll: -0.0834}
- beat: 15.5
  pose: {head_pan: -0.0302, head_tilt: 0.0991, l_shoulder_pitch: 0.6704, l_shoulder_roll: 0.7294, l_elbow: 1.5658, r_shoulder_pitch: 0.4527, r_shoulder_roll: -1.0054, r_elbow: 1.5678, l_hip_yaw: -0.1543,
    l_hip_roll: 0.0507, l_hip_pitch: 0.4193, l_knee: 0.7911, l_ankle_pitch: 0.3619, l_ankle_roll: 0.0142, r_hip_yaw: -0.1553, r_hip_roll: 0.1421, r_hip_pitch: 0.2178, r_knee: 0.6319, r_ankle_pitch: 0.4042,
    r_ankle_roll: -0.0772}
- beat: 15.625
  pose: {head_pan: -0.0294, head_tilt: 0.1119, l_shoulder_pitch: 0.8214, l_shoulder_roll: 0.6381, l_elbow: 1.551, r_shoulder_pitch: 0.6034, r_shoulder_roll: -1.0576, r_elbow: 1.5529, l_hip_yaw: -0.1423,
    l_hip_roll: 0.0349, l_hip_pitch: 0.4048, l_knee: 0.7834, l_ankle_pitch: 0.3613, l_ankle_roll: 0.0212, r_hip_yaw: -0.1439, r_hip_roll: 0.1273, r_hip_pitch: 0.2163, r_knee: 0.6417, r_ankle_pitch: 0.408,
    r_ankle_roll: -0.0712}
- beat: 15.75
  pose: {head_pan: -0.0307, head_tilt: 0.1206, l_shoulder_pitch: 0.972, l_shoulder_roll: 0.5115, l_elbow: 1.4402, r_shoulder_pitch: 0.7541, r_shoulder_roll: -1.0106, r_elbow: 1.4422, l_hip_yaw: -0.1278,
    l_hip_roll: 0.0285, l_hip_pitch: 0.4053, l_knee: 0.7765, l_ankle_pitch: 0.3553, l_ankle_roll: 0.0249, r_hip_yaw: -0.1293, r_hip_roll: 0.1217, r_hip_pitch: 0.2271, r_knee: 0.6454, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0683}
- beat: 15.875
  pose: {head_pan: -0.0365, head_tilt: 0.1226, l_shoulder_pitch: 1.1173, l_shoulder_roll: 0.4004, l_elbow: 1.3007, r_shoulder_pitch: 0.8993, r_shoulder_roll: -0.9388, r_elbow: 1.3026, l_hip_yaw: -0.1145,
    l_hip_roll: 0.0351, l_hip_pitch: 0.4139, l_knee: 0.7786, l_ankle_pitch: 0.3525, l_ankle_roll: 0.0239, r_hip_yaw: -0.1157, r_hip_roll: 0.1287, r_hip_pitch: 0.2373, r_knee: 0.6414, r_ankle_pitch: 0.3918,
    r_ankle_roll: -0.0697}
- beat: 16
  pose: {head_pan: -0.0418, head_tilt: 0.1176, l_shoulder_pitch: 1.237, l_shoulder_roll: 0.3321, l_elbow: 1.1813, r_shoulder_pitch: 1.019, r_shoulder_roll: -0.9016, r_elbow: 1.1833, l_hip_yaw: -0.1037,
    l_hip_roll: 0.0451, l_hip_pitch: 0.4197, l_knee: 0.7859, l_ankle_pitch: 0.3547, l_ankle_roll: 0.0213, r_hip_yaw: -0.1048, r_hip_roll: 0.1388, r_hip_pitch: 0.2405, r_knee: 0.6358, r_ankle_pitch: 0.3838,
    r_ankle_roll: -0.0724}
