# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_005_008
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 5-8, amplitude 60%, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0324, head_tilt: 0.0152, l_shoulder_pitch: 0.0541, l_shoulder_roll: 0.2634, l_elbow: 0.5871, r_shoulder_pitch: 0.0046, r_shoulder_roll: -0.3167, r_elbow: 0.6931, l_hip_yaw: 0.0195,
    l_hip_roll: -0.0728, l_hip_pitch: 0.5366, l_knee: 0.6276, l_ankle_pitch: 0.1886, l_ankle_roll: 0.0404, r_hip_yaw: 0.0241, r_hip_roll: -0.0261, r_hip_pitch: 0.3273, r_knee: 0.6986, r_ankle_pitch: 0.4688,
    r_ankle_roll: -0.0065}
- beat: 0.125
  pose: {head_pan: -0.0279, head_tilt: 0.0201, l_shoulder_pitch: 0.1003, l_shoulder_roll: 0.2614, l_elbow: 0.6345, r_shoulder_pitch: -0.0118, r_shoulder_roll: -0.3093, r_elbow: 0.665, l_hip_yaw: -0.0053,
    l_hip_roll: -0.0648, l_hip_pitch: 0.5433, l_knee: 0.6297, l_ankle_pitch: 0.1841, l_ankle_roll: 0.0379, r_hip_yaw: -0.0007, r_hip_roll: -0.0178, r_hip_pitch: 0.3224, r_knee: 0.6956, r_ankle_pitch: 0.4707,
    r_ankle_roll: -0.0092}
- beat: 0.25
  pose: {head_pan: -0.0231, head_tilt: 0.0262, l_shoulder_pitch: 0.1459, l_shoulder_roll: 0.256, l_elbow: 0.7062, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.2986, r_elbow: 0.6402, l_hip_yaw: -0.0314,
    l_hip_roll: -0.0543, l_hip_pitch: 0.5514, l_knee: 0.6329, l_ankle_pitch: 0.1796, l_ankle_roll: 0.0346, r_hip_yaw: -0.0268, r_hip_roll: -0.0074, r_hip_pitch: 0.3169, r_knee: 0.6908, r_ankle_pitch: 0.4718,
    r_ankle_roll: -0.0126}
- beat: 0.375
  pose: {head_pan: -0.0188, head_tilt: 0.0341, l_shoulder_pitch: 0.1838, l_shoulder_roll: 0.247, l_elbow: 0.8015, r_shoulder_pitch: -0.0659, r_shoulder_roll: -0.2898, r_elbow: 0.6295, l_hip_yaw: -0.0527,
    l_hip_roll: -0.0439, l_hip_pitch: 0.5602, l_knee: 0.6358, l_ankle_pitch: 0.1755, l_ankle_roll: 0.0314, r_hip_yaw: -0.048, r_hip_roll: 0.0029, r_hip_pitch: 0.3138, r_knee: 0.6855, r_ankle_pitch: 0.4715,
    r_ankle_roll: -0.0157}
- beat: 0.5
  pose: {head_pan: -0.0192, head_tilt: 0.0415, l_shoulder_pitch: 0.2057, l_shoulder_roll: 0.2435, l_elbow: 0.8851, r_shoulder_pitch: -0.0877, r_shoulder_roll: -0.2909, r_elbow: 0.6393, l_hip_yaw: -0.0544,
    l_hip_roll: -0.0371, l_hip_pitch: 0.5684, l_knee: 0.6365, l_ankle_pitch: 0.1726, l_ankle_roll: 0.0293, r_hip_yaw: -0.0495, r_hip_roll: 0.0097, r_hip_pitch: 0.3187, r_knee: 0.681, r_ankle_pitch: 0.4667,
    r_ankle_roll: -0.0178}
- beat: 0.625
  pose: {head_pan: -0.0263, head_tilt: 0.043, l_shoulder_pitch: 0.2208, l_shoulder_roll: 0.2592, l_elbow: 0.896, r_shoulder_pitch: -0.0836, r_shoulder_roll: -0.2949, r_elbow: 0.6528, l_hip_yaw: -0.0334,
    l_hip_roll: -0.031, l_hip_pitch: 0.5749, l_knee: 0.6383, l_ankle_pitch: 0.1737, l_ankle_roll: 0.0272, r_hip_yaw: -0.0282, r_hip_roll: 0.0161, r_hip_pitch: 0.3287, r_knee: 0.6749, r_ankle_pitch: 0.4564,
    r_ankle_roll: -0.0202}
- beat: 0.75
  pose: {head_pan: -0.0346, head_tilt: 0.0382, l_shoulder_pitch: 0.2368, l_shoulder_roll: 0.2873, l_elbow: 0.834, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.2943, r_elbow: 0.6617, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0262, l_hip_pitch: 0.5751, l_knee: 0.6432, l_ankle_pitch: 0.1794, l_ankle_roll: 0.025, r_hip_yaw: -0.0025, r_hip_roll: 0.021, r_hip_pitch: 0.3327, r_knee: 0.6694, r_ankle_pitch: 0.4479,
    r_ankle_roll: -0.0225}
- beat: 0.875
  pose: {head_pan: -0.0397, head_tilt: 0.0329, l_shoulder_pitch: 0.2489, l_shoulder_roll: 0.3106, l_elbow: 0.7533, r_shoulder_pitch: -0.0505, r_shoulder_roll: -0.2957, r_elbow: 0.67, l_hip_yaw: 0.0113,
    l_hip_roll: -0.0263, l_hip_pitch: 0.57, l_knee: 0.6468, l_ankle_pitch: 0.1853, l_ankle_roll: 0.0245, r_hip_yaw: 0.0164, r_hip_roll: 0.0209, r_hip_pitch: 0.3319, r_knee: 0.6682, r_ankle_pitch: 0.4448,
    r_ankle_roll: -0.023}
- beat: 1
  pose: {head_pan: -0.0424, head_tilt: 0.0287, l_shoulder_pitch: 0.2536, l_shoulder_roll: 0.3263, l_elbow: 0.6786, r_shoulder_pitch: -0.0358, r_shoulder_roll: -0.3001, r_elbow: 0.6768, l_hip_yaw: 0.0261,
    l_hip_roll: -0.0295, l_hip_pitch: 0.5635, l_knee: 0.6481, l_ankle_pitch: 0.19, l_ankle_roll: 0.0251, r_hip_yaw: 0.0311, r_hip_roll: 0.0175, r_hip_pitch: 0.3307, r_knee: 0.6695, r_ankle_pitch: 0.4441,
    r_ankle_roll: -0.0222}
- beat: 1.125
  pose: {head_pan: -0.0438, head_tilt: 0.0251, l_shoulder_pitch: 0.2489, l_shoulder_roll: 0.3371, l_elbow: 0.6043, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.3069, r_elbow: 0.6817, l_hip_yaw: 0.0415,
    l_hip_roll: -0.0353, l_hip_pitch: 0.5558, l_knee: 0.6479, l_ankle_pitch: 0.1942, l_ankle_roll: 0.0267, r_hip_yaw: 0.0463, r_hip_roll: 0.0116, r_hip_pitch: 0.3302, r_knee: 0.6725, r_ankle_pitch: 0.4444,
    r_ankle_roll: -0.0204}
- beat: 1.25
  pose: {head_pan: -0.0444, head_tilt: 0.0222, l_shoulder_pitch: 0.2225, l_shoulder_roll: 0.3413, l_elbow: 0.5278, r_shoulder_pitch: 0.0089, r_shoulder_roll: -0.3151, r_elbow: 0.6835, l_hip_yaw: 0.0625,
    l_hip_roll: -0.045, l_hip_pitch: 0.5456, l_knee: 0.6456, l_ankle_pitch: 0.199, l_ankle_roll: 0.0297, r_hip_yaw: 0.0671, r_hip_roll: 0.0013, r_hip_pitch: 0.3314, r_knee: 0.6778, r_ankle_pitch: 0.4452,
    r_ankle_roll: -0.0169}
- beat: 1.375
  pose: {head_pan: -0.0445, head_tilt: 0.0208, l_shoulder_pitch: 0.1589, l_shoulder_roll: 0.3308, l_elbow: 0.4694, r_shoulder_pitch: 0.0426, r_shoulder_roll: -0.3209, r_elbow: 0.6839, l_hip_yaw: 0.09, l_hip_roll: -0.0608,
    l_hip_pitch: 0.5324, l_knee: 0.6402, l_ankle_pitch: 0.2042, l_ankle_roll: 0.0346, r_hip_yaw: 0.0944, r_hip_roll: -0.0154, r_hip_pitch: 0.3354, r_knee: 0.6864, r_ankle_pitch: 0.4472, r_ankle_roll: -0.011}
- beat: 1.5
  pose: {head_pan: -0.0451, head_tilt: 0.0212, l_shoulder_pitch: 0.0586, l_shoulder_roll: 0.2948, l_elbow: 0.4613, r_shoulder_pitch: 0.0708, r_shoulder_roll: -0.3219, r_elbow: 0.6945, l_hip_yaw: 0.1179,
    l_hip_roll: -0.0832, l_hip_pitch: 0.5195, l_knee: 0.6297, l_ankle_pitch: 0.2067, l_ankle_roll: 0.042, r_hip_yaw: 0.1222, r_hip_roll: -0.0392, r_hip_pitch: 0.3446, r_knee: 0.6991, r_ankle_pitch: 0.4508,
    r_ankle_roll: -0.0023}
- beat: 1.625
  pose: {head_pan: -0.0476, head_tilt: 0.0192, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.2465, l_elbow: 0.4773, r_shoulder_pitch: 0.085, r_shoulder_roll: -0.3211, r_elbow: 0.7213, l_hip_yaw: 0.1365,
    l_hip_roll: -0.1033, l_hip_pitch: 0.5152, l_knee: 0.6175, l_ankle_pitch: 0.2042, l_ankle_roll: 0.0488, r_hip_yaw: 0.1409, r_hip_roll: -0.0606, r_hip_pitch: 0.3591, r_knee: 0.7099, r_ankle_pitch: 0.4524,
    r_ankle_roll: 0.0059}
- beat: 1.75
  pose: {head_pan: -0.0512, head_tilt: 0.0139, l_shoulder_pitch: -0.0613, l_shoulder_roll: 0.2198, l_elbow: 0.4761, r_shoulder_pitch: 0.0865, r_shoulder_roll: -0.3175, r_elbow: 0.7464, l_hip_yaw: 0.1411,
    l_hip_roll: -0.1096, l_hip_pitch: 0.52, l_knee: 0.6113, l_ankle_pitch: 0.2, l_ankle_roll: 0.0511, r_hip_yaw: 0.1458, r_hip_roll: -0.0673, r_hip_pitch: 0.3703, r_knee: 0.7122, r_ankle_pitch: 0.4502,
    r_ankle_roll: 0.0085}
- beat: 1.875
  pose: {head_pan: -0.0532, head_tilt: 0.011, l_shoulder_pitch: -0.0553, l_shoulder_roll: 0.2178, l_elbow: 0.4705, r_shoulder_pitch: 0.0782, r_shoulder_roll: -0.3143, r_elbow: 0.7589, l_hip_yaw: 0.1334,
    l_hip_roll: -0.1069, l_hip_pitch: 0.5262, l_knee: 0.6103, l_ankle_pitch: 0.1965, l_ankle_roll: 0.0503, r_hip_yaw: 0.1382, r_hip_roll: -0.0642, r_hip_pitch: 0.3734, r_knee: 0.7102, r_ankle_pitch: 0.4488,
    r_ankle_roll: 0.0074}
