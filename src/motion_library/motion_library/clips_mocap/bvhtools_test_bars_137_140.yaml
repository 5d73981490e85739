# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_137_140
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 137-140, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0605, head_tilt: -0.1016, l_shoulder_pitch: 1.0551, l_shoulder_roll: 0.1009, l_elbow: 0.5158, r_shoulder_pitch: -0.0436, r_shoulder_roll: -0.4719, r_elbow: 1.3071, l_hip_yaw: 0.1227,
    l_hip_roll: -0.1336, l_hip_pitch: 0.2622, l_knee: 0.6421, l_ankle_pitch: 0.3821, l_ankle_roll: 0.0831, r_hip_yaw: 0.1229, r_hip_roll: -0.0405, r_hip_pitch: 0.4156, r_knee: 0.7649, r_ankle_pitch: 0.3516,
    r_ankle_roll: -0.01}
- beat: 0.125
  pose: {head_pan: -0.0593, head_tilt: -0.1015, l_shoulder_pitch: 1.0569, l_shoulder_roll: 0.1036, l_elbow: 0.5141, r_shoulder_pitch: -0.0429, r_shoulder_roll: -0.4676, r_elbow: 1.3052, l_hip_yaw: 0.1231,
    l_hip_roll: -0.1334, l_hip_pitch: 0.2622, l_knee: 0.6422, l_ankle_pitch: 0.3822, l_ankle_roll: 0.0829, r_hip_yaw: 0.1233, r_hip_roll: -0.0403, r_hip_pitch: 0.4156, r_knee: 0.7648, r_ankle_pitch: 0.3514,
    r_ankle_roll: -0.0102}
- beat: 0.25
  pose: {head_pan: -0.0579, head_tilt: -0.102, l_shoulder_pitch: 1.0598, l_shoulder_roll: 0.1102, l_elbow: 0.5107, r_shoulder_pitch: -0.0411, r_shoulder_roll: -0.4585, r_elbow: 1.305, l_hip_yaw: 0.1272,
    l_hip_roll: -0.1318, l_hip_pitch: 0.267, l_knee: 0.6425, l_ankle_pitch: 0.3813, l_ankle_roll: 0.0821, r_hip_yaw: 0.1277, r_hip_roll: -0.0389, r_hip_pitch: 0.4201, r_knee: 0.7615, r_ankle_pitch: 0.3471,
    r_ankle_roll: -0.0108}
- beat: 0.375
  pose: {head_pan: -0.0575, head_tilt: -0.1038, l_shoulder_pitch: 1.0658, l_shoulder_roll: 0.1247, l_elbow: 0.5057, r_shoulder_pitch: -0.0392, r_shoulder_roll: -0.4403, r_elbow: 1.3104, l_hip_yaw: 0.1403,
    l_hip_roll: -0.125, l_hip_pitch: 0.285, l_knee: 0.6444, l_ankle_pitch: 0.3784, l_ankle_roll: 0.0792, r_hip_yaw: 0.1421, r_hip_roll: -0.0328, r_hip_pitch: 0.4355, r_knee: 0.748, r_ankle_pitch: 0.3313,
    r_ankle_roll: -0.0131}
- beat: 0.5
  pose: {head_pan: -0.0577, head_tilt: -0.1068, l_shoulder_pitch: 1.0671, l_shoulder_roll: 0.1388, l_elbow: 0.5031, r_shoulder_pitch: -0.0502, r_shoulder_roll: -0.4217, r_elbow: 1.3197, l_hip_yaw: 0.162,
    l_hip_roll: -0.1156, l_hip_pitch: 0.3101, l_knee: 0.6478, l_ankle_pitch: 0.3755, l_ankle_roll: 0.0754, r_hip_yaw: 0.1654, r_hip_roll: -0.0245, r_hip_pitch: 0.4571, r_knee: 0.7277, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0158}
- beat: 0.625
  pose: {head_pan: -0.0595, head_tilt: -0.1051, l_shoulder_pitch: 1.0561, l_shoulder_roll: 0.1414, l_elbow: 0.5067, r_shoulder_pitch: -0.0736, r_shoulder_roll: -0.4149, r_elbow: 1.3251, l_hip_yaw: 0.1818,
    l_hip_roll: -0.1133, l_hip_pitch: 0.3227, l_knee: 0.6483, l_ankle_pitch: 0.3748, l_ankle_roll: 0.0742, r_hip_yaw: 0.1862, r_hip_roll: -0.0235, r_hip_pitch: 0.4716, r_knee: 0.7175, r_ankle_pitch: 0.2948,
    r_ankle_roll: -0.0157}
- beat: 0.75
  pose: {head_pan: -0.0635, head_tilt: -0.0995, l_shoulder_pitch: 1.0516, l_shoulder_roll: 0.1363, l_elbow: 0.5097, r_shoulder_pitch: -0.0849, r_shoulder_roll: -0.4167, r_elbow: 1.3279, l_hip_yaw: 0.1934,
    l_hip_roll: -0.1157, l_hip_pitch: 0.3225, l_knee: 0.6469, l_ankle_pitch: 0.3757, l_ankle_roll: 0.075, r_hip_yaw: 0.198, r_hip_roll: -0.0268, r_hip_pitch: 0.4762, r_knee: 0.7173, r_ankle_pitch: 0.2921,
    r_ankle_roll: -0.0141}
- beat: 0.875
  pose: {head_pan: -0.0661, head_tilt: -0.0957, l_shoulder_pitch: 1.0537, l_shoulder_roll: 0.1309, l_elbow: 0.5114, r_shoulder_pitch: -0.0861, r_shoulder_roll: -0.4203, r_elbow: 1.3303, l_hip_yaw: 0.1985,
    l_hip_roll: -0.1178, l_hip_pitch: 0.3183, l_knee: 0.6458, l_ankle_pitch: 0.377, l_ankle_roll: 0.0758, r_hip_yaw: 0.2028, r_hip_roll: -0.0293, r_hip_pitch: 0.4757, r_knee: 0.72, r_ankle_pitch: 0.2935,
    r_ankle_roll: -0.0129}
- beat: 1
  pose: {head_pan: -0.0674, head_tilt: -0.0939, l_shoulder_pitch: 1.0567, l_shoulder_roll: 0.127, l_elbow: 0.5122, r_shoulder_pitch: -0.0844, r_shoulder_roll: -0.423, r_elbow: 1.3319, l_hip_yaw: 0.2006,
    l_hip_roll: -0.1191, l_hip_pitch: 0.3143, l_knee: 0.6453, l_ankle_pitch: 0.3782, l_ankle_roll: 0.0763, r_hip_yaw: 0.2048, r_hip_roll: -0.0307, r_hip_pitch: 0.4738, r_knee: 0.7226, r_ankle_pitch: 0.2956,
    r_ankle_roll: -0.0122}
- beat: 1.125
  pose: {head_pan: -0.0685, head_tilt: -0.0924, l_shoulder_pitch: 1.0602, l_shoulder_roll: 0.123, l_elbow: 0.5129, r_shoulder_pitch: -0.0815, r_shoulder_roll: -0.4258, r_elbow: 1.3334, l_hip_yaw: 0.2024,
    l_hip_roll: -0.1203, l_hip_pitch: 0.3093, l_knee: 0.6449, l_ankle_pitch: 0.3797, l_ankle_roll: 0.0769, r_hip_yaw: 0.2063, r_hip_roll: -0.032, r_hip_pitch: 0.4712, r_knee: 0.7256, r_ankle_pitch: 0.2982,
    r_ankle_roll: -0.0115}
- beat: 1.25
  pose: {head_pan: -0.0696, head_tilt: -0.0912, l_shoulder_pitch: 1.0658, l_shoulder_roll: 0.1163, l_elbow: 0.5133, r_shoulder_pitch: -0.074, r_shoulder_roll: -0.4301, r_elbow: 1.3351, l_hip_yaw: 0.2049,
    l_hip_roll: -0.1216, l_hip_pitch: 0.2979, l_knee: 0.6448, l_ankle_pitch: 0.3834, l_ankle_roll: 0.0775, r_hip_yaw: 0.2081, r_hip_roll: -0.0334, r_hip_pitch: 0.4636, r_knee: 0.7319, r_ankle_pitch: 0.3046,
    r_ankle_roll: -0.0107}
- beat: 1.375
  pose: {head_pan: -0.07, head_tilt: -0.0924, l_shoulder_pitch: 1.0662, l_shoulder_roll: 0.1091, l_elbow: 0.5153, r_shoulder_pitch: -0.061, r_shoulder_roll: -0.4325, r_elbow: 1.3342, l_hip_yaw: 0.2085,
    l_hip_roll: -0.1213, l_hip_pitch: 0.273, l_knee: 0.6465, l_ankle_pitch: 0.3926, l_ankle_roll: 0.0777, r_hip_yaw: 0.2102, r_hip_roll: -0.0332, r_hip_pitch: 0.4447, r_knee: 0.7442, r_ankle_pitch: 0.3185,
    r_ankle_roll: -0.0105}
- beat: 1.5
  pose: {head_pan: -0.0679, head_tilt: -0.0963, l_shoulder_pitch: 1.0438, l_shoulder_roll: 0.1104, l_elbow: 0.5236, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.4219, r_elbow: 1.3243, l_hip_yaw: 0.2107,
    l_hip_roll: -0.1218, l_hip_pitch: 0.238, l_knee: 0.6479, l_ankle_pitch: 0.4049, l_ankle_roll: 0.0777, r_hip_yaw: 0.2102, r_hip_roll: -0.0335, r_hip_pitch: 0.418, r_knee: 0.7626, r_ankle_pitch: 0.3396,
    r_ankle_roll: -0.0106}
- beat: 1.625
  pose: {head_pan: -0.0666, head_tilt: -0.0978, l_shoulder_pitch: 1.0208, l_shoulder_roll: 0.1218, l_elbow: 0.5297, r_shoulder_pitch: -0.0409, r_shoulder_roll: -0.4016, r_elbow: 1.313, l_hip_yaw: 0.2026,
    l_hip_roll: -0.1291, l_hip_pitch: 0.2274, l_knee: 0.644, l_ankle_pitch: 0.4045, l_ankle_roll: 0.0796, r_hip_yaw: 0.2015, r_hip_roll: -0.0404, r_hip_pitch: 0.412, r_knee: 0.7741, r_ankle_pitch: 0.3501,
    r_ankle_roll: -0.0092}
- beat: 1.75
  pose: {head_pan: -0.0677, head_tilt: -0.0981, l_shoulder_pitch: 1.0233, l_shoulder_roll: 0.1305, l_elbow: 0.5263, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.3915, r_elbow: 1.3091, l_hip_yaw: 0.1844,
    l_hip_roll: -0.1361, l_hip_pitch: 0.2479, l_knee: 0.6384, l_ankle_pitch: 0.3918, l_ankle_roll: 0.0817, r_hip_yaw: 0.1846, r_hip_roll: -0.0465, r_hip_pitch: 0.4277, r_knee: 0.7705, r_ankle_pitch: 0.3441,
    r_ankle_roll: -0.008}
- beat: 1.875
  pose: {head_pan: -0.0686, head_tilt: -0.0991, l_shoulder_pitch: 1.033, l_shoulder_roll: 0.1338, l_elbow: 0.5229, r_shoulder_pitch: -0.018, r_shoulder_roll: -0.3936, r_elbow: 1.3089, l_hip_yaw: 0.1689,
    l_hip_roll: -0.1392, l_hip_pitch: 0.269, l_knee: 0.635, l_ankle_pitch: 0.3807, l_ankle_roll: 0.0827, r_hip_yaw: 0.1703, r_hip_roll: -0.0488, r_hip_pitch: 0.4422, r_knee: 0.7638, r_ankle_pitch: 0.3361,
    r_ankle_roll: -0.0076}
