# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_069_072
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 69-72
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0169, head_tilt: -0.2522, l_shoulder_pitch: 0.5145, l_shoulder_roll: 0.2357, l_elbow: 1.9062, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.2212, r_elbow: 0.3189, l_hip_yaw: 0.0272,
    l_hip_roll: 0.0144, l_hip_pitch: 0.0347, l_knee: 0.6449, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0457, r_hip_yaw: 0.0353, r_hip_roll: -0.1143, r_hip_pitch: 0.4398, r_knee: 0.8034, r_ankle_pitch: 0.3009,
    r_ankle_roll: 0.0831}
- beat: 0.125
  pose: {head_pan: 0.0184, head_tilt: -0.2562, l_shoulder_pitch: 0.5239, l_shoulder_roll: 0.2546, l_elbow: 1.9524, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.2247, r_elbow: 0.3433, l_hip_yaw: 0.0349,
    l_hip_roll: 0.0162, l_hip_pitch: 0.0371, l_knee: 0.6441, l_ankle_pitch: 0.548, l_ankle_roll: -0.0465, r_hip_yaw: 0.0425, r_hip_roll: -0.1125, r_hip_pitch: 0.4444, r_knee: 0.8016, r_ankle_pitch: 0.2978,
    r_ankle_roll: 0.0824}
- beat: 0.25
  pose: {head_pan: 0.0195, head_tilt: -0.2594, l_shoulder_pitch: 0.5282, l_shoulder_roll: 0.2672, l_elbow: 1.9821, r_shoulder_pitch: -0.063, r_shoulder_roll: -0.2287, r_elbow: 0.3658, l_hip_yaw: 0.0416,
    l_hip_roll: 0.019, l_hip_pitch: 0.0393, l_knee: 0.644, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0475, r_hip_yaw: 0.0488, r_hip_roll: -0.1098, r_hip_pitch: 0.4479, r_knee: 0.7992, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0815}
- beat: 0.375
  pose: {head_pan: 0.0204, head_tilt: -0.2628, l_shoulder_pitch: 0.5267, l_shoulder_roll: 0.2778, l_elbow: 1.9968, r_shoulder_pitch: -0.0779, r_shoulder_roll: -0.2301, r_elbow: 0.3737, l_hip_yaw: 0.047,
    l_hip_roll: 0.0224, l_hip_pitch: 0.0403, l_knee: 0.6443, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0488, r_hip_yaw: 0.0541, r_hip_roll: -0.1064, r_hip_pitch: 0.4498, r_knee: 0.7972, r_ankle_pitch: 0.2925,
    r_ankle_roll: 0.0803}
- beat: 0.5
  pose: {head_pan: 0.0217, head_tilt: -0.2653, l_shoulder_pitch: 0.5203, l_shoulder_roll: 0.2886, l_elbow: 2.0008, r_shoulder_pitch: -0.0849, r_shoulder_roll: -0.2284, r_elbow: 0.3655, l_hip_yaw: 0.0516,
    l_hip_roll: 0.0258, l_hip_pitch: 0.0411, l_knee: 0.6447, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0501, r_hip_yaw: 0.0585, r_hip_roll: -0.103, r_hip_pitch: 0.4512, r_knee: 0.7953, r_ankle_pitch: 0.2906,
    r_ankle_roll: 0.0789}
- beat: 0.625
  pose: {head_pan: 0.0234, head_tilt: -0.2655, l_shoulder_pitch: 0.5126, l_shoulder_roll: 0.2975, l_elbow: 1.9995, r_shoulder_pitch: -0.0849, r_shoulder_roll: -0.2243, r_elbow: 0.3488, l_hip_yaw: 0.0557,
    l_hip_roll: 0.0289, l_hip_pitch: 0.0424, l_knee: 0.6452, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0514, r_hip_yaw: 0.0624, r_hip_roll: -0.1, r_hip_pitch: 0.4528, r_knee: 0.7933, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0777}
- beat: 0.75
  pose: {head_pan: 0.025, head_tilt: -0.2643, l_shoulder_pitch: 0.507, l_shoulder_roll: 0.3021, l_elbow: 1.9969, r_shoulder_pitch: -0.0817, r_shoulder_roll: -0.2201, r_elbow: 0.3347, l_hip_yaw: 0.0591,
    l_hip_roll: 0.0314, l_hip_pitch: 0.0436, l_knee: 0.6456, l_ankle_pitch: 0.5513, l_ankle_roll: -0.0524, r_hip_yaw: 0.0656, r_hip_roll: -0.0976, r_hip_pitch: 0.4542, r_knee: 0.7915, r_ankle_pitch: 0.2865,
    r_ankle_roll: 0.0768}
- beat: 0.875
  pose: {head_pan: 0.0259, head_tilt: -0.2633, l_shoulder_pitch: 0.5038, l_shoulder_roll: 0.3031, l_elbow: 1.9944, r_shoulder_pitch: -0.0782, r_shoulder_roll: -0.2175, r_elbow: 0.3265, l_hip_yaw: 0.0612,
    l_hip_roll: 0.0332, l_hip_pitch: 0.044, l_knee: 0.646, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0531, r_hip_yaw: 0.0677, r_hip_roll: -0.0958, r_hip_pitch: 0.4547, r_knee: 0.7904, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0761}
- beat: 1
  pose: {head_pan: 0.0262, head_tilt: -0.2625, l_shoulder_pitch: 0.5025, l_shoulder_roll: 0.3025, l_elbow: 1.9928, r_shoulder_pitch: -0.0747, r_shoulder_roll: -0.2166, r_elbow: 0.3213, l_hip_yaw: 0.0617,
    l_hip_roll: 0.0345, l_hip_pitch: 0.0441, l_knee: 0.6465, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0535, r_hip_yaw: 0.0682, r_hip_roll: -0.0946, r_hip_pitch: 0.4544, r_knee: 0.7898, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0756}
- beat: 1.125
  pose: {head_pan: 0.0259, head_tilt: -0.2612, l_shoulder_pitch: 0.5029, l_shoulder_roll: 0.3021, l_elbow: 1.9934, r_shoulder_pitch: -0.07, r_shoulder_roll: -0.216, r_elbow: 0.3147, l_hip_yaw: 0.0607, l_hip_roll: 0.0353,
    l_hip_pitch: 0.0445, l_knee: 0.647, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0538, r_hip_yaw: 0.0672, r_hip_roll: -0.0937, r_hip_pitch: 0.4539, r_knee: 0.7891, r_ankle_pitch: 0.2847, r_ankle_roll: 0.0753}
- beat: 1.25
  pose: {head_pan: 0.0252, head_tilt: -0.2591, l_shoulder_pitch: 0.5043, l_shoulder_roll: 0.3032, l_elbow: 1.9969, r_shoulder_pitch: -0.0634, r_shoulder_roll: -0.215, r_elbow: 0.3078, l_hip_yaw: 0.0594,
    l_hip_roll: 0.036, l_hip_pitch: 0.0453, l_knee: 0.6475, l_ankle_pitch: 0.5519, l_ankle_roll: -0.054, r_hip_yaw: 0.0659, r_hip_roll: -0.093, r_hip_pitch: 0.4536, r_knee: 0.7883, r_ankle_pitch: 0.2844,
    r_ankle_roll: 0.075}
- beat: 1.375
  pose: {head_pan: 0.0246, head_tilt: -0.2566, l_shoulder_pitch: 0.5057, l_shoulder_roll: 0.3059, l_elbow: 2.0023, r_shoulder_pitch: -0.0557, r_shoulder_roll: -0.2139, r_elbow: 0.3053, l_hip_yaw: 0.0585,
    l_hip_roll: 0.0365, l_hip_pitch: 0.046, l_knee: 0.6479, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0543, r_hip_yaw: 0.065, r_hip_roll: -0.0924, r_hip_pitch: 0.4534, r_knee: 0.7877, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0748}
- beat: 1.5
  pose: {head_pan: 0.0241, head_tilt: -0.2541, l_shoulder_pitch: 0.5074, l_shoulder_roll: 0.3078, l_elbow: 2.007, r_shoulder_pitch: -0.0483, r_shoulder_roll: -0.2128, r_elbow: 0.3092, l_hip_yaw: 0.058,
    l_hip_roll: 0.0371, l_hip_pitch: 0.0464, l_knee: 0.6483, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0545, r_hip_yaw: 0.0645, r_hip_roll: -0.0917, r_hip_pitch: 0.4532, r_knee: 0.7871, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0745}
- beat: 1.625
  pose: {head_pan: 0.0237, head_tilt: -0.2521, l_shoulder_pitch: 0.5098, l_shoulder_roll: 0.3063, l_elbow: 2.0094, r_shoulder_pitch: -0.0439, r_shoulder_roll: -0.2114, r_elbow: 0.3187, l_hip_yaw: 0.0571,
    l_hip_roll: 0.0377, l_hip_pitch: 0.0465, l_knee: 0.6487, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0547, r_hip_yaw: 0.0636, r_hip_roll: -0.0912, r_hip_pitch: 0.4525, r_knee: 0.7868, r_ankle_pitch: 0.2835,
    r_ankle_roll: 0.0743}
- beat: 1.75
  pose: {head_pan: 0.0232, head_tilt: -0.2505, l_shoulder_pitch: 0.5125, l_shoulder_roll: 0.3015, l_elbow: 2.0111, r_shoulder_pitch: -0.0437, r_shoulder_roll: -0.2102, r_elbow: 0.3306, l_hip_yaw: 0.0552,
    l_hip_roll: 0.0376, l_hip_pitch: 0.0459, l_knee: 0.649, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0546, r_hip_yaw: 0.0619, r_hip_roll: -0.0912, r_hip_pitch: 0.4513, r_knee: 0.787, r_ankle_pitch: 0.2843,
    r_ankle_roll: 0.0744}
- beat: 1.875
  pose: {head_pan: 0.0224, head_tilt: -0.2493, l_shoulder_pitch: 0.5157, l_shoulder_roll: 0.2959, l_elbow: 2.014, r_shoulder_pitch: -0.0461, r_shoulder_roll: -0.2092, r_elbow: 0.3417, l_hip_yaw: 0.0528,
    l_hip_roll: 0.0371, l_hip_pitch: 0.0447, l_knee: 0.6491, l_ankle_pitch: 0.5519, l_ankle_roll: -0.0544, r_hip_yaw: 0.0595, r_hip_roll: -0.0916, r_hip_pitch: 0.4496, r_knee: 0.7879, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0745}
