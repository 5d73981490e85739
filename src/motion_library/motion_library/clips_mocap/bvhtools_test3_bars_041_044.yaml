# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_041_044
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 41-44, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0186, head_tilt: -0.2858, l_shoulder_pitch: -0.1302, l_shoulder_roll: 0.1752, l_elbow: 0.3807, r_shoulder_pitch: -0.0943, r_shoulder_roll: -0.1814, r_elbow: 0.2599, l_hip_yaw: -0.1171,
    l_hip_roll: -0.081, l_hip_pitch: 0.2276, l_knee: 0.6763, l_ankle_pitch: 0.4159, l_ankle_roll: 0.0429, r_hip_yaw: -0.1186, r_hip_roll: -0.0356, r_hip_pitch: 0.2814, r_knee: 0.7521, r_ankle_pitch: 0.438,
    r_ankle_roll: -0.0024}
- beat: 0.125
  pose: {head_pan: 0.0194, head_tilt: -0.2868, l_shoulder_pitch: -0.1279, l_shoulder_roll: 0.1761, l_elbow: 0.3774, r_shoulder_pitch: -0.0931, r_shoulder_roll: -0.1774, r_elbow: 0.2559, l_hip_yaw: -0.1145,
    l_hip_roll: -0.0784, l_hip_pitch: 0.2278, l_knee: 0.6776, l_ankle_pitch: 0.417, l_ankle_roll: 0.042, r_hip_yaw: -0.116, r_hip_roll: -0.0328, r_hip_pitch: 0.2811, r_knee: 0.7505, r_ankle_pitch: 0.4367,
    r_ankle_roll: -0.0035}
- beat: 0.25
  pose: {head_pan: 0.0203, head_tilt: -0.288, l_shoulder_pitch: -0.1254, l_shoulder_roll: 0.1779, l_elbow: 0.3751, r_shoulder_pitch: -0.0974, r_shoulder_roll: -0.1759, r_elbow: 0.2622, l_hip_yaw: -0.1104,
    l_hip_roll: -0.0762, l_hip_pitch: 0.2273, l_knee: 0.6785, l_ankle_pitch: 0.4183, l_ankle_roll: 0.0413, r_hip_yaw: -0.1119, r_hip_roll: -0.0305, r_hip_pitch: 0.2811, r_knee: 0.7495, r_ankle_pitch: 0.4355,
    r_ankle_roll: -0.0045}
- beat: 0.375
  pose: {head_pan: 0.0207, head_tilt: -0.2897, l_shoulder_pitch: -0.1212, l_shoulder_roll: 0.1805, l_elbow: 0.3733, r_shoulder_pitch: -0.1048, r_shoulder_roll: -0.1758, r_elbow: 0.2714, l_hip_yaw: -0.1069,
    l_hip_roll: -0.0744, l_hip_pitch: 0.2265, l_knee: 0.6795, l_ankle_pitch: 0.4197, l_ankle_roll: 0.0406, r_hip_yaw: -0.1085, r_hip_roll: -0.0285, r_hip_pitch: 0.2807, r_knee: 0.7486, r_ankle_pitch: 0.4347,
    r_ankle_roll: -0.0053}
- beat: 0.5
  pose: {head_pan: 0.0204, head_tilt: -0.2913, l_shoulder_pitch: -0.1168, l_shoulder_roll: 0.1827, l_elbow: 0.3719, r_shoulder_pitch: -0.1126, r_shoulder_roll: -0.1767, r_elbow: 0.2792, l_hip_yaw: -0.1044,
    l_hip_roll: -0.0727, l_hip_pitch: 0.2256, l_knee: 0.6806, l_ankle_pitch: 0.421, l_ankle_roll: 0.0401, r_hip_yaw: -0.106, r_hip_roll: -0.0266, r_hip_pitch: 0.2798, r_knee: 0.7478, r_ankle_pitch: 0.4342,
    r_ankle_roll: -0.006}
- beat: 0.625
  pose: {head_pan: 0.02, head_tilt: -0.2919, l_shoulder_pitch: -0.1164, l_shoulder_roll: 0.1834, l_elbow: 0.3736, r_shoulder_pitch: -0.1185, r_shoulder_roll: -0.178, r_elbow: 0.284, l_hip_yaw: -0.102, l_hip_roll: -0.0708,
    l_hip_pitch: 0.225, l_knee: 0.6818, l_ankle_pitch: 0.4224, l_ankle_roll: 0.0395, r_hip_yaw: -0.1036, r_hip_roll: -0.0246, r_hip_pitch: 0.279, r_knee: 0.7467, r_ankle_pitch: 0.4335, r_ankle_roll: -0.0067}
- beat: 0.75
  pose: {head_pan: 0.0201, head_tilt: -0.2905, l_shoulder_pitch: -0.1198, l_shoulder_roll: 0.1829, l_elbow: 0.3776, r_shoulder_pitch: -0.12, r_shoulder_roll: -0.1787, r_elbow: 0.2836, l_hip_yaw: -0.0991,
    l_hip_roll: -0.068, l_hip_pitch: 0.2249, l_knee: 0.6833, l_ankle_pitch: 0.4239, l_ankle_roll: 0.0387, r_hip_yaw: -0.1006, r_hip_roll: -0.0217, r_hip_pitch: 0.2784, r_knee: 0.7451, r_ankle_pitch: 0.4323,
    r_ankle_roll: -0.0077}
- beat: 0.875
  pose: {head_pan: 0.0205, head_tilt: -0.287, l_shoulder_pitch: -0.1236, l_shoulder_roll: 0.1822, l_elbow: 0.3792, r_shoulder_pitch: -0.116, r_shoulder_roll: -0.1777, r_elbow: 0.2751, l_hip_yaw: -0.0954,
    l_hip_roll: -0.0643, l_hip_pitch: 0.2252, l_knee: 0.6852, l_ankle_pitch: 0.4256, l_ankle_roll: 0.0375, r_hip_yaw: -0.097, r_hip_roll: -0.0179, r_hip_pitch: 0.278, r_knee: 0.7427, r_ankle_pitch: 0.4305,
    r_ankle_roll: -0.009}
- beat: 1
  pose: {head_pan: 0.0207, head_tilt: -0.2819, l_shoulder_pitch: -0.1257, l_shoulder_roll: 0.1814, l_elbow: 0.3759, r_shoulder_pitch: -0.1083, r_shoulder_roll: -0.1748, r_elbow: 0.2605, l_hip_yaw: -0.0912,
    l_hip_roll: -0.0601, l_hip_pitch: 0.2255, l_knee: 0.6875, l_ankle_pitch: 0.4276, l_ankle_roll: 0.0361, r_hip_yaw: -0.0928, r_hip_roll: -0.0134, r_hip_pitch: 0.2774, r_knee: 0.7401, r_ankle_pitch: 0.4284,
    r_ankle_roll: -0.0106}
- beat: 1.125
  pose: {head_pan: 0.0202, head_tilt: -0.2764, l_shoulder_pitch: -0.1261, l_shoulder_roll: 0.181, l_elbow: 0.3714, r_shoulder_pitch: -0.1024, r_shoulder_roll: -0.171, r_elbow: 0.2476, l_hip_yaw: -0.0871,
    l_hip_roll: -0.0555, l_hip_pitch: 0.2253, l_knee: 0.6902, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0346, r_hip_yaw: -0.0887, r_hip_roll: -0.0087, r_hip_pitch: 0.2761, r_knee: 0.7375, r_ankle_pitch: 0.4266,
    r_ankle_roll: -0.0123}
- beat: 1.25
  pose: {head_pan: 0.0186, head_tilt: -0.2712, l_shoulder_pitch: -0.1248, l_shoulder_roll: 0.1815, l_elbow: 0.3694, r_shoulder_pitch: -0.1016, r_shoulder_roll: -0.1681, r_elbow: 0.2434, l_hip_yaw: -0.0838,
    l_hip_roll: -0.0509, l_hip_pitch: 0.224, l_knee: 0.6934, l_ankle_pitch: 0.4331, l_ankle_roll: 0.033, r_hip_yaw: -0.0855, r_hip_roll: -0.0039, r_hip_pitch: 0.2732, r_knee: 0.7349, r_ankle_pitch: 0.4254,
    r_ankle_roll: -0.014}
- beat: 1.375
  pose: {head_pan: 0.0167, head_tilt: -0.2661, l_shoulder_pitch: -0.1204, l_shoulder_roll: 0.1826, l_elbow: 0.3664, r_shoulder_pitch: -0.1045, r_shoulder_roll: -0.1671, r_elbow: 0.2475, l_hip_yaw: -0.0813,
    l_hip_roll: -0.0462, l_hip_pitch: 0.222, l_knee: 0.697, l_ankle_pitch: 0.4364, l_ankle_roll: 0.0315, r_hip_yaw: -0.0831, r_hip_roll: 0.0009, r_hip_pitch: 0.2693, r_knee: 0.7325, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.0156}
- beat: 1.5
  pose: {head_pan: 0.0155, head_tilt: -0.2598, l_shoulder_pitch: -0.1128, l_shoulder_roll: 0.1838, l_elbow: 0.3574, r_shoulder_pitch: -0.1059, r_shoulder_roll: -0.1678, r_elbow: 0.2568, l_hip_yaw: -0.078,
    l_hip_roll: -0.0417, l_hip_pitch: 0.2205, l_knee: 0.7003, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0301, r_hip_yaw: -0.0799, r_hip_roll: 0.0055, r_hip_pitch: 0.2662, r_knee: 0.7302, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.0172}
- beat: 1.625
  pose: {head_pan: 0.0158, head_tilt: -0.2518, l_shoulder_pitch: -0.1056, l_shoulder_roll: 0.1848, l_elbow: 0.3436, r_shoulder_pitch: -0.1013, r_shoulder_roll: -0.1696, r_elbow: 0.2671, l_hip_yaw: -0.0717,
    l_hip_roll: -0.0374, l_hip_pitch: 0.2199, l_knee: 0.7027, l_ankle_pitch: 0.4418, l_ankle_roll: 0.0287, r_hip_yaw: -0.0736, r_hip_roll: 0.01, r_hip_pitch: 0.2657, r_knee: 0.728, r_ankle_pitch: 0.4214,
    r_ankle_roll: -0.0188}
- beat: 1.75
  pose: {head_pan: 0.017, head_tilt: -0.2431, l_shoulder_pitch: -0.1036, l_shoulder_roll: 0.1854, l_elbow: 0.3333, r_shoulder_pitch: -0.092, r_shoulder_roll: -0.1715, r_elbow: 0.2743, l_hip_yaw: -0.0628,
    l_hip_roll: -0.0335, l_hip_pitch: 0.2193, l_knee: 0.7044, l_ankle_pitch: 0.4441, l_ankle_roll: 0.0274, r_hip_yaw: -0.0648, r_hip_roll: 0.0142, r_hip_pitch: 0.2666, r_knee: 0.7263, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0203}
- beat: 1.875
  pose: {head_pan: 0.0182, head_tilt: -0.2352, l_shoulder_pitch: -0.106, l_shoulder_roll: 0.1855, l_elbow: 0.3294, r_shoulder_pitch: -0.0819, r_shoulder_roll: -0.1723, r_elbow: 0.2772, l_hip_yaw: -0.0535,
    l_hip_roll: -0.0297, l_hip_pitch: 0.2179, l_knee: 0.706, l_ankle_pitch: 0.4466, l_ankle_roll: 0.0261, r_hip_yaw: -0.0555, r_hip_roll: 0.0182, r_hip_pitch: 0.2671, r_knee: 0.7248, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.0218}
