# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_045_048
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 45-48, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0317, head_tilt: -0.39, l_shoulder_pitch: -0.234, l_shoulder_roll: 0.2291, l_elbow: 0.4569, r_shoulder_pitch: -0.244, r_shoulder_roll: -0.1706, r_elbow: 0.3015, l_hip_yaw: 0.0713,
    l_hip_roll: -0.0462, l_hip_pitch: 0.2136, l_knee: 0.6507, l_ankle_pitch: 0.4455, l_ankle_roll: 0.0139, r_hip_yaw: 0.0713, r_hip_roll: -0.0424, r_hip_pitch: 0.3914, r_knee: 0.7518, r_ankle_pitch: 0.3688,
    r_ankle_roll: 0.0101}
- beat: 0.125
  pose: {head_pan: -0.0307, head_tilt: -0.391, l_shoulder_pitch: -0.242, l_shoulder_roll: 0.2313, l_elbow: 0.459, r_shoulder_pitch: -0.244, r_shoulder_roll: -0.1694, r_elbow: 0.2996, l_hip_yaw: 0.0727,
    l_hip_roll: -0.0408, l_hip_pitch: 0.2159, l_knee: 0.6534, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0121, r_hip_yaw: 0.0728, r_hip_roll: -0.037, r_hip_pitch: 0.3907, r_knee: 0.7475, r_ankle_pitch: 0.3662,
    r_ankle_roll: 0.0082}
- beat: 0.25
  pose: {head_pan: -0.0286, head_tilt: -0.3929, l_shoulder_pitch: -0.2515, l_shoulder_roll: 0.2367, l_elbow: 0.4601, r_shoulder_pitch: -0.244, r_shoulder_roll: -0.1668, r_elbow: 0.2971, l_hip_yaw: 0.075,
    l_hip_roll: -0.0304, l_hip_pitch: 0.2212, l_knee: 0.6587, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0085, r_hip_yaw: 0.075, r_hip_roll: -0.0265, r_hip_pitch: 0.3899, r_knee: 0.739, r_ankle_pitch: 0.3608,
    r_ankle_roll: 0.0046}
- beat: 0.375
  pose: {head_pan: -0.0248, head_tilt: -0.3966, l_shoulder_pitch: -0.2592, l_shoulder_roll: 0.2485, l_elbow: 0.4563, r_shoulder_pitch: -0.2489, r_shoulder_roll: -0.1627, r_elbow: 0.2999, l_hip_yaw: 0.0786,
    l_hip_roll: -0.0105, l_hip_pitch: 0.2317, l_knee: 0.6694, l_ankle_pitch: 0.4538, l_ankle_roll: 0.0016, r_hip_yaw: 0.0786, r_hip_roll: -0.0066, r_hip_pitch: 0.3885, r_knee: 0.7228, r_ankle_pitch: 0.3505,
    r_ankle_roll: -0.0022}
- beat: 0.5
  pose: {head_pan: -0.0188, head_tilt: -0.4024, l_shoulder_pitch: -0.2627, l_shoulder_roll: 0.2567, l_elbow: 0.4477, r_shoulder_pitch: -0.2648, r_shoulder_roll: -0.1655, r_elbow: 0.3232, l_hip_yaw: 0.0864,
    l_hip_roll: 0.0151, l_hip_pitch: 0.2442, l_knee: 0.6839, l_ankle_pitch: 0.4608, l_ankle_roll: -0.007, r_hip_yaw: 0.0865, r_hip_roll: 0.0187, r_hip_pitch: 0.3864, r_knee: 0.7025, r_ankle_pitch: 0.3372,
    r_ankle_roll: -0.0106}
- beat: 0.625
  pose: {head_pan: -0.0114, head_tilt: -0.4054, l_shoulder_pitch: -0.2421, l_shoulder_roll: 0.2527, l_elbow: 0.4123, r_shoulder_pitch: -0.2809, r_shoulder_roll: -0.181, r_elbow: 0.3652, l_hip_yaw: 0.0975,
    l_hip_roll: 0.0323, l_hip_pitch: 0.2557, l_knee: 0.6943, l_ankle_pitch: 0.4653, l_ankle_roll: -0.0125, r_hip_yaw: 0.0976, r_hip_roll: 0.0354, r_hip_pitch: 0.3891, r_knee: 0.6874, r_ankle_pitch: 0.325,
    r_ankle_roll: -0.0156}
- beat: 0.75
  pose: {head_pan: -0.0051, head_tilt: -0.4058, l_shoulder_pitch: -0.212, l_shoulder_roll: 0.2481, l_elbow: 0.3728, r_shoulder_pitch: -0.2888, r_shoulder_roll: -0.1979, r_elbow: 0.3964, l_hip_yaw: 0.1074,
    l_hip_roll: 0.0392, l_hip_pitch: 0.2644, l_knee: 0.6986, l_ankle_pitch: 0.4661, l_ankle_roll: -0.0146, r_hip_yaw: 0.1075, r_hip_roll: 0.0419, r_hip_pitch: 0.395, r_knee: 0.6792, r_ankle_pitch: 0.3161,
    r_ankle_roll: -0.0173}
- beat: 0.875
  pose: {head_pan: -0.0012, head_tilt: -0.4056, l_shoulder_pitch: -0.1957, l_shoulder_roll: 0.2453, l_elbow: 0.3615, r_shoulder_pitch: -0.2863, r_shoulder_roll: -0.2073, r_elbow: 0.4023, l_hip_yaw: 0.1135,
    l_hip_roll: 0.0408, l_hip_pitch: 0.2698, l_knee: 0.6996, l_ankle_pitch: 0.4655, l_ankle_roll: -0.015, r_hip_yaw: 0.1136, r_hip_roll: 0.0432, r_hip_pitch: 0.4001, r_knee: 0.6755, r_ankle_pitch: 0.311,
    r_ankle_roll: -0.0174}
- beat: 1
  pose: {head_pan: 0.001, head_tilt: -0.4055, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2436, l_elbow: 0.3619, r_shoulder_pitch: -0.2813, r_shoulder_roll: -0.2118, r_elbow: 0.3993, l_hip_yaw: 0.1168,
    l_hip_roll: 0.0408, l_hip_pitch: 0.273, l_knee: 0.6997, l_ankle_pitch: 0.4646, l_ankle_roll: -0.0149, r_hip_yaw: 0.1169, r_hip_roll: 0.0431, r_hip_pitch: 0.4035, r_knee: 0.6738, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0172}
- beat: 1.125
  pose: {head_pan: 0.0027, head_tilt: -0.4052, l_shoulder_pitch: -0.1819, l_shoulder_roll: 0.2414, l_elbow: 0.3693, r_shoulder_pitch: -0.2725, r_shoulder_roll: -0.215, r_elbow: 0.389, l_hip_yaw: 0.1188,
    l_hip_roll: 0.0394, l_hip_pitch: 0.2763, l_knee: 0.6989, l_ankle_pitch: 0.463, l_ankle_roll: -0.0144, r_hip_yaw: 0.1189, r_hip_roll: 0.0417, r_hip_pitch: 0.4074, r_knee: 0.6729, r_ankle_pitch: 0.3058,
    r_ankle_roll: -0.0166}
- beat: 1.25
  pose: {head_pan: 0.0051, head_tilt: -0.4043, l_shoulder_pitch: -0.1722, l_shoulder_roll: 0.2367, l_elbow: 0.3856, r_shoulder_pitch: -0.2552, r_shoulder_roll: -0.2196, r_elbow: 0.3674, l_hip_yaw: 0.1204,
    l_hip_roll: 0.0355, l_hip_pitch: 0.2822, l_knee: 0.6966, l_ankle_pitch: 0.4592, l_ankle_roll: -0.0129, r_hip_yaw: 0.1205, r_hip_roll: 0.0377, r_hip_pitch: 0.4146, r_knee: 0.6719, r_ankle_pitch: 0.3022,
    r_ankle_roll: -0.0151}
- beat: 1.375
  pose: {head_pan: 0.0071, head_tilt: -0.4027, l_shoulder_pitch: -0.1573, l_shoulder_roll: 0.2271, l_elbow: 0.4131, r_shoulder_pitch: -0.2281, r_shoulder_roll: -0.2259, r_elbow: 0.3363, l_hip_yaw: 0.1187,
    l_hip_roll: 0.026, l_hip_pitch: 0.2924, l_knee: 0.6907, l_ankle_pitch: 0.451, l_ankle_roll: -0.0092, r_hip_yaw: 0.1188, r_hip_roll: 0.0284, r_hip_pitch: 0.427, r_knee: 0.6721, r_ankle_pitch: 0.2977,
    r_ankle_roll: -0.0116}
- beat: 1.5
  pose: {head_pan: 0.007, head_tilt: -0.4048, l_shoulder_pitch: -0.1444, l_shoulder_roll: 0.2172, l_elbow: 0.4653, r_shoulder_pitch: -0.2136, r_shoulder_roll: -0.2278, r_elbow: 0.3326, l_hip_yaw: 0.1126,
    l_hip_roll: 0.0122, l_hip_pitch: 0.3053, l_knee: 0.6818, l_ankle_pitch: 0.4393, l_ankle_roll: -0.0042, r_hip_yaw: 0.1128, r_hip_roll: 0.0149, r_hip_pitch: 0.443, r_knee: 0.6737, r_ankle_pitch: 0.2935,
    r_ankle_roll: -0.0069}
- beat: 1.625
  pose: {head_pan: 0.0038, head_tilt: -0.4108, l_shoulder_pitch: -0.1414, l_shoulder_roll: 0.2139, l_elbow: 0.5462, r_shoulder_pitch: -0.2186, r_shoulder_roll: -0.2188, r_elbow: 0.3552, l_hip_yaw: 0.1015,
    l_hip_roll: -0.0027, l_hip_pitch: 0.3174, l_knee: 0.6712, l_ankle_pitch: 0.4265, l_ankle_roll: 0.0009, r_hip_yaw: 0.1018, r_hip_roll: 0.0005, r_hip_pitch: 0.4585, r_knee: 0.6773, r_ankle_pitch: 0.2916,
    r_ankle_roll: -0.0023}
- beat: 1.75
  pose: {head_pan: 0.0009, head_tilt: -0.4132, l_shoulder_pitch: -0.1462, l_shoulder_roll: 0.21, l_elbow: 0.5968, r_shoulder_pitch: -0.2212, r_shoulder_roll: -0.2149, r_elbow: 0.3804, l_hip_yaw: 0.0915,
    l_hip_roll: -0.0161, l_hip_pitch: 0.3261, l_knee: 0.6615, l_ankle_pitch: 0.4158, l_ankle_roll: 0.0055, r_hip_yaw: 0.0918, r_hip_roll: -0.0126, r_hip_pitch: 0.471, r_knee: 0.6818, r_ankle_pitch: 0.2913,
    r_ankle_roll: 0.002}
- beat: 1.875
  pose: {head_pan: 0.0001, head_tilt: -0.4141, l_shoulder_pitch: -0.1538, l_shoulder_roll: 0.2061, l_elbow: 0.6168, r_shoulder_pitch: -0.2185, r_shoulder_roll: -0.2158, r_elbow: 0.3943, l_hip_yaw: 0.0866,
    l_hip_roll: -0.0252, l_hip_pitch: 0.3298, l_knee: 0.6551, l_ankle_pitch: 0.4098, l_ankle_roll: 0.0086, r_hip_yaw: 0.0869, r_hip_roll: -0.0216, r_hip_pitch: 0.4784, r_knee: 0.6858, r_ankle_pitch: 0.2919,
    r_ankle_roll: 0.005}