- beat: 2
  pose: {head_pan: -0.0687, head_tilt: -0.1, l_shoulder_pitch: 1.0394, l_shoulder_roll: 0.1352, l_elbow: 0.5213, r_shoulder_pitch: -0.0136, r_shoulder_roll: -0.3978, r_elbow: 1.3092, l_hip_yaw: 0.1592,
    l_hip_roll: -0.1403, l_hip_pitch: 0.2821, l_knee: 0.6332, l_ankle_pitch: 0.3741, l_ankle_roll: 0.0832, r_hip_yaw: 0.1613, r_hip_roll: -0.0495, r_hip_pitch: 0.4509, r_knee: 0.7592, r_ankle_pitch: 0.3311,
    r_ankle_roll: -0.0077}
- beat: 2.125
  pose: {head_pan: -0.0686, head_tilt: -0.101, l_shoulder_pitch: 1.0457, l_shoulder_roll: 0.1362, l_elbow: 0.5204, r_shoulder_pitch: -0.0105, r_shoulder_roll: -0.404, r_elbow: 1.3097, l_hip_yaw: 0.1496,
    l_hip_roll: -0.1408, l_hip_pitch: 0.2949, l_knee: 0.6317, l_ankle_pitch: 0.3677, l_ankle_roll: 0.0835, r_hip_yaw: 0.1524, r_hip_roll: -0.0496, r_hip_pitch: 0.459, r_knee: 0.7544, r_ankle_pitch: 0.3261,
    r_ankle_roll: -0.0078}
- beat: 2.25
  pose: {head_pan: -0.0676, head_tilt: -0.1019, l_shoulder_pitch: 1.0544, l_shoulder_roll: 0.1374, l_elbow: 0.5196, r_shoulder_pitch: -0.0098, r_shoulder_roll: -0.4161, r_elbow: 1.3108, l_hip_yaw: 0.1342,
    l_hip_roll: -0.1404, l_hip_pitch: 0.3141, l_knee: 0.6297, l_ankle_pitch: 0.3584, l_ankle_roll: 0.0835, r_hip_yaw: 0.1382, r_hip_roll: -0.0486, r_hip_pitch: 0.4705, r_knee: 0.7468, r_ankle_pitch: 0.3188,
    r_ankle_roll: -0.0084}
- beat: 2.375
  pose: {head_pan: -0.0666, head_tilt: -0.1002, l_shoulder_pitch: 1.0632, l_shoulder_roll: 0.1378, l_elbow: 0.5194, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.4335, r_elbow: 1.3127, l_hip_yaw: 0.1133,
    l_hip_roll: -0.1367, l_hip_pitch: 0.3378, l_knee: 0.6289, l_ankle_pitch: 0.3478, l_ankle_roll: 0.0826, r_hip_yaw: 0.1186, r_hip_roll: -0.0439, r_hip_pitch: 0.4823, r_knee: 0.7361, r_ankle_pitch: 0.31,
    r_ankle_roll: -0.0103}
- beat: 2.5
  pose: {head_pan: -0.0677, head_tilt: -0.0948, l_shoulder_pitch: 1.0721, l_shoulder_roll: 0.1359, l_elbow: 0.5207, r_shoulder_pitch: -0.0223, r_shoulder_roll: -0.4471, r_elbow: 1.314, l_hip_yaw: 0.0917,
    l_hip_roll: -0.1272, l_hip_pitch: 0.3596, l_knee: 0.6317, l_ankle_pitch: 0.34, l_ankle_roll: 0.0797, r_hip_yaw: 0.098, r_hip_roll: -0.0335, r_hip_pitch: 0.4886, r_knee: 0.723, r_ankle_pitch: 0.3017,
    r_ankle_roll: -0.0141}
- beat: 2.625
  pose: {head_pan: -0.0691, head_tilt: -0.0898, l_shoulder_pitch: 1.0834, l_shoulder_roll: 0.1305, l_elbow: 0.519, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.4524, r_elbow: 1.3144, l_hip_yaw: 0.0729,
    l_hip_roll: -0.1148, l_hip_pitch: 0.3737, l_knee: 0.6377, l_ankle_pitch: 0.337, l_ankle_roll: 0.0759, r_hip_yaw: 0.0798, r_hip_roll: -0.0204, r_hip_pitch: 0.4872, r_knee: 0.7113, r_ankle_pitch: 0.2966,
    r_ankle_roll: -0.0188}
- beat: 2.75
  pose: {head_pan: -0.0675, head_tilt: -0.0889, l_shoulder_pitch: 1.0885, l_shoulder_roll: 0.1245, l_elbow: 0.5126, r_shoulder_pitch: -0.0226, r_shoulder_roll: -0.4546, r_elbow: 1.3118, l_hip_yaw: 0.0598,
    l_hip_roll: -0.1056, l_hip_pitch: 0.3739, l_knee: 0.6439, l_ankle_pitch: 0.3393, l_ankle_roll: 0.073, r_hip_yaw: 0.0664, r_hip_roll: -0.0107, r_hip_pitch: 0.477, r_knee: 0.7068, r_ankle_pitch: 0.2986,
    r_ankle_roll: -0.0222}
- beat: 2.875
  pose: {head_pan: -0.065, head_tilt: -0.0892, l_shoulder_pitch: 1.0866, l_shoulder_roll: 0.1218, l_elbow: 0.508, r_shoulder_pitch: -0.0272, r_shoulder_roll: -0.4561, r_elbow: 1.3088, l_hip_yaw: 0.0541,
    l_hip_roll: -0.1017, l_hip_pitch: 0.3662, l_knee: 0.648, l_ankle_pitch: 0.3437, l_ankle_roll: 0.0717, r_hip_yaw: 0.06, r_hip_roll: -0.0064, r_hip_pitch: 0.4655, r_knee: 0.7079, r_ankle_pitch: 0.304,
    r_ankle_roll: -0.0237}
- beat: 3
  pose: {head_pan: -0.0633, head_tilt: -0.0892, l_shoulder_pitch: 1.084, l_shoulder_roll: 0.1208, l_elbow: 0.5058, r_shoulder_pitch: -0.0311, r_shoulder_roll: -0.4569, r_elbow: 1.3071, l_hip_yaw: 0.0518,
    l_hip_roll: -0.1, l_hip_pitch: 0.3594, l_knee: 0.6504, l_ankle_pitch: 0.3473, l_ankle_roll: 0.0712, r_hip_yaw: 0.0572, r_hip_roll: -0.0046, r_hip_pitch: 0.4574, r_knee: 0.7097, r_ankle_pitch: 0.3083,
    r_ankle_roll: -0.0244}
- beat: 3.125
  pose: {head_pan: -0.0617, head_tilt: -0.0885, l_shoulder_pitch: 1.0801, l_shoulder_roll: 0.1207, l_elbow: 0.505, r_shoulder_pitch: -0.0364, r_shoulder_roll: -0.4575, r_elbow: 1.3054, l_hip_yaw: 0.0511,
    l_hip_roll: -0.0993, l_hip_pitch: 0.3504, l_knee: 0.6525, l_ankle_pitch: 0.3516, l_ankle_roll: 0.0709, r_hip_yaw: 0.0558, r_hip_roll: -0.0038, r_hip_pitch: 0.4484, r_knee: 0.7127, r_ankle_pitch: 0.3136,
    r_ankle_roll: -0.0247}
- beat: 3.25
  pose: {head_pan: -0.0593, head_tilt: -0.087, l_shoulder_pitch: 1.0734, l_shoulder_roll: 0.1216, l_elbow: 0.5052, r_shoulder_pitch: -0.0448, r_shoulder_roll: -0.4574, r_elbow: 1.3013, l_hip_yaw: 0.0515,
    l_hip_roll: -0.0994, l_hip_pitch: 0.3342, l_knee: 0.6553, l_ankle_pitch: 0.3589, l_ankle_roll: 0.071, r_hip_yaw: 0.0551, r_hip_roll: -0.0037, r_hip_pitch: 0.4337, r_knee: 0.719, r_ankle_pitch: 0.3228,
    r_ankle_roll: -0.0248}
- beat: 3.375
  pose: {head_pan: -0.0559, head_tilt: -0.0862, l_shoulder_pitch: 1.0672, l_shoulder_roll: 0.1269, l_elbow: 0.5067, r_shoulder_pitch: -0.0504, r_shoulder_roll: -0.4529, r_elbow: 1.2903, l_hip_yaw: 0.0576,
    l_hip_roll: -0.1045, l_hip_pitch: 0.313, l_knee: 0.6552, l_ankle_pitch: 0.3665, l_ankle_roll: 0.0725, r_hip_yaw: 0.06, r_hip_roll: -0.009, r_hip_pitch: 0.4199, r_knee: 0.73, r_ankle_pitch: 0.3343, r_ankle_roll: -0.0231}
- beat: 3.5
  pose: {head_pan: -0.0533, head_tilt: -0.0932, l_shoulder_pitch: 1.0763, l_shoulder_roll: 0.1468, l_elbow: 0.5042, r_shoulder_pitch: -0.0387, r_shoulder_roll: -0.4418, r_elbow: 1.2835, l_hip_yaw: 0.0766,
    l_hip_roll: -0.1136, l_hip_pitch: 0.3073, l_knee: 0.6494, l_ankle_pitch: 0.3666, l_ankle_roll: 0.075, r_hip_yaw: 0.079, r_hip_roll: -0.0187, r_hip_pitch: 0.4274, r_knee: 0.7369, r_ankle_pitch: 0.3339,
    r_ankle_roll: -0.0199}
- beat: 3.625
  pose: {head_pan: -0.0536, head_tilt: -0.1053, l_shoulder_pitch: 1.0937, l_shoulder_roll: 0.1735, l_elbow: 0.4987, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.426, r_elbow: 1.2902, l_hip_yaw: 0.1048,
    l_hip_roll: -0.1172, l_hip_pitch: 0.3211, l_knee: 0.6444, l_ankle_pitch: 0.3621, l_ankle_roll: 0.0755, r_hip_yaw: 0.1084, r_hip_roll: -0.0235, r_hip_pitch: 0.4514, r_knee: 0.7312, r_ankle_pitch: 0.3184,
    r_ankle_roll: -0.0184}
- beat: 3.75
  pose: {head_pan: -0.0525, head_tilt: -0.1079, l_shoulder_pitch: 1.0937, l_shoulder_roll: 0.1835, l_elbow: 0.4993, r_shoulder_pitch: -0.0428, r_shoulder_roll: -0.4158, r_elbow: 1.2929, l_hip_yaw: 0.1243,
    l_hip_roll: -0.1193, l_hip_pitch: 0.3314, l_knee: 0.6415, l_ankle_pitch: 0.3596, l_ankle_roll: 0.0757, r_hip_yaw: 0.1289, r_hip_roll: -0.0266, r_hip_pitch: 0.4678, r_knee: 0.7259, r_ankle_pitch: 0.3072,
    r_ankle_roll: -0.0172}
- beat: 3.875
  pose: {head_pan: -0.0508, head_tilt: -0.1045, l_shoulder_pitch: 1.0877, l_shoulder_roll: 0.1831, l_elbow: 0.5023, r_shoulder_pitch: -0.0586, r_shoulder_roll: -0.4133, r_elbow: 1.2918, l_hip_yaw: 0.1329,
    l_hip_roll: -0.1207, l_hip_pitch: 0.3348, l_knee: 0.6401, l_ankle_pitch: 0.359, l_ankle_roll: 0.0761, r_hip_yaw: 0.1379, r_hip_roll: -0.0284, r_hip_pitch: 0.4742, r_knee: 0.724, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0164}
