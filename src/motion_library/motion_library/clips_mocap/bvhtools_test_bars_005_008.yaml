# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_005_008
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 5-8, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0433, head_tilt: -0.1518, l_shoulder_pitch: 0.7095, l_shoulder_roll: 0.7197, l_elbow: 0.7817, r_shoulder_pitch: 1.1979, r_shoulder_roll: -0.2396, r_elbow: 1.9613, l_hip_yaw: -0.0671,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4658, l_knee: 0.6438, l_ankle_pitch: 0.2439, l_ankle_roll: -0.0383, r_hip_yaw: -0.0713, r_hip_roll: -0.0449, r_hip_pitch: 0.3813, r_knee: 0.7082, r_ankle_pitch: 0.3929,
    r_ankle_roll: 0.0252}
- beat: 0.125
  pose: {head_pan: -0.0428, head_tilt: -0.1531, l_shoulder_pitch: 0.7254, l_shoulder_roll: 0.7309, l_elbow: 0.7878, r_shoulder_pitch: 1.2215, r_shoulder_roll: -0.2419, r_elbow: 1.9731, l_hip_yaw: -0.0652,
    l_hip_roll: 0.016, l_hip_pitch: 0.4618, l_knee: 0.6441, l_ankle_pitch: 0.2457, l_ankle_roll: -0.0375, r_hip_yaw: -0.0692, r_hip_roll: -0.0474, r_hip_pitch: 0.3787, r_knee: 0.7099, r_ankle_pitch: 0.3947,
    r_ankle_roll: 0.026}
- beat: 0.25
  pose: {head_pan: -0.042, head_tilt: -0.1558, l_shoulder_pitch: 0.7496, l_shoulder_roll: 0.75, l_elbow: 0.7977, r_shoulder_pitch: 1.2579, r_shoulder_roll: -0.2444, r_elbow: 1.9902, l_hip_yaw: -0.0614,
    l_hip_roll: 0.0121, l_hip_pitch: 0.4552, l_knee: 0.6446, l_ankle_pitch: 0.2488, l_ankle_roll: -0.0363, r_hip_yaw: -0.0651, r_hip_roll: -0.0512, r_hip_pitch: 0.3747, r_knee: 0.7127, r_ankle_pitch: 0.3975,
    r_ankle_roll: 0.0271}
- beat: 0.375
  pose: {head_pan: -0.041, head_tilt: -0.1612, l_shoulder_pitch: 0.7779, l_shoulder_roll: 0.7794, l_elbow: 0.8138, r_shoulder_pitch: 1.2923, r_shoulder_roll: -0.2449, r_elbow: 2.0036, l_hip_yaw: -0.0536,
    l_hip_roll: 0.0063, l_hip_pitch: 0.4453, l_knee: 0.6453, l_ankle_pitch: 0.2536, l_ankle_roll: -0.0345, r_hip_yaw: -0.057, r_hip_roll: -0.0569, r_hip_pitch: 0.3692, r_knee: 0.7168, r_ankle_pitch: 0.4012,
    r_ankle_roll: 0.0288}
- beat: 0.5
  pose: {head_pan: -0.0403, head_tilt: -0.1681, l_shoulder_pitch: 0.7971, l_shoulder_roll: 0.8103, l_elbow: 0.8362, r_shoulder_pitch: 1.3037, r_shoulder_roll: -0.2454, r_elbow: 2.0107, l_hip_yaw: -0.0422,
    l_hip_roll: -0.0011, l_hip_pitch: 0.4331, l_knee: 0.6459, l_ankle_pitch: 0.2596, l_ankle_roll: -0.032, r_hip_yaw: -0.0452, r_hip_roll: -0.0642, r_hip_pitch: 0.3634, r_knee: 0.7218, r_ankle_pitch: 0.4053,
    r_ankle_roll: 0.0312}
- beat: 0.625
  pose: {head_pan: -0.04, head_tilt: -0.1733, l_shoulder_pitch: 0.8028, l_shoulder_roll: 0.833, l_elbow: 0.8549, r_shoulder_pitch: 1.3006, r_shoulder_roll: -0.2493, r_elbow: 2.0135, l_hip_yaw: -0.0294,
    l_hip_roll: -0.0089, l_hip_pitch: 0.4224, l_knee: 0.6456, l_ankle_pitch: 0.2646, l_ankle_roll: -0.0292, r_hip_yaw: -0.032, r_hip_roll: -0.072, r_hip_pitch: 0.36, r_knee: 0.7269, r_ankle_pitch: 0.4084,
    r_ankle_roll: 0.0339}
- beat: 0.75
  pose: {head_pan: -0.0396, head_tilt: -0.1781, l_shoulder_pitch: 0.8067, l_shoulder_roll: 0.8482, l_elbow: 0.8597, r_shoulder_pitch: 1.3068, r_shoulder_roll: -0.2543, r_elbow: 2.0104, l_hip_yaw: -0.0182,
    l_hip_roll: -0.0146, l_hip_pitch: 0.4156, l_knee: 0.6448, l_ankle_pitch: 0.2677, l_ankle_roll: -0.0272, r_hip_yaw: -0.0206, r_hip_roll: -0.0777, r_hip_pitch: 0.3594, r_knee: 0.7304, r_ankle_pitch: 0.4096,
    r_ankle_roll: 0.036}
- beat: 0.875
  pose: {head_pan: -0.0392, head_tilt: -0.1823, l_shoulder_pitch: 0.8112, l_shoulder_roll: 0.8572, l_elbow: 0.858, r_shoulder_pitch: 1.3187, r_shoulder_roll: -0.2577, r_elbow: 2.0057, l_hip_yaw: -0.0108,
    l_hip_roll: -0.0176, l_hip_pitch: 0.4125, l_knee: 0.6442, l_ankle_pitch: 0.2691, l_ankle_roll: -0.0261, r_hip_yaw: -0.0132, r_hip_roll: -0.0807, r_hip_pitch: 0.3602, r_knee: 0.7321, r_ankle_pitch: 0.4096,
    r_ankle_roll: 0.0371}
- beat: 1
  pose: {head_pan: -0.0389, head_tilt: -0.185, l_shoulder_pitch: 0.8143, l_shoulder_roll: 0.8621, l_elbow: 0.8566, r_shoulder_pitch: 1.3278, r_shoulder_roll: -0.2597, r_elbow: 2.0024, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0191, l_hip_pitch: 0.4111, l_knee: 0.6437, l_ankle_pitch: 0.2698, l_ankle_roll: -0.0255, r_hip_yaw: -0.0089, r_hip_roll: -0.0823, r_hip_pitch: 0.361, r_knee: 0.733, r_ankle_pitch: 0.4093,
    r_ankle_roll: 0.0377}
- beat: 1.125
  pose: {head_pan: -0.0386, head_tilt: -0.1879, l_shoulder_pitch: 0.8175, l_shoulder_roll: 0.8661, l_elbow: 0.8559, r_shoulder_pitch: 1.338, r_shoulder_roll: -0.2618, r_elbow: 1.9991, l_hip_yaw: -0.0026,
    l_hip_roll: -0.0205, l_hip_pitch: 0.4103, l_knee: 0.6432, l_ankle_pitch: 0.2702, l_ankle_roll: -0.025, r_hip_yaw: -0.0049, r_hip_roll: -0.0836, r_hip_pitch: 0.3621, r_knee: 0.7336, r_ankle_pitch: 0.4089,
    r_ankle_roll: 0.0382}
- beat: 1.25
  pose: {head_pan: -0.038, head_tilt: -0.1924, l_shoulder_pitch: 0.8223, l_shoulder_roll: 0.8709, l_elbow: 0.8569, r_shoulder_pitch: 1.3557, r_shoulder_roll: -0.2655, r_elbow: 1.9943, l_hip_yaw: 0.0037,
    l_hip_roll: -0.0224, l_hip_pitch: 0.4096, l_knee: 0.6423, l_ankle_pitch: 0.2706, l_ankle_roll: -0.0242, r_hip_yaw: 0.0013, r_hip_roll: -0.0855, r_hip_pitch: 0.3646, r_knee: 0.7343, r_ankle_pitch: 0.4077,
    r_ankle_roll: 0.039}
- beat: 1.375
  pose: {head_pan: -0.0372, head_tilt: -0.1976, l_shoulder_pitch: 0.8281, l_shoulder_roll: 0.8722, l_elbow: 0.8647, r_shoulder_pitch: 1.381, r_shoulder_roll: -0.2719, r_elbow: 1.9898, l_hip_yaw: 0.0123,
    l_hip_roll: -0.0243, l_hip_pitch: 0.4111, l_knee: 0.6407, l_ankle_pitch: 0.2699, l_ankle_roll: -0.0233, r_hip_yaw: 0.0097, r_hip_roll: -0.0875, r_hip_pitch: 0.37, r_knee: 0.7344, r_ankle_pitch: 0.4048,
    r_ankle_roll: 0.0399}
- beat: 1.5
  pose: {head_pan: -0.0363, head_tilt: -0.2018, l_shoulder_pitch: 0.8373, l_shoulder_roll: 0.8667, l_elbow: 0.8724, r_shoulder_pitch: 1.4087, r_shoulder_roll: -0.2784, r_elbow: 1.9882, l_hip_yaw: 0.0219,
    l_hip_roll: -0.0257, l_hip_pitch: 0.4163, l_knee: 0.6382, l_ankle_pitch: 0.2674, l_ankle_roll: -0.0225, r_hip_yaw: 0.019, r_hip_roll: -0.0889, r_hip_pitch: 0.3795, r_knee: 0.7332, r_ankle_pitch: 0.3994,
    r_ankle_roll: 0.0408}
- beat: 1.625
  pose: {head_pan: -0.036, head_tilt: -0.2056, l_shoulder_pitch: 0.8509, l_shoulder_roll: 0.8606, l_elbow: 0.8675, r_shoulder_pitch: 1.4341, r_shoulder_roll: -0.279, r_elbow: 1.9884, l_hip_yaw: 0.0322,
    l_hip_roll: -0.0262, l_hip_pitch: 0.423, l_knee: 0.6356, l_ankle_pitch: 0.2645, l_ankle_roll: -0.0221, r_hip_yaw: 0.0289, r_hip_roll: -0.0895, r_hip_pitch: 0.3903, r_knee: 0.7311, r_ankle_pitch: 0.3928,
    r_ankle_roll: 0.0413}
- beat: 1.75
  pose: {head_pan: -0.0366, head_tilt: -0.2079, l_shoulder_pitch: 0.8595, l_shoulder_roll: 0.8586, l_elbow: 0.8596, r_shoulder_pitch: 1.4508, r_shoulder_roll: -0.2751, r_elbow: 1.9898, l_hip_yaw: 0.0414,
    l_hip_roll: -0.026, l_hip_pitch: 0.4274, l_knee: 0.6344, l_ankle_pitch: 0.2631, l_ankle_roll: -0.0222, r_hip_yaw: 0.0378, r_hip_roll: -0.0893, r_hip_pitch: 0.3977, r_knee: 0.7291, r_ankle_pitch: 0.3877,
    r_ankle_roll: 0.0413}
- beat: 1.875
  pose: {head_pan: -0.0372, head_tilt: -0.2086, l_shoulder_pitch: 0.8615, l_shoulder_roll: 0.859, l_elbow: 0.8563, r_shoulder_pitch: 1.459, r_shoulder_roll: -0.2716, r_elbow: 1.9916, l_hip_yaw: 0.0475,
    l_hip_roll: -0.0253, l_hip_pitch: 0.4295, l_knee: 0.6342, l_ankle_pitch: 0.2629, l_ankle_roll: -0.0224, r_hip_yaw: 0.0438, r_hip_roll: -0.0888, r_hip_pitch: 0.4014, r_knee: 0.7276, r_ankle_pitch: 0.3847,
    r_ankle_roll: 0.0412}
