# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_053_056
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 53-56, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0127, head_tilt: -0.3052, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.3112, l_elbow: 2.0007, r_shoulder_pitch: -0.0845, r_shoulder_roll: -0.2476, r_elbow: 1.9534, l_hip_yaw: -0.015,
    l_hip_roll: 0.0594, l_hip_pitch: 0.0566, l_knee: 0.6615, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0633, r_hip_yaw: -0.0081, r_hip_roll: -0.0685, r_hip_pitch: 0.4244, r_knee: 0.7739, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0647}
- beat: 0.125
  pose: {head_pan: 0.0128, head_tilt: -0.3046, l_shoulder_pitch: -0.075, l_shoulder_roll: 0.3096, l_elbow: 1.9863, r_shoulder_pitch: -0.0859, r_shoulder_roll: -0.2469, r_elbow: 1.9341, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0594, l_hip_pitch: 0.0562, l_knee: 0.6614, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0633, r_hip_yaw: -0.0072, r_hip_roll: -0.0684, r_hip_pitch: 0.4245, r_knee: 0.774, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0647}
- beat: 0.25
  pose: {head_pan: 0.0125, head_tilt: -0.3032, l_shoulder_pitch: -0.083, l_shoulder_roll: 0.3066, l_elbow: 1.9566, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.2455, r_elbow: 1.8964, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0597, l_hip_pitch: 0.0561, l_knee: 0.6615, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0634, r_hip_yaw: -0.0064, r_hip_roll: -0.0681, r_hip_pitch: 0.4245, r_knee: 0.7739, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0646}
- beat: 0.375
  pose: {head_pan: 0.0116, head_tilt: -0.2996, l_shoulder_pitch: -0.0945, l_shoulder_roll: 0.3002, l_elbow: 1.8975, r_shoulder_pitch: -0.0921, r_shoulder_roll: -0.2452, r_elbow: 1.832, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0603, l_hip_pitch: 0.0567, l_knee: 0.6619, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0635, r_hip_yaw: -0.0065, r_hip_roll: -0.0675, r_hip_pitch: 0.4246, r_knee: 0.7732, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0645}
- beat: 0.5
  pose: {head_pan: 0.0104, head_tilt: -0.2937, l_shoulder_pitch: -0.1076, l_shoulder_roll: 0.2889, l_elbow: 1.8162, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.2488, r_elbow: 1.7676, l_hip_yaw: -0.0133,
    l_hip_roll: 0.061, l_hip_pitch: 0.0571, l_knee: 0.662, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0636, r_hip_yaw: -0.0065, r_hip_roll: -0.0668, r_hip_pitch: 0.4247, r_knee: 0.7726, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0644}
- beat: 0.625
  pose: {head_pan: 0.0103, head_tilt: -0.2878, l_shoulder_pitch: -0.1227, l_shoulder_roll: 0.2777, l_elbow: 1.7406, r_shoulder_pitch: -0.1498, r_shoulder_roll: -0.2506, r_elbow: 1.7085, l_hip_yaw: -0.0108,
    l_hip_roll: 0.0613, l_hip_pitch: 0.0561, l_knee: 0.6613, l_ankle_pitch: 0.552, l_ankle_roll: -0.0636, r_hip_yaw: -0.0041, r_hip_roll: -0.0665, r_hip_pitch: 0.4252, r_knee: 0.773, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0644}
- beat: 0.75
  pose: {head_pan: 0.0109, head_tilt: -0.2828, l_shoulder_pitch: -0.1359, l_shoulder_roll: 0.268, l_elbow: 1.6906, r_shoulder_pitch: -0.181, r_shoulder_roll: -0.2549, r_elbow: 1.6597, l_hip_yaw: -0.007,
    l_hip_roll: 0.0612, l_hip_pitch: 0.0553, l_knee: 0.6603, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0633, r_hip_yaw: -0.0003, r_hip_roll: -0.0667, r_hip_pitch: 0.4265, r_knee: 0.7735, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0647}
- beat: 0.875
  pose: {head_pan: 0.0116, head_tilt: -0.2793, l_shoulder_pitch: -0.1422, l_shoulder_roll: 0.2614, l_elbow: 1.6628, r_shoulder_pitch: -0.1978, r_shoulder_roll: -0.2607, r_elbow: 1.6336, l_hip_yaw: -0.0041,
    l_hip_roll: 0.0609, l_hip_pitch: 0.0551, l_knee: 0.6597, l_ankle_pitch: 0.5531, l_ankle_roll: -0.0631, r_hip_yaw: 0.0024, r_hip_roll: -0.0669, r_hip_pitch: 0.4276, r_knee: 0.7737, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.0649}
- beat: 1
  pose: {head_pan: 0.012, head_tilt: -0.2772, l_shoulder_pitch: -0.1448, l_shoulder_roll: 0.2574, l_elbow: 1.647, r_shoulder_pitch: -0.2071, r_shoulder_roll: -0.265, r_elbow: 1.6208, l_hip_yaw: -0.0025,
    l_hip_roll: 0.0608, l_hip_pitch: 0.055, l_knee: 0.6593, l_ankle_pitch: 0.5533, l_ankle_roll: -0.0629, r_hip_yaw: 0.004, r_hip_roll: -0.0671, r_hip_pitch: 0.4283, r_knee: 0.7738, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0651}
- beat: 1.125
  pose: {head_pan: 0.0124, head_tilt: -0.2753, l_shoulder_pitch: -0.1448, l_shoulder_roll: 0.2531, l_elbow: 1.6294, r_shoulder_pitch: -0.2168, r_shoulder_roll: -0.2692, r_elbow: 1.6103, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0549, l_knee: 0.659, l_ankle_pitch: 0.5534, l_ankle_roll: -0.0627, r_hip_yaw: 0.0053, r_hip_roll: -0.0673, r_hip_pitch: 0.4288, r_knee: 0.7739, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0653}
- beat: 1.25
  pose: {head_pan: 0.0132, head_tilt: -0.2724, l_shoulder_pitch: -0.1407, l_shoulder_roll: 0.2448, l_elbow: 1.5955, r_shoulder_pitch: -0.2346, r_shoulder_roll: -0.2752, r_elbow: 1.5921, l_hip_yaw: 0.0008,
    l_hip_roll: 0.06, l_hip_pitch: 0.0545, l_knee: 0.6585, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0624, r_hip_yaw: 0.0073, r_hip_roll: -0.0678, r_hip_pitch: 0.4296, r_knee: 0.7742, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0656}
- beat: 1.375
  pose: {head_pan: 0.0146, head_tilt: -0.2687, l_shoulder_pitch: -0.1202, l_shoulder_roll: 0.2261, l_elbow: 1.5242, r_shoulder_pitch: -0.2665, r_shoulder_roll: -0.2808, r_elbow: 1.5507, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0584, l_hip_pitch: 0.0534, l_knee: 0.6576, l_ankle_pitch: 0.554, l_ankle_roll: -0.0615, r_hip_yaw: 0.0097, r_hip_roll: -0.0695, r_hip_pitch: 0.4303, r_knee: 0.7752, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0665}
- beat: 1.5
  pose: {head_pan: 0.0166, head_tilt: -0.2636, l_shoulder_pitch: -0.074, l_shoulder_roll: 0.1909, l_elbow: 1.4067, r_shoulder_pitch: -0.3011, r_shoulder_roll: -0.2922, r_elbow: 1.4574, l_hip_yaw: 0.0066,
    l_hip_roll: 0.055, l_hip_pitch: 0.052, l_knee: 0.6564, l_ankle_pitch: 0.5542, l_ankle_roll: -0.0596, r_hip_yaw: 0.013, r_hip_roll: -0.0729, r_hip_pitch: 0.4314, r_knee: 0.7768, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0685}
- beat: 1.625
  pose: {head_pan: 0.019, head_tilt: -0.2563, l_shoulder_pitch: -0.026, l_shoulder_roll: 0.1613, l_elbow: 1.2889, r_shoulder_pitch: -0.3085, r_shoulder_roll: -0.3184, r_elbow: 1.3384, l_hip_yaw: 0.0115,
    l_hip_roll: 0.0521, l_hip_pitch: 0.0517, l_knee: 0.6559, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0576, r_hip_yaw: 0.0178, r_hip_roll: -0.0759, r_hip_pitch: 0.4331, r_knee: 0.7771, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0705}
- beat: 1.75
  pose: {head_pan: 0.0212, head_tilt: -0.2486, l_shoulder_pitch: 0.017, l_shoulder_roll: 0.1435, l_elbow: 1.1974, r_shoulder_pitch: -0.3022, r_shoulder_roll: -0.3435, r_elbow: 1.24, l_hip_yaw: 0.0168, l_hip_roll: 0.0508,
    l_hip_pitch: 0.0531, l_knee: 0.6561, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0564, r_hip_yaw: 0.023, r_hip_roll: -0.0772, r_hip_pitch: 0.4357, r_knee: 0.7758, r_ankle_pitch: 0.2914, r_ankle_roll: 0.0718}
- beat: 1.875
  pose: {head_pan: 0.0226, head_tilt: -0.2429, l_shoulder_pitch: 0.0477, l_shoulder_roll: 0.1308, l_elbow: 1.1415, r_shoulder_pitch: -0.2993, r_shoulder_roll: -0.3604, r_elbow: 1.1848, l_hip_yaw: 0.0202,
    l_hip_roll: 0.0503, l_hip_pitch: 0.055, l_knee: 0.6564, l_ankle_pitch: 0.5541, l_ankle_roll: -0.0556, r_hip_yaw: 0.0262, r_hip_roll: -0.0777, r_hip_pitch: 0.4378, r_knee: 0.7742, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0726}
- beat: 2
  pose: {head_pan: 0.0233, head_tilt: -0.2393, l_shoulder_pitch: 0.0663, l_shoulder_roll: 0.1221, l_elbow: 1.11, r_shoulder_pitch: -0.2987, r_shoulder_roll: -0.371, r_elbow: 1.1566, l_hip_yaw: 0.0221, l_hip_roll: 0.05,
    l_hip_pitch: 0.0565, l_knee: 0.6567, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0551, r_hip_yaw: 0.028, r_hip_roll: -0.078, r_hip_pitch: 0.4392, r_knee: 0.773, r_ankle_pitch: 0.2874, r_ankle_roll: 0.073}
- beat: 2.125
  pose: {head_pan: 0.0238, head_tilt: -0.2351, l_shoulder_pitch: 0.0833, l_shoulder_roll: 0.112, l_elbow: 1.0819, r_shoulder_pitch: -0.2995, r_shoulder_roll: -0.3831, r_elbow: 1.1364, l_hip_yaw: 0.024,
    l_hip_roll: 0.0497, l_hip_pitch: 0.0584, l_knee: 0.657, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0546, r_hip_yaw: 0.0297, r_hip_roll: -0.0783, r_hip_pitch: 0.4409, r_knee: 0.7715, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0736}