- beat: 2
  pose: {head_pan: 0.019, head_tilt: -0.2281, l_shoulder_pitch: -0.1085, l_shoulder_roll: 0.1855, l_elbow: 0.3279, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.1723, r_elbow: 0.276, l_hip_yaw: -0.0453,
    l_hip_roll: -0.0257, l_hip_pitch: 0.2163, l_knee: 0.7081, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0248, r_hip_yaw: -0.0474, r_hip_roll: 0.0223, r_hip_pitch: 0.2667, r_knee: 0.7232, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0233}
- beat: 2.125
  pose: {head_pan: 0.0192, head_tilt: -0.222, l_shoulder_pitch: -0.1066, l_shoulder_roll: 0.1867, l_elbow: 0.3226, r_shoulder_pitch: -0.0628, r_shoulder_roll: -0.1717, r_elbow: 0.2708, l_hip_yaw: -0.0392,
    l_hip_roll: -0.0215, l_hip_pitch: 0.2152, l_knee: 0.7105, l_ankle_pitch: 0.452, l_ankle_roll: 0.0234, r_hip_yaw: -0.0413, r_hip_roll: 0.0266, r_hip_pitch: 0.2658, r_knee: 0.7214, r_ankle_pitch: 0.4123,
    r_ankle_roll: -0.0248}
- beat: 2.25
  pose: {head_pan: 0.0191, head_tilt: -0.2171, l_shoulder_pitch: -0.0993, l_shoulder_roll: 0.1892, l_elbow: 0.3141, r_shoulder_pitch: -0.0531, r_shoulder_roll: -0.1704, r_elbow: 0.2616, l_hip_yaw: -0.0351,
    l_hip_roll: -0.0177, l_hip_pitch: 0.2147, l_knee: 0.7128, l_ankle_pitch: 0.454, l_ankle_roll: 0.022, r_hip_yaw: -0.0372, r_hip_roll: 0.0305, r_hip_pitch: 0.2648, r_knee: 0.7195, r_ankle_pitch: 0.4106,
    r_ankle_roll: -0.0262}
- beat: 2.375
  pose: {head_pan: 0.0187, head_tilt: -0.2127, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.1918, l_elbow: 0.3098, r_shoulder_pitch: -0.0442, r_shoulder_roll: -0.1677, r_elbow: 0.2505, l_hip_yaw: -0.0319,
    l_hip_roll: -0.0142, l_hip_pitch: 0.2144, l_knee: 0.715, l_ankle_pitch: 0.4557, l_ankle_roll: 0.0207, r_hip_yaw: -0.0341, r_hip_roll: 0.034, r_hip_pitch: 0.2638, r_knee: 0.7178, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.0275}
- beat: 2.5
  pose: {head_pan: 0.0178, head_tilt: -0.2077, l_shoulder_pitch: -0.0841, l_shoulder_roll: 0.1935, l_elbow: 0.3179, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.164, r_elbow: 0.2422, l_hip_yaw: -0.0277,
    l_hip_roll: -0.0105, l_hip_pitch: 0.2137, l_knee: 0.7173, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0194, r_hip_yaw: -0.03, r_hip_roll: 0.0378, r_hip_pitch: 0.2628, r_knee: 0.7162, r_ankle_pitch: 0.4075,
    r_ankle_roll: -0.0289}
- beat: 2.625
  pose: {head_pan: 0.0162, head_tilt: -0.2023, l_shoulder_pitch: -0.0828, l_shoulder_roll: 0.1947, l_elbow: 0.3404, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.161, r_elbow: 0.2421, l_hip_yaw: -0.0222,
    l_hip_roll: -0.0063, l_hip_pitch: 0.2123, l_knee: 0.7198, l_ankle_pitch: 0.4604, l_ankle_roll: 0.0179, r_hip_yaw: -0.0245, r_hip_roll: 0.042, r_hip_pitch: 0.2613, r_knee: 0.7145, r_ankle_pitch: 0.4059,
    r_ankle_roll: -0.0304}
- beat: 2.75
  pose: {head_pan: 0.0143, head_tilt: -0.198, l_shoulder_pitch: -0.083, l_shoulder_roll: 0.196, l_elbow: 0.3651, r_shoulder_pitch: -0.0353, r_shoulder_roll: -0.1602, r_elbow: 0.2505, l_hip_yaw: -0.0168,
    l_hip_roll: -0.0024, l_hip_pitch: 0.2102, l_knee: 0.7223, l_ankle_pitch: 0.4632, l_ankle_roll: 0.0166, r_hip_yaw: -0.0192, r_hip_roll: 0.0459, r_hip_pitch: 0.2594, r_knee: 0.7131, r_ankle_pitch: 0.4048,
    r_ankle_roll: -0.0318}
- beat: 2.875
  pose: {head_pan: 0.0125, head_tilt: -0.1958, l_shoulder_pitch: -0.0817, l_shoulder_roll: 0.197, l_elbow: 0.3799, r_shoulder_pitch: -0.0409, r_shoulder_roll: -0.1616, r_elbow: 0.265, l_hip_yaw: -0.0124,
    l_hip_roll: 0.0009, l_hip_pitch: 0.2078, l_knee: 0.7245, l_ankle_pitch: 0.4659, l_ankle_roll: 0.0155, r_hip_yaw: -0.0148, r_hip_roll: 0.0492, r_hip_pitch: 0.2572, r_knee: 0.7122, r_ankle_pitch: 0.4042,
    r_ankle_roll: -0.0329}
- beat: 3
  pose: {head_pan: 0.0109, head_tilt: -0.195, l_shoulder_pitch: -0.0783, l_shoulder_roll: 0.1972, l_elbow: 0.3814, r_shoulder_pitch: -0.0483, r_shoulder_roll: -0.1642, r_elbow: 0.2834, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0039, l_hip_pitch: 0.206, l_knee: 0.7265, l_ankle_pitch: 0.4683, l_ankle_roll: 0.0146, r_hip_yaw: -0.0109, r_hip_roll: 0.0522, r_hip_pitch: 0.2554, r_knee: 0.7112, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.0338}
- beat: 3.125
  pose: {head_pan: 0.0096, head_tilt: -0.1949, l_shoulder_pitch: -0.0726, l_shoulder_roll: 0.1961, l_elbow: 0.3742, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.1663, r_elbow: 0.3022, l_hip_yaw: -0.0041,
    l_hip_roll: 0.0072, l_hip_pitch: 0.2053, l_knee: 0.7284, l_ankle_pitch: 0.4703, l_ankle_roll: 0.0135, r_hip_yaw: -0.0067, r_hip_roll: 0.0555, r_hip_pitch: 0.2546, r_knee: 0.7097, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0348}
- beat: 3.25
  pose: {head_pan: 0.0089, head_tilt: -0.1946, l_shoulder_pitch: -0.0662, l_shoulder_roll: 0.1946, l_elbow: 0.3652, r_shoulder_pitch: -0.0603, r_shoulder_roll: -0.166, r_elbow: 0.3141, l_hip_yaw: 0.0005,
    l_hip_roll: 0.0106, l_hip_pitch: 0.2054, l_knee: 0.7301, l_ankle_pitch: 0.472, l_ankle_roll: 0.0124, r_hip_yaw: -0.002, r_hip_roll: 0.0589, r_hip_pitch: 0.2548, r_knee: 0.7079, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0359}
- beat: 3.375
  pose: {head_pan: 0.0084, head_tilt: -0.194, l_shoulder_pitch: -0.0616, l_shoulder_roll: 0.1934, l_elbow: 0.3572, r_shoulder_pitch: -0.0618, r_shoulder_roll: -0.1631, r_elbow: 0.3144, l_hip_yaw: 0.0056,
    l_hip_roll: 0.014, l_hip_pitch: 0.2061, l_knee: 0.7316, l_ankle_pitch: 0.4734, l_ankle_roll: 0.0112, r_hip_yaw: 0.0031, r_hip_roll: 0.0622, r_hip_pitch: 0.2558, r_knee: 0.7061, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.0371}
- beat: 3.5
  pose: {head_pan: 0.0078, head_tilt: -0.1933, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1933, l_elbow: 0.3494, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.158, r_elbow: 0.3047, l_hip_yaw: 0.0112,
    l_hip_roll: 0.0175, l_hip_pitch: 0.2072, l_knee: 0.7329, l_ankle_pitch: 0.4746, l_ankle_roll: 0.0099, r_hip_yaw: 0.0087, r_hip_roll: 0.0656, r_hip_pitch: 0.2574, r_knee: 0.7041, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0383}
- beat: 3.625
  pose: {head_pan: 0.0066, head_tilt: -0.193, l_shoulder_pitch: -0.0613, l_shoulder_roll: 0.1948, l_elbow: 0.341, r_shoulder_pitch: -0.0595, r_shoulder_roll: -0.1513, r_elbow: 0.2937, l_hip_yaw: 0.0177,
    l_hip_roll: 0.0216, l_hip_pitch: 0.2088, l_knee: 0.7343, l_ankle_pitch: 0.476, l_ankle_roll: 0.0083, r_hip_yaw: 0.0153, r_hip_roll: 0.0697, r_hip_pitch: 0.2594, r_knee: 0.7017, r_ankle_pitch: 0.3928,
    r_ankle_roll: -0.0398}
- beat: 3.75
  pose: {head_pan: 0.0052, head_tilt: -0.1931, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.1976, l_elbow: 0.3327, r_shoulder_pitch: -0.06, r_shoulder_roll: -0.1445, r_elbow: 0.2885, l_hip_yaw: 0.0256,
    l_hip_roll: 0.0265, l_hip_pitch: 0.2103, l_knee: 0.736, l_ankle_pitch: 0.4779, l_ankle_roll: 0.0064, r_hip_yaw: 0.0233, r_hip_roll: 0.0744, r_hip_pitch: 0.2617, r_knee: 0.699, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0416}
- beat: 3.875
  pose: {head_pan: 0.0041, head_tilt: -0.1937, l_shoulder_pitch: -0.0713, l_shoulder_roll: 0.2004, l_elbow: 0.3246, r_shoulder_pitch: -0.0601, r_shoulder_roll: -0.1392, r_elbow: 0.2863, l_hip_yaw: 0.0344,
    l_hip_roll: 0.0315, l_hip_pitch: 0.2118, l_knee: 0.7377, l_ankle_pitch: 0.4799, l_ankle_roll: 0.0044, r_hip_yaw: 0.0322, r_hip_roll: 0.0793, r_hip_pitch: 0.2642, r_knee: 0.6962, r_ankle_pitch: 0.3858,
    r_ankle_roll: -0.0434}
- beat: 4
  pose: {head_pan: 0.0036, head_tilt: -0.1956, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.2023, l_elbow: 0.3153, r_shoulder_pitch: -0.0586, r_shoulder_roll: -0.1361, r_elbow: 0.2813, l_hip_yaw: 0.0422,
    l_hip_roll: 0.0361, l_hip_pitch: 0.2138, l_knee: 0.7393, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0027, r_hip_yaw: 0.0401, r_hip_roll: 0.0836, r_hip_pitch: 0.2669, r_knee: 0.6933, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0449}
- beat: 4.125
  pose: {head_pan: 0.0037, head_tilt: -0.1997, l_shoulder_pitch: -0.084, l_shoulder_roll: 0.2034, l_elbow: 0.3032, r_shoulder_pitch: -0.0586, r_shoulder_roll: -0.1353, r_elbow: 0.2723, l_hip_yaw: 0.0474,
    l_hip_roll: 0.0395, l_hip_pitch: 0.2164, l_knee: 0.7405, l_ankle_pitch: 0.4823, l_ankle_roll: 0.0014, r_hip_yaw: 0.0454, r_hip_roll: 0.0869, r_hip_pitch: 0.2695, r_knee: 0.6908, r_ankle_pitch: 0.3794,
    r_ankle_roll: -0.0461}