- beat: 2
  pose: {head_pan: 0.0215, head_tilt: -0.2476, l_shoulder_pitch: 0.5213, l_shoulder_roll: 0.2912, l_elbow: 2.0179, r_shoulder_pitch: -0.0484, r_shoulder_roll: -0.2075, r_elbow: 0.3491, l_hip_yaw: 0.05,
    l_hip_roll: 0.0367, l_hip_pitch: 0.0439, l_knee: 0.6493, l_ankle_pitch: 0.552, l_ankle_roll: -0.0542, r_hip_yaw: 0.0569, r_hip_roll: -0.092, r_hip_pitch: 0.4481, r_knee: 0.7886, r_ankle_pitch: 0.2869,
    r_ankle_roll: 0.0747}
- beat: 2.125
  pose: {head_pan: 0.0204, head_tilt: -0.2454, l_shoulder_pitch: 0.53, l_shoulder_roll: 0.2877, l_elbow: 2.0198, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.2048, r_elbow: 0.3521, l_hip_yaw: 0.0475,
    l_hip_roll: 0.037, l_hip_pitch: 0.044, l_knee: 0.6497, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0543, r_hip_yaw: 0.0544, r_hip_roll: -0.0917, r_hip_pitch: 0.447, r_knee: 0.7884, r_ankle_pitch: 0.2874,
    r_ankle_roll: 0.0745}
- beat: 2.25
  pose: {head_pan: 0.0195, head_tilt: -0.2434, l_shoulder_pitch: 0.5393, l_shoulder_roll: 0.2848, l_elbow: 2.0172, r_shoulder_pitch: -0.0477, r_shoulder_roll: -0.2019, r_elbow: 0.3531, l_hip_yaw: 0.0453,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0449, l_knee: 0.6503, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0546, r_hip_yaw: 0.0523, r_hip_roll: -0.0908, r_hip_pitch: 0.4464, r_knee: 0.7876, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.0742}
- beat: 2.375
  pose: {head_pan: 0.019, head_tilt: -0.2421, l_shoulder_pitch: 0.5465, l_shoulder_roll: 0.2825, l_elbow: 2.0119, r_shoulder_pitch: -0.0459, r_shoulder_roll: -0.1996, r_elbow: 0.3529, l_hip_yaw: 0.0437,
    l_hip_roll: 0.0387, l_hip_pitch: 0.0461, l_knee: 0.651, l_ankle_pitch: 0.5514, l_ankle_roll: -0.0549, r_hip_yaw: 0.0506, r_hip_roll: -0.0898, r_hip_pitch: 0.4461, r_knee: 0.7864, r_ankle_pitch: 0.2866,
    r_ankle_roll: 0.0738}
- beat: 2.5
  pose: {head_pan: 0.0189, head_tilt: -0.2413, l_shoulder_pitch: 0.5514, l_shoulder_roll: 0.2813, l_elbow: 2.0069, r_shoulder_pitch: -0.0443, r_shoulder_roll: -0.1977, r_elbow: 0.3517, l_hip_yaw: 0.0425,
    l_hip_roll: 0.0396, l_hip_pitch: 0.0472, l_knee: 0.6515, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0552, r_hip_yaw: 0.0493, r_hip_roll: -0.0889, r_hip_pitch: 0.4461, r_knee: 0.7854, r_ankle_pitch: 0.286,
    r_ankle_roll: 0.0735}
- beat: 2.625
  pose: {head_pan: 0.019, head_tilt: -0.241, l_shoulder_pitch: 0.5549, l_shoulder_roll: 0.281, l_elbow: 2.0042, r_shoulder_pitch: -0.0439, r_shoulder_roll: -0.1968, r_elbow: 0.3506, l_hip_yaw: 0.0415, l_hip_roll: 0.0404,
    l_hip_pitch: 0.0482, l_knee: 0.652, l_ankle_pitch: 0.551, l_ankle_roll: -0.0555, r_hip_yaw: 0.0483, r_hip_roll: -0.088, r_hip_pitch: 0.446, r_knee: 0.7844, r_ankle_pitch: 0.2855, r_ankle_roll: 0.0731}
- beat: 2.75
  pose: {head_pan: 0.0192, head_tilt: -0.2409, l_shoulder_pitch: 0.5575, l_shoulder_roll: 0.2804, l_elbow: 2.0021, r_shoulder_pitch: -0.0452, r_shoulder_roll: -0.1973, r_elbow: 0.351, l_hip_yaw: 0.0405,
    l_hip_roll: 0.0414, l_hip_pitch: 0.0489, l_knee: 0.6525, l_ankle_pitch: 0.551, l_ankle_roll: -0.0558, r_hip_yaw: 0.0473, r_hip_roll: -0.087, r_hip_pitch: 0.4457, r_knee: 0.7835, r_ankle_pitch: 0.2851,
    r_ankle_roll: 0.0728}
- beat: 2.875
  pose: {head_pan: 0.0192, head_tilt: -0.241, l_shoulder_pitch: 0.5592, l_shoulder_roll: 0.2791, l_elbow: 1.9993, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.1984, r_elbow: 0.3522, l_hip_yaw: 0.0394,
    l_hip_roll: 0.0425, l_hip_pitch: 0.0496, l_knee: 0.6531, l_ankle_pitch: 0.551, l_ankle_roll: -0.0561, r_hip_yaw: 0.0461, r_hip_roll: -0.0858, r_hip_pitch: 0.4452, r_knee: 0.7826, r_ankle_pitch: 0.2848,
    r_ankle_roll: 0.0724}
- beat: 3
  pose: {head_pan: 0.0191, head_tilt: -0.2408, l_shoulder_pitch: 0.5602, l_shoulder_roll: 0.2781, l_elbow: 1.9962, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.1996, r_elbow: 0.3528, l_hip_yaw: 0.0381,
    l_hip_roll: 0.0437, l_hip_pitch: 0.0504, l_knee: 0.6537, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0565, r_hip_yaw: 0.0448, r_hip_roll: -0.0847, r_hip_pitch: 0.4448, r_knee: 0.7816, r_ankle_pitch: 0.2845,
    r_ankle_roll: 0.072}
- beat: 3.125
  pose: {head_pan: 0.019, head_tilt: -0.2401, l_shoulder_pitch: 0.561, l_shoulder_roll: 0.278, l_elbow: 1.9946, r_shoulder_pitch: -0.0513, r_shoulder_roll: -0.2004, r_elbow: 0.3524, l_hip_yaw: 0.0368, l_hip_roll: 0.0448,
    l_hip_pitch: 0.0514, l_knee: 0.6543, l_ankle_pitch: 0.551, l_ankle_roll: -0.0568, r_hip_yaw: 0.0435, r_hip_roll: -0.0835, r_hip_pitch: 0.4444, r_knee: 0.7805, r_ankle_pitch: 0.2841, r_ankle_roll: 0.0716}
- beat: 3.25
  pose: {head_pan: 0.0187, head_tilt: -0.2391, l_shoulder_pitch: 0.5618, l_shoulder_roll: 0.2785, l_elbow: 1.9945, r_shoulder_pitch: -0.0524, r_shoulder_roll: -0.2012, r_elbow: 0.3512, l_hip_yaw: 0.0355,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0524, l_knee: 0.6548, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0572, r_hip_yaw: 0.0421, r_hip_roll: -0.0825, r_hip_pitch: 0.4442, r_knee: 0.7794, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0713}
- beat: 3.375
  pose: {head_pan: 0.0185, head_tilt: -0.2381, l_shoulder_pitch: 0.5625, l_shoulder_roll: 0.2788, l_elbow: 1.9951, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.2022, r_elbow: 0.3496, l_hip_yaw: 0.0345,
    l_hip_roll: 0.0467, l_hip_pitch: 0.0533, l_knee: 0.6553, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0574, r_hip_yaw: 0.041, r_hip_roll: -0.0815, r_hip_pitch: 0.444, r_knee: 0.7785, r_ankle_pitch: 0.2833,
    r_ankle_roll: 0.071}
- beat: 3.5
  pose: {head_pan: 0.0182, head_tilt: -0.2375, l_shoulder_pitch: 0.5628, l_shoulder_roll: 0.2784, l_elbow: 1.9958, r_shoulder_pitch: -0.0547, r_shoulder_roll: -0.2034, r_elbow: 0.348, l_hip_yaw: 0.0335,
    l_hip_roll: 0.0474, l_hip_pitch: 0.0536, l_knee: 0.6557, l_ankle_pitch: 0.551, l_ankle_roll: -0.0577, r_hip_yaw: 0.0401, r_hip_roll: -0.0808, r_hip_pitch: 0.4436, r_knee: 0.778, r_ankle_pitch: 0.2832,
    r_ankle_roll: 0.0707}
- beat: 3.625
  pose: {head_pan: 0.018, head_tilt: -0.2374, l_shoulder_pitch: 0.5617, l_shoulder_roll: 0.2776, l_elbow: 1.9971, r_shoulder_pitch: -0.0562, r_shoulder_roll: -0.2048, r_elbow: 0.3465, l_hip_yaw: 0.0327,
    l_hip_roll: 0.0479, l_hip_pitch: 0.0534, l_knee: 0.6559, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0578, r_hip_yaw: 0.0393, r_hip_roll: -0.0803, r_hip_pitch: 0.4429, r_knee: 0.7778, r_ankle_pitch: 0.2835,
    r_ankle_roll: 0.0706}
- beat: 3.75
  pose: {head_pan: 0.0179, head_tilt: -0.2376, l_shoulder_pitch: 0.5586, l_shoulder_roll: 0.2776, l_elbow: 1.9994, r_shoulder_pitch: -0.0574, r_shoulder_roll: -0.2061, r_elbow: 0.3447, l_hip_yaw: 0.0321,
    l_hip_roll: 0.0482, l_hip_pitch: 0.0529, l_knee: 0.656, l_ankle_pitch: 0.5514, l_ankle_roll: -0.0578, r_hip_yaw: 0.0387, r_hip_roll: -0.08, r_hip_pitch: 0.4422, r_knee: 0.778, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0705}
- beat: 3.875
  pose: {head_pan: 0.0179, head_tilt: -0.2379, l_shoulder_pitch: 0.5539, l_shoulder_roll: 0.2788, l_elbow: 2.0025, r_shoulder_pitch: -0.0576, r_shoulder_roll: -0.207, r_elbow: 0.3424, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0484, l_hip_pitch: 0.0523, l_knee: 0.656, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0579, r_hip_yaw: 0.0385, r_hip_roll: -0.0798, r_hip_pitch: 0.4417, r_knee: 0.7782, r_ankle_pitch: 0.2844,
    r_ankle_roll: 0.0705}
