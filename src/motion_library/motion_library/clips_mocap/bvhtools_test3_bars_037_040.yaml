# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_037_040
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 37-40, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0252, head_tilt: -0.347, l_shoulder_pitch: -0.1031, l_shoulder_roll: 0.2011, l_elbow: 0.3893, r_shoulder_pitch: -0.0876, r_shoulder_roll: -0.164, r_elbow: 0.2899, l_hip_yaw: -0.1074,
    l_hip_roll: -0.0482, l_hip_pitch: 0.3041, l_knee: 0.6703, l_ankle_pitch: 0.4013, l_ankle_roll: 0.0401, r_hip_yaw: -0.1049, r_hip_roll: 0.0234, r_hip_pitch: 0.382, r_knee: 0.7075, r_ankle_pitch: 0.3606,
    r_ankle_roll: -0.0317}
- beat: 0.125
  pose: {head_pan: 0.0252, head_tilt: -0.347, l_shoulder_pitch: -0.1024, l_shoulder_roll: 0.2009, l_elbow: 0.3913, r_shoulder_pitch: -0.0884, r_shoulder_roll: -0.1652, r_elbow: 0.288, l_hip_yaw: -0.1066,
    l_hip_roll: -0.0463, l_hip_pitch: 0.3034, l_knee: 0.6721, l_ankle_pitch: 0.4028, l_ankle_roll: 0.0395, r_hip_yaw: -0.1041, r_hip_roll: 0.0255, r_hip_pitch: 0.38, r_knee: 0.7062, r_ankle_pitch: 0.3603,
    r_ankle_roll: -0.0323}
- beat: 0.25
  pose: {head_pan: 0.0253, head_tilt: -0.3471, l_shoulder_pitch: -0.102, l_shoulder_roll: 0.2012, l_elbow: 0.3974, r_shoulder_pitch: -0.0906, r_shoulder_roll: -0.1679, r_elbow: 0.2861, l_hip_yaw: -0.1056,
    l_hip_roll: -0.0432, l_hip_pitch: 0.3024, l_knee: 0.6749, l_ankle_pitch: 0.405, l_ankle_roll: 0.0386, r_hip_yaw: -0.1033, r_hip_roll: 0.0286, r_hip_pitch: 0.377, r_knee: 0.7043, r_ankle_pitch: 0.3599,
    r_ankle_roll: -0.0333}
- beat: 0.375
  pose: {head_pan: 0.0254, head_tilt: -0.3473, l_shoulder_pitch: -0.102, l_shoulder_roll: 0.2036, l_elbow: 0.4107, r_shoulder_pitch: -0.0956, r_shoulder_roll: -0.174, r_elbow: 0.2861, l_hip_yaw: -0.1059,
    l_hip_roll: -0.0389, l_hip_pitch: 0.3019, l_knee: 0.6785, l_ankle_pitch: 0.4076, l_ankle_roll: 0.0373, r_hip_yaw: -0.1037, r_hip_roll: 0.0328, r_hip_pitch: 0.3732, r_knee: 0.7015, r_ankle_pitch: 0.3593,
    r_ankle_roll: -0.0345}
- beat: 0.5
  pose: {head_pan: 0.0252, head_tilt: -0.3466, l_shoulder_pitch: -0.1022, l_shoulder_roll: 0.2071, l_elbow: 0.4217, r_shoulder_pitch: -0.0978, r_shoulder_roll: -0.1822, r_elbow: 0.2863, l_hip_yaw: -0.1067,
    l_hip_roll: -0.0343, l_hip_pitch: 0.3026, l_knee: 0.6823, l_ankle_pitch: 0.4097, l_ankle_roll: 0.036, r_hip_yaw: -0.1046, r_hip_roll: 0.0374, r_hip_pitch: 0.37, r_knee: 0.6982, r_ankle_pitch: 0.3582,
    r_ankle_roll: -0.0358}
- beat: 0.625
  pose: {head_pan: 0.0262, head_tilt: -0.3431, l_shoulder_pitch: -0.1056, l_shoulder_roll: 0.2064, l_elbow: 0.4292, r_shoulder_pitch: -0.0916, r_shoulder_roll: -0.1865, r_elbow: 0.2841, l_hip_yaw: -0.1035,
    l_hip_roll: -0.031, l_hip_pitch: 0.3029, l_knee: 0.6849, l_ankle_pitch: 0.4117, l_ankle_roll: 0.035, r_hip_yaw: -0.1013, r_hip_roll: 0.0409, r_hip_pitch: 0.369, r_knee: 0.6957, r_ankle_pitch: 0.3564,
    r_ankle_roll: -0.0369}
- beat: 0.75
  pose: {head_pan: 0.0275, head_tilt: -0.3399, l_shoulder_pitch: -0.1088, l_shoulder_roll: 0.2043, l_elbow: 0.4343, r_shoulder_pitch: -0.0859, r_shoulder_roll: -0.1863, r_elbow: 0.2825, l_hip_yaw: -0.1006,
    l_hip_roll: -0.0292, l_hip_pitch: 0.3028, l_knee: 0.6863, l_ankle_pitch: 0.4129, l_ankle_roll: 0.0345, r_hip_yaw: -0.0985, r_hip_roll: 0.0428, r_hip_pitch: 0.3685, r_knee: 0.6944, r_ankle_pitch: 0.3553,
    r_ankle_roll: -0.0375}
- beat: 0.875
  pose: {head_pan: 0.028, head_tilt: -0.3382, l_shoulder_pitch: -0.1106, l_shoulder_roll: 0.2032, l_elbow: 0.4356, r_shoulder_pitch: -0.0836, r_shoulder_roll: -0.186, r_elbow: 0.2832, l_hip_yaw: -0.0998,
    l_hip_roll: -0.0281, l_hip_pitch: 0.3026, l_knee: 0.6873, l_ankle_pitch: 0.4137, l_ankle_roll: 0.0341, r_hip_yaw: -0.0977, r_hip_roll: 0.0439, r_hip_pitch: 0.3677, r_knee: 0.6937, r_ankle_pitch: 0.355,
    r_ankle_roll: -0.0379}
- beat: 1
  pose: {head_pan: 0.0281, head_tilt: -0.3374, l_shoulder_pitch: -0.1117, l_shoulder_roll: 0.2027, l_elbow: 0.4355, r_shoulder_pitch: -0.0825, r_shoulder_roll: -0.186, r_elbow: 0.2842, l_hip_yaw: -0.0997,
    l_hip_roll: -0.0274, l_hip_pitch: 0.3024, l_knee: 0.6879, l_ankle_pitch: 0.4142, l_ankle_roll: 0.0339, r_hip_yaw: -0.0976, r_hip_roll: 0.0447, r_hip_pitch: 0.367, r_knee: 0.6933, r_ankle_pitch: 0.3549,
    r_ankle_roll: -0.0381}
- beat: 1.125
  pose: {head_pan: 0.0282, head_tilt: -0.3367, l_shoulder_pitch: -0.1128, l_shoulder_roll: 0.2025, l_elbow: 0.4335, r_shoulder_pitch: -0.0815, r_shoulder_roll: -0.1862, r_elbow: 0.2856, l_hip_yaw: -0.0998,
    l_hip_roll: -0.0264, l_hip_pitch: 0.3022, l_knee: 0.6888, l_ankle_pitch: 0.4148, l_ankle_roll: 0.0336, r_hip_yaw: -0.0977, r_hip_roll: 0.0457, r_hip_pitch: 0.3661, r_knee: 0.6926, r_ankle_pitch: 0.3548,
    r_ankle_roll: -0.0384}
- beat: 1.25
  pose: {head_pan: 0.028, head_tilt: -0.3354, l_shoulder_pitch: -0.1141, l_shoulder_roll: 0.2021, l_elbow: 0.4273, r_shoulder_pitch: -0.0795, r_shoulder_roll: -0.1869, r_elbow: 0.288, l_hip_yaw: -0.1, l_hip_roll: -0.0243,
    l_hip_pitch: 0.3021, l_knee: 0.6906, l_ankle_pitch: 0.416, l_ankle_roll: 0.033, r_hip_yaw: -0.098, r_hip_roll: 0.0477, r_hip_pitch: 0.3644, r_knee: 0.6913, r_ankle_pitch: 0.3545, r_ankle_roll: -0.0391}
- beat: 1.375
  pose: {head_pan: 0.027, head_tilt: -0.3324, l_shoulder_pitch: -0.1141, l_shoulder_roll: 0.2016, l_elbow: 0.4074, r_shoulder_pitch: -0.0758, r_shoulder_roll: -0.1873, r_elbow: 0.2926, l_hip_yaw: -0.0995,
    l_hip_roll: -0.0196, l_hip_pitch: 0.3026, l_knee: 0.6944, l_ankle_pitch: 0.4185, l_ankle_roll: 0.0315, r_hip_yaw: -0.0976, r_hip_roll: 0.0524, r_hip_pitch: 0.3616, r_knee: 0.6882, r_ankle_pitch: 0.3534,
    r_ankle_roll: -0.0405}
- beat: 1.5
  pose: {head_pan: 0.0245, head_tilt: -0.3263, l_shoulder_pitch: -0.1108, l_shoulder_roll: 0.2037, l_elbow: 0.3673, r_shoulder_pitch: -0.0713, r_shoulder_roll: -0.1837, r_elbow: 0.2993, l_hip_yaw: -0.0955,
    l_hip_roll: -0.0118, l_hip_pitch: 0.3032, l_knee: 0.7003, l_ankle_pitch: 0.4228, l_ankle_roll: 0.0289, r_hip_yaw: -0.0936, r_hip_roll: 0.0603, r_hip_pitch: 0.358, r_knee: 0.683, r_ankle_pitch: 0.3507,
    r_ankle_roll: -0.0433}
- beat: 1.625
  pose: {head_pan: 0.0219, head_tilt: -0.3197, l_shoulder_pitch: -0.1059, l_shoulder_roll: 0.2108, l_elbow: 0.3329, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.177, r_elbow: 0.2965, l_hip_yaw: -0.0885,
    l_hip_roll: -0.0045, l_hip_pitch: 0.301, l_knee: 0.7063, l_ankle_pitch: 0.4284, l_ankle_roll: 0.0262, r_hip_yaw: -0.0868, r_hip_roll: 0.0678, r_hip_pitch: 0.3534, r_knee: 0.6791, r_ankle_pitch: 0.3488,
    r_ankle_roll: -0.0461}
- beat: 1.75
  pose: {head_pan: 0.0194, head_tilt: -0.3136, l_shoulder_pitch: -0.1013, l_shoulder_roll: 0.2184, l_elbow: 0.3127, r_shoulder_pitch: -0.057, r_shoulder_roll: -0.1732, r_elbow: 0.2867, l_hip_yaw: -0.0823,
    l_hip_roll: 0.0007, l_hip_pitch: 0.2972, l_knee: 0.7111, l_ankle_pitch: 0.4335, l_ankle_roll: 0.0243, r_hip_yaw: -0.0809, r_hip_roll: 0.0731, r_hip_pitch: 0.3484, r_knee: 0.6769, r_ankle_pitch: 0.3482,
    r_ankle_roll: -0.0481}
