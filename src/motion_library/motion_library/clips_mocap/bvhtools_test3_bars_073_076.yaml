# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_073_076
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 73-76
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0212, head_tilt: -0.2307, l_shoulder_pitch: 0.7622, l_shoulder_roll: 0.3148, l_elbow: 1.9638, r_shoulder_pitch: 0.0111, r_shoulder_roll: -0.2006, r_elbow: 0.2637, l_hip_yaw: 0.0029,
    l_hip_roll: 0.0346, l_hip_pitch: 0.0674, l_knee: 0.655, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0537, r_hip_yaw: 0.009, r_hip_roll: -0.0934, r_hip_pitch: 0.4458, r_knee: 0.7771, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0743}
- beat: 0.125
  pose: {head_pan: 0.0209, head_tilt: -0.2289, l_shoulder_pitch: 0.7617, l_shoulder_roll: 0.3147, l_elbow: 1.9669, r_shoulder_pitch: 0.0079, r_shoulder_roll: -0.199, r_elbow: 0.2654, l_hip_yaw: -0.0003,
    l_hip_roll: 0.0345, l_hip_pitch: 0.0698, l_knee: 0.6552, l_ankle_pitch: 0.5391, l_ankle_roll: -0.0537, r_hip_yaw: 0.0056, r_hip_roll: -0.0933, r_hip_pitch: 0.4464, r_knee: 0.776, r_ankle_pitch: 0.2832,
    r_ankle_roll: 0.0743}
- beat: 0.25
  pose: {head_pan: 0.0205, head_tilt: -0.2274, l_shoulder_pitch: 0.7581, l_shoulder_roll: 0.3186, l_elbow: 1.9721, r_shoulder_pitch: 0.0063, r_shoulder_roll: -0.198, r_elbow: 0.2664, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0717, l_knee: 0.6554, l_ankle_pitch: 0.5384, l_ankle_roll: -0.0539, r_hip_yaw: 0.0032, r_hip_roll: -0.0929, r_hip_pitch: 0.4468, r_knee: 0.775, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0741}
- beat: 0.375
  pose: {head_pan: 0.0201, head_tilt: -0.2269, l_shoulder_pitch: 0.7519, l_shoulder_roll: 0.3248, l_elbow: 1.9789, r_shoulder_pitch: 0.0064, r_shoulder_roll: -0.1978, r_elbow: 0.2664, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0355, l_hip_pitch: 0.0725, l_knee: 0.6555, l_ankle_pitch: 0.5382, l_ankle_roll: -0.0542, r_hip_yaw: 0.0021, r_hip_roll: -0.0923, r_hip_pitch: 0.4468, r_knee: 0.7744, r_ankle_pitch: 0.2826,
    r_ankle_roll: 0.0738}
- beat: 0.5
  pose: {head_pan: 0.0196, head_tilt: -0.2268, l_shoulder_pitch: 0.7425, l_shoulder_roll: 0.3296, l_elbow: 1.9877, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.1982, r_elbow: 0.2661, l_hip_yaw: -0.0046,
    l_hip_roll: 0.0361, l_hip_pitch: 0.0727, l_knee: 0.6557, l_ankle_pitch: 0.5382, l_ankle_roll: -0.0544, r_hip_yaw: 0.0012, r_hip_roll: -0.0918, r_hip_pitch: 0.4465, r_knee: 0.7741, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0735}
- beat: 0.625
  pose: {head_pan: 0.0192, head_tilt: -0.2266, l_shoulder_pitch: 0.7333, l_shoulder_roll: 0.3304, l_elbow: 1.9966, r_shoulder_pitch: 0.0058, r_shoulder_roll: -0.1987, r_elbow: 0.2668, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0366, l_hip_pitch: 0.0728, l_knee: 0.6559, l_ankle_pitch: 0.5384, l_ankle_roll: -0.0546, r_hip_yaw: 0.0001, r_hip_roll: -0.0912, r_hip_pitch: 0.446, r_knee: 0.7739, r_ankle_pitch: 0.283,
    r_ankle_roll: 0.0734}
- beat: 0.75
  pose: {head_pan: 0.0188, head_tilt: -0.2263, l_shoulder_pitch: 0.7292, l_shoulder_roll: 0.329, l_elbow: 2.0032, r_shoulder_pitch: 0.0038, r_shoulder_roll: -0.1993, r_elbow: 0.2693, l_hip_yaw: -0.0064,
    l_hip_roll: 0.0371, l_hip_pitch: 0.0727, l_knee: 0.6561, l_ankle_pitch: 0.5385, l_ankle_roll: -0.0547, r_hip_yaw: -0.0007, r_hip_roll: -0.0907, r_hip_pitch: 0.4454, r_knee: 0.7737, r_ankle_pitch: 0.2833,
    r_ankle_roll: 0.0732}
- beat: 0.875
  pose: {head_pan: 0.0185, head_tilt: -0.2259, l_shoulder_pitch: 0.7292, l_shoulder_roll: 0.3277, l_elbow: 2.0081, r_shoulder_pitch: 0.002, r_shoulder_roll: -0.2001, r_elbow: 0.2727, l_hip_yaw: -0.0066,
    l_hip_roll: 0.0374, l_hip_pitch: 0.0725, l_knee: 0.6563, l_ankle_pitch: 0.5387, l_ankle_roll: -0.0548, r_hip_yaw: -0.0009, r_hip_roll: -0.0904, r_hip_pitch: 0.445, r_knee: 0.7736, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0732}
- beat: 1
  pose: {head_pan: 0.0183, head_tilt: -0.2254, l_shoulder_pitch: 0.7304, l_shoulder_roll: 0.3268, l_elbow: 2.0117, r_shoulder_pitch: 0.0008, r_shoulder_roll: -0.2011, r_elbow: 0.276, l_hip_yaw: -0.0069,
    l_hip_roll: 0.0376, l_hip_pitch: 0.0724, l_knee: 0.6564, l_ankle_pitch: 0.5389, l_ankle_roll: -0.0548, r_hip_yaw: -0.0011, r_hip_roll: -0.0903, r_hip_pitch: 0.4447, r_knee: 0.7736, r_ankle_pitch: 0.2835,
    r_ankle_roll: 0.0732}
- beat: 1.125
  pose: {head_pan: 0.0181, head_tilt: -0.2246, l_shoulder_pitch: 0.7321, l_shoulder_roll: 0.3247, l_elbow: 2.0127, r_shoulder_pitch: 0.0, r_shoulder_roll: -0.2018, r_elbow: 0.279, l_hip_yaw: -0.0079, l_hip_roll: 0.0377,
    l_hip_pitch: 0.0725, l_knee: 0.6566, l_ankle_pitch: 0.5388, l_ankle_roll: -0.0548, r_hip_yaw: -0.0021, r_hip_roll: -0.0902, r_hip_pitch: 0.4444, r_knee: 0.7734, r_ankle_pitch: 0.2837, r_ankle_roll: 0.0732}
- beat: 1.25
  pose: {head_pan: 0.0178, head_tilt: -0.2233, l_shoulder_pitch: 0.7346, l_shoulder_roll: 0.3214, l_elbow: 2.011, r_shoulder_pitch: -0.0009, r_shoulder_roll: -0.2019, r_elbow: 0.2816, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0377, l_hip_pitch: 0.0731, l_knee: 0.6568, l_ankle_pitch: 0.5385, l_ankle_roll: -0.0548, r_hip_yaw: -0.004, r_hip_roll: -0.0901, r_hip_pitch: 0.4439, r_knee: 0.7731, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0732}
- beat: 1.375
  pose: {head_pan: 0.0176, head_tilt: -0.2216, l_shoulder_pitch: 0.7368, l_shoulder_roll: 0.3182, l_elbow: 2.0088, r_shoulder_pitch: -0.0021, r_shoulder_roll: -0.2015, r_elbow: 0.2834, l_hip_yaw: -0.0124,
    l_hip_roll: 0.0376, l_hip_pitch: 0.074, l_knee: 0.657, l_ankle_pitch: 0.5381, l_ankle_roll: -0.0547, r_hip_yaw: -0.0066, r_hip_roll: -0.0903, r_hip_pitch: 0.4436, r_knee: 0.7727, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0732}
- beat: 1.5
  pose: {head_pan: 0.0174, head_tilt: -0.2191, l_shoulder_pitch: 0.7377, l_shoulder_roll: 0.3165, l_elbow: 2.0076, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.2008, r_elbow: 0.2839, l_hip_yaw: -0.0156,
    l_hip_roll: 0.0373, l_hip_pitch: 0.0753, l_knee: 0.6572, l_ankle_pitch: 0.5373, l_ankle_roll: -0.0546, r_hip_yaw: -0.0099, r_hip_roll: -0.0905, r_hip_pitch: 0.4434, r_knee: 0.7723, r_ankle_pitch: 0.2842,
    r_ankle_roll: 0.0733}
- beat: 1.625
  pose: {head_pan: 0.0173, head_tilt: -0.2162, l_shoulder_pitch: 0.7366, l_shoulder_roll: 0.317, l_elbow: 2.0073, r_shoulder_pitch: -0.005, r_shoulder_roll: -0.1996, r_elbow: 0.2831, l_hip_yaw: -0.0191,
    l_hip_roll: 0.037, l_hip_pitch: 0.0769, l_knee: 0.6573, l_ankle_pitch: 0.5365, l_ankle_roll: -0.0546, r_hip_yaw: -0.0135, r_hip_roll: -0.0908, r_hip_pitch: 0.4434, r_knee: 0.7717, r_ankle_pitch: 0.2843,
    r_ankle_roll: 0.0734}
- beat: 1.75
  pose: {head_pan: 0.0172, head_tilt: -0.2138, l_shoulder_pitch: 0.7338, l_shoulder_roll: 0.3194, l_elbow: 2.0069, r_shoulder_pitch: -0.0058, r_shoulder_roll: -0.1981, r_elbow: 0.2818, l_hip_yaw: -0.0218,
    l_hip_roll: 0.0368, l_hip_pitch: 0.0781, l_knee: 0.6573, l_ankle_pitch: 0.5358, l_ankle_roll: -0.0546, r_hip_yaw: -0.0163, r_hip_roll: -0.091, r_hip_pitch: 0.4434, r_knee: 0.7714, r_ankle_pitch: 0.2844,
    r_ankle_roll: 0.0734}
- beat: 1.875
  pose: {head_pan: 0.0174, head_tilt: -0.2122, l_shoulder_pitch: 0.7311, l_shoulder_roll: 0.322, l_elbow: 2.0057, r_shoulder_pitch: -0.0056, r_shoulder_roll: -0.1964, r_elbow: 0.2802, l_hip_yaw: -0.0231,
    l_hip_roll: 0.0366, l_hip_pitch: 0.0785, l_knee: 0.6572, l_ankle_pitch: 0.5355, l_ankle_roll: -0.0546, r_hip_yaw: -0.0176, r_hip_roll: -0.0913, r_hip_pitch: 0.4435, r_knee: 0.7714, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0734}