- beat: 4
  pose: {head_pan: 0.0181, head_tilt: -0.2383, l_shoulder_pitch: 0.5493, l_shoulder_roll: 0.2808, l_elbow: 2.0057, r_shoulder_pitch: -0.057, r_shoulder_roll: -0.2075, r_elbow: 0.3396, l_hip_yaw: 0.0322,
    l_hip_roll: 0.0485, l_hip_pitch: 0.0517, l_knee: 0.656, l_ankle_pitch: 0.552, l_ankle_roll: -0.058, r_hip_yaw: 0.0389, r_hip_roll: -0.0797, r_hip_pitch: 0.4413, r_knee: 0.7785, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0704}
- beat: 4.125
  pose: {head_pan: 0.0184, head_tilt: -0.2386, l_shoulder_pitch: 0.5461, l_shoulder_roll: 0.2832, l_elbow: 2.0086, r_shoulder_pitch: -0.056, r_shoulder_roll: -0.2078, r_elbow: 0.3371, l_hip_yaw: 0.0329,
    l_hip_roll: 0.0487, l_hip_pitch: 0.051, l_knee: 0.6559, l_ankle_pitch: 0.5523, l_ankle_roll: -0.058, r_hip_yaw: 0.0396, r_hip_roll: -0.0796, r_hip_pitch: 0.4411, r_knee: 0.7789, r_ankle_pitch: 0.285,
    r_ankle_roll: 0.0704}
- beat: 4.25
  pose: {head_pan: 0.0188, head_tilt: -0.2389, l_shoulder_pitch: 0.5441, l_shoulder_roll: 0.2858, l_elbow: 2.0112, r_shoulder_pitch: -0.0551, r_shoulder_roll: -0.2083, r_elbow: 0.3358, l_hip_yaw: 0.0338,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0502, l_knee: 0.6558, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0581, r_hip_yaw: 0.0406, r_hip_roll: -0.0795, r_hip_pitch: 0.4409, r_knee: 0.7793, r_ankle_pitch: 0.2852,
    r_ankle_roll: 0.0704}
- beat: 4.375
  pose: {head_pan: 0.0191, head_tilt: -0.2391, l_shoulder_pitch: 0.5427, l_shoulder_roll: 0.2885, l_elbow: 2.0134, r_shoulder_pitch: -0.0543, r_shoulder_roll: -0.2089, r_elbow: 0.3357, l_hip_yaw: 0.0347,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0494, l_knee: 0.6557, l_ankle_pitch: 0.5529, l_ankle_roll: -0.0581, r_hip_yaw: 0.0416, r_hip_roll: -0.0795, r_hip_pitch: 0.4408, r_knee: 0.7797, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0703}
- beat: 4.5
  pose: {head_pan: 0.0194, head_tilt: -0.2392, l_shoulder_pitch: 0.5417, l_shoulder_roll: 0.2911, l_elbow: 2.0151, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.2095, r_elbow: 0.3367, l_hip_yaw: 0.0358,
    l_hip_roll: 0.0488, l_hip_pitch: 0.0489, l_knee: 0.6556, l_ankle_pitch: 0.5531, l_ankle_roll: -0.0581, r_hip_yaw: 0.0427, r_hip_roll: -0.0795, r_hip_pitch: 0.4408, r_knee: 0.78, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0703}
- beat: 4.625
  pose: {head_pan: 0.0195, head_tilt: -0.2392, l_shoulder_pitch: 0.541, l_shoulder_roll: 0.2933, l_elbow: 2.0161, r_shoulder_pitch: -0.0523, r_shoulder_roll: -0.2098, r_elbow: 0.3381, l_hip_yaw: 0.0369,
    l_hip_roll: 0.049, l_hip_pitch: 0.0485, l_knee: 0.6555, l_ankle_pitch: 0.5533, l_ankle_roll: -0.0582, r_hip_yaw: 0.0438, r_hip_roll: -0.0793, r_hip_pitch: 0.4409, r_knee: 0.7801, r_ankle_pitch: 0.2854,
    r_ankle_roll: 0.0702}
- beat: 4.75
  pose: {head_pan: 0.0196, head_tilt: -0.2393, l_shoulder_pitch: 0.5396, l_shoulder_roll: 0.2949, l_elbow: 2.0152, r_shoulder_pitch: -0.0512, r_shoulder_roll: -0.2099, r_elbow: 0.3388, l_hip_yaw: 0.0377,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0481, l_knee: 0.6555, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0583, r_hip_yaw: 0.0446, r_hip_roll: -0.0791, r_hip_pitch: 0.4409, r_knee: 0.7803, r_ankle_pitch: 0.2854,
    r_ankle_roll: 0.0702}
- beat: 4.875
  pose: {head_pan: 0.0196, head_tilt: -0.2398, l_shoulder_pitch: 0.5366, l_shoulder_roll: 0.2957, l_elbow: 2.0126, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.21, r_elbow: 0.3385, l_hip_yaw: 0.0379,
    l_hip_roll: 0.0493, l_hip_pitch: 0.0475, l_knee: 0.6555, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0584, r_hip_yaw: 0.0448, r_hip_roll: -0.079, r_hip_pitch: 0.4405, r_knee: 0.7806, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0701}
- beat: 5
  pose: {head_pan: 0.0196, head_tilt: -0.2402, l_shoulder_pitch: 0.5311, l_shoulder_roll: 0.296, l_elbow: 2.0095, r_shoulder_pitch: -0.0494, r_shoulder_roll: -0.2105, r_elbow: 0.3371, l_hip_yaw: 0.0375,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0468, l_knee: 0.6555, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0583, r_hip_yaw: 0.0446, r_hip_roll: -0.0791, r_hip_pitch: 0.44, r_knee: 0.781, r_ankle_pitch: 0.2862,
    r_ankle_roll: 0.0702}
- beat: 5.125
  pose: {head_pan: 0.0201, head_tilt: -0.2398, l_shoulder_pitch: 0.5199, l_shoulder_roll: 0.2957, l_elbow: 1.9989, r_shoulder_pitch: -0.0479, r_shoulder_roll: -0.2119, r_elbow: 0.3341, l_hip_yaw: 0.0368,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0462, l_knee: 0.6554, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0582, r_hip_yaw: 0.0439, r_hip_roll: -0.0796, r_hip_pitch: 0.4394, r_knee: 0.7816, r_ankle_pitch: 0.2868,
    r_ankle_roll: 0.0703}
- beat: 5.25
  pose: {head_pan: 0.021, head_tilt: -0.2375, l_shoulder_pitch: 0.4962, l_shoulder_roll: 0.2908, l_elbow: 1.9608, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.2132, r_elbow: 0.3288, l_hip_yaw: 0.0351,
    l_hip_roll: 0.0475, l_hip_pitch: 0.046, l_knee: 0.6551, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0577, r_hip_yaw: 0.0422, r_hip_roll: -0.0808, r_hip_pitch: 0.4391, r_knee: 0.7822, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0707}
- beat: 5.375
  pose: {head_pan: 0.0222, head_tilt: -0.2326, l_shoulder_pitch: 0.4519, l_shoulder_roll: 0.2749, l_elbow: 1.8821, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.2137, r_elbow: 0.323, l_hip_yaw: 0.0316,
    l_hip_roll: 0.0455, l_hip_pitch: 0.0464, l_knee: 0.6547, l_ankle_pitch: 0.5527, l_ankle_roll: -0.057, r_hip_yaw: 0.0387, r_hip_roll: -0.0828, r_hip_pitch: 0.4388, r_knee: 0.7829, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0715}
- beat: 5.5
  pose: {head_pan: 0.0235, head_tilt: -0.2251, l_shoulder_pitch: 0.3842, l_shoulder_roll: 0.246, l_elbow: 1.7689, r_shoulder_pitch: -0.0519, r_shoulder_roll: -0.2129, r_elbow: 0.321, l_hip_yaw: 0.0262,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0472, l_knee: 0.654, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0558, r_hip_yaw: 0.0333, r_hip_roll: -0.0855, r_hip_pitch: 0.4383, r_knee: 0.7839, r_ankle_pitch: 0.2903,
    r_ankle_roll: 0.0726}
- beat: 5.625
  pose: {head_pan: 0.0243, head_tilt: -0.2164, l_shoulder_pitch: 0.3041, l_shoulder_roll: 0.2099, l_elbow: 1.6378, r_shoulder_pitch: -0.0631, r_shoulder_roll: -0.2107, r_elbow: 0.3265, l_hip_yaw: 0.0189,
    l_hip_roll: 0.0395, l_hip_pitch: 0.0472, l_knee: 0.653, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0545, r_hip_yaw: 0.026, r_hip_roll: -0.0887, r_hip_pitch: 0.4368, r_knee: 0.7854, r_ankle_pitch: 0.2933,
    r_ankle_roll: 0.0738}
- beat: 5.75
  pose: {head_pan: 0.0242, head_tilt: -0.2086, l_shoulder_pitch: 0.2328, l_shoulder_roll: 0.1765, l_elbow: 1.503, r_shoulder_pitch: -0.0774, r_shoulder_roll: -0.207, r_elbow: 0.3363, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0365, l_hip_pitch: 0.046, l_knee: 0.6521, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0533, r_hip_yaw: 0.0176, r_hip_roll: -0.0916, r_hip_pitch: 0.434, r_knee: 0.7877, r_ankle_pitch: 0.2976,
    r_ankle_roll: 0.075}
- beat: 5.875
  pose: {head_pan: 0.0232, head_tilt: -0.2026, l_shoulder_pitch: 0.1785, l_shoulder_roll: 0.1477, l_elbow: 1.3678, r_shoulder_pitch: -0.0909, r_shoulder_roll: -0.2025, r_elbow: 0.3437, l_hip_yaw: 0.0011,
    l_hip_roll: 0.0338, l_hip_pitch: 0.044, l_knee: 0.6513, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0522, r_hip_yaw: 0.0085, r_hip_roll: -0.0943, r_hip_pitch: 0.4302, r_knee: 0.7901, r_ankle_pitch: 0.3025,
    r_ankle_roll: 0.0761}
- beat: 6
  pose: {head_pan: 0.0217, head_tilt: -0.1981, l_shoulder_pitch: 0.1371, l_shoulder_roll: 0.1213, l_elbow: 1.2326, r_shoulder_pitch: -0.1006, r_shoulder_roll: -0.1982, r_elbow: 0.3435, l_hip_yaw: -0.0081,
    l_hip_roll: 0.0313, l_hip_pitch: 0.0422, l_knee: 0.6507, l_ankle_pitch: 0.55, l_ankle_roll: -0.0511, r_hip_yaw: -0.0006, r_hip_roll: -0.0968, r_hip_pitch: 0.4264, r_knee: 0.7924, r_ankle_pitch: 0.3072,
    r_ankle_roll: 0.0772}
