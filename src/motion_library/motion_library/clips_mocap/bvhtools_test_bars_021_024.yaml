# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_021_024
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 21-24, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0448, head_tilt: -0.1986, l_shoulder_pitch: 0.9408, l_shoulder_roll: 0.5989, l_elbow: 1.0629, r_shoulder_pitch: 1.5891, r_shoulder_roll: -0.3071, r_elbow: 2.0107, l_hip_yaw: 0.065,
    l_hip_roll: -0.0471, l_hip_pitch: 0.364, l_knee: 0.6877, l_ankle_pitch: 0.3542, l_ankle_roll: 0.0421, r_hip_yaw: 0.0679, r_hip_roll: 0.0486, r_hip_pitch: 0.3951, r_knee: 0.6893, r_ankle_pitch: 0.3246,
    r_ankle_roll: -0.0536}
- beat: 0.125
  pose: {head_pan: -0.0437, head_tilt: -0.1971, l_shoulder_pitch: 0.9386, l_shoulder_roll: 0.5984, l_elbow: 1.0558, r_shoulder_pitch: 1.5814, r_shoulder_roll: -0.305, r_elbow: 2.0146, l_hip_yaw: 0.0463,
    l_hip_roll: -0.0429, l_hip_pitch: 0.3611, l_knee: 0.6915, l_ankle_pitch: 0.3556, l_ankle_roll: 0.0404, r_hip_yaw: 0.0488, r_hip_roll: 0.0532, r_hip_pitch: 0.3837, r_knee: 0.6894, r_ankle_pitch: 0.3309,
    r_ankle_roll: -0.0557}
- beat: 0.25
  pose: {head_pan: -0.043, head_tilt: -0.1968, l_shoulder_pitch: 0.9342, l_shoulder_roll: 0.5952, l_elbow: 1.0523, r_shoulder_pitch: 1.5732, r_shoulder_roll: -0.304, r_elbow: 2.0181, l_hip_yaw: 0.0291,
    l_hip_roll: -0.041, l_hip_pitch: 0.3596, l_knee: 0.6934, l_ankle_pitch: 0.3554, l_ankle_roll: 0.0396, r_hip_yaw: 0.0312, r_hip_roll: 0.0554, r_hip_pitch: 0.3753, r_knee: 0.6902, r_ankle_pitch: 0.3365,
    r_ankle_roll: -0.0568}
- beat: 0.375
  pose: {head_pan: -0.0428, head_tilt: -0.1971, l_shoulder_pitch: 0.9272, l_shoulder_roll: 0.5905, l_elbow: 1.0525, r_shoulder_pitch: 1.5666, r_shoulder_roll: -0.305, r_elbow: 2.0217, l_hip_yaw: 0.0144,
    l_hip_roll: -0.0421, l_hip_pitch: 0.3597, l_knee: 0.6926, l_ankle_pitch: 0.3532, l_ankle_roll: 0.0398, r_hip_yaw: 0.0163, r_hip_roll: 0.0545, r_hip_pitch: 0.3715, r_knee: 0.692, r_ankle_pitch: 0.3408,
    r_ankle_roll: -0.0567}
- beat: 0.5
  pose: {head_pan: -0.043, head_tilt: -0.1972, l_shoulder_pitch: 0.9211, l_shoulder_roll: 0.5885, l_elbow: 1.054, r_shoulder_pitch: 1.5639, r_shoulder_roll: -0.3066, r_elbow: 2.025, l_hip_yaw: 0.0031, l_hip_roll: -0.045,
    l_hip_pitch: 0.3625, l_knee: 0.6895, l_ankle_pitch: 0.3489, l_ankle_roll: 0.0407, r_hip_yaw: 0.0052, r_hip_roll: 0.0516, r_hip_pitch: 0.3728, r_knee: 0.6939, r_ankle_pitch: 0.343, r_ankle_roll: -0.0559}
- beat: 0.625
  pose: {head_pan: -0.0436, head_tilt: -0.1972, l_shoulder_pitch: 0.9206, l_shoulder_roll: 0.5905, l_elbow: 1.0535, r_shoulder_pitch: 1.5643, r_shoulder_roll: -0.3075, r_elbow: 2.0266, l_hip_yaw: -0.0049,
    l_hip_roll: -0.0474, l_hip_pitch: 0.3677, l_knee: 0.6862, l_ankle_pitch: 0.3441, l_ankle_roll: 0.0414, r_hip_yaw: -0.0024, r_hip_roll: 0.0492, r_hip_pitch: 0.3772, r_knee: 0.6946, r_ankle_pitch: 0.3429,
    r_ankle_roll: -0.0552}
- beat: 0.75
  pose: {head_pan: -0.0444, head_tilt: -0.1979, l_shoulder_pitch: 0.925, l_shoulder_roll: 0.5932, l_elbow: 1.0513, r_shoulder_pitch: 1.5649, r_shoulder_roll: -0.308, r_elbow: 2.0257, l_hip_yaw: -0.0108,
    l_hip_roll: -0.0476, l_hip_pitch: 0.3732, l_knee: 0.6845, l_ankle_pitch: 0.3404, l_ankle_roll: 0.0413, r_hip_yaw: -0.008, r_hip_roll: 0.0489, r_hip_pitch: 0.3811, r_knee: 0.6937, r_ankle_pitch: 0.3417,
    r_ankle_roll: -0.0553}
- beat: 0.875
  pose: {head_pan: -0.045, head_tilt: -0.1991, l_shoulder_pitch: 0.9285, l_shoulder_roll: 0.5934, l_elbow: 1.0512, r_shoulder_pitch: 1.5647, r_shoulder_roll: -0.3088, r_elbow: 2.0237, l_hip_yaw: -0.0162,
    l_hip_roll: -0.0471, l_hip_pitch: 0.3769, l_knee: 0.6838, l_ankle_pitch: 0.338, l_ankle_roll: 0.0411, r_hip_yaw: -0.0132, r_hip_roll: 0.0494, r_hip_pitch: 0.3828, r_knee: 0.6928, r_ankle_pitch: 0.3411,
    r_ankle_roll: -0.0555}
- beat: 1
  pose: {head_pan: -0.045, head_tilt: -0.1998, l_shoulder_pitch: 0.9276, l_shoulder_roll: 0.5912, l_elbow: 1.0551, r_shoulder_pitch: 1.5642, r_shoulder_roll: -0.3096, r_elbow: 2.0218, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0474, l_hip_pitch: 0.3785, l_knee: 0.6831, l_ankle_pitch: 0.3364, l_ankle_roll: 0.0411, r_hip_yaw: -0.0185, r_hip_roll: 0.049, r_hip_pitch: 0.383, r_knee: 0.6931, r_ankle_pitch: 0.3419,
    r_ankle_roll: -0.0554}
- beat: 1.125
  pose: {head_pan: -0.0448, head_tilt: -0.1998, l_shoulder_pitch: 0.9244, l_shoulder_roll: 0.5888, l_elbow: 1.0599, r_shoulder_pitch: 1.5627, r_shoulder_roll: -0.3094, r_elbow: 2.0199, l_hip_yaw: -0.0263,
    l_hip_roll: -0.0486, l_hip_pitch: 0.3791, l_knee: 0.6819, l_ankle_pitch: 0.3349, l_ankle_roll: 0.0415, r_hip_yaw: -0.0232, r_hip_roll: 0.0478, r_hip_pitch: 0.383, r_knee: 0.6941, r_ankle_pitch: 0.3431,
    r_ankle_roll: -0.055}
- beat: 1.25
  pose: {head_pan: -0.0448, head_tilt: -0.1994, l_shoulder_pitch: 0.9221, l_shoulder_roll: 0.5869, l_elbow: 1.0619, r_shoulder_pitch: 1.5585, r_shoulder_roll: -0.3074, r_elbow: 2.0165, l_hip_yaw: -0.0294,
    l_hip_roll: -0.05, l_hip_pitch: 0.3795, l_knee: 0.6807, l_ankle_pitch: 0.3335, l_ankle_roll: 0.0419, r_hip_yaw: -0.0263, r_hip_roll: 0.0464, r_hip_pitch: 0.3835, r_knee: 0.6952, r_ankle_pitch: 0.344,
    r_ankle_roll: -0.0545}
- beat: 1.375
  pose: {head_pan: -0.0449, head_tilt: -0.1992, l_shoulder_pitch: 0.9215, l_shoulder_roll: 0.5846, l_elbow: 1.0607, r_shoulder_pitch: 1.5527, r_shoulder_roll: -0.3048, r_elbow: 2.0115, l_hip_yaw: -0.0314,
    l_hip_roll: -0.0509, l_hip_pitch: 0.3798, l_knee: 0.6798, l_ankle_pitch: 0.3325, l_ankle_roll: 0.0422, r_hip_yaw: -0.0283, r_hip_roll: 0.0454, r_hip_pitch: 0.3839, r_knee: 0.696, r_ankle_pitch: 0.3445,
    r_ankle_roll: -0.0542}
- beat: 1.5
  pose: {head_pan: -0.0449, head_tilt: -0.1991, l_shoulder_pitch: 0.9214, l_shoulder_roll: 0.5804, l_elbow: 1.0579, r_shoulder_pitch: 1.5477, r_shoulder_roll: -0.3031, r_elbow: 2.0052, l_hip_yaw: -0.0327,
    l_hip_roll: -0.0513, l_hip_pitch: 0.3801, l_knee: 0.6795, l_ankle_pitch: 0.3319, l_ankle_roll: 0.0424, r_hip_yaw: -0.0296, r_hip_roll: 0.045, r_hip_pitch: 0.384, r_knee: 0.6963, r_ankle_pitch: 0.3448,
    r_ankle_roll: -0.054}
- beat: 1.625
  pose: {head_pan: -0.0449, head_tilt: -0.1987, l_shoulder_pitch: 0.9203, l_shoulder_roll: 0.5752, l_elbow: 1.0554, r_shoulder_pitch: 1.5454, r_shoulder_roll: -0.3029, r_elbow: 1.9991, l_hip_yaw: -0.0336,
    l_hip_roll: -0.051, l_hip_pitch: 0.3807, l_knee: 0.6796, l_ankle_pitch: 0.3317, l_ankle_roll: 0.0423, r_hip_yaw: -0.0305, r_hip_roll: 0.0453, r_hip_pitch: 0.3841, r_knee: 0.696, r_ankle_pitch: 0.3446,
    r_ankle_roll: -0.0541}
- beat: 1.75
  pose: {head_pan: -0.0452, head_tilt: -0.1975, l_shoulder_pitch: 0.9162, l_shoulder_roll: 0.5702, l_elbow: 1.0542, r_shoulder_pitch: 1.5449, r_shoulder_roll: -0.3041, r_elbow: 1.9937, l_hip_yaw: -0.0338,
    l_hip_roll: -0.0498, l_hip_pitch: 0.382, l_knee: 0.6803, l_ankle_pitch: 0.3316, l_ankle_roll: 0.042, r_hip_yaw: -0.0306, r_hip_roll: 0.0466, r_hip_pitch: 0.3845, r_knee: 0.6948, r_ankle_pitch: 0.3436,
    r_ankle_roll: -0.0544}
- beat: 1.875
  pose: {head_pan: -0.0457, head_tilt: -0.1956, l_shoulder_pitch: 0.9083, l_shoulder_roll: 0.5668, l_elbow: 1.0542, r_shoulder_pitch: 1.5436, r_shoulder_roll: -0.3053, r_elbow: 1.9886, l_hip_yaw: -0.0329,
    l_hip_roll: -0.0482, l_hip_pitch: 0.3841, l_knee: 0.6811, l_ankle_pitch: 0.3315, l_ankle_roll: 0.0415, r_hip_yaw: -0.0296, r_hip_roll: 0.0482, r_hip_pitch: 0.3856, r_knee: 0.6931, r_ankle_pitch: 0.342,
    r_ankle_roll: -0.0549}
