# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_017_020
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 17-20, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0474, head_tilt: -0.236, l_shoulder_pitch: 1.0206, l_shoulder_roll: 0.5929, l_elbow: 0.9873, r_shoulder_pitch: 1.597, r_shoulder_roll: -0.2613, r_elbow: 1.991, l_hip_yaw: 0.0642, l_hip_roll: -0.0171,
    l_hip_pitch: 0.4692, l_knee: 0.6373, l_ankle_pitch: 0.2387, l_ankle_roll: -0.0178, r_hip_yaw: 0.0603, r_hip_roll: -0.0718, r_hip_pitch: 0.4011, r_knee: 0.7118, r_ankle_pitch: 0.3814, r_ankle_roll: 0.0371}
- beat: 0.125
  pose: {head_pan: -0.0474, head_tilt: -0.2366, l_shoulder_pitch: 1.0215, l_shoulder_roll: 0.5892, l_elbow: 0.9868, r_shoulder_pitch: 1.5978, r_shoulder_roll: -0.2604, r_elbow: 1.9916, l_hip_yaw: 0.063,
    l_hip_roll: -0.0174, l_hip_pitch: 0.4691, l_knee: 0.6371, l_ankle_pitch: 0.2384, l_ankle_roll: -0.0177, r_hip_yaw: 0.0591, r_hip_roll: -0.0721, r_hip_pitch: 0.4009, r_knee: 0.7121, r_ankle_pitch: 0.3819,
    r_ankle_roll: 0.0372}
- beat: 0.25
  pose: {head_pan: -0.0475, head_tilt: -0.2374, l_shoulder_pitch: 1.0231, l_shoulder_roll: 0.5815, l_elbow: 0.9862, r_shoulder_pitch: 1.6002, r_shoulder_roll: -0.2583, r_elbow: 1.9938, l_hip_yaw: 0.0583,
    l_hip_roll: -0.0176, l_hip_pitch: 0.4697, l_knee: 0.6366, l_ankle_pitch: 0.2373, l_ankle_roll: -0.0175, r_hip_yaw: 0.0545, r_hip_roll: -0.0722, r_hip_pitch: 0.4003, r_knee: 0.7127, r_ankle_pitch: 0.383,
    r_ankle_roll: 0.0372}
- beat: 0.375
  pose: {head_pan: -0.0476, head_tilt: -0.2386, l_shoulder_pitch: 1.0239, l_shoulder_roll: 0.5677, l_elbow: 0.9883, r_shoulder_pitch: 1.6049, r_shoulder_roll: -0.2548, r_elbow: 1.9985, l_hip_yaw: 0.0444,
    l_hip_roll: -0.0174, l_hip_pitch: 0.4722, l_knee: 0.6351, l_ankle_pitch: 0.2338, l_ankle_roll: -0.0176, r_hip_yaw: 0.0406, r_hip_roll: -0.0719, r_hip_pitch: 0.3993, r_knee: 0.714, r_ankle_pitch: 0.3858,
    r_ankle_roll: 0.037}
- beat: 0.5
  pose: {head_pan: -0.0477, head_tilt: -0.2396, l_shoulder_pitch: 1.0194, l_shoulder_roll: 0.5544, l_elbow: 0.9984, r_shoulder_pitch: 1.6108, r_shoulder_roll: -0.2512, r_elbow: 2.0061, l_hip_yaw: 0.013,
    l_hip_roll: -0.016, l_hip_pitch: 0.479, l_knee: 0.6314, l_ankle_pitch: 0.2256, l_ankle_roll: -0.0184, r_hip_yaw: 0.009, r_hip_roll: -0.0701, r_hip_pitch: 0.3979, r_knee: 0.7162, r_ankle_pitch: 0.3917,
    r_ankle_roll: 0.0359}
- beat: 0.625
  pose: {head_pan: -0.0478, head_tilt: -0.2397, l_shoulder_pitch: 1.0116, l_shoulder_roll: 0.5523, l_elbow: 1.008, r_shoulder_pitch: 1.6155, r_shoulder_roll: -0.2487, r_elbow: 2.0118, l_hip_yaw: -0.0293,
    l_hip_roll: -0.012, l_hip_pitch: 0.4892, l_knee: 0.6265, l_ankle_pitch: 0.2143, l_ankle_roll: -0.0206, r_hip_yaw: -0.0335, r_hip_roll: -0.0663, r_hip_pitch: 0.3966, r_knee: 0.7186, r_ankle_pitch: 0.3991,
    r_ankle_roll: 0.0339}
- beat: 0.75
  pose: {head_pan: -0.0481, head_tilt: -0.2392, l_shoulder_pitch: 1.0038, l_shoulder_roll: 0.5598, l_elbow: 1.0126, r_shoulder_pitch: 1.6173, r_shoulder_roll: -0.2482, r_elbow: 2.0134, l_hip_yaw: -0.0667,
    l_hip_roll: -0.0067, l_hip_pitch: 0.4984, l_knee: 0.6226, l_ankle_pitch: 0.2046, l_ankle_roll: -0.0234, r_hip_yaw: -0.0711, r_hip_roll: -0.0617, r_hip_pitch: 0.3952, r_knee: 0.72, r_ankle_pitch: 0.4054,
    r_ankle_roll: 0.0318}
- beat: 0.875
  pose: {head_pan: -0.0481, head_tilt: -0.2387, l_shoulder_pitch: 0.9973, l_shoulder_roll: 0.5673, l_elbow: 1.0151, r_shoulder_pitch: 1.6172, r_shoulder_roll: -0.2487, r_elbow: 2.0138, l_hip_yaw: -0.091,
    l_hip_roll: -0.0024, l_hip_pitch: 0.5042, l_knee: 0.6205, l_ankle_pitch: 0.1987, l_ankle_roll: -0.0256, r_hip_yaw: -0.0956, r_hip_roll: -0.058, r_hip_pitch: 0.3936, r_knee: 0.7206, r_ankle_pitch: 0.4096,
    r_ankle_roll: 0.0302}
- beat: 1
  pose: {head_pan: -0.0481, head_tilt: -0.2383, l_shoulder_pitch: 0.9928, l_shoulder_roll: 0.5721, l_elbow: 1.0167, r_shoulder_pitch: 1.6167, r_shoulder_roll: -0.2493, r_elbow: 2.0139, l_hip_yaw: -0.1053,
    l_hip_roll: 0.0005, l_hip_pitch: 0.5075, l_knee: 0.6195, l_ankle_pitch: 0.1954, l_ankle_roll: -0.0271, r_hip_yaw: -0.11, r_hip_roll: -0.0556, r_hip_pitch: 0.3923, r_knee: 0.7209, r_ankle_pitch: 0.4121,
    r_ankle_roll: 0.0292}
- beat: 1.125
  pose: {head_pan: -0.0479, head_tilt: -0.238, l_shoulder_pitch: 0.9876, l_shoulder_roll: 0.5769, l_elbow: 1.0182, r_shoulder_pitch: 1.6161, r_shoulder_roll: -0.25, r_elbow: 2.0138, l_hip_yaw: -0.1195,
    l_hip_roll: 0.0035, l_hip_pitch: 0.5105, l_knee: 0.6187, l_ankle_pitch: 0.1924, l_ankle_roll: -0.0286, r_hip_yaw: -0.1243, r_hip_roll: -0.0531, r_hip_pitch: 0.3906, r_knee: 0.721, r_ankle_pitch: 0.4146,
    r_ankle_roll: 0.0283}
- beat: 1.25
  pose: {head_pan: -0.0474, head_tilt: -0.2375, l_shoulder_pitch: 0.9779, l_shoulder_roll: 0.5844, l_elbow: 1.0205, r_shoulder_pitch: 1.6149, r_shoulder_roll: -0.2514, r_elbow: 2.0132, l_hip_yaw: -0.1429,
    l_hip_roll: 0.0089, l_hip_pitch: 0.515, l_knee: 0.6178, l_ankle_pitch: 0.1879, l_ankle_roll: -0.0313, r_hip_yaw: -0.1478, r_hip_roll: -0.0489, r_hip_pitch: 0.3873, r_knee: 0.721, r_ankle_pitch: 0.4189,
    r_ankle_roll: 0.0266}
- beat: 1.375
  pose: {head_pan: -0.0467, head_tilt: -0.2365, l_shoulder_pitch: 0.9609, l_shoulder_roll: 0.5944, l_elbow: 1.0227, r_shoulder_pitch: 1.6138, r_shoulder_roll: -0.2531, r_elbow: 2.012, l_hip_yaw: -0.1761,
    l_hip_roll: 0.0175, l_hip_pitch: 0.521, l_knee: 0.6173, l_ankle_pitch: 0.1821, l_ankle_roll: -0.0356, r_hip_yaw: -0.1812, r_hip_roll: -0.0421, r_hip_pitch: 0.3812, r_knee: 0.7204, r_ankle_pitch: 0.4251,
    r_ankle_roll: 0.0243}
- beat: 1.5
  pose: {head_pan: -0.0462, head_tilt: -0.2345, l_shoulder_pitch: 0.9388, l_shoulder_roll: 0.6055, l_elbow: 1.0239, r_shoulder_pitch: 1.613, r_shoulder_roll: -0.2531, r_elbow: 2.012, l_hip_yaw: -0.2087,
    l_hip_roll: 0.0278, l_hip_pitch: 0.5269, l_knee: 0.6179, l_ankle_pitch: 0.1772, l_ankle_roll: -0.0405, r_hip_yaw: -0.2141, r_hip_roll: -0.034, r_hip_pitch: 0.3742, r_knee: 0.7187, r_ankle_pitch: 0.4308,
    r_ankle_roll: 0.0215}
- beat: 1.625
  pose: {head_pan: -0.0462, head_tilt: -0.2333, l_shoulder_pitch: 0.9163, l_shoulder_roll: 0.6177, l_elbow: 1.0248, r_shoulder_pitch: 1.6121, r_shoulder_roll: -0.2505, r_elbow: 2.013, l_hip_yaw: -0.227,
    l_hip_roll: 0.0357, l_hip_pitch: 0.5299, l_knee: 0.6197, l_ankle_pitch: 0.1758, l_ankle_roll: -0.0442, r_hip_yaw: -0.2325, r_hip_roll: -0.0274, r_hip_pitch: 0.3683, r_knee: 0.7163, r_ankle_pitch: 0.4339,
    r_ankle_roll: 0.0192}
- beat: 1.75
  pose: {head_pan: -0.046, head_tilt: -0.233, l_shoulder_pitch: 0.9009, l_shoulder_roll: 0.6263, l_elbow: 1.0253, r_shoulder_pitch: 1.6132, r_shoulder_roll: -0.2489, r_elbow: 2.0138, l_hip_yaw: -0.2323,
    l_hip_roll: 0.0395, l_hip_pitch: 0.53, l_knee: 0.6219, l_ankle_pitch: 0.1768, l_ankle_roll: -0.0459, r_hip_yaw: -0.2377, r_hip_roll: -0.0241, r_hip_pitch: 0.3644, r_knee: 0.7144, r_ankle_pitch: 0.4348,
    r_ankle_roll: 0.0179}
- beat: 1.875
  pose: {head_pan: -0.0458, head_tilt: -0.2328, l_shoulder_pitch: 0.8938, l_shoulder_roll: 0.6297, l_elbow: 1.0253, r_shoulder_pitch: 1.614, r_shoulder_roll: -0.2488, r_elbow: 2.014, l_hip_yaw: -0.2319,
    l_hip_roll: 0.0406, l_hip_pitch: 0.529, l_knee: 0.6235, l_ankle_pitch: 0.1783, l_ankle_roll: -0.0463, r_hip_yaw: -0.2373, r_hip_roll: -0.023, r_hip_pitch: 0.3621, r_knee: 0.7133, r_ankle_pitch: 0.4349,
    r_ankle_roll: 0.0175}
