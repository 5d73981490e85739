# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_049_052
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 49-52, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.008, head_tilt: -0.1785, l_shoulder_pitch: -0.1372, l_shoulder_roll: 0.1774, l_elbow: 0.4645, r_shoulder_pitch: -0.3957, r_shoulder_roll: -0.5542, r_elbow: 1.2908, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0503, l_knee: 0.6552, l_ankle_pitch: 0.5571, l_ankle_roll: -0.054, r_hip_yaw: -0.0195, r_hip_roll: -0.0771, r_hip_pitch: 0.4186, r_knee: 0.7772, r_ankle_pitch: 0.3108,
    r_ankle_roll: 0.0741}
- beat: 0.125
  pose: {head_pan: 0.0093, head_tilt: -0.1794, l_shoulder_pitch: -0.1462, l_shoulder_roll: 0.1764, l_elbow: 0.4736, r_shoulder_pitch: -0.39, r_shoulder_roll: -0.5541, r_elbow: 1.2934, l_hip_yaw: -0.0289,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0497, l_knee: 0.654, l_ankle_pitch: 0.5561, l_ankle_roll: -0.0527, r_hip_yaw: -0.0227, r_hip_roll: -0.0809, r_hip_pitch: 0.4183, r_knee: 0.7793, r_ankle_pitch: 0.3127,
    r_ankle_roll: 0.0754}
- beat: 0.25
  pose: {head_pan: 0.012, head_tilt: -0.1813, l_shoulder_pitch: -0.1593, l_shoulder_roll: 0.1755, l_elbow: 0.4851, r_shoulder_pitch: -0.3745, r_shoulder_roll: -0.5507, r_elbow: 1.2917, l_hip_yaw: -0.034,
    l_hip_roll: 0.0408, l_hip_pitch: 0.0488, l_knee: 0.6521, l_ankle_pitch: 0.5543, l_ankle_roll: -0.0506, r_hip_yaw: -0.0277, r_hip_roll: -0.0873, r_hip_pitch: 0.4182, r_knee: 0.7829, r_ankle_pitch: 0.3156,
    r_ankle_roll: 0.0776}
- beat: 0.375
  pose: {head_pan: 0.0166, head_tilt: -0.1852, l_shoulder_pitch: -0.1743, l_shoulder_roll: 0.1752, l_elbow: 0.4886, r_shoulder_pitch: -0.3309, r_shoulder_roll: -0.537, r_elbow: 1.2699, l_hip_yaw: -0.0408,
    l_hip_roll: 0.0314, l_hip_pitch: 0.0475, l_knee: 0.6494, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0476, r_hip_yaw: -0.0344, r_hip_roll: -0.0969, r_hip_pitch: 0.4181, r_knee: 0.7882, r_ankle_pitch: 0.3196,
    r_ankle_roll: 0.0808}
- beat: 0.5
  pose: {head_pan: 0.02, head_tilt: -0.1915, l_shoulder_pitch: -0.179, l_shoulder_roll: 0.1752, l_elbow: 0.464, r_shoulder_pitch: -0.261, r_shoulder_roll: -0.5085, r_elbow: 1.2174, l_hip_yaw: -0.0528, l_hip_roll: 0.024,
    l_hip_pitch: 0.0459, l_knee: 0.6484, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0454, r_hip_yaw: -0.046, r_hip_roll: -0.1046, r_hip_pitch: 0.4146, r_knee: 0.7925, r_ankle_pitch: 0.3243, r_ankle_roll: 0.0833}
- beat: 0.625
  pose: {head_pan: 0.0194, head_tilt: -0.1971, l_shoulder_pitch: -0.163, l_shoulder_roll: 0.1744, l_elbow: 0.4239, r_shoulder_pitch: -0.2095, r_shoulder_roll: -0.4712, r_elbow: 1.1521, l_hip_yaw: -0.0694,
    l_hip_roll: 0.0225, l_hip_pitch: 0.046, l_knee: 0.6504, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0454, r_hip_yaw: -0.062, r_hip_roll: -0.1064, r_hip_pitch: 0.408, r_knee: 0.7929, r_ankle_pitch: 0.3279,
    r_ankle_roll: 0.0837}
- beat: 0.75
  pose: {head_pan: 0.0174, head_tilt: -0.1997, l_shoulder_pitch: -0.1515, l_shoulder_roll: 0.1734, l_elbow: 0.404, r_shoulder_pitch: -0.192, r_shoulder_roll: -0.4439, r_elbow: 1.1122, l_hip_yaw: -0.0803,
    l_hip_roll: 0.0228, l_hip_pitch: 0.0462, l_knee: 0.652, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0458, r_hip_yaw: -0.0727, r_hip_roll: -0.1063, r_hip_pitch: 0.4033, r_knee: 0.7925, r_ankle_pitch: 0.3302,
    r_ankle_roll: 0.0835}
- beat: 0.875
  pose: {head_pan: 0.0163, head_tilt: -0.2005, l_shoulder_pitch: -0.1494, l_shoulder_roll: 0.1731, l_elbow: 0.401, r_shoulder_pitch: -0.1925, r_shoulder_roll: -0.4314, r_elbow: 1.1, l_hip_yaw: -0.0854,
    l_hip_roll: 0.0227, l_hip_pitch: 0.0461, l_knee: 0.6524, l_ankle_pitch: 0.5469, l_ankle_roll: -0.046, r_hip_yaw: -0.0777, r_hip_roll: -0.1066, r_hip_pitch: 0.4012, r_knee: 0.7927, r_ankle_pitch: 0.3316,
    r_ankle_roll: 0.0835}
- beat: 1
  pose: {head_pan: 0.0159, head_tilt: -0.2007, l_shoulder_pitch: -0.1497, l_shoulder_roll: 0.173, l_elbow: 0.4023, r_shoulder_pitch: -0.1963, r_shoulder_roll: -0.426, r_elbow: 1.0973, l_hip_yaw: -0.0879,
    l_hip_roll: 0.0224, l_hip_pitch: 0.046, l_knee: 0.6525, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0459, r_hip_yaw: -0.0801, r_hip_roll: -0.1069, r_hip_pitch: 0.4002, r_knee: 0.7929, r_ankle_pitch: 0.3324,
    r_ankle_roll: 0.0836}
- beat: 1.125
  pose: {head_pan: 0.0156, head_tilt: -0.2007, l_shoulder_pitch: -0.1515, l_shoulder_roll: 0.173, l_elbow: 0.4071, r_shoulder_pitch: -0.2047, r_shoulder_roll: -0.4232, r_elbow: 1.1009, l_hip_yaw: -0.0902,
    l_hip_roll: 0.0221, l_hip_pitch: 0.0459, l_knee: 0.6525, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0459, r_hip_yaw: -0.0824, r_hip_roll: -0.1073, r_hip_pitch: 0.3995, r_knee: 0.793, r_ankle_pitch: 0.3332,
    r_ankle_roll: 0.0837}
- beat: 1.25
  pose: {head_pan: 0.0152, head_tilt: -0.2007, l_shoulder_pitch: -0.156, l_shoulder_roll: 0.1726, l_elbow: 0.4189, r_shoulder_pitch: -0.2254, r_shoulder_roll: -0.4224, r_elbow: 1.117, l_hip_yaw: -0.094,
    l_hip_roll: 0.0217, l_hip_pitch: 0.0458, l_knee: 0.6526, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0458, r_hip_yaw: -0.0862, r_hip_roll: -0.1078, r_hip_pitch: 0.398, r_knee: 0.7933, r_ankle_pitch: 0.3347,
    r_ankle_roll: 0.0839}
- beat: 1.375
  pose: {head_pan: 0.0144, head_tilt: -0.2018, l_shoulder_pitch: -0.1673, l_shoulder_roll: 0.1712, l_elbow: 0.4459, r_shoulder_pitch: -0.2795, r_shoulder_roll: -0.4344, r_elbow: 1.1763, l_hip_yaw: -0.1006,
    l_hip_roll: 0.0214, l_hip_pitch: 0.045, l_knee: 0.6529, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0455, r_hip_yaw: -0.0927, r_hip_roll: -0.1083, r_hip_pitch: 0.3948, r_knee: 0.7935, r_ankle_pitch: 0.3374,
    r_ankle_roll: 0.0844}
- beat: 1.5
  pose: {head_pan: 0.0129, head_tilt: -0.2031, l_shoulder_pitch: -0.1915, l_shoulder_roll: 0.1692, l_elbow: 0.4975, r_shoulder_pitch: -0.3804, r_shoulder_roll: -0.4754, r_elbow: 1.301, l_hip_yaw: -0.1072,
    l_hip_roll: 0.0214, l_hip_pitch: 0.0434, l_knee: 0.6532, l_ankle_pitch: 0.5482, l_ankle_roll: -0.045, r_hip_yaw: -0.0991, r_hip_roll: -0.1085, r_hip_pitch: 0.3908, r_knee: 0.7937, r_ankle_pitch: 0.341,
    r_ankle_roll: 0.0852}
- beat: 1.625
  pose: {head_pan: 0.0125, head_tilt: -0.2019, l_shoulder_pitch: -0.2268, l_shoulder_roll: 0.1673, l_elbow: 0.5753, r_shoulder_pitch: -0.49, r_shoulder_roll: -0.5254, r_elbow: 1.4253, l_hip_yaw: -0.1072,
    l_hip_roll: 0.0213, l_hip_pitch: 0.0419, l_knee: 0.6523, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0443, r_hip_yaw: -0.0993, r_hip_roll: -0.1087, r_hip_pitch: 0.39, r_knee: 0.7942, r_ankle_pitch: 0.3431,
    r_ankle_roll: 0.0859}
- beat: 1.75
  pose: {head_pan: 0.0132, head_tilt: -0.2023, l_shoulder_pitch: -0.2523, l_shoulder_roll: 0.1647, l_elbow: 0.6516, r_shoulder_pitch: -0.568, r_shoulder_roll: -0.5599, r_elbow: 1.5103, l_hip_yaw: -0.1033,
    l_hip_roll: 0.0194, l_hip_pitch: 0.0392, l_knee: 0.6506, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0433, r_hip_yaw: -0.0954, r_hip_roll: -0.1104, r_hip_pitch: 0.3904, r_knee: 0.7964, r_ankle_pitch: 0.3448,
    r_ankle_roll: 0.0868}
