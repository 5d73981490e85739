# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_017_020
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 17-20, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0474, head_tilt: -0.236, l_shoulder_pitch: 1.0206, l_shoulder_roll: 0.5929, l_elbow: 0.9873, r_shoulder_pitch: 1.597, r_shoulder_roll: -0.2613, r_elbow: 1.991, l_hip_yaw: 0.0642, l_hip_roll: -0.0171,
    l_hip_pitch: 0.4692, l_knee: 0.6373, l_ankle_pitch: 0.2387, l_ankle_roll: -0.0178, r_hip_yaw: 0.0603, r_hip_roll: -0.0718, r_hip_pitch: 0.4011, r_knee: 0.7118, r_ankle_pitch: 0.3814, r_ankle_roll: 0.0371}
- beat: 0.125
  pose: {head_pan: -0.0474, head_tilt: -0.2372, l_shoulder_pitch: 1.0227, l_shoulder_roll: 0.584, l_elbow: 0.9862, r_shoulder_pitch: 1.5994, r_shoulder_roll: -0.259, r_elbow: 1.993, l_hip_yaw: 0.0601, l_hip_roll: -0.0176,
    l_hip_pitch: 0.4694, l_knee: 0.6368, l_ankle_pitch: 0.2377, l_ankle_roll: -0.0176, r_hip_yaw: 0.0562, r_hip_roll: -0.0722, r_hip_pitch: 0.4005, r_knee: 0.7126, r_ankle_pitch: 0.3826, r_ankle_roll: 0.0372}
- beat: 0.25
  pose: {head_pan: -0.0476, head_tilt: -0.2382, l_shoulder_pitch: 1.0239, l_shoulder_roll: 0.5729, l_elbow: 0.987, r_shoulder_pitch: 1.6031, r_shoulder_roll: -0.2561, r_elbow: 1.9966, l_hip_yaw: 0.0505,
    l_hip_roll: -0.0176, l_hip_pitch: 0.471, l_knee: 0.6358, l_ankle_pitch: 0.2354, l_ankle_roll: -0.0175, r_hip_yaw: 0.0467, r_hip_roll: -0.0721, r_hip_pitch: 0.3997, r_knee: 0.7135, r_ankle_pitch: 0.3846,
    r_ankle_roll: 0.0371}
- beat: 0.375
  pose: {head_pan: -0.0477, head_tilt: -0.239, l_shoulder_pitch: 1.0229, l_shoulder_roll: 0.5621, l_elbow: 0.9913, r_shoulder_pitch: 1.6071, r_shoulder_roll: -0.2535, r_elbow: 2.001, l_hip_yaw: 0.0349,
    l_hip_roll: -0.0171, l_hip_pitch: 0.4741, l_knee: 0.6339, l_ankle_pitch: 0.2313, l_ankle_roll: -0.0178, r_hip_yaw: 0.031, r_hip_roll: -0.0714, r_hip_pitch: 0.3988, r_knee: 0.7147, r_ankle_pitch: 0.3877,
    r_ankle_roll: 0.0367}
- beat: 0.5
  pose: {head_pan: -0.0477, head_tilt: -0.2396, l_shoulder_pitch: 1.0194, l_shoulder_roll: 0.5544, l_elbow: 0.9984, r_shoulder_pitch: 1.6108, r_shoulder_roll: -0.2512, r_elbow: 2.0061, l_hip_yaw: 0.013,
    l_hip_roll: -0.016, l_hip_pitch: 0.479, l_knee: 0.6314, l_ankle_pitch: 0.2256, l_ankle_roll: -0.0184, r_hip_yaw: 0.009, r_hip_roll: -0.0701, r_hip_pitch: 0.3979, r_knee: 0.7162, r_ankle_pitch: 0.3917,
    r_ankle_roll: 0.0359}
- beat: 0.625
  pose: {head_pan: -0.0477, head_tilt: -0.2398, l_shoulder_pitch: 1.0146, l_shoulder_roll: 0.5514, l_elbow: 1.0052, r_shoulder_pitch: 1.6141, r_shoulder_roll: -0.2494, r_elbow: 2.0104, l_hip_yaw: -0.0136,
    l_hip_roll: -0.0137, l_hip_pitch: 0.4853, l_knee: 0.6283, l_ankle_pitch: 0.2185, l_ankle_roll: -0.0196, r_hip_yaw: -0.0177, r_hip_roll: -0.0679, r_hip_pitch: 0.397, r_knee: 0.7178, r_ankle_pitch: 0.3964,
    r_ankle_roll: 0.0347}
- beat: 0.75
  pose: {head_pan: -0.0479, head_tilt: -0.2396, l_shoulder_pitch: 1.0089, l_shoulder_roll: 0.5541, l_elbow: 1.01, r_shoulder_pitch: 1.6165, r_shoulder_roll: -0.2482, r_elbow: 2.0127, l_hip_yaw: -0.0431,
    l_hip_roll: -0.0103, l_hip_pitch: 0.4926, l_knee: 0.625, l_ankle_pitch: 0.2107, l_ankle_roll: -0.0215, r_hip_yaw: -0.0474, r_hip_roll: -0.0648, r_hip_pitch: 0.3961, r_knee: 0.7192, r_ankle_pitch: 0.4015,
    r_ankle_roll: 0.0332}
- beat: 0.875
  pose: {head_pan: -0.0481, head_tilt: -0.239, l_shoulder_pitch: 1.002, l_shoulder_roll: 0.562, l_elbow: 1.0133, r_shoulder_pitch: 1.6174, r_shoulder_roll: -0.2483, r_elbow: 2.0136, l_hip_yaw: -0.074, l_hip_roll: -0.0055,
    l_hip_pitch: 0.5002, l_knee: 0.6219, l_ankle_pitch: 0.2027, l_ankle_roll: -0.024, r_hip_yaw: -0.0785, r_hip_roll: -0.0606, r_hip_pitch: 0.3948, r_knee: 0.7203, r_ankle_pitch: 0.4067, r_ankle_roll: 0.0313}
- beat: 1
  pose: {head_pan: -0.0481, head_tilt: -0.2383, l_shoulder_pitch: 0.9928, l_shoulder_roll: 0.5721, l_elbow: 1.0167, r_shoulder_pitch: 1.6167, r_shoulder_roll: -0.2493, r_elbow: 2.0139, l_hip_yaw: -0.1053,
    l_hip_roll: 0.0005, l_hip_pitch: 0.5075, l_knee: 0.6195, l_ankle_pitch: 0.1954, l_ankle_roll: -0.0271, r_hip_yaw: -0.11, r_hip_roll: -0.0556, r_hip_pitch: 0.3923, r_knee: 0.7209, r_ankle_pitch: 0.4121,
    r_ankle_roll: 0.0292}
- beat: 1.125
  pose: {head_pan: -0.0476, head_tilt: -0.2376, l_shoulder_pitch: 0.9809, l_shoulder_roll: 0.5822, l_elbow: 1.0198, r_shoulder_pitch: 1.6153, r_shoulder_roll: -0.251, r_elbow: 2.0134, l_hip_yaw: -0.1358,
    l_hip_roll: 0.0072, l_hip_pitch: 0.5137, l_knee: 0.6181, l_ankle_pitch: 0.1892, l_ankle_roll: -0.0305, r_hip_yaw: -0.1407, r_hip_roll: -0.0502, r_hip_pitch: 0.3883, r_knee: 0.721, r_ankle_pitch: 0.4176,
    r_ankle_roll: 0.0271}
- beat: 1.25
  pose: {head_pan: -0.0469, head_tilt: -0.2369, l_shoulder_pitch: 0.9674, l_shoulder_roll: 0.5909, l_elbow: 1.0221, r_shoulder_pitch: 1.6141, r_shoulder_roll: -0.2526, r_elbow: 2.0124, l_hip_yaw: -0.1642,
    l_hip_roll: 0.0142, l_hip_pitch: 0.5189, l_knee: 0.6174, l_ankle_pitch: 0.1841, l_ankle_roll: -0.034, r_hip_yaw: -0.1693, r_hip_roll: -0.0447, r_hip_pitch: 0.3835, r_knee: 0.7207, r_ankle_pitch: 0.4229,
    r_ankle_roll: 0.0251}
- beat: 1.375
  pose: {head_pan: -0.0465, head_tilt: -0.2358, l_shoulder_pitch: 0.9532, l_shoulder_roll: 0.5983, l_elbow: 1.0233, r_shoulder_pitch: 1.6136, r_shoulder_roll: -0.2535, r_elbow: 2.0118, l_hip_yaw: -0.1888,
    l_hip_roll: 0.0212, l_hip_pitch: 0.5233, l_knee: 0.6174, l_ankle_pitch: 0.1801, l_ankle_roll: -0.0374, r_hip_yaw: -0.194, r_hip_roll: -0.0392, r_hip_pitch: 0.3786, r_knee: 0.7199, r_ankle_pitch: 0.4274,
    r_ankle_roll: 0.0232}
- beat: 1.5
  pose: {head_pan: -0.0462, head_tilt: -0.2345, l_shoulder_pitch: 0.9388, l_shoulder_roll: 0.6055, l_elbow: 1.0239, r_shoulder_pitch: 1.613, r_shoulder_roll: -0.2531, r_elbow: 2.012, l_hip_yaw: -0.2087,
    l_hip_roll: 0.0278, l_hip_pitch: 0.5269, l_knee: 0.6179, l_ankle_pitch: 0.1772, l_ankle_roll: -0.0405, r_hip_yaw: -0.2141, r_hip_roll: -0.034, r_hip_pitch: 0.3742, r_knee: 0.7187, r_ankle_pitch: 0.4308,
    r_ankle_roll: 0.0215}
- beat: 1.625
  pose: {head_pan: -0.0462, head_tilt: -0.2336, l_shoulder_pitch: 0.924, l_shoulder_roll: 0.6134, l_elbow: 1.0244, r_shoulder_pitch: 1.6123, r_shoulder_roll: -0.2515, r_elbow: 2.0126, l_hip_yaw: -0.2221,
    l_hip_roll: 0.0333, l_hip_pitch: 0.5292, l_knee: 0.6189, l_ankle_pitch: 0.1759, l_ankle_roll: -0.0431, r_hip_yaw: -0.2275, r_hip_roll: -0.0295, r_hip_pitch: 0.3703, r_knee: 0.7172, r_ankle_pitch: 0.433,
    r_ankle_roll: 0.0199}
- beat: 1.75
  pose: {head_pan: -0.0461, head_tilt: -0.2331, l_shoulder_pitch: 0.9099, l_shoulder_roll: 0.6214, l_elbow: 1.025, r_shoulder_pitch: 1.6123, r_shoulder_roll: -0.2497, r_elbow: 2.0133, l_hip_yaw: -0.2301,
    l_hip_roll: 0.0375, l_hip_pitch: 0.5302, l_knee: 0.6205, l_ankle_pitch: 0.1759, l_ankle_roll: -0.045, r_hip_yaw: -0.2355, r_hip_roll: -0.0259, r_hip_pitch: 0.3668, r_knee: 0.7155, r_ankle_pitch: 0.4344,
    r_ankle_roll: 0.0186}
- beat: 1.875
  pose: {head_pan: -0.046, head_tilt: -0.2329, l_shoulder_pitch: 0.8986, l_shoulder_roll: 0.6274, l_elbow: 1.0253, r_shoulder_pitch: 1.6135, r_shoulder_roll: -0.2488, r_elbow: 2.0139, l_hip_yaw: -0.2323,
    l_hip_roll: 0.0399, l_hip_pitch: 0.5297, l_knee: 0.6223, l_ankle_pitch: 0.1772, l_ankle_roll: -0.0461, r_hip_yaw: -0.2377, r_hip_roll: -0.0237, r_hip_pitch: 0.3637, r_knee: 0.714, r_ankle_pitch: 0.4349,
    r_ankle_roll: 0.0178}
