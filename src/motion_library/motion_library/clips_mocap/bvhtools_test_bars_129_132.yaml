# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_129_132
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 129-132, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0356, head_tilt: -0.0499, l_shoulder_pitch: 0.3753, l_shoulder_roll: 0.0332, l_elbow: 1.1868, r_shoulder_pitch: 0.76, r_shoulder_roll: 0.0972, r_elbow: 0.7131, l_hip_yaw: -0.0416,
    l_hip_roll: -0.0021, l_hip_pitch: 0.7092, l_knee: 0.6066, l_ankle_pitch: 0.0142, l_ankle_roll: 0.03, r_hip_yaw: -0.0301, r_hip_roll: 0.0955, r_hip_pitch: 0.2571, r_knee: 0.6785, r_ankle_pitch: 0.5387,
    r_ankle_roll: -0.0682}
- beat: 0.125
  pose: {head_pan: -0.0238, head_tilt: -0.0494, l_shoulder_pitch: 0.3722, l_shoulder_roll: 0.0444, l_elbow: 1.2002, r_shoulder_pitch: 0.7627, r_shoulder_roll: 0.1042, r_elbow: 0.7187, l_hip_yaw: -0.0411,
    l_hip_roll: -0.0054, l_hip_pitch: 0.707, l_knee: 0.6051, l_ankle_pitch: 0.0141, l_ankle_roll: 0.0308, r_hip_yaw: -0.0297, r_hip_roll: 0.0923, r_hip_pitch: 0.2571, r_knee: 0.6809, r_ankle_pitch: 0.5403,
    r_ankle_roll: -0.0676}
- beat: 0.25
  pose: {head_pan: -0.0084, head_tilt: -0.0544, l_shoulder_pitch: 0.3786, l_shoulder_roll: 0.0536, l_elbow: 1.2113, r_shoulder_pitch: 0.7713, r_shoulder_roll: 0.1097, r_elbow: 0.7261, l_hip_yaw: -0.0332,
    l_hip_roll: -0.0116, l_hip_pitch: 0.7056, l_knee: 0.5995, l_ankle_pitch: 0.0118, l_ankle_roll: 0.0327, r_hip_yaw: -0.0216, r_hip_roll: 0.0862, r_hip_pitch: 0.2643, r_knee: 0.6862, r_ankle_pitch: 0.5402,
    r_ankle_roll: -0.0657}
- beat: 0.375
  pose: {head_pan: 0.0071, head_tilt: -0.0667, l_shoulder_pitch: 0.3888, l_shoulder_roll: 0.0603, l_elbow: 1.2196, r_shoulder_pitch: 0.7799, r_shoulder_roll: 0.1122, r_elbow: 0.7345, l_hip_yaw: -0.0172,
    l_hip_roll: -0.0195, l_hip_pitch: 0.7048, l_knee: 0.5926, l_ankle_pitch: 0.0093, l_ankle_roll: 0.0355, r_hip_yaw: -0.0052, r_hip_roll: 0.0783, r_hip_pitch: 0.2761, r_knee: 0.6923, r_ankle_pitch: 0.538,
    r_ankle_roll: -0.063}
- beat: 0.5
  pose: {head_pan: 0.0184, head_tilt: -0.0821, l_shoulder_pitch: 0.3966, l_shoulder_roll: 0.0665, l_elbow: 1.2264, r_shoulder_pitch: 0.7843, r_shoulder_roll: 0.1126, r_elbow: 0.743, l_hip_yaw: 0.0072, l_hip_roll: -0.0268,
    l_hip_pitch: 0.7042, l_knee: 0.5875, l_ankle_pitch: 0.0089, l_ankle_roll: 0.0382, r_hip_yaw: 0.0195, r_hip_roll: 0.0709, r_hip_pitch: 0.2892, r_knee: 0.6961, r_ankle_pitch: 0.5328, r_ankle_roll: -0.0602}
- beat: 0.625
  pose: {head_pan: 0.0233, head_tilt: -0.0944, l_shoulder_pitch: 0.4017, l_shoulder_roll: 0.0712, l_elbow: 1.2287, r_shoulder_pitch: 0.7835, r_shoulder_roll: 0.1111, r_elbow: 0.7485, l_hip_yaw: 0.0383,
    l_hip_roll: -0.0313, l_hip_pitch: 0.7047, l_knee: 0.5856, l_ankle_pitch: 0.0112, l_ankle_roll: 0.0402, r_hip_yaw: 0.051, r_hip_roll: 0.0657, r_hip_pitch: 0.3021, r_knee: 0.696, r_ankle_pitch: 0.5244,
    r_ankle_roll: -0.0577}
- beat: 0.75
  pose: {head_pan: 0.0219, head_tilt: -0.1017, l_shoulder_pitch: 0.4038, l_shoulder_roll: 0.0711, l_elbow: 1.2221, r_shoulder_pitch: 0.7756, r_shoulder_roll: 0.1064, r_elbow: 0.7485, l_hip_yaw: 0.073, l_hip_roll: -0.0326,
    l_hip_pitch: 0.7058, l_knee: 0.5877, l_ankle_pitch: 0.0163, l_ankle_roll: 0.0411, r_hip_yaw: 0.086, r_hip_roll: 0.0635, r_hip_pitch: 0.3125, r_knee: 0.6915, r_ankle_pitch: 0.5136, r_ankle_roll: -0.0558}
- beat: 0.875
  pose: {head_pan: 0.0172, head_tilt: -0.1053, l_shoulder_pitch: 0.4003, l_shoulder_roll: 0.0671, l_elbow: 1.2093, r_shoulder_pitch: 0.7608, r_shoulder_roll: 0.0997, r_elbow: 0.7436, l_hip_yaw: 0.1081,
    l_hip_roll: -0.0305, l_hip_pitch: 0.7063, l_knee: 0.5945, l_ankle_pitch: 0.0249, l_ankle_roll: 0.0409, r_hip_yaw: 0.1211, r_hip_roll: 0.0642, r_hip_pitch: 0.3178, r_knee: 0.683, r_ankle_pitch: 0.5021,
    r_ankle_roll: -0.0547}
- beat: 1
  pose: {head_pan: 0.0133, head_tilt: -0.1052, l_shoulder_pitch: 0.3926, l_shoulder_roll: 0.0656, l_elbow: 1.1979, r_shoulder_pitch: 0.7432, r_shoulder_roll: 0.0955, r_elbow: 0.7369, l_hip_yaw: 0.1412,
    l_hip_roll: -0.0266, l_hip_pitch: 0.7059, l_knee: 0.6038, l_ankle_pitch: 0.0351, l_ankle_roll: 0.0398, r_hip_yaw: 0.154, r_hip_roll: 0.0665, r_hip_pitch: 0.3193, r_knee: 0.673, r_ankle_pitch: 0.4912,
    r_ankle_roll: -0.0541}
- beat: 1.125
  pose: {head_pan: 0.0126, head_tilt: -0.1024, l_shoulder_pitch: 0.3859, l_shoulder_roll: 0.0674, l_elbow: 1.1905, r_shoulder_pitch: 0.7275, r_shoulder_roll: 0.0947, r_elbow: 0.7308, l_hip_yaw: 0.1695,
    l_hip_roll: -0.0254, l_hip_pitch: 0.7042, l_knee: 0.6105, l_ankle_pitch: 0.0436, l_ankle_roll: 0.0393, r_hip_yaw: 0.1821, r_hip_roll: 0.066, r_hip_pitch: 0.3208, r_knee: 0.6663, r_ankle_pitch: 0.4831,
    r_ankle_roll: -0.0529}
- beat: 1.25
  pose: {head_pan: 0.0134, head_tilt: -0.1, l_shoulder_pitch: 0.3802, l_shoulder_roll: 0.0673, l_elbow: 1.1834, r_shoulder_pitch: 0.714, r_shoulder_roll: 0.0933, r_elbow: 0.728, l_hip_yaw: 0.1908, l_hip_roll: -0.0295,
    l_hip_pitch: 0.6997, l_knee: 0.6129, l_ankle_pitch: 0.0496, l_ankle_roll: 0.0406, r_hip_yaw: 0.2032, r_hip_roll: 0.0605, r_hip_pitch: 0.3222, r_knee: 0.6652, r_ankle_pitch: 0.4796, r_ankle_roll: -0.0502}
- beat: 1.375
  pose: {head_pan: 0.0124, head_tilt: -0.0994, l_shoulder_pitch: 0.3719, l_shoulder_roll: 0.0645, l_elbow: 1.1762, r_shoulder_pitch: 0.6998, r_shoulder_roll: 0.0889, r_elbow: 0.7325, l_hip_yaw: 0.2066,
    l_hip_roll: -0.0352, l_hip_pitch: 0.6936, l_knee: 0.6142, l_ankle_pitch: 0.0547, l_ankle_roll: 0.0425, r_hip_yaw: 0.2186, r_hip_roll: 0.0536, r_hip_pitch: 0.3216, r_knee: 0.6664, r_ankle_pitch: 0.4789,
    r_ankle_roll: -0.0471}
- beat: 1.5
  pose: {head_pan: 0.0093, head_tilt: -0.0979, l_shoulder_pitch: 0.3615, l_shoulder_roll: 0.0643, l_elbow: 1.1741, r_shoulder_pitch: 0.6882, r_shoulder_roll: 0.0847, r_elbow: 0.7437, l_hip_yaw: 0.2177,
    l_hip_roll: -0.0396, l_hip_pitch: 0.6884, l_knee: 0.6153, l_ankle_pitch: 0.0589, l_ankle_roll: 0.0439, r_hip_yaw: 0.2294, r_hip_roll: 0.0484, r_hip_pitch: 0.3205, r_knee: 0.6674, r_ankle_pitch: 0.479,
    r_ankle_roll: -0.0449}
- beat: 1.625
  pose: {head_pan: 0.0056, head_tilt: -0.0939, l_shoulder_pitch: 0.3556, l_shoulder_roll: 0.0685, l_elbow: 1.1763, r_shoulder_pitch: 0.6838, r_shoulder_roll: 0.0844, r_elbow: 0.7525, l_hip_yaw: 0.2251,
    l_hip_roll: -0.0423, l_hip_pitch: 0.6864, l_knee: 0.6151, l_ankle_pitch: 0.0605, l_ankle_roll: 0.0447, r_hip_yaw: 0.2367, r_hip_roll: 0.0451, r_hip_pitch: 0.3216, r_knee: 0.6681, r_ankle_pitch: 0.4784,
    r_ankle_roll: -0.0435}
- beat: 1.75
  pose: {head_pan: 0.0026, head_tilt: -0.0882, l_shoulder_pitch: 0.3595, l_shoulder_roll: 0.0752, l_elbow: 1.1799, r_shoulder_pitch: 0.6882, r_shoulder_roll: 0.0869, r_elbow: 0.7555, l_hip_yaw: 0.226, l_hip_roll: -0.0436,
    l_hip_pitch: 0.6885, l_knee: 0.6123, l_ankle_pitch: 0.058, l_ankle_roll: 0.045, r_hip_yaw: 0.2378, r_hip_roll: 0.0437, r_hip_pitch: 0.3261, r_knee: 0.6693, r_ankle_pitch: 0.4774, r_ankle_roll: -0.0431}
- beat: 1.875
  pose: {head_pan: 0.0008, head_tilt: -0.0832, l_shoulder_pitch: 0.3675, l_shoulder_roll: 0.0804, l_elbow: 1.1833, r_shoulder_pitch: 0.6961, r_shoulder_roll: 0.088, r_elbow: 0.7564, l_hip_yaw: 0.2211, l_hip_roll: -0.0448,
    l_hip_pitch: 0.6918, l_knee: 0.608, l_ankle_pitch: 0.0534, l_ankle_roll: 0.0453, r_hip_yaw: 0.2332, r_hip_roll: 0.0428, r_hip_pitch: 0.331, r_knee: 0.6714, r_ankle_pitch: 0.4776, r_ankle_roll: -0.0432}
