# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_017_020
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 17-20
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.005, head_tilt: -0.184, l_shoulder_pitch: -0.0458, l_shoulder_roll: 0.146, l_elbow: 0.3144, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.208, r_elbow: 0.3834, l_hip_yaw: 0.0396,
    l_hip_roll: -0.056, l_hip_pitch: 0.172, l_knee: 0.6815, l_ankle_pitch: 0.4667, l_ankle_roll: 0.0441, r_hip_yaw: 0.0365, r_hip_roll: 0.018, r_hip_pitch: 0.3176, r_knee: 0.7518, r_ankle_pitch: 0.3914,
    r_ankle_roll: -0.0299}
- beat: 0.125
  pose: {head_pan: -0.0056, head_tilt: -0.1829, l_shoulder_pitch: -0.0422, l_shoulder_roll: 0.1463, l_elbow: 0.3266, r_shoulder_pitch: -0.0521, r_shoulder_roll: -0.209, r_elbow: 0.379, l_hip_yaw: 0.0388,
    l_hip_roll: -0.058, l_hip_pitch: 0.1741, l_knee: 0.6801, l_ankle_pitch: 0.4647, l_ankle_roll: 0.0448, r_hip_yaw: 0.0358, r_hip_roll: 0.0159, r_hip_pitch: 0.3204, r_knee: 0.7523, r_ankle_pitch: 0.3907,
    r_ankle_roll: -0.0292}
- beat: 0.25
  pose: {head_pan: -0.0061, head_tilt: -0.1823, l_shoulder_pitch: -0.0413, l_shoulder_roll: 0.1468, l_elbow: 0.3379, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.2106, r_elbow: 0.3751, l_hip_yaw: 0.0386,
    l_hip_roll: -0.0597, l_hip_pitch: 0.1754, l_knee: 0.6789, l_ankle_pitch: 0.4634, l_ankle_roll: 0.0454, r_hip_yaw: 0.0357, r_hip_roll: 0.0143, r_hip_pitch: 0.3225, r_knee: 0.7529, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0286}
- beat: 0.375
  pose: {head_pan: -0.006, head_tilt: -0.1825, l_shoulder_pitch: -0.0426, l_shoulder_roll: 0.1455, l_elbow: 0.3464, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.2135, r_elbow: 0.3726, l_hip_yaw: 0.0391,
    l_hip_roll: -0.0618, l_hip_pitch: 0.1756, l_knee: 0.6774, l_ankle_pitch: 0.4623, l_ankle_roll: 0.0461, r_hip_yaw: 0.0362, r_hip_roll: 0.0121, r_hip_pitch: 0.3242, r_knee: 0.7542, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0278}
- beat: 0.5
  pose: {head_pan: -0.0055, head_tilt: -0.1833, l_shoulder_pitch: -0.0447, l_shoulder_roll: 0.1428, l_elbow: 0.3523, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.2167, r_elbow: 0.3723, l_hip_yaw: 0.04,
    l_hip_roll: -0.0645, l_hip_pitch: 0.175, l_knee: 0.6757, l_ankle_pitch: 0.4615, l_ankle_roll: 0.0471, r_hip_yaw: 0.0371, r_hip_roll: 0.0094, r_hip_pitch: 0.3257, r_knee: 0.7561, r_ankle_pitch: 0.3913,
    r_ankle_roll: -0.0268}
- beat: 0.625
  pose: {head_pan: -0.0051, head_tilt: -0.1844, l_shoulder_pitch: -0.0456, l_shoulder_roll: 0.1409, l_elbow: 0.356, r_shoulder_pitch: -0.049, r_shoulder_roll: -0.2184, r_elbow: 0.3739, l_hip_yaw: 0.0403,
    l_hip_roll: -0.0671, l_hip_pitch: 0.1741, l_knee: 0.6741, l_ankle_pitch: 0.4607, l_ankle_roll: 0.048, r_hip_yaw: 0.0374, r_hip_roll: 0.0068, r_hip_pitch: 0.3266, r_knee: 0.7581, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0259}
- beat: 0.75
  pose: {head_pan: -0.0051, head_tilt: -0.1854, l_shoulder_pitch: -0.0443, l_shoulder_roll: 0.1411, l_elbow: 0.3572, r_shoulder_pitch: -0.0519, r_shoulder_roll: -0.2182, r_elbow: 0.3767, l_hip_yaw: 0.0392,
    l_hip_roll: -0.0693, l_hip_pitch: 0.1732, l_knee: 0.6729, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0487, r_hip_yaw: 0.0363, r_hip_roll: 0.0046, r_hip_pitch: 0.3267, r_knee: 0.7599, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0252}
- beat: 0.875
  pose: {head_pan: -0.0053, head_tilt: -0.1863, l_shoulder_pitch: -0.0417, l_shoulder_roll: 0.1425, l_elbow: 0.3559, r_shoulder_pitch: -0.0542, r_shoulder_roll: -0.2171, r_elbow: 0.3784, l_hip_yaw: 0.0372,
    l_hip_roll: -0.0714, l_hip_pitch: 0.1721, l_knee: 0.6719, l_ankle_pitch: 0.4594, l_ankle_roll: 0.0494, r_hip_yaw: 0.0342, r_hip_roll: 0.0025, r_hip_pitch: 0.3263, r_knee: 0.7617, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0246}
- beat: 1
  pose: {head_pan: -0.0057, head_tilt: -0.1868, l_shoulder_pitch: -0.0386, l_shoulder_roll: 0.1437, l_elbow: 0.3522, r_shoulder_pitch: -0.054, r_shoulder_roll: -0.2157, r_elbow: 0.3761, l_hip_yaw: 0.0349,
    l_hip_roll: -0.0735, l_hip_pitch: 0.1712, l_knee: 0.671, l_ankle_pitch: 0.4588, l_ankle_roll: 0.05, r_hip_yaw: 0.0319, r_hip_roll: 0.0004, r_hip_pitch: 0.3258, r_knee: 0.7634, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.024}
- beat: 1.125
  pose: {head_pan: -0.0062, head_tilt: -0.1865, l_shoulder_pitch: -0.0349, l_shoulder_roll: 0.1438, l_elbow: 0.3459, r_shoulder_pitch: -0.0514, r_shoulder_roll: -0.2142, r_elbow: 0.3701, l_hip_yaw: 0.0323,
    l_hip_roll: -0.0753, l_hip_pitch: 0.1708, l_knee: 0.6702, l_ankle_pitch: 0.458, l_ankle_roll: 0.0506, r_hip_yaw: 0.0292, r_hip_roll: -0.0014, r_hip_pitch: 0.3255, r_knee: 0.7647, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0234}
- beat: 1.25
  pose: {head_pan: -0.0065, head_tilt: -0.1851, l_shoulder_pitch: -0.0311, l_shoulder_roll: 0.1428, l_elbow: 0.3377, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.2127, r_elbow: 0.3653, l_hip_yaw: 0.0291,
    l_hip_roll: -0.077, l_hip_pitch: 0.1712, l_knee: 0.6695, l_ankle_pitch: 0.4569, l_ankle_roll: 0.0511, r_hip_yaw: 0.0261, r_hip_roll: -0.0031, r_hip_pitch: 0.3255, r_knee: 0.7657, r_ankle_pitch: 0.3989,
    r_ankle_roll: -0.0228}
- beat: 1.375
  pose: {head_pan: -0.0067, head_tilt: -0.1831, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.1409, l_elbow: 0.3292, r_shoulder_pitch: -0.0511, r_shoulder_roll: -0.2114, r_elbow: 0.3642, l_hip_yaw: 0.0255,
    l_hip_roll: -0.079, l_hip_pitch: 0.1718, l_knee: 0.6685, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0518, r_hip_yaw: 0.0225, r_hip_roll: -0.0051, r_hip_pitch: 0.3258, r_knee: 0.7667, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.0221}
- beat: 1.5
  pose: {head_pan: -0.0066, head_tilt: -0.1813, l_shoulder_pitch: -0.0262, l_shoulder_roll: 0.1384, l_elbow: 0.3223, r_shoulder_pitch: -0.0549, r_shoulder_roll: -0.2099, r_elbow: 0.3659, l_hip_yaw: 0.0214,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1723, l_knee: 0.6674, l_ankle_pitch: 0.4543, l_ankle_roll: 0.0527, r_hip_yaw: 0.0184, r_hip_roll: -0.0076, r_hip_pitch: 0.326, r_knee: 0.768, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0213}
- beat: 1.625
  pose: {head_pan: -0.0063, head_tilt: -0.1806, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1358, l_elbow: 0.3185, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.208, r_elbow: 0.3684, l_hip_yaw: 0.0161,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1727, l_knee: 0.6661, l_ankle_pitch: 0.4527, l_ankle_roll: 0.0536, r_hip_yaw: 0.0131, r_hip_roll: -0.0105, r_hip_pitch: 0.3258, r_knee: 0.7696, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0203}
- beat: 1.75
  pose: {head_pan: -0.006, head_tilt: -0.1811, l_shoulder_pitch: -0.022, l_shoulder_roll: 0.1336, l_elbow: 0.3176, r_shoulder_pitch: -0.0661, r_shoulder_roll: -0.2063, r_elbow: 0.3711, l_hip_yaw: 0.0098,
    l_hip_roll: -0.0875, l_hip_pitch: 0.1733, l_knee: 0.6648, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0547, r_hip_yaw: 0.0068, r_hip_roll: -0.0136, r_hip_pitch: 0.3256, r_knee: 0.7713, r_ankle_pitch: 0.4053,
    r_ankle_roll: -0.0192}
- beat: 1.875
  pose: {head_pan: -0.006, head_tilt: -0.1825, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.1322, l_elbow: 0.3192, r_shoulder_pitch: -0.0707, r_shoulder_roll: -0.2054, r_elbow: 0.3733, l_hip_yaw: 0.0033,
    l_hip_roll: -0.0907, l_hip_pitch: 0.1741, l_knee: 0.6634, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0558, r_hip_yaw: 0.0003, r_hip_roll: -0.0169, r_hip_pitch: 0.3254, r_knee: 0.773, r_ankle_pitch: 0.4073,
    r_ankle_roll: -0.0181}
