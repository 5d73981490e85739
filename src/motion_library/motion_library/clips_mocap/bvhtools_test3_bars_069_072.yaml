# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_069_072
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 69-72, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0169, head_tilt: -0.2522, l_shoulder_pitch: 0.5145, l_shoulder_roll: 0.2357, l_elbow: 1.9062, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.2212, r_elbow: 0.3189, l_hip_yaw: 0.0272,
    l_hip_roll: 0.0144, l_hip_pitch: 0.0347, l_knee: 0.6449, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0457, r_hip_yaw: 0.0353, r_hip_roll: -0.1143, r_hip_pitch: 0.4398, r_knee: 0.8034, r_ankle_pitch: 0.3009,
    r_ankle_roll: 0.0831}
- beat: 0.125
  pose: {head_pan: 0.0177, head_tilt: -0.2542, l_shoulder_pitch: 0.5192, l_shoulder_roll: 0.2449, l_elbow: 1.9288, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.2226, r_elbow: 0.3296, l_hip_yaw: 0.0308,
    l_hip_roll: 0.0151, l_hip_pitch: 0.0358, l_knee: 0.6445, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0461, r_hip_yaw: 0.0387, r_hip_roll: -0.1135, r_hip_pitch: 0.442, r_knee: 0.8027, r_ankle_pitch: 0.2995,
    r_ankle_roll: 0.0828}
- beat: 0.25
  pose: {head_pan: 0.0187, head_tilt: -0.2569, l_shoulder_pitch: 0.5253, l_shoulder_roll: 0.2578, l_elbow: 1.9605, r_shoulder_pitch: -0.0467, r_shoulder_roll: -0.2258, r_elbow: 0.3494, l_hip_yaw: 0.0365,
    l_hip_roll: 0.0168, l_hip_pitch: 0.0377, l_knee: 0.6441, l_ankle_pitch: 0.5481, l_ankle_roll: -0.0467, r_hip_yaw: 0.0441, r_hip_roll: -0.1119, r_hip_pitch: 0.4454, r_knee: 0.801, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0822}
- beat: 0.375
  pose: {head_pan: 0.0199, head_tilt: -0.2609, l_shoulder_pitch: 0.5288, l_shoulder_roll: 0.2721, l_elbow: 1.9917, r_shoulder_pitch: -0.0715, r_shoulder_roll: -0.23, r_elbow: 0.3731, l_hip_yaw: 0.0443,
    l_hip_roll: 0.0205, l_hip_pitch: 0.0399, l_knee: 0.6441, l_ankle_pitch: 0.5489, l_ankle_roll: -0.048, r_hip_yaw: 0.0515, r_hip_roll: -0.1083, r_hip_pitch: 0.449, r_knee: 0.7982, r_ankle_pitch: 0.2936,
    r_ankle_roll: 0.081}
- beat: 0.5
  pose: {head_pan: 0.0217, head_tilt: -0.2653, l_shoulder_pitch: 0.5203, l_shoulder_roll: 0.2886, l_elbow: 2.0008, r_shoulder_pitch: -0.0849, r_shoulder_roll: -0.2284, r_elbow: 0.3655, l_hip_yaw: 0.0516,
    l_hip_roll: 0.0258, l_hip_pitch: 0.0411, l_knee: 0.6447, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0501, r_hip_yaw: 0.0585, r_hip_roll: -0.103, r_hip_pitch: 0.4512, r_knee: 0.7953, r_ankle_pitch: 0.2906,
    r_ankle_roll: 0.0789}
- beat: 0.625
  pose: {head_pan: 0.0243, head_tilt: -0.2649, l_shoulder_pitch: 0.5092, l_shoulder_roll: 0.3006, l_elbow: 1.9982, r_shoulder_pitch: -0.0834, r_shoulder_roll: -0.2219, r_elbow: 0.3403, l_hip_yaw: 0.0577,
    l_hip_roll: 0.0303, l_hip_pitch: 0.0432, l_knee: 0.6454, l_ankle_pitch: 0.5511, l_ankle_roll: -0.052, r_hip_yaw: 0.0643, r_hip_roll: -0.0986, r_hip_pitch: 0.4537, r_knee: 0.7923, r_ankle_pitch: 0.2873,
    r_ankle_roll: 0.0772}
- beat: 0.75
  pose: {head_pan: 0.0258, head_tilt: -0.2635, l_shoulder_pitch: 0.5043, l_shoulder_roll: 0.3031, l_elbow: 1.995, r_shoulder_pitch: -0.079, r_shoulder_roll: -0.2179, r_elbow: 0.3279, l_hip_yaw: 0.0609,
    l_hip_roll: 0.0328, l_hip_pitch: 0.044, l_knee: 0.6459, l_ankle_pitch: 0.5517, l_ankle_roll: -0.053, r_hip_yaw: 0.0674, r_hip_roll: -0.0962, r_hip_pitch: 0.4546, r_knee: 0.7906, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0762}
- beat: 0.875
  pose: {head_pan: 0.0261, head_tilt: -0.2628, l_shoulder_pitch: 0.5029, l_shoulder_roll: 0.3029, l_elbow: 1.9934, r_shoulder_pitch: -0.0763, r_shoulder_roll: -0.2169, r_elbow: 0.3235, l_hip_yaw: 0.0617,
    l_hip_roll: 0.0339, l_hip_pitch: 0.0441, l_knee: 0.6463, l_ankle_pitch: 0.552, l_ankle_roll: -0.0534, r_hip_yaw: 0.0682, r_hip_roll: -0.0951, r_hip_pitch: 0.4546, r_knee: 0.79, r_ankle_pitch: 0.285,
    r_ankle_roll: 0.0758}
- beat: 1
  pose: {head_pan: 0.0262, head_tilt: -0.2625, l_shoulder_pitch: 0.5025, l_shoulder_roll: 0.3025, l_elbow: 1.9928, r_shoulder_pitch: -0.0747, r_shoulder_roll: -0.2166, r_elbow: 0.3213, l_hip_yaw: 0.0617,
    l_hip_roll: 0.0345, l_hip_pitch: 0.0441, l_knee: 0.6465, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0535, r_hip_yaw: 0.0682, r_hip_roll: -0.0946, r_hip_pitch: 0.4544, r_knee: 0.7898, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0756}
- beat: 1.125
  pose: {head_pan: 0.0261, head_tilt: -0.2619, l_shoulder_pitch: 0.5026, l_shoulder_roll: 0.3022, l_elbow: 1.9929, r_shoulder_pitch: -0.0727, r_shoulder_roll: -0.2163, r_elbow: 0.3184, l_hip_yaw: 0.0613,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0443, l_knee: 0.6467, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0537, r_hip_yaw: 0.0678, r_hip_roll: -0.0941, r_hip_pitch: 0.4541, r_knee: 0.7894, r_ankle_pitch: 0.2848,
    r_ankle_roll: 0.0755}
- beat: 1.25
  pose: {head_pan: 0.0257, head_tilt: -0.2607, l_shoulder_pitch: 0.5033, l_shoulder_roll: 0.3022, l_elbow: 1.994, r_shoulder_pitch: -0.0685, r_shoulder_roll: -0.2157, r_elbow: 0.3129, l_hip_yaw: 0.0604,
    l_hip_roll: 0.0355, l_hip_pitch: 0.0447, l_knee: 0.6471, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0539, r_hip_yaw: 0.0669, r_hip_roll: -0.0935, r_hip_pitch: 0.4538, r_knee: 0.7889, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0752}
- beat: 1.375
  pose: {head_pan: 0.0249, head_tilt: -0.2579, l_shoulder_pitch: 0.505, l_shoulder_roll: 0.3043, l_elbow: 1.9992, r_shoulder_pitch: -0.06, r_shoulder_roll: -0.2145, r_elbow: 0.3054, l_hip_yaw: 0.0588, l_hip_roll: 0.0362,
    l_hip_pitch: 0.0457, l_knee: 0.6477, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0541, r_hip_yaw: 0.0653, r_hip_roll: -0.0927, r_hip_pitch: 0.4535, r_knee: 0.788, r_ankle_pitch: 0.2842, r_ankle_roll: 0.0749}
- beat: 1.5
  pose: {head_pan: 0.0241, head_tilt: -0.2541, l_shoulder_pitch: 0.5074, l_shoulder_roll: 0.3078, l_elbow: 2.007, r_shoulder_pitch: -0.0483, r_shoulder_roll: -0.2128, r_elbow: 0.3092, l_hip_yaw: 0.058,
    l_hip_roll: 0.0371, l_hip_pitch: 0.0464, l_knee: 0.6483, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0545, r_hip_yaw: 0.0645, r_hip_roll: -0.0917, r_hip_pitch: 0.4532, r_knee: 0.7871, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0745}
- beat: 1.625
  pose: {head_pan: 0.0234, head_tilt: -0.2512, l_shoulder_pitch: 0.5112, l_shoulder_roll: 0.3039, l_elbow: 2.0102, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.2107, r_elbow: 0.3251, l_hip_yaw: 0.0562,
    l_hip_roll: 0.0377, l_hip_pitch: 0.0462, l_knee: 0.6489, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0547, r_hip_yaw: 0.0628, r_hip_roll: -0.0911, r_hip_pitch: 0.4519, r_knee: 0.7868, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0743}
- beat: 1.75
  pose: {head_pan: 0.0226, head_tilt: -0.2496, l_shoulder_pitch: 0.5148, l_shoulder_roll: 0.2972, l_elbow: 2.0131, r_shoulder_pitch: -0.0454, r_shoulder_roll: -0.2095, r_elbow: 0.3393, l_hip_yaw: 0.0534,
    l_hip_roll: 0.0373, l_hip_pitch: 0.045, l_knee: 0.6491, l_ankle_pitch: 0.5519, l_ankle_roll: -0.0544, r_hip_yaw: 0.0601, r_hip_roll: -0.0915, r_hip_pitch: 0.4501, r_knee: 0.7877, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0745}
- beat: 1.875
  pose: {head_pan: 0.0219, head_tilt: -0.2485, l_shoulder_pitch: 0.5184, l_shoulder_roll: 0.2932, l_elbow: 2.016, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.2084, r_elbow: 0.3462, l_hip_yaw: 0.0513,
    l_hip_roll: 0.0369, l_hip_pitch: 0.0442, l_knee: 0.6492, l_ankle_pitch: 0.552, l_ankle_roll: -0.0543, r_hip_yaw: 0.0581, r_hip_roll: -0.0918, r_hip_pitch: 0.4488, r_knee: 0.7883, r_ankle_pitch: 0.2863,
    r_ankle_roll: 0.0746}