- beat: 2
  pose: {head_pan: -0.0457, head_tilt: -0.2326, l_shoulder_pitch: 0.8906, l_shoulder_roll: 0.631, l_elbow: 1.0252, r_shoulder_pitch: 1.6142, r_shoulder_roll: -0.2489, r_elbow: 2.0139, l_hip_yaw: -0.2307,
    l_hip_roll: 0.0409, l_hip_pitch: 0.528, l_knee: 0.6245, l_ankle_pitch: 0.1795, l_ankle_roll: -0.0464, r_hip_yaw: -0.236, r_hip_roll: -0.0226, r_hip_pitch: 0.3608, r_knee: 0.7127, r_ankle_pitch: 0.4349,
    r_ankle_roll: 0.0173}
- beat: 2.125
  pose: {head_pan: -0.0456, head_tilt: -0.2317, l_shoulder_pitch: 0.888, l_shoulder_roll: 0.6319, l_elbow: 1.024, r_shoulder_pitch: 1.6132, r_shoulder_roll: -0.2497, r_elbow: 2.013, l_hip_yaw: -0.2248,
    l_hip_roll: 0.0404, l_hip_pitch: 0.5252, l_knee: 0.6269, l_ankle_pitch: 0.1827, l_ankle_roll: -0.046, r_hip_yaw: -0.23, r_hip_roll: -0.0226, r_hip_pitch: 0.3583, r_knee: 0.7117, r_ankle_pitch: 0.4343,
    r_ankle_roll: 0.0172}
- beat: 2.25
  pose: {head_pan: -0.0457, head_tilt: -0.2307, l_shoulder_pitch: 0.8906, l_shoulder_roll: 0.6307, l_elbow: 1.0221, r_shoulder_pitch: 1.6115, r_shoulder_roll: -0.2507, r_elbow: 2.0116, l_hip_yaw: -0.2158,
    l_hip_roll: 0.0391, l_hip_pitch: 0.5217, l_knee: 0.6293, l_ankle_pitch: 0.1863, l_ankle_roll: -0.0451, r_hip_yaw: -0.2207, r_hip_roll: -0.0232, r_hip_pitch: 0.3563, r_knee: 0.7108, r_ankle_pitch: 0.4332,
    r_ankle_roll: 0.0174}
- beat: 2.375
  pose: {head_pan: -0.0459, head_tilt: -0.2303, l_shoulder_pitch: 0.8969, l_shoulder_roll: 0.6275, l_elbow: 1.0213, r_shoulder_pitch: 1.6102, r_shoulder_roll: -0.2512, r_elbow: 2.0106, l_hip_yaw: -0.2031,
    l_hip_roll: 0.0368, l_hip_pitch: 0.5179, l_knee: 0.6313, l_ankle_pitch: 0.1902, l_ankle_roll: -0.0438, r_hip_yaw: -0.2078, r_hip_roll: -0.0246, r_hip_pitch: 0.3557, r_knee: 0.7102, r_ankle_pitch: 0.4313,
    r_ankle_roll: 0.0178}
- beat: 2.5
  pose: {head_pan: -0.0458, head_tilt: -0.2306, l_shoulder_pitch: 0.9036, l_shoulder_roll: 0.624, l_elbow: 1.0229, r_shoulder_pitch: 1.6099, r_shoulder_roll: -0.2508, r_elbow: 2.0103, l_hip_yaw: -0.1873,
    l_hip_roll: 0.0334, l_hip_pitch: 0.514, l_knee: 0.6327, l_ankle_pitch: 0.194, l_ankle_roll: -0.0419, r_hip_yaw: -0.1919, r_hip_roll: -0.0269, r_hip_pitch: 0.3566, r_knee: 0.71, r_ankle_pitch: 0.4287,
    r_ankle_roll: 0.0185}
- beat: 2.625
  pose: {head_pan: -0.0456, head_tilt: -0.2315, l_shoulder_pitch: 0.9091, l_shoulder_roll: 0.6218, l_elbow: 1.0266, r_shoulder_pitch: 1.6103, r_shoulder_roll: -0.2496, r_elbow: 2.0111, l_hip_yaw: -0.1684,
    l_hip_roll: 0.029, l_hip_pitch: 0.51, l_knee: 0.6335, l_ankle_pitch: 0.1979, l_ankle_roll: -0.0397, r_hip_yaw: -0.1728, r_hip_roll: -0.03, r_hip_pitch: 0.3591, r_knee: 0.7101, r_ankle_pitch: 0.4255,
    r_ankle_roll: 0.0195}
- beat: 2.75
  pose: {head_pan: -0.0454, head_tilt: -0.2324, l_shoulder_pitch: 0.9137, l_shoulder_roll: 0.6208, l_elbow: 1.0305, r_shoulder_pitch: 1.6113, r_shoulder_roll: -0.2485, r_elbow: 2.0126, l_hip_yaw: -0.1468,
    l_hip_roll: 0.0243, l_hip_pitch: 0.5061, l_knee: 0.634, l_ankle_pitch: 0.2018, l_ankle_roll: -0.0373, r_hip_yaw: -0.1511, r_hip_roll: -0.0335, r_hip_pitch: 0.3628, r_knee: 0.7103, r_ankle_pitch: 0.4215,
    r_ankle_roll: 0.0207}
- beat: 2.875
  pose: {head_pan: -0.0454, head_tilt: -0.2329, l_shoulder_pitch: 0.9184, l_shoulder_roll: 0.6203, l_elbow: 1.0332, r_shoulder_pitch: 1.6133, r_shoulder_roll: -0.2483, r_elbow: 2.014, l_hip_yaw: -0.1233,
    l_hip_roll: 0.0197, l_hip_pitch: 0.5027, l_knee: 0.6342, l_ankle_pitch: 0.2056, l_ankle_roll: -0.035, r_hip_yaw: -0.1275, r_hip_roll: -0.037, r_hip_pitch: 0.3676, r_knee: 0.7103, r_ankle_pitch: 0.4168,
    r_ankle_roll: 0.0219}
- beat: 3
  pose: {head_pan: -0.0454, head_tilt: -0.2326, l_shoulder_pitch: 0.9236, l_shoulder_roll: 0.6197, l_elbow: 1.0359, r_shoulder_pitch: 1.6168, r_shoulder_roll: -0.2491, r_elbow: 2.015, l_hip_yaw: -0.099,
    l_hip_roll: 0.0153, l_hip_pitch: 0.5002, l_knee: 0.6341, l_ankle_pitch: 0.209, l_ankle_roll: -0.0327, r_hip_yaw: -0.1032, r_hip_roll: -0.0404, r_hip_pitch: 0.3738, r_knee: 0.71, r_ankle_pitch: 0.4113,
    r_ankle_roll: 0.0232}
- beat: 3.125
  pose: {head_pan: -0.0454, head_tilt: -0.2313, l_shoulder_pitch: 0.9288, l_shoulder_roll: 0.6199, l_elbow: 1.0409, r_shoulder_pitch: 1.6226, r_shoulder_roll: -0.2503, r_elbow: 2.015, l_hip_yaw: -0.0743,
    l_hip_roll: 0.011, l_hip_pitch: 0.4994, l_knee: 0.633, l_ankle_pitch: 0.2112, l_ankle_roll: -0.0305, r_hip_yaw: -0.0785, r_hip_roll: -0.044, r_hip_pitch: 0.3823, r_knee: 0.7095, r_ankle_pitch: 0.4049,
    r_ankle_roll: 0.0246}
- beat: 3.25
  pose: {head_pan: -0.0455, head_tilt: -0.2295, l_shoulder_pitch: 0.9341, l_shoulder_roll: 0.6219, l_elbow: 1.0474, r_shoulder_pitch: 1.63, r_shoulder_roll: -0.2497, r_elbow: 2.0127, l_hip_yaw: -0.0491,
    l_hip_roll: 0.0061, l_hip_pitch: 0.5005, l_knee: 0.6307, l_ankle_pitch: 0.2121, l_ankle_roll: -0.0282, r_hip_yaw: -0.0536, r_hip_roll: -0.0482, r_hip_pitch: 0.3934, r_knee: 0.709, r_ankle_pitch: 0.3976,
    r_ankle_roll: 0.0263}
- beat: 3.375
  pose: {head_pan: -0.0455, head_tilt: -0.2281, l_shoulder_pitch: 0.9403, l_shoulder_roll: 0.6244, l_elbow: 1.0507, r_shoulder_pitch: 1.6352, r_shoulder_roll: -0.2458, r_elbow: 2.0069, l_hip_yaw: -0.024,
    l_hip_roll: 0.0007, l_hip_pitch: 0.5019, l_knee: 0.628, l_ankle_pitch: 0.2126, l_ankle_roll: -0.0259, r_hip_yaw: -0.0287, r_hip_roll: -0.0533, r_hip_pitch: 0.4052, r_knee: 0.7088, r_ankle_pitch: 0.3901,
    r_ankle_roll: 0.0283}
- beat: 3.5
  pose: {head_pan: -0.0454, head_tilt: -0.2282, l_shoulder_pitch: 0.9462, l_shoulder_roll: 0.6239, l_elbow: 1.0485, r_shoulder_pitch: 1.6331, r_shoulder_roll: -0.2404, r_elbow: 1.9982, l_hip_yaw: -0.0007,
    l_hip_roll: -0.005, l_hip_pitch: 0.5018, l_knee: 0.626, l_ankle_pitch: 0.2137, l_ankle_roll: -0.0235, r_hip_yaw: -0.0056, r_hip_roll: -0.0589, r_hip_pitch: 0.4148, r_knee: 0.7089, r_ankle_pitch: 0.3838,
    r_ankle_roll: 0.0306}
- beat: 3.625
  pose: {head_pan: -0.0455, head_tilt: -0.23, l_shoulder_pitch: 0.9478, l_shoulder_roll: 0.6186, l_elbow: 1.0441, r_shoulder_pitch: 1.6239, r_shoulder_roll: -0.2379, r_elbow: 1.9904, l_hip_yaw: 0.0193,
    l_hip_roll: -0.0103, l_hip_pitch: 0.499, l_knee: 0.6254, l_ankle_pitch: 0.2163, l_ankle_roll: -0.0213, r_hip_yaw: 0.0144, r_hip_roll: -0.0643, r_hip_pitch: 0.4199, r_knee: 0.7095, r_ankle_pitch: 0.3797,
    r_ankle_roll: 0.0329}
- beat: 3.75
  pose: {head_pan: -0.0457, head_tilt: -0.2323, l_shoulder_pitch: 0.9438, l_shoulder_roll: 0.6103, l_elbow: 1.041, r_shoulder_pitch: 1.6142, r_shoulder_roll: -0.2408, r_elbow: 1.9859, l_hip_yaw: 0.0341,
    l_hip_roll: -0.0145, l_hip_pitch: 0.4935, l_knee: 0.6265, l_ankle_pitch: 0.2204, l_ankle_roll: -0.0195, r_hip_yaw: 0.0294, r_hip_roll: -0.0686, r_hip_pitch: 0.4197, r_knee: 0.7104, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.0349}
- beat: 3.875
  pose: {head_pan: -0.0459, head_tilt: -0.2333, l_shoulder_pitch: 0.9391, l_shoulder_roll: 0.6024, l_elbow: 1.0408, r_shoulder_pitch: 1.6099, r_shoulder_roll: -0.2465, r_elbow: 1.9845, l_hip_yaw: 0.0441,
    l_hip_roll: -0.0172, l_hip_pitch: 0.488, l_knee: 0.6281, l_ankle_pitch: 0.2245, l_ankle_roll: -0.0182, r_hip_yaw: 0.0395, r_hip_roll: -0.0715, r_hip_pitch: 0.4173, r_knee: 0.7112, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.0363}
