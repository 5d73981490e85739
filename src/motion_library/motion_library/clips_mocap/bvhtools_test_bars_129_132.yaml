# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_129_132
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 129-132, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0356, head_tilt: -0.0499, l_shoulder_pitch: 0.3753, l_shoulder_roll: 0.0332, l_elbow: 1.1868, r_shoulder_pitch: 0.76, r_shoulder_roll: 0.0972, r_elbow: 0.7131, l_hip_yaw: -0.0416,
    l_hip_roll: -0.0021, l_hip_pitch: 0.7092, l_knee: 0.6066, l_ankle_pitch: 0.0142, l_ankle_roll: 0.03, r_hip_yaw: -0.0301, r_hip_roll: 0.0955, r_hip_pitch: 0.2571, r_knee: 0.6785, r_ankle_pitch: 0.5387,
    r_ankle_roll: -0.0682}
- beat: 0.125
  pose: {head_pan: -0.0306, head_tilt: -0.0493, l_shoulder_pitch: 0.3728, l_shoulder_roll: 0.0384, l_elbow: 1.193, r_shoulder_pitch: 0.7604, r_shoulder_roll: 0.1005, r_elbow: 0.7154, l_hip_yaw: -0.0422,
    l_hip_roll: -0.0033, l_hip_pitch: 0.7081, l_knee: 0.6064, l_ankle_pitch: 0.0144, l_ankle_roll: 0.0302, r_hip_yaw: -0.0307, r_hip_roll: 0.0944, r_hip_pitch: 0.2562, r_knee: 0.6793, r_ankle_pitch: 0.5396,
    r_ankle_roll: -0.0681}
- beat: 0.25
  pose: {head_pan: -0.0204, head_tilt: -0.05, l_shoulder_pitch: 0.3729, l_shoulder_roll: 0.0469, l_elbow: 1.2031, r_shoulder_pitch: 0.7645, r_shoulder_roll: 0.1058, r_elbow: 0.7203, l_hip_yaw: -0.0399,
    l_hip_roll: -0.0066, l_hip_pitch: 0.7066, l_knee: 0.6041, l_ankle_pitch: 0.0137, l_ankle_roll: 0.0311, r_hip_yaw: -0.0285, r_hip_roll: 0.0911, r_hip_pitch: 0.2582, r_knee: 0.682, r_ankle_pitch: 0.5404,
    r_ankle_roll: -0.0672}
- beat: 0.375
  pose: {head_pan: -0.0011, head_tilt: -0.0595, l_shoulder_pitch: 0.3833, l_shoulder_roll: 0.0568, l_elbow: 1.2153, r_shoulder_pitch: 0.7756, r_shoulder_roll: 0.1111, r_elbow: 0.7299, l_hip_yaw: -0.0267,
    l_hip_roll: -0.0152, l_hip_pitch: 0.7052, l_knee: 0.5963, l_ankle_pitch: 0.0105, l_ankle_roll: 0.034, r_hip_yaw: -0.015, r_hip_roll: 0.0826, r_hip_pitch: 0.2694, r_knee: 0.6891, r_ankle_pitch: 0.5394,
    r_ankle_roll: -0.0645}
- beat: 0.5
  pose: {head_pan: 0.0184, head_tilt: -0.0821, l_shoulder_pitch: 0.3966, l_shoulder_roll: 0.0665, l_elbow: 1.2264, r_shoulder_pitch: 0.7843, r_shoulder_roll: 0.1126, r_elbow: 0.743, l_hip_yaw: 0.0072, l_hip_roll: -0.0268,
    l_hip_pitch: 0.7042, l_knee: 0.5875, l_ankle_pitch: 0.0089, l_ankle_roll: 0.0382, r_hip_yaw: 0.0195, r_hip_roll: 0.0709, r_hip_pitch: 0.2892, r_knee: 0.6961, r_ankle_pitch: 0.5328, r_ankle_roll: -0.0602}
- beat: 0.625
  pose: {head_pan: 0.0234, head_tilt: -0.0991, l_shoulder_pitch: 0.4036, l_shoulder_roll: 0.0722, l_elbow: 1.2267, r_shoulder_pitch: 0.7806, r_shoulder_roll: 0.1092, r_elbow: 0.7495, l_hip_yaw: 0.0568,
    l_hip_roll: -0.0326, l_hip_pitch: 0.7053, l_knee: 0.586, l_ankle_pitch: 0.0134, l_ankle_roll: 0.0409, r_hip_yaw: 0.0697, r_hip_roll: 0.0641, r_hip_pitch: 0.3084, r_knee: 0.6943, r_ankle_pitch: 0.5188,
    r_ankle_roll: -0.0566}
- beat: 0.75
  pose: {head_pan: 0.0184, head_tilt: -0.1047, l_shoulder_pitch: 0.4016, l_shoulder_roll: 0.068, l_elbow: 1.2125, r_shoulder_pitch: 0.7648, r_shoulder_roll: 0.1012, r_elbow: 0.745, l_hip_yaw: 0.0999, l_hip_roll: -0.0312,
    l_hip_pitch: 0.7062, l_knee: 0.5925, l_ankle_pitch: 0.0226, l_ankle_roll: 0.0411, r_hip_yaw: 0.1129, r_hip_roll: 0.0638, r_hip_pitch: 0.317, r_knee: 0.6853, r_ankle_pitch: 0.5048, r_ankle_roll: -0.0549}
- beat: 0.875
  pose: {head_pan: 0.0146, head_tilt: -0.1059, l_shoulder_pitch: 0.3963, l_shoulder_roll: 0.0655, l_elbow: 1.2024, r_shoulder_pitch: 0.7513, r_shoulder_roll: 0.0967, r_elbow: 0.7399, l_hip_yaw: 0.1265,
    l_hip_roll: -0.0283, l_hip_pitch: 0.7062, l_knee: 0.5996, l_ankle_pitch: 0.0305, l_ankle_roll: 0.0403, r_hip_yaw: 0.1395, r_hip_roll: 0.0655, r_hip_pitch: 0.3188, r_knee: 0.6774, r_ankle_pitch: 0.4959,
    r_ankle_roll: -0.0544}
- beat: 1
  pose: {head_pan: 0.0133, head_tilt: -0.1052, l_shoulder_pitch: 0.3926, l_shoulder_roll: 0.0656, l_elbow: 1.1979, r_shoulder_pitch: 0.7432, r_shoulder_roll: 0.0955, r_elbow: 0.7369, l_hip_yaw: 0.1412,
    l_hip_roll: -0.0266, l_hip_pitch: 0.7059, l_knee: 0.6038, l_ankle_pitch: 0.0351, l_ankle_roll: 0.0398, r_hip_yaw: 0.154, r_hip_roll: 0.0665, r_hip_pitch: 0.3193, r_knee: 0.673, r_ankle_pitch: 0.4912,
    r_ankle_roll: -0.0541}
- beat: 1.125
  pose: {head_pan: 0.0126, head_tilt: -0.1041, l_shoulder_pitch: 0.3893, l_shoulder_roll: 0.0662, l_elbow: 1.1941, r_shoulder_pitch: 0.7357, r_shoulder_roll: 0.0949, r_elbow: 0.7339, l_hip_yaw: 0.1549,
    l_hip_roll: -0.0255, l_hip_pitch: 0.7054, l_knee: 0.6074, l_ankle_pitch: 0.0394, l_ankle_roll: 0.0394, r_hip_yaw: 0.1676, r_hip_roll: 0.0667, r_hip_pitch: 0.3199, r_knee: 0.6693, r_ankle_pitch: 0.487,
    r_ankle_roll: -0.0537}
- beat: 1.25
  pose: {head_pan: 0.0129, head_tilt: -0.1017, l_shoulder_pitch: 0.3847, l_shoulder_roll: 0.0676, l_elbow: 1.1889, r_shoulder_pitch: 0.7243, r_shoulder_roll: 0.0946, r_elbow: 0.7298, l_hip_yaw: 0.1749,
    l_hip_roll: -0.0261, l_hip_pitch: 0.7034, l_knee: 0.6112, l_ankle_pitch: 0.0451, l_ankle_roll: 0.0395, r_hip_yaw: 0.1875, r_hip_roll: 0.0649, r_hip_pitch: 0.3212, r_knee: 0.6658, r_ankle_pitch: 0.482,
    r_ankle_roll: -0.0523}
- beat: 1.375
  pose: {head_pan: 0.0132, head_tilt: -0.0996, l_shoulder_pitch: 0.3768, l_shoulder_roll: 0.0662, l_elbow: 1.1799, r_shoulder_pitch: 0.7076, r_shoulder_roll: 0.0917, r_elbow: 0.7289, l_hip_yaw: 0.1987,
    l_hip_roll: -0.0321, l_hip_pitch: 0.697, l_knee: 0.6135, l_ankle_pitch: 0.052, l_ankle_roll: 0.0415, r_hip_yaw: 0.2109, r_hip_roll: 0.0573, r_hip_pitch: 0.3222, r_knee: 0.6656, r_ankle_pitch: 0.479,
    r_ankle_roll: -0.0488}
- beat: 1.5
  pose: {head_pan: 0.0093, head_tilt: -0.0979, l_shoulder_pitch: 0.3615, l_shoulder_roll: 0.0643, l_elbow: 1.1741, r_shoulder_pitch: 0.6882, r_shoulder_roll: 0.0847, r_elbow: 0.7437, l_hip_yaw: 0.2177,
    l_hip_roll: -0.0396, l_hip_pitch: 0.6884, l_knee: 0.6153, l_ankle_pitch: 0.0589, l_ankle_roll: 0.0439, r_hip_yaw: 0.2294, r_hip_roll: 0.0484, r_hip_pitch: 0.3205, r_knee: 0.6674, r_ankle_pitch: 0.479,
    r_ankle_roll: -0.0449}
- beat: 1.625
  pose: {head_pan: 0.0039, head_tilt: -0.0908, l_shoulder_pitch: 0.3569, l_shoulder_roll: 0.0722, l_elbow: 1.1783, r_shoulder_pitch: 0.6856, r_shoulder_roll: 0.0859, r_elbow: 0.7545, l_hip_yaw: 0.2264,
    l_hip_roll: -0.0431, l_hip_pitch: 0.6873, l_knee: 0.6138, l_ankle_pitch: 0.0595, l_ankle_roll: 0.0448, r_hip_yaw: 0.2381, r_hip_roll: 0.0442, r_hip_pitch: 0.3238, r_knee: 0.6686, r_ankle_pitch: 0.4778,
    r_ankle_roll: -0.0433}
- beat: 1.75
  pose: {head_pan: 0.0012, head_tilt: -0.0843, l_shoulder_pitch: 0.3655, l_shoulder_roll: 0.0793, l_elbow: 1.1825, r_shoulder_pitch: 0.6941, r_shoulder_roll: 0.0879, r_elbow: 0.7563, l_hip_yaw: 0.2226,
    l_hip_roll: -0.0445, l_hip_pitch: 0.691, l_knee: 0.6091, l_ankle_pitch: 0.0546, l_ankle_roll: 0.0452, r_hip_yaw: 0.2346, r_hip_roll: 0.043, r_hip_pitch: 0.3299, r_knee: 0.6708, r_ankle_pitch: 0.4774,
    r_ankle_roll: -0.0431}
- beat: 1.875
  pose: {head_pan: 0.0001, head_tilt: -0.0812, l_shoulder_pitch: 0.3713, l_shoulder_roll: 0.0818, l_elbow: 1.1851, r_shoulder_pitch: 0.701, r_shoulder_roll: 0.0878, r_elbow: 0.7558, l_hip_yaw: 0.2158, l_hip_roll: -0.0457,
    l_hip_pitch: 0.6926, l_knee: 0.6058, l_ankle_pitch: 0.051, l_ankle_roll: 0.0457, r_hip_yaw: 0.228, r_hip_roll: 0.0424, r_hip_pitch: 0.332, r_knee: 0.6732, r_ankle_pitch: 0.4789, r_ankle_roll: -0.0432}