- beat: 4.25
  pose: {head_pan: 0.004, head_tilt: -0.2057, l_shoulder_pitch: -0.0906, l_shoulder_roll: 0.2041, l_elbow: 0.2896, r_shoulder_pitch: -0.0654, r_shoulder_roll: -0.1363, r_elbow: 0.2648, l_hip_yaw: 0.0509,
    l_hip_roll: 0.0423, l_hip_pitch: 0.2179, l_knee: 0.7415, l_ankle_pitch: 0.4834, l_ankle_roll: 0.0004, r_hip_yaw: 0.049, r_hip_roll: 0.0896, r_hip_pitch: 0.2708, r_knee: 0.6888, r_ankle_pitch: 0.3776,
    r_ankle_roll: -0.0469}
- beat: 4.375
  pose: {head_pan: 0.0041, head_tilt: -0.2129, l_shoulder_pitch: -0.0993, l_shoulder_roll: 0.2047, l_elbow: 0.2782, r_shoulder_pitch: -0.0804, r_shoulder_roll: -0.1378, r_elbow: 0.262, l_hip_yaw: 0.0546,
    l_hip_roll: 0.0449, l_hip_pitch: 0.2174, l_knee: 0.7426, l_ankle_pitch: 0.4854, l_ankle_roll: -0.0005, r_hip_yaw: 0.0527, r_hip_roll: 0.0921, r_hip_pitch: 0.2706, r_knee: 0.6876, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0477}
- beat: 4.5
  pose: {head_pan: 0.0038, head_tilt: -0.2207, l_shoulder_pitch: -0.1089, l_shoulder_roll: 0.2054, l_elbow: 0.2723, r_shoulder_pitch: -0.1002, r_shoulder_roll: -0.1384, r_elbow: 0.2613, l_hip_yaw: 0.0594,
    l_hip_roll: 0.0477, l_hip_pitch: 0.2154, l_knee: 0.7437, l_ankle_pitch: 0.488, l_ankle_roll: -0.0016, r_hip_yaw: 0.0575, r_hip_roll: 0.0947, r_hip_pitch: 0.2695, r_knee: 0.6869, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0486}
- beat: 4.625
  pose: {head_pan: 0.0031, head_tilt: -0.2297, l_shoulder_pitch: -0.1174, l_shoulder_roll: 0.2066, l_elbow: 0.272, r_shoulder_pitch: -0.1181, r_shoulder_roll: -0.1376, r_elbow: 0.2581, l_hip_yaw: 0.0653,
    l_hip_roll: 0.0507, l_hip_pitch: 0.2131, l_knee: 0.7448, l_ankle_pitch: 0.4908, l_ankle_roll: -0.0028, r_hip_yaw: 0.0634, r_hip_roll: 0.0975, r_hip_pitch: 0.2685, r_knee: 0.6862, r_ankle_pitch: 0.3766,
    r_ankle_roll: -0.0496}
- beat: 4.75
  pose: {head_pan: 0.0023, head_tilt: -0.2399, l_shoulder_pitch: -0.1236, l_shoulder_roll: 0.2078, l_elbow: 0.2739, r_shoulder_pitch: -0.1302, r_shoulder_roll: -0.1366, r_elbow: 0.2539, l_hip_yaw: 0.0714,
    l_hip_roll: 0.0539, l_hip_pitch: 0.2118, l_knee: 0.746, l_ankle_pitch: 0.4931, l_ankle_roll: -0.004, r_hip_yaw: 0.0695, r_hip_roll: 0.1005, r_hip_pitch: 0.2684, r_knee: 0.6851, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0507}
- beat: 4.875
  pose: {head_pan: 0.0018, head_tilt: -0.2509, l_shoulder_pitch: -0.127, l_shoulder_roll: 0.2086, l_elbow: 0.2759, r_shoulder_pitch: -0.1372, r_shoulder_roll: -0.1363, r_elbow: 0.2524, l_hip_yaw: 0.0768,
    l_hip_roll: 0.0568, l_hip_pitch: 0.212, l_knee: 0.747, l_ankle_pitch: 0.4946, l_ankle_roll: -0.0051, r_hip_yaw: 0.0749, r_hip_roll: 0.1032, r_hip_pitch: 0.2693, r_knee: 0.6837, r_ankle_pitch: 0.3739,
    r_ankle_roll: -0.0516}
- beat: 5
  pose: {head_pan: 0.0017, head_tilt: -0.2619, l_shoulder_pitch: -0.1273, l_shoulder_roll: 0.2098, l_elbow: 0.2782, r_shoulder_pitch: -0.1407, r_shoulder_roll: -0.1363, r_elbow: 0.2534, l_hip_yaw: 0.0808,
    l_hip_roll: 0.0588, l_hip_pitch: 0.2137, l_knee: 0.7477, l_ankle_pitch: 0.495, l_ankle_roll: -0.0059, r_hip_yaw: 0.079, r_hip_roll: 0.1051, r_hip_pitch: 0.2714, r_knee: 0.6822, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0522}
- beat: 5.125
  pose: {head_pan: 0.002, head_tilt: -0.2723, l_shoulder_pitch: -0.1244, l_shoulder_roll: 0.2124, l_elbow: 0.2812, r_shoulder_pitch: -0.1428, r_shoulder_roll: -0.136, r_elbow: 0.2582, l_hip_yaw: 0.0832,
    l_hip_roll: 0.0601, l_hip_pitch: 0.2166, l_knee: 0.7481, l_ankle_pitch: 0.4945, l_ankle_roll: -0.0064, r_hip_yaw: 0.0815, r_hip_roll: 0.1063, r_hip_pitch: 0.2741, r_knee: 0.6806, r_ankle_pitch: 0.3693,
    r_ankle_roll: -0.0526}
- beat: 5.25
  pose: {head_pan: 0.0028, head_tilt: -0.283, l_shoulder_pitch: -0.1203, l_shoulder_roll: 0.2169, l_elbow: 0.2852, r_shoulder_pitch: -0.1467, r_shoulder_roll: -0.1357, r_elbow: 0.2713, l_hip_yaw: 0.0847,
    l_hip_roll: 0.0612, l_hip_pitch: 0.2196, l_knee: 0.7484, l_ankle_pitch: 0.4937, l_ankle_roll: -0.0069, r_hip_yaw: 0.0831, r_hip_roll: 0.1073, r_hip_pitch: 0.2768, r_knee: 0.6791, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.053}
- beat: 5.375
  pose: {head_pan: 0.0041, head_tilt: -0.2951, l_shoulder_pitch: -0.1172, l_shoulder_roll: 0.2237, l_elbow: 0.2925, r_shoulder_pitch: -0.1537, r_shoulder_roll: -0.1363, r_elbow: 0.2935, l_hip_yaw: 0.0862,
    l_hip_roll: 0.0625, l_hip_pitch: 0.2229, l_knee: 0.7489, l_ankle_pitch: 0.493, l_ankle_roll: -0.0075, r_hip_yaw: 0.0846, r_hip_roll: 0.1085, r_hip_pitch: 0.2794, r_knee: 0.6773, r_ankle_pitch: 0.3648,
    r_ankle_roll: -0.0535}
- beat: 5.5
  pose: {head_pan: 0.006, head_tilt: -0.3092, l_shoulder_pitch: -0.1156, l_shoulder_roll: 0.2327, l_elbow: 0.3051, r_shoulder_pitch: -0.1616, r_shoulder_roll: -0.1376, r_elbow: 0.3189, l_hip_yaw: 0.0876,
    l_hip_roll: 0.0639, l_hip_pitch: 0.2274, l_knee: 0.7493, l_ankle_pitch: 0.4918, l_ankle_roll: -0.0082, r_hip_yaw: 0.0862, r_hip_roll: 0.1098, r_hip_pitch: 0.2831, r_knee: 0.6752, r_ankle_pitch: 0.3619,
    r_ankle_roll: -0.0541}
- beat: 5.625
  pose: {head_pan: 0.0083, head_tilt: -0.3252, l_shoulder_pitch: -0.1137, l_shoulder_roll: 0.2429, l_elbow: 0.3233, r_shoulder_pitch: -0.1666, r_shoulder_roll: -0.1388, r_elbow: 0.3389, l_hip_yaw: 0.0884,
    l_hip_roll: 0.065, l_hip_pitch: 0.2347, l_knee: 0.7495, l_ankle_pitch: 0.4894, l_ankle_roll: -0.0087, r_hip_yaw: 0.0872, r_hip_roll: 0.1108, r_hip_pitch: 0.2889, r_knee: 0.672, r_ankle_pitch: 0.3576,
    r_ankle_roll: -0.0546}
- beat: 5.75
  pose: {head_pan: 0.0104, head_tilt: -0.3421, l_shoulder_pitch: -0.1096, l_shoulder_roll: 0.2528, l_elbow: 0.3425, r_shoulder_pitch: -0.1677, r_shoulder_roll: -0.1394, r_elbow: 0.35, l_hip_yaw: 0.0882,
    l_hip_roll: 0.0659, l_hip_pitch: 0.245, l_knee: 0.7495, l_ankle_pitch: 0.4856, l_ankle_roll: -0.0092, r_hip_yaw: 0.0874, r_hip_roll: 0.1117, r_hip_pitch: 0.297, r_knee: 0.6679, r_ankle_pitch: 0.352,
    r_ankle_roll: -0.055}
- beat: 5.875
  pose: {head_pan: 0.0121, head_tilt: -0.3578, l_shoulder_pitch: -0.1033, l_shoulder_roll: 0.2615, l_elbow: 0.3582, r_shoulder_pitch: -0.1676, r_shoulder_roll: -0.14, r_elbow: 0.3553, l_hip_yaw: 0.087,
    l_hip_roll: 0.0664, l_hip_pitch: 0.2575, l_knee: 0.7493, l_ankle_pitch: 0.4809, l_ankle_roll: -0.0095, r_hip_yaw: 0.0865, r_hip_roll: 0.1122, r_hip_pitch: 0.3064, r_knee: 0.6631, r_ankle_pitch: 0.3458,
    r_ankle_roll: -0.0553}
- beat: 6
  pose: {head_pan: 0.0134, head_tilt: -0.3697, l_shoulder_pitch: -0.0959, l_shoulder_roll: 0.2687, l_elbow: 0.3672, r_shoulder_pitch: -0.1702, r_shoulder_roll: -0.1413, r_elbow: 0.3617, l_hip_yaw: 0.0839,
    l_hip_roll: 0.0667, l_hip_pitch: 0.271, l_knee: 0.7489, l_ankle_pitch: 0.4756, l_ankle_roll: -0.0096, r_hip_yaw: 0.0838, r_hip_roll: 0.1125, r_hip_pitch: 0.3163, r_knee: 0.6581, r_ankle_pitch: 0.3395,
    r_ankle_roll: -0.0554}
- beat: 6.125
  pose: {head_pan: 0.0143, head_tilt: -0.3759, l_shoulder_pitch: -0.0899, l_shoulder_roll: 0.2734, l_elbow: 0.3703, r_shoulder_pitch: -0.1781, r_shoulder_roll: -0.1435, r_elbow: 0.3745, l_hip_yaw: 0.0785,
    l_hip_roll: 0.0667, l_hip_pitch: 0.2848, l_knee: 0.7484, l_ankle_pitch: 0.47, l_ankle_roll: -0.0095, r_hip_yaw: 0.0788, r_hip_roll: 0.1126, r_hip_pitch: 0.3256, r_knee: 0.6531, r_ankle_pitch: 0.3339,
    r_ankle_roll: -0.0555}
