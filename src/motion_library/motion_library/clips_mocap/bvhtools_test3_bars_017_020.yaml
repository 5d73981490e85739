# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_017_020
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 17-20, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.005, head_tilt: -0.184, l_shoulder_pitch: -0.0458, l_shoulder_roll: 0.146, l_elbow: 0.3144, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.208, r_elbow: 0.3834, l_hip_yaw: 0.0396,
    l_hip_roll: -0.056, l_hip_pitch: 0.172, l_knee: 0.6815, l_ankle_pitch: 0.4667, l_ankle_roll: 0.0441, r_hip_yaw: 0.0365, r_hip_roll: 0.018, r_hip_pitch: 0.3176, r_knee: 0.7518, r_ankle_pitch: 0.3914,
    r_ankle_roll: -0.0299}
- beat: 0.125
  pose: {head_pan: -0.0053, head_tilt: -0.1835, l_shoulder_pitch: -0.044, l_shoulder_roll: 0.146, l_elbow: 0.32, r_shoulder_pitch: -0.0539, r_shoulder_roll: -0.2085, r_elbow: 0.3814, l_hip_yaw: 0.0392,
    l_hip_roll: -0.057, l_hip_pitch: 0.173, l_knee: 0.6808, l_ankle_pitch: 0.4657, l_ankle_roll: 0.0445, r_hip_yaw: 0.0361, r_hip_roll: 0.017, r_hip_pitch: 0.319, r_knee: 0.752, r_ankle_pitch: 0.3911, r_ankle_roll: -0.0296}
- beat: 0.25
  pose: {head_pan: -0.0057, head_tilt: -0.1827, l_shoulder_pitch: -0.0418, l_shoulder_roll: 0.1465, l_elbow: 0.3294, r_shoulder_pitch: -0.0513, r_shoulder_roll: -0.2093, r_elbow: 0.378, l_hip_yaw: 0.0387,
    l_hip_roll: -0.0584, l_hip_pitch: 0.1745, l_knee: 0.6798, l_ankle_pitch: 0.4644, l_ankle_roll: 0.0449, r_hip_yaw: 0.0357, r_hip_roll: 0.0156, r_hip_pitch: 0.321, r_knee: 0.7524, r_ankle_pitch: 0.3906,
    r_ankle_roll: -0.0291}
- beat: 0.375
  pose: {head_pan: -0.0062, head_tilt: -0.1822, l_shoulder_pitch: -0.0415, l_shoulder_roll: 0.1466, l_elbow: 0.3424, r_shoulder_pitch: -0.048, r_shoulder_roll: -0.2117, r_elbow: 0.3735, l_hip_yaw: 0.0387,
    l_hip_roll: -0.0605, l_hip_pitch: 0.1757, l_knee: 0.6783, l_ankle_pitch: 0.4629, l_ankle_roll: 0.0457, r_hip_yaw: 0.0358, r_hip_roll: 0.0134, r_hip_pitch: 0.3233, r_knee: 0.7533, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0283}
- beat: 0.5
  pose: {head_pan: -0.0055, head_tilt: -0.1833, l_shoulder_pitch: -0.0447, l_shoulder_roll: 0.1428, l_elbow: 0.3523, r_shoulder_pitch: -0.0474, r_shoulder_roll: -0.2167, r_elbow: 0.3723, l_hip_yaw: 0.04,
    l_hip_roll: -0.0645, l_hip_pitch: 0.175, l_knee: 0.6757, l_ankle_pitch: 0.4615, l_ankle_roll: 0.0471, r_hip_yaw: 0.0371, r_hip_roll: 0.0094, r_hip_pitch: 0.3257, r_knee: 0.7561, r_ankle_pitch: 0.3913,
    r_ankle_roll: -0.0268}
- beat: 0.625
  pose: {head_pan: -0.0051, head_tilt: -0.1849, l_shoulder_pitch: -0.0451, l_shoulder_roll: 0.1408, l_elbow: 0.357, r_shoulder_pitch: -0.0505, r_shoulder_roll: -0.2185, r_elbow: 0.3754, l_hip_yaw: 0.0399,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1736, l_knee: 0.6734, l_ankle_pitch: 0.4603, l_ankle_roll: 0.0484, r_hip_yaw: 0.0369, r_hip_roll: 0.0056, r_hip_pitch: 0.3268, r_knee: 0.7591, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0255}
- beat: 0.75
  pose: {head_pan: -0.0053, head_tilt: -0.1861, l_shoulder_pitch: -0.0424, l_shoulder_roll: 0.1421, l_elbow: 0.3564, r_shoulder_pitch: -0.0538, r_shoulder_roll: -0.2174, r_elbow: 0.3783, l_hip_yaw: 0.0377,
    l_hip_roll: -0.0709, l_hip_pitch: 0.1724, l_knee: 0.6721, l_ankle_pitch: 0.4596, l_ankle_roll: 0.0492, r_hip_yaw: 0.0348, r_hip_roll: 0.003, r_hip_pitch: 0.3264, r_knee: 0.7613, r_ankle_pitch: 0.3948,
    r_ankle_roll: -0.0247}
- beat: 0.875
  pose: {head_pan: -0.0055, head_tilt: -0.1866, l_shoulder_pitch: -0.04, l_shoulder_roll: 0.1432, l_elbow: 0.3541, r_shoulder_pitch: -0.0544, r_shoulder_roll: -0.2163, r_elbow: 0.3776, l_hip_yaw: 0.036,
    l_hip_roll: -0.0725, l_hip_pitch: 0.1716, l_knee: 0.6714, l_ankle_pitch: 0.4591, l_ankle_roll: 0.0497, r_hip_yaw: 0.033, r_hip_roll: 0.0014, r_hip_pitch: 0.326, r_knee: 0.7627, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.0243}
- beat: 1
  pose: {head_pan: -0.0057, head_tilt: -0.1868, l_shoulder_pitch: -0.0386, l_shoulder_roll: 0.1437, l_elbow: 0.3522, r_shoulder_pitch: -0.054, r_shoulder_roll: -0.2157, r_elbow: 0.3761, l_hip_yaw: 0.0349,
    l_hip_roll: -0.0735, l_hip_pitch: 0.1712, l_knee: 0.671, l_ankle_pitch: 0.4588, l_ankle_roll: 0.05, r_hip_yaw: 0.0319, r_hip_roll: 0.0004, r_hip_pitch: 0.3258, r_knee: 0.7634, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.024}
- beat: 1.125
  pose: {head_pan: -0.0059, head_tilt: -0.1867, l_shoulder_pitch: -0.0369, l_shoulder_roll: 0.1438, l_elbow: 0.3494, r_shoulder_pitch: -0.0528, r_shoulder_roll: -0.215, r_elbow: 0.3734, l_hip_yaw: 0.0337,
    l_hip_roll: -0.0743, l_hip_pitch: 0.1709, l_knee: 0.6707, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0502, r_hip_yaw: 0.0307, r_hip_roll: -0.0004, r_hip_pitch: 0.3256, r_knee: 0.7641, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0237}
- beat: 1.25
  pose: {head_pan: -0.0063, head_tilt: -0.1862, l_shoulder_pitch: -0.034, l_shoulder_roll: 0.1436, l_elbow: 0.344, r_shoulder_pitch: -0.0509, r_shoulder_roll: -0.2138, r_elbow: 0.3687, l_hip_yaw: 0.0315,
    l_hip_roll: -0.0757, l_hip_pitch: 0.1709, l_knee: 0.6701, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0507, r_hip_yaw: 0.0285, r_hip_roll: -0.0018, r_hip_pitch: 0.3254, r_knee: 0.765, r_ankle_pitch: 0.3982,
    r_ankle_roll: -0.0233}
- beat: 1.375
  pose: {head_pan: -0.0067, head_tilt: -0.1842, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.1421, l_elbow: 0.3336, r_shoulder_pitch: -0.0498, r_shoulder_roll: -0.2121, r_elbow: 0.3641, l_hip_yaw: 0.0276,
    l_hip_roll: -0.0779, l_hip_pitch: 0.1715, l_knee: 0.6691, l_ankle_pitch: 0.4564, l_ankle_roll: 0.0514, r_hip_yaw: 0.0245, r_hip_roll: -0.0039, r_hip_pitch: 0.3256, r_knee: 0.7661, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0225}
- beat: 1.5
  pose: {head_pan: -0.0066, head_tilt: -0.1813, l_shoulder_pitch: -0.0262, l_shoulder_roll: 0.1384, l_elbow: 0.3223, r_shoulder_pitch: -0.0549, r_shoulder_roll: -0.2099, r_elbow: 0.3659, l_hip_yaw: 0.0214,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1723, l_knee: 0.6674, l_ankle_pitch: 0.4543, l_ankle_roll: 0.0527, r_hip_yaw: 0.0184, r_hip_roll: -0.0076, r_hip_pitch: 0.326, r_knee: 0.768, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0213}
- beat: 1.625
  pose: {head_pan: -0.0061, head_tilt: -0.1807, l_shoulder_pitch: -0.0231, l_shoulder_roll: 0.1345, l_elbow: 0.3176, r_shoulder_pitch: -0.0636, r_shoulder_roll: -0.207, r_elbow: 0.3699, l_hip_yaw: 0.0128,
    l_hip_roll: -0.086, l_hip_pitch: 0.173, l_knee: 0.6654, l_ankle_pitch: 0.4518, l_ankle_roll: 0.0542, r_hip_yaw: 0.0098, r_hip_roll: -0.0122, r_hip_pitch: 0.3257, r_knee: 0.7705, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0197}
- beat: 1.75
  pose: {head_pan: -0.006, head_tilt: -0.1821, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.1325, l_elbow: 0.3186, r_shoulder_pitch: -0.0697, r_shoulder_roll: -0.2055, r_elbow: 0.3729, l_hip_yaw: 0.0048,
    l_hip_roll: -0.09, l_hip_pitch: 0.1739, l_knee: 0.6637, l_ankle_pitch: 0.4494, l_ankle_roll: 0.0555, r_hip_yaw: 0.0018, r_hip_roll: -0.0161, r_hip_pitch: 0.3255, r_knee: 0.7726, r_ankle_pitch: 0.4068,
    r_ankle_roll: -0.0184}
