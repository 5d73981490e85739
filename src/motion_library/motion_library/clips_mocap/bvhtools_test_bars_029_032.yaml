# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_029_032
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 29-32, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0147, head_tilt: -0.068, l_shoulder_pitch: 0.3809, l_shoulder_roll: 0.1613, l_elbow: 0.7713, r_shoulder_pitch: 0.6538, r_shoulder_roll: -0.4952, r_elbow: 1.8341, l_hip_yaw: 0.0213,
    l_hip_roll: 0.0238, l_hip_pitch: 0.4971, l_knee: 0.7005, l_ankle_pitch: 0.2677, l_ankle_roll: 0.0033, r_hip_yaw: 0.0228, r_hip_roll: 0.0467, r_hip_pitch: 0.3357, r_knee: 0.6527, r_ankle_pitch: 0.3815,
    r_ankle_roll: -0.0197}
- beat: 0.125
  pose: {head_pan: -0.0224, head_tilt: -0.0655, l_shoulder_pitch: 0.3807, l_shoulder_roll: 0.1599, l_elbow: 0.7712, r_shoulder_pitch: 0.6536, r_shoulder_roll: -0.496, r_elbow: 1.8343, l_hip_yaw: 0.0246,
    l_hip_roll: 0.0225, l_hip_pitch: 0.4953, l_knee: 0.7002, l_ankle_pitch: 0.2686, l_ankle_roll: 0.0038, r_hip_yaw: 0.026, r_hip_roll: 0.0454, r_hip_pitch: 0.3356, r_knee: 0.6535, r_ankle_pitch: 0.3816,
    r_ankle_roll: -0.0191}
- beat: 0.25
  pose: {head_pan: -0.0353, head_tilt: -0.0653, l_shoulder_pitch: 0.3804, l_shoulder_roll: 0.1582, l_elbow: 0.771, r_shoulder_pitch: 0.6537, r_shoulder_roll: -0.4972, r_elbow: 1.8348, l_hip_yaw: 0.0295,
    l_hip_roll: 0.0198, l_hip_pitch: 0.4924, l_knee: 0.6994, l_ankle_pitch: 0.2697, l_ankle_roll: 0.0048, r_hip_yaw: 0.031, r_hip_roll: 0.0427, r_hip_pitch: 0.3356, r_knee: 0.655, r_ankle_pitch: 0.3821,
    r_ankle_roll: -0.0181}
- beat: 0.375
  pose: {head_pan: -0.0527, head_tilt: -0.0725, l_shoulder_pitch: 0.3802, l_shoulder_roll: 0.1565, l_elbow: 0.7702, r_shoulder_pitch: 0.6546, r_shoulder_roll: -0.4987, r_elbow: 1.8352, l_hip_yaw: 0.0361,
    l_hip_roll: 0.0148, l_hip_pitch: 0.4879, l_knee: 0.6972, l_ankle_pitch: 0.2706, l_ankle_roll: 0.0067, r_hip_yaw: 0.0375, r_hip_roll: 0.0376, r_hip_pitch: 0.3362, r_knee: 0.658, r_ankle_pitch: 0.383,
    r_ankle_roll: -0.0162}
- beat: 0.5
  pose: {head_pan: -0.066, head_tilt: -0.0874, l_shoulder_pitch: 0.3804, l_shoulder_roll: 0.1555, l_elbow: 0.7695, r_shoulder_pitch: 0.6555, r_shoulder_roll: -0.5001, r_elbow: 1.835, l_hip_yaw: 0.0428,
    l_hip_roll: 0.0082, l_hip_pitch: 0.4833, l_knee: 0.6937, l_ankle_pitch: 0.2706, l_ankle_roll: 0.009, r_hip_yaw: 0.0442, r_hip_roll: 0.0311, r_hip_pitch: 0.3379, r_knee: 0.6619, r_ankle_pitch: 0.3843,
    r_ankle_roll: -0.0138}
- beat: 0.625
  pose: {head_pan: -0.0709, head_tilt: -0.1007, l_shoulder_pitch: 0.3821, l_shoulder_roll: 0.1552, l_elbow: 0.7699, r_shoulder_pitch: 0.6568, r_shoulder_roll: -0.5012, r_elbow: 1.8353, l_hip_yaw: 0.0482,
    l_hip_roll: 0.0032, l_hip_pitch: 0.4808, l_knee: 0.6906, l_ankle_pitch: 0.27, l_ankle_roll: 0.0108, r_hip_yaw: 0.0496, r_hip_roll: 0.026, r_hip_pitch: 0.3404, r_knee: 0.6648, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.012}
- beat: 0.75
  pose: {head_pan: -0.0714, head_tilt: -0.108, l_shoulder_pitch: 0.3843, l_shoulder_roll: 0.1543, l_elbow: 0.7712, r_shoulder_pitch: 0.6591, r_shoulder_roll: -0.5025, r_elbow: 1.8361, l_hip_yaw: 0.0518,
    l_hip_roll: 0.0006, l_hip_pitch: 0.4801, l_knee: 0.6888, l_ankle_pitch: 0.2694, l_ankle_roll: 0.0117, r_hip_yaw: 0.0532, r_hip_roll: 0.0233, r_hip_pitch: 0.3426, r_knee: 0.6661, r_ankle_pitch: 0.3842,
    r_ankle_roll: -0.011}
- beat: 0.875
  pose: {head_pan: -0.071, head_tilt: -0.1115, l_shoulder_pitch: 0.3856, l_shoulder_roll: 0.1533, l_elbow: 0.7724, r_shoulder_pitch: 0.6608, r_shoulder_roll: -0.5033, r_elbow: 1.8367, l_hip_yaw: 0.0538,
    l_hip_roll: -0.0005, l_hip_pitch: 0.48, l_knee: 0.6879, l_ankle_pitch: 0.2691, l_ankle_roll: 0.0122, r_hip_yaw: 0.0552, r_hip_roll: 0.0221, r_hip_pitch: 0.344, r_knee: 0.6666, r_ankle_pitch: 0.3838,
    r_ankle_roll: -0.0105}
- beat: 1
  pose: {head_pan: -0.0707, head_tilt: -0.1132, l_shoulder_pitch: 0.3862, l_shoulder_roll: 0.1526, l_elbow: 0.7731, r_shoulder_pitch: 0.6617, r_shoulder_roll: -0.5036, r_elbow: 1.8368, l_hip_yaw: 0.0549,
    l_hip_roll: -0.0011, l_hip_pitch: 0.4801, l_knee: 0.6874, l_ankle_pitch: 0.2689, l_ankle_roll: 0.0124, r_hip_yaw: 0.0563, r_hip_roll: 0.0216, r_hip_pitch: 0.3448, r_knee: 0.6668, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0103}
- beat: 1.125
  pose: {head_pan: -0.0704, head_tilt: -0.1146, l_shoulder_pitch: 0.3868, l_shoulder_roll: 0.1519, l_elbow: 0.7737, r_shoulder_pitch: 0.6624, r_shoulder_roll: -0.5037, r_elbow: 1.8367, l_hip_yaw: 0.056,
    l_hip_roll: -0.0015, l_hip_pitch: 0.4803, l_knee: 0.6871, l_ankle_pitch: 0.2687, l_ankle_roll: 0.0125, r_hip_yaw: 0.0574, r_hip_roll: 0.0211, r_hip_pitch: 0.3456, r_knee: 0.6669, r_ankle_pitch: 0.3832,
    r_ankle_roll: -0.0101}
- beat: 1.25
  pose: {head_pan: -0.0698, head_tilt: -0.1165, l_shoulder_pitch: 0.3877, l_shoulder_roll: 0.1508, l_elbow: 0.7743, r_shoulder_pitch: 0.663, r_shoulder_roll: -0.503, r_elbow: 1.8362, l_hip_yaw: 0.0575,
    l_hip_roll: -0.0018, l_hip_pitch: 0.4811, l_knee: 0.6866, l_ankle_pitch: 0.2682, l_ankle_roll: 0.0126, r_hip_yaw: 0.0589, r_hip_roll: 0.0208, r_hip_pitch: 0.3471, r_knee: 0.6667, r_ankle_pitch: 0.3824,
    r_ankle_roll: -0.01}
- beat: 1.375
  pose: {head_pan: -0.0688, head_tilt: -0.1178, l_shoulder_pitch: 0.3896, l_shoulder_roll: 0.1497, l_elbow: 0.7747, r_shoulder_pitch: 0.6629, r_shoulder_roll: -0.5015, r_elbow: 1.8359, l_hip_yaw: 0.059,
    l_hip_roll: -0.0017, l_hip_pitch: 0.4839, l_knee: 0.6856, l_ankle_pitch: 0.2668, l_ankle_roll: 0.0126, r_hip_yaw: 0.0604, r_hip_roll: 0.0209, r_hip_pitch: 0.3506, r_knee: 0.6659, r_ankle_pitch: 0.3805,
    r_ankle_roll: -0.01}
- beat: 1.5
  pose: {head_pan: -0.0673, head_tilt: -0.117, l_shoulder_pitch: 0.3941, l_shoulder_roll: 0.1497, l_elbow: 0.776, r_shoulder_pitch: 0.6693, r_shoulder_roll: -0.5028, r_elbow: 1.8377, l_hip_yaw: 0.0593,
    l_hip_roll: -0.0027, l_hip_pitch: 0.4914, l_knee: 0.6818, l_ankle_pitch: 0.2618, l_ankle_roll: 0.013, r_hip_yaw: 0.0609, r_hip_roll: 0.0199, r_hip_pitch: 0.3595, r_knee: 0.6649, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0096}
- beat: 1.625
  pose: {head_pan: -0.0661, head_tilt: -0.1153, l_shoulder_pitch: 0.3998, l_shoulder_roll: 0.1522, l_elbow: 0.7778, r_shoulder_pitch: 0.6863, r_shoulder_roll: -0.5054, r_elbow: 1.8381, l_hip_yaw: 0.06,
    l_hip_roll: -0.0056, l_hip_pitch: 0.5019, l_knee: 0.6752, l_ankle_pitch: 0.2539, l_ankle_roll: 0.014, r_hip_yaw: 0.0618, r_hip_roll: 0.0169, r_hip_pitch: 0.3736, r_knee: 0.6643, r_ankle_pitch: 0.3714,
    r_ankle_roll: -0.0086}
- beat: 1.75
  pose: {head_pan: -0.0651, head_tilt: -0.1132, l_shoulder_pitch: 0.4014, l_shoulder_roll: 0.1574, l_elbow: 0.7798, r_shoulder_pitch: 0.7015, r_shoulder_roll: -0.5037, r_elbow: 1.8376, l_hip_yaw: 0.061,
    l_hip_roll: -0.0079, l_hip_pitch: 0.5095, l_knee: 0.6701, l_ankle_pitch: 0.2481, l_ankle_roll: 0.0146, r_hip_yaw: 0.063, r_hip_roll: 0.0146, r_hip_pitch: 0.384, r_knee: 0.664, r_ankle_pitch: 0.3675,
    r_ankle_roll: -0.0079}
- beat: 1.875
  pose: {head_pan: -0.0644, head_tilt: -0.1117, l_shoulder_pitch: 0.4008, l_shoulder_roll: 0.1611, l_elbow: 0.7798, r_shoulder_pitch: 0.7082, r_shoulder_roll: -0.4998, r_elbow: 1.8363, l_hip_yaw: 0.0608,
    l_hip_roll: -0.0088, l_hip_pitch: 0.5128, l_knee: 0.6679, l_ankle_pitch: 0.2455, l_ankle_roll: 0.0148, r_hip_yaw: 0.0629, r_hip_roll: 0.0136, r_hip_pitch: 0.3884, r_knee: 0.664, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.0077}