- beat: 2
  pose: {head_pan: -0.0529, head_tilt: 0.0111, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.2252, l_elbow: 0.4712, r_shoulder_pitch: 0.065, r_shoulder_roll: -0.3138, r_elbow: 0.7612, l_hip_yaw: 0.1181,
    l_hip_roll: -0.1016, l_hip_pitch: 0.5316, l_knee: 0.6112, l_ankle_pitch: 0.1932, l_ankle_roll: 0.0488, r_hip_yaw: 0.123, r_hip_roll: -0.0582, r_hip_pitch: 0.3716, r_knee: 0.7079, r_ankle_pitch: 0.4495,
    r_ankle_roll: 0.0051}
- beat: 2.125
  pose: {head_pan: -0.05, head_tilt: 0.013, l_shoulder_pitch: -0.0006, l_shoulder_roll: 0.2366, l_elbow: 0.4828, r_shoulder_pitch: 0.0469, r_shoulder_roll: -0.3153, r_elbow: 0.7537, l_hip_yaw: 0.0943, l_hip_roll: -0.0943,
    l_hip_pitch: 0.537, l_knee: 0.613, l_ankle_pitch: 0.1893, l_ankle_roll: 0.0467, r_hip_yaw: 0.0993, r_hip_roll: -0.0499, r_hip_pitch: 0.3662, r_knee: 0.7054, r_ankle_pitch: 0.4521, r_ankle_roll: 0.002}
- beat: 2.25
  pose: {head_pan: -0.0431, head_tilt: 0.0163, l_shoulder_pitch: 0.0475, l_shoulder_roll: 0.2504, l_elbow: 0.5246, r_shoulder_pitch: 0.0196, r_shoulder_roll: -0.3164, r_elbow: 0.7277, l_hip_yaw: 0.0548,
    l_hip_roll: -0.0815, l_hip_pitch: 0.5441, l_knee: 0.6178, l_ankle_pitch: 0.1845, l_ankle_roll: 0.0429, r_hip_yaw: 0.0599, r_hip_roll: -0.0359, r_hip_pitch: 0.3541, r_knee: 0.7008, r_ankle_pitch: 0.4571,
    r_ankle_roll: -0.003}
- beat: 2.375
  pose: {head_pan: -0.0324, head_tilt: 0.0196, l_shoulder_pitch: 0.101, l_shoulder_roll: 0.2632, l_elbow: 0.6243, r_shoulder_pitch: -0.0195, r_shoulder_roll: -0.3093, r_elbow: 0.6847, l_hip_yaw: -0.0009,
    l_hip_roll: -0.058, l_hip_pitch: 0.5545, l_knee: 0.6298, l_ankle_pitch: 0.1812, l_ankle_roll: 0.0355, r_hip_yaw: 0.004, r_hip_roll: -0.0115, r_hip_pitch: 0.3323, r_knee: 0.6898, r_ankle_pitch: 0.4632,
    r_ankle_roll: -0.0113}
- beat: 2.5
  pose: {head_pan: -0.0204, head_tilt: 0.0217, l_shoulder_pitch: 0.1412, l_shoulder_roll: 0.2721, l_elbow: 0.7904, r_shoulder_pitch: -0.0685, r_shoulder_roll: -0.29, r_elbow: 0.6574, l_hip_yaw: -0.0602,
    l_hip_roll: -0.0208, l_hip_pitch: 0.568, l_knee: 0.6537, l_ankle_pitch: 0.1841, l_ankle_roll: 0.0232, r_hip_yaw: -0.0556, r_hip_roll: 0.0255, r_hip_pitch: 0.301, r_knee: 0.669, r_ankle_pitch: 0.4664,
    r_ankle_roll: -0.0234}
- beat: 2.625
  pose: {head_pan: -0.012, head_tilt: 0.0231, l_shoulder_pitch: 0.1721, l_shoulder_roll: 0.2789, l_elbow: 0.9652, r_shoulder_pitch: -0.1046, r_shoulder_roll: -0.2756, r_elbow: 0.671, l_hip_yaw: -0.1019,
    l_hip_roll: 0.0209, l_hip_pitch: 0.5853, l_knee: 0.6813, l_ankle_pitch: 0.19, l_ankle_roll: 0.0089, r_hip_yaw: -0.0976, r_hip_roll: 0.0661, r_hip_pitch: 0.276, r_knee: 0.6447, r_ankle_pitch: 0.4629,
    r_ankle_roll: -0.0364}
- beat: 2.75
  pose: {head_pan: -0.0086, head_tilt: 0.0249, l_shoulder_pitch: 0.2067, l_shoulder_roll: 0.288, l_elbow: 1.0737, r_shoulder_pitch: -0.1018, r_shoulder_roll: -0.2771, r_elbow: 0.693, l_hip_yaw: -0.1185,
    l_hip_roll: 0.0557, l_hip_pitch: 0.6061, l_knee: 0.7001, l_ankle_pitch: 0.1918, l_ankle_roll: -0.003, r_hip_yaw: -0.1142, r_hip_roll: 0.0997, r_hip_pitch: 0.2706, r_knee: 0.6254, r_ankle_pitch: 0.4529,
    r_ankle_roll: -0.0472}
- beat: 2.875
  pose: {head_pan: -0.0086, head_tilt: 0.026, l_shoulder_pitch: 0.2349, l_shoulder_roll: 0.2995, l_elbow: 1.1104, r_shoulder_pitch: -0.074, r_shoulder_roll: -0.2864, r_elbow: 0.7067, l_hip_yaw: -0.12, l_hip_roll: 0.0781,
    l_hip_pitch: 0.6218, l_knee: 0.7107, l_ankle_pitch: 0.1918, l_ankle_roll: -0.0107, r_hip_yaw: -0.1155, r_hip_roll: 0.1215, r_hip_pitch: 0.2735, r_knee: 0.6134, r_ankle_pitch: 0.4432, r_ankle_roll: -0.0543}
- beat: 3
  pose: {head_pan: -0.0098, head_tilt: 0.0263, l_shoulder_pitch: 0.2508, l_shoulder_roll: 0.31, l_elbow: 1.1176, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.2989, r_elbow: 0.7239, l_hip_yaw: -0.1162,
    l_hip_roll: 0.0903, l_hip_pitch: 0.6305, l_knee: 0.7164, l_ankle_pitch: 0.1918, l_ankle_roll: -0.0148, r_hip_yaw: -0.1116, r_hip_roll: 0.1334, r_hip_pitch: 0.277, r_knee: 0.607, r_ankle_pitch: 0.4364,
    r_ankle_roll: -0.0582}
- beat: 3.125
  pose: {head_pan: -0.0112, head_tilt: 0.0264, l_shoulder_pitch: 0.2537, l_shoulder_roll: 0.3177, l_elbow: 1.121, r_shoulder_pitch: -0.0102, r_shoulder_roll: -0.3158, r_elbow: 0.7597, l_hip_yaw: -0.1094,
    l_hip_roll: 0.0954, l_hip_pitch: 0.6348, l_knee: 0.7185, l_ankle_pitch: 0.1916, l_ankle_roll: -0.0164, r_hip_yaw: -0.1047, r_hip_roll: 0.1386, r_hip_pitch: 0.281, r_knee: 0.6042, r_ankle_pitch: 0.4316,
    r_ankle_roll: -0.0599}
- beat: 3.25
  pose: {head_pan: -0.0125, head_tilt: 0.0266, l_shoulder_pitch: 0.2344, l_shoulder_roll: 0.3147, l_elbow: 1.1473, r_shoulder_pitch: 0.0217, r_shoulder_roll: -0.3372, r_elbow: 0.8453, l_hip_yaw: -0.0977,
    l_hip_roll: 0.0924, l_hip_pitch: 0.6351, l_knee: 0.7157, l_ankle_pitch: 0.1903, l_ankle_roll: -0.015, r_hip_yaw: -0.0928, r_hip_roll: 0.1361, r_hip_pitch: 0.2874, r_knee: 0.6052, r_ankle_pitch: 0.428,
    r_ankle_roll: -0.0589}
- beat: 3.375
  pose: {head_pan: -0.0136, head_tilt: 0.0245, l_shoulder_pitch: 0.2021, l_shoulder_roll: 0.2893, l_elbow: 1.2191, r_shoulder_pitch: 0.0581, r_shoulder_roll: -0.3438, r_elbow: 0.993, l_hip_yaw: -0.0789,
    l_hip_roll: 0.0844, l_hip_pitch: 0.6316, l_knee: 0.711, l_ankle_pitch: 0.1898, l_ankle_roll: -0.0117, r_hip_yaw: -0.0739, r_hip_roll: 0.1289, r_hip_pitch: 0.2949, r_knee: 0.6085, r_ankle_pitch: 0.4244,
    r_ankle_roll: -0.0564}
- beat: 3.5
  pose: {head_pan: -0.0145, head_tilt: 0.0169, l_shoulder_pitch: 0.208, l_shoulder_roll: 0.2421, l_elbow: 1.3103, r_shoulder_pitch: 0.1166, r_shoulder_roll: -0.3092, r_elbow: 1.169, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0793, l_hip_pitch: 0.6231, l_knee: 0.7129, l_ankle_pitch: 0.195, l_ankle_roll: -0.0098, r_hip_yaw: -0.0493, r_hip_roll: 0.1245, r_hip_pitch: 0.2955, r_knee: 0.6106, r_ankle_pitch: 0.4207,
    r_ankle_roll: -0.0553}
- beat: 3.625
  pose: {head_pan: -0.0143, head_tilt: 0.0068, l_shoulder_pitch: 0.2788, l_shoulder_roll: 0.1966, l_elbow: 1.3585, r_shoulder_pitch: 0.1998, r_shoulder_roll: -0.2679, r_elbow: 1.2942, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0746, l_hip_pitch: 0.6065, l_knee: 0.7201, l_ankle_pitch: 0.2057, l_ankle_roll: -0.0082, r_hip_yaw: -0.0214, r_hip_roll: 0.1204, r_hip_pitch: 0.2874, r_knee: 0.614, r_ankle_pitch: 0.4191,
    r_ankle_roll: -0.0542}
- beat: 3.75
  pose: {head_pan: -0.0131, head_tilt: 0.0008, l_shoulder_pitch: 0.3725, l_shoulder_roll: 0.165, l_elbow: 1.3636, r_shoulder_pitch: 0.2854, r_shoulder_roll: -0.2567, r_elbow: 1.3344, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0632, l_hip_pitch: 0.5878, l_knee: 0.7211, l_ankle_pitch: 0.2136, l_ankle_roll: -0.0039, r_hip_yaw: 0.0088, r_hip_roll: 0.1094, r_hip_pitch: 0.2833, r_knee: 0.6213, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0502}
- beat: 3.875
  pose: {head_pan: -0.0121, head_tilt: -0.0, l_shoulder_pitch: 0.4463, l_shoulder_roll: 0.1526, l_elbow: 1.3543, r_shoulder_pitch: 0.3448, r_shoulder_roll: -0.2585, r_elbow: 1.3357, l_hip_yaw: 0.0318, l_hip_roll: 0.0543,
    l_hip_pitch: 0.5785, l_knee: 0.7184, l_ankle_pitch: 0.2163, l_ankle_roll: -0.0004, r_hip_yaw: 0.0354, r_hip_roll: 0.1005, r_hip_pitch: 0.2875, r_knee: 0.6261, r_ankle_pitch: 0.4152, r_ankle_roll: -0.0468}
- beat: 4
  pose: {head_pan: -0.0118, head_tilt: 0.0008, l_shoulder_pitch: 0.4949, l_shoulder_roll: 0.1558, l_elbow: 1.3382, r_shoulder_pitch: 0.3697, r_shoulder_roll: -0.2632, r_elbow: 1.3304, l_hip_yaw: 0.0513,
    l_hip_roll: 0.0525, l_hip_pitch: 0.5768, l_knee: 0.7179, l_ankle_pitch: 0.2179, l_ankle_roll: 0.0004, r_hip_yaw: 0.0549, r_hip_roll: 0.0984, r_hip_pitch: 0.2932, r_knee: 0.6263, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0457}
