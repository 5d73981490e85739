# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_073_076
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 73-76, amplitude 60%, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0136, head_tilt: -0.1401, l_shoulder_pitch: 0.4264, l_shoulder_roll: 0.27, l_elbow: 1.3692, r_shoulder_pitch: 0.0083, r_shoulder_roll: -0.2202, r_elbow: 0.3398, l_hip_yaw: 0.0056, l_hip_roll: -0.0194,
    l_hip_pitch: 0.1983, l_knee: 0.6879, l_ankle_pitch: 0.442, l_ankle_roll: 0.0003, r_hip_yaw: 0.0065, r_hip_roll: -0.0386, r_hip_pitch: 0.3155, r_knee: 0.749, r_ankle_pitch: 0.386, r_ankle_roll: 0.0195}
- beat: 0.125
  pose: {head_pan: 0.0135, head_tilt: -0.1396, l_shoulder_pitch: 0.4263, l_shoulder_roll: 0.2698, l_elbow: 1.3698, r_shoulder_pitch: 0.0074, r_shoulder_roll: -0.2198, r_elbow: 0.3406, l_hip_yaw: 0.004,
    l_hip_roll: -0.0195, l_hip_pitch: 0.1994, l_knee: 0.6878, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0003, r_hip_yaw: 0.0049, r_hip_roll: -0.0387, r_hip_pitch: 0.3158, r_knee: 0.7486, r_ankle_pitch: 0.3858,
    r_ankle_roll: 0.0195}
- beat: 0.25
  pose: {head_pan: 0.0133, head_tilt: -0.1387, l_shoulder_pitch: 0.4254, l_shoulder_roll: 0.2702, l_elbow: 1.3716, r_shoulder_pitch: 0.006, r_shoulder_roll: -0.2191, r_elbow: 0.3416, l_hip_yaw: 0.0016,
    l_hip_roll: -0.0194, l_hip_pitch: 0.2011, l_knee: 0.6878, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0003, r_hip_yaw: 0.0025, r_hip_roll: -0.0386, r_hip_pitch: 0.3164, r_knee: 0.748, r_ankle_pitch: 0.3855,
    r_ankle_roll: 0.0195}
- beat: 0.375
  pose: {head_pan: 0.013, head_tilt: -0.1378, l_shoulder_pitch: 0.4218, l_shoulder_roll: 0.2737, l_elbow: 1.3757, r_shoulder_pitch: 0.0053, r_shoulder_roll: -0.2185, r_elbow: 0.3421, l_hip_yaw: -0.0007,
    l_hip_roll: -0.0189, l_hip_pitch: 0.2031, l_knee: 0.688, l_ankle_pitch: 0.44, l_ankle_roll: 0.0, r_hip_yaw: 0.0001, r_hip_roll: -0.038, r_hip_pitch: 0.3169, r_knee: 0.747, r_ankle_pitch: 0.3851, r_ankle_roll: 0.0192}
- beat: 0.5
  pose: {head_pan: 0.0126, head_tilt: -0.1376, l_shoulder_pitch: 0.4133, l_shoulder_roll: 0.2783, l_elbow: 1.3853, r_shoulder_pitch: 0.0057, r_shoulder_roll: -0.2188, r_elbow: 0.3412, l_hip_yaw: -0.0021,
    l_hip_roll: -0.018, l_hip_pitch: 0.2037, l_knee: 0.6885, l_ankle_pitch: 0.44, l_ankle_roll: -0.0003, r_hip_yaw: -0.0012, r_hip_roll: -0.0372, r_hip_pitch: 0.3165, r_knee: 0.7463, r_ankle_pitch: 0.385,
    r_ankle_roll: 0.0189}
- beat: 0.625
  pose: {head_pan: 0.0121, head_tilt: -0.1374, l_shoulder_pitch: 0.4061, l_shoulder_roll: 0.2777, l_elbow: 1.3965, r_shoulder_pitch: 0.0046, r_shoulder_roll: -0.2193, r_elbow: 0.3421, l_hip_yaw: -0.0037,
    l_hip_roll: -0.0172, l_hip_pitch: 0.204, l_knee: 0.6891, l_ankle_pitch: 0.4403, l_ankle_roll: -0.0006, r_hip_yaw: -0.0028, r_hip_roll: -0.0363, r_hip_pitch: 0.3156, r_knee: 0.7457, r_ankle_pitch: 0.3852,
    r_ankle_roll: 0.0186}
- beat: 0.75
  pose: {head_pan: 0.0119, head_tilt: -0.1372, l_shoulder_pitch: 0.4052, l_shoulder_roll: 0.2765, l_elbow: 1.4023, r_shoulder_pitch: 0.0031, r_shoulder_roll: -0.2198, r_elbow: 0.3447, l_hip_yaw: -0.0041,
    l_hip_roll: -0.0167, l_hip_pitch: 0.2039, l_knee: 0.6895, l_ankle_pitch: 0.4406, l_ankle_roll: -0.0007, r_hip_yaw: -0.0033, r_hip_roll: -0.0359, r_hip_pitch: 0.315, r_knee: 0.7454, r_ankle_pitch: 0.3853,
    r_ankle_roll: 0.0185}
- beat: 0.875
  pose: {head_pan: 0.0118, head_tilt: -0.137, l_shoulder_pitch: 0.4056, l_shoulder_roll: 0.2761, l_elbow: 1.405, r_shoulder_pitch: 0.0024, r_shoulder_roll: -0.2202, r_elbow: 0.3466, l_hip_yaw: -0.0042,
    l_hip_roll: -0.0166, l_hip_pitch: 0.2038, l_knee: 0.6896, l_ankle_pitch: 0.4407, l_ankle_roll: -0.0007, r_hip_yaw: -0.0034, r_hip_roll: -0.0357, r_hip_pitch: 0.3148, r_knee: 0.7453, r_ankle_pitch: 0.3853,
    r_ankle_roll: 0.0185}
- beat: 1
  pose: {head_pan: 0.0117, head_tilt: -0.1368, l_shoulder_pitch: 0.4059, l_shoulder_roll: 0.2758, l_elbow: 1.4064, r_shoulder_pitch: 0.0021, r_shoulder_roll: -0.2205, r_elbow: 0.3476, l_hip_yaw: -0.0044,
    l_hip_roll: -0.0165, l_hip_pitch: 0.2038, l_knee: 0.6897, l_ankle_pitch: 0.4407, l_ankle_roll: -0.0007, r_hip_yaw: -0.0035, r_hip_roll: -0.0356, r_hip_pitch: 0.3147, r_knee: 0.7452, r_ankle_pitch: 0.3853,
    r_ankle_roll: 0.0185}
- beat: 1.125
  pose: {head_pan: 0.0116, head_tilt: -0.1366, l_shoulder_pitch: 0.4063, l_shoulder_roll: 0.2753, l_elbow: 1.4072, r_shoulder_pitch: 0.0019, r_shoulder_roll: -0.2208, r_elbow: 0.3486, l_hip_yaw: -0.0048,
    l_hip_roll: -0.0164, l_hip_pitch: 0.2038, l_knee: 0.6898, l_ankle_pitch: 0.4407, l_ankle_roll: -0.0007, r_hip_yaw: -0.0039, r_hip_roll: -0.0356, r_hip_pitch: 0.3145, r_knee: 0.7451, r_ankle_pitch: 0.3854,
    r_ankle_roll: 0.0185}
- beat: 1.25
  pose: {head_pan: 0.0115, head_tilt: -0.1361, l_shoulder_pitch: 0.4073, l_shoulder_roll: 0.2741, l_elbow: 1.4076, r_shoulder_pitch: 0.0015, r_shoulder_roll: -0.221, r_elbow: 0.3503, l_hip_yaw: -0.0058,
    l_hip_roll: -0.0164, l_hip_pitch: 0.2041, l_knee: 0.69, l_ankle_pitch: 0.4406, l_ankle_roll: -0.0007, r_hip_yaw: -0.0049, r_hip_roll: -0.0355, r_hip_pitch: 0.3142, r_knee: 0.745, r_ankle_pitch: 0.3855,
    r_ankle_roll: 0.0185}
- beat: 1.375
  pose: {head_pan: 0.0113, head_tilt: -0.1351, l_shoulder_pitch: 0.4094, l_shoulder_roll: 0.2716, l_elbow: 1.4062, r_shoulder_pitch: 0.0007, r_shoulder_roll: -0.221, r_elbow: 0.3527, l_hip_yaw: -0.0084,
    l_hip_roll: -0.0164, l_hip_pitch: 0.2048, l_knee: 0.6902, l_ankle_pitch: 0.4402, l_ankle_roll: -0.0007, r_hip_yaw: -0.0075, r_hip_roll: -0.0355, r_hip_pitch: 0.3137, r_knee: 0.7446, r_ankle_pitch: 0.3857,
    r_ankle_roll: 0.0185}
- beat: 1.5
  pose: {head_pan: 0.0111, head_tilt: -0.1329, l_shoulder_pitch: 0.4108, l_shoulder_roll: 0.2696, l_elbow: 1.4049, r_shoulder_pitch: -0.0006, r_shoulder_roll: -0.2204, r_elbow: 0.3542, l_hip_yaw: -0.0132,
    l_hip_roll: -0.0167, l_hip_pitch: 0.2066, l_knee: 0.6903, l_ankle_pitch: 0.4391, l_ankle_roll: -0.0006, r_hip_yaw: -0.0123, r_hip_roll: -0.0359, r_hip_pitch: 0.3135, r_knee: 0.7442, r_ankle_pitch: 0.386,
    r_ankle_roll: 0.0186}
- beat: 1.625
  pose: {head_pan: 0.011, head_tilt: -0.1302, l_shoulder_pitch: 0.4094, l_shoulder_roll: 0.2707, l_elbow: 1.4047, r_shoulder_pitch: -0.002, r_shoulder_roll: -0.2192, r_elbow: 0.3545, l_hip_yaw: -0.0184,
    l_hip_roll: -0.0171, l_hip_pitch: 0.2089, l_knee: 0.6901, l_ankle_pitch: 0.4377, l_ankle_roll: -0.0005, r_hip_yaw: -0.0175, r_hip_roll: -0.0364, r_hip_pitch: 0.3137, r_knee: 0.7436, r_ankle_pitch: 0.3863,
    r_ankle_roll: 0.0187}
- beat: 1.75
  pose: {head_pan: 0.011, head_tilt: -0.1288, l_shoulder_pitch: 0.4073, l_shoulder_roll: 0.2727, l_elbow: 1.4041, r_shoulder_pitch: -0.0022, r_shoulder_roll: -0.2179, r_elbow: 0.3542, l_hip_yaw: -0.0206,
    l_hip_roll: -0.0174, l_hip_pitch: 0.2097, l_knee: 0.69, l_ankle_pitch: 0.4371, l_ankle_roll: -0.0005, r_hip_yaw: -0.0197, r_hip_roll: -0.0366, r_hip_pitch: 0.3138, r_knee: 0.7435, r_ankle_pitch: 0.3865,
    r_ankle_roll: 0.0188}
- beat: 1.875
  pose: {head_pan: 0.0112, head_tilt: -0.1282, l_shoulder_pitch: 0.4069, l_shoulder_roll: 0.2735, l_elbow: 1.4034, r_shoulder_pitch: -0.002, r_shoulder_roll: -0.2172, r_elbow: 0.3541, l_hip_yaw: -0.0209,
    l_hip_roll: -0.0177, l_hip_pitch: 0.2097, l_knee: 0.6898, l_ankle_pitch: 0.437, l_ankle_roll: -0.0004, r_hip_yaw: -0.02, r_hip_roll: -0.0369, r_hip_pitch: 0.3138, r_knee: 0.7437, r_ankle_pitch: 0.3867,
    r_ankle_roll: 0.0188}
