# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_137_140
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 137-140, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0605, head_tilt: -0.1016, l_shoulder_pitch: 1.0551, l_shoulder_roll: 0.1009, l_elbow: 0.5158, r_shoulder_pitch: -0.0436, r_shoulder_roll: -0.4719, r_elbow: 1.3071, l_hip_yaw: 0.1227,
    l_hip_roll: -0.1336, l_hip_pitch: 0.2622, l_knee: 0.6421, l_ankle_pitch: 0.3821, l_ankle_roll: 0.0831, r_hip_yaw: 0.1229, r_hip_roll: -0.0405, r_hip_pitch: 0.4156, r_knee: 0.7649, r_ankle_pitch: 0.3516,
    r_ankle_roll: -0.01}
- beat: 0.125
  pose: {head_pan: -0.0582, head_tilt: -0.1018, l_shoulder_pitch: 1.0589, l_shoulder_roll: 0.1077, l_elbow: 0.5117, r_shoulder_pitch: -0.0418, r_shoulder_roll: -0.4616, r_elbow: 1.3045, l_hip_yaw: 0.1253,
    l_hip_roll: -0.1326, l_hip_pitch: 0.2646, l_knee: 0.6423, l_ankle_pitch: 0.3817, l_ankle_roll: 0.0824, r_hip_yaw: 0.1257, r_hip_roll: -0.0396, r_hip_pitch: 0.418, r_knee: 0.7632, r_ankle_pitch: 0.3492,
    r_ankle_roll: -0.0106}
- beat: 0.25
  pose: {head_pan: -0.0575, head_tilt: -0.103, l_shoulder_pitch: 1.0635, l_shoulder_roll: 0.119, l_elbow: 0.5074, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.4474, r_elbow: 1.3078, l_hip_yaw: 0.1347,
    l_hip_roll: -0.1281, l_hip_pitch: 0.2772, l_knee: 0.6435, l_ankle_pitch: 0.3796, l_ankle_roll: 0.0805, r_hip_yaw: 0.1359, r_hip_roll: -0.0355, r_hip_pitch: 0.429, r_knee: 0.754, r_ankle_pitch: 0.3382,
    r_ankle_roll: -0.0121}
- beat: 0.375
  pose: {head_pan: -0.0576, head_tilt: -0.1049, l_shoulder_pitch: 1.0681, l_shoulder_roll: 0.131, l_elbow: 0.504, r_shoulder_pitch: -0.0404, r_shoulder_roll: -0.4324, r_elbow: 1.3138, l_hip_yaw: 0.1477,
    l_hip_roll: -0.1212, l_hip_pitch: 0.2947, l_knee: 0.6457, l_ankle_pitch: 0.3771, l_ankle_roll: 0.0777, r_hip_yaw: 0.1501, r_hip_roll: -0.0293, r_hip_pitch: 0.4436, r_knee: 0.7402, r_ankle_pitch: 0.3226,
    r_ankle_roll: -0.0143}
- beat: 0.5
  pose: {head_pan: -0.0577, head_tilt: -0.1068, l_shoulder_pitch: 1.0671, l_shoulder_roll: 0.1388, l_elbow: 0.5031, r_shoulder_pitch: -0.0502, r_shoulder_roll: -0.4217, r_elbow: 1.3197, l_hip_yaw: 0.162,
    l_hip_roll: -0.1156, l_hip_pitch: 0.3101, l_knee: 0.6478, l_ankle_pitch: 0.3755, l_ankle_roll: 0.0754, r_hip_yaw: 0.1654, r_hip_roll: -0.0245, r_hip_pitch: 0.4571, r_knee: 0.7277, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0158}
- beat: 0.625
  pose: {head_pan: -0.0584, head_tilt: -0.1067, l_shoulder_pitch: 1.0604, l_shoulder_roll: 0.1419, l_elbow: 0.5051, r_shoulder_pitch: -0.0656, r_shoulder_roll: -0.4159, r_elbow: 1.3238, l_hip_yaw: 0.1753,
    l_hip_roll: -0.1131, l_hip_pitch: 0.3202, l_knee: 0.6485, l_ankle_pitch: 0.3748, l_ankle_roll: 0.0743, r_hip_yaw: 0.1795, r_hip_roll: -0.0229, r_hip_pitch: 0.4676, r_knee: 0.7195, r_ankle_pitch: 0.2981,
    r_ankle_roll: -0.0161}
- beat: 0.75
  pose: {head_pan: -0.0609, head_tilt: -0.1032, l_shoulder_pitch: 1.0534, l_shoulder_roll: 0.14, l_elbow: 0.5079, r_shoulder_pitch: -0.079, r_shoulder_roll: -0.415, r_elbow: 1.3261, l_hip_yaw: 0.1866, l_hip_roll: -0.114,
    l_hip_pitch: 0.3235, l_knee: 0.6478, l_ankle_pitch: 0.375, l_ankle_roll: 0.0744, r_hip_yaw: 0.1911, r_hip_roll: -0.0246, r_hip_pitch: 0.4741, r_knee: 0.7168, r_ankle_pitch: 0.2931, r_ankle_roll: -0.0151}
- beat: 0.875
  pose: {head_pan: -0.0643, head_tilt: -0.0983, l_shoulder_pitch: 1.0514, l_shoulder_roll: 0.1349, l_elbow: 0.5102, r_shoulder_pitch: -0.0861, r_shoulder_roll: -0.4175, r_elbow: 1.3285, l_hip_yaw: 0.1953,
    l_hip_roll: -0.1163, l_hip_pitch: 0.3218, l_knee: 0.6465, l_ankle_pitch: 0.376, l_ankle_roll: 0.0752, r_hip_yaw: 0.1998, r_hip_roll: -0.0275, r_hip_pitch: 0.4766, r_knee: 0.7177, r_ankle_pitch: 0.2921,
    r_ankle_roll: -0.0137}
- beat: 1
  pose: {head_pan: -0.0674, head_tilt: -0.0939, l_shoulder_pitch: 1.0567, l_shoulder_roll: 0.127, l_elbow: 0.5122, r_shoulder_pitch: -0.0844, r_shoulder_roll: -0.423, r_elbow: 1.3319, l_hip_yaw: 0.2006,
    l_hip_roll: -0.1191, l_hip_pitch: 0.3143, l_knee: 0.6453, l_ankle_pitch: 0.3782, l_ankle_roll: 0.0763, r_hip_yaw: 0.2048, r_hip_roll: -0.0307, r_hip_pitch: 0.4738, r_knee: 0.7226, r_ankle_pitch: 0.2956,
    r_ankle_roll: -0.0122}
- beat: 1.125
  pose: {head_pan: -0.0694, head_tilt: -0.0913, l_shoulder_pitch: 1.0645, l_shoulder_roll: 0.1182, l_elbow: 0.5132, r_shoulder_pitch: -0.0765, r_shoulder_roll: -0.4291, r_elbow: 1.3348, l_hip_yaw: 0.2042,
    l_hip_roll: -0.1214, l_hip_pitch: 0.3019, l_knee: 0.6447, l_ankle_pitch: 0.382, l_ankle_roll: 0.0774, r_hip_yaw: 0.2076, r_hip_roll: -0.0332, r_hip_pitch: 0.4665, r_knee: 0.7298, r_ankle_pitch: 0.3023,
    r_ankle_roll: -0.0109}
- beat: 1.25
  pose: {head_pan: -0.07, head_tilt: -0.0916, l_shoulder_pitch: 1.0676, l_shoulder_roll: 0.1112, l_elbow: 0.5142, r_shoulder_pitch: -0.0658, r_shoulder_roll: -0.4324, r_elbow: 1.3352, l_hip_yaw: 0.2072,
    l_hip_roll: -0.1217, l_hip_pitch: 0.2832, l_knee: 0.6456, l_ankle_pitch: 0.3888, l_ankle_roll: 0.0777, r_hip_yaw: 0.2095, r_hip_roll: -0.0335, r_hip_pitch: 0.4526, r_knee: 0.7393, r_ankle_pitch: 0.3128,
    r_ankle_roll: -0.0105}
- beat: 1.375
  pose: {head_pan: -0.0695, head_tilt: -0.0939, l_shoulder_pitch: 1.0607, l_shoulder_roll: 0.1082, l_elbow: 0.5177, r_shoulder_pitch: -0.0565, r_shoulder_roll: -0.4305, r_elbow: 1.3317, l_hip_yaw: 0.2099,
    l_hip_roll: -0.1208, l_hip_pitch: 0.2599, l_knee: 0.6475, l_ankle_pitch: 0.3976, l_ankle_roll: 0.0775, r_hip_yaw: 0.2108, r_hip_roll: -0.0326, r_hip_pitch: 0.4345, r_knee: 0.7506, r_ankle_pitch: 0.3261,
    r_ankle_roll: -0.0107}
- beat: 1.5
  pose: {head_pan: -0.0679, head_tilt: -0.0963, l_shoulder_pitch: 1.0438, l_shoulder_roll: 0.1104, l_elbow: 0.5236, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.4219, r_elbow: 1.3243, l_hip_yaw: 0.2107,
    l_hip_roll: -0.1218, l_hip_pitch: 0.238, l_knee: 0.6479, l_ankle_pitch: 0.4049, l_ankle_roll: 0.0777, r_hip_yaw: 0.2102, r_hip_roll: -0.0335, r_hip_pitch: 0.418, r_knee: 0.7626, r_ankle_pitch: 0.3396,
    r_ankle_roll: -0.0106}
- beat: 1.625
  pose: {head_pan: -0.0667, head_tilt: -0.0977, l_shoulder_pitch: 1.0261, l_shoulder_roll: 0.1172, l_elbow: 0.5289, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.409, r_elbow: 1.3162, l_hip_yaw: 0.2073,
    l_hip_roll: -0.1259, l_hip_pitch: 0.2261, l_knee: 0.646, l_ankle_pitch: 0.407, l_ankle_roll: 0.0787, r_hip_yaw: 0.2062, r_hip_roll: -0.0374, r_hip_pitch: 0.4103, r_knee: 0.772, r_ankle_pitch: 0.3489,
    r_ankle_roll: -0.0098}
- beat: 1.75
  pose: {head_pan: -0.0668, head_tilt: -0.0979, l_shoulder_pitch: 1.0192, l_shoulder_roll: 0.1255, l_elbow: 0.5293, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.3963, r_elbow: 1.3109, l_hip_yaw: 0.197,
    l_hip_roll: -0.1319, l_hip_pitch: 0.2322, l_knee: 0.642, l_ankle_pitch: 0.4009, l_ankle_roll: 0.0804, r_hip_yaw: 0.1962, r_hip_roll: -0.0429, r_hip_pitch: 0.4161, r_knee: 0.7741, r_ankle_pitch: 0.3493,
    r_ankle_roll: -0.0087}
- beat: 1.875
  pose: {head_pan: -0.0681, head_tilt: -0.0983, l_shoulder_pitch: 1.0258, l_shoulder_roll: 0.1317, l_elbow: 0.5252, r_shoulder_pitch: -0.0243, r_shoulder_roll: -0.3911, r_elbow: 1.3089, l_hip_yaw: 0.18,
    l_hip_roll: -0.1373, l_hip_pitch: 0.2539, l_knee: 0.6373, l_ankle_pitch: 0.3886, l_ankle_roll: 0.082, r_hip_yaw: 0.1804, r_hip_roll: -0.0475, r_hip_pitch: 0.432, r_knee: 0.7687, r_ankle_pitch: 0.3419,
    r_ankle_roll: -0.0078}