- beat: 4
  pose: {head_pan: -0.0494, head_tilt: -0.1014, l_shoulder_pitch: 1.0839, l_shoulder_roll: 0.181, l_elbow: 0.5043, r_shoulder_pitch: -0.0673, r_shoulder_roll: -0.4136, r_elbow: 1.2907, l_hip_yaw: 0.1367,
    l_hip_roll: -0.1214, l_hip_pitch: 0.3357, l_knee: 0.6395, l_ankle_pitch: 0.359, l_ankle_roll: 0.0763, r_hip_yaw: 0.1418, r_hip_roll: -0.0293, r_hip_pitch: 0.4765, r_knee: 0.7235, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0159}
- beat: 4.125
  pose: {head_pan: -0.0478, head_tilt: -0.0982, l_shoulder_pitch: 1.0811, l_shoulder_roll: 0.1778, l_elbow: 0.5062, r_shoulder_pitch: -0.0744, r_shoulder_roll: -0.4152, r_elbow: 1.29, l_hip_yaw: 0.1393,
    l_hip_roll: -0.1221, l_hip_pitch: 0.3359, l_knee: 0.6391, l_ankle_pitch: 0.3592, l_ankle_roll: 0.0766, r_hip_yaw: 0.1445, r_hip_roll: -0.0301, r_hip_pitch: 0.4778, r_knee: 0.7234, r_ankle_pitch: 0.3012,
    r_ankle_roll: -0.0155}
- beat: 4.25
  pose: {head_pan: -0.0445, head_tilt: -0.0932, l_shoulder_pitch: 1.0792, l_shoulder_roll: 0.1708, l_elbow: 0.5099, r_shoulder_pitch: -0.0833, r_shoulder_roll: -0.4199, r_elbow: 1.2905, l_hip_yaw: 0.1415,
    l_hip_roll: -0.123, l_hip_pitch: 0.3347, l_knee: 0.6387, l_ankle_pitch: 0.3598, l_ankle_roll: 0.0771, r_hip_yaw: 0.1467, r_hip_roll: -0.0312, r_hip_pitch: 0.4779, r_knee: 0.7241, r_ankle_pitch: 0.3015,
    r_ankle_roll: -0.0149}
- beat: 4.375
  pose: {head_pan: -0.0381, head_tilt: -0.0888, l_shoulder_pitch: 1.0843, l_shoulder_roll: 0.1579, l_elbow: 0.5176, r_shoulder_pitch: -0.0902, r_shoulder_roll: -0.4309, r_elbow: 1.2944, l_hip_yaw: 0.1395,
    l_hip_roll: -0.1239, l_hip_pitch: 0.3275, l_knee: 0.639, l_ankle_pitch: 0.3621, l_ankle_roll: 0.0778, r_hip_yaw: 0.1442, r_hip_roll: -0.032, r_hip_pitch: 0.4716, r_knee: 0.728, r_ankle_pitch: 0.3066,
    r_ankle_roll: -0.0143}
- beat: 4.5
  pose: {head_pan: -0.0302, head_tilt: -0.0885, l_shoulder_pitch: 1.0953, l_shoulder_roll: 0.1437, l_elbow: 0.5272, r_shoulder_pitch: -0.0941, r_shoulder_roll: -0.4431, r_elbow: 1.2938, l_hip_yaw: 0.1313,
    l_hip_roll: -0.121, l_hip_pitch: 0.3057, l_knee: 0.6438, l_ankle_pitch: 0.3711, l_ankle_roll: 0.0774, r_hip_yaw: 0.1343, r_hip_roll: -0.0284, r_hip_pitch: 0.4483, r_knee: 0.7367, r_ankle_pitch: 0.3212,
    r_ankle_roll: -0.0153}
- beat: 4.625
  pose: {head_pan: -0.0252, head_tilt: -0.0887, l_shoulder_pitch: 1.0987, l_shoulder_roll: 0.1365, l_elbow: 0.5391, r_shoulder_pitch: -0.1023, r_shoulder_roll: -0.4415, r_elbow: 1.2784, l_hip_yaw: 0.1192,
    l_hip_roll: -0.1148, l_hip_pitch: 0.2735, l_knee: 0.6523, l_ankle_pitch: 0.3856, l_ankle_roll: 0.0756, r_hip_yaw: 0.1199, r_hip_roll: -0.0212, r_hip_pitch: 0.4121, r_knee: 0.7477, r_ankle_pitch: 0.3424,
    r_ankle_roll: -0.018}
- beat: 4.75
  pose: {head_pan: -0.0242, head_tilt: -0.0883, l_shoulder_pitch: 1.0987, l_shoulder_roll: 0.1369, l_elbow: 0.5495, r_shoulder_pitch: -0.1047, r_shoulder_roll: -0.4336, r_elbow: 1.2562, l_hip_yaw: 0.1069,
    l_hip_roll: -0.1152, l_hip_pitch: 0.2552, l_knee: 0.6548, l_ankle_pitch: 0.3917, l_ankle_roll: 0.0757, r_hip_yaw: 0.1062, r_hip_roll: -0.021, r_hip_pitch: 0.392, r_knee: 0.7568, r_ankle_pitch: 0.3568,
    r_ankle_roll: -0.0185}
- beat: 4.875
  pose: {head_pan: -0.0254, head_tilt: -0.0885, l_shoulder_pitch: 1.1017, l_shoulder_roll: 0.1379, l_elbow: 0.5533, r_shoulder_pitch: -0.1015, r_shoulder_roll: -0.4308, r_elbow: 1.2418, l_hip_yaw: 0.0977,
    l_hip_roll: -0.1189, l_hip_pitch: 0.2519, l_knee: 0.6532, l_ankle_pitch: 0.3904, l_ankle_roll: 0.0769, r_hip_yaw: 0.0967, r_hip_roll: -0.0244, r_hip_pitch: 0.3885, r_knee: 0.7613, r_ankle_pitch: 0.362,
    r_ankle_roll: -0.0176}
- beat: 5
  pose: {head_pan: -0.0268, head_tilt: -0.0887, l_shoulder_pitch: 1.1059, l_shoulder_roll: 0.1376, l_elbow: 0.5546, r_shoulder_pitch: -0.0983, r_shoulder_roll: -0.4317, r_elbow: 1.2351, l_hip_yaw: 0.091,
    l_hip_roll: -0.1222, l_hip_pitch: 0.2545, l_knee: 0.6509, l_ankle_pitch: 0.3871, l_ankle_roll: 0.078, r_hip_yaw: 0.0902, r_hip_roll: -0.0276, r_hip_pitch: 0.3907, r_knee: 0.763, r_ankle_pitch: 0.3631,
    r_ankle_roll: -0.0166}
- beat: 5.125
  pose: {head_pan: -0.0284, head_tilt: -0.0891, l_shoulder_pitch: 1.1111, l_shoulder_roll: 0.1365, l_elbow: 0.5558, r_shoulder_pitch: -0.0947, r_shoulder_roll: -0.4341, r_elbow: 1.2295, l_hip_yaw: 0.0836,
    l_hip_roll: -0.1258, l_hip_pitch: 0.259, l_knee: 0.6481, l_ankle_pitch: 0.3828, l_ankle_roll: 0.0792, r_hip_yaw: 0.0831, r_hip_roll: -0.0311, r_hip_pitch: 0.3948, r_knee: 0.7642, r_ankle_pitch: 0.3633,
    r_ankle_roll: -0.0155}
- beat: 5.25
  pose: {head_pan: -0.0314, head_tilt: -0.0906, l_shoulder_pitch: 1.1224, l_shoulder_roll: 0.132, l_elbow: 0.5569, r_shoulder_pitch: -0.0878, r_shoulder_roll: -0.4431, r_elbow: 1.2229, l_hip_yaw: 0.069,
    l_hip_roll: -0.1327, l_hip_pitch: 0.2717, l_knee: 0.642, l_ankle_pitch: 0.3727, l_ankle_roll: 0.0817, r_hip_yaw: 0.0693, r_hip_roll: -0.0378, r_hip_pitch: 0.4061, r_knee: 0.7651, r_ankle_pitch: 0.3614,
    r_ankle_roll: -0.0132}
- beat: 5.375
  pose: {head_pan: -0.0355, head_tilt: -0.097, l_shoulder_pitch: 1.139, l_shoulder_roll: 0.1216, l_elbow: 0.5522, r_shoulder_pitch: -0.0775, r_shoulder_roll: -0.4636, r_elbow: 1.2151, l_hip_yaw: 0.0443,
    l_hip_roll: -0.1433, l_hip_pitch: 0.2951, l_knee: 0.6315, l_ankle_pitch: 0.355, l_ankle_roll: 0.0855, r_hip_yaw: 0.0461, r_hip_roll: -0.0484, r_hip_pitch: 0.427, r_knee: 0.7658, r_ankle_pitch: 0.3572,
    r_ankle_roll: -0.0095}
- beat: 5.5
  pose: {head_pan: -0.0389, head_tilt: -0.1071, l_shoulder_pitch: 1.1447, l_shoulder_roll: 0.1133, l_elbow: 0.5373, r_shoulder_pitch: -0.0773, r_shoulder_roll: -0.4838, r_elbow: 1.2132, l_hip_yaw: 0.0171,
    l_hip_roll: -0.1517, l_hip_pitch: 0.3163, l_knee: 0.622, l_ankle_pitch: 0.3385, l_ankle_roll: 0.0884, r_hip_yaw: 0.0202, r_hip_roll: -0.0569, r_hip_pitch: 0.4445, r_knee: 0.7668, r_ankle_pitch: 0.3547,
    r_ankle_roll: -0.0065}
- beat: 5.625
  pose: {head_pan: -0.0412, head_tilt: -0.1085, l_shoulder_pitch: 1.1419, l_shoulder_roll: 0.1123, l_elbow: 0.5297, r_shoulder_pitch: -0.0899, r_shoulder_roll: -0.4927, r_elbow: 1.2193, l_hip_yaw: -0.0089,
    l_hip_roll: -0.151, l_hip_pitch: 0.3273, l_knee: 0.6201, l_ankle_pitch: 0.3306, l_ankle_roll: 0.088, r_hip_yaw: -0.0053, r_hip_roll: -0.0561, r_hip_pitch: 0.4467, r_knee: 0.7653, r_ankle_pitch: 0.3561,
    r_ankle_roll: -0.007}
- beat: 5.75
  pose: {head_pan: -0.0392, head_tilt: -0.1049, l_shoulder_pitch: 1.1489, l_shoulder_roll: 0.1105, l_elbow: 0.5284, r_shoulder_pitch: -0.0984, r_shoulder_roll: -0.498, r_elbow: 1.2261, l_hip_yaw: -0.0354,
    l_hip_roll: -0.1453, l_hip_pitch: 0.3327, l_knee: 0.6229, l_ankle_pitch: 0.3274, l_ankle_roll: 0.0858, r_hip_yaw: -0.0319, r_hip_roll: -0.0505, r_hip_pitch: 0.4395, r_knee: 0.762, r_ankle_pitch: 0.3595,
    r_ankle_roll: -0.0091}
- beat: 5.875
  pose: {head_pan: -0.034, head_tilt: -0.1025, l_shoulder_pitch: 1.1597, l_shoulder_roll: 0.1076, l_elbow: 0.5288, r_shoulder_pitch: -0.1001, r_shoulder_roll: -0.502, r_elbow: 1.2316, l_hip_yaw: -0.0557,
    l_hip_roll: -0.1401, l_hip_pitch: 0.3359, l_knee: 0.626, l_ankle_pitch: 0.3258, l_ankle_roll: 0.0838, r_hip_yaw: -0.0524, r_hip_roll: -0.0455, r_hip_pitch: 0.4322, r_knee: 0.759, r_ankle_pitch: 0.3622,
    r_ankle_roll: -0.0109}
