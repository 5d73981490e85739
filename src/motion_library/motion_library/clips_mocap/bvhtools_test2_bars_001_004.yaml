# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_001_004
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 1-4, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0127, head_tilt: -0.0015, l_shoulder_pitch: 0.224, l_shoulder_roll: 0.474, l_elbow: 0.6454, r_shoulder_pitch: 0.2126, r_shoulder_roll: -0.474, r_elbow: 0.6512, l_hip_yaw: -0.027, l_hip_roll: 0.0375,
    l_hip_pitch: 0.4166, l_knee: 0.6715, l_ankle_pitch: 0.3371, l_ankle_roll: -0.0328, r_hip_yaw: -0.032, r_hip_roll: -0.023, r_hip_pitch: 0.4309, r_knee: 0.6669, r_ankle_pitch: 0.3183, r_ankle_roll: 0.0279}
- beat: 0.125
  pose: {head_pan: -0.0124, head_tilt: -0.0021, l_shoulder_pitch: 0.358, l_shoulder_roll: 0.608, l_elbow: 0.6664, r_shoulder_pitch: 0.3052, r_shoulder_roll: -0.608, r_elbow: 0.6753, l_hip_yaw: -0.0251,
    l_hip_roll: 0.038, l_hip_pitch: 0.4233, l_knee: 0.6725, l_ankle_pitch: 0.3324, l_ankle_roll: -0.0331, r_hip_yaw: -0.0301, r_hip_roll: -0.0225, r_hip_pitch: 0.4376, r_knee: 0.6667, r_ankle_pitch: 0.3123,
    r_ankle_roll: 0.0276}
- beat: 0.25
  pose: {head_pan: -0.0128, head_tilt: -0.0026, l_shoulder_pitch: 0.5071, l_shoulder_roll: 0.7571, l_elbow: 0.6722, r_shoulder_pitch: 0.3579, r_shoulder_roll: -0.7571, r_elbow: 0.6806, l_hip_yaw: -0.0227,
    l_hip_roll: 0.0383, l_hip_pitch: 0.4271, l_knee: 0.6728, l_ankle_pitch: 0.3299, l_ankle_roll: -0.0332, r_hip_yaw: -0.0278, r_hip_roll: -0.0221, r_hip_pitch: 0.4416, r_knee: 0.666, r_ankle_pitch: 0.3085,
    r_ankle_roll: 0.0274}
- beat: 0.375
  pose: {head_pan: -0.0137, head_tilt: -0.0045, l_shoulder_pitch: 0.658, l_shoulder_roll: 0.908, l_elbow: 0.6735, r_shoulder_pitch: 0.3765, r_shoulder_roll: -0.908, r_elbow: 0.6796, l_hip_yaw: -0.0202,
    l_hip_roll: 0.0383, l_hip_pitch: 0.4275, l_knee: 0.6729, l_ankle_pitch: 0.3301, l_ankle_roll: -0.0332, r_hip_yaw: -0.0253, r_hip_roll: -0.0221, r_hip_pitch: 0.4427, r_knee: 0.6656, r_ankle_pitch: 0.3076,
    r_ankle_roll: 0.0274}
- beat: 0.5
  pose: {head_pan: -0.0141, head_tilt: -0.0076, l_shoulder_pitch: 0.809, l_shoulder_roll: 1.0589, l_elbow: 0.6734, r_shoulder_pitch: 0.3942, r_shoulder_roll: -1.0589, r_elbow: 0.676, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0378, l_hip_pitch: 0.4253, l_knee: 0.6728, l_ankle_pitch: 0.3324, l_ankle_roll: -0.033, r_hip_yaw: -0.0225, r_hip_roll: -0.0226, r_hip_pitch: 0.4416, r_knee: 0.6657, r_ankle_pitch: 0.3089,
    r_ankle_roll: 0.0276}
- beat: 0.625
  pose: {head_pan: -0.0134, head_tilt: -0.0113, l_shoulder_pitch: 0.9588, l_shoulder_roll: 1.2077, l_elbow: 0.6729, r_shoulder_pitch: 0.4219, r_shoulder_roll: -1.2074, r_elbow: 0.6706, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0367, l_hip_pitch: 0.4207, l_knee: 0.6727, l_ankle_pitch: 0.3363, l_ankle_roll: -0.0326, r_hip_yaw: -0.0193, r_hip_roll: -0.0237, r_hip_pitch: 0.4387, r_knee: 0.6665, r_ankle_pitch: 0.3122,
    r_ankle_roll: 0.028}
- beat: 0.75
  pose: {head_pan: -0.0116, head_tilt: -0.0154, l_shoulder_pitch: 1.097, l_shoulder_roll: 1.3416, l_elbow: 0.6745, r_shoulder_pitch: 0.445, r_shoulder_roll: -1.3395, r_elbow: 0.6665, l_hip_yaw: -0.011,
    l_hip_roll: 0.0352, l_hip_pitch: 0.4146, l_knee: 0.6723, l_ankle_pitch: 0.3413, l_ankle_roll: -0.032, r_hip_yaw: -0.0161, r_hip_roll: -0.0252, r_hip_pitch: 0.4346, r_knee: 0.6678, r_ankle_pitch: 0.3168,
    r_ankle_roll: 0.0286}
- beat: 0.875
  pose: {head_pan: -0.0092, head_tilt: -0.0195, l_shoulder_pitch: 1.1907, l_shoulder_roll: 1.4323, l_elbow: 0.6801, r_shoulder_pitch: 0.4525, r_shoulder_roll: -1.4251, r_elbow: 0.6653, l_hip_yaw: -0.0081,
    l_hip_roll: 0.0335, l_hip_pitch: 0.4092, l_knee: 0.6719, l_ankle_pitch: 0.3454, l_ankle_roll: -0.0314, r_hip_yaw: -0.0131, r_hip_roll: -0.0268, r_hip_pitch: 0.4312, r_knee: 0.6692, r_ankle_pitch: 0.3207,
    r_ankle_roll: 0.0292}
- beat: 1
  pose: {head_pan: -0.0064, head_tilt: -0.0243, l_shoulder_pitch: 1.2261, l_shoulder_roll: 1.4728, l_elbow: 0.6879, r_shoulder_pitch: 0.4505, r_shoulder_roll: -1.4596, r_elbow: 0.6644, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0319, l_hip_pitch: 0.4054, l_knee: 0.6715, l_ankle_pitch: 0.3478, l_ankle_roll: -0.0308, r_hip_yaw: -0.0105, r_hip_roll: -0.0285, r_hip_pitch: 0.4292, r_knee: 0.6706, r_ankle_pitch: 0.323,
    r_ankle_roll: 0.0298}
- beat: 1.125
  pose: {head_pan: -0.003, head_tilt: -0.0299, l_shoulder_pitch: 1.2425, l_shoulder_roll: 1.4833, l_elbow: 0.6935, r_shoulder_pitch: 0.4455, r_shoulder_roll: -1.4678, r_elbow: 0.6623, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0303, l_hip_pitch: 0.4019, l_knee: 0.6713, l_ankle_pitch: 0.3493, l_ankle_roll: -0.0302, r_hip_yaw: -0.0086, r_hip_roll: -0.0301, r_hip_pitch: 0.4273, r_knee: 0.6721, r_ankle_pitch: 0.3247,
    r_ankle_roll: 0.0304}
- beat: 1.25
  pose: {head_pan: 0.0, head_tilt: -0.0359, l_shoulder_pitch: 1.2718, l_shoulder_roll: 1.4851, l_elbow: 0.6955, r_shoulder_pitch: 0.4412, r_shoulder_roll: -1.4713, r_elbow: 0.66, l_hip_yaw: -0.0024, l_hip_roll: 0.0288,
    l_hip_pitch: 0.3979, l_knee: 0.6714, l_ankle_pitch: 0.3511, l_ankle_roll: -0.0297, r_hip_yaw: -0.0071, r_hip_roll: -0.0316, r_hip_pitch: 0.4247, r_knee: 0.6738, r_ankle_pitch: 0.3267, r_ankle_roll: 0.0309}
- beat: 1.375
  pose: {head_pan: 0.0018, head_tilt: -0.0418, l_shoulder_pitch: 1.2801, l_shoulder_roll: 1.4885, l_elbow: 0.6988, r_shoulder_pitch: 0.4343, r_shoulder_roll: -1.4749, r_elbow: 0.6597, l_hip_yaw: -0.0013,
    l_hip_roll: 0.0278, l_hip_pitch: 0.3936, l_knee: 0.6718, l_ankle_pitch: 0.3531, l_ankle_roll: -0.0293, r_hip_yaw: -0.0058, r_hip_roll: -0.0326, r_hip_pitch: 0.4214, r_knee: 0.6754, r_ankle_pitch: 0.3288,
    r_ankle_roll: 0.0313}
- beat: 1.5
  pose: {head_pan: 0.0021, head_tilt: -0.0466, l_shoulder_pitch: 1.2431, l_shoulder_roll: 1.4956, l_elbow: 0.7067, r_shoulder_pitch: 0.4186, r_shoulder_roll: -1.4784, r_elbow: 0.6625, l_hip_yaw: -0.0004,
    l_hip_roll: 0.0275, l_hip_pitch: 0.3897, l_knee: 0.6726, l_ankle_pitch: 0.3551, l_ankle_roll: -0.0292, r_hip_yaw: -0.0048, r_hip_roll: -0.033, r_hip_pitch: 0.4182, r_knee: 0.6766, r_ankle_pitch: 0.3307,
    r_ankle_roll: 0.0314}
- beat: 1.625
  pose: {head_pan: 0.0009, head_tilt: -0.05, l_shoulder_pitch: 1.1625, l_shoulder_roll: 1.5054, l_elbow: 0.7185, r_shoulder_pitch: 0.3939, r_shoulder_roll: -1.4808, r_elbow: 0.6678, l_hip_yaw: 0.0002, l_hip_roll: 0.0278,
    l_hip_pitch: 0.3868, l_knee: 0.6736, l_ankle_pitch: 0.3567, l_ankle_roll: -0.0293, r_hip_yaw: -0.0041, r_hip_roll: -0.0327, r_hip_pitch: 0.4153, r_knee: 0.6773, r_ankle_pitch: 0.3319, r_ankle_roll: 0.0314}
- beat: 1.75
  pose: {head_pan: -0.0011, head_tilt: -0.0522, l_shoulder_pitch: 1.0439, l_shoulder_roll: 1.5163, l_elbow: 0.7316, r_shoulder_pitch: 0.3674, r_shoulder_roll: -1.4817, r_elbow: 0.6735, l_hip_yaw: 0.0004,
    l_hip_roll: 0.0285, l_hip_pitch: 0.3847, l_knee: 0.6747, l_ankle_pitch: 0.358, l_ankle_roll: -0.0295, r_hip_yaw: -0.0037, r_hip_roll: -0.0319, r_hip_pitch: 0.4129, r_knee: 0.6776, r_ankle_pitch: 0.3327,
    r_ankle_roll: 0.0311}
- beat: 1.875
  pose: {head_pan: -0.0033, head_tilt: -0.0533, l_shoulder_pitch: 0.9065, l_shoulder_roll: 1.5266, l_elbow: 0.7428, r_shoulder_pitch: 0.3503, r_shoulder_roll: -1.4804, r_elbow: 0.678, l_hip_yaw: 0.0007,
    l_hip_roll: 0.0295, l_hip_pitch: 0.3831, l_knee: 0.676, l_ankle_pitch: 0.3591, l_ankle_roll: -0.0298, r_hip_yaw: -0.0033, r_hip_roll: -0.0309, r_hip_pitch: 0.4108, r_knee: 0.6776, r_ankle_pitch: 0.3331,
    r_ankle_roll: 0.0308}