- beat: 1.875
  pose: {head_pan: -0.0061, head_tilt: -0.1834, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.1316, l_elbow: 0.3204, r_shoulder_pitch: -0.0722, r_shoulder_roll: -0.2054, r_elbow: 0.3742, l_hip_yaw: -0.0002,
    l_hip_roll: -0.0924, l_hip_pitch: 0.1745, l_knee: 0.6627, l_ankle_pitch: 0.4479, l_ankle_roll: 0.0564, r_hip_yaw: -0.0031, r_hip_roll: -0.0186, r_hip_pitch: 0.3255, r_knee: 0.7739, r_ankle_pitch: 0.4083,
    r_ankle_roll: -0.0175}
- beat: 2
  pose: {head_pan: -0.0062, head_tilt: -0.1842, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.131, l_elbow: 0.3214, r_shoulder_pitch: -0.0731, r_shoulder_roll: -0.2056, r_elbow: 0.3748, l_hip_yaw: -0.003,
    l_hip_roll: -0.0939, l_hip_pitch: 0.1749, l_knee: 0.6621, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0569, r_hip_yaw: -0.006, r_hip_roll: -0.0201, r_hip_pitch: 0.3255, r_knee: 0.7746, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.017}
- beat: 2.125
  pose: {head_pan: -0.0064, head_tilt: -0.185, l_shoulder_pitch: -0.0199, l_shoulder_roll: 0.1301, l_elbow: 0.3217, r_shoulder_pitch: -0.0735, r_shoulder_roll: -0.206, r_elbow: 0.3751, l_hip_yaw: -0.0059,
    l_hip_roll: -0.0953, l_hip_pitch: 0.1754, l_knee: 0.6615, l_ankle_pitch: 0.446, l_ankle_roll: 0.0574, r_hip_yaw: -0.0088, r_hip_roll: -0.0216, r_hip_pitch: 0.3255, r_knee: 0.7753, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0164}
- beat: 2.25
  pose: {head_pan: -0.0067, head_tilt: -0.1863, l_shoulder_pitch: -0.0218, l_shoulder_roll: 0.1283, l_elbow: 0.3221, r_shoulder_pitch: -0.0741, r_shoulder_roll: -0.2067, r_elbow: 0.3751, l_hip_yaw: -0.011,
    l_hip_roll: -0.0977, l_hip_pitch: 0.1762, l_knee: 0.6605, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0582, r_hip_yaw: -0.014, r_hip_roll: -0.024, r_hip_pitch: 0.3255, r_knee: 0.7764, r_ankle_pitch: 0.4114,
    r_ankle_roll: -0.0155}
- beat: 2.375
  pose: {head_pan: -0.0073, head_tilt: -0.1879, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.125, l_elbow: 0.3249, r_shoulder_pitch: -0.0758, r_shoulder_roll: -0.2068, r_elbow: 0.3737, l_hip_yaw: -0.021,
    l_hip_roll: -0.1012, l_hip_pitch: 0.1776, l_knee: 0.6592, l_ankle_pitch: 0.4421, l_ankle_roll: 0.0595, r_hip_yaw: -0.0239, r_hip_roll: -0.0277, r_hip_pitch: 0.3246, r_knee: 0.778, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0141}
- beat: 2.5
  pose: {head_pan: -0.0083, head_tilt: -0.1897, l_shoulder_pitch: -0.0438, l_shoulder_roll: 0.1238, l_elbow: 0.3392, r_shoulder_pitch: -0.0775, r_shoulder_roll: -0.2048, r_elbow: 0.3663, l_hip_yaw: -0.0357,
    l_hip_roll: -0.105, l_hip_pitch: 0.1793, l_knee: 0.6583, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0607, r_hip_yaw: -0.0385, r_hip_roll: -0.0317, r_hip_pitch: 0.3221, r_knee: 0.7793, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.0126}
- beat: 2.625
  pose: {head_pan: -0.0089, head_tilt: -0.1902, l_shoulder_pitch: -0.0554, l_shoulder_roll: 0.1259, l_elbow: 0.3483, r_shoulder_pitch: -0.0709, r_shoulder_roll: -0.2044, r_elbow: 0.3542, l_hip_yaw: -0.0478,
    l_hip_roll: -0.1076, l_hip_pitch: 0.1817, l_knee: 0.6577, l_ankle_pitch: 0.4369, l_ankle_roll: 0.0616, r_hip_yaw: -0.0506, r_hip_roll: -0.0345, r_hip_pitch: 0.3208, r_knee: 0.7799, r_ankle_pitch: 0.4203,
    r_ankle_roll: -0.0115}
- beat: 2.75
  pose: {head_pan: -0.0092, head_tilt: -0.1895, l_shoulder_pitch: -0.0597, l_shoulder_roll: 0.1281, l_elbow: 0.3463, r_shoulder_pitch: -0.0596, r_shoulder_roll: -0.2053, r_elbow: 0.3444, l_hip_yaw: -0.0557,
    l_hip_roll: -0.1092, l_hip_pitch: 0.1843, l_knee: 0.6571, l_ankle_pitch: 0.4347, l_ankle_roll: 0.0621, r_hip_yaw: -0.0585, r_hip_roll: -0.0364, r_hip_pitch: 0.3208, r_knee: 0.7799, r_ankle_pitch: 0.4212,
    r_ankle_roll: -0.0108}
- beat: 2.875
  pose: {head_pan: -0.0093, head_tilt: -0.1888, l_shoulder_pitch: -0.061, l_shoulder_roll: 0.1293, l_elbow: 0.3426, r_shoulder_pitch: -0.0506, r_shoulder_roll: -0.2052, r_elbow: 0.337, l_hip_yaw: -0.0602,
    l_hip_roll: -0.1101, l_hip_pitch: 0.1859, l_knee: 0.6568, l_ankle_pitch: 0.4332, l_ankle_roll: 0.0623, r_hip_yaw: -0.0629, r_hip_roll: -0.0374, r_hip_pitch: 0.321, r_knee: 0.78, r_ankle_pitch: 0.4216,
    r_ankle_roll: -0.0104}
- beat: 3
  pose: {head_pan: -0.0094, head_tilt: -0.1884, l_shoulder_pitch: -0.0615, l_shoulder_roll: 0.1299, l_elbow: 0.34, r_shoulder_pitch: -0.0449, r_shoulder_roll: -0.2047, r_elbow: 0.3321, l_hip_yaw: -0.0627,
    l_hip_roll: -0.1107, l_hip_pitch: 0.1869, l_knee: 0.6565, l_ankle_pitch: 0.4324, l_ankle_roll: 0.0625, r_hip_yaw: -0.0654, r_hip_roll: -0.038, r_hip_pitch: 0.3212, r_knee: 0.78, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0102}
- beat: 3.125
  pose: {head_pan: -0.0095, head_tilt: -0.1879, l_shoulder_pitch: -0.0614, l_shoulder_roll: 0.1303, l_elbow: 0.337, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.2037, r_elbow: 0.327, l_hip_yaw: -0.065,
    l_hip_roll: -0.1111, l_hip_pitch: 0.1877, l_knee: 0.6564, l_ankle_pitch: 0.4317, l_ankle_roll: 0.0626, r_hip_yaw: -0.0677, r_hip_roll: -0.0385, r_hip_pitch: 0.3213, r_knee: 0.78, r_ankle_pitch: 0.422,
    r_ankle_roll: -0.0101}
- beat: 3.25
  pose: {head_pan: -0.0097, head_tilt: -0.1871, l_shoulder_pitch: -0.061, l_shoulder_roll: 0.1307, l_elbow: 0.3321, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.2017, r_elbow: 0.3196, l_hip_yaw: -0.0687,
    l_hip_roll: -0.1117, l_hip_pitch: 0.1889, l_knee: 0.6562, l_ankle_pitch: 0.4307, l_ankle_roll: 0.0627, r_hip_yaw: -0.0714, r_hip_roll: -0.0393, r_hip_pitch: 0.3213, r_knee: 0.78, r_ankle_pitch: 0.4223,
    r_ankle_roll: -0.0098}
- beat: 3.375
  pose: {head_pan: -0.0101, head_tilt: -0.1858, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1307, l_elbow: 0.3267, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1992, r_elbow: 0.3138, l_hip_yaw: -0.074,
    l_hip_roll: -0.1118, l_hip_pitch: 0.1905, l_knee: 0.6566, l_ankle_pitch: 0.4296, l_ankle_roll: 0.0627, r_hip_yaw: -0.0766, r_hip_roll: -0.0395, r_hip_pitch: 0.3205, r_knee: 0.7794, r_ankle_pitch: 0.4226,
    r_ankle_roll: -0.0097}
- beat: 3.5
  pose: {head_pan: -0.0117, head_tilt: -0.1834, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1298, l_elbow: 0.3262, r_shoulder_pitch: -0.0133, r_shoulder_roll: -0.1994, r_elbow: 0.3143, l_hip_yaw: -0.0781,
    l_hip_roll: -0.1086, l_hip_pitch: 0.1921, l_knee: 0.6591, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0617, r_hip_yaw: -0.0808, r_hip_roll: -0.0364, r_hip_pitch: 0.3179, r_knee: 0.7765, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0106}
- beat: 3.625
  pose: {head_pan: -0.0148, head_tilt: -0.1813, l_shoulder_pitch: -0.0602, l_shoulder_roll: 0.1288, l_elbow: 0.3239, r_shoulder_pitch: -0.0005, r_shoulder_roll: -0.1988, r_elbow: 0.3149, l_hip_yaw: -0.0744,
    l_hip_roll: -0.101, l_hip_pitch: 0.1926, l_knee: 0.6637, l_ankle_pitch: 0.4333, l_ankle_roll: 0.0593, r_hip_yaw: -0.0771, r_hip_roll: -0.0285, r_hip_pitch: 0.3149, r_knee: 0.7711, r_ankle_pitch: 0.4185,
    r_ankle_roll: -0.0133}
- beat: 3.75
  pose: {head_pan: -0.0178, head_tilt: -0.1811, l_shoulder_pitch: -0.0561, l_shoulder_roll: 0.1289, l_elbow: 0.3153, r_shoulder_pitch: 0.0106, r_shoulder_roll: -0.1975, r_elbow: 0.3241, l_hip_yaw: -0.063,
    l_hip_roll: -0.0932, l_hip_pitch: 0.1913, l_knee: 0.668, l_ankle_pitch: 0.4377, l_ankle_roll: 0.0568, r_hip_yaw: -0.0659, r_hip_roll: -0.0203, r_hip_pitch: 0.3135, r_knee: 0.7665, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0162}