- beat: 2
  pose: {head_pan: -0.064, head_tilt: -0.1106, l_shoulder_pitch: 0.4002, l_shoulder_roll: 0.1627, l_elbow: 0.7791, r_shoulder_pitch: 0.7105, r_shoulder_roll: -0.4971, r_elbow: 1.8354, l_hip_yaw: 0.0601,
    l_hip_roll: -0.0093, l_hip_pitch: 0.5142, l_knee: 0.6668, l_ankle_pitch: 0.2442, l_ankle_roll: 0.0149, r_hip_yaw: 0.0622, r_hip_roll: 0.0132, r_hip_pitch: 0.3902, r_knee: 0.6641, r_ankle_pitch: 0.3656,
    r_ankle_roll: -0.0077}
- beat: 2.125
  pose: {head_pan: -0.0637, head_tilt: -0.1094, l_shoulder_pitch: 0.3994, l_shoulder_roll: 0.1635, l_elbow: 0.7778, r_shoulder_pitch: 0.7111, r_shoulder_roll: -0.4945, r_elbow: 1.8345, l_hip_yaw: 0.0587,
    l_hip_roll: -0.0096, l_hip_pitch: 0.515, l_knee: 0.6659, l_ankle_pitch: 0.2432, l_ankle_roll: 0.0149, r_hip_yaw: 0.0608, r_hip_roll: 0.0128, r_hip_pitch: 0.3911, r_knee: 0.6644, r_ankle_pitch: 0.3656,
    r_ankle_roll: -0.0076}
- beat: 2.25
  pose: {head_pan: -0.0637, head_tilt: -0.1066, l_shoulder_pitch: 0.3976, l_shoulder_roll: 0.1633, l_elbow: 0.7761, r_shoulder_pitch: 0.7101, r_shoulder_roll: -0.4915, r_elbow: 1.8346, l_hip_yaw: 0.055,
    l_hip_roll: -0.01, l_hip_pitch: 0.5161, l_knee: 0.6648, l_ankle_pitch: 0.2417, l_ankle_roll: 0.015, r_hip_yaw: 0.0571, r_hip_roll: 0.0125, r_hip_pitch: 0.3918, r_knee: 0.665, r_ankle_pitch: 0.3662,
    r_ankle_roll: -0.0076}
- beat: 2.375
  pose: {head_pan: -0.0654, head_tilt: -0.099, l_shoulder_pitch: 0.3953, l_shoulder_roll: 0.1625, l_elbow: 0.7774, r_shoulder_pitch: 0.7095, r_shoulder_roll: -0.4908, r_elbow: 1.8392, l_hip_yaw: 0.0454,
    l_hip_roll: -0.0092, l_hip_pitch: 0.5184, l_knee: 0.6636, l_ankle_pitch: 0.2391, l_ankle_roll: 0.0147, r_hip_yaw: 0.0475, r_hip_roll: 0.0135, r_hip_pitch: 0.3914, r_knee: 0.6654, r_ankle_pitch: 0.3678,
    r_ankle_roll: -0.0081}
- beat: 2.5
  pose: {head_pan: -0.0687, head_tilt: -0.0889, l_shoulder_pitch: 0.4004, l_shoulder_roll: 0.1636, l_elbow: 0.7804, r_shoulder_pitch: 0.7164, r_shoulder_roll: -0.4905, r_elbow: 1.842, l_hip_yaw: 0.0279,
    l_hip_roll: -0.0058, l_hip_pitch: 0.5231, l_knee: 0.6629, l_ankle_pitch: 0.2348, l_ankle_roll: 0.0133, r_hip_yaw: 0.0301, r_hip_roll: 0.0172, r_hip_pitch: 0.39, r_knee: 0.6651, r_ankle_pitch: 0.3701,
    r_ankle_roll: -0.0097}
- beat: 2.625
  pose: {head_pan: -0.0702, head_tilt: -0.0848, l_shoulder_pitch: 0.4146, l_shoulder_roll: 0.1646, l_elbow: 0.7821, r_shoulder_pitch: 0.7257, r_shoulder_roll: -0.4872, r_elbow: 1.8373, l_hip_yaw: 0.0069,
    l_hip_roll: -0.0021, l_hip_pitch: 0.5304, l_knee: 0.6604, l_ankle_pitch: 0.2278, l_ankle_roll: 0.0118, r_hip_yaw: 0.0091, r_hip_roll: 0.0209, r_hip_pitch: 0.391, r_knee: 0.665, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.0114}
- beat: 2.75
  pose: {head_pan: -0.0711, head_tilt: -0.0857, l_shoulder_pitch: 0.4233, l_shoulder_roll: 0.1664, l_elbow: 0.787, r_shoulder_pitch: 0.7289, r_shoulder_roll: -0.4837, r_elbow: 1.8355, l_hip_yaw: -0.0087,
    l_hip_roll: 0.0018, l_hip_pitch: 0.5382, l_knee: 0.6581, l_ankle_pitch: 0.2216, l_ankle_roll: 0.0102, r_hip_yaw: -0.0064, r_hip_roll: 0.0248, r_hip_pitch: 0.3939, r_knee: 0.6641, r_ankle_pitch: 0.3719,
    r_ankle_roll: -0.0129}
- beat: 2.875
  pose: {head_pan: -0.072, head_tilt: -0.0873, l_shoulder_pitch: 0.4261, l_shoulder_roll: 0.1691, l_elbow: 0.7928, r_shoulder_pitch: 0.7309, r_shoulder_roll: -0.4816, r_elbow: 1.8366, l_hip_yaw: -0.0171,
    l_hip_roll: 0.0054, l_hip_pitch: 0.5437, l_knee: 0.6574, l_ankle_pitch: 0.2182, l_ankle_roll: 0.0088, r_hip_yaw: -0.0147, r_hip_roll: 0.0284, r_hip_pitch: 0.3958, r_knee: 0.6625, r_ankle_pitch: 0.3712,
    r_ankle_roll: -0.0143}
- beat: 3
  pose: {head_pan: -0.0728, head_tilt: -0.0883, l_shoulder_pitch: 0.4273, l_shoulder_roll: 0.1711, l_elbow: 0.7966, r_shoulder_pitch: 0.7326, r_shoulder_roll: -0.4802, r_elbow: 1.8374, l_hip_yaw: -0.0214,
    l_hip_roll: 0.008, l_hip_pitch: 0.547, l_knee: 0.6574, l_ankle_pitch: 0.2165, l_ankle_roll: 0.0078, r_hip_yaw: -0.019, r_hip_roll: 0.0309, r_hip_pitch: 0.3969, r_knee: 0.6612, r_ankle_pitch: 0.3705,
    r_ankle_roll: -0.0153}
- beat: 3.125
  pose: {head_pan: -0.0737, head_tilt: -0.0894, l_shoulder_pitch: 0.4285, l_shoulder_roll: 0.1732, l_elbow: 0.7997, r_shoulder_pitch: 0.7349, r_shoulder_roll: -0.4785, r_elbow: 1.8378, l_hip_yaw: -0.0251,
    l_hip_roll: 0.0111, l_hip_pitch: 0.5503, l_knee: 0.6579, l_ankle_pitch: 0.2152, l_ankle_roll: 0.0066, r_hip_yaw: -0.0227, r_hip_roll: 0.034, r_hip_pitch: 0.3976, r_knee: 0.6595, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0164}
- beat: 3.25
  pose: {head_pan: -0.0754, head_tilt: -0.0912, l_shoulder_pitch: 0.4308, l_shoulder_roll: 0.177, l_elbow: 0.803, r_shoulder_pitch: 0.7389, r_shoulder_roll: -0.4752, r_elbow: 1.8374, l_hip_yaw: -0.0305,
    l_hip_roll: 0.0172, l_hip_pitch: 0.5554, l_knee: 0.6598, l_ankle_pitch: 0.2139, l_ankle_roll: 0.0043, r_hip_yaw: -0.028, r_hip_roll: 0.04, r_hip_pitch: 0.3979, r_knee: 0.6561, r_ankle_pitch: 0.3677,
    r_ankle_roll: -0.0186}
- beat: 3.375
  pose: {head_pan: -0.0781, head_tilt: -0.0942, l_shoulder_pitch: 0.4321, l_shoulder_roll: 0.183, l_elbow: 0.8027, r_shoulder_pitch: 0.7434, r_shoulder_roll: -0.469, r_elbow: 1.8345, l_hip_yaw: -0.0365,
    l_hip_roll: 0.0282, l_hip_pitch: 0.5599, l_knee: 0.6665, l_ankle_pitch: 0.2158, l_ankle_roll: 0.0003, r_hip_yaw: -0.034, r_hip_roll: 0.0508, r_hip_pitch: 0.3934, r_knee: 0.6498, r_ankle_pitch: 0.3658,
    r_ankle_roll: -0.0224}
- beat: 3.5
  pose: {head_pan: -0.0803, head_tilt: -0.0974, l_shoulder_pitch: 0.425, l_shoulder_roll: 0.1884, l_elbow: 0.8003, r_shoulder_pitch: 0.7432, r_shoulder_roll: -0.4654, r_elbow: 1.8347, l_hip_yaw: -0.042,
    l_hip_roll: 0.0399, l_hip_pitch: 0.5572, l_knee: 0.6781, l_ankle_pitch: 0.2236, l_ankle_roll: -0.0039, r_hip_yaw: -0.0397, r_hip_roll: 0.0623, r_hip_pitch: 0.3794, r_knee: 0.6439, r_ankle_pitch: 0.3673,
    r_ankle_roll: -0.0264}
- beat: 3.625
  pose: {head_pan: -0.0813, head_tilt: -0.0985, l_shoulder_pitch: 0.4101, l_shoulder_roll: 0.1857, l_elbow: 0.7984, r_shoulder_pitch: 0.7348, r_shoulder_roll: -0.4683, r_elbow: 1.8383, l_hip_yaw: -0.0478,
    l_hip_roll: 0.0445, l_hip_pitch: 0.5487, l_knee: 0.687, l_ankle_pitch: 0.2318, l_ankle_roll: -0.0055, r_hip_yaw: -0.0457, r_hip_roll: 0.0668, r_hip_pitch: 0.3637, r_knee: 0.6427, r_ankle_pitch: 0.3726,
    r_ankle_roll: -0.0279}
- beat: 3.75
  pose: {head_pan: -0.0834, head_tilt: -0.097, l_shoulder_pitch: 0.3958, l_shoulder_roll: 0.1828, l_elbow: 0.8006, r_shoulder_pitch: 0.7269, r_shoulder_roll: -0.4688, r_elbow: 1.8382, l_hip_yaw: -0.0505,
    l_hip_roll: 0.0455, l_hip_pitch: 0.5443, l_knee: 0.6904, l_ankle_pitch: 0.2355, l_ankle_roll: -0.0058, r_hip_yaw: -0.0485, r_hip_roll: 0.0677, r_hip_pitch: 0.3566, r_knee: 0.6427, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0281}
- beat: 3.875
  pose: {head_pan: -0.0857, head_tilt: -0.0941, l_shoulder_pitch: 0.388, l_shoulder_roll: 0.1836, l_elbow: 0.8046, r_shoulder_pitch: 0.7253, r_shoulder_roll: -0.4671, r_elbow: 1.8376, l_hip_yaw: -0.0497,
    l_hip_roll: 0.0463, l_hip_pitch: 0.5452, l_knee: 0.6907, l_ankle_pitch: 0.2356, l_ankle_roll: -0.0061, r_hip_yaw: -0.0477, r_hip_roll: 0.0685, r_hip_pitch: 0.3572, r_knee: 0.6419, r_ankle_pitch: 0.3749,
    r_ankle_roll: -0.0284}