- beat: 4.125
  pose: {head_pan: -0.0115, head_tilt: 0.0011, l_shoulder_pitch: 0.5266, l_shoulder_roll: 0.1727, l_elbow: 1.3118, r_shoulder_pitch: 0.3644, r_shoulder_roll: -0.2735, r_elbow: 1.3233, l_hip_yaw: 0.0656,
    l_hip_roll: 0.056, l_hip_pitch: 0.5786, l_knee: 0.7208, l_ankle_pitch: 0.2206, l_ankle_roll: -0.0009, r_hip_yaw: 0.0692, r_hip_roll: 0.1016, r_hip_pitch: 0.2969, r_knee: 0.6232, r_ankle_pitch: 0.4049,
    r_ankle_roll: -0.0467}
- beat: 4.25
  pose: {head_pan: -0.0096, head_tilt: 0.0009, l_shoulder_pitch: 0.5313, l_shoulder_roll: 0.2117, l_elbow: 1.2663, r_shoulder_pitch: 0.316, r_shoulder_roll: -0.3016, r_elbow: 1.3086, l_hip_yaw: 0.0734,
    l_hip_roll: 0.0638, l_hip_pitch: 0.5814, l_knee: 0.7278, l_ankle_pitch: 0.2257, l_ankle_roll: -0.0038, r_hip_yaw: 0.077, r_hip_roll: 0.1091, r_hip_pitch: 0.2959, r_knee: 0.6176, r_ankle_pitch: 0.4013,
    r_ankle_roll: -0.0492}
- beat: 4.375
  pose: {head_pan: -0.0039, head_tilt: 0.0048, l_shoulder_pitch: 0.4792, l_shoulder_roll: 0.2797, l_elbow: 1.2118, r_shoulder_pitch: 0.2112, r_shoulder_roll: -0.3524, r_elbow: 1.2787, l_hip_yaw: 0.0724,
    l_hip_roll: 0.073, l_hip_pitch: 0.5851, l_knee: 0.7364, l_ankle_pitch: 0.2324, l_ankle_roll: -0.0073, r_hip_yaw: 0.0761, r_hip_roll: 0.118, r_hip_pitch: 0.2911, r_knee: 0.6106, r_ankle_pitch: 0.4009,
    r_ankle_roll: -0.0525}
- beat: 4.5
  pose: {head_pan: 0.0031, head_tilt: 0.0194, l_shoulder_pitch: 0.3396, l_shoulder_roll: 0.3636, l_elbow: 1.1759, r_shoulder_pitch: 0.0487, r_shoulder_roll: -0.3968, r_elbow: 1.2237, l_hip_yaw: 0.0659,
    l_hip_roll: 0.0805, l_hip_pitch: 0.5921, l_knee: 0.7428, l_ankle_pitch: 0.2384, l_ankle_roll: -0.0107, r_hip_yaw: 0.0699, r_hip_roll: 0.1255, r_hip_pitch: 0.2883, r_knee: 0.6025, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0558}
- beat: 4.625
  pose: {head_pan: 0.006, head_tilt: 0.0401, l_shoulder_pitch: 0.1565, l_shoulder_roll: 0.4024, l_elbow: 1.1635, r_shoulder_pitch: -0.117, r_shoulder_roll: -0.3868, r_elbow: 1.1454, l_hip_yaw: 0.0653, l_hip_roll: 0.0869,
    l_hip_pitch: 0.6011, l_knee: 0.7483, l_ankle_pitch: 0.2451, l_ankle_roll: -0.0138, r_hip_yaw: 0.0698, r_hip_roll: 0.1316, r_hip_pitch: 0.2894, r_knee: 0.5934, r_ankle_pitch: 0.4023, r_ankle_roll: -0.0587}
- beat: 4.75
  pose: {head_pan: 0.0072, head_tilt: 0.0529, l_shoulder_pitch: -0.0108, l_shoulder_roll: 0.3659, l_elbow: 1.1737, r_shoulder_pitch: -0.235, r_shoulder_roll: -0.3288, r_elbow: 1.0841, l_hip_yaw: 0.0652,
    l_hip_roll: 0.0941, l_hip_pitch: 0.6062, l_knee: 0.757, l_ankle_pitch: 0.2545, l_ankle_roll: -0.0166, r_hip_yaw: 0.0699, r_hip_roll: 0.1385, r_hip_pitch: 0.2857, r_knee: 0.5851, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0613}
- beat: 4.875
  pose: {head_pan: 0.0093, head_tilt: 0.0533, l_shoulder_pitch: -0.1421, l_shoulder_roll: 0.3098, l_elbow: 1.1959, r_shoulder_pitch: -0.2999, r_shoulder_roll: -0.2668, r_elbow: 1.0556, l_hip_yaw: 0.0598,
    l_hip_roll: 0.101, l_hip_pitch: 0.6063, l_knee: 0.7671, l_ankle_pitch: 0.2642, l_ankle_roll: -0.019, r_hip_yaw: 0.0644, r_hip_roll: 0.1453, r_hip_pitch: 0.2759, r_knee: 0.5796, r_ankle_pitch: 0.4076,
    r_ankle_roll: -0.0636}
- beat: 5
  pose: {head_pan: 0.0109, head_tilt: 0.048, l_shoulder_pitch: -0.2395, l_shoulder_roll: 0.2664, l_elbow: 1.215, r_shoulder_pitch: -0.3247, r_shoulder_roll: -0.2221, r_elbow: 1.0427, l_hip_yaw: 0.052, l_hip_roll: 0.1049,
    l_hip_pitch: 0.6041, l_knee: 0.7743, l_ankle_pitch: 0.271, l_ankle_roll: -0.0204, r_hip_yaw: 0.0565, r_hip_roll: 0.1493, r_hip_pitch: 0.2661, r_knee: 0.5771, r_ankle_pitch: 0.4124, r_ankle_roll: -0.0649}
- beat: 5.125
  pose: {head_pan: 0.011, head_tilt: 0.0405, l_shoulder_pitch: -0.31, l_shoulder_roll: 0.2347, l_elbow: 1.2244, r_shoulder_pitch: -0.3192, r_shoulder_roll: -0.1982, r_elbow: 1.034, l_hip_yaw: 0.0429, l_hip_roll: 0.1036,
    l_hip_pitch: 0.6001, l_knee: 0.7762, l_ankle_pitch: 0.2738, l_ankle_roll: -0.0197, r_hip_yaw: 0.0473, r_hip_roll: 0.1482, r_hip_pitch: 0.2586, r_knee: 0.5781, r_ankle_pitch: 0.4178, r_ankle_roll: -0.0644}
- beat: 5.25
  pose: {head_pan: 0.0063, head_tilt: 0.0313, l_shoulder_pitch: -0.3187, l_shoulder_roll: 0.2175, l_elbow: 1.2157, r_shoulder_pitch: -0.2686, r_shoulder_roll: -0.2138, r_elbow: 1.0357, l_hip_yaw: 0.0338,
    l_hip_roll: 0.0928, l_hip_pitch: 0.5929, l_knee: 0.7687, l_ankle_pitch: 0.2695, l_ankle_roll: -0.0152, r_hip_yaw: 0.0381, r_hip_roll: 0.1379, r_hip_pitch: 0.2558, r_knee: 0.5851, r_ankle_pitch: 0.4235,
    r_ankle_roll: -0.0606}
- beat: 5.375
  pose: {head_pan: -0.0052, head_tilt: 0.0204, l_shoulder_pitch: -0.22, l_shoulder_roll: 0.2286, l_elbow: 1.2143, r_shoulder_pitch: -0.1584, r_shoulder_roll: -0.2775, r_elbow: 1.0864, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0789, l_hip_pitch: 0.5847, l_knee: 0.7562, l_ankle_pitch: 0.2594, l_ankle_roll: -0.0095, r_hip_yaw: 0.0333, r_hip_roll: 0.1246, r_hip_pitch: 0.2581, r_knee: 0.5958, r_ankle_pitch: 0.426,
    r_ankle_roll: -0.0554}
- beat: 5.5
  pose: {head_pan: -0.0197, head_tilt: 0.0051, l_shoulder_pitch: -0.0388, l_shoulder_roll: 0.2731, l_elbow: 1.298, r_shoulder_pitch: 0.0108, r_shoulder_roll: -0.3525, r_elbow: 1.2289, l_hip_yaw: 0.0295,
    l_hip_roll: 0.0773, l_hip_pitch: 0.58, l_knee: 0.752, l_ankle_pitch: 0.2512, l_ankle_roll: -0.0086, r_hip_yaw: 0.0332, r_hip_roll: 0.1231, r_hip_pitch: 0.2591, r_knee: 0.6026, r_ankle_pitch: 0.423,
    r_ankle_roll: -0.0545}
- beat: 5.625
  pose: {head_pan: -0.0293, head_tilt: -0.0114, l_shoulder_pitch: 0.1527, l_shoulder_roll: 0.3056, l_elbow: 1.4414, r_shoulder_pitch: 0.1992, r_shoulder_roll: -0.3917, r_elbow: 1.411, l_hip_yaw: 0.0259,
    l_hip_roll: 0.0824, l_hip_pitch: 0.5734, l_knee: 0.7559, l_ankle_pitch: 0.2486, l_ankle_roll: -0.0105, r_hip_yaw: 0.0289, r_hip_roll: 0.1281, r_hip_pitch: 0.2514, r_knee: 0.607, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0564}
- beat: 5.75
  pose: {head_pan: -0.0315, head_tilt: -0.0214, l_shoulder_pitch: 0.3206, l_shoulder_roll: 0.3023, l_elbow: 1.5454, r_shoulder_pitch: 0.366, r_shoulder_roll: -0.3886, r_elbow: 1.5514, l_hip_yaw: 0.0213,
    l_hip_roll: 0.0842, l_hip_pitch: 0.5641, l_knee: 0.7596, l_ankle_pitch: 0.249, l_ankle_roll: -0.0116, r_hip_yaw: 0.0237, r_hip_roll: 0.13, r_hip_pitch: 0.2409, r_knee: 0.6116, r_ankle_pitch: 0.4245,
    r_ankle_roll: -0.0575}
- beat: 5.875
  pose: {head_pan: -0.0309, head_tilt: -0.0296, l_shoulder_pitch: 0.4541, l_shoulder_roll: 0.2804, l_elbow: 1.5879, r_shoulder_pitch: 0.4926, r_shoulder_roll: -0.3651, r_elbow: 1.6075, l_hip_yaw: 0.0187,
    l_hip_roll: 0.0846, l_hip_pitch: 0.5544, l_knee: 0.7632, l_ankle_pitch: 0.2514, l_ankle_roll: -0.012, r_hip_yaw: 0.0207, r_hip_roll: 0.1304, r_hip_pitch: 0.2306, r_knee: 0.6155, r_ankle_pitch: 0.4276,
    r_ankle_roll: -0.0579}
- beat: 6
  pose: {head_pan: -0.0303, head_tilt: -0.0394, l_shoulder_pitch: 0.5607, l_shoulder_roll: 0.2531, l_elbow: 1.5932, r_shoulder_pitch: 0.5817, r_shoulder_roll: -0.3391, r_elbow: 1.6001, l_hip_yaw: 0.0188,
    l_hip_roll: 0.0856, l_hip_pitch: 0.5449, l_knee: 0.7682, l_ankle_pitch: 0.2557, l_ankle_roll: -0.0125, r_hip_yaw: 0.0203, r_hip_roll: 0.1315, r_hip_pitch: 0.2201, r_knee: 0.618, r_ankle_pitch: 0.4305,
    r_ankle_roll: -0.0584}