- beat: 2
  pose: {head_pan: -0.0062, head_tilt: -0.1842, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.131, l_elbow: 0.3214, r_shoulder_pitch: -0.0731, r_shoulder_roll: -0.2056, r_elbow: 0.3748, l_hip_yaw: -0.003,
    l_hip_roll: -0.0939, l_hip_pitch: 0.1749, l_knee: 0.6621, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0569, r_hip_yaw: -0.006, r_hip_roll: -0.0201, r_hip_pitch: 0.3255, r_knee: 0.7746, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.017}
- beat: 2.125
  pose: {head_pan: -0.0066, head_tilt: -0.1859, l_shoulder_pitch: -0.0209, l_shoulder_roll: 0.1289, l_elbow: 0.322, r_shoulder_pitch: -0.0739, r_shoulder_roll: -0.2065, r_elbow: 0.3752, l_hip_yaw: -0.0093,
    l_hip_roll: -0.097, l_hip_pitch: 0.1759, l_knee: 0.6608, l_ankle_pitch: 0.445, l_ankle_roll: 0.0579, r_hip_yaw: -0.0123, r_hip_roll: -0.0233, r_hip_pitch: 0.3256, r_knee: 0.7761, r_ankle_pitch: 0.4109,
    r_ankle_roll: -0.0158}
- beat: 2.25
  pose: {head_pan: -0.0071, head_tilt: -0.1873, l_shoulder_pitch: -0.0255, l_shoulder_roll: 0.1262, l_elbow: 0.3233, r_shoulder_pitch: -0.075, r_shoulder_roll: -0.2069, r_elbow: 0.3744, l_hip_yaw: -0.017,
    l_hip_roll: -0.0999, l_hip_pitch: 0.1771, l_knee: 0.6597, l_ankle_pitch: 0.443, l_ankle_roll: 0.059, r_hip_yaw: -0.0199, r_hip_roll: -0.0263, r_hip_pitch: 0.3251, r_knee: 0.7774, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.0146}
- beat: 2.375
  pose: {head_pan: -0.0077, head_tilt: -0.1886, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.1242, l_elbow: 0.3293, r_shoulder_pitch: -0.0768, r_shoulder_roll: -0.2061, r_elbow: 0.3718, l_hip_yaw: -0.0262,
    l_hip_roll: -0.1026, l_hip_pitch: 0.1782, l_knee: 0.6588, l_ankle_pitch: 0.4412, l_ankle_roll: 0.06, r_hip_yaw: -0.0291, r_hip_roll: -0.0292, r_hip_pitch: 0.3238, r_knee: 0.7785, r_ankle_pitch: 0.4154,
    r_ankle_roll: -0.0135}
- beat: 2.5
  pose: {head_pan: -0.0083, head_tilt: -0.1897, l_shoulder_pitch: -0.0438, l_shoulder_roll: 0.1238, l_elbow: 0.3392, r_shoulder_pitch: -0.0775, r_shoulder_roll: -0.2048, r_elbow: 0.3663, l_hip_yaw: -0.0357,
    l_hip_roll: -0.105, l_hip_pitch: 0.1793, l_knee: 0.6583, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0607, r_hip_yaw: -0.0385, r_hip_roll: -0.0317, r_hip_pitch: 0.3221, r_knee: 0.7793, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.0126}
- beat: 2.625
  pose: {head_pan: -0.0087, head_tilt: -0.1902, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.125, l_elbow: 0.3467, r_shoulder_pitch: -0.0743, r_shoulder_roll: -0.2042, r_elbow: 0.3585, l_hip_yaw: -0.0439,
    l_hip_roll: -0.1068, l_hip_pitch: 0.1807, l_knee: 0.6579, l_ankle_pitch: 0.4378, l_ankle_roll: 0.0613, r_hip_yaw: -0.0467, r_hip_roll: -0.0336, r_hip_pitch: 0.321, r_knee: 0.7798, r_ankle_pitch: 0.4196,
    r_ankle_roll: -0.0119}
- beat: 2.75
  pose: {head_pan: -0.009, head_tilt: -0.1901, l_shoulder_pitch: -0.0574, l_shoulder_roll: 0.1268, l_elbow: 0.3482, r_shoulder_pitch: -0.0671, r_shoulder_roll: -0.2047, r_elbow: 0.3506, l_hip_yaw: -0.0508,
    l_hip_roll: -0.1082, l_hip_pitch: 0.1826, l_knee: 0.6575, l_ankle_pitch: 0.4361, l_ankle_roll: 0.0618, r_hip_yaw: -0.0537, r_hip_roll: -0.0352, r_hip_pitch: 0.3207, r_knee: 0.7799, r_ankle_pitch: 0.4207,
    r_ankle_roll: -0.0113}
- beat: 2.875
  pose: {head_pan: -0.0092, head_tilt: -0.1893, l_shoulder_pitch: -0.0602, l_shoulder_roll: 0.1285, l_elbow: 0.3453, r_shoulder_pitch: -0.057, r_shoulder_roll: -0.2054, r_elbow: 0.3423, l_hip_yaw: -0.0571,
    l_hip_roll: -0.1095, l_hip_pitch: 0.1848, l_knee: 0.657, l_ankle_pitch: 0.4342, l_ankle_roll: 0.0621, r_hip_yaw: -0.0599, r_hip_roll: -0.0367, r_hip_pitch: 0.3209, r_knee: 0.7799, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0107}
- beat: 3
  pose: {head_pan: -0.0094, head_tilt: -0.1884, l_shoulder_pitch: -0.0615, l_shoulder_roll: 0.1299, l_elbow: 0.34, r_shoulder_pitch: -0.0449, r_shoulder_roll: -0.2047, r_elbow: 0.3321, l_hip_yaw: -0.0627,
    l_hip_roll: -0.1107, l_hip_pitch: 0.1869, l_knee: 0.6565, l_ankle_pitch: 0.4324, l_ankle_roll: 0.0625, r_hip_yaw: -0.0654, r_hip_roll: -0.038, r_hip_pitch: 0.3212, r_knee: 0.78, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0102}
- beat: 3.125
  pose: {head_pan: -0.0096, head_tilt: -0.1874, l_shoulder_pitch: -0.0612, l_shoulder_roll: 0.1306, l_elbow: 0.3335, r_shoulder_pitch: -0.033, r_shoulder_roll: -0.2023, r_elbow: 0.3215, l_hip_yaw: -0.0676,
    l_hip_roll: -0.1116, l_hip_pitch: 0.1886, l_knee: 0.6562, l_ankle_pitch: 0.4309, l_ankle_roll: 0.0627, r_hip_yaw: -0.0703, r_hip_roll: -0.0391, r_hip_pitch: 0.3213, r_knee: 0.78, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0099}
- beat: 3.25
  pose: {head_pan: -0.0099, head_tilt: -0.1863, l_shoulder_pitch: -0.0603, l_shoulder_roll: 0.1308, l_elbow: 0.3284, r_shoulder_pitch: -0.0243, r_shoulder_roll: -0.2, r_elbow: 0.3152, l_hip_yaw: -0.072,
    l_hip_roll: -0.1119, l_hip_pitch: 0.19, l_knee: 0.6564, l_ankle_pitch: 0.4299, l_ankle_roll: 0.0627, r_hip_yaw: -0.0747, r_hip_roll: -0.0395, r_hip_pitch: 0.3209, r_knee: 0.7797, r_ankle_pitch: 0.4225,
    r_ankle_roll: -0.0097}
- beat: 3.375
  pose: {head_pan: -0.0105, head_tilt: -0.185, l_shoulder_pitch: -0.0597, l_shoulder_roll: 0.1305, l_elbow: 0.3261, r_shoulder_pitch: -0.0187, r_shoulder_roll: -0.1991, r_elbow: 0.3139, l_hip_yaw: -0.0758,
    l_hip_roll: -0.1111, l_hip_pitch: 0.1911, l_knee: 0.6572, l_ankle_pitch: 0.4296, l_ankle_roll: 0.0624, r_hip_yaw: -0.0785, r_hip_roll: -0.0388, r_hip_pitch: 0.3197, r_knee: 0.7787, r_ankle_pitch: 0.4226,
    r_ankle_roll: -0.0099}
- beat: 3.5
  pose: {head_pan: -0.0117, head_tilt: -0.1834, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1298, l_elbow: 0.3262, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.1994, r_elbow: 0.3143, l_hip_yaw: -0.0781,
    l_hip_roll: -0.1086, l_hip_pitch: 0.1921, l_knee: 0.6591, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0617, r_hip_yaw: -0.0808, r_hip_roll: -0.0364, r_hip_pitch: 0.3179, r_knee: 0.7765, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0106}
- beat: 3.625
  pose: {head_pan: -0.0136, head_tilt: -0.1819, l_shoulder_pitch: -0.0605, l_shoulder_roll: 0.129, l_elbow: 0.3256, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.1993, r_elbow: 0.3142, l_hip_yaw: -0.0769,
    l_hip_roll: -0.1041, l_hip_pitch: 0.1926, l_knee: 0.6619, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0603, r_hip_yaw: -0.0796, r_hip_roll: -0.0317, r_hip_pitch: 0.3159, r_knee: 0.7731, r_ankle_pitch: 0.42,
    r_ankle_roll: -0.0122}
- beat: 3.75
  pose: {head_pan: -0.016, head_tilt: -0.181, l_shoulder_pitch: -0.0591, l_shoulder_roll: 0.1287, l_elbow: 0.3212, r_shoulder_pitch: 0.0037, r_shoulder_roll: -0.1983, r_elbow: 0.3172, l_hip_yaw: -0.0709,
    l_hip_roll: -0.0982, l_hip_pitch: 0.1923, l_knee: 0.6653, l_ankle_pitch: 0.4348, l_ankle_roll: 0.0584, r_hip_yaw: -0.0737, r_hip_roll: -0.0255, r_hip_pitch: 0.3143, r_knee: 0.7693, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0143}
- beat: 3.875
  pose: {head_pan: -0.0184, head_tilt: -0.1812, l_shoulder_pitch: -0.0549, l_shoulder_roll: 0.129, l_elbow: 0.3132, r_shoulder_pitch: 0.0126, r_shoulder_roll: -0.1973, r_elbow: 0.3271, l_hip_yaw: -0.06,
    l_hip_roll: -0.0917, l_hip_pitch: 0.1908, l_knee: 0.6687, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0563, r_hip_yaw: -0.0629, r_hip_roll: -0.0186, r_hip_pitch: 0.3133, r_knee: 0.7657, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.0168}