- beat: 2
  pose: {head_pan: 0.0001, head_tilt: -0.415, l_shoulder_pitch: -0.1599, l_shoulder_roll: 0.2034, l_elbow: 0.6252, r_shoulder_pitch: -0.2157, r_shoulder_roll: -0.2171, r_elbow: 0.401, l_hip_yaw: 0.0844,
    l_hip_roll: -0.0307, l_hip_pitch: 0.3311, l_knee: 0.6512, l_ankle_pitch: 0.4066, l_ankle_roll: 0.0105, r_hip_yaw: 0.0848, r_hip_roll: -0.0272, r_hip_pitch: 0.4823, r_knee: 0.6886, r_ankle_pitch: 0.2927,
    r_ankle_roll: 0.0069}
- beat: 2.125
  pose: {head_pan: 0.0003, head_tilt: -0.4165, l_shoulder_pitch: -0.1675, l_shoulder_roll: 0.2008, l_elbow: 0.6299, r_shoulder_pitch: -0.2133, r_shoulder_roll: -0.2182, r_elbow: 0.4058, l_hip_yaw: 0.0828,
    l_hip_roll: -0.0365, l_hip_pitch: 0.3308, l_knee: 0.6474, l_ankle_pitch: 0.404, l_ankle_roll: 0.0124, r_hip_yaw: 0.0831, r_hip_roll: -0.0329, r_hip_pitch: 0.4854, r_knee: 0.6922, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0089}
- beat: 2.25
  pose: {head_pan: 0.0005, head_tilt: -0.4197, l_shoulder_pitch: -0.181, l_shoulder_roll: 0.1967, l_elbow: 0.634, r_shoulder_pitch: -0.2109, r_shoulder_roll: -0.2189, r_elbow: 0.4124, l_hip_yaw: 0.0798,
    l_hip_roll: -0.046, l_hip_pitch: 0.3291, l_knee: 0.6411, l_ankle_pitch: 0.4003, l_ankle_roll: 0.0156, r_hip_yaw: 0.0802, r_hip_roll: -0.0424, r_hip_pitch: 0.4893, r_knee: 0.6989, r_ankle_pitch: 0.2978,
    r_ankle_roll: 0.0121}
- beat: 2.375
  pose: {head_pan: -0.001, head_tilt: -0.4248, l_shoulder_pitch: -0.1999, l_shoulder_roll: 0.1926, l_elbow: 0.63, r_shoulder_pitch: -0.2149, r_shoulder_roll: -0.2156, r_elbow: 0.4214, l_hip_yaw: 0.0733,
    l_hip_roll: -0.0592, l_hip_pitch: 0.324, l_knee: 0.6325, l_ankle_pitch: 0.3959, l_ankle_roll: 0.0199, r_hip_yaw: 0.0736, r_hip_roll: -0.0557, r_hip_pitch: 0.4922, r_knee: 0.7101, r_ankle_pitch: 0.3053,
    r_ankle_roll: 0.0164}
- beat: 2.5
  pose: {head_pan: -0.0064, head_tilt: -0.4286, l_shoulder_pitch: -0.2152, l_shoulder_roll: 0.1911, l_elbow: 0.6112, r_shoulder_pitch: -0.2295, r_shoulder_roll: -0.2069, r_elbow: 0.4313, l_hip_yaw: 0.0627,
    l_hip_roll: -0.0703, l_hip_pitch: 0.3164, l_knee: 0.6255, l_ankle_pitch: 0.3931, l_ankle_roll: 0.0234, r_hip_yaw: 0.063, r_hip_roll: -0.0667, r_hip_pitch: 0.4905, r_knee: 0.7219, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.0198}
- beat: 2.625
  pose: {head_pan: -0.0094, head_tilt: -0.4327, l_shoulder_pitch: -0.2305, l_shoulder_roll: 0.1884, l_elbow: 0.5933, r_shoulder_pitch: -0.2433, r_shoulder_roll: -0.204, r_elbow: 0.4439, l_hip_yaw: 0.0594,
    l_hip_roll: -0.0803, l_hip_pitch: 0.3048, l_knee: 0.6204, l_ankle_pitch: 0.3937, l_ankle_roll: 0.0265, r_hip_yaw: 0.0597, r_hip_roll: -0.0769, r_hip_pitch: 0.4865, r_knee: 0.734, r_ankle_pitch: 0.3256,
    r_ankle_roll: 0.0232}
- beat: 2.75
  pose: {head_pan: -0.0099, head_tilt: -0.4356, l_shoulder_pitch: -0.2406, l_shoulder_roll: 0.1868, l_elbow: 0.5874, r_shoulder_pitch: -0.2488, r_shoulder_roll: -0.2054, r_elbow: 0.4529, l_hip_yaw: 0.0601,
    l_hip_roll: -0.0901, l_hip_pitch: 0.2951, l_knee: 0.6157, l_ankle_pitch: 0.394, l_ankle_roll: 0.0296, r_hip_yaw: 0.0603, r_hip_roll: -0.087, r_hip_pitch: 0.4847, r_knee: 0.7445, r_ankle_pitch: 0.3332,
    r_ankle_roll: 0.0265}
- beat: 2.875
  pose: {head_pan: -0.0103, head_tilt: -0.4359, l_shoulder_pitch: -0.2432, l_shoulder_roll: 0.1873, l_elbow: 0.5873, r_shoulder_pitch: -0.2489, r_shoulder_roll: -0.207, r_elbow: 0.4544, l_hip_yaw: 0.0597,
    l_hip_roll: -0.0963, l_hip_pitch: 0.2909, l_knee: 0.6126, l_ankle_pitch: 0.3933, l_ankle_roll: 0.0316, r_hip_yaw: 0.0599, r_hip_roll: -0.0934, r_hip_pitch: 0.485, r_knee: 0.7506, r_ankle_pitch: 0.3371,
    r_ankle_roll: 0.0287}
- beat: 3
  pose: {head_pan: -0.0105, head_tilt: -0.4355, l_shoulder_pitch: -0.2433, l_shoulder_roll: 0.1883, l_elbow: 0.5882, r_shoulder_pitch: -0.248, r_shoulder_roll: -0.2081, r_elbow: 0.454, l_hip_yaw: 0.059,
    l_hip_roll: -0.0998, l_hip_pitch: 0.2893, l_knee: 0.6108, l_ankle_pitch: 0.3926, l_ankle_roll: 0.0327, r_hip_yaw: 0.0592, r_hip_roll: -0.097, r_hip_pitch: 0.4857, r_knee: 0.7537, r_ankle_pitch: 0.339,
    r_ankle_roll: 0.0299}
- beat: 3.125
  pose: {head_pan: -0.0108, head_tilt: -0.4344, l_shoulder_pitch: -0.2418, l_shoulder_roll: 0.1897, l_elbow: 0.5903, r_shoulder_pitch: -0.2467, r_shoulder_roll: -0.2095, r_elbow: 0.4532, l_hip_yaw: 0.058,
    l_hip_roll: -0.103, l_hip_pitch: 0.2887, l_knee: 0.6091, l_ankle_pitch: 0.3914, l_ankle_roll: 0.0337, r_hip_yaw: 0.0582, r_hip_roll: -0.1002, r_hip_pitch: 0.487, r_knee: 0.7562, r_ankle_pitch: 0.3403,
    r_ankle_roll: 0.031}
- beat: 3.25
  pose: {head_pan: -0.0113, head_tilt: -0.432, l_shoulder_pitch: -0.2385, l_shoulder_roll: 0.1922, l_elbow: 0.5965, r_shoulder_pitch: -0.2449, r_shoulder_roll: -0.2122, r_elbow: 0.4533, l_hip_yaw: 0.0564,
    l_hip_roll: -0.108, l_hip_pitch: 0.2887, l_knee: 0.6064, l_ankle_pitch: 0.3893, l_ankle_roll: 0.0353, r_hip_yaw: 0.0565, r_hip_roll: -0.1053, r_hip_pitch: 0.4897, r_knee: 0.7599, r_ankle_pitch: 0.3418,
    r_ankle_roll: 0.0327}
- beat: 3.375
  pose: {head_pan: -0.0117, head_tilt: -0.4275, l_shoulder_pitch: -0.2336, l_shoulder_roll: 0.1963, l_elbow: 0.6171, r_shoulder_pitch: -0.2451, r_shoulder_roll: -0.2166, r_elbow: 0.4599, l_hip_yaw: 0.0538,
    l_hip_roll: -0.1151, l_hip_pitch: 0.2899, l_knee: 0.6023, l_ankle_pitch: 0.3857, l_ankle_roll: 0.0376, r_hip_yaw: 0.0539, r_hip_roll: -0.1127, r_hip_pitch: 0.4946, r_knee: 0.7646, r_ankle_pitch: 0.3432,
    r_ankle_roll: 0.0352}
- beat: 3.5
  pose: {head_pan: -0.0119, head_tilt: -0.4237, l_shoulder_pitch: -0.2308, l_shoulder_roll: 0.2002, l_elbow: 0.6609, r_shoulder_pitch: -0.252, r_shoulder_roll: -0.2208, r_elbow: 0.4766, l_hip_yaw: 0.0502,
    l_hip_roll: -0.1233, l_hip_pitch: 0.2898, l_knee: 0.5979, l_ankle_pitch: 0.3821, l_ankle_roll: 0.0403, r_hip_yaw: 0.0504, r_hip_roll: -0.1212, r_hip_pitch: 0.4988, r_knee: 0.7707, r_ankle_pitch: 0.346,
    r_ankle_roll: 0.0381}
- beat: 3.625
  pose: {head_pan: -0.0112, head_tilt: -0.4215, l_shoulder_pitch: -0.2259, l_shoulder_roll: 0.1992, l_elbow: 0.6929, r_shoulder_pitch: -0.2599, r_shoulder_roll: -0.2214, r_elbow: 0.4857, l_hip_yaw: 0.0475,
    l_hip_roll: -0.1284, l_hip_pitch: 0.2895, l_knee: 0.5953, l_ankle_pitch: 0.3801, l_ankle_roll: 0.042, r_hip_yaw: 0.0477, r_hip_roll: -0.1264, r_hip_pitch: 0.501, r_knee: 0.7747, r_ankle_pitch: 0.348,
    r_ankle_roll: 0.04}
- beat: 3.75
  pose: {head_pan: -0.0108, head_tilt: -0.4196, l_shoulder_pitch: -0.2209, l_shoulder_roll: 0.1992, l_elbow: 0.7065, r_shoulder_pitch: -0.265, r_shoulder_roll: -0.219, r_elbow: 0.4866, l_hip_yaw: 0.0455,
    l_hip_roll: -0.1287, l_hip_pitch: 0.2915, l_knee: 0.5949, l_ankle_pitch: 0.3789, l_ankle_roll: 0.0421, r_hip_yaw: 0.0456, r_hip_roll: -0.1267, r_hip_pitch: 0.5023, r_knee: 0.7744, r_ankle_pitch: 0.3475,
    r_ankle_roll: 0.04}
- beat: 3.875
  pose: {head_pan: -0.0106, head_tilt: -0.4181, l_shoulder_pitch: -0.2184, l_shoulder_roll: 0.2012, l_elbow: 0.7128, r_shoulder_pitch: -0.2673, r_shoulder_roll: -0.2171, r_elbow: 0.4872, l_hip_yaw: 0.044,
    l_hip_roll: -0.1277, l_hip_pitch: 0.2935, l_knee: 0.5951, l_ankle_pitch: 0.3781, l_ankle_roll: 0.0418, r_hip_yaw: 0.0441, r_hip_roll: -0.1256, r_hip_pitch: 0.5031, r_knee: 0.7732, r_ankle_pitch: 0.3466,
    r_ankle_roll: 0.0396}