- beat: 2
  pose: {head_pan: 0.0215, head_tilt: -0.2476, l_shoulder_pitch: 0.5213, l_shoulder_roll: 0.2912, l_elbow: 2.0179, r_shoulder_pitch: -0.0484, r_shoulder_roll: -0.2075, r_elbow: 0.3491, l_hip_yaw: 0.05,
    l_hip_roll: 0.0367, l_hip_pitch: 0.0439, l_knee: 0.6493, l_ankle_pitch: 0.552, l_ankle_roll: -0.0542, r_hip_yaw: 0.0569, r_hip_roll: -0.092, r_hip_pitch: 0.4481, r_knee: 0.7886, r_ankle_pitch: 0.2869,
    r_ankle_roll: 0.0747}
- beat: 2.125
  pose: {head_pan: 0.0209, head_tilt: -0.2466, l_shoulder_pitch: 0.5251, l_shoulder_roll: 0.2895, l_elbow: 2.019, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.2063, r_elbow: 0.3507, l_hip_yaw: 0.0488,
    l_hip_roll: 0.0368, l_hip_pitch: 0.0438, l_knee: 0.6494, l_ankle_pitch: 0.5519, l_ankle_roll: -0.0542, r_hip_yaw: 0.0558, r_hip_roll: -0.0919, r_hip_pitch: 0.4476, r_knee: 0.7886, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.0746}
- beat: 2.25
  pose: {head_pan: 0.0201, head_tilt: -0.2449, l_shoulder_pitch: 0.5323, l_shoulder_roll: 0.287, l_elbow: 2.0194, r_shoulder_pitch: -0.0486, r_shoulder_roll: -0.2041, r_elbow: 0.3524, l_hip_yaw: 0.047,
    l_hip_roll: 0.0372, l_hip_pitch: 0.0442, l_knee: 0.6498, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0543, r_hip_yaw: 0.0539, r_hip_roll: -0.0915, r_hip_pitch: 0.4469, r_knee: 0.7883, r_ankle_pitch: 0.2874,
    r_ankle_roll: 0.0745}
- beat: 2.375
  pose: {head_pan: 0.0192, head_tilt: -0.2426, l_shoulder_pitch: 0.5432, l_shoulder_roll: 0.2835, l_elbow: 2.0151, r_shoulder_pitch: -0.047, r_shoulder_roll: -0.2007, r_elbow: 0.3533, l_hip_yaw: 0.0445,
    l_hip_roll: 0.0382, l_hip_pitch: 0.0454, l_knee: 0.6506, l_ankle_pitch: 0.5515, l_ankle_roll: -0.0547, r_hip_yaw: 0.0514, r_hip_roll: -0.0903, r_hip_pitch: 0.4462, r_knee: 0.787, r_ankle_pitch: 0.2869,
    r_ankle_roll: 0.074}
- beat: 2.5
  pose: {head_pan: 0.0189, head_tilt: -0.2413, l_shoulder_pitch: 0.5514, l_shoulder_roll: 0.2813, l_elbow: 2.0069, r_shoulder_pitch: -0.0443, r_shoulder_roll: -0.1977, r_elbow: 0.3517, l_hip_yaw: 0.0425,
    l_hip_roll: 0.0396, l_hip_pitch: 0.0472, l_knee: 0.6515, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0552, r_hip_yaw: 0.0493, r_hip_roll: -0.0889, r_hip_pitch: 0.4461, r_knee: 0.7854, r_ankle_pitch: 0.286,
    r_ankle_roll: 0.0735}
- beat: 2.625
  pose: {head_pan: 0.0191, head_tilt: -0.2409, l_shoulder_pitch: 0.5564, l_shoulder_roll: 0.2808, l_elbow: 2.0031, r_shoulder_pitch: -0.0444, r_shoulder_roll: -0.1969, r_elbow: 0.3507, l_hip_yaw: 0.041,
    l_hip_roll: 0.0409, l_hip_pitch: 0.0486, l_knee: 0.6523, l_ankle_pitch: 0.551, l_ankle_roll: -0.0557, r_hip_yaw: 0.0478, r_hip_roll: -0.0875, r_hip_pitch: 0.4458, r_knee: 0.7839, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0729}
- beat: 2.75
  pose: {head_pan: 0.0192, head_tilt: -0.241, l_shoulder_pitch: 0.5589, l_shoulder_roll: 0.2795, l_elbow: 2.0, r_shoulder_pitch: -0.0469, r_shoulder_roll: -0.1981, r_elbow: 0.3519, l_hip_yaw: 0.0397, l_hip_roll: 0.0423,
    l_hip_pitch: 0.0495, l_knee: 0.653, l_ankle_pitch: 0.551, l_ankle_roll: -0.0561, r_hip_yaw: 0.0464, r_hip_roll: -0.0861, r_hip_pitch: 0.4453, r_knee: 0.7828, r_ankle_pitch: 0.2849, r_ankle_roll: 0.0725}
- beat: 2.875
  pose: {head_pan: 0.0192, head_tilt: -0.2409, l_shoulder_pitch: 0.5598, l_shoulder_roll: 0.2785, l_elbow: 1.9976, r_shoulder_pitch: -0.0488, r_shoulder_roll: -0.1991, r_elbow: 0.3526, l_hip_yaw: 0.0387,
    l_hip_roll: 0.0432, l_hip_pitch: 0.05, l_knee: 0.6534, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0563, r_hip_yaw: 0.0454, r_hip_roll: -0.0852, r_hip_pitch: 0.445, r_knee: 0.782, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0722}
- beat: 3
  pose: {head_pan: 0.0191, head_tilt: -0.2408, l_shoulder_pitch: 0.5602, l_shoulder_roll: 0.2781, l_elbow: 1.9962, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.1996, r_elbow: 0.3528, l_hip_yaw: 0.0381,
    l_hip_roll: 0.0437, l_hip_pitch: 0.0504, l_knee: 0.6537, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0565, r_hip_yaw: 0.0448, r_hip_roll: -0.0847, r_hip_pitch: 0.4448, r_knee: 0.7816, r_ankle_pitch: 0.2845,
    r_ankle_roll: 0.072}
- beat: 3.125
  pose: {head_pan: 0.019, head_tilt: -0.2405, l_shoulder_pitch: 0.5606, l_shoulder_roll: 0.278, l_elbow: 1.9953, r_shoulder_pitch: -0.0505, r_shoulder_roll: -0.2, r_elbow: 0.3527, l_hip_yaw: 0.0375, l_hip_roll: 0.0442,
    l_hip_pitch: 0.0509, l_knee: 0.654, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0567, r_hip_yaw: 0.0442, r_hip_roll: -0.0841, r_hip_pitch: 0.4446, r_knee: 0.7811, r_ankle_pitch: 0.2843, r_ankle_roll: 0.0718}
- beat: 3.25
  pose: {head_pan: 0.0189, head_tilt: -0.2399, l_shoulder_pitch: 0.5612, l_shoulder_roll: 0.2781, l_elbow: 1.9945, r_shoulder_pitch: -0.0516, r_shoulder_roll: -0.2006, r_elbow: 0.3521, l_hip_yaw: 0.0365,
    l_hip_roll: 0.045, l_hip_pitch: 0.0517, l_knee: 0.6544, l_ankle_pitch: 0.551, l_ankle_roll: -0.0569, r_hip_yaw: 0.0431, r_hip_roll: -0.0833, r_hip_pitch: 0.4444, r_knee: 0.7802, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0715}
- beat: 3.375
  pose: {head_pan: 0.0186, head_tilt: -0.2386, l_shoulder_pitch: 0.5622, l_shoulder_roll: 0.2787, l_elbow: 1.9947, r_shoulder_pitch: -0.0528, r_shoulder_roll: -0.2016, r_elbow: 0.3505, l_hip_yaw: 0.035,
    l_hip_roll: 0.0463, l_hip_pitch: 0.0529, l_knee: 0.655, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0573, r_hip_yaw: 0.0416, r_hip_roll: -0.082, r_hip_pitch: 0.4442, r_knee: 0.779, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0711}
- beat: 3.5
  pose: {head_pan: 0.0182, head_tilt: -0.2375, l_shoulder_pitch: 0.5628, l_shoulder_roll: 0.2784, l_elbow: 1.9958, r_shoulder_pitch: -0.0547, r_shoulder_roll: -0.2034, r_elbow: 0.348, l_hip_yaw: 0.0335,
    l_hip_roll: 0.0474, l_hip_pitch: 0.0536, l_knee: 0.6557, l_ankle_pitch: 0.551, l_ankle_roll: -0.0577, r_hip_yaw: 0.0401, r_hip_roll: -0.0808, r_hip_pitch: 0.4436, r_knee: 0.778, r_ankle_pitch: 0.2832,
    r_ankle_roll: 0.0707}
- beat: 3.625
  pose: {head_pan: 0.0179, head_tilt: -0.2375, l_shoulder_pitch: 0.5603, l_shoulder_roll: 0.2775, l_elbow: 1.9982, r_shoulder_pitch: -0.057, r_shoulder_roll: -0.2055, r_elbow: 0.3456, l_hip_yaw: 0.0323,
    l_hip_roll: 0.0481, l_hip_pitch: 0.0532, l_knee: 0.656, l_ankle_pitch: 0.5513, l_ankle_roll: -0.0578, r_hip_yaw: 0.0389, r_hip_roll: -0.0801, r_hip_pitch: 0.4425, r_knee: 0.7779, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0706}
- beat: 3.75
  pose: {head_pan: 0.0179, head_tilt: -0.2379, l_shoulder_pitch: 0.5551, l_shoulder_roll: 0.2784, l_elbow: 2.0017, r_shoulder_pitch: -0.0577, r_shoulder_roll: -0.2069, r_elbow: 0.343, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0483, l_hip_pitch: 0.0524, l_knee: 0.656, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0579, r_hip_yaw: 0.0385, r_hip_roll: -0.0799, r_hip_pitch: 0.4418, r_knee: 0.7782, r_ankle_pitch: 0.2843,
    r_ankle_roll: 0.0705}
- beat: 3.875
  pose: {head_pan: 0.018, head_tilt: -0.2381, l_shoulder_pitch: 0.5513, l_shoulder_roll: 0.2798, l_elbow: 2.0042, r_shoulder_pitch: -0.0574, r_shoulder_roll: -0.2074, r_elbow: 0.3409, l_hip_yaw: 0.032,
    l_hip_roll: 0.0485, l_hip_pitch: 0.052, l_knee: 0.656, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0579, r_hip_yaw: 0.0387, r_hip_roll: -0.0797, r_hip_pitch: 0.4415, r_knee: 0.7784, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0704}