- beat: 4
  pose: {head_pan: -0.0458, head_tilt: -0.2323, l_shoulder_pitch: 0.9366, l_shoulder_roll: 0.5942, l_elbow: 1.045, r_shoulder_pitch: 1.611, r_shoulder_roll: -0.2518, r_elbow: 1.9865, l_hip_yaw: 0.0475,
    l_hip_roll: -0.0188, l_hip_pitch: 0.4855, l_knee: 0.6286, l_ankle_pitch: 0.226, l_ankle_roll: -0.0174, r_hip_yaw: 0.0429, r_hip_roll: -0.0731, r_hip_pitch: 0.4161, r_knee: 0.7118, r_ankle_pitch: 0.3788,
    r_ankle_roll: 0.0371}
- beat: 4.125
  pose: {head_pan: -0.0453, head_tilt: -0.2305, l_shoulder_pitch: 0.9343, l_shoulder_roll: 0.5842, l_elbow: 1.0526, r_shoulder_pitch: 1.6122, r_shoulder_roll: -0.2543, r_elbow: 1.9912, l_hip_yaw: 0.0458,
    l_hip_roll: -0.0209, l_hip_pitch: 0.4866, l_knee: 0.6269, l_ankle_pitch: 0.2244, l_ankle_roll: -0.0165, r_hip_yaw: 0.0413, r_hip_roll: -0.0753, r_hip_pitch: 0.4181, r_knee: 0.7129, r_ankle_pitch: 0.3791,
    r_ankle_roll: 0.0381}
- beat: 4.25
  pose: {head_pan: -0.0444, head_tilt: -0.2292, l_shoulder_pitch: 0.9295, l_shoulder_roll: 0.5745, l_elbow: 1.0628, r_shoulder_pitch: 1.6109, r_shoulder_roll: -0.2535, r_elbow: 1.9981, l_hip_yaw: 0.0408,
    l_hip_roll: -0.0236, l_hip_pitch: 0.4912, l_knee: 0.623, l_ankle_pitch: 0.2197, l_ankle_roll: -0.0154, r_hip_yaw: 0.036, r_hip_roll: -0.0779, r_hip_pitch: 0.4238, r_knee: 0.7144, r_ankle_pitch: 0.3787,
    r_ankle_roll: 0.0391}
- beat: 4.375
  pose: {head_pan: -0.0441, head_tilt: -0.2292, l_shoulder_pitch: 0.9241, l_shoulder_roll: 0.5683, l_elbow: 1.0726, r_shoulder_pitch: 1.6088, r_shoulder_roll: -0.2526, r_elbow: 2.0058, l_hip_yaw: 0.0353,
    l_hip_roll: -0.0243, l_hip_pitch: 0.4971, l_knee: 0.6198, l_ankle_pitch: 0.215, l_ankle_roll: -0.0152, r_hip_yaw: 0.0303, r_hip_roll: -0.0785, r_hip_pitch: 0.4296, r_knee: 0.7145, r_ankle_pitch: 0.3775,
    r_ankle_roll: 0.0393}
- beat: 4.5
  pose: {head_pan: -0.0444, head_tilt: -0.2302, l_shoulder_pitch: 0.9224, l_shoulder_roll: 0.5657, l_elbow: 1.0792, r_shoulder_pitch: 1.6077, r_shoulder_roll: -0.2538, r_elbow: 2.0118, l_hip_yaw: 0.0295,
    l_hip_roll: -0.0202, l_hip_pitch: 0.5026, l_knee: 0.6197, l_ankle_pitch: 0.2125, l_ankle_roll: -0.0166, r_hip_yaw: 0.0243, r_hip_roll: -0.0743, r_hip_pitch: 0.4317, r_knee: 0.7121, r_ankle_pitch: 0.3759,
    r_ankle_roll: 0.0377}
- beat: 4.625
  pose: {head_pan: -0.0447, head_tilt: -0.2311, l_shoulder_pitch: 0.9216, l_shoulder_roll: 0.5628, l_elbow: 1.0843, r_shoulder_pitch: 1.6065, r_shoulder_roll: -0.2555, r_elbow: 2.0143, l_hip_yaw: 0.0223,
    l_hip_roll: -0.0133, l_hip_pitch: 0.5058, l_knee: 0.6223, l_ankle_pitch: 0.2122, l_ankle_roll: -0.019, r_hip_yaw: 0.0171, r_hip_roll: -0.0672, r_hip_pitch: 0.429, r_knee: 0.7085, r_ankle_pitch: 0.3754,
    r_ankle_roll: 0.0351}
- beat: 4.75
  pose: {head_pan: -0.0449, head_tilt: -0.2311, l_shoulder_pitch: 0.916, l_shoulder_roll: 0.5593, l_elbow: 1.0896, r_shoulder_pitch: 1.6043, r_shoulder_roll: -0.2558, r_elbow: 2.0128, l_hip_yaw: 0.0129,
    l_hip_roll: -0.0055, l_hip_pitch: 0.5049, l_knee: 0.6272, l_ankle_pitch: 0.2146, l_ankle_roll: -0.0219, r_hip_yaw: 0.0079, r_hip_roll: -0.0593, r_hip_pitch: 0.4203, r_knee: 0.7053, r_ankle_pitch: 0.3774,
    r_ankle_roll: 0.0322}
- beat: 4.875
  pose: {head_pan: -0.0449, head_tilt: -0.2299, l_shoulder_pitch: 0.905, l_shoulder_roll: 0.5575, l_elbow: 1.0936, r_shoulder_pitch: 1.6016, r_shoulder_roll: -0.2544, r_elbow: 2.0097, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0026, l_hip_pitch: 0.5001, l_knee: 0.634, l_ankle_pitch: 0.2195, l_ankle_roll: -0.0248, r_hip_yaw: -0.0028, r_hip_roll: -0.0511, r_hip_pitch: 0.4065, r_knee: 0.7026, r_ankle_pitch: 0.3819,
    r_ankle_roll: 0.0291}
- beat: 5
  pose: {head_pan: -0.0451, head_tilt: -0.227, l_shoulder_pitch: 0.8903, l_shoulder_roll: 0.5549, l_elbow: 1.0946, r_shoulder_pitch: 1.5996, r_shoulder_roll: -0.2527, r_elbow: 2.0088, l_hip_yaw: -0.0107,
    l_hip_roll: 0.0102, l_hip_pitch: 0.493, l_knee: 0.6418, l_ankle_pitch: 0.2258, l_ankle_roll: -0.0277, r_hip_yaw: -0.0148, r_hip_roll: -0.0436, r_hip_pitch: 0.3896, r_knee: 0.7007, r_ankle_pitch: 0.3881,
    r_ankle_roll: 0.0263}
- beat: 5.125
  pose: {head_pan: -0.0452, head_tilt: -0.2234, l_shoulder_pitch: 0.8751, l_shoulder_roll: 0.5482, l_elbow: 1.0919, r_shoulder_pitch: 1.5993, r_shoulder_roll: -0.2519, r_elbow: 2.0114, l_hip_yaw: -0.0249,
    l_hip_roll: 0.0164, l_hip_pitch: 0.4856, l_knee: 0.649, l_ankle_pitch: 0.2316, l_ankle_roll: -0.03, r_hip_yaw: -0.0286, r_hip_roll: -0.0376, r_hip_pitch: 0.3727, r_knee: 0.6995, r_ankle_pitch: 0.395,
    r_ankle_roll: 0.024}
- beat: 5.25
  pose: {head_pan: -0.0456, head_tilt: -0.2203, l_shoulder_pitch: 0.8628, l_shoulder_roll: 0.5387, l_elbow: 1.0865, r_shoulder_pitch: 1.6003, r_shoulder_roll: -0.2512, r_elbow: 2.0151, l_hip_yaw: -0.0403,
    l_hip_roll: 0.0204, l_hip_pitch: 0.4797, l_knee: 0.6543, l_ankle_pitch: 0.2354, l_ankle_roll: -0.0317, r_hip_yaw: -0.0436, r_hip_roll: -0.0337, r_hip_pitch: 0.3584, r_knee: 0.6992, r_ankle_pitch: 0.4017,
    r_ankle_roll: 0.0226}
- beat: 5.375
  pose: {head_pan: -0.0464, head_tilt: -0.2186, l_shoulder_pitch: 0.854, l_shoulder_roll: 0.5312, l_elbow: 1.0814, r_shoulder_pitch: 1.6004, r_shoulder_roll: -0.2484, r_elbow: 2.0168, l_hip_yaw: -0.0549,
    l_hip_roll: 0.022, l_hip_pitch: 0.4764, l_knee: 0.6568, l_ankle_pitch: 0.2366, l_ankle_roll: -0.0325, r_hip_yaw: -0.058, r_hip_roll: -0.0324, r_hip_pitch: 0.3488, r_knee: 0.7, r_ankle_pitch: 0.4074,
    r_ankle_roll: 0.022}
- beat: 5.5
  pose: {head_pan: -0.0475, head_tilt: -0.2181, l_shoulder_pitch: 0.849, l_shoulder_roll: 0.5273, l_elbow: 1.0786, r_shoulder_pitch: 1.5974, r_shoulder_roll: -0.244, r_elbow: 2.0162, l_hip_yaw: -0.0677,
    l_hip_roll: 0.0222, l_hip_pitch: 0.4763, l_knee: 0.6564, l_ankle_pitch: 0.235, l_ankle_roll: -0.0328, r_hip_yaw: -0.0707, r_hip_roll: -0.0325, r_hip_pitch: 0.345, r_knee: 0.7012, r_ankle_pitch: 0.4111,
    r_ankle_roll: 0.022}
- beat: 5.625
  pose: {head_pan: -0.0487, head_tilt: -0.2186, l_shoulder_pitch: 0.8508, l_shoulder_roll: 0.525, l_elbow: 1.0782, r_shoulder_pitch: 1.593, r_shoulder_roll: -0.2408, r_elbow: 2.0139, l_hip_yaw: -0.0786,
    l_hip_roll: 0.0221, l_hip_pitch: 0.4805, l_knee: 0.6535, l_ankle_pitch: 0.2304, l_ankle_roll: -0.0331, r_hip_yaw: -0.0818, r_hip_roll: -0.0329, r_hip_pitch: 0.3473, r_knee: 0.7023, r_ankle_pitch: 0.4123,
    r_ankle_roll: 0.022}
- beat: 5.75
  pose: {head_pan: -0.0493, head_tilt: -0.2193, l_shoulder_pitch: 0.858, l_shoulder_roll: 0.5212, l_elbow: 1.0793, r_shoulder_pitch: 1.5923, r_shoulder_roll: -0.2398, r_elbow: 2.0098, l_hip_yaw: -0.0886,
    l_hip_roll: 0.0209, l_hip_pitch: 0.487, l_knee: 0.6485, l_ankle_pitch: 0.2236, l_ankle_roll: -0.0328, r_hip_yaw: -0.092, r_hip_roll: -0.0345, r_hip_pitch: 0.3537, r_knee: 0.704, r_ankle_pitch: 0.4124,
    r_ankle_roll: 0.0226}
- beat: 5.875
  pose: {head_pan: -0.0491, head_tilt: -0.2194, l_shoulder_pitch: 0.8659, l_shoulder_roll: 0.5158, l_elbow: 1.0821, r_shoulder_pitch: 1.5954, r_shoulder_roll: -0.2389, r_elbow: 2.0029, l_hip_yaw: -0.0969,
    l_hip_roll: 0.0173, l_hip_pitch: 0.4932, l_knee: 0.642, l_ankle_pitch: 0.2162, l_ankle_roll: -0.0317, r_hip_yaw: -0.1006, r_hip_roll: -0.0382, r_hip_pitch: 0.3619, r_knee: 0.707, r_ankle_pitch: 0.4125,
    r_ankle_roll: 0.024}
- beat: 6
  pose: {head_pan: -0.0487, head_tilt: -0.2191, l_shoulder_pitch: 0.871, l_shoulder_roll: 0.5112, l_elbow: 1.0859, r_shoulder_pitch: 1.5952, r_shoulder_roll: -0.2362, r_elbow: 1.995, l_hip_yaw: -0.1031,
    l_hip_roll: 0.0133, l_hip_pitch: 0.4973, l_knee: 0.6363, l_ankle_pitch: 0.2103, l_ankle_roll: -0.0305, r_hip_yaw: -0.107, r_hip_roll: -0.0425, r_hip_pitch: 0.3686, r_knee: 0.7103, r_ankle_pitch: 0.4131,
    r_ankle_roll: 0.0255}