- beat: 2.25
  pose: {head_pan: 0.0247, head_tilt: -0.2274, l_shoulder_pitch: 0.1094, l_shoulder_roll: 0.0943, l_elbow: 1.0393, r_shoulder_pitch: -0.3028, r_shoulder_roll: -0.4055, r_elbow: 1.1128, l_hip_yaw: 0.0275,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0617, l_knee: 0.6574, l_ankle_pitch: 0.553, l_ankle_roll: -0.0537, r_hip_yaw: 0.0329, r_hip_roll: -0.0789, r_hip_pitch: 0.4439, r_knee: 0.7689, r_ankle_pitch: 0.2823,
    r_ankle_roll: 0.0745}
- beat: 2.375
  pose: {head_pan: 0.0262, head_tilt: -0.214, l_shoulder_pitch: 0.144, l_shoulder_roll: 0.0702, l_elbow: 0.9874, r_shoulder_pitch: -0.3161, r_shoulder_roll: -0.4465, r_elbow: 1.1039, l_hip_yaw: 0.0347,
    l_hip_roll: 0.0482, l_hip_pitch: 0.067, l_knee: 0.6578, l_ankle_pitch: 0.5523, l_ankle_roll: -0.0522, r_hip_yaw: 0.0397, r_hip_roll: -0.0799, r_hip_pitch: 0.4494, r_knee: 0.7648, r_ankle_pitch: 0.2769,
    r_ankle_roll: 0.076}
- beat: 2.5
  pose: {head_pan: 0.0282, head_tilt: -0.1993, l_shoulder_pitch: 0.1761, l_shoulder_roll: 0.0536, l_elbow: 0.9559, r_shoulder_pitch: -0.3535, r_shoulder_roll: -0.5033, r_elbow: 1.1354, l_hip_yaw: 0.045,
    l_hip_roll: 0.0471, l_hip_pitch: 0.071, l_knee: 0.6576, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0507, r_hip_yaw: 0.0494, r_hip_roll: -0.0812, r_hip_pitch: 0.4554, r_knee: 0.7615, r_ankle_pitch: 0.2716,
    r_ankle_roll: 0.0776}
- beat: 2.625
  pose: {head_pan: 0.0288, head_tilt: -0.1905, l_shoulder_pitch: 0.1864, l_shoulder_roll: 0.0329, l_elbow: 0.9414, r_shoulder_pitch: -0.3996, r_shoulder_roll: -0.5558, r_elbow: 1.2019, l_hip_yaw: 0.0493,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0717, l_knee: 0.6574, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0493, r_hip_yaw: 0.0535, r_hip_roll: -0.0827, r_hip_pitch: 0.4572, r_knee: 0.7605, r_ankle_pitch: 0.2702,
    r_ankle_roll: 0.0792}
- beat: 2.75
  pose: {head_pan: 0.0287, head_tilt: -0.1865, l_shoulder_pitch: 0.1842, l_shoulder_roll: 0.0143, l_elbow: 0.9301, r_shoulder_pitch: -0.4262, r_shoulder_roll: -0.5902, r_elbow: 1.2646, l_hip_yaw: 0.0489,
    l_hip_roll: 0.0444, l_hip_pitch: 0.0719, l_knee: 0.6574, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0482, r_hip_yaw: 0.0531, r_hip_roll: -0.0839, r_hip_pitch: 0.4571, r_knee: 0.7603, r_ankle_pitch: 0.2703,
    r_ankle_roll: 0.0802}
- beat: 2.875
  pose: {head_pan: 0.0284, head_tilt: -0.1845, l_shoulder_pitch: 0.1828, l_shoulder_roll: 0.0039, l_elbow: 0.9223, r_shoulder_pitch: -0.4366, r_shoulder_roll: -0.6083, r_elbow: 1.304, l_hip_yaw: 0.0477,
    l_hip_roll: 0.0438, l_hip_pitch: 0.0722, l_knee: 0.6576, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0476, r_hip_yaw: 0.0519, r_hip_roll: -0.0846, r_hip_pitch: 0.4568, r_knee: 0.7601, r_ankle_pitch: 0.2704,
    r_ankle_roll: 0.0808}
- beat: 3
  pose: {head_pan: 0.0283, head_tilt: -0.1834, l_shoulder_pitch: 0.1827, l_shoulder_roll: -0.002, l_elbow: 0.9171, r_shoulder_pitch: -0.4411, r_shoulder_roll: -0.6177, r_elbow: 1.327, l_hip_yaw: 0.0468,
    l_hip_roll: 0.0434, l_hip_pitch: 0.0724, l_knee: 0.6577, l_ankle_pitch: 0.5525, l_ankle_roll: -0.0473, r_hip_yaw: 0.0511, r_hip_roll: -0.0849, r_hip_pitch: 0.4566, r_knee: 0.76, r_ankle_pitch: 0.2705,
    r_ankle_roll: 0.0811}
- beat: 3.125
  pose: {head_pan: 0.0281, head_tilt: -0.1823, l_shoulder_pitch: 0.1842, l_shoulder_roll: -0.0085, l_elbow: 0.9109, r_shoulder_pitch: -0.4446, r_shoulder_roll: -0.6251, r_elbow: 1.3498, l_hip_yaw: 0.0456,
    l_hip_roll: 0.043, l_hip_pitch: 0.0727, l_knee: 0.6579, l_ankle_pitch: 0.5523, l_ankle_roll: -0.047, r_hip_yaw: 0.0499, r_hip_roll: -0.0853, r_hip_pitch: 0.4563, r_knee: 0.7598, r_ankle_pitch: 0.2706,
    r_ankle_roll: 0.0813}
- beat: 3.25
  pose: {head_pan: 0.0276, head_tilt: -0.1801, l_shoulder_pitch: 0.1889, l_shoulder_roll: -0.0205, l_elbow: 0.8994, r_shoulder_pitch: -0.4502, r_shoulder_roll: -0.6349, r_elbow: 1.3868, l_hip_yaw: 0.0433,
    l_hip_roll: 0.0424, l_hip_pitch: 0.0734, l_knee: 0.6582, l_ankle_pitch: 0.5519, l_ankle_roll: -0.0465, r_hip_yaw: 0.0476, r_hip_roll: -0.0859, r_hip_pitch: 0.4557, r_knee: 0.7595, r_ankle_pitch: 0.2707,
    r_ankle_roll: 0.0818}
- beat: 3.375
  pose: {head_pan: 0.0267, head_tilt: -0.1761, l_shoulder_pitch: 0.2022, l_shoulder_roll: -0.0411, l_elbow: 0.8812, r_shoulder_pitch: -0.4589, r_shoulder_roll: -0.643, r_elbow: 1.4358, l_hip_yaw: 0.0393,
    l_hip_roll: 0.0413, l_hip_pitch: 0.0747, l_knee: 0.6588, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0458, r_hip_yaw: 0.0435, r_hip_roll: -0.0868, r_hip_pitch: 0.455, r_knee: 0.7589, r_ankle_pitch: 0.2708,
    r_ankle_roll: 0.0824}
- beat: 3.5
  pose: {head_pan: 0.0255, head_tilt: -0.1707, l_shoulder_pitch: 0.2191, l_shoulder_roll: -0.0639, l_elbow: 0.8634, r_shoulder_pitch: -0.4636, r_shoulder_roll: -0.6447, r_elbow: 1.463, l_hip_yaw: 0.035,
    l_hip_roll: 0.0398, l_hip_pitch: 0.0766, l_knee: 0.6593, l_ankle_pitch: 0.55, l_ankle_roll: -0.0448, r_hip_yaw: 0.0392, r_hip_roll: -0.0883, r_hip_pitch: 0.4547, r_knee: 0.7581, r_ankle_pitch: 0.2706,
    r_ankle_roll: 0.0833}
- beat: 3.625
  pose: {head_pan: 0.0247, head_tilt: -0.1657, l_shoulder_pitch: 0.2274, l_shoulder_roll: -0.0816, l_elbow: 0.8481, r_shoulder_pitch: -0.4586, r_shoulder_roll: -0.6424, r_elbow: 1.464, l_hip_yaw: 0.0317,
    l_hip_roll: 0.0377, l_hip_pitch: 0.078, l_knee: 0.6592, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0437, r_hip_yaw: 0.0358, r_hip_roll: -0.0903, r_hip_pitch: 0.4548, r_knee: 0.758, r_ankle_pitch: 0.2707,
    r_ankle_roll: 0.0843}
- beat: 3.75
  pose: {head_pan: 0.0244, head_tilt: -0.1621, l_shoulder_pitch: 0.2342, l_shoulder_roll: -0.0917, l_elbow: 0.8353, r_shoulder_pitch: -0.4524, r_shoulder_roll: -0.6393, r_elbow: 1.4716, l_hip_yaw: 0.0301,
    l_hip_roll: 0.0358, l_hip_pitch: 0.0787, l_knee: 0.6589, l_ankle_pitch: 0.5481, l_ankle_roll: -0.043, r_hip_yaw: 0.0343, r_hip_roll: -0.0922, r_hip_pitch: 0.4552, r_knee: 0.7583, r_ankle_pitch: 0.2709,
    r_ankle_roll: 0.0851}
- beat: 3.875
  pose: {head_pan: 0.0243, head_tilt: -0.1598, l_shoulder_pitch: 0.2405, l_shoulder_roll: -0.0965, l_elbow: 0.8267, r_shoulder_pitch: -0.4476, r_shoulder_roll: -0.6369, r_elbow: 1.4837, l_hip_yaw: 0.0297,
    l_hip_roll: 0.0347, l_hip_pitch: 0.0791, l_knee: 0.6587, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0426, r_hip_yaw: 0.0338, r_hip_roll: -0.0932, r_hip_pitch: 0.4557, r_knee: 0.7585, r_ankle_pitch: 0.2707,
    r_ankle_roll: 0.0855}
- beat: 4
  pose: {head_pan: 0.0243, head_tilt: -0.1584, l_shoulder_pitch: 0.2447, l_shoulder_roll: -0.099, l_elbow: 0.8215, r_shoulder_pitch: -0.4442, r_shoulder_roll: -0.6352, r_elbow: 1.4923, l_hip_yaw: 0.0296,
    l_hip_roll: 0.0342, l_hip_pitch: 0.0795, l_knee: 0.6586, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0424, r_hip_yaw: 0.0337, r_hip_roll: -0.0938, r_hip_pitch: 0.456, r_knee: 0.7585, r_ankle_pitch: 0.2705,
    r_ankle_roll: 0.0857}