- beat: 2
  pose: {head_pan: -0.0007, head_tilt: -0.0797, l_shoulder_pitch: 0.3737, l_shoulder_roll: 0.0822, l_elbow: 1.1863, r_shoulder_pitch: 0.7048, r_shoulder_roll: 0.0877, r_elbow: 0.7547, l_hip_yaw: 0.2103,
    l_hip_roll: -0.0466, l_hip_pitch: 0.6925, l_knee: 0.6042, l_ankle_pitch: 0.0493, l_ankle_roll: 0.046, r_hip_yaw: 0.2226, r_hip_roll: 0.0419, r_hip_pitch: 0.3317, r_knee: 0.675, r_ankle_pitch: 0.4808,
    r_ankle_roll: -0.0433}
- beat: 2.125
  pose: {head_pan: -0.0034, head_tilt: -0.0762, l_shoulder_pitch: 0.3753, l_shoulder_roll: 0.0808, l_elbow: 1.1879, r_shoulder_pitch: 0.7112, r_shoulder_roll: 0.088, r_elbow: 0.7508, l_hip_yaw: 0.1957,
    l_hip_roll: -0.0492, l_hip_pitch: 0.6899, l_knee: 0.6015, l_ankle_pitch: 0.0467, l_ankle_roll: 0.047, r_hip_yaw: 0.2079, r_hip_roll: 0.0404, r_hip_pitch: 0.3278, r_knee: 0.6797, r_ankle_pitch: 0.4869,
    r_ankle_roll: -0.0435}
- beat: 2.25
  pose: {head_pan: -0.0082, head_tilt: -0.0724, l_shoulder_pitch: 0.3722, l_shoulder_roll: 0.0764, l_elbow: 1.1872, r_shoulder_pitch: 0.7121, r_shoulder_roll: 0.0879, r_elbow: 0.748, l_hip_yaw: 0.1764,
    l_hip_roll: -0.053, l_hip_pitch: 0.6853, l_knee: 0.5989, l_ankle_pitch: 0.0444, l_ankle_roll: 0.0485, r_hip_yaw: 0.1884, r_hip_roll: 0.0381, r_hip_pitch: 0.3207, r_knee: 0.6857, r_ankle_pitch: 0.4956,
    r_ankle_roll: -0.0434}
- beat: 2.375
  pose: {head_pan: -0.0145, head_tilt: -0.0699, l_shoulder_pitch: 0.3674, l_shoulder_roll: 0.0688, l_elbow: 1.1839, r_shoulder_pitch: 0.7087, r_shoulder_roll: 0.0837, r_elbow: 0.7502, l_hip_yaw: 0.152,
    l_hip_roll: -0.0573, l_hip_pitch: 0.6813, l_knee: 0.5953, l_ankle_pitch: 0.0407, l_ankle_roll: 0.0501, r_hip_yaw: 0.1638, r_hip_roll: 0.0354, r_hip_pitch: 0.3135, r_knee: 0.6926, r_ankle_pitch: 0.5057,
    r_ankle_roll: -0.0433}
- beat: 2.5
  pose: {head_pan: -0.0216, head_tilt: -0.069, l_shoulder_pitch: 0.3639, l_shoulder_roll: 0.0588, l_elbow: 1.1793, r_shoulder_pitch: 0.7041, r_shoulder_roll: 0.0746, r_elbow: 0.7589, l_hip_yaw: 0.1229,
    l_hip_roll: -0.0586, l_hip_pitch: 0.6808, l_knee: 0.5919, l_ankle_pitch: 0.0354, l_ankle_roll: 0.0509, r_hip_yaw: 0.1346, r_hip_roll: 0.0357, r_hip_pitch: 0.3069, r_knee: 0.6979, r_ankle_pitch: 0.5152,
    r_ankle_roll: -0.0441}
- beat: 2.625
  pose: {head_pan: -0.0283, head_tilt: -0.0686, l_shoulder_pitch: 0.363, l_shoulder_roll: 0.0508, l_elbow: 1.1767, r_shoulder_pitch: 0.7023, r_shoulder_roll: 0.067, r_elbow: 0.7666, l_hip_yaw: 0.0923, l_hip_roll: -0.0542,
    l_hip_pitch: 0.6846, l_knee: 0.5902, l_ankle_pitch: 0.0295, l_ankle_roll: 0.0497, r_hip_yaw: 0.1042, r_hip_roll: 0.0414, r_hip_pitch: 0.3011, r_knee: 0.6991, r_ankle_pitch: 0.5218, r_ankle_roll: -0.0467}
- beat: 2.75
  pose: {head_pan: -0.0327, head_tilt: -0.0677, l_shoulder_pitch: 0.3622, l_shoulder_roll: 0.0482, l_elbow: 1.1804, r_shoulder_pitch: 0.7034, r_shoulder_roll: 0.0663, r_elbow: 0.77, l_hip_yaw: 0.0647, l_hip_roll: -0.0445,
    l_hip_pitch: 0.6922, l_knee: 0.5906, l_ankle_pitch: 0.0238, l_ankle_roll: 0.0463, r_hip_yaw: 0.0768, r_hip_roll: 0.0521, r_hip_pitch: 0.2969, r_knee: 0.6962, r_ankle_pitch: 0.5247, r_ankle_roll: -0.051}
- beat: 2.875
  pose: {head_pan: -0.0343, head_tilt: -0.0651, l_shoulder_pitch: 0.3597, l_shoulder_roll: 0.051, l_elbow: 1.1915, r_shoulder_pitch: 0.7076, r_shoulder_roll: 0.0704, r_elbow: 0.7735, l_hip_yaw: 0.0427,
    l_hip_roll: -0.0319, l_hip_pitch: 0.702, l_knee: 0.5919, l_ankle_pitch: 0.0185, l_ankle_roll: 0.0418, r_hip_yaw: 0.0553, r_hip_roll: 0.0652, r_hip_pitch: 0.2951, r_knee: 0.6907, r_ankle_pitch: 0.5244,
    r_ankle_roll: -0.0562}
- beat: 3
  pose: {head_pan: -0.0343, head_tilt: -0.0613, l_shoulder_pitch: 0.3597, l_shoulder_roll: 0.0564, l_elbow: 1.205, r_shoulder_pitch: 0.7165, r_shoulder_roll: 0.0753, r_elbow: 0.7777, l_hip_yaw: 0.0274,
    l_hip_roll: -0.019, l_hip_pitch: 0.713, l_knee: 0.5925, l_ankle_pitch: 0.0131, l_ankle_roll: 0.0371, r_hip_yaw: 0.0405, r_hip_roll: 0.0783, r_hip_pitch: 0.297, r_knee: 0.6847, r_ankle_pitch: 0.5216,
    r_ankle_roll: -0.0611}
- beat: 3.125
  pose: {head_pan: -0.0341, head_tilt: -0.0571, l_shoulder_pitch: 0.365, l_shoulder_roll: 0.0609, l_elbow: 1.2161, r_shoulder_pitch: 0.7284, r_shoulder_roll: 0.0797, r_elbow: 0.7797, l_hip_yaw: 0.0201,
    l_hip_roll: -0.0081, l_hip_pitch: 0.7241, l_knee: 0.5915, l_ankle_pitch: 0.0075, l_ankle_roll: 0.0331, r_hip_yaw: 0.0338, r_hip_roll: 0.0891, r_hip_pitch: 0.3033, r_knee: 0.6797, r_ankle_pitch: 0.5171,
    r_ankle_roll: -0.065}
- beat: 3.25
  pose: {head_pan: -0.0346, head_tilt: -0.0527, l_shoulder_pitch: 0.372, l_shoulder_roll: 0.0635, l_elbow: 1.2241, r_shoulder_pitch: 0.7394, r_shoulder_roll: 0.0835, r_elbow: 0.7803, l_hip_yaw: 0.0213,
    l_hip_roll: -0.0002, l_hip_pitch: 0.7341, l_knee: 0.5894, l_ankle_pitch: 0.0026, l_ankle_roll: 0.0304, r_hip_yaw: 0.0357, r_hip_roll: 0.0967, r_hip_pitch: 0.3127, r_knee: 0.6758, r_ankle_pitch: 0.5111,
    r_ankle_roll: -0.0676}
- beat: 3.375
  pose: {head_pan: -0.0364, head_tilt: -0.049, l_shoulder_pitch: 0.3771, l_shoulder_roll: 0.0658, l_elbow: 1.2287, r_shoulder_pitch: 0.7464, r_shoulder_roll: 0.0853, r_elbow: 0.7809, l_hip_yaw: 0.0313,
    l_hip_roll: 0.0057, l_hip_pitch: 0.742, l_knee: 0.5893, l_ankle_pitch: 0.0008, l_ankle_roll: 0.0284, r_hip_yaw: 0.0463, r_hip_roll: 0.1022, r_hip_pitch: 0.3218, r_knee: 0.671, r_ankle_pitch: 0.5036,
    r_ankle_roll: -0.0693}
- beat: 3.5
  pose: {head_pan: -0.039, head_tilt: -0.0466, l_shoulder_pitch: 0.3822, l_shoulder_roll: 0.0694, l_elbow: 1.2283, r_shoulder_pitch: 0.7479, r_shoulder_roll: 0.0853, r_elbow: 0.7808, l_hip_yaw: 0.046, l_hip_roll: 0.0135,
    l_hip_pitch: 0.749, l_knee: 0.5933, l_ankle_pitch: 0.0026, l_ankle_roll: 0.0259, r_hip_yaw: 0.0614, r_hip_roll: 0.1094, r_hip_pitch: 0.3277, r_knee: 0.663, r_ankle_pitch: 0.4945, r_ankle_roll: -0.0713}
- beat: 3.625
  pose: {head_pan: -0.042, head_tilt: -0.0456, l_shoulder_pitch: 0.3858, l_shoulder_roll: 0.0722, l_elbow: 1.2222, r_shoulder_pitch: 0.7403, r_shoulder_roll: 0.0839, r_elbow: 0.778, l_hip_yaw: 0.0616, l_hip_roll: 0.0251,
    l_hip_pitch: 0.7557, l_knee: 0.603, l_ankle_pitch: 0.0082, l_ankle_roll: 0.0221, r_hip_yaw: 0.0771, r_hip_roll: 0.1204, r_hip_pitch: 0.3283, r_knee: 0.6508, r_ankle_pitch: 0.4844, r_ankle_roll: -0.0744}
- beat: 3.75
  pose: {head_pan: -0.0446, head_tilt: -0.0452, l_shoulder_pitch: 0.3817, l_shoulder_roll: 0.0714, l_elbow: 1.216, r_shoulder_pitch: 0.7261, r_shoulder_roll: 0.0805, r_elbow: 0.773, l_hip_yaw: 0.0764, l_hip_roll: 0.0377,
    l_hip_pitch: 0.7604, l_knee: 0.6166, l_ankle_pitch: 0.0171, l_ankle_roll: 0.018, r_hip_yaw: 0.0918, r_hip_roll: 0.1322, r_hip_pitch: 0.324, r_knee: 0.6373, r_ankle_pitch: 0.4754, r_ankle_roll: -0.0777}
- beat: 3.875
  pose: {head_pan: -0.046, head_tilt: -0.0452, l_shoulder_pitch: 0.3695, l_shoulder_roll: 0.0679, l_elbow: 1.2124, r_shoulder_pitch: 0.7115, r_shoulder_roll: 0.0745, r_elbow: 0.7678, l_hip_yaw: 0.09, l_hip_roll: 0.048,
    l_hip_pitch: 0.7617, l_knee: 0.6313, l_ankle_pitch: 0.0278, l_ankle_roll: 0.0148, r_hip_yaw: 0.1051, r_hip_roll: 0.1417, r_hip_pitch: 0.3162, r_knee: 0.6255, r_ankle_pitch: 0.4689, r_ankle_roll: -0.0802}