- beat: 2
  pose: {head_pan: -0.0056, head_tilt: -0.0532, l_shoulder_pitch: 0.7739, l_shoulder_roll: 1.5349, l_elbow: 0.7499, r_shoulder_pitch: 0.3469, r_shoulder_roll: -1.4769, r_elbow: 0.6813, l_hip_yaw: 0.0014,
    l_hip_roll: 0.0307, l_hip_pitch: 0.3818, l_knee: 0.6772, l_ankle_pitch: 0.3602, l_ankle_roll: -0.0302, r_hip_yaw: -0.0026, r_hip_roll: -0.0298, r_hip_pitch: 0.409, r_knee: 0.6774, r_ankle_pitch: 0.3332,
    r_ankle_roll: 0.0304}
- beat: 2.125
  pose: {head_pan: -0.0078, head_tilt: -0.0521, l_shoulder_pitch: 0.6622, l_shoulder_roll: 1.5398, l_elbow: 0.7534, r_shoulder_pitch: 0.3534, r_shoulder_roll: -1.4717, r_elbow: 0.6842, l_hip_yaw: 0.0024,
    l_hip_roll: 0.032, l_hip_pitch: 0.3807, l_knee: 0.6784, l_ankle_pitch: 0.3613, l_ankle_roll: -0.0307, r_hip_yaw: -0.0015, r_hip_roll: -0.0285, r_hip_pitch: 0.4074, r_knee: 0.6771, r_ankle_pitch: 0.3332,
    r_ankle_roll: 0.0299}
- beat: 2.25
  pose: {head_pan: -0.01, head_tilt: -0.0504, l_shoulder_pitch: 0.5768, l_shoulder_roll: 1.541, l_elbow: 0.755, r_shoulder_pitch: 0.3628, r_shoulder_roll: -1.4652, r_elbow: 0.6875, l_hip_yaw: 0.0038, l_hip_roll: 0.0334,
    l_hip_pitch: 0.3799, l_knee: 0.6797, l_ankle_pitch: 0.3623, l_ankle_roll: -0.0312, r_hip_yaw: -0.0, r_hip_roll: -0.0271, r_hip_pitch: 0.4062, r_knee: 0.6766, r_ankle_pitch: 0.3329, r_ankle_roll: 0.0294}
- beat: 2.375
  pose: {head_pan: -0.012, head_tilt: -0.0484, l_shoulder_pitch: 0.5112, l_shoulder_roll: 1.5399, l_elbow: 0.7562, r_shoulder_pitch: 0.372, r_shoulder_roll: -1.4579, r_elbow: 0.6913, l_hip_yaw: 0.0055,
    l_hip_roll: 0.0353, l_hip_pitch: 0.3795, l_knee: 0.681, l_ankle_pitch: 0.3634, l_ankle_roll: -0.0319, r_hip_yaw: 0.0017, r_hip_roll: -0.0253, r_hip_pitch: 0.4053, r_knee: 0.6757, r_ankle_pitch: 0.3323,
    r_ankle_roll: 0.0287}
- beat: 2.5
  pose: {head_pan: -0.0136, head_tilt: -0.0457, l_shoulder_pitch: 0.4624, l_shoulder_roll: 1.5379, l_elbow: 0.7576, r_shoulder_pitch: 0.3802, r_shoulder_roll: -1.4498, r_elbow: 0.6947, l_hip_yaw: 0.0075,
    l_hip_roll: 0.0377, l_hip_pitch: 0.3799, l_knee: 0.6826, l_ankle_pitch: 0.3644, l_ankle_roll: -0.0328, r_hip_yaw: 0.0038, r_hip_roll: -0.0229, r_hip_pitch: 0.4048, r_knee: 0.6743, r_ankle_pitch: 0.3311,
    r_ankle_roll: 0.0279}
- beat: 2.625
  pose: {head_pan: -0.0151, head_tilt: -0.0424, l_shoulder_pitch: 0.4268, l_shoulder_roll: 1.5359, l_elbow: 0.7592, r_shoulder_pitch: 0.3864, r_shoulder_roll: -1.441, r_elbow: 0.6971, l_hip_yaw: 0.0099,
    l_hip_roll: 0.0408, l_hip_pitch: 0.3811, l_knee: 0.6845, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0339, r_hip_yaw: 0.0061, r_hip_roll: -0.0197, r_hip_pitch: 0.4048, r_knee: 0.6722, r_ankle_pitch: 0.3293,
    r_ankle_roll: 0.0267}
- beat: 2.75
  pose: {head_pan: -0.0165, head_tilt: -0.0384, l_shoulder_pitch: 0.3967, l_shoulder_roll: 1.534, l_elbow: 0.7619, r_shoulder_pitch: 0.3889, r_shoulder_roll: -1.433, r_elbow: 0.6984, l_hip_yaw: 0.0122,
    l_hip_roll: 0.0444, l_hip_pitch: 0.3835, l_knee: 0.6864, l_ankle_pitch: 0.366, l_ankle_roll: -0.0352, r_hip_yaw: 0.0083, r_hip_roll: -0.0161, r_hip_pitch: 0.4056, r_knee: 0.6695, r_ankle_pitch: 0.3269,
    r_ankle_roll: 0.0255}
- beat: 2.875
  pose: {head_pan: -0.0177, head_tilt: -0.0339, l_shoulder_pitch: 0.3697, l_shoulder_roll: 1.5322, l_elbow: 0.7659, r_shoulder_pitch: 0.3871, r_shoulder_roll: -1.4265, r_elbow: 0.6999, l_hip_yaw: 0.0142,
    l_hip_roll: 0.048, l_hip_pitch: 0.387, l_knee: 0.6881, l_ankle_pitch: 0.3661, l_ankle_roll: -0.0365, r_hip_yaw: 0.0103, r_hip_roll: -0.0126, r_hip_pitch: 0.4074, r_knee: 0.6665, r_ankle_pitch: 0.324,
    r_ankle_roll: 0.0242}
- beat: 3
  pose: {head_pan: -0.0185, head_tilt: -0.029, l_shoulder_pitch: 0.3537, l_shoulder_roll: 1.5299, l_elbow: 0.7701, r_shoulder_pitch: 0.3843, r_shoulder_roll: -1.4213, r_elbow: 0.7017, l_hip_yaw: 0.0159,
    l_hip_roll: 0.0513, l_hip_pitch: 0.3916, l_knee: 0.6894, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0377, r_hip_yaw: 0.0118, r_hip_roll: -0.0093, r_hip_pitch: 0.4102, r_knee: 0.6634, r_ankle_pitch: 0.3207,
    r_ankle_roll: 0.0231}
- beat: 3.125
  pose: {head_pan: -0.0189, head_tilt: -0.024, l_shoulder_pitch: 0.3563, l_shoulder_roll: 1.5269, l_elbow: 0.7732, r_shoulder_pitch: 0.3848, r_shoulder_roll: -1.4169, r_elbow: 0.7034, l_hip_yaw: 0.0174,
    l_hip_roll: 0.0541, l_hip_pitch: 0.3968, l_knee: 0.6902, l_ankle_pitch: 0.3643, l_ankle_roll: -0.0387, r_hip_yaw: 0.0131, r_hip_roll: -0.0065, r_hip_pitch: 0.4138, r_knee: 0.6602, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.0221}
- beat: 3.25
  pose: {head_pan: -0.0192, head_tilt: -0.0195, l_shoulder_pitch: 0.3756, l_shoulder_roll: 1.5239, l_elbow: 0.7743, r_shoulder_pitch: 0.3903, r_shoulder_roll: -1.4133, r_elbow: 0.7049, l_hip_yaw: 0.0187,
    l_hip_roll: 0.0566, l_hip_pitch: 0.4022, l_knee: 0.6907, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0395, r_hip_yaw: 0.0142, r_hip_roll: -0.004, r_hip_pitch: 0.4178, r_knee: 0.6572, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0212}
- beat: 3.375
  pose: {head_pan: -0.0196, head_tilt: -0.0159, l_shoulder_pitch: 0.3986, l_shoulder_roll: 1.5214, l_elbow: 0.7744, r_shoulder_pitch: 0.3975, r_shoulder_roll: -1.4105, r_elbow: 0.7065, l_hip_yaw: 0.0198,
    l_hip_roll: 0.0586, l_hip_pitch: 0.4075, l_knee: 0.6911, l_ankle_pitch: 0.3613, l_ankle_roll: -0.0403, r_hip_yaw: 0.0151, r_hip_roll: -0.0019, r_hip_pitch: 0.4217, r_knee: 0.6545, r_ankle_pitch: 0.3104,
    r_ankle_roll: 0.0205}
- beat: 3.5
  pose: {head_pan: -0.0198, head_tilt: -0.0136, l_shoulder_pitch: 0.4178, l_shoulder_roll: 1.5192, l_elbow: 0.7745, r_shoulder_pitch: 0.4026, r_shoulder_roll: -1.4084, r_elbow: 0.7081, l_hip_yaw: 0.0206,
    l_hip_roll: 0.0603, l_hip_pitch: 0.4121, l_knee: 0.6913, l_ankle_pitch: 0.3599, l_ankle_roll: -0.0409, r_hip_yaw: 0.0157, r_hip_roll: -0.0003, r_hip_pitch: 0.4252, r_knee: 0.6522, r_ankle_pitch: 0.3076,
    r_ankle_roll: 0.0199}
- beat: 3.625
  pose: {head_pan: -0.0196, head_tilt: -0.0127, l_shoulder_pitch: 0.4295, l_shoulder_roll: 1.5173, l_elbow: 0.7748, r_shoulder_pitch: 0.4063, r_shoulder_roll: -1.4069, r_elbow: 0.7094, l_hip_yaw: 0.0212,
    l_hip_roll: 0.0615, l_hip_pitch: 0.4156, l_knee: 0.6913, l_ankle_pitch: 0.3588, l_ankle_roll: -0.0413, r_hip_yaw: 0.0162, r_hip_roll: 0.0009, r_hip_pitch: 0.4279, r_knee: 0.6505, r_ankle_pitch: 0.3054,
    r_ankle_roll: 0.0195}
- beat: 3.75
  pose: {head_pan: -0.0193, head_tilt: -0.0131, l_shoulder_pitch: 0.4312, l_shoulder_roll: 1.516, l_elbow: 0.7754, r_shoulder_pitch: 0.41, r_shoulder_roll: -1.4059, r_elbow: 0.7107, l_hip_yaw: 0.0219, l_hip_roll: 0.062,
    l_hip_pitch: 0.4177, l_knee: 0.6913, l_ankle_pitch: 0.3581, l_ankle_roll: -0.0415, r_hip_yaw: 0.0168, r_hip_roll: 0.0015, r_hip_pitch: 0.4297, r_knee: 0.6495, r_ankle_pitch: 0.304, r_ankle_roll: 0.0192}
- beat: 3.875
  pose: {head_pan: -0.0189, head_tilt: -0.0141, l_shoulder_pitch: 0.4274, l_shoulder_roll: 1.5152, l_elbow: 0.7763, r_shoulder_pitch: 0.4121, r_shoulder_roll: -1.4056, r_elbow: 0.7128, l_hip_yaw: 0.0226,
    l_hip_roll: 0.0621, l_hip_pitch: 0.4189, l_knee: 0.6912, l_ankle_pitch: 0.3576, l_ankle_roll: -0.0416, r_hip_yaw: 0.0174, r_hip_roll: 0.0015, r_hip_pitch: 0.431, r_knee: 0.649, r_ankle_pitch: 0.3032,
    r_ankle_roll: 0.0192}
