# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_053_056
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 53-56, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0071, head_tilt: 0.0043, l_shoulder_pitch: 0.1265, l_shoulder_roll: 0.3667, l_elbow: 1.5795, r_shoulder_pitch: 0.5493, r_shoulder_roll: -0.3261, r_elbow: 1.6544, l_hip_yaw: -0.2486,
    l_hip_roll: 0.2519, l_hip_pitch: 0.9054, l_knee: 0.4871, l_ankle_pitch: 0.0531, l_ankle_roll: -0.113, r_hip_yaw: -0.2788, r_hip_roll: 0.1943, r_hip_pitch: 0.9269, r_knee: 0.5575, r_ankle_pitch: 0.0952,
    r_ankle_roll: -0.0483}
- beat: 0.125
  pose: {head_pan: 0.0138, head_tilt: 0.0073, l_shoulder_pitch: 0.1783, l_shoulder_roll: 0.4164, l_elbow: 1.6177, r_shoulder_pitch: 0.459, r_shoulder_roll: -0.3817, r_elbow: 1.6902, l_hip_yaw: -0.1925,
    l_hip_roll: 0.2372, l_hip_pitch: 0.8583, l_knee: 0.5659, l_ankle_pitch: 0.1242, l_ankle_roll: -0.1045, r_hip_yaw: -0.2171, r_hip_roll: 0.1832, r_hip_pitch: 0.841, r_knee: 0.5183, r_ankle_pitch: 0.0887,
    r_ankle_roll: -0.0453}
- beat: 0.25
  pose: {head_pan: 0.019, head_tilt: 0.015, l_shoulder_pitch: 0.2826, l_shoulder_roll: 0.499, l_elbow: 1.6807, r_shoulder_pitch: 0.4597, r_shoulder_roll: -0.5082, r_elbow: 1.6765, l_hip_yaw: -0.1388, l_hip_roll: 0.2226,
    l_hip_pitch: 0.8009, l_knee: 0.6398, l_ankle_pitch: 0.1944, l_ankle_roll: -0.0965, r_hip_yaw: -0.1584, r_hip_roll: 0.1712, r_hip_pitch: 0.7593, r_knee: 0.5007, r_ankle_pitch: 0.093, r_ankle_roll: -0.0415}
- beat: 0.375
  pose: {head_pan: 0.0202, head_tilt: 0.0216, l_shoulder_pitch: 0.422, l_shoulder_roll: 0.5942, l_elbow: 1.7666, r_shoulder_pitch: 0.5478, r_shoulder_roll: -0.6564, r_elbow: 1.6654, l_hip_yaw: -0.0883,
    l_hip_roll: 0.2078, l_hip_pitch: 0.7349, l_knee: 0.6979, l_ankle_pitch: 0.2574, l_ankle_roll: -0.0891, r_hip_yaw: -0.1037, r_hip_roll: 0.1582, r_hip_pitch: 0.6871, r_knee: 0.5022, r_ankle_pitch: 0.1066,
    r_ankle_roll: -0.0372}
- beat: 0.5
  pose: {head_pan: 0.0106, head_tilt: 0.0211, l_shoulder_pitch: 0.5719, l_shoulder_roll: 0.6718, l_elbow: 1.8834, r_shoulder_pitch: 0.6835, r_shoulder_roll: -0.8069, r_elbow: 1.7152, l_hip_yaw: -0.038,
    l_hip_roll: 0.1967, l_hip_pitch: 0.6633, l_knee: 0.7412, l_ankle_pitch: 0.3146, l_ankle_roll: -0.0837, r_hip_yaw: -0.0499, r_hip_roll: 0.148, r_hip_pitch: 0.6221, r_knee: 0.5131, r_ankle_pitch: 0.1256,
    r_ankle_roll: -0.0334}
- beat: 0.625
  pose: {head_pan: -0.0113, head_tilt: 0.0089, l_shoulder_pitch: 0.7229, l_shoulder_roll: 0.699, l_elbow: 2.0232, r_shoulder_pitch: 0.8325, r_shoulder_roll: -0.9512, r_elbow: 1.8247, l_hip_yaw: 0.0098,
    l_hip_roll: 0.192, l_hip_pitch: 0.5913, l_knee: 0.7713, l_ankle_pitch: 0.3653, l_ankle_roll: -0.0808, r_hip_yaw: 0.0006, r_hip_roll: 0.1432, r_hip_pitch: 0.5638, r_knee: 0.5273, r_ankle_pitch: 0.1473,
    r_ankle_roll: -0.031}
- beat: 0.75
  pose: {head_pan: -0.0361, head_tilt: -0.0174, l_shoulder_pitch: 0.8739, l_shoulder_roll: 0.6796, l_elbow: 2.156, r_shoulder_pitch: 0.9834, r_shoulder_roll: -1.0685, r_elbow: 1.9364, l_hip_yaw: 0.05, l_hip_roll: 0.1892,
    l_hip_pitch: 0.5219, l_knee: 0.7883, l_ankle_pitch: 0.407, l_ankle_roll: -0.0789, r_hip_yaw: 0.043, r_hip_roll: 0.1398, r_hip_pitch: 0.5131, r_knee: 0.5444, r_ankle_pitch: 0.1707, r_ankle_roll: -0.0289}
- beat: 0.875
  pose: {head_pan: -0.0572, head_tilt: -0.055, l_shoulder_pitch: 1.025, l_shoulder_roll: 0.6424, l_elbow: 2.2343, r_shoulder_pitch: 1.1344, r_shoulder_roll: -1.1425, r_elbow: 1.9937, l_hip_yaw: 0.0776,
    l_hip_roll: 0.1831, l_hip_pitch: 0.4573, l_knee: 0.7926, l_ankle_pitch: 0.4372, l_ankle_roll: -0.0761, r_hip_yaw: 0.0725, r_hip_roll: 0.1332, r_hip_pitch: 0.4704, r_knee: 0.5645, r_ankle_pitch: 0.1953,
    r_ankle_roll: -0.0259}
- beat: 1
  pose: {head_pan: -0.0743, head_tilt: -0.1013, l_shoulder_pitch: 1.1761, l_shoulder_roll: 0.6139, l_elbow: 2.2069, r_shoulder_pitch: 1.2855, r_shoulder_roll: -1.1879, r_elbow: 1.955, l_hip_yaw: 0.0901,
    l_hip_roll: 0.1709, l_hip_pitch: 0.3988, l_knee: 0.7866, l_ankle_pitch: 0.4562, l_ankle_roll: -0.0712, r_hip_yaw: 0.0866, r_hip_roll: 0.121, r_hip_pitch: 0.4345, r_knee: 0.5877, r_ankle_pitch: 0.2212,
    r_ankle_roll: -0.0212}
- beat: 1.125
  pose: {head_pan: -0.0889, head_tilt: -0.1551, l_shoulder_pitch: 1.3271, l_shoulder_roll: 0.594, l_elbow: 2.0914, r_shoulder_pitch: 1.4365, r_shoulder_roll: -1.1973, r_elbow: 1.8376, l_hip_yaw: 0.0929,
    l_hip_roll: 0.1529, l_hip_pitch: 0.3464, l_knee: 0.7749, l_ankle_pitch: 0.4674, l_ankle_roll: -0.0642, r_hip_yaw: 0.091, r_hip_roll: 0.1035, r_hip_pitch: 0.4044, r_knee: 0.6128, r_ankle_pitch: 0.2471,
    r_ankle_roll: -0.0148}
- beat: 1.25
  pose: {head_pan: -0.1001, head_tilt: -0.2007, l_shoulder_pitch: 1.4782, l_shoulder_roll: 0.5641, l_elbow: 1.9461, r_shoulder_pitch: 1.5876, r_shoulder_roll: -1.143, r_elbow: 1.6923, l_hip_yaw: 0.0942,
    l_hip_roll: 0.1308, l_hip_pitch: 0.3051, l_knee: 0.7609, l_ankle_pitch: 0.4723, l_ankle_roll: -0.0557, r_hip_yaw: 0.0934, r_hip_roll: 0.0821, r_hip_pitch: 0.3841, r_knee: 0.6363, r_ankle_pitch: 0.2685,
    r_ankle_roll: -0.007}
- beat: 1.375
  pose: {head_pan: -0.1076, head_tilt: -0.2222, l_shoulder_pitch: 1.6293, l_shoulder_roll: 0.5419, l_elbow: 1.7954, r_shoulder_pitch: 1.7387, r_shoulder_roll: -1.0641, r_elbow: 1.5417, l_hip_yaw: 0.0977,
    l_hip_roll: 0.1054, l_hip_pitch: 0.2739, l_knee: 0.745, l_ankle_pitch: 0.4725, l_ankle_roll: -0.0464, r_hip_yaw: 0.0976, r_hip_roll: 0.0572, r_hip_pitch: 0.374, r_knee: 0.6582, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0018}
- beat: 1.5
  pose: {head_pan: -0.1137, head_tilt: -0.2206, l_shoulder_pitch: 1.7803, l_shoulder_roll: 0.5605, l_elbow: 1.6444, r_shoulder_pitch: 1.8897, r_shoulder_roll: -1.0254, r_elbow: 1.3906, l_hip_yaw: 0.1031,
    l_hip_roll: 0.0831, l_hip_pitch: 0.2466, l_knee: 0.7301, l_ankle_pitch: 0.4736, l_ankle_roll: -0.0386, r_hip_yaw: 0.1036, r_hip_roll: 0.0353, r_hip_pitch: 0.3664, r_knee: 0.678, r_ankle_pitch: 0.3017,
    r_ankle_roll: 0.0093}
- beat: 1.625
  pose: {head_pan: -0.12, head_tilt: -0.2076, l_shoulder_pitch: 1.9301, l_shoulder_roll: 0.5871, l_elbow: 1.4933, r_shoulder_pitch: 2.0406, r_shoulder_roll: -1.0291, r_elbow: 1.2396, l_hip_yaw: 0.1066,
    l_hip_roll: 0.0739, l_hip_pitch: 0.2279, l_knee: 0.7227, l_ankle_pitch: 0.4776, l_ankle_roll: -0.0355, r_hip_yaw: 0.1074, r_hip_roll: 0.0261, r_hip_pitch: 0.3584, r_knee: 0.6891, r_ankle_pitch: 0.3134,
    r_ankle_roll: 0.0123}
- beat: 1.75
  pose: {head_pan: -0.1225, head_tilt: -0.1961, l_shoulder_pitch: 2.0703, l_shoulder_roll: 0.5947, l_elbow: 1.3422, r_shoulder_pitch: 2.188, r_shoulder_roll: -1.0429, r_elbow: 1.0885, l_hip_yaw: 0.1059,
    l_hip_roll: 0.0729, l_hip_pitch: 0.2181, l_knee: 0.7209, l_ankle_pitch: 0.4817, l_ankle_roll: -0.0351, r_hip_yaw: 0.1069, r_hip_roll: 0.0251, r_hip_pitch: 0.3515, r_knee: 0.6932, r_ankle_pitch: 0.3207,
    r_ankle_roll: 0.0127}
- beat: 1.875
  pose: {head_pan: -0.1212, head_tilt: -0.1919, l_shoulder_pitch: 2.1785, l_shoulder_roll: 0.5908, l_elbow: 1.1912, r_shoulder_pitch: 2.3175, r_shoulder_roll: -1.0516, r_elbow: 0.9375, l_hip_yaw: 0.1014,
    l_hip_roll: 0.0738, l_hip_pitch: 0.2135, l_knee: 0.7212, l_ankle_pitch: 0.4844, l_ankle_roll: -0.0352, r_hip_yaw: 0.1025, r_hip_roll: 0.0262, r_hip_pitch: 0.346, r_knee: 0.6945, r_ankle_pitch: 0.3253,
    r_ankle_roll: 0.0124}