- beat: 4
  pose: {head_pan: -0.0457, head_tilt: -0.0453, l_shoulder_pitch: 0.3609, l_shoulder_roll: 0.0661, l_elbow: 1.2093, r_shoulder_pitch: 0.7031, r_shoulder_roll: 0.0684, r_elbow: 0.7636, l_hip_yaw: 0.1018,
    l_hip_roll: 0.0544, l_hip_pitch: 0.7609, l_knee: 0.643, l_ankle_pitch: 0.0371, l_ankle_roll: 0.0128, r_hip_yaw: 0.1165, r_hip_roll: 0.1476, r_hip_pitch: 0.3092, r_knee: 0.6175, r_ankle_pitch: 0.4647,
    r_ankle_roll: -0.0815}
- beat: 4.125
  pose: {head_pan: -0.044, head_tilt: -0.0454, l_shoulder_pitch: 0.3618, l_shoulder_roll: 0.0669, l_elbow: 1.2062, r_shoulder_pitch: 0.7038, r_shoulder_roll: 0.0643, r_elbow: 0.7608, l_hip_yaw: 0.1111,
    l_hip_roll: 0.054, l_hip_pitch: 0.7567, l_knee: 0.6483, l_ankle_pitch: 0.0429, l_ankle_roll: 0.0131, r_hip_yaw: 0.1254, r_hip_roll: 0.1468, r_hip_pitch: 0.3048, r_knee: 0.6159, r_ankle_pitch: 0.4638,
    r_ankle_roll: -0.0809}
- beat: 4.25
  pose: {head_pan: -0.0427, head_tilt: -0.0463, l_shoulder_pitch: 0.3642, l_shoulder_roll: 0.0674, l_elbow: 1.2051, r_shoulder_pitch: 0.7068, r_shoulder_roll: 0.0606, r_elbow: 0.7646, l_hip_yaw: 0.1183,
    l_hip_roll: 0.0489, l_hip_pitch: 0.7488, l_knee: 0.6506, l_ankle_pitch: 0.0479, l_ankle_roll: 0.0149, r_hip_yaw: 0.1321, r_hip_roll: 0.1417, r_hip_pitch: 0.2995, r_knee: 0.6179, r_ankle_pitch: 0.4658,
    r_ankle_roll: -0.0789}
- beat: 4.375
  pose: {head_pan: -0.043, head_tilt: -0.0481, l_shoulder_pitch: 0.3611, l_shoulder_roll: 0.0671, l_elbow: 1.2099, r_shoulder_pitch: 0.7062, r_shoulder_roll: 0.0539, r_elbow: 0.7832, l_hip_yaw: 0.122, l_hip_roll: 0.0432,
    l_hip_pitch: 0.7384, l_knee: 0.654, l_ankle_pitch: 0.0541, l_ankle_roll: 0.017, r_hip_yaw: 0.135, r_hip_roll: 0.1361, r_hip_pitch: 0.2904, r_knee: 0.6207, r_ankle_pitch: 0.47, r_ankle_roll: -0.0768}
- beat: 4.5
  pose: {head_pan: -0.044, head_tilt: -0.049, l_shoulder_pitch: 0.3562, l_shoulder_roll: 0.068, l_elbow: 1.219, r_shoulder_pitch: 0.7051, r_shoulder_roll: 0.0449, r_elbow: 0.8105, l_hip_yaw: 0.1215, l_hip_roll: 0.0402,
    l_hip_pitch: 0.7295, l_knee: 0.6587, l_ankle_pitch: 0.0601, l_ankle_roll: 0.0182, r_hip_yaw: 0.1339, r_hip_roll: 0.1334, r_hip_pitch: 0.2798, r_knee: 0.6222, r_ankle_pitch: 0.4745, r_ankle_roll: -0.0758}
- beat: 4.625
  pose: {head_pan: -0.045, head_tilt: -0.0482, l_shoulder_pitch: 0.3576, l_shoulder_roll: 0.0701, l_elbow: 1.2265, r_shoulder_pitch: 0.7079, r_shoulder_roll: 0.0366, r_elbow: 0.834, l_hip_yaw: 0.1149, l_hip_roll: 0.0414,
    l_hip_pitch: 0.7263, l_knee: 0.6623, l_ankle_pitch: 0.0626, l_ankle_roll: 0.0179, r_hip_yaw: 0.1269, r_hip_roll: 0.1349, r_hip_pitch: 0.2722, r_knee: 0.6221, r_ankle_pitch: 0.4775, r_ankle_roll: -0.0764}
- beat: 4.75
  pose: {head_pan: -0.0453, head_tilt: -0.0454, l_shoulder_pitch: 0.3665, l_shoulder_roll: 0.0705, l_elbow: 1.2287, r_shoulder_pitch: 0.7141, r_shoulder_roll: 0.0292, r_elbow: 0.847, l_hip_yaw: 0.1018,
    l_hip_roll: 0.0453, l_hip_pitch: 0.7286, l_knee: 0.6628, l_ankle_pitch: 0.0603, l_ankle_roll: 0.0166, r_hip_yaw: 0.1138, r_hip_roll: 0.1393, r_hip_pitch: 0.2692, r_knee: 0.6216, r_ankle_pitch: 0.4796,
    r_ankle_roll: -0.0781}
- beat: 4.875
  pose: {head_pan: -0.0448, head_tilt: -0.041, l_shoulder_pitch: 0.3778, l_shoulder_roll: 0.0678, l_elbow: 1.2266, r_shoulder_pitch: 0.7224, r_shoulder_roll: 0.0218, r_elbow: 0.8498, l_hip_yaw: 0.0832,
    l_hip_roll: 0.0493, l_hip_pitch: 0.734, l_knee: 0.6596, l_ankle_pitch: 0.0538, l_ankle_roll: 0.0153, r_hip_yaw: 0.0955, r_hip_roll: 0.1438, r_hip_pitch: 0.2697, r_knee: 0.622, r_ankle_pitch: 0.4818,
    r_ankle_roll: -0.08}
- beat: 5
  pose: {head_pan: -0.0448, head_tilt: -0.0372, l_shoulder_pitch: 0.3865, l_shoulder_roll: 0.0653, l_elbow: 1.2236, r_shoulder_pitch: 0.7305, r_shoulder_roll: 0.0162, r_elbow: 0.846, l_hip_yaw: 0.0621,
    l_hip_roll: 0.0525, l_hip_pitch: 0.7395, l_knee: 0.6547, l_ankle_pitch: 0.0461, l_ankle_roll: 0.0142, r_hip_yaw: 0.0747, r_hip_roll: 0.1475, r_hip_pitch: 0.2708, r_knee: 0.6234, r_ankle_pitch: 0.4848,
    r_ankle_roll: -0.0816}
- beat: 5.125
  pose: {head_pan: -0.0458, head_tilt: -0.0369, l_shoulder_pitch: 0.39, l_shoulder_roll: 0.0667, l_elbow: 1.2216, r_shoulder_pitch: 0.7324, r_shoulder_roll: 0.0162, r_elbow: 0.8382, l_hip_yaw: 0.0396, l_hip_roll: 0.0558,
    l_hip_pitch: 0.7431, l_knee: 0.6513, l_ankle_pitch: 0.0399, l_ankle_roll: 0.0128, r_hip_yaw: 0.0523, r_hip_roll: 0.1511, r_hip_pitch: 0.2686, r_knee: 0.6248, r_ankle_pitch: 0.4893, r_ankle_roll: -0.0835}
- beat: 5.25
  pose: {head_pan: -0.0472, head_tilt: -0.0397, l_shoulder_pitch: 0.39, l_shoulder_roll: 0.0709, l_elbow: 1.2191, r_shoulder_pitch: 0.7256, r_shoulder_roll: 0.0207, r_elbow: 0.8278, l_hip_yaw: 0.0147, l_hip_roll: 0.0578,
    l_hip_pitch: 0.7444, l_knee: 0.6485, l_ankle_pitch: 0.0348, l_ankle_roll: 0.0115, r_hip_yaw: 0.0274, r_hip_roll: 0.1535, r_hip_pitch: 0.2636, r_knee: 0.6272, r_ankle_pitch: 0.4957, r_ankle_roll: -0.085}
- beat: 5.375
  pose: {head_pan: -0.0484, head_tilt: -0.043, l_shoulder_pitch: 0.3894, l_shoulder_roll: 0.0711, l_elbow: 1.2148, r_shoulder_pitch: 0.717, r_shoulder_roll: 0.0217, r_elbow: 0.8182, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0551, l_hip_pitch: 0.7445, l_knee: 0.6407, l_ankle_pitch: 0.0269, l_ankle_roll: 0.012, r_hip_yaw: 0.001, r_hip_roll: 0.1511, r_hip_pitch: 0.2615, r_knee: 0.6335, r_ankle_pitch: 0.504,
    r_ankle_roll: -0.0848}
- beat: 5.5
  pose: {head_pan: -0.0514, head_tilt: -0.0454, l_shoulder_pitch: 0.3873, l_shoulder_roll: 0.0656, l_elbow: 1.2093, r_shoulder_pitch: 0.7117, r_shoulder_roll: 0.0148, r_elbow: 0.8138, l_hip_yaw: -0.0346,
    l_hip_roll: 0.0496, l_hip_pitch: 0.7454, l_knee: 0.6289, l_ankle_pitch: 0.0165, l_ankle_roll: 0.0137, r_hip_yaw: -0.0217, r_hip_roll: 0.1457, r_hip_pitch: 0.2647, r_knee: 0.642, r_ankle_pitch: 0.5116,
    r_ankle_roll: -0.0833}
- beat: 5.625
  pose: {head_pan: -0.0574, head_tilt: -0.0477, l_shoulder_pitch: 0.3831, l_shoulder_roll: 0.0631, l_elbow: 1.2039, r_shoulder_pitch: 0.7046, r_shoulder_roll: 0.0072, r_elbow: 0.8133, l_hip_yaw: -0.0503,
    l_hip_roll: 0.0483, l_hip_pitch: 0.7487, l_knee: 0.6208, l_ankle_pitch: 0.0087, l_ankle_roll: 0.014, r_hip_yaw: -0.037, r_hip_roll: 0.1443, r_hip_pitch: 0.2688, r_knee: 0.6464, r_ankle_pitch: 0.5155,
    r_ankle_roll: -0.0829}
- beat: 5.75
  pose: {head_pan: -0.064, head_tilt: -0.0495, l_shoulder_pitch: 0.3777, l_shoulder_roll: 0.0691, l_elbow: 1.2001, r_shoulder_pitch: 0.6877, r_shoulder_roll: 0.0031, r_elbow: 0.8142, l_hip_yaw: -0.0592,
    l_hip_roll: 0.0533, l_hip_pitch: 0.7541, l_knee: 0.6191, l_ankle_pitch: 0.005, l_ankle_roll: 0.0121, r_hip_yaw: -0.0456, r_hip_roll: 0.149, r_hip_pitch: 0.2711, r_knee: 0.645, r_ankle_pitch: 0.5153,
    r_ankle_roll: -0.0845}
- beat: 5.875
  pose: {head_pan: -0.0683, head_tilt: -0.0497, l_shoulder_pitch: 0.3721, l_shoulder_roll: 0.0797, l_elbow: 1.2004, r_shoulder_pitch: 0.6637, r_shoulder_roll: -0.0044, r_elbow: 0.8207, l_hip_yaw: -0.0659,
    l_hip_roll: 0.0601, l_hip_pitch: 0.7604, l_knee: 0.6193, l_ankle_pitch: 0.0026, l_ankle_roll: 0.0096, r_hip_yaw: -0.052, r_hip_roll: 0.1554, r_hip_pitch: 0.2729, r_knee: 0.6417, r_ankle_pitch: 0.5139,
    r_ankle_roll: -0.0867}