- beat: 1.875
  pose: {head_pan: 0.0172, head_tilt: -0.3089, l_shoulder_pitch: -0.1003, l_shoulder_roll: 0.223, l_elbow: 0.302, r_shoulder_pitch: -0.0541, r_shoulder_roll: -0.1717, r_elbow: 0.2804, l_hip_yaw: -0.0782,
    l_hip_roll: 0.0039, l_hip_pitch: 0.2939, l_knee: 0.7142, l_ankle_pitch: 0.4372, l_ankle_roll: 0.0231, r_hip_yaw: -0.077, r_hip_roll: 0.0764, r_hip_pitch: 0.3445, r_knee: 0.6759, r_ankle_pitch: 0.3483,
    r_ankle_roll: -0.0494}
- beat: 2
  pose: {head_pan: 0.0157, head_tilt: -0.3058, l_shoulder_pitch: -0.1007, l_shoulder_roll: 0.2256, l_elbow: 0.2966, r_shoulder_pitch: -0.0531, r_shoulder_roll: -0.171, r_elbow: 0.2771, l_hip_yaw: -0.0758,
    l_hip_roll: 0.0058, l_hip_pitch: 0.2916, l_knee: 0.716, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0225, r_hip_yaw: -0.0747, r_hip_roll: 0.0783, r_hip_pitch: 0.342, r_knee: 0.6754, r_ankle_pitch: 0.3485,
    r_ankle_roll: -0.0501}
- beat: 2.125
  pose: {head_pan: 0.0139, head_tilt: -0.3022, l_shoulder_pitch: -0.1024, l_shoulder_roll: 0.2279, l_elbow: 0.2931, r_shoulder_pitch: -0.0535, r_shoulder_roll: -0.1698, r_elbow: 0.2746, l_hip_yaw: -0.0733,
    l_hip_roll: 0.0075, l_hip_pitch: 0.2889, l_knee: 0.7178, l_ankle_pitch: 0.4419, l_ankle_roll: 0.0219, r_hip_yaw: -0.0723, r_hip_roll: 0.0801, r_hip_pitch: 0.3392, r_knee: 0.6751, r_ankle_pitch: 0.3491,
    r_ankle_roll: -0.0508}
- beat: 2.25
  pose: {head_pan: 0.0108, head_tilt: -0.2955, l_shoulder_pitch: -0.1059, l_shoulder_roll: 0.232, l_elbow: 0.2892, r_shoulder_pitch: -0.0557, r_shoulder_roll: -0.1674, r_elbow: 0.2718, l_hip_yaw: -0.0689,
    l_hip_roll: 0.0101, l_hip_pitch: 0.2838, l_knee: 0.7206, l_ankle_pitch: 0.4462, l_ankle_roll: 0.0209, r_hip_yaw: -0.0683, r_hip_roll: 0.0828, r_hip_pitch: 0.3342, r_knee: 0.675, r_ankle_pitch: 0.3502,
    r_ankle_roll: -0.0518}
- beat: 2.375
  pose: {head_pan: 0.006, head_tilt: -0.2835, l_shoulder_pitch: -0.1109, l_shoulder_roll: 0.2386, l_elbow: 0.2862, r_shoulder_pitch: -0.0647, r_shoulder_roll: -0.1632, r_elbow: 0.2738, l_hip_yaw: -0.0613,
    l_hip_roll: 0.0133, l_hip_pitch: 0.2741, l_knee: 0.7244, l_ankle_pitch: 0.4532, l_ankle_roll: 0.0196, r_hip_yaw: -0.0611, r_hip_roll: 0.0862, r_hip_pitch: 0.3259, r_knee: 0.6759, r_ankle_pitch: 0.3529,
    r_ankle_roll: -0.0533}
- beat: 2.5
  pose: {head_pan: 0.0025, head_tilt: -0.2685, l_shoulder_pitch: -0.1146, l_shoulder_roll: 0.2445, l_elbow: 0.2774, r_shoulder_pitch: -0.0815, r_shoulder_roll: -0.1615, r_elbow: 0.2932, l_hip_yaw: -0.0466,
    l_hip_roll: 0.0151, l_hip_pitch: 0.2583, l_knee: 0.7272, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0188, r_hip_yaw: -0.0471, r_hip_roll: 0.0883, r_hip_pitch: 0.3159, r_knee: 0.6795, r_ankle_pitch: 0.357,
    r_ankle_roll: -0.0544}
- beat: 2.625
  pose: {head_pan: 0.0016, head_tilt: -0.2535, l_shoulder_pitch: -0.1177, l_shoulder_roll: 0.2455, l_elbow: 0.2742, r_shoulder_pitch: -0.0884, r_shoulder_roll: -0.1606, r_elbow: 0.312, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0155, l_hip_pitch: 0.2413, l_knee: 0.7282, l_ankle_pitch: 0.4711, l_ankle_roll: 0.0185, r_hip_yaw: -0.0274, r_hip_roll: 0.089, r_hip_pitch: 0.3083, r_knee: 0.6845, r_ankle_pitch: 0.3604,
    r_ankle_roll: -0.055}
- beat: 2.75
  pose: {head_pan: 0.0007, head_tilt: -0.2415, l_shoulder_pitch: -0.1167, l_shoulder_roll: 0.2451, l_elbow: 0.2921, r_shoulder_pitch: -0.0886, r_shoulder_roll: -0.1581, r_elbow: 0.3203, l_hip_yaw: -0.0107,
    l_hip_roll: 0.0159, l_hip_pitch: 0.2287, l_knee: 0.7286, l_ankle_pitch: 0.4773, l_ankle_roll: 0.0182, r_hip_yaw: -0.0124, r_hip_roll: 0.0895, r_hip_pitch: 0.3031, r_knee: 0.6885, r_ankle_pitch: 0.3626,
    r_ankle_roll: -0.0555}
- beat: 2.875
  pose: {head_pan: -0.0001, head_tilt: -0.2349, l_shoulder_pitch: -0.1125, l_shoulder_roll: 0.2454, l_elbow: 0.3116, r_shoulder_pitch: -0.0885, r_shoulder_roll: -0.1559, r_elbow: 0.3231, l_hip_yaw: -0.0018,
    l_hip_roll: 0.0161, l_hip_pitch: 0.2211, l_knee: 0.7289, l_ankle_pitch: 0.4807, l_ankle_roll: 0.018, r_hip_yaw: -0.0038, r_hip_roll: 0.0898, r_hip_pitch: 0.2999, r_knee: 0.691, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.0557}
- beat: 3
  pose: {head_pan: -0.0005, head_tilt: -0.2315, l_shoulder_pitch: -0.1085, l_shoulder_roll: 0.2459, l_elbow: 0.3246, r_shoulder_pitch: -0.0882, r_shoulder_roll: -0.1545, r_elbow: 0.3238, l_hip_yaw: 0.0032,
    l_hip_roll: 0.0162, l_hip_pitch: 0.2168, l_knee: 0.729, l_ankle_pitch: 0.4826, l_ankle_roll: 0.0179, r_hip_yaw: 0.001, r_hip_roll: 0.09, r_hip_pitch: 0.2981, r_knee: 0.6926, r_ankle_pitch: 0.3648, r_ankle_roll: -0.0559}
- beat: 3.125
  pose: {head_pan: -0.0008, head_tilt: -0.2281, l_shoulder_pitch: -0.1017, l_shoulder_roll: 0.2467, l_elbow: 0.3368, r_shoulder_pitch: -0.0865, r_shoulder_roll: -0.1528, r_elbow: 0.3227, l_hip_yaw: 0.0082,
    l_hip_roll: 0.0163, l_hip_pitch: 0.213, l_knee: 0.7289, l_ankle_pitch: 0.4841, l_ankle_roll: 0.0178, r_hip_yaw: 0.0058, r_hip_roll: 0.09, r_hip_pitch: 0.2968, r_knee: 0.694, r_ankle_pitch: 0.3652, r_ankle_roll: -0.056}
- beat: 3.25
  pose: {head_pan: -0.0012, head_tilt: -0.222, l_shoulder_pitch: -0.0873, l_shoulder_roll: 0.2481, l_elbow: 0.3541, r_shoulder_pitch: -0.0819, r_shoulder_roll: -0.1497, r_elbow: 0.3189, l_hip_yaw: 0.0164,
    l_hip_roll: 0.0162, l_hip_pitch: 0.2076, l_knee: 0.7286, l_ankle_pitch: 0.4862, l_ankle_roll: 0.0176, r_hip_yaw: 0.0138, r_hip_roll: 0.0899, r_hip_pitch: 0.2956, r_knee: 0.6962, r_ankle_pitch: 0.3656,
    r_ankle_roll: -0.0561}
- beat: 3.375
  pose: {head_pan: -0.0021, head_tilt: -0.2107, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.2484, l_elbow: 0.3684, r_shoulder_pitch: -0.0699, r_shoulder_roll: -0.1451, r_elbow: 0.3085, l_hip_yaw: 0.0281,
    l_hip_roll: 0.0156, l_hip_pitch: 0.202, l_knee: 0.7277, l_ankle_pitch: 0.4879, l_ankle_roll: 0.0176, r_hip_yaw: 0.0253, r_hip_roll: 0.0893, r_hip_pitch: 0.296, r_knee: 0.6989, r_ankle_pitch: 0.3649,
    r_ankle_roll: -0.0562}
- beat: 3.5
  pose: {head_pan: -0.0041, head_tilt: -0.1962, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.2404, l_elbow: 0.3706, r_shoulder_pitch: -0.0562, r_shoulder_roll: -0.142, r_elbow: 0.2964, l_hip_yaw: 0.0359,
    l_hip_roll: 0.014, l_hip_pitch: 0.1992, l_knee: 0.7264, l_ankle_pitch: 0.4878, l_ankle_roll: 0.0181, r_hip_yaw: 0.0329, r_hip_roll: 0.0876, r_hip_pitch: 0.2977, r_knee: 0.7011, r_ankle_pitch: 0.3639,
    r_ankle_roll: -0.0555}
- beat: 3.625
  pose: {head_pan: -0.0056, head_tilt: -0.1838, l_shoulder_pitch: 0.0057, l_shoulder_roll: 0.2276, l_elbow: 0.3812, r_shoulder_pitch: -0.0523, r_shoulder_roll: -0.1421, r_elbow: 0.2961, l_hip_yaw: 0.0363,
    l_hip_roll: 0.0103, l_hip_pitch: 0.1988, l_knee: 0.7243, l_ankle_pitch: 0.4859, l_ankle_roll: 0.0196, r_hip_yaw: 0.0333, r_hip_roll: 0.084, r_hip_pitch: 0.2995, r_knee: 0.7033, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.0541}
- beat: 3.75
  pose: {head_pan: -0.0056, head_tilt: -0.1754, l_shoulder_pitch: 0.0231, l_shoulder_roll: 0.2165, l_elbow: 0.3949, r_shoulder_pitch: -0.051, r_shoulder_roll: -0.144, r_elbow: 0.2986, l_hip_yaw: 0.0351,
    l_hip_roll: 0.0062, l_hip_pitch: 0.199, l_knee: 0.7219, l_ankle_pitch: 0.4836, l_ankle_roll: 0.0213, r_hip_yaw: 0.0322, r_hip_roll: 0.08, r_hip_pitch: 0.3014, r_knee: 0.7054, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0525}