- beat: 2
  pose: {head_pan: -0.0007, head_tilt: -0.0797, l_shoulder_pitch: 0.3737, l_shoulder_roll: 0.0822, l_elbow: 1.1863, r_shoulder_pitch: 0.7048, r_shoulder_roll: 0.0877, r_elbow: 0.7547, l_hip_yaw: 0.2103,
    l_hip_roll: -0.0466, l_hip_pitch: 0.6925, l_knee: 0.6042, l_ankle_pitch: 0.0493, l_ankle_roll: 0.046, r_hip_yaw: 0.2226, r_hip_roll: 0.0419, r_hip_pitch: 0.3317, r_knee: 0.675, r_ankle_pitch: 0.4808,
    r_ankle_roll: -0.0433}
- beat: 2.125
  pose: {head_pan: -0.0016, head_tilt: -0.0782, l_shoulder_pitch: 0.3752, l_shoulder_roll: 0.082, l_elbow: 1.1873, r_shoulder_pitch: 0.7084, r_shoulder_roll: 0.0877, r_elbow: 0.7531, l_hip_yaw: 0.2042,
    l_hip_roll: -0.0477, l_hip_pitch: 0.6918, l_knee: 0.6028, l_ankle_pitch: 0.0479, l_ankle_roll: 0.0465, r_hip_yaw: 0.2165, r_hip_roll: 0.0413, r_hip_pitch: 0.3306, r_knee: 0.677, r_ankle_pitch: 0.4831,
    r_ankle_roll: -0.0434}
- beat: 2.25
  pose: {head_pan: -0.0044, head_tilt: -0.0753, l_shoulder_pitch: 0.3749, l_shoulder_roll: 0.08, l_elbow: 1.1879, r_shoulder_pitch: 0.7119, r_shoulder_roll: 0.0881, r_elbow: 0.7499, l_hip_yaw: 0.1916, l_hip_roll: -0.05,
    l_hip_pitch: 0.6888, l_knee: 0.601, l_ankle_pitch: 0.0462, l_ankle_roll: 0.0473, r_hip_yaw: 0.2037, r_hip_roll: 0.04, r_hip_pitch: 0.3262, r_knee: 0.681, r_ankle_pitch: 0.4888, r_ankle_roll: -0.0435}
- beat: 2.375
  pose: {head_pan: -0.0109, head_tilt: -0.071, l_shoulder_pitch: 0.3701, l_shoulder_roll: 0.0735, l_elbow: 1.1861, r_shoulder_pitch: 0.7111, r_shoulder_roll: 0.0869, r_elbow: 0.7478, l_hip_yaw: 0.1661,
    l_hip_roll: -0.055, l_hip_pitch: 0.6831, l_knee: 0.5974, l_ankle_pitch: 0.043, l_ankle_roll: 0.0492, r_hip_yaw: 0.178, r_hip_roll: 0.0367, r_hip_pitch: 0.3173, r_knee: 0.6889, r_ankle_pitch: 0.5001,
    r_ankle_roll: -0.0433}
- beat: 2.5
  pose: {head_pan: -0.0216, head_tilt: -0.069, l_shoulder_pitch: 0.3639, l_shoulder_roll: 0.0588, l_elbow: 1.1793, r_shoulder_pitch: 0.7041, r_shoulder_roll: 0.0746, r_elbow: 0.7589, l_hip_yaw: 0.1229,
    l_hip_roll: -0.0586, l_hip_pitch: 0.6808, l_knee: 0.5919, l_ankle_pitch: 0.0354, l_ankle_roll: 0.0509, r_hip_yaw: 0.1346, r_hip_roll: 0.0357, r_hip_pitch: 0.3069, r_knee: 0.6979, r_ankle_pitch: 0.5152,
    r_ankle_roll: -0.0441}
- beat: 2.625
  pose: {head_pan: -0.031, head_tilt: -0.0682, l_shoulder_pitch: 0.3627, l_shoulder_roll: 0.0488, l_elbow: 1.1779, r_shoulder_pitch: 0.7026, r_shoulder_roll: 0.0659, r_elbow: 0.7686, l_hip_yaw: 0.0769,
    l_hip_roll: -0.0494, l_hip_pitch: 0.6884, l_knee: 0.5903, l_ankle_pitch: 0.0263, l_ankle_roll: 0.0481, r_hip_yaw: 0.0889, r_hip_roll: 0.0468, r_hip_pitch: 0.2986, r_knee: 0.6979, r_ankle_pitch: 0.5237,
    r_ankle_roll: -0.0489}
- beat: 2.75
  pose: {head_pan: -0.0341, head_tilt: -0.0659, l_shoulder_pitch: 0.3604, l_shoulder_roll: 0.05, l_elbow: 1.1884, r_shoulder_pitch: 0.7063, r_shoulder_roll: 0.0693, r_elbow: 0.7725, l_hip_yaw: 0.0473, l_hip_roll: -0.035,
    l_hip_pitch: 0.6995, l_knee: 0.5916, l_ankle_pitch: 0.0197, l_ankle_roll: 0.0429, r_hip_yaw: 0.0598, r_hip_roll: 0.062, r_hip_pitch: 0.2953, r_knee: 0.6921, r_ankle_pitch: 0.5247, r_ankle_roll: -0.0549}
- beat: 2.875
  pose: {head_pan: -0.0344, head_tilt: -0.0631, l_shoulder_pitch: 0.3592, l_shoulder_roll: 0.0538, l_elbow: 1.1988, r_shoulder_pitch: 0.7119, r_shoulder_roll: 0.0731, r_elbow: 0.7759, l_hip_yaw: 0.0337,
    l_hip_roll: -0.0248, l_hip_pitch: 0.7079, l_knee: 0.5924, l_ankle_pitch: 0.0156, l_ankle_roll: 0.0392, r_hip_yaw: 0.0465, r_hip_roll: 0.0724, r_hip_pitch: 0.2957, r_knee: 0.6874, r_ankle_pitch: 0.5231,
    r_ankle_roll: -0.0589}
- beat: 3
  pose: {head_pan: -0.0343, head_tilt: -0.0613, l_shoulder_pitch: 0.3597, l_shoulder_roll: 0.0564, l_elbow: 1.205, r_shoulder_pitch: 0.7165, r_shoulder_roll: 0.0753, r_elbow: 0.7777, l_hip_yaw: 0.0274,
    l_hip_roll: -0.019, l_hip_pitch: 0.713, l_knee: 0.5925, l_ankle_pitch: 0.0131, l_ankle_roll: 0.0371, r_hip_yaw: 0.0405, r_hip_roll: 0.0783, r_hip_pitch: 0.297, r_knee: 0.6847, r_ankle_pitch: 0.5216,
    r_ankle_roll: -0.0611}
- beat: 3.125
  pose: {head_pan: -0.0342, head_tilt: -0.0594, l_shoulder_pitch: 0.3615, l_shoulder_roll: 0.0588, l_elbow: 1.2106, r_shoulder_pitch: 0.7218, r_shoulder_roll: 0.0773, r_elbow: 0.779, l_hip_yaw: 0.0228,
    l_hip_roll: -0.0135, l_hip_pitch: 0.7182, l_knee: 0.5923, l_ankle_pitch: 0.0105, l_ankle_roll: 0.0351, r_hip_yaw: 0.0362, r_hip_roll: 0.0837, r_hip_pitch: 0.2993, r_knee: 0.6822, r_ankle_pitch: 0.5198,
    r_ankle_roll: -0.0631}
- beat: 3.25
  pose: {head_pan: -0.0341, head_tilt: -0.056, l_shoulder_pitch: 0.3667, l_shoulder_roll: 0.0617, l_elbow: 1.2184, r_shoulder_pitch: 0.7313, r_shoulder_roll: 0.0807, r_elbow: 0.78, l_hip_yaw: 0.0191, l_hip_roll: -0.0058,
    l_hip_pitch: 0.7267, l_knee: 0.591, l_ankle_pitch: 0.0062, l_ankle_roll: 0.0323, r_hip_yaw: 0.033, r_hip_roll: 0.0913, r_hip_pitch: 0.3052, r_knee: 0.6787, r_ankle_pitch: 0.5158, r_ankle_roll: -0.0658}
- beat: 3.375
  pose: {head_pan: -0.0353, head_tilt: -0.0509, l_shoulder_pitch: 0.3745, l_shoulder_roll: 0.0644, l_elbow: 1.2268, r_shoulder_pitch: 0.7432, r_shoulder_roll: 0.0846, r_elbow: 0.7805, l_hip_yaw: 0.025,
    l_hip_roll: 0.0025, l_hip_pitch: 0.738, l_knee: 0.5889, l_ankle_pitch: 0.0013, l_ankle_roll: 0.0295, r_hip_yaw: 0.0397, r_hip_roll: 0.0992, r_hip_pitch: 0.3172, r_knee: 0.6739, r_ankle_pitch: 0.5078,
    r_ankle_roll: -0.0684}
- beat: 3.5
  pose: {head_pan: -0.039, head_tilt: -0.0466, l_shoulder_pitch: 0.3822, l_shoulder_roll: 0.0694, l_elbow: 1.2283, r_shoulder_pitch: 0.7479, r_shoulder_roll: 0.0853, r_elbow: 0.7808, l_hip_yaw: 0.046, l_hip_roll: 0.0135,
    l_hip_pitch: 0.749, l_knee: 0.5933, l_ankle_pitch: 0.0026, l_ankle_roll: 0.0259, r_hip_yaw: 0.0614, r_hip_roll: 0.1094, r_hip_pitch: 0.3277, r_knee: 0.663, r_ankle_pitch: 0.4945, r_ankle_roll: -0.0713}
- beat: 3.625
  pose: {head_pan: -0.0435, head_tilt: -0.0453, l_shoulder_pitch: 0.3847, l_shoulder_roll: 0.0722, l_elbow: 1.2187, r_shoulder_pitch: 0.7332, r_shoulder_roll: 0.0823, r_elbow: 0.7755, l_hip_yaw: 0.0697,
    l_hip_roll: 0.032, l_hip_pitch: 0.7585, l_knee: 0.61, l_ankle_pitch: 0.0127, l_ankle_roll: 0.0198, r_hip_yaw: 0.0852, r_hip_roll: 0.1268, r_hip_pitch: 0.3265, r_knee: 0.6436, r_ankle_pitch: 0.4794,
    r_ankle_roll: -0.0762}
- beat: 3.75
  pose: {head_pan: -0.0458, head_tilt: -0.0452, l_shoulder_pitch: 0.3724, l_shoulder_roll: 0.0686, l_elbow: 1.2131, r_shoulder_pitch: 0.7144, r_shoulder_roll: 0.0761, r_elbow: 0.7689, l_hip_yaw: 0.087,
    l_hip_roll: 0.0459, l_hip_pitch: 0.7617, l_knee: 0.628, l_ankle_pitch: 0.0253, l_ankle_roll: 0.0154, r_hip_yaw: 0.1022, r_hip_roll: 0.1398, r_hip_pitch: 0.3181, r_knee: 0.6279, r_ankle_pitch: 0.4702,
    r_ankle_roll: -0.0797}
- beat: 3.875
  pose: {head_pan: -0.046, head_tilt: -0.0453, l_shoulder_pitch: 0.364, l_shoulder_roll: 0.0666, l_elbow: 1.2107, r_shoulder_pitch: 0.706, r_shoulder_roll: 0.0711, r_elbow: 0.7655, l_hip_yaw: 0.0966, l_hip_roll: 0.052,
    l_hip_pitch: 0.7615, l_knee: 0.6382, l_ankle_pitch: 0.0331, l_ankle_roll: 0.0135, r_hip_yaw: 0.1115, r_hip_roll: 0.1454, r_hip_pitch: 0.3122, r_knee: 0.6207, r_ankle_pitch: 0.4664, r_ankle_roll: -0.0811}