- beat: 4
  pose: {head_pan: -0.0184, head_tilt: -0.0154, l_shoulder_pitch: 0.4233, l_shoulder_roll: 1.5146, l_elbow: 0.7773, r_shoulder_pitch: 0.4126, r_shoulder_roll: -1.4054, r_elbow: 0.7154, l_hip_yaw: 0.0233,
    l_hip_roll: 0.0617, l_hip_pitch: 0.4195, l_knee: 0.6908, l_ankle_pitch: 0.3572, l_ankle_roll: -0.0414, r_hip_yaw: 0.0181, r_hip_roll: 0.0012, r_hip_pitch: 0.4319, r_knee: 0.6489, r_ankle_pitch: 0.3027,
    r_ankle_roll: 0.0193}
- beat: 4.125
  pose: {head_pan: -0.0179, head_tilt: -0.0167, l_shoulder_pitch: 0.4239, l_shoulder_roll: 1.5137, l_elbow: 0.7781, r_shoulder_pitch: 0.4141, r_shoulder_roll: -1.4054, r_elbow: 0.7174, l_hip_yaw: 0.024,
    l_hip_roll: 0.0609, l_hip_pitch: 0.4195, l_knee: 0.6903, l_ankle_pitch: 0.3569, l_ankle_roll: -0.0412, r_hip_yaw: 0.0187, r_hip_roll: 0.0004, r_hip_pitch: 0.4326, r_knee: 0.6492, r_ankle_pitch: 0.3025,
    r_ankle_roll: 0.0196}
- beat: 4.25
  pose: {head_pan: -0.0175, head_tilt: -0.0181, l_shoulder_pitch: 0.4319, l_shoulder_roll: 1.5125, l_elbow: 0.7777, r_shoulder_pitch: 0.4192, r_shoulder_roll: -1.4058, r_elbow: 0.718, l_hip_yaw: 0.0245,
    l_hip_roll: 0.0597, l_hip_pitch: 0.4188, l_knee: 0.6897, l_ankle_pitch: 0.3568, l_ankle_roll: -0.0407, r_hip_yaw: 0.0193, r_hip_roll: -0.0008, r_hip_pitch: 0.4329, r_knee: 0.6499, r_ankle_pitch: 0.3028,
    r_ankle_roll: 0.02}
- beat: 4.375
  pose: {head_pan: -0.0174, head_tilt: -0.0195, l_shoulder_pitch: 0.4463, l_shoulder_roll: 1.5114, l_elbow: 0.7756, r_shoulder_pitch: 0.4265, r_shoulder_roll: -1.4069, r_elbow: 0.7175, l_hip_yaw: 0.0251,
    l_hip_roll: 0.0581, l_hip_pitch: 0.4176, l_knee: 0.6889, l_ankle_pitch: 0.3567, l_ankle_roll: -0.0402, r_hip_yaw: 0.0199, r_hip_roll: -0.0024, r_hip_pitch: 0.4328, r_knee: 0.651, r_ankle_pitch: 0.3035,
    r_ankle_roll: 0.0206}
- beat: 4.5
  pose: {head_pan: -0.0175, head_tilt: -0.0205, l_shoulder_pitch: 0.4651, l_shoulder_roll: 1.5106, l_elbow: 0.7721, r_shoulder_pitch: 0.4335, r_shoulder_roll: -1.4086, r_elbow: 0.7165, l_hip_yaw: 0.0256,
    l_hip_roll: 0.0562, l_hip_pitch: 0.4159, l_knee: 0.6879, l_ankle_pitch: 0.3568, l_ankle_roll: -0.0395, r_hip_yaw: 0.0204, r_hip_roll: -0.0043, r_hip_pitch: 0.4325, r_knee: 0.6523, r_ankle_pitch: 0.3044,
    r_ankle_roll: 0.0212}
- beat: 4.625
  pose: {head_pan: -0.0176, head_tilt: -0.0209, l_shoulder_pitch: 0.4828, l_shoulder_roll: 1.5104, l_elbow: 0.7687, r_shoulder_pitch: 0.4385, r_shoulder_roll: -1.4108, r_elbow: 0.7153, l_hip_yaw: 0.026,
    l_hip_roll: 0.0543, l_hip_pitch: 0.4139, l_knee: 0.687, l_ankle_pitch: 0.357, l_ankle_roll: -0.0388, r_hip_yaw: 0.0209, r_hip_roll: -0.0062, r_hip_pitch: 0.432, r_knee: 0.6538, r_ankle_pitch: 0.3055,
    r_ankle_roll: 0.0219}
- beat: 4.75
  pose: {head_pan: -0.0178, head_tilt: -0.021, l_shoulder_pitch: 0.4904, l_shoulder_roll: 1.5111, l_elbow: 0.767, r_shoulder_pitch: 0.4395, r_shoulder_roll: -1.4134, r_elbow: 0.7141, l_hip_yaw: 0.0263,
    l_hip_roll: 0.0525, l_hip_pitch: 0.4118, l_knee: 0.6863, l_ankle_pitch: 0.3573, l_ankle_roll: -0.0382, r_hip_yaw: 0.0213, r_hip_roll: -0.008, r_hip_pitch: 0.4312, r_knee: 0.6552, r_ankle_pitch: 0.3067,
    r_ankle_roll: 0.0225}
- beat: 4.875
  pose: {head_pan: -0.0181, head_tilt: -0.021, l_shoulder_pitch: 0.4836, l_shoulder_roll: 1.513, l_elbow: 0.7673, r_shoulder_pitch: 0.4352, r_shoulder_roll: -1.4163, r_elbow: 0.7132, l_hip_yaw: 0.0266,
    l_hip_roll: 0.0509, l_hip_pitch: 0.4097, l_knee: 0.6856, l_ankle_pitch: 0.3577, l_ankle_roll: -0.0376, r_hip_yaw: 0.0217, r_hip_roll: -0.0096, r_hip_pitch: 0.4303, r_knee: 0.6566, r_ankle_pitch: 0.308,
    r_ankle_roll: 0.0231}
- beat: 5
  pose: {head_pan: -0.0185, head_tilt: -0.0209, l_shoulder_pitch: 0.4661, l_shoulder_roll: 1.5157, l_elbow: 0.7688, r_shoulder_pitch: 0.4276, r_shoulder_roll: -1.4191, r_elbow: 0.7126, l_hip_yaw: 0.027,
    l_hip_roll: 0.0494, l_hip_pitch: 0.4075, l_knee: 0.6851, l_ankle_pitch: 0.3582, l_ankle_roll: -0.0371, r_hip_yaw: 0.0221, r_hip_roll: -0.0111, r_hip_pitch: 0.4292, r_knee: 0.6579, r_ankle_pitch: 0.3092,
    r_ankle_roll: 0.0236}
- beat: 5.125
  pose: {head_pan: -0.0189, head_tilt: -0.021, l_shoulder_pitch: 0.4487, l_shoulder_roll: 1.518, l_elbow: 0.7697, r_shoulder_pitch: 0.4218, r_shoulder_roll: -1.4212, r_elbow: 0.7124, l_hip_yaw: 0.0274,
    l_hip_roll: 0.048, l_hip_pitch: 0.405, l_knee: 0.6847, l_ankle_pitch: 0.3589, l_ankle_roll: -0.0366, r_hip_yaw: 0.0226, r_hip_roll: -0.0125, r_hip_pitch: 0.4279, r_knee: 0.6593, r_ankle_pitch: 0.3105,
    r_ankle_roll: 0.0241}
- beat: 5.25
  pose: {head_pan: -0.0188, head_tilt: -0.0214, l_shoulder_pitch: 0.4429, l_shoulder_roll: 1.5186, l_elbow: 0.7696, r_shoulder_pitch: 0.4204, r_shoulder_roll: -1.4224, r_elbow: 0.7122, l_hip_yaw: 0.0279,
    l_hip_roll: 0.0466, l_hip_pitch: 0.4022, l_knee: 0.6843, l_ankle_pitch: 0.3597, l_ankle_roll: -0.0361, r_hip_yaw: 0.0232, r_hip_roll: -0.0139, r_hip_pitch: 0.4263, r_knee: 0.6608, r_ankle_pitch: 0.312,
    r_ankle_roll: 0.0246}
- beat: 5.375
  pose: {head_pan: -0.0184, head_tilt: -0.0217, l_shoulder_pitch: 0.4488, l_shoulder_roll: 1.5178, l_elbow: 0.769, r_shoulder_pitch: 0.4211, r_shoulder_roll: -1.4228, r_elbow: 0.7122, l_hip_yaw: 0.0284,
    l_hip_roll: 0.0452, l_hip_pitch: 0.3994, l_knee: 0.684, l_ankle_pitch: 0.3605, l_ankle_roll: -0.0356, r_hip_yaw: 0.0238, r_hip_roll: -0.0154, r_hip_pitch: 0.4247, r_knee: 0.6624, r_ankle_pitch: 0.3135,
    r_ankle_roll: 0.0251}
- beat: 5.5
  pose: {head_pan: -0.0178, head_tilt: -0.0219, l_shoulder_pitch: 0.4617, l_shoulder_roll: 1.5166, l_elbow: 0.7687, r_shoulder_pitch: 0.4224, r_shoulder_roll: -1.4227, r_elbow: 0.712, l_hip_yaw: 0.0288,
    l_hip_roll: 0.044, l_hip_pitch: 0.3968, l_knee: 0.6837, l_ankle_pitch: 0.3613, l_ankle_roll: -0.0352, r_hip_yaw: 0.0243, r_hip_roll: -0.0166, r_hip_pitch: 0.4231, r_knee: 0.6638, r_ankle_pitch: 0.315,
    r_ankle_roll: 0.0256}
- beat: 5.625
  pose: {head_pan: -0.0172, head_tilt: -0.0218, l_shoulder_pitch: 0.4767, l_shoulder_roll: 1.5158, l_elbow: 0.7691, r_shoulder_pitch: 0.4233, r_shoulder_roll: -1.4226, r_elbow: 0.7113, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0429, l_hip_pitch: 0.3946, l_knee: 0.6835, l_ankle_pitch: 0.3619, l_ankle_roll: -0.0348, r_hip_yaw: 0.0248, r_hip_roll: -0.0177, r_hip_pitch: 0.4218, r_knee: 0.6649, r_ankle_pitch: 0.3161,
    r_ankle_roll: 0.026}
- beat: 5.75
  pose: {head_pan: -0.0165, head_tilt: -0.0214, l_shoulder_pitch: 0.4877, l_shoulder_roll: 1.5156, l_elbow: 0.7703, r_shoulder_pitch: 0.4236, r_shoulder_roll: -1.4225, r_elbow: 0.7105, l_hip_yaw: 0.0296,
    l_hip_roll: 0.0421, l_hip_pitch: 0.3931, l_knee: 0.6833, l_ankle_pitch: 0.3624, l_ankle_roll: -0.0345, r_hip_yaw: 0.0252, r_hip_roll: -0.0185, r_hip_pitch: 0.421, r_knee: 0.6658, r_ankle_pitch: 0.3169,
    r_ankle_roll: 0.0262}
- beat: 5.875
  pose: {head_pan: -0.016, head_tilt: -0.021, l_shoulder_pitch: 0.4907, l_shoulder_roll: 1.5158, l_elbow: 0.7719, r_shoulder_pitch: 0.4235, r_shoulder_roll: -1.4221, r_elbow: 0.71, l_hip_yaw: 0.03, l_hip_roll: 0.0415,
    l_hip_pitch: 0.3924, l_knee: 0.6831, l_ankle_pitch: 0.3625, l_ankle_roll: -0.0343, r_hip_yaw: 0.0256, r_hip_roll: -0.0191, r_hip_pitch: 0.4208, r_knee: 0.6662, r_ankle_pitch: 0.3172, r_ankle_roll: 0.0265}