- beat: 4
  pose: {head_pan: -0.0204, head_tilt: -0.1824, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.1298, l_elbow: 0.305, r_shoulder_pitch: 0.0199, r_shoulder_roll: -0.1961, r_elbow: 0.3442, l_hip_yaw: -0.0444,
    l_hip_roll: -0.085, l_hip_pitch: 0.1883, l_knee: 0.6718, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0541, r_hip_yaw: -0.0473, r_hip_roll: -0.0115, r_hip_pitch: 0.3135, r_knee: 0.7625, r_ankle_pitch: 0.4089,
    r_ankle_roll: -0.0194}
- beat: 4.125
  pose: {head_pan: -0.0213, head_tilt: -0.184, l_shoulder_pitch: -0.0513, l_shoulder_roll: 0.1315, l_elbow: 0.3006, r_shoulder_pitch: 0.0244, r_shoulder_roll: -0.1929, r_elbow: 0.3664, l_hip_yaw: -0.0242,
    l_hip_roll: -0.0782, l_hip_pitch: 0.1852, l_knee: 0.6742, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0518, r_hip_yaw: -0.0272, r_hip_roll: -0.0045, r_hip_pitch: 0.3152, r_knee: 0.7598, r_ankle_pitch: 0.4039,
    r_ankle_roll: -0.022}
- beat: 4.25
  pose: {head_pan: -0.0207, head_tilt: -0.1851, l_shoulder_pitch: -0.0566, l_shoulder_roll: 0.1333, l_elbow: 0.2998, r_shoulder_pitch: 0.0258, r_shoulder_roll: -0.1861, r_elbow: 0.3873, l_hip_yaw: -0.0007,
    l_hip_roll: -0.0712, l_hip_pitch: 0.1817, l_knee: 0.6762, l_ankle_pitch: 0.4534, l_ankle_roll: 0.0492, r_hip_yaw: -0.0037, r_hip_roll: 0.0027, r_hip_pitch: 0.318, r_knee: 0.7573, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0248}
- beat: 4.375
  pose: {head_pan: -0.0193, head_tilt: -0.1859, l_shoulder_pitch: -0.0636, l_shoulder_roll: 0.1339, l_elbow: 0.3001, r_shoulder_pitch: 0.0252, r_shoulder_roll: -0.1769, r_elbow: 0.3994, l_hip_yaw: 0.0243,
    l_hip_roll: -0.064, l_hip_pitch: 0.1779, l_knee: 0.678, l_ankle_pitch: 0.4591, l_ankle_roll: 0.0465, r_hip_yaw: 0.0213, r_hip_roll: 0.0099, r_hip_pitch: 0.3213, r_knee: 0.7549, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0275}
- beat: 4.5
  pose: {head_pan: -0.0181, head_tilt: -0.1866, l_shoulder_pitch: -0.0695, l_shoulder_roll: 0.1333, l_elbow: 0.2998, r_shoulder_pitch: 0.0219, r_shoulder_roll: -0.1696, r_elbow: 0.4016, l_hip_yaw: 0.0486,
    l_hip_roll: -0.0573, l_hip_pitch: 0.1741, l_knee: 0.6795, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0439, r_hip_yaw: 0.0456, r_hip_roll: 0.0164, r_hip_pitch: 0.3245, r_knee: 0.7528, r_ankle_pitch: 0.3875,
    r_ankle_roll: -0.0299}
- beat: 4.625
  pose: {head_pan: -0.0175, head_tilt: -0.1872, l_shoulder_pitch: -0.0718, l_shoulder_roll: 0.1342, l_elbow: 0.3005, r_shoulder_pitch: 0.0133, r_shoulder_roll: -0.1689, r_elbow: 0.4013, l_hip_yaw: 0.0697,
    l_hip_roll: -0.0516, l_hip_pitch: 0.1714, l_knee: 0.6805, l_ankle_pitch: 0.469, l_ankle_roll: 0.0417, r_hip_yaw: 0.0667, r_hip_roll: 0.0217, r_hip_pitch: 0.3279, r_knee: 0.7507, r_ankle_pitch: 0.3827,
    r_ankle_roll: -0.0317}
- beat: 4.75
  pose: {head_pan: -0.0173, head_tilt: -0.187, l_shoulder_pitch: -0.0701, l_shoulder_roll: 0.138, l_elbow: 0.3046, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.174, r_elbow: 0.4015, l_hip_yaw: 0.0865,
    l_hip_roll: -0.0467, l_hip_pitch: 0.1709, l_knee: 0.6815, l_ankle_pitch: 0.4721, l_ankle_roll: 0.0398, r_hip_yaw: 0.0837, r_hip_roll: 0.0262, r_hip_pitch: 0.3318, r_knee: 0.7482, r_ankle_pitch: 0.3779,
    r_ankle_roll: -0.0331}
- beat: 4.875
  pose: {head_pan: -0.0174, head_tilt: -0.1861, l_shoulder_pitch: -0.0665, l_shoulder_roll: 0.1434, l_elbow: 0.3131, r_shoulder_pitch: -0.0094, r_shoulder_roll: -0.1802, r_elbow: 0.3955, l_hip_yaw: 0.0991,
    l_hip_roll: -0.0421, l_hip_pitch: 0.172, l_knee: 0.6827, l_ankle_pitch: 0.4743, l_ankle_roll: 0.0381, r_hip_yaw: 0.0965, r_hip_roll: 0.0304, r_hip_pitch: 0.3354, r_knee: 0.745, r_ankle_pitch: 0.3732,
    r_ankle_roll: -0.0345}
- beat: 5
  pose: {head_pan: -0.0178, head_tilt: -0.185, l_shoulder_pitch: -0.0634, l_shoulder_roll: 0.1489, l_elbow: 0.3256, r_shoulder_pitch: -0.0187, r_shoulder_roll: -0.1844, r_elbow: 0.3787, l_hip_yaw: 0.108,
    l_hip_roll: -0.0378, l_hip_pitch: 0.1734, l_knee: 0.6841, l_ankle_pitch: 0.4761, l_ankle_roll: 0.0366, r_hip_yaw: 0.1055, r_hip_roll: 0.0344, r_hip_pitch: 0.3378, r_knee: 0.7419, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0357}
- beat: 5.125
  pose: {head_pan: -0.0185, head_tilt: -0.1841, l_shoulder_pitch: -0.0616, l_shoulder_roll: 0.1536, l_elbow: 0.3404, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.1876, r_elbow: 0.3529, l_hip_yaw: 0.1138,
    l_hip_roll: -0.0346, l_hip_pitch: 0.1741, l_knee: 0.6853, l_ankle_pitch: 0.4776, l_ankle_roll: 0.0354, r_hip_yaw: 0.1114, r_hip_roll: 0.0374, r_hip_pitch: 0.339, r_knee: 0.7397, r_ankle_pitch: 0.3672,
    r_ankle_roll: -0.0367}
- beat: 5.25
  pose: {head_pan: -0.0187, head_tilt: -0.1833, l_shoulder_pitch: -0.0586, l_shoulder_roll: 0.1566, l_elbow: 0.352, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.1909, r_elbow: 0.3266, l_hip_yaw: 0.118,
    l_hip_roll: -0.0329, l_hip_pitch: 0.1742, l_knee: 0.6857, l_ankle_pitch: 0.4786, l_ankle_roll: 0.0347, r_hip_yaw: 0.1157, r_hip_roll: 0.0389, r_hip_pitch: 0.3399, r_knee: 0.7386, r_ankle_pitch: 0.3659,
    r_ankle_roll: -0.0372}
- beat: 5.375
  pose: {head_pan: -0.0179, head_tilt: -0.1825, l_shoulder_pitch: -0.0521, l_shoulder_roll: 0.1582, l_elbow: 0.3553, r_shoulder_pitch: -0.0403, r_shoulder_roll: -0.1929, r_elbow: 0.3087, l_hip_yaw: 0.1216,
    l_hip_roll: -0.0325, l_hip_pitch: 0.174, l_knee: 0.6855, l_ankle_pitch: 0.479, l_ankle_roll: 0.0345, r_hip_yaw: 0.1193, r_hip_roll: 0.0392, r_hip_pitch: 0.341, r_knee: 0.7385, r_ankle_pitch: 0.365,
    r_ankle_roll: -0.0372}
- beat: 5.5
  pose: {head_pan: -0.0164, head_tilt: -0.1813, l_shoulder_pitch: -0.0421, l_shoulder_roll: 0.1596, l_elbow: 0.3508, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.1921, r_elbow: 0.3047, l_hip_yaw: 0.1242,
    l_hip_roll: -0.0327, l_hip_pitch: 0.1739, l_knee: 0.6851, l_ankle_pitch: 0.479, l_ankle_roll: 0.0344, r_hip_yaw: 0.1219, r_hip_roll: 0.0389, r_hip_pitch: 0.3421, r_knee: 0.7387, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0372}
- beat: 5.625
  pose: {head_pan: -0.0153, head_tilt: -0.1794, l_shoulder_pitch: -0.0313, l_shoulder_roll: 0.1617, l_elbow: 0.3442, r_shoulder_pitch: -0.0557, r_shoulder_roll: -0.1894, r_elbow: 0.3104, l_hip_yaw: 0.1249,
    l_hip_roll: -0.0324, l_hip_pitch: 0.1742, l_knee: 0.6851, l_ankle_pitch: 0.479, l_ankle_roll: 0.0342, r_hip_yaw: 0.1227, r_hip_roll: 0.0391, r_hip_pitch: 0.3426, r_knee: 0.7385, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.0374}
- beat: 5.75
  pose: {head_pan: -0.015, head_tilt: -0.1775, l_shoulder_pitch: -0.0234, l_shoulder_roll: 0.1634, l_elbow: 0.3393, r_shoulder_pitch: -0.0633, r_shoulder_roll: -0.1867, r_elbow: 0.3139, l_hip_yaw: 0.1245,
    l_hip_roll: -0.0312, l_hip_pitch: 0.1747, l_knee: 0.6858, l_ankle_pitch: 0.4793, l_ankle_roll: 0.0337, r_hip_yaw: 0.1223, r_hip_roll: 0.0403, r_hip_pitch: 0.3422, r_knee: 0.7376, r_ankle_pitch: 0.3636,
    r_ankle_roll: -0.0378}
