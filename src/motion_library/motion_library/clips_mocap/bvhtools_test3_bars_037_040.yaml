# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_037_040
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 37-40
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0252, head_tilt: -0.347, l_shoulder_pitch: -0.1031, l_shoulder_roll: 0.2011, l_elbow: 0.3893, r_shoulder_pitch: -0.0876, r_shoulder_roll: -0.164, r_elbow: 0.2899, l_hip_yaw: -0.1074,
    l_hip_roll: -0.0482, l_hip_pitch: 0.3041, l_knee: 0.6703, l_ankle_pitch: 0.4013, l_ankle_roll: 0.0401, r_hip_yaw: -0.1049, r_hip_roll: 0.0234, r_hip_pitch: 0.382, r_knee: 0.7075, r_ankle_pitch: 0.3606,
    r_ankle_roll: -0.0317}
- beat: 0.125
  pose: {head_pan: 0.0253, head_tilt: -0.347, l_shoulder_pitch: -0.102, l_shoulder_roll: 0.2009, l_elbow: 0.3949, r_shoulder_pitch: -0.0897, r_shoulder_roll: -0.1669, r_elbow: 0.2864, l_hip_yaw: -0.1058,
    l_hip_roll: -0.044, l_hip_pitch: 0.3026, l_knee: 0.6741, l_ankle_pitch: 0.4045, l_ankle_roll: 0.0388, r_hip_yaw: -0.1034, r_hip_roll: 0.0277, r_hip_pitch: 0.3778, r_knee: 0.7048, r_ankle_pitch: 0.36,
    r_ankle_roll: -0.033}
- beat: 0.25
  pose: {head_pan: 0.0254, head_tilt: -0.3472, l_shoulder_pitch: -0.102, l_shoulder_roll: 0.2025, l_elbow: 0.4056, r_shoulder_pitch: -0.0936, r_shoulder_roll: -0.1715, r_elbow: 0.2859, l_hip_yaw: -0.1056,
    l_hip_roll: -0.0405, l_hip_pitch: 0.302, l_knee: 0.6772, l_ankle_pitch: 0.4067, l_ankle_roll: 0.0378, r_hip_yaw: -0.1033, r_hip_roll: 0.0313, r_hip_pitch: 0.3745, r_knee: 0.7025, r_ankle_pitch: 0.3595,
    r_ankle_roll: -0.0341}
- beat: 0.375
  pose: {head_pan: 0.0253, head_tilt: -0.3472, l_shoulder_pitch: -0.1019, l_shoulder_roll: 0.2051, l_elbow: 0.4153, r_shoulder_pitch: -0.0972, r_shoulder_roll: -0.177, r_elbow: 0.2863, l_hip_yaw: -0.1064,
    l_hip_roll: -0.0373, l_hip_pitch: 0.3021, l_knee: 0.6799, l_ankle_pitch: 0.4084, l_ankle_roll: 0.0368, r_hip_yaw: -0.1042, r_hip_roll: 0.0345, r_hip_pitch: 0.3719, r_knee: 0.7003, r_ankle_pitch: 0.359,
    r_ankle_roll: -0.035}
- beat: 0.5
  pose: {head_pan: 0.0252, head_tilt: -0.3466, l_shoulder_pitch: -0.1022, l_shoulder_roll: 0.2071, l_elbow: 0.4217, r_shoulder_pitch: -0.0978, r_shoulder_roll: -0.1822, r_elbow: 0.2863, l_hip_yaw: -0.1067,
    l_hip_roll: -0.0343, l_hip_pitch: 0.3026, l_knee: 0.6823, l_ankle_pitch: 0.4097, l_ankle_roll: 0.036, r_hip_yaw: -0.1046, r_hip_roll: 0.0374, r_hip_pitch: 0.37, r_knee: 0.6982, r_ankle_pitch: 0.3582,
    r_ankle_roll: -0.0358}
- beat: 0.625
  pose: {head_pan: 0.0257, head_tilt: -0.3446, l_shoulder_pitch: -0.1041, l_shoulder_roll: 0.2071, l_elbow: 0.4266, r_shoulder_pitch: -0.0944, r_shoulder_roll: -0.1857, r_elbow: 0.2852, l_hip_yaw: -0.105,
    l_hip_roll: -0.032, l_hip_pitch: 0.3029, l_knee: 0.6841, l_ankle_pitch: 0.411, l_ankle_roll: 0.0353, r_hip_yaw: -0.1029, r_hip_roll: 0.0398, r_hip_pitch: 0.3691, r_knee: 0.6964, r_ankle_pitch: 0.3571,
    r_ankle_roll: -0.0366}
- beat: 0.75
  pose: {head_pan: 0.0267, head_tilt: -0.3419, l_shoulder_pitch: -0.1068, l_shoulder_roll: 0.2056, l_elbow: 0.4314, r_shoulder_pitch: -0.0893, r_shoulder_roll: -0.1866, r_elbow: 0.2833, l_hip_yaw: -0.1022,
    l_hip_roll: -0.0303, l_hip_pitch: 0.3029, l_knee: 0.6855, l_ankle_pitch: 0.4121, l_ankle_roll: 0.0348, r_hip_yaw: -0.1001, r_hip_roll: 0.0417, r_hip_pitch: 0.3688, r_knee: 0.6951, r_ankle_pitch: 0.3559,
    r_ankle_roll: -0.0372}
- beat: 0.875
  pose: {head_pan: 0.0277, head_tilt: -0.3393, l_shoulder_pitch: -0.1093, l_shoulder_roll: 0.2039, l_elbow: 0.435, r_shoulder_pitch: -0.0851, r_shoulder_roll: -0.1862, r_elbow: 0.2826, l_hip_yaw: -0.1002,
    l_hip_roll: -0.0289, l_hip_pitch: 0.3027, l_knee: 0.6866, l_ankle_pitch: 0.4131, l_ankle_roll: 0.0344, r_hip_yaw: -0.0981, r_hip_roll: 0.0431, r_hip_pitch: 0.3683, r_knee: 0.6942, r_ankle_pitch: 0.3552,
    r_ankle_roll: -0.0376}
- beat: 1
  pose: {head_pan: 0.0281, head_tilt: -0.3374, l_shoulder_pitch: -0.1117, l_shoulder_roll: 0.2027, l_elbow: 0.4355, r_shoulder_pitch: -0.0825, r_shoulder_roll: -0.186, r_elbow: 0.2842, l_hip_yaw: -0.0997,
    l_hip_roll: -0.0274, l_hip_pitch: 0.3024, l_knee: 0.6879, l_ankle_pitch: 0.4142, l_ankle_roll: 0.0339, r_hip_yaw: -0.0976, r_hip_roll: 0.0447, r_hip_pitch: 0.367, r_knee: 0.6933, r_ankle_pitch: 0.3549,
    r_ankle_roll: -0.0381}
- beat: 1.125
  pose: {head_pan: 0.0281, head_tilt: -0.3359, l_shoulder_pitch: -0.1138, l_shoulder_roll: 0.2022, l_elbow: 0.43, r_shoulder_pitch: -0.0802, r_shoulder_roll: -0.1867, r_elbow: 0.2873, l_hip_yaw: -0.1, l_hip_roll: -0.025,
    l_hip_pitch: 0.3021, l_knee: 0.69, l_ankle_pitch: 0.4156, l_ankle_roll: 0.0332, r_hip_yaw: -0.098, r_hip_roll: 0.047, r_hip_pitch: 0.3649, r_knee: 0.6918, r_ankle_pitch: 0.3547, r_ankle_roll: -0.0388}
- beat: 1.25
  pose: {head_pan: 0.0274, head_tilt: -0.3337, l_shoulder_pitch: -0.1144, l_shoulder_roll: 0.2017, l_elbow: 0.4161, r_shoulder_pitch: -0.0772, r_shoulder_roll: -0.1873, r_elbow: 0.2908, l_hip_yaw: -0.0999,
    l_hip_roll: -0.0215, l_hip_pitch: 0.3024, l_knee: 0.6929, l_ankle_pitch: 0.4175, l_ankle_roll: 0.0321, r_hip_yaw: -0.0979, r_hip_roll: 0.0505, r_hip_pitch: 0.3626, r_knee: 0.6895, r_ankle_pitch: 0.3539,
    r_ankle_roll: -0.0399}
- beat: 1.375
  pose: {head_pan: 0.0262, head_tilt: -0.3304, l_shoulder_pitch: -0.1131, l_shoulder_roll: 0.2019, l_elbow: 0.3939, r_shoulder_pitch: -0.0743, r_shoulder_roll: -0.1865, r_elbow: 0.2952, l_hip_yaw: -0.0985,
    l_hip_roll: -0.0169, l_hip_pitch: 0.303, l_knee: 0.6964, l_ankle_pitch: 0.4199, l_ankle_roll: 0.0306, r_hip_yaw: -0.0966, r_hip_roll: 0.0551, r_hip_pitch: 0.3604, r_knee: 0.6864, r_ankle_pitch: 0.3524,
    r_ankle_roll: -0.0414}
- beat: 1.5
  pose: {head_pan: 0.0245, head_tilt: -0.3263, l_shoulder_pitch: -0.1108, l_shoulder_roll: 0.2037, l_elbow: 0.3673, r_shoulder_pitch: -0.0713, r_shoulder_roll: -0.1837, r_elbow: 0.2993, l_hip_yaw: -0.0955,
    l_hip_roll: -0.0118, l_hip_pitch: 0.3032, l_knee: 0.7003, l_ankle_pitch: 0.4228, l_ankle_roll: 0.0289, r_hip_yaw: -0.0936, r_hip_roll: 0.0603, r_hip_pitch: 0.358, r_knee: 0.683, r_ankle_pitch: 0.3507,
    r_ankle_roll: -0.0433}
- beat: 1.625
  pose: {head_pan: 0.0228, head_tilt: -0.3221, l_shoulder_pitch: -0.1079, l_shoulder_roll: 0.2078, l_elbow: 0.3435, r_shoulder_pitch: -0.0671, r_shoulder_roll: -0.1793, r_elbow: 0.2991, l_hip_yaw: -0.0911,
    l_hip_roll: -0.0069, l_hip_pitch: 0.3021, l_knee: 0.7042, l_ankle_pitch: 0.4263, l_ankle_roll: 0.0271, r_hip_yaw: -0.0894, r_hip_roll: 0.0653, r_hip_pitch: 0.3552, r_knee: 0.6803, r_ankle_pitch: 0.3493,
    r_ankle_roll: -0.0451}
- beat: 1.75
  pose: {head_pan: 0.021, head_tilt: -0.3175, l_shoulder_pitch: -0.104, l_shoulder_roll: 0.2136, l_elbow: 0.3249, r_shoulder_pitch: -0.0613, r_shoulder_roll: -0.1753, r_elbow: 0.2932, l_hip_yaw: -0.0862,
    l_hip_roll: -0.0025, l_hip_pitch: 0.2997, l_knee: 0.7081, l_ankle_pitch: 0.4302, l_ankle_roll: 0.0255, r_hip_yaw: -0.0846, r_hip_roll: 0.0698, r_hip_pitch: 0.3516, r_knee: 0.6782, r_ankle_pitch: 0.3485,
    r_ankle_roll: -0.0469}