- beat: 2
  pose: {head_pan: 0.0178, head_tilt: -0.2111, l_shoulder_pitch: 0.7311, l_shoulder_roll: 0.3228, l_elbow: 2.0039, r_shoulder_pitch: -0.0052, r_shoulder_roll: -0.1948, r_elbow: 0.2793, l_hip_yaw: -0.0232,
    l_hip_roll: 0.0362, l_hip_pitch: 0.0784, l_knee: 0.657, l_ankle_pitch: 0.5354, l_ankle_roll: -0.0545, r_hip_yaw: -0.0177, r_hip_roll: -0.0916, r_hip_pitch: 0.4435, r_knee: 0.7717, r_ankle_pitch: 0.2848,
    r_ankle_roll: 0.0735}
- beat: 2.125
  pose: {head_pan: 0.0181, head_tilt: -0.2097, l_shoulder_pitch: 0.7358, l_shoulder_roll: 0.3217, l_elbow: 2.0019, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.1936, r_elbow: 0.2809, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0358, l_hip_pitch: 0.0782, l_knee: 0.6568, l_ankle_pitch: 0.5353, l_ankle_roll: -0.0544, r_hip_yaw: -0.0174, r_hip_roll: -0.0921, r_hip_pitch: 0.4437, r_knee: 0.772, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0736}
- beat: 2.25
  pose: {head_pan: 0.0181, head_tilt: -0.2086, l_shoulder_pitch: 0.7445, l_shoulder_roll: 0.3195, l_elbow: 1.9996, r_shoulder_pitch: -0.0081, r_shoulder_roll: -0.1933, r_elbow: 0.2845, l_hip_yaw: -0.0225,
    l_hip_roll: 0.0357, l_hip_pitch: 0.078, l_knee: 0.6567, l_ankle_pitch: 0.5354, l_ankle_roll: -0.0543, r_hip_yaw: -0.0169, r_hip_roll: -0.0922, r_hip_pitch: 0.4437, r_knee: 0.7721, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0737}
- beat: 2.375
  pose: {head_pan: 0.0175, head_tilt: -0.2083, l_shoulder_pitch: 0.7581, l_shoulder_roll: 0.314, l_elbow: 1.9954, r_shoulder_pitch: -0.0093, r_shoulder_roll: -0.1937, r_elbow: 0.2879, l_hip_yaw: -0.0215,
    l_hip_roll: 0.0361, l_hip_pitch: 0.0775, l_knee: 0.657, l_ankle_pitch: 0.5358, l_ankle_roll: -0.0544, r_hip_yaw: -0.0159, r_hip_roll: -0.0918, r_hip_pitch: 0.4434, r_knee: 0.772, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0736}
- beat: 2.5
  pose: {head_pan: 0.0167, head_tilt: -0.2087, l_shoulder_pitch: 0.7782, l_shoulder_roll: 0.3019, l_elbow: 1.9879, r_shoulder_pitch: -0.0095, r_shoulder_roll: -0.1946, r_elbow: 0.2897, l_hip_yaw: -0.02,
    l_hip_roll: 0.0372, l_hip_pitch: 0.0769, l_knee: 0.6577, l_ankle_pitch: 0.5364, l_ankle_roll: -0.0546, r_hip_yaw: -0.0143, r_hip_roll: -0.0907, r_hip_pitch: 0.4428, r_knee: 0.7715, r_ankle_pitch: 0.2842,
    r_ankle_roll: 0.0734}
- beat: 2.625
  pose: {head_pan: 0.0159, head_tilt: -0.2092, l_shoulder_pitch: 0.8007, l_shoulder_roll: 0.2852, l_elbow: 1.9801, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.1953, r_elbow: 0.29, l_hip_yaw: -0.018,
    l_hip_roll: 0.0387, l_hip_pitch: 0.0763, l_knee: 0.6586, l_ankle_pitch: 0.5373, l_ankle_roll: -0.0549, r_hip_yaw: -0.0123, r_hip_roll: -0.0891, r_hip_pitch: 0.4421, r_knee: 0.7707, r_ankle_pitch: 0.2835,
    r_ankle_roll: 0.0731}
- beat: 2.75
  pose: {head_pan: 0.0155, head_tilt: -0.21, l_shoulder_pitch: 0.8173, l_shoulder_roll: 0.273, l_elbow: 1.9766, r_shoulder_pitch: -0.0071, r_shoulder_roll: -0.196, r_elbow: 0.2887, l_hip_yaw: -0.0153, l_hip_roll: 0.04,
    l_hip_pitch: 0.0753, l_knee: 0.6593, l_ankle_pitch: 0.5383, l_ankle_roll: -0.0552, r_hip_yaw: -0.0095, r_hip_roll: -0.0878, r_hip_pitch: 0.4416, r_knee: 0.7702, r_ankle_pitch: 0.2829, r_ankle_roll: 0.0728}
- beat: 2.875
  pose: {head_pan: 0.0155, head_tilt: -0.2111, l_shoulder_pitch: 0.8249, l_shoulder_roll: 0.269, l_elbow: 1.9761, r_shoulder_pitch: -0.0033, r_shoulder_roll: -0.1975, r_elbow: 0.2853, l_hip_yaw: -0.0118,
    l_hip_roll: 0.041, l_hip_pitch: 0.0738, l_knee: 0.6596, l_ankle_pitch: 0.5393, l_ankle_roll: -0.0554, r_hip_yaw: -0.0058, r_hip_roll: -0.0868, r_hip_pitch: 0.4413, r_knee: 0.7704, r_ankle_pitch: 0.2825,
    r_ankle_roll: 0.0726}
- beat: 3
  pose: {head_pan: 0.0157, head_tilt: -0.2123, l_shoulder_pitch: 0.8245, l_shoulder_roll: 0.2704, l_elbow: 1.9742, r_shoulder_pitch: 0.0019, r_shoulder_roll: -0.1995, r_elbow: 0.2814, l_hip_yaw: -0.0077,
    l_hip_roll: 0.0417, l_hip_pitch: 0.0721, l_knee: 0.6596, l_ankle_pitch: 0.5403, l_ankle_roll: -0.0556, r_hip_yaw: -0.0017, r_hip_roll: -0.0861, r_hip_pitch: 0.4413, r_knee: 0.7707, r_ankle_pitch: 0.2821,
    r_ankle_roll: 0.0723}
- beat: 3.125
  pose: {head_pan: 0.0154, head_tilt: -0.2126, l_shoulder_pitch: 0.8127, l_shoulder_roll: 0.2733, l_elbow: 1.9693, r_shoulder_pitch: 0.0059, r_shoulder_roll: -0.2005, r_elbow: 0.28, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0427, l_hip_pitch: 0.0706, l_knee: 0.6597, l_ankle_pitch: 0.5414, l_ankle_roll: -0.056, r_hip_yaw: 0.0029, r_hip_roll: -0.0851, r_hip_pitch: 0.4415, r_knee: 0.7709, r_ankle_pitch: 0.2815,
    r_ankle_roll: 0.072}
- beat: 3.25
  pose: {head_pan: 0.0147, head_tilt: -0.2118, l_shoulder_pitch: 0.7795, l_shoulder_roll: 0.2742, l_elbow: 1.962, r_shoulder_pitch: 0.0072, r_shoulder_roll: -0.1994, r_elbow: 0.2824, l_hip_yaw: 0.0022,
    l_hip_roll: 0.0442, l_hip_pitch: 0.0693, l_knee: 0.6597, l_ankle_pitch: 0.5426, l_ankle_roll: -0.0565, r_hip_yaw: 0.0083, r_hip_roll: -0.0836, r_hip_pitch: 0.4422, r_knee: 0.7708, r_ankle_pitch: 0.2807,
    r_ankle_roll: 0.0715}
- beat: 3.375
  pose: {head_pan: 0.0136, head_tilt: -0.2096, l_shoulder_pitch: 0.7169, l_shoulder_roll: 0.2678, l_elbow: 1.9407, r_shoulder_pitch: 0.0061, r_shoulder_roll: -0.196, r_elbow: 0.2876, l_hip_yaw: 0.0078,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0684, l_knee: 0.6597, l_ankle_pitch: 0.5437, l_ankle_roll: -0.0571, r_hip_yaw: 0.0139, r_hip_roll: -0.082, r_hip_pitch: 0.4431, r_knee: 0.7705, r_ankle_pitch: 0.2797,
    r_ankle_roll: 0.0709}
- beat: 3.5
  pose: {head_pan: 0.0124, head_tilt: -0.2061, l_shoulder_pitch: 0.624, l_shoulder_roll: 0.2509, l_elbow: 1.8844, r_shoulder_pitch: 0.0025, r_shoulder_roll: -0.1907, r_elbow: 0.2942, l_hip_yaw: 0.0122,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0678, l_knee: 0.6595, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0575, r_hip_yaw: 0.0183, r_hip_roll: -0.0808, r_hip_pitch: 0.4441, r_knee: 0.7702, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0705}
- beat: 3.625
  pose: {head_pan: 0.0116, head_tilt: -0.2015, l_shoulder_pitch: 0.5096, l_shoulder_roll: 0.2272, l_elbow: 1.7823, r_shoulder_pitch: -0.0065, r_shoulder_roll: -0.1841, r_elbow: 0.3032, l_hip_yaw: 0.0141,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0666, l_knee: 0.6588, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0575, r_hip_yaw: 0.0201, r_hip_roll: -0.0808, r_hip_pitch: 0.4443, r_knee: 0.771, r_ankle_pitch: 0.2796,
    r_ankle_roll: 0.0705}
- beat: 3.75
  pose: {head_pan: 0.0116, head_tilt: -0.196, l_shoulder_pitch: 0.3949, l_shoulder_roll: 0.2031, l_elbow: 1.6553, r_shoulder_pitch: -0.0217, r_shoulder_roll: -0.1778, r_elbow: 0.318, l_hip_yaw: 0.0137,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0642, l_knee: 0.6574, l_ankle_pitch: 0.5458, l_ankle_roll: -0.0571, r_hip_yaw: 0.0197, r_hip_roll: -0.0822, r_hip_pitch: 0.4436, r_knee: 0.7732, r_ankle_pitch: 0.2822,
    r_ankle_roll: 0.071}