- beat: 2
  pose: {head_pan: -0.0376, head_tilt: -0.2087, l_shoulder_pitch: 0.861, l_shoulder_roll: 0.8599, l_elbow: 0.8556, r_shoulder_pitch: 1.4627, r_shoulder_roll: -0.2695, r_elbow: 1.9932, l_hip_yaw: 0.051,
    l_hip_roll: -0.0247, l_hip_pitch: 0.4305, l_knee: 0.6343, l_ankle_pitch: 0.263, l_ankle_roll: -0.0226, r_hip_yaw: 0.0472, r_hip_roll: -0.0882, r_hip_pitch: 0.4031, r_knee: 0.7266, r_ankle_pitch: 0.383,
    r_ankle_roll: 0.041}
- beat: 2.125
  pose: {head_pan: -0.038, head_tilt: -0.2087, l_shoulder_pitch: 0.8602, l_shoulder_roll: 0.8609, l_elbow: 0.8556, r_shoulder_pitch: 1.466, r_shoulder_roll: -0.2675, r_elbow: 1.995, l_hip_yaw: 0.0543, l_hip_roll: -0.0239,
    l_hip_pitch: 0.4315, l_knee: 0.6345, l_ankle_pitch: 0.2632, l_ankle_roll: -0.0229, r_hip_yaw: 0.0504, r_hip_roll: -0.0874, r_hip_pitch: 0.4046, r_knee: 0.7256, r_ankle_pitch: 0.3814, r_ankle_roll: 0.0407}
- beat: 2.25
  pose: {head_pan: -0.0388, head_tilt: -0.2085, l_shoulder_pitch: 0.8584, l_shoulder_roll: 0.8622, l_elbow: 0.8569, r_shoulder_pitch: 1.4703, r_shoulder_roll: -0.2649, r_elbow: 1.9988, l_hip_yaw: 0.0591,
    l_hip_roll: -0.0223, l_hip_pitch: 0.4333, l_knee: 0.635, l_ankle_pitch: 0.2635, l_ankle_roll: -0.0235, r_hip_yaw: 0.0551, r_hip_roll: -0.0858, r_hip_pitch: 0.4069, r_knee: 0.7236, r_ankle_pitch: 0.3787,
    r_ankle_roll: 0.0402}
- beat: 2.375
  pose: {head_pan: -0.0404, head_tilt: -0.2079, l_shoulder_pitch: 0.8594, l_shoulder_roll: 0.861, l_elbow: 0.86, r_shoulder_pitch: 1.475, r_shoulder_roll: -0.2631, r_elbow: 2.0054, l_hip_yaw: 0.063, l_hip_roll: -0.0187,
    l_hip_pitch: 0.4368, l_knee: 0.6362, l_ankle_pitch: 0.2636, l_ankle_roll: -0.0247, r_hip_yaw: 0.059, r_hip_roll: -0.0822, r_hip_pitch: 0.4094, r_knee: 0.7202, r_ankle_pitch: 0.3751, r_ankle_roll: 0.039}
- beat: 2.5
  pose: {head_pan: -0.0419, head_tilt: -0.2074, l_shoulder_pitch: 0.8699, l_shoulder_roll: 0.8527, l_elbow: 0.8626, r_shoulder_pitch: 1.4788, r_shoulder_roll: -0.2635, r_elbow: 2.0099, l_hip_yaw: 0.0584,
    l_hip_roll: -0.0129, l_hip_pitch: 0.4421, l_knee: 0.6379, l_ankle_pitch: 0.2622, l_ankle_roll: -0.0266, r_hip_yaw: 0.0542, r_hip_roll: -0.0763, r_hip_pitch: 0.41, r_knee: 0.7161, r_ankle_pitch: 0.3727,
    r_ankle_roll: 0.0369}
- beat: 2.625
  pose: {head_pan: -0.0416, head_tilt: -0.2066, l_shoulder_pitch: 0.882, l_shoulder_roll: 0.8422, l_elbow: 0.8655, r_shoulder_pitch: 1.4844, r_shoulder_roll: -0.2625, r_elbow: 2.0094, l_hip_yaw: 0.0418,
    l_hip_roll: -0.007, l_hip_pitch: 0.4479, l_knee: 0.6389, l_ankle_pitch: 0.2589, l_ankle_roll: -0.0287, r_hip_yaw: 0.0375, r_hip_roll: -0.0699, r_hip_pitch: 0.408, r_knee: 0.7135, r_ankle_pitch: 0.3736,
    r_ankle_roll: 0.0345}
- beat: 2.75
  pose: {head_pan: -0.0405, head_tilt: -0.2055, l_shoulder_pitch: 0.8853, l_shoulder_roll: 0.8388, l_elbow: 0.8689, r_shoulder_pitch: 1.4915, r_shoulder_roll: -0.2589, r_elbow: 2.0099, l_hip_yaw: 0.0211,
    l_hip_roll: -0.0028, l_hip_pitch: 0.4528, l_knee: 0.6386, l_ankle_pitch: 0.2548, l_ankle_roll: -0.0303, r_hip_yaw: 0.0167, r_hip_roll: -0.0656, r_hip_pitch: 0.4052, r_knee: 0.7128, r_ankle_pitch: 0.3768,
    r_ankle_roll: 0.0325}
- beat: 2.875
  pose: {head_pan: -0.0398, head_tilt: -0.2048, l_shoulder_pitch: 0.8833, l_shoulder_roll: 0.8402, l_elbow: 0.8711, r_shoulder_pitch: 1.4967, r_shoulder_roll: -0.2556, r_elbow: 2.0118, l_hip_yaw: 0.0059,
    l_hip_roll: -0.0005, l_hip_pitch: 0.4559, l_knee: 0.6379, l_ankle_pitch: 0.2518, l_ankle_roll: -0.0314, r_hip_yaw: 0.0015, r_hip_roll: -0.0631, r_hip_pitch: 0.4032, r_knee: 0.7128, r_ankle_pitch: 0.3795,
    r_ankle_roll: 0.0314}
- beat: 3
  pose: {head_pan: -0.0393, head_tilt: -0.2046, l_shoulder_pitch: 0.8807, l_shoulder_roll: 0.8424, l_elbow: 0.8721, r_shoulder_pitch: 1.4999, r_shoulder_roll: -0.2533, r_elbow: 2.0133, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0008, l_hip_pitch: 0.4577, l_knee: 0.6374, l_ankle_pitch: 0.2499, l_ankle_roll: -0.0321, r_hip_yaw: -0.0082, r_hip_roll: -0.0619, r_hip_pitch: 0.4019, r_knee: 0.713, r_ankle_pitch: 0.3814,
    r_ankle_roll: 0.0308}
- beat: 3.125
  pose: {head_pan: -0.0389, head_tilt: -0.2043, l_shoulder_pitch: 0.8773, l_shoulder_roll: 0.8452, l_elbow: 0.8729, r_shoulder_pitch: 1.5031, r_shoulder_roll: -0.2509, r_elbow: 2.0148, l_hip_yaw: -0.0136,
    l_hip_roll: 0.0021, l_hip_pitch: 0.4595, l_knee: 0.6369, l_ankle_pitch: 0.2479, l_ankle_roll: -0.0327, r_hip_yaw: -0.0181, r_hip_roll: -0.0606, r_hip_pitch: 0.4006, r_knee: 0.7133, r_ankle_pitch: 0.3834,
    r_ankle_roll: 0.0301}
- beat: 3.25
  pose: {head_pan: -0.0383, head_tilt: -0.2041, l_shoulder_pitch: 0.8703, l_shoulder_roll: 0.8516, l_elbow: 0.8731, r_shoulder_pitch: 1.5087, r_shoulder_roll: -0.2464, r_elbow: 2.0171, l_hip_yaw: -0.0309,
    l_hip_roll: 0.0041, l_hip_pitch: 0.4626, l_knee: 0.6357, l_ankle_pitch: 0.2444, l_ankle_roll: -0.0339, r_hip_yaw: -0.0354, r_hip_roll: -0.0588, r_hip_pitch: 0.3983, r_knee: 0.714, r_ankle_pitch: 0.387,
    r_ankle_roll: 0.0291}
- beat: 3.375
  pose: {head_pan: -0.0375, head_tilt: -0.2039, l_shoulder_pitch: 0.8591, l_shoulder_roll: 0.8633, l_elbow: 0.8706, r_shoulder_pitch: 1.5173, r_shoulder_roll: -0.2385, r_elbow: 2.0186, l_hip_yaw: -0.0588,
    l_hip_roll: 0.0073, l_hip_pitch: 0.4671, l_knee: 0.6339, l_ankle_pitch: 0.239, l_ankle_roll: -0.0357, r_hip_yaw: -0.0634, r_hip_roll: -0.056, r_hip_pitch: 0.3944, r_knee: 0.7152, r_ankle_pitch: 0.3931,
    r_ankle_roll: 0.0277}
- beat: 3.5
  pose: {head_pan: -0.0374, head_tilt: -0.2038, l_shoulder_pitch: 0.8496, l_shoulder_roll: 0.8751, l_elbow: 0.8657, r_shoulder_pitch: 1.5273, r_shoulder_roll: -0.2292, r_elbow: 2.0165, l_hip_yaw: -0.0945,
    l_hip_roll: 0.0119, l_hip_pitch: 0.4723, l_knee: 0.6323, l_ankle_pitch: 0.2326, l_ankle_roll: -0.0384, r_hip_yaw: -0.0992, r_hip_roll: -0.0524, r_hip_pitch: 0.3882, r_knee: 0.7165, r_ankle_pitch: 0.401,
    r_ankle_roll: 0.026}
- beat: 3.625
  pose: {head_pan: -0.0374, head_tilt: -0.2033, l_shoulder_pitch: 0.8436, l_shoulder_roll: 0.8811, l_elbow: 0.8687, r_shoulder_pitch: 1.5364, r_shoulder_roll: -0.224, r_elbow: 2.0129, l_hip_yaw: -0.1316,
    l_hip_roll: 0.0171, l_hip_pitch: 0.4773, l_knee: 0.6311, l_ankle_pitch: 0.2264, l_ankle_roll: -0.0413, r_hip_yaw: -0.1364, r_hip_roll: -0.0487, r_hip_pitch: 0.3811, r_knee: 0.7175, r_ankle_pitch: 0.4091,
    r_ankle_roll: 0.0247}
- beat: 3.75
  pose: {head_pan: -0.037, head_tilt: -0.2026, l_shoulder_pitch: 0.8388, l_shoulder_roll: 0.8821, l_elbow: 0.8796, r_shoulder_pitch: 1.5418, r_shoulder_roll: -0.2221, r_elbow: 2.0108, l_hip_yaw: -0.162,
    l_hip_roll: 0.0218, l_hip_pitch: 0.4817, l_knee: 0.6303, l_ankle_pitch: 0.2213, l_ankle_roll: -0.0438, r_hip_yaw: -0.1669, r_hip_roll: -0.0456, r_hip_pitch: 0.3752, r_knee: 0.718, r_ankle_pitch: 0.4155,
    r_ankle_roll: 0.0238}
- beat: 3.875
  pose: {head_pan: -0.0366, head_tilt: -0.202, l_shoulder_pitch: 0.8348, l_shoulder_roll: 0.8819, l_elbow: 0.8898, r_shoulder_pitch: 1.5443, r_shoulder_roll: -0.2211, r_elbow: 2.0103, l_hip_yaw: -0.1814,
    l_hip_roll: 0.0253, l_hip_pitch: 0.4848, l_knee: 0.63, l_ankle_pitch: 0.2181, l_ankle_roll: -0.0456, r_hip_yaw: -0.1864, r_hip_roll: -0.0433, r_hip_pitch: 0.3715, r_knee: 0.718, r_ankle_pitch: 0.4194,
    r_ankle_roll: 0.0232}