- beat: 2
  pose: {head_pan: -0.1191, head_tilt: -0.1923, l_shoulder_pitch: 2.233, l_shoulder_roll: 0.5851, l_elbow: 1.0401, r_shoulder_pitch: 2.3992, r_shoulder_roll: -1.0534, r_elbow: 0.7874, l_hip_yaw: 0.0947,
    l_hip_roll: 0.0752, l_hip_pitch: 0.2127, l_knee: 0.7229, l_ankle_pitch: 0.4851, l_ankle_roll: -0.0355, r_hip_yaw: 0.0958, r_hip_roll: 0.0278, r_hip_pitch: 0.3418, r_knee: 0.6942, r_ankle_pitch: 0.3272,
    r_ankle_roll: 0.0119}
- beat: 2.125
  pose: {head_pan: -0.1175, head_tilt: -0.1932, l_shoulder_pitch: 2.2508, l_shoulder_roll: 0.5808, l_elbow: 0.8893, r_shoulder_pitch: 2.428, r_shoulder_roll: -1.0522, r_elbow: 0.6465, l_hip_yaw: 0.0866,
    l_hip_roll: 0.0777, l_hip_pitch: 0.2147, l_knee: 0.7261, l_ankle_pitch: 0.4845, l_ankle_roll: -0.0361, r_hip_yaw: 0.0879, r_hip_roll: 0.0305, r_hip_pitch: 0.3386, r_knee: 0.6924, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.0111}
- beat: 2.25
  pose: {head_pan: -0.1168, head_tilt: -0.1942, l_shoulder_pitch: 2.26, l_shoulder_roll: 0.5775, l_elbow: 0.742, r_shoulder_pitch: 2.4348, r_shoulder_roll: -1.0532, r_elbow: 0.5375, l_hip_yaw: 0.0772, l_hip_roll: 0.0816,
    l_hip_pitch: 0.217, l_knee: 0.7302, l_ankle_pitch: 0.4841, l_ankle_roll: -0.0373, r_hip_yaw: 0.0786, r_hip_roll: 0.0346, r_hip_pitch: 0.3345, r_knee: 0.6901, r_ankle_pitch: 0.3266, r_ankle_roll: 0.0097}
- beat: 2.375
  pose: {head_pan: -0.1167, head_tilt: -0.1949, l_shoulder_pitch: 2.2717, l_shoulder_roll: 0.5763, l_elbow: 0.6127, r_shoulder_pitch: 2.4394, r_shoulder_roll: -1.0573, r_elbow: 0.4802, l_hip_yaw: 0.0666,
    l_hip_roll: 0.0859, l_hip_pitch: 0.2187, l_knee: 0.7344, l_ankle_pitch: 0.4843, l_ankle_roll: -0.0389, r_hip_yaw: 0.068, r_hip_roll: 0.0391, r_hip_pitch: 0.3295, r_knee: 0.688, r_ankle_pitch: 0.3272,
    r_ankle_roll: 0.0079}
- beat: 2.5
  pose: {head_pan: -0.1169, head_tilt: -0.1936, l_shoulder_pitch: 2.2828, l_shoulder_roll: 0.5783, l_elbow: 0.531, r_shoulder_pitch: 2.448, r_shoulder_roll: -1.0619, r_elbow: 0.4645, l_hip_yaw: 0.0557,
    l_hip_roll: 0.0894, l_hip_pitch: 0.221, l_knee: 0.7376, l_ankle_pitch: 0.4841, l_ankle_roll: -0.0403, r_hip_yaw: 0.0572, r_hip_roll: 0.0428, r_hip_pitch: 0.3254, r_knee: 0.686, r_ankle_pitch: 0.3282,
    r_ankle_roll: 0.0064}
- beat: 2.625
  pose: {head_pan: -0.1171, head_tilt: -0.1913, l_shoulder_pitch: 2.2889, l_shoulder_roll: 0.5819, l_elbow: 0.5007, r_shoulder_pitch: 2.4619, r_shoulder_roll: -1.0661, r_elbow: 0.4617, l_hip_yaw: 0.0451,
    l_hip_roll: 0.0918, l_hip_pitch: 0.2249, l_knee: 0.7398, l_ankle_pitch: 0.483, l_ankle_roll: -0.0412, r_hip_yaw: 0.0466, r_hip_roll: 0.0453, r_hip_pitch: 0.3233, r_knee: 0.6837, r_ankle_pitch: 0.3287,
    r_ankle_roll: 0.0053}
- beat: 2.75
  pose: {head_pan: -0.1163, head_tilt: -0.1901, l_shoulder_pitch: 2.2923, l_shoulder_roll: 0.5853, l_elbow: 0.4943, r_shoulder_pitch: 2.4791, r_shoulder_roll: -1.0702, r_elbow: 0.4603, l_hip_yaw: 0.0346,
    l_hip_roll: 0.0932, l_hip_pitch: 0.2298, l_knee: 0.7413, l_ankle_pitch: 0.4812, l_ankle_roll: -0.0418, r_hip_yaw: 0.036, r_hip_roll: 0.0468, r_hip_pitch: 0.3226, r_knee: 0.6814, r_ankle_pitch: 0.3287,
    r_ankle_roll: 0.0046}
- beat: 2.875
  pose: {head_pan: -0.115, head_tilt: -0.1908, l_shoulder_pitch: 2.2964, l_shoulder_roll: 0.5874, l_elbow: 0.4933, r_shoulder_pitch: 2.4972, r_shoulder_roll: -1.0735, r_elbow: 0.4585, l_hip_yaw: 0.0242,
    l_hip_roll: 0.0942, l_hip_pitch: 0.2355, l_knee: 0.7424, l_ankle_pitch: 0.4789, l_ankle_roll: -0.0421, r_hip_yaw: 0.0255, r_hip_roll: 0.0479, r_hip_pitch: 0.3227, r_knee: 0.6791, r_ankle_pitch: 0.3285,
    r_ankle_roll: 0.0042}
- beat: 3
  pose: {head_pan: -0.114, head_tilt: -0.1923, l_shoulder_pitch: 2.3021, l_shoulder_roll: 0.5874, l_elbow: 0.4934, r_shoulder_pitch: 2.5146, r_shoulder_roll: -1.0763, r_elbow: 0.4573, l_hip_yaw: 0.0139,
    l_hip_roll: 0.0953, l_hip_pitch: 0.2419, l_knee: 0.7436, l_ankle_pitch: 0.4763, l_ankle_roll: -0.0425, r_hip_yaw: 0.015, r_hip_roll: 0.0491, r_hip_pitch: 0.3234, r_knee: 0.6765, r_ankle_pitch: 0.3279,
    r_ankle_roll: 0.0037}
- beat: 3.125
  pose: {head_pan: -0.1135, head_tilt: -0.1935, l_shoulder_pitch: 2.3071, l_shoulder_roll: 0.5855, l_elbow: 0.495, r_shoulder_pitch: 2.5303, r_shoulder_roll: -1.0785, r_elbow: 0.4568, l_hip_yaw: 0.0032,
    l_hip_roll: 0.0964, l_hip_pitch: 0.2483, l_knee: 0.7447, l_ankle_pitch: 0.4737, l_ankle_roll: -0.0429, r_hip_yaw: 0.0042, r_hip_roll: 0.0502, r_hip_pitch: 0.3241, r_knee: 0.674, r_ankle_pitch: 0.3273,
    r_ankle_roll: 0.0033}
- beat: 3.25
  pose: {head_pan: -0.1133, head_tilt: -0.1943, l_shoulder_pitch: 2.3105, l_shoulder_roll: 0.5828, l_elbow: 0.4981, r_shoulder_pitch: 2.5425, r_shoulder_roll: -1.0799, r_elbow: 0.4562, l_hip_yaw: -0.0075,
    l_hip_roll: 0.097, l_hip_pitch: 0.254, l_knee: 0.7455, l_ankle_pitch: 0.471, l_ankle_roll: -0.0431, r_hip_yaw: -0.0066, r_hip_roll: 0.0508, r_hip_pitch: 0.3244, r_knee: 0.672, r_ankle_pitch: 0.3272,
    r_ankle_roll: 0.0031}
- beat: 3.375
  pose: {head_pan: -0.1131, head_tilt: -0.1947, l_shoulder_pitch: 2.3128, l_shoulder_roll: 0.5807, l_elbow: 0.5014, r_shoulder_pitch: 2.55, r_shoulder_roll: -1.0804, r_elbow: 0.4561, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0968, l_hip_pitch: 0.2586, l_knee: 0.7459, l_ankle_pitch: 0.4685, l_ankle_roll: -0.043, r_hip_yaw: -0.0169, r_hip_roll: 0.0506, r_hip_pitch: 0.3244, r_knee: 0.6708, r_ankle_pitch: 0.3275,
    r_ankle_roll: 0.0032}
- beat: 3.5
  pose: {head_pan: -0.1128, head_tilt: -0.1946, l_shoulder_pitch: 2.3153, l_shoulder_roll: 0.5793, l_elbow: 0.5036, r_shoulder_pitch: 2.5545, r_shoulder_roll: -1.0804, r_elbow: 0.457, l_hip_yaw: -0.0269,
    l_hip_roll: 0.0958, l_hip_pitch: 0.262, l_knee: 0.7457, l_ankle_pitch: 0.466, l_ankle_roll: -0.0426, r_hip_yaw: -0.0261, r_hip_roll: 0.0495, r_hip_pitch: 0.3243, r_knee: 0.6703, r_ankle_pitch: 0.3283,
    r_ankle_roll: 0.0036}
- beat: 3.625
  pose: {head_pan: -0.1127, head_tilt: -0.1946, l_shoulder_pitch: 2.3183, l_shoulder_roll: 0.578, l_elbow: 0.5053, r_shoulder_pitch: 2.5594, r_shoulder_roll: -1.0803, r_elbow: 0.4578, l_hip_yaw: -0.0349,
    l_hip_roll: 0.0943, l_hip_pitch: 0.2645, l_knee: 0.7451, l_ankle_pitch: 0.4638, l_ankle_roll: -0.0421, r_hip_yaw: -0.0341, r_hip_roll: 0.048, r_hip_pitch: 0.3242, r_knee: 0.6703, r_ankle_pitch: 0.3293,
    r_ankle_roll: 0.0042}
- beat: 3.75
  pose: {head_pan: -0.1128, head_tilt: -0.1954, l_shoulder_pitch: 2.3219, l_shoulder_roll: 0.5769, l_elbow: 0.5078, r_shoulder_pitch: 2.5656, r_shoulder_roll: -1.081, r_elbow: 0.458, l_hip_yaw: -0.0418,
    l_hip_roll: 0.0929, l_hip_pitch: 0.2662, l_knee: 0.7446, l_ankle_pitch: 0.4621, l_ankle_roll: -0.0416, r_hip_yaw: -0.0411, r_hip_roll: 0.0465, r_hip_pitch: 0.3238, r_knee: 0.6705, r_ankle_pitch: 0.3305,
    r_ankle_roll: 0.0048}
- beat: 3.875
  pose: {head_pan: -0.113, head_tilt: -0.1969, l_shoulder_pitch: 2.3261, l_shoulder_roll: 0.5762, l_elbow: 0.5105, r_shoulder_pitch: 2.5725, r_shoulder_roll: -1.0826, r_elbow: 0.4581, l_hip_yaw: -0.0479,
    l_hip_roll: 0.0916, l_hip_pitch: 0.2674, l_knee: 0.7441, l_ankle_pitch: 0.4607, l_ankle_roll: -0.0411, r_hip_yaw: -0.0471, r_hip_roll: 0.0452, r_hip_pitch: 0.3231, r_knee: 0.6708, r_ankle_pitch: 0.3317,
    r_ankle_roll: 0.0053}