- beat: 4.125
  pose: {head_pan: 0.0241, head_tilt: -0.1569, l_shoulder_pitch: 0.249, l_shoulder_roll: -0.1011, l_elbow: 0.8168, r_shoulder_pitch: -0.4397, r_shoulder_roll: -0.6329, r_elbow: 1.5001, l_hip_yaw: 0.0295,
    l_hip_roll: 0.0337, l_hip_pitch: 0.0801, l_knee: 0.6586, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0422, r_hip_yaw: 0.0336, r_hip_roll: -0.0943, r_hip_pitch: 0.4565, r_knee: 0.7584, r_ankle_pitch: 0.2701,
    r_ankle_roll: 0.0858}
- beat: 4.25
  pose: {head_pan: 0.0239, head_tilt: -0.1543, l_shoulder_pitch: 0.2556, l_shoulder_roll: -0.1042, l_elbow: 0.8103, r_shoulder_pitch: -0.4307, r_shoulder_roll: -0.628, r_elbow: 1.5103, l_hip_yaw: 0.0294,
    l_hip_roll: 0.033, l_hip_pitch: 0.0813, l_knee: 0.6585, l_ankle_pitch: 0.5462, l_ankle_roll: -0.042, r_hip_yaw: 0.0333, r_hip_roll: -0.095, r_hip_pitch: 0.4575, r_knee: 0.758, r_ankle_pitch: 0.2693,
    r_ankle_roll: 0.086}
- beat: 4.375
  pose: {head_pan: 0.0233, head_tilt: -0.1498, l_shoulder_pitch: 0.2627, l_shoulder_roll: -0.1067, l_elbow: 0.8058, r_shoulder_pitch: -0.4138, r_shoulder_roll: -0.6176, r_elbow: 1.5171, l_hip_yaw: 0.0291,
    l_hip_roll: 0.0321, l_hip_pitch: 0.0838, l_knee: 0.6585, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0418, r_hip_yaw: 0.0329, r_hip_roll: -0.0959, r_hip_pitch: 0.4594, r_knee: 0.7571, r_ankle_pitch: 0.2678,
    r_ankle_roll: 0.0862}
- beat: 4.5
  pose: {head_pan: 0.0226, head_tilt: -0.1445, l_shoulder_pitch: 0.2643, l_shoulder_roll: -0.1039, l_elbow: 0.8144, r_shoulder_pitch: -0.3939, r_shoulder_roll: -0.6021, r_elbow: 1.5184, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0315, l_hip_pitch: 0.0874, l_knee: 0.6583, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0419, r_hip_yaw: 0.0321, r_hip_roll: -0.0965, r_hip_pitch: 0.4621, r_knee: 0.7556, r_ankle_pitch: 0.2657,
    r_ankle_roll: 0.0861}
- beat: 4.625
  pose: {head_pan: 0.0217, head_tilt: -0.1395, l_shoulder_pitch: 0.2593, l_shoulder_roll: -0.0981, l_elbow: 0.8386, r_shoulder_pitch: -0.3748, r_shoulder_roll: -0.5818, r_elbow: 1.5114, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0321, l_hip_pitch: 0.0919, l_knee: 0.6586, l_ankle_pitch: 0.5417, l_ankle_roll: -0.0424, r_hip_yaw: 0.0308, r_hip_roll: -0.0958, r_hip_pitch: 0.4649, r_knee: 0.7533, r_ankle_pitch: 0.2633,
    r_ankle_roll: 0.0855}
- beat: 4.75
  pose: {head_pan: 0.0208, head_tilt: -0.1363, l_shoulder_pitch: 0.2484, l_shoulder_roll: -0.0945, l_elbow: 0.8611, r_shoulder_pitch: -0.356, r_shoulder_roll: -0.5562, r_elbow: 1.4926, l_hip_yaw: 0.0269,
    l_hip_roll: 0.0338, l_hip_pitch: 0.0952, l_knee: 0.6591, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0434, r_hip_yaw: 0.0298, r_hip_roll: -0.0941, r_hip_pitch: 0.4666, r_knee: 0.7511, r_ankle_pitch: 0.2613,
    r_ankle_roll: 0.0845}
- beat: 4.875
  pose: {head_pan: 0.0203, head_tilt: -0.1348, l_shoulder_pitch: 0.238, l_shoulder_roll: -0.0938, l_elbow: 0.8721, r_shoulder_pitch: -0.3437, r_shoulder_roll: -0.5343, r_elbow: 1.4763, l_hip_yaw: 0.0266,
    l_hip_roll: 0.0352, l_hip_pitch: 0.0969, l_knee: 0.6594, l_ankle_pitch: 0.5405, l_ankle_roll: -0.0441, r_hip_yaw: 0.0294, r_hip_roll: -0.0926, r_hip_pitch: 0.4674, r_knee: 0.7498, r_ankle_pitch: 0.2604,
    r_ankle_roll: 0.0837}
- beat: 5
  pose: {head_pan: 0.0199, head_tilt: -0.1342, l_shoulder_pitch: 0.2307, l_shoulder_roll: -0.0941, l_elbow: 0.8768, r_shoulder_pitch: -0.3369, r_shoulder_roll: -0.5195, r_elbow: 1.4658, l_hip_yaw: 0.0265,
    l_hip_roll: 0.0362, l_hip_pitch: 0.0978, l_knee: 0.6596, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0446, r_hip_yaw: 0.0292, r_hip_roll: -0.0916, r_hip_pitch: 0.4678, r_knee: 0.7491, r_ankle_pitch: 0.2599,
    r_ankle_roll: 0.0832}
- beat: 5.125
  pose: {head_pan: 0.0196, head_tilt: -0.1337, l_shoulder_pitch: 0.2217, l_shoulder_roll: -0.096, l_elbow: 0.8787, r_shoulder_pitch: -0.3319, r_shoulder_roll: -0.5032, r_elbow: 1.455, l_hip_yaw: 0.026,
    l_hip_roll: 0.0371, l_hip_pitch: 0.0987, l_knee: 0.6597, l_ankle_pitch: 0.5403, l_ankle_roll: -0.0451, r_hip_yaw: 0.0286, r_hip_roll: -0.0907, r_hip_pitch: 0.4682, r_knee: 0.7485, r_ankle_pitch: 0.2596,
    r_ankle_roll: 0.0827}
- beat: 5.25
  pose: {head_pan: 0.0189, head_tilt: -0.1331, l_shoulder_pitch: 0.2047, l_shoulder_roll: -0.1014, l_elbow: 0.8792, r_shoulder_pitch: -0.3261, r_shoulder_roll: -0.4756, r_elbow: 1.437, l_hip_yaw: 0.0245,
    l_hip_roll: 0.0385, l_hip_pitch: 0.1002, l_knee: 0.6598, l_ankle_pitch: 0.54, l_ankle_roll: -0.0458, r_hip_yaw: 0.0271, r_hip_roll: -0.0893, r_hip_pitch: 0.4685, r_knee: 0.7475, r_ankle_pitch: 0.2593,
    r_ankle_roll: 0.082}
- beat: 5.375
  pose: {head_pan: 0.0179, head_tilt: -0.1331, l_shoulder_pitch: 0.1754, l_shoulder_roll: -0.1144, l_elbow: 0.875, r_shoulder_pitch: -0.3253, r_shoulder_roll: -0.438, r_elbow: 1.4146, l_hip_yaw: 0.0206,
    l_hip_roll: 0.0399, l_hip_pitch: 0.1022, l_knee: 0.6598, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0465, r_hip_yaw: 0.0229, r_hip_roll: -0.0878, r_hip_pitch: 0.4686, r_knee: 0.7465, r_ankle_pitch: 0.2598,
    r_ankle_roll: 0.0812}
- beat: 5.5
  pose: {head_pan: 0.0173, head_tilt: -0.1353, l_shoulder_pitch: 0.1503, l_shoulder_roll: -0.1271, l_elbow: 0.8678, r_shoulder_pitch: -0.3397, r_shoulder_roll: -0.4172, r_elbow: 1.4181, l_hip_yaw: 0.0153,
    l_hip_roll: 0.0399, l_hip_pitch: 0.1024, l_knee: 0.6593, l_ankle_pitch: 0.5392, l_ankle_roll: -0.0465, r_hip_yaw: 0.0175, r_hip_roll: -0.0877, r_hip_pitch: 0.4673, r_knee: 0.747, r_ankle_pitch: 0.2619,
    r_ankle_roll: 0.0811}
- beat: 5.625
  pose: {head_pan: 0.0182, head_tilt: -0.1378, l_shoulder_pitch: 0.14, l_shoulder_roll: -0.1279, l_elbow: 0.8636, r_shoulder_pitch: -0.3656, r_shoulder_roll: -0.4233, r_elbow: 1.4481, l_hip_yaw: 0.012,
    l_hip_roll: 0.0383, l_hip_pitch: 0.0996, l_knee: 0.6583, l_ankle_pitch: 0.5395, l_ankle_roll: -0.046, r_hip_yaw: 0.0144, r_hip_roll: -0.0893, r_hip_pitch: 0.4652, r_knee: 0.7495, r_ankle_pitch: 0.2652,
    r_ankle_roll: 0.0817}
- beat: 5.75
  pose: {head_pan: 0.0195, head_tilt: -0.1389, l_shoulder_pitch: 0.1358, l_shoulder_roll: -0.1224, l_elbow: 0.8648, r_shoulder_pitch: -0.3824, r_shoulder_roll: -0.4381, r_elbow: 1.456, l_hip_yaw: 0.0101,
    l_hip_roll: 0.0363, l_hip_pitch: 0.0969, l_knee: 0.6573, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0452, r_hip_yaw: 0.0127, r_hip_roll: -0.0914, r_hip_pitch: 0.4635, r_knee: 0.7521, r_ankle_pitch: 0.2679,
    r_ankle_roll: 0.0825}
- beat: 5.875
  pose: {head_pan: 0.0202, head_tilt: -0.1391, l_shoulder_pitch: 0.1343, l_shoulder_roll: -0.1176, l_elbow: 0.8662, r_shoulder_pitch: -0.3861, r_shoulder_roll: -0.4466, r_elbow: 1.439, l_hip_yaw: 0.0088,
    l_hip_roll: 0.035, l_hip_pitch: 0.0954, l_knee: 0.6568, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0447, r_hip_yaw: 0.0115, r_hip_roll: -0.0927, r_hip_pitch: 0.4625, r_knee: 0.7535, r_ankle_pitch: 0.2693,
    r_ankle_roll: 0.083}
- beat: 6
  pose: {head_pan: 0.0205, head_tilt: -0.1392, l_shoulder_pitch: 0.1335, l_shoulder_roll: -0.1146, l_elbow: 0.8668, r_shoulder_pitch: -0.3855, r_shoulder_roll: -0.4502, r_elbow: 1.4198, l_hip_yaw: 0.0078,
    l_hip_roll: 0.0344, l_hip_pitch: 0.0947, l_knee: 0.6566, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0445, r_hip_yaw: 0.0107, r_hip_roll: -0.0933, r_hip_pitch: 0.4619, r_knee: 0.7542, r_ankle_pitch: 0.2701,
    r_ankle_roll: 0.0833}