- beat: 4
  pose: {head_pan: -0.0873, head_tilt: -0.0917, l_shoulder_pitch: 0.3846, l_shoulder_roll: 0.1855, l_elbow: 0.8081, r_shoulder_pitch: 0.727, r_shoulder_roll: -0.4651, r_elbow: 1.8374, l_hip_yaw: -0.0476,
    l_hip_roll: 0.047, l_hip_pitch: 0.548, l_knee: 0.69, l_ankle_pitch: 0.2345, l_ankle_roll: -0.0063, r_hip_yaw: -0.0456, r_hip_roll: 0.0692, r_hip_pitch: 0.3606, r_knee: 0.6409, r_ankle_pitch: 0.373,
    r_ankle_roll: -0.0286}
- beat: 4.125
  pose: {head_pan: -0.0888, head_tilt: -0.089, l_shoulder_pitch: 0.3818, l_shoulder_roll: 0.1883, l_elbow: 0.8118, r_shoulder_pitch: 0.73, r_shoulder_roll: -0.4625, r_elbow: 1.837, l_hip_yaw: -0.0446, l_hip_roll: 0.0478,
    l_hip_pitch: 0.5518, l_knee: 0.6888, l_ankle_pitch: 0.2328, l_ankle_roll: -0.0066, r_hip_yaw: -0.0425, r_hip_roll: 0.07, r_hip_pitch: 0.3653, r_knee: 0.6396, r_ankle_pitch: 0.3702, r_ankle_roll: -0.0289}
- beat: 4.25
  pose: {head_pan: -0.0909, head_tilt: -0.0845, l_shoulder_pitch: 0.3787, l_shoulder_roll: 0.195, l_elbow: 0.8174, r_shoulder_pitch: 0.7375, r_shoulder_roll: -0.4566, r_elbow: 1.8362, l_hip_yaw: -0.0374,
    l_hip_roll: 0.049, l_hip_pitch: 0.5602, l_knee: 0.6858, l_ankle_pitch: 0.229, l_ankle_roll: -0.0071, r_hip_yaw: -0.0351, r_hip_roll: 0.0712, r_hip_pitch: 0.3762, r_knee: 0.6369, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.0295}
- beat: 4.375
  pose: {head_pan: -0.0921, head_tilt: -0.0804, l_shoulder_pitch: 0.3765, l_shoulder_roll: 0.2069, l_elbow: 0.819, r_shoulder_pitch: 0.7466, r_shoulder_roll: -0.4461, r_elbow: 1.8349, l_hip_yaw: -0.0249,
    l_hip_roll: 0.0496, l_hip_pitch: 0.5723, l_knee: 0.6808, l_ankle_pitch: 0.2231, l_ankle_roll: -0.0075, r_hip_yaw: -0.0223, r_hip_roll: 0.0719, r_hip_pitch: 0.3933, r_knee: 0.6332, r_ankle_pitch: 0.3546,
    r_ankle_roll: -0.03}
- beat: 4.5
  pose: {head_pan: -0.0904, head_tilt: -0.0828, l_shoulder_pitch: 0.3762, l_shoulder_roll: 0.2148, l_elbow: 0.8078, r_shoulder_pitch: 0.7388, r_shoulder_roll: -0.4411, r_elbow: 1.8376, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0474, l_hip_pitch: 0.5765, l_knee: 0.6771, l_ankle_pitch: 0.2202, l_ankle_roll: -0.0068, r_hip_yaw: -0.0156, r_hip_roll: 0.0698, r_hip_pitch: 0.4016, r_knee: 0.6329, r_ankle_pitch: 0.351,
    r_ankle_roll: -0.0294}
- beat: 4.625
  pose: {head_pan: -0.0884, head_tilt: -0.0877, l_shoulder_pitch: 0.3744, l_shoulder_roll: 0.2143, l_elbow: 0.7969, r_shoulder_pitch: 0.7169, r_shoulder_roll: -0.4454, r_elbow: 1.8422, l_hip_yaw: -0.0264,
    l_hip_roll: 0.0467, l_hip_pitch: 0.5711, l_knee: 0.6782, l_ankle_pitch: 0.222, l_ankle_roll: -0.0067, r_hip_yaw: -0.0238, r_hip_roll: 0.0691, r_hip_pitch: 0.3941, r_knee: 0.6353, r_ankle_pitch: 0.3562,
    r_ankle_roll: -0.0292}
- beat: 4.75
  pose: {head_pan: -0.0872, head_tilt: -0.0893, l_shoulder_pitch: 0.3715, l_shoulder_roll: 0.2146, l_elbow: 0.7888, r_shoulder_pitch: 0.6999, r_shoulder_roll: -0.4494, r_elbow: 1.8445, l_hip_yaw: -0.041,
    l_hip_roll: 0.0513, l_hip_pitch: 0.5648, l_knee: 0.6844, l_ankle_pitch: 0.2265, l_ankle_roll: -0.0085, r_hip_yaw: -0.0386, r_hip_roll: 0.0735, r_hip_pitch: 0.3796, r_knee: 0.6355, r_ankle_pitch: 0.3631,
    r_ankle_roll: -0.0307}
- beat: 4.875
  pose: {head_pan: -0.0865, head_tilt: -0.0898, l_shoulder_pitch: 0.3695, l_shoulder_roll: 0.2154, l_elbow: 0.7816, r_shoulder_pitch: 0.6903, r_shoulder_roll: -0.4528, r_elbow: 1.8454, l_hip_yaw: -0.0528,
    l_hip_roll: 0.0561, l_hip_pitch: 0.5601, l_knee: 0.6903, l_ankle_pitch: 0.2306, l_ankle_roll: -0.0103, r_hip_yaw: -0.0506, r_hip_roll: 0.078, r_hip_pitch: 0.3673, r_knee: 0.635, r_ankle_pitch: 0.3682,
    r_ankle_roll: -0.0323}
- beat: 5
  pose: {head_pan: -0.0861, head_tilt: -0.0902, l_shoulder_pitch: 0.3678, l_shoulder_roll: 0.2155, l_elbow: 0.7769, r_shoulder_pitch: 0.6851, r_shoulder_roll: -0.4556, r_elbow: 1.8453, l_hip_yaw: -0.0604,
    l_hip_roll: 0.059, l_hip_pitch: 0.557, l_knee: 0.6942, l_ankle_pitch: 0.2333, l_ankle_roll: -0.0114, r_hip_yaw: -0.0583, r_hip_roll: 0.0807, r_hip_pitch: 0.3593, r_knee: 0.6346, r_ankle_pitch: 0.3716,
    r_ankle_roll: -0.0332}
- beat: 5.125
  pose: {head_pan: -0.0857, head_tilt: -0.0908, l_shoulder_pitch: 0.3654, l_shoulder_roll: 0.2152, l_elbow: 0.772, r_shoulder_pitch: 0.6802, r_shoulder_roll: -0.4588, r_elbow: 1.8447, l_hip_yaw: -0.0682,
    l_hip_roll: 0.0617, l_hip_pitch: 0.5537, l_knee: 0.6981, l_ankle_pitch: 0.2361, l_ankle_roll: -0.0124, r_hip_yaw: -0.0662, r_hip_roll: 0.0832, r_hip_pitch: 0.3511, r_knee: 0.6344, r_ankle_pitch: 0.3751,
    r_ankle_roll: -0.034}
- beat: 5.25
  pose: {head_pan: -0.085, head_tilt: -0.0923, l_shoulder_pitch: 0.3587, l_shoulder_roll: 0.2126, l_elbow: 0.764, r_shoulder_pitch: 0.6733, r_shoulder_roll: -0.4653, r_elbow: 1.8425, l_hip_yaw: -0.0808,
    l_hip_roll: 0.065, l_hip_pitch: 0.5478, l_knee: 0.7041, l_ankle_pitch: 0.2407, l_ankle_roll: -0.0137, r_hip_yaw: -0.079, r_hip_roll: 0.0861, r_hip_pitch: 0.3377, r_knee: 0.6344, r_ankle_pitch: 0.3812,
    r_ankle_roll: -0.0349}
- beat: 5.375
  pose: {head_pan: -0.0838, head_tilt: -0.0944, l_shoulder_pitch: 0.3434, l_shoulder_roll: 0.206, l_elbow: 0.7525, r_shoulder_pitch: 0.666, r_shoulder_roll: -0.4758, r_elbow: 1.8401, l_hip_yaw: -0.0974,
    l_hip_roll: 0.0681, l_hip_pitch: 0.5394, l_knee: 0.7116, l_ankle_pitch: 0.2467, l_ankle_roll: -0.0148, r_hip_yaw: -0.0958, r_hip_roll: 0.0886, r_hip_pitch: 0.32, r_knee: 0.635, r_ankle_pitch: 0.3896,
    r_ankle_roll: -0.0354}
- beat: 5.5
  pose: {head_pan: -0.0825, head_tilt: -0.094, l_shoulder_pitch: 0.327, l_shoulder_roll: 0.2019, l_elbow: 0.7451, r_shoulder_pitch: 0.6671, r_shoulder_roll: -0.4798, r_elbow: 1.8402, l_hip_yaw: -0.1096,
    l_hip_roll: 0.0715, l_hip_pitch: 0.5361, l_knee: 0.7167, l_ankle_pitch: 0.2499, l_ankle_roll: -0.0161, r_hip_yaw: -0.1082, r_hip_roll: 0.0915, r_hip_pitch: 0.3095, r_knee: 0.6344, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0362}
- beat: 5.625
  pose: {head_pan: -0.0809, head_tilt: -0.0931, l_shoulder_pitch: 0.3205, l_shoulder_roll: 0.2009, l_elbow: 0.7409, r_shoulder_pitch: 0.6744, r_shoulder_roll: -0.4741, r_elbow: 1.8391, l_hip_yaw: -0.1146,
    l_hip_roll: 0.074, l_hip_pitch: 0.5374, l_knee: 0.718, l_ankle_pitch: 0.2499, l_ankle_roll: -0.0171, r_hip_yaw: -0.1132, r_hip_roll: 0.0938, r_hip_pitch: 0.3078, r_knee: 0.6334, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.037}
- beat: 5.75
  pose: {head_pan: -0.0796, head_tilt: -0.0927, l_shoulder_pitch: 0.3204, l_shoulder_roll: 0.1993, l_elbow: 0.7389, r_shoulder_pitch: 0.6788, r_shoulder_roll: -0.47, r_elbow: 1.8398, l_hip_yaw: -0.1163,
    l_hip_roll: 0.0745, l_hip_pitch: 0.5376, l_knee: 0.7181, l_ankle_pitch: 0.2496, l_ankle_roll: -0.0174, r_hip_yaw: -0.1149, r_hip_roll: 0.0942, r_hip_pitch: 0.3073, r_knee: 0.6333, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0372}
- beat: 5.875
  pose: {head_pan: -0.0787, head_tilt: -0.0919, l_shoulder_pitch: 0.3221, l_shoulder_roll: 0.1978, l_elbow: 0.7393, r_shoulder_pitch: 0.6811, r_shoulder_roll: -0.4684, r_elbow: 1.8404, l_hip_yaw: -0.1167,
    l_hip_roll: 0.0741, l_hip_pitch: 0.5376, l_knee: 0.7178, l_ankle_pitch: 0.2493, l_ankle_roll: -0.0173, r_hip_yaw: -0.1153, r_hip_roll: 0.0939, r_hip_pitch: 0.3074, r_knee: 0.6336, r_ankle_pitch: 0.3954,
    r_ankle_roll: -0.037}