- beat: 6.125
  pose: {head_pan: 0.0197, head_tilt: -0.1946, l_shoulder_pitch: 0.103, l_shoulder_roll: 0.0986, l_elbow: 1.0974, r_shoulder_pitch: -0.1044, r_shoulder_roll: -0.1956, r_elbow: 0.3327, l_hip_yaw: -0.0171,
    l_hip_roll: 0.0292, l_hip_pitch: 0.0413, l_knee: 0.6503, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0501, r_hip_yaw: -0.0095, r_hip_roll: -0.0989, r_hip_pitch: 0.4231, r_knee: 0.7938, r_ankle_pitch: 0.3113,
    r_ankle_roll: 0.0783}
- beat: 6.25
  pose: {head_pan: 0.0174, head_tilt: -0.1917, l_shoulder_pitch: 0.0749, l_shoulder_roll: 0.0852, l_elbow: 0.9622, r_shoulder_pitch: -0.1026, r_shoulder_roll: -0.1959, r_elbow: 0.3136, l_hip_yaw: -0.0269,
    l_hip_roll: 0.0275, l_hip_pitch: 0.0417, l_knee: 0.65, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0493, r_hip_yaw: -0.0193, r_hip_roll: -0.1007, r_hip_pitch: 0.4203, r_knee: 0.7945, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0791}
- beat: 6.375
  pose: {head_pan: 0.0152, head_tilt: -0.1894, l_shoulder_pitch: 0.0517, l_shoulder_roll: 0.0851, l_elbow: 0.8269, r_shoulder_pitch: -0.0989, r_shoulder_roll: -0.1984, r_elbow: 0.2929, l_hip_yaw: -0.0384,
    l_hip_roll: 0.026, l_hip_pitch: 0.0427, l_knee: 0.6498, l_ankle_pitch: 0.5483, l_ankle_roll: -0.0488, r_hip_yaw: -0.0308, r_hip_roll: -0.1023, r_hip_pitch: 0.4174, r_knee: 0.7948, r_ankle_pitch: 0.3184,
    r_ankle_roll: 0.0798}
- beat: 6.5
  pose: {head_pan: 0.0132, head_tilt: -0.1878, l_shoulder_pitch: 0.0291, l_shoulder_roll: 0.0981, l_elbow: 0.6918, r_shoulder_pitch: -0.0986, r_shoulder_roll: -0.2008, r_elbow: 0.2782, l_hip_yaw: -0.0511,
    l_hip_roll: 0.0248, l_hip_pitch: 0.0438, l_knee: 0.6494, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0486, r_hip_yaw: -0.0435, r_hip_roll: -0.1037, r_hip_pitch: 0.4143, r_knee: 0.7953, r_ankle_pitch: 0.3224,
    r_ankle_roll: 0.0801}
- beat: 6.625
  pose: {head_pan: 0.0116, head_tilt: -0.1867, l_shoulder_pitch: 0.0026, l_shoulder_roll: 0.1208, l_elbow: 0.5581, r_shoulder_pitch: -0.1042, r_shoulder_roll: -0.2012, r_elbow: 0.2732, l_hip_yaw: -0.0635,
    l_hip_roll: 0.0243, l_hip_pitch: 0.0444, l_knee: 0.6488, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0489, r_hip_yaw: -0.056, r_hip_roll: -0.1044, r_hip_pitch: 0.411, r_knee: 0.7961, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.08}
- beat: 6.75
  pose: {head_pan: 0.0105, head_tilt: -0.1853, l_shoulder_pitch: -0.0263, l_shoulder_roll: 0.1459, l_elbow: 0.4337, r_shoulder_pitch: -0.1106, r_shoulder_roll: -0.2007, r_elbow: 0.2731, l_hip_yaw: -0.0737,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0446, l_knee: 0.648, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0494, r_hip_yaw: -0.0663, r_hip_roll: -0.1047, r_hip_pitch: 0.4083, r_knee: 0.797, r_ankle_pitch: 0.3313,
    r_ankle_roll: 0.0798}
- beat: 6.875
  pose: {head_pan: 0.0098, head_tilt: -0.1829, l_shoulder_pitch: -0.0544, l_shoulder_roll: 0.1682, l_elbow: 0.3346, r_shoulder_pitch: -0.1136, r_shoulder_roll: -0.2008, r_elbow: 0.2729, l_hip_yaw: -0.081,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0449, l_knee: 0.6471, l_ankle_pitch: 0.546, l_ankle_roll: -0.0498, r_hip_yaw: -0.0737, r_hip_roll: -0.105, r_hip_pitch: 0.4067, r_knee: 0.7978, r_ankle_pitch: 0.3346,
    r_ankle_roll: 0.0796}
- beat: 7
  pose: {head_pan: 0.0093, head_tilt: -0.1796, l_shoulder_pitch: -0.0788, l_shoulder_roll: 0.1858, l_elbow: 0.2716, r_shoulder_pitch: -0.1135, r_shoulder_roll: -0.2008, r_elbow: 0.2714, l_hip_yaw: -0.0862,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0454, l_knee: 0.6464, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0501, r_hip_yaw: -0.079, r_hip_roll: -0.1051, r_hip_pitch: 0.4059, r_knee: 0.7982, r_ankle_pitch: 0.3368,
    r_ankle_roll: 0.0794}
- beat: 7.125
  pose: {head_pan: 0.0088, head_tilt: -0.176, l_shoulder_pitch: -0.0956, l_shoulder_roll: 0.199, l_elbow: 0.2398, r_shoulder_pitch: -0.1105, r_shoulder_roll: -0.1992, r_elbow: 0.2671, l_hip_yaw: -0.0903,
    l_hip_roll: 0.025, l_hip_pitch: 0.0459, l_knee: 0.6463, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0507, r_hip_yaw: -0.0831, r_hip_roll: -0.1045, r_hip_pitch: 0.4049, r_knee: 0.798, r_ankle_pitch: 0.3381,
    r_ankle_roll: 0.079}
- beat: 7.25
  pose: {head_pan: 0.0081, head_tilt: -0.1722, l_shoulder_pitch: -0.1039, l_shoulder_roll: 0.2084, l_elbow: 0.2248, r_shoulder_pitch: -0.104, r_shoulder_roll: -0.1962, r_elbow: 0.2594, l_hip_yaw: -0.0938,
    l_hip_roll: 0.0265, l_hip_pitch: 0.0466, l_knee: 0.6469, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0514, r_hip_yaw: -0.0867, r_hip_roll: -0.103, r_hip_pitch: 0.4036, r_knee: 0.7972, r_ankle_pitch: 0.3386,
    r_ankle_roll: 0.0783}
- beat: 7.375
  pose: {head_pan: 0.0074, head_tilt: -0.168, l_shoulder_pitch: -0.1066, l_shoulder_roll: 0.2135, l_elbow: 0.2218, r_shoulder_pitch: -0.0951, r_shoulder_roll: -0.1931, r_elbow: 0.2512, l_hip_yaw: -0.0971,
    l_hip_roll: 0.0284, l_hip_pitch: 0.0479, l_knee: 0.6478, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0522, r_hip_yaw: -0.09, r_hip_roll: -0.1012, r_hip_pitch: 0.4026, r_knee: 0.7957, r_ankle_pitch: 0.3383,
    r_ankle_roll: 0.0776}
- beat: 7.5
  pose: {head_pan: 0.0067, head_tilt: -0.1635, l_shoulder_pitch: -0.1059, l_shoulder_roll: 0.2138, l_elbow: 0.2287, r_shoulder_pitch: -0.0858, r_shoulder_roll: -0.1904, r_elbow: 0.2456, l_hip_yaw: -0.1001,
    l_hip_roll: 0.0302, l_hip_pitch: 0.0501, l_knee: 0.649, l_ankle_pitch: 0.545, l_ankle_roll: -0.0529, r_hip_yaw: -0.0931, r_hip_roll: -0.0994, r_hip_pitch: 0.4021, r_knee: 0.7936, r_ankle_pitch: 0.3373,
    r_ankle_roll: 0.077}
- beat: 7.625
  pose: {head_pan: 0.0066, head_tilt: -0.1596, l_shoulder_pitch: -0.1029, l_shoulder_roll: 0.2089, l_elbow: 0.2411, r_shoulder_pitch: -0.0764, r_shoulder_roll: -0.1877, r_elbow: 0.2432, l_hip_yaw: -0.1027,
    l_hip_roll: 0.0319, l_hip_pitch: 0.0529, l_knee: 0.6501, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0534, r_hip_yaw: -0.0958, r_hip_roll: -0.0978, r_hip_pitch: 0.4023, r_knee: 0.7913, r_ankle_pitch: 0.3357,
    r_ankle_roll: 0.0765}
- beat: 7.75
  pose: {head_pan: 0.007, head_tilt: -0.1568, l_shoulder_pitch: -0.0987, l_shoulder_roll: 0.2001, l_elbow: 0.2534, r_shoulder_pitch: -0.0656, r_shoulder_roll: -0.1843, r_elbow: 0.2424, l_hip_yaw: -0.1044,
    l_hip_roll: 0.0333, l_hip_pitch: 0.0559, l_knee: 0.6512, l_ankle_pitch: 0.5434, l_ankle_roll: -0.0538, r_hip_yaw: -0.0977, r_hip_roll: -0.0964, r_hip_pitch: 0.4029, r_knee: 0.7889, r_ankle_pitch: 0.3338,
    r_ankle_roll: 0.0761}
- beat: 7.875
  pose: {head_pan: 0.0077, head_tilt: -0.1551, l_shoulder_pitch: -0.0946, l_shoulder_roll: 0.1891, l_elbow: 0.2673, r_shoulder_pitch: -0.0536, r_shoulder_roll: -0.1802, r_elbow: 0.2436, l_hip_yaw: -0.1054,
    l_hip_roll: 0.0347, l_hip_pitch: 0.0585, l_knee: 0.6523, l_ankle_pitch: 0.5427, l_ankle_roll: -0.0541, r_hip_yaw: -0.0987, r_hip_roll: -0.095, r_hip_pitch: 0.4037, r_knee: 0.7866, r_ankle_pitch: 0.3317,
    r_ankle_roll: 0.0758}
- beat: 8
  pose: {head_pan: 0.0081, head_tilt: -0.1542, l_shoulder_pitch: -0.092, l_shoulder_roll: 0.1776, l_elbow: 0.2909, r_shoulder_pitch: -0.0416, r_shoulder_roll: -0.176, r_elbow: 0.2482, l_hip_yaw: -0.1054,
    l_hip_roll: 0.0361, l_hip_pitch: 0.0608, l_knee: 0.6534, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0544, r_hip_yaw: -0.0989, r_hip_roll: -0.0935, r_hip_pitch: 0.4044, r_knee: 0.7845, r_ankle_pitch: 0.3296,
    r_ankle_roll: 0.0754}