- beat: 5.875
  pose: {head_pan: -0.0147, head_tilt: -0.1767, l_shoulder_pitch: -0.0189, l_shoulder_roll: 0.1636, l_elbow: 0.3346, r_shoulder_pitch: -0.0663, r_shoulder_roll: -0.1846, r_elbow: 0.3134, l_hip_yaw: 0.1244,
    l_hip_roll: -0.0295, l_hip_pitch: 0.1749, l_knee: 0.6869, l_ankle_pitch: 0.48, l_ankle_roll: 0.0332, r_hip_yaw: 0.1221, r_hip_roll: 0.042, r_hip_pitch: 0.3413, r_knee: 0.7365, r_ankle_pitch: 0.3632,
    r_ankle_roll: -0.0384}
- beat: 6
  pose: {head_pan: -0.0143, head_tilt: -0.1768, l_shoulder_pitch: -0.0168, l_shoulder_roll: 0.1626, l_elbow: 0.3287, r_shoulder_pitch: -0.066, r_shoulder_roll: -0.1832, r_elbow: 0.3131, l_hip_yaw: 0.1247,
    l_hip_roll: -0.028, l_hip_pitch: 0.1747, l_knee: 0.6879, l_ankle_pitch: 0.4807, l_ankle_roll: 0.0326, r_hip_yaw: 0.1224, r_hip_roll: 0.0435, r_hip_pitch: 0.3403, r_knee: 0.7357, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0389}
- beat: 6.125
  pose: {head_pan: -0.0139, head_tilt: -0.177, l_shoulder_pitch: -0.0157, l_shoulder_roll: 0.1608, l_elbow: 0.3226, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.1827, r_elbow: 0.3139, l_hip_yaw: 0.1243,
    l_hip_roll: -0.0266, l_hip_pitch: 0.1746, l_knee: 0.6889, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0322, r_hip_yaw: 0.1219, r_hip_roll: 0.0449, r_hip_pitch: 0.3392, r_knee: 0.7349, r_ankle_pitch: 0.3628,
    r_ankle_roll: -0.0394}
- beat: 6.25
  pose: {head_pan: -0.0141, head_tilt: -0.1768, l_shoulder_pitch: -0.0148, l_shoulder_roll: 0.159, l_elbow: 0.3172, r_shoulder_pitch: -0.0615, r_shoulder_roll: -0.183, r_elbow: 0.3141, l_hip_yaw: 0.1228,
    l_hip_roll: -0.025, l_hip_pitch: 0.175, l_knee: 0.6903, l_ankle_pitch: 0.4819, l_ankle_roll: 0.0318, r_hip_yaw: 0.1204, r_hip_roll: 0.0466, r_hip_pitch: 0.3378, r_knee: 0.7336, r_ankle_pitch: 0.3625,
    r_ankle_roll: -0.0399}
- beat: 6.375
  pose: {head_pan: -0.0148, head_tilt: -0.1758, l_shoulder_pitch: -0.0139, l_shoulder_roll: 0.1584, l_elbow: 0.3138, r_shoulder_pitch: -0.0603, r_shoulder_roll: -0.1837, r_elbow: 0.3172, l_hip_yaw: 0.1209,
    l_hip_roll: -0.0231, l_hip_pitch: 0.1758, l_knee: 0.6918, l_ankle_pitch: 0.4825, l_ankle_roll: 0.0313, r_hip_yaw: 0.1185, r_hip_roll: 0.0486, r_hip_pitch: 0.3364, r_knee: 0.7321, r_ankle_pitch: 0.3621,
    r_ankle_roll: -0.0405}
- beat: 6.5
  pose: {head_pan: -0.0157, head_tilt: -0.1741, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.1589, l_elbow: 0.3135, r_shoulder_pitch: -0.0612, r_shoulder_roll: -0.1841, r_elbow: 0.326, l_hip_yaw: 0.1189,
    l_hip_roll: -0.0215, l_hip_pitch: 0.1767, l_knee: 0.6931, l_ankle_pitch: 0.4828, l_ankle_roll: 0.0308, r_hip_yaw: 0.1164, r_hip_roll: 0.0503, r_hip_pitch: 0.3353, r_knee: 0.7307, r_ankle_pitch: 0.3618,
    r_ankle_roll: -0.041}
- beat: 6.625
  pose: {head_pan: -0.0164, head_tilt: -0.1717, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1595, l_elbow: 0.3144, r_shoulder_pitch: -0.0619, r_shoulder_roll: -0.1838, r_elbow: 0.3367, l_hip_yaw: 0.1163,
    l_hip_roll: -0.0207, l_hip_pitch: 0.1775, l_knee: 0.6939, l_ankle_pitch: 0.4828, l_ankle_roll: 0.0306, r_hip_yaw: 0.1138, r_hip_roll: 0.0512, r_hip_pitch: 0.3343, r_knee: 0.7298, r_ankle_pitch: 0.3618,
    r_ankle_roll: -0.0413}
- beat: 6.75
  pose: {head_pan: -0.0168, head_tilt: -0.1697, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1585, l_elbow: 0.3129, r_shoulder_pitch: -0.0606, r_shoulder_roll: -0.1831, r_elbow: 0.3427, l_hip_yaw: 0.113,
    l_hip_roll: -0.0201, l_hip_pitch: 0.1778, l_knee: 0.6948, l_ankle_pitch: 0.4828, l_ankle_roll: 0.0305, r_hip_yaw: 0.1105, r_hip_roll: 0.0519, r_hip_pitch: 0.3329, r_knee: 0.7293, r_ankle_pitch: 0.3623,
    r_ankle_roll: -0.0415}
- beat: 6.875
  pose: {head_pan: -0.0174, head_tilt: -0.1689, l_shoulder_pitch: -0.0147, l_shoulder_roll: 0.1564, l_elbow: 0.3121, r_shoulder_pitch: -0.0584, r_shoulder_roll: -0.1827, r_elbow: 0.3445, l_hip_yaw: 0.1092,
    l_hip_roll: -0.019, l_hip_pitch: 0.1776, l_knee: 0.6961, l_ankle_pitch: 0.4832, l_ankle_roll: 0.0303, r_hip_yaw: 0.1066, r_hip_roll: 0.0531, r_hip_pitch: 0.3303, r_knee: 0.7286, r_ankle_pitch: 0.3631,
    r_ankle_roll: -0.0419}
- beat: 7
  pose: {head_pan: -0.0184, head_tilt: -0.1689, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.1545, l_elbow: 0.3182, r_shoulder_pitch: -0.0565, r_shoulder_roll: -0.1831, r_elbow: 0.3456, l_hip_yaw: 0.1049,
    l_hip_roll: -0.0172, l_hip_pitch: 0.1771, l_knee: 0.698, l_ankle_pitch: 0.4842, l_ankle_roll: 0.0299, r_hip_yaw: 0.1022, r_hip_roll: 0.0551, r_hip_pitch: 0.3268, r_knee: 0.7277, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.0425}
- beat: 7.125
  pose: {head_pan: -0.019, head_tilt: -0.1694, l_shoulder_pitch: -0.028, l_shoulder_roll: 0.1542, l_elbow: 0.33, r_shoulder_pitch: -0.0539, r_shoulder_roll: -0.1839, r_elbow: 0.3473, l_hip_yaw: 0.1012,
    l_hip_roll: -0.0153, l_hip_pitch: 0.1766, l_knee: 0.6999, l_ankle_pitch: 0.4852, l_ankle_roll: 0.0293, r_hip_yaw: 0.0984, r_hip_roll: 0.0572, r_hip_pitch: 0.3237, r_knee: 0.7266, r_ankle_pitch: 0.3649,
    r_ankle_roll: -0.0431}
- beat: 7.25
  pose: {head_pan: -0.0189, head_tilt: -0.1704, l_shoulder_pitch: -0.0346, l_shoulder_roll: 0.155, l_elbow: 0.336, r_shoulder_pitch: -0.0496, r_shoulder_roll: -0.1841, r_elbow: 0.3481, l_hip_yaw: 0.0993,
    l_hip_roll: -0.0138, l_hip_pitch: 0.1763, l_knee: 0.7012, l_ankle_pitch: 0.486, l_ankle_roll: 0.0289, r_hip_yaw: 0.0965, r_hip_roll: 0.0587, r_hip_pitch: 0.3216, r_knee: 0.7258, r_ankle_pitch: 0.3652,
    r_ankle_roll: -0.0437}
- beat: 7.375
  pose: {head_pan: -0.0182, head_tilt: -0.1722, l_shoulder_pitch: -0.0372, l_shoulder_roll: 0.1559, l_elbow: 0.3321, r_shoulder_pitch: -0.0437, r_shoulder_roll: -0.1825, r_elbow: 0.3458, l_hip_yaw: 0.0988,
    l_hip_roll: -0.0128, l_hip_pitch: 0.1758, l_knee: 0.7019, l_ankle_pitch: 0.4865, l_ankle_roll: 0.0285, r_hip_yaw: 0.0959, r_hip_roll: 0.0597, r_hip_pitch: 0.3204, r_knee: 0.7255, r_ankle_pitch: 0.3654,
    r_ankle_roll: -0.044}
- beat: 7.5
  pose: {head_pan: -0.0178, head_tilt: -0.174, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.1565, l_elbow: 0.3252, r_shoulder_pitch: -0.0366, r_shoulder_roll: -0.1793, r_elbow: 0.3391, l_hip_yaw: 0.097,
    l_hip_roll: -0.0122, l_hip_pitch: 0.1756, l_knee: 0.7026, l_ankle_pitch: 0.4868, l_ankle_roll: 0.0283, r_hip_yaw: 0.0941, r_hip_roll: 0.0604, r_hip_pitch: 0.3192, r_knee: 0.7252, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0443}
- beat: 7.625
  pose: {head_pan: -0.0184, head_tilt: -0.1745, l_shoulder_pitch: -0.0409, l_shoulder_roll: 0.157, l_elbow: 0.3231, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1761, r_elbow: 0.33, l_hip_yaw: 0.0908,
    l_hip_roll: -0.0117, l_hip_pitch: 0.1766, l_knee: 0.7037, l_ankle_pitch: 0.4864, l_ankle_roll: 0.0282, r_hip_yaw: 0.0878, r_hip_roll: 0.061, r_hip_pitch: 0.317, r_knee: 0.7244, r_ankle_pitch: 0.3666,
    r_ankle_roll: -0.0446}