- beat: 6.125
  pose: {head_pan: -0.0304, head_tilt: -0.0515, l_shoulder_pitch: 0.658, l_shoulder_roll: 0.2235, l_elbow: 1.5786, r_shoulder_pitch: 0.6476, r_shoulder_roll: -0.3142, r_elbow: 1.5584, l_hip_yaw: 0.0221,
    l_hip_roll: 0.0888, l_hip_pitch: 0.5349, l_knee: 0.7759, l_ankle_pitch: 0.2627, l_ankle_roll: -0.0135, r_hip_yaw: 0.0231, r_hip_roll: 0.1346, r_hip_pitch: 0.2081, r_knee: 0.6193, r_ankle_pitch: 0.4329,
    r_ankle_roll: -0.0593}
- beat: 6.25
  pose: {head_pan: -0.0316, head_tilt: -0.0661, l_shoulder_pitch: 0.7437, l_shoulder_roll: 0.1973, l_elbow: 1.5496, r_shoulder_pitch: 0.688, r_shoulder_roll: -0.296, r_elbow: 1.5028, l_hip_yaw: 0.0315,
    l_hip_roll: 0.0969, l_hip_pitch: 0.5238, l_knee: 0.7891, l_ankle_pitch: 0.2748, l_ankle_roll: -0.0161, r_hip_yaw: 0.0319, r_hip_roll: 0.1423, r_hip_pitch: 0.1934, r_knee: 0.618, r_ankle_pitch: 0.4342,
    r_ankle_roll: -0.0615}
- beat: 6.375
  pose: {head_pan: -0.0333, head_tilt: -0.0767, l_shoulder_pitch: 0.7895, l_shoulder_roll: 0.1936, l_elbow: 1.5255, r_shoulder_pitch: 0.6985, r_shoulder_roll: -0.3054, r_elbow: 1.4735, l_hip_yaw: 0.046,
    l_hip_roll: 0.1088, l_hip_pitch: 0.5139, l_knee: 0.8052, l_ankle_pitch: 0.29, l_ankle_roll: -0.0199, r_hip_yaw: 0.046, r_hip_roll: 0.1536, r_hip_pitch: 0.179, r_knee: 0.6145, r_ankle_pitch: 0.4341,
    r_ankle_roll: -0.0647}
- beat: 6.5
  pose: {head_pan: -0.0337, head_tilt: -0.0713, l_shoulder_pitch: 0.7758, l_shoulder_roll: 0.2291, l_elbow: 1.5236, r_shoulder_pitch: 0.672, r_shoulder_roll: -0.3722, r_elbow: 1.4948, l_hip_yaw: 0.0543,
    l_hip_roll: 0.1164, l_hip_pitch: 0.513, l_knee: 0.8138, l_ankle_pitch: 0.2976, l_ankle_roll: -0.0222, r_hip_yaw: 0.0542, r_hip_roll: 0.1608, r_hip_pitch: 0.1749, r_knee: 0.6106, r_ankle_pitch: 0.4326,
    r_ankle_roll: -0.0665}
- beat: 6.625
  pose: {head_pan: -0.0307, head_tilt: -0.0484, l_shoulder_pitch: 0.6994, l_shoulder_roll: 0.2965, l_elbow: 1.5156, r_shoulder_pitch: 0.5812, r_shoulder_roll: -0.4797, r_elbow: 1.5448, l_hip_yaw: 0.0478,
    l_hip_roll: 0.1157, l_hip_pitch: 0.5283, l_knee: 0.8075, l_ankle_pitch: 0.2895, l_ankle_roll: -0.0216, r_hip_yaw: 0.0483, r_hip_roll: 0.1601, r_hip_pitch: 0.1888, r_knee: 0.6069, r_ankle_pitch: 0.4286,
    r_ankle_roll: -0.0661}
- beat: 6.75
  pose: {head_pan: -0.0262, head_tilt: -0.0226, l_shoulder_pitch: 0.5728, l_shoulder_roll: 0.3651, l_elbow: 1.464, r_shoulder_pitch: 0.4444, r_shoulder_roll: -0.566, r_elbow: 1.5612, l_hip_yaw: 0.0387,
    l_hip_roll: 0.1038, l_hip_pitch: 0.5465, l_knee: 0.7883, l_ankle_pitch: 0.2725, l_ankle_roll: -0.0174, r_hip_yaw: 0.0401, r_hip_roll: 0.1487, r_hip_pitch: 0.2131, r_knee: 0.6071, r_ankle_pitch: 0.4249,
    r_ankle_roll: -0.0624}
- beat: 6.875
  pose: {head_pan: -0.0253, head_tilt: -0.0029, l_shoulder_pitch: 0.4474, l_shoulder_roll: 0.3948, l_elbow: 1.3782, r_shoulder_pitch: 0.3161, r_shoulder_roll: -0.5927, r_elbow: 1.5209, l_hip_yaw: 0.038,
    l_hip_roll: 0.0894, l_hip_pitch: 0.5587, l_knee: 0.7689, l_ankle_pitch: 0.2586, l_ankle_roll: -0.0124, r_hip_yaw: 0.0402, r_hip_roll: 0.1347, r_hip_pitch: 0.2357, r_knee: 0.6092, r_ankle_pitch: 0.422,
    r_ankle_roll: -0.0578}
- beat: 7
  pose: {head_pan: -0.0286, head_tilt: 0.0111, l_shoulder_pitch: 0.3385, l_shoulder_roll: 0.3857, l_elbow: 1.2842, r_shoulder_pitch: 0.2069, r_shoulder_roll: -0.5702, r_elbow: 1.4488, l_hip_yaw: 0.0443,
    l_hip_roll: 0.0788, l_hip_pitch: 0.5671, l_knee: 0.7553, l_ankle_pitch: 0.2505, l_ankle_roll: -0.0087, r_hip_yaw: 0.0472, r_hip_roll: 0.1244, r_hip_pitch: 0.2535, r_knee: 0.6098, r_ankle_pitch: 0.4188,
    r_ankle_roll: -0.0543}
- beat: 7.125
  pose: {head_pan: -0.0348, head_tilt: 0.0223, l_shoulder_pitch: 0.2285, l_shoulder_roll: 0.3484, l_elbow: 1.1828, r_shoulder_pitch: 0.0984, r_shoulder_roll: -0.5107, r_elbow: 1.3544, l_hip_yaw: 0.0534,
    l_hip_roll: 0.0712, l_hip_pitch: 0.5749, l_knee: 0.7454, l_ankle_pitch: 0.2459, l_ankle_roll: -0.0061, r_hip_yaw: 0.0569, r_hip_roll: 0.1167, r_hip_pitch: 0.2691, r_knee: 0.6088, r_ankle_pitch: 0.4154,
    r_ankle_roll: -0.0517}
- beat: 7.25
  pose: {head_pan: -0.0409, head_tilt: 0.0317, l_shoulder_pitch: 0.0945, l_shoulder_roll: 0.2826, l_elbow: 1.0737, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.404, r_elbow: 1.2286, l_hip_yaw: 0.0576,
    l_hip_roll: 0.0609, l_hip_pitch: 0.5825, l_knee: 0.7332, l_ankle_pitch: 0.2408, l_ankle_roll: -0.0029, r_hip_yaw: 0.0618, r_hip_roll: 0.1065, r_hip_pitch: 0.2847, r_knee: 0.609, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0486}
- beat: 7.375
  pose: {head_pan: -0.036, head_tilt: 0.0397, l_shoulder_pitch: -0.0695, l_shoulder_roll: 0.2099, l_elbow: 1.0021, r_shoulder_pitch: -0.1371, r_shoulder_roll: -0.2752, r_elbow: 1.0934, l_hip_yaw: 0.0398,
    l_hip_roll: 0.0316, l_hip_pitch: 0.5854, l_knee: 0.7033, l_ankle_pitch: 0.2245, l_ankle_roll: 0.0063, r_hip_yaw: 0.0447, r_hip_roll: 0.0776, r_hip_pitch: 0.3044, r_knee: 0.623, r_ankle_pitch: 0.4255,
    r_ankle_roll: -0.0401}
- beat: 7.5
  pose: {head_pan: -0.0188, head_tilt: 0.0408, l_shoulder_pitch: -0.2162, l_shoulder_roll: 0.1747, l_elbow: 1.0369, r_shoulder_pitch: -0.175, r_shoulder_roll: -0.2206, r_elbow: 1.0412, l_hip_yaw: 0.0001,
    l_hip_roll: -0.0223, l_hip_pitch: 0.5789, l_knee: 0.652, l_ankle_pitch: 0.1932, l_ankle_roll: 0.0241, r_hip_yaw: 0.0058, r_hip_roll: 0.0244, r_hip_pitch: 0.3297, r_knee: 0.659, r_ankle_pitch: 0.4493,
    r_ankle_roll: -0.023}
- beat: 7.625
  pose: {head_pan: -0.0118, head_tilt: 0.0271, l_shoulder_pitch: -0.2303, l_shoulder_roll: 0.2003, l_elbow: 1.1412, r_shoulder_pitch: -0.1087, r_shoulder_roll: -0.2595, r_elbow: 1.1097, l_hip_yaw: -0.031,
    l_hip_roll: -0.0606, l_hip_pitch: 0.5701, l_knee: 0.6176, l_ankle_pitch: 0.1687, l_ankle_roll: 0.0369, r_hip_yaw: -0.0253, r_hip_roll: -0.0139, r_hip_pitch: 0.3449, r_knee: 0.6916, r_ankle_pitch: 0.4678,
    r_ankle_roll: -0.0101}
- beat: 7.75
  pose: {head_pan: -0.0138, head_tilt: 0.0078, l_shoulder_pitch: -0.1193, l_shoulder_roll: 0.2516, l_elbow: 1.2455, r_shoulder_pitch: 0.0216, r_shoulder_roll: -0.298, r_elbow: 1.2205, l_hip_yaw: -0.0499,
    l_hip_roll: -0.0737, l_hip_pitch: 0.5623, l_knee: 0.6069, l_ankle_pitch: 0.1567, l_ankle_roll: 0.0408, r_hip_yaw: -0.0447, r_hip_roll: -0.0272, r_hip_pitch: 0.3449, r_knee: 0.7099, r_ankle_pitch: 0.4769,
    r_ankle_roll: -0.006}
- beat: 7.875
  pose: {head_pan: -0.0164, head_tilt: -0.006, l_shoulder_pitch: 0.006, l_shoulder_roll: 0.2882, l_elbow: 1.3341, r_shoulder_pitch: 0.1487, r_shoulder_roll: -0.3037, r_elbow: 1.3157, l_hip_yaw: -0.0635,
    l_hip_roll: -0.075, l_hip_pitch: 0.5574, l_knee: 0.6057, l_ankle_pitch: 0.1509, l_ankle_roll: 0.0405, r_hip_yaw: -0.0587, r_hip_roll: -0.0287, r_hip_pitch: 0.3397, r_knee: 0.7182, r_ankle_pitch: 0.4809,
    r_ankle_roll: -0.0061}
- beat: 8
  pose: {head_pan: -0.018, head_tilt: -0.014, l_shoulder_pitch: 0.1154, l_shoulder_roll: 0.3058, l_elbow: 1.4102, r_shoulder_pitch: 0.2579, r_shoulder_roll: -0.2874, r_elbow: 1.3832, l_hip_yaw: -0.0742,
    l_hip_roll: -0.0716, l_hip_pitch: 0.5552, l_knee: 0.6076, l_ankle_pitch: 0.1477, l_ankle_roll: 0.0385, r_hip_yaw: -0.0697, r_hip_roll: -0.0254, r_hip_pitch: 0.3337, r_knee: 0.7211, r_ankle_pitch: 0.4824,
    r_ankle_roll: -0.0078}