- beat: 6.125
  pose: {head_pan: -0.0487, head_tilt: -0.2188, l_shoulder_pitch: 0.8726, l_shoulder_roll: 0.5082, l_elbow: 1.0883, r_shoulder_pitch: 1.5886, r_shoulder_roll: -0.2336, r_elbow: 1.9893, l_hip_yaw: -0.1074,
    l_hip_roll: 0.0106, l_hip_pitch: 0.4984, l_knee: 0.6336, l_ankle_pitch: 0.2075, l_ankle_roll: -0.0296, r_hip_yaw: -0.1114, r_hip_roll: -0.0454, r_hip_pitch: 0.3708, r_knee: 0.7127, r_ankle_pitch: 0.4143,
    r_ankle_roll: 0.0265}
- beat: 6.25
  pose: {head_pan: -0.0491, head_tilt: -0.2187, l_shoulder_pitch: 0.8717, l_shoulder_roll: 0.5061, l_elbow: 1.0882, r_shoulder_pitch: 1.582, r_shoulder_roll: -0.2326, r_elbow: 1.9866, l_hip_yaw: -0.1113,
    l_hip_roll: 0.0087, l_hip_pitch: 0.4969, l_knee: 0.633, l_ankle_pitch: 0.2072, l_ankle_roll: -0.029, r_hip_yaw: -0.1153, r_hip_roll: -0.0475, r_hip_pitch: 0.369, r_knee: 0.7143, r_ankle_pitch: 0.4165,
    r_ankle_roll: 0.0273}
- beat: 6.375
  pose: {head_pan: -0.0496, head_tilt: -0.2188, l_shoulder_pitch: 0.869, l_shoulder_roll: 0.5052, l_elbow: 1.0857, r_shoulder_pitch: 1.5817, r_shoulder_roll: -0.2331, r_elbow: 1.9857, l_hip_yaw: -0.1152,
    l_hip_roll: 0.0073, l_hip_pitch: 0.4926, l_knee: 0.6347, l_ankle_pitch: 0.2093, l_ankle_roll: -0.0287, r_hip_yaw: -0.119, r_hip_roll: -0.049, r_hip_pitch: 0.3631, r_knee: 0.7155, r_ankle_pitch: 0.4198,
    r_ankle_roll: 0.0278}
- beat: 6.5
  pose: {head_pan: -0.0503, head_tilt: -0.2186, l_shoulder_pitch: 0.867, l_shoulder_roll: 0.5054, l_elbow: 1.0827, r_shoulder_pitch: 1.5857, r_shoulder_roll: -0.2334, r_elbow: 1.9846, l_hip_yaw: -0.1193,
    l_hip_roll: 0.0071, l_hip_pitch: 0.487, l_knee: 0.638, l_ankle_pitch: 0.213, l_ankle_roll: -0.0287, r_hip_yaw: -0.1228, r_hip_roll: -0.0495, r_hip_pitch: 0.3545, r_knee: 0.7159, r_ankle_pitch: 0.4236,
    r_ankle_roll: 0.028}
- beat: 6.625
  pose: {head_pan: -0.051, head_tilt: -0.2183, l_shoulder_pitch: 0.8655, l_shoulder_roll: 0.5053, l_elbow: 1.0813, r_shoulder_pitch: 1.5885, r_shoulder_roll: -0.2328, r_elbow: 1.9835, l_hip_yaw: -0.1234,
    l_hip_roll: 0.0077, l_hip_pitch: 0.4814, l_knee: 0.6419, l_ankle_pitch: 0.2171, l_ankle_roll: -0.029, r_hip_yaw: -0.1266, r_hip_roll: -0.0491, r_hip_pitch: 0.3452, r_knee: 0.7156, r_ankle_pitch: 0.4271,
    r_ankle_roll: 0.0278}
- beat: 6.75
  pose: {head_pan: -0.0515, head_tilt: -0.2186, l_shoulder_pitch: 0.8617, l_shoulder_roll: 0.5041, l_elbow: 1.0819, r_shoulder_pitch: 1.5866, r_shoulder_roll: -0.2331, r_elbow: 1.9842, l_hip_yaw: -0.1274,
    l_hip_roll: 0.0074, l_hip_pitch: 0.4769, l_knee: 0.6446, l_ankle_pitch: 0.22, l_ankle_roll: -0.029, r_hip_yaw: -0.1304, r_hip_roll: -0.0495, r_hip_pitch: 0.3379, r_knee: 0.7159, r_ankle_pitch: 0.4303,
    r_ankle_roll: 0.028}
- beat: 6.875
  pose: {head_pan: -0.0519, head_tilt: -0.2198, l_shoulder_pitch: 0.8565, l_shoulder_roll: 0.5044, l_elbow: 1.0819, r_shoulder_pitch: 1.5818, r_shoulder_roll: -0.2375, r_elbow: 1.9885, l_hip_yaw: -0.1308,
    l_hip_roll: 0.0064, l_hip_pitch: 0.4743, l_knee: 0.6455, l_ankle_pitch: 0.2212, l_ankle_roll: -0.0287, r_hip_yaw: -0.1337, r_hip_roll: -0.0508, r_hip_pitch: 0.3341, r_knee: 0.7166, r_ankle_pitch: 0.4326,
    r_ankle_roll: 0.0285}
- beat: 7
  pose: {head_pan: -0.0525, head_tilt: -0.2205, l_shoulder_pitch: 0.8547, l_shoulder_roll: 0.5101, l_elbow: 1.0799, r_shoulder_pitch: 1.5795, r_shoulder_roll: -0.2452, r_elbow: 1.9944, l_hip_yaw: -0.133,
    l_hip_roll: 0.0062, l_hip_pitch: 0.4744, l_knee: 0.6453, l_ankle_pitch: 0.2209, l_ankle_roll: -0.0287, r_hip_yaw: -0.1358, r_hip_roll: -0.0511, r_hip_pitch: 0.3336, r_knee: 0.7169, r_ankle_pitch: 0.4333,
    r_ankle_roll: 0.0286}
- beat: 7.125
  pose: {head_pan: -0.053, head_tilt: -0.22, l_shoulder_pitch: 0.8572, l_shoulder_roll: 0.5211, l_elbow: 1.0784, r_shoulder_pitch: 1.5808, r_shoulder_roll: -0.2524, r_elbow: 1.9984, l_hip_yaw: -0.1331,
    l_hip_roll: 0.0079, l_hip_pitch: 0.4775, l_knee: 0.6444, l_ankle_pitch: 0.2193, l_ankle_roll: -0.0294, r_hip_yaw: -0.1362, r_hip_roll: -0.0493, r_hip_pitch: 0.3367, r_knee: 0.716, r_ankle_pitch: 0.4318,
    r_ankle_roll: 0.0279}
- beat: 7.25
  pose: {head_pan: -0.0532, head_tilt: -0.2192, l_shoulder_pitch: 0.8605, l_shoulder_roll: 0.5331, l_elbow: 1.0784, r_shoulder_pitch: 1.5825, r_shoulder_roll: -0.2578, r_elbow: 1.9994, l_hip_yaw: -0.1318,
    l_hip_roll: 0.0107, l_hip_pitch: 0.4823, l_knee: 0.6431, l_ankle_pitch: 0.2171, l_ankle_roll: -0.0305, r_hip_yaw: -0.135, r_hip_roll: -0.0464, r_hip_pitch: 0.3418, r_knee: 0.7144, r_ankle_pitch: 0.4289,
    r_ankle_roll: 0.0268}
- beat: 7.375
  pose: {head_pan: -0.0528, head_tilt: -0.2181, l_shoulder_pitch: 0.8629, l_shoulder_roll: 0.5424, l_elbow: 1.0784, r_shoulder_pitch: 1.5844, r_shoulder_roll: -0.2625, r_elbow: 1.9993, l_hip_yaw: -0.1297,
    l_hip_roll: 0.0132, l_hip_pitch: 0.4867, l_knee: 0.6419, l_ankle_pitch: 0.215, l_ankle_roll: -0.0313, r_hip_yaw: -0.1332, r_hip_roll: -0.0439, r_hip_pitch: 0.3468, r_knee: 0.7129, r_ankle_pitch: 0.426,
    r_ankle_roll: 0.0258}
- beat: 7.5
  pose: {head_pan: -0.0521, head_tilt: -0.2156, l_shoulder_pitch: 0.865, l_shoulder_roll: 0.5469, l_elbow: 1.0775, r_shoulder_pitch: 1.5888, r_shoulder_roll: -0.2671, r_elbow: 1.9993, l_hip_yaw: -0.1272,
    l_hip_roll: 0.0143, l_hip_pitch: 0.4893, l_knee: 0.641, l_ankle_pitch: 0.2139, l_ankle_roll: -0.0317, r_hip_yaw: -0.1308, r_hip_roll: -0.0426, r_hip_pitch: 0.3504, r_knee: 0.712, r_ankle_pitch: 0.424,
    r_ankle_roll: 0.0253}
- beat: 7.625
  pose: {head_pan: -0.0518, head_tilt: -0.2119, l_shoulder_pitch: 0.8677, l_shoulder_roll: 0.5463, l_elbow: 1.0753, r_shoulder_pitch: 1.5929, r_shoulder_roll: -0.2708, r_elbow: 1.9989, l_hip_yaw: -0.1244,
    l_hip_roll: 0.0146, l_hip_pitch: 0.4892, l_knee: 0.6415, l_ankle_pitch: 0.2146, l_ankle_roll: -0.0316, r_hip_yaw: -0.1279, r_hip_roll: -0.0422, r_hip_pitch: 0.3507, r_knee: 0.7115, r_ankle_pitch: 0.4231,
    r_ankle_roll: 0.0252}
- beat: 7.75
  pose: {head_pan: -0.0523, head_tilt: -0.2084, l_shoulder_pitch: 0.8709, l_shoulder_roll: 0.5427, l_elbow: 1.0729, r_shoulder_pitch: 1.5922, r_shoulder_roll: -0.2717, r_elbow: 1.9963, l_hip_yaw: -0.1218,
    l_hip_roll: 0.0151, l_hip_pitch: 0.4857, l_knee: 0.6443, l_ankle_pitch: 0.2179, l_ankle_roll: -0.0317, r_hip_yaw: -0.1252, r_hip_roll: -0.0415, r_hip_pitch: 0.3462, r_knee: 0.7107, r_ankle_pitch: 0.4238,
    r_ankle_roll: 0.025}
- beat: 7.875
  pose: {head_pan: -0.0533, head_tilt: -0.2063, l_shoulder_pitch: 0.8748, l_shoulder_roll: 0.5399, l_elbow: 1.0715, r_shoulder_pitch: 1.5892, r_shoulder_roll: -0.2697, r_elbow: 1.9919, l_hip_yaw: -0.1204,
    l_hip_roll: 0.0162, l_hip_pitch: 0.4804, l_knee: 0.6486, l_ankle_pitch: 0.2226, l_ankle_roll: -0.032, r_hip_yaw: -0.1235, r_hip_roll: -0.0403, r_hip_pitch: 0.3387, r_knee: 0.7097, r_ankle_pitch: 0.4254,
    r_ankle_roll: 0.0246}
- beat: 8
  pose: {head_pan: -0.0538, head_tilt: -0.2063, l_shoulder_pitch: 0.8794, l_shoulder_roll: 0.5399, l_elbow: 1.0715, r_shoulder_pitch: 1.5895, r_shoulder_roll: -0.2662, r_elbow: 1.9874, l_hip_yaw: -0.1207,
    l_hip_roll: 0.0166, l_hip_pitch: 0.4747, l_knee: 0.6525, l_ankle_pitch: 0.227, l_ankle_roll: -0.0322, r_hip_yaw: -0.1235, r_hip_roll: -0.04, r_hip_pitch: 0.3307, r_knee: 0.7094, r_ankle_pitch: 0.4279,
    r_ankle_roll: 0.0245}
