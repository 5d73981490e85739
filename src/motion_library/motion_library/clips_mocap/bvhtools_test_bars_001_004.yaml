# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_001_004
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 1-4, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0283, head_tilt: -0.0367, l_shoulder_pitch: -0.182, l_shoulder_roll: 1.3043, l_elbow: 0.4836, r_shoulder_pitch: -0.0425, r_shoulder_roll: -1.3045, r_elbow: 0.4675, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0091, l_hip_pitch: 0.4358, l_knee: 0.6795, l_ankle_pitch: 0.3192, l_ankle_roll: -0.0053, r_hip_yaw: 0.0047, r_hip_roll: 0.0025, r_hip_pitch: 0.3701, r_knee: 0.6679, r_ankle_pitch: 0.3734,
    r_ankle_roll: 0.0013}
- beat: 0.125
  pose: {head_pan: 0.0284, head_tilt: -0.0369, l_shoulder_pitch: -0.1823, l_shoulder_roll: 1.3293, l_elbow: 0.4836, r_shoulder_pitch: -0.0426, r_shoulder_roll: -1.3296, r_elbow: 0.4671, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0095, l_hip_pitch: 0.4364, l_knee: 0.6796, l_ankle_pitch: 0.3189, l_ankle_roll: -0.0055, r_hip_yaw: 0.0047, r_hip_roll: 0.0029, r_hip_pitch: 0.3706, r_knee: 0.6677, r_ankle_pitch: 0.3729,
    r_ankle_roll: 0.0011}
- beat: 0.25
  pose: {head_pan: 0.0284, head_tilt: -0.037, l_shoulder_pitch: -0.182, l_shoulder_roll: 1.3522, l_elbow: 0.4841, r_shoulder_pitch: -0.0421, r_shoulder_roll: -1.3527, r_elbow: 0.4668, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0101, l_hip_pitch: 0.4373, l_knee: 0.6798, l_ankle_pitch: 0.3185, l_ankle_roll: -0.0057, r_hip_yaw: 0.0047, r_hip_roll: 0.0035, r_hip_pitch: 0.3711, r_knee: 0.6672, r_ankle_pitch: 0.3722,
    r_ankle_roll: 0.0009}
- beat: 0.375
  pose: {head_pan: 0.0282, head_tilt: -0.0372, l_shoulder_pitch: -0.1782, l_shoulder_roll: 1.3602, l_elbow: 0.4861, r_shoulder_pitch: -0.041, r_shoulder_roll: -1.3611, r_elbow: 0.4666, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0112, l_hip_pitch: 0.4385, l_knee: 0.6802, l_ankle_pitch: 0.3183, l_ankle_roll: -0.006, r_hip_yaw: 0.0046, r_hip_roll: 0.0046, r_hip_pitch: 0.3716, r_knee: 0.6664, r_ankle_pitch: 0.3714,
    r_ankle_roll: 0.0006}
- beat: 0.5
  pose: {head_pan: 0.0279, head_tilt: -0.0374, l_shoulder_pitch: -0.1728, l_shoulder_roll: 1.3603, l_elbow: 0.4902, r_shoulder_pitch: -0.0395, r_shoulder_roll: -1.3612, r_elbow: 0.4666, l_hip_yaw: 0.0049,
    l_hip_roll: 0.0128, l_hip_pitch: 0.4399, l_knee: 0.6811, l_ankle_pitch: 0.3183, l_ankle_roll: -0.0066, r_hip_yaw: 0.0044, r_hip_roll: 0.0063, r_hip_pitch: 0.3718, r_knee: 0.6652, r_ankle_pitch: 0.3705,
    r_ankle_roll: 0.0}
- beat: 0.625
  pose: {head_pan: 0.0277, head_tilt: -0.0375, l_shoulder_pitch: -0.1726, l_shoulder_roll: 1.3604, l_elbow: 0.4957, r_shoulder_pitch: -0.0394, r_shoulder_roll: -1.36, r_elbow: 0.4676, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0146, l_hip_pitch: 0.4412, l_knee: 0.682, l_ankle_pitch: 0.3184, l_ankle_roll: -0.0072, r_hip_yaw: 0.0041, r_hip_roll: 0.008, r_hip_pitch: 0.3719, r_knee: 0.664, r_ankle_pitch: 0.3697,
    r_ankle_roll: -0.0006}
- beat: 0.75
  pose: {head_pan: 0.0277, head_tilt: -0.0379, l_shoulder_pitch: -0.173, l_shoulder_roll: 1.3608, l_elbow: 0.4989, r_shoulder_pitch: -0.0408, r_shoulder_roll: -1.3588, r_elbow: 0.4681, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0159, l_hip_pitch: 0.442, l_knee: 0.6828, l_ankle_pitch: 0.3186, l_ankle_roll: -0.0076, r_hip_yaw: 0.0039, r_hip_roll: 0.0093, r_hip_pitch: 0.3718, r_knee: 0.6631, r_ankle_pitch: 0.3691,
    r_ankle_roll: -0.001}
- beat: 0.875
  pose: {head_pan: 0.0278, head_tilt: -0.0382, l_shoulder_pitch: -0.1724, l_shoulder_roll: 1.361, l_elbow: 0.5002, r_shoulder_pitch: -0.0415, r_shoulder_roll: -1.3581, r_elbow: 0.468, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0166, l_hip_pitch: 0.4424, l_knee: 0.6832, l_ankle_pitch: 0.3188, l_ankle_roll: -0.0079, r_hip_yaw: 0.0038, r_hip_roll: 0.01, r_hip_pitch: 0.3716, r_knee: 0.6626, r_ankle_pitch: 0.3689,
    r_ankle_roll: -0.0013}
- beat: 1
  pose: {head_pan: 0.0279, head_tilt: -0.0383, l_shoulder_pitch: -0.1718, l_shoulder_roll: 1.3611, l_elbow: 0.5008, r_shoulder_pitch: -0.0418, r_shoulder_roll: -1.3578, r_elbow: 0.4681, l_hip_yaw: 0.0042,
    l_hip_roll: 0.017, l_hip_pitch: 0.4426, l_knee: 0.6835, l_ankle_pitch: 0.3188, l_ankle_roll: -0.008, r_hip_yaw: 0.0037, r_hip_roll: 0.0104, r_hip_pitch: 0.3715, r_knee: 0.6624, r_ankle_pitch: 0.3687,
    r_ankle_roll: -0.0014}
- beat: 1.125
  pose: {head_pan: 0.0279, head_tilt: -0.0385, l_shoulder_pitch: -0.171, l_shoulder_roll: 1.3611, l_elbow: 0.5014, r_shoulder_pitch: -0.0418, r_shoulder_roll: -1.3575, r_elbow: 0.4682, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0173, l_hip_pitch: 0.4428, l_knee: 0.6837, l_ankle_pitch: 0.3189, l_ankle_roll: -0.0081, r_hip_yaw: 0.0037, r_hip_roll: 0.0108, r_hip_pitch: 0.3715, r_knee: 0.6621, r_ankle_pitch: 0.3686,
    r_ankle_roll: -0.0015}
- beat: 1.25
  pose: {head_pan: 0.0279, head_tilt: -0.0387, l_shoulder_pitch: -0.1697, l_shoulder_roll: 1.3609, l_elbow: 0.5025, r_shoulder_pitch: -0.0413, r_shoulder_roll: -1.3571, r_elbow: 0.4689, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0179, l_hip_pitch: 0.4431, l_knee: 0.684, l_ankle_pitch: 0.319, l_ankle_roll: -0.0083, r_hip_yaw: 0.0037, r_hip_roll: 0.0113, r_hip_pitch: 0.3715, r_knee: 0.6618, r_ankle_pitch: 0.3684,
    r_ankle_roll: -0.0017}
- beat: 1.375
  pose: {head_pan: 0.0279, head_tilt: -0.0389, l_shoulder_pitch: -0.167, l_shoulder_roll: 1.3606, l_elbow: 0.5042, r_shoulder_pitch: -0.0391, r_shoulder_roll: -1.3564, r_elbow: 0.4703, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0186, l_hip_pitch: 0.4435, l_knee: 0.6844, l_ankle_pitch: 0.3191, l_ankle_roll: -0.0086, r_hip_yaw: 0.0038, r_hip_roll: 0.012, r_hip_pitch: 0.3714, r_knee: 0.6613, r_ankle_pitch: 0.368,
    r_ankle_roll: -0.0019}
- beat: 1.5
  pose: {head_pan: 0.0279, head_tilt: -0.0391, l_shoulder_pitch: -0.1615, l_shoulder_roll: 1.3602, l_elbow: 0.5062, r_shoulder_pitch: -0.0351, r_shoulder_roll: -1.3555, r_elbow: 0.4719, l_hip_yaw: 0.0045,
    l_hip_roll: 0.0193, l_hip_pitch: 0.4438, l_knee: 0.6849, l_ankle_pitch: 0.3192, l_ankle_roll: -0.0088, r_hip_yaw: 0.004, r_hip_roll: 0.0127, r_hip_pitch: 0.3714, r_knee: 0.6608, r_ankle_pitch: 0.3676,
    r_ankle_roll: -0.0022}
- beat: 1.625
  pose: {head_pan: 0.028, head_tilt: -0.0392, l_shoulder_pitch: -0.1553, l_shoulder_roll: 1.3598, l_elbow: 0.5084, r_shoulder_pitch: -0.0323, r_shoulder_roll: -1.3549, r_elbow: 0.4734, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0198, l_hip_pitch: 0.4441, l_knee: 0.6852, l_ankle_pitch: 0.3193, l_ankle_roll: -0.009, r_hip_yaw: 0.0041, r_hip_roll: 0.0132, r_hip_pitch: 0.3714, r_knee: 0.6605, r_ankle_pitch: 0.3674,
    r_ankle_roll: -0.0023}
- beat: 1.75
  pose: {head_pan: 0.0279, head_tilt: -0.0392, l_shoulder_pitch: -0.1513, l_shoulder_roll: 1.3598, l_elbow: 0.51, r_shoulder_pitch: -0.0303, r_shoulder_roll: -1.354, r_elbow: 0.4744, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0199, l_hip_pitch: 0.4443, l_knee: 0.6852, l_ankle_pitch: 0.3192, l_ankle_roll: -0.009, r_hip_yaw: 0.0042, r_hip_roll: 0.0133, r_hip_pitch: 0.3715, r_knee: 0.6604, r_ankle_pitch: 0.3672,
    r_ankle_roll: -0.0024}