- beat: 1.875
  pose: {head_pan: 0.0188, head_tilt: -0.3122, l_shoulder_pitch: -0.1007, l_shoulder_roll: 0.2199, l_elbow: 0.3092, r_shoulder_pitch: -0.0559, r_shoulder_roll: -0.1727, r_elbow: 0.2847, l_hip_yaw: -0.0811,
    l_hip_roll: 0.0017, l_hip_pitch: 0.2963, l_knee: 0.712, l_ankle_pitch: 0.4346, l_ankle_roll: 0.0239, r_hip_yaw: -0.0797, r_hip_roll: 0.0742, r_hip_pitch: 0.3473, r_knee: 0.6766, r_ankle_pitch: 0.3482,
    r_ankle_roll: -0.0485}
- beat: 2
  pose: {head_pan: 0.0157, head_tilt: -0.3058, l_shoulder_pitch: -0.1007, l_shoulder_roll: 0.2256, l_elbow: 0.2966, r_shoulder_pitch: -0.0531, r_shoulder_roll: -0.171, r_elbow: 0.2771, l_hip_yaw: -0.0758,
    l_hip_roll: 0.0058, l_hip_pitch: 0.2916, l_knee: 0.716, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0225, r_hip_yaw: -0.0747, r_hip_roll: 0.0783, r_hip_pitch: 0.342, r_knee: 0.6754, r_ankle_pitch: 0.3485,
    r_ankle_roll: -0.0501}
- beat: 2.125
  pose: {head_pan: 0.0118, head_tilt: -0.2977, l_shoulder_pitch: -0.1048, l_shoulder_roll: 0.2307, l_elbow: 0.2899, r_shoulder_pitch: -0.0546, r_shoulder_roll: -0.1683, r_elbow: 0.2723, l_hip_yaw: -0.0703,
    l_hip_roll: 0.0093, l_hip_pitch: 0.2855, l_knee: 0.7198, l_ankle_pitch: 0.4449, l_ankle_roll: 0.0212, r_hip_yaw: -0.0695, r_hip_roll: 0.082, r_hip_pitch: 0.3358, r_knee: 0.675, r_ankle_pitch: 0.3498,
    r_ankle_roll: -0.0515}
- beat: 2.25
  pose: {head_pan: 0.0077, head_tilt: -0.2881, l_shoulder_pitch: -0.1092, l_shoulder_roll: 0.2361, l_elbow: 0.2873, r_shoulder_pitch: -0.0607, r_shoulder_roll: -0.1647, r_elbow: 0.2721, l_hip_yaw: -0.0643,
    l_hip_roll: 0.0122, l_hip_pitch: 0.2779, l_knee: 0.723, l_ankle_pitch: 0.4505, l_ankle_roll: 0.0201, r_hip_yaw: -0.0639, r_hip_roll: 0.085, r_hip_pitch: 0.3291, r_knee: 0.6755, r_ankle_pitch: 0.3518,
    r_ankle_roll: -0.0528}
- beat: 2.375
  pose: {head_pan: 0.0044, head_tilt: -0.2781, l_shoulder_pitch: -0.1122, l_shoulder_roll: 0.2411, l_elbow: 0.2837, r_shoulder_pitch: -0.0708, r_shoulder_roll: -0.1622, r_elbow: 0.2795, l_hip_yaw: -0.0569,
    l_hip_roll: 0.0141, l_hip_pitch: 0.2689, l_knee: 0.7256, l_ankle_pitch: 0.4564, l_ankle_roll: 0.0193, r_hip_yaw: -0.0569, r_hip_roll: 0.0871, r_hip_pitch: 0.3222, r_knee: 0.6769, r_ankle_pitch: 0.3543,
    r_ankle_roll: -0.0537}
- beat: 2.5
  pose: {head_pan: 0.0025, head_tilt: -0.2685, l_shoulder_pitch: -0.1146, l_shoulder_roll: 0.2445, l_elbow: 0.2774, r_shoulder_pitch: -0.0815, r_shoulder_roll: -0.1615, r_elbow: 0.2932, l_hip_yaw: -0.0466,
    l_hip_roll: 0.0151, l_hip_pitch: 0.2583, l_knee: 0.7272, l_ankle_pitch: 0.4624, l_ankle_roll: 0.0188, r_hip_yaw: -0.0471, r_hip_roll: 0.0883, r_hip_pitch: 0.3159, r_knee: 0.6795, r_ankle_pitch: 0.357,
    r_ankle_roll: -0.0544}
- beat: 2.625
  pose: {head_pan: 0.0019, head_tilt: -0.2589, l_shoulder_pitch: -0.1168, l_shoulder_roll: 0.2455, l_elbow: 0.273, r_shoulder_pitch: -0.0874, r_shoulder_roll: -0.1612, r_elbow: 0.3066, l_hip_yaw: -0.0336,
    l_hip_roll: 0.0154, l_hip_pitch: 0.2471, l_knee: 0.7279, l_ankle_pitch: 0.4682, l_ankle_roll: 0.0186, r_hip_yaw: -0.0346, r_hip_roll: 0.0888, r_hip_pitch: 0.3107, r_knee: 0.6827, r_ankle_pitch: 0.3594,
    r_ankle_roll: -0.0548}
- beat: 2.75
  pose: {head_pan: 0.0013, head_tilt: -0.2489, l_shoulder_pitch: -0.1178, l_shoulder_roll: 0.2453, l_elbow: 0.2789, r_shoulder_pitch: -0.0886, r_shoulder_roll: -0.1598, r_elbow: 0.3156, l_hip_yaw: -0.0202,
    l_hip_roll: 0.0156, l_hip_pitch: 0.2365, l_knee: 0.7283, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0184, r_hip_yaw: -0.0215, r_hip_roll: 0.0892, r_hip_pitch: 0.3063, r_knee: 0.686, r_ankle_pitch: 0.3613,
    r_ankle_roll: -0.0552}
- beat: 2.875
  pose: {head_pan: 0.0004, head_tilt: -0.2394, l_shoulder_pitch: -0.1158, l_shoulder_roll: 0.2451, l_elbow: 0.2977, r_shoulder_pitch: -0.0886, r_shoulder_roll: -0.1575, r_elbow: 0.3215, l_hip_yaw: -0.0079,
    l_hip_roll: 0.016, l_hip_pitch: 0.2263, l_knee: 0.7287, l_ankle_pitch: 0.4784, l_ankle_roll: 0.0182, r_hip_yaw: -0.0097, r_hip_roll: 0.0896, r_hip_pitch: 0.3021, r_knee: 0.6893, r_ankle_pitch: 0.3631,
    r_ankle_roll: -0.0555}
- beat: 3
  pose: {head_pan: -0.0005, head_tilt: -0.2315, l_shoulder_pitch: -0.1085, l_shoulder_roll: 0.2459, l_elbow: 0.3246, r_shoulder_pitch: -0.0882, r_shoulder_roll: -0.1545, r_elbow: 0.3238, l_hip_yaw: 0.0032,
    l_hip_roll: 0.0162, l_hip_pitch: 0.2168, l_knee: 0.729, l_ankle_pitch: 0.4826, l_ankle_roll: 0.0179, r_hip_yaw: 0.001, r_hip_roll: 0.09, r_hip_pitch: 0.2981, r_knee: 0.6926, r_ankle_pitch: 0.3648, r_ankle_roll: -0.0559}
- beat: 3.125
  pose: {head_pan: -0.0011, head_tilt: -0.224, l_shoulder_pitch: -0.0925, l_shoulder_roll: 0.2477, l_elbow: 0.3498, r_shoulder_pitch: -0.0838, r_shoulder_roll: -0.1506, r_elbow: 0.3205, l_hip_yaw: 0.0139,
    l_hip_roll: 0.0162, l_hip_pitch: 0.2089, l_knee: 0.7288, l_ankle_pitch: 0.4857, l_ankle_roll: 0.0177, r_hip_yaw: 0.0114, r_hip_roll: 0.0899, r_hip_pitch: 0.2957, r_knee: 0.6956, r_ankle_pitch: 0.3656,
    r_ankle_roll: -0.0561}
- beat: 3.25
  pose: {head_pan: -0.0018, head_tilt: -0.2151, l_shoulder_pitch: -0.0697, l_shoulder_roll: 0.2486, l_elbow: 0.3647, r_shoulder_pitch: -0.0748, r_shoulder_roll: -0.1467, r_elbow: 0.3128, l_hip_yaw: 0.0239,
    l_hip_roll: 0.0159, l_hip_pitch: 0.2037, l_knee: 0.7281, l_ankle_pitch: 0.4874, l_ankle_roll: 0.0176, r_hip_yaw: 0.0212, r_hip_roll: 0.0896, r_hip_pitch: 0.2956, r_knee: 0.698, r_ankle_pitch: 0.3652,
    r_ankle_roll: -0.0562}
- beat: 3.375
  pose: {head_pan: -0.0028, head_tilt: -0.2054, l_shoulder_pitch: -0.0455, l_shoulder_roll: 0.2463, l_elbow: 0.3694, r_shoulder_pitch: -0.0644, r_shoulder_roll: -0.1437, r_elbow: 0.3035, l_hip_yaw: 0.0316,
    l_hip_roll: 0.0152, l_hip_pitch: 0.2007, l_knee: 0.7273, l_ankle_pitch: 0.488, l_ankle_roll: 0.0177, r_hip_yaw: 0.0288, r_hip_roll: 0.0888, r_hip_pitch: 0.2966, r_knee: 0.6997, r_ankle_pitch: 0.3644,
    r_ankle_roll: -0.056}
- beat: 3.5
  pose: {head_pan: -0.0041, head_tilt: -0.1962, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.2404, l_elbow: 0.3706, r_shoulder_pitch: -0.0562, r_shoulder_roll: -0.142, r_elbow: 0.2964, l_hip_yaw: 0.0359,
    l_hip_roll: 0.014, l_hip_pitch: 0.1992, l_knee: 0.7264, l_ankle_pitch: 0.4878, l_ankle_roll: 0.0181, r_hip_yaw: 0.0329, r_hip_roll: 0.0876, r_hip_pitch: 0.2977, r_knee: 0.7011, r_ankle_pitch: 0.3639,
    r_ankle_roll: -0.0555}
- beat: 3.625
  pose: {head_pan: -0.0053, head_tilt: -0.1879, l_shoulder_pitch: -0.0041, l_shoulder_roll: 0.2322, l_elbow: 0.376, r_shoulder_pitch: -0.0528, r_shoulder_roll: -0.1417, r_elbow: 0.2949, l_hip_yaw: 0.0366,
    l_hip_roll: 0.0118, l_hip_pitch: 0.1988, l_knee: 0.7251, l_ankle_pitch: 0.4867, l_ankle_roll: 0.019, r_hip_yaw: 0.0337, r_hip_roll: 0.0855, r_hip_pitch: 0.2988, r_knee: 0.7024, r_ankle_pitch: 0.3639,
    r_ankle_roll: -0.0547}
- beat: 3.75
  pose: {head_pan: -0.0057, head_tilt: -0.1805, l_shoulder_pitch: 0.0131, l_shoulder_roll: 0.2235, l_elbow: 0.3863, r_shoulder_pitch: -0.052, r_shoulder_roll: -0.1426, r_elbow: 0.2972, l_hip_yaw: 0.0359,
    l_hip_roll: 0.0088, l_hip_pitch: 0.1989, l_knee: 0.7235, l_ankle_pitch: 0.485, l_ankle_roll: 0.0202, r_hip_yaw: 0.0329, r_hip_roll: 0.0825, r_hip_pitch: 0.3002, r_knee: 0.704, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.0535}