- beat: 2
  pose: {head_pan: 0.0113, head_tilt: -0.1279, l_shoulder_pitch: 0.4072, l_shoulder_roll: 0.2737, l_elbow: 1.403, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.2167, r_elbow: 0.3542, l_hip_yaw: -0.0208,
    l_hip_roll: -0.0179, l_hip_pitch: 0.2096, l_knee: 0.6897, l_ankle_pitch: 0.4369, l_ankle_roll: -0.0004, r_hip_yaw: -0.02, r_hip_roll: -0.0371, r_hip_pitch: 0.3139, r_knee: 0.7438, r_ankle_pitch: 0.3867,
    r_ankle_roll: 0.0189}
- beat: 2.125
  pose: {head_pan: 0.0114, head_tilt: -0.1275, l_shoulder_pitch: 0.4083, l_shoulder_roll: 0.2735, l_elbow: 1.4027, r_shoulder_pitch: -0.0021, r_shoulder_roll: -0.2164, r_elbow: 0.3548, l_hip_yaw: -0.0207,
    l_hip_roll: -0.0181, l_hip_pitch: 0.2095, l_knee: 0.6896, l_ankle_pitch: 0.4369, l_ankle_roll: -0.0003, r_hip_yaw: -0.0199, r_hip_roll: -0.0373, r_hip_pitch: 0.3139, r_knee: 0.744, r_ankle_pitch: 0.3868,
    r_ankle_roll: 0.0189}
- beat: 2.25
  pose: {head_pan: 0.0115, head_tilt: -0.1269, l_shoulder_pitch: 0.4111, l_shoulder_roll: 0.2731, l_elbow: 1.402, r_shoulder_pitch: -0.0028, r_shoulder_roll: -0.216, r_elbow: 0.3562, l_hip_yaw: -0.0205,
    l_hip_roll: -0.0184, l_hip_pitch: 0.2093, l_knee: 0.6894, l_ankle_pitch: 0.4368, l_ankle_roll: -0.0002, r_hip_yaw: -0.0196, r_hip_roll: -0.0376, r_hip_pitch: 0.3141, r_knee: 0.7442, r_ankle_pitch: 0.3868,
    r_ankle_roll: 0.019}
- beat: 2.375
  pose: {head_pan: 0.0114, head_tilt: -0.1262, l_shoulder_pitch: 0.418, l_shoulder_roll: 0.2714, l_elbow: 1.3998, r_shoulder_pitch: -0.0042, r_shoulder_roll: -0.2159, r_elbow: 0.359, l_hip_yaw: -0.0197,
    l_hip_roll: -0.0184, l_hip_pitch: 0.209, l_knee: 0.6895, l_ankle_pitch: 0.437, l_ankle_roll: -0.0002, r_hip_yaw: -0.0189, r_hip_roll: -0.0376, r_hip_pitch: 0.314, r_knee: 0.7443, r_ankle_pitch: 0.3868,
    r_ankle_roll: 0.019}
- beat: 2.5
  pose: {head_pan: 0.0106, head_tilt: -0.1264, l_shoulder_pitch: 0.4351, l_shoulder_roll: 0.2621, l_elbow: 1.3918, r_shoulder_pitch: -0.0044, r_shoulder_roll: -0.2166, r_elbow: 0.3596, l_hip_yaw: -0.0176,
    l_hip_roll: -0.0169, l_hip_pitch: 0.2082, l_knee: 0.6906, l_ankle_pitch: 0.438, l_ankle_roll: -0.0005, r_hip_yaw: -0.0167, r_hip_roll: -0.0361, r_hip_pitch: 0.3132, r_knee: 0.7437, r_ankle_pitch: 0.3861,
    r_ankle_roll: 0.0187}
- beat: 2.625
  pose: {head_pan: 0.0099, head_tilt: -0.127, l_shoulder_pitch: 0.4551, l_shoulder_roll: 0.2476, l_elbow: 1.385, r_shoulder_pitch: -0.0035, r_shoulder_roll: -0.2173, r_elbow: 0.3578, l_hip_yaw: -0.0142,
    l_hip_roll: -0.0145, l_hip_pitch: 0.2074, l_knee: 0.6922, l_ankle_pitch: 0.4395, l_ankle_roll: -0.0011, r_hip_yaw: -0.0133, r_hip_roll: -0.0336, r_hip_pitch: 0.3122, r_knee: 0.7425, r_ankle_pitch: 0.3849,
    r_ankle_roll: 0.0181}
- beat: 2.75
  pose: {head_pan: 0.0098, head_tilt: -0.1278, l_shoulder_pitch: 0.4627, l_shoulder_roll: 0.2429, l_elbow: 1.3851, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.2181, r_elbow: 0.3542, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0132, l_hip_pitch: 0.2059, l_knee: 0.693, l_ankle_pitch: 0.4409, l_ankle_roll: -0.0014, r_hip_yaw: -0.0092, r_hip_roll: -0.0323, r_hip_pitch: 0.3116, r_knee: 0.7422, r_ankle_pitch: 0.3843,
    r_ankle_roll: 0.0178}
- beat: 2.875
  pose: {head_pan: 0.0099, head_tilt: -0.1284, l_shoulder_pitch: 0.4637, l_shoulder_roll: 0.2431, l_elbow: 1.3851, r_shoulder_pitch: 0.0014, r_shoulder_roll: -0.219, r_elbow: 0.3511, l_hip_yaw: -0.007,
    l_hip_roll: -0.0126, l_hip_pitch: 0.2046, l_knee: 0.6933, l_ankle_pitch: 0.4418, l_ankle_roll: -0.0015, r_hip_yaw: -0.0061, r_hip_roll: -0.0317, r_hip_pitch: 0.3114, r_knee: 0.7423, r_ankle_pitch: 0.384,
    r_ankle_roll: 0.0176}
- beat: 3
  pose: {head_pan: 0.01, head_tilt: -0.1287, l_shoulder_pitch: 0.4632, l_shoulder_roll: 0.2438, l_elbow: 1.3845, r_shoulder_pitch: 0.0029, r_shoulder_roll: -0.2195, r_elbow: 0.3493, l_hip_yaw: -0.0051,
    l_hip_roll: -0.0122, l_hip_pitch: 0.2038, l_knee: 0.6934, l_ankle_pitch: 0.4424, l_ankle_roll: -0.0016, r_hip_yaw: -0.0042, r_hip_roll: -0.0314, r_hip_pitch: 0.3114, r_knee: 0.7424, r_ankle_pitch: 0.3839,
    r_ankle_roll: 0.0175}
- beat: 3.125
  pose: {head_pan: 0.0099, head_tilt: -0.1288, l_shoulder_pitch: 0.461, l_shoulder_roll: 0.2447, l_elbow: 1.3833, r_shoulder_pitch: 0.0042, r_shoulder_roll: -0.2199, r_elbow: 0.3481, l_hip_yaw: -0.0031,
    l_hip_roll: -0.0118, l_hip_pitch: 0.2032, l_knee: 0.6935, l_ankle_pitch: 0.4429, l_ankle_roll: -0.0018, r_hip_yaw: -0.0021, r_hip_roll: -0.0309, r_hip_pitch: 0.3114, r_knee: 0.7425, r_ankle_pitch: 0.3836,
    r_ankle_roll: 0.0174}
- beat: 3.25
  pose: {head_pan: 0.0097, head_tilt: -0.1288, l_shoulder_pitch: 0.4537, l_shoulder_roll: 0.2458, l_elbow: 1.3814, r_shoulder_pitch: 0.0057, r_shoulder_roll: -0.2201, r_elbow: 0.3475, l_hip_yaw: 0.0007,
    l_hip_roll: -0.0109, l_hip_pitch: 0.202, l_knee: 0.6937, l_ankle_pitch: 0.444, l_ankle_roll: -0.0021, r_hip_yaw: 0.0016, r_hip_roll: -0.03, r_hip_pitch: 0.3115, r_knee: 0.7424, r_ankle_pitch: 0.3832,
    r_ankle_roll: 0.017}
- beat: 3.375
  pose: {head_pan: 0.0091, head_tilt: -0.128, l_shoulder_pitch: 0.4272, l_shoulder_roll: 0.2449, l_elbow: 1.3772, r_shoulder_pitch: 0.0062, r_shoulder_roll: -0.2188, r_elbow: 0.3505, l_hip_yaw: 0.0074,
    l_hip_roll: -0.0091, l_hip_pitch: 0.2004, l_knee: 0.6941, l_ankle_pitch: 0.4458, l_ankle_roll: -0.0027, r_hip_yaw: 0.0084, r_hip_roll: -0.0282, r_hip_pitch: 0.312, r_knee: 0.742, r_ankle_pitch: 0.3822,
    r_ankle_roll: 0.0164}
- beat: 3.5
  pose: {head_pan: 0.0079, head_tilt: -0.1249, l_shoulder_pitch: 0.3562, l_shoulder_roll: 0.2305, l_elbow: 1.3279, r_shoulder_pitch: 0.0032, r_shoulder_roll: -0.2143, r_elbow: 0.358, l_hip_yaw: 0.0149,
    l_hip_roll: -0.0071, l_hip_pitch: 0.1988, l_knee: 0.6941, l_ankle_pitch: 0.4482, l_ankle_roll: -0.0033, r_hip_yaw: 0.0158, r_hip_roll: -0.0262, r_hip_pitch: 0.3128, r_knee: 0.7414, r_ankle_pitch: 0.3815,
    r_ankle_roll: 0.0159}
- beat: 3.625
  pose: {head_pan: 0.0073, head_tilt: -0.1203, l_shoulder_pitch: 0.2612, l_shoulder_roll: 0.2095, l_elbow: 1.1867, r_shoulder_pitch: -0.0069, r_shoulder_roll: -0.2082, r_elbow: 0.3693, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0078, l_hip_pitch: 0.1957, l_knee: 0.693, l_ankle_pitch: 0.4502, l_ankle_roll: -0.0031, r_hip_yaw: 0.0176, r_hip_roll: -0.0269, r_hip_pitch: 0.3114, r_knee: 0.7427, r_ankle_pitch: 0.3841,
    r_ankle_roll: 0.0161}
- beat: 3.75
  pose: {head_pan: 0.0074, head_tilt: -0.1159, l_shoulder_pitch: 0.1938, l_shoulder_roll: 0.1947, l_elbow: 1.033, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.204, r_elbow: 0.3853, l_hip_yaw: 0.0154,
    l_hip_roll: -0.0093, l_hip_pitch: 0.1922, l_knee: 0.6919, l_ankle_pitch: 0.4519, l_ankle_roll: -0.0026, r_hip_yaw: 0.0163, r_hip_roll: -0.0285, r_hip_pitch: 0.3089, r_knee: 0.7445, r_ankle_pitch: 0.3878,
    r_ankle_roll: 0.0166}
- beat: 3.875
  pose: {head_pan: 0.0071, head_tilt: -0.1129, l_shoulder_pitch: 0.161, l_shoulder_roll: 0.186, l_elbow: 0.9294, r_shoulder_pitch: -0.027, r_shoulder_roll: -0.2014, r_elbow: 0.3954, l_hip_yaw: 0.0145, l_hip_roll: -0.0092,
    l_hip_pitch: 0.1906, l_knee: 0.6918, l_ankle_pitch: 0.4532, l_ankle_roll: -0.0027, r_hip_yaw: 0.0154, r_hip_roll: -0.0284, r_hip_pitch: 0.3071, r_knee: 0.7448, r_ankle_pitch: 0.3897, r_ankle_roll: 0.0165}