- beat: 4
  pose: {head_pan: 0.0181, head_tilt: -0.2383, l_shoulder_pitch: 0.5493, l_shoulder_roll: 0.2808, l_elbow: 2.0057, r_shoulder_pitch: -0.057, r_shoulder_roll: -0.2075, r_elbow: 0.3396, l_hip_yaw: 0.0322,
    l_hip_roll: 0.0485, l_hip_pitch: 0.0517, l_knee: 0.656, l_ankle_pitch: 0.552, l_ankle_roll: -0.058, r_hip_yaw: 0.0389, r_hip_roll: -0.0797, r_hip_pitch: 0.4413, r_knee: 0.7785, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0704}
- beat: 4.125
  pose: {head_pan: 0.0182, head_tilt: -0.2384, l_shoulder_pitch: 0.5477, l_shoulder_roll: 0.2819, l_elbow: 2.0071, r_shoulder_pitch: -0.0566, r_shoulder_roll: -0.2077, r_elbow: 0.3384, l_hip_yaw: 0.0325,
    l_hip_roll: 0.0486, l_hip_pitch: 0.0514, l_knee: 0.656, l_ankle_pitch: 0.5521, l_ankle_roll: -0.058, r_hip_yaw: 0.0392, r_hip_roll: -0.0796, r_hip_pitch: 0.4412, r_knee: 0.7787, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0704}
- beat: 4.25
  pose: {head_pan: 0.0185, head_tilt: -0.2387, l_shoulder_pitch: 0.5456, l_shoulder_roll: 0.2838, l_elbow: 2.0093, r_shoulder_pitch: -0.0558, r_shoulder_roll: -0.2079, r_elbow: 0.3367, l_hip_yaw: 0.0331,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0508, l_knee: 0.6559, l_ankle_pitch: 0.5523, l_ankle_roll: -0.058, r_hip_yaw: 0.0399, r_hip_roll: -0.0795, r_hip_pitch: 0.4411, r_knee: 0.779, r_ankle_pitch: 0.285,
    r_ankle_roll: 0.0704}
- beat: 4.375
  pose: {head_pan: 0.0189, head_tilt: -0.239, l_shoulder_pitch: 0.5433, l_shoulder_roll: 0.287, l_elbow: 2.0123, r_shoulder_pitch: -0.0547, r_shoulder_roll: -0.2086, r_elbow: 0.3355, l_hip_yaw: 0.0342,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0498, l_knee: 0.6557, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0581, r_hip_yaw: 0.041, r_hip_roll: -0.0795, r_hip_pitch: 0.4409, r_knee: 0.7795, r_ankle_pitch: 0.2854,
    r_ankle_roll: 0.0703}
- beat: 4.5
  pose: {head_pan: 0.0194, head_tilt: -0.2392, l_shoulder_pitch: 0.5417, l_shoulder_roll: 0.2911, l_elbow: 2.0151, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.2095, r_elbow: 0.3367, l_hip_yaw: 0.0358,
    l_hip_roll: 0.0488, l_hip_pitch: 0.0489, l_knee: 0.6556, l_ankle_pitch: 0.5531, l_ankle_roll: -0.0581, r_hip_yaw: 0.0427, r_hip_roll: -0.0795, r_hip_pitch: 0.4408, r_knee: 0.78, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0703}
- beat: 4.625
  pose: {head_pan: 0.0196, head_tilt: -0.2392, l_shoulder_pitch: 0.5405, l_shoulder_roll: 0.2943, l_elbow: 2.0159, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.2099, r_elbow: 0.3386, l_hip_yaw: 0.0374,
    l_hip_roll: 0.0491, l_hip_pitch: 0.0483, l_knee: 0.6555, l_ankle_pitch: 0.5534, l_ankle_roll: -0.0583, r_hip_yaw: 0.0443, r_hip_roll: -0.0792, r_hip_pitch: 0.441, r_knee: 0.7802, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0702}
- beat: 4.75
  pose: {head_pan: 0.0196, head_tilt: -0.2397, l_shoulder_pitch: 0.5375, l_shoulder_roll: 0.2956, l_elbow: 2.0133, r_shoulder_pitch: -0.0506, r_shoulder_roll: -0.2099, r_elbow: 0.3387, l_hip_yaw: 0.0379,
    l_hip_roll: 0.0493, l_hip_pitch: 0.0476, l_knee: 0.6555, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0584, r_hip_yaw: 0.0448, r_hip_roll: -0.0791, r_hip_pitch: 0.4407, r_knee: 0.7805, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0701}
- beat: 4.875
  pose: {head_pan: 0.0196, head_tilt: -0.24, l_shoulder_pitch: 0.534, l_shoulder_roll: 0.2959, l_elbow: 2.0109, r_shoulder_pitch: -0.0499, r_shoulder_roll: -0.2102, r_elbow: 0.3379, l_hip_yaw: 0.0377, l_hip_roll: 0.0492,
    l_hip_pitch: 0.0471, l_knee: 0.6555, l_ankle_pitch: 0.5538, l_ankle_roll: -0.0584, r_hip_yaw: 0.0447, r_hip_roll: -0.0791, r_hip_pitch: 0.4403, r_knee: 0.7808, r_ankle_pitch: 0.2859, r_ankle_roll: 0.0702}
- beat: 5
  pose: {head_pan: 0.0196, head_tilt: -0.2402, l_shoulder_pitch: 0.5311, l_shoulder_roll: 0.296, l_elbow: 2.0095, r_shoulder_pitch: -0.0494, r_shoulder_roll: -0.2105, r_elbow: 0.3371, l_hip_yaw: 0.0375,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0468, l_knee: 0.6555, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0583, r_hip_yaw: 0.0446, r_hip_roll: -0.0791, r_hip_pitch: 0.44, r_knee: 0.781, r_ankle_pitch: 0.2862,
    r_ankle_roll: 0.0702}
- beat: 5.125
  pose: {head_pan: 0.0198, head_tilt: -0.2401, l_shoulder_pitch: 0.5266, l_shoulder_roll: 0.296, l_elbow: 2.006, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.2111, r_elbow: 0.3359, l_hip_yaw: 0.0372,
    l_hip_roll: 0.049, l_hip_pitch: 0.0465, l_knee: 0.6554, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0583, r_hip_yaw: 0.0443, r_hip_roll: -0.0793, r_hip_pitch: 0.4397, r_knee: 0.7813, r_ankle_pitch: 0.2864,
    r_ankle_roll: 0.0702}
- beat: 5.25
  pose: {head_pan: 0.0202, head_tilt: -0.2394, l_shoulder_pitch: 0.5155, l_shoulder_roll: 0.2952, l_elbow: 1.9925, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.2122, r_elbow: 0.333, l_hip_yaw: 0.0365,
    l_hip_roll: 0.0485, l_hip_pitch: 0.0461, l_knee: 0.6553, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0581, r_hip_yaw: 0.0436, r_hip_roll: -0.0798, r_hip_pitch: 0.4393, r_knee: 0.7817, r_ankle_pitch: 0.287,
    r_ankle_roll: 0.0704}
- beat: 5.375
  pose: {head_pan: 0.0215, head_tilt: -0.2358, l_shoulder_pitch: 0.4807, l_shoulder_roll: 0.2863, l_elbow: 1.9332, r_shoulder_pitch: -0.0459, r_shoulder_roll: -0.2137, r_elbow: 0.3259, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0461, l_knee: 0.6549, l_ankle_pitch: 0.5533, l_ankle_roll: -0.0575, r_hip_yaw: 0.041, r_hip_roll: -0.0815, r_hip_pitch: 0.4389, r_knee: 0.7825, r_ankle_pitch: 0.2879,
    r_ankle_roll: 0.071}
- beat: 5.5
  pose: {head_pan: 0.0235, head_tilt: -0.2251, l_shoulder_pitch: 0.3842, l_shoulder_roll: 0.246, l_elbow: 1.7689, r_shoulder_pitch: -0.0519, r_shoulder_roll: -0.2129, r_elbow: 0.321, l_hip_yaw: 0.0262,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0472, l_knee: 0.654, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0558, r_hip_yaw: 0.0333, r_hip_roll: -0.0855, r_hip_pitch: 0.4383, r_knee: 0.7839, r_ankle_pitch: 0.2903,
    r_ankle_roll: 0.0726}
- beat: 5.625
  pose: {head_pan: 0.0244, head_tilt: -0.2119, l_shoulder_pitch: 0.2631, l_shoulder_roll: 0.191, l_elbow: 1.5651, r_shoulder_pitch: -0.0708, r_shoulder_roll: -0.2089, r_elbow: 0.3318, l_hip_yaw: 0.0145,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0467, l_knee: 0.6525, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0538, r_hip_yaw: 0.0216, r_hip_roll: -0.0903, r_hip_pitch: 0.4355, r_knee: 0.7866, r_ankle_pitch: 0.2955,
    r_ankle_roll: 0.0745}
- beat: 5.75
  pose: {head_pan: 0.0235, head_tilt: -0.2038, l_shoulder_pitch: 0.1898, l_shoulder_roll: 0.1541, l_elbow: 1.3998, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.2036, r_elbow: 0.3424, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0344, l_hip_pitch: 0.0445, l_knee: 0.6515, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0524, r_hip_yaw: 0.0106, r_hip_roll: -0.0937, r_hip_pitch: 0.4311, r_knee: 0.7896, r_ankle_pitch: 0.3013,
    r_ankle_roll: 0.0759}
- beat: 5.875
  pose: {head_pan: 0.0225, head_tilt: -0.2, l_shoulder_pitch: 0.155, l_shoulder_roll: 0.1333, l_elbow: 1.2948, r_shoulder_pitch: -0.0966, r_shoulder_roll: -0.2002, r_elbow: 0.3445, l_hip_yaw: -0.0039, l_hip_roll: 0.0324,
    l_hip_pitch: 0.043, l_knee: 0.651, l_ankle_pitch: 0.55, l_ankle_roll: -0.0516, r_hip_yaw: 0.0035, r_hip_roll: -0.0957, r_hip_pitch: 0.4281, r_knee: 0.7914, r_ankle_pitch: 0.3051, r_ankle_roll: 0.0767}
- beat: 6
  pose: {head_pan: 0.0217, head_tilt: -0.1981, l_shoulder_pitch: 0.1371, l_shoulder_roll: 0.1213, l_elbow: 1.2326, r_shoulder_pitch: -0.1006, r_shoulder_roll: -0.1982, r_elbow: 0.3435, l_hip_yaw: -0.0081,
    l_hip_roll: 0.0313, l_hip_pitch: 0.0422, l_knee: 0.6507, l_ankle_pitch: 0.55, l_ankle_roll: -0.0511, r_hip_yaw: -0.0006, r_hip_roll: -0.0968, r_hip_pitch: 0.4264, r_knee: 0.7924, r_ankle_pitch: 0.3072,
    r_ankle_roll: 0.0772}