- beat: 7.75
  pose: {head_pan: -0.0201, head_tilt: -0.1737, l_shoulder_pitch: -0.0439, l_shoulder_roll: 0.1576, l_elbow: 0.3227, r_shoulder_pitch: -0.0283, r_shoulder_roll: -0.1746, r_elbow: 0.3257, l_hip_yaw: 0.0809,
    l_hip_roll: -0.0116, l_hip_pitch: 0.1784, l_knee: 0.705, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0283, r_hip_yaw: 0.0779, r_hip_roll: 0.0614, r_hip_pitch: 0.3141, r_knee: 0.7234, r_ankle_pitch: 0.3682,
    r_ankle_roll: -0.0448}
- beat: 7.875
  pose: {head_pan: -0.0219, head_tilt: -0.1722, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.1582, l_elbow: 0.3184, r_shoulder_pitch: -0.0315, r_shoulder_roll: -0.1752, r_elbow: 0.3303, l_hip_yaw: 0.0707,
    l_hip_roll: -0.0119, l_hip_pitch: 0.1802, l_knee: 0.706, l_ankle_pitch: 0.4846, l_ankle_roll: 0.0286, r_hip_yaw: 0.0677, r_hip_roll: 0.0614, r_hip_pitch: 0.3113, r_knee: 0.7225, r_ankle_pitch: 0.3699,
    r_ankle_roll: -0.0448}
- beat: 8
  pose: {head_pan: -0.0233, head_tilt: -0.1705, l_shoulder_pitch: -0.0502, l_shoulder_roll: 0.1588, l_elbow: 0.3102, r_shoulder_pitch: -0.0365, r_shoulder_roll: -0.1773, r_elbow: 0.3416, l_hip_yaw: 0.0628,
    l_hip_roll: -0.0125, l_hip_pitch: 0.1816, l_knee: 0.7065, l_ankle_pitch: 0.4837, l_ankle_roll: 0.0289, r_hip_yaw: 0.0597, r_hip_roll: 0.061, r_hip_pitch: 0.3095, r_knee: 0.7221, r_ankle_pitch: 0.3713,
    r_ankle_roll: -0.0446}
- beat: 8.125
  pose: {head_pan: -0.0239, head_tilt: -0.1684, l_shoulder_pitch: -0.0552, l_shoulder_roll: 0.1593, l_elbow: 0.3022, r_shoulder_pitch: -0.0396, r_shoulder_roll: -0.1797, r_elbow: 0.3542, l_hip_yaw: 0.0574,
    l_hip_roll: -0.0135, l_hip_pitch: 0.183, l_knee: 0.7064, l_ankle_pitch: 0.4827, l_ankle_roll: 0.0293, r_hip_yaw: 0.0544, r_hip_roll: 0.0602, r_hip_pitch: 0.3088, r_knee: 0.7219, r_ankle_pitch: 0.3723,
    r_ankle_roll: -0.0443}
- beat: 8.25
  pose: {head_pan: -0.024, head_tilt: -0.1663, l_shoulder_pitch: -0.0606, l_shoulder_roll: 0.1599, l_elbow: 0.2953, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1812, r_elbow: 0.3653, l_hip_yaw: 0.0529,
    l_hip_roll: -0.0145, l_hip_pitch: 0.1844, l_knee: 0.7061, l_ankle_pitch: 0.4816, l_ankle_roll: 0.0298, r_hip_yaw: 0.05, r_hip_roll: 0.0592, r_hip_pitch: 0.3088, r_knee: 0.7219, r_ankle_pitch: 0.3729,
    r_ankle_roll: -0.044}
- beat: 8.375
  pose: {head_pan: -0.0241, head_tilt: -0.1647, l_shoulder_pitch: -0.0647, l_shoulder_roll: 0.1599, l_elbow: 0.2874, r_shoulder_pitch: -0.0424, r_shoulder_roll: -0.1805, r_elbow: 0.3739, l_hip_yaw: 0.0488,
    l_hip_roll: -0.0154, l_hip_pitch: 0.1855, l_knee: 0.7058, l_ankle_pitch: 0.4806, l_ankle_roll: 0.0301, r_hip_yaw: 0.0458, r_hip_roll: 0.0583, r_hip_pitch: 0.3085, r_knee: 0.7219, r_ankle_pitch: 0.3737,
    r_ankle_roll: -0.0437}
- beat: 8.5
  pose: {head_pan: -0.0243, head_tilt: -0.1647, l_shoulder_pitch: -0.0671, l_shoulder_roll: 0.1595, l_elbow: 0.2783, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.177, r_elbow: 0.3776, l_hip_yaw: 0.0451,
    l_hip_roll: -0.0159, l_hip_pitch: 0.186, l_knee: 0.7058, l_ankle_pitch: 0.4802, l_ankle_roll: 0.0302, r_hip_yaw: 0.0422, r_hip_roll: 0.0579, r_hip_pitch: 0.3077, r_knee: 0.7219, r_ankle_pitch: 0.3745,
    r_ankle_roll: -0.0437}
- beat: 8.625
  pose: {head_pan: -0.0245, head_tilt: -0.167, l_shoulder_pitch: -0.0679, l_shoulder_roll: 0.1595, l_elbow: 0.2707, r_shoulder_pitch: -0.0418, r_shoulder_roll: -0.1711, r_elbow: 0.373, l_hip_yaw: 0.0425,
    l_hip_roll: -0.0161, l_hip_pitch: 0.1855, l_knee: 0.706, l_ankle_pitch: 0.4802, l_ankle_roll: 0.0302, r_hip_yaw: 0.0395, r_hip_roll: 0.0578, r_hip_pitch: 0.3063, r_knee: 0.7222, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0438}
- beat: 8.75
  pose: {head_pan: -0.0246, head_tilt: -0.1701, l_shoulder_pitch: -0.0674, l_shoulder_roll: 0.1603, l_elbow: 0.2655, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1648, r_elbow: 0.3633, l_hip_yaw: 0.0404,
    l_hip_roll: -0.0165, l_hip_pitch: 0.1846, l_knee: 0.706, l_ankle_pitch: 0.4802, l_ankle_roll: 0.0302, r_hip_yaw: 0.0373, r_hip_roll: 0.0574, r_hip_pitch: 0.305, r_knee: 0.7228, r_ankle_pitch: 0.3766,
    r_ankle_roll: -0.0438}
- beat: 8.875
  pose: {head_pan: -0.0247, head_tilt: -0.1716, l_shoulder_pitch: -0.0651, l_shoulder_roll: 0.1616, l_elbow: 0.262, r_shoulder_pitch: -0.0352, r_shoulder_roll: -0.1603, r_elbow: 0.3554, l_hip_yaw: 0.0374,
    l_hip_roll: -0.0177, l_hip_pitch: 0.1846, l_knee: 0.7056, l_ankle_pitch: 0.4795, l_ankle_roll: 0.0305, r_hip_yaw: 0.0343, r_hip_roll: 0.0563, r_hip_pitch: 0.3044, r_knee: 0.7236, r_ankle_pitch: 0.3776,
    r_ankle_roll: -0.0435}
- beat: 9
  pose: {head_pan: -0.0252, head_tilt: -0.1705, l_shoulder_pitch: -0.0606, l_shoulder_roll: 0.1626, l_elbow: 0.2604, r_shoulder_pitch: -0.0358, r_shoulder_roll: -0.1591, r_elbow: 0.3531, l_hip_yaw: 0.0329,
    l_hip_roll: -0.0195, l_hip_pitch: 0.1861, l_knee: 0.7047, l_ankle_pitch: 0.4778, l_ankle_roll: 0.0311, r_hip_yaw: 0.0298, r_hip_roll: 0.0545, r_hip_pitch: 0.3049, r_knee: 0.724, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.043}
- beat: 9.125
  pose: {head_pan: -0.0255, head_tilt: -0.168, l_shoulder_pitch: -0.0558, l_shoulder_roll: 0.1632, l_elbow: 0.2617, r_shoulder_pitch: -0.0395, r_shoulder_roll: -0.1617, r_elbow: 0.3558, l_hip_yaw: 0.0281,
    l_hip_roll: -0.0221, l_hip_pitch: 0.1881, l_knee: 0.7034, l_ankle_pitch: 0.4756, l_ankle_roll: 0.032, r_hip_yaw: 0.0251, r_hip_roll: 0.052, r_hip_pitch: 0.3061, r_knee: 0.7247, r_ankle_pitch: 0.3788,
    r_ankle_roll: -0.0421}
- beat: 9.25
  pose: {head_pan: -0.0251, head_tilt: -0.1669, l_shoulder_pitch: -0.0538, l_shoulder_roll: 0.1633, l_elbow: 0.2666, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.1671, r_elbow: 0.3598, l_hip_yaw: 0.0256,
    l_hip_roll: -0.0251, l_hip_pitch: 0.1884, l_knee: 0.7016, l_ankle_pitch: 0.474, l_ankle_roll: 0.0332, r_hip_yaw: 0.0227, r_hip_roll: 0.049, r_hip_pitch: 0.3071, r_knee: 0.7263, r_ankle_pitch: 0.3799,
    r_ankle_roll: -0.041}
- beat: 9.375
  pose: {head_pan: -0.0236, head_tilt: -0.1678, l_shoulder_pitch: -0.0542, l_shoulder_roll: 0.1626, l_elbow: 0.2744, r_shoulder_pitch: -0.0449, r_shoulder_roll: -0.1734, r_elbow: 0.3632, l_hip_yaw: 0.0263,
    l_hip_roll: -0.0284, l_hip_pitch: 0.1865, l_knee: 0.6996, l_ankle_pitch: 0.4732, l_ankle_roll: 0.0344, r_hip_yaw: 0.0234, r_hip_roll: 0.0457, r_hip_pitch: 0.3078, r_knee: 0.7289, r_ankle_pitch: 0.3813,
    r_ankle_roll: -0.0398}
- beat: 9.5
  pose: {head_pan: -0.0218, head_tilt: -0.17, l_shoulder_pitch: -0.054, l_shoulder_roll: 0.1611, l_elbow: 0.2824, r_shoulder_pitch: -0.0446, r_shoulder_roll: -0.1789, r_elbow: 0.3643, l_hip_yaw: 0.0286,
    l_hip_roll: -0.0315, l_hip_pitch: 0.1839, l_knee: 0.6975, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0355, r_hip_yaw: 0.0256, r_hip_roll: 0.0426, r_hip_pitch: 0.3084, r_knee: 0.7318, r_ankle_pitch: 0.3827,
    r_ankle_roll: -0.0387}