- beat: 3.875
  pose: {head_pan: -0.0052, head_tilt: -0.1707, l_shoulder_pitch: 0.0291, l_shoulder_roll: 0.2088, l_elbow: 0.4019, r_shoulder_pitch: -0.0482, r_shoulder_roll: -0.1461, r_elbow: 0.2981, l_hip_yaw: 0.0344,
    l_hip_roll: 0.0034, l_hip_pitch: 0.1988, l_knee: 0.7203, l_ankle_pitch: 0.4822, l_ankle_roll: 0.0224, r_hip_yaw: 0.0315, r_hip_roll: 0.0772, r_hip_pitch: 0.3025, r_knee: 0.707, r_ankle_pitch: 0.3651,
    r_ankle_roll: -0.0514}
- beat: 4
  pose: {head_pan: -0.0048, head_tilt: -0.1682, l_shoulder_pitch: 0.031, l_shoulder_roll: 0.2039, l_elbow: 0.4047, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1477, r_elbow: 0.2969, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0017, l_hip_pitch: 0.1986, l_knee: 0.7193, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0231, r_hip_yaw: 0.031, r_hip_roll: 0.0755, r_hip_pitch: 0.3031, r_knee: 0.708, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0507}
- beat: 4.125
  pose: {head_pan: -0.0044, head_tilt: -0.1661, l_shoulder_pitch: 0.0319, l_shoulder_roll: 0.1987, l_elbow: 0.405, r_shoulder_pitch: -0.0429, r_shoulder_roll: -0.1497, r_elbow: 0.2948, l_hip_yaw: 0.0329,
    l_hip_roll: -0.0001, l_hip_pitch: 0.1984, l_knee: 0.7183, l_ankle_pitch: 0.4806, l_ankle_roll: 0.0239, r_hip_yaw: 0.03, r_hip_roll: 0.0738, r_hip_pitch: 0.3035, r_knee: 0.709, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.05}
- beat: 4.25
  pose: {head_pan: -0.0038, head_tilt: -0.1633, l_shoulder_pitch: 0.0332, l_shoulder_roll: 0.1896, l_elbow: 0.402, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1534, r_elbow: 0.2905, l_hip_yaw: 0.0302,
    l_hip_roll: -0.0031, l_hip_pitch: 0.1981, l_knee: 0.7168, l_ankle_pitch: 0.4793, l_ankle_roll: 0.0252, r_hip_yaw: 0.0273, r_hip_roll: 0.0708, r_hip_pitch: 0.3038, r_knee: 0.7106, r_ankle_pitch: 0.3674,
    r_ankle_roll: -0.0488}
- beat: 4.375
  pose: {head_pan: -0.0029, head_tilt: -0.1611, l_shoulder_pitch: 0.0347, l_shoulder_roll: 0.1749, l_elbow: 0.3895, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.1585, r_elbow: 0.2821, l_hip_yaw: 0.0233,
    l_hip_roll: -0.0077, l_hip_pitch: 0.1978, l_knee: 0.7148, l_ankle_pitch: 0.4772, l_ankle_roll: 0.0272, r_hip_yaw: 0.0203, r_hip_roll: 0.0663, r_hip_pitch: 0.303, r_knee: 0.713, r_ankle_pitch: 0.3701,
    r_ankle_roll: -0.0469}
- beat: 4.5
  pose: {head_pan: -0.0024, head_tilt: -0.1622, l_shoulder_pitch: 0.0221, l_shoulder_roll: 0.1583, l_elbow: 0.3674, r_shoulder_pitch: -0.0357, r_shoulder_roll: -0.1614, r_elbow: 0.2755, l_hip_yaw: 0.0105,
    l_hip_roll: -0.0127, l_hip_pitch: 0.1961, l_knee: 0.7132, l_ankle_pitch: 0.4756, l_ankle_roll: 0.0294, r_hip_yaw: 0.0074, r_hip_roll: 0.0614, r_hip_pitch: 0.2988, r_knee: 0.7159, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0448}
- beat: 4.625
  pose: {head_pan: -0.0024, head_tilt: -0.1663, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.1441, l_elbow: 0.3351, r_shoulder_pitch: -0.051, r_shoulder_roll: -0.1636, r_elbow: 0.2808, l_hip_yaw: -0.004,
    l_hip_roll: -0.0178, l_hip_pitch: 0.1904, l_knee: 0.7121, l_ankle_pitch: 0.4761, l_ankle_roll: 0.0315, r_hip_yaw: -0.0073, r_hip_roll: 0.0564, r_hip_pitch: 0.2904, r_knee: 0.72, r_ankle_pitch: 0.384,
    r_ankle_roll: -0.0427}
- beat: 4.75
  pose: {head_pan: -0.0021, head_tilt: -0.169, l_shoulder_pitch: -0.0471, l_shoulder_roll: 0.1389, l_elbow: 0.3024, r_shoulder_pitch: -0.0614, r_shoulder_roll: -0.1653, r_elbow: 0.2849, l_hip_yaw: -0.0135,
    l_hip_roll: -0.0217, l_hip_pitch: 0.1854, l_knee: 0.711, l_ankle_pitch: 0.4769, l_ankle_roll: 0.033, r_hip_yaw: -0.0171, r_hip_roll: 0.0525, r_hip_pitch: 0.2841, r_knee: 0.7234, r_ankle_pitch: 0.3905,
    r_ankle_roll: -0.0412}
- beat: 4.875
  pose: {head_pan: -0.0017, head_tilt: -0.1697, l_shoulder_pitch: -0.0641, l_shoulder_roll: 0.1403, l_elbow: 0.2815, r_shoulder_pitch: -0.0647, r_shoulder_roll: -0.1658, r_elbow: 0.2841, l_hip_yaw: -0.0181,
    l_hip_roll: -0.0238, l_hip_pitch: 0.1834, l_knee: 0.7101, l_ankle_pitch: 0.477, l_ankle_roll: 0.0337, r_hip_yaw: -0.0218, r_hip_roll: 0.0503, r_hip_pitch: 0.2816, r_knee: 0.725, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0405}
- beat: 5
  pose: {head_pan: -0.0013, head_tilt: -0.1697, l_shoulder_pitch: -0.0727, l_shoulder_roll: 0.1428, l_elbow: 0.2697, r_shoulder_pitch: -0.0658, r_shoulder_roll: -0.1658, r_elbow: 0.2826, l_hip_yaw: -0.0206,
    l_hip_roll: -0.025, l_hip_pitch: 0.1827, l_knee: 0.7095, l_ankle_pitch: 0.4768, l_ankle_roll: 0.0341, r_hip_yaw: -0.0243, r_hip_roll: 0.0492, r_hip_pitch: 0.2808, r_knee: 0.7258, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0402}
- beat: 5.125
  pose: {head_pan: -0.0009, head_tilt: -0.1697, l_shoulder_pitch: -0.0794, l_shoulder_roll: 0.147, l_elbow: 0.2593, r_shoulder_pitch: -0.0664, r_shoulder_roll: -0.1654, r_elbow: 0.2805, l_hip_yaw: -0.0227,
    l_hip_roll: -0.0262, l_hip_pitch: 0.1824, l_knee: 0.7088, l_ankle_pitch: 0.4765, l_ankle_roll: 0.0344, r_hip_yaw: -0.0264, r_hip_roll: 0.048, r_hip_pitch: 0.2804, r_knee: 0.7265, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0399}
- beat: 5.25
  pose: {head_pan: -0.0003, head_tilt: -0.1698, l_shoulder_pitch: -0.0888, l_shoulder_roll: 0.1555, l_elbow: 0.2446, r_shoulder_pitch: -0.0677, r_shoulder_roll: -0.1646, r_elbow: 0.2778, l_hip_yaw: -0.0258,
    l_hip_roll: -0.0281, l_hip_pitch: 0.182, l_knee: 0.7076, l_ankle_pitch: 0.4757, l_ankle_roll: 0.0348, r_hip_yaw: -0.0295, r_hip_roll: 0.046, r_hip_pitch: 0.28, r_knee: 0.7278, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0394}
- beat: 5.375
  pose: {head_pan: 0.0001, head_tilt: -0.1707, l_shoulder_pitch: -0.0998, l_shoulder_roll: 0.1716, l_elbow: 0.2305, r_shoulder_pitch: -0.0717, r_shoulder_roll: -0.1631, r_elbow: 0.279, l_hip_yaw: -0.0294,
    l_hip_roll: -0.0308, l_hip_pitch: 0.1812, l_knee: 0.7057, l_ankle_pitch: 0.4747, l_ankle_roll: 0.0353, r_hip_yaw: -0.0331, r_hip_roll: 0.0433, r_hip_pitch: 0.2797, r_knee: 0.7297, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0389}
- beat: 5.5
  pose: {head_pan: -0.0011, head_tilt: -0.1709, l_shoulder_pitch: -0.1073, l_shoulder_roll: 0.1919, l_elbow: 0.2279, r_shoulder_pitch: -0.0808, r_shoulder_roll: -0.1614, r_elbow: 0.2903, l_hip_yaw: -0.0331,
    l_hip_roll: -0.0321, l_hip_pitch: 0.181, l_knee: 0.7049, l_ankle_pitch: 0.474, l_ankle_roll: 0.0353, r_hip_yaw: -0.0368, r_hip_roll: 0.0419, r_hip_pitch: 0.2791, r_knee: 0.7307, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0389}
- beat: 5.625
  pose: {head_pan: -0.0022, head_tilt: -0.1698, l_shoulder_pitch: -0.1111, l_shoulder_roll: 0.2065, l_elbow: 0.2274, r_shoulder_pitch: -0.0878, r_shoulder_roll: -0.1604, r_elbow: 0.2981, l_hip_yaw: -0.0366,
    l_hip_roll: -0.0327, l_hip_pitch: 0.1812, l_knee: 0.7046, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0351, r_hip_yaw: -0.0403, r_hip_roll: 0.0413, r_hip_pitch: 0.2783, r_knee: 0.731, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.039}
- beat: 5.75
  pose: {head_pan: -0.001, head_tilt: -0.1698, l_shoulder_pitch: -0.114, l_shoulder_roll: 0.2103, l_elbow: 0.2254, r_shoulder_pitch: -0.0904, r_shoulder_roll: -0.1605, r_elbow: 0.306, l_hip_yaw: -0.0356,
    l_hip_roll: -0.0343, l_hip_pitch: 0.1797, l_knee: 0.7034, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0356, r_hip_yaw: -0.0393, r_hip_roll: 0.0397, r_hip_pitch: 0.2785, r_knee: 0.7326, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0386}
- beat: 5.875
  pose: {head_pan: 0.0001, head_tilt: -0.1702, l_shoulder_pitch: -0.1142, l_shoulder_roll: 0.2083, l_elbow: 0.2264, r_shoulder_pitch: -0.0923, r_shoulder_roll: -0.1607, r_elbow: 0.3138, l_hip_yaw: -0.0336,
    l_hip_roll: -0.0356, l_hip_pitch: 0.1784, l_knee: 0.7024, l_ankle_pitch: 0.4734, l_ankle_roll: 0.036, r_hip_yaw: -0.0374, r_hip_roll: 0.0384, r_hip_pitch: 0.279, r_knee: 0.7339, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0381}