- beat: 6.125
  pose: {head_pan: 0.0208, head_tilt: -0.1964, l_shoulder_pitch: 0.121, l_shoulder_roll: 0.1104, l_elbow: 1.1704, r_shoulder_pitch: -0.1028, r_shoulder_roll: -0.1968, r_elbow: 0.3393, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0303, l_hip_pitch: 0.0417, l_knee: 0.6505, l_ankle_pitch: 0.5499, l_ankle_roll: -0.0506, r_hip_yaw: -0.0046, r_hip_roll: -0.0978, r_hip_pitch: 0.4248, r_knee: 0.7931, r_ankle_pitch: 0.3091,
    r_ankle_roll: 0.0777}
- beat: 6.25
  pose: {head_pan: 0.0191, head_tilt: -0.1939, l_shoulder_pitch: 0.096, l_shoulder_roll: 0.0946, l_elbow: 1.0655, r_shoulder_pitch: -0.1043, r_shoulder_roll: -0.1955, r_elbow: 0.3285, l_hip_yaw: -0.0193,
    l_hip_roll: 0.0288, l_hip_pitch: 0.0413, l_knee: 0.6502, l_ankle_pitch: 0.5497, l_ankle_roll: -0.0499, r_hip_yaw: -0.0117, r_hip_roll: -0.0994, r_hip_pitch: 0.4224, r_knee: 0.794, r_ankle_pitch: 0.3121,
    r_ankle_roll: 0.0785}
- beat: 6.375
  pose: {head_pan: 0.0163, head_tilt: -0.1905, l_shoulder_pitch: 0.0636, l_shoulder_roll: 0.0822, l_elbow: 0.9, r_shoulder_pitch: -0.1008, r_shoulder_roll: -0.1968, r_elbow: 0.3036, l_hip_yaw: -0.0318,
    l_hip_roll: 0.0268, l_hip_pitch: 0.0421, l_knee: 0.6499, l_ankle_pitch: 0.5488, l_ankle_roll: -0.049, r_hip_yaw: -0.0242, r_hip_roll: -0.1015, r_hip_pitch: 0.419, r_knee: 0.7946, r_ankle_pitch: 0.3164,
    r_ankle_roll: 0.0795}
- beat: 6.5
  pose: {head_pan: 0.0132, head_tilt: -0.1878, l_shoulder_pitch: 0.0291, l_shoulder_roll: 0.0981, l_elbow: 0.6918, r_shoulder_pitch: -0.0986, r_shoulder_roll: -0.2008, r_elbow: 0.2782, l_hip_yaw: -0.0511,
    l_hip_roll: 0.0248, l_hip_pitch: 0.0438, l_knee: 0.6494, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0486, r_hip_yaw: -0.0435, r_hip_roll: -0.1037, r_hip_pitch: 0.4143, r_knee: 0.7953, r_ankle_pitch: 0.3224,
    r_ankle_roll: 0.0801}
- beat: 6.625
  pose: {head_pan: 0.0109, head_tilt: -0.1861, l_shoulder_pitch: -0.013, l_shoulder_roll: 0.1346, l_elbow: 0.4882, r_shoulder_pitch: -0.1081, r_shoulder_roll: -0.2009, r_elbow: 0.273, l_hip_yaw: -0.0694,
    l_hip_roll: 0.0243, l_hip_pitch: 0.0445, l_knee: 0.6484, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0492, r_hip_yaw: -0.062, r_hip_roll: -0.1046, r_hip_pitch: 0.4094, r_knee: 0.7966, r_ankle_pitch: 0.3294,
    r_ankle_roll: 0.0799}
- beat: 6.75
  pose: {head_pan: 0.0099, head_tilt: -0.1836, l_shoulder_pitch: -0.048, l_shoulder_roll: 0.1633, l_elbow: 0.3549, r_shoulder_pitch: -0.1133, r_shoulder_roll: -0.2007, r_elbow: 0.273, l_hip_yaw: -0.0795,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0448, l_knee: 0.6473, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0497, r_hip_yaw: -0.0722, r_hip_roll: -0.1049, r_hip_pitch: 0.407, r_knee: 0.7976, r_ankle_pitch: 0.3339,
    r_ankle_roll: 0.0796}
- beat: 6.875
  pose: {head_pan: 0.0095, head_tilt: -0.1812, l_shoulder_pitch: -0.0681, l_shoulder_roll: 0.1782, l_elbow: 0.2967, r_shoulder_pitch: -0.1138, r_shoulder_roll: -0.2008, r_elbow: 0.2722, l_hip_yaw: -0.084,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0451, l_knee: 0.6466, l_ankle_pitch: 0.5458, l_ankle_roll: -0.05, r_hip_yaw: -0.0768, r_hip_roll: -0.1051, r_hip_pitch: 0.4062, r_knee: 0.798, r_ankle_pitch: 0.3359,
    r_ankle_roll: 0.0795}
- beat: 7
  pose: {head_pan: 0.0093, head_tilt: -0.1796, l_shoulder_pitch: -0.0788, l_shoulder_roll: 0.1858, l_elbow: 0.2716, r_shoulder_pitch: -0.1135, r_shoulder_roll: -0.2008, r_elbow: 0.2714, l_hip_yaw: -0.0862,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0454, l_knee: 0.6464, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0501, r_hip_yaw: -0.079, r_hip_roll: -0.1051, r_hip_pitch: 0.4059, r_knee: 0.7982, r_ankle_pitch: 0.3368,
    r_ankle_roll: 0.0794}
- beat: 7.125
  pose: {head_pan: 0.0091, head_tilt: -0.1779, l_shoulder_pitch: -0.0872, l_shoulder_roll: 0.1922, l_elbow: 0.2554, r_shoulder_pitch: -0.1124, r_shoulder_roll: -0.2002, r_elbow: 0.2697, l_hip_yaw: -0.0881,
    l_hip_roll: 0.0245, l_hip_pitch: 0.0456, l_knee: 0.6463, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0504, r_hip_yaw: -0.081, r_hip_roll: -0.1049, r_hip_pitch: 0.4054, r_knee: 0.7982, r_ankle_pitch: 0.3374,
    r_ankle_roll: 0.0792}
- beat: 7.25
  pose: {head_pan: 0.0086, head_tilt: -0.1751, l_shoulder_pitch: -0.098, l_shoulder_roll: 0.2015, l_elbow: 0.2355, r_shoulder_pitch: -0.1092, r_shoulder_roll: -0.1985, r_elbow: 0.2654, l_hip_yaw: -0.0911,
    l_hip_roll: 0.0253, l_hip_pitch: 0.046, l_knee: 0.6464, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0508, r_hip_yaw: -0.084, r_hip_roll: -0.1042, r_hip_pitch: 0.4046, r_knee: 0.7979, r_ankle_pitch: 0.3383,
    r_ankle_roll: 0.0788}
- beat: 7.375
  pose: {head_pan: 0.0078, head_tilt: -0.1704, l_shoulder_pitch: -0.106, l_shoulder_roll: 0.2117, l_elbow: 0.2211, r_shoulder_pitch: -0.1002, r_shoulder_roll: -0.1947, r_elbow: 0.2553, l_hip_yaw: -0.0954,
    l_hip_roll: 0.0273, l_hip_pitch: 0.0471, l_knee: 0.6473, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0518, r_hip_yaw: -0.0883, r_hip_roll: -0.1022, r_hip_pitch: 0.4031, r_knee: 0.7966, r_ankle_pitch: 0.3386,
    r_ankle_roll: 0.078}
- beat: 7.5
  pose: {head_pan: 0.0067, head_tilt: -0.1635, l_shoulder_pitch: -0.1059, l_shoulder_roll: 0.2138, l_elbow: 0.2287, r_shoulder_pitch: -0.0858, r_shoulder_roll: -0.1904, r_elbow: 0.2456, l_hip_yaw: -0.1001,
    l_hip_roll: 0.0302, l_hip_pitch: 0.0501, l_knee: 0.649, l_ankle_pitch: 0.545, l_ankle_roll: -0.0529, r_hip_yaw: -0.0931, r_hip_roll: -0.0994, r_hip_pitch: 0.4021, r_knee: 0.7936, r_ankle_pitch: 0.3373,
    r_ankle_roll: 0.077}
- beat: 7.625
  pose: {head_pan: 0.0068, head_tilt: -0.1579, l_shoulder_pitch: -0.1007, l_shoulder_roll: 0.2046, l_elbow: 0.2479, r_shoulder_pitch: -0.0708, r_shoulder_roll: -0.186, r_elbow: 0.2425, l_hip_yaw: -0.1037,
    l_hip_roll: 0.0327, l_hip_pitch: 0.0545, l_knee: 0.6507, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0536, r_hip_yaw: -0.0969, r_hip_roll: -0.097, r_hip_pitch: 0.4026, r_knee: 0.79, r_ankle_pitch: 0.3347,
    r_ankle_roll: 0.0763}
- beat: 7.75
  pose: {head_pan: 0.0075, head_tilt: -0.1554, l_shoulder_pitch: -0.0955, l_shoulder_roll: 0.1918, l_elbow: 0.2635, r_shoulder_pitch: -0.0565, r_shoulder_roll: -0.1812, r_elbow: 0.2431, l_hip_yaw: -0.1052,
    l_hip_roll: 0.0344, l_hip_pitch: 0.0579, l_knee: 0.6521, l_ankle_pitch: 0.5428, l_ankle_roll: -0.054, r_hip_yaw: -0.0986, r_hip_roll: -0.0953, r_hip_pitch: 0.4035, r_knee: 0.7872, r_ankle_pitch: 0.3322,
    r_ankle_roll: 0.0759}
- beat: 7.875
  pose: {head_pan: 0.0079, head_tilt: -0.1545, l_shoulder_pitch: -0.093, l_shoulder_roll: 0.1829, l_elbow: 0.2787, r_shoulder_pitch: -0.047, r_shoulder_roll: -0.1779, r_elbow: 0.2457, l_hip_yaw: -0.1055,
    l_hip_roll: 0.0355, l_hip_pitch: 0.0598, l_knee: 0.6529, l_ankle_pitch: 0.5424, l_ankle_roll: -0.0543, r_hip_yaw: -0.0989, r_hip_roll: -0.0942, r_hip_pitch: 0.4041, r_knee: 0.7855, r_ankle_pitch: 0.3306,
    r_ankle_roll: 0.0756}
- beat: 8
  pose: {head_pan: 0.0081, head_tilt: -0.1542, l_shoulder_pitch: -0.092, l_shoulder_roll: 0.1776, l_elbow: 0.2909, r_shoulder_pitch: -0.0416, r_shoulder_roll: -0.176, r_elbow: 0.2482, l_hip_yaw: -0.1054,
    l_hip_roll: 0.0361, l_hip_pitch: 0.0608, l_knee: 0.6534, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0544, r_hip_yaw: -0.0989, r_hip_roll: -0.0935, r_hip_pitch: 0.4044, r_knee: 0.7845, r_ankle_pitch: 0.3296,
    r_ankle_roll: 0.0754}