- beat: 8.125
  pose: {head_pan: -0.0188, head_tilt: -0.0194, l_shoulder_pitch: 0.2255, l_shoulder_roll: 0.309, l_elbow: 1.4827, r_shoulder_pitch: 0.3673, r_shoulder_roll: -0.2577, r_elbow: 1.4302, l_hip_yaw: -0.0848,
    l_hip_roll: -0.0668, l_hip_pitch: 0.5535, l_knee: 0.6107, l_ankle_pitch: 0.1455, l_ankle_roll: 0.0362, r_hip_yaw: -0.0807, r_hip_roll: -0.0208, r_hip_pitch: 0.3269, r_knee: 0.7222, r_ankle_pitch: 0.4835,
    r_ankle_roll: -0.01}
- beat: 8.25
  pose: {head_pan: -0.0184, head_tilt: -0.024, l_shoulder_pitch: 0.3592, l_shoulder_roll: 0.2935, l_elbow: 1.5504, r_shoulder_pitch: 0.4951, r_shoulder_roll: -0.2144, r_elbow: 1.4459, l_hip_yaw: -0.0974,
    l_hip_roll: -0.0629, l_hip_pitch: 0.5501, l_knee: 0.6142, l_ankle_pitch: 0.1438, l_ankle_roll: 0.0341, r_hip_yaw: -0.0938, r_hip_roll: -0.0172, r_hip_pitch: 0.3177, r_knee: 0.724, r_ankle_pitch: 0.4859,
    r_ankle_roll: -0.0118}
- beat: 8.375
  pose: {head_pan: -0.0165, head_tilt: -0.0294, l_shoulder_pitch: 0.5206, l_shoulder_roll: 0.2631, l_elbow: 1.589, r_shoulder_pitch: 0.6258, r_shoulder_roll: -0.1713, r_elbow: 1.4177, l_hip_yaw: -0.1108,
    l_hip_roll: -0.0648, l_hip_pitch: 0.5434, l_knee: 0.6157, l_ankle_pitch: 0.1418, l_ankle_roll: 0.034, r_hip_yaw: -0.1077, r_hip_roll: -0.0196, r_hip_pitch: 0.3079, r_knee: 0.7297, r_ankle_pitch: 0.4912,
    r_ankle_roll: -0.0114}
- beat: 8.5
  pose: {head_pan: -0.0154, head_tilt: -0.0359, l_shoulder_pitch: 0.66, l_shoulder_roll: 0.2507, l_elbow: 1.5762, r_shoulder_pitch: 0.6976, r_shoulder_roll: -0.1657, r_elbow: 1.3928, l_hip_yaw: -0.1214,
    l_hip_roll: -0.0718, l_hip_pitch: 0.5353, l_knee: 0.6152, l_ankle_pitch: 0.1406, l_ankle_roll: 0.036, r_hip_yaw: -0.1187, r_hip_roll: -0.027, r_hip_pitch: 0.2998, r_knee: 0.7373, r_ankle_pitch: 0.498,
    r_ankle_roll: -0.0089}
- beat: 8.625
  pose: {head_pan: -0.0164, head_tilt: -0.0398, l_shoulder_pitch: 0.6932, l_shoulder_roll: 0.279, l_elbow: 1.5325, r_shoulder_pitch: 0.6963, r_shoulder_roll: -0.2222, r_elbow: 1.3988, l_hip_yaw: -0.1283,
    l_hip_roll: -0.0773, l_hip_pitch: 0.5283, l_knee: 0.6166, l_ankle_pitch: 0.1426, l_ankle_roll: 0.0381, r_hip_yaw: -0.1259, r_hip_roll: -0.0329, r_hip_pitch: 0.2911, r_knee: 0.7407, r_ankle_pitch: 0.5038,
    r_ankle_roll: -0.0065}
- beat: 8.75
  pose: {head_pan: -0.0174, head_tilt: -0.0333, l_shoulder_pitch: 0.6301, l_shoulder_roll: 0.3279, l_elbow: 1.4926, r_shoulder_pitch: 0.6447, r_shoulder_roll: -0.3064, r_elbow: 1.4126, l_hip_yaw: -0.1281,
    l_hip_roll: -0.0838, l_hip_pitch: 0.5237, l_knee: 0.6159, l_ankle_pitch: 0.1451, l_ankle_roll: 0.0408, r_hip_yaw: -0.1257, r_hip_roll: -0.0395, r_hip_pitch: 0.2881, r_knee: 0.743, r_ankle_pitch: 0.5077,
    r_ankle_roll: -0.0036}
- beat: 8.875
  pose: {head_pan: -0.0177, head_tilt: -0.0214, l_shoulder_pitch: 0.5344, l_shoulder_roll: 0.3717, l_elbow: 1.4586, r_shoulder_pitch: 0.5659, r_shoulder_roll: -0.3759, r_elbow: 1.4192, l_hip_yaw: -0.12,
    l_hip_roll: -0.0921, l_hip_pitch: 0.52, l_knee: 0.6131, l_ankle_pitch: 0.1477, l_ankle_roll: 0.0443, r_hip_yaw: -0.1176, r_hip_roll: -0.0476, r_hip_pitch: 0.2903, r_knee: 0.746, r_ankle_pitch: 0.5101,
    r_ankle_roll: -0.0003}
- beat: 9
  pose: {head_pan: -0.0184, head_tilt: -0.009, l_shoulder_pitch: 0.4356, l_shoulder_roll: 0.3977, l_elbow: 1.4194, r_shoulder_pitch: 0.4772, r_shoulder_roll: -0.4228, r_elbow: 1.4097, l_hip_yaw: -0.107,
    l_hip_roll: -0.1015, l_hip_pitch: 0.5159, l_knee: 0.6094, l_ankle_pitch: 0.1505, l_ankle_roll: 0.0481, r_hip_yaw: -0.1045, r_hip_roll: -0.0568, r_hip_pitch: 0.2948, r_knee: 0.7497, r_ankle_pitch: 0.5118,
    r_ankle_roll: 0.0033}
- beat: 9.125
  pose: {head_pan: -0.0205, head_tilt: 0.0037, l_shoulder_pitch: 0.3289, l_shoulder_roll: 0.4026, l_elbow: 1.3649, r_shoulder_pitch: 0.3756, r_shoulder_roll: -0.4526, r_elbow: 1.3794, l_hip_yaw: -0.0897,
    l_hip_roll: -0.1127, l_hip_pitch: 0.5112, l_knee: 0.6049, l_ankle_pitch: 0.1541, l_ankle_roll: 0.0525, r_hip_yaw: -0.087, r_hip_roll: -0.0678, r_hip_pitch: 0.3009, r_knee: 0.7541, r_ankle_pitch: 0.5133,
    r_ankle_roll: 0.0075}
- beat: 9.25
  pose: {head_pan: -0.0249, head_tilt: 0.0165, l_shoulder_pitch: 0.1955, l_shoulder_roll: 0.3669, l_elbow: 1.2808, r_shoulder_pitch: 0.2441, r_shoulder_roll: -0.4514, r_elbow: 1.3108, l_hip_yaw: -0.0661,
    l_hip_roll: -0.1276, l_hip_pitch: 0.504, l_knee: 0.5994, l_ankle_pitch: 0.1597, l_ankle_roll: 0.0583, r_hip_yaw: -0.0632, r_hip_roll: -0.0826, r_hip_pitch: 0.3082, r_knee: 0.7598, r_ankle_pitch: 0.5156,
    r_ankle_roll: 0.0132}
- beat: 9.375
  pose: {head_pan: -0.0287, head_tilt: 0.0236, l_shoulder_pitch: 0.0281, l_shoulder_roll: 0.2722, l_elbow: 1.1806, r_shoulder_pitch: 0.0771, r_shoulder_roll: -0.3856, r_elbow: 1.2041, l_hip_yaw: -0.0423,
    l_hip_roll: -0.1478, l_hip_pitch: 0.4915, l_knee: 0.5939, l_ankle_pitch: 0.169, l_ankle_roll: 0.0656, r_hip_yaw: -0.0393, r_hip_roll: -0.103, r_hip_pitch: 0.3109, r_knee: 0.7675, r_ankle_pitch: 0.5228,
    r_ankle_roll: 0.0207}
- beat: 9.5
  pose: {head_pan: -0.0248, head_tilt: 0.0184, l_shoulder_pitch: -0.153, l_shoulder_roll: 0.1692, l_elbow: 1.1357, r_shoulder_pitch: -0.1009, r_shoulder_roll: -0.2643, r_elbow: 1.1298, l_hip_yaw: -0.0302,
    l_hip_roll: -0.1746, l_hip_pitch: 0.4716, l_knee: 0.588, l_ankle_pitch: 0.1799, l_ankle_roll: 0.0738, r_hip_yaw: -0.0274, r_hip_roll: -0.1308, r_hip_pitch: 0.3046, r_knee: 0.7807, r_ankle_pitch: 0.5393,
    r_ankle_roll: 0.0299}
- beat: 9.625
  pose: {head_pan: -0.0233, head_tilt: 0.0058, l_shoulder_pitch: -0.2658, l_shoulder_roll: 0.1487, l_elbow: 1.1672, r_shoulder_pitch: -0.2096, r_shoulder_roll: -0.1956, r_elbow: 1.1336, l_hip_yaw: -0.022,
    l_hip_roll: -0.1946, l_hip_pitch: 0.4525, l_knee: 0.5852, l_ankle_pitch: 0.1893, l_ankle_roll: 0.0791, r_hip_yaw: -0.0195, r_hip_roll: -0.1517, r_hip_pitch: 0.2949, r_knee: 0.7922, r_ankle_pitch: 0.5535,
    r_ankle_roll: 0.0362}
- beat: 9.75
  pose: {head_pan: -0.0324, head_tilt: -0.0053, l_shoulder_pitch: -0.2404, l_shoulder_roll: 0.1892, l_elbow: 1.225, r_shoulder_pitch: -0.1959, r_shoulder_roll: -0.2177, r_elbow: 1.174, l_hip_yaw: -0.013,
    l_hip_roll: -0.1976, l_hip_pitch: 0.4425, l_knee: 0.588, l_ankle_pitch: 0.194, l_ankle_roll: 0.0798, r_hip_yaw: -0.0109, r_hip_roll: -0.1547, r_hip_pitch: 0.2875, r_knee: 0.7952, r_ankle_pitch: 0.5558,
    r_ankle_roll: 0.037}
- beat: 9.875
  pose: {head_pan: -0.0413, head_tilt: -0.0122, l_shoulder_pitch: -0.1481, l_shoulder_roll: 0.2249, l_elbow: 1.2884, r_shoulder_pitch: -0.1195, r_shoulder_roll: -0.2669, r_elbow: 1.2263, l_hip_yaw: -0.009,
    l_hip_roll: -0.1962, l_hip_pitch: 0.4402, l_knee: 0.5894, l_ankle_pitch: 0.1924, l_ankle_roll: 0.0798, r_hip_yaw: -0.0071, r_hip_roll: -0.1533, r_hip_pitch: 0.2867, r_knee: 0.7973, r_ankle_pitch: 0.5534,
    r_ankle_roll: 0.0368}
- beat: 10
  pose: {head_pan: -0.0454, head_tilt: -0.0159, l_shoulder_pitch: -0.0472, l_shoulder_roll: 0.242, l_elbow: 1.3555, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.303, r_elbow: 1.2842, l_hip_yaw: -0.0089,
    l_hip_roll: -0.1975, l_hip_pitch: 0.4421, l_knee: 0.587, l_ankle_pitch: 0.1864, l_ankle_roll: 0.0808, r_hip_yaw: -0.0071, r_hip_roll: -0.1546, r_hip_pitch: 0.2923, r_knee: 0.8021, r_ankle_pitch: 0.551,
    r_ankle_roll: 0.0379}
