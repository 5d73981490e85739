# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_001_004
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 1-4, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0283, head_tilt: -0.0367, l_shoulder_pitch: -0.182, l_shoulder_roll: 1.3043, l_elbow: 0.4836, r_shoulder_pitch: -0.0425, r_shoulder_roll: -1.3045, r_elbow: 0.4675, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0091, l_hip_pitch: 0.4358, l_knee: 0.6795, l_ankle_pitch: 0.3192, l_ankle_roll: -0.0053, r_hip_yaw: 0.0047, r_hip_roll: 0.0025, r_hip_pitch: 0.3701, r_knee: 0.6679, r_ankle_pitch: 0.3734,
    r_ankle_roll: 0.0013}
- beat: 0.125
  pose: {head_pan: 0.0284, head_tilt: -0.037, l_shoulder_pitch: -0.1823, l_shoulder_roll: 1.3482, l_elbow: 0.4839, r_shoulder_pitch: -0.0423, r_shoulder_roll: -1.3487, r_elbow: 0.4668, l_hip_yaw: 0.0052,
    l_hip_roll: 0.0099, l_hip_pitch: 0.4371, l_knee: 0.6797, l_ankle_pitch: 0.3186, l_ankle_roll: -0.0056, r_hip_yaw: 0.0047, r_hip_roll: 0.0033, r_hip_pitch: 0.371, r_knee: 0.6674, r_ankle_pitch: 0.3724,
    r_ankle_roll: 0.001}
- beat: 0.25
  pose: {head_pan: 0.0283, head_tilt: -0.0372, l_shoulder_pitch: -0.18, l_shoulder_roll: 1.3591, l_elbow: 0.4852, r_shoulder_pitch: -0.0414, r_shoulder_roll: -1.3599, r_elbow: 0.4667, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0108, l_hip_pitch: 0.4381, l_knee: 0.68, l_ankle_pitch: 0.3184, l_ankle_roll: -0.0059, r_hip_yaw: 0.0046, r_hip_roll: 0.0042, r_hip_pitch: 0.3715, r_knee: 0.6667, r_ankle_pitch: 0.3717,
    r_ankle_roll: 0.0007}
- beat: 0.375
  pose: {head_pan: 0.0281, head_tilt: -0.0373, l_shoulder_pitch: -0.1759, l_shoulder_roll: 1.3604, l_elbow: 0.4872, r_shoulder_pitch: -0.0405, r_shoulder_roll: -1.3615, r_elbow: 0.4665, l_hip_yaw: 0.005,
    l_hip_roll: 0.0117, l_hip_pitch: 0.439, l_knee: 0.6805, l_ankle_pitch: 0.3183, l_ankle_roll: -0.0062, r_hip_yaw: 0.0045, r_hip_roll: 0.0052, r_hip_pitch: 0.3717, r_knee: 0.666, r_ankle_pitch: 0.3711,
    r_ankle_roll: 0.0004}
- beat: 0.5
  pose: {head_pan: 0.0279, head_tilt: -0.0374, l_shoulder_pitch: -0.1728, l_shoulder_roll: 1.3603, l_elbow: 0.4902, r_shoulder_pitch: -0.0395, r_shoulder_roll: -1.3612, r_elbow: 0.4666, l_hip_yaw: 0.0049,
    l_hip_roll: 0.0128, l_hip_pitch: 0.4399, l_knee: 0.6811, l_ankle_pitch: 0.3183, l_ankle_roll: -0.0066, r_hip_yaw: 0.0044, r_hip_roll: 0.0063, r_hip_pitch: 0.3718, r_knee: 0.6652, r_ankle_pitch: 0.3705,
    r_ankle_roll: 0.0}
- beat: 0.625
  pose: {head_pan: 0.0278, head_tilt: -0.0375, l_shoulder_pitch: -0.1722, l_shoulder_roll: 1.3603, l_elbow: 0.4938, r_shoulder_pitch: -0.039, r_shoulder_roll: -1.3605, r_elbow: 0.4672, l_hip_yaw: 0.0047,
    l_hip_roll: 0.014, l_hip_pitch: 0.4408, l_knee: 0.6817, l_ankle_pitch: 0.3184, l_ankle_roll: -0.007, r_hip_yaw: 0.0042, r_hip_roll: 0.0074, r_hip_pitch: 0.3719, r_knee: 0.6644, r_ankle_pitch: 0.3699,
    r_ankle_roll: -0.0004}
- beat: 0.75
  pose: {head_pan: 0.0277, head_tilt: -0.0376, l_shoulder_pitch: -0.1729, l_shoulder_roll: 1.3606, l_elbow: 0.4971, r_shoulder_pitch: -0.0399, r_shoulder_roll: -1.3595, r_elbow: 0.4679, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0151, l_hip_pitch: 0.4415, l_knee: 0.6823, l_ankle_pitch: 0.3185, l_ankle_roll: -0.0073, r_hip_yaw: 0.004, r_hip_roll: 0.0085, r_hip_pitch: 0.3719, r_knee: 0.6636, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0007}
- beat: 0.875
  pose: {head_pan: 0.0278, head_tilt: -0.038, l_shoulder_pitch: -0.1729, l_shoulder_roll: 1.3609, l_elbow: 0.4994, r_shoulder_pitch: -0.0411, r_shoulder_roll: -1.3586, r_elbow: 0.4681, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0161, l_hip_pitch: 0.4421, l_knee: 0.6829, l_ankle_pitch: 0.3187, l_ankle_roll: -0.0077, r_hip_yaw: 0.0039, r_hip_roll: 0.0095, r_hip_pitch: 0.3717, r_knee: 0.6629, r_ankle_pitch: 0.3691,
    r_ankle_roll: -0.0011}
- beat: 1
  pose: {head_pan: 0.0279, head_tilt: -0.0383, l_shoulder_pitch: -0.1718, l_shoulder_roll: 1.3611, l_elbow: 0.5008, r_shoulder_pitch: -0.0418, r_shoulder_roll: -1.3578, r_elbow: 0.4681, l_hip_yaw: 0.0042,
    l_hip_roll: 0.017, l_hip_pitch: 0.4426, l_knee: 0.6835, l_ankle_pitch: 0.3188, l_ankle_roll: -0.008, r_hip_yaw: 0.0037, r_hip_roll: 0.0104, r_hip_pitch: 0.3715, r_knee: 0.6624, r_ankle_pitch: 0.3687,
    r_ankle_roll: -0.0014}
- beat: 1.125
  pose: {head_pan: 0.0279, head_tilt: -0.0386, l_shoulder_pitch: -0.1702, l_shoulder_roll: 1.361, l_elbow: 0.5022, r_shoulder_pitch: -0.0416, r_shoulder_roll: -1.3572, r_elbow: 0.4686, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0177, l_hip_pitch: 0.443, l_knee: 0.6839, l_ankle_pitch: 0.319, l_ankle_roll: -0.0083, r_hip_yaw: 0.0037, r_hip_roll: 0.0111, r_hip_pitch: 0.3715, r_knee: 0.6619, r_ankle_pitch: 0.3684,
    r_ankle_roll: -0.0016}
- beat: 1.25
  pose: {head_pan: 0.0279, head_tilt: -0.0388, l_shoulder_pitch: -0.1681, l_shoulder_roll: 1.3607, l_elbow: 0.5036, r_shoulder_pitch: -0.0401, r_shoulder_roll: -1.3567, r_elbow: 0.4698, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0183, l_hip_pitch: 0.4433, l_knee: 0.6843, l_ankle_pitch: 0.319, l_ankle_roll: -0.0085, r_hip_yaw: 0.0037, r_hip_roll: 0.0117, r_hip_pitch: 0.3715, r_knee: 0.6615, r_ankle_pitch: 0.3681,
    r_ankle_roll: -0.0019}
- beat: 1.375
  pose: {head_pan: 0.0279, head_tilt: -0.039, l_shoulder_pitch: -0.1653, l_shoulder_roll: 1.3604, l_elbow: 0.5049, r_shoulder_pitch: -0.0377, r_shoulder_roll: -1.3561, r_elbow: 0.4709, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0189, l_hip_pitch: 0.4437, l_knee: 0.6846, l_ankle_pitch: 0.3191, l_ankle_roll: -0.0087, r_hip_yaw: 0.0039, r_hip_roll: 0.0123, r_hip_pitch: 0.3714, r_knee: 0.6611, r_ankle_pitch: 0.3678,
    r_ankle_roll: -0.002}
- beat: 1.5
  pose: {head_pan: 0.0279, head_tilt: -0.0391, l_shoulder_pitch: -0.1615, l_shoulder_roll: 1.3602, l_elbow: 0.5062, r_shoulder_pitch: -0.0351, r_shoulder_roll: -1.3555, r_elbow: 0.4719, l_hip_yaw: 0.0045,
    l_hip_roll: 0.0193, l_hip_pitch: 0.4438, l_knee: 0.6849, l_ankle_pitch: 0.3192, l_ankle_roll: -0.0088, r_hip_yaw: 0.004, r_hip_roll: 0.0127, r_hip_pitch: 0.3714, r_knee: 0.6608, r_ankle_pitch: 0.3676,
    r_ankle_roll: -0.0022}
- beat: 1.625
  pose: {head_pan: 0.028, head_tilt: -0.0392, l_shoulder_pitch: -0.1574, l_shoulder_roll: 1.3599, l_elbow: 0.5076, r_shoulder_pitch: -0.0331, r_shoulder_roll: -1.3551, r_elbow: 0.4729, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0197, l_hip_pitch: 0.444, l_knee: 0.6851, l_ankle_pitch: 0.3193, l_ankle_roll: -0.0089, r_hip_yaw: 0.004, r_hip_roll: 0.0131, r_hip_pitch: 0.3713, r_knee: 0.6606, r_ankle_pitch: 0.3674,
    r_ankle_roll: -0.0023}
- beat: 1.75
  pose: {head_pan: 0.0279, head_tilt: -0.0392, l_shoulder_pitch: -0.1537, l_shoulder_roll: 1.3598, l_elbow: 0.509, r_shoulder_pitch: -0.0316, r_shoulder_roll: -1.3546, r_elbow: 0.4738, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0199, l_hip_pitch: 0.4442, l_knee: 0.6852, l_ankle_pitch: 0.3193, l_ankle_roll: -0.009, r_hip_yaw: 0.0041, r_hip_roll: 0.0133, r_hip_pitch: 0.3714, r_knee: 0.6605, r_ankle_pitch: 0.3673,
    r_ankle_roll: -0.0024}
- beat: 1.875
  pose: {head_pan: 0.0278, head_tilt: -0.0392, l_shoulder_pitch: -0.1505, l_shoulder_roll: 1.3598, l_elbow: 0.5103, r_shoulder_pitch: -0.0299, r_shoulder_roll: -1.3538, r_elbow: 0.4746, l_hip_yaw: 0.0047,
    l_hip_roll: 0.02, l_hip_pitch: 0.4443, l_knee: 0.6853, l_ankle_pitch: 0.3192, l_ankle_roll: -0.009, r_hip_yaw: 0.0042, r_hip_roll: 0.0134, r_hip_pitch: 0.3715, r_knee: 0.6604, r_ankle_pitch: 0.3672,
    r_ankle_roll: -0.0024}