- beat: 4
  pose: {head_pan: 0.0067, head_tilt: -0.1111, l_shoulder_pitch: 0.145, l_shoulder_roll: 0.1813, l_elbow: 0.8675, r_shoulder_pitch: -0.0304, r_shoulder_roll: -0.1997, r_elbow: 0.4002, l_hip_yaw: 0.014,
    l_hip_roll: -0.0086, l_hip_pitch: 0.19, l_knee: 0.692, l_ankle_pitch: 0.454, l_ankle_roll: -0.0029, r_hip_yaw: 0.0149, r_hip_roll: -0.0277, r_hip_pitch: 0.3061, r_knee: 0.7446, r_ankle_pitch: 0.3904,
    r_ankle_roll: 0.0162}
- beat: 4.125
  pose: {head_pan: 0.0061, head_tilt: -0.1094, l_shoulder_pitch: 0.1324, l_shoulder_roll: 0.1777, l_elbow: 0.8056, r_shoulder_pitch: -0.0327, r_shoulder_roll: -0.1977, r_elbow: 0.4021, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0072, l_hip_pitch: 0.1897, l_knee: 0.6926, l_ankle_pitch: 0.4549, l_ankle_roll: -0.0034, r_hip_yaw: 0.0146, r_hip_roll: -0.0264, r_hip_pitch: 0.3052, r_knee: 0.7438, r_ankle_pitch: 0.3908,
    r_ankle_roll: 0.0158}
- beat: 4.25
  pose: {head_pan: 0.0049, head_tilt: -0.1069, l_shoulder_pitch: 0.1144, l_shoulder_roll: 0.1732, l_elbow: 0.7021, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.1944, r_elbow: 0.4016, l_hip_yaw: 0.0133,
    l_hip_roll: -0.0047, l_hip_pitch: 0.1897, l_knee: 0.6936, l_ankle_pitch: 0.4565, l_ankle_roll: -0.0043, r_hip_yaw: 0.0142, r_hip_roll: -0.0238, r_hip_pitch: 0.3038, r_knee: 0.7423, r_ankle_pitch: 0.3911,
    r_ankle_roll: 0.0148}
- beat: 4.375
  pose: {head_pan: 0.0029, head_tilt: -0.104, l_shoulder_pitch: 0.0941, l_shoulder_roll: 0.1689, l_elbow: 0.5475, r_shoulder_pitch: -0.0371, r_shoulder_roll: -0.1912, r_elbow: 0.393, l_hip_yaw: 0.0124,
    l_hip_roll: -0.0017, l_hip_pitch: 0.1903, l_knee: 0.6946, l_ankle_pitch: 0.4581, l_ankle_roll: -0.0054, r_hip_yaw: 0.0133, r_hip_roll: -0.0208, r_hip_pitch: 0.3026, r_knee: 0.7402, r_ankle_pitch: 0.3915,
    r_ankle_roll: 0.0137}
- beat: 4.5
  pose: {head_pan: 0.0013, head_tilt: -0.1023, l_shoulder_pitch: 0.0741, l_shoulder_roll: 0.1651, l_elbow: 0.4051, r_shoulder_pitch: -0.0369, r_shoulder_roll: -0.1937, r_elbow: 0.3821, l_hip_yaw: 0.009,
    l_hip_roll: -0.0017, l_hip_pitch: 0.1913, l_knee: 0.6942, l_ankle_pitch: 0.4584, l_ankle_roll: -0.0053, r_hip_yaw: 0.0099, r_hip_roll: -0.0208, r_hip_pitch: 0.3022, r_knee: 0.7395, r_ankle_pitch: 0.3928,
    r_ankle_roll: 0.0138}
- beat: 4.625
  pose: {head_pan: -0.0, head_tilt: -0.1024, l_shoulder_pitch: 0.0279, l_shoulder_roll: 0.1724, l_elbow: 0.3536, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1961, r_elbow: 0.3763, l_hip_yaw: 0.0017, l_hip_roll: -0.0006,
    l_hip_pitch: 0.1917, l_knee: 0.6949, l_ankle_pitch: 0.4593, l_ankle_roll: -0.0057, r_hip_yaw: 0.0026, r_hip_roll: -0.0196, r_hip_pitch: 0.2991, r_knee: 0.7382, r_ankle_pitch: 0.3953, r_ankle_roll: 0.0133}
- beat: 4.75
  pose: {head_pan: -0.0008, head_tilt: -0.1026, l_shoulder_pitch: -0.0217, l_shoulder_roll: 0.1866, l_elbow: 0.35, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.1962, r_elbow: 0.3713, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0012, l_hip_pitch: 0.1922, l_knee: 0.6959, l_ankle_pitch: 0.4603, l_ankle_roll: -0.0066, r_hip_yaw: -0.0039, r_hip_roll: -0.0179, r_hip_pitch: 0.2961, r_knee: 0.7369, r_ankle_pitch: 0.3974,
    r_ankle_roll: 0.0125}
- beat: 4.875
  pose: {head_pan: -0.0009, head_tilt: -0.1025, l_shoulder_pitch: -0.0469, l_shoulder_roll: 0.1955, l_elbow: 0.3459, r_shoulder_pitch: -0.0447, r_shoulder_roll: -0.1958, r_elbow: 0.3678, l_hip_yaw: -0.0078,
    l_hip_roll: 0.0021, l_hip_pitch: 0.1927, l_knee: 0.6962, l_ankle_pitch: 0.4606, l_ankle_roll: -0.0071, r_hip_yaw: -0.007, r_hip_roll: -0.017, r_hip_pitch: 0.295, r_knee: 0.7361, r_ankle_pitch: 0.3983,
    r_ankle_roll: 0.012}
- beat: 5
  pose: {head_pan: -0.0009, head_tilt: -0.1024, l_shoulder_pitch: -0.0582, l_shoulder_roll: 0.2, l_elbow: 0.3413, r_shoulder_pitch: -0.045, r_shoulder_roll: -0.1954, r_elbow: 0.3659, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0026, l_hip_pitch: 0.1931, l_knee: 0.6963, l_ankle_pitch: 0.4607, l_ankle_roll: -0.0073, r_hip_yaw: -0.0085, r_hip_roll: -0.0165, r_hip_pitch: 0.2946, r_knee: 0.7357, r_ankle_pitch: 0.3986,
    r_ankle_roll: 0.0118}
- beat: 5.125
  pose: {head_pan: -0.0009, head_tilt: -0.1023, l_shoulder_pitch: -0.0651, l_shoulder_roll: 0.2033, l_elbow: 0.3361, r_shoulder_pitch: -0.045, r_shoulder_roll: -0.1946, r_elbow: 0.3645, l_hip_yaw: -0.0105,
    l_hip_roll: 0.003, l_hip_pitch: 0.1936, l_knee: 0.6965, l_ankle_pitch: 0.4608, l_ankle_roll: -0.0075, r_hip_yaw: -0.0097, r_hip_roll: -0.0161, r_hip_pitch: 0.2943, r_knee: 0.7353, r_ankle_pitch: 0.3988,
    r_ankle_roll: 0.0116}
- beat: 5.25
  pose: {head_pan: -0.0009, head_tilt: -0.1022, l_shoulder_pitch: -0.0729, l_shoulder_roll: 0.2076, l_elbow: 0.3284, r_shoulder_pitch: -0.0447, r_shoulder_roll: -0.1928, r_elbow: 0.3628, l_hip_yaw: -0.0124,
    l_hip_roll: 0.0039, l_hip_pitch: 0.1943, l_knee: 0.697, l_ankle_pitch: 0.4608, l_ankle_roll: -0.0079, r_hip_yaw: -0.0116, r_hip_roll: -0.0152, r_hip_pitch: 0.2938, r_knee: 0.7345, r_ankle_pitch: 0.3989,
    r_ankle_roll: 0.0112}
- beat: 5.375
  pose: {head_pan: -0.0011, head_tilt: -0.1021, l_shoulder_pitch: -0.0779, l_shoulder_roll: 0.2115, l_elbow: 0.3225, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.1892, r_elbow: 0.3617, l_hip_yaw: -0.0155,
    l_hip_roll: 0.0056, l_hip_pitch: 0.1956, l_knee: 0.698, l_ankle_pitch: 0.4609, l_ankle_roll: -0.0086, r_hip_yaw: -0.0147, r_hip_roll: -0.0135, r_hip_pitch: 0.2928, r_knee: 0.7332, r_ankle_pitch: 0.3988,
    r_ankle_roll: 0.0105}
- beat: 5.5
  pose: {head_pan: -0.0015, head_tilt: -0.1017, l_shoulder_pitch: -0.0781, l_shoulder_roll: 0.2131, l_elbow: 0.3223, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1865, r_elbow: 0.3592, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0074, l_hip_pitch: 0.1978, l_knee: 0.6993, l_ankle_pitch: 0.4605, l_ankle_roll: -0.0093, r_hip_yaw: -0.0181, r_hip_roll: -0.0117, r_hip_pitch: 0.2923, r_knee: 0.7314, r_ankle_pitch: 0.3981,
    r_ankle_roll: 0.0098}
- beat: 5.625
  pose: {head_pan: -0.0018, head_tilt: -0.1004, l_shoulder_pitch: -0.076, l_shoulder_roll: 0.2116, l_elbow: 0.3286, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.1852, r_elbow: 0.3549, l_hip_yaw: -0.0208,
    l_hip_roll: 0.0081, l_hip_pitch: 0.2004, l_knee: 0.6997, l_ankle_pitch: 0.4595, l_ankle_roll: -0.0095, r_hip_yaw: -0.0201, r_hip_roll: -0.011, r_hip_pitch: 0.2935, r_knee: 0.7301, r_ankle_pitch: 0.3969,
    r_ankle_roll: 0.0096}
- beat: 5.75
  pose: {head_pan: -0.002, head_tilt: -0.0985, l_shoulder_pitch: -0.0735, l_shoulder_roll: 0.2084, l_elbow: 0.3395, r_shoulder_pitch: -0.0236, r_shoulder_roll: -0.1837, r_elbow: 0.3523, l_hip_yaw: -0.0223,
    l_hip_roll: 0.0081, l_hip_pitch: 0.2026, l_knee: 0.6997, l_ankle_pitch: 0.4584, l_ankle_roll: -0.0095, r_hip_yaw: -0.0216, r_hip_roll: -0.011, r_hip_pitch: 0.2947, r_knee: 0.7294, r_ankle_pitch: 0.396,
    r_ankle_roll: 0.0097}
- beat: 5.875
  pose: {head_pan: -0.0022, head_tilt: -0.0972, l_shoulder_pitch: -0.0715, l_shoulder_roll: 0.2056, l_elbow: 0.3506, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1828, r_elbow: 0.3515, l_hip_yaw: -0.0234,
    l_hip_roll: 0.0079, l_hip_pitch: 0.2037, l_knee: 0.6996, l_ankle_pitch: 0.4577, l_ankle_roll: -0.0093, r_hip_yaw: -0.0226, r_hip_roll: -0.0112, r_hip_pitch: 0.2953, r_knee: 0.7291, r_ankle_pitch: 0.3955,
    r_ankle_roll: 0.0098}