- beat: 3.875
  pose: {head_pan: -0.0055, head_tilt: -0.1739, l_shoulder_pitch: 0.0254, l_shoulder_roll: 0.2142, l_elbow: 0.3974, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.1445, r_elbow: 0.2987, l_hip_yaw: 0.035,
    l_hip_roll: 0.0054, l_hip_pitch: 0.1989, l_knee: 0.7214, l_ankle_pitch: 0.4832, l_ankle_roll: 0.0216, r_hip_yaw: 0.032, r_hip_roll: 0.0791, r_hip_pitch: 0.3018, r_knee: 0.7059, r_ankle_pitch: 0.3647,
    r_ankle_roll: -0.0522}
- beat: 4
  pose: {head_pan: -0.0048, head_tilt: -0.1682, l_shoulder_pitch: 0.031, l_shoulder_roll: 0.2039, l_elbow: 0.4047, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1477, r_elbow: 0.2969, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0017, l_hip_pitch: 0.1986, l_knee: 0.7193, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0231, r_hip_yaw: 0.031, r_hip_roll: 0.0755, r_hip_pitch: 0.3031, r_knee: 0.708, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0507}
- beat: 4.125
  pose: {head_pan: -0.004, head_tilt: -0.164, l_shoulder_pitch: 0.0328, l_shoulder_roll: 0.1925, l_elbow: 0.4038, r_shoulder_pitch: -0.0395, r_shoulder_roll: -0.1522, r_elbow: 0.292, l_hip_yaw: 0.0313,
    l_hip_roll: -0.0022, l_hip_pitch: 0.1982, l_knee: 0.7172, l_ankle_pitch: 0.4797, l_ankle_roll: 0.0248, r_hip_yaw: 0.0284, r_hip_roll: 0.0717, r_hip_pitch: 0.3038, r_knee: 0.7101, r_ankle_pitch: 0.367,
    r_ankle_roll: -0.0491}
- beat: 4.25
  pose: {head_pan: -0.0032, head_tilt: -0.1617, l_shoulder_pitch: 0.0343, l_shoulder_roll: 0.1804, l_elbow: 0.3949, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.1567, r_elbow: 0.2854, l_hip_yaw: 0.0262,
    l_hip_roll: -0.006, l_hip_pitch: 0.1979, l_knee: 0.7155, l_ankle_pitch: 0.4779, l_ankle_roll: 0.0264, r_hip_yaw: 0.0233, r_hip_roll: 0.068, r_hip_pitch: 0.3034, r_knee: 0.7121, r_ankle_pitch: 0.369,
    r_ankle_roll: -0.0476}
- beat: 4.375
  pose: {head_pan: -0.0027, head_tilt: -0.1611, l_shoulder_pitch: 0.0326, l_shoulder_roll: 0.1689, l_elbow: 0.3822, r_shoulder_pitch: -0.0322, r_shoulder_roll: -0.1598, r_elbow: 0.2788, l_hip_yaw: 0.0191,
    l_hip_roll: -0.0095, l_hip_pitch: 0.1975, l_knee: 0.7142, l_ankle_pitch: 0.4764, l_ankle_roll: 0.028, r_hip_yaw: 0.0161, r_hip_roll: 0.0645, r_hip_pitch: 0.3019, r_knee: 0.714, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0461}
- beat: 4.5
  pose: {head_pan: -0.0024, head_tilt: -0.1622, l_shoulder_pitch: 0.0221, l_shoulder_roll: 0.1583, l_elbow: 0.3674, r_shoulder_pitch: -0.0357, r_shoulder_roll: -0.1614, r_elbow: 0.2755, l_hip_yaw: 0.0105,
    l_hip_roll: -0.0127, l_hip_pitch: 0.1961, l_knee: 0.7132, l_ankle_pitch: 0.4756, l_ankle_roll: 0.0294, r_hip_yaw: 0.0074, r_hip_roll: 0.0614, r_hip_pitch: 0.2988, r_knee: 0.7159, r_ankle_pitch: 0.3755,
    r_ankle_roll: -0.0448}
- beat: 4.625
  pose: {head_pan: -0.0024, head_tilt: -0.1647, l_shoulder_pitch: 0.0001, l_shoulder_roll: 0.1487, l_elbow: 0.348, r_shoulder_pitch: -0.045, r_shoulder_roll: -0.1627, r_elbow: 0.278, l_hip_yaw: 0.0011,
    l_hip_roll: -0.016, l_hip_pitch: 0.1928, l_knee: 0.7125, l_ankle_pitch: 0.4758, l_ankle_roll: 0.0307, r_hip_yaw: -0.0022, r_hip_roll: 0.0582, r_hip_pitch: 0.2937, r_knee: 0.7184, r_ankle_pitch: 0.3808,
    r_ankle_roll: -0.0435}
- beat: 4.75
  pose: {head_pan: -0.0024, head_tilt: -0.1675, l_shoulder_pitch: -0.0272, l_shoulder_roll: 0.1413, l_elbow: 0.3231, r_shoulder_pitch: -0.0555, r_shoulder_roll: -0.1643, r_elbow: 0.2828, l_hip_yaw: -0.0078,
    l_hip_roll: -0.0193, l_hip_pitch: 0.1883, l_knee: 0.7117, l_ankle_pitch: 0.4765, l_ankle_roll: 0.0321, r_hip_yaw: -0.0113, r_hip_roll: 0.0548, r_hip_pitch: 0.2878, r_knee: 0.7213, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0421}
- beat: 4.875
  pose: {head_pan: -0.002, head_tilt: -0.1693, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.1389, l_elbow: 0.2959, r_shoulder_pitch: -0.0627, r_shoulder_roll: -0.1656, r_elbow: 0.285, l_hip_yaw: -0.015,
    l_hip_roll: -0.0224, l_hip_pitch: 0.1846, l_knee: 0.7107, l_ankle_pitch: 0.477, l_ankle_roll: 0.0333, r_hip_yaw: -0.0186, r_hip_roll: 0.0518, r_hip_pitch: 0.2832, r_knee: 0.7239, r_ankle_pitch: 0.3916,
    r_ankle_roll: -0.041}
- beat: 5
  pose: {head_pan: -0.0013, head_tilt: -0.1697, l_shoulder_pitch: -0.0727, l_shoulder_roll: 0.1428, l_elbow: 0.2697, r_shoulder_pitch: -0.0658, r_shoulder_roll: -0.1658, r_elbow: 0.2826, l_hip_yaw: -0.0206,
    l_hip_roll: -0.025, l_hip_pitch: 0.1827, l_knee: 0.7095, l_ankle_pitch: 0.4768, l_ankle_roll: 0.0341, r_hip_yaw: -0.0243, r_hip_roll: 0.0492, r_hip_pitch: 0.2808, r_knee: 0.7258, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0402}
- beat: 5.125
  pose: {head_pan: -0.0004, head_tilt: -0.1697, l_shoulder_pitch: -0.0864, l_shoulder_roll: 0.1526, l_elbow: 0.2483, r_shoulder_pitch: -0.0672, r_shoulder_roll: -0.1649, r_elbow: 0.2783, l_hip_yaw: -0.025,
    l_hip_roll: -0.0275, l_hip_pitch: 0.1821, l_knee: 0.708, l_ankle_pitch: 0.4759, l_ankle_roll: 0.0347, r_hip_yaw: -0.0287, r_hip_roll: 0.0466, r_hip_pitch: 0.2801, r_knee: 0.7274, r_ankle_pitch: 0.3974,
    r_ankle_roll: -0.0395}
- beat: 5.25
  pose: {head_pan: 0.0001, head_tilt: -0.1703, l_shoulder_pitch: -0.096, l_shoulder_roll: 0.1653, l_elbow: 0.2347, r_shoulder_pitch: -0.0699, r_shoulder_roll: -0.1637, r_elbow: 0.2778, l_hip_yaw: -0.0282,
    l_hip_roll: -0.0299, l_hip_pitch: 0.1815, l_knee: 0.7064, l_ankle_pitch: 0.475, l_ankle_roll: 0.0352, r_hip_yaw: -0.0319, r_hip_roll: 0.0442, r_hip_pitch: 0.2798, r_knee: 0.729, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.039}
- beat: 5.375
  pose: {head_pan: -0.0002, head_tilt: -0.171, l_shoulder_pitch: -0.103, l_shoulder_roll: 0.179, l_elbow: 0.2288, r_shoulder_pitch: -0.0747, r_shoulder_roll: -0.1625, r_elbow: 0.2827, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0315, l_hip_pitch: 0.181, l_knee: 0.7053, l_ankle_pitch: 0.4744, l_ankle_roll: 0.0354, r_hip_yaw: -0.0344, r_hip_roll: 0.0426, r_hip_pitch: 0.2795, r_knee: 0.7303, r_ankle_pitch: 0.4008,
    r_ankle_roll: -0.0388}
- beat: 5.5
  pose: {head_pan: -0.0011, head_tilt: -0.1709, l_shoulder_pitch: -0.1073, l_shoulder_roll: 0.1919, l_elbow: 0.2279, r_shoulder_pitch: -0.0808, r_shoulder_roll: -0.1614, r_elbow: 0.2903, l_hip_yaw: -0.0331,
    l_hip_roll: -0.0321, l_hip_pitch: 0.181, l_knee: 0.7049, l_ankle_pitch: 0.474, l_ankle_roll: 0.0353, r_hip_yaw: -0.0368, r_hip_roll: 0.0419, r_hip_pitch: 0.2791, r_knee: 0.7307, r_ankle_pitch: 0.4018,
    r_ankle_roll: -0.0389}
- beat: 5.625
  pose: {head_pan: -0.0021, head_tilt: -0.1702, l_shoulder_pitch: -0.1098, l_shoulder_roll: 0.2023, l_elbow: 0.228, r_shoulder_pitch: -0.086, r_shoulder_roll: -0.1606, r_elbow: 0.2959, l_hip_yaw: -0.0357,
    l_hip_roll: -0.0324, l_hip_pitch: 0.1813, l_knee: 0.7048, l_ankle_pitch: 0.4737, l_ankle_roll: 0.0351, r_hip_yaw: -0.0394, r_hip_roll: 0.0416, r_hip_pitch: 0.2785, r_knee: 0.7308, r_ankle_pitch: 0.4025,
    r_ankle_roll: -0.039}
- beat: 5.75
  pose: {head_pan: -0.0019, head_tilt: -0.1697, l_shoulder_pitch: -0.1123, l_shoulder_roll: 0.2088, l_elbow: 0.2266, r_shoulder_pitch: -0.0889, r_shoulder_roll: -0.1604, r_elbow: 0.3005, l_hip_yaw: -0.0366,
    l_hip_roll: -0.0332, l_hip_pitch: 0.1808, l_knee: 0.7042, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0352, r_hip_yaw: -0.0403, r_hip_roll: 0.0408, r_hip_pitch: 0.2783, r_knee: 0.7315, r_ankle_pitch: 0.4032,
    r_ankle_roll: -0.0389}
- beat: 5.875
  pose: {head_pan: -0.0007, head_tilt: -0.1699, l_shoulder_pitch: -0.1144, l_shoulder_roll: 0.2101, l_elbow: 0.2252, r_shoulder_pitch: -0.0909, r_shoulder_roll: -0.1605, r_elbow: 0.3082, l_hip_yaw: -0.035,
    l_hip_roll: -0.0347, l_hip_pitch: 0.1793, l_knee: 0.7031, l_ankle_pitch: 0.4735, l_ankle_roll: 0.0357, r_hip_yaw: -0.0387, r_hip_roll: 0.0393, r_hip_pitch: 0.2786, r_knee: 0.733, r_ankle_pitch: 0.404,
    r_ankle_roll: -0.0384}