- beat: 1.875
  pose: {head_pan: 0.0142, head_tilt: -0.2031, l_shoulder_pitch: -0.2583, l_shoulder_roll: 0.1629, l_elbow: 0.698, r_shoulder_pitch: -0.6035, r_shoulder_roll: -0.5795, r_elbow: 1.5534, l_hip_yaw: -0.0993,
    l_hip_roll: 0.017, l_hip_pitch: 0.0371, l_knee: 0.6492, l_ankle_pitch: 0.551, l_ankle_roll: -0.0423, r_hip_yaw: -0.0914, r_hip_roll: -0.1128, r_hip_pitch: 0.3915, r_knee: 0.7986, r_ankle_pitch: 0.3456,
    r_ankle_roll: 0.0877}
- beat: 2
  pose: {head_pan: 0.0148, head_tilt: -0.2033, l_shoulder_pitch: -0.2566, l_shoulder_roll: 0.1618, l_elbow: 0.7222, r_shoulder_pitch: -0.618, r_shoulder_roll: -0.5906, r_elbow: 1.5743, l_hip_yaw: -0.0964,
    l_hip_roll: 0.0153, l_hip_pitch: 0.036, l_knee: 0.6484, l_ankle_pitch: 0.551, l_ankle_roll: -0.0417, r_hip_yaw: -0.0884, r_hip_roll: -0.1144, r_hip_pitch: 0.3925, r_knee: 0.8, r_ankle_pitch: 0.3458,
    r_ankle_roll: 0.0883}
- beat: 2.125
  pose: {head_pan: 0.0156, head_tilt: -0.2029, l_shoulder_pitch: -0.2473, l_shoulder_roll: 0.1609, l_elbow: 0.7381, r_shoulder_pitch: -0.6226, r_shoulder_roll: -0.6011, r_elbow: 1.5885, l_hip_yaw: -0.0924,
    l_hip_roll: 0.0138, l_hip_pitch: 0.0354, l_knee: 0.6476, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0411, r_hip_yaw: -0.0844, r_hip_roll: -0.1159, r_hip_pitch: 0.3942, r_knee: 0.801, r_ankle_pitch: 0.3451,
    r_ankle_roll: 0.0888}
- beat: 2.25
  pose: {head_pan: 0.0168, head_tilt: -0.2012, l_shoulder_pitch: -0.2254, l_shoulder_roll: 0.1594, l_elbow: 0.756, r_shoulder_pitch: -0.6196, r_shoulder_roll: -0.6173, r_elbow: 1.6049, l_hip_yaw: -0.0844,
    l_hip_roll: 0.012, l_hip_pitch: 0.0348, l_knee: 0.6466, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0404, r_hip_yaw: -0.0764, r_hip_roll: -0.1174, r_hip_pitch: 0.3976, r_knee: 0.8022, r_ankle_pitch: 0.3431,
    r_ankle_roll: 0.0893}
- beat: 2.375
  pose: {head_pan: 0.0179, head_tilt: -0.1971, l_shoulder_pitch: -0.1869, l_shoulder_roll: 0.1566, l_elbow: 0.7695, r_shoulder_pitch: -0.5883, r_shoulder_roll: -0.6359, r_elbow: 1.6093, l_hip_yaw: -0.0679,
    l_hip_roll: 0.013, l_hip_pitch: 0.0339, l_knee: 0.6463, l_ankle_pitch: 0.5514, l_ankle_roll: -0.0406, r_hip_yaw: -0.06, r_hip_roll: -0.116, r_hip_pitch: 0.4028, r_knee: 0.8023, r_ankle_pitch: 0.3381,
    r_ankle_roll: 0.0887}
- beat: 2.5
  pose: {head_pan: 0.0177, head_tilt: -0.1951, l_shoulder_pitch: -0.1565, l_shoulder_roll: 0.1535, l_elbow: 0.8041, r_shoulder_pitch: -0.5037, r_shoulder_roll: -0.6303, r_elbow: 1.5667, l_hip_yaw: -0.0435,
    l_hip_roll: 0.02, l_hip_pitch: 0.0286, l_knee: 0.6479, l_ankle_pitch: 0.5555, l_ankle_roll: -0.043, r_hip_yaw: -0.0353, r_hip_roll: -0.1086, r_hip_pitch: 0.4056, r_knee: 0.8016, r_ankle_pitch: 0.3319,
    r_ankle_roll: 0.0859}
- beat: 2.625
  pose: {head_pan: 0.0175, head_tilt: -0.1958, l_shoulder_pitch: -0.1185, l_shoulder_roll: 0.1565, l_elbow: 0.8593, r_shoulder_pitch: -0.3804, r_shoulder_roll: -0.5785, r_elbow: 1.4903, l_hip_yaw: -0.0215,
    l_hip_roll: 0.0273, l_hip_pitch: 0.0231, l_knee: 0.6501, l_ankle_pitch: 0.5591, l_ankle_roll: -0.046, r_hip_yaw: -0.0128, r_hip_roll: -0.101, r_hip_pitch: 0.4071, r_knee: 0.8011, r_ankle_pitch: 0.3258,
    r_ankle_roll: 0.0825}
- beat: 2.75
  pose: {head_pan: 0.0171, head_tilt: -0.1965, l_shoulder_pitch: -0.0874, l_shoulder_roll: 0.157, l_elbow: 0.9172, r_shoulder_pitch: -0.2898, r_shoulder_roll: -0.5162, r_elbow: 1.4388, l_hip_yaw: -0.0094,
    l_hip_roll: 0.0318, l_hip_pitch: 0.0216, l_knee: 0.6516, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0483, r_hip_yaw: -0.0004, r_hip_roll: -0.0964, r_hip_pitch: 0.409, r_knee: 0.8001, r_ankle_pitch: 0.321,
    r_ankle_roll: 0.0802}
- beat: 2.875
  pose: {head_pan: 0.0165, head_tilt: -0.1975, l_shoulder_pitch: -0.0701, l_shoulder_roll: 0.1538, l_elbow: 0.9588, r_shoulder_pitch: -0.2406, r_shoulder_roll: -0.4724, r_elbow: 1.4109, l_hip_yaw: -0.0041,
    l_hip_roll: 0.034, l_hip_pitch: 0.0217, l_knee: 0.6525, l_ankle_pitch: 0.5603, l_ankle_roll: -0.0495, r_hip_yaw: 0.005, r_hip_roll: -0.0942, r_hip_pitch: 0.4103, r_knee: 0.7993, r_ankle_pitch: 0.3183,
    r_ankle_roll: 0.0789}
- beat: 3
  pose: {head_pan: 0.0162, head_tilt: -0.1982, l_shoulder_pitch: -0.06, l_shoulder_roll: 0.1508, l_elbow: 0.9839, r_shoulder_pitch: -0.2133, r_shoulder_roll: -0.4453, r_elbow: 1.3942, l_hip_yaw: -0.0015,
    l_hip_roll: 0.0351, l_hip_pitch: 0.022, l_knee: 0.653, l_ankle_pitch: 0.5602, l_ankle_roll: -0.0502, r_hip_yaw: 0.0076, r_hip_roll: -0.093, r_hip_pitch: 0.411, r_knee: 0.7988, r_ankle_pitch: 0.3167,
    r_ankle_roll: 0.0783}
- beat: 3.125
  pose: {head_pan: 0.0159, head_tilt: -0.1991, l_shoulder_pitch: -0.0488, l_shoulder_roll: 0.1476, l_elbow: 1.0076, r_shoulder_pitch: -0.1866, r_shoulder_roll: -0.4159, r_elbow: 1.374, l_hip_yaw: 0.0005,
    l_hip_roll: 0.0363, l_hip_pitch: 0.0225, l_knee: 0.6535, l_ankle_pitch: 0.56, l_ankle_roll: -0.0509, r_hip_yaw: 0.0096, r_hip_roll: -0.0919, r_hip_pitch: 0.4117, r_knee: 0.7981, r_ankle_pitch: 0.315,
    r_ankle_roll: 0.0775}
- beat: 3.25
  pose: {head_pan: 0.0153, head_tilt: -0.2003, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.143, l_elbow: 1.0447, r_shoulder_pitch: -0.1433, r_shoulder_roll: -0.3645, r_elbow: 1.3361, l_hip_yaw: 0.0032,
    l_hip_roll: 0.0385, l_hip_pitch: 0.0238, l_knee: 0.6546, l_ankle_pitch: 0.5595, l_ankle_roll: -0.0523, r_hip_yaw: 0.0123, r_hip_roll: -0.0897, r_hip_pitch: 0.4129, r_knee: 0.7967, r_ankle_pitch: 0.3123,
    r_ankle_roll: 0.0762}
- beat: 3.375
  pose: {head_pan: 0.0145, head_tilt: -0.2011, l_shoulder_pitch: 0.0036, l_shoulder_roll: 0.1403, l_elbow: 1.0925, r_shoulder_pitch: -0.0869, r_shoulder_roll: -0.285, r_elbow: 1.2734, l_hip_yaw: 0.0055,
    l_hip_roll: 0.0425, l_hip_pitch: 0.0267, l_knee: 0.6564, l_ankle_pitch: 0.5585, l_ankle_roll: -0.0547, r_hip_yaw: 0.0147, r_hip_roll: -0.0856, r_hip_pitch: 0.4145, r_knee: 0.794, r_ankle_pitch: 0.3081,
    r_ankle_roll: 0.0737}
- beat: 3.5
  pose: {head_pan: 0.0134, head_tilt: -0.201, l_shoulder_pitch: 0.0304, l_shoulder_roll: 0.1458, l_elbow: 1.1391, r_shoulder_pitch: -0.0514, r_shoulder_roll: -0.2159, r_elbow: 1.2281, l_hip_yaw: 0.0054,
    l_hip_roll: 0.047, l_hip_pitch: 0.0312, l_knee: 0.6581, l_ankle_pitch: 0.5571, l_ankle_roll: -0.0574, r_hip_yaw: 0.0144, r_hip_roll: -0.081, r_hip_pitch: 0.4165, r_knee: 0.7903, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0709}
- beat: 3.625
  pose: {head_pan: 0.0128, head_tilt: -0.2021, l_shoulder_pitch: 0.0377, l_shoulder_roll: 0.1631, l_elbow: 1.1866, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.1771, r_elbow: 1.2106, l_hip_yaw: 0.0054,
    l_hip_roll: 0.0502, l_hip_pitch: 0.0342, l_knee: 0.6591, l_ankle_pitch: 0.5562, l_ankle_roll: -0.0594, r_hip_yaw: 0.0142, r_hip_roll: -0.0778, r_hip_pitch: 0.4179, r_knee: 0.7881, r_ankle_pitch: 0.3014,
    r_ankle_roll: 0.0689}