- beat: 4
  pose: {head_pan: -0.113, head_tilt: -0.1985, l_shoulder_pitch: 2.3303, l_shoulder_roll: 0.5761, l_elbow: 0.5121, r_shoulder_pitch: 2.5781, r_shoulder_roll: -1.0848, r_elbow: 0.4588, l_hip_yaw: -0.0532,
    l_hip_roll: 0.0904, l_hip_pitch: 0.268, l_knee: 0.7437, l_ankle_pitch: 0.4597, l_ankle_roll: -0.0407, r_hip_yaw: -0.0524, r_hip_roll: 0.0439, r_hip_pitch: 0.3223, r_knee: 0.6712, r_ankle_pitch: 0.333,
    r_ankle_roll: 0.0058}
- beat: 4.125
  pose: {head_pan: -0.1131, head_tilt: -0.1991, l_shoulder_pitch: 2.3334, l_shoulder_roll: 0.5773, l_elbow: 0.5142, r_shoulder_pitch: 2.5819, r_shoulder_roll: -1.0886, r_elbow: 0.4617, l_hip_yaw: -0.0578,
    l_hip_roll: 0.0897, l_hip_pitch: 0.2685, l_knee: 0.7435, l_ankle_pitch: 0.459, l_ankle_roll: -0.0404, r_hip_yaw: -0.0571, r_hip_roll: 0.0431, r_hip_pitch: 0.3213, r_knee: 0.6714, r_ankle_pitch: 0.3342,
    r_ankle_roll: 0.0061}
- beat: 4.25
  pose: {head_pan: -0.1123, head_tilt: -0.1954, l_shoulder_pitch: 2.3343, l_shoulder_roll: 0.5826, l_elbow: 0.5208, r_shoulder_pitch: 2.5894, r_shoulder_roll: -1.0992, r_elbow: 0.4771, l_hip_yaw: -0.0616,
    l_hip_roll: 0.0898, l_hip_pitch: 0.2688, l_knee: 0.7436, l_ankle_pitch: 0.4588, l_ankle_roll: -0.0405, r_hip_yaw: -0.0609, r_hip_roll: 0.0432, r_hip_pitch: 0.3201, r_knee: 0.6713, r_ankle_pitch: 0.3353,
    r_ankle_roll: 0.0061}
- beat: 4.375
  pose: {head_pan: -0.1063, head_tilt: -0.1793, l_shoulder_pitch: 2.3319, l_shoulder_roll: 0.6006, l_elbow: 0.5334, r_shoulder_pitch: 2.6175, r_shoulder_roll: -1.129, r_elbow: 0.5283, l_hip_yaw: -0.063,
    l_hip_roll: 0.09, l_hip_pitch: 0.2683, l_knee: 0.7431, l_ankle_pitch: 0.4595, l_ankle_roll: -0.0407, r_hip_yaw: -0.0623, r_hip_roll: 0.0433, r_hip_pitch: 0.3194, r_knee: 0.6714, r_ankle_pitch: 0.3368,
    r_ankle_roll: 0.006}
- beat: 4.5
  pose: {head_pan: -0.0849, head_tilt: -0.1397, l_shoulder_pitch: 2.321, l_shoulder_roll: 0.6488, l_elbow: 0.5433, r_shoulder_pitch: 2.6857, r_shoulder_roll: -1.1965, r_elbow: 0.635, l_hip_yaw: -0.0583,
    l_hip_roll: 0.0874, l_hip_pitch: 0.2647, l_knee: 0.7394, l_ankle_pitch: 0.4612, l_ankle_roll: -0.0403, r_hip_yaw: -0.0576, r_hip_roll: 0.0409, r_hip_pitch: 0.3203, r_knee: 0.6736, r_ankle_pitch: 0.3398,
    r_ankle_roll: 0.0063}
- beat: 4.625
  pose: {head_pan: -0.0446, head_tilt: -0.0801, l_shoulder_pitch: 2.2876, l_shoulder_roll: 0.735, l_elbow: 0.5419, r_shoulder_pitch: 2.7421, r_shoulder_roll: -1.2936, r_elbow: 0.7744, l_hip_yaw: -0.0463,
    l_hip_roll: 0.0797, l_hip_pitch: 0.2578, l_knee: 0.7311, l_ankle_pitch: 0.4621, l_ankle_roll: -0.0386, r_hip_yaw: -0.0458, r_hip_roll: 0.0335, r_hip_pitch: 0.3245, r_knee: 0.6794, r_ankle_pitch: 0.3437,
    r_ankle_roll: 0.0076}
- beat: 4.75
  pose: {head_pan: 0.004, head_tilt: -0.0136, l_shoulder_pitch: 2.2143, l_shoulder_roll: 0.8465, l_elbow: 0.5347, r_shoulder_pitch: 2.7129, r_shoulder_roll: -1.3682, r_elbow: 0.9239, l_hip_yaw: -0.0316,
    l_hip_roll: 0.0695, l_hip_pitch: 0.2519, l_knee: 0.7205, l_ankle_pitch: 0.4606, l_ankle_roll: -0.0366, r_hip_yaw: -0.0313, r_hip_roll: 0.0237, r_hip_pitch: 0.3326, r_knee: 0.6868, r_ankle_pitch: 0.3462,
    r_ankle_roll: 0.0092}
- beat: 4.875
  pose: {head_pan: 0.0428, head_tilt: 0.0458, l_shoulder_pitch: 2.0977, l_shoulder_roll: 0.9552, l_elbow: 0.5283, r_shoulder_pitch: 2.5983, r_shoulder_roll: -1.3552, r_elbow: 1.0748, l_hip_yaw: -0.0199,
    l_hip_roll: 0.0626, l_hip_pitch: 0.2512, l_knee: 0.7122, l_ankle_pitch: 0.4567, l_ankle_roll: -0.0364, r_hip_yaw: -0.0197, r_hip_roll: 0.017, r_hip_pitch: 0.3425, r_knee: 0.6917, r_ankle_pitch: 0.345,
    r_ankle_roll: 0.0092}
- beat: 5
  pose: {head_pan: 0.0584, head_tilt: 0.0831, l_shoulder_pitch: 1.9543, l_shoulder_roll: 1.0332, l_elbow: 0.5255, r_shoulder_pitch: 2.4514, r_shoulder_roll: -1.2531, r_elbow: 1.2259, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0633, l_hip_pitch: 0.256, l_knee: 0.7095, l_ankle_pitch: 0.4525, l_ankle_roll: -0.0389, r_hip_yaw: -0.0131, r_hip_roll: 0.0178, r_hip_pitch: 0.3509, r_knee: 0.6918, r_ankle_pitch: 0.34,
    r_ankle_roll: 0.0066}
- beat: 5.125
  pose: {head_pan: 0.06, head_tilt: 0.0968, l_shoulder_pitch: 1.8043, l_shoulder_roll: 1.0773, l_elbow: 0.5333, r_shoulder_pitch: 2.3006, r_shoulder_roll: -1.1317, r_elbow: 1.3769, l_hip_yaw: -0.0083, l_hip_roll: 0.0677,
    l_hip_pitch: 0.2624, l_knee: 0.7099, l_ankle_pitch: 0.4488, l_ankle_roll: -0.0426, r_hip_yaw: -0.0083, r_hip_roll: 0.0222, r_hip_pitch: 0.3576, r_knee: 0.6895, r_ankle_pitch: 0.3332, r_ankle_roll: 0.0029}
- beat: 5.25
  pose: {head_pan: 0.0583, head_tilt: 0.0915, l_shoulder_pitch: 1.6533, l_shoulder_roll: 1.0849, l_elbow: 0.561, r_shoulder_pitch: 2.1496, r_shoulder_roll: -1.013, r_elbow: 1.5264, l_hip_yaw: -0.0033, l_hip_roll: 0.0706,
    l_hip_pitch: 0.2688, l_knee: 0.7104, l_ankle_pitch: 0.4446, l_ankle_roll: -0.0454, r_hip_yaw: -0.0034, r_hip_roll: 0.0251, r_hip_pitch: 0.3645, r_knee: 0.6876, r_ankle_pitch: 0.3261, r_ankle_roll: 0.0001}
- beat: 5.375
  pose: {head_pan: 0.0532, head_tilt: 0.0697, l_shoulder_pitch: 1.5022, l_shoulder_roll: 1.041, l_elbow: 0.6044, r_shoulder_pitch: 1.9985, r_shoulder_roll: -0.8858, r_elbow: 1.6634, l_hip_yaw: 0.0011, l_hip_roll: 0.0709,
    l_hip_pitch: 0.2757, l_knee: 0.7105, l_ankle_pitch: 0.439, l_ankle_roll: -0.0466, r_hip_yaw: 0.001, r_hip_roll: 0.0254, r_hip_pitch: 0.3722, r_knee: 0.6864, r_ankle_pitch: 0.3184, r_ankle_roll: -0.0012}
- beat: 5.5
  pose: {head_pan: 0.0336, head_tilt: 0.0314, l_shoulder_pitch: 1.3512, l_shoulder_roll: 0.9347, l_elbow: 0.6359, r_shoulder_pitch: 1.8474, r_shoulder_roll: -0.7445, r_elbow: 1.7373, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0745, l_hip_pitch: 0.2854, l_knee: 0.7142, l_ankle_pitch: 0.4336, l_ankle_roll: -0.0483, r_hip_yaw: 0.0022, r_hip_roll: 0.029, r_hip_pitch: 0.3784, r_knee: 0.6822, r_ankle_pitch: 0.3086,
    r_ankle_roll: -0.0027}
- beat: 5.625
  pose: {head_pan: -0.0047, head_tilt: -0.0179, l_shoulder_pitch: 1.2001, l_shoulder_roll: 0.7955, l_elbow: 0.6325, r_shoulder_pitch: 1.6964, r_shoulder_roll: -0.6118, r_elbow: 1.7044, l_hip_yaw: -0.0011,
    l_hip_roll: 0.0878, l_hip_pitch: 0.3, l_knee: 0.725, l_ankle_pitch: 0.4306, l_ankle_roll: -0.0524, r_hip_yaw: -0.0014, r_hip_roll: 0.042, r_hip_pitch: 0.3809, r_knee: 0.6717, r_ankle_pitch: 0.2963,
    r_ankle_roll: -0.0066}
- beat: 5.75
  pose: {head_pan: -0.0515, head_tilt: -0.0661, l_shoulder_pitch: 1.049, l_shoulder_roll: 0.6463, l_elbow: 0.603, r_shoulder_pitch: 1.5453, r_shoulder_roll: -0.5238, r_elbow: 1.5888, l_hip_yaw: -0.0098,
    l_hip_roll: 0.1087, l_hip_pitch: 0.3217, l_knee: 0.7409, l_ankle_pitch: 0.4288, l_ankle_roll: -0.0582, r_hip_yaw: -0.0103, r_hip_roll: 0.0624, r_hip_pitch: 0.383, r_knee: 0.6551, r_ankle_pitch: 0.2817,
    r_ankle_roll: -0.0119}
- beat: 5.875
  pose: {head_pan: -0.0861, head_tilt: -0.0941, l_shoulder_pitch: 0.898, l_shoulder_roll: 0.4979, l_elbow: 0.5779, r_shoulder_pitch: 1.3942, r_shoulder_roll: -0.4979, r_elbow: 1.4425, l_hip_yaw: -0.0221,
    l_hip_roll: 0.1261, l_hip_pitch: 0.3499, l_knee: 0.754, l_ankle_pitch: 0.4241, l_ankle_roll: -0.0617, r_hip_yaw: -0.023, r_hip_roll: 0.0792, r_hip_pitch: 0.3908, r_knee: 0.6376, r_ankle_pitch: 0.2667,
    r_ankle_roll: -0.0148}