- beat: 4
  pose: {head_pan: -0.0457, head_tilt: -0.0453, l_shoulder_pitch: 0.3609, l_shoulder_roll: 0.0661, l_elbow: 1.2093, r_shoulder_pitch: 0.7031, r_shoulder_roll: 0.0684, r_elbow: 0.7636, l_hip_yaw: 0.1018,
    l_hip_roll: 0.0544, l_hip_pitch: 0.7609, l_knee: 0.643, l_ankle_pitch: 0.0371, l_ankle_roll: 0.0128, r_hip_yaw: 0.1165, r_hip_roll: 0.1476, r_hip_pitch: 0.3092, r_knee: 0.6175, r_ankle_pitch: 0.4647,
    r_ankle_roll: -0.0815}
- beat: 4.125
  pose: {head_pan: -0.045, head_tilt: -0.0452, l_shoulder_pitch: 0.3608, l_shoulder_roll: 0.0664, l_elbow: 1.2078, r_shoulder_pitch: 0.7028, r_shoulder_roll: 0.0663, r_elbow: 0.7619, l_hip_yaw: 0.1063,
    l_hip_roll: 0.0549, l_hip_pitch: 0.7594, l_knee: 0.646, l_ankle_pitch: 0.04, l_ankle_roll: 0.0127, r_hip_yaw: 0.1208, r_hip_roll: 0.1479, r_hip_pitch: 0.3071, r_knee: 0.6162, r_ankle_pitch: 0.464, r_ankle_roll: -0.0814}
- beat: 4.25
  pose: {head_pan: -0.0436, head_tilt: -0.0455, l_shoulder_pitch: 0.3626, l_shoulder_roll: 0.0672, l_elbow: 1.2056, r_shoulder_pitch: 0.7046, r_shoulder_roll: 0.0635, r_elbow: 0.7606, l_hip_yaw: 0.113,
    l_hip_roll: 0.0531, l_hip_pitch: 0.7552, l_knee: 0.649, l_ankle_pitch: 0.0441, l_ankle_roll: 0.0134, r_hip_yaw: 0.1272, r_hip_roll: 0.146, r_hip_pitch: 0.3038, r_knee: 0.6161, r_ankle_pitch: 0.464,
    r_ankle_roll: -0.0805}
- beat: 4.375
  pose: {head_pan: -0.0427, head_tilt: -0.0471, l_shoulder_pitch: 0.3633, l_shoulder_roll: 0.0672, l_elbow: 1.2066, r_shoulder_pitch: 0.7068, r_shoulder_roll: 0.0579, r_elbow: 0.7718, l_hip_yaw: 0.1204,
    l_hip_roll: 0.046, l_hip_pitch: 0.7441, l_knee: 0.652, l_ankle_pitch: 0.0507, l_ankle_roll: 0.0159, r_hip_yaw: 0.1338, r_hip_roll: 0.1389, r_hip_pitch: 0.2957, r_knee: 0.6193, r_ankle_pitch: 0.4676,
    r_ankle_roll: -0.0779}
- beat: 4.5
  pose: {head_pan: -0.044, head_tilt: -0.049, l_shoulder_pitch: 0.3562, l_shoulder_roll: 0.068, l_elbow: 1.219, r_shoulder_pitch: 0.7051, r_shoulder_roll: 0.0449, r_elbow: 0.8105, l_hip_yaw: 0.1215, l_hip_roll: 0.0402,
    l_hip_pitch: 0.7295, l_knee: 0.6587, l_ankle_pitch: 0.0601, l_ankle_roll: 0.0182, r_hip_yaw: 0.1339, r_hip_roll: 0.1334, r_hip_pitch: 0.2798, r_knee: 0.6222, r_ankle_pitch: 0.4745, r_ankle_roll: -0.0758}
- beat: 4.625
  pose: {head_pan: -0.0453, head_tilt: -0.047, l_shoulder_pitch: 0.3615, l_shoulder_roll: 0.0708, l_elbow: 1.2286, r_shoulder_pitch: 0.7108, r_shoulder_roll: 0.0326, r_elbow: 0.8427, l_hip_yaw: 0.1088,
    l_hip_roll: 0.0433, l_hip_pitch: 0.7268, l_knee: 0.6631, l_ankle_pitch: 0.0621, l_ankle_roll: 0.0173, r_hip_yaw: 0.1207, r_hip_roll: 0.137, r_hip_pitch: 0.2699, r_knee: 0.6218, r_ankle_pitch: 0.4787,
    r_ankle_roll: -0.0772}
- beat: 4.75
  pose: {head_pan: -0.045, head_tilt: -0.0421, l_shoulder_pitch: 0.3753, l_shoulder_roll: 0.0686, l_elbow: 1.2273, r_shoulder_pitch: 0.7204, r_shoulder_roll: 0.0235, r_elbow: 0.85, l_hip_yaw: 0.088, l_hip_roll: 0.0485,
    l_hip_pitch: 0.7327, l_knee: 0.6606, l_ankle_pitch: 0.0556, l_ankle_roll: 0.0156, r_hip_yaw: 0.1002, r_hip_roll: 0.1428, r_hip_pitch: 0.2694, r_knee: 0.6217, r_ankle_pitch: 0.4811, r_ankle_roll: -0.0796}
- beat: 4.875
  pose: {head_pan: -0.0446, head_tilt: -0.0386, l_shoulder_pitch: 0.3832, l_shoulder_roll: 0.066, l_elbow: 1.2248, r_shoulder_pitch: 0.7272, r_shoulder_roll: 0.0181, r_elbow: 0.8485, l_hip_yaw: 0.072, l_hip_roll: 0.0511,
    l_hip_pitch: 0.7372, l_knee: 0.6569, l_ankle_pitch: 0.0496, l_ankle_roll: 0.0147, r_hip_yaw: 0.0845, r_hip_roll: 0.1459, r_hip_pitch: 0.2705, r_knee: 0.6227, r_ankle_pitch: 0.4833, r_ankle_roll: -0.0809}
- beat: 5
  pose: {head_pan: -0.0448, head_tilt: -0.0372, l_shoulder_pitch: 0.3865, l_shoulder_roll: 0.0653, l_elbow: 1.2236, r_shoulder_pitch: 0.7305, r_shoulder_roll: 0.0162, r_elbow: 0.846, l_hip_yaw: 0.0621,
    l_hip_roll: 0.0525, l_hip_pitch: 0.7395, l_knee: 0.6547, l_ankle_pitch: 0.0461, l_ankle_roll: 0.0142, r_hip_yaw: 0.0747, r_hip_roll: 0.1475, r_hip_pitch: 0.2708, r_knee: 0.6234, r_ankle_pitch: 0.4848,
    r_ankle_roll: -0.0816}
- beat: 5.125
  pose: {head_pan: -0.0451, head_tilt: -0.0366, l_shoulder_pitch: 0.3887, l_shoulder_roll: 0.0654, l_elbow: 1.2226, r_shoulder_pitch: 0.7323, r_shoulder_roll: 0.0155, r_elbow: 0.8428, l_hip_yaw: 0.0519,
    l_hip_roll: 0.054, l_hip_pitch: 0.7414, l_knee: 0.6529, l_ankle_pitch: 0.043, l_ankle_roll: 0.0136, r_hip_yaw: 0.0646, r_hip_roll: 0.1492, r_hip_pitch: 0.2702, r_knee: 0.6241, r_ankle_pitch: 0.4867,
    r_ankle_roll: -0.0825}
- beat: 5.25
  pose: {head_pan: -0.0462, head_tilt: -0.0374, l_shoulder_pitch: 0.3901, l_shoulder_roll: 0.0678, l_elbow: 1.2211, r_shoulder_pitch: 0.7313, r_shoulder_roll: 0.0172, r_elbow: 0.8359, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0565, l_hip_pitch: 0.7436, l_knee: 0.6508, l_ankle_pitch: 0.0388, l_ankle_roll: 0.0124, r_hip_yaw: 0.0467, r_hip_roll: 0.152, r_hip_pitch: 0.2674, r_knee: 0.6252, r_ankle_pitch: 0.4906,
    r_ankle_roll: -0.0839}
- beat: 5.375
  pose: {head_pan: -0.0477, head_tilt: -0.0413, l_shoulder_pitch: 0.3898, l_shoulder_roll: 0.0717, l_elbow: 1.2173, r_shoulder_pitch: 0.7214, r_shoulder_roll: 0.0219, r_elbow: 0.8231, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0571, l_hip_pitch: 0.7445, l_knee: 0.6456, l_ankle_pitch: 0.0316, l_ankle_roll: 0.0115, r_hip_yaw: 0.0152, r_hip_roll: 0.153, r_hip_pitch: 0.262, r_knee: 0.6296, r_ankle_pitch: 0.4994,
    r_ankle_roll: -0.0852}
- beat: 5.5
  pose: {head_pan: -0.0514, head_tilt: -0.0454, l_shoulder_pitch: 0.3873, l_shoulder_roll: 0.0656, l_elbow: 1.2093, r_shoulder_pitch: 0.7117, r_shoulder_roll: 0.0148, r_elbow: 0.8138, l_hip_yaw: -0.0346,
    l_hip_roll: 0.0496, l_hip_pitch: 0.7454, l_knee: 0.6289, l_ankle_pitch: 0.0165, l_ankle_roll: 0.0137, r_hip_yaw: -0.0217, r_hip_roll: 0.1457, r_hip_pitch: 0.2647, r_knee: 0.642, r_ankle_pitch: 0.5116,
    r_ankle_roll: -0.0833}
- beat: 5.625
  pose: {head_pan: -0.0612, head_tilt: -0.0488, l_shoulder_pitch: 0.3803, l_shoulder_roll: 0.0653, l_elbow: 1.2014, r_shoulder_pitch: 0.697, r_shoulder_roll: 0.0049, r_elbow: 0.8133, l_hip_yaw: -0.0557,
    l_hip_roll: 0.0505, l_hip_pitch: 0.7515, l_knee: 0.6193, l_ankle_pitch: 0.0063, l_ankle_roll: 0.0132, r_hip_yaw: -0.0422, r_hip_roll: 0.1463, r_hip_pitch: 0.2702, r_knee: 0.6462, r_ankle_pitch: 0.5157,
    r_ankle_roll: -0.0836}
- beat: 5.75
  pose: {head_pan: -0.0675, head_tilt: -0.0498, l_shoulder_pitch: 0.3733, l_shoulder_roll: 0.077, l_elbow: 1.2001, r_shoulder_pitch: 0.6696, r_shoulder_roll: -0.0021, r_elbow: 0.8186, l_hip_yaw: -0.0644,
    l_hip_roll: 0.0585, l_hip_pitch: 0.7589, l_knee: 0.6193, l_ankle_pitch: 0.0032, l_ankle_roll: 0.0102, r_hip_yaw: -0.0505, r_hip_roll: 0.1539, r_hip_pitch: 0.2724, r_knee: 0.6425, r_ankle_pitch: 0.5143,
    r_ankle_roll: -0.0862}
- beat: 5.875
  pose: {head_pan: -0.0689, head_tilt: -0.0487, l_shoulder_pitch: 0.3701, l_shoulder_roll: 0.0856, l_elbow: 1.2024, r_shoulder_pitch: 0.6509, r_shoulder_roll: -0.0133, r_elbow: 0.8283, l_hip_yaw: -0.0696,
    l_hip_roll: 0.0635, l_hip_pitch: 0.764, l_knee: 0.6186, l_ankle_pitch: 0.0006, l_ankle_roll: 0.0084, r_hip_yaw: -0.0555, r_hip_roll: 0.1586, r_hip_pitch: 0.2749, r_knee: 0.6404, r_ankle_pitch: 0.5132,
    r_ankle_roll: -0.0877}
