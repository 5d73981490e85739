# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_021_024
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 21-24, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0448, head_tilt: -0.1986, l_shoulder_pitch: 0.9408, l_shoulder_roll: 0.5989, l_elbow: 1.0629, r_shoulder_pitch: 1.5891, r_shoulder_roll: -0.3071, r_elbow: 2.0107, l_hip_yaw: 0.065,
    l_hip_roll: -0.0471, l_hip_pitch: 0.364, l_knee: 0.6877, l_ankle_pitch: 0.3542, l_ankle_roll: 0.0421, r_hip_yaw: 0.0679, r_hip_roll: 0.0486, r_hip_pitch: 0.3951, r_knee: 0.6893, r_ankle_pitch: 0.3246,
    r_ankle_roll: -0.0536}
- beat: 0.125
  pose: {head_pan: -0.0443, head_tilt: -0.1978, l_shoulder_pitch: 0.94, l_shoulder_roll: 0.5989, l_elbow: 1.0594, r_shoulder_pitch: 1.5857, r_shoulder_roll: -0.3061, r_elbow: 2.0126, l_hip_yaw: 0.0563,
    l_hip_roll: -0.045, l_hip_pitch: 0.3625, l_knee: 0.6896, l_ankle_pitch: 0.3549, l_ankle_roll: 0.0413, r_hip_yaw: 0.059, r_hip_roll: 0.0509, r_hip_pitch: 0.3896, r_knee: 0.6893, r_ankle_pitch: 0.3276,
    r_ankle_roll: -0.0547}
- beat: 0.25
  pose: {head_pan: -0.0435, head_tilt: -0.1969, l_shoulder_pitch: 0.9378, l_shoulder_roll: 0.5979, l_elbow: 1.0546, r_shoulder_pitch: 1.5794, r_shoulder_roll: -0.3046, r_elbow: 2.0155, l_hip_yaw: 0.0421,
    l_hip_roll: -0.0422, l_hip_pitch: 0.3606, l_knee: 0.6921, l_ankle_pitch: 0.3557, l_ankle_roll: 0.0401, r_hip_yaw: 0.0444, r_hip_roll: 0.054, r_hip_pitch: 0.3814, r_knee: 0.6896, r_ankle_pitch: 0.3323,
    r_ankle_roll: -0.0561}
- beat: 0.375
  pose: {head_pan: -0.0429, head_tilt: -0.1969, l_shoulder_pitch: 0.9311, l_shoulder_roll: 0.593, l_elbow: 1.0521, r_shoulder_pitch: 1.5699, r_shoulder_roll: -0.3043, r_elbow: 2.0197, l_hip_yaw: 0.022,
    l_hip_roll: -0.0412, l_hip_pitch: 0.3594, l_knee: 0.6934, l_ankle_pitch: 0.3546, l_ankle_roll: 0.0396, r_hip_yaw: 0.024, r_hip_roll: 0.0553, r_hip_pitch: 0.373, r_knee: 0.691, r_ankle_pitch: 0.3386,
    r_ankle_roll: -0.0569}
- beat: 0.5
  pose: {head_pan: -0.043, head_tilt: -0.1972, l_shoulder_pitch: 0.9211, l_shoulder_roll: 0.5885, l_elbow: 1.054, r_shoulder_pitch: 1.5639, r_shoulder_roll: -0.3066, r_elbow: 2.025, l_hip_yaw: 0.0031, l_hip_roll: -0.045,
    l_hip_pitch: 0.3625, l_knee: 0.6895, l_ankle_pitch: 0.3489, l_ankle_roll: 0.0407, r_hip_yaw: 0.0052, r_hip_roll: 0.0516, r_hip_pitch: 0.3728, r_knee: 0.6939, r_ankle_pitch: 0.343, r_ankle_roll: -0.0559}
- beat: 0.625
  pose: {head_pan: -0.044, head_tilt: -0.1975, l_shoulder_pitch: 0.9227, l_shoulder_roll: 0.5922, l_elbow: 1.0523, r_shoulder_pitch: 1.5648, r_shoulder_roll: -0.3078, r_elbow: 2.0264, l_hip_yaw: -0.0082,
    l_hip_roll: -0.0478, l_hip_pitch: 0.3708, l_knee: 0.685, l_ankle_pitch: 0.3418, l_ankle_roll: 0.0414, r_hip_yaw: -0.0055, r_hip_roll: 0.0488, r_hip_pitch: 0.3797, r_knee: 0.6943, r_ankle_pitch: 0.3422,
    r_ankle_roll: -0.0552}
- beat: 0.75
  pose: {head_pan: -0.0449, head_tilt: -0.1988, l_shoulder_pitch: 0.928, l_shoulder_roll: 0.5935, l_elbow: 1.051, r_shoulder_pitch: 1.5648, r_shoulder_roll: -0.3086, r_elbow: 2.0241, l_hip_yaw: -0.0149,
    l_hip_roll: -0.0472, l_hip_pitch: 0.3762, l_knee: 0.684, l_ankle_pitch: 0.3385, l_ankle_roll: 0.0411, r_hip_yaw: -0.012, r_hip_roll: 0.0493, r_hip_pitch: 0.3826, r_knee: 0.693, r_ankle_pitch: 0.3412,
    r_ankle_roll: -0.0554}
- beat: 0.875
  pose: {head_pan: -0.045, head_tilt: -0.1996, l_shoulder_pitch: 0.9286, l_shoulder_roll: 0.5923, l_elbow: 1.0529, r_shoulder_pitch: 1.5646, r_shoulder_roll: -0.3093, r_elbow: 2.0226, l_hip_yaw: -0.0191,
    l_hip_roll: -0.0471, l_hip_pitch: 0.378, l_knee: 0.6835, l_ankle_pitch: 0.3371, l_ankle_roll: 0.041, r_hip_yaw: -0.0161, r_hip_roll: 0.0494, r_hip_pitch: 0.383, r_knee: 0.6928, r_ankle_pitch: 0.3414,
    r_ankle_roll: -0.0555}
- beat: 1
  pose: {head_pan: -0.045, head_tilt: -0.1998, l_shoulder_pitch: 0.9276, l_shoulder_roll: 0.5912, l_elbow: 1.0551, r_shoulder_pitch: 1.5642, r_shoulder_roll: -0.3096, r_elbow: 2.0218, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0474, l_hip_pitch: 0.3785, l_knee: 0.6831, l_ankle_pitch: 0.3364, l_ankle_roll: 0.0411, r_hip_yaw: -0.0185, r_hip_roll: 0.049, r_hip_pitch: 0.383, r_knee: 0.6931, r_ankle_pitch: 0.3419,
    r_ankle_roll: -0.0554}
- beat: 1.125
  pose: {head_pan: -0.0449, head_tilt: -0.1999, l_shoulder_pitch: 0.9262, l_shoulder_roll: 0.59, l_elbow: 1.0574, r_shoulder_pitch: 1.5637, r_shoulder_roll: -0.3097, r_elbow: 2.021, l_hip_yaw: -0.0239,
    l_hip_roll: -0.0479, l_hip_pitch: 0.3788, l_knee: 0.6826, l_ankle_pitch: 0.3357, l_ankle_roll: 0.0413, r_hip_yaw: -0.0208, r_hip_roll: 0.0485, r_hip_pitch: 0.383, r_knee: 0.6935, r_ankle_pitch: 0.3424,
    r_ankle_roll: -0.0552}
- beat: 1.25
  pose: {head_pan: -0.0448, head_tilt: -0.1997, l_shoulder_pitch: 0.9237, l_shoulder_roll: 0.5884, l_elbow: 1.0606, r_shoulder_pitch: 1.5618, r_shoulder_roll: -0.309, r_elbow: 2.0192, l_hip_yaw: -0.0271,
    l_hip_roll: -0.049, l_hip_pitch: 0.3792, l_knee: 0.6816, l_ankle_pitch: 0.3345, l_ankle_roll: 0.0416, r_hip_yaw: -0.024, r_hip_roll: 0.0474, r_hip_pitch: 0.3831, r_knee: 0.6944, r_ankle_pitch: 0.3434,
    r_ankle_roll: -0.0548}
- beat: 1.375
  pose: {head_pan: -0.0448, head_tilt: -0.1993, l_shoulder_pitch: 0.9216, l_shoulder_roll: 0.586, l_elbow: 1.0617, r_shoulder_pitch: 1.556, r_shoulder_roll: -0.3062, r_elbow: 2.0144, l_hip_yaw: -0.0305,
    l_hip_roll: -0.0505, l_hip_pitch: 0.3797, l_knee: 0.6802, l_ankle_pitch: 0.333, l_ankle_roll: 0.0421, r_hip_yaw: -0.0274, r_hip_roll: 0.0459, r_hip_pitch: 0.3837, r_knee: 0.6956, r_ankle_pitch: 0.3443,
    r_ankle_roll: -0.0543}
- beat: 1.5
  pose: {head_pan: -0.0449, head_tilt: -0.1991, l_shoulder_pitch: 0.9214, l_shoulder_roll: 0.5804, l_elbow: 1.0579, r_shoulder_pitch: 1.5477, r_shoulder_roll: -0.3031, r_elbow: 2.0052, l_hip_yaw: -0.0327,
    l_hip_roll: -0.0513, l_hip_pitch: 0.3801, l_knee: 0.6795, l_ankle_pitch: 0.3319, l_ankle_roll: 0.0424, r_hip_yaw: -0.0296, r_hip_roll: 0.045, r_hip_pitch: 0.384, r_knee: 0.6963, r_ankle_pitch: 0.3448,
    r_ankle_roll: -0.054}
- beat: 1.625
  pose: {head_pan: -0.045, head_tilt: -0.1981, l_shoulder_pitch: 0.9185, l_shoulder_roll: 0.5723, l_elbow: 1.0546, r_shoulder_pitch: 1.5451, r_shoulder_roll: -0.3034, r_elbow: 1.9961, l_hip_yaw: -0.0338,
    l_hip_roll: -0.0504, l_hip_pitch: 0.3813, l_knee: 0.68, l_ankle_pitch: 0.3316, l_ankle_roll: 0.0422, r_hip_yaw: -0.0306, r_hip_roll: 0.0459, r_hip_pitch: 0.3842, r_knee: 0.6954, r_ankle_pitch: 0.3441,
    r_ankle_roll: -0.0542}
- beat: 1.75
  pose: {head_pan: -0.0456, head_tilt: -0.1961, l_shoulder_pitch: 0.9105, l_shoulder_roll: 0.5675, l_elbow: 1.0542, r_shoulder_pitch: 1.544, r_shoulder_roll: -0.3051, r_elbow: 1.9898, l_hip_yaw: -0.0332,
    l_hip_roll: -0.0485, l_hip_pitch: 0.3835, l_knee: 0.681, l_ankle_pitch: 0.3315, l_ankle_roll: 0.0416, r_hip_yaw: -0.0299, r_hip_roll: 0.0478, r_hip_pitch: 0.3852, r_knee: 0.6935, r_ankle_pitch: 0.3424,
    r_ankle_roll: -0.0547}
- beat: 1.875
  pose: {head_pan: -0.046, head_tilt: -0.1945, l_shoulder_pitch: 0.9024, l_shoulder_roll: 0.566, l_elbow: 1.0539, r_shoulder_pitch: 1.5421, r_shoulder_roll: -0.3056, r_elbow: 1.986, l_hip_yaw: -0.0319,
    l_hip_roll: -0.0472, l_hip_pitch: 0.3854, l_knee: 0.6815, l_ankle_pitch: 0.3314, l_ankle_roll: 0.0413, r_hip_yaw: -0.0285, r_hip_roll: 0.0491, r_hip_pitch: 0.3865, r_knee: 0.692, r_ankle_pitch: 0.3408,
    r_ankle_roll: -0.0551}