- beat: 2
  pose: {head_pan: -0.0463, head_tilt: -0.1937, l_shoulder_pitch: 0.8973, l_shoulder_roll: 0.5656, l_elbow: 1.0528, r_shoulder_pitch: 1.5409, r_shoulder_roll: -0.3056, r_elbow: 1.9838, l_hip_yaw: -0.031,
    l_hip_roll: -0.0464, l_hip_pitch: 0.3866, l_knee: 0.6818, l_ankle_pitch: 0.3313, l_ankle_roll: 0.041, r_hip_yaw: -0.0275, r_hip_roll: 0.0499, r_hip_pitch: 0.3875, r_knee: 0.6911, r_ankle_pitch: 0.3397,
    r_ankle_roll: -0.0554}
- beat: 2.125
  pose: {head_pan: -0.0469, head_tilt: -0.1926, l_shoulder_pitch: 0.8876, l_shoulder_roll: 0.5657, l_elbow: 1.0476, r_shoulder_pitch: 1.5395, r_shoulder_roll: -0.3051, r_elbow: 1.9797, l_hip_yaw: -0.0286,
    l_hip_roll: -0.0446, l_hip_pitch: 0.3893, l_knee: 0.6826, l_ankle_pitch: 0.3312, l_ankle_roll: 0.0404, r_hip_yaw: -0.025, r_hip_roll: 0.0518, r_hip_pitch: 0.3896, r_knee: 0.6889, r_ankle_pitch: 0.3373,
    r_ankle_roll: -0.056}
- beat: 2.25
  pose: {head_pan: -0.0474, head_tilt: -0.1929, l_shoulder_pitch: 0.8832, l_shoulder_roll: 0.5666, l_elbow: 1.0407, r_shoulder_pitch: 1.5426, r_shoulder_roll: -0.304, r_elbow: 1.9776, l_hip_yaw: -0.0262,
    l_hip_roll: -0.0425, l_hip_pitch: 0.392, l_knee: 0.6835, l_ankle_pitch: 0.3311, l_ankle_roll: 0.0397, r_hip_yaw: -0.0224, r_hip_roll: 0.0538, r_hip_pitch: 0.3916, r_knee: 0.6866, r_ankle_pitch: 0.3348,
    r_ankle_roll: -0.0567}
- beat: 2.375
  pose: {head_pan: -0.0478, head_tilt: -0.1937, l_shoulder_pitch: 0.8837, l_shoulder_roll: 0.5681, l_elbow: 1.0369, r_shoulder_pitch: 1.5497, r_shoulder_roll: -0.3024, r_elbow: 1.9778, l_hip_yaw: -0.0241,
    l_hip_roll: -0.0405, l_hip_pitch: 0.3947, l_knee: 0.6844, l_ankle_pitch: 0.3311, l_ankle_roll: 0.039, r_hip_yaw: -0.0201, r_hip_roll: 0.0558, r_hip_pitch: 0.3934, r_knee: 0.6845, r_ankle_pitch: 0.3325,
    r_ankle_roll: -0.0574}
- beat: 2.5
  pose: {head_pan: -0.0479, head_tilt: -0.1943, l_shoulder_pitch: 0.8878, l_shoulder_roll: 0.57, l_elbow: 1.0383, r_shoulder_pitch: 1.5576, r_shoulder_roll: -0.3008, r_elbow: 1.9799, l_hip_yaw: -0.0228,
    l_hip_roll: -0.039, l_hip_pitch: 0.397, l_knee: 0.6849, l_ankle_pitch: 0.3308, l_ankle_roll: 0.0384, r_hip_yaw: -0.0187, r_hip_roll: 0.0573, r_hip_pitch: 0.3951, r_knee: 0.6828, r_ankle_pitch: 0.3307,
    r_ankle_roll: -0.058}
- beat: 2.625
  pose: {head_pan: -0.0476, head_tilt: -0.1945, l_shoulder_pitch: 0.8939, l_shoulder_roll: 0.572, l_elbow: 1.0427, r_shoulder_pitch: 1.5634, r_shoulder_roll: -0.2999, r_elbow: 1.9825, l_hip_yaw: -0.0228,
    l_hip_roll: -0.0383, l_hip_pitch: 0.3989, l_knee: 0.6849, l_ankle_pitch: 0.3302, l_ankle_roll: 0.0382, r_hip_yaw: -0.0185, r_hip_roll: 0.058, r_hip_pitch: 0.3965, r_knee: 0.6818, r_ankle_pitch: 0.3296,
    r_ankle_roll: -0.0583}
- beat: 2.75
  pose: {head_pan: -0.0472, head_tilt: -0.1942, l_shoulder_pitch: 0.9007, l_shoulder_roll: 0.5733, l_elbow: 1.047, r_shoulder_pitch: 1.5661, r_shoulder_roll: -0.3, r_elbow: 1.9846, l_hip_yaw: -0.0239, l_hip_roll: -0.0384,
    l_hip_pitch: 0.4002, l_knee: 0.6844, l_ankle_pitch: 0.3293, l_ankle_roll: 0.0382, r_hip_yaw: -0.0195, r_hip_roll: 0.0579, r_hip_pitch: 0.3976, r_knee: 0.6816, r_ankle_pitch: 0.3292, r_ankle_roll: -0.0582}
- beat: 2.875
  pose: {head_pan: -0.0467, head_tilt: -0.1941, l_shoulder_pitch: 0.9062, l_shoulder_roll: 0.5741, l_elbow: 1.0499, r_shoulder_pitch: 1.5666, r_shoulder_roll: -0.3008, r_elbow: 1.9856, l_hip_yaw: -0.0256,
    l_hip_roll: -0.039, l_hip_pitch: 0.4007, l_knee: 0.6837, l_ankle_pitch: 0.3285, l_ankle_roll: 0.0383, r_hip_yaw: -0.0212, r_hip_roll: 0.0573, r_hip_pitch: 0.3981, r_knee: 0.6821, r_ankle_pitch: 0.3295,
    r_ankle_roll: -0.0581}
- beat: 3
  pose: {head_pan: -0.0462, head_tilt: -0.1944, l_shoulder_pitch: 0.9092, l_shoulder_roll: 0.5749, l_elbow: 1.0513, r_shoulder_pitch: 1.5664, r_shoulder_roll: -0.3016, r_elbow: 1.9855, l_hip_yaw: -0.0275,
    l_hip_roll: -0.0398, l_hip_pitch: 0.4007, l_knee: 0.683, l_ankle_pitch: 0.3278, l_ankle_roll: 0.0386, r_hip_yaw: -0.0231, r_hip_roll: 0.0565, r_hip_pitch: 0.3981, r_knee: 0.6828, r_ankle_pitch: 0.3302,
    r_ankle_roll: -0.0578}
- beat: 3.125
  pose: {head_pan: -0.0461, head_tilt: -0.1951, l_shoulder_pitch: 0.9092, l_shoulder_roll: 0.5755, l_elbow: 1.0516, r_shoulder_pitch: 1.5658, r_shoulder_roll: -0.3026, r_elbow: 1.9848, l_hip_yaw: -0.0295,
    l_hip_roll: -0.0405, l_hip_pitch: 0.4002, l_knee: 0.6824, l_ankle_pitch: 0.3274, l_ankle_roll: 0.0388, r_hip_yaw: -0.0252, r_hip_roll: 0.0558, r_hip_pitch: 0.3976, r_knee: 0.6836, r_ankle_pitch: 0.3311,
    r_ankle_roll: -0.0576}
- beat: 3.25
  pose: {head_pan: -0.0462, head_tilt: -0.1958, l_shoulder_pitch: 0.9072, l_shoulder_roll: 0.5755, l_elbow: 1.0517, r_shoulder_pitch: 1.5645, r_shoulder_roll: -0.3039, r_elbow: 1.984, l_hip_yaw: -0.0315,
    l_hip_roll: -0.0411, l_hip_pitch: 0.3998, l_knee: 0.682, l_ankle_pitch: 0.327, l_ankle_roll: 0.039, r_hip_yaw: -0.0272, r_hip_roll: 0.0552, r_hip_pitch: 0.3971, r_knee: 0.6843, r_ankle_pitch: 0.332,
    r_ankle_roll: -0.0574}
- beat: 3.375
  pose: {head_pan: -0.0466, head_tilt: -0.196, l_shoulder_pitch: 0.9036, l_shoulder_roll: 0.5746, l_elbow: 1.0514, r_shoulder_pitch: 1.562, r_shoulder_roll: -0.3049, r_elbow: 1.983, l_hip_yaw: -0.0332,
    l_hip_roll: -0.0414, l_hip_pitch: 0.3998, l_knee: 0.6817, l_ankle_pitch: 0.3266, l_ankle_roll: 0.0391, r_hip_yaw: -0.0289, r_hip_roll: 0.0548, r_hip_pitch: 0.3968, r_knee: 0.6847, r_ankle_pitch: 0.3326,
    r_ankle_roll: -0.0573}
- beat: 3.5
  pose: {head_pan: -0.047, head_tilt: -0.196, l_shoulder_pitch: 0.8983, l_shoulder_roll: 0.572, l_elbow: 1.0505, r_shoulder_pitch: 1.5573, r_shoulder_roll: -0.3051, r_elbow: 1.9814, l_hip_yaw: -0.0345,
    l_hip_roll: -0.0414, l_hip_pitch: 0.4001, l_knee: 0.6816, l_ankle_pitch: 0.3263, l_ankle_roll: 0.0391, r_hip_yaw: -0.0301, r_hip_roll: 0.0548, r_hip_pitch: 0.3967, r_knee: 0.6847, r_ankle_pitch: 0.3328,
    r_ankle_roll: -0.0572}
- beat: 3.625
  pose: {head_pan: -0.0476, head_tilt: -0.1955, l_shoulder_pitch: 0.8897, l_shoulder_roll: 0.5654, l_elbow: 1.0496, r_shoulder_pitch: 1.5466, r_shoulder_roll: -0.3043, r_elbow: 1.9784, l_hip_yaw: -0.0346,
    l_hip_roll: -0.041, l_hip_pitch: 0.4009, l_knee: 0.6818, l_ankle_pitch: 0.326, l_ankle_roll: 0.039, r_hip_yaw: -0.0303, r_hip_roll: 0.0552, r_hip_pitch: 0.3971, r_knee: 0.6842, r_ankle_pitch: 0.3323,
    r_ankle_roll: -0.0573}
- beat: 3.75
  pose: {head_pan: -0.0486, head_tilt: -0.1942, l_shoulder_pitch: 0.8769, l_shoulder_roll: 0.5529, l_elbow: 1.0496, r_shoulder_pitch: 1.5279, r_shoulder_roll: -0.3039, r_elbow: 1.9747, l_hip_yaw: -0.0339,
    l_hip_roll: -0.0401, l_hip_pitch: 0.4023, l_knee: 0.6824, l_ankle_pitch: 0.3259, l_ankle_roll: 0.0389, r_hip_yaw: -0.0295, r_hip_roll: 0.0561, r_hip_pitch: 0.3979, r_knee: 0.6831, r_ankle_pitch: 0.331,
    r_ankle_roll: -0.0574}
- beat: 3.875
  pose: {head_pan: -0.0501, head_tilt: -0.1912, l_shoulder_pitch: 0.8576, l_shoulder_roll: 0.5316, l_elbow: 1.0505, r_shoulder_pitch: 1.4952, r_shoulder_roll: -0.3062, r_elbow: 1.9712, l_hip_yaw: -0.0325,
    l_hip_roll: -0.0386, l_hip_pitch: 0.4045, l_knee: 0.6834, l_ankle_pitch: 0.3258, l_ankle_roll: 0.0388, r_hip_yaw: -0.028, r_hip_roll: 0.0576, r_hip_pitch: 0.3992, r_knee: 0.6813, r_ankle_pitch: 0.329,
    r_ankle_roll: -0.0575}