- beat: 6
  pose: {head_pan: -0.0684, head_tilt: -0.0474, l_shoulder_pitch: 0.3699, l_shoulder_roll: 0.09, l_elbow: 1.204, r_shoulder_pitch: 0.642, r_shoulder_roll: -0.0236, r_elbow: 0.8357, l_hip_yaw: -0.0728, l_hip_roll: 0.066,
    l_hip_pitch: 0.7675, l_knee: 0.6169, l_ankle_pitch: -0.0019, l_ankle_roll: 0.0076, r_hip_yaw: -0.0584, r_hip_roll: 0.1609, r_hip_pitch: 0.2777, r_knee: 0.6399, r_ankle_pitch: 0.5125, r_ankle_roll: -0.0883}
- beat: 6.125
  pose: {head_pan: -0.0674, head_tilt: -0.0458, l_shoulder_pitch: 0.3707, l_shoulder_roll: 0.094, l_elbow: 1.2054, r_shoulder_pitch: 0.6346, r_shoulder_roll: -0.0352, r_elbow: 0.843, l_hip_yaw: -0.076,
    l_hip_roll: 0.0683, l_hip_pitch: 0.7712, l_knee: 0.6143, l_ankle_pitch: -0.005, l_ankle_roll: 0.0069, r_hip_yaw: -0.0613, r_hip_roll: 0.163, r_hip_pitch: 0.2815, r_knee: 0.6398, r_ankle_pitch: 0.5118,
    r_ankle_roll: -0.0889}
- beat: 6.25
  pose: {head_pan: -0.0648, head_tilt: -0.0429, l_shoulder_pitch: 0.3749, l_shoulder_roll: 0.0994, l_elbow: 1.2066, r_shoulder_pitch: 0.6272, r_shoulder_roll: -0.0566, r_elbow: 0.8528, l_hip_yaw: -0.0807,
    l_hip_roll: 0.0716, l_hip_pitch: 0.7787, l_knee: 0.6073, l_ankle_pitch: -0.0126, l_ankle_roll: 0.006, r_hip_yaw: -0.0654, r_hip_roll: 0.166, r_hip_pitch: 0.2915, r_knee: 0.6412, r_ankle_pitch: 0.5103,
    r_ankle_roll: -0.0896}
- beat: 6.375
  pose: {head_pan: -0.0608, head_tilt: -0.0391, l_shoulder_pitch: 0.3833, l_shoulder_roll: 0.1047, l_elbow: 1.2089, r_shoulder_pitch: 0.6214, r_shoulder_roll: -0.0857, r_elbow: 0.8601, l_hip_yaw: -0.0869,
    l_hip_roll: 0.0762, l_hip_pitch: 0.7932, l_knee: 0.5914, l_ankle_pitch: -0.0283, l_ankle_roll: 0.0047, r_hip_yaw: -0.0702, r_hip_roll: 0.17, r_hip_pitch: 0.3141, r_knee: 0.6458, r_ankle_pitch: 0.5072,
    r_ankle_roll: -0.0905}
- beat: 6.5
  pose: {head_pan: -0.0573, head_tilt: -0.0353, l_shoulder_pitch: 0.3889, l_shoulder_roll: 0.1047, l_elbow: 1.2202, r_shoulder_pitch: 0.6145, r_shoulder_roll: -0.1002, r_elbow: 0.8645, l_hip_yaw: -0.0943,
    l_hip_roll: 0.0827, l_hip_pitch: 0.8117, l_knee: 0.5711, l_ankle_pitch: -0.0483, l_ankle_roll: 0.0025, r_hip_yaw: -0.0759, r_hip_roll: 0.1757, r_hip_pitch: 0.3434, r_knee: 0.6522, r_ankle_pitch: 0.5035,
    r_ankle_roll: -0.0922}
- beat: 6.625
  pose: {head_pan: -0.0548, head_tilt: -0.0285, l_shoulder_pitch: 0.3945, l_shoulder_roll: 0.1054, l_elbow: 1.2313, r_shoulder_pitch: 0.6146, r_shoulder_roll: -0.0858, r_elbow: 0.8654, l_hip_yaw: -0.1044,
    l_hip_roll: 0.0974, l_hip_pitch: 0.8286, l_knee: 0.5611, l_ankle_pitch: -0.0618, l_ankle_roll: -0.0033, r_hip_yaw: -0.0849, r_hip_roll: 0.1893, r_hip_pitch: 0.3608, r_knee: 0.6515, r_ankle_pitch: 0.4993,
    r_ankle_roll: -0.0971}
- beat: 6.75
  pose: {head_pan: -0.0517, head_tilt: -0.0191, l_shoulder_pitch: 0.4011, l_shoulder_roll: 0.1074, l_elbow: 1.2325, r_shoulder_pitch: 0.6227, r_shoulder_roll: -0.0647, r_elbow: 0.8532, l_hip_yaw: -0.1136,
    l_hip_roll: 0.1128, l_hip_pitch: 0.8397, l_knee: 0.5596, l_ankle_pitch: -0.0679, l_ankle_roll: -0.0095, r_hip_yaw: -0.0937, r_hip_roll: 0.2035, r_hip_pitch: 0.366, r_knee: 0.6467, r_ankle_pitch: 0.496,
    r_ankle_roll: -0.1023}
- beat: 6.875
  pose: {head_pan: -0.05, head_tilt: -0.0134, l_shoulder_pitch: 0.4017, l_shoulder_roll: 0.1095, l_elbow: 1.2318, r_shoulder_pitch: 0.6309, r_shoulder_roll: -0.0509, r_elbow: 0.8406, l_hip_yaw: -0.1164,
    l_hip_roll: 0.1211, l_hip_pitch: 0.8437, l_knee: 0.5626, l_ankle_pitch: -0.0678, l_ankle_roll: -0.0128, r_hip_yaw: -0.0964, r_hip_roll: 0.2113, r_hip_pitch: 0.3646, r_knee: 0.642, r_ankle_pitch: 0.4938,
    r_ankle_roll: -0.1051}
- beat: 7
  pose: {head_pan: -0.0496, head_tilt: -0.0106, l_shoulder_pitch: 0.4006, l_shoulder_roll: 0.1115, l_elbow: 1.2316, r_shoulder_pitch: 0.6367, r_shoulder_roll: -0.0429, r_elbow: 0.8339, l_hip_yaw: -0.1158,
    l_hip_roll: 0.1252, l_hip_pitch: 0.8448, l_knee: 0.5663, l_ankle_pitch: -0.0659, l_ankle_roll: -0.0145, r_hip_yaw: -0.0959, r_hip_roll: 0.2152, r_hip_pitch: 0.3619, r_knee: 0.6383, r_ankle_pitch: 0.4923,
    r_ankle_roll: -0.1066}
- beat: 7.125
  pose: {head_pan: -0.0497, head_tilt: -0.0082, l_shoulder_pitch: 0.3989, l_shoulder_roll: 0.1141, l_elbow: 1.2316, r_shoulder_pitch: 0.6431, r_shoulder_roll: -0.0352, r_elbow: 0.8285, l_hip_yaw: -0.1136,
    l_hip_roll: 0.1289, l_hip_pitch: 0.8451, l_knee: 0.5712, l_ankle_pitch: -0.0627, l_ankle_roll: -0.0159, r_hip_yaw: -0.0939, r_hip_roll: 0.2188, r_hip_pitch: 0.3581, r_knee: 0.634, r_ankle_pitch: 0.4904,
    r_ankle_roll: -0.1079}
- beat: 7.25
  pose: {head_pan: -0.0511, head_tilt: -0.0047, l_shoulder_pitch: 0.3976, l_shoulder_roll: 0.1204, l_elbow: 1.2305, r_shoulder_pitch: 0.6556, r_shoulder_roll: -0.0242, r_elbow: 0.8265, l_hip_yaw: -0.1052,
    l_hip_roll: 0.1327, l_hip_pitch: 0.8434, l_knee: 0.5818, l_ankle_pitch: -0.0547, l_ankle_roll: -0.0174, r_hip_yaw: -0.0859, r_hip_roll: 0.2227, r_hip_pitch: 0.3499, r_knee: 0.6263, r_ankle_pitch: 0.4867,
    r_ankle_roll: -0.1094}
- beat: 7.375
  pose: {head_pan: -0.0537, head_tilt: 0.0001, l_shoulder_pitch: 0.4046, l_shoulder_roll: 0.1285, l_elbow: 1.2148, r_shoulder_pitch: 0.6756, r_shoulder_roll: -0.0183, r_elbow: 0.8372, l_hip_yaw: -0.0868,
    l_hip_roll: 0.1309, l_hip_pitch: 0.8357, l_knee: 0.5971, l_ankle_pitch: -0.0407, l_ankle_roll: -0.0166, r_hip_yaw: -0.0681, r_hip_roll: 0.2217, r_hip_pitch: 0.337, r_knee: 0.6183, r_ankle_pitch: 0.4825,
    r_ankle_roll: -0.1091}
- beat: 7.5
  pose: {head_pan: -0.0573, head_tilt: 0.0058, l_shoulder_pitch: 0.425, l_shoulder_roll: 0.1298, l_elbow: 1.1572, r_shoulder_pitch: 0.6852, r_shoulder_roll: -0.0437, r_elbow: 0.8636, l_hip_yaw: -0.0656,
    l_hip_roll: 0.1151, l_hip_pitch: 0.8181, l_knee: 0.6089, l_ankle_pitch: -0.0251, l_ankle_roll: -0.01, r_hip_yaw: -0.0481, r_hip_roll: 0.2073, r_hip_pitch: 0.3219, r_knee: 0.6186, r_ankle_pitch: 0.4836,
    r_ankle_roll: -0.1038}
- beat: 7.625
  pose: {head_pan: -0.064, head_tilt: 0.0148, l_shoulder_pitch: 0.4433, l_shoulder_roll: 0.1394, l_elbow: 1.0817, r_shoulder_pitch: 0.6688, r_shoulder_roll: -0.0971, r_elbow: 0.892, l_hip_yaw: -0.0479,
    l_hip_roll: 0.0975, l_hip_pitch: 0.8007, l_knee: 0.6169, l_ankle_pitch: -0.0118, l_ankle_roll: -0.0025, r_hip_yaw: -0.0314, r_hip_roll: 0.191, r_hip_pitch: 0.3092, r_knee: 0.6216, r_ankle_pitch: 0.4868,
    r_ankle_roll: -0.0974}
- beat: 7.75
  pose: {head_pan: -0.0701, head_tilt: 0.0236, l_shoulder_pitch: 0.4575, l_shoulder_roll: 0.156, l_elbow: 1.0118, r_shoulder_pitch: 0.6402, r_shoulder_roll: -0.1475, r_elbow: 0.9109, l_hip_yaw: -0.0355,
    l_hip_roll: 0.0902, l_hip_pitch: 0.7945, l_knee: 0.6212, l_ankle_pitch: -0.005, l_ankle_roll: 0.0011, r_hip_yaw: -0.0192, r_hip_roll: 0.1842, r_hip_pitch: 0.3055, r_knee: 0.6213, r_ankle_pitch: 0.4864,
    r_ankle_roll: -0.0943}
- beat: 7.875
  pose: {head_pan: -0.0728, head_tilt: 0.0284, l_shoulder_pitch: 0.4634, l_shoulder_roll: 0.1655, l_elbow: 0.9557, r_shoulder_pitch: 0.6089, r_shoulder_roll: -0.1805, r_elbow: 0.9197, l_hip_yaw: -0.0293,
    l_hip_roll: 0.0888, l_hip_pitch: 0.7939, l_knee: 0.6238, l_ankle_pitch: -0.0018, l_ankle_roll: 0.0022, r_hip_yaw: -0.0131, r_hip_roll: 0.1829, r_hip_pitch: 0.3048, r_knee: 0.6194, r_ankle_pitch: 0.4851,
    r_ankle_roll: -0.0933}