- beat: 3.875
  pose: {head_pan: -0.0196, head_tilt: -0.1817, l_shoulder_pitch: -0.0526, l_shoulder_roll: 0.1293, l_elbow: 0.3086, r_shoulder_pitch: 0.0167, r_shoulder_roll: -0.1967, r_elbow: 0.3356, l_hip_yaw: -0.052,
    l_hip_roll: -0.088, l_hip_pitch: 0.1896, l_knee: 0.6704, l_ankle_pitch: 0.441, l_ankle_roll: 0.0551, r_hip_yaw: -0.0549, r_hip_roll: -0.0148, r_hip_pitch: 0.3133, r_knee: 0.7639, r_ankle_pitch: 0.411,
    r_ankle_roll: -0.0182}
- beat: 4
  pose: {head_pan: -0.0204, head_tilt: -0.1824, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.1298, l_elbow: 0.305, r_shoulder_pitch: 0.0199, r_shoulder_roll: -0.1961, r_elbow: 0.3442, l_hip_yaw: -0.0444,
    l_hip_roll: -0.085, l_hip_pitch: 0.1883, l_knee: 0.6718, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0541, r_hip_yaw: -0.0473, r_hip_roll: -0.0115, r_hip_pitch: 0.3135, r_knee: 0.7625, r_ankle_pitch: 0.4089,
    r_ankle_roll: -0.0194}
- beat: 4.125
  pose: {head_pan: -0.0209, head_tilt: -0.1831, l_shoulder_pitch: -0.0507, l_shoulder_roll: 0.1305, l_elbow: 0.3027, r_shoulder_pitch: 0.0222, r_shoulder_roll: -0.1949, r_elbow: 0.3542, l_hip_yaw: -0.0354,
    l_hip_roll: -0.0819, l_hip_pitch: 0.1869, l_knee: 0.6729, l_ankle_pitch: 0.4454, l_ankle_roll: 0.053, r_hip_yaw: -0.0384, r_hip_roll: -0.0083, r_hip_pitch: 0.3142, r_knee: 0.7613, r_ankle_pitch: 0.4066,
    r_ankle_roll: -0.0206}
- beat: 4.25
  pose: {head_pan: -0.0212, head_tilt: -0.1843, l_shoulder_pitch: -0.0524, l_shoulder_roll: 0.1319, l_elbow: 0.3003, r_shoulder_pitch: 0.0249, r_shoulder_roll: -0.1915, r_elbow: 0.3718, l_hip_yaw: -0.0188,
    l_hip_roll: -0.0766, l_hip_pitch: 0.1844, l_knee: 0.6747, l_ankle_pitch: 0.4493, l_ankle_roll: 0.0512, r_hip_yaw: -0.0218, r_hip_roll: -0.0028, r_hip_pitch: 0.3158, r_knee: 0.7592, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0227}
- beat: 4.375
  pose: {head_pan: -0.0201, head_tilt: -0.1855, l_shoulder_pitch: -0.0598, l_shoulder_roll: 0.1339, l_elbow: 0.3, r_shoulder_pitch: 0.0258, r_shoulder_roll: -0.182, r_elbow: 0.3952, l_hip_yaw: 0.0107, l_hip_roll: -0.0679,
    l_hip_pitch: 0.18, l_knee: 0.677, l_ankle_pitch: 0.456, l_ankle_roll: 0.0479, r_hip_yaw: 0.0077, r_hip_roll: 0.0061, r_hip_pitch: 0.3195, r_knee: 0.7562, r_ankle_pitch: 0.3957, r_ankle_roll: -0.0261}
- beat: 4.5
  pose: {head_pan: -0.0181, head_tilt: -0.1866, l_shoulder_pitch: -0.0695, l_shoulder_roll: 0.1333, l_elbow: 0.2998, r_shoulder_pitch: 0.0219, r_shoulder_roll: -0.1696, r_elbow: 0.4016, l_hip_yaw: 0.0486,
    l_hip_roll: -0.0573, l_hip_pitch: 0.1741, l_knee: 0.6795, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0439, r_hip_yaw: 0.0456, r_hip_roll: 0.0164, r_hip_pitch: 0.3245, r_knee: 0.7528, r_ankle_pitch: 0.3875,
    r_ankle_roll: -0.0299}
- beat: 4.625
  pose: {head_pan: -0.0174, head_tilt: -0.1873, l_shoulder_pitch: -0.0713, l_shoulder_roll: 0.1359, l_elbow: 0.3021, r_shoulder_pitch: 0.0068, r_shoulder_roll: -0.1712, r_elbow: 0.4019, l_hip_yaw: 0.0794,
    l_hip_roll: -0.0489, l_hip_pitch: 0.1708, l_knee: 0.681, l_ankle_pitch: 0.4708, l_ankle_roll: 0.0407, r_hip_yaw: 0.0765, r_hip_roll: 0.0242, r_hip_pitch: 0.33, r_knee: 0.7495, r_ankle_pitch: 0.3801,
    r_ankle_roll: -0.0325}
- beat: 4.75
  pose: {head_pan: -0.0173, head_tilt: -0.1863, l_shoulder_pitch: -0.0674, l_shoulder_roll: 0.1421, l_elbow: 0.3107, r_shoulder_pitch: -0.0071, r_shoulder_roll: -0.1788, r_elbow: 0.3979, l_hip_yaw: 0.0965,
    l_hip_roll: -0.0432, l_hip_pitch: 0.1717, l_knee: 0.6824, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0385, r_hip_yaw: 0.0939, r_hip_roll: 0.0295, r_hip_pitch: 0.3347, r_knee: 0.7458, r_ankle_pitch: 0.3743,
    r_ankle_roll: -0.0341}
- beat: 4.875
  pose: {head_pan: -0.0176, head_tilt: -0.1855, l_shoulder_pitch: -0.0647, l_shoulder_roll: 0.1464, l_elbow: 0.3195, r_shoulder_pitch: -0.0145, r_shoulder_roll: -0.1827, r_elbow: 0.3877, l_hip_yaw: 0.1043,
    l_hip_roll: -0.0398, l_hip_pitch: 0.1728, l_knee: 0.6834, l_ankle_pitch: 0.4753, l_ankle_roll: 0.0373, r_hip_yaw: 0.1017, r_hip_roll: 0.0326, r_hip_pitch: 0.3369, r_knee: 0.7433, r_ankle_pitch: 0.3711,
    r_ankle_roll: -0.0351}
- beat: 5
  pose: {head_pan: -0.0178, head_tilt: -0.185, l_shoulder_pitch: -0.0634, l_shoulder_roll: 0.1489, l_elbow: 0.3256, r_shoulder_pitch: -0.0187, r_shoulder_roll: -0.1844, r_elbow: 0.3787, l_hip_yaw: 0.108,
    l_hip_roll: -0.0378, l_hip_pitch: 0.1734, l_knee: 0.6841, l_ankle_pitch: 0.4761, l_ankle_roll: 0.0366, r_hip_yaw: 0.1055, r_hip_roll: 0.0344, r_hip_pitch: 0.3378, r_knee: 0.7419, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0357}
- beat: 5.125
  pose: {head_pan: -0.0181, head_tilt: -0.1845, l_shoulder_pitch: -0.0626, l_shoulder_roll: 0.1512, l_elbow: 0.3324, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.1859, r_elbow: 0.3672, l_hip_yaw: 0.1108,
    l_hip_roll: -0.0363, l_hip_pitch: 0.1738, l_knee: 0.6847, l_ankle_pitch: 0.4768, l_ankle_roll: 0.036, r_hip_yaw: 0.1084, r_hip_roll: 0.0359, r_hip_pitch: 0.3384, r_knee: 0.7408, r_ankle_pitch: 0.3683,
    r_ankle_roll: -0.0362}
- beat: 5.25
  pose: {head_pan: -0.0186, head_tilt: -0.1839, l_shoulder_pitch: -0.061, l_shoulder_roll: 0.1544, l_elbow: 0.3436, r_shoulder_pitch: -0.0301, r_shoulder_roll: -0.1884, r_elbow: 0.3464, l_hip_yaw: 0.1149,
    l_hip_roll: -0.0341, l_hip_pitch: 0.1741, l_knee: 0.6854, l_ankle_pitch: 0.4779, l_ankle_roll: 0.0352, r_hip_yaw: 0.1124, r_hip_roll: 0.0378, r_hip_pitch: 0.3392, r_knee: 0.7394, r_ankle_pitch: 0.3668,
    r_ankle_roll: -0.0368}
- beat: 5.375
  pose: {head_pan: -0.0185, head_tilt: -0.183, l_shoulder_pitch: -0.0565, l_shoulder_roll: 0.1575, l_elbow: 0.3555, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1923, r_elbow: 0.3158, l_hip_yaw: 0.1198,
    l_hip_roll: -0.0325, l_hip_pitch: 0.1741, l_knee: 0.6857, l_ankle_pitch: 0.4789, l_ankle_roll: 0.0345, r_hip_yaw: 0.1175, r_hip_roll: 0.0392, r_hip_pitch: 0.3403, r_knee: 0.7384, r_ankle_pitch: 0.3654,
    r_ankle_roll: -0.0373}
- beat: 5.5
  pose: {head_pan: -0.0164, head_tilt: -0.1813, l_shoulder_pitch: -0.0421, l_shoulder_roll: 0.1596, l_elbow: 0.3508, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.1921, r_elbow: 0.3047, l_hip_yaw: 0.1242,
    l_hip_roll: -0.0327, l_hip_pitch: 0.1739, l_knee: 0.6851, l_ankle_pitch: 0.479, l_ankle_roll: 0.0344, r_hip_yaw: 0.1219, r_hip_roll: 0.0389, r_hip_pitch: 0.3421, r_knee: 0.7387, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0372}
- beat: 5.625
  pose: {head_pan: -0.0151, head_tilt: -0.1783, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.1628, l_elbow: 0.3414, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.1878, r_elbow: 0.3131, l_hip_yaw: 0.1247,
    l_hip_roll: -0.0319, l_hip_pitch: 0.1745, l_knee: 0.6854, l_ankle_pitch: 0.4791, l_ankle_roll: 0.034, r_hip_yaw: 0.1225, r_hip_roll: 0.0397, r_hip_pitch: 0.3425, r_knee: 0.7381, r_ankle_pitch: 0.3638,
    r_ankle_roll: -0.0376}
- beat: 5.75
  pose: {head_pan: -0.0148, head_tilt: -0.1768, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.1637, l_elbow: 0.3358, r_shoulder_pitch: -0.066, r_shoulder_roll: -0.185, r_elbow: 0.3137, l_hip_yaw: 0.1244,
    l_hip_roll: -0.03, l_hip_pitch: 0.1749, l_knee: 0.6866, l_ankle_pitch: 0.4798, l_ankle_roll: 0.0333, r_hip_yaw: 0.1221, r_hip_roll: 0.0416, r_hip_pitch: 0.3416, r_knee: 0.7368, r_ankle_pitch: 0.3633,
    r_ankle_roll: -0.0383}