- beat: 6
  pose: {head_pan: -0.0934, head_tilt: -0.0937, l_shoulder_pitch: 0.7469, l_shoulder_roll: 0.3683, l_elbow: 0.5749, r_shoulder_pitch: 1.2432, r_shoulder_roll: -0.4876, r_elbow: 1.2917, l_hip_yaw: -0.0319,
    l_hip_roll: 0.1296, l_hip_pitch: 0.3756, l_knee: 0.7569, l_ankle_pitch: 0.4155, l_ankle_roll: -0.0601, r_hip_yaw: -0.0335, r_hip_roll: 0.0826, r_hip_pitch: 0.405, r_knee: 0.6265, r_ankle_pitch: 0.2555,
    r_ankle_roll: -0.013}
- beat: 6.125
  pose: {head_pan: -0.084, head_tilt: -0.0833, l_shoulder_pitch: 0.5958, l_shoulder_roll: 0.2921, l_elbow: 0.5869, r_shoulder_pitch: 1.0921, r_shoulder_roll: -0.4421, r_elbow: 1.1419, l_hip_yaw: -0.0367,
    l_hip_roll: 0.1246, l_hip_pitch: 0.393, l_knee: 0.7518, l_ankle_pitch: 0.4064, l_ankle_roll: -0.0569, r_hip_yaw: -0.0389, r_hip_roll: 0.0777, r_hip_pitch: 0.4203, r_knee: 0.622, r_ankle_pitch: 0.2491,
    r_ankle_roll: -0.01}
- beat: 6.25
  pose: {head_pan: -0.0721, head_tilt: -0.0726, l_shoulder_pitch: 0.4448, l_shoulder_roll: 0.2871, l_elbow: 0.6141, r_shoulder_pitch: 0.941, r_shoulder_roll: -0.3676, r_elbow: 1.002, l_hip_yaw: -0.0409,
    l_hip_roll: 0.1194, l_hip_pitch: 0.4063, l_knee: 0.7431, l_ankle_pitch: 0.3978, l_ankle_roll: -0.0556, r_hip_yaw: -0.0437, r_hip_roll: 0.0727, r_hip_pitch: 0.4348, r_knee: 0.6201, r_ankle_pitch: 0.246,
    r_ankle_roll: -0.0088}
- beat: 6.375
  pose: {head_pan: -0.0657, head_tilt: -0.0632, l_shoulder_pitch: 0.2942, l_shoulder_roll: 0.3306, l_elbow: 0.6597, r_shoulder_pitch: 0.79, r_shoulder_roll: -0.2979, r_elbow: 0.9005, l_hip_yaw: -0.0478,
    l_hip_roll: 0.1178, l_hip_pitch: 0.4212, l_knee: 0.7339, l_ankle_pitch: 0.3893, l_ankle_roll: -0.0566, r_hip_yaw: -0.0514, r_hip_roll: 0.0712, r_hip_pitch: 0.4496, r_knee: 0.6172, r_ankle_pitch: 0.2438,
    r_ankle_roll: -0.0098}
- beat: 6.5
  pose: {head_pan: -0.0654, head_tilt: -0.0566, l_shoulder_pitch: 0.151, l_shoulder_roll: 0.3806, l_elbow: 0.715, r_shoulder_pitch: 0.6389, r_shoulder_roll: -0.2569, r_elbow: 0.8759, l_hip_yaw: -0.0559,
    l_hip_roll: 0.1203, l_hip_pitch: 0.4409, l_knee: 0.7259, l_ankle_pitch: 0.3806, l_ankle_roll: -0.0588, r_hip_yaw: -0.0604, r_hip_roll: 0.0736, r_hip_pitch: 0.4663, r_knee: 0.6112, r_ankle_pitch: 0.2401,
    r_ankle_roll: -0.0118}
- beat: 6.625
  pose: {head_pan: -0.0644, head_tilt: -0.0552, l_shoulder_pitch: 0.0471, l_shoulder_roll: 0.4109, l_elbow: 0.7635, r_shoulder_pitch: 0.4878, r_shoulder_roll: -0.2388, r_elbow: 0.9015, l_hip_yaw: -0.0657,
    l_hip_roll: 0.1262, l_hip_pitch: 0.4678, l_knee: 0.719, l_ankle_pitch: 0.3699, l_ankle_roll: -0.0614, r_hip_yaw: -0.0714, r_hip_roll: 0.0793, r_hip_pitch: 0.4869, r_knee: 0.6017, r_ankle_pitch: 0.2329,
    r_ankle_roll: -0.0141}
- beat: 6.75
  pose: {head_pan: -0.0552, head_tilt: -0.0645, l_shoulder_pitch: 0.0318, l_shoulder_roll: 0.409, l_elbow: 0.8142, r_shoulder_pitch: 0.3368, r_shoulder_roll: -0.2363, r_elbow: 0.9296, l_hip_yaw: -0.0795,
    l_hip_roll: 0.1362, l_hip_pitch: 0.5032, l_knee: 0.7135, l_ankle_pitch: 0.3554, l_ankle_roll: -0.0648, r_hip_yaw: -0.0865, r_hip_roll: 0.0887, r_hip_pitch: 0.5117, r_knee: 0.5889, r_ankle_pitch: 0.2215,
    r_ankle_roll: -0.0168}
- beat: 6.875
  pose: {head_pan: -0.0349, head_tilt: -0.0874, l_shoulder_pitch: 0.117, l_shoulder_roll: 0.3676, l_elbow: 0.8974, r_shoulder_pitch: 0.1861, r_shoulder_roll: -0.2466, r_elbow: 0.9428, l_hip_yaw: -0.0958,
    l_hip_roll: 0.1481, l_hip_pitch: 0.5423, l_knee: 0.7092, l_ankle_pitch: 0.3382, l_ankle_roll: -0.068, r_hip_yaw: -0.1042, r_hip_roll: 0.0999, r_hip_pitch: 0.5379, r_knee: 0.575, r_ankle_pitch: 0.2074,
    r_ankle_roll: -0.019}
- beat: 7
  pose: {head_pan: -0.0121, head_tilt: -0.1106, l_shoulder_pitch: 0.2451, l_shoulder_roll: 0.2947, l_elbow: 1.0243, r_shoulder_pitch: 0.0397, r_shoulder_roll: -0.2601, r_elbow: 0.98, l_hip_yaw: -0.1068,
    l_hip_roll: 0.1531, l_hip_pitch: 0.5745, l_knee: 0.7031, l_ankle_pitch: 0.3219, l_ankle_roll: -0.0682, r_hip_yaw: -0.1164, r_hip_roll: 0.1045, r_hip_pitch: 0.5626, r_knee: 0.565, r_ankle_pitch: 0.1944,
    r_ankle_roll: -0.0187}
- beat: 7.125
  pose: {head_pan: -0.0012, head_tilt: -0.1168, l_shoulder_pitch: 0.343, l_shoulder_roll: 0.229, l_elbow: 1.1703, r_shoulder_pitch: -0.0863, r_shoulder_roll: -0.2717, r_elbow: 1.0694, l_hip_yaw: -0.1021,
    l_hip_roll: 0.1455, l_hip_pitch: 0.5936, l_knee: 0.6952, l_ankle_pitch: 0.3108, l_ankle_roll: -0.0643, r_hip_yaw: -0.1123, r_hip_roll: 0.0974, r_hip_pitch: 0.5845, r_knee: 0.56, r_ankle_pitch: 0.1835,
    r_ankle_roll: -0.0151}
- beat: 7.25
  pose: {head_pan: -0.01, head_tilt: -0.1073, l_shoulder_pitch: 0.3596, l_shoulder_roll: 0.2093, l_elbow: 1.3208, r_shoulder_pitch: -0.1618, r_shoulder_roll: -0.291, r_elbow: 1.193, l_hip_yaw: -0.072, l_hip_roll: 0.1238,
    l_hip_pitch: 0.5984, l_knee: 0.6879, l_ankle_pitch: 0.3086, l_ankle_roll: -0.0559, r_hip_yaw: -0.0824, r_hip_roll: 0.077, r_hip_pitch: 0.6038, r_knee: 0.5583, r_ankle_pitch: 0.1725, r_ankle_roll: -0.008}
- beat: 7.375
  pose: {head_pan: -0.0361, head_tilt: -0.098, l_shoulder_pitch: 0.2835, l_shoulder_roll: 0.2499, l_elbow: 1.4712, r_shoulder_pitch: -0.1575, r_shoulder_roll: -0.3141, r_elbow: 1.3206, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0879, l_hip_pitch: 0.5906, l_knee: 0.6817, l_ankle_pitch: 0.3152, l_ankle_roll: -0.0436, r_hip_yaw: -0.0236, r_hip_roll: 0.0424, r_hip_pitch: 0.6226, r_knee: 0.5589, r_ankle_pitch: 0.1596,
    r_ankle_roll: 0.003}
- beat: 7.5
  pose: {head_pan: -0.0622, head_tilt: -0.099, l_shoulder_pitch: 0.1525, l_shoulder_roll: 0.3189, l_elbow: 1.6123, r_shoulder_pitch: -0.0833, r_shoulder_roll: -0.3133, r_elbow: 1.4354, l_hip_yaw: 0.0624,
    l_hip_roll: 0.0394, l_hip_pitch: 0.573, l_knee: 0.6723, l_ankle_pitch: 0.325, l_ankle_roll: -0.0284, r_hip_yaw: 0.0518, r_hip_roll: -0.0064, r_hip_pitch: 0.6427, r_knee: 0.5639, r_ankle_pitch: 0.1467,
    r_ankle_roll: 0.0186}
- beat: 7.625
  pose: {head_pan: -0.0705, head_tilt: -0.0968, l_shoulder_pitch: 0.009, l_shoulder_roll: 0.3648, l_elbow: 1.7085, r_shoulder_pitch: 0.0036, r_shoulder_roll: -0.2841, r_elbow: 1.5302, l_hip_yaw: 0.129,
    l_hip_roll: -0.019, l_hip_pitch: 0.5512, l_knee: 0.653, l_ankle_pitch: 0.3291, l_ankle_roll: -0.0106, r_hip_yaw: 0.1179, r_hip_roll: -0.0668, r_hip_pitch: 0.666, r_knee: 0.5778, r_ankle_pitch: 0.1395,
    r_ankle_roll: 0.0384}
- beat: 7.75
  pose: {head_pan: -0.0632, head_tilt: -0.0834, l_shoulder_pitch: -0.1155, l_shoulder_roll: 0.3716, l_elbow: 1.72, r_shoulder_pitch: 0.0614, r_shoulder_roll: -0.2492, r_elbow: 1.5962, l_hip_yaw: 0.1641,
    l_hip_roll: -0.0796, l_hip_pitch: 0.5319, l_knee: 0.6227, l_ankle_pitch: 0.3221, l_ankle_roll: 0.0078, r_hip_yaw: 0.1521, r_hip_roll: -0.1298, r_hip_pitch: 0.6921, r_knee: 0.6017, r_ankle_pitch: 0.1421,
    r_ankle_roll: 0.0594}
- beat: 7.875
  pose: {head_pan: -0.0569, head_tilt: -0.0778, l_shoulder_pitch: -0.1758, l_shoulder_roll: 0.36, l_elbow: 1.6765, r_shoulder_pitch: 0.0795, r_shoulder_roll: -0.2353, r_elbow: 1.6256, l_hip_yaw: 0.1578,
    l_hip_roll: -0.1242, l_hip_pitch: 0.5223, l_knee: 0.5913, l_ankle_pitch: 0.3059, l_ankle_roll: 0.022, r_hip_yaw: 0.1452, r_hip_roll: -0.1754, r_hip_pitch: 0.7146, r_knee: 0.6289, r_ankle_pitch: 0.153,
    r_ankle_roll: 0.0747}