- beat: 9.625
  pose: {head_pan: -0.02, head_tilt: -0.1717, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.1593, l_elbow: 0.2883, r_shoulder_pitch: -0.043, r_shoulder_roll: -0.1822, r_elbow: 0.3618, l_hip_yaw: 0.0305,
    l_hip_roll: -0.0342, l_hip_pitch: 0.1824, l_knee: 0.6957, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0365, r_hip_yaw: 0.0275, r_hip_roll: 0.0399, r_hip_pitch: 0.3095, r_knee: 0.7341, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0377}
- beat: 9.75
  pose: {head_pan: -0.0185, head_tilt: -0.1721, l_shoulder_pitch: -0.0432, l_shoulder_roll: 0.1577, l_elbow: 0.2937, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.1835, r_elbow: 0.3568, l_hip_yaw: 0.0312,
    l_hip_roll: -0.0368, l_hip_pitch: 0.1823, l_knee: 0.694, l_ankle_pitch: 0.4709, l_ankle_roll: 0.0373, r_hip_yaw: 0.0282, r_hip_roll: 0.0373, r_hip_pitch: 0.3113, r_knee: 0.7357, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0368}
- beat: 9.875
  pose: {head_pan: -0.0173, head_tilt: -0.1713, l_shoulder_pitch: -0.0361, l_shoulder_roll: 0.1565, l_elbow: 0.3015, r_shoulder_pitch: -0.0394, r_shoulder_roll: -0.1837, r_elbow: 0.3512, l_hip_yaw: 0.0314,
    l_hip_roll: -0.0392, l_hip_pitch: 0.1831, l_knee: 0.6923, l_ankle_pitch: 0.4693, l_ankle_roll: 0.0382, r_hip_yaw: 0.0284, r_hip_roll: 0.0348, r_hip_pitch: 0.3136, r_knee: 0.737, r_ankle_pitch: 0.3836,
    r_ankle_roll: -0.036}
- beat: 10
  pose: {head_pan: -0.0161, head_tilt: -0.1699, l_shoulder_pitch: -0.031, l_shoulder_roll: 0.1555, l_elbow: 0.3117, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.1832, r_elbow: 0.3446, l_hip_yaw: 0.0317,
    l_hip_roll: -0.0416, l_hip_pitch: 0.1839, l_knee: 0.6906, l_ankle_pitch: 0.4678, l_ankle_roll: 0.0389, r_hip_yaw: 0.0288, r_hip_roll: 0.0324, r_hip_pitch: 0.3159, r_knee: 0.7383, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0352}
- beat: 10.125
  pose: {head_pan: -0.0152, head_tilt: -0.1687, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.1541, l_elbow: 0.3214, r_shoulder_pitch: -0.0326, r_shoulder_roll: -0.182, r_elbow: 0.3347, l_hip_yaw: 0.0322,
    l_hip_roll: -0.0439, l_hip_pitch: 0.184, l_knee: 0.689, l_ankle_pitch: 0.4666, l_ankle_roll: 0.0397, r_hip_yaw: 0.0293, r_hip_roll: 0.0302, r_hip_pitch: 0.3177, r_knee: 0.7397, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0345}
- beat: 10.25
  pose: {head_pan: -0.0145, head_tilt: -0.1675, l_shoulder_pitch: -0.0271, l_shoulder_roll: 0.152, l_elbow: 0.3269, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.1811, r_elbow: 0.3221, l_hip_yaw: 0.0325,
    l_hip_roll: -0.046, l_hip_pitch: 0.1839, l_knee: 0.6876, l_ankle_pitch: 0.4655, l_ankle_roll: 0.0404, r_hip_yaw: 0.0297, r_hip_roll: 0.028, r_hip_pitch: 0.319, r_knee: 0.7412, r_ankle_pitch: 0.384,
    r_ankle_roll: -0.0338}
- beat: 10.375
  pose: {head_pan: -0.014, head_tilt: -0.1662, l_shoulder_pitch: -0.0247, l_shoulder_roll: 0.1497, l_elbow: 0.3273, r_shoulder_pitch: -0.015, r_shoulder_roll: -0.1818, r_elbow: 0.3109, l_hip_yaw: 0.0321,
    l_hip_roll: -0.0482, l_hip_pitch: 0.184, l_knee: 0.6863, l_ankle_pitch: 0.4643, l_ankle_roll: 0.0412, r_hip_yaw: 0.0293, r_hip_roll: 0.0258, r_hip_pitch: 0.3203, r_knee: 0.7425, r_ankle_pitch: 0.3844,
    r_ankle_roll: -0.033}
- beat: 10.5
  pose: {head_pan: -0.0137, head_tilt: -0.1646, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.1475, l_elbow: 0.3233, r_shoulder_pitch: -0.007, r_shoulder_roll: -0.1837, r_elbow: 0.305, l_hip_yaw: 0.0305,
    l_hip_roll: -0.0507, l_hip_pitch: 0.1843, l_knee: 0.6849, l_ankle_pitch: 0.4629, l_ankle_roll: 0.0421, r_hip_yaw: 0.0277, r_hip_roll: 0.0233, r_hip_pitch: 0.3213, r_knee: 0.744, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0321}
- beat: 10.625
  pose: {head_pan: -0.0132, head_tilt: -0.1635, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1459, l_elbow: 0.3175, r_shoulder_pitch: -0.0036, r_shoulder_roll: -0.1856, r_elbow: 0.3044, l_hip_yaw: 0.0279,
    l_hip_roll: -0.0535, l_hip_pitch: 0.1838, l_knee: 0.6835, l_ankle_pitch: 0.4617, l_ankle_roll: 0.0431, r_hip_yaw: 0.0251, r_hip_roll: 0.0205, r_hip_pitch: 0.3215, r_knee: 0.7459, r_ankle_pitch: 0.3864,
    r_ankle_roll: -0.0311}
- beat: 10.75
  pose: {head_pan: -0.0125, head_tilt: -0.1631, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1453, l_elbow: 0.313, r_shoulder_pitch: -0.0032, r_shoulder_roll: -0.1862, r_elbow: 0.3041, l_hip_yaw: 0.0246,
    l_hip_roll: -0.0563, l_hip_pitch: 0.1825, l_knee: 0.6823, l_ankle_pitch: 0.4609, l_ankle_roll: 0.044, r_hip_yaw: 0.0217, r_hip_roll: 0.0178, r_hip_pitch: 0.3206, r_knee: 0.7481, r_ankle_pitch: 0.3886,
    r_ankle_roll: -0.0301}
- beat: 10.875
  pose: {head_pan: -0.012, head_tilt: -0.1633, l_shoulder_pitch: -0.0164, l_shoulder_roll: 0.1453, l_elbow: 0.3101, r_shoulder_pitch: -0.0034, r_shoulder_roll: -0.1861, r_elbow: 0.3019, l_hip_yaw: 0.0208,
    l_hip_roll: -0.0588, l_hip_pitch: 0.1809, l_knee: 0.6814, l_ankle_pitch: 0.4603, l_ankle_roll: 0.0448, r_hip_yaw: 0.0179, r_hip_roll: 0.0153, r_hip_pitch: 0.3191, r_knee: 0.7501, r_ankle_pitch: 0.3909,
    r_ankle_roll: -0.0293}
- beat: 11
  pose: {head_pan: -0.0118, head_tilt: -0.1636, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1456, l_elbow: 0.3073, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.1862, r_elbow: 0.2993, l_hip_yaw: 0.017,
    l_hip_roll: -0.0608, l_hip_pitch: 0.1797, l_knee: 0.6807, l_ankle_pitch: 0.4598, l_ankle_roll: 0.0455, r_hip_yaw: 0.0139, r_hip_roll: 0.0134, r_hip_pitch: 0.3175, r_knee: 0.7517, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0287}
- beat: 11.125
  pose: {head_pan: -0.0116, head_tilt: -0.164, l_shoulder_pitch: -0.0155, l_shoulder_roll: 0.1455, l_elbow: 0.3032, r_shoulder_pitch: -0.0044, r_shoulder_roll: -0.187, r_elbow: 0.299, l_hip_yaw: 0.0138,
    l_hip_roll: -0.0625, l_hip_pitch: 0.1789, l_knee: 0.6801, l_ankle_pitch: 0.4593, l_ankle_roll: 0.0461, r_hip_yaw: 0.0106, r_hip_roll: 0.0116, r_hip_pitch: 0.3164, r_knee: 0.753, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0281}
- beat: 11.25
  pose: {head_pan: -0.0115, head_tilt: -0.1645, l_shoulder_pitch: -0.0153, l_shoulder_roll: 0.145, l_elbow: 0.2987, r_shoulder_pitch: -0.0057, r_shoulder_roll: -0.1882, r_elbow: 0.3005, l_hip_yaw: 0.0116,
    l_hip_roll: -0.0641, l_hip_pitch: 0.178, l_knee: 0.6795, l_ankle_pitch: 0.4588, l_ankle_roll: 0.0467, r_hip_yaw: 0.0084, r_hip_roll: 0.01, r_hip_pitch: 0.3157, r_knee: 0.7543, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.0275}
- beat: 11.375
  pose: {head_pan: -0.0114, head_tilt: -0.1651, l_shoulder_pitch: -0.0168, l_shoulder_roll: 0.1446, l_elbow: 0.2954, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.1898, r_elbow: 0.3021, l_hip_yaw: 0.0102,
    l_hip_roll: -0.0655, l_hip_pitch: 0.1771, l_knee: 0.6789, l_ankle_pitch: 0.4586, l_ankle_roll: 0.0472, r_hip_yaw: 0.007, r_hip_roll: 0.0086, r_hip_pitch: 0.3151, r_knee: 0.7554, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.027}
- beat: 11.5
  pose: {head_pan: -0.0115, head_tilt: -0.1656, l_shoulder_pitch: -0.0199, l_shoulder_roll: 0.1444, l_elbow: 0.2937, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.1916, r_elbow: 0.303, l_hip_yaw: 0.0094,
    l_hip_roll: -0.0666, l_hip_pitch: 0.1764, l_knee: 0.6784, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0476, r_hip_yaw: 0.0061, r_hip_roll: 0.0076, r_hip_pitch: 0.3147, r_knee: 0.7563, r_ankle_pitch: 0.3981,
    r_ankle_roll: -0.0266}