- beat: 4
  pose: {head_pan: -0.0106, head_tilt: -0.4171, l_shoulder_pitch: -0.2171, l_shoulder_roll: 0.2029, l_elbow: 0.7156, r_shoulder_pitch: -0.2683, r_shoulder_roll: -0.216, r_elbow: 0.4879, l_hip_yaw: 0.0431,
    l_hip_roll: -0.127, l_hip_pitch: 0.2948, l_knee: 0.5953, l_ankle_pitch: 0.3777, l_ankle_roll: 0.0415, r_hip_yaw: 0.0432, r_hip_roll: -0.1248, r_hip_pitch: 0.5036, r_knee: 0.7723, r_ankle_pitch: 0.3459,
    r_ankle_roll: 0.0393}
- beat: 4.125
  pose: {head_pan: -0.0105, head_tilt: -0.4161, l_shoulder_pitch: -0.2156, l_shoulder_roll: 0.2046, l_elbow: 0.7162, r_shoulder_pitch: -0.2685, r_shoulder_roll: -0.215, r_elbow: 0.4881, l_hip_yaw: 0.0421,
    l_hip_roll: -0.1261, l_hip_pitch: 0.2961, l_knee: 0.5955, l_ankle_pitch: 0.3773, l_ankle_roll: 0.0412, r_hip_yaw: 0.0423, r_hip_roll: -0.1239, r_hip_pitch: 0.5039, r_knee: 0.7713, r_ankle_pitch: 0.3452,
    r_ankle_roll: 0.039}
- beat: 4.25
  pose: {head_pan: -0.0104, head_tilt: -0.4145, l_shoulder_pitch: -0.2122, l_shoulder_roll: 0.207, l_elbow: 0.7138, r_shoulder_pitch: -0.2671, r_shoulder_roll: -0.2131, r_elbow: 0.486, l_hip_yaw: 0.0403,
    l_hip_roll: -0.1247, l_hip_pitch: 0.2982, l_knee: 0.5959, l_ankle_pitch: 0.3766, l_ankle_roll: 0.0407, r_hip_yaw: 0.0404, r_hip_roll: -0.1224, r_hip_pitch: 0.5044, r_knee: 0.7697, r_ankle_pitch: 0.3442,
    r_ankle_roll: 0.0384}
- beat: 4.375
  pose: {head_pan: -0.0102, head_tilt: -0.4122, l_shoulder_pitch: -0.2048, l_shoulder_roll: 0.2094, l_elbow: 0.7018, r_shoulder_pitch: -0.2589, r_shoulder_roll: -0.2102, r_elbow: 0.473, l_hip_yaw: 0.0367,
    l_hip_roll: -0.1226, l_hip_pitch: 0.3014, l_knee: 0.5965, l_ankle_pitch: 0.3754, l_ankle_roll: 0.04, r_hip_yaw: 0.0369, r_hip_roll: -0.1201, r_hip_pitch: 0.505, r_knee: 0.7675, r_ankle_pitch: 0.3428,
    r_ankle_roll: 0.0375}
- beat: 4.5
  pose: {head_pan: -0.0101, head_tilt: -0.409, l_shoulder_pitch: -0.1959, l_shoulder_roll: 0.2108, l_elbow: 0.6829, r_shoulder_pitch: -0.239, r_shoulder_roll: -0.2073, r_elbow: 0.4465, l_hip_yaw: 0.0313,
    l_hip_roll: -0.1201, l_hip_pitch: 0.3064, l_knee: 0.597, l_ankle_pitch: 0.3733, l_ankle_roll: 0.0392, r_hip_yaw: 0.0315, r_hip_roll: -0.1175, r_hip_pitch: 0.5063, r_knee: 0.7645, r_ankle_pitch: 0.3408,
    r_ankle_roll: 0.0366}
- beat: 4.625
  pose: {head_pan: -0.0106, head_tilt: -0.4049, l_shoulder_pitch: -0.1865, l_shoulder_roll: 0.2136, l_elbow: 0.6602, r_shoulder_pitch: -0.2205, r_shoulder_roll: -0.2048, r_elbow: 0.4271, l_hip_yaw: 0.0243,
    l_hip_roll: -0.1173, l_hip_pitch: 0.3137, l_knee: 0.5972, l_ankle_pitch: 0.37, l_ankle_roll: 0.0383, r_hip_yaw: 0.0246, r_hip_roll: -0.1145, r_hip_pitch: 0.5092, r_knee: 0.7607, r_ankle_pitch: 0.3379,
    r_ankle_roll: 0.0355}
- beat: 4.75
  pose: {head_pan: -0.0114, head_tilt: -0.4014, l_shoulder_pitch: -0.1771, l_shoulder_roll: 0.2178, l_elbow: 0.638, r_shoulder_pitch: -0.2106, r_shoulder_roll: -0.2011, r_elbow: 0.4122, l_hip_yaw: 0.0177,
    l_hip_roll: -0.1147, l_hip_pitch: 0.3206, l_knee: 0.5972, l_ankle_pitch: 0.3669, l_ankle_roll: 0.0374, r_hip_yaw: 0.018, r_hip_roll: -0.1118, r_hip_pitch: 0.5122, r_knee: 0.7572, r_ankle_pitch: 0.3353,
    r_ankle_roll: 0.0345}
- beat: 4.875
  pose: {head_pan: -0.0119, head_tilt: -0.3995, l_shoulder_pitch: -0.1707, l_shoulder_roll: 0.221, l_elbow: 0.624, r_shoulder_pitch: -0.2078, r_shoulder_roll: -0.1974, r_elbow: 0.4037, l_hip_yaw: 0.0133,
    l_hip_roll: -0.1129, l_hip_pitch: 0.325, l_knee: 0.5972, l_ankle_pitch: 0.365, l_ankle_roll: 0.0368, r_hip_yaw: 0.0136, r_hip_roll: -0.11, r_hip_pitch: 0.5139, r_knee: 0.755, r_ankle_pitch: 0.3338,
    r_ankle_roll: 0.0338}
- beat: 5
  pose: {head_pan: -0.0122, head_tilt: -0.3985, l_shoulder_pitch: -0.1671, l_shoulder_roll: 0.2228, l_elbow: 0.6161, r_shoulder_pitch: -0.2074, r_shoulder_roll: -0.1948, r_elbow: 0.3997, l_hip_yaw: 0.0106,
    l_hip_roll: -0.1118, l_hip_pitch: 0.3275, l_knee: 0.5972, l_ankle_pitch: 0.3639, l_ankle_roll: 0.0364, r_hip_yaw: 0.0109, r_hip_roll: -0.1088, r_hip_pitch: 0.5149, r_knee: 0.7538, r_ankle_pitch: 0.333,
    r_ankle_roll: 0.0333}
- beat: 5.125
  pose: {head_pan: -0.0125, head_tilt: -0.3978, l_shoulder_pitch: -0.164, l_shoulder_roll: 0.224, l_elbow: 0.6098, r_shoulder_pitch: -0.2087, r_shoulder_roll: -0.192, r_elbow: 0.3978, l_hip_yaw: 0.0078,
    l_hip_roll: -0.1108, l_hip_pitch: 0.3298, l_knee: 0.5972, l_ankle_pitch: 0.3628, l_ankle_roll: 0.036, r_hip_yaw: 0.0081, r_hip_roll: -0.1077, r_hip_pitch: 0.5156, r_knee: 0.7526, r_ankle_pitch: 0.3324,
    r_ankle_roll: 0.0329}
- beat: 5.25
  pose: {head_pan: -0.0132, head_tilt: -0.3971, l_shoulder_pitch: -0.1598, l_shoulder_roll: 0.2251, l_elbow: 0.6013, r_shoulder_pitch: -0.2118, r_shoulder_roll: -0.1878, r_elbow: 0.3966, l_hip_yaw: 0.0031,
    l_hip_roll: -0.1091, l_hip_pitch: 0.3334, l_knee: 0.5971, l_ankle_pitch: 0.3612, l_ankle_roll: 0.0354, r_hip_yaw: 0.0034, r_hip_roll: -0.106, r_hip_pitch: 0.5167, r_knee: 0.7509, r_ankle_pitch: 0.3315,
    r_ankle_roll: 0.0322}
- beat: 5.375
  pose: {head_pan: -0.014, head_tilt: -0.3968, l_shoulder_pitch: -0.1575, l_shoulder_roll: 0.2237, l_elbow: 0.5955, r_shoulder_pitch: -0.2175, r_shoulder_roll: -0.1838, r_elbow: 0.399, l_hip_yaw: -0.0042,
    l_hip_roll: -0.1074, l_hip_pitch: 0.3381, l_knee: 0.5969, l_ankle_pitch: 0.3587, l_ankle_roll: 0.0349, r_hip_yaw: -0.0039, r_hip_roll: -0.1042, r_hip_pitch: 0.5181, r_knee: 0.749, r_ankle_pitch: 0.3308,
    r_ankle_roll: 0.0317}
- beat: 5.5
  pose: {head_pan: -0.0143, head_tilt: -0.3973, l_shoulder_pitch: -0.1631, l_shoulder_roll: 0.2175, l_elbow: 0.6029, r_shoulder_pitch: -0.2227, r_shoulder_roll: -0.1846, r_elbow: 0.4044, l_hip_yaw: -0.0126,
    l_hip_roll: -0.1073, l_hip_pitch: 0.342, l_knee: 0.5958, l_ankle_pitch: 0.356, l_ankle_roll: 0.0351, r_hip_yaw: -0.0123, r_hip_roll: -0.1041, r_hip_pitch: 0.5195, r_knee: 0.7486, r_ankle_pitch: 0.3313,
    r_ankle_roll: 0.0319}
- beat: 5.625
  pose: {head_pan: -0.0145, head_tilt: -0.3978, l_shoulder_pitch: -0.1678, l_shoulder_roll: 0.2112, l_elbow: 0.6155, r_shoulder_pitch: -0.2295, r_shoulder_roll: -0.1863, r_elbow: 0.4088, l_hip_yaw: -0.0222,
    l_hip_roll: -0.1084, l_hip_pitch: 0.3443, l_knee: 0.5944, l_ankle_pitch: 0.3533, l_ankle_roll: 0.0357, r_hip_yaw: -0.0219, r_hip_roll: -0.1053, r_hip_pitch: 0.5197, r_knee: 0.7499, r_ankle_pitch: 0.3334,
    r_ankle_roll: 0.0326}
- beat: 5.75
  pose: {head_pan: -0.0152, head_tilt: -0.3987, l_shoulder_pitch: -0.1663, l_shoulder_roll: 0.2086, l_elbow: 0.6227, r_shoulder_pitch: -0.2358, r_shoulder_roll: -0.1876, r_elbow: 0.4105, l_hip_yaw: -0.0311,
    l_hip_roll: -0.1094, l_hip_pitch: 0.3454, l_knee: 0.5933, l_ankle_pitch: 0.3513, l_ankle_roll: 0.0362, r_hip_yaw: -0.0308, r_hip_roll: -0.1064, r_hip_pitch: 0.519, r_knee: 0.7514, r_ankle_pitch: 0.3357,
    r_ankle_roll: 0.0332}
- beat: 5.875
  pose: {head_pan: -0.0156, head_tilt: -0.3996, l_shoulder_pitch: -0.1651, l_shoulder_roll: 0.2078, l_elbow: 0.6271, r_shoulder_pitch: -0.2398, r_shoulder_roll: -0.1888, r_elbow: 0.4106, l_hip_yaw: -0.0365,
    l_hip_roll: -0.1098, l_hip_pitch: 0.3457, l_knee: 0.5929, l_ankle_pitch: 0.3503, l_ankle_roll: 0.0364, r_hip_yaw: -0.0362, r_hip_roll: -0.1069, r_hip_pitch: 0.5181, r_knee: 0.7524, r_ankle_pitch: 0.3373,
    r_ankle_roll: 0.0335}