- beat: 6.125
  pose: {head_pan: 0.0206, head_tilt: -0.1394, l_shoulder_pitch: 0.1326, l_shoulder_roll: -0.1115, l_elbow: 0.8669, r_shoulder_pitch: -0.3816, r_shoulder_roll: -0.4502, r_elbow: 1.3887, l_hip_yaw: 0.0066,
    l_hip_roll: 0.034, l_hip_pitch: 0.0941, l_knee: 0.6565, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0443, r_hip_yaw: 0.0095, r_hip_roll: -0.0937, r_hip_pitch: 0.4612, r_knee: 0.7548, r_ankle_pitch: 0.2709,
    r_ankle_roll: 0.0834}
- beat: 6.25
  pose: {head_pan: 0.0207, head_tilt: -0.1398, l_shoulder_pitch: 0.1313, l_shoulder_roll: -0.1059, l_elbow: 0.8665, r_shoulder_pitch: -0.3714, r_shoulder_roll: -0.4454, r_elbow: 1.3256, l_hip_yaw: 0.0041,
    l_hip_roll: 0.0335, l_hip_pitch: 0.0931, l_knee: 0.6564, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0441, r_hip_yaw: 0.0071, r_hip_roll: -0.0942, r_hip_pitch: 0.4599, r_knee: 0.7556, r_ankle_pitch: 0.2723,
    r_ankle_roll: 0.0836}
- beat: 6.375
  pose: {head_pan: 0.0208, head_tilt: -0.1407, l_shoulder_pitch: 0.1314, l_shoulder_roll: -0.0954, l_elbow: 0.8644, r_shoulder_pitch: -0.3463, r_shoulder_roll: -0.4254, r_elbow: 1.2114, l_hip_yaw: -0.0001,
    l_hip_roll: 0.0332, l_hip_pitch: 0.0918, l_knee: 0.6564, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0442, r_hip_yaw: 0.0031, r_hip_roll: -0.0945, r_hip_pitch: 0.4577, r_knee: 0.7569, r_ankle_pitch: 0.2744,
    r_ankle_roll: 0.0835}
- beat: 6.5
  pose: {head_pan: 0.021, head_tilt: -0.1412, l_shoulder_pitch: 0.1388, l_shoulder_roll: -0.077, l_elbow: 0.8534, r_shoulder_pitch: -0.3069, r_shoulder_roll: -0.3922, r_elbow: 1.0958, l_hip_yaw: -0.0042,
    l_hip_roll: 0.0332, l_hip_pitch: 0.0898, l_knee: 0.6564, l_ankle_pitch: 0.5397, l_ankle_roll: -0.0449, r_hip_yaw: -0.0007, r_hip_roll: -0.0945, r_hip_pitch: 0.4551, r_knee: 0.7588, r_ankle_pitch: 0.2766,
    r_ankle_roll: 0.0828}
- beat: 6.625
  pose: {head_pan: 0.0204, head_tilt: -0.1411, l_shoulder_pitch: 0.1504, l_shoulder_roll: -0.0511, l_elbow: 0.804, r_shoulder_pitch: -0.2694, r_shoulder_roll: -0.3667, r_elbow: 1.0193, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0339, l_hip_pitch: 0.0869, l_knee: 0.6565, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0459, r_hip_yaw: -0.0038, r_hip_roll: -0.0938, r_hip_pitch: 0.4521, r_knee: 0.7609, r_ankle_pitch: 0.279,
    r_ankle_roll: 0.0818}
- beat: 6.75
  pose: {head_pan: 0.0195, head_tilt: -0.1404, l_shoulder_pitch: 0.1595, l_shoulder_roll: -0.0229, l_elbow: 0.7208, r_shoulder_pitch: -0.2372, r_shoulder_roll: -0.3517, r_elbow: 0.9603, l_hip_yaw: -0.0102,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0849, l_knee: 0.6566, l_ankle_pitch: 0.5401, l_ankle_roll: -0.047, r_hip_yaw: -0.0062, r_hip_roll: -0.0928, r_hip_pitch: 0.4499, r_knee: 0.7623, r_ankle_pitch: 0.2808,
    r_ankle_roll: 0.0808}
- beat: 6.875
  pose: {head_pan: 0.0188, head_tilt: -0.1398, l_shoulder_pitch: 0.1621, l_shoulder_roll: -0.0014, l_elbow: 0.6565, r_shoulder_pitch: -0.2168, r_shoulder_roll: -0.344, r_elbow: 0.9189, l_hip_yaw: -0.0118,
    l_hip_roll: 0.0357, l_hip_pitch: 0.0838, l_knee: 0.6565, l_ankle_pitch: 0.5403, l_ankle_roll: -0.0478, r_hip_yaw: -0.0076, r_hip_roll: -0.0921, r_hip_pitch: 0.4488, r_knee: 0.7632, r_ankle_pitch: 0.282,
    r_ankle_roll: 0.08}
- beat: 7
  pose: {head_pan: 0.0183, head_tilt: -0.1393, l_shoulder_pitch: 0.1619, l_shoulder_roll: 0.0122, l_elbow: 0.617, r_shoulder_pitch: -0.2056, r_shoulder_roll: -0.34, r_elbow: 0.8932, l_hip_yaw: -0.0126,
    l_hip_roll: 0.0361, l_hip_pitch: 0.0831, l_knee: 0.6563, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0483, r_hip_yaw: -0.0084, r_hip_roll: -0.0916, r_hip_pitch: 0.4481, r_knee: 0.7638, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0795}
- beat: 7.125
  pose: {head_pan: 0.0179, head_tilt: -0.1388, l_shoulder_pitch: 0.1593, l_shoulder_roll: 0.0262, l_elbow: 0.5757, r_shoulder_pitch: -0.1965, r_shoulder_roll: -0.3367, r_elbow: 0.8656, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0363, l_hip_pitch: 0.0821, l_knee: 0.6559, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0487, r_hip_yaw: -0.0092, r_hip_roll: -0.0914, r_hip_pitch: 0.4476, r_knee: 0.7647, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0792}
- beat: 7.25
  pose: {head_pan: 0.0173, head_tilt: -0.1379, l_shoulder_pitch: 0.152, l_shoulder_roll: 0.0491, l_elbow: 0.5018, r_shoulder_pitch: -0.1832, r_shoulder_roll: -0.3307, r_elbow: 0.8151, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0362, l_hip_pitch: 0.0803, l_knee: 0.6549, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0492, r_hip_yaw: -0.0108, r_hip_roll: -0.0915, r_hip_pitch: 0.4466, r_knee: 0.7666, r_ankle_pitch: 0.2861,
    r_ankle_roll: 0.0787}
- beat: 7.375
  pose: {head_pan: 0.0167, head_tilt: -0.137, l_shoulder_pitch: 0.1318, l_shoulder_roll: 0.0823, l_elbow: 0.3739, r_shoulder_pitch: -0.1639, r_shoulder_roll: -0.3165, r_elbow: 0.7179, l_hip_yaw: -0.0193,
    l_hip_roll: 0.0347, l_hip_pitch: 0.0767, l_knee: 0.6524, l_ankle_pitch: 0.541, l_ankle_roll: -0.0496, r_hip_yaw: -0.0149, r_hip_roll: -0.0932, r_hip_pitch: 0.4448, r_knee: 0.7709, r_ankle_pitch: 0.2913,
    r_ankle_roll: 0.0784}
- beat: 7.5
  pose: {head_pan: 0.0155, head_tilt: -0.138, l_shoulder_pitch: 0.0847, l_shoulder_roll: 0.1233, l_elbow: 0.2492, r_shoulder_pitch: -0.1304, r_shoulder_roll: -0.2842, r_elbow: 0.566, l_hip_yaw: -0.0305,
    l_hip_roll: 0.0328, l_hip_pitch: 0.0717, l_knee: 0.6493, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0503, r_hip_yaw: -0.0258, r_hip_roll: -0.0953, r_hip_pitch: 0.4403, r_knee: 0.7771, r_ankle_pitch: 0.3002,
    r_ankle_roll: 0.0778}
- beat: 7.625
  pose: {head_pan: 0.0136, head_tilt: -0.1415, l_shoulder_pitch: 0.0182, l_shoulder_roll: 0.1635, l_elbow: 0.2024, r_shoulder_pitch: -0.1077, r_shoulder_roll: -0.2554, r_elbow: 0.4499, l_hip_yaw: -0.0448,
    l_hip_roll: 0.032, l_hip_pitch: 0.0664, l_knee: 0.6472, l_ankle_pitch: 0.5418, l_ankle_roll: -0.0513, r_hip_yaw: -0.0397, r_hip_roll: -0.0962, r_hip_pitch: 0.4336, r_knee: 0.7826, r_ankle_pitch: 0.3098,
    r_ankle_roll: 0.077}
- beat: 7.75
  pose: {head_pan: 0.0117, head_tilt: -0.1456, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1882, l_elbow: 0.1812, r_shoulder_pitch: -0.1101, r_shoulder_roll: -0.2431, r_elbow: 0.415, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0311, l_hip_pitch: 0.0619, l_knee: 0.6457, l_ankle_pitch: 0.5427, l_ankle_roll: -0.0518, r_hip_yaw: -0.0489, r_hip_roll: -0.0973, r_hip_pitch: 0.4286, r_knee: 0.7866, r_ankle_pitch: 0.3169,
    r_ankle_roll: 0.0768}
- beat: 7.875
  pose: {head_pan: 0.0102, head_tilt: -0.1488, l_shoulder_pitch: -0.0684, l_shoulder_roll: 0.2008, l_elbow: 0.1714, r_shoulder_pitch: -0.1195, r_shoulder_roll: -0.2387, r_elbow: 0.4182, l_hip_yaw: -0.0586,
    l_hip_roll: 0.0307, l_hip_pitch: 0.0591, l_knee: 0.6449, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0519, r_hip_yaw: -0.0531, r_hip_roll: -0.0978, r_hip_pitch: 0.4257, r_knee: 0.7889, r_ankle_pitch: 0.3208,
    r_ankle_roll: 0.0767}
- beat: 8
  pose: {head_pan: 0.0093, head_tilt: -0.1509, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.2076, l_elbow: 0.168, r_shoulder_pitch: -0.1275, r_shoulder_roll: -0.2369, r_elbow: 0.4284, l_hip_yaw: -0.0607,
    l_hip_roll: 0.0307, l_hip_pitch: 0.0574, l_knee: 0.6446, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0521, r_hip_yaw: -0.0552, r_hip_roll: -0.0979, r_hip_pitch: 0.424, r_knee: 0.7902, r_ankle_pitch: 0.3229,
    r_ankle_roll: 0.0766}