- beat: 2
  pose: {head_pan: -0.0687, head_tilt: -0.1, l_shoulder_pitch: 1.0394, l_shoulder_roll: 0.1352, l_elbow: 0.5213, r_shoulder_pitch: -0.0136, r_shoulder_roll: -0.3978, r_elbow: 1.3092, l_hip_yaw: 0.1592,
    l_hip_roll: -0.1403, l_hip_pitch: 0.2821, l_knee: 0.6332, l_ankle_pitch: 0.3741, l_ankle_roll: 0.0832, r_hip_yaw: 0.1613, r_hip_roll: -0.0495, r_hip_pitch: 0.4509, r_knee: 0.7592, r_ankle_pitch: 0.3311,
    r_ankle_roll: -0.0077}
- beat: 2.125
  pose: {head_pan: -0.0679, head_tilt: -0.1017, l_shoulder_pitch: 1.0519, l_shoulder_roll: 0.1371, l_elbow: 0.5198, r_shoulder_pitch: -0.0098, r_shoulder_roll: -0.4124, r_elbow: 1.3104, l_hip_yaw: 0.1388,
    l_hip_roll: -0.1406, l_hip_pitch: 0.3084, l_knee: 0.6303, l_ankle_pitch: 0.3611, l_ankle_roll: 0.0835, r_hip_yaw: 0.1424, r_hip_roll: -0.0489, r_hip_pitch: 0.4672, r_knee: 0.7491, r_ankle_pitch: 0.3209,
    r_ankle_roll: -0.0082}
- beat: 2.25
  pose: {head_pan: -0.0668, head_tilt: -0.1012, l_shoulder_pitch: 1.0604, l_shoulder_roll: 0.1378, l_elbow: 0.5193, r_shoulder_pitch: -0.0135, r_shoulder_roll: -0.4274, r_elbow: 1.312, l_hip_yaw: 0.1207,
    l_hip_roll: -0.1385, l_hip_pitch: 0.3297, l_knee: 0.6289, l_ankle_pitch: 0.3512, l_ankle_roll: 0.0831, r_hip_yaw: 0.1256, r_hip_roll: -0.0461, r_hip_pitch: 0.4787, r_knee: 0.74, r_ankle_pitch: 0.313,
    r_ankle_roll: -0.0095}
- beat: 2.375
  pose: {head_pan: -0.0667, head_tilt: -0.0985, l_shoulder_pitch: 1.0662, l_shoulder_roll: 0.1374, l_elbow: 0.5197, r_shoulder_pitch: -0.0195, r_shoulder_roll: -0.4393, r_elbow: 1.3133, l_hip_yaw: 0.1053,
    l_hip_roll: -0.1338, l_hip_pitch: 0.3461, l_knee: 0.6295, l_ankle_pitch: 0.3446, l_ankle_roll: 0.0818, r_hip_yaw: 0.111, r_hip_roll: -0.0407, r_hip_pitch: 0.4853, r_knee: 0.7315, r_ankle_pitch: 0.3069,
    r_ankle_roll: -0.0115}
- beat: 2.5
  pose: {head_pan: -0.0677, head_tilt: -0.0948, l_shoulder_pitch: 1.0721, l_shoulder_roll: 0.1359, l_elbow: 0.5207, r_shoulder_pitch: -0.0223, r_shoulder_roll: -0.4471, r_elbow: 1.314, l_hip_yaw: 0.0917,
    l_hip_roll: -0.1272, l_hip_pitch: 0.3596, l_knee: 0.6317, l_ankle_pitch: 0.34, l_ankle_roll: 0.0797, r_hip_yaw: 0.098, r_hip_roll: -0.0335, r_hip_pitch: 0.4886, r_knee: 0.723, r_ankle_pitch: 0.3017,
    r_ankle_roll: -0.0141}
- beat: 2.625
  pose: {head_pan: -0.0689, head_tilt: -0.0911, l_shoulder_pitch: 1.0795, l_shoulder_roll: 0.1328, l_elbow: 0.5204, r_shoulder_pitch: -0.0215, r_shoulder_roll: -0.4511, r_elbow: 1.3145, l_hip_yaw: 0.0793,
    l_hip_roll: -0.1192, l_hip_pitch: 0.37, l_knee: 0.6353, l_ankle_pitch: 0.3374, l_ankle_roll: 0.0773, r_hip_yaw: 0.0861, r_hip_roll: -0.0251, r_hip_pitch: 0.4888, r_knee: 0.7149, r_ankle_pitch: 0.2977,
    r_ankle_roll: -0.0171}
- beat: 2.75
  pose: {head_pan: -0.0689, head_tilt: -0.089, l_shoulder_pitch: 1.0864, l_shoulder_roll: 0.1282, l_elbow: 0.5172, r_shoulder_pitch: -0.0209, r_shoulder_roll: -0.4533, r_elbow: 1.314, l_hip_yaw: 0.0676,
    l_hip_roll: -0.111, l_hip_pitch: 0.3756, l_knee: 0.6399, l_ankle_pitch: 0.3371, l_ankle_roll: 0.0747, r_hip_yaw: 0.0745, r_hip_roll: -0.0164, r_hip_pitch: 0.4847, r_knee: 0.7087, r_ankle_pitch: 0.2963,
    r_ankle_roll: -0.0202}
- beat: 2.875
  pose: {head_pan: -0.0667, head_tilt: -0.089, l_shoulder_pitch: 1.0882, l_shoulder_roll: 0.1236, l_elbow: 0.5111, r_shoulder_pitch: -0.0237, r_shoulder_roll: -0.455, r_elbow: 1.3109, l_hip_yaw: 0.0579,
    l_hip_roll: -0.1043, l_hip_pitch: 0.372, l_knee: 0.6452, l_ankle_pitch: 0.3404, l_ankle_roll: 0.0725, r_hip_yaw: 0.0643, r_hip_roll: -0.0092, r_hip_pitch: 0.4738, r_knee: 0.7069, r_ankle_pitch: 0.3,
    r_ankle_roll: -0.0227}
- beat: 3
  pose: {head_pan: -0.0633, head_tilt: -0.0892, l_shoulder_pitch: 1.084, l_shoulder_roll: 0.1208, l_elbow: 0.5058, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.4569, r_elbow: 1.3071, l_hip_yaw: 0.0518,
    l_hip_roll: -0.1, l_hip_pitch: 0.3594, l_knee: 0.6504, l_ankle_pitch: 0.3473, l_ankle_roll: 0.0712, r_hip_yaw: 0.0572, r_hip_roll: -0.0046, r_hip_pitch: 0.4574, r_knee: 0.7097, r_ankle_pitch: 0.3083,
    r_ankle_roll: -0.0244}
- beat: 3.125
  pose: {head_pan: -0.06, head_tilt: -0.0875, l_shoulder_pitch: 1.0755, l_shoulder_roll: 0.1212, l_elbow: 0.5049, r_shoulder_pitch: -0.0423, r_shoulder_roll: -0.4576, r_elbow: 1.3027, l_hip_yaw: 0.0512,
    l_hip_roll: -0.0992, l_hip_pitch: 0.3392, l_knee: 0.6546, l_ankle_pitch: 0.3567, l_ankle_roll: 0.0709, r_hip_yaw: 0.0551, r_hip_roll: -0.0036, r_hip_pitch: 0.4381, r_knee: 0.717, r_ankle_pitch: 0.32,
    r_ankle_roll: -0.0248}
- beat: 3.25
  pose: {head_pan: -0.0571, head_tilt: -0.0859, l_shoulder_pitch: 1.0682, l_shoulder_roll: 0.124, l_elbow: 0.5064, r_shoulder_pitch: -0.0503, r_shoulder_roll: -0.4553, r_elbow: 1.2948, l_hip_yaw: 0.0543,
    l_hip_roll: -0.1018, l_hip_pitch: 0.3193, l_knee: 0.6561, l_ankle_pitch: 0.3647, l_ankle_roll: 0.0717, r_hip_yaw: 0.057, r_hip_roll: -0.0062, r_hip_pitch: 0.4227, r_knee: 0.726, r_ankle_pitch: 0.3311,
    r_ankle_roll: -0.024}
- beat: 3.375
  pose: {head_pan: -0.0546, head_tilt: -0.0875, l_shoulder_pitch: 1.0681, l_shoulder_roll: 0.1319, l_elbow: 0.5064, r_shoulder_pitch: -0.0484, r_shoulder_roll: -0.4496, r_elbow: 1.286, l_hip_yaw: 0.0628,
    l_hip_roll: -0.1079, l_hip_pitch: 0.308, l_knee: 0.6535, l_ankle_pitch: 0.3676, l_ankle_roll: 0.0735, r_hip_yaw: 0.0649, r_hip_roll: -0.0125, r_hip_pitch: 0.4195, r_knee: 0.7339, r_ankle_pitch: 0.3364,
    r_ankle_roll: -0.0219}
- beat: 3.5
  pose: {head_pan: -0.0533, head_tilt: -0.0932, l_shoulder_pitch: 1.0763, l_shoulder_roll: 0.1468, l_elbow: 0.5042, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.4418, r_elbow: 1.2835, l_hip_yaw: 0.0766,
    l_hip_roll: -0.1136, l_hip_pitch: 0.3073, l_knee: 0.6494, l_ankle_pitch: 0.3666, l_ankle_roll: 0.075, r_hip_yaw: 0.079, r_hip_roll: -0.0187, r_hip_pitch: 0.4274, r_knee: 0.7369, r_ankle_pitch: 0.3339,
    r_ankle_roll: -0.0199}
- beat: 3.625
  pose: {head_pan: -0.0535, head_tilt: -0.1015, l_shoulder_pitch: 1.0887, l_shoulder_roll: 0.1651, l_elbow: 0.5004, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.4317, r_elbow: 1.2876, l_hip_yaw: 0.0948,
    l_hip_roll: -0.1163, l_hip_pitch: 0.3156, l_knee: 0.6459, l_ankle_pitch: 0.3637, l_ankle_roll: 0.0754, r_hip_yaw: 0.0979, r_hip_roll: -0.0222, r_hip_pitch: 0.4427, r_knee: 0.7339, r_ankle_pitch: 0.3243,
    r_ankle_roll: -0.0188}
- beat: 3.75
  pose: {head_pan: -0.0535, head_tilt: -0.1074, l_shoulder_pitch: 1.0955, l_shoulder_roll: 0.1788, l_elbow: 0.4981, r_shoulder_pitch: -0.0315, r_shoulder_roll: -0.4216, r_elbow: 1.2919, l_hip_yaw: 0.1128,
    l_hip_roll: -0.118, l_hip_pitch: 0.3256, l_knee: 0.6432, l_ankle_pitch: 0.361, l_ankle_roll: 0.0755, r_hip_yaw: 0.1168, r_hip_roll: -0.0246, r_hip_pitch: 0.4583, r_knee: 0.7289, r_ankle_pitch: 0.3136,
    r_ankle_roll: -0.0179}
- beat: 3.875
  pose: {head_pan: -0.052, head_tilt: -0.107, l_shoulder_pitch: 1.0919, l_shoulder_roll: 0.1836, l_elbow: 0.5002, r_shoulder_pitch: -0.0476, r_shoulder_roll: -0.4148, r_elbow: 1.2926, l_hip_yaw: 0.127,
    l_hip_roll: -0.1198, l_hip_pitch: 0.3326, l_knee: 0.641, l_ankle_pitch: 0.3594, l_ankle_roll: 0.0758, r_hip_yaw: 0.1317, r_hip_roll: -0.0271, r_hip_pitch: 0.4699, r_knee: 0.7253, r_ankle_pitch: 0.3059,
    r_ankle_roll: -0.0169}
- beat: 4
  pose: {head_pan: -0.0494, head_tilt: -0.1014, l_shoulder_pitch: 1.0839, l_shoulder_roll: 0.181, l_elbow: 0.5043, r_shoulder_pitch: -0.0673, r_shoulder_roll: -0.4136, r_elbow: 1.2907, l_hip_yaw: 0.1367,
    l_hip_roll: -0.1214, l_hip_pitch: 0.3357, l_knee: 0.6395, l_ankle_pitch: 0.359, l_ankle_roll: 0.0763, r_hip_yaw: 0.1418, r_hip_roll: -0.0293, r_hip_pitch: 0.4765, r_knee: 0.7235, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0159}