- beat: 8.125
  pose: {head_pan: 0.008, head_tilt: -0.154, l_shoulder_pitch: -0.0917, l_shoulder_roll: 0.1727, l_elbow: 0.3079, r_shoulder_pitch: -0.0368, r_shoulder_roll: -0.1745, r_elbow: 0.2517, l_hip_yaw: -0.105,
    l_hip_roll: 0.0369, l_hip_pitch: 0.0616, l_knee: 0.6539, l_ankle_pitch: 0.5421, l_ankle_roll: -0.0546, r_hip_yaw: -0.0985, r_hip_roll: -0.0928, r_hip_pitch: 0.4047, r_knee: 0.7836, r_ankle_pitch: 0.3286,
    r_ankle_roll: 0.0752}
- beat: 8.25
  pose: {head_pan: 0.0078, head_tilt: -0.154, l_shoulder_pitch: -0.0918, l_shoulder_roll: 0.1651, l_elbow: 0.3408, r_shoulder_pitch: -0.0298, r_shoulder_roll: -0.1723, r_elbow: 0.2586, l_hip_yaw: -0.1039,
    l_hip_roll: 0.0381, l_hip_pitch: 0.0627, l_knee: 0.6548, l_ankle_pitch: 0.542, l_ankle_roll: -0.0549, r_hip_yaw: -0.0974, r_hip_roll: -0.0915, r_hip_pitch: 0.4051, r_knee: 0.7823, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.0748}
- beat: 8.375
  pose: {head_pan: 0.0072, head_tilt: -0.1549, l_shoulder_pitch: -0.092, l_shoulder_roll: 0.1557, l_elbow: 0.3955, r_shoulder_pitch: -0.0222, r_shoulder_roll: -0.1696, r_elbow: 0.2706, l_hip_yaw: -0.101,
    l_hip_roll: 0.04, l_hip_pitch: 0.0633, l_knee: 0.6559, l_ankle_pitch: 0.5424, l_ankle_roll: -0.0554, r_hip_yaw: -0.0945, r_hip_roll: -0.0894, r_hip_pitch: 0.4054, r_knee: 0.7807, r_ankle_pitch: 0.3249,
    r_ankle_roll: 0.0742}
- beat: 8.5
  pose: {head_pan: 0.007, head_tilt: -0.1569, l_shoulder_pitch: -0.084, l_shoulder_roll: 0.1482, l_elbow: 0.4373, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.1653, r_elbow: 0.2835, l_hip_yaw: -0.0959,
    l_hip_roll: 0.0421, l_hip_pitch: 0.0627, l_knee: 0.657, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0561, r_hip_yaw: -0.0892, r_hip_roll: -0.0872, r_hip_pitch: 0.4058, r_knee: 0.7798, r_ankle_pitch: 0.3228,
    r_ankle_roll: 0.0733}
- beat: 8.625
  pose: {head_pan: 0.0067, head_tilt: -0.1569, l_shoulder_pitch: -0.0616, l_shoulder_roll: 0.1439, l_elbow: 0.4418, r_shoulder_pitch: -0.0132, r_shoulder_roll: -0.1596, r_elbow: 0.2949, l_hip_yaw: -0.0885,
    l_hip_roll: 0.0442, l_hip_pitch: 0.0622, l_knee: 0.6576, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0569, r_hip_yaw: -0.0819, r_hip_roll: -0.0848, r_hip_pitch: 0.4073, r_knee: 0.779, r_ankle_pitch: 0.3202,
    r_ankle_roll: 0.0723}
- beat: 8.75
  pose: {head_pan: 0.0059, head_tilt: -0.1559, l_shoulder_pitch: -0.0446, l_shoulder_roll: 0.1425, l_elbow: 0.4375, r_shoulder_pitch: -0.0147, r_shoulder_roll: -0.1548, r_elbow: 0.3066, l_hip_yaw: -0.082,
    l_hip_roll: 0.0464, l_hip_pitch: 0.0617, l_knee: 0.658, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0577, r_hip_yaw: -0.0754, r_hip_roll: -0.0825, r_hip_pitch: 0.4087, r_knee: 0.7782, r_ankle_pitch: 0.3181,
    r_ankle_roll: 0.0713}
- beat: 8.875
  pose: {head_pan: 0.0052, head_tilt: -0.1553, l_shoulder_pitch: -0.0386, l_shoulder_roll: 0.142, l_elbow: 0.4352, r_shoulder_pitch: -0.0174, r_shoulder_roll: -0.152, r_elbow: 0.3147, l_hip_yaw: -0.078,
    l_hip_roll: 0.0478, l_hip_pitch: 0.0612, l_knee: 0.6582, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0582, r_hip_yaw: -0.0714, r_hip_roll: -0.0809, r_hip_pitch: 0.4093, r_knee: 0.7779, r_ankle_pitch: 0.3171,
    r_ankle_roll: 0.0707}
- beat: 9
  pose: {head_pan: 0.0047, head_tilt: -0.155, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.1419, l_elbow: 0.4336, r_shoulder_pitch: -0.0196, r_shoulder_roll: -0.1504, r_elbow: 0.3196, l_hip_yaw: -0.0757,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0607, l_knee: 0.6582, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0586, r_hip_yaw: -0.069, r_hip_roll: -0.08, r_hip_pitch: 0.4097, r_knee: 0.7777, r_ankle_pitch: 0.3166,
    r_ankle_roll: 0.0703}
- beat: 9.125
  pose: {head_pan: 0.0043, head_tilt: -0.1548, l_shoulder_pitch: -0.0361, l_shoulder_roll: 0.1419, l_elbow: 0.4306, r_shoulder_pitch: -0.0223, r_shoulder_roll: -0.1491, r_elbow: 0.3244, l_hip_yaw: -0.0732,
    l_hip_roll: 0.0495, l_hip_pitch: 0.0601, l_knee: 0.6582, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0589, r_hip_yaw: -0.0665, r_hip_roll: -0.0791, r_hip_pitch: 0.41, r_knee: 0.7777, r_ankle_pitch: 0.3162,
    r_ankle_roll: 0.0699}
- beat: 9.25
  pose: {head_pan: 0.0037, head_tilt: -0.1547, l_shoulder_pitch: -0.0357, l_shoulder_roll: 0.1425, l_elbow: 0.4231, r_shoulder_pitch: -0.0279, r_shoulder_roll: -0.1473, r_elbow: 0.3328, l_hip_yaw: -0.0686,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0587, l_knee: 0.6581, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0593, r_hip_yaw: -0.0619, r_hip_roll: -0.0777, r_hip_pitch: 0.4104, r_knee: 0.7778, r_ankle_pitch: 0.3157,
    r_ankle_roll: 0.0693}
- beat: 9.375
  pose: {head_pan: 0.0029, head_tilt: -0.1554, l_shoulder_pitch: -0.0356, l_shoulder_roll: 0.1446, l_elbow: 0.4052, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1466, r_elbow: 0.3462, l_hip_yaw: -0.0605,
    l_hip_roll: 0.0527, l_hip_pitch: 0.0555, l_knee: 0.6577, l_ankle_pitch: 0.5498, l_ankle_roll: -0.06, r_hip_yaw: -0.0537, r_hip_roll: -0.0756, r_hip_pitch: 0.4109, r_knee: 0.7788, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.0685}
- beat: 9.5
  pose: {head_pan: 0.0025, head_tilt: -0.159, l_shoulder_pitch: -0.0374, l_shoulder_roll: 0.1482, l_elbow: 0.376, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.1498, r_elbow: 0.3562, l_hip_yaw: -0.0512,
    l_hip_roll: 0.0543, l_hip_pitch: 0.0498, l_knee: 0.6569, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0606, r_hip_yaw: -0.0442, r_hip_roll: -0.074, r_hip_pitch: 0.4102, r_knee: 0.7811, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0678}
- beat: 9.625
  pose: {head_pan: 0.0024, head_tilt: -0.163, l_shoulder_pitch: -0.0438, l_shoulder_roll: 0.1511, l_elbow: 0.3477, r_shoulder_pitch: -0.0675, r_shoulder_roll: -0.1537, r_elbow: 0.3497, l_hip_yaw: -0.0441,
    l_hip_roll: 0.0548, l_hip_pitch: 0.0448, l_knee: 0.6558, l_ankle_pitch: 0.5551, l_ankle_roll: -0.0608, r_hip_yaw: -0.0369, r_hip_roll: -0.0734, r_hip_pitch: 0.4096, r_knee: 0.7836, r_ankle_pitch: 0.318,
    r_ankle_roll: 0.0676}
- beat: 9.75
  pose: {head_pan: 0.0023, head_tilt: -0.1651, l_shoulder_pitch: -0.0532, l_shoulder_roll: 0.1532, l_elbow: 0.3303, r_shoulder_pitch: -0.0707, r_shoulder_roll: -0.1541, r_elbow: 0.3369, l_hip_yaw: -0.0389,
    l_hip_roll: 0.0557, l_hip_pitch: 0.0428, l_knee: 0.655, l_ankle_pitch: 0.5563, l_ankle_roll: -0.0611, r_hip_yaw: -0.0317, r_hip_roll: -0.0724, r_hip_pitch: 0.4104, r_knee: 0.7845, r_ankle_pitch: 0.3182,
    r_ankle_roll: 0.0672}
- beat: 9.875
  pose: {head_pan: 0.0019, head_tilt: -0.1664, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1549, l_elbow: 0.3216, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.1532, r_elbow: 0.3291, l_hip_yaw: -0.0357,
    l_hip_roll: 0.0569, l_hip_pitch: 0.0422, l_knee: 0.6548, l_ankle_pitch: 0.5571, l_ankle_roll: -0.0616, r_hip_yaw: -0.0286, r_hip_roll: -0.0712, r_hip_pitch: 0.411, r_knee: 0.7845, r_ankle_pitch: 0.3179,
    r_ankle_roll: 0.0667}
- beat: 10
  pose: {head_pan: 0.0016, head_tilt: -0.1673, l_shoulder_pitch: -0.0639, l_shoulder_roll: 0.1562, l_elbow: 0.3171, r_shoulder_pitch: -0.074, r_shoulder_roll: -0.1525, r_elbow: 0.3252, l_hip_yaw: -0.0339,
    l_hip_roll: 0.0578, l_hip_pitch: 0.0418, l_knee: 0.6547, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0619, r_hip_yaw: -0.0268, r_hip_roll: -0.0703, r_hip_pitch: 0.4113, r_knee: 0.7844, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0663}