- beat: 2
  pose: {head_pan: -0.0457, head_tilt: -0.2326, l_shoulder_pitch: 0.8906, l_shoulder_roll: 0.631, l_elbow: 1.0252, r_shoulder_pitch: 1.6142, r_shoulder_roll: -0.2489, r_elbow: 2.0139, l_hip_yaw: -0.2307,
    l_hip_roll: 0.0409, l_hip_pitch: 0.528, l_knee: 0.6245, l_ankle_pitch: 0.1795, l_ankle_roll: -0.0464, r_hip_yaw: -0.236, r_hip_roll: -0.0226, r_hip_pitch: 0.3608, r_knee: 0.7127, r_ankle_pitch: 0.4349,
    r_ankle_roll: 0.0173}
- beat: 2.125
  pose: {head_pan: -0.0456, head_tilt: -0.2322, l_shoulder_pitch: 0.8888, l_shoulder_roll: 0.6317, l_elbow: 1.0248, r_shoulder_pitch: 1.6139, r_shoulder_roll: -0.2493, r_elbow: 2.0136, l_hip_yaw: -0.2284,
    l_hip_roll: 0.0408, l_hip_pitch: 0.5268, l_knee: 0.6256, l_ankle_pitch: 0.1809, l_ankle_roll: -0.0462, r_hip_yaw: -0.2336, r_hip_roll: -0.0225, r_hip_pitch: 0.3596, r_knee: 0.7122, r_ankle_pitch: 0.4347,
    r_ankle_roll: 0.0173}
- beat: 2.25
  pose: {head_pan: -0.0456, head_tilt: -0.2315, l_shoulder_pitch: 0.8881, l_shoulder_roll: 0.6319, l_elbow: 1.0236, r_shoulder_pitch: 1.6129, r_shoulder_roll: -0.25, r_elbow: 2.0127, l_hip_yaw: -0.223,
    l_hip_roll: 0.0402, l_hip_pitch: 0.5244, l_knee: 0.6274, l_ankle_pitch: 0.1835, l_ankle_roll: -0.0458, r_hip_yaw: -0.2281, r_hip_roll: -0.0226, r_hip_pitch: 0.3577, r_knee: 0.7114, r_ankle_pitch: 0.4341,
    r_ankle_roll: 0.0172}
- beat: 2.375
  pose: {head_pan: -0.0458, head_tilt: -0.2304, l_shoulder_pitch: 0.8933, l_shoulder_roll: 0.6294, l_elbow: 1.0215, r_shoulder_pitch: 1.6108, r_shoulder_roll: -0.251, r_elbow: 2.0111, l_hip_yaw: -0.2103,
    l_hip_roll: 0.0382, l_hip_pitch: 0.52, l_knee: 0.6303, l_ankle_pitch: 0.1881, l_ankle_roll: -0.0446, r_hip_yaw: -0.2151, r_hip_roll: -0.0237, r_hip_pitch: 0.3559, r_knee: 0.7104, r_ankle_pitch: 0.4324,
    r_ankle_roll: 0.0175}
- beat: 2.5
  pose: {head_pan: -0.0458, head_tilt: -0.2306, l_shoulder_pitch: 0.9036, l_shoulder_roll: 0.624, l_elbow: 1.0229, r_shoulder_pitch: 1.6099, r_shoulder_roll: -0.2508, r_elbow: 2.0103, l_hip_yaw: -0.1873,
    l_hip_roll: 0.0334, l_hip_pitch: 0.514, l_knee: 0.6327, l_ankle_pitch: 0.194, l_ankle_roll: -0.0419, r_hip_yaw: -0.1919, r_hip_roll: -0.0269, r_hip_pitch: 0.3566, r_knee: 0.71, r_ankle_pitch: 0.4287,
    r_ankle_roll: 0.0185}
- beat: 2.625
  pose: {head_pan: -0.0455, head_tilt: -0.232, l_shoulder_pitch: 0.9116, l_shoulder_roll: 0.6211, l_elbow: 1.0288, r_shoulder_pitch: 1.6107, r_shoulder_roll: -0.2489, r_elbow: 2.0118, l_hip_yaw: -0.1571,
    l_hip_roll: 0.0265, l_hip_pitch: 0.5079, l_knee: 0.6338, l_ankle_pitch: 0.2, l_ankle_roll: -0.0384, r_hip_yaw: -0.1614, r_hip_roll: -0.0319, r_hip_pitch: 0.3609, r_knee: 0.7103, r_ankle_pitch: 0.4234,
    r_ankle_roll: 0.0201}
- beat: 2.75
  pose: {head_pan: -0.0454, head_tilt: -0.2328, l_shoulder_pitch: 0.9172, l_shoulder_roll: 0.6204, l_elbow: 1.0327, r_shoulder_pitch: 1.6126, r_shoulder_roll: -0.2482, r_elbow: 2.0137, l_hip_yaw: -0.129,
    l_hip_roll: 0.0208, l_hip_pitch: 0.5034, l_knee: 0.6342, l_ankle_pitch: 0.2047, l_ankle_roll: -0.0355, r_hip_yaw: -0.1332, r_hip_roll: -0.0362, r_hip_pitch: 0.3664, r_knee: 0.7104, r_ankle_pitch: 0.418,
    r_ankle_roll: 0.0216}
- beat: 2.875
  pose: {head_pan: -0.0454, head_tilt: -0.2329, l_shoulder_pitch: 0.9212, l_shoulder_roll: 0.62, l_elbow: 1.0345, r_shoulder_pitch: 1.6148, r_shoulder_roll: -0.2485, r_elbow: 2.0147, l_hip_yaw: -0.1102,
    l_hip_roll: 0.0173, l_hip_pitch: 0.5011, l_knee: 0.6342, l_ankle_pitch: 0.2076, l_ankle_roll: -0.0337, r_hip_yaw: -0.1144, r_hip_roll: -0.0389, r_hip_pitch: 0.3707, r_knee: 0.7102, r_ankle_pitch: 0.414,
    r_ankle_roll: 0.0226}
- beat: 3
  pose: {head_pan: -0.0454, head_tilt: -0.2326, l_shoulder_pitch: 0.9236, l_shoulder_roll: 0.6197, l_elbow: 1.0359, r_shoulder_pitch: 1.6168, r_shoulder_roll: -0.2491, r_elbow: 2.015, l_hip_yaw: -0.099,
    l_hip_roll: 0.0153, l_hip_pitch: 0.5002, l_knee: 0.6341, l_ankle_pitch: 0.209, l_ankle_roll: -0.0327, r_hip_yaw: -0.1032, r_hip_roll: -0.0404, r_hip_pitch: 0.3738, r_knee: 0.71, r_ankle_pitch: 0.4113,
    r_ankle_roll: 0.0232}
- beat: 3.125
  pose: {head_pan: -0.0454, head_tilt: -0.2321, l_shoulder_pitch: 0.926, l_shoulder_roll: 0.6197, l_elbow: 1.0379, r_shoulder_pitch: 1.6192, r_shoulder_roll: -0.2497, r_elbow: 2.0151, l_hip_yaw: -0.0877,
    l_hip_roll: 0.0133, l_hip_pitch: 0.4996, l_knee: 0.6337, l_ankle_pitch: 0.2102, l_ankle_roll: -0.0317, r_hip_yaw: -0.0919, r_hip_roll: -0.042, r_hip_pitch: 0.3774, r_knee: 0.7098, r_ankle_pitch: 0.4085,
    r_ankle_roll: 0.0238}
- beat: 3.25
  pose: {head_pan: -0.0454, head_tilt: -0.2309, l_shoulder_pitch: 0.93, l_shoulder_roll: 0.6203, l_elbow: 1.0425, r_shoulder_pitch: 1.6243, r_shoulder_roll: -0.2504, r_elbow: 2.0147, l_hip_yaw: -0.0684,
    l_hip_roll: 0.0099, l_hip_pitch: 0.4996, l_knee: 0.6325, l_ankle_pitch: 0.2115, l_ankle_roll: -0.03, r_hip_yaw: -0.0727, r_hip_roll: -0.0449, r_hip_pitch: 0.3848, r_knee: 0.7094, r_ankle_pitch: 0.4033,
    r_ankle_roll: 0.025}
- beat: 3.375
  pose: {head_pan: -0.0455, head_tilt: -0.2287, l_shoulder_pitch: 0.9368, l_shoulder_roll: 0.6232, l_elbow: 1.0494, r_shoulder_pitch: 1.6329, r_shoulder_roll: -0.2483, r_elbow: 2.0105, l_hip_yaw: -0.0375,
    l_hip_roll: 0.0037, l_hip_pitch: 0.5011, l_knee: 0.6295, l_ankle_pitch: 0.2123, l_ankle_roll: -0.0272, r_hip_yaw: -0.0421, r_hip_roll: -0.0505, r_hip_pitch: 0.3989, r_knee: 0.7089, r_ankle_pitch: 0.3941,
    r_ankle_roll: 0.0272}
- beat: 3.5
  pose: {head_pan: -0.0454, head_tilt: -0.2282, l_shoulder_pitch: 0.9462, l_shoulder_roll: 0.6239, l_elbow: 1.0485, r_shoulder_pitch: 1.6331, r_shoulder_roll: -0.2404, r_elbow: 1.9982, l_hip_yaw: -0.0007,
    l_hip_roll: -0.005, l_hip_pitch: 0.5018, l_knee: 0.626, l_ankle_pitch: 0.2137, l_ankle_roll: -0.0235, r_hip_yaw: -0.0056, r_hip_roll: -0.0589, r_hip_pitch: 0.4148, r_knee: 0.7089, r_ankle_pitch: 0.3838,
    r_ankle_roll: 0.0306}
- beat: 3.625
  pose: {head_pan: -0.0456, head_tilt: -0.2313, l_shoulder_pitch: 0.946, l_shoulder_roll: 0.6142, l_elbow: 1.0421, r_shoulder_pitch: 1.618, r_shoulder_roll: -0.2389, r_elbow: 1.9875, l_hip_yaw: 0.028, l_hip_roll: -0.0128,
    l_hip_pitch: 0.4962, l_knee: 0.6258, l_ankle_pitch: 0.2185, l_ankle_roll: -0.0202, r_hip_yaw: 0.0232, r_hip_roll: -0.0668, r_hip_pitch: 0.4203, r_knee: 0.71, r_ankle_pitch: 0.3787, r_ankle_roll: 0.034}
- beat: 3.75
  pose: {head_pan: -0.0459, head_tilt: -0.2332, l_shoulder_pitch: 0.9402, l_shoulder_roll: 0.6043, l_elbow: 1.0406, r_shoulder_pitch: 1.6105, r_shoulder_roll: -0.245, r_elbow: 1.9846, l_hip_yaw: 0.0421,
    l_hip_roll: -0.0166, l_hip_pitch: 0.4892, l_knee: 0.6277, l_ankle_pitch: 0.2236, l_ankle_roll: -0.0185, r_hip_yaw: 0.0374, r_hip_roll: -0.0709, r_hip_pitch: 0.4179, r_knee: 0.711, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.036}
- beat: 3.875
  pose: {head_pan: -0.0459, head_tilt: -0.2329, l_shoulder_pitch: 0.9376, l_shoulder_roll: 0.5982, l_elbow: 1.0426, r_shoulder_pitch: 1.6103, r_shoulder_roll: -0.2496, r_elbow: 1.9852, l_hip_yaw: 0.0466,
    l_hip_roll: -0.018, l_hip_pitch: 0.4862, l_knee: 0.6286, l_ankle_pitch: 0.2257, l_ankle_roll: -0.0178, r_hip_yaw: 0.0421, r_hip_roll: -0.0724, r_hip_pitch: 0.4163, r_knee: 0.7115, r_ankle_pitch: 0.3787,
    r_ankle_roll: 0.0368}