- beat: 6
  pose: {head_pan: -0.0023, head_tilt: -0.0965, l_shoulder_pitch: -0.0702, l_shoulder_roll: 0.2038, l_elbow: 0.3594, r_shoulder_pitch: -0.0177, r_shoulder_roll: -0.1825, r_elbow: 0.3513, l_hip_yaw: -0.0239,
    l_hip_roll: 0.0077, l_hip_pitch: 0.2042, l_knee: 0.6996, l_ankle_pitch: 0.4573, l_ankle_roll: -0.0092, r_hip_yaw: -0.0232, r_hip_roll: -0.0115, r_hip_pitch: 0.2957, r_knee: 0.7291, r_ankle_pitch: 0.3953,
    r_ankle_roll: 0.0099}
- beat: 6.125
  pose: {head_pan: -0.0024, head_tilt: -0.0959, l_shoulder_pitch: -0.0688, l_shoulder_roll: 0.2019, l_elbow: 0.3728, r_shoulder_pitch: -0.0155, r_shoulder_roll: -0.1825, r_elbow: 0.3513, l_hip_yaw: -0.0242,
    l_hip_roll: 0.0074, l_hip_pitch: 0.2047, l_knee: 0.6995, l_ankle_pitch: 0.4568, l_ankle_roll: -0.0091, r_hip_yaw: -0.0235, r_hip_roll: -0.0118, r_hip_pitch: 0.2961, r_knee: 0.7291, r_ankle_pitch: 0.395,
    r_ankle_roll: 0.0101}
- beat: 6.25
  pose: {head_pan: -0.0025, head_tilt: -0.0949, l_shoulder_pitch: -0.0658, l_shoulder_roll: 0.1987, l_elbow: 0.4002, r_shoulder_pitch: -0.0117, r_shoulder_roll: -0.1826, r_elbow: 0.3513, l_hip_yaw: -0.0247,
    l_hip_roll: 0.0069, l_hip_pitch: 0.2057, l_knee: 0.6993, l_ankle_pitch: 0.456, l_ankle_roll: -0.0088, r_hip_yaw: -0.0239, r_hip_roll: -0.0123, r_hip_pitch: 0.297, r_knee: 0.729, r_ankle_pitch: 0.3944,
    r_ankle_roll: 0.0103}
- beat: 6.375
  pose: {head_pan: -0.0028, head_tilt: -0.0932, l_shoulder_pitch: -0.0587, l_shoulder_roll: 0.1946, l_elbow: 0.4506, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.1827, r_elbow: 0.3512, l_hip_yaw: -0.0252,
    l_hip_roll: 0.0065, l_hip_pitch: 0.2081, l_knee: 0.6992, l_ankle_pitch: 0.4545, l_ankle_roll: -0.0086, r_hip_yaw: -0.0245, r_hip_roll: -0.0126, r_hip_pitch: 0.299, r_knee: 0.7285, r_ankle_pitch: 0.3929,
    r_ankle_roll: 0.0106}
- beat: 6.5
  pose: {head_pan: -0.0036, head_tilt: -0.0913, l_shoulder_pitch: -0.0436, l_shoulder_roll: 0.1914, l_elbow: 0.4946, r_shoulder_pitch: -0.0001, r_shoulder_roll: -0.181, r_elbow: 0.3508, l_hip_yaw: -0.0271,
    l_hip_roll: 0.0071, l_hip_pitch: 0.2116, l_knee: 0.6996, l_ankle_pitch: 0.4527, l_ankle_roll: -0.0087, r_hip_yaw: -0.0264, r_hip_roll: -0.0121, r_hip_pitch: 0.3009, r_knee: 0.7271, r_ankle_pitch: 0.3909,
    r_ankle_roll: 0.0104}
- beat: 6.625
  pose: {head_pan: -0.0046, head_tilt: -0.0901, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1889, l_elbow: 0.5064, r_shoulder_pitch: 0.0028, r_shoulder_roll: -0.178, r_elbow: 0.3481, l_hip_yaw: -0.03,
    l_hip_roll: 0.0075, l_hip_pitch: 0.213, l_knee: 0.7003, l_ankle_pitch: 0.4518, l_ankle_roll: -0.0089, r_hip_yaw: -0.0293, r_hip_roll: -0.0117, r_hip_pitch: 0.3006, r_knee: 0.7265, r_ankle_pitch: 0.3904,
    r_ankle_roll: 0.0103}
- beat: 6.75
  pose: {head_pan: -0.0054, head_tilt: -0.0897, l_shoulder_pitch: -0.011, l_shoulder_roll: 0.1882, l_elbow: 0.5004, r_shoulder_pitch: 0.0038, r_shoulder_roll: -0.1763, r_elbow: 0.3455, l_hip_yaw: -0.033,
    l_hip_roll: 0.0076, l_hip_pitch: 0.213, l_knee: 0.7009, l_ankle_pitch: 0.4516, l_ankle_roll: -0.0089, r_hip_yaw: -0.0323, r_hip_roll: -0.0117, r_hip_pitch: 0.2992, r_knee: 0.7264, r_ankle_pitch: 0.3909,
    r_ankle_roll: 0.0103}
- beat: 6.875
  pose: {head_pan: -0.0059, head_tilt: -0.0896, l_shoulder_pitch: -0.0034, l_shoulder_roll: 0.1884, l_elbow: 0.4927, r_shoulder_pitch: 0.004, r_shoulder_roll: -0.176, r_elbow: 0.3446, l_hip_yaw: -0.0353,
    l_hip_roll: 0.0076, l_hip_pitch: 0.2131, l_knee: 0.7014, l_ankle_pitch: 0.4515, l_ankle_roll: -0.0089, r_hip_yaw: -0.0346, r_hip_roll: -0.0116, r_hip_pitch: 0.2982, r_knee: 0.7263, r_ankle_pitch: 0.3913,
    r_ankle_roll: 0.0103}
- beat: 7
  pose: {head_pan: -0.0062, head_tilt: -0.0896, l_shoulder_pitch: 0.0004, l_shoulder_roll: 0.1888, l_elbow: 0.4875, r_shoulder_pitch: 0.0041, r_shoulder_roll: -0.1759, r_elbow: 0.3442, l_hip_yaw: -0.0368,
    l_hip_roll: 0.0077, l_hip_pitch: 0.2132, l_knee: 0.7016, l_ankle_pitch: 0.4514, l_ankle_roll: -0.009, r_hip_yaw: -0.0361, r_hip_roll: -0.0116, r_hip_pitch: 0.2976, r_knee: 0.7262, r_ankle_pitch: 0.3916,
    r_ankle_roll: 0.0103}
- beat: 7.125
  pose: {head_pan: -0.0065, head_tilt: -0.0895, l_shoulder_pitch: 0.0035, l_shoulder_roll: 0.1895, l_elbow: 0.4816, r_shoulder_pitch: 0.004, r_shoulder_roll: -0.1759, r_elbow: 0.3439, l_hip_yaw: -0.0384,
    l_hip_roll: 0.0079, l_hip_pitch: 0.2134, l_knee: 0.7019, l_ankle_pitch: 0.4513, l_ankle_roll: -0.009, r_hip_yaw: -0.0376, r_hip_roll: -0.0114, r_hip_pitch: 0.2971, r_knee: 0.726, r_ankle_pitch: 0.3918,
    r_ankle_roll: 0.0103}
- beat: 7.25
  pose: {head_pan: -0.0069, head_tilt: -0.0893, l_shoulder_pitch: 0.0072, l_shoulder_roll: 0.191, l_elbow: 0.4705, r_shoulder_pitch: 0.0038, r_shoulder_roll: -0.1758, r_elbow: 0.3435, l_hip_yaw: -0.0408,
    l_hip_roll: 0.0083, l_hip_pitch: 0.2139, l_knee: 0.7024, l_ankle_pitch: 0.4511, l_ankle_roll: -0.0092, r_hip_yaw: -0.04, r_hip_roll: -0.0111, r_hip_pitch: 0.2963, r_knee: 0.7256, r_ankle_pitch: 0.392,
    r_ankle_roll: 0.0101}
- beat: 7.375
  pose: {head_pan: -0.0072, head_tilt: -0.0887, l_shoulder_pitch: 0.0074, l_shoulder_roll: 0.1943, l_elbow: 0.4485, r_shoulder_pitch: 0.0029, r_shoulder_roll: -0.1754, r_elbow: 0.3429, l_hip_yaw: -0.0437,
    l_hip_roll: 0.009, l_hip_pitch: 0.2144, l_knee: 0.703, l_ankle_pitch: 0.4512, l_ankle_roll: -0.0095, r_hip_yaw: -0.0429, r_hip_roll: -0.0104, r_hip_pitch: 0.2952, r_knee: 0.725, r_ankle_pitch: 0.3925,
    r_ankle_roll: 0.0099}
- beat: 7.5
  pose: {head_pan: -0.0067, head_tilt: -0.0881, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1982, l_elbow: 0.4162, r_shoulder_pitch: -0.0005, r_shoulder_roll: -0.1756, r_elbow: 0.3425, l_hip_yaw: -0.0464,
    l_hip_roll: 0.0092, l_hip_pitch: 0.2135, l_knee: 0.7033, l_ankle_pitch: 0.452, l_ankle_roll: -0.0097, r_hip_yaw: -0.0456, r_hip_roll: -0.0102, r_hip_pitch: 0.2931, r_knee: 0.725, r_ankle_pitch: 0.3941,
    r_ankle_roll: 0.0098}
- beat: 7.625
  pose: {head_pan: -0.0057, head_tilt: -0.0886, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.2014, l_elbow: 0.391, r_shoulder_pitch: -0.0042, r_shoulder_roll: -0.1774, r_elbow: 0.341, l_hip_yaw: -0.0501,
    l_hip_roll: 0.0089, l_hip_pitch: 0.2118, l_knee: 0.7036, l_ankle_pitch: 0.453, l_ankle_roll: -0.0096, r_hip_yaw: -0.0494, r_hip_roll: -0.0106, r_hip_pitch: 0.2901, r_knee: 0.7254, r_ankle_pitch: 0.3965,
    r_ankle_roll: 0.0099}
- beat: 7.75
  pose: {head_pan: -0.0048, head_tilt: -0.0898, l_shoulder_pitch: -0.0412, l_shoulder_roll: 0.2038, l_elbow: 0.3744, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.1789, r_elbow: 0.3381, l_hip_yaw: -0.0528,
    l_hip_roll: 0.0083, l_hip_pitch: 0.2102, l_knee: 0.7037, l_ankle_pitch: 0.4537, l_ankle_roll: -0.0094, r_hip_yaw: -0.0521, r_hip_roll: -0.0112, r_hip_pitch: 0.2877, r_knee: 0.726, r_ankle_pitch: 0.3985,
    r_ankle_roll: 0.0102}
- beat: 7.875
  pose: {head_pan: -0.0043, head_tilt: -0.0907, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.2052, l_elbow: 0.364, r_shoulder_pitch: -0.0085, r_shoulder_roll: -0.1799, r_elbow: 0.3358, l_hip_yaw: -0.0537,
    l_hip_roll: 0.0078, l_hip_pitch: 0.209, l_knee: 0.7036, l_ankle_pitch: 0.4542, l_ankle_roll: -0.0092, r_hip_yaw: -0.0529, r_hip_roll: -0.0118, r_hip_pitch: 0.2866, r_knee: 0.7266, r_ankle_pitch: 0.3995,
    r_ankle_roll: 0.0104}