- beat: 6
  pose: {head_pan: -0.0288, head_tilt: -0.1019, l_shoulder_pitch: 1.1668, l_shoulder_roll: 0.1047, l_elbow: 0.5296, r_shoulder_pitch: -0.0996, r_shoulder_roll: -0.5044, r_elbow: 1.2345, l_hip_yaw: -0.0687,
    l_hip_roll: -0.1365, l_hip_pitch: 0.3374, l_knee: 0.6284, l_ankle_pitch: 0.3252, l_ankle_roll: 0.0824, r_hip_yaw: -0.0655, r_hip_roll: -0.0421, r_hip_pitch: 0.4268, r_knee: 0.757, r_ankle_pitch: 0.3642,
    r_ankle_roll: -0.012}
- beat: 6.125
  pose: {head_pan: -0.0224, head_tilt: -0.1021, l_shoulder_pitch: 1.1737, l_shoulder_roll: 0.1011, l_elbow: 0.5307, r_shoulder_pitch: -0.0984, r_shoulder_roll: -0.5066, r_elbow: 1.2369, l_hip_yaw: -0.0821,
    l_hip_roll: -0.1328, l_hip_pitch: 0.3386, l_knee: 0.6311, l_ankle_pitch: 0.3248, l_ankle_roll: 0.081, r_hip_yaw: -0.0791, r_hip_roll: -0.0386, r_hip_pitch: 0.4207, r_knee: 0.7549, r_ankle_pitch: 0.3663,
    r_ankle_roll: -0.0132}
- beat: 6.25
  pose: {head_pan: -0.0085, head_tilt: -0.1066, l_shoulder_pitch: 1.1797, l_shoulder_roll: 0.0933, l_elbow: 0.534, r_shoulder_pitch: -0.0942, r_shoulder_roll: -0.5094, r_elbow: 1.2367, l_hip_yaw: -0.1037,
    l_hip_roll: -0.1269, l_hip_pitch: 0.3379, l_knee: 0.6365, l_ankle_pitch: 0.3257, l_ankle_roll: 0.0787, r_hip_yaw: -0.1011, r_hip_roll: -0.0333, r_hip_pitch: 0.408, r_knee: 0.7521, r_ankle_pitch: 0.3711,
    r_ankle_roll: -0.015}
- beat: 6.375
  pose: {head_pan: 0.013, head_tilt: -0.1202, l_shoulder_pitch: 1.1753, l_shoulder_roll: 0.083, l_elbow: 0.5379, r_shoulder_pitch: -0.0831, r_shoulder_roll: -0.5085, r_elbow: 1.229, l_hip_yaw: -0.1283,
    l_hip_roll: -0.1204, l_hip_pitch: 0.3326, l_knee: 0.6444, l_ankle_pitch: 0.3293, l_ankle_roll: 0.0761, r_hip_yaw: -0.1267, r_hip_roll: -0.0274, r_hip_pitch: 0.3881, r_knee: 0.7496, r_ankle_pitch: 0.3788,
    r_ankle_roll: -0.0169}
- beat: 6.5
  pose: {head_pan: 0.0276, head_tilt: -0.1359, l_shoulder_pitch: 1.1575, l_shoulder_roll: 0.0854, l_elbow: 0.5307, r_shoulder_pitch: -0.0629, r_shoulder_roll: -0.4924, r_elbow: 1.2203, l_hip_yaw: -0.1306,
    l_hip_roll: -0.1139, l_hip_pitch: 0.3335, l_knee: 0.649, l_ankle_pitch: 0.3315, l_ankle_roll: 0.0736, r_hip_yaw: -0.1291, r_hip_roll: -0.021, r_hip_pitch: 0.3834, r_knee: 0.7449, r_ankle_pitch: 0.3773,
    r_ankle_roll: -0.0194}
- beat: 6.625
  pose: {head_pan: 0.0293, head_tilt: -0.1417, l_shoulder_pitch: 1.1484, l_shoulder_roll: 0.105, l_elbow: 0.5131, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.4767, r_elbow: 1.2273, l_hip_yaw: -0.1013,
    l_hip_roll: -0.1068, l_hip_pitch: 0.35, l_knee: 0.6473, l_ankle_pitch: 0.3286, l_ankle_roll: 0.0713, r_hip_yaw: -0.0983, r_hip_roll: -0.0127, r_hip_pitch: 0.4065, r_knee: 0.7344, r_ankle_pitch: 0.3589,
    r_ankle_roll: -0.0229}
- beat: 6.75
  pose: {head_pan: 0.0259, head_tilt: -0.1411, l_shoulder_pitch: 1.1495, l_shoulder_roll: 0.1205, l_elbow: 0.5022, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.4739, r_elbow: 1.2397, l_hip_yaw: -0.0643,
    l_hip_roll: -0.1036, l_hip_pitch: 0.3644, l_knee: 0.6445, l_ankle_pitch: 0.3266, l_ankle_roll: 0.0707, r_hip_yaw: -0.0599, r_hip_roll: -0.0085, r_hip_pitch: 0.4315, r_knee: 0.7251, r_ankle_pitch: 0.3399,
    r_ankle_roll: -0.0244}
- beat: 6.875
  pose: {head_pan: 0.0234, head_tilt: -0.1396, l_shoulder_pitch: 1.1519, l_shoulder_roll: 0.1248, l_elbow: 0.5003, r_shoulder_pitch: -0.0407, r_shoulder_roll: -0.4772, r_elbow: 1.2466, l_hip_yaw: -0.0405,
    l_hip_roll: -0.1045, l_hip_pitch: 0.3707, l_knee: 0.6421, l_ankle_pitch: 0.3261, l_ankle_roll: 0.0715, r_hip_yaw: -0.0352, r_hip_roll: -0.0091, r_hip_pitch: 0.4459, r_knee: 0.7213, r_ankle_pitch: 0.3298,
    r_ankle_roll: -0.0241}
- beat: 7
  pose: {head_pan: 0.0221, head_tilt: -0.1384, l_shoulder_pitch: 1.1537, l_shoulder_roll: 0.1253, l_elbow: 0.5006, r_shoulder_pitch: -0.0444, r_shoulder_roll: -0.4806, r_elbow: 1.2503, l_hip_yaw: -0.0274,
    l_hip_roll: -0.106, l_hip_pitch: 0.3733, l_knee: 0.6404, l_ankle_pitch: 0.3258, l_ankle_roll: 0.0723, r_hip_yaw: -0.0218, r_hip_roll: -0.0104, r_hip_pitch: 0.4535, r_knee: 0.7199, r_ankle_pitch: 0.3248,
    r_ankle_roll: -0.0234}
- beat: 7.125
  pose: {head_pan: 0.0212, head_tilt: -0.1366, l_shoulder_pitch: 1.1559, l_shoulder_roll: 0.1236, l_elbow: 0.502, r_shoulder_pitch: -0.0491, r_shoulder_roll: -0.4852, r_elbow: 1.2537, l_hip_yaw: -0.016,
    l_hip_roll: -0.1083, l_hip_pitch: 0.375, l_knee: 0.6386, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0733, r_hip_yaw: -0.0101, r_hip_roll: -0.0127, r_hip_pitch: 0.4601, r_knee: 0.7194, r_ankle_pitch: 0.321,
    r_ankle_roll: -0.0224}
- beat: 7.25
  pose: {head_pan: 0.0199, head_tilt: -0.1326, l_shoulder_pitch: 1.1602, l_shoulder_roll: 0.1181, l_elbow: 0.5053, r_shoulder_pitch: -0.0567, r_shoulder_roll: -0.4931, r_elbow: 1.2587, l_hip_yaw: -0.0008,
    l_hip_roll: -0.1126, l_hip_pitch: 0.3768, l_knee: 0.6354, l_ankle_pitch: 0.325, l_ankle_roll: 0.0753, r_hip_yaw: 0.0055, r_hip_roll: -0.0171, r_hip_pitch: 0.4692, r_knee: 0.7196, r_ankle_pitch: 0.3164,
    r_ankle_roll: -0.0205}
- beat: 7.375
  pose: {head_pan: 0.0188, head_tilt: -0.1269, l_shoulder_pitch: 1.1649, l_shoulder_roll: 0.1047, l_elbow: 0.5105, r_shoulder_pitch: -0.0646, r_shoulder_roll: -0.4991, r_elbow: 1.2613, l_hip_yaw: 0.01,
    l_hip_roll: -0.1187, l_hip_pitch: 0.3768, l_knee: 0.6315, l_ankle_pitch: 0.3239, l_ankle_roll: 0.0778, r_hip_yaw: 0.0166, r_hip_roll: -0.0233, r_hip_pitch: 0.4765, r_knee: 0.7221, r_ankle_pitch: 0.3144,
    r_ankle_roll: -0.0178}
- beat: 7.5
  pose: {head_pan: 0.0172, head_tilt: -0.1259, l_shoulder_pitch: 1.1615, l_shoulder_roll: 0.0902, l_elbow: 0.5147, r_shoulder_pitch: -0.0637, r_shoulder_roll: -0.4907, r_elbow: 1.2549, l_hip_yaw: 0.0053,
    l_hip_roll: -0.1223, l_hip_pitch: 0.3746, l_knee: 0.6292, l_ankle_pitch: 0.3225, l_ankle_roll: 0.0791, r_hip_yaw: 0.0118, r_hip_roll: -0.027, r_hip_pitch: 0.4758, r_knee: 0.7261, r_ankle_pitch: 0.3178,
    r_ankle_roll: -0.0165}
- beat: 7.625
  pose: {head_pan: 0.0136, head_tilt: -0.1282, l_shoulder_pitch: 1.1518, l_shoulder_roll: 0.0846, l_elbow: 0.5154, r_shoulder_pitch: -0.054, r_shoulder_roll: -0.4774, r_elbow: 1.252, l_hip_yaw: -0.0085,
    l_hip_roll: -0.1222, l_hip_pitch: 0.3723, l_knee: 0.6293, l_ankle_pitch: 0.3215, l_ankle_roll: 0.0788, r_hip_yaw: -0.0023, r_hip_roll: -0.0268, r_hip_pitch: 0.4698, r_knee: 0.729, r_ankle_pitch: 0.3232,
    r_ankle_roll: -0.0168}
- beat: 7.75
  pose: {head_pan: 0.0111, head_tilt: -0.1287, l_shoulder_pitch: 1.1491, l_shoulder_roll: 0.083, l_elbow: 0.5165, r_shoulder_pitch: -0.0508, r_shoulder_roll: -0.4719, r_elbow: 1.2596, l_hip_yaw: -0.0192,
    l_hip_roll: -0.1195, l_hip_pitch: 0.3711, l_knee: 0.6312, l_ankle_pitch: 0.3217, l_ankle_roll: 0.0776, r_hip_yaw: -0.0134, r_hip_roll: -0.024, r_hip_pitch: 0.4637, r_knee: 0.7291, r_ankle_pitch: 0.3265,
    r_ankle_roll: -0.018}
- beat: 7.875
  pose: {head_pan: 0.0122, head_tilt: -0.13, l_shoulder_pitch: 1.1524, l_shoulder_roll: 0.0828, l_elbow: 0.5168, r_shoulder_pitch: -0.0492, r_shoulder_roll: -0.4707, r_elbow: 1.263, l_hip_yaw: -0.0236,
    l_hip_roll: -0.1174, l_hip_pitch: 0.3714, l_knee: 0.6326, l_ankle_pitch: 0.3219, l_ankle_roll: 0.0769, r_hip_yaw: -0.0178, r_hip_roll: -0.0219, r_hip_pitch: 0.4612, r_knee: 0.7281, r_ankle_pitch: 0.3272,
    r_ankle_roll: -0.0188}
- beat: 8
  pose: {head_pan: 0.0138, head_tilt: -0.1315, l_shoulder_pitch: 1.1557, l_shoulder_roll: 0.0831, l_elbow: 0.5167, r_shoulder_pitch: -0.0477, r_shoulder_roll: -0.4703, r_elbow: 1.2637, l_hip_yaw: -0.0247,
    l_hip_roll: -0.1161, l_hip_pitch: 0.372, l_knee: 0.6334, l_ankle_pitch: 0.322, l_ankle_roll: 0.0764, r_hip_yaw: -0.0189, r_hip_roll: -0.0206, r_hip_pitch: 0.4606, r_knee: 0.7272, r_ankle_pitch: 0.3269,
    r_ankle_roll: -0.0193}
