# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_065_068
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 65-68
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0084, head_tilt: -0.2909, l_shoulder_pitch: 0.024, l_shoulder_roll: 0.2318, l_elbow: 2.1526, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.2212, r_elbow: 2.0982, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0494, l_hip_pitch: 0.069, l_knee: 0.659, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0592, r_hip_yaw: -0.0105, r_hip_roll: -0.0784, r_hip_pitch: 0.4357, r_knee: 0.7712, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0687}
- beat: 0.125
  pose: {head_pan: 0.0084, head_tilt: -0.2914, l_shoulder_pitch: 0.0232, l_shoulder_roll: 0.2331, l_elbow: 2.1553, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.2216, r_elbow: 2.1, l_hip_yaw: -0.0161,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0684, l_knee: 0.6588, l_ankle_pitch: 0.5437, l_ankle_roll: -0.0592, r_hip_yaw: -0.0101, r_hip_roll: -0.0784, r_hip_pitch: 0.4355, r_knee: 0.7716, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0688}
- beat: 0.25
  pose: {head_pan: 0.0084, head_tilt: -0.2917, l_shoulder_pitch: 0.0224, l_shoulder_roll: 0.2341, l_elbow: 2.1578, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.222, r_elbow: 2.1022, l_hip_yaw: -0.0157,
    l_hip_roll: 0.0493, l_hip_pitch: 0.0679, l_knee: 0.6587, l_ankle_pitch: 0.5439, l_ankle_roll: -0.0591, r_hip_yaw: -0.0097, r_hip_roll: -0.0785, r_hip_pitch: 0.4354, r_knee: 0.7719, r_ankle_pitch: 0.2896,
    r_ankle_roll: 0.0688}
- beat: 0.375
  pose: {head_pan: 0.0085, head_tilt: -0.2918, l_shoulder_pitch: 0.0216, l_shoulder_roll: 0.2349, l_elbow: 2.1601, r_shoulder_pitch: -0.0383, r_shoulder_roll: -0.222, r_elbow: 2.1044, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0676, l_knee: 0.6585, l_ankle_pitch: 0.544, l_ankle_roll: -0.0591, r_hip_yaw: -0.0094, r_hip_roll: -0.0786, r_hip_pitch: 0.4354, r_knee: 0.7722, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0688}
- beat: 0.5
  pose: {head_pan: 0.0086, head_tilt: -0.2916, l_shoulder_pitch: 0.0203, l_shoulder_roll: 0.2356, l_elbow: 2.1621, r_shoulder_pitch: -0.0395, r_shoulder_roll: -0.2217, r_elbow: 2.1067, l_hip_yaw: -0.0152,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0674, l_knee: 0.6584, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0591, r_hip_yaw: -0.0092, r_hip_roll: -0.0787, r_hip_pitch: 0.4354, r_knee: 0.7723, r_ankle_pitch: 0.2899,
    r_ankle_roll: 0.0688}
- beat: 0.625
  pose: {head_pan: 0.0086, head_tilt: -0.2912, l_shoulder_pitch: 0.0185, l_shoulder_roll: 0.2367, l_elbow: 2.1637, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.2216, r_elbow: 2.1087, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0674, l_knee: 0.6583, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0591, r_hip_yaw: -0.0091, r_hip_roll: -0.0787, r_hip_pitch: 0.4355, r_knee: 0.7724, r_ankle_pitch: 0.29,
    r_ankle_roll: 0.0688}
- beat: 0.75
  pose: {head_pan: 0.0087, head_tilt: -0.2906, l_shoulder_pitch: 0.0166, l_shoulder_roll: 0.238, l_elbow: 2.1644, r_shoulder_pitch: -0.0401, r_shoulder_roll: -0.2219, r_elbow: 2.1105, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0673, l_knee: 0.6583, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0591, r_hip_yaw: -0.0091, r_hip_roll: -0.0787, r_hip_pitch: 0.4355, r_knee: 0.7725, r_ankle_pitch: 0.29,
    r_ankle_roll: 0.0688}
- beat: 0.875
  pose: {head_pan: 0.0088, head_tilt: -0.2898, l_shoulder_pitch: 0.0152, l_shoulder_roll: 0.2392, l_elbow: 2.1639, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.2226, r_elbow: 2.1119, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0671, l_knee: 0.6583, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0591, r_hip_yaw: -0.0091, r_hip_roll: -0.0787, r_hip_pitch: 0.4353, r_knee: 0.7726, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0688}
- beat: 1
  pose: {head_pan: 0.0089, head_tilt: -0.2892, l_shoulder_pitch: 0.0144, l_shoulder_roll: 0.2399, l_elbow: 2.1621, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.2235, r_elbow: 2.1119, l_hip_yaw: -0.015,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0666, l_knee: 0.6583, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0592, r_hip_yaw: -0.0089, r_hip_roll: -0.0786, r_hip_pitch: 0.435, r_knee: 0.7728, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.0688}
- beat: 1.125
  pose: {head_pan: 0.009, head_tilt: -0.2888, l_shoulder_pitch: 0.0141, l_shoulder_roll: 0.2404, l_elbow: 2.1577, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.2243, r_elbow: 2.1077, l_hip_yaw: -0.0148,
    l_hip_roll: 0.0493, l_hip_pitch: 0.0657, l_knee: 0.6584, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0592, r_hip_yaw: -0.0087, r_hip_roll: -0.0785, r_hip_pitch: 0.4343, r_knee: 0.7731, r_ankle_pitch: 0.2908,
    r_ankle_roll: 0.0687}
- beat: 1.25
  pose: {head_pan: 0.0091, head_tilt: -0.289, l_shoulder_pitch: 0.0143, l_shoulder_roll: 0.2413, l_elbow: 2.1471, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.2245, r_elbow: 2.0972, l_hip_yaw: -0.0147,
    l_hip_roll: 0.0495, l_hip_pitch: 0.0645, l_knee: 0.6586, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0593, r_hip_yaw: -0.0085, r_hip_roll: -0.0783, r_hip_pitch: 0.4333, r_knee: 0.7737, r_ankle_pitch: 0.2914,
    r_ankle_roll: 0.0687}
- beat: 1.375
  pose: {head_pan: 0.0092, head_tilt: -0.2892, l_shoulder_pitch: 0.015, l_shoulder_roll: 0.2426, l_elbow: 2.1274, r_shoulder_pitch: -0.0422, r_shoulder_roll: -0.2242, r_elbow: 2.0808, l_hip_yaw: -0.0149,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0632, l_knee: 0.6588, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0594, r_hip_yaw: -0.0085, r_hip_roll: -0.078, r_hip_pitch: 0.4321, r_knee: 0.7742, r_ankle_pitch: 0.292,
    r_ankle_roll: 0.0685}
- beat: 1.5
  pose: {head_pan: 0.0092, head_tilt: -0.2888, l_shoulder_pitch: 0.0155, l_shoulder_roll: 0.2433, l_elbow: 2.0992, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.2233, r_elbow: 2.0594, l_hip_yaw: -0.0152,
    l_hip_roll: 0.0501, l_hip_pitch: 0.0621, l_knee: 0.6591, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0596, r_hip_yaw: -0.0087, r_hip_roll: -0.0778, r_hip_pitch: 0.431, r_knee: 0.7746, r_ankle_pitch: 0.2925,
    r_ankle_roll: 0.0684}
- beat: 1.625
  pose: {head_pan: 0.009, head_tilt: -0.2874, l_shoulder_pitch: 0.015, l_shoulder_roll: 0.2425, l_elbow: 2.0664, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.2217, r_elbow: 2.0339, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0504, l_hip_pitch: 0.0615, l_knee: 0.6594, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0597, r_hip_yaw: -0.0088, r_hip_roll: -0.0774, r_hip_pitch: 0.4303, r_knee: 0.7747, r_ankle_pitch: 0.2927,
    r_ankle_roll: 0.0683}
- beat: 1.75
  pose: {head_pan: 0.0088, head_tilt: -0.285, l_shoulder_pitch: 0.013, l_shoulder_roll: 0.2404, l_elbow: 2.0335, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.2196, r_elbow: 2.006, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0613, l_knee: 0.6597, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0598, r_hip_yaw: -0.0087, r_hip_roll: -0.0771, r_hip_pitch: 0.4299, r_knee: 0.7746, r_ankle_pitch: 0.2925,
    r_ankle_roll: 0.0682}
- beat: 1.875
  pose: {head_pan: 0.0086, head_tilt: -0.2821, l_shoulder_pitch: 0.0096, l_shoulder_roll: 0.2383, l_elbow: 2.0022, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.2169, r_elbow: 1.9773, l_hip_yaw: -0.0152,
    l_hip_roll: 0.051, l_hip_pitch: 0.0613, l_knee: 0.66, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0599, r_hip_yaw: -0.0086, r_hip_roll: -0.0768, r_hip_pitch: 0.4298, r_knee: 0.7744, r_ankle_pitch: 0.2923,
    r_ankle_roll: 0.068}
- beat: 2
  pose: {head_pan: 0.0084, head_tilt: -0.2793, l_shoulder_pitch: 0.005, l_shoulder_roll: 0.2372, l_elbow: 1.9736, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.2134, r_elbow: 1.9494, l_hip_yaw: -0.015,
    l_hip_roll: 0.0514, l_hip_pitch: 0.0613, l_knee: 0.6602, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0601, r_hip_yaw: -0.0083, r_hip_roll: -0.0764, r_hip_pitch: 0.4297, r_knee: 0.7743, r_ankle_pitch: 0.2921,
    r_ankle_roll: 0.0679}
- beat: 2.125
  pose: {head_pan: 0.0081, head_tilt: -0.2768, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.2371, l_elbow: 1.95, r_shoulder_pitch: -0.0453, r_shoulder_roll: -0.2088, r_elbow: 1.924, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0521, l_hip_pitch: 0.0611, l_knee: 0.6603, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0604, r_hip_yaw: -0.0075, r_hip_roll: -0.0758, r_hip_pitch: 0.4296, r_knee: 0.7741, r_ankle_pitch: 0.2919,
    r_ankle_roll: 0.0676}
- beat: 2.25
  pose: {head_pan: 0.0079, head_tilt: -0.2743, l_shoulder_pitch: -0.0078, l_shoulder_roll: 0.2375, l_elbow: 1.9305, r_shoulder_pitch: -0.0516, r_shoulder_roll: -0.2045, r_elbow: 1.9021, l_hip_yaw: -0.0126,
    l_hip_roll: 0.053, l_hip_pitch: 0.061, l_knee: 0.6604, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0608, r_hip_yaw: -0.0059, r_hip_roll: -0.0748, r_hip_pitch: 0.4299, r_knee: 0.7738, r_ankle_pitch: 0.2915,
    r_ankle_roll: 0.0672}