- beat: 4
  pose: {head_pan: -0.0519, head_tilt: -0.1867, l_shoulder_pitch: 0.8319, l_shoulder_roll: 0.5033, l_elbow: 1.0504, r_shoulder_pitch: 1.4487, r_shoulder_roll: -0.3118, r_elbow: 1.967, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0369, l_hip_pitch: 0.4073, l_knee: 0.6846, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0388, r_hip_yaw: -0.026, r_hip_roll: 0.0593, r_hip_pitch: 0.4009, r_knee: 0.6789, r_ankle_pitch: 0.3265,
    r_ankle_roll: -0.0575}
- beat: 4.125
  pose: {head_pan: -0.0542, head_tilt: -0.1813, l_shoulder_pitch: 0.7968, l_shoulder_roll: 0.4695, l_elbow: 1.0475, r_shoulder_pitch: 1.3858, r_shoulder_roll: -0.3202, r_elbow: 1.9591, l_hip_yaw: -0.0276,
    l_hip_roll: -0.0352, l_hip_pitch: 0.4106, l_knee: 0.6859, l_ankle_pitch: 0.3256, l_ankle_roll: 0.039, r_hip_yaw: -0.0228, r_hip_roll: 0.061, r_hip_pitch: 0.4032, r_knee: 0.6762, r_ankle_pitch: 0.3233,
    r_ankle_roll: -0.0574}
- beat: 4.25
  pose: {head_pan: -0.0568, head_tilt: -0.1769, l_shoulder_pitch: 0.7518, l_shoulder_roll: 0.4332, l_elbow: 1.0426, r_shoulder_pitch: 1.3075, r_shoulder_roll: -0.3287, r_elbow: 1.9429, l_hip_yaw: -0.0224,
    l_hip_roll: -0.0337, l_hip_pitch: 0.4138, l_knee: 0.6871, l_ankle_pitch: 0.3259, l_ankle_roll: 0.0393, r_hip_yaw: -0.0174, r_hip_roll: 0.0626, r_hip_pitch: 0.4062, r_knee: 0.6733, r_ankle_pitch: 0.3197,
    r_ankle_roll: -0.057}
- beat: 4.375
  pose: {head_pan: -0.0597, head_tilt: -0.1748, l_shoulder_pitch: 0.6942, l_shoulder_roll: 0.3989, l_elbow: 1.0377, r_shoulder_pitch: 1.2139, r_shoulder_roll: -0.3329, r_elbow: 1.9113, l_hip_yaw: -0.0133,
    l_hip_roll: -0.0322, l_hip_pitch: 0.4169, l_knee: 0.6886, l_ankle_pitch: 0.3269, l_ankle_roll: 0.0397, r_hip_yaw: -0.0079, r_hip_roll: 0.064, r_hip_pitch: 0.4102, r_knee: 0.6699, r_ankle_pitch: 0.3151,
    r_ankle_roll: -0.0567}
- beat: 4.5
  pose: {head_pan: -0.0629, head_tilt: -0.175, l_shoulder_pitch: 0.6251, l_shoulder_roll: 0.3697, l_elbow: 1.0336, r_shoulder_pitch: 1.1177, r_shoulder_roll: -0.3319, r_elbow: 1.8711, l_hip_yaw: 0.0011,
    l_hip_roll: -0.0307, l_hip_pitch: 0.4202, l_knee: 0.6902, l_ankle_pitch: 0.3289, l_ankle_roll: 0.0401, r_hip_yaw: 0.0068, r_hip_roll: 0.0654, r_hip_pitch: 0.4156, r_knee: 0.6657, r_ankle_pitch: 0.3091,
    r_ankle_roll: -0.0563}
- beat: 4.625
  pose: {head_pan: -0.0658, head_tilt: -0.1769, l_shoulder_pitch: 0.5488, l_shoulder_roll: 0.3442, l_elbow: 1.0257, r_shoulder_pitch: 1.0342, r_shoulder_roll: -0.333, r_elbow: 1.8376, l_hip_yaw: 0.0196,
    l_hip_roll: -0.0295, l_hip_pitch: 0.4234, l_knee: 0.6918, l_ankle_pitch: 0.3319, l_ankle_roll: 0.0405, r_hip_yaw: 0.0257, r_hip_roll: 0.0665, r_hip_pitch: 0.4222, r_knee: 0.6609, r_ankle_pitch: 0.3023,
    r_ankle_roll: -0.0557}
- beat: 4.75
  pose: {head_pan: -0.068, head_tilt: -0.1786, l_shoulder_pitch: 0.4752, l_shoulder_roll: 0.318, l_elbow: 1.007, r_shoulder_pitch: 0.9629, r_shoulder_roll: -0.3454, r_elbow: 1.816, l_hip_yaw: 0.0387, l_hip_roll: -0.0286,
    l_hip_pitch: 0.4268, l_knee: 0.6934, l_ankle_pitch: 0.3351, l_ankle_roll: 0.0411, r_hip_yaw: 0.0453, r_hip_roll: 0.0671, r_hip_pitch: 0.4291, r_knee: 0.656, r_ankle_pitch: 0.2955, r_ankle_roll: -0.0548}
- beat: 4.875
  pose: {head_pan: -0.07, head_tilt: -0.1785, l_shoulder_pitch: 0.4127, l_shoulder_roll: 0.2877, l_elbow: 0.9749, r_shoulder_pitch: 0.8971, r_shoulder_roll: -0.3704, r_elbow: 1.8023, l_hip_yaw: 0.056, l_hip_roll: -0.0278,
    l_hip_pitch: 0.431, l_knee: 0.6948, l_ankle_pitch: 0.3379, l_ankle_roll: 0.0419, r_hip_yaw: 0.0631, r_hip_roll: 0.0675, r_hip_pitch: 0.4362, r_knee: 0.6508, r_ankle_pitch: 0.2888, r_ankle_roll: -0.0537}
- beat: 5
  pose: {head_pan: -0.0719, head_tilt: -0.1769, l_shoulder_pitch: 0.3637, l_shoulder_roll: 0.2538, l_elbow: 0.9327, r_shoulder_pitch: 0.8389, r_shoulder_roll: -0.4012, r_elbow: 1.7914, l_hip_yaw: 0.0723,
    l_hip_roll: -0.0271, l_hip_pitch: 0.4362, l_knee: 0.6963, l_ankle_pitch: 0.3403, l_ankle_roll: 0.0427, r_hip_yaw: 0.0799, r_hip_roll: 0.0677, r_hip_pitch: 0.4437, r_knee: 0.6452, r_ankle_pitch: 0.282,
    r_ankle_roll: -0.0524}
- beat: 5.125
  pose: {head_pan: -0.0732, head_tilt: -0.1754, l_shoulder_pitch: 0.3273, l_shoulder_roll: 0.221, l_elbow: 0.8858, r_shoulder_pitch: 0.7941, r_shoulder_roll: -0.4303, r_elbow: 1.7818, l_hip_yaw: 0.0886,
    l_hip_roll: -0.027, l_hip_pitch: 0.4419, l_knee: 0.6974, l_ankle_pitch: 0.3423, l_ankle_roll: 0.0437, r_hip_yaw: 0.0968, r_hip_roll: 0.0673, r_hip_pitch: 0.4518, r_knee: 0.6397, r_ankle_pitch: 0.2749,
    r_ankle_roll: -0.0509}
- beat: 5.25
  pose: {head_pan: -0.073, head_tilt: -0.1751, l_shoulder_pitch: 0.3041, l_shoulder_roll: 0.1952, l_elbow: 0.8393, r_shoulder_pitch: 0.7678, r_shoulder_roll: -0.4545, r_elbow: 1.7768, l_hip_yaw: 0.1047,
    l_hip_roll: -0.0277, l_hip_pitch: 0.4482, l_knee: 0.698, l_ankle_pitch: 0.3434, l_ankle_roll: 0.0447, r_hip_yaw: 0.1134, r_hip_roll: 0.066, r_hip_pitch: 0.4608, r_knee: 0.6345, r_ankle_pitch: 0.2674,
    r_ankle_roll: -0.0494}
- beat: 5.375
  pose: {head_pan: -0.0715, head_tilt: -0.1754, l_shoulder_pitch: 0.2911, l_shoulder_roll: 0.1781, l_elbow: 0.8013, r_shoulder_pitch: 0.7579, r_shoulder_roll: -0.4748, r_elbow: 1.7783, l_hip_yaw: 0.119,
    l_hip_roll: -0.0289, l_hip_pitch: 0.4551, l_knee: 0.698, l_ankle_pitch: 0.3435, l_ankle_roll: 0.0456, r_hip_yaw: 0.1284, r_hip_roll: 0.064, r_hip_pitch: 0.4705, r_knee: 0.6297, r_ankle_pitch: 0.26,
    r_ankle_roll: -0.0478}
- beat: 5.5
  pose: {head_pan: -0.0691, head_tilt: -0.1752, l_shoulder_pitch: 0.2886, l_shoulder_roll: 0.1692, l_elbow: 0.7796, r_shoulder_pitch: 0.762, r_shoulder_roll: -0.4919, r_elbow: 1.7853, l_hip_yaw: 0.1287,
    l_hip_roll: -0.0304, l_hip_pitch: 0.4631, l_knee: 0.6972, l_ankle_pitch: 0.3418, l_ankle_roll: 0.0464, r_hip_yaw: 0.1387, r_hip_roll: 0.062, r_hip_pitch: 0.4801, r_knee: 0.6253, r_ankle_pitch: 0.2531,
    r_ankle_roll: -0.0465}
- beat: 5.625
  pose: {head_pan: -0.0669, head_tilt: -0.1741, l_shoulder_pitch: 0.295, l_shoulder_roll: 0.1641, l_elbow: 0.7709, r_shoulder_pitch: 0.7716, r_shoulder_roll: -0.5071, r_elbow: 1.7933, l_hip_yaw: 0.1327,
    l_hip_roll: -0.0312, l_hip_pitch: 0.472, l_knee: 0.6964, l_ankle_pitch: 0.3388, l_ankle_roll: 0.047, r_hip_yaw: 0.1433, r_hip_roll: 0.0609, r_hip_pitch: 0.4888, r_knee: 0.6213, r_ankle_pitch: 0.2471,
    r_ankle_roll: -0.0458}
- beat: 5.75
  pose: {head_pan: -0.0652, head_tilt: -0.172, l_shoulder_pitch: 0.3108, l_shoulder_roll: 0.1604, l_elbow: 0.7687, r_shoulder_pitch: 0.7805, r_shoulder_roll: -0.5196, r_elbow: 1.8, l_hip_yaw: 0.1306, l_hip_roll: -0.0303,
    l_hip_pitch: 0.4806, l_knee: 0.6963, l_ankle_pitch: 0.3355, l_ankle_roll: 0.0469, r_hip_yaw: 0.1417, r_hip_roll: 0.0618, r_hip_pitch: 0.4947, r_knee: 0.6176, r_ankle_pitch: 0.2428, r_ankle_roll: -0.0459}
- beat: 5.875
  pose: {head_pan: -0.0637, head_tilt: -0.1701, l_shoulder_pitch: 0.3303, l_shoulder_roll: 0.1565, l_elbow: 0.7645, r_shoulder_pitch: 0.7841, r_shoulder_roll: -0.5288, r_elbow: 1.8041, l_hip_yaw: 0.1255,
    l_hip_roll: -0.0274, l_hip_pitch: 0.4873, l_knee: 0.6977, l_ankle_pitch: 0.3332, l_ankle_roll: 0.0461, r_hip_yaw: 0.1369, r_hip_roll: 0.0649, r_hip_pitch: 0.4972, r_knee: 0.6143, r_ankle_pitch: 0.2402,
    r_ankle_roll: -0.0469}