- beat: 8.125
  pose: {head_pan: -0.0535, head_tilt: -0.2073, l_shoulder_pitch: 0.8818, l_shoulder_roll: 0.5432, l_elbow: 1.0736, r_shoulder_pitch: 1.5934, r_shoulder_roll: -0.2626, r_elbow: 1.984, l_hip_yaw: -0.1214,
    l_hip_roll: 0.0149, l_hip_pitch: 0.4688, l_knee: 0.6549, l_ankle_pitch: 0.2306, l_ankle_roll: -0.0317, r_hip_yaw: -0.1239, r_hip_roll: -0.0418, r_hip_pitch: 0.3238, r_knee: 0.7104, r_ankle_pitch: 0.4311,
    r_ankle_roll: 0.025}
- beat: 8.25
  pose: {head_pan: -0.0529, head_tilt: -0.2082, l_shoulder_pitch: 0.8796, l_shoulder_roll: 0.55, l_elbow: 1.0784, r_shoulder_pitch: 1.595, r_shoulder_roll: -0.2595, r_elbow: 1.9833, l_hip_yaw: -0.1208,
    l_hip_roll: 0.0115, l_hip_pitch: 0.4626, l_knee: 0.6562, l_ankle_pitch: 0.2337, l_ankle_roll: -0.0306, r_hip_yaw: -0.123, r_hip_roll: -0.0452, r_hip_pitch: 0.3182, r_knee: 0.7124, r_ankle_pitch: 0.4344,
    r_ankle_roll: 0.0261}
- beat: 8.375
  pose: {head_pan: -0.0527, head_tilt: -0.2086, l_shoulder_pitch: 0.8744, l_shoulder_roll: 0.5575, l_elbow: 1.0837, r_shoulder_pitch: 1.5903, r_shoulder_roll: -0.259, r_elbow: 1.9861, l_hip_yaw: -0.1185,
    l_hip_roll: 0.0085, l_hip_pitch: 0.4569, l_knee: 0.6575, l_ankle_pitch: 0.2369, l_ankle_roll: -0.0296, r_hip_yaw: -0.1206, r_hip_roll: -0.0482, r_hip_pitch: 0.3135, r_knee: 0.7141, r_ankle_pitch: 0.4369,
    r_ankle_roll: 0.0271}
- beat: 8.5
  pose: {head_pan: -0.0525, head_tilt: -0.2089, l_shoulder_pitch: 0.867, l_shoulder_roll: 0.5629, l_elbow: 1.0859, r_shoulder_pitch: 1.5814, r_shoulder_roll: -0.2628, r_elbow: 1.9925, l_hip_yaw: -0.1152,
    l_hip_roll: 0.0065, l_hip_pitch: 0.4525, l_knee: 0.6587, l_ankle_pitch: 0.2397, l_ankle_roll: -0.0288, r_hip_yaw: -0.1171, r_hip_roll: -0.0501, r_hip_pitch: 0.3101, r_knee: 0.715, r_ankle_pitch: 0.4385,
    r_ankle_roll: 0.0277}
- beat: 8.625
  pose: {head_pan: -0.0519, head_tilt: -0.2094, l_shoulder_pitch: 0.8583, l_shoulder_roll: 0.5665, l_elbow: 1.0843, r_shoulder_pitch: 1.5752, r_shoulder_roll: -0.2683, r_elbow: 1.9992, l_hip_yaw: -0.1115,
    l_hip_roll: 0.0047, l_hip_pitch: 0.4492, l_knee: 0.6594, l_ankle_pitch: 0.2418, l_ankle_roll: -0.0281, r_hip_yaw: -0.1133, r_hip_roll: -0.0517, r_hip_pitch: 0.3082, r_knee: 0.7158, r_ankle_pitch: 0.4393,
    r_ankle_roll: 0.0283}
- beat: 8.75
  pose: {head_pan: -0.0512, head_tilt: -0.2099, l_shoulder_pitch: 0.8507, l_shoulder_roll: 0.5694, l_elbow: 1.0789, r_shoulder_pitch: 1.5752, r_shoulder_roll: -0.2734, r_elbow: 2.0035, l_hip_yaw: -0.1075,
    l_hip_roll: 0.0033, l_hip_pitch: 0.4477, l_knee: 0.6593, l_ankle_pitch: 0.2428, l_ankle_roll: -0.0275, r_hip_yaw: -0.1093, r_hip_roll: -0.053, r_hip_pitch: 0.3084, r_knee: 0.7164, r_ankle_pitch: 0.4392,
    r_ankle_roll: 0.0288}
- beat: 8.875
  pose: {head_pan: -0.0506, head_tilt: -0.2101, l_shoulder_pitch: 0.8473, l_shoulder_roll: 0.5721, l_elbow: 1.0724, r_shoulder_pitch: 1.5782, r_shoulder_roll: -0.2771, r_elbow: 2.0053, l_hip_yaw: -0.1042,
    l_hip_roll: 0.0031, l_hip_pitch: 0.4479, l_knee: 0.6589, l_ankle_pitch: 0.2429, l_ankle_roll: -0.0273, r_hip_yaw: -0.1059, r_hip_roll: -0.053, r_hip_pitch: 0.31, r_knee: 0.7163, r_ankle_pitch: 0.4382,
    r_ankle_roll: 0.0288}
- beat: 9
  pose: {head_pan: -0.0502, head_tilt: -0.2099, l_shoulder_pitch: 0.8479, l_shoulder_roll: 0.5729, l_elbow: 1.0683, r_shoulder_pitch: 1.5808, r_shoulder_roll: -0.2793, r_elbow: 2.0051, l_hip_yaw: -0.1026,
    l_hip_roll: 0.0039, l_hip_pitch: 0.4494, l_knee: 0.6585, l_ankle_pitch: 0.2423, l_ankle_roll: -0.0276, r_hip_yaw: -0.1044, r_hip_roll: -0.0521, r_hip_pitch: 0.312, r_knee: 0.7157, r_ankle_pitch: 0.437,
    r_ankle_roll: 0.0285}
- beat: 9.125
  pose: {head_pan: -0.0498, head_tilt: -0.2095, l_shoulder_pitch: 0.8495, l_shoulder_roll: 0.5721, l_elbow: 1.0671, r_shoulder_pitch: 1.5819, r_shoulder_roll: -0.2802, r_elbow: 2.0041, l_hip_yaw: -0.1031,
    l_hip_roll: 0.0046, l_hip_pitch: 0.4514, l_knee: 0.6579, l_ankle_pitch: 0.2411, l_ankle_roll: -0.0278, r_hip_yaw: -0.105, r_hip_roll: -0.0514, r_hip_pitch: 0.3139, r_knee: 0.7153, r_ankle_pitch: 0.4361,
    r_ankle_roll: 0.0282}
- beat: 9.25
  pose: {head_pan: -0.0493, head_tilt: -0.2089, l_shoulder_pitch: 0.8507, l_shoulder_roll: 0.5711, l_elbow: 1.0674, r_shoulder_pitch: 1.5818, r_shoulder_roll: -0.28, r_elbow: 2.0032, l_hip_yaw: -0.1056,
    l_hip_roll: 0.0048, l_hip_pitch: 0.4534, l_knee: 0.6568, l_ankle_pitch: 0.2394, l_ankle_roll: -0.028, r_hip_yaw: -0.1077, r_hip_roll: -0.0513, r_hip_pitch: 0.3156, r_knee: 0.7154, r_ankle_pitch: 0.4358,
    r_ankle_roll: 0.0282}
- beat: 9.375
  pose: {head_pan: -0.0491, head_tilt: -0.2085, l_shoulder_pitch: 0.8519, l_shoulder_roll: 0.5711, l_elbow: 1.0678, r_shoulder_pitch: 1.5813, r_shoulder_roll: -0.2795, r_elbow: 2.0026, l_hip_yaw: -0.1094,
    l_hip_roll: 0.0048, l_hip_pitch: 0.4556, l_knee: 0.6555, l_ankle_pitch: 0.2374, l_ankle_roll: -0.0281, r_hip_yaw: -0.1115, r_hip_roll: -0.0515, r_hip_pitch: 0.3172, r_knee: 0.7156, r_ankle_pitch: 0.4359,
    r_ankle_roll: 0.0283}
- beat: 9.5
  pose: {head_pan: -0.0491, head_tilt: -0.2083, l_shoulder_pitch: 0.8533, l_shoulder_roll: 0.5718, l_elbow: 1.0679, r_shoulder_pitch: 1.5804, r_shoulder_roll: -0.2793, r_elbow: 2.0022, l_hip_yaw: -0.114,
    l_hip_roll: 0.005, l_hip_pitch: 0.4577, l_knee: 0.6544, l_ankle_pitch: 0.2354, l_ankle_roll: -0.0283, r_hip_yaw: -0.1162, r_hip_roll: -0.0515, r_hip_pitch: 0.3184, r_knee: 0.7158, r_ankle_pitch: 0.4362,
    r_ankle_roll: 0.0282}
- beat: 9.625
  pose: {head_pan: -0.0491, head_tilt: -0.2085, l_shoulder_pitch: 0.8549, l_shoulder_roll: 0.5732, l_elbow: 1.0677, r_shoulder_pitch: 1.5798, r_shoulder_roll: -0.2794, r_elbow: 2.0019, l_hip_yaw: -0.1193,
    l_hip_roll: 0.0056, l_hip_pitch: 0.4598, l_knee: 0.6535, l_ankle_pitch: 0.2335, l_ankle_roll: -0.0287, r_hip_yaw: -0.1216, r_hip_roll: -0.0511, r_hip_pitch: 0.3191, r_knee: 0.7158, r_ankle_pitch: 0.4367,
    r_ankle_roll: 0.0281}
- beat: 9.75
  pose: {head_pan: -0.0488, head_tilt: -0.2088, l_shoulder_pitch: 0.8562, l_shoulder_roll: 0.5747, l_elbow: 1.0676, r_shoulder_pitch: 1.58, r_shoulder_roll: -0.2795, r_elbow: 2.0015, l_hip_yaw: -0.1254,
    l_hip_roll: 0.0066, l_hip_pitch: 0.4619, l_knee: 0.6529, l_ankle_pitch: 0.2318, l_ankle_roll: -0.0292, r_hip_yaw: -0.1277, r_hip_roll: -0.0503, r_hip_pitch: 0.3193, r_knee: 0.7157, r_ankle_pitch: 0.4372,
    r_ankle_roll: 0.0278}
- beat: 9.875
  pose: {head_pan: -0.0485, head_tilt: -0.2089, l_shoulder_pitch: 0.8573, l_shoulder_roll: 0.576, l_elbow: 1.0677, r_shoulder_pitch: 1.5809, r_shoulder_roll: -0.2792, r_elbow: 2.0013, l_hip_yaw: -0.132,
    l_hip_roll: 0.0083, l_hip_pitch: 0.4642, l_knee: 0.6526, l_ankle_pitch: 0.2301, l_ankle_roll: -0.03, r_hip_yaw: -0.1344, r_hip_roll: -0.049, r_hip_pitch: 0.3191, r_knee: 0.7152, r_ankle_pitch: 0.4378,
    r_ankle_roll: 0.0273}
- beat: 10
  pose: {head_pan: -0.0482, head_tilt: -0.209, l_shoulder_pitch: 0.8587, l_shoulder_roll: 0.5776, l_elbow: 1.0677, r_shoulder_pitch: 1.5818, r_shoulder_roll: -0.2783, r_elbow: 2.0011, l_hip_yaw: -0.1389,
    l_hip_roll: 0.0108, l_hip_pitch: 0.4669, l_knee: 0.6528, l_ankle_pitch: 0.2285, l_ankle_roll: -0.0312, r_hip_yaw: -0.1414, r_hip_roll: -0.0467, r_hip_pitch: 0.3187, r_knee: 0.7142, r_ankle_pitch: 0.4381,
    r_ankle_roll: 0.0264}