- beat: 8
  pose: {head_pan: -0.0574, head_tilt: -0.1027, l_shoulder_pitch: -0.1587, l_shoulder_roll: 0.3535, l_elbow: 1.6672, r_shoulder_pitch: 0.078, r_shoulder_roll: -0.2507, r_elbow: 1.6235, l_hip_yaw: 0.1271,
    l_hip_roll: -0.1367, l_hip_pitch: 0.5277, l_knee: 0.5742, l_ankle_pitch: 0.2896, l_ankle_roll: 0.0268, r_hip_yaw: 0.1144, r_hip_roll: -0.1868, r_hip_pitch: 0.7268, r_knee: 0.6427, r_ankle_pitch: 0.161,
    r_ankle_roll: 0.0785}
- beat: 8.125
  pose: {head_pan: -0.0476, head_tilt: -0.1382, l_shoulder_pitch: -0.1261, l_shoulder_roll: 0.3456, l_elbow: 1.6936, r_shoulder_pitch: 0.0658, r_shoulder_roll: -0.2853, r_elbow: 1.6286, l_hip_yaw: 0.1022,
    l_hip_roll: -0.1241, l_hip_pitch: 0.5445, l_knee: 0.5743, l_ankle_pitch: 0.2806, l_ankle_roll: 0.024, r_hip_yaw: 0.0896, r_hip_roll: -0.1724, r_hip_pitch: 0.7307, r_knee: 0.6361, r_ankle_pitch: 0.1581,
    r_ankle_roll: 0.0738}
- beat: 8.25
  pose: {head_pan: -0.018, head_tilt: -0.1598, l_shoulder_pitch: -0.1095, l_shoulder_roll: 0.3304, l_elbow: 1.7143, r_shoulder_pitch: 0.0234, r_shoulder_roll: -0.3203, r_elbow: 1.6794, l_hip_yaw: 0.0899,
    l_hip_roll: -0.1021, l_hip_pitch: 0.5641, l_knee: 0.5831, l_ankle_pitch: 0.2784, l_ankle_roll: 0.0177, r_hip_yaw: 0.0774, r_hip_roll: -0.1489, r_hip_pitch: 0.7306, r_knee: 0.6187, r_ankle_pitch: 0.1491,
    r_ankle_roll: 0.0661}
- beat: 8.375
  pose: {head_pan: 0.0133, head_tilt: -0.1595, l_shoulder_pitch: -0.0962, l_shoulder_roll: 0.3059, l_elbow: 1.7094, r_shoulder_pitch: -0.0386, r_shoulder_roll: -0.3357, r_elbow: 1.7526, l_hip_yaw: 0.0803,
    l_hip_roll: -0.0862, l_hip_pitch: 0.5817, l_knee: 0.5882, l_ankle_pitch: 0.2754, l_ankle_roll: 0.013, r_hip_yaw: 0.0676, r_hip_roll: -0.1319, r_hip_pitch: 0.7339, r_knee: 0.6051, r_ankle_pitch: 0.1414,
    r_ankle_roll: 0.0604}
- beat: 8.5
  pose: {head_pan: 0.0211, head_tilt: -0.1411, l_shoulder_pitch: -0.0908, l_shoulder_roll: 0.274, l_elbow: 1.6906, r_shoulder_pitch: -0.0572, r_shoulder_roll: -0.3338, r_elbow: 1.7828, l_hip_yaw: 0.0769,
    l_hip_roll: -0.085, l_hip_pitch: 0.5987, l_knee: 0.5868, l_ankle_pitch: 0.2692, l_ankle_roll: 0.0129, r_hip_yaw: 0.0637, r_hip_roll: -0.1305, r_hip_pitch: 0.7461, r_knee: 0.5963, r_ankle_pitch: 0.1326,
    r_ankle_roll: 0.0602}
- beat: 8.625
  pose: {head_pan: 0.0074, head_tilt: -0.1131, l_shoulder_pitch: -0.109, l_shoulder_roll: 0.2609, l_elbow: 1.6665, r_shoulder_pitch: -0.0185, r_shoulder_roll: -0.3277, r_elbow: 1.7823, l_hip_yaw: 0.0894,
    l_hip_roll: -0.098, l_hip_pitch: 0.6136, l_knee: 0.5834, l_ankle_pitch: 0.2644, l_ankle_roll: 0.017, r_hip_yaw: 0.0752, r_hip_roll: -0.1441, r_hip_pitch: 0.7647, r_knee: 0.5882, r_ankle_pitch: 0.1197,
    r_ankle_roll: 0.0653}
- beat: 8.75
  pose: {head_pan: -0.0166, head_tilt: -0.0809, l_shoulder_pitch: -0.1522, l_shoulder_roll: 0.2749, l_elbow: 1.6343, r_shoulder_pitch: 0.0455, r_shoulder_roll: -0.3253, r_elbow: 1.7884, l_hip_yaw: 0.1192,
    l_hip_roll: -0.1224, l_hip_pitch: 0.6258, l_knee: 0.581, l_ankle_pitch: 0.2636, l_ankle_roll: 0.0242, r_hip_yaw: 0.1036, r_hip_roll: -0.1704, r_hip_pitch: 0.7865, r_knee: 0.5783, r_ankle_pitch: 0.1026,
    r_ankle_roll: 0.0747}
- beat: 8.875
  pose: {head_pan: -0.0429, head_tilt: -0.0522, l_shoulder_pitch: -0.2046, l_shoulder_roll: 0.2957, l_elbow: 1.5849, r_shoulder_pitch: 0.105, r_shoulder_roll: -0.3297, r_elbow: 1.7949, l_hip_yaw: 0.1616,
    l_hip_roll: -0.1523, l_hip_pitch: 0.6372, l_knee: 0.5824, l_ankle_pitch: 0.2677, l_ankle_roll: 0.0327, r_hip_yaw: 0.144, r_hip_roll: -0.2035, r_hip_pitch: 0.8082, r_knee: 0.564, r_ankle_pitch: 0.0815,
    r_ankle_roll: 0.0867}
- beat: 9
  pose: {head_pan: -0.0661, head_tilt: -0.041, l_shoulder_pitch: -0.2247, l_shoulder_roll: 0.3157, l_elbow: 1.5241, r_shoulder_pitch: 0.1351, r_shoulder_roll: -0.3273, r_elbow: 1.7802, l_hip_yaw: 0.1987,
    l_hip_roll: -0.1739, l_hip_pitch: 0.6507, l_knee: 0.5885, l_ankle_pitch: 0.273, l_ankle_roll: 0.0384, r_hip_yaw: 0.1793, r_hip_roll: -0.228, r_hip_pitch: 0.8254, r_knee: 0.547, r_ankle_pitch: 0.0608,
    r_ankle_roll: 0.0957}
- beat: 9.125
  pose: {head_pan: -0.0779, head_tilt: -0.0508, l_shoulder_pitch: -0.1947, l_shoulder_roll: 0.3225, l_elbow: 1.4904, r_shoulder_pitch: 0.1196, r_shoulder_roll: -0.3085, r_elbow: 1.7454, l_hip_yaw: 0.2116,
    l_hip_roll: -0.1755, l_hip_pitch: 0.67, l_knee: 0.5963, l_ankle_pitch: 0.2736, l_ankle_roll: 0.0383, r_hip_yaw: 0.1913, r_hip_roll: -0.2302, r_hip_pitch: 0.8369, r_knee: 0.5305, r_ankle_pitch: 0.045,
    r_ankle_roll: 0.0966}
- beat: 9.25
  pose: {head_pan: -0.0712, head_tilt: -0.0734, l_shoulder_pitch: -0.131, l_shoulder_roll: 0.294, l_elbow: 1.518, r_shoulder_pitch: 0.0687, r_shoulder_roll: -0.2844, r_elbow: 1.6869, l_hip_yaw: 0.195, l_hip_roll: -0.1524,
    l_hip_pitch: 0.6971, l_knee: 0.6057, l_ankle_pitch: 0.268, l_ankle_roll: 0.0317, r_hip_yaw: 0.1749, r_hip_roll: -0.2049, r_hip_pitch: 0.8428, r_knee: 0.5148, r_ankle_pitch: 0.0351, r_ankle_roll: 0.0877}
- beat: 9.375
  pose: {head_pan: -0.0499, head_tilt: -0.1015, l_shoulder_pitch: -0.0484, l_shoulder_roll: 0.2435, l_elbow: 1.6018, r_shoulder_pitch: -0.0002, r_shoulder_roll: -0.2773, r_elbow: 1.6152, l_hip_yaw: 0.1546,
    l_hip_roll: -0.1041, l_hip_pitch: 0.7251, l_knee: 0.6176, l_ankle_pitch: 0.2598, l_ankle_roll: 0.0178, r_hip_yaw: 0.1357, r_hip_roll: -0.1525, r_hip_pitch: 0.838, r_knee: 0.5021, r_ankle_pitch: 0.0338,
    r_ankle_roll: 0.0697}
- beat: 9.5
  pose: {head_pan: -0.0313, head_tilt: -0.1248, l_shoulder_pitch: 0.0459, l_shoulder_roll: 0.2096, l_elbow: 1.6999, r_shoulder_pitch: -0.0717, r_shoulder_roll: -0.305, r_elbow: 1.576, l_hip_yaw: 0.1003,
    l_hip_roll: -0.0429, l_hip_pitch: 0.7447, l_knee: 0.6283, l_ankle_pitch: 0.2508, l_ankle_roll: -0.0003, r_hip_yaw: 0.0829, r_hip_roll: -0.0877, r_hip_pitch: 0.8225, r_knee: 0.4963, r_ankle_pitch: 0.0423,
    r_ankle_roll: 0.0477}
- beat: 9.625
  pose: {head_pan: -0.0226, head_tilt: -0.1321, l_shoulder_pitch: 0.1264, l_shoulder_roll: 0.2012, l_elbow: 1.7728, r_shoulder_pitch: -0.1291, r_shoulder_roll: -0.3649, r_elbow: 1.5833, l_hip_yaw: 0.0419,
    l_hip_roll: 0.0166, l_hip_pitch: 0.7542, l_knee: 0.6352, l_ankle_pitch: 0.2423, l_ankle_roll: -0.0186, r_hip_yaw: 0.0256, r_hip_roll: -0.0264, r_hip_pitch: 0.8012, r_knee: 0.4971, r_ankle_pitch: 0.0572,
    r_ankle_roll: 0.0274}
- beat: 9.75
  pose: {head_pan: -0.0196, head_tilt: -0.1209, l_shoulder_pitch: 0.1688, l_shoulder_roll: 0.2151, l_elbow: 1.7875, r_shoulder_pitch: -0.1594, r_shoulder_roll: -0.4325, r_elbow: 1.6146, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0681, l_hip_pitch: 0.7538, l_knee: 0.6389, l_ankle_pitch: 0.2358, l_ankle_roll: -0.0353, r_hip_yaw: -0.03, r_hip_roll: 0.025, r_hip_pitch: 0.7764, r_knee: 0.5028, r_ankle_pitch: 0.0763,
    r_ankle_roll: 0.0106}
- beat: 9.875
  pose: {head_pan: -0.0159, head_tilt: -0.0939, l_shoulder_pitch: 0.1667, l_shoulder_roll: 0.251, l_elbow: 1.7282, r_shoulder_pitch: -0.152, r_shoulder_roll: -0.4653, r_elbow: 1.6376, l_hip_yaw: -0.0655,
    l_hip_roll: 0.1128, l_hip_pitch: 0.7469, l_knee: 0.6415, l_ankle_pitch: 0.2321, l_ankle_roll: -0.0511, r_hip_yaw: -0.0812, r_hip_roll: 0.068, r_hip_pitch: 0.7496, r_knee: 0.5105, r_ankle_pitch: 0.097,
    r_ankle_roll: -0.0036}