- beat: 3.75
  pose: {head_pan: 0.0125, head_tilt: -0.2044, l_shoulder_pitch: 0.0298, l_shoulder_roll: 0.1855, l_elbow: 1.2261, r_shoulder_pitch: -0.0192, r_shoulder_roll: -0.1596, r_elbow: 1.2085, l_hip_yaw: 0.0053,
    l_hip_roll: 0.053, l_hip_pitch: 0.034, l_knee: 0.6597, l_ankle_pitch: 0.5566, l_ankle_roll: -0.061, r_hip_yaw: 0.0142, r_hip_roll: -0.075, r_hip_pitch: 0.4173, r_knee: 0.7875, r_ankle_pitch: 0.3011,
    r_ankle_roll: 0.0673}
- beat: 3.875
  pose: {head_pan: 0.0122, head_tilt: -0.2062, l_shoulder_pitch: 0.0192, l_shoulder_roll: 0.201, l_elbow: 1.2518, r_shoulder_pitch: -0.0214, r_shoulder_roll: -0.1548, r_elbow: 1.2152, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0546, l_hip_pitch: 0.0336, l_knee: 0.66, l_ankle_pitch: 0.557, l_ankle_roll: -0.0619, r_hip_yaw: 0.0132, r_hip_roll: -0.0733, r_hip_pitch: 0.4163, r_knee: 0.7874, r_ankle_pitch: 0.3016,
    r_ankle_roll: 0.0664}
- beat: 4
  pose: {head_pan: 0.012, head_tilt: -0.2073, l_shoulder_pitch: 0.0116, l_shoulder_roll: 0.2101, l_elbow: 1.2673, r_shoulder_pitch: -0.0253, r_shoulder_roll: -0.154, r_elbow: 1.2217, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0555, l_hip_pitch: 0.0334, l_knee: 0.6601, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0624, r_hip_yaw: 0.0122, r_hip_roll: -0.0724, r_hip_pitch: 0.4157, r_knee: 0.7873, r_ankle_pitch: 0.302,
    r_ankle_roll: 0.0659}
- beat: 4.125
  pose: {head_pan: 0.0118, head_tilt: -0.2085, l_shoulder_pitch: 0.0036, l_shoulder_roll: 0.2185, l_elbow: 1.2827, r_shoulder_pitch: -0.0313, r_shoulder_roll: -0.1545, r_elbow: 1.2306, l_hip_yaw: 0.0021,
    l_hip_roll: 0.0564, l_hip_pitch: 0.0335, l_knee: 0.6603, l_ankle_pitch: 0.5573, l_ankle_roll: -0.0628, r_hip_yaw: 0.011, r_hip_roll: -0.0716, r_hip_pitch: 0.4152, r_knee: 0.787, r_ankle_pitch: 0.3023,
    r_ankle_roll: 0.0655}
- beat: 4.25
  pose: {head_pan: 0.0116, head_tilt: -0.2111, l_shoulder_pitch: -0.0091, l_shoulder_roll: 0.2315, l_elbow: 1.3078, r_shoulder_pitch: -0.0432, r_shoulder_roll: -0.1567, r_elbow: 1.2479, l_hip_yaw: 0.0005,
    l_hip_roll: 0.0578, l_hip_pitch: 0.034, l_knee: 0.6605, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0634, r_hip_yaw: 0.0094, r_hip_roll: -0.0702, r_hip_pitch: 0.4147, r_knee: 0.7864, r_ankle_pitch: 0.3027,
    r_ankle_roll: 0.0648}
- beat: 4.375
  pose: {head_pan: 0.0119, head_tilt: -0.2162, l_shoulder_pitch: -0.0267, l_shoulder_roll: 0.2486, l_elbow: 1.3445, r_shoulder_pitch: -0.067, r_shoulder_roll: -0.1633, r_elbow: 1.2833, l_hip_yaw: -0.0,
    l_hip_roll: 0.0604, l_hip_pitch: 0.0352, l_knee: 0.6608, l_ankle_pitch: 0.5578, l_ankle_roll: -0.0644, r_hip_yaw: 0.0087, r_hip_roll: -0.0676, r_hip_pitch: 0.4148, r_knee: 0.7849, r_ankle_pitch: 0.3023,
    r_ankle_roll: 0.0638}
- beat: 4.5
  pose: {head_pan: 0.0116, head_tilt: -0.2229, l_shoulder_pitch: -0.0519, l_shoulder_roll: 0.2641, l_elbow: 1.3911, r_shoulder_pitch: -0.1036, r_shoulder_roll: -0.1783, r_elbow: 1.3441, l_hip_yaw: 0.0003,
    l_hip_roll: 0.0642, l_hip_pitch: 0.0384, l_knee: 0.6614, l_ankle_pitch: 0.5582, l_ankle_roll: -0.0657, r_hip_yaw: 0.0086, r_hip_roll: -0.0637, r_hip_pitch: 0.4163, r_knee: 0.7817, r_ankle_pitch: 0.3005,
    r_ankle_roll: 0.0625}
- beat: 4.625
  pose: {head_pan: 0.0098, head_tilt: -0.2284, l_shoulder_pitch: -0.0834, l_shoulder_roll: 0.2699, l_elbow: 1.4441, r_shoulder_pitch: -0.1344, r_shoulder_roll: -0.1958, r_elbow: 1.4063, l_hip_yaw: -0.0034,
    l_hip_roll: 0.0678, l_hip_pitch: 0.0444, l_knee: 0.6627, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0666, r_hip_yaw: 0.0043, r_hip_roll: -0.0601, r_hip_pitch: 0.4178, r_knee: 0.7768, r_ankle_pitch: 0.2982,
    r_ankle_roll: 0.0615}
- beat: 4.75
  pose: {head_pan: 0.0084, head_tilt: -0.2323, l_shoulder_pitch: -0.1035, l_shoulder_roll: 0.2689, l_elbow: 1.4861, r_shoulder_pitch: -0.1525, r_shoulder_roll: -0.2099, r_elbow: 1.4519, l_hip_yaw: -0.0073,
    l_hip_roll: 0.0706, l_hip_pitch: 0.0497, l_knee: 0.664, l_ankle_pitch: 0.5567, l_ankle_roll: -0.0673, r_hip_yaw: 0.0, r_hip_roll: -0.0573, r_hip_pitch: 0.4189, r_knee: 0.7726, r_ankle_pitch: 0.2961,
    r_ankle_roll: 0.0608}
- beat: 4.875
  pose: {head_pan: 0.0079, head_tilt: -0.2347, l_shoulder_pitch: -0.1129, l_shoulder_roll: 0.2673, l_elbow: 1.5107, r_shoulder_pitch: -0.1631, r_shoulder_roll: -0.2189, r_elbow: 1.4807, l_hip_yaw: -0.009,
    l_hip_roll: 0.0723, l_hip_pitch: 0.0525, l_knee: 0.6648, l_ankle_pitch: 0.5564, l_ankle_roll: -0.0677, r_hip_yaw: -0.0019, r_hip_roll: -0.0555, r_hip_pitch: 0.4195, r_knee: 0.7702, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0603}
- beat: 5
  pose: {head_pan: 0.0077, head_tilt: -0.2362, l_shoulder_pitch: -0.1176, l_shoulder_roll: 0.2662, l_elbow: 1.5244, r_shoulder_pitch: -0.1695, r_shoulder_roll: -0.2242, r_elbow: 1.4979, l_hip_yaw: -0.0097,
    l_hip_roll: 0.0733, l_hip_pitch: 0.0539, l_knee: 0.6653, l_ankle_pitch: 0.5563, l_ankle_roll: -0.0679, r_hip_yaw: -0.0026, r_hip_roll: -0.0546, r_hip_pitch: 0.4198, r_knee: 0.7689, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0601}
- beat: 5.125
  pose: {head_pan: 0.0078, head_tilt: -0.2379, l_shoulder_pitch: -0.1219, l_shoulder_roll: 0.2651, l_elbow: 1.5364, r_shoulder_pitch: -0.1761, r_shoulder_roll: -0.2292, r_elbow: 1.5145, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0741, l_hip_pitch: 0.0549, l_knee: 0.6656, l_ankle_pitch: 0.5563, l_ankle_roll: -0.0681, r_hip_yaw: -0.0029, r_hip_roll: -0.0537, r_hip_pitch: 0.42, r_knee: 0.7679, r_ankle_pitch: 0.2936,
    r_ankle_roll: 0.0599}
- beat: 5.25
  pose: {head_pan: 0.0083, head_tilt: -0.2411, l_shoulder_pitch: -0.1287, l_shoulder_roll: 0.2631, l_elbow: 1.5546, r_shoulder_pitch: -0.1877, r_shoulder_roll: -0.2369, r_elbow: 1.5409, l_hip_yaw: -0.0096,
    l_hip_roll: 0.0755, l_hip_pitch: 0.0561, l_knee: 0.666, l_ankle_pitch: 0.5565, l_ankle_roll: -0.0684, r_hip_yaw: -0.0028, r_hip_roll: -0.0524, r_hip_pitch: 0.4204, r_knee: 0.7666, r_ankle_pitch: 0.2928,
    r_ankle_roll: 0.0596}
- beat: 5.375
  pose: {head_pan: 0.0096, head_tilt: -0.2468, l_shoulder_pitch: -0.1373, l_shoulder_roll: 0.2608, l_elbow: 1.5772, r_shoulder_pitch: -0.2057, r_shoulder_roll: -0.246, r_elbow: 1.575, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0772, l_hip_pitch: 0.057, l_knee: 0.6664, l_ankle_pitch: 0.557, l_ankle_roll: -0.0688, r_hip_yaw: -0.0016, r_hip_roll: -0.0507, r_hip_pitch: 0.4209, r_knee: 0.7652, r_ankle_pitch: 0.292,
    r_ankle_roll: 0.0592}
- beat: 5.5
  pose: {head_pan: 0.0111, head_tilt: -0.2526, l_shoulder_pitch: -0.1415, l_shoulder_roll: 0.261, l_elbow: 1.5968, r_shoulder_pitch: -0.2218, r_shoulder_roll: -0.2498, r_elbow: 1.6013, l_hip_yaw: -0.0068,
    l_hip_roll: 0.0788, l_hip_pitch: 0.0582, l_knee: 0.6667, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0693, r_hip_yaw: -0.0002, r_hip_roll: -0.049, r_hip_pitch: 0.4219, r_knee: 0.7639, r_ankle_pitch: 0.2908,
    r_ankle_roll: 0.0587}
- beat: 5.625
  pose: {head_pan: 0.0116, head_tilt: -0.2545, l_shoulder_pitch: -0.1427, l_shoulder_roll: 0.2627, l_elbow: 1.614, r_shoulder_pitch: -0.2273, r_shoulder_roll: -0.2462, r_elbow: 1.6157, l_hip_yaw: -0.0045,
    l_hip_roll: 0.0806, l_hip_pitch: 0.061, l_knee: 0.6671, l_ankle_pitch: 0.5569, l_ankle_roll: -0.07, r_hip_yaw: 0.0018, r_hip_roll: -0.0472, r_hip_pitch: 0.4242, r_knee: 0.7616, r_ankle_pitch: 0.2885,
    r_ankle_roll: 0.0579}