- beat: 4
  pose: {head_pan: -0.0363, head_tilt: -0.2015, l_shoulder_pitch: 0.8317, l_shoulder_roll: 0.882, l_elbow: 0.8968, r_shoulder_pitch: 1.5456, r_shoulder_roll: -0.2204, r_elbow: 2.0103, l_hip_yaw: -0.1927,
    l_hip_roll: 0.0276, l_hip_pitch: 0.4867, l_knee: 0.6298, l_ankle_pitch: 0.2162, l_ankle_roll: -0.0468, r_hip_yaw: -0.1978, r_hip_roll: -0.0418, r_hip_pitch: 0.3695, r_knee: 0.7179, r_ankle_pitch: 0.4215,
    r_ankle_roll: 0.0228}
- beat: 4.125
  pose: {head_pan: -0.0359, head_tilt: -0.201, l_shoulder_pitch: 0.8281, l_shoulder_roll: 0.8824, l_elbow: 0.9045, r_shoulder_pitch: 1.5469, r_shoulder_roll: -0.2195, r_elbow: 2.0105, l_hip_yaw: -0.2039,
    l_hip_roll: 0.03, l_hip_pitch: 0.4887, l_knee: 0.6296, l_ankle_pitch: 0.2143, l_ankle_roll: -0.048, r_hip_yaw: -0.2091, r_hip_roll: -0.0402, r_hip_pitch: 0.3675, r_knee: 0.7177, r_ankle_pitch: 0.4236,
    r_ankle_roll: 0.0224}
- beat: 4.25
  pose: {head_pan: -0.0354, head_tilt: -0.2, l_shoulder_pitch: 0.82, l_shoulder_roll: 0.8845, l_elbow: 0.9191, r_shoulder_pitch: 1.5495, r_shoulder_roll: -0.2172, r_elbow: 2.011, l_hip_yaw: -0.222, l_hip_roll: 0.0347,
    l_hip_pitch: 0.4925, l_knee: 0.6294, l_ankle_pitch: 0.2111, l_ankle_roll: -0.0503, r_hip_yaw: -0.2273, r_hip_roll: -0.0369, r_hip_pitch: 0.3646, r_knee: 0.717, r_ankle_pitch: 0.4266, r_ankle_roll: 0.0215}
- beat: 4.375
  pose: {head_pan: -0.0348, head_tilt: -0.1984, l_shoulder_pitch: 0.8033, l_shoulder_roll: 0.8917, l_elbow: 0.9435, r_shoulder_pitch: 1.5541, r_shoulder_roll: -0.2127, r_elbow: 2.0115, l_hip_yaw: -0.2482,
    l_hip_roll: 0.0432, l_hip_pitch: 0.499, l_knee: 0.6293, l_ankle_pitch: 0.2064, l_ankle_roll: -0.0543, r_hip_yaw: -0.2538, r_hip_roll: -0.0305, r_hip_pitch: 0.3608, r_knee: 0.715, r_ankle_pitch: 0.4302,
    r_ankle_roll: 0.0197}
- beat: 4.5
  pose: {head_pan: -0.0346, head_tilt: -0.1976, l_shoulder_pitch: 0.7825, l_shoulder_roll: 0.9029, l_elbow: 0.9681, r_shoulder_pitch: 1.5576, r_shoulder_roll: -0.2092, r_elbow: 2.0116, l_hip_yaw: -0.2776,
    l_hip_roll: 0.0554, l_hip_pitch: 0.5067, l_knee: 0.6302, l_ankle_pitch: 0.2016, l_ankle_roll: -0.0598, r_hip_yaw: -0.2836, r_hip_roll: -0.0211, r_hip_pitch: 0.3559, r_knee: 0.7116, r_ankle_pitch: 0.4338,
    r_ankle_roll: 0.017}
- beat: 4.625
  pose: {head_pan: -0.0343, head_tilt: -0.1977, l_shoulder_pitch: 0.7719, l_shoulder_roll: 0.9109, l_elbow: 0.9775, r_shoulder_pitch: 1.559, r_shoulder_roll: -0.2098, r_elbow: 2.0119, l_hip_yaw: -0.3044,
    l_hip_roll: 0.0672, l_hip_pitch: 0.5134, l_knee: 0.6315, l_ankle_pitch: 0.1977, l_ankle_roll: -0.0651, r_hip_yaw: -0.3108, r_hip_roll: -0.0122, r_hip_pitch: 0.3507, r_knee: 0.7083, r_ankle_pitch: 0.437,
    r_ankle_roll: 0.0145}
- beat: 4.75
  pose: {head_pan: -0.0337, head_tilt: -0.1981, l_shoulder_pitch: 0.7703, l_shoulder_roll: 0.9143, l_elbow: 0.9772, r_shoulder_pitch: 1.5601, r_shoulder_roll: -0.2109, r_elbow: 2.0121, l_hip_yaw: -0.3236,
    l_hip_roll: 0.0754, l_hip_pitch: 0.518, l_knee: 0.632, l_ankle_pitch: 0.1947, l_ankle_roll: -0.0689, r_hip_yaw: -0.3302, r_hip_roll: -0.0062, r_hip_pitch: 0.3473, r_knee: 0.7063, r_ankle_pitch: 0.4394,
    r_ankle_roll: 0.0129}
- beat: 4.875
  pose: {head_pan: -0.0334, head_tilt: -0.1984, l_shoulder_pitch: 0.7711, l_shoulder_roll: 0.9154, l_elbow: 0.9765, r_shoulder_pitch: 1.5608, r_shoulder_roll: -0.2112, r_elbow: 2.0119, l_hip_yaw: -0.3345,
    l_hip_roll: 0.0801, l_hip_pitch: 0.5207, l_knee: 0.6322, l_ankle_pitch: 0.1928, l_ankle_roll: -0.0711, r_hip_yaw: -0.3413, r_hip_roll: -0.0027, r_hip_pitch: 0.3456, r_knee: 0.7053, r_ankle_pitch: 0.4408,
    r_ankle_roll: 0.012}
- beat: 5
  pose: {head_pan: -0.0331, head_tilt: -0.1985, l_shoulder_pitch: 0.772, l_shoulder_roll: 0.9157, l_elbow: 0.9762, r_shoulder_pitch: 1.5612, r_shoulder_roll: -0.2113, r_elbow: 2.0118, l_hip_yaw: -0.3406,
    l_hip_roll: 0.0829, l_hip_pitch: 0.5223, l_knee: 0.6323, l_ankle_pitch: 0.1917, l_ankle_roll: -0.0724, r_hip_yaw: -0.3474, r_hip_roll: -0.0007, r_hip_pitch: 0.3447, r_knee: 0.7047, r_ankle_pitch: 0.4415,
    r_ankle_roll: 0.0115}
- beat: 5.125
  pose: {head_pan: -0.0328, head_tilt: -0.1985, l_shoulder_pitch: 0.7733, l_shoulder_roll: 0.9158, l_elbow: 0.9762, r_shoulder_pitch: 1.5617, r_shoulder_roll: -0.2115, r_elbow: 2.0118, l_hip_yaw: -0.3462,
    l_hip_roll: 0.0855, l_hip_pitch: 0.5239, l_knee: 0.6323, l_ankle_pitch: 0.1907, l_ankle_roll: -0.0736, r_hip_yaw: -0.3532, r_hip_roll: 0.0012, r_hip_pitch: 0.344, r_knee: 0.7041, r_ankle_pitch: 0.4421,
    r_ankle_roll: 0.011}
- beat: 5.25
  pose: {head_pan: -0.032, head_tilt: -0.1983, l_shoulder_pitch: 0.7764, l_shoulder_roll: 0.9155, l_elbow: 0.9764, r_shoulder_pitch: 1.5624, r_shoulder_roll: -0.2121, r_elbow: 2.0119, l_hip_yaw: -0.3553,
    l_hip_roll: 0.0898, l_hip_pitch: 0.5265, l_knee: 0.6323, l_ankle_pitch: 0.1889, l_ankle_roll: -0.0756, r_hip_yaw: -0.3624, r_hip_roll: 0.0043, r_hip_pitch: 0.3429, r_knee: 0.7032, r_ankle_pitch: 0.443,
    r_ankle_roll: 0.0102}
- beat: 5.375
  pose: {head_pan: -0.0287, head_tilt: -0.1967, l_shoulder_pitch: 0.7834, l_shoulder_roll: 0.9135, l_elbow: 0.9764, r_shoulder_pitch: 1.5635, r_shoulder_roll: -0.2142, r_elbow: 2.0115, l_hip_yaw: -0.3682,
    l_hip_roll: 0.096, l_hip_pitch: 0.5302, l_knee: 0.6321, l_ankle_pitch: 0.1862, l_ankle_roll: -0.0784, r_hip_yaw: -0.3756, r_hip_roll: 0.0088, r_hip_pitch: 0.3417, r_knee: 0.7021, r_ankle_pitch: 0.4443,
    r_ankle_roll: 0.0091}
- beat: 5.5
  pose: {head_pan: -0.0192, head_tilt: -0.1924, l_shoulder_pitch: 0.792, l_shoulder_roll: 0.9101, l_elbow: 0.9756, r_shoulder_pitch: 1.564, r_shoulder_roll: -0.218, r_elbow: 2.0087, l_hip_yaw: -0.3804,
    l_hip_roll: 0.103, l_hip_pitch: 0.5341, l_knee: 0.6323, l_ankle_pitch: 0.1837, l_ankle_roll: -0.0815, r_hip_yaw: -0.388, r_hip_roll: 0.0141, r_hip_pitch: 0.3404, r_knee: 0.7005, r_ankle_pitch: 0.4452,
    r_ankle_roll: 0.0078}
- beat: 5.625
  pose: {head_pan: -0.0076, head_tilt: -0.1902, l_shoulder_pitch: 0.7921, l_shoulder_roll: 0.9111, l_elbow: 0.9767, r_shoulder_pitch: 1.5648, r_shoulder_roll: -0.2196, r_elbow: 2.0026, l_hip_yaw: -0.3799,
    l_hip_roll: 0.1107, l_hip_pitch: 0.5363, l_knee: 0.6356, l_ankle_pitch: 0.1852, l_ankle_roll: -0.0842, r_hip_yaw: -0.3876, r_hip_roll: 0.0217, r_hip_pitch: 0.3388, r_knee: 0.6963, r_ankle_pitch: 0.4429,
    r_ankle_roll: 0.0051}
- beat: 5.75
  pose: {head_pan: -0.0026, head_tilt: -0.192, l_shoulder_pitch: 0.787, l_shoulder_roll: 0.9127, l_elbow: 0.9789, r_shoulder_pitch: 1.5665, r_shoulder_roll: -0.2198, r_elbow: 1.9954, l_hip_yaw: -0.3642,
    l_hip_roll: 0.1188, l_hip_pitch: 0.5363, l_knee: 0.6432, l_ankle_pitch: 0.1916, l_ankle_roll: -0.0864, r_hip_yaw: -0.3716, r_hip_roll: 0.0317, r_hip_pitch: 0.3362, r_knee: 0.689, r_ankle_pitch: 0.4369,
    r_ankle_roll: 0.001}
- beat: 5.875
  pose: {head_pan: -0.0023, head_tilt: -0.1942, l_shoulder_pitch: 0.7849, l_shoulder_roll: 0.9091, l_elbow: 0.9791, r_shoulder_pitch: 1.5696, r_shoulder_roll: -0.2212, r_elbow: 1.9893, l_hip_yaw: -0.3452,
    l_hip_roll: 0.1247, l_hip_pitch: 0.5352, l_knee: 0.6507, l_ankle_pitch: 0.1986, l_ankle_roll: -0.0876, r_hip_yaw: -0.3523, r_hip_roll: 0.0398, r_hip_pitch: 0.3342, r_knee: 0.6824, r_ankle_pitch: 0.4307,
    r_ankle_roll: -0.0024}