- beat: 4
  pose: {head_pan: -0.0458, head_tilt: -0.2323, l_shoulder_pitch: 0.9366, l_shoulder_roll: 0.5942, l_elbow: 1.045, r_shoulder_pitch: 1.611, r_shoulder_roll: -0.2518, r_elbow: 1.9865, l_hip_yaw: 0.0475,
    l_hip_roll: -0.0188, l_hip_pitch: 0.4855, l_knee: 0.6286, l_ankle_pitch: 0.226, l_ankle_roll: -0.0174, r_hip_yaw: 0.0429, r_hip_roll: -0.0731, r_hip_pitch: 0.4161, r_knee: 0.7118, r_ankle_pitch: 0.3788,
    r_ankle_roll: 0.0371}
- beat: 4.125
  pose: {head_pan: -0.0456, head_tilt: -0.2315, l_shoulder_pitch: 0.9357, l_shoulder_roll: 0.5898, l_elbow: 1.0481, r_shoulder_pitch: 1.6118, r_shoulder_roll: -0.2534, r_elbow: 1.9883, l_hip_yaw: 0.0474,
    l_hip_roll: -0.0196, l_hip_pitch: 0.4855, l_knee: 0.6282, l_ankle_pitch: 0.2258, l_ankle_roll: -0.017, r_hip_yaw: 0.0428, r_hip_roll: -0.074, r_hip_pitch: 0.4165, r_knee: 0.7122, r_ankle_pitch: 0.379,
    r_ankle_roll: 0.0375}
- beat: 4.25
  pose: {head_pan: -0.0451, head_tilt: -0.2301, l_shoulder_pitch: 0.9334, l_shoulder_roll: 0.5818, l_elbow: 1.0549, r_shoulder_pitch: 1.612, r_shoulder_roll: -0.2542, r_elbow: 1.9927, l_hip_yaw: 0.0447,
    l_hip_roll: -0.0216, l_hip_pitch: 0.4875, l_knee: 0.626, l_ankle_pitch: 0.2234, l_ankle_roll: -0.0162, r_hip_yaw: 0.0401, r_hip_roll: -0.0759, r_hip_pitch: 0.4194, r_knee: 0.7133, r_ankle_pitch: 0.379,
    r_ankle_roll: 0.0383}
- beat: 4.375
  pose: {head_pan: -0.0442, head_tilt: -0.229, l_shoulder_pitch: 0.9268, l_shoulder_roll: 0.571, l_elbow: 1.0676, r_shoulder_pitch: 1.6099, r_shoulder_roll: -0.2529, r_elbow: 2.0016, l_hip_yaw: 0.0383,
    l_hip_roll: -0.0244, l_hip_pitch: 0.4938, l_knee: 0.6213, l_ankle_pitch: 0.2174, l_ankle_roll: -0.0151, r_hip_yaw: 0.0334, r_hip_roll: -0.0787, r_hip_pitch: 0.4267, r_knee: 0.7148, r_ankle_pitch: 0.3783,
    r_ankle_roll: 0.0394}
- beat: 4.5
  pose: {head_pan: -0.0444, head_tilt: -0.2302, l_shoulder_pitch: 0.9224, l_shoulder_roll: 0.5657, l_elbow: 1.0792, r_shoulder_pitch: 1.6077, r_shoulder_roll: -0.2538, r_elbow: 2.0118, l_hip_yaw: 0.0295,
    l_hip_roll: -0.0202, l_hip_pitch: 0.5026, l_knee: 0.6197, l_ankle_pitch: 0.2125, l_ankle_roll: -0.0166, r_hip_yaw: 0.0243, r_hip_roll: -0.0743, r_hip_pitch: 0.4317, r_knee: 0.7121, r_ankle_pitch: 0.3759,
    r_ankle_roll: 0.0377}
- beat: 4.625
  pose: {head_pan: -0.0448, head_tilt: -0.2312, l_shoulder_pitch: 0.9192, l_shoulder_roll: 0.5608, l_elbow: 1.0872, r_shoulder_pitch: 1.6054, r_shoulder_roll: -0.2559, r_elbow: 2.0138, l_hip_yaw: 0.0174,
    l_hip_roll: -0.0091, l_hip_pitch: 0.5058, l_knee: 0.6247, l_ankle_pitch: 0.2132, l_ankle_roll: -0.0205, r_hip_yaw: 0.0123, r_hip_roll: -0.063, r_hip_pitch: 0.425, r_knee: 0.7067, r_ankle_pitch: 0.3762,
    r_ankle_roll: 0.0336}
- beat: 4.75
  pose: {head_pan: -0.0449, head_tilt: -0.2303, l_shoulder_pitch: 0.908, l_shoulder_roll: 0.5578, l_elbow: 1.0929, r_shoulder_pitch: 1.6023, r_shoulder_roll: -0.2549, r_elbow: 2.0104, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0007, l_hip_pitch: 0.5015, l_knee: 0.6323, l_ankle_pitch: 0.2182, l_ankle_roll: -0.0241, r_hip_yaw: -0.0002, r_hip_roll: -0.053, r_hip_pitch: 0.4101, r_knee: 0.7032, r_ankle_pitch: 0.3807,
    r_ankle_roll: 0.0298}
- beat: 4.875
  pose: {head_pan: -0.045, head_tilt: -0.2285, l_shoulder_pitch: 0.8973, l_shoulder_roll: 0.5564, l_elbow: 1.0945, r_shoulder_pitch: 1.6004, r_shoulder_roll: -0.2534, r_elbow: 2.0088, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0069, l_hip_pitch: 0.4964, l_knee: 0.6382, l_ankle_pitch: 0.2229, l_ankle_roll: -0.0264, r_hip_yaw: -0.0091, r_hip_roll: -0.0469, r_hip_pitch: 0.3976, r_knee: 0.7015, r_ankle_pitch: 0.3851,
    r_ankle_roll: 0.0275}
- beat: 5
  pose: {head_pan: -0.0451, head_tilt: -0.227, l_shoulder_pitch: 0.8903, l_shoulder_roll: 0.5549, l_elbow: 1.0946, r_shoulder_pitch: 1.5996, r_shoulder_roll: -0.2527, r_elbow: 2.0088, l_hip_yaw: -0.0107,
    l_hip_roll: 0.0102, l_hip_pitch: 0.493, l_knee: 0.6418, l_ankle_pitch: 0.2258, l_ankle_roll: -0.0277, r_hip_yaw: -0.0148, r_hip_roll: -0.0436, r_hip_pitch: 0.3896, r_knee: 0.7007, r_ankle_pitch: 0.3881,
    r_ankle_roll: 0.0263}
- beat: 5.125
  pose: {head_pan: -0.0452, head_tilt: -0.2254, l_shoulder_pitch: 0.883, l_shoulder_roll: 0.5526, l_elbow: 1.0939, r_shoulder_pitch: 1.5991, r_shoulder_roll: -0.2522, r_elbow: 2.0095, l_hip_yaw: -0.017,
    l_hip_roll: 0.0133, l_hip_pitch: 0.4895, l_knee: 0.6453, l_ankle_pitch: 0.2286, l_ankle_roll: -0.0289, r_hip_yaw: -0.0209, r_hip_roll: -0.0405, r_hip_pitch: 0.3816, r_knee: 0.7, r_ankle_pitch: 0.3912,
    r_ankle_roll: 0.0251}
- beat: 5.25
  pose: {head_pan: -0.0453, head_tilt: -0.2226, l_shoulder_pitch: 0.8717, l_shoulder_roll: 0.5462, l_elbow: 1.0909, r_shoulder_pitch: 1.5994, r_shoulder_roll: -0.2518, r_elbow: 2.0123, l_hip_yaw: -0.0285,
    l_hip_roll: 0.0176, l_hip_pitch: 0.484, l_knee: 0.6505, l_ankle_pitch: 0.2327, l_ankle_roll: -0.0305, r_hip_yaw: -0.0321, r_hip_roll: -0.0364, r_hip_pitch: 0.3689, r_knee: 0.6993, r_ankle_pitch: 0.3966,
    r_ankle_roll: 0.0236}
- beat: 5.375
  pose: {head_pan: -0.0459, head_tilt: -0.2193, l_shoulder_pitch: 0.8583, l_shoulder_roll: 0.5347, l_elbow: 1.0839, r_shoulder_pitch: 1.6007, r_shoulder_roll: -0.2503, r_elbow: 2.0163, l_hip_yaw: -0.0472,
    l_hip_roll: 0.0215, l_hip_pitch: 0.4778, l_knee: 0.6559, l_ankle_pitch: 0.2364, l_ankle_roll: -0.0321, r_hip_yaw: -0.0504, r_hip_roll: -0.0328, r_hip_pitch: 0.3532, r_knee: 0.6994, r_ankle_pitch: 0.4045,
    r_ankle_roll: 0.0222}
- beat: 5.5
  pose: {head_pan: -0.0475, head_tilt: -0.2181, l_shoulder_pitch: 0.849, l_shoulder_roll: 0.5273, l_elbow: 1.0786, r_shoulder_pitch: 1.5974, r_shoulder_roll: -0.244, r_elbow: 2.0162, l_hip_yaw: -0.0677,
    l_hip_roll: 0.0222, l_hip_pitch: 0.4763, l_knee: 0.6564, l_ankle_pitch: 0.235, l_ankle_roll: -0.0328, r_hip_yaw: -0.0707, r_hip_roll: -0.0325, r_hip_pitch: 0.345, r_knee: 0.7012, r_ankle_pitch: 0.4111,
    r_ankle_roll: 0.022}
- beat: 5.625
  pose: {head_pan: -0.0491, head_tilt: -0.219, l_shoulder_pitch: 0.8543, l_shoulder_roll: 0.5232, l_elbow: 1.0786, r_shoulder_pitch: 1.5921, r_shoulder_roll: -0.2401, r_elbow: 2.012, l_hip_yaw: -0.0841,
    l_hip_roll: 0.0216, l_hip_pitch: 0.4838, l_knee: 0.6511, l_ankle_pitch: 0.2269, l_ankle_roll: -0.033, r_hip_yaw: -0.0874, r_hip_roll: -0.0336, r_hip_pitch: 0.3504, r_knee: 0.7031, r_ankle_pitch: 0.4124,
    r_ankle_roll: 0.0222}
- beat: 5.75
  pose: {head_pan: -0.0492, head_tilt: -0.2194, l_shoulder_pitch: 0.8643, l_shoulder_roll: 0.5171, l_elbow: 1.0812, r_shoulder_pitch: 1.5947, r_shoulder_roll: -0.2393, r_elbow: 2.0047, l_hip_yaw: -0.0951,
    l_hip_roll: 0.0183, l_hip_pitch: 0.4919, l_knee: 0.6435, l_ankle_pitch: 0.2179, l_ankle_roll: -0.0321, r_hip_yaw: -0.0988, r_hip_roll: -0.0372, r_hip_pitch: 0.36, r_knee: 0.7062, r_ankle_pitch: 0.4124,
    r_ankle_roll: 0.0236}
- beat: 5.875
  pose: {head_pan: -0.0488, head_tilt: -0.2192, l_shoulder_pitch: 0.869, l_shoulder_roll: 0.5132, l_elbow: 1.0841, r_shoulder_pitch: 1.5959, r_shoulder_roll: -0.2376, r_elbow: 1.9986, l_hip_yaw: -0.1005,
    l_hip_roll: 0.0151, l_hip_pitch: 0.4957, l_knee: 0.6387, l_ankle_pitch: 0.2127, l_ankle_roll: -0.031, r_hip_yaw: -0.1043, r_hip_roll: -0.0406, r_hip_pitch: 0.3658, r_knee: 0.7088, r_ankle_pitch: 0.4128,
    r_ankle_roll: 0.0248}
- beat: 6
  pose: {head_pan: -0.0487, head_tilt: -0.2191, l_shoulder_pitch: 0.871, l_shoulder_roll: 0.5112, l_elbow: 1.0859, r_shoulder_pitch: 1.5952, r_shoulder_roll: -0.2362, r_elbow: 1.995, l_hip_yaw: -0.1031,
    l_hip_roll: 0.0133, l_hip_pitch: 0.4973, l_knee: 0.6363, l_ankle_pitch: 0.2103, l_ankle_roll: -0.0305, r_hip_yaw: -0.107, r_hip_roll: -0.0425, r_hip_pitch: 0.3686, r_knee: 0.7103, r_ankle_pitch: 0.4131,
    r_ankle_roll: 0.0255}