- beat: 4.125
  pose: {head_pan: -0.0456, head_tilt: -0.0946, l_shoulder_pitch: 1.0793, l_shoulder_roll: 0.1731, l_elbow: 0.5087, r_shoulder_pitch: -0.0812, r_shoulder_roll: -0.4181, r_elbow: 1.29, l_hip_yaw: 0.1412,
    l_hip_roll: -0.1227, l_hip_pitch: 0.3353, l_knee: 0.6388, l_ankle_pitch: 0.3596, l_ankle_roll: 0.0769, r_hip_yaw: 0.1464, r_hip_roll: -0.0309, r_hip_pitch: 0.4782, r_knee: 0.7237, r_ankle_pitch: 0.3012,
    r_ankle_roll: -0.0151}
- beat: 4.25
  pose: {head_pan: -0.0406, head_tilt: -0.0898, l_shoulder_pitch: 1.0814, l_shoulder_roll: 0.1628, l_elbow: 0.5145, r_shoulder_pitch: -0.0884, r_shoulder_roll: -0.4265, r_elbow: 1.2928, l_hip_yaw: 0.141,
    l_hip_roll: -0.1238, l_hip_pitch: 0.3311, l_knee: 0.6387, l_ankle_pitch: 0.3609, l_ankle_roll: 0.0776, r_hip_yaw: 0.1459, r_hip_roll: -0.0319, r_hip_pitch: 0.4751, r_knee: 0.7261, r_ankle_pitch: 0.304,
    r_ankle_roll: -0.0144}
- beat: 4.375
  pose: {head_pan: -0.0351, head_tilt: -0.0882, l_shoulder_pitch: 1.0883, l_shoulder_roll: 0.1523, l_elbow: 0.5212, r_shoulder_pitch: -0.0916, r_shoulder_roll: -0.4361, r_elbow: 1.2956, l_hip_yaw: 0.1371,
    l_hip_roll: -0.1237, l_hip_pitch: 0.3217, l_knee: 0.6399, l_ankle_pitch: 0.3642, l_ankle_roll: 0.078, r_hip_yaw: 0.1414, r_hip_roll: -0.0315, r_hip_pitch: 0.4658, r_knee: 0.7307, r_ankle_pitch: 0.3106,
    r_ankle_roll: -0.0143}
- beat: 4.5
  pose: {head_pan: -0.0302, head_tilt: -0.0885, l_shoulder_pitch: 1.0953, l_shoulder_roll: 0.1437, l_elbow: 0.5272, r_shoulder_pitch: -0.0941, r_shoulder_roll: -0.4431, r_elbow: 1.2938, l_hip_yaw: 0.1313,
    l_hip_roll: -0.121, l_hip_pitch: 0.3057, l_knee: 0.6438, l_ankle_pitch: 0.3711, l_ankle_roll: 0.0774, r_hip_yaw: 0.1343, r_hip_roll: -0.0284, r_hip_pitch: 0.4483, r_knee: 0.7367, r_ankle_pitch: 0.3212,
    r_ankle_roll: -0.0153}
- beat: 4.625
  pose: {head_pan: -0.0266, head_tilt: -0.0889, l_shoulder_pitch: 1.0986, l_shoulder_roll: 0.1381, l_elbow: 0.5342, r_shoulder_pitch: -0.0989, r_shoulder_roll: -0.4439, r_elbow: 1.2856, l_hip_yaw: 0.1239,
    l_hip_roll: -0.1167, l_hip_pitch: 0.285, l_knee: 0.6494, l_ankle_pitch: 0.3806, l_ankle_roll: 0.0763, r_hip_yaw: 0.1254, r_hip_roll: -0.0235, r_hip_pitch: 0.425, r_knee: 0.7437, r_ankle_pitch: 0.3347,
    r_ankle_roll: -0.017}
- beat: 4.75
  pose: {head_pan: -0.0245, head_tilt: -0.0885, l_shoulder_pitch: 1.0984, l_shoulder_roll: 0.1363, l_elbow: 0.5434, r_shoulder_pitch: -0.1041, r_shoulder_roll: -0.4384, r_elbow: 1.2706, l_hip_yaw: 0.1148,
    l_hip_roll: -0.1142, l_hip_pitch: 0.2652, l_knee: 0.6539, l_ankle_pitch: 0.3888, l_ankle_roll: 0.0755, r_hip_yaw: 0.1148, r_hip_roll: -0.0204, r_hip_pitch: 0.403, r_knee: 0.7513, r_ankle_pitch: 0.3485,
    r_ankle_roll: -0.0184}
- beat: 4.875
  pose: {head_pan: -0.0244, head_tilt: -0.0883, l_shoulder_pitch: 1.0991, l_shoulder_roll: 0.1372, l_elbow: 0.551, r_shoulder_pitch: -0.1043, r_shoulder_roll: -0.4323, r_elbow: 1.2517, l_hip_yaw: 0.1043,
    l_hip_roll: -0.116, l_hip_pitch: 0.2531, l_knee: 0.6547, l_ankle_pitch: 0.3919, l_ankle_roll: 0.076, r_hip_yaw: 0.1034, r_hip_roll: -0.0217, r_hip_pitch: 0.3898, r_knee: 0.7584, r_ankle_pitch: 0.3589,
    r_ankle_roll: -0.0184}
- beat: 5
  pose: {head_pan: -0.0268, head_tilt: -0.0887, l_shoulder_pitch: 1.1059, l_shoulder_roll: 0.1376, l_elbow: 0.5546, r_shoulder_pitch: -0.0983, r_shoulder_roll: -0.4317, r_elbow: 1.2351, l_hip_yaw: 0.091,
    l_hip_roll: -0.1222, l_hip_pitch: 0.2545, l_knee: 0.6509, l_ankle_pitch: 0.3871, l_ankle_roll: 0.078, r_hip_yaw: 0.0902, r_hip_roll: -0.0276, r_hip_pitch: 0.3907, r_knee: 0.763, r_ankle_pitch: 0.3631,
    r_ankle_roll: -0.0166}
- beat: 5.125
  pose: {head_pan: -0.0305, head_tilt: -0.0898, l_shoulder_pitch: 1.1188, l_shoulder_roll: 0.1339, l_elbow: 0.5569, r_shoulder_pitch: -0.09, r_shoulder_roll: -0.4395, r_elbow: 1.2245, l_hip_yaw: 0.0738,
    l_hip_roll: -0.1305, l_hip_pitch: 0.2672, l_knee: 0.644, l_ankle_pitch: 0.3762, l_ankle_roll: 0.0809, r_hip_yaw: 0.0737, r_hip_roll: -0.0357, r_hip_pitch: 0.4021, r_knee: 0.765, r_ankle_pitch: 0.3623,
    r_ankle_roll: -0.014}
- beat: 5.25
  pose: {head_pan: -0.0341, head_tilt: -0.094, l_shoulder_pitch: 1.1336, l_shoulder_roll: 0.1256, l_elbow: 0.5551, r_shoulder_pitch: -0.081, r_shoulder_roll: -0.4556, r_elbow: 1.2177, l_hip_yaw: 0.0535,
    l_hip_roll: -0.1395, l_hip_pitch: 0.2865, l_knee: 0.6354, l_ankle_pitch: 0.3615, l_ankle_roll: 0.0841, r_hip_yaw: 0.0547, r_hip_roll: -0.0446, r_hip_pitch: 0.4193, r_knee: 0.7655, r_ankle_pitch: 0.3587,
    r_ankle_roll: -0.0108}
- beat: 5.375
  pose: {head_pan: -0.0368, head_tilt: -0.1011, l_shoulder_pitch: 1.1434, l_shoulder_roll: 0.1173, l_elbow: 0.547, r_shoulder_pitch: -0.0749, r_shoulder_roll: -0.4724, r_elbow: 1.2127, l_hip_yaw: 0.034,
    l_hip_roll: -0.1474, l_hip_pitch: 0.3042, l_knee: 0.6273, l_ankle_pitch: 0.3479, l_ankle_roll: 0.087, r_hip_yaw: 0.0364, r_hip_roll: -0.0524, r_hip_pitch: 0.435, r_knee: 0.7662, r_ankle_pitch: 0.3558,
    r_ankle_roll: -0.008}
- beat: 5.5
  pose: {head_pan: -0.0389, head_tilt: -0.1071, l_shoulder_pitch: 1.1447, l_shoulder_roll: 0.1133, l_elbow: 0.5373, r_shoulder_pitch: -0.0773, r_shoulder_roll: -0.4838, r_elbow: 1.2132, l_hip_yaw: 0.0171,
    l_hip_roll: -0.1517, l_hip_pitch: 0.3163, l_knee: 0.622, l_ankle_pitch: 0.3385, l_ankle_roll: 0.0884, r_hip_yaw: 0.0202, r_hip_roll: -0.0569, r_hip_pitch: 0.4445, r_knee: 0.7668, r_ankle_pitch: 0.3547,
    r_ankle_roll: -0.0065}
- beat: 5.625
  pose: {head_pan: -0.0407, head_tilt: -0.1092, l_shoulder_pitch: 1.1423, l_shoulder_roll: 0.1126, l_elbow: 0.5312, r_shoulder_pitch: -0.085, r_shoulder_roll: -0.4904, r_elbow: 1.2169, l_hip_yaw: 0.0009,
    l_hip_roll: -0.1524, l_hip_pitch: 0.3244, l_knee: 0.6199, l_ankle_pitch: 0.3326, l_ankle_roll: 0.0885, r_hip_yaw: 0.0044, r_hip_roll: -0.0575, r_hip_pitch: 0.4478, r_knee: 0.7663, r_ankle_pitch: 0.3552,
    r_ankle_roll: -0.0064}
- beat: 5.75
  pose: {head_pan: -0.0411, head_tilt: -0.1074, l_shoulder_pitch: 1.143, l_shoulder_roll: 0.1119, l_elbow: 0.5289, r_shoulder_pitch: -0.0937, r_shoulder_roll: -0.4946, r_elbow: 1.2215, l_hip_yaw: -0.0181,
    l_hip_roll: -0.1493, l_hip_pitch: 0.3295, l_knee: 0.6208, l_ankle_pitch: 0.3293, l_ankle_roll: 0.0873, r_hip_yaw: -0.0145, r_hip_roll: -0.0544, r_hip_pitch: 0.4446, r_knee: 0.7643, r_ankle_pitch: 0.3572,
    r_ankle_roll: -0.0077}
- beat: 5.875
  pose: {head_pan: -0.0382, head_tilt: -0.1041, l_shoulder_pitch: 1.1516, l_shoulder_roll: 0.1099, l_elbow: 0.5284, r_shoulder_pitch: -0.0994, r_shoulder_roll: -0.4992, r_elbow: 1.2277, l_hip_yaw: -0.0412,
    l_hip_roll: -0.1439, l_hip_pitch: 0.3337, l_knee: 0.6237, l_ankle_pitch: 0.3269, l_ankle_roll: 0.0852, r_hip_yaw: -0.0377, r_hip_roll: -0.0492, r_hip_pitch: 0.4376, r_knee: 0.7612, r_ankle_pitch: 0.3603,
    r_ankle_roll: -0.0096}
- beat: 6
  pose: {head_pan: -0.0288, head_tilt: -0.1019, l_shoulder_pitch: 1.1668, l_shoulder_roll: 0.1047, l_elbow: 0.5296, r_shoulder_pitch: -0.0996, r_shoulder_roll: -0.5044, r_elbow: 1.2345, l_hip_yaw: -0.0687,
    l_hip_roll: -0.1365, l_hip_pitch: 0.3374, l_knee: 0.6284, l_ankle_pitch: 0.3252, l_ankle_roll: 0.0824, r_hip_yaw: -0.0655, r_hip_roll: -0.0421, r_hip_pitch: 0.4268, r_knee: 0.757, r_ankle_pitch: 0.3642,
    r_ankle_roll: -0.012}