- beat: 11.625
  pose: {head_pan: -0.0115, head_tilt: -0.1658, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.1443, l_elbow: 0.2927, r_shoulder_pitch: -0.0061, r_shoulder_roll: -0.193, r_elbow: 0.3037, l_hip_yaw: 0.0088,
    l_hip_roll: -0.0674, l_hip_pitch: 0.1758, l_knee: 0.678, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0479, r_hip_yaw: 0.0055, r_hip_roll: 0.0067, r_hip_pitch: 0.3144, r_knee: 0.757, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0263}
- beat: 11.75
  pose: {head_pan: -0.0114, head_tilt: -0.166, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.1441, l_elbow: 0.2918, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.1937, r_elbow: 0.3046, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0682, l_hip_pitch: 0.1753, l_knee: 0.6776, l_ankle_pitch: 0.4583, l_ankle_roll: 0.0482, r_hip_yaw: 0.0051, r_hip_roll: 0.0059, r_hip_pitch: 0.3144, r_knee: 0.7577, r_ankle_pitch: 0.3994,
    r_ankle_roll: -0.026}
- beat: 11.875
  pose: {head_pan: -0.0114, head_tilt: -0.1665, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.1441, l_elbow: 0.2908, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.1941, r_elbow: 0.3054, l_hip_yaw: 0.0082,
    l_hip_roll: -0.069, l_hip_pitch: 0.1749, l_knee: 0.6771, l_ankle_pitch: 0.4581, l_ankle_roll: 0.0484, r_hip_yaw: 0.0049, r_hip_roll: 0.0051, r_hip_pitch: 0.3144, r_knee: 0.7583, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.0258}
- beat: 12
  pose: {head_pan: -0.0112, head_tilt: -0.167, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.1443, l_elbow: 0.289, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.1944, r_elbow: 0.306, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0697, l_hip_pitch: 0.1745, l_knee: 0.6767, l_ankle_pitch: 0.458, l_ankle_roll: 0.0486, r_hip_yaw: 0.0051, r_hip_roll: 0.0044, r_hip_pitch: 0.3145, r_knee: 0.7589, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0256}
- beat: 12.125
  pose: {head_pan: -0.0109, head_tilt: -0.1672, l_shoulder_pitch: -0.0299, l_shoulder_roll: 0.1445, l_elbow: 0.2862, r_shoulder_pitch: -0.0045, r_shoulder_roll: -0.1946, r_elbow: 0.3068, l_hip_yaw: 0.0091,
    l_hip_roll: -0.0702, l_hip_pitch: 0.1741, l_knee: 0.6763, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0488, r_hip_yaw: 0.0058, r_hip_roll: 0.0039, r_hip_pitch: 0.3149, r_knee: 0.7595, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0254}
- beat: 12.25
  pose: {head_pan: -0.0106, head_tilt: -0.167, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.1446, l_elbow: 0.2836, r_shoulder_pitch: -0.0039, r_shoulder_roll: -0.1947, r_elbow: 0.3084, l_hip_yaw: 0.0103,
    l_hip_roll: -0.0707, l_hip_pitch: 0.1739, l_knee: 0.6758, l_ankle_pitch: 0.4578, l_ankle_roll: 0.0489, r_hip_yaw: 0.0071, r_hip_roll: 0.0034, r_hip_pitch: 0.3156, r_knee: 0.7599, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0252}
- beat: 12.375
  pose: {head_pan: -0.0102, head_tilt: -0.1664, l_shoulder_pitch: -0.0309, l_shoulder_roll: 0.1444, l_elbow: 0.2825, r_shoulder_pitch: -0.0037, r_shoulder_roll: -0.1948, r_elbow: 0.3109, l_hip_yaw: 0.012,
    l_hip_roll: -0.0712, l_hip_pitch: 0.174, l_knee: 0.6752, l_ankle_pitch: 0.4576, l_ankle_roll: 0.0491, r_hip_yaw: 0.0087, r_hip_roll: 0.0028, r_hip_pitch: 0.3168, r_knee: 0.7603, r_ankle_pitch: 0.4,
    r_ankle_roll: -0.0251}
- beat: 12.5
  pose: {head_pan: -0.0099, head_tilt: -0.1655, l_shoulder_pitch: -0.0312, l_shoulder_roll: 0.1442, l_elbow: 0.2829, r_shoulder_pitch: -0.0038, r_shoulder_roll: -0.1949, r_elbow: 0.314, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1744, l_knee: 0.6746, l_ankle_pitch: 0.4572, l_ankle_roll: 0.0492, r_hip_yaw: 0.0105, r_hip_roll: 0.0023, r_hip_pitch: 0.3182, r_knee: 0.7606, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0249}
- beat: 12.625
  pose: {head_pan: -0.0098, head_tilt: -0.1648, l_shoulder_pitch: -0.0306, l_shoulder_roll: 0.1439, l_elbow: 0.2843, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.1954, r_elbow: 0.3179, l_hip_yaw: 0.015,
    l_hip_roll: -0.0722, l_hip_pitch: 0.175, l_knee: 0.674, l_ankle_pitch: 0.4568, l_ankle_roll: 0.0494, r_hip_yaw: 0.0119, r_hip_roll: 0.0019, r_hip_pitch: 0.3196, r_knee: 0.7608, r_ankle_pitch: 0.399,
    r_ankle_roll: -0.0247}
- beat: 12.75
  pose: {head_pan: -0.0097, head_tilt: -0.1646, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.1434, l_elbow: 0.2863, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.1961, r_elbow: 0.3223, l_hip_yaw: 0.0159,
    l_hip_roll: -0.0727, l_hip_pitch: 0.1755, l_knee: 0.6735, l_ankle_pitch: 0.4563, l_ankle_roll: 0.0495, r_hip_yaw: 0.0128, r_hip_roll: 0.0014, r_hip_pitch: 0.3208, r_knee: 0.761, r_ankle_pitch: 0.3986,
    r_ankle_roll: -0.0246}
- beat: 12.875
  pose: {head_pan: -0.0096, head_tilt: -0.1649, l_shoulder_pitch: -0.0287, l_shoulder_roll: 0.1427, l_elbow: 0.2885, r_shoulder_pitch: -0.0078, r_shoulder_roll: -0.1969, r_elbow: 0.3266, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0732, l_hip_pitch: 0.1757, l_knee: 0.673, l_ankle_pitch: 0.456, l_ankle_roll: 0.0497, r_hip_yaw: 0.0136, r_hip_roll: 0.0008, r_hip_pitch: 0.3218, r_knee: 0.7613, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0243}
- beat: 13
  pose: {head_pan: -0.0091, head_tilt: -0.1657, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.1419, l_elbow: 0.2907, r_shoulder_pitch: -0.0096, r_shoulder_roll: -0.1977, r_elbow: 0.3306, l_hip_yaw: 0.0174,
    l_hip_roll: -0.074, l_hip_pitch: 0.1757, l_knee: 0.6724, l_ankle_pitch: 0.4557, l_ankle_roll: 0.05, r_hip_yaw: 0.0144, r_hip_roll: 0.0001, r_hip_pitch: 0.3225, r_knee: 0.7618, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0241}
- beat: 13.125
  pose: {head_pan: -0.0084, head_tilt: -0.1667, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.1416, l_elbow: 0.2929, r_shoulder_pitch: -0.0115, r_shoulder_roll: -0.1986, r_elbow: 0.3343, l_hip_yaw: 0.018,
    l_hip_roll: -0.0749, l_hip_pitch: 0.1753, l_knee: 0.6718, l_ankle_pitch: 0.4555, l_ankle_roll: 0.0503, r_hip_yaw: 0.0149, r_hip_roll: -0.0009, r_hip_pitch: 0.3229, r_knee: 0.7626, r_ankle_pitch: 0.3987,
    r_ankle_roll: -0.0238}
- beat: 13.25
  pose: {head_pan: -0.0075, head_tilt: -0.1682, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.142, l_elbow: 0.2951, r_shoulder_pitch: -0.0135, r_shoulder_roll: -0.1997, r_elbow: 0.3378, l_hip_yaw: 0.0183,
    l_hip_roll: -0.076, l_hip_pitch: 0.1746, l_knee: 0.6711, l_ankle_pitch: 0.4553, l_ankle_roll: 0.0507, r_hip_yaw: 0.0152, r_hip_roll: -0.002, r_hip_pitch: 0.3232, r_knee: 0.7636, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0234}
- beat: 13.375
  pose: {head_pan: -0.0064, head_tilt: -0.1701, l_shoulder_pitch: -0.0282, l_shoulder_roll: 0.1431, l_elbow: 0.2973, r_shoulder_pitch: -0.0153, r_shoulder_roll: -0.2008, r_elbow: 0.3409, l_hip_yaw: 0.0185,
    l_hip_roll: -0.0773, l_hip_pitch: 0.1735, l_knee: 0.6704, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0511, r_hip_yaw: 0.0154, r_hip_roll: -0.0034, r_hip_pitch: 0.3231, r_knee: 0.7649, r_ankle_pitch: 0.4001,
    r_ankle_roll: -0.023}
- beat: 13.5
  pose: {head_pan: -0.0052, head_tilt: -0.1725, l_shoulder_pitch: -0.0279, l_shoulder_roll: 0.1444, l_elbow: 0.2994, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.2018, r_elbow: 0.3433, l_hip_yaw: 0.0186,
    l_hip_roll: -0.0788, l_hip_pitch: 0.1721, l_knee: 0.6697, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0515, r_hip_yaw: 0.0154, r_hip_roll: -0.0048, r_hip_pitch: 0.3228, r_knee: 0.7664, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0225}
- beat: 13.625
  pose: {head_pan: -0.0042, head_tilt: -0.1748, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.1453, l_elbow: 0.3013, r_shoulder_pitch: -0.0185, r_shoulder_roll: -0.2027, r_elbow: 0.345, l_hip_yaw: 0.0183,
    l_hip_roll: -0.0801, l_hip_pitch: 0.1708, l_knee: 0.6691, l_ankle_pitch: 0.455, l_ankle_roll: 0.052, r_hip_yaw: 0.0151, r_hip_roll: -0.0062, r_hip_pitch: 0.3223, r_knee: 0.7677, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0221}