- beat: 2
  pose: {head_pan: -0.0463, head_tilt: -0.1937, l_shoulder_pitch: 0.8973, l_shoulder_roll: 0.5656, l_elbow: 1.0528, r_shoulder_pitch: 1.5409, r_shoulder_roll: -0.3056, r_elbow: 1.9838, l_hip_yaw: -0.031,
    l_hip_roll: -0.0464, l_hip_pitch: 0.3866, l_knee: 0.6818, l_ankle_pitch: 0.3313, l_ankle_roll: 0.041, r_hip_yaw: -0.0275, r_hip_roll: 0.0499, r_hip_pitch: 0.3875, r_knee: 0.6911, r_ankle_pitch: 0.3397,
    r_ankle_roll: -0.0554}
- beat: 2.125
  pose: {head_pan: -0.0466, head_tilt: -0.193, l_shoulder_pitch: 0.8922, l_shoulder_roll: 0.5655, l_elbow: 1.0511, r_shoulder_pitch: 1.5397, r_shoulder_roll: -0.3054, r_elbow: 1.9817, l_hip_yaw: -0.0299,
    l_hip_roll: -0.0456, l_hip_pitch: 0.3879, l_knee: 0.6822, l_ankle_pitch: 0.3312, l_ankle_roll: 0.0407, r_hip_yaw: -0.0264, r_hip_roll: 0.0507, r_hip_pitch: 0.3884, r_knee: 0.6901, r_ankle_pitch: 0.3386,
    r_ankle_roll: -0.0557}
- beat: 2.25
  pose: {head_pan: -0.047, head_tilt: -0.1926, l_shoulder_pitch: 0.8861, l_shoulder_roll: 0.5659, l_elbow: 1.046, r_shoulder_pitch: 1.5398, r_shoulder_roll: -0.3049, r_elbow: 1.979, l_hip_yaw: -0.0281,
    l_hip_roll: -0.0441, l_hip_pitch: 0.39, l_knee: 0.6828, l_ankle_pitch: 0.3312, l_ankle_roll: 0.0402, r_hip_yaw: -0.0244, r_hip_roll: 0.0522, r_hip_pitch: 0.39, r_knee: 0.6884, r_ankle_pitch: 0.3367,
    r_ankle_roll: -0.0562}
- beat: 2.375
  pose: {head_pan: -0.0477, head_tilt: -0.1932, l_shoulder_pitch: 0.8828, l_shoulder_roll: 0.5672, l_elbow: 1.0381, r_shoulder_pitch: 1.5454, r_shoulder_roll: -0.3034, r_elbow: 1.9773, l_hip_yaw: -0.0252,
    l_hip_roll: -0.0416, l_hip_pitch: 0.3933, l_knee: 0.6839, l_ankle_pitch: 0.3311, l_ankle_roll: 0.0394, r_hip_yaw: -0.0212, r_hip_roll: 0.0548, r_hip_pitch: 0.3924, r_knee: 0.6856, r_ankle_pitch: 0.3337,
    r_ankle_roll: -0.0571}
- beat: 2.5
  pose: {head_pan: -0.0479, head_tilt: -0.1943, l_shoulder_pitch: 0.8878, l_shoulder_roll: 0.57, l_elbow: 1.0383, r_shoulder_pitch: 1.5576, r_shoulder_roll: -0.3008, r_elbow: 1.9799, l_hip_yaw: -0.0228,
    l_hip_roll: -0.039, l_hip_pitch: 0.397, l_knee: 0.6849, l_ankle_pitch: 0.3308, l_ankle_roll: 0.0384, r_hip_yaw: -0.0187, r_hip_roll: 0.0573, r_hip_pitch: 0.3951, r_knee: 0.6828, r_ankle_pitch: 0.3307,
    r_ankle_roll: -0.058}
- beat: 2.625
  pose: {head_pan: -0.0474, head_tilt: -0.1944, l_shoulder_pitch: 0.8976, l_shoulder_roll: 0.5727, l_elbow: 1.0451, r_shoulder_pitch: 1.5652, r_shoulder_roll: -0.2999, r_elbow: 1.9837, l_hip_yaw: -0.0233,
    l_hip_roll: -0.0383, l_hip_pitch: 0.3996, l_knee: 0.6847, l_ankle_pitch: 0.3298, l_ankle_roll: 0.0381, r_hip_yaw: -0.019, r_hip_roll: 0.058, r_hip_pitch: 0.3971, r_knee: 0.6816, r_ankle_pitch: 0.3293,
    r_ankle_roll: -0.0583}
- beat: 2.75
  pose: {head_pan: -0.0468, head_tilt: -0.1941, l_shoulder_pitch: 0.9051, l_shoulder_roll: 0.5739, l_elbow: 1.0493, r_shoulder_pitch: 1.5666, r_shoulder_roll: -0.3006, r_elbow: 1.9855, l_hip_yaw: -0.0252,
    l_hip_roll: -0.0388, l_hip_pitch: 0.4006, l_knee: 0.6839, l_ankle_pitch: 0.3286, l_ankle_roll: 0.0383, r_hip_yaw: -0.0208, r_hip_roll: 0.0575, r_hip_pitch: 0.398, r_knee: 0.6819, r_ankle_pitch: 0.3294,
    r_ankle_roll: -0.0581}
- beat: 2.875
  pose: {head_pan: -0.0464, head_tilt: -0.1942, l_shoulder_pitch: 0.9081, l_shoulder_roll: 0.5746, l_elbow: 1.0508, r_shoulder_pitch: 1.5665, r_shoulder_roll: -0.3013, r_elbow: 1.9857, l_hip_yaw: -0.0266,
    l_hip_roll: -0.0394, l_hip_pitch: 0.4007, l_knee: 0.6833, l_ankle_pitch: 0.3281, l_ankle_roll: 0.0385, r_hip_yaw: -0.0222, r_hip_roll: 0.0569, r_hip_pitch: 0.3982, r_knee: 0.6824, r_ankle_pitch: 0.3298,
    r_ankle_roll: -0.0579}
- beat: 3
  pose: {head_pan: -0.0462, head_tilt: -0.1944, l_shoulder_pitch: 0.9092, l_shoulder_roll: 0.5749, l_elbow: 1.0513, r_shoulder_pitch: 1.5664, r_shoulder_roll: -0.3016, r_elbow: 1.9855, l_hip_yaw: -0.0275,
    l_hip_roll: -0.0398, l_hip_pitch: 0.4007, l_knee: 0.683, l_ankle_pitch: 0.3278, l_ankle_roll: 0.0386, r_hip_yaw: -0.0231, r_hip_roll: 0.0565, r_hip_pitch: 0.3981, r_knee: 0.6828, r_ankle_pitch: 0.3302,
    r_ankle_roll: -0.0578}
- beat: 3.125
  pose: {head_pan: -0.0461, head_tilt: -0.1947, l_shoulder_pitch: 0.9095, l_shoulder_roll: 0.5753, l_elbow: 1.0515, r_shoulder_pitch: 1.5661, r_shoulder_roll: -0.3021, r_elbow: 1.9852, l_hip_yaw: -0.0284,
    l_hip_roll: -0.0401, l_hip_pitch: 0.4005, l_knee: 0.6827, l_ankle_pitch: 0.3276, l_ankle_roll: 0.0387, r_hip_yaw: -0.0241, r_hip_roll: 0.0562, r_hip_pitch: 0.3979, r_knee: 0.6832, r_ankle_pitch: 0.3306,
    r_ankle_roll: -0.0577}
- beat: 3.25
  pose: {head_pan: -0.0461, head_tilt: -0.1953, l_shoulder_pitch: 0.909, l_shoulder_roll: 0.5756, l_elbow: 1.0516, r_shoulder_pitch: 1.5656, r_shoulder_roll: -0.3029, r_elbow: 1.9846, l_hip_yaw: -0.03,
    l_hip_roll: -0.0407, l_hip_pitch: 0.4001, l_knee: 0.6823, l_ankle_pitch: 0.3273, l_ankle_roll: 0.0388, r_hip_yaw: -0.0256, r_hip_roll: 0.0556, r_hip_pitch: 0.3975, r_knee: 0.6838, r_ankle_pitch: 0.3314,
    r_ankle_roll: -0.0575}
- beat: 3.375
  pose: {head_pan: -0.0464, head_tilt: -0.1959, l_shoulder_pitch: 0.9057, l_shoulder_roll: 0.5752, l_elbow: 1.0516, r_shoulder_pitch: 1.5636, r_shoulder_roll: -0.3044, r_elbow: 1.9836, l_hip_yaw: -0.0323,
    l_hip_roll: -0.0412, l_hip_pitch: 0.3998, l_knee: 0.6819, l_ankle_pitch: 0.3268, l_ankle_roll: 0.039, r_hip_yaw: -0.028, r_hip_roll: 0.055, r_hip_pitch: 0.3969, r_knee: 0.6845, r_ankle_pitch: 0.3323,
    r_ankle_roll: -0.0573}
- beat: 3.5
  pose: {head_pan: -0.047, head_tilt: -0.196, l_shoulder_pitch: 0.8983, l_shoulder_roll: 0.572, l_elbow: 1.0505, r_shoulder_pitch: 1.5573, r_shoulder_roll: -0.3051, r_elbow: 1.9814, l_hip_yaw: -0.0345,
    l_hip_roll: -0.0414, l_hip_pitch: 0.4001, l_knee: 0.6816, l_ankle_pitch: 0.3263, l_ankle_roll: 0.0391, r_hip_yaw: -0.0301, r_hip_roll: 0.0548, r_hip_pitch: 0.3967, r_knee: 0.6847, r_ankle_pitch: 0.3328,
    r_ankle_roll: -0.0572}
- beat: 3.625
  pose: {head_pan: -0.0481, head_tilt: -0.195, l_shoulder_pitch: 0.8833, l_shoulder_roll: 0.5595, l_elbow: 1.0495, r_shoulder_pitch: 1.5376, r_shoulder_roll: -0.3039, r_elbow: 1.9764, l_hip_yaw: -0.0343,
    l_hip_roll: -0.0406, l_hip_pitch: 0.4016, l_knee: 0.6821, l_ankle_pitch: 0.3259, l_ankle_roll: 0.039, r_hip_yaw: -0.0299, r_hip_roll: 0.0556, r_hip_pitch: 0.3975, r_knee: 0.6837, r_ankle_pitch: 0.3317,
    r_ankle_roll: -0.0573}
- beat: 3.75
  pose: {head_pan: -0.0497, head_tilt: -0.1922, l_shoulder_pitch: 0.8629, l_shoulder_roll: 0.5376, l_elbow: 1.0504, r_shoulder_pitch: 1.5046, r_shoulder_roll: -0.3053, r_elbow: 1.972, l_hip_yaw: -0.0329,
    l_hip_roll: -0.039, l_hip_pitch: 0.4039, l_knee: 0.6831, l_ankle_pitch: 0.3258, l_ankle_roll: 0.0389, r_hip_yaw: -0.0284, r_hip_roll: 0.0572, r_hip_pitch: 0.3988, r_knee: 0.6818, r_ankle_pitch: 0.3296,
    r_ankle_roll: -0.0575}
- beat: 3.875
  pose: {head_pan: -0.051, head_tilt: -0.1889, l_shoulder_pitch: 0.8447, l_shoulder_roll: 0.5171, l_elbow: 1.0507, r_shoulder_pitch: 1.4719, r_shoulder_roll: -0.3088, r_elbow: 1.9691, l_hip_yaw: -0.0316,
    l_hip_roll: -0.0377, l_hip_pitch: 0.406, l_knee: 0.684, l_ankle_pitch: 0.3257, l_ankle_roll: 0.0388, r_hip_yaw: -0.027, r_hip_roll: 0.0585, r_hip_pitch: 0.4, r_knee: 0.6801, r_ankle_pitch: 0.3277, r_ankle_roll: -0.0575}