- beat: 6
  pose: {head_pan: -0.0684, head_tilt: -0.0474, l_shoulder_pitch: 0.3699, l_shoulder_roll: 0.09, l_elbow: 1.204, r_shoulder_pitch: 0.642, r_shoulder_roll: -0.0236, r_elbow: 0.8357, l_hip_yaw: -0.0728, l_hip_roll: 0.066,
    l_hip_pitch: 0.7675, l_knee: 0.6169, l_ankle_pitch: -0.0019, l_ankle_roll: 0.0076, r_hip_yaw: -0.0584, r_hip_roll: 0.1609, r_hip_pitch: 0.2777, r_knee: 0.6399, r_ankle_pitch: 0.5125, r_ankle_roll: -0.0883}
- beat: 6.125
  pose: {head_pan: -0.0657, head_tilt: -0.0438, l_shoulder_pitch: 0.3733, l_shoulder_roll: 0.0981, l_elbow: 1.2064, r_shoulder_pitch: 0.6286, r_shoulder_roll: -0.0502, r_elbow: 0.8507, l_hip_yaw: -0.0794,
    l_hip_roll: 0.0707, l_hip_pitch: 0.7762, l_knee: 0.61, l_ankle_pitch: -0.0099, l_ankle_roll: 0.0062, r_hip_yaw: -0.0644, r_hip_roll: 0.1651, r_hip_pitch: 0.2877, r_knee: 0.6405, r_ankle_pitch: 0.5109,
    r_ankle_roll: -0.0894}
- beat: 6.25
  pose: {head_pan: -0.0622, head_tilt: -0.0404, l_shoulder_pitch: 0.3803, l_shoulder_roll: 0.1032, l_elbow: 1.2076, r_shoulder_pitch: 0.6233, r_shoulder_roll: -0.0758, r_elbow: 0.8582, l_hip_yaw: -0.0847,
    l_hip_roll: 0.0745, l_hip_pitch: 0.7875, l_knee: 0.5978, l_ankle_pitch: -0.0221, l_ankle_roll: 0.0052, r_hip_yaw: -0.0686, r_hip_roll: 0.1685, r_hip_pitch: 0.305, r_knee: 0.6438, r_ankle_pitch: 0.5084,
    r_ankle_roll: -0.0902}
- beat: 6.375
  pose: {head_pan: -0.0594, head_tilt: -0.0377, l_shoulder_pitch: 0.3861, l_shoulder_roll: 0.1053, l_elbow: 1.2117, r_shoulder_pitch: 0.6189, r_shoulder_roll: -0.0945, r_elbow: 0.8616, l_hip_yaw: -0.0894,
    l_hip_roll: 0.078, l_hip_pitch: 0.7999, l_knee: 0.5835, l_ankle_pitch: -0.0359, l_ankle_roll: 0.0042, r_hip_yaw: -0.0721, r_hip_roll: 0.1716, r_hip_pitch: 0.3253, r_knee: 0.6485, r_ankle_pitch: 0.5058,
    r_ankle_roll: -0.0909}
- beat: 6.5
  pose: {head_pan: -0.0573, head_tilt: -0.0353, l_shoulder_pitch: 0.3889, l_shoulder_roll: 0.1047, l_elbow: 1.2202, r_shoulder_pitch: 0.6145, r_shoulder_roll: -0.1002, r_elbow: 0.8645, l_hip_yaw: -0.0943,
    l_hip_roll: 0.0827, l_hip_pitch: 0.8117, l_knee: 0.5711, l_ankle_pitch: -0.0483, l_ankle_roll: 0.0025, r_hip_yaw: -0.0759, r_hip_roll: 0.1757, r_hip_pitch: 0.3434, r_knee: 0.6522, r_ankle_pitch: 0.5035,
    r_ankle_roll: -0.0922}
- beat: 6.625
  pose: {head_pan: -0.0557, head_tilt: -0.0317, l_shoulder_pitch: 0.3916, l_shoulder_roll: 0.1047, l_elbow: 1.2287, r_shoulder_pitch: 0.6131, r_shoulder_roll: -0.0936, r_elbow: 0.8665, l_hip_yaw: -0.1002,
    l_hip_roll: 0.091, l_hip_pitch: 0.8228, l_knee: 0.5633, l_ankle_pitch: -0.0578, l_ankle_roll: -0.0007, r_hip_yaw: -0.0811, r_hip_roll: 0.1833, r_hip_pitch: 0.3563, r_knee: 0.6528, r_ankle_pitch: 0.5008,
    r_ankle_roll: -0.0949}
- beat: 6.75
  pose: {head_pan: -0.0538, head_tilt: -0.0252, l_shoulder_pitch: 0.3972, l_shoulder_roll: 0.1061, l_elbow: 1.2325, r_shoulder_pitch: 0.6168, r_shoulder_roll: -0.0782, r_elbow: 0.8625, l_hip_yaw: -0.1081,
    l_hip_roll: 0.1033, l_hip_pitch: 0.8333, l_knee: 0.5598, l_ankle_pitch: -0.0647, l_ankle_roll: -0.0056, r_hip_yaw: -0.0884, r_hip_roll: 0.1947, r_hip_pitch: 0.3637, r_knee: 0.65, r_ankle_pitch: 0.498,
    r_ankle_roll: -0.0991}
- beat: 6.875
  pose: {head_pan: -0.0511, head_tilt: -0.0172, l_shoulder_pitch: 0.4018, l_shoulder_roll: 0.1079, l_elbow: 1.2323, r_shoulder_pitch: 0.6249, r_shoulder_roll: -0.0605, r_elbow: 0.8495, l_hip_yaw: -0.1151,
    l_hip_roll: 0.1155, l_hip_pitch: 0.8413, l_knee: 0.56, l_ankle_pitch: -0.0684, l_ankle_roll: -0.0106, r_hip_yaw: -0.0951, r_hip_roll: 0.2061, r_hip_pitch: 0.3662, r_knee: 0.6455, r_ankle_pitch: 0.4954,
    r_ankle_roll: -0.1032}
- beat: 7
  pose: {head_pan: -0.0496, head_tilt: -0.0106, l_shoulder_pitch: 0.4006, l_shoulder_roll: 0.1115, l_elbow: 1.2316, r_shoulder_pitch: 0.6367, r_shoulder_roll: -0.0429, r_elbow: 0.8339, l_hip_yaw: -0.1158,
    l_hip_roll: 0.1252, l_hip_pitch: 0.8448, l_knee: 0.5663, l_ankle_pitch: -0.0659, l_ankle_roll: -0.0145, r_hip_yaw: -0.0959, r_hip_roll: 0.2152, r_hip_pitch: 0.3619, r_knee: 0.6383, r_ankle_pitch: 0.4923,
    r_ankle_roll: -0.1066}
- beat: 7.125
  pose: {head_pan: -0.0506, head_tilt: -0.0057, l_shoulder_pitch: 0.3978, l_shoulder_roll: 0.1185, l_elbow: 1.2312, r_shoulder_pitch: 0.6517, r_shoulder_roll: -0.0273, r_elbow: 0.8266, l_hip_yaw: -0.108,
    l_hip_roll: 0.1318, l_hip_pitch: 0.844, l_knee: 0.5785, l_ankle_pitch: -0.0572, l_ankle_roll: -0.017, r_hip_yaw: -0.0886, r_hip_roll: 0.2217, r_hip_pitch: 0.3524, r_knee: 0.6286, r_ankle_pitch: 0.4878,
    r_ankle_roll: -0.109}
- beat: 7.25
  pose: {head_pan: -0.0528, head_tilt: -0.0016, l_shoulder_pitch: 0.4007, l_shoulder_roll: 0.1261, l_elbow: 1.2233, r_shoulder_pitch: 0.6684, r_shoulder_roll: -0.0185, r_elbow: 0.8316, l_hip_yaw: -0.094,
    l_hip_roll: 0.1328, l_hip_pitch: 0.8392, l_knee: 0.5918, l_ankle_pitch: -0.0459, l_ankle_roll: -0.0174, r_hip_yaw: -0.0751, r_hip_roll: 0.2232, r_hip_pitch: 0.3417, r_knee: 0.6205, r_ankle_pitch: 0.4837,
    r_ankle_roll: -0.1096}
- beat: 7.375
  pose: {head_pan: -0.0548, head_tilt: 0.002, l_shoulder_pitch: 0.4114, l_shoulder_roll: 0.1295, l_elbow: 1.1983, r_shoulder_pitch: 0.6817, r_shoulder_roll: -0.0234, r_elbow: 0.8457, l_hip_yaw: -0.0788,
    l_hip_roll: 0.1265, l_hip_pitch: 0.8302, l_knee: 0.6019, l_ankle_pitch: -0.035, l_ankle_roll: -0.0147, r_hip_yaw: -0.0605, r_hip_roll: 0.2177, r_hip_pitch: 0.3317, r_knee: 0.6175, r_ankle_pitch: 0.4822,
    r_ankle_roll: -0.1077}
- beat: 7.5
  pose: {head_pan: -0.0573, head_tilt: 0.0058, l_shoulder_pitch: 0.425, l_shoulder_roll: 0.1298, l_elbow: 1.1572, r_shoulder_pitch: 0.6852, r_shoulder_roll: -0.0437, r_elbow: 0.8636, l_hip_yaw: -0.0656,
    l_hip_roll: 0.1151, l_hip_pitch: 0.8181, l_knee: 0.6089, l_ankle_pitch: -0.0251, l_ankle_roll: -0.01, r_hip_yaw: -0.0481, r_hip_roll: 0.2073, r_hip_pitch: 0.3219, r_knee: 0.6186, r_ankle_pitch: 0.4836,
    r_ankle_roll: -0.1038}
- beat: 7.625
  pose: {head_pan: -0.0613, head_tilt: 0.0112, l_shoulder_pitch: 0.437, l_shoulder_roll: 0.134, l_elbow: 1.1089, r_shoulder_pitch: 0.6769, r_shoulder_roll: -0.0765, r_elbow: 0.8823, l_hip_yaw: -0.0539,
    l_hip_roll: 0.1029, l_hip_pitch: 0.8059, l_knee: 0.6144, l_ankle_pitch: -0.016, l_ankle_roll: -0.0048, r_hip_yaw: -0.0371, r_hip_roll: 0.196, r_hip_pitch: 0.3128, r_knee: 0.6208, r_ankle_pitch: 0.486,
    r_ankle_roll: -0.0994}
- beat: 7.75
  pose: {head_pan: -0.0664, head_tilt: 0.0181, l_shoulder_pitch: 0.4487, l_shoulder_roll: 0.1452, l_elbow: 1.0576, r_shoulder_pitch: 0.6604, r_shoulder_roll: -0.1156, r_elbow: 0.8999, l_hip_yaw: -0.0429,
    l_hip_roll: 0.0938, l_hip_pitch: 0.7973, l_knee: 0.6187, l_ankle_pitch: -0.0087, l_ankle_roll: -0.0008, r_hip_yaw: -0.0265, r_hip_roll: 0.1876, r_hip_pitch: 0.307, r_knee: 0.6219, r_ankle_pitch: 0.4871,
    r_ankle_roll: -0.0959}
- beat: 7.875
  pose: {head_pan: -0.071, head_tilt: 0.0252, l_shoulder_pitch: 0.4598, l_shoulder_roll: 0.1592, l_elbow: 0.9957, r_shoulder_pitch: 0.6319, r_shoulder_roll: -0.1575, r_elbow: 0.9137, l_hip_yaw: -0.0335,
    l_hip_roll: 0.0896, l_hip_pitch: 0.7942, l_knee: 0.6219, l_ankle_pitch: -0.0041, l_ankle_roll: 0.0015, r_hip_yaw: -0.0172, r_hip_roll: 0.1837, r_hip_pitch: 0.3053, r_knee: 0.6209, r_ankle_pitch: 0.486,
    r_ankle_roll: -0.094}