- beat: 8
  pose: {head_pan: -0.0039, head_tilt: -0.0913, l_shoulder_pitch: -0.0473, l_shoulder_roll: 0.2059, l_elbow: 0.3579, r_shoulder_pitch: -0.0099, r_shoulder_roll: -0.1807, r_elbow: 0.3345, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0074, l_hip_pitch: 0.2082, l_knee: 0.7035, l_ankle_pitch: 0.4545, l_ankle_roll: -0.0091, r_hip_yaw: -0.053, r_hip_roll: -0.0121, r_hip_pitch: 0.286, r_knee: 0.727, r_ankle_pitch: 0.4001,
    r_ankle_roll: 0.0105}
- beat: 8.125
  pose: {head_pan: -0.0036, head_tilt: -0.0919, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.2066, l_elbow: 0.3522, r_shoulder_pitch: -0.0117, r_shoulder_roll: -0.1815, r_elbow: 0.3334, l_hip_yaw: -0.0535,
    l_hip_roll: 0.007, l_hip_pitch: 0.2073, l_knee: 0.7034, l_ankle_pitch: 0.4548, l_ankle_roll: -0.009, r_hip_yaw: -0.0527, r_hip_roll: -0.0125, r_hip_pitch: 0.2855, r_knee: 0.7274, r_ankle_pitch: 0.4007,
    r_ankle_roll: 0.0106}
- beat: 8.25
  pose: {head_pan: -0.0031, head_tilt: -0.093, l_shoulder_pitch: -0.0491, l_shoulder_roll: 0.2076, l_elbow: 0.3434, r_shoulder_pitch: -0.015, r_shoulder_roll: -0.1831, r_elbow: 0.3321, l_hip_yaw: -0.0528,
    l_hip_roll: 0.0063, l_hip_pitch: 0.2057, l_knee: 0.703, l_ankle_pitch: 0.4553, l_ankle_roll: -0.0087, r_hip_yaw: -0.052, r_hip_roll: -0.0133, r_hip_pitch: 0.2847, r_knee: 0.7283, r_ankle_pitch: 0.4016,
    r_ankle_roll: 0.0109}
- beat: 8.375
  pose: {head_pan: -0.0023, head_tilt: -0.0947, l_shoulder_pitch: -0.0498, l_shoulder_roll: 0.2093, l_elbow: 0.3331, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1859, r_elbow: 0.3315, l_hip_yaw: -0.0514,
    l_hip_roll: 0.0051, l_hip_pitch: 0.2031, l_knee: 0.7025, l_ankle_pitch: 0.4561, l_ankle_roll: -0.0083, r_hip_yaw: -0.0505, r_hip_roll: -0.0144, r_hip_pitch: 0.2836, r_knee: 0.7297, r_ankle_pitch: 0.4029,
    r_ankle_roll: 0.0112}
- beat: 8.5
  pose: {head_pan: -0.0011, head_tilt: -0.0971, l_shoulder_pitch: -0.0508, l_shoulder_roll: 0.2108, l_elbow: 0.3322, r_shoulder_pitch: -0.0231, r_shoulder_roll: -0.1899, r_elbow: 0.3334, l_hip_yaw: -0.0493,
    l_hip_roll: 0.0043, l_hip_pitch: 0.2013, l_knee: 0.7021, l_ankle_pitch: 0.4567, l_ankle_roll: -0.008, r_hip_yaw: -0.0485, r_hip_roll: -0.0152, r_hip_pitch: 0.2832, r_knee: 0.7307, r_ankle_pitch: 0.4035,
    r_ankle_roll: 0.0115}
- beat: 8.625
  pose: {head_pan: 0.0004, head_tilt: -0.099, l_shoulder_pitch: -0.0515, l_shoulder_roll: 0.2089, l_elbow: 0.3474, r_shoulder_pitch: -0.0244, r_shoulder_roll: -0.1942, r_elbow: 0.3347, l_hip_yaw: -0.0466,
    l_hip_roll: 0.0029, l_hip_pitch: 0.2003, l_knee: 0.7012, l_ankle_pitch: 0.4567, l_ankle_roll: -0.0074, r_hip_yaw: -0.0457, r_hip_roll: -0.0165, r_hip_pitch: 0.2841, r_knee: 0.7318, r_ankle_pitch: 0.4035,
    r_ankle_roll: 0.012}
- beat: 8.75
  pose: {head_pan: 0.0013, head_tilt: -0.0997, l_shoulder_pitch: -0.0496, l_shoulder_roll: 0.2054, l_elbow: 0.3623, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.1977, r_elbow: 0.3366, l_hip_yaw: -0.0452,
    l_hip_roll: 0.0014, l_hip_pitch: 0.1996, l_knee: 0.7003, l_ankle_pitch: 0.4564, l_ankle_roll: -0.0067, r_hip_yaw: -0.0444, r_hip_roll: -0.0181, r_hip_pitch: 0.2848, r_knee: 0.7328, r_ankle_pitch: 0.4037,
    r_ankle_roll: 0.0127}
- beat: 8.875
  pose: {head_pan: 0.0016, head_tilt: -0.0998, l_shoulder_pitch: -0.0469, l_shoulder_roll: 0.2027, l_elbow: 0.3701, r_shoulder_pitch: -0.0305, r_shoulder_roll: -0.1999, r_elbow: 0.3397, l_hip_yaw: -0.0447,
    l_hip_roll: 0.0006, l_hip_pitch: 0.199, l_knee: 0.7, l_ankle_pitch: 0.4564, l_ankle_roll: -0.0064, r_hip_yaw: -0.0439, r_hip_roll: -0.0188, r_hip_pitch: 0.2847, r_knee: 0.7334, r_ankle_pitch: 0.404,
    r_ankle_roll: 0.013}
- beat: 9
  pose: {head_pan: 0.0017, head_tilt: -0.0998, l_shoulder_pitch: -0.045, l_shoulder_roll: 0.2009, l_elbow: 0.3741, r_shoulder_pitch: -0.0326, r_shoulder_roll: -0.2012, r_elbow: 0.3421, l_hip_yaw: -0.0444,
    l_hip_roll: 0.0002, l_hip_pitch: 0.1985, l_knee: 0.6999, l_ankle_pitch: 0.4565, l_ankle_roll: -0.0062, r_hip_yaw: -0.0435, r_hip_roll: -0.0192, r_hip_pitch: 0.2846, r_knee: 0.7337, r_ankle_pitch: 0.4042,
    r_ankle_roll: 0.0132}
- beat: 9.125
  pose: {head_pan: 0.0018, head_tilt: -0.0999, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.199, l_elbow: 0.378, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.2021, r_elbow: 0.3443, l_hip_yaw: -0.0439,
    l_hip_roll: -0.0001, l_hip_pitch: 0.1979, l_knee: 0.6998, l_ankle_pitch: 0.4566, l_ankle_roll: -0.006, r_hip_yaw: -0.043, r_hip_roll: -0.0195, r_hip_pitch: 0.2844, r_knee: 0.734, r_ankle_pitch: 0.4043,
    r_ankle_roll: 0.0134}
- beat: 9.25
  pose: {head_pan: 0.0019, head_tilt: -0.1002, l_shoulder_pitch: -0.0391, l_shoulder_roll: 0.1957, l_elbow: 0.3846, r_shoulder_pitch: -0.0366, r_shoulder_roll: -0.2031, r_elbow: 0.3471, l_hip_yaw: -0.0427,
    l_hip_roll: -0.0008, l_hip_pitch: 0.1969, l_knee: 0.6996, l_ankle_pitch: 0.4568, l_ankle_roll: -0.0057, r_hip_yaw: -0.0418, r_hip_roll: -0.0202, r_hip_pitch: 0.2843, r_knee: 0.7347, r_ankle_pitch: 0.4046,
    r_ankle_roll: 0.0137}
- beat: 9.375
  pose: {head_pan: 0.0024, head_tilt: -0.1004, l_shoulder_pitch: -0.0325, l_shoulder_roll: 0.1906, l_elbow: 0.3942, r_shoulder_pitch: -0.0365, r_shoulder_roll: -0.2031, r_elbow: 0.3476, l_hip_yaw: -0.0398,
    l_hip_roll: -0.0025, l_hip_pitch: 0.1959, l_knee: 0.6985, l_ankle_pitch: 0.4565, l_ankle_roll: -0.0051, r_hip_yaw: -0.0389, r_hip_roll: -0.0219, r_hip_pitch: 0.2855, r_knee: 0.736, r_ankle_pitch: 0.4045,
    r_ankle_roll: 0.0143}
- beat: 9.5
  pose: {head_pan: 0.0035, head_tilt: -0.1005, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.1841, l_elbow: 0.3984, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.2012, r_elbow: 0.3423, l_hip_yaw: -0.0349,
    l_hip_roll: -0.0048, l_hip_pitch: 0.1961, l_knee: 0.6965, l_ankle_pitch: 0.4554, l_ankle_roll: -0.0043, r_hip_yaw: -0.034, r_hip_roll: -0.0241, r_hip_pitch: 0.289, r_knee: 0.7375, r_ankle_pitch: 0.4034,
    r_ankle_roll: 0.015}
- beat: 9.625
  pose: {head_pan: 0.0042, head_tilt: -0.1011, l_shoulder_pitch: -0.0089, l_shoulder_roll: 0.1785, l_elbow: 0.3899, r_shoulder_pitch: -0.0236, r_shoulder_roll: -0.1979, r_elbow: 0.333, l_hip_yaw: -0.0324,
    l_hip_roll: -0.0061, l_hip_pitch: 0.1966, l_knee: 0.6954, l_ankle_pitch: 0.4544, l_ankle_roll: -0.0038, r_hip_yaw: -0.0316, r_hip_roll: -0.0254, r_hip_pitch: 0.2914, r_knee: 0.7383, r_ankle_pitch: 0.4025,
    r_ankle_roll: 0.0155}
- beat: 9.75
  pose: {head_pan: 0.0044, head_tilt: -0.101, l_shoulder_pitch: 0.0003, l_shoulder_roll: 0.1772, l_elbow: 0.3788, r_shoulder_pitch: -0.0196, r_shoulder_roll: -0.1963, r_elbow: 0.3269, l_hip_yaw: -0.0333,
    l_hip_roll: -0.0068, l_hip_pitch: 0.198, l_knee: 0.6948, l_ankle_pitch: 0.4533, l_ankle_roll: -0.0036, r_hip_yaw: -0.0324, r_hip_roll: -0.0261, r_hip_pitch: 0.2927, r_knee: 0.7383, r_ankle_pitch: 0.402,
    r_ankle_roll: 0.0157}
- beat: 9.875
  pose: {head_pan: 0.0045, head_tilt: -0.1005, l_shoulder_pitch: 0.0048, l_shoulder_roll: 0.1778, l_elbow: 0.3735, r_shoulder_pitch: -0.0182, r_shoulder_roll: -0.1962, r_elbow: 0.3253, l_hip_yaw: -0.0342,
    l_hip_roll: -0.0073, l_hip_pitch: 0.1992, l_knee: 0.6945, l_ankle_pitch: 0.4524, l_ankle_roll: -0.0035, r_hip_yaw: -0.0334, r_hip_roll: -0.0266, r_hip_pitch: 0.2937, r_knee: 0.7382, r_ankle_pitch: 0.4017,
    r_ankle_roll: 0.0158}
- beat: 10
  pose: {head_pan: 0.0046, head_tilt: -0.1001, l_shoulder_pitch: 0.0068, l_shoulder_roll: 0.1785, l_elbow: 0.3715, r_shoulder_pitch: -0.0178, r_shoulder_roll: -0.1964, r_elbow: 0.3252, l_hip_yaw: -0.0347,
    l_hip_roll: -0.0076, l_hip_pitch: 0.1999, l_knee: 0.6942, l_ankle_pitch: 0.4519, l_ankle_roll: -0.0034, r_hip_yaw: -0.0338, r_hip_roll: -0.0269, r_hip_pitch: 0.2944, r_knee: 0.7381, r_ankle_pitch: 0.4014,
    r_ankle_roll: 0.0159}