- beat: 4
  pose: {head_pan: -0.0519, head_tilt: -0.1867, l_shoulder_pitch: 0.8319, l_shoulder_roll: 0.5033, l_elbow: 1.0504, r_shoulder_pitch: 1.4487, r_shoulder_roll: -0.3118, r_elbow: 1.967, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0369, l_hip_pitch: 0.4073, l_knee: 0.6846, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0388, r_hip_yaw: -0.026, r_hip_roll: 0.0593, r_hip_pitch: 0.4009, r_knee: 0.6789, r_ankle_pitch: 0.3265,
    r_ankle_roll: -0.0575}
- beat: 4.125
  pose: {head_pan: -0.0529, head_tilt: -0.1842, l_shoulder_pitch: 0.8168, l_shoulder_roll: 0.4882, l_elbow: 1.0493, r_shoulder_pitch: 1.4214, r_shoulder_roll: -0.3155, r_elbow: 1.964, l_hip_yaw: -0.0294,
    l_hip_roll: -0.0361, l_hip_pitch: 0.4088, l_knee: 0.6852, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0389, r_hip_yaw: -0.0247, r_hip_roll: 0.0601, r_hip_pitch: 0.4019, r_knee: 0.6777, r_ankle_pitch: 0.3251,
    r_ankle_roll: -0.0575}
- beat: 4.25
  pose: {head_pan: -0.0548, head_tilt: -0.1801, l_shoulder_pitch: 0.7872, l_shoulder_roll: 0.461, l_elbow: 1.0464, r_shoulder_pitch: 1.3688, r_shoulder_roll: -0.3223, r_elbow: 1.9564, l_hip_yaw: -0.0266,
    l_hip_roll: -0.0348, l_hip_pitch: 0.4114, l_knee: 0.6862, l_ankle_pitch: 0.3256, l_ankle_roll: 0.039, r_hip_yaw: -0.0217, r_hip_roll: 0.0614, r_hip_pitch: 0.4039, r_knee: 0.6756, r_ankle_pitch: 0.3225,
    r_ankle_roll: -0.0573}
- beat: 4.375
  pose: {head_pan: -0.0581, head_tilt: -0.1756, l_shoulder_pitch: 0.7266, l_shoulder_roll: 0.417, l_elbow: 1.0402, r_shoulder_pitch: 1.2655, r_shoulder_roll: -0.3312, r_elbow: 1.9299, l_hip_yaw: -0.0187,
    l_hip_roll: -0.033, l_hip_pitch: 0.4152, l_knee: 0.6878, l_ankle_pitch: 0.3263, l_ankle_roll: 0.0395, r_hip_yaw: -0.0136, r_hip_roll: 0.0632, r_hip_pitch: 0.4079, r_knee: 0.6718, r_ankle_pitch: 0.3177,
    r_ankle_roll: -0.0569}
- beat: 4.5
  pose: {head_pan: -0.0629, head_tilt: -0.175, l_shoulder_pitch: 0.6251, l_shoulder_roll: 0.3697, l_elbow: 1.0336, r_shoulder_pitch: 1.1177, r_shoulder_roll: -0.3319, r_elbow: 1.8711, l_hip_yaw: 0.0011,
    l_hip_roll: -0.0307, l_hip_pitch: 0.4202, l_knee: 0.6902, l_ankle_pitch: 0.3289, l_ankle_roll: 0.0401, r_hip_yaw: 0.0068, r_hip_roll: 0.0654, r_hip_pitch: 0.4156, r_knee: 0.6657, r_ankle_pitch: 0.3091,
    r_ankle_roll: -0.0563}
- beat: 4.625
  pose: {head_pan: -0.0671, head_tilt: -0.1781, l_shoulder_pitch: 0.5077, l_shoulder_roll: 0.3305, l_elbow: 1.0178, r_shoulder_pitch: 0.9945, r_shoulder_roll: -0.3374, r_elbow: 1.8243, l_hip_yaw: 0.0301,
    l_hip_roll: -0.0289, l_hip_pitch: 0.4251, l_knee: 0.6927, l_ankle_pitch: 0.3337, l_ankle_roll: 0.0408, r_hip_yaw: 0.0365, r_hip_roll: 0.0669, r_hip_pitch: 0.4259, r_knee: 0.6583, r_ankle_pitch: 0.2986,
    r_ankle_roll: -0.0553}
- beat: 4.75
  pose: {head_pan: -0.0695, head_tilt: -0.1787, l_shoulder_pitch: 0.4262, l_shoulder_roll: 0.2953, l_elbow: 0.9836, r_shoulder_pitch: 0.912, r_shoulder_roll: -0.3636, r_elbow: 1.8051, l_hip_yaw: 0.0521,
    l_hip_roll: -0.028, l_hip_pitch: 0.4299, l_knee: 0.6945, l_ankle_pitch: 0.3373, l_ankle_roll: 0.0417, r_hip_yaw: 0.0591, r_hip_roll: 0.0675, r_hip_pitch: 0.4345, r_knee: 0.652, r_ankle_pitch: 0.2904,
    r_ankle_roll: -0.054}
- beat: 4.875
  pose: {head_pan: -0.071, head_tilt: -0.1777, l_shoulder_pitch: 0.3841, l_shoulder_roll: 0.2697, l_elbow: 0.9532, r_shoulder_pitch: 0.8638, r_shoulder_roll: -0.3869, r_elbow: 1.7963, l_hip_yaw: 0.0649,
    l_hip_roll: -0.0274, l_hip_pitch: 0.4337, l_knee: 0.6956, l_ankle_pitch: 0.3393, l_ankle_roll: 0.0423, r_hip_yaw: 0.0722, r_hip_roll: 0.0677, r_hip_pitch: 0.4401, r_knee: 0.6478, r_ankle_pitch: 0.2852,
    r_ankle_roll: -0.0531}
- beat: 5
  pose: {head_pan: -0.0719, head_tilt: -0.1769, l_shoulder_pitch: 0.3637, l_shoulder_roll: 0.2538, l_elbow: 0.9327, r_shoulder_pitch: 0.8389, r_shoulder_roll: -0.4012, r_elbow: 1.7914, l_hip_yaw: 0.0723,
    l_hip_roll: -0.0271, l_hip_pitch: 0.4362, l_knee: 0.6963, l_ankle_pitch: 0.3403, l_ankle_roll: 0.0427, r_hip_yaw: 0.0799, r_hip_roll: 0.0677, r_hip_pitch: 0.4437, r_knee: 0.6452, r_ankle_pitch: 0.282,
    r_ankle_roll: -0.0524}
- beat: 5.125
  pose: {head_pan: -0.0726, head_tilt: -0.1761, l_shoulder_pitch: 0.3455, l_shoulder_roll: 0.2383, l_elbow: 0.9115, r_shoulder_pitch: 0.8165, r_shoulder_roll: -0.415, r_elbow: 1.7868, l_hip_yaw: 0.0797,
    l_hip_roll: -0.027, l_hip_pitch: 0.4388, l_knee: 0.6969, l_ankle_pitch: 0.3413, l_ankle_roll: 0.0432, r_hip_yaw: 0.0876, r_hip_roll: 0.0676, r_hip_pitch: 0.4473, r_knee: 0.6427, r_ankle_pitch: 0.2788,
    r_ankle_roll: -0.0518}
- beat: 5.25
  pose: {head_pan: -0.0732, head_tilt: -0.1753, l_shoulder_pitch: 0.321, l_shoulder_roll: 0.2143, l_elbow: 0.8745, r_shoulder_pitch: 0.7867, r_shoulder_roll: -0.4363, r_elbow: 1.7802, l_hip_yaw: 0.0924,
    l_hip_roll: -0.0271, l_hip_pitch: 0.4433, l_knee: 0.6976, l_ankle_pitch: 0.3426, l_ankle_roll: 0.0439, r_hip_yaw: 0.1008, r_hip_roll: 0.067, r_hip_pitch: 0.4539, r_knee: 0.6385, r_ankle_pitch: 0.2731,
    r_ankle_roll: -0.0506}
- beat: 5.375
  pose: {head_pan: -0.0724, head_tilt: -0.1752, l_shoulder_pitch: 0.297, l_shoulder_roll: 0.1863, l_elbow: 0.8204, r_shoulder_pitch: 0.7613, r_shoulder_roll: -0.4643, r_elbow: 1.7767, l_hip_yaw: 0.1116,
    l_hip_roll: -0.0282, l_hip_pitch: 0.4513, l_knee: 0.6981, l_ankle_pitch: 0.3436, l_ankle_roll: 0.0451, r_hip_yaw: 0.1206, r_hip_roll: 0.0652, r_hip_pitch: 0.4652, r_knee: 0.6323, r_ankle_pitch: 0.264,
    r_ankle_roll: -0.0486}
- beat: 5.5
  pose: {head_pan: -0.0691, head_tilt: -0.1752, l_shoulder_pitch: 0.2886, l_shoulder_roll: 0.1692, l_elbow: 0.7796, r_shoulder_pitch: 0.762, r_shoulder_roll: -0.4919, r_elbow: 1.7853, l_hip_yaw: 0.1287,
    l_hip_roll: -0.0304, l_hip_pitch: 0.4631, l_knee: 0.6972, l_ankle_pitch: 0.3418, l_ankle_roll: 0.0464, r_hip_yaw: 0.1387, r_hip_roll: 0.062, r_hip_pitch: 0.4801, r_knee: 0.6253, r_ankle_pitch: 0.2531,
    r_ankle_roll: -0.0465}
- beat: 5.625
  pose: {head_pan: -0.0659, head_tilt: -0.173, l_shoulder_pitch: 0.3027, l_shoulder_roll: 0.1621, l_elbow: 0.7699, r_shoulder_pitch: 0.777, r_shoulder_roll: -0.5142, r_elbow: 1.7972, l_hip_yaw: 0.1321,
    l_hip_roll: -0.031, l_hip_pitch: 0.4768, l_knee: 0.6962, l_ankle_pitch: 0.337, l_ankle_roll: 0.047, r_hip_yaw: 0.143, r_hip_roll: 0.0611, r_hip_pitch: 0.4924, r_knee: 0.6193, r_ankle_pitch: 0.2446,
    r_ankle_roll: -0.0458}
- beat: 5.75
  pose: {head_pan: -0.064, head_tilt: -0.1705, l_shoulder_pitch: 0.3256, l_shoulder_roll: 0.1574, l_elbow: 0.7657, r_shoulder_pitch: 0.7837, r_shoulder_roll: -0.5269, r_elbow: 1.8033, l_hip_yaw: 0.1268,
    l_hip_roll: -0.0282, l_hip_pitch: 0.4858, l_knee: 0.6973, l_ankle_pitch: 0.3337, l_ankle_roll: 0.0464, r_hip_yaw: 0.1382, r_hip_roll: 0.0641, r_hip_pitch: 0.4968, r_knee: 0.6151, r_ankle_pitch: 0.2407,
    r_ankle_roll: -0.0466}
- beat: 5.875
  pose: {head_pan: -0.0629, head_tilt: -0.1696, l_shoulder_pitch: 0.3397, l_shoulder_roll: 0.1542, l_elbow: 0.7617, r_shoulder_pitch: 0.7822, r_shoulder_roll: -0.5311, r_elbow: 1.8045, l_hip_yaw: 0.122,
    l_hip_roll: -0.0245, l_hip_pitch: 0.4896, l_knee: 0.6997, l_ankle_pitch: 0.3332, l_ankle_roll: 0.0453, r_hip_yaw: 0.1335, r_hip_roll: 0.068, r_hip_pitch: 0.4963, r_knee: 0.6126, r_ankle_pitch: 0.2396,
    r_ankle_roll: -0.0479}