- beat: 8
  pose: {head_pan: -0.0739, head_tilt: 0.0307, l_shoulder_pitch: 0.4645, l_shoulder_roll: 0.17, l_elbow: 0.9187, r_shoulder_pitch: 0.5849, r_shoulder_roll: -0.2004, r_elbow: 0.9244, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0884, l_hip_pitch: 0.7938, l_knee: 0.6257, l_ankle_pitch: 0.0003, l_ankle_roll: 0.0027, r_hip_yaw: -0.01, r_hip_roll: 0.1825, r_hip_pitch: 0.3041, r_knee: 0.6179, r_ankle_pitch: 0.4843,
    r_ankle_roll: -0.0928}
- beat: 8.125
  pose: {head_pan: -0.0754, head_tilt: 0.0338, l_shoulder_pitch: 0.4541, l_shoulder_roll: 0.1766, l_elbow: 0.8309, r_shoulder_pitch: 0.5119, r_shoulder_roll: -0.2456, r_elbow: 0.9401, l_hip_yaw: -0.0196,
    l_hip_roll: 0.0869, l_hip_pitch: 0.7928, l_knee: 0.6316, l_ankle_pitch: 0.0069, l_ankle_roll: 0.0042, r_hip_yaw: -0.0034, r_hip_roll: 0.1811, r_hip_pitch: 0.3003, r_knee: 0.6137, r_ankle_pitch: 0.4835,
    r_ankle_roll: -0.0914}
- beat: 8.25
  pose: {head_pan: -0.0769, head_tilt: 0.0348, l_shoulder_pitch: 0.4271, l_shoulder_roll: 0.1839, l_elbow: 0.7436, r_shoulder_pitch: 0.4212, r_shoulder_roll: -0.2928, r_elbow: 0.9686, l_hip_yaw: -0.0104,
    l_hip_roll: 0.0834, l_hip_pitch: 0.7892, l_knee: 0.6397, l_ankle_pitch: 0.0167, l_ankle_roll: 0.0063, r_hip_yaw: 0.0056, r_hip_roll: 0.1777, r_hip_pitch: 0.2938, r_knee: 0.609, r_ankle_pitch: 0.4834,
    r_ankle_roll: -0.0893}
- beat: 8.375
  pose: {head_pan: -0.0792, head_tilt: 0.0334, l_shoulder_pitch: 0.3808, l_shoulder_roll: 0.1973, l_elbow: 0.6661, r_shoulder_pitch: 0.3192, r_shoulder_roll: -0.3367, r_elbow: 1.0116, l_hip_yaw: 0.0035,
    l_hip_roll: 0.0772, l_hip_pitch: 0.7819, l_knee: 0.6506, l_ankle_pitch: 0.0307, l_ankle_roll: 0.0092, r_hip_yaw: 0.0191, r_hip_roll: 0.1717, r_hip_pitch: 0.2837, r_knee: 0.6042, r_ankle_pitch: 0.4844,
    r_ankle_roll: -0.0866}
- beat: 8.5
  pose: {head_pan: -0.0817, head_tilt: 0.0308, l_shoulder_pitch: 0.325, l_shoulder_roll: 0.2138, l_elbow: 0.6038, r_shoulder_pitch: 0.2204, r_shoulder_roll: -0.3718, r_elbow: 1.0564, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0678, l_hip_pitch: 0.7707, l_knee: 0.6614, l_ankle_pitch: 0.0463, l_ankle_roll: 0.0128, r_hip_yaw: 0.0333, r_hip_roll: 0.1627, r_hip_pitch: 0.2713, r_knee: 0.6013, r_ankle_pitch: 0.4873,
    r_ankle_roll: -0.0833}
- beat: 8.625
  pose: {head_pan: -0.0838, head_tilt: 0.0281, l_shoulder_pitch: 0.2737, l_shoulder_roll: 0.2233, l_elbow: 0.5644, r_shoulder_pitch: 0.1505, r_shoulder_roll: -0.3919, r_elbow: 1.0898, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0513, l_hip_pitch: 0.7547, l_knee: 0.6647, l_ankle_pitch: 0.0575, l_ankle_roll: 0.0185, r_hip_yaw: 0.0419, r_hip_roll: 0.1467, r_hip_pitch: 0.2598, r_knee: 0.6056, r_ankle_pitch: 0.4947,
    r_ankle_roll: -0.078}
- beat: 8.75
  pose: {head_pan: -0.0844, head_tilt: 0.0251, l_shoulder_pitch: 0.2401, l_shoulder_roll: 0.2248, l_elbow: 0.5506, r_shoulder_pitch: 0.1259, r_shoulder_roll: -0.3984, r_elbow: 1.1101, l_hip_yaw: 0.0284,
    l_hip_roll: 0.0279, l_hip_pitch: 0.736, l_knee: 0.6571, l_ankle_pitch: 0.0605, l_ankle_roll: 0.0264, r_hip_yaw: 0.042, r_hip_roll: 0.124, r_hip_pitch: 0.2527, r_knee: 0.6184, r_ankle_pitch: 0.5062,
    r_ankle_roll: -0.0707}
- beat: 8.875
  pose: {head_pan: -0.0819, head_tilt: 0.0187, l_shoulder_pitch: 0.2394, l_shoulder_roll: 0.2323, l_elbow: 0.5745, r_shoulder_pitch: 0.1651, r_shoulder_roll: -0.3866, r_elbow: 1.1158, l_hip_yaw: 0.0191,
    l_hip_roll: 0.0016, l_hip_pitch: 0.7178, l_knee: 0.6402, l_ankle_pitch: 0.0543, l_ankle_roll: 0.0348, r_hip_yaw: 0.032, r_hip_roll: 0.0986, r_hip_pitch: 0.251, r_knee: 0.639, r_ankle_pitch: 0.5206,
    r_ankle_roll: -0.063}
- beat: 9
  pose: {head_pan: -0.0763, head_tilt: 0.0055, l_shoulder_pitch: 0.2732, l_shoulder_roll: 0.2606, l_elbow: 0.6275, r_shoulder_pitch: 0.2529, r_shoulder_roll: -0.357, r_elbow: 1.1082, l_hip_yaw: 0.004, l_hip_roll: -0.0204,
    l_hip_pitch: 0.7023, l_knee: 0.6225, l_ankle_pitch: 0.0442, l_ankle_roll: 0.041, r_hip_yaw: 0.0161, r_hip_roll: 0.0771, r_hip_pitch: 0.2507, r_knee: 0.6612, r_ankle_pitch: 0.5349, r_ankle_roll: -0.0573}
- beat: 9.125
  pose: {head_pan: -0.0675, head_tilt: -0.0161, l_shoulder_pitch: 0.3432, l_shoulder_roll: 0.3155, l_elbow: 0.6958, r_shoulder_pitch: 0.3698, r_shoulder_roll: -0.3133, r_elbow: 1.0955, l_hip_yaw: -0.0119,
    l_hip_roll: -0.0344, l_hip_pitch: 0.6899, l_knee: 0.6098, l_ankle_pitch: 0.0349, l_ankle_roll: 0.0437, r_hip_yaw: -0.0006, r_hip_roll: 0.0635, r_hip_pitch: 0.2486, r_knee: 0.6802, r_ankle_pitch: 0.5467,
    r_ankle_roll: -0.0549}
- beat: 9.25
  pose: {head_pan: -0.0581, head_tilt: -0.0399, l_shoulder_pitch: 0.4389, l_shoulder_roll: 0.3871, l_elbow: 0.7657, r_shoulder_pitch: 0.4939, r_shoulder_roll: -0.2687, r_elbow: 1.1023, l_hip_yaw: -0.0238,
    l_hip_roll: -0.0414, l_hip_pitch: 0.6814, l_knee: 0.602, l_ankle_pitch: 0.0275, l_ankle_roll: 0.0436, r_hip_yaw: -0.0132, r_hip_roll: 0.0568, r_hip_pitch: 0.2466, r_knee: 0.6943, r_ankle_pitch: 0.5546,
    r_ankle_roll: -0.0551}
- beat: 9.375
  pose: {head_pan: -0.0512, head_tilt: -0.0581, l_shoulder_pitch: 0.5513, l_shoulder_roll: 0.4641, l_elbow: 0.8282, r_shoulder_pitch: 0.6081, r_shoulder_roll: -0.2378, r_elbow: 1.1547, l_hip_yaw: -0.0287,
    l_hip_roll: -0.0424, l_hip_pitch: 0.678, l_knee: 0.5972, l_ankle_pitch: 0.0217, l_ankle_roll: 0.0418, r_hip_yaw: -0.0186, r_hip_roll: 0.0559, r_hip_pitch: 0.248, r_knee: 0.7029, r_ankle_pitch: 0.5574,
    r_ankle_roll: -0.057}
- beat: 9.5
  pose: {head_pan: -0.047, head_tilt: -0.0686, l_shoulder_pitch: 0.6672, l_shoulder_roll: 0.5354, l_elbow: 0.8736, r_shoulder_pitch: 0.6915, r_shoulder_roll: -0.2286, r_elbow: 1.2509, l_hip_yaw: -0.026,
    l_hip_roll: -0.0401, l_hip_pitch: 0.6785, l_knee: 0.5944, l_ankle_pitch: 0.0177, l_ankle_roll: 0.0396, r_hip_yaw: -0.0159, r_hip_roll: 0.0582, r_hip_pitch: 0.2527, r_knee: 0.7066, r_ankle_pitch: 0.5558,
    r_ankle_roll: -0.0593}
- beat: 9.625
  pose: {head_pan: -0.0436, head_tilt: -0.0732, l_shoulder_pitch: 0.7676, l_shoulder_roll: 0.5917, l_elbow: 0.9052, r_shoulder_pitch: 0.7249, r_shoulder_roll: -0.2427, r_elbow: 1.3702, l_hip_yaw: -0.0173,
    l_hip_roll: -0.0376, l_hip_pitch: 0.6801, l_knee: 0.5937, l_ankle_pitch: 0.0167, l_ankle_roll: 0.038, r_hip_yaw: -0.0071, r_hip_roll: 0.0607, r_hip_pitch: 0.2578, r_knee: 0.7066, r_ankle_pitch: 0.5521,
    r_ankle_roll: -0.0608}
- beat: 9.75
  pose: {head_pan: -0.0403, head_tilt: -0.0726, l_shoulder_pitch: 0.8335, l_shoulder_roll: 0.629, l_elbow: 0.94, r_shoulder_pitch: 0.7043, r_shoulder_roll: -0.2772, r_elbow: 1.4965, l_hip_yaw: -0.0065,
    l_hip_roll: -0.0362, l_hip_pitch: 0.6803, l_knee: 0.5957, l_ankle_pitch: 0.0194, l_ankle_roll: 0.0375, r_hip_yaw: 0.0037, r_hip_roll: 0.0621, r_hip_pitch: 0.2596, r_knee: 0.704, r_ankle_pitch: 0.5485,
    r_ankle_roll: -0.0613}
- beat: 9.875
  pose: {head_pan: -0.037, head_tilt: -0.0667, l_shoulder_pitch: 0.8555, l_shoulder_roll: 0.6491, l_elbow: 0.9925, r_shoulder_pitch: 0.6422, r_shoulder_roll: -0.324, r_elbow: 1.6211, l_hip_yaw: 0.0027,
    l_hip_roll: -0.0352, l_hip_pitch: 0.6791, l_knee: 0.6004, l_ankle_pitch: 0.0249, l_ankle_roll: 0.0377, r_hip_yaw: 0.0129, r_hip_roll: 0.063, r_hip_pitch: 0.2569, r_knee: 0.6992, r_ankle_pitch: 0.546,
    r_ankle_roll: -0.0611}
- beat: 10
  pose: {head_pan: -0.0339, head_tilt: -0.0562, l_shoulder_pitch: 0.828, l_shoulder_roll: 0.6498, l_elbow: 1.0669, r_shoulder_pitch: 0.5491, r_shoulder_roll: -0.3736, r_elbow: 1.7286, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0328, l_hip_pitch: 0.6781, l_knee: 0.6077, l_ankle_pitch: 0.0322, l_ankle_roll: 0.0376, r_hip_yaw: 0.0178, r_hip_roll: 0.0654, r_hip_pitch: 0.2504, r_knee: 0.6921, r_ankle_pitch: 0.5444,
    r_ankle_roll: -0.0611}