- beat: 6
  pose: {head_pan: -0.0159, head_tilt: -0.4001, l_shoulder_pitch: -0.1648, l_shoulder_roll: 0.2075, l_elbow: 0.63, r_shoulder_pitch: -0.2422, r_shoulder_roll: -0.1896, r_elbow: 0.4105, l_hip_yaw: -0.0395,
    l_hip_roll: -0.11, l_hip_pitch: 0.3457, l_knee: 0.5927, l_ankle_pitch: 0.3498, l_ankle_roll: 0.0365, r_hip_yaw: -0.0392, r_hip_roll: -0.1071, r_hip_pitch: 0.5174, r_knee: 0.7529, r_ankle_pitch: 0.3383,
    r_ankle_roll: 0.0337}
- beat: 6.125
  pose: {head_pan: -0.0162, head_tilt: -0.4007, l_shoulder_pitch: -0.1655, l_shoulder_roll: 0.2076, l_elbow: 0.6336, r_shoulder_pitch: -0.2447, r_shoulder_roll: -0.1907, r_elbow: 0.4103, l_hip_yaw: -0.0421,
    l_hip_roll: -0.11, l_hip_pitch: 0.3456, l_knee: 0.5927, l_ankle_pitch: 0.3496, l_ankle_roll: 0.0366, r_hip_yaw: -0.0418, r_hip_roll: -0.1072, r_hip_pitch: 0.5166, r_knee: 0.7533, r_ankle_pitch: 0.3392,
    r_ankle_roll: 0.0338}
- beat: 6.25
  pose: {head_pan: -0.0167, head_tilt: -0.4016, l_shoulder_pitch: -0.1675, l_shoulder_roll: 0.208, l_elbow: 0.6395, r_shoulder_pitch: -0.249, r_shoulder_roll: -0.1925, r_elbow: 0.4101, l_hip_yaw: -0.0464,
    l_hip_roll: -0.1097, l_hip_pitch: 0.3453, l_knee: 0.5928, l_ankle_pitch: 0.3493, l_ankle_roll: 0.0366, r_hip_yaw: -0.0461, r_hip_roll: -0.107, r_hip_pitch: 0.5149, r_knee: 0.7538, r_ankle_pitch: 0.3407,
    r_ankle_roll: 0.0338}
- beat: 6.375
  pose: {head_pan: -0.0175, head_tilt: -0.4023, l_shoulder_pitch: -0.1714, l_shoulder_roll: 0.2096, l_elbow: 0.6456, r_shoulder_pitch: -0.2552, r_shoulder_roll: -0.195, r_elbow: 0.4103, l_hip_yaw: -0.0527,
    l_hip_roll: -0.1088, l_hip_pitch: 0.3444, l_knee: 0.5934, l_ankle_pitch: 0.3494, l_ankle_roll: 0.0364, r_hip_yaw: -0.0524, r_hip_roll: -0.1062, r_hip_pitch: 0.5116, r_knee: 0.7543, r_ankle_pitch: 0.343,
    r_ankle_roll: 0.0337}
- beat: 6.5
  pose: {head_pan: -0.0188, head_tilt: -0.401, l_shoulder_pitch: -0.1751, l_shoulder_roll: 0.211, l_elbow: 0.6376, r_shoulder_pitch: -0.2589, r_shoulder_roll: -0.1952, r_elbow: 0.4102, l_hip_yaw: -0.0599,
    l_hip_roll: -0.1062, l_hip_pitch: 0.3435, l_knee: 0.595, l_ankle_pitch: 0.35, l_ankle_roll: 0.0356, r_hip_yaw: -0.0596, r_hip_roll: -0.1035, r_hip_pitch: 0.5068, r_knee: 0.7537, r_ankle_pitch: 0.3453,
    r_ankle_roll: 0.033}
- beat: 6.625
  pose: {head_pan: -0.0188, head_tilt: -0.4, l_shoulder_pitch: -0.1849, l_shoulder_roll: 0.2095, l_elbow: 0.6208, r_shoulder_pitch: -0.2575, r_shoulder_roll: -0.1922, r_elbow: 0.4097, l_hip_yaw: -0.0627,
    l_hip_roll: -0.1011, l_hip_pitch: 0.3409, l_knee: 0.5986, l_ankle_pitch: 0.353, l_ankle_roll: 0.034, r_hip_yaw: -0.0625, r_hip_roll: -0.0984, r_hip_pitch: 0.4999, r_knee: 0.7512, r_ankle_pitch: 0.3466,
    r_ankle_roll: 0.0313}
- beat: 6.75
  pose: {head_pan: -0.0166, head_tilt: -0.4014, l_shoulder_pitch: -0.1989, l_shoulder_roll: 0.208, l_elbow: 0.6081, r_shoulder_pitch: -0.2555, r_shoulder_roll: -0.1901, r_elbow: 0.4108, l_hip_yaw: -0.0601,
    l_hip_roll: -0.0955, l_hip_pitch: 0.3353, l_knee: 0.6035, l_ankle_pitch: 0.3585, l_ankle_roll: 0.0323, r_hip_yaw: -0.0598, r_hip_roll: -0.0925, r_hip_pitch: 0.4911, r_knee: 0.7485, r_ankle_pitch: 0.3478,
    r_ankle_roll: 0.0293}
- beat: 6.875
  pose: {head_pan: -0.0144, head_tilt: -0.4026, l_shoulder_pitch: -0.2075, l_shoulder_roll: 0.2077, l_elbow: 0.5989, r_shoulder_pitch: -0.2547, r_shoulder_roll: -0.1889, r_elbow: 0.4114, l_hip_yaw: -0.0573,
    l_hip_roll: -0.0909, l_hip_pitch: 0.3313, l_knee: 0.6073, l_ankle_pitch: 0.3628, l_ankle_roll: 0.0308, r_hip_yaw: -0.057, r_hip_roll: -0.0877, r_hip_pitch: 0.4846, r_knee: 0.7462, r_ankle_pitch: 0.3483,
    r_ankle_roll: 0.0276}
- beat: 7
  pose: {head_pan: -0.0128, head_tilt: -0.4031, l_shoulder_pitch: -0.2118, l_shoulder_roll: 0.2078, l_elbow: 0.5926, r_shoulder_pitch: -0.2545, r_shoulder_roll: -0.188, r_elbow: 0.4115, l_hip_yaw: -0.0556,
    l_hip_roll: -0.0877, l_hip_pitch: 0.329, l_knee: 0.6098, l_ankle_pitch: 0.3654, l_ankle_roll: 0.0298, r_hip_yaw: -0.0554, r_hip_roll: -0.0844, r_hip_pitch: 0.4807, r_knee: 0.7445, r_ankle_pitch: 0.3484,
    r_ankle_roll: 0.0265}
- beat: 7.125
  pose: {head_pan: -0.0111, head_tilt: -0.4032, l_shoulder_pitch: -0.2148, l_shoulder_roll: 0.2082, l_elbow: 0.5854, r_shoulder_pitch: -0.2546, r_shoulder_roll: -0.1865, r_elbow: 0.4105, l_hip_yaw: -0.0542,
    l_hip_roll: -0.0839, l_hip_pitch: 0.3272, l_knee: 0.6127, l_ankle_pitch: 0.3681, l_ankle_roll: 0.0285, r_hip_yaw: -0.054, r_hip_roll: -0.0805, r_hip_pitch: 0.4767, r_knee: 0.7422, r_ankle_pitch: 0.3482,
    r_ankle_roll: 0.0251}
- beat: 7.25
  pose: {head_pan: -0.0081, head_tilt: -0.4029, l_shoulder_pitch: -0.2187, l_shoulder_roll: 0.2093, l_elbow: 0.5724, r_shoulder_pitch: -0.255, r_shoulder_roll: -0.1831, r_elbow: 0.4079, l_hip_yaw: -0.0522,
    l_hip_roll: -0.0767, l_hip_pitch: 0.3244, l_knee: 0.6178, l_ankle_pitch: 0.3728, l_ankle_roll: 0.0261, r_hip_yaw: -0.0519, r_hip_roll: -0.0731, r_hip_pitch: 0.4696, r_knee: 0.7379, r_ankle_pitch: 0.3477,
    r_ankle_roll: 0.0225}
- beat: 7.375
  pose: {head_pan: -0.0033, head_tilt: -0.4019, l_shoulder_pitch: -0.2225, l_shoulder_roll: 0.2119, l_elbow: 0.551, r_shoulder_pitch: -0.2552, r_shoulder_roll: -0.1756, r_elbow: 0.402, l_hip_yaw: -0.0495,
    l_hip_roll: -0.0635, l_hip_pitch: 0.3202, l_knee: 0.6271, l_ankle_pitch: 0.3807, l_ankle_roll: 0.0218, r_hip_yaw: -0.0492, r_hip_roll: -0.0596, r_hip_pitch: 0.4573, r_knee: 0.7301, r_ankle_pitch: 0.3467,
    r_ankle_roll: 0.0178}
- beat: 7.5
  pose: {head_pan: 0.0029, head_tilt: -0.3998, l_shoulder_pitch: -0.2258, l_shoulder_roll: 0.2156, l_elbow: 0.5266, r_shoulder_pitch: -0.2477, r_shoulder_roll: -0.1666, r_elbow: 0.3966, l_hip_yaw: -0.0445,
    l_hip_roll: -0.0442, l_hip_pitch: 0.315, l_knee: 0.641, l_ankle_pitch: 0.3921, l_ankle_roll: 0.0153, r_hip_yaw: -0.0443, r_hip_roll: -0.0399, r_hip_pitch: 0.4407, r_knee: 0.7187, r_ankle_pitch: 0.3442,
    r_ankle_roll: 0.011}
- beat: 7.625
  pose: {head_pan: 0.0093, head_tilt: -0.3946, l_shoulder_pitch: -0.2315, l_shoulder_roll: 0.2183, l_elbow: 0.5012, r_shoulder_pitch: -0.2305, r_shoulder_roll: -0.1615, r_elbow: 0.3992, l_hip_yaw: -0.0354,
    l_hip_roll: -0.02, l_hip_pitch: 0.3117, l_knee: 0.6582, l_ankle_pitch: 0.4055, l_ankle_roll: 0.0073, r_hip_yaw: -0.0351, r_hip_roll: -0.0153, r_hip_pitch: 0.4241, r_knee: 0.7039, r_ankle_pitch: 0.3387,
    r_ankle_roll: 0.0026}
- beat: 7.75
  pose: {head_pan: 0.0146, head_tilt: -0.3887, l_shoulder_pitch: -0.2323, l_shoulder_roll: 0.2227, l_elbow: 0.47, r_shoulder_pitch: -0.2164, r_shoulder_roll: -0.1579, r_elbow: 0.4119, l_hip_yaw: -0.0272,
    l_hip_roll: 0.001, l_hip_pitch: 0.3106, l_knee: 0.6732, l_ankle_pitch: 0.4165, l_ankle_roll: 0.0003, r_hip_yaw: -0.027, r_hip_roll: 0.0058, r_hip_pitch: 0.4117, r_knee: 0.691, r_ankle_pitch: 0.3333,
    r_ankle_roll: -0.0046}
- beat: 7.875
  pose: {head_pan: 0.0177, head_tilt: -0.3844, l_shoulder_pitch: -0.2284, l_shoulder_roll: 0.226, l_elbow: 0.4466, r_shoulder_pitch: -0.2087, r_shoulder_roll: -0.1559, r_elbow: 0.4237, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0136, l_hip_pitch: 0.3108, l_knee: 0.6821, l_ankle_pitch: 0.4228, l_ankle_roll: -0.004, r_hip_yaw: -0.0227, r_hip_roll: 0.0185, r_hip_pitch: 0.405, r_knee: 0.6834, r_ankle_pitch: 0.3298,
    r_ankle_roll: -0.0088}