- beat: 6
  pose: {head_pan: -0.0156, head_tilt: -0.0206, l_shoulder_pitch: 0.4893, l_shoulder_roll: 1.5158, l_elbow: 0.7731, r_shoulder_pitch: 0.4229, r_shoulder_roll: -1.4214, r_elbow: 0.7098, l_hip_yaw: 0.0305,
    l_hip_roll: 0.0411, l_hip_pitch: 0.3922, l_knee: 0.6829, l_ankle_pitch: 0.3625, l_ankle_roll: -0.0342, r_hip_yaw: 0.0261, r_hip_roll: -0.0195, r_hip_pitch: 0.421, r_knee: 0.6664, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.0266}
- beat: 6.125
  pose: {head_pan: -0.0153, head_tilt: -0.0207, l_shoulder_pitch: 0.4904, l_shoulder_roll: 1.5152, l_elbow: 0.7732, r_shoulder_pitch: 0.4219, r_shoulder_roll: -1.4206, r_elbow: 0.7095, l_hip_yaw: 0.0309,
    l_hip_roll: 0.041, l_hip_pitch: 0.3924, l_knee: 0.6827, l_ankle_pitch: 0.3624, l_ankle_roll: -0.0341, r_hip_yaw: 0.0265, r_hip_roll: -0.0196, r_hip_pitch: 0.4214, r_knee: 0.6664, r_ankle_pitch: 0.317,
    r_ankle_roll: 0.0267}
- beat: 6.25
  pose: {head_pan: -0.0152, head_tilt: -0.0214, l_shoulder_pitch: 0.4919, l_shoulder_roll: 1.5142, l_elbow: 0.7725, r_shoulder_pitch: 0.4208, r_shoulder_roll: -1.4197, r_elbow: 0.7093, l_hip_yaw: 0.0312,
    l_hip_roll: 0.041, l_hip_pitch: 0.3926, l_knee: 0.6827, l_ankle_pitch: 0.3624, l_ankle_roll: -0.0341, r_hip_yaw: 0.0268, r_hip_roll: -0.0196, r_hip_pitch: 0.4216, r_knee: 0.6663, r_ankle_pitch: 0.3168,
    r_ankle_roll: 0.0266}
- beat: 6.375
  pose: {head_pan: -0.0152, head_tilt: -0.0225, l_shoulder_pitch: 0.4881, l_shoulder_roll: 1.5133, l_elbow: 0.772, r_shoulder_pitch: 0.418, r_shoulder_roll: -1.4188, r_elbow: 0.7092, l_hip_yaw: 0.0314,
    l_hip_roll: 0.0413, l_hip_pitch: 0.3927, l_knee: 0.6829, l_ankle_pitch: 0.3625, l_ankle_roll: -0.0342, r_hip_yaw: 0.0271, r_hip_roll: -0.0193, r_hip_pitch: 0.4216, r_knee: 0.6661, r_ankle_pitch: 0.3167,
    r_ankle_roll: 0.0265}
- beat: 6.5
  pose: {head_pan: -0.0154, head_tilt: -0.0237, l_shoulder_pitch: 0.4779, l_shoulder_roll: 1.513, l_elbow: 0.772, r_shoulder_pitch: 0.4125, r_shoulder_roll: -1.4179, r_elbow: 0.7091, l_hip_yaw: 0.0316,
    l_hip_roll: 0.0419, l_hip_pitch: 0.3927, l_knee: 0.6833, l_ankle_pitch: 0.3627, l_ankle_roll: -0.0344, r_hip_yaw: 0.0273, r_hip_roll: -0.0188, r_hip_pitch: 0.4214, r_knee: 0.6658, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0263}
- beat: 6.625
  pose: {head_pan: -0.0156, head_tilt: -0.0247, l_shoulder_pitch: 0.4611, l_shoulder_roll: 1.5133, l_elbow: 0.772, r_shoulder_pitch: 0.4044, r_shoulder_roll: -1.4169, r_elbow: 0.7086, l_hip_yaw: 0.0318,
    l_hip_roll: 0.0428, l_hip_pitch: 0.3929, l_knee: 0.6839, l_ankle_pitch: 0.363, l_ankle_roll: -0.0347, r_hip_yaw: 0.0274, r_hip_roll: -0.0179, r_hip_pitch: 0.421, r_knee: 0.6653, r_ankle_pitch: 0.3163,
    r_ankle_roll: 0.026}
- beat: 6.75
  pose: {head_pan: -0.0158, head_tilt: -0.0255, l_shoulder_pitch: 0.4369, l_shoulder_roll: 1.5144, l_elbow: 0.7718, r_shoulder_pitch: 0.3947, r_shoulder_roll: -1.4161, r_elbow: 0.7078, l_hip_yaw: 0.0321,
    l_hip_roll: 0.0438, l_hip_pitch: 0.3932, l_knee: 0.6845, l_ankle_pitch: 0.3634, l_ankle_roll: -0.0351, r_hip_yaw: 0.0277, r_hip_roll: -0.0168, r_hip_pitch: 0.4207, r_knee: 0.6647, r_ankle_pitch: 0.3159,
    r_ankle_roll: 0.0257}
- beat: 6.875
  pose: {head_pan: -0.0158, head_tilt: -0.0262, l_shoulder_pitch: 0.4074, l_shoulder_roll: 1.5159, l_elbow: 0.7712, r_shoulder_pitch: 0.3841, r_shoulder_roll: -1.4153, r_elbow: 0.7071, l_hip_yaw: 0.0323,
    l_hip_roll: 0.045, l_hip_pitch: 0.3936, l_knee: 0.6852, l_ankle_pitch: 0.3638, l_ankle_roll: -0.0355, r_hip_yaw: 0.0279, r_hip_roll: -0.0156, r_hip_pitch: 0.4205, r_knee: 0.6639, r_ankle_pitch: 0.3155,
    r_ankle_roll: 0.0253}
- beat: 7
  pose: {head_pan: -0.0156, head_tilt: -0.0267, l_shoulder_pitch: 0.3786, l_shoulder_roll: 1.5172, l_elbow: 0.7703, r_shoulder_pitch: 0.373, r_shoulder_roll: -1.4145, r_elbow: 0.7066, l_hip_yaw: 0.0326,
    l_hip_roll: 0.0461, l_hip_pitch: 0.3941, l_knee: 0.6858, l_ankle_pitch: 0.364, l_ankle_roll: -0.0359, r_hip_yaw: 0.0282, r_hip_roll: -0.0146, r_hip_pitch: 0.4204, r_knee: 0.6632, r_ankle_pitch: 0.3151,
    r_ankle_roll: 0.0249}
- beat: 7.125
  pose: {head_pan: -0.0153, head_tilt: -0.0271, l_shoulder_pitch: 0.3583, l_shoulder_roll: 1.5174, l_elbow: 0.7694, r_shoulder_pitch: 0.3628, r_shoulder_roll: -1.4136, r_elbow: 0.7062, l_hip_yaw: 0.0328,
    l_hip_roll: 0.0471, l_hip_pitch: 0.3945, l_knee: 0.6864, l_ankle_pitch: 0.3643, l_ankle_roll: -0.0363, r_hip_yaw: 0.0284, r_hip_roll: -0.0136, r_hip_pitch: 0.4202, r_knee: 0.6626, r_ankle_pitch: 0.3147,
    r_ankle_roll: 0.0245}
- beat: 7.25
  pose: {head_pan: -0.015, head_tilt: -0.027, l_shoulder_pitch: 0.3497, l_shoulder_roll: 1.5165, l_elbow: 0.7689, r_shoulder_pitch: 0.3546, r_shoulder_roll: -1.4124, r_elbow: 0.7056, l_hip_yaw: 0.0329,
    l_hip_roll: 0.0479, l_hip_pitch: 0.3949, l_knee: 0.6869, l_ankle_pitch: 0.3646, l_ankle_roll: -0.0366, r_hip_yaw: 0.0285, r_hip_roll: -0.0127, r_hip_pitch: 0.4201, r_knee: 0.6621, r_ankle_pitch: 0.3144,
    r_ankle_roll: 0.0242}
- beat: 7.375
  pose: {head_pan: -0.015, head_tilt: -0.0264, l_shoulder_pitch: 0.3485, l_shoulder_roll: 1.5153, l_elbow: 0.769, r_shoulder_pitch: 0.3479, r_shoulder_roll: -1.4113, r_elbow: 0.7051, l_hip_yaw: 0.033, l_hip_roll: 0.0487,
    l_hip_pitch: 0.3952, l_knee: 0.6874, l_ankle_pitch: 0.3648, l_ankle_roll: -0.0369, r_hip_yaw: 0.0286, r_hip_roll: -0.0119, r_hip_pitch: 0.42, r_knee: 0.6616, r_ankle_pitch: 0.3141, r_ankle_roll: 0.0239}
- beat: 7.5
  pose: {head_pan: -0.0152, head_tilt: -0.0255, l_shoulder_pitch: 0.3475, l_shoulder_roll: 1.5147, l_elbow: 0.7697, r_shoulder_pitch: 0.3425, r_shoulder_roll: -1.4104, r_elbow: 0.7048, l_hip_yaw: 0.0332,
    l_hip_roll: 0.0495, l_hip_pitch: 0.3958, l_knee: 0.6878, l_ankle_pitch: 0.3649, l_ankle_roll: -0.0371, r_hip_yaw: 0.0288, r_hip_roll: -0.0112, r_hip_pitch: 0.4201, r_knee: 0.661, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0237}
- beat: 7.625
  pose: {head_pan: -0.0156, head_tilt: -0.0247, l_shoulder_pitch: 0.3404, l_shoulder_roll: 1.5153, l_elbow: 0.7706, r_shoulder_pitch: 0.3385, r_shoulder_roll: -1.4101, r_elbow: 0.7047, l_hip_yaw: 0.0335,
    l_hip_roll: 0.05, l_hip_pitch: 0.3964, l_knee: 0.688, l_ankle_pitch: 0.3648, l_ankle_roll: -0.0373, r_hip_yaw: 0.029, r_hip_roll: -0.0106, r_hip_pitch: 0.4205, r_knee: 0.6605, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.0235}
- beat: 7.75
  pose: {head_pan: -0.0157, head_tilt: -0.0242, l_shoulder_pitch: 0.3271, l_shoulder_roll: 1.5166, l_elbow: 0.7713, r_shoulder_pitch: 0.3369, r_shoulder_roll: -1.4103, r_elbow: 0.7048, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0503, l_hip_pitch: 0.3972, l_knee: 0.6881, l_ankle_pitch: 0.3647, l_ankle_roll: -0.0374, r_hip_yaw: 0.0294, r_hip_roll: -0.0104, r_hip_pitch: 0.4211, r_knee: 0.6601, r_ankle_pitch: 0.3127,
    r_ankle_roll: 0.0234}
- beat: 7.875
  pose: {head_pan: -0.0157, head_tilt: -0.0241, l_shoulder_pitch: 0.3161, l_shoulder_roll: 1.5178, l_elbow: 0.7715, r_shoulder_pitch: 0.3382, r_shoulder_roll: -1.4107, r_elbow: 0.7048, l_hip_yaw: 0.0345,
    l_hip_roll: 0.0503, l_hip_pitch: 0.3978, l_knee: 0.688, l_ankle_pitch: 0.3644, l_ankle_roll: -0.0374, r_hip_yaw: 0.03, r_hip_roll: -0.0104, r_hip_pitch: 0.4218, r_knee: 0.6598, r_ankle_pitch: 0.3121,
    r_ankle_roll: 0.0234}
- beat: 8
  pose: {head_pan: -0.0154, head_tilt: -0.0244, l_shoulder_pitch: 0.3138, l_shoulder_roll: 1.5179, l_elbow: 0.7714, r_shoulder_pitch: 0.3424, r_shoulder_roll: -1.4113, r_elbow: 0.7047, l_hip_yaw: 0.0352,
    l_hip_roll: 0.0501, l_hip_pitch: 0.3984, l_knee: 0.6878, l_ankle_pitch: 0.3642, l_ankle_roll: -0.0373, r_hip_yaw: 0.0306, r_hip_roll: -0.0106, r_hip_pitch: 0.4226, r_knee: 0.6596, r_ankle_pitch: 0.3117,
    r_ankle_roll: 0.0235}