- beat: 8
  pose: {head_pan: -0.0739, head_tilt: 0.0307, l_shoulder_pitch: 0.4645, l_shoulder_roll: 0.17, l_elbow: 0.9187, r_shoulder_pitch: 0.5849, r_shoulder_roll: -0.2004, r_elbow: 0.9244, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0884, l_hip_pitch: 0.7938, l_knee: 0.6257, l_ankle_pitch: 0.0003, l_ankle_roll: 0.0027, r_hip_yaw: -0.01, r_hip_roll: 0.1825, r_hip_pitch: 0.3041, r_knee: 0.6179, r_ankle_pitch: 0.4843,
    r_ankle_roll: -0.0928}
- beat: 8.125
  pose: {head_pan: -0.0746, head_tilt: 0.0324, l_shoulder_pitch: 0.4617, l_shoulder_roll: 0.1732, l_elbow: 0.8786, r_shoulder_pitch: 0.554, r_shoulder_roll: -0.2209, r_elbow: 0.9303, l_hip_yaw: -0.0234,
    l_hip_roll: 0.088, l_hip_pitch: 0.7936, l_knee: 0.6282, l_ankle_pitch: 0.0029, l_ankle_roll: 0.0033, r_hip_yaw: -0.0071, r_hip_roll: 0.1821, r_hip_pitch: 0.3027, r_knee: 0.616, r_ankle_pitch: 0.4838,
    r_ankle_roll: -0.0922}
- beat: 8.25
  pose: {head_pan: -0.0757, head_tilt: 0.0343, l_shoulder_pitch: 0.4498, l_shoulder_roll: 0.178, l_elbow: 0.8099, r_shoulder_pitch: 0.4924, r_shoulder_roll: -0.2566, r_elbow: 0.945, l_hip_yaw: -0.0179,
    l_hip_roll: 0.0864, l_hip_pitch: 0.7923, l_knee: 0.6333, l_ankle_pitch: 0.0088, l_ankle_roll: 0.0046, r_hip_yaw: -0.0017, r_hip_roll: 0.1806, r_hip_pitch: 0.2991, r_knee: 0.6126, r_ankle_pitch: 0.4834,
    r_ankle_roll: -0.091}
- beat: 8.375
  pose: {head_pan: -0.0779, head_tilt: 0.0343, l_shoulder_pitch: 0.4073, l_shoulder_roll: 0.1895, l_elbow: 0.7064, r_shoulder_pitch: 0.3745, r_shoulder_roll: -0.3137, r_elbow: 0.9877, l_hip_yaw: -0.0043,
    l_hip_roll: 0.0808, l_hip_pitch: 0.7863, l_knee: 0.6446, l_ankle_pitch: 0.0228, l_ankle_roll: 0.0076, r_hip_yaw: 0.0116, r_hip_roll: 0.1752, r_hip_pitch: 0.2895, r_knee: 0.6067, r_ankle_pitch: 0.4837,
    r_ankle_roll: -0.0881}
- beat: 8.5
  pose: {head_pan: -0.0817, head_tilt: 0.0308, l_shoulder_pitch: 0.325, l_shoulder_roll: 0.2138, l_elbow: 0.6038, r_shoulder_pitch: 0.2204, r_shoulder_roll: -0.3718, r_elbow: 1.0564, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0678, l_hip_pitch: 0.7707, l_knee: 0.6614, l_ankle_pitch: 0.0463, l_ankle_roll: 0.0128, r_hip_yaw: 0.0333, r_hip_roll: 0.1627, r_hip_pitch: 0.2713, r_knee: 0.6013, r_ankle_pitch: 0.4873,
    r_ankle_roll: -0.0833}
- beat: 8.625
  pose: {head_pan: -0.0844, head_tilt: 0.0266, l_shoulder_pitch: 0.2526, l_shoulder_roll: 0.2248, l_elbow: 0.5531, r_shoulder_pitch: 0.1304, r_shoulder_roll: -0.3973, r_elbow: 1.1025, l_hip_yaw: 0.0293,
    l_hip_roll: 0.0395, l_hip_pitch: 0.7448, l_knee: 0.6621, l_ankle_pitch: 0.0604, l_ankle_roll: 0.0225, r_hip_yaw: 0.0432, r_hip_roll: 0.1353, r_hip_pitch: 0.2552, r_knee: 0.6114, r_ankle_pitch: 0.5004,
    r_ankle_roll: -0.0743}
- beat: 8.75
  pose: {head_pan: -0.083, head_tilt: 0.021, l_shoulder_pitch: 0.2348, l_shoulder_roll: 0.2281, l_elbow: 0.5643, r_shoulder_pitch: 0.1483, r_shoulder_roll: -0.3919, r_elbow: 1.1164, l_hip_yaw: 0.0223, l_hip_roll: 0.0075,
    l_hip_pitch: 0.7218, l_knee: 0.6446, l_ankle_pitch: 0.0565, l_ankle_roll: 0.033, r_hip_yaw: 0.0354, r_hip_roll: 0.1042, r_hip_pitch: 0.251, r_knee: 0.6337, r_ankle_pitch: 0.5171, r_ankle_roll: -0.0646}
- beat: 8.875
  pose: {head_pan: -0.0794, head_tilt: 0.0128, l_shoulder_pitch: 0.2527, l_shoulder_roll: 0.244, l_elbow: 0.5998, r_shoulder_pitch: 0.2068, r_shoulder_roll: -0.373, r_elbow: 1.1135, l_hip_yaw: 0.0115, l_hip_roll: -0.0112,
    l_hip_pitch: 0.709, l_knee: 0.6302, l_ankle_pitch: 0.049, l_ankle_roll: 0.0386, r_hip_yaw: 0.024, r_hip_roll: 0.0861, r_hip_pitch: 0.2509, r_knee: 0.6511, r_ankle_pitch: 0.5284, r_ankle_roll: -0.0595}
- beat: 9
  pose: {head_pan: -0.0763, head_tilt: 0.0055, l_shoulder_pitch: 0.2732, l_shoulder_roll: 0.2606, l_elbow: 0.6275, r_shoulder_pitch: 0.2529, r_shoulder_roll: -0.357, r_elbow: 1.1082, l_hip_yaw: 0.004, l_hip_roll: -0.0204,
    l_hip_pitch: 0.7023, l_knee: 0.6225, l_ankle_pitch: 0.0442, l_ankle_roll: 0.041, r_hip_yaw: 0.0161, r_hip_roll: 0.0771, r_hip_pitch: 0.2507, r_knee: 0.6612, r_ankle_pitch: 0.5349, r_ankle_roll: -0.0573}
- beat: 9.125
  pose: {head_pan: -0.0724, head_tilt: -0.0038, l_shoulder_pitch: 0.3021, l_shoulder_roll: 0.2835, l_elbow: 0.6582, r_shoulder_pitch: 0.305, r_shoulder_roll: -0.3377, r_elbow: 1.1016, l_hip_yaw: -0.0036,
    l_hip_roll: -0.0277, l_hip_pitch: 0.6963, l_knee: 0.6161, l_ankle_pitch: 0.0397, l_ankle_roll: 0.0426, r_hip_yaw: 0.0082, r_hip_roll: 0.0701, r_hip_pitch: 0.2499, r_knee: 0.6704, r_ankle_pitch: 0.5407,
    r_ankle_roll: -0.0559}
- beat: 9.25
  pose: {head_pan: -0.0651, head_tilt: -0.0219, l_shoulder_pitch: 0.3639, l_shoulder_roll: 0.3314, l_elbow: 0.7124, r_shoulder_pitch: 0.3991, r_shoulder_roll: -0.3022, r_elbow: 1.094, l_hip_yaw: -0.0152,
    l_hip_roll: -0.0367, l_hip_pitch: 0.6875, l_knee: 0.6076, l_ankle_pitch: 0.033, l_ankle_roll: 0.0439, r_hip_yaw: -0.0041, r_hip_roll: 0.0614, r_hip_pitch: 0.248, r_knee: 0.684, r_ankle_pitch: 0.549,
    r_ankle_roll: -0.0548}
- beat: 9.375
  pose: {head_pan: -0.0546, head_tilt: -0.0491, l_shoulder_pitch: 0.4894, l_shoulder_roll: 0.4225, l_elbow: 0.7958, r_shoulder_pitch: 0.5485, r_shoulder_roll: -0.2525, r_elbow: 1.1211, l_hip_yaw: -0.0269,
    l_hip_roll: -0.0424, l_hip_pitch: 0.6793, l_knee: 0.5996, l_ankle_pitch: 0.0247, l_ankle_roll: 0.0429, r_hip_yaw: -0.0166, r_hip_roll: 0.0559, r_hip_pitch: 0.2468, r_knee: 0.6988, r_ankle_pitch: 0.5565,
    r_ankle_roll: -0.0558}
- beat: 9.5
  pose: {head_pan: -0.047, head_tilt: -0.0686, l_shoulder_pitch: 0.6672, l_shoulder_roll: 0.5354, l_elbow: 0.8736, r_shoulder_pitch: 0.6915, r_shoulder_roll: -0.2286, r_elbow: 1.2509, l_hip_yaw: -0.026,
    l_hip_roll: -0.0401, l_hip_pitch: 0.6785, l_knee: 0.5944, l_ankle_pitch: 0.0177, l_ankle_roll: 0.0396, r_hip_yaw: -0.0159, r_hip_roll: 0.0582, r_hip_pitch: 0.2527, r_knee: 0.7066, r_ankle_pitch: 0.5558,
    r_ankle_roll: -0.0593}
- beat: 9.625
  pose: {head_pan: -0.0418, head_tilt: -0.0737, l_shoulder_pitch: 0.8103, l_shoulder_roll: 0.615, l_elbow: 0.9217, r_shoulder_pitch: 0.7221, r_shoulder_roll: -0.2585, r_elbow: 1.4382, l_hip_yaw: -0.0114,
    l_hip_roll: -0.0366, l_hip_pitch: 0.6805, l_knee: 0.5943, l_ankle_pitch: 0.0175, l_ankle_roll: 0.0376, r_hip_yaw: -0.0012, r_hip_roll: 0.0617, r_hip_pitch: 0.2595, r_knee: 0.7056, r_ankle_pitch: 0.55,
    r_ankle_roll: -0.0612}
- beat: 9.75
  pose: {head_pan: -0.0377, head_tilt: -0.0685, l_shoulder_pitch: 0.8545, l_shoulder_roll: 0.6459, l_elbow: 0.9782, r_shoulder_pitch: 0.6599, r_shoulder_roll: -0.3124, r_elbow: 1.5924, l_hip_yaw: 0.0008,
    l_hip_roll: -0.0355, l_hip_pitch: 0.6794, l_knee: 0.5991, l_ankle_pitch: 0.0234, l_ankle_roll: 0.0376, r_hip_yaw: 0.011, r_hip_roll: 0.0627, r_hip_pitch: 0.2579, r_knee: 0.7006, r_ankle_pitch: 0.5465,
    r_ankle_roll: -0.0611}
- beat: 9.875
  pose: {head_pan: -0.0353, head_tilt: -0.0614, l_shoulder_pitch: 0.8478, l_shoulder_roll: 0.6527, l_elbow: 1.0301, r_shoulder_pitch: 0.5955, r_shoulder_roll: -0.3514, r_elbow: 1.6843, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0342, l_hip_pitch: 0.6784, l_knee: 0.604, l_ankle_pitch: 0.0287, l_ankle_roll: 0.0377, r_hip_yaw: 0.0164, r_hip_roll: 0.0639, r_hip_pitch: 0.2539, r_knee: 0.6957, r_ankle_pitch: 0.545,
    r_ankle_roll: -0.061}
- beat: 10
  pose: {head_pan: -0.0339, head_tilt: -0.0562, l_shoulder_pitch: 0.828, l_shoulder_roll: 0.6498, l_elbow: 1.0669, r_shoulder_pitch: 0.5491, r_shoulder_roll: -0.3736, r_elbow: 1.7286, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0328, l_hip_pitch: 0.6781, l_knee: 0.6077, l_ankle_pitch: 0.0322, l_ankle_roll: 0.0376, r_hip_yaw: 0.0178, r_hip_roll: 0.0654, r_hip_pitch: 0.2504, r_knee: 0.6921, r_ankle_pitch: 0.5444,
    r_ankle_roll: -0.0611}