- beat: 10.125
  pose: {head_pan: 0.0012, head_tilt: -0.1682, l_shoulder_pitch: -0.068, l_shoulder_roll: 0.1576, l_elbow: 0.314, r_shoulder_pitch: -0.0761, r_shoulder_roll: -0.1518, r_elbow: 0.3224, l_hip_yaw: -0.0321,
    l_hip_roll: 0.0587, l_hip_pitch: 0.0415, l_knee: 0.6546, l_ankle_pitch: 0.558, l_ankle_roll: -0.0623, r_hip_yaw: -0.025, r_hip_roll: -0.0694, r_hip_pitch: 0.4117, r_knee: 0.7842, r_ankle_pitch: 0.3174,
    r_ankle_roll: 0.066}
- beat: 10.25
  pose: {head_pan: 0.0007, head_tilt: -0.1697, l_shoulder_pitch: -0.0753, l_shoulder_roll: 0.1601, l_elbow: 0.311, r_shoulder_pitch: -0.0797, r_shoulder_roll: -0.1507, r_elbow: 0.3189, l_hip_yaw: -0.0288,
    l_hip_roll: 0.0602, l_hip_pitch: 0.041, l_knee: 0.6544, l_ankle_pitch: 0.5587, l_ankle_roll: -0.0629, r_hip_yaw: -0.0218, r_hip_roll: -0.0679, r_hip_pitch: 0.4123, r_knee: 0.7841, r_ankle_pitch: 0.317,
    r_ankle_roll: 0.0654}
- beat: 10.375
  pose: {head_pan: 0.0001, head_tilt: -0.171, l_shoulder_pitch: -0.0877, l_shoulder_roll: 0.1631, l_elbow: 0.3122, r_shoulder_pitch: -0.0842, r_shoulder_roll: -0.1502, r_elbow: 0.3154, l_hip_yaw: -0.0233,
    l_hip_roll: 0.0619, l_hip_pitch: 0.0402, l_knee: 0.6539, l_ankle_pitch: 0.5597, l_ankle_roll: -0.0635, r_hip_yaw: -0.0163, r_hip_roll: -0.0662, r_hip_pitch: 0.4138, r_knee: 0.784, r_ankle_pitch: 0.3162,
    r_ankle_roll: 0.0647}
- beat: 10.5
  pose: {head_pan: -0.0005, head_tilt: -0.1709, l_shoulder_pitch: -0.099, l_shoulder_roll: 0.1649, l_elbow: 0.3178, r_shoulder_pitch: -0.0846, r_shoulder_roll: -0.1513, r_elbow: 0.3108, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0635, l_hip_pitch: 0.0408, l_knee: 0.6537, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0641, r_hip_yaw: -0.0119, r_hip_roll: -0.0645, r_hip_pitch: 0.4157, r_knee: 0.7831, r_ankle_pitch: 0.3147,
    r_ankle_roll: 0.064}
- beat: 10.625
  pose: {head_pan: -0.0013, head_tilt: -0.1705, l_shoulder_pitch: -0.1028, l_shoulder_roll: 0.1665, l_elbow: 0.3258, r_shoulder_pitch: -0.0796, r_shoulder_roll: -0.1505, r_elbow: 0.3026, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0667, l_hip_pitch: 0.0438, l_knee: 0.6547, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0652, r_hip_yaw: -0.0102, r_hip_roll: -0.0613, r_hip_pitch: 0.4175, r_knee: 0.7801, r_ankle_pitch: 0.3119,
    r_ankle_roll: 0.0629}
- beat: 10.75
  pose: {head_pan: -0.0012, head_tilt: -0.1706, l_shoulder_pitch: -0.1019, l_shoulder_roll: 0.1669, l_elbow: 0.3334, r_shoulder_pitch: -0.0728, r_shoulder_roll: -0.1482, r_elbow: 0.2965, l_hip_yaw: -0.0141,
    l_hip_roll: 0.0694, l_hip_pitch: 0.0463, l_knee: 0.6556, l_ankle_pitch: 0.5601, l_ankle_roll: -0.0662, r_hip_yaw: -0.0078, r_hip_roll: -0.0585, r_hip_pitch: 0.4192, r_knee: 0.7775, r_ankle_pitch: 0.3092,
    r_ankle_roll: 0.0619}
- beat: 10.875
  pose: {head_pan: -0.0007, head_tilt: -0.1712, l_shoulder_pitch: -0.0988, l_shoulder_roll: 0.1664, l_elbow: 0.3371, r_shoulder_pitch: -0.069, r_shoulder_roll: -0.1475, r_elbow: 0.2962, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0707, l_hip_pitch: 0.0473, l_knee: 0.656, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0667, r_hip_yaw: -0.0055, r_hip_roll: -0.0573, r_hip_pitch: 0.4203, r_knee: 0.7763, r_ankle_pitch: 0.3076,
    r_ankle_roll: 0.0614}
- beat: 11
  pose: {head_pan: -0.0004, head_tilt: -0.1716, l_shoulder_pitch: -0.0958, l_shoulder_roll: 0.1657, l_elbow: 0.3388, r_shoulder_pitch: -0.0673, r_shoulder_roll: -0.1474, r_elbow: 0.2976, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0712, l_hip_pitch: 0.0478, l_knee: 0.6561, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0668, r_hip_yaw: -0.0041, r_hip_roll: -0.0568, r_hip_pitch: 0.421, r_knee: 0.7758, r_ankle_pitch: 0.3067,
    r_ankle_roll: 0.0612}
- beat: 11.125
  pose: {head_pan: -0.0002, head_tilt: -0.1721, l_shoulder_pitch: -0.0909, l_shoulder_roll: 0.1643, l_elbow: 0.34, r_shoulder_pitch: -0.0662, r_shoulder_roll: -0.1478, r_elbow: 0.3002, l_hip_yaw: -0.0087,
    l_hip_roll: 0.0715, l_hip_pitch: 0.0481, l_knee: 0.6563, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0669, r_hip_yaw: -0.0025, r_hip_roll: -0.0564, r_hip_pitch: 0.4216, r_knee: 0.7753, r_ankle_pitch: 0.3059,
    r_ankle_roll: 0.0611}
- beat: 11.25
  pose: {head_pan: 0.0, head_tilt: -0.1727, l_shoulder_pitch: -0.0793, l_shoulder_roll: 0.1607, l_elbow: 0.3419, r_shoulder_pitch: -0.0642, r_shoulder_roll: -0.1484, r_elbow: 0.3047, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0721, l_hip_pitch: 0.0488, l_knee: 0.6566, l_ankle_pitch: 0.5603, l_ankle_roll: -0.067, r_hip_yaw: 0.0004, r_hip_roll: -0.0559, r_hip_pitch: 0.4227, r_knee: 0.7745, r_ankle_pitch: 0.3043,
    r_ankle_roll: 0.061}
- beat: 11.375
  pose: {head_pan: -0.0, head_tilt: -0.1728, l_shoulder_pitch: -0.0498, l_shoulder_roll: 0.1505, l_elbow: 0.347, r_shoulder_pitch: -0.0589, r_shoulder_roll: -0.149, r_elbow: 0.3092, l_hip_yaw: 0.0002, l_hip_roll: 0.0732,
    l_hip_pitch: 0.0502, l_knee: 0.6575, l_ankle_pitch: 0.5603, l_ankle_roll: -0.0672, r_hip_yaw: 0.0062, r_hip_roll: -0.0547, r_hip_pitch: 0.425, r_knee: 0.7727, r_ankle_pitch: 0.3008, r_ankle_roll: 0.0608}
- beat: 11.5
  pose: {head_pan: -0.0004, head_tilt: -0.1722, l_shoulder_pitch: 0.0057, l_shoulder_roll: 0.1298, l_elbow: 0.392, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1491, r_elbow: 0.3092, l_hip_yaw: 0.01,
    l_hip_roll: 0.0754, l_hip_pitch: 0.0532, l_knee: 0.6597, l_ankle_pitch: 0.5603, l_ankle_roll: -0.0676, r_hip_yaw: 0.0159, r_hip_roll: -0.0525, r_hip_pitch: 0.4285, r_knee: 0.7688, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0605}
- beat: 11.625
  pose: {head_pan: -0.0002, head_tilt: -0.1739, l_shoulder_pitch: 0.0581, l_shoulder_roll: 0.1097, l_elbow: 0.5326, r_shoulder_pitch: -0.0425, r_shoulder_roll: -0.1494, r_elbow: 0.3121, l_hip_yaw: 0.0198,
    l_hip_roll: 0.077, l_hip_pitch: 0.056, l_knee: 0.6621, l_ankle_pitch: 0.5601, l_ankle_roll: -0.0676, r_hip_yaw: 0.0257, r_hip_roll: -0.051, r_hip_pitch: 0.4319, r_knee: 0.7651, r_ankle_pitch: 0.2873,
    r_ankle_roll: 0.0605}
- beat: 11.75
  pose: {head_pan: 0.0008, head_tilt: -0.1779, l_shoulder_pitch: 0.0896, l_shoulder_roll: 0.1037, l_elbow: 0.6891, r_shoulder_pitch: -0.0503, r_shoulder_roll: -0.1496, r_elbow: 0.3266, l_hip_yaw: 0.0258,
    l_hip_roll: 0.0771, l_hip_pitch: 0.0573, l_knee: 0.6632, l_ankle_pitch: 0.5598, l_ankle_roll: -0.0675, r_hip_yaw: 0.0317, r_hip_roll: -0.0509, r_hip_pitch: 0.4341, r_knee: 0.7635, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0607}
- beat: 11.875
  pose: {head_pan: 0.0017, head_tilt: -0.1816, l_shoulder_pitch: 0.1083, l_shoulder_roll: 0.1039, l_elbow: 0.7935, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.1504, r_elbow: 0.3408, l_hip_yaw: 0.0286,
    l_hip_roll: 0.077, l_hip_pitch: 0.0582, l_knee: 0.6637, l_ankle_pitch: 0.5594, l_ankle_roll: -0.0674, r_hip_yaw: 0.0345, r_hip_roll: -0.0511, r_hip_pitch: 0.4353, r_knee: 0.7627, r_ankle_pitch: 0.2814,
    r_ankle_roll: 0.0608}
- beat: 12
  pose: {head_pan: 0.0022, head_tilt: -0.1841, l_shoulder_pitch: 0.1205, l_shoulder_roll: 0.1046, l_elbow: 0.8556, r_shoulder_pitch: -0.0602, r_shoulder_roll: -0.1513, r_elbow: 0.3495, l_hip_yaw: 0.0299,
    l_hip_roll: 0.0768, l_hip_pitch: 0.0589, l_knee: 0.6641, l_ankle_pitch: 0.5591, l_ankle_roll: -0.0673, r_hip_yaw: 0.0358, r_hip_roll: -0.0513, r_hip_pitch: 0.436, r_knee: 0.7622, r_ankle_pitch: 0.2802,
    r_ankle_roll: 0.0609}