- beat: 3.875
  pose: {head_pan: 0.0116, head_tilt: -0.1899, l_shoulder_pitch: 0.2967, l_shoulder_roll: 0.1789, l_elbow: 1.5213, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.1723, r_elbow: 0.3373, l_hip_yaw: 0.0124,
    l_hip_roll: 0.0446, l_hip_pitch: 0.0615, l_knee: 0.656, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0567, r_hip_yaw: 0.0185, r_hip_roll: -0.0834, r_hip_pitch: 0.4423, r_knee: 0.7756, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0714}
- beat: 4
  pose: {head_pan: 0.0106, head_tilt: -0.1835, l_shoulder_pitch: 0.2216, l_shoulder_roll: 0.1555, l_elbow: 1.3862, r_shoulder_pitch: -0.0523, r_shoulder_roll: -0.1663, r_elbow: 0.3532, l_hip_yaw: 0.0114,
    l_hip_roll: 0.0454, l_hip_pitch: 0.0597, l_knee: 0.6554, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0569, r_hip_yaw: 0.0175, r_hip_roll: -0.0826, r_hip_pitch: 0.4409, r_knee: 0.7766, r_ankle_pitch: 0.2875,
    r_ankle_roll: 0.0712}
- beat: 4.125
  pose: {head_pan: 0.0084, head_tilt: -0.1778, l_shoulder_pitch: 0.1675, l_shoulder_roll: 0.1377, l_elbow: 1.251, r_shoulder_pitch: -0.0594, r_shoulder_roll: -0.159, r_elbow: 0.3553, l_hip_yaw: 0.0108,
    l_hip_roll: 0.0483, l_hip_pitch: 0.059, l_knee: 0.6557, l_ankle_pitch: 0.549, l_ankle_roll: -0.0579, r_hip_yaw: 0.0169, r_hip_roll: -0.0796, r_hip_pitch: 0.4396, r_knee: 0.7759, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0702}
- beat: 4.25
  pose: {head_pan: 0.0057, head_tilt: -0.1735, l_shoulder_pitch: 0.1282, l_shoulder_roll: 0.1262, l_elbow: 1.1158, r_shoulder_pitch: -0.0624, r_shoulder_roll: -0.1536, r_elbow: 0.3449, l_hip_yaw: 0.0102,
    l_hip_roll: 0.0512, l_hip_pitch: 0.0591, l_knee: 0.6559, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0588, r_hip_yaw: 0.0162, r_hip_roll: -0.0767, r_hip_pitch: 0.4389, r_knee: 0.7749, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0692}
- beat: 4.375
  pose: {head_pan: 0.0035, head_tilt: -0.1706, l_shoulder_pitch: 0.1006, l_shoulder_roll: 0.1173, l_elbow: 0.9805, r_shoulder_pitch: -0.0629, r_shoulder_roll: -0.1529, r_elbow: 0.3314, l_hip_yaw: 0.0091,
    l_hip_roll: 0.0521, l_hip_pitch: 0.0595, l_knee: 0.6555, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0591, r_hip_yaw: 0.0149, r_hip_roll: -0.0758, r_hip_pitch: 0.4388, r_knee: 0.7745, r_ankle_pitch: 0.2901,
    r_ankle_roll: 0.0689}
- beat: 4.5
  pose: {head_pan: 0.0019, head_tilt: -0.1691, l_shoulder_pitch: 0.0768, l_shoulder_roll: 0.1116, l_elbow: 0.8453, r_shoulder_pitch: -0.0628, r_shoulder_roll: -0.1562, r_elbow: 0.3216, l_hip_yaw: 0.0066,
    l_hip_roll: 0.0519, l_hip_pitch: 0.0596, l_knee: 0.6547, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0589, r_hip_yaw: 0.0123, r_hip_roll: -0.076, r_hip_pitch: 0.4386, r_knee: 0.7748, r_ankle_pitch: 0.2916,
    r_ankle_roll: 0.0691}
- beat: 4.625
  pose: {head_pan: 0.0005, head_tilt: -0.169, l_shoulder_pitch: 0.0396, l_shoulder_roll: 0.1153, l_elbow: 0.7101, r_shoulder_pitch: -0.0654, r_shoulder_roll: -0.1594, r_elbow: 0.3157, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0524, l_hip_pitch: 0.0586, l_knee: 0.6537, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0592, r_hip_yaw: 0.0079, r_hip_roll: -0.0755, r_hip_pitch: 0.4369, r_knee: 0.7758, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0689}
- beat: 4.75
  pose: {head_pan: -0.0008, head_tilt: -0.1694, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1301, l_elbow: 0.5752, r_shoulder_pitch: -0.0703, r_shoulder_roll: -0.1605, r_elbow: 0.3097, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0541, l_hip_pitch: 0.0564, l_knee: 0.6526, l_ankle_pitch: 0.5525, l_ankle_roll: -0.06, r_hip_yaw: 0.0024, r_hip_roll: -0.0738, r_hip_pitch: 0.4341, r_knee: 0.7773, r_ankle_pitch: 0.2995,
    r_ankle_roll: 0.068}
- beat: 4.875
  pose: {head_pan: -0.0015, head_tilt: -0.1696, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.1495, l_elbow: 0.4433, r_shoulder_pitch: -0.0746, r_shoulder_roll: -0.1603, r_elbow: 0.3023, l_hip_yaw: -0.0082,
    l_hip_roll: 0.0558, l_hip_pitch: 0.0542, l_knee: 0.6512, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0611, r_hip_yaw: -0.0026, r_hip_roll: -0.0721, r_hip_pitch: 0.4316, r_knee: 0.779, r_ankle_pitch: 0.3041,
    r_ankle_roll: 0.067}
- beat: 5
  pose: {head_pan: -0.0016, head_tilt: -0.1693, l_shoulder_pitch: -0.1044, l_shoulder_roll: 0.1665, l_elbow: 0.3255, r_shoulder_pitch: -0.0762, r_shoulder_roll: -0.159, r_elbow: 0.2948, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0572, l_hip_pitch: 0.0529, l_knee: 0.65, l_ankle_pitch: 0.5545, l_ankle_roll: -0.0619, r_hip_yaw: -0.0063, r_hip_roll: -0.0708, r_hip_pitch: 0.4302, r_knee: 0.7801, r_ankle_pitch: 0.3074,
    r_ankle_roll: 0.0661}
- beat: 5.125
  pose: {head_pan: -0.0016, head_tilt: -0.1691, l_shoulder_pitch: -0.121, l_shoulder_roll: 0.1771, l_elbow: 0.2482, r_shoulder_pitch: -0.0759, r_shoulder_roll: -0.1558, r_elbow: 0.2896, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0584, l_hip_pitch: 0.0527, l_knee: 0.6495, l_ankle_pitch: 0.5549, l_ankle_roll: -0.0626, r_hip_yaw: -0.0088, r_hip_roll: -0.0695, r_hip_pitch: 0.4294, r_knee: 0.7804, r_ankle_pitch: 0.3091,
    r_ankle_roll: 0.0654}
- beat: 5.25
  pose: {head_pan: -0.0018, head_tilt: -0.1689, l_shoulder_pitch: -0.1278, l_shoulder_roll: 0.1831, l_elbow: 0.2171, r_shoulder_pitch: -0.0742, r_shoulder_roll: -0.151, r_elbow: 0.2871, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0599, l_hip_pitch: 0.0531, l_knee: 0.6498, l_ankle_pitch: 0.5551, l_ankle_roll: -0.0633, r_hip_yaw: -0.0114, r_hip_roll: -0.068, r_hip_pitch: 0.4285, r_knee: 0.7798, r_ankle_pitch: 0.3096,
    r_ankle_roll: 0.0647}
- beat: 5.375
  pose: {head_pan: -0.0023, head_tilt: -0.1687, l_shoulder_pitch: -0.1304, l_shoulder_roll: 0.1865, l_elbow: 0.2105, r_shoulder_pitch: -0.0702, r_shoulder_roll: -0.1467, r_elbow: 0.2857, l_hip_yaw: -0.0192,
    l_hip_roll: 0.0614, l_hip_pitch: 0.0542, l_knee: 0.6505, l_ankle_pitch: 0.5549, l_ankle_roll: -0.064, r_hip_yaw: -0.0139, r_hip_roll: -0.0666, r_hip_pitch: 0.4278, r_knee: 0.7787, r_ankle_pitch: 0.3095,
    r_ankle_roll: 0.0641}
- beat: 5.5
  pose: {head_pan: -0.0027, head_tilt: -0.1682, l_shoulder_pitch: -0.1301, l_shoulder_roll: 0.1877, l_elbow: 0.212, r_shoulder_pitch: -0.0635, r_shoulder_roll: -0.1443, r_elbow: 0.2838, l_hip_yaw: -0.0212,
    l_hip_roll: 0.0625, l_hip_pitch: 0.0558, l_knee: 0.6513, l_ankle_pitch: 0.5545, l_ankle_roll: -0.0644, r_hip_yaw: -0.016, r_hip_roll: -0.0654, r_hip_pitch: 0.4276, r_knee: 0.7774, r_ankle_pitch: 0.3088,
    r_ankle_roll: 0.0636}
- beat: 5.625
  pose: {head_pan: -0.0029, head_tilt: -0.1671, l_shoulder_pitch: -0.1282, l_shoulder_roll: 0.1867, l_elbow: 0.2193, r_shoulder_pitch: -0.0553, r_shoulder_roll: -0.143, r_elbow: 0.2806, l_hip_yaw: -0.0225,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0577, l_knee: 0.6519, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0646, r_hip_yaw: -0.0174, r_hip_roll: -0.0648, r_hip_pitch: 0.4281, r_knee: 0.776, r_ankle_pitch: 0.3076,
    r_ankle_roll: 0.0635}
- beat: 5.75
  pose: {head_pan: -0.0032, head_tilt: -0.165, l_shoulder_pitch: -0.1256, l_shoulder_roll: 0.1836, l_elbow: 0.2324, r_shoulder_pitch: -0.0471, r_shoulder_roll: -0.1414, r_elbow: 0.277, l_hip_yaw: -0.0236,
    l_hip_roll: 0.0633, l_hip_pitch: 0.0599, l_knee: 0.6524, l_ankle_pitch: 0.5531, l_ankle_roll: -0.0646, r_hip_yaw: -0.0185, r_hip_roll: -0.0646, r_hip_pitch: 0.4289, r_knee: 0.7746, r_ankle_pitch: 0.3063,
    r_ankle_roll: 0.0634}
- beat: 5.875
  pose: {head_pan: -0.0036, head_tilt: -0.1623, l_shoulder_pitch: -0.122, l_shoulder_roll: 0.1788, l_elbow: 0.2509, r_shoulder_pitch: -0.0392, r_shoulder_roll: -0.1393, r_elbow: 0.2743, l_hip_yaw: -0.0248,
    l_hip_roll: 0.0631, l_hip_pitch: 0.062, l_knee: 0.6528, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0644, r_hip_yaw: -0.0199, r_hip_roll: -0.0648, r_hip_pitch: 0.4297, r_knee: 0.7734, r_ankle_pitch: 0.3051,
    r_ankle_roll: 0.0636}