- beat: 6.25
  pose: {head_pan: 0.0147, head_tilt: -0.3786, l_shoulder_pitch: -0.0879, l_shoulder_roll: 0.276, l_elbow: 0.3737, r_shoulder_pitch: -0.1901, r_shoulder_roll: -0.1459, r_elbow: 0.3899, l_hip_yaw: 0.0711,
    l_hip_roll: 0.0668, l_hip_pitch: 0.2982, l_knee: 0.748, l_ankle_pitch: 0.4646, l_ankle_roll: -0.0094, r_hip_yaw: 0.0718, r_hip_roll: 0.1128, r_hip_pitch: 0.3339, r_knee: 0.6483, r_ankle_pitch: 0.3292,
    r_ankle_roll: -0.0555}
- beat: 6.375
  pose: {head_pan: 0.0146, head_tilt: -0.38, l_shoulder_pitch: -0.0898, l_shoulder_roll: 0.2773, l_elbow: 0.3811, r_shoulder_pitch: -0.2045, r_shoulder_roll: -0.1477, r_elbow: 0.4026, l_hip_yaw: 0.0626,
    l_hip_roll: 0.067, l_hip_pitch: 0.311, l_knee: 0.7475, l_ankle_pitch: 0.4593, l_ankle_roll: -0.0093, r_hip_yaw: 0.0637, r_hip_roll: 0.1132, r_hip_pitch: 0.3414, r_knee: 0.6437, r_ankle_pitch: 0.3252,
    r_ankle_roll: -0.0555}
- beat: 6.5
  pose: {head_pan: 0.0142, head_tilt: -0.3811, l_shoulder_pitch: -0.0935, l_shoulder_roll: 0.2776, l_elbow: 0.3896, r_shoulder_pitch: -0.2203, r_shoulder_roll: -0.1492, r_elbow: 0.4107, l_hip_yaw: 0.0535,
    l_hip_roll: 0.0673, l_hip_pitch: 0.3237, l_knee: 0.747, l_ankle_pitch: 0.4541, l_ankle_roll: -0.0092, r_hip_yaw: 0.0549, r_hip_roll: 0.1137, r_hip_pitch: 0.3486, r_knee: 0.6393, r_ankle_pitch: 0.3216,
    r_ankle_roll: -0.0556}
- beat: 6.625
  pose: {head_pan: 0.0137, head_tilt: -0.3828, l_shoulder_pitch: -0.0983, l_shoulder_roll: 0.2761, l_elbow: 0.3917, r_shoulder_pitch: -0.2361, r_shoulder_roll: -0.1511, r_elbow: 0.413, l_hip_yaw: 0.0447,
    l_hip_roll: 0.068, l_hip_pitch: 0.3353, l_knee: 0.7466, l_ankle_pitch: 0.4494, l_ankle_roll: -0.0092, r_hip_yaw: 0.0465, r_hip_roll: 0.1144, r_hip_pitch: 0.355, r_knee: 0.6351, r_ankle_pitch: 0.3184,
    r_ankle_roll: -0.0557}
- beat: 6.75
  pose: {head_pan: 0.0135, head_tilt: -0.3855, l_shoulder_pitch: -0.1075, l_shoulder_roll: 0.2719, l_elbow: 0.3868, r_shoulder_pitch: -0.2517, r_shoulder_roll: -0.154, r_elbow: 0.4117, l_hip_yaw: 0.0367,
    l_hip_roll: 0.0691, l_hip_pitch: 0.345, l_knee: 0.7465, l_ankle_pitch: 0.4459, l_ankle_roll: -0.0093, r_hip_yaw: 0.0388, r_hip_roll: 0.1156, r_hip_pitch: 0.3598, r_knee: 0.6314, r_ankle_pitch: 0.3161,
    r_ankle_roll: -0.0559}
- beat: 6.875
  pose: {head_pan: 0.0134, head_tilt: -0.3893, l_shoulder_pitch: -0.1244, l_shoulder_roll: 0.2645, l_elbow: 0.3824, r_shoulder_pitch: -0.2666, r_shoulder_roll: -0.1567, r_elbow: 0.4095, l_hip_yaw: 0.0296,
    l_hip_roll: 0.0707, l_hip_pitch: 0.3529, l_knee: 0.747, l_ankle_pitch: 0.4435, l_ankle_roll: -0.0095, r_hip_yaw: 0.0319, r_hip_roll: 0.1172, r_hip_pitch: 0.3631, r_knee: 0.628, r_ankle_pitch: 0.3145,
    r_ankle_roll: -0.0561}
- beat: 7
  pose: {head_pan: 0.0138, head_tilt: -0.3944, l_shoulder_pitch: -0.1473, l_shoulder_roll: 0.255, l_elbow: 0.3831, r_shoulder_pitch: -0.2793, r_shoulder_roll: -0.1587, r_elbow: 0.4056, l_hip_yaw: 0.024,
    l_hip_roll: 0.0726, l_hip_pitch: 0.3593, l_knee: 0.7478, l_ankle_pitch: 0.4421, l_ankle_roll: -0.0098, r_hip_yaw: 0.0265, r_hip_roll: 0.1191, r_hip_pitch: 0.3654, r_knee: 0.625, r_ankle_pitch: 0.3133,
    r_ankle_roll: -0.0564}
- beat: 7.125
  pose: {head_pan: 0.0149, head_tilt: -0.4016, l_shoulder_pitch: -0.1708, l_shoulder_roll: 0.2457, l_elbow: 0.385, r_shoulder_pitch: -0.2885, r_shoulder_roll: -0.161, r_elbow: 0.3975, l_hip_yaw: 0.0218,
    l_hip_roll: 0.0747, l_hip_pitch: 0.3637, l_knee: 0.7489, l_ankle_pitch: 0.4418, l_ankle_roll: -0.0102, r_hip_yaw: 0.0244, r_hip_roll: 0.1212, r_hip_pitch: 0.3671, r_knee: 0.6223, r_ankle_pitch: 0.3121,
    r_ankle_roll: -0.0567}
- beat: 7.25
  pose: {head_pan: 0.0164, head_tilt: -0.4096, l_shoulder_pitch: -0.192, l_shoulder_roll: 0.2381, l_elbow: 0.3817, r_shoulder_pitch: -0.2965, r_shoulder_roll: -0.1639, r_elbow: 0.3878, l_hip_yaw: 0.0227,
    l_hip_roll: 0.0771, l_hip_pitch: 0.3668, l_knee: 0.7504, l_ankle_pitch: 0.4426, l_ankle_roll: -0.0108, r_hip_yaw: 0.0255, r_hip_roll: 0.1235, r_hip_pitch: 0.3684, r_knee: 0.6198, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0573}
- beat: 7.375
  pose: {head_pan: 0.0178, head_tilt: -0.4165, l_shoulder_pitch: -0.2103, l_shoulder_roll: 0.2331, l_elbow: 0.3748, r_shoulder_pitch: -0.3063, r_shoulder_roll: -0.1659, r_elbow: 0.3807, l_hip_yaw: 0.0251,
    l_hip_roll: 0.08, l_hip_pitch: 0.3699, l_knee: 0.7522, l_ankle_pitch: 0.4438, l_ankle_roll: -0.0117, r_hip_yaw: 0.028, r_hip_roll: 0.1262, r_hip_pitch: 0.37, r_knee: 0.6171, r_ankle_pitch: 0.3089, r_ankle_roll: -0.058}
- beat: 7.5
  pose: {head_pan: 0.0191, head_tilt: -0.421, l_shoulder_pitch: -0.2236, l_shoulder_roll: 0.2319, l_elbow: 0.3699, r_shoulder_pitch: -0.3187, r_shoulder_roll: -0.1662, r_elbow: 0.3775, l_hip_yaw: 0.0275,
    l_hip_roll: 0.0833, l_hip_pitch: 0.3738, l_knee: 0.7542, l_ankle_pitch: 0.4447, l_ankle_roll: -0.0128, r_hip_yaw: 0.0305, r_hip_roll: 0.1294, r_hip_pitch: 0.3721, r_knee: 0.614, r_ankle_pitch: 0.3065,
    r_ankle_roll: -0.059}
- beat: 7.625
  pose: {head_pan: 0.0206, head_tilt: -0.4232, l_shoulder_pitch: -0.2307, l_shoulder_roll: 0.2346, l_elbow: 0.3689, r_shoulder_pitch: -0.3311, r_shoulder_roll: -0.1656, r_elbow: 0.3752, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0864, l_hip_pitch: 0.3782, l_knee: 0.756, l_ankle_pitch: 0.4451, l_ankle_roll: -0.014, r_hip_yaw: 0.0323, r_hip_roll: 0.1324, r_hip_pitch: 0.3745, r_knee: 0.6109, r_ankle_pitch: 0.3041,
    r_ankle_roll: -0.06}
- beat: 7.75
  pose: {head_pan: 0.0222, head_tilt: -0.424, l_shoulder_pitch: -0.2356, l_shoulder_roll: 0.2378, l_elbow: 0.3688, r_shoulder_pitch: -0.34, r_shoulder_roll: -0.1657, r_elbow: 0.3697, l_hip_yaw: 0.0303,
    l_hip_roll: 0.0891, l_hip_pitch: 0.3819, l_knee: 0.7575, l_ankle_pitch: 0.4453, l_ankle_roll: -0.015, r_hip_yaw: 0.0335, r_hip_roll: 0.1349, r_hip_pitch: 0.3765, r_knee: 0.6084, r_ankle_pitch: 0.302,
    r_ankle_roll: -0.0609}
- beat: 7.875
  pose: {head_pan: 0.0241, head_tilt: -0.4236, l_shoulder_pitch: -0.24, l_shoulder_roll: 0.2391, l_elbow: 0.3723, r_shoulder_pitch: -0.3434, r_shoulder_roll: -0.1679, r_elbow: 0.3612, l_hip_yaw: 0.0311,
    l_hip_roll: 0.0908, l_hip_pitch: 0.3846, l_knee: 0.7586, l_ankle_pitch: 0.4455, l_ankle_roll: -0.0156, r_hip_yaw: 0.0344, r_hip_roll: 0.1365, r_hip_pitch: 0.3779, r_knee: 0.6066, r_ankle_pitch: 0.3006,
    r_ankle_roll: -0.0614}
- beat: 8
  pose: {head_pan: 0.0265, head_tilt: -0.4225, l_shoulder_pitch: -0.2408, l_shoulder_roll: 0.238, l_elbow: 0.3874, r_shoulder_pitch: -0.3383, r_shoulder_roll: -0.1752, r_elbow: 0.3549, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0912, l_hip_pitch: 0.3863, l_knee: 0.759, l_ankle_pitch: 0.4452, l_ankle_roll: -0.0155, r_hip_yaw: 0.0352, r_hip_roll: 0.1369, r_hip_pitch: 0.3793, r_knee: 0.6058, r_ankle_pitch: 0.2994,
    r_ankle_roll: -0.0613}