- beat: 10.125
  pose: {head_pan: 0.0048, head_tilt: -0.0998, l_shoulder_pitch: 0.0079, l_shoulder_roll: 0.1792, l_elbow: 0.3712, r_shoulder_pitch: -0.0175, r_shoulder_roll: -0.197, r_elbow: 0.3259, l_hip_yaw: -0.0348,
    l_hip_roll: -0.008, l_hip_pitch: 0.2006, l_knee: 0.6938, l_ankle_pitch: 0.4514, l_ankle_roll: -0.0033, r_hip_yaw: -0.034, r_hip_roll: -0.0273, r_hip_pitch: 0.2951, r_knee: 0.7382, r_ankle_pitch: 0.4012,
    r_ankle_roll: 0.0161}
- beat: 10.25
  pose: {head_pan: 0.005, head_tilt: -0.0993, l_shoulder_pitch: 0.0088, l_shoulder_roll: 0.1806, l_elbow: 0.3721, r_shoulder_pitch: -0.017, r_shoulder_roll: -0.1983, r_elbow: 0.3273, l_hip_yaw: -0.0348,
    l_hip_roll: -0.0087, l_hip_pitch: 0.2014, l_knee: 0.6932, l_ankle_pitch: 0.4507, l_ankle_roll: -0.003, r_hip_yaw: -0.034, r_hip_roll: -0.028, r_hip_pitch: 0.2964, r_knee: 0.7383, r_ankle_pitch: 0.4009,
    r_ankle_roll: 0.0163}
- beat: 10.375
  pose: {head_pan: 0.0053, head_tilt: -0.0987, l_shoulder_pitch: 0.0082, l_shoulder_roll: 0.1828, l_elbow: 0.3746, r_shoulder_pitch: -0.0155, r_shoulder_roll: -0.2006, r_elbow: 0.3292, l_hip_yaw: -0.0336,
    l_hip_roll: -0.0095, l_hip_pitch: 0.2023, l_knee: 0.6923, l_ankle_pitch: 0.4499, l_ankle_roll: -0.0028, r_hip_yaw: -0.0328, r_hip_roll: -0.0288, r_hip_pitch: 0.2983, r_knee: 0.7386, r_ankle_pitch: 0.4003,
    r_ankle_roll: 0.0165}
- beat: 10.5
  pose: {head_pan: 0.0055, head_tilt: -0.0981, l_shoulder_pitch: 0.0059, l_shoulder_roll: 0.186, l_elbow: 0.3735, r_shoulder_pitch: -0.0128, r_shoulder_roll: -0.2025, r_elbow: 0.3293, l_hip_yaw: -0.0308,
    l_hip_roll: -0.0091, l_hip_pitch: 0.2022, l_knee: 0.6921, l_ankle_pitch: 0.4501, l_ankle_roll: -0.0029, r_hip_yaw: -0.0301, r_hip_roll: -0.0284, r_hip_pitch: 0.2993, r_knee: 0.7386, r_ankle_pitch: 0.3996,
    r_ankle_roll: 0.0164}
- beat: 10.625
  pose: {head_pan: 0.0056, head_tilt: -0.0983, l_shoulder_pitch: 0.0011, l_shoulder_roll: 0.1901, l_elbow: 0.3727, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.2035, r_elbow: 0.3263, l_hip_yaw: -0.0289,
    l_hip_roll: -0.0077, l_hip_pitch: 0.2008, l_knee: 0.693, l_ankle_pitch: 0.4515, l_ankle_roll: -0.0035, r_hip_yaw: -0.0282, r_hip_roll: -0.0269, r_hip_pitch: 0.2979, r_knee: 0.7383, r_ankle_pitch: 0.3997,
    r_ankle_roll: 0.0158}
- beat: 10.75
  pose: {head_pan: 0.0055, head_tilt: -0.0989, l_shoulder_pitch: -0.0052, l_shoulder_roll: 0.1932, l_elbow: 0.3765, r_shoulder_pitch: -0.0096, r_shoulder_roll: -0.204, r_elbow: 0.3246, l_hip_yaw: -0.0294,
    l_hip_roll: -0.0059, l_hip_pitch: 0.1996, l_knee: 0.6944, l_ankle_pitch: 0.4529, l_ankle_roll: -0.0041, r_hip_yaw: -0.0286, r_hip_roll: -0.0251, r_hip_pitch: 0.2956, r_knee: 0.7376, r_ankle_pitch: 0.4002,
    r_ankle_roll: 0.0151}
- beat: 10.875
  pose: {head_pan: 0.0054, head_tilt: -0.0995, l_shoulder_pitch: -0.01, l_shoulder_roll: 0.1945, l_elbow: 0.3797, r_shoulder_pitch: -0.0107, r_shoulder_roll: -0.2043, r_elbow: 0.3259, l_hip_yaw: -0.0302,
    l_hip_roll: -0.0048, l_hip_pitch: 0.1987, l_knee: 0.6953, l_ankle_pitch: 0.4538, l_ankle_roll: -0.0045, r_hip_yaw: -0.0294, r_hip_roll: -0.024, r_hip_pitch: 0.2939, r_knee: 0.7372, r_ankle_pitch: 0.4006,
    r_ankle_roll: 0.0148}
- beat: 11
  pose: {head_pan: 0.0054, head_tilt: -0.1, l_shoulder_pitch: -0.013, l_shoulder_roll: 0.195, l_elbow: 0.3814, r_shoulder_pitch: -0.0117, r_shoulder_roll: -0.2043, r_elbow: 0.3277, l_hip_yaw: -0.0306, l_hip_roll: -0.0043,
    l_hip_pitch: 0.1982, l_knee: 0.6957, l_ankle_pitch: 0.4543, l_ankle_roll: -0.0046, r_hip_yaw: -0.0298, r_hip_roll: -0.0235, r_hip_pitch: 0.2928, r_knee: 0.7371, r_ankle_pitch: 0.401, r_ankle_roll: 0.0146}
- beat: 11.125
  pose: {head_pan: 0.0055, head_tilt: -0.1004, l_shoulder_pitch: -0.0158, l_shoulder_roll: 0.1953, l_elbow: 0.3825, r_shoulder_pitch: -0.0128, r_shoulder_roll: -0.2042, r_elbow: 0.33, l_hip_yaw: -0.0309,
    l_hip_roll: -0.0039, l_hip_pitch: 0.1977, l_knee: 0.6961, l_ankle_pitch: 0.4547, l_ankle_roll: -0.0048, r_hip_yaw: -0.0301, r_hip_roll: -0.0232, r_hip_pitch: 0.292, r_knee: 0.737, r_ankle_pitch: 0.4013,
    r_ankle_roll: 0.0145}
- beat: 11.25
  pose: {head_pan: 0.0057, head_tilt: -0.101, l_shoulder_pitch: -0.0198, l_shoulder_roll: 0.1958, l_elbow: 0.3836, r_shoulder_pitch: -0.0142, r_shoulder_roll: -0.2038, r_elbow: 0.3339, l_hip_yaw: -0.0313,
    l_hip_roll: -0.0033, l_hip_pitch: 0.1972, l_knee: 0.6966, l_ankle_pitch: 0.4553, l_ankle_roll: -0.005, r_hip_yaw: -0.0304, r_hip_roll: -0.0225, r_hip_pitch: 0.2911, r_knee: 0.7368, r_ankle_pitch: 0.4016,
    r_ankle_roll: 0.0143}
- beat: 11.375
  pose: {head_pan: 0.0059, head_tilt: -0.1011, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.1965, l_elbow: 0.3829, r_shoulder_pitch: -0.0148, r_shoulder_roll: -0.202, r_elbow: 0.3385, l_hip_yaw: -0.0319,
    l_hip_roll: -0.0015, l_hip_pitch: 0.1981, l_knee: 0.6975, l_ankle_pitch: 0.4556, l_ankle_roll: -0.0056, r_hip_yaw: -0.031, r_hip_roll: -0.0208, r_hip_pitch: 0.2907, r_knee: 0.7355, r_ankle_pitch: 0.401,
    r_ankle_roll: 0.0136}
- beat: 11.5
  pose: {head_pan: 0.0063, head_tilt: -0.1006, l_shoulder_pitch: -0.0238, l_shoulder_roll: 0.198, l_elbow: 0.3783, r_shoulder_pitch: -0.0125, r_shoulder_roll: -0.1972, r_elbow: 0.3391, l_hip_yaw: -0.0327,
    l_hip_roll: 0.0025, l_hip_pitch: 0.2003, l_knee: 0.6996, l_ankle_pitch: 0.4562, l_ankle_roll: -0.007, r_hip_yaw: -0.0318, r_hip_roll: -0.0168, r_hip_pitch: 0.2903, r_knee: 0.7327, r_ankle_pitch: 0.3993,
    r_ankle_roll: 0.0122}
- beat: 11.625
  pose: {head_pan: 0.007, head_tilt: -0.1014, l_shoulder_pitch: -0.0222, l_shoulder_roll: 0.1993, l_elbow: 0.3761, r_shoulder_pitch: -0.0091, r_shoulder_roll: -0.193, r_elbow: 0.3376, l_hip_yaw: -0.0328,
    l_hip_roll: 0.006, l_hip_pitch: 0.1998, l_knee: 0.702, l_ankle_pitch: 0.4579, l_ankle_roll: -0.0083, r_hip_yaw: -0.032, r_hip_roll: -0.0132, r_hip_pitch: 0.2878, r_knee: 0.731, r_ankle_pitch: 0.3988,
    r_ankle_roll: 0.0109}
- beat: 11.75
  pose: {head_pan: 0.0078, head_tilt: -0.1025, l_shoulder_pitch: -0.0212, l_shoulder_roll: 0.1989, l_elbow: 0.3836, r_shoulder_pitch: -0.0068, r_shoulder_roll: -0.1928, r_elbow: 0.3384, l_hip_yaw: -0.0326,
    l_hip_roll: 0.0079, l_hip_pitch: 0.1986, l_knee: 0.7035, l_ankle_pitch: 0.4592, l_ankle_roll: -0.0089, r_hip_yaw: -0.0317, r_hip_roll: -0.0114, r_hip_pitch: 0.2857, r_knee: 0.7303, r_ankle_pitch: 0.3989,
    r_ankle_roll: 0.0103}
- beat: 11.875
  pose: {head_pan: 0.0082, head_tilt: -0.1031, l_shoulder_pitch: -0.0202, l_shoulder_roll: 0.1974, l_elbow: 0.3952, r_shoulder_pitch: -0.0063, r_shoulder_roll: -0.1943, r_elbow: 0.3401, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0089, l_hip_pitch: 0.198, l_knee: 0.7044, l_ankle_pitch: 0.4599, l_ankle_roll: -0.0092, r_hip_yaw: -0.0315, r_hip_roll: -0.0103, r_hip_pitch: 0.2845, r_knee: 0.7299, r_ankle_pitch: 0.3989,
    r_ankle_roll: 0.01}
- beat: 12
  pose: {head_pan: 0.0084, head_tilt: -0.1034, l_shoulder_pitch: -0.0192, l_shoulder_roll: 0.196, l_elbow: 0.405, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.1956, r_elbow: 0.3414, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0096, l_hip_pitch: 0.1977, l_knee: 0.705, l_ankle_pitch: 0.4604, l_ankle_roll: -0.0094, r_hip_yaw: -0.0314, r_hip_roll: -0.0097, r_hip_pitch: 0.2838, r_knee: 0.7296, r_ankle_pitch: 0.3988,
    r_ankle_roll: 0.0099}