- beat: 6
  pose: {head_pan: -0.0039, head_tilt: -0.1597, l_shoulder_pitch: -0.1177, l_shoulder_roll: 0.1726, l_elbow: 0.2806, r_shoulder_pitch: -0.0314, r_shoulder_roll: -0.1379, r_elbow: 0.2738, l_hip_yaw: -0.0261,
    l_hip_roll: 0.0626, l_hip_pitch: 0.0638, l_knee: 0.6533, l_ankle_pitch: 0.5514, l_ankle_roll: -0.0642, r_hip_yaw: -0.0212, r_hip_roll: -0.0653, r_hip_pitch: 0.4304, r_knee: 0.7724, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0638}
- beat: 6.125
  pose: {head_pan: -0.0041, head_tilt: -0.1575, l_shoulder_pitch: -0.1121, l_shoulder_roll: 0.1657, l_elbow: 0.3325, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.1379, r_elbow: 0.2751, l_hip_yaw: -0.0267,
    l_hip_roll: 0.0619, l_hip_pitch: 0.0658, l_knee: 0.6539, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0637, r_hip_yaw: -0.0219, r_hip_roll: -0.066, r_hip_pitch: 0.4312, r_knee: 0.7713, r_ankle_pitch: 0.3024,
    r_ankle_roll: 0.0642}
- beat: 6.25
  pose: {head_pan: -0.0044, head_tilt: -0.1554, l_shoulder_pitch: -0.1035, l_shoulder_roll: 0.1598, l_elbow: 0.3993, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.1383, r_elbow: 0.2773, l_hip_yaw: -0.0271,
    l_hip_roll: 0.0614, l_hip_pitch: 0.0685, l_knee: 0.6547, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0634, r_hip_yaw: -0.0223, r_hip_roll: -0.0665, r_hip_pitch: 0.4326, r_knee: 0.7698, r_ankle_pitch: 0.3001,
    r_ankle_roll: 0.0645}
- beat: 6.375
  pose: {head_pan: -0.0051, head_tilt: -0.1532, l_shoulder_pitch: -0.0905, l_shoulder_roll: 0.1555, l_elbow: 0.4603, r_shoulder_pitch: -0.0086, r_shoulder_roll: -0.1377, r_elbow: 0.2797, l_hip_yaw: -0.0278,
    l_hip_roll: 0.0614, l_hip_pitch: 0.0717, l_knee: 0.6557, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0633, r_hip_yaw: -0.0232, r_hip_roll: -0.0664, r_hip_pitch: 0.434, r_knee: 0.7677, r_ankle_pitch: 0.2975,
    r_ankle_roll: 0.0646}
- beat: 6.5
  pose: {head_pan: -0.006, head_tilt: -0.1512, l_shoulder_pitch: -0.0734, l_shoulder_roll: 0.1523, l_elbow: 0.5013, r_shoulder_pitch: -0.003, r_shoulder_roll: -0.1355, r_elbow: 0.2806, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0618, l_hip_pitch: 0.0747, l_knee: 0.6568, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0634, r_hip_yaw: -0.0246, r_hip_roll: -0.066, r_hip_pitch: 0.435, r_knee: 0.7657, r_ankle_pitch: 0.2954,
    r_ankle_roll: 0.0645}
- beat: 6.625
  pose: {head_pan: -0.0071, head_tilt: -0.1497, l_shoulder_pitch: -0.0537, l_shoulder_roll: 0.1495, l_elbow: 0.5188, r_shoulder_pitch: 0.0006, r_shoulder_roll: -0.1322, r_elbow: 0.2779, l_hip_yaw: -0.0309,
    l_hip_roll: 0.0621, l_hip_pitch: 0.0764, l_knee: 0.6577, l_ankle_pitch: 0.546, l_ankle_roll: -0.0635, r_hip_yaw: -0.0264, r_hip_roll: -0.0657, r_hip_pitch: 0.435, r_knee: 0.7645, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0644}
- beat: 6.75
  pose: {head_pan: -0.0081, head_tilt: -0.1489, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.1476, l_elbow: 0.5189, r_shoulder_pitch: 0.0027, r_shoulder_roll: -0.1292, r_elbow: 0.273, l_hip_yaw: -0.0331,
    l_hip_roll: 0.0622, l_hip_pitch: 0.077, l_knee: 0.6584, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0636, r_hip_yaw: -0.0285, r_hip_roll: -0.0656, r_hip_pitch: 0.4342, r_knee: 0.764, r_ankle_pitch: 0.2939,
    r_ankle_roll: 0.0643}
- beat: 6.875
  pose: {head_pan: -0.0092, head_tilt: -0.1485, l_shoulder_pitch: -0.0154, l_shoulder_roll: 0.1471, l_elbow: 0.5082, r_shoulder_pitch: 0.0038, r_shoulder_roll: -0.1274, r_elbow: 0.2691, l_hip_yaw: -0.0357,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0773, l_knee: 0.659, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0636, r_hip_yaw: -0.0311, r_hip_roll: -0.0656, r_hip_pitch: 0.4331, r_knee: 0.7637, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0643}
- beat: 7
  pose: {head_pan: -0.0103, head_tilt: -0.1484, l_shoulder_pitch: -0.0007, l_shoulder_roll: 0.1481, l_elbow: 0.4917, r_shoulder_pitch: 0.0041, r_shoulder_roll: -0.127, r_elbow: 0.2671, l_hip_yaw: -0.0389,
    l_hip_roll: 0.0625, l_hip_pitch: 0.0776, l_knee: 0.6596, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0637, r_hip_yaw: -0.0342, r_hip_roll: -0.0654, r_hip_pitch: 0.4319, r_knee: 0.7635, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0643}
- beat: 7.125
  pose: {head_pan: -0.0112, head_tilt: -0.148, l_shoulder_pitch: 0.0091, l_shoulder_roll: 0.1509, l_elbow: 0.4709, r_shoulder_pitch: 0.0039, r_shoulder_roll: -0.127, r_elbow: 0.2656, l_hip_yaw: -0.0422,
    l_hip_roll: 0.0629, l_hip_pitch: 0.0782, l_knee: 0.6601, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0639, r_hip_yaw: -0.0374, r_hip_roll: -0.065, r_hip_pitch: 0.4308, r_knee: 0.7631, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0641}
- beat: 7.25
  pose: {head_pan: -0.0117, head_tilt: -0.1472, l_shoulder_pitch: 0.0118, l_shoulder_roll: 0.1551, l_elbow: 0.4436, r_shoulder_pitch: 0.0031, r_shoulder_roll: -0.1264, r_elbow: 0.2635, l_hip_yaw: -0.0448,
    l_hip_roll: 0.0636, l_hip_pitch: 0.0785, l_knee: 0.6604, l_ankle_pitch: 0.5445, l_ankle_roll: -0.0642, r_hip_yaw: -0.04, r_hip_roll: -0.0644, r_hip_pitch: 0.43, r_knee: 0.7628, r_ankle_pitch: 0.2955,
    r_ankle_roll: 0.0638}
- beat: 7.375
  pose: {head_pan: -0.0116, head_tilt: -0.1464, l_shoulder_pitch: 0.0044, l_shoulder_roll: 0.1597, l_elbow: 0.4101, r_shoulder_pitch: 0.0009, r_shoulder_roll: -0.1259, r_elbow: 0.261, l_hip_yaw: -0.0467,
    l_hip_roll: 0.064, l_hip_pitch: 0.0779, l_knee: 0.6602, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0645, r_hip_yaw: -0.0419, r_hip_roll: -0.064, r_hip_pitch: 0.429, r_knee: 0.7631, r_ankle_pitch: 0.2967,
    r_ankle_roll: 0.0636}
- beat: 7.5
  pose: {head_pan: -0.011, head_tilt: -0.1459, l_shoulder_pitch: -0.0132, l_shoulder_roll: 0.1638, l_elbow: 0.3759, r_shoulder_pitch: -0.0028, r_shoulder_roll: -0.1265, r_elbow: 0.2586, l_hip_yaw: -0.0485,
    l_hip_roll: 0.0642, l_hip_pitch: 0.0764, l_knee: 0.6597, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0646, r_hip_yaw: -0.0437, r_hip_roll: -0.0639, r_hip_pitch: 0.4276, r_knee: 0.7641, r_ankle_pitch: 0.2987,
    r_ankle_roll: 0.0635}
- beat: 7.625
  pose: {head_pan: -0.01, head_tilt: -0.1462, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1672, l_elbow: 0.3475, r_shoulder_pitch: -0.0069, r_shoulder_roll: -0.1283, r_elbow: 0.2554, l_hip_yaw: -0.0509,
    l_hip_roll: 0.064, l_hip_pitch: 0.0745, l_knee: 0.6591, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0646, r_hip_yaw: -0.046, r_hip_roll: -0.064, r_hip_pitch: 0.4258, r_knee: 0.7654, r_ankle_pitch: 0.3013,
    r_ankle_roll: 0.0636}
- beat: 7.75
  pose: {head_pan: -0.0088, head_tilt: -0.1473, l_shoulder_pitch: -0.0578, l_shoulder_roll: 0.1705, l_elbow: 0.3239, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.1303, r_elbow: 0.2507, l_hip_yaw: -0.0535,
    l_hip_roll: 0.0637, l_hip_pitch: 0.0725, l_knee: 0.6585, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0645, r_hip_yaw: -0.0485, r_hip_roll: -0.0644, r_hip_pitch: 0.4238, r_knee: 0.7669, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0638}
- beat: 7.875
  pose: {head_pan: -0.0076, head_tilt: -0.1491, l_shoulder_pitch: -0.0725, l_shoulder_roll: 0.1736, l_elbow: 0.3015, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.1323, r_elbow: 0.2446, l_hip_yaw: -0.0554,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0704, l_knee: 0.658, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0643, r_hip_yaw: -0.0503, r_hip_roll: -0.065, r_hip_pitch: 0.4221, r_knee: 0.7683, r_ankle_pitch: 0.3062,
    r_ankle_roll: 0.064}
- beat: 8
  pose: {head_pan: -0.0065, head_tilt: -0.1511, l_shoulder_pitch: -0.08, l_shoulder_roll: 0.1764, l_elbow: 0.2799, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1348, r_elbow: 0.2384, l_hip_yaw: -0.0561,
    l_hip_roll: 0.0624, l_hip_pitch: 0.0683, l_knee: 0.6574, l_ankle_pitch: 0.5481, l_ankle_roll: -0.064, r_hip_yaw: -0.0509, r_hip_roll: -0.0658, r_hip_pitch: 0.4208, r_knee: 0.7699, r_ankle_pitch: 0.3081,
    r_ankle_roll: 0.0643}