- beat: 6.125
  pose: {head_pan: -0.0128, head_tilt: -0.1049, l_shoulder_pitch: 1.1785, l_shoulder_roll: 0.0957, l_elbow: 0.533, r_shoulder_pitch: -0.0957, r_shoulder_roll: -0.5087, r_elbow: 1.2371, l_hip_yaw: -0.0974,
    l_hip_roll: -0.1286, l_hip_pitch: 0.3384, l_knee: 0.6348, l_ankle_pitch: 0.3253, l_ankle_roll: 0.0794, r_hip_yaw: -0.0947, r_hip_roll: -0.0348, r_hip_pitch: 0.4119, r_knee: 0.7529, r_ankle_pitch: 0.3696,
    r_ankle_roll: -0.0145}
- beat: 6.25
  pose: {head_pan: 0.0054, head_tilt: -0.1146, l_shoulder_pitch: 1.1786, l_shoulder_roll: 0.0862, l_elbow: 0.537, r_shoulder_pitch: -0.0879, r_shoulder_roll: -0.5097, r_elbow: 1.2325, l_hip_yaw: -0.1206,
    l_hip_roll: -0.1225, l_hip_pitch: 0.3349, l_knee: 0.6416, l_ankle_pitch: 0.3278, l_ankle_roll: 0.077, r_hip_yaw: -0.1187, r_hip_roll: -0.0293, r_hip_pitch: 0.3951, r_knee: 0.7504, r_ankle_pitch: 0.3762,
    r_ankle_roll: -0.0162}
- beat: 6.375
  pose: {head_pan: 0.0197, head_tilt: -0.1266, l_shoulder_pitch: 1.1691, l_shoulder_roll: 0.0817, l_elbow: 0.5369, r_shoulder_pitch: -0.0764, r_shoulder_roll: -0.5043, r_elbow: 1.2248, l_hip_yaw: -0.1326,
    l_hip_roll: -0.1182, l_hip_pitch: 0.331, l_knee: 0.6468, l_ankle_pitch: 0.3307, l_ankle_roll: 0.0752, r_hip_yaw: -0.1312, r_hip_roll: -0.0254, r_hip_pitch: 0.3832, r_knee: 0.7486, r_ankle_pitch: 0.3802,
    r_ankle_roll: -0.0176}
- beat: 6.5
  pose: {head_pan: 0.0276, head_tilt: -0.1359, l_shoulder_pitch: 1.1575, l_shoulder_roll: 0.0854, l_elbow: 0.5307, r_shoulder_pitch: -0.0629, r_shoulder_roll: -0.4924, r_elbow: 1.2203, l_hip_yaw: -0.1306,
    l_hip_roll: -0.1139, l_hip_pitch: 0.3335, l_knee: 0.649, l_ankle_pitch: 0.3315, l_ankle_roll: 0.0736, r_hip_yaw: -0.1291, r_hip_roll: -0.021, r_hip_pitch: 0.3834, r_knee: 0.7449, r_ankle_pitch: 0.3773,
    r_ankle_roll: -0.0194}
- beat: 6.625
  pose: {head_pan: 0.0298, head_tilt: -0.1408, l_shoulder_pitch: 1.15, l_shoulder_roll: 0.0971, l_elbow: 0.5196, r_shoulder_pitch: -0.0492, r_shoulder_roll: -0.4807, r_elbow: 1.2229, l_hip_yaw: -0.1147,
    l_hip_roll: -0.1092, l_hip_pitch: 0.3432, l_knee: 0.6483, l_ankle_pitch: 0.3298, l_ankle_roll: 0.072, r_hip_yaw: -0.1124, r_hip_roll: -0.0155, r_hip_pitch: 0.3964, r_knee: 0.7386, r_ankle_pitch: 0.3667,
    r_ankle_roll: -0.0217}
- beat: 6.75
  pose: {head_pan: 0.0283, head_tilt: -0.1419, l_shoulder_pitch: 1.1481, l_shoulder_roll: 0.1117, l_elbow: 0.508, r_shoulder_pitch: -0.0391, r_shoulder_roll: -0.4744, r_elbow: 1.2318, l_hip_yaw: -0.0882,
    l_hip_roll: -0.105, l_hip_pitch: 0.3559, l_knee: 0.6464, l_ankle_pitch: 0.3276, l_ankle_roll: 0.0708, r_hip_yaw: -0.0847, r_hip_roll: -0.0105, r_hip_pitch: 0.4159, r_knee: 0.7307, r_ankle_pitch: 0.3517,
    r_ankle_roll: -0.0237}
- beat: 6.875
  pose: {head_pan: 0.0251, head_tilt: -0.1407, l_shoulder_pitch: 1.1501, l_shoulder_roll: 0.1223, l_elbow: 0.5012, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.4745, r_elbow: 1.2419, l_hip_yaw: -0.0568,
    l_hip_roll: -0.1036, l_hip_pitch: 0.3666, l_knee: 0.6438, l_ankle_pitch: 0.3264, l_ankle_roll: 0.0709, r_hip_yaw: -0.0522, r_hip_roll: -0.0084, r_hip_pitch: 0.4361, r_knee: 0.7237, r_ankle_pitch: 0.3366,
    r_ankle_roll: -0.0245}
- beat: 7
  pose: {head_pan: 0.0221, head_tilt: -0.1384, l_shoulder_pitch: 1.1537, l_shoulder_roll: 0.1253, l_elbow: 0.5006, r_shoulder_pitch: -0.0444, r_shoulder_roll: -0.4806, r_elbow: 1.2503, l_hip_yaw: -0.0274,
    l_hip_roll: -0.106, l_hip_pitch: 0.3733, l_knee: 0.6404, l_ankle_pitch: 0.3258, l_ankle_roll: 0.0723, r_hip_yaw: -0.0218, r_hip_roll: -0.0104, r_hip_pitch: 0.4535, r_knee: 0.7199, r_ankle_pitch: 0.3248,
    r_ankle_roll: -0.0234}
- beat: 7.125
  pose: {head_pan: 0.0203, head_tilt: -0.1339, l_shoulder_pitch: 1.1589, l_shoulder_roll: 0.12, l_elbow: 0.5043, r_shoulder_pitch: -0.0544, r_shoulder_roll: -0.4907, r_elbow: 1.2572, l_hip_yaw: -0.0052,
    l_hip_roll: -0.1113, l_hip_pitch: 0.3763, l_knee: 0.6364, l_ankle_pitch: 0.3252, l_ankle_roll: 0.0747, r_hip_yaw: 0.0011, r_hip_roll: -0.0157, r_hip_pitch: 0.4665, r_knee: 0.7195, r_ankle_pitch: 0.3177,
    r_ankle_roll: -0.0211}
- beat: 7.25
  pose: {head_pan: 0.0191, head_tilt: -0.1286, l_shoulder_pitch: 1.1639, l_shoulder_roll: 0.11, l_elbow: 0.5087, r_shoulder_pitch: -0.0624, r_shoulder_roll: -0.4984, r_elbow: 1.2613, l_hip_yaw: 0.008, l_hip_roll: -0.1167,
    l_hip_pitch: 0.3772, l_knee: 0.6327, l_ankle_pitch: 0.3243, l_ankle_roll: 0.077, r_hip_yaw: 0.0145, r_hip_roll: -0.0213, r_hip_pitch: 0.4749, r_knee: 0.7209, r_ankle_pitch: 0.3144, r_ankle_roll: -0.0187}
- beat: 7.375
  pose: {head_pan: 0.0183, head_tilt: -0.1258, l_shoulder_pitch: 1.1648, l_shoulder_roll: 0.0989, l_elbow: 0.5124, r_shoulder_pitch: -0.0658, r_shoulder_roll: -0.4978, r_elbow: 1.2601, l_hip_yaw: 0.0101,
    l_hip_roll: -0.1204, l_hip_pitch: 0.3762, l_knee: 0.6304, l_ankle_pitch: 0.3235, l_ankle_roll: 0.0785, r_hip_yaw: 0.0167, r_hip_roll: -0.025, r_hip_pitch: 0.4771, r_knee: 0.7235, r_ankle_pitch: 0.3151,
    r_ankle_roll: -0.0171}
- beat: 7.5
  pose: {head_pan: 0.0172, head_tilt: -0.1259, l_shoulder_pitch: 1.1615, l_shoulder_roll: 0.0902, l_elbow: 0.5147, r_shoulder_pitch: -0.0637, r_shoulder_roll: -0.4907, r_elbow: 1.2549, l_hip_yaw: 0.0053,
    l_hip_roll: -0.1223, l_hip_pitch: 0.3746, l_knee: 0.6292, l_ankle_pitch: 0.3225, l_ankle_roll: 0.0791, r_hip_yaw: 0.0118, r_hip_roll: -0.027, r_hip_pitch: 0.4758, r_knee: 0.7261, r_ankle_pitch: 0.3178,
    r_ankle_roll: -0.0165}
- beat: 7.625
  pose: {head_pan: 0.0151, head_tilt: -0.1275, l_shoulder_pitch: 1.1551, l_shoulder_roll: 0.0858, l_elbow: 0.5152, r_shoulder_pitch: -0.057, r_shoulder_roll: -0.4816, r_elbow: 1.2512, l_hip_yaw: -0.0034,
    l_hip_roll: -0.1227, l_hip_pitch: 0.3731, l_knee: 0.6289, l_ankle_pitch: 0.3217, l_ankle_roll: 0.0791, r_hip_yaw: 0.0029, r_hip_roll: -0.0273, r_hip_pitch: 0.4723, r_knee: 0.7283, r_ankle_pitch: 0.3214,
    r_ankle_roll: -0.0165}
- beat: 7.75
  pose: {head_pan: 0.0123, head_tilt: -0.1284, l_shoulder_pitch: 1.1496, l_shoulder_roll: 0.0839, l_elbow: 0.5158, r_shoulder_pitch: -0.0522, r_shoulder_roll: -0.4746, r_elbow: 1.2544, l_hip_yaw: -0.0128,
    l_hip_roll: -0.1214, l_hip_pitch: 0.3716, l_knee: 0.6299, l_ankle_pitch: 0.3215, l_ankle_roll: 0.0784, r_hip_yaw: -0.0067, r_hip_roll: -0.026, r_hip_pitch: 0.4674, r_knee: 0.7293, r_ankle_pitch: 0.3247,
    r_ankle_roll: -0.0172}
- beat: 7.875
  pose: {head_pan: 0.0114, head_tilt: -0.129, l_shoulder_pitch: 1.1499, l_shoulder_roll: 0.0829, l_elbow: 0.5167, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.4715, r_elbow: 1.2608, l_hip_yaw: -0.0207,
    l_hip_roll: -0.1188, l_hip_pitch: 0.3711, l_knee: 0.6317, l_ankle_pitch: 0.3218, l_ankle_roll: 0.0774, r_hip_yaw: -0.0149, r_hip_roll: -0.0234, r_hip_pitch: 0.4628, r_knee: 0.7288, r_ankle_pitch: 0.3268,
    r_ankle_roll: -0.0182}
- beat: 8
  pose: {head_pan: 0.0138, head_tilt: -0.1315, l_shoulder_pitch: 1.1557, l_shoulder_roll: 0.0831, l_elbow: 0.5167, r_shoulder_pitch: -0.0477, r_shoulder_roll: -0.4703, r_elbow: 1.2637, l_hip_yaw: -0.0247,
    l_hip_roll: -0.1161, l_hip_pitch: 0.372, l_knee: 0.6334, l_ankle_pitch: 0.322, l_ankle_roll: 0.0764, r_hip_yaw: -0.0189, r_hip_roll: -0.0206, r_hip_pitch: 0.4606, r_knee: 0.7272, r_ankle_pitch: 0.3269,
    r_ankle_roll: -0.0193}