- beat: 6
  pose: {head_pan: -0.078, head_tilt: -0.0912, l_shoulder_pitch: 0.3237, l_shoulder_roll: 0.197, l_elbow: 0.7399, r_shoulder_pitch: 0.6826, r_shoulder_roll: -0.4676, r_elbow: 1.8405, l_hip_yaw: -0.1165,
    l_hip_roll: 0.0737, l_hip_pitch: 0.5376, l_knee: 0.7174, l_ankle_pitch: 0.249, l_ankle_roll: -0.0171, r_hip_yaw: -0.1151, r_hip_roll: 0.0935, r_hip_pitch: 0.3079, r_knee: 0.6338, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0369}
- beat: 6.125
  pose: {head_pan: -0.0771, head_tilt: -0.0904, l_shoulder_pitch: 0.3256, l_shoulder_roll: 0.1962, l_elbow: 0.7407, r_shoulder_pitch: 0.6844, r_shoulder_roll: -0.4669, r_elbow: 1.8405, l_hip_yaw: -0.116,
    l_hip_roll: 0.0732, l_hip_pitch: 0.5378, l_knee: 0.7167, l_ankle_pitch: 0.2486, l_ankle_roll: -0.0169, r_hip_yaw: -0.1146, r_hip_roll: 0.093, r_hip_pitch: 0.3087, r_knee: 0.6341, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0368}
- beat: 6.25
  pose: {head_pan: -0.0747, head_tilt: -0.0888, l_shoulder_pitch: 0.3292, l_shoulder_roll: 0.195, l_elbow: 0.7419, r_shoulder_pitch: 0.6882, r_shoulder_roll: -0.466, r_elbow: 1.8402, l_hip_yaw: -0.1142,
    l_hip_roll: 0.072, l_hip_pitch: 0.5384, l_knee: 0.7152, l_ankle_pitch: 0.2475, l_ankle_roll: -0.0165, r_hip_yaw: -0.1128, r_hip_roll: 0.0919, r_hip_pitch: 0.311, r_knee: 0.6346, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0364}
- beat: 6.375
  pose: {head_pan: -0.0668, head_tilt: -0.0865, l_shoulder_pitch: 0.3343, l_shoulder_roll: 0.1938, l_elbow: 0.744, r_shoulder_pitch: 0.6938, r_shoulder_roll: -0.4653, r_elbow: 1.8401, l_hip_yaw: -0.1092,
    l_hip_roll: 0.07, l_hip_pitch: 0.54, l_knee: 0.7123, l_ankle_pitch: 0.2455, l_ankle_roll: -0.0157, r_hip_yaw: -0.1077, r_hip_roll: 0.0901, r_hip_pitch: 0.3162, r_knee: 0.6352, r_ankle_pitch: 0.3924,
    r_ankle_roll: -0.0358}
- beat: 6.5
  pose: {head_pan: -0.0434, head_tilt: -0.0865, l_shoulder_pitch: 0.3399, l_shoulder_roll: 0.1941, l_elbow: 0.7475, r_shoulder_pitch: 0.6946, r_shoulder_roll: -0.467, r_elbow: 1.8413, l_hip_yaw: -0.1011,
    l_hip_roll: 0.0691, l_hip_pitch: 0.5425, l_knee: 0.7102, l_ankle_pitch: 0.2442, l_ankle_roll: -0.0152, r_hip_yaw: -0.0996, r_hip_roll: 0.0895, r_hip_pitch: 0.3223, r_knee: 0.6347, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0357}
- beat: 6.625
  pose: {head_pan: -0.0089, head_tilt: -0.099, l_shoulder_pitch: 0.3445, l_shoulder_roll: 0.1971, l_elbow: 0.7539, r_shoulder_pitch: 0.6922, r_shoulder_roll: -0.4691, r_elbow: 1.8414, l_hip_yaw: -0.0913,
    l_hip_roll: 0.0712, l_hip_pitch: 0.5461, l_knee: 0.7105, l_ankle_pitch: 0.2442, l_ankle_roll: -0.0158, r_hip_yaw: -0.0896, r_hip_roll: 0.0919, r_hip_pitch: 0.3279, r_knee: 0.6323, r_ankle_pitch: 0.3844,
    r_ankle_roll: -0.0366}
- beat: 6.75
  pose: {head_pan: 0.0142, head_tilt: -0.1205, l_shoulder_pitch: 0.3474, l_shoulder_roll: 0.2003, l_elbow: 0.7605, r_shoulder_pitch: 0.6914, r_shoulder_roll: -0.4697, r_elbow: 1.8415, l_hip_yaw: -0.0815,
    l_hip_roll: 0.073, l_hip_pitch: 0.5505, l_knee: 0.7102, l_ankle_pitch: 0.2435, l_ankle_roll: -0.0163, r_hip_yaw: -0.0797, r_hip_roll: 0.0939, r_hip_pitch: 0.3346, r_knee: 0.63, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0373}
- beat: 6.875
  pose: {head_pan: 0.0221, head_tilt: -0.1351, l_shoulder_pitch: 0.3487, l_shoulder_roll: 0.2018, l_elbow: 0.7653, r_shoulder_pitch: 0.6914, r_shoulder_roll: -0.4693, r_elbow: 1.8416, l_hip_yaw: -0.0743,
    l_hip_roll: 0.0735, l_hip_pitch: 0.5538, l_knee: 0.7092, l_ankle_pitch: 0.2425, l_ankle_roll: -0.0164, r_hip_yaw: -0.0724, r_hip_roll: 0.0946, r_hip_pitch: 0.3402, r_knee: 0.6285, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0376}
- beat: 7
  pose: {head_pan: 0.0246, head_tilt: -0.1425, l_shoulder_pitch: 0.349, l_shoulder_roll: 0.2026, l_elbow: 0.7685, r_shoulder_pitch: 0.6915, r_shoulder_roll: -0.4688, r_elbow: 1.8416, l_hip_yaw: -0.0697,
    l_hip_roll: 0.0737, l_hip_pitch: 0.5559, l_knee: 0.7085, l_ankle_pitch: 0.2419, l_ankle_roll: -0.0164, r_hip_yaw: -0.0678, r_hip_roll: 0.0948, r_hip_pitch: 0.3438, r_knee: 0.6277, r_ankle_pitch: 0.3733,
    r_ankle_roll: -0.0377}
- beat: 7.125
  pose: {head_pan: 0.0247, head_tilt: -0.1474, l_shoulder_pitch: 0.3484, l_shoulder_roll: 0.2032, l_elbow: 0.7722, r_shoulder_pitch: 0.6922, r_shoulder_roll: -0.4677, r_elbow: 1.8412, l_hip_yaw: -0.0646,
    l_hip_roll: 0.0734, l_hip_pitch: 0.5579, l_knee: 0.7076, l_ankle_pitch: 0.2411, l_ankle_roll: -0.0163, r_hip_yaw: -0.0626, r_hip_roll: 0.0947, r_hip_pitch: 0.3477, r_knee: 0.627, r_ankle_pitch: 0.371,
    r_ankle_roll: -0.0376}
- beat: 7.25
  pose: {head_pan: 0.0228, head_tilt: -0.1515, l_shoulder_pitch: 0.3464, l_shoulder_roll: 0.2038, l_elbow: 0.7782, r_shoulder_pitch: 0.6942, r_shoulder_roll: -0.4649, r_elbow: 1.8402, l_hip_yaw: -0.0554,
    l_hip_roll: 0.0724, l_hip_pitch: 0.5609, l_knee: 0.7058, l_ankle_pitch: 0.2401, l_ankle_roll: -0.0158, r_hip_yaw: -0.0533, r_hip_roll: 0.0939, r_hip_pitch: 0.3542, r_knee: 0.626, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0374}
- beat: 7.375
  pose: {head_pan: 0.0174, head_tilt: -0.1483, l_shoulder_pitch: 0.3423, l_shoulder_roll: 0.2037, l_elbow: 0.7831, r_shoulder_pitch: 0.6992, r_shoulder_roll: -0.4589, r_elbow: 1.8382, l_hip_yaw: -0.0398,
    l_hip_roll: 0.069, l_hip_pitch: 0.5633, l_knee: 0.7028, l_ankle_pitch: 0.2392, l_ankle_roll: -0.0144, r_hip_yaw: -0.0376, r_hip_roll: 0.0908, r_hip_pitch: 0.3635, r_knee: 0.6254, r_ankle_pitch: 0.3618,
    r_ankle_roll: -0.0363}
- beat: 7.5
  pose: {head_pan: 0.013, head_tilt: -0.1417, l_shoulder_pitch: 0.3418, l_shoulder_roll: 0.2016, l_elbow: 0.7803, r_shoulder_pitch: 0.7048, r_shoulder_roll: -0.4512, r_elbow: 1.8377, l_hip_yaw: -0.0215,
    l_hip_roll: 0.0632, l_hip_pitch: 0.5626, l_knee: 0.6998, l_ankle_pitch: 0.2397, l_ankle_roll: -0.0121, r_hip_yaw: -0.0192, r_hip_roll: 0.0854, r_hip_pitch: 0.3713, r_knee: 0.6261, r_ankle_pitch: 0.3576,
    r_ankle_roll: -0.0344}
- beat: 7.625
  pose: {head_pan: 0.0119, head_tilt: -0.14, l_shoulder_pitch: 0.3463, l_shoulder_roll: 0.1987, l_elbow: 0.7787, r_shoulder_pitch: 0.7076, r_shoulder_roll: -0.4474, r_elbow: 1.8402, l_hip_yaw: -0.0073,
    l_hip_roll: 0.0591, l_hip_pitch: 0.5604, l_knee: 0.6987, l_ankle_pitch: 0.2415, l_ankle_roll: -0.0105, r_hip_yaw: -0.005, r_hip_roll: 0.0814, r_hip_pitch: 0.3751, r_knee: 0.6267, r_ankle_pitch: 0.3549,
    r_ankle_roll: -0.0329}
- beat: 7.75
  pose: {head_pan: 0.0115, head_tilt: -0.139, l_shoulder_pitch: 0.3503, l_shoulder_roll: 0.1969, l_elbow: 0.7807, r_shoulder_pitch: 0.7074, r_shoulder_roll: -0.4485, r_elbow: 1.8419, l_hip_yaw: 0.0007,
    l_hip_roll: 0.0579, l_hip_pitch: 0.559, l_knee: 0.6994, l_ankle_pitch: 0.2433, l_ankle_roll: -0.0099, r_hip_yaw: 0.003, r_hip_roll: 0.0802, r_hip_pitch: 0.3761, r_knee: 0.6265, r_ankle_pitch: 0.3534,
    r_ankle_roll: -0.0324}
- beat: 7.875
  pose: {head_pan: 0.011, head_tilt: -0.1376, l_shoulder_pitch: 0.3528, l_shoulder_roll: 0.1962, l_elbow: 0.7813, r_shoulder_pitch: 0.7066, r_shoulder_roll: -0.4506, r_elbow: 1.8416, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0578, l_hip_pitch: 0.5582, l_knee: 0.7001, l_ankle_pitch: 0.2444, l_ankle_roll: -0.0098, r_hip_yaw: 0.0065, r_hip_roll: 0.0801, r_hip_pitch: 0.3761, r_knee: 0.6261, r_ankle_pitch: 0.3527,
    r_ankle_roll: -0.0322}