- beat: 6
  pose: {head_pan: -0.0622, head_tilt: -0.1694, l_shoulder_pitch: 0.3458, l_shoulder_roll: 0.1524, l_elbow: 0.7603, r_shoulder_pitch: 0.7792, r_shoulder_roll: -0.5316, r_elbow: 1.804, l_hip_yaw: 0.1192,
    l_hip_roll: -0.0214, l_hip_pitch: 0.491, l_knee: 0.702, l_ankle_pitch: 0.3337, l_ankle_roll: 0.0443, r_hip_yaw: 0.1306, r_hip_roll: 0.0712, r_hip_pitch: 0.4947, r_knee: 0.611, r_ankle_pitch: 0.2394,
    r_ankle_roll: -0.049}
- beat: 6.125
  pose: {head_pan: -0.0615, head_tilt: -0.1693, l_shoulder_pitch: 0.3504, l_shoulder_roll: 0.1507, l_elbow: 0.7597, r_shoulder_pitch: 0.7753, r_shoulder_roll: -0.5312, r_elbow: 1.803, l_hip_yaw: 0.1163,
    l_hip_roll: -0.0177, l_hip_pitch: 0.4921, l_knee: 0.7047, l_ankle_pitch: 0.3347, l_ankle_roll: 0.0431, r_hip_yaw: 0.1277, r_hip_roll: 0.0749, r_hip_pitch: 0.4924, r_knee: 0.6093, r_ankle_pitch: 0.2393,
    r_ankle_roll: -0.0503}
- beat: 6.25
  pose: {head_pan: -0.0603, head_tilt: -0.1692, l_shoulder_pitch: 0.3529, l_shoulder_roll: 0.1492, l_elbow: 0.7621, r_shoulder_pitch: 0.768, r_shoulder_roll: -0.5278, r_elbow: 1.8003, l_hip_yaw: 0.1118,
    l_hip_roll: -0.0104, l_hip_pitch: 0.4933, l_knee: 0.7105, l_ankle_pitch: 0.3374, l_ankle_roll: 0.0406, r_hip_yaw: 0.123, r_hip_roll: 0.0825, r_hip_pitch: 0.4873, r_knee: 0.6062, r_ankle_pitch: 0.2395,
    r_ankle_roll: -0.0529}
- beat: 6.375
  pose: {head_pan: -0.0586, head_tilt: -0.1686, l_shoulder_pitch: 0.3516, l_shoulder_roll: 0.151, l_elbow: 0.7671, r_shoulder_pitch: 0.7594, r_shoulder_roll: -0.52, r_elbow: 1.7961, l_hip_yaw: 0.1041, l_hip_roll: 0.0026,
    l_hip_pitch: 0.4959, l_knee: 0.7207, l_ankle_pitch: 0.3421, l_ankle_roll: 0.0362, r_hip_yaw: 0.1151, r_hip_roll: 0.0956, r_hip_pitch: 0.4788, r_knee: 0.6005, r_ankle_pitch: 0.2396, r_ankle_roll: -0.0575}
- beat: 6.5
  pose: {head_pan: -0.0565, head_tilt: -0.1679, l_shoulder_pitch: 0.3487, l_shoulder_roll: 0.1576, l_elbow: 0.7676, r_shoulder_pitch: 0.7599, r_shoulder_roll: -0.5174, r_elbow: 1.7971, l_hip_yaw: 0.0906,
    l_hip_roll: 0.0166, l_hip_pitch: 0.4995, l_knee: 0.7309, l_ankle_pitch: 0.3458, l_ankle_roll: 0.0313, r_hip_yaw: 0.1014, r_hip_roll: 0.1099, r_hip_pitch: 0.4694, r_knee: 0.5952, r_ankle_pitch: 0.2409,
    r_ankle_roll: -0.0627}
- beat: 6.625
  pose: {head_pan: -0.0546, head_tilt: -0.1669, l_shoulder_pitch: 0.3455, l_shoulder_roll: 0.1658, l_elbow: 0.7761, r_shoulder_pitch: 0.774, r_shoulder_roll: -0.5256, r_elbow: 1.8063, l_hip_yaw: 0.073,
    l_hip_roll: 0.0245, l_hip_pitch: 0.5015, l_knee: 0.7352, l_ankle_pitch: 0.3458, l_ankle_roll: 0.0284, r_hip_yaw: 0.0836, r_hip_roll: 0.1183, r_hip_pitch: 0.4621, r_knee: 0.5938, r_ankle_pitch: 0.2445,
    r_ankle_roll: -0.0659}
- beat: 6.75
  pose: {head_pan: -0.0538, head_tilt: -0.1666, l_shoulder_pitch: 0.3474, l_shoulder_roll: 0.1735, l_elbow: 0.791, r_shoulder_pitch: 0.783, r_shoulder_roll: -0.5309, r_elbow: 1.8091, l_hip_yaw: 0.0565,
    l_hip_roll: 0.0289, l_hip_pitch: 0.5045, l_knee: 0.7362, l_ankle_pitch: 0.3432, l_ankle_roll: 0.0267, r_hip_yaw: 0.0671, r_hip_roll: 0.1229, r_hip_pitch: 0.4585, r_knee: 0.5935, r_ankle_pitch: 0.2473,
    r_ankle_roll: -0.0679}
- beat: 6.875
  pose: {head_pan: -0.0535, head_tilt: -0.1667, l_shoulder_pitch: 0.3502, l_shoulder_roll: 0.1777, l_elbow: 0.801, r_shoulder_pitch: 0.7853, r_shoulder_roll: -0.533, r_elbow: 1.8084, l_hip_yaw: 0.0452,
    l_hip_roll: 0.0312, l_hip_pitch: 0.5071, l_knee: 0.7362, l_ankle_pitch: 0.3408, l_ankle_roll: 0.0258, r_hip_yaw: 0.0558, r_hip_roll: 0.1254, r_hip_pitch: 0.457, r_knee: 0.5934, r_ankle_pitch: 0.249,
    r_ankle_roll: -0.069}
- beat: 7
  pose: {head_pan: -0.0534, head_tilt: -0.1668, l_shoulder_pitch: 0.3522, l_shoulder_roll: 0.1799, l_elbow: 0.806, r_shoulder_pitch: 0.7861, r_shoulder_roll: -0.534, r_elbow: 1.8079, l_hip_yaw: 0.0383,
    l_hip_roll: 0.0324, l_hip_pitch: 0.5087, l_knee: 0.736, l_ankle_pitch: 0.3392, l_ankle_roll: 0.0253, r_hip_yaw: 0.0489, r_hip_roll: 0.1267, r_hip_pitch: 0.4562, r_knee: 0.5934, r_ankle_pitch: 0.25,
    r_ankle_roll: -0.0696}
- beat: 7.125
  pose: {head_pan: -0.0533, head_tilt: -0.1668, l_shoulder_pitch: 0.3543, l_shoulder_roll: 0.1818, l_elbow: 0.8099, r_shoulder_pitch: 0.7864, r_shoulder_roll: -0.5348, r_elbow: 1.8073, l_hip_yaw: 0.0312,
    l_hip_roll: 0.0335, l_hip_pitch: 0.5102, l_knee: 0.7356, l_ankle_pitch: 0.3375, l_ankle_roll: 0.0248, r_hip_yaw: 0.0419, r_hip_roll: 0.1278, r_hip_pitch: 0.4555, r_knee: 0.5936, r_ankle_pitch: 0.2511,
    r_ankle_roll: -0.0701}
- beat: 7.25
  pose: {head_pan: -0.0532, head_tilt: -0.1664, l_shoulder_pitch: 0.3582, l_shoulder_roll: 0.1845, l_elbow: 0.8138, r_shoulder_pitch: 0.7867, r_shoulder_roll: -0.5358, r_elbow: 1.8067, l_hip_yaw: 0.0192,
    l_hip_roll: 0.0349, l_hip_pitch: 0.5125, l_knee: 0.7345, l_ankle_pitch: 0.3345, l_ankle_roll: 0.0242, r_hip_yaw: 0.0299, r_hip_roll: 0.1293, r_hip_pitch: 0.4542, r_knee: 0.5941, r_ankle_pitch: 0.2532,
    r_ankle_roll: -0.0709}
- beat: 7.375
  pose: {head_pan: -0.0527, head_tilt: -0.1652, l_shoulder_pitch: 0.3644, l_shoulder_roll: 0.1859, l_elbow: 0.8178, r_shoulder_pitch: 0.7865, r_shoulder_roll: -0.5376, r_elbow: 1.8083, l_hip_yaw: -0.0008,
    l_hip_roll: 0.0354, l_hip_pitch: 0.5148, l_knee: 0.7311, l_ankle_pitch: 0.3289, l_ankle_roll: 0.0237, r_hip_yaw: 0.0099, r_hip_roll: 0.1299, r_hip_pitch: 0.4523, r_knee: 0.5964, r_ankle_pitch: 0.2575,
    r_ankle_roll: -0.0713}
- beat: 7.5
  pose: {head_pan: -0.0513, head_tilt: -0.1634, l_shoulder_pitch: 0.3683, l_shoulder_roll: 0.1808, l_elbow: 0.8358, r_shoulder_pitch: 0.7849, r_shoulder_roll: -0.5431, r_elbow: 1.8151, l_hip_yaw: -0.027,
    l_hip_roll: 0.0315, l_hip_pitch: 0.5152, l_knee: 0.7229, l_ankle_pitch: 0.3201, l_ankle_roll: 0.0248, r_hip_yaw: -0.0162, r_hip_roll: 0.1259, r_hip_pitch: 0.4509, r_knee: 0.6025, r_ankle_pitch: 0.2648,
    r_ankle_roll: -0.0703}
- beat: 7.625
  pose: {head_pan: -0.0506, head_tilt: -0.1626, l_shoulder_pitch: 0.3709, l_shoulder_roll: 0.1699, l_elbow: 0.8591, r_shoulder_pitch: 0.7751, r_shoulder_roll: -0.5458, r_elbow: 1.8169, l_hip_yaw: -0.0506,
    l_hip_roll: 0.0242, l_hip_pitch: 0.5145, l_knee: 0.7121, l_ankle_pitch: 0.3104, l_ankle_roll: 0.0271, r_hip_yaw: -0.0399, r_hip_roll: 0.1186, r_hip_pitch: 0.4514, r_knee: 0.6102, r_ankle_pitch: 0.2723,
    r_ankle_roll: -0.0679}
- beat: 7.75
  pose: {head_pan: -0.0511, head_tilt: -0.1634, l_shoulder_pitch: 0.3742, l_shoulder_roll: 0.1591, l_elbow: 0.8654, r_shoulder_pitch: 0.7648, r_shoulder_roll: -0.5456, r_elbow: 1.8119, l_hip_yaw: -0.0655,
    l_hip_roll: 0.0176, l_hip_pitch: 0.5137, l_knee: 0.7034, l_ankle_pitch: 0.3031, l_ankle_roll: 0.0293, r_hip_yaw: -0.0547, r_hip_roll: 0.1119, r_hip_pitch: 0.4531, r_knee: 0.6164, r_ankle_pitch: 0.2774,
    r_ankle_roll: -0.0656}
- beat: 7.875
  pose: {head_pan: -0.0514, head_tilt: -0.1634, l_shoulder_pitch: 0.375, l_shoulder_roll: 0.1519, l_elbow: 0.8659, r_shoulder_pitch: 0.7615, r_shoulder_roll: -0.5468, r_elbow: 1.8095, l_hip_yaw: -0.0721,
    l_hip_roll: 0.013, l_hip_pitch: 0.5139, l_knee: 0.6977, l_ankle_pitch: 0.2985, l_ankle_roll: 0.0309, r_hip_yaw: -0.0612, r_hip_roll: 0.1072, r_hip_pitch: 0.4558, r_knee: 0.6201, r_ankle_pitch: 0.2796,
    r_ankle_roll: -0.0639}