- beat: 10.125
  pose: {head_pan: -0.0462, head_tilt: -0.0179, l_shoulder_pitch: 0.0601, l_shoulder_roll: 0.249, l_elbow: 1.4311, r_shoulder_pitch: 0.0765, r_shoulder_roll: -0.3165, r_elbow: 1.3478, l_hip_yaw: -0.0103,
    l_hip_roll: -0.2017, l_hip_pitch: 0.4461, l_knee: 0.5816, l_ankle_pitch: 0.1778, l_ankle_roll: 0.0825, r_hip_yaw: -0.0085, r_hip_roll: -0.159, r_hip_pitch: 0.3026, r_knee: 0.8099, r_ankle_pitch: 0.5492,
    r_ankle_roll: 0.0398}
- beat: 10.25
  pose: {head_pan: -0.0437, head_tilt: -0.0181, l_shoulder_pitch: 0.1894, l_shoulder_roll: 0.2479, l_elbow: 1.5195, r_shoulder_pitch: 0.2066, r_shoulder_roll: -0.2901, r_elbow: 1.4162, l_hip_yaw: -0.0135,
    l_hip_roll: -0.2087, l_hip_pitch: 0.4529, l_knee: 0.5728, l_ankle_pitch: 0.1654, l_ankle_roll: 0.0847, r_hip_yaw: -0.0116, r_hip_roll: -0.1665, r_hip_pitch: 0.319, r_knee: 0.8217, r_ankle_pitch: 0.5478,
    r_ankle_roll: 0.0424}
- beat: 10.375
  pose: {head_pan: -0.0381, head_tilt: -0.0186, l_shoulder_pitch: 0.3286, l_shoulder_roll: 0.2345, l_elbow: 1.5933, r_shoulder_pitch: 0.3544, r_shoulder_roll: -0.2085, r_elbow: 1.4594, l_hip_yaw: -0.0217,
    l_hip_roll: -0.2173, l_hip_pitch: 0.4619, l_knee: 0.5619, l_ankle_pitch: 0.1505, l_ankle_roll: 0.0866, r_hip_yaw: -0.0196, r_hip_roll: -0.1757, r_hip_pitch: 0.3385, r_knee: 0.8363, r_ankle_pitch: 0.5479,
    r_ankle_roll: 0.0449}
- beat: 10.5
  pose: {head_pan: -0.0303, head_tilt: -0.028, l_shoulder_pitch: 0.4186, l_shoulder_roll: 0.2098, l_elbow: 1.6018, r_shoulder_pitch: 0.461, r_shoulder_roll: -0.1117, r_elbow: 1.4248, l_hip_yaw: -0.0338,
    l_hip_roll: -0.2263, l_hip_pitch: 0.4638, l_knee: 0.5554, l_ankle_pitch: 0.1415, l_ankle_roll: 0.0883, r_hip_yaw: -0.0317, r_hip_roll: -0.1854, r_hip_pitch: 0.3458, r_knee: 0.8493, r_ankle_pitch: 0.5529,
    r_ankle_roll: 0.0473}
- beat: 10.625
  pose: {head_pan: -0.0245, head_tilt: -0.0431, l_shoulder_pitch: 0.4509, l_shoulder_roll: 0.201, l_elbow: 1.5486, r_shoulder_pitch: 0.4988, r_shoulder_roll: -0.0628, r_elbow: 1.3413, l_hip_yaw: -0.0405,
    l_hip_roll: -0.2294, l_hip_pitch: 0.4548, l_knee: 0.5587, l_ankle_pitch: 0.1442, l_ankle_roll: 0.0884, r_hip_yaw: -0.0388, r_hip_roll: -0.1888, r_hip_pitch: 0.3335, r_knee: 0.853, r_ankle_pitch: 0.5594,
    r_ankle_roll: 0.0477}
- beat: 10.75
  pose: {head_pan: -0.0229, head_tilt: -0.0459, l_shoulder_pitch: 0.4624, l_shoulder_roll: 0.2182, l_elbow: 1.4805, r_shoulder_pitch: 0.4928, r_shoulder_roll: -0.075, r_elbow: 1.3057, l_hip_yaw: -0.0468,
    l_hip_roll: -0.2177, l_hip_pitch: 0.4528, l_knee: 0.567, l_ankle_pitch: 0.1491, l_ankle_roll: 0.0843, r_hip_yaw: -0.0453, r_hip_roll: -0.1765, r_hip_pitch: 0.3195, r_knee: 0.8429, r_ankle_pitch: 0.5579,
    r_ankle_roll: 0.043}
- beat: 10.875
  pose: {head_pan: -0.0225, head_tilt: -0.0373, l_shoulder_pitch: 0.4596, l_shoulder_roll: 0.2426, l_elbow: 1.4245, r_shoulder_pitch: 0.461, r_shoulder_roll: -0.1226, r_elbow: 1.3097, l_hip_yaw: -0.0596,
    l_hip_roll: -0.1981, l_hip_pitch: 0.4609, l_knee: 0.5751, l_ankle_pitch: 0.1506, l_ankle_roll: 0.078, r_hip_yaw: -0.0581, r_hip_roll: -0.156, r_hip_pitch: 0.311, r_knee: 0.8265, r_ankle_pitch: 0.5517,
    r_ankle_roll: 0.0359}
- beat: 11
  pose: {head_pan: -0.0215, head_tilt: -0.0248, l_shoulder_pitch: 0.4398, l_shoulder_roll: 0.2638, l_elbow: 1.3844, r_shoulder_pitch: 0.4102, r_shoulder_roll: -0.1842, r_elbow: 1.3172, l_hip_yaw: -0.077,
    l_hip_roll: -0.1776, l_hip_pitch: 0.4725, l_knee: 0.5826, l_ankle_pitch: 0.1507, l_ankle_roll: 0.0717, r_hip_yaw: -0.0752, r_hip_roll: -0.1349, r_hip_pitch: 0.3043, r_knee: 0.8091, r_ankle_pitch: 0.5452,
    r_ankle_roll: 0.029}
- beat: 11.125
  pose: {head_pan: -0.019, head_tilt: -0.0112, l_shoulder_pitch: 0.3991, l_shoulder_roll: 0.2841, l_elbow: 1.3526, r_shoulder_pitch: 0.3385, r_shoulder_roll: -0.2517, r_elbow: 1.3157, l_hip_yaw: -0.0964,
    l_hip_roll: -0.1559, l_hip_pitch: 0.4854, l_knee: 0.5909, l_ankle_pitch: 0.1513, l_ankle_roll: 0.0651, r_hip_yaw: -0.0944, r_hip_roll: -0.1128, r_hip_pitch: 0.2969, r_knee: 0.7903, r_ankle_pitch: 0.5388,
    r_ankle_roll: 0.022}
- beat: 11.25
  pose: {head_pan: -0.0141, head_tilt: 0.0037, l_shoulder_pitch: 0.3159, l_shoulder_roll: 0.3066, l_elbow: 1.324, r_shoulder_pitch: 0.2277, r_shoulder_roll: -0.3177, r_elbow: 1.2942, l_hip_yaw: -0.1147,
    l_hip_roll: -0.1293, l_hip_pitch: 0.5005, l_knee: 0.6024, l_ankle_pitch: 0.1546, l_ankle_roll: 0.057, r_hip_yaw: -0.1123, r_hip_roll: -0.0858, r_hip_pitch: 0.2881, r_knee: 0.7663, r_ankle_pitch: 0.5307,
    r_ankle_roll: 0.0135}
- beat: 11.375
  pose: {head_pan: -0.0077, head_tilt: 0.0174, l_shoulder_pitch: 0.1698, l_shoulder_roll: 0.3183, l_elbow: 1.291, r_shoulder_pitch: 0.0685, r_shoulder_roll: -0.3459, r_elbow: 1.2451, l_hip_yaw: -0.1194,
    l_hip_roll: -0.0983, l_hip_pitch: 0.5149, l_knee: 0.6193, l_ankle_pitch: 0.1653, l_ankle_roll: 0.0475, r_hip_yaw: -0.1167, r_hip_roll: -0.054, r_hip_pitch: 0.2775, r_knee: 0.7363, r_ankle_pitch: 0.5194,
    r_ankle_roll: 0.0032}
- beat: 11.5
  pose: {head_pan: -0.0001, head_tilt: 0.0262, l_shoulder_pitch: -0.0189, l_shoulder_roll: 0.2782, l_elbow: 1.2534, r_shoulder_pitch: -0.1197, r_shoulder_roll: -0.3095, r_elbow: 1.2012, l_hip_yaw: -0.1073,
    l_hip_roll: -0.0705, l_hip_pitch: 0.5225, l_knee: 0.641, l_ankle_pitch: 0.1849, l_ankle_roll: 0.0393, r_hip_yaw: -0.1043, r_hip_roll: -0.0252, r_hip_pitch: 0.2633, r_knee: 0.7059, r_ankle_pitch: 0.5088,
    r_ankle_roll: -0.0061}
- beat: 11.625
  pose: {head_pan: 0.0108, head_tilt: 0.0275, l_shoulder_pitch: -0.2069, l_shoulder_roll: 0.2032, l_elbow: 1.2413, r_shoulder_pitch: -0.2853, r_shoulder_roll: -0.2506, r_elbow: 1.1861, l_hip_yaw: -0.0957,
    l_hip_roll: -0.0541, l_hip_pitch: 0.5223, l_knee: 0.6605, l_ankle_pitch: 0.2055, l_ankle_roll: 0.0349, r_hip_yaw: -0.0926, r_hip_roll: -0.0081, r_hip_pitch: 0.2465, r_knee: 0.6843, r_ankle_pitch: 0.505,
    r_ankle_roll: -0.0112}
- beat: 11.75
  pose: {head_pan: 0.0182, head_tilt: 0.0241, l_shoulder_pitch: -0.3413, l_shoulder_roll: 0.1609, l_elbow: 1.2573, r_shoulder_pitch: -0.3625, r_shoulder_roll: -0.2257, r_elbow: 1.1787, l_hip_yaw: -0.0818,
    l_hip_roll: -0.0461, l_hip_pitch: 0.5187, l_knee: 0.6734, l_ankle_pitch: 0.2207, l_ankle_roll: 0.0329, r_hip_yaw: -0.0787, r_hip_roll: 0.0003, r_hip_pitch: 0.2355, r_knee: 0.6727, r_ankle_pitch: 0.5031,
    r_ankle_roll: -0.0135}
- beat: 11.875
  pose: {head_pan: 0.0168, head_tilt: 0.0196, l_shoulder_pitch: -0.3855, l_shoulder_roll: 0.1633, l_elbow: 1.2798, r_shoulder_pitch: -0.3547, r_shoulder_roll: -0.2287, r_elbow: 1.1704, l_hip_yaw: -0.0614,
    l_hip_roll: -0.0356, l_hip_pitch: 0.5177, l_knee: 0.6844, l_ankle_pitch: 0.2311, l_ankle_roll: 0.0296, r_hip_yaw: -0.0583, r_hip_roll: 0.0113, r_hip_pitch: 0.2318, r_knee: 0.6641, r_ankle_pitch: 0.4967,
    r_ankle_roll: -0.0174}