- beat: 8
  pose: {head_pan: 0.0108, head_tilt: -0.1364, l_shoulder_pitch: 0.3543, l_shoulder_roll: 0.1958, l_elbow: 0.7813, r_shoulder_pitch: 0.7061, r_shoulder_roll: -0.4519, r_elbow: 1.8412, l_hip_yaw: 0.0058,
    l_hip_roll: 0.0578, l_hip_pitch: 0.5578, l_knee: 0.7005, l_ankle_pitch: 0.245, l_ankle_roll: -0.0098, r_hip_yaw: 0.0081, r_hip_roll: 0.0801, r_hip_pitch: 0.3759, r_knee: 0.626, r_ankle_pitch: 0.3525,
    r_ankle_roll: -0.0322}
- beat: 8.125
  pose: {head_pan: 0.0104, head_tilt: -0.1348, l_shoulder_pitch: 0.3556, l_shoulder_roll: 0.1955, l_elbow: 0.7812, r_shoulder_pitch: 0.7057, r_shoulder_roll: -0.4531, r_elbow: 1.8407, l_hip_yaw: 0.0071,
    l_hip_roll: 0.0578, l_hip_pitch: 0.5574, l_knee: 0.701, l_ankle_pitch: 0.2455, l_ankle_roll: -0.0097, r_hip_yaw: 0.0093, r_hip_roll: 0.0802, r_hip_pitch: 0.3757, r_knee: 0.6258, r_ankle_pitch: 0.3523,
    r_ankle_roll: -0.0322}
- beat: 8.25
  pose: {head_pan: 0.0097, head_tilt: -0.1313, l_shoulder_pitch: 0.3575, l_shoulder_roll: 0.1951, l_elbow: 0.7809, r_shoulder_pitch: 0.7051, r_shoulder_roll: -0.4547, r_elbow: 1.8399, l_hip_yaw: 0.0087,
    l_hip_roll: 0.0579, l_hip_pitch: 0.5568, l_knee: 0.7016, l_ankle_pitch: 0.2463, l_ankle_roll: -0.0097, r_hip_yaw: 0.0109, r_hip_roll: 0.0803, r_hip_pitch: 0.3752, r_knee: 0.6257, r_ankle_pitch: 0.3521,
    r_ankle_roll: -0.0321}
- beat: 8.375
  pose: {head_pan: 0.0072, head_tilt: -0.1229, l_shoulder_pitch: 0.3593, l_shoulder_roll: 0.1938, l_elbow: 0.7805, r_shoulder_pitch: 0.7042, r_shoulder_roll: -0.4557, r_elbow: 1.8398, l_hip_yaw: 0.0098,
    l_hip_roll: 0.0578, l_hip_pitch: 0.5554, l_knee: 0.7024, l_ankle_pitch: 0.2475, l_ankle_roll: -0.0096, r_hip_yaw: 0.0121, r_hip_roll: 0.0802, r_hip_pitch: 0.3739, r_knee: 0.6258, r_ankle_pitch: 0.3525,
    r_ankle_roll: -0.0321}
- beat: 8.5
  pose: {head_pan: -0.0, head_tilt: -0.1064, l_shoulder_pitch: 0.3594, l_shoulder_roll: 0.191, l_elbow: 0.7798, r_shoulder_pitch: 0.7025, r_shoulder_roll: -0.4552, r_elbow: 1.841, l_hip_yaw: 0.0092, l_hip_roll: 0.0568,
    l_hip_pitch: 0.5526, l_knee: 0.7028, l_ankle_pitch: 0.2487, l_ankle_roll: -0.0092, r_hip_yaw: 0.0114, r_hip_roll: 0.0792, r_hip_pitch: 0.3713, r_knee: 0.6268, r_ankle_pitch: 0.3542, r_ankle_roll: -0.0317}
- beat: 8.625
  pose: {head_pan: -0.0128, head_tilt: -0.0867, l_shoulder_pitch: 0.3577, l_shoulder_roll: 0.1882, l_elbow: 0.7789, r_shoulder_pitch: 0.7015, r_shoulder_roll: -0.4547, r_elbow: 1.8414, l_hip_yaw: 0.0073,
    l_hip_roll: 0.0548, l_hip_pitch: 0.5494, l_knee: 0.7024, l_ankle_pitch: 0.2494, l_ankle_roll: -0.0085, r_hip_yaw: 0.0094, r_hip_roll: 0.0772, r_hip_pitch: 0.3687, r_knee: 0.6286, r_ankle_pitch: 0.3565,
    r_ankle_roll: -0.031}
- beat: 8.75
  pose: {head_pan: -0.0258, head_tilt: -0.0741, l_shoulder_pitch: 0.3554, l_shoulder_roll: 0.1873, l_elbow: 0.7776, r_shoulder_pitch: 0.7031, r_shoulder_roll: -0.4549, r_elbow: 1.8402, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0524, l_hip_pitch: 0.5465, l_knee: 0.7014, l_ankle_pitch: 0.2497, l_ankle_roll: -0.0076, r_hip_yaw: 0.0078, r_hip_roll: 0.0749, r_hip_pitch: 0.3668, r_knee: 0.6305, r_ankle_pitch: 0.3587,
    r_ankle_roll: -0.0302}
- beat: 8.875
  pose: {head_pan: -0.0346, head_tilt: -0.069, l_shoulder_pitch: 0.3538, l_shoulder_roll: 0.1872, l_elbow: 0.7767, r_shoulder_pitch: 0.7047, r_shoulder_roll: -0.4553, r_elbow: 1.8396, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0504, l_hip_pitch: 0.5445, l_knee: 0.7005, l_ankle_pitch: 0.2497, l_ankle_roll: -0.0069, r_hip_yaw: 0.0069, r_hip_roll: 0.0729, r_hip_pitch: 0.3657, r_knee: 0.6321, r_ankle_pitch: 0.3602,
    r_ankle_roll: -0.0295}
- beat: 9
  pose: {head_pan: -0.0397, head_tilt: -0.0676, l_shoulder_pitch: 0.353, l_shoulder_roll: 0.1874, l_elbow: 0.7762, r_shoulder_pitch: 0.7057, r_shoulder_roll: -0.4556, r_elbow: 1.8396, l_hip_yaw: 0.0043,
    l_hip_roll: 0.049, l_hip_pitch: 0.5432, l_knee: 0.6998, l_ankle_pitch: 0.2497, l_ankle_roll: -0.0065, r_hip_yaw: 0.0064, r_hip_roll: 0.0716, r_hip_pitch: 0.3652, r_knee: 0.6331, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.0291}
- beat: 9.125
  pose: {head_pan: -0.0449, head_tilt: -0.0668, l_shoulder_pitch: 0.3523, l_shoulder_roll: 0.1876, l_elbow: 0.7758, r_shoulder_pitch: 0.7066, r_shoulder_roll: -0.4561, r_elbow: 1.8397, l_hip_yaw: 0.0037,
    l_hip_roll: 0.0476, l_hip_pitch: 0.5419, l_knee: 0.699, l_ankle_pitch: 0.2495, l_ankle_roll: -0.006, r_hip_yaw: 0.0058, r_hip_roll: 0.0701, r_hip_pitch: 0.3647, r_knee: 0.6342, r_ankle_pitch: 0.3621,
    r_ankle_roll: -0.0286}
- beat: 9.25
  pose: {head_pan: -0.0534, head_tilt: -0.0677, l_shoulder_pitch: 0.3514, l_shoulder_roll: 0.1879, l_elbow: 0.7755, r_shoulder_pitch: 0.7078, r_shoulder_roll: -0.4567, r_elbow: 1.8401, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0449, l_hip_pitch: 0.5397, l_knee: 0.6974, l_ankle_pitch: 0.2491, l_ankle_roll: -0.005, r_hip_yaw: 0.0046, r_hip_roll: 0.0675, r_hip_pitch: 0.364, r_knee: 0.6362, r_ankle_pitch: 0.3637,
    r_ankle_roll: -0.0277}
- beat: 9.375
  pose: {head_pan: -0.0657, head_tilt: -0.0736, l_shoulder_pitch: 0.3508, l_shoulder_roll: 0.1876, l_elbow: 0.7752, r_shoulder_pitch: 0.7085, r_shoulder_roll: -0.4576, r_elbow: 1.8406, l_hip_yaw: -0.0002,
    l_hip_roll: 0.04, l_hip_pitch: 0.5366, l_knee: 0.6942, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0034, r_hip_yaw: 0.0018, r_hip_roll: 0.0627, r_hip_pitch: 0.3635, r_knee: 0.6398, r_ankle_pitch: 0.3665,
    r_ankle_roll: -0.0262}
- beat: 9.5
  pose: {head_pan: -0.0765, head_tilt: -0.087, l_shoulder_pitch: 0.3519, l_shoulder_roll: 0.1847, l_elbow: 0.776, r_shoulder_pitch: 0.7067, r_shoulder_roll: -0.4591, r_elbow: 1.8408, l_hip_yaw: -0.0062,
    l_hip_roll: 0.0333, l_hip_pitch: 0.5341, l_knee: 0.6888, l_ankle_pitch: 0.2443, l_ankle_roll: -0.0011, r_hip_yaw: -0.0041, r_hip_roll: 0.0561, r_hip_pitch: 0.3643, r_knee: 0.6447, r_ankle_pitch: 0.3701,
    r_ankle_roll: -0.024}
- beat: 9.625
  pose: {head_pan: -0.0797, head_tilt: -0.1012, l_shoulder_pitch: 0.3551, l_shoulder_roll: 0.1805, l_elbow: 0.777, r_shoulder_pitch: 0.7019, r_shoulder_roll: -0.461, r_elbow: 1.8404, l_hip_yaw: -0.0155,
    l_hip_roll: 0.0282, l_hip_pitch: 0.5341, l_knee: 0.6832, l_ankle_pitch: 0.2395, l_ankle_roll: 0.0007, r_hip_yaw: -0.0134, r_hip_roll: 0.051, r_hip_pitch: 0.3662, r_knee: 0.649, r_ankle_pitch: 0.3733,
    r_ankle_roll: -0.0223}
- beat: 9.75
  pose: {head_pan: -0.0786, head_tilt: -0.1104, l_shoulder_pitch: 0.3583, l_shoulder_roll: 0.1778, l_elbow: 0.7767, r_shoulder_pitch: 0.698, r_shoulder_roll: -0.4622, r_elbow: 1.8395, l_hip_yaw: -0.0247,
    l_hip_roll: 0.0265, l_hip_pitch: 0.5357, l_knee: 0.68, l_ankle_pitch: 0.2357, l_ankle_roll: 0.0012, r_hip_yaw: -0.0226, r_hip_roll: 0.0493, r_hip_pitch: 0.3672, r_knee: 0.651, r_ankle_pitch: 0.3753,
    r_ankle_roll: -0.0217}
- beat: 9.875
  pose: {head_pan: -0.0777, head_tilt: -0.115, l_shoulder_pitch: 0.3603, l_shoulder_roll: 0.1766, l_elbow: 0.7767, r_shoulder_pitch: 0.6961, r_shoulder_roll: -0.463, r_elbow: 1.8392, l_hip_yaw: -0.0311,
    l_hip_roll: 0.0265, l_hip_pitch: 0.5371, l_knee: 0.6786, l_ankle_pitch: 0.2335, l_ankle_roll: 0.0011, r_hip_yaw: -0.029, r_hip_roll: 0.0492, r_hip_pitch: 0.3674, r_knee: 0.6517, r_ankle_pitch: 0.3764,
    r_ankle_roll: -0.0217}
- beat: 10
  pose: {head_pan: -0.0772, head_tilt: -0.1172, l_shoulder_pitch: 0.3613, l_shoulder_roll: 0.1761, l_elbow: 0.7769, r_shoulder_pitch: 0.6953, r_shoulder_roll: -0.4635, r_elbow: 1.8391, l_hip_yaw: -0.035,
    l_hip_roll: 0.0268, l_hip_pitch: 0.5382, l_knee: 0.678, l_ankle_pitch: 0.2322, l_ankle_roll: 0.001, r_hip_yaw: -0.0329, r_hip_roll: 0.0495, r_hip_pitch: 0.3675, r_knee: 0.6519, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0218}