- beat: 6.125
  pose: {head_pan: -0.0486, head_tilt: -0.2189, l_shoulder_pitch: 0.872, l_shoulder_roll: 0.5097, l_elbow: 1.0873, r_shoulder_pitch: 1.5924, r_shoulder_roll: -0.2348, r_elbow: 1.992, l_hip_yaw: -0.1051,
    l_hip_roll: 0.0119, l_hip_pitch: 0.4982, l_knee: 0.6348, l_ankle_pitch: 0.2087, l_ankle_roll: -0.03, r_hip_yaw: -0.1092, r_hip_roll: -0.044, r_hip_pitch: 0.3701, r_knee: 0.7115, r_ankle_pitch: 0.4135,
    r_ankle_roll: 0.026}
- beat: 6.25
  pose: {head_pan: -0.0488, head_tilt: -0.2187, l_shoulder_pitch: 0.8726, l_shoulder_roll: 0.5077, l_elbow: 1.0886, r_shoulder_pitch: 1.5867, r_shoulder_roll: -0.2331, r_elbow: 1.9883, l_hip_yaw: -0.1083,
    l_hip_roll: 0.0101, l_hip_pitch: 0.4984, l_knee: 0.6332, l_ankle_pitch: 0.2072, l_ankle_roll: -0.0295, r_hip_yaw: -0.1124, r_hip_roll: -0.0459, r_hip_pitch: 0.3708, r_knee: 0.7131, r_ankle_pitch: 0.4147,
    r_ankle_roll: 0.0267}
- beat: 6.375
  pose: {head_pan: -0.0493, head_tilt: -0.2187, l_shoulder_pitch: 0.8705, l_shoulder_roll: 0.5055, l_elbow: 1.0871, r_shoulder_pitch: 1.5812, r_shoulder_roll: -0.2328, r_elbow: 1.9861, l_hip_yaw: -0.1131,
    l_hip_roll: 0.008, l_hip_pitch: 0.4951, l_knee: 0.6336, l_ankle_pitch: 0.208, l_ankle_roll: -0.0288, r_hip_yaw: -0.117, r_hip_roll: -0.0483, r_hip_pitch: 0.3666, r_knee: 0.715, r_ankle_pitch: 0.4179,
    r_ankle_roll: 0.0276}
- beat: 6.5
  pose: {head_pan: -0.0503, head_tilt: -0.2186, l_shoulder_pitch: 0.867, l_shoulder_roll: 0.5054, l_elbow: 1.0827, r_shoulder_pitch: 1.5857, r_shoulder_roll: -0.2334, r_elbow: 1.9846, l_hip_yaw: -0.1193,
    l_hip_roll: 0.0071, l_hip_pitch: 0.487, l_knee: 0.638, l_ankle_pitch: 0.213, l_ankle_roll: -0.0287, r_hip_yaw: -0.1228, r_hip_roll: -0.0495, r_hip_pitch: 0.3545, r_knee: 0.7159, r_ankle_pitch: 0.4236,
    r_ankle_roll: 0.028}
- beat: 6.625
  pose: {head_pan: -0.0513, head_tilt: -0.2183, l_shoulder_pitch: 0.8639, l_shoulder_roll: 0.5048, l_elbow: 1.0815, r_shoulder_pitch: 1.5882, r_shoulder_roll: -0.2327, r_elbow: 1.9835, l_hip_yaw: -0.1256,
    l_hip_roll: 0.0077, l_hip_pitch: 0.4788, l_knee: 0.6436, l_ankle_pitch: 0.2189, l_ankle_roll: -0.0291, r_hip_yaw: -0.1287, r_hip_roll: -0.0491, r_hip_pitch: 0.3409, r_knee: 0.7157, r_ankle_pitch: 0.4289,
    r_ankle_roll: 0.0279}
- beat: 6.75
  pose: {head_pan: -0.0518, head_tilt: -0.2195, l_shoulder_pitch: 0.8574, l_shoulder_roll: 0.5037, l_elbow: 1.0822, r_shoulder_pitch: 1.5828, r_shoulder_roll: -0.2359, r_elbow: 1.9871, l_hip_yaw: -0.1301,
    l_hip_roll: 0.0066, l_hip_pitch: 0.4746, l_knee: 0.6454, l_ankle_pitch: 0.2211, l_ankle_roll: -0.0288, r_hip_yaw: -0.133, r_hip_roll: -0.0506, r_hip_pitch: 0.3346, r_knee: 0.7165, r_ankle_pitch: 0.4323,
    r_ankle_roll: 0.0284}
- beat: 6.875
  pose: {head_pan: -0.0522, head_tilt: -0.2204, l_shoulder_pitch: 0.8548, l_shoulder_roll: 0.5065, l_elbow: 1.081, r_shoulder_pitch: 1.5799, r_shoulder_roll: -0.2414, r_elbow: 1.9917, l_hip_yaw: -0.1322,
    l_hip_roll: 0.006, l_hip_pitch: 0.4739, l_knee: 0.6455, l_ankle_pitch: 0.2212, l_ankle_roll: -0.0286, r_hip_yaw: -0.135, r_hip_roll: -0.0512, r_hip_pitch: 0.3333, r_knee: 0.7169, r_ankle_pitch: 0.4333,
    r_ankle_roll: 0.0287}
- beat: 7
  pose: {head_pan: -0.0525, head_tilt: -0.2205, l_shoulder_pitch: 0.8547, l_shoulder_roll: 0.5101, l_elbow: 1.0799, r_shoulder_pitch: 1.5795, r_shoulder_roll: -0.2452, r_elbow: 1.9944, l_hip_yaw: -0.133,
    l_hip_roll: 0.0062, l_hip_pitch: 0.4744, l_knee: 0.6453, l_ankle_pitch: 0.2209, l_ankle_roll: -0.0287, r_hip_yaw: -0.1358, r_hip_roll: -0.0511, r_hip_pitch: 0.3336, r_knee: 0.7169, r_ankle_pitch: 0.4333,
    r_ankle_roll: 0.0286}
- beat: 7.125
  pose: {head_pan: -0.0527, head_tilt: -0.2203, l_shoulder_pitch: 0.8556, l_shoulder_roll: 0.5148, l_elbow: 1.0791, r_shoulder_pitch: 1.5799, r_shoulder_roll: -0.2487, r_elbow: 1.9966, l_hip_yaw: -0.1333,
    l_hip_roll: 0.0068, l_hip_pitch: 0.4756, l_knee: 0.6449, l_ankle_pitch: 0.2203, l_ankle_roll: -0.029, r_hip_yaw: -0.1362, r_hip_roll: -0.0504, r_hip_pitch: 0.3347, r_knee: 0.7166, r_ankle_pitch: 0.4328,
    r_ankle_roll: 0.0283}
- beat: 7.25
  pose: {head_pan: -0.0531, head_tilt: -0.2198, l_shoulder_pitch: 0.858, l_shoulder_roll: 0.524, l_elbow: 1.0783, r_shoulder_pitch: 1.5812, r_shoulder_roll: -0.2538, r_elbow: 1.9988, l_hip_yaw: -0.1329,
    l_hip_roll: 0.0086, l_hip_pitch: 0.4786, l_knee: 0.6441, l_ankle_pitch: 0.2188, l_ankle_roll: -0.0297, r_hip_yaw: -0.136, r_hip_roll: -0.0487, r_hip_pitch: 0.3379, r_knee: 0.7156, r_ankle_pitch: 0.4311,
    r_ankle_roll: 0.0276}
- beat: 7.375
  pose: {head_pan: -0.0531, head_tilt: -0.2188, l_shoulder_pitch: 0.8617, l_shoulder_roll: 0.5378, l_elbow: 1.0785, r_shoulder_pitch: 1.5832, r_shoulder_roll: -0.26, r_elbow: 1.9994, l_hip_yaw: -0.1309,
    l_hip_roll: 0.012, l_hip_pitch: 0.4844, l_knee: 0.6425, l_ankle_pitch: 0.2161, l_ankle_roll: -0.0309, r_hip_yaw: -0.1342, r_hip_roll: -0.0451, r_hip_pitch: 0.3442, r_knee: 0.7136, r_ankle_pitch: 0.4275,
    r_ankle_roll: 0.0263}
- beat: 7.5
  pose: {head_pan: -0.0521, head_tilt: -0.2156, l_shoulder_pitch: 0.865, l_shoulder_roll: 0.5469, l_elbow: 1.0775, r_shoulder_pitch: 1.5888, r_shoulder_roll: -0.2671, r_elbow: 1.9993, l_hip_yaw: -0.1272,
    l_hip_roll: 0.0143, l_hip_pitch: 0.4893, l_knee: 0.641, l_ankle_pitch: 0.2139, l_ankle_roll: -0.0317, r_hip_yaw: -0.1308, r_hip_roll: -0.0426, r_hip_pitch: 0.3504, r_knee: 0.712, r_ankle_pitch: 0.424,
    r_ankle_roll: 0.0253}
- beat: 7.625
  pose: {head_pan: -0.052, head_tilt: -0.2098, l_shoulder_pitch: 0.8693, l_shoulder_roll: 0.5445, l_elbow: 1.0739, r_shoulder_pitch: 1.5934, r_shoulder_roll: -0.2719, r_elbow: 1.9979, l_hip_yaw: -0.1229,
    l_hip_roll: 0.0148, l_hip_pitch: 0.4877, l_knee: 0.6427, l_ankle_pitch: 0.216, l_ankle_roll: -0.0316, r_hip_yaw: -0.1264, r_hip_roll: -0.0419, r_hip_pitch: 0.349, r_knee: 0.7111, r_ankle_pitch: 0.4233,
    r_ankle_roll: 0.0252}
- beat: 7.75
  pose: {head_pan: -0.0531, head_tilt: -0.2067, l_shoulder_pitch: 0.8738, l_shoulder_roll: 0.5404, l_elbow: 1.0717, r_shoulder_pitch: 1.5898, r_shoulder_roll: -0.2704, r_elbow: 1.993, l_hip_yaw: -0.1206,
    l_hip_roll: 0.016, l_hip_pitch: 0.4817, l_knee: 0.6476, l_ankle_pitch: 0.2214, l_ankle_roll: -0.0319, r_hip_yaw: -0.1238, r_hip_roll: -0.0406, r_hip_pitch: 0.3406, r_knee: 0.7099, r_ankle_pitch: 0.425,
    r_ankle_roll: 0.0247}
- beat: 7.875
  pose: {head_pan: -0.0537, head_tilt: -0.2061, l_shoulder_pitch: 0.8774, l_shoulder_roll: 0.5394, l_elbow: 1.0713, r_shoulder_pitch: 1.5886, r_shoulder_roll: -0.2679, r_elbow: 1.9893, l_hip_yaw: -0.1204,
    l_hip_roll: 0.0167, l_hip_pitch: 0.4773, l_knee: 0.6509, l_ankle_pitch: 0.2251, l_ankle_roll: -0.0322, r_hip_yaw: -0.1233, r_hip_roll: -0.0399, r_hip_pitch: 0.3342, r_knee: 0.7093, r_ankle_pitch: 0.4267,
    r_ankle_roll: 0.0245}
- beat: 8
  pose: {head_pan: -0.0538, head_tilt: -0.2063, l_shoulder_pitch: 0.8794, l_shoulder_roll: 0.5399, l_elbow: 1.0715, r_shoulder_pitch: 1.5895, r_shoulder_roll: -0.2662, r_elbow: 1.9874, l_hip_yaw: -0.1207,
    l_hip_roll: 0.0166, l_hip_pitch: 0.4747, l_knee: 0.6525, l_ankle_pitch: 0.227, l_ankle_roll: -0.0322, r_hip_yaw: -0.1235, r_hip_roll: -0.04, r_hip_pitch: 0.3307, r_knee: 0.7094, r_ankle_pitch: 0.4279,
    r_ankle_roll: 0.0245}