- beat: 8.125
  pose: {head_pan: -0.0151, head_tilt: -0.025, l_shoulder_pitch: 0.3184, l_shoulder_roll: 1.5168, l_elbow: 0.7716, r_shoulder_pitch: 0.3486, r_shoulder_roll: -1.4123, r_elbow: 0.7046, l_hip_yaw: 0.0358,
    l_hip_roll: 0.0498, l_hip_pitch: 0.3987, l_knee: 0.6875, l_ankle_pitch: 0.364, l_ankle_roll: -0.0372, r_hip_yaw: 0.0313, r_hip_roll: -0.0109, r_hip_pitch: 0.4233, r_knee: 0.6596, r_ankle_pitch: 0.3113,
    r_ankle_roll: 0.0236}
- beat: 8.25
  pose: {head_pan: -0.0147, head_tilt: -0.0256, l_shoulder_pitch: 0.3245, l_shoulder_roll: 1.5156, l_elbow: 0.7715, r_shoulder_pitch: 0.3553, r_shoulder_roll: -1.4136, r_elbow: 0.7048, l_hip_yaw: 0.0365,
    l_hip_roll: 0.0495, l_hip_pitch: 0.3989, l_knee: 0.6873, l_ankle_pitch: 0.3638, l_ankle_roll: -0.0371, r_hip_yaw: 0.0319, r_hip_roll: -0.0112, r_hip_pitch: 0.4238, r_knee: 0.6596, r_ankle_pitch: 0.3111,
    r_ankle_roll: 0.0237}
- beat: 8.375
  pose: {head_pan: -0.0144, head_tilt: -0.0258, l_shoulder_pitch: 0.3306, l_shoulder_roll: 1.5148, l_elbow: 0.771, r_shoulder_pitch: 0.3614, r_shoulder_roll: -1.4152, r_elbow: 0.7051, l_hip_yaw: 0.0371,
    l_hip_roll: 0.0491, l_hip_pitch: 0.3989, l_knee: 0.6871, l_ankle_pitch: 0.3638, l_ankle_roll: -0.037, r_hip_yaw: 0.0325, r_hip_roll: -0.0116, r_hip_pitch: 0.4242, r_knee: 0.6597, r_ankle_pitch: 0.3109,
    r_ankle_roll: 0.0239}
- beat: 8.5
  pose: {head_pan: -0.014, head_tilt: -0.0259, l_shoulder_pitch: 0.335, l_shoulder_roll: 1.5147, l_elbow: 0.7705, r_shoulder_pitch: 0.3654, r_shoulder_roll: -1.4166, r_elbow: 0.7053, l_hip_yaw: 0.0378,
    l_hip_roll: 0.0487, l_hip_pitch: 0.3986, l_knee: 0.6869, l_ankle_pitch: 0.3638, l_ankle_roll: -0.0369, r_hip_yaw: 0.0332, r_hip_roll: -0.012, r_hip_pitch: 0.4244, r_knee: 0.6599, r_ankle_pitch: 0.3109,
    r_ankle_roll: 0.024}
- beat: 8.625
  pose: {head_pan: -0.0136, head_tilt: -0.0263, l_shoulder_pitch: 0.3352, l_shoulder_roll: 1.5152, l_elbow: 0.7706, r_shoulder_pitch: 0.3661, r_shoulder_roll: -1.4177, r_elbow: 0.7053, l_hip_yaw: 0.0385,
    l_hip_roll: 0.0483, l_hip_pitch: 0.3982, l_knee: 0.6868, l_ankle_pitch: 0.3639, l_ankle_roll: -0.0367, r_hip_yaw: 0.0339, r_hip_roll: -0.0124, r_hip_pitch: 0.4244, r_knee: 0.6601, r_ankle_pitch: 0.311,
    r_ankle_roll: 0.0241}
- beat: 8.75
  pose: {head_pan: -0.013, head_tilt: -0.0268, l_shoulder_pitch: 0.3314, l_shoulder_roll: 1.5161, l_elbow: 0.7711, r_shoulder_pitch: 0.3643, r_shoulder_roll: -1.4183, r_elbow: 0.7053, l_hip_yaw: 0.039,
    l_hip_roll: 0.048, l_hip_pitch: 0.3976, l_knee: 0.6867, l_ankle_pitch: 0.3642, l_ankle_roll: -0.0366, r_hip_yaw: 0.0344, r_hip_roll: -0.0127, r_hip_pitch: 0.4242, r_knee: 0.6604, r_ankle_pitch: 0.3112,
    r_ankle_roll: 0.0243}
- beat: 8.875
  pose: {head_pan: -0.0125, head_tilt: -0.0273, l_shoulder_pitch: 0.3268, l_shoulder_roll: 1.5168, l_elbow: 0.7714, r_shoulder_pitch: 0.3616, r_shoulder_roll: -1.4188, r_elbow: 0.7048, l_hip_yaw: 0.0394,
    l_hip_roll: 0.0476, l_hip_pitch: 0.3969, l_knee: 0.6866, l_ankle_pitch: 0.3644, l_ankle_roll: -0.0365, r_hip_yaw: 0.0348, r_hip_roll: -0.0131, r_hip_pitch: 0.4239, r_knee: 0.6608, r_ankle_pitch: 0.3115,
    r_ankle_roll: 0.0244}
- beat: 9
  pose: {head_pan: -0.012, head_tilt: -0.0276, l_shoulder_pitch: 0.3243, l_shoulder_roll: 1.5172, l_elbow: 0.771, r_shoulder_pitch: 0.3596, r_shoulder_roll: -1.4193, r_elbow: 0.7038, l_hip_yaw: 0.0395,
    l_hip_roll: 0.0473, l_hip_pitch: 0.3963, l_knee: 0.6865, l_ankle_pitch: 0.3646, l_ankle_roll: -0.0364, r_hip_yaw: 0.035, r_hip_roll: -0.0134, r_hip_pitch: 0.4236, r_knee: 0.6611, r_ankle_pitch: 0.3118,
    r_ankle_roll: 0.0245}
- beat: 9.125
  pose: {head_pan: -0.0116, head_tilt: -0.0275, l_shoulder_pitch: 0.3259, l_shoulder_roll: 1.5168, l_elbow: 0.7703, r_shoulder_pitch: 0.3589, r_shoulder_roll: -1.4201, r_elbow: 0.7027, l_hip_yaw: 0.0395,
    l_hip_roll: 0.0468, l_hip_pitch: 0.3958, l_knee: 0.6863, l_ankle_pitch: 0.3646, l_ankle_roll: -0.0362, r_hip_yaw: 0.035, r_hip_roll: -0.0139, r_hip_pitch: 0.4234, r_knee: 0.6615, r_ankle_pitch: 0.3122,
    r_ankle_roll: 0.0247}
- beat: 9.25
  pose: {head_pan: -0.0112, head_tilt: -0.0271, l_shoulder_pitch: 0.3298, l_shoulder_roll: 1.5158, l_elbow: 0.77, r_shoulder_pitch: 0.3588, r_shoulder_roll: -1.4211, r_elbow: 0.702, l_hip_yaw: 0.0392, l_hip_roll: 0.0462,
    l_hip_pitch: 0.3955, l_knee: 0.6859, l_ankle_pitch: 0.3645, l_ankle_roll: -0.036, r_hip_yaw: 0.0347, r_hip_roll: -0.0145, r_hip_pitch: 0.4234, r_knee: 0.6619, r_ankle_pitch: 0.3125, r_ankle_roll: 0.0249}
- beat: 9.375
  pose: {head_pan: -0.011, head_tilt: -0.0266, l_shoulder_pitch: 0.3314, l_shoulder_roll: 1.5151, l_elbow: 0.7703, r_shoulder_pitch: 0.3584, r_shoulder_roll: -1.422, r_elbow: 0.7022, l_hip_yaw: 0.0388,
    l_hip_roll: 0.0456, l_hip_pitch: 0.3953, l_knee: 0.6855, l_ankle_pitch: 0.3642, l_ankle_roll: -0.0358, r_hip_yaw: 0.0343, r_hip_roll: -0.0151, r_hip_pitch: 0.4235, r_knee: 0.6623, r_ankle_pitch: 0.3127,
    r_ankle_roll: 0.0251}
- beat: 9.5
  pose: {head_pan: -0.0111, head_tilt: -0.0259, l_shoulder_pitch: 0.3269, l_shoulder_roll: 1.515, l_elbow: 0.7709, r_shoulder_pitch: 0.3574, r_shoulder_roll: -1.4224, r_elbow: 0.7028, l_hip_yaw: 0.0382,
    l_hip_roll: 0.0451, l_hip_pitch: 0.3954, l_knee: 0.6851, l_ankle_pitch: 0.3638, l_ankle_roll: -0.0356, r_hip_yaw: 0.0337, r_hip_roll: -0.0156, r_hip_pitch: 0.4237, r_knee: 0.6626, r_ankle_pitch: 0.3129,
    r_ankle_roll: 0.0253}
- beat: 9.625
  pose: {head_pan: -0.0113, head_tilt: -0.025, l_shoulder_pitch: 0.3169, l_shoulder_roll: 1.5159, l_elbow: 0.7709, r_shoulder_pitch: 0.3554, r_shoulder_roll: -1.4224, r_elbow: 0.703, l_hip_yaw: 0.0374,
    l_hip_roll: 0.0447, l_hip_pitch: 0.3958, l_knee: 0.6848, l_ankle_pitch: 0.3634, l_ankle_roll: -0.0354, r_hip_yaw: 0.0329, r_hip_roll: -0.016, r_hip_pitch: 0.424, r_knee: 0.6627, r_ankle_pitch: 0.313,
    r_ankle_roll: 0.0254}
- beat: 9.75
  pose: {head_pan: -0.0117, head_tilt: -0.024, l_shoulder_pitch: 0.3065, l_shoulder_roll: 1.5169, l_elbow: 0.7703, r_shoulder_pitch: 0.3513, r_shoulder_roll: -1.422, r_elbow: 0.7026, l_hip_yaw: 0.0363,
    l_hip_roll: 0.0445, l_hip_pitch: 0.3962, l_knee: 0.6845, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0353, r_hip_yaw: 0.0318, r_hip_roll: -0.0162, r_hip_pitch: 0.4243, r_knee: 0.6628, r_ankle_pitch: 0.3131,
    r_ankle_roll: 0.0255}
- beat: 9.875
  pose: {head_pan: -0.0123, head_tilt: -0.0231, l_shoulder_pitch: 0.2973, l_shoulder_roll: 1.5174, l_elbow: 0.7699, r_shoulder_pitch: 0.3448, r_shoulder_roll: -1.4215, r_elbow: 0.7023, l_hip_yaw: 0.035,
    l_hip_roll: 0.0442, l_hip_pitch: 0.3968, l_knee: 0.6842, l_ankle_pitch: 0.3624, l_ankle_roll: -0.0353, r_hip_yaw: 0.0304, r_hip_roll: -0.0164, r_hip_pitch: 0.4245, r_knee: 0.6629, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.0256}
- beat: 10
  pose: {head_pan: -0.0134, head_tilt: -0.0228, l_shoulder_pitch: 0.2871, l_shoulder_roll: 1.5173, l_elbow: 0.7702, r_shoulder_pitch: 0.3364, r_shoulder_roll: -1.4207, r_elbow: 0.7024, l_hip_yaw: 0.0334,
    l_hip_roll: 0.0439, l_hip_pitch: 0.3972, l_knee: 0.6838, l_ankle_pitch: 0.3618, l_ankle_roll: -0.0351, r_hip_yaw: 0.0289, r_hip_roll: -0.0167, r_hip_pitch: 0.4247, r_knee: 0.6631, r_ankle_pitch: 0.3135,
    r_ankle_roll: 0.0257}