- beat: 1.875
  pose: {head_pan: 0.0278, head_tilt: -0.0392, l_shoulder_pitch: -0.1488, l_shoulder_roll: 1.3599, l_elbow: 0.5108, r_shoulder_pitch: -0.029, r_shoulder_roll: -1.3533, r_elbow: 0.4749, l_hip_yaw: 0.0047,
    l_hip_roll: 0.02, l_hip_pitch: 0.4444, l_knee: 0.6853, l_ankle_pitch: 0.3192, l_ankle_roll: -0.009, r_hip_yaw: 0.0042, r_hip_roll: 0.0134, r_hip_pitch: 0.3716, r_knee: 0.6604, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2
  pose: {head_pan: 0.0279, head_tilt: -0.0393, l_shoulder_pitch: -0.1472, l_shoulder_roll: 1.36, l_elbow: 0.5113, r_shoulder_pitch: -0.0284, r_shoulder_roll: -1.3528, r_elbow: 0.4751, l_hip_yaw: 0.0047,
    l_hip_roll: 0.02, l_hip_pitch: 0.4444, l_knee: 0.6852, l_ankle_pitch: 0.3191, l_ankle_roll: -0.009, r_hip_yaw: 0.0042, r_hip_roll: 0.0134, r_hip_pitch: 0.3716, r_knee: 0.6604, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.125
  pose: {head_pan: 0.0279, head_tilt: -0.0394, l_shoulder_pitch: -0.1454, l_shoulder_roll: 1.36, l_elbow: 0.5117, r_shoulder_pitch: -0.028, r_shoulder_roll: -1.3523, r_elbow: 0.4753, l_hip_yaw: 0.0047,
    l_hip_roll: 0.02, l_hip_pitch: 0.4444, l_knee: 0.6852, l_ankle_pitch: 0.3191, l_ankle_roll: -0.009, r_hip_yaw: 0.0041, r_hip_roll: 0.0134, r_hip_pitch: 0.3716, r_knee: 0.6604, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.25
  pose: {head_pan: 0.028, head_tilt: -0.0396, l_shoulder_pitch: -0.1418, l_shoulder_roll: 1.36, l_elbow: 0.5124, r_shoulder_pitch: -0.0283, r_shoulder_roll: -1.3513, r_elbow: 0.4757, l_hip_yaw: 0.0046,
    l_hip_roll: 0.02, l_hip_pitch: 0.4444, l_knee: 0.6852, l_ankle_pitch: 0.3191, l_ankle_roll: -0.009, r_hip_yaw: 0.0041, r_hip_roll: 0.0134, r_hip_pitch: 0.3716, r_knee: 0.6604, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.375
  pose: {head_pan: 0.0279, head_tilt: -0.0399, l_shoulder_pitch: -0.1356, l_shoulder_roll: 1.3599, l_elbow: 0.5133, r_shoulder_pitch: -0.0305, r_shoulder_roll: -1.3495, r_elbow: 0.4766, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0199, l_hip_pitch: 0.4445, l_knee: 0.6851, l_ankle_pitch: 0.3189, l_ankle_roll: -0.009, r_hip_yaw: 0.0039, r_hip_roll: 0.0133, r_hip_pitch: 0.3717, r_knee: 0.6605, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.5
  pose: {head_pan: 0.0279, head_tilt: -0.0401, l_shoulder_pitch: -0.1322, l_shoulder_roll: 1.3597, l_elbow: 0.5139, r_shoulder_pitch: -0.0334, r_shoulder_roll: -1.3472, r_elbow: 0.4774, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0196, l_hip_pitch: 0.4448, l_knee: 0.6848, l_ankle_pitch: 0.3186, l_ankle_roll: -0.0089, r_hip_yaw: 0.0038, r_hip_roll: 0.013, r_hip_pitch: 0.3722, r_knee: 0.6606, r_ankle_pitch: 0.367,
    r_ankle_roll: -0.0023}
- beat: 2.625
  pose: {head_pan: 0.0281, head_tilt: -0.0402, l_shoulder_pitch: -0.1345, l_shoulder_roll: 1.3598, l_elbow: 0.5132, r_shoulder_pitch: -0.0357, r_shoulder_roll: -1.3457, r_elbow: 0.4773, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0191, l_hip_pitch: 0.4451, l_knee: 0.6843, l_ankle_pitch: 0.3182, l_ankle_roll: -0.0088, r_hip_yaw: 0.0039, r_hip_roll: 0.0125, r_hip_pitch: 0.3729, r_knee: 0.6608, r_ankle_pitch: 0.3669,
    r_ankle_roll: -0.0022}
- beat: 2.75
  pose: {head_pan: 0.028, head_tilt: -0.0404, l_shoulder_pitch: -0.1374, l_shoulder_roll: 1.3603, l_elbow: 0.5126, r_shoulder_pitch: -0.0379, r_shoulder_roll: -1.3449, r_elbow: 0.4769, l_hip_yaw: 0.0045,
    l_hip_roll: 0.0189, l_hip_pitch: 0.4454, l_knee: 0.684, l_ankle_pitch: 0.3179, l_ankle_roll: -0.0087, r_hip_yaw: 0.004, r_hip_roll: 0.0123, r_hip_pitch: 0.3734, r_knee: 0.6608, r_ankle_pitch: 0.3668,
    r_ankle_roll: -0.0021}
- beat: 2.875
  pose: {head_pan: 0.028, head_tilt: -0.0407, l_shoulder_pitch: -0.1388, l_shoulder_roll: 1.3607, l_elbow: 0.5126, r_shoulder_pitch: -0.039, r_shoulder_roll: -1.3444, r_elbow: 0.4769, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0188, l_hip_pitch: 0.4456, l_knee: 0.6838, l_ankle_pitch: 0.3178, l_ankle_roll: -0.0087, r_hip_yaw: 0.0041, r_hip_roll: 0.0122, r_hip_pitch: 0.3737, r_knee: 0.6608, r_ankle_pitch: 0.3667,
    r_ankle_roll: -0.0021}
- beat: 3
  pose: {head_pan: 0.0279, head_tilt: -0.0409, l_shoulder_pitch: -0.1392, l_shoulder_roll: 1.3609, l_elbow: 0.5127, r_shoulder_pitch: -0.0394, r_shoulder_roll: -1.3441, r_elbow: 0.4771, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0187, l_hip_pitch: 0.4457, l_knee: 0.6837, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0087, r_hip_yaw: 0.0041, r_hip_roll: 0.0121, r_hip_pitch: 0.3739, r_knee: 0.6608, r_ankle_pitch: 0.3666,
    r_ankle_roll: -0.002}
- beat: 3.125
  pose: {head_pan: 0.028, head_tilt: -0.0411, l_shoulder_pitch: -0.1389, l_shoulder_roll: 1.3611, l_elbow: 0.5128, r_shoulder_pitch: -0.0395, r_shoulder_roll: -1.3438, r_elbow: 0.4773, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0187, l_hip_pitch: 0.4458, l_knee: 0.6836, l_ankle_pitch: 0.3176, l_ankle_roll: -0.0086, r_hip_yaw: 0.0042, r_hip_roll: 0.0121, r_hip_pitch: 0.374, r_knee: 0.6608, r_ankle_pitch: 0.3666,
    r_ankle_roll: -0.002}
- beat: 3.25
  pose: {head_pan: 0.028, head_tilt: -0.0414, l_shoulder_pitch: -0.1372, l_shoulder_roll: 1.3611, l_elbow: 0.513, r_shoulder_pitch: -0.0389, r_shoulder_roll: -1.3432, r_elbow: 0.4776, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0186, l_hip_pitch: 0.4459, l_knee: 0.6835, l_ankle_pitch: 0.3175, l_ankle_roll: -0.0086, r_hip_yaw: 0.0043, r_hip_roll: 0.012, r_hip_pitch: 0.3743, r_knee: 0.6609, r_ankle_pitch: 0.3665,
    r_ankle_roll: -0.002}
- beat: 3.375
  pose: {head_pan: 0.028, head_tilt: -0.0415, l_shoulder_pitch: -0.1317, l_shoulder_roll: 1.3609, l_elbow: 0.5131, r_shoulder_pitch: -0.0354, r_shoulder_roll: -1.3419, r_elbow: 0.4782, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0185, l_hip_pitch: 0.446, l_knee: 0.6834, l_ankle_pitch: 0.3174, l_ankle_roll: -0.0086, r_hip_yaw: 0.0046, r_hip_roll: 0.0119, r_hip_pitch: 0.3745, r_knee: 0.6609, r_ankle_pitch: 0.3663,
    r_ankle_roll: -0.002}
- beat: 3.5
  pose: {head_pan: 0.0281, head_tilt: -0.0414, l_shoulder_pitch: -0.1231, l_shoulder_roll: 1.3603, l_elbow: 0.5128, r_shoulder_pitch: -0.0264, r_shoulder_roll: -1.3395, r_elbow: 0.4785, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0185, l_hip_pitch: 0.446, l_knee: 0.6835, l_ankle_pitch: 0.3174, l_ankle_roll: -0.0086, r_hip_yaw: 0.0052, r_hip_roll: 0.0119, r_hip_pitch: 0.3747, r_knee: 0.6609, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 3.625
  pose: {head_pan: 0.0283, head_tilt: -0.0411, l_shoulder_pitch: -0.1161, l_shoulder_roll: 1.3602, l_elbow: 0.5125, r_shoulder_pitch: -0.016, r_shoulder_roll: -1.3372, r_elbow: 0.4788, l_hip_yaw: 0.0063,
    l_hip_roll: 0.0185, l_hip_pitch: 0.4458, l_knee: 0.6835, l_ankle_pitch: 0.3175, l_ankle_roll: -0.0086, r_hip_yaw: 0.0058, r_hip_roll: 0.0119, r_hip_pitch: 0.3748, r_knee: 0.6609, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.002}
- beat: 3.75
  pose: {head_pan: 0.0284, head_tilt: -0.041, l_shoulder_pitch: -0.1127, l_shoulder_roll: 1.3609, l_elbow: 0.5126, r_shoulder_pitch: -0.0115, r_shoulder_roll: -1.3358, r_elbow: 0.4792, l_hip_yaw: 0.0066,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4456, l_knee: 0.6835, l_ankle_pitch: 0.3176, l_ankle_roll: -0.0086, r_hip_yaw: 0.0061, r_hip_roll: 0.0118, r_hip_pitch: 0.3746, r_knee: 0.661, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.002}
- beat: 3.875
  pose: {head_pan: 0.0284, head_tilt: -0.0411, l_shoulder_pitch: -0.1115, l_shoulder_roll: 1.3617, l_elbow: 0.5131, r_shoulder_pitch: -0.0103, r_shoulder_roll: -1.3351, r_elbow: 0.4794, l_hip_yaw: 0.0067,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4454, l_knee: 0.6836, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0086, r_hip_yaw: 0.0062, r_hip_roll: 0.0118, r_hip_pitch: 0.3745, r_knee: 0.6611, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.002}
- beat: 4
  pose: {head_pan: 0.0284, head_tilt: -0.0411, l_shoulder_pitch: -0.1112, l_shoulder_roll: 1.3622, l_elbow: 0.5135, r_shoulder_pitch: -0.01, r_shoulder_roll: -1.3346, r_elbow: 0.4794, l_hip_yaw: 0.0067,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4453, l_knee: 0.6836, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0086, r_hip_yaw: 0.0062, r_hip_roll: 0.0118, r_hip_pitch: 0.3744, r_knee: 0.6611, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 4.125
  pose: {head_pan: 0.0284, head_tilt: -0.0412, l_shoulder_pitch: -0.111, l_shoulder_roll: 1.3626, l_elbow: 0.514, r_shoulder_pitch: -0.0097, r_shoulder_roll: -1.3342, r_elbow: 0.4795, l_hip_yaw: 0.0067,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4453, l_knee: 0.6836, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0086, r_hip_yaw: 0.0062, r_hip_roll: 0.0118, r_hip_pitch: 0.3744, r_knee: 0.6611, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 4.25
  pose: {head_pan: 0.0286, head_tilt: -0.0412, l_shoulder_pitch: -0.1108, l_shoulder_roll: 1.3628, l_elbow: 0.515, r_shoulder_pitch: -0.0095, r_shoulder_roll: -1.3333, r_elbow: 0.4799, l_hip_yaw: 0.0067,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4453, l_knee: 0.6836, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0086, r_hip_yaw: 0.0062, r_hip_roll: 0.0118, r_hip_pitch: 0.3744, r_knee: 0.6611, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 4.375
  pose: {head_pan: 0.0288, head_tilt: -0.0413, l_shoulder_pitch: -0.1097, l_shoulder_roll: 1.3608, l_elbow: 0.5179, r_shoulder_pitch: -0.0092, r_shoulder_roll: -1.3305, r_elbow: 0.4821, l_hip_yaw: 0.0066,
    l_hip_roll: 0.0185, l_hip_pitch: 0.4457, l_knee: 0.6836, l_ankle_pitch: 0.3175, l_ankle_roll: -0.0087, r_hip_yaw: 0.0061, r_hip_roll: 0.0119, r_hip_pitch: 0.3747, r_knee: 0.661, r_ankle_pitch: 0.3659,
    r_ankle_roll: -0.002}
- beat: 4.5
  pose: {head_pan: 0.0288, head_tilt: -0.041, l_shoulder_pitch: -0.1049, l_shoulder_roll: 1.3503, l_elbow: 0.527, r_shoulder_pitch: -0.0077, r_shoulder_roll: -1.321, r_elbow: 0.4886, l_hip_yaw: 0.0064,
    l_hip_roll: 0.0188, l_hip_pitch: 0.447, l_knee: 0.6834, l_ankle_pitch: 0.3168, l_ankle_roll: -0.0087, r_hip_yaw: 0.0059, r_hip_roll: 0.0122, r_hip_pitch: 0.3758, r_knee: 0.6606, r_ankle_pitch: 0.3652,
    r_ankle_roll: -0.0021}
- beat: 4.625
  pose: {head_pan: 0.0288, head_tilt: -0.0402, l_shoulder_pitch: -0.0871, l_shoulder_roll: 1.3253, l_elbow: 0.5415, r_shoulder_pitch: -0.0029, r_shoulder_roll: -1.3001, r_elbow: 0.4993, l_hip_yaw: 0.0059,
    l_hip_roll: 0.019, l_hip_pitch: 0.4492, l_knee: 0.6828, l_ankle_pitch: 0.3155, l_ankle_roll: -0.0088, r_hip_yaw: 0.0054, r_hip_roll: 0.0124, r_hip_pitch: 0.3779, r_knee: 0.66, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.0022}
- beat: 4.75
  pose: {head_pan: 0.0286, head_tilt: -0.039, l_shoulder_pitch: -0.049, l_shoulder_roll: 1.2956, l_elbow: 0.5454, r_shoulder_pitch: 0.0051, r_shoulder_roll: -1.2728, r_elbow: 0.508, l_hip_yaw: 0.0049, l_hip_roll: 0.0192,
    l_hip_pitch: 0.4519, l_knee: 0.682, l_ankle_pitch: 0.3137, l_ankle_roll: -0.0089, r_hip_yaw: 0.0044, r_hip_roll: 0.0126, r_hip_pitch: 0.3803, r_knee: 0.6595, r_ankle_pitch: 0.3627, r_ankle_roll: -0.0022}
- beat: 4.875
  pose: {head_pan: 0.0284, head_tilt: -0.0379, l_shoulder_pitch: -0.0086, l_shoulder_roll: 1.273, l_elbow: 0.5407, r_shoulder_pitch: 0.0105, r_shoulder_roll: -1.2511, r_elbow: 0.5119, l_hip_yaw: 0.0036,
    l_hip_roll: 0.0194, l_hip_pitch: 0.454, l_knee: 0.6814, l_ankle_pitch: 0.3122, l_ankle_roll: -0.0089, r_hip_yaw: 0.003, r_hip_roll: 0.0128, r_hip_pitch: 0.3821, r_knee: 0.6592, r_ankle_pitch: 0.3619,
    r_ankle_roll: -0.0023}
- beat: 5
  pose: {head_pan: 0.0283, head_tilt: -0.037, l_shoulder_pitch: 0.0231, l_shoulder_roll: 1.2572, l_elbow: 0.5353, r_shoulder_pitch: 0.0132, r_shoulder_roll: -1.2367, r_elbow: 0.5133, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0196, l_hip_pitch: 0.4554, l_knee: 0.681, l_ankle_pitch: 0.3111, l_ankle_roll: -0.009, r_hip_yaw: 0.0018, r_hip_roll: 0.013, r_hip_pitch: 0.3832, r_knee: 0.659, r_ankle_pitch: 0.3614,
    r_ankle_roll: -0.0024}
- beat: 5.125
  pose: {head_pan: 0.0282, head_tilt: -0.0361, l_shoulder_pitch: 0.057, l_shoulder_roll: 1.24, l_elbow: 0.5297, r_shoulder_pitch: 0.0157, r_shoulder_roll: -1.2216, r_elbow: 0.5142, l_hip_yaw: 0.001, l_hip_roll: 0.0197,
    l_hip_pitch: 0.457, l_knee: 0.6805, l_ankle_pitch: 0.3099, l_ankle_roll: -0.009, r_hip_yaw: 0.0004, r_hip_roll: 0.0131, r_hip_pitch: 0.3844, r_knee: 0.6588, r_ankle_pitch: 0.3608, r_ankle_roll: -0.0024}
- beat: 5.25
  pose: {head_pan: 0.0277, head_tilt: -0.0341, l_shoulder_pitch: 0.1169, l_shoulder_roll: 1.2068, l_elbow: 0.5211, r_shoulder_pitch: 0.02, r_shoulder_roll: -1.1943, r_elbow: 0.5148, l_hip_yaw: -0.0017,
    l_hip_roll: 0.0201, l_hip_pitch: 0.4599, l_knee: 0.6797, l_ankle_pitch: 0.3077, l_ankle_roll: -0.0091, r_hip_yaw: -0.0023, r_hip_roll: 0.0135, r_hip_pitch: 0.3864, r_knee: 0.6584, r_ankle_pitch: 0.3598,
    r_ankle_roll: -0.0025}
- beat: 5.375
  pose: {head_pan: 0.0263, head_tilt: -0.0299, l_shoulder_pitch: 0.1984, l_shoulder_roll: 1.1449, l_elbow: 0.5177, r_shoulder_pitch: 0.0306, r_shoulder_roll: -1.1456, r_elbow: 0.516, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0212, l_hip_pitch: 0.4651, l_knee: 0.6787, l_ankle_pitch: 0.3041, l_ankle_roll: -0.0094, r_hip_yaw: -0.0064, r_hip_roll: 0.0146, r_hip_pitch: 0.3901, r_knee: 0.6573, r_ankle_pitch: 0.3576,
    r_ankle_roll: -0.0028}
- beat: 5.5
  pose: {head_pan: 0.0244, head_tilt: -0.0245, l_shoulder_pitch: 0.2607, l_shoulder_roll: 1.0527, l_elbow: 0.5334, r_shoulder_pitch: 0.0517, r_shoulder_roll: -1.0732, r_elbow: 0.5258, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0229, l_hip_pitch: 0.4719, l_knee: 0.6779, l_ankle_pitch: 0.2998, l_ankle_roll: -0.0097, r_hip_yaw: -0.0099, r_hip_roll: 0.0163, r_hip_pitch: 0.3952, r_knee: 0.6555, r_ankle_pitch: 0.3541,
    r_ankle_roll: -0.0031}
- beat: 5.625
  pose: {head_pan: 0.0228, head_tilt: -0.0207, l_shoulder_pitch: 0.287, l_shoulder_roll: 0.9473, l_elbow: 0.5602, r_shoulder_pitch: 0.0754, r_shoulder_roll: -0.9922, r_elbow: 0.5454, l_hip_yaw: -0.0107,
    l_hip_roll: 0.0232, l_hip_pitch: 0.4778, l_knee: 0.6764, l_ankle_pitch: 0.2956, l_ankle_roll: -0.0094, r_hip_yaw: -0.0113, r_hip_roll: 0.0166, r_hip_pitch: 0.4007, r_knee: 0.6544, r_ankle_pitch: 0.3507,
    r_ankle_roll: -0.0028}
- beat: 5.75
  pose: {head_pan: 0.0214, head_tilt: -0.0187, l_shoulder_pitch: 0.2902, l_shoulder_roll: 0.8565, l_elbow: 0.5882, r_shoulder_pitch: 0.0904, r_shoulder_roll: -0.9237, r_elbow: 0.5623, l_hip_yaw: -0.0112,
    l_hip_roll: 0.0223, l_hip_pitch: 0.482, l_knee: 0.6746, l_ankle_pitch: 0.2923, l_ankle_roll: -0.0087, r_hip_yaw: -0.0119, r_hip_roll: 0.0157, r_hip_pitch: 0.4054, r_knee: 0.654, r_ankle_pitch: 0.3482,
    r_ankle_roll: -0.0021}
- beat: 5.875
  pose: {head_pan: 0.0206, head_tilt: -0.0177, l_shoulder_pitch: 0.2861, l_shoulder_roll: 0.7977, l_elbow: 0.6091, r_shoulder_pitch: 0.0973, r_shoulder_roll: -0.8786, r_elbow: 0.5712, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0217, l_hip_pitch: 0.4846, l_knee: 0.6736, l_ankle_pitch: 0.2904, l_ankle_roll: -0.0082, r_hip_yaw: -0.0121, r_hip_roll: 0.0151, r_hip_pitch: 0.4083, r_knee: 0.6537, r_ankle_pitch: 0.3467,
    r_ankle_roll: -0.0016}
- beat: 6
  pose: {head_pan: 0.0201, head_tilt: -0.0172, l_shoulder_pitch: 0.282, l_shoulder_roll: 0.763, l_elbow: 0.6216, r_shoulder_pitch: 0.1002, r_shoulder_roll: -0.8517, r_elbow: 0.5753, l_hip_yaw: -0.0115,
    l_hip_roll: 0.0215, l_hip_pitch: 0.486, l_knee: 0.673, l_ankle_pitch: 0.2894, l_ankle_roll: -0.0079, r_hip_yaw: -0.0122, r_hip_roll: 0.0149, r_hip_pitch: 0.4099, r_knee: 0.6535, r_ankle_pitch: 0.3459,
    r_ankle_roll: -0.0013}
- beat: 6.125
  pose: {head_pan: 0.0197, head_tilt: -0.0168, l_shoulder_pitch: 0.2771, l_shoulder_roll: 0.7284, l_elbow: 0.6336, r_shoulder_pitch: 0.1025, r_shoulder_roll: -0.8248, r_elbow: 0.5787, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0212, l_hip_pitch: 0.4874, l_knee: 0.6725, l_ankle_pitch: 0.2885, l_ankle_roll: -0.0077, r_hip_yaw: -0.0123, r_hip_roll: 0.0146, r_hip_pitch: 0.4113, r_knee: 0.6532, r_ankle_pitch: 0.3451,
    r_ankle_roll: -0.001}
- beat: 6.25
  pose: {head_pan: 0.0192, head_tilt: -0.0162, l_shoulder_pitch: 0.267, l_shoulder_roll: 0.6719, l_elbow: 0.651, r_shoulder_pitch: 0.1043, r_shoulder_roll: -0.7802, r_elbow: 0.5819, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0209, l_hip_pitch: 0.4894, l_knee: 0.6719, l_ankle_pitch: 0.2873, l_ankle_roll: -0.0073, r_hip_yaw: -0.0123, r_hip_roll: 0.0143, r_hip_pitch: 0.4134, r_knee: 0.6527, r_ankle_pitch: 0.344,
    r_ankle_roll: -0.0006}
- beat: 6.375
  pose: {head_pan: 0.0193, head_tilt: -0.0158, l_shoulder_pitch: 0.2479, l_shoulder_roll: 0.5892, l_elbow: 0.6698, r_shoulder_pitch: 0.1032, r_shoulder_roll: -0.7126, r_elbow: 0.5843, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0203, l_hip_pitch: 0.4919, l_knee: 0.671, l_ankle_pitch: 0.286, l_ankle_roll: -0.0067, r_hip_yaw: -0.012, r_hip_roll: 0.0137, r_hip_pitch: 0.4161, r_knee: 0.652, r_ankle_pitch: 0.3427,
    r_ankle_roll: -0.0}
- beat: 6.5
  pose: {head_pan: 0.0206, head_tilt: -0.0159, l_shoulder_pitch: 0.2186, l_shoulder_roll: 0.4987, l_elbow: 0.6781, r_shoulder_pitch: 0.0931, r_shoulder_roll: -0.6333, r_elbow: 0.5916, l_hip_yaw: -0.0105,
    l_hip_roll: 0.019, l_hip_pitch: 0.4939, l_knee: 0.6695, l_ankle_pitch: 0.285, l_ankle_roll: -0.0059, r_hip_yaw: -0.0112, r_hip_roll: 0.0124, r_hip_pitch: 0.4191, r_knee: 0.6516, r_ankle_pitch: 0.3419,
    r_ankle_roll: 0.0007}
- beat: 6.625
  pose: {head_pan: 0.0221, head_tilt: -0.0168, l_shoulder_pitch: 0.186, l_shoulder_roll: 0.4189, l_elbow: 0.6766, r_shoulder_pitch: 0.0722, r_shoulder_roll: -0.5624, r_elbow: 0.6126, l_hip_yaw: -0.0104,
    l_hip_roll: 0.0172, l_hip_pitch: 0.4963, l_knee: 0.6673, l_ankle_pitch: 0.2836, l_ankle_roll: -0.0051, r_hip_yaw: -0.0111, r_hip_roll: 0.0106, r_hip_pitch: 0.4226, r_knee: 0.6515, r_ankle_pitch: 0.3415,
    r_ankle_roll: 0.0016}
- beat: 6.75
  pose: {head_pan: 0.0226, head_tilt: -0.0185, l_shoulder_pitch: 0.1597, l_shoulder_roll: 0.3645, l_elbow: 0.6758, r_shoulder_pitch: 0.0504, r_shoulder_roll: -0.5111, r_elbow: 0.6393, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0167, l_hip_pitch: 0.4996, l_knee: 0.6655, l_ankle_pitch: 0.2821, l_ankle_roll: -0.0048, r_hip_yaw: -0.0118, r_hip_roll: 0.0101, r_hip_pitch: 0.4262, r_knee: 0.6507, r_ankle_pitch: 0.3407,
    r_ankle_roll: 0.0018}
- beat: 6.875
  pose: {head_pan: 0.0226, head_tilt: -0.0202, l_shoulder_pitch: 0.1436, l_shoulder_roll: 0.3354, l_elbow: 0.6768, r_shoulder_pitch: 0.0364, r_shoulder_roll: -0.4794, r_elbow: 0.6581, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0174, l_hip_pitch: 0.5025, l_knee: 0.6648, l_ankle_pitch: 0.2811, l_ankle_roll: -0.0051, r_hip_yaw: -0.0125, r_hip_roll: 0.0109, r_hip_pitch: 0.4286, r_knee: 0.6495, r_ankle_pitch: 0.3397,
    r_ankle_roll: 0.0015}
- beat: 7
  pose: {head_pan: 0.0226, head_tilt: -0.0215, l_shoulder_pitch: 0.1343, l_shoulder_roll: 0.3198, l_elbow: 0.6775, r_shoulder_pitch: 0.0285, r_shoulder_roll: -0.4606, r_elbow: 0.6687, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0182, l_hip_pitch: 0.5044, l_knee: 0.6646, l_ankle_pitch: 0.2805, l_ankle_roll: -0.0054, r_hip_yaw: -0.013, r_hip_roll: 0.0116, r_hip_pitch: 0.4299, r_knee: 0.6486, r_ankle_pitch: 0.339,
    r_ankle_roll: 0.0012}
- beat: 7.125
  pose: {head_pan: 0.0226, head_tilt: -0.0229, l_shoulder_pitch: 0.1254, l_shoulder_roll: 0.3054, l_elbow: 0.678, r_shoulder_pitch: 0.0211, r_shoulder_roll: -0.442, r_elbow: 0.6781, l_hip_yaw: -0.0127,
    l_hip_roll: 0.0193, l_hip_pitch: 0.5064, l_knee: 0.6645, l_ankle_pitch: 0.28, l_ankle_roll: -0.0058, r_hip_yaw: -0.0135, r_hip_roll: 0.0127, r_hip_pitch: 0.4311, r_knee: 0.6476, r_ankle_pitch: 0.3383,
    r_ankle_roll: 0.0008}
- beat: 7.25
  pose: {head_pan: 0.0228, head_tilt: -0.0253, l_shoulder_pitch: 0.1113, l_shoulder_roll: 0.2831, l_elbow: 0.6777, r_shoulder_pitch: 0.0096, r_shoulder_roll: -0.4112, r_elbow: 0.6913, l_hip_yaw: -0.014,
    l_hip_roll: 0.0216, l_hip_pitch: 0.5097, l_knee: 0.6647, l_ankle_pitch: 0.2793, l_ankle_roll: -0.0067, r_hip_yaw: -0.0149, r_hip_roll: 0.015, r_hip_pitch: 0.4329, r_knee: 0.6456, r_ankle_pitch: 0.3371,
    r_ankle_roll: -0.0001}
- beat: 7.375
  pose: {head_pan: 0.0238, head_tilt: -0.0283, l_shoulder_pitch: 0.0939, l_shoulder_roll: 0.2543, l_elbow: 0.6734, r_shoulder_pitch: -0.0064, r_shoulder_roll: -0.366, r_elbow: 0.7045, l_hip_yaw: -0.0175,
    l_hip_roll: 0.0264, l_hip_pitch: 0.5152, l_knee: 0.6657, l_ankle_pitch: 0.2784, l_ankle_roll: -0.0086, r_hip_yaw: -0.0184, r_hip_roll: 0.0197, r_hip_pitch: 0.4346, r_knee: 0.6421, r_ankle_pitch: 0.3354,
    r_ankle_roll: -0.0019}
- beat: 7.5
  pose: {head_pan: 0.0254, head_tilt: -0.0302, l_shoulder_pitch: 0.0832, l_shoulder_roll: 0.2334, l_elbow: 0.6624, r_shoulder_pitch: -0.023, r_shoulder_roll: -0.3165, r_elbow: 0.7132, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0344, l_hip_pitch: 0.5228, l_knee: 0.668, l_ankle_pitch: 0.2773, l_ankle_roll: -0.0118, r_hip_yaw: -0.0246, r_hip_roll: 0.0277, r_hip_pitch: 0.4359, r_knee: 0.6371, r_ankle_pitch: 0.3332,
    r_ankle_roll: -0.005}
- beat: 7.625
  pose: {head_pan: 0.0268, head_tilt: -0.0311, l_shoulder_pitch: 0.084, l_shoulder_roll: 0.2313, l_elbow: 0.6503, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.2818, r_elbow: 0.7155, l_hip_yaw: -0.0288,
    l_hip_roll: 0.0446, l_hip_pitch: 0.5314, l_knee: 0.6716, l_ankle_pitch: 0.2763, l_ankle_roll: -0.0158, r_hip_yaw: -0.0298, r_hip_roll: 0.0377, r_hip_pitch: 0.4373, r_knee: 0.6309, r_ankle_pitch: 0.3297,
    r_ankle_roll: -0.0088}
- beat: 7.75
  pose: {head_pan: 0.0271, head_tilt: -0.0317, l_shoulder_pitch: 0.0883, l_shoulder_roll: 0.238, l_elbow: 0.6453, r_shoulder_pitch: -0.0274, r_shoulder_roll: -0.2678, r_elbow: 0.7122, l_hip_yaw: -0.0302,
    l_hip_roll: 0.0537, l_hip_pitch: 0.5394, l_knee: 0.6756, l_ankle_pitch: 0.276, l_ankle_roll: -0.0192, r_hip_yaw: -0.0312, r_hip_roll: 0.0466, r_hip_pitch: 0.4391, r_knee: 0.6248, r_ankle_pitch: 0.3254,
    r_ankle_roll: -0.0121}
- beat: 7.875
  pose: {head_pan: 0.0267, head_tilt: -0.032, l_shoulder_pitch: 0.0931, l_shoulder_roll: 0.2447, l_elbow: 0.6447, r_shoulder_pitch: -0.02, r_shoulder_roll: -0.2649, r_elbow: 0.7091, l_hip_yaw: -0.0297,
    l_hip_roll: 0.0599, l_hip_pitch: 0.5452, l_knee: 0.6785, l_ankle_pitch: 0.2757, l_ankle_roll: -0.0215, r_hip_yaw: -0.0307, r_hip_roll: 0.0527, r_hip_pitch: 0.4411, r_knee: 0.6204, r_ankle_pitch: 0.3217,
    r_ankle_roll: -0.0142}
- beat: 8
  pose: {head_pan: 0.0264, head_tilt: -0.032, l_shoulder_pitch: 0.0971, l_shoulder_roll: 0.2492, l_elbow: 0.6446, r_shoulder_pitch: -0.0145, r_shoulder_roll: -0.2645, r_elbow: 0.7079, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0636, l_hip_pitch: 0.5489, l_knee: 0.6802, l_ankle_pitch: 0.2755, l_ankle_roll: -0.0228, r_hip_yaw: -0.0301, r_hip_roll: 0.0564, r_hip_pitch: 0.4425, r_knee: 0.6176, r_ankle_pitch: 0.3193,
    r_ankle_roll: -0.0155}
- beat: 8.125
  pose: {head_pan: 0.0259, head_tilt: -0.0319, l_shoulder_pitch: 0.1032, l_shoulder_roll: 0.2544, l_elbow: 0.644, r_shoulder_pitch: -0.0086, r_shoulder_roll: -0.2649, r_elbow: 0.7086, l_hip_yaw: -0.0283,
    l_hip_roll: 0.0674, l_hip_pitch: 0.553, l_knee: 0.6819, l_ankle_pitch: 0.2751, l_ankle_roll: -0.0242, r_hip_yaw: -0.0293, r_hip_roll: 0.0601, r_hip_pitch: 0.4443, r_knee: 0.6148, r_ankle_pitch: 0.3166,
    r_ankle_roll: -0.0168}
- beat: 8.25
  pose: {head_pan: 0.0249, head_tilt: -0.0315, l_shoulder_pitch: 0.1168, l_shoulder_roll: 0.2641, l_elbow: 0.6422, r_shoulder_pitch: 0.001, r_shoulder_roll: -0.2661, r_elbow: 0.7141, l_hip_yaw: -0.0267,
    l_hip_roll: 0.0739, l_hip_pitch: 0.5604, l_knee: 0.6847, l_ankle_pitch: 0.2742, l_ankle_roll: -0.0265, r_hip_yaw: -0.0278, r_hip_roll: 0.0665, r_hip_pitch: 0.4479, r_knee: 0.6099, r_ankle_pitch: 0.3117,
    r_ankle_roll: -0.019}
- beat: 8.375
  pose: {head_pan: 0.0228, head_tilt: -0.0303, l_shoulder_pitch: 0.1477, l_shoulder_roll: 0.2828, l_elbow: 0.6385, r_shoulder_pitch: 0.0129, r_shoulder_roll: -0.2686, r_elbow: 0.7391, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0845, l_hip_pitch: 0.5736, l_knee: 0.6891, l_ankle_pitch: 0.2721, l_ankle_roll: -0.0304, r_hip_yaw: -0.0241, r_hip_roll: 0.0769, r_hip_pitch: 0.4552, r_knee: 0.6016, r_ankle_pitch: 0.3028,
    r_ankle_roll: -0.0227}
- beat: 8.5
  pose: {head_pan: 0.0186, head_tilt: -0.0287, l_shoulder_pitch: 0.1946, l_shoulder_roll: 0.3108, l_elbow: 0.6408, r_shoulder_pitch: 0.0196, r_shoulder_roll: -0.2708, r_elbow: 0.7975, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0993, l_hip_pitch: 0.5915, l_knee: 0.6964, l_ankle_pitch: 0.2704, l_ankle_roll: -0.036, r_hip_yaw: -0.0156, r_hip_roll: 0.0914, r_hip_pitch: 0.4652, r_knee: 0.5898, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.028}
- beat: 8.625
  pose: {head_pan: 0.0137, head_tilt: -0.0289, l_shoulder_pitch: 0.2409, l_shoulder_roll: 0.3351, l_elbow: 0.6552, r_shoulder_pitch: 0.0184, r_shoulder_roll: -0.2662, r_elbow: 0.8641, l_hip_yaw: -0.0022,
    l_hip_roll: 0.1152, l_hip_pitch: 0.607, l_knee: 0.7069, l_ankle_pitch: 0.2721, l_ankle_roll: -0.0421, r_hip_yaw: -0.0036, r_hip_roll: 0.1068, r_hip_pitch: 0.4721, r_knee: 0.5777, r_ankle_pitch: 0.2775,
    r_ankle_roll: -0.0336}
- beat: 8.75
  pose: {head_pan: 0.0105, head_tilt: -0.0297, l_shoulder_pitch: 0.2734, l_shoulder_roll: 0.3424, l_elbow: 0.6734, r_shoulder_pitch: 0.0091, r_shoulder_roll: -0.2555, r_elbow: 0.9084, l_hip_yaw: 0.0065,
    l_hip_roll: 0.1269, l_hip_pitch: 0.6153, l_knee: 0.7162, l_ankle_pitch: 0.2755, l_ankle_roll: -0.0464, r_hip_yaw: 0.0049, r_hip_roll: 0.1181, r_hip_pitch: 0.4738, r_knee: 0.5697, r_ankle_pitch: 0.2703,
    r_ankle_roll: -0.0375}
- beat: 8.875
  pose: {head_pan: 0.0089, head_tilt: -0.0297, l_shoulder_pitch: 0.2906, l_shoulder_roll: 0.3399, l_elbow: 0.6872, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.2476, r_elbow: 0.934, l_hip_yaw: 0.011, l_hip_roll: 0.1332,
    l_hip_pitch: 0.6189, l_knee: 0.7218, l_ankle_pitch: 0.278, l_ankle_roll: -0.0487, r_hip_yaw: 0.0094, r_hip_roll: 0.1242, r_hip_pitch: 0.4736, r_knee: 0.5656, r_ankle_pitch: 0.267, r_ankle_roll: -0.0396}
- beat: 9
  pose: {head_pan: 0.008, head_tilt: -0.0294, l_shoulder_pitch: 0.2989, l_shoulder_roll: 0.3358, l_elbow: 0.6961, r_shoulder_pitch: -0.0076, r_shoulder_roll: -0.243, r_elbow: 0.9483, l_hip_yaw: 0.0135,
    l_hip_roll: 0.1364, l_hip_pitch: 0.6206, l_knee: 0.7248, l_ankle_pitch: 0.2796, l_ankle_roll: -0.0499, r_hip_yaw: 0.0119, r_hip_roll: 0.1273, r_hip_pitch: 0.4733, r_knee: 0.5635, r_ankle_pitch: 0.2653,
    r_ankle_roll: -0.0405}
- beat: 9.125
  pose: {head_pan: 0.0072, head_tilt: -0.029, l_shoulder_pitch: 0.3059, l_shoulder_roll: 0.3307, l_elbow: 0.7051, r_shoulder_pitch: -0.0137, r_shoulder_roll: -0.2385, r_elbow: 0.9614, l_hip_yaw: 0.0161,
    l_hip_roll: 0.1393, l_hip_pitch: 0.6221, l_knee: 0.7277, l_ankle_pitch: 0.2811, l_ankle_roll: -0.0508, r_hip_yaw: 0.0144, r_hip_roll: 0.13, r_hip_pitch: 0.4731, r_knee: 0.5616, r_ankle_pitch: 0.2638,
    r_ankle_roll: -0.0414}
- beat: 9.25
  pose: {head_pan: 0.006, head_tilt: -0.0282, l_shoulder_pitch: 0.315, l_shoulder_roll: 0.3204, l_elbow: 0.7196, r_shoulder_pitch: -0.0215, r_shoulder_roll: -0.2309, r_elbow: 0.9796, l_hip_yaw: 0.0208,
    l_hip_roll: 0.1434, l_hip_pitch: 0.6244, l_knee: 0.7321, l_ankle_pitch: 0.2835, l_ankle_roll: -0.0522, r_hip_yaw: 0.0191, r_hip_roll: 0.1339, r_hip_pitch: 0.4731, r_knee: 0.5587, r_ankle_pitch: 0.2613,
    r_ankle_roll: -0.0425}
- beat: 9.375
  pose: {head_pan: 0.0047, head_tilt: -0.0266, l_shoulder_pitch: 0.3245, l_shoulder_roll: 0.3033, l_elbow: 0.735, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.2181, r_elbow: 0.9919, l_hip_yaw: 0.0291,
    l_hip_roll: 0.1477, l_hip_pitch: 0.6284, l_knee: 0.7372, l_ankle_pitch: 0.2862, l_ankle_roll: -0.0535, r_hip_yaw: 0.0273, r_hip_roll: 0.1379, r_hip_pitch: 0.4749, r_knee: 0.5547, r_ankle_pitch: 0.257,
    r_ankle_roll: -0.0436}
- beat: 9.5
  pose: {head_pan: 0.0036, head_tilt: -0.0245, l_shoulder_pitch: 0.333, l_shoulder_roll: 0.2853, l_elbow: 0.7326, r_shoulder_pitch: -0.017, r_shoulder_roll: -0.2037, r_elbow: 0.9804, l_hip_yaw: 0.0392,
    l_hip_roll: 0.1489, l_hip_pitch: 0.6345, l_knee: 0.7394, l_ankle_pitch: 0.2865, l_ankle_roll: -0.0539, r_hip_yaw: 0.0374, r_hip_roll: 0.139, r_hip_pitch: 0.4811, r_knee: 0.5508, r_ankle_pitch: 0.2512,
    r_ankle_roll: -0.0438}
- beat: 9.625
  pose: {head_pan: 0.001, head_tilt: -0.023, l_shoulder_pitch: 0.3364, l_shoulder_roll: 0.2726, l_elbow: 0.7081, r_shoulder_pitch: -0.0099, r_shoulder_roll: -0.2005, r_elbow: 0.963, l_hip_yaw: 0.0473, l_hip_roll: 0.1451,
    l_hip_pitch: 0.6391, l_knee: 0.7371, l_ankle_pitch: 0.2845, l_ankle_roll: -0.0523, r_hip_yaw: 0.0454, r_hip_roll: 0.1352, r_hip_pitch: 0.4889, r_knee: 0.5494, r_ankle_pitch: 0.2468, r_ankle_roll: -0.0423}
- beat: 9.75
  pose: {head_pan: -0.0025, head_tilt: -0.0233, l_shoulder_pitch: 0.3335, l_shoulder_roll: 0.2663, l_elbow: 0.6789, r_shoulder_pitch: -0.0108, r_shoulder_roll: -0.2062, r_elbow: 0.9554, l_hip_yaw: 0.051,
    l_hip_roll: 0.1387, l_hip_pitch: 0.6379, l_knee: 0.733, l_ankle_pitch: 0.283, l_ankle_roll: -0.0499, r_hip_yaw: 0.0491, r_hip_roll: 0.129, r_hip_pitch: 0.4922, r_knee: 0.5511, r_ankle_pitch: 0.2465,
    r_ankle_roll: -0.0401}
- beat: 9.875
  pose: {head_pan: -0.0049, head_tilt: -0.0241, l_shoulder_pitch: 0.3293, l_shoulder_roll: 0.2637, l_elbow: 0.6593, r_shoulder_pitch: -0.0147, r_shoulder_roll: -0.211, r_elbow: 0.9529, l_hip_yaw: 0.0518,
    l_hip_roll: 0.1333, l_hip_pitch: 0.6339, l_knee: 0.7298, l_ankle_pitch: 0.2827, l_ankle_roll: -0.048, r_hip_yaw: 0.05, r_hip_roll: 0.1239, r_hip_pitch: 0.492, r_knee: 0.5539, r_ankle_pitch: 0.2484,
    r_ankle_roll: -0.0384}
- beat: 10
  pose: {head_pan: -0.0063, head_tilt: -0.0246, l_shoulder_pitch: 0.3259, l_shoulder_roll: 0.2623, l_elbow: 0.6486, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.214, r_elbow: 0.9523, l_hip_yaw: 0.0515,
    l_hip_roll: 0.1295, l_hip_pitch: 0.63, l_knee: 0.7275, l_ankle_pitch: 0.2827, l_ankle_roll: -0.0466, r_hip_yaw: 0.0497, r_hip_roll: 0.1202, r_hip_pitch: 0.4908, r_knee: 0.5563, r_ankle_pitch: 0.2504,
    r_ankle_roll: -0.0371}
- beat: 10.125
  pose: {head_pan: -0.0076, head_tilt: -0.0251, l_shoulder_pitch: 0.322, l_shoulder_roll: 0.2608, l_elbow: 0.6385, r_shoulder_pitch: -0.0217, r_shoulder_roll: -0.217, r_elbow: 0.9521, l_hip_yaw: 0.0509,
    l_hip_roll: 0.1253, l_hip_pitch: 0.6255, l_knee: 0.725, l_ankle_pitch: 0.2827, l_ankle_roll: -0.0451, r_hip_yaw: 0.0492, r_hip_roll: 0.1161, r_hip_pitch: 0.4892, r_knee: 0.5592, r_ankle_pitch: 0.2529,
    r_ankle_roll: -0.0358}
- beat: 10.25
  pose: {head_pan: -0.0099, head_tilt: -0.0258, l_shoulder_pitch: 0.3141, l_shoulder_roll: 0.2579, l_elbow: 0.624, r_shoulder_pitch: -0.0278, r_shoulder_roll: -0.2223, r_elbow: 0.9526, l_hip_yaw: 0.0492,
    l_hip_roll: 0.1167, l_hip_pitch: 0.6158, l_knee: 0.7199, l_ankle_pitch: 0.2828, l_ankle_roll: -0.042, r_hip_yaw: 0.0476, r_hip_roll: 0.1078, r_hip_pitch: 0.4855, r_knee: 0.5654, r_ankle_pitch: 0.2584,
    r_ankle_roll: -0.033}
- beat: 10.375
  pose: {head_pan: -0.0137, head_tilt: -0.0268, l_shoulder_pitch: 0.299, l_shoulder_roll: 0.2526, l_elbow: 0.6077, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.2301, r_elbow: 0.954, l_hip_yaw: 0.0466,
    l_hip_roll: 0.1004, l_hip_pitch: 0.5982, l_knee: 0.7102, l_ankle_pitch: 0.2827, l_ankle_roll: -0.0362, r_hip_yaw: 0.0451, r_hip_roll: 0.0921, r_hip_pitch: 0.4794, r_knee: 0.5771, r_ankle_pitch: 0.2683,
    r_ankle_roll: -0.0278}
- beat: 10.5
  pose: {head_pan: -0.0188, head_tilt: -0.0297, l_shoulder_pitch: 0.2788, l_shoulder_roll: 0.2496, l_elbow: 0.602, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.234, r_elbow: 0.9532, l_hip_yaw: 0.044,
    l_hip_roll: 0.078, l_hip_pitch: 0.5761, l_knee: 0.6965, l_ankle_pitch: 0.2812, l_ankle_roll: -0.0286, r_hip_yaw: 0.0428, r_hip_roll: 0.0704, r_hip_pitch: 0.4734, r_knee: 0.5934, r_ankle_pitch: 0.2807,
    r_ankle_roll: -0.0208}
- beat: 10.625
  pose: {head_pan: -0.0215, head_tilt: -0.0342, l_shoulder_pitch: 0.263, l_shoulder_roll: 0.2451, l_elbow: 0.6186, r_shoulder_pitch: -0.0052, r_shoulder_roll: -0.2345, r_elbow: 0.9518, l_hip_yaw: 0.0362,
    l_hip_roll: 0.0541, l_hip_pitch: 0.5566, l_knee: 0.6803, l_ankle_pitch: 0.2762, l_ankle_roll: -0.0205, r_hip_yaw: 0.0351, r_hip_roll: 0.0469, r_hip_pitch: 0.4703, r_knee: 0.6118, r_ankle_pitch: 0.294,
    r_ankle_roll: -0.0133}
- beat: 10.75
  pose: {head_pan: -0.0202, head_tilt: -0.0359, l_shoulder_pitch: 0.254, l_shoulder_roll: 0.2363, l_elbow: 0.6524, r_shoulder_pitch: 0.0137, r_shoulder_roll: -0.241, r_elbow: 0.9506, l_hip_yaw: 0.0244,
    l_hip_roll: 0.0325, l_hip_pitch: 0.545, l_knee: 0.6638, l_ankle_pitch: 0.2678, l_ankle_roll: -0.013, r_hip_yaw: 0.0234, r_hip_roll: 0.0257, r_hip_pitch: 0.4726, r_knee: 0.6284, r_ankle_pitch: 0.3048,
    r_ankle_roll: -0.0062}
- beat: 10.875
  pose: {head_pan: -0.0184, head_tilt: -0.0358, l_shoulder_pitch: 0.2504, l_shoulder_roll: 0.229, l_elbow: 0.6794, r_shoulder_pitch: 0.0332, r_shoulder_roll: -0.2485, r_elbow: 0.9435, l_hip_yaw: 0.0157,
    l_hip_roll: 0.0185, l_hip_pitch: 0.5405, l_knee: 0.6525, l_ankle_pitch: 0.2606, l_ankle_roll: -0.0081, r_hip_yaw: 0.0147, r_hip_roll: 0.0119, r_hip_pitch: 0.4769, r_knee: 0.639, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0014}
- beat: 11
  pose: {head_pan: -0.0173, head_tilt: -0.0356, l_shoulder_pitch: 0.2492, l_shoulder_roll: 0.2241, l_elbow: 0.695, r_shoulder_pitch: 0.0482, r_shoulder_roll: -0.2534, r_elbow: 0.9356, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0105, l_hip_pitch: 0.539, l_knee: 0.6457, l_ankle_pitch: 0.2559, l_ankle_roll: -0.0053, r_hip_yaw: 0.0094, r_hip_roll: 0.004, r_hip_pitch: 0.4805, r_knee: 0.645, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0013}
- beat: 11.125
  pose: {head_pan: -0.0162, head_tilt: -0.0353, l_shoulder_pitch: 0.2488, l_shoulder_roll: 0.2187, l_elbow: 0.7095, r_shoulder_pitch: 0.0654, r_shoulder_roll: -0.2584, r_elbow: 0.9249, l_hip_yaw: 0.005,
    l_hip_roll: 0.0028, l_hip_pitch: 0.5382, l_knee: 0.639, l_ankle_pitch: 0.2509, l_ankle_roll: -0.0026, r_hip_yaw: 0.0041, r_hip_roll: -0.0037, r_hip_pitch: 0.4846, r_knee: 0.6508, r_ankle_pitch: 0.3164,
    r_ankle_roll: 0.004}
- beat: 11.25
  pose: {head_pan: -0.0149, head_tilt: -0.0356, l_shoulder_pitch: 0.2507, l_shoulder_roll: 0.2087, l_elbow: 0.7265, r_shoulder_pitch: 0.0987, r_shoulder_roll: -0.2658, r_elbow: 0.8993, l_hip_yaw: -0.0036,
    l_hip_roll: -0.009, l_hip_pitch: 0.5386, l_knee: 0.6283, l_ankle_pitch: 0.2423, l_ankle_roll: 0.0016, r_hip_yaw: -0.0046, r_hip_roll: -0.0155, r_hip_pitch: 0.4925, r_knee: 0.6598, r_ankle_pitch: 0.3199,
    r_ankle_roll: 0.0083}
- beat: 11.375
  pose: {head_pan: -0.014, head_tilt: -0.0377, l_shoulder_pitch: 0.2566, l_shoulder_roll: 0.194, l_elbow: 0.7311, r_shoulder_pitch: 0.1545, r_shoulder_roll: -0.2728, r_elbow: 0.8452, l_hip_yaw: -0.0152,
    l_hip_roll: -0.0239, l_hip_pitch: 0.5406, l_knee: 0.6143, l_ankle_pitch: 0.2305, l_ankle_roll: 0.0069, r_hip_yaw: -0.0162, r_hip_roll: -0.0306, r_hip_pitch: 0.5044, r_knee: 0.6715, r_ankle_pitch: 0.3239,
    r_ankle_roll: 0.0136}
- beat: 11.5
  pose: {head_pan: -0.0136, head_tilt: -0.0415, l_shoulder_pitch: 0.2613, l_shoulder_roll: 0.1854, l_elbow: 0.7041, r_shoulder_pitch: 0.2158, r_shoulder_roll: -0.2748, r_elbow: 0.7706, l_hip_yaw: -0.0236,
    l_hip_roll: -0.0368, l_hip_pitch: 0.5429, l_knee: 0.6024, l_ankle_pitch: 0.2205, l_ankle_roll: 0.0113, r_hip_yaw: -0.0247, r_hip_roll: -0.0436, r_hip_pitch: 0.5158, r_knee: 0.6818, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.0182}
- beat: 11.625
  pose: {head_pan: -0.0141, head_tilt: -0.0435, l_shoulder_pitch: 0.2656, l_shoulder_roll: 0.1909, l_elbow: 0.6552, r_shoulder_pitch: 0.2518, r_shoulder_roll: -0.2803, r_elbow: 0.7202, l_hip_yaw: -0.0276,
    l_hip_roll: -0.0453, l_hip_pitch: 0.5452, l_knee: 0.5944, l_ankle_pitch: 0.214, l_ankle_roll: 0.014, r_hip_yaw: -0.0287, r_hip_roll: -0.0523, r_hip_pitch: 0.5248, r_knee: 0.6885, r_ankle_pitch: 0.3285,
    r_ankle_roll: 0.0211}
- beat: 11.75
  pose: {head_pan: -0.0162, head_tilt: -0.0455, l_shoulder_pitch: 0.2696, l_shoulder_roll: 0.2017, l_elbow: 0.611, r_shoulder_pitch: 0.2639, r_shoulder_roll: -0.2905, r_elbow: 0.7018, l_hip_yaw: -0.0275,
    l_hip_roll: -0.0488, l_hip_pitch: 0.5467, l_knee: 0.5913, l_ankle_pitch: 0.2116, l_ankle_roll: 0.0151, r_hip_yaw: -0.0287, r_hip_roll: -0.0558, r_hip_pitch: 0.5292, r_knee: 0.6906, r_ankle_pitch: 0.3284,
    r_ankle_roll: 0.0222}
- beat: 11.875
  pose: {head_pan: -0.0189, head_tilt: -0.0488, l_shoulder_pitch: 0.2693, l_shoulder_roll: 0.2108, l_elbow: 0.5875, r_shoulder_pitch: 0.2687, r_shoulder_roll: -0.2979, r_elbow: 0.6965, l_hip_yaw: -0.0245,
    l_hip_roll: -0.0488, l_hip_pitch: 0.5462, l_knee: 0.592, l_ankle_pitch: 0.2126, l_ankle_roll: 0.0151, r_hip_yaw: -0.0257, r_hip_roll: -0.0558, r_hip_pitch: 0.5291, r_knee: 0.69, r_ankle_pitch: 0.3277,
    r_ankle_roll: 0.0222}
- beat: 12
  pose: {head_pan: -0.021, head_tilt: -0.0515, l_shoulder_pitch: 0.2678, l_shoulder_roll: 0.2167, l_elbow: 0.5764, r_shoulder_pitch: 0.2715, r_shoulder_roll: -0.3021, r_elbow: 0.6949, l_hip_yaw: -0.0217,
    l_hip_roll: -0.0482, l_hip_pitch: 0.5453, l_knee: 0.5933, l_ankle_pitch: 0.2141, l_ankle_roll: 0.0148, r_hip_yaw: -0.0229, r_hip_roll: -0.0551, r_hip_pitch: 0.5279, r_knee: 0.689, r_ankle_pitch: 0.3272,
    r_ankle_roll: 0.0219}
- beat: 12.125
  pose: {head_pan: -0.0235, head_tilt: -0.0553, l_shoulder_pitch: 0.2646, l_shoulder_roll: 0.223, l_elbow: 0.5697, r_shoulder_pitch: 0.2748, r_shoulder_roll: -0.3055, r_elbow: 0.6954, l_hip_yaw: -0.0178,
    l_hip_roll: -0.0467, l_hip_pitch: 0.5434, l_knee: 0.5957, l_ankle_pitch: 0.2167, l_ankle_roll: 0.0144, r_hip_yaw: -0.0189, r_hip_roll: -0.0537, r_hip_pitch: 0.5253, r_knee: 0.6875, r_ankle_pitch: 0.3266,
    r_ankle_roll: 0.0214}
- beat: 12.25
  pose: {head_pan: -0.028, head_tilt: -0.0632, l_shoulder_pitch: 0.2574, l_shoulder_roll: 0.2331, l_elbow: 0.5648, r_shoulder_pitch: 0.281, r_shoulder_roll: -0.31, r_elbow: 0.7009, l_hip_yaw: -0.0099, l_hip_roll: -0.0433,
    l_hip_pitch: 0.5395, l_knee: 0.6011, l_ankle_pitch: 0.2223, l_ankle_roll: 0.0132, r_hip_yaw: -0.011, r_hip_roll: -0.0502, r_hip_pitch: 0.5195, r_knee: 0.684, r_ankle_pitch: 0.3253, r_ankle_roll: 0.0201}
- beat: 12.375
  pose: {head_pan: -0.0344, head_tilt: -0.0778, l_shoulder_pitch: 0.2452, l_shoulder_roll: 0.2465, l_elbow: 0.5719, r_shoulder_pitch: 0.2954, r_shoulder_roll: -0.3092, r_elbow: 0.727, l_hip_yaw: 0.0052,
    l_hip_roll: -0.0338, l_hip_pitch: 0.535, l_knee: 0.6125, l_ankle_pitch: 0.2324, l_ankle_roll: 0.0099, r_hip_yaw: 0.0041, r_hip_roll: -0.0405, r_hip_pitch: 0.5094, r_knee: 0.6753, r_ankle_pitch: 0.321,
    r_ankle_roll: 0.0167}
- beat: 12.5
  pose: {head_pan: -0.0377, head_tilt: -0.0922, l_shoulder_pitch: 0.2405, l_shoulder_roll: 0.2616, l_elbow: 0.5919, r_shoulder_pitch: 0.3204, r_shoulder_roll: -0.29, r_elbow: 0.7902, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0133, l_hip_pitch: 0.5415, l_knee: 0.6286, l_ankle_pitch: 0.2418, l_ankle_roll: 0.0027, r_hip_yaw: 0.0222, r_hip_roll: -0.02, r_hip_pitch: 0.5037, r_knee: 0.6574, r_ankle_pitch: 0.3084,
    r_ankle_roll: 0.0094}
- beat: 12.625
  pose: {head_pan: -0.0354, head_tilt: -0.095, l_shoulder_pitch: 0.2596, l_shoulder_roll: 0.2731, l_elbow: 0.62, r_shoulder_pitch: 0.3535, r_shoulder_roll: -0.261, r_elbow: 0.8865, l_hip_yaw: 0.0323, l_hip_roll: 0.0126,
    l_hip_pitch: 0.5641, l_knee: 0.6425, l_ankle_pitch: 0.2426, l_ankle_roll: -0.0066, r_hip_yaw: 0.0312, r_hip_roll: 0.0059, r_hip_pitch: 0.5096, r_knee: 0.6352, r_ankle_pitch: 0.2898, r_ankle_roll: 0.0002}
- beat: 12.75
  pose: {head_pan: -0.0332, head_tilt: -0.0937, l_shoulder_pitch: 0.2995, l_shoulder_roll: 0.2772, l_elbow: 0.6305, r_shoulder_pitch: 0.3961, r_shoulder_roll: -0.2324, r_elbow: 0.9539, l_hip_yaw: 0.0314,
    l_hip_roll: 0.036, l_hip_pitch: 0.5896, l_knee: 0.652, l_ankle_pitch: 0.2383, l_ankle_roll: -0.0151, r_hip_yaw: 0.0302, r_hip_roll: 0.0291, r_hip_pitch: 0.5191, r_knee: 0.617, r_ankle_pitch: 0.2737,
    r_ankle_roll: -0.0081}
- beat: 12.875
  pose: {head_pan: -0.0327, head_tilt: -0.0933, l_shoulder_pitch: 0.3353, l_shoulder_roll: 0.2744, l_elbow: 0.6254, r_shoulder_pitch: 0.4285, r_shoulder_roll: -0.2095, r_elbow: 0.9805, l_hip_yaw: 0.0257,
    l_hip_roll: 0.0526, l_hip_pitch: 0.6074, l_knee: 0.6577, l_ankle_pitch: 0.2339, l_ankle_roll: -0.0211, r_hip_yaw: 0.0244, r_hip_roll: 0.0456, r_hip_pitch: 0.5251, r_knee: 0.6058, r_ankle_pitch: 0.2643,
    r_ankle_roll: -0.014}
- beat: 13
  pose: {head_pan: -0.0326, head_tilt: -0.0931, l_shoulder_pitch: 0.3577, l_shoulder_roll: 0.2707, l_elbow: 0.6209, r_shoulder_pitch: 0.4477, r_shoulder_roll: -0.1952, r_elbow: 0.992, l_hip_yaw: 0.0206,
    l_hip_roll: 0.063, l_hip_pitch: 0.6181, l_knee: 0.661, l_ankle_pitch: 0.2309, l_ankle_roll: -0.0249, r_hip_yaw: 0.0192, r_hip_roll: 0.0558, r_hip_pitch: 0.5283, r_knee: 0.5995, r_ankle_pitch: 0.2593,
    r_ankle_roll: -0.0176}
- beat: 13.125
  pose: {head_pan: -0.0326, head_tilt: -0.0925, l_shoulder_pitch: 0.379, l_shoulder_roll: 0.2658, l_elbow: 0.6177, r_shoulder_pitch: 0.4662, r_shoulder_roll: -0.1813, r_elbow: 1.0021, l_hip_yaw: 0.0142,
    l_hip_roll: 0.0737, l_hip_pitch: 0.6287, l_knee: 0.6641, l_ankle_pitch: 0.2278, l_ankle_roll: -0.0288, r_hip_yaw: 0.0127, r_hip_roll: 0.0664, r_hip_pitch: 0.5311, r_knee: 0.5936, r_ankle_pitch: 0.2548,
    r_ankle_roll: -0.0213}
- beat: 13.25
  pose: {head_pan: -0.0328, head_tilt: -0.0907, l_shoulder_pitch: 0.4115, l_shoulder_roll: 0.2567, l_elbow: 0.6165, r_shoulder_pitch: 0.4963, r_shoulder_roll: -0.1593, r_elbow: 1.0188, l_hip_yaw: 0.0016,
    l_hip_roll: 0.0924, l_hip_pitch: 0.6463, l_knee: 0.6692, l_ankle_pitch: 0.2225, l_ankle_roll: -0.0356, r_hip_yaw: 0.0, r_hip_roll: 0.0847, r_hip_pitch: 0.5352, r_knee: 0.584, r_ankle_pitch: 0.2482,
    r_ankle_roll: -0.0277}
- beat: 13.375
  pose: {head_pan: -0.0338, head_tilt: -0.0863, l_shoulder_pitch: 0.4499, l_shoulder_roll: 0.2441, l_elbow: 0.6239, r_shoulder_pitch: 0.5399, r_shoulder_roll: -0.1313, r_elbow: 1.0516, l_hip_yaw: -0.0213,
    l_hip_roll: 0.1238, l_hip_pitch: 0.672, l_knee: 0.6777, l_ankle_pitch: 0.2149, l_ankle_roll: -0.0471, r_hip_yaw: -0.0232, r_hip_roll: 0.1149, r_hip_pitch: 0.5387, r_knee: 0.5703, r_ankle_pitch: 0.2405,
    r_ankle_roll: -0.0381}
- beat: 13.5
  pose: {head_pan: -0.0383, head_tilt: -0.0826, l_shoulder_pitch: 0.4796, l_shoulder_roll: 0.237, l_elbow: 0.6223, r_shoulder_pitch: 0.5877, r_shoulder_roll: -0.1083, r_elbow: 1.1039, l_hip_yaw: -0.0534,
    l_hip_roll: 0.164, l_hip_pitch: 0.6952, l_knee: 0.6905, l_ankle_pitch: 0.21, l_ankle_roll: -0.0623, r_hip_yaw: -0.0558, r_hip_roll: 0.1531, r_hip_pitch: 0.5339, r_knee: 0.5569, r_ankle_pitch: 0.2372,
    r_ankle_roll: -0.0511}
- beat: 13.625
  pose: {head_pan: -0.0465, head_tilt: -0.0828, l_shoulder_pitch: 0.4944, l_shoulder_roll: 0.2453, l_elbow: 0.5881, r_shoulder_pitch: 0.6322, r_shoulder_roll: -0.0934, r_elbow: 1.1549, l_hip_yaw: -0.0883,
    l_hip_roll: 0.1985, l_hip_pitch: 0.7006, l_knee: 0.705, l_ankle_pitch: 0.2125, l_ankle_roll: -0.0759, r_hip_yaw: -0.0912, r_hip_roll: 0.185, r_hip_pitch: 0.5144, r_knee: 0.551, r_ankle_pitch: 0.244,
    r_ankle_roll: -0.0621}
- beat: 13.75
  pose: {head_pan: -0.0516, head_tilt: -0.0827, l_shoulder_pitch: 0.495, l_shoulder_roll: 0.2649, l_elbow: 0.553, r_shoulder_pitch: 0.6645, r_shoulder_roll: -0.0824, r_elbow: 1.1895, l_hip_yaw: -0.1151,
    l_hip_roll: 0.2154, l_hip_pitch: 0.6919, l_knee: 0.7145, l_ankle_pitch: 0.2182, l_ankle_roll: -0.0833, r_hip_yaw: -0.1182, r_hip_roll: 0.2, r_hip_pitch: 0.4921, r_knee: 0.5526, r_ankle_pitch: 0.2555,
    r_ankle_roll: -0.0676}
- beat: 13.875
  pose: {head_pan: -0.0533, head_tilt: -0.0816, l_shoulder_pitch: 0.4892, l_shoulder_roll: 0.2816, l_elbow: 0.5391, r_shoulder_pitch: 0.6827, r_shoulder_roll: -0.0752, r_elbow: 1.2096, l_hip_yaw: -0.1294,
    l_hip_roll: 0.2204, l_hip_pitch: 0.6832, l_knee: 0.7184, l_ankle_pitch: 0.222, l_ankle_roll: -0.086, r_hip_yaw: -0.1325, r_hip_roll: 0.2042, r_hip_pitch: 0.4783, r_knee: 0.5556, r_ankle_pitch: 0.2635,
    r_ankle_roll: -0.0695}
- beat: 14
  pose: {head_pan: -0.0537, head_tilt: -0.0809, l_shoulder_pitch: 0.4824, l_shoulder_roll: 0.293, l_elbow: 0.5359, r_shoulder_pitch: 0.6933, r_shoulder_roll: -0.0705, r_elbow: 1.2209, l_hip_yaw: -0.1358,
    l_hip_roll: 0.221, l_hip_pitch: 0.6774, l_knee: 0.7197, l_ankle_pitch: 0.2242, l_ankle_roll: -0.0867, r_hip_yaw: -0.1389, r_hip_roll: 0.2044, r_hip_pitch: 0.4712, r_knee: 0.5579, r_ankle_pitch: 0.268,
    r_ankle_roll: -0.0699}
- beat: 14.125
  pose: {head_pan: -0.054, head_tilt: -0.0803, l_shoulder_pitch: 0.4743, l_shoulder_roll: 0.305, l_elbow: 0.5342, r_shoulder_pitch: 0.7042, r_shoulder_roll: -0.0656, r_elbow: 1.2321, l_hip_yaw: -0.1409,
    l_hip_roll: 0.2204, l_hip_pitch: 0.6714, l_knee: 0.7206, l_ankle_pitch: 0.2264, l_ankle_roll: -0.087, r_hip_yaw: -0.1439, r_hip_roll: 0.2037, r_hip_pitch: 0.4646, r_knee: 0.5604, r_ankle_pitch: 0.2723,
    r_ankle_roll: -0.07}
- beat: 14.25
  pose: {head_pan: -0.0546, head_tilt: -0.0802, l_shoulder_pitch: 0.4574, l_shoulder_roll: 0.3266, l_elbow: 0.5336, r_shoulder_pitch: 0.7242, r_shoulder_roll: -0.0565, r_elbow: 1.2511, l_hip_yaw: -0.1455,
    l_hip_roll: 0.2166, l_hip_pitch: 0.6609, l_knee: 0.7212, l_ankle_pitch: 0.2301, l_ankle_roll: -0.0864, r_hip_yaw: -0.1484, r_hip_roll: 0.1999, r_hip_pitch: 0.4553, r_knee: 0.5648, r_ankle_pitch: 0.2787,
    r_ankle_roll: -0.0694}
- beat: 14.375
  pose: {head_pan: -0.0567, head_tilt: -0.0826, l_shoulder_pitch: 0.4309, l_shoulder_roll: 0.3611, l_elbow: 0.5278, r_shoulder_pitch: 0.7602, r_shoulder_roll: -0.0424, r_elbow: 1.2843, l_hip_yaw: -0.1455,
    l_hip_roll: 0.2055, l_hip_pitch: 0.6435, l_knee: 0.7204, l_ankle_pitch: 0.2359, l_ankle_roll: -0.0833, r_hip_yaw: -0.1481, r_hip_roll: 0.1895, r_hip_pitch: 0.4437, r_knee: 0.5724, r_ankle_pitch: 0.2871,
    r_ankle_roll: -0.0671}
- beat: 14.5
  pose: {head_pan: -0.0602, head_tilt: -0.0885, l_shoulder_pitch: 0.4152, l_shoulder_roll: 0.3983, l_elbow: 0.5122, r_shoulder_pitch: 0.8094, r_shoulder_roll: -0.0388, r_elbow: 1.3425, l_hip_yaw: -0.1413,
    l_hip_roll: 0.1833, l_hip_pitch: 0.6206, l_knee: 0.7139, l_ankle_pitch: 0.2402, l_ankle_roll: -0.0762, r_hip_yaw: -0.1435, r_hip_roll: 0.1686, r_hip_pitch: 0.4341, r_knee: 0.585, r_ankle_pitch: 0.2974,
    r_ankle_roll: -0.0614}
- beat: 14.625
  pose: {head_pan: -0.0609, head_tilt: -0.0935, l_shoulder_pitch: 0.4257, l_shoulder_roll: 0.4284, l_elbow: 0.5134, r_shoulder_pitch: 0.8651, r_shoulder_roll: -0.0622, r_elbow: 1.432, l_hip_yaw: -0.1386,
    l_hip_roll: 0.1519, l_hip_pitch: 0.5994, l_knee: 0.6977, l_ankle_pitch: 0.237, l_ankle_roll: -0.0655, r_hip_yaw: -0.1404, r_hip_roll: 0.1388, r_hip_pitch: 0.4334, r_knee: 0.6028, r_ankle_pitch: 0.3079,
    r_ankle_roll: -0.0523}
- beat: 14.75
  pose: {head_pan: -0.0594, head_tilt: -0.0994, l_shoulder_pitch: 0.442, l_shoulder_roll: 0.4534, l_elbow: 0.5345, r_shoulder_pitch: 0.9127, r_shoulder_roll: -0.0892, r_elbow: 1.5173, l_hip_yaw: -0.1335,
    l_hip_roll: 0.1221, l_hip_pitch: 0.5825, l_knee: 0.6813, l_ankle_pitch: 0.2325, l_ankle_roll: -0.0551, r_hip_yaw: -0.1351, r_hip_roll: 0.1104, r_hip_pitch: 0.4369, r_knee: 0.6196, r_ankle_pitch: 0.3162,
    r_ankle_roll: -0.0433}
- beat: 14.875
  pose: {head_pan: -0.0582, head_tilt: -0.1059, l_shoulder_pitch: 0.4519, l_shoulder_roll: 0.4719, l_elbow: 0.5526, r_shoulder_pitch: 0.9395, r_shoulder_roll: -0.1045, r_elbow: 1.5717, l_hip_yaw: -0.1277,
    l_hip_roll: 0.1028, l_hip_pitch: 0.57, l_knee: 0.6723, l_ankle_pitch: 0.2314, l_ankle_roll: -0.0484, r_hip_yaw: -0.1291, r_hip_roll: 0.0919, r_hip_pitch: 0.4377, r_knee: 0.6306, r_ankle_pitch: 0.322,
    r_ankle_roll: -0.0374}
- beat: 15
  pose: {head_pan: -0.0574, head_tilt: -0.1109, l_shoulder_pitch: 0.4578, l_shoulder_roll: 0.4841, l_elbow: 0.5638, r_shoulder_pitch: 0.9532, r_shoulder_roll: -0.1126, r_elbow: 1.6036, l_hip_yaw: -0.1233,
    l_hip_roll: 0.0917, l_hip_pitch: 0.5617, l_knee: 0.6679, l_ankle_pitch: 0.2319, l_ankle_roll: -0.0445, r_hip_yaw: -0.1247, r_hip_roll: 0.0813, r_hip_pitch: 0.437, r_knee: 0.6371, r_ankle_pitch: 0.3257,
    r_ankle_roll: -0.0341}
- beat: 15.125
  pose: {head_pan: -0.0566, head_tilt: -0.1162, l_shoulder_pitch: 0.464, l_shoulder_roll: 0.4969, l_elbow: 0.5752, r_shoulder_pitch: 0.9656, r_shoulder_roll: -0.1201, r_elbow: 1.6352, l_hip_yaw: -0.1187,
    l_hip_roll: 0.0809, l_hip_pitch: 0.553, l_knee: 0.6642, l_ankle_pitch: 0.2329, l_ankle_roll: -0.0408, r_hip_yaw: -0.1199, r_hip_roll: 0.071, r_hip_pitch: 0.4357, r_knee: 0.6435, r_ankle_pitch: 0.3295,
    r_ankle_roll: -0.0308}
- beat: 15.25
  pose: {head_pan: -0.0552, head_tilt: -0.1253, l_shoulder_pitch: 0.4773, l_shoulder_roll: 0.5206, l_elbow: 0.5945, r_shoulder_pitch: 0.9832, r_shoulder_roll: -0.1326, r_elbow: 1.6883, l_hip_yaw: -0.1104,
    l_hip_roll: 0.0645, l_hip_pitch: 0.538, l_knee: 0.6596, l_ankle_pitch: 0.236, l_ankle_roll: -0.0352, r_hip_yaw: -0.1114, r_hip_roll: 0.0553, r_hip_pitch: 0.4318, r_knee: 0.6535, r_ankle_pitch: 0.336,
    r_ankle_roll: -0.0259}
- beat: 15.375
  pose: {head_pan: -0.0524, head_tilt: -0.1373, l_shoulder_pitch: 0.5072, l_shoulder_roll: 0.5606, l_elbow: 0.6273, r_shoulder_pitch: 1.0087, r_shoulder_roll: -0.1542, r_elbow: 1.7685, l_hip_yaw: -0.0981,
    l_hip_roll: 0.0431, l_hip_pitch: 0.516, l_knee: 0.655, l_ankle_pitch: 0.2419, l_ankle_roll: -0.0279, r_hip_yaw: -0.099, r_hip_roll: 0.0346, r_hip_pitch: 0.4244, r_knee: 0.6672, r_ankle_pitch: 0.3456,
    r_ankle_roll: -0.0194}
- beat: 15.5
  pose: {head_pan: -0.0486, head_tilt: -0.1466, l_shoulder_pitch: 0.5582, l_shoulder_roll: 0.6112, l_elbow: 0.6785, r_shoulder_pitch: 1.0471, r_shoulder_roll: -0.1841, r_elbow: 1.8491, l_hip_yaw: -0.0861,
    l_hip_roll: 0.0234, l_hip_pitch: 0.4938, l_knee: 0.6515, l_ankle_pitch: 0.2482, l_ankle_roll: -0.0213, r_hip_yaw: -0.0869, r_hip_roll: 0.0155, r_hip_pitch: 0.4158, r_knee: 0.6808, r_ankle_pitch: 0.3555,
    r_ankle_roll: -0.0133}
- beat: 15.625
  pose: {head_pan: -0.0459, head_tilt: -0.1496, l_shoulder_pitch: 0.6155, l_shoulder_roll: 0.6574, l_elbow: 0.7303, r_shoulder_pitch: 1.0975, r_shoulder_roll: -0.212, r_elbow: 1.9038, l_hip_yaw: -0.0781,
    l_hip_roll: 0.008, l_hip_pitch: 0.4761, l_knee: 0.6487, l_ankle_pitch: 0.253, l_ankle_roll: -0.0161, r_hip_yaw: -0.0787, r_hip_roll: 0.0004, r_hip_pitch: 0.4085, r_knee: 0.6921, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.0084}
- beat: 15.75
  pose: {head_pan: -0.0445, head_tilt: -0.15, l_shoulder_pitch: 0.6624, l_shoulder_roll: 0.6891, l_elbow: 0.7609, r_shoulder_pitch: 1.1415, r_shoulder_roll: -0.2289, r_elbow: 1.9325, l_hip_yaw: -0.0736,
    l_hip_roll: -0.0016, l_hip_pitch: 0.4637, l_knee: 0.6474, l_ankle_pitch: 0.2567, l_ankle_roll: -0.0129, r_hip_yaw: -0.0741, r_hip_roll: -0.0091, r_hip_pitch: 0.4024, r_knee: 0.6996, r_ankle_pitch: 0.3703,
    r_ankle_roll: -0.0054}
- beat: 15.875
  pose: {head_pan: -0.0438, head_tilt: -0.1506, l_shoulder_pitch: 0.6901, l_shoulder_roll: 0.7064, l_elbow: 0.7738, r_shoulder_pitch: 1.172, r_shoulder_roll: -0.2362, r_elbow: 1.949, l_hip_yaw: -0.0712,
    l_hip_roll: -0.0063, l_hip_pitch: 0.4569, l_knee: 0.647, l_ankle_pitch: 0.259, l_ankle_roll: -0.0114, r_hip_yaw: -0.0717, r_hip_roll: -0.0138, r_hip_pitch: 0.3986, r_knee: 0.7034, r_ankle_pitch: 0.3737,
    r_ankle_roll: -0.0039}
- beat: 16
  pose: {head_pan: -0.0434, head_tilt: -0.1511, l_shoulder_pitch: 0.7043, l_shoulder_roll: 0.7153, l_elbow: 0.7795, r_shoulder_pitch: 1.1904, r_shoulder_roll: -0.2394, r_elbow: 1.9592, l_hip_yaw: -0.0699,
    l_hip_roll: -0.0085, l_hip_pitch: 0.4535, l_knee: 0.647, l_ankle_pitch: 0.2603, l_ankle_roll: -0.0107, r_hip_yaw: -0.0704, r_hip_roll: -0.016, r_hip_pitch: 0.3965, r_knee: 0.7052, r_ankle_pitch: 0.3754,
    r_ankle_roll: -0.0032}