- beat: 8.125
  pose: {head_pan: 0.0085, head_tilt: -0.1532, l_shoulder_pitch: -0.101, l_shoulder_roll: 0.2134, l_elbow: 0.1695, r_shoulder_pitch: -0.1398, r_shoulder_roll: -0.2369, r_elbow: 0.452, l_hip_yaw: -0.0623,
    l_hip_roll: 0.0307, l_hip_pitch: 0.0556, l_knee: 0.6443, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0522, r_hip_yaw: -0.0566, r_hip_roll: -0.0979, r_hip_pitch: 0.4223, r_knee: 0.7913, r_ankle_pitch: 0.3248,
    r_ankle_roll: 0.0765}
- beat: 8.25
  pose: {head_pan: 0.0072, head_tilt: -0.1576, l_shoulder_pitch: -0.1245, l_shoulder_roll: 0.2216, l_elbow: 0.1779, r_shoulder_pitch: -0.1666, r_shoulder_roll: -0.24, r_elbow: 0.509, l_hip_yaw: -0.0643,
    l_hip_roll: 0.0309, l_hip_pitch: 0.0523, l_knee: 0.6441, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0524, r_hip_yaw: -0.0584, r_hip_roll: -0.0978, r_hip_pitch: 0.4193, r_knee: 0.7931, r_ankle_pitch: 0.3279,
    r_ankle_roll: 0.0764}
- beat: 8.375
  pose: {head_pan: 0.0057, head_tilt: -0.1656, l_shoulder_pitch: -0.1555, l_shoulder_roll: 0.2285, l_elbow: 0.2079, r_shoulder_pitch: -0.2257, r_shoulder_roll: -0.2565, r_elbow: 0.6429, l_hip_yaw: -0.0656,
    l_hip_roll: 0.031, l_hip_pitch: 0.0466, l_knee: 0.644, l_ankle_pitch: 0.5485, l_ankle_roll: -0.0523, r_hip_yaw: -0.0593, r_hip_roll: -0.0978, r_hip_pitch: 0.4147, r_knee: 0.7959, r_ankle_pitch: 0.3322,
    r_ankle_roll: 0.0766}
- beat: 8.5
  pose: {head_pan: 0.0049, head_tilt: -0.1753, l_shoulder_pitch: -0.1865, l_shoulder_roll: 0.225, l_elbow: 0.2724, r_shoulder_pitch: -0.311, r_shoulder_roll: -0.3006, r_elbow: 0.8472, l_hip_yaw: -0.0654,
    l_hip_roll: 0.03, l_hip_pitch: 0.0413, l_knee: 0.644, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0512, r_hip_yaw: -0.0587, r_hip_roll: -0.0988, r_hip_pitch: 0.4105, r_knee: 0.7981, r_ankle_pitch: 0.3356,
    r_ankle_roll: 0.0778}
- beat: 8.625
  pose: {head_pan: 0.0041, head_tilt: -0.1826, l_shoulder_pitch: -0.2137, l_shoulder_roll: 0.2124, l_elbow: 0.3425, r_shoulder_pitch: -0.384, r_shoulder_roll: -0.3577, r_elbow: 1.0541, l_hip_yaw: -0.0661,
    l_hip_roll: 0.0283, l_hip_pitch: 0.039, l_knee: 0.6444, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0496, r_hip_yaw: -0.0592, r_hip_roll: -0.1005, r_hip_pitch: 0.4081, r_knee: 0.7988, r_ankle_pitch: 0.3371,
    r_ankle_roll: 0.0794}
- beat: 8.75
  pose: {head_pan: 0.0034, head_tilt: -0.1869, l_shoulder_pitch: -0.2297, l_shoulder_roll: 0.199, l_elbow: 0.4041, r_shoulder_pitch: -0.4309, r_shoulder_roll: -0.4033, r_elbow: 1.2019, l_hip_yaw: -0.0675,
    l_hip_roll: 0.0267, l_hip_pitch: 0.039, l_knee: 0.6449, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0483, r_hip_yaw: -0.0605, r_hip_roll: -0.1021, r_hip_pitch: 0.4071, r_knee: 0.7984, r_ankle_pitch: 0.3373,
    r_ankle_roll: 0.0808}
- beat: 8.875
  pose: {head_pan: 0.0031, head_tilt: -0.1892, l_shoulder_pitch: -0.2359, l_shoulder_roll: 0.1901, l_elbow: 0.4537, r_shoulder_pitch: -0.4549, r_shoulder_roll: -0.4292, r_elbow: 1.2719, l_hip_yaw: -0.0685,
    l_hip_roll: 0.0257, l_hip_pitch: 0.0396, l_knee: 0.6453, l_ankle_pitch: 0.5519, l_ankle_roll: -0.0474, r_hip_yaw: -0.0616, r_hip_roll: -0.1032, r_hip_pitch: 0.4069, r_knee: 0.7979, r_ankle_pitch: 0.337,
    r_ankle_roll: 0.0816}
- beat: 9
  pose: {head_pan: 0.0029, head_tilt: -0.1905, l_shoulder_pitch: -0.2381, l_shoulder_roll: 0.1849, l_elbow: 0.4863, r_shoulder_pitch: -0.467, r_shoulder_roll: -0.4433, r_elbow: 1.3026, l_hip_yaw: -0.0691,
    l_hip_roll: 0.0252, l_hip_pitch: 0.0401, l_knee: 0.6455, l_ankle_pitch: 0.5517, l_ankle_roll: -0.047, r_hip_yaw: -0.0622, r_hip_roll: -0.1038, r_hip_pitch: 0.4068, r_knee: 0.7975, r_ankle_pitch: 0.3367,
    r_ankle_roll: 0.0821}
- beat: 9.125
  pose: {head_pan: 0.0028, head_tilt: -0.1915, l_shoulder_pitch: -0.2361, l_shoulder_roll: 0.1799, l_elbow: 0.5159, r_shoulder_pitch: -0.4754, r_shoulder_roll: -0.4556, r_elbow: 1.3196, l_hip_yaw: -0.0695,
    l_hip_roll: 0.0247, l_hip_pitch: 0.0408, l_knee: 0.6459, l_ankle_pitch: 0.5514, l_ankle_roll: -0.0465, r_hip_yaw: -0.0626, r_hip_roll: -0.1042, r_hip_pitch: 0.407, r_knee: 0.797, r_ankle_pitch: 0.3361,
    r_ankle_roll: 0.0826}
- beat: 9.25
  pose: {head_pan: 0.0028, head_tilt: -0.1928, l_shoulder_pitch: -0.2247, l_shoulder_roll: 0.1719, l_elbow: 0.5538, r_shoulder_pitch: -0.4841, r_shoulder_roll: -0.4742, r_elbow: 1.3351, l_hip_yaw: -0.0696,
    l_hip_roll: 0.024, l_hip_pitch: 0.0423, l_knee: 0.6465, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0459, r_hip_yaw: -0.0627, r_hip_roll: -0.1049, r_hip_pitch: 0.4075, r_knee: 0.7959, r_ankle_pitch: 0.3347,
    r_ankle_roll: 0.0832}
- beat: 9.375
  pose: {head_pan: 0.0034, head_tilt: -0.1928, l_shoulder_pitch: -0.1778, l_shoulder_roll: 0.1606, l_elbow: 0.565, r_shoulder_pitch: -0.4805, r_shoulder_roll: -0.498, r_elbow: 1.3332, l_hip_yaw: -0.0669,
    l_hip_roll: 0.0237, l_hip_pitch: 0.0458, l_knee: 0.6476, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0452, r_hip_yaw: -0.0601, r_hip_roll: -0.1051, r_hip_pitch: 0.4101, r_knee: 0.7933, r_ankle_pitch: 0.3306,
    r_ankle_roll: 0.0838}
- beat: 9.5
  pose: {head_pan: 0.0054, head_tilt: -0.1869, l_shoulder_pitch: -0.0887, l_shoulder_roll: 0.1493, l_elbow: 0.5212, r_shoulder_pitch: -0.4488, r_shoulder_roll: -0.5193, r_elbow: 1.3175, l_hip_yaw: -0.0572,
    l_hip_roll: 0.0246, l_hip_pitch: 0.0522, l_knee: 0.649, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0451, r_hip_yaw: -0.0508, r_hip_roll: -0.104, r_hip_pitch: 0.4171, r_knee: 0.7886, r_ankle_pitch: 0.3219,
    r_ankle_roll: 0.0836}
- beat: 9.625
  pose: {head_pan: 0.008, head_tilt: -0.1776, l_shoulder_pitch: -0.0307, l_shoulder_roll: 0.1404, l_elbow: 0.4974, r_shoulder_pitch: -0.4014, r_shoulder_roll: -0.5329, r_elbow: 1.3133, l_hip_yaw: -0.0443,
    l_hip_roll: 0.026, l_hip_pitch: 0.0581, l_knee: 0.6499, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0453, r_hip_yaw: -0.0384, r_hip_roll: -0.1023, r_hip_pitch: 0.4251, r_knee: 0.7843, r_ankle_pitch: 0.3131,
    r_ankle_roll: 0.0832}
- beat: 9.75
  pose: {head_pan: 0.0099, head_tilt: -0.1719, l_shoulder_pitch: -0.0063, l_shoulder_roll: 0.136, l_elbow: 0.4904, r_shoulder_pitch: -0.3587, r_shoulder_roll: -0.5367, r_elbow: 1.3126, l_hip_yaw: -0.0356,
    l_hip_roll: 0.0273, l_hip_pitch: 0.0612, l_knee: 0.6506, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0456, r_hip_yaw: -0.0299, r_hip_roll: -0.1008, r_hip_pitch: 0.4296, r_knee: 0.7816, r_ankle_pitch: 0.3076,
    r_ankle_roll: 0.0826}
- beat: 9.875
  pose: {head_pan: 0.0108, head_tilt: -0.1697, l_shoulder_pitch: 0.0042, l_shoulder_roll: 0.1346, l_elbow: 0.4865, r_shoulder_pitch: -0.333, r_shoulder_roll: -0.5359, r_elbow: 1.3095, l_hip_yaw: -0.0315,
    l_hip_roll: 0.0283, l_hip_pitch: 0.0624, l_knee: 0.6511, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0459, r_hip_yaw: -0.0259, r_hip_roll: -0.0998, r_hip_pitch: 0.4314, r_knee: 0.7803, r_ankle_pitch: 0.3051,
    r_ankle_roll: 0.0823}