- beat: 8.125
  pose: {head_pan: -0.0055, head_tilt: -0.1533, l_shoulder_pitch: -0.0827, l_shoulder_roll: 0.1787, l_elbow: 0.2615, r_shoulder_pitch: -0.0243, r_shoulder_roll: -0.1381, r_elbow: 0.2335, l_hip_yaw: -0.0554,
    l_hip_roll: 0.0614, l_hip_pitch: 0.066, l_knee: 0.6566, l_ankle_pitch: 0.5488, l_ankle_roll: -0.0637, r_hip_yaw: -0.0501, r_hip_roll: -0.0668, r_hip_pitch: 0.4199, r_knee: 0.7716, r_ankle_pitch: 0.3098,
    r_ankle_roll: 0.0646}
- beat: 8.25
  pose: {head_pan: -0.0043, head_tilt: -0.1556, l_shoulder_pitch: -0.0839, l_shoulder_roll: 0.181, l_elbow: 0.2481, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.1417, r_elbow: 0.2315, l_hip_yaw: -0.0543,
    l_hip_roll: 0.0604, l_hip_pitch: 0.0636, l_knee: 0.6559, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0633, r_hip_yaw: -0.0488, r_hip_roll: -0.0678, r_hip_pitch: 0.4191, r_knee: 0.7733, r_ankle_pitch: 0.3113,
    r_ankle_roll: 0.065}
- beat: 8.375
  pose: {head_pan: -0.0032, head_tilt: -0.1581, l_shoulder_pitch: -0.085, l_shoulder_roll: 0.1832, l_elbow: 0.2412, r_shoulder_pitch: -0.0365, r_shoulder_roll: -0.1457, r_elbow: 0.2329, l_hip_yaw: -0.0532,
    l_hip_roll: 0.0596, l_hip_pitch: 0.0617, l_knee: 0.6554, l_ankle_pitch: 0.5501, l_ankle_roll: -0.063, r_hip_yaw: -0.0476, r_hip_roll: -0.0686, r_hip_pitch: 0.4186, r_knee: 0.7746, r_ankle_pitch: 0.3124,
    r_ankle_roll: 0.0653}
- beat: 8.5
  pose: {head_pan: -0.0019, head_tilt: -0.1606, l_shoulder_pitch: -0.0862, l_shoulder_roll: 0.1844, l_elbow: 0.244, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.1501, r_elbow: 0.237, l_hip_yaw: -0.0518,
    l_hip_roll: 0.0591, l_hip_pitch: 0.0606, l_knee: 0.6551, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0628, r_hip_yaw: -0.0462, r_hip_roll: -0.0691, r_hip_pitch: 0.4185, r_knee: 0.7754, r_ankle_pitch: 0.3127,
    r_ankle_roll: 0.0655}
- beat: 8.625
  pose: {head_pan: -0.0004, head_tilt: -0.1629, l_shoulder_pitch: -0.0874, l_shoulder_roll: 0.1831, l_elbow: 0.2588, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.1547, r_elbow: 0.2412, l_hip_yaw: -0.05,
    l_hip_roll: 0.0583, l_hip_pitch: 0.0601, l_knee: 0.6548, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0624, r_hip_yaw: -0.0443, r_hip_roll: -0.0699, r_hip_pitch: 0.4191, r_knee: 0.7758, r_ankle_pitch: 0.3125,
    r_ankle_roll: 0.0659}
- beat: 8.75
  pose: {head_pan: 0.0011, head_tilt: -0.1643, l_shoulder_pitch: -0.0868, l_shoulder_roll: 0.1794, l_elbow: 0.2794, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.1593, r_elbow: 0.245, l_hip_yaw: -0.0484,
    l_hip_roll: 0.057, l_hip_pitch: 0.0598, l_knee: 0.6544, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0618, r_hip_yaw: -0.0428, r_hip_roll: -0.0712, r_hip_pitch: 0.4198, r_knee: 0.7764, r_ankle_pitch: 0.3124,
    r_ankle_roll: 0.0665}
- beat: 8.875
  pose: {head_pan: 0.0022, head_tilt: -0.1649, l_shoulder_pitch: -0.0831, l_shoulder_roll: 0.1743, l_elbow: 0.2984, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.1642, r_elbow: 0.2513, l_hip_yaw: -0.0476,
    l_hip_roll: 0.0556, l_hip_pitch: 0.0595, l_knee: 0.6541, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0612, r_hip_yaw: -0.0419, r_hip_roll: -0.0725, r_hip_pitch: 0.4201, r_knee: 0.777, r_ankle_pitch: 0.3124,
    r_ankle_roll: 0.0671}
- beat: 9
  pose: {head_pan: 0.0026, head_tilt: -0.165, l_shoulder_pitch: -0.0767, l_shoulder_roll: 0.1682, l_elbow: 0.3135, r_shoulder_pitch: -0.0563, r_shoulder_roll: -0.1687, r_elbow: 0.2609, l_hip_yaw: -0.0469,
    l_hip_roll: 0.0546, l_hip_pitch: 0.0587, l_knee: 0.654, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0606, r_hip_yaw: -0.0411, r_hip_roll: -0.0735, r_hip_pitch: 0.4199, r_knee: 0.7775, r_ankle_pitch: 0.3125,
    r_ankle_roll: 0.0677}
- beat: 9.125
  pose: {head_pan: 0.0028, head_tilt: -0.1655, l_shoulder_pitch: -0.0689, l_shoulder_roll: 0.1612, l_elbow: 0.327, r_shoulder_pitch: -0.0623, r_shoulder_roll: -0.1716, r_elbow: 0.2688, l_hip_yaw: -0.0457,
    l_hip_roll: 0.0537, l_hip_pitch: 0.0576, l_knee: 0.654, l_ankle_pitch: 0.5506, l_ankle_roll: -0.0601, r_hip_yaw: -0.0398, r_hip_roll: -0.0745, r_hip_pitch: 0.4197, r_knee: 0.7782, r_ankle_pitch: 0.3127,
    r_ankle_roll: 0.0682}
- beat: 9.25
  pose: {head_pan: 0.0034, head_tilt: -0.1659, l_shoulder_pitch: -0.0602, l_shoulder_roll: 0.1542, l_elbow: 0.3401, r_shoulder_pitch: -0.0634, r_shoulder_roll: -0.1722, r_elbow: 0.2705, l_hip_yaw: -0.0435,
    l_hip_roll: 0.0523, l_hip_pitch: 0.057, l_knee: 0.6536, l_ankle_pitch: 0.5506, l_ankle_roll: -0.0595, r_hip_yaw: -0.0376, r_hip_roll: -0.0758, r_hip_pitch: 0.4203, r_knee: 0.7789, r_ankle_pitch: 0.3124,
    r_ankle_roll: 0.0687}
- beat: 9.375
  pose: {head_pan: 0.0044, head_tilt: -0.166, l_shoulder_pitch: -0.05, l_shoulder_roll: 0.1475, l_elbow: 0.3499, r_shoulder_pitch: -0.0597, r_shoulder_roll: -0.1711, r_elbow: 0.2669, l_hip_yaw: -0.0406,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0572, l_knee: 0.6531, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0589, r_hip_yaw: -0.0347, r_hip_roll: -0.0774, r_hip_pitch: 0.4221, r_knee: 0.7793, r_ankle_pitch: 0.3114,
    r_ankle_roll: 0.0693}
- beat: 9.5
  pose: {head_pan: 0.0055, head_tilt: -0.1662, l_shoulder_pitch: -0.0379, l_shoulder_roll: 0.1404, l_elbow: 0.3527, r_shoulder_pitch: -0.0529, r_shoulder_roll: -0.1687, r_elbow: 0.2597, l_hip_yaw: -0.0374,
    l_hip_roll: 0.0493, l_hip_pitch: 0.058, l_knee: 0.6526, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0583, r_hip_yaw: -0.0316, r_hip_roll: -0.0788, r_hip_pitch: 0.4243, r_knee: 0.7795, r_ankle_pitch: 0.31,
    r_ankle_roll: 0.0699}
- beat: 9.625
  pose: {head_pan: 0.0063, head_tilt: -0.1669, l_shoulder_pitch: -0.0245, l_shoulder_roll: 0.1338, l_elbow: 0.3464, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.1654, r_elbow: 0.2495, l_hip_yaw: -0.0353,
    l_hip_roll: 0.0483, l_hip_pitch: 0.0588, l_knee: 0.6523, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0579, r_hip_yaw: -0.0296, r_hip_roll: -0.0798, r_hip_pitch: 0.4259, r_knee: 0.7795, r_ankle_pitch: 0.3089,
    r_ankle_roll: 0.0702}
- beat: 9.75
  pose: {head_pan: 0.0068, head_tilt: -0.1673, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.1299, l_elbow: 0.334, r_shoulder_pitch: -0.0382, r_shoulder_roll: -0.1622, r_elbow: 0.2385, l_hip_yaw: -0.035,
    l_hip_roll: 0.0476, l_hip_pitch: 0.0599, l_knee: 0.6522, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0577, r_hip_yaw: -0.0294, r_hip_roll: -0.0805, r_hip_pitch: 0.427, r_knee: 0.7792, r_ankle_pitch: 0.308,
    r_ankle_roll: 0.0704}
- beat: 9.875
  pose: {head_pan: 0.007, head_tilt: -0.1669, l_shoulder_pitch: 0.0003, l_shoulder_roll: 0.1293, l_elbow: 0.3215, r_shoulder_pitch: -0.0334, r_shoulder_roll: -0.1605, r_elbow: 0.2303, l_hip_yaw: -0.036,
    l_hip_roll: 0.047, l_hip_pitch: 0.0615, l_knee: 0.6523, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0576, r_hip_yaw: -0.0304, r_hip_roll: -0.081, r_hip_pitch: 0.4279, r_knee: 0.7786, r_ankle_pitch: 0.3072,
    r_ankle_roll: 0.0706}
- beat: 10
  pose: {head_pan: 0.0073, head_tilt: -0.1656, l_shoulder_pitch: 0.0084, l_shoulder_roll: 0.1312, l_elbow: 0.3148, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.161, r_elbow: 0.2277, l_hip_yaw: -0.037,
    l_hip_roll: 0.0464, l_hip_pitch: 0.0635, l_knee: 0.6522, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0574, r_hip_yaw: -0.0316, r_hip_roll: -0.0816, r_hip_pitch: 0.4292, r_knee: 0.7779, r_ankle_pitch: 0.3063,
    r_ankle_roll: 0.0707}