- beat: 8.125
  pose: {head_pan: 0.0187, head_tilt: -0.1372, l_shoulder_pitch: 1.1647, l_shoulder_roll: 0.086, l_elbow: 0.5144, r_shoulder_pitch: -0.044, r_shoulder_roll: -0.4701, r_elbow: 1.2646, l_hip_yaw: -0.0211,
    l_hip_roll: -0.1133, l_hip_pitch: 0.3744, l_knee: 0.635, l_ankle_pitch: 0.3226, l_ankle_roll: 0.0755, r_hip_yaw: -0.0152, r_hip_roll: -0.0177, r_hip_pitch: 0.4617, r_knee: 0.7239, r_ankle_pitch: 0.3238,
    r_ankle_roll: -0.0202}
- beat: 8.25
  pose: {head_pan: 0.0228, head_tilt: -0.1449, l_shoulder_pitch: 1.1739, l_shoulder_roll: 0.0912, l_elbow: 0.5095, r_shoulder_pitch: -0.0408, r_shoulder_roll: -0.4712, r_elbow: 1.268, l_hip_yaw: -0.0094,
    l_hip_roll: -0.1103, l_hip_pitch: 0.3775, l_knee: 0.637, l_ankle_pitch: 0.3242, l_ankle_roll: 0.0746, r_hip_yaw: -0.0032, r_hip_roll: -0.0148, r_hip_pitch: 0.4656, r_knee: 0.7191, r_ankle_pitch: 0.3178,
    r_ankle_roll: -0.0212}
- beat: 8.375
  pose: {head_pan: 0.0237, head_tilt: -0.1526, l_shoulder_pitch: 1.1815, l_shoulder_roll: 0.0985, l_elbow: 0.5038, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.4723, r_elbow: 1.2726, l_hip_yaw: 0.0113,
    l_hip_roll: -0.1067, l_hip_pitch: 0.3811, l_knee: 0.64, l_ankle_pitch: 0.3275, l_ankle_roll: 0.0736, r_hip_yaw: 0.0179, r_hip_roll: -0.0112, r_hip_pitch: 0.4717, r_knee: 0.7121, r_ankle_pitch: 0.3087,
    r_ankle_roll: -0.0222}
- beat: 8.5
  pose: {head_pan: 0.0216, head_tilt: -0.1584, l_shoulder_pitch: 1.1858, l_shoulder_roll: 0.1061, l_elbow: 0.5022, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.4683, r_elbow: 1.2736, l_hip_yaw: 0.0379,
    l_hip_roll: -0.1015, l_hip_pitch: 0.3858, l_knee: 0.6445, l_ankle_pitch: 0.3323, l_ankle_roll: 0.072, r_hip_yaw: 0.0449, r_hip_roll: -0.0063, r_hip_pitch: 0.4788, r_knee: 0.7027, r_ankle_pitch: 0.297,
    r_ankle_roll: -0.0235}
- beat: 8.625
  pose: {head_pan: 0.018, head_tilt: -0.1609, l_shoulder_pitch: 1.1816, l_shoulder_roll: 0.1107, l_elbow: 0.5076, r_shoulder_pitch: -0.0487, r_shoulder_roll: -0.4581, r_elbow: 1.2713, l_hip_yaw: 0.0663,
    l_hip_roll: -0.0959, l_hip_pitch: 0.3903, l_knee: 0.6497, l_ankle_pitch: 0.338, l_ankle_roll: 0.0701, r_hip_yaw: 0.0737, r_hip_roll: -0.0012, r_hip_pitch: 0.4857, r_knee: 0.6924, r_ankle_pitch: 0.285,
    r_ankle_roll: -0.0249}
- beat: 8.75
  pose: {head_pan: 0.0148, head_tilt: -0.1584, l_shoulder_pitch: 1.1659, l_shoulder_roll: 0.1113, l_elbow: 0.5154, r_shoulder_pitch: -0.0761, r_shoulder_roll: -0.4505, r_elbow: 1.2713, l_hip_yaw: 0.0937,
    l_hip_roll: -0.0927, l_hip_pitch: 0.3921, l_knee: 0.6535, l_ankle_pitch: 0.344, l_ankle_roll: 0.0691, r_hip_yaw: 0.1015, r_hip_roll: 0.0012, r_hip_pitch: 0.4914, r_knee: 0.6849, r_ankle_pitch: 0.2757,
    r_ankle_roll: -0.0252}
- beat: 8.875
  pose: {head_pan: 0.012, head_tilt: -0.1504, l_shoulder_pitch: 1.145, l_shoulder_roll: 0.1115, l_elbow: 0.5199, r_shoulder_pitch: -0.1101, r_shoulder_roll: -0.4506, r_elbow: 1.2742, l_hip_yaw: 0.1194,
    l_hip_roll: -0.0917, l_hip_pitch: 0.3903, l_knee: 0.6561, l_ankle_pitch: 0.3503, l_ankle_roll: 0.0686, r_hip_yaw: 0.1272, r_hip_roll: 0.0013, r_hip_pitch: 0.4952, r_knee: 0.6804, r_ankle_pitch: 0.2694,
    r_ankle_roll: -0.0246}
- beat: 9
  pose: {head_pan: 0.0086, head_tilt: -0.1398, l_shoulder_pitch: 1.128, l_shoulder_roll: 0.1142, l_elbow: 0.5199, r_shoulder_pitch: -0.1413, r_shoulder_roll: -0.4542, r_elbow: 1.277, l_hip_yaw: 0.1415,
    l_hip_roll: -0.0895, l_hip_pitch: 0.3846, l_knee: 0.6596, l_ankle_pitch: 0.3579, l_ankle_roll: 0.0678, r_hip_yaw: 0.1491, r_hip_roll: 0.0024, r_hip_pitch: 0.4942, r_knee: 0.6779, r_ankle_pitch: 0.2664,
    r_ankle_roll: -0.0244}
- beat: 9.125
  pose: {head_pan: 0.0045, head_tilt: -0.1308, l_shoulder_pitch: 1.1183, l_shoulder_roll: 0.1173, l_elbow: 0.518, r_shoulder_pitch: -0.1673, r_shoulder_roll: -0.4595, r_elbow: 1.279, l_hip_yaw: 0.1575,
    l_hip_roll: -0.0869, l_hip_pitch: 0.3731, l_knee: 0.6633, l_ankle_pitch: 0.3666, l_ankle_roll: 0.0668, r_hip_yaw: 0.1644, r_hip_roll: 0.0044, r_hip_pitch: 0.4868, r_knee: 0.6791, r_ankle_pitch: 0.2684,
    r_ankle_roll: -0.0247}
- beat: 9.25
  pose: {head_pan: 0.0006, head_tilt: -0.1254, l_shoulder_pitch: 1.1153, l_shoulder_roll: 0.1199, l_elbow: 0.5176, r_shoulder_pitch: -0.1845, r_shoulder_roll: -0.4692, r_elbow: 1.2798, l_hip_yaw: 0.1657,
    l_hip_roll: -0.0866, l_hip_pitch: 0.3547, l_knee: 0.6649, l_ankle_pitch: 0.375, l_ankle_roll: 0.0668, r_hip_yaw: 0.1716, r_hip_roll: 0.0044, r_hip_pitch: 0.4739, r_knee: 0.6864, r_ankle_pitch: 0.277,
    r_ankle_roll: -0.0244}
- beat: 9.375
  pose: {head_pan: -0.003, head_tilt: -0.1231, l_shoulder_pitch: 1.1159, l_shoulder_roll: 0.1235, l_elbow: 0.5183, r_shoulder_pitch: -0.1906, r_shoulder_roll: -0.4804, r_elbow: 1.2789, l_hip_yaw: 0.1682,
    l_hip_roll: -0.0886, l_hip_pitch: 0.3333, l_knee: 0.6648, l_ankle_pitch: 0.3822, l_ankle_roll: 0.0675, r_hip_yaw: 0.1728, r_hip_roll: 0.0024, r_hip_pitch: 0.4587, r_knee: 0.6975, r_ankle_pitch: 0.2892,
    r_ankle_roll: -0.0237}
- beat: 9.5
  pose: {head_pan: -0.0057, head_tilt: -0.1234, l_shoulder_pitch: 1.119, l_shoulder_roll: 0.1289, l_elbow: 0.5159, r_shoulder_pitch: -0.1865, r_shoulder_roll: -0.485, r_elbow: 1.2772, l_hip_yaw: 0.1653,
    l_hip_roll: -0.0904, l_hip_pitch: 0.3137, l_knee: 0.6647, l_ankle_pitch: 0.388, l_ankle_roll: 0.0681, r_hip_yaw: 0.1686, r_hip_roll: 0.0009, r_hip_pitch: 0.4434, r_knee: 0.7084, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0233}
- beat: 9.625
  pose: {head_pan: -0.0057, head_tilt: -0.1247, l_shoulder_pitch: 1.1232, l_shoulder_roll: 0.1351, l_elbow: 0.5098, r_shoulder_pitch: -0.1765, r_shoulder_roll: -0.48, r_elbow: 1.2744, l_hip_yaw: 0.1583,
    l_hip_roll: -0.0909, l_hip_pitch: 0.2999, l_knee: 0.6652, l_ankle_pitch: 0.3917, l_ankle_roll: 0.0681, r_hip_yaw: 0.1608, r_hip_roll: 0.001, r_hip_pitch: 0.4306, r_knee: 0.7162, r_ankle_pitch: 0.3119,
    r_ankle_roll: -0.0238}
- beat: 9.75
  pose: {head_pan: -0.0023, head_tilt: -0.1251, l_shoulder_pitch: 1.1294, l_shoulder_roll: 0.1415, l_elbow: 0.5026, r_shoulder_pitch: -0.1578, r_shoulder_roll: -0.4678, r_elbow: 1.2675, l_hip_yaw: 0.1489,
    l_hip_roll: -0.0912, l_hip_pitch: 0.2973, l_knee: 0.6652, l_ankle_pitch: 0.3909, l_ankle_roll: 0.068, r_hip_yaw: 0.151, r_hip_roll: 0.0012, r_hip_pitch: 0.4259, r_knee: 0.7189, r_ankle_pitch: 0.3159,
    r_ankle_roll: -0.0244}
- beat: 9.875
  pose: {head_pan: 0.0018, head_tilt: -0.1239, l_shoulder_pitch: 1.137, l_shoulder_roll: 0.1465, l_elbow: 0.4978, r_shoulder_pitch: -0.1345, r_shoulder_roll: -0.4556, r_elbow: 1.2597, l_hip_yaw: 0.1398,
    l_hip_roll: -0.092, l_hip_pitch: 0.304, l_knee: 0.6641, l_ankle_pitch: 0.3864, l_ankle_roll: 0.0681, r_hip_yaw: 0.1422, r_hip_roll: 0.0008, r_hip_pitch: 0.4294, r_knee: 0.7176, r_ankle_pitch: 0.3144,
    r_ankle_roll: -0.0248}
- beat: 10
  pose: {head_pan: 0.0039, head_tilt: -0.1212, l_shoulder_pitch: 1.1406, l_shoulder_roll: 0.1458, l_elbow: 0.4979, r_shoulder_pitch: -0.1154, r_shoulder_roll: -0.4459, r_elbow: 1.2566, l_hip_yaw: 0.1314,
    l_hip_roll: -0.0927, l_hip_pitch: 0.3161, l_knee: 0.6625, l_ankle_pitch: 0.3801, l_ankle_roll: 0.0682, r_hip_yaw: 0.1345, r_hip_roll: 0.0005, r_hip_pitch: 0.4375, r_knee: 0.7136, r_ankle_pitch: 0.3097,
    r_ankle_roll: -0.025}