- beat: 6
  pose: {head_pan: -0.003, head_tilt: -0.1955, l_shoulder_pitch: 0.785, l_shoulder_roll: 0.9045, l_elbow: 0.9784, r_shoulder_pitch: 1.572, r_shoulder_roll: -0.2228, r_elbow: 1.985, l_hip_yaw: -0.3307, l_hip_roll: 0.1282,
    l_hip_pitch: 0.5341, l_knee: 0.6559, l_ankle_pitch: 0.2036, l_ankle_roll: -0.0881, r_hip_yaw: -0.3376, r_hip_roll: 0.0449, r_hip_pitch: 0.3332, r_knee: 0.6781, r_ankle_pitch: 0.4262, r_ankle_roll: -0.0045}
- beat: 6.125
  pose: {head_pan: -0.0042, head_tilt: -0.1967, l_shoulder_pitch: 0.7867, l_shoulder_roll: 0.8982, l_elbow: 0.9772, r_shoulder_pitch: 1.5748, r_shoulder_roll: -0.2249, r_elbow: 1.9804, l_hip_yaw: -0.3137,
    l_hip_roll: 0.1314, l_hip_pitch: 0.5327, l_knee: 0.6615, l_ankle_pitch: 0.2093, l_ankle_roll: -0.0884, r_hip_yaw: -0.3203, r_hip_roll: 0.0499, r_hip_pitch: 0.3324, r_knee: 0.6736, r_ankle_pitch: 0.4211,
    r_ankle_roll: -0.0066}
- beat: 6.25
  pose: {head_pan: -0.007, head_tilt: -0.198, l_shoulder_pitch: 0.7926, l_shoulder_roll: 0.8847, l_elbow: 0.9746, r_shoulder_pitch: 1.58, r_shoulder_roll: -0.2293, r_elbow: 1.9726, l_hip_yaw: -0.2798, l_hip_roll: 0.1363,
    l_hip_pitch: 0.5298, l_knee: 0.6715, l_ankle_pitch: 0.22, l_ankle_roll: -0.0886, r_hip_yaw: -0.286, r_hip_roll: 0.058, r_hip_pitch: 0.3319, r_knee: 0.6657, r_ankle_pitch: 0.4114, r_ankle_roll: -0.0101}
- beat: 6.375
  pose: {head_pan: -0.0129, head_tilt: -0.199, l_shoulder_pitch: 0.8107, l_shoulder_roll: 0.8589, l_elbow: 0.9718, r_shoulder_pitch: 1.5892, r_shoulder_roll: -0.2398, r_elbow: 1.9645, l_hip_yaw: -0.2127,
    l_hip_roll: 0.1409, l_hip_pitch: 0.5231, l_knee: 0.6876, l_ankle_pitch: 0.2391, l_ankle_roll: -0.0874, r_hip_yaw: -0.2182, r_hip_roll: 0.0681, r_hip_pitch: 0.3344, r_knee: 0.654, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0144}
- beat: 6.5
  pose: {head_pan: -0.0214, head_tilt: -0.2019, l_shoulder_pitch: 0.8441, l_shoulder_roll: 0.8235, l_elbow: 0.9769, r_shoulder_pitch: 1.6024, r_shoulder_roll: -0.2602, r_elbow: 1.9674, l_hip_yaw: -0.1076,
    l_hip_roll: 0.1403, l_hip_pitch: 0.5105, l_knee: 0.7057, l_ankle_pitch: 0.2656, l_ankle_roll: -0.0834, r_hip_yaw: -0.1123, r_hip_roll: 0.0731, r_hip_pitch: 0.3436, r_knee: 0.6418, r_ankle_pitch: 0.3682,
    r_ankle_roll: -0.0161}
- beat: 6.625
  pose: {head_pan: -0.031, head_tilt: -0.2101, l_shoulder_pitch: 0.8838, l_shoulder_roll: 0.7886, l_elbow: 0.9849, r_shoulder_pitch: 1.6153, r_shoulder_roll: -0.2781, r_elbow: 1.9806, l_hip_yaw: 0.0144,
    l_hip_roll: 0.1337, l_hip_pitch: 0.4929, l_knee: 0.7191, l_ankle_pitch: 0.2931, l_ankle_roll: -0.078, r_hip_yaw: 0.01, r_hip_roll: 0.0686, r_hip_pitch: 0.3586, r_knee: 0.6336, r_ankle_pitch: 0.3415,
    r_ankle_roll: -0.0128}
- beat: 6.75
  pose: {head_pan: -0.039, head_tilt: -0.2218, l_shoulder_pitch: 0.9266, l_shoulder_roll: 0.759, l_elbow: 0.9802, r_shoulder_pitch: 1.6228, r_shoulder_roll: -0.2809, r_elbow: 1.9936, l_hip_yaw: 0.1132,
    l_hip_roll: 0.1226, l_hip_pitch: 0.4756, l_knee: 0.7238, l_ankle_pitch: 0.3125, l_ankle_roll: -0.0728, r_hip_yaw: 0.1089, r_hip_roll: 0.0557, r_hip_pitch: 0.3736, r_knee: 0.6321, r_ankle_pitch: 0.3225,
    r_ankle_roll: -0.0058}
- beat: 6.875
  pose: {head_pan: -0.043, head_tilt: -0.2303, l_shoulder_pitch: 0.9559, l_shoulder_roll: 0.7418, l_elbow: 0.9754, r_shoulder_pitch: 1.6272, r_shoulder_roll: -0.2773, r_elbow: 2.0016, l_hip_yaw: 0.1719,
    l_hip_roll: 0.1118, l_hip_pitch: 0.4641, l_knee: 0.7231, l_ankle_pitch: 0.3222, l_ankle_roll: -0.0686, r_hip_yaw: 0.1675, r_hip_roll: 0.0425, r_hip_pitch: 0.3844, r_knee: 0.6339, r_ankle_pitch: 0.3124,
    r_ankle_roll: 0.0008}
- beat: 7
  pose: {head_pan: -0.0445, head_tilt: -0.2351, l_shoulder_pitch: 0.9711, l_shoulder_roll: 0.7359, l_elbow: 0.9744, r_shoulder_pitch: 1.6298, r_shoulder_roll: -0.2728, r_elbow: 2.0054, l_hip_yaw: 0.2038,
    l_hip_roll: 0.1037, l_hip_pitch: 0.4575, l_knee: 0.721, l_ankle_pitch: 0.3265, l_ankle_roll: -0.0658, r_hip_yaw: 0.1993, r_hip_roll: 0.0325, r_hip_pitch: 0.3912, r_knee: 0.636, r_ankle_pitch: 0.3074,
    r_ankle_roll: 0.0055}
- beat: 7.125
  pose: {head_pan: -0.0457, head_tilt: -0.2394, l_shoulder_pitch: 0.9844, l_shoulder_roll: 0.733, l_elbow: 0.9748, r_shoulder_pitch: 1.6325, r_shoulder_roll: -0.2675, r_elbow: 2.0086, l_hip_yaw: 0.2339,
    l_hip_roll: 0.095, l_hip_pitch: 0.4513, l_knee: 0.7182, l_ankle_pitch: 0.33, l_ankle_roll: -0.0629, r_hip_yaw: 0.2293, r_hip_roll: 0.0218, r_hip_pitch: 0.3983, r_knee: 0.6384, r_ankle_pitch: 0.3028,
    r_ankle_roll: 0.0104}
- beat: 7.25
  pose: {head_pan: -0.0471, head_tilt: -0.2452, l_shoulder_pitch: 0.9998, l_shoulder_roll: 0.7377, l_elbow: 0.9806, r_shoulder_pitch: 1.6373, r_shoulder_roll: -0.2573, r_elbow: 2.0119, l_hip_yaw: 0.2784,
    l_hip_roll: 0.0788, l_hip_pitch: 0.4426, l_knee: 0.7119, l_ankle_pitch: 0.3336, l_ankle_roll: -0.0578, r_hip_yaw: 0.2735, r_hip_roll: 0.0021, r_hip_pitch: 0.4109, r_knee: 0.643, r_ankle_pitch: 0.2961,
    r_ankle_roll: 0.0191}
- beat: 7.375
  pose: {head_pan: -0.0501, head_tilt: -0.2493, l_shoulder_pitch: 1.0095, l_shoulder_roll: 0.7588, l_elbow: 0.9979, r_shoulder_pitch: 1.6482, r_shoulder_roll: -0.2439, r_elbow: 2.0148, l_hip_yaw: 0.3299,
    l_hip_roll: 0.0521, l_hip_pitch: 0.4374, l_knee: 0.7, l_ankle_pitch: 0.3331, l_ankle_roll: -0.0494, r_hip_yaw: 0.3241, r_hip_roll: -0.0294, r_hip_pitch: 0.4328, r_knee: 0.6487, r_ankle_pitch: 0.2864,
    r_ankle_roll: 0.0322}
- beat: 7.5
  pose: {head_pan: -0.0557, head_tilt: -0.2478, l_shoulder_pitch: 1.0094, l_shoulder_roll: 0.7861, l_elbow: 1.0148, r_shoulder_pitch: 1.6736, r_shoulder_roll: -0.236, r_elbow: 2.0175, l_hip_yaw: 0.3555,
    l_hip_roll: 0.021, l_hip_pitch: 0.4482, l_knee: 0.6844, l_ankle_pitch: 0.3221, l_ankle_roll: -0.0394, r_hip_yaw: 0.3483, r_hip_roll: -0.0631, r_hip_pitch: 0.4619, r_knee: 0.6512, r_ankle_pitch: 0.2753,
    r_ankle_roll: 0.045}
- beat: 7.625
  pose: {head_pan: -0.0593, head_tilt: -0.2457, l_shoulder_pitch: 1.0011, l_shoulder_roll: 0.8082, l_elbow: 1.0194, r_shoulder_pitch: 1.703, r_shoulder_roll: -0.2298, r_elbow: 2.0159, l_hip_yaw: 0.346,
    l_hip_roll: 0.0006, l_hip_pitch: 0.4649, l_knee: 0.6714, l_ankle_pitch: 0.307, l_ankle_roll: -0.0324, r_hip_yaw: 0.3376, r_hip_roll: -0.0823, r_hip_pitch: 0.4831, r_knee: 0.6523, r_ankle_pitch: 0.27,
    r_ankle_roll: 0.0509}
- beat: 7.75
  pose: {head_pan: -0.0599, head_tilt: -0.2468, l_shoulder_pitch: 0.9861, l_shoulder_roll: 0.8226, l_elbow: 1.0217, r_shoulder_pitch: 1.7165, r_shoulder_roll: -0.2264, r_elbow: 2.0124, l_hip_yaw: 0.3213,
    l_hip_roll: -0.0038, l_hip_pitch: 0.4731, l_knee: 0.6652, l_ankle_pitch: 0.2976, l_ankle_roll: -0.0307, r_hip_yaw: 0.3128, r_hip_roll: -0.0838, r_hip_pitch: 0.4874, r_knee: 0.6545, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.0499}
- beat: 7.875
  pose: {head_pan: -0.0598, head_tilt: -0.248, l_shoulder_pitch: 0.9748, l_shoulder_roll: 0.831, l_elbow: 1.0224, r_shoulder_pitch: 1.7194, r_shoulder_roll: -0.2257, r_elbow: 2.0104, l_hip_yaw: 0.3004,
    l_hip_roll: -0.0015, l_hip_pitch: 0.4749, l_knee: 0.6634, l_ankle_pitch: 0.2937, l_ankle_roll: -0.0312, r_hip_yaw: 0.2921, r_hip_roll: -0.0794, r_hip_pitch: 0.484, r_knee: 0.6567, r_ankle_pitch: 0.2782,
    r_ankle_roll: 0.0471}