- beat: 8
  pose: {head_pan: -0.0516, head_tilt: -0.1632, l_shoulder_pitch: 0.3744, l_shoulder_roll: 0.1479, l_elbow: 0.8666, r_shoulder_pitch: 0.7608, r_shoulder_roll: -0.5481, r_elbow: 1.8092, l_hip_yaw: -0.0752,
    l_hip_roll: 0.0103, l_hip_pitch: 0.5144, l_knee: 0.6944, l_ankle_pitch: 0.2958, l_ankle_roll: 0.0318, r_hip_yaw: -0.0642, r_hip_roll: 0.1044, r_hip_pitch: 0.458, r_knee: 0.622, r_ankle_pitch: 0.2805,
    r_ankle_roll: -0.0629}
- beat: 8.125
  pose: {head_pan: -0.0519, head_tilt: -0.1626, l_shoulder_pitch: 0.3722, l_shoulder_roll: 0.1451, l_elbow: 0.8683, r_shoulder_pitch: 0.7618, r_shoulder_roll: -0.55, r_elbow: 1.8108, l_hip_yaw: -0.0767,
    l_hip_roll: 0.008, l_hip_pitch: 0.5151, l_knee: 0.6915, l_ankle_pitch: 0.2936, l_ankle_roll: 0.0326, r_hip_yaw: -0.0656, r_hip_roll: 0.1021, r_hip_pitch: 0.4604, r_knee: 0.6233, r_ankle_pitch: 0.2808,
    r_ankle_roll: -0.0621}
- beat: 8.25
  pose: {head_pan: -0.0525, head_tilt: -0.1617, l_shoulder_pitch: 0.3678, l_shoulder_roll: 0.1422, l_elbow: 0.8713, r_shoulder_pitch: 0.7649, r_shoulder_roll: -0.5531, r_elbow: 1.8155, l_hip_yaw: -0.0778,
    l_hip_roll: 0.005, l_hip_pitch: 0.5166, l_knee: 0.6879, l_ankle_pitch: 0.2907, l_ankle_roll: 0.0337, r_hip_yaw: -0.0665, r_hip_roll: 0.0991, r_hip_pitch: 0.4641, r_knee: 0.6248, r_ankle_pitch: 0.2806,
    r_ankle_roll: -0.0611}
- beat: 8.375
  pose: {head_pan: -0.0542, head_tilt: -0.1611, l_shoulder_pitch: 0.3641, l_shoulder_roll: 0.1424, l_elbow: 0.8693, r_shoulder_pitch: 0.7721, r_shoulder_roll: -0.5568, r_elbow: 1.8239, l_hip_yaw: -0.0755,
    l_hip_roll: 0.0037, l_hip_pitch: 0.5182, l_knee: 0.6862, l_ankle_pitch: 0.2895, l_ankle_roll: 0.0342, r_hip_yaw: -0.064, r_hip_roll: 0.0978, r_hip_pitch: 0.4674, r_knee: 0.6246, r_ankle_pitch: 0.2793,
    r_ankle_roll: -0.0606}
- beat: 8.5
  pose: {head_pan: -0.0565, head_tilt: -0.1624, l_shoulder_pitch: 0.3624, l_shoulder_roll: 0.1447, l_elbow: 0.8578, r_shoulder_pitch: 0.7781, r_shoulder_roll: -0.5576, r_elbow: 1.8267, l_hip_yaw: -0.0678,
    l_hip_roll: 0.005, l_hip_pitch: 0.5157, l_knee: 0.6898, l_ankle_pitch: 0.2936, l_ankle_roll: 0.0339, r_hip_yaw: -0.0564, r_hip_roll: 0.0993, r_hip_pitch: 0.465, r_knee: 0.623, r_ankle_pitch: 0.2782,
    r_ankle_roll: -0.0611}
- beat: 8.625
  pose: {head_pan: -0.058, head_tilt: -0.1636, l_shoulder_pitch: 0.3471, l_shoulder_roll: 0.1488, l_elbow: 0.8568, r_shoulder_pitch: 0.7765, r_shoulder_roll: -0.5563, r_elbow: 1.8268, l_hip_yaw: -0.0554,
    l_hip_roll: 0.0075, l_hip_pitch: 0.506, l_knee: 0.6976, l_ankle_pitch: 0.3038, l_ankle_roll: 0.0333, r_hip_yaw: -0.0447, r_hip_roll: 0.1021, r_hip_pitch: 0.4549, r_knee: 0.6218, r_ankle_pitch: 0.2796,
    r_ankle_roll: -0.062}
- beat: 8.75
  pose: {head_pan: -0.0582, head_tilt: -0.164, l_shoulder_pitch: 0.3294, l_shoulder_roll: 0.1516, l_elbow: 0.86, r_shoulder_pitch: 0.7693, r_shoulder_roll: -0.5574, r_elbow: 1.8288, l_hip_yaw: -0.0455,
    l_hip_roll: 0.0078, l_hip_pitch: 0.4946, l_knee: 0.7033, l_ankle_pitch: 0.3129, l_ankle_roll: 0.0333, r_hip_yaw: -0.0356, r_hip_roll: 0.1027, r_hip_pitch: 0.4447, r_knee: 0.6229, r_ankle_pitch: 0.2829,
    r_ankle_roll: -0.0621}
- beat: 8.875
  pose: {head_pan: -0.0579, head_tilt: -0.1639, l_shoulder_pitch: 0.3228, l_shoulder_roll: 0.1516, l_elbow: 0.8583, r_shoulder_pitch: 0.7626, r_shoulder_roll: -0.5599, r_elbow: 1.8308, l_hip_yaw: -0.0411,
    l_hip_roll: 0.0066, l_hip_pitch: 0.4884, l_knee: 0.7048, l_ankle_pitch: 0.3167, l_ankle_roll: 0.0338, r_hip_yaw: -0.0315, r_hip_roll: 0.1016, r_hip_pitch: 0.4401, r_knee: 0.6245, r_ankle_pitch: 0.2851,
    r_ankle_roll: -0.0617}
- beat: 9
  pose: {head_pan: -0.0576, head_tilt: -0.1637, l_shoulder_pitch: 0.3216, l_shoulder_roll: 0.1512, l_elbow: 0.8553, r_shoulder_pitch: 0.7584, r_shoulder_roll: -0.5615, r_elbow: 1.8315, l_hip_yaw: -0.0394,
    l_hip_roll: 0.0055, l_hip_pitch: 0.4858, l_knee: 0.7048, l_ankle_pitch: 0.3178, l_ankle_roll: 0.0343, r_hip_yaw: -0.0299, r_hip_roll: 0.1005, r_hip_pitch: 0.4387, r_knee: 0.6255, r_ankle_pitch: 0.2861,
    r_ankle_roll: -0.0613}
- beat: 9.125
  pose: {head_pan: -0.0573, head_tilt: -0.1636, l_shoulder_pitch: 0.322, l_shoulder_roll: 0.1506, l_elbow: 0.8513, r_shoulder_pitch: 0.7546, r_shoulder_roll: -0.5625, r_elbow: 1.8316, l_hip_yaw: -0.0382,
    l_hip_roll: 0.0041, l_hip_pitch: 0.484, l_knee: 0.7043, l_ankle_pitch: 0.3182, l_ankle_roll: 0.0348, r_hip_yaw: -0.0288, r_hip_roll: 0.0992, r_hip_pitch: 0.4382, r_knee: 0.6266, r_ankle_pitch: 0.2868,
    r_ankle_roll: -0.0608}
- beat: 9.25
  pose: {head_pan: -0.0564, head_tilt: -0.1635, l_shoulder_pitch: 0.325, l_shoulder_roll: 0.1497, l_elbow: 0.8437, r_shoulder_pitch: 0.7499, r_shoulder_roll: -0.5634, r_elbow: 1.8305, l_hip_yaw: -0.0369,
    l_hip_roll: 0.001, l_hip_pitch: 0.4823, l_knee: 0.7021, l_ankle_pitch: 0.3175, l_ankle_roll: 0.0359, r_hip_yaw: -0.0276, r_hip_roll: 0.0962, r_hip_pitch: 0.4391, r_knee: 0.6286, r_ankle_pitch: 0.2876,
    r_ankle_roll: -0.0598}
- beat: 9.375
  pose: {head_pan: -0.055, head_tilt: -0.1633, l_shoulder_pitch: 0.3301, l_shoulder_roll: 0.1484, l_elbow: 0.835, r_shoulder_pitch: 0.7488, r_shoulder_roll: -0.5638, r_elbow: 1.8306, l_hip_yaw: -0.0362,
    l_hip_roll: -0.0059, l_hip_pitch: 0.481, l_knee: 0.6959, l_ankle_pitch: 0.314, l_ankle_roll: 0.0382, r_hip_yaw: -0.0267, r_hip_roll: 0.0893, r_hip_pitch: 0.4436, r_knee: 0.6328, r_ankle_pitch: 0.2887,
    r_ankle_roll: -0.0575}
- beat: 9.5
  pose: {head_pan: -0.0542, head_tilt: -0.1623, l_shoulder_pitch: 0.3327, l_shoulder_roll: 0.1492, l_elbow: 0.8331, r_shoulder_pitch: 0.7524, r_shoulder_roll: -0.5626, r_elbow: 1.8386, l_hip_yaw: -0.0363,
    l_hip_roll: -0.014, l_hip_pitch: 0.4801, l_knee: 0.6883, l_ankle_pitch: 0.3093, l_ankle_roll: 0.0409, r_hip_yaw: -0.0266, r_hip_roll: 0.0813, r_hip_pitch: 0.4492, r_knee: 0.6378, r_ankle_pitch: 0.2901,
    r_ankle_roll: -0.0549}
- beat: 9.625
  pose: {head_pan: -0.0546, head_tilt: -0.1628, l_shoulder_pitch: 0.3365, l_shoulder_roll: 0.1532, l_elbow: 0.8291, r_shoulder_pitch: 0.749, r_shoulder_roll: -0.5538, r_elbow: 1.84, l_hip_yaw: -0.0393,
    l_hip_roll: -0.0158, l_hip_pitch: 0.4798, l_knee: 0.6861, l_ankle_pitch: 0.3076, l_ankle_roll: 0.0412, r_hip_yaw: -0.0296, r_hip_roll: 0.0795, r_hip_pitch: 0.4499, r_knee: 0.6395, r_ankle_pitch: 0.2912,
    r_ankle_roll: -0.0546}
- beat: 9.75
  pose: {head_pan: -0.0552, head_tilt: -0.164, l_shoulder_pitch: 0.3397, l_shoulder_roll: 0.1555, l_elbow: 0.8249, r_shoulder_pitch: 0.744, r_shoulder_roll: -0.5482, r_elbow: 1.8385, l_hip_yaw: -0.0452,
    l_hip_roll: -0.0137, l_hip_pitch: 0.4798, l_knee: 0.6873, l_ankle_pitch: 0.3076, l_ankle_roll: 0.0403, r_hip_yaw: -0.0356, r_hip_roll: 0.0815, r_hip_pitch: 0.447, r_knee: 0.6393, r_ankle_pitch: 0.2927,
    r_ankle_roll: -0.0554}
- beat: 9.875
  pose: {head_pan: -0.0557, head_tilt: -0.1648, l_shoulder_pitch: 0.341, l_shoulder_roll: 0.1569, l_elbow: 0.8242, r_shoulder_pitch: 0.7424, r_shoulder_roll: -0.5477, r_elbow: 1.84, l_hip_yaw: -0.0507,
    l_hip_roll: -0.0113, l_hip_pitch: 0.4798, l_knee: 0.6889, l_ankle_pitch: 0.3079, l_ankle_roll: 0.0394, r_hip_yaw: -0.0412, r_hip_roll: 0.0838, r_hip_pitch: 0.4439, r_knee: 0.6388, r_ankle_pitch: 0.2941,
    r_ankle_roll: -0.0562}