- beat: 8.125
  pose: {head_pan: 0.0079, head_tilt: -0.154, l_shoulder_pitch: -0.0917, l_shoulder_roll: 0.1672, l_elbow: 0.3299, r_shoulder_pitch: -0.0316, r_shoulder_roll: -0.1728, r_elbow: 0.2563, l_hip_yaw: -0.1043,
    l_hip_roll: 0.0377, l_hip_pitch: 0.0625, l_knee: 0.6545, l_ankle_pitch: 0.542, l_ankle_roll: -0.0548, r_hip_yaw: -0.0978, r_hip_roll: -0.0919, r_hip_pitch: 0.405, r_knee: 0.7827, r_ankle_pitch: 0.3275,
    r_ankle_roll: 0.0749}
- beat: 8.25
  pose: {head_pan: 0.0074, head_tilt: -0.1545, l_shoulder_pitch: -0.092, l_shoulder_roll: 0.1589, l_elbow: 0.3752, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.1706, r_elbow: 0.2661, l_hip_yaw: -0.1022,
    l_hip_roll: 0.0393, l_hip_pitch: 0.0632, l_knee: 0.6555, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0553, r_hip_yaw: -0.0957, r_hip_roll: -0.0902, r_hip_pitch: 0.4053, r_knee: 0.7812, r_ankle_pitch: 0.3256,
    r_ankle_roll: 0.0744}
- beat: 8.375
  pose: {head_pan: 0.0071, head_tilt: -0.1557, l_shoulder_pitch: -0.0905, l_shoulder_roll: 0.1528, l_elbow: 0.4139, r_shoulder_pitch: -0.0201, r_shoulder_roll: -0.1683, r_elbow: 0.2755, l_hip_yaw: -0.0994,
    l_hip_roll: 0.0408, l_hip_pitch: 0.0631, l_knee: 0.6563, l_ankle_pitch: 0.5427, l_ankle_roll: -0.0557, r_hip_yaw: -0.0928, r_hip_roll: -0.0886, r_hip_pitch: 0.4054, r_knee: 0.7804, r_ankle_pitch: 0.3242,
    r_ankle_roll: 0.0739}
- beat: 8.5
  pose: {head_pan: 0.007, head_tilt: -0.1569, l_shoulder_pitch: -0.084, l_shoulder_roll: 0.1482, l_elbow: 0.4373, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.1653, r_elbow: 0.2835, l_hip_yaw: -0.0959,
    l_hip_roll: 0.0421, l_hip_pitch: 0.0627, l_knee: 0.657, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0561, r_hip_yaw: -0.0892, r_hip_roll: -0.0872, r_hip_pitch: 0.4058, r_knee: 0.7798, r_ankle_pitch: 0.3228,
    r_ankle_roll: 0.0733}
- beat: 8.625
  pose: {head_pan: 0.0069, head_tilt: -0.1572, l_shoulder_pitch: -0.0705, l_shoulder_roll: 0.145, l_elbow: 0.443, r_shoulder_pitch: -0.0138, r_shoulder_roll: -0.1617, r_elbow: 0.2906, l_hip_yaw: -0.0913,
    l_hip_roll: 0.0434, l_hip_pitch: 0.0623, l_knee: 0.6574, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0566, r_hip_yaw: -0.0847, r_hip_roll: -0.0857, r_hip_pitch: 0.4066, r_knee: 0.7793, r_ankle_pitch: 0.3212,
    r_ankle_roll: 0.0727}
- beat: 8.75
  pose: {head_pan: 0.0064, head_tilt: -0.1565, l_shoulder_pitch: -0.0545, l_shoulder_roll: 0.1432, l_elbow: 0.4402, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.1578, r_elbow: 0.299, l_hip_yaw: -0.086,
    l_hip_roll: 0.045, l_hip_pitch: 0.062, l_knee: 0.6577, l_ankle_pitch: 0.5443, l_ankle_roll: -0.0572, r_hip_yaw: -0.0794, r_hip_roll: -0.084, r_hip_pitch: 0.4079, r_knee: 0.7787, r_ankle_pitch: 0.3194,
    r_ankle_roll: 0.072}
- beat: 8.875
  pose: {head_pan: 0.0057, head_tilt: -0.1557, l_shoulder_pitch: -0.0423, l_shoulder_roll: 0.1423, l_elbow: 0.4369, r_shoulder_pitch: -0.0154, r_shoulder_roll: -0.1539, r_elbow: 0.3091, l_hip_yaw: -0.0808,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0616, l_knee: 0.658, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0578, r_hip_yaw: -0.0741, r_hip_roll: -0.082, r_hip_pitch: 0.4089, r_knee: 0.7781, r_ankle_pitch: 0.3178,
    r_ankle_roll: 0.0711}
- beat: 9
  pose: {head_pan: 0.0047, head_tilt: -0.155, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.1419, l_elbow: 0.4336, r_shoulder_pitch: -0.0196, r_shoulder_roll: -0.1504, r_elbow: 0.3196, l_hip_yaw: -0.0757,
    l_hip_roll: 0.0487, l_hip_pitch: 0.0607, l_knee: 0.6582, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0586, r_hip_yaw: -0.069, r_hip_roll: -0.08, r_hip_pitch: 0.4097, r_knee: 0.7777, r_ankle_pitch: 0.3166,
    r_ankle_roll: 0.0703}
- beat: 9.125
  pose: {head_pan: 0.0038, head_tilt: -0.1546, l_shoulder_pitch: -0.0357, l_shoulder_roll: 0.1422, l_elbow: 0.426, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.1477, r_elbow: 0.3302, l_hip_yaw: -0.0701,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0592, l_knee: 0.6582, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0592, r_hip_yaw: -0.0634, r_hip_roll: -0.0781, r_hip_pitch: 0.4103, r_knee: 0.7777, r_ankle_pitch: 0.3158,
    r_ankle_roll: 0.0695}
- beat: 9.25
  pose: {head_pan: 0.0032, head_tilt: -0.155, l_shoulder_pitch: -0.0356, l_shoulder_roll: 0.1436, l_elbow: 0.4125, r_shoulder_pitch: -0.0349, r_shoulder_roll: -0.1466, r_elbow: 0.3411, l_hip_yaw: -0.0636,
    l_hip_roll: 0.0521, l_hip_pitch: 0.0569, l_knee: 0.6579, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0598, r_hip_yaw: -0.0569, r_hip_roll: -0.0764, r_hip_pitch: 0.4108, r_knee: 0.7783, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.0688}
- beat: 9.375
  pose: {head_pan: 0.0027, head_tilt: -0.1564, l_shoulder_pitch: -0.036, l_shoulder_roll: 0.1459, l_elbow: 0.3953, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1474, r_elbow: 0.3509, l_hip_yaw: -0.057,
    l_hip_roll: 0.0534, l_hip_pitch: 0.0536, l_knee: 0.6574, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0603, r_hip_yaw: -0.0502, r_hip_roll: -0.0749, r_hip_pitch: 0.4108, r_knee: 0.7795, r_ankle_pitch: 0.3157,
    r_ankle_roll: 0.0682}
- beat: 9.5
  pose: {head_pan: 0.0025, head_tilt: -0.159, l_shoulder_pitch: -0.0374, l_shoulder_roll: 0.1482, l_elbow: 0.376, r_shoulder_pitch: -0.0568, r_shoulder_roll: -0.1498, r_elbow: 0.3562, l_hip_yaw: -0.0512,
    l_hip_roll: 0.0543, l_hip_pitch: 0.0498, l_knee: 0.6569, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0606, r_hip_yaw: -0.0442, r_hip_roll: -0.074, r_hip_pitch: 0.4102, r_knee: 0.7811, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0678}
- beat: 9.625
  pose: {head_pan: 0.0024, head_tilt: -0.1618, l_shoulder_pitch: -0.0409, l_shoulder_roll: 0.1501, l_elbow: 0.357, r_shoulder_pitch: -0.0649, r_shoulder_roll: -0.1526, r_elbow: 0.3538, l_hip_yaw: -0.0465,
    l_hip_roll: 0.0546, l_hip_pitch: 0.0463, l_knee: 0.6562, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0607, r_hip_yaw: -0.0393, r_hip_roll: -0.0736, r_hip_pitch: 0.4096, r_knee: 0.7828, r_ankle_pitch: 0.3176,
    r_ankle_roll: 0.0677}
- beat: 9.75
  pose: {head_pan: 0.0024, head_tilt: -0.1639, l_shoulder_pitch: -0.0471, l_shoulder_roll: 0.1518, l_elbow: 0.3407, r_shoulder_pitch: -0.069, r_shoulder_roll: -0.1541, r_elbow: 0.3451, l_hip_yaw: -0.0421,
    l_hip_roll: 0.055, l_hip_pitch: 0.0439, l_knee: 0.6555, l_ankle_pitch: 0.5556, l_ankle_roll: -0.0609, r_hip_yaw: -0.0349, r_hip_roll: -0.0731, r_hip_pitch: 0.4098, r_knee: 0.7841, r_ankle_pitch: 0.3182,
    r_ankle_roll: 0.0675}
- beat: 9.875
  pose: {head_pan: 0.0022, head_tilt: -0.1655, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1536, l_elbow: 0.3275, r_shoulder_pitch: -0.0711, r_shoulder_roll: -0.1539, r_elbow: 0.3343, l_hip_yaw: -0.0379,
    l_hip_roll: 0.056, l_hip_pitch: 0.0426, l_knee: 0.6549, l_ankle_pitch: 0.5566, l_ankle_roll: -0.0612, r_hip_yaw: -0.0307, r_hip_roll: -0.0721, r_hip_pitch: 0.4106, r_knee: 0.7845, r_ankle_pitch: 0.3181,
    r_ankle_roll: 0.0671}
- beat: 10
  pose: {head_pan: 0.0016, head_tilt: -0.1673, l_shoulder_pitch: -0.0639, l_shoulder_roll: 0.1562, l_elbow: 0.3171, r_shoulder_pitch: -0.074, r_shoulder_roll: -0.1525, r_elbow: 0.3252, l_hip_yaw: -0.0339,
    l_hip_roll: 0.0578, l_hip_pitch: 0.0418, l_knee: 0.6547, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0619, r_hip_yaw: -0.0268, r_hip_roll: -0.0703, r_hip_pitch: 0.4113, r_knee: 0.7844, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0663}
- beat: 10.125
  pose: {head_pan: 0.0008, head_tilt: -0.1693, l_shoulder_pitch: -0.073, l_shoulder_roll: 0.1594, l_elbow: 0.3113, r_shoulder_pitch: -0.0786, r_shoulder_roll: -0.151, r_elbow: 0.3197, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0411, l_knee: 0.6545, l_ankle_pitch: 0.5585, l_ankle_roll: -0.0627, r_hip_yaw: -0.0228, r_hip_roll: -0.0683, r_hip_pitch: 0.4121, r_knee: 0.7841, r_ankle_pitch: 0.3171,
    r_ankle_roll: 0.0655}