- beat: 8
  pose: {head_pan: -0.0597, head_tilt: -0.2484, l_shoulder_pitch: 0.9687, l_shoulder_roll: 0.8359, l_elbow: 1.0224, r_shoulder_pitch: 1.7194, r_shoulder_roll: -0.2259, r_elbow: 2.0097, l_hip_yaw: 0.2865,
    l_hip_roll: 0.0014, l_hip_pitch: 0.475, l_knee: 0.663, l_ankle_pitch: 0.292, l_ankle_roll: -0.0321, r_hip_yaw: 0.2785, r_hip_roll: -0.075, r_hip_pitch: 0.4802, r_knee: 0.658, r_ankle_pitch: 0.2821,
    r_ankle_roll: 0.0448}
- beat: 8.125
  pose: {head_pan: -0.0597, head_tilt: -0.2485, l_shoulder_pitch: 0.9633, l_shoulder_roll: 0.8409, l_elbow: 1.0222, r_shoulder_pitch: 1.7186, r_shoulder_roll: -0.2264, r_elbow: 2.0092, l_hip_yaw: 0.2719,
    l_hip_roll: 0.0051, l_hip_pitch: 0.4749, l_knee: 0.6631, l_ankle_pitch: 0.2906, l_ankle_roll: -0.0333, r_hip_yaw: 0.2641, r_hip_roll: -0.0699, r_hip_pitch: 0.4755, r_knee: 0.6593, r_ankle_pitch: 0.2863,
    r_ankle_roll: 0.0422}
- beat: 8.25
  pose: {head_pan: -0.0596, head_tilt: -0.2479, l_shoulder_pitch: 0.9579, l_shoulder_roll: 0.8485, l_elbow: 1.0217, r_shoulder_pitch: 1.7147, r_shoulder_roll: -0.2279, r_elbow: 2.0088, l_hip_yaw: 0.2456,
    l_hip_roll: 0.0136, l_hip_pitch: 0.4745, l_knee: 0.6646, l_ankle_pitch: 0.2889, l_ankle_roll: -0.036, r_hip_yaw: 0.2384, r_hip_roll: -0.0591, r_hip_pitch: 0.4658, r_knee: 0.6606, r_ankle_pitch: 0.2938,
    r_ankle_roll: 0.0371}
- beat: 8.375
  pose: {head_pan: -0.0589, head_tilt: -0.246, l_shoulder_pitch: 0.9565, l_shoulder_roll: 0.8563, l_elbow: 1.0218, r_shoulder_pitch: 1.7053, r_shoulder_roll: -0.2305, r_elbow: 2.008, l_hip_yaw: 0.2023,
    l_hip_roll: 0.0295, l_hip_pitch: 0.4749, l_knee: 0.6689, l_ankle_pitch: 0.287, l_ankle_roll: -0.0413, r_hip_yaw: 0.1958, r_hip_roll: -0.0399, r_hip_pitch: 0.4487, r_knee: 0.661, r_ankle_pitch: 0.3054,
    r_ankle_roll: 0.0284}
- beat: 8.5
  pose: {head_pan: -0.0566, head_tilt: -0.2426, l_shoulder_pitch: 0.9619, l_shoulder_roll: 0.8538, l_elbow: 1.0258, r_shoulder_pitch: 1.6953, r_shoulder_roll: -0.2343, r_elbow: 2.0082, l_hip_yaw: 0.1452,
    l_hip_roll: 0.0491, l_hip_pitch: 0.4764, l_knee: 0.6752, l_ankle_pitch: 0.2845, l_ankle_roll: -0.0479, r_hip_yaw: 0.1395, r_hip_roll: -0.017, r_hip_pitch: 0.4261, r_knee: 0.6605, r_ankle_pitch: 0.3199,
    r_ankle_roll: 0.0184}
- beat: 8.625
  pose: {head_pan: -0.0541, head_tilt: -0.2379, l_shoulder_pitch: 0.962, l_shoulder_roll: 0.8429, l_elbow: 1.0313, r_shoulder_pitch: 1.6874, r_shoulder_roll: -0.2359, r_elbow: 2.0101, l_hip_yaw: 0.0878,
    l_hip_roll: 0.0626, l_hip_pitch: 0.4789, l_knee: 0.6784, l_ankle_pitch: 0.2795, l_ankle_roll: -0.0526, r_hip_yaw: 0.0827, r_hip_roll: -0.0013, r_hip_pitch: 0.4071, r_knee: 0.6616, r_ankle_pitch: 0.3344,
    r_ankle_roll: 0.0115}
- beat: 8.75
  pose: {head_pan: -0.0528, head_tilt: -0.2339, l_shoulder_pitch: 0.9555, l_shoulder_roll: 0.8341, l_elbow: 1.0312, r_shoulder_pitch: 1.6806, r_shoulder_roll: -0.2364, r_elbow: 2.0118, l_hip_yaw: 0.0452,
    l_hip_roll: 0.068, l_hip_pitch: 0.4834, l_knee: 0.6771, l_ankle_pitch: 0.2724, l_ankle_roll: -0.0547, r_hip_yaw: 0.0402, r_hip_roll: 0.0051, r_hip_pitch: 0.3979, r_knee: 0.6636, r_ankle_pitch: 0.3442,
    r_ankle_roll: 0.0085}
- beat: 8.875
  pose: {head_pan: -0.0524, head_tilt: -0.2321, l_shoulder_pitch: 0.9508, l_shoulder_roll: 0.8306, l_elbow: 1.0271, r_shoulder_pitch: 1.6778, r_shoulder_roll: -0.2378, r_elbow: 2.0127, l_hip_yaw: 0.0204,
    l_hip_roll: 0.07, l_hip_pitch: 0.4878, l_knee: 0.6747, l_ankle_pitch: 0.2667, l_ankle_roll: -0.0556, r_hip_yaw: 0.0154, r_hip_roll: 0.0073, r_hip_pitch: 0.3953, r_knee: 0.665, r_ankle_pitch: 0.3492,
    r_ankle_roll: 0.0073}
- beat: 9
  pose: {head_pan: -0.0523, head_tilt: -0.2314, l_shoulder_pitch: 0.9487, l_shoulder_roll: 0.8294, l_elbow: 1.0232, r_shoulder_pitch: 1.6771, r_shoulder_roll: -0.2392, r_elbow: 2.0131, l_hip_yaw: 0.0065,
    l_hip_roll: 0.071, l_hip_pitch: 0.4908, l_knee: 0.6731, l_ankle_pitch: 0.2631, l_ankle_roll: -0.0561, r_hip_yaw: 0.0015, r_hip_roll: 0.0084, r_hip_pitch: 0.3946, r_knee: 0.6657, r_ankle_pitch: 0.3517,
    r_ankle_roll: 0.0067}
- beat: 9.125
  pose: {head_pan: -0.0522, head_tilt: -0.2311, l_shoulder_pitch: 0.9476, l_shoulder_roll: 0.8291, l_elbow: 1.0181, r_shoulder_pitch: 1.6775, r_shoulder_roll: -0.2411, r_elbow: 2.0133, l_hip_yaw: -0.0066,
    l_hip_roll: 0.0719, l_hip_pitch: 0.494, l_knee: 0.6713, l_ankle_pitch: 0.2594, l_ankle_roll: -0.0566, r_hip_yaw: -0.0118, r_hip_roll: 0.0093, r_hip_pitch: 0.3943, r_knee: 0.6664, r_ankle_pitch: 0.354,
    r_ankle_roll: 0.0062}
- beat: 9.25
  pose: {head_pan: -0.0519, head_tilt: -0.2311, l_shoulder_pitch: 0.948, l_shoulder_roll: 0.829, l_elbow: 1.0086, r_shoulder_pitch: 1.68, r_shoulder_roll: -0.2448, r_elbow: 2.0132, l_hip_yaw: -0.0278, l_hip_roll: 0.0736,
    l_hip_pitch: 0.4993, l_knee: 0.6682, l_ankle_pitch: 0.2533, l_ankle_roll: -0.0575, r_hip_yaw: -0.0331, r_hip_roll: 0.0108, r_hip_pitch: 0.3941, r_knee: 0.6675, r_ankle_pitch: 0.3576, r_ankle_roll: 0.0054}
- beat: 9.375
  pose: {head_pan: -0.0513, head_tilt: -0.2312, l_shoulder_pitch: 0.9518, l_shoulder_roll: 0.8275, l_elbow: 0.9967, r_shoulder_pitch: 1.687, r_shoulder_roll: -0.2494, r_elbow: 2.0128, l_hip_yaw: -0.0585,
    l_hip_roll: 0.0756, l_hip_pitch: 0.5068, l_knee: 0.6632, l_ankle_pitch: 0.2441, l_ankle_roll: -0.0588, r_hip_yaw: -0.0641, r_hip_roll: 0.0124, r_hip_pitch: 0.3941, r_knee: 0.6697, r_ankle_pitch: 0.363,
    r_ankle_roll: 0.0047}
- beat: 9.5
  pose: {head_pan: -0.0502, head_tilt: -0.2298, l_shoulder_pitch: 0.9552, l_shoulder_roll: 0.8243, l_elbow: 0.9906, r_shoulder_pitch: 1.6945, r_shoulder_roll: -0.2497, r_elbow: 2.0141, l_hip_yaw: -0.0919,
    l_hip_roll: 0.077, l_hip_pitch: 0.513, l_knee: 0.6577, l_ankle_pitch: 0.2348, l_ankle_roll: -0.06, r_hip_yaw: -0.0977, r_hip_roll: 0.0129, r_hip_pitch: 0.393, r_knee: 0.6731, r_ankle_pitch: 0.37, r_ankle_roll: 0.0044}
- beat: 9.625
  pose: {head_pan: -0.0493, head_tilt: -0.2273, l_shoulder_pitch: 0.9583, l_shoulder_roll: 0.8228, l_elbow: 0.9868, r_shoulder_pitch: 1.6988, r_shoulder_roll: -0.2471, r_elbow: 2.0186, l_hip_yaw: -0.1149,
    l_hip_roll: 0.077, l_hip_pitch: 0.5131, l_knee: 0.6553, l_ankle_pitch: 0.2309, l_ankle_roll: -0.0606, r_hip_yaw: -0.1206, r_hip_roll: 0.012, r_hip_pitch: 0.3878, r_knee: 0.6764, r_ankle_pitch: 0.377,
    r_ankle_roll: 0.0046}
- beat: 9.75
  pose: {head_pan: -0.0494, head_tilt: -0.226, l_shoulder_pitch: 0.9617, l_shoulder_roll: 0.8228, l_elbow: 0.9824, r_shoulder_pitch: 1.7024, r_shoulder_roll: -0.2458, r_elbow: 2.0216, l_hip_yaw: -0.1233,
    l_hip_roll: 0.075, l_hip_pitch: 0.5088, l_knee: 0.6557, l_ankle_pitch: 0.2318, l_ankle_roll: -0.0601, r_hip_yaw: -0.1289, r_hip_roll: 0.0097, r_hip_pitch: 0.3818, r_knee: 0.6789, r_ankle_pitch: 0.3818,
    r_ankle_roll: 0.0054}
- beat: 9.875
  pose: {head_pan: -0.0502, head_tilt: -0.2261, l_shoulder_pitch: 0.9654, l_shoulder_roll: 0.8229, l_elbow: 0.9797, r_shoulder_pitch: 1.7048, r_shoulder_roll: -0.2452, r_elbow: 2.0225, l_hip_yaw: -0.123,
    l_hip_roll: 0.0728, l_hip_pitch: 0.5045, l_knee: 0.6566, l_ankle_pitch: 0.234, l_ankle_roll: -0.0593, r_hip_yaw: -0.1284, r_hip_roll: 0.0075, r_hip_pitch: 0.3779, r_knee: 0.6803, r_ankle_pitch: 0.3841,
    r_ankle_roll: 0.0062}