- beat: 8.125
  pose: {head_pan: 0.0291, head_tilt: -0.4212, l_shoulder_pitch: -0.2319, l_shoulder_roll: 0.2355, l_elbow: 0.4182, r_shoulder_pitch: -0.3205, r_shoulder_roll: -0.1902, r_elbow: 0.3579, l_hip_yaw: 0.0311,
    l_hip_roll: 0.0897, l_hip_pitch: 0.388, l_knee: 0.7584, l_ankle_pitch: 0.4433, l_ankle_roll: -0.0146, r_hip_yaw: 0.0345, r_hip_roll: 0.1355, r_hip_pitch: 0.381, r_knee: 0.606, r_ankle_pitch: 0.2982,
    r_ankle_roll: -0.0605}
- beat: 8.25
  pose: {head_pan: 0.0308, head_tilt: -0.4208, l_shoulder_pitch: -0.213, l_shoulder_roll: 0.2334, l_elbow: 0.4564, r_shoulder_pitch: -0.2941, r_shoulder_roll: -0.2092, r_elbow: 0.3686, l_hip_yaw: 0.0263,
    l_hip_roll: 0.0871, l_hip_pitch: 0.3907, l_knee: 0.757, l_ankle_pitch: 0.4395, l_ankle_roll: -0.0131, r_hip_yaw: 0.0297, r_hip_roll: 0.133, r_hip_pitch: 0.3831, r_knee: 0.6067, r_ankle_pitch: 0.2973,
    r_ankle_roll: -0.0591}
- beat: 8.375
  pose: {head_pan: 0.031, head_tilt: -0.4215, l_shoulder_pitch: -0.1889, l_shoulder_roll: 0.2331, l_elbow: 0.4955, r_shoulder_pitch: -0.2672, r_shoulder_roll: -0.2266, r_elbow: 0.3787, l_hip_yaw: 0.017,
    l_hip_roll: 0.0845, l_hip_pitch: 0.3943, l_knee: 0.7553, l_ankle_pitch: 0.4347, l_ankle_roll: -0.0117, r_hip_yaw: 0.0205, r_hip_roll: 0.1305, r_hip_pitch: 0.3847, r_knee: 0.6076, r_ankle_pitch: 0.297,
    r_ankle_roll: -0.0578}
- beat: 8.5
  pose: {head_pan: 0.0302, head_tilt: -0.4226, l_shoulder_pitch: -0.1664, l_shoulder_roll: 0.2344, l_elbow: 0.534, r_shoulder_pitch: -0.2433, r_shoulder_roll: -0.2403, r_elbow: 0.3827, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0827, l_hip_pitch: 0.3982, l_knee: 0.754, l_ankle_pitch: 0.4299, l_ankle_roll: -0.0106, r_hip_yaw: 0.0092, r_hip_roll: 0.1288, r_hip_pitch: 0.3854, r_knee: 0.6082, r_ankle_pitch: 0.2972,
    r_ankle_roll: -0.0568}
- beat: 8.625
  pose: {head_pan: 0.0293, head_tilt: -0.423, l_shoulder_pitch: -0.1523, l_shoulder_roll: 0.236, l_elbow: 0.5706, r_shoulder_pitch: -0.2191, r_shoulder_roll: -0.2528, r_elbow: 0.379, l_hip_yaw: -0.0042,
    l_hip_roll: 0.0821, l_hip_pitch: 0.4023, l_knee: 0.7534, l_ankle_pitch: 0.4258, l_ankle_roll: -0.01, r_hip_yaw: -0.0007, r_hip_roll: 0.1282, r_hip_pitch: 0.3862, r_knee: 0.6082, r_ankle_pitch: 0.2971,
    r_ankle_roll: -0.0562}
- beat: 8.75
  pose: {head_pan: 0.0289, head_tilt: -0.4218, l_shoulder_pitch: -0.1466, l_shoulder_roll: 0.2371, l_elbow: 0.6037, r_shoulder_pitch: -0.1915, r_shoulder_roll: -0.2669, r_elbow: 0.3688, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0819, l_hip_pitch: 0.4071, l_knee: 0.753, l_ankle_pitch: 0.4222, l_ankle_roll: -0.0095, r_hip_yaw: -0.0081, r_hip_roll: 0.128, r_hip_pitch: 0.3881, r_knee: 0.6075, r_ankle_pitch: 0.296,
    r_ankle_roll: -0.0558}
- beat: 8.875
  pose: {head_pan: 0.0291, head_tilt: -0.4192, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2379, l_elbow: 0.6337, r_shoulder_pitch: -0.1639, r_shoulder_roll: -0.2801, r_elbow: 0.3563, l_hip_yaw: -0.0175,
    l_hip_roll: 0.0819, l_hip_pitch: 0.4127, l_knee: 0.7524, l_ankle_pitch: 0.4185, l_ankle_roll: -0.0091, r_hip_yaw: -0.0138, r_hip_roll: 0.1279, r_hip_pitch: 0.3912, r_knee: 0.6064, r_ankle_pitch: 0.2943,
    r_ankle_roll: -0.0554}
- beat: 9
  pose: {head_pan: 0.0296, head_tilt: -0.4159, l_shoulder_pitch: -0.1455, l_shoulder_roll: 0.2386, l_elbow: 0.66, r_shoulder_pitch: -0.1422, r_shoulder_roll: -0.2879, r_elbow: 0.3465, l_hip_yaw: -0.0222,
    l_hip_roll: 0.0821, l_hip_pitch: 0.4185, l_knee: 0.7518, l_ankle_pitch: 0.415, l_ankle_roll: -0.009, r_hip_yaw: -0.0184, r_hip_roll: 0.1281, r_hip_pitch: 0.3949, r_knee: 0.6049, r_ankle_pitch: 0.2923,
    r_ankle_roll: -0.0552}
- beat: 9.125
  pose: {head_pan: 0.0302, head_tilt: -0.4129, l_shoulder_pitch: -0.1453, l_shoulder_roll: 0.2393, l_elbow: 0.6787, r_shoulder_pitch: -0.128, r_shoulder_roll: -0.2886, r_elbow: 0.3408, l_hip_yaw: -0.0253,
    l_hip_roll: 0.083, l_hip_pitch: 0.424, l_knee: 0.7516, l_ankle_pitch: 0.4123, l_ankle_roll: -0.0093, r_hip_yaw: -0.0213, r_hip_roll: 0.129, r_hip_pitch: 0.3984, r_knee: 0.6032, r_ankle_pitch: 0.2901,
    r_ankle_roll: -0.0554}
- beat: 9.25
  pose: {head_pan: 0.0305, head_tilt: -0.4109, l_shoulder_pitch: -0.1453, l_shoulder_roll: 0.2395, l_elbow: 0.6856, r_shoulder_pitch: -0.1179, r_shoulder_roll: -0.2859, r_elbow: 0.3358, l_hip_yaw: -0.0271,
    l_hip_roll: 0.0845, l_hip_pitch: 0.4285, l_knee: 0.7519, l_ankle_pitch: 0.4107, l_ankle_roll: -0.0098, r_hip_yaw: -0.023, r_hip_roll: 0.1303, r_hip_pitch: 0.401, r_knee: 0.6015, r_ankle_pitch: 0.2881,
    r_ankle_roll: -0.0559}
- beat: 9.375
  pose: {head_pan: 0.0306, head_tilt: -0.4099, l_shoulder_pitch: -0.1459, l_shoulder_roll: 0.2393, l_elbow: 0.6779, r_shoulder_pitch: -0.1114, r_shoulder_roll: -0.283, r_elbow: 0.3308, l_hip_yaw: -0.0286,
    l_hip_roll: 0.0859, l_hip_pitch: 0.4314, l_knee: 0.7525, l_ankle_pitch: 0.4098, l_ankle_roll: -0.0103, r_hip_yaw: -0.0245, r_hip_roll: 0.1317, r_hip_pitch: 0.4024, r_knee: 0.6001, r_ankle_pitch: 0.287,
    r_ankle_roll: -0.0563}
- beat: 9.5
  pose: {head_pan: 0.0304, head_tilt: -0.41, l_shoulder_pitch: -0.1466, l_shoulder_roll: 0.2395, l_elbow: 0.6534, r_shoulder_pitch: -0.11, r_shoulder_roll: -0.2802, r_elbow: 0.3279, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0873, l_hip_pitch: 0.4328, l_knee: 0.7532, l_ankle_pitch: 0.4098, l_ankle_roll: -0.0109, r_hip_yaw: -0.0263, r_hip_roll: 0.133, r_hip_pitch: 0.4023, r_knee: 0.5993, r_ankle_pitch: 0.2869,
    r_ankle_roll: -0.0568}
- beat: 9.625
  pose: {head_pan: 0.03, head_tilt: -0.4112, l_shoulder_pitch: -0.148, l_shoulder_roll: 0.2405, l_elbow: 0.6106, r_shoulder_pitch: -0.1151, r_shoulder_roll: -0.2769, r_elbow: 0.329, l_hip_yaw: -0.0327,
    l_hip_roll: 0.0889, l_hip_pitch: 0.4325, l_knee: 0.7543, l_ankle_pitch: 0.4107, l_ankle_roll: -0.0115, r_hip_yaw: -0.0286, r_hip_roll: 0.1345, r_hip_pitch: 0.4004, r_knee: 0.5989, r_ankle_pitch: 0.2879,
    r_ankle_roll: -0.0573}
- beat: 9.75
  pose: {head_pan: 0.0293, head_tilt: -0.413, l_shoulder_pitch: -0.153, l_shoulder_roll: 0.2419, l_elbow: 0.5548, r_shoulder_pitch: -0.1251, r_shoulder_roll: -0.2735, r_elbow: 0.3324, l_hip_yaw: -0.0353,
    l_hip_roll: 0.0906, l_hip_pitch: 0.4307, l_knee: 0.7556, l_ankle_pitch: 0.4125, l_ankle_roll: -0.0122, r_hip_yaw: -0.0312, r_hip_roll: 0.1362, r_hip_pitch: 0.397, r_knee: 0.5989, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.0579}
- beat: 9.875
  pose: {head_pan: 0.0286, head_tilt: -0.4149, l_shoulder_pitch: -0.1635, l_shoulder_roll: 0.243, l_elbow: 0.498, r_shoulder_pitch: -0.1368, r_shoulder_roll: -0.2704, r_elbow: 0.3359, l_hip_yaw: -0.0378,
    l_hip_roll: 0.0919, l_hip_pitch: 0.428, l_knee: 0.7567, l_ankle_pitch: 0.4147, l_ankle_roll: -0.0127, r_hip_yaw: -0.0338, r_hip_roll: 0.1374, r_hip_pitch: 0.3931, r_knee: 0.5993, r_ankle_pitch: 0.2925,
    r_ankle_roll: -0.0583}
- beat: 10
  pose: {head_pan: 0.0281, head_tilt: -0.4164, l_shoulder_pitch: -0.1777, l_shoulder_roll: 0.2437, l_elbow: 0.4548, r_shoulder_pitch: -0.1472, r_shoulder_roll: -0.2684, r_elbow: 0.3391, l_hip_yaw: -0.0392,
    l_hip_roll: 0.0926, l_hip_pitch: 0.4251, l_knee: 0.7575, l_ankle_pitch: 0.4168, l_ankle_roll: -0.0129, r_hip_yaw: -0.0353, r_hip_roll: 0.1381, r_hip_pitch: 0.3897, r_knee: 0.5998, r_ankle_pitch: 0.2949,
    r_ankle_roll: -0.0586}
- beat: 10.125
  pose: {head_pan: 0.0277, head_tilt: -0.417, l_shoulder_pitch: -0.1907, l_shoulder_roll: 0.2437, l_elbow: 0.4352, r_shoulder_pitch: -0.1541, r_shoulder_roll: -0.2676, r_elbow: 0.3423, l_hip_yaw: -0.0386,
    l_hip_roll: 0.0928, l_hip_pitch: 0.423, l_knee: 0.7579, l_ankle_pitch: 0.4184, l_ankle_roll: -0.013, r_hip_yaw: -0.0347, r_hip_roll: 0.1383, r_hip_pitch: 0.3878, r_knee: 0.6001, r_ankle_pitch: 0.2962,
    r_ankle_roll: -0.0587}