- beat: 10.125
  pose: {head_pan: -0.0767, head_tilt: -0.1191, l_shoulder_pitch: 0.3623, l_shoulder_roll: 0.1755, l_elbow: 0.7772, r_shoulder_pitch: 0.6948, r_shoulder_roll: -0.464, r_elbow: 1.8391, l_hip_yaw: -0.039,
    l_hip_roll: 0.0272, l_hip_pitch: 0.5392, l_knee: 0.6774, l_ankle_pitch: 0.231, l_ankle_roll: 0.0007, r_hip_yaw: -0.0369, r_hip_roll: 0.0499, r_hip_pitch: 0.3675, r_knee: 0.6521, r_ankle_pitch: 0.3775,
    r_ankle_roll: -0.022}
- beat: 10.25
  pose: {head_pan: -0.076, head_tilt: -0.1213, l_shoulder_pitch: 0.3638, l_shoulder_roll: 0.1746, l_elbow: 0.7776, r_shoulder_pitch: 0.6946, r_shoulder_roll: -0.4646, r_elbow: 1.8389, l_hip_yaw: -0.0457,
    l_hip_roll: 0.0283, l_hip_pitch: 0.541, l_knee: 0.6768, l_ankle_pitch: 0.2291, l_ankle_roll: 0.0003, r_hip_yaw: -0.0436, r_hip_roll: 0.0508, r_hip_pitch: 0.3672, r_knee: 0.6522, r_ankle_pitch: 0.3784,
    r_ankle_roll: -0.0223}
- beat: 10.375
  pose: {head_pan: -0.0743, head_tilt: -0.1224, l_shoulder_pitch: 0.3653, l_shoulder_roll: 0.1732, l_elbow: 0.778, r_shoulder_pitch: 0.6959, r_shoulder_roll: -0.464, r_elbow: 1.8381, l_hip_yaw: -0.0557,
    l_hip_roll: 0.0302, l_hip_pitch: 0.5432, l_knee: 0.6762, l_ankle_pitch: 0.2268, l_ankle_roll: -0.0005, r_hip_yaw: -0.0536, r_hip_roll: 0.0525, r_hip_pitch: 0.3662, r_knee: 0.6522, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.0229}
- beat: 10.5
  pose: {head_pan: -0.0719, head_tilt: -0.1206, l_shoulder_pitch: 0.3653, l_shoulder_roll: 0.1726, l_elbow: 0.7787, r_shoulder_pitch: 0.6977, r_shoulder_roll: -0.4608, r_elbow: 1.8374, l_hip_yaw: -0.0658,
    l_hip_roll: 0.0328, l_hip_pitch: 0.5447, l_knee: 0.6767, l_ankle_pitch: 0.2253, l_ankle_roll: -0.0017, r_hip_yaw: -0.0638, r_hip_roll: 0.0549, r_hip_pitch: 0.3636, r_knee: 0.6519, r_ankle_pitch: 0.3818,
    r_ankle_roll: -0.0238}
- beat: 10.625
  pose: {head_pan: -0.0695, head_tilt: -0.1159, l_shoulder_pitch: 0.364, l_shoulder_roll: 0.1733, l_elbow: 0.7793, r_shoulder_pitch: 0.699, r_shoulder_roll: -0.4583, r_elbow: 1.8385, l_hip_yaw: -0.0728,
    l_hip_roll: 0.0358, l_hip_pitch: 0.5456, l_knee: 0.6782, l_ankle_pitch: 0.2252, l_ankle_roll: -0.0029, r_hip_yaw: -0.0708, r_hip_roll: 0.0576, r_hip_pitch: 0.3606, r_knee: 0.6511, r_ankle_pitch: 0.3831,
    r_ankle_roll: -0.0248}
- beat: 10.75
  pose: {head_pan: -0.0637, head_tilt: -0.1062, l_shoulder_pitch: 0.3623, l_shoulder_roll: 0.1741, l_elbow: 0.7798, r_shoulder_pitch: 0.7002, r_shoulder_roll: -0.4582, r_elbow: 1.8387, l_hip_yaw: -0.0762,
    l_hip_roll: 0.0382, l_hip_pitch: 0.5458, l_knee: 0.68, l_ankle_pitch: 0.2259, l_ankle_roll: -0.0038, r_hip_yaw: -0.0742, r_hip_roll: 0.0599, r_hip_pitch: 0.3581, r_knee: 0.65, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0256}
- beat: 10.875
  pose: {head_pan: -0.0555, head_tilt: -0.0969, l_shoulder_pitch: 0.3609, l_shoulder_roll: 0.1744, l_elbow: 0.7798, r_shoulder_pitch: 0.7007, r_shoulder_roll: -0.4584, r_elbow: 1.8381, l_hip_yaw: -0.0773,
    l_hip_roll: 0.0399, l_hip_pitch: 0.5456, l_knee: 0.6817, l_ankle_pitch: 0.227, l_ankle_roll: -0.0044, r_hip_yaw: -0.0753, r_hip_roll: 0.0616, r_hip_pitch: 0.3562, r_knee: 0.6491, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.0262}
- beat: 11
  pose: {head_pan: -0.0488, head_tilt: -0.0911, l_shoulder_pitch: 0.3599, l_shoulder_roll: 0.1746, l_elbow: 0.7798, r_shoulder_pitch: 0.7009, r_shoulder_roll: -0.4586, r_elbow: 1.8376, l_hip_yaw: -0.0775,
    l_hip_roll: 0.0409, l_hip_pitch: 0.5454, l_knee: 0.6828, l_ankle_pitch: 0.2278, l_ankle_roll: -0.0048, r_hip_yaw: -0.0755, r_hip_roll: 0.0626, r_hip_pitch: 0.355, r_knee: 0.6484, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.0266}
- beat: 11.125
  pose: {head_pan: -0.0403, head_tilt: -0.0858, l_shoulder_pitch: 0.3589, l_shoulder_roll: 0.1747, l_elbow: 0.7797, r_shoulder_pitch: 0.701, r_shoulder_roll: -0.4588, r_elbow: 1.8373, l_hip_yaw: -0.0774,
    l_hip_roll: 0.042, l_hip_pitch: 0.5452, l_knee: 0.684, l_ankle_pitch: 0.2287, l_ankle_roll: -0.0052, r_hip_yaw: -0.0754, r_hip_roll: 0.0637, r_hip_pitch: 0.3539, r_knee: 0.6478, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.0269}
- beat: 11.25
  pose: {head_pan: -0.0234, head_tilt: -0.0798, l_shoulder_pitch: 0.3574, l_shoulder_roll: 0.1746, l_elbow: 0.7796, r_shoulder_pitch: 0.7011, r_shoulder_roll: -0.4593, r_elbow: 1.8375, l_hip_yaw: -0.0766,
    l_hip_roll: 0.0439, l_hip_pitch: 0.5449, l_knee: 0.686, l_ankle_pitch: 0.2302, l_ankle_roll: -0.0058, r_hip_yaw: -0.0746, r_hip_roll: 0.0655, r_hip_pitch: 0.3522, r_knee: 0.6465, r_ankle_pitch: 0.3836,
    r_ankle_roll: -0.0276}
- beat: 11.375
  pose: {head_pan: 0.006, head_tilt: -0.0834, l_shoulder_pitch: 0.356, l_shoulder_roll: 0.1735, l_elbow: 0.7792, r_shoulder_pitch: 0.7011, r_shoulder_roll: -0.4606, r_elbow: 1.8393, l_hip_yaw: -0.0734,
    l_hip_roll: 0.0467, l_hip_pitch: 0.5453, l_knee: 0.6887, l_ankle_pitch: 0.2323, l_ankle_roll: -0.0067, r_hip_yaw: -0.0714, r_hip_roll: 0.0684, r_hip_pitch: 0.3511, r_knee: 0.6444, r_ankle_pitch: 0.3822,
    r_ankle_roll: -0.0285}
- beat: 11.5
  pose: {head_pan: 0.0338, head_tilt: -0.106, l_shoulder_pitch: 0.3541, l_shoulder_roll: 0.1714, l_elbow: 0.7803, r_shoulder_pitch: 0.7028, r_shoulder_roll: -0.4609, r_elbow: 1.8401, l_hip_yaw: -0.0659,
    l_hip_roll: 0.0493, l_hip_pitch: 0.5473, l_knee: 0.6908, l_ankle_pitch: 0.2337, l_ankle_roll: -0.0075, r_hip_yaw: -0.064, r_hip_roll: 0.0712, r_hip_pitch: 0.3533, r_knee: 0.6417, r_ankle_pitch: 0.3787,
    r_ankle_roll: -0.0294}
- beat: 11.625
  pose: {head_pan: 0.0423, head_tilt: -0.1305, l_shoulder_pitch: 0.3501, l_shoulder_roll: 0.1703, l_elbow: 0.7822, r_shoulder_pitch: 0.7084, r_shoulder_roll: -0.4582, r_elbow: 1.8386, l_hip_yaw: -0.054,
    l_hip_roll: 0.0494, l_hip_pitch: 0.5501, l_knee: 0.6904, l_ankle_pitch: 0.2339, l_ankle_roll: -0.0073, r_hip_yaw: -0.0519, r_hip_roll: 0.0714, r_hip_pitch: 0.3596, r_knee: 0.6398, r_ankle_pitch: 0.3739,
    r_ankle_roll: -0.0294}
- beat: 11.75
  pose: {head_pan: 0.0406, head_tilt: -0.1432, l_shoulder_pitch: 0.3469, l_shoulder_roll: 0.1709, l_elbow: 0.7831, r_shoulder_pitch: 0.713, r_shoulder_roll: -0.4563, r_elbow: 1.8387, l_hip_yaw: -0.0426,
    l_hip_roll: 0.0479, l_hip_pitch: 0.5523, l_knee: 0.6889, l_ankle_pitch: 0.2335, l_ankle_roll: -0.0066, r_hip_yaw: -0.0404, r_hip_roll: 0.0701, r_hip_pitch: 0.366, r_knee: 0.6389, r_ankle_pitch: 0.3698,
    r_ankle_roll: -0.029}
- beat: 11.875
  pose: {head_pan: 0.0374, head_tilt: -0.1486, l_shoulder_pitch: 0.3448, l_shoulder_roll: 0.172, l_elbow: 0.7837, r_shoulder_pitch: 0.7156, r_shoulder_roll: -0.4554, r_elbow: 1.8388, l_hip_yaw: -0.035,
    l_hip_roll: 0.0467, l_hip_pitch: 0.5535, l_knee: 0.6879, l_ankle_pitch: 0.2334, l_ankle_roll: -0.0061, r_hip_yaw: -0.0328, r_hip_roll: 0.069, r_hip_pitch: 0.3702, r_knee: 0.6383, r_ankle_pitch: 0.3672,
    r_ankle_roll: -0.0286}
- beat: 12
  pose: {head_pan: 0.0352, head_tilt: -0.1513, l_shoulder_pitch: 0.3435, l_shoulder_roll: 0.1728, l_elbow: 0.7842, r_shoulder_pitch: 0.7171, r_shoulder_roll: -0.4548, r_elbow: 1.8387, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0459, l_hip_pitch: 0.5541, l_knee: 0.6873, l_ankle_pitch: 0.2333, l_ankle_roll: -0.0058, r_hip_yaw: -0.0282, r_hip_roll: 0.0683, r_hip_pitch: 0.3727, r_knee: 0.6381, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0283}