- beat: 6
  pose: {head_pan: 0.0007, head_tilt: -0.1706, l_shoulder_pitch: -0.1134, l_shoulder_roll: 0.2055, l_elbow: 0.2288, r_shoulder_pitch: -0.0937, r_shoulder_roll: -0.1608, r_elbow: 0.3191, l_hip_yaw: -0.0324,
    l_hip_roll: -0.0364, l_hip_pitch: 0.1778, l_knee: 0.7018, l_ankle_pitch: 0.4733, l_ankle_roll: 0.0363, r_hip_yaw: -0.0361, r_hip_roll: 0.0377, r_hip_pitch: 0.2794, r_knee: 0.7346, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0379}
- beat: 6.125
  pose: {head_pan: 0.0014, head_tilt: -0.1722, l_shoulder_pitch: -0.1086, l_shoulder_roll: 0.196, l_elbow: 0.2417, r_shoulder_pitch: -0.0967, r_shoulder_roll: -0.1613, r_elbow: 0.329, l_hip_yaw: -0.0305,
    l_hip_roll: -0.038, l_hip_pitch: 0.177, l_knee: 0.7008, l_ankle_pitch: 0.4729, l_ankle_roll: 0.037, r_hip_yaw: -0.0343, r_hip_roll: 0.0361, r_hip_pitch: 0.2804, r_knee: 0.7358, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0372}
- beat: 6.25
  pose: {head_pan: 0.0018, head_tilt: -0.1749, l_shoulder_pitch: -0.1018, l_shoulder_roll: 0.1848, l_elbow: 0.2604, r_shoulder_pitch: -0.0978, r_shoulder_roll: -0.1621, r_elbow: 0.3356, l_hip_yaw: -0.029,
    l_hip_roll: -0.0395, l_hip_pitch: 0.1769, l_knee: 0.6999, l_ankle_pitch: 0.4721, l_ankle_roll: 0.0378, r_hip_yaw: -0.0328, r_hip_roll: 0.0346, r_hip_pitch: 0.2817, r_knee: 0.7368, r_ankle_pitch: 0.4042,
    r_ankle_roll: -0.0364}
- beat: 6.375
  pose: {head_pan: 0.0021, head_tilt: -0.1783, l_shoulder_pitch: -0.0927, l_shoulder_roll: 0.1738, l_elbow: 0.2792, r_shoulder_pitch: -0.0963, r_shoulder_roll: -0.1631, r_elbow: 0.3391, l_hip_yaw: -0.027,
    l_hip_roll: -0.0412, l_hip_pitch: 0.1775, l_knee: 0.6987, l_ankle_pitch: 0.471, l_ankle_roll: 0.0385, r_hip_yaw: -0.0307, r_hip_roll: 0.0329, r_hip_pitch: 0.284, r_knee: 0.7377, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.0357}
- beat: 6.5
  pose: {head_pan: 0.0017, head_tilt: -0.1812, l_shoulder_pitch: -0.079, l_shoulder_roll: 0.1636, l_elbow: 0.2968, r_shoulder_pitch: -0.0927, r_shoulder_roll: -0.1638, r_elbow: 0.3381, l_hip_yaw: -0.0247,
    l_hip_roll: -0.0429, l_hip_pitch: 0.1793, l_knee: 0.6972, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0393, r_hip_yaw: -0.0284, r_hip_roll: 0.0312, r_hip_pitch: 0.2876, r_knee: 0.7383, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0349}
- beat: 6.625
  pose: {head_pan: 0.0003, head_tilt: -0.1831, l_shoulder_pitch: -0.0592, l_shoulder_roll: 0.1538, l_elbow: 0.3113, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.1633, r_elbow: 0.3322, l_hip_yaw: -0.0234,
    l_hip_roll: -0.0445, l_hip_pitch: 0.1825, l_knee: 0.6957, l_ankle_pitch: 0.4666, l_ankle_roll: 0.04, r_hip_yaw: -0.0269, r_hip_roll: 0.0296, r_hip_pitch: 0.2921, r_knee: 0.7384, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0342}
- beat: 6.75
  pose: {head_pan: -0.0013, head_tilt: -0.1853, l_shoulder_pitch: -0.0372, l_shoulder_roll: 0.1444, l_elbow: 0.3195, r_shoulder_pitch: -0.0836, r_shoulder_roll: -0.1611, r_elbow: 0.3272, l_hip_yaw: -0.0225,
    l_hip_roll: -0.046, l_hip_pitch: 0.1859, l_knee: 0.6943, l_ankle_pitch: 0.4641, l_ankle_roll: 0.0406, r_hip_yaw: -0.0258, r_hip_roll: 0.0281, r_hip_pitch: 0.2965, r_knee: 0.7384, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0336}
- beat: 6.875
  pose: {head_pan: -0.0024, head_tilt: -0.1889, l_shoulder_pitch: -0.0184, l_shoulder_roll: 0.1365, l_elbow: 0.3239, r_shoulder_pitch: -0.0815, r_shoulder_roll: -0.1586, r_elbow: 0.3274, l_hip_yaw: -0.0212,
    l_hip_roll: -0.0476, l_hip_pitch: 0.1884, l_knee: 0.6929, l_ankle_pitch: 0.462, l_ankle_roll: 0.0412, r_hip_yaw: -0.0243, r_hip_roll: 0.0265, r_hip_pitch: 0.3004, r_knee: 0.7387, r_ankle_pitch: 0.3959,
    r_ankle_roll: -0.033}
- beat: 7
  pose: {head_pan: -0.003, head_tilt: -0.1945, l_shoulder_pitch: -0.0077, l_shoulder_roll: 0.1315, l_elbow: 0.3319, r_shoulder_pitch: -0.083, r_shoulder_roll: -0.1575, r_elbow: 0.3331, l_hip_yaw: -0.0191,
    l_hip_roll: -0.0497, l_hip_pitch: 0.1895, l_knee: 0.6911, l_ankle_pitch: 0.4603, l_ankle_roll: 0.042, r_hip_yaw: -0.0221, r_hip_roll: 0.0244, r_hip_pitch: 0.3037, r_knee: 0.7398, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0322}
- beat: 7.125
  pose: {head_pan: -0.0035, head_tilt: -0.2027, l_shoulder_pitch: -0.0074, l_shoulder_roll: 0.1297, l_elbow: 0.3474, r_shoulder_pitch: -0.0896, r_shoulder_roll: -0.1595, r_elbow: 0.3442, l_hip_yaw: -0.016,
    l_hip_roll: -0.0531, l_hip_pitch: 0.1893, l_knee: 0.6884, l_ankle_pitch: 0.4589, l_ankle_roll: 0.0431, r_hip_yaw: -0.0189, r_hip_roll: 0.021, r_hip_pitch: 0.307, r_knee: 0.7422, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0311}
- beat: 7.25
  pose: {head_pan: -0.0037, head_tilt: -0.2134, l_shoulder_pitch: -0.0138, l_shoulder_roll: 0.1298, l_elbow: 0.3623, r_shoulder_pitch: -0.0995, r_shoulder_roll: -0.1643, r_elbow: 0.3597, l_hip_yaw: -0.012,
    l_hip_roll: -0.0579, l_hip_pitch: 0.1884, l_knee: 0.6846, l_ankle_pitch: 0.4571, l_ankle_roll: 0.0447, r_hip_yaw: -0.0149, r_hip_roll: 0.0163, r_hip_pitch: 0.3111, r_knee: 0.7457, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0295}
- beat: 7.375
  pose: {head_pan: -0.0038, head_tilt: -0.2248, l_shoulder_pitch: -0.0231, l_shoulder_roll: 0.1316, l_elbow: 0.3703, r_shoulder_pitch: -0.1093, r_shoulder_roll: -0.1703, r_elbow: 0.3756, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0633, l_hip_pitch: 0.1879, l_knee: 0.6802, l_ankle_pitch: 0.455, l_ankle_roll: 0.0464, r_hip_yaw: -0.0106, r_hip_roll: 0.0108, r_hip_pitch: 0.316, r_knee: 0.7495, r_ankle_pitch: 0.3963,
    r_ankle_roll: -0.0277}
- beat: 7.5
  pose: {head_pan: -0.0041, head_tilt: -0.236, l_shoulder_pitch: -0.0337, l_shoulder_roll: 0.1354, l_elbow: 0.3729, r_shoulder_pitch: -0.1155, r_shoulder_roll: -0.1758, r_elbow: 0.3846, l_hip_yaw: -0.0046,
    l_hip_roll: -0.0683, l_hip_pitch: 0.1884, l_knee: 0.6759, l_ankle_pitch: 0.4527, l_ankle_roll: 0.048, r_hip_yaw: -0.0072, r_hip_roll: 0.0058, r_hip_pitch: 0.3214, r_knee: 0.7528, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0261}
- beat: 7.625
  pose: {head_pan: -0.0046, head_tilt: -0.2466, l_shoulder_pitch: -0.0445, l_shoulder_roll: 0.1411, l_elbow: 0.3738, r_shoulder_pitch: -0.1156, r_shoulder_roll: -0.1794, r_elbow: 0.3793, l_hip_yaw: -0.003,
    l_hip_roll: -0.0727, l_hip_pitch: 0.1901, l_knee: 0.6721, l_ankle_pitch: 0.45, l_ankle_roll: 0.0494, r_hip_yaw: -0.0054, r_hip_roll: 0.0013, r_hip_pitch: 0.3268, r_knee: 0.7554, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0247}
- beat: 7.75
  pose: {head_pan: -0.0048, head_tilt: -0.2565, l_shoulder_pitch: -0.0548, l_shoulder_roll: 0.148, l_elbow: 0.374, r_shoulder_pitch: -0.1117, r_shoulder_roll: -0.181, r_elbow: 0.362, l_hip_yaw: -0.0025,
    l_hip_roll: -0.0775, l_hip_pitch: 0.1921, l_knee: 0.6682, l_ankle_pitch: 0.447, l_ankle_roll: 0.0507, r_hip_yaw: -0.0047, r_hip_roll: -0.0035, r_hip_pitch: 0.3322, r_knee: 0.7581, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.0232}
- beat: 7.875
  pose: {head_pan: -0.0045, head_tilt: -0.2654, l_shoulder_pitch: -0.0656, l_shoulder_roll: 0.1546, l_elbow: 0.3727, r_shoulder_pitch: -0.1077, r_shoulder_roll: -0.182, r_elbow: 0.3426, l_hip_yaw: -0.0021,
    l_hip_roll: -0.0831, l_hip_pitch: 0.1937, l_knee: 0.6637, l_ankle_pitch: 0.4438, l_ankle_roll: 0.0524, r_hip_yaw: -0.004, r_hip_roll: -0.0092, r_hip_pitch: 0.3378, r_knee: 0.7616, r_ankle_pitch: 0.3975,
    r_ankle_roll: -0.0215}
- beat: 8
  pose: {head_pan: -0.0039, head_tilt: -0.273, l_shoulder_pitch: -0.078, l_shoulder_roll: 0.1597, l_elbow: 0.3693, r_shoulder_pitch: -0.1067, r_shoulder_roll: -0.1843, r_elbow: 0.3319, l_hip_yaw: -0.0008,
    l_hip_roll: -0.0889, l_hip_pitch: 0.1943, l_knee: 0.6593, l_ankle_pitch: 0.4411, l_ankle_roll: 0.0541, r_hip_yaw: -0.0026, r_hip_roll: -0.0151, r_hip_pitch: 0.3431, r_knee: 0.7655, r_ankle_pitch: 0.3986,
    r_ankle_roll: -0.0197}