- beat: 13.75
  pose: {head_pan: -0.0037, head_tilt: -0.1763, l_shoulder_pitch: -0.0284, l_shoulder_roll: 0.1461, l_elbow: 0.3031, r_shoulder_pitch: -0.0207, r_shoulder_roll: -0.2036, r_elbow: 0.3464, l_hip_yaw: 0.0173,
    l_hip_roll: -0.0811, l_hip_pitch: 0.1701, l_knee: 0.6687, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0523, r_hip_yaw: 0.0141, r_hip_roll: -0.0071, r_hip_pitch: 0.3218, r_knee: 0.7686, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0217}
- beat: 13.875
  pose: {head_pan: -0.0036, head_tilt: -0.1769, l_shoulder_pitch: -0.029, l_shoulder_roll: 0.1468, l_elbow: 0.3045, r_shoulder_pitch: -0.023, r_shoulder_roll: -0.204, r_elbow: 0.3474, l_hip_yaw: 0.0158,
    l_hip_roll: -0.0814, l_hip_pitch: 0.1701, l_knee: 0.6687, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0524, r_hip_yaw: 0.0125, r_hip_roll: -0.0075, r_hip_pitch: 0.3214, r_knee: 0.7688, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0216}
- beat: 14
  pose: {head_pan: -0.0037, head_tilt: -0.1768, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.1472, l_elbow: 0.3056, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.2038, r_elbow: 0.348, l_hip_yaw: 0.0143,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1708, l_knee: 0.6687, l_ankle_pitch: 0.4544, l_ankle_roll: 0.0524, r_hip_yaw: 0.0111, r_hip_roll: -0.0075, r_hip_pitch: 0.3214, r_knee: 0.7685, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0216}
- beat: 14.125
  pose: {head_pan: -0.0037, head_tilt: -0.1763, l_shoulder_pitch: -0.0324, l_shoulder_roll: 0.147, l_elbow: 0.3065, r_shoulder_pitch: -0.0251, r_shoulder_roll: -0.203, r_elbow: 0.3479, l_hip_yaw: 0.0132,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1717, l_knee: 0.6686, l_ankle_pitch: 0.454, l_ankle_roll: 0.0524, r_hip_yaw: 0.01, r_hip_roll: -0.0075, r_hip_pitch: 0.3218, r_knee: 0.7682, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.0216}
- beat: 14.25
  pose: {head_pan: -0.0036, head_tilt: -0.1753, l_shoulder_pitch: -0.0347, l_shoulder_roll: 0.1462, l_elbow: 0.3072, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.2019, r_elbow: 0.3473, l_hip_yaw: 0.0122,
    l_hip_roll: -0.0818, l_hip_pitch: 0.1728, l_knee: 0.6683, l_ankle_pitch: 0.4534, l_ankle_roll: 0.0525, r_hip_yaw: 0.0091, r_hip_roll: -0.0079, r_hip_pitch: 0.3226, r_knee: 0.768, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.0215}
- beat: 14.375
  pose: {head_pan: -0.0033, head_tilt: -0.1738, l_shoulder_pitch: -0.0361, l_shoulder_roll: 0.1454, l_elbow: 0.3073, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.2007, r_elbow: 0.3461, l_hip_yaw: 0.0113,
    l_hip_roll: -0.0822, l_hip_pitch: 0.1738, l_knee: 0.6679, l_ankle_pitch: 0.4527, l_ankle_roll: 0.0526, r_hip_yaw: 0.0083, r_hip_roll: -0.0083, r_hip_pitch: 0.3235, r_knee: 0.7679, r_ankle_pitch: 0.4031,
    r_ankle_roll: -0.0214}
- beat: 14.5
  pose: {head_pan: -0.003, head_tilt: -0.1722, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1446, l_elbow: 0.3069, r_shoulder_pitch: -0.024, r_shoulder_roll: -0.1995, r_elbow: 0.3444, l_hip_yaw: 0.0105,
    l_hip_roll: -0.0827, l_hip_pitch: 0.1748, l_knee: 0.6675, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0528, r_hip_yaw: 0.0075, r_hip_roll: -0.0087, r_hip_pitch: 0.3244, r_knee: 0.7678, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0212}
- beat: 14.625
  pose: {head_pan: -0.0028, head_tilt: -0.1706, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.1437, l_elbow: 0.3062, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.1983, r_elbow: 0.3434, l_hip_yaw: 0.0098,
    l_hip_roll: -0.083, l_hip_pitch: 0.1756, l_knee: 0.6673, l_ankle_pitch: 0.4516, l_ankle_roll: 0.0529, r_hip_yaw: 0.0068, r_hip_roll: -0.0091, r_hip_pitch: 0.325, r_knee: 0.7677, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0211}
- beat: 14.75
  pose: {head_pan: -0.0026, head_tilt: -0.1692, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.1427, l_elbow: 0.3057, r_shoulder_pitch: -0.0254, r_shoulder_roll: -0.1972, r_elbow: 0.344, l_hip_yaw: 0.0093,
    l_hip_roll: -0.0833, l_hip_pitch: 0.1761, l_knee: 0.667, l_ankle_pitch: 0.4512, l_ankle_roll: 0.053, r_hip_yaw: 0.0064, r_hip_roll: -0.0094, r_hip_pitch: 0.3255, r_knee: 0.7678, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.021}
- beat: 14.875
  pose: {head_pan: -0.0023, head_tilt: -0.1682, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1419, l_elbow: 0.3053, r_shoulder_pitch: -0.0277, r_shoulder_roll: -0.197, r_elbow: 0.347, l_hip_yaw: 0.0092,
    l_hip_roll: -0.0836, l_hip_pitch: 0.1763, l_knee: 0.6667, l_ankle_pitch: 0.451, l_ankle_roll: 0.0531, r_hip_yaw: 0.0063, r_hip_roll: -0.0097, r_hip_pitch: 0.3258, r_knee: 0.7679, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0209}
- beat: 15
  pose: {head_pan: -0.002, head_tilt: -0.1674, l_shoulder_pitch: -0.036, l_shoulder_roll: 0.1414, l_elbow: 0.3044, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.1979, r_elbow: 0.3522, l_hip_yaw: 0.0094,
    l_hip_roll: -0.084, l_hip_pitch: 0.1763, l_knee: 0.6665, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0532, r_hip_yaw: 0.0065, r_hip_roll: -0.0101, r_hip_pitch: 0.3262, r_knee: 0.7681, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0208}
- beat: 15.125
  pose: {head_pan: -0.0016, head_tilt: -0.1667, l_shoulder_pitch: -0.0351, l_shoulder_roll: 0.1414, l_elbow: 0.3027, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.1994, r_elbow: 0.3584, l_hip_yaw: 0.0097,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1762, l_knee: 0.6662, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0534, r_hip_yaw: 0.0068, r_hip_roll: -0.0104, r_hip_pitch: 0.3264, r_knee: 0.7684, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0206}
- beat: 15.25
  pose: {head_pan: -0.0011, head_tilt: -0.1662, l_shoulder_pitch: -0.0341, l_shoulder_roll: 0.1417, l_elbow: 0.3004, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.2009, r_elbow: 0.3638, l_hip_yaw: 0.0101,
    l_hip_roll: -0.0847, l_hip_pitch: 0.1761, l_knee: 0.666, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0535, r_hip_yaw: 0.0072, r_hip_roll: -0.0107, r_hip_pitch: 0.3267, r_knee: 0.7687, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0205}
- beat: 15.375
  pose: {head_pan: -0.0007, head_tilt: -0.1656, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.142, l_elbow: 0.2981, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.2018, r_elbow: 0.3679, l_hip_yaw: 0.0105,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1761, l_knee: 0.6658, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0536, r_hip_yaw: 0.0076, r_hip_roll: -0.011, r_hip_pitch: 0.327, r_knee: 0.7688, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0204}
- beat: 15.5
  pose: {head_pan: -0.0004, head_tilt: -0.1647, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.1422, l_elbow: 0.2962, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.202, r_elbow: 0.3703, l_hip_yaw: 0.0106,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1766, l_knee: 0.6657, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0536, r_hip_yaw: 0.0077, r_hip_roll: -0.011, r_hip_pitch: 0.3275, r_knee: 0.7687, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0204}
- beat: 15.625
  pose: {head_pan: -0.0002, head_tilt: -0.1632, l_shoulder_pitch: -0.0292, l_shoulder_roll: 0.1424, l_elbow: 0.2944, r_shoulder_pitch: -0.0369, r_shoulder_roll: -0.2015, r_elbow: 0.3711, l_hip_yaw: 0.0102,
    l_hip_roll: -0.0847, l_hip_pitch: 0.1778, l_knee: 0.6657, l_ankle_pitch: 0.4499, l_ankle_roll: 0.0535, r_hip_yaw: 0.0074, r_hip_roll: -0.0108, r_hip_pitch: 0.3284, r_knee: 0.7681, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0205}
- beat: 15.75
  pose: {head_pan: -0.0003, head_tilt: -0.1616, l_shoulder_pitch: -0.0257, l_shoulder_roll: 0.1429, l_elbow: 0.2921, r_shoulder_pitch: -0.0361, r_shoulder_roll: -0.2012, r_elbow: 0.3714, l_hip_yaw: 0.0093,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1794, l_knee: 0.6657, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0534, r_hip_yaw: 0.0066, r_hip_roll: -0.0104, r_hip_pitch: 0.3293, r_knee: 0.7673, r_ankle_pitch: 0.4011,
    r_ankle_roll: -0.0206}
- beat: 15.875
  pose: {head_pan: -0.0006, head_tilt: -0.1605, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.1431, l_elbow: 0.2884, r_shoulder_pitch: -0.036, r_shoulder_roll: -0.2015, r_elbow: 0.3725, l_hip_yaw: 0.008,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1808, l_knee: 0.6658, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0533, r_hip_yaw: 0.0053, r_hip_roll: -0.0103, r_hip_pitch: 0.3299, r_knee: 0.7667, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0206}
- beat: 16
  pose: {head_pan: -0.001, head_tilt: -0.1602, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.1421, l_elbow: 0.2829, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.2023, r_elbow: 0.3746, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1817, l_knee: 0.6659, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0534, r_hip_yaw: 0.0036, r_hip_roll: -0.0104, r_hip_pitch: 0.3299, r_knee: 0.7664, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0206}