- beat: 5.875
  pose: {head_pan: -0.0145, head_tilt: -0.1767, l_shoulder_pitch: -0.0176, l_shoulder_roll: 0.1632, l_elbow: 0.3315, r_shoulder_pitch: -0.0664, r_shoulder_roll: -0.1838, r_elbow: 0.3131, l_hip_yaw: 0.1246,
    l_hip_roll: -0.0287, l_hip_pitch: 0.1748, l_knee: 0.6874, l_ankle_pitch: 0.4804, l_ankle_roll: 0.0329, r_hip_yaw: 0.1223, r_hip_roll: 0.0429, r_hip_pitch: 0.3408, r_knee: 0.7361, r_ankle_pitch: 0.363,
    r_ankle_roll: -0.0387}
- beat: 6
  pose: {head_pan: -0.0143, head_tilt: -0.1768, l_shoulder_pitch: -0.0168, l_shoulder_roll: 0.1626, l_elbow: 0.3287, r_shoulder_pitch: -0.066, r_shoulder_roll: -0.1832, r_elbow: 0.3131, l_hip_yaw: 0.1247,
    l_hip_roll: -0.028, l_hip_pitch: 0.1747, l_knee: 0.6879, l_ankle_pitch: 0.4807, l_ankle_roll: 0.0326, r_hip_yaw: 0.1224, r_hip_roll: 0.0435, r_hip_pitch: 0.3403, r_knee: 0.7357, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0389}
- beat: 6.125
  pose: {head_pan: -0.0141, head_tilt: -0.1769, l_shoulder_pitch: -0.0163, l_shoulder_roll: 0.1618, l_elbow: 0.3259, r_shoulder_pitch: -0.0652, r_shoulder_roll: -0.1829, r_elbow: 0.3135, l_hip_yaw: 0.1246,
    l_hip_roll: -0.0274, l_hip_pitch: 0.1746, l_knee: 0.6884, l_ankle_pitch: 0.481, l_ankle_roll: 0.0325, r_hip_yaw: 0.1223, r_hip_roll: 0.0442, r_hip_pitch: 0.3398, r_knee: 0.7353, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0391}
- beat: 6.25
  pose: {head_pan: -0.0139, head_tilt: -0.177, l_shoulder_pitch: -0.0155, l_shoulder_roll: 0.1603, l_elbow: 0.3213, r_shoulder_pitch: -0.0634, r_shoulder_roll: -0.1827, r_elbow: 0.3139, l_hip_yaw: 0.1239,
    l_hip_roll: -0.0263, l_hip_pitch: 0.1747, l_knee: 0.6892, l_ankle_pitch: 0.4815, l_ankle_roll: 0.0322, r_hip_yaw: 0.1216, r_hip_roll: 0.0453, r_hip_pitch: 0.3388, r_knee: 0.7346, r_ankle_pitch: 0.3627,
    r_ankle_roll: -0.0395}
- beat: 6.375
  pose: {head_pan: -0.0143, head_tilt: -0.1765, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1584, l_elbow: 0.3151, r_shoulder_pitch: -0.0605, r_shoulder_roll: -0.1833, r_elbow: 0.3144, l_hip_yaw: 0.1219,
    l_hip_roll: -0.0241, l_hip_pitch: 0.1753, l_knee: 0.691, l_ankle_pitch: 0.4822, l_ankle_roll: 0.0316, r_hip_yaw: 0.1195, r_hip_roll: 0.0475, r_hip_pitch: 0.3371, r_knee: 0.7329, r_ankle_pitch: 0.3624,
    r_ankle_roll: -0.0401}
- beat: 6.5
  pose: {head_pan: -0.0157, head_tilt: -0.1741, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.1589, l_elbow: 0.3135, r_shoulder_pitch: -0.0612, r_shoulder_roll: -0.1841, r_elbow: 0.326, l_hip_yaw: 0.1189,
    l_hip_roll: -0.0215, l_hip_pitch: 0.1767, l_knee: 0.6931, l_ankle_pitch: 0.4828, l_ankle_roll: 0.0308, r_hip_yaw: 0.1164, r_hip_roll: 0.0503, r_hip_pitch: 0.3353, r_knee: 0.7307, r_ankle_pitch: 0.3618,
    r_ankle_roll: -0.041}
- beat: 6.625
  pose: {head_pan: -0.0166, head_tilt: -0.1705, l_shoulder_pitch: -0.0145, l_shoulder_roll: 0.1592, l_elbow: 0.3138, r_shoulder_pitch: -0.0614, r_shoulder_roll: -0.1834, r_elbow: 0.3408, l_hip_yaw: 0.1146,
    l_hip_roll: -0.0204, l_hip_pitch: 0.1778, l_knee: 0.6943, l_ankle_pitch: 0.4827, l_ankle_roll: 0.0306, r_hip_yaw: 0.1122, r_hip_roll: 0.0515, r_hip_pitch: 0.3337, r_knee: 0.7295, r_ankle_pitch: 0.362,
    r_ankle_roll: -0.0414}
- beat: 6.75
  pose: {head_pan: -0.0173, head_tilt: -0.1689, l_shoulder_pitch: -0.0144, l_shoulder_roll: 0.157, l_elbow: 0.3119, r_shoulder_pitch: -0.059, r_shoulder_roll: -0.1828, r_elbow: 0.3443, l_hip_yaw: 0.1101,
    l_hip_roll: -0.0194, l_hip_pitch: 0.1777, l_knee: 0.6957, l_ankle_pitch: 0.4831, l_ankle_roll: 0.0304, r_hip_yaw: 0.1076, r_hip_roll: 0.0527, r_hip_pitch: 0.331, r_knee: 0.7288, r_ankle_pitch: 0.3629,
    r_ankle_roll: -0.0418}
- beat: 6.875
  pose: {head_pan: -0.0179, head_tilt: -0.1688, l_shoulder_pitch: -0.0167, l_shoulder_roll: 0.1553, l_elbow: 0.3145, r_shoulder_pitch: -0.0573, r_shoulder_roll: -0.1828, r_elbow: 0.345, l_hip_yaw: 0.1069,
    l_hip_roll: -0.0181, l_hip_pitch: 0.1773, l_knee: 0.6971, l_ankle_pitch: 0.4837, l_ankle_roll: 0.0301, r_hip_yaw: 0.1043, r_hip_roll: 0.0541, r_hip_pitch: 0.3285, r_knee: 0.7282, r_ankle_pitch: 0.3636,
    r_ankle_roll: -0.0422}
- beat: 7
  pose: {head_pan: -0.0184, head_tilt: -0.1689, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.1545, l_elbow: 0.3182, r_shoulder_pitch: -0.0565, r_shoulder_roll: -0.1831, r_elbow: 0.3456, l_hip_yaw: 0.1049,
    l_hip_roll: -0.0172, l_hip_pitch: 0.1771, l_knee: 0.698, l_ankle_pitch: 0.4842, l_ankle_roll: 0.0299, r_hip_yaw: 0.1022, r_hip_roll: 0.0551, r_hip_pitch: 0.3268, r_knee: 0.7277, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.0425}
- beat: 7.125
  pose: {head_pan: -0.0187, head_tilt: -0.1691, l_shoulder_pitch: -0.0233, l_shoulder_roll: 0.1543, l_elbow: 0.3237, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.1835, r_elbow: 0.3464, l_hip_yaw: 0.1031,
    l_hip_roll: -0.0163, l_hip_pitch: 0.1769, l_knee: 0.6989, l_ankle_pitch: 0.4847, l_ankle_roll: 0.0296, r_hip_yaw: 0.1004, r_hip_roll: 0.056, r_hip_pitch: 0.3253, r_knee: 0.7272, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0428}
- beat: 7.25
  pose: {head_pan: -0.0191, head_tilt: -0.1696, l_shoulder_pitch: -0.0298, l_shoulder_roll: 0.1544, l_elbow: 0.3322, r_shoulder_pitch: -0.053, r_shoulder_roll: -0.1841, r_elbow: 0.3477, l_hip_yaw: 0.1006,
    l_hip_roll: -0.0149, l_hip_pitch: 0.1766, l_knee: 0.7002, l_ankle_pitch: 0.4854, l_ankle_roll: 0.0292, r_hip_yaw: 0.0978, r_hip_roll: 0.0576, r_hip_pitch: 0.3231, r_knee: 0.7264, r_ankle_pitch: 0.365,
    r_ankle_roll: -0.0433}
- beat: 7.375
  pose: {head_pan: -0.0187, head_tilt: -0.1711, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1555, l_elbow: 0.3359, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1838, r_elbow: 0.3478, l_hip_yaw: 0.099,
    l_hip_roll: -0.0132, l_hip_pitch: 0.176, l_knee: 0.7016, l_ankle_pitch: 0.4863, l_ankle_roll: 0.0287, r_hip_yaw: 0.0961, r_hip_roll: 0.0593, r_hip_pitch: 0.321, r_knee: 0.7256, r_ankle_pitch: 0.3653,
    r_ankle_roll: -0.0439}
- beat: 7.5
  pose: {head_pan: -0.0178, head_tilt: -0.174, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.1565, l_elbow: 0.3252, r_shoulder_pitch: -0.0366, r_shoulder_roll: -0.1793, r_elbow: 0.3391, l_hip_yaw: 0.097,
    l_hip_roll: -0.0122, l_hip_pitch: 0.1756, l_knee: 0.7026, l_ankle_pitch: 0.4868, l_ankle_roll: 0.0283, r_hip_yaw: 0.0941, r_hip_roll: 0.0604, r_hip_pitch: 0.3192, r_knee: 0.7252, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0443}
- beat: 7.625
  pose: {head_pan: -0.0193, head_tilt: -0.1742, l_shoulder_pitch: -0.0426, l_shoulder_roll: 0.1573, l_elbow: 0.3233, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1749, r_elbow: 0.3264, l_hip_yaw: 0.0856,
    l_hip_roll: -0.0116, l_hip_pitch: 0.1776, l_knee: 0.7044, l_ankle_pitch: 0.486, l_ankle_roll: 0.0282, r_hip_yaw: 0.0827, r_hip_roll: 0.0613, r_hip_pitch: 0.3155, r_knee: 0.7238, r_ankle_pitch: 0.3674,
    r_ankle_roll: -0.0447}