- beat: 12.125
  pose: {head_pan: 0.0086, head_tilt: -0.1038, l_shoulder_pitch: -0.0171, l_shoulder_roll: 0.1939, l_elbow: 0.4203, r_shoulder_pitch: -0.0072, r_shoulder_roll: -0.1972, r_elbow: 0.3429, l_hip_yaw: -0.0323,
    l_hip_roll: 0.0104, l_hip_pitch: 0.1974, l_knee: 0.7058, l_ankle_pitch: 0.4608, l_ankle_roll: -0.0095, r_hip_yaw: -0.0314, r_hip_roll: -0.0089, r_hip_pitch: 0.283, r_knee: 0.7291, r_ankle_pitch: 0.3986,
    r_ankle_roll: 0.0097}
- beat: 12.25
  pose: {head_pan: 0.0088, head_tilt: -0.1045, l_shoulder_pitch: -0.012, l_shoulder_roll: 0.1901, l_elbow: 0.4532, r_shoulder_pitch: -0.0094, r_shoulder_roll: -0.1997, r_elbow: 0.3456, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0118, l_hip_pitch: 0.1972, l_knee: 0.7071, l_ankle_pitch: 0.4615, l_ankle_roll: -0.0099, r_hip_yaw: -0.0315, r_hip_roll: -0.0074, r_hip_pitch: 0.2818, r_knee: 0.7283, r_ankle_pitch: 0.3982,
    r_ankle_roll: 0.0094}
- beat: 12.375
  pose: {head_pan: 0.009, head_tilt: -0.1057, l_shoulder_pitch: -0.0003, l_shoulder_roll: 0.1854, l_elbow: 0.5253, r_shoulder_pitch: -0.0142, r_shoulder_roll: -0.2034, r_elbow: 0.3486, l_hip_yaw: -0.0335,
    l_hip_roll: 0.0138, l_hip_pitch: 0.1974, l_knee: 0.7092, l_ankle_pitch: 0.4621, l_ankle_roll: -0.0103, r_hip_yaw: -0.0325, r_hip_roll: -0.0054, r_hip_pitch: 0.28, r_knee: 0.7271, r_ankle_pitch: 0.3974,
    r_ankle_roll: 0.009}
- beat: 12.5
  pose: {head_pan: 0.009, head_tilt: -0.1087, l_shoulder_pitch: 0.0173, l_shoulder_roll: 0.1877, l_elbow: 0.643, r_shoulder_pitch: -0.0195, r_shoulder_roll: -0.2074, r_elbow: 0.3499, l_hip_yaw: -0.0373,
    l_hip_roll: 0.0145, l_hip_pitch: 0.1985, l_knee: 0.7107, l_ankle_pitch: 0.4614, l_ankle_roll: -0.0104, r_hip_yaw: -0.0363, r_hip_roll: -0.0048, r_hip_pitch: 0.2785, r_knee: 0.7263, r_ankle_pitch: 0.3968,
    r_ankle_roll: 0.0089}
- beat: 12.625
  pose: {head_pan: 0.0091, head_tilt: -0.1133, l_shoulder_pitch: 0.0446, l_shoulder_roll: 0.1932, l_elbow: 0.7738, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.2109, r_elbow: 0.3529, l_hip_yaw: -0.0413,
    l_hip_roll: 0.0128, l_hip_pitch: 0.1999, l_knee: 0.7107, l_ankle_pitch: 0.4592, l_ankle_roll: -0.0099, r_hip_yaw: -0.0403, r_hip_roll: -0.0065, r_hip_pitch: 0.2787, r_knee: 0.7268, r_ankle_pitch: 0.3965,
    r_ankle_roll: 0.0095}
- beat: 12.75
  pose: {head_pan: 0.0098, head_tilt: -0.1173, l_shoulder_pitch: 0.0746, l_shoulder_roll: 0.1976, l_elbow: 0.8724, r_shoulder_pitch: -0.0251, r_shoulder_roll: -0.2152, r_elbow: 0.3541, l_hip_yaw: -0.042,
    l_hip_roll: 0.0089, l_hip_pitch: 0.2002, l_knee: 0.7089, l_ankle_pitch: 0.4568, l_ankle_roll: -0.0085, r_hip_yaw: -0.041, r_hip_roll: -0.0105, r_hip_pitch: 0.2807, r_knee: 0.729, r_ankle_pitch: 0.3964,
    r_ankle_roll: 0.0109}
- beat: 12.875
  pose: {head_pan: 0.0104, head_tilt: -0.1199, l_shoulder_pitch: 0.0941, l_shoulder_roll: 0.2013, l_elbow: 0.9317, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.2192, r_elbow: 0.3543, l_hip_yaw: -0.0409,
    l_hip_roll: 0.0055, l_hip_pitch: 0.2, l_knee: 0.707, l_ankle_pitch: 0.4551, l_ankle_roll: -0.0074, r_hip_yaw: -0.0398, r_hip_roll: -0.0138, r_hip_pitch: 0.2827, r_knee: 0.731, r_ankle_pitch: 0.3964,
    r_ankle_roll: 0.012}
- beat: 13
  pose: {head_pan: 0.0107, head_tilt: -0.1216, l_shoulder_pitch: 0.1053, l_shoulder_roll: 0.2038, l_elbow: 0.9661, r_shoulder_pitch: -0.0238, r_shoulder_roll: -0.222, r_elbow: 0.3545, l_hip_yaw: -0.0397,
    l_hip_roll: 0.0034, l_hip_pitch: 0.1997, l_knee: 0.7057, l_ankle_pitch: 0.4541, l_ankle_roll: -0.0066, r_hip_yaw: -0.0387, r_hip_roll: -0.0159, r_hip_pitch: 0.2841, r_knee: 0.7324, r_ankle_pitch: 0.3963,
    r_ankle_roll: 0.0127}
- beat: 13.125
  pose: {head_pan: 0.011, head_tilt: -0.1235, l_shoulder_pitch: 0.117, l_shoulder_roll: 0.2064, l_elbow: 0.999, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.2248, r_elbow: 0.355, l_hip_yaw: -0.0383, l_hip_roll: 0.0011,
    l_hip_pitch: 0.1994, l_knee: 0.7043, l_ankle_pitch: 0.453, l_ankle_roll: -0.0058, r_hip_yaw: -0.0373, r_hip_roll: -0.0182, r_hip_pitch: 0.2857, r_knee: 0.7338, r_ankle_pitch: 0.3963, r_ankle_roll: 0.0135}
- beat: 13.25
  pose: {head_pan: 0.0114, head_tilt: -0.1272, l_shoulder_pitch: 0.1386, l_shoulder_roll: 0.2109, l_elbow: 1.0516, r_shoulder_pitch: -0.0203, r_shoulder_roll: -0.2294, r_elbow: 0.3565, l_hip_yaw: -0.0355,
    l_hip_roll: -0.0029, l_hip_pitch: 0.199, l_knee: 0.7018, l_ankle_pitch: 0.4512, l_ankle_roll: -0.0045, r_hip_yaw: -0.0345, r_hip_roll: -0.0222, r_hip_pitch: 0.2887, r_knee: 0.7364, r_ankle_pitch: 0.3961,
    r_ankle_roll: 0.0149}
- beat: 13.375
  pose: {head_pan: 0.0119, head_tilt: -0.1337, l_shoulder_pitch: 0.178, l_shoulder_roll: 0.2184, l_elbow: 1.1254, r_shoulder_pitch: -0.0151, r_shoulder_roll: -0.2346, r_elbow: 0.3594, l_hip_yaw: -0.03,
    l_hip_roll: -0.0092, l_hip_pitch: 0.1987, l_knee: 0.6976, l_ankle_pitch: 0.4481, l_ankle_roll: -0.0023, r_hip_yaw: -0.029, r_hip_roll: -0.0285, r_hip_pitch: 0.2942, r_knee: 0.7404, r_ankle_pitch: 0.3954,
    r_ankle_roll: 0.017}
- beat: 13.5
  pose: {head_pan: 0.0121, head_tilt: -0.1414, l_shoulder_pitch: 0.2278, l_shoulder_roll: 0.2323, l_elbow: 1.204, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.2359, r_elbow: 0.3588, l_hip_yaw: -0.0211,
    l_hip_roll: -0.0147, l_hip_pitch: 0.1991, l_knee: 0.6933, l_ankle_pitch: 0.445, l_ankle_roll: -0.0006, r_hip_yaw: -0.0201, r_hip_roll: -0.0339, r_hip_pitch: 0.3017, r_knee: 0.7441, r_ankle_pitch: 0.3932,
    r_ankle_roll: 0.0186}
- beat: 13.625
  pose: {head_pan: 0.0113, head_tilt: -0.1474, l_shoulder_pitch: 0.2747, l_shoulder_roll: 0.2495, l_elbow: 1.2642, r_shoulder_pitch: 0.0029, r_shoulder_roll: -0.2306, r_elbow: 0.3502, l_hip_yaw: -0.0139,
    l_hip_roll: -0.0164, l_hip_pitch: 0.2013, l_knee: 0.691, l_ankle_pitch: 0.4428, l_ankle_roll: -0.0004, r_hip_yaw: -0.013, r_hip_roll: -0.0355, r_hip_pitch: 0.308, r_knee: 0.745, r_ankle_pitch: 0.39,
    r_ankle_roll: 0.0188}
- beat: 13.75
  pose: {head_pan: 0.0108, head_tilt: -0.1494, l_shoulder_pitch: 0.3063, l_shoulder_roll: 0.259, l_elbow: 1.2989, r_shoulder_pitch: 0.0051, r_shoulder_roll: -0.223, r_elbow: 0.3467, l_hip_yaw: -0.0094,
    l_hip_roll: -0.0166, l_hip_pitch: 0.2041, l_knee: 0.6897, l_ankle_pitch: 0.4411, l_ankle_roll: -0.0006, r_hip_yaw: -0.0086, r_hip_roll: -0.0358, r_hip_pitch: 0.3129, r_knee: 0.7447, r_ankle_pitch: 0.3872,
    r_ankle_roll: 0.0186}
- beat: 13.875
  pose: {head_pan: 0.0108, head_tilt: -0.1494, l_shoulder_pitch: 0.3206, l_shoulder_roll: 0.2626, l_elbow: 1.3143, r_shoulder_pitch: 0.0032, r_shoulder_roll: -0.2182, r_elbow: 0.3478, l_hip_yaw: -0.0068,
    l_hip_roll: -0.0169, l_hip_pitch: 0.2058, l_knee: 0.6888, l_ankle_pitch: 0.44, l_ankle_roll: -0.0006, r_hip_yaw: -0.0059, r_hip_roll: -0.0361, r_hip_pitch: 0.316, r_knee: 0.7446, r_ankle_pitch: 0.3856,
    r_ankle_roll: 0.0186}
- beat: 14
  pose: {head_pan: 0.0109, head_tilt: -0.1492, l_shoulder_pitch: 0.327, l_shoulder_roll: 0.2641, l_elbow: 1.321, r_shoulder_pitch: 0.0011, r_shoulder_roll: -0.2156, r_elbow: 0.3491, l_hip_yaw: -0.0052,
    l_hip_roll: -0.0172, l_hip_pitch: 0.2067, l_knee: 0.6882, l_ankle_pitch: 0.4395, l_ankle_roll: -0.0006, r_hip_yaw: -0.0044, r_hip_roll: -0.0363, r_hip_pitch: 0.3177, r_knee: 0.7446, r_ankle_pitch: 0.3848,
    r_ankle_roll: 0.0186}