- beat: 10.125
  pose: {head_pan: -0.0326, head_tilt: -0.0511, l_shoulder_pitch: 0.801, l_shoulder_roll: 0.6431, l_elbow: 1.1049, r_shoulder_pitch: 0.4996, r_shoulder_roll: -0.3945, r_elbow: 1.7633, l_hip_yaw: 0.0083,
    l_hip_roll: -0.0311, l_hip_pitch: 0.6777, l_knee: 0.6118, l_ankle_pitch: 0.0358, l_ankle_roll: 0.0375, r_hip_yaw: 0.0183, r_hip_roll: 0.067, r_hip_pitch: 0.2461, r_knee: 0.6882, r_ankle_pitch: 0.544,
    r_ankle_roll: -0.0612}
- beat: 10.25
  pose: {head_pan: -0.0301, head_tilt: -0.0438, l_shoulder_pitch: 0.7352, l_shoulder_roll: 0.6206, l_elbow: 1.1692, r_shoulder_pitch: 0.4086, r_shoulder_roll: -0.4242, r_elbow: 1.7865, l_hip_yaw: 0.007,
    l_hip_roll: -0.0284, l_hip_pitch: 0.6764, l_knee: 0.6196, l_ankle_pitch: 0.0427, l_ankle_roll: 0.0375, r_hip_yaw: 0.0168, r_hip_roll: 0.0697, r_hip_pitch: 0.2369, r_knee: 0.6814, r_ankle_pitch: 0.5442,
    r_ankle_roll: -0.0612}
- beat: 10.375
  pose: {head_pan: -0.0263, head_tilt: -0.0371, l_shoulder_pitch: 0.5974, l_shoulder_roll: 0.5639, l_elbow: 1.2513, r_shoulder_pitch: 0.2619, r_shoulder_roll: -0.4534, r_elbow: 1.7373, l_hip_yaw: 0.0043,
    l_hip_roll: -0.0264, l_hip_pitch: 0.6723, l_knee: 0.6325, l_ankle_pitch: 0.0547, l_ankle_roll: 0.0384, r_hip_yaw: 0.0136, r_hip_roll: 0.0718, r_hip_pitch: 0.2202, r_knee: 0.6717, r_ankle_pitch: 0.5462,
    r_ankle_roll: -0.0602}
- beat: 10.5
  pose: {head_pan: -0.0244, head_tilt: -0.0357, l_shoulder_pitch: 0.4032, l_shoulder_roll: 0.4557, l_elbow: 1.3056, r_shoulder_pitch: 0.1231, r_shoulder_roll: -0.4634, r_elbow: 1.6401, l_hip_yaw: 0.0119,
    l_hip_roll: -0.0261, l_hip_pitch: 0.6707, l_knee: 0.6434, l_ankle_pitch: 0.0667, l_ankle_roll: 0.0407, r_hip_yaw: 0.0211, r_hip_roll: 0.072, r_hip_pitch: 0.2108, r_knee: 0.6617, r_ankle_pitch: 0.5451,
    r_ankle_roll: -0.0578}
- beat: 10.625
  pose: {head_pan: -0.0258, head_tilt: -0.0407, l_shoulder_pitch: 0.2081, l_shoulder_roll: 0.3047, l_elbow: 1.3315, r_shoulder_pitch: 0.0765, r_shoulder_roll: -0.4629, r_elbow: 1.6082, l_hip_yaw: 0.0326,
    l_hip_roll: -0.0284, l_hip_pitch: 0.674, l_knee: 0.6462, l_ankle_pitch: 0.0732, l_ankle_roll: 0.0442, r_hip_yaw: 0.0425, r_hip_roll: 0.0693, r_hip_pitch: 0.2173, r_knee: 0.6551, r_ankle_pitch: 0.5391,
    r_ankle_roll: -0.054}
- beat: 10.75
  pose: {head_pan: -0.0296, head_tilt: -0.0459, l_shoulder_pitch: 0.067, l_shoulder_roll: 0.1889, l_elbow: 1.337, r_shoulder_pitch: 0.0721, r_shoulder_roll: -0.4578, r_elbow: 1.597, l_hip_yaw: 0.0441, l_hip_roll: -0.03,
    l_hip_pitch: 0.6765, l_knee: 0.6484, l_ankle_pitch: 0.0776, l_ankle_roll: 0.0466, r_hip_yaw: 0.0544, r_hip_roll: 0.0675, r_hip_pitch: 0.2206, r_knee: 0.6505, r_ankle_pitch: 0.5357, r_ankle_roll: -0.0514}
- beat: 10.875
  pose: {head_pan: -0.0329, head_tilt: -0.0469, l_shoulder_pitch: 0.0014, l_shoulder_roll: 0.1357, l_elbow: 1.3348, r_shoulder_pitch: 0.0706, r_shoulder_roll: -0.4545, r_elbow: 1.5846, l_hip_yaw: 0.0449,
    l_hip_roll: -0.0289, l_hip_pitch: 0.679, l_knee: 0.6503, l_ankle_pitch: 0.0792, l_ankle_roll: 0.0471, r_hip_yaw: 0.0555, r_hip_roll: 0.0685, r_hip_pitch: 0.221, r_knee: 0.6474, r_ankle_pitch: 0.5346,
    r_ankle_roll: -0.0508}
- beat: 11
  pose: {head_pan: -0.0348, head_tilt: -0.0462, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.1158, l_elbow: 1.3315, r_shoulder_pitch: 0.07, r_shoulder_roll: -0.4541, r_elbow: 1.5776, l_hip_yaw: 0.0427,
    l_hip_roll: -0.0273, l_hip_pitch: 0.6815, l_knee: 0.6507, l_ankle_pitch: 0.0789, l_ankle_roll: 0.047, r_hip_yaw: 0.0535, r_hip_roll: 0.0701, r_hip_pitch: 0.2217, r_knee: 0.6457, r_ankle_pitch: 0.5339,
    r_ankle_roll: -0.051}
- beat: 11.125
  pose: {head_pan: -0.0365, head_tilt: -0.0449, l_shoulder_pitch: -0.0345, l_shoulder_roll: 0.1027, l_elbow: 1.3271, r_shoulder_pitch: 0.0698, r_shoulder_roll: -0.455, r_elbow: 1.5716, l_hip_yaw: 0.0392,
    l_hip_roll: -0.0251, l_hip_pitch: 0.6847, l_knee: 0.6507, l_ankle_pitch: 0.0776, l_ankle_roll: 0.0465, r_hip_yaw: 0.0501, r_hip_roll: 0.0723, r_hip_pitch: 0.2229, r_knee: 0.6443, r_ankle_pitch: 0.5333,
    r_ankle_roll: -0.0515}
- beat: 11.25
  pose: {head_pan: -0.0378, head_tilt: -0.0415, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1032, l_elbow: 1.3155, r_shoulder_pitch: 0.072, r_shoulder_roll: -0.4618, r_elbow: 1.5685, l_hip_yaw: 0.0288,
    l_hip_roll: -0.0202, l_hip_pitch: 0.6922, l_knee: 0.648, l_ankle_pitch: 0.0719, l_ankle_roll: 0.045, r_hip_yaw: 0.0402, r_hip_roll: 0.0773, r_hip_pitch: 0.2274, r_knee: 0.6431, r_ankle_pitch: 0.5321,
    r_ankle_roll: -0.0531}
- beat: 11.375
  pose: {head_pan: -0.0363, head_tilt: -0.0366, l_shoulder_pitch: 0.0324, l_shoulder_roll: 0.1358, l_elbow: 1.2921, r_shoulder_pitch: 0.0806, r_shoulder_roll: -0.4802, r_elbow: 1.5739, l_hip_yaw: 0.0051,
    l_hip_roll: -0.0113, l_hip_pitch: 0.7057, l_knee: 0.6401, l_ankle_pitch: 0.0582, l_ankle_roll: 0.0416, r_hip_yaw: 0.0173, r_hip_roll: 0.0861, r_hip_pitch: 0.2367, r_knee: 0.6439, r_ankle_pitch: 0.5314,
    r_ankle_roll: -0.0566}
- beat: 11.5
  pose: {head_pan: -0.0291, head_tilt: -0.035, l_shoulder_pitch: 0.117, l_shoulder_roll: 0.1933, l_elbow: 1.2643, r_shoulder_pitch: 0.0992, r_shoulder_roll: -0.5075, r_elbow: 1.5777, l_hip_yaw: -0.0299,
    l_hip_roll: -0.0042, l_hip_pitch: 0.7153, l_knee: 0.631, l_ankle_pitch: 0.043, l_ankle_roll: 0.0383, r_hip_yaw: -0.0174, r_hip_roll: 0.0932, r_hip_pitch: 0.2403, r_knee: 0.6482, r_ankle_pitch: 0.5357,
    r_ankle_roll: -0.0598}
- beat: 11.625
  pose: {head_pan: -0.0172, head_tilt: -0.0406, l_shoulder_pitch: 0.1669, l_shoulder_roll: 0.2344, l_elbow: 1.2445, r_shoulder_pitch: 0.1318, r_shoulder_roll: -0.5256, r_elbow: 1.5674, l_hip_yaw: -0.0589,
    l_hip_roll: -0.0056, l_hip_pitch: 0.712, l_knee: 0.6276, l_ankle_pitch: 0.037, l_ankle_roll: 0.038, r_hip_yaw: -0.047, r_hip_roll: 0.0916, r_hip_pitch: 0.2313, r_knee: 0.6546, r_ankle_pitch: 0.5452,
    r_ankle_roll: -0.06}
- beat: 11.75
  pose: {head_pan: -0.0044, head_tilt: -0.0521, l_shoulder_pitch: 0.1698, l_shoulder_roll: 0.2461, l_elbow: 1.2368, r_shoulder_pitch: 0.1587, r_shoulder_roll: -0.522, r_elbow: 1.5519, l_hip_yaw: -0.0745,
    l_hip_roll: -0.0124, l_hip_pitch: 0.7035, l_knee: 0.6273, l_ankle_pitch: 0.0374, l_ankle_roll: 0.0398, r_hip_yaw: -0.0634, r_hip_roll: 0.0848, r_hip_pitch: 0.22, r_knee: 0.66, r_ankle_pitch: 0.554,
    r_ankle_roll: -0.058}
- beat: 11.875
  pose: {head_pan: 0.0035, head_tilt: -0.0617, l_shoulder_pitch: 0.1596, l_shoulder_roll: 0.2431, l_elbow: 1.2337, r_shoulder_pitch: 0.167, r_shoulder_roll: -0.513, r_elbow: 1.5438, l_hip_yaw: -0.083, l_hip_roll: -0.0177,
    l_hip_pitch: 0.6981, l_knee: 0.627, l_ankle_pitch: 0.038, l_ankle_roll: 0.0414, r_hip_yaw: -0.0724, r_hip_roll: 0.0794, r_hip_pitch: 0.2134, r_knee: 0.6635, r_ankle_pitch: 0.5595, r_ankle_roll: -0.0563}
- beat: 12
  pose: {head_pan: 0.0077, head_tilt: -0.0673, l_shoulder_pitch: 0.1528, l_shoulder_roll: 0.2381, l_elbow: 1.2316, r_shoulder_pitch: 0.1677, r_shoulder_roll: -0.5067, r_elbow: 1.5405, l_hip_yaw: -0.0886,
    l_hip_roll: -0.0204, l_hip_pitch: 0.6957, l_knee: 0.6264, l_ankle_pitch: 0.0378, l_ankle_roll: 0.0423, r_hip_yaw: -0.0781, r_hip_roll: 0.0766, r_hip_pitch: 0.2102, r_knee: 0.6653, r_ankle_pitch: 0.5625,
    r_ankle_roll: -0.0553}