- beat: 2.375
  pose: {head_pan: 0.0077, head_tilt: -0.272, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.2379, l_elbow: 1.9108, r_shoulder_pitch: -0.0572, r_shoulder_roll: -0.2019, r_elbow: 1.8816, l_hip_yaw: -0.0108,
    l_hip_roll: 0.054, l_hip_pitch: 0.0611, l_knee: 0.6605, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0612, r_hip_yaw: -0.0042, r_hip_roll: -0.0738, r_hip_pitch: 0.4304, r_knee: 0.7733, r_ankle_pitch: 0.2909,
    r_ankle_roll: 0.0668}
- beat: 2.5
  pose: {head_pan: 0.0075, head_tilt: -0.2698, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.2378, l_elbow: 1.886, r_shoulder_pitch: -0.0597, r_shoulder_roll: -0.2007, r_elbow: 1.8579, l_hip_yaw: -0.0097,
    l_hip_roll: 0.0549, l_hip_pitch: 0.0615, l_knee: 0.6607, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0615, r_hip_yaw: -0.0031, r_hip_roll: -0.0729, r_hip_pitch: 0.4308, r_knee: 0.7727, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0664}
- beat: 2.625
  pose: {head_pan: 0.0071, head_tilt: -0.2675, l_shoulder_pitch: -0.0205, l_shoulder_roll: 0.236, l_elbow: 1.8525, r_shoulder_pitch: -0.0603, r_shoulder_roll: -0.2001, r_elbow: 1.8255, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0554, l_hip_pitch: 0.0623, l_knee: 0.661, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0617, r_hip_yaw: -0.0032, r_hip_roll: -0.0723, r_hip_pitch: 0.4311, r_knee: 0.7719, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0663}
- beat: 2.75
  pose: {head_pan: 0.0069, head_tilt: -0.2647, l_shoulder_pitch: -0.0184, l_shoulder_roll: 0.2309, l_elbow: 1.8094, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.2004, r_elbow: 1.786, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0556, l_hip_pitch: 0.0634, l_knee: 0.6613, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0617, r_hip_yaw: -0.0038, r_hip_roll: -0.0722, r_hip_pitch: 0.4315, r_knee: 0.7712, r_ankle_pitch: 0.2889,
    r_ankle_roll: 0.0663}
- beat: 2.875
  pose: {head_pan: 0.0067, head_tilt: -0.2614, l_shoulder_pitch: -0.0122, l_shoulder_roll: 0.2217, l_elbow: 1.7557, r_shoulder_pitch: -0.0733, r_shoulder_roll: -0.2031, r_elbow: 1.7444, l_hip_yaw: -0.0109,
    l_hip_roll: 0.0555, l_hip_pitch: 0.0644, l_knee: 0.6616, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0615, r_hip_yaw: -0.0045, r_hip_roll: -0.0723, r_hip_pitch: 0.4318, r_knee: 0.7706, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0665}
- beat: 3
  pose: {head_pan: 0.0068, head_tilt: -0.2575, l_shoulder_pitch: -0.0032, l_shoulder_roll: 0.2088, l_elbow: 1.6892, r_shoulder_pitch: -0.087, r_shoulder_roll: -0.208, r_elbow: 1.6983, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0551, l_hip_pitch: 0.0653, l_knee: 0.6617, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0611, r_hip_yaw: -0.0052, r_hip_roll: -0.0727, r_hip_pitch: 0.4321, r_knee: 0.77, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0668}
- beat: 3.125
  pose: {head_pan: 0.0071, head_tilt: -0.2526, l_shoulder_pitch: 0.0071, l_shoulder_roll: 0.1939, l_elbow: 1.6092, r_shoulder_pitch: -0.1024, r_shoulder_roll: -0.2139, r_elbow: 1.6373, l_hip_yaw: -0.0127,
    l_hip_roll: 0.0545, l_hip_pitch: 0.0665, l_knee: 0.6618, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0606, r_hip_yaw: -0.0064, r_hip_roll: -0.0733, r_hip_pitch: 0.4325, r_knee: 0.7693, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0673}
- beat: 3.25
  pose: {head_pan: 0.0077, head_tilt: -0.2459, l_shoulder_pitch: 0.0169, l_shoulder_roll: 0.1782, l_elbow: 1.5234, r_shoulder_pitch: -0.1217, r_shoulder_roll: -0.2209, r_elbow: 1.5657, l_hip_yaw: -0.0138,
    l_hip_roll: 0.0534, l_hip_pitch: 0.0681, l_knee: 0.6617, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0599, r_hip_yaw: -0.0076, r_hip_roll: -0.0743, r_hip_pitch: 0.4334, r_knee: 0.7687, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.068}
- beat: 3.375
  pose: {head_pan: 0.0086, head_tilt: -0.2379, l_shoulder_pitch: 0.0227, l_shoulder_roll: 0.1616, l_elbow: 1.4435, r_shoulder_pitch: -0.1504, r_shoulder_roll: -0.2326, r_elbow: 1.5051, l_hip_yaw: -0.0145,
    l_hip_roll: 0.0518, l_hip_pitch: 0.0695, l_knee: 0.661, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0589, r_hip_yaw: -0.0085, r_hip_roll: -0.076, r_hip_pitch: 0.4346, r_knee: 0.7684, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.069}
- beat: 3.5
  pose: {head_pan: 0.0098, head_tilt: -0.2292, l_shoulder_pitch: 0.0221, l_shoulder_roll: 0.1451, l_elbow: 1.3792, r_shoulder_pitch: -0.1893, r_shoulder_roll: -0.2513, r_elbow: 1.4713, l_hip_yaw: -0.0145,
    l_hip_roll: 0.0496, l_hip_pitch: 0.0703, l_knee: 0.6599, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0576, r_hip_yaw: -0.0087, r_hip_roll: -0.0782, r_hip_pitch: 0.436, r_knee: 0.7688, r_ankle_pitch: 0.2877,
    r_ankle_roll: 0.0703}
- beat: 3.625
  pose: {head_pan: 0.0112, head_tilt: -0.2206, l_shoulder_pitch: 0.0179, l_shoulder_roll: 0.1295, l_elbow: 1.3325, r_shoulder_pitch: -0.2294, r_shoulder_roll: -0.2734, r_elbow: 1.4568, l_hip_yaw: -0.0137,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0708, l_knee: 0.6585, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0562, r_hip_yaw: -0.0081, r_hip_roll: -0.0807, r_hip_pitch: 0.4376, r_knee: 0.7693, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0717}
- beat: 3.75
  pose: {head_pan: 0.0127, head_tilt: -0.2119, l_shoulder_pitch: 0.0161, l_shoulder_roll: 0.1144, l_elbow: 1.2923, r_shoulder_pitch: -0.2597, r_shoulder_roll: -0.2934, r_elbow: 1.438, l_hip_yaw: -0.0118,
    l_hip_roll: 0.0447, l_hip_pitch: 0.0717, l_knee: 0.6572, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0548, r_hip_yaw: -0.0065, r_hip_roll: -0.0831, r_hip_pitch: 0.4399, r_knee: 0.7695, r_ankle_pitch: 0.2881,
    r_ankle_roll: 0.0731}
- beat: 3.875
  pose: {head_pan: 0.0143, head_tilt: -0.2033, l_shoulder_pitch: 0.0184, l_shoulder_roll: 0.0993, l_elbow: 1.2508, r_shoulder_pitch: -0.28, r_shoulder_roll: -0.3128, r_elbow: 1.4085, l_hip_yaw: -0.0084,
    l_hip_roll: 0.0424, l_hip_pitch: 0.0728, l_knee: 0.656, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0534, r_hip_yaw: -0.0033, r_hip_roll: -0.0854, r_hip_pitch: 0.4427, r_knee: 0.7695, r_ankle_pitch: 0.2873,
    r_ankle_roll: 0.0745}
- beat: 4
  pose: {head_pan: 0.0159, head_tilt: -0.1947, l_shoulder_pitch: 0.0267, l_shoulder_roll: 0.0864, l_elbow: 1.2075, r_shoulder_pitch: -0.2948, r_shoulder_roll: -0.3356, r_elbow: 1.3743, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0402, l_hip_pitch: 0.0738, l_knee: 0.6549, l_ankle_pitch: 0.5436, l_ankle_roll: -0.052, r_hip_yaw: 0.0015, r_hip_roll: -0.0876, r_hip_pitch: 0.4459, r_knee: 0.7693, r_ankle_pitch: 0.2858,
    r_ankle_roll: 0.0759}
- beat: 4.125
  pose: {head_pan: 0.0173, head_tilt: -0.1859, l_shoulder_pitch: 0.0514, l_shoulder_roll: 0.0797, l_elbow: 1.1644, r_shoulder_pitch: -0.307, r_shoulder_roll: -0.3627, r_elbow: 1.3403, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0386, l_hip_pitch: 0.0757, l_knee: 0.6542, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0509, r_hip_yaw: 0.0078, r_hip_roll: -0.0893, r_hip_pitch: 0.4499, r_knee: 0.7682, r_ankle_pitch: 0.283,
    r_ankle_roll: 0.077}
- beat: 4.25
  pose: {head_pan: 0.0184, head_tilt: -0.1768, l_shoulder_pitch: 0.0964, l_shoulder_roll: 0.0763, l_elbow: 1.1218, r_shoulder_pitch: -0.3168, r_shoulder_roll: -0.3905, r_elbow: 1.3052, l_hip_yaw: 0.0106,
    l_hip_roll: 0.0376, l_hip_pitch: 0.0793, l_knee: 0.6542, l_ankle_pitch: 0.5426, l_ankle_roll: -0.05, r_hip_yaw: 0.0147, r_hip_roll: -0.0903, r_hip_pitch: 0.4548, r_knee: 0.7657, r_ankle_pitch: 0.2785,
    r_ankle_roll: 0.078}
- beat: 4.375
  pose: {head_pan: 0.0196, head_tilt: -0.1683, l_shoulder_pitch: 0.1487, l_shoulder_roll: 0.0683, l_elbow: 1.0794, r_shoulder_pitch: -0.3252, r_shoulder_roll: -0.4169, r_elbow: 1.2711, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0366, l_hip_pitch: 0.0835, l_knee: 0.6543, l_ankle_pitch: 0.5418, l_ankle_roll: -0.049, r_hip_yaw: 0.0221, r_hip_roll: -0.0913, r_hip_pitch: 0.4601, r_knee: 0.7627, r_ankle_pitch: 0.2734,
    r_ankle_roll: 0.0789}
- beat: 4.5
  pose: {head_pan: 0.0207, head_tilt: -0.1607, l_shoulder_pitch: 0.1902, l_shoulder_roll: 0.0521, l_elbow: 1.0376, r_shoulder_pitch: -0.3345, r_shoulder_roll: -0.4425, r_elbow: 1.2439, l_hip_yaw: 0.0259,
    l_hip_roll: 0.0352, l_hip_pitch: 0.0865, l_knee: 0.6543, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0478, r_hip_yaw: 0.0293, r_hip_roll: -0.0927, r_hip_pitch: 0.4646, r_knee: 0.7603, r_ankle_pitch: 0.2691,
    r_ankle_roll: 0.0802}