- beat: 12.125
  pose: {head_pan: 0.0028, head_tilt: -0.1872, l_shoulder_pitch: 0.1376, l_shoulder_roll: 0.1051, l_elbow: 0.9178, r_shoulder_pitch: -0.062, r_shoulder_roll: -0.1528, r_elbow: 0.3558, l_hip_yaw: 0.0308,
    l_hip_roll: 0.0766, l_hip_pitch: 0.0597, l_knee: 0.6646, l_ankle_pitch: 0.5588, l_ankle_roll: -0.0672, r_hip_yaw: 0.0367, r_hip_roll: -0.0515, r_hip_pitch: 0.4367, r_knee: 0.7615, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0611}
- beat: 12.25
  pose: {head_pan: 0.0038, head_tilt: -0.1931, l_shoulder_pitch: 0.1749, l_shoulder_roll: 0.106, l_elbow: 1.0228, r_shoulder_pitch: -0.0635, r_shoulder_roll: -0.1557, r_elbow: 0.3625, l_hip_yaw: 0.0322,
    l_hip_roll: 0.0761, l_hip_pitch: 0.0613, l_knee: 0.6654, l_ankle_pitch: 0.558, l_ankle_roll: -0.0669, r_hip_yaw: 0.0381, r_hip_roll: -0.052, r_hip_pitch: 0.4377, r_knee: 0.7604, r_ankle_pitch: 0.2767,
    r_ankle_roll: 0.0614}
- beat: 12.375
  pose: {head_pan: 0.0057, head_tilt: -0.204, l_shoulder_pitch: 0.2621, l_shoulder_roll: 0.1109, l_elbow: 1.1882, r_shoulder_pitch: -0.0624, r_shoulder_roll: -0.1611, r_elbow: 0.363, l_hip_yaw: 0.0342,
    l_hip_roll: 0.0746, l_hip_pitch: 0.0637, l_knee: 0.6667, l_ankle_pitch: 0.5566, l_ankle_roll: -0.0662, r_hip_yaw: 0.0401, r_hip_roll: -0.0535, r_hip_pitch: 0.4395, r_knee: 0.7589, r_ankle_pitch: 0.2732,
    r_ankle_roll: 0.0621}
- beat: 12.5
  pose: {head_pan: 0.009, head_tilt: -0.2179, l_shoulder_pitch: 0.4128, l_shoulder_roll: 0.1291, l_elbow: 1.3965, r_shoulder_pitch: -0.0577, r_shoulder_roll: -0.1682, r_elbow: 0.3601, l_hip_yaw: 0.0373,
    l_hip_roll: 0.0713, l_hip_pitch: 0.0659, l_knee: 0.6673, l_ankle_pitch: 0.5546, l_ankle_roll: -0.065, r_hip_yaw: 0.0433, r_hip_roll: -0.0569, r_hip_pitch: 0.4422, r_knee: 0.7584, r_ankle_pitch: 0.2695,
    r_ankle_roll: 0.0633}
- beat: 12.625
  pose: {head_pan: 0.0113, head_tilt: -0.2285, l_shoulder_pitch: 0.5473, l_shoulder_roll: 0.1562, l_elbow: 1.6047, r_shoulder_pitch: -0.0402, r_shoulder_roll: -0.176, r_elbow: 0.3445, l_hip_yaw: 0.0403,
    l_hip_roll: 0.0681, l_hip_pitch: 0.0668, l_knee: 0.6669, l_ankle_pitch: 0.5532, l_ankle_roll: -0.064, r_hip_yaw: 0.0463, r_hip_roll: -0.06, r_hip_pitch: 0.4445, r_knee: 0.759, r_ankle_pitch: 0.2676,
    r_ankle_roll: 0.0643}
- beat: 12.75
  pose: {head_pan: 0.0127, head_tilt: -0.2326, l_shoulder_pitch: 0.607, l_shoulder_roll: 0.1914, l_elbow: 1.7657, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.1818, r_elbow: 0.3199, l_hip_yaw: 0.0412,
    l_hip_roll: 0.0659, l_hip_pitch: 0.0671, l_knee: 0.6658, l_ankle_pitch: 0.5523, l_ankle_roll: -0.0634, r_hip_yaw: 0.0471, r_hip_roll: -0.0622, r_hip_pitch: 0.4461, r_knee: 0.76, r_ankle_pitch: 0.2675,
    r_ankle_roll: 0.0649}
- beat: 12.875
  pose: {head_pan: 0.0135, head_tilt: -0.2329, l_shoulder_pitch: 0.6315, l_shoulder_roll: 0.2161, l_elbow: 1.8568, r_shoulder_pitch: -0.0045, r_shoulder_roll: -0.1845, r_elbow: 0.3063, l_hip_yaw: 0.0409,
    l_hip_roll: 0.0642, l_hip_pitch: 0.0675, l_knee: 0.6648, l_ankle_pitch: 0.5516, l_ankle_roll: -0.063, r_hip_yaw: 0.0467, r_hip_roll: -0.0639, r_hip_pitch: 0.4473, r_knee: 0.7608, r_ankle_pitch: 0.2678,
    r_ankle_roll: 0.0653}
- beat: 13
  pose: {head_pan: 0.0141, head_tilt: -0.2323, l_shoulder_pitch: 0.6453, l_shoulder_roll: 0.2295, l_elbow: 1.9041, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.1857, r_elbow: 0.3005, l_hip_yaw: 0.0405,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0679, l_knee: 0.6641, l_ankle_pitch: 0.551, l_ankle_roll: -0.0627, r_hip_yaw: 0.0463, r_hip_roll: -0.0651, r_hip_pitch: 0.4481, r_knee: 0.7613, r_ankle_pitch: 0.268,
    r_ankle_roll: 0.0656}
- beat: 13.125
  pose: {head_pan: 0.0146, head_tilt: -0.2311, l_shoulder_pitch: 0.6617, l_shoulder_roll: 0.2393, l_elbow: 1.9386, r_shoulder_pitch: 0.0052, r_shoulder_roll: -0.1865, r_elbow: 0.2975, l_hip_yaw: 0.0401,
    l_hip_roll: 0.0617, l_hip_pitch: 0.0684, l_knee: 0.6635, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0623, r_hip_yaw: 0.0458, r_hip_roll: -0.0664, r_hip_pitch: 0.4489, r_knee: 0.7617, r_ankle_pitch: 0.2681,
    r_ankle_roll: 0.066}
- beat: 13.25
  pose: {head_pan: 0.0157, head_tilt: -0.2287, l_shoulder_pitch: 0.6911, l_shoulder_roll: 0.2521, l_elbow: 1.9825, r_shoulder_pitch: 0.0102, r_shoulder_roll: -0.1874, r_elbow: 0.2947, l_hip_yaw: 0.0397,
    l_hip_roll: 0.0592, l_hip_pitch: 0.0693, l_knee: 0.6624, l_ankle_pitch: 0.5493, l_ankle_roll: -0.0615, r_hip_yaw: 0.0453, r_hip_roll: -0.0689, r_hip_pitch: 0.4506, r_knee: 0.7625, r_ankle_pitch: 0.2682,
    r_ankle_roll: 0.0667}
- beat: 13.375
  pose: {head_pan: 0.0176, head_tilt: -0.2251, l_shoulder_pitch: 0.7328, l_shoulder_roll: 0.2658, l_elbow: 2.0187, r_shoulder_pitch: 0.0177, r_shoulder_roll: -0.1887, r_elbow: 0.2918, l_hip_yaw: 0.04, l_hip_roll: 0.0548,
    l_hip_pitch: 0.0703, l_knee: 0.6605, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0601, r_hip_yaw: 0.0455, r_hip_roll: -0.0734, r_hip_pitch: 0.4532, r_knee: 0.7642, r_ankle_pitch: 0.2683, r_ankle_roll: 0.0682}
- beat: 13.5
  pose: {head_pan: 0.0183, head_tilt: -0.2233, l_shoulder_pitch: 0.7545, l_shoulder_roll: 0.2752, l_elbow: 2.0241, r_shoulder_pitch: 0.0255, r_shoulder_roll: -0.1924, r_elbow: 0.2852, l_hip_yaw: 0.0378,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0704, l_knee: 0.6586, l_ankle_pitch: 0.5458, l_ankle_roll: -0.0582, r_hip_yaw: 0.0432, r_hip_roll: -0.079, r_hip_pitch: 0.4547, r_knee: 0.7668, r_ankle_pitch: 0.2696,
    r_ankle_roll: 0.07}
- beat: 13.625
  pose: {head_pan: 0.0163, head_tilt: -0.2245, l_shoulder_pitch: 0.771, l_shoulder_roll: 0.2661, l_elbow: 2.009, r_shoulder_pitch: 0.0197, r_shoulder_roll: -0.1967, r_elbow: 0.2854, l_hip_yaw: 0.0289, l_hip_roll: 0.0451,
    l_hip_pitch: 0.0704, l_knee: 0.6579, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0566, r_hip_yaw: 0.0344, r_hip_roll: -0.0829, r_hip_pitch: 0.4527, r_knee: 0.7688, r_ankle_pitch: 0.2726, r_ankle_roll: 0.0715}
- beat: 13.75
  pose: {head_pan: 0.015, head_tilt: -0.2267, l_shoulder_pitch: 0.7847, l_shoulder_roll: 0.2571, l_elbow: 1.9974, r_shoulder_pitch: 0.011, r_shoulder_roll: -0.1983, r_elbow: 0.2877, l_hip_yaw: 0.0193, l_hip_roll: 0.0428,
    l_hip_pitch: 0.0704, l_knee: 0.6579, l_ankle_pitch: 0.5429, l_ankle_roll: -0.0557, r_hip_yaw: 0.025, r_hip_roll: -0.0852, r_hip_pitch: 0.4499, r_knee: 0.7701, r_ankle_pitch: 0.2756, r_ankle_roll: 0.0724}
- beat: 13.875
  pose: {head_pan: 0.0147, head_tilt: -0.2283, l_shoulder_pitch: 0.7894, l_shoulder_roll: 0.2552, l_elbow: 1.9919, r_shoulder_pitch: 0.0076, r_shoulder_roll: -0.1985, r_elbow: 0.2877, l_hip_yaw: 0.0142,
    l_hip_roll: 0.0418, l_hip_pitch: 0.0702, l_knee: 0.6579, l_ankle_pitch: 0.5424, l_ankle_roll: -0.0554, r_hip_yaw: 0.02, r_hip_roll: -0.0861, r_hip_pitch: 0.4482, r_knee: 0.7708, r_ankle_pitch: 0.2773,
    r_ankle_roll: 0.0727}