- beat: 10.125
  pose: {head_pan: 0.0045, head_tilt: -0.1176, l_shoulder_pitch: 1.1377, l_shoulder_roll: 0.1379, l_elbow: 0.5029, r_shoulder_pitch: -0.1035, r_shoulder_roll: -0.4398, r_elbow: 1.2554, l_hip_yaw: 0.1224,
    l_hip_roll: -0.0945, l_hip_pitch: 0.3271, l_knee: 0.6601, l_ankle_pitch: 0.3737, l_ankle_roll: 0.0689, r_hip_yaw: 0.1262, r_hip_roll: -0.0011, r_hip_pitch: 0.4454, r_knee: 0.7108, r_ankle_pitch: 0.306,
    r_ankle_roll: -0.0246}
- beat: 10.25
  pose: {head_pan: 0.0052, head_tilt: -0.1133, l_shoulder_pitch: 1.129, l_shoulder_roll: 0.1258, l_elbow: 0.5121, r_shoulder_pitch: -0.0967, r_shoulder_roll: -0.4406, r_elbow: 1.2527, l_hip_yaw: 0.1134,
    l_hip_roll: -0.1004, l_hip_pitch: 0.3333, l_knee: 0.6551, l_ankle_pitch: 0.3673, l_ankle_roll: 0.0711, r_hip_yaw: 0.1177, r_hip_roll: -0.0067, r_hip_pitch: 0.4521, r_knee: 0.7128, r_ankle_pitch: 0.306,
    r_ankle_roll: -0.0226}
- beat: 10.375
  pose: {head_pan: 0.0059, head_tilt: -0.1088, l_shoulder_pitch: 1.1193, l_shoulder_roll: 0.1155, l_elbow: 0.519, r_shoulder_pitch: -0.0889, r_shoulder_roll: -0.4477, r_elbow: 1.2503, l_hip_yaw: 0.107,
    l_hip_roll: -0.1092, l_hip_pitch: 0.3349, l_knee: 0.6486, l_ankle_pitch: 0.3617, l_ankle_roll: 0.0743, r_hip_yaw: 0.1115, r_hip_roll: -0.0154, r_hip_pitch: 0.4577, r_knee: 0.7185, r_ankle_pitch: 0.3085,
    r_ankle_roll: -0.0195}
- beat: 10.5
  pose: {head_pan: 0.0042, head_tilt: -0.1056, l_shoulder_pitch: 1.1139, l_shoulder_roll: 0.1121, l_elbow: 0.5156, r_shoulder_pitch: -0.0713, r_shoulder_roll: -0.4581, r_elbow: 1.2491, l_hip_yaw: 0.1072,
    l_hip_roll: -0.118, l_hip_pitch: 0.3335, l_knee: 0.6427, l_ankle_pitch: 0.3581, l_ankle_roll: 0.0775, r_hip_yaw: 0.1118, r_hip_roll: -0.0244, r_hip_pitch: 0.4626, r_knee: 0.7248, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0162}
- beat: 10.625
  pose: {head_pan: -0.0002, head_tilt: -0.1053, l_shoulder_pitch: 1.1147, l_shoulder_roll: 0.1177, l_elbow: 0.5022, r_shoulder_pitch: -0.0433, r_shoulder_roll: -0.4646, r_elbow: 1.2486, l_hip_yaw: 0.1162,
    l_hip_roll: -0.124, l_hip_pitch: 0.3317, l_knee: 0.6392, l_ankle_pitch: 0.3571, l_ankle_roll: 0.0795, r_hip_yaw: 0.1208, r_hip_roll: -0.031, r_hip_pitch: 0.4677, r_knee: 0.7286, r_ankle_pitch: 0.31,
    r_ankle_roll: -0.0137}
- beat: 10.75
  pose: {head_pan: -0.0048, head_tilt: -0.1072, l_shoulder_pitch: 1.1205, l_shoulder_roll: 0.1296, l_elbow: 0.4866, r_shoulder_pitch: -0.0179, r_shoulder_roll: -0.459, r_elbow: 1.2501, l_hip_yaw: 0.1324,
    l_hip_roll: -0.1253, l_hip_pitch: 0.3322, l_knee: 0.6389, l_ankle_pitch: 0.3583, l_ankle_roll: 0.0796, r_hip_yaw: 0.1371, r_hip_roll: -0.0331, r_hip_pitch: 0.4736, r_knee: 0.7272, r_ankle_pitch: 0.3048,
    r_ankle_roll: -0.0127}
- beat: 10.875
  pose: {head_pan: -0.0067, head_tilt: -0.1088, l_shoulder_pitch: 1.1261, l_shoulder_roll: 0.1405, l_elbow: 0.4779, r_shoulder_pitch: -0.0119, r_shoulder_roll: -0.4411, r_elbow: 1.251, l_hip_yaw: 0.1505,
    l_hip_roll: -0.1233, l_hip_pitch: 0.3359, l_knee: 0.6404, l_ankle_pitch: 0.3602, l_ankle_roll: 0.0784, r_hip_yaw: 0.1556, r_hip_roll: -0.032, r_hip_pitch: 0.4803, r_knee: 0.7218, r_ankle_pitch: 0.2968,
    r_ankle_roll: -0.013}
- beat: 11
  pose: {head_pan: -0.0056, head_tilt: -0.1088, l_shoulder_pitch: 1.1262, l_shoulder_roll: 0.1455, l_elbow: 0.4768, r_shoulder_pitch: -0.0286, r_shoulder_roll: -0.4227, r_elbow: 1.2501, l_hip_yaw: 0.1674,
    l_hip_roll: -0.1224, l_hip_pitch: 0.3396, l_knee: 0.641, l_ankle_pitch: 0.3618, l_ankle_roll: 0.0776, r_hip_yaw: 0.1728, r_hip_roll: -0.0321, r_hip_pitch: 0.4873, r_knee: 0.7169, r_ankle_pitch: 0.2896,
    r_ankle_roll: -0.0129}
- beat: 11.125
  pose: {head_pan: -0.0047, head_tilt: -0.1066, l_shoulder_pitch: 1.1226, l_shoulder_roll: 0.1467, l_elbow: 0.4789, r_shoulder_pitch: -0.053, r_shoulder_roll: -0.4147, r_elbow: 1.2499, l_hip_yaw: 0.1834,
    l_hip_roll: -0.1238, l_hip_pitch: 0.3429, l_knee: 0.6403, l_ankle_pitch: 0.3627, l_ankle_roll: 0.0777, r_hip_yaw: 0.1892, r_hip_roll: -0.0347, r_hip_pitch: 0.4951, r_knee: 0.7136, r_ankle_pitch: 0.2834,
    r_ankle_roll: -0.0117}
- beat: 11.25
  pose: {head_pan: -0.0062, head_tilt: -0.104, l_shoulder_pitch: 1.1218, l_shoulder_roll: 0.148, l_elbow: 0.4824, r_shoulder_pitch: -0.0713, r_shoulder_roll: -0.4135, r_elbow: 1.2516, l_hip_yaw: 0.1969,
    l_hip_roll: -0.1244, l_hip_pitch: 0.3481, l_knee: 0.6403, l_ankle_pitch: 0.3631, l_ankle_roll: 0.0776, r_hip_yaw: 0.2032, r_hip_roll: -0.0362, r_hip_pitch: 0.5029, r_knee: 0.709, r_ankle_pitch: 0.2765,
    r_ankle_roll: -0.0108}
- beat: 11.375
  pose: {head_pan: -0.0087, head_tilt: -0.1039, l_shoulder_pitch: 1.1249, l_shoulder_roll: 0.1485, l_elbow: 0.4872, r_shoulder_pitch: -0.0833, r_shoulder_roll: -0.4134, r_elbow: 1.2548, l_hip_yaw: 0.2041,
    l_hip_roll: -0.1219, l_hip_pitch: 0.3535, l_knee: 0.6421, l_ankle_pitch: 0.3637, l_ankle_roll: 0.0767, r_hip_yaw: 0.2107, r_hip_roll: -0.0343, r_hip_pitch: 0.5071, r_knee: 0.7033, r_ankle_pitch: 0.2708,
    r_ankle_roll: -0.0112}
- beat: 11.5
  pose: {head_pan: -0.0097, head_tilt: -0.1055, l_shoulder_pitch: 1.1262, l_shoulder_roll: 0.1467, l_elbow: 0.4925, r_shoulder_pitch: -0.0934, r_shoulder_roll: -0.4137, r_elbow: 1.2579, l_hip_yaw: 0.2034,
    l_hip_roll: -0.1175, l_hip_pitch: 0.3543, l_knee: 0.6451, l_ankle_pitch: 0.3654, l_ankle_roll: 0.0753, r_hip_yaw: 0.21, r_hip_roll: -0.0297, r_hip_pitch: 0.5045, r_knee: 0.7002, r_ankle_pitch: 0.2698,
    r_ankle_roll: -0.0128}
- beat: 11.625
  pose: {head_pan: -0.009, head_tilt: -0.1059, l_shoulder_pitch: 1.1217, l_shoulder_roll: 0.143, l_elbow: 0.4963, r_shoulder_pitch: -0.1017, r_shoulder_roll: -0.4154, r_elbow: 1.2595, l_hip_yaw: 0.1946,
    l_hip_roll: -0.1121, l_hip_pitch: 0.3482, l_knee: 0.6485, l_ankle_pitch: 0.3686, l_ankle_roll: 0.0737, r_hip_yaw: 0.2007, r_hip_roll: -0.0234, r_hip_pitch: 0.4939, r_knee: 0.7014, r_ankle_pitch: 0.2754,
    r_ankle_roll: -0.0151}
- beat: 11.75
  pose: {head_pan: -0.0086, head_tilt: -0.1044, l_shoulder_pitch: 1.1142, l_shoulder_roll: 0.1398, l_elbow: 0.4976, r_shoulder_pitch: -0.1061, r_shoulder_roll: -0.4183, r_elbow: 1.2611, l_hip_yaw: 0.1806,
    l_hip_roll: -0.1066, l_hip_pitch: 0.3379, l_knee: 0.6522, l_ankle_pitch: 0.3727, l_ankle_roll: 0.0722, r_hip_yaw: 0.1859, r_hip_roll: -0.0168, r_hip_pitch: 0.4785, r_knee: 0.7053, r_ankle_pitch: 0.2849,
    r_ankle_roll: -0.0178}
- beat: 11.875
  pose: {head_pan: -0.0098, head_tilt: -0.1029, l_shoulder_pitch: 1.1102, l_shoulder_roll: 0.1398, l_elbow: 0.4965, r_shoulder_pitch: -0.1015, r_shoulder_roll: -0.421, r_elbow: 1.2629, l_hip_yaw: 0.1631,
    l_hip_roll: -0.1013, l_hip_pitch: 0.3269, l_knee: 0.656, l_ankle_pitch: 0.3764, l_ankle_roll: 0.0706, r_hip_yaw: 0.1674, r_hip_roll: -0.0102, r_hip_pitch: 0.4614, r_knee: 0.7099, r_ankle_pitch: 0.2956,
    r_ankle_roll: -0.0206}
- beat: 12
  pose: {head_pan: -0.012, head_tilt: -0.1028, l_shoulder_pitch: 1.1132, l_shoulder_roll: 0.1425, l_elbow: 0.4943, r_shoulder_pitch: -0.088, r_shoulder_roll: -0.4207, r_elbow: 1.2631, l_hip_yaw: 0.1443,
    l_hip_roll: -0.0963, l_hip_pitch: 0.3195, l_knee: 0.6598, l_ankle_pitch: 0.3787, l_ankle_roll: 0.069, r_hip_yaw: 0.1478, r_hip_roll: -0.0039, r_hip_pitch: 0.4466, r_knee: 0.7128, r_ankle_pitch: 0.3044,
    r_ankle_roll: -0.0234}