- beat: 10.125
  pose: {head_pan: -0.0309, head_tilt: -0.0456, l_shoulder_pitch: 0.7589, l_shoulder_roll: 0.6295, l_elbow: 1.1505, r_shoulder_pitch: 0.4373, r_shoulder_roll: -0.4165, r_elbow: 1.7875, l_hip_yaw: 0.0077,
    l_hip_roll: -0.0291, l_hip_pitch: 0.6771, l_knee: 0.6171, l_ankle_pitch: 0.0405, l_ankle_roll: 0.0374, r_hip_yaw: 0.0176, r_hip_roll: 0.0691, r_hip_pitch: 0.2401, r_knee: 0.6834, r_ankle_pitch: 0.5439,
    r_ankle_roll: -0.0613}
- beat: 10.25
  pose: {head_pan: -0.0276, head_tilt: -0.039, l_shoulder_pitch: 0.6523, l_shoulder_roll: 0.5878, l_elbow: 1.2244, r_shoulder_pitch: 0.316, r_shoulder_roll: -0.445, r_elbow: 1.7647, l_hip_yaw: 0.0049, l_hip_roll: -0.0269,
    l_hip_pitch: 0.674, l_knee: 0.6278, l_ankle_pitch: 0.0501, l_ankle_roll: 0.0379, r_hip_yaw: 0.0144, r_hip_roll: 0.0713, r_hip_pitch: 0.2263, r_knee: 0.6752, r_ankle_pitch: 0.5454, r_ankle_roll: -0.0607}
- beat: 10.375
  pose: {head_pan: -0.0251, head_tilt: -0.0358, l_shoulder_pitch: 0.5301, l_shoulder_roll: 0.5321, l_elbow: 1.2764, r_shoulder_pitch: 0.2023, r_shoulder_roll: -0.4596, r_elbow: 1.6981, l_hip_yaw: 0.0048,
    l_hip_roll: -0.0261, l_hip_pitch: 0.6707, l_knee: 0.6376, l_ankle_pitch: 0.0598, l_ankle_roll: 0.0391, r_hip_yaw: 0.0139, r_hip_roll: 0.0721, r_hip_pitch: 0.2142, r_knee: 0.6678, r_ankle_pitch: 0.5467,
    r_ankle_roll: -0.0595}
- beat: 10.5
  pose: {head_pan: -0.0244, head_tilt: -0.0357, l_shoulder_pitch: 0.4032, l_shoulder_roll: 0.4557, l_elbow: 1.3056, r_shoulder_pitch: 0.1231, r_shoulder_roll: -0.4634, r_elbow: 1.6401, l_hip_yaw: 0.0119,
    l_hip_roll: -0.0261, l_hip_pitch: 0.6707, l_knee: 0.6434, l_ankle_pitch: 0.0667, l_ankle_roll: 0.0407, r_hip_yaw: 0.0211, r_hip_roll: 0.072, r_hip_pitch: 0.2108, r_knee: 0.6617, r_ankle_pitch: 0.5451,
    r_ankle_roll: -0.0578}
- beat: 10.625
  pose: {head_pan: -0.025, head_tilt: -0.0381, l_shoulder_pitch: 0.276, l_shoulder_roll: 0.361, l_elbow: 1.3251, r_shoulder_pitch: 0.0829, r_shoulder_roll: -0.4639, r_elbow: 1.6124, l_hip_yaw: 0.0249, l_hip_roll: -0.0272,
    l_hip_pitch: 0.6728, l_knee: 0.6457, l_ankle_pitch: 0.0712, l_ankle_roll: 0.0428, r_hip_yaw: 0.0345, r_hip_roll: 0.0707, r_hip_pitch: 0.2143, r_knee: 0.6571, r_ankle_pitch: 0.5412, r_ankle_roll: -0.0555}
- beat: 10.75
  pose: {head_pan: -0.0269, head_tilt: -0.0429, l_shoulder_pitch: 0.1522, l_shoulder_roll: 0.2584, l_elbow: 1.335, r_shoulder_pitch: 0.0738, r_shoulder_roll: -0.4614, r_elbow: 1.6049, l_hip_yaw: 0.0381,
    l_hip_roll: -0.0293, l_hip_pitch: 0.6749, l_knee: 0.6468, l_ankle_pitch: 0.0749, l_ankle_roll: 0.0452, r_hip_yaw: 0.0482, r_hip_roll: 0.0683, r_hip_pitch: 0.2191, r_knee: 0.6535, r_ankle_pitch: 0.5375,
    r_ankle_roll: -0.0529}
- beat: 10.875
  pose: {head_pan: -0.0305, head_tilt: -0.0466, l_shoulder_pitch: 0.0426, l_shoulder_roll: 0.1692, l_elbow: 1.337, r_shoulder_pitch: 0.0717, r_shoulder_roll: -0.4565, r_elbow: 1.5938, l_hip_yaw: 0.0452,
    l_hip_roll: -0.03, l_hip_pitch: 0.677, l_knee: 0.649, l_ankle_pitch: 0.0784, l_ankle_roll: 0.0469, r_hip_yaw: 0.0556, r_hip_roll: 0.0674, r_hip_pitch: 0.2208, r_knee: 0.6496, r_ankle_pitch: 0.5353,
    r_ankle_roll: -0.051}
- beat: 11
  pose: {head_pan: -0.0348, head_tilt: -0.0462, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.1158, l_elbow: 1.3315, r_shoulder_pitch: 0.07, r_shoulder_roll: -0.4541, r_elbow: 1.5776, l_hip_yaw: 0.0427,
    l_hip_roll: -0.0273, l_hip_pitch: 0.6815, l_knee: 0.6507, l_ankle_pitch: 0.0789, l_ankle_roll: 0.047, r_hip_yaw: 0.0535, r_hip_roll: 0.0701, r_hip_pitch: 0.2217, r_knee: 0.6457, r_ankle_pitch: 0.5339,
    r_ankle_roll: -0.051}
- beat: 11.125
  pose: {head_pan: -0.0376, head_tilt: -0.0426, l_shoulder_pitch: -0.0307, l_shoulder_roll: 0.1007, l_elbow: 1.3195, r_shoulder_pitch: 0.071, r_shoulder_roll: -0.4592, r_elbow: 1.5686, l_hip_yaw: 0.0324,
    l_hip_roll: -0.0218, l_hip_pitch: 0.6897, l_knee: 0.6491, l_ankle_pitch: 0.074, l_ankle_roll: 0.0455, r_hip_yaw: 0.0437, r_hip_roll: 0.0756, r_hip_pitch: 0.2258, r_knee: 0.6433, r_ankle_pitch: 0.5324,
    r_ankle_roll: -0.0526}
- beat: 11.25
  pose: {head_pan: -0.0373, head_tilt: -0.0382, l_shoulder_pitch: 0.0075, l_shoulder_roll: 0.1207, l_elbow: 1.3013, r_shoulder_pitch: 0.0768, r_shoulder_roll: -0.4726, r_elbow: 1.5712, l_hip_yaw: 0.0148,
    l_hip_roll: -0.0147, l_hip_pitch: 0.7007, l_knee: 0.6434, l_ankle_pitch: 0.0637, l_ankle_roll: 0.0429, r_hip_yaw: 0.0266, r_hip_roll: 0.0828, r_hip_pitch: 0.2332, r_knee: 0.6433, r_ankle_pitch: 0.5315,
    r_ankle_roll: -0.0552}
- beat: 11.375
  pose: {head_pan: -0.0343, head_tilt: -0.0353, l_shoulder_pitch: 0.0641, l_shoulder_roll: 0.1564, l_elbow: 1.2817, r_shoulder_pitch: 0.086, r_shoulder_roll: -0.4898, r_elbow: 1.5764, l_hip_yaw: -0.0072,
    l_hip_roll: -0.008, l_hip_pitch: 0.7105, l_knee: 0.6363, l_ankle_pitch: 0.052, l_ankle_roll: 0.0402, r_hip_yaw: 0.0052, r_hip_roll: 0.0894, r_hip_pitch: 0.2395, r_knee: 0.6451, r_ankle_pitch: 0.5322,
    r_ankle_roll: -0.058}
- beat: 11.5
  pose: {head_pan: -0.0291, head_tilt: -0.035, l_shoulder_pitch: 0.117, l_shoulder_roll: 0.1933, l_elbow: 1.2643, r_shoulder_pitch: 0.0992, r_shoulder_roll: -0.5075, r_elbow: 1.5777, l_hip_yaw: -0.0299,
    l_hip_roll: -0.0042, l_hip_pitch: 0.7153, l_knee: 0.631, l_ankle_pitch: 0.043, l_ankle_roll: 0.0383, r_hip_yaw: -0.0174, r_hip_roll: 0.0932, r_hip_pitch: 0.2403, r_knee: 0.6482, r_ankle_pitch: 0.5357,
    r_ankle_roll: -0.0598}
- beat: 11.625
  pose: {head_pan: -0.022, head_tilt: -0.0375, l_shoulder_pitch: 0.1553, l_shoulder_roll: 0.2231, l_elbow: 1.2502, r_shoulder_pitch: 0.1188, r_shoulder_roll: -0.5218, r_elbow: 1.5728, l_hip_yaw: -0.05,
    l_hip_roll: -0.004, l_hip_pitch: 0.7144, l_knee: 0.6282, l_ankle_pitch: 0.0381, l_ankle_roll: 0.0377, r_hip_yaw: -0.0378, r_hip_roll: 0.0932, r_hip_pitch: 0.2355, r_knee: 0.6522, r_ankle_pitch: 0.5415,
    r_ankle_roll: -0.0603}
- beat: 11.75
  pose: {head_pan: -0.0126, head_tilt: -0.0441, l_shoulder_pitch: 0.1721, l_shoulder_roll: 0.2414, l_elbow: 1.2407, r_shoulder_pitch: 0.1429, r_shoulder_roll: -0.5264, r_elbow: 1.5618, l_hip_yaw: -0.0655,
    l_hip_roll: -0.0076, l_hip_pitch: 0.7092, l_knee: 0.6273, l_ankle_pitch: 0.0368, l_ankle_roll: 0.0385, r_hip_yaw: -0.0539, r_hip_roll: 0.0896, r_hip_pitch: 0.2272, r_knee: 0.6566, r_ankle_pitch: 0.5484,
    r_ankle_roll: -0.0594}
- beat: 11.875
  pose: {head_pan: -0.0019, head_tilt: -0.055, l_shoulder_pitch: 0.1671, l_shoulder_roll: 0.2461, l_elbow: 1.2359, r_shoulder_pitch: 0.1624, r_shoulder_roll: -0.5196, r_elbow: 1.549, l_hip_yaw: -0.077,
    l_hip_roll: -0.0141, l_hip_pitch: 0.7017, l_knee: 0.6273, l_ankle_pitch: 0.0377, l_ankle_roll: 0.0403, r_hip_yaw: -0.066, r_hip_roll: 0.0831, r_hip_pitch: 0.2178, r_knee: 0.6611, r_ankle_pitch: 0.5557,
    r_ankle_roll: -0.0575}
- beat: 12
  pose: {head_pan: 0.0077, head_tilt: -0.0673, l_shoulder_pitch: 0.1528, l_shoulder_roll: 0.2381, l_elbow: 1.2316, r_shoulder_pitch: 0.1677, r_shoulder_roll: -0.5067, r_elbow: 1.5405, l_hip_yaw: -0.0886,
    l_hip_roll: -0.0204, l_hip_pitch: 0.6957, l_knee: 0.6264, l_ankle_pitch: 0.0378, l_ankle_roll: 0.0423, r_hip_yaw: -0.0781, r_hip_roll: 0.0766, r_hip_pitch: 0.2102, r_knee: 0.6653, r_ankle_pitch: 0.5625,
    r_ankle_roll: -0.0553}