- beat: 6
  pose: {head_pan: 0.0007, head_tilt: -0.1706, l_shoulder_pitch: -0.1134, l_shoulder_roll: 0.2055, l_elbow: 0.2288, r_shoulder_pitch: -0.0937, r_shoulder_roll: -0.1608, r_elbow: 0.3191, l_hip_yaw: -0.0324,
    l_hip_roll: -0.0364, l_hip_pitch: 0.1778, l_knee: 0.7018, l_ankle_pitch: 0.4733, l_ankle_roll: 0.0363, r_hip_yaw: -0.0361, r_hip_roll: 0.0377, r_hip_pitch: 0.2794, r_knee: 0.7346, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0379}
- beat: 6.125
  pose: {head_pan: 0.0011, head_tilt: -0.1712, l_shoulder_pitch: -0.1114, l_shoulder_roll: 0.2014, l_elbow: 0.2341, r_shoulder_pitch: -0.0952, r_shoulder_roll: -0.161, r_elbow: 0.3239, l_hip_yaw: -0.0315,
    l_hip_roll: -0.0371, l_hip_pitch: 0.1774, l_knee: 0.7014, l_ankle_pitch: 0.4731, l_ankle_roll: 0.0366, r_hip_yaw: -0.0352, r_hip_roll: 0.037, r_hip_pitch: 0.2798, r_knee: 0.7352, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0376}
- beat: 6.25
  pose: {head_pan: 0.0015, head_tilt: -0.1727, l_shoulder_pitch: -0.1071, l_shoulder_roll: 0.1934, l_elbow: 0.2461, r_shoulder_pitch: -0.0971, r_shoulder_roll: -0.1615, r_elbow: 0.3307, l_hip_yaw: -0.0302,
    l_hip_roll: -0.0383, l_hip_pitch: 0.177, l_knee: 0.7006, l_ankle_pitch: 0.4727, l_ankle_roll: 0.0372, r_hip_yaw: -0.034, r_hip_roll: 0.0358, r_hip_pitch: 0.2807, r_knee: 0.7361, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.037}
- beat: 6.375
  pose: {head_pan: 0.002, head_tilt: -0.1765, l_shoulder_pitch: -0.0983, l_shoulder_roll: 0.1796, l_elbow: 0.2693, r_shoulder_pitch: -0.0976, r_shoulder_roll: -0.1625, r_elbow: 0.3379, l_hip_yaw: -0.0282,
    l_hip_roll: -0.0403, l_hip_pitch: 0.177, l_knee: 0.6994, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0381, r_hip_yaw: -0.032, r_hip_roll: 0.0339, r_hip_pitch: 0.2825, r_knee: 0.7373, r_ankle_pitch: 0.404,
    r_ankle_roll: -0.0361}
- beat: 6.5
  pose: {head_pan: 0.0017, head_tilt: -0.1812, l_shoulder_pitch: -0.079, l_shoulder_roll: 0.1636, l_elbow: 0.2968, r_shoulder_pitch: -0.0927, r_shoulder_roll: -0.1638, r_elbow: 0.3381, l_hip_yaw: -0.0247,
    l_hip_roll: -0.0429, l_hip_pitch: 0.1793, l_knee: 0.6972, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0393, r_hip_yaw: -0.0284, r_hip_roll: 0.0312, r_hip_pitch: 0.2876, r_knee: 0.7383, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0349}
- beat: 6.625
  pose: {head_pan: -0.0006, head_tilt: -0.1841, l_shoulder_pitch: -0.0471, l_shoulder_roll: 0.1486, l_elbow: 0.3167, r_shoulder_pitch: -0.0854, r_shoulder_roll: -0.1623, r_elbow: 0.3289, l_hip_yaw: -0.023,
    l_hip_roll: -0.0453, l_hip_pitch: 0.1845, l_knee: 0.695, l_ankle_pitch: 0.4652, l_ankle_roll: 0.0403, r_hip_yaw: -0.0263, r_hip_roll: 0.0288, r_hip_pitch: 0.2946, r_knee: 0.7383, r_ankle_pitch: 0.3985,
    r_ankle_roll: -0.0339}
- beat: 6.75
  pose: {head_pan: -0.0022, head_tilt: -0.1879, l_shoulder_pitch: -0.0223, l_shoulder_roll: 0.1382, l_elbow: 0.3229, r_shoulder_pitch: -0.0817, r_shoulder_roll: -0.1592, r_elbow: 0.3268, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0472, l_hip_pitch: 0.188, l_knee: 0.6932, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0411, r_hip_yaw: -0.0247, r_hip_roll: 0.0269, r_hip_pitch: 0.2995, r_knee: 0.7386, r_ankle_pitch: 0.3962,
    r_ankle_roll: -0.0331}
- beat: 6.875
  pose: {head_pan: -0.0028, head_tilt: -0.1917, l_shoulder_pitch: -0.0117, l_shoulder_roll: 0.1335, l_elbow: 0.3275, r_shoulder_pitch: -0.0819, r_shoulder_roll: -0.1578, r_elbow: 0.3299, l_hip_yaw: -0.0201,
    l_hip_roll: -0.0487, l_hip_pitch: 0.1892, l_knee: 0.692, l_ankle_pitch: 0.461, l_ankle_roll: 0.0416, r_hip_yaw: -0.0232, r_hip_roll: 0.0254, r_hip_pitch: 0.3022, r_knee: 0.7392, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0326}
- beat: 7
  pose: {head_pan: -0.003, head_tilt: -0.1945, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.1315, l_elbow: 0.3319, r_shoulder_pitch: -0.083, r_shoulder_roll: -0.1575, r_elbow: 0.3331, l_hip_yaw: -0.0191,
    l_hip_roll: -0.0497, l_hip_pitch: 0.1895, l_knee: 0.6911, l_ankle_pitch: 0.4603, l_ankle_roll: 0.042, r_hip_yaw: -0.0221, r_hip_roll: 0.0244, r_hip_pitch: 0.3037, r_knee: 0.7398, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0322}
- beat: 7.125
  pose: {head_pan: -0.0032, head_tilt: -0.1981, l_shoulder_pitch: -0.0069, l_shoulder_roll: 0.1305, l_elbow: 0.3387, r_shoulder_pitch: -0.0857, r_shoulder_roll: -0.1582, r_elbow: 0.3378, l_hip_yaw: -0.0177,
    l_hip_roll: -0.0512, l_hip_pitch: 0.1895, l_knee: 0.6899, l_ankle_pitch: 0.4597, l_ankle_roll: 0.0424, r_hip_yaw: -0.0207, r_hip_roll: 0.023, r_hip_pitch: 0.3051, r_knee: 0.7408, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0318}
- beat: 7.25
  pose: {head_pan: -0.0035, head_tilt: -0.2052, l_shoulder_pitch: -0.0087, l_shoulder_roll: 0.1296, l_elbow: 0.3513, r_shoulder_pitch: -0.0919, r_shoulder_roll: -0.1605, r_elbow: 0.3477, l_hip_yaw: -0.0151,
    l_hip_roll: -0.0542, l_hip_pitch: 0.1891, l_knee: 0.6875, l_ankle_pitch: 0.4585, l_ankle_roll: 0.0434, r_hip_yaw: -0.018, r_hip_roll: 0.02, r_hip_pitch: 0.3079, r_knee: 0.7429, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0308}
- beat: 7.375
  pose: {head_pan: -0.0038, head_tilt: -0.2186, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.1303, l_elbow: 0.3676, r_shoulder_pitch: -0.1044, r_shoulder_roll: -0.167, r_elbow: 0.3676, l_hip_yaw: -0.01,
    l_hip_roll: -0.0603, l_hip_pitch: 0.1881, l_knee: 0.6826, l_ankle_pitch: 0.4562, l_ankle_roll: 0.0455, r_hip_yaw: -0.0129, r_hip_roll: 0.0138, r_hip_pitch: 0.3132, r_knee: 0.7475, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.0287}
- beat: 7.5
  pose: {head_pan: -0.0041, head_tilt: -0.236, l_shoulder_pitch: -0.0337, l_shoulder_roll: 0.1354, l_elbow: 0.3729, r_shoulder_pitch: -0.1155, r_shoulder_roll: -0.1758, r_elbow: 0.3846, l_hip_yaw: -0.0046,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1884, l_knee: 0.6759, l_ankle_pitch: 0.4527, l_ankle_roll: 0.048, r_hip_yaw: -0.0072, r_hip_roll: 0.0058, r_hip_pitch: 0.3214, r_knee: 0.7528, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0261}
- beat: 7.625
  pose: {head_pan: -0.0048, head_tilt: -0.2521, l_shoulder_pitch: -0.0501, l_shoulder_roll: 0.1448, l_elbow: 0.3741, r_shoulder_pitch: -0.1137, r_shoulder_roll: -0.1804, r_elbow: 0.3709, l_hip_yaw: -0.0027,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1912, l_knee: 0.6701, l_ankle_pitch: 0.4484, l_ankle_roll: 0.0501, r_hip_yaw: -0.0049, r_hip_roll: -0.0012, r_hip_pitch: 0.3297, r_knee: 0.7567, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.024}
- beat: 7.75
  pose: {head_pan: -0.0046, head_tilt: -0.2634, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.1531, l_elbow: 0.3731, r_shoulder_pitch: -0.1084, r_shoulder_roll: -0.1817, r_elbow: 0.3468, l_hip_yaw: -0.0023,
    l_hip_roll: -0.0817, l_hip_pitch: 0.1934, l_knee: 0.6648, l_ankle_pitch: 0.4445, l_ankle_roll: 0.052, r_hip_yaw: -0.0042, r_hip_roll: -0.0078, r_hip_pitch: 0.3365, r_knee: 0.7607, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.022}
- beat: 7.875
  pose: {head_pan: -0.0042, head_tilt: -0.2697, l_shoulder_pitch: -0.0721, l_shoulder_roll: 0.1576, l_elbow: 0.3711, r_shoulder_pitch: -0.1067, r_shoulder_roll: -0.183, r_elbow: 0.3356, l_hip_yaw: -0.0015,
    l_hip_roll: -0.0862, l_hip_pitch: 0.1941, l_knee: 0.6613, l_ankle_pitch: 0.4422, l_ankle_roll: 0.0533, r_hip_yaw: -0.0034, r_hip_roll: -0.0124, r_hip_pitch: 0.3407, r_knee: 0.7637, r_ankle_pitch: 0.3981,
    r_ankle_roll: -0.0205}
- beat: 8
  pose: {head_pan: -0.0039, head_tilt: -0.273, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.1597, l_elbow: 0.3693, r_shoulder_pitch: -0.1067, r_shoulder_roll: -0.1843, r_elbow: 0.3319, l_hip_yaw: -0.0008,
    l_hip_roll: -0.0889, l_hip_pitch: 0.1943, l_knee: 0.6593, l_ankle_pitch: 0.4411, l_ankle_roll: 0.0541, r_hip_yaw: -0.0026, r_hip_roll: -0.0151, r_hip_pitch: 0.3431, r_knee: 0.7655, r_ankle_pitch: 0.3986,
    r_ankle_roll: -0.0197}
- beat: 8.125
  pose: {head_pan: -0.0038, head_tilt: -0.2761, l_shoulder_pitch: -0.0842, l_shoulder_roll: 0.1611, l_elbow: 0.3664, r_shoulder_pitch: -0.1076, r_shoulder_roll: -0.1865, r_elbow: 0.3324, l_hip_yaw: 0.0002,
    l_hip_roll: -0.0914, l_hip_pitch: 0.1943, l_knee: 0.6574, l_ankle_pitch: 0.4401, l_ankle_roll: 0.0549, r_hip_yaw: -0.0015, r_hip_roll: -0.0176, r_hip_pitch: 0.3452, r_knee: 0.7672, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0189}