- beat: 8.125
  pose: {head_pan: -0.0037, head_tilt: -0.2796, l_shoulder_pitch: -0.0916, l_shoulder_roll: 0.1624, l_elbow: 0.3621, r_shoulder_pitch: -0.1089, r_shoulder_roll: -0.1894, r_elbow: 0.3343, l_hip_yaw: 0.0015,
    l_hip_roll: -0.0942, l_hip_pitch: 0.1942, l_knee: 0.6553, l_ankle_pitch: 0.4391, l_ankle_roll: 0.0558, r_hip_yaw: -0.0001, r_hip_roll: -0.0205, r_hip_pitch: 0.3476, r_knee: 0.7693, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0179}
- beat: 8.25
  pose: {head_pan: -0.004, head_tilt: -0.2852, l_shoulder_pitch: -0.1045, l_shoulder_roll: 0.1641, l_elbow: 0.3506, r_shoulder_pitch: -0.1107, r_shoulder_roll: -0.1954, r_elbow: 0.3407, l_hip_yaw: 0.0043,
    l_hip_roll: -0.0989, l_hip_pitch: 0.1941, l_knee: 0.6517, l_ankle_pitch: 0.4373, l_ankle_roll: 0.0573, r_hip_yaw: 0.0028, r_hip_roll: -0.0253, r_hip_pitch: 0.3521, r_knee: 0.7727, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.0163}
- beat: 8.375
  pose: {head_pan: -0.0048, head_tilt: -0.2899, l_shoulder_pitch: -0.1152, l_shoulder_roll: 0.1659, l_elbow: 0.3384, r_shoulder_pitch: -0.1096, r_shoulder_roll: -0.2001, r_elbow: 0.3425, l_hip_yaw: 0.0069,
    l_hip_roll: -0.1034, l_hip_pitch: 0.1947, l_knee: 0.6482, l_ankle_pitch: 0.4354, l_ankle_roll: 0.0587, r_hip_yaw: 0.0055, r_hip_roll: -0.0299, r_hip_pitch: 0.3568, r_knee: 0.7757, r_ankle_pitch: 0.401,
    r_ankle_roll: -0.0148}
- beat: 8.5
  pose: {head_pan: -0.0063, head_tilt: -0.2936, l_shoulder_pitch: -0.1234, l_shoulder_roll: 0.1678, l_elbow: 0.3308, r_shoulder_pitch: -0.1061, r_shoulder_roll: -0.2032, r_elbow: 0.3383, l_hip_yaw: 0.0085,
    l_hip_roll: -0.1074, l_hip_pitch: 0.1962, l_knee: 0.645, l_ankle_pitch: 0.4332, l_ankle_roll: 0.06, r_hip_yaw: 0.0074, r_hip_roll: -0.034, r_hip_pitch: 0.3617, r_knee: 0.7782, r_ankle_pitch: 0.401,
    r_ankle_roll: -0.0134}
- beat: 8.625
  pose: {head_pan: -0.0083, head_tilt: -0.2967, l_shoulder_pitch: -0.1296, l_shoulder_roll: 0.1692, l_elbow: 0.3309, r_shoulder_pitch: -0.1029, r_shoulder_roll: -0.2059, r_elbow: 0.3324, l_hip_yaw: 0.0087,
    l_hip_roll: -0.1113, l_hip_pitch: 0.198, l_knee: 0.6421, l_ankle_pitch: 0.4308, l_ankle_roll: 0.0612, r_hip_yaw: 0.0078, r_hip_roll: -0.038, r_hip_pitch: 0.3661, r_knee: 0.7804, r_ankle_pitch: 0.401,
    r_ankle_roll: -0.0121}
- beat: 8.75
  pose: {head_pan: -0.0101, head_tilt: -0.2995, l_shoulder_pitch: -0.1332, l_shoulder_roll: 0.1695, l_elbow: 0.3341, r_shoulder_pitch: -0.1028, r_shoulder_roll: -0.2087, r_elbow: 0.3292, l_hip_yaw: 0.0075,
    l_hip_roll: -0.1153, l_hip_pitch: 0.199, l_knee: 0.6394, l_ankle_pitch: 0.4286, l_ankle_roll: 0.0626, r_hip_yaw: 0.0067, r_hip_roll: -0.0421, r_hip_pitch: 0.3693, r_knee: 0.783, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0107}
- beat: 8.875
  pose: {head_pan: -0.0115, head_tilt: -0.3021, l_shoulder_pitch: -0.1332, l_shoulder_roll: 0.1687, l_elbow: 0.3356, r_shoulder_pitch: -0.1052, r_shoulder_roll: -0.211, r_elbow: 0.3296, l_hip_yaw: 0.0057,
    l_hip_roll: -0.1194, l_hip_pitch: 0.1991, l_knee: 0.6371, l_ankle_pitch: 0.4268, l_ankle_roll: 0.0639, r_hip_yaw: 0.0049, r_hip_roll: -0.0463, r_hip_pitch: 0.3714, r_knee: 0.7859, r_ankle_pitch: 0.4034,
    r_ankle_roll: -0.0092}
- beat: 9
  pose: {head_pan: -0.0126, head_tilt: -0.3044, l_shoulder_pitch: -0.1292, l_shoulder_roll: 0.1666, l_elbow: 0.3349, r_shoulder_pitch: -0.1079, r_shoulder_roll: -0.2121, r_elbow: 0.332, l_hip_yaw: 0.0042,
    l_hip_roll: -0.1229, l_hip_pitch: 0.199, l_knee: 0.6351, l_ankle_pitch: 0.4253, l_ankle_roll: 0.0651, r_hip_yaw: 0.0034, r_hip_roll: -0.0499, r_hip_pitch: 0.3729, r_knee: 0.7885, r_ankle_pitch: 0.4048,
    r_ankle_roll: -0.0079}
- beat: 9.125
  pose: {head_pan: -0.0135, head_tilt: -0.3057, l_shoulder_pitch: -0.1225, l_shoulder_roll: 0.1631, l_elbow: 0.3346, r_shoulder_pitch: -0.1082, r_shoulder_roll: -0.2125, r_elbow: 0.3336, l_hip_yaw: 0.0037,
    l_hip_roll: -0.1254, l_hip_pitch: 0.1996, l_knee: 0.6337, l_ankle_pitch: 0.4239, l_ankle_roll: 0.066, r_hip_yaw: 0.003, r_hip_roll: -0.0524, r_hip_pitch: 0.3749, r_knee: 0.7901, r_ankle_pitch: 0.4051,
    r_ankle_roll: -0.007}
- beat: 9.25
  pose: {head_pan: -0.0146, head_tilt: -0.3056, l_shoulder_pitch: -0.1146, l_shoulder_roll: 0.1594, l_elbow: 0.3364, r_shoulder_pitch: -0.1057, r_shoulder_roll: -0.2126, r_elbow: 0.3333, l_hip_yaw: 0.0037,
    l_hip_roll: -0.1269, l_hip_pitch: 0.2014, l_knee: 0.6326, l_ankle_pitch: 0.4224, l_ankle_roll: 0.0665, r_hip_yaw: 0.003, r_hip_roll: -0.054, r_hip_pitch: 0.3775, r_knee: 0.7906, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0064}
- beat: 9.375
  pose: {head_pan: -0.0158, head_tilt: -0.3044, l_shoulder_pitch: -0.1061, l_shoulder_roll: 0.1569, l_elbow: 0.34, r_shoulder_pitch: -0.1014, r_shoulder_roll: -0.2121, r_elbow: 0.3314, l_hip_yaw: 0.0034,
    l_hip_roll: -0.1276, l_hip_pitch: 0.2038, l_knee: 0.6319, l_ankle_pitch: 0.4209, l_ankle_roll: 0.0668, r_hip_yaw: 0.0029, r_hip_roll: -0.0547, r_hip_pitch: 0.3801, r_knee: 0.7903, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0061}
- beat: 9.5
  pose: {head_pan: -0.017, head_tilt: -0.3031, l_shoulder_pitch: -0.0971, l_shoulder_roll: 0.1565, l_elbow: 0.3438, r_shoulder_pitch: -0.0962, r_shoulder_roll: -0.2109, r_elbow: 0.329, l_hip_yaw: 0.0032,
    l_hip_roll: -0.1275, l_hip_pitch: 0.2061, l_knee: 0.6317, l_ankle_pitch: 0.4197, l_ankle_roll: 0.0667, r_hip_yaw: 0.0028, r_hip_roll: -0.0546, r_hip_pitch: 0.3822, r_knee: 0.7895, r_ankle_pitch: 0.4015,
    r_ankle_roll: -0.0061}
- beat: 9.625
  pose: {head_pan: -0.0182, head_tilt: -0.3025, l_shoulder_pitch: -0.0875, l_shoulder_roll: 0.158, l_elbow: 0.347, r_shoulder_pitch: -0.0913, r_shoulder_roll: -0.2093, r_elbow: 0.3281, l_hip_yaw: 0.0037,
    l_hip_roll: -0.1272, l_hip_pitch: 0.2076, l_knee: 0.6317, l_ankle_pitch: 0.4189, l_ankle_roll: 0.0665, r_hip_yaw: 0.0033, r_hip_roll: -0.0543, r_hip_pitch: 0.3836, r_knee: 0.7888, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.0063}
- beat: 9.75
  pose: {head_pan: -0.0194, head_tilt: -0.3023, l_shoulder_pitch: -0.0787, l_shoulder_roll: 0.1604, l_elbow: 0.3518, r_shoulder_pitch: -0.0876, r_shoulder_roll: -0.2082, r_elbow: 0.33, l_hip_yaw: 0.0049,
    l_hip_roll: -0.1272, l_hip_pitch: 0.2083, l_knee: 0.6316, l_ankle_pitch: 0.4184, l_ankle_roll: 0.0665, r_hip_yaw: 0.0046, r_hip_roll: -0.0543, r_hip_pitch: 0.3847, r_knee: 0.7887, r_ankle_pitch: 0.3992,
    r_ankle_roll: -0.0064}
- beat: 9.875
  pose: {head_pan: -0.0205, head_tilt: -0.3023, l_shoulder_pitch: -0.0724, l_shoulder_roll: 0.1632, l_elbow: 0.3608, r_shoulder_pitch: -0.0841, r_shoulder_roll: -0.2079, r_elbow: 0.3344, l_hip_yaw: 0.0068,
    l_hip_roll: -0.1279, l_hip_pitch: 0.2088, l_knee: 0.631, l_ankle_pitch: 0.4178, l_ankle_roll: 0.0666, r_hip_yaw: 0.0065, r_hip_roll: -0.055, r_hip_pitch: 0.3864, r_knee: 0.7891, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0062}
- beat: 10
  pose: {head_pan: -0.0213, head_tilt: -0.3022, l_shoulder_pitch: -0.0698, l_shoulder_roll: 0.1661, l_elbow: 0.3729, r_shoulder_pitch: -0.0799, r_shoulder_roll: -0.2083, r_elbow: 0.3395, l_hip_yaw: 0.0098,
    l_hip_roll: -0.129, l_hip_pitch: 0.2093, l_knee: 0.63, l_ankle_pitch: 0.4172, l_ankle_roll: 0.0669, r_hip_yaw: 0.0096, r_hip_roll: -0.0562, r_hip_pitch: 0.3889, r_knee: 0.7899, r_ankle_pitch: 0.3974,
    r_ankle_roll: -0.0059}