- beat: 6
  pose: {head_pan: -0.0622, head_tilt: -0.1694, l_shoulder_pitch: 0.3458, l_shoulder_roll: 0.1524, l_elbow: 0.7603, r_shoulder_pitch: 0.7792, r_shoulder_roll: -0.5316, r_elbow: 1.804, l_hip_yaw: 0.1192,
    l_hip_roll: -0.0214, l_hip_pitch: 0.491, l_knee: 0.702, l_ankle_pitch: 0.3337, l_ankle_roll: 0.0443, r_hip_yaw: 0.1306, r_hip_roll: 0.0712, r_hip_pitch: 0.4947, r_knee: 0.611, r_ankle_pitch: 0.2394,
    r_ankle_roll: -0.049}
- beat: 6.125
  pose: {head_pan: -0.0607, head_tilt: -0.1693, l_shoulder_pitch: 0.3527, l_shoulder_roll: 0.1493, l_elbow: 0.761, r_shoulder_pitch: 0.7701, r_shoulder_roll: -0.5291, r_elbow: 1.8012, l_hip_yaw: 0.1131,
    l_hip_roll: -0.0128, l_hip_pitch: 0.4929, l_knee: 0.7086, l_ankle_pitch: 0.3365, l_ankle_roll: 0.0415, r_hip_yaw: 0.1244, r_hip_roll: 0.08, r_hip_pitch: 0.4889, r_knee: 0.6072, r_ankle_pitch: 0.2394,
    r_ankle_roll: -0.052}
- beat: 6.25
  pose: {head_pan: -0.0592, head_tilt: -0.1689, l_shoulder_pitch: 0.3524, l_shoulder_roll: 0.1498, l_elbow: 0.7655, r_shoulder_pitch: 0.7621, r_shoulder_roll: -0.5229, r_elbow: 1.7976, l_hip_yaw: 0.1071,
    l_hip_roll: -0.0023, l_hip_pitch: 0.4948, l_knee: 0.7168, l_ankle_pitch: 0.3404, l_ankle_roll: 0.0379, r_hip_yaw: 0.1182, r_hip_roll: 0.0906, r_hip_pitch: 0.4819, r_knee: 0.6027, r_ankle_pitch: 0.2396,
    r_ankle_roll: -0.0557}
- beat: 6.375
  pose: {head_pan: -0.0578, head_tilt: -0.1684, l_shoulder_pitch: 0.3508, l_shoulder_roll: 0.1532, l_elbow: 0.7675, r_shoulder_pitch: 0.7577, r_shoulder_roll: -0.5174, r_elbow: 1.7952, l_hip_yaw: 0.0999,
    l_hip_roll: 0.0082, l_hip_pitch: 0.4974, l_knee: 0.7249, l_ankle_pitch: 0.3438, l_ankle_roll: 0.0342, r_hip_yaw: 0.1108, r_hip_roll: 0.1013, r_hip_pitch: 0.4754, r_knee: 0.5981, r_ankle_pitch: 0.2397,
    r_ankle_roll: -0.0595}
- beat: 6.5
  pose: {head_pan: -0.0565, head_tilt: -0.1679, l_shoulder_pitch: 0.3487, l_shoulder_roll: 0.1576, l_elbow: 0.7676, r_shoulder_pitch: 0.7599, r_shoulder_roll: -0.5174, r_elbow: 1.7971, l_hip_yaw: 0.0906,
    l_hip_roll: 0.0166, l_hip_pitch: 0.4995, l_knee: 0.7309, l_ankle_pitch: 0.3458, l_ankle_roll: 0.0313, r_hip_yaw: 0.1014, r_hip_roll: 0.1099, r_hip_pitch: 0.4694, r_knee: 0.5952, r_ankle_pitch: 0.2409,
    r_ankle_roll: -0.0627}
- beat: 6.625
  pose: {head_pan: -0.0552, head_tilt: -0.1673, l_shoulder_pitch: 0.3461, l_shoulder_roll: 0.1626, l_elbow: 0.7714, r_shoulder_pitch: 0.7684, r_shoulder_roll: -0.5224, r_elbow: 1.8032, l_hip_yaw: 0.0796,
    l_hip_roll: 0.0222, l_hip_pitch: 0.5007, l_knee: 0.7343, l_ankle_pitch: 0.3463, l_ankle_roll: 0.0292, r_hip_yaw: 0.0902, r_hip_roll: 0.1158, r_hip_pitch: 0.4643, r_knee: 0.594, r_ankle_pitch: 0.2432,
    r_ankle_roll: -0.065}
- beat: 6.75
  pose: {head_pan: -0.0542, head_tilt: -0.1667, l_shoulder_pitch: 0.3456, l_shoulder_roll: 0.1688, l_elbow: 0.7811, r_shoulder_pitch: 0.7782, r_shoulder_roll: -0.5279, r_elbow: 1.8081, l_hip_yaw: 0.0671,
    l_hip_roll: 0.0263, l_hip_pitch: 0.5024, l_knee: 0.7358, l_ankle_pitch: 0.3451, l_ankle_roll: 0.0277, r_hip_yaw: 0.0777, r_hip_roll: 0.1201, r_hip_pitch: 0.4605, r_knee: 0.5937, r_ankle_pitch: 0.2456,
    r_ankle_roll: -0.0667}
- beat: 6.875
  pose: {head_pan: -0.0537, head_tilt: -0.1666, l_shoulder_pitch: 0.3481, l_shoulder_roll: 0.1749, l_elbow: 0.7942, r_shoulder_pitch: 0.7839, r_shoulder_roll: -0.5316, r_elbow: 1.809, l_hip_yaw: 0.0531,
    l_hip_roll: 0.0296, l_hip_pitch: 0.5053, l_knee: 0.7363, l_ankle_pitch: 0.3426, l_ankle_roll: 0.0264, r_hip_yaw: 0.0637, r_hip_roll: 0.1237, r_hip_pitch: 0.458, r_knee: 0.5934, r_ankle_pitch: 0.2478,
    r_ankle_roll: -0.0683}
- beat: 7
  pose: {head_pan: -0.0534, head_tilt: -0.1668, l_shoulder_pitch: 0.3522, l_shoulder_roll: 0.1799, l_elbow: 0.806, r_shoulder_pitch: 0.7861, r_shoulder_roll: -0.534, r_elbow: 1.8079, l_hip_yaw: 0.0383,
    l_hip_roll: 0.0324, l_hip_pitch: 0.5087, l_knee: 0.736, l_ankle_pitch: 0.3392, l_ankle_roll: 0.0253, r_hip_yaw: 0.0489, r_hip_roll: 0.1267, r_hip_pitch: 0.4562, r_knee: 0.5934, r_ankle_pitch: 0.25,
    r_ankle_roll: -0.0696}
- beat: 7.125
  pose: {head_pan: -0.0532, head_tilt: -0.1666, l_shoulder_pitch: 0.357, l_shoulder_roll: 0.1837, l_elbow: 0.8128, r_shoulder_pitch: 0.7866, r_shoulder_roll: -0.5355, r_elbow: 1.8068, l_hip_yaw: 0.0228,
    l_hip_roll: 0.0345, l_hip_pitch: 0.5118, l_knee: 0.7349, l_ankle_pitch: 0.3354, l_ankle_roll: 0.0244, r_hip_yaw: 0.0336, r_hip_roll: 0.1289, r_hip_pitch: 0.4546, r_knee: 0.5939, r_ankle_pitch: 0.2525,
    r_ankle_roll: -0.0706}
- beat: 7.25
  pose: {head_pan: -0.053, head_tilt: -0.1657, l_shoulder_pitch: 0.3622, l_shoulder_roll: 0.1859, l_elbow: 0.8159, r_shoulder_pitch: 0.7866, r_shoulder_roll: -0.5367, r_elbow: 1.8072, l_hip_yaw: 0.0068,
    l_hip_roll: 0.0355, l_hip_pitch: 0.5141, l_knee: 0.7327, l_ankle_pitch: 0.3311, l_ankle_roll: 0.0238, r_hip_yaw: 0.0176, r_hip_roll: 0.13, r_hip_pitch: 0.453, r_knee: 0.5953, r_ankle_pitch: 0.2557,
    r_ankle_roll: -0.0713}
- beat: 7.375
  pose: {head_pan: -0.0523, head_tilt: -0.1646, l_shoulder_pitch: 0.3662, l_shoulder_roll: 0.1849, l_elbow: 0.8221, r_shoulder_pitch: 0.7864, r_shoulder_roll: -0.5393, r_elbow: 1.8104, l_hip_yaw: -0.01,
    l_hip_roll: 0.0345, l_hip_pitch: 0.5152, l_knee: 0.7287, l_ankle_pitch: 0.326, l_ankle_roll: 0.0239, r_hip_yaw: 0.0008, r_hip_roll: 0.129, r_hip_pitch: 0.4516, r_knee: 0.5982, r_ankle_pitch: 0.2599,
    r_ankle_roll: -0.0712}
- beat: 7.5
  pose: {head_pan: -0.0513, head_tilt: -0.1634, l_shoulder_pitch: 0.3683, l_shoulder_roll: 0.1808, l_elbow: 0.8358, r_shoulder_pitch: 0.7849, r_shoulder_roll: -0.5431, r_elbow: 1.8151, l_hip_yaw: -0.027,
    l_hip_roll: 0.0315, l_hip_pitch: 0.5152, l_knee: 0.7229, l_ankle_pitch: 0.3201, l_ankle_roll: 0.0248, r_hip_yaw: -0.0162, r_hip_roll: 0.1259, r_hip_pitch: 0.4509, r_knee: 0.6025, r_ankle_pitch: 0.2648,
    r_ankle_roll: -0.0703}
- beat: 7.625
  pose: {head_pan: -0.0506, head_tilt: -0.1626, l_shoulder_pitch: 0.3697, l_shoulder_roll: 0.1741, l_elbow: 0.8524, r_shoulder_pitch: 0.7795, r_shoulder_roll: -0.5456, r_elbow: 1.8175, l_hip_yaw: -0.0429,
    l_hip_roll: 0.0269, l_hip_pitch: 0.5148, l_knee: 0.7159, l_ankle_pitch: 0.3137, l_ankle_roll: 0.0262, r_hip_yaw: -0.0321, r_hip_roll: 0.1213, r_hip_pitch: 0.4511, r_knee: 0.6075, r_ankle_pitch: 0.2698,
    r_ankle_roll: -0.0688}
- beat: 7.75
  pose: {head_pan: -0.0507, head_tilt: -0.1628, l_shoulder_pitch: 0.3721, l_shoulder_roll: 0.166, l_elbow: 0.8632, r_shoulder_pitch: 0.7709, r_shoulder_roll: -0.5457, r_elbow: 1.8154, l_hip_yaw: -0.0568,
    l_hip_roll: 0.0219, l_hip_pitch: 0.5141, l_knee: 0.7089, l_ankle_pitch: 0.3076, l_ankle_roll: 0.0279, r_hip_yaw: -0.0461, r_hip_roll: 0.1162, r_hip_pitch: 0.4518, r_knee: 0.6126, r_ankle_pitch: 0.2744,
    r_ankle_roll: -0.0671}
- beat: 7.875
  pose: {head_pan: -0.0512, head_tilt: -0.1634, l_shoulder_pitch: 0.3747, l_shoulder_roll: 0.1568, l_elbow: 0.8655, r_shoulder_pitch: 0.7635, r_shoulder_roll: -0.5458, r_elbow: 1.811, l_hip_yaw: -0.0677,
    l_hip_roll: 0.0162, l_hip_pitch: 0.5137, l_knee: 0.7017, l_ankle_pitch: 0.3017, l_ankle_roll: 0.0297, r_hip_yaw: -0.0569, r_hip_roll: 0.1104, r_hip_pitch: 0.4538, r_knee: 0.6176, r_ankle_pitch: 0.2782,
    r_ankle_roll: -0.0651}