- beat: 12.125
  pose: {head_pan: 0.0326, head_tilt: -0.1532, l_shoulder_pitch: 0.3417, l_shoulder_roll: 0.1738, l_elbow: 0.785, r_shoulder_pitch: 0.7188, r_shoulder_roll: -0.4539, r_elbow: 1.8381, l_hip_yaw: -0.0256,
    l_hip_roll: 0.045, l_hip_pitch: 0.5547, l_knee: 0.6867, l_ankle_pitch: 0.2334, l_ankle_roll: -0.0054, r_hip_yaw: -0.0233, r_hip_roll: 0.0675, r_hip_pitch: 0.3751, r_knee: 0.6378, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.028}
- beat: 12.25
  pose: {head_pan: 0.0281, head_tilt: -0.1553, l_shoulder_pitch: 0.3382, l_shoulder_roll: 0.1757, l_elbow: 0.7867, r_shoulder_pitch: 0.7223, r_shoulder_roll: -0.4517, r_elbow: 1.8368, l_hip_yaw: -0.0172,
    l_hip_roll: 0.0434, l_hip_pitch: 0.5553, l_knee: 0.6858, l_ankle_pitch: 0.2336, l_ankle_roll: -0.0048, r_hip_yaw: -0.0148, r_hip_roll: 0.0659, r_hip_pitch: 0.3791, r_knee: 0.6374, r_ankle_pitch: 0.3616,
    r_ankle_roll: -0.0274}
- beat: 12.375
  pose: {head_pan: 0.0214, head_tilt: -0.1556, l_shoulder_pitch: 0.332, l_shoulder_roll: 0.1793, l_elbow: 0.7883, r_shoulder_pitch: 0.7298, r_shoulder_roll: -0.4468, r_elbow: 1.8349, l_hip_yaw: -0.003,
    l_hip_roll: 0.04, l_hip_pitch: 0.5553, l_knee: 0.6843, l_ankle_pitch: 0.2344, l_ankle_roll: -0.0035, r_hip_yaw: -0.0006, r_hip_roll: 0.0627, r_hip_pitch: 0.3848, r_knee: 0.6372, r_ankle_pitch: 0.358,
    r_ankle_roll: -0.0263}
- beat: 12.5
  pose: {head_pan: 0.0161, head_tilt: -0.1543, l_shoulder_pitch: 0.3274, l_shoulder_roll: 0.1829, l_elbow: 0.7861, r_shoulder_pitch: 0.7389, r_shoulder_roll: -0.4405, r_elbow: 1.8351, l_hip_yaw: 0.0143,
    l_hip_roll: 0.0352, l_hip_pitch: 0.5536, l_knee: 0.6827, l_ankle_pitch: 0.2361, l_ankle_roll: -0.0018, r_hip_yaw: 0.0168, r_hip_roll: 0.0579, r_hip_pitch: 0.3905, r_knee: 0.6377, r_ankle_pitch: 0.3544,
    r_ankle_roll: -0.0246}
- beat: 12.625
  pose: {head_pan: 0.014, head_tilt: -0.1534, l_shoulder_pitch: 0.3278, l_shoulder_roll: 0.1837, l_elbow: 0.7856, r_shoulder_pitch: 0.7423, r_shoulder_roll: -0.438, r_elbow: 1.8365, l_hip_yaw: 0.0282, l_hip_roll: 0.0312,
    l_hip_pitch: 0.551, l_knee: 0.6819, l_ankle_pitch: 0.2382, l_ankle_roll: -0.0004, r_hip_yaw: 0.0306, r_hip_roll: 0.0538, r_hip_pitch: 0.3937, r_knee: 0.6383, r_ankle_pitch: 0.352, r_ankle_roll: -0.0231}
- beat: 12.75
  pose: {head_pan: 0.0134, head_tilt: -0.1525, l_shoulder_pitch: 0.3305, l_shoulder_roll: 0.1828, l_elbow: 0.7877, r_shoulder_pitch: 0.7398, r_shoulder_roll: -0.4392, r_elbow: 1.8366, l_hip_yaw: 0.0362,
    l_hip_roll: 0.0293, l_hip_pitch: 0.5493, l_knee: 0.6819, l_ankle_pitch: 0.2397, l_ankle_roll: 0.0004, r_hip_yaw: 0.0387, r_hip_roll: 0.0518, r_hip_pitch: 0.3949, r_knee: 0.6385, r_ankle_pitch: 0.3508,
    r_ankle_roll: -0.0223}
- beat: 12.875
  pose: {head_pan: 0.0133, head_tilt: -0.1517, l_shoulder_pitch: 0.3324, l_shoulder_roll: 0.182, l_elbow: 0.789, r_shoulder_pitch: 0.7369, r_shoulder_roll: -0.4407, r_elbow: 1.8361, l_hip_yaw: 0.0404, l_hip_roll: 0.0287,
    l_hip_pitch: 0.5485, l_knee: 0.6823, l_ankle_pitch: 0.2408, l_ankle_roll: 0.0007, r_hip_yaw: 0.0428, r_hip_roll: 0.0512, r_hip_pitch: 0.3954, r_knee: 0.6383, r_ankle_pitch: 0.35, r_ankle_roll: -0.022}
- beat: 13
  pose: {head_pan: 0.0133, head_tilt: -0.1512, l_shoulder_pitch: 0.3335, l_shoulder_roll: 0.1815, l_elbow: 0.7896, r_shoulder_pitch: 0.7348, r_shoulder_roll: -0.4417, r_elbow: 1.8357, l_hip_yaw: 0.0426,
    l_hip_roll: 0.0286, l_hip_pitch: 0.5481, l_knee: 0.6827, l_ankle_pitch: 0.2414, l_ankle_roll: 0.0007, r_hip_yaw: 0.045, r_hip_roll: 0.051, r_hip_pitch: 0.3955, r_knee: 0.6381, r_ankle_pitch: 0.3496,
    r_ankle_roll: -0.0219}
- beat: 13.125
  pose: {head_pan: 0.0133, head_tilt: -0.1506, l_shoulder_pitch: 0.3344, l_shoulder_roll: 0.181, l_elbow: 0.7901, r_shoulder_pitch: 0.7327, r_shoulder_roll: -0.4426, r_elbow: 1.8354, l_hip_yaw: 0.0446,
    l_hip_roll: 0.0286, l_hip_pitch: 0.5478, l_knee: 0.6831, l_ankle_pitch: 0.242, l_ankle_roll: 0.0008, r_hip_yaw: 0.0471, r_hip_roll: 0.051, r_hip_pitch: 0.3955, r_knee: 0.6378, r_ankle_pitch: 0.3491,
    r_ankle_roll: -0.0218}
- beat: 13.25
  pose: {head_pan: 0.0134, head_tilt: -0.1494, l_shoulder_pitch: 0.3358, l_shoulder_roll: 0.1802, l_elbow: 0.7907, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.444, r_elbow: 1.8352, l_hip_yaw: 0.0478, l_hip_roll: 0.0288,
    l_hip_pitch: 0.5475, l_knee: 0.684, l_ankle_pitch: 0.2431, l_ankle_roll: 0.0007, r_hip_yaw: 0.0502, r_hip_roll: 0.0512, r_hip_pitch: 0.3956, r_knee: 0.6373, r_ankle_pitch: 0.3484, r_ankle_roll: -0.0218}
- beat: 13.375
  pose: {head_pan: 0.0137, head_tilt: -0.146, l_shoulder_pitch: 0.3374, l_shoulder_roll: 0.1786, l_elbow: 0.7909, r_shoulder_pitch: 0.7241, r_shoulder_roll: -0.4451, r_elbow: 1.8357, l_hip_yaw: 0.0522,
    l_hip_roll: 0.0296, l_hip_pitch: 0.5472, l_knee: 0.6854, l_ankle_pitch: 0.2446, l_ankle_roll: 0.0006, r_hip_yaw: 0.0546, r_hip_roll: 0.0519, r_hip_pitch: 0.3955, r_knee: 0.6362, r_ankle_pitch: 0.3472,
    r_ankle_roll: -0.0218}
- beat: 13.5
  pose: {head_pan: 0.0141, head_tilt: -0.1373, l_shoulder_pitch: 0.3396, l_shoulder_roll: 0.1753, l_elbow: 0.7904, r_shoulder_pitch: 0.7217, r_shoulder_roll: -0.4449, r_elbow: 1.8369, l_hip_yaw: 0.0569,
    l_hip_roll: 0.0305, l_hip_pitch: 0.5472, l_knee: 0.6868, l_ankle_pitch: 0.2461, l_ankle_roll: 0.0004, r_hip_yaw: 0.0593, r_hip_roll: 0.0526, r_hip_pitch: 0.3958, r_knee: 0.6349, r_ankle_pitch: 0.3457,
    r_ankle_roll: -0.022}
- beat: 13.625
  pose: {head_pan: 0.0135, head_tilt: -0.123, l_shoulder_pitch: 0.3438, l_shoulder_roll: 0.1717, l_elbow: 0.7903, r_shoulder_pitch: 0.7214, r_shoulder_roll: -0.445, r_elbow: 1.8378, l_hip_yaw: 0.0601, l_hip_roll: 0.0313,
    l_hip_pitch: 0.548, l_knee: 0.6878, l_ankle_pitch: 0.2469, l_ankle_roll: 0.0002, r_hip_yaw: 0.0625, r_hip_roll: 0.0534, r_hip_pitch: 0.3966, r_knee: 0.6338, r_ankle_pitch: 0.3443, r_ankle_roll: -0.0221}
- beat: 13.75
  pose: {head_pan: 0.0119, head_tilt: -0.109, l_shoulder_pitch: 0.3478, l_shoulder_roll: 0.1699, l_elbow: 0.7913, r_shoulder_pitch: 0.7205, r_shoulder_roll: -0.4463, r_elbow: 1.838, l_hip_yaw: 0.0612, l_hip_roll: 0.0324,
    l_hip_pitch: 0.5492, l_knee: 0.6884, l_ankle_pitch: 0.247, l_ankle_roll: -0.0001, r_hip_yaw: 0.0636, r_hip_roll: 0.0545, r_hip_pitch: 0.3974, r_knee: 0.6327, r_ankle_pitch: 0.3433, r_ankle_roll: -0.0223}
- beat: 13.875
  pose: {head_pan: 0.01, head_tilt: -0.0994, l_shoulder_pitch: 0.3501, l_shoulder_roll: 0.1696, l_elbow: 0.7917, r_shoulder_pitch: 0.7194, r_shoulder_roll: -0.4473, r_elbow: 1.8378, l_hip_yaw: 0.0615, l_hip_roll: 0.0333,
    l_hip_pitch: 0.5502, l_knee: 0.689, l_ankle_pitch: 0.2471, l_ankle_roll: -0.0004, r_hip_yaw: 0.0639, r_hip_roll: 0.0554, r_hip_pitch: 0.3977, r_knee: 0.6319, r_ankle_pitch: 0.3426, r_ankle_roll: -0.0226}
- beat: 14
  pose: {head_pan: 0.0082, head_tilt: -0.0934, l_shoulder_pitch: 0.3511, l_shoulder_roll: 0.1698, l_elbow: 0.7917, r_shoulder_pitch: 0.7189, r_shoulder_roll: -0.4478, r_elbow: 1.8375, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0339, l_hip_pitch: 0.5507, l_knee: 0.6893, l_ankle_pitch: 0.2472, l_ankle_roll: -0.0006, r_hip_yaw: 0.064, r_hip_roll: 0.0559, r_hip_pitch: 0.3978, r_knee: 0.6314, r_ankle_pitch: 0.3423,
    r_ankle_roll: -0.0228}