- beat: 8.125
  pose: {head_pan: 0.016, head_tilt: -0.1338, l_shoulder_pitch: 1.1597, l_shoulder_roll: 0.0842, l_elbow: 0.5159, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.4701, r_elbow: 1.264, l_hip_yaw: -0.0239,
    l_hip_roll: -0.1148, l_hip_pitch: 0.373, l_knee: 0.6341, l_ankle_pitch: 0.3222, l_ankle_roll: 0.076, r_hip_yaw: -0.0181, r_hip_roll: -0.0193, r_hip_pitch: 0.4608, r_knee: 0.7258, r_ankle_pitch: 0.3258,
    r_ankle_roll: -0.0197}
- beat: 8.25
  pose: {head_pan: 0.0199, head_tilt: -0.1389, l_shoulder_pitch: 1.167, l_shoulder_roll: 0.087, l_elbow: 0.5135, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.4702, r_elbow: 1.2651, l_hip_yaw: -0.0192,
    l_hip_roll: -0.1126, l_hip_pitch: 0.3751, l_knee: 0.6355, l_ankle_pitch: 0.3229, l_ankle_roll: 0.0753, r_hip_yaw: -0.0132, r_hip_roll: -0.0171, r_hip_pitch: 0.4624, r_knee: 0.7229, r_ankle_pitch: 0.3226,
    r_ankle_roll: -0.0205}
- beat: 8.375
  pose: {head_pan: 0.0236, head_tilt: -0.1486, l_shoulder_pitch: 1.1777, l_shoulder_roll: 0.0944, l_elbow: 0.5067, r_shoulder_pitch: -0.0394, r_shoulder_roll: -0.472, r_elbow: 1.2703, l_hip_yaw: -0.0007,
    l_hip_roll: -0.1088, l_hip_pitch: 0.3791, l_knee: 0.6383, l_ankle_pitch: 0.3256, l_ankle_roll: 0.0742, r_hip_yaw: 0.0056, r_hip_roll: -0.0132, r_hip_pitch: 0.4683, r_knee: 0.7161, r_ankle_pitch: 0.3139,
    r_ankle_roll: -0.0216}
- beat: 8.5
  pose: {head_pan: 0.0216, head_tilt: -0.1584, l_shoulder_pitch: 1.1858, l_shoulder_roll: 0.1061, l_elbow: 0.5022, r_shoulder_pitch: -0.0372, r_shoulder_roll: -0.4683, r_elbow: 1.2736, l_hip_yaw: 0.0379,
    l_hip_roll: -0.1015, l_hip_pitch: 0.3858, l_knee: 0.6445, l_ankle_pitch: 0.3323, l_ankle_roll: 0.072, r_hip_yaw: 0.0449, r_hip_roll: -0.0063, r_hip_pitch: 0.4788, r_knee: 0.7027, r_ankle_pitch: 0.297,
    r_ankle_roll: -0.0235}
- beat: 8.625
  pose: {head_pan: 0.0161, head_tilt: -0.1605, l_shoulder_pitch: 1.1747, l_shoulder_roll: 0.1115, l_elbow: 0.512, r_shoulder_pitch: -0.0613, r_shoulder_roll: -0.4527, r_elbow: 1.2706, l_hip_yaw: 0.0814,
    l_hip_roll: -0.0936, l_hip_pitch: 0.3919, l_knee: 0.6521, l_ankle_pitch: 0.3413, l_ankle_roll: 0.0693, r_hip_yaw: 0.089, r_hip_roll: 0.0007, r_hip_pitch: 0.489, r_knee: 0.6878, r_ankle_pitch: 0.2794,
    r_ankle_roll: -0.0253}
- beat: 8.75
  pose: {head_pan: 0.0127, head_tilt: -0.1527, l_shoulder_pitch: 1.1498, l_shoulder_roll: 0.1112, l_elbow: 0.5193, r_shoulder_pitch: -0.1021, r_shoulder_roll: -0.4501, r_elbow: 1.2735, l_hip_yaw: 0.1136,
    l_hip_roll: -0.0919, l_hip_pitch: 0.3911, l_knee: 0.6555, l_ankle_pitch: 0.3487, l_ankle_roll: 0.0688, r_hip_yaw: 0.1214, r_hip_roll: 0.0012, r_hip_pitch: 0.4947, r_knee: 0.6813, r_ankle_pitch: 0.2706,
    r_ankle_roll: -0.0247}
- beat: 8.875
  pose: {head_pan: 0.0103, head_tilt: -0.1447, l_shoulder_pitch: 1.1346, l_shoulder_roll: 0.1127, l_elbow: 0.5205, r_shoulder_pitch: -0.1278, r_shoulder_roll: -0.4524, r_elbow: 1.2759, l_hip_yaw: 0.1322,
    l_hip_roll: -0.0908, l_hip_pitch: 0.3881, l_knee: 0.6578, l_ankle_pitch: 0.3541, l_ankle_roll: 0.0683, r_hip_yaw: 0.14, r_hip_roll: 0.0015, r_hip_pitch: 0.4957, r_knee: 0.6787, r_ankle_pitch: 0.2671,
    r_ankle_roll: -0.0244}
- beat: 9
  pose: {head_pan: 0.0086, head_tilt: -0.1398, l_shoulder_pitch: 1.128, l_shoulder_roll: 0.1142, l_elbow: 0.5199, r_shoulder_pitch: -0.1413, r_shoulder_roll: -0.4542, r_elbow: 1.277, l_hip_yaw: 0.1415,
    l_hip_roll: -0.0895, l_hip_pitch: 0.3846, l_knee: 0.6596, l_ankle_pitch: 0.3579, l_ankle_roll: 0.0678, r_hip_yaw: 0.1491, r_hip_roll: 0.0024, r_hip_pitch: 0.4942, r_knee: 0.6779, r_ankle_pitch: 0.2664,
    r_ankle_roll: -0.0244}
- beat: 9.125
  pose: {head_pan: 0.0067, head_tilt: -0.1354, l_shoulder_pitch: 1.1227, l_shoulder_roll: 0.1157, l_elbow: 0.5191, r_shoulder_pitch: -0.1539, r_shoulder_roll: -0.4563, r_elbow: 1.278, l_hip_yaw: 0.1497,
    l_hip_roll: -0.0883, l_hip_pitch: 0.3801, l_knee: 0.6614, l_ankle_pitch: 0.3618, l_ankle_roll: 0.0673, r_hip_yaw: 0.157, r_hip_roll: 0.0033, r_hip_pitch: 0.4915, r_knee: 0.6779, r_ankle_pitch: 0.2666,
    r_ankle_roll: -0.0246}
- beat: 9.25
  pose: {head_pan: 0.0036, head_tilt: -0.1293, l_shoulder_pitch: 1.1173, l_shoulder_roll: 0.1179, l_elbow: 0.5177, r_shoulder_pitch: -0.1721, r_shoulder_roll: -0.4615, r_elbow: 1.2794, l_hip_yaw: 0.1599,
    l_hip_roll: -0.0866, l_hip_pitch: 0.3691, l_knee: 0.6639, l_ankle_pitch: 0.3686, l_ankle_roll: 0.0667, r_hip_yaw: 0.1666, r_hip_roll: 0.0046, r_hip_pitch: 0.484, r_knee: 0.6804, r_ankle_pitch: 0.2701,
    r_ankle_roll: -0.0247}
- beat: 9.375
  pose: {head_pan: -0.0011, head_tilt: -0.124, l_shoulder_pitch: 1.1152, l_shoulder_roll: 0.1213, l_elbow: 0.5179, r_shoulder_pitch: -0.1886, r_shoulder_roll: -0.4744, r_elbow: 1.2796, l_hip_yaw: 0.1675,
    l_hip_roll: -0.0874, l_hip_pitch: 0.345, l_knee: 0.665, l_ankle_pitch: 0.3785, l_ankle_roll: 0.067, r_hip_yaw: 0.1728, r_hip_roll: 0.0036, r_hip_pitch: 0.4671, r_knee: 0.6912, r_ankle_pitch: 0.2823,
    r_ankle_roll: -0.0241}
- beat: 9.5
  pose: {head_pan: -0.0057, head_tilt: -0.1234, l_shoulder_pitch: 1.119, l_shoulder_roll: 0.1289, l_elbow: 0.5159, r_shoulder_pitch: -0.1865, r_shoulder_roll: -0.485, r_elbow: 1.2772, l_hip_yaw: 0.1653,
    l_hip_roll: -0.0904, l_hip_pitch: 0.3137, l_knee: 0.6647, l_ankle_pitch: 0.388, l_ankle_roll: 0.0681, r_hip_yaw: 0.1686, r_hip_roll: 0.0009, r_hip_pitch: 0.4434, r_knee: 0.7084, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0233}
- beat: 9.625
  pose: {head_pan: -0.0041, head_tilt: -0.1251, l_shoulder_pitch: 1.1262, l_shoulder_roll: 0.1386, l_elbow: 0.5057, r_shoulder_pitch: -0.1673, r_shoulder_roll: -0.4736, r_elbow: 1.2711, l_hip_yaw: 0.1533,
    l_hip_roll: -0.091, l_hip_pitch: 0.297, l_knee: 0.6654, l_ankle_pitch: 0.3919, l_ankle_roll: 0.0681, r_hip_yaw: 0.1554, r_hip_roll: 0.0012, r_hip_pitch: 0.4268, r_knee: 0.7183, r_ankle_pitch: 0.3149,
    r_ankle_roll: -0.0242}
- beat: 9.75
  pose: {head_pan: 0.0008, head_tilt: -0.1243, l_shoulder_pitch: 1.1352, l_shoulder_roll: 0.1455, l_elbow: 0.4987, r_shoulder_pitch: -0.1401, r_shoulder_roll: -0.4584, r_elbow: 1.2614, l_hip_yaw: 0.1419,
    l_hip_roll: -0.0918, l_hip_pitch: 0.3019, l_knee: 0.6644, l_ankle_pitch: 0.3877, l_ankle_roll: 0.0681, r_hip_yaw: 0.1442, r_hip_roll: 0.001, r_hip_pitch: 0.4281, r_knee: 0.7181, r_ankle_pitch: 0.3151,
    r_ankle_roll: -0.0247}
- beat: 9.875
  pose: {head_pan: 0.0032, head_tilt: -0.1226, l_shoulder_pitch: 1.1398, l_shoulder_roll: 0.147, l_elbow: 0.4972, r_shoulder_pitch: -0.1232, r_shoulder_roll: -0.4501, r_elbow: 1.2575, l_hip_yaw: 0.1353,
    l_hip_roll: -0.0924, l_hip_pitch: 0.3105, l_knee: 0.6632, l_ankle_pitch: 0.3831, l_ankle_roll: 0.0681, r_hip_yaw: 0.1381, r_hip_roll: 0.0007, r_hip_pitch: 0.4337, r_knee: 0.7154, r_ankle_pitch: 0.3119,
    r_ankle_roll: -0.0249}
- beat: 10
  pose: {head_pan: 0.0039, head_tilt: -0.1212, l_shoulder_pitch: 1.1406, l_shoulder_roll: 0.1458, l_elbow: 0.4979, r_shoulder_pitch: -0.1154, r_shoulder_roll: -0.4459, r_elbow: 1.2566, l_hip_yaw: 0.1314,
    l_hip_roll: -0.0927, l_hip_pitch: 0.3161, l_knee: 0.6625, l_ankle_pitch: 0.3801, l_ankle_roll: 0.0682, r_hip_yaw: 0.1345, r_hip_roll: 0.0005, r_hip_pitch: 0.4375, r_knee: 0.7136, r_ankle_pitch: 0.3097,
    r_ankle_roll: -0.025}