- beat: 10.125
  pose: {head_pan: -0.0479, head_tilt: -0.2092, l_shoulder_pitch: 0.8603, l_shoulder_roll: 0.5795, l_elbow: 1.0674, r_shoulder_pitch: 1.5825, r_shoulder_roll: -0.2772, r_elbow: 2.0009, l_hip_yaw: -0.1462,
    l_hip_roll: 0.0144, l_hip_pitch: 0.4698, l_knee: 0.6534, l_ankle_pitch: 0.2271, l_ankle_roll: -0.0327, r_hip_yaw: -0.1487, r_hip_roll: -0.0435, r_hip_pitch: 0.3179, r_knee: 0.7126, r_ankle_pitch: 0.4383,
    r_ankle_roll: 0.0253}
- beat: 10.25
  pose: {head_pan: -0.0472, head_tilt: -0.2095, l_shoulder_pitch: 0.862, l_shoulder_roll: 0.5815, l_elbow: 1.0669, r_shoulder_pitch: 1.5834, r_shoulder_roll: -0.2761, r_elbow: 2.0006, l_hip_yaw: -0.1538,
    l_hip_roll: 0.0183, l_hip_pitch: 0.4728, l_knee: 0.6542, l_ankle_pitch: 0.2258, l_ankle_roll: -0.0344, r_hip_yaw: -0.1564, r_hip_roll: -0.04, r_hip_pitch: 0.3169, r_knee: 0.7109, r_ankle_pitch: 0.4384,
    r_ankle_roll: 0.024}
- beat: 10.375
  pose: {head_pan: -0.0461, head_tilt: -0.2095, l_shoulder_pitch: 0.8645, l_shoulder_roll: 0.5832, l_elbow: 1.066, r_shoulder_pitch: 1.5852, r_shoulder_roll: -0.2754, r_elbow: 2.0001, l_hip_yaw: -0.1615,
    l_hip_roll: 0.0222, l_hip_pitch: 0.4759, l_knee: 0.6548, l_ankle_pitch: 0.2243, l_ankle_roll: -0.036, r_hip_yaw: -0.1642, r_hip_roll: -0.0365, r_hip_pitch: 0.3161, r_knee: 0.7092, r_ankle_pitch: 0.4386,
    r_ankle_roll: 0.0228}
- beat: 10.5
  pose: {head_pan: -0.0449, head_tilt: -0.2093, l_shoulder_pitch: 0.8688, l_shoulder_roll: 0.585, l_elbow: 1.0648, r_shoulder_pitch: 1.5879, r_shoulder_roll: -0.275, r_elbow: 1.9998, l_hip_yaw: -0.1689,
    l_hip_roll: 0.026, l_hip_pitch: 0.4792, l_knee: 0.6552, l_ankle_pitch: 0.2227, l_ankle_roll: -0.0377, r_hip_yaw: -0.1716, r_hip_roll: -0.0331, r_hip_pitch: 0.3157, r_knee: 0.7076, r_ankle_pitch: 0.4386,
    r_ankle_roll: 0.0215}
- beat: 10.625
  pose: {head_pan: -0.0438, head_tilt: -0.2091, l_shoulder_pitch: 0.8751, l_shoulder_roll: 0.5872, l_elbow: 1.0637, r_shoulder_pitch: 1.592, r_shoulder_roll: -0.2748, r_elbow: 1.9996, l_hip_yaw: -0.175,
    l_hip_roll: 0.0295, l_hip_pitch: 0.4827, l_knee: 0.6552, l_ankle_pitch: 0.2208, l_ankle_roll: -0.0392, r_hip_yaw: -0.1779, r_hip_roll: -0.03, r_hip_pitch: 0.3163, r_knee: 0.7062, r_ankle_pitch: 0.4382,
    r_ankle_roll: 0.0204}
- beat: 10.75
  pose: {head_pan: -0.0428, head_tilt: -0.2089, l_shoulder_pitch: 0.8823, l_shoulder_roll: 0.5896, l_elbow: 1.0626, r_shoulder_pitch: 1.5971, r_shoulder_roll: -0.2747, r_elbow: 1.9993, l_hip_yaw: -0.1798,
    l_hip_roll: 0.0324, l_hip_pitch: 0.486, l_knee: 0.6548, l_ankle_pitch: 0.2189, l_ankle_roll: -0.0404, r_hip_yaw: -0.1828, r_hip_roll: -0.0274, r_hip_pitch: 0.3175, r_knee: 0.7051, r_ankle_pitch: 0.4377,
    r_ankle_roll: 0.0195}
- beat: 10.875
  pose: {head_pan: -0.042, head_tilt: -0.2086, l_shoulder_pitch: 0.8904, l_shoulder_roll: 0.5922, l_elbow: 1.0619, r_shoulder_pitch: 1.6026, r_shoulder_roll: -0.2751, r_elbow: 1.9998, l_hip_yaw: -0.1824,
    l_hip_roll: 0.0344, l_hip_pitch: 0.4888, l_knee: 0.6542, l_ankle_pitch: 0.2172, l_ankle_roll: -0.0412, r_hip_yaw: -0.1855, r_hip_roll: -0.0256, r_hip_pitch: 0.3193, r_knee: 0.7044, r_ankle_pitch: 0.4369,
    r_ankle_roll: 0.0188}
- beat: 11
  pose: {head_pan: -0.0414, head_tilt: -0.2079, l_shoulder_pitch: 0.8995, l_shoulder_roll: 0.5945, l_elbow: 1.0617, r_shoulder_pitch: 1.609, r_shoulder_roll: -0.2769, r_elbow: 2.0017, l_hip_yaw: -0.1831,
    l_hip_roll: 0.0359, l_hip_pitch: 0.4912, l_knee: 0.6535, l_ankle_pitch: 0.2159, l_ankle_roll: -0.0418, r_hip_yaw: -0.1863, r_hip_roll: -0.0241, r_hip_pitch: 0.3214, r_knee: 0.7037, r_ankle_pitch: 0.4358,
    r_ankle_roll: 0.0183}
- beat: 11.125
  pose: {head_pan: -0.0413, head_tilt: -0.207, l_shoulder_pitch: 0.9076, l_shoulder_roll: 0.5959, l_elbow: 1.062, r_shoulder_pitch: 1.6144, r_shoulder_roll: -0.2795, r_elbow: 2.004, l_hip_yaw: -0.181, l_hip_roll: 0.0366,
    l_hip_pitch: 0.4924, l_knee: 0.6532, l_ankle_pitch: 0.2155, l_ankle_roll: -0.042, r_hip_yaw: -0.1843, r_hip_roll: -0.0232, r_hip_pitch: 0.3233, r_knee: 0.7032, r_ankle_pitch: 0.4346, r_ankle_roll: 0.018}
- beat: 11.25
  pose: {head_pan: -0.0416, head_tilt: -0.2068, l_shoulder_pitch: 0.9118, l_shoulder_roll: 0.5968, l_elbow: 1.0625, r_shoulder_pitch: 1.6159, r_shoulder_roll: -0.281, r_elbow: 2.0054, l_hip_yaw: -0.1754,
    l_hip_roll: 0.0364, l_hip_pitch: 0.4919, l_knee: 0.6534, l_ankle_pitch: 0.2164, l_ankle_roll: -0.0417, r_hip_yaw: -0.1787, r_hip_roll: -0.0231, r_hip_pitch: 0.3244, r_knee: 0.7028, r_ankle_pitch: 0.4333,
    r_ankle_roll: 0.0179}
- beat: 11.375
  pose: {head_pan: -0.0421, head_tilt: -0.2072, l_shoulder_pitch: 0.912, l_shoulder_roll: 0.5984, l_elbow: 1.0626, r_shoulder_pitch: 1.6139, r_shoulder_roll: -0.2813, r_elbow: 2.0063, l_hip_yaw: -0.1653,
    l_hip_roll: 0.0354, l_hip_pitch: 0.4897, l_knee: 0.6545, l_ankle_pitch: 0.219, l_ankle_roll: -0.041, r_hip_yaw: -0.1685, r_hip_roll: -0.0235, r_hip_pitch: 0.3251, r_knee: 0.7024, r_ankle_pitch: 0.4315,
    r_ankle_roll: 0.018}
- beat: 11.5
  pose: {head_pan: -0.0427, head_tilt: -0.2073, l_shoulder_pitch: 0.9118, l_shoulder_roll: 0.6008, l_elbow: 1.062, r_shoulder_pitch: 1.6127, r_shoulder_roll: -0.2818, r_elbow: 2.0078, l_hip_yaw: -0.1513,
    l_hip_roll: 0.0346, l_hip_pitch: 0.4867, l_knee: 0.6562, l_ankle_pitch: 0.2226, l_ankle_roll: -0.0403, r_hip_yaw: -0.1544, r_hip_roll: -0.0236, r_hip_pitch: 0.3258, r_knee: 0.7016, r_ankle_pitch: 0.429,
    r_ankle_roll: 0.0179}
- beat: 11.625
  pose: {head_pan: -0.0433, head_tilt: -0.207, l_shoulder_pitch: 0.913, l_shoulder_roll: 0.6021, l_elbow: 1.061, r_shoulder_pitch: 1.6138, r_shoulder_roll: -0.2836, r_elbow: 2.0087, l_hip_yaw: -0.1342,
    l_hip_roll: 0.0337, l_hip_pitch: 0.4828, l_knee: 0.6584, l_ankle_pitch: 0.2273, l_ankle_roll: -0.0394, r_hip_yaw: -0.1372, r_hip_roll: -0.0236, r_hip_pitch: 0.3263, r_knee: 0.7006, r_ankle_pitch: 0.426,
    r_ankle_roll: 0.0179}
- beat: 11.75
  pose: {head_pan: -0.0437, head_tilt: -0.2063, l_shoulder_pitch: 0.9129, l_shoulder_roll: 0.6005, l_elbow: 1.0624, r_shoulder_pitch: 1.6152, r_shoulder_roll: -0.2861, r_elbow: 2.0078, l_hip_yaw: -0.115,
    l_hip_roll: 0.0313, l_hip_pitch: 0.4772, l_knee: 0.6606, l_ankle_pitch: 0.2328, l_ankle_roll: -0.0379, r_hip_yaw: -0.1178, r_hip_roll: -0.0251, r_hip_pitch: 0.3263, r_knee: 0.7003, r_ankle_pitch: 0.4233,
    r_ankle_roll: 0.0185}
- beat: 11.875
  pose: {head_pan: -0.0437, head_tilt: -0.2044, l_shoulder_pitch: 0.9087, l_shoulder_roll: 0.5963, l_elbow: 1.0692, r_shoulder_pitch: 1.6152, r_shoulder_roll: -0.288, r_elbow: 2.0059, l_hip_yaw: -0.0938,
    l_hip_roll: 0.0263, l_hip_pitch: 0.4698, l_knee: 0.6619, l_ankle_pitch: 0.2384, l_ankle_roll: -0.0355, r_hip_yaw: -0.0963, r_hip_roll: -0.0293, r_hip_pitch: 0.3266, r_knee: 0.7016, r_ankle_pitch: 0.4214,
    r_ankle_roll: 0.0202}
- beat: 12
  pose: {head_pan: -0.0437, head_tilt: -0.2004, l_shoulder_pitch: 0.9021, l_shoulder_roll: 0.5911, l_elbow: 1.0812, r_shoulder_pitch: 1.6131, r_shoulder_roll: -0.2897, r_elbow: 2.0054, l_hip_yaw: -0.0705,
    l_hip_roll: 0.0197, l_hip_pitch: 0.462, l_knee: 0.662, l_ankle_pitch: 0.2437, l_ankle_roll: -0.0324, r_hip_yaw: -0.0729, r_hip_roll: -0.0353, r_hip_pitch: 0.3283, r_knee: 0.7038, r_ankle_pitch: 0.4194,
    r_ankle_roll: 0.0226}