- beat: 12.125
  pose: {head_pan: -0.0153, head_tilt: -0.1034, l_shoulder_pitch: 1.126, l_shoulder_roll: 0.1463, l_elbow: 0.4929, r_shoulder_pitch: -0.0644, r_shoulder_roll: -0.4161, r_elbow: 1.2589, l_hip_yaw: 0.1255,
    l_hip_roll: -0.0937, l_hip_pitch: 0.3209, l_knee: 0.6613, l_ankle_pitch: 0.3763, l_ankle_roll: 0.0682, r_hip_yaw: 0.1289, r_hip_roll: -0.0004, r_hip_pitch: 0.4407, r_knee: 0.7131, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0252}
- beat: 12.25
  pose: {head_pan: -0.0195, head_tilt: -0.1031, l_shoulder_pitch: 1.1445, l_shoulder_roll: 0.1506, l_elbow: 0.4944, r_shoulder_pitch: -0.0361, r_shoulder_roll: -0.4097, r_elbow: 1.2532, l_hip_yaw: 0.1088,
    l_hip_roll: -0.0947, l_hip_pitch: 0.3305, l_knee: 0.6593, l_ankle_pitch: 0.3693, l_ankle_roll: 0.0684, r_hip_yaw: 0.1126, r_hip_roll: -0.0007, r_hip_pitch: 0.4448, r_knee: 0.7118, r_ankle_pitch: 0.3073,
    r_ankle_roll: -0.0257}
- beat: 12.375
  pose: {head_pan: -0.024, head_tilt: -0.1019, l_shoulder_pitch: 1.1625, l_shoulder_roll: 0.1556, l_elbow: 0.4984, r_shoulder_pitch: -0.0121, r_shoulder_roll: -0.4004, r_elbow: 1.2519, l_hip_yaw: 0.0961,
    l_hip_roll: -0.0972, l_hip_pitch: 0.3454, l_knee: 0.6553, l_ankle_pitch: 0.3598, l_ankle_roll: 0.069, r_hip_yaw: 0.1008, r_hip_roll: -0.0029, r_hip_pitch: 0.456, r_knee: 0.7089, r_ankle_pitch: 0.3024,
    r_ankle_roll: -0.0254}
- beat: 12.5
  pose: {head_pan: -0.0277, head_tilt: -0.1012, l_shoulder_pitch: 1.1761, l_shoulder_roll: 0.1593, l_elbow: 0.5014, r_shoulder_pitch: 0.0039, r_shoulder_roll: -0.3893, r_elbow: 1.2536, l_hip_yaw: 0.0866,
    l_hip_roll: -0.0997, l_hip_pitch: 0.3606, l_knee: 0.651, l_ankle_pitch: 0.3505, l_ankle_roll: 0.0696, r_hip_yaw: 0.0923, r_hip_roll: -0.0052, r_hip_pitch: 0.4688, r_knee: 0.7056, r_ankle_pitch: 0.2966,
    r_ankle_roll: -0.0251}
- beat: 12.625
  pose: {head_pan: -0.0292, head_tilt: -0.1022, l_shoulder_pitch: 1.1838, l_shoulder_roll: 0.1608, l_elbow: 0.5043, r_shoulder_pitch: 0.0125, r_shoulder_roll: -0.3815, r_elbow: 1.2554, l_hip_yaw: 0.0803,
    l_hip_roll: -0.1037, l_hip_pitch: 0.3735, l_knee: 0.6458, l_ankle_pitch: 0.3419, l_ankle_roll: 0.0707, r_hip_yaw: 0.0868, r_hip_roll: -0.0092, r_hip_pitch: 0.4815, r_knee: 0.7039, r_ankle_pitch: 0.2917,
    r_ankle_roll: -0.024}
- beat: 12.75
  pose: {head_pan: -0.0288, head_tilt: -0.1051, l_shoulder_pitch: 1.1862, l_shoulder_roll: 0.1621, l_elbow: 0.5079, r_shoulder_pitch: 0.0173, r_shoulder_roll: -0.3797, r_elbow: 1.2571, l_hip_yaw: 0.077,
    l_hip_roll: -0.1089, l_hip_pitch: 0.3824, l_knee: 0.6403, l_ankle_pitch: 0.335, l_ankle_roll: 0.0723, r_hip_yaw: 0.0842, r_hip_roll: -0.0145, r_hip_pitch: 0.4925, r_knee: 0.7042, r_ankle_pitch: 0.2884,
    r_ankle_roll: -0.0223}
- beat: 12.875
  pose: {head_pan: -0.0279, head_tilt: -0.1091, l_shoulder_pitch: 1.1844, l_shoulder_roll: 0.1645, l_elbow: 0.509, r_shoulder_pitch: 0.0209, r_shoulder_roll: -0.3816, r_elbow: 1.2586, l_hip_yaw: 0.0773,
    l_hip_roll: -0.1131, l_hip_pitch: 0.3875, l_knee: 0.6364, l_ankle_pitch: 0.3308, l_ankle_roll: 0.0737, r_hip_yaw: 0.0851, r_hip_roll: -0.0189, r_hip_pitch: 0.5003, r_knee: 0.7048, r_ankle_pitch: 0.286,
    r_ankle_roll: -0.0209}
- beat: 13
  pose: {head_pan: -0.0282, head_tilt: -0.1128, l_shoulder_pitch: 1.1809, l_shoulder_roll: 0.1683, l_elbow: 0.5068, r_shoulder_pitch: 0.0245, r_shoulder_roll: -0.3819, r_elbow: 1.2583, l_hip_yaw: 0.0807,
    l_hip_roll: -0.1141, l_hip_pitch: 0.3913, l_knee: 0.6353, l_ankle_pitch: 0.3293, l_ankle_roll: 0.074, r_hip_yaw: 0.0888, r_hip_roll: -0.0201, r_hip_pitch: 0.5052, r_knee: 0.7034, r_ankle_pitch: 0.2829,
    r_ankle_roll: -0.0204}
- beat: 13.125
  pose: {head_pan: -0.0295, head_tilt: -0.115, l_shoulder_pitch: 1.1762, l_shoulder_roll: 0.1733, l_elbow: 0.504, r_shoulder_pitch: 0.0265, r_shoulder_roll: -0.3779, r_elbow: 1.2553, l_hip_yaw: 0.0852,
    l_hip_roll: -0.1116, l_hip_pitch: 0.3954, l_knee: 0.6369, l_ankle_pitch: 0.3295, l_ankle_roll: 0.073, r_hip_yaw: 0.0935, r_hip_roll: -0.0177, r_hip_pitch: 0.508, r_knee: 0.6992, r_ankle_pitch: 0.2787,
    r_ankle_roll: -0.0213}
- beat: 13.25
  pose: {head_pan: -0.0302, head_tilt: -0.1159, l_shoulder_pitch: 1.1685, l_shoulder_roll: 0.1782, l_elbow: 0.5026, r_shoulder_pitch: 0.0219, r_shoulder_roll: -0.3708, r_elbow: 1.2498, l_hip_yaw: 0.0889,
    l_hip_roll: -0.1072, l_hip_pitch: 0.3986, l_knee: 0.6398, l_ankle_pitch: 0.331, l_ankle_roll: 0.0714, r_hip_yaw: 0.0973, r_hip_roll: -0.0134, r_hip_pitch: 0.5085, r_knee: 0.6943, r_ankle_pitch: 0.2751,
    r_ankle_roll: -0.0229}
- beat: 13.375
  pose: {head_pan: -0.0301, head_tilt: -0.1161, l_shoulder_pitch: 1.1556, l_shoulder_roll: 0.1818, l_elbow: 0.501, r_shoulder_pitch: 0.0076, r_shoulder_roll: -0.3664, r_elbow: 1.2455, l_hip_yaw: 0.0921,
    l_hip_roll: -0.1047, l_hip_pitch: 0.3973, l_knee: 0.6419, l_ankle_pitch: 0.3335, l_ankle_roll: 0.0704, r_hip_yaw: 0.1005, r_hip_roll: -0.0109, r_hip_pitch: 0.5063, r_knee: 0.6927, r_ankle_pitch: 0.2747,
    r_ankle_roll: -0.0238}
- beat: 13.5
  pose: {head_pan: -0.0299, head_tilt: -0.115, l_shoulder_pitch: 1.141, l_shoulder_roll: 0.1842, l_elbow: 0.4977, r_shoulder_pitch: -0.0112, r_shoulder_roll: -0.3694, r_elbow: 1.2462, l_hip_yaw: 0.0971,
    l_hip_roll: -0.1062, l_hip_pitch: 0.3903, l_knee: 0.6418, l_ankle_pitch: 0.3368, l_ankle_roll: 0.0708, r_hip_yaw: 0.1051, r_hip_roll: -0.0126, r_hip_pitch: 0.5027, r_knee: 0.6957, r_ankle_pitch: 0.2779,
    r_ankle_roll: -0.0232}
- beat: 13.625
  pose: {head_pan: -0.0301, head_tilt: -0.1133, l_shoulder_pitch: 1.1316, l_shoulder_roll: 0.1871, l_elbow: 0.4941, r_shoulder_pitch: -0.0255, r_shoulder_roll: -0.3755, r_elbow: 1.2484, l_hip_yaw: 0.1059,
    l_hip_roll: -0.1093, l_hip_pitch: 0.3807, l_knee: 0.6413, l_ankle_pitch: 0.3409, l_ankle_roll: 0.0718, r_hip_yaw: 0.1134, r_hip_roll: -0.016, r_hip_pitch: 0.4987, r_knee: 0.7004, r_ankle_pitch: 0.2816,
    r_ankle_roll: -0.0218}
- beat: 13.75
  pose: {head_pan: -0.0281, head_tilt: -0.1117, l_shoulder_pitch: 1.1305, l_shoulder_roll: 0.1903, l_elbow: 0.4923, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.3772, r_elbow: 1.2491, l_hip_yaw: 0.1194,
    l_hip_roll: -0.1114, l_hip_pitch: 0.3711, l_knee: 0.6418, l_ankle_pitch: 0.3461, l_ankle_roll: 0.0725, r_hip_yaw: 0.1264, r_hip_roll: -0.0186, r_hip_pitch: 0.4953, r_knee: 0.7038, r_ankle_pitch: 0.2836,
    r_ankle_roll: -0.0206}
- beat: 13.875
  pose: {head_pan: -0.022, head_tilt: -0.1105, l_shoulder_pitch: 1.1341, l_shoulder_roll: 0.1913, l_elbow: 0.4931, r_shoulder_pitch: -0.0318, r_shoulder_roll: -0.3732, r_elbow: 1.2495, l_hip_yaw: 0.1367,
    l_hip_roll: -0.1128, l_hip_pitch: 0.3626, l_knee: 0.6427, l_ankle_pitch: 0.3516, l_ankle_roll: 0.0728, r_hip_yaw: 0.1433, r_hip_roll: -0.0208, r_hip_pitch: 0.4932, r_knee: 0.7059, r_ankle_pitch: 0.2836,
    r_ankle_roll: -0.0194}
- beat: 14
  pose: {head_pan: -0.012, head_tilt: -0.1105, l_shoulder_pitch: 1.1375, l_shoulder_roll: 0.188, l_elbow: 0.4969, r_shoulder_pitch: -0.0319, r_shoulder_roll: -0.3664, r_elbow: 1.25, l_hip_yaw: 0.1583, l_hip_roll: -0.1147,
    l_hip_pitch: 0.3546, l_knee: 0.6434, l_ankle_pitch: 0.3573, l_ankle_roll: 0.0733, r_hip_yaw: 0.1645, r_hip_roll: -0.0239, r_hip_pitch: 0.4932, r_knee: 0.7074, r_ankle_pitch: 0.2822, r_ankle_roll: -0.0177}