- beat: 10.125
  pose: {head_pan: -0.0218, head_tilt: -0.3017, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.169, l_elbow: 0.3843, r_shoulder_pitch: -0.0751, r_shoulder_roll: -0.2082, r_elbow: 0.3439, l_hip_yaw: 0.0138,
    l_hip_roll: -0.1303, l_hip_pitch: 0.2099, l_knee: 0.6288, l_ankle_pitch: 0.4165, l_ankle_roll: 0.0672, r_hip_yaw: 0.0136, r_hip_roll: -0.0575, r_hip_pitch: 0.392, r_knee: 0.7907, r_ankle_pitch: 0.3963,
    r_ankle_roll: -0.0056}
- beat: 10.25
  pose: {head_pan: -0.0225, head_tilt: -0.3007, l_shoulder_pitch: -0.0711, l_shoulder_roll: 0.1718, l_elbow: 0.3942, r_shoulder_pitch: -0.0711, r_shoulder_roll: -0.2073, r_elbow: 0.3471, l_hip_yaw: 0.0179,
    l_hip_roll: -0.1313, l_hip_pitch: 0.2108, l_knee: 0.6277, l_ankle_pitch: 0.4158, l_ankle_roll: 0.0673, r_hip_yaw: 0.0179, r_hip_roll: -0.0586, r_hip_pitch: 0.3952, r_knee: 0.7912, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0053}
- beat: 10.375
  pose: {head_pan: -0.0235, head_tilt: -0.2996, l_shoulder_pitch: -0.0731, l_shoulder_roll: 0.1756, l_elbow: 0.4048, r_shoulder_pitch: -0.068, r_shoulder_roll: -0.2057, r_elbow: 0.3491, l_hip_yaw: 0.0221,
    l_hip_roll: -0.1318, l_hip_pitch: 0.2117, l_knee: 0.6269, l_ankle_pitch: 0.4154, l_ankle_roll: 0.0673, r_hip_yaw: 0.0221, r_hip_roll: -0.0591, r_hip_pitch: 0.3981, r_knee: 0.7913, r_ankle_pitch: 0.3934,
    r_ankle_roll: -0.0053}
- beat: 10.5
  pose: {head_pan: -0.025, head_tilt: -0.2989, l_shoulder_pitch: -0.0763, l_shoulder_roll: 0.1811, l_elbow: 0.4168, r_shoulder_pitch: -0.0654, r_shoulder_roll: -0.2033, r_elbow: 0.3489, l_hip_yaw: 0.027,
    l_hip_roll: -0.1313, l_hip_pitch: 0.2123, l_knee: 0.6266, l_ankle_pitch: 0.4156, l_ankle_roll: 0.067, r_hip_yaw: 0.0271, r_hip_roll: -0.0588, r_hip_pitch: 0.4005, r_knee: 0.7909, r_ankle_pitch: 0.3917,
    r_ankle_roll: -0.0056}
- beat: 10.625
  pose: {head_pan: -0.0267, head_tilt: -0.2984, l_shoulder_pitch: -0.0811, l_shoulder_roll: 0.188, l_elbow: 0.4269, r_shoulder_pitch: -0.064, r_shoulder_roll: -0.1991, r_elbow: 0.3459, l_hip_yaw: 0.0342,
    l_hip_roll: -0.13, l_hip_pitch: 0.212, l_knee: 0.6267, l_ankle_pitch: 0.4166, l_ankle_roll: 0.0662, r_hip_yaw: 0.0343, r_hip_roll: -0.0575, r_hip_pitch: 0.4024, r_knee: 0.7902, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0063}
- beat: 10.75
  pose: {head_pan: -0.028, head_tilt: -0.2981, l_shoulder_pitch: -0.0867, l_shoulder_roll: 0.1946, l_elbow: 0.4315, r_shoulder_pitch: -0.0644, r_shoulder_roll: -0.1937, r_elbow: 0.3413, l_hip_yaw: 0.0441,
    l_hip_roll: -0.1283, l_hip_pitch: 0.2107, l_knee: 0.6269, l_ankle_pitch: 0.4185, l_ankle_roll: 0.0653, r_hip_yaw: 0.0443, r_hip_roll: -0.0559, r_hip_pitch: 0.4042, r_knee: 0.7894, r_ankle_pitch: 0.3875,
    r_ankle_roll: -0.0071}
- beat: 10.875
  pose: {head_pan: -0.0286, head_tilt: -0.2978, l_shoulder_pitch: -0.0912, l_shoulder_roll: 0.1997, l_elbow: 0.4308, r_shoulder_pitch: -0.0665, r_shoulder_roll: -0.1895, r_elbow: 0.3364, l_hip_yaw: 0.0555,
    l_hip_roll: -0.1267, l_hip_pitch: 0.2088, l_knee: 0.6271, l_ankle_pitch: 0.4208, l_ankle_roll: 0.0644, r_hip_yaw: 0.0556, r_hip_roll: -0.0544, r_hip_pitch: 0.406, r_knee: 0.789, r_ankle_pitch: 0.3854,
    r_ankle_roll: -0.0079}
- beat: 11
  pose: {head_pan: -0.0287, head_tilt: -0.2974, l_shoulder_pitch: -0.0937, l_shoulder_roll: 0.2038, l_elbow: 0.4282, r_shoulder_pitch: -0.0696, r_shoulder_roll: -0.188, r_elbow: 0.3311, l_hip_yaw: 0.0665,
    l_hip_roll: -0.1253, l_hip_pitch: 0.2067, l_knee: 0.6272, l_ankle_pitch: 0.4231, l_ankle_roll: 0.0637, r_hip_yaw: 0.0667, r_hip_roll: -0.0533, r_hip_pitch: 0.4077, r_knee: 0.7887, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0084}
- beat: 11.125
  pose: {head_pan: -0.0289, head_tilt: -0.2967, l_shoulder_pitch: -0.0949, l_shoulder_roll: 0.2074, l_elbow: 0.427, r_shoulder_pitch: -0.0742, r_shoulder_roll: -0.1887, r_elbow: 0.3268, l_hip_yaw: 0.0759,
    l_hip_roll: -0.1241, l_hip_pitch: 0.2049, l_knee: 0.6274, l_ankle_pitch: 0.425, l_ankle_roll: 0.0631, r_hip_yaw: 0.0761, r_hip_roll: -0.0522, r_hip_pitch: 0.409, r_knee: 0.7884, r_ankle_pitch: 0.3819,
    r_ankle_roll: -0.0088}
- beat: 11.25
  pose: {head_pan: -0.0292, head_tilt: -0.2959, l_shoulder_pitch: -0.0962, l_shoulder_roll: 0.2098, l_elbow: 0.4271, r_shoulder_pitch: -0.0798, r_shoulder_roll: -0.19, r_elbow: 0.326, l_hip_yaw: 0.084,
    l_hip_roll: -0.123, l_hip_pitch: 0.2032, l_knee: 0.6276, l_ankle_pitch: 0.4268, l_ankle_roll: 0.0625, r_hip_yaw: 0.0842, r_hip_roll: -0.0513, r_hip_pitch: 0.41, r_knee: 0.7881, r_ankle_pitch: 0.3805,
    r_ankle_roll: -0.0092}
- beat: 11.375
  pose: {head_pan: -0.0296, head_tilt: -0.2954, l_shoulder_pitch: -0.0978, l_shoulder_roll: 0.2102, l_elbow: 0.4289, r_shoulder_pitch: -0.0848, r_shoulder_roll: -0.1914, r_elbow: 0.3274, l_hip_yaw: 0.0909,
    l_hip_roll: -0.1219, l_hip_pitch: 0.2014, l_knee: 0.6279, l_ankle_pitch: 0.4285, l_ankle_roll: 0.0621, r_hip_yaw: 0.091, r_hip_roll: -0.0504, r_hip_pitch: 0.4105, r_knee: 0.7879, r_ankle_pitch: 0.3795,
    r_ankle_roll: -0.0094}
- beat: 11.5
  pose: {head_pan: -0.0299, head_tilt: -0.2954, l_shoulder_pitch: -0.0985, l_shoulder_roll: 0.2088, l_elbow: 0.4337, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.1931, r_elbow: 0.3266, l_hip_yaw: 0.0964,
    l_hip_roll: -0.1212, l_hip_pitch: 0.1994, l_knee: 0.6282, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0618, r_hip_yaw: 0.0965, r_hip_roll: -0.0498, r_hip_pitch: 0.4103, r_knee: 0.7881, r_ankle_pitch: 0.3791,
    r_ankle_roll: -0.0096}
- beat: 11.625
  pose: {head_pan: -0.0301, head_tilt: -0.2958, l_shoulder_pitch: -0.0969, l_shoulder_roll: 0.2068, l_elbow: 0.4408, r_shoulder_pitch: -0.0886, r_shoulder_roll: -0.1949, r_elbow: 0.3213, l_hip_yaw: 0.1001,
    l_hip_roll: -0.1209, l_hip_pitch: 0.1975, l_knee: 0.6284, l_ankle_pitch: 0.4313, l_ankle_roll: 0.0617, r_hip_yaw: 0.1001, r_hip_roll: -0.0496, r_hip_pitch: 0.4098, r_knee: 0.7885, r_ankle_pitch: 0.3791,
    r_ankle_roll: -0.0095}
- beat: 11.75
  pose: {head_pan: -0.0304, head_tilt: -0.2961, l_shoulder_pitch: -0.0935, l_shoulder_roll: 0.2056, l_elbow: 0.4481, r_shoulder_pitch: -0.0878, r_shoulder_roll: -0.1967, r_elbow: 0.315, l_hip_yaw: 0.1028,
    l_hip_roll: -0.1208, l_hip_pitch: 0.1959, l_knee: 0.6286, l_ankle_pitch: 0.4321, l_ankle_roll: 0.0617, r_hip_yaw: 0.1027, r_hip_roll: -0.0496, r_hip_pitch: 0.4093, r_knee: 0.7891, r_ankle_pitch: 0.3792,
    r_ankle_roll: -0.0094}
- beat: 11.875
  pose: {head_pan: -0.0304, head_tilt: -0.2964, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.2054, l_elbow: 0.4557, r_shoulder_pitch: -0.0869, r_shoulder_roll: -0.1982, r_elbow: 0.3111, l_hip_yaw: 0.1053,
    l_hip_roll: -0.1208, l_hip_pitch: 0.1944, l_knee: 0.6286, l_ankle_pitch: 0.4328, l_ankle_roll: 0.0617, r_hip_yaw: 0.1052, r_hip_roll: -0.0497, r_hip_pitch: 0.4089, r_knee: 0.7896, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0093}
- beat: 12
  pose: {head_pan: -0.0302, head_tilt: -0.2967, l_shoulder_pitch: -0.0885, l_shoulder_roll: 0.2057, l_elbow: 0.4632, r_shoulder_pitch: -0.0864, r_shoulder_roll: -0.1993, r_elbow: 0.3098, l_hip_yaw: 0.108,
    l_hip_roll: -0.1209, l_hip_pitch: 0.1928, l_knee: 0.6286, l_ankle_pitch: 0.4335, l_ankle_roll: 0.0617, r_hip_yaw: 0.1079, r_hip_roll: -0.05, r_hip_pitch: 0.4086, r_knee: 0.7904, r_ankle_pitch: 0.3794,
    r_ankle_roll: -0.0092}