- beat: 10.125
  pose: {head_pan: 0.0078, head_tilt: -0.1645, l_shoulder_pitch: 0.0115, l_shoulder_roll: 0.134, l_elbow: 0.3161, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1634, r_elbow: 0.2307, l_hip_yaw: -0.0372,
    l_hip_roll: 0.0456, l_hip_pitch: 0.065, l_knee: 0.6518, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0571, r_hip_yaw: -0.0319, r_hip_roll: -0.0825, r_hip_pitch: 0.4306, r_knee: 0.7776, r_ankle_pitch: 0.3056,
    r_ankle_roll: 0.071}
- beat: 10.25
  pose: {head_pan: 0.0083, head_tilt: -0.1637, l_shoulder_pitch: 0.0112, l_shoulder_roll: 0.137, l_elbow: 0.3196, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.1666, r_elbow: 0.2353, l_hip_yaw: -0.0364,
    l_hip_roll: 0.0448, l_hip_pitch: 0.0661, l_knee: 0.6514, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0568, r_hip_yaw: -0.0312, r_hip_roll: -0.0832, r_hip_pitch: 0.4321, r_knee: 0.7774, r_ankle_pitch: 0.3048,
    r_ankle_roll: 0.0713}
- beat: 10.375
  pose: {head_pan: 0.0085, head_tilt: -0.163, l_shoulder_pitch: 0.0096, l_shoulder_roll: 0.1401, l_elbow: 0.3203, r_shoulder_pitch: -0.0262, r_shoulder_roll: -0.1693, r_elbow: 0.2384, l_hip_yaw: -0.0349,
    l_hip_roll: 0.0445, l_hip_pitch: 0.0667, l_knee: 0.6512, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0568, r_hip_yaw: -0.0298, r_hip_roll: -0.0835, r_hip_pitch: 0.4332, r_knee: 0.7773, r_ankle_pitch: 0.3042,
    r_ankle_roll: 0.0713}
- beat: 10.5
  pose: {head_pan: 0.0087, head_tilt: -0.1624, l_shoulder_pitch: 0.007, l_shoulder_roll: 0.1436, l_elbow: 0.3176, r_shoulder_pitch: -0.0233, r_shoulder_roll: -0.1711, r_elbow: 0.2386, l_hip_yaw: -0.033,
    l_hip_roll: 0.0449, l_hip_pitch: 0.0664, l_knee: 0.6511, l_ankle_pitch: 0.545, l_ankle_roll: -0.057, r_hip_yaw: -0.0279, r_hip_roll: -0.0831, r_hip_pitch: 0.4337, r_knee: 0.7773, r_ankle_pitch: 0.3038,
    r_ankle_roll: 0.0711}
- beat: 10.625
  pose: {head_pan: 0.0088, head_tilt: -0.1624, l_shoulder_pitch: 0.0025, l_shoulder_roll: 0.148, l_elbow: 0.315, r_shoulder_pitch: -0.0203, r_shoulder_roll: -0.1723, r_elbow: 0.2352, l_hip_yaw: -0.0316,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0653, l_knee: 0.6512, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0573, r_hip_yaw: -0.0264, r_hip_roll: -0.0822, r_hip_pitch: 0.4332, r_knee: 0.7775, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.0708}
- beat: 10.75
  pose: {head_pan: 0.0088, head_tilt: -0.1629, l_shoulder_pitch: -0.0043, l_shoulder_roll: 0.1526, l_elbow: 0.3161, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.1731, r_elbow: 0.2303, l_hip_yaw: -0.0313,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0639, l_knee: 0.6516, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0579, r_hip_yaw: -0.026, r_hip_roll: -0.0808, r_hip_pitch: 0.4318, r_knee: 0.7777, r_ankle_pitch: 0.3046,
    r_ankle_roll: 0.0702}
- beat: 10.875
  pose: {head_pan: 0.0086, head_tilt: -0.1639, l_shoulder_pitch: -0.0133, l_shoulder_roll: 0.1564, l_elbow: 0.3198, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.1738, r_elbow: 0.2282, l_hip_yaw: -0.032,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0625, l_knee: 0.6521, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0584, r_hip_yaw: -0.0266, r_hip_roll: -0.0793, r_hip_pitch: 0.4299, r_knee: 0.7777, r_ankle_pitch: 0.3055,
    r_ankle_roll: 0.0697}
- beat: 11
  pose: {head_pan: 0.0086, head_tilt: -0.1654, l_shoulder_pitch: -0.0235, l_shoulder_roll: 0.1586, l_elbow: 0.3231, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1741, r_elbow: 0.2313, l_hip_yaw: -0.033,
    l_hip_roll: 0.0499, l_hip_pitch: 0.0608, l_knee: 0.6525, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0589, r_hip_yaw: -0.0275, r_hip_roll: -0.078, r_hip_pitch: 0.4279, r_knee: 0.778, r_ankle_pitch: 0.3067,
    r_ankle_roll: 0.0692}
- beat: 11.125
  pose: {head_pan: 0.0088, head_tilt: -0.1668, l_shoulder_pitch: -0.0328, l_shoulder_roll: 0.1596, l_elbow: 0.3236, r_shoulder_pitch: -0.0245, r_shoulder_roll: -0.1736, r_elbow: 0.2381, l_hip_yaw: -0.0336,
    l_hip_roll: 0.0508, l_hip_pitch: 0.0594, l_knee: 0.6527, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0592, r_hip_yaw: -0.028, r_hip_roll: -0.0772, r_hip_pitch: 0.4264, r_knee: 0.7784, r_ankle_pitch: 0.3077,
    r_ankle_roll: 0.0689}
- beat: 11.25
  pose: {head_pan: 0.0093, head_tilt: -0.1673, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.1605, l_elbow: 0.3214, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.1716, r_elbow: 0.2442, l_hip_yaw: -0.0341,
    l_hip_roll: 0.052, l_hip_pitch: 0.0595, l_knee: 0.6531, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0596, r_hip_yaw: -0.0284, r_hip_roll: -0.076, r_hip_pitch: 0.4259, r_knee: 0.7779, r_ankle_pitch: 0.3078,
    r_ankle_roll: 0.0685}
- beat: 11.375
  pose: {head_pan: 0.0096, head_tilt: -0.1668, l_shoulder_pitch: -0.041, l_shoulder_roll: 0.1617, l_elbow: 0.3166, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1677, r_elbow: 0.2475, l_hip_yaw: -0.0346,
    l_hip_roll: 0.0542, l_hip_pitch: 0.0608, l_knee: 0.6539, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0605, r_hip_yaw: -0.029, r_hip_roll: -0.0738, r_hip_pitch: 0.4259, r_knee: 0.7763, r_ankle_pitch: 0.3068,
    r_ankle_roll: 0.0676}
- beat: 11.5
  pose: {head_pan: 0.01, head_tilt: -0.1664, l_shoulder_pitch: -0.0406, l_shoulder_roll: 0.1634, l_elbow: 0.3101, r_shoulder_pitch: -0.0221, r_shoulder_roll: -0.1623, r_elbow: 0.2476, l_hip_yaw: -0.0351,
    l_hip_roll: 0.057, l_hip_pitch: 0.0619, l_knee: 0.655, l_ankle_pitch: 0.5499, l_ankle_roll: -0.0615, r_hip_yaw: -0.0296, r_hip_roll: -0.071, r_hip_pitch: 0.4255, r_knee: 0.7745, r_ankle_pitch: 0.3059,
    r_ankle_roll: 0.0665}
- beat: 11.625
  pose: {head_pan: 0.0107, head_tilt: -0.167, l_shoulder_pitch: -0.0389, l_shoulder_roll: 0.165, l_elbow: 0.3058, r_shoulder_pitch: -0.0186, r_shoulder_roll: -0.1572, r_elbow: 0.2462, l_hip_yaw: -0.0353,
    l_hip_roll: 0.0595, l_hip_pitch: 0.0616, l_knee: 0.656, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0625, r_hip_yaw: -0.0297, r_hip_roll: -0.0684, r_hip_pitch: 0.4242, r_knee: 0.7735, r_ankle_pitch: 0.3056,
    r_ankle_roll: 0.0655}
- beat: 11.75
  pose: {head_pan: 0.0117, head_tilt: -0.1684, l_shoulder_pitch: -0.0373, l_shoulder_roll: 0.1656, l_elbow: 0.3094, r_shoulder_pitch: -0.0151, r_shoulder_roll: -0.1546, r_elbow: 0.2472, l_hip_yaw: -0.0352,
    l_hip_roll: 0.0614, l_hip_pitch: 0.0606, l_knee: 0.6569, l_ankle_pitch: 0.5515, l_ankle_roll: -0.0633, r_hip_yaw: -0.0295, r_hip_roll: -0.0665, r_hip_pitch: 0.4226, r_knee: 0.7731, r_ankle_pitch: 0.3056,
    r_ankle_roll: 0.0648}
- beat: 11.875
  pose: {head_pan: 0.0127, head_tilt: -0.1697, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.1644, l_elbow: 0.3253, r_shoulder_pitch: -0.0128, r_shoulder_roll: -0.1556, r_elbow: 0.2526, l_hip_yaw: -0.0351,
    l_hip_roll: 0.0628, l_hip_pitch: 0.0596, l_knee: 0.6578, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0637, r_hip_yaw: -0.0292, r_hip_roll: -0.0651, r_hip_pitch: 0.4211, r_knee: 0.7727, r_ankle_pitch: 0.3056,
    r_ankle_roll: 0.0644}
- beat: 12
  pose: {head_pan: 0.0135, head_tilt: -0.171, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.1601, l_elbow: 0.3599, r_shoulder_pitch: -0.013, r_shoulder_roll: -0.1597, r_elbow: 0.2619, l_hip_yaw: -0.035,
    l_hip_roll: 0.0641, l_hip_pitch: 0.059, l_knee: 0.659, l_ankle_pitch: 0.5529, l_ankle_roll: -0.0639, r_hip_yaw: -0.029, r_hip_roll: -0.0638, r_hip_pitch: 0.4197, r_knee: 0.7719, r_ankle_pitch: 0.3052,
    r_ankle_roll: 0.0642}
- beat: 12.125
  pose: {head_pan: 0.014, head_tilt: -0.1723, l_shoulder_pitch: -0.0255, l_shoulder_roll: 0.1525, l_elbow: 0.4251, r_shoulder_pitch: -0.0171, r_shoulder_roll: -0.1653, r_elbow: 0.2722, l_hip_yaw: -0.035,
    l_hip_roll: 0.0658, l_hip_pitch: 0.059, l_knee: 0.6607, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0642, r_hip_yaw: -0.0288, r_hip_roll: -0.0622, r_hip_pitch: 0.4182, r_knee: 0.7706, r_ankle_pitch: 0.3042,
    r_ankle_roll: 0.0639}