- beat: 4.625
  pose: {head_pan: 0.0217, head_tilt: -0.1541, l_shoulder_pitch: 0.2123, l_shoulder_roll: 0.0319, l_elbow: 0.9997, r_shoulder_pitch: -0.3456, r_shoulder_roll: -0.468, r_elbow: 1.2276, l_hip_yaw: 0.0324,
    l_hip_roll: 0.0335, l_hip_pitch: 0.088, l_knee: 0.654, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0464, r_hip_yaw: 0.0355, r_hip_roll: -0.0945, r_hip_pitch: 0.4679, r_knee: 0.759, r_ankle_pitch: 0.2664,
    r_ankle_roll: 0.0817}
- beat: 4.75
  pose: {head_pan: 0.0224, head_tilt: -0.1477, l_shoulder_pitch: 0.2243, l_shoulder_roll: 0.014, l_elbow: 0.9703, r_shoulder_pitch: -0.3587, r_shoulder_roll: -0.4939, r_elbow: 1.2195, l_hip_yaw: 0.0372,
    l_hip_roll: 0.0319, l_hip_pitch: 0.0892, l_knee: 0.6536, l_ankle_pitch: 0.5415, l_ankle_roll: -0.0451, r_hip_yaw: 0.0402, r_hip_roll: -0.0962, r_hip_pitch: 0.4705, r_knee: 0.758, r_ankle_pitch: 0.2645,
    r_ankle_roll: 0.0831}
- beat: 4.875
  pose: {head_pan: 0.023, head_tilt: -0.1413, l_shoulder_pitch: 0.234, l_shoulder_roll: -0.0012, l_elbow: 0.9498, r_shoulder_pitch: -0.3742, r_shoulder_roll: -0.5202, r_elbow: 1.2215, l_hip_yaw: 0.041,
    l_hip_roll: 0.0305, l_hip_pitch: 0.0907, l_knee: 0.6534, l_ankle_pitch: 0.5415, l_ankle_roll: -0.0439, r_hip_yaw: 0.0437, r_hip_roll: -0.0977, r_hip_pitch: 0.4728, r_knee: 0.7569, r_ankle_pitch: 0.2627,
    r_ankle_roll: 0.0843}
- beat: 5
  pose: {head_pan: 0.0235, head_tilt: -0.1353, l_shoulder_pitch: 0.2409, l_shoulder_roll: -0.0146, l_elbow: 0.9358, r_shoulder_pitch: -0.3922, r_shoulder_roll: -0.547, r_elbow: 1.2398, l_hip_yaw: 0.0442,
    l_hip_roll: 0.0294, l_hip_pitch: 0.0922, l_knee: 0.6532, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0429, r_hip_yaw: 0.0468, r_hip_roll: -0.0988, r_hip_pitch: 0.475, r_knee: 0.7557, r_ankle_pitch: 0.261,
    r_ankle_roll: 0.0853}
- beat: 5.125
  pose: {head_pan: 0.0241, head_tilt: -0.1307, l_shoulder_pitch: 0.2433, l_shoulder_roll: -0.0256, l_elbow: 0.9275, r_shoulder_pitch: -0.41, r_shoulder_roll: -0.5729, r_elbow: 1.2744, l_hip_yaw: 0.0469,
    l_hip_roll: 0.0283, l_hip_pitch: 0.0934, l_knee: 0.653, l_ankle_pitch: 0.5413, l_ankle_roll: -0.0421, r_hip_yaw: 0.0492, r_hip_roll: -0.0999, r_hip_pitch: 0.4767, r_knee: 0.7548, r_ankle_pitch: 0.2597,
    r_ankle_roll: 0.0861}
- beat: 5.25
  pose: {head_pan: 0.0248, head_tilt: -0.1275, l_shoulder_pitch: 0.2444, l_shoulder_roll: -0.0332, l_elbow: 0.9248, r_shoulder_pitch: -0.4246, r_shoulder_roll: -0.5954, r_elbow: 1.3119, l_hip_yaw: 0.0486,
    l_hip_roll: 0.0273, l_hip_pitch: 0.0941, l_knee: 0.6528, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0415, r_hip_yaw: 0.0508, r_hip_roll: -0.1009, r_hip_pitch: 0.4779, r_knee: 0.7543, r_ankle_pitch: 0.2588,
    r_ankle_roll: 0.0869}
- beat: 5.375
  pose: {head_pan: 0.0255, head_tilt: -0.125, l_shoulder_pitch: 0.249, l_shoulder_roll: -0.0387, l_elbow: 0.9248, r_shoulder_pitch: -0.4348, r_shoulder_roll: -0.6135, r_elbow: 1.3434, l_hip_yaw: 0.0493,
    l_hip_roll: 0.0263, l_hip_pitch: 0.095, l_knee: 0.6527, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0409, r_hip_yaw: 0.0515, r_hip_roll: -0.102, r_hip_pitch: 0.4788, r_knee: 0.754, r_ankle_pitch: 0.2581,
    r_ankle_roll: 0.0875}
- beat: 5.5
  pose: {head_pan: 0.0261, head_tilt: -0.1228, l_shoulder_pitch: 0.2586, l_shoulder_roll: -0.044, l_elbow: 0.9226, r_shoulder_pitch: -0.4404, r_shoulder_roll: -0.6274, r_elbow: 1.3674, l_hip_yaw: 0.0493,
    l_hip_roll: 0.0254, l_hip_pitch: 0.096, l_knee: 0.6528, l_ankle_pitch: 0.5403, l_ankle_roll: -0.0403, r_hip_yaw: 0.0514, r_hip_roll: -0.1029, r_hip_pitch: 0.4796, r_knee: 0.7535, r_ankle_pitch: 0.2574,
    r_ankle_roll: 0.088}
- beat: 5.625
  pose: {head_pan: 0.0266, head_tilt: -0.121, l_shoulder_pitch: 0.2713, l_shoulder_roll: -0.0492, l_elbow: 0.9159, r_shoulder_pitch: -0.4396, r_shoulder_roll: -0.6374, r_elbow: 1.3831, l_hip_yaw: 0.0487,
    l_hip_roll: 0.0246, l_hip_pitch: 0.097, l_knee: 0.653, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0398, r_hip_yaw: 0.0508, r_hip_roll: -0.1037, r_hip_pitch: 0.48, r_knee: 0.753, r_ankle_pitch: 0.2567,
    r_ankle_roll: 0.0885}
- beat: 5.75
  pose: {head_pan: 0.0269, head_tilt: -0.1199, l_shoulder_pitch: 0.2832, l_shoulder_roll: -0.0536, l_elbow: 0.9068, r_shoulder_pitch: -0.4319, r_shoulder_roll: -0.6446, r_elbow: 1.3901, l_hip_yaw: 0.0477,
    l_hip_roll: 0.0239, l_hip_pitch: 0.0977, l_knee: 0.6534, l_ankle_pitch: 0.5393, l_ankle_roll: -0.0394, r_hip_yaw: 0.0498, r_hip_roll: -0.1043, r_hip_pitch: 0.48, r_knee: 0.7526, r_ankle_pitch: 0.2562,
    r_ankle_roll: 0.0889}
- beat: 5.875
  pose: {head_pan: 0.0272, head_tilt: -0.1193, l_shoulder_pitch: 0.2925, l_shoulder_roll: -0.0569, l_elbow: 0.8975, r_shoulder_pitch: -0.4182, r_shoulder_roll: -0.65, r_elbow: 1.392, l_hip_yaw: 0.0462,
    l_hip_roll: 0.0234, l_hip_pitch: 0.0984, l_knee: 0.6539, l_ankle_pitch: 0.5388, l_ankle_roll: -0.0391, r_hip_yaw: 0.0483, r_hip_roll: -0.1048, r_hip_pitch: 0.4796, r_knee: 0.7522, r_ankle_pitch: 0.2558,
    r_ankle_roll: 0.0891}
- beat: 6
  pose: {head_pan: 0.0274, head_tilt: -0.1187, l_shoulder_pitch: 0.2981, l_shoulder_roll: -0.0598, l_elbow: 0.8898, r_shoulder_pitch: -0.4019, r_shoulder_roll: -0.6538, r_elbow: 1.3968, l_hip_yaw: 0.0437,
    l_hip_roll: 0.0233, l_hip_pitch: 0.0993, l_knee: 0.6545, l_ankle_pitch: 0.5383, l_ankle_roll: -0.0389, r_hip_yaw: 0.0459, r_hip_roll: -0.1049, r_hip_pitch: 0.4791, r_knee: 0.7516, r_ankle_pitch: 0.2555,
    r_ankle_roll: 0.0893}
- beat: 6.125
  pose: {head_pan: 0.0274, head_tilt: -0.1178, l_shoulder_pitch: 0.2992, l_shoulder_roll: -0.0629, l_elbow: 0.8863, r_shoulder_pitch: -0.3873, r_shoulder_roll: -0.6538, r_elbow: 1.4118, l_hip_yaw: 0.0405,
    l_hip_roll: 0.0236, l_hip_pitch: 0.1005, l_knee: 0.6552, l_ankle_pitch: 0.5377, l_ankle_roll: -0.039, r_hip_yaw: 0.0426, r_hip_roll: -0.1045, r_hip_pitch: 0.4784, r_knee: 0.7509, r_ankle_pitch: 0.2554,
    r_ankle_roll: 0.0891}
- beat: 6.25
  pose: {head_pan: 0.0274, head_tilt: -0.1165, l_shoulder_pitch: 0.2971, l_shoulder_roll: -0.0665, l_elbow: 0.8871, r_shoulder_pitch: -0.3751, r_shoulder_roll: -0.648, r_elbow: 1.4326, l_hip_yaw: 0.0368,
    l_hip_roll: 0.0243, l_hip_pitch: 0.1016, l_knee: 0.6559, l_ankle_pitch: 0.5372, l_ankle_roll: -0.0393, r_hip_yaw: 0.0391, r_hip_roll: -0.1037, r_hip_pitch: 0.4775, r_knee: 0.7502, r_ankle_pitch: 0.2554,
    r_ankle_roll: 0.0888}
- beat: 6.375
  pose: {head_pan: 0.0272, head_tilt: -0.115, l_shoulder_pitch: 0.2939, l_shoulder_roll: -0.071, l_elbow: 0.8895, r_shoulder_pitch: -0.3628, r_shoulder_roll: -0.6359, r_elbow: 1.4507, l_hip_yaw: 0.0333,
    l_hip_roll: 0.0252, l_hip_pitch: 0.1026, l_knee: 0.6566, l_ankle_pitch: 0.5367, l_ankle_roll: -0.0397, r_hip_yaw: 0.0355, r_hip_roll: -0.1027, r_hip_pitch: 0.4765, r_knee: 0.7495, r_ankle_pitch: 0.2556,
    r_ankle_roll: 0.0883}