- beat: 10.25
  pose: {head_pan: 0.0003, head_tilt: -0.1707, l_shoulder_pitch: -0.083, l_shoulder_roll: 0.1621, l_elbow: 0.3111, r_shoulder_pitch: -0.0827, r_shoulder_roll: -0.1502, r_elbow: 0.3166, l_hip_yaw: -0.0253,
    l_hip_roll: 0.0613, l_hip_pitch: 0.0404, l_knee: 0.6541, l_ankle_pitch: 0.5594, l_ankle_roll: -0.0633, r_hip_yaw: -0.0184, r_hip_roll: -0.0667, r_hip_pitch: 0.4132, r_knee: 0.784, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0649}
- beat: 10.375
  pose: {head_pan: -0.0001, head_tilt: -0.1711, l_shoulder_pitch: -0.0924, l_shoulder_roll: 0.1638, l_elbow: 0.3141, r_shoulder_pitch: -0.0848, r_shoulder_roll: -0.1506, r_elbow: 0.3139, l_hip_yaw: -0.0213,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0402, l_knee: 0.6537, l_ankle_pitch: 0.56, l_ankle_roll: -0.0637, r_hip_yaw: -0.0144, r_hip_roll: -0.0657, r_hip_pitch: 0.4145, r_knee: 0.7839, r_ankle_pitch: 0.3158,
    r_ankle_roll: 0.0645}
- beat: 10.5
  pose: {head_pan: -0.0005, head_tilt: -0.1709, l_shoulder_pitch: -0.099, l_shoulder_roll: 0.1649, l_elbow: 0.3178, r_shoulder_pitch: -0.0846, r_shoulder_roll: -0.1513, r_elbow: 0.3108, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0635, l_hip_pitch: 0.0408, l_knee: 0.6537, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0641, r_hip_yaw: -0.0119, r_hip_roll: -0.0645, r_hip_pitch: 0.4157, r_knee: 0.7831, r_ankle_pitch: 0.3147,
    r_ankle_roll: 0.064}
- beat: 10.625
  pose: {head_pan: -0.001, head_tilt: -0.1706, l_shoulder_pitch: -0.102, l_shoulder_roll: 0.1659, l_elbow: 0.3225, r_shoulder_pitch: -0.082, r_shoulder_roll: -0.1512, r_elbow: 0.306, l_hip_yaw: -0.0174,
    l_hip_roll: 0.0654, l_hip_pitch: 0.0426, l_knee: 0.6543, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0648, r_hip_yaw: -0.0108, r_hip_roll: -0.0626, r_hip_pitch: 0.4168, r_knee: 0.7813, r_ankle_pitch: 0.313,
    r_ankle_roll: 0.0634}
- beat: 10.75
  pose: {head_pan: -0.0013, head_tilt: -0.1705, l_shoulder_pitch: -0.1028, l_shoulder_roll: 0.1668, l_elbow: 0.3287, r_shoulder_pitch: -0.0771, r_shoulder_roll: -0.1496, r_elbow: 0.2999, l_hip_yaw: -0.0159,
    l_hip_roll: 0.0678, l_hip_pitch: 0.0448, l_knee: 0.6551, l_ankle_pitch: 0.5601, l_ankle_roll: -0.0656, r_hip_yaw: -0.0095, r_hip_roll: -0.0602, r_hip_pitch: 0.4181, r_knee: 0.779, r_ankle_pitch: 0.3109,
    r_ankle_roll: 0.0625}
- beat: 10.875
  pose: {head_pan: -0.0011, head_tilt: -0.1708, l_shoulder_pitch: -0.1013, l_shoulder_roll: 0.1669, l_elbow: 0.3347, r_shoulder_pitch: -0.0715, r_shoulder_roll: -0.1479, r_elbow: 0.296, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0699, l_hip_pitch: 0.0467, l_knee: 0.6557, l_ankle_pitch: 0.5601, l_ankle_roll: -0.0664, r_hip_yaw: -0.0071, r_hip_roll: -0.0581, r_hip_pitch: 0.4195, r_knee: 0.7771, r_ankle_pitch: 0.3087,
    r_ankle_roll: 0.0617}
- beat: 11
  pose: {head_pan: -0.0004, head_tilt: -0.1716, l_shoulder_pitch: -0.0958, l_shoulder_roll: 0.1657, l_elbow: 0.3388, r_shoulder_pitch: -0.0673, r_shoulder_roll: -0.1474, r_elbow: 0.2976, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0712, l_hip_pitch: 0.0478, l_knee: 0.6561, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0668, r_hip_yaw: -0.0041, r_hip_roll: -0.0568, r_hip_pitch: 0.421, r_knee: 0.7758, r_ankle_pitch: 0.3067,
    r_ankle_roll: 0.0612}
- beat: 11.125
  pose: {head_pan: -0.0, head_tilt: -0.1726, l_shoulder_pitch: -0.0837, l_shoulder_roll: 0.1622, l_elbow: 0.3414, r_shoulder_pitch: -0.0649, r_shoulder_roll: -0.1482, r_elbow: 0.3034, l_hip_yaw: -0.0067,
    l_hip_roll: 0.0719, l_hip_pitch: 0.0486, l_knee: 0.6565, l_ankle_pitch: 0.5602, l_ankle_roll: -0.067, r_hip_yaw: -0.0006, r_hip_roll: -0.056, r_hip_pitch: 0.4224, r_knee: 0.7748, r_ankle_pitch: 0.3048,
    r_ankle_roll: 0.0611}
- beat: 11.25
  pose: {head_pan: 0.0, head_tilt: -0.1728, l_shoulder_pitch: -0.0622, l_shoulder_roll: 0.1549, l_elbow: 0.3446, r_shoulder_pitch: -0.0613, r_shoulder_roll: -0.1489, r_elbow: 0.308, l_hip_yaw: -0.0022,
    l_hip_roll: 0.0727, l_hip_pitch: 0.0496, l_knee: 0.6571, l_ankle_pitch: 0.5603, l_ankle_roll: -0.0671, r_hip_yaw: 0.0039, r_hip_roll: -0.0552, r_hip_pitch: 0.4241, r_knee: 0.7735, r_ankle_pitch: 0.3022,
    r_ankle_roll: 0.0609}
- beat: 11.375
  pose: {head_pan: -0.0002, head_tilt: -0.1725, l_shoulder_pitch: -0.0312, l_shoulder_roll: 0.1438, l_elbow: 0.356, r_shoulder_pitch: -0.0548, r_shoulder_roll: -0.149, r_elbow: 0.3094, l_hip_yaw: 0.0035,
    l_hip_roll: 0.0739, l_hip_pitch: 0.0512, l_knee: 0.6582, l_ankle_pitch: 0.5603, l_ankle_roll: -0.0673, r_hip_yaw: 0.0095, r_hip_roll: -0.054, r_hip_pitch: 0.4262, r_knee: 0.7714, r_ankle_pitch: 0.2986,
    r_ankle_roll: 0.0607}
- beat: 11.5
  pose: {head_pan: -0.0004, head_tilt: -0.1722, l_shoulder_pitch: 0.0057, l_shoulder_roll: 0.1298, l_elbow: 0.392, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1491, r_elbow: 0.3092, l_hip_yaw: 0.01,
    l_hip_roll: 0.0754, l_hip_pitch: 0.0532, l_knee: 0.6597, l_ankle_pitch: 0.5603, l_ankle_roll: -0.0676, r_hip_yaw: 0.0159, r_hip_roll: -0.0525, r_hip_pitch: 0.4285, r_knee: 0.7688, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0605}
- beat: 11.625
  pose: {head_pan: -0.0004, head_tilt: -0.1729, l_shoulder_pitch: 0.0412, l_shoulder_roll: 0.1158, l_elbow: 0.4727, r_shoulder_pitch: -0.0422, r_shoulder_roll: -0.1493, r_elbow: 0.31, l_hip_yaw: 0.0165,
    l_hip_roll: 0.0767, l_hip_pitch: 0.0551, l_knee: 0.6614, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0677, r_hip_yaw: 0.0224, r_hip_roll: -0.0513, r_hip_pitch: 0.4308, r_knee: 0.7662, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0605}
- beat: 11.75
  pose: {head_pan: 0.0001, head_tilt: -0.1752, l_shoulder_pitch: 0.0707, l_shoulder_roll: 0.1064, l_elbow: 0.5894, r_shoulder_pitch: -0.0447, r_shoulder_roll: -0.1494, r_elbow: 0.3163, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0772, l_hip_pitch: 0.0565, l_knee: 0.6626, l_ankle_pitch: 0.56, l_ankle_roll: -0.0676, r_hip_yaw: 0.0281, r_hip_roll: -0.0509, r_hip_pitch: 0.4327, r_knee: 0.7644, r_ankle_pitch: 0.2858,
    r_ankle_roll: 0.0606}
- beat: 11.875
  pose: {head_pan: 0.001, head_tilt: -0.1789, l_shoulder_pitch: 0.095, l_shoulder_roll: 0.1036, l_elbow: 0.7208, r_shoulder_pitch: -0.0524, r_shoulder_roll: -0.1497, r_elbow: 0.3308, l_hip_yaw: 0.0267,
    l_hip_roll: 0.0771, l_hip_pitch: 0.0576, l_knee: 0.6633, l_ankle_pitch: 0.5597, l_ankle_roll: -0.0675, r_hip_yaw: 0.0326, r_hip_roll: -0.051, r_hip_pitch: 0.4345, r_knee: 0.7633, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0607}
- beat: 12
  pose: {head_pan: 0.0022, head_tilt: -0.1841, l_shoulder_pitch: 0.1205, l_shoulder_roll: 0.1046, l_elbow: 0.8556, r_shoulder_pitch: -0.0602, r_shoulder_roll: -0.1513, r_elbow: 0.3495, l_hip_yaw: 0.0299,
    l_hip_roll: 0.0768, l_hip_pitch: 0.0589, l_knee: 0.6641, l_ankle_pitch: 0.5591, l_ankle_roll: -0.0673, r_hip_yaw: 0.0358, r_hip_roll: -0.0513, r_hip_pitch: 0.436, r_knee: 0.7622, r_ankle_pitch: 0.2802,
    r_ankle_roll: 0.0609}