- beat: 8.125
  pose: {head_pan: -0.0538, head_tilt: -0.2067, l_shoulder_pitch: 0.8809, l_shoulder_roll: 0.541, l_elbow: 1.0722, r_shoulder_pitch: 1.591, r_shoulder_roll: -0.2645, r_elbow: 1.9857, l_hip_yaw: -0.121,
    l_hip_roll: 0.0161, l_hip_pitch: 0.472, l_knee: 0.6538, l_ankle_pitch: 0.2288, l_ankle_roll: -0.0321, r_hip_yaw: -0.1237, r_hip_roll: -0.0405, r_hip_pitch: 0.3273, r_knee: 0.7097, r_ankle_pitch: 0.4293,
    r_ankle_roll: 0.0246}
- beat: 8.25
  pose: {head_pan: -0.0534, head_tilt: -0.2075, l_shoulder_pitch: 0.8815, l_shoulder_roll: 0.5447, l_elbow: 1.0746, r_shoulder_pitch: 1.5942, r_shoulder_roll: -0.2617, r_elbow: 1.9836, l_hip_yaw: -0.1214,
    l_hip_roll: 0.0141, l_hip_pitch: 0.4673, l_knee: 0.6552, l_ankle_pitch: 0.2314, l_ankle_roll: -0.0314, r_hip_yaw: -0.1238, r_hip_roll: -0.0426, r_hip_pitch: 0.3224, r_knee: 0.7109, r_ankle_pitch: 0.4319,
    r_ankle_roll: 0.0253}
- beat: 8.375
  pose: {head_pan: -0.0528, head_tilt: -0.2084, l_shoulder_pitch: 0.8775, l_shoulder_roll: 0.5535, l_elbow: 1.0809, r_shoulder_pitch: 1.5937, r_shoulder_roll: -0.2589, r_elbow: 1.9841, l_hip_yaw: -0.1199,
    l_hip_roll: 0.01, l_hip_pitch: 0.4599, l_knee: 0.6567, l_ankle_pitch: 0.2352, l_ankle_roll: -0.0301, r_hip_yaw: -0.1221, r_hip_roll: -0.0467, r_hip_pitch: 0.316, r_knee: 0.7133, r_ankle_pitch: 0.4357,
    r_ankle_roll: 0.0266}
- beat: 8.5
  pose: {head_pan: -0.0525, head_tilt: -0.2089, l_shoulder_pitch: 0.867, l_shoulder_roll: 0.5629, l_elbow: 1.0859, r_shoulder_pitch: 1.5814, r_shoulder_roll: -0.2628, r_elbow: 1.9925, l_hip_yaw: -0.1152,
    l_hip_roll: 0.0065, l_hip_pitch: 0.4525, l_knee: 0.6587, l_ankle_pitch: 0.2397, l_ankle_roll: -0.0288, r_hip_yaw: -0.1171, r_hip_roll: -0.0501, r_hip_pitch: 0.3101, r_knee: 0.715, r_ankle_pitch: 0.4385,
    r_ankle_roll: 0.0277}
- beat: 8.625
  pose: {head_pan: -0.0515, head_tilt: -0.2097, l_shoulder_pitch: 0.8538, l_shoulder_roll: 0.568, l_elbow: 1.0816, r_shoulder_pitch: 1.5747, r_shoulder_roll: -0.2712, r_elbow: 2.0019, l_hip_yaw: -0.1093,
    l_hip_roll: 0.0038, l_hip_pitch: 0.4482, l_knee: 0.6594, l_ankle_pitch: 0.2424, l_ankle_roll: -0.0277, r_hip_yaw: -0.1111, r_hip_roll: -0.0525, r_hip_pitch: 0.3081, r_knee: 0.7162, r_ankle_pitch: 0.4393,
    r_ankle_roll: 0.0286}
- beat: 8.75
  pose: {head_pan: -0.0507, head_tilt: -0.2101, l_shoulder_pitch: 0.8478, l_shoulder_roll: 0.5715, l_elbow: 1.0739, r_shoulder_pitch: 1.5774, r_shoulder_roll: -0.2763, r_elbow: 2.0051, l_hip_yaw: -0.1049,
    l_hip_roll: 0.003, l_hip_pitch: 0.4477, l_knee: 0.659, l_ankle_pitch: 0.2429, l_ankle_roll: -0.0273, r_hip_yaw: -0.1067, r_hip_roll: -0.0531, r_hip_pitch: 0.3095, r_knee: 0.7164, r_ankle_pitch: 0.4385,
    r_ankle_roll: 0.0288}
- beat: 8.875
  pose: {head_pan: -0.0504, head_tilt: -0.21, l_shoulder_pitch: 0.8474, l_shoulder_roll: 0.5728, l_elbow: 1.0698, r_shoulder_pitch: 1.5798, r_shoulder_roll: -0.2784, r_elbow: 2.0053, l_hip_yaw: -0.1031,
    l_hip_roll: 0.0035, l_hip_pitch: 0.4486, l_knee: 0.6587, l_ankle_pitch: 0.2427, l_ankle_roll: -0.0275, r_hip_yaw: -0.1049, r_hip_roll: -0.0526, r_hip_pitch: 0.3111, r_knee: 0.716, r_ankle_pitch: 0.4375,
    r_ankle_roll: 0.0286}
- beat: 9
  pose: {head_pan: -0.0502, head_tilt: -0.2099, l_shoulder_pitch: 0.8479, l_shoulder_roll: 0.5729, l_elbow: 1.0683, r_shoulder_pitch: 1.5808, r_shoulder_roll: -0.2793, r_elbow: 2.0051, l_hip_yaw: -0.1026,
    l_hip_roll: 0.0039, l_hip_pitch: 0.4494, l_knee: 0.6585, l_ankle_pitch: 0.2423, l_ankle_roll: -0.0276, r_hip_yaw: -0.1044, r_hip_roll: -0.0521, r_hip_pitch: 0.312, r_knee: 0.7157, r_ankle_pitch: 0.437,
    r_ankle_roll: 0.0285}
- beat: 9.125
  pose: {head_pan: -0.05, head_tilt: -0.2097, l_shoulder_pitch: 0.8486, l_shoulder_roll: 0.5727, l_elbow: 1.0673, r_shoulder_pitch: 1.5815, r_shoulder_roll: -0.2799, r_elbow: 2.0047, l_hip_yaw: -0.1025,
    l_hip_roll: 0.0043, l_hip_pitch: 0.4503, l_knee: 0.6583, l_ankle_pitch: 0.2418, l_ankle_roll: -0.0277, r_hip_yaw: -0.1044, r_hip_roll: -0.0517, r_hip_pitch: 0.3129, r_knee: 0.7154, r_ankle_pitch: 0.4364,
    r_ankle_roll: 0.0283}
- beat: 9.25
  pose: {head_pan: -0.0497, head_tilt: -0.2093, l_shoulder_pitch: 0.8498, l_shoulder_roll: 0.5718, l_elbow: 1.0671, r_shoulder_pitch: 1.5819, r_shoulder_roll: -0.2802, r_elbow: 2.0038, l_hip_yaw: -0.1035,
    l_hip_roll: 0.0047, l_hip_pitch: 0.4519, l_knee: 0.6577, l_ankle_pitch: 0.2407, l_ankle_roll: -0.0279, r_hip_yaw: -0.1055, r_hip_roll: -0.0513, r_hip_pitch: 0.3143, r_knee: 0.7153, r_ankle_pitch: 0.4359,
    r_ankle_roll: 0.0282}
- beat: 9.375
  pose: {head_pan: -0.0492, head_tilt: -0.2087, l_shoulder_pitch: 0.8512, l_shoulder_roll: 0.5709, l_elbow: 1.0676, r_shoulder_pitch: 1.5817, r_shoulder_roll: -0.2798, r_elbow: 2.0029, l_hip_yaw: -0.1072,
    l_hip_roll: 0.0048, l_hip_pitch: 0.4544, l_knee: 0.6562, l_ankle_pitch: 0.2385, l_ankle_roll: -0.028, r_hip_yaw: -0.1093, r_hip_roll: -0.0514, r_hip_pitch: 0.3164, r_knee: 0.7155, r_ankle_pitch: 0.4358,
    r_ankle_roll: 0.0282}
- beat: 9.5
  pose: {head_pan: -0.0491, head_tilt: -0.2083, l_shoulder_pitch: 0.8533, l_shoulder_roll: 0.5718, l_elbow: 1.0679, r_shoulder_pitch: 1.5804, r_shoulder_roll: -0.2793, r_elbow: 2.0022, l_hip_yaw: -0.114,
    l_hip_roll: 0.005, l_hip_pitch: 0.4577, l_knee: 0.6544, l_ankle_pitch: 0.2354, l_ankle_roll: -0.0283, r_hip_yaw: -0.1162, r_hip_roll: -0.0515, r_hip_pitch: 0.3184, r_knee: 0.7158, r_ankle_pitch: 0.4362,
    r_ankle_roll: 0.0282}
- beat: 9.625
  pose: {head_pan: -0.0489, head_tilt: -0.2087, l_shoulder_pitch: 0.8556, l_shoulder_roll: 0.574, l_elbow: 1.0677, r_shoulder_pitch: 1.5798, r_shoulder_roll: -0.2795, r_elbow: 2.0017, l_hip_yaw: -0.1225,
    l_hip_roll: 0.0061, l_hip_pitch: 0.461, l_knee: 0.6532, l_ankle_pitch: 0.2326, l_ankle_roll: -0.029, r_hip_yaw: -0.1248, r_hip_roll: -0.0507, r_hip_pitch: 0.3192, r_knee: 0.7158, r_ankle_pitch: 0.437,
    r_ankle_roll: 0.0279}
- beat: 9.75
  pose: {head_pan: -0.0486, head_tilt: -0.2089, l_shoulder_pitch: 0.8571, l_shoulder_roll: 0.5757, l_elbow: 1.0677, r_shoulder_pitch: 1.5806, r_shoulder_roll: -0.2793, r_elbow: 2.0013, l_hip_yaw: -0.1304,
    l_hip_roll: 0.0078, l_hip_pitch: 0.4637, l_knee: 0.6527, l_ankle_pitch: 0.2305, l_ankle_roll: -0.0298, r_hip_yaw: -0.1328, r_hip_roll: -0.0494, r_hip_pitch: 0.3192, r_knee: 0.7154, r_ankle_pitch: 0.4377,
    r_ankle_roll: 0.0274}
- beat: 9.875
  pose: {head_pan: -0.0483, head_tilt: -0.209, l_shoulder_pitch: 0.858, l_shoulder_roll: 0.5768, l_elbow: 1.0678, r_shoulder_pitch: 1.5814, r_shoulder_roll: -0.2788, r_elbow: 2.0012, l_hip_yaw: -0.1357,
    l_hip_roll: 0.0095, l_hip_pitch: 0.4656, l_knee: 0.6527, l_ankle_pitch: 0.2292, l_ankle_roll: -0.0306, r_hip_yaw: -0.1381, r_hip_roll: -0.0479, r_hip_pitch: 0.3189, r_knee: 0.7147, r_ankle_pitch: 0.438,
    r_ankle_roll: 0.0269}
- beat: 10
  pose: {head_pan: -0.0482, head_tilt: -0.209, l_shoulder_pitch: 0.8587, l_shoulder_roll: 0.5776, l_elbow: 1.0677, r_shoulder_pitch: 1.5818, r_shoulder_roll: -0.2783, r_elbow: 2.0011, l_hip_yaw: -0.1389,
    l_hip_roll: 0.0108, l_hip_pitch: 0.4669, l_knee: 0.6528, l_ankle_pitch: 0.2285, l_ankle_roll: -0.0312, r_hip_yaw: -0.1414, r_hip_roll: -0.0467, r_hip_pitch: 0.3187, r_knee: 0.7142, r_ankle_pitch: 0.4381,
    r_ankle_roll: 0.0264}