- beat: 8.25
  pose: {head_pan: -0.0037, head_tilt: -0.281, l_shoulder_pitch: -0.0948, l_shoulder_roll: 0.1628, l_elbow: 0.3596, r_shoulder_pitch: -0.1095, r_shoulder_roll: -0.1908, r_elbow: 0.336, l_hip_yaw: 0.0022,
    l_hip_roll: -0.0953, l_hip_pitch: 0.1942, l_knee: 0.6544, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0562, r_hip_yaw: 0.0006, r_hip_roll: -0.0216, r_hip_pitch: 0.3487, r_knee: 0.7701, r_ankle_pitch: 0.3999,
    r_ankle_roll: -0.0175}
- beat: 8.375
  pose: {head_pan: -0.0042, head_tilt: -0.2876, l_shoulder_pitch: -0.11, l_shoulder_roll: 0.1648, l_elbow: 0.3446, r_shoulder_pitch: -0.1108, r_shoulder_roll: -0.1979, r_elbow: 0.3429, l_hip_yaw: 0.0056,
    l_hip_roll: -0.101, l_hip_pitch: 0.1942, l_knee: 0.65, l_ankle_pitch: 0.4365, l_ankle_roll: 0.058, r_hip_yaw: 0.0042, r_hip_roll: -0.0275, r_hip_pitch: 0.3541, r_knee: 0.7742, r_ankle_pitch: 0.4008,
    r_ankle_roll: -0.0156}
- beat: 8.5
  pose: {head_pan: -0.0063, head_tilt: -0.2936, l_shoulder_pitch: -0.1234, l_shoulder_roll: 0.1678, l_elbow: 0.3308, r_shoulder_pitch: -0.1061, r_shoulder_roll: -0.2032, r_elbow: 0.3383, l_hip_yaw: 0.0085,
    l_hip_roll: -0.1074, l_hip_pitch: 0.1962, l_knee: 0.645, l_ankle_pitch: 0.4332, l_ankle_roll: 0.06, r_hip_yaw: 0.0074, r_hip_roll: -0.034, r_hip_pitch: 0.3617, r_knee: 0.7782, r_ankle_pitch: 0.401,
    r_ankle_roll: -0.0134}
- beat: 8.625
  pose: {head_pan: -0.0093, head_tilt: -0.2982, l_shoulder_pitch: -0.132, l_shoulder_roll: 0.1695, l_elbow: 0.3328, r_shoulder_pitch: -0.1023, r_shoulder_roll: -0.2074, r_elbow: 0.33, l_hip_yaw: 0.0082,
    l_hip_roll: -0.1134, l_hip_pitch: 0.1987, l_knee: 0.6406, l_ankle_pitch: 0.4296, l_ankle_roll: 0.0619, r_hip_yaw: 0.0073, r_hip_roll: -0.0402, r_hip_pitch: 0.3681, r_knee: 0.7817, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0113}
- beat: 8.75
  pose: {head_pan: -0.0112, head_tilt: -0.3015, l_shoulder_pitch: -0.1336, l_shoulder_roll: 0.169, l_elbow: 0.3355, r_shoulder_pitch: -0.1045, r_shoulder_roll: -0.2105, r_elbow: 0.3292, l_hip_yaw: 0.0061,
    l_hip_roll: -0.1185, l_hip_pitch: 0.1992, l_knee: 0.6376, l_ankle_pitch: 0.4272, l_ankle_roll: 0.0636, r_hip_yaw: 0.0053, r_hip_roll: -0.0453, r_hip_pitch: 0.371, r_knee: 0.7852, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0095}
- beat: 8.875
  pose: {head_pan: -0.0121, head_tilt: -0.3034, l_shoulder_pitch: -0.1314, l_shoulder_roll: 0.1677, l_elbow: 0.3354, r_shoulder_pitch: -0.1068, r_shoulder_roll: -0.2117, r_elbow: 0.3308, l_hip_yaw: 0.0048,
    l_hip_roll: -0.1214, l_hip_pitch: 0.199, l_knee: 0.636, l_ankle_pitch: 0.426, l_ankle_roll: 0.0646, r_hip_yaw: 0.004, r_hip_roll: -0.0483, r_hip_pitch: 0.3722, r_knee: 0.7874, r_ankle_pitch: 0.4042,
    r_ankle_roll: -0.0085}
- beat: 9
  pose: {head_pan: -0.0126, head_tilt: -0.3044, l_shoulder_pitch: -0.1292, l_shoulder_roll: 0.1666, l_elbow: 0.3349, r_shoulder_pitch: -0.1079, r_shoulder_roll: -0.2121, r_elbow: 0.332, l_hip_yaw: 0.0042,
    l_hip_roll: -0.1229, l_hip_pitch: 0.199, l_knee: 0.6351, l_ankle_pitch: 0.4253, l_ankle_roll: 0.0651, r_hip_yaw: 0.0034, r_hip_roll: -0.0499, r_hip_pitch: 0.3729, r_knee: 0.7885, r_ankle_pitch: 0.4048,
    r_ankle_roll: -0.0079}
- beat: 9.125
  pose: {head_pan: -0.013, head_tilt: -0.3051, l_shoulder_pitch: -0.1263, l_shoulder_roll: 0.165, l_elbow: 0.3346, r_shoulder_pitch: -0.1082, r_shoulder_roll: -0.2124, r_elbow: 0.3329, l_hip_yaw: 0.0039,
    l_hip_roll: -0.1241, l_hip_pitch: 0.1992, l_knee: 0.6344, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0655, r_hip_yaw: 0.0031, r_hip_roll: -0.0511, r_hip_pitch: 0.3738, r_knee: 0.7893, r_ankle_pitch: 0.405,
    r_ankle_roll: -0.0075}
- beat: 9.25
  pose: {head_pan: -0.0138, head_tilt: -0.3058, l_shoulder_pitch: -0.1207, l_shoulder_roll: 0.1621, l_elbow: 0.3349, r_shoulder_pitch: -0.1077, r_shoulder_roll: -0.2126, r_elbow: 0.3336, l_hip_yaw: 0.0037,
    l_hip_roll: -0.1258, l_hip_pitch: 0.2, l_knee: 0.6334, l_ankle_pitch: 0.4236, l_ankle_roll: 0.0661, r_hip_yaw: 0.003, r_hip_roll: -0.0528, r_hip_pitch: 0.3755, r_knee: 0.7903, r_ankle_pitch: 0.4049,
    r_ankle_roll: -0.0068}
- beat: 9.375
  pose: {head_pan: -0.0152, head_tilt: -0.3052, l_shoulder_pitch: -0.1108, l_shoulder_roll: 0.1578, l_elbow: 0.3378, r_shoulder_pitch: -0.1041, r_shoulder_roll: -0.2125, r_elbow: 0.3326, l_hip_yaw: 0.0036,
    l_hip_roll: -0.1274, l_hip_pitch: 0.2024, l_knee: 0.6322, l_ankle_pitch: 0.4217, l_ankle_roll: 0.0667, r_hip_yaw: 0.003, r_hip_roll: -0.0545, r_hip_pitch: 0.3787, r_knee: 0.7906, r_ankle_pitch: 0.4038,
    r_ankle_roll: -0.0062}
- beat: 9.5
  pose: {head_pan: -0.017, head_tilt: -0.3031, l_shoulder_pitch: -0.0971, l_shoulder_roll: 0.1565, l_elbow: 0.3438, r_shoulder_pitch: -0.0962, r_shoulder_roll: -0.2109, r_elbow: 0.329, l_hip_yaw: 0.0032,
    l_hip_roll: -0.1275, l_hip_pitch: 0.2061, l_knee: 0.6317, l_ankle_pitch: 0.4197, l_ankle_roll: 0.0667, r_hip_yaw: 0.0028, r_hip_roll: -0.0546, r_hip_pitch: 0.3822, r_knee: 0.7895, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0061}
- beat: 9.625
  pose: {head_pan: -0.0188, head_tilt: -0.3024, l_shoulder_pitch: -0.0825, l_shoulder_roll: 0.1592, l_elbow: 0.3491, r_shoulder_pitch: -0.0892, r_shoulder_roll: -0.2086, r_elbow: 0.3287, l_hip_yaw: 0.0043,
    l_hip_roll: -0.1271, l_hip_pitch: 0.2081, l_knee: 0.6317, l_ankle_pitch: 0.4187, l_ankle_roll: 0.0665, r_hip_yaw: 0.0039, r_hip_roll: -0.0542, r_hip_pitch: 0.3841, r_knee: 0.7887, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0064}
- beat: 9.75
  pose: {head_pan: -0.0203, head_tilt: -0.3023, l_shoulder_pitch: -0.0736, l_shoulder_roll: 0.1625, l_elbow: 0.3582, r_shoulder_pitch: -0.085, r_shoulder_roll: -0.2079, r_elbow: 0.3332, l_hip_yaw: 0.0063,
    l_hip_roll: -0.1276, l_hip_pitch: 0.2087, l_knee: 0.6312, l_ankle_pitch: 0.418, l_ankle_roll: 0.0665, r_hip_yaw: 0.006, r_hip_roll: -0.0548, r_hip_pitch: 0.386, r_knee: 0.789, r_ankle_pitch: 0.3986,
    r_ankle_roll: -0.0063}
- beat: 9.875
  pose: {head_pan: -0.021, head_tilt: -0.3023, l_shoulder_pitch: -0.0706, l_shoulder_roll: 0.1648, l_elbow: 0.3671, r_shoulder_pitch: -0.0819, r_shoulder_roll: -0.2081, r_elbow: 0.3371, l_hip_yaw: 0.0083,
    l_hip_roll: -0.1284, l_hip_pitch: 0.2091, l_knee: 0.6305, l_ankle_pitch: 0.4175, l_ankle_roll: 0.0667, r_hip_yaw: 0.0081, r_hip_roll: -0.0556, r_hip_pitch: 0.3877, r_knee: 0.7895, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0061}
- beat: 10
  pose: {head_pan: -0.0213, head_tilt: -0.3022, l_shoulder_pitch: -0.0698, l_shoulder_roll: 0.1661, l_elbow: 0.3729, r_shoulder_pitch: -0.0799, r_shoulder_roll: -0.2083, r_elbow: 0.3395, l_hip_yaw: 0.0098,
    l_hip_roll: -0.129, l_hip_pitch: 0.2093, l_knee: 0.63, l_ankle_pitch: 0.4172, l_ankle_roll: 0.0669, r_hip_yaw: 0.0096, r_hip_roll: -0.0562, r_hip_pitch: 0.3889, r_knee: 0.7899, r_ankle_pitch: 0.3974,
    r_ankle_roll: -0.0059}
- beat: 10.125
  pose: {head_pan: -0.0215, head_tilt: -0.302, l_shoulder_pitch: -0.0697, l_shoulder_roll: 0.1675, l_elbow: 0.3783, r_shoulder_pitch: -0.0777, r_shoulder_roll: -0.2083, r_elbow: 0.3416, l_hip_yaw: 0.0116,
    l_hip_roll: -0.1296, l_hip_pitch: 0.2096, l_knee: 0.6295, l_ankle_pitch: 0.4168, l_ankle_roll: 0.067, r_hip_yaw: 0.0114, r_hip_roll: -0.0568, r_hip_pitch: 0.3903, r_knee: 0.7902, r_ankle_pitch: 0.3969,
    r_ankle_roll: -0.0058}