- beat: 8
  pose: {head_pan: -0.0516, head_tilt: -0.1632, l_shoulder_pitch: 0.3744, l_shoulder_roll: 0.1479, l_elbow: 0.8666, r_shoulder_pitch: 0.7608, r_shoulder_roll: -0.5481, r_elbow: 1.8092, l_hip_yaw: -0.0752,
    l_hip_roll: 0.0103, l_hip_pitch: 0.5144, l_knee: 0.6944, l_ankle_pitch: 0.2958, l_ankle_roll: 0.0318, r_hip_yaw: -0.0642, r_hip_roll: 0.1044, r_hip_pitch: 0.458, r_knee: 0.622, r_ankle_pitch: 0.2805,
    r_ankle_roll: -0.0629}
- beat: 8.125
  pose: {head_pan: -0.0523, head_tilt: -0.162, l_shoulder_pitch: 0.3693, l_shoulder_roll: 0.1428, l_elbow: 0.8704, r_shoulder_pitch: 0.7638, r_shoulder_roll: -0.5522, r_elbow: 1.8139, l_hip_yaw: -0.0777,
    l_hip_roll: 0.0058, l_hip_pitch: 0.5161, l_knee: 0.6888, l_ankle_pitch: 0.2915, l_ankle_roll: 0.0334, r_hip_yaw: -0.0664, r_hip_roll: 0.0999, r_hip_pitch: 0.463, r_knee: 0.6244, r_ankle_pitch: 0.2807,
    r_ankle_roll: -0.0613}
- beat: 8.25
  pose: {head_pan: -0.0535, head_tilt: -0.1611, l_shoulder_pitch: 0.3646, l_shoulder_roll: 0.1419, l_elbow: 0.8717, r_shoulder_pitch: 0.7694, r_shoulder_roll: -0.5558, r_elbow: 1.8214, l_hip_yaw: -0.0769,
    l_hip_roll: 0.0038, l_hip_pitch: 0.5179, l_knee: 0.6862, l_ankle_pitch: 0.2894, l_ankle_roll: 0.0342, r_hip_yaw: -0.0654, r_hip_roll: 0.0979, r_hip_pitch: 0.4667, r_knee: 0.6249, r_ankle_pitch: 0.2799,
    r_ankle_roll: -0.0606}
- beat: 8.375
  pose: {head_pan: -0.0551, head_tilt: -0.1614, l_shoulder_pitch: 0.364, l_shoulder_roll: 0.1432, l_elbow: 0.8654, r_shoulder_pitch: 0.7749, r_shoulder_roll: -0.5575, r_elbow: 1.8259, l_hip_yaw: -0.0734,
    l_hip_roll: 0.0039, l_hip_pitch: 0.5181, l_knee: 0.6869, l_ankle_pitch: 0.2902, l_ankle_roll: 0.0342, r_hip_yaw: -0.0618, r_hip_roll: 0.0981, r_hip_pitch: 0.4674, r_knee: 0.6241, r_ankle_pitch: 0.2787,
    r_ankle_roll: -0.0607}
- beat: 8.5
  pose: {head_pan: -0.0565, head_tilt: -0.1624, l_shoulder_pitch: 0.3624, l_shoulder_roll: 0.1447, l_elbow: 0.8578, r_shoulder_pitch: 0.7781, r_shoulder_roll: -0.5576, r_elbow: 1.8267, l_hip_yaw: -0.0678,
    l_hip_roll: 0.005, l_hip_pitch: 0.5157, l_knee: 0.6898, l_ankle_pitch: 0.2936, l_ankle_roll: 0.0339, r_hip_yaw: -0.0564, r_hip_roll: 0.0993, r_hip_pitch: 0.465, r_knee: 0.623, r_ankle_pitch: 0.2782,
    r_ankle_roll: -0.0611}
- beat: 8.625
  pose: {head_pan: -0.0576, head_tilt: -0.1633, l_shoulder_pitch: 0.3541, l_shoulder_roll: 0.1472, l_elbow: 0.8558, r_shoulder_pitch: 0.7779, r_shoulder_roll: -0.5567, r_elbow: 1.8265, l_hip_yaw: -0.06,
    l_hip_roll: 0.0067, l_hip_pitch: 0.5101, l_knee: 0.6946, l_ankle_pitch: 0.2997, l_ankle_roll: 0.0335, r_hip_yaw: -0.0491, r_hip_roll: 0.1012, r_hip_pitch: 0.4591, r_knee: 0.6221, r_ankle_pitch: 0.2788,
    r_ankle_roll: -0.0617}
- beat: 8.75
  pose: {head_pan: -0.0582, head_tilt: -0.1638, l_shoulder_pitch: 0.3402, l_shoulder_roll: 0.1502, l_elbow: 0.8583, r_shoulder_pitch: 0.7743, r_shoulder_roll: -0.5563, r_elbow: 1.8273, l_hip_yaw: -0.0515,
    l_hip_roll: 0.0079, l_hip_pitch: 0.5018, l_knee: 0.7001, l_ankle_pitch: 0.3074, l_ankle_roll: 0.0332, r_hip_yaw: -0.0411, r_hip_roll: 0.1026, r_hip_pitch: 0.451, r_knee: 0.622, r_ankle_pitch: 0.2807,
    r_ankle_roll: -0.0621}
- beat: 8.875
  pose: {head_pan: -0.0581, head_tilt: -0.164, l_shoulder_pitch: 0.3271, l_shoulder_roll: 0.1517, l_elbow: 0.8597, r_shoulder_pitch: 0.7673, r_shoulder_roll: -0.5582, r_elbow: 1.8294, l_hip_yaw: -0.0441,
    l_hip_roll: 0.0075, l_hip_pitch: 0.4926, l_knee: 0.7039, l_ankle_pitch: 0.3141, l_ankle_roll: 0.0335, r_hip_yaw: -0.0343, r_hip_roll: 0.1024, r_hip_pitch: 0.4432, r_knee: 0.6234, r_ankle_pitch: 0.2836,
    r_ankle_roll: -0.062}
- beat: 9
  pose: {head_pan: -0.0576, head_tilt: -0.1637, l_shoulder_pitch: 0.3216, l_shoulder_roll: 0.1512, l_elbow: 0.8553, r_shoulder_pitch: 0.7584, r_shoulder_roll: -0.5615, r_elbow: 1.8315, l_hip_yaw: -0.0394,
    l_hip_roll: 0.0055, l_hip_pitch: 0.4858, l_knee: 0.7048, l_ankle_pitch: 0.3178, l_ankle_roll: 0.0343, r_hip_yaw: -0.0299, r_hip_roll: 0.1005, r_hip_pitch: 0.4387, r_knee: 0.6255, r_ankle_pitch: 0.2861,
    r_ankle_roll: -0.0613}
- beat: 9.125
  pose: {head_pan: -0.0567, head_tilt: -0.1635, l_shoulder_pitch: 0.3239, l_shoulder_roll: 0.15, l_elbow: 0.8461, r_shoulder_pitch: 0.751, r_shoulder_roll: -0.5633, r_elbow: 1.831, l_hip_yaw: -0.0372, l_hip_roll: 0.0021,
    l_hip_pitch: 0.4826, l_knee: 0.7029, l_ankle_pitch: 0.3179, l_ankle_roll: 0.0355, r_hip_yaw: -0.0278, r_hip_roll: 0.0973, r_hip_pitch: 0.4386, r_knee: 0.6279, r_ankle_pitch: 0.2874, r_ankle_roll: -0.0601}
- beat: 9.25
  pose: {head_pan: -0.0555, head_tilt: -0.1635, l_shoulder_pitch: 0.3285, l_shoulder_roll: 0.1488, l_elbow: 0.8374, r_shoulder_pitch: 0.7483, r_shoulder_roll: -0.5636, r_elbow: 1.8297, l_hip_yaw: -0.0364,
    l_hip_roll: -0.0031, l_hip_pitch: 0.4814, l_knee: 0.6985, l_ankle_pitch: 0.3155, l_ankle_roll: 0.0373, r_hip_yaw: -0.027, r_hip_roll: 0.0922, r_hip_pitch: 0.4417, r_knee: 0.6311, r_ankle_pitch: 0.2883,
    r_ankle_roll: -0.0584}
- beat: 9.375
  pose: {head_pan: -0.0545, head_tilt: -0.1629, l_shoulder_pitch: 0.3313, l_shoulder_roll: 0.1481, l_elbow: 0.8335, r_shoulder_pitch: 0.7502, r_shoulder_roll: -0.564, r_elbow: 1.8328, l_hip_yaw: -0.0361,
    l_hip_roll: -0.0093, l_hip_pitch: 0.4806, l_knee: 0.6928, l_ankle_pitch: 0.3121, l_ankle_roll: 0.0394, r_hip_yaw: -0.0265, r_hip_roll: 0.086, r_hip_pitch: 0.4459, r_knee: 0.6348, r_ankle_pitch: 0.2892,
    r_ankle_roll: -0.0564}
- beat: 9.5
  pose: {head_pan: -0.0542, head_tilt: -0.1623, l_shoulder_pitch: 0.3327, l_shoulder_roll: 0.1492, l_elbow: 0.8331, r_shoulder_pitch: 0.7524, r_shoulder_roll: -0.5626, r_elbow: 1.8386, l_hip_yaw: -0.0363,
    l_hip_roll: -0.014, l_hip_pitch: 0.4801, l_knee: 0.6883, l_ankle_pitch: 0.3093, l_ankle_roll: 0.0409, r_hip_yaw: -0.0266, r_hip_roll: 0.0813, r_hip_pitch: 0.4492, r_knee: 0.6378, r_ankle_pitch: 0.2901,
    r_ankle_roll: -0.0549}
- beat: 9.625
  pose: {head_pan: -0.0544, head_tilt: -0.1624, l_shoulder_pitch: 0.335, l_shoulder_roll: 0.1518, l_elbow: 0.8311, r_shoulder_pitch: 0.7512, r_shoulder_roll: -0.5575, r_elbow: 1.8408, l_hip_yaw: -0.0377,
    l_hip_roll: -0.0159, l_hip_pitch: 0.4799, l_knee: 0.6863, l_ankle_pitch: 0.3079, l_ankle_roll: 0.0414, r_hip_yaw: -0.028, r_hip_roll: 0.0794, r_hip_pitch: 0.4503, r_knee: 0.6392, r_ankle_pitch: 0.2908,
    r_ankle_roll: -0.0545}
- beat: 9.75
  pose: {head_pan: -0.0548, head_tilt: -0.1633, l_shoulder_pitch: 0.3378, l_shoulder_roll: 0.1541, l_elbow: 0.8273, r_shoulder_pitch: 0.7469, r_shoulder_roll: -0.5512, r_elbow: 1.8391, l_hip_yaw: -0.0412,
    l_hip_roll: -0.0152, l_hip_pitch: 0.4798, l_knee: 0.6864, l_ankle_pitch: 0.3075, l_ankle_roll: 0.041, r_hip_yaw: -0.0315, r_hip_roll: 0.0801, r_hip_pitch: 0.449, r_knee: 0.6395, r_ankle_pitch: 0.2917,
    r_ankle_roll: -0.0548}
- beat: 9.875
  pose: {head_pan: -0.0553, head_tilt: -0.1643, l_shoulder_pitch: 0.3402, l_shoulder_roll: 0.1559, l_elbow: 0.8244, r_shoulder_pitch: 0.7434, r_shoulder_roll: -0.5477, r_elbow: 1.8387, l_hip_yaw: -0.0467,
    l_hip_roll: -0.0131, l_hip_pitch: 0.4798, l_knee: 0.6877, l_ankle_pitch: 0.3076, l_ankle_roll: 0.0401, r_hip_yaw: -0.0371, r_hip_roll: 0.0821, r_hip_pitch: 0.4462, r_knee: 0.6392, r_ankle_pitch: 0.2931,
    r_ankle_roll: -0.0556}