- beat: 8
  pose: {head_pan: 0.0194, head_tilt: -0.3816, l_shoulder_pitch: -0.2248, l_shoulder_roll: 0.2277, l_elbow: 0.4326, r_shoulder_pitch: -0.2046, r_shoulder_roll: -0.1552, r_elbow: 0.4313, l_hip_yaw: -0.0207,
    l_hip_roll: 0.0206, l_hip_pitch: 0.3112, l_knee: 0.6871, l_ankle_pitch: 0.4261, l_ankle_roll: -0.0063, r_hip_yaw: -0.0204, r_hip_roll: 0.0254, r_hip_pitch: 0.4016, r_knee: 0.6792, r_ankle_pitch: 0.3277,
    r_ankle_roll: -0.0112}
- beat: 8.125
  pose: {head_pan: 0.0211, head_tilt: -0.3786, l_shoulder_pitch: -0.2206, l_shoulder_roll: 0.2287, l_elbow: 0.421, r_shoulder_pitch: -0.2001, r_shoulder_roll: -0.1556, r_elbow: 0.4382, l_hip_yaw: -0.0184,
    l_hip_roll: 0.0267, l_hip_pitch: 0.3118, l_knee: 0.6915, l_ankle_pitch: 0.4289, l_ankle_roll: -0.0084, r_hip_yaw: -0.0182, r_hip_roll: 0.0315, r_hip_pitch: 0.3989, r_knee: 0.6754, r_ankle_pitch: 0.3258,
    r_ankle_roll: -0.0132}
- beat: 8.25
  pose: {head_pan: 0.0242, head_tilt: -0.3733, l_shoulder_pitch: -0.2138, l_shoulder_roll: 0.2293, l_elbow: 0.4049, r_shoulder_pitch: -0.1918, r_shoulder_roll: -0.1578, r_elbow: 0.4483, l_hip_yaw: -0.0141,
    l_hip_roll: 0.036, l_hip_pitch: 0.3128, l_knee: 0.6983, l_ankle_pitch: 0.4333, l_ankle_roll: -0.0114, r_hip_yaw: -0.0139, r_hip_roll: 0.0407, r_hip_pitch: 0.3952, r_knee: 0.6697, r_ankle_pitch: 0.3224,
    r_ankle_roll: -0.0161}
- beat: 8.375
  pose: {head_pan: 0.0295, head_tilt: -0.3649, l_shoulder_pitch: -0.2049, l_shoulder_roll: 0.2287, l_elbow: 0.3893, r_shoulder_pitch: -0.1759, r_shoulder_roll: -0.1652, r_elbow: 0.4603, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0474, l_hip_pitch: 0.3141, l_knee: 0.7068, l_ankle_pitch: 0.4391, l_ankle_roll: -0.0151, r_hip_yaw: -0.0054, r_hip_roll: 0.052, r_hip_pitch: 0.3916, r_knee: 0.6626, r_ankle_pitch: 0.3174,
    r_ankle_roll: -0.0197}
- beat: 8.5
  pose: {head_pan: 0.0345, head_tilt: -0.3546, l_shoulder_pitch: -0.1914, l_shoulder_roll: 0.2282, l_elbow: 0.3837, r_shoulder_pitch: -0.1566, r_shoulder_roll: -0.174, r_elbow: 0.4745, l_hip_yaw: 0.0035,
    l_hip_roll: 0.0581, l_hip_pitch: 0.3162, l_knee: 0.715, l_ankle_pitch: 0.4442, l_ankle_roll: -0.0185, r_hip_yaw: 0.0037, r_hip_roll: 0.0625, r_hip_pitch: 0.3894, r_knee: 0.6558, r_ankle_pitch: 0.3119,
    r_ankle_roll: -0.023}
- beat: 8.625
  pose: {head_pan: 0.0372, head_tilt: -0.3475, l_shoulder_pitch: -0.178, l_shoulder_roll: 0.2264, l_elbow: 0.3949, r_shoulder_pitch: -0.1406, r_shoulder_roll: -0.1756, r_elbow: 0.4819, l_hip_yaw: 0.0074,
    l_hip_roll: 0.0676, l_hip_pitch: 0.3183, l_knee: 0.7225, l_ankle_pitch: 0.4482, l_ankle_roll: -0.0216, r_hip_yaw: 0.0076, r_hip_roll: 0.0719, r_hip_pitch: 0.3864, r_knee: 0.6502, r_ankle_pitch: 0.308,
    r_ankle_roll: -0.0259}
- beat: 8.75
  pose: {head_pan: 0.0403, head_tilt: -0.3454, l_shoulder_pitch: -0.175, l_shoulder_roll: 0.2245, l_elbow: 0.4105, r_shoulder_pitch: -0.1292, r_shoulder_roll: -0.1741, r_elbow: 0.482, l_hip_yaw: 0.0106,
    l_hip_roll: 0.0739, l_hip_pitch: 0.3178, l_knee: 0.7275, l_ankle_pitch: 0.4518, l_ankle_roll: -0.0237, r_hip_yaw: 0.0107, r_hip_roll: 0.078, r_hip_pitch: 0.383, r_knee: 0.6473, r_ankle_pitch: 0.3063,
    r_ankle_roll: -0.0278}
- beat: 8.875
  pose: {head_pan: 0.0424, head_tilt: -0.3451, l_shoulder_pitch: -0.175, l_shoulder_roll: 0.2243, l_elbow: 0.4195, r_shoulder_pitch: -0.1232, r_shoulder_roll: -0.1731, r_elbow: 0.4805, l_hip_yaw: 0.0118,
    l_hip_roll: 0.077, l_hip_pitch: 0.3165, l_knee: 0.7301, l_ankle_pitch: 0.4539, l_ankle_roll: -0.0248, r_hip_yaw: 0.012, r_hip_roll: 0.081, r_hip_pitch: 0.3804, r_knee: 0.6463, r_ankle_pitch: 0.3061,
    r_ankle_roll: -0.0288}
- beat: 9
  pose: {head_pan: 0.0433, head_tilt: -0.3452, l_shoulder_pitch: -0.1748, l_shoulder_roll: 0.2247, l_elbow: 0.4242, r_shoulder_pitch: -0.1199, r_shoulder_roll: -0.1726, r_elbow: 0.4785, l_hip_yaw: 0.0119,
    l_hip_roll: 0.0784, l_hip_pitch: 0.3156, l_knee: 0.7314, l_ankle_pitch: 0.4549, l_ankle_roll: -0.0253, r_hip_yaw: 0.012, r_hip_roll: 0.0824, r_hip_pitch: 0.3787, r_knee: 0.6459, r_ankle_pitch: 0.3063,
    r_ankle_roll: -0.0293}
- beat: 9.125
  pose: {head_pan: 0.0437, head_tilt: -0.3454, l_shoulder_pitch: -0.1732, l_shoulder_roll: 0.2258, l_elbow: 0.4277, r_shoulder_pitch: -0.1165, r_shoulder_roll: -0.1725, r_elbow: 0.4723, l_hip_yaw: 0.0101,
    l_hip_roll: 0.0792, l_hip_pitch: 0.3147, l_knee: 0.7322, l_ankle_pitch: 0.4555, l_ankle_roll: -0.0256, r_hip_yaw: 0.0103, r_hip_roll: 0.0832, r_hip_pitch: 0.3769, r_knee: 0.646, r_ankle_pitch: 0.3071,
    r_ankle_roll: -0.0295}
- beat: 9.25
  pose: {head_pan: 0.0434, head_tilt: -0.3461, l_shoulder_pitch: -0.1687, l_shoulder_roll: 0.228, l_elbow: 0.4331, r_shoulder_pitch: -0.1106, r_shoulder_roll: -0.1731, r_elbow: 0.4558, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0793, l_hip_pitch: 0.3131, l_knee: 0.7328, l_ankle_pitch: 0.4556, l_ankle_roll: -0.0255, r_hip_yaw: 0.0048, r_hip_roll: 0.0833, r_hip_pitch: 0.3736, r_knee: 0.647, r_ankle_pitch: 0.3092,
    r_ankle_roll: -0.0295}
- beat: 9.375
  pose: {head_pan: 0.0407, head_tilt: -0.3483, l_shoulder_pitch: -0.1604, l_shoulder_roll: 0.2302, l_elbow: 0.4435, r_shoulder_pitch: -0.1031, r_shoulder_roll: -0.1778, r_elbow: 0.4178, l_hip_yaw: -0.01,
    l_hip_roll: 0.0746, l_hip_pitch: 0.3106, l_knee: 0.7305, l_ankle_pitch: 0.4529, l_ankle_roll: -0.0237, r_hip_yaw: -0.0099, r_hip_roll: 0.0786, r_hip_pitch: 0.3691, r_knee: 0.651, r_ankle_pitch: 0.3149,
    r_ankle_roll: -0.0278}
- beat: 9.5
  pose: {head_pan: 0.0358, head_tilt: -0.3542, l_shoulder_pitch: -0.1681, l_shoulder_roll: 0.2277, l_elbow: 0.4701, r_shoulder_pitch: -0.1111, r_shoulder_roll: -0.194, r_elbow: 0.3892, l_hip_yaw: -0.0319,
    l_hip_roll: 0.0585, l_hip_pitch: 0.305, l_knee: 0.7206, l_ankle_pitch: 0.4457, l_ankle_roll: -0.0178, r_hip_yaw: -0.0317, r_hip_roll: 0.0627, r_hip_pitch: 0.3661, r_knee: 0.6617, r_ankle_pitch: 0.3257,
    r_ankle_roll: -0.022}
- beat: 9.625
  pose: {head_pan: 0.0301, head_tilt: -0.3619, l_shoulder_pitch: -0.1875, l_shoulder_roll: 0.2274, l_elbow: 0.4928, r_shoulder_pitch: -0.1439, r_shoulder_roll: -0.2162, r_elbow: 0.3982, l_hip_yaw: -0.0539,
    l_hip_roll: 0.0367, l_hip_pitch: 0.2976, l_knee: 0.7067, l_ankle_pitch: 0.4371, l_ankle_roll: -0.01, r_hip_yaw: -0.0538, r_hip_roll: 0.0409, r_hip_pitch: 0.365, r_knee: 0.676, r_ankle_pitch: 0.3389,
    r_ankle_roll: -0.0142}
- beat: 9.75
  pose: {head_pan: 0.0245, head_tilt: -0.367, l_shoulder_pitch: -0.2013, l_shoulder_roll: 0.2278, l_elbow: 0.505, r_shoulder_pitch: -0.1755, r_shoulder_roll: -0.232, r_elbow: 0.4072, l_hip_yaw: -0.0737,
    l_hip_roll: 0.0172, l_hip_pitch: 0.2929, l_knee: 0.6943, l_ankle_pitch: 0.4287, l_ankle_roll: -0.0032, r_hip_yaw: -0.0736, r_hip_roll: 0.0211, r_hip_pitch: 0.3658, r_knee: 0.6887, r_ankle_pitch: 0.3501,
    r_ankle_roll: -0.0071}
- beat: 9.875
  pose: {head_pan: 0.0204, head_tilt: -0.3694, l_shoulder_pitch: -0.213, l_shoulder_roll: 0.2272, l_elbow: 0.5146, r_shoulder_pitch: -0.1928, r_shoulder_roll: -0.2396, r_elbow: 0.4052, l_hip_yaw: -0.0868,
    l_hip_roll: 0.0047, l_hip_pitch: 0.2912, l_knee: 0.6862, l_ankle_pitch: 0.4228, l_ankle_roll: 0.0012, r_hip_yaw: -0.0867, r_hip_roll: 0.0083, r_hip_pitch: 0.3675, r_knee: 0.6966, r_ankle_pitch: 0.3569,
    r_ankle_roll: -0.0024}