- beat: 10.25
  pose: {head_pan: -0.0219, head_tilt: -0.3014, l_shoulder_pitch: -0.0701, l_shoulder_roll: 0.1696, l_elbow: 0.3866, r_shoulder_pitch: -0.0741, r_shoulder_roll: -0.2081, r_elbow: 0.3447, l_hip_yaw: 0.0148,
    l_hip_roll: -0.1305, l_hip_pitch: 0.2101, l_knee: 0.6286, l_ankle_pitch: 0.4163, l_ankle_roll: 0.0672, r_hip_yaw: 0.0146, r_hip_roll: -0.0578, r_hip_pitch: 0.3928, r_knee: 0.7908, r_ankle_pitch: 0.396,
    r_ankle_roll: -0.0055}
- beat: 10.375
  pose: {head_pan: -0.0229, head_tilt: -0.3001, l_shoulder_pitch: -0.0718, l_shoulder_roll: 0.1733, l_elbow: 0.3987, r_shoulder_pitch: -0.0695, r_shoulder_roll: -0.2067, r_elbow: 0.3483, l_hip_yaw: 0.0198,
    l_hip_roll: -0.1317, l_hip_pitch: 0.2112, l_knee: 0.6272, l_ankle_pitch: 0.4156, l_ankle_roll: 0.0674, r_hip_yaw: 0.0198, r_hip_roll: -0.059, r_hip_pitch: 0.3966, r_knee: 0.7914, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0052}
- beat: 10.5
  pose: {head_pan: -0.025, head_tilt: -0.2989, l_shoulder_pitch: -0.0763, l_shoulder_roll: 0.1811, l_elbow: 0.4168, r_shoulder_pitch: -0.0654, r_shoulder_roll: -0.2033, r_elbow: 0.3489, l_hip_yaw: 0.027,
    l_hip_roll: -0.1313, l_hip_pitch: 0.2123, l_knee: 0.6266, l_ankle_pitch: 0.4156, l_ankle_roll: 0.067, r_hip_yaw: 0.0271, r_hip_roll: -0.0588, r_hip_pitch: 0.4005, r_knee: 0.7909, r_ankle_pitch: 0.3917,
    r_ankle_roll: -0.0056}
- beat: 10.625
  pose: {head_pan: -0.0275, head_tilt: -0.2982, l_shoulder_pitch: -0.0842, l_shoulder_roll: 0.1918, l_elbow: 0.4303, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.1962, r_elbow: 0.3435, l_hip_yaw: 0.0392,
    l_hip_roll: -0.1291, l_hip_pitch: 0.2115, l_knee: 0.6268, l_ankle_pitch: 0.4176, l_ankle_roll: 0.0657, r_hip_yaw: 0.0394, r_hip_roll: -0.0567, r_hip_pitch: 0.4034, r_knee: 0.7897, r_ankle_pitch: 0.3885,
    r_ankle_roll: -0.0067}
- beat: 10.75
  pose: {head_pan: -0.0286, head_tilt: -0.2978, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.1986, l_elbow: 0.4313, r_shoulder_pitch: -0.0659, r_shoulder_roll: -0.1903, r_elbow: 0.3376, l_hip_yaw: 0.0527,
    l_hip_roll: -0.1271, l_hip_pitch: 0.2093, l_knee: 0.6271, l_ankle_pitch: 0.4202, l_ankle_roll: 0.0646, r_hip_yaw: 0.0529, r_hip_roll: -0.0548, r_hip_pitch: 0.4056, r_knee: 0.789, r_ankle_pitch: 0.3859,
    r_ankle_roll: -0.0077}
- beat: 10.875
  pose: {head_pan: -0.0287, head_tilt: -0.2976, l_shoulder_pitch: -0.0928, l_shoulder_roll: 0.2019, l_elbow: 0.4294, r_shoulder_pitch: -0.0681, r_shoulder_roll: -0.1884, r_elbow: 0.3336, l_hip_yaw: 0.0615,
    l_hip_roll: -0.1259, l_hip_pitch: 0.2076, l_knee: 0.6272, l_ankle_pitch: 0.4221, l_ankle_roll: 0.064, r_hip_yaw: 0.0617, r_hip_roll: -0.0538, r_hip_pitch: 0.4069, r_knee: 0.7888, r_ankle_pitch: 0.3843,
    r_ankle_roll: -0.0082}
- beat: 11
  pose: {head_pan: -0.0287, head_tilt: -0.2974, l_shoulder_pitch: -0.0937, l_shoulder_roll: 0.2038, l_elbow: 0.4282, r_shoulder_pitch: -0.0696, r_shoulder_roll: -0.188, r_elbow: 0.3311, l_hip_yaw: 0.0665,
    l_hip_roll: -0.1253, l_hip_pitch: 0.2067, l_knee: 0.6272, l_ankle_pitch: 0.4231, l_ankle_roll: 0.0637, r_hip_yaw: 0.0667, r_hip_roll: -0.0533, r_hip_pitch: 0.4077, r_knee: 0.7887, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0084}
- beat: 11.125
  pose: {head_pan: -0.0288, head_tilt: -0.2971, l_shoulder_pitch: -0.0943, l_shoulder_roll: 0.2055, l_elbow: 0.4275, r_shoulder_pitch: -0.0717, r_shoulder_roll: -0.1882, r_elbow: 0.3289, l_hip_yaw: 0.071,
    l_hip_roll: -0.1248, l_hip_pitch: 0.2058, l_knee: 0.6273, l_ankle_pitch: 0.424, l_ankle_roll: 0.0634, r_hip_yaw: 0.0711, r_hip_roll: -0.0528, r_hip_pitch: 0.4083, r_knee: 0.7885, r_ankle_pitch: 0.3827,
    r_ankle_roll: -0.0086}
- beat: 11.25
  pose: {head_pan: -0.0289, head_tilt: -0.2965, l_shoulder_pitch: -0.0952, l_shoulder_roll: 0.2081, l_elbow: 0.4269, r_shoulder_pitch: -0.0756, r_shoulder_roll: -0.189, r_elbow: 0.3264, l_hip_yaw: 0.0779,
    l_hip_roll: -0.1239, l_hip_pitch: 0.2045, l_knee: 0.6274, l_ankle_pitch: 0.4255, l_ankle_roll: 0.0629, r_hip_yaw: 0.0781, r_hip_roll: -0.052, r_hip_pitch: 0.4093, r_knee: 0.7883, r_ankle_pitch: 0.3815,
    r_ankle_roll: -0.0089}
- beat: 11.375
  pose: {head_pan: -0.0294, head_tilt: -0.2955, l_shoulder_pitch: -0.0969, l_shoulder_roll: 0.2104, l_elbow: 0.4275, r_shoulder_pitch: -0.0824, r_shoulder_roll: -0.1907, r_elbow: 0.3266, l_hip_yaw: 0.0874,
    l_hip_roll: -0.1225, l_hip_pitch: 0.2025, l_knee: 0.6277, l_ankle_pitch: 0.4276, l_ankle_roll: 0.0623, r_hip_yaw: 0.0876, r_hip_roll: -0.0509, r_hip_pitch: 0.4104, r_knee: 0.7879, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.0093}
- beat: 11.5
  pose: {head_pan: -0.0299, head_tilt: -0.2954, l_shoulder_pitch: -0.0985, l_shoulder_roll: 0.2088, l_elbow: 0.4337, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.1931, r_elbow: 0.3266, l_hip_yaw: 0.0964,
    l_hip_roll: -0.1212, l_hip_pitch: 0.1994, l_knee: 0.6282, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0618, r_hip_yaw: 0.0965, r_hip_roll: -0.0498, r_hip_pitch: 0.4103, r_knee: 0.7881, r_ankle_pitch: 0.3791,
    r_ankle_roll: -0.0096}
- beat: 11.625
  pose: {head_pan: -0.0303, head_tilt: -0.296, l_shoulder_pitch: -0.0951, l_shoulder_roll: 0.206, l_elbow: 0.4448, r_shoulder_pitch: -0.0883, r_shoulder_roll: -0.1959, r_elbow: 0.3176, l_hip_yaw: 0.1016,
    l_hip_roll: -0.1208, l_hip_pitch: 0.1966, l_knee: 0.6285, l_ankle_pitch: 0.4317, l_ankle_roll: 0.0617, r_hip_yaw: 0.1016, r_hip_roll: -0.0496, r_hip_pitch: 0.4095, r_knee: 0.7888, r_ankle_pitch: 0.3791,
    r_ankle_roll: -0.0095}
- beat: 11.75
  pose: {head_pan: -0.0304, head_tilt: -0.2963, l_shoulder_pitch: -0.0909, l_shoulder_roll: 0.2053, l_elbow: 0.4539, r_shoulder_pitch: -0.0871, r_shoulder_roll: -0.1979, r_elbow: 0.3117, l_hip_yaw: 0.1047,
    l_hip_roll: -0.1208, l_hip_pitch: 0.1948, l_knee: 0.6286, l_ankle_pitch: 0.4326, l_ankle_roll: 0.0617, r_hip_yaw: 0.1046, r_hip_roll: -0.0497, r_hip_pitch: 0.409, r_knee: 0.7895, r_ankle_pitch: 0.3792,
    r_ankle_roll: -0.0094}
- beat: 11.875
  pose: {head_pan: -0.0303, head_tilt: -0.2965, l_shoulder_pitch: -0.0892, l_shoulder_roll: 0.2055, l_elbow: 0.4598, r_shoulder_pitch: -0.0865, r_shoulder_roll: -0.1988, r_elbow: 0.3101, l_hip_yaw: 0.1068,
    l_hip_roll: -0.1209, l_hip_pitch: 0.1936, l_knee: 0.6287, l_ankle_pitch: 0.4332, l_ankle_roll: 0.0617, r_hip_yaw: 0.1066, r_hip_roll: -0.0498, r_hip_pitch: 0.4088, r_knee: 0.79, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0093}
- beat: 12
  pose: {head_pan: -0.0302, head_tilt: -0.2967, l_shoulder_pitch: -0.0885, l_shoulder_roll: 0.2057, l_elbow: 0.4632, r_shoulder_pitch: -0.0864, r_shoulder_roll: -0.1993, r_elbow: 0.3098, l_hip_yaw: 0.108,
    l_hip_roll: -0.1209, l_hip_pitch: 0.1928, l_knee: 0.6286, l_ankle_pitch: 0.4335, l_ankle_roll: 0.0617, r_hip_yaw: 0.1079, r_hip_roll: -0.05, r_hip_pitch: 0.4086, r_knee: 0.7904, r_ankle_pitch: 0.3794,
    r_ankle_roll: -0.0092}