- beat: 10.125
  pose: {head_pan: 0.0043, head_tilt: -0.1196, l_shoulder_pitch: 1.1403, l_shoulder_roll: 0.1432, l_elbow: 0.4994, r_shoulder_pitch: -0.1089, r_shoulder_roll: -0.4424, r_elbow: 1.2561, l_hip_yaw: 0.1273,
    l_hip_roll: -0.0932, l_hip_pitch: 0.3216, l_knee: 0.6616, l_ankle_pitch: 0.3772, l_ankle_roll: 0.0684, r_hip_yaw: 0.1308, r_hip_roll: 0.0001, r_hip_pitch: 0.4413, r_knee: 0.7119, r_ankle_pitch: 0.3076,
    r_ankle_roll: -0.0249}
- beat: 10.25
  pose: {head_pan: 0.0046, head_tilt: -0.1166, l_shoulder_pitch: 1.1359, l_shoulder_roll: 0.1352, l_elbow: 0.5049, r_shoulder_pitch: -0.1017, r_shoulder_roll: -0.4395, r_elbow: 1.2549, l_hip_yaw: 0.1202,
    l_hip_roll: -0.0956, l_hip_pitch: 0.3289, l_knee: 0.6591, l_ankle_pitch: 0.3722, l_ankle_roll: 0.0694, r_hip_yaw: 0.1241, r_hip_roll: -0.0021, r_hip_pitch: 0.447, r_knee: 0.711, r_ankle_pitch: 0.3057,
    r_ankle_roll: -0.0242}
- beat: 10.375
  pose: {head_pan: 0.0057, head_tilt: -0.1113, l_shoulder_pitch: 1.1244, l_shoulder_roll: 0.1205, l_elbow: 0.5162, r_shoulder_pitch: -0.0938, r_shoulder_roll: -0.443, r_elbow: 1.2514, l_hip_yaw: 0.1098,
    l_hip_roll: -0.1041, l_hip_pitch: 0.3347, l_knee: 0.6522, l_ankle_pitch: 0.3645, l_ankle_roll: 0.0725, r_hip_yaw: 0.1142, r_hip_roll: -0.0104, r_hip_pitch: 0.4548, r_knee: 0.715, r_ankle_pitch: 0.3069,
    r_ankle_roll: -0.0213}
- beat: 10.5
  pose: {head_pan: 0.0042, head_tilt: -0.1056, l_shoulder_pitch: 1.1139, l_shoulder_roll: 0.1121, l_elbow: 0.5156, r_shoulder_pitch: -0.0713, r_shoulder_roll: -0.4581, r_elbow: 1.2491, l_hip_yaw: 0.1072,
    l_hip_roll: -0.118, l_hip_pitch: 0.3335, l_knee: 0.6427, l_ankle_pitch: 0.3581, l_ankle_roll: 0.0775, r_hip_yaw: 0.1118, r_hip_roll: -0.0244, r_hip_pitch: 0.4626, r_knee: 0.7248, r_ankle_pitch: 0.3107,
    r_ankle_roll: -0.0162}
- beat: 10.625
  pose: {head_pan: -0.0029, head_tilt: -0.1062, l_shoulder_pitch: 1.1175, l_shoulder_roll: 0.1238, l_elbow: 0.4933, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.4631, r_elbow: 1.2493, l_hip_yaw: 0.1245,
    l_hip_roll: -0.1252, l_hip_pitch: 0.3316, l_knee: 0.6388, l_ankle_pitch: 0.3576, l_ankle_roll: 0.0798, r_hip_yaw: 0.1291, r_hip_roll: -0.0326, r_hip_pitch: 0.4708, r_knee: 0.7284, r_ankle_pitch: 0.3076,
    r_ankle_roll: -0.013}
- beat: 10.75
  pose: {head_pan: -0.0065, head_tilt: -0.1085, l_shoulder_pitch: 1.1251, l_shoulder_roll: 0.1383, l_elbow: 0.4791, r_shoulder_pitch: -0.0112, r_shoulder_roll: -0.446, r_elbow: 1.251, l_hip_yaw: 0.1463,
    l_hip_roll: -0.1239, l_hip_pitch: 0.3349, l_knee: 0.64, l_ankle_pitch: 0.3597, l_ankle_roll: 0.0787, r_hip_yaw: 0.1513, r_hip_roll: -0.0323, r_hip_pitch: 0.4786, r_knee: 0.7232, r_ankle_pitch: 0.2987,
    r_ankle_roll: -0.0129}
- beat: 10.875
  pose: {head_pan: -0.0063, head_tilt: -0.109, l_shoulder_pitch: 1.1268, l_shoulder_roll: 0.1438, l_elbow: 0.4768, r_shoulder_pitch: -0.0191, r_shoulder_roll: -0.4304, r_elbow: 1.2506, l_hip_yaw: 0.1598,
    l_hip_roll: -0.1225, l_hip_pitch: 0.338, l_knee: 0.6409, l_ankle_pitch: 0.3611, l_ankle_roll: 0.0778, r_hip_yaw: 0.165, r_hip_roll: -0.0317, r_hip_pitch: 0.4841, r_knee: 0.7189, r_ankle_pitch: 0.2927,
    r_ankle_roll: -0.0131}
- beat: 11
  pose: {head_pan: -0.0056, head_tilt: -0.1088, l_shoulder_pitch: 1.1262, l_shoulder_roll: 0.1455, l_elbow: 0.4768, r_shoulder_pitch: -0.0286, r_shoulder_roll: -0.4227, r_elbow: 1.2501, l_hip_yaw: 0.1674,
    l_hip_roll: -0.1224, l_hip_pitch: 0.3396, l_knee: 0.641, l_ankle_pitch: 0.3618, l_ankle_roll: 0.0776, r_hip_yaw: 0.1728, r_hip_roll: -0.0321, r_hip_pitch: 0.4873, r_knee: 0.7169, r_ankle_pitch: 0.2896,
    r_ankle_roll: -0.0129}
- beat: 11.125
  pose: {head_pan: -0.0048, head_tilt: -0.1081, l_shoulder_pitch: 1.1245, l_shoulder_roll: 0.1462, l_elbow: 0.4776, r_shoulder_pitch: -0.0402, r_shoulder_roll: -0.4174, r_elbow: 1.2498, l_hip_yaw: 0.1749,
    l_hip_roll: -0.1229, l_hip_pitch: 0.341, l_knee: 0.6407, l_ankle_pitch: 0.3623, l_ankle_roll: 0.0776, r_hip_yaw: 0.1805, r_hip_roll: -0.0331, r_hip_pitch: 0.4908, r_knee: 0.7154, r_ankle_pitch: 0.2868,
    r_ankle_roll: -0.0124}
- beat: 11.25
  pose: {head_pan: -0.0047, head_tilt: -0.1059, l_shoulder_pitch: 1.1218, l_shoulder_roll: 0.147, l_elbow: 0.4795, r_shoulder_pitch: -0.0583, r_shoulder_roll: -0.4138, r_elbow: 1.2501, l_hip_yaw: 0.187,
    l_hip_roll: -0.1242, l_hip_pitch: 0.3438, l_knee: 0.6401, l_ankle_pitch: 0.3629, l_ankle_roll: 0.0778, r_hip_yaw: 0.1929, r_hip_roll: -0.0353, r_hip_pitch: 0.497, r_knee: 0.7128, r_ankle_pitch: 0.2819,
    r_ankle_roll: -0.0114}
- beat: 11.375
  pose: {head_pan: -0.0075, head_tilt: -0.1035, l_shoulder_pitch: 1.1231, l_shoulder_roll: 0.1486, l_elbow: 0.4845, r_shoulder_pitch: -0.0773, r_shoulder_roll: -0.4135, r_elbow: 1.253, l_hip_yaw: 0.2013,
    l_hip_roll: -0.1236, l_hip_pitch: 0.351, l_knee: 0.6409, l_ankle_pitch: 0.3632, l_ankle_roll: 0.0773, r_hip_yaw: 0.2077, r_hip_roll: -0.0358, r_hip_pitch: 0.5056, r_knee: 0.7062, r_ankle_pitch: 0.2734,
    r_ankle_roll: -0.0108}
- beat: 11.5
  pose: {head_pan: -0.0097, head_tilt: -0.1055, l_shoulder_pitch: 1.1262, l_shoulder_roll: 0.1467, l_elbow: 0.4925, r_shoulder_pitch: -0.0934, r_shoulder_roll: -0.4137, r_elbow: 1.2579, l_hip_yaw: 0.2034,
    l_hip_roll: -0.1175, l_hip_pitch: 0.3543, l_knee: 0.6451, l_ankle_pitch: 0.3654, l_ankle_roll: 0.0753, r_hip_yaw: 0.21, r_hip_roll: -0.0297, r_hip_pitch: 0.5045, r_knee: 0.7002, r_ankle_pitch: 0.2698,
    r_ankle_roll: -0.0128}
- beat: 11.625
  pose: {head_pan: -0.0087, head_tilt: -0.1053, l_shoulder_pitch: 1.1178, l_shoulder_roll: 0.1412, l_elbow: 0.4973, r_shoulder_pitch: -0.1047, r_shoulder_roll: -0.4169, r_elbow: 1.2603, l_hip_yaw: 0.1875,
    l_hip_roll: -0.1091, l_hip_pitch: 0.3429, l_knee: 0.6505, l_ankle_pitch: 0.3708, l_ankle_roll: 0.0729, r_hip_yaw: 0.1932, r_hip_roll: -0.0199, r_hip_pitch: 0.4859, r_knee: 0.7033, r_ankle_pitch: 0.2802,
    r_ankle_roll: -0.0166}
- beat: 11.75
  pose: {head_pan: -0.0093, head_tilt: -0.1031, l_shoulder_pitch: 1.1105, l_shoulder_roll: 0.1394, l_elbow: 0.4969, r_shoulder_pitch: -0.1036, r_shoulder_roll: -0.4206, r_elbow: 1.2626, l_hip_yaw: 0.1674,
    l_hip_roll: -0.1026, l_hip_pitch: 0.3293, l_knee: 0.6551, l_ankle_pitch: 0.3757, l_ankle_roll: 0.071, r_hip_yaw: 0.1719, r_hip_roll: -0.0118, r_hip_pitch: 0.4653, r_knee: 0.7089, r_ankle_pitch: 0.2932,
    r_ankle_roll: -0.0199}
- beat: 11.875
  pose: {head_pan: -0.0109, head_tilt: -0.1027, l_shoulder_pitch: 1.111, l_shoulder_roll: 0.141, l_elbow: 0.4953, r_shoulder_pitch: -0.0952, r_shoulder_roll: -0.4212, r_elbow: 1.2633, l_hip_yaw: 0.153,
    l_hip_roll: -0.0985, l_hip_pitch: 0.3224, l_knee: 0.6581, l_ankle_pitch: 0.3779, l_ankle_roll: 0.0698, r_hip_yaw: 0.1569, r_hip_roll: -0.0067, r_hip_pitch: 0.453, r_knee: 0.7117, r_ankle_pitch: 0.3007,
    r_ankle_roll: -0.0221}
- beat: 12
  pose: {head_pan: -0.012, head_tilt: -0.1028, l_shoulder_pitch: 1.1132, l_shoulder_roll: 0.1425, l_elbow: 0.4943, r_shoulder_pitch: -0.088, r_shoulder_roll: -0.4207, r_elbow: 1.2631, l_hip_yaw: 0.1443,
    l_hip_roll: -0.0963, l_hip_pitch: 0.3195, l_knee: 0.6598, l_ankle_pitch: 0.3787, l_ankle_roll: 0.069, r_hip_yaw: 0.1478, r_hip_roll: -0.0039, r_hip_pitch: 0.4466, r_knee: 0.7128, r_ankle_pitch: 0.3044,
    r_ankle_roll: -0.0234}