- beat: 6.5
  pose: {head_pan: 0.0269, head_tilt: -0.1137, l_shoulder_pitch: 0.29, l_shoulder_roll: -0.0764, l_elbow: 0.8914, r_shoulder_pitch: -0.3497, r_shoulder_roll: -0.6191, r_elbow: 1.4634, l_hip_yaw: 0.0298,
    l_hip_roll: 0.0263, l_hip_pitch: 0.1036, l_knee: 0.6573, l_ankle_pitch: 0.5363, l_ankle_roll: -0.0402, r_hip_yaw: 0.0321, r_hip_roll: -0.1016, r_hip_pitch: 0.4755, r_knee: 0.7488, r_ankle_pitch: 0.2557,
    r_ankle_roll: 0.0877}
- beat: 6.625
  pose: {head_pan: 0.0264, head_tilt: -0.1124, l_shoulder_pitch: 0.2846, l_shoulder_roll: -0.0809, l_elbow: 0.8933, r_shoulder_pitch: -0.3391, r_shoulder_roll: -0.6001, r_elbow: 1.4735, l_hip_yaw: 0.0262,
    l_hip_roll: 0.0278, l_hip_pitch: 0.1046, l_knee: 0.6581, l_ankle_pitch: 0.536, l_ankle_roll: -0.0409, r_hip_yaw: 0.0285, r_hip_roll: -0.1, r_hip_pitch: 0.4745, r_knee: 0.7479, r_ankle_pitch: 0.2559,
    r_ankle_roll: 0.0869}
- beat: 6.75
  pose: {head_pan: 0.0256, head_tilt: -0.1115, l_shoulder_pitch: 0.2764, l_shoulder_roll: -0.0823, l_elbow: 0.8967, r_shoulder_pitch: -0.334, r_shoulder_roll: -0.5815, r_elbow: 1.4823, l_hip_yaw: 0.0225,
    l_hip_roll: 0.0297, l_hip_pitch: 0.1053, l_knee: 0.6589, l_ankle_pitch: 0.5359, l_ankle_roll: -0.0418, r_hip_yaw: 0.0248, r_hip_roll: -0.0981, r_hip_pitch: 0.4732, r_knee: 0.7472, r_ankle_pitch: 0.2563,
    r_ankle_roll: 0.086}
- beat: 6.875
  pose: {head_pan: 0.0247, head_tilt: -0.1111, l_shoulder_pitch: 0.2646, l_shoulder_roll: -0.0818, l_elbow: 0.9006, r_shoulder_pitch: -0.3346, r_shoulder_roll: -0.5649, r_elbow: 1.4892, l_hip_yaw: 0.0188,
    l_hip_roll: 0.0317, l_hip_pitch: 0.1057, l_knee: 0.6595, l_ankle_pitch: 0.536, l_ankle_roll: -0.0427, r_hip_yaw: 0.0211, r_hip_roll: -0.096, r_hip_pitch: 0.4716, r_knee: 0.7467, r_ankle_pitch: 0.2571,
    r_ankle_roll: 0.085}
- beat: 7
  pose: {head_pan: 0.0239, head_tilt: -0.111, l_shoulder_pitch: 0.25, l_shoulder_roll: -0.0815, l_elbow: 0.9035, r_shoulder_pitch: -0.3401, r_shoulder_roll: -0.5514, r_elbow: 1.4949, l_hip_yaw: 0.0154,
    l_hip_roll: 0.0336, l_hip_pitch: 0.1059, l_knee: 0.66, l_ankle_pitch: 0.5361, l_ankle_roll: -0.0436, r_hip_yaw: 0.0177, r_hip_roll: -0.094, r_hip_pitch: 0.4701, r_knee: 0.7462, r_ankle_pitch: 0.2581,
    r_ankle_roll: 0.0841}
- beat: 7.125
  pose: {head_pan: 0.0235, head_tilt: -0.1112, l_shoulder_pitch: 0.2363, l_shoulder_roll: -0.0822, l_elbow: 0.906, r_shoulder_pitch: -0.3497, r_shoulder_roll: -0.541, r_elbow: 1.501, l_hip_yaw: 0.0125,
    l_hip_roll: 0.0352, l_hip_pitch: 0.1061, l_knee: 0.6603, l_ankle_pitch: 0.5363, l_ankle_roll: -0.0443, r_hip_yaw: 0.0148, r_hip_roll: -0.0924, r_hip_pitch: 0.4689, r_knee: 0.7459, r_ankle_pitch: 0.259,
    r_ankle_roll: 0.0834}
- beat: 7.25
  pose: {head_pan: 0.0232, head_tilt: -0.1121, l_shoulder_pitch: 0.2268, l_shoulder_roll: -0.0827, l_elbow: 0.9093, r_shoulder_pitch: -0.3609, r_shoulder_roll: -0.5333, r_elbow: 1.506, l_hip_yaw: 0.01,
    l_hip_roll: 0.0366, l_hip_pitch: 0.1061, l_knee: 0.6607, l_ankle_pitch: 0.5366, l_ankle_roll: -0.0449, r_hip_yaw: 0.0123, r_hip_roll: -0.091, r_hip_pitch: 0.4677, r_knee: 0.7456, r_ankle_pitch: 0.2598,
    r_ankle_roll: 0.0828}
- beat: 7.375
  pose: {head_pan: 0.023, head_tilt: -0.1137, l_shoulder_pitch: 0.2209, l_shoulder_roll: -0.0824, l_elbow: 0.9121, r_shoulder_pitch: -0.3705, r_shoulder_roll: -0.5284, r_elbow: 1.5035, l_hip_yaw: 0.0077,
    l_hip_roll: 0.038, l_hip_pitch: 0.1056, l_knee: 0.6611, l_ankle_pitch: 0.537, l_ankle_roll: -0.0454, r_hip_yaw: 0.01, r_hip_roll: -0.0896, r_hip_pitch: 0.4661, r_knee: 0.7455, r_ankle_pitch: 0.2608,
    r_ankle_roll: 0.0822}
- beat: 7.5
  pose: {head_pan: 0.0225, head_tilt: -0.1155, l_shoulder_pitch: 0.2165, l_shoulder_roll: -0.0808, l_elbow: 0.9127, r_shoulder_pitch: -0.3745, r_shoulder_roll: -0.5256, r_elbow: 1.4838, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0395, l_hip_pitch: 0.1049, l_knee: 0.6618, l_ankle_pitch: 0.5376, l_ankle_roll: -0.0459, r_hip_yaw: 0.0077, r_hip_roll: -0.088, r_hip_pitch: 0.4642, r_knee: 0.7453, r_ankle_pitch: 0.2618,
    r_ankle_roll: 0.0817}
- beat: 7.625
  pose: {head_pan: 0.0218, head_tilt: -0.1168, l_shoulder_pitch: 0.2118, l_shoulder_roll: -0.0775, l_elbow: 0.9128, r_shoulder_pitch: -0.3687, r_shoulder_roll: -0.5192, r_elbow: 1.4366, l_hip_yaw: 0.0028,
    l_hip_roll: 0.0413, l_hip_pitch: 0.1044, l_knee: 0.6627, l_ankle_pitch: 0.5382, l_ankle_roll: -0.0465, r_hip_yaw: 0.0053, r_hip_roll: -0.0862, r_hip_pitch: 0.4622, r_knee: 0.7449, r_ankle_pitch: 0.2626,
    r_ankle_roll: 0.0811}
- beat: 7.75
  pose: {head_pan: 0.0213, head_tilt: -0.1176, l_shoulder_pitch: 0.2076, l_shoulder_roll: -0.0734, l_elbow: 0.915, r_shoulder_pitch: -0.3525, r_shoulder_roll: -0.5018, r_elbow: 1.3653, l_hip_yaw: 0.0003,
    l_hip_roll: 0.0434, l_hip_pitch: 0.1043, l_knee: 0.6636, l_ankle_pitch: 0.5386, l_ankle_roll: -0.0473, r_hip_yaw: 0.0029, r_hip_roll: -0.0841, r_hip_pitch: 0.4605, r_knee: 0.7443, r_ankle_pitch: 0.2631,
    r_ankle_roll: 0.0802}
- beat: 7.875
  pose: {head_pan: 0.021, head_tilt: -0.1181, l_shoulder_pitch: 0.2048, l_shoulder_roll: -0.0694, l_elbow: 0.9194, r_shoulder_pitch: -0.3289, r_shoulder_roll: -0.4719, r_elbow: 1.2823, l_hip_yaw: -0.0023,
    l_hip_roll: 0.0459, l_hip_pitch: 0.1043, l_knee: 0.6646, l_ankle_pitch: 0.539, l_ankle_roll: -0.0484, r_hip_yaw: 0.0004, r_hip_roll: -0.0816, r_hip_pitch: 0.4587, r_knee: 0.7436, r_ankle_pitch: 0.2635,
    r_ankle_roll: 0.0791}
- beat: 8
  pose: {head_pan: 0.0208, head_tilt: -0.1182, l_shoulder_pitch: 0.2024, l_shoulder_roll: -0.0656, l_elbow: 0.9246, r_shoulder_pitch: -0.3033, r_shoulder_roll: -0.4364, r_elbow: 1.2046, l_hip_yaw: -0.005,
    l_hip_roll: 0.0486, l_hip_pitch: 0.1042, l_knee: 0.6657, l_ankle_pitch: 0.5393, l_ankle_roll: -0.0498, r_hip_yaw: -0.0022, r_hip_roll: -0.0789, r_hip_pitch: 0.4569, r_knee: 0.7429, r_ankle_pitch: 0.2639,
    r_ankle_roll: 0.0778}
- beat: 8.125
  pose: {head_pan: 0.0206, head_tilt: -0.1179, l_shoulder_pitch: 0.1996, l_shoulder_roll: -0.0616, l_elbow: 0.9292, r_shoulder_pitch: -0.2826, r_shoulder_roll: -0.407, r_elbow: 1.1517, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0508, l_hip_pitch: 0.1042, l_knee: 0.6665, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0509, r_hip_yaw: -0.0043, r_hip_roll: -0.0767, r_hip_pitch: 0.4555, r_knee: 0.7424, r_ankle_pitch: 0.2642,
    r_ankle_roll: 0.0766}
- beat: 8.25
  pose: {head_pan: 0.0202, head_tilt: -0.1176, l_shoulder_pitch: 0.1979, l_shoulder_roll: -0.0562, l_elbow: 0.9317, r_shoulder_pitch: -0.2687, r_shoulder_roll: -0.3906, r_elbow: 1.1277, l_hip_yaw: -0.0082,
    l_hip_roll: 0.0522, l_hip_pitch: 0.1042, l_knee: 0.6669, l_ankle_pitch: 0.5396, l_ankle_roll: -0.0517, r_hip_yaw: -0.0053, r_hip_roll: -0.0752, r_hip_pitch: 0.4548, r_knee: 0.7422, r_ankle_pitch: 0.2643,
    r_ankle_roll: 0.0758}