- beat: 5.75
  pose: {head_pan: 0.0116, head_tilt: -0.2544, l_shoulder_pitch: -0.1433, l_shoulder_roll: 0.2638, l_elbow: 1.6271, r_shoulder_pitch: -0.2242, r_shoulder_roll: -0.241, r_elbow: 1.6212, l_hip_yaw: -0.0011,
    l_hip_roll: 0.0822, l_hip_pitch: 0.0631, l_knee: 0.6673, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0706, r_hip_yaw: 0.005, r_hip_roll: -0.0456, r_hip_pitch: 0.4264, r_knee: 0.7599, r_ankle_pitch: 0.2861,
    r_ankle_roll: 0.0573}
- beat: 5.875
  pose: {head_pan: 0.0116, head_tilt: -0.2541, l_shoulder_pitch: -0.1424, l_shoulder_roll: 0.2644, l_elbow: 1.6335, r_shoulder_pitch: -0.219, r_shoulder_roll: -0.2389, r_elbow: 1.6225, l_hip_yaw: 0.0013,
    l_hip_roll: 0.083, l_hip_pitch: 0.064, l_knee: 0.6675, l_ankle_pitch: 0.5568, l_ankle_roll: -0.071, r_hip_yaw: 0.0073, r_hip_roll: -0.0448, r_hip_pitch: 0.4277, r_knee: 0.759, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.057}
- beat: 6
  pose: {head_pan: 0.0116, head_tilt: -0.2539, l_shoulder_pitch: -0.1413, l_shoulder_roll: 0.2647, l_elbow: 1.6363, r_shoulder_pitch: -0.2149, r_shoulder_roll: -0.2385, r_elbow: 1.6226, l_hip_yaw: 0.0027,
    l_hip_roll: 0.0834, l_hip_pitch: 0.0645, l_knee: 0.6676, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0711, r_hip_yaw: 0.0086, r_hip_roll: -0.0444, r_hip_pitch: 0.4284, r_knee: 0.7585, r_ankle_pitch: 0.2839,
    r_ankle_roll: 0.0569}
- beat: 6.125
  pose: {head_pan: 0.0115, head_tilt: -0.2536, l_shoulder_pitch: -0.1392, l_shoulder_roll: 0.2651, l_elbow: 1.6379, r_shoulder_pitch: -0.2096, r_shoulder_roll: -0.2392, r_elbow: 1.6221, l_hip_yaw: 0.0037,
    l_hip_roll: 0.0837, l_hip_pitch: 0.0651, l_knee: 0.6678, l_ankle_pitch: 0.5567, l_ankle_roll: -0.0712, r_hip_yaw: 0.0096, r_hip_roll: -0.0442, r_hip_pitch: 0.429, r_knee: 0.758, r_ankle_pitch: 0.2832,
    r_ankle_roll: 0.0568}
- beat: 6.25
  pose: {head_pan: 0.0115, head_tilt: -0.2531, l_shoulder_pitch: -0.1347, l_shoulder_roll: 0.2663, l_elbow: 1.6396, r_shoulder_pitch: -0.1999, r_shoulder_roll: -0.2416, r_elbow: 1.6208, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0838, l_hip_pitch: 0.066, l_knee: 0.6679, l_ankle_pitch: 0.5565, l_ankle_roll: -0.0712, r_hip_yaw: 0.011, r_hip_roll: -0.044, r_hip_pitch: 0.43, r_knee: 0.7573, r_ankle_pitch: 0.282, r_ankle_roll: 0.0568}
- beat: 6.375
  pose: {head_pan: 0.0116, head_tilt: -0.2524, l_shoulder_pitch: -0.1267, l_shoulder_roll: 0.2686, l_elbow: 1.6409, r_shoulder_pitch: -0.1848, r_shoulder_roll: -0.2471, r_elbow: 1.6193, l_hip_yaw: 0.0061,
    l_hip_roll: 0.0833, l_hip_pitch: 0.0675, l_knee: 0.6681, l_ankle_pitch: 0.5558, l_ankle_roll: -0.071, r_hip_yaw: 0.0118, r_hip_roll: -0.0446, r_hip_pitch: 0.4314, r_knee: 0.7566, r_ankle_pitch: 0.2806,
    r_ankle_roll: 0.057}
- beat: 6.5
  pose: {head_pan: 0.012, head_tilt: -0.2512, l_shoulder_pitch: -0.1206, l_shoulder_roll: 0.2697, l_elbow: 1.6432, r_shoulder_pitch: -0.1744, r_shoulder_roll: -0.2511, r_elbow: 1.6207, l_hip_yaw: 0.005,
    l_hip_roll: 0.0815, l_hip_pitch: 0.0697, l_knee: 0.6678, l_ankle_pitch: 0.5545, l_ankle_roll: -0.0703, r_hip_yaw: 0.0105, r_hip_roll: -0.0463, r_hip_pitch: 0.433, r_knee: 0.7561, r_ankle_pitch: 0.2797,
    r_ankle_roll: 0.0576}
- beat: 6.625
  pose: {head_pan: 0.0122, head_tilt: -0.2497, l_shoulder_pitch: -0.116, l_shoulder_roll: 0.2677, l_elbow: 1.6441, r_shoulder_pitch: -0.1695, r_shoulder_roll: -0.2496, r_elbow: 1.6214, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0793, l_hip_pitch: 0.0725, l_knee: 0.6673, l_ankle_pitch: 0.5528, l_ankle_roll: -0.0695, r_hip_yaw: 0.0078, r_hip_roll: -0.0484, r_hip_pitch: 0.4347, r_knee: 0.7557, r_ankle_pitch: 0.279,
    r_ankle_roll: 0.0583}
- beat: 6.75
  pose: {head_pan: 0.0124, head_tilt: -0.2489, l_shoulder_pitch: -0.1114, l_shoulder_roll: 0.2663, l_elbow: 1.6441, r_shoulder_pitch: -0.1666, r_shoulder_roll: -0.2461, r_elbow: 1.6196, l_hip_yaw: 0.0006,
    l_hip_roll: 0.0776, l_hip_pitch: 0.0744, l_knee: 0.6669, l_ankle_pitch: 0.5515, l_ankle_roll: -0.069, r_hip_yaw: 0.0058, r_hip_roll: -0.0501, r_hip_pitch: 0.436, r_knee: 0.7556, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.0589}
- beat: 6.875
  pose: {head_pan: 0.0124, head_tilt: -0.2491, l_shoulder_pitch: -0.1084, l_shoulder_roll: 0.2654, l_elbow: 1.6439, r_shoulder_pitch: -0.1662, r_shoulder_roll: -0.2439, r_elbow: 1.6184, l_hip_yaw: -0.0005,
    l_hip_roll: 0.0766, l_hip_pitch: 0.0753, l_knee: 0.6666, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0686, r_hip_yaw: 0.0046, r_hip_roll: -0.0512, r_hip_pitch: 0.4367, r_knee: 0.7556, r_ankle_pitch: 0.2785,
    r_ankle_roll: 0.0592}
- beat: 7
  pose: {head_pan: 0.0123, head_tilt: -0.2495, l_shoulder_pitch: -0.1065, l_shoulder_roll: 0.2646, l_elbow: 1.6436, r_shoulder_pitch: -0.1667, r_shoulder_roll: -0.2429, r_elbow: 1.6177, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0759, l_hip_pitch: 0.0758, l_knee: 0.6664, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0684, r_hip_yaw: 0.0039, r_hip_roll: -0.0518, r_hip_pitch: 0.437, r_knee: 0.7557, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.0594}
- beat: 7.125
  pose: {head_pan: 0.0122, head_tilt: -0.2501, l_shoulder_pitch: -0.1043, l_shoulder_roll: 0.2637, l_elbow: 1.643, r_shoulder_pitch: -0.1679, r_shoulder_roll: -0.2425, r_elbow: 1.6174, l_hip_yaw: -0.0019,
    l_hip_roll: 0.0752, l_hip_pitch: 0.0761, l_knee: 0.6662, l_ankle_pitch: 0.55, l_ankle_roll: -0.0682, r_hip_yaw: 0.0033, r_hip_roll: -0.0525, r_hip_pitch: 0.4372, r_knee: 0.7558, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.0596}
- beat: 7.25
  pose: {head_pan: 0.0119, head_tilt: -0.2513, l_shoulder_pitch: -0.1003, l_shoulder_roll: 0.262, l_elbow: 1.6413, r_shoulder_pitch: -0.1703, r_shoulder_roll: -0.2425, r_elbow: 1.6172, l_hip_yaw: -0.0028,
    l_hip_roll: 0.074, l_hip_pitch: 0.0766, l_knee: 0.6658, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0677, r_hip_yaw: 0.0023, r_hip_roll: -0.0537, r_hip_pitch: 0.4377, r_knee: 0.7562, r_ankle_pitch: 0.2788,
    r_ankle_roll: 0.0601}
- beat: 7.375
  pose: {head_pan: 0.0113, head_tilt: -0.253, l_shoulder_pitch: -0.0938, l_shoulder_roll: 0.2592, l_elbow: 1.6376, r_shoulder_pitch: -0.1743, r_shoulder_roll: -0.244, r_elbow: 1.6184, l_hip_yaw: -0.0036,
    l_hip_roll: 0.072, l_hip_pitch: 0.0771, l_knee: 0.6651, l_ankle_pitch: 0.5486, l_ankle_roll: -0.067, r_hip_yaw: 0.0014, r_hip_roll: -0.0557, r_hip_pitch: 0.4385, r_knee: 0.7568, r_ankle_pitch: 0.279,
    r_ankle_roll: 0.0608}
- beat: 7.5
  pose: {head_pan: 0.0105, head_tilt: -0.2541, l_shoulder_pitch: -0.0884, l_shoulder_roll: 0.2558, l_elbow: 1.6339, r_shoulder_pitch: -0.1771, r_shoulder_roll: -0.2442, r_elbow: 1.6215, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0779, l_knee: 0.6645, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0664, r_hip_yaw: 0.0012, r_hip_roll: -0.0574, r_hip_pitch: 0.4396, r_knee: 0.7571, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0614}
- beat: 7.625
  pose: {head_pan: 0.0096, head_tilt: -0.2553, l_shoulder_pitch: -0.0863, l_shoulder_roll: 0.2527, l_elbow: 1.6328, r_shoulder_pitch: -0.1764, r_shoulder_roll: -0.2402, r_elbow: 1.6223, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0701, l_hip_pitch: 0.0788, l_knee: 0.6644, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0663, r_hip_yaw: 0.0011, r_hip_roll: -0.0576, r_hip_pitch: 0.4404, r_knee: 0.7568, r_ankle_pitch: 0.2783,
    r_ankle_roll: 0.0615}