- beat: 10.125
  pose: {head_pan: -0.0481, head_tilt: -0.2091, l_shoulder_pitch: 0.8595, l_shoulder_roll: 0.5785, l_elbow: 1.0676, r_shoulder_pitch: 1.5821, r_shoulder_roll: -0.2778, r_elbow: 2.001, l_hip_yaw: -0.1422,
    l_hip_roll: 0.0124, l_hip_pitch: 0.4682, l_knee: 0.653, l_ankle_pitch: 0.2278, l_ankle_roll: -0.0319, r_hip_yaw: -0.1447, r_hip_roll: -0.0453, r_hip_pitch: 0.3184, r_knee: 0.7135, r_ankle_pitch: 0.4382,
    r_ankle_roll: 0.0259}
- beat: 10.25
  pose: {head_pan: -0.0478, head_tilt: -0.2093, l_shoulder_pitch: 0.8607, l_shoulder_roll: 0.58, l_elbow: 1.0673, r_shoulder_pitch: 1.5827, r_shoulder_roll: -0.2769, r_elbow: 2.0008, l_hip_yaw: -0.148,
    l_hip_roll: 0.0153, l_hip_pitch: 0.4705, l_knee: 0.6535, l_ankle_pitch: 0.2268, l_ankle_roll: -0.0331, r_hip_yaw: -0.1505, r_hip_roll: -0.0427, r_hip_pitch: 0.3177, r_knee: 0.7122, r_ankle_pitch: 0.4383,
    r_ankle_roll: 0.025}
- beat: 10.375
  pose: {head_pan: -0.0468, head_tilt: -0.2095, l_shoulder_pitch: 0.863, l_shoulder_roll: 0.5823, l_elbow: 1.0665, r_shoulder_pitch: 1.5841, r_shoulder_roll: -0.2758, r_elbow: 2.0003, l_hip_yaw: -0.1574,
    l_hip_roll: 0.0201, l_hip_pitch: 0.4742, l_knee: 0.6545, l_ankle_pitch: 0.2251, l_ankle_roll: -0.0351, r_hip_yaw: -0.16, r_hip_roll: -0.0384, r_hip_pitch: 0.3165, r_knee: 0.7101, r_ankle_pitch: 0.4385,
    r_ankle_roll: 0.0234}
- beat: 10.5
  pose: {head_pan: -0.0449, head_tilt: -0.2093, l_shoulder_pitch: 0.8688, l_shoulder_roll: 0.585, l_elbow: 1.0648, r_shoulder_pitch: 1.5879, r_shoulder_roll: -0.275, r_elbow: 1.9998, l_hip_yaw: -0.1689,
    l_hip_roll: 0.026, l_hip_pitch: 0.4792, l_knee: 0.6552, l_ankle_pitch: 0.2227, l_ankle_roll: -0.0377, r_hip_yaw: -0.1716, r_hip_roll: -0.0331, r_hip_pitch: 0.3157, r_knee: 0.7076, r_ankle_pitch: 0.4386,
    r_ankle_roll: 0.0215}
- beat: 10.625
  pose: {head_pan: -0.0433, head_tilt: -0.209, l_shoulder_pitch: 0.8789, l_shoulder_roll: 0.5885, l_elbow: 1.0631, r_shoulder_pitch: 1.5947, r_shoulder_roll: -0.2748, r_elbow: 1.9994, l_hip_yaw: -0.1778,
    l_hip_roll: 0.0312, l_hip_pitch: 0.4845, l_knee: 0.6551, l_ankle_pitch: 0.2198, l_ankle_roll: -0.0399, r_hip_yaw: -0.1807, r_hip_roll: -0.0285, r_hip_pitch: 0.3169, r_knee: 0.7056, r_ankle_pitch: 0.4379,
    r_ankle_roll: 0.0199}
- beat: 10.75
  pose: {head_pan: -0.0422, head_tilt: -0.2087, l_shoulder_pitch: 0.8884, l_shoulder_roll: 0.5916, l_elbow: 1.062, r_shoulder_pitch: 1.6012, r_shoulder_roll: -0.2748, r_elbow: 1.9995, l_hip_yaw: -0.182,
    l_hip_roll: 0.034, l_hip_pitch: 0.4882, l_knee: 0.6543, l_ankle_pitch: 0.2176, l_ankle_roll: -0.0411, r_hip_yaw: -0.1851, r_hip_roll: -0.026, r_hip_pitch: 0.3188, r_knee: 0.7045, r_ankle_pitch: 0.4371,
    r_ankle_roll: 0.019}
- beat: 10.875
  pose: {head_pan: -0.0417, head_tilt: -0.2083, l_shoulder_pitch: 0.8952, l_shoulder_roll: 0.5935, l_elbow: 1.0617, r_shoulder_pitch: 1.6059, r_shoulder_roll: -0.2758, r_elbow: 2.0006, l_hip_yaw: -0.183,
    l_hip_roll: 0.0353, l_hip_pitch: 0.4902, l_knee: 0.6538, l_ankle_pitch: 0.2164, l_ankle_roll: -0.0416, r_hip_yaw: -0.1862, r_hip_roll: -0.0248, r_hip_pitch: 0.3204, r_knee: 0.704, r_ankle_pitch: 0.4364,
    r_ankle_roll: 0.0185}
- beat: 11
  pose: {head_pan: -0.0414, head_tilt: -0.2079, l_shoulder_pitch: 0.8995, l_shoulder_roll: 0.5945, l_elbow: 1.0617, r_shoulder_pitch: 1.609, r_shoulder_roll: -0.2769, r_elbow: 2.0017, l_hip_yaw: -0.1831,
    l_hip_roll: 0.0359, l_hip_pitch: 0.4912, l_knee: 0.6535, l_ankle_pitch: 0.2159, l_ankle_roll: -0.0418, r_hip_yaw: -0.1863, r_hip_roll: -0.0241, r_hip_pitch: 0.3214, r_knee: 0.7037, r_ankle_pitch: 0.4358,
    r_ankle_roll: 0.0183}
- beat: 11.125
  pose: {head_pan: -0.0413, head_tilt: -0.2075, l_shoulder_pitch: 0.9035, l_shoulder_roll: 0.5952, l_elbow: 1.0618, r_shoulder_pitch: 1.6118, r_shoulder_roll: -0.2781, r_elbow: 2.0028, l_hip_yaw: -0.1825,
    l_hip_roll: 0.0364, l_hip_pitch: 0.4919, l_knee: 0.6533, l_ankle_pitch: 0.2156, l_ankle_roll: -0.0419, r_hip_yaw: -0.1857, r_hip_roll: -0.0236, r_hip_pitch: 0.3224, r_knee: 0.7035, r_ankle_pitch: 0.4353,
    r_ankle_roll: 0.0181}
- beat: 11.25
  pose: {head_pan: -0.0414, head_tilt: -0.2069, l_shoulder_pitch: 0.9091, l_shoulder_roll: 0.5961, l_elbow: 1.0621, r_shoulder_pitch: 1.6153, r_shoulder_roll: -0.28, r_elbow: 2.0045, l_hip_yaw: -0.1801,
    l_hip_roll: 0.0367, l_hip_pitch: 0.4925, l_knee: 0.6532, l_ankle_pitch: 0.2156, l_ankle_roll: -0.0419, r_hip_yaw: -0.1833, r_hip_roll: -0.0231, r_hip_pitch: 0.3237, r_knee: 0.7031, r_ankle_pitch: 0.4343,
    r_ankle_roll: 0.018}
- beat: 11.375
  pose: {head_pan: -0.0418, head_tilt: -0.207, l_shoulder_pitch: 0.9121, l_shoulder_roll: 0.5974, l_elbow: 1.0626, r_shoulder_pitch: 1.6151, r_shoulder_roll: -0.2812, r_elbow: 2.0058, l_hip_yaw: -0.1712,
    l_hip_roll: 0.036, l_hip_pitch: 0.491, l_knee: 0.6539, l_ankle_pitch: 0.2175, l_ankle_roll: -0.0414, r_hip_yaw: -0.1745, r_hip_roll: -0.0233, r_hip_pitch: 0.3247, r_knee: 0.7027, r_ankle_pitch: 0.4325,
    r_ankle_roll: 0.018}
- beat: 11.5
  pose: {head_pan: -0.0427, head_tilt: -0.2073, l_shoulder_pitch: 0.9118, l_shoulder_roll: 0.6008, l_elbow: 1.062, r_shoulder_pitch: 1.6127, r_shoulder_roll: -0.2818, r_elbow: 2.0078, l_hip_yaw: -0.1513,
    l_hip_roll: 0.0346, l_hip_pitch: 0.4867, l_knee: 0.6562, l_ankle_pitch: 0.2226, l_ankle_roll: -0.0403, r_hip_yaw: -0.1544, r_hip_roll: -0.0236, r_hip_pitch: 0.3258, r_knee: 0.7016, r_ankle_pitch: 0.429,
    r_ankle_roll: 0.0179}
- beat: 11.625
  pose: {head_pan: -0.0436, head_tilt: -0.2067, l_shoulder_pitch: 0.9135, l_shoulder_roll: 0.6017, l_elbow: 1.0611, r_shoulder_pitch: 1.6147, r_shoulder_roll: -0.2849, r_elbow: 2.0085, l_hip_yaw: -0.1241,
    l_hip_roll: 0.0328, l_hip_pitch: 0.4801, l_knee: 0.6597, l_ankle_pitch: 0.2302, l_ankle_roll: -0.0388, r_hip_yaw: -0.127, r_hip_roll: -0.024, r_hip_pitch: 0.3263, r_knee: 0.7002, r_ankle_pitch: 0.4244,
    r_ankle_roll: 0.0181}
- beat: 11.75
  pose: {head_pan: -0.0437, head_tilt: -0.2051, l_shoulder_pitch: 0.9101, l_shoulder_roll: 0.5975, l_elbow: 1.067, r_shoulder_pitch: 1.6154, r_shoulder_roll: -0.2876, r_elbow: 2.0063, l_hip_yaw: -0.099,
    l_hip_roll: 0.0277, l_hip_pitch: 0.4717, l_knee: 0.6617, l_ankle_pitch: 0.2371, l_ankle_roll: -0.0362, r_hip_yaw: -0.1016, r_hip_roll: -0.0281, r_hip_pitch: 0.3264, r_knee: 0.7012, r_ankle_pitch: 0.4218,
    r_ankle_roll: 0.0197}
- beat: 11.875
  pose: {head_pan: -0.0436, head_tilt: -0.2026, l_shoulder_pitch: 0.905, l_shoulder_roll: 0.5935, l_elbow: 1.0752, r_shoulder_pitch: 1.6143, r_shoulder_roll: -0.2888, r_elbow: 2.0052, l_hip_yaw: -0.0815,
    l_hip_roll: 0.0228, l_hip_pitch: 0.4655, l_knee: 0.6621, l_ankle_pitch: 0.2414, l_ankle_roll: -0.0339, r_hip_yaw: -0.0839, r_hip_roll: -0.0324, r_hip_pitch: 0.3272, r_knee: 0.7028, r_ankle_pitch: 0.4204,
    r_ankle_roll: 0.0214}
- beat: 12
  pose: {head_pan: -0.0437, head_tilt: -0.2004, l_shoulder_pitch: 0.9021, l_shoulder_roll: 0.5911, l_elbow: 1.0812, r_shoulder_pitch: 1.6131, r_shoulder_roll: -0.2897, r_elbow: 2.0054, l_hip_yaw: -0.0705,
    l_hip_roll: 0.0197, l_hip_pitch: 0.462, l_knee: 0.662, l_ankle_pitch: 0.2437, l_ankle_roll: -0.0324, r_hip_yaw: -0.0729, r_hip_roll: -0.0353, r_hip_pitch: 0.3283, r_knee: 0.7038, r_ankle_pitch: 0.4194,
    r_ankle_roll: 0.0226}