- beat: 10
  pose: {head_pan: -0.0561, head_tilt: -0.1655, l_shoulder_pitch: 0.3418, l_shoulder_roll: 0.1579, l_elbow: 0.8249, r_shoulder_pitch: 0.7416, r_shoulder_roll: -0.5485, r_elbow: 1.8417, l_hip_yaw: -0.0548,
    l_hip_roll: -0.0094, l_hip_pitch: 0.4797, l_knee: 0.6902, l_ankle_pitch: 0.3083, l_ankle_roll: 0.0386, r_hip_yaw: -0.0455, r_hip_roll: 0.0857, r_hip_pitch: 0.4414, r_knee: 0.6384, r_ankle_pitch: 0.2951,
    r_ankle_roll: -0.0569}
- beat: 10.125
  pose: {head_pan: -0.0571, head_tilt: -0.1672, l_shoulder_pitch: 0.3447, l_shoulder_roll: 0.16, l_elbow: 0.8272, r_shoulder_pitch: 0.7381, r_shoulder_roll: -0.5512, r_elbow: 1.8457, l_hip_yaw: -0.0659,
    l_hip_roll: -0.0041, l_hip_pitch: 0.4794, l_knee: 0.6942, l_ankle_pitch: 0.3095, l_ankle_roll: 0.0366, r_hip_yaw: -0.0568, r_hip_roll: 0.0907, r_hip_pitch: 0.4344, r_knee: 0.6371, r_ankle_pitch: 0.2979,
    r_ankle_roll: -0.0586}
- beat: 10.25
  pose: {head_pan: -0.0579, head_tilt: -0.1688, l_shoulder_pitch: 0.352, l_shoulder_roll: 0.1605, l_elbow: 0.8261, r_shoulder_pitch: 0.729, r_shoulder_roll: -0.5538, r_elbow: 1.8469, l_hip_yaw: -0.0803,
    l_hip_roll: 0.0022, l_hip_pitch: 0.4791, l_knee: 0.6987, l_ankle_pitch: 0.3107, l_ankle_roll: 0.0342, r_hip_yaw: -0.0717, r_hip_roll: 0.0966, r_hip_pitch: 0.4259, r_knee: 0.6358, r_ankle_pitch: 0.3014,
    r_ankle_roll: -0.0606}
- beat: 10.375
  pose: {head_pan: -0.0581, head_tilt: -0.1704, l_shoulder_pitch: 0.3617, l_shoulder_roll: 0.1592, l_elbow: 0.8201, r_shoulder_pitch: 0.7166, r_shoulder_roll: -0.5541, r_elbow: 1.8435, l_hip_yaw: -0.0957,
    l_hip_roll: 0.0078, l_hip_pitch: 0.4788, l_knee: 0.7026, l_ankle_pitch: 0.3113, l_ankle_roll: 0.032, r_hip_yaw: -0.0875, r_hip_roll: 0.1017, r_hip_pitch: 0.4177, r_knee: 0.635, r_ankle_pitch: 0.3053,
    r_ankle_roll: -0.0623}
- beat: 10.5
  pose: {head_pan: -0.0578, head_tilt: -0.1717, l_shoulder_pitch: 0.3683, l_shoulder_roll: 0.1565, l_elbow: 0.8114, r_shoulder_pitch: 0.7057, r_shoulder_roll: -0.5518, r_elbow: 1.837, l_hip_yaw: -0.1089,
    l_hip_roll: 0.0117, l_hip_pitch: 0.4783, l_knee: 0.7053, l_ankle_pitch: 0.3115, l_ankle_roll: 0.0303, r_hip_yaw: -0.101, r_hip_roll: 0.1051, r_hip_pitch: 0.4109, r_knee: 0.6348, r_ankle_pitch: 0.3089,
    r_ankle_roll: -0.0634}
- beat: 10.625
  pose: {head_pan: -0.0578, head_tilt: -0.1718, l_shoulder_pitch: 0.3699, l_shoulder_roll: 0.1549, l_elbow: 0.806, r_shoulder_pitch: 0.6995, r_shoulder_roll: -0.5494, r_elbow: 1.8334, l_hip_yaw: -0.1186,
    l_hip_roll: 0.015, l_hip_pitch: 0.4787, l_knee: 0.7075, l_ankle_pitch: 0.3116, l_ankle_roll: 0.029, r_hip_yaw: -0.1108, r_hip_roll: 0.1081, r_hip_pitch: 0.4064, r_knee: 0.6342, r_ankle_pitch: 0.3111,
    r_ankle_roll: -0.0644}
- beat: 10.75
  pose: {head_pan: -0.0584, head_tilt: -0.1694, l_shoulder_pitch: 0.3686, l_shoulder_roll: 0.1569, l_elbow: 0.8069, r_shoulder_pitch: 0.6984, r_shoulder_roll: -0.5485, r_elbow: 1.8361, l_hip_yaw: -0.1242,
    l_hip_roll: 0.0189, l_hip_pitch: 0.4814, l_knee: 0.7094, l_ankle_pitch: 0.3114, l_ankle_roll: 0.0274, r_hip_yaw: -0.1164, r_hip_roll: 0.1116, r_hip_pitch: 0.4051, r_knee: 0.6322, r_ankle_pitch: 0.311,
    r_ankle_roll: -0.0656}
- beat: 10.875
  pose: {head_pan: -0.0598, head_tilt: -0.166, l_shoulder_pitch: 0.3688, l_shoulder_roll: 0.16, l_elbow: 0.8081, r_shoulder_pitch: 0.6987, r_shoulder_roll: -0.549, r_elbow: 1.8407, l_hip_yaw: -0.1271, l_hip_roll: 0.023,
    l_hip_pitch: 0.4857, l_knee: 0.7112, l_ankle_pitch: 0.3108, l_ankle_roll: 0.0259, r_hip_yaw: -0.1192, r_hip_roll: 0.1155, r_hip_pitch: 0.4059, r_knee: 0.6295, r_ankle_pitch: 0.3093, r_ankle_roll: -0.0669}
- beat: 11
  pose: {head_pan: -0.0616, head_tilt: -0.1638, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.1614, l_elbow: 0.8047, r_shoulder_pitch: 0.6972, r_shoulder_roll: -0.549, r_elbow: 1.8421, l_hip_yaw: -0.1273,
    l_hip_roll: 0.0261, l_hip_pitch: 0.489, l_knee: 0.7128, l_ankle_pitch: 0.3106, l_ankle_roll: 0.0248, r_hip_yaw: -0.1192, r_hip_roll: 0.1185, r_hip_pitch: 0.4072, r_knee: 0.6271, r_ankle_pitch: 0.3074,
    r_ankle_roll: -0.0679}
- beat: 11.125
  pose: {head_pan: -0.0632, head_tilt: -0.1637, l_shoulder_pitch: 0.3645, l_shoulder_roll: 0.1615, l_elbow: 0.7997, r_shoulder_pitch: 0.6929, r_shoulder_roll: -0.5475, r_elbow: 1.84, l_hip_yaw: -0.1244,
    l_hip_roll: 0.027, l_hip_pitch: 0.489, l_knee: 0.7141, l_ankle_pitch: 0.312, l_ankle_roll: 0.0246, r_hip_yaw: -0.1162, r_hip_roll: 0.1196, r_hip_pitch: 0.407, r_knee: 0.6261, r_ankle_pitch: 0.3066,
    r_ankle_roll: -0.0683}
- beat: 11.25
  pose: {head_pan: -0.0644, head_tilt: -0.1642, l_shoulder_pitch: 0.3535, l_shoulder_roll: 0.1617, l_elbow: 0.7977, r_shoulder_pitch: 0.687, r_shoulder_roll: -0.5462, r_elbow: 1.8396, l_hip_yaw: -0.1189,
    l_hip_roll: 0.0254, l_hip_pitch: 0.4852, l_knee: 0.7147, l_ankle_pitch: 0.3146, l_ankle_roll: 0.0253, r_hip_yaw: -0.1109, r_hip_roll: 0.1182, r_hip_pitch: 0.4053, r_knee: 0.6269, r_ankle_pitch: 0.3073,
    r_ankle_roll: -0.0678}
- beat: 11.375
  pose: {head_pan: -0.0653, head_tilt: -0.1639, l_shoulder_pitch: 0.3432, l_shoulder_roll: 0.1621, l_elbow: 0.7965, r_shoulder_pitch: 0.6799, r_shoulder_roll: -0.5463, r_elbow: 1.8423, l_hip_yaw: -0.1133,
    l_hip_roll: 0.0224, l_hip_pitch: 0.4807, l_knee: 0.7142, l_ankle_pitch: 0.3167, l_ankle_roll: 0.0265, r_hip_yaw: -0.1055, r_hip_roll: 0.1155, r_hip_pitch: 0.4039, r_knee: 0.6287, r_ankle_pitch: 0.3084,
    r_ankle_roll: -0.0669}
- beat: 11.5
  pose: {head_pan: -0.0654, head_tilt: -0.1629, l_shoulder_pitch: 0.3379, l_shoulder_roll: 0.1609, l_elbow: 0.7924, r_shoulder_pitch: 0.672, r_shoulder_roll: -0.5472, r_elbow: 1.8438, l_hip_yaw: -0.1093,
    l_hip_roll: 0.0181, l_hip_pitch: 0.4767, l_knee: 0.7121, l_ankle_pitch: 0.3173, l_ankle_roll: 0.0281, r_hip_yaw: -0.1016, r_hip_roll: 0.1114, r_hip_pitch: 0.4038, r_knee: 0.6313, r_ankle_pitch: 0.3099,
    r_ankle_roll: -0.0655}
- beat: 11.625
  pose: {head_pan: -0.0646, head_tilt: -0.1613, l_shoulder_pitch: 0.3342, l_shoulder_roll: 0.1577, l_elbow: 0.7891, r_shoulder_pitch: 0.6666, r_shoulder_roll: -0.5481, r_elbow: 1.8431, l_hip_yaw: -0.1063,
    l_hip_roll: 0.0119, l_hip_pitch: 0.4726, l_knee: 0.708, l_ankle_pitch: 0.3166, l_ankle_roll: 0.0304, r_hip_yaw: -0.0986, r_hip_roll: 0.1055, r_hip_pitch: 0.405, r_knee: 0.6353, r_ankle_pitch: 0.3118,
    r_ankle_roll: -0.0635}
- beat: 11.75
  pose: {head_pan: -0.0639, head_tilt: -0.1592, l_shoulder_pitch: 0.3293, l_shoulder_roll: 0.1547, l_elbow: 0.7901, r_shoulder_pitch: 0.6649, r_shoulder_roll: -0.5473, r_elbow: 1.8423, l_hip_yaw: -0.1019,
    l_hip_roll: 0.0054, l_hip_pitch: 0.4687, l_knee: 0.7036, l_ankle_pitch: 0.3156, l_ankle_roll: 0.0327, r_hip_yaw: -0.0943, r_hip_roll: 0.0992, r_hip_pitch: 0.407, r_knee: 0.6392, r_ankle_pitch: 0.3133,
    r_ankle_roll: -0.0614}
- beat: 11.875
  pose: {head_pan: -0.064, head_tilt: -0.157, l_shoulder_pitch: 0.3253, l_shoulder_roll: 0.1529, l_elbow: 0.7923, r_shoulder_pitch: 0.6629, r_shoulder_roll: -0.5444, r_elbow: 1.8419, l_hip_yaw: -0.0957,
    l_hip_roll: 0.0003, l_hip_pitch: 0.4658, l_knee: 0.7004, l_ankle_pitch: 0.3153, l_ankle_roll: 0.0346, r_hip_yaw: -0.0881, r_hip_roll: 0.0944, r_hip_pitch: 0.4094, r_knee: 0.6419, r_ankle_pitch: 0.3136,
    r_ankle_roll: -0.0598}