- beat: 7.75
  pose: {head_pan: -0.0215, head_tilt: -0.1726, l_shoulder_pitch: -0.0461, l_shoulder_roll: 0.1581, l_elbow: 0.3199, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1749, r_elbow: 0.3284, l_hip_yaw: 0.073,
    l_hip_roll: -0.0118, l_hip_pitch: 0.1798, l_knee: 0.7058, l_ankle_pitch: 0.4848, l_ankle_roll: 0.0285, r_hip_yaw: 0.0699, r_hip_roll: 0.0615, r_hip_pitch: 0.3119, r_knee: 0.7227, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0448}
- beat: 7.875
  pose: {head_pan: -0.0227, head_tilt: -0.1713, l_shoulder_pitch: -0.0485, l_shoulder_roll: 0.1585, l_elbow: 0.3142, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.1762, r_elbow: 0.3359, l_hip_yaw: 0.0661,
    l_hip_roll: -0.0122, l_hip_pitch: 0.181, l_knee: 0.7064, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0288, r_hip_yaw: 0.0631, r_hip_roll: 0.0612, r_hip_pitch: 0.3102, r_knee: 0.7223, r_ankle_pitch: 0.3707,
    r_ankle_roll: -0.0447}
- beat: 8
  pose: {head_pan: -0.0233, head_tilt: -0.1705, l_shoulder_pitch: -0.0502, l_shoulder_roll: 0.1588, l_elbow: 0.3102, r_shoulder_pitch: -0.0365, r_shoulder_roll: -0.1773, r_elbow: 0.3416, l_hip_yaw: 0.0628,
    l_hip_roll: -0.0125, l_hip_pitch: 0.1816, l_knee: 0.7065, l_ankle_pitch: 0.4837, l_ankle_roll: 0.0289, r_hip_yaw: 0.0597, r_hip_roll: 0.061, r_hip_pitch: 0.3095, r_knee: 0.7221, r_ankle_pitch: 0.3713,
    r_ankle_roll: -0.0446}
- beat: 8.125
  pose: {head_pan: -0.0236, head_tilt: -0.1696, l_shoulder_pitch: -0.0524, l_shoulder_roll: 0.159, l_elbow: 0.3064, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1784, r_elbow: 0.3475, l_hip_yaw: 0.0602,
    l_hip_roll: -0.0129, l_hip_pitch: 0.1823, l_knee: 0.7065, l_ankle_pitch: 0.4832, l_ankle_roll: 0.0291, r_hip_yaw: 0.0571, r_hip_roll: 0.0606, r_hip_pitch: 0.3091, r_knee: 0.722, r_ankle_pitch: 0.3718,
    r_ankle_roll: -0.0445}
- beat: 8.25
  pose: {head_pan: -0.0239, head_tilt: -0.1679, l_shoulder_pitch: -0.0565, l_shoulder_roll: 0.1595, l_elbow: 0.3006, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1802, r_elbow: 0.357, l_hip_yaw: 0.0563,
    l_hip_roll: -0.0137, l_hip_pitch: 0.1833, l_knee: 0.7063, l_ankle_pitch: 0.4824, l_ankle_roll: 0.0294, r_hip_yaw: 0.0533, r_hip_roll: 0.0599, r_hip_pitch: 0.3088, r_knee: 0.7219, r_ankle_pitch: 0.3724,
    r_ankle_roll: -0.0442}
- beat: 8.375
  pose: {head_pan: -0.0241, head_tilt: -0.1653, l_shoulder_pitch: -0.0628, l_shoulder_roll: 0.16, l_elbow: 0.2921, r_shoulder_pitch: -0.0416, r_shoulder_roll: -0.1814, r_elbow: 0.3699, l_hip_yaw: 0.051,
    l_hip_roll: -0.015, l_hip_pitch: 0.185, l_knee: 0.7059, l_ankle_pitch: 0.4811, l_ankle_roll: 0.03, r_hip_yaw: 0.048, r_hip_roll: 0.0587, r_hip_pitch: 0.3088, r_knee: 0.7219, r_ankle_pitch: 0.3733, r_ankle_roll: -0.0438}
- beat: 8.5
  pose: {head_pan: -0.0243, head_tilt: -0.1647, l_shoulder_pitch: -0.0671, l_shoulder_roll: 0.1595, l_elbow: 0.2783, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.177, r_elbow: 0.3776, l_hip_yaw: 0.0451,
    l_hip_roll: -0.0159, l_hip_pitch: 0.186, l_knee: 0.7058, l_ankle_pitch: 0.4802, l_ankle_roll: 0.0302, r_hip_yaw: 0.0422, r_hip_roll: 0.0579, r_hip_pitch: 0.3077, r_knee: 0.7219, r_ankle_pitch: 0.3745,
    r_ankle_roll: -0.0437}
- beat: 8.625
  pose: {head_pan: -0.0246, head_tilt: -0.1688, l_shoulder_pitch: -0.0679, l_shoulder_roll: 0.1599, l_elbow: 0.2676, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1675, r_elbow: 0.3678, l_hip_yaw: 0.0414,
    l_hip_roll: -0.0162, l_hip_pitch: 0.185, l_knee: 0.7061, l_ankle_pitch: 0.4803, l_ankle_roll: 0.0302, r_hip_yaw: 0.0384, r_hip_roll: 0.0577, r_hip_pitch: 0.3055, r_knee: 0.7225, r_ankle_pitch: 0.3761,
    r_ankle_roll: -0.0438}
- beat: 8.75
  pose: {head_pan: -0.0247, head_tilt: -0.1715, l_shoulder_pitch: -0.0659, l_shoulder_roll: 0.1613, l_elbow: 0.2627, r_shoulder_pitch: -0.0357, r_shoulder_roll: -0.1611, r_elbow: 0.3568, l_hip_yaw: 0.0382,
    l_hip_roll: -0.0174, l_hip_pitch: 0.1845, l_knee: 0.7057, l_ankle_pitch: 0.4797, l_ankle_roll: 0.0304, r_hip_yaw: 0.0352, r_hip_roll: 0.0566, r_hip_pitch: 0.3045, r_knee: 0.7234, r_ankle_pitch: 0.3774,
    r_ankle_roll: -0.0436}
- beat: 8.875
  pose: {head_pan: -0.025, head_tilt: -0.1713, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.1622, l_elbow: 0.261, r_shoulder_pitch: -0.0351, r_shoulder_roll: -0.1593, r_elbow: 0.3535, l_hip_yaw: 0.0351,
    l_hip_roll: -0.0186, l_hip_pitch: 0.1852, l_knee: 0.7051, l_ankle_pitch: 0.4787, l_ankle_roll: 0.0308, r_hip_yaw: 0.0321, r_hip_roll: 0.0554, r_hip_pitch: 0.3046, r_knee: 0.7239, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.0433}
- beat: 9
  pose: {head_pan: -0.0252, head_tilt: -0.1705, l_shoulder_pitch: -0.0606, l_shoulder_roll: 0.1626, l_elbow: 0.2604, r_shoulder_pitch: -0.0358, r_shoulder_roll: -0.1591, r_elbow: 0.3531, l_hip_yaw: 0.0329,
    l_hip_roll: -0.0195, l_hip_pitch: 0.1861, l_knee: 0.7047, l_ankle_pitch: 0.4778, l_ankle_roll: 0.0311, r_hip_yaw: 0.0298, r_hip_roll: 0.0545, r_hip_pitch: 0.3049, r_knee: 0.724, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.043}
- beat: 9.125
  pose: {head_pan: -0.0254, head_tilt: -0.1694, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.1629, l_elbow: 0.2607, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.16, r_elbow: 0.3541, l_hip_yaw: 0.0306,
    l_hip_roll: -0.0207, l_hip_pitch: 0.1871, l_knee: 0.7041, l_ankle_pitch: 0.4768, l_ankle_roll: 0.0315, r_hip_yaw: 0.0276, r_hip_roll: 0.0534, r_hip_pitch: 0.3055, r_knee: 0.7243, r_ankle_pitch: 0.3785,
    r_ankle_roll: -0.0426}
- beat: 9.25
  pose: {head_pan: -0.0255, head_tilt: -0.1676, l_shoulder_pitch: -0.0551, l_shoulder_roll: 0.1633, l_elbow: 0.2626, r_shoulder_pitch: -0.0405, r_shoulder_roll: -0.1629, r_elbow: 0.3567, l_hip_yaw: 0.0273,
    l_hip_roll: -0.0228, l_hip_pitch: 0.1883, l_knee: 0.703, l_ankle_pitch: 0.4752, l_ankle_roll: 0.0323, r_hip_yaw: 0.0243, r_hip_roll: 0.0513, r_hip_pitch: 0.3064, r_knee: 0.725, r_ankle_pitch: 0.3791,
    r_ankle_roll: -0.0419}
- beat: 9.375
  pose: {head_pan: -0.0246, head_tilt: -0.1669, l_shoulder_pitch: -0.0537, l_shoulder_roll: 0.1631, l_elbow: 0.2698, r_shoulder_pitch: -0.0444, r_shoulder_roll: -0.17, r_elbow: 0.3616, l_hip_yaw: 0.0254,
    l_hip_roll: -0.0266, l_hip_pitch: 0.1879, l_knee: 0.7007, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0337, r_hip_yaw: 0.0225, r_hip_roll: 0.0475, r_hip_pitch: 0.3075, r_knee: 0.7274, r_ankle_pitch: 0.3805,
    r_ankle_roll: -0.0405}
- beat: 9.5
  pose: {head_pan: -0.0218, head_tilt: -0.17, l_shoulder_pitch: -0.054, l_shoulder_roll: 0.1611, l_elbow: 0.2824, r_shoulder_pitch: -0.0446, r_shoulder_roll: -0.1789, r_elbow: 0.3643, l_hip_yaw: 0.0286,
    l_hip_roll: -0.0315, l_hip_pitch: 0.1839, l_knee: 0.6975, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0355, r_hip_yaw: 0.0256, r_hip_roll: 0.0426, r_hip_pitch: 0.3084, r_knee: 0.7318, r_ankle_pitch: 0.3827,
    r_ankle_roll: -0.0387}
- beat: 9.625
  pose: {head_pan: -0.0192, head_tilt: -0.1721, l_shoulder_pitch: -0.0466, l_shoulder_roll: 0.1584, l_elbow: 0.291, r_shoulder_pitch: -0.042, r_shoulder_roll: -0.1831, r_elbow: 0.3592, l_hip_yaw: 0.031,
    l_hip_roll: -0.0356, l_hip_pitch: 0.1822, l_knee: 0.6948, l_ankle_pitch: 0.4716, l_ankle_roll: 0.0369, r_hip_yaw: 0.028, r_hip_roll: 0.0385, r_hip_pitch: 0.3103, r_knee: 0.7351, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0372}