- beat: 12
  pose: {head_pan: 0.0101, head_tilt: 0.0136, l_shoulder_pitch: -0.353, l_shoulder_roll: 0.1942, l_elbow: 1.3018, r_shoulder_pitch: -0.2977, r_shoulder_roll: -0.2375, r_elbow: 1.1699, l_hip_yaw: -0.0398,
    l_hip_roll: -0.0198, l_hip_pitch: 0.52, l_knee: 0.6963, l_ankle_pitch: 0.2387, l_ankle_roll: 0.0239, r_hip_yaw: -0.0368, r_hip_roll: 0.0273, r_hip_pitch: 0.2311, r_knee: 0.6553, r_ankle_pitch: 0.4866,
    r_ankle_roll: -0.0234}
- beat: 12.125
  pose: {head_pan: 0.0022, head_tilt: 0.005, l_shoulder_pitch: -0.2766, l_shoulder_roll: 0.2389, l_elbow: 1.3304, r_shoulder_pitch: -0.2126, r_shoulder_roll: -0.2492, r_elbow: 1.1871, l_hip_yaw: -0.0186,
    l_hip_roll: -0.0007, l_hip_pitch: 0.5234, l_knee: 0.7098, l_ankle_pitch: 0.2455, l_ankle_roll: 0.0168, r_hip_yaw: -0.0158, r_hip_roll: 0.0466, r_hip_pitch: 0.2305, r_knee: 0.6462, r_ankle_pitch: 0.4749,
    r_ankle_roll: -0.0306}
- beat: 12.25
  pose: {head_pan: -0.0051, head_tilt: -0.0087, l_shoulder_pitch: -0.1536, l_shoulder_roll: 0.2908, l_elbow: 1.3833, r_shoulder_pitch: -0.0882, r_shoulder_roll: -0.2729, r_elbow: 1.2429, l_hip_yaw: 0.0036,
    l_hip_roll: 0.0217, l_hip_pitch: 0.5266, l_knee: 0.726, l_ankle_pitch: 0.2526, l_ankle_roll: 0.0087, r_hip_yaw: 0.0061, r_hip_roll: 0.0689, r_hip_pitch: 0.2284, r_knee: 0.6371, r_ankle_pitch: 0.462,
    r_ankle_roll: -0.0385}
- beat: 12.375
  pose: {head_pan: -0.0093, head_tilt: -0.0298, l_shoulder_pitch: 0.0131, l_shoulder_roll: 0.3217, l_elbow: 1.4696, r_shoulder_pitch: 0.0781, r_shoulder_roll: -0.3139, r_elbow: 1.347, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0423, l_hip_pitch: 0.5229, l_knee: 0.744, l_ankle_pitch: 0.2621, l_ankle_roll: 0.0019, r_hip_yaw: 0.0295, r_hip_roll: 0.0891, r_hip_pitch: 0.2208, r_knee: 0.631, r_ankle_pitch: 0.4513,
    r_ankle_roll: -0.045}
- beat: 12.5
  pose: {head_pan: -0.0106, head_tilt: -0.0639, l_shoulder_pitch: 0.2049, l_shoulder_roll: 0.3056, l_elbow: 1.5216, r_shoulder_pitch: 0.2699, r_shoulder_roll: -0.3377, r_elbow: 1.4325, l_hip_yaw: 0.0568,
    l_hip_roll: 0.0524, l_hip_pitch: 0.4955, l_knee: 0.7632, l_ankle_pitch: 0.2814, l_ankle_roll: -0.0009, r_hip_yaw: 0.0575, r_hip_roll: 0.0987, r_hip_pitch: 0.1958, r_knee: 0.6341, r_ankle_pitch: 0.452,
    r_ankle_roll: -0.0472}
- beat: 12.625
  pose: {head_pan: -0.0126, head_tilt: -0.1079, l_shoulder_pitch: 0.3968, l_shoulder_roll: 0.2709, l_elbow: 1.4877, r_shoulder_pitch: 0.4611, r_shoulder_roll: -0.3262, r_elbow: 1.4427, l_hip_yaw: 0.0893,
    l_hip_roll: 0.0595, l_hip_pitch: 0.4512, l_knee: 0.7845, l_ankle_pitch: 0.3092, l_ankle_roll: -0.0029, r_hip_yaw: 0.0883, r_hip_roll: 0.1048, r_hip_pitch: 0.1569, r_knee: 0.6422, r_ankle_pitch: 0.4611,
    r_ankle_roll: -0.0482}
- beat: 12.75
  pose: {head_pan: -0.0175, head_tilt: -0.1409, l_shoulder_pitch: 0.5644, l_shoulder_roll: 0.2494, l_elbow: 1.4358, r_shoulder_pitch: 0.6209, r_shoulder_roll: -0.3252, r_elbow: 1.4252, l_hip_yaw: 0.111,
    l_hip_roll: 0.0776, l_hip_pitch: 0.4242, l_knee: 0.808, l_ankle_pitch: 0.333, l_ankle_roll: -0.0088, r_hip_yaw: 0.1088, r_hip_roll: 0.1217, r_hip_pitch: 0.1266, r_knee: 0.6422, r_ankle_pitch: 0.4647,
    r_ankle_roll: -0.053}
- beat: 12.875
  pose: {head_pan: -0.0212, head_tilt: -0.1569, l_shoulder_pitch: 0.696, l_shoulder_roll: 0.2453, l_elbow: 1.4182, r_shoulder_pitch: 0.7276, r_shoulder_roll: -0.351, r_elbow: 1.4284, l_hip_yaw: 0.1141,
    l_hip_roll: 0.0959, l_hip_pitch: 0.418, l_knee: 0.826, l_ankle_pitch: 0.3457, l_ankle_roll: -0.0148, r_hip_yaw: 0.1114, r_hip_roll: 0.1393, r_hip_pitch: 0.1104, r_knee: 0.6371, r_ankle_pitch: 0.4641,
    r_ankle_roll: -0.0584}
- beat: 13
  pose: {head_pan: -0.0218, head_tilt: -0.1626, l_shoulder_pitch: 0.7943, l_shoulder_roll: 0.2591, l_elbow: 1.435, r_shoulder_pitch: 0.7827, r_shoulder_roll: -0.3932, r_elbow: 1.4562, l_hip_yaw: 0.1038,
    l_hip_roll: 0.1053, l_hip_pitch: 0.4225, l_knee: 0.8349, l_ankle_pitch: 0.3482, l_ankle_roll: -0.018, r_hip_yaw: 0.101, r_hip_roll: 0.1487, r_hip_pitch: 0.1046, r_knee: 0.6326, r_ankle_pitch: 0.4634,
    r_ankle_roll: -0.0616}
- beat: 13.125
  pose: {head_pan: -0.0206, head_tilt: -0.165, l_shoulder_pitch: 0.8726, l_shoulder_roll: 0.2927, l_elbow: 1.4731, r_shoulder_pitch: 0.8078, r_shoulder_roll: -0.4486, r_elbow: 1.5024, l_hip_yaw: 0.0869,
    l_hip_roll: 0.108, l_hip_pitch: 0.4322, l_knee: 0.8368, l_ankle_pitch: 0.3442, l_ankle_roll: -0.0191, r_hip_yaw: 0.0842, r_hip_roll: 0.1519, r_hip_pitch: 0.1055, r_knee: 0.6291, r_ankle_pitch: 0.463,
    r_ankle_roll: -0.0631}
- beat: 13.25
  pose: {head_pan: -0.0177, head_tilt: -0.1657, l_shoulder_pitch: 0.9281, l_shoulder_roll: 0.3647, l_elbow: 1.5361, r_shoulder_pitch: 0.8057, r_shoulder_roll: -0.5314, r_elbow: 1.5735, l_hip_yaw: 0.063,
    l_hip_roll: 0.1045, l_hip_pitch: 0.4504, l_knee: 0.83, l_ankle_pitch: 0.3315, l_ankle_roll: -0.0183, r_hip_yaw: 0.0608, r_hip_roll: 0.1492, r_hip_pitch: 0.1166, r_knee: 0.6263, r_ankle_pitch: 0.4613,
    r_ankle_roll: -0.0631}
- beat: 13.375
  pose: {head_pan: -0.0141, head_tilt: -0.1648, l_shoulder_pitch: 0.9478, l_shoulder_roll: 0.4965, l_elbow: 1.604, r_shoulder_pitch: 0.7817, r_shoulder_roll: -0.6563, r_elbow: 1.6457, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0951, l_hip_pitch: 0.4818, l_knee: 0.8102, l_ankle_pitch: 0.3058, l_ankle_roll: -0.0158, r_hip_yaw: 0.0328, r_hip_roll: 0.1406, r_hip_pitch: 0.1455, r_knee: 0.6239, r_ankle_pitch: 0.4556,
    r_ankle_roll: -0.0614}
- beat: 13.5
  pose: {head_pan: -0.012, head_tilt: -0.1661, l_shoulder_pitch: 0.9783, l_shoulder_roll: 0.6542, l_elbow: 1.5896, r_shoulder_pitch: 0.7891, r_shoulder_roll: -0.8005, r_elbow: 1.6132, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0842, l_hip_pitch: 0.5198, l_knee: 0.7811, l_ankle_pitch: 0.2715, l_ankle_roll: -0.0128, r_hip_yaw: 0.0052, r_hip_roll: 0.1303, r_hip_pitch: 0.1865, r_knee: 0.623, r_ankle_pitch: 0.4467,
    r_ankle_roll: -0.0589}
- beat: 13.625
  pose: {head_pan: -0.012, head_tilt: -0.1724, l_shoulder_pitch: 1.079, l_shoulder_roll: 0.7615, l_elbow: 1.4618, r_shoulder_pitch: 0.8825, r_shoulder_roll: -0.9013, r_elbow: 1.4635, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0754, l_hip_pitch: 0.5515, l_knee: 0.7525, l_ankle_pitch: 0.2392, l_ankle_roll: -0.0102, r_hip_yaw: -0.0164, r_hip_roll: 0.1216, r_hip_pitch: 0.2249, r_knee: 0.625, r_ankle_pitch: 0.4384,
    r_ankle_roll: -0.0564}
- beat: 13.75
  pose: {head_pan: -0.0128, head_tilt: -0.179, l_shoulder_pitch: 1.2193, l_shoulder_roll: 0.7932, l_elbow: 1.3036, r_shoulder_pitch: 1.0151, r_shoulder_roll: -0.9421, r_elbow: 1.2996, l_hip_yaw: -0.0334,
    l_hip_roll: 0.0691, l_hip_pitch: 0.5762, l_knee: 0.7274, l_ankle_pitch: 0.2117, l_ankle_roll: -0.0082, r_hip_yaw: -0.0306, r_hip_roll: 0.1152, r_hip_pitch: 0.2583, r_knee: 0.6284, r_ankle_pitch: 0.4308,
    r_ankle_roll: -0.0544}
- beat: 13.875
  pose: {head_pan: -0.0136, head_tilt: -0.1835, l_shoulder_pitch: 1.337, l_shoulder_roll: 0.7813, l_elbow: 1.1705, r_shoulder_pitch: 1.113, r_shoulder_roll: -0.9533, r_elbow: 1.1659, l_hip_yaw: -0.0436,
    l_hip_roll: 0.0666, l_hip_pitch: 0.5959, l_knee: 0.7087, l_ankle_pitch: 0.1905, l_ankle_roll: -0.0073, r_hip_yaw: -0.04, r_hip_roll: 0.1126, r_hip_pitch: 0.2849, r_knee: 0.6307, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.0534}
- beat: 14
  pose: {head_pan: -0.014, head_tilt: -0.186, l_shoulder_pitch: 1.4105, l_shoulder_roll: 0.7601, l_elbow: 1.0631, r_shoulder_pitch: 1.1592, r_shoulder_roll: -0.9571, r_elbow: 1.0583, l_hip_yaw: -0.0515,
    l_hip_roll: 0.0676, l_hip_pitch: 0.6114, l_knee: 0.6964, l_ankle_pitch: 0.1753, l_ankle_roll: -0.0074, r_hip_yaw: -0.0473, r_hip_roll: 0.1133, r_hip_pitch: 0.304, r_knee: 0.6313, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0534}