- beat: 10
  pose: {head_pan: -0.0075, head_tilt: -0.0543, l_shoulder_pitch: 0.1239, l_shoulder_roll: 0.3082, l_elbow: 1.6357, r_shoulder_pitch: -0.1148, r_shoulder_roll: -0.451, r_elbow: 1.6391, l_hip_yaw: -0.1115,
    l_hip_roll: 0.1529, l_hip_pitch: 0.7365, l_knee: 0.6453, l_ankle_pitch: 0.232, l_ankle_roll: -0.0666, r_hip_yaw: -0.1275, r_hip_roll: 0.1053, r_hip_pitch: 0.7212, r_knee: 0.518, r_ankle_pitch: 0.1179,
    r_ankle_roll: -0.0164}
- beat: 10.125
  pose: {head_pan: 0.008, head_tilt: -0.0073, l_shoulder_pitch: 0.0382, l_shoulder_roll: 0.3791, l_elbow: 1.574, r_shoulder_pitch: -0.0684, r_shoulder_roll: -0.4259, r_elbow: 1.6248, l_hip_yaw: -0.1519,
    l_hip_roll: 0.184, l_hip_pitch: 0.7206, l_knee: 0.6493, l_ankle_pitch: 0.2356, l_ankle_roll: -0.0793, r_hip_yaw: -0.168, r_hip_roll: 0.1333, r_hip_pitch: 0.6914, r_knee: 0.5267, r_ankle_pitch: 0.1397,
    r_ankle_roll: -0.026}
- beat: 10.25
  pose: {head_pan: 0.0286, head_tilt: 0.0351, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.4429, l_elbow: 1.579, r_shoulder_pitch: -0.0222, r_shoulder_roll: -0.4262, r_elbow: 1.5999, l_hip_yaw: -0.1838,
    l_hip_roll: 0.2009, l_hip_pitch: 0.7004, l_knee: 0.6519, l_ankle_pitch: 0.2413, l_ankle_roll: -0.0862, r_hip_yaw: -0.1999, r_hip_roll: 0.1474, r_hip_pitch: 0.6635, r_knee: 0.537, r_ankle_pitch: 0.1604,
    r_ankle_roll: -0.0305}
- beat: 10.375
  pose: {head_pan: 0.0433, head_tilt: 0.0546, l_shoulder_pitch: -0.2259, l_shoulder_roll: 0.4656, l_elbow: 1.6404, r_shoulder_pitch: 0.0251, r_shoulder_roll: -0.4429, r_elbow: 1.5609, l_hip_yaw: -0.2013,
    l_hip_roll: 0.2061, l_hip_pitch: 0.6835, l_knee: 0.6551, l_ankle_pitch: 0.248, l_ankle_roll: -0.0879, r_hip_yaw: -0.217, r_hip_roll: 0.1512, r_hip_pitch: 0.6432, r_knee: 0.5442, r_ankle_pitch: 0.1747,
    r_ankle_roll: -0.0308}
- beat: 10.5
  pose: {head_pan: 0.0424, head_tilt: 0.0472, l_shoulder_pitch: -0.3383, l_shoulder_roll: 0.4379, l_elbow: 1.716, r_shoulder_pitch: 0.0503, r_shoulder_roll: -0.4198, r_elbow: 1.4977, l_hip_yaw: -0.2047,
    l_hip_roll: 0.2149, l_hip_pitch: 0.6777, l_knee: 0.6643, l_ankle_pitch: 0.2567, l_ankle_roll: -0.0903, r_hip_yaw: -0.2203, r_hip_roll: 0.1591, r_hip_pitch: 0.6301, r_knee: 0.5425, r_ankle_pitch: 0.1795,
    r_ankle_roll: -0.0324}
- beat: 10.625
  pose: {head_pan: 0.0312, head_tilt: 0.0184, l_shoulder_pitch: -0.3681, l_shoulder_roll: 0.3725, l_elbow: 1.7881, r_shoulder_pitch: 0.0273, r_shoulder_roll: -0.3527, r_elbow: 1.4058, l_hip_yaw: -0.2002,
    l_hip_roll: 0.2273, l_hip_pitch: 0.679, l_knee: 0.6771, l_ankle_pitch: 0.2659, l_ankle_roll: -0.094, r_hip_yaw: -0.2159, r_hip_roll: 0.1711, r_hip_pitch: 0.6216, r_knee: 0.5355, r_ankle_pitch: 0.1786,
    r_ankle_roll: -0.0357}
- beat: 10.75
  pose: {head_pan: 0.0175, head_tilt: -0.0269, l_shoulder_pitch: -0.2974, l_shoulder_roll: 0.2813, l_elbow: 1.8652, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.2973, r_elbow: 1.2954, l_hip_yaw: -0.1867,
    l_hip_roll: 0.2273, l_hip_pitch: 0.677, l_knee: 0.6871, l_ankle_pitch: 0.2747, l_ankle_roll: -0.0929, r_hip_yaw: -0.202, r_hip_roll: 0.1718, r_hip_pitch: 0.617, r_knee: 0.5312, r_ankle_pitch: 0.1757,
    r_ankle_roll: -0.0354}
- beat: 10.875
  pose: {head_pan: 0.0053, head_tilt: -0.065, l_shoulder_pitch: -0.1669, l_shoulder_roll: 0.1989, l_elbow: 1.9506, r_shoulder_pitch: -0.0869, r_shoulder_roll: -0.2897, r_elbow: 1.2087, l_hip_yaw: -0.1562,
    l_hip_roll: 0.2063, l_hip_pitch: 0.6677, l_knee: 0.6921, l_ankle_pitch: 0.2841, l_ankle_roll: -0.0839, r_hip_yaw: -0.1704, r_hip_roll: 0.1534, r_hip_pitch: 0.618, r_knee: 0.5311, r_ankle_pitch: 0.1702,
    r_ankle_roll: -0.0291}
- beat: 11
  pose: {head_pan: -0.005, head_tilt: -0.0721, l_shoulder_pitch: -0.0262, l_shoulder_roll: 0.1596, l_elbow: 2.0312, r_shoulder_pitch: -0.1425, r_shoulder_roll: -0.2995, r_elbow: 1.1837, l_hip_yaw: -0.1057,
    l_hip_roll: 0.1685, l_hip_pitch: 0.6537, l_knee: 0.6917, l_ankle_pitch: 0.294, l_ankle_roll: -0.0696, r_hip_yaw: -0.1188, r_hip_roll: 0.119, r_hip_pitch: 0.6268, r_knee: 0.5337, r_ankle_pitch: 0.161,
    r_ankle_roll: -0.0184}
- beat: 11.125
  pose: {head_pan: -0.0181, head_tilt: -0.0587, l_shoulder_pitch: 0.091, l_shoulder_roll: 0.1469, l_elbow: 2.1124, r_shoulder_pitch: -0.171, r_shoulder_roll: -0.3067, r_elbow: 1.2189, l_hip_yaw: -0.0361,
    l_hip_roll: 0.1129, l_hip_pitch: 0.6314, l_knee: 0.684, l_ankle_pitch: 0.3046, l_ankle_roll: -0.05, r_hip_yaw: -0.0482, r_hip_roll: 0.0663, r_hip_pitch: 0.6418, r_knee: 0.5413, r_ankle_pitch: 0.1505,
    r_ankle_roll: -0.0019}
- beat: 11.25
  pose: {head_pan: -0.0394, head_tilt: -0.0477, l_shoulder_pitch: 0.1548, l_shoulder_roll: 0.1387, l_elbow: 2.1947, r_shoulder_pitch: -0.155, r_shoulder_roll: -0.3056, r_elbow: 1.2987, l_hip_yaw: 0.0449,
    l_hip_roll: 0.0421, l_hip_pitch: 0.5988, l_knee: 0.6678, l_ankle_pitch: 0.3148, l_ankle_roll: -0.0262, r_hip_yaw: 0.0334, r_hip_roll: -0.0035, r_hip_pitch: 0.6599, r_knee: 0.5562, r_ankle_pitch: 0.1419,
    r_ankle_roll: 0.0209}
- beat: 11.375
  pose: {head_pan: -0.0663, head_tilt: -0.06, l_shoulder_pitch: 0.1754, l_shoulder_roll: 0.1502, l_elbow: 2.2482, r_shoulder_pitch: -0.0976, r_shoulder_roll: -0.2881, r_elbow: 1.4097, l_hip_yaw: 0.1202,
    l_hip_roll: -0.0298, l_hip_pitch: 0.5611, l_knee: 0.6458, l_ankle_pitch: 0.322, l_ankle_roll: -0.0033, r_hip_yaw: 0.1086, r_hip_roll: -0.0775, r_hip_pitch: 0.677, r_knee: 0.5772, r_ankle_pitch: 0.1382,
    r_ankle_roll: 0.0458}
- beat: 11.5
  pose: {head_pan: -0.0794, head_tilt: -0.0938, l_shoulder_pitch: 0.2041, l_shoulder_roll: 0.2082, l_elbow: 2.2409, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.2521, r_elbow: 1.5366, l_hip_yaw: 0.1751,
    l_hip_roll: -0.0866, l_hip_pitch: 0.5281, l_knee: 0.6256, l_ankle_pitch: 0.3254, l_ankle_roll: 0.0136, r_hip_yaw: 0.1631, r_hip_roll: -0.1378, r_hip_pitch: 0.6898, r_knee: 0.5994, r_ankle_pitch: 0.139,
    r_ankle_roll: 0.0661}
- beat: 11.625
  pose: {head_pan: -0.0673, head_tilt: -0.1255, l_shoulder_pitch: 0.2508, l_shoulder_roll: 0.3017, l_elbow: 2.165, r_shoulder_pitch: -0.0228, r_shoulder_roll: -0.2168, r_elbow: 1.6506, l_hip_yaw: 0.2072,
    l_hip_roll: -0.1272, l_hip_pitch: 0.507, l_knee: 0.6088, l_ankle_pitch: 0.3244, l_ankle_roll: 0.0245, r_hip_yaw: 0.1947, r_hip_roll: -0.1816, r_hip_pitch: 0.7015, r_knee: 0.6182, r_ankle_pitch: 0.1413,
    r_ankle_roll: 0.0803}
- beat: 11.75
  pose: {head_pan: -0.0379, head_tilt: -0.1378, l_shoulder_pitch: 0.2945, l_shoulder_roll: 0.3813, l_elbow: 2.0399, r_shoulder_pitch: -0.0512, r_shoulder_roll: -0.2168, r_elbow: 1.7127, l_hip_yaw: 0.2247,
    l_hip_roll: -0.1608, l_hip_pitch: 0.4971, l_knee: 0.5933, l_ankle_pitch: 0.3196, l_ankle_roll: 0.0337, r_hip_yaw: 0.2114, r_hip_roll: -0.2181, r_hip_pitch: 0.7163, r_knee: 0.633, r_ankle_pitch: 0.1427,
    r_ankle_roll: 0.0925}
- beat: 11.875
  pose: {head_pan: -0.0111, head_tilt: -0.136, l_shoulder_pitch: 0.3365, l_shoulder_roll: 0.3856, l_elbow: 1.8942, r_shoulder_pitch: -0.0745, r_shoulder_roll: -0.2637, r_elbow: 1.7212, l_hip_yaw: 0.236,
    l_hip_roll: -0.1865, l_hip_pitch: 0.496, l_knee: 0.583, l_ankle_pitch: 0.315, l_ankle_roll: 0.042, r_hip_yaw: 0.2217, r_hip_roll: -0.2461, r_hip_pitch: 0.7303, r_knee: 0.6398, r_ankle_pitch: 0.1405,
    r_ankle_roll: 0.1032}
- beat: 12
  pose: {head_pan: -0.0023, head_tilt: -0.1301, l_shoulder_pitch: 0.3937, l_shoulder_roll: 0.3088, l_elbow: 1.744, r_shoulder_pitch: -0.0349, r_shoulder_roll: -0.3215, r_elbow: 1.7359, l_hip_yaw: 0.2383,
    l_hip_roll: -0.1949, l_hip_pitch: 0.5092, l_knee: 0.583, l_ankle_pitch: 0.3103, l_ankle_roll: 0.0465, r_hip_yaw: 0.2233, r_hip_roll: -0.255, r_hip_pitch: 0.7414, r_knee: 0.6317, r_ankle_pitch: 0.1301,
    r_ankle_roll: 0.1083}