- beat: 10.25
  pose: {head_pan: 0.0275, head_tilt: -0.4171, l_shoulder_pitch: -0.1995, l_shoulder_roll: 0.2433, l_elbow: 0.4328, r_shoulder_pitch: -0.1581, r_shoulder_roll: -0.2674, r_elbow: 0.3455, l_hip_yaw: -0.0364,
    l_hip_roll: 0.0927, l_hip_pitch: 0.4216, l_knee: 0.7581, l_ankle_pitch: 0.4195, l_ankle_roll: -0.013, r_hip_yaw: -0.0325, r_hip_roll: 0.1382, r_hip_pitch: 0.3873, r_knee: 0.6003, r_ankle_pitch: 0.2965,
    r_ankle_roll: -0.0587}
- beat: 10.375
  pose: {head_pan: 0.0273, head_tilt: -0.417, l_shoulder_pitch: -0.2044, l_shoulder_roll: 0.2431, l_elbow: 0.4372, r_shoulder_pitch: -0.1609, r_shoulder_roll: -0.2676, r_elbow: 0.3488, l_hip_yaw: -0.0335,
    l_hip_roll: 0.0924, l_hip_pitch: 0.4207, l_knee: 0.7581, l_ankle_pitch: 0.4202, l_ankle_roll: -0.0129, r_hip_yaw: -0.0297, r_hip_roll: 0.138, r_hip_pitch: 0.3875, r_knee: 0.6004, r_ankle_pitch: 0.2962,
    r_ankle_roll: -0.0586}
- beat: 10.5
  pose: {head_pan: 0.0272, head_tilt: -0.4171, l_shoulder_pitch: -0.2065, l_shoulder_roll: 0.2433, l_elbow: 0.4418, r_shoulder_pitch: -0.1635, r_shoulder_roll: -0.2683, r_elbow: 0.3522, l_hip_yaw: -0.0305,
    l_hip_roll: 0.0921, l_hip_pitch: 0.4201, l_knee: 0.758, l_ankle_pitch: 0.4208, l_ankle_roll: -0.0128, r_hip_yaw: -0.0267, r_hip_roll: 0.1377, r_hip_pitch: 0.388, r_knee: 0.6004, r_ankle_pitch: 0.2958,
    r_ankle_roll: -0.0586}
- beat: 10.625
  pose: {head_pan: 0.027, head_tilt: -0.4172, l_shoulder_pitch: -0.2068, l_shoulder_roll: 0.2438, l_elbow: 0.4449, r_shoulder_pitch: -0.1661, r_shoulder_roll: -0.2695, r_elbow: 0.3547, l_hip_yaw: -0.0273,
    l_hip_roll: 0.0916, l_hip_pitch: 0.4195, l_knee: 0.7578, l_ankle_pitch: 0.4213, l_ankle_roll: -0.0127, r_hip_yaw: -0.0235, r_hip_roll: 0.1372, r_hip_pitch: 0.3886, r_knee: 0.6005, r_ankle_pitch: 0.2953,
    r_ankle_roll: -0.0585}
- beat: 10.75
  pose: {head_pan: 0.0269, head_tilt: -0.4173, l_shoulder_pitch: -0.2059, l_shoulder_roll: 0.2448, l_elbow: 0.4542, r_shoulder_pitch: -0.1674, r_shoulder_roll: -0.2706, r_elbow: 0.3541, l_hip_yaw: -0.0239,
    l_hip_roll: 0.0909, l_hip_pitch: 0.4189, l_knee: 0.7574, l_ankle_pitch: 0.4216, l_ankle_roll: -0.0125, r_hip_yaw: -0.0201, r_hip_roll: 0.1366, r_hip_pitch: 0.3896, r_knee: 0.6007, r_ankle_pitch: 0.2946,
    r_ankle_roll: -0.0583}
- beat: 10.875
  pose: {head_pan: 0.0269, head_tilt: -0.4172, l_shoulder_pitch: -0.2038, l_shoulder_roll: 0.2465, l_elbow: 0.4802, r_shoulder_pitch: -0.1668, r_shoulder_roll: -0.2709, r_elbow: 0.3505, l_hip_yaw: -0.0204,
    l_hip_roll: 0.0902, l_hip_pitch: 0.4188, l_knee: 0.7571, l_ankle_pitch: 0.4216, l_ankle_roll: -0.0123, r_hip_yaw: -0.0165, r_hip_roll: 0.136, r_hip_pitch: 0.3908, r_knee: 0.6007, r_ankle_pitch: 0.2936,
    r_ankle_roll: -0.0582}
- beat: 11
  pose: {head_pan: 0.027, head_tilt: -0.4169, l_shoulder_pitch: -0.2014, l_shoulder_roll: 0.2489, l_elbow: 0.5247, r_shoulder_pitch: -0.1644, r_shoulder_roll: -0.2705, r_elbow: 0.3458, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0899, l_hip_pitch: 0.4194, l_knee: 0.7569, l_ankle_pitch: 0.4214, l_ankle_roll: -0.0123, r_hip_yaw: -0.0128, r_hip_roll: 0.1356, r_hip_pitch: 0.3927, r_knee: 0.6004, r_ankle_pitch: 0.292,
    r_ankle_roll: -0.0582}
- beat: 11.125
  pose: {head_pan: 0.0274, head_tilt: -0.4163, l_shoulder_pitch: -0.1996, l_shoulder_roll: 0.2514, l_elbow: 0.5773, r_shoulder_pitch: -0.1613, r_shoulder_roll: -0.2699, r_elbow: 0.3429, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0896, l_hip_pitch: 0.4207, l_knee: 0.7568, l_ankle_pitch: 0.4209, l_ankle_roll: -0.0123, r_hip_yaw: -0.009, r_hip_roll: 0.1354, r_hip_pitch: 0.3951, r_knee: 0.5998, r_ankle_pitch: 0.29,
    r_ankle_roll: -0.0582}
- beat: 11.25
  pose: {head_pan: 0.0279, head_tilt: -0.4158, l_shoulder_pitch: -0.1989, l_shoulder_roll: 0.2532, l_elbow: 0.6244, r_shoulder_pitch: -0.1592, r_shoulder_roll: -0.2695, r_elbow: 0.3425, l_hip_yaw: -0.0096,
    l_hip_roll: 0.0892, l_hip_pitch: 0.4223, l_knee: 0.7564, l_ankle_pitch: 0.4201, l_ankle_roll: -0.0122, r_hip_yaw: -0.0056, r_hip_roll: 0.135, r_hip_pitch: 0.3978, r_knee: 0.5993, r_ankle_pitch: 0.2881,
    r_ankle_roll: -0.0581}
- beat: 11.375
  pose: {head_pan: 0.0283, head_tilt: -0.4155, l_shoulder_pitch: -0.1986, l_shoulder_roll: 0.2545, l_elbow: 0.6628, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.2687, r_elbow: 0.3433, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0884, l_hip_pitch: 0.4236, l_knee: 0.7557, l_ankle_pitch: 0.4193, l_ankle_roll: -0.0119, r_hip_yaw: -0.0031, r_hip_roll: 0.1342, r_hip_pitch: 0.4001, r_knee: 0.5991, r_ankle_pitch: 0.2866,
    r_ankle_roll: -0.058}
- beat: 11.5
  pose: {head_pan: 0.0284, head_tilt: -0.4157, l_shoulder_pitch: -0.1976, l_shoulder_roll: 0.2557, l_elbow: 0.6923, r_shoulder_pitch: -0.1601, r_shoulder_roll: -0.2672, r_elbow: 0.3441, l_hip_yaw: -0.0055,
    l_hip_roll: 0.0877, l_hip_pitch: 0.4241, l_knee: 0.7551, l_ankle_pitch: 0.4187, l_ankle_roll: -0.0118, r_hip_yaw: -0.0015, r_hip_roll: 0.1336, r_hip_pitch: 0.4015, r_knee: 0.5991, r_ankle_pitch: 0.2858,
    r_ankle_roll: -0.0578}
- beat: 11.625
  pose: {head_pan: 0.028, head_tilt: -0.4163, l_shoulder_pitch: -0.1956, l_shoulder_roll: 0.2565, l_elbow: 0.7102, r_shoulder_pitch: -0.1617, r_shoulder_roll: -0.265, r_elbow: 0.3449, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0877, l_hip_pitch: 0.4239, l_knee: 0.7552, l_ankle_pitch: 0.4189, l_ankle_roll: -0.0118, r_hip_yaw: 0.0002, r_hip_roll: 0.1336, r_hip_pitch: 0.4019, r_knee: 0.599, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0579}
- beat: 11.75
  pose: {head_pan: 0.0274, head_tilt: -0.4173, l_shoulder_pitch: -0.1935, l_shoulder_roll: 0.2565, l_elbow: 0.7177, r_shoulder_pitch: -0.1633, r_shoulder_roll: -0.2629, r_elbow: 0.3481, l_hip_yaw: -0.0009,
    l_hip_roll: 0.0883, l_hip_pitch: 0.4234, l_knee: 0.756, l_ankle_pitch: 0.4199, l_ankle_roll: -0.0121, r_hip_yaw: 0.0032, r_hip_roll: 0.1342, r_hip_pitch: 0.4018, r_knee: 0.5987, r_ankle_pitch: 0.2847,
    r_ankle_roll: -0.0582}
- beat: 11.875
  pose: {head_pan: 0.0265, head_tilt: -0.4183, l_shoulder_pitch: -0.192, l_shoulder_roll: 0.2558, l_elbow: 0.7177, r_shoulder_pitch: -0.1664, r_shoulder_roll: -0.2607, r_elbow: 0.3552, l_hip_yaw: 0.0034,
    l_hip_roll: 0.0895, l_hip_pitch: 0.4227, l_knee: 0.7573, l_ankle_pitch: 0.4215, l_ankle_roll: -0.0126, r_hip_yaw: 0.0074, r_hip_roll: 0.1353, r_hip_pitch: 0.4016, r_knee: 0.598, r_ankle_pitch: 0.2838,
    r_ankle_roll: -0.0586}
- beat: 12
  pose: {head_pan: 0.0252, head_tilt: -0.4191, l_shoulder_pitch: -0.1911, l_shoulder_roll: 0.2549, l_elbow: 0.7101, r_shoulder_pitch: -0.1722, r_shoulder_roll: -0.2579, r_elbow: 0.3653, l_hip_yaw: 0.0081,
    l_hip_roll: 0.0912, l_hip_pitch: 0.4219, l_knee: 0.759, l_ankle_pitch: 0.4236, l_ankle_roll: -0.0132, r_hip_yaw: 0.0121, r_hip_roll: 0.1369, r_hip_pitch: 0.4012, r_knee: 0.5971, r_ankle_pitch: 0.2829,
    r_ankle_roll: -0.0592}
- beat: 12.125
  pose: {head_pan: 0.023, head_tilt: -0.4197, l_shoulder_pitch: -0.1893, l_shoulder_roll: 0.2554, l_elbow: 0.6895, r_shoulder_pitch: -0.1815, r_shoulder_roll: -0.2539, r_elbow: 0.3757, l_hip_yaw: 0.0123,
    l_hip_roll: 0.0932, l_hip_pitch: 0.4206, l_knee: 0.761, l_ankle_pitch: 0.4261, l_ankle_roll: -0.0141, r_hip_yaw: 0.0163, r_hip_roll: 0.1389, r_hip_pitch: 0.3999, r_knee: 0.5963, r_ankle_pitch: 0.2824,
    r_ankle_roll: -0.0599}