- beat: 12.125
  pose: {head_pan: -0.0438, head_tilt: -0.1979, l_shoulder_pitch: 0.9, l_shoulder_roll: 0.5889, l_elbow: 1.0871, r_shoulder_pitch: 1.6118, r_shoulder_roll: -0.2908, r_elbow: 2.006, l_hip_yaw: -0.0595, l_hip_roll: 0.0167,
    l_hip_pitch: 0.4589, l_knee: 0.6617, l_ankle_pitch: 0.2459, l_ankle_roll: -0.0311, r_hip_yaw: -0.0619, r_hip_roll: -0.038, r_hip_pitch: 0.3297, r_knee: 0.7048, r_ankle_pitch: 0.4182, r_ankle_roll: 0.0237}
- beat: 12.25
  pose: {head_pan: -0.0441, head_tilt: -0.1933, l_shoulder_pitch: 0.8993, l_shoulder_roll: 0.5857, l_elbow: 1.0962, r_shoulder_pitch: 1.6098, r_shoulder_roll: -0.2929, r_elbow: 2.0076, l_hip_yaw: -0.041,
    l_hip_roll: 0.0122, l_hip_pitch: 0.4547, l_knee: 0.661, l_ankle_pitch: 0.2489, l_ankle_roll: -0.029, r_hip_yaw: -0.0433, r_hip_roll: -0.0422, r_hip_pitch: 0.3332, r_knee: 0.7063, r_ankle_pitch: 0.4156,
    r_ankle_roll: 0.0255}
- beat: 12.375
  pose: {head_pan: -0.0443, head_tilt: -0.187, l_shoulder_pitch: 0.905, l_shoulder_roll: 0.5819, l_elbow: 1.1059, r_shoulder_pitch: 1.6082, r_shoulder_roll: -0.2954, r_elbow: 2.0081, l_hip_yaw: -0.0128,
    l_hip_roll: 0.006, l_hip_pitch: 0.4506, l_knee: 0.6591, l_ankle_pitch: 0.2522, l_ankle_roll: -0.0261, r_hip_yaw: -0.0152, r_hip_roll: -0.0481, r_hip_pitch: 0.3411, r_knee: 0.7079, r_ankle_pitch: 0.4105,
    r_ankle_roll: 0.028}
- beat: 12.5
  pose: {head_pan: -0.0436, head_tilt: -0.1841, l_shoulder_pitch: 0.9168, l_shoulder_roll: 0.5779, l_elbow: 1.1148, r_shoulder_pitch: 1.6081, r_shoulder_roll: -0.2956, r_elbow: 2.0054, l_hip_yaw: 0.0188,
    l_hip_roll: 0.0009, l_hip_pitch: 0.4498, l_knee: 0.6566, l_ankle_pitch: 0.2542, l_ankle_roll: -0.0237, r_hip_yaw: 0.0162, r_hip_roll: -0.0532, r_hip_pitch: 0.3532, r_knee: 0.7081, r_ankle_pitch: 0.4024,
    r_ankle_roll: 0.0304}
- beat: 12.625
  pose: {head_pan: -0.0429, head_tilt: -0.1854, l_shoulder_pitch: 0.929, l_shoulder_roll: 0.5753, l_elbow: 1.1217, r_shoulder_pitch: 1.6068, r_shoulder_roll: -0.2975, r_elbow: 2.004, l_hip_yaw: 0.0437,
    l_hip_roll: 0.002, l_hip_pitch: 0.4522, l_knee: 0.657, l_ankle_pitch: 0.2563, l_ankle_roll: -0.0237, r_hip_yaw: 0.0409, r_hip_roll: -0.0523, r_hip_pitch: 0.3624, r_knee: 0.7047, r_ankle_pitch: 0.3938,
    r_ankle_roll: 0.0307}
- beat: 12.75
  pose: {head_pan: -0.0421, head_tilt: -0.1871, l_shoulder_pitch: 0.9337, l_shoulder_roll: 0.5698, l_elbow: 1.1227, r_shoulder_pitch: 1.6038, r_shoulder_roll: -0.3006, r_elbow: 2.0028, l_hip_yaw: 0.0562,
    l_hip_roll: 0.0064, l_hip_pitch: 0.4515, l_knee: 0.6608, l_ankle_pitch: 0.2603, l_ankle_roll: -0.025, r_hip_yaw: 0.0534, r_hip_roll: -0.0481, r_hip_pitch: 0.3624, r_knee: 0.701, r_ankle_pitch: 0.3897,
    r_ankle_roll: 0.0296}
- beat: 12.875
  pose: {head_pan: -0.0417, head_tilt: -0.1877, l_shoulder_pitch: 0.933, l_shoulder_roll: 0.5641, l_elbow: 1.1215, r_shoulder_pitch: 1.6029, r_shoulder_roll: -0.3025, r_elbow: 2.0022, l_hip_yaw: 0.0607,
    l_hip_roll: 0.0093, l_hip_pitch: 0.4487, l_knee: 0.664, l_ankle_pitch: 0.2639, l_ankle_roll: -0.0258, r_hip_yaw: 0.0581, r_hip_roll: -0.0452, r_hip_pitch: 0.3588, r_knee: 0.6994, r_ankle_pitch: 0.3893,
    r_ankle_roll: 0.0287}
- beat: 13
  pose: {head_pan: -0.0415, head_tilt: -0.1877, l_shoulder_pitch: 0.9315, l_shoulder_roll: 0.5605, l_elbow: 1.1201, r_shoulder_pitch: 1.603, r_shoulder_roll: -0.3034, r_elbow: 2.0022, l_hip_yaw: 0.0621,
    l_hip_roll: 0.0109, l_hip_pitch: 0.4464, l_knee: 0.6661, l_ankle_pitch: 0.2662, l_ankle_roll: -0.0263, r_hip_yaw: 0.0596, r_hip_roll: -0.0437, r_hip_pitch: 0.3555, r_knee: 0.6988, r_ankle_pitch: 0.3898,
    r_ankle_roll: 0.0283}
- beat: 13.125
  pose: {head_pan: -0.0413, head_tilt: -0.1876, l_shoulder_pitch: 0.9297, l_shoulder_roll: 0.5568, l_elbow: 1.1185, r_shoulder_pitch: 1.6033, r_shoulder_roll: -0.304, r_elbow: 2.0025, l_hip_yaw: 0.0628,
    l_hip_roll: 0.0123, l_hip_pitch: 0.4438, l_knee: 0.6681, l_ankle_pitch: 0.2685, l_ankle_roll: -0.0267, r_hip_yaw: 0.0604, r_hip_roll: -0.0423, r_hip_pitch: 0.352, r_knee: 0.6984, r_ankle_pitch: 0.3907,
    r_ankle_roll: 0.0279}
- beat: 13.25
  pose: {head_pan: -0.0412, head_tilt: -0.1869, l_shoulder_pitch: 0.9269, l_shoulder_roll: 0.5513, l_elbow: 1.1152, r_shoulder_pitch: 1.6036, r_shoulder_roll: -0.3044, r_elbow: 2.0039, l_hip_yaw: 0.0621,
    l_hip_roll: 0.0143, l_hip_pitch: 0.4396, l_knee: 0.6712, l_ankle_pitch: 0.2719, l_ankle_roll: -0.0274, r_hip_yaw: 0.0599, r_hip_roll: -0.0402, r_hip_pitch: 0.3458, r_knee: 0.6982, r_ankle_pitch: 0.3928,
    r_ankle_roll: 0.0272}
- beat: 13.375
  pose: {head_pan: -0.041, head_tilt: -0.1859, l_shoulder_pitch: 0.926, l_shoulder_roll: 0.5453, l_elbow: 1.1096, r_shoulder_pitch: 1.6032, r_shoulder_roll: -0.303, r_elbow: 2.0069, l_hip_yaw: 0.0574, l_hip_roll: 0.0168,
    l_hip_pitch: 0.4359, l_knee: 0.6742, l_ankle_pitch: 0.2747, l_ankle_roll: -0.0282, r_hip_yaw: 0.0555, r_hip_roll: -0.0377, r_hip_pitch: 0.3387, r_knee: 0.698, r_ankle_pitch: 0.3956, r_ankle_roll: 0.0263}
- beat: 13.5
  pose: {head_pan: -0.0406, head_tilt: -0.1867, l_shoulder_pitch: 0.9367, l_shoulder_roll: 0.5405, l_elbow: 1.1038, r_shoulder_pitch: 1.606, r_shoulder_roll: -0.2992, r_elbow: 2.0101, l_hip_yaw: 0.0485,
    l_hip_roll: 0.0174, l_hip_pitch: 0.4413, l_knee: 0.6725, l_ankle_pitch: 0.2705, l_ankle_roll: -0.0286, r_hip_yaw: 0.0463, r_hip_roll: -0.0369, r_hip_pitch: 0.3416, r_knee: 0.6974, r_ankle_pitch: 0.3952,
    r_ankle_roll: 0.0258}
- beat: 13.625
  pose: {head_pan: -0.0411, head_tilt: -0.1911, l_shoulder_pitch: 0.9549, l_shoulder_roll: 0.5401, l_elbow: 1.0989, r_shoulder_pitch: 1.6097, r_shoulder_roll: -0.2971, r_elbow: 2.0115, l_hip_yaw: 0.0422,
    l_hip_roll: 0.0192, l_hip_pitch: 0.4544, l_knee: 0.6685, l_ankle_pitch: 0.2625, l_ankle_roll: -0.0293, r_hip_yaw: 0.0396, r_hip_roll: -0.0349, r_hip_pitch: 0.3529, r_knee: 0.6946, r_ankle_pitch: 0.39,
    r_ankle_roll: 0.0249}
- beat: 13.75
  pose: {head_pan: -0.0415, head_tilt: -0.1947, l_shoulder_pitch: 0.966, l_shoulder_roll: 0.5424, l_elbow: 1.0959, r_shoulder_pitch: 1.6075, r_shoulder_roll: -0.2971, r_elbow: 2.0104, l_hip_yaw: 0.0416,
    l_hip_roll: 0.0241, l_hip_pitch: 0.4635, l_knee: 0.6681, l_ankle_pitch: 0.2589, l_ankle_roll: -0.031, r_hip_yaw: 0.0386, r_hip_roll: -0.03, r_hip_pitch: 0.3598, r_knee: 0.6903, r_ankle_pitch: 0.3848,
    r_ankle_roll: 0.0231}
- beat: 13.875
  pose: {head_pan: -0.0415, head_tilt: -0.1961, l_shoulder_pitch: 0.9687, l_shoulder_roll: 0.5429, l_elbow: 1.0952, r_shoulder_pitch: 1.6049, r_shoulder_roll: -0.2976, r_elbow: 2.0092, l_hip_yaw: 0.0434,
    l_hip_roll: 0.0273, l_hip_pitch: 0.4671, l_knee: 0.669, l_ankle_pitch: 0.2584, l_ankle_roll: -0.0322, r_hip_yaw: 0.0404, r_hip_roll: -0.0268, r_hip_pitch: 0.3622, r_knee: 0.6877, r_ankle_pitch: 0.382,
    r_ankle_roll: 0.022}
- beat: 14
  pose: {head_pan: -0.0414, head_tilt: -0.1966, l_shoulder_pitch: 0.9687, l_shoulder_roll: 0.5428, l_elbow: 1.0948, r_shoulder_pitch: 1.6037, r_shoulder_roll: -0.2982, r_elbow: 2.0088, l_hip_yaw: 0.0454,
    l_hip_roll: 0.0289, l_hip_pitch: 0.4682, l_knee: 0.6698, l_ankle_pitch: 0.2587, l_ankle_roll: -0.0327, r_hip_yaw: 0.0423, r_hip_roll: -0.0252, r_hip_pitch: 0.363, r_knee: 0.6864, r_ankle_pitch: 0.3806,
    r_ankle_roll: 0.0215}