- beat: 12.125
  pose: {head_pan: 0.0035, head_tilt: -0.1911, l_shoulder_pitch: 0.1611, l_shoulder_roll: 0.1056, l_elbow: 0.9908, r_shoulder_pitch: -0.0635, r_shoulder_roll: -0.1547, r_elbow: 0.3615, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0763, l_hip_pitch: 0.0608, l_knee: 0.6651, l_ankle_pitch: 0.5583, l_ankle_roll: -0.067, r_hip_yaw: 0.0378, r_hip_roll: -0.0518, r_hip_pitch: 0.4374, r_knee: 0.7608, r_ankle_pitch: 0.2774,
    r_ankle_roll: 0.0613}
- beat: 12.25
  pose: {head_pan: 0.0049, head_tilt: -0.1998, l_shoulder_pitch: 0.226, l_shoulder_roll: 0.1084, l_elbow: 1.1261, r_shoulder_pitch: -0.0631, r_shoulder_roll: -0.159, r_elbow: 0.3637, l_hip_yaw: 0.0335,
    l_hip_roll: 0.0753, l_hip_pitch: 0.0628, l_knee: 0.6662, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0665, r_hip_yaw: 0.0394, r_hip_roll: -0.0528, r_hip_pitch: 0.4388, r_knee: 0.7594, r_ankle_pitch: 0.2745,
    r_ankle_roll: 0.0618}
- beat: 12.375
  pose: {head_pan: 0.0069, head_tilt: -0.2091, l_shoulder_pitch: 0.313, l_shoulder_roll: 0.1165, l_elbow: 1.2613, r_shoulder_pitch: -0.0613, r_shoulder_roll: -0.1635, r_elbow: 0.362, l_hip_yaw: 0.0352,
    l_hip_roll: 0.0735, l_hip_pitch: 0.0646, l_knee: 0.667, l_ankle_pitch: 0.5559, l_ankle_roll: -0.0658, r_hip_yaw: 0.0412, r_hip_roll: -0.0546, r_hip_pitch: 0.4404, r_knee: 0.7587, r_ankle_pitch: 0.2718,
    r_ankle_roll: 0.0625}
- beat: 12.5
  pose: {head_pan: 0.009, head_tilt: -0.2179, l_shoulder_pitch: 0.4128, l_shoulder_roll: 0.1291, l_elbow: 1.3965, r_shoulder_pitch: -0.0577, r_shoulder_roll: -0.1682, r_elbow: 0.3601, l_hip_yaw: 0.0373,
    l_hip_roll: 0.0713, l_hip_pitch: 0.0659, l_knee: 0.6673, l_ankle_pitch: 0.5546, l_ankle_roll: -0.065, r_hip_yaw: 0.0433, r_hip_roll: -0.0569, r_hip_pitch: 0.4422, r_knee: 0.7584, r_ankle_pitch: 0.2695,
    r_ankle_roll: 0.0633}
- beat: 12.625
  pose: {head_pan: 0.0107, head_tilt: -0.2253, l_shoulder_pitch: 0.5063, l_shoulder_roll: 0.145, l_elbow: 1.5317, r_shoulder_pitch: -0.0484, r_shoulder_roll: -0.1732, r_elbow: 0.3527, l_hip_yaw: 0.0394,
    l_hip_roll: 0.0691, l_hip_pitch: 0.0666, l_knee: 0.6671, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0643, r_hip_yaw: 0.0454, r_hip_roll: -0.059, r_hip_pitch: 0.4438, r_knee: 0.7587, r_ankle_pitch: 0.268,
    r_ankle_roll: 0.064}
- beat: 12.75
  pose: {head_pan: 0.0118, head_tilt: -0.2305, l_shoulder_pitch: 0.5738, l_shoulder_roll: 0.1683, l_elbow: 1.6662, r_shoulder_pitch: -0.0318, r_shoulder_roll: -0.1783, r_elbow: 0.3356, l_hip_yaw: 0.0408,
    l_hip_roll: 0.0673, l_hip_pitch: 0.0669, l_knee: 0.6665, l_ankle_pitch: 0.5529, l_ankle_roll: -0.0638, r_hip_yaw: 0.0468, r_hip_roll: -0.0608, r_hip_pitch: 0.4451, r_knee: 0.7593, r_ankle_pitch: 0.2674,
    r_ankle_roll: 0.0646}
- beat: 12.875
  pose: {head_pan: 0.0129, head_tilt: -0.2329, l_shoulder_pitch: 0.6146, l_shoulder_roll: 0.1992, l_elbow: 1.7952, r_shoulder_pitch: -0.0129, r_shoulder_roll: -0.1827, r_elbow: 0.3152, l_hip_yaw: 0.0411,
    l_hip_roll: 0.0655, l_hip_pitch: 0.0672, l_knee: 0.6655, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0633, r_hip_yaw: 0.0471, r_hip_roll: -0.0627, r_hip_pitch: 0.4465, r_knee: 0.7602, r_ankle_pitch: 0.2676,
    r_ankle_roll: 0.065}
- beat: 13
  pose: {head_pan: 0.0141, head_tilt: -0.2323, l_shoulder_pitch: 0.6453, l_shoulder_roll: 0.2295, l_elbow: 1.9041, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.1857, r_elbow: 0.3005, l_hip_yaw: 0.0405,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0679, l_knee: 0.6641, l_ankle_pitch: 0.551, l_ankle_roll: -0.0627, r_hip_yaw: 0.0463, r_hip_roll: -0.0651, r_hip_pitch: 0.4481, r_knee: 0.7613, r_ankle_pitch: 0.268,
    r_ankle_roll: 0.0656}
- beat: 13.125
  pose: {head_pan: 0.0153, head_tilt: -0.2295, l_shoulder_pitch: 0.6819, l_shoulder_roll: 0.2491, l_elbow: 1.9727, r_shoulder_pitch: 0.0089, r_shoulder_roll: -0.1872, r_elbow: 0.2951, l_hip_yaw: 0.0398,
    l_hip_roll: 0.06, l_hip_pitch: 0.0691, l_knee: 0.6627, l_ankle_pitch: 0.5497, l_ankle_roll: -0.0618, r_hip_yaw: 0.0454, r_hip_roll: -0.0681, r_hip_pitch: 0.45, r_knee: 0.7623, r_ankle_pitch: 0.2682,
    r_ankle_roll: 0.0665}
- beat: 13.25
  pose: {head_pan: 0.0168, head_tilt: -0.2264, l_shoulder_pitch: 0.7185, l_shoulder_roll: 0.261, l_elbow: 2.0081, r_shoulder_pitch: 0.0147, r_shoulder_roll: -0.1882, r_elbow: 0.293, l_hip_yaw: 0.0398, l_hip_roll: 0.0565,
    l_hip_pitch: 0.07, l_knee: 0.6612, l_ankle_pitch: 0.5483, l_ankle_roll: -0.0607, r_hip_yaw: 0.0453, r_hip_roll: -0.0717, r_hip_pitch: 0.4522, r_knee: 0.7635, r_ankle_pitch: 0.2683, r_ankle_roll: 0.0676}
- beat: 13.375
  pose: {head_pan: 0.0181, head_tilt: -0.2241, l_shoulder_pitch: 0.7426, l_shoulder_roll: 0.2704, l_elbow: 2.0237, r_shoulder_pitch: 0.0212, r_shoulder_roll: -0.1897, r_elbow: 0.2894, l_hip_yaw: 0.0397,
    l_hip_roll: 0.0527, l_hip_pitch: 0.0704, l_knee: 0.6597, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0594, r_hip_yaw: 0.0452, r_hip_roll: -0.0755, r_hip_pitch: 0.454, r_knee: 0.7651, r_ankle_pitch: 0.2686,
    r_ankle_roll: 0.0689}
- beat: 13.5
  pose: {head_pan: 0.0183, head_tilt: -0.2233, l_shoulder_pitch: 0.7545, l_shoulder_roll: 0.2752, l_elbow: 2.0241, r_shoulder_pitch: 0.0255, r_shoulder_roll: -0.1924, r_elbow: 0.2852, l_hip_yaw: 0.0378,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0704, l_knee: 0.6586, l_ankle_pitch: 0.5458, l_ankle_roll: -0.0582, r_hip_yaw: 0.0432, r_hip_roll: -0.079, r_hip_pitch: 0.4547, r_knee: 0.7668, r_ankle_pitch: 0.2696,
    r_ankle_roll: 0.07}
- beat: 13.625
  pose: {head_pan: 0.0172, head_tilt: -0.2238, l_shoulder_pitch: 0.7644, l_shoulder_roll: 0.2709, l_elbow: 2.015, r_shoulder_pitch: 0.0232, r_shoulder_roll: -0.1954, r_elbow: 0.2844, l_hip_yaw: 0.0327,
    l_hip_roll: 0.0464, l_hip_pitch: 0.0704, l_knee: 0.658, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0572, r_hip_yaw: 0.0382, r_hip_roll: -0.0817, r_hip_pitch: 0.4537, r_knee: 0.7682, r_ankle_pitch: 0.2714,
    r_ankle_roll: 0.0711}
- beat: 13.75
  pose: {head_pan: 0.0157, head_tilt: -0.2253, l_shoulder_pitch: 0.7766, l_shoulder_roll: 0.2621, l_elbow: 2.0043, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.1975, r_elbow: 0.2864, l_hip_yaw: 0.0253,
    l_hip_roll: 0.0442, l_hip_pitch: 0.0704, l_knee: 0.6579, l_ankle_pitch: 0.5437, l_ankle_roll: -0.0563, r_hip_yaw: 0.0309, r_hip_roll: -0.0839, r_hip_pitch: 0.4517, r_knee: 0.7693, r_ankle_pitch: 0.2737,
    r_ankle_roll: 0.0719}
- beat: 13.875
  pose: {head_pan: 0.0149, head_tilt: -0.2272, l_shoulder_pitch: 0.7866, l_shoulder_roll: 0.2561, l_elbow: 1.9955, r_shoulder_pitch: 0.0096, r_shoulder_roll: -0.1984, r_elbow: 0.2879, l_hip_yaw: 0.0175,
    l_hip_roll: 0.0424, l_hip_pitch: 0.0704, l_knee: 0.6579, l_ankle_pitch: 0.5428, l_ankle_roll: -0.0556, r_hip_yaw: 0.0233, r_hip_roll: -0.0855, r_hip_pitch: 0.4493, r_knee: 0.7703, r_ankle_pitch: 0.2761,
    r_ankle_roll: 0.0725}
- beat: 14
  pose: {head_pan: 0.0148, head_tilt: -0.2293, l_shoulder_pitch: 0.7906, l_shoulder_roll: 0.2553, l_elbow: 1.9894, r_shoulder_pitch: 0.0066, r_shoulder_roll: -0.1984, r_elbow: 0.2871, l_hip_yaw: 0.0119,
    l_hip_roll: 0.0414, l_hip_pitch: 0.0698, l_knee: 0.658, l_ankle_pitch: 0.5423, l_ankle_roll: -0.0552, r_hip_yaw: 0.0178, r_hip_roll: -0.0865, r_hip_pitch: 0.4472, r_knee: 0.7713, r_ankle_pitch: 0.2781,
    r_ankle_roll: 0.0728}