- beat: 12
  pose: {head_pan: -0.0647, head_tilt: -0.1555, l_shoulder_pitch: 0.3238, l_shoulder_roll: 0.1519, l_elbow: 0.7927, r_shoulder_pitch: 0.6586, r_shoulder_roll: -0.5412, r_elbow: 1.8421, l_hip_yaw: -0.0886,
    l_hip_roll: -0.0031, l_hip_pitch: 0.464, l_knee: 0.6984, l_ankle_pitch: 0.3156, l_ankle_roll: 0.0359, r_hip_yaw: -0.0809, r_hip_roll: 0.0913, r_hip_pitch: 0.4119, r_knee: 0.6433, r_ankle_pitch: 0.3129,
    r_ankle_roll: -0.0588}
- beat: 12.125
  pose: {head_pan: -0.0652, head_tilt: -0.1548, l_shoulder_pitch: 0.3239, l_shoulder_roll: 0.1521, l_elbow: 0.7934, r_shoulder_pitch: 0.6537, r_shoulder_roll: -0.539, r_elbow: 1.8425, l_hip_yaw: -0.081,
    l_hip_roll: -0.005, l_hip_pitch: 0.4635, l_knee: 0.6974, l_ankle_pitch: 0.3161, l_ankle_roll: 0.0367, r_hip_yaw: -0.0732, r_hip_roll: 0.0896, r_hip_pitch: 0.4147, r_knee: 0.6435, r_ankle_pitch: 0.3113,
    r_ankle_roll: -0.0582}
- beat: 12.25
  pose: {head_pan: -0.0654, head_tilt: -0.1543, l_shoulder_pitch: 0.3247, l_shoulder_roll: 0.1531, l_elbow: 0.7947, r_shoulder_pitch: 0.6504, r_shoulder_roll: -0.5383, r_elbow: 1.8428, l_hip_yaw: -0.0735,
    l_hip_roll: -0.0063, l_hip_pitch: 0.4636, l_knee: 0.6968, l_ankle_pitch: 0.3166, l_ankle_roll: 0.0373, r_hip_yaw: -0.0656, r_hip_roll: 0.0886, r_hip_pitch: 0.4176, r_knee: 0.6432, r_ankle_pitch: 0.3092,
    r_ankle_roll: -0.0579}
- beat: 12.375
  pose: {head_pan: -0.0654, head_tilt: -0.1537, l_shoulder_pitch: 0.326, l_shoulder_roll: 0.1543, l_elbow: 0.7951, r_shoulder_pitch: 0.6491, r_shoulder_roll: -0.5388, r_elbow: 1.843, l_hip_yaw: -0.0663,
    l_hip_roll: -0.007, l_hip_pitch: 0.4641, l_knee: 0.6966, l_ankle_pitch: 0.3171, l_ankle_roll: 0.0376, r_hip_yaw: -0.0582, r_hip_roll: 0.088, r_hip_pitch: 0.4205, r_knee: 0.6424, r_ankle_pitch: 0.3069,
    r_ankle_roll: -0.0577}
- beat: 12.5
  pose: {head_pan: -0.0655, head_tilt: -0.1531, l_shoulder_pitch: 0.3272, l_shoulder_roll: 0.1556, l_elbow: 0.795, r_shoulder_pitch: 0.6489, r_shoulder_roll: -0.5398, r_elbow: 1.843, l_hip_yaw: -0.0592,
    l_hip_roll: -0.0072, l_hip_pitch: 0.4649, l_knee: 0.6968, l_ankle_pitch: 0.3179, l_ankle_roll: 0.0378, r_hip_yaw: -0.051, r_hip_roll: 0.0879, r_hip_pitch: 0.4231, r_knee: 0.6413, r_ankle_pitch: 0.3045,
    r_ankle_roll: -0.0576}
- beat: 12.625
  pose: {head_pan: -0.0657, head_tilt: -0.1528, l_shoulder_pitch: 0.3279, l_shoulder_roll: 0.1578, l_elbow: 0.7949, r_shoulder_pitch: 0.6507, r_shoulder_roll: -0.5408, r_elbow: 1.8431, l_hip_yaw: -0.0521,
    l_hip_roll: -0.0069, l_hip_pitch: 0.4659, l_knee: 0.6974, l_ankle_pitch: 0.3188, l_ankle_roll: 0.0378, r_hip_yaw: -0.0437, r_hip_roll: 0.0883, r_hip_pitch: 0.4256, r_knee: 0.6398, r_ankle_pitch: 0.3019,
    r_ankle_roll: -0.0577}
- beat: 12.75
  pose: {head_pan: -0.0657, head_tilt: -0.1531, l_shoulder_pitch: 0.3285, l_shoulder_roll: 0.1602, l_elbow: 0.7948, r_shoulder_pitch: 0.6543, r_shoulder_roll: -0.5416, r_elbow: 1.8436, l_hip_yaw: -0.0451,
    l_hip_roll: -0.0063, l_hip_pitch: 0.4671, l_knee: 0.6982, l_ankle_pitch: 0.3198, l_ankle_roll: 0.0377, r_hip_yaw: -0.0366, r_hip_roll: 0.089, r_hip_pitch: 0.428, r_knee: 0.6381, r_ankle_pitch: 0.2991,
    r_ankle_roll: -0.058}
- beat: 12.875
  pose: {head_pan: -0.0656, head_tilt: -0.154, l_shoulder_pitch: 0.3291, l_shoulder_roll: 0.1623, l_elbow: 0.7951, r_shoulder_pitch: 0.6592, r_shoulder_roll: -0.5421, r_elbow: 1.8445, l_hip_yaw: -0.0385,
    l_hip_roll: -0.0056, l_hip_pitch: 0.4685, l_knee: 0.6992, l_ankle_pitch: 0.3208, l_ankle_roll: 0.0375, r_hip_yaw: -0.0298, r_hip_roll: 0.0898, r_hip_pitch: 0.4303, r_knee: 0.6363, r_ankle_pitch: 0.2964,
    r_ankle_roll: -0.0582}
- beat: 13
  pose: {head_pan: -0.0656, head_tilt: -0.1548, l_shoulder_pitch: 0.3294, l_shoulder_roll: 0.1634, l_elbow: 0.7957, r_shoulder_pitch: 0.6634, r_shoulder_roll: -0.5421, r_elbow: 1.8454, l_hip_yaw: -0.0323,
    l_hip_roll: -0.0047, l_hip_pitch: 0.4698, l_knee: 0.7003, l_ankle_pitch: 0.3217, l_ankle_roll: 0.0373, r_hip_yaw: -0.0236, r_hip_roll: 0.0907, r_hip_pitch: 0.4323, r_knee: 0.6346, r_ankle_pitch: 0.2938,
    r_ankle_roll: -0.0585}
- beat: 13.125
  pose: {head_pan: -0.0655, head_tilt: -0.155, l_shoulder_pitch: 0.3289, l_shoulder_roll: 0.1633, l_elbow: 0.7964, r_shoulder_pitch: 0.6659, r_shoulder_roll: -0.5414, r_elbow: 1.8459, l_hip_yaw: -0.0269,
    l_hip_roll: -0.0038, l_hip_pitch: 0.4709, l_knee: 0.7014, l_ankle_pitch: 0.3228, l_ankle_roll: 0.0371, r_hip_yaw: -0.018, r_hip_roll: 0.0916, r_hip_pitch: 0.434, r_knee: 0.633, r_ankle_pitch: 0.2916,
    r_ankle_roll: -0.0587}
- beat: 13.25
  pose: {head_pan: -0.0655, head_tilt: -0.1547, l_shoulder_pitch: 0.3277, l_shoulder_roll: 0.1622, l_elbow: 0.7975, r_shoulder_pitch: 0.6674, r_shoulder_roll: -0.5402, r_elbow: 1.8458, l_hip_yaw: -0.0221,
    l_hip_roll: -0.0031, l_hip_pitch: 0.4716, l_knee: 0.7025, l_ankle_pitch: 0.3238, l_ankle_roll: 0.0369, r_hip_yaw: -0.0131, r_hip_roll: 0.0924, r_hip_pitch: 0.4351, r_knee: 0.6316, r_ankle_pitch: 0.2898,
    r_ankle_roll: -0.0589}
- beat: 13.375
  pose: {head_pan: -0.0656, head_tilt: -0.1545, l_shoulder_pitch: 0.3261, l_shoulder_roll: 0.1606, l_elbow: 0.7986, r_shoulder_pitch: 0.669, r_shoulder_roll: -0.5387, r_elbow: 1.8454, l_hip_yaw: -0.018,
    l_hip_roll: -0.0023, l_hip_pitch: 0.4722, l_knee: 0.7035, l_ankle_pitch: 0.3248, l_ankle_roll: 0.0368, r_hip_yaw: -0.0091, r_hip_roll: 0.0932, r_hip_pitch: 0.436, r_knee: 0.6304, r_ankle_pitch: 0.2883,
    r_ankle_roll: -0.0591}
- beat: 13.5
  pose: {head_pan: -0.0657, head_tilt: -0.1545, l_shoulder_pitch: 0.3251, l_shoulder_roll: 0.1586, l_elbow: 0.7988, r_shoulder_pitch: 0.6707, r_shoulder_roll: -0.5374, r_elbow: 1.8449, l_hip_yaw: -0.015,
    l_hip_roll: -0.0015, l_hip_pitch: 0.4728, l_knee: 0.7045, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0366, r_hip_yaw: -0.006, r_hip_roll: 0.094, r_hip_pitch: 0.4366, r_knee: 0.6293, r_ankle_pitch: 0.287,
    r_ankle_roll: -0.0593}
- beat: 13.625
  pose: {head_pan: -0.066, head_tilt: -0.1547, l_shoulder_pitch: 0.3247, l_shoulder_roll: 0.1566, l_elbow: 0.7985, r_shoulder_pitch: 0.6727, r_shoulder_roll: -0.5363, r_elbow: 1.8443, l_hip_yaw: -0.0131,
    l_hip_roll: -0.0006, l_hip_pitch: 0.4734, l_knee: 0.7054, l_ankle_pitch: 0.3262, l_ankle_roll: 0.0363, r_hip_yaw: -0.004, r_hip_roll: 0.0949, r_hip_pitch: 0.4369, r_knee: 0.6283, r_ankle_pitch: 0.286,
    r_ankle_roll: -0.0596}
- beat: 13.75
  pose: {head_pan: -0.0661, head_tilt: -0.1548, l_shoulder_pitch: 0.3243, l_shoulder_roll: 0.1546, l_elbow: 0.7986, r_shoulder_pitch: 0.6749, r_shoulder_roll: -0.5353, r_elbow: 1.8439, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0003, l_hip_pitch: 0.4741, l_knee: 0.7062, l_ankle_pitch: 0.3266, l_ankle_roll: 0.036, r_hip_yaw: -0.0031, r_hip_roll: 0.0958, r_hip_pitch: 0.437, r_knee: 0.6274, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0598}
- beat: 13.875
  pose: {head_pan: -0.0663, head_tilt: -0.1549, l_shoulder_pitch: 0.3237, l_shoulder_roll: 0.1527, l_elbow: 0.7991, r_shoulder_pitch: 0.6772, r_shoulder_roll: -0.5342, r_elbow: 1.8439, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0014, l_hip_pitch: 0.4748, l_knee: 0.7071, l_ankle_pitch: 0.327, l_ankle_roll: 0.0357, r_hip_yaw: -0.0031, r_hip_roll: 0.0968, r_hip_pitch: 0.4369, r_knee: 0.6266, r_ankle_pitch: 0.2848,
    r_ankle_roll: -0.0601}
- beat: 14
  pose: {head_pan: -0.0665, head_tilt: -0.1551, l_shoulder_pitch: 0.3234, l_shoulder_roll: 0.1507, l_elbow: 0.7989, r_shoulder_pitch: 0.6792, r_shoulder_roll: -0.533, r_elbow: 1.8441, l_hip_yaw: -0.0131,
    l_hip_roll: 0.0027, l_hip_pitch: 0.4756, l_knee: 0.708, l_ankle_pitch: 0.3272, l_ankle_roll: 0.0353, r_hip_yaw: -0.004, r_hip_roll: 0.0981, r_hip_pitch: 0.4364, r_knee: 0.6258, r_ankle_pitch: 0.2846,
    r_ankle_roll: -0.0605}