- beat: 10
  pose: {head_pan: -0.0561, head_tilt: -0.1655, l_shoulder_pitch: 0.3418, l_shoulder_roll: 0.1579, l_elbow: 0.8249, r_shoulder_pitch: 0.7416, r_shoulder_roll: -0.5485, r_elbow: 1.8417, l_hip_yaw: -0.0548,
    l_hip_roll: -0.0094, l_hip_pitch: 0.4797, l_knee: 0.6902, l_ankle_pitch: 0.3083, l_ankle_roll: 0.0386, r_hip_yaw: -0.0455, r_hip_roll: 0.0857, r_hip_pitch: 0.4414, r_knee: 0.6384, r_ankle_pitch: 0.2951,
    r_ankle_roll: -0.0569}
- beat: 10.125
  pose: {head_pan: -0.0565, head_tilt: -0.1662, l_shoulder_pitch: 0.3429, l_shoulder_roll: 0.1589, l_elbow: 0.8258, r_shoulder_pitch: 0.7404, r_shoulder_roll: -0.5496, r_elbow: 1.8436, l_hip_yaw: -0.0595,
    l_hip_roll: -0.0071, l_hip_pitch: 0.4796, l_knee: 0.6919, l_ankle_pitch: 0.3088, l_ankle_roll: 0.0378, r_hip_yaw: -0.0503, r_hip_roll: 0.0878, r_hip_pitch: 0.4385, r_knee: 0.6378, r_ankle_pitch: 0.2963,
    r_ankle_roll: -0.0576}
- beat: 10.25
  pose: {head_pan: -0.0573, head_tilt: -0.1676, l_shoulder_pitch: 0.3462, l_shoulder_roll: 0.1602, l_elbow: 0.8273, r_shoulder_pitch: 0.7362, r_shoulder_roll: -0.5519, r_elbow: 1.8463, l_hip_yaw: -0.0692,
    l_hip_roll: -0.0026, l_hip_pitch: 0.4793, l_knee: 0.6953, l_ankle_pitch: 0.3099, l_ankle_roll: 0.036, r_hip_yaw: -0.0602, r_hip_roll: 0.0921, r_hip_pitch: 0.4324, r_knee: 0.6368, r_ankle_pitch: 0.2987,
    r_ankle_roll: -0.0591}
- beat: 10.375
  pose: {head_pan: -0.0581, head_tilt: -0.1696, l_shoulder_pitch: 0.3564, l_shoulder_roll: 0.1602, l_elbow: 0.824, r_shoulder_pitch: 0.7236, r_shoulder_roll: -0.5543, r_elbow: 1.846, l_hip_yaw: -0.0874,
    l_hip_roll: 0.0049, l_hip_pitch: 0.479, l_knee: 0.7006, l_ankle_pitch: 0.3111, l_ankle_roll: 0.0331, r_hip_yaw: -0.079, r_hip_roll: 0.0991, r_hip_pitch: 0.422, r_knee: 0.6353, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0615}
- beat: 10.5
  pose: {head_pan: -0.0578, head_tilt: -0.1717, l_shoulder_pitch: 0.3683, l_shoulder_roll: 0.1565, l_elbow: 0.8114, r_shoulder_pitch: 0.7057, r_shoulder_roll: -0.5518, r_elbow: 1.837, l_hip_yaw: -0.1089,
    l_hip_roll: 0.0117, l_hip_pitch: 0.4783, l_knee: 0.7053, l_ankle_pitch: 0.3115, l_ankle_roll: 0.0303, r_hip_yaw: -0.101, r_hip_roll: 0.1051, r_hip_pitch: 0.4109, r_knee: 0.6348, r_ankle_pitch: 0.3089,
    r_ankle_roll: -0.0634}
- beat: 10.625
  pose: {head_pan: -0.058, head_tilt: -0.1708, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.1557, l_elbow: 0.8061, r_shoulder_pitch: 0.6986, r_shoulder_roll: -0.5487, r_elbow: 1.8344, l_hip_yaw: -0.1219,
    l_hip_roll: 0.0171, l_hip_pitch: 0.4799, l_knee: 0.7086, l_ankle_pitch: 0.3115, l_ankle_roll: 0.0282, r_hip_yaw: -0.1142, r_hip_roll: 0.1099, r_hip_pitch: 0.4054, r_knee: 0.6333, r_ankle_pitch: 0.3113,
    r_ankle_roll: -0.065}
- beat: 10.75
  pose: {head_pan: -0.0594, head_tilt: -0.1668, l_shoulder_pitch: 0.3686, l_shoulder_roll: 0.1593, l_elbow: 0.808, r_shoulder_pitch: 0.6986, r_shoulder_roll: -0.5488, r_elbow: 1.8397, l_hip_yaw: -0.1266,
    l_hip_roll: 0.0221, l_hip_pitch: 0.4846, l_knee: 0.7108, l_ankle_pitch: 0.3109, l_ankle_roll: 0.0263, r_hip_yaw: -0.1187, r_hip_roll: 0.1146, r_hip_pitch: 0.4056, r_knee: 0.6301, r_ankle_pitch: 0.3098,
    r_ankle_roll: -0.0666}
- beat: 10.875
  pose: {head_pan: -0.0607, head_tilt: -0.1645, l_shoulder_pitch: 0.3694, l_shoulder_roll: 0.161, l_elbow: 0.8067, r_shoulder_pitch: 0.6982, r_shoulder_roll: -0.5492, r_elbow: 1.842, l_hip_yaw: -0.1276,
    l_hip_roll: 0.0249, l_hip_pitch: 0.4878, l_knee: 0.7121, l_ankle_pitch: 0.3106, l_ankle_roll: 0.0253, r_hip_yaw: -0.1195, r_hip_roll: 0.1173, r_hip_pitch: 0.4067, r_knee: 0.628, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0675}
- beat: 11
  pose: {head_pan: -0.0616, head_tilt: -0.1638, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.1614, l_elbow: 0.8047, r_shoulder_pitch: 0.6972, r_shoulder_roll: -0.549, r_elbow: 1.8421, l_hip_yaw: -0.1273,
    l_hip_roll: 0.0261, l_hip_pitch: 0.489, l_knee: 0.7128, l_ankle_pitch: 0.3106, l_ankle_roll: 0.0248, r_hip_yaw: -0.1192, r_hip_roll: 0.1185, r_hip_pitch: 0.4072, r_knee: 0.6271, r_ankle_pitch: 0.3074,
    r_ankle_roll: -0.0679}
- beat: 11.125
  pose: {head_pan: -0.0624, head_tilt: -0.1634, l_shoulder_pitch: 0.3684, l_shoulder_roll: 0.1615, l_elbow: 0.8022, r_shoulder_pitch: 0.6956, r_shoulder_roll: -0.5486, r_elbow: 1.8414, l_hip_yaw: -0.1265,
    l_hip_roll: 0.027, l_hip_pitch: 0.4898, l_knee: 0.7134, l_ankle_pitch: 0.311, l_ankle_roll: 0.0246, r_hip_yaw: -0.1184, r_hip_roll: 0.1194, r_hip_pitch: 0.4074, r_knee: 0.6263, r_ankle_pitch: 0.3068,
    r_ankle_roll: -0.0682}
- beat: 11.25
  pose: {head_pan: -0.0635, head_tilt: -0.1638, l_shoulder_pitch: 0.3624, l_shoulder_roll: 0.1615, l_elbow: 0.7989, r_shoulder_pitch: 0.6916, r_shoulder_roll: -0.5471, r_elbow: 1.8395, l_hip_yaw: -0.1233,
    l_hip_roll: 0.0269, l_hip_pitch: 0.4884, l_knee: 0.7143, l_ankle_pitch: 0.3125, l_ankle_roll: 0.0247, r_hip_yaw: -0.1152, r_hip_roll: 0.1195, r_hip_pitch: 0.4067, r_knee: 0.6261, r_ankle_pitch: 0.3066,
    r_ankle_roll: -0.0682}
- beat: 11.375
  pose: {head_pan: -0.0649, head_tilt: -0.1642, l_shoulder_pitch: 0.348, l_shoulder_roll: 0.162, l_elbow: 0.7975, r_shoulder_pitch: 0.684, r_shoulder_roll: -0.5461, r_elbow: 1.8407, l_hip_yaw: -0.1161,
    l_hip_roll: 0.0242, l_hip_pitch: 0.483, l_knee: 0.7147, l_ankle_pitch: 0.3158, l_ankle_roll: 0.0258, r_hip_yaw: -0.1082, r_hip_roll: 0.1171, r_hip_pitch: 0.4045, r_knee: 0.6276, r_ankle_pitch: 0.3078,
    r_ankle_roll: -0.0674}
- beat: 11.5
  pose: {head_pan: -0.0654, head_tilt: -0.1629, l_shoulder_pitch: 0.3379, l_shoulder_roll: 0.1609, l_elbow: 0.7924, r_shoulder_pitch: 0.672, r_shoulder_roll: -0.5472, r_elbow: 1.8438, l_hip_yaw: -0.1093,
    l_hip_roll: 0.0181, l_hip_pitch: 0.4767, l_knee: 0.7121, l_ankle_pitch: 0.3173, l_ankle_roll: 0.0281, r_hip_yaw: -0.1016, r_hip_roll: 0.1114, r_hip_pitch: 0.4038, r_knee: 0.6313, r_ankle_pitch: 0.3099,
    r_ankle_roll: -0.0655}
- beat: 11.625
  pose: {head_pan: -0.0642, head_tilt: -0.1602, l_shoulder_pitch: 0.3316, l_shoulder_roll: 0.156, l_elbow: 0.7892, r_shoulder_pitch: 0.6654, r_shoulder_roll: -0.5479, r_elbow: 1.8427, l_hip_yaw: -0.1041,
    l_hip_roll: 0.0083, l_hip_pitch: 0.4704, l_knee: 0.7056, l_ankle_pitch: 0.316, l_ankle_roll: 0.0317, r_hip_yaw: -0.0965, r_hip_roll: 0.102, r_hip_pitch: 0.406, r_knee: 0.6375, r_ankle_pitch: 0.3127,
    r_ankle_roll: -0.0623}
- beat: 11.75
  pose: {head_pan: -0.0639, head_tilt: -0.1575, l_shoulder_pitch: 0.3261, l_shoulder_roll: 0.1533, l_elbow: 0.7919, r_shoulder_pitch: 0.6636, r_shoulder_roll: -0.5452, r_elbow: 1.842, l_hip_yaw: -0.0973,
    l_hip_roll: 0.0013, l_hip_pitch: 0.4664, l_knee: 0.701, l_ankle_pitch: 0.3153, l_ankle_roll: 0.0342, r_hip_yaw: -0.0897, r_hip_roll: 0.0954, r_hip_pitch: 0.4088, r_knee: 0.6414, r_ankle_pitch: 0.3137,
    r_ankle_roll: -0.0601}
- beat: 11.875
  pose: {head_pan: -0.0644, head_tilt: -0.1561, l_shoulder_pitch: 0.3243, l_shoulder_roll: 0.1522, l_elbow: 0.7926, r_shoulder_pitch: 0.6608, r_shoulder_roll: -0.5426, r_elbow: 1.842, l_hip_yaw: -0.0919,
    l_hip_roll: -0.0017, l_hip_pitch: 0.4647, l_knee: 0.6992, l_ankle_pitch: 0.3154, l_ankle_roll: 0.0354, r_hip_yaw: -0.0843, r_hip_roll: 0.0926, r_hip_pitch: 0.4108, r_knee: 0.6428, r_ankle_pitch: 0.3133,
    r_ankle_roll: -0.0592}
- beat: 12
  pose: {head_pan: -0.0647, head_tilt: -0.1555, l_shoulder_pitch: 0.3238, l_shoulder_roll: 0.1519, l_elbow: 0.7927, r_shoulder_pitch: 0.6586, r_shoulder_roll: -0.5412, r_elbow: 1.8421, l_hip_yaw: -0.0886,
    l_hip_roll: -0.0031, l_hip_pitch: 0.464, l_knee: 0.6984, l_ankle_pitch: 0.3156, l_ankle_roll: 0.0359, r_hip_yaw: -0.0809, r_hip_roll: 0.0913, r_hip_pitch: 0.4119, r_knee: 0.6433, r_ankle_pitch: 0.3129,
    r_ankle_roll: -0.0588}