- beat: 7.75
  pose: {head_pan: 0.009, head_tilt: -0.2561, l_shoulder_pitch: -0.0848, l_shoulder_roll: 0.2517, l_elbow: 1.6321, r_shoulder_pitch: -0.1723, r_shoulder_roll: -0.2375, r_elbow: 1.6213, l_hip_yaw: -0.0035,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0796, l_knee: 0.6646, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0664, r_hip_yaw: 0.0014, r_hip_roll: -0.0574, r_hip_pitch: 0.4409, r_knee: 0.7563, r_ankle_pitch: 0.2777,
    r_ankle_roll: 0.0614}
- beat: 7.875
  pose: {head_pan: 0.0088, head_tilt: -0.2565, l_shoulder_pitch: -0.083, l_shoulder_roll: 0.2516, l_elbow: 1.6312, r_shoulder_pitch: -0.168, r_shoulder_roll: -0.2368, r_elbow: 1.6202, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0704, l_hip_pitch: 0.0801, l_knee: 0.6647, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0664, r_hip_yaw: 0.0015, r_hip_roll: -0.0573, r_hip_pitch: 0.4413, r_knee: 0.7559, r_ankle_pitch: 0.2772,
    r_ankle_roll: 0.0613}
- beat: 8
  pose: {head_pan: 0.0087, head_tilt: -0.2567, l_shoulder_pitch: -0.0817, l_shoulder_roll: 0.2517, l_elbow: 1.6305, r_shoulder_pitch: -0.1649, r_shoulder_roll: -0.2367, r_elbow: 1.6194, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0704, l_hip_pitch: 0.0804, l_knee: 0.6648, l_ankle_pitch: 0.547, l_ankle_roll: -0.0664, r_hip_yaw: 0.0016, r_hip_roll: -0.0573, r_hip_pitch: 0.4415, r_knee: 0.7557, r_ankle_pitch: 0.2769,
    r_ankle_roll: 0.0613}
- beat: 8.125
  pose: {head_pan: 0.0088, head_tilt: -0.2569, l_shoulder_pitch: -0.0803, l_shoulder_roll: 0.252, l_elbow: 1.6297, r_shoulder_pitch: -0.1617, r_shoulder_roll: -0.2367, r_elbow: 1.6183, l_hip_yaw: -0.0032,
    l_hip_roll: 0.0704, l_hip_pitch: 0.0808, l_knee: 0.6648, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0664, r_hip_yaw: 0.0015, r_hip_roll: -0.0573, r_hip_pitch: 0.4417, r_knee: 0.7555, r_ankle_pitch: 0.2767,
    r_ankle_roll: 0.0613}
- beat: 8.25
  pose: {head_pan: 0.009, head_tilt: -0.2573, l_shoulder_pitch: -0.0779, l_shoulder_roll: 0.2529, l_elbow: 1.6285, r_shoulder_pitch: -0.1565, r_shoulder_roll: -0.2365, r_elbow: 1.6163, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0813, l_knee: 0.6649, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0664, r_hip_yaw: 0.0014, r_hip_roll: -0.0574, r_hip_pitch: 0.442, r_knee: 0.7553, r_ankle_pitch: 0.2763,
    r_ankle_roll: 0.0613}
- beat: 8.375
  pose: {head_pan: 0.0098, head_tilt: -0.258, l_shoulder_pitch: -0.0758, l_shoulder_roll: 0.2549, l_elbow: 1.6274, r_shoulder_pitch: -0.1501, r_shoulder_roll: -0.2349, r_elbow: 1.6119, l_hip_yaw: -0.003,
    l_hip_roll: 0.0696, l_hip_pitch: 0.0818, l_knee: 0.6647, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0662, r_hip_yaw: 0.0017, r_hip_roll: -0.058, r_hip_pitch: 0.4427, r_knee: 0.7553, r_ankle_pitch: 0.2759,
    r_ankle_roll: 0.0615}
- beat: 8.5
  pose: {head_pan: 0.0114, head_tilt: -0.2595, l_shoulder_pitch: -0.0767, l_shoulder_roll: 0.2575, l_elbow: 1.6282, r_shoulder_pitch: -0.1454, r_shoulder_roll: -0.2317, r_elbow: 1.606, l_hip_yaw: -0.0011,
    l_hip_roll: 0.0684, l_hip_pitch: 0.0809, l_knee: 0.664, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0659, r_hip_yaw: 0.0036, r_hip_roll: -0.0593, r_hip_pitch: 0.4434, r_knee: 0.7564, r_ankle_pitch: 0.2761,
    r_ankle_roll: 0.0618}
- beat: 8.625
  pose: {head_pan: 0.0122, head_tilt: -0.261, l_shoulder_pitch: -0.0785, l_shoulder_roll: 0.2602, l_elbow: 1.6314, r_shoulder_pitch: -0.1442, r_shoulder_roll: -0.2299, r_elbow: 1.6073, l_hip_yaw: 0.0005,
    l_hip_roll: 0.0677, l_hip_pitch: 0.0795, l_knee: 0.6634, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0658, r_hip_yaw: 0.0053, r_hip_roll: -0.06, r_hip_pitch: 0.4434, r_knee: 0.7575, r_ankle_pitch: 0.2766,
    r_ankle_roll: 0.062}
- beat: 8.75
  pose: {head_pan: 0.0125, head_tilt: -0.2617, l_shoulder_pitch: -0.0807, l_shoulder_roll: 0.2623, l_elbow: 1.6351, r_shoulder_pitch: -0.1452, r_shoulder_roll: -0.2302, r_elbow: 1.614, l_hip_yaw: 0.0017,
    l_hip_roll: 0.0672, l_hip_pitch: 0.0783, l_knee: 0.663, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0656, r_hip_yaw: 0.0065, r_hip_roll: -0.0605, r_hip_pitch: 0.4433, r_knee: 0.7584, r_ankle_pitch: 0.2771,
    r_ankle_roll: 0.0622}
- beat: 8.875
  pose: {head_pan: 0.0127, head_tilt: -0.262, l_shoulder_pitch: -0.0823, l_shoulder_roll: 0.2636, l_elbow: 1.6375, r_shoulder_pitch: -0.1462, r_shoulder_roll: -0.2306, r_elbow: 1.619, l_hip_yaw: 0.0026,
    l_hip_roll: 0.0669, l_hip_pitch: 0.0774, l_knee: 0.6627, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0655, r_hip_yaw: 0.0075, r_hip_roll: -0.0608, r_hip_pitch: 0.4432, r_knee: 0.759, r_ankle_pitch: 0.2775,
    r_ankle_roll: 0.0623}
- beat: 9
  pose: {head_pan: 0.0128, head_tilt: -0.2621, l_shoulder_pitch: -0.0833, l_shoulder_roll: 0.2644, l_elbow: 1.6388, r_shoulder_pitch: -0.1469, r_shoulder_roll: -0.2309, r_elbow: 1.6218, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0667, l_hip_pitch: 0.0769, l_knee: 0.6626, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0655, r_hip_yaw: 0.008, r_hip_roll: -0.061, r_hip_pitch: 0.4431, r_knee: 0.7594, r_ankle_pitch: 0.2777,
    r_ankle_roll: 0.0623}
- beat: 9.125
  pose: {head_pan: 0.0128, head_tilt: -0.2622, l_shoulder_pitch: -0.0839, l_shoulder_roll: 0.2652, l_elbow: 1.6398, r_shoulder_pitch: -0.1477, r_shoulder_roll: -0.231, r_elbow: 1.6242, l_hip_yaw: 0.0034,
    l_hip_roll: 0.0665, l_hip_pitch: 0.0764, l_knee: 0.6624, l_ankle_pitch: 0.5472, l_ankle_roll: -0.0654, r_hip_yaw: 0.0083, r_hip_roll: -0.0612, r_hip_pitch: 0.443, r_knee: 0.7598, r_ankle_pitch: 0.278,
    r_ankle_roll: 0.0624}
- beat: 9.25
  pose: {head_pan: 0.0128, head_tilt: -0.2626, l_shoulder_pitch: -0.0843, l_shoulder_roll: 0.2668, l_elbow: 1.6409, r_shoulder_pitch: -0.1494, r_shoulder_roll: -0.231, r_elbow: 1.6275, l_hip_yaw: 0.0035,
    l_hip_roll: 0.0662, l_hip_pitch: 0.0755, l_knee: 0.6622, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0654, r_hip_yaw: 0.0085, r_hip_roll: -0.0615, r_hip_pitch: 0.4425, r_knee: 0.7604, r_ankle_pitch: 0.2786,
    r_ankle_roll: 0.0625}
- beat: 9.375
  pose: {head_pan: 0.0124, head_tilt: -0.2635, l_shoulder_pitch: -0.0828, l_shoulder_roll: 0.2694, l_elbow: 1.6405, r_shoulder_pitch: -0.1522, r_shoulder_roll: -0.2301, r_elbow: 1.631, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0658, l_hip_pitch: 0.0741, l_knee: 0.6621, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0653, r_hip_yaw: 0.0077, r_hip_roll: -0.0619, r_hip_pitch: 0.4414, r_knee: 0.7615, r_ankle_pitch: 0.2798,
    r_ankle_roll: 0.0625}
- beat: 9.5
  pose: {head_pan: 0.0117, head_tilt: -0.2648, l_shoulder_pitch: -0.0795, l_shoulder_roll: 0.2723, l_elbow: 1.6382, r_shoulder_pitch: -0.156, r_shoulder_roll: -0.2286, r_elbow: 1.6346, l_hip_yaw: 0.0004,
    l_hip_roll: 0.0656, l_hip_pitch: 0.0725, l_knee: 0.6621, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0653, r_hip_yaw: 0.0057, r_hip_roll: -0.0621, r_hip_pitch: 0.4397, r_knee: 0.7625, r_ankle_pitch: 0.2813,
    r_ankle_roll: 0.0625}
- beat: 9.625
  pose: {head_pan: 0.0113, head_tilt: -0.2652, l_shoulder_pitch: -0.0788, l_shoulder_roll: 0.2744, l_elbow: 1.6398, r_shoulder_pitch: -0.1586, r_shoulder_roll: -0.2274, r_elbow: 1.6377, l_hip_yaw: -0.0006,
    l_hip_roll: 0.0655, l_hip_pitch: 0.071, l_knee: 0.662, l_ankle_pitch: 0.5483, l_ankle_roll: -0.0653, r_hip_yaw: 0.0048, r_hip_roll: -0.0623, r_hip_pitch: 0.4383, r_knee: 0.7635, r_ankle_pitch: 0.2825,
    r_ankle_roll: 0.0625}