- beat: 14.125
  pose: {head_pan: 0.0059, head_tilt: -0.0874, l_shoulder_pitch: 0.3519, l_shoulder_roll: 0.1702, l_elbow: 0.7916, r_shoulder_pitch: 0.7185, r_shoulder_roll: -0.4482, r_elbow: 1.8372, l_hip_yaw: 0.0617,
    l_hip_roll: 0.0344, l_hip_pitch: 0.5511, l_knee: 0.6897, l_ankle_pitch: 0.2473, l_ankle_roll: -0.0008, r_hip_yaw: 0.0641, r_hip_roll: 0.0565, r_hip_pitch: 0.3979, r_knee: 0.631, r_ankle_pitch: 0.342,
    r_ankle_roll: -0.023}
- beat: 14.25
  pose: {head_pan: 0.0002, head_tilt: -0.0774, l_shoulder_pitch: 0.3525, l_shoulder_roll: 0.1713, l_elbow: 0.7914, r_shoulder_pitch: 0.7182, r_shoulder_roll: -0.4487, r_elbow: 1.837, l_hip_yaw: 0.0619,
    l_hip_roll: 0.0352, l_hip_pitch: 0.5515, l_knee: 0.6902, l_ankle_pitch: 0.2476, l_ankle_roll: -0.0011, r_hip_yaw: 0.0643, r_hip_roll: 0.0572, r_hip_pitch: 0.3977, r_knee: 0.6305, r_ankle_pitch: 0.3417,
    r_ankle_roll: -0.0232}
- beat: 14.375
  pose: {head_pan: -0.0136, head_tilt: -0.0655, l_shoulder_pitch: 0.3528, l_shoulder_roll: 0.1731, l_elbow: 0.7916, r_shoulder_pitch: 0.7175, r_shoulder_roll: -0.4497, r_elbow: 1.8376, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0358, l_hip_pitch: 0.5517, l_knee: 0.6907, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0013, r_hip_yaw: 0.064, r_hip_roll: 0.0578, r_hip_pitch: 0.3974, r_knee: 0.6301, r_ankle_pitch: 0.3417,
    r_ankle_roll: -0.0234}
- beat: 14.5
  pose: {head_pan: -0.035, head_tilt: -0.0642, l_shoulder_pitch: 0.3545, l_shoulder_roll: 0.1733, l_elbow: 0.7925, r_shoulder_pitch: 0.7145, r_shoulder_roll: -0.4524, r_elbow: 1.8381, l_hip_yaw: 0.0586,
    l_hip_roll: 0.0356, l_hip_pitch: 0.5521, l_knee: 0.69, l_ankle_pitch: 0.2469, l_ankle_roll: -0.0012, r_hip_yaw: 0.061, r_hip_roll: 0.0577, r_hip_pitch: 0.3973, r_knee: 0.6305, r_ankle_pitch: 0.3424,
    r_ankle_roll: -0.0234}
- beat: 14.625
  pose: {head_pan: -0.0508, head_tilt: -0.0748, l_shoulder_pitch: 0.3587, l_shoulder_roll: 0.1714, l_elbow: 0.7951, r_shoulder_pitch: 0.7133, r_shoulder_roll: -0.4565, r_elbow: 1.837, l_hip_yaw: 0.0529,
    l_hip_roll: 0.0343, l_hip_pitch: 0.5545, l_knee: 0.6872, l_ankle_pitch: 0.2435, l_ankle_roll: -0.0006, r_hip_yaw: 0.0554, r_hip_roll: 0.0565, r_hip_pitch: 0.3996, r_knee: 0.6316, r_ankle_pitch: 0.3428,
    r_ankle_roll: -0.0229}
- beat: 14.75
  pose: {head_pan: -0.0566, head_tilt: -0.0855, l_shoulder_pitch: 0.3639, l_shoulder_roll: 0.1685, l_elbow: 0.7972, r_shoulder_pitch: 0.7168, r_shoulder_roll: -0.4596, r_elbow: 1.8357, l_hip_yaw: 0.0476,
    l_hip_roll: 0.0325, l_hip_pitch: 0.5582, l_knee: 0.6835, l_ankle_pitch: 0.239, l_ankle_roll: 0.0001, r_hip_yaw: 0.0501, r_hip_roll: 0.0549, r_hip_pitch: 0.4038, r_knee: 0.6326, r_ankle_pitch: 0.3426,
    r_ankle_roll: -0.0224}
- beat: 14.875
  pose: {head_pan: -0.0577, head_tilt: -0.0917, l_shoulder_pitch: 0.368, l_shoulder_roll: 0.1664, l_elbow: 0.7974, r_shoulder_pitch: 0.7207, r_shoulder_roll: -0.4609, r_elbow: 1.8353, l_hip_yaw: 0.0437,
    l_hip_roll: 0.0315, l_hip_pitch: 0.5611, l_knee: 0.6808, l_ankle_pitch: 0.2357, l_ankle_roll: 0.0004, r_hip_yaw: 0.0463, r_hip_roll: 0.0539, r_hip_pitch: 0.4071, r_knee: 0.6332, r_ankle_pitch: 0.3422,
    r_ankle_roll: -0.0221}
- beat: 15
  pose: {head_pan: -0.0577, head_tilt: -0.0948, l_shoulder_pitch: 0.3706, l_shoulder_roll: 0.1654, l_elbow: 0.7973, r_shoulder_pitch: 0.7232, r_shoulder_roll: -0.4613, r_elbow: 1.8352, l_hip_yaw: 0.041,
    l_hip_roll: 0.0312, l_hip_pitch: 0.563, l_knee: 0.6793, l_ankle_pitch: 0.2337, l_ankle_roll: 0.0006, r_hip_yaw: 0.0436, r_hip_roll: 0.0536, r_hip_pitch: 0.4089, r_knee: 0.6334, r_ankle_pitch: 0.342,
    r_ankle_roll: -0.022}
- beat: 15.125
  pose: {head_pan: -0.0574, head_tilt: -0.0976, l_shoulder_pitch: 0.3733, l_shoulder_roll: 0.1647, l_elbow: 0.7972, r_shoulder_pitch: 0.7256, r_shoulder_roll: -0.4612, r_elbow: 1.8354, l_hip_yaw: 0.0378,
    l_hip_roll: 0.0312, l_hip_pitch: 0.565, l_knee: 0.6779, l_ankle_pitch: 0.2317, l_ankle_roll: 0.0006, r_hip_yaw: 0.0405, r_hip_roll: 0.0536, r_hip_pitch: 0.4106, r_knee: 0.6336, r_ankle_pitch: 0.3419,
    r_ankle_roll: -0.022}
- beat: 15.25
  pose: {head_pan: -0.0566, head_tilt: -0.101, l_shoulder_pitch: 0.3779, l_shoulder_roll: 0.1646, l_elbow: 0.7973, r_shoulder_pitch: 0.7285, r_shoulder_roll: -0.4597, r_elbow: 1.8355, l_hip_yaw: 0.0308,
    l_hip_roll: 0.0321, l_hip_pitch: 0.5686, l_knee: 0.676, l_ankle_pitch: 0.2283, l_ankle_roll: 0.0002, r_hip_yaw: 0.0335, r_hip_roll: 0.0546, r_hip_pitch: 0.4126, r_knee: 0.6337, r_ankle_pitch: 0.342,
    r_ankle_roll: -0.0225}
- beat: 15.375
  pose: {head_pan: -0.0558, head_tilt: -0.1043, l_shoulder_pitch: 0.3849, l_shoulder_roll: 0.1652, l_elbow: 0.797, r_shoulder_pitch: 0.7296, r_shoulder_roll: -0.4565, r_elbow: 1.835, l_hip_yaw: 0.0137,
    l_hip_roll: 0.0357, l_hip_pitch: 0.5739, l_knee: 0.6739, l_ankle_pitch: 0.2228, l_ankle_roll: -0.0013, r_hip_yaw: 0.0165, r_hip_roll: 0.0582, r_hip_pitch: 0.4129, r_knee: 0.6338, r_ankle_pitch: 0.3439,
    r_ankle_roll: -0.024}
- beat: 15.5
  pose: {head_pan: -0.0568, head_tilt: -0.1085, l_shoulder_pitch: 0.3907, l_shoulder_roll: 0.1624, l_elbow: 0.7986, r_shoulder_pitch: 0.7292, r_shoulder_roll: -0.4609, r_elbow: 1.8372, l_hip_yaw: -0.0213,
    l_hip_roll: 0.042, l_hip_pitch: 0.5792, l_knee: 0.6714, l_ankle_pitch: 0.215, l_ankle_roll: -0.0039, r_hip_yaw: -0.0185, r_hip_roll: 0.0643, r_hip_pitch: 0.4077, r_knee: 0.6356, r_ankle_pitch: 0.3508,
    r_ankle_roll: -0.0264}
- beat: 15.625
  pose: {head_pan: -0.0591, head_tilt: -0.1141, l_shoulder_pitch: 0.3932, l_shoulder_roll: 0.1593, l_elbow: 0.8059, r_shoulder_pitch: 0.7342, r_shoulder_roll: -0.4743, r_elbow: 1.8419, l_hip_yaw: -0.0719,
    l_hip_roll: 0.0515, l_hip_pitch: 0.5852, l_knee: 0.6686, l_ankle_pitch: 0.2049, l_ankle_roll: -0.0079, r_hip_yaw: -0.0693, r_hip_roll: 0.0728, r_hip_pitch: 0.3983, r_knee: 0.6383, r_ankle_pitch: 0.3617,
    r_ankle_roll: -0.0294}
- beat: 15.75
  pose: {head_pan: -0.0603, head_tilt: -0.1185, l_shoulder_pitch: 0.3986, l_shoulder_roll: 0.159, l_elbow: 0.8064, r_shoulder_pitch: 0.7386, r_shoulder_roll: -0.4844, r_elbow: 1.8389, l_hip_yaw: -0.1211,
    l_hip_roll: 0.0631, l_hip_pitch: 0.5915, l_knee: 0.6671, l_ankle_pitch: 0.1956, l_ankle_roll: -0.013, r_hip_yaw: -0.1187, r_hip_roll: 0.0824, r_hip_pitch: 0.3884, r_knee: 0.6399, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0325}
- beat: 15.875
  pose: {head_pan: -0.0609, head_tilt: -0.121, l_shoulder_pitch: 0.4031, l_shoulder_roll: 0.1572, l_elbow: 0.8029, r_shoulder_pitch: 0.7393, r_shoulder_roll: -0.4908, r_elbow: 1.8332, l_hip_yaw: -0.1532,
    l_hip_roll: 0.0706, l_hip_pitch: 0.5954, l_knee: 0.6661, l_ankle_pitch: 0.1897, l_ankle_roll: -0.0165, r_hip_yaw: -0.1511, r_hip_roll: 0.0883, r_hip_pitch: 0.3818, r_knee: 0.6411, r_ankle_pitch: 0.3784,
    r_ankle_roll: -0.0343}
- beat: 16
  pose: {head_pan: -0.0612, head_tilt: -0.1224, l_shoulder_pitch: 0.4054, l_shoulder_roll: 0.1554, l_elbow: 0.8001, r_shoulder_pitch: 0.7389, r_shoulder_roll: -0.4946, r_elbow: 1.8292, l_hip_yaw: -0.171,
    l_hip_roll: 0.0747, l_hip_pitch: 0.5974, l_knee: 0.6654, l_ankle_pitch: 0.1864, l_ankle_roll: -0.0184, r_hip_yaw: -0.169, r_hip_roll: 0.0913, r_hip_pitch: 0.3782, r_knee: 0.6418, r_ankle_pitch: 0.3822,
    r_ankle_roll: -0.0352}