- beat: 10
  pose: {head_pan: -0.051, head_tilt: -0.2263, l_shoulder_pitch: 0.9683, l_shoulder_roll: 0.8228, l_elbow: 0.9784, r_shoulder_pitch: 1.706, r_shoulder_roll: -0.2449, r_elbow: 2.0226, l_hip_yaw: -0.1211,
    l_hip_roll: 0.0712, l_hip_pitch: 0.5016, l_knee: 0.6574, l_ankle_pitch: 0.2357, l_ankle_roll: -0.0587, r_hip_yaw: -0.1263, r_hip_roll: 0.006, r_hip_pitch: 0.3759, r_knee: 0.6811, r_ankle_pitch: 0.385,
    r_ankle_roll: 0.0067}
- beat: 10.125
  pose: {head_pan: -0.052, head_tilt: -0.2266, l_shoulder_pitch: 0.9719, l_shoulder_roll: 0.8224, l_elbow: 0.9776, r_shoulder_pitch: 1.7071, r_shoulder_roll: -0.2443, r_elbow: 2.0226, l_hip_yaw: -0.1172,
    l_hip_roll: 0.0695, l_hip_pitch: 0.4986, l_knee: 0.6582, l_ankle_pitch: 0.2377, l_ankle_roll: -0.058, r_hip_yaw: -0.1223, r_hip_roll: 0.0044, r_hip_pitch: 0.3742, r_knee: 0.6817, r_ankle_pitch: 0.3855,
    r_ankle_roll: 0.0072}
- beat: 10.25
  pose: {head_pan: -0.0538, head_tilt: -0.2271, l_shoulder_pitch: 0.9789, l_shoulder_roll: 0.8206, l_elbow: 0.9764, r_shoulder_pitch: 1.7085, r_shoulder_roll: -0.2432, r_elbow: 2.0224, l_hip_yaw: -0.108,
    l_hip_roll: 0.0662, l_hip_pitch: 0.4933, l_knee: 0.6596, l_ankle_pitch: 0.2414, l_ankle_roll: -0.0566, r_hip_yaw: -0.1129, r_hip_roll: 0.0015, r_hip_pitch: 0.3721, r_knee: 0.6828, r_ankle_pitch: 0.3856,
    r_ankle_roll: 0.0083}
- beat: 10.375
  pose: {head_pan: -0.0562, head_tilt: -0.2276, l_shoulder_pitch: 0.9917, l_shoulder_roll: 0.8147, l_elbow: 0.9751, r_shoulder_pitch: 1.7099, r_shoulder_roll: -0.2422, r_elbow: 2.0222, l_hip_yaw: -0.0863,
    l_hip_roll: 0.0598, l_hip_pitch: 0.4843, l_knee: 0.6614, l_ankle_pitch: 0.2479, l_ankle_roll: -0.0538, r_hip_yaw: -0.0909, r_hip_roll: -0.0041, r_hip_pitch: 0.3709, r_knee: 0.6844, r_ankle_pitch: 0.3842,
    r_ankle_roll: 0.0103}
- beat: 10.5
  pose: {head_pan: -0.0575, head_tilt: -0.2279, l_shoulder_pitch: 1.0054, l_shoulder_roll: 0.8026, l_elbow: 0.975, r_shoulder_pitch: 1.7104, r_shoulder_roll: -0.244, r_elbow: 2.0232, l_hip_yaw: -0.051,
    l_hip_roll: 0.0495, l_hip_pitch: 0.4729, l_knee: 0.6622, l_ankle_pitch: 0.256, l_ankle_roll: -0.0491, r_hip_yaw: -0.0552, r_hip_roll: -0.0136, r_hip_pitch: 0.3734, r_knee: 0.6872, r_ankle_pitch: 0.3804,
    r_ankle_roll: 0.014}
- beat: 10.625
  pose: {head_pan: -0.058, head_tilt: -0.2282, l_shoulder_pitch: 1.0116, l_shoulder_roll: 0.7862, l_elbow: 0.9767, r_shoulder_pitch: 1.7083, r_shoulder_roll: -0.2469, r_elbow: 2.0241, l_hip_yaw: -0.012,
    l_hip_roll: 0.0377, l_hip_pitch: 0.4629, l_knee: 0.661, l_ankle_pitch: 0.2626, l_ankle_roll: -0.044, r_hip_yaw: -0.0161, r_hip_roll: -0.0249, r_hip_pitch: 0.3799, r_knee: 0.6905, r_ankle_pitch: 0.3751,
    r_ankle_roll: 0.0187}
- beat: 10.75
  pose: {head_pan: -0.0588, head_tilt: -0.2286, l_shoulder_pitch: 1.0124, l_shoulder_roll: 0.7734, l_elbow: 0.9791, r_shoulder_pitch: 1.7037, r_shoulder_roll: -0.2469, r_elbow: 2.0237, l_hip_yaw: 0.0177,
    l_hip_roll: 0.0303, l_hip_pitch: 0.4587, l_knee: 0.6596, l_ankle_pitch: 0.2661, l_ankle_roll: -0.0408, r_hip_yaw: 0.0136, r_hip_roll: -0.0323, r_hip_pitch: 0.3878, r_knee: 0.6917, r_ankle_pitch: 0.3691,
    r_ankle_roll: 0.0219}
- beat: 10.875
  pose: {head_pan: -0.0593, head_tilt: -0.2293, l_shoulder_pitch: 1.0126, l_shoulder_roll: 0.7675, l_elbow: 0.9807, r_shoulder_pitch: 1.7011, r_shoulder_roll: -0.2458, r_elbow: 2.0231, l_hip_yaw: 0.0345,
    l_hip_roll: 0.0272, l_hip_pitch: 0.4583, l_knee: 0.6587, l_ankle_pitch: 0.2674, l_ankle_roll: -0.0394, r_hip_yaw: 0.0303, r_hip_roll: -0.0354, r_hip_pitch: 0.3937, r_knee: 0.6913, r_ankle_pitch: 0.3646,
    r_ankle_roll: 0.0234}
- beat: 11
  pose: {head_pan: -0.0596, head_tilt: -0.23, l_shoulder_pitch: 1.0125, l_shoulder_roll: 0.7652, l_elbow: 0.9815, r_shoulder_pitch: 1.7005, r_shoulder_roll: -0.2448, r_elbow: 2.0229, l_hip_yaw: 0.043, l_hip_roll: 0.026,
    l_hip_pitch: 0.4588, l_knee: 0.6583, l_ankle_pitch: 0.2678, l_ankle_roll: -0.0389, r_hip_yaw: 0.0387, r_hip_roll: -0.0367, r_hip_pitch: 0.3972, r_knee: 0.6908, r_ankle_pitch: 0.3619, r_ankle_roll: 0.024}
- beat: 11.125
  pose: {head_pan: -0.0597, head_tilt: -0.2306, l_shoulder_pitch: 1.012, l_shoulder_roll: 0.7635, l_elbow: 0.9823, r_shoulder_pitch: 1.7006, r_shoulder_roll: -0.2439, r_elbow: 2.0227, l_hip_yaw: 0.0507,
    l_hip_roll: 0.025, l_hip_pitch: 0.4595, l_knee: 0.6579, l_ankle_pitch: 0.2681, l_ankle_roll: -0.0384, r_hip_yaw: 0.0463, r_hip_roll: -0.0378, r_hip_pitch: 0.4006, r_knee: 0.6902, r_ankle_pitch: 0.3593,
    r_ankle_roll: 0.0246}
- beat: 11.25
  pose: {head_pan: -0.0597, head_tilt: -0.2314, l_shoulder_pitch: 1.0095, l_shoulder_roll: 0.7621, l_elbow: 0.9834, r_shoulder_pitch: 1.7025, r_shoulder_roll: -0.2426, r_elbow: 2.0232, l_hip_yaw: 0.0614,
    l_hip_roll: 0.0236, l_hip_pitch: 0.4612, l_knee: 0.6571, l_ankle_pitch: 0.2681, l_ankle_roll: -0.0378, r_hip_yaw: 0.0568, r_hip_roll: -0.0394, r_hip_pitch: 0.406, r_knee: 0.6891, r_ankle_pitch: 0.3554,
    r_ankle_roll: 0.0253}
- beat: 11.375
  pose: {head_pan: -0.0594, head_tilt: -0.2309, l_shoulder_pitch: 1.0028, l_shoulder_roll: 0.7634, l_elbow: 0.9841, r_shoulder_pitch: 1.7084, r_shoulder_roll: -0.2425, r_elbow: 2.0259, l_hip_yaw: 0.0732,
    l_hip_roll: 0.0224, l_hip_pitch: 0.4648, l_knee: 0.6559, l_ankle_pitch: 0.2675, l_ankle_roll: -0.0373, r_hip_yaw: 0.0683, r_hip_roll: -0.0408, r_hip_pitch: 0.4133, r_knee: 0.6872, r_ankle_pitch: 0.3502,
    r_ankle_roll: 0.0261}
- beat: 11.5
  pose: {head_pan: -0.0592, head_tilt: -0.228, l_shoulder_pitch: 0.9967, l_shoulder_roll: 0.7668, l_elbow: 0.9813, r_shoulder_pitch: 1.7123, r_shoulder_roll: -0.2454, r_elbow: 2.0309, l_hip_yaw: 0.0811,
    l_hip_roll: 0.0239, l_hip_pitch: 0.4712, l_knee: 0.6555, l_ankle_pitch: 0.2659, l_ankle_roll: -0.0378, r_hip_yaw: 0.0759, r_hip_roll: -0.0394, r_hip_pitch: 0.4209, r_knee: 0.6835, r_ankle_pitch: 0.3443,
    r_ankle_roll: 0.0257}
- beat: 11.625
  pose: {head_pan: -0.0584, head_tilt: -0.226, l_shoulder_pitch: 0.9942, l_shoulder_roll: 0.7679, l_elbow: 0.9772, r_shoulder_pitch: 1.7115, r_shoulder_roll: -0.2476, r_elbow: 2.0338, l_hip_yaw: 0.0839,
    l_hip_roll: 0.0285, l_hip_pitch: 0.4783, l_knee: 0.6565, l_ankle_pitch: 0.2644, l_ankle_roll: -0.0395, r_hip_yaw: 0.0784, r_hip_roll: -0.0349, r_hip_pitch: 0.4259, r_knee: 0.6788, r_ankle_pitch: 0.3391,
    r_ankle_roll: 0.0242}
- beat: 11.75
  pose: {head_pan: -0.0578, head_tilt: -0.2259, l_shoulder_pitch: 0.9914, l_shoulder_roll: 0.7689, l_elbow: 0.9747, r_shoulder_pitch: 1.7114, r_shoulder_roll: -0.2472, r_elbow: 2.0344, l_hip_yaw: 0.0843,
    l_hip_roll: 0.034, l_hip_pitch: 0.482, l_knee: 0.659, l_ankle_pitch: 0.2648, l_ankle_roll: -0.0414, r_hip_yaw: 0.0787, r_hip_roll: -0.0294, r_hip_pitch: 0.4263, r_knee: 0.6749, r_ankle_pitch: 0.3364,
    r_ankle_roll: 0.0222}
- beat: 11.875
  pose: {head_pan: -0.0576, head_tilt: -0.2261, l_shoulder_pitch: 0.9896, l_shoulder_roll: 0.7705, l_elbow: 0.9731, r_shoulder_pitch: 1.712, r_shoulder_roll: -0.2465, r_elbow: 2.0341, l_hip_yaw: 0.0841,
    l_hip_roll: 0.0383, l_hip_pitch: 0.4831, l_knee: 0.6614, l_ankle_pitch: 0.266, l_ankle_roll: -0.043, r_hip_yaw: 0.0786, r_hip_roll: -0.0251, r_hip_pitch: 0.4247, r_knee: 0.6725, r_ankle_pitch: 0.3354,
    r_ankle_roll: 0.0206}