- beat: 12.125
  pose: {head_pan: -0.0097, head_tilt: -0.1195, l_shoulder_pitch: 0.4396, l_shoulder_roll: 0.1938, l_elbow: 1.593, r_shoulder_pitch: 0.0702, r_shoulder_roll: -0.3577, r_elbow: 1.7829, l_hip_yaw: 0.2259,
    l_hip_roll: -0.1816, l_hip_pitch: 0.5399, l_knee: 0.5928, l_ankle_pitch: 0.3033, l_ankle_roll: 0.0449, r_hip_yaw: 0.2107, r_hip_roll: -0.2398, r_hip_pitch: 0.7507, r_knee: 0.6095, r_ankle_pitch: 0.1124,
    r_ankle_roll: 0.105}
- beat: 12.25
  pose: {head_pan: -0.021, head_tilt: -0.102, l_shoulder_pitch: 0.4528, l_shoulder_roll: 0.1031, l_elbow: 1.4419, r_shoulder_pitch: 0.206, r_shoulder_roll: -0.3468, r_elbow: 1.8362, l_hip_yaw: 0.1932, l_hip_roll: -0.142,
    l_hip_pitch: 0.5843, l_knee: 0.6106, l_ankle_pitch: 0.2938, l_ankle_roll: 0.0341, r_hip_yaw: 0.1782, r_hip_roll: -0.196, r_hip_pitch: 0.7563, r_knee: 0.5802, r_ankle_pitch: 0.094, r_ankle_roll: 0.0901}
- beat: 12.375
  pose: {head_pan: -0.0226, head_tilt: -0.0819, l_shoulder_pitch: 0.457, l_shoulder_roll: 0.0724, l_elbow: 1.2911, r_shoulder_pitch: 0.3258, r_shoulder_roll: -0.288, r_elbow: 1.8501, l_hip_yaw: 0.1324,
    l_hip_roll: -0.0726, l_hip_pitch: 0.634, l_knee: 0.6323, l_ankle_pitch: 0.2808, l_ankle_roll: 0.0115, r_hip_yaw: 0.1182, r_hip_roll: -0.1215, r_hip_pitch: 0.7531, r_knee: 0.5535, r_ankle_pitch: 0.0842,
    r_ankle_roll: 0.0624}
- beat: 12.5
  pose: {head_pan: -0.0095, head_tilt: -0.0728, l_shoulder_pitch: 0.471, l_shoulder_roll: 0.0622, l_elbow: 1.1432, r_shoulder_pitch: 0.3998, r_shoulder_roll: -0.2247, r_elbow: 1.8222, l_hip_yaw: 0.0545,
    l_hip_roll: 0.0078, l_hip_pitch: 0.6738, l_knee: 0.6495, l_ankle_pitch: 0.2659, l_ankle_roll: -0.0162, r_hip_yaw: 0.0409, r_hip_roll: -0.0376, r_hip_pitch: 0.7397, r_knee: 0.5359, r_ankle_pitch: 0.0867,
    r_ankle_roll: 0.0313}
- beat: 12.625
  pose: {head_pan: 0.011, head_tilt: -0.0875, l_shoulder_pitch: 0.4922, l_shoulder_roll: 0.0484, l_elbow: 1.0104, r_shoulder_pitch: 0.436, r_shoulder_roll: -0.1826, r_elbow: 1.7775, l_hip_yaw: -0.0158,
    l_hip_roll: 0.0776, l_hip_pitch: 0.6965, l_knee: 0.6611, l_ankle_pitch: 0.2549, l_ankle_roll: -0.0408, r_hip_yaw: -0.0291, r_hip_roll: 0.033, r_hip_pitch: 0.7201, r_knee: 0.5269, r_ankle_pitch: 0.0965,
    r_ankle_roll: 0.0058}
- beat: 12.75
  pose: {head_pan: 0.023, head_tilt: -0.1173, l_shoulder_pitch: 0.5179, l_shoulder_roll: 0.0389, l_elbow: 0.9129, r_shoulder_pitch: 0.4513, r_shoulder_roll: -0.1625, r_elbow: 1.7274, l_hip_yaw: -0.0536,
    l_hip_roll: 0.1258, l_hip_pitch: 0.7122, l_knee: 0.6736, l_ankle_pitch: 0.2515, l_ankle_roll: -0.0581, r_hip_yaw: -0.0673, r_hip_roll: 0.0804, r_hip_pitch: 0.7063, r_knee: 0.5182, r_ankle_pitch: 0.1006,
    r_ankle_roll: -0.0107}
- beat: 12.875
  pose: {head_pan: 0.017, head_tilt: -0.1308, l_shoulder_pitch: 0.5374, l_shoulder_roll: 0.0402, l_elbow: 0.8531, r_shoulder_pitch: 0.4367, r_shoulder_roll: -0.1615, r_elbow: 1.652, l_hip_yaw: -0.0573,
    l_hip_roll: 0.1486, l_hip_pitch: 0.7316, l_knee: 0.6847, l_ankle_pitch: 0.2513, l_ankle_roll: -0.0661, r_hip_yaw: -0.0715, r_hip_roll: 0.1026, r_hip_pitch: 0.7094, r_knee: 0.5061, r_ankle_pitch: 0.0932,
    r_ankle_roll: -0.018}
- beat: 13
  pose: {head_pan: 0.0013, head_tilt: -0.1327, l_shoulder_pitch: 0.5346, l_shoulder_roll: 0.0463, l_elbow: 0.8145, r_shoulder_pitch: 0.3902, r_shoulder_roll: -0.1785, r_elbow: 1.567, l_hip_yaw: -0.051,
    l_hip_roll: 0.1399, l_hip_pitch: 0.7403, l_knee: 0.6795, l_ankle_pitch: 0.2469, l_ankle_roll: -0.0626, r_hip_yaw: -0.0655, r_hip_roll: 0.0944, r_hip_pitch: 0.7223, r_knee: 0.504, r_ankle_pitch: 0.0876,
    r_ankle_roll: -0.0149}
- beat: 13.125
  pose: {head_pan: -0.017, head_tilt: -0.1362, l_shoulder_pitch: 0.4977, l_shoulder_roll: 0.0699, l_elbow: 0.8072, r_shoulder_pitch: 0.3341, r_shoulder_roll: -0.1967, r_elbow: 1.5128, l_hip_yaw: -0.0401,
    l_hip_roll: 0.0991, l_hip_pitch: 0.7287, l_knee: 0.6556, l_ankle_pitch: 0.239, l_ankle_roll: -0.0483, r_hip_yaw: -0.0545, r_hip_roll: 0.0548, r_hip_pitch: 0.7385, r_knee: 0.5175, r_ankle_pitch: 0.0899,
    r_ankle_roll: -0.0017}
- beat: 13.25
  pose: {head_pan: -0.0359, head_tilt: -0.1374, l_shoulder_pitch: 0.416, l_shoulder_roll: 0.1199, l_elbow: 0.8444, r_shoulder_pitch: 0.2905, r_shoulder_roll: -0.2095, r_elbow: 1.5171, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0351, l_hip_pitch: 0.7, l_knee: 0.6226, l_ankle_pitch: 0.2335, l_ankle_roll: -0.0268, r_hip_yaw: -0.0318, r_hip_roll: -0.0085, r_hip_pitch: 0.7554, r_knee: 0.5427, r_ankle_pitch: 0.0981,
    r_ankle_roll: 0.019}
- beat: 13.375
  pose: {head_pan: -0.0585, head_tilt: -0.1325, l_shoulder_pitch: 0.2898, l_shoulder_roll: 0.1763, l_elbow: 0.9336, r_shoulder_pitch: 0.266, r_shoulder_roll: -0.2439, r_elbow: 1.5806, l_hip_yaw: 0.0189,
    l_hip_roll: -0.0413, l_hip_pitch: 0.6612, l_knee: 0.5897, l_ankle_pitch: 0.234, l_ankle_roll: -0.0016, r_hip_yaw: 0.0048, r_hip_roll: -0.0858, r_hip_pitch: 0.7715, r_knee: 0.5743, r_ankle_pitch: 0.1092,
    r_ankle_roll: 0.045}
- beat: 13.5
  pose: {head_pan: -0.0815, head_tilt: -0.1311, l_shoulder_pitch: 0.1464, l_shoulder_roll: 0.236, l_elbow: 1.0611, r_shoulder_pitch: 0.2673, r_shoulder_roll: -0.2946, r_elbow: 1.686, l_hip_yaw: 0.0613,
    l_hip_roll: -0.1075, l_hip_pitch: 0.624, l_knee: 0.567, l_ankle_pitch: 0.2406, l_ankle_roll: 0.0199, r_hip_yaw: 0.0469, r_hip_roll: -0.154, r_hip_pitch: 0.7822, r_knee: 0.6016, r_ankle_pitch: 0.1189,
    r_ankle_roll: 0.0686}
- beat: 13.625
  pose: {head_pan: -0.0914, head_tilt: -0.1399, l_shoulder_pitch: 0.0147, l_shoulder_roll: 0.3243, l_elbow: 1.207, r_shoulder_pitch: 0.2802, r_shoulder_roll: -0.3268, r_elbow: 1.818, l_hip_yaw: 0.0931,
    l_hip_roll: -0.1438, l_hip_pitch: 0.5969, l_knee: 0.5579, l_ankle_pitch: 0.2499, l_ankle_roll: 0.0305, r_hip_yaw: 0.0784, r_hip_roll: -0.1923, r_hip_pitch: 0.7835, r_knee: 0.6189, r_ankle_pitch: 0.1267,
    r_ankle_roll: 0.0812}
- beat: 13.75
  pose: {head_pan: -0.076, head_tilt: -0.1541, l_shoulder_pitch: -0.0592, l_shoulder_roll: 0.451, l_elbow: 1.3576, r_shoulder_pitch: 0.2485, r_shoulder_roll: -0.3322, r_elbow: 1.9418, l_hip_yaw: 0.0973,
    l_hip_roll: -0.1533, l_hip_pitch: 0.5811, l_knee: 0.5531, l_ankle_pitch: 0.2533, l_ankle_roll: 0.0318, r_hip_yaw: 0.0828, r_hip_roll: -0.2024, r_hip_pitch: 0.7796, r_knee: 0.6328, r_ankle_pitch: 0.1372,
    r_ankle_roll: 0.0829}
- beat: 13.875
  pose: {head_pan: -0.0412, head_tilt: -0.171, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.5974, l_elbow: 1.5086, r_shoulder_pitch: 0.1425, r_shoulder_roll: -0.3335, r_elbow: 1.9906, l_hip_yaw: 0.0775,
    l_hip_roll: -0.1547, l_hip_pitch: 0.5722, l_knee: 0.5445, l_ankle_pitch: 0.2485, l_ankle_roll: 0.0307, r_hip_yaw: 0.0634, r_hip_roll: -0.2035, r_hip_pitch: 0.7773, r_knee: 0.6502, r_ankle_pitch: 0.1516,
    r_ankle_roll: 0.0815}
- beat: 14
  pose: {head_pan: -0.0067, head_tilt: -0.1891, l_shoulder_pitch: 0.0637, l_shoulder_roll: 0.7428, l_elbow: 1.6581, r_shoulder_pitch: 0.0111, r_shoulder_roll: -0.3259, r_elbow: 1.946, l_hip_yaw: 0.0499,
    l_hip_roll: -0.1458, l_hip_pitch: 0.5675, l_knee: 0.5398, l_ankle_pitch: 0.2432, l_ankle_roll: 0.0269, r_hip_yaw: 0.0363, r_hip_roll: -0.1938, r_hip_pitch: 0.7708, r_knee: 0.6627, r_ankle_pitch: 0.165,
    r_ankle_roll: 0.0767}