- beat: 12.25
  pose: {head_pan: 0.0199, head_tilt: -0.4199, l_shoulder_pitch: -0.1854, l_shoulder_roll: 0.258, l_elbow: 0.6543, r_shoulder_pitch: -0.1945, r_shoulder_roll: -0.2484, r_elbow: 0.3854, l_hip_yaw: 0.0162,
    l_hip_roll: 0.0955, l_hip_pitch: 0.4185, l_knee: 0.7631, l_ankle_pitch: 0.429, l_ankle_roll: -0.0151, r_hip_yaw: 0.0201, r_hip_roll: 0.1411, r_hip_pitch: 0.3979, r_knee: 0.5957, r_ankle_pitch: 0.2826,
    r_ankle_roll: -0.0609}
- beat: 12.375
  pose: {head_pan: 0.016, head_tilt: -0.4203, l_shoulder_pitch: -0.1812, l_shoulder_roll: 0.2626, l_elbow: 0.6085, r_shoulder_pitch: -0.209, r_shoulder_roll: -0.2419, r_elbow: 0.3924, l_hip_yaw: 0.0202,
    l_hip_roll: 0.0975, l_hip_pitch: 0.4147, l_knee: 0.765, l_ankle_pitch: 0.4324, l_ankle_roll: -0.0161, r_hip_yaw: 0.024, r_hip_roll: 0.143, r_hip_pitch: 0.3948, r_knee: 0.5957, r_ankle_pitch: 0.2836,
    r_ankle_roll: -0.0618}
- beat: 12.5
  pose: {head_pan: 0.0118, head_tilt: -0.4215, l_shoulder_pitch: -0.1795, l_shoulder_roll: 0.2679, l_elbow: 0.5556, r_shoulder_pitch: -0.2206, r_shoulder_roll: -0.2361, r_elbow: 0.3917, l_hip_yaw: 0.025,
    l_hip_roll: 0.0985, l_hip_pitch: 0.4088, l_knee: 0.7662, l_ankle_pitch: 0.4363, l_ankle_roll: -0.0168, r_hip_yaw: 0.0286, r_hip_roll: 0.144, r_hip_pitch: 0.3906, r_knee: 0.5969, r_ankle_pitch: 0.2856,
    r_ankle_roll: -0.0624}
- beat: 12.625
  pose: {head_pan: 0.0074, head_tilt: -0.4231, l_shoulder_pitch: -0.1807, l_shoulder_roll: 0.2727, l_elbow: 0.4962, r_shoulder_pitch: -0.2275, r_shoulder_roll: -0.2315, r_elbow: 0.3816, l_hip_yaw: 0.0303,
    l_hip_roll: 0.0978, l_hip_pitch: 0.4013, l_knee: 0.7662, l_ankle_pitch: 0.44, l_ankle_roll: -0.0169, r_hip_yaw: 0.0338, r_hip_roll: 0.1433, r_hip_pitch: 0.3865, r_knee: 0.5992, r_ankle_pitch: 0.2884,
    r_ankle_roll: -0.0625}
- beat: 12.75
  pose: {head_pan: 0.0026, head_tilt: -0.4233, l_shoulder_pitch: -0.1809, l_shoulder_roll: 0.2766, l_elbow: 0.4343, r_shoulder_pitch: -0.2346, r_shoulder_roll: -0.2264, r_elbow: 0.3693, l_hip_yaw: 0.0348,
    l_hip_roll: 0.0956, l_hip_pitch: 0.3945, l_knee: 0.7646, l_ankle_pitch: 0.4424, l_ankle_roll: -0.0165, r_hip_yaw: 0.0381, r_hip_roll: 0.1411, r_hip_pitch: 0.3836, r_knee: 0.602, r_ankle_pitch: 0.2911,
    r_ankle_roll: -0.0621}
- beat: 12.875
  pose: {head_pan: -0.0029, head_tilt: -0.4218, l_shoulder_pitch: -0.179, l_shoulder_roll: 0.2801, l_elbow: 0.3795, r_shoulder_pitch: -0.2456, r_shoulder_roll: -0.2189, r_elbow: 0.3589, l_hip_yaw: 0.0376,
    l_hip_roll: 0.0921, l_hip_pitch: 0.3891, l_knee: 0.7616, l_ankle_pitch: 0.4432, l_ankle_roll: -0.0157, r_hip_yaw: 0.0409, r_hip_roll: 0.1377, r_hip_pitch: 0.3824, r_knee: 0.605, r_ankle_pitch: 0.2937,
    r_ankle_roll: -0.0614}
- beat: 13
  pose: {head_pan: -0.0086, head_tilt: -0.4197, l_shoulder_pitch: -0.1772, l_shoulder_roll: 0.2831, l_elbow: 0.3421, r_shoulder_pitch: -0.2599, r_shoulder_roll: -0.2097, r_elbow: 0.3502, l_hip_yaw: 0.0398,
    l_hip_roll: 0.087, l_hip_pitch: 0.3838, l_knee: 0.7572, l_ankle_pitch: 0.4429, l_ankle_roll: -0.0143, r_hip_yaw: 0.043, r_hip_roll: 0.1328, r_hip_pitch: 0.382, r_knee: 0.6088, r_ankle_pitch: 0.2966,
    r_ankle_roll: -0.0602}
- beat: 13.125
  pose: {head_pan: -0.0133, head_tilt: -0.4177, l_shoulder_pitch: -0.1778, l_shoulder_roll: 0.2849, l_elbow: 0.3286, r_shoulder_pitch: -0.2739, r_shoulder_roll: -0.2019, r_elbow: 0.3432, l_hip_yaw: 0.0436,
    l_hip_roll: 0.0796, l_hip_pitch: 0.3769, l_knee: 0.7512, l_ankle_pitch: 0.4421, l_ankle_roll: -0.0122, r_hip_yaw: 0.0467, r_hip_roll: 0.1255, r_hip_pitch: 0.3823, r_knee: 0.6141, r_ankle_pitch: 0.2999,
    r_ankle_roll: -0.0582}
- beat: 13.25
  pose: {head_pan: -0.0163, head_tilt: -0.4156, l_shoulder_pitch: -0.1789, l_shoulder_roll: 0.286, l_elbow: 0.3346, r_shoulder_pitch: -0.2825, r_shoulder_roll: -0.1985, r_elbow: 0.337, l_hip_yaw: 0.0499,
    l_hip_roll: 0.0693, l_hip_pitch: 0.3683, l_knee: 0.7431, l_ankle_pitch: 0.4405, l_ankle_roll: -0.009, r_hip_yaw: 0.0529, r_hip_roll: 0.1155, r_hip_pitch: 0.3838, r_knee: 0.6213, r_ankle_pitch: 0.3035,
    r_ankle_roll: -0.0552}
- beat: 13.375
  pose: {head_pan: -0.0178, head_tilt: -0.4127, l_shoulder_pitch: -0.177, l_shoulder_roll: 0.2872, l_elbow: 0.354, r_shoulder_pitch: -0.2819, r_shoulder_roll: -0.1997, r_elbow: 0.3274, l_hip_yaw: 0.0581,
    l_hip_roll: 0.0563, l_hip_pitch: 0.3592, l_knee: 0.7332, l_ankle_pitch: 0.4378, l_ankle_roll: -0.0049, r_hip_yaw: 0.0611, r_hip_roll: 0.1026, r_hip_pitch: 0.3871, r_knee: 0.6301, r_ankle_pitch: 0.3069,
    r_ankle_roll: -0.0513}
- beat: 13.5
  pose: {head_pan: -0.0185, head_tilt: -0.4085, l_shoulder_pitch: -0.171, l_shoulder_roll: 0.2887, l_elbow: 0.3808, r_shoulder_pitch: -0.2714, r_shoulder_roll: -0.2035, r_elbow: 0.3122, l_hip_yaw: 0.0672,
    l_hip_roll: 0.0414, l_hip_pitch: 0.3508, l_knee: 0.722, l_ankle_pitch: 0.4337, l_ankle_roll: -0.0001, r_hip_yaw: 0.0701, r_hip_roll: 0.0879, r_hip_pitch: 0.3926, r_knee: 0.6396, r_ankle_pitch: 0.3098,
    r_ankle_roll: -0.0467}
- beat: 13.625
  pose: {head_pan: -0.0193, head_tilt: -0.4017, l_shoulder_pitch: -0.1616, l_shoulder_roll: 0.2893, l_elbow: 0.4098, r_shoulder_pitch: -0.2555, r_shoulder_roll: -0.2072, r_elbow: 0.295, l_hip_yaw: 0.0757,
    l_hip_roll: 0.0267, l_hip_pitch: 0.3445, l_knee: 0.7109, l_ankle_pitch: 0.4289, l_ankle_roll: 0.0046, r_hip_yaw: 0.0786, r_hip_roll: 0.0732, r_hip_pitch: 0.3996, r_knee: 0.6488, r_ankle_pitch: 0.3118,
    r_ankle_roll: -0.042}
- beat: 13.75
  pose: {head_pan: -0.021, head_tilt: -0.3936, l_shoulder_pitch: -0.1505, l_shoulder_roll: 0.2882, l_elbow: 0.44, r_shoulder_pitch: -0.2416, r_shoulder_roll: -0.2097, r_elbow: 0.2812, l_hip_yaw: 0.0821,
    l_hip_roll: 0.0131, l_hip_pitch: 0.3394, l_knee: 0.701, l_ankle_pitch: 0.4241, l_ankle_roll: 0.009, r_hip_yaw: 0.085, r_hip_roll: 0.0596, r_hip_pitch: 0.4061, r_knee: 0.6573, r_ankle_pitch: 0.3139,
    r_ankle_roll: -0.0376}
- beat: 13.875
  pose: {head_pan: -0.0237, head_tilt: -0.3862, l_shoulder_pitch: -0.1393, l_shoulder_roll: 0.2864, l_elbow: 0.4736, r_shoulder_pitch: -0.2337, r_shoulder_roll: -0.2118, r_elbow: 0.2726, l_hip_yaw: 0.086,
    l_hip_roll: 0.0, l_hip_pitch: 0.3333, l_knee: 0.6917, l_ankle_pitch: 0.4199, l_ankle_roll: 0.0133, r_hip_yaw: 0.0889, r_hip_roll: 0.0465, r_hip_pitch: 0.4108, r_knee: 0.6665, r_ankle_pitch: 0.3173,
    r_ankle_roll: -0.0333}
- beat: 14
  pose: {head_pan: -0.027, head_tilt: -0.3811, l_shoulder_pitch: -0.129, l_shoulder_roll: 0.2848, l_elbow: 0.5115, r_shoulder_pitch: -0.2318, r_shoulder_roll: -0.2144, r_elbow: 0.2715, l_hip_yaw: 0.0881,
    l_hip_roll: -0.0137, l_hip_pitch: 0.3251, l_knee: 0.6825, l_ankle_pitch: 0.4162, l_ankle_roll: 0.0178, r_hip_yaw: 0.0909, r_hip_roll: 0.0329, r_hip_pitch: 0.4135, r_knee: 0.6774, r_ankle_pitch: 0.3227,
    r_ankle_roll: -0.0288}