- beat: 12
  pose: {head_pan: -0.0576, head_tilt: -0.2262, l_shoulder_pitch: 0.9887, l_shoulder_roll: 0.7718, l_elbow: 0.9722, r_shoulder_pitch: 1.7124, r_shoulder_roll: -0.246, r_elbow: 2.0337, l_hip_yaw: 0.0838,
    l_hip_roll: 0.041, l_hip_pitch: 0.4833, l_knee: 0.6632, l_ankle_pitch: 0.2671, l_ankle_roll: -0.044, r_hip_yaw: 0.0782, r_hip_roll: -0.0223, r_hip_pitch: 0.4231, r_knee: 0.6711, r_ankle_pitch: 0.3351,
    r_ankle_roll: 0.0196}
- beat: 12.125
  pose: {head_pan: -0.0575, head_tilt: -0.2262, l_shoulder_pitch: 0.9879, l_shoulder_roll: 0.7733, l_elbow: 0.9716, r_shoulder_pitch: 1.7127, r_shoulder_roll: -0.2457, r_elbow: 2.0332, l_hip_yaw: 0.0832,
    l_hip_roll: 0.0439, l_hip_pitch: 0.4832, l_knee: 0.665, l_ankle_pitch: 0.2683, l_ankle_roll: -0.0451, r_hip_yaw: 0.0777, r_hip_roll: -0.0195, r_hip_pitch: 0.4211, r_knee: 0.6698, r_ankle_pitch: 0.335,
    r_ankle_roll: 0.0185}
- beat: 12.25
  pose: {head_pan: -0.0575, head_tilt: -0.2259, l_shoulder_pitch: 0.987, l_shoulder_roll: 0.7762, l_elbow: 0.9713, r_shoulder_pitch: 1.7129, r_shoulder_roll: -0.2453, r_elbow: 2.0326, l_hip_yaw: 0.0814,
    l_hip_roll: 0.049, l_hip_pitch: 0.4824, l_knee: 0.6685, l_ankle_pitch: 0.2707, l_ankle_roll: -0.0469, r_hip_yaw: 0.076, r_hip_roll: -0.0143, r_hip_pitch: 0.4167, r_knee: 0.6677, r_ankle_pitch: 0.3355,
    r_ankle_roll: 0.0166}
- beat: 12.375
  pose: {head_pan: -0.0572, head_tilt: -0.2247, l_shoulder_pitch: 0.9866, l_shoulder_roll: 0.7798, l_elbow: 0.9726, r_shoulder_pitch: 1.7126, r_shoulder_roll: -0.2455, r_elbow: 2.0325, l_hip_yaw: 0.0759,
    l_hip_roll: 0.0572, l_hip_pitch: 0.48, l_knee: 0.6743, l_ankle_pitch: 0.2747, l_ankle_roll: -0.05, r_hip_yaw: 0.0708, r_hip_roll: -0.006, r_hip_pitch: 0.408, r_knee: 0.6651, r_ankle_pitch: 0.3375, r_ankle_roll: 0.0135}
- beat: 12.5
  pose: {head_pan: -0.0563, head_tilt: -0.2231, l_shoulder_pitch: 0.9869, l_shoulder_roll: 0.7808, l_elbow: 0.9747, r_shoulder_pitch: 1.7116, r_shoulder_roll: -0.2454, r_elbow: 2.0337, l_hip_yaw: 0.0631,
    l_hip_roll: 0.0664, l_hip_pitch: 0.4761, l_knee: 0.6808, l_ankle_pitch: 0.2791, l_ankle_roll: -0.0533, r_hip_yaw: 0.0584, r_hip_roll: 0.0033, r_hip_pitch: 0.3952, r_knee: 0.6633, r_ankle_pitch: 0.3423,
    r_ankle_roll: 0.01}
- beat: 12.625
  pose: {head_pan: -0.0555, head_tilt: -0.2216, l_shoulder_pitch: 0.9871, l_shoulder_roll: 0.7798, l_elbow: 0.9763, r_shoulder_pitch: 1.7098, r_shoulder_roll: -0.2437, r_elbow: 2.0344, l_hip_yaw: 0.0449,
    l_hip_roll: 0.074, l_hip_pitch: 0.4727, l_knee: 0.686, l_ankle_pitch: 0.2817, l_ankle_roll: -0.0562, r_hip_yaw: 0.0405, r_hip_roll: 0.0111, r_hip_pitch: 0.3824, r_knee: 0.6627, r_ankle_pitch: 0.3487,
    r_ankle_roll: 0.0069}
- beat: 12.75
  pose: {head_pan: -0.055, head_tilt: -0.2203, l_shoulder_pitch: 0.9861, l_shoulder_roll: 0.7786, l_elbow: 0.9778, r_shoulder_pitch: 1.707, r_shoulder_roll: -0.2421, r_elbow: 2.0343, l_hip_yaw: 0.0271,
    l_hip_roll: 0.0792, l_hip_pitch: 0.4712, l_knee: 0.6892, l_ankle_pitch: 0.2824, l_ankle_roll: -0.0583, r_hip_yaw: 0.0231, r_hip_roll: 0.0164, r_hip_pitch: 0.3728, r_knee: 0.6626, r_ankle_pitch: 0.3541,
    r_ankle_roll: 0.0047}
- beat: 12.875
  pose: {head_pan: -0.0549, head_tilt: -0.2194, l_shoulder_pitch: 0.9847, l_shoulder_roll: 0.7781, l_elbow: 0.9785, r_shoulder_pitch: 1.7051, r_shoulder_roll: -0.2413, r_elbow: 2.0339, l_hip_yaw: 0.0146,
    l_hip_roll: 0.0822, l_hip_pitch: 0.4709, l_knee: 0.6907, l_ankle_pitch: 0.2822, l_ankle_roll: -0.0595, r_hip_yaw: 0.0107, r_hip_roll: 0.0194, r_hip_pitch: 0.3673, r_knee: 0.6626, r_ankle_pitch: 0.3576,
    r_ankle_roll: 0.0034}
- beat: 13
  pose: {head_pan: -0.0549, head_tilt: -0.2189, l_shoulder_pitch: 0.9837, l_shoulder_roll: 0.7779, l_elbow: 0.9788, r_shoulder_pitch: 1.7042, r_shoulder_roll: -0.241, r_elbow: 2.0336, l_hip_yaw: 0.0068,
    l_hip_roll: 0.0839, l_hip_pitch: 0.471, l_knee: 0.6915, l_ankle_pitch: 0.2819, l_ankle_roll: -0.0602, r_hip_yaw: 0.0029, r_hip_roll: 0.0211, r_hip_pitch: 0.3642, r_knee: 0.6626, r_ankle_pitch: 0.3596,
    r_ankle_roll: 0.0027}
- beat: 13.125
  pose: {head_pan: -0.0549, head_tilt: -0.2184, l_shoulder_pitch: 0.9826, l_shoulder_roll: 0.7778, l_elbow: 0.9789, r_shoulder_pitch: 1.7035, r_shoulder_roll: -0.2407, r_elbow: 2.0333, l_hip_yaw: -0.0013,
    l_hip_roll: 0.0855, l_hip_pitch: 0.4713, l_knee: 0.6921, l_ankle_pitch: 0.2814, l_ankle_roll: -0.0609, r_hip_yaw: -0.0051, r_hip_roll: 0.0227, r_hip_pitch: 0.3612, r_knee: 0.6626, r_ankle_pitch: 0.3617,
    r_ankle_roll: 0.002}
- beat: 13.25
  pose: {head_pan: -0.055, head_tilt: -0.2176, l_shoulder_pitch: 0.9806, l_shoulder_roll: 0.7777, l_elbow: 0.979, r_shoulder_pitch: 1.7025, r_shoulder_roll: -0.24, r_elbow: 2.0328, l_hip_yaw: -0.0156, l_hip_roll: 0.0882,
    l_hip_pitch: 0.472, l_knee: 0.693, l_ankle_pitch: 0.2802, l_ankle_roll: -0.0621, r_hip_yaw: -0.0193, r_hip_roll: 0.0252, r_hip_pitch: 0.3564, r_knee: 0.6626, r_ankle_pitch: 0.3652, r_ankle_roll: 0.001}
- beat: 13.375
  pose: {head_pan: -0.0552, head_tilt: -0.2169, l_shoulder_pitch: 0.9781, l_shoulder_roll: 0.7772, l_elbow: 0.9791, r_shoulder_pitch: 1.7008, r_shoulder_roll: -0.2386, r_elbow: 2.0325, l_hip_yaw: -0.0397,
    l_hip_roll: 0.0923, l_hip_pitch: 0.4742, l_knee: 0.6938, l_ankle_pitch: 0.2774, l_ankle_roll: -0.064, r_hip_yaw: -0.0434, r_hip_roll: 0.029, r_hip_pitch: 0.3496, r_knee: 0.6627, r_ankle_pitch: 0.3707,
    r_ankle_roll: -0.0006}
- beat: 13.5
  pose: {head_pan: -0.0554, head_tilt: -0.2163, l_shoulder_pitch: 0.9761, l_shoulder_roll: 0.775, l_elbow: 0.9801, r_shoulder_pitch: 1.6976, r_shoulder_roll: -0.2369, r_elbow: 2.0331, l_hip_yaw: -0.0731,
    l_hip_roll: 0.0973, l_hip_pitch: 0.4794, l_knee: 0.6934, l_ankle_pitch: 0.2718, l_ankle_roll: -0.0665, r_hip_yaw: -0.0768, r_hip_roll: 0.0332, r_hip_pitch: 0.343, r_knee: 0.6628, r_ankle_pitch: 0.3772,
    r_ankle_roll: -0.0023}
- beat: 13.625
  pose: {head_pan: -0.0554, head_tilt: -0.2155, l_shoulder_pitch: 0.9742, l_shoulder_roll: 0.7719, l_elbow: 0.9818, r_shoulder_pitch: 1.6938, r_shoulder_roll: -0.2372, r_elbow: 2.0343, l_hip_yaw: -0.1084,
    l_hip_roll: 0.1026, l_hip_pitch: 0.4879, l_knee: 0.691, l_ankle_pitch: 0.2634, l_ankle_roll: -0.0692, r_hip_yaw: -0.1124, r_hip_roll: 0.0372, r_hip_pitch: 0.34, r_knee: 0.6628, r_ankle_pitch: 0.3828,
    r_ankle_roll: -0.0037}
- beat: 13.75
  pose: {head_pan: -0.0555, head_tilt: -0.214, l_shoulder_pitch: 0.9752, l_shoulder_roll: 0.7701, l_elbow: 0.9823, r_shoulder_pitch: 1.6923, r_shoulder_roll: -0.2405, r_elbow: 2.036, l_hip_yaw: -0.1371,
    l_hip_roll: 0.1081, l_hip_pitch: 0.4967, l_knee: 0.6882, l_ankle_pitch: 0.2555, l_ankle_roll: -0.0719, r_hip_yaw: -0.1414, r_hip_roll: 0.0413, r_hip_pitch: 0.3395, r_knee: 0.6623, r_ankle_pitch: 0.3864,
    r_ankle_roll: -0.005}
- beat: 13.875
  pose: {head_pan: -0.0556, head_tilt: -0.2126, l_shoulder_pitch: 0.9775, l_shoulder_roll: 0.769, l_elbow: 0.9825, r_shoulder_pitch: 1.6932, r_shoulder_roll: -0.2438, r_elbow: 2.0374, l_hip_yaw: -0.1557,
    l_hip_roll: 0.1124, l_hip_pitch: 0.5032, l_knee: 0.6861, l_ankle_pitch: 0.2499, l_ankle_roll: -0.074, r_hip_yaw: -0.1603, r_hip_roll: 0.0446, r_hip_pitch: 0.3401, r_knee: 0.6618, r_ankle_pitch: 0.3883,
    r_ankle_roll: -0.006}