- beat: 10
  pose: {head_pan: 0.0178, head_tilt: -0.3705, l_shoulder_pitch: -0.2216, l_shoulder_roll: 0.2267, l_elbow: 0.5209, r_shoulder_pitch: -0.2016, r_shoulder_roll: -0.2431, r_elbow: 0.4008, l_hip_yaw: -0.0945,
    l_hip_roll: -0.0025, l_hip_pitch: 0.2906, l_knee: 0.6814, l_ankle_pitch: 0.4192, l_ankle_roll: 0.0037, r_hip_yaw: -0.0944, r_hip_roll: 0.0009, r_hip_pitch: 0.3688, r_knee: 0.7012, r_ankle_pitch: 0.3608,
    r_ankle_roll: 0.0003}
- beat: 10.125
  pose: {head_pan: 0.0154, head_tilt: -0.3714, l_shoulder_pitch: -0.2312, l_shoulder_roll: 0.2263, l_elbow: 0.5256, r_shoulder_pitch: -0.2083, r_shoulder_roll: -0.2451, r_elbow: 0.3928, l_hip_yaw: -0.1015,
    l_hip_roll: -0.0091, l_hip_pitch: 0.2905, l_knee: 0.677, l_ankle_pitch: 0.4158, l_ankle_roll: 0.0059, r_hip_yaw: -0.1014, r_hip_roll: -0.006, r_hip_pitch: 0.3705, r_knee: 0.7053, r_ankle_pitch: 0.3641,
    r_ankle_roll: 0.0028}
- beat: 10.25
  pose: {head_pan: 0.012, head_tilt: -0.3729, l_shoulder_pitch: -0.2465, l_shoulder_roll: 0.226, l_elbow: 0.5301, r_shoulder_pitch: -0.2171, r_shoulder_roll: -0.2467, r_elbow: 0.3765, l_hip_yaw: -0.1115,
    l_hip_roll: -0.0194, l_hip_pitch: 0.2905, l_knee: 0.6699, l_ankle_pitch: 0.4104, l_ankle_roll: 0.0093, r_hip_yaw: -0.1114, r_hip_roll: -0.0166, r_hip_pitch: 0.3737, r_knee: 0.7118, r_ankle_pitch: 0.3691,
    r_ankle_roll: 0.0066}
- beat: 10.375
  pose: {head_pan: 0.0096, head_tilt: -0.3757, l_shoulder_pitch: -0.2622, l_shoulder_roll: 0.2252, l_elbow: 0.5274, r_shoulder_pitch: -0.2236, r_shoulder_roll: -0.2434, r_elbow: 0.3472, l_hip_yaw: -0.1207,
    l_hip_roll: -0.0326, l_hip_pitch: 0.2902, l_knee: 0.6607, l_ankle_pitch: 0.404, l_ankle_roll: 0.0136, r_hip_yaw: -0.1206, r_hip_roll: -0.0303, r_hip_pitch: 0.3791, r_knee: 0.7204, r_ankle_pitch: 0.3749,
    r_ankle_roll: 0.0113}
- beat: 10.5
  pose: {head_pan: 0.0096, head_tilt: -0.3767, l_shoulder_pitch: -0.2603, l_shoulder_roll: 0.2221, l_elbow: 0.5119, r_shoulder_pitch: -0.2263, r_shoulder_roll: -0.2306, r_elbow: 0.317, l_hip_yaw: -0.1262,
    l_hip_roll: -0.04, l_hip_pitch: 0.2897, l_knee: 0.6556, l_ankle_pitch: 0.4005, l_ankle_roll: 0.0158, r_hip_yaw: -0.1261, r_hip_roll: -0.0381, r_hip_pitch: 0.3819, r_knee: 0.7257, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.0139}
- beat: 10.625
  pose: {head_pan: 0.007, head_tilt: -0.3704, l_shoulder_pitch: -0.2491, l_shoulder_roll: 0.2257, l_elbow: 0.4884, r_shoulder_pitch: -0.2324, r_shoulder_roll: -0.2167, r_elbow: 0.3004, l_hip_yaw: -0.1361,
    l_hip_roll: -0.0369, l_hip_pitch: 0.2936, l_knee: 0.6567, l_ankle_pitch: 0.399, l_ankle_roll: 0.0145, r_hip_yaw: -0.1361, r_hip_roll: -0.0354, r_hip_pitch: 0.3806, r_knee: 0.7235, r_ankle_pitch: 0.3788,
    r_ankle_roll: 0.0129}
- beat: 10.75
  pose: {head_pan: 0.005, head_tilt: -0.3649, l_shoulder_pitch: -0.243, l_shoulder_roll: 0.2273, l_elbow: 0.4715, r_shoulder_pitch: -0.229, r_shoulder_roll: -0.2105, r_elbow: 0.3016, l_hip_yaw: -0.1399,
    l_hip_roll: -0.0315, l_hip_pitch: 0.2962, l_knee: 0.6599, l_ankle_pitch: 0.3998, l_ankle_roll: 0.0126, r_hip_yaw: -0.1398, r_hip_roll: -0.0301, r_hip_pitch: 0.3783, r_knee: 0.7197, r_ankle_pitch: 0.3774,
    r_ankle_roll: 0.0112}
- beat: 10.875
  pose: {head_pan: 0.0044, head_tilt: -0.3625, l_shoulder_pitch: -0.2402, l_shoulder_roll: 0.2241, l_elbow: 0.4612, r_shoulder_pitch: -0.2217, r_shoulder_roll: -0.2089, r_elbow: 0.3093, l_hip_yaw: -0.1383,
    l_hip_roll: -0.0274, l_hip_pitch: 0.2964, l_knee: 0.6628, l_ankle_pitch: 0.4017, l_ankle_roll: 0.0112, r_hip_yaw: -0.1382, r_hip_roll: -0.0259, r_hip_pitch: 0.3763, r_knee: 0.7169, r_ankle_pitch: 0.3759,
    r_ankle_roll: 0.0097}
- beat: 11
  pose: {head_pan: 0.0042, head_tilt: -0.3614, l_shoulder_pitch: -0.2384, l_shoulder_roll: 0.2209, l_elbow: 0.4546, r_shoulder_pitch: -0.216, r_shoulder_roll: -0.2085, r_elbow: 0.3155, l_hip_yaw: -0.1362,
    l_hip_roll: -0.0246, l_hip_pitch: 0.2962, l_knee: 0.6649, l_ankle_pitch: 0.4032, l_ankle_roll: 0.0104, r_hip_yaw: -0.1361, r_hip_roll: -0.0229, r_hip_pitch: 0.3748, r_knee: 0.7151, r_ankle_pitch: 0.3748,
    r_ankle_roll: 0.0088}
- beat: 11.125
  pose: {head_pan: 0.0042, head_tilt: -0.3602, l_shoulder_pitch: -0.2351, l_shoulder_roll: 0.2176, l_elbow: 0.4473, r_shoulder_pitch: -0.2097, r_shoulder_roll: -0.2081, r_elbow: 0.321, l_hip_yaw: -0.133,
    l_hip_roll: -0.0209, l_hip_pitch: 0.2959, l_knee: 0.6676, l_ankle_pitch: 0.4053, l_ankle_roll: 0.0093, r_hip_yaw: -0.133, r_hip_roll: -0.0192, r_hip_pitch: 0.3731, r_knee: 0.7127, r_ankle_pitch: 0.3732,
    r_ankle_roll: 0.0075}
- beat: 11.25
  pose: {head_pan: 0.0045, head_tilt: -0.3574, l_shoulder_pitch: -0.2271, l_shoulder_roll: 0.2131, l_elbow: 0.4348, r_shoulder_pitch: -0.1981, r_shoulder_roll: -0.2067, r_elbow: 0.3269, l_hip_yaw: -0.1268,
    l_hip_roll: -0.0137, l_hip_pitch: 0.2957, l_knee: 0.6727, l_ankle_pitch: 0.4091, l_ankle_roll: 0.007, r_hip_yaw: -0.1268, r_hip_roll: -0.0116, r_hip_pitch: 0.3702, r_knee: 0.7081, r_ankle_pitch: 0.37,
    r_ankle_roll: 0.0049}
- beat: 11.375
  pose: {head_pan: 0.0059, head_tilt: -0.3508, l_shoulder_pitch: -0.209, l_shoulder_roll: 0.2106, l_elbow: 0.4196, r_shoulder_pitch: -0.1781, r_shoulder_roll: -0.2026, r_elbow: 0.3247, l_hip_yaw: -0.1151,
    l_hip_roll: 0.0003, l_hip_pitch: 0.2959, l_knee: 0.6825, l_ankle_pitch: 0.4163, l_ankle_roll: 0.0023, r_hip_yaw: -0.115, r_hip_roll: 0.0029, r_hip_pitch: 0.3652, r_knee: 0.6992, r_ankle_pitch: 0.3637,
    r_ankle_roll: -0.0003}
- beat: 11.5
  pose: {head_pan: 0.0091, head_tilt: -0.3416, l_shoulder_pitch: -0.1861, l_shoulder_roll: 0.2148, l_elbow: 0.4285, r_shoulder_pitch: -0.1557, r_shoulder_roll: -0.1967, r_elbow: 0.3178, l_hip_yaw: -0.0974,
    l_hip_roll: 0.0184, l_hip_pitch: 0.2916, l_knee: 0.6962, l_ankle_pitch: 0.428, l_ankle_roll: -0.0038, r_hip_yaw: -0.0973, r_hip_roll: 0.0216, r_hip_pitch: 0.3556, r_knee: 0.6895, r_ankle_pitch: 0.3573,
    r_ankle_roll: -0.0071}
- beat: 11.625
  pose: {head_pan: 0.0128, head_tilt: -0.3297, l_shoulder_pitch: -0.1574, l_shoulder_roll: 0.2264, l_elbow: 0.4601, r_shoulder_pitch: -0.1408, r_shoulder_roll: -0.1933, r_elbow: 0.3284, l_hip_yaw: -0.078,
    l_hip_roll: 0.0348, l_hip_pitch: 0.2848, l_knee: 0.7093, l_ankle_pitch: 0.4401, l_ankle_roll: -0.0097, r_hip_yaw: -0.078, r_hip_roll: 0.0385, r_hip_pitch: 0.3456, r_knee: 0.682, r_ankle_pitch: 0.352,
    r_ankle_roll: -0.0133}
- beat: 11.75
  pose: {head_pan: 0.0156, head_tilt: -0.3143, l_shoulder_pitch: -0.1253, l_shoulder_roll: 0.2389, l_elbow: 0.4689, r_shoulder_pitch: -0.1328, r_shoulder_roll: -0.1951, r_elbow: 0.3495, l_hip_yaw: -0.0627,
    l_hip_roll: 0.0467, l_hip_pitch: 0.2838, l_knee: 0.7176, l_ankle_pitch: 0.4469, l_ankle_roll: -0.0139, r_hip_yaw: -0.0627, r_hip_roll: 0.0506, r_hip_pitch: 0.3429, r_knee: 0.6758, r_ankle_pitch: 0.3459,
    r_ankle_roll: -0.0178}
- beat: 11.875
  pose: {head_pan: 0.017, head_tilt: -0.3036, l_shoulder_pitch: -0.106, l_shoulder_roll: 0.2457, l_elbow: 0.4674, r_shoulder_pitch: -0.129, r_shoulder_roll: -0.1983, r_elbow: 0.3635, l_hip_yaw: -0.053,
    l_hip_roll: 0.053, l_hip_pitch: 0.2839, l_knee: 0.7218, l_ankle_pitch: 0.4503, l_ankle_roll: -0.0161, r_hip_yaw: -0.0529, r_hip_roll: 0.057, r_hip_pitch: 0.3427, r_knee: 0.6723, r_ankle_pitch: 0.342,
    r_ankle_roll: -0.0201}