- beat: 10
  pose: {head_pan: 0.0113, head_tilt: -0.1688, l_shoulder_pitch: 0.009, l_shoulder_roll: 0.1342, l_elbow: 0.4843, r_shoulder_pitch: -0.3188, r_shoulder_roll: -0.5344, r_elbow: 1.3064, l_hip_yaw: -0.0296,
    l_hip_roll: 0.0288, l_hip_pitch: 0.0629, l_knee: 0.6514, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0462, r_hip_yaw: -0.024, r_hip_roll: -0.0992, r_hip_pitch: 0.4322, r_knee: 0.7797, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.082}
- beat: 10.125
  pose: {head_pan: 0.0117, head_tilt: -0.1684, l_shoulder_pitch: 0.0119, l_shoulder_roll: 0.1342, l_elbow: 0.4826, r_shoulder_pitch: -0.3053, r_shoulder_roll: -0.5317, r_elbow: 1.3014, l_hip_yaw: -0.0282,
    l_hip_roll: 0.0294, l_hip_pitch: 0.0632, l_knee: 0.6517, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0464, r_hip_yaw: -0.0226, r_hip_roll: -0.0986, r_hip_pitch: 0.4327, r_knee: 0.7792, r_ankle_pitch: 0.303,
    r_ankle_roll: 0.0818}
- beat: 10.25
  pose: {head_pan: 0.0124, head_tilt: -0.168, l_shoulder_pitch: 0.0147, l_shoulder_roll: 0.1344, l_elbow: 0.4805, r_shoulder_pitch: -0.2824, r_shoulder_roll: -0.5251, r_elbow: 1.29, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0304, l_hip_pitch: 0.0638, l_knee: 0.6522, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0468, r_hip_yaw: -0.0207, r_hip_roll: -0.0976, r_hip_pitch: 0.4333, r_knee: 0.7784, r_ankle_pitch: 0.3017,
    r_ankle_roll: 0.0813}
- beat: 10.375
  pose: {head_pan: 0.0134, head_tilt: -0.1682, l_shoulder_pitch: 0.0146, l_shoulder_roll: 0.1352, l_elbow: 0.4804, r_shoulder_pitch: -0.2448, r_shoulder_roll: -0.5072, r_elbow: 1.2626, l_hip_yaw: -0.0247,
    l_hip_roll: 0.032, l_hip_pitch: 0.0648, l_knee: 0.6529, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0476, r_hip_yaw: -0.0192, r_hip_roll: -0.096, r_hip_pitch: 0.4339, r_knee: 0.7772, r_ankle_pitch: 0.3,
    r_ankle_roll: 0.0805}
- beat: 10.5
  pose: {head_pan: 0.0147, head_tilt: -0.1714, l_shoulder_pitch: 0.0038, l_shoulder_roll: 0.1336, l_elbow: 0.4969, r_shoulder_pitch: -0.2085, r_shoulder_roll: -0.4736, r_elbow: 1.2196, l_hip_yaw: -0.026,
    l_hip_roll: 0.0344, l_hip_pitch: 0.0661, l_knee: 0.654, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0487, r_hip_yaw: -0.0205, r_hip_roll: -0.0936, r_hip_pitch: 0.4335, r_knee: 0.7756, r_ankle_pitch: 0.299,
    r_ankle_roll: 0.0793}
- beat: 10.625
  pose: {head_pan: 0.0152, head_tilt: -0.179, l_shoulder_pitch: -0.0272, l_shoulder_roll: 0.1287, l_elbow: 0.5399, r_shoulder_pitch: -0.2133, r_shoulder_roll: -0.4518, r_elbow: 1.2046, l_hip_yaw: -0.0302,
    l_hip_roll: 0.0377, l_hip_pitch: 0.0659, l_knee: 0.6551, l_ankle_pitch: 0.5458, l_ankle_roll: -0.05, r_hip_yaw: -0.0247, r_hip_roll: -0.0902, r_hip_pitch: 0.4307, r_knee: 0.7745, r_ankle_pitch: 0.3002,
    r_ankle_roll: 0.0781}
- beat: 10.75
  pose: {head_pan: 0.0152, head_tilt: -0.1889, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.1258, l_elbow: 0.5864, r_shoulder_pitch: -0.2532, r_shoulder_roll: -0.4502, r_elbow: 1.2384, l_hip_yaw: -0.0359,
    l_hip_roll: 0.0406, l_hip_pitch: 0.0638, l_knee: 0.6561, l_ankle_pitch: 0.5474, l_ankle_roll: -0.051, r_hip_yaw: -0.0301, r_hip_roll: -0.0874, r_hip_pitch: 0.4262, r_knee: 0.7744, r_ankle_pitch: 0.3032,
    r_ankle_roll: 0.0772}
- beat: 10.875
  pose: {head_pan: 0.0154, head_tilt: -0.197, l_shoulder_pitch: -0.0797, l_shoulder_roll: 0.1262, l_elbow: 0.6207, r_shoulder_pitch: -0.2924, r_shoulder_roll: -0.4544, r_elbow: 1.2835, l_hip_yaw: -0.0404,
    l_hip_roll: 0.042, l_hip_pitch: 0.0616, l_knee: 0.6565, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0514, r_hip_yaw: -0.0344, r_hip_roll: -0.086, r_hip_pitch: 0.4225, r_knee: 0.775, r_ankle_pitch: 0.3061,
    r_ankle_roll: 0.0768}
- beat: 11
  pose: {head_pan: 0.0155, head_tilt: -0.2023, l_shoulder_pitch: -0.0914, l_shoulder_roll: 0.1276, l_elbow: 0.643, r_shoulder_pitch: -0.3192, r_shoulder_roll: -0.4583, r_elbow: 1.3172, l_hip_yaw: -0.0432,
    l_hip_roll: 0.0427, l_hip_pitch: 0.0599, l_knee: 0.6567, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0517, r_hip_yaw: -0.0371, r_hip_roll: -0.0854, r_hip_pitch: 0.4201, r_knee: 0.7757, r_ankle_pitch: 0.3081,
    r_ankle_roll: 0.0766}
- beat: 11.125
  pose: {head_pan: 0.0158, head_tilt: -0.208, l_shoulder_pitch: -0.103, l_shoulder_roll: 0.1303, l_elbow: 0.6684, r_shoulder_pitch: -0.3485, r_shoulder_roll: -0.4644, r_elbow: 1.357, l_hip_yaw: -0.0457,
    l_hip_roll: 0.043, l_hip_pitch: 0.058, l_knee: 0.6567, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0518, r_hip_yaw: -0.0394, r_hip_roll: -0.0852, r_hip_pitch: 0.4178, r_knee: 0.7767, r_ankle_pitch: 0.3101,
    r_ankle_roll: 0.0764}
- beat: 11.25
  pose: {head_pan: 0.0164, head_tilt: -0.2179, l_shoulder_pitch: -0.1224, l_shoulder_roll: 0.1366, l_elbow: 0.7143, r_shoulder_pitch: -0.3983, r_shoulder_roll: -0.4777, r_elbow: 1.4274, l_hip_yaw: -0.049,
    l_hip_roll: 0.0432, l_hip_pitch: 0.0546, l_knee: 0.6566, l_ankle_pitch: 0.5514, l_ankle_roll: -0.052, r_hip_yaw: -0.0425, r_hip_roll: -0.085, r_hip_pitch: 0.4142, r_knee: 0.7785, r_ankle_pitch: 0.3136,
    r_ankle_roll: 0.0763}
- beat: 11.375
  pose: {head_pan: 0.018, head_tilt: -0.233, l_shoulder_pitch: -0.1508, l_shoulder_roll: 0.1499, l_elbow: 0.793, r_shoulder_pitch: -0.4706, r_shoulder_roll: -0.5066, r_elbow: 1.5328, l_hip_yaw: -0.0516,
    l_hip_roll: 0.043, l_hip_pitch: 0.0497, l_knee: 0.656, l_ankle_pitch: 0.5532, l_ankle_roll: -0.052, r_hip_yaw: -0.0447, r_hip_roll: -0.0853, r_hip_pitch: 0.4102, r_knee: 0.7814, r_ankle_pitch: 0.3179,
    r_ankle_roll: 0.0764}
- beat: 11.5
  pose: {head_pan: 0.0196, head_tilt: -0.2476, l_shoulder_pitch: -0.1778, l_shoulder_roll: 0.1692, l_elbow: 0.9086, r_shoulder_pitch: -0.5254, r_shoulder_roll: -0.5472, r_elbow: 1.6196, l_hip_yaw: -0.0526,
    l_hip_roll: 0.0429, l_hip_pitch: 0.0479, l_knee: 0.6558, l_ankle_pitch: 0.5539, l_ankle_roll: -0.052, r_hip_yaw: -0.0456, r_hip_roll: -0.0854, r_hip_pitch: 0.4087, r_knee: 0.7824, r_ankle_pitch: 0.3196,
    r_ankle_roll: 0.0764}
- beat: 11.625
  pose: {head_pan: 0.0187, head_tilt: -0.2536, l_shoulder_pitch: -0.1928, l_shoulder_roll: 0.186, l_elbow: 1.052, r_shoulder_pitch: -0.5379, r_shoulder_roll: -0.5788, r_elbow: 1.6744, l_hip_yaw: -0.0544,
    l_hip_roll: 0.0445, l_hip_pitch: 0.0521, l_knee: 0.657, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0525, r_hip_yaw: -0.0477, r_hip_roll: -0.0838, r_hip_pitch: 0.4101, r_knee: 0.7793, r_ankle_pitch: 0.3169,
    r_ankle_roll: 0.0759}
- beat: 11.75
  pose: {head_pan: 0.0168, head_tilt: -0.2543, l_shoulder_pitch: -0.1968, l_shoulder_roll: 0.1941, l_elbow: 1.1634, r_shoulder_pitch: -0.5249, r_shoulder_roll: -0.5948, r_elbow: 1.7093, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0466, l_hip_pitch: 0.057, l_knee: 0.6583, l_ankle_pitch: 0.5514, l_ankle_roll: -0.0532, r_hip_yaw: -0.0474, r_hip_roll: -0.0816, r_hip_pitch: 0.4127, r_knee: 0.7757, r_ankle_pitch: 0.313,
    r_ankle_roll: 0.0752}
- beat: 11.875
  pose: {head_pan: 0.0155, head_tilt: -0.254, l_shoulder_pitch: -0.196, l_shoulder_roll: 0.1973, l_elbow: 1.2236, r_shoulder_pitch: -0.5065, r_shoulder_roll: -0.5984, r_elbow: 1.7244, l_hip_yaw: -0.0517,
    l_hip_roll: 0.0483, l_hip_pitch: 0.06, l_knee: 0.6592, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0538, r_hip_yaw: -0.0455, r_hip_roll: -0.0799, r_hip_pitch: 0.4149, r_knee: 0.7733, r_ankle_pitch: 0.3099,
    r_ankle_roll: 0.0745}