- beat: 12.125
  pose: {head_pan: 0.011, head_tilt: -0.0723, l_shoulder_pitch: 0.147, l_shoulder_roll: 0.2307, l_elbow: 1.2292, r_shoulder_pitch: 0.1643, r_shoulder_roll: -0.5004, r_elbow: 1.5386, l_hip_yaw: -0.095, l_hip_roll: -0.0223,
    l_hip_pitch: 0.6944, l_knee: 0.6257, l_ankle_pitch: 0.0371, l_ankle_roll: 0.0428, r_hip_yaw: -0.0847, r_hip_roll: 0.0746, r_hip_pitch: 0.2077, r_knee: 0.6668, r_ankle_pitch: 0.5652, r_ankle_roll: -0.0546}
- beat: 12.25
  pose: {head_pan: 0.0153, head_tilt: -0.0783, l_shoulder_pitch: 0.1409, l_shoulder_roll: 0.2157, l_elbow: 1.2253, r_shoulder_pitch: 0.1531, r_shoulder_roll: -0.4915, r_elbow: 1.5372, l_hip_yaw: -0.1078,
    l_hip_roll: -0.0227, l_hip_pitch: 0.6948, l_knee: 0.6246, l_ankle_pitch: 0.035, l_ankle_roll: 0.0429, r_hip_yaw: -0.0976, r_hip_roll: 0.0738, r_hip_pitch: 0.2046, r_knee: 0.668, r_ankle_pitch: 0.5688,
    r_ankle_roll: -0.0541}
- beat: 12.375
  pose: {head_pan: 0.0214, head_tilt: -0.0816, l_shoulder_pitch: 0.1371, l_shoulder_roll: 0.195, l_elbow: 1.2235, r_shoulder_pitch: 0.1333, r_shoulder_roll: -0.4867, r_elbow: 1.5374, l_hip_yaw: -0.1294,
    l_hip_roll: -0.0163, l_hip_pitch: 0.7006, l_knee: 0.6246, l_ankle_pitch: 0.0306, l_ankle_roll: 0.0407, r_hip_yaw: -0.1191, r_hip_roll: 0.0793, r_hip_pitch: 0.2015, r_knee: 0.6661, r_ankle_pitch: 0.5714,
    r_ankle_roll: -0.0555}
- beat: 12.5
  pose: {head_pan: 0.0327, head_tilt: -0.0793, l_shoulder_pitch: 0.127, l_shoulder_roll: 0.1834, l_elbow: 1.2307, r_shoulder_pitch: 0.129, r_shoulder_roll: -0.5003, r_elbow: 1.5429, l_hip_yaw: -0.147, l_hip_roll: -0.0053,
    l_hip_pitch: 0.711, l_knee: 0.6236, l_ankle_pitch: 0.0244, l_ankle_roll: 0.037, r_hip_yaw: -0.1364, r_hip_roll: 0.0894, r_hip_pitch: 0.204, r_knee: 0.6622, r_ankle_pitch: 0.5704, r_ankle_roll: -0.0583}
- beat: 12.625
  pose: {head_pan: 0.0423, head_tilt: -0.0703, l_shoulder_pitch: 0.1213, l_shoulder_roll: 0.1859, l_elbow: 1.2378, r_shoulder_pitch: 0.1517, r_shoulder_roll: -0.528, r_elbow: 1.5559, l_hip_yaw: -0.1497,
    l_hip_roll: 0.0045, l_hip_pitch: 0.7245, l_knee: 0.6159, l_ankle_pitch: 0.0144, l_ankle_roll: 0.0338, r_hip_yaw: -0.138, r_hip_roll: 0.0988, r_hip_pitch: 0.2202, r_knee: 0.6614, r_ankle_pitch: 0.5648,
    r_ankle_roll: -0.0612}
- beat: 12.75
  pose: {head_pan: 0.045, head_tilt: -0.0631, l_shoulder_pitch: 0.1302, l_shoulder_roll: 0.1914, l_elbow: 1.2316, r_shoulder_pitch: 0.1757, r_shoulder_roll: -0.5439, r_elbow: 1.5597, l_hip_yaw: -0.1448,
    l_hip_roll: 0.0111, l_hip_pitch: 0.7359, l_knee: 0.6069, l_ankle_pitch: 0.005, l_ankle_roll: 0.0318, r_hip_yaw: -0.132, r_hip_roll: 0.1053, r_hip_pitch: 0.2386, r_knee: 0.6625, r_ankle_pitch: 0.5586,
    r_ankle_roll: -0.0633}
- beat: 12.875
  pose: {head_pan: 0.0446, head_tilt: -0.0607, l_shoulder_pitch: 0.1363, l_shoulder_roll: 0.1945, l_elbow: 1.224, r_shoulder_pitch: 0.1848, r_shoulder_roll: -0.5459, r_elbow: 1.5576, l_hip_yaw: -0.1388,
    l_hip_roll: 0.0141, l_hip_pitch: 0.7411, l_knee: 0.6033, l_ankle_pitch: 0.0015, l_ankle_roll: 0.0308, r_hip_yaw: -0.1255, r_hip_roll: 0.1084, r_hip_pitch: 0.2478, r_knee: 0.6624, r_ankle_pitch: 0.5547,
    r_ankle_roll: -0.0644}
- beat: 13
  pose: {head_pan: 0.0441, head_tilt: -0.0599, l_shoulder_pitch: 0.1384, l_shoulder_roll: 0.1964, l_elbow: 1.2197, r_shoulder_pitch: 0.1869, r_shoulder_roll: -0.5446, r_elbow: 1.5559, l_hip_yaw: -0.1345,
    l_hip_roll: 0.0156, l_hip_pitch: 0.7433, l_knee: 0.6026, l_ankle_pitch: 0.0008, l_ankle_roll: 0.0303, r_hip_yaw: -0.121, r_hip_roll: 0.1101, r_hip_pitch: 0.2515, r_knee: 0.6616, r_ankle_pitch: 0.5524,
    r_ankle_roll: -0.0651}
- beat: 13.125
  pose: {head_pan: 0.0433, head_tilt: -0.0594, l_shoulder_pitch: 0.1388, l_shoulder_roll: 0.199, l_elbow: 1.2165, r_shoulder_pitch: 0.1851, r_shoulder_roll: -0.5409, r_elbow: 1.555, l_hip_yaw: -0.1295,
    l_hip_roll: 0.0173, l_hip_pitch: 0.7445, l_knee: 0.6038, l_ankle_pitch: 0.0017, l_ankle_roll: 0.0297, r_hip_yaw: -0.1159, r_hip_roll: 0.1119, r_hip_pitch: 0.253, r_knee: 0.6598, r_ankle_pitch: 0.5501,
    r_ankle_roll: -0.0658}
- beat: 13.25
  pose: {head_pan: 0.0421, head_tilt: -0.0586, l_shoulder_pitch: 0.1391, l_shoulder_roll: 0.2052, l_elbow: 1.212, r_shoulder_pitch: 0.1776, r_shoulder_roll: -0.5315, r_elbow: 1.5542, l_hip_yaw: -0.1206,
    l_hip_roll: 0.0211, l_hip_pitch: 0.746, l_knee: 0.6081, l_ankle_pitch: 0.0051, l_ankle_roll: 0.0284, r_hip_yaw: -0.1068, r_hip_roll: 0.116, r_hip_pitch: 0.2531, r_knee: 0.6552, r_ankle_pitch: 0.5461,
    r_ankle_roll: -0.0674}
- beat: 13.375
  pose: {head_pan: 0.0403, head_tilt: -0.058, l_shoulder_pitch: 0.1433, l_shoulder_roll: 0.2182, l_elbow: 1.2039, r_shoulder_pitch: 0.1521, r_shoulder_roll: -0.5074, r_elbow: 1.5514, l_hip_yaw: -0.1075,
    l_hip_roll: 0.03, l_hip_pitch: 0.7469, l_knee: 0.621, l_ankle_pitch: 0.0148, l_ankle_roll: 0.0251, r_hip_yaw: -0.0939, r_hip_roll: 0.1251, r_hip_pitch: 0.2464, r_knee: 0.6444, r_ankle_pitch: 0.5399,
    r_ankle_roll: -0.0709}
- beat: 13.5
  pose: {head_pan: 0.0386, head_tilt: -0.062, l_shoulder_pitch: 0.1433, l_shoulder_roll: 0.2259, l_elbow: 1.1968, r_shoulder_pitch: 0.1029, r_shoulder_roll: -0.471, r_elbow: 1.5424, l_hip_yaw: -0.0932,
    l_hip_roll: 0.0402, l_hip_pitch: 0.7427, l_knee: 0.6447, l_ankle_pitch: 0.0336, l_ankle_roll: 0.0214, r_hip_yaw: -0.0805, r_hip_roll: 0.1356, r_hip_pitch: 0.227, r_knee: 0.6294, r_ankle_pitch: 0.535,
    r_ankle_roll: -0.0749}
- beat: 13.625
  pose: {head_pan: 0.0355, head_tilt: -0.0668, l_shoulder_pitch: 0.1225, l_shoulder_roll: 0.2227, l_elbow: 1.2011, r_shoulder_pitch: 0.0686, r_shoulder_roll: -0.4421, r_elbow: 1.5371, l_hip_yaw: -0.0692,
    l_hip_roll: 0.0459, l_hip_pitch: 0.736, l_knee: 0.6674, l_ankle_pitch: 0.0539, l_ankle_roll: 0.0195, r_hip_yaw: -0.0573, r_hip_roll: 0.1418, r_hip_pitch: 0.2108, r_knee: 0.6171, r_ankle_pitch: 0.5299,
    r_ankle_roll: -0.0771}
- beat: 13.75
  pose: {head_pan: 0.0319, head_tilt: -0.065, l_shoulder_pitch: 0.1008, l_shoulder_roll: 0.2197, l_elbow: 1.2013, r_shoulder_pitch: 0.0697, r_shoulder_roll: -0.4328, r_elbow: 1.5404, l_hip_yaw: -0.0377,
    l_hip_roll: 0.0429, l_hip_pitch: 0.7307, l_knee: 0.6746, l_ankle_pitch: 0.0646, l_ankle_roll: 0.0208, r_hip_yaw: -0.0259, r_hip_roll: 0.1392, r_hip_pitch: 0.2115, r_knee: 0.6137, r_ankle_pitch: 0.5239,
    r_ankle_roll: -0.0763}
- beat: 13.875
  pose: {head_pan: 0.0282, head_tilt: -0.0615, l_shoulder_pitch: 0.0899, l_shoulder_roll: 0.2196, l_elbow: 1.1963, r_shoulder_pitch: 0.0755, r_shoulder_roll: -0.4324, r_elbow: 1.5441, l_hip_yaw: -0.0146,
    l_hip_roll: 0.0371, l_hip_pitch: 0.726, l_knee: 0.6749, l_ankle_pitch: 0.0694, l_ankle_roll: 0.0229, r_hip_yaw: -0.0029, r_hip_roll: 0.1337, r_hip_pitch: 0.2156, r_knee: 0.6144, r_ankle_pitch: 0.5203,
    r_ankle_roll: -0.0744}
- beat: 14
  pose: {head_pan: 0.0246, head_tilt: -0.0589, l_shoulder_pitch: 0.0858, l_shoulder_roll: 0.2203, l_elbow: 1.1912, r_shoulder_pitch: 0.0763, r_shoulder_roll: -0.4335, r_elbow: 1.5459, l_hip_yaw: -0.0014,
    l_hip_roll: 0.0326, l_hip_pitch: 0.7224, l_knee: 0.6744, l_ankle_pitch: 0.0721, l_ankle_roll: 0.0245, r_hip_yaw: 0.0103, r_hip_roll: 0.1293, r_hip_pitch: 0.2177, r_knee: 0.6157, r_ankle_pitch: 0.5189,
    r_ankle_roll: -0.0729}