- beat: 12.25
  pose: {head_pan: 0.0143, head_tilt: -0.1739, l_shoulder_pitch: -0.0113, l_shoulder_roll: 0.1454, l_elbow: 0.5212, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.1705, r_elbow: 0.279, l_hip_yaw: -0.0357,
    l_hip_roll: 0.0674, l_hip_pitch: 0.0595, l_knee: 0.6626, l_ankle_pitch: 0.5538, l_ankle_roll: -0.0644, r_hip_yaw: -0.0294, r_hip_roll: -0.0606, r_hip_pitch: 0.4168, r_knee: 0.7688, r_ankle_pitch: 0.3027,
    r_ankle_roll: 0.0637}
- beat: 12.375
  pose: {head_pan: 0.0144, head_tilt: -0.1761, l_shoulder_pitch: 0.006, l_shoulder_roll: 0.1439, l_elbow: 0.638, r_shoulder_pitch: -0.0298, r_shoulder_roll: -0.1751, r_elbow: 0.2811, l_hip_yaw: -0.0374,
    l_hip_roll: 0.0684, l_hip_pitch: 0.0606, l_knee: 0.6644, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0646, r_hip_yaw: -0.031, r_hip_roll: -0.0595, r_hip_pitch: 0.4156, r_knee: 0.7672, r_ankle_pitch: 0.3013,
    r_ankle_roll: 0.0635}
- beat: 12.5
  pose: {head_pan: 0.0144, head_tilt: -0.1795, l_shoulder_pitch: 0.0257, l_shoulder_roll: 0.1489, l_elbow: 0.7665, r_shoulder_pitch: -0.0352, r_shoulder_roll: -0.1792, r_elbow: 0.281, l_hip_yaw: -0.0401,
    l_hip_roll: 0.0687, l_hip_pitch: 0.0621, l_knee: 0.6659, l_ankle_pitch: 0.5528, l_ankle_roll: -0.0646, r_hip_yaw: -0.0336, r_hip_roll: -0.0593, r_hip_pitch: 0.4148, r_knee: 0.7659, r_ankle_pitch: 0.3001,
    r_ankle_roll: 0.0635}
- beat: 12.625
  pose: {head_pan: 0.0143, head_tilt: -0.1842, l_shoulder_pitch: 0.0534, l_shoulder_roll: 0.1573, l_elbow: 0.9003, r_shoulder_pitch: -0.0399, r_shoulder_roll: -0.1829, r_elbow: 0.2819, l_hip_yaw: -0.0429,
    l_hip_roll: 0.068, l_hip_pitch: 0.0639, l_knee: 0.6669, l_ankle_pitch: 0.5515, l_ankle_roll: -0.0644, r_hip_yaw: -0.0364, r_hip_roll: -0.06, r_hip_pitch: 0.4146, r_knee: 0.765, r_ankle_pitch: 0.2989,
    r_ankle_roll: 0.0637}
- beat: 12.75
  pose: {head_pan: 0.0148, head_tilt: -0.1895, l_shoulder_pitch: 0.0917, l_shoulder_roll: 0.1666, l_elbow: 1.0354, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.1873, r_elbow: 0.2833, l_hip_yaw: -0.0447,
    l_hip_roll: 0.0658, l_hip_pitch: 0.0656, l_knee: 0.6673, l_ankle_pitch: 0.5499, l_ankle_roll: -0.0637, r_hip_yaw: -0.0381, r_hip_roll: -0.0622, r_hip_pitch: 0.4153, r_knee: 0.7648, r_ankle_pitch: 0.2977,
    r_ankle_roll: 0.0645}
- beat: 12.875
  pose: {head_pan: 0.0158, head_tilt: -0.1947, l_shoulder_pitch: 0.1352, l_shoulder_roll: 0.1778, l_elbow: 1.1706, r_shoulder_pitch: -0.0441, r_shoulder_roll: -0.194, r_elbow: 0.2842, l_hip_yaw: -0.0446,
    l_hip_roll: 0.0621, l_hip_pitch: 0.0667, l_knee: 0.6668, l_ankle_pitch: 0.5481, l_ankle_roll: -0.0624, r_hip_yaw: -0.038, r_hip_roll: -0.0658, r_hip_pitch: 0.417, r_knee: 0.7656, r_ankle_pitch: 0.2966,
    r_ankle_roll: 0.0657}
- beat: 13
  pose: {head_pan: 0.017, head_tilt: -0.2005, l_shoulder_pitch: 0.1784, l_shoulder_roll: 0.192, l_elbow: 1.3054, r_shoulder_pitch: -0.0421, r_shoulder_roll: -0.2034, r_elbow: 0.2857, l_hip_yaw: -0.0426,
    l_hip_roll: 0.0576, l_hip_pitch: 0.0671, l_knee: 0.6656, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0608, r_hip_yaw: -0.036, r_hip_roll: -0.0704, r_hip_pitch: 0.4195, r_knee: 0.7672, r_ankle_pitch: 0.2957,
    r_ankle_roll: 0.0673}
- beat: 13.125
  pose: {head_pan: 0.0178, head_tilt: -0.2077, l_shoulder_pitch: 0.2249, l_shoulder_roll: 0.2076, l_elbow: 1.4363, r_shoulder_pitch: -0.0377, r_shoulder_roll: -0.2136, r_elbow: 0.2888, l_hip_yaw: -0.0393,
    l_hip_roll: 0.0524, l_hip_pitch: 0.0674, l_knee: 0.664, l_ankle_pitch: 0.5448, l_ankle_roll: -0.059, r_hip_yaw: -0.0327, r_hip_roll: -0.0755, r_hip_pitch: 0.4226, r_knee: 0.7692, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0691}
- beat: 13.25
  pose: {head_pan: 0.0185, head_tilt: -0.2162, l_shoulder_pitch: 0.2803, l_shoulder_roll: 0.2231, l_elbow: 1.5551, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.2216, r_elbow: 0.293, l_hip_yaw: -0.035,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0677, l_knee: 0.6621, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0571, r_hip_yaw: -0.0285, r_hip_roll: -0.0808, r_hip_pitch: 0.4263, r_knee: 0.7712, r_ankle_pitch: 0.2936,
    r_ankle_roll: 0.071}
- beat: 13.375
  pose: {head_pan: 0.0189, head_tilt: -0.2248, l_shoulder_pitch: 0.3405, l_shoulder_roll: 0.2398, l_elbow: 1.6561, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.2261, r_elbow: 0.2967, l_hip_yaw: -0.0297,
    l_hip_roll: 0.0424, l_hip_pitch: 0.0683, l_knee: 0.6602, l_ankle_pitch: 0.5416, l_ankle_roll: -0.0555, r_hip_yaw: -0.0232, r_hip_roll: -0.0855, r_hip_pitch: 0.4304, r_knee: 0.773, r_ankle_pitch: 0.2921,
    r_ankle_roll: 0.0725}
- beat: 13.5
  pose: {head_pan: 0.0189, head_tilt: -0.2327, l_shoulder_pitch: 0.3991, l_shoulder_roll: 0.2593, l_elbow: 1.7392, r_shoulder_pitch: -0.0128, r_shoulder_roll: -0.2266, r_elbow: 0.2969, l_hip_yaw: -0.0238,
    l_hip_roll: 0.0392, l_hip_pitch: 0.0691, l_knee: 0.6587, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0545, r_hip_yaw: -0.0175, r_hip_roll: -0.0887, r_hip_pitch: 0.4346, r_knee: 0.774, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0735}
- beat: 13.625
  pose: {head_pan: 0.018, head_tilt: -0.2394, l_shoulder_pitch: 0.4562, l_shoulder_roll: 0.2801, l_elbow: 1.8048, r_shoulder_pitch: -0.0029, r_shoulder_roll: -0.2221, r_elbow: 0.2908, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0379, l_hip_pitch: 0.0705, l_knee: 0.6578, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0543, r_hip_yaw: -0.0126, r_hip_roll: -0.09, r_hip_pitch: 0.4381, r_knee: 0.7741, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0737}
- beat: 13.75
  pose: {head_pan: 0.0171, head_tilt: -0.2439, l_shoulder_pitch: 0.5112, l_shoulder_roll: 0.2975, l_elbow: 1.8574, r_shoulder_pitch: 0.004, r_shoulder_roll: -0.2133, r_elbow: 0.2832, l_hip_yaw: -0.0146,
    l_hip_roll: 0.0376, l_hip_pitch: 0.0724, l_knee: 0.6572, l_ankle_pitch: 0.5387, l_ankle_roll: -0.0545, r_hip_yaw: -0.0087, r_hip_roll: -0.0902, r_hip_pitch: 0.4415, r_knee: 0.7734, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0734}
- beat: 13.875
  pose: {head_pan: 0.0166, head_tilt: -0.2456, l_shoulder_pitch: 0.5564, l_shoulder_roll: 0.3091, l_elbow: 1.8984, r_shoulder_pitch: 0.0047, r_shoulder_roll: -0.2027, r_elbow: 0.2805, l_hip_yaw: -0.0109,
    l_hip_roll: 0.0375, l_hip_pitch: 0.0748, l_knee: 0.6566, l_ankle_pitch: 0.5378, l_ankle_roll: -0.0548, r_hip_yaw: -0.0052, r_hip_roll: -0.0903, r_hip_pitch: 0.445, r_knee: 0.7725, r_ankle_pitch: 0.2833,
    r_ankle_roll: 0.0731}
- beat: 14
  pose: {head_pan: 0.0168, head_tilt: -0.2452, l_shoulder_pitch: 0.5868, l_shoulder_roll: 0.3155, l_elbow: 1.9248, r_shoulder_pitch: -0.0013, r_shoulder_roll: -0.193, r_elbow: 0.2826, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0371, l_hip_pitch: 0.0767, l_knee: 0.6558, l_ankle_pitch: 0.5371, l_ankle_roll: -0.0549, r_hip_yaw: -0.0018, r_hip_roll: -0.0907, r_hip_pitch: 0.4483, r_knee: 0.7719, r_ankle_pitch: 0.2815,
    r_ankle_roll: 0.073}
- beat: 14.125
  pose: {head_pan: 0.0176, head_tilt: -0.2444, l_shoulder_pitch: 0.6059, l_shoulder_roll: 0.3179, l_elbow: 1.9338, r_shoulder_pitch: -0.0114, r_shoulder_roll: -0.1859, r_elbow: 0.2845, l_hip_yaw: -0.0029,
    l_hip_roll: 0.0362, l_hip_pitch: 0.0772, l_knee: 0.6546, l_ankle_pitch: 0.5368, l_ankle_roll: -0.0547, r_hip_yaw: 0.0023, r_hip_roll: -0.0917, r_hip_pitch: 0.4511, r_knee: 0.7722, r_ankle_pitch: 0.2804,
    r_ankle_roll: 0.0732}