- beat: 12.125
  pose: {head_pan: -0.0298, head_tilt: -0.2968, l_shoulder_pitch: -0.0878, l_shoulder_roll: 0.2056, l_elbow: 0.4686, r_shoulder_pitch: -0.0865, r_shoulder_roll: -0.2002, r_elbow: 0.3101, l_hip_yaw: 0.1109,
    l_hip_roll: -0.1213, l_hip_pitch: 0.1908, l_knee: 0.6285, l_ankle_pitch: 0.4343, l_ankle_roll: 0.0618, r_hip_yaw: 0.1107, r_hip_roll: -0.0505, r_hip_pitch: 0.4082, r_knee: 0.7915, r_ankle_pitch: 0.3799,
    r_ankle_roll: -0.009}
- beat: 12.25
  pose: {head_pan: -0.0293, head_tilt: -0.2969, l_shoulder_pitch: -0.0873, l_shoulder_roll: 0.205, l_elbow: 0.4706, r_shoulder_pitch: -0.0873, r_shoulder_roll: -0.201, r_elbow: 0.3114, l_hip_yaw: 0.1135,
    l_hip_roll: -0.1219, l_hip_pitch: 0.1885, l_knee: 0.6282, l_ankle_pitch: 0.4352, l_ankle_roll: 0.062, r_hip_yaw: 0.1132, r_hip_roll: -0.0512, r_hip_pitch: 0.4076, r_knee: 0.7929, r_ankle_pitch: 0.3807,
    r_ankle_roll: -0.0088}
- beat: 12.375
  pose: {head_pan: -0.0286, head_tilt: -0.297, l_shoulder_pitch: -0.0868, l_shoulder_roll: 0.204, l_elbow: 0.4705, r_shoulder_pitch: -0.089, r_shoulder_roll: -0.2015, r_elbow: 0.3143, l_hip_yaw: 0.1154,
    l_hip_roll: -0.1224, l_hip_pitch: 0.186, l_knee: 0.6281, l_ankle_pitch: 0.4361, l_ankle_roll: 0.0621, r_hip_yaw: 0.115, r_hip_roll: -0.0517, r_hip_pitch: 0.4066, r_knee: 0.7943, r_ankle_pitch: 0.3818,
    r_ankle_roll: -0.0085}
- beat: 12.5
  pose: {head_pan: -0.0278, head_tilt: -0.297, l_shoulder_pitch: -0.0862, l_shoulder_roll: 0.2028, l_elbow: 0.4696, r_shoulder_pitch: -0.0915, r_shoulder_roll: -0.2016, r_elbow: 0.3185, l_hip_yaw: 0.1163,
    l_hip_roll: -0.1225, l_hip_pitch: 0.1836, l_knee: 0.6283, l_ankle_pitch: 0.437, l_ankle_roll: 0.0622, r_hip_yaw: 0.1157, r_hip_roll: -0.0519, r_hip_pitch: 0.4049, r_knee: 0.7955, r_ankle_pitch: 0.383,
    r_ankle_roll: -0.0085}
- beat: 12.625
  pose: {head_pan: -0.0263, head_tilt: -0.2968, l_shoulder_pitch: -0.0854, l_shoulder_roll: 0.2019, l_elbow: 0.4678, r_shoulder_pitch: -0.094, r_shoulder_roll: -0.2007, r_elbow: 0.3222, l_hip_yaw: 0.1155,
    l_hip_roll: -0.1225, l_hip_pitch: 0.1812, l_knee: 0.6286, l_ankle_pitch: 0.4379, l_ankle_roll: 0.0622, r_hip_yaw: 0.1149, r_hip_roll: -0.0518, r_hip_pitch: 0.4025, r_knee: 0.7965, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.0085}
- beat: 12.75
  pose: {head_pan: -0.0239, head_tilt: -0.2968, l_shoulder_pitch: -0.084, l_shoulder_roll: 0.2016, l_elbow: 0.4641, r_shoulder_pitch: -0.0958, r_shoulder_roll: -0.1989, r_elbow: 0.3233, l_hip_yaw: 0.1133,
    l_hip_roll: -0.1226, l_hip_pitch: 0.1789, l_knee: 0.629, l_ankle_pitch: 0.4386, l_ankle_roll: 0.0623, r_hip_yaw: 0.1125, r_hip_roll: -0.0518, r_hip_pitch: 0.3997, r_knee: 0.7977, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0086}
- beat: 12.875
  pose: {head_pan: -0.0207, head_tilt: -0.2975, l_shoulder_pitch: -0.081, l_shoulder_roll: 0.2018, l_elbow: 0.4571, r_shoulder_pitch: -0.0971, r_shoulder_roll: -0.1971, r_elbow: 0.3223, l_hip_yaw: 0.1096,
    l_hip_roll: -0.1231, l_hip_pitch: 0.1768, l_knee: 0.6293, l_ankle_pitch: 0.439, l_ankle_roll: 0.0624, r_hip_yaw: 0.1087, r_hip_roll: -0.0521, r_hip_pitch: 0.3967, r_knee: 0.7991, r_ankle_pitch: 0.3889,
    r_ankle_roll: -0.0085}
- beat: 13
  pose: {head_pan: -0.0169, head_tilt: -0.2987, l_shoulder_pitch: -0.0752, l_shoulder_roll: 0.2019, l_elbow: 0.446, r_shoulder_pitch: -0.0989, r_shoulder_roll: -0.1963, r_elbow: 0.3225, l_hip_yaw: 0.1039,
    l_hip_roll: -0.1235, l_hip_pitch: 0.1755, l_knee: 0.6297, l_ankle_pitch: 0.4389, l_ankle_roll: 0.0627, r_hip_yaw: 0.1028, r_hip_roll: -0.0524, r_hip_pitch: 0.3936, r_knee: 0.8, r_ankle_pitch: 0.3913,
    r_ankle_roll: -0.0085}
- beat: 13.125
  pose: {head_pan: -0.013, head_tilt: -0.2994, l_shoulder_pitch: -0.0683, l_shoulder_roll: 0.2004, l_elbow: 0.432, r_shoulder_pitch: -0.1025, r_shoulder_roll: -0.197, r_elbow: 0.3271, l_hip_yaw: 0.0957,
    l_hip_roll: -0.124, l_hip_pitch: 0.1756, l_knee: 0.6302, l_ankle_pitch: 0.4382, l_ankle_roll: 0.063, r_hip_yaw: 0.0945, r_hip_roll: -0.0526, r_hip_pitch: 0.3906, r_knee: 0.8003, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0084}
- beat: 13.25
  pose: {head_pan: -0.0087, head_tilt: -0.299, l_shoulder_pitch: -0.0648, l_shoulder_roll: 0.1969, l_elbow: 0.418, r_shoulder_pitch: -0.1064, r_shoulder_roll: -0.1984, r_elbow: 0.3344, l_hip_yaw: 0.0859,
    l_hip_roll: -0.125, l_hip_pitch: 0.1767, l_knee: 0.6304, l_ankle_pitch: 0.4369, l_ankle_roll: 0.0636, r_hip_yaw: 0.0847, r_hip_roll: -0.0533, r_hip_pitch: 0.3881, r_knee: 0.8004, r_ankle_pitch: 0.3956,
    r_ankle_roll: -0.0081}
- beat: 13.375
  pose: {head_pan: -0.0038, head_tilt: -0.2971, l_shoulder_pitch: -0.0661, l_shoulder_roll: 0.1915, l_elbow: 0.4041, r_shoulder_pitch: -0.1074, r_shoulder_roll: -0.2, r_elbow: 0.339, l_hip_yaw: 0.0756,
    l_hip_roll: -0.1266, l_hip_pitch: 0.1782, l_knee: 0.6302, l_ankle_pitch: 0.4352, l_ankle_roll: 0.0644, r_hip_yaw: 0.0744, r_hip_roll: -0.0546, r_hip_pitch: 0.3861, r_knee: 0.8008, r_ankle_pitch: 0.3979,
    r_ankle_roll: -0.0076}
- beat: 13.5
  pose: {head_pan: 0.0009, head_tilt: -0.2937, l_shoulder_pitch: -0.0716, l_shoulder_roll: 0.1849, l_elbow: 0.3919, r_shoulder_pitch: -0.105, r_shoulder_roll: -0.2021, r_elbow: 0.3381, l_hip_yaw: 0.0643,
    l_hip_roll: -0.1281, l_hip_pitch: 0.1802, l_knee: 0.6301, l_ankle_pitch: 0.4333, l_ankle_roll: 0.0653, r_hip_yaw: 0.0631, r_hip_roll: -0.0559, r_hip_pitch: 0.3841, r_knee: 0.8008, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.007}
- beat: 13.625
  pose: {head_pan: 0.0043, head_tilt: -0.2893, l_shoulder_pitch: -0.0825, l_shoulder_roll: 0.1784, l_elbow: 0.3864, r_shoulder_pitch: -0.1036, r_shoulder_roll: -0.2057, r_elbow: 0.3351, l_hip_yaw: 0.0508,
    l_hip_roll: -0.1289, l_hip_pitch: 0.1823, l_knee: 0.6306, l_ankle_pitch: 0.4316, l_ankle_roll: 0.0659, r_hip_yaw: 0.0496, r_hip_roll: -0.0565, r_hip_pitch: 0.3808, r_knee: 0.8002, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0065}
- beat: 13.75
  pose: {head_pan: 0.0058, head_tilt: -0.2857, l_shoulder_pitch: -0.0987, l_shoulder_roll: 0.1737, l_elbow: 0.3887, r_shoulder_pitch: -0.1074, r_shoulder_roll: -0.2105, r_elbow: 0.3341, l_hip_yaw: 0.0353,
    l_hip_roll: -0.1289, l_hip_pitch: 0.1836, l_knee: 0.6319, l_ankle_pitch: 0.4306, l_ankle_roll: 0.0664, r_hip_yaw: 0.034, r_hip_roll: -0.0563, r_hip_pitch: 0.3754, r_knee: 0.7992, r_ankle_pitch: 0.4063,
    r_ankle_roll: -0.0063}
- beat: 13.875
  pose: {head_pan: 0.0061, head_tilt: -0.2836, l_shoulder_pitch: -0.1168, l_shoulder_roll: 0.1719, l_elbow: 0.3945, r_shoulder_pitch: -0.113, r_shoulder_roll: -0.2139, r_elbow: 0.33, l_hip_yaw: 0.0189,
    l_hip_roll: -0.1285, l_hip_pitch: 0.184, l_knee: 0.6336, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0666, r_hip_yaw: 0.0175, r_hip_roll: -0.0556, r_hip_pitch: 0.3684, r_knee: 0.7982, r_ankle_pitch: 0.4105,
    r_ankle_roll: -0.0063}
- beat: 14
  pose: {head_pan: 0.0056, head_tilt: -0.2823, l_shoulder_pitch: -0.1333, l_shoulder_roll: 0.1731, l_elbow: 0.4011, r_shoulder_pitch: -0.1131, r_shoulder_roll: -0.2135, r_elbow: 0.3135, l_hip_yaw: 0.0028,
    l_hip_roll: -0.1276, l_hip_pitch: 0.1846, l_knee: 0.6356, l_ankle_pitch: 0.4297, l_ankle_roll: 0.0665, r_hip_yaw: 0.0012, r_hip_roll: -0.0547, r_hip_pitch: 0.3615, r_knee: 0.7969, r_ankle_pitch: 0.4143,
    r_ankle_roll: -0.0064}