- beat: 2
  pose: {head_pan: 0.0279, head_tilt: -0.0393, l_shoulder_pitch: -0.1472, l_shoulder_roll: 1.36, l_elbow: 0.5113, r_shoulder_pitch: -0.0284, r_shoulder_roll: -1.3528, r_elbow: 0.4751, l_hip_yaw: 0.0047,
    l_hip_roll: 0.02, l_hip_pitch: 0.4444, l_knee: 0.6852, l_ankle_pitch: 0.3191, l_ankle_roll: -0.009, r_hip_yaw: 0.0042, r_hip_roll: 0.0134, r_hip_pitch: 0.3716, r_knee: 0.6604, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.125
  pose: {head_pan: 0.0279, head_tilt: -0.0395, l_shoulder_pitch: -0.1429, l_shoulder_roll: 1.36, l_elbow: 0.5122, r_shoulder_pitch: -0.0281, r_shoulder_roll: -1.3516, r_elbow: 0.4756, l_hip_yaw: 0.0046,
    l_hip_roll: 0.02, l_hip_pitch: 0.4444, l_knee: 0.6852, l_ankle_pitch: 0.3191, l_ankle_roll: -0.009, r_hip_yaw: 0.0041, r_hip_roll: 0.0134, r_hip_pitch: 0.3716, r_knee: 0.6604, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.25
  pose: {head_pan: 0.0279, head_tilt: -0.0398, l_shoulder_pitch: -0.1378, l_shoulder_roll: 1.3599, l_elbow: 0.513, r_shoulder_pitch: -0.0295, r_shoulder_roll: -1.3502, r_elbow: 0.4763, l_hip_yaw: 0.0045,
    l_hip_roll: 0.0199, l_hip_pitch: 0.4445, l_knee: 0.6852, l_ankle_pitch: 0.319, l_ankle_roll: -0.009, r_hip_yaw: 0.0039, r_hip_roll: 0.0133, r_hip_pitch: 0.3717, r_knee: 0.6605, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.375
  pose: {head_pan: 0.0279, head_tilt: -0.04, l_shoulder_pitch: -0.1336, l_shoulder_roll: 1.3598, l_elbow: 0.5136, r_shoulder_pitch: -0.0317, r_shoulder_roll: -1.3487, r_elbow: 0.477, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0198, l_hip_pitch: 0.4446, l_knee: 0.685, l_ankle_pitch: 0.3188, l_ankle_roll: -0.009, r_hip_yaw: 0.0038, r_hip_roll: 0.0132, r_hip_pitch: 0.3718, r_knee: 0.6605, r_ankle_pitch: 0.3671,
    r_ankle_roll: -0.0024}
- beat: 2.5
  pose: {head_pan: 0.0279, head_tilt: -0.0401, l_shoulder_pitch: -0.1322, l_shoulder_roll: 1.3597, l_elbow: 0.5139, r_shoulder_pitch: -0.0334, r_shoulder_roll: -1.3472, r_elbow: 0.4774, l_hip_yaw: 0.0043,
    l_hip_roll: 0.0196, l_hip_pitch: 0.4448, l_knee: 0.6848, l_ankle_pitch: 0.3186, l_ankle_roll: -0.0089, r_hip_yaw: 0.0038, r_hip_roll: 0.013, r_hip_pitch: 0.3722, r_knee: 0.6606, r_ankle_pitch: 0.367,
    r_ankle_roll: -0.0023}
- beat: 2.625
  pose: {head_pan: 0.0281, head_tilt: -0.0401, l_shoulder_pitch: -0.1334, l_shoulder_roll: 1.3597, l_elbow: 0.5135, r_shoulder_pitch: -0.0348, r_shoulder_roll: -1.3462, r_elbow: 0.4774, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0193, l_hip_pitch: 0.4449, l_knee: 0.6844, l_ankle_pitch: 0.3183, l_ankle_roll: -0.0088, r_hip_yaw: 0.0039, r_hip_roll: 0.0127, r_hip_pitch: 0.3726, r_knee: 0.6607, r_ankle_pitch: 0.367,
    r_ankle_roll: -0.0022}
- beat: 2.75
  pose: {head_pan: 0.0281, head_tilt: -0.0402, l_shoulder_pitch: -0.1355, l_shoulder_roll: 1.3599, l_elbow: 0.5129, r_shoulder_pitch: -0.0366, r_shoulder_roll: -1.3454, r_elbow: 0.4771, l_hip_yaw: 0.0045,
    l_hip_roll: 0.019, l_hip_pitch: 0.4452, l_knee: 0.6841, l_ankle_pitch: 0.3181, l_ankle_roll: -0.0087, r_hip_yaw: 0.0039, r_hip_roll: 0.0124, r_hip_pitch: 0.3731, r_knee: 0.6608, r_ankle_pitch: 0.3669,
    r_ankle_roll: -0.0021}
- beat: 2.875
  pose: {head_pan: 0.028, head_tilt: -0.0405, l_shoulder_pitch: -0.1379, l_shoulder_roll: 1.3604, l_elbow: 0.5126, r_shoulder_pitch: -0.0383, r_shoulder_roll: -1.3448, r_elbow: 0.4769, l_hip_yaw: 0.0045,
    l_hip_roll: 0.0188, l_hip_pitch: 0.4455, l_knee: 0.6839, l_ankle_pitch: 0.3179, l_ankle_roll: -0.0087, r_hip_yaw: 0.004, r_hip_roll: 0.0122, r_hip_pitch: 0.3735, r_knee: 0.6608, r_ankle_pitch: 0.3668,
    r_ankle_roll: -0.0021}
- beat: 3
  pose: {head_pan: 0.0279, head_tilt: -0.0409, l_shoulder_pitch: -0.1392, l_shoulder_roll: 1.3609, l_elbow: 0.5127, r_shoulder_pitch: -0.0394, r_shoulder_roll: -1.3441, r_elbow: 0.4771, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0187, l_hip_pitch: 0.4457, l_knee: 0.6837, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0087, r_hip_yaw: 0.0041, r_hip_roll: 0.0121, r_hip_pitch: 0.3739, r_knee: 0.6608, r_ankle_pitch: 0.3666,
    r_ankle_roll: -0.002}
- beat: 3.125
  pose: {head_pan: 0.028, head_tilt: -0.0413, l_shoulder_pitch: -0.1378, l_shoulder_roll: 1.3611, l_elbow: 0.5129, r_shoulder_pitch: -0.0392, r_shoulder_roll: -1.3434, r_elbow: 0.4775, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0186, l_hip_pitch: 0.4459, l_knee: 0.6836, l_ankle_pitch: 0.3175, l_ankle_roll: -0.0086, r_hip_yaw: 0.0043, r_hip_roll: 0.012, r_hip_pitch: 0.3742, r_knee: 0.6609, r_ankle_pitch: 0.3665,
    r_ankle_roll: -0.002}
- beat: 3.25
  pose: {head_pan: 0.0281, head_tilt: -0.0415, l_shoulder_pitch: -0.1341, l_shoulder_roll: 1.361, l_elbow: 0.5131, r_shoulder_pitch: -0.0372, r_shoulder_roll: -1.3425, r_elbow: 0.478, l_hip_yaw: 0.005,
    l_hip_roll: 0.0185, l_hip_pitch: 0.446, l_knee: 0.6835, l_ankle_pitch: 0.3174, l_ankle_roll: -0.0086, r_hip_yaw: 0.0045, r_hip_roll: 0.0119, r_hip_pitch: 0.3744, r_knee: 0.6609, r_ankle_pitch: 0.3664,
    r_ankle_roll: -0.002}
- beat: 3.375
  pose: {head_pan: 0.028, head_tilt: -0.0415, l_shoulder_pitch: -0.1287, l_shoulder_roll: 1.3607, l_elbow: 0.513, r_shoulder_pitch: -0.0328, r_shoulder_roll: -1.3411, r_elbow: 0.4783, l_hip_yaw: 0.0053,
    l_hip_roll: 0.0185, l_hip_pitch: 0.4461, l_knee: 0.6834, l_ankle_pitch: 0.3174, l_ankle_roll: -0.0086, r_hip_yaw: 0.0048, r_hip_roll: 0.0119, r_hip_pitch: 0.3746, r_knee: 0.6609, r_ankle_pitch: 0.3662,
    r_ankle_roll: -0.002}
- beat: 3.5
  pose: {head_pan: 0.0281, head_tilt: -0.0414, l_shoulder_pitch: -0.1231, l_shoulder_roll: 1.3603, l_elbow: 0.5128, r_shoulder_pitch: -0.0264, r_shoulder_roll: -1.3395, r_elbow: 0.4785, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0185, l_hip_pitch: 0.446, l_knee: 0.6835, l_ankle_pitch: 0.3174, l_ankle_roll: -0.0086, r_hip_yaw: 0.0052, r_hip_roll: 0.0119, r_hip_pitch: 0.3747, r_knee: 0.6609, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 3.625
  pose: {head_pan: 0.0282, head_tilt: -0.0412, l_shoulder_pitch: -0.1182, l_shoulder_roll: 1.3601, l_elbow: 0.5126, r_shoulder_pitch: -0.0193, r_shoulder_roll: -1.3379, r_elbow: 0.4786, l_hip_yaw: 0.0061,
    l_hip_roll: 0.0185, l_hip_pitch: 0.4459, l_knee: 0.6835, l_ankle_pitch: 0.3174, l_ankle_roll: -0.0086, r_hip_yaw: 0.0056, r_hip_roll: 0.0119, r_hip_pitch: 0.3748, r_knee: 0.6609, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.002}
- beat: 3.75
  pose: {head_pan: 0.0283, head_tilt: -0.041, l_shoulder_pitch: -0.1146, l_shoulder_roll: 1.3603, l_elbow: 0.5125, r_shoulder_pitch: -0.0138, r_shoulder_roll: -1.3366, r_elbow: 0.479, l_hip_yaw: 0.0064,
    l_hip_roll: 0.0185, l_hip_pitch: 0.4458, l_knee: 0.6835, l_ankle_pitch: 0.3175, l_ankle_roll: -0.0086, r_hip_yaw: 0.0059, r_hip_roll: 0.0119, r_hip_pitch: 0.3747, r_knee: 0.6609, r_ankle_pitch: 0.3659,
    r_ankle_roll: -0.002}
- beat: 3.875
  pose: {head_pan: 0.0284, head_tilt: -0.041, l_shoulder_pitch: -0.1123, l_shoulder_roll: 1.3612, l_elbow: 0.5128, r_shoulder_pitch: -0.0111, r_shoulder_roll: -1.3356, r_elbow: 0.4793, l_hip_yaw: 0.0066,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4455, l_knee: 0.6836, l_ankle_pitch: 0.3176, l_ankle_roll: -0.0086, r_hip_yaw: 0.0061, r_hip_roll: 0.0118, r_hip_pitch: 0.3746, r_knee: 0.661, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.002}
- beat: 4
  pose: {head_pan: 0.0284, head_tilt: -0.0411, l_shoulder_pitch: -0.1112, l_shoulder_roll: 1.3622, l_elbow: 0.5135, r_shoulder_pitch: -0.01, r_shoulder_roll: -1.3346, r_elbow: 0.4794, l_hip_yaw: 0.0067,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4453, l_knee: 0.6836, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0086, r_hip_yaw: 0.0062, r_hip_roll: 0.0118, r_hip_pitch: 0.3744, r_knee: 0.6611, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 4.125
  pose: {head_pan: 0.0285, head_tilt: -0.0412, l_shoulder_pitch: -0.1109, l_shoulder_roll: 1.3628, l_elbow: 0.5147, r_shoulder_pitch: -0.0095, r_shoulder_roll: -1.3336, r_elbow: 0.4798, l_hip_yaw: 0.0067,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4452, l_knee: 0.6836, l_ankle_pitch: 0.3177, l_ankle_roll: -0.0086, r_hip_yaw: 0.0062, r_hip_roll: 0.0118, r_hip_pitch: 0.3743, r_knee: 0.6611, r_ankle_pitch: 0.3661,
    r_ankle_roll: -0.002}
- beat: 4.25
  pose: {head_pan: 0.0287, head_tilt: -0.0413, l_shoulder_pitch: -0.1103, l_shoulder_roll: 1.3621, l_elbow: 0.5164, r_shoulder_pitch: -0.0093, r_shoulder_roll: -1.3319, r_elbow: 0.481, l_hip_yaw: 0.0066,
    l_hip_roll: 0.0185, l_hip_pitch: 0.4455, l_knee: 0.6836, l_ankle_pitch: 0.3176, l_ankle_roll: -0.0086, r_hip_yaw: 0.0061, r_hip_roll: 0.0119, r_hip_pitch: 0.3745, r_knee: 0.6611, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.002}
- beat: 4.375
  pose: {head_pan: 0.0288, head_tilt: -0.0412, l_shoulder_pitch: -0.1086, l_shoulder_roll: 1.3585, l_elbow: 0.5202, r_shoulder_pitch: -0.0089, r_shoulder_roll: -1.3282, r_elbow: 0.4838, l_hip_yaw: 0.0065,
    l_hip_roll: 0.0186, l_hip_pitch: 0.446, l_knee: 0.6835, l_ankle_pitch: 0.3173, l_ankle_roll: -0.0087, r_hip_yaw: 0.006, r_hip_roll: 0.012, r_hip_pitch: 0.375, r_knee: 0.6609, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0021}
- beat: 4.5
  pose: {head_pan: 0.0288, head_tilt: -0.041, l_shoulder_pitch: -0.1049, l_shoulder_roll: 1.3503, l_elbow: 0.527, r_shoulder_pitch: -0.0077, r_shoulder_roll: -1.321, r_elbow: 0.4886, l_hip_yaw: 0.0064,
    l_hip_roll: 0.0188, l_hip_pitch: 0.447, l_knee: 0.6834, l_ankle_pitch: 0.3168, l_ankle_roll: -0.0087, r_hip_yaw: 0.0059, r_hip_roll: 0.0122, r_hip_pitch: 0.3758, r_knee: 0.6606, r_ankle_pitch: 0.3652,
    r_ankle_roll: -0.0021}
- beat: 4.625
  pose: {head_pan: 0.0288, head_tilt: -0.0406, l_shoulder_pitch: -0.0957, l_shoulder_roll: 1.3357, l_elbow: 0.5364, r_shoulder_pitch: -0.0051, r_shoulder_roll: -1.3088, r_elbow: 0.4952, l_hip_yaw: 0.0062,
    l_hip_roll: 0.0189, l_hip_pitch: 0.4483, l_knee: 0.683, l_ankle_pitch: 0.316, l_ankle_roll: -0.0088, r_hip_yaw: 0.0056, r_hip_roll: 0.0123, r_hip_pitch: 0.377, r_knee: 0.6602, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0021}
- beat: 4.75
  pose: {head_pan: 0.0288, head_tilt: -0.0398, l_shoulder_pitch: -0.0755, l_shoulder_roll: 1.3148, l_elbow: 0.5442, r_shoulder_pitch: -0.0002, r_shoulder_roll: -1.2907, r_elbow: 0.5028, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0191, l_hip_pitch: 0.4502, l_knee: 0.6825, l_ankle_pitch: 0.3149, l_ankle_roll: -0.0088, r_hip_yaw: 0.0051, r_hip_roll: 0.0125, r_hip_pitch: 0.3787, r_knee: 0.6598, r_ankle_pitch: 0.3636,
    r_ankle_roll: -0.0022}
- beat: 4.875
  pose: {head_pan: 0.0286, head_tilt: -0.0386, l_shoulder_pitch: -0.0382, l_shoulder_roll: 1.2891, l_elbow: 0.5446, r_shoulder_pitch: 0.0067, r_shoulder_roll: -1.2665, r_elbow: 0.5093, l_hip_yaw: 0.0046,
    l_hip_roll: 0.0193, l_hip_pitch: 0.4525, l_knee: 0.6818, l_ankle_pitch: 0.3133, l_ankle_roll: -0.0089, r_hip_yaw: 0.004, r_hip_roll: 0.0127, r_hip_pitch: 0.3808, r_knee: 0.6594, r_ankle_pitch: 0.3625,
    r_ankle_roll: -0.0023}
- beat: 5
  pose: {head_pan: 0.0283, head_tilt: -0.037, l_shoulder_pitch: 0.0231, l_shoulder_roll: 1.2572, l_elbow: 0.5353, r_shoulder_pitch: 0.0132, r_shoulder_roll: -1.2367, r_elbow: 0.5133, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0196, l_hip_pitch: 0.4554, l_knee: 0.681, l_ankle_pitch: 0.3111, l_ankle_roll: -0.009, r_hip_yaw: 0.0018, r_hip_roll: 0.013, r_hip_pitch: 0.3832, r_knee: 0.659, r_ankle_pitch: 0.3614,
    r_ankle_roll: -0.0024}
- beat: 5.125
  pose: {head_pan: 0.0279, head_tilt: -0.0348, l_shoulder_pitch: 0.0991, l_shoulder_roll: 1.2177, l_elbow: 0.5231, r_shoulder_pitch: 0.0185, r_shoulder_roll: -1.203, r_elbow: 0.5147, l_hip_yaw: -0.0009,
    l_hip_roll: 0.02, l_hip_pitch: 0.4589, l_knee: 0.68, l_ankle_pitch: 0.3084, l_ankle_roll: -0.0091, r_hip_yaw: -0.0014, r_hip_roll: 0.0134, r_hip_pitch: 0.3858, r_knee: 0.6585, r_ankle_pitch: 0.3601,
    r_ankle_roll: -0.0025}
- beat: 5.25
  pose: {head_pan: 0.0269, head_tilt: -0.0316, l_shoulder_pitch: 0.1706, l_shoulder_roll: 1.1694, l_elbow: 0.5172, r_shoulder_pitch: 0.0259, r_shoulder_roll: -1.1648, r_elbow: 0.5152, l_hip_yaw: -0.0044,
    l_hip_roll: 0.0207, l_hip_pitch: 0.463, l_knee: 0.6791, l_ankle_pitch: 0.3055, l_ankle_roll: -0.0093, r_hip_yaw: -0.005, r_hip_roll: 0.0141, r_hip_pitch: 0.3887, r_knee: 0.6578, r_ankle_pitch: 0.3585,
    r_ankle_roll: -0.0027}
- beat: 5.375
  pose: {head_pan: 0.0256, head_tilt: -0.0279, l_shoulder_pitch: 0.2261, l_shoulder_roll: 1.1144, l_elbow: 0.5208, r_shoulder_pitch: 0.0371, r_shoulder_roll: -1.1217, r_elbow: 0.5178, l_hip_yaw: -0.0073,
    l_hip_roll: 0.0218, l_hip_pitch: 0.4675, l_knee: 0.6784, l_ankle_pitch: 0.3025, l_ankle_roll: -0.0095, r_hip_yaw: -0.008, r_hip_roll: 0.0152, r_hip_pitch: 0.3918, r_knee: 0.6567, r_ankle_pitch: 0.3565,
    r_ankle_roll: -0.0029}
- beat: 5.5
  pose: {head_pan: 0.0244, head_tilt: -0.0245, l_shoulder_pitch: 0.2607, l_shoulder_roll: 1.0527, l_elbow: 0.5334, r_shoulder_pitch: 0.0517, r_shoulder_roll: -1.0732, r_elbow: 0.5258, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0229, l_hip_pitch: 0.4719, l_knee: 0.6779, l_ankle_pitch: 0.2998, l_ankle_roll: -0.0097, r_hip_yaw: -0.0099, r_hip_roll: 0.0163, r_hip_pitch: 0.3952, r_knee: 0.6555, r_ankle_pitch: 0.3541,
    r_ankle_roll: -0.0031}
- beat: 5.625
  pose: {head_pan: 0.0233, head_tilt: -0.0218, l_shoulder_pitch: 0.2815, l_shoulder_roll: 0.9859, l_elbow: 0.5499, r_shoulder_pitch: 0.0674, r_shoulder_roll: -1.0214, r_elbow: 0.5377, l_hip_yaw: -0.0104,
    l_hip_roll: 0.0234, l_hip_pitch: 0.4759, l_knee: 0.6771, l_ankle_pitch: 0.2971, l_ankle_roll: -0.0096, r_hip_yaw: -0.011, r_hip_roll: 0.0168, r_hip_pitch: 0.3987, r_knee: 0.6547, r_ankle_pitch: 0.3518,
    r_ankle_roll: -0.003}
- beat: 5.75
  pose: {head_pan: 0.0223, head_tilt: -0.0199, l_shoulder_pitch: 0.2897, l_shoulder_roll: 0.9136, l_elbow: 0.5699, r_shoulder_pitch: 0.0816, r_shoulder_roll: -0.9668, r_elbow: 0.5519, l_hip_yaw: -0.0109,
    l_hip_roll: 0.0229, l_hip_pitch: 0.4794, l_knee: 0.6757, l_ankle_pitch: 0.2943, l_ankle_roll: -0.0092, r_hip_yaw: -0.0116, r_hip_roll: 0.0163, r_hip_pitch: 0.4025, r_knee: 0.6543, r_ankle_pitch: 0.3497,
    r_ankle_roll: -0.0025}
- beat: 5.875
  pose: {head_pan: 0.0212, head_tilt: -0.0184, l_shoulder_pitch: 0.2896, l_shoulder_roll: 0.8387, l_elbow: 0.5943, r_shoulder_pitch: 0.0929, r_shoulder_roll: -0.9102, r_elbow: 0.5653, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0221, l_hip_pitch: 0.4828, l_knee: 0.6743, l_ankle_pitch: 0.2917, l_ankle_roll: -0.0086, r_hip_yaw: -0.012, r_hip_roll: 0.0155, r_hip_pitch: 0.4064, r_knee: 0.6539, r_ankle_pitch: 0.3478,
    r_ankle_roll: -0.0019}
- beat: 6
  pose: {head_pan: 0.0201, head_tilt: -0.0172, l_shoulder_pitch: 0.282, l_shoulder_roll: 0.763, l_elbow: 0.6216, r_shoulder_pitch: 0.1002, r_shoulder_roll: -0.8517, r_elbow: 0.5753, l_hip_yaw: -0.0115,
    l_hip_roll: 0.0215, l_hip_pitch: 0.486, l_knee: 0.673, l_ankle_pitch: 0.2894, l_ankle_roll: -0.0079, r_hip_yaw: -0.0122, r_hip_roll: 0.0149, r_hip_pitch: 0.4099, r_knee: 0.6535, r_ankle_pitch: 0.3459,
    r_ankle_roll: -0.0013}
- beat: 6.125
  pose: {head_pan: 0.0193, head_tilt: -0.0164, l_shoulder_pitch: 0.2703, l_shoulder_roll: 0.6888, l_elbow: 0.6462, r_shoulder_pitch: 0.104, r_shoulder_roll: -0.7936, r_elbow: 0.5812, l_hip_yaw: -0.0116,
    l_hip_roll: 0.021, l_hip_pitch: 0.4888, l_knee: 0.6721, l_ankle_pitch: 0.2876, l_ankle_roll: -0.0074, r_hip_yaw: -0.0123, r_hip_roll: 0.0144, r_hip_pitch: 0.4128, r_knee: 0.6528, r_ankle_pitch: 0.3443,
    r_ankle_roll: -0.0008}
- beat: 6.25
  pose: {head_pan: 0.0192, head_tilt: -0.0159, l_shoulder_pitch: 0.2555, l_shoulder_roll: 0.6194, l_elbow: 0.6639, r_shoulder_pitch: 0.1041, r_shoulder_roll: -0.7377, r_elbow: 0.5835, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0206, l_hip_pitch: 0.491, l_knee: 0.6713, l_ankle_pitch: 0.2864, l_ankle_roll: -0.0069, r_hip_yaw: -0.0121, r_hip_roll: 0.014, r_hip_pitch: 0.4152, r_knee: 0.6522, r_ankle_pitch: 0.3432,
    r_ankle_roll: -0.0003}
- beat: 6.375
  pose: {head_pan: 0.0197, head_tilt: -0.0158, l_shoulder_pitch: 0.2382, l_shoulder_roll: 0.5561, l_elbow: 0.6743, r_shoulder_pitch: 0.1009, r_shoulder_roll: -0.684, r_elbow: 0.5857, l_hip_yaw: -0.011,
    l_hip_roll: 0.02, l_hip_pitch: 0.4927, l_knee: 0.6706, l_ankle_pitch: 0.2856, l_ankle_roll: -0.0064, r_hip_yaw: -0.0117, r_hip_roll: 0.0134, r_hip_pitch: 0.4172, r_knee: 0.6518, r_ankle_pitch: 0.3424,
    r_ankle_roll: 0.0002}
- beat: 6.5
  pose: {head_pan: 0.0206, head_tilt: -0.0159, l_shoulder_pitch: 0.2186, l_shoulder_roll: 0.4987, l_elbow: 0.6781, r_shoulder_pitch: 0.0931, r_shoulder_roll: -0.6333, r_elbow: 0.5916, l_hip_yaw: -0.0105,
    l_hip_roll: 0.019, l_hip_pitch: 0.4939, l_knee: 0.6695, l_ankle_pitch: 0.285, l_ankle_roll: -0.0059, r_hip_yaw: -0.0112, r_hip_roll: 0.0124, r_hip_pitch: 0.4191, r_knee: 0.6516, r_ankle_pitch: 0.3419,
    r_ankle_roll: 0.0007}
- beat: 6.625
  pose: {head_pan: 0.0217, head_tilt: -0.0164, l_shoulder_pitch: 0.1977, l_shoulder_roll: 0.4456, l_elbow: 0.6776, r_shoulder_pitch: 0.0807, r_shoulder_roll: -0.5862, r_elbow: 0.6033, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0178, l_hip_pitch: 0.4953, l_knee: 0.6681, l_ankle_pitch: 0.2841, l_ankle_roll: -0.0053, r_hip_yaw: -0.011, r_hip_roll: 0.0112, r_hip_pitch: 0.4213, r_knee: 0.6516, r_ankle_pitch: 0.3417,
    r_ankle_roll: 0.0013}
- beat: 6.75
  pose: {head_pan: 0.0224, head_tilt: -0.0173, l_shoulder_pitch: 0.1761, l_shoulder_roll: 0.3972, l_elbow: 0.6759, r_shoulder_pitch: 0.0644, r_shoulder_roll: -0.5427, r_elbow: 0.6217, l_hip_yaw: -0.0106,
    l_hip_roll: 0.0168, l_hip_pitch: 0.4974, l_knee: 0.6666, l_ankle_pitch: 0.283, l_ankle_roll: -0.0049, r_hip_yaw: -0.0113, r_hip_roll: 0.0102, r_hip_pitch: 0.4239, r_knee: 0.6513, r_ankle_pitch: 0.3413,
    r_ankle_roll: 0.0017}
- beat: 6.875
  pose: {head_pan: 0.0226, head_tilt: -0.0189, l_shoulder_pitch: 0.1547, l_shoulder_roll: 0.3552, l_elbow: 0.676, r_shoulder_pitch: 0.0461, r_shoulder_roll: -0.5015, r_elbow: 0.6451, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0168, l_hip_pitch: 0.5005, l_knee: 0.6653, l_ankle_pitch: 0.2817, l_ankle_roll: -0.0049, r_hip_yaw: -0.012, r_hip_roll: 0.0103, r_hip_pitch: 0.4269, r_knee: 0.6504, r_ankle_pitch: 0.3404,
    r_ankle_roll: 0.0018}
- beat: 7
  pose: {head_pan: 0.0226, head_tilt: -0.0215, l_shoulder_pitch: 0.1343, l_shoulder_roll: 0.3198, l_elbow: 0.6775, r_shoulder_pitch: 0.0285, r_shoulder_roll: -0.4606, r_elbow: 0.6687, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0182, l_hip_pitch: 0.5044, l_knee: 0.6646, l_ankle_pitch: 0.2805, l_ankle_roll: -0.0054, r_hip_yaw: -0.013, r_hip_roll: 0.0116, r_hip_pitch: 0.4299, r_knee: 0.6486, r_ankle_pitch: 0.339,
    r_ankle_roll: 0.0012}
- beat: 7.125
  pose: {head_pan: 0.0227, head_tilt: -0.0246, l_shoulder_pitch: 0.1156, l_shoulder_roll: 0.2898, l_elbow: 0.6779, r_shoulder_pitch: 0.0131, r_shoulder_roll: -0.4206, r_elbow: 0.6874, l_hip_yaw: -0.0136,
    l_hip_roll: 0.0208, l_hip_pitch: 0.5087, l_knee: 0.6646, l_ankle_pitch: 0.2795, l_ankle_roll: -0.0064, r_hip_yaw: -0.0145, r_hip_roll: 0.0142, r_hip_pitch: 0.4324, r_knee: 0.6462, r_ankle_pitch: 0.3375,
    r_ankle_roll: 0.0002}
- beat: 7.25
  pose: {head_pan: 0.0233, head_tilt: -0.0273, l_shoulder_pitch: 0.0996, l_shoulder_roll: 0.264, l_elbow: 0.6756, r_shoulder_pitch: -0.0007, r_shoulder_roll: -0.3825, r_elbow: 0.7004, l_hip_yaw: -0.016,
    l_hip_roll: 0.0244, l_hip_pitch: 0.5131, l_knee: 0.6652, l_ankle_pitch: 0.2788, l_ankle_roll: -0.0078, r_hip_yaw: -0.0169, r_hip_roll: 0.0178, r_hip_pitch: 0.4341, r_knee: 0.6435, r_ankle_pitch: 0.3361,
    r_ankle_roll: -0.0012}
- beat: 7.375
  pose: {head_pan: 0.0243, head_tilt: -0.0292, l_shoulder_pitch: 0.0887, l_shoulder_roll: 0.245, l_elbow: 0.6701, r_shoulder_pitch: -0.0127, r_shoulder_roll: -0.3475, r_elbow: 0.7083, l_hip_yaw: -0.0196,
    l_hip_roll: 0.029, l_hip_pitch: 0.5178, l_knee: 0.6664, l_ankle_pitch: 0.278, l_ankle_roll: -0.0096, r_hip_yaw: -0.0204, r_hip_roll: 0.0223, r_hip_pitch: 0.4352, r_knee: 0.6405, r_ankle_pitch: 0.3347,
    r_ankle_roll: -0.0029}
- beat: 7.5
  pose: {head_pan: 0.0254, head_tilt: -0.0302, l_shoulder_pitch: 0.0832, l_shoulder_roll: 0.2334, l_elbow: 0.6624, r_shoulder_pitch: -0.023, r_shoulder_roll: -0.3165, r_elbow: 0.7132, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0344, l_hip_pitch: 0.5228, l_knee: 0.668, l_ankle_pitch: 0.2773, l_ankle_roll: -0.0118, r_hip_yaw: -0.0246, r_hip_roll: 0.0277, r_hip_pitch: 0.4359, r_knee: 0.6371, r_ankle_pitch: 0.3332,
    r_ankle_roll: -0.005}
- beat: 7.625
  pose: {head_pan: 0.0264, head_tilt: -0.0308, l_shoulder_pitch: 0.083, l_shoulder_roll: 0.2305, l_elbow: 0.6541, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.292, r_elbow: 0.7154, l_hip_yaw: -0.0274,
    l_hip_roll: 0.0408, l_hip_pitch: 0.5283, l_knee: 0.6702, l_ankle_pitch: 0.2766, l_ankle_roll: -0.0143, r_hip_yaw: -0.0283, r_hip_roll: 0.034, r_hip_pitch: 0.4367, r_knee: 0.6332, r_ankle_pitch: 0.3312,
    r_ankle_roll: -0.0074}
- beat: 7.75
  pose: {head_pan: 0.0271, head_tilt: -0.0313, l_shoulder_pitch: 0.0853, l_shoulder_roll: 0.233, l_elbow: 0.6476, r_shoulder_pitch: -0.0312, r_shoulder_roll: -0.2747, r_elbow: 0.7149, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0479, l_hip_pitch: 0.5343, l_knee: 0.673, l_ankle_pitch: 0.2762, l_ankle_roll: -0.0171, r_hip_yaw: -0.0308, r_hip_roll: 0.0409, r_hip_pitch: 0.4378, r_knee: 0.6287, r_ankle_pitch: 0.3284,
    r_ankle_roll: -0.01}
- beat: 7.875
  pose: {head_pan: 0.027, head_tilt: -0.0318, l_shoulder_pitch: 0.0896, l_shoulder_roll: 0.24, l_elbow: 0.6451, r_shoulder_pitch: -0.0253, r_shoulder_roll: -0.2667, r_elbow: 0.7112, l_hip_yaw: -0.0301,
    l_hip_roll: 0.0556, l_hip_pitch: 0.5411, l_knee: 0.6764, l_ankle_pitch: 0.2759, l_ankle_roll: -0.0199, r_hip_yaw: -0.0311, r_hip_roll: 0.0485, r_hip_pitch: 0.4397, r_knee: 0.6235, r_ankle_pitch: 0.3243,
    r_ankle_roll: -0.0127}
- beat: 8
  pose: {head_pan: 0.0264, head_tilt: -0.032, l_shoulder_pitch: 0.0971, l_shoulder_roll: 0.2492, l_elbow: 0.6446, r_shoulder_pitch: -0.0145, r_shoulder_roll: -0.2645, r_elbow: 0.7079, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0636, l_hip_pitch: 0.5489, l_knee: 0.6802, l_ankle_pitch: 0.2755, l_ankle_roll: -0.0228, r_hip_yaw: -0.0301, r_hip_roll: 0.0564, r_hip_pitch: 0.4425, r_knee: 0.6176, r_ankle_pitch: 0.3193,
    r_ankle_roll: -0.0155}
- beat: 8.125
  pose: {head_pan: 0.0252, head_tilt: -0.0317, l_shoulder_pitch: 0.1122, l_shoulder_roll: 0.261, l_elbow: 0.6429, r_shoulder_pitch: -0.0019, r_shoulder_roll: -0.2657, r_elbow: 0.7119, l_hip_yaw: -0.0272,
    l_hip_roll: 0.0719, l_hip_pitch: 0.558, l_knee: 0.6839, l_ankle_pitch: 0.2745, l_ankle_roll: -0.0258, r_hip_yaw: -0.0283, r_hip_roll: 0.0645, r_hip_pitch: 0.4467, r_knee: 0.6114, r_ankle_pitch: 0.3133,
    r_ankle_roll: -0.0183}
- beat: 8.25
  pose: {head_pan: 0.0237, head_tilt: -0.0309, l_shoulder_pitch: 0.1348, l_shoulder_roll: 0.2752, l_elbow: 0.6396, r_shoulder_pitch: 0.0092, r_shoulder_roll: -0.2677, r_elbow: 0.7268, l_hip_yaw: -0.0246,
    l_hip_roll: 0.0804, l_hip_pitch: 0.5684, l_knee: 0.6874, l_ankle_pitch: 0.2729, l_ankle_roll: -0.0289, r_hip_yaw: -0.0258, r_hip_roll: 0.0729, r_hip_pitch: 0.4523, r_knee: 0.6049, r_ankle_pitch: 0.3064,
    r_ankle_roll: -0.0213}
- beat: 8.375
  pose: {head_pan: 0.0215, head_tilt: -0.0297, l_shoulder_pitch: 0.1637, l_shoulder_roll: 0.2923, l_elbow: 0.638, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.2696, r_elbow: 0.7567, l_hip_yaw: -0.0204,
    l_hip_roll: 0.0895, l_hip_pitch: 0.5799, l_knee: 0.6914, l_ankle_pitch: 0.2712, l_ankle_roll: -0.0323, r_hip_yaw: -0.0216, r_hip_roll: 0.0818, r_hip_pitch: 0.4588, r_knee: 0.5977, r_ankle_pitch: 0.2985,
    r_ankle_roll: -0.0245}
- beat: 8.5
  pose: {head_pan: 0.0186, head_tilt: -0.0287, l_shoulder_pitch: 0.1946, l_shoulder_roll: 0.3108, l_elbow: 0.6408, r_shoulder_pitch: 0.0196, r_shoulder_roll: -0.2708, r_elbow: 0.7975, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0993, l_hip_pitch: 0.5915, l_knee: 0.6964, l_ankle_pitch: 0.2704, l_ankle_roll: -0.036, r_hip_yaw: -0.0156, r_hip_roll: 0.0914, r_hip_pitch: 0.4652, r_knee: 0.5898, r_ankle_pitch: 0.2899,
    r_ankle_roll: -0.028}
- beat: 8.625
  pose: {head_pan: 0.0154, head_tilt: -0.0287, l_shoulder_pitch: 0.2251, l_shoulder_roll: 0.3277, l_elbow: 0.649, r_shoulder_pitch: 0.0197, r_shoulder_roll: -0.2689, r_elbow: 0.8416, l_hip_yaw: -0.0065,
    l_hip_roll: 0.1097, l_hip_pitch: 0.602, l_knee: 0.703, l_ankle_pitch: 0.2711, l_ankle_roll: -0.04, r_hip_yaw: -0.0079, r_hip_roll: 0.1014, r_hip_pitch: 0.4702, r_knee: 0.5818, r_ankle_pitch: 0.2816,
    r_ankle_roll: -0.0316}
- beat: 8.75
  pose: {head_pan: 0.0124, head_tilt: -0.0293, l_shoulder_pitch: 0.2537, l_shoulder_roll: 0.3393, l_elbow: 0.6615, r_shoulder_pitch: 0.0159, r_shoulder_roll: -0.2627, r_elbow: 0.8815, l_hip_yaw: 0.0013,
    l_hip_roll: 0.1198, l_hip_pitch: 0.6105, l_knee: 0.7104, l_ankle_pitch: 0.2732, l_ankle_roll: -0.0438, r_hip_yaw: -0.0002, r_hip_roll: 0.1112, r_hip_pitch: 0.4731, r_knee: 0.5745, r_ankle_pitch: 0.2745,
    r_ankle_roll: -0.0351}
- beat: 8.875
  pose: {head_pan: 0.01, head_tilt: -0.0298, l_shoulder_pitch: 0.2788, l_shoulder_roll: 0.342, l_elbow: 0.6775, r_shoulder_pitch: 0.0062, r_shoulder_roll: -0.2531, r_elbow: 0.9163, l_hip_yaw: 0.0079, l_hip_roll: 0.1288,
    l_hip_pitch: 0.6165, l_knee: 0.7179, l_ankle_pitch: 0.2762, l_ankle_roll: -0.0472, r_hip_yaw: 0.0063, r_hip_roll: 0.12, r_hip_pitch: 0.4738, r_knee: 0.5684, r_ankle_pitch: 0.2692, r_ankle_roll: -0.0382}
- beat: 9
  pose: {head_pan: 0.008, head_tilt: -0.0294, l_shoulder_pitch: 0.2989, l_shoulder_roll: 0.3358, l_elbow: 0.6961, r_shoulder_pitch: -0.0076, r_shoulder_roll: -0.243, r_elbow: 0.9483, l_hip_yaw: 0.0135,
    l_hip_roll: 0.1364, l_hip_pitch: 0.6206, l_knee: 0.7248, l_ankle_pitch: 0.2796, l_ankle_roll: -0.0499, r_hip_yaw: 0.0119, r_hip_roll: 0.1273, r_hip_pitch: 0.4733, r_knee: 0.5635, r_ankle_pitch: 0.2653,
    r_ankle_roll: -0.0405}
- beat: 9.125
  pose: {head_pan: 0.0063, head_tilt: -0.0284, l_shoulder_pitch: 0.3127, l_shoulder_roll: 0.3237, l_elbow: 0.7154, r_shoulder_pitch: -0.0197, r_shoulder_roll: -0.2332, r_elbow: 0.975, l_hip_yaw: 0.0193,
    l_hip_roll: 0.1423, l_hip_pitch: 0.6237, l_knee: 0.7308, l_ankle_pitch: 0.2828, l_ankle_roll: -0.0518, r_hip_yaw: 0.0176, r_hip_roll: 0.1328, r_hip_pitch: 0.473, r_knee: 0.5595, r_ankle_pitch: 0.262,
    r_ankle_roll: -0.0422}
- beat: 9.25
  pose: {head_pan: 0.0051, head_tilt: -0.0272, l_shoulder_pitch: 0.3214, l_shoulder_roll: 0.3096, l_elbow: 0.7308, r_shoulder_pitch: -0.0249, r_shoulder_roll: -0.2231, r_elbow: 0.99, l_hip_yaw: 0.0259,
    l_hip_roll: 0.1464, l_hip_pitch: 0.6268, l_knee: 0.7356, l_ankle_pitch: 0.2854, l_ankle_roll: -0.0531, r_hip_yaw: 0.0242, r_hip_roll: 0.1367, r_hip_pitch: 0.4739, r_knee: 0.5561, r_ankle_pitch: 0.2586,
    r_ankle_roll: -0.0433}
- beat: 9.375
  pose: {head_pan: 0.0044, head_tilt: -0.0259, l_shoulder_pitch: 0.3279, l_shoulder_roll: 0.2964, l_elbow: 0.7374, r_shoulder_pitch: -0.023, r_shoulder_roll: -0.2124, r_elbow: 0.9907, l_hip_yaw: 0.0328,
    l_hip_roll: 0.1487, l_hip_pitch: 0.6305, l_knee: 0.7386, l_ankle_pitch: 0.2867, l_ankle_roll: -0.0539, r_hip_yaw: 0.031, r_hip_roll: 0.1389, r_hip_pitch: 0.4766, r_knee: 0.5531, r_ankle_pitch: 0.2549,
    r_ankle_roll: -0.0439}
- beat: 9.5
  pose: {head_pan: 0.0036, head_tilt: -0.0245, l_shoulder_pitch: 0.333, l_shoulder_roll: 0.2853, l_elbow: 0.7326, r_shoulder_pitch: -0.017, r_shoulder_roll: -0.2037, r_elbow: 0.9804, l_hip_yaw: 0.0392,
    l_hip_roll: 0.1489, l_hip_pitch: 0.6345, l_knee: 0.7394, l_ankle_pitch: 0.2865, l_ankle_roll: -0.0539, r_hip_yaw: 0.0374, r_hip_roll: 0.139, r_hip_pitch: 0.4811, r_knee: 0.5508, r_ankle_pitch: 0.2512,
    r_ankle_roll: -0.0438}
- beat: 9.625
  pose: {head_pan: 0.0022, head_tilt: -0.0233, l_shoulder_pitch: 0.3361, l_shoulder_roll: 0.2764, l_elbow: 0.7189, r_shoulder_pitch: -0.0115, r_shoulder_roll: -0.1999, r_elbow: 0.9682, l_hip_yaw: 0.0448,
    l_hip_roll: 0.147, l_hip_pitch: 0.638, l_knee: 0.7384, l_ankle_pitch: 0.2853, l_ankle_roll: -0.0531, r_hip_yaw: 0.0429, r_hip_roll: 0.1371, r_hip_pitch: 0.4863, r_knee: 0.5495, r_ankle_pitch: 0.248,
    r_ankle_roll: -0.043}
- beat: 9.75
  pose: {head_pan: -0.0002, head_tilt: -0.023, l_shoulder_pitch: 0.3358, l_shoulder_roll: 0.2699, l_elbow: 0.6977, r_shoulder_pitch: -0.0096, r_shoulder_roll: -0.2022, r_elbow: 0.9596, l_hip_yaw: 0.0489,
    l_hip_roll: 0.1429, l_hip_pitch: 0.6393, l_knee: 0.7357, l_ankle_pitch: 0.2838, l_ankle_roll: -0.0515, r_hip_yaw: 0.0471, r_hip_roll: 0.1331, r_hip_pitch: 0.4906, r_knee: 0.5497, r_ankle_pitch: 0.2463,
    r_ankle_roll: -0.0416}
- beat: 9.875
  pose: {head_pan: -0.0032, head_tilt: -0.0235, l_shoulder_pitch: 0.3325, l_shoulder_roll: 0.2654, l_elbow: 0.6729, r_shoulder_pitch: -0.0116, r_shoulder_roll: -0.2076, r_elbow: 0.9543, l_hip_yaw: 0.0514,
    l_hip_roll: 0.1373, l_hip_pitch: 0.6372, l_knee: 0.7321, l_ankle_pitch: 0.2828, l_ankle_roll: -0.0494, r_hip_yaw: 0.0496, r_hip_roll: 0.1277, r_hip_pitch: 0.4925, r_knee: 0.5517, r_ankle_pitch: 0.2468,
    r_ankle_roll: -0.0396}
- beat: 10
  pose: {head_pan: -0.0063, head_tilt: -0.0246, l_shoulder_pitch: 0.3259, l_shoulder_roll: 0.2623, l_elbow: 0.6486, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.214, r_elbow: 0.9523, l_hip_yaw: 0.0515,
    l_hip_roll: 0.1295, l_hip_pitch: 0.63, l_knee: 0.7275, l_ankle_pitch: 0.2827, l_ankle_roll: -0.0466, r_hip_yaw: 0.0497, r_hip_roll: 0.1202, r_hip_pitch: 0.4908, r_knee: 0.5563, r_ankle_pitch: 0.2504,
    r_ankle_roll: -0.0371}
- beat: 10.125
  pose: {head_pan: -0.0092, head_tilt: -0.0256, l_shoulder_pitch: 0.3167, l_shoulder_roll: 0.2589, l_elbow: 0.6279, r_shoulder_pitch: -0.0263, r_shoulder_roll: -0.2207, r_elbow: 0.9524, l_hip_yaw: 0.0498,
    l_hip_roll: 0.1196, l_hip_pitch: 0.619, l_knee: 0.7216, l_ankle_pitch: 0.2828, l_ankle_roll: -0.043, r_hip_yaw: 0.0482, r_hip_roll: 0.1106, r_hip_pitch: 0.4867, r_knee: 0.5633, r_ankle_pitch: 0.2566,
    r_ankle_roll: -0.0339}
- beat: 10.25
  pose: {head_pan: -0.0122, head_tilt: -0.0264, l_shoulder_pitch: 0.305, l_shoulder_roll: 0.2545, l_elbow: 0.6128, r_shoulder_pitch: -0.0316, r_shoulder_roll: -0.2274, r_elbow: 0.9535, l_hip_yaw: 0.0475,
    l_hip_roll: 0.1068, l_hip_pitch: 0.605, l_knee: 0.714, l_ankle_pitch: 0.2828, l_ankle_roll: -0.0385, r_hip_yaw: 0.046, r_hip_roll: 0.0983, r_hip_pitch: 0.4816, r_knee: 0.5725, r_ankle_pitch: 0.2645,
    r_ankle_roll: -0.0299}
- beat: 10.375
  pose: {head_pan: -0.0155, head_tilt: -0.0275, l_shoulder_pitch: 0.2916, l_shoulder_roll: 0.2509, l_elbow: 0.6036, r_shoulder_pitch: -0.0309, r_shoulder_roll: -0.2326, r_elbow: 0.9543, l_hip_yaw: 0.0458,
    l_hip_roll: 0.0926, l_hip_pitch: 0.5902, l_knee: 0.7055, l_ankle_pitch: 0.2824, l_ankle_roll: -0.0335, r_hip_yaw: 0.0444, r_hip_roll: 0.0845, r_hip_pitch: 0.477, r_knee: 0.5827, r_ankle_pitch: 0.2727,
    r_ankle_roll: -0.0254}
- beat: 10.5
  pose: {head_pan: -0.0188, head_tilt: -0.0297, l_shoulder_pitch: 0.2788, l_shoulder_roll: 0.2496, l_elbow: 0.602, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.234, r_elbow: 0.9532, l_hip_yaw: 0.044,
    l_hip_roll: 0.078, l_hip_pitch: 0.5761, l_knee: 0.6965, l_ankle_pitch: 0.2812, l_ankle_roll: -0.0286, r_hip_yaw: 0.0428, r_hip_roll: 0.0704, r_hip_pitch: 0.4734, r_knee: 0.5934, r_ankle_pitch: 0.2807,
    r_ankle_roll: -0.0208}
- beat: 10.625
  pose: {head_pan: -0.0212, head_tilt: -0.0327, l_shoulder_pitch: 0.268, l_shoulder_roll: 0.2477, l_elbow: 0.6091, r_shoulder_pitch: -0.0115, r_shoulder_roll: -0.2337, r_elbow: 0.9518, l_hip_yaw: 0.0401,
    l_hip_roll: 0.0629, l_hip_pitch: 0.563, l_knee: 0.6866, l_ankle_pitch: 0.2787, l_ankle_roll: -0.0235, r_hip_yaw: 0.0389, r_hip_roll: 0.0556, r_hip_pitch: 0.4708, r_knee: 0.6049, r_ankle_pitch: 0.2891,
    r_ankle_roll: -0.0161}
- beat: 10.75
  pose: {head_pan: -0.0213, head_tilt: -0.0352, l_shoulder_pitch: 0.2592, l_shoulder_roll: 0.2423, l_elbow: 0.6294, r_shoulder_pitch: 0.0008, r_shoulder_roll: -0.236, r_elbow: 0.952, l_hip_yaw: 0.0322,
    l_hip_roll: 0.0462, l_hip_pitch: 0.5517, l_knee: 0.6744, l_ankle_pitch: 0.2736, l_ankle_roll: -0.0178, r_hip_yaw: 0.0312, r_hip_roll: 0.0391, r_hip_pitch: 0.4705, r_knee: 0.6179, r_ankle_pitch: 0.2981,
    r_ankle_roll: -0.0107}
- beat: 10.875
  pose: {head_pan: -0.0197, head_tilt: -0.036, l_shoulder_pitch: 0.2526, l_shoulder_roll: 0.2343, l_elbow: 0.6604, r_shoulder_pitch: 0.0186, r_shoulder_roll: -0.243, r_elbow: 0.9495, l_hip_yaw: 0.0218,
    l_hip_roll: 0.0282, l_hip_pitch: 0.5433, l_knee: 0.6604, l_ankle_pitch: 0.2658, l_ankle_roll: -0.0115, r_hip_yaw: 0.0208, r_hip_roll: 0.0215, r_hip_pitch: 0.4736, r_knee: 0.6317, r_ankle_pitch: 0.3067,
    r_ankle_roll: -0.0047}
- beat: 11
  pose: {head_pan: -0.0173, head_tilt: -0.0356, l_shoulder_pitch: 0.2492, l_shoulder_roll: 0.2241, l_elbow: 0.695, r_shoulder_pitch: 0.0482, r_shoulder_roll: -0.2534, r_elbow: 0.9356, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0105, l_hip_pitch: 0.539, l_knee: 0.6457, l_ankle_pitch: 0.2559, l_ankle_roll: -0.0053, r_hip_yaw: 0.0094, r_hip_roll: 0.004, r_hip_pitch: 0.4805, r_knee: 0.645, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0013}
- beat: 11.125
  pose: {head_pan: -0.0153, head_tilt: -0.0354, l_shoulder_pitch: 0.25, l_shoulder_roll: 0.2118, l_elbow: 0.7219, r_shoulder_pitch: 0.0884, r_shoulder_roll: -0.2636, r_elbow: 0.9076, l_hip_yaw: -0.001,
    l_hip_roll: -0.0055, l_hip_pitch: 0.5384, l_knee: 0.6314, l_ankle_pitch: 0.2449, l_ankle_roll: 0.0004, r_hip_yaw: -0.002, r_hip_roll: -0.0121, r_hip_pitch: 0.4901, r_knee: 0.6571, r_ankle_pitch: 0.3189,
    r_ankle_roll: 0.007}
- beat: 11.25
  pose: {head_pan: -0.0142, head_tilt: -0.0367, l_shoulder_pitch: 0.2543, l_shoulder_roll: 0.1991, l_elbow: 0.7323, r_shoulder_pitch: 0.1335, r_shoulder_roll: -0.2708, r_elbow: 0.867, l_hip_yaw: -0.0112,
    l_hip_roll: -0.0188, l_hip_pitch: 0.5398, l_knee: 0.6191, l_ankle_pitch: 0.2346, l_ankle_roll: 0.0051, r_hip_yaw: -0.0123, r_hip_roll: -0.0254, r_hip_pitch: 0.5001, r_knee: 0.6675, r_ankle_pitch: 0.3226,
    r_ankle_roll: 0.0118}
- beat: 11.375
  pose: {head_pan: -0.0138, head_tilt: -0.0391, l_shoulder_pitch: 0.2588, l_shoulder_roll: 0.1894, l_elbow: 0.7246, r_shoulder_pitch: 0.1778, r_shoulder_roll: -0.2738, r_elbow: 0.8183, l_hip_yaw: -0.0188,
    l_hip_roll: -0.029, l_hip_pitch: 0.5415, l_knee: 0.6096, l_ankle_pitch: 0.2265, l_ankle_roll: 0.0087, r_hip_yaw: -0.0199, r_hip_roll: -0.0357, r_hip_pitch: 0.5087, r_knee: 0.6755, r_ankle_pitch: 0.3252,
    r_ankle_roll: 0.0155}
- beat: 11.5
  pose: {head_pan: -0.0136, head_tilt: -0.0415, l_shoulder_pitch: 0.2613, l_shoulder_roll: 0.1854, l_elbow: 0.7041, r_shoulder_pitch: 0.2158, r_shoulder_roll: -0.2748, r_elbow: 0.7706, l_hip_yaw: -0.0236,
    l_hip_roll: -0.0368, l_hip_pitch: 0.5429, l_knee: 0.6024, l_ankle_pitch: 0.2205, l_ankle_roll: 0.0113, r_hip_yaw: -0.0247, r_hip_roll: -0.0436, r_hip_pitch: 0.5158, r_knee: 0.6818, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.0182}
- beat: 11.625
  pose: {head_pan: -0.0137, head_tilt: -0.0429, l_shoulder_pitch: 0.2637, l_shoulder_roll: 0.1877, l_elbow: 0.6741, r_shoulder_pitch: 0.2423, r_shoulder_roll: -0.2773, r_elbow: 0.734, l_hip_yaw: -0.0265,
    l_hip_roll: -0.0428, l_hip_pitch: 0.5443, l_knee: 0.5969, l_ankle_pitch: 0.2159, l_ankle_roll: 0.0132, r_hip_yaw: -0.0277, r_hip_roll: -0.0497, r_hip_pitch: 0.5219, r_knee: 0.6865, r_ankle_pitch: 0.3281,
    r_ankle_roll: 0.0202}
- beat: 11.75
  pose: {head_pan: -0.0146, head_tilt: -0.044, l_shoulder_pitch: 0.2674, l_shoulder_roll: 0.1943, l_elbow: 0.6385, r_shoulder_pitch: 0.2578, r_shoulder_roll: -0.2835, r_elbow: 0.7111, l_hip_yaw: -0.0281,
    l_hip_roll: -0.0471, l_hip_pitch: 0.5459, l_knee: 0.5927, l_ankle_pitch: 0.2126, l_ankle_roll: 0.0146, r_hip_yaw: -0.0293, r_hip_roll: -0.0541, r_hip_pitch: 0.5269, r_knee: 0.6897, r_ankle_pitch: 0.3286,
    r_ankle_roll: 0.0217}
- beat: 11.875
  pose: {head_pan: -0.0169, head_tilt: -0.0463, l_shoulder_pitch: 0.2698, l_shoulder_roll: 0.2043, l_elbow: 0.6033, r_shoulder_pitch: 0.2654, r_shoulder_roll: -0.2928, r_elbow: 0.6999, l_hip_yaw: -0.0268,
    l_hip_roll: -0.0489, l_hip_pitch: 0.5467, l_knee: 0.5913, l_ankle_pitch: 0.2117, l_ankle_roll: 0.0151, r_hip_yaw: -0.028, r_hip_roll: -0.0559, r_hip_pitch: 0.5294, r_knee: 0.6905, r_ankle_pitch: 0.3282,
    r_ankle_roll: 0.0222}
- beat: 12
  pose: {head_pan: -0.021, head_tilt: -0.0515, l_shoulder_pitch: 0.2678, l_shoulder_roll: 0.2167, l_elbow: 0.5764, r_shoulder_pitch: 0.2715, r_shoulder_roll: -0.3021, r_elbow: 0.6949, l_hip_yaw: -0.0217,
    l_hip_roll: -0.0482, l_hip_pitch: 0.5453, l_knee: 0.5933, l_ankle_pitch: 0.2141, l_ankle_roll: 0.0148, r_hip_yaw: -0.0229, r_hip_roll: -0.0551, r_hip_pitch: 0.5279, r_knee: 0.689, r_ankle_pitch: 0.3272,
    r_ankle_roll: 0.0219}
- beat: 12.125
  pose: {head_pan: -0.0266, head_tilt: -0.0606, l_shoulder_pitch: 0.2597, l_shoulder_roll: 0.23, l_elbow: 0.5657, r_shoulder_pitch: 0.279, r_shoulder_roll: -0.3088, r_elbow: 0.6988, l_hip_yaw: -0.0124,
    l_hip_roll: -0.0445, l_hip_pitch: 0.5408, l_knee: 0.5993, l_ankle_pitch: 0.2205, l_ankle_roll: 0.0136, r_hip_yaw: -0.0135, r_hip_roll: -0.0513, r_hip_pitch: 0.5214, r_knee: 0.6851, r_ankle_pitch: 0.3257,
    r_ankle_roll: 0.0205}
- beat: 12.25
  pose: {head_pan: -0.0323, head_tilt: -0.0723, l_shoulder_pitch: 0.2492, l_shoulder_roll: 0.2418, l_elbow: 0.5675, r_shoulder_pitch: 0.289, r_shoulder_roll: -0.3113, r_elbow: 0.7142, l_hip_yaw: -0.0007,
    l_hip_roll: -0.0382, l_hip_pitch: 0.5359, l_knee: 0.6078, l_ankle_pitch: 0.2287, l_ankle_roll: 0.0115, r_hip_yaw: -0.0018, r_hip_roll: -0.045, r_hip_pitch: 0.5128, r_knee: 0.6793, r_ankle_pitch: 0.3233,
    r_ankle_roll: 0.0183}
- beat: 12.375
  pose: {head_pan: -0.0362, head_tilt: -0.0838, l_shoulder_pitch: 0.2417, l_shoulder_roll: 0.2519, l_elbow: 0.5779, r_shoulder_pitch: 0.3036, r_shoulder_roll: -0.3046, r_elbow: 0.7453, l_hip_yaw: 0.012,
    l_hip_roll: -0.0276, l_hip_pitch: 0.5355, l_knee: 0.6181, l_ankle_pitch: 0.2364, l_ankle_roll: 0.0077, r_hip_yaw: 0.011, r_hip_roll: -0.0343, r_hip_pitch: 0.5062, r_knee: 0.6699, r_ankle_pitch: 0.3174,
    r_ankle_roll: 0.0145}
- beat: 12.5
  pose: {head_pan: -0.0377, head_tilt: -0.0922, l_shoulder_pitch: 0.2405, l_shoulder_roll: 0.2616, l_elbow: 0.5919, r_shoulder_pitch: 0.3204, r_shoulder_roll: -0.29, r_elbow: 0.7902, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0133, l_hip_pitch: 0.5415, l_knee: 0.6286, l_ankle_pitch: 0.2418, l_ankle_roll: 0.0027, r_hip_yaw: 0.0222, r_hip_roll: -0.02, r_hip_pitch: 0.5037, r_knee: 0.6574, r_ankle_pitch: 0.3084,
    r_ankle_roll: 0.0094}
- beat: 12.625
  pose: {head_pan: -0.0365, head_tilt: -0.095, l_shoulder_pitch: 0.2497, l_shoulder_roll: 0.2696, l_elbow: 0.6103, r_shoulder_pitch: 0.34, r_shoulder_roll: -0.2716, r_elbow: 0.8515, l_hip_yaw: 0.0303, l_hip_roll: 0.0032,
    l_hip_pitch: 0.5548, l_knee: 0.6379, l_ankle_pitch: 0.2432, l_ankle_roll: -0.0033, r_hip_yaw: 0.0292, r_hip_roll: -0.0035, r_hip_pitch: 0.5065, r_knee: 0.6432, r_ankle_pitch: 0.2967, r_ankle_roll: 0.0035}
- beat: 12.75
  pose: {head_pan: -0.0345, head_tilt: -0.0945, l_shoulder_pitch: 0.2716, l_shoulder_roll: 0.2755, l_elbow: 0.6266, r_shoulder_pitch: 0.3676, r_shoulder_roll: -0.2513, r_elbow: 0.9149, l_hip_yaw: 0.033,
    l_hip_roll: 0.021, l_hip_pitch: 0.5731, l_knee: 0.6461, l_ankle_pitch: 0.2414, l_ankle_roll: -0.0097, r_hip_yaw: 0.0318, r_hip_roll: 0.0142, r_hip_pitch: 0.513, r_knee: 0.6284, r_ankle_pitch: 0.2838,
    r_ankle_roll: -0.0028}
- beat: 12.875
  pose: {head_pan: -0.033, head_tilt: -0.0936, l_shoulder_pitch: 0.3103, l_shoulder_roll: 0.2765, l_elbow: 0.6291, r_shoulder_pitch: 0.406, r_shoulder_roll: -0.2255, r_elbow: 0.9623, l_hip_yaw: 0.0298,
    l_hip_roll: 0.041, l_hip_pitch: 0.595, l_knee: 0.6537, l_ankle_pitch: 0.237, l_ankle_roll: -0.0169, r_hip_yaw: 0.0286, r_hip_roll: 0.0341, r_hip_pitch: 0.5209, r_knee: 0.6136, r_ankle_pitch: 0.2708,
    r_ankle_roll: -0.0099}
- beat: 13
  pose: {head_pan: -0.0326, head_tilt: -0.0931, l_shoulder_pitch: 0.3577, l_shoulder_roll: 0.2707, l_elbow: 0.6209, r_shoulder_pitch: 0.4477, r_shoulder_roll: -0.1952, r_elbow: 0.992, l_hip_yaw: 0.0206,
    l_hip_roll: 0.063, l_hip_pitch: 0.6181, l_knee: 0.661, l_ankle_pitch: 0.2309, l_ankle_roll: -0.0249, r_hip_yaw: 0.0192, r_hip_roll: 0.0558, r_hip_pitch: 0.5283, r_knee: 0.5995, r_ankle_pitch: 0.2593,
    r_ankle_roll: -0.0176}
- beat: 13.125
  pose: {head_pan: -0.0327, head_tilt: -0.0914, l_shoulder_pitch: 0.4023, l_shoulder_roll: 0.2595, l_elbow: 0.616, r_shoulder_pitch: 0.4874, r_shoulder_roll: -0.1656, r_elbow: 1.0136, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0866, l_hip_pitch: 0.641, l_knee: 0.6677, l_ankle_pitch: 0.2241, l_ankle_roll: -0.0335, r_hip_yaw: 0.0042, r_hip_roll: 0.079, r_hip_pitch: 0.5341, r_knee: 0.5868, r_ankle_pitch: 0.2501,
    r_ankle_roll: -0.0257}
- beat: 13.25
  pose: {head_pan: -0.0333, head_tilt: -0.088, l_shoulder_pitch: 0.4374, l_shoulder_roll: 0.2482, l_elbow: 0.6207, r_shoulder_pitch: 0.5242, r_shoulder_roll: -0.1406, r_elbow: 1.038, l_hip_yaw: -0.0123,
    l_hip_roll: 0.1118, l_hip_pitch: 0.6628, l_knee: 0.6744, l_ankle_pitch: 0.2175, l_ankle_roll: -0.0427, r_hip_yaw: -0.0141, r_hip_roll: 0.1034, r_hip_pitch: 0.538, r_knee: 0.5752, r_ankle_pitch: 0.2429,
    r_ankle_roll: -0.0341}
- beat: 13.375
  pose: {head_pan: -0.0348, head_tilt: -0.0845, l_shoulder_pitch: 0.4624, l_shoulder_roll: 0.2402, l_elbow: 0.6265, r_shoulder_pitch: 0.5574, r_shoulder_roll: -0.1217, r_elbow: 1.069, l_hip_yaw: -0.0321,
    l_hip_roll: 0.138, l_hip_pitch: 0.6817, l_knee: 0.6819, l_ankle_pitch: 0.2124, l_ankle_roll: -0.0524, r_hip_yaw: -0.0342, r_hip_roll: 0.1286, r_hip_pitch: 0.5386, r_knee: 0.5649, r_ankle_pitch: 0.2383,
    r_ankle_roll: -0.0428}
- beat: 13.5
  pose: {head_pan: -0.0383, head_tilt: -0.0826, l_shoulder_pitch: 0.4796, l_shoulder_roll: 0.237, l_elbow: 0.6223, r_shoulder_pitch: 0.5877, r_shoulder_roll: -0.1083, r_elbow: 1.1039, l_hip_yaw: -0.0534,
    l_hip_roll: 0.164, l_hip_pitch: 0.6952, l_knee: 0.6905, l_ankle_pitch: 0.21, l_ankle_roll: -0.0623, r_hip_yaw: -0.0558, r_hip_roll: 0.1531, r_hip_pitch: 0.5339, r_knee: 0.5569, r_ankle_pitch: 0.2372,
    r_ankle_roll: -0.0511}
- beat: 13.625
  pose: {head_pan: -0.0434, head_tilt: -0.0825, l_shoulder_pitch: 0.4907, l_shoulder_roll: 0.2404, l_elbow: 0.6033, r_shoulder_pitch: 0.6167, r_shoulder_roll: -0.0982, r_elbow: 1.1379, l_hip_yaw: -0.0759,
    l_hip_roll: 0.1875, l_hip_pitch: 0.7008, l_knee: 0.6999, l_ankle_pitch: 0.2108, l_ankle_roll: -0.0714, r_hip_yaw: -0.0787, r_hip_roll: 0.175, r_hip_pitch: 0.5228, r_knee: 0.5521, r_ankle_pitch: 0.2405,
    r_ankle_roll: -0.0586}
- beat: 13.75
  pose: {head_pan: -0.0487, head_tilt: -0.083, l_shoulder_pitch: 0.4957, l_shoulder_roll: 0.2517, l_elbow: 0.574, r_shoulder_pitch: 0.6447, r_shoulder_roll: -0.0893, r_elbow: 1.1683, l_hip_yaw: -0.0987,
    l_hip_roll: 0.2059, l_hip_pitch: 0.6981, l_knee: 0.709, l_ankle_pitch: 0.2145, l_ankle_roll: -0.079, r_hip_yaw: -0.1017, r_hip_roll: 0.1916, r_hip_pitch: 0.5062, r_knee: 0.5512, r_ankle_pitch: 0.248,
    r_ankle_roll: -0.0645}
- beat: 13.875
  pose: {head_pan: -0.0523, head_tilt: -0.0824, l_shoulder_pitch: 0.4939, l_shoulder_roll: 0.2696, l_elbow: 0.5478, r_shoulder_pitch: 0.6702, r_shoulder_roll: -0.0802, r_elbow: 1.1958, l_hip_yaw: -0.1197,
    l_hip_roll: 0.2174, l_hip_pitch: 0.6895, l_knee: 0.7159, l_ankle_pitch: 0.2194, l_ankle_roll: -0.0843, r_hip_yaw: -0.1229, r_hip_roll: 0.2018, r_hip_pitch: 0.4878, r_knee: 0.5534, r_ankle_pitch: 0.2579,
    r_ankle_roll: -0.0683}
- beat: 14
  pose: {head_pan: -0.0537, head_tilt: -0.0809, l_shoulder_pitch: 0.4824, l_shoulder_roll: 0.293, l_elbow: 0.5359, r_shoulder_pitch: 0.6933, r_shoulder_roll: -0.0705, r_elbow: 1.2209, l_hip_yaw: -0.1358,
    l_hip_roll: 0.221, l_hip_pitch: 0.6774, l_knee: 0.7197, l_ankle_pitch: 0.2242, l_ankle_roll: -0.0867, r_hip_yaw: -0.1389, r_hip_roll: 0.2044, r_hip_pitch: 0.4712, r_knee: 0.5579, r_ankle_pitch: 0.268,
    r_ankle_roll: -0.0699}
- beat: 14.125
  pose: {head_pan: -0.0544, head_tilt: -0.08, l_shoulder_pitch: 0.4629, l_shoulder_roll: 0.3199, l_elbow: 0.5339, r_shoulder_pitch: 0.7177, r_shoulder_roll: -0.0594, r_elbow: 1.2452, l_hip_yaw: -0.1448,
    l_hip_roll: 0.2183, l_hip_pitch: 0.6642, l_knee: 0.7211, l_ankle_pitch: 0.2289, l_ankle_roll: -0.0867, r_hip_yaw: -0.1478, r_hip_roll: 0.2015, r_hip_pitch: 0.4578, r_knee: 0.5634, r_ankle_pitch: 0.2769,
    r_ankle_roll: -0.0697}
- beat: 14.25
  pose: {head_pan: -0.0557, head_tilt: -0.0814, l_shoulder_pitch: 0.4402, l_shoulder_roll: 0.3484, l_elbow: 0.5311, r_shoulder_pitch: 0.7462, r_shoulder_roll: -0.0473, r_elbow: 1.2711, l_hip_yaw: -0.1462,
    l_hip_roll: 0.2103, l_hip_pitch: 0.6502, l_knee: 0.721, l_ankle_pitch: 0.2337, l_ankle_roll: -0.0847, r_hip_yaw: -0.149, r_hip_roll: 0.194, r_hip_pitch: 0.4477, r_knee: 0.5694, r_ankle_pitch: 0.2841,
    r_ankle_roll: -0.0682}
- beat: 14.375
  pose: {head_pan: -0.058, head_tilt: -0.0846, l_shoulder_pitch: 0.4219, l_shoulder_roll: 0.3753, l_elbow: 0.5223, r_shoulder_pitch: 0.7771, r_shoulder_roll: -0.0379, r_elbow: 1.3013, l_hip_yaw: -0.1439,
    l_hip_roll: 0.1989, l_hip_pitch: 0.6355, l_knee: 0.7192, l_ankle_pitch: 0.2381, l_ankle_roll: -0.0813, r_hip_yaw: -0.1464, r_hip_roll: 0.1833, r_hip_pitch: 0.4395, r_knee: 0.5762, r_ankle_pitch: 0.2907,
    r_ankle_roll: -0.0656}
- beat: 14.5
  pose: {head_pan: -0.0602, head_tilt: -0.0885, l_shoulder_pitch: 0.4152, l_shoulder_roll: 0.3983, l_elbow: 0.5122, r_shoulder_pitch: 0.8094, r_shoulder_roll: -0.0388, r_elbow: 1.3425, l_hip_yaw: -0.1413,
    l_hip_roll: 0.1833, l_hip_pitch: 0.6206, l_knee: 0.7139, l_ankle_pitch: 0.2402, l_ankle_roll: -0.0762, r_hip_yaw: -0.1435, r_hip_roll: 0.1686, r_hip_pitch: 0.4341, r_knee: 0.585, r_ankle_pitch: 0.2974,
    r_ankle_roll: -0.0614}
- beat: 14.625
  pose: {head_pan: -0.0611, head_tilt: -0.0919, l_shoulder_pitch: 0.4194, l_shoulder_roll: 0.4182, l_elbow: 0.509, r_shoulder_pitch: 0.8443, r_shoulder_roll: -0.0511, r_elbow: 1.3967, l_hip_yaw: -0.1396,
    l_hip_roll: 0.164, l_hip_pitch: 0.6065, l_knee: 0.7046, l_ankle_pitch: 0.239, l_ankle_roll: -0.0697, r_hip_yaw: -0.1416, r_hip_roll: 0.1504, r_hip_pitch: 0.4323, r_knee: 0.5959, r_ankle_pitch: 0.3042,
    r_ankle_roll: -0.0559}
- beat: 14.75
  pose: {head_pan: -0.0604, head_tilt: -0.0952, l_shoulder_pitch: 0.4317, l_shoulder_roll: 0.4373, l_elbow: 0.5197, r_shoulder_pitch: 0.8832, r_shoulder_roll: -0.0724, r_elbow: 1.4635, l_hip_yaw: -0.1372,
    l_hip_roll: 0.141, l_hip_pitch: 0.5933, l_knee: 0.6915, l_ankle_pitch: 0.2351, l_ankle_roll: -0.0617, r_hip_yaw: -0.1389, r_hip_roll: 0.1284, r_hip_pitch: 0.4346, r_knee: 0.6089, r_ankle_pitch: 0.3109,
    r_ankle_roll: -0.049}
- beat: 14.875
  pose: {head_pan: -0.059, head_tilt: -0.101, l_shoulder_pitch: 0.4451, l_shoulder_roll: 0.4586, l_elbow: 0.5396, r_shoulder_pitch: 0.9215, r_shoulder_roll: -0.0942, r_elbow: 1.534, l_hip_yaw: -0.1321,
    l_hip_roll: 0.1162, l_hip_pitch: 0.579, l_knee: 0.6783, l_ankle_pitch: 0.2318, l_ankle_roll: -0.053, r_hip_yaw: -0.1336, r_hip_roll: 0.1047, r_hip_pitch: 0.4374, r_knee: 0.6229, r_ankle_pitch: 0.3179,
    r_ankle_roll: -0.0415}
- beat: 15
  pose: {head_pan: -0.0574, head_tilt: -0.1109, l_shoulder_pitch: 0.4578, l_shoulder_roll: 0.4841, l_elbow: 0.5638, r_shoulder_pitch: 0.9532, r_shoulder_roll: -0.1126, r_elbow: 1.6036, l_hip_yaw: -0.1233,
    l_hip_roll: 0.0917, l_hip_pitch: 0.5617, l_knee: 0.6679, l_ankle_pitch: 0.2319, l_ankle_roll: -0.0445, r_hip_yaw: -0.1247, r_hip_roll: 0.0813, r_hip_pitch: 0.437, r_knee: 0.6371, r_ankle_pitch: 0.3257,
    r_ankle_roll: -0.0341}
- beat: 15.125
  pose: {head_pan: -0.0556, head_tilt: -0.1226, l_shoulder_pitch: 0.4728, l_shoulder_roll: 0.5133, l_elbow: 0.5886, r_shoulder_pitch: 0.9781, r_shoulder_roll: -0.1287, r_elbow: 1.6723, l_hip_yaw: -0.1129,
    l_hip_roll: 0.0693, l_hip_pitch: 0.5425, l_knee: 0.6608, l_ankle_pitch: 0.235, l_ankle_roll: -0.0368, r_hip_yaw: -0.114, r_hip_roll: 0.0598, r_hip_pitch: 0.4331, r_knee: 0.6506, r_ankle_pitch: 0.3341,
    r_ankle_roll: -0.0273}
- beat: 15.25
  pose: {head_pan: -0.0535, head_tilt: -0.1331, l_shoulder_pitch: 0.4949, l_shoulder_roll: 0.5454, l_elbow: 0.6146, r_shoulder_pitch: 0.9992, r_shoulder_roll: -0.1458, r_elbow: 1.7391, l_hip_yaw: -0.1025,
    l_hip_roll: 0.0506, l_hip_pitch: 0.5239, l_knee: 0.6565, l_ankle_pitch: 0.2397, l_ankle_roll: -0.0304, r_hip_yaw: -0.1035, r_hip_roll: 0.0419, r_hip_pitch: 0.4272, r_knee: 0.6623, r_ankle_pitch: 0.3422,
    r_ankle_roll: -0.0216}
- beat: 15.375
  pose: {head_pan: -0.051, head_tilt: -0.1412, l_shoulder_pitch: 0.5241, l_shoulder_roll: 0.5786, l_elbow: 0.6442, r_shoulder_pitch: 1.0208, r_shoulder_roll: -0.1646, r_elbow: 1.7996, l_hip_yaw: -0.0935,
    l_hip_roll: 0.0356, l_hip_pitch: 0.5076, l_knee: 0.6537, l_ankle_pitch: 0.2443, l_ankle_roll: -0.0253, r_hip_yaw: -0.0943, r_hip_roll: 0.0274, r_hip_pitch: 0.4212, r_knee: 0.6723, r_ankle_pitch: 0.3493,
    r_ankle_roll: -0.0171}
- beat: 15.5
  pose: {head_pan: -0.0486, head_tilt: -0.1466, l_shoulder_pitch: 0.5582, l_shoulder_roll: 0.6112, l_elbow: 0.6785, r_shoulder_pitch: 1.0471, r_shoulder_roll: -0.1841, r_elbow: 1.8491, l_hip_yaw: -0.0861,
    l_hip_roll: 0.0234, l_hip_pitch: 0.4938, l_knee: 0.6515, l_ankle_pitch: 0.2482, l_ankle_roll: -0.0213, r_hip_yaw: -0.0869, r_hip_roll: 0.0155, r_hip_pitch: 0.4158, r_knee: 0.6808, r_ankle_pitch: 0.3555,
    r_ankle_roll: -0.0133}
- beat: 15.625
  pose: {head_pan: -0.0467, head_tilt: -0.1491, l_shoulder_pitch: 0.595, l_shoulder_roll: 0.642, l_elbow: 0.7134, r_shoulder_pitch: 1.079, r_shoulder_roll: -0.2028, r_elbow: 1.8876, l_hip_yaw: -0.0805,
    l_hip_roll: 0.013, l_hip_pitch: 0.4819, l_knee: 0.6495, l_ankle_pitch: 0.2514, l_ankle_roll: -0.0178, r_hip_yaw: -0.0812, r_hip_roll: 0.0053, r_hip_pitch: 0.411, r_knee: 0.6883, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.01}
- beat: 15.75
  pose: {head_pan: -0.0453, head_tilt: -0.1498, l_shoulder_pitch: 0.6332, l_shoulder_roll: 0.6699, l_elbow: 0.7434, r_shoulder_pitch: 1.1137, r_shoulder_roll: -0.2191, r_elbow: 1.9158, l_hip_yaw: -0.0762,
    l_hip_roll: 0.0041, l_hip_pitch: 0.4713, l_knee: 0.648, l_ankle_pitch: 0.2544, l_ankle_roll: -0.0148, r_hip_yaw: -0.0768, r_hip_roll: -0.0035, r_hip_pitch: 0.4062, r_knee: 0.6951, r_ankle_pitch: 0.3664,
    r_ankle_roll: -0.0072}
- beat: 15.875
  pose: {head_pan: -0.0443, head_tilt: -0.1502, l_shoulder_pitch: 0.6713, l_shoulder_roll: 0.6947, l_elbow: 0.7654, r_shoulder_pitch: 1.1506, r_shoulder_roll: -0.2314, r_elbow: 1.9373, l_hip_yaw: -0.0728,
    l_hip_roll: -0.0032, l_hip_pitch: 0.4615, l_knee: 0.6472, l_ankle_pitch: 0.2574, l_ankle_roll: -0.0124, r_hip_yaw: -0.0734, r_hip_roll: -0.0107, r_hip_pitch: 0.4012, r_knee: 0.7008, r_ankle_pitch: 0.3714,
    r_ankle_roll: -0.0049}
- beat: 16
  pose: {head_pan: -0.0434, head_tilt: -0.1511, l_shoulder_pitch: 0.7043, l_shoulder_roll: 0.7153, l_elbow: 0.7795, r_shoulder_pitch: 1.1904, r_shoulder_roll: -0.2394, r_elbow: 1.9592, l_hip_yaw: -0.0699,
    l_hip_roll: -0.0085, l_hip_pitch: 0.4535, l_knee: 0.647, l_ankle_pitch: 0.2603, l_ankle_roll: -0.0107, r_hip_yaw: -0.0704, r_hip_roll: -0.016, r_hip_pitch: 0.3965, r_knee: 0.7052, r_ankle_pitch: 0.3754,
    r_ankle_roll: -0.0032}