- beat: 14.125
  pose: {head_pan: 0.0175, head_tilt: -0.1916, l_shoulder_pitch: 0.1973, l_shoulder_roll: 0.8623, l_elbow: 1.7943, r_shoulder_pitch: -0.0842, r_shoulder_roll: -0.304, r_elbow: 1.8789, l_hip_yaw: 0.0201,
    l_hip_roll: -0.1212, l_hip_pitch: 0.5672, l_knee: 0.544, l_ankle_pitch: 0.2412, l_ankle_roll: 0.0182, r_hip_yaw: 0.0072, r_hip_roll: -0.1678, r_hip_pitch: 0.7561, r_knee: 0.6643, r_ankle_pitch: 0.1745,
    r_ankle_roll: 0.0666}
- beat: 14.25
  pose: {head_pan: 0.0309, head_tilt: -0.1696, l_shoulder_pitch: 0.3453, l_shoulder_roll: 0.9118, l_elbow: 1.8763, r_shoulder_pitch: -0.08, r_shoulder_roll: -0.3045, r_elbow: 1.8752, l_hip_yaw: -0.003,
    l_hip_roll: -0.0857, l_hip_pitch: 0.5667, l_knee: 0.5588, l_ankle_pitch: 0.246, l_ankle_roll: 0.0067, r_hip_yaw: -0.0149, r_hip_roll: -0.1311, r_hip_pitch: 0.7313, r_knee: 0.6551, r_ankle_pitch: 0.179,
    r_ankle_roll: 0.0536}
- beat: 14.375
  pose: {head_pan: 0.0361, head_tilt: -0.1338, l_shoulder_pitch: 0.4961, l_shoulder_roll: 0.8741, l_elbow: 1.8488, r_shoulder_pitch: 0.0251, r_shoulder_roll: -0.3705, r_elbow: 1.9022, l_hip_yaw: -0.0175,
    l_hip_roll: -0.0471, l_hip_pitch: 0.5544, l_knee: 0.5841, l_ankle_pitch: 0.2609, l_ankle_roll: -0.0051, r_hip_yaw: -0.028, r_hip_roll: -0.0917, r_hip_pitch: 0.6907, r_knee: 0.6432, r_ankle_pitch: 0.1845,
    r_ankle_roll: 0.0407}
- beat: 14.5
  pose: {head_pan: 0.0448, head_tilt: -0.0884, l_shoulder_pitch: 0.6472, l_shoulder_roll: 0.7981, l_elbow: 1.7374, r_shoulder_pitch: 0.1681, r_shoulder_roll: -0.4874, r_elbow: 1.8681, l_hip_yaw: -0.0342,
    l_hip_roll: -0.0202, l_hip_pitch: 0.5245, l_knee: 0.6078, l_ankle_pitch: 0.2801, l_ankle_roll: -0.0125, r_hip_yaw: -0.0431, r_hip_roll: -0.0648, r_hip_pitch: 0.64, r_knee: 0.6437, r_ankle_pitch: 0.2009,
    r_ankle_roll: 0.033}
- beat: 14.625
  pose: {head_pan: 0.0621, head_tilt: -0.0364, l_shoulder_pitch: 0.7983, l_shoulder_roll: 0.7244, l_elbow: 1.5926, r_shoulder_pitch: 0.3186, r_shoulder_roll: -0.6199, r_elbow: 1.7609, l_hip_yaw: -0.0522,
    l_hip_roll: -0.0189, l_hip_pitch: 0.4775, l_knee: 0.6201, l_ankle_pitch: 0.2981, l_ankle_roll: -0.0111, r_hip_yaw: -0.0593, r_hip_roll: -0.064, r_hip_pitch: 0.5896, r_knee: 0.6637, r_ankle_pitch: 0.2298,
    r_ankle_roll: 0.0346}
- beat: 14.75
  pose: {head_pan: 0.0751, head_tilt: 0.011, l_shoulder_pitch: 0.9493, l_shoulder_roll: 0.6767, l_elbow: 1.442, r_shoulder_pitch: 0.4696, r_shoulder_roll: -0.7224, r_elbow: 1.6201, l_hip_yaw: -0.063, l_hip_roll: -0.041,
    l_hip_pitch: 0.4235, l_knee: 0.6211, l_ankle_pitch: 0.3129, l_ankle_roll: -0.0021, r_hip_yaw: -0.0683, r_hip_roll: -0.087, r_hip_pitch: 0.5484, r_knee: 0.6965, r_ankle_pitch: 0.2636, r_ankle_roll: 0.0443}
- beat: 14.875
  pose: {head_pan: 0.0744, head_tilt: 0.0404, l_shoulder_pitch: 1.1004, l_shoulder_roll: 0.666, l_elbow: 1.2909, r_shoulder_pitch: 0.6206, r_shoulder_roll: -0.7644, r_elbow: 1.4895, l_hip_yaw: -0.0683,
    l_hip_roll: -0.0667, l_hip_pitch: 0.3803, l_knee: 0.618, l_ankle_pitch: 0.3227, l_ankle_roll: 0.0072, r_hip_yaw: -0.0723, r_hip_roll: -0.1137, r_hip_pitch: 0.5206, r_knee: 0.7264, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0544}
- beat: 15
  pose: {head_pan: 0.0734, head_tilt: 0.0451, l_shoulder_pitch: 1.2515, l_shoulder_roll: 0.6725, l_elbow: 1.1398, r_shoulder_pitch: 0.7704, r_shoulder_roll: -0.7693, r_elbow: 1.402, l_hip_yaw: -0.0761,
    l_hip_roll: -0.0859, l_hip_pitch: 0.353, l_knee: 0.6147, l_ankle_pitch: 0.3272, l_ankle_roll: 0.0134, r_hip_yaw: -0.0793, r_hip_roll: -0.1338, r_hip_pitch: 0.5032, r_knee: 0.7481, r_ankle_pitch: 0.3108,
    r_ankle_roll: 0.0614}
- beat: 15.125
  pose: {head_pan: 0.0745, head_tilt: 0.0257, l_shoulder_pitch: 1.4025, l_shoulder_roll: 0.6767, l_elbow: 0.9888, r_shoulder_pitch: 0.9088, r_shoulder_roll: -0.7592, r_elbow: 1.3623, l_hip_yaw: -0.0845,
    l_hip_roll: -0.1031, l_hip_pitch: 0.3375, l_knee: 0.6095, l_ankle_pitch: 0.327, l_ankle_roll: 0.0187, r_hip_yaw: -0.0872, r_hip_roll: -0.152, r_hip_pitch: 0.496, r_knee: 0.7653, r_ankle_pitch: 0.3245,
    r_ankle_roll: 0.0676}
- beat: 15.25
  pose: {head_pan: 0.0662, head_tilt: -0.0059, l_shoulder_pitch: 1.5536, l_shoulder_roll: 0.6829, l_elbow: 0.8379, r_shoulder_pitch: 0.9967, r_shoulder_roll: -0.7392, r_elbow: 1.3568, l_hip_yaw: -0.0849,
    l_hip_roll: -0.1194, l_hip_pitch: 0.3298, l_knee: 0.6027, l_ankle_pitch: 0.3244, l_ankle_roll: 0.0236, r_hip_yaw: -0.0875, r_hip_roll: -0.1691, r_hip_pitch: 0.4987, r_knee: 0.7788, r_ankle_pitch: 0.332,
    r_ankle_roll: 0.0733}
- beat: 15.375
  pose: {head_pan: 0.0489, head_tilt: -0.03, l_shoulder_pitch: 1.7047, l_shoulder_roll: 0.7117, l_elbow: 0.6899, r_shoulder_pitch: 0.9784, r_shoulder_roll: -0.6983, r_elbow: 1.3763, l_hip_yaw: -0.0711,
    l_hip_roll: -0.1356, l_hip_pitch: 0.3185, l_knee: 0.5965, l_ankle_pitch: 0.326, l_ankle_roll: 0.028, r_hip_yaw: -0.0735, r_hip_roll: -0.1858, r_hip_pitch: 0.5025, r_knee: 0.7923, r_ankle_pitch: 0.3384,
    r_ankle_roll: 0.0783}
- beat: 15.5
  pose: {head_pan: 0.0276, head_tilt: -0.0375, l_shoulder_pitch: 1.8557, l_shoulder_roll: 0.7762, l_elbow: 0.5619, r_shoulder_pitch: 0.872, r_shoulder_roll: -0.6192, r_elbow: 1.3752, l_hip_yaw: -0.0437,
    l_hip_roll: -0.1588, l_hip_pitch: 0.2977, l_knee: 0.5883, l_ankle_pitch: 0.3319, l_ankle_roll: 0.034, r_hip_yaw: -0.0459, r_hip_roll: -0.2101, r_hip_pitch: 0.5059, r_knee: 0.8132, r_ankle_pitch: 0.349,
    r_ankle_roll: 0.0853}
- beat: 15.625
  pose: {head_pan: 0.0015, head_tilt: -0.0298, l_shoulder_pitch: 2.0062, l_shoulder_roll: 0.8684, l_elbow: 0.4955, r_shoulder_pitch: 0.7284, r_shoulder_roll: -0.5026, r_elbow: 1.3081, l_hip_yaw: -0.0129,
    l_hip_roll: -0.1839, l_hip_pitch: 0.2781, l_knee: 0.5783, l_ankle_pitch: 0.3376, l_ankle_roll: 0.0398, r_hip_yaw: -0.0149, r_hip_roll: -0.2366, r_hip_pitch: 0.5139, r_knee: 0.8358, r_ankle_pitch: 0.3598,
    r_ankle_roll: 0.0925}
- beat: 15.75
  pose: {head_pan: -0.0137, head_tilt: -0.0192, l_shoulder_pitch: 2.1512, l_shoulder_roll: 0.9507, l_elbow: 0.5337, r_shoulder_pitch: 0.5782, r_shoulder_roll: -0.3846, r_elbow: 1.1815, l_hip_yaw: -0.002,
    l_hip_roll: -0.1941, l_hip_pitch: 0.2718, l_knee: 0.5717, l_ankle_pitch: 0.34, l_ankle_roll: 0.0407, r_hip_yaw: -0.0042, r_hip_roll: -0.2474, r_hip_pitch: 0.5206, r_knee: 0.8468, r_ankle_pitch: 0.3668,
    r_ankle_roll: 0.0941}
- beat: 15.875
  pose: {head_pan: 0.0047, head_tilt: -0.0164, l_shoulder_pitch: 2.2733, l_shoulder_roll: 0.9914, l_elbow: 0.6467, r_shoulder_pitch: 0.433, r_shoulder_roll: -0.3284, r_elbow: 1.0398, l_hip_yaw: -0.0262,
    l_hip_roll: -0.1861, l_hip_pitch: 0.277, l_knee: 0.5713, l_ankle_pitch: 0.3393, l_ankle_roll: 0.0369, r_hip_yaw: -0.0287, r_hip_roll: -0.2391, r_hip_pitch: 0.5159, r_knee: 0.8441, r_ankle_pitch: 0.3737,
    r_ankle_roll: 0.09}
- beat: 16
  pose: {head_pan: 0.0395, head_tilt: -0.0201, l_shoulder_pitch: 2.358, l_shoulder_roll: 1.003, l_elbow: 0.7611, r_shoulder_pitch: 0.3134, r_shoulder_roll: -0.3398, r_elbow: 0.9205, l_hip_yaw: -0.0649,
    l_hip_roll: -0.1741, l_hip_pitch: 0.2834, l_knee: 0.5738, l_ankle_pitch: 0.3382, l_ankle_roll: 0.0331, r_hip_yaw: -0.0675, r_hip_roll: -0.2269, r_hip_pitch: 0.5036, r_knee: 0.8376, r_ankle_pitch: 0.3823,
    r_ankle_roll: 0.086}