- beat: 12.125
  pose: {head_pan: -0.0134, head_tilt: -0.1031, l_shoulder_pitch: 1.1183, l_shoulder_roll: 0.1442, l_elbow: 0.4934, r_shoulder_pitch: -0.0779, r_shoulder_roll: -0.4188, r_elbow: 1.2615, l_hip_yaw: 0.1355,
    l_hip_roll: -0.0947, l_hip_pitch: 0.3192, l_knee: 0.6609, l_ankle_pitch: 0.3782, l_ankle_roll: 0.0685, r_hip_yaw: 0.1389, r_hip_roll: -0.0019, r_hip_pitch: 0.4428, r_knee: 0.7132, r_ankle_pitch: 0.3067,
    r_ankle_roll: -0.0244}
- beat: 12.25
  pose: {head_pan: -0.0162, head_tilt: -0.1035, l_shoulder_pitch: 1.1299, l_shoulder_roll: 0.1473, l_elbow: 0.4929, r_shoulder_pitch: -0.058, r_shoulder_roll: -0.4148, r_elbow: 1.2575, l_hip_yaw: 0.1212,
    l_hip_roll: -0.0936, l_hip_pitch: 0.3223, l_knee: 0.6612, l_ankle_pitch: 0.3751, l_ankle_roll: 0.0681, r_hip_yaw: 0.1246, r_hip_roll: -0.0001, r_hip_pitch: 0.4406, r_knee: 0.713, r_ankle_pitch: 0.3085,
    r_ankle_roll: -0.0255}
- beat: 12.375
  pose: {head_pan: -0.0216, head_tilt: -0.1026, l_shoulder_pitch: 1.1532, l_shoulder_roll: 0.1529, l_elbow: 0.4963, r_shoulder_pitch: -0.0242, r_shoulder_roll: -0.4058, r_elbow: 1.2521, l_hip_yaw: 0.1026,
    l_hip_roll: -0.0959, l_hip_pitch: 0.3371, l_knee: 0.6575, l_ankle_pitch: 0.3649, l_ankle_roll: 0.0687, r_hip_yaw: 0.1067, r_hip_roll: -0.0017, r_hip_pitch: 0.4497, r_knee: 0.7106, r_ankle_pitch: 0.3052,
    r_ankle_roll: -0.0256}
- beat: 12.5
  pose: {head_pan: -0.0277, head_tilt: -0.1012, l_shoulder_pitch: 1.1761, l_shoulder_roll: 0.1593, l_elbow: 0.5014, r_shoulder_pitch: 0.0039, r_shoulder_roll: -0.3893, r_elbow: 1.2536, l_hip_yaw: 0.0866,
    l_hip_roll: -0.0997, l_hip_pitch: 0.3606, l_knee: 0.651, l_ankle_pitch: 0.3505, l_ankle_roll: 0.0696, r_hip_yaw: 0.0923, r_hip_roll: -0.0052, r_hip_pitch: 0.4688, r_knee: 0.7056, r_ankle_pitch: 0.2966,
    r_ankle_roll: -0.0251}
- beat: 12.625
  pose: {head_pan: -0.0292, head_tilt: -0.1035, l_shoulder_pitch: 1.1858, l_shoulder_roll: 0.1615, l_elbow: 0.5062, r_shoulder_pitch: 0.0155, r_shoulder_roll: -0.3797, r_elbow: 1.2562, l_hip_yaw: 0.078,
    l_hip_roll: -0.1064, l_hip_pitch: 0.3789, l_knee: 0.6427, l_ankle_pitch: 0.3379, l_ankle_roll: 0.0715, r_hip_yaw: 0.085, r_hip_roll: -0.012, r_hip_pitch: 0.4878, r_knee: 0.7038, r_ankle_pitch: 0.2896,
    r_ankle_roll: -0.0232}
- beat: 12.75
  pose: {head_pan: -0.028, head_tilt: -0.1081, l_shoulder_pitch: 1.1851, l_shoulder_roll: 0.1637, l_elbow: 0.5092, r_shoulder_pitch: 0.02, r_shoulder_roll: -0.3812, r_elbow: 1.2584, l_hip_yaw: 0.0768, l_hip_roll: -0.1124,
    l_hip_pitch: 0.3866, l_knee: 0.637, l_ankle_pitch: 0.3314, l_ankle_roll: 0.0735, r_hip_yaw: 0.0845, r_hip_roll: -0.0182, r_hip_pitch: 0.4988, r_knee: 0.7049, r_ankle_pitch: 0.2866, r_ankle_roll: -0.0211}
- beat: 12.875
  pose: {head_pan: -0.0279, head_tilt: -0.1113, l_shoulder_pitch: 1.1826, l_shoulder_roll: 0.1663, l_elbow: 0.5082, r_shoulder_pitch: 0.0228, r_shoulder_roll: -0.3823, r_elbow: 1.2587, l_hip_yaw: 0.0788,
    l_hip_roll: -0.1142, l_hip_pitch: 0.3896, l_knee: 0.6354, l_ankle_pitch: 0.3296, l_ankle_roll: 0.074, r_hip_yaw: 0.0867, r_hip_roll: -0.0201, r_hip_pitch: 0.5033, r_knee: 0.7045, r_ankle_pitch: 0.2845,
    r_ankle_roll: -0.0204}
- beat: 13
  pose: {head_pan: -0.0282, head_tilt: -0.1128, l_shoulder_pitch: 1.1809, l_shoulder_roll: 0.1683, l_elbow: 0.5068, r_shoulder_pitch: 0.0245, r_shoulder_roll: -0.3819, r_elbow: 1.2583, l_hip_yaw: 0.0807,
    l_hip_roll: -0.1141, l_hip_pitch: 0.3913, l_knee: 0.6353, l_ankle_pitch: 0.3293, l_ankle_roll: 0.074, r_hip_yaw: 0.0888, r_hip_roll: -0.0201, r_hip_pitch: 0.5052, r_knee: 0.7034, r_ankle_pitch: 0.2829,
    r_ankle_roll: -0.0204}
- beat: 13.125
  pose: {head_pan: -0.0288, head_tilt: -0.114, l_shoulder_pitch: 1.1789, l_shoulder_roll: 0.1705, l_elbow: 0.5054, r_shoulder_pitch: 0.0259, r_shoulder_roll: -0.3805, r_elbow: 1.2572, l_hip_yaw: 0.0828,
    l_hip_roll: -0.1133, l_hip_pitch: 0.3931, l_knee: 0.6358, l_ankle_pitch: 0.3292, l_ankle_roll: 0.0736, r_hip_yaw: 0.0909, r_hip_roll: -0.0193, r_hip_pitch: 0.5067, r_knee: 0.7017, r_ankle_pitch: 0.2811,
    r_ankle_roll: -0.0207}
- beat: 13.25
  pose: {head_pan: -0.0297, head_tilt: -0.1152, l_shoulder_pitch: 1.1748, l_shoulder_roll: 0.1745, l_elbow: 0.5036, r_shoulder_pitch: 0.0262, r_shoulder_roll: -0.3763, r_elbow: 1.2541, l_hip_yaw: 0.0862,
    l_hip_roll: -0.1106, l_hip_pitch: 0.3964, l_knee: 0.6375, l_ankle_pitch: 0.3298, l_ankle_roll: 0.0726, r_hip_yaw: 0.0945, r_hip_roll: -0.0167, r_hip_pitch: 0.5083, r_knee: 0.6979, r_ankle_pitch: 0.2777,
    r_ankle_roll: -0.0216}
- beat: 13.375
  pose: {head_pan: -0.0302, head_tilt: -0.1161, l_shoulder_pitch: 1.1631, l_shoulder_roll: 0.18, l_elbow: 0.502, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.3682, r_elbow: 1.2474, l_hip_yaw: 0.0903, l_hip_roll: -0.1057,
    l_hip_pitch: 0.3986, l_knee: 0.6409, l_ankle_pitch: 0.332, l_ankle_roll: 0.0708, r_hip_yaw: 0.0988, r_hip_roll: -0.0119, r_hip_pitch: 0.5078, r_knee: 0.693, r_ankle_pitch: 0.2745, r_ankle_roll: -0.0234}
- beat: 13.5
  pose: {head_pan: -0.0299, head_tilt: -0.115, l_shoulder_pitch: 1.141, l_shoulder_roll: 0.1842, l_elbow: 0.4977, r_shoulder_pitch: -0.0112, r_shoulder_roll: -0.3694, r_elbow: 1.2462, l_hip_yaw: 0.0971,
    l_hip_roll: -0.1062, l_hip_pitch: 0.3903, l_knee: 0.6418, l_ankle_pitch: 0.3368, l_ankle_roll: 0.0708, r_hip_yaw: 0.1051, r_hip_roll: -0.0126, r_hip_pitch: 0.5027, r_knee: 0.6957, r_ankle_pitch: 0.2779,
    r_ankle_roll: -0.0232}
- beat: 13.625
  pose: {head_pan: -0.0296, head_tilt: -0.1124, l_shoulder_pitch: 1.1299, l_shoulder_roll: 0.189, l_elbow: 0.4927, r_shoulder_pitch: -0.0296, r_shoulder_roll: -0.3775, r_elbow: 1.2489, l_hip_yaw: 0.1125,
    l_hip_roll: -0.1106, l_hip_pitch: 0.3754, l_knee: 0.6414, l_ankle_pitch: 0.3436, l_ankle_roll: 0.0722, r_hip_yaw: 0.1198, r_hip_roll: -0.0175, r_hip_pitch: 0.4967, r_knee: 0.7025, r_ankle_pitch: 0.283,
    r_ankle_roll: -0.0211}
- beat: 13.75
  pose: {head_pan: -0.0237, head_tilt: -0.1107, l_shoulder_pitch: 1.1331, l_shoulder_roll: 0.1913, l_elbow: 0.4927, r_shoulder_pitch: -0.0318, r_shoulder_roll: -0.3745, r_elbow: 1.2494, l_hip_yaw: 0.1324,
    l_hip_roll: -0.1125, l_hip_pitch: 0.3645, l_knee: 0.6425, l_ankle_pitch: 0.3503, l_ankle_roll: 0.0727, r_hip_yaw: 0.139, r_hip_roll: -0.0203, r_hip_pitch: 0.4936, r_knee: 0.7055, r_ankle_pitch: 0.2837,
    r_ankle_roll: -0.0197}
- beat: 13.875
  pose: {head_pan: -0.0168, head_tilt: -0.1103, l_shoulder_pitch: 1.1363, l_shoulder_roll: 0.19, l_elbow: 0.4948, r_shoulder_pitch: -0.0316, r_shoulder_roll: -0.3694, r_elbow: 1.2498, l_hip_yaw: 0.1478,
    l_hip_roll: -0.1138, l_hip_pitch: 0.3583, l_knee: 0.6431, l_ankle_pitch: 0.3546, l_ankle_roll: 0.073, r_hip_yaw: 0.1542, r_hip_roll: -0.0224, r_hip_pitch: 0.493, r_knee: 0.7067, r_ankle_pitch: 0.283,
    r_ankle_roll: -0.0186}
- beat: 14
  pose: {head_pan: -0.012, head_tilt: -0.1105, l_shoulder_pitch: 1.1375, l_shoulder_roll: 0.188, l_elbow: 0.4969, r_shoulder_pitch: -0.0319, r_shoulder_roll: -0.3664, r_elbow: 1.25, l_hip_yaw: 0.1583, l_hip_roll: -0.1147,
    l_hip_pitch: 0.3546, l_knee: 0.6434, l_ankle_pitch: 0.3573, l_ankle_roll: 0.0733, r_hip_yaw: 0.1645, r_hip_roll: -0.0239, r_hip_pitch: 0.4932, r_knee: 0.7074, r_ankle_pitch: 0.2822, r_ankle_roll: -0.0177}