- beat: 12.125
  pose: {head_pan: -0.0301, head_tilt: -0.2967, l_shoulder_pitch: -0.0882, l_shoulder_roll: 0.2057, l_elbow: 0.466, r_shoulder_pitch: -0.0864, r_shoulder_roll: -0.1997, r_elbow: 0.3099, l_hip_yaw: 0.1094,
    l_hip_roll: -0.1211, l_hip_pitch: 0.1919, l_knee: 0.6286, l_ankle_pitch: 0.4339, l_ankle_roll: 0.0618, r_hip_yaw: 0.1092, r_hip_roll: -0.0502, r_hip_pitch: 0.4085, r_knee: 0.7909, r_ankle_pitch: 0.3796,
    r_ankle_roll: -0.0091}
- beat: 12.25
  pose: {head_pan: -0.0297, head_tilt: -0.2968, l_shoulder_pitch: -0.0877, l_shoulder_roll: 0.2055, l_elbow: 0.4693, r_shoulder_pitch: -0.0866, r_shoulder_roll: -0.2004, r_elbow: 0.3103, l_hip_yaw: 0.1116,
    l_hip_roll: -0.1215, l_hip_pitch: 0.1902, l_knee: 0.6284, l_ankle_pitch: 0.4345, l_ankle_roll: 0.0619, r_hip_yaw: 0.1113, r_hip_roll: -0.0506, r_hip_pitch: 0.4081, r_knee: 0.7918, r_ankle_pitch: 0.3801,
    r_ankle_roll: -0.009}
- beat: 12.375
  pose: {head_pan: -0.029, head_tilt: -0.2969, l_shoulder_pitch: -0.0871, l_shoulder_roll: 0.2046, l_elbow: 0.4708, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.2013, r_elbow: 0.3124, l_hip_yaw: 0.1146,
    l_hip_roll: -0.1222, l_hip_pitch: 0.1874, l_knee: 0.6281, l_ankle_pitch: 0.4356, l_ankle_roll: 0.0621, r_hip_yaw: 0.1142, r_hip_roll: -0.0515, r_hip_pitch: 0.4073, r_knee: 0.7936, r_ankle_pitch: 0.3811,
    r_ankle_roll: -0.0086}
- beat: 12.5
  pose: {head_pan: -0.0278, head_tilt: -0.297, l_shoulder_pitch: -0.0862, l_shoulder_roll: 0.2028, l_elbow: 0.4696, r_shoulder_pitch: -0.0915, r_shoulder_roll: -0.2016, r_elbow: 0.3185, l_hip_yaw: 0.1163,
    l_hip_roll: -0.1225, l_hip_pitch: 0.1836, l_knee: 0.6283, l_ankle_pitch: 0.437, l_ankle_roll: 0.0622, r_hip_yaw: 0.1157, r_hip_roll: -0.0519, r_hip_pitch: 0.4049, r_knee: 0.7955, r_ankle_pitch: 0.383,
    r_ankle_roll: -0.0085}
- beat: 12.625
  pose: {head_pan: -0.0252, head_tilt: -0.2967, l_shoulder_pitch: -0.0848, l_shoulder_roll: 0.2016, l_elbow: 0.4662, r_shoulder_pitch: -0.0951, r_shoulder_roll: -0.1998, r_elbow: 0.3232, l_hip_yaw: 0.1145,
    l_hip_roll: -0.1225, l_hip_pitch: 0.18, l_knee: 0.6288, l_ankle_pitch: 0.4383, l_ankle_roll: 0.0622, r_hip_yaw: 0.1138, r_hip_roll: -0.0518, r_hip_pitch: 0.401, r_knee: 0.7971, r_ankle_pitch: 0.3856,
    r_ankle_roll: -0.0085}
- beat: 12.75
  pose: {head_pan: -0.0215, head_tilt: -0.2973, l_shoulder_pitch: -0.0819, l_shoulder_roll: 0.2017, l_elbow: 0.4592, r_shoulder_pitch: -0.0968, r_shoulder_roll: -0.1975, r_elbow: 0.3226, l_hip_yaw: 0.1107,
    l_hip_roll: -0.1229, l_hip_pitch: 0.1773, l_knee: 0.6292, l_ankle_pitch: 0.4389, l_ankle_roll: 0.0624, r_hip_yaw: 0.1097, r_hip_roll: -0.052, r_hip_pitch: 0.3975, r_knee: 0.7987, r_ankle_pitch: 0.3884,
    r_ankle_roll: -0.0085}
- beat: 12.875
  pose: {head_pan: -0.0187, head_tilt: -0.2981, l_shoulder_pitch: -0.0782, l_shoulder_roll: 0.2019, l_elbow: 0.4516, r_shoulder_pitch: -0.098, r_shoulder_roll: -0.1965, r_elbow: 0.3221, l_hip_yaw: 0.1068,
    l_hip_roll: -0.1233, l_hip_pitch: 0.176, l_knee: 0.6295, l_ankle_pitch: 0.439, l_ankle_roll: 0.0625, r_hip_yaw: 0.1058, r_hip_roll: -0.0523, r_hip_pitch: 0.395, r_knee: 0.7996, r_ankle_pitch: 0.3902,
    r_ankle_roll: -0.0085}
- beat: 13
  pose: {head_pan: -0.0169, head_tilt: -0.2987, l_shoulder_pitch: -0.0752, l_shoulder_roll: 0.2019, l_elbow: 0.446, r_shoulder_pitch: -0.0989, r_shoulder_roll: -0.1963, r_elbow: 0.3225, l_hip_yaw: 0.1039,
    l_hip_roll: -0.1235, l_hip_pitch: 0.1755, l_knee: 0.6297, l_ankle_pitch: 0.4389, l_ankle_roll: 0.0627, r_hip_yaw: 0.1028, r_hip_roll: -0.0524, r_hip_pitch: 0.3936, r_knee: 0.8, r_ankle_pitch: 0.3913,
    r_ankle_roll: -0.0085}
- beat: 13.125
  pose: {head_pan: -0.0152, head_tilt: -0.2991, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.2014, l_elbow: 0.4397, r_shoulder_pitch: -0.1005, r_shoulder_roll: -0.1965, r_elbow: 0.3243, l_hip_yaw: 0.1003,
    l_hip_roll: -0.1237, l_hip_pitch: 0.1754, l_knee: 0.6299, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0628, r_hip_yaw: 0.0991, r_hip_roll: -0.0525, r_hip_pitch: 0.3921, r_knee: 0.8002, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0085}
- beat: 13.25
  pose: {head_pan: -0.012, head_tilt: -0.2994, l_shoulder_pitch: -0.0671, l_shoulder_roll: 0.1997, l_elbow: 0.4287, r_shoulder_pitch: -0.1035, r_shoulder_roll: -0.1973, r_elbow: 0.3289, l_hip_yaw: 0.0934,
    l_hip_roll: -0.1242, l_hip_pitch: 0.1758, l_knee: 0.6303, l_ankle_pitch: 0.4379, l_ankle_roll: 0.0631, r_hip_yaw: 0.0922, r_hip_roll: -0.0527, r_hip_pitch: 0.3899, r_knee: 0.8003, r_ankle_pitch: 0.394,
    r_ankle_roll: -0.0084}
- beat: 13.375
  pose: {head_pan: -0.0065, head_tilt: -0.2985, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1947, l_elbow: 0.4116, r_shoulder_pitch: -0.1077, r_shoulder_roll: -0.1992, r_elbow: 0.3375, l_hip_yaw: 0.0813,
    l_hip_roll: -0.1257, l_hip_pitch: 0.1773, l_knee: 0.6303, l_ankle_pitch: 0.4361, l_ankle_roll: 0.064, r_hip_yaw: 0.08, r_hip_roll: -0.0538, r_hip_pitch: 0.3871, r_knee: 0.8006, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0079}
- beat: 13.5
  pose: {head_pan: 0.0009, head_tilt: -0.2937, l_shoulder_pitch: -0.0716, l_shoulder_roll: 0.1849, l_elbow: 0.3919, r_shoulder_pitch: -0.105, r_shoulder_roll: -0.2021, r_elbow: 0.3381, l_hip_yaw: 0.0643,
    l_hip_roll: -0.1281, l_hip_pitch: 0.1802, l_knee: 0.6301, l_ankle_pitch: 0.4333, l_ankle_roll: 0.0653, r_hip_yaw: 0.0631, r_hip_roll: -0.0559, r_hip_pitch: 0.3841, r_knee: 0.8008, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.007}
- beat: 13.625
  pose: {head_pan: 0.0053, head_tilt: -0.2871, l_shoulder_pitch: -0.0908, l_shoulder_roll: 0.1754, l_elbow: 0.3869, r_shoulder_pitch: -0.105, r_shoulder_roll: -0.2083, r_elbow: 0.3344, l_hip_yaw: 0.0426,
    l_hip_roll: -0.129, l_hip_pitch: 0.1832, l_knee: 0.6312, l_ankle_pitch: 0.4309, l_ankle_roll: 0.0662, r_hip_yaw: 0.0414, r_hip_roll: -0.0564, r_hip_pitch: 0.3782, r_knee: 0.7997, r_ankle_pitch: 0.4046,
    r_ankle_roll: -0.0064}
- beat: 13.75
  pose: {head_pan: 0.0061, head_tilt: -0.284, l_shoulder_pitch: -0.1125, l_shoulder_roll: 0.172, l_elbow: 0.393, r_shoulder_pitch: -0.1118, r_shoulder_roll: -0.2134, r_elbow: 0.3317, l_hip_yaw: 0.0228,
    l_hip_roll: -0.1286, l_hip_pitch: 0.184, l_knee: 0.6332, l_ankle_pitch: 0.4302, l_ankle_roll: 0.0666, r_hip_yaw: 0.0215, r_hip_roll: -0.0558, r_hip_pitch: 0.3702, r_knee: 0.7985, r_ankle_pitch: 0.4095,
    r_ankle_roll: -0.0062}
- beat: 13.875
  pose: {head_pan: 0.0059, head_tilt: -0.2828, l_shoulder_pitch: -0.126, l_shoulder_roll: 0.1722, l_elbow: 0.398, r_shoulder_pitch: -0.1139, r_shoulder_roll: -0.2142, r_elbow: 0.3227, l_hip_yaw: 0.0102,
    l_hip_roll: -0.128, l_hip_pitch: 0.1843, l_knee: 0.6347, l_ankle_pitch: 0.4299, l_ankle_roll: 0.0666, r_hip_yaw: 0.0087, r_hip_roll: -0.0551, r_hip_pitch: 0.3646, r_knee: 0.7975, r_ankle_pitch: 0.4126,
    r_ankle_roll: -0.0063}
- beat: 14
  pose: {head_pan: 0.0056, head_tilt: -0.2823, l_shoulder_pitch: -0.1333, l_shoulder_roll: 0.1731, l_elbow: 0.4011, r_shoulder_pitch: -0.1131, r_shoulder_roll: -0.2135, r_elbow: 0.3135, l_hip_yaw: 0.0028,
    l_hip_roll: -0.1276, l_hip_pitch: 0.1846, l_knee: 0.6356, l_ankle_pitch: 0.4297, l_ankle_roll: 0.0665, r_hip_yaw: 0.0012, r_hip_roll: -0.0547, r_hip_pitch: 0.3615, r_knee: 0.7969, r_ankle_pitch: 0.4143,
    r_ankle_roll: -0.0064}