- beat: 14.125
  pose: {head_pan: -0.0413, head_tilt: -0.1969, l_shoulder_pitch: 0.9678, l_shoulder_roll: 0.5426, l_elbow: 1.0942, r_shoulder_pitch: 1.6032, r_shoulder_roll: -0.299, r_elbow: 2.0087, l_hip_yaw: 0.0479,
    l_hip_roll: 0.0301, l_hip_pitch: 0.4687, l_knee: 0.6706, l_ankle_pitch: 0.2594, l_ankle_roll: -0.0331, r_hip_yaw: 0.0448, r_hip_roll: -0.024, r_hip_pitch: 0.3634, r_knee: 0.6853, r_ankle_pitch: 0.3795,
    r_ankle_roll: 0.0212}
- beat: 14.25
  pose: {head_pan: -0.0412, head_tilt: -0.1967, l_shoulder_pitch: 0.9654, l_shoulder_roll: 0.5433, l_elbow: 1.0915, r_shoulder_pitch: 1.6049, r_shoulder_roll: -0.3004, r_elbow: 2.0091, l_hip_yaw: 0.0539,
    l_hip_roll: 0.0312, l_hip_pitch: 0.4678, l_knee: 0.6719, l_ankle_pitch: 0.2612, l_ankle_roll: -0.0334, r_hip_yaw: 0.0508, r_hip_roll: -0.0231, r_hip_pitch: 0.3634, r_knee: 0.6843, r_ankle_pitch: 0.378,
    r_ankle_roll: 0.021}
- beat: 14.375
  pose: {head_pan: -0.0423, head_tilt: -0.1956, l_shoulder_pitch: 0.9622, l_shoulder_roll: 0.5481, l_elbow: 1.0848, r_shoulder_pitch: 1.6102, r_shoulder_roll: -0.3012, r_elbow: 2.0094, l_hip_yaw: 0.0676,
    l_hip_roll: 0.0303, l_hip_pitch: 0.4627, l_knee: 0.6735, l_ankle_pitch: 0.2657, l_ankle_roll: -0.033, r_hip_yaw: 0.0646, r_hip_roll: -0.0243, r_hip_pitch: 0.3625, r_knee: 0.6844, r_ankle_pitch: 0.3769,
    r_ankle_roll: 0.0216}
- beat: 14.5
  pose: {head_pan: -0.0456, head_tilt: -0.1947, l_shoulder_pitch: 0.9586, l_shoulder_roll: 0.5612, l_elbow: 1.0807, r_shoulder_pitch: 1.6127, r_shoulder_roll: -0.2994, r_elbow: 2.0086, l_hip_yaw: 0.0902,
    l_hip_roll: 0.0257, l_hip_pitch: 0.4533, l_knee: 0.6743, l_ankle_pitch: 0.2721, l_ankle_roll: -0.0315, r_hip_yaw: 0.0874, r_hip_roll: -0.0295, r_hip_pitch: 0.362, r_knee: 0.6868, r_ankle_pitch: 0.3759,
    r_ankle_roll: 0.0238}
- beat: 14.625
  pose: {head_pan: -0.0491, head_tilt: -0.1957, l_shoulder_pitch: 0.9581, l_shoulder_roll: 0.5752, l_elbow: 1.0821, r_shoulder_pitch: 1.6046, r_shoulder_roll: -0.2984, r_elbow: 2.0084, l_hip_yaw: 0.1128,
    l_hip_roll: 0.0207, l_hip_pitch: 0.4473, l_knee: 0.6733, l_ankle_pitch: 0.2761, l_ankle_roll: -0.0298, r_hip_yaw: 0.11, r_hip_roll: -0.0354, r_hip_pitch: 0.3656, r_knee: 0.6887, r_ankle_pitch: 0.3733,
    r_ankle_roll: 0.0263}
- beat: 14.75
  pose: {head_pan: -0.0505, head_tilt: -0.1973, l_shoulder_pitch: 0.9579, l_shoulder_roll: 0.5811, l_elbow: 1.0845, r_shoulder_pitch: 1.5973, r_shoulder_roll: -0.3014, r_elbow: 2.0105, l_hip_yaw: 0.1258,
    l_hip_roll: 0.0161, l_hip_pitch: 0.4463, l_knee: 0.671, l_ankle_pitch: 0.2764, l_ankle_roll: -0.0282, r_hip_yaw: 0.1229, r_hip_roll: -0.0405, r_hip_pitch: 0.3711, r_knee: 0.69, r_ankle_pitch: 0.3706,
    r_ankle_roll: 0.0285}
- beat: 14.875
  pose: {head_pan: -0.0503, head_tilt: -0.1976, l_shoulder_pitch: 0.9565, l_shoulder_roll: 0.5834, l_elbow: 1.0861, r_shoulder_pitch: 1.5985, r_shoulder_roll: -0.304, r_elbow: 2.0119, l_hip_yaw: 0.1312,
    l_hip_roll: 0.0114, l_hip_pitch: 0.4467, l_knee: 0.668, l_ankle_pitch: 0.275, l_ankle_roll: -0.0265, r_hip_yaw: 0.1281, r_hip_roll: -0.0454, r_hip_pitch: 0.3759, r_knee: 0.6917, r_ankle_pitch: 0.3695,
    r_ankle_roll: 0.0304}
- beat: 15
  pose: {head_pan: -0.0499, head_tilt: -0.1976, l_shoulder_pitch: 0.9553, l_shoulder_roll: 0.5851, l_elbow: 1.0871, r_shoulder_pitch: 1.6007, r_shoulder_roll: -0.305, r_elbow: 2.0124, l_hip_yaw: 0.1337,
    l_hip_roll: 0.0083, l_hip_pitch: 0.4473, l_knee: 0.6659, l_ankle_pitch: 0.2737, l_ankle_roll: -0.0254, r_hip_yaw: 0.1306, r_hip_roll: -0.0487, r_hip_pitch: 0.379, r_knee: 0.6928, r_ankle_pitch: 0.3689,
    r_ankle_roll: 0.0316}
- beat: 15.125
  pose: {head_pan: -0.0496, head_tilt: -0.1976, l_shoulder_pitch: 0.9544, l_shoulder_roll: 0.5884, l_elbow: 1.0879, r_shoulder_pitch: 1.6031, r_shoulder_roll: -0.3048, r_elbow: 2.0123, l_hip_yaw: 0.1359,
    l_hip_roll: 0.0056, l_hip_pitch: 0.4485, l_knee: 0.6639, l_ankle_pitch: 0.2722, l_ankle_roll: -0.0246, r_hip_yaw: 0.1327, r_hip_roll: -0.0514, r_hip_pitch: 0.3825, r_knee: 0.6936, r_ankle_pitch: 0.368,
    r_ankle_roll: 0.0326}
- beat: 15.25
  pose: {head_pan: -0.0493, head_tilt: -0.1982, l_shoulder_pitch: 0.9538, l_shoulder_roll: 0.5952, l_elbow: 1.0885, r_shoulder_pitch: 1.6052, r_shoulder_roll: -0.3032, r_elbow: 2.0111, l_hip_yaw: 0.1392,
    l_hip_roll: 0.0025, l_hip_pitch: 0.4513, l_knee: 0.6611, l_ankle_pitch: 0.2698, l_ankle_roll: -0.0236, r_hip_yaw: 0.1358, r_hip_roll: -0.0547, r_hip_pitch: 0.3882, r_knee: 0.694, r_ankle_pitch: 0.366,
    r_ankle_roll: 0.0337}
- beat: 15.375
  pose: {head_pan: -0.0494, head_tilt: -0.2011, l_shoulder_pitch: 0.9566, l_shoulder_roll: 0.6034, l_elbow: 1.0842, r_shoulder_pitch: 1.6044, r_shoulder_roll: -0.3016, r_elbow: 2.0076, l_hip_yaw: 0.1406,
    l_hip_roll: 0.0028, l_hip_pitch: 0.4553, l_knee: 0.6601, l_ankle_pitch: 0.2679, l_ankle_roll: -0.0239, r_hip_yaw: 0.137, r_hip_roll: -0.0544, r_hip_pitch: 0.3925, r_knee: 0.6927, r_ankle_pitch: 0.3634,
    r_ankle_roll: 0.0335}
- beat: 15.5
  pose: {head_pan: -0.0489, head_tilt: -0.2048, l_shoulder_pitch: 0.957, l_shoulder_roll: 0.6006, l_elbow: 1.0772, r_shoulder_pitch: 1.6056, r_shoulder_roll: -0.307, r_elbow: 2.0032, l_hip_yaw: 0.1306,
    l_hip_roll: 0.0079, l_hip_pitch: 0.4528, l_knee: 0.6637, l_ankle_pitch: 0.27, l_ankle_roll: -0.0255, r_hip_yaw: 0.1273, r_hip_roll: -0.0489, r_hip_pitch: 0.3842, r_knee: 0.6919, r_ankle_pitch: 0.3669,
    r_ankle_roll: 0.0313}
- beat: 15.625
  pose: {head_pan: -0.0474, head_tilt: -0.2043, l_shoulder_pitch: 0.9484, l_shoulder_roll: 0.5973, l_elbow: 1.0771, r_shoulder_pitch: 1.6043, r_shoulder_roll: -0.3104, r_elbow: 2.0021, l_hip_yaw: 0.1099,
    l_hip_roll: 0.015, l_hip_pitch: 0.4432, l_knee: 0.6706, l_ankle_pitch: 0.2757, l_ankle_roll: -0.028, r_hip_yaw: 0.1072, r_hip_roll: -0.041, r_hip_pitch: 0.3641, r_knee: 0.693, r_ankle_pitch: 0.3772,
    r_ankle_roll: 0.028}
- beat: 15.75
  pose: {head_pan: -0.0461, head_tilt: -0.2017, l_shoulder_pitch: 0.9431, l_shoulder_roll: 0.5979, l_elbow: 1.0731, r_shoulder_pitch: 1.5979, r_shoulder_roll: -0.3095, r_elbow: 2.0053, l_hip_yaw: 0.0899,
    l_hip_roll: 0.0215, l_hip_pitch: 0.4356, l_knee: 0.6769, l_ankle_pitch: 0.2803, l_ankle_roll: -0.0305, r_hip_yaw: 0.0877, r_hip_roll: -0.0338, r_hip_pitch: 0.3463, r_knee: 0.6935, r_ankle_pitch: 0.3861,
    r_ankle_roll: 0.0249}
- beat: 15.875
  pose: {head_pan: -0.0455, head_tilt: -0.2, l_shoulder_pitch: 0.942, l_shoulder_roll: 0.5987, l_elbow: 1.0682, r_shoulder_pitch: 1.5939, r_shoulder_roll: -0.3086, r_elbow: 2.0081, l_hip_yaw: 0.0779, l_hip_roll: 0.0252,
    l_hip_pitch: 0.4321, l_knee: 0.6804, l_ankle_pitch: 0.2824, l_ankle_roll: -0.0319, r_hip_yaw: 0.076, r_hip_roll: -0.0298, r_hip_pitch: 0.3368, r_knee: 0.6935, r_ankle_pitch: 0.3908, r_ankle_roll: 0.0231}
- beat: 16
  pose: {head_pan: -0.0452, head_tilt: -0.1992, l_shoulder_pitch: 0.9418, l_shoulder_roll: 0.5992, l_elbow: 1.0655, r_shoulder_pitch: 1.5923, r_shoulder_roll: -0.3082, r_elbow: 2.0096, l_hip_yaw: 0.0722,
    l_hip_roll: 0.0269, l_hip_pitch: 0.4307, l_knee: 0.6819, l_ankle_pitch: 0.2833, l_ankle_roll: -0.0326, r_hip_yaw: 0.0705, r_hip_roll: -0.028, r_hip_pitch: 0.3325, r_knee: 0.6934, r_ankle_pitch: 0.393,
    r_ankle_roll: 0.0223}