- beat: 9.75
  pose: {head_pan: -0.0175, head_tilt: -0.1716, l_shoulder_pitch: -0.0377, l_shoulder_roll: 0.1568, l_elbow: 0.2993, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1837, r_elbow: 0.3525, l_hip_yaw: 0.0314,
    l_hip_roll: -0.0387, l_hip_pitch: 0.1829, l_knee: 0.6927, l_ankle_pitch: 0.4697, l_ankle_roll: 0.038, r_hip_yaw: 0.0284, r_hip_roll: 0.0354, r_hip_pitch: 0.313, r_knee: 0.7368, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0362}
- beat: 9.875
  pose: {head_pan: -0.0166, head_tilt: -0.1706, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.156, l_elbow: 0.3068, r_shoulder_pitch: -0.0383, r_shoulder_roll: -0.1835, r_elbow: 0.3478, l_hip_yaw: 0.0315,
    l_hip_roll: -0.0406, l_hip_pitch: 0.1835, l_knee: 0.6913, l_ankle_pitch: 0.4685, l_ankle_roll: 0.0386, r_hip_yaw: 0.0286, r_hip_roll: 0.0335, r_hip_pitch: 0.3148, r_knee: 0.7377, r_ankle_pitch: 0.3836,
    r_ankle_roll: -0.0356}
- beat: 10
  pose: {head_pan: -0.0161, head_tilt: -0.1699, l_shoulder_pitch: -0.031, l_shoulder_roll: 0.1555, l_elbow: 0.3117, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.1832, r_elbow: 0.3446, l_hip_yaw: 0.0317,
    l_hip_roll: -0.0416, l_hip_pitch: 0.1839, l_knee: 0.6906, l_ankle_pitch: 0.4678, l_ankle_roll: 0.0389, r_hip_yaw: 0.0288, r_hip_roll: 0.0324, r_hip_pitch: 0.3159, r_knee: 0.7383, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0352}
- beat: 10.125
  pose: {head_pan: -0.0157, head_tilt: -0.1693, l_shoulder_pitch: -0.0298, l_shoulder_roll: 0.1549, l_elbow: 0.3164, r_shoulder_pitch: -0.0353, r_shoulder_roll: -0.1826, r_elbow: 0.3403, l_hip_yaw: 0.0319,
    l_hip_roll: -0.0427, l_hip_pitch: 0.184, l_knee: 0.6898, l_ankle_pitch: 0.4672, l_ankle_roll: 0.0393, r_hip_yaw: 0.029, r_hip_roll: 0.0314, r_hip_pitch: 0.3167, r_knee: 0.739, r_ankle_pitch: 0.3836,
    r_ankle_roll: -0.0349}
- beat: 10.25
  pose: {head_pan: -0.015, head_tilt: -0.1684, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1536, l_elbow: 0.323, r_shoulder_pitch: -0.0309, r_shoulder_roll: -0.1817, r_elbow: 0.3317, l_hip_yaw: 0.0323,
    l_hip_roll: -0.0444, l_hip_pitch: 0.184, l_knee: 0.6887, l_ankle_pitch: 0.4663, l_ankle_roll: 0.0398, r_hip_yaw: 0.0295, r_hip_roll: 0.0297, r_hip_pitch: 0.318, r_knee: 0.7401, r_ankle_pitch: 0.3838,
    r_ankle_roll: -0.0343}
- beat: 10.375
  pose: {head_pan: -0.0142, head_tilt: -0.167, l_shoulder_pitch: -0.0263, l_shoulder_roll: 0.151, l_elbow: 0.3282, r_shoulder_pitch: -0.0202, r_shoulder_roll: -0.1811, r_elbow: 0.3161, l_hip_yaw: 0.0326,
    l_hip_roll: -0.047, l_hip_pitch: 0.1839, l_knee: 0.687, l_ankle_pitch: 0.465, l_ankle_roll: 0.0407, r_hip_yaw: 0.0297, r_hip_roll: 0.0271, r_hip_pitch: 0.3196, r_knee: 0.7418, r_ankle_pitch: 0.3842,
    r_ankle_roll: -0.0334}
- beat: 10.5
  pose: {head_pan: -0.0137, head_tilt: -0.1646, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.1475, l_elbow: 0.3233, r_shoulder_pitch: -0.007, r_shoulder_roll: -0.1837, r_elbow: 0.305, l_hip_yaw: 0.0305,
    l_hip_roll: -0.0507, l_hip_pitch: 0.1843, l_knee: 0.6849, l_ankle_pitch: 0.4629, l_ankle_roll: 0.0421, r_hip_yaw: 0.0277, r_hip_roll: 0.0233, r_hip_pitch: 0.3213, r_knee: 0.744, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0321}
- beat: 10.625
  pose: {head_pan: -0.0129, head_tilt: -0.1632, l_shoulder_pitch: -0.017, l_shoulder_roll: 0.1454, l_elbow: 0.3147, r_shoulder_pitch: -0.0032, r_shoulder_roll: -0.1861, r_elbow: 0.3045, l_hip_yaw: 0.0262,
    l_hip_roll: -0.0551, l_hip_pitch: 0.1832, l_knee: 0.6828, l_ankle_pitch: 0.4612, l_ankle_roll: 0.0436, r_hip_yaw: 0.0233, r_hip_roll: 0.019, r_hip_pitch: 0.3211, r_knee: 0.747, r_ankle_pitch: 0.3875,
    r_ankle_roll: -0.0305}
- beat: 10.75
  pose: {head_pan: -0.0121, head_tilt: -0.1632, l_shoulder_pitch: -0.0164, l_shoulder_roll: 0.1452, l_elbow: 0.3107, r_shoulder_pitch: -0.0034, r_shoulder_roll: -0.1862, r_elbow: 0.3026, l_hip_yaw: 0.0218,
    l_hip_roll: -0.0583, l_hip_pitch: 0.1813, l_knee: 0.6816, l_ankle_pitch: 0.4604, l_ankle_roll: 0.0447, r_hip_yaw: 0.0188, r_hip_roll: 0.0159, r_hip_pitch: 0.3194, r_knee: 0.7497, r_ankle_pitch: 0.3904,
    r_ankle_roll: -0.0295}
- beat: 10.875
  pose: {head_pan: -0.0118, head_tilt: -0.1634, l_shoulder_pitch: -0.0163, l_shoulder_roll: 0.1454, l_elbow: 0.3087, r_shoulder_pitch: -0.0034, r_shoulder_roll: -0.1861, r_elbow: 0.3005, l_hip_yaw: 0.0188,
    l_hip_roll: -0.0599, l_hip_pitch: 0.1802, l_knee: 0.681, l_ankle_pitch: 0.46, l_ankle_roll: 0.0452, r_hip_yaw: 0.0157, r_hip_roll: 0.0142, r_hip_pitch: 0.3182, r_knee: 0.751, r_ankle_pitch: 0.3921,
    r_ankle_roll: -0.029}
- beat: 11
  pose: {head_pan: -0.0118, head_tilt: -0.1636, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1456, l_elbow: 0.3073, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.1862, r_elbow: 0.2993, l_hip_yaw: 0.017,
    l_hip_roll: -0.0608, l_hip_pitch: 0.1797, l_knee: 0.6807, l_ankle_pitch: 0.4598, l_ankle_roll: 0.0455, r_hip_yaw: 0.0139, r_hip_roll: 0.0134, r_hip_pitch: 0.3175, r_knee: 0.7517, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0287}
- beat: 11.125
  pose: {head_pan: -0.0117, head_tilt: -0.1638, l_shoulder_pitch: -0.0158, l_shoulder_roll: 0.1456, l_elbow: 0.3055, r_shoulder_pitch: -0.0038, r_shoulder_roll: -0.1865, r_elbow: 0.299, l_hip_yaw: 0.0154,
    l_hip_roll: -0.0616, l_hip_pitch: 0.1793, l_knee: 0.6805, l_ankle_pitch: 0.4595, l_ankle_roll: 0.0458, r_hip_yaw: 0.0123, r_hip_roll: 0.0126, r_hip_pitch: 0.317, r_knee: 0.7523, r_ankle_pitch: 0.3938,
    r_ankle_roll: -0.0284}
- beat: 11.25
  pose: {head_pan: -0.0116, head_tilt: -0.1641, l_shoulder_pitch: -0.0154, l_shoulder_roll: 0.1454, l_elbow: 0.3021, r_shoulder_pitch: -0.0047, r_shoulder_roll: -0.1872, r_elbow: 0.2993, l_hip_yaw: 0.0132,
    l_hip_roll: -0.0629, l_hip_pitch: 0.1787, l_knee: 0.68, l_ankle_pitch: 0.4591, l_ankle_roll: 0.0463, r_hip_yaw: 0.0101, r_hip_roll: 0.0112, r_hip_pitch: 0.3163, r_knee: 0.7533, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0279}
- beat: 11.375
  pose: {head_pan: -0.0115, head_tilt: -0.1648, l_shoulder_pitch: -0.0156, l_shoulder_roll: 0.1448, l_elbow: 0.2968, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.1889, r_elbow: 0.3013, l_hip_yaw: 0.0108,
    l_hip_roll: -0.0648, l_hip_pitch: 0.1776, l_knee: 0.6792, l_ankle_pitch: 0.4587, l_ankle_roll: 0.0469, r_hip_yaw: 0.0077, r_hip_roll: 0.0093, r_hip_pitch: 0.3154, r_knee: 0.7548, r_ankle_pitch: 0.3966,
    r_ankle_roll: -0.0273}
- beat: 11.5
  pose: {head_pan: -0.0115, head_tilt: -0.1656, l_shoulder_pitch: -0.0199, l_shoulder_roll: 0.1444, l_elbow: 0.2937, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.1916, r_elbow: 0.303, l_hip_yaw: 0.0094,
    l_hip_roll: -0.0666, l_hip_pitch: 0.1764, l_knee: 0.6784, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0476, r_hip_yaw: 0.0061, r_hip_roll: 0.0076, r_hip_pitch: 0.3147, r_knee: 0.7563, r_ankle_pitch: 0.3981,
    r_ankle_roll: -0.0266}