- beat: 14.125
  pose: {head_pan: 0.0055, head_tilt: -0.282, l_shoulder_pitch: -0.1396, l_shoulder_roll: 0.1744, l_elbow: 0.405, r_shoulder_pitch: -0.1099, r_shoulder_roll: -0.212, r_elbow: 0.3, l_hip_yaw: -0.0045, l_hip_roll: -0.1272,
    l_hip_pitch: 0.1853, l_knee: 0.6364, l_ankle_pitch: 0.4293, l_ankle_roll: 0.0664, r_hip_yaw: -0.0061, r_hip_roll: -0.0543, r_hip_pitch: 0.3588, r_knee: 0.7961, r_ankle_pitch: 0.4157, r_ankle_roll: -0.0065}
- beat: 14.25
  pose: {head_pan: 0.0057, head_tilt: -0.2817, l_shoulder_pitch: -0.1488, l_shoulder_roll: 0.177, l_elbow: 0.4122, r_shoulder_pitch: -0.1031, r_shoulder_roll: -0.2092, r_elbow: 0.2761, l_hip_yaw: -0.0166,
    l_hip_roll: -0.1266, l_hip_pitch: 0.1869, l_knee: 0.6377, l_ankle_pitch: 0.4283, l_ankle_roll: 0.0662, r_hip_yaw: -0.0182, r_hip_roll: -0.0537, r_hip_pitch: 0.3547, r_knee: 0.7948, r_ankle_pitch: 0.4178,
    r_ankle_roll: -0.0067}
- beat: 14.375
  pose: {head_pan: 0.0073, head_tilt: -0.2827, l_shoulder_pitch: -0.1589, l_shoulder_roll: 0.1804, l_elbow: 0.4224, r_shoulder_pitch: -0.0942, r_shoulder_roll: -0.2068, r_elbow: 0.2465, l_hip_yaw: -0.0352,
    l_hip_roll: -0.1255, l_hip_pitch: 0.1903, l_knee: 0.6398, l_ankle_pitch: 0.4265, l_ankle_roll: 0.0659, r_hip_yaw: -0.0369, r_hip_roll: -0.0528, r_hip_pitch: 0.3491, r_knee: 0.7922, r_ankle_pitch: 0.4203,
    r_ankle_roll: -0.0068}
- beat: 14.5
  pose: {head_pan: 0.0108, head_tilt: -0.2841, l_shoulder_pitch: -0.1617, l_shoulder_roll: 0.1819, l_elbow: 0.4168, r_shoulder_pitch: -0.0903, r_shoulder_roll: -0.2069, r_elbow: 0.2364, l_hip_yaw: -0.055,
    l_hip_roll: -0.1225, l_hip_pitch: 0.1953, l_knee: 0.6429, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0651, r_hip_yaw: -0.0567, r_hip_roll: -0.05, r_hip_pitch: 0.3432, r_knee: 0.7877, r_ankle_pitch: 0.4217,
    r_ankle_roll: -0.0074}
- beat: 14.625
  pose: {head_pan: 0.0136, head_tilt: -0.2825, l_shoulder_pitch: -0.159, l_shoulder_roll: 0.183, l_elbow: 0.4002, r_shoulder_pitch: -0.0841, r_shoulder_roll: -0.2049, r_elbow: 0.2375, l_hip_yaw: -0.068,
    l_hip_roll: -0.1185, l_hip_pitch: 0.199, l_knee: 0.6462, l_ankle_pitch: 0.4241, l_ankle_roll: 0.0639, r_hip_yaw: -0.0697, r_hip_roll: -0.0463, r_hip_pitch: 0.3385, r_knee: 0.7832, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0085}
- beat: 14.75
  pose: {head_pan: 0.0158, head_tilt: -0.281, l_shoulder_pitch: -0.1569, l_shoulder_roll: 0.1815, l_elbow: 0.3908, r_shoulder_pitch: -0.0859, r_shoulder_roll: -0.206, r_elbow: 0.2542, l_hip_yaw: -0.0743,
    l_hip_roll: -0.1159, l_hip_pitch: 0.1998, l_knee: 0.6486, l_ankle_pitch: 0.4246, l_ankle_roll: 0.0631, r_hip_yaw: -0.076, r_hip_roll: -0.0437, r_hip_pitch: 0.3346, r_knee: 0.7806, r_ankle_pitch: 0.4221,
    r_ankle_roll: -0.0091}
- beat: 14.875
  pose: {head_pan: 0.0174, head_tilt: -0.2804, l_shoulder_pitch: -0.1555, l_shoulder_roll: 0.1785, l_elbow: 0.3848, r_shoulder_pitch: -0.0899, r_shoulder_roll: -0.2082, r_elbow: 0.27, l_hip_yaw: -0.0769,
    l_hip_roll: -0.1146, l_hip_pitch: 0.1996, l_knee: 0.65, l_ankle_pitch: 0.4253, l_ankle_roll: 0.0628, r_hip_yaw: -0.0787, r_hip_roll: -0.0424, r_hip_pitch: 0.3322, r_knee: 0.7795, r_ankle_pitch: 0.4224,
    r_ankle_roll: -0.0094}
- beat: 15
  pose: {head_pan: 0.0184, head_tilt: -0.2799, l_shoulder_pitch: -0.1546, l_shoulder_roll: 0.1764, l_elbow: 0.381, r_shoulder_pitch: -0.0925, r_shoulder_roll: -0.2097, r_elbow: 0.2795, l_hip_yaw: -0.0782,
    l_hip_roll: -0.1139, l_hip_pitch: 0.1994, l_knee: 0.6507, l_ankle_pitch: 0.4257, l_ankle_roll: 0.0627, r_hip_yaw: -0.08, r_hip_roll: -0.0418, r_hip_pitch: 0.3308, r_knee: 0.7789, r_ankle_pitch: 0.4226,
    r_ankle_roll: -0.0095}
- beat: 15.125
  pose: {head_pan: 0.0192, head_tilt: -0.2793, l_shoulder_pitch: -0.1534, l_shoulder_roll: 0.1745, l_elbow: 0.3773, r_shoulder_pitch: -0.0941, r_shoulder_roll: -0.2108, r_elbow: 0.2867, l_hip_yaw: -0.0795,
    l_hip_roll: -0.1132, l_hip_pitch: 0.1994, l_knee: 0.6515, l_ankle_pitch: 0.426, l_ankle_roll: 0.0625, r_hip_yaw: -0.0814, r_hip_roll: -0.0411, r_hip_pitch: 0.3296, r_knee: 0.7782, r_ankle_pitch: 0.4227,
    r_ankle_roll: -0.0096}
- beat: 15.25
  pose: {head_pan: 0.0202, head_tilt: -0.2781, l_shoulder_pitch: -0.1507, l_shoulder_roll: 0.1724, l_elbow: 0.3716, r_shoulder_pitch: -0.0961, r_shoulder_roll: -0.2119, r_elbow: 0.2957, l_hip_yaw: -0.0825,
    l_hip_roll: -0.1117, l_hip_pitch: 0.1997, l_knee: 0.6528, l_ankle_pitch: 0.4264, l_ankle_roll: 0.0621, r_hip_yaw: -0.0844, r_hip_roll: -0.0397, r_hip_pitch: 0.3275, r_knee: 0.7769, r_ankle_pitch: 0.4228,
    r_ankle_roll: -0.0099}
- beat: 15.375
  pose: {head_pan: 0.0199, head_tilt: -0.2764, l_shoulder_pitch: -0.1432, l_shoulder_roll: 0.1728, l_elbow: 0.3647, r_shoulder_pitch: -0.1, r_shoulder_roll: -0.2113, r_elbow: 0.3024, l_hip_yaw: -0.0902,
    l_hip_roll: -0.1086, l_hip_pitch: 0.2014, l_knee: 0.6556, l_ankle_pitch: 0.4267, l_ankle_roll: 0.0611, r_hip_yaw: -0.0922, r_hip_roll: -0.0367, r_hip_pitch: 0.3236, r_knee: 0.7737, r_ankle_pitch: 0.4228,
    r_ankle_roll: -0.0108}
- beat: 15.5
  pose: {head_pan: 0.0181, head_tilt: -0.2776, l_shoulder_pitch: -0.1317, l_shoulder_roll: 0.176, l_elbow: 0.3633, r_shoulder_pitch: -0.1099, r_shoulder_roll: -0.2063, r_elbow: 0.3052, l_hip_yaw: -0.1026,
    l_hip_roll: -0.1041, l_hip_pitch: 0.2031, l_knee: 0.66, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0595, r_hip_yaw: -0.1047, r_hip_roll: -0.0325, r_hip_pitch: 0.3166, r_knee: 0.7694, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.012}
- beat: 15.625
  pose: {head_pan: 0.0181, head_tilt: -0.2818, l_shoulder_pitch: -0.1315, l_shoulder_roll: 0.1757, l_elbow: 0.3744, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.1978, r_elbow: 0.2974, l_hip_yaw: -0.1111,
    l_hip_roll: -0.1008, l_hip_pitch: 0.2029, l_knee: 0.6635, l_ankle_pitch: 0.4289, l_ankle_roll: 0.0583, r_hip_yaw: -0.1134, r_hip_roll: -0.0295, r_hip_pitch: 0.3102, r_knee: 0.7667, r_ankle_pitch: 0.4249,
    r_ankle_roll: -0.013}
- beat: 15.75
  pose: {head_pan: 0.0184, head_tilt: -0.2845, l_shoulder_pitch: -0.1328, l_shoulder_roll: 0.175, l_elbow: 0.3816, r_shoulder_pitch: -0.1029, r_shoulder_roll: -0.1894, r_elbow: 0.279, l_hip_yaw: -0.1154,
    l_hip_roll: -0.0976, l_hip_pitch: 0.2036, l_knee: 0.6661, l_ankle_pitch: 0.4298, l_ankle_roll: 0.0572, r_hip_yaw: -0.1178, r_hip_roll: -0.0264, r_hip_pitch: 0.3068, r_knee: 0.7641, r_ankle_pitch: 0.4248,
    r_ankle_roll: -0.014}
- beat: 15.875
  pose: {head_pan: 0.0185, head_tilt: -0.2855, l_shoulder_pitch: -0.1315, l_shoulder_roll: 0.175, l_elbow: 0.3819, r_shoulder_pitch: -0.0971, r_shoulder_roll: -0.1841, r_elbow: 0.2662, l_hip_yaw: -0.1167,
    l_hip_roll: -0.0952, l_hip_pitch: 0.2045, l_knee: 0.6677, l_ankle_pitch: 0.4304, l_ankle_roll: 0.0563, r_hip_yaw: -0.119, r_hip_roll: -0.0241, r_hip_pitch: 0.3055, r_knee: 0.7622, r_ankle_pitch: 0.424,
    r_ankle_roll: -0.0149}
- beat: 16
  pose: {head_pan: 0.0187, head_tilt: -0.2859, l_shoulder_pitch: -0.1302, l_shoulder_roll: 0.1752, l_elbow: 0.3807, r_shoulder_pitch: -0.0943, r_shoulder_roll: -0.1814, r_elbow: 0.2599, l_hip_yaw: -0.1167,
    l_hip_roll: -0.0938, l_hip_pitch: 0.2049, l_knee: 0.6685, l_ankle_pitch: 0.4308, l_ankle_roll: 0.0558, r_hip_yaw: -0.1191, r_hip_roll: -0.0226, r_hip_pitch: 0.305, r_knee: 0.7612, r_ankle_pitch: 0.4234,
    r_ankle_roll: -0.0154}