- beat: 9.75
  pose: {head_pan: 0.0113, head_tilt: -0.2651, l_shoulder_pitch: -0.0801, l_shoulder_roll: 0.2757, l_elbow: 1.6437, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.226, r_elbow: 1.6377, l_hip_yaw: -0.0001,
    l_hip_roll: 0.0652, l_hip_pitch: 0.0694, l_knee: 0.6618, l_ankle_pitch: 0.5488, l_ankle_roll: -0.0653, r_hip_yaw: 0.0055, r_hip_roll: -0.0625, r_hip_pitch: 0.4375, r_knee: 0.7645, r_ankle_pitch: 0.2833,
    r_ankle_roll: 0.0626}
- beat: 9.875
  pose: {head_pan: 0.0115, head_tilt: -0.2649, l_shoulder_pitch: -0.0809, l_shoulder_roll: 0.2763, l_elbow: 1.6465, r_shoulder_pitch: -0.1585, r_shoulder_roll: -0.2247, r_elbow: 1.6367, l_hip_yaw: 0.0006,
    l_hip_roll: 0.065, l_hip_pitch: 0.0683, l_knee: 0.6616, l_ankle_pitch: 0.5491, l_ankle_roll: -0.0652, r_hip_yaw: 0.0062, r_hip_roll: -0.0628, r_hip_pitch: 0.4372, r_knee: 0.7651, r_ankle_pitch: 0.2838,
    r_ankle_roll: 0.0627}
- beat: 10
  pose: {head_pan: 0.0116, head_tilt: -0.2647, l_shoulder_pitch: -0.0813, l_shoulder_roll: 0.2766, l_elbow: 1.648, r_shoulder_pitch: -0.158, r_shoulder_roll: -0.2238, r_elbow: 1.636, l_hip_yaw: 0.001, l_hip_roll: 0.0649,
    l_hip_pitch: 0.0677, l_knee: 0.6615, l_ankle_pitch: 0.5493, l_ankle_roll: -0.0652, r_hip_yaw: 0.0067, r_hip_roll: -0.0629, r_hip_pitch: 0.437, r_knee: 0.7655, r_ankle_pitch: 0.2841, r_ankle_roll: 0.0627}
- beat: 10.125
  pose: {head_pan: 0.0117, head_tilt: -0.2646, l_shoulder_pitch: -0.0813, l_shoulder_roll: 0.277, l_elbow: 1.6493, r_shoulder_pitch: -0.1568, r_shoulder_roll: -0.2226, r_elbow: 1.6347, l_hip_yaw: 0.0014,
    l_hip_roll: 0.0647, l_hip_pitch: 0.0672, l_knee: 0.6614, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0652, r_hip_yaw: 0.0072, r_hip_roll: -0.063, r_hip_pitch: 0.4368, r_knee: 0.7659, r_ankle_pitch: 0.2843,
    r_ankle_roll: 0.0627}
- beat: 10.25
  pose: {head_pan: 0.0119, head_tilt: -0.2645, l_shoulder_pitch: -0.0811, l_shoulder_roll: 0.2775, l_elbow: 1.6511, r_shoulder_pitch: -0.1539, r_shoulder_roll: -0.2201, r_elbow: 1.6313, l_hip_yaw: 0.002,
    l_hip_roll: 0.0645, l_hip_pitch: 0.0663, l_knee: 0.6612, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0651, r_hip_yaw: 0.0078, r_hip_roll: -0.0633, r_hip_pitch: 0.4366, r_knee: 0.7665, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0628}
- beat: 10.375
  pose: {head_pan: 0.0122, head_tilt: -0.2648, l_shoulder_pitch: -0.08, l_shoulder_roll: 0.2785, l_elbow: 1.6526, r_shoulder_pitch: -0.146, r_shoulder_roll: -0.2149, r_elbow: 1.6226, l_hip_yaw: 0.0026,
    l_hip_roll: 0.0641, l_hip_pitch: 0.0652, l_knee: 0.6611, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0651, r_hip_yaw: 0.0085, r_hip_roll: -0.0637, r_hip_pitch: 0.4361, r_knee: 0.7673, r_ankle_pitch: 0.2851,
    r_ankle_roll: 0.0628}
- beat: 10.5
  pose: {head_pan: 0.0125, head_tilt: -0.2659, l_shoulder_pitch: -0.0801, l_shoulder_roll: 0.2798, l_elbow: 1.6532, r_shoulder_pitch: -0.1366, r_shoulder_roll: -0.209, r_elbow: 1.6114, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0636, l_hip_pitch: 0.0639, l_knee: 0.6609, l_ankle_pitch: 0.55, l_ankle_roll: -0.065, r_hip_yaw: 0.0085, r_hip_roll: -0.0642, r_hip_pitch: 0.4354, r_knee: 0.7683, r_ankle_pitch: 0.2858,
    r_ankle_roll: 0.0629}
- beat: 10.625
  pose: {head_pan: 0.0123, head_tilt: -0.2672, l_shoulder_pitch: -0.0837, l_shoulder_roll: 0.2807, l_elbow: 1.6544, r_shoulder_pitch: -0.1368, r_shoulder_roll: -0.2084, r_elbow: 1.6093, l_hip_yaw: 0.0007,
    l_hip_roll: 0.0632, l_hip_pitch: 0.0626, l_knee: 0.6609, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0649, r_hip_yaw: 0.0069, r_hip_roll: -0.0646, r_hip_pitch: 0.434, r_knee: 0.7692, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.0631}
- beat: 10.75
  pose: {head_pan: 0.0118, head_tilt: -0.2679, l_shoulder_pitch: -0.0874, l_shoulder_roll: 0.2811, l_elbow: 1.6558, r_shoulder_pitch: -0.142, r_shoulder_roll: -0.2111, r_elbow: 1.6136, l_hip_yaw: -0.0011,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0618, l_knee: 0.6609, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0648, r_hip_yaw: 0.0051, r_hip_roll: -0.0647, r_hip_pitch: 0.4328, r_knee: 0.7697, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0631}
- beat: 10.875
  pose: {head_pan: 0.0115, head_tilt: -0.2682, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.2812, l_elbow: 1.6567, r_shoulder_pitch: -0.1459, r_shoulder_roll: -0.2133, r_elbow: 1.6177, l_hip_yaw: -0.0021,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0615, l_knee: 0.6609, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0648, r_hip_yaw: 0.0042, r_hip_roll: -0.0647, r_hip_pitch: 0.4322, r_knee: 0.7699, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0632}
- beat: 11
  pose: {head_pan: 0.0113, head_tilt: -0.2683, l_shoulder_pitch: -0.0899, l_shoulder_roll: 0.2813, l_elbow: 1.6571, r_shoulder_pitch: -0.1481, r_shoulder_roll: -0.2147, r_elbow: 1.6204, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0614, l_knee: 0.661, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0648, r_hip_yaw: 0.0037, r_hip_roll: -0.0647, r_hip_pitch: 0.4319, r_knee: 0.77, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0632}
- beat: 11.125
  pose: {head_pan: 0.0112, head_tilt: -0.2683, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.2813, l_elbow: 1.6575, r_shoulder_pitch: -0.1501, r_shoulder_roll: -0.2163, r_elbow: 1.6232, l_hip_yaw: -0.0029,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0612, l_knee: 0.661, l_ankle_pitch: 0.5506, l_ankle_roll: -0.0647, r_hip_yaw: 0.0033, r_hip_roll: -0.0647, r_hip_pitch: 0.4317, r_knee: 0.77, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0632}
- beat: 11.25
  pose: {head_pan: 0.011, head_tilt: -0.2685, l_shoulder_pitch: -0.0907, l_shoulder_roll: 0.2814, l_elbow: 1.658, r_shoulder_pitch: -0.153, r_shoulder_roll: -0.219, r_elbow: 1.628, l_hip_yaw: -0.0034, l_hip_roll: 0.0631,
    l_hip_pitch: 0.061, l_knee: 0.661, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0647, r_hip_yaw: 0.0029, r_hip_roll: -0.0647, r_hip_pitch: 0.4313, r_knee: 0.7701, r_ankle_pitch: 0.2895, r_ankle_roll: 0.0632}
- beat: 11.375
  pose: {head_pan: 0.0109, head_tilt: -0.2687, l_shoulder_pitch: -0.0905, l_shoulder_roll: 0.2816, l_elbow: 1.6586, r_shoulder_pitch: -0.1555, r_shoulder_roll: -0.2233, r_elbow: 1.6341, l_hip_yaw: -0.0038,
    l_hip_roll: 0.063, l_hip_pitch: 0.0606, l_knee: 0.661, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0646, r_hip_yaw: 0.0025, r_hip_roll: -0.0648, r_hip_pitch: 0.4309, r_knee: 0.7703, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0633}
- beat: 11.5
  pose: {head_pan: 0.0108, head_tilt: -0.269, l_shoulder_pitch: -0.0893, l_shoulder_roll: 0.2818, l_elbow: 1.6592, r_shoulder_pitch: -0.1551, r_shoulder_roll: -0.226, r_elbow: 1.6373, l_hip_yaw: -0.004,
    l_hip_roll: 0.0627, l_hip_pitch: 0.0598, l_knee: 0.661, l_ankle_pitch: 0.551, l_ankle_roll: -0.0645, r_hip_yaw: 0.0024, r_hip_roll: -0.0651, r_hip_pitch: 0.4303, r_knee: 0.7708, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.0635}
- beat: 11.625
  pose: {head_pan: 0.0109, head_tilt: -0.2692, l_shoulder_pitch: -0.0875, l_shoulder_roll: 0.2822, l_elbow: 1.6596, r_shoulder_pitch: -0.1542, r_shoulder_roll: -0.2258, r_elbow: 1.6403, l_hip_yaw: -0.0042,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0593, l_knee: 0.6609, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0644, r_hip_yaw: 0.0022, r_hip_roll: -0.0655, r_hip_pitch: 0.4299, r_knee: 0.7713, r_ankle_pitch: 0.2907,
    r_ankle_roll: 0.0636}
- beat: 11.75
  pose: {head_pan: 0.0108, head_tilt: -0.2694, l_shoulder_pitch: -0.0861, l_shoulder_roll: 0.2829, l_elbow: 1.6597, r_shoulder_pitch: -0.153, r_shoulder_roll: -0.2252, r_elbow: 1.6446, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0622, l_hip_pitch: 0.0591, l_knee: 0.6609, l_ankle_pitch: 0.551, l_ankle_roll: -0.0644, r_hip_yaw: 0.0018, r_hip_roll: -0.0656, r_hip_pitch: 0.4297, r_knee: 0.7715, r_ankle_pitch: 0.291,
    r_ankle_roll: 0.0636}