- beat: 10.125
  pose: {head_pan: -0.0148, head_tilt: -0.0234, l_shoulder_pitch: 0.2726, l_shoulder_roll: 1.5166, l_elbow: 0.7704, r_shoulder_pitch: 0.3272, r_shoulder_roll: -1.42, r_elbow: 0.7029, l_hip_yaw: 0.0318,
    l_hip_roll: 0.0433, l_hip_pitch: 0.3973, l_knee: 0.6833, l_ankle_pitch: 0.3613, l_ankle_roll: -0.0349, r_hip_yaw: 0.0272, r_hip_roll: -0.0172, r_hip_pitch: 0.4247, r_knee: 0.6635, r_ankle_pitch: 0.314,
    r_ankle_roll: 0.0258}
- beat: 10.25
  pose: {head_pan: -0.016, head_tilt: -0.0247, l_shoulder_pitch: 0.2568, l_shoulder_roll: 1.5162, l_elbow: 0.7694, r_shoulder_pitch: 0.318, r_shoulder_roll: -1.4194, r_elbow: 0.7037, l_hip_yaw: 0.0302,
    l_hip_roll: 0.0425, l_hip_pitch: 0.3973, l_knee: 0.6827, l_ankle_pitch: 0.3607, l_ankle_roll: -0.0346, r_hip_yaw: 0.0256, r_hip_roll: -0.018, r_hip_pitch: 0.4248, r_knee: 0.664, r_ankle_pitch: 0.3145,
    r_ankle_roll: 0.0261}
- beat: 10.375
  pose: {head_pan: -0.0168, head_tilt: -0.0264, l_shoulder_pitch: 0.2444, l_shoulder_roll: 1.5158, l_elbow: 0.7681, r_shoulder_pitch: 0.308, r_shoulder_roll: -1.4183, r_elbow: 0.7047, l_hip_yaw: 0.0284,
    l_hip_roll: 0.0417, l_hip_pitch: 0.3972, l_knee: 0.6821, l_ankle_pitch: 0.3601, l_ankle_roll: -0.0343, r_hip_yaw: 0.0239, r_hip_roll: -0.0189, r_hip_pitch: 0.4247, r_knee: 0.6647, r_ankle_pitch: 0.3152,
    r_ankle_roll: 0.0264}
- beat: 10.5
  pose: {head_pan: -0.0174, head_tilt: -0.0284, l_shoulder_pitch: 0.2344, l_shoulder_roll: 1.5141, l_elbow: 0.7696, r_shoulder_pitch: 0.2928, r_shoulder_roll: -1.4146, r_elbow: 0.7077, l_hip_yaw: 0.0266,
    l_hip_roll: 0.0411, l_hip_pitch: 0.397, l_knee: 0.6817, l_ankle_pitch: 0.3597, l_ankle_roll: -0.0341, r_hip_yaw: 0.0221, r_hip_roll: -0.0194, r_hip_pitch: 0.4243, r_knee: 0.6653, r_ankle_pitch: 0.3159,
    r_ankle_roll: 0.0266}
- beat: 10.625
  pose: {head_pan: -0.0177, head_tilt: -0.0306, l_shoulder_pitch: 0.2163, l_shoulder_roll: 1.5055, l_elbow: 0.7783, r_shoulder_pitch: 0.2625, r_shoulder_roll: -1.4028, r_elbow: 0.7173, l_hip_yaw: 0.0245,
    l_hip_roll: 0.0408, l_hip_pitch: 0.3965, l_knee: 0.6815, l_ankle_pitch: 0.3595, l_ankle_roll: -0.034, r_hip_yaw: 0.02, r_hip_roll: -0.0198, r_hip_pitch: 0.4235, r_knee: 0.6659, r_ankle_pitch: 0.3168,
    r_ankle_roll: 0.0267}
- beat: 10.75
  pose: {head_pan: -0.0177, head_tilt: -0.0326, l_shoulder_pitch: 0.1821, l_shoulder_roll: 1.4828, l_elbow: 0.7953, r_shoulder_pitch: 0.2175, r_shoulder_roll: -1.3761, r_elbow: 0.7356, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0401, l_hip_pitch: 0.3957, l_knee: 0.6811, l_ankle_pitch: 0.3591, l_ankle_roll: -0.0338, r_hip_yaw: 0.0177, r_hip_roll: -0.0204, r_hip_pitch: 0.4226, r_knee: 0.6668, r_ankle_pitch: 0.3178,
    r_ankle_roll: 0.0268}
- beat: 10.875
  pose: {head_pan: -0.0175, head_tilt: -0.0338, l_shoulder_pitch: 0.1361, l_shoulder_roll: 1.4396, l_elbow: 0.8178, r_shoulder_pitch: 0.1719, r_shoulder_roll: -1.3297, r_elbow: 0.7599, l_hip_yaw: 0.0198,
    l_hip_roll: 0.0389, l_hip_pitch: 0.3951, l_knee: 0.6803, l_ankle_pitch: 0.3584, l_ankle_roll: -0.0335, r_hip_yaw: 0.0154, r_hip_roll: -0.0216, r_hip_pitch: 0.4222, r_knee: 0.668, r_ankle_pitch: 0.3189,
    r_ankle_roll: 0.0272}
- beat: 11
  pose: {head_pan: -0.0179, head_tilt: -0.0338, l_shoulder_pitch: 0.0879, l_shoulder_roll: 1.3725, l_elbow: 0.8407, r_shoulder_pitch: 0.142, r_shoulder_roll: -1.262, r_elbow: 0.7849, l_hip_yaw: 0.0182,
    l_hip_roll: 0.0373, l_hip_pitch: 0.3948, l_knee: 0.6791, l_ankle_pitch: 0.3574, l_ankle_roll: -0.0331, r_hip_yaw: 0.0138, r_hip_roll: -0.0232, r_hip_pitch: 0.4226, r_knee: 0.6692, r_ankle_pitch: 0.3197,
    r_ankle_roll: 0.0276}
- beat: 11.125
  pose: {head_pan: -0.0199, head_tilt: -0.0324, l_shoulder_pitch: 0.0364, l_shoulder_roll: 1.2786, l_elbow: 0.862, r_shoulder_pitch: 0.1296, r_shoulder_roll: -1.1717, r_elbow: 0.8118, l_hip_yaw: 0.0184,
    l_hip_roll: 0.0359, l_hip_pitch: 0.3951, l_knee: 0.6778, l_ankle_pitch: 0.3565, l_ankle_roll: -0.0327, r_hip_yaw: 0.014, r_hip_roll: -0.0245, r_hip_pitch: 0.424, r_knee: 0.6699, r_ankle_pitch: 0.3197,
    r_ankle_roll: 0.0279}
- beat: 11.25
  pose: {head_pan: -0.0239, head_tilt: -0.0303, l_shoulder_pitch: -0.0189, l_shoulder_roll: 1.1618, l_elbow: 0.8834, r_shoulder_pitch: 0.1193, r_shoulder_roll: -1.0647, r_elbow: 0.8431, l_hip_yaw: 0.0205,
    l_hip_roll: 0.0349, l_hip_pitch: 0.3958, l_knee: 0.6767, l_ankle_pitch: 0.3561, l_ankle_roll: -0.0325, r_hip_yaw: 0.0159, r_hip_roll: -0.0256, r_hip_pitch: 0.426, r_knee: 0.6699, r_ankle_pitch: 0.3191,
    r_ankle_roll: 0.0281}
- beat: 11.375
  pose: {head_pan: -0.0295, head_tilt: -0.0279, l_shoulder_pitch: -0.0715, l_shoulder_roll: 1.0284, l_elbow: 0.9046, r_shoulder_pitch: 0.1023, r_shoulder_roll: -0.9486, r_elbow: 0.8749, l_hip_yaw: 0.0235,
    l_hip_roll: 0.034, l_hip_pitch: 0.3968, l_knee: 0.6757, l_ankle_pitch: 0.3561, l_ankle_roll: -0.0323, r_hip_yaw: 0.0188, r_hip_roll: -0.0265, r_hip_pitch: 0.4284, r_knee: 0.6696, r_ankle_pitch: 0.3184,
    r_ankle_roll: 0.0284}
- beat: 11.5
  pose: {head_pan: -0.0363, head_tilt: -0.0259, l_shoulder_pitch: -0.1135, l_shoulder_roll: 0.8886, l_elbow: 0.9231, r_shoulder_pitch: 0.0798, r_shoulder_roll: -0.8291, r_elbow: 0.8984, l_hip_yaw: 0.0266,
    l_hip_roll: 0.0333, l_hip_pitch: 0.398, l_knee: 0.6747, l_ankle_pitch: 0.3564, l_ankle_roll: -0.032, r_hip_yaw: 0.0217, r_hip_roll: -0.0272, r_hip_pitch: 0.4308, r_knee: 0.6688, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0287}
- beat: 11.625
  pose: {head_pan: -0.0429, head_tilt: -0.0246, l_shoulder_pitch: -0.1366, l_shoulder_roll: 0.7525, l_elbow: 0.9339, r_shoulder_pitch: 0.0583, r_shoulder_roll: -0.7101, r_elbow: 0.9065, l_hip_yaw: 0.0288,
    l_hip_roll: 0.0332, l_hip_pitch: 0.4, l_knee: 0.6741, l_ankle_pitch: 0.3565, l_ankle_roll: -0.0318, r_hip_yaw: 0.0238, r_hip_roll: -0.0273, r_hip_pitch: 0.4332, r_knee: 0.6675, r_ankle_pitch: 0.3167,
    r_ankle_roll: 0.0289}
- beat: 11.75
  pose: {head_pan: -0.0483, head_tilt: -0.0238, l_shoulder_pitch: -0.1389, l_shoulder_roll: 0.624, l_elbow: 0.9322, r_shoulder_pitch: 0.0405, r_shoulder_roll: -0.5977, r_elbow: 0.8982, l_hip_yaw: 0.0297,
    l_hip_roll: 0.0337, l_hip_pitch: 0.4031, l_knee: 0.6738, l_ankle_pitch: 0.3561, l_ankle_roll: -0.0318, r_hip_yaw: 0.0245, r_hip_roll: -0.0267, r_hip_pitch: 0.4357, r_knee: 0.6657, r_ankle_pitch: 0.3153,
    r_ankle_roll: 0.0289}
- beat: 11.875
  pose: {head_pan: -0.0518, head_tilt: -0.0228, l_shoulder_pitch: -0.1215, l_shoulder_roll: 0.5068, l_elbow: 0.9143, r_shoulder_pitch: 0.0269, r_shoulder_roll: -0.4984, r_elbow: 0.8748, l_hip_yaw: 0.0284,
    l_hip_roll: 0.0346, l_hip_pitch: 0.4074, l_knee: 0.6735, l_ankle_pitch: 0.3548, l_ankle_roll: -0.0318, r_hip_yaw: 0.023, r_hip_roll: -0.0259, r_hip_pitch: 0.4386, r_knee: 0.6636, r_ankle_pitch: 0.3136,
    r_ankle_roll: 0.0289}
- beat: 12
  pose: {head_pan: -0.0531, head_tilt: -0.0208, l_shoulder_pitch: -0.0881, l_shoulder_roll: 0.407, l_elbow: 0.881, r_shoulder_pitch: 0.0181, r_shoulder_roll: -0.4171, r_elbow: 0.8389, l_hip_yaw: 0.0246,
    l_hip_roll: 0.0349, l_hip_pitch: 0.4125, l_knee: 0.6728, l_ankle_pitch: 0.3523, l_ankle_roll: -0.0316, r_hip_yaw: 0.019, r_hip_roll: -0.0255, r_hip_pitch: 0.4418, r_knee: 0.6618, r_ankle_pitch: 0.3121,
    r_ankle_roll: 0.0291}