- beat: 14
  pose: {head_pan: -0.0556, head_tilt: -0.2115, l_shoulder_pitch: 0.9794, l_shoulder_roll: 0.7683, l_elbow: 0.9828, r_shoulder_pitch: 1.6942, r_shoulder_roll: -0.246, r_elbow: 2.0382, l_hip_yaw: -0.167,
    l_hip_roll: 0.1152, l_hip_pitch: 0.5074, l_knee: 0.6848, l_ankle_pitch: 0.2464, l_ankle_roll: -0.0753, r_hip_yaw: -0.1717, r_hip_roll: 0.0467, r_hip_pitch: 0.3407, r_knee: 0.6615, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0066}
- beat: 14.125
  pose: {head_pan: -0.0556, head_tilt: -0.2104, l_shoulder_pitch: 0.9821, l_shoulder_roll: 0.7677, l_elbow: 0.9828, r_shoulder_pitch: 1.6954, r_shoulder_roll: -0.2478, r_elbow: 2.0387, l_hip_yaw: -0.1782,
    l_hip_roll: 0.1185, l_hip_pitch: 0.5119, l_knee: 0.6832, l_ankle_pitch: 0.2426, l_ankle_roll: -0.0768, r_hip_yaw: -0.1832, r_hip_roll: 0.0492, r_hip_pitch: 0.3416, r_knee: 0.661, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0074}
- beat: 14.25
  pose: {head_pan: -0.0554, head_tilt: -0.2085, l_shoulder_pitch: 0.9874, l_shoulder_roll: 0.767, l_elbow: 0.9823, r_shoulder_pitch: 1.6974, r_shoulder_roll: -0.2502, r_elbow: 2.0394, l_hip_yaw: -0.1971,
    l_hip_roll: 0.1245, l_hip_pitch: 0.5199, l_knee: 0.6806, l_ankle_pitch: 0.2361, l_ankle_roll: -0.0796, r_hip_yaw: -0.2024, r_hip_roll: 0.0539, r_hip_pitch: 0.3436, r_knee: 0.6602, r_ankle_pitch: 0.3915,
    r_ankle_roll: -0.0088}
- beat: 14.375
  pose: {head_pan: -0.0547, head_tilt: -0.2058, l_shoulder_pitch: 0.9977, l_shoulder_roll: 0.7662, l_elbow: 0.9791, r_shoulder_pitch: 1.7009, r_shoulder_roll: -0.2517, r_elbow: 2.0397, l_hip_yaw: -0.2245,
    l_hip_roll: 0.1354, l_hip_pitch: 0.5332, l_knee: 0.676, l_ankle_pitch: 0.2256, l_ankle_roll: -0.0846, r_hip_yaw: -0.2306, r_hip_roll: 0.0624, r_hip_pitch: 0.3482, r_knee: 0.6585, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0114}
- beat: 14.5
  pose: {head_pan: -0.0527, head_tilt: -0.2034, l_shoulder_pitch: 1.0115, l_shoulder_roll: 0.7643, l_elbow: 0.9722, r_shoulder_pitch: 1.7108, r_shoulder_roll: -0.2531, r_elbow: 2.0402, l_hip_yaw: -0.2508,
    l_hip_roll: 0.1473, l_hip_pitch: 0.5468, l_knee: 0.671, l_ankle_pitch: 0.2148, l_ankle_roll: -0.0899, r_hip_yaw: -0.2577, r_hip_roll: 0.072, r_hip_pitch: 0.3536, r_knee: 0.6568, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0143}
- beat: 14.625
  pose: {head_pan: -0.0495, head_tilt: -0.2014, l_shoulder_pitch: 1.0185, l_shoulder_roll: 0.7589, l_elbow: 0.9696, r_shoulder_pitch: 1.7202, r_shoulder_roll: -0.2525, r_elbow: 2.0383, l_hip_yaw: -0.2533,
    l_hip_roll: 0.1533, l_hip_pitch: 0.5518, l_knee: 0.6713, l_ankle_pitch: 0.2129, l_ankle_roll: -0.0922, r_hip_yaw: -0.2604, r_hip_roll: 0.0776, r_hip_pitch: 0.356, r_knee: 0.6543, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0161}
- beat: 14.75
  pose: {head_pan: -0.0478, head_tilt: -0.2014, l_shoulder_pitch: 1.0167, l_shoulder_roll: 0.747, l_elbow: 0.9727, r_shoulder_pitch: 1.7184, r_shoulder_roll: -0.2546, r_elbow: 2.0375, l_hip_yaw: -0.2271,
    l_hip_roll: 0.1544, l_hip_pitch: 0.5477, l_knee: 0.6793, l_ankle_pitch: 0.2221, l_ankle_roll: -0.0915, r_hip_yaw: -0.2339, r_hip_roll: 0.0806, r_hip_pitch: 0.3545, r_knee: 0.6494, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.0174}
- beat: 14.875
  pose: {head_pan: -0.0478, head_tilt: -0.2024, l_shoulder_pitch: 1.0147, l_shoulder_roll: 0.7338, l_elbow: 0.973, r_shoulder_pitch: 1.7186, r_shoulder_roll: -0.2609, r_elbow: 2.0395, l_hip_yaw: -0.1948,
    l_hip_roll: 0.1531, l_hip_pitch: 0.5413, l_knee: 0.6876, l_ankle_pitch: 0.233, l_ankle_roll: -0.0896, r_hip_yaw: -0.2011, r_hip_roll: 0.0815, r_hip_pitch: 0.3532, r_knee: 0.645, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.0178}
- beat: 15
  pose: {head_pan: -0.0483, head_tilt: -0.2033, l_shoulder_pitch: 1.0131, l_shoulder_roll: 0.724, l_elbow: 0.9721, r_shoulder_pitch: 1.7205, r_shoulder_roll: -0.2662, r_elbow: 2.0415, l_hip_yaw: -0.1699,
    l_hip_roll: 0.1512, l_hip_pitch: 0.5365, l_knee: 0.6929, l_ankle_pitch: 0.2407, l_ankle_roll: -0.088, r_hip_yaw: -0.1759, r_hip_roll: 0.0811, r_hip_pitch: 0.3532, r_knee: 0.6424, r_ankle_pitch: 0.3727,
    r_ankle_roll: -0.0176}
- beat: 15.125
  pose: {head_pan: -0.0492, head_tilt: -0.2044, l_shoulder_pitch: 1.0115, l_shoulder_roll: 0.7135, l_elbow: 0.9705, r_shoulder_pitch: 1.7233, r_shoulder_roll: -0.2718, r_elbow: 2.0442, l_hip_yaw: -0.1407,
    l_hip_roll: 0.1487, l_hip_pitch: 0.531, l_knee: 0.6981, l_ankle_pitch: 0.249, l_ankle_roll: -0.086, r_hip_yaw: -0.1464, r_hip_roll: 0.08, r_hip_pitch: 0.3543, r_knee: 0.6397, r_ankle_pitch: 0.3667,
    r_ankle_roll: -0.0171}
- beat: 15.25
  pose: {head_pan: -0.0516, head_tilt: -0.2066, l_shoulder_pitch: 1.01, l_shoulder_roll: 0.6951, l_elbow: 0.9661, r_shoulder_pitch: 1.7285, r_shoulder_roll: -0.2806, r_elbow: 2.0497, l_hip_yaw: -0.083,
    l_hip_roll: 0.1437, l_hip_pitch: 0.5213, l_knee: 0.7065, l_ankle_pitch: 0.2639, l_ankle_roll: -0.0824, r_hip_yaw: -0.0883, r_hip_roll: 0.077, r_hip_pitch: 0.3587, r_knee: 0.635, r_ankle_pitch: 0.3545,
    r_ankle_roll: -0.0156}
- beat: 15.375
  pose: {head_pan: -0.057, head_tilt: -0.2098, l_shoulder_pitch: 1.0204, l_shoulder_roll: 0.6663, l_elbow: 0.9533, r_shoulder_pitch: 1.7337, r_shoulder_roll: -0.2879, r_elbow: 2.0608, l_hip_yaw: 0.0251,
    l_hip_roll: 0.1353, l_hip_pitch: 0.5079, l_knee: 0.7176, l_ankle_pitch: 0.2874, l_ankle_roll: -0.077, r_hip_yaw: 0.02, r_hip_roll: 0.0697, r_hip_pitch: 0.3739, r_knee: 0.6264, r_ankle_pitch: 0.3297,
    r_ankle_roll: -0.0113}
- beat: 15.5
  pose: {head_pan: -0.0625, head_tilt: -0.2132, l_shoulder_pitch: 1.0557, l_shoulder_roll: 0.6309, l_elbow: 0.9395, r_shoulder_pitch: 1.7359, r_shoulder_roll: -0.2814, r_elbow: 2.0704, l_hip_yaw: 0.1642,
    l_hip_roll: 0.1204, l_hip_pitch: 0.4999, l_knee: 0.7245, l_ankle_pitch: 0.3094, l_ankle_roll: -0.0704, r_hip_yaw: 0.1583, r_hip_roll: 0.0512, r_hip_pitch: 0.4064, r_knee: 0.6165, r_ankle_pitch: 0.2944,
    r_ankle_roll: -0.001}
- beat: 15.625
  pose: {head_pan: -0.0626, head_tilt: -0.2189, l_shoulder_pitch: 1.0814, l_shoulder_roll: 0.6168, l_elbow: 0.9536, r_shoulder_pitch: 1.7328, r_shoulder_roll: -0.2635, r_elbow: 2.0645, l_hip_yaw: 0.2729,
    l_hip_roll: 0.0953, l_hip_pitch: 0.4981, l_knee: 0.7214, l_ankle_pitch: 0.3196, l_ankle_roll: -0.0619, r_hip_yaw: 0.2655, r_hip_roll: 0.0192, r_hip_pitch: 0.4423, r_knee: 0.6127, r_ankle_pitch: 0.2663,
    r_ankle_roll: 0.0145}
- beat: 15.75
  pose: {head_pan: -0.0616, head_tilt: -0.2222, l_shoulder_pitch: 1.0846, l_shoulder_roll: 0.6302, l_elbow: 0.9735, r_shoulder_pitch: 1.7367, r_shoulder_roll: -0.2552, r_elbow: 2.061, l_hip_yaw: 0.3247,
    l_hip_roll: 0.0719, l_hip_pitch: 0.4967, l_knee: 0.7137, l_ankle_pitch: 0.3207, l_ankle_roll: -0.0545, r_hip_yaw: 0.3163, r_hip_roll: -0.0087, r_hip_pitch: 0.4639, r_knee: 0.6142, r_ankle_pitch: 0.2538,
    r_ankle_roll: 0.0265}
- beat: 15.875
  pose: {head_pan: -0.0615, head_tilt: -0.223, l_shoulder_pitch: 1.0833, l_shoulder_roll: 0.6414, l_elbow: 0.9803, r_shoulder_pitch: 1.7431, r_shoulder_roll: -0.2545, r_elbow: 2.0628, l_hip_yaw: 0.3432,
    l_hip_roll: 0.0588, l_hip_pitch: 0.4958, l_knee: 0.7083, l_ankle_pitch: 0.3196, l_ankle_roll: -0.0504, r_hip_yaw: 0.3344, r_hip_roll: -0.0235, r_hip_pitch: 0.4733, r_knee: 0.6162, r_ankle_pitch: 0.2497,
    r_ankle_roll: 0.0324}
- beat: 16
  pose: {head_pan: -0.0616, head_tilt: -0.2232, l_shoulder_pitch: 1.0822, l_shoulder_roll: 0.6464, l_elbow: 0.9815, r_shoulder_pitch: 1.7465, r_shoulder_roll: -0.2551, r_elbow: 2.0646, l_hip_yaw: 0.349,
    l_hip_roll: 0.0531, l_hip_pitch: 0.4953, l_knee: 0.7057, l_ankle_pitch: 0.3187, l_ankle_roll: -0.0485, r_hip_yaw: 0.34, r_hip_roll: -0.0298, r_hip_pitch: 0.4769, r_knee: 0.6173, r_ankle_pitch: 0.2486,
    r_ankle_roll: 0.0349}