- beat: 12
  pose: {head_pan: 0.0148, head_tilt: -0.2537, l_shoulder_pitch: -0.1941, l_shoulder_roll: 0.199, l_elbow: 1.2551, r_shoulder_pitch: -0.4924, r_shoulder_roll: -0.5976, r_elbow: 1.7304, l_hip_yaw: -0.05,
    l_hip_roll: 0.0495, l_hip_pitch: 0.0619, l_knee: 0.6598, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0542, r_hip_yaw: -0.0439, r_hip_roll: -0.0787, r_hip_pitch: 0.4163, r_knee: 0.7718, r_ankle_pitch: 0.3079,
    r_ankle_roll: 0.0741}
- beat: 12.125
  pose: {head_pan: 0.0141, head_tilt: -0.2532, l_shoulder_pitch: -0.1886, l_shoulder_roll: 0.201, l_elbow: 1.2804, r_shoulder_pitch: -0.4741, r_shoulder_roll: -0.5907, r_elbow: 1.7321, l_hip_yaw: -0.0481,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0638, l_knee: 0.6604, l_ankle_pitch: 0.55, l_ankle_roll: -0.0548, r_hip_yaw: -0.0422, r_hip_roll: -0.0771, r_hip_pitch: 0.4178, r_knee: 0.7701, r_ankle_pitch: 0.3057,
    r_ankle_roll: 0.0734}
- beat: 12.25
  pose: {head_pan: 0.0129, head_tilt: -0.2522, l_shoulder_pitch: -0.1741, l_shoulder_roll: 0.2043, l_elbow: 1.3158, r_shoulder_pitch: -0.4384, r_shoulder_roll: -0.571, r_elbow: 1.7307, l_hip_yaw: -0.045,
    l_hip_roll: 0.0537, l_hip_pitch: 0.0672, l_knee: 0.6616, l_ankle_pitch: 0.5494, l_ankle_roll: -0.056, r_hip_yaw: -0.0392, r_hip_roll: -0.0743, r_hip_pitch: 0.4203, r_knee: 0.7672, r_ankle_pitch: 0.3018,
    r_ankle_roll: 0.0721}
- beat: 12.375
  pose: {head_pan: 0.0113, head_tilt: -0.2507, l_shoulder_pitch: -0.1378, l_shoulder_roll: 0.2076, l_elbow: 1.3537, r_shoulder_pitch: -0.3691, r_shoulder_roll: -0.518, r_elbow: 1.7175, l_hip_yaw: -0.0409,
    l_hip_roll: 0.0583, l_hip_pitch: 0.0723, l_knee: 0.6639, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0583, r_hip_yaw: -0.0354, r_hip_roll: -0.0696, r_hip_pitch: 0.4236, r_knee: 0.7628, r_ankle_pitch: 0.2958,
    r_ankle_roll: 0.0698}
- beat: 12.5
  pose: {head_pan: 0.0101, head_tilt: -0.2497, l_shoulder_pitch: -0.089, l_shoulder_roll: 0.2027, l_elbow: 1.3951, r_shoulder_pitch: -0.2677, r_shoulder_roll: -0.4349, r_elbow: 1.6836, l_hip_yaw: -0.0369,
    l_hip_roll: 0.0629, l_hip_pitch: 0.0765, l_knee: 0.6667, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0607, r_hip_yaw: -0.0314, r_hip_roll: -0.065, r_hip_pitch: 0.426, r_knee: 0.7588, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0672}
- beat: 12.625
  pose: {head_pan: 0.01, head_tilt: -0.2495, l_shoulder_pitch: -0.0522, l_shoulder_roll: 0.1976, l_elbow: 1.45, r_shoulder_pitch: -0.1834, r_shoulder_roll: -0.356, r_elbow: 1.6596, l_hip_yaw: -0.0318, l_hip_roll: 0.0661,
    l_hip_pitch: 0.0776, l_knee: 0.6684, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0628, r_hip_yaw: -0.0262, r_hip_roll: -0.0617, r_hip_pitch: 0.4273, r_knee: 0.7571, r_ankle_pitch: 0.2857, r_ankle_roll: 0.0651}
- beat: 12.75
  pose: {head_pan: 0.0103, head_tilt: -0.2502, l_shoulder_pitch: -0.0218, l_shoulder_roll: 0.1986, l_elbow: 1.4987, r_shoulder_pitch: -0.1466, r_shoulder_roll: -0.3046, r_elbow: 1.6776, l_hip_yaw: -0.0268,
    l_hip_roll: 0.068, l_hip_pitch: 0.0762, l_knee: 0.669, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0642, r_hip_yaw: -0.0209, r_hip_roll: -0.0597, r_hip_pitch: 0.4276, r_knee: 0.7573, r_ankle_pitch: 0.2841,
    r_ankle_roll: 0.0637}
- beat: 12.875
  pose: {head_pan: 0.0106, head_tilt: -0.2505, l_shoulder_pitch: -0.001, l_shoulder_roll: 0.2005, l_elbow: 1.5318, r_shoulder_pitch: -0.134, r_shoulder_roll: -0.282, r_elbow: 1.7037, l_hip_yaw: -0.0233,
    l_hip_roll: 0.0688, l_hip_pitch: 0.0746, l_knee: 0.6692, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0648, r_hip_yaw: -0.0174, r_hip_roll: -0.0589, r_hip_pitch: 0.4276, r_knee: 0.7579, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0631}
- beat: 13
  pose: {head_pan: 0.0108, head_tilt: -0.2505, l_shoulder_pitch: 0.0112, l_shoulder_roll: 0.2017, l_elbow: 1.5524, r_shoulder_pitch: -0.1289, r_shoulder_roll: -0.2724, r_elbow: 1.7221, l_hip_yaw: -0.0213,
    l_hip_roll: 0.0691, l_hip_pitch: 0.0735, l_knee: 0.6692, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0651, r_hip_yaw: -0.0152, r_hip_roll: -0.0586, r_hip_pitch: 0.4276, r_knee: 0.7584, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0628}
- beat: 13.125
  pose: {head_pan: 0.011, head_tilt: -0.2501, l_shoulder_pitch: 0.0207, l_shoulder_roll: 0.2035, l_elbow: 1.5746, r_shoulder_pitch: -0.1256, r_shoulder_roll: -0.2667, r_elbow: 1.741, l_hip_yaw: -0.0193,
    l_hip_roll: 0.0693, l_hip_pitch: 0.0724, l_knee: 0.6691, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0652, r_hip_yaw: -0.0131, r_hip_roll: -0.0584, r_hip_pitch: 0.4275, r_knee: 0.7589, r_ankle_pitch: 0.2833,
    r_ankle_roll: 0.0626}
- beat: 13.25
  pose: {head_pan: 0.0112, head_tilt: -0.2491, l_shoulder_pitch: 0.0323, l_shoulder_roll: 0.2073, l_elbow: 1.6137, r_shoulder_pitch: -0.1212, r_shoulder_roll: -0.2598, r_elbow: 1.7712, l_hip_yaw: -0.0161,
    l_hip_roll: 0.0695, l_hip_pitch: 0.0706, l_knee: 0.6689, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0655, r_hip_yaw: -0.0099, r_hip_roll: -0.0582, r_hip_pitch: 0.4274, r_knee: 0.7598, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0624}
- beat: 13.375
  pose: {head_pan: 0.0112, head_tilt: -0.2476, l_shoulder_pitch: 0.0375, l_shoulder_roll: 0.2157, l_elbow: 1.6766, r_shoulder_pitch: -0.116, r_shoulder_roll: -0.2512, r_elbow: 1.8083, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0695, l_hip_pitch: 0.0677, l_knee: 0.6683, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0657, r_hip_yaw: -0.0058, r_hip_roll: -0.0582, r_hip_pitch: 0.4271, r_knee: 0.7614, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0622}
- beat: 13.5
  pose: {head_pan: 0.0115, head_tilt: -0.2477, l_shoulder_pitch: 0.0322, l_shoulder_roll: 0.2261, l_elbow: 1.7423, r_shoulder_pitch: -0.1088, r_shoulder_roll: -0.2414, r_elbow: 1.8316, l_hip_yaw: -0.0096,
    l_hip_roll: 0.0687, l_hip_pitch: 0.0642, l_knee: 0.6673, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0657, r_hip_yaw: -0.0029, r_hip_roll: -0.059, r_hip_pitch: 0.4264, r_knee: 0.7639, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0622}
- beat: 13.625
  pose: {head_pan: 0.0124, head_tilt: -0.25, l_shoulder_pitch: 0.0192, l_shoulder_roll: 0.2328, l_elbow: 1.7919, r_shoulder_pitch: -0.1026, r_shoulder_roll: -0.2417, r_elbow: 1.8492, l_hip_yaw: -0.0086,
    l_hip_roll: 0.0672, l_hip_pitch: 0.0605, l_knee: 0.6663, l_ankle_pitch: 0.552, l_ankle_roll: -0.0652, r_hip_yaw: -0.0017, r_hip_roll: -0.0606, r_hip_pitch: 0.4249, r_knee: 0.7666, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0627}
- beat: 13.75
  pose: {head_pan: 0.0131, head_tilt: -0.2534, l_shoulder_pitch: 0.0033, l_shoulder_roll: 0.2377, l_elbow: 1.8294, r_shoulder_pitch: -0.1002, r_shoulder_roll: -0.2455, r_elbow: 1.8672, l_hip_yaw: -0.0087,
    l_hip_roll: 0.0659, l_hip_pitch: 0.0572, l_knee: 0.6655, l_ankle_pitch: 0.5528, l_ankle_roll: -0.0648, r_hip_yaw: -0.0016, r_hip_roll: -0.0619, r_hip_pitch: 0.4232, r_knee: 0.769, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.0632}
- beat: 13.875
  pose: {head_pan: 0.0135, head_tilt: -0.256, l_shoulder_pitch: -0.0069, l_shoulder_roll: 0.2411, l_elbow: 1.8531, r_shoulder_pitch: -0.1003, r_shoulder_roll: -0.2475, r_elbow: 1.8782, l_hip_yaw: -0.0092,
    l_hip_roll: 0.065, l_hip_pitch: 0.0552, l_knee: 0.665, l_ankle_pitch: 0.5532, l_ankle_roll: -0.0645, r_hip_yaw: -0.002, r_hip_roll: -0.0628, r_hip_pitch: 0.422, r_knee: 0.7706, r_ankle_pitch: 0.292,
    r_ankle_roll: 0.0635}