- beat: 12.125
  pose: {head_pan: -0.065, head_tilt: -0.1551, l_shoulder_pitch: 0.3238, l_shoulder_roll: 0.1518, l_elbow: 0.7929, r_shoulder_pitch: 0.6562, r_shoulder_roll: -0.54, r_elbow: 1.8423, l_hip_yaw: -0.0851,
    l_hip_roll: -0.0041, l_hip_pitch: 0.4637, l_knee: 0.6979, l_ankle_pitch: 0.3158, l_ankle_roll: 0.0363, r_hip_yaw: -0.0774, r_hip_roll: 0.0904, r_hip_pitch: 0.4132, r_knee: 0.6435, r_ankle_pitch: 0.3122,
    r_ankle_roll: -0.0585}
- beat: 12.25
  pose: {head_pan: -0.0653, head_tilt: -0.1546, l_shoulder_pitch: 0.324, l_shoulder_roll: 0.1522, l_elbow: 0.7937, r_shoulder_pitch: 0.6527, r_shoulder_roll: -0.5387, r_elbow: 1.8426, l_hip_yaw: -0.0792,
    l_hip_roll: -0.0054, l_hip_pitch: 0.4634, l_knee: 0.6972, l_ankle_pitch: 0.3162, l_ankle_roll: 0.0369, r_hip_yaw: -0.0714, r_hip_roll: 0.0893, r_hip_pitch: 0.4153, r_knee: 0.6435, r_ankle_pitch: 0.3108,
    r_ankle_roll: -0.0581}
- beat: 12.375
  pose: {head_pan: -0.0654, head_tilt: -0.154, l_shoulder_pitch: 0.3252, l_shoulder_roll: 0.1537, l_elbow: 0.795, r_shoulder_pitch: 0.6496, r_shoulder_roll: -0.5384, r_elbow: 1.8429, l_hip_yaw: -0.0702,
    l_hip_roll: -0.0066, l_hip_pitch: 0.4638, l_knee: 0.6967, l_ankle_pitch: 0.3168, l_ankle_roll: 0.0374, r_hip_yaw: -0.0622, r_hip_roll: 0.0882, r_hip_pitch: 0.4189, r_knee: 0.6428, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0578}
- beat: 12.5
  pose: {head_pan: -0.0655, head_tilt: -0.1531, l_shoulder_pitch: 0.3272, l_shoulder_roll: 0.1556, l_elbow: 0.795, r_shoulder_pitch: 0.6489, r_shoulder_roll: -0.5398, r_elbow: 1.843, l_hip_yaw: -0.0592,
    l_hip_roll: -0.0072, l_hip_pitch: 0.4649, l_knee: 0.6968, l_ankle_pitch: 0.3179, l_ankle_roll: 0.0378, r_hip_yaw: -0.051, r_hip_roll: 0.0879, r_hip_pitch: 0.4231, r_knee: 0.6413, r_ankle_pitch: 0.3045,
    r_ankle_roll: -0.0576}
- beat: 12.625
  pose: {head_pan: -0.0657, head_tilt: -0.1528, l_shoulder_pitch: 0.3283, l_shoulder_roll: 0.1591, l_elbow: 0.7949, r_shoulder_pitch: 0.6524, r_shoulder_roll: -0.5413, r_elbow: 1.8433, l_hip_yaw: -0.0483,
    l_hip_roll: -0.0066, l_hip_pitch: 0.4666, l_knee: 0.6978, l_ankle_pitch: 0.3193, l_ankle_roll: 0.0378, r_hip_yaw: -0.0399, r_hip_roll: 0.0886, r_hip_pitch: 0.4269, r_knee: 0.6389, r_ankle_pitch: 0.3004,
    r_ankle_roll: -0.0578}
- beat: 12.75
  pose: {head_pan: -0.0657, head_tilt: -0.1538, l_shoulder_pitch: 0.329, l_shoulder_roll: 0.1619, l_elbow: 0.795, r_shoulder_pitch: 0.658, r_shoulder_roll: -0.5421, r_elbow: 1.8443, l_hip_yaw: -0.04, l_hip_roll: -0.0058,
    l_hip_pitch: 0.4682, l_knee: 0.699, l_ankle_pitch: 0.3205, l_ankle_roll: 0.0376, r_hip_yaw: -0.0314, r_hip_roll: 0.0896, r_hip_pitch: 0.4298, r_knee: 0.6368, r_ankle_pitch: 0.2971, r_ankle_roll: -0.0582}
- beat: 12.875
  pose: {head_pan: -0.0656, head_tilt: -0.1545, l_shoulder_pitch: 0.3293, l_shoulder_roll: 0.163, l_elbow: 0.7954, r_shoulder_pitch: 0.6616, r_shoulder_roll: -0.5422, r_elbow: 1.845, l_hip_yaw: -0.0351,
    l_hip_roll: -0.0051, l_hip_pitch: 0.4692, l_knee: 0.6998, l_ankle_pitch: 0.3213, l_ankle_roll: 0.0374, r_hip_yaw: -0.0264, r_hip_roll: 0.0903, r_hip_pitch: 0.4314, r_knee: 0.6354, r_ankle_pitch: 0.295,
    r_ankle_roll: -0.0584}
- beat: 13
  pose: {head_pan: -0.0656, head_tilt: -0.1548, l_shoulder_pitch: 0.3294, l_shoulder_roll: 0.1634, l_elbow: 0.7957, r_shoulder_pitch: 0.6634, r_shoulder_roll: -0.5421, r_elbow: 1.8454, l_hip_yaw: -0.0323,
    l_hip_roll: -0.0047, l_hip_pitch: 0.4698, l_knee: 0.7003, l_ankle_pitch: 0.3217, l_ankle_roll: 0.0373, r_hip_yaw: -0.0236, r_hip_roll: 0.0907, r_hip_pitch: 0.4323, r_knee: 0.6346, r_ankle_pitch: 0.2938,
    r_ankle_roll: -0.0585}
- beat: 13.125
  pose: {head_pan: -0.0656, head_tilt: -0.155, l_shoulder_pitch: 0.3293, l_shoulder_roll: 0.1635, l_elbow: 0.796, r_shoulder_pitch: 0.6647, r_shoulder_roll: -0.5418, r_elbow: 1.8457, l_hip_yaw: -0.0298,
    l_hip_roll: -0.0043, l_hip_pitch: 0.4703, l_knee: 0.7008, l_ankle_pitch: 0.3222, l_ankle_roll: 0.0372, r_hip_yaw: -0.021, r_hip_roll: 0.0912, r_hip_pitch: 0.4331, r_knee: 0.6338, r_ankle_pitch: 0.2928,
    r_ankle_roll: -0.0586}
- beat: 13.25
  pose: {head_pan: -0.0655, head_tilt: -0.155, l_shoulder_pitch: 0.3287, l_shoulder_roll: 0.1631, l_elbow: 0.7966, r_shoulder_pitch: 0.6663, r_shoulder_roll: -0.5412, r_elbow: 1.8459, l_hip_yaw: -0.0257,
    l_hip_roll: -0.0036, l_hip_pitch: 0.4711, l_knee: 0.7017, l_ankle_pitch: 0.323, l_ankle_roll: 0.0371, r_hip_yaw: -0.0168, r_hip_roll: 0.0918, r_hip_pitch: 0.4343, r_knee: 0.6326, r_ankle_pitch: 0.2912,
    r_ankle_roll: -0.0588}
- beat: 13.375
  pose: {head_pan: -0.0655, head_tilt: -0.1546, l_shoulder_pitch: 0.327, l_shoulder_roll: 0.1615, l_elbow: 0.7981, r_shoulder_pitch: 0.6681, r_shoulder_roll: -0.5395, r_elbow: 1.8456, l_hip_yaw: -0.0201,
    l_hip_roll: -0.0027, l_hip_pitch: 0.4719, l_knee: 0.7029, l_ankle_pitch: 0.3243, l_ankle_roll: 0.0369, r_hip_yaw: -0.0112, r_hip_roll: 0.0927, r_hip_pitch: 0.4356, r_knee: 0.631, r_ankle_pitch: 0.2891,
    r_ankle_roll: -0.059}
- beat: 13.5
  pose: {head_pan: -0.0657, head_tilt: -0.1545, l_shoulder_pitch: 0.3251, l_shoulder_roll: 0.1586, l_elbow: 0.7988, r_shoulder_pitch: 0.6707, r_shoulder_roll: -0.5374, r_elbow: 1.8449, l_hip_yaw: -0.015,
    l_hip_roll: -0.0015, l_hip_pitch: 0.4728, l_knee: 0.7045, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0366, r_hip_yaw: -0.006, r_hip_roll: 0.094, r_hip_pitch: 0.4366, r_knee: 0.6293, r_ankle_pitch: 0.287,
    r_ankle_roll: -0.0593}
- beat: 13.625
  pose: {head_pan: -0.0661, head_tilt: -0.1548, l_shoulder_pitch: 0.3245, l_shoulder_roll: 0.1555, l_elbow: 0.7984, r_shoulder_pitch: 0.6738, r_shoulder_roll: -0.5358, r_elbow: 1.844, l_hip_yaw: -0.0125,
    l_hip_roll: -0.0001, l_hip_pitch: 0.4738, l_knee: 0.7059, l_ankle_pitch: 0.3265, l_ankle_roll: 0.0362, r_hip_yaw: -0.0034, r_hip_roll: 0.0953, r_hip_pitch: 0.437, r_knee: 0.6278, r_ankle_pitch: 0.2856,
    r_ankle_roll: -0.0597}
- beat: 13.75
  pose: {head_pan: -0.0662, head_tilt: -0.1549, l_shoulder_pitch: 0.3239, l_shoulder_roll: 0.1531, l_elbow: 0.799, r_shoulder_pitch: 0.6767, r_shoulder_roll: -0.5345, r_elbow: 1.8438, l_hip_yaw: -0.0121,
    l_hip_roll: 0.0011, l_hip_pitch: 0.4746, l_knee: 0.7069, l_ankle_pitch: 0.3269, l_ankle_roll: 0.0358, r_hip_yaw: -0.003, r_hip_roll: 0.0965, r_hip_pitch: 0.437, r_knee: 0.6268, r_ankle_pitch: 0.2849,
    r_ankle_roll: -0.06}
- beat: 13.875
  pose: {head_pan: -0.0664, head_tilt: -0.155, l_shoulder_pitch: 0.3235, l_shoulder_roll: 0.1516, l_elbow: 0.7992, r_shoulder_pitch: 0.6784, r_shoulder_roll: -0.5336, r_elbow: 1.844, l_hip_yaw: -0.0125,
    l_hip_roll: 0.002, l_hip_pitch: 0.4752, l_knee: 0.7076, l_ankle_pitch: 0.3271, l_ankle_roll: 0.0355, r_hip_yaw: -0.0034, r_hip_roll: 0.0974, r_hip_pitch: 0.4367, r_knee: 0.6262, r_ankle_pitch: 0.2847,
    r_ankle_roll: -0.0603}
- beat: 14
  pose: {head_pan: -0.0665, head_tilt: -0.1551, l_shoulder_pitch: 0.3234, l_shoulder_roll: 0.1507, l_elbow: 0.7989, r_shoulder_pitch: 0.6792, r_shoulder_roll: -0.533, r_elbow: 1.8441, l_hip_yaw: -0.0131,
    l_hip_roll: 0.0027, l_hip_pitch: 0.4756, l_knee: 0.708, l_ankle_pitch: 0.3272, l_ankle_roll: 0.0353, r_hip_yaw: -0.004, r_hip_roll: 0.0981, r_hip_pitch: 0.4364, r_knee: 0.6258, r_ankle_pitch: 0.2846,
    r_ankle_roll: -0.0605}