- beat: 11.875
  pose: {head_pan: 0.0107, head_tilt: -0.2697, l_shoulder_pitch: -0.0855, l_shoulder_roll: 0.2835, l_elbow: 1.6603, r_shoulder_pitch: -0.1519, r_shoulder_roll: -0.2246, r_elbow: 1.6488, l_hip_yaw: -0.0051,
    l_hip_roll: 0.0621, l_hip_pitch: 0.0591, l_knee: 0.6609, l_ankle_pitch: 0.551, l_ankle_roll: -0.0644, r_hip_yaw: 0.0014, r_hip_roll: -0.0657, r_hip_pitch: 0.4296, r_knee: 0.7715, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0636}
- beat: 12
  pose: {head_pan: 0.0106, head_tilt: -0.2698, l_shoulder_pitch: -0.0853, l_shoulder_roll: 0.2838, l_elbow: 1.6609, r_shoulder_pitch: -0.1513, r_shoulder_roll: -0.2242, r_elbow: 1.6519, l_hip_yaw: -0.0053,
    l_hip_roll: 0.0621, l_hip_pitch: 0.0591, l_knee: 0.661, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0644, r_hip_yaw: 0.0012, r_hip_roll: -0.0657, r_hip_pitch: 0.4295, r_knee: 0.7716, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0636}
- beat: 12.125
  pose: {head_pan: 0.0105, head_tilt: -0.2699, l_shoulder_pitch: -0.0851, l_shoulder_roll: 0.2843, l_elbow: 1.6625, r_shoulder_pitch: -0.1509, r_shoulder_roll: -0.2235, r_elbow: 1.656, l_hip_yaw: -0.0054,
    l_hip_roll: 0.0622, l_hip_pitch: 0.059, l_knee: 0.661, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0644, r_hip_yaw: 0.0011, r_hip_roll: -0.0656, r_hip_pitch: 0.4294, r_knee: 0.7716, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0636}
- beat: 12.25
  pose: {head_pan: 0.0104, head_tilt: -0.2701, l_shoulder_pitch: -0.0845, l_shoulder_roll: 0.2851, l_elbow: 1.6666, r_shoulder_pitch: -0.1504, r_shoulder_roll: -0.2223, r_elbow: 1.6638, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0623, l_hip_pitch: 0.059, l_knee: 0.661, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0645, r_hip_yaw: 0.0009, r_hip_roll: -0.0655, r_hip_pitch: 0.4293, r_knee: 0.7715, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0635}
- beat: 12.375
  pose: {head_pan: 0.0101, head_tilt: -0.2705, l_shoulder_pitch: -0.0828, l_shoulder_roll: 0.2868, l_elbow: 1.6782, r_shoulder_pitch: -0.1491, r_shoulder_roll: -0.2201, r_elbow: 1.6778, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0626, l_hip_pitch: 0.059, l_knee: 0.6612, l_ankle_pitch: 0.551, l_ankle_roll: -0.0646, r_hip_yaw: 0.0008, r_hip_roll: -0.0652, r_hip_pitch: 0.4292, r_knee: 0.7715, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0633}
- beat: 12.5
  pose: {head_pan: 0.0096, head_tilt: -0.2713, l_shoulder_pitch: -0.0812, l_shoulder_roll: 0.2893, l_elbow: 1.7034, r_shoulder_pitch: -0.1411, r_shoulder_roll: -0.2178, r_elbow: 1.6959, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0593, l_knee: 0.6615, l_ankle_pitch: 0.551, l_ankle_roll: -0.0648, r_hip_yaw: 0.0007, r_hip_roll: -0.0647, r_hip_pitch: 0.4291, r_knee: 0.7711, r_ankle_pitch: 0.2908,
    r_ankle_roll: 0.0631}
- beat: 12.625
  pose: {head_pan: 0.0089, head_tilt: -0.2726, l_shoulder_pitch: -0.0818, l_shoulder_roll: 0.2924, l_elbow: 1.7369, r_shoulder_pitch: -0.1233, r_shoulder_roll: -0.2203, r_elbow: 1.7178, l_hip_yaw: -0.0065,
    l_hip_roll: 0.0636, l_hip_pitch: 0.0602, l_knee: 0.662, l_ankle_pitch: 0.5507, l_ankle_roll: -0.065, r_hip_yaw: 0.0001, r_hip_roll: -0.0642, r_hip_pitch: 0.429, r_knee: 0.7703, r_ankle_pitch: 0.2901,
    r_ankle_roll: 0.063}
- beat: 12.75
  pose: {head_pan: 0.0083, head_tilt: -0.2743, l_shoulder_pitch: -0.081, l_shoulder_roll: 0.2961, l_elbow: 1.7705, r_shoulder_pitch: -0.109, r_shoulder_roll: -0.2251, r_elbow: 1.7493, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0638, l_hip_pitch: 0.0611, l_knee: 0.6625, l_ankle_pitch: 0.5504, l_ankle_roll: -0.065, r_hip_yaw: -0.0011, r_hip_roll: -0.0639, r_hip_pitch: 0.429, r_knee: 0.7696, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0629}
- beat: 12.875
  pose: {head_pan: 0.008, head_tilt: -0.2757, l_shoulder_pitch: -0.08, l_shoulder_roll: 0.2988, l_elbow: 1.7954, r_shoulder_pitch: -0.1012, r_shoulder_roll: -0.2275, r_elbow: 1.7764, l_hip_yaw: -0.0084,
    l_hip_roll: 0.0639, l_hip_pitch: 0.0616, l_knee: 0.6626, l_ankle_pitch: 0.5502, l_ankle_roll: -0.065, r_hip_yaw: -0.0019, r_hip_roll: -0.0639, r_hip_pitch: 0.429, r_knee: 0.7693, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0629}
- beat: 13
  pose: {head_pan: 0.0079, head_tilt: -0.2766, l_shoulder_pitch: -0.0795, l_shoulder_roll: 0.3004, l_elbow: 1.8112, r_shoulder_pitch: -0.0968, r_shoulder_roll: -0.2285, r_elbow: 1.7936, l_hip_yaw: -0.0088,
    l_hip_roll: 0.0638, l_hip_pitch: 0.0618, l_knee: 0.6627, l_ankle_pitch: 0.5501, l_ankle_roll: -0.065, r_hip_yaw: -0.0023, r_hip_roll: -0.0639, r_hip_pitch: 0.4289, r_knee: 0.7692, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0629}
- beat: 13.125
  pose: {head_pan: 0.0079, head_tilt: -0.2775, l_shoulder_pitch: -0.0793, l_shoulder_roll: 0.302, l_elbow: 1.8272, r_shoulder_pitch: -0.0922, r_shoulder_roll: -0.2289, r_elbow: 1.8093, l_hip_yaw: -0.0091,
    l_hip_roll: 0.0637, l_hip_pitch: 0.0619, l_knee: 0.6627, l_ankle_pitch: 0.55, l_ankle_roll: -0.065, r_hip_yaw: -0.0026, r_hip_roll: -0.0641, r_hip_pitch: 0.429, r_knee: 0.7692, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0629}
- beat: 13.25
  pose: {head_pan: 0.008, head_tilt: -0.279, l_shoulder_pitch: -0.0789, l_shoulder_roll: 0.3045, l_elbow: 1.8538, r_shoulder_pitch: -0.0842, r_shoulder_roll: -0.2291, r_elbow: 1.8321, l_hip_yaw: -0.0094,
    l_hip_roll: 0.0634, l_hip_pitch: 0.062, l_knee: 0.6626, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0649, r_hip_yaw: -0.0029, r_hip_roll: -0.0643, r_hip_pitch: 0.429, r_knee: 0.7692, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.063}
- beat: 13.375
  pose: {head_pan: 0.0085, head_tilt: -0.2814, l_shoulder_pitch: -0.0777, l_shoulder_roll: 0.3072, l_elbow: 1.8914, r_shoulder_pitch: -0.0736, r_shoulder_roll: -0.2291, r_elbow: 1.8563, l_hip_yaw: -0.0094,
    l_hip_roll: 0.0628, l_hip_pitch: 0.062, l_knee: 0.6625, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0647, r_hip_yaw: -0.003, r_hip_roll: -0.0649, r_hip_pitch: 0.4292, r_knee: 0.7695, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0632}
- beat: 13.5
  pose: {head_pan: 0.0092, head_tilt: -0.2843, l_shoulder_pitch: -0.0758, l_shoulder_roll: 0.3074, l_elbow: 1.9279, r_shoulder_pitch: -0.0683, r_shoulder_roll: -0.23, r_elbow: 1.879, l_hip_yaw: -0.0094,
    l_hip_roll: 0.062, l_hip_pitch: 0.0618, l_knee: 0.6621, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0644, r_hip_yaw: -0.0029, r_hip_roll: -0.0658, r_hip_pitch: 0.4294, r_knee: 0.77, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0636}
- beat: 13.625
  pose: {head_pan: 0.01, head_tilt: -0.2873, l_shoulder_pitch: -0.0768, l_shoulder_roll: 0.3049, l_elbow: 1.955, r_shoulder_pitch: -0.0652, r_shoulder_roll: -0.2319, r_elbow: 1.8999, l_hip_yaw: -0.0091,
    l_hip_roll: 0.0609, l_hip_pitch: 0.0614, l_knee: 0.6617, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0639, r_hip_yaw: -0.0026, r_hip_roll: -0.0668, r_hip_pitch: 0.4295, r_knee: 0.7706, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.064}
- beat: 13.75
  pose: {head_pan: 0.0107, head_tilt: -0.2892, l_shoulder_pitch: -0.0772, l_shoulder_roll: 0.303, l_elbow: 1.9702, r_shoulder_pitch: -0.0604, r_shoulder_roll: -0.2345, r_elbow: 1.9135, l_hip_yaw: -0.0089,
    l_hip_roll: 0.0602, l_hip_pitch: 0.0615, l_knee: 0.6614, l_ankle_pitch: 0.5492, l_ankle_roll: -0.0636, r_hip_yaw: -0.0024, r_hip_roll: -0.0676, r_hip_pitch: 0.4299, r_knee: 0.7709, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.0643}
- beat: 13.875
  pose: {head_pan: 0.011, head_tilt: -0.2901, l_shoulder_pitch: -0.076, l_shoulder_roll: 0.3028, l_elbow: 1.9774, r_shoulder_pitch: -0.0555, r_shoulder_roll: -0.2359, r_elbow: 1.9214, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0599, l_hip_pitch: 0.062, l_knee: 0.6614, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0635, r_hip_yaw: -0.0028, r_hip_roll: -0.0679, r_hip_pitch: 0.4303, r_knee: 0.7707, r_ankle_pitch: 0.29,
    r_ankle_roll: 0.0644}