- beat: 14.125
  pose: {head_pan: -0.0071, head_tilt: -0.111, l_shoulder_pitch: 1.138, l_shoulder_roll: 0.1854, l_elbow: 0.4993, r_shoulder_pitch: -0.0325, r_shoulder_roll: -0.3639, r_elbow: 1.2501, l_hip_yaw: 0.1694,
    l_hip_roll: -0.1156, l_hip_pitch: 0.3508, l_knee: 0.6437, l_ankle_pitch: 0.3601, l_ankle_roll: 0.0735, r_hip_yaw: 0.1755, r_hip_roll: -0.0255, r_hip_pitch: 0.4935, r_knee: 0.7081, r_ankle_pitch: 0.2813,
    r_ankle_roll: -0.0168}
- beat: 14.25
  pose: {head_pan: 0.0008, head_tilt: -0.1127, l_shoulder_pitch: 1.1374, l_shoulder_roll: 0.1796, l_elbow: 0.504, r_shoulder_pitch: -0.0349, r_shoulder_roll: -0.362, r_elbow: 1.2504, l_hip_yaw: 0.1904,
    l_hip_roll: -0.1168, l_hip_pitch: 0.3439, l_knee: 0.6445, l_ankle_pitch: 0.3654, l_ankle_roll: 0.0738, r_hip_yaw: 0.1961, r_hip_roll: -0.028, r_hip_pitch: 0.4939, r_knee: 0.7089, r_ankle_pitch: 0.2794,
    r_ankle_roll: -0.0151}
- beat: 14.375
  pose: {head_pan: 0.0105, head_tilt: -0.1169, l_shoulder_pitch: 1.1346, l_shoulder_roll: 0.1689, l_elbow: 0.5117, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.366, r_elbow: 1.2521, l_hip_yaw: 0.2274,
    l_hip_roll: -0.1169, l_hip_pitch: 0.332, l_knee: 0.6469, l_ankle_pitch: 0.3755, l_ankle_roll: 0.0737, r_hip_yaw: 0.2326, r_hip_roll: -0.0309, r_hip_pitch: 0.4937, r_knee: 0.7092, r_ankle_pitch: 0.2757,
    r_ankle_roll: -0.0125}
- beat: 14.5
  pose: {head_pan: 0.017, head_tilt: -0.1235, l_shoulder_pitch: 1.1326, l_shoulder_roll: 0.1566, l_elbow: 0.5213, r_shoulder_pitch: -0.056, r_shoulder_roll: -0.3813, r_elbow: 1.2579, l_hip_yaw: 0.2776,
    l_hip_roll: -0.1121, l_hip_pitch: 0.3167, l_knee: 0.6527, l_ankle_pitch: 0.3907, l_ankle_roll: 0.0718, r_hip_yaw: 0.2821, r_hip_roll: -0.0303, r_hip_pitch: 0.4914, r_knee: 0.7068, r_ankle_pitch: 0.2698,
    r_ankle_roll: -0.01}
- beat: 14.625
  pose: {head_pan: 0.0213, head_tilt: -0.1293, l_shoulder_pitch: 1.1317, l_shoulder_roll: 0.1462, l_elbow: 0.527, r_shoulder_pitch: -0.0781, r_shoulder_roll: -0.3942, r_elbow: 1.2666, l_hip_yaw: 0.3246,
    l_hip_roll: -0.1007, l_hip_pitch: 0.3024, l_knee: 0.6613, l_ankle_pitch: 0.4071, l_ankle_roll: 0.0674, r_hip_yaw: 0.3284, r_hip_roll: -0.0236, r_hip_pitch: 0.486, r_knee: 0.7018, r_ankle_pitch: 0.2638,
    r_ankle_roll: -0.0098}
- beat: 14.75
  pose: {head_pan: 0.0267, head_tilt: -0.1324, l_shoulder_pitch: 1.1293, l_shoulder_roll: 0.1377, l_elbow: 0.5258, r_shoulder_pitch: -0.0991, r_shoulder_roll: -0.3967, r_elbow: 1.2706, l_hip_yaw: 0.3552,
    l_hip_roll: -0.09, l_hip_pitch: 0.2914, l_knee: 0.668, l_ankle_pitch: 0.4192, l_ankle_roll: 0.0631, r_hip_yaw: 0.3584, r_hip_roll: -0.0162, r_hip_pitch: 0.48, r_knee: 0.6984, r_ankle_pitch: 0.2608,
    r_ankle_roll: -0.0107}
- beat: 14.875
  pose: {head_pan: 0.0307, head_tilt: -0.1335, l_shoulder_pitch: 1.1265, l_shoulder_roll: 0.1324, l_elbow: 0.5201, r_shoulder_pitch: -0.1101, r_shoulder_roll: -0.3965, r_elbow: 1.2698, l_hip_yaw: 0.3713,
    l_hip_roll: -0.0842, l_hip_pitch: 0.2845, l_knee: 0.6712, l_ankle_pitch: 0.4258, l_ankle_roll: 0.0608, r_hip_yaw: 0.3742, r_hip_roll: -0.0124, r_hip_pitch: 0.4763, r_knee: 0.6975, r_ankle_pitch: 0.2601,
    r_ankle_roll: -0.0111}
- beat: 15
  pose: {head_pan: 0.0328, head_tilt: -0.1339, l_shoulder_pitch: 1.124, l_shoulder_roll: 0.1294, l_elbow: 0.5141, r_shoulder_pitch: -0.115, r_shoulder_roll: -0.3965, r_elbow: 1.2682, l_hip_yaw: 0.3799,
    l_hip_roll: -0.0813, l_hip_pitch: 0.2803, l_knee: 0.6727, l_ankle_pitch: 0.4292, l_ankle_roll: 0.0596, r_hip_yaw: 0.3825, r_hip_roll: -0.0105, r_hip_pitch: 0.4742, r_knee: 0.6976, r_ankle_pitch: 0.2601,
    r_ankle_roll: -0.0113}
- beat: 15.125
  pose: {head_pan: 0.0347, head_tilt: -0.134, l_shoulder_pitch: 1.1209, l_shoulder_roll: 0.1266, l_elbow: 0.5067, r_shoulder_pitch: -0.119, r_shoulder_roll: -0.3966, r_elbow: 1.2659, l_hip_yaw: 0.3878,
    l_hip_roll: -0.0786, l_hip_pitch: 0.276, l_knee: 0.6738, l_ankle_pitch: 0.4325, l_ankle_roll: 0.0585, r_hip_yaw: 0.3903, r_hip_roll: -0.0088, r_hip_pitch: 0.4721, r_knee: 0.6979, r_ankle_pitch: 0.2603,
    r_ankle_roll: -0.0114}
- beat: 15.25
  pose: {head_pan: 0.0364, head_tilt: -0.1336, l_shoulder_pitch: 1.1128, l_shoulder_roll: 0.1233, l_elbow: 0.4929, r_shoulder_pitch: -0.1239, r_shoulder_roll: -0.3976, r_elbow: 1.2611, l_hip_yaw: 0.3989,
    l_hip_roll: -0.0751, l_hip_pitch: 0.2688, l_knee: 0.6751, l_ankle_pitch: 0.4372, l_ankle_roll: 0.057, r_hip_yaw: 0.401, r_hip_roll: -0.0067, r_hip_pitch: 0.4686, r_knee: 0.6994, r_ankle_pitch: 0.2615,
    r_ankle_roll: -0.0114}
- beat: 15.375
  pose: {head_pan: 0.036, head_tilt: -0.1317, l_shoulder_pitch: 1.0966, l_shoulder_roll: 0.1202, l_elbow: 0.4803, r_shoulder_pitch: -0.1314, r_shoulder_roll: -0.4005, r_elbow: 1.2544, l_hip_yaw: 0.4094,
    l_hip_roll: -0.0718, l_hip_pitch: 0.2589, l_knee: 0.6756, l_ankle_pitch: 0.4423, l_ankle_roll: 0.0555, r_hip_yaw: 0.4111, r_hip_roll: -0.0048, r_hip_pitch: 0.4635, r_knee: 0.7028, r_ankle_pitch: 0.2647,
    r_ankle_roll: -0.0115}
- beat: 15.5
  pose: {head_pan: 0.0317, head_tilt: -0.1287, l_shoulder_pitch: 1.0827, l_shoulder_roll: 0.1137, l_elbow: 0.4852, r_shoulder_pitch: -0.1399, r_shoulder_roll: -0.4072, r_elbow: 1.2515, l_hip_yaw: 0.4046,
    l_hip_roll: -0.0733, l_hip_pitch: 0.2538, l_knee: 0.6739, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0564, r_hip_yaw: 0.4061, r_hip_roll: -0.0056, r_hip_pitch: 0.4599, r_knee: 0.7072, r_ankle_pitch: 0.2696,
    r_ankle_roll: -0.0114}
- beat: 15.625
  pose: {head_pan: 0.0255, head_tilt: -0.1271, l_shoulder_pitch: 1.083, l_shoulder_roll: 0.1053, l_elbow: 0.4954, r_shoulder_pitch: -0.1371, r_shoulder_roll: -0.4131, r_elbow: 1.2505, l_hip_yaw: 0.377,
    l_hip_roll: -0.0792, l_hip_pitch: 0.26, l_knee: 0.6711, l_ankle_pitch: 0.4354, l_ankle_roll: 0.0595, r_hip_yaw: 0.3788, r_hip_roll: -0.0079, r_hip_pitch: 0.4593, r_knee: 0.7091, r_ankle_pitch: 0.2739,
    r_ankle_roll: -0.0118}
- beat: 15.75
  pose: {head_pan: 0.0193, head_tilt: -0.1267, l_shoulder_pitch: 1.0879, l_shoulder_roll: 0.1013, l_elbow: 0.4974, r_shoulder_pitch: -0.1263, r_shoulder_roll: -0.4126, r_elbow: 1.249, l_hip_yaw: 0.3394,
    l_hip_roll: -0.0836, l_hip_pitch: 0.2726, l_knee: 0.6696, l_ankle_pitch: 0.4255, l_ankle_roll: 0.0622, r_hip_yaw: 0.3416, r_hip_roll: -0.0079, r_hip_pitch: 0.4596, r_knee: 0.7078, r_ankle_pitch: 0.2767,
    r_ankle_roll: -0.0136}
- beat: 15.875
  pose: {head_pan: 0.0148, head_tilt: -0.1267, l_shoulder_pitch: 1.0907, l_shoulder_roll: 0.1004, l_elbow: 0.4947, r_shoulder_pitch: -0.1171, r_shoulder_roll: -0.4103, r_elbow: 1.2462, l_hip_yaw: 0.3113,
    l_hip_roll: -0.0854, l_hip_pitch: 0.2825, l_knee: 0.6691, l_ankle_pitch: 0.4183, l_ankle_roll: 0.0636, r_hip_yaw: 0.3138, r_hip_roll: -0.0065, r_hip_pitch: 0.4594, r_knee: 0.7061, r_ankle_pitch: 0.2784,
    r_ankle_roll: -0.0153}
- beat: 16
  pose: {head_pan: 0.0122, head_tilt: -0.1267, l_shoulder_pitch: 1.092, l_shoulder_roll: 0.1002, l_elbow: 0.4925, r_shoulder_pitch: -0.1115, r_shoulder_roll: -0.4088, r_elbow: 1.2439, l_hip_yaw: 0.2952,
    l_hip_roll: -0.0862, l_hip_pitch: 0.2882, l_knee: 0.6689, l_ankle_pitch: 0.4143, l_ankle_roll: 0.0643, r_hip_yaw: 0.2979, r_hip_roll: -0.0055, r_hip_pitch: 0.4592, r_knee: 0.7051, r_ankle_pitch: 0.2794,
    r_ankle_roll: -0.0164}