- beat: 14.125
  pose: {head_pan: -0.0014, head_tilt: -0.112, l_shoulder_pitch: 1.1379, l_shoulder_roll: 0.1816, l_elbow: 0.5025, r_shoulder_pitch: -0.0339, r_shoulder_roll: -0.362, r_elbow: 1.2502, l_hip_yaw: 0.1836,
    l_hip_roll: -0.1166, l_hip_pitch: 0.3461, l_knee: 0.6442, l_ankle_pitch: 0.3636, l_ankle_roll: 0.0738, r_hip_yaw: 0.1895, r_hip_roll: -0.0273, r_hip_pitch: 0.4938, r_knee: 0.7087, r_ankle_pitch: 0.28,
    r_ankle_roll: -0.0156}
- beat: 14.25
  pose: {head_pan: 0.0073, head_tilt: -0.1152, l_shoulder_pitch: 1.1357, l_shoulder_roll: 0.173, l_elbow: 0.5088, r_shoulder_pitch: -0.0389, r_shoulder_roll: -0.3636, r_elbow: 1.2512, l_hip_yaw: 0.213,
    l_hip_roll: -0.1172, l_hip_pitch: 0.3365, l_knee: 0.6458, l_ankle_pitch: 0.3715, l_ankle_roll: 0.0739, r_hip_yaw: 0.2185, r_hip_roll: -0.03, r_hip_pitch: 0.4939, r_knee: 0.7092, r_ankle_pitch: 0.2772,
    r_ankle_roll: -0.0134}
- beat: 14.375
  pose: {head_pan: 0.0135, head_tilt: -0.1192, l_shoulder_pitch: 1.1335, l_shoulder_roll: 0.1642, l_elbow: 0.5151, r_shoulder_pitch: -0.0461, r_shoulder_roll: -0.3705, r_elbow: 1.2536, l_hip_yaw: 0.2449,
    l_hip_roll: -0.116, l_hip_pitch: 0.3265, l_knee: 0.6485, l_ankle_pitch: 0.3806, l_ankle_roll: 0.0733, r_hip_yaw: 0.2498, r_hip_roll: -0.0314, r_hip_pitch: 0.4932, r_knee: 0.7088, r_ankle_pitch: 0.2738,
    r_ankle_roll: -0.0114}
- beat: 14.5
  pose: {head_pan: 0.017, head_tilt: -0.1235, l_shoulder_pitch: 1.1326, l_shoulder_roll: 0.1566, l_elbow: 0.5213, r_shoulder_pitch: -0.056, r_shoulder_roll: -0.3813, r_elbow: 1.2579, l_hip_yaw: 0.2776,
    l_hip_roll: -0.1121, l_hip_pitch: 0.3167, l_knee: 0.6527, l_ankle_pitch: 0.3907, l_ankle_roll: 0.0718, r_hip_yaw: 0.2821, r_hip_roll: -0.0303, r_hip_pitch: 0.4914, r_knee: 0.7068, r_ankle_pitch: 0.2698,
    r_ankle_roll: -0.01}
- beat: 14.625
  pose: {head_pan: 0.0196, head_tilt: -0.1275, l_shoulder_pitch: 1.1322, l_shoulder_roll: 0.1498, l_elbow: 0.5258, r_shoulder_pitch: -0.0692, r_shoulder_roll: -0.3911, r_elbow: 1.2636, l_hip_yaw: 0.3091,
    l_hip_roll: -0.1054, l_hip_pitch: 0.3073, l_knee: 0.658, l_ankle_pitch: 0.4013, l_ankle_roll: 0.0692, r_hip_yaw: 0.3131, r_hip_roll: -0.0267, r_hip_pitch: 0.4883, r_knee: 0.7037, r_ankle_pitch: 0.2657,
    r_ankle_roll: -0.0096}
- beat: 14.75
  pose: {head_pan: 0.0231, head_tilt: -0.1306, l_shoulder_pitch: 1.131, l_shoulder_roll: 0.1431, l_elbow: 0.5273, r_shoulder_pitch: -0.086, r_shoulder_roll: -0.3958, r_elbow: 1.2687, l_hip_yaw: 0.3369,
    l_hip_roll: -0.0966, l_hip_pitch: 0.2983, l_knee: 0.664, l_ankle_pitch: 0.4119, l_ankle_roll: 0.0657, r_hip_yaw: 0.3404, r_hip_roll: -0.0208, r_hip_pitch: 0.4838, r_knee: 0.7003, r_ankle_pitch: 0.2624,
    r_ankle_roll: -0.0101}
- beat: 14.875
  pose: {head_pan: 0.0279, head_tilt: -0.1329, l_shoulder_pitch: 1.1286, l_shoulder_roll: 0.1361, l_elbow: 0.5249, r_shoulder_pitch: -0.1029, r_shoulder_roll: -0.3966, r_elbow: 1.2708, l_hip_yaw: 0.3605,
    l_hip_roll: -0.088, l_hip_pitch: 0.2893, l_knee: 0.6691, l_ankle_pitch: 0.4214, l_ankle_roll: 0.0624, r_hip_yaw: 0.3635, r_hip_roll: -0.0149, r_hip_pitch: 0.4789, r_knee: 0.698, r_ankle_pitch: 0.2605,
    r_ankle_roll: -0.0108}
- beat: 15
  pose: {head_pan: 0.0328, head_tilt: -0.1339, l_shoulder_pitch: 1.124, l_shoulder_roll: 0.1294, l_elbow: 0.5141, r_shoulder_pitch: -0.115, r_shoulder_roll: -0.3965, r_elbow: 1.2682, l_hip_yaw: 0.3799,
    l_hip_roll: -0.0813, l_hip_pitch: 0.2803, l_knee: 0.6727, l_ankle_pitch: 0.4292, l_ankle_roll: 0.0596, r_hip_yaw: 0.3825, r_hip_roll: -0.0105, r_hip_pitch: 0.4742, r_knee: 0.6976, r_ankle_pitch: 0.2601,
    r_ankle_roll: -0.0113}
- beat: 15.125
  pose: {head_pan: 0.036, head_tilt: -0.1338, l_shoulder_pitch: 1.1154, l_shoulder_roll: 0.1242, l_elbow: 0.4968, r_shoulder_pitch: -0.1224, r_shoulder_roll: -0.3973, r_elbow: 1.2625, l_hip_yaw: 0.3957,
    l_hip_roll: -0.0761, l_hip_pitch: 0.2709, l_knee: 0.6748, l_ankle_pitch: 0.4358, l_ankle_roll: 0.0574, r_hip_yaw: 0.398, r_hip_roll: -0.0073, r_hip_pitch: 0.4696, r_knee: 0.6989, r_ankle_pitch: 0.2611,
    r_ankle_roll: -0.0114}
- beat: 15.25
  pose: {head_pan: 0.0365, head_tilt: -0.1325, l_shoulder_pitch: 1.1028, l_shoulder_roll: 0.1212, l_elbow: 0.4833, r_shoulder_pitch: -0.1285, r_shoulder_roll: -0.3992, r_elbow: 1.2566, l_hip_yaw: 0.4065,
    l_hip_roll: -0.0727, l_hip_pitch: 0.2623, l_knee: 0.6756, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0559, r_hip_yaw: 0.4083, r_hip_roll: -0.0053, r_hip_pitch: 0.4653, r_knee: 0.7014, r_ankle_pitch: 0.2634,
    r_ankle_roll: -0.0115}
- beat: 15.375
  pose: {head_pan: 0.0348, head_tilt: -0.1305, l_shoulder_pitch: 1.0903, l_shoulder_roll: 0.1185, l_elbow: 0.4805, r_shoulder_pitch: -0.135, r_shoulder_roll: -0.4025, r_elbow: 1.2529, l_hip_yaw: 0.41, l_hip_roll: -0.0717,
    l_hip_pitch: 0.256, l_knee: 0.6752, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0555, r_hip_yaw: 0.4116, r_hip_roll: -0.0047, r_hip_pitch: 0.4619, r_knee: 0.7044, r_ankle_pitch: 0.2664, r_ankle_roll: -0.0115}
- beat: 15.5
  pose: {head_pan: 0.0317, head_tilt: -0.1287, l_shoulder_pitch: 1.0827, l_shoulder_roll: 0.1137, l_elbow: 0.4852, r_shoulder_pitch: -0.1399, r_shoulder_roll: -0.4072, r_elbow: 1.2515, l_hip_yaw: 0.4046,
    l_hip_roll: -0.0733, l_hip_pitch: 0.2538, l_knee: 0.6739, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0564, r_hip_yaw: 0.4061, r_hip_roll: -0.0056, r_hip_pitch: 0.4599, r_knee: 0.7072, r_ankle_pitch: 0.2696,
    r_ankle_roll: -0.0114}
- beat: 15.625
  pose: {head_pan: 0.0278, head_tilt: -0.1275, l_shoulder_pitch: 1.0816, l_shoulder_roll: 0.108, l_elbow: 0.4923, r_shoulder_pitch: -0.1396, r_shoulder_roll: -0.4117, r_elbow: 1.2508, l_hip_yaw: 0.3894,
    l_hip_roll: -0.077, l_hip_pitch: 0.2564, l_knee: 0.6721, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0583, r_hip_yaw: 0.391, r_hip_roll: -0.0073, r_hip_pitch: 0.4593, r_knee: 0.7089, r_ankle_pitch: 0.2726,
    r_ankle_roll: -0.0115}
- beat: 15.75
  pose: {head_pan: 0.0233, head_tilt: -0.1268, l_shoulder_pitch: 1.0846, l_shoulder_roll: 0.1034, l_elbow: 0.4973, r_shoulder_pitch: -0.1339, r_shoulder_roll: -0.4136, r_elbow: 1.2502, l_hip_yaw: 0.3646,
    l_hip_roll: -0.0811, l_hip_pitch: 0.2639, l_knee: 0.6704, l_ankle_pitch: 0.4321, l_ankle_roll: 0.0606, r_hip_yaw: 0.3665, r_hip_roll: -0.0083, r_hip_pitch: 0.4594, r_knee: 0.709, r_ankle_pitch: 0.275,
    r_ankle_roll: -0.0122}
- beat: 15.875
  pose: {head_pan: 0.018, head_tilt: -0.1267, l_shoulder_pitch: 1.0889, l_shoulder_roll: 0.101, l_elbow: 0.4968, r_shoulder_pitch: -0.1235, r_shoulder_roll: -0.4119, r_elbow: 1.2484, l_hip_yaw: 0.3309,
    l_hip_roll: -0.0843, l_hip_pitch: 0.2757, l_knee: 0.6694, l_ankle_pitch: 0.4233, l_ankle_roll: 0.0627, r_hip_yaw: 0.3331, r_hip_roll: -0.0075, r_hip_pitch: 0.4595, r_knee: 0.7073, r_ankle_pitch: 0.2772,
    r_ankle_roll: -0.0141}
- beat: 16
  pose: {head_pan: 0.0122, head_tilt: -0.1267, l_shoulder_pitch: 1.092, l_shoulder_roll: 0.1002, l_elbow: 0.4925, r_shoulder_pitch: -0.1115, r_shoulder_roll: -0.4088, r_elbow: 1.2439, l_hip_yaw: 0.2952,
    l_hip_roll: -0.0862, l_hip_pitch: 0.2882, l_knee: 0.6689, l_ankle_pitch: 0.4143, l_ankle_roll: 0.0643, r_hip_yaw: 0.2979, r_hip_roll: -0.0055, r_hip_pitch: 0.4592, r_knee: 0.7051, r_ankle_pitch: 0.2794,
    r_ankle_roll: -0.0164}