- beat: 14.125
  pose: {head_pan: 0.02, head_tilt: -0.0562, l_shoulder_pitch: 0.0829, l_shoulder_roll: 0.221, l_elbow: 1.1862, r_shoulder_pitch: 0.0739, r_shoulder_roll: -0.4352, r_elbow: 1.5475, l_hip_yaw: 0.011, l_hip_roll: 0.0277,
    l_hip_pitch: 0.7182, l_knee: 0.674, l_ankle_pitch: 0.0749, l_ankle_roll: 0.0262, r_hip_yaw: 0.0226, r_hip_roll: 0.1245, r_hip_pitch: 0.2191, r_knee: 0.6171, r_ankle_pitch: 0.518, r_ankle_roll: -0.0712}
- beat: 14.25
  pose: {head_pan: 0.0094, head_tilt: -0.051, l_shoulder_pitch: 0.0801, l_shoulder_roll: 0.222, l_elbow: 1.1798, r_shoulder_pitch: 0.063, r_shoulder_roll: -0.4405, r_elbow: 1.5508, l_hip_yaw: 0.0298, l_hip_roll: 0.0187,
    l_hip_pitch: 0.7097, l_knee: 0.6735, l_ankle_pitch: 0.0801, l_ankle_roll: 0.0293, r_hip_yaw: 0.0412, r_hip_roll: 0.1155, r_hip_pitch: 0.2195, r_knee: 0.6202, r_ankle_pitch: 0.5179, r_ankle_roll: -0.0681}
- beat: 14.375
  pose: {head_pan: -0.0129, head_tilt: -0.0417, l_shoulder_pitch: 0.0796, l_shoulder_roll: 0.2232, l_elbow: 1.1835, r_shoulder_pitch: 0.0365, r_shoulder_roll: -0.4557, r_elbow: 1.5604, l_hip_yaw: 0.0548,
    l_hip_roll: 0.0024, l_hip_pitch: 0.6943, l_knee: 0.6714, l_ankle_pitch: 0.0877, l_ankle_roll: 0.0349, r_hip_yaw: 0.0656, r_hip_roll: 0.0991, r_hip_pitch: 0.2179, r_knee: 0.627, r_ankle_pitch: 0.5202,
    r_ankle_roll: -0.0623}
- beat: 14.5
  pose: {head_pan: -0.041, head_tilt: -0.0336, l_shoulder_pitch: 0.093, l_shoulder_roll: 0.2316, l_elbow: 1.2044, r_shoulder_pitch: 0.0103, r_shoulder_roll: -0.4772, r_elbow: 1.5749, l_hip_yaw: 0.0797,
    l_hip_roll: -0.0199, l_hip_pitch: 0.676, l_knee: 0.6631, l_ankle_pitch: 0.0921, l_ankle_roll: 0.0424, r_hip_yaw: 0.0899, r_hip_roll: 0.0764, r_hip_pitch: 0.2195, r_knee: 0.6392, r_ankle_pitch: 0.5249,
    r_ankle_roll: -0.0544}
- beat: 14.625
  pose: {head_pan: -0.0575, head_tilt: -0.0359, l_shoulder_pitch: 0.1181, l_shoulder_roll: 0.2471, l_elbow: 1.2261, r_shoulder_pitch: 0.0013, r_shoulder_roll: -0.4866, r_elbow: 1.5816, l_hip_yaw: 0.096,
    l_hip_roll: -0.0408, l_hip_pitch: 0.6613, l_knee: 0.6514, l_ankle_pitch: 0.0914, l_ankle_roll: 0.0492, r_hip_yaw: 0.1057, r_hip_roll: 0.0551, r_hip_pitch: 0.224, r_knee: 0.653, r_ankle_pitch: 0.5304,
    r_ankle_roll: -0.0473}
- beat: 14.75
  pose: {head_pan: -0.0615, head_tilt: -0.0424, l_shoulder_pitch: 0.1303, l_shoulder_roll: 0.2534, l_elbow: 1.242, r_shoulder_pitch: 0.007, r_shoulder_roll: -0.4894, r_elbow: 1.5853, l_hip_yaw: 0.101, l_hip_roll: -0.0553,
    l_hip_pitch: 0.6495, l_knee: 0.6447, l_ankle_pitch: 0.0914, l_ankle_roll: 0.0539, r_hip_yaw: 0.1102, r_hip_roll: 0.0406, r_hip_pitch: 0.2227, r_knee: 0.6633, r_ankle_pitch: 0.5368, r_ankle_roll: -0.0424}
- beat: 14.875
  pose: {head_pan: -0.0614, head_tilt: -0.0471, l_shoulder_pitch: 0.1337, l_shoulder_roll: 0.2534, l_elbow: 1.2464, r_shoulder_pitch: 0.0134, r_shoulder_roll: -0.4874, r_elbow: 1.585, l_hip_yaw: 0.0994,
    l_hip_roll: -0.0626, l_hip_pitch: 0.6421, l_knee: 0.6426, l_ankle_pitch: 0.0922, l_ankle_roll: 0.0563, r_hip_yaw: 0.1082, r_hip_roll: 0.0333, r_hip_pitch: 0.2184, r_knee: 0.6687, r_ankle_pitch: 0.5418,
    r_ankle_roll: -0.04}
- beat: 15
  pose: {head_pan: -0.0606, head_tilt: -0.0498, l_shoulder_pitch: 0.1356, l_shoulder_roll: 0.2522, l_elbow: 1.2444, r_shoulder_pitch: 0.0158, r_shoulder_roll: -0.483, r_elbow: 1.5824, l_hip_yaw: 0.0955,
    l_hip_roll: -0.0658, l_hip_pitch: 0.6385, l_knee: 0.642, l_ankle_pitch: 0.0925, l_ankle_roll: 0.0574, r_hip_yaw: 0.1041, r_hip_roll: 0.0303, r_hip_pitch: 0.2149, r_knee: 0.6711, r_ankle_pitch: 0.545,
    r_ankle_roll: -0.0391}
- beat: 15.125
  pose: {head_pan: -0.0595, head_tilt: -0.0523, l_shoulder_pitch: 0.1379, l_shoulder_roll: 0.2506, l_elbow: 1.2401, r_shoulder_pitch: 0.017, r_shoulder_roll: -0.477, r_elbow: 1.5787, l_hip_yaw: 0.0899,
    l_hip_roll: -0.0683, l_hip_pitch: 0.6356, l_knee: 0.6417, l_ankle_pitch: 0.0925, l_ankle_roll: 0.0582, r_hip_yaw: 0.0982, r_hip_roll: 0.0281, r_hip_pitch: 0.2111, r_knee: 0.6732, r_ankle_pitch: 0.5483,
    r_ankle_roll: -0.0385}
- beat: 15.25
  pose: {head_pan: -0.0572, head_tilt: -0.0551, l_shoulder_pitch: 0.1443, l_shoulder_roll: 0.246, l_elbow: 1.2274, r_shoulder_pitch: 0.014, r_shoulder_roll: -0.4627, r_elbow: 1.5702, l_hip_yaw: 0.074, l_hip_roll: -0.0699,
    l_hip_pitch: 0.6341, l_knee: 0.641, l_ankle_pitch: 0.0905, l_ankle_roll: 0.0587, r_hip_yaw: 0.0821, r_hip_roll: 0.027, r_hip_pitch: 0.2052, r_knee: 0.6753, r_ankle_pitch: 0.5536, r_ankle_roll: -0.0385}
- beat: 15.375
  pose: {head_pan: -0.0532, head_tilt: -0.0549, l_shoulder_pitch: 0.1576, l_shoulder_roll: 0.2345, l_elbow: 1.2086, r_shoulder_pitch: 0.0029, r_shoulder_roll: -0.4416, r_elbow: 1.5593, l_hip_yaw: 0.037,
    l_hip_roll: -0.0665, l_hip_pitch: 0.6394, l_knee: 0.6399, l_ankle_pitch: 0.0834, l_ankle_roll: 0.0576, r_hip_yaw: 0.0451, r_hip_roll: 0.0312, r_hip_pitch: 0.1977, r_knee: 0.6755, r_ankle_pitch: 0.5606,
    r_ankle_roll: -0.0405}
- beat: 15.5
  pose: {head_pan: -0.0452, head_tilt: -0.0498, l_shoulder_pitch: 0.1677, l_shoulder_roll: 0.2238, l_elbow: 1.2004, r_shoulder_pitch: -0.0098, r_shoulder_roll: -0.4351, r_elbow: 1.5577, l_hip_yaw: -0.0183,
    l_hip_roll: -0.0517, l_hip_pitch: 0.6545, l_knee: 0.6425, l_ankle_pitch: 0.0732, l_ankle_roll: 0.0527, r_hip_yaw: -0.0099, r_hip_roll: 0.0465, r_hip_pitch: 0.188, r_knee: 0.6691, r_ankle_pitch: 0.5662,
    r_ankle_roll: -0.0458}
- beat: 15.625
  pose: {head_pan: -0.0326, head_tilt: -0.0416, l_shoulder_pitch: 0.1643, l_shoulder_roll: 0.2294, l_elbow: 1.201, r_shoulder_pitch: -0.0124, r_shoulder_roll: -0.4484, r_elbow: 1.5667, l_hip_yaw: -0.0635,
    l_hip_roll: -0.0324, l_hip_pitch: 0.6713, l_knee: 0.6474, l_ankle_pitch: 0.065, l_ankle_roll: 0.0461, r_hip_yaw: -0.0548, r_hip_roll: 0.0654, r_hip_pitch: 0.1809, r_knee: 0.6595, r_ankle_pitch: 0.5676,
    r_ankle_roll: -0.0522}
- beat: 15.75
  pose: {head_pan: -0.0225, head_tilt: -0.034, l_shoulder_pitch: 0.1665, l_shoulder_roll: 0.2413, l_elbow: 1.198, r_shoulder_pitch: -0.0076, r_shoulder_roll: -0.4658, r_elbow: 1.5783, l_hip_yaw: -0.0876,
    l_hip_roll: -0.0182, l_hip_pitch: 0.6841, l_knee: 0.6492, l_ankle_pitch: 0.0587, l_ankle_roll: 0.041, r_hip_yaw: -0.0784, r_hip_roll: 0.079, r_hip_pitch: 0.1808, r_knee: 0.6532, r_ankle_pitch: 0.5663,
    r_ankle_roll: -0.0566}
- beat: 15.875
  pose: {head_pan: -0.0176, head_tilt: -0.0305, l_shoulder_pitch: 0.175, l_shoulder_roll: 0.2485, l_elbow: 1.1912, r_shoulder_pitch: -0.005, r_shoulder_roll: -0.4755, r_elbow: 1.5833, l_hip_yaw: -0.0985,
    l_hip_roll: -0.0109, l_hip_pitch: 0.6909, l_knee: 0.6491, l_ankle_pitch: 0.0548, l_ankle_roll: 0.0384, r_hip_yaw: -0.0891, r_hip_roll: 0.0858, r_hip_pitch: 0.1823, r_knee: 0.6506, r_ankle_pitch: 0.5653,
    r_ankle_roll: -0.0589}
- beat: 16
  pose: {head_pan: -0.0154, head_tilt: -0.0292, l_shoulder_pitch: 0.1812, l_shoulder_roll: 0.2518, l_elbow: 1.1863, r_shoulder_pitch: -0.0043, r_shoulder_roll: -0.4799, r_elbow: 1.5848, l_hip_yaw: -0.1035,
    l_hip_roll: -0.0077, l_hip_pitch: 0.694, l_knee: 0.6488, l_ankle_pitch: 0.0528, l_ankle_roll: 0.0372, r_hip_yaw: -0.094, r_hip_roll: 0.0889, r_hip_pitch: 0.1832, r_knee: 0.6496, r_ankle_pitch: 0.5648,
    r_ankle_roll: -0.0599}