- beat: 12
  pose: {head_pan: 0.0177, head_tilt: -0.2976, l_shoulder_pitch: -0.096, l_shoulder_roll: 0.249, l_elbow: 0.4661, r_shoulder_pitch: -0.127, r_shoulder_roll: -0.2005, r_elbow: 0.3704, l_hip_yaw: -0.0473,
    l_hip_roll: 0.0561, l_hip_pitch: 0.2836, l_knee: 0.7239, l_ankle_pitch: 0.4522, l_ankle_roll: -0.0172, r_hip_yaw: -0.0472, r_hip_roll: 0.0602, r_hip_pitch: 0.3426, r_knee: 0.6707, r_ankle_pitch: 0.3399,
    r_ankle_roll: -0.0213}
- beat: 12.125
  pose: {head_pan: 0.018, head_tilt: -0.2923, l_shoulder_pitch: -0.0876, l_shoulder_roll: 0.2515, l_elbow: 0.4667, r_shoulder_pitch: -0.125, r_shoulder_roll: -0.2019, r_elbow: 0.3732, l_hip_yaw: -0.0421,
    l_hip_roll: 0.0589, l_hip_pitch: 0.2829, l_knee: 0.7258, l_ankle_pitch: 0.4541, l_ankle_roll: -0.0182, r_hip_yaw: -0.0421, r_hip_roll: 0.063, r_hip_pitch: 0.3422, r_knee: 0.6694, r_ankle_pitch: 0.3384,
    r_ankle_roll: -0.0223}
- beat: 12.25
  pose: {head_pan: 0.018, head_tilt: -0.2841, l_shoulder_pitch: -0.0736, l_shoulder_roll: 0.2553, l_elbow: 0.4688, r_shoulder_pitch: -0.1217, r_shoulder_roll: -0.2025, r_elbow: 0.3724, l_hip_yaw: -0.0344,
    l_hip_roll: 0.0633, l_hip_pitch: 0.2812, l_knee: 0.729, l_ankle_pitch: 0.4573, l_ankle_roll: -0.0198, r_hip_yaw: -0.0344, r_hip_roll: 0.0674, r_hip_pitch: 0.3409, r_knee: 0.6676, r_ankle_pitch: 0.3363,
    r_ankle_roll: -0.0239}
- beat: 12.375
  pose: {head_pan: 0.0161, head_tilt: -0.2731, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.2614, l_elbow: 0.4701, r_shoulder_pitch: -0.1169, r_shoulder_roll: -0.1976, r_elbow: 0.3588, l_hip_yaw: -0.025,
    l_hip_roll: 0.0705, l_hip_pitch: 0.2782, l_knee: 0.7342, l_ankle_pitch: 0.4625, l_ankle_roll: -0.0224, r_hip_yaw: -0.025, r_hip_roll: 0.0746, r_hip_pitch: 0.3375, r_knee: 0.665, r_ankle_pitch: 0.334,
    r_ankle_roll: -0.0265}
- beat: 12.5
  pose: {head_pan: 0.0121, head_tilt: -0.2618, l_shoulder_pitch: -0.0325, l_shoulder_roll: 0.2711, l_elbow: 0.4576, r_shoulder_pitch: -0.1145, r_shoulder_roll: -0.1892, r_elbow: 0.3498, l_hip_yaw: -0.0128,
    l_hip_roll: 0.0796, l_hip_pitch: 0.2724, l_knee: 0.7405, l_ankle_pitch: 0.4699, l_ankle_roll: -0.0259, r_hip_yaw: -0.0128, r_hip_roll: 0.0835, r_hip_pitch: 0.3319, r_knee: 0.6625, r_ankle_pitch: 0.3324,
    r_ankle_roll: -0.0299}
- beat: 12.625
  pose: {head_pan: 0.0093, head_tilt: -0.2518, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.2773, l_elbow: 0.4317, r_shoulder_pitch: -0.114, r_shoulder_roll: -0.19, r_elbow: 0.357, l_hip_yaw: -0.0005,
    l_hip_roll: 0.0856, l_hip_pitch: 0.2644, l_knee: 0.7447, l_ankle_pitch: 0.4769, l_ankle_roll: -0.0282, r_hip_yaw: -0.0005, r_hip_roll: 0.0894, r_hip_pitch: 0.3264, r_knee: 0.6621, r_ankle_pitch: 0.3324,
    r_ankle_roll: -0.032}
- beat: 12.75
  pose: {head_pan: 0.0075, head_tilt: -0.244, l_shoulder_pitch: -0.0319, l_shoulder_roll: 0.2762, l_elbow: 0.4021, r_shoulder_pitch: -0.1142, r_shoulder_roll: -0.1912, r_elbow: 0.3592, l_hip_yaw: 0.0055,
    l_hip_roll: 0.0884, l_hip_pitch: 0.2595, l_knee: 0.7467, l_ankle_pitch: 0.4808, l_ankle_roll: -0.0291, r_hip_yaw: 0.0055, r_hip_roll: 0.0922, r_hip_pitch: 0.3229, r_knee: 0.6623, r_ankle_pitch: 0.3331,
    r_ankle_roll: -0.0329}
- beat: 12.875
  pose: {head_pan: 0.0064, head_tilt: -0.2389, l_shoulder_pitch: -0.0352, l_shoulder_roll: 0.2737, l_elbow: 0.3848, r_shoulder_pitch: -0.1156, r_shoulder_roll: -0.1909, r_elbow: 0.361, l_hip_yaw: 0.0088,
    l_hip_roll: 0.0894, l_hip_pitch: 0.2571, l_knee: 0.7472, l_ankle_pitch: 0.4826, l_ankle_roll: -0.0295, r_hip_yaw: 0.0087, r_hip_roll: 0.0931, r_hip_pitch: 0.3216, r_knee: 0.6626, r_ankle_pitch: 0.3335,
    r_ankle_roll: -0.0332}
- beat: 13
  pose: {head_pan: 0.0059, head_tilt: -0.2357, l_shoulder_pitch: -0.0383, l_shoulder_roll: 0.272, l_elbow: 0.3761, r_shoulder_pitch: -0.117, r_shoulder_roll: -0.1907, r_elbow: 0.363, l_hip_yaw: 0.0108,
    l_hip_roll: 0.0896, l_hip_pitch: 0.2557, l_knee: 0.7473, l_ankle_pitch: 0.4835, l_ankle_roll: -0.0296, r_hip_yaw: 0.0108, r_hip_roll: 0.0934, r_hip_pitch: 0.3211, r_knee: 0.6629, r_ankle_pitch: 0.3337,
    r_ankle_roll: -0.0333}
- beat: 13.125
  pose: {head_pan: 0.0055, head_tilt: -0.2322, l_shoulder_pitch: -0.0425, l_shoulder_roll: 0.27, l_elbow: 0.3687, r_shoulder_pitch: -0.1185, r_shoulder_roll: -0.1909, r_elbow: 0.3663, l_hip_yaw: 0.0133,
    l_hip_roll: 0.0896, l_hip_pitch: 0.2543, l_knee: 0.7471, l_ankle_pitch: 0.4843, l_ankle_roll: -0.0295, r_hip_yaw: 0.0132, r_hip_roll: 0.0933, r_hip_pitch: 0.3209, r_knee: 0.6633, r_ankle_pitch: 0.3339,
    r_ankle_roll: -0.0332}
- beat: 13.25
  pose: {head_pan: 0.0051, head_tilt: -0.2261, l_shoulder_pitch: -0.0503, l_shoulder_roll: 0.2664, l_elbow: 0.3556, r_shoulder_pitch: -0.1206, r_shoulder_roll: -0.1917, r_elbow: 0.372, l_hip_yaw: 0.0176,
    l_hip_roll: 0.0895, l_hip_pitch: 0.2517, l_knee: 0.7467, l_ankle_pitch: 0.4858, l_ankle_roll: -0.0295, r_hip_yaw: 0.0176, r_hip_roll: 0.0932, r_hip_pitch: 0.3204, r_knee: 0.6641, r_ankle_pitch: 0.3344,
    r_ankle_roll: -0.0331}
- beat: 13.375
  pose: {head_pan: 0.0045, head_tilt: -0.2166, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.2595, l_elbow: 0.3262, r_shoulder_pitch: -0.1215, r_shoulder_roll: -0.1937, r_elbow: 0.3775, l_hip_yaw: 0.0244,
    l_hip_roll: 0.0896, l_hip_pitch: 0.2469, l_knee: 0.7463, l_ankle_pitch: 0.4883, l_ankle_roll: -0.0294, r_hip_yaw: 0.0244, r_hip_roll: 0.0932, r_hip_pitch: 0.3191, r_knee: 0.6654, r_ankle_pitch: 0.3353,
    r_ankle_roll: -0.033}
- beat: 13.5
  pose: {head_pan: 0.0043, head_tilt: -0.2069, l_shoulder_pitch: -0.0759, l_shoulder_roll: 0.2502, l_elbow: 0.2749, r_shoulder_pitch: -0.119, r_shoulder_roll: -0.1947, r_elbow: 0.3729, l_hip_yaw: 0.031,
    l_hip_roll: 0.0894, l_hip_pitch: 0.2406, l_knee: 0.7457, l_ankle_pitch: 0.4915, l_ankle_roll: -0.0293, r_hip_yaw: 0.0309, r_hip_roll: 0.093, r_hip_pitch: 0.3165, r_knee: 0.6675, r_ankle_pitch: 0.3373,
    r_ankle_roll: -0.0328}
- beat: 13.625
  pose: {head_pan: 0.0037, head_tilt: -0.1982, l_shoulder_pitch: -0.0855, l_shoulder_roll: 0.2435, l_elbow: 0.2423, r_shoulder_pitch: -0.1206, r_shoulder_roll: -0.1952, r_elbow: 0.3722, l_hip_yaw: 0.0351,
    l_hip_roll: 0.0876, l_hip_pitch: 0.2355, l_knee: 0.7441, l_ankle_pitch: 0.4931, l_ankle_roll: -0.0286, r_hip_yaw: 0.0351, r_hip_roll: 0.0911, r_hip_pitch: 0.315, r_knee: 0.67, r_ankle_pitch: 0.3394,
    r_ankle_roll: -0.0322}
- beat: 13.75
  pose: {head_pan: 0.0024, head_tilt: -0.1916, l_shoulder_pitch: -0.0922, l_shoulder_roll: 0.241, l_elbow: 0.2384, r_shoulder_pitch: -0.1338, r_shoulder_roll: -0.2001, r_elbow: 0.4029, l_hip_yaw: 0.0369,
    l_hip_roll: 0.0857, l_hip_pitch: 0.2318, l_knee: 0.7428, l_ankle_pitch: 0.494, l_ankle_roll: -0.0279, r_hip_yaw: 0.0369, r_hip_roll: 0.0893, r_hip_pitch: 0.3137, r_knee: 0.6721, r_ankle_pitch: 0.3413,
    r_ankle_roll: -0.0315}
- beat: 13.875
  pose: {head_pan: 0.0014, head_tilt: -0.188, l_shoulder_pitch: -0.096, l_shoulder_roll: 0.2408, l_elbow: 0.2442, r_shoulder_pitch: -0.1512, r_shoulder_roll: -0.2085, r_elbow: 0.4491, l_hip_yaw: 0.0372,
    l_hip_roll: 0.0842, l_hip_pitch: 0.2291, l_knee: 0.742, l_ankle_pitch: 0.4945, l_ankle_roll: -0.0273, r_hip_yaw: 0.0371, r_hip_roll: 0.0878, r_hip_pitch: 0.3123, r_knee: 0.6737, r_ankle_pitch: 0.3429,
    r_ankle_roll: -0.0309}