- beat: 8.375
  pose: {head_pan: 0.0195, head_tilt: -0.1175, l_shoulder_pitch: 0.2, l_shoulder_roll: -0.0485, l_elbow: 0.93, r_shoulder_pitch: -0.2591, r_shoulder_roll: -0.3866, r_elbow: 1.1226, l_hip_yaw: -0.0083, l_hip_roll: 0.0533,
    l_hip_pitch: 0.1041, l_knee: 0.6674, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0523, r_hip_yaw: -0.0053, r_hip_roll: -0.0742, r_hip_pitch: 0.4543, r_knee: 0.7419, r_ankle_pitch: 0.2641, r_ankle_roll: 0.0752}
- beat: 8.5
  pose: {head_pan: 0.0185, head_tilt: -0.1174, l_shoulder_pitch: 0.2058, l_shoulder_roll: -0.0379, l_elbow: 0.9231, r_shoulder_pitch: -0.2492, r_shoulder_roll: -0.3932, r_elbow: 1.1274, l_hip_yaw: -0.0078,
    l_hip_roll: 0.0543, l_hip_pitch: 0.1039, l_knee: 0.668, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0527, r_hip_yaw: -0.0048, r_hip_roll: -0.0732, r_hip_pitch: 0.4538, r_knee: 0.7416, r_ankle_pitch: 0.2637,
    r_ankle_roll: 0.0748}
- beat: 8.625
  pose: {head_pan: 0.0175, head_tilt: -0.117, l_shoulder_pitch: 0.2118, l_shoulder_roll: -0.0249, l_elbow: 0.9137, r_shoulder_pitch: -0.2297, r_shoulder_roll: -0.4103, r_elbow: 1.1343, l_hip_yaw: -0.0068,
    l_hip_roll: 0.055, l_hip_pitch: 0.1037, l_knee: 0.6688, l_ankle_pitch: 0.5403, l_ankle_roll: -0.053, r_hip_yaw: -0.0036, r_hip_roll: -0.0725, r_hip_pitch: 0.4534, r_knee: 0.741, r_ankle_pitch: 0.2628,
    r_ankle_roll: 0.0746}
- beat: 8.75
  pose: {head_pan: 0.0173, head_tilt: -0.1161, l_shoulder_pitch: 0.2112, l_shoulder_roll: -0.0098, l_elbow: 0.9059, r_shoulder_pitch: -0.1891, r_shoulder_roll: -0.4322, r_elbow: 1.1247, l_hip_yaw: -0.0045,
    l_hip_roll: 0.0554, l_hip_pitch: 0.1038, l_knee: 0.6697, l_ankle_pitch: 0.5405, l_ankle_roll: -0.053, r_hip_yaw: -0.0013, r_hip_roll: -0.0721, r_hip_pitch: 0.4536, r_knee: 0.7403, r_ankle_pitch: 0.2614,
    r_ankle_roll: 0.0745}
- beat: 8.875
  pose: {head_pan: 0.0173, head_tilt: -0.1149, l_shoulder_pitch: 0.2017, l_shoulder_roll: 0.0082, l_elbow: 0.8955, r_shoulder_pitch: -0.1224, r_shoulder_roll: -0.4471, r_elbow: 1.0749, l_hip_yaw: -0.0007,
    l_hip_roll: 0.0561, l_hip_pitch: 0.1037, l_knee: 0.6706, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0532, r_hip_yaw: 0.0026, r_hip_roll: -0.0714, r_hip_pitch: 0.4541, r_knee: 0.7396, r_ankle_pitch: 0.2595,
    r_ankle_roll: 0.0743}
- beat: 9
  pose: {head_pan: 0.0173, head_tilt: -0.1137, l_shoulder_pitch: 0.1861, l_shoulder_roll: 0.0283, l_elbow: 0.8688, r_shoulder_pitch: -0.0368, r_shoulder_roll: -0.4433, r_elbow: 0.9785, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0576, l_hip_pitch: 0.1026, l_knee: 0.6714, l_ankle_pitch: 0.5416, l_ankle_roll: -0.054, r_hip_yaw: 0.0076, r_hip_roll: -0.0699, r_hip_pitch: 0.4542, r_knee: 0.7393, r_ankle_pitch: 0.2579,
    r_ankle_roll: 0.0736}
- beat: 9.125
  pose: {head_pan: 0.0169, head_tilt: -0.1122, l_shoulder_pitch: 0.1682, l_shoulder_roll: 0.0459, l_elbow: 0.8083, r_shoulder_pitch: 0.0464, r_shoulder_roll: -0.4162, r_elbow: 0.8519, l_hip_yaw: 0.0079,
    l_hip_roll: 0.0597, l_hip_pitch: 0.1004, l_knee: 0.6718, l_ankle_pitch: 0.5427, l_ankle_roll: -0.0553, r_hip_yaw: 0.0116, r_hip_roll: -0.0678, r_hip_pitch: 0.4535, r_knee: 0.7398, r_ankle_pitch: 0.2575,
    r_ankle_roll: 0.0723}
- beat: 9.25
  pose: {head_pan: 0.016, head_tilt: -0.111, l_shoulder_pitch: 0.1471, l_shoulder_roll: 0.0568, l_elbow: 0.7171, r_shoulder_pitch: 0.1066, r_shoulder_roll: -0.3772, r_elbow: 0.7185, l_hip_yaw: 0.0078, l_hip_roll: 0.0619,
    l_hip_pitch: 0.0975, l_knee: 0.6717, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0567, r_hip_yaw: 0.0116, r_hip_roll: -0.0657, r_hip_pitch: 0.4515, r_knee: 0.7413, r_ankle_pitch: 0.2594, r_ankle_roll: 0.0709}
- beat: 9.375
  pose: {head_pan: 0.0141, head_tilt: -0.1103, l_shoulder_pitch: 0.1225, l_shoulder_roll: 0.0633, l_elbow: 0.61, r_shoulder_pitch: 0.1396, r_shoulder_roll: -0.3387, r_elbow: 0.5908, l_hip_yaw: 0.0031, l_hip_roll: 0.0643,
    l_hip_pitch: 0.0943, l_knee: 0.6713, l_ankle_pitch: 0.545, l_ankle_roll: -0.0583, r_hip_yaw: 0.0072, r_hip_roll: -0.0633, r_hip_pitch: 0.4478, r_knee: 0.7432, r_ankle_pitch: 0.2633, r_ankle_roll: 0.0694}
- beat: 9.5
  pose: {head_pan: 0.0113, head_tilt: -0.11, l_shoulder_pitch: 0.1006, l_shoulder_roll: 0.0706, l_elbow: 0.4989, r_shoulder_pitch: 0.148, r_shoulder_roll: -0.3076, r_elbow: 0.4887, l_hip_yaw: -0.0044, l_hip_roll: 0.0673,
    l_hip_pitch: 0.0911, l_knee: 0.6711, l_ankle_pitch: 0.5463, l_ankle_roll: -0.06, r_hip_yaw: -0.0001, r_hip_roll: -0.0603, r_hip_pitch: 0.443, r_knee: 0.7449, r_ankle_pitch: 0.2682, r_ankle_roll: 0.0677}
- beat: 9.625
  pose: {head_pan: 0.0089, head_tilt: -0.1103, l_shoulder_pitch: 0.0869, l_shoulder_roll: 0.0843, l_elbow: 0.3933, r_shoulder_pitch: 0.1312, r_shoulder_roll: -0.2854, r_elbow: 0.4439, l_hip_yaw: -0.0121,
    l_hip_roll: 0.0706, l_hip_pitch: 0.0877, l_knee: 0.6709, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0618, r_hip_yaw: -0.0076, r_hip_roll: -0.0571, r_hip_pitch: 0.438, r_knee: 0.7466, r_ankle_pitch: 0.2734,
    r_ankle_roll: 0.0659}
- beat: 9.75
  pose: {head_pan: 0.0082, head_tilt: -0.1115, l_shoulder_pitch: 0.075, l_shoulder_roll: 0.1075, l_elbow: 0.3072, r_shoulder_pitch: 0.0938, r_shoulder_roll: -0.2661, r_elbow: 0.4507, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0737, l_hip_pitch: 0.0834, l_knee: 0.6702, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0638, r_hip_yaw: -0.0136, r_hip_roll: -0.054, r_hip_pitch: 0.433, r_knee: 0.7491, r_ankle_pitch: 0.2788,
    r_ankle_roll: 0.064}
- beat: 9.875
  pose: {head_pan: 0.009, head_tilt: -0.1135, l_shoulder_pitch: 0.0555, l_shoulder_roll: 0.1405, l_elbow: 0.2509, r_shoulder_pitch: 0.0469, r_shoulder_roll: -0.2451, r_elbow: 0.4761, l_hip_yaw: -0.0228,
    l_hip_roll: 0.0775, l_hip_pitch: 0.0782, l_knee: 0.6693, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0663, r_hip_yaw: -0.0178, r_hip_roll: -0.0502, r_hip_pitch: 0.4282, r_knee: 0.7519, r_ankle_pitch: 0.2843,
    r_ankle_roll: 0.0616}
- beat: 10
  pose: {head_pan: 0.0105, head_tilt: -0.1165, l_shoulder_pitch: 0.0271, l_shoulder_roll: 0.1785, l_elbow: 0.22, r_shoulder_pitch: 0.0025, r_shoulder_roll: -0.2235, r_elbow: 0.4921, l_hip_yaw: -0.0251,
    l_hip_roll: 0.0827, l_hip_pitch: 0.073, l_knee: 0.6686, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0693, r_hip_yaw: -0.0199, r_hip_roll: -0.0451, r_hip_pitch: 0.4238, r_knee: 0.7542, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0586}
- beat: 10.125
  pose: {head_pan: 0.0119, head_tilt: -0.1206, l_shoulder_pitch: -0.0046, l_shoulder_roll: 0.2123, l_elbow: 0.1969, r_shoulder_pitch: -0.0314, r_shoulder_roll: -0.2068, r_elbow: 0.4829, l_hip_yaw: -0.0253,
    l_hip_roll: 0.0888, l_hip_pitch: 0.0681, l_knee: 0.6684, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0724, r_hip_yaw: -0.0198, r_hip_roll: -0.0391, r_hip_pitch: 0.4199, r_knee: 0.7555, r_ankle_pitch: 0.2929,
    r_ankle_roll: 0.0556}
- beat: 10.25
  pose: {head_pan: 0.0129, head_tilt: -0.1256, l_shoulder_pitch: -0.0346, l_shoulder_roll: 0.2371, l_elbow: 0.1721, r_shoulder_pitch: -0.0563, r_shoulder_roll: -0.1963, r_elbow: 0.4514, l_hip_yaw: -0.0244,
    l_hip_roll: 0.0948, l_hip_pitch: 0.0635, l_knee: 0.6685, l_ankle_pitch: 0.5608, l_ankle_roll: -0.0752, r_hip_yaw: -0.0188, r_hip_roll: -0.0332, r_hip_pitch: 0.4162, r_knee: 0.7563, r_ankle_pitch: 0.2961,
    r_ankle_roll: 0.0529}