- beat: 12.125
  pose: {head_pan: -0.044, head_tilt: -0.1947, l_shoulder_pitch: 0.8989, l_shoulder_roll: 0.5866, l_elbow: 1.0937, r_shoulder_pitch: 1.6104, r_shoulder_roll: -0.2923, r_elbow: 2.0071, l_hip_yaw: -0.0466,
    l_hip_roll: 0.0135, l_hip_pitch: 0.4557, l_knee: 0.6613, l_ankle_pitch: 0.2481, l_ankle_roll: -0.0296, r_hip_yaw: -0.0489, r_hip_roll: -0.041, r_hip_pitch: 0.332, r_knee: 0.7059, r_ankle_pitch: 0.4165,
    r_ankle_roll: 0.025}
- beat: 12.25
  pose: {head_pan: -0.0443, head_tilt: -0.189, l_shoulder_pitch: 0.9021, l_shoulder_roll: 0.5832, l_elbow: 1.1028, r_shoulder_pitch: 1.6086, r_shoulder_roll: -0.2948, r_elbow: 2.0084, l_hip_yaw: -0.0232,
    l_hip_roll: 0.0082, l_hip_pitch: 0.4518, l_knee: 0.6599, l_ankle_pitch: 0.2512, l_ankle_roll: -0.0271, r_hip_yaw: -0.0255, r_hip_roll: -0.046, r_hip_pitch: 0.3379, r_knee: 0.7074, r_ankle_pitch: 0.4126,
    r_ankle_roll: 0.0271}
- beat: 12.375
  pose: {head_pan: -0.0441, head_tilt: -0.1852, l_shoulder_pitch: 0.9089, l_shoulder_roll: 0.5803, l_elbow: 1.1091, r_shoulder_pitch: 1.608, r_shoulder_roll: -0.2956, r_elbow: 2.0073, l_hip_yaw: -0.0011,
    l_hip_roll: 0.0036, l_hip_pitch: 0.4497, l_knee: 0.6581, l_ankle_pitch: 0.2531, l_ankle_roll: -0.0251, r_hip_yaw: -0.0035, r_hip_roll: -0.0504, r_hip_pitch: 0.3452, r_knee: 0.7083, r_ankle_pitch: 0.4079,
    r_ankle_roll: 0.0291}
- beat: 12.5
  pose: {head_pan: -0.0436, head_tilt: -0.1841, l_shoulder_pitch: 0.9168, l_shoulder_roll: 0.5779, l_elbow: 1.1148, r_shoulder_pitch: 1.6081, r_shoulder_roll: -0.2956, r_elbow: 2.0054, l_hip_yaw: 0.0188,
    l_hip_roll: 0.0009, l_hip_pitch: 0.4498, l_knee: 0.6566, l_ankle_pitch: 0.2542, l_ankle_roll: -0.0237, r_hip_yaw: 0.0162, r_hip_roll: -0.0532, r_hip_pitch: 0.3532, r_knee: 0.7081, r_ankle_pitch: 0.4024,
    r_ankle_roll: 0.0304}
- beat: 12.625
  pose: {head_pan: -0.0431, head_tilt: -0.1846, l_shoulder_pitch: 0.925, l_shoulder_roll: 0.5764, l_elbow: 1.1198, r_shoulder_pitch: 1.6077, r_shoulder_roll: -0.2964, r_elbow: 2.0043, l_hip_yaw: 0.0361,
    l_hip_roll: 0.0007, l_hip_pitch: 0.4513, l_knee: 0.6563, l_ankle_pitch: 0.2553, l_ankle_roll: -0.0234, r_hip_yaw: 0.0333, r_hip_roll: -0.0535, r_hip_pitch: 0.3601, r_knee: 0.7063, r_ankle_pitch: 0.3966,
    r_ankle_roll: 0.0309}
- beat: 12.75
  pose: {head_pan: -0.0426, head_tilt: -0.1861, l_shoulder_pitch: 0.9315, l_shoulder_roll: 0.5737, l_elbow: 1.1225, r_shoulder_pitch: 1.6056, r_shoulder_roll: -0.2986, r_elbow: 2.0036, l_hip_yaw: 0.0491,
    l_hip_roll: 0.0035, l_hip_pitch: 0.4524, l_knee: 0.6582, l_ankle_pitch: 0.2576, l_ankle_roll: -0.0241, r_hip_yaw: 0.0463, r_hip_roll: -0.0509, r_hip_pitch: 0.3633, r_knee: 0.7032, r_ankle_pitch: 0.3918,
    r_ankle_roll: 0.0303}
- beat: 12.875
  pose: {head_pan: -0.042, head_tilt: -0.1874, l_shoulder_pitch: 0.934, l_shoulder_roll: 0.5683, l_elbow: 1.1226, r_shoulder_pitch: 1.6033, r_shoulder_roll: -0.3012, r_elbow: 2.0026, l_hip_yaw: 0.058, l_hip_roll: 0.0073,
    l_hip_pitch: 0.451, l_knee: 0.6617, l_ankle_pitch: 0.2613, l_ankle_roll: -0.0252, r_hip_yaw: 0.0553, r_hip_roll: -0.0471, r_hip_pitch: 0.3618, r_knee: 0.7004, r_ankle_pitch: 0.3892, r_ankle_roll: 0.0293}
- beat: 13
  pose: {head_pan: -0.0415, head_tilt: -0.1877, l_shoulder_pitch: 0.9315, l_shoulder_roll: 0.5605, l_elbow: 1.1201, r_shoulder_pitch: 1.603, r_shoulder_roll: -0.3034, r_elbow: 2.0022, l_hip_yaw: 0.0621,
    l_hip_roll: 0.0109, l_hip_pitch: 0.4464, l_knee: 0.6661, l_ankle_pitch: 0.2662, l_ankle_roll: -0.0263, r_hip_yaw: 0.0596, r_hip_roll: -0.0437, r_hip_pitch: 0.3555, r_knee: 0.6988, r_ankle_pitch: 0.3898,
    r_ankle_roll: 0.0283}
- beat: 13.125
  pose: {head_pan: -0.0412, head_tilt: -0.1872, l_shoulder_pitch: 0.9276, l_shoulder_roll: 0.5528, l_elbow: 1.1163, r_shoulder_pitch: 1.6037, r_shoulder_roll: -0.3044, r_elbow: 2.0034, l_hip_yaw: 0.0626,
    l_hip_roll: 0.0138, l_hip_pitch: 0.4407, l_knee: 0.6704, l_ankle_pitch: 0.271, l_ankle_roll: -0.0272, r_hip_yaw: 0.0604, r_hip_roll: -0.0408, r_hip_pitch: 0.3475, r_knee: 0.6982, r_ankle_pitch: 0.3921,
    r_ankle_roll: 0.0274}
- beat: 13.25
  pose: {head_pan: -0.0411, head_tilt: -0.1863, l_shoulder_pitch: 0.9257, l_shoulder_roll: 0.5472, l_elbow: 1.1117, r_shoulder_pitch: 1.6034, r_shoulder_roll: -0.3038, r_elbow: 2.0058, l_hip_yaw: 0.0596,
    l_hip_roll: 0.016, l_hip_pitch: 0.4367, l_knee: 0.6734, l_ankle_pitch: 0.2741, l_ankle_roll: -0.028, r_hip_yaw: 0.0575, r_hip_roll: -0.0385, r_hip_pitch: 0.3408, r_knee: 0.6981, r_ankle_pitch: 0.3947,
    r_ankle_roll: 0.0266}
- beat: 13.375
  pose: {head_pan: -0.0408, head_tilt: -0.1858, l_shoulder_pitch: 0.9282, l_shoulder_roll: 0.5434, l_elbow: 1.1074, r_shoulder_pitch: 1.6034, r_shoulder_roll: -0.3017, r_elbow: 2.0082, l_hip_yaw: 0.0544,
    l_hip_roll: 0.0173, l_hip_pitch: 0.4364, l_knee: 0.6744, l_ankle_pitch: 0.2742, l_ankle_roll: -0.0285, r_hip_yaw: 0.0524, r_hip_roll: -0.0371, r_hip_pitch: 0.338, r_knee: 0.6979, r_ankle_pitch: 0.3961,
    r_ankle_roll: 0.026}
- beat: 13.5
  pose: {head_pan: -0.0406, head_tilt: -0.1867, l_shoulder_pitch: 0.9367, l_shoulder_roll: 0.5405, l_elbow: 1.1038, r_shoulder_pitch: 1.606, r_shoulder_roll: -0.2992, r_elbow: 2.0101, l_hip_yaw: 0.0485,
    l_hip_roll: 0.0174, l_hip_pitch: 0.4413, l_knee: 0.6725, l_ankle_pitch: 0.2705, l_ankle_roll: -0.0286, r_hip_yaw: 0.0463, r_hip_roll: -0.0369, r_hip_pitch: 0.3416, r_knee: 0.6974, r_ankle_pitch: 0.3952,
    r_ankle_roll: 0.0258}
- beat: 13.625
  pose: {head_pan: -0.0408, head_tilt: -0.1892, l_shoulder_pitch: 0.9485, l_shoulder_roll: 0.5394, l_elbow: 1.1006, r_shoulder_pitch: 1.6091, r_shoulder_roll: -0.2976, r_elbow: 2.0113, l_hip_yaw: 0.0438,
    l_hip_roll: 0.0179, l_hip_pitch: 0.4496, l_knee: 0.6695, l_ankle_pitch: 0.2651, l_ankle_roll: -0.0288, r_hip_yaw: 0.0413, r_hip_roll: -0.0362, r_hip_pitch: 0.3489, r_knee: 0.696, r_ankle_pitch: 0.3923,
    r_ankle_roll: 0.0254}
- beat: 13.75
  pose: {head_pan: -0.0413, head_tilt: -0.1926, l_shoulder_pitch: 0.9598, l_shoulder_roll: 0.541, l_elbow: 1.0976, r_shoulder_pitch: 1.6094, r_shoulder_roll: -0.297, r_elbow: 2.0113, l_hip_yaw: 0.0415,
    l_hip_roll: 0.0208, l_hip_pitch: 0.4582, l_knee: 0.668, l_ankle_pitch: 0.2607, l_ankle_roll: -0.0299, r_hip_yaw: 0.0387, r_hip_roll: -0.0333, r_hip_pitch: 0.356, r_knee: 0.6931, r_ankle_pitch: 0.3881,
    r_ankle_roll: 0.0243}
- beat: 13.875
  pose: {head_pan: -0.0416, head_tilt: -0.1952, l_shoulder_pitch: 0.9674, l_shoulder_roll: 0.5427, l_elbow: 1.0956, r_shoulder_pitch: 1.6067, r_shoulder_roll: -0.2972, r_elbow: 2.01, l_hip_yaw: 0.0419,
    l_hip_roll: 0.0251, l_hip_pitch: 0.4649, l_knee: 0.6683, l_ankle_pitch: 0.2586, l_ankle_roll: -0.0314, r_hip_yaw: 0.0389, r_hip_roll: -0.029, r_hip_pitch: 0.3607, r_knee: 0.6895, r_ankle_pitch: 0.3839,
    r_ankle_roll: 0.0228}
- beat: 14
  pose: {head_pan: -0.0414, head_tilt: -0.1966, l_shoulder_pitch: 0.9687, l_shoulder_roll: 0.5428, l_elbow: 1.0948, r_shoulder_pitch: 1.6037, r_shoulder_roll: -0.2982, r_elbow: 2.0088, l_hip_yaw: 0.0454,
    l_hip_roll: 0.0289, l_hip_pitch: 0.4682, l_knee: 0.6698, l_ankle_pitch: 0.2587, l_ankle_roll: -0.0327, r_hip_yaw: 0.0423, r_hip_roll: -0.0252, r_hip_pitch: 0.363, r_knee: 0.6864, r_ankle_pitch: 0.3806,
    r_ankle_roll: 0.0215}