- beat: 12.125
  pose: {head_pan: -0.0536, head_tilt: -0.0178, l_shoulder_pitch: -0.0447, l_shoulder_roll: 0.3324, l_elbow: 0.842, r_shoulder_pitch: 0.0154, r_shoulder_roll: -0.3577, r_elbow: 0.7951, l_hip_yaw: 0.0193,
    l_hip_roll: 0.0342, l_hip_pitch: 0.4178, l_knee: 0.6713, l_ankle_pitch: 0.3488, l_ankle_roll: -0.031, r_hip_yaw: 0.0136, r_hip_roll: -0.0261, r_hip_pitch: 0.4455, r_knee: 0.6609, r_ankle_pitch: 0.3107,
    r_ankle_roll: 0.0296}
- beat: 12.25
  pose: {head_pan: -0.055, head_tilt: -0.0139, l_shoulder_pitch: 0.0024, l_shoulder_roll: 0.2854, l_elbow: 0.8128, r_shoulder_pitch: 0.0185, r_shoulder_roll: -0.3218, r_elbow: 0.751, l_hip_yaw: 0.0142,
    l_hip_roll: 0.0324, l_hip_pitch: 0.4233, l_knee: 0.6689, l_ankle_pitch: 0.3443, l_ankle_roll: -0.0301, r_hip_yaw: 0.0083, r_hip_roll: -0.0278, r_hip_pitch: 0.4503, r_knee: 0.6607, r_ankle_pitch: 0.3091,
    r_ankle_roll: 0.0304}
- beat: 12.375
  pose: {head_pan: -0.0573, head_tilt: -0.0086, l_shoulder_pitch: 0.0494, l_shoulder_roll: 0.2652, l_elbow: 0.8045, r_shoulder_pitch: 0.0251, r_shoulder_roll: -0.3071, r_elbow: 0.7141, l_hip_yaw: 0.0101,
    l_hip_roll: 0.0293, l_hip_pitch: 0.429, l_knee: 0.6655, l_ankle_pitch: 0.339, l_ankle_roll: -0.029, r_hip_yaw: 0.0039, r_hip_roll: -0.0309, r_hip_pitch: 0.4566, r_knee: 0.6611, r_ankle_pitch: 0.3071,
    r_ankle_roll: 0.0315}
- beat: 12.5
  pose: {head_pan: -0.0601, head_tilt: -0.0015, l_shoulder_pitch: 0.0927, l_shoulder_roll: 0.2645, l_elbow: 0.8178, r_shoulder_pitch: 0.0315, r_shoulder_roll: -0.3063, r_elbow: 0.6911, l_hip_yaw: 0.0073,
    l_hip_roll: 0.0245, l_hip_pitch: 0.4349, l_knee: 0.6608, l_ankle_pitch: 0.3328, l_ankle_roll: -0.0273, r_hip_yaw: 0.0008, r_hip_roll: -0.0356, r_hip_pitch: 0.4646, r_knee: 0.6623, r_ankle_pitch: 0.3047,
    r_ankle_roll: 0.0331}
- beat: 12.625
  pose: {head_pan: -0.0625, head_tilt: 0.0069, l_shoulder_pitch: 0.1243, l_shoulder_roll: 0.269, l_elbow: 0.8405, r_shoulder_pitch: 0.0344, r_shoulder_roll: -0.3131, r_elbow: 0.688, l_hip_yaw: 0.0064, l_hip_roll: 0.0172,
    l_hip_pitch: 0.4394, l_knee: 0.6548, l_ankle_pitch: 0.3267, l_ankle_roll: -0.0248, r_hip_yaw: -0.0003, r_hip_roll: -0.0429, r_hip_pitch: 0.4734, r_knee: 0.665, r_ankle_pitch: 0.3029, r_ankle_roll: 0.0356}
- beat: 12.75
  pose: {head_pan: -0.0645, head_tilt: 0.0148, l_shoulder_pitch: 0.1364, l_shoulder_roll: 0.2728, l_elbow: 0.8593, r_shoulder_pitch: 0.0345, r_shoulder_roll: -0.3237, r_elbow: 0.7033, l_hip_yaw: 0.0089,
    l_hip_roll: 0.0071, l_hip_pitch: 0.4404, l_knee: 0.6481, l_ankle_pitch: 0.322, l_ankle_roll: -0.0214, r_hip_yaw: 0.002, r_hip_roll: -0.053, r_hip_pitch: 0.4814, r_knee: 0.6696, r_ankle_pitch: 0.3026,
    r_ankle_roll: 0.0391}
- beat: 12.875
  pose: {head_pan: -0.0661, head_tilt: 0.0202, l_shoulder_pitch: 0.1248, l_shoulder_roll: 0.28, l_elbow: 0.8675, r_shoulder_pitch: 0.0352, r_shoulder_roll: -0.3343, r_elbow: 0.7278, l_hip_yaw: 0.0156, l_hip_roll: -0.0046,
    l_hip_pitch: 0.4364, l_knee: 0.6417, l_ankle_pitch: 0.3201, l_ankle_roll: -0.0176, r_hip_yaw: 0.0086, r_hip_roll: -0.0649, r_hip_pitch: 0.4868, r_knee: 0.6761, r_ankle_pitch: 0.3043, r_ankle_roll: 0.0431}
- beat: 13
  pose: {head_pan: -0.0677, head_tilt: 0.0217, l_shoulder_pitch: 0.0895, l_shoulder_roll: 0.2928, l_elbow: 0.8595, r_shoulder_pitch: 0.0417, r_shoulder_roll: -0.3428, r_elbow: 0.7512, l_hip_yaw: 0.0275,
    l_hip_roll: -0.0175, l_hip_pitch: 0.4261, l_knee: 0.6361, l_ankle_pitch: 0.3218, l_ankle_roll: -0.0136, r_hip_yaw: 0.0207, r_hip_roll: -0.0781, r_hip_pitch: 0.4885, r_knee: 0.6847, r_ankle_pitch: 0.3084,
    r_ankle_roll: 0.0474}
- beat: 13.125
  pose: {head_pan: -0.0696, head_tilt: 0.0212, l_shoulder_pitch: 0.0372, l_shoulder_roll: 0.3036, l_elbow: 0.8293, r_shoulder_pitch: 0.0581, r_shoulder_roll: -0.3542, r_elbow: 0.7717, l_hip_yaw: 0.0453,
    l_hip_roll: -0.0329, l_hip_pitch: 0.41, l_knee: 0.6307, l_ankle_pitch: 0.3264, l_ankle_roll: -0.0089, r_hip_yaw: 0.0388, r_hip_roll: -0.0941, r_hip_pitch: 0.4876, r_knee: 0.696, r_ankle_pitch: 0.3145,
    r_ankle_roll: 0.0527}
- beat: 13.25
  pose: {head_pan: -0.0716, head_tilt: 0.0204, l_shoulder_pitch: -0.016, l_shoulder_roll: 0.3097, l_elbow: 0.7778, r_shoulder_pitch: 0.0821, r_shoulder_roll: -0.3704, r_elbow: 0.7934, l_hip_yaw: 0.0671,
    l_hip_roll: -0.0491, l_hip_pitch: 0.3921, l_knee: 0.6256, l_ankle_pitch: 0.3323, l_ankle_roll: -0.0039, r_hip_yaw: 0.0609, r_hip_roll: -0.1111, r_hip_pitch: 0.4865, r_knee: 0.708, r_ankle_pitch: 0.3207,
    r_ankle_roll: 0.0585}
- beat: 13.375
  pose: {head_pan: -0.074, head_tilt: 0.0188, l_shoulder_pitch: -0.0554, l_shoulder_roll: 0.3183, l_elbow: 0.721, r_shoulder_pitch: 0.1046, r_shoulder_roll: -0.3841, r_elbow: 0.8175, l_hip_yaw: 0.0878,
    l_hip_roll: -0.061, l_hip_pitch: 0.3781, l_knee: 0.622, l_ankle_pitch: 0.3375, l_ankle_roll: -0.0004, r_hip_yaw: 0.0818, r_hip_roll: -0.124, r_hip_pitch: 0.4864, r_knee: 0.7168, r_ankle_pitch: 0.3245,
    r_ankle_roll: 0.0629}
- beat: 13.5
  pose: {head_pan: -0.0769, head_tilt: 0.0157, l_shoulder_pitch: -0.0734, l_shoulder_roll: 0.3344, l_elbow: 0.69, r_shoulder_pitch: 0.1113, r_shoulder_roll: -0.3887, r_elbow: 0.8437, l_hip_yaw: 0.1002,
    l_hip_roll: -0.0653, l_hip_pitch: 0.3729, l_knee: 0.6207, l_ankle_pitch: 0.3401, l_ankle_roll: 0.0005, r_hip_yaw: 0.0943, r_hip_roll: -0.1288, r_hip_pitch: 0.4879, r_knee: 0.7197, r_ankle_pitch: 0.3247,
    r_ankle_roll: 0.0643}
- beat: 13.625
  pose: {head_pan: -0.0789, head_tilt: 0.0125, l_shoulder_pitch: -0.065, l_shoulder_roll: 0.3495, l_elbow: 0.7005, r_shoulder_pitch: 0.0935, r_shoulder_roll: -0.3881, r_elbow: 0.8661, l_hip_yaw: 0.0993,
    l_hip_roll: -0.0631, l_hip_pitch: 0.3768, l_knee: 0.621, l_ankle_pitch: 0.3388, l_ankle_roll: -0.0005, r_hip_yaw: 0.0933, r_hip_roll: -0.1265, r_hip_pitch: 0.4902, r_knee: 0.7174, r_ankle_pitch: 0.3225,
    r_ankle_roll: 0.0631}
- beat: 13.75
  pose: {head_pan: -0.08, head_tilt: 0.009, l_shoulder_pitch: -0.0301, l_shoulder_roll: 0.3529, l_elbow: 0.7402, r_shoulder_pitch: 0.0563, r_shoulder_roll: -0.3859, r_elbow: 0.8726, l_hip_yaw: 0.0867, l_hip_roll: -0.0563,
    l_hip_pitch: 0.3866, l_knee: 0.6226, l_ankle_pitch: 0.335, l_ankle_roll: -0.0026, r_hip_yaw: 0.0805, r_hip_roll: -0.119, r_hip_pitch: 0.4917, r_knee: 0.7117, r_ankle_pitch: 0.3195, r_ankle_roll: 0.0605}
- beat: 13.875
  pose: {head_pan: -0.0807, head_tilt: 0.0035, l_shoulder_pitch: 0.0213, l_shoulder_roll: 0.3402, l_elbow: 0.7981, r_shoulder_pitch: 0.0102, r_shoulder_roll: -0.3801, r_elbow: 0.854, l_hip_yaw: 0.0679,
    l_hip_roll: -0.0461, l_hip_pitch: 0.398, l_knee: 0.626, l_ankle_pitch: 0.3309, l_ankle_roll: -0.0053, r_hip_yaw: 0.0615, r_hip_roll: -0.1081, r_hip_pitch: 0.4907, r_knee: 0.7044, r_ankle_pitch: 0.317,
    r_ankle_roll: 0.057}
- beat: 14
  pose: {head_pan: -0.0805, head_tilt: -0.0046, l_shoulder_pitch: 0.0739, l_shoulder_roll: 0.313, l_elbow: 0.866, r_shoulder_pitch: -0.035, r_shoulder_roll: -0.367, r_elbow: 0.8106, l_hip_yaw: 0.049, l_hip_roll: -0.0346,
    l_hip_pitch: 0.4058, l_knee: 0.631, l_ankle_pitch: 0.329, l_ankle_roll: -0.0083, r_hip_yaw: 0.0426, r_hip_roll: -0.0959, r_hip_pitch: 0.4854, r_knee: 0.6975, r_ankle_pitch: 0.3163, r_ankle_roll: 0.0533}