- beat: 14.125
  pose: {head_pan: -0.0666, head_tilt: -0.1552, l_shoulder_pitch: 0.3235, l_shoulder_roll: 0.1497, l_elbow: 0.7984, r_shoulder_pitch: 0.6799, r_shoulder_roll: -0.5325, r_elbow: 1.8442, l_hip_yaw: -0.0138,
    l_hip_roll: 0.0034, l_hip_pitch: 0.4759, l_knee: 0.7085, l_ankle_pitch: 0.3273, l_ankle_roll: 0.0351, r_hip_yaw: -0.0047, r_hip_roll: 0.0987, r_hip_pitch: 0.4361, r_knee: 0.6254, r_ankle_pitch: 0.2845,
    r_ankle_roll: -0.0607}
- beat: 14.25
  pose: {head_pan: -0.0668, head_tilt: -0.1554, l_shoulder_pitch: 0.3237, l_shoulder_roll: 0.148, l_elbow: 0.7966, r_shoulder_pitch: 0.681, r_shoulder_roll: -0.5319, r_elbow: 1.8446, l_hip_yaw: -0.0153,
    l_hip_roll: 0.0045, l_hip_pitch: 0.4766, l_knee: 0.7093, l_ankle_pitch: 0.3274, l_ankle_roll: 0.0347, r_hip_yaw: -0.0062, r_hip_roll: 0.0999, r_hip_pitch: 0.4354, r_knee: 0.6248, r_ankle_pitch: 0.2845,
    r_ankle_roll: -0.0611}
- beat: 14.375
  pose: {head_pan: -0.0671, head_tilt: -0.1559, l_shoulder_pitch: 0.3239, l_shoulder_roll: 0.1454, l_elbow: 0.7924, r_shoulder_pitch: 0.6829, r_shoulder_roll: -0.5316, r_elbow: 1.8454, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0064, l_hip_pitch: 0.4774, l_knee: 0.7106, l_ankle_pitch: 0.3276, l_ankle_roll: 0.034, r_hip_yaw: -0.0091, r_hip_roll: 0.1017, r_hip_pitch: 0.4342, r_knee: 0.624, r_ankle_pitch: 0.2847,
    r_ankle_roll: -0.0617}
- beat: 14.5
  pose: {head_pan: -0.0678, head_tilt: -0.1566, l_shoulder_pitch: 0.3226, l_shoulder_roll: 0.143, l_elbow: 0.7862, r_shoulder_pitch: 0.6858, r_shoulder_roll: -0.5318, r_elbow: 1.8462, l_hip_yaw: -0.0218,
    l_hip_roll: 0.0084, l_hip_pitch: 0.478, l_knee: 0.712, l_ankle_pitch: 0.3278, l_ankle_roll: 0.0334, r_hip_yaw: -0.0128, r_hip_roll: 0.1037, r_hip_pitch: 0.4323, r_knee: 0.6233, r_ankle_pitch: 0.2853,
    r_ankle_roll: -0.0623}
- beat: 14.625
  pose: {head_pan: -0.0692, head_tilt: -0.1572, l_shoulder_pitch: 0.3196, l_shoulder_roll: 0.142, l_elbow: 0.7809, r_shoulder_pitch: 0.6904, r_shoulder_roll: -0.5301, r_elbow: 1.8453, l_hip_yaw: -0.0253,
    l_hip_roll: 0.0096, l_hip_pitch: 0.4778, l_knee: 0.7128, l_ankle_pitch: 0.328, l_ankle_roll: 0.0329, r_hip_yaw: -0.0164, r_hip_roll: 0.1049, r_hip_pitch: 0.4305, r_knee: 0.6232, r_ankle_pitch: 0.2863,
    r_ankle_roll: -0.0627}
- beat: 14.75
  pose: {head_pan: -0.0703, head_tilt: -0.1572, l_shoulder_pitch: 0.3173, l_shoulder_roll: 0.1421, l_elbow: 0.7787, r_shoulder_pitch: 0.6968, r_shoulder_roll: -0.526, r_elbow: 1.8447, l_hip_yaw: -0.0276,
    l_hip_roll: 0.0098, l_hip_pitch: 0.4777, l_knee: 0.7127, l_ankle_pitch: 0.3277, l_ankle_roll: 0.0328, r_hip_yaw: -0.0187, r_hip_roll: 0.105, r_hip_pitch: 0.4297, r_knee: 0.6235, r_ankle_pitch: 0.287,
    r_ankle_roll: -0.0629}
- beat: 14.875
  pose: {head_pan: -0.0709, head_tilt: -0.1571, l_shoulder_pitch: 0.3168, l_shoulder_roll: 0.1421, l_elbow: 0.778, r_shoulder_pitch: 0.701, r_shoulder_roll: -0.5229, r_elbow: 1.8449, l_hip_yaw: -0.0292,
    l_hip_roll: 0.0096, l_hip_pitch: 0.4777, l_knee: 0.7123, l_ankle_pitch: 0.3272, l_ankle_roll: 0.0328, r_hip_yaw: -0.0203, r_hip_roll: 0.1048, r_hip_pitch: 0.4296, r_knee: 0.6239, r_ankle_pitch: 0.2874,
    r_ankle_roll: -0.0629}
- beat: 15
  pose: {head_pan: -0.0712, head_tilt: -0.1572, l_shoulder_pitch: 0.3167, l_shoulder_roll: 0.1419, l_elbow: 0.7777, r_shoulder_pitch: 0.7029, r_shoulder_roll: -0.5212, r_elbow: 1.8451, l_hip_yaw: -0.0301,
    l_hip_roll: 0.0094, l_hip_pitch: 0.4778, l_knee: 0.712, l_ankle_pitch: 0.3269, l_ankle_roll: 0.0328, r_hip_yaw: -0.0213, r_hip_roll: 0.1047, r_hip_pitch: 0.4296, r_knee: 0.6241, r_ankle_pitch: 0.2877,
    r_ankle_roll: -0.0628}
- beat: 15.125
  pose: {head_pan: -0.0715, head_tilt: -0.1572, l_shoulder_pitch: 0.3168, l_shoulder_roll: 0.1416, l_elbow: 0.7776, r_shoulder_pitch: 0.7046, r_shoulder_roll: -0.5196, r_elbow: 1.8452, l_hip_yaw: -0.0312,
    l_hip_roll: 0.0092, l_hip_pitch: 0.4778, l_knee: 0.7116, l_ankle_pitch: 0.3265, l_ankle_roll: 0.0328, r_hip_yaw: -0.0223, r_hip_roll: 0.1044, r_hip_pitch: 0.4295, r_knee: 0.6244, r_ankle_pitch: 0.288,
    r_ankle_roll: -0.0628}
- beat: 15.25
  pose: {head_pan: -0.0717, head_tilt: -0.1574, l_shoulder_pitch: 0.3171, l_shoulder_roll: 0.1408, l_elbow: 0.7777, r_shoulder_pitch: 0.7064, r_shoulder_roll: -0.5176, r_elbow: 1.8453, l_hip_yaw: -0.0329,
    l_hip_roll: 0.0087, l_hip_pitch: 0.4776, l_knee: 0.711, l_ankle_pitch: 0.3259, l_ankle_roll: 0.033, r_hip_yaw: -0.024, r_hip_roll: 0.1039, r_hip_pitch: 0.4294, r_knee: 0.625, r_ankle_pitch: 0.2886,
    r_ankle_roll: -0.0626}
- beat: 15.375
  pose: {head_pan: -0.0718, head_tilt: -0.1574, l_shoulder_pitch: 0.3178, l_shoulder_roll: 0.1397, l_elbow: 0.7778, r_shoulder_pitch: 0.7084, r_shoulder_roll: -0.5164, r_elbow: 1.8452, l_hip_yaw: -0.035,
    l_hip_roll: 0.0075, l_hip_pitch: 0.477, l_knee: 0.7098, l_ankle_pitch: 0.325, l_ankle_roll: 0.0333, r_hip_yaw: -0.0261, r_hip_roll: 0.1027, r_hip_pitch: 0.4293, r_knee: 0.6261, r_ankle_pitch: 0.2896,
    r_ankle_roll: -0.0623}
- beat: 15.5
  pose: {head_pan: -0.0712, head_tilt: -0.1573, l_shoulder_pitch: 0.3196, l_shoulder_roll: 0.1395, l_elbow: 0.7769, r_shoulder_pitch: 0.7124, r_shoulder_roll: -0.518, r_elbow: 1.845, l_hip_yaw: -0.034,
    l_hip_roll: 0.0052, l_hip_pitch: 0.4762, l_knee: 0.7079, l_ankle_pitch: 0.3241, l_ankle_roll: 0.0342, r_hip_yaw: -0.0252, r_hip_roll: 0.1004, r_hip_pitch: 0.4305, r_knee: 0.6275, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.0615}
- beat: 15.625
  pose: {head_pan: -0.0701, head_tilt: -0.1564, l_shoulder_pitch: 0.3245, l_shoulder_roll: 0.1406, l_elbow: 0.7762, r_shoulder_pitch: 0.7192, r_shoulder_roll: -0.5229, r_elbow: 1.8454, l_hip_yaw: -0.0278,
    l_hip_roll: 0.0016, l_hip_pitch: 0.4761, l_knee: 0.7053, l_ankle_pitch: 0.3232, l_ankle_roll: 0.0355, r_hip_yaw: -0.0188, r_hip_roll: 0.0969, r_hip_pitch: 0.4346, r_knee: 0.6286, r_ankle_pitch: 0.2884,
    r_ankle_roll: -0.0603}
- beat: 15.75
  pose: {head_pan: -0.0687, head_tilt: -0.1542, l_shoulder_pitch: 0.3311, l_shoulder_roll: 0.142, l_elbow: 0.775, r_shoulder_pitch: 0.7252, r_shoulder_roll: -0.5281, r_elbow: 1.8457, l_hip_yaw: -0.0189,
    l_hip_roll: -0.0017, l_hip_pitch: 0.4764, l_knee: 0.7031, l_ankle_pitch: 0.3226, l_ankle_roll: 0.0368, r_hip_yaw: -0.0097, r_hip_roll: 0.0937, r_hip_pitch: 0.4394, r_knee: 0.629, r_ankle_pitch: 0.2859,
    r_ankle_roll: -0.0591}
- beat: 15.875
  pose: {head_pan: -0.0674, head_tilt: -0.1522, l_shoulder_pitch: 0.3359, l_shoulder_roll: 0.1432, l_elbow: 0.7731, r_shoulder_pitch: 0.7271, r_shoulder_roll: -0.5307, r_elbow: 1.8451, l_hip_yaw: -0.0122,
    l_hip_roll: -0.0035, l_hip_pitch: 0.4765, l_knee: 0.7022, l_ankle_pitch: 0.3228, l_ankle_roll: 0.0375, r_hip_yaw: -0.0029, r_hip_roll: 0.0919, r_hip_pitch: 0.4423, r_knee: 0.6289, r_ankle_pitch: 0.2841,
    r_ankle_roll: -0.0584}
- beat: 16
  pose: {head_pan: -0.0665, head_tilt: -0.151, l_shoulder_pitch: 0.3385, l_shoulder_roll: 0.1438, l_elbow: 0.7718, r_shoulder_pitch: 0.7273, r_shoulder_roll: -0.5318, r_elbow: 1.8446, l_hip_yaw: -0.0084,
    l_hip_roll: -0.0043, l_hip_pitch: 0.4765, l_knee: 0.7019, l_ankle_pitch: 0.323, l_ankle_roll: 0.0378, r_hip_yaw: 0.001, r_hip_roll: 0.0911, r_hip_pitch: 0.4437, r_knee: 0.6287, r_ankle_pitch: 0.283,
    r_ankle_roll: -0.0581}