- beat: 14.25
  pose: {head_pan: 0.0183, head_tilt: -0.245, l_shoulder_pitch: 0.6221, l_shoulder_roll: 0.3164, l_elbow: 1.933, r_shoulder_pitch: -0.0219, r_shoulder_roll: -0.1806, r_elbow: 0.2856, l_hip_yaw: 0.0022,
    l_hip_roll: 0.0352, l_hip_pitch: 0.0766, l_knee: 0.6536, l_ankle_pitch: 0.537, l_ankle_roll: -0.0545, r_hip_yaw: 0.0073, r_hip_roll: -0.0927, r_hip_pitch: 0.4532, r_knee: 0.7731, r_ankle_pitch: 0.2797,
    r_ankle_roll: 0.0735}
- beat: 14.375
  pose: {head_pan: 0.0186, head_tilt: -0.2475, l_shoulder_pitch: 0.6395, l_shoulder_roll: 0.3133, l_elbow: 1.9323, r_shoulder_pitch: -0.0327, r_shoulder_roll: -0.1765, r_elbow: 0.2889, l_hip_yaw: 0.0069,
    l_hip_roll: 0.0348, l_hip_pitch: 0.0756, l_knee: 0.6529, l_ankle_pitch: 0.5375, l_ankle_roll: -0.0544, r_hip_yaw: 0.012, r_hip_roll: -0.0931, r_hip_pitch: 0.4546, r_knee: 0.7737, r_ankle_pitch: 0.2792,
    r_ankle_roll: 0.0736}
- beat: 14.5
  pose: {head_pan: 0.0183, head_tilt: -0.2513, l_shoulder_pitch: 0.6593, l_shoulder_roll: 0.3131, l_elbow: 1.9375, r_shoulder_pitch: -0.0449, r_shoulder_roll: -0.1737, r_elbow: 0.2965, l_hip_yaw: 0.0097,
    l_hip_roll: 0.0354, l_hip_pitch: 0.0749, l_knee: 0.6527, l_ankle_pitch: 0.5381, l_ankle_roll: -0.0546, r_hip_yaw: 0.0148, r_hip_roll: -0.0925, r_hip_pitch: 0.4551, r_knee: 0.7738, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0734}
- beat: 14.625
  pose: {head_pan: 0.0176, head_tilt: -0.255, l_shoulder_pitch: 0.6794, l_shoulder_roll: 0.3192, l_elbow: 1.9487, r_shoulder_pitch: -0.0579, r_shoulder_roll: -0.1734, r_elbow: 0.3079, l_hip_yaw: 0.0107,
    l_hip_roll: 0.0369, l_hip_pitch: 0.075, l_knee: 0.6531, l_ankle_pitch: 0.5385, l_ankle_roll: -0.0552, r_hip_yaw: 0.0158, r_hip_roll: -0.091, r_hip_pitch: 0.4551, r_knee: 0.7731, r_ankle_pitch: 0.2785,
    r_ankle_roll: 0.0728}
- beat: 14.75
  pose: {head_pan: 0.0171, head_tilt: -0.2579, l_shoulder_pitch: 0.6954, l_shoulder_roll: 0.3288, l_elbow: 1.9624, r_shoulder_pitch: -0.0686, r_shoulder_roll: -0.1754, r_elbow: 0.3199, l_hip_yaw: 0.0116,
    l_hip_roll: 0.0388, l_hip_pitch: 0.0758, l_knee: 0.6535, l_ankle_pitch: 0.5389, l_ankle_roll: -0.0559, r_hip_yaw: 0.0166, r_hip_roll: -0.0891, r_hip_pitch: 0.4553, r_knee: 0.7719, r_ankle_pitch: 0.2777,
    r_ankle_roll: 0.0721}
- beat: 14.875
  pose: {head_pan: 0.0172, head_tilt: -0.2603, l_shoulder_pitch: 0.7054, l_shoulder_roll: 0.3378, l_elbow: 1.9762, r_shoulder_pitch: -0.0742, r_shoulder_roll: -0.1783, r_elbow: 0.3283, l_hip_yaw: 0.0134,
    l_hip_roll: 0.0406, l_hip_pitch: 0.0768, l_knee: 0.654, l_ankle_pitch: 0.5392, l_ankle_roll: -0.0565, r_hip_yaw: 0.0182, r_hip_roll: -0.0873, r_hip_pitch: 0.456, r_knee: 0.7706, r_ankle_pitch: 0.2765,
    r_ankle_roll: 0.0715}
- beat: 15
  pose: {head_pan: 0.0178, head_tilt: -0.2622, l_shoulder_pitch: 0.7106, l_shoulder_roll: 0.3435, l_elbow: 1.9876, r_shoulder_pitch: -0.0746, r_shoulder_roll: -0.1808, r_elbow: 0.3319, l_hip_yaw: 0.0157,
    l_hip_roll: 0.0423, l_hip_pitch: 0.0779, l_knee: 0.6545, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0571, r_hip_yaw: 0.0204, r_hip_roll: -0.0856, r_hip_pitch: 0.457, r_knee: 0.769, r_ankle_pitch: 0.2749,
    r_ankle_roll: 0.0709}
- beat: 15.125
  pose: {head_pan: 0.0182, head_tilt: -0.2631, l_shoulder_pitch: 0.7141, l_shoulder_roll: 0.3461, l_elbow: 1.9927, r_shoulder_pitch: -0.0716, r_shoulder_roll: -0.1826, r_elbow: 0.3324, l_hip_yaw: 0.0179,
    l_hip_roll: 0.0441, l_hip_pitch: 0.0794, l_knee: 0.6551, l_ankle_pitch: 0.5397, l_ankle_roll: -0.0577, r_hip_yaw: 0.0226, r_hip_roll: -0.0838, r_hip_pitch: 0.4581, r_knee: 0.7672, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.0703}
- beat: 15.25
  pose: {head_pan: 0.018, head_tilt: -0.263, l_shoulder_pitch: 0.7179, l_shoulder_roll: 0.3485, l_elbow: 1.9924, r_shoulder_pitch: -0.067, r_shoulder_roll: -0.1847, r_elbow: 0.3323, l_hip_yaw: 0.02, l_hip_roll: 0.0459,
    l_hip_pitch: 0.0812, l_knee: 0.6559, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0583, r_hip_yaw: 0.0245, r_hip_roll: -0.082, r_hip_pitch: 0.4593, r_knee: 0.7652, r_ankle_pitch: 0.271, r_ankle_roll: 0.0697}
- beat: 15.375
  pose: {head_pan: 0.0177, head_tilt: -0.2628, l_shoulder_pitch: 0.7224, l_shoulder_roll: 0.3513, l_elbow: 1.9903, r_shoulder_pitch: -0.062, r_shoulder_roll: -0.187, r_elbow: 0.3314, l_hip_yaw: 0.0219,
    l_hip_roll: 0.0476, l_hip_pitch: 0.0826, l_knee: 0.6566, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0588, r_hip_yaw: 0.0262, r_hip_roll: -0.0803, r_hip_pitch: 0.4601, r_knee: 0.7635, r_ankle_pitch: 0.2692,
    r_ankle_roll: 0.0691}
- beat: 15.5
  pose: {head_pan: 0.0176, head_tilt: -0.2634, l_shoulder_pitch: 0.7268, l_shoulder_roll: 0.3531, l_elbow: 1.9888, r_shoulder_pitch: -0.0577, r_shoulder_roll: -0.1882, r_elbow: 0.3296, l_hip_yaw: 0.0232,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0827, l_knee: 0.6572, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0593, r_hip_yaw: 0.0276, r_hip_roll: -0.0788, r_hip_pitch: 0.46, r_knee: 0.7626, r_ankle_pitch: 0.2684,
    r_ankle_roll: 0.0686}
- beat: 15.625
  pose: {head_pan: 0.0177, head_tilt: -0.265, l_shoulder_pitch: 0.7282, l_shoulder_roll: 0.3546, l_elbow: 1.9888, r_shoulder_pitch: -0.0555, r_shoulder_roll: -0.1877, r_elbow: 0.3291, l_hip_yaw: 0.0241,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0816, l_knee: 0.6578, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0598, r_hip_yaw: 0.0286, r_hip_roll: -0.0774, r_hip_pitch: 0.4589, r_knee: 0.7625, r_ankle_pitch: 0.2685,
    r_ankle_roll: 0.0681}
- beat: 15.75
  pose: {head_pan: 0.018, head_tilt: -0.2664, l_shoulder_pitch: 0.7235, l_shoulder_roll: 0.3587, l_elbow: 1.9912, r_shoulder_pitch: -0.0555, r_shoulder_roll: -0.1866, r_elbow: 0.3328, l_hip_yaw: 0.0251,
    l_hip_roll: 0.0518, l_hip_pitch: 0.0804, l_knee: 0.6581, l_ankle_pitch: 0.542, l_ankle_roll: -0.0603, r_hip_yaw: 0.0296, r_hip_roll: -0.0761, r_hip_pitch: 0.458, r_knee: 0.7626, r_ankle_pitch: 0.2688,
    r_ankle_roll: 0.0676}
- beat: 15.875
  pose: {head_pan: 0.0184, head_tilt: -0.2668, l_shoulder_pitch: 0.7138, l_shoulder_roll: 0.3651, l_elbow: 1.9963, r_shoulder_pitch: -0.0567, r_shoulder_roll: -0.186, r_elbow: 0.3386, l_hip_yaw: 0.0257,
    l_hip_roll: 0.0525, l_hip_pitch: 0.0795, l_knee: 0.6582, l_ankle_pitch: 0.5425, l_ankle_roll: -0.0607, r_hip_yaw: 0.0303, r_hip_roll: -0.0754, r_hip_pitch: 0.4575, r_knee: 0.7628, r_ankle_pitch: 0.2691,
    r_ankle_roll: 0.0673}
- beat: 16
  pose: {head_pan: 0.0186, head_tilt: -0.2664, l_shoulder_pitch: 0.7026, l_shoulder_roll: 0.3709, l_elbow: 2.0034, r_shoulder_pitch: -0.058, r_shoulder_roll: -0.1858, r_elbow: 0.3421, l_hip_yaw: 0.0255,
    l_hip_roll: 0.0529, l_hip_pitch: 0.0789, l_knee: 0.6582, l_ankle_pitch: 0.5428, l_ankle_roll: -0.0609, r_hip_yaw: 0.0302, r_hip_roll: -0.075, r_hip_pitch: 0.457, r_knee: 0.7631, r_ankle_pitch: 0.2696,
    r_ankle_roll: 0.0671}