- beat: 14.125
  pose: {head_pan: -0.0794, head_tilt: -0.0131, l_shoulder_pitch: 0.1183, l_shoulder_roll: 0.2801, l_elbow: 0.9311, r_shoulder_pitch: -0.0743, r_shoulder_roll: -0.3482, r_elbow: 0.7587, l_hip_yaw: 0.0343,
    l_hip_roll: -0.024, l_hip_pitch: 0.4077, l_knee: 0.637, l_ankle_pitch: 0.3304, l_ankle_roll: -0.0111, r_hip_yaw: 0.0281, r_hip_roll: -0.0849, r_hip_pitch: 0.4762, r_knee: 0.6926, r_ankle_pitch: 0.3179,
    r_ankle_roll: 0.05}
- beat: 14.25
  pose: {head_pan: -0.0784, head_tilt: -0.0174, l_shoulder_pitch: 0.1564, l_shoulder_roll: 0.2529, l_elbow: 0.9742, r_shoulder_pitch: -0.1045, r_shoulder_roll: -0.3293, r_elbow: 0.718, l_hip_yaw: 0.0255,
    l_hip_roll: -0.0149, l_hip_pitch: 0.4054, l_knee: 0.6433, l_ankle_pitch: 0.3341, l_ankle_roll: -0.0137, r_hip_yaw: 0.0196, r_hip_roll: -0.0755, r_hip_pitch: 0.4655, r_knee: 0.6894, r_ankle_pitch: 0.3203,
    r_ankle_roll: 0.0472}
- beat: 14.375
  pose: {head_pan: -0.0783, head_tilt: -0.015, l_shoulder_pitch: 0.1935, l_shoulder_roll: 0.2414, l_elbow: 0.9772, r_shoulder_pitch: -0.1219, r_shoulder_roll: -0.3139, r_elbow: 0.6979, l_hip_yaw: 0.0228,
    l_hip_roll: -0.0068, l_hip_pitch: 0.4017, l_knee: 0.6495, l_ankle_pitch: 0.3386, l_ankle_roll: -0.0164, r_hip_yaw: 0.0173, r_hip_roll: -0.0674, r_hip_pitch: 0.4561, r_knee: 0.6867, r_ankle_pitch: 0.3217,
    r_ankle_roll: 0.0445}
- beat: 14.5
  pose: {head_pan: -0.0793, head_tilt: -0.0085, l_shoulder_pitch: 0.2305, l_shoulder_roll: 0.2509, l_elbow: 0.9381, r_shoulder_pitch: -0.1238, r_shoulder_roll: -0.3052, r_elbow: 0.6994, l_hip_yaw: 0.0244,
    l_hip_roll: -0.0007, l_hip_pitch: 0.3992, l_knee: 0.6539, l_ankle_pitch: 0.342, l_ankle_roll: -0.0187, r_hip_yaw: 0.0191, r_hip_roll: -0.0612, r_hip_pitch: 0.4506, r_knee: 0.6845, r_ankle_pitch: 0.3214,
    r_ankle_roll: 0.042}
- beat: 14.625
  pose: {head_pan: -0.081, head_tilt: -0.0032, l_shoulder_pitch: 0.2582, l_shoulder_roll: 0.2762, l_elbow: 0.8756, r_shoulder_pitch: -0.1082, r_shoulder_roll: -0.3065, r_elbow: 0.7119, l_hip_yaw: 0.0282,
    l_hip_roll: 0.0023, l_hip_pitch: 0.3991, l_knee: 0.6558, l_ankle_pitch: 0.343, l_ankle_roll: -0.0203, r_hip_yaw: 0.023, r_hip_roll: -0.0582, r_hip_pitch: 0.4501, r_knee: 0.6831, r_ankle_pitch: 0.3195,
    r_ankle_roll: 0.0405}
- beat: 14.75
  pose: {head_pan: -0.0831, head_tilt: -0.0011, l_shoulder_pitch: 0.2629, l_shoulder_roll: 0.308, l_elbow: 0.802, r_shoulder_pitch: -0.0759, r_shoulder_roll: -0.315, r_elbow: 0.7234, l_hip_yaw: 0.0341,
    l_hip_roll: 0.0031, l_hip_pitch: 0.4008, l_knee: 0.6557, l_ankle_pitch: 0.3427, l_ankle_roll: -0.0211, r_hip_yaw: 0.0288, r_hip_roll: -0.0575, r_hip_pitch: 0.4534, r_knee: 0.682, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0397}
- beat: 14.875
  pose: {head_pan: -0.0847, head_tilt: -0.0018, l_shoulder_pitch: 0.2331, l_shoulder_roll: 0.3366, l_elbow: 0.7215, r_shoulder_pitch: -0.0348, r_shoulder_roll: -0.3265, r_elbow: 0.7338, l_hip_yaw: 0.0431,
    l_hip_roll: 0.0024, l_hip_pitch: 0.4016, l_knee: 0.655, l_ankle_pitch: 0.343, l_ankle_roll: -0.0214, r_hip_yaw: 0.0376, r_hip_roll: -0.0583, r_hip_pitch: 0.4573, r_knee: 0.6813, r_ankle_pitch: 0.3138,
    r_ankle_roll: 0.0395}
- beat: 15
  pose: {head_pan: -0.0845, head_tilt: -0.0039, l_shoulder_pitch: 0.1621, l_shoulder_roll: 0.3523, l_elbow: 0.6444, r_shoulder_pitch: 0.0054, r_shoulder_roll: -0.3406, r_elbow: 0.7541, l_hip_yaw: 0.056,
    l_hip_roll: -0.0015, l_hip_pitch: 0.3982, l_knee: 0.6532, l_ankle_pitch: 0.3453, l_ankle_roll: -0.0205, r_hip_yaw: 0.0505, r_hip_roll: -0.0625, r_hip_pitch: 0.4603, r_knee: 0.6827, r_ankle_pitch: 0.313,
    r_ankle_roll: 0.0408}
- beat: 15.125
  pose: {head_pan: -0.0822, head_tilt: -0.0053, l_shoulder_pitch: 0.0591, l_shoulder_roll: 0.3488, l_elbow: 0.5876, r_shoulder_pitch: 0.0417, r_shoulder_roll: -0.3589, r_elbow: 0.7909, l_hip_yaw: 0.0726,
    l_hip_roll: -0.0108, l_hip_pitch: 0.3916, l_knee: 0.6489, l_ankle_pitch: 0.3482, l_ankle_roll: -0.0175, r_hip_yaw: 0.067, r_hip_roll: -0.0723, r_hip_pitch: 0.4643, r_knee: 0.6872, r_ankle_pitch: 0.3141,
    r_ankle_roll: 0.0443}
- beat: 15.25
  pose: {head_pan: -0.079, head_tilt: -0.0059, l_shoulder_pitch: -0.0529, l_shoulder_roll: 0.3284, l_elbow: 0.5555, r_shoulder_pitch: 0.0734, r_shoulder_roll: -0.3769, r_elbow: 0.8397, l_hip_yaw: 0.09,
    l_hip_roll: -0.0232, l_hip_pitch: 0.3856, l_knee: 0.6428, l_ankle_pitch: 0.35, l_ankle_roll: -0.0132, r_hip_yaw: 0.0842, r_hip_roll: -0.0853, r_hip_pitch: 0.4707, r_knee: 0.6926, r_ankle_pitch: 0.315,
    r_ankle_roll: 0.0492}
- beat: 15.375
  pose: {head_pan: -0.0769, head_tilt: -0.007, l_shoulder_pitch: -0.1462, l_shoulder_roll: 0.3012, l_elbow: 0.5418, r_shoulder_pitch: 0.0972, r_shoulder_roll: -0.386, r_elbow: 0.8881, l_hip_yaw: 0.1038,
    l_hip_roll: -0.0329, l_hip_pitch: 0.384, l_knee: 0.6377, l_ankle_pitch: 0.3504, l_ankle_roll: -0.0098, r_hip_yaw: 0.0977, r_hip_roll: -0.0957, r_hip_pitch: 0.4783, r_knee: 0.6955, r_ankle_pitch: 0.3142,
    r_ankle_roll: 0.0532}
- beat: 15.5
  pose: {head_pan: -0.0764, head_tilt: -0.008, l_shoulder_pitch: -0.1953, l_shoulder_roll: 0.2808, l_elbow: 0.5399, r_shoulder_pitch: 0.1055, r_shoulder_roll: -0.383, r_elbow: 0.9223, l_hip_yaw: 0.1084,
    l_hip_roll: -0.0364, l_hip_pitch: 0.3859, l_knee: 0.6355, l_ankle_pitch: 0.3497, l_ankle_roll: -0.0085, r_hip_yaw: 0.102, r_hip_roll: -0.0993, r_hip_pitch: 0.4831, r_knee: 0.6954, r_ankle_pitch: 0.3128,
    r_ankle_roll: 0.0547}
- beat: 15.625
  pose: {head_pan: -0.0753, head_tilt: -0.0055, l_shoulder_pitch: -0.1883, l_shoulder_roll: 0.2727, l_elbow: 0.5444, r_shoulder_pitch: 0.0951, r_shoulder_roll: -0.3775, r_elbow: 0.9367, l_hip_yaw: 0.1003,
    l_hip_roll: -0.0354, l_hip_pitch: 0.3886, l_knee: 0.6352, l_ankle_pitch: 0.3476, l_ankle_roll: -0.0087, r_hip_yaw: 0.0939, r_hip_roll: -0.0981, r_hip_pitch: 0.4829, r_knee: 0.695, r_ankle_pitch: 0.3136,
    r_ankle_roll: 0.0543}
- beat: 15.75
  pose: {head_pan: -0.0714, head_tilt: 0.0012, l_shoulder_pitch: -0.1267, l_shoulder_roll: 0.2724, l_elbow: 0.5544, r_shoulder_pitch: 0.071, r_shoulder_roll: -0.375, r_elbow: 0.9264, l_hip_yaw: 0.0796,
    l_hip_roll: -0.0322, l_hip_pitch: 0.3924, l_knee: 0.6357, l_ankle_pitch: 0.3434, l_ankle_roll: -0.0094, r_hip_yaw: 0.0733, r_hip_roll: -0.0942, r_hip_pitch: 0.479, r_knee: 0.6952, r_ankle_pitch: 0.3166,
    r_ankle_roll: 0.0529}
- beat: 15.875
  pose: {head_pan: -0.0646, head_tilt: 0.0104, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.2737, l_elbow: 0.5779, r_shoulder_pitch: 0.0427, r_shoulder_roll: -0.3735, r_elbow: 0.8903, l_hip_yaw: 0.0514,
    l_hip_roll: -0.0275, l_hip_pitch: 0.3979, l_knee: 0.6367, l_ankle_pitch: 0.3374, l_ankle_roll: -0.0104, r_hip_yaw: 0.0453, r_hip_roll: -0.0888, r_hip_pitch: 0.4739, r_knee: 0.6952, r_ankle_pitch: 0.3202,
    r_ankle_roll: 0.0512}
- beat: 16
  pose: {head_pan: -0.0575, head_tilt: 0.0183, l_shoulder_pitch: 0.0536, l_shoulder_roll: 0.2739, l_elbow: 0.6132, r_shoulder_pitch: 0.0216, r_shoulder_roll: -0.3705, r_elbow: 0.8458, l_hip_yaw: 0.027,
    l_hip_roll: -0.0227, l_hip_pitch: 0.4037, l_knee: 0.6378, l_ankle_pitch: 0.3319, l_ankle_roll: -0.0116, r_hip_yaw: 0.021, r_hip_roll: -0.0836, r_hip_pitch: 0.47, r_knee: 0.6945, r_ankle_pitch: 0.3226,
    r_ankle_roll: 0.0495}