- beat: 14
  pose: {head_pan: 0.0148, head_tilt: -0.2293, l_shoulder_pitch: 0.7906, l_shoulder_roll: 0.2553, l_elbow: 1.9894, r_shoulder_pitch: 0.0066, r_shoulder_roll: -0.1984, r_elbow: 0.2871, l_hip_yaw: 0.0119,
    l_hip_roll: 0.0414, l_hip_pitch: 0.0698, l_knee: 0.658, l_ankle_pitch: 0.5423, l_ankle_roll: -0.0552, r_hip_yaw: 0.0178, r_hip_roll: -0.0865, r_hip_pitch: 0.4472, r_knee: 0.7713, r_ankle_pitch: 0.2781,
    r_ankle_roll: 0.0728}
- beat: 14.125
  pose: {head_pan: 0.0149, head_tilt: -0.2303, l_shoulder_pitch: 0.7903, l_shoulder_roll: 0.2562, l_elbow: 1.9882, r_shoulder_pitch: 0.0066, r_shoulder_roll: -0.1984, r_elbow: 0.2865, l_hip_yaw: 0.0106,
    l_hip_roll: 0.0413, l_hip_pitch: 0.0693, l_knee: 0.658, l_ankle_pitch: 0.5423, l_ankle_roll: -0.0552, r_hip_yaw: 0.0165, r_hip_roll: -0.0866, r_hip_pitch: 0.4464, r_knee: 0.7716, r_ankle_pitch: 0.2788,
    r_ankle_roll: 0.0728}
- beat: 14.25
  pose: {head_pan: 0.0152, head_tilt: -0.232, l_shoulder_pitch: 0.7887, l_shoulder_roll: 0.2578, l_elbow: 1.9875, r_shoulder_pitch: 0.007, r_shoulder_roll: -0.1985, r_elbow: 0.286, l_hip_yaw: 0.0091, l_hip_roll: 0.0414,
    l_hip_pitch: 0.0685, l_knee: 0.6582, l_ankle_pitch: 0.5426, l_ankle_roll: -0.0553, r_hip_yaw: 0.0152, r_hip_roll: -0.0865, r_hip_pitch: 0.4452, r_knee: 0.7721, r_ankle_pitch: 0.2797, r_ankle_roll: 0.0727}
- beat: 14.375
  pose: {head_pan: 0.0155, head_tilt: -0.2339, l_shoulder_pitch: 0.7859, l_shoulder_roll: 0.2599, l_elbow: 1.9904, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.1993, r_elbow: 0.2866, l_hip_yaw: 0.0074,
    l_hip_roll: 0.0417, l_hip_pitch: 0.0677, l_knee: 0.6585, l_ankle_pitch: 0.5428, l_ankle_roll: -0.0554, r_hip_yaw: 0.0135, r_hip_roll: -0.0861, r_hip_pitch: 0.4438, r_knee: 0.7724, r_ankle_pitch: 0.2805,
    r_ankle_roll: 0.0726}
- beat: 14.5
  pose: {head_pan: 0.0162, head_tilt: -0.234, l_shoulder_pitch: 0.7863, l_shoulder_roll: 0.2627, l_elbow: 1.9957, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.2011, r_elbow: 0.2882, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0412, l_hip_pitch: 0.0687, l_knee: 0.6585, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0552, r_hip_yaw: 0.0107, r_hip_roll: -0.0867, r_hip_pitch: 0.4436, r_knee: 0.7723, r_ankle_pitch: 0.2809,
    r_ankle_roll: 0.0728}
- beat: 14.625
  pose: {head_pan: 0.0173, head_tilt: -0.234, l_shoulder_pitch: 0.7864, l_shoulder_roll: 0.2643, l_elbow: 1.9937, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.2042, r_elbow: 0.2925, l_hip_yaw: 0.0013,
    l_hip_roll: 0.0402, l_hip_pitch: 0.0696, l_knee: 0.6583, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0549, r_hip_yaw: 0.0074, r_hip_roll: -0.0877, r_hip_pitch: 0.4435, r_knee: 0.7723, r_ankle_pitch: 0.2814,
    r_ankle_roll: 0.0731}
- beat: 14.75
  pose: {head_pan: 0.0183, head_tilt: -0.2341, l_shoulder_pitch: 0.7813, l_shoulder_roll: 0.2663, l_elbow: 1.986, r_shoulder_pitch: -0.0026, r_shoulder_roll: -0.2065, r_elbow: 0.2962, l_hip_yaw: -0.0018,
    l_hip_roll: 0.0396, l_hip_pitch: 0.0697, l_knee: 0.6583, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0546, r_hip_yaw: 0.0043, r_hip_roll: -0.0883, r_hip_pitch: 0.4426, r_knee: 0.7726, r_ankle_pitch: 0.2823,
    r_ankle_roll: 0.0733}
- beat: 14.875
  pose: {head_pan: 0.0191, head_tilt: -0.2342, l_shoulder_pitch: 0.7744, l_shoulder_roll: 0.2702, l_elbow: 1.9816, r_shoulder_pitch: -0.005, r_shoulder_roll: -0.2071, r_elbow: 0.2967, l_hip_yaw: -0.0031,
    l_hip_roll: 0.039, l_hip_pitch: 0.0693, l_knee: 0.6581, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0545, r_hip_yaw: 0.003, r_hip_roll: -0.0888, r_hip_pitch: 0.4421, r_knee: 0.7732, r_ankle_pitch: 0.2831,
    r_ankle_roll: 0.0735}
- beat: 15
  pose: {head_pan: 0.0197, head_tilt: -0.2342, l_shoulder_pitch: 0.7692, l_shoulder_roll: 0.2736, l_elbow: 1.98, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.2071, r_elbow: 0.2961, l_hip_yaw: -0.0035,
    l_hip_roll: 0.0386, l_hip_pitch: 0.0689, l_knee: 0.6579, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0544, r_hip_yaw: 0.0027, r_hip_roll: -0.0892, r_hip_pitch: 0.4419, r_knee: 0.7737, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0736}
- beat: 15.125
  pose: {head_pan: 0.0203, head_tilt: -0.2343, l_shoulder_pitch: 0.7633, l_shoulder_roll: 0.2778, l_elbow: 1.9799, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.2069, r_elbow: 0.2944, l_hip_yaw: -0.0034,
    l_hip_roll: 0.0382, l_hip_pitch: 0.0684, l_knee: 0.6576, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0543, r_hip_yaw: 0.0028, r_hip_roll: -0.0897, r_hip_pitch: 0.4419, r_knee: 0.7743, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0737}
- beat: 15.25
  pose: {head_pan: 0.0213, head_tilt: -0.2343, l_shoulder_pitch: 0.7542, l_shoulder_roll: 0.2854, l_elbow: 1.9805, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.2066, r_elbow: 0.2906, l_hip_yaw: -0.0028,
    l_hip_roll: 0.0373, l_hip_pitch: 0.0673, l_knee: 0.6569, l_ankle_pitch: 0.541, l_ankle_roll: -0.0541, r_hip_yaw: 0.0035, r_hip_roll: -0.0906, r_hip_pitch: 0.4419, r_knee: 0.7754, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0739}
- beat: 15.375
  pose: {head_pan: 0.0223, head_tilt: -0.234, l_shoulder_pitch: 0.7453, l_shoulder_roll: 0.2969, l_elbow: 1.9809, r_shoulder_pitch: -0.0034, r_shoulder_roll: -0.2065, r_elbow: 0.283, l_hip_yaw: -0.001,
    l_hip_roll: 0.0359, l_hip_pitch: 0.0659, l_knee: 0.656, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0538, r_hip_yaw: 0.0053, r_hip_roll: -0.092, r_hip_pitch: 0.4423, r_knee: 0.777, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0742}
- beat: 15.5
  pose: {head_pan: 0.0225, head_tilt: -0.2327, l_shoulder_pitch: 0.7448, l_shoulder_roll: 0.3077, l_elbow: 1.9755, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.2067, r_elbow: 0.2744, l_hip_yaw: 0.0018,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0651, l_knee: 0.6553, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0536, r_hip_yaw: 0.0081, r_hip_roll: -0.093, r_hip_pitch: 0.4434, r_knee: 0.778, r_ankle_pitch: 0.2854,
    r_ankle_roll: 0.0745}
- beat: 15.625
  pose: {head_pan: 0.0217, head_tilt: -0.2321, l_shoulder_pitch: 0.7494, l_shoulder_roll: 0.3141, l_elbow: 1.9688, r_shoulder_pitch: 0.0102, r_shoulder_roll: -0.2052, r_elbow: 0.2672, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0348, l_hip_pitch: 0.0649, l_knee: 0.655, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0537, r_hip_yaw: 0.0111, r_hip_roll: -0.0931, r_hip_pitch: 0.4445, r_knee: 0.7782, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0744}
- beat: 15.75
  pose: {head_pan: 0.0213, head_tilt: -0.2319, l_shoulder_pitch: 0.7567, l_shoulder_roll: 0.316, l_elbow: 1.9646, r_shoulder_pitch: 0.013, r_shoulder_roll: -0.203, r_elbow: 0.2636, l_hip_yaw: 0.0054, l_hip_roll: 0.0348,
    l_hip_pitch: 0.0654, l_knee: 0.655, l_ankle_pitch: 0.541, l_ankle_roll: -0.0538, r_hip_yaw: 0.0117, r_hip_roll: -0.0931, r_hip_pitch: 0.4452, r_knee: 0.778, r_ankle_pitch: 0.2841, r_ankle_roll: 0.0743}
- beat: 15.875
  pose: {head_pan: 0.0212, head_tilt: -0.2313, l_shoulder_pitch: 0.7607, l_shoulder_roll: 0.3155, l_elbow: 1.9636, r_shoulder_pitch: 0.0123, r_shoulder_roll: -0.2015, r_elbow: 0.2633, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0347, l_hip_pitch: 0.0665, l_knee: 0.655, l_ankle_pitch: 0.5405, l_ankle_roll: -0.0537, r_hip_yaw: 0.0103, r_hip_roll: -0.0933, r_hip_pitch: 0.4456, r_knee: 0.7775, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0743}
- beat: 16
  pose: {head_pan: 0.0212, head_tilt: -0.2307, l_shoulder_pitch: 0.7622, l_shoulder_roll: 0.3148, l_elbow: 1.9638, r_shoulder_pitch: 0.0111, r_shoulder_roll: -0.2006, r_elbow: 0.2637, l_hip_yaw: 0.0029,
    l_hip_roll: 0.0346, l_hip_pitch: 0.0674, l_knee: 0.655, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0537, r_hip_yaw: 0.009, r_hip_roll: -0.0934, r_hip_pitch: 0.4458, r_knee: 0.7771, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0743}