- beat: 14
  pose: {head_pan: 0.0008, head_tilt: -0.1863, l_shoulder_pitch: -0.0982, l_shoulder_roll: 0.2411, l_elbow: 0.2503, r_shoulder_pitch: -0.1648, r_shoulder_roll: -0.2161, r_elbow: 0.4864, l_hip_yaw: 0.037,
    l_hip_roll: 0.0831, l_hip_pitch: 0.2272, l_knee: 0.7415, l_ankle_pitch: 0.4948, l_ankle_roll: -0.0268, r_hip_yaw: 0.0369, r_hip_roll: 0.0868, r_hip_pitch: 0.3112, r_knee: 0.6748, r_ankle_pitch: 0.3441,
    r_ankle_roll: -0.0304}
- beat: 14.125
  pose: {head_pan: 0.0002, head_tilt: -0.1853, l_shoulder_pitch: -0.1009, l_shoulder_roll: 0.2419, l_elbow: 0.2609, r_shoulder_pitch: -0.1831, r_shoulder_roll: -0.2284, r_elbow: 0.535, l_hip_yaw: 0.0364,
    l_hip_roll: 0.0815, l_hip_pitch: 0.2249, l_knee: 0.7408, l_ankle_pitch: 0.4951, l_ankle_roll: -0.026, r_hip_yaw: 0.0364, r_hip_roll: 0.0852, r_hip_pitch: 0.3098, r_knee: 0.6762, r_ankle_pitch: 0.3456,
    r_ankle_roll: -0.0297}
- beat: 14.25
  pose: {head_pan: -0.0006, head_tilt: -0.1845, l_shoulder_pitch: -0.1066, l_shoulder_roll: 0.2437, l_elbow: 0.2856, r_shoulder_pitch: -0.2195, r_shoulder_roll: -0.2556, r_elbow: 0.6268, l_hip_yaw: 0.035,
    l_hip_roll: 0.0781, l_hip_pitch: 0.2206, l_knee: 0.7394, l_ankle_pitch: 0.4955, l_ankle_roll: -0.0245, r_hip_yaw: 0.0349, r_hip_roll: 0.082, r_hip_pitch: 0.3071, r_knee: 0.6791, r_ankle_pitch: 0.3486,
    r_ankle_roll: -0.0283}
- beat: 14.375
  pose: {head_pan: -0.0018, head_tilt: -0.1856, l_shoulder_pitch: -0.1188, l_shoulder_roll: 0.2492, l_elbow: 0.344, r_shoulder_pitch: -0.2919, r_shoulder_roll: -0.3145, r_elbow: 0.7875, l_hip_yaw: 0.0313,
    l_hip_roll: 0.0711, l_hip_pitch: 0.2128, l_knee: 0.7364, l_ankle_pitch: 0.4958, l_ankle_roll: -0.0212, r_hip_yaw: 0.0312, r_hip_roll: 0.0751, r_hip_pitch: 0.3024, r_knee: 0.6848, r_ankle_pitch: 0.3546,
    r_ankle_roll: -0.0253}
- beat: 14.5
  pose: {head_pan: -0.0028, head_tilt: -0.19, l_shoulder_pitch: -0.1305, l_shoulder_roll: 0.2601, l_elbow: 0.4234, r_shoulder_pitch: -0.3941, r_shoulder_roll: -0.3914, r_elbow: 0.9954, l_hip_yaw: 0.0249,
    l_hip_roll: 0.0615, l_hip_pitch: 0.2029, l_knee: 0.7323, l_ankle_pitch: 0.4958, l_ankle_roll: -0.0171, r_hip_yaw: 0.0247, r_hip_roll: 0.0658, r_hip_pitch: 0.296, r_knee: 0.6923, r_ankle_pitch: 0.3628,
    r_ankle_roll: -0.0214}
- beat: 14.625
  pose: {head_pan: -0.0031, head_tilt: -0.1935, l_shoulder_pitch: -0.1258, l_shoulder_roll: 0.2634, l_elbow: 0.4665, r_shoulder_pitch: -0.4782, r_shoulder_roll: -0.4435, r_elbow: 1.1956, l_hip_yaw: 0.0156,
    l_hip_roll: 0.0524, l_hip_pitch: 0.1959, l_knee: 0.7285, l_ankle_pitch: 0.4944, l_ankle_roll: -0.0136, r_hip_yaw: 0.0154, r_hip_roll: 0.0569, r_hip_pitch: 0.2907, r_knee: 0.699, r_ankle_pitch: 0.37,
    r_ankle_roll: -0.0181}
- beat: 14.75
  pose: {head_pan: -0.0025, head_tilt: -0.1928, l_shoulder_pitch: -0.1163, l_shoulder_roll: 0.2567, l_elbow: 0.4788, r_shoulder_pitch: -0.5149, r_shoulder_roll: -0.4714, r_elbow: 1.3112, l_hip_yaw: 0.0081,
    l_hip_roll: 0.045, l_hip_pitch: 0.1938, l_knee: 0.7254, l_ankle_pitch: 0.4917, l_ankle_roll: -0.0108, r_hip_yaw: 0.0079, r_hip_roll: 0.0497, r_hip_pitch: 0.2894, r_knee: 0.7032, r_ankle_pitch: 0.3739,
    r_ankle_roll: -0.0155}
- beat: 14.875
  pose: {head_pan: -0.0016, head_tilt: -0.1903, l_shoulder_pitch: -0.1105, l_shoulder_roll: 0.2501, l_elbow: 0.4799, r_shoulder_pitch: -0.5228, r_shoulder_roll: -0.4867, r_elbow: 1.348, l_hip_yaw: 0.0049,
    l_hip_roll: 0.0403, l_hip_pitch: 0.1936, l_knee: 0.7231, l_ankle_pitch: 0.4896, l_ankle_roll: -0.0089, r_hip_yaw: 0.0047, r_hip_roll: 0.045, r_hip_pitch: 0.2902, r_knee: 0.7055, r_ankle_pitch: 0.3754,
    r_ankle_roll: -0.0137}
- beat: 15
  pose: {head_pan: -0.001, head_tilt: -0.1884, l_shoulder_pitch: -0.107, l_shoulder_roll: 0.2457, l_elbow: 0.4783, r_shoulder_pitch: -0.5231, r_shoulder_roll: -0.4952, r_elbow: 1.3577, l_hip_yaw: 0.0036,
    l_hip_roll: 0.0374, l_hip_pitch: 0.1937, l_knee: 0.7216, l_ankle_pitch: 0.4883, l_ankle_roll: -0.0078, r_hip_yaw: 0.0034, r_hip_roll: 0.0422, r_hip_pitch: 0.2912, r_knee: 0.7067, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0126}
- beat: 15.125
  pose: {head_pan: -0.0004, head_tilt: -0.1859, l_shoulder_pitch: -0.1028, l_shoulder_roll: 0.2409, l_elbow: 0.4737, r_shoulder_pitch: -0.5192, r_shoulder_roll: -0.5024, r_elbow: 1.3563, l_hip_yaw: 0.003,
    l_hip_roll: 0.0347, l_hip_pitch: 0.1939, l_knee: 0.7201, l_ankle_pitch: 0.4869, l_ankle_roll: -0.0066, r_hip_yaw: 0.0028, r_hip_roll: 0.0395, r_hip_pitch: 0.2924, r_knee: 0.708, r_ankle_pitch: 0.3763,
    r_ankle_roll: -0.0114}
- beat: 15.25
  pose: {head_pan: 0.0005, head_tilt: -0.1817, l_shoulder_pitch: -0.095, l_shoulder_roll: 0.2321, l_elbow: 0.4632, r_shoulder_pitch: -0.5084, r_shoulder_roll: -0.5121, r_elbow: 1.3454, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0301, l_hip_pitch: 0.1942, l_knee: 0.7177, l_ankle_pitch: 0.4848, l_ankle_roll: -0.0047, r_hip_yaw: 0.0018, r_hip_roll: 0.035, r_hip_pitch: 0.2944, r_knee: 0.71, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0096}
- beat: 15.375
  pose: {head_pan: 0.0013, head_tilt: -0.1759, l_shoulder_pitch: -0.0841, l_shoulder_roll: 0.2178, l_elbow: 0.444, r_shoulder_pitch: -0.4817, r_shoulder_roll: -0.5197, r_elbow: 1.3138, l_hip_yaw: -0.0005,
    l_hip_roll: 0.0237, l_hip_pitch: 0.1939, l_knee: 0.7145, l_ankle_pitch: 0.482, l_ankle_roll: -0.002, r_hip_yaw: -0.0007, r_hip_roll: 0.0286, r_hip_pitch: 0.2962, r_knee: 0.7132, r_ankle_pitch: 0.3784,
    r_ankle_roll: -0.007}
- beat: 15.5
  pose: {head_pan: 0.002, head_tilt: -0.1739, l_shoulder_pitch: -0.0844, l_shoulder_roll: 0.2021, l_elbow: 0.4306, r_shoulder_pitch: -0.4405, r_shoulder_roll: -0.5223, r_elbow: 1.2741, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0151, l_hip_pitch: 0.1908, l_knee: 0.7109, l_ankle_pitch: 0.4794, l_ankle_roll: 0.0014, r_hip_yaw: -0.006, r_hip_roll: 0.0201, r_hip_pitch: 0.2954, r_knee: 0.7185, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0036}
- beat: 15.625
  pose: {head_pan: 0.0042, head_tilt: -0.1754, l_shoulder_pitch: -0.094, l_shoulder_roll: 0.1901, l_elbow: 0.4256, r_shoulder_pitch: -0.4112, r_shoulder_roll: -0.5318, r_elbow: 1.2602, l_hip_yaw: -0.0106,
    l_hip_roll: 0.0035, l_hip_pitch: 0.1848, l_knee: 0.7055, l_ankle_pitch: 0.4767, l_ankle_roll: 0.0057, r_hip_yaw: -0.0108, r_hip_roll: 0.0085, r_hip_pitch: 0.2941, r_knee: 0.7264, r_ankle_pitch: 0.3884,
    r_ankle_roll: 0.0006}
- beat: 15.75
  pose: {head_pan: 0.0059, head_tilt: -0.1765, l_shoulder_pitch: -0.1106, l_shoulder_roll: 0.1826, l_elbow: 0.4367, r_shoulder_pitch: -0.402, r_shoulder_roll: -0.5451, r_elbow: 1.2723, l_hip_yaw: -0.0158,
    l_hip_roll: -0.0059, l_hip_pitch: 0.1806, l_knee: 0.7011, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0091, r_hip_yaw: -0.0161, r_hip_roll: -0.0009, r_hip_pitch: 0.293, r_knee: 0.7326, r_ankle_pitch: 0.3935,
    r_ankle_roll: 0.0041}
- beat: 15.875
  pose: {head_pan: 0.0066, head_tilt: -0.1768, l_shoulder_pitch: -0.1239, l_shoulder_roll: 0.1791, l_elbow: 0.45, r_shoulder_pitch: -0.4006, r_shoulder_roll: -0.5525, r_elbow: 1.2838, l_hip_yaw: -0.0198,
    l_hip_roll: -0.0107, l_hip_pitch: 0.1789, l_knee: 0.699, l_ankle_pitch: 0.4732, l_ankle_roll: 0.0109, r_hip_yaw: -0.0201, r_hip_roll: -0.0057, r_hip_pitch: 0.2922, r_knee: 0.7356, r_ankle_pitch: 0.3964,
    r_ankle_roll: 0.0059}
- beat: 16
  pose: {head_pan: 0.0069, head_tilt: -0.177, l_shoulder_pitch: -0.1313, l_shoulder_roll: 0.1776, l_elbow: 0.4581, r_shoulder_pitch: -0.4005, r_shoulder_roll: -0.5558, r_elbow: 1.2901, l_hip_yaw: -0.0221,
    l_hip_roll: -0.0129, l_hip_pitch: 0.1782, l_knee: 0.6981, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0117, r_hip_yaw: -0.0223, r_hip_roll: -0.008, r_hip_pitch: 0.2917, r_knee: 0.7369, r_ankle_pitch: 0.3978,
    r_ankle_roll: 0.0067}