- beat: 12.125
  pose: {head_pan: 0.014, head_tilt: -0.0766, l_shoulder_pitch: 0.1425, l_shoulder_roll: 0.2204, l_elbow: 1.2265, r_shoulder_pitch: 0.1568, r_shoulder_roll: -0.4941, r_elbow: 1.5375, l_hip_yaw: -0.1038,
    l_hip_roll: -0.0227, l_hip_pitch: 0.6946, l_knee: 0.6249, l_ankle_pitch: 0.0357, l_ankle_roll: 0.0429, r_hip_yaw: -0.0936, r_hip_roll: 0.0739, r_hip_pitch: 0.2055, r_knee: 0.6677, r_ankle_pitch: 0.5678,
    r_ankle_roll: -0.0542}
- beat: 12.25
  pose: {head_pan: 0.0189, head_tilt: -0.081, l_shoulder_pitch: 0.1385, l_shoulder_roll: 0.2017, l_elbow: 1.2234, r_shoulder_pitch: 0.1398, r_shoulder_roll: -0.4869, r_elbow: 1.5372, l_hip_yaw: -0.1216,
    l_hip_roll: -0.0194, l_hip_pitch: 0.6979, l_knee: 0.6244, l_ankle_pitch: 0.0323, l_ankle_roll: 0.0417, r_hip_yaw: -0.1114, r_hip_roll: 0.0765, r_hip_pitch: 0.2024, r_knee: 0.6672, r_ankle_pitch: 0.5709,
    r_ankle_roll: -0.0548}
- beat: 12.375
  pose: {head_pan: 0.025, head_tilt: -0.0815, l_shoulder_pitch: 0.1344, l_shoulder_roll: 0.1892, l_elbow: 1.2251, r_shoulder_pitch: 0.1287, r_shoulder_roll: -0.4891, r_elbow: 1.5384, l_hip_yaw: -0.1371,
    l_hip_roll: -0.0124, l_hip_pitch: 0.704, l_knee: 0.6247, l_ankle_pitch: 0.0286, l_ankle_roll: 0.0393, r_hip_yaw: -0.1268, r_hip_roll: 0.0828, r_hip_pitch: 0.2013, r_knee: 0.6646, r_ankle_pitch: 0.5715,
    r_ankle_roll: -0.0565}
- beat: 12.5
  pose: {head_pan: 0.0327, head_tilt: -0.0793, l_shoulder_pitch: 0.127, l_shoulder_roll: 0.1834, l_elbow: 1.2307, r_shoulder_pitch: 0.129, r_shoulder_roll: -0.5003, r_elbow: 1.5429, l_hip_yaw: -0.147, l_hip_roll: -0.0053,
    l_hip_pitch: 0.711, l_knee: 0.6236, l_ankle_pitch: 0.0244, l_ankle_roll: 0.037, r_hip_yaw: -0.1364, r_hip_roll: 0.0894, r_hip_pitch: 0.204, r_knee: 0.6622, r_ankle_pitch: 0.5704, r_ankle_roll: -0.0583}
- beat: 12.625
  pose: {head_pan: 0.0397, head_tilt: -0.0738, l_shoulder_pitch: 0.1212, l_shoulder_roll: 0.1841, l_elbow: 1.2367, r_shoulder_pitch: 0.1417, r_shoulder_roll: -0.5182, r_elbow: 1.5516, l_hip_yaw: -0.15,
    l_hip_roll: 0.0012, l_hip_pitch: 0.7194, l_knee: 0.6193, l_ankle_pitch: 0.0184, l_ankle_roll: 0.0349, r_hip_yaw: -0.1387, r_hip_roll: 0.0956, r_hip_pitch: 0.2132, r_knee: 0.6613, r_ankle_pitch: 0.5671,
    r_ankle_roll: -0.0601}
- beat: 12.75
  pose: {head_pan: 0.044, head_tilt: -0.0672, l_shoulder_pitch: 0.1233, l_shoulder_roll: 0.188, l_elbow: 1.2371, r_shoulder_pitch: 0.1611, r_shoulder_roll: -0.5357, r_elbow: 1.5589, l_hip_yaw: -0.1487,
    l_hip_roll: 0.0073, l_hip_pitch: 0.729, l_knee: 0.6125, l_ankle_pitch: 0.0107, l_ankle_roll: 0.033, r_hip_yaw: -0.1366, r_hip_roll: 0.1015, r_hip_pitch: 0.227, r_knee: 0.6617, r_ankle_pitch: 0.5625,
    r_ankle_roll: -0.062}
- beat: 12.875
  pose: {head_pan: 0.0449, head_tilt: -0.0623, l_shoulder_pitch: 0.1323, l_shoulder_roll: 0.1924, l_elbow: 1.2292, r_shoulder_pitch: 0.179, r_shoulder_roll: -0.5449, r_elbow: 1.5591, l_hip_yaw: -0.1431,
    l_hip_roll: 0.012, l_hip_pitch: 0.7376, l_knee: 0.6056, l_ankle_pitch: 0.0037, l_ankle_roll: 0.0315, r_hip_yaw: -0.1302, r_hip_roll: 0.1062, r_hip_pitch: 0.2417, r_knee: 0.6625, r_ankle_pitch: 0.5574,
    r_ankle_roll: -0.0637}
- beat: 13
  pose: {head_pan: 0.0441, head_tilt: -0.0599, l_shoulder_pitch: 0.1384, l_shoulder_roll: 0.1964, l_elbow: 1.2197, r_shoulder_pitch: 0.1869, r_shoulder_roll: -0.5446, r_elbow: 1.5559, l_hip_yaw: -0.1345,
    l_hip_roll: 0.0156, l_hip_pitch: 0.7433, l_knee: 0.6026, l_ankle_pitch: 0.0008, l_ankle_roll: 0.0303, r_hip_yaw: -0.121, r_hip_roll: 0.1101, r_hip_pitch: 0.2515, r_knee: 0.6616, r_ankle_pitch: 0.5524,
    r_ankle_roll: -0.0651}
- beat: 13.125
  pose: {head_pan: 0.0425, head_tilt: -0.0588, l_shoulder_pitch: 0.139, l_shoulder_roll: 0.2031, l_elbow: 1.2133, r_shoulder_pitch: 0.1804, r_shoulder_roll: -0.5347, r_elbow: 1.5543, l_hip_yaw: -0.1234,
    l_hip_roll: 0.0199, l_hip_pitch: 0.7456, l_knee: 0.6064, l_ankle_pitch: 0.0039, l_ankle_roll: 0.0289, r_hip_yaw: -0.1096, r_hip_roll: 0.1146, r_hip_pitch: 0.2534, r_knee: 0.6568, r_ankle_pitch: 0.5474,
    r_ankle_roll: -0.0669}
- beat: 13.25
  pose: {head_pan: 0.0409, head_tilt: -0.0579, l_shoulder_pitch: 0.1412, l_shoulder_roll: 0.2134, l_elbow: 1.2074, r_shoulder_pitch: 0.164, r_shoulder_roll: -0.5177, r_elbow: 1.5531, l_hip_yaw: -0.112,
    l_hip_roll: 0.0264, l_hip_pitch: 0.7469, l_knee: 0.6152, l_ankle_pitch: 0.0105, l_ankle_roll: 0.0265, r_hip_yaw: -0.0983, r_hip_roll: 0.1215, r_hip_pitch: 0.25, r_knee: 0.6488, r_ankle_pitch: 0.542,
    r_ankle_roll: -0.0695}
- beat: 13.375
  pose: {head_pan: 0.0397, head_tilt: -0.0587, l_shoulder_pitch: 0.1453, l_shoulder_roll: 0.2226, l_elbow: 1.2002, r_shoulder_pitch: 0.136, r_shoulder_roll: -0.4947, r_elbow: 1.5486, l_hip_yaw: -0.1026,
    l_hip_roll: 0.034, l_hip_pitch: 0.7462, l_knee: 0.6285, l_ankle_pitch: 0.0206, l_ankle_roll: 0.0236, r_hip_yaw: -0.0892, r_hip_roll: 0.1292, r_hip_pitch: 0.2407, r_knee: 0.6391, r_ankle_pitch: 0.5378,
    r_ankle_roll: -0.0725}
- beat: 13.5
  pose: {head_pan: 0.0386, head_tilt: -0.062, l_shoulder_pitch: 0.1433, l_shoulder_roll: 0.2259, l_elbow: 1.1968, r_shoulder_pitch: 0.1029, r_shoulder_roll: -0.471, r_elbow: 1.5424, l_hip_yaw: -0.0932,
    l_hip_roll: 0.0402, l_hip_pitch: 0.7427, l_knee: 0.6447, l_ankle_pitch: 0.0336, l_ankle_roll: 0.0214, r_hip_yaw: -0.0805, r_hip_roll: 0.1356, r_hip_pitch: 0.227, r_knee: 0.6294, r_ankle_pitch: 0.535,
    r_ankle_roll: -0.0749}
- beat: 13.625
  pose: {head_pan: 0.0368, head_tilt: -0.0656, l_shoulder_pitch: 0.1314, l_shoulder_roll: 0.2243, l_elbow: 1.1992, r_shoulder_pitch: 0.0769, r_shoulder_roll: -0.4507, r_elbow: 1.538, l_hip_yaw: -0.0794,
    l_hip_roll: 0.0446, l_hip_pitch: 0.7382, l_knee: 0.6605, l_ankle_pitch: 0.0473, l_ankle_roll: 0.0199, r_hip_yaw: -0.0672, r_hip_roll: 0.1403, r_hip_pitch: 0.2148, r_knee: 0.6208, r_ankle_pitch: 0.532,
    r_ankle_roll: -0.0766}
- beat: 13.75
  pose: {head_pan: 0.0342, head_tilt: -0.0667, l_shoulder_pitch: 0.1142, l_shoulder_roll: 0.2213, l_elbow: 1.2021, r_shoulder_pitch: 0.0667, r_shoulder_roll: -0.4372, r_elbow: 1.5377, l_hip_yaw: -0.0584,
    l_hip_roll: 0.0457, l_hip_pitch: 0.7342, l_knee: 0.6713, l_ankle_pitch: 0.0585, l_ankle_roll: 0.0197, r_hip_yaw: -0.0466, r_hip_roll: 0.1418, r_hip_pitch: 0.2099, r_knee: 0.6151, r_ankle_pitch: 0.5277,
    r_ankle_roll: -0.0771}
- beat: 13.875
  pose: {head_pan: 0.0308, head_tilt: -0.064, l_shoulder_pitch: 0.0973, l_shoulder_roll: 0.2196, l_elbow: 1.2001, r_shoulder_pitch: 0.0714, r_shoulder_roll: -0.4325, r_elbow: 1.5415, l_hip_yaw: -0.0308,
    l_hip_roll: 0.0413, l_hip_pitch: 0.7294, l_knee: 0.6748, l_ankle_pitch: 0.0661, l_ankle_roll: 0.0214, r_hip_yaw: -0.019, r_hip_roll: 0.1377, r_hip_pitch: 0.2127, r_knee: 0.6138, r_ankle_pitch: 0.5228,
    r_ankle_roll: -0.0758}
- beat: 14
  pose: {head_pan: 0.0246, head_tilt: -0.0589, l_shoulder_pitch: 0.0858, l_shoulder_roll: 0.2203, l_elbow: 1.1912, r_shoulder_pitch: 0.0763, r_shoulder_roll: -0.4335, r_elbow: 1.5459, l_hip_yaw: -0.0014,
    l_hip_roll: 0.0326, l_hip_pitch: 0.7224, l_knee: 0.6744, l_ankle_pitch: 0.0721, l_ankle_roll: 0.0245, r_hip_yaw: 0.0103, r_hip_roll: 0.1293, r_hip_pitch: 0.2177, r_knee: 0.6157, r_ankle_pitch: 0.5189,
    r_ankle_roll: -0.0729}