- beat: 14.125
  pose: {head_pan: 0.0055, head_tilt: -0.2817, l_shoulder_pitch: -0.1464, l_shoulder_roll: 0.1762, l_elbow: 0.4098, r_shoulder_pitch: -0.1053, r_shoulder_roll: -0.21, r_elbow: 0.2833, l_hip_yaw: -0.0129,
    l_hip_roll: -0.1268, l_hip_pitch: 0.1863, l_knee: 0.6373, l_ankle_pitch: 0.4287, l_ankle_roll: 0.0663, r_hip_yaw: -0.0146, r_hip_roll: -0.0539, r_hip_pitch: 0.3558, r_knee: 0.7952, r_ankle_pitch: 0.4172,
    r_ankle_roll: -0.0066}
- beat: 14.25
  pose: {head_pan: 0.0065, head_tilt: -0.2821, l_shoulder_pitch: -0.1557, l_shoulder_roll: 0.1793, l_elbow: 0.419, r_shoulder_pitch: -0.097, r_shoulder_roll: -0.2073, r_elbow: 0.2559, l_hip_yaw: -0.0283,
    l_hip_roll: -0.1259, l_hip_pitch: 0.189, l_knee: 0.639, l_ankle_pitch: 0.4272, l_ankle_roll: 0.0661, r_hip_yaw: -0.03, r_hip_roll: -0.0532, r_hip_pitch: 0.3511, r_knee: 0.7932, r_ankle_pitch: 0.4195,
    r_ankle_roll: -0.0067}
- beat: 14.375
  pose: {head_pan: 0.0085, head_tilt: -0.2834, l_shoulder_pitch: -0.1608, l_shoulder_roll: 0.1811, l_elbow: 0.4226, r_shoulder_pitch: -0.0928, r_shoulder_roll: -0.207, r_elbow: 0.2414, l_hip_yaw: -0.0427,
    l_hip_roll: -0.1246, l_hip_pitch: 0.1921, l_knee: 0.6408, l_ankle_pitch: 0.4258, l_ankle_roll: 0.0657, r_hip_yaw: -0.0444, r_hip_roll: -0.052, r_hip_pitch: 0.3469, r_knee: 0.7907, r_ankle_pitch: 0.421,
    r_ankle_roll: -0.0069}
- beat: 14.5
  pose: {head_pan: 0.0108, head_tilt: -0.2841, l_shoulder_pitch: -0.1617, l_shoulder_roll: 0.1819, l_elbow: 0.4168, r_shoulder_pitch: -0.0903, r_shoulder_roll: -0.2069, r_elbow: 0.2364, l_hip_yaw: -0.055,
    l_hip_roll: -0.1225, l_hip_pitch: 0.1953, l_knee: 0.6429, l_ankle_pitch: 0.4247, l_ankle_roll: 0.0651, r_hip_yaw: -0.0567, r_hip_roll: -0.05, r_hip_pitch: 0.3432, r_knee: 0.7877, r_ankle_pitch: 0.4217,
    r_ankle_roll: -0.0074}
- beat: 14.625
  pose: {head_pan: 0.0127, head_tilt: -0.2833, l_shoulder_pitch: -0.16, l_shoulder_roll: 0.1827, l_elbow: 0.4056, r_shoulder_pitch: -0.0861, r_shoulder_roll: -0.2056, r_elbow: 0.2355, l_hip_yaw: -0.0642,
    l_hip_roll: -0.1199, l_hip_pitch: 0.198, l_knee: 0.6451, l_ankle_pitch: 0.4242, l_ankle_roll: 0.0643, r_hip_yaw: -0.0658, r_hip_roll: -0.0476, r_hip_pitch: 0.3401, r_knee: 0.7846, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0081}
- beat: 14.75
  pose: {head_pan: 0.0144, head_tilt: -0.2819, l_shoulder_pitch: -0.1582, l_shoulder_roll: 0.1828, l_elbow: 0.3964, r_shoulder_pitch: -0.084, r_shoulder_roll: -0.2049, r_elbow: 0.2422, l_hip_yaw: -0.0707,
    l_hip_roll: -0.1175, l_hip_pitch: 0.1995, l_knee: 0.6471, l_ankle_pitch: 0.4242, l_ankle_roll: 0.0635, r_hip_yaw: -0.0724, r_hip_roll: -0.0452, r_hip_pitch: 0.337, r_knee: 0.7821, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0087}
- beat: 14.875
  pose: {head_pan: 0.0162, head_tilt: -0.2808, l_shoulder_pitch: -0.1565, l_shoulder_roll: 0.1807, l_elbow: 0.389, r_shoulder_pitch: -0.0871, r_shoulder_roll: -0.2066, r_elbow: 0.259, l_hip_yaw: -0.0751,
    l_hip_roll: -0.1155, l_hip_pitch: 0.1998, l_knee: 0.649, l_ankle_pitch: 0.4248, l_ankle_roll: 0.063, r_hip_yaw: -0.0769, r_hip_roll: -0.0433, r_hip_pitch: 0.3338, r_knee: 0.7803, r_ankle_pitch: 0.4222,
    r_ankle_roll: -0.0092}
- beat: 15
  pose: {head_pan: 0.0184, head_tilt: -0.2799, l_shoulder_pitch: -0.1546, l_shoulder_roll: 0.1764, l_elbow: 0.381, r_shoulder_pitch: -0.0925, r_shoulder_roll: -0.2097, r_elbow: 0.2795, l_hip_yaw: -0.0782,
    l_hip_roll: -0.1139, l_hip_pitch: 0.1994, l_knee: 0.6507, l_ankle_pitch: 0.4257, l_ankle_roll: 0.0627, r_hip_yaw: -0.08, r_hip_roll: -0.0418, r_hip_pitch: 0.3308, r_knee: 0.7789, r_ankle_pitch: 0.4226,
    r_ankle_roll: -0.0095}
- beat: 15.125
  pose: {head_pan: 0.02, head_tilt: -0.2785, l_shoulder_pitch: -0.1518, l_shoulder_roll: 0.1727, l_elbow: 0.3731, r_shoulder_pitch: -0.0956, r_shoulder_roll: -0.2118, r_elbow: 0.2938, l_hip_yaw: -0.0814,
    l_hip_roll: -0.1122, l_hip_pitch: 0.1995, l_knee: 0.6524, l_ankle_pitch: 0.4263, l_ankle_roll: 0.0623, r_hip_yaw: -0.0833, r_hip_roll: -0.0402, r_hip_pitch: 0.3282, r_knee: 0.7774, r_ankle_pitch: 0.4228,
    r_ankle_roll: -0.0098}
- beat: 15.25
  pose: {head_pan: 0.0202, head_tilt: -0.277, l_shoulder_pitch: -0.1465, l_shoulder_roll: 0.1722, l_elbow: 0.367, r_shoulder_pitch: -0.0982, r_shoulder_roll: -0.2118, r_elbow: 0.3006, l_hip_yaw: -0.0869,
    l_hip_roll: -0.1099, l_hip_pitch: 0.2007, l_knee: 0.6545, l_ankle_pitch: 0.4266, l_ankle_roll: 0.0616, r_hip_yaw: -0.0889, r_hip_roll: -0.0379, r_hip_pitch: 0.3252, r_knee: 0.775, r_ankle_pitch: 0.4228,
    r_ankle_roll: -0.0104}
- beat: 15.375
  pose: {head_pan: 0.0192, head_tilt: -0.2765, l_shoulder_pitch: -0.1386, l_shoulder_roll: 0.1741, l_elbow: 0.3631, r_shoulder_pitch: -0.1035, r_shoulder_roll: -0.2099, r_elbow: 0.3038, l_hip_yaw: -0.0947,
    l_hip_roll: -0.1069, l_hip_pitch: 0.2023, l_knee: 0.6572, l_ankle_pitch: 0.4269, l_ankle_roll: 0.0605, r_hip_yaw: -0.0967, r_hip_roll: -0.0352, r_hip_pitch: 0.3212, r_knee: 0.7721, r_ankle_pitch: 0.423,
    r_ankle_roll: -0.0112}
- beat: 15.5
  pose: {head_pan: 0.0181, head_tilt: -0.2776, l_shoulder_pitch: -0.1317, l_shoulder_roll: 0.176, l_elbow: 0.3633, r_shoulder_pitch: -0.1099, r_shoulder_roll: -0.2063, r_elbow: 0.3052, l_hip_yaw: -0.1026,
    l_hip_roll: -0.1041, l_hip_pitch: 0.2031, l_knee: 0.66, l_ankle_pitch: 0.4275, l_ankle_roll: 0.0595, r_hip_yaw: -0.1047, r_hip_roll: -0.0325, r_hip_pitch: 0.3166, r_knee: 0.7694, r_ankle_pitch: 0.4237,
    r_ankle_roll: -0.012}
- beat: 15.625
  pose: {head_pan: 0.018, head_tilt: -0.2802, l_shoulder_pitch: -0.1304, l_shoulder_roll: 0.1761, l_elbow: 0.3696, r_shoulder_pitch: -0.1123, r_shoulder_roll: -0.2011, r_elbow: 0.302, l_hip_yaw: -0.1086,
    l_hip_roll: -0.1019, l_hip_pitch: 0.203, l_knee: 0.6624, l_ankle_pitch: 0.4284, l_ankle_roll: 0.0587, r_hip_yaw: -0.1108, r_hip_roll: -0.0305, r_hip_pitch: 0.3122, r_knee: 0.7676, r_ankle_pitch: 0.4246,
    r_ankle_roll: -0.0126}
- beat: 15.75
  pose: {head_pan: 0.0183, head_tilt: -0.283, l_shoulder_pitch: -0.1324, l_shoulder_roll: 0.1753, l_elbow: 0.3778, r_shoulder_pitch: -0.1084, r_shoulder_roll: -0.1947, r_elbow: 0.2913, l_hip_yaw: -0.113,
    l_hip_roll: -0.0997, l_hip_pitch: 0.2031, l_knee: 0.6645, l_ankle_pitch: 0.4293, l_ankle_roll: 0.0579, r_hip_yaw: -0.1152, r_hip_roll: -0.0284, r_hip_pitch: 0.3088, r_knee: 0.7658, r_ankle_pitch: 0.425,
    r_ankle_roll: -0.0133}
- beat: 15.875
  pose: {head_pan: 0.0184, head_tilt: -0.2849, l_shoulder_pitch: -0.1325, l_shoulder_roll: 0.1749, l_elbow: 0.382, r_shoulder_pitch: -0.1009, r_shoulder_roll: -0.1877, r_elbow: 0.2748, l_hip_yaw: -0.116,
    l_hip_roll: -0.0969, l_hip_pitch: 0.2039, l_knee: 0.6666, l_ankle_pitch: 0.43, l_ankle_roll: 0.0569, r_hip_yaw: -0.1183, r_hip_roll: -0.0257, r_hip_pitch: 0.3064, r_knee: 0.7635, r_ankle_pitch: 0.4246,
    r_ankle_roll: -0.0143}
- beat: 16
  pose: {head_pan: 0.0187, head_tilt: -0.2859, l_shoulder_pitch: -0.1302, l_shoulder_roll: 0.1752, l_elbow: 0.3807, r_shoulder_pitch: -0.0943, r_shoulder_roll: -0.1814, r_elbow: 0.2599, l_hip_yaw: -0.1167,
    l_hip_roll: -0.0938, l_hip_pitch: 0.2049, l_knee: 0.6685, l_ankle_pitch: 0.4308, l_ankle_roll: 0.0558, r_hip_yaw: -0.1191, r_hip_roll: -0.0226, r_hip_pitch: 0.305, r_knee: 0.7612, r_ankle_pitch: 0.4234,
    r_ankle_roll: -0.0154}