- beat: 14.125
  pose: {head_pan: -0.0139, head_tilt: -0.1868, l_shoulder_pitch: 1.4479, l_shoulder_roll: 0.7466, l_elbow: 0.9659, r_shoulder_pitch: 1.1725, r_shoulder_roll: -0.9623, r_elbow: 0.9605, l_hip_yaw: -0.0597,
    l_hip_roll: 0.0698, l_hip_pitch: 0.6246, l_knee: 0.687, l_ankle_pitch: 0.163, l_ankle_roll: -0.0081, r_hip_yaw: -0.0551, r_hip_roll: 0.1153, r_hip_pitch: 0.3189, r_knee: 0.6315, r_ankle_pitch: 0.4136,
    r_ankle_roll: -0.0539}
- beat: 14.25
  pose: {head_pan: -0.0125, head_tilt: -0.1841, l_shoulder_pitch: 1.4353, l_shoulder_roll: 0.7503, l_elbow: 0.8871, r_shoulder_pitch: 1.1484, r_shoulder_roll: -0.9706, r_elbow: 0.88, l_hip_yaw: -0.0703,
    l_hip_roll: 0.0713, l_hip_pitch: 0.6355, l_knee: 0.6779, l_ankle_pitch: 0.1518, l_ankle_roll: -0.0088, r_hip_yaw: -0.0653, r_hip_roll: 0.1165, r_hip_pitch: 0.331, r_knee: 0.6325, r_ankle_pitch: 0.4113,
    r_ankle_roll: -0.0542}
- beat: 14.375
  pose: {head_pan: -0.0087, head_tilt: -0.1741, l_shoulder_pitch: 1.3347, l_shoulder_roll: 0.772, l_elbow: 0.9056, r_shoulder_pitch: 1.064, r_shoulder_roll: -0.9691, r_elbow: 0.896, l_hip_yaw: -0.0814,
    l_hip_roll: 0.0669, l_hip_pitch: 0.6402, l_knee: 0.6673, l_ankle_pitch: 0.1424, l_ankle_roll: -0.0076, r_hip_yaw: -0.0762, r_hip_roll: 0.1118, r_hip_pitch: 0.3398, r_knee: 0.6372, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.0529}
- beat: 14.5
  pose: {head_pan: -0.0042, head_tilt: -0.1593, l_shoulder_pitch: 1.1758, l_shoulder_roll: 0.7529, l_elbow: 1.058, r_shoulder_pitch: 0.9523, r_shoulder_roll: -0.9049, r_elbow: 1.0474, l_hip_yaw: -0.0847,
    l_hip_roll: 0.0575, l_hip_pitch: 0.6398, l_knee: 0.6564, l_ankle_pitch: 0.1353, l_ankle_roll: -0.0048, r_hip_yaw: -0.0793, r_hip_roll: 0.1026, r_hip_pitch: 0.3478, r_knee: 0.6446, r_ankle_pitch: 0.4159,
    r_ankle_roll: -0.0502}
- beat: 14.625
  pose: {head_pan: -0.0028, head_tilt: -0.1503, l_shoulder_pitch: 1.0752, l_shoulder_roll: 0.6559, l_elbow: 1.2469, r_shoulder_pitch: 0.9194, r_shoulder_roll: -0.7707, r_elbow: 1.2361, l_hip_yaw: -0.078,
    l_hip_roll: 0.0491, l_hip_pitch: 0.6421, l_knee: 0.6454, l_ankle_pitch: 0.1271, l_ankle_roll: -0.002, r_hip_yaw: -0.0723, r_hip_roll: 0.0945, r_hip_pitch: 0.3618, r_knee: 0.6512, r_ankle_pitch: 0.4135,
    r_ankle_roll: -0.0478}
- beat: 14.75
  pose: {head_pan: -0.0039, head_tilt: -0.1503, l_shoulder_pitch: 1.066, l_shoulder_roll: 0.5496, l_elbow: 1.4146, r_shoulder_pitch: 0.9592, r_shoulder_roll: -0.6488, r_elbow: 1.4019, l_hip_yaw: -0.0663,
    l_hip_roll: 0.0407, l_hip_pitch: 0.6504, l_knee: 0.6311, l_ankle_pitch: 0.1153, l_ankle_roll: 0.001, r_hip_yaw: -0.06, r_hip_roll: 0.0865, r_hip_pitch: 0.3849, r_knee: 0.6571, r_ankle_pitch: 0.4072,
    r_ankle_roll: -0.0452}
- beat: 14.875
  pose: {head_pan: -0.0059, head_tilt: -0.1542, l_shoulder_pitch: 1.0847, l_shoulder_roll: 0.4821, l_elbow: 1.5469, r_shoulder_pitch: 1.0083, r_shoulder_roll: -0.5789, r_elbow: 1.5228, l_hip_yaw: -0.0546,
    l_hip_roll: 0.0344, l_hip_pitch: 0.6619, l_knee: 0.6173, l_ankle_pitch: 0.1035, l_ankle_roll: 0.0035, r_hip_yaw: -0.0477, r_hip_roll: 0.0804, r_hip_pitch: 0.4097, r_knee: 0.6608, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0431}
- beat: 15
  pose: {head_pan: -0.0081, head_tilt: -0.1585, l_shoulder_pitch: 1.1007, l_shoulder_roll: 0.4498, l_elbow: 1.6462, r_shoulder_pitch: 1.0512, r_shoulder_roll: -0.5511, r_elbow: 1.5879, l_hip_yaw: -0.0454,
    l_hip_roll: 0.0306, l_hip_pitch: 0.6735, l_knee: 0.6066, l_ankle_pitch: 0.0938, l_ankle_roll: 0.0052, r_hip_yaw: -0.0379, r_hip_roll: 0.0768, r_hip_pitch: 0.4311, r_knee: 0.6623, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0416}
- beat: 15.125
  pose: {head_pan: -0.0103, head_tilt: -0.1626, l_shoulder_pitch: 1.1117, l_shoulder_roll: 0.4352, l_elbow: 1.7218, r_shoulder_pitch: 1.0917, r_shoulder_roll: -0.5427, r_elbow: 1.6069, l_hip_yaw: -0.0375,
    l_hip_roll: 0.0278, l_hip_pitch: 0.6848, l_knee: 0.5972, l_ankle_pitch: 0.0849, l_ankle_roll: 0.0066, r_hip_yaw: -0.0294, r_hip_roll: 0.074, r_hip_pitch: 0.4506, r_knee: 0.6631, r_ankle_pitch: 0.3854,
    r_ankle_roll: -0.0403}
- beat: 15.25
  pose: {head_pan: -0.0124, head_tilt: -0.166, l_shoulder_pitch: 1.1173, l_shoulder_roll: 0.4364, l_elbow: 1.7559, r_shoulder_pitch: 1.126, r_shoulder_roll: -0.55, r_elbow: 1.5802, l_hip_yaw: -0.0288, l_hip_roll: 0.0242,
    l_hip_pitch: 0.6953, l_knee: 0.5882, l_ankle_pitch: 0.0765, l_ankle_roll: 0.0084, r_hip_yaw: -0.0202, r_hip_roll: 0.0705, r_hip_pitch: 0.4696, r_knee: 0.6642, r_ankle_pitch: 0.3786, r_ankle_roll: -0.0387}
- beat: 15.375
  pose: {head_pan: -0.0132, head_tilt: -0.1667, l_shoulder_pitch: 1.1021, l_shoulder_roll: 0.4629, l_elbow: 1.69, r_shoulder_pitch: 1.1163, r_shoulder_roll: -0.5838, r_elbow: 1.5378, l_hip_yaw: -0.0186,
    l_hip_roll: 0.0182, l_hip_pitch: 0.6962, l_knee: 0.5845, l_ankle_pitch: 0.075, l_ankle_roll: 0.0108, r_hip_yaw: -0.0099, r_hip_roll: 0.0645, r_hip_pitch: 0.4773, r_knee: 0.6661, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0364}
- beat: 15.5
  pose: {head_pan: -0.012, head_tilt: -0.1595, l_shoulder_pitch: 1.0157, l_shoulder_roll: 0.5243, l_elbow: 1.5783, r_shoulder_pitch: 1.0193, r_shoulder_roll: -0.6429, r_elbow: 1.5444, l_hip_yaw: -0.006,
    l_hip_roll: 0.0072, l_hip_pitch: 0.6771, l_knee: 0.5916, l_ankle_pitch: 0.0887, l_ankle_roll: 0.0145, r_hip_yaw: 0.0022, r_hip_roll: 0.0538, r_hip_pitch: 0.4611, r_knee: 0.6694, r_ankle_pitch: 0.3827,
    r_ankle_roll: -0.0328}
- beat: 15.625
  pose: {head_pan: -0.0096, head_tilt: -0.1439, l_shoulder_pitch: 0.8555, l_shoulder_roll: 0.579, l_elbow: 1.52, r_shoulder_pitch: 0.8576, r_shoulder_roll: -0.6784, r_elbow: 1.5792, l_hip_yaw: 0.0124, l_hip_roll: -0.0108,
    l_hip_pitch: 0.6459, l_knee: 0.6012, l_ankle_pitch: 0.1101, l_ankle_roll: 0.0205, r_hip_yaw: 0.0198, r_hip_roll: 0.036, r_hip_pitch: 0.4355, r_knee: 0.676, r_ankle_pitch: 0.3955, r_ankle_roll: -0.0268}
- beat: 15.75
  pose: {head_pan: -0.0082, head_tilt: -0.1301, l_shoulder_pitch: 0.6923, l_shoulder_roll: 0.5659, l_elbow: 1.4566, r_shoulder_pitch: 0.695, r_shoulder_roll: -0.6649, r_elbow: 1.5706, l_hip_yaw: 0.0363,
    l_hip_roll: -0.0313, l_hip_pitch: 0.617, l_knee: 0.6067, l_ankle_pitch: 0.1287, l_ankle_roll: 0.0276, r_hip_yaw: 0.0428, r_hip_roll: 0.0153, r_hip_pitch: 0.417, r_knee: 0.6844, r_ankle_pitch: 0.4062,
    r_ankle_roll: -0.0194}
- beat: 15.875
  pose: {head_pan: -0.0085, head_tilt: -0.1231, l_shoulder_pitch: 0.5655, l_shoulder_roll: 0.5053, l_elbow: 1.3727, r_shoulder_pitch: 0.5683, r_shoulder_roll: -0.6276, r_elbow: 1.5206, l_hip_yaw: 0.0587,
    l_hip_roll: -0.0484, l_hip_pitch: 0.5975, l_knee: 0.6082, l_ankle_pitch: 0.1407, l_ankle_roll: 0.0339, r_hip_yaw: 0.0647, r_hip_roll: -0.0023, r_hip_pitch: 0.4088, r_knee: 0.6914, r_ankle_pitch: 0.4125,
    r_ankle_roll: -0.0127}
- beat: 16
  pose: {head_pan: -0.0095, head_tilt: -0.1209, l_shoulder_pitch: 0.4796, l_shoulder_roll: 0.4411, l_elbow: 1.3014, r_shoulder_pitch: 0.4824, r_shoulder_roll: -0.5898, r_elbow: 1.4656, l_hip_yaw: 0.0747,
    l_hip_roll: -0.0601, l_hip_pitch: 0.5861, l_knee: 0.608, l_ankle_pitch: 0.1477, l_ankle_roll: 0.0383, r_hip_yaw: 0.0805, r_hip_roll: -0.0143, r_hip_pitch: 0.4057, r_knee: 0.696, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0078}