- beat: 14.125
  pose: {head_pan: 0.0131, head_tilt: -0.0527, l_shoulder_pitch: 0.0806, l_shoulder_roll: 0.2218, l_elbow: 1.181, r_shoulder_pitch: 0.0675, r_shoulder_roll: -0.4384, r_elbow: 1.5496, l_hip_yaw: 0.0245,
    l_hip_roll: 0.0216, l_hip_pitch: 0.7125, l_knee: 0.6736, l_ankle_pitch: 0.0785, l_ankle_roll: 0.0283, r_hip_yaw: 0.036, r_hip_roll: 0.1184, r_hip_pitch: 0.2197, r_knee: 0.6192, r_ankle_pitch: 0.5177,
    r_ankle_roll: -0.0691}
- beat: 14.25
  pose: {head_pan: -0.004, head_tilt: -0.0452, l_shoulder_pitch: 0.079, l_shoulder_roll: 0.2226, l_elbow: 1.18, r_shoulder_pitch: 0.0467, r_shoulder_roll: -0.4491, r_elbow: 1.556, l_hip_yaw: 0.046, l_hip_roll: 0.0088,
    l_hip_pitch: 0.7002, l_knee: 0.6726, l_ankle_pitch: 0.0852, l_ankle_roll: 0.0327, r_hip_yaw: 0.057, r_hip_roll: 0.1056, r_hip_pitch: 0.2185, r_knee: 0.6241, r_ankle_pitch: 0.5191, r_ankle_roll: -0.0646}
- beat: 14.375
  pose: {head_pan: -0.0236, head_tilt: -0.0379, l_shoulder_pitch: 0.0818, l_shoulder_roll: 0.2247, l_elbow: 1.1899, r_shoulder_pitch: 0.0252, r_shoulder_roll: -0.464, r_elbow: 1.566, l_hip_yaw: 0.0645,
    l_hip_roll: -0.0053, l_hip_pitch: 0.6874, l_knee: 0.6694, l_ankle_pitch: 0.0902, l_ankle_roll: 0.0376, r_hip_yaw: 0.075, r_hip_roll: 0.0913, r_hip_pitch: 0.2176, r_knee: 0.6308, r_ankle_pitch: 0.5218,
    r_ankle_roll: -0.0596}
- beat: 14.5
  pose: {head_pan: -0.041, head_tilt: -0.0336, l_shoulder_pitch: 0.093, l_shoulder_roll: 0.2316, l_elbow: 1.2044, r_shoulder_pitch: 0.0103, r_shoulder_roll: -0.4772, r_elbow: 1.5749, l_hip_yaw: 0.0797,
    l_hip_roll: -0.0199, l_hip_pitch: 0.676, l_knee: 0.6631, l_ankle_pitch: 0.0921, l_ankle_roll: 0.0424, r_hip_yaw: 0.0899, r_hip_roll: 0.0764, r_hip_pitch: 0.2195, r_knee: 0.6392, r_ankle_pitch: 0.5249,
    r_ankle_roll: -0.0544}
- beat: 14.625
  pose: {head_pan: -0.0534, head_tilt: -0.0339, l_shoulder_pitch: 0.1095, l_shoulder_roll: 0.2418, l_elbow: 1.2185, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.4846, r_elbow: 1.5798, l_hip_yaw: 0.0915,
    l_hip_roll: -0.0338, l_hip_pitch: 0.6663, l_knee: 0.6554, l_ankle_pitch: 0.0918, l_ankle_roll: 0.0469, r_hip_yaw: 0.1014, r_hip_roll: 0.0623, r_hip_pitch: 0.2227, r_knee: 0.6481, r_ankle_pitch: 0.5282,
    r_ankle_roll: -0.0496}
- beat: 14.75
  pose: {head_pan: -0.0597, head_tilt: -0.0381, l_shoulder_pitch: 0.1237, l_shoulder_roll: 0.2503, l_elbow: 1.2326, r_shoulder_pitch: 0.0024, r_shoulder_roll: -0.488, r_elbow: 1.5831, l_hip_yaw: 0.0987,
    l_hip_roll: -0.0465, l_hip_pitch: 0.657, l_knee: 0.6485, l_ankle_pitch: 0.0912, l_ankle_roll: 0.051, r_hip_yaw: 0.1083, r_hip_roll: 0.0494, r_hip_pitch: 0.2242, r_knee: 0.657, r_ankle_pitch: 0.5325,
    r_ankle_roll: -0.0453}
- beat: 14.875
  pose: {head_pan: -0.0618, head_tilt: -0.0438, l_shoulder_pitch: 0.1318, l_shoulder_roll: 0.2539, l_elbow: 1.2445, r_shoulder_pitch: 0.0089, r_shoulder_roll: -0.4896, r_elbow: 1.5858, l_hip_yaw: 0.1013,
    l_hip_roll: -0.0578, l_hip_pitch: 0.6472, l_knee: 0.6438, l_ankle_pitch: 0.0916, l_ankle_roll: 0.0547, r_hip_yaw: 0.1104, r_hip_roll: 0.038, r_hip_pitch: 0.2218, r_knee: 0.6651, r_ankle_pitch: 0.5382,
    r_ankle_roll: -0.0415}
- beat: 15
  pose: {head_pan: -0.0606, head_tilt: -0.0498, l_shoulder_pitch: 0.1356, l_shoulder_roll: 0.2522, l_elbow: 1.2444, r_shoulder_pitch: 0.0158, r_shoulder_roll: -0.483, r_elbow: 1.5824, l_hip_yaw: 0.0955,
    l_hip_roll: -0.0658, l_hip_pitch: 0.6385, l_knee: 0.642, l_ankle_pitch: 0.0925, l_ankle_roll: 0.0574, r_hip_yaw: 0.1041, r_hip_roll: 0.0303, r_hip_pitch: 0.2149, r_knee: 0.6711, r_ankle_pitch: 0.545,
    r_ankle_roll: -0.0391}
- beat: 15.125
  pose: {head_pan: -0.058, head_tilt: -0.0546, l_shoulder_pitch: 0.1419, l_shoulder_roll: 0.2478, l_elbow: 1.2316, r_shoulder_pitch: 0.0157, r_shoulder_roll: -0.4673, r_elbow: 1.5728, l_hip_yaw: 0.08, l_hip_roll: -0.0699,
    l_hip_pitch: 0.6338, l_knee: 0.6413, l_ankle_pitch: 0.0915, l_ankle_roll: 0.0587, r_hip_yaw: 0.0881, r_hip_roll: 0.0268, r_hip_pitch: 0.2068, r_knee: 0.6749, r_ankle_pitch: 0.552, r_ankle_roll: -0.0383}
- beat: 15.25
  pose: {head_pan: -0.0548, head_tilt: -0.0555, l_shoulder_pitch: 0.1526, l_shoulder_roll: 0.2392, l_elbow: 1.2147, r_shoulder_pitch: 0.0074, r_shoulder_roll: -0.4486, r_elbow: 1.5626, l_hip_yaw: 0.0522,
    l_hip_roll: -0.0686, l_hip_pitch: 0.6365, l_knee: 0.6402, l_ankle_pitch: 0.0865, l_ankle_roll: 0.0583, r_hip_yaw: 0.0602, r_hip_roll: 0.0288, r_hip_pitch: 0.2004, r_knee: 0.6759, r_ankle_pitch: 0.5582,
    r_ankle_roll: -0.0395}
- beat: 15.375
  pose: {head_pan: -0.051, head_tilt: -0.0534, l_shoulder_pitch: 0.1628, l_shoulder_roll: 0.2292, l_elbow: 1.204, r_shoulder_pitch: -0.0023, r_shoulder_roll: -0.4363, r_elbow: 1.5572, l_hip_yaw: 0.0176,
    l_hip_roll: -0.0625, l_hip_pitch: 0.6441, l_knee: 0.6402, l_ankle_pitch: 0.0796, l_ankle_roll: 0.0563, r_hip_yaw: 0.0258, r_hip_roll: 0.0355, r_hip_pitch: 0.1945, r_knee: 0.6741, r_ankle_pitch: 0.563,
    r_ankle_roll: -0.0421}
- beat: 15.5
  pose: {head_pan: -0.0452, head_tilt: -0.0498, l_shoulder_pitch: 0.1677, l_shoulder_roll: 0.2238, l_elbow: 1.2004, r_shoulder_pitch: -0.0098, r_shoulder_roll: -0.4351, r_elbow: 1.5577, l_hip_yaw: -0.0183,
    l_hip_roll: -0.0517, l_hip_pitch: 0.6545, l_knee: 0.6425, l_ankle_pitch: 0.0732, l_ankle_roll: 0.0527, r_hip_yaw: -0.0099, r_hip_roll: 0.0465, r_hip_pitch: 0.188, r_knee: 0.6691, r_ankle_pitch: 0.5662,
    r_ankle_roll: -0.0458}
- beat: 15.625
  pose: {head_pan: -0.0374, head_tilt: -0.045, l_shoulder_pitch: 0.1663, l_shoulder_roll: 0.2255, l_elbow: 1.2004, r_shoulder_pitch: -0.0131, r_shoulder_roll: -0.4419, r_elbow: 1.5622, l_hip_yaw: -0.0499,
    l_hip_roll: -0.0392, l_hip_pitch: 0.6654, l_knee: 0.6459, l_ankle_pitch: 0.0677, l_ankle_roll: 0.0484, r_hip_yaw: -0.0413, r_hip_roll: 0.0588, r_hip_pitch: 0.1825, r_knee: 0.6628, r_ankle_pitch: 0.5677,
    r_ankle_roll: -0.05}
- beat: 15.75
  pose: {head_pan: -0.0286, head_tilt: -0.0387, l_shoulder_pitch: 0.1636, l_shoulder_roll: 0.2336, l_elbow: 1.2009, r_shoulder_pitch: -0.0109, r_shoulder_roll: -0.4547, r_elbow: 1.571, l_hip_yaw: -0.0736,
    l_hip_roll: -0.0268, l_hip_pitch: 0.6762, l_knee: 0.6484, l_ankle_pitch: 0.0627, l_ankle_roll: 0.0441, r_hip_yaw: -0.0648, r_hip_roll: 0.0708, r_hip_pitch: 0.1803, r_knee: 0.6569, r_ankle_pitch: 0.5673,
    r_ankle_roll: -0.0539}
- beat: 15.875
  pose: {head_pan: -0.0208, head_tilt: -0.0327, l_shoulder_pitch: 0.1684, l_shoulder_roll: 0.2438, l_elbow: 1.1965, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.4691, r_elbow: 1.5803, l_hip_yaw: -0.0913,
    l_hip_roll: -0.0157, l_hip_pitch: 0.6863, l_knee: 0.6493, l_ankle_pitch: 0.0575, l_ankle_roll: 0.0401, r_hip_yaw: -0.0821, r_hip_roll: 0.0814, r_hip_pitch: 0.1811, r_knee: 0.6523, r_ankle_pitch: 0.566,
    r_ankle_roll: -0.0574}
- beat: 16
  pose: {head_pan: -0.0154, head_tilt: -0.0292, l_shoulder_pitch: 0.1812, l_shoulder_roll: 0.2518, l_elbow: 1.1863, r_shoulder_pitch: -0.0043, r_shoulder_roll: -0.4799, r_elbow: 1.5848, l_hip_yaw: -0.1035,
    l_hip_roll: -0.0077, l_hip_pitch: 0.694, l_knee: 0.6488, l_ankle_pitch: 0.0528, l_ankle_roll: 0.0372, r_hip_yaw: -0.094, r_hip_roll: 0.0889, r_hip_pitch: 0.1832, r_knee: 0.6496, r_ankle_pitch: 0.5648,
    r_ankle_roll: -0.0599}