- beat: 14
  pose: {head_pan: 0.011, head_tilt: -0.2905, l_shoulder_pitch: -0.0747, l_shoulder_roll: 0.3031, l_elbow: 1.981, r_shoulder_pitch: -0.052, r_shoulder_roll: -0.2364, r_elbow: 1.9258, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0626, l_knee: 0.6615, l_ankle_pitch: 0.5487, l_ankle_roll: -0.0635, r_hip_yaw: -0.0034, r_hip_roll: -0.068, r_hip_pitch: 0.4305, r_knee: 0.7704, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0645}
- beat: 14.125
  pose: {head_pan: 0.0108, head_tilt: -0.2907, l_shoulder_pitch: -0.0725, l_shoulder_roll: 0.3038, l_elbow: 1.9839, r_shoulder_pitch: -0.0484, r_shoulder_roll: -0.2363, r_elbow: 1.93, l_hip_yaw: -0.0109,
    l_hip_roll: 0.0599, l_hip_pitch: 0.0635, l_knee: 0.6617, l_ankle_pitch: 0.5483, l_ankle_roll: -0.0635, r_hip_yaw: -0.0045, r_hip_roll: -0.0679, r_hip_pitch: 0.4306, r_knee: 0.77, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0644}
- beat: 14.25
  pose: {head_pan: 0.0103, head_tilt: -0.2908, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.3053, l_elbow: 1.9884, r_shoulder_pitch: -0.0429, r_shoulder_roll: -0.2354, r_elbow: 1.9368, l_hip_yaw: -0.0133,
    l_hip_roll: 0.0601, l_hip_pitch: 0.0653, l_knee: 0.6621, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0636, r_hip_yaw: -0.007, r_hip_roll: -0.0676, r_hip_pitch: 0.4308, r_knee: 0.7689, r_ankle_pitch: 0.2889,
    r_ankle_roll: 0.0643}
- beat: 14.375
  pose: {head_pan: 0.009, head_tilt: -0.2908, l_shoulder_pitch: -0.058, l_shoulder_roll: 0.3083, l_elbow: 1.9942, r_shoulder_pitch: -0.0328, r_shoulder_roll: -0.2305, r_elbow: 1.9446, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0609, l_hip_pitch: 0.0686, l_knee: 0.663, l_ankle_pitch: 0.5464, l_ankle_roll: -0.064, r_hip_yaw: -0.0122, r_hip_roll: -0.0668, r_hip_pitch: 0.4308, r_knee: 0.767, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0639}
- beat: 14.5
  pose: {head_pan: 0.0071, head_tilt: -0.2923, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.313, l_elbow: 1.9983, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.208, r_elbow: 1.9333, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0726, l_knee: 0.6647, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0648, r_hip_yaw: -0.0194, r_hip_roll: -0.0655, r_hip_pitch: 0.4302, r_knee: 0.7645, r_ankle_pitch: 0.2868,
    r_ankle_roll: 0.0631}
- beat: 14.625
  pose: {head_pan: 0.0059, head_tilt: -0.2953, l_shoulder_pitch: -0.0296, l_shoulder_roll: 0.3177, l_elbow: 1.9995, r_shoulder_pitch: 0.0502, r_shoulder_roll: -0.1836, r_elbow: 1.9166, l_hip_yaw: -0.0311,
    l_hip_roll: 0.0632, l_hip_pitch: 0.0747, l_knee: 0.666, l_ankle_pitch: 0.5434, l_ankle_roll: -0.0655, r_hip_yaw: -0.025, r_hip_roll: -0.0645, r_hip_pitch: 0.429, r_knee: 0.7632, r_ankle_pitch: 0.2862,
    r_ankle_roll: 0.0624}
- beat: 14.75
  pose: {head_pan: 0.0058, head_tilt: -0.2978, l_shoulder_pitch: -0.0235, l_shoulder_roll: 0.3206, l_elbow: 2.0021, r_shoulder_pitch: 0.0508, r_shoulder_roll: -0.1828, r_elbow: 1.9212, l_hip_yaw: -0.0329,
    l_hip_roll: 0.0633, l_hip_pitch: 0.0742, l_knee: 0.6663, l_ankle_pitch: 0.5434, l_ankle_roll: -0.0656, r_hip_yaw: -0.0267, r_hip_roll: -0.0645, r_hip_pitch: 0.4279, r_knee: 0.7635, r_ankle_pitch: 0.2869,
    r_ankle_roll: 0.0624}
- beat: 14.875
  pose: {head_pan: 0.0059, head_tilt: -0.2993, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.3222, l_elbow: 2.0044, r_shoulder_pitch: 0.0381, r_shoulder_roll: -0.1891, r_elbow: 1.9302, l_hip_yaw: -0.0333,
    l_hip_roll: 0.0631, l_hip_pitch: 0.0733, l_knee: 0.6661, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0655, r_hip_yaw: -0.027, r_hip_roll: -0.0647, r_hip_pitch: 0.4272, r_knee: 0.764, r_ankle_pitch: 0.2878,
    r_ankle_roll: 0.0625}
- beat: 15
  pose: {head_pan: 0.006, head_tilt: -0.3001, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.323, l_elbow: 2.0057, r_shoulder_pitch: 0.0275, r_shoulder_roll: -0.1942, r_elbow: 1.9368, l_hip_yaw: -0.0334,
    l_hip_roll: 0.063, l_hip_pitch: 0.0725, l_knee: 0.666, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0654, r_hip_yaw: -0.027, r_hip_roll: -0.0648, r_hip_pitch: 0.4267, r_knee: 0.7644, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0626}
- beat: 15.125
  pose: {head_pan: 0.0062, head_tilt: -0.3009, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.3236, l_elbow: 2.0072, r_shoulder_pitch: 0.0137, r_shoulder_roll: -0.2005, r_elbow: 1.9445, l_hip_yaw: -0.0331,
    l_hip_roll: 0.0628, l_hip_pitch: 0.0716, l_knee: 0.6658, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0652, r_hip_yaw: -0.0268, r_hip_roll: -0.065, r_hip_pitch: 0.4262, r_knee: 0.765, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0627}
- beat: 15.25
  pose: {head_pan: 0.0066, head_tilt: -0.3021, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.3243, l_elbow: 2.0098, r_shoulder_pitch: -0.0119, r_shoulder_roll: -0.2118, r_elbow: 1.9587, l_hip_yaw: -0.0323,
    l_hip_roll: 0.0625, l_hip_pitch: 0.0699, l_knee: 0.6653, l_ankle_pitch: 0.5452, l_ankle_roll: -0.065, r_hip_yaw: -0.0259, r_hip_roll: -0.0653, r_hip_pitch: 0.4255, r_knee: 0.766, r_ankle_pitch: 0.2902,
    r_ankle_roll: 0.063}
- beat: 15.375
  pose: {head_pan: 0.0077, head_tilt: -0.3037, l_shoulder_pitch: -0.026, l_shoulder_roll: 0.3244, l_elbow: 2.015, r_shoulder_pitch: -0.0511, r_shoulder_roll: -0.2285, r_elbow: 1.9801, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0618, l_hip_pitch: 0.0668, l_knee: 0.6644, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0645, r_hip_yaw: -0.0233, r_hip_roll: -0.0661, r_hip_pitch: 0.4247, r_knee: 0.7678, r_ankle_pitch: 0.2919,
    r_ankle_roll: 0.0634}
- beat: 15.5
  pose: {head_pan: 0.0092, head_tilt: -0.305, l_shoulder_pitch: -0.0322, l_shoulder_roll: 0.3231, l_elbow: 2.0217, r_shoulder_pitch: -0.0725, r_shoulder_roll: -0.2379, r_elbow: 1.9906, l_hip_yaw: -0.0261,
    l_hip_roll: 0.061, l_hip_pitch: 0.0638, l_knee: 0.6635, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0641, r_hip_yaw: -0.0195, r_hip_roll: -0.0668, r_hip_pitch: 0.4244, r_knee: 0.7696, r_ankle_pitch: 0.2932,
    r_ankle_roll: 0.0639}
- beat: 15.625
  pose: {head_pan: 0.0105, head_tilt: -0.3053, l_shoulder_pitch: -0.0404, l_shoulder_roll: 0.3203, l_elbow: 2.0251, r_shoulder_pitch: -0.0757, r_shoulder_roll: -0.242, r_elbow: 1.9898, l_hip_yaw: -0.0227,
    l_hip_roll: 0.0604, l_hip_pitch: 0.0615, l_knee: 0.6628, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0638, r_hip_yaw: -0.0159, r_hip_roll: -0.0674, r_hip_pitch: 0.4244, r_knee: 0.771, r_ankle_pitch: 0.2938,
    r_ankle_roll: 0.0642}
- beat: 15.75
  pose: {head_pan: 0.0118, head_tilt: -0.3055, l_shoulder_pitch: -0.0539, l_shoulder_roll: 0.3159, l_elbow: 2.0205, r_shoulder_pitch: -0.0796, r_shoulder_roll: -0.2462, r_elbow: 1.9816, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0597, l_hip_pitch: 0.0589, l_knee: 0.6621, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0635, r_hip_yaw: -0.012, r_hip_roll: -0.0681, r_hip_pitch: 0.4244, r_knee: 0.7725, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0645}
- beat: 15.875
  pose: {head_pan: 0.0125, head_tilt: -0.3054, l_shoulder_pitch: -0.0641, l_shoulder_roll: 0.3129, l_elbow: 2.0101, r_shoulder_pitch: -0.0828, r_shoulder_roll: -0.2475, r_elbow: 1.9666, l_hip_yaw: -0.0163,
    l_hip_roll: 0.0594, l_hip_pitch: 0.0573, l_knee: 0.6617, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0633, r_hip_yaw: -0.0094, r_hip_roll: -0.0684, r_hip_pitch: 0.4244, r_knee: 0.7735, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0647}
- beat: 16
  pose: {head_pan: 0.0127, head_tilt: -0.3052, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.3112, l_elbow: 2.0007, r_shoulder_pitch: -0.0845, r_shoulder_roll: -0.2476, r_elbow: 1.9534, l_hip_yaw: -0.015,
    l_hip_roll: 0.0594, l_hip_pitch: 0.0566, l_knee: 0.6615, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0633, r_hip_yaw: -0.0081, r_hip_roll: -0.0685, r_hip_pitch: 0.4244, r_knee: 0.7739, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0647}