- beat: 11.625
  pose: {head_pan: -0.0115, head_tilt: -0.1659, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.1442, l_elbow: 0.2923, r_shoulder_pitch: -0.0062, r_shoulder_roll: -0.1935, r_elbow: 0.3041, l_hip_yaw: 0.0085,
    l_hip_roll: -0.0678, l_hip_pitch: 0.1755, l_knee: 0.6778, l_ankle_pitch: 0.4583, l_ankle_roll: 0.048, r_hip_yaw: 0.0053, r_hip_roll: 0.0063, r_hip_pitch: 0.3144, r_knee: 0.7574, r_ankle_pitch: 0.3992,
    r_ankle_roll: -0.0262}
- beat: 11.75
  pose: {head_pan: -0.0114, head_tilt: -0.1663, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.1441, l_elbow: 0.2911, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.194, r_elbow: 0.3053, l_hip_yaw: 0.0082,
    l_hip_roll: -0.0688, l_hip_pitch: 0.175, l_knee: 0.6773, l_ankle_pitch: 0.4581, l_ankle_roll: 0.0484, r_hip_yaw: 0.005, r_hip_roll: 0.0053, r_hip_pitch: 0.3144, r_knee: 0.7582, r_ankle_pitch: 0.3998,
    r_ankle_roll: -0.0258}
- beat: 11.875
  pose: {head_pan: -0.0113, head_tilt: -0.1667, l_shoulder_pitch: -0.0291, l_shoulder_roll: 0.1442, l_elbow: 0.2899, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1943, r_elbow: 0.3058, l_hip_yaw: 0.0083,
    l_hip_roll: -0.0694, l_hip_pitch: 0.1747, l_knee: 0.6769, l_ankle_pitch: 0.458, l_ankle_roll: 0.0485, r_hip_yaw: 0.005, r_hip_roll: 0.0047, r_hip_pitch: 0.3144, r_knee: 0.7587, r_ankle_pitch: 0.4001,
    r_ankle_roll: -0.0256}
- beat: 12
  pose: {head_pan: -0.0112, head_tilt: -0.167, l_shoulder_pitch: -0.0295, l_shoulder_roll: 0.1443, l_elbow: 0.289, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.1944, r_elbow: 0.306, l_hip_yaw: 0.0084,
    l_hip_roll: -0.0697, l_hip_pitch: 0.1745, l_knee: 0.6767, l_ankle_pitch: 0.458, l_ankle_roll: 0.0486, r_hip_yaw: 0.0051, r_hip_roll: 0.0044, r_hip_pitch: 0.3145, r_knee: 0.7589, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0256}
- beat: 12.125
  pose: {head_pan: -0.0111, head_tilt: -0.1671, l_shoulder_pitch: -0.0297, l_shoulder_roll: 0.1444, l_elbow: 0.2878, r_shoulder_pitch: -0.005, r_shoulder_roll: -0.1945, r_elbow: 0.3063, l_hip_yaw: 0.0087,
    l_hip_roll: -0.0699, l_hip_pitch: 0.1743, l_knee: 0.6765, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0487, r_hip_yaw: 0.0054, r_hip_roll: 0.0042, r_hip_pitch: 0.3147, r_knee: 0.7592, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0255}
- beat: 12.25
  pose: {head_pan: -0.0109, head_tilt: -0.1672, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.1446, l_elbow: 0.2855, r_shoulder_pitch: -0.0043, r_shoulder_roll: -0.1946, r_elbow: 0.3071, l_hip_yaw: 0.0093,
    l_hip_roll: -0.0704, l_hip_pitch: 0.1741, l_knee: 0.6762, l_ankle_pitch: 0.4579, l_ankle_roll: 0.0488, r_hip_yaw: 0.0061, r_hip_roll: 0.0037, r_hip_pitch: 0.315, r_knee: 0.7596, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0253}
- beat: 12.375
  pose: {head_pan: -0.0104, head_tilt: -0.1668, l_shoulder_pitch: -0.0306, l_shoulder_roll: 0.1445, l_elbow: 0.2827, r_shoulder_pitch: -0.0038, r_shoulder_roll: -0.1947, r_elbow: 0.3094, l_hip_yaw: 0.011,
    l_hip_roll: -0.071, l_hip_pitch: 0.1739, l_knee: 0.6755, l_ankle_pitch: 0.4577, l_ankle_roll: 0.049, r_hip_yaw: 0.0078, r_hip_roll: 0.0031, r_hip_pitch: 0.3161, r_knee: 0.7601, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0251}
- beat: 12.5
  pose: {head_pan: -0.0099, head_tilt: -0.1655, l_shoulder_pitch: -0.0312, l_shoulder_roll: 0.1442, l_elbow: 0.2829, r_shoulder_pitch: -0.0038, r_shoulder_roll: -0.1949, r_elbow: 0.314, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0717, l_hip_pitch: 0.1744, l_knee: 0.6746, l_ankle_pitch: 0.4572, l_ankle_roll: 0.0492, r_hip_yaw: 0.0105, r_hip_roll: 0.0023, r_hip_pitch: 0.3182, r_knee: 0.7606, r_ankle_pitch: 0.3995,
    r_ankle_roll: -0.0249}
- beat: 12.625
  pose: {head_pan: -0.0098, head_tilt: -0.1646, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.1436, l_elbow: 0.2853, r_shoulder_pitch: -0.0053, r_shoulder_roll: -0.1958, r_elbow: 0.3202, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0725, l_hip_pitch: 0.1753, l_knee: 0.6737, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0495, r_hip_yaw: 0.0124, r_hip_roll: 0.0016, r_hip_pitch: 0.3203, r_knee: 0.7609, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0246}
- beat: 12.75
  pose: {head_pan: -0.0096, head_tilt: -0.1648, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.1429, l_elbow: 0.288, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.1967, r_elbow: 0.3256, l_hip_yaw: 0.0165,
    l_hip_roll: -0.0731, l_hip_pitch: 0.1757, l_knee: 0.6731, l_ankle_pitch: 0.4561, l_ankle_roll: 0.0497, r_hip_yaw: 0.0134, r_hip_roll: 0.0009, r_hip_pitch: 0.3216, r_knee: 0.7612, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0244}
- beat: 12.875
  pose: {head_pan: -0.0094, head_tilt: -0.1653, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.1423, l_elbow: 0.2897, r_shoulder_pitch: -0.0088, r_shoulder_roll: -0.1973, r_elbow: 0.3288, l_hip_yaw: 0.0171,
    l_hip_roll: -0.0736, l_hip_pitch: 0.1757, l_knee: 0.6727, l_ankle_pitch: 0.4558, l_ankle_roll: 0.0499, r_hip_yaw: 0.014, r_hip_roll: 0.0004, r_hip_pitch: 0.3222, r_knee: 0.7615, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0242}
- beat: 13
  pose: {head_pan: -0.0091, head_tilt: -0.1657, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.1419, l_elbow: 0.2907, r_shoulder_pitch: -0.0096, r_shoulder_roll: -0.1977, r_elbow: 0.3306, l_hip_yaw: 0.0174,
    l_hip_roll: -0.074, l_hip_pitch: 0.1757, l_knee: 0.6724, l_ankle_pitch: 0.4557, l_ankle_roll: 0.05, r_hip_yaw: 0.0144, r_hip_roll: 0.0001, r_hip_pitch: 0.3225, r_knee: 0.7618, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0241}
- beat: 13.125
  pose: {head_pan: -0.0088, head_tilt: -0.1661, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.1417, l_elbow: 0.2917, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.1981, r_elbow: 0.3323, l_hip_yaw: 0.0177,
    l_hip_roll: -0.0744, l_hip_pitch: 0.1755, l_knee: 0.6721, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0501, r_hip_yaw: 0.0146, r_hip_roll: -0.0004, r_hip_pitch: 0.3227, r_knee: 0.7621, r_ankle_pitch: 0.3985,
    r_ankle_roll: -0.0239}
- beat: 13.25
  pose: {head_pan: -0.0082, head_tilt: -0.1671, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.1416, l_elbow: 0.2934, r_shoulder_pitch: -0.012, r_shoulder_roll: -0.1989, r_elbow: 0.3351, l_hip_yaw: 0.018,
    l_hip_roll: -0.0751, l_hip_pitch: 0.1751, l_knee: 0.6716, l_ankle_pitch: 0.4554, l_ankle_roll: 0.0504, r_hip_yaw: 0.015, r_hip_roll: -0.0011, r_hip_pitch: 0.323, r_knee: 0.7628, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0237}
- beat: 13.375
  pose: {head_pan: -0.007, head_tilt: -0.169, l_shoulder_pitch: -0.0284, l_shoulder_roll: 0.1425, l_elbow: 0.2961, r_shoulder_pitch: -0.0144, r_shoulder_roll: -0.2002, r_elbow: 0.3393, l_hip_yaw: 0.0184,
    l_hip_roll: -0.0766, l_hip_pitch: 0.1742, l_knee: 0.6708, l_ankle_pitch: 0.4552, l_ankle_roll: 0.0509, r_hip_yaw: 0.0153, r_hip_roll: -0.0026, r_hip_pitch: 0.3232, r_knee: 0.7641, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0232}
- beat: 13.5
  pose: {head_pan: -0.0052, head_tilt: -0.1725, l_shoulder_pitch: -0.0279, l_shoulder_roll: 0.1444, l_elbow: 0.2994, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.2018, r_elbow: 0.3433, l_hip_yaw: 0.0186,
    l_hip_roll: -0.0788, l_hip_pitch: 0.1721, l_knee: 0.6697, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0515, r_hip_yaw: 0.0154, r_hip_roll: -0.0048, r_hip_pitch: 0.3228, r_knee: 0.7664, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0225}
- beat: 13.625
  pose: {head_pan: -0.0038, head_tilt: -0.1758, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.1457, l_elbow: 0.3024, r_shoulder_pitch: -0.0196, r_shoulder_roll: -0.2032, r_elbow: 0.3458, l_hip_yaw: 0.0179,
    l_hip_roll: -0.0807, l_hip_pitch: 0.1703, l_knee: 0.6688, l_ankle_pitch: 0.455, l_ankle_roll: 0.0522, r_hip_yaw: 0.0146, r_hip_roll: -0.0068, r_hip_pitch: 0.322, r_knee: 0.7683, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0219}
- beat: 13.75
  pose: {head_pan: -0.0036, head_tilt: -0.1769, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.1466, l_elbow: 0.3042, r_shoulder_pitch: -0.0225, r_shoulder_roll: -0.204, r_elbow: 0.3472, l_hip_yaw: 0.0162,
    l_hip_roll: -0.0814, l_hip_pitch: 0.17, l_knee: 0.6687, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0524, r_hip_yaw: 0.0129, r_hip_roll: -0.0074, r_hip_pitch: 0.3215, r_knee: 0.7688, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0216}