- beat: 14.125
  pose: {head_pan: 0.0151, head_tilt: -0.2315, l_shoulder_pitch: 0.7893, l_shoulder_roll: 0.2574, l_elbow: 1.9873, r_shoulder_pitch: 0.0068, r_shoulder_roll: -0.1984, r_elbow: 0.286, l_hip_yaw: 0.0094,
    l_hip_roll: 0.0413, l_hip_pitch: 0.0687, l_knee: 0.6581, l_ankle_pitch: 0.5425, l_ankle_roll: -0.0553, r_hip_yaw: 0.0154, r_hip_roll: -0.0866, r_hip_pitch: 0.4455, r_knee: 0.772, r_ankle_pitch: 0.2795,
    r_ankle_roll: 0.0728}
- beat: 14.25
  pose: {head_pan: 0.0154, head_tilt: -0.2333, l_shoulder_pitch: 0.7868, l_shoulder_roll: 0.2592, l_elbow: 1.989, r_shoulder_pitch: 0.0076, r_shoulder_roll: -0.1989, r_elbow: 0.2862, l_hip_yaw: 0.0081,
    l_hip_roll: 0.0416, l_hip_pitch: 0.0679, l_knee: 0.6584, l_ankle_pitch: 0.5428, l_ankle_roll: -0.0554, r_hip_yaw: 0.0142, r_hip_roll: -0.0862, r_hip_pitch: 0.4442, r_knee: 0.7724, r_ankle_pitch: 0.2803,
    r_ankle_roll: 0.0726}
- beat: 14.375
  pose: {head_pan: 0.0157, head_tilt: -0.234, l_shoulder_pitch: 0.7858, l_shoulder_roll: 0.2608, l_elbow: 1.9925, r_shoulder_pitch: 0.0076, r_shoulder_roll: -0.1999, r_elbow: 0.2871, l_hip_yaw: 0.0064,
    l_hip_roll: 0.0417, l_hip_pitch: 0.0679, l_knee: 0.6585, l_ankle_pitch: 0.5427, l_ankle_roll: -0.0554, r_hip_yaw: 0.0125, r_hip_roll: -0.0862, r_hip_pitch: 0.4436, r_knee: 0.7724, r_ankle_pitch: 0.2807,
    r_ankle_roll: 0.0726}
- beat: 14.5
  pose: {head_pan: 0.0162, head_tilt: -0.234, l_shoulder_pitch: 0.7863, l_shoulder_roll: 0.2627, l_elbow: 1.9957, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.2011, r_elbow: 0.2882, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0412, l_hip_pitch: 0.0687, l_knee: 0.6585, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0552, r_hip_yaw: 0.0107, r_hip_roll: -0.0867, r_hip_pitch: 0.4436, r_knee: 0.7723, r_ankle_pitch: 0.2809,
    r_ankle_roll: 0.0728}
- beat: 14.625
  pose: {head_pan: 0.0169, head_tilt: -0.234, l_shoulder_pitch: 0.7868, l_shoulder_roll: 0.2641, l_elbow: 1.9956, r_shoulder_pitch: 0.0042, r_shoulder_roll: -0.2029, r_elbow: 0.2906, l_hip_yaw: 0.0026,
    l_hip_roll: 0.0405, l_hip_pitch: 0.0694, l_knee: 0.6583, l_ankle_pitch: 0.5417, l_ankle_roll: -0.055, r_hip_yaw: 0.0087, r_hip_roll: -0.0873, r_hip_pitch: 0.4437, r_knee: 0.7723, r_ankle_pitch: 0.2811,
    r_ankle_roll: 0.073}
- beat: 14.75
  pose: {head_pan: 0.0176, head_tilt: -0.234, l_shoulder_pitch: 0.7852, l_shoulder_roll: 0.2647, l_elbow: 1.991, r_shoulder_pitch: 0.0004, r_shoulder_roll: -0.2052, r_elbow: 0.2941, l_hip_yaw: 0.0001, l_hip_roll: 0.04,
    l_hip_pitch: 0.0697, l_knee: 0.6583, l_ankle_pitch: 0.5413, l_ankle_roll: -0.0548, r_hip_yaw: 0.0062, r_hip_roll: -0.0879, r_hip_pitch: 0.4432, r_knee: 0.7724, r_ankle_pitch: 0.2817, r_ankle_roll: 0.0732}
- beat: 14.875
  pose: {head_pan: 0.0185, head_tilt: -0.2341, l_shoulder_pitch: 0.7796, l_shoulder_roll: 0.2672, l_elbow: 1.9844, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.2068, r_elbow: 0.2966, l_hip_yaw: -0.0023,
    l_hip_roll: 0.0394, l_hip_pitch: 0.0697, l_knee: 0.6583, l_ankle_pitch: 0.541, l_ankle_roll: -0.0546, r_hip_yaw: 0.0038, r_hip_roll: -0.0884, r_hip_pitch: 0.4425, r_knee: 0.7728, r_ankle_pitch: 0.2826,
    r_ankle_roll: 0.0734}
- beat: 15
  pose: {head_pan: 0.0197, head_tilt: -0.2342, l_shoulder_pitch: 0.7692, l_shoulder_roll: 0.2736, l_elbow: 1.98, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.2071, r_elbow: 0.2961, l_hip_yaw: -0.0035,
    l_hip_roll: 0.0386, l_hip_pitch: 0.0689, l_knee: 0.6579, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0544, r_hip_yaw: 0.0027, r_hip_roll: -0.0892, r_hip_pitch: 0.4419, r_knee: 0.7737, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0736}
- beat: 15.125
  pose: {head_pan: 0.021, head_tilt: -0.2343, l_shoulder_pitch: 0.7567, l_shoulder_roll: 0.283, l_elbow: 1.9802, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.2067, r_elbow: 0.292, l_hip_yaw: -0.003, l_hip_roll: 0.0376,
    l_hip_pitch: 0.0677, l_knee: 0.6571, l_ankle_pitch: 0.541, l_ankle_roll: -0.0542, r_hip_yaw: 0.0032, r_hip_roll: -0.0903, r_hip_pitch: 0.4419, r_knee: 0.7751, r_ankle_pitch: 0.2845, r_ankle_roll: 0.0738}
- beat: 15.25
  pose: {head_pan: 0.022, head_tilt: -0.2342, l_shoulder_pitch: 0.7478, l_shoulder_roll: 0.2927, l_elbow: 1.9811, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.2065, r_elbow: 0.286, l_hip_yaw: -0.0017,
    l_hip_roll: 0.0364, l_hip_pitch: 0.0664, l_knee: 0.6563, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0539, r_hip_yaw: 0.0045, r_hip_roll: -0.0915, r_hip_pitch: 0.4421, r_knee: 0.7764, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0741}
- beat: 15.375
  pose: {head_pan: 0.0225, head_tilt: -0.2335, l_shoulder_pitch: 0.7445, l_shoulder_roll: 0.3012, l_elbow: 1.9793, r_shoulder_pitch: -0.0013, r_shoulder_roll: -0.2066, r_elbow: 0.2798, l_hip_yaw: -0.0001,
    l_hip_roll: 0.0355, l_hip_pitch: 0.0655, l_knee: 0.6557, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0537, r_hip_yaw: 0.0062, r_hip_roll: -0.0924, r_hip_pitch: 0.4427, r_knee: 0.7775, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0743}
- beat: 15.5
  pose: {head_pan: 0.0225, head_tilt: -0.2327, l_shoulder_pitch: 0.7448, l_shoulder_roll: 0.3077, l_elbow: 1.9755, r_shoulder_pitch: 0.003, r_shoulder_roll: -0.2067, r_elbow: 0.2744, l_hip_yaw: 0.0018,
    l_hip_roll: 0.0349, l_hip_pitch: 0.0651, l_knee: 0.6553, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0536, r_hip_yaw: 0.0081, r_hip_roll: -0.093, r_hip_pitch: 0.4434, r_knee: 0.778, r_ankle_pitch: 0.2854,
    r_ankle_roll: 0.0745}
- beat: 15.625
  pose: {head_pan: 0.022, head_tilt: -0.2322, l_shoulder_pitch: 0.7472, l_shoulder_roll: 0.3122, l_elbow: 1.9711, r_shoulder_pitch: 0.0078, r_shoulder_roll: -0.2059, r_elbow: 0.2696, l_hip_yaw: 0.0038,
    l_hip_roll: 0.0348, l_hip_pitch: 0.0649, l_knee: 0.6551, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0536, r_hip_yaw: 0.0101, r_hip_roll: -0.0932, r_hip_pitch: 0.4442, r_knee: 0.7782, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0745}
- beat: 15.75
  pose: {head_pan: 0.0215, head_tilt: -0.2321, l_shoulder_pitch: 0.752, l_shoulder_roll: 0.3151, l_elbow: 1.967, r_shoulder_pitch: 0.0117, r_shoulder_roll: -0.2044, r_elbow: 0.2655, l_hip_yaw: 0.0053, l_hip_roll: 0.0348,
    l_hip_pitch: 0.0649, l_knee: 0.655, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0537, r_hip_yaw: 0.0116, r_hip_roll: -0.0931, r_hip_pitch: 0.4448, r_knee: 0.7782, r_ankle_pitch: 0.2844, r_ankle_roll: 0.0744}
- beat: 15.875
  pose: {head_pan: 0.0213, head_tilt: -0.2318, l_shoulder_pitch: 0.7581, l_shoulder_roll: 0.3159, l_elbow: 1.9641, r_shoulder_pitch: 0.013, r_shoulder_roll: -0.2026, r_elbow: 0.2633, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0348, l_hip_pitch: 0.0657, l_knee: 0.655, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0538, r_hip_yaw: 0.0114, r_hip_roll: -0.0932, r_hip_pitch: 0.4453, r_knee: 0.7779, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0743}
- beat: 16
  pose: {head_pan: 0.0212, head_tilt: -0.2307, l_shoulder_pitch: 0.7622, l_shoulder_roll: 0.3148, l_elbow: 1.9638, r_shoulder_pitch: 0.0111, r_shoulder_roll: -0.2006, r_elbow: 0.2637, l_hip_yaw: 0.0029,
    l_hip_roll: 0.0346, l_hip_pitch: 0.0674, l_knee: 0.655, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0537, r_hip_yaw: 0.009, r_hip_roll: -0.0934, r_hip_pitch: 0.4458, r_knee: 0.7771, r_ankle_pitch: 0.2836,
    r_ankle_roll: 0.0743}