- beat: 10.375
  pose: {head_pan: 0.0133, head_tilt: -0.131, l_shoulder_pitch: -0.0632, l_shoulder_roll: 0.2558, l_elbow: 0.1532, r_shoulder_pitch: -0.0752, r_shoulder_roll: -0.1886, r_elbow: 0.4056, l_hip_yaw: -0.0234,
    l_hip_roll: 0.1009, l_hip_pitch: 0.0593, l_knee: 0.6689, l_ankle_pitch: 0.564, l_ankle_roll: -0.0778, r_hip_yaw: -0.0176, r_hip_roll: -0.0272, r_hip_pitch: 0.4125, r_knee: 0.7565, r_ankle_pitch: 0.2987,
    r_ankle_roll: 0.0504}
- beat: 10.5
  pose: {head_pan: 0.0126, head_tilt: -0.1365, l_shoulder_pitch: -0.0914, l_shoulder_roll: 0.2701, l_elbow: 0.1476, r_shoulder_pitch: -0.0916, r_shoulder_roll: -0.1802, r_elbow: 0.3562, l_hip_yaw: -0.0215,
    l_hip_roll: 0.1077, l_hip_pitch: 0.0556, l_knee: 0.6697, l_ankle_pitch: 0.5674, l_ankle_roll: -0.0806, r_hip_yaw: -0.0155, r_hip_roll: -0.0205, r_hip_pitch: 0.4091, r_knee: 0.7561, r_ankle_pitch: 0.3006,
    r_ankle_roll: 0.0477}
- beat: 10.625
  pose: {head_pan: 0.0109, head_tilt: -0.142, l_shoulder_pitch: -0.1187, l_shoulder_roll: 0.2765, l_elbow: 0.154, r_shoulder_pitch: -0.1101, r_shoulder_roll: -0.1702, r_elbow: 0.3164, l_hip_yaw: -0.0171,
    l_hip_roll: 0.1148, l_hip_pitch: 0.0517, l_knee: 0.6705, l_ankle_pitch: 0.5711, l_ankle_roll: -0.0833, r_hip_yaw: -0.011, r_hip_roll: -0.0135, r_hip_pitch: 0.4064, r_knee: 0.7555, r_ankle_pitch: 0.3017,
    r_ankle_roll: 0.0451}
- beat: 10.75
  pose: {head_pan: 0.0092, head_tilt: -0.1469, l_shoulder_pitch: -0.1427, l_shoulder_roll: 0.2722, l_elbow: 0.1648, r_shoulder_pitch: -0.1299, r_shoulder_roll: -0.1615, r_elbow: 0.2899, l_hip_yaw: -0.0102,
    l_hip_roll: 0.1207, l_hip_pitch: 0.0476, l_knee: 0.6709, l_ankle_pitch: 0.5746, l_ankle_roll: -0.0855, r_hip_yaw: -0.0039, r_hip_roll: -0.0076, r_hip_pitch: 0.4047, r_knee: 0.7553, r_ankle_pitch: 0.3023,
    r_ankle_roll: 0.043}
- beat: 10.875
  pose: {head_pan: 0.0073, head_tilt: -0.1512, l_shoulder_pitch: -0.1601, l_shoulder_roll: 0.2599, l_elbow: 0.1758, r_shoulder_pitch: -0.1456, r_shoulder_roll: -0.1564, r_elbow: 0.2734, l_hip_yaw: -0.0021,
    l_hip_roll: 0.1254, l_hip_pitch: 0.044, l_knee: 0.6712, l_ankle_pitch: 0.5778, l_ankle_roll: -0.0871, r_hip_yaw: 0.0042, r_hip_roll: -0.0031, r_hip_pitch: 0.404, r_knee: 0.755, r_ankle_pitch: 0.3021,
    r_ankle_roll: 0.0416}
- beat: 11
  pose: {head_pan: 0.0053, head_tilt: -0.1551, l_shoulder_pitch: -0.1682, l_shoulder_roll: 0.2451, l_elbow: 0.1845, r_shoulder_pitch: -0.1558, r_shoulder_roll: -0.154, r_elbow: 0.2653, l_hip_yaw: 0.0054,
    l_hip_roll: 0.1295, l_hip_pitch: 0.0417, l_knee: 0.6717, l_ankle_pitch: 0.5802, l_ankle_roll: -0.0883, r_hip_yaw: 0.0118, r_hip_roll: 0.0009, r_hip_pitch: 0.4039, r_knee: 0.7542, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.0405}
- beat: 11.125
  pose: {head_pan: 0.0034, head_tilt: -0.1585, l_shoulder_pitch: -0.167, l_shoulder_roll: 0.2314, l_elbow: 0.1911, r_shoulder_pitch: -0.162, r_shoulder_roll: -0.1524, r_elbow: 0.2651, l_hip_yaw: 0.0114,
    l_hip_roll: 0.1331, l_hip_pitch: 0.0408, l_knee: 0.6727, l_ankle_pitch: 0.582, l_ankle_roll: -0.0893, r_hip_yaw: 0.0178, r_hip_roll: 0.0043, r_hip_pitch: 0.404, r_knee: 0.7528, r_ankle_pitch: 0.2994,
    r_ankle_roll: 0.0396}
- beat: 11.25
  pose: {head_pan: 0.0021, head_tilt: -0.1613, l_shoulder_pitch: -0.1601, l_shoulder_roll: 0.2181, l_elbow: 0.204, r_shoulder_pitch: -0.1637, r_shoulder_roll: -0.1507, r_elbow: 0.2689, l_hip_yaw: 0.0161,
    l_hip_roll: 0.1357, l_hip_pitch: 0.0409, l_knee: 0.6737, l_ankle_pitch: 0.583, l_ankle_roll: -0.09, r_hip_yaw: 0.0225, r_hip_roll: 0.0069, r_hip_pitch: 0.4047, r_knee: 0.7512, r_ankle_pitch: 0.2973,
    r_ankle_roll: 0.0389}
- beat: 11.375
  pose: {head_pan: 0.0011, head_tilt: -0.1633, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2031, l_elbow: 0.2267, r_shoulder_pitch: -0.1585, r_shoulder_roll: -0.1501, r_elbow: 0.2743, l_hip_yaw: 0.0209,
    l_hip_roll: 0.1375, l_hip_pitch: 0.0422, l_knee: 0.675, l_ankle_pitch: 0.5834, l_ankle_roll: -0.0904, r_hip_yaw: 0.0272, r_hip_roll: 0.0086, r_hip_pitch: 0.4061, r_knee: 0.7492, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0387}
- beat: 11.5
  pose: {head_pan: 0.0001, head_tilt: -0.1646, l_shoulder_pitch: -0.1172, l_shoulder_roll: 0.1848, l_elbow: 0.2494, r_shoulder_pitch: -0.147, r_shoulder_roll: -0.1514, r_elbow: 0.2828, l_hip_yaw: 0.0265,
    l_hip_roll: 0.1389, l_hip_pitch: 0.0451, l_knee: 0.6767, l_ankle_pitch: 0.5833, l_ankle_roll: -0.0904, r_hip_yaw: 0.0328, r_hip_roll: 0.0099, r_hip_pitch: 0.4086, r_knee: 0.7462, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0387}
- beat: 11.625
  pose: {head_pan: -0.0009, head_tilt: -0.1647, l_shoulder_pitch: -0.0741, l_shoulder_roll: 0.1641, l_elbow: 0.2584, r_shoulder_pitch: -0.1312, r_shoulder_roll: -0.1549, r_elbow: 0.2977, l_hip_yaw: 0.0335,
    l_hip_roll: 0.1397, l_hip_pitch: 0.0499, l_knee: 0.6786, l_ankle_pitch: 0.5824, l_ankle_roll: -0.0902, r_hip_yaw: 0.0395, r_hip_roll: 0.0106, r_hip_pitch: 0.4129, r_knee: 0.7422, r_ankle_pitch: 0.2835,
    r_ankle_roll: 0.039}
- beat: 11.75
  pose: {head_pan: -0.0012, head_tilt: -0.1636, l_shoulder_pitch: -0.028, l_shoulder_roll: 0.1461, l_elbow: 0.2593, r_shoulder_pitch: -0.1131, r_shoulder_roll: -0.1596, r_elbow: 0.3201, l_hip_yaw: 0.042,
    l_hip_roll: 0.1395, l_hip_pitch: 0.0558, l_knee: 0.6802, l_ankle_pitch: 0.581, l_ankle_roll: -0.0897, r_hip_yaw: 0.0476, r_hip_roll: 0.0103, r_hip_pitch: 0.4187, r_knee: 0.738, r_ankle_pitch: 0.2763,
    r_ankle_roll: 0.0396}
- beat: 11.875
  pose: {head_pan: -0.0004, head_tilt: -0.1617, l_shoulder_pitch: 0.0108, l_shoulder_roll: 0.1335, l_elbow: 0.2643, r_shoulder_pitch: -0.0949, r_shoulder_roll: -0.1643, r_elbow: 0.3489, l_hip_yaw: 0.052,
    l_hip_roll: 0.1384, l_hip_pitch: 0.0612, l_knee: 0.681, l_ankle_pitch: 0.5795, l_ankle_roll: -0.089, r_hip_yaw: 0.0572, r_hip_roll: 0.0091, r_hip_pitch: 0.4254, r_knee: 0.7346, r_ankle_pitch: 0.2693,
    r_ankle_roll: 0.0404}
- beat: 12
  pose: {head_pan: 0.0016, head_tilt: -0.1601, l_shoulder_pitch: 0.0391, l_shoulder_roll: 0.1258, l_elbow: 0.2746, r_shoulder_pitch: -0.078, r_shoulder_roll: -0.1681, r_elbow: 0.382, l_hip_yaw: 0.0644,
    l_hip_roll: 0.1369, l_hip_pitch: 0.0648, l_knee: 0.6809, l_ankle_pitch: 0.5785, l_ankle_roll: -0.0884, r_hip_yaw: 0.0692, r_hip_roll: 0.0073, r_hip_pitch: 0.4322, r_knee: 0.7324, r_ankle_pitch: 0.263,
    r_ankle_roll: 0.0413}
- beat: 12.125
  pose: {head_pan: 0.0045, head_tilt: -0.1588, l_shoulder_pitch: 0.0573, l_shoulder_roll: 0.1219, l_elbow: 0.2844, r_shoulder_pitch: -0.0636, r_shoulder_roll: -0.171, r_elbow: 0.4129, l_hip_yaw: 0.0788,
    l_hip_roll: 0.1353, l_hip_pitch: 0.0667, l_knee: 0.6801, l_ankle_pitch: 0.5781, l_ankle_roll: -0.0879, r_hip_yaw: 0.0834, r_hip_roll: 0.0053, r_hip_pitch: 0.4389, r_knee: 0.7313, r_ankle_pitch: 0.2574,
    r_ankle_roll: 0.0421}