- beat: 14.125
  pose: {head_pan: 0.0111, head_tilt: -0.1489, l_shoulder_pitch: 0.332, l_shoulder_roll: 0.265, l_elbow: 1.3244, r_shoulder_pitch: -0.0017, r_shoulder_roll: -0.2136, r_elbow: 0.3503, l_hip_yaw: -0.0034,
    l_hip_roll: -0.0177, l_hip_pitch: 0.2071, l_knee: 0.6876, l_ankle_pitch: 0.4391, l_ankle_roll: -0.0005, r_hip_yaw: -0.0026, r_hip_roll: -0.0368, r_hip_pitch: 0.3192, r_knee: 0.7448, r_ankle_pitch: 0.3843,
    r_ankle_roll: 0.0187}
- beat: 14.25
  pose: {head_pan: 0.0114, head_tilt: -0.1486, l_shoulder_pitch: 0.3395, l_shoulder_roll: 0.2658, l_elbow: 1.3273, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.2106, r_elbow: 0.352, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0185, l_hip_pitch: 0.2073, l_knee: 0.6865, l_ankle_pitch: 0.4387, l_ankle_roll: -0.0002, r_hip_yaw: 0.0007, r_hip_roll: -0.0377, r_hip_pitch: 0.3214, r_knee: 0.7454, r_ankle_pitch: 0.3835,
    r_ankle_roll: 0.0189}
- beat: 14.375
  pose: {head_pan: 0.012, head_tilt: -0.1495, l_shoulder_pitch: 0.3512, l_shoulder_roll: 0.2648, l_elbow: 1.3274, r_shoulder_pitch: -0.0145, r_shoulder_roll: -0.207, r_elbow: 0.3548, l_hip_yaw: 0.006, l_hip_roll: -0.0197,
    l_hip_pitch: 0.2065, l_knee: 0.6851, l_ankle_pitch: 0.4388, l_ankle_roll: 0.0001, r_hip_yaw: 0.0067, r_hip_roll: -0.0389, r_hip_pitch: 0.3239, r_knee: 0.7465, r_ankle_pitch: 0.3827, r_ankle_roll: 0.0193}
- beat: 14.5
  pose: {head_pan: 0.0118, head_tilt: -0.1529, l_shoulder_pitch: 0.3677, l_shoulder_roll: 0.2643, l_elbow: 1.3315, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.2041, r_elbow: 0.3639, l_hip_yaw: 0.0109,
    l_hip_roll: -0.0191, l_hip_pitch: 0.2057, l_knee: 0.685, l_ankle_pitch: 0.4395, l_ankle_roll: -0.0001, r_hip_yaw: 0.0116, r_hip_roll: -0.0383, r_hip_pitch: 0.3251, r_knee: 0.7466, r_ankle_pitch: 0.3817,
    r_ankle_roll: 0.0191}
- beat: 14.625
  pose: {head_pan: 0.0111, head_tilt: -0.1563, l_shoulder_pitch: 0.3826, l_shoulder_roll: 0.2716, l_elbow: 1.3409, r_shoulder_pitch: -0.0377, r_shoulder_roll: -0.2045, r_elbow: 0.377, l_hip_yaw: 0.0121,
    l_hip_roll: -0.0167, l_hip_pitch: 0.2069, l_knee: 0.6861, l_ankle_pitch: 0.44, l_ankle_roll: -0.0011, r_hip_yaw: 0.0129, r_hip_roll: -0.0358, r_hip_pitch: 0.3253, r_knee: 0.7449, r_ankle_pitch: 0.3804,
    r_ankle_roll: 0.0181}
- beat: 14.75
  pose: {head_pan: 0.0111, head_tilt: -0.1583, l_shoulder_pitch: 0.3892, l_shoulder_roll: 0.2789, l_elbow: 1.351, r_shoulder_pitch: -0.0432, r_shoulder_roll: -0.2066, r_elbow: 0.3843, l_hip_yaw: 0.0138,
    l_hip_roll: -0.0144, l_hip_pitch: 0.2084, l_knee: 0.6869, l_ankle_pitch: 0.4403, l_ankle_roll: -0.0018, r_hip_yaw: 0.0146, r_hip_roll: -0.0336, r_hip_pitch: 0.3262, r_knee: 0.7431, r_ankle_pitch: 0.3787,
    r_ankle_roll: 0.0173}
- beat: 14.875
  pose: {head_pan: 0.0114, head_tilt: -0.1593, l_shoulder_pitch: 0.3912, l_shoulder_roll: 0.2823, l_elbow: 1.358, r_shoulder_pitch: -0.044, r_shoulder_roll: -0.2079, r_elbow: 0.3863, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0131, l_hip_pitch: 0.2094, l_knee: 0.6874, l_ankle_pitch: 0.4405, l_ankle_roll: -0.0023, r_hip_yaw: 0.0163, r_hip_roll: -0.0322, r_hip_pitch: 0.3271, r_knee: 0.7421, r_ankle_pitch: 0.3775,
    r_ankle_roll: 0.0169}
- beat: 15
  pose: {head_pan: 0.0116, head_tilt: -0.1598, l_shoulder_pitch: 0.392, l_shoulder_roll: 0.2837, l_elbow: 1.3618, r_shoulder_pitch: -0.0438, r_shoulder_roll: -0.2085, r_elbow: 0.3867, l_hip_yaw: 0.0166,
    l_hip_roll: -0.0123, l_hip_pitch: 0.2099, l_knee: 0.6876, l_ankle_pitch: 0.4406, l_ankle_roll: -0.0026, r_hip_yaw: 0.0173, r_hip_roll: -0.0315, r_hip_pitch: 0.3276, r_knee: 0.7414, r_ankle_pitch: 0.3768,
    r_ankle_roll: 0.0166}
- beat: 15.125
  pose: {head_pan: 0.0117, head_tilt: -0.1601, l_shoulder_pitch: 0.3928, l_shoulder_roll: 0.2846, l_elbow: 1.3644, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.209, r_elbow: 0.3866, l_hip_yaw: 0.0176,
    l_hip_roll: -0.0115, l_hip_pitch: 0.2106, l_knee: 0.6879, l_ankle_pitch: 0.4407, l_ankle_roll: -0.0028, r_hip_yaw: 0.0183, r_hip_roll: -0.0306, r_hip_pitch: 0.3282, r_knee: 0.7407, r_ankle_pitch: 0.376,
    r_ankle_roll: 0.0163}
- beat: 15.25
  pose: {head_pan: 0.0118, head_tilt: -0.1603, l_shoulder_pitch: 0.3941, l_shoulder_roll: 0.2858, l_elbow: 1.3669, r_shoulder_pitch: -0.0413, r_shoulder_roll: -0.2098, r_elbow: 0.3861, l_hip_yaw: 0.0193,
    l_hip_roll: -0.01, l_hip_pitch: 0.2119, l_knee: 0.6884, l_ankle_pitch: 0.4408, l_ankle_roll: -0.0033, r_hip_yaw: 0.02, r_hip_roll: -0.0292, r_hip_pitch: 0.3292, r_knee: 0.7395, r_ankle_pitch: 0.3745,
    r_ankle_roll: 0.0159}
- beat: 15.375
  pose: {head_pan: 0.0116, head_tilt: -0.1602, l_shoulder_pitch: 0.3969, l_shoulder_roll: 0.2882, l_elbow: 1.3664, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.2115, r_elbow: 0.3846, l_hip_yaw: 0.0217,
    l_hip_roll: -0.0079, l_hip_pitch: 0.214, l_knee: 0.6892, l_ankle_pitch: 0.4409, l_ankle_roll: -0.004, r_hip_yaw: 0.0224, r_hip_roll: -0.027, r_hip_pitch: 0.3308, r_knee: 0.7376, r_ankle_pitch: 0.3723,
    r_ankle_roll: 0.0152}
- beat: 15.5
  pose: {head_pan: 0.0114, head_tilt: -0.1605, l_shoulder_pitch: 0.4007, l_shoulder_roll: 0.2907, l_elbow: 1.3648, r_shoulder_pitch: -0.0332, r_shoulder_roll: -0.2129, r_elbow: 0.3813, l_hip_yaw: 0.024,
    l_hip_roll: -0.0055, l_hip_pitch: 0.2146, l_knee: 0.6904, l_ankle_pitch: 0.4416, l_ankle_roll: -0.0048, r_hip_yaw: 0.0247, r_hip_roll: -0.0247, r_hip_pitch: 0.3311, r_knee: 0.7361, r_ankle_pitch: 0.3708,
    r_ankle_roll: 0.0144}
- beat: 15.625
  pose: {head_pan: 0.0116, head_tilt: -0.1621, l_shoulder_pitch: 0.4006, l_shoulder_roll: 0.2929, l_elbow: 1.3671, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.2122, r_elbow: 0.3813, l_hip_yaw: 0.0256,
    l_hip_roll: -0.0034, l_hip_pitch: 0.2131, l_knee: 0.6917, l_ankle_pitch: 0.4432, l_ankle_roll: -0.0056, r_hip_yaw: 0.0263, r_hip_roll: -0.0225, r_hip_pitch: 0.3292, r_knee: 0.7354, r_ankle_pitch: 0.3708,
    r_ankle_roll: 0.0136}
- beat: 15.75
  pose: {head_pan: 0.0119, head_tilt: -0.1627, l_shoulder_pitch: 0.3948, l_shoulder_roll: 0.2971, l_elbow: 1.3722, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.2116, r_elbow: 0.3851, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0023, l_hip_pitch: 0.2121, l_knee: 0.6923, l_ankle_pitch: 0.4442, l_ankle_roll: -0.006, r_hip_yaw: 0.0276, r_hip_roll: -0.0215, r_hip_pitch: 0.3283, r_knee: 0.7353, r_ankle_pitch: 0.3709,
    r_ankle_roll: 0.0132}
- beat: 15.875
  pose: {head_pan: 0.012, head_tilt: -0.1627, l_shoulder_pitch: 0.3905, l_shoulder_roll: 0.2997, l_elbow: 1.3759, r_shoulder_pitch: -0.033, r_shoulder_roll: -0.2115, r_elbow: 0.3875, l_hip_yaw: 0.0274,
    l_hip_roll: -0.002, l_hip_pitch: 0.2118, l_knee: 0.6924, l_ankle_pitch: 0.4444, l_ankle_roll: -0.0061, r_hip_yaw: 0.0281, r_hip_roll: -0.0211, r_hip_pitch: 0.3281, r_knee: 0.7352, r_ankle_pitch: 0.371,
    r_ankle_roll: 0.0131}
- beat: 16
  pose: {head_pan: 0.0121, head_tilt: -0.1626, l_shoulder_pitch: 0.3882, l_shoulder_roll: 0.3009, l_elbow: 1.3779, r_shoulder_pitch: -0.0333, r_shoulder_roll: -0.2115, r_elbow: 0.3886, l_hip_yaw: 0.0275,
    l_hip_roll: -0.0019, l_hip_pitch: 0.2117, l_knee: 0.6924, l_ankle_pitch: 0.4445, l_ankle_roll: -0.0062, r_hip_yaw: 0.0282, r_hip_roll: -0.0211, r_hip_pitch: 0.328, r_knee: 0.7352, r_ankle_pitch: 0.371,
    r_ankle_roll: 0.013}