- beat: 14.125
  pose: {head_pan: -0.0302, head_tilt: -0.3777, l_shoulder_pitch: -0.1192, l_shoulder_roll: 0.2837, l_elbow: 0.5504, r_shoulder_pitch: -0.2334, r_shoulder_roll: -0.2173, r_elbow: 0.2792, l_hip_yaw: 0.0899,
    l_hip_roll: -0.0283, l_hip_pitch: 0.3159, l_knee: 0.6729, l_ankle_pitch: 0.4125, l_ankle_roll: 0.0226, r_hip_yaw: 0.0924, r_hip_roll: 0.0182, r_hip_pitch: 0.416, r_knee: 0.6895, r_ankle_pitch: 0.3291,
    r_ankle_roll: -0.024}
- beat: 14.25
  pose: {head_pan: -0.0331, head_tilt: -0.3749, l_shoulder_pitch: -0.1094, l_shoulder_roll: 0.2824, l_elbow: 0.583, r_shoulder_pitch: -0.2354, r_shoulder_roll: -0.2194, r_elbow: 0.2907, l_hip_yaw: 0.0913,
    l_hip_roll: -0.0428, l_hip_pitch: 0.3072, l_knee: 0.6637, l_ankle_pitch: 0.4089, l_ankle_roll: 0.0273, r_hip_yaw: 0.0937, r_hip_roll: 0.0036, r_hip_pitch: 0.4186, r_knee: 0.7018, r_ankle_pitch: 0.3356,
    r_ankle_roll: -0.0192}
- beat: 14.375
  pose: {head_pan: -0.0355, head_tilt: -0.3725, l_shoulder_pitch: -0.0998, l_shoulder_roll: 0.2804, l_elbow: 0.6048, r_shoulder_pitch: -0.2378, r_shoulder_roll: -0.2195, r_elbow: 0.301, l_hip_yaw: 0.0916,
    l_hip_roll: -0.056, l_hip_pitch: 0.2985, l_knee: 0.6556, l_ankle_pitch: 0.4061, l_ankle_roll: 0.0316, r_hip_yaw: 0.0939, r_hip_roll: -0.0097, r_hip_pitch: 0.42, r_knee: 0.7136, r_ankle_pitch: 0.3425,
    r_ankle_roll: -0.0148}
- beat: 14.5
  pose: {head_pan: -0.0375, head_tilt: -0.3706, l_shoulder_pitch: -0.091, l_shoulder_roll: 0.2771, l_elbow: 0.6149, r_shoulder_pitch: -0.2412, r_shoulder_roll: -0.2172, r_elbow: 0.31, l_hip_yaw: 0.0907,
    l_hip_roll: -0.0671, l_hip_pitch: 0.2892, l_knee: 0.6493, l_ankle_pitch: 0.4045, l_ankle_roll: 0.0352, r_hip_yaw: 0.0927, r_hip_roll: -0.0209, r_hip_pitch: 0.4191, r_knee: 0.7247, r_ankle_pitch: 0.3499,
    r_ankle_roll: -0.0111}
- beat: 14.625
  pose: {head_pan: -0.0395, head_tilt: -0.3685, l_shoulder_pitch: -0.0838, l_shoulder_roll: 0.272, l_elbow: 0.6156, r_shoulder_pitch: -0.2442, r_shoulder_roll: -0.2121, r_elbow: 0.3194, l_hip_yaw: 0.0892,
    l_hip_roll: -0.076, l_hip_pitch: 0.2805, l_knee: 0.6447, l_ankle_pitch: 0.4038, l_ankle_roll: 0.038, r_hip_yaw: 0.091, r_hip_roll: -0.0298, r_hip_pitch: 0.4169, r_knee: 0.7343, r_ankle_pitch: 0.3569,
    r_ankle_roll: -0.0082}
- beat: 14.75
  pose: {head_pan: -0.0412, head_tilt: -0.3658, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.2654, l_elbow: 0.6115, r_shoulder_pitch: -0.2439, r_shoulder_roll: -0.2055, r_elbow: 0.3257, l_hip_yaw: 0.0878,
    l_hip_roll: -0.0833, l_hip_pitch: 0.2736, l_knee: 0.6409, l_ankle_pitch: 0.4032, l_ankle_roll: 0.0404, r_hip_yaw: 0.0894, r_hip_roll: -0.0372, r_hip_pitch: 0.4152, r_knee: 0.7422, r_ankle_pitch: 0.3627,
    r_ankle_roll: -0.0058}
- beat: 14.875
  pose: {head_pan: -0.0424, head_tilt: -0.3637, l_shoulder_pitch: -0.0739, l_shoulder_roll: 0.2582, l_elbow: 0.604, r_shoulder_pitch: -0.239, r_shoulder_roll: -0.1989, r_elbow: 0.3251, l_hip_yaw: 0.0873,
    l_hip_roll: -0.0896, l_hip_pitch: 0.2679, l_knee: 0.6378, l_ankle_pitch: 0.4027, l_ankle_roll: 0.0424, r_hip_yaw: 0.0888, r_hip_roll: -0.0435, r_hip_pitch: 0.4142, r_knee: 0.7488, r_ankle_pitch: 0.3673,
    r_ankle_roll: -0.0037}
- beat: 15
  pose: {head_pan: -0.0425, head_tilt: -0.3635, l_shoulder_pitch: -0.0723, l_shoulder_roll: 0.2514, l_elbow: 0.5924, r_shoulder_pitch: -0.2298, r_shoulder_roll: -0.1931, r_elbow: 0.3198, l_hip_yaw: 0.0888,
    l_hip_roll: -0.0943, l_hip_pitch: 0.2627, l_knee: 0.6356, l_ankle_pitch: 0.4029, l_ankle_roll: 0.0439, r_hip_yaw: 0.0902, r_hip_roll: -0.0484, r_hip_pitch: 0.4133, r_knee: 0.7542, r_ankle_pitch: 0.3709,
    r_ankle_roll: -0.0021}
- beat: 15.125
  pose: {head_pan: -0.0415, head_tilt: -0.3657, l_shoulder_pitch: -0.0762, l_shoulder_roll: 0.2451, l_elbow: 0.574, r_shoulder_pitch: -0.2207, r_shoulder_roll: -0.1882, r_elbow: 0.3157, l_hip_yaw: 0.0925,
    l_hip_roll: -0.097, l_hip_pitch: 0.2571, l_knee: 0.6345, l_ankle_pitch: 0.4044, l_ankle_roll: 0.0446, r_hip_yaw: 0.0937, r_hip_roll: -0.0513, r_hip_pitch: 0.4115, r_knee: 0.7582, r_ankle_pitch: 0.3737,
    r_ankle_roll: -0.0012}
- beat: 15.25
  pose: {head_pan: -0.0403, head_tilt: -0.3691, l_shoulder_pitch: -0.087, l_shoulder_roll: 0.2395, l_elbow: 0.5474, r_shoulder_pitch: -0.2171, r_shoulder_roll: -0.1837, r_elbow: 0.3151, l_hip_yaw: 0.0962,
    l_hip_roll: -0.0977, l_hip_pitch: 0.251, l_knee: 0.6346, l_ankle_pitch: 0.4071, l_ankle_roll: 0.0447, r_hip_yaw: 0.0973, r_hip_roll: -0.0521, r_hip_pitch: 0.4079, r_knee: 0.7611, r_ankle_pitch: 0.3766,
    r_ankle_roll: -0.001}
- beat: 15.375
  pose: {head_pan: -0.0394, head_tilt: -0.3728, l_shoulder_pitch: -0.1028, l_shoulder_roll: 0.2358, l_elbow: 0.515, r_shoulder_pitch: -0.2194, r_shoulder_roll: -0.1797, r_elbow: 0.3158, l_hip_yaw: 0.0993,
    l_hip_roll: -0.0966, l_hip_pitch: 0.2443, l_knee: 0.6358, l_ankle_pitch: 0.4109, l_ankle_roll: 0.0442, r_hip_yaw: 0.1002, r_hip_roll: -0.0509, r_hip_pitch: 0.4024, r_knee: 0.7629, r_ankle_pitch: 0.3798,
    r_ankle_roll: -0.0014}
- beat: 15.5
  pose: {head_pan: -0.0385, head_tilt: -0.3765, l_shoulder_pitch: -0.1222, l_shoulder_roll: 0.2339, l_elbow: 0.4826, r_shoulder_pitch: -0.2238, r_shoulder_roll: -0.1763, r_elbow: 0.3147, l_hip_yaw: 0.1031,
    l_hip_roll: -0.0935, l_hip_pitch: 0.2374, l_knee: 0.638, l_ankle_pitch: 0.4157, l_ankle_roll: 0.043, r_hip_yaw: 0.1038, r_hip_roll: -0.0479, r_hip_pitch: 0.3959, r_knee: 0.7635, r_ankle_pitch: 0.3826,
    r_ankle_roll: -0.0026}
- beat: 15.625
  pose: {head_pan: -0.037, head_tilt: -0.3803, l_shoulder_pitch: -0.1463, l_shoulder_roll: 0.2323, l_elbow: 0.4589, r_shoulder_pitch: -0.2277, r_shoulder_roll: -0.1738, r_elbow: 0.3105, l_hip_yaw: 0.1091,
    l_hip_roll: -0.0886, l_hip_pitch: 0.2308, l_knee: 0.641, l_ankle_pitch: 0.4212, l_ankle_roll: 0.0412, r_hip_yaw: 0.1096, r_hip_roll: -0.0432, r_hip_pitch: 0.3895, r_knee: 0.7628, r_ankle_pitch: 0.3843,
    r_ankle_roll: -0.0043}
- beat: 15.75
  pose: {head_pan: -0.0353, head_tilt: -0.3839, l_shoulder_pitch: -0.1758, l_shoulder_roll: 0.2299, l_elbow: 0.4486, r_shoulder_pitch: -0.2333, r_shoulder_roll: -0.1724, r_elbow: 0.3063, l_hip_yaw: 0.1165,
    l_hip_roll: -0.0827, l_hip_pitch: 0.2248, l_knee: 0.6444, l_ankle_pitch: 0.4271, l_ankle_roll: 0.0391, r_hip_yaw: 0.1168, r_hip_roll: -0.0374, r_hip_pitch: 0.3835, r_knee: 0.7611, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0063}
- beat: 15.875
  pose: {head_pan: -0.0338, head_tilt: -0.3872, l_shoulder_pitch: -0.2065, l_shoulder_roll: 0.2278, l_elbow: 0.4497, r_shoulder_pitch: -0.2407, r_shoulder_roll: -0.172, r_elbow: 0.3047, l_hip_yaw: 0.1236,
    l_hip_roll: -0.0762, l_hip_pitch: 0.2205, l_knee: 0.648, l_ankle_pitch: 0.4325, l_ankle_roll: 0.0367, r_hip_yaw: 0.1238, r_hip_roll: -0.031, r_hip_pitch: 0.3785, r_knee: 0.7583, r_ankle_pitch: 0.3848,
    r_ankle_roll: -0.0084}
- beat: 16
  pose: {head_pan: -0.0326, head_tilt: -0.3894, l_shoulder_pitch: -0.2303, l_shoulder_roll: 0.2269, l_elbow: 0.456, r_shoulder_pitch: -0.2462, r_shoulder_roll: -0.172, r_elbow: 0.3047, l_hip_yaw: 0.129,
    l_hip_roll: -0.0705, l_hip_pitch: 0.2186, l_knee: 0.6509, l_ankle_pitch: 0.4363, l_ankle_roll: 0.0347, r_hip_yaw: 0.1292, r_hip_roll: -0.0255, r_hip_pitch: 0.3755, r_knee: 0.7552, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0103}