- beat: 12.25
  pose: {head_pan: 0.0073, head_tilt: -0.1568, l_shoulder_pitch: 0.0688, l_shoulder_roll: 0.1221, l_elbow: 0.2965, r_shoulder_pitch: -0.0528, r_shoulder_roll: -0.173, r_elbow: 0.4358, l_hip_yaw: 0.0922,
    l_hip_roll: 0.1338, l_hip_pitch: 0.0687, l_knee: 0.6791, l_ankle_pitch: 0.5777, l_ankle_roll: -0.0876, r_hip_yaw: 0.0965, r_hip_roll: 0.0035, r_hip_pitch: 0.4455, r_knee: 0.7302, r_ankle_pitch: 0.2523,
    r_ankle_roll: 0.0428}
- beat: 12.375
  pose: {head_pan: 0.0088, head_tilt: -0.1536, l_shoulder_pitch: 0.0762, l_shoulder_roll: 0.1264, l_elbow: 0.3169, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.1742, r_elbow: 0.4525, l_hip_yaw: 0.1019,
    l_hip_roll: 0.1325, l_hip_pitch: 0.0721, l_knee: 0.6785, l_ankle_pitch: 0.5768, l_ankle_roll: -0.0873, r_hip_yaw: 0.1057, r_hip_roll: 0.0019, r_hip_pitch: 0.4515, r_knee: 0.7284, r_ankle_pitch: 0.2476,
    r_ankle_roll: 0.0434}
- beat: 12.5
  pose: {head_pan: 0.0088, head_tilt: -0.1506, l_shoulder_pitch: 0.0799, l_shoulder_roll: 0.134, l_elbow: 0.3432, r_shoulder_pitch: -0.0486, r_shoulder_roll: -0.1756, r_elbow: 0.4676, l_hip_yaw: 0.1072,
    l_hip_roll: 0.131, l_hip_pitch: 0.076, l_knee: 0.6779, l_ankle_pitch: 0.5754, l_ankle_roll: -0.087, r_hip_yaw: 0.1107, r_hip_roll: 0.0002, r_hip_pitch: 0.4565, r_knee: 0.7267, r_ankle_pitch: 0.244,
    r_ankle_roll: 0.0438}
- beat: 12.625
  pose: {head_pan: 0.0079, head_tilt: -0.1493, l_shoulder_pitch: 0.0777, l_shoulder_roll: 0.1446, l_elbow: 0.3657, r_shoulder_pitch: -0.0557, r_shoulder_roll: -0.1788, r_elbow: 0.4803, l_hip_yaw: 0.1092,
    l_hip_roll: 0.1283, l_hip_pitch: 0.0782, l_knee: 0.6766, l_ankle_pitch: 0.574, l_ankle_roll: -0.0863, r_hip_yaw: 0.1123, r_hip_roll: -0.0025, r_hip_pitch: 0.4598, r_knee: 0.7267, r_ankle_pitch: 0.2427,
    r_ankle_roll: 0.0445}
- beat: 12.75
  pose: {head_pan: 0.0068, head_tilt: -0.1487, l_shoulder_pitch: 0.0707, l_shoulder_roll: 0.1559, l_elbow: 0.3785, r_shoulder_pitch: -0.0675, r_shoulder_roll: -0.1836, r_elbow: 0.4847, l_hip_yaw: 0.1075,
    l_hip_roll: 0.1241, l_hip_pitch: 0.0781, l_knee: 0.6744, l_ankle_pitch: 0.5726, l_ankle_roll: -0.085, r_hip_yaw: 0.1106, r_hip_roll: -0.0065, r_hip_pitch: 0.4612, r_knee: 0.7289, r_ankle_pitch: 0.2442,
    r_ankle_roll: 0.0457}
- beat: 12.875
  pose: {head_pan: 0.005, head_tilt: -0.1459, l_shoulder_pitch: 0.0619, l_shoulder_roll: 0.1641, l_elbow: 0.3812, r_shoulder_pitch: -0.083, r_shoulder_roll: -0.1874, r_elbow: 0.4761, l_hip_yaw: 0.1004,
    l_hip_roll: 0.1189, l_hip_pitch: 0.0771, l_knee: 0.6718, l_ankle_pitch: 0.5708, l_ankle_roll: -0.0833, r_hip_yaw: 0.1035, r_hip_roll: -0.0114, r_hip_pitch: 0.4606, r_knee: 0.7324, r_ankle_pitch: 0.2481,
    r_ankle_roll: 0.0471}
- beat: 13
  pose: {head_pan: 0.0023, head_tilt: -0.141, l_shoulder_pitch: 0.0515, l_shoulder_roll: 0.1674, l_elbow: 0.3744, r_shoulder_pitch: -0.099, r_shoulder_roll: -0.1895, r_elbow: 0.453, l_hip_yaw: 0.088, l_hip_roll: 0.1136,
    l_hip_pitch: 0.075, l_knee: 0.6695, l_ankle_pitch: 0.5692, l_ankle_roll: -0.0813, r_hip_yaw: 0.0913, r_hip_roll: -0.0162, r_hip_pitch: 0.4573, r_knee: 0.7368, r_ankle_pitch: 0.2543, r_ankle_roll: 0.0485}
- beat: 13.125
  pose: {head_pan: -0.0006, head_tilt: -0.1376, l_shoulder_pitch: 0.0355, l_shoulder_roll: 0.1672, l_elbow: 0.3578, r_shoulder_pitch: -0.1116, r_shoulder_roll: -0.1899, r_elbow: 0.4163, l_hip_yaw: 0.0729,
    l_hip_roll: 0.1087, l_hip_pitch: 0.0693, l_knee: 0.6674, l_ankle_pitch: 0.5687, l_ankle_roll: -0.0795, r_hip_yaw: 0.0767, r_hip_roll: -0.0206, r_hip_pitch: 0.4506, r_knee: 0.7431, r_ankle_pitch: 0.2633,
    r_ankle_roll: 0.0499}
- beat: 13.25
  pose: {head_pan: -0.0026, head_tilt: -0.138, l_shoulder_pitch: 0.0132, l_shoulder_roll: 0.1665, l_elbow: 0.3328, r_shoulder_pitch: -0.1193, r_shoulder_roll: -0.1876, r_elbow: 0.3723, l_hip_yaw: 0.0591,
    l_hip_roll: 0.1039, l_hip_pitch: 0.0606, l_knee: 0.6649, l_ankle_pitch: 0.5692, l_ankle_roll: -0.0778, r_hip_yaw: 0.0636, r_hip_roll: -0.025, r_hip_pitch: 0.4423, r_knee: 0.7511, r_ankle_pitch: 0.2738,
    r_ankle_roll: 0.0512}
- beat: 13.375
  pose: {head_pan: -0.0037, head_tilt: -0.1406, l_shoulder_pitch: -0.0105, l_shoulder_roll: 0.1663, l_elbow: 0.3022, r_shoulder_pitch: -0.1228, r_shoulder_roll: -0.1827, r_elbow: 0.3285, l_hip_yaw: 0.0477,
    l_hip_roll: 0.099, l_hip_pitch: 0.0518, l_knee: 0.6623, l_ankle_pitch: 0.57, l_ankle_roll: -0.0761, r_hip_yaw: 0.0529, r_hip_roll: -0.0297, r_hip_pitch: 0.4349, r_knee: 0.759, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0527}
- beat: 13.5
  pose: {head_pan: -0.0043, head_tilt: -0.1432, l_shoulder_pitch: -0.0307, l_shoulder_roll: 0.1666, l_elbow: 0.2714, r_shoulder_pitch: -0.1234, r_shoulder_roll: -0.1787, r_elbow: 0.2927, l_hip_yaw: 0.0384,
    l_hip_roll: 0.0936, l_hip_pitch: 0.0446, l_knee: 0.6597, l_ankle_pitch: 0.5703, l_ankle_roll: -0.0743, r_hip_yaw: 0.0441, r_hip_roll: -0.0349, r_hip_pitch: 0.4293, r_knee: 0.7661, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.0543}
- beat: 13.625
  pose: {head_pan: -0.0047, head_tilt: -0.1452, l_shoulder_pitch: -0.0432, l_shoulder_roll: 0.1673, l_elbow: 0.2475, r_shoulder_pitch: -0.1243, r_shoulder_roll: -0.1803, r_elbow: 0.2733, l_hip_yaw: 0.0304,
    l_hip_roll: 0.0878, l_hip_pitch: 0.0382, l_knee: 0.6575, l_ankle_pitch: 0.5704, l_ankle_roll: -0.0723, r_hip_yaw: 0.0366, r_hip_roll: -0.0406, r_hip_pitch: 0.4243, r_knee: 0.7726, r_ankle_pitch: 0.2995,
    r_ankle_roll: 0.0562}
- beat: 13.75
  pose: {head_pan: -0.0049, head_tilt: -0.1468, l_shoulder_pitch: -0.0465, l_shoulder_roll: 0.1661, l_elbow: 0.2338, r_shoulder_pitch: -0.1256, r_shoulder_roll: -0.187, r_elbow: 0.2704, l_hip_yaw: 0.023,
    l_hip_roll: 0.0813, l_hip_pitch: 0.0324, l_knee: 0.6556, l_ankle_pitch: 0.5703, l_ankle_roll: -0.0698, r_hip_yaw: 0.0298, r_hip_roll: -0.047, r_hip_pitch: 0.4198, r_knee: 0.7788, r_ankle_pitch: 0.3061,
    r_ankle_roll: 0.0586}
- beat: 13.875
  pose: {head_pan: -0.0041, head_tilt: -0.1479, l_shoulder_pitch: -0.0402, l_shoulder_roll: 0.16, l_elbow: 0.2308, r_shoulder_pitch: -0.1238, r_shoulder_roll: -0.196, r_elbow: 0.2773, l_hip_yaw: 0.0152,
    l_hip_roll: 0.0732, l_hip_pitch: 0.0287, l_knee: 0.6539, l_ankle_pitch: 0.569, l_ankle_roll: -0.0667, r_hip_yaw: 0.0224, r_hip_roll: -0.055, r_hip_pitch: 0.4167, r_knee: 0.7841, r_ankle_pitch: 0.3113,
    r_ankle_roll: 0.0617}
- beat: 14
  pose: {head_pan: -0.0021, head_tilt: -0.1484, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1482, l_elbow: 0.2394, r_shoulder_pitch: -0.1164, r_shoulder_roll: -0.2049, r_elbow: 0.286, l_hip_yaw: 0.0059,
    l_hip_roll: 0.0636, l_hip_pitch: 0.028, l_knee: 0.6524, l_ankle_pitch: 0.5663, l_ankle_roll: -0.063, r_hip_yaw: 0.0133, r_hip_roll: -0.0645, r_hip_pitch: 0.4152, r_knee: 0.7883, r_ankle_pitch: 0.315,
    r_ankle_roll: 0.0654}