- beat: 13.875
  pose: {head_pan: -0.0037, head_tilt: -0.1769, l_shoulder_pitch: -0.0296, l_shoulder_roll: 0.1471, l_elbow: 0.3051, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.204, r_elbow: 0.3478, l_hip_yaw: 0.015,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1704, l_knee: 0.6687, l_ankle_pitch: 0.4546, l_ankle_roll: 0.0524, r_hip_yaw: 0.0117, r_hip_roll: -0.0075, r_hip_pitch: 0.3214, r_knee: 0.7686, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0216}
- beat: 14
  pose: {head_pan: -0.0037, head_tilt: -0.1768, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.1472, l_elbow: 0.3056, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.2038, r_elbow: 0.348, l_hip_yaw: 0.0143,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1708, l_knee: 0.6687, l_ankle_pitch: 0.4544, l_ankle_roll: 0.0524, r_hip_yaw: 0.0111, r_hip_roll: -0.0075, r_hip_pitch: 0.3214, r_knee: 0.7685, r_ankle_pitch: 0.4037,
    r_ankle_roll: -0.0216}
- beat: 14.125
  pose: {head_pan: -0.0037, head_tilt: -0.1766, l_shoulder_pitch: -0.0312, l_shoulder_roll: 0.1472, l_elbow: 0.306, r_shoulder_pitch: -0.0249, r_shoulder_roll: -0.2035, r_elbow: 0.348, l_hip_yaw: 0.0138,
    l_hip_roll: -0.0815, l_hip_pitch: 0.1712, l_knee: 0.6687, l_ankle_pitch: 0.4542, l_ankle_roll: 0.0524, r_hip_yaw: 0.0106, r_hip_roll: -0.0075, r_hip_pitch: 0.3216, r_knee: 0.7683, r_ankle_pitch: 0.4036,
    r_ankle_roll: -0.0216}
- beat: 14.25
  pose: {head_pan: -0.0037, head_tilt: -0.176, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.1468, l_elbow: 0.3067, r_shoulder_pitch: -0.0251, r_shoulder_roll: -0.2028, r_elbow: 0.3478, l_hip_yaw: 0.013,
    l_hip_roll: -0.0816, l_hip_pitch: 0.172, l_knee: 0.6685, l_ankle_pitch: 0.4538, l_ankle_roll: 0.0524, r_hip_yaw: 0.0098, r_hip_roll: -0.0076, r_hip_pitch: 0.322, r_knee: 0.7681, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.0216}
- beat: 14.375
  pose: {head_pan: -0.0034, head_tilt: -0.1747, l_shoulder_pitch: -0.0355, l_shoulder_roll: 0.1458, l_elbow: 0.3074, r_shoulder_pitch: -0.0249, r_shoulder_roll: -0.2014, r_elbow: 0.3469, l_hip_yaw: 0.0118,
    l_hip_roll: -0.082, l_hip_pitch: 0.1732, l_knee: 0.6681, l_ankle_pitch: 0.4531, l_ankle_roll: 0.0526, r_hip_yaw: 0.0087, r_hip_roll: -0.0081, r_hip_pitch: 0.323, r_knee: 0.7679, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0214}
- beat: 14.5
  pose: {head_pan: -0.003, head_tilt: -0.1722, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1446, l_elbow: 0.3069, r_shoulder_pitch: -0.024, r_shoulder_roll: -0.1995, r_elbow: 0.3444, l_hip_yaw: 0.0105,
    l_hip_roll: -0.0827, l_hip_pitch: 0.1748, l_knee: 0.6675, l_ankle_pitch: 0.4521, l_ankle_roll: 0.0528, r_hip_yaw: 0.0075, r_hip_roll: -0.0087, r_hip_pitch: 0.3244, r_knee: 0.7678, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0212}
- beat: 14.625
  pose: {head_pan: -0.0027, head_tilt: -0.1698, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.1431, l_elbow: 0.3059, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.1976, r_elbow: 0.3434, l_hip_yaw: 0.0095,
    l_hip_roll: -0.0832, l_hip_pitch: 0.1759, l_knee: 0.6671, l_ankle_pitch: 0.4514, l_ankle_roll: 0.0529, r_hip_yaw: 0.0065, r_hip_roll: -0.0092, r_hip_pitch: 0.3253, r_knee: 0.7677, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0211}
- beat: 14.75
  pose: {head_pan: -0.0024, head_tilt: -0.1684, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.142, l_elbow: 0.3054, r_shoulder_pitch: -0.0271, r_shoulder_roll: -0.197, r_elbow: 0.3461, l_hip_yaw: 0.0092,
    l_hip_roll: -0.0836, l_hip_pitch: 0.1763, l_knee: 0.6668, l_ankle_pitch: 0.451, l_ankle_roll: 0.0531, r_hip_yaw: 0.0063, r_hip_roll: -0.0096, r_hip_pitch: 0.3258, r_knee: 0.7679, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0209}
- beat: 14.875
  pose: {head_pan: -0.0021, head_tilt: -0.1677, l_shoulder_pitch: -0.0363, l_shoulder_roll: 0.1416, l_elbow: 0.3049, r_shoulder_pitch: -0.0293, r_shoulder_roll: -0.1974, r_elbow: 0.3496, l_hip_yaw: 0.0093,
    l_hip_roll: -0.0838, l_hip_pitch: 0.1763, l_knee: 0.6666, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0532, r_hip_yaw: 0.0064, r_hip_roll: -0.0099, r_hip_pitch: 0.326, r_knee: 0.768, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0208}
- beat: 15
  pose: {head_pan: -0.002, head_tilt: -0.1674, l_shoulder_pitch: -0.036, l_shoulder_roll: 0.1414, l_elbow: 0.3044, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.1979, r_elbow: 0.3522, l_hip_yaw: 0.0094,
    l_hip_roll: -0.084, l_hip_pitch: 0.1763, l_knee: 0.6665, l_ankle_pitch: 0.4509, l_ankle_roll: 0.0532, r_hip_yaw: 0.0065, r_hip_roll: -0.0101, r_hip_pitch: 0.3262, r_knee: 0.7681, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0208}
- beat: 15.125
  pose: {head_pan: -0.0018, head_tilt: -0.1671, l_shoulder_pitch: -0.0356, l_shoulder_roll: 0.1414, l_elbow: 0.3037, r_shoulder_pitch: -0.0321, r_shoulder_roll: -0.1986, r_elbow: 0.3551, l_hip_yaw: 0.0095,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1763, l_knee: 0.6664, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0533, r_hip_yaw: 0.0066, r_hip_roll: -0.0102, r_hip_pitch: 0.3263, r_knee: 0.7682, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0207}
- beat: 15.25
  pose: {head_pan: -0.0015, head_tilt: -0.1666, l_shoulder_pitch: -0.0348, l_shoulder_roll: 0.1414, l_elbow: 0.3021, r_shoulder_pitch: -0.0343, r_shoulder_roll: -0.1998, r_elbow: 0.3598, l_hip_yaw: 0.0098,
    l_hip_roll: -0.0844, l_hip_pitch: 0.1762, l_knee: 0.6662, l_ankle_pitch: 0.4508, l_ankle_roll: 0.0534, r_hip_yaw: 0.0069, r_hip_roll: -0.0105, r_hip_pitch: 0.3265, r_knee: 0.7685, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0206}
- beat: 15.375
  pose: {head_pan: -0.0009, head_tilt: -0.166, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.1419, l_elbow: 0.2993, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.2015, r_elbow: 0.366, l_hip_yaw: 0.0103,
    l_hip_roll: -0.0848, l_hip_pitch: 0.176, l_knee: 0.6659, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0535, r_hip_yaw: 0.0074, r_hip_roll: -0.0109, r_hip_pitch: 0.3268, r_knee: 0.7688, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0204}
- beat: 15.5
  pose: {head_pan: -0.0004, head_tilt: -0.1647, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.1422, l_elbow: 0.2962, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.202, r_elbow: 0.3703, l_hip_yaw: 0.0106,
    l_hip_roll: -0.0849, l_hip_pitch: 0.1766, l_knee: 0.6657, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0536, r_hip_yaw: 0.0077, r_hip_roll: -0.011, r_hip_pitch: 0.3275, r_knee: 0.7687, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0204}
- beat: 15.625
  pose: {head_pan: -0.0003, head_tilt: -0.1623, l_shoulder_pitch: -0.0275, l_shoulder_roll: 0.1426, l_elbow: 0.2933, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.2012, r_elbow: 0.3712, l_hip_yaw: 0.0098,
    l_hip_roll: -0.0845, l_hip_pitch: 0.1787, l_knee: 0.6657, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0534, r_hip_yaw: 0.007, r_hip_roll: -0.0106, r_hip_pitch: 0.3289, r_knee: 0.7677, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0206}
- beat: 15.75
  pose: {head_pan: -0.0005, head_tilt: -0.1607, l_shoulder_pitch: -0.0225, l_shoulder_roll: 0.1431, l_elbow: 0.2894, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.2014, r_elbow: 0.3721, l_hip_yaw: 0.0083,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1806, l_knee: 0.6658, l_ankle_pitch: 0.4488, l_ankle_roll: 0.0533, r_hip_yaw: 0.0057, r_hip_roll: -0.0103, r_hip_pitch: 0.3298, r_knee: 0.7668, r_ankle_pitch: 0.4007,
    r_ankle_roll: -0.0206}
- beat: 15.875
  pose: {head_pan: -0.0008, head_tilt: -0.1603, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.1427, l_elbow: 0.2856, r_shoulder_pitch: -0.0363, r_shoulder_roll: -0.2019, r_elbow: 0.3735, l_hip_yaw: 0.0071,
    l_hip_roll: -0.0842, l_hip_pitch: 0.1814, l_knee: 0.6659, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0533, r_hip_yaw: 0.0044, r_hip_roll: -0.0103, r_hip_pitch: 0.33, r_knee: 0.7665, r_ankle_pitch: 0.4005,
    r_ankle_roll: -0.0206}
- beat: 16
  pose: {head_pan: -0.001, head_tilt: -0.1602, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.1421, l_elbow: 0.2829, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.2023, r_elbow: 0.3746, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1817, l_knee: 0.6659, l_ankle_pitch: 0.4482, l_ankle_roll: 0.0534, r_hip_yaw: 0.0036, r_hip_roll: -0.0104, r_hip_pitch: 0.3299, r_knee: 0.7664, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0206}