- beat: 14
  pose: {head_pan: 0.0136, head_tilt: -0.2576, l_shoulder_pitch: -0.0125, l_shoulder_roll: 0.2432, l_elbow: 1.8668, r_shoulder_pitch: -0.101, r_shoulder_roll: -0.2483, r_elbow: 1.8841, l_hip_yaw: -0.0097,
    l_hip_roll: 0.0646, l_hip_pitch: 0.0541, l_knee: 0.6647, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0643, r_hip_yaw: -0.0024, r_hip_roll: -0.0632, r_hip_pitch: 0.4213, r_knee: 0.7714, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0637}
- beat: 14.125
  pose: {head_pan: 0.0137, head_tilt: -0.2591, l_shoulder_pitch: -0.0169, l_shoulder_roll: 0.245, l_elbow: 1.8786, r_shoulder_pitch: -0.1024, r_shoulder_roll: -0.2489, r_elbow: 1.8889, l_hip_yaw: -0.0104,
    l_hip_roll: 0.0641, l_hip_pitch: 0.0532, l_knee: 0.6645, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0642, r_hip_yaw: -0.003, r_hip_roll: -0.0637, r_hip_pitch: 0.4206, r_knee: 0.7721, r_ankle_pitch: 0.2939,
    r_ankle_roll: 0.0638}
- beat: 14.25
  pose: {head_pan: 0.0136, head_tilt: -0.2615, l_shoulder_pitch: -0.0227, l_shoulder_roll: 0.2477, l_elbow: 1.8951, r_shoulder_pitch: -0.1052, r_shoulder_roll: -0.2498, r_elbow: 1.8956, l_hip_yaw: -0.0119,
    l_hip_roll: 0.0635, l_hip_pitch: 0.0519, l_knee: 0.6642, l_ankle_pitch: 0.5538, l_ankle_roll: -0.064, r_hip_yaw: -0.0044, r_hip_roll: -0.0643, r_hip_pitch: 0.4195, r_knee: 0.7731, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.064}
- beat: 14.375
  pose: {head_pan: 0.0133, head_tilt: -0.2646, l_shoulder_pitch: -0.0275, l_shoulder_roll: 0.2498, l_elbow: 1.9103, r_shoulder_pitch: -0.1097, r_shoulder_roll: -0.2512, r_elbow: 1.9029, l_hip_yaw: -0.0148,
    l_hip_roll: 0.0626, l_hip_pitch: 0.0509, l_knee: 0.6641, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0637, r_hip_yaw: -0.0072, r_hip_roll: -0.0652, r_hip_pitch: 0.418, r_knee: 0.7741, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0643}
- beat: 14.5
  pose: {head_pan: 0.0129, head_tilt: -0.2674, l_shoulder_pitch: -0.0298, l_shoulder_roll: 0.2483, l_elbow: 1.916, r_shoulder_pitch: -0.113, r_shoulder_roll: -0.2521, r_elbow: 1.9064, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0617, l_hip_pitch: 0.0507, l_knee: 0.664, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0633, r_hip_yaw: -0.0104, r_hip_roll: -0.0661, r_hip_pitch: 0.4168, r_knee: 0.7747, r_ankle_pitch: 0.2981,
    r_ankle_roll: 0.0647}
- beat: 14.625
  pose: {head_pan: 0.0128, head_tilt: -0.2695, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.2452, l_elbow: 1.918, r_shoulder_pitch: -0.1157, r_shoulder_roll: -0.2517, r_elbow: 1.904, l_hip_yaw: -0.0203,
    l_hip_roll: 0.0609, l_hip_pitch: 0.0509, l_knee: 0.6639, l_ankle_pitch: 0.5532, l_ankle_roll: -0.063, r_hip_yaw: -0.0126, r_hip_roll: -0.067, r_hip_pitch: 0.4164, r_knee: 0.7749, r_ankle_pitch: 0.2987,
    r_ankle_roll: 0.065}
- beat: 14.75
  pose: {head_pan: 0.0126, head_tilt: -0.2707, l_shoulder_pitch: -0.0361, l_shoulder_roll: 0.2442, l_elbow: 1.9179, r_shoulder_pitch: -0.1182, r_shoulder_roll: -0.2504, r_elbow: 1.8998, l_hip_yaw: -0.0218,
    l_hip_roll: 0.0605, l_hip_pitch: 0.0514, l_knee: 0.6638, l_ankle_pitch: 0.5529, l_ankle_roll: -0.0629, r_hip_yaw: -0.0142, r_hip_roll: -0.0673, r_hip_pitch: 0.4163, r_knee: 0.7749, r_ankle_pitch: 0.299,
    r_ankle_roll: 0.0652}
- beat: 14.875
  pose: {head_pan: 0.0123, head_tilt: -0.2713, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.2443, l_elbow: 1.9175, r_shoulder_pitch: -0.1193, r_shoulder_roll: -0.2489, r_elbow: 1.897, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0605, l_hip_pitch: 0.0521, l_knee: 0.6639, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0629, r_hip_yaw: -0.0154, r_hip_roll: -0.0674, r_hip_pitch: 0.4164, r_knee: 0.7745, r_ankle_pitch: 0.2989,
    r_ankle_roll: 0.0652}
- beat: 15
  pose: {head_pan: 0.0121, head_tilt: -0.2715, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.2445, l_elbow: 1.9172, r_shoulder_pitch: -0.1198, r_shoulder_roll: -0.2479, r_elbow: 1.8954, l_hip_yaw: -0.0236,
    l_hip_roll: 0.0605, l_hip_pitch: 0.0527, l_knee: 0.664, l_ankle_pitch: 0.5524, l_ankle_roll: -0.0629, r_hip_yaw: -0.0161, r_hip_roll: -0.0673, r_hip_pitch: 0.4166, r_knee: 0.7742, r_ankle_pitch: 0.2987,
    r_ankle_roll: 0.0651}
- beat: 15.125
  pose: {head_pan: 0.0119, head_tilt: -0.2716, l_shoulder_pitch: -0.0363, l_shoulder_roll: 0.245, l_elbow: 1.917, r_shoulder_pitch: -0.1202, r_shoulder_roll: -0.2469, r_elbow: 1.8946, l_hip_yaw: -0.0244,
    l_hip_roll: 0.0607, l_hip_pitch: 0.0536, l_knee: 0.6641, l_ankle_pitch: 0.5521, l_ankle_roll: -0.063, r_hip_yaw: -0.0169, r_hip_roll: -0.0671, r_hip_pitch: 0.4168, r_knee: 0.7737, r_ankle_pitch: 0.2984,
    r_ankle_roll: 0.0651}
- beat: 15.25
  pose: {head_pan: 0.0115, head_tilt: -0.2714, l_shoulder_pitch: -0.0352, l_shoulder_roll: 0.2458, l_elbow: 1.9166, r_shoulder_pitch: -0.1212, r_shoulder_roll: -0.2456, r_elbow: 1.8943, l_hip_yaw: -0.0257,
    l_hip_roll: 0.061, l_hip_pitch: 0.0551, l_knee: 0.6644, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0631, r_hip_yaw: -0.0184, r_hip_roll: -0.0668, r_hip_pitch: 0.4173, r_knee: 0.7728, r_ankle_pitch: 0.2979,
    r_ankle_roll: 0.0649}
- beat: 15.375
  pose: {head_pan: 0.0109, head_tilt: -0.2711, l_shoulder_pitch: -0.0328, l_shoulder_roll: 0.2469, l_elbow: 1.9162, r_shoulder_pitch: -0.1239, r_shoulder_roll: -0.2446, r_elbow: 1.8969, l_hip_yaw: -0.0275,
    l_hip_roll: 0.0615, l_hip_pitch: 0.0573, l_knee: 0.6647, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0633, r_hip_yaw: -0.0203, r_hip_roll: -0.0664, r_hip_pitch: 0.418, r_knee: 0.7715, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.0647}
- beat: 15.5
  pose: {head_pan: 0.0105, head_tilt: -0.2709, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.2472, l_elbow: 1.9165, r_shoulder_pitch: -0.1258, r_shoulder_roll: -0.2435, r_elbow: 1.9004, l_hip_yaw: -0.0286,
    l_hip_roll: 0.0616, l_hip_pitch: 0.059, l_knee: 0.6648, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0634, r_hip_yaw: -0.0215, r_hip_roll: -0.0662, r_hip_pitch: 0.4188, r_knee: 0.7707, r_ankle_pitch: 0.2963,
    r_ankle_roll: 0.0647}
- beat: 15.625
  pose: {head_pan: 0.0103, head_tilt: -0.2707, l_shoulder_pitch: -0.0276, l_shoulder_roll: 0.2463, l_elbow: 1.9179, r_shoulder_pitch: -0.1242, r_shoulder_roll: -0.2411, r_elbow: 1.9014, l_hip_yaw: -0.0293,
    l_hip_roll: 0.0612, l_hip_pitch: 0.0603, l_knee: 0.6647, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0633, r_hip_yaw: -0.0223, r_hip_roll: -0.0666, r_hip_pitch: 0.4196, r_knee: 0.7702, r_ankle_pitch: 0.2958,
    r_ankle_roll: 0.0648}
- beat: 15.75
  pose: {head_pan: 0.01, head_tilt: -0.2702, l_shoulder_pitch: -0.0262, l_shoulder_roll: 0.2452, l_elbow: 1.9196, r_shoulder_pitch: -0.1227, r_shoulder_roll: -0.2388, r_elbow: 1.9024, l_hip_yaw: -0.03,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0613, l_knee: 0.6646, l_ankle_pitch: 0.549, l_ankle_roll: -0.0631, r_hip_yaw: -0.023, r_hip_roll: -0.0672, r_hip_pitch: 0.4203, r_knee: 0.77, r_ankle_pitch: 0.2955,
    r_ankle_roll: 0.065}
- beat: 15.875
  pose: {head_pan: 0.0099, head_tilt: -0.2698, l_shoulder_pitch: -0.0254, l_shoulder_roll: 0.2442, l_elbow: 1.9207, r_shoulder_pitch: -0.1216, r_shoulder_roll: -0.2373, r_elbow: 1.9032, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0601, l_hip_pitch: 0.0619, l_knee: 0.6644, l_ankle_pitch: 0.5487, l_ankle_roll: -0.0629, r_hip_yaw: -0.0235, r_hip_roll: -0.0677, r_hip_pitch: 0.4208, r_knee: 0.7699, r_ankle_pitch: 0.2953,
    r_ankle_roll: 0.0651}
- beat: 16
  pose: {head_pan: 0.0098, head_tilt: -0.2696, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.2436, l_elbow: 1.9214, r_shoulder_pitch: -0.1207, r_shoulder_roll: -0.2365, r_elbow: 1.9036, l_hip_yaw: -0.0307,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0622, l_knee: 0.6643, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0628, r_hip_yaw: -0.0238, r_hip_roll: -0.068, r_hip_pitch: 0.421, r_knee: 0.7699, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0652}