- beat: 14.125
  pose: {head_pan: 0.0004, head_tilt: -0.1488, l_shoulder_pitch: -0.0008, l_shoulder_roll: 0.1341, l_elbow: 0.2622, r_shoulder_pitch: -0.1043, r_shoulder_roll: -0.2121, r_elbow: 0.2913, l_hip_yaw: -0.005,
    l_hip_roll: 0.0538, l_hip_pitch: 0.0292, l_knee: 0.6514, l_ankle_pitch: 0.5628, l_ankle_roll: -0.0591, r_hip_yaw: 0.0026, r_hip_roll: -0.0743, r_hip_pitch: 0.4143, r_knee: 0.7913, r_ankle_pitch: 0.3176,
    r_ankle_roll: 0.0692}
- beat: 14.25
  pose: {head_pan: 0.0024, head_tilt: -0.1504, l_shoulder_pitch: 0.0256, l_shoulder_roll: 0.1224, l_elbow: 0.2992, r_shoulder_pitch: -0.0914, r_shoulder_roll: -0.2175, r_elbow: 0.2988, l_hip_yaw: -0.0149,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0299, l_knee: 0.6511, l_ankle_pitch: 0.5599, l_ankle_roll: -0.056, r_hip_yaw: -0.007, r_hip_roll: -0.0823, r_hip_pitch: 0.4125, r_knee: 0.7938, r_ankle_pitch: 0.3198,
    r_ankle_roll: 0.0724}
- beat: 14.375
  pose: {head_pan: 0.0036, head_tilt: -0.1541, l_shoulder_pitch: 0.0516, l_shoulder_roll: 0.1156, l_elbow: 0.3535, r_shoulder_pitch: -0.08, r_shoulder_roll: -0.2225, r_elbow: 0.3155, l_hip_yaw: -0.0222,
    l_hip_roll: 0.0398, l_hip_pitch: 0.0287, l_knee: 0.6514, l_ankle_pitch: 0.5582, l_ankle_roll: -0.0537, r_hip_yaw: -0.014, r_hip_roll: -0.0884, r_hip_pitch: 0.4097, r_knee: 0.7963, r_ankle_pitch: 0.3219,
    r_ankle_roll: 0.0747}
- beat: 14.5
  pose: {head_pan: 0.0048, head_tilt: -0.1599, l_shoulder_pitch: 0.0755, l_shoulder_roll: 0.116, l_elbow: 0.4342, r_shoulder_pitch: -0.0699, r_shoulder_roll: -0.227, r_elbow: 0.3393, l_hip_yaw: -0.0267,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0263, l_knee: 0.6517, l_ankle_pitch: 0.5572, l_ankle_roll: -0.052, r_hip_yaw: -0.0179, r_hip_roll: -0.0933, r_hip_pitch: 0.4069, r_knee: 0.7992, r_ankle_pitch: 0.3238,
    r_ankle_roll: 0.0765}
- beat: 14.625
  pose: {head_pan: 0.0063, head_tilt: -0.1672, l_shoulder_pitch: 0.0945, l_shoulder_roll: 0.1268, l_elbow: 0.5469, r_shoulder_pitch: -0.059, r_shoulder_roll: -0.2297, r_elbow: 0.3612, l_hip_yaw: -0.0276,
    l_hip_roll: 0.0309, l_hip_pitch: 0.0241, l_knee: 0.6516, l_ankle_pitch: 0.5562, l_ankle_roll: -0.0508, r_hip_yaw: -0.0184, r_hip_roll: -0.0974, r_hip_pitch: 0.4057, r_knee: 0.8019, r_ankle_pitch: 0.3245,
    r_ankle_roll: 0.0777}
- beat: 14.75
  pose: {head_pan: 0.0081, head_tilt: -0.1756, l_shoulder_pitch: 0.1107, l_shoulder_roll: 0.1434, l_elbow: 0.677, r_shoulder_pitch: -0.0445, r_shoulder_roll: -0.2299, r_elbow: 0.3753, l_hip_yaw: -0.0247,
    l_hip_roll: 0.0276, l_hip_pitch: 0.0227, l_knee: 0.6512, l_ankle_pitch: 0.5552, l_ankle_roll: -0.0501, r_hip_yaw: -0.0153, r_hip_roll: -0.1006, r_hip_pitch: 0.4067, r_knee: 0.8042, r_ankle_pitch: 0.3239,
    r_ankle_roll: 0.0785}
- beat: 14.875
  pose: {head_pan: 0.0097, head_tilt: -0.1854, l_shoulder_pitch: 0.1309, l_shoulder_roll: 0.1563, l_elbow: 0.8115, r_shoulder_pitch: -0.0251, r_shoulder_roll: -0.2286, r_elbow: 0.3804, l_hip_yaw: -0.0197,
    l_hip_roll: 0.0251, l_hip_pitch: 0.0218, l_knee: 0.6508, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0495, r_hip_yaw: -0.0101, r_hip_roll: -0.1032, r_hip_pitch: 0.4086, r_knee: 0.8058, r_ankle_pitch: 0.3223,
    r_ankle_roll: 0.0791}
- beat: 15
  pose: {head_pan: 0.0108, head_tilt: -0.1962, l_shoulder_pitch: 0.1592, l_shoulder_roll: 0.1617, l_elbow: 0.9466, r_shoulder_pitch: -0.0032, r_shoulder_roll: -0.2274, r_elbow: 0.3768, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0227, l_hip_pitch: 0.0215, l_knee: 0.6507, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0487, r_hip_yaw: -0.0053, r_hip_roll: -0.1056, r_hip_pitch: 0.4104, r_knee: 0.8068, r_ankle_pitch: 0.3204,
    r_ankle_roll: 0.0799}
- beat: 15.125
  pose: {head_pan: 0.0114, head_tilt: -0.2067, l_shoulder_pitch: 0.1931, l_shoulder_roll: 0.1645, l_elbow: 1.0819, r_shoulder_pitch: 0.0145, r_shoulder_roll: -0.2266, r_elbow: 0.3686, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0204, l_hip_pitch: 0.0215, l_knee: 0.6507, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0479, r_hip_yaw: -0.0016, r_hip_roll: -0.1079, r_hip_pitch: 0.412, r_knee: 0.8075, r_ankle_pitch: 0.3185,
    r_ankle_roll: 0.0808}
- beat: 15.25
  pose: {head_pan: 0.0113, head_tilt: -0.2151, l_shoulder_pitch: 0.2318, l_shoulder_roll: 0.1701, l_elbow: 1.2171, r_shoulder_pitch: 0.023, r_shoulder_roll: -0.2257, r_elbow: 0.363, l_hip_yaw: -0.0073,
    l_hip_roll: 0.0191, l_hip_pitch: 0.022, l_knee: 0.6507, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0474, r_hip_yaw: 0.0025, r_hip_roll: -0.1092, r_hip_pitch: 0.414, r_knee: 0.8075, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0813}
- beat: 15.375
  pose: {head_pan: 0.0111, head_tilt: -0.2211, l_shoulder_pitch: 0.283, l_shoulder_roll: 0.1754, l_elbow: 1.3523, r_shoulder_pitch: 0.0245, r_shoulder_roll: -0.2254, r_elbow: 0.3603, l_hip_yaw: -0.0028,
    l_hip_roll: 0.0185, l_hip_pitch: 0.0238, l_knee: 0.6506, l_ankle_pitch: 0.5513, l_ankle_roll: -0.0471, r_hip_yaw: 0.0069, r_hip_roll: -0.1098, r_hip_pitch: 0.417, r_knee: 0.8066, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0816}
- beat: 15.5
  pose: {head_pan: 0.0112, head_tilt: -0.2257, l_shoulder_pitch: 0.3493, l_shoulder_roll: 0.177, l_elbow: 1.4875, r_shoulder_pitch: 0.0242, r_shoulder_roll: -0.2265, r_elbow: 0.3545, l_hip_yaw: 0.0015,
    l_hip_roll: 0.0174, l_hip_pitch: 0.027, l_knee: 0.6504, l_ankle_pitch: 0.55, l_ankle_roll: -0.0465, r_hip_yaw: 0.011, r_hip_roll: -0.111, r_hip_pitch: 0.4211, r_knee: 0.8051, r_ankle_pitch: 0.3102,
    r_ankle_roll: 0.0822}
- beat: 15.625
  pose: {head_pan: 0.0122, head_tilt: -0.2309, l_shoulder_pitch: 0.4172, l_shoulder_roll: 0.1789, l_elbow: 1.6205, r_shoulder_pitch: 0.0242, r_shoulder_roll: -0.227, r_elbow: 0.339, l_hip_yaw: 0.0062, l_hip_roll: 0.0155,
    l_hip_pitch: 0.0303, l_knee: 0.6495, l_ankle_pitch: 0.5485, l_ankle_roll: -0.0456, r_hip_yaw: 0.0153, r_hip_roll: -0.1129, r_hip_pitch: 0.4259, r_knee: 0.804, r_ankle_pitch: 0.307, r_ankle_roll: 0.083}
- beat: 15.75
  pose: {head_pan: 0.0137, head_tilt: -0.238, l_shoulder_pitch: 0.4676, l_shoulder_roll: 0.19, l_elbow: 1.7422, r_shoulder_pitch: 0.0199, r_shoulder_roll: -0.2246, r_elbow: 0.3198, l_hip_yaw: 0.0121, l_hip_roll: 0.0139,
    l_hip_pitch: 0.0323, l_knee: 0.648, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0451, r_hip_yaw: 0.0209, r_hip_roll: -0.1145, r_hip_pitch: 0.4305, r_knee: 0.8039, r_ankle_pitch: 0.3049, r_ankle_roll: 0.0836}
- beat: 15.875
  pose: {head_pan: 0.0153, head_tilt: -0.2458, l_shoulder_pitch: 0.4978, l_shoulder_roll: 0.2113, l_elbow: 1.8386, r_shoulder_pitch: 0.0064, r_shoulder_roll: -0.2215, r_elbow: 0.3101, l_hip_yaw: 0.0194,
    l_hip_roll: 0.0136, l_hip_pitch: 0.0332, l_knee: 0.6464, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0452, r_hip_yaw: 0.0278, r_hip_roll: -0.1149, r_hip_pitch: 0.435, r_knee: 0.804, r_ankle_pitch: 0.3032,
    r_ankle_roll: 0.0836}
- beat: 16
  pose: {head_pan: 0.0169, head_tilt: -0.2522, l_shoulder_pitch: 0.5145, l_shoulder_roll: 0.2357, l_elbow: 1.9062, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.2212, r_elbow: 0.3189, l_hip_yaw: 0.0272,
    l_hip_roll: 0.0144, l_hip_pitch: 0.0347, l_knee: 0.6449, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0457, r_hip_yaw: 0.0353, r_hip_roll: -0.1143, r_hip_pitch: 0.4398, r_knee: 0.8034, r_ankle_pitch: 0.3009,
    r_ankle_roll: 0.0831}