- beat: 14.125
  pose: {head_pan: -0.0412, head_tilt: -0.1968, l_shoulder_pitch: 0.9662, l_shoulder_roll: 0.543, l_elbow: 1.0924, r_shoulder_pitch: 1.6043, r_shoulder_roll: -0.3, r_elbow: 2.009, l_hip_yaw: 0.052, l_hip_roll: 0.0309,
    l_hip_pitch: 0.4682, l_knee: 0.6715, l_ankle_pitch: 0.2606, l_ankle_roll: -0.0333, r_hip_yaw: 0.0489, r_hip_roll: -0.0233, r_hip_pitch: 0.3634, r_knee: 0.6846, r_ankle_pitch: 0.3784, r_ankle_roll: 0.021}
- beat: 14.25
  pose: {head_pan: -0.0417, head_tilt: -0.196, l_shoulder_pitch: 0.9633, l_shoulder_roll: 0.5457, l_elbow: 1.0874, r_shoulder_pitch: 1.6082, r_shoulder_roll: -0.3012, r_elbow: 2.0094, l_hip_yaw: 0.0619,
    l_hip_roll: 0.0309, l_hip_pitch: 0.4651, l_knee: 0.673, l_ankle_pitch: 0.2639, l_ankle_roll: -0.0333, r_hip_yaw: 0.0589, r_hip_roll: -0.0235, r_hip_pitch: 0.3629, r_knee: 0.6842, r_ankle_pitch: 0.3772,
    r_ankle_roll: 0.0213}
- beat: 14.375
  pose: {head_pan: -0.0433, head_tilt: -0.1951, l_shoulder_pitch: 0.9608, l_shoulder_roll: 0.552, l_elbow: 1.0826, r_shoulder_pitch: 1.6119, r_shoulder_roll: -0.3008, r_elbow: 2.0093, l_hip_yaw: 0.0751,
    l_hip_roll: 0.029, l_hip_pitch: 0.4595, l_knee: 0.674, l_ankle_pitch: 0.268, l_ankle_roll: -0.0326, r_hip_yaw: 0.0722, r_hip_roll: -0.0258, r_hip_pitch: 0.3621, r_knee: 0.6851, r_ankle_pitch: 0.3766,
    r_ankle_roll: 0.0223}
- beat: 14.5
  pose: {head_pan: -0.0456, head_tilt: -0.1947, l_shoulder_pitch: 0.9586, l_shoulder_roll: 0.5612, l_elbow: 1.0807, r_shoulder_pitch: 1.6127, r_shoulder_roll: -0.2994, r_elbow: 2.0086, l_hip_yaw: 0.0902,
    l_hip_roll: 0.0257, l_hip_pitch: 0.4533, l_knee: 0.6743, l_ankle_pitch: 0.2721, l_ankle_roll: -0.0315, r_hip_yaw: 0.0874, r_hip_roll: -0.0295, r_hip_pitch: 0.362, r_knee: 0.6868, r_ankle_pitch: 0.3759,
    r_ankle_roll: 0.0238}
- beat: 14.625
  pose: {head_pan: -0.0479, head_tilt: -0.1951, l_shoulder_pitch: 0.958, l_shoulder_roll: 0.5709, l_elbow: 1.0813, r_shoulder_pitch: 1.6086, r_shoulder_roll: -0.2982, r_elbow: 2.0082, l_hip_yaw: 0.1054,
    l_hip_roll: 0.0223, l_hip_pitch: 0.4487, l_knee: 0.6738, l_ankle_pitch: 0.2751, l_ankle_roll: -0.0304, r_hip_yaw: 0.1026, r_hip_roll: -0.0335, r_hip_pitch: 0.3638, r_knee: 0.6882, r_ankle_pitch: 0.3745,
    r_ankle_roll: 0.0255}
- beat: 14.75
  pose: {head_pan: -0.0499, head_tilt: -0.1963, l_shoulder_pitch: 0.9583, l_shoulder_roll: 0.5782, l_elbow: 1.083, r_shoulder_pitch: 1.6009, r_shoulder_roll: -0.299, r_elbow: 2.009, l_hip_yaw: 0.1185, l_hip_roll: 0.0193,
    l_hip_pitch: 0.4466, l_knee: 0.6728, l_ankle_pitch: 0.2767, l_ankle_roll: -0.0293, r_hip_yaw: 0.1157, r_hip_roll: -0.037, r_hip_pitch: 0.3674, r_knee: 0.689, r_ankle_pitch: 0.3722, r_ankle_roll: 0.027}
- beat: 14.875
  pose: {head_pan: -0.0505, head_tilt: -0.1974, l_shoulder_pitch: 0.9575, l_shoulder_roll: 0.5817, l_elbow: 1.085, r_shoulder_pitch: 1.5973, r_shoulder_roll: -0.3023, r_elbow: 2.011, l_hip_yaw: 0.1276,
    l_hip_roll: 0.0147, l_hip_pitch: 0.4464, l_knee: 0.6702, l_ankle_pitch: 0.2761, l_ankle_roll: -0.0277, r_hip_yaw: 0.1246, r_hip_roll: -0.0419, r_hip_pitch: 0.3725, r_knee: 0.6905, r_ankle_pitch: 0.3703,
    r_ankle_roll: 0.029}
- beat: 15
  pose: {head_pan: -0.0499, head_tilt: -0.1976, l_shoulder_pitch: 0.9553, l_shoulder_roll: 0.5851, l_elbow: 1.0871, r_shoulder_pitch: 1.6007, r_shoulder_roll: -0.305, r_elbow: 2.0124, l_hip_yaw: 0.1337,
    l_hip_roll: 0.0083, l_hip_pitch: 0.4473, l_knee: 0.6659, l_ankle_pitch: 0.2737, l_ankle_roll: -0.0254, r_hip_yaw: 0.1306, r_hip_roll: -0.0487, r_hip_pitch: 0.379, r_knee: 0.6928, r_ankle_pitch: 0.3689,
    r_ankle_roll: 0.0316}
- beat: 15.125
  pose: {head_pan: -0.0493, head_tilt: -0.198, l_shoulder_pitch: 0.9539, l_shoulder_roll: 0.593, l_elbow: 1.0884, r_shoulder_pitch: 1.6047, r_shoulder_roll: -0.3038, r_elbow: 2.0116, l_hip_yaw: 0.1383,
    l_hip_roll: 0.0033, l_hip_pitch: 0.4504, l_knee: 0.6619, l_ankle_pitch: 0.2705, l_ankle_roll: -0.0238, r_hip_yaw: 0.1349, r_hip_roll: -0.0538, r_hip_pitch: 0.3865, r_knee: 0.694, r_ankle_pitch: 0.3666,
    r_ankle_roll: 0.0334}
- beat: 15.25
  pose: {head_pan: -0.0493, head_tilt: -0.1997, l_shoulder_pitch: 0.9552, l_shoulder_roll: 0.6017, l_elbow: 1.0867, r_shoulder_pitch: 1.6048, r_shoulder_roll: -0.3014, r_elbow: 2.009, l_hip_yaw: 0.1411,
    l_hip_roll: 0.002, l_hip_pitch: 0.4543, l_knee: 0.6599, l_ankle_pitch: 0.2682, l_ankle_roll: -0.0235, r_hip_yaw: 0.1375, r_hip_roll: -0.0553, r_hip_pitch: 0.3922, r_knee: 0.6933, r_ankle_pitch: 0.3639,
    r_ankle_roll: 0.0339}
- beat: 15.375
  pose: {head_pan: -0.0494, head_tilt: -0.2026, l_shoulder_pitch: 0.9578, l_shoulder_roll: 0.6037, l_elbow: 1.0811, r_shoulder_pitch: 1.6044, r_shoulder_roll: -0.3029, r_elbow: 2.0059, l_hip_yaw: 0.1387,
    l_hip_roll: 0.0043, l_hip_pitch: 0.4556, l_knee: 0.6609, l_ankle_pitch: 0.2681, l_ankle_roll: -0.0244, r_hip_yaw: 0.1351, r_hip_roll: -0.0529, r_hip_pitch: 0.3914, r_knee: 0.6921, r_ankle_pitch: 0.3636,
    r_ankle_roll: 0.0329}
- beat: 15.5
  pose: {head_pan: -0.0489, head_tilt: -0.2048, l_shoulder_pitch: 0.957, l_shoulder_roll: 0.6006, l_elbow: 1.0772, r_shoulder_pitch: 1.6056, r_shoulder_roll: -0.307, r_elbow: 2.0032, l_hip_yaw: 0.1306,
    l_hip_roll: 0.0079, l_hip_pitch: 0.4528, l_knee: 0.6637, l_ankle_pitch: 0.27, l_ankle_roll: -0.0255, r_hip_yaw: 0.1273, r_hip_roll: -0.0489, r_hip_pitch: 0.3842, r_knee: 0.6919, r_ankle_pitch: 0.3669,
    r_ankle_roll: 0.0313}
- beat: 15.625
  pose: {head_pan: -0.0479, head_tilt: -0.2049, l_shoulder_pitch: 0.9517, l_shoulder_roll: 0.5978, l_elbow: 1.0771, r_shoulder_pitch: 1.6057, r_shoulder_roll: -0.3099, r_elbow: 2.0019, l_hip_yaw: 0.1179,
    l_hip_roll: 0.0123, l_hip_pitch: 0.4468, l_knee: 0.668, l_ankle_pitch: 0.2735, l_ankle_roll: -0.0271, r_hip_yaw: 0.115, r_hip_roll: -0.044, r_hip_pitch: 0.3717, r_knee: 0.6926, r_ankle_pitch: 0.3733,
    r_ankle_roll: 0.0293}
- beat: 15.75
  pose: {head_pan: -0.0469, head_tilt: -0.2034, l_shoulder_pitch: 0.9459, l_shoulder_roll: 0.5973, l_elbow: 1.0764, r_shoulder_pitch: 1.6022, r_shoulder_roll: -0.3102, r_elbow: 2.0029, l_hip_yaw: 0.1026,
    l_hip_roll: 0.0174, l_hip_pitch: 0.4401, l_knee: 0.673, l_ankle_pitch: 0.2775, l_ankle_roll: -0.0289, r_hip_yaw: 0.1001, r_hip_roll: -0.0383, r_hip_pitch: 0.3573, r_knee: 0.6933, r_ankle_pitch: 0.3806,
    r_ankle_roll: 0.0268}
- beat: 15.875
  pose: {head_pan: -0.0459, head_tilt: -0.2011, l_shoulder_pitch: 0.9427, l_shoulder_roll: 0.5982, l_elbow: 1.0716, r_shoulder_pitch: 1.5966, r_shoulder_roll: -0.3092, r_elbow: 2.0061, l_hip_yaw: 0.0861,
    l_hip_roll: 0.0227, l_hip_pitch: 0.4345, l_knee: 0.678, l_ankle_pitch: 0.281, l_ankle_roll: -0.0309, r_hip_yaw: 0.0841, r_hip_roll: -0.0326, r_hip_pitch: 0.3433, r_knee: 0.6935, r_ankle_pitch: 0.3876,
    r_ankle_roll: 0.0243}
- beat: 16
  pose: {head_pan: -0.0452, head_tilt: -0.1992, l_shoulder_pitch: 0.9418, l_shoulder_roll: 0.5992, l_elbow: 1.0655, r_shoulder_pitch: 1.5923, r_shoulder_roll: -0.3082, r_elbow: 2.0096, l_hip_yaw: 0.0722,
    l_hip_roll: 0.0269, l_hip_pitch: 0.4307, l_knee: 0.6819, l_ankle_pitch: 0.2833, l_ankle_roll: -0.0326, r_hip_yaw: 0.0705, r_hip_roll: -0.028, r_hip_pitch: 0.3325, r_knee: 0.6934, r_ankle_pitch: 0.393,
    r_ankle_roll: 0.0223}