- beat: 14.125
  pose: {head_pan: -0.0667, head_tilt: -0.1553, l_shoulder_pitch: 0.3236, l_shoulder_roll: 0.1485, l_elbow: 0.7973, r_shoulder_pitch: 0.6806, r_shoulder_roll: -0.532, r_elbow: 1.8444, l_hip_yaw: -0.0148,
    l_hip_roll: 0.0042, l_hip_pitch: 0.4764, l_knee: 0.7091, l_ankle_pitch: 0.3274, l_ankle_roll: 0.0348, r_hip_yaw: -0.0057, r_hip_roll: 0.0995, r_hip_pitch: 0.4357, r_knee: 0.625, r_ankle_pitch: 0.2845,
    r_ankle_roll: -0.061}
- beat: 14.25
  pose: {head_pan: -0.067, head_tilt: -0.1557, l_shoulder_pitch: 0.3239, l_shoulder_roll: 0.1463, l_elbow: 0.7941, r_shoulder_pitch: 0.6821, r_shoulder_roll: -0.5316, r_elbow: 1.845, l_hip_yaw: -0.017,
    l_hip_roll: 0.0057, l_hip_pitch: 0.4771, l_knee: 0.7101, l_ankle_pitch: 0.3275, l_ankle_roll: 0.0343, r_hip_yaw: -0.008, r_hip_roll: 0.1011, r_hip_pitch: 0.4347, r_knee: 0.6243, r_ankle_pitch: 0.2846,
    r_ankle_roll: -0.0615}
- beat: 14.375
  pose: {head_pan: -0.0673, head_tilt: -0.1561, l_shoulder_pitch: 0.3237, l_shoulder_roll: 0.1445, l_elbow: 0.7902, r_shoulder_pitch: 0.6839, r_shoulder_roll: -0.5316, r_elbow: 1.8458, l_hip_yaw: -0.0194,
    l_hip_roll: 0.0072, l_hip_pitch: 0.4777, l_knee: 0.7111, l_ankle_pitch: 0.3277, l_ankle_roll: 0.0338, r_hip_yaw: -0.0104, r_hip_roll: 0.1025, r_hip_pitch: 0.4336, r_knee: 0.6237, r_ankle_pitch: 0.2848,
    r_ankle_roll: -0.0619}
- beat: 14.5
  pose: {head_pan: -0.0678, head_tilt: -0.1566, l_shoulder_pitch: 0.3226, l_shoulder_roll: 0.143, l_elbow: 0.7862, r_shoulder_pitch: 0.6858, r_shoulder_roll: -0.5318, r_elbow: 1.8462, l_hip_yaw: -0.0218,
    l_hip_roll: 0.0084, l_hip_pitch: 0.478, l_knee: 0.712, l_ankle_pitch: 0.3278, l_ankle_roll: 0.0334, r_hip_yaw: -0.0128, r_hip_roll: 0.1037, r_hip_pitch: 0.4323, r_knee: 0.6233, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0623}
- beat: 14.625
  pose: {head_pan: -0.0687, head_tilt: -0.1571, l_shoulder_pitch: 0.3208, l_shoulder_roll: 0.1421, l_elbow: 0.7824, r_shoulder_pitch: 0.6883, r_shoulder_roll: -0.5312, r_elbow: 1.8458, l_hip_yaw: -0.0242,
    l_hip_roll: 0.0093, l_hip_pitch: 0.4779, l_knee: 0.7126, l_ankle_pitch: 0.328, l_ankle_roll: 0.033, r_hip_yaw: -0.0152, r_hip_roll: 0.1046, r_hip_pitch: 0.431, r_knee: 0.6231, r_ankle_pitch: 0.2859,
    r_ankle_roll: -0.0626}
- beat: 14.75
  pose: {head_pan: -0.0697, head_tilt: -0.1572, l_shoulder_pitch: 0.3186, l_shoulder_roll: 0.142, l_elbow: 0.7799, r_shoulder_pitch: 0.6926, r_shoulder_roll: -0.5287, r_elbow: 1.845, l_hip_yaw: -0.0262,
    l_hip_roll: 0.0097, l_hip_pitch: 0.4777, l_knee: 0.7128, l_ankle_pitch: 0.328, l_ankle_roll: 0.0328, r_hip_yaw: -0.0173, r_hip_roll: 0.105, r_hip_pitch: 0.4301, r_knee: 0.6233, r_ankle_pitch: 0.2866,
    r_ankle_roll: -0.0628}
- beat: 14.875
  pose: {head_pan: -0.0705, head_tilt: -0.1571, l_shoulder_pitch: 0.317, l_shoulder_roll: 0.1422, l_elbow: 0.7784, r_shoulder_pitch: 0.6982, r_shoulder_roll: -0.5251, r_elbow: 1.8447, l_hip_yaw: -0.0281,
    l_hip_roll: 0.0098, l_hip_pitch: 0.4777, l_knee: 0.7126, l_ankle_pitch: 0.3276, l_ankle_roll: 0.0328, r_hip_yaw: -0.0192, r_hip_roll: 0.105, r_hip_pitch: 0.4297, r_knee: 0.6236, r_ankle_pitch: 0.2871,
    r_ankle_roll: -0.0629}
- beat: 15
  pose: {head_pan: -0.0712, head_tilt: -0.1572, l_shoulder_pitch: 0.3167, l_shoulder_roll: 0.1419, l_elbow: 0.7777, r_shoulder_pitch: 0.7029, r_shoulder_roll: -0.5212, r_elbow: 1.8451, l_hip_yaw: -0.0301,
    l_hip_roll: 0.0094, l_hip_pitch: 0.4778, l_knee: 0.712, l_ankle_pitch: 0.3269, l_ankle_roll: 0.0328, r_hip_yaw: -0.0213, r_hip_roll: 0.1047, r_hip_pitch: 0.4296, r_knee: 0.6241, r_ankle_pitch: 0.2877,
    r_ankle_roll: -0.0628}
- beat: 15.125
  pose: {head_pan: -0.0717, head_tilt: -0.1573, l_shoulder_pitch: 0.317, l_shoulder_roll: 0.1411, l_elbow: 0.7777, r_shoulder_pitch: 0.7059, r_shoulder_roll: -0.5181, r_elbow: 1.8453, l_hip_yaw: -0.0324,
    l_hip_roll: 0.0089, l_hip_pitch: 0.4777, l_knee: 0.7112, l_ankle_pitch: 0.3261, l_ankle_roll: 0.0329, r_hip_yaw: -0.0235, r_hip_roll: 0.1041, r_hip_pitch: 0.4294, r_knee: 0.6248, r_ankle_pitch: 0.2884,
    r_ankle_roll: -0.0627}
- beat: 15.25
  pose: {head_pan: -0.0718, head_tilt: -0.1574, l_shoulder_pitch: 0.3176, l_shoulder_roll: 0.1401, l_elbow: 0.7778, r_shoulder_pitch: 0.7076, r_shoulder_roll: -0.5167, r_elbow: 1.8452, l_hip_yaw: -0.0343,
    l_hip_roll: 0.008, l_hip_pitch: 0.4773, l_knee: 0.7102, l_ankle_pitch: 0.3253, l_ankle_roll: 0.0332, r_hip_yaw: -0.0255, r_hip_roll: 0.1032, r_hip_pitch: 0.4293, r_knee: 0.6257, r_ankle_pitch: 0.2892,
    r_ankle_roll: -0.0624}
- beat: 15.375
  pose: {head_pan: -0.0717, head_tilt: -0.1574, l_shoulder_pitch: 0.3183, l_shoulder_roll: 0.1394, l_elbow: 0.7775, r_shoulder_pitch: 0.7096, r_shoulder_roll: -0.5166, r_elbow: 1.8451, l_hip_yaw: -0.0352,
    l_hip_roll: 0.0068, l_hip_pitch: 0.4767, l_knee: 0.7092, l_ankle_pitch: 0.3247, l_ankle_roll: 0.0336, r_hip_yaw: -0.0263, r_hip_roll: 0.102, r_hip_pitch: 0.4295, r_knee: 0.6266, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.062}
- beat: 15.5
  pose: {head_pan: -0.0712, head_tilt: -0.1573, l_shoulder_pitch: 0.3196, l_shoulder_roll: 0.1395, l_elbow: 0.7769, r_shoulder_pitch: 0.7124, r_shoulder_roll: -0.518, r_elbow: 1.845, l_hip_yaw: -0.034,
    l_hip_roll: 0.0052, l_hip_pitch: 0.4762, l_knee: 0.7079, l_ankle_pitch: 0.3241, l_ankle_roll: 0.0342, r_hip_yaw: -0.0252, r_hip_roll: 0.1004, r_hip_pitch: 0.4305, r_knee: 0.6275, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.0615}
- beat: 15.625
  pose: {head_pan: -0.0706, head_tilt: -0.1569, l_shoulder_pitch: 0.3223, l_shoulder_roll: 0.1402, l_elbow: 0.7764, r_shoulder_pitch: 0.7165, r_shoulder_roll: -0.5207, r_elbow: 1.8452, l_hip_yaw: -0.0306,
    l_hip_roll: 0.003, l_hip_pitch: 0.476, l_knee: 0.7063, l_ankle_pitch: 0.3235, l_ankle_roll: 0.035, r_hip_yaw: -0.0217, r_hip_roll: 0.0983, r_hip_pitch: 0.4327, r_knee: 0.6283, r_ankle_pitch: 0.2892,
    r_ankle_roll: -0.0607}
- beat: 15.75
  pose: {head_pan: -0.0697, head_tilt: -0.1557, l_shoulder_pitch: 0.3267, l_shoulder_roll: 0.1411, l_elbow: 0.7759, r_shoulder_pitch: 0.7216, r_shoulder_roll: -0.5249, r_elbow: 1.8456, l_hip_yaw: -0.0249,
    l_hip_roll: 0.0003, l_hip_pitch: 0.4762, l_knee: 0.7044, l_ankle_pitch: 0.3229, l_ankle_roll: 0.036, r_hip_yaw: -0.0158, r_hip_roll: 0.0957, r_hip_pitch: 0.4363, r_knee: 0.6288, r_ankle_pitch: 0.2876,
    r_ankle_roll: -0.0598}
- beat: 15.875
  pose: {head_pan: -0.0683, head_tilt: -0.1537, l_shoulder_pitch: 0.3326, l_shoulder_roll: 0.1424, l_elbow: 0.7745, r_shoulder_pitch: 0.726, r_shoulder_roll: -0.5291, r_elbow: 1.8456, l_hip_yaw: -0.0169,
    l_hip_roll: -0.0023, l_hip_pitch: 0.4765, l_knee: 0.7027, l_ankle_pitch: 0.3226, l_ankle_roll: 0.037, r_hip_yaw: -0.0077, r_hip_roll: 0.0931, r_hip_pitch: 0.4404, r_knee: 0.629, r_ankle_pitch: 0.2854,
    r_ankle_roll: -0.0589}
- beat: 16
  pose: {head_pan: -0.0665, head_tilt: -0.151, l_shoulder_pitch: 0.3385, l_shoulder_roll: 0.1438, l_elbow: 0.7718, r_shoulder_pitch: 0.7273, r_shoulder_roll: -0.5318, r_elbow: 1.8446, l_hip_yaw: -0.0084,
    l_hip_roll: -0.0043, l_hip_pitch: 0.4765, l_knee: 0.7019, l_ankle_pitch: 0.323, l_ankle_roll: 0.0378, r_hip_yaw: 0.001, r_hip_roll: 0.0911, r_hip_pitch: 0.4437, r_knee: 0.6287, r_ankle_pitch: 0.283,
    r_ankle_roll: -0.0581}
