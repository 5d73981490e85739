# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_029_032
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 29-32, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0147, head_tilt: -0.068, l_shoulder_pitch: 0.3809, l_shoulder_roll: 0.1613, l_elbow: 0.7713, r_shoulder_pitch: 0.6538, r_shoulder_roll: -0.4952, r_elbow: 1.8341, l_hip_yaw: 0.0213,
    l_hip_roll: 0.0238, l_hip_pitch: 0.4971, l_knee: 0.7005, l_ankle_pitch: 0.2677, l_ankle_roll: 0.0033, r_hip_yaw: 0.0228, r_hip_roll: 0.0467, r_hip_pitch: 0.3357, r_knee: 0.6527, r_ankle_pitch: 0.3815,
    r_ankle_roll: -0.0197}
- beat: 0.125
  pose: {head_pan: -0.0315, head_tilt: -0.0646, l_shoulder_pitch: 0.3805, l_shoulder_roll: 0.1586, l_elbow: 0.7711, r_shoulder_pitch: 0.6536, r_shoulder_roll: -0.4969, r_elbow: 1.8347, l_hip_yaw: 0.0281,
    l_hip_roll: 0.0207, l_hip_pitch: 0.4933, l_knee: 0.6998, l_ankle_pitch: 0.2695, l_ankle_roll: 0.0045, r_hip_yaw: 0.0296, r_hip_roll: 0.0436, r_hip_pitch: 0.3355, r_knee: 0.6545, r_ankle_pitch: 0.3819,
    r_ankle_roll: -0.0184}
- beat: 0.25
  pose: {head_pan: -0.0467, head_tilt: -0.069, l_shoulder_pitch: 0.3803, l_shoulder_roll: 0.157, l_elbow: 0.7705, r_shoulder_pitch: 0.6542, r_shoulder_roll: -0.4982, r_elbow: 1.8352, l_hip_yaw: 0.0338,
    l_hip_roll: 0.0167, l_hip_pitch: 0.4895, l_knee: 0.6982, l_ankle_pitch: 0.2704, l_ankle_roll: 0.006, r_hip_yaw: 0.0352, r_hip_roll: 0.0396, r_hip_pitch: 0.3359, r_knee: 0.6568, r_ankle_pitch: 0.3826,
    r_ankle_roll: -0.0169}
- beat: 0.375
  pose: {head_pan: -0.0587, head_tilt: -0.0774, l_shoulder_pitch: 0.3802, l_shoulder_roll: 0.156, l_elbow: 0.7698, r_shoulder_pitch: 0.655, r_shoulder_roll: -0.4992, r_elbow: 1.8352, l_hip_yaw: 0.0387,
    l_hip_roll: 0.0124, l_hip_pitch: 0.4861, l_knee: 0.696, l_ankle_pitch: 0.2707, l_ankle_roll: 0.0075, r_hip_yaw: 0.0401, r_hip_roll: 0.0352, r_hip_pitch: 0.3367, r_knee: 0.6594, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0153}
- beat: 0.5
  pose: {head_pan: -0.066, head_tilt: -0.0874, l_shoulder_pitch: 0.3804, l_shoulder_roll: 0.1555, l_elbow: 0.7695, r_shoulder_pitch: 0.6555, r_shoulder_roll: -0.5001, r_elbow: 1.835, l_hip_yaw: 0.0428,
    l_hip_roll: 0.0082, l_hip_pitch: 0.4833, l_knee: 0.6937, l_ankle_pitch: 0.2706, l_ankle_roll: 0.009, r_hip_yaw: 0.0442, r_hip_roll: 0.0311, r_hip_pitch: 0.3379, r_knee: 0.6619, r_ankle_pitch: 0.3843,
    r_ankle_roll: -0.0138}
- beat: 0.625
  pose: {head_pan: -0.07, head_tilt: -0.0966, l_shoulder_pitch: 0.3813, l_shoulder_roll: 0.1553, l_elbow: 0.7696, r_shoulder_pitch: 0.6562, r_shoulder_roll: -0.5008, r_elbow: 1.8351, l_hip_yaw: 0.0465,
    l_hip_roll: 0.0047, l_hip_pitch: 0.4814, l_knee: 0.6916, l_ankle_pitch: 0.2702, l_ankle_roll: 0.0103, r_hip_yaw: 0.0478, r_hip_roll: 0.0275, r_hip_pitch: 0.3395, r_knee: 0.664, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.0126}
- beat: 0.75
  pose: {head_pan: -0.0713, head_tilt: -0.1037, l_shoulder_pitch: 0.3829, l_shoulder_roll: 0.155, l_elbow: 0.7703, r_shoulder_pitch: 0.6575, r_shoulder_roll: -0.5017, r_elbow: 1.8355, l_hip_yaw: 0.0496,
    l_hip_roll: 0.0021, l_hip_pitch: 0.4804, l_knee: 0.6898, l_ankle_pitch: 0.2698, l_ankle_roll: 0.0112, r_hip_yaw: 0.051, r_hip_roll: 0.0249, r_hip_pitch: 0.3413, r_knee: 0.6654, r_ankle_pitch: 0.3845,
    r_ankle_roll: -0.0116}
- beat: 0.875
  pose: {head_pan: -0.0713, head_tilt: -0.1092, l_shoulder_pitch: 0.3847, l_shoulder_roll: 0.1541, l_elbow: 0.7716, r_shoulder_pitch: 0.6596, r_shoulder_roll: -0.5028, r_elbow: 1.8363, l_hip_yaw: 0.0524,
    l_hip_roll: 0.0002, l_hip_pitch: 0.48, l_knee: 0.6885, l_ankle_pitch: 0.2693, l_ankle_roll: 0.0119, r_hip_yaw: 0.0538, r_hip_roll: 0.0229, r_hip_pitch: 0.3431, r_knee: 0.6663, r_ankle_pitch: 0.3841,
    r_ankle_roll: -0.0109}
- beat: 1
  pose: {head_pan: -0.0707, head_tilt: -0.1132, l_shoulder_pitch: 0.3862, l_shoulder_roll: 0.1526, l_elbow: 0.7731, r_shoulder_pitch: 0.6617, r_shoulder_roll: -0.5036, r_elbow: 1.8368, l_hip_yaw: 0.0549,
    l_hip_roll: -0.0011, l_hip_pitch: 0.4801, l_knee: 0.6874, l_ankle_pitch: 0.2689, l_ankle_roll: 0.0124, r_hip_yaw: 0.0563, r_hip_roll: 0.0216, r_hip_pitch: 0.3448, r_knee: 0.6668, r_ankle_pitch: 0.3835,
    r_ankle_roll: -0.0103}
- beat: 1.125
  pose: {head_pan: -0.07, head_tilt: -0.116, l_shoulder_pitch: 0.3874, l_shoulder_roll: 0.1511, l_elbow: 0.7742, r_shoulder_pitch: 0.6629, r_shoulder_roll: -0.5033, r_elbow: 1.8364, l_hip_yaw: 0.0571, l_hip_roll: -0.0017,
    l_hip_pitch: 0.4807, l_knee: 0.6867, l_ankle_pitch: 0.2684, l_ankle_roll: 0.0126, r_hip_yaw: 0.0585, r_hip_roll: 0.0209, r_hip_pitch: 0.3466, r_knee: 0.6668, r_ankle_pitch: 0.3826, r_ankle_roll: -0.01}
- beat: 1.25
  pose: {head_pan: -0.0692, head_tilt: -0.1175, l_shoulder_pitch: 0.3888, l_shoulder_roll: 0.15, l_elbow: 0.7746, r_shoulder_pitch: 0.6629, r_shoulder_roll: -0.502, r_elbow: 1.8359, l_hip_yaw: 0.0586, l_hip_roll: -0.0017,
    l_hip_pitch: 0.4826, l_knee: 0.6861, l_ankle_pitch: 0.2675, l_ankle_roll: 0.0126, r_hip_yaw: 0.06, r_hip_roll: 0.0208, r_hip_pitch: 0.3491, r_knee: 0.6663, r_ankle_pitch: 0.3812, r_ankle_roll: -0.01}
- beat: 1.375
  pose: {head_pan: -0.0683, head_tilt: -0.1177, l_shoulder_pitch: 0.3908, l_shoulder_roll: 0.1495, l_elbow: 0.7751, r_shoulder_pitch: 0.6639, r_shoulder_roll: -0.5015, r_elbow: 1.8365, l_hip_yaw: 0.0592,
    l_hip_roll: -0.0018, l_hip_pitch: 0.4861, l_knee: 0.6847, l_ankle_pitch: 0.2655, l_ankle_roll: 0.0127, r_hip_yaw: 0.0607, r_hip_roll: 0.0208, r_hip_pitch: 0.353, r_knee: 0.6655, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0099}
- beat: 1.5
  pose: {head_pan: -0.0673, head_tilt: -0.117, l_shoulder_pitch: 0.3941, l_shoulder_roll: 0.1497, l_elbow: 0.776, r_shoulder_pitch: 0.6693, r_shoulder_roll: -0.5028, r_elbow: 1.8377, l_hip_yaw: 0.0593,
    l_hip_roll: -0.0027, l_hip_pitch: 0.4914, l_knee: 0.6818, l_ankle_pitch: 0.2618, l_ankle_roll: 0.013, r_hip_yaw: 0.0609, r_hip_roll: 0.0199, r_hip_pitch: 0.3595, r_knee: 0.6649, r_ankle_pitch: 0.3767,
    r_ankle_roll: -0.0096}
- beat: 1.625
  pose: {head_pan: -0.0665, head_tilt: -0.116, l_shoulder_pitch: 0.3981, l_shoulder_roll: 0.1509, l_elbow: 0.777, r_shoulder_pitch: 0.6795, r_shoulder_roll: -0.5048, r_elbow: 1.8382, l_hip_yaw: 0.0596,
    l_hip_roll: -0.0045, l_hip_pitch: 0.4981, l_knee: 0.6776, l_ankle_pitch: 0.2568, l_ankle_roll: 0.0136, r_hip_yaw: 0.0613, r_hip_roll: 0.018, r_hip_pitch: 0.3684, r_knee: 0.6645, r_ankle_pitch: 0.3733,
    r_ankle_roll: -0.009}
- beat: 1.75
  pose: {head_pan: -0.0658, head_tilt: -0.1146, l_shoulder_pitch: 0.4009, l_shoulder_roll: 0.1538, l_elbow: 0.7786, r_shoulder_pitch: 0.6922, r_shoulder_roll: -0.5054, r_elbow: 1.838, l_hip_yaw: 0.0604,
    l_hip_roll: -0.0066, l_hip_pitch: 0.505, l_knee: 0.6731, l_ankle_pitch: 0.2515, l_ankle_roll: 0.0142, r_hip_yaw: 0.0623, r_hip_roll: 0.0159, r_hip_pitch: 0.3779, r_knee: 0.6642, r_ankle_pitch: 0.3698,
    r_ankle_roll: -0.0083}
- beat: 1.875
  pose: {head_pan: -0.0649, head_tilt: -0.1128, l_shoulder_pitch: 0.4013, l_shoulder_roll: 0.1586, l_elbow: 0.7801, r_shoulder_pitch: 0.704, r_shoulder_roll: -0.5027, r_elbow: 1.8373, l_hip_yaw: 0.0611,
    l_hip_roll: -0.0082, l_hip_pitch: 0.5107, l_knee: 0.6694, l_ankle_pitch: 0.2472, l_ankle_roll: 0.0147, r_hip_yaw: 0.0631, r_hip_roll: 0.0142, r_hip_pitch: 0.3856, r_knee: 0.664, r_ankle_pitch: 0.3669,
    r_ankle_roll: -0.0079}
- beat: 2
  pose: {head_pan: -0.064, head_tilt: -0.1106, l_shoulder_pitch: 0.4002, l_shoulder_roll: 0.1627, l_elbow: 0.7791, r_shoulder_pitch: 0.7105, r_shoulder_roll: -0.4971, r_elbow: 1.8354, l_hip_yaw: 0.0601,
    l_hip_roll: -0.0093, l_hip_pitch: 0.5142, l_knee: 0.6668, l_ankle_pitch: 0.2442, l_ankle_roll: 0.0149, r_hip_yaw: 0.0622, r_hip_roll: 0.0132, r_hip_pitch: 0.3902, r_knee: 0.6641, r_ankle_pitch: 0.3656,
    r_ankle_roll: -0.0077}
- beat: 2.125
  pose: {head_pan: -0.0637, head_tilt: -0.1075, l_shoulder_pitch: 0.3982, l_shoulder_roll: 0.1634, l_elbow: 0.7766, r_shoulder_pitch: 0.7105, r_shoulder_roll: -0.4923, r_elbow: 1.8345, l_hip_yaw: 0.0562,
    l_hip_roll: -0.0099, l_hip_pitch: 0.5158, l_knee: 0.6651, l_ankle_pitch: 0.2422, l_ankle_roll: 0.015, r_hip_yaw: 0.0583, r_hip_roll: 0.0126, r_hip_pitch: 0.3916, r_knee: 0.6648, r_ankle_pitch: 0.366,
    r_ankle_roll: -0.0076}
- beat: 2.25
  pose: {head_pan: -0.0645, head_tilt: -0.1022, l_shoulder_pitch: 0.3959, l_shoulder_roll: 0.1626, l_elbow: 0.7764, r_shoulder_pitch: 0.7091, r_shoulder_roll: -0.4907, r_elbow: 1.8372, l_hip_yaw: 0.0495,
    l_hip_roll: -0.0098, l_hip_pitch: 0.5173, l_knee: 0.664, l_ankle_pitch: 0.2401, l_ankle_roll: 0.0149, r_hip_yaw: 0.0516, r_hip_roll: 0.0128, r_hip_pitch: 0.3916, r_knee: 0.6653, r_ankle_pitch: 0.3672,
    r_ankle_roll: -0.0078}
- beat: 2.375
  pose: {head_pan: -0.0665, head_tilt: -0.0952, l_shoulder_pitch: 0.3959, l_shoulder_roll: 0.1627, l_elbow: 0.7787, r_shoulder_pitch: 0.7111, r_shoulder_roll: -0.4909, r_elbow: 1.8411, l_hip_yaw: 0.0399,
    l_hip_roll: -0.0082, l_hip_pitch: 0.5198, l_knee: 0.6634, l_ankle_pitch: 0.2378, l_ankle_roll: 0.0143, r_hip_yaw: 0.042, r_hip_roll: 0.0146, r_hip_pitch: 0.3909, r_knee: 0.6653, r_ankle_pitch: 0.3686,
    r_ankle_roll: -0.0086}
- beat: 2.5
  pose: {head_pan: -0.0687, head_tilt: -0.0889, l_shoulder_pitch: 0.4004, l_shoulder_roll: 0.1636, l_elbow: 0.7804, r_shoulder_pitch: 0.7164, r_shoulder_roll: -0.4905, r_elbow: 1.842, l_hip_yaw: 0.0279,
    l_hip_roll: -0.0058, l_hip_pitch: 0.5231, l_knee: 0.6629, l_ankle_pitch: 0.2348, l_ankle_roll: 0.0133, r_hip_yaw: 0.0301, r_hip_roll: 0.0172, r_hip_pitch: 0.39, r_knee: 0.6651, r_ankle_pitch: 0.3701,
    r_ankle_roll: -0.0097}
- beat: 2.625
  pose: {head_pan: -0.0698, head_tilt: -0.0855, l_shoulder_pitch: 0.4095, l_shoulder_roll: 0.1643, l_elbow: 0.7813, r_shoulder_pitch: 0.723, r_shoulder_roll: -0.4886, r_elbow: 1.8391, l_hip_yaw: 0.0143,
    l_hip_roll: -0.0034, l_hip_pitch: 0.5275, l_knee: 0.6614, l_ankle_pitch: 0.2305, l_ankle_roll: 0.0123, r_hip_yaw: 0.0165, r_hip_roll: 0.0196, r_hip_pitch: 0.3902, r_knee: 0.6651, r_ankle_pitch: 0.3714,
    r_ankle_roll: -0.0108}
- beat: 2.75
  pose: {head_pan: -0.0704, head_tilt: -0.0847, l_shoulder_pitch: 0.4187, l_shoulder_roll: 0.1649, l_elbow: 0.7832, r_shoulder_pitch: 0.7274, r_shoulder_roll: -0.4858, r_elbow: 1.8359, l_hip_yaw: 0.0007,
    l_hip_roll: -0.0009, l_hip_pitch: 0.5331, l_knee: 0.6594, l_ankle_pitch: 0.2254, l_ankle_roll: 0.0113, r_hip_yaw: 0.003, r_hip_roll: 0.0221, r_hip_pitch: 0.392, r_knee: 0.6649, r_ankle_pitch: 0.3721,
    r_ankle_roll: -0.0119}
- beat: 2.875
  pose: {head_pan: -0.0713, head_tilt: -0.0862, l_shoulder_pitch: 0.4242, l_shoulder_roll: 0.1671, l_elbow: 0.7887, r_shoulder_pitch: 0.7294, r_shoulder_roll: -0.4831, r_elbow: 1.8358, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0028, l_hip_pitch: 0.5399, l_knee: 0.6579, l_ankle_pitch: 0.2205, l_ankle_roll: 0.0098, r_hip_yaw: -0.009, r_hip_roll: 0.0258, r_hip_pitch: 0.3945, r_knee: 0.6637, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0133}
- beat: 3
  pose: {head_pan: -0.0728, head_tilt: -0.0883, l_shoulder_pitch: 0.4273, l_shoulder_roll: 0.1711, l_elbow: 0.7966, r_shoulder_pitch: 0.7326, r_shoulder_roll: -0.4802, r_elbow: 1.8374, l_hip_yaw: -0.0214,
    l_hip_roll: 0.008, l_hip_pitch: 0.547, l_knee: 0.6574, l_ankle_pitch: 0.2165, l_ankle_roll: 0.0078, r_hip_yaw: -0.019, r_hip_roll: 0.0309, r_hip_pitch: 0.3969, r_knee: 0.6612, r_ankle_pitch: 0.3705,
    r_ankle_roll: -0.0153}
- beat: 3.125
  pose: {head_pan: -0.0749, head_tilt: -0.0906, l_shoulder_pitch: 0.43, l_shoulder_roll: 0.1758, l_elbow: 0.8023, r_shoulder_pitch: 0.7377, r_shoulder_roll: -0.4763, r_elbow: 1.8377, l_hip_yaw: -0.029,
    l_hip_roll: 0.0152, l_hip_pitch: 0.5539, l_knee: 0.6591, l_ankle_pitch: 0.2142, l_ankle_roll: 0.0051, r_hip_yaw: -0.0265, r_hip_roll: 0.038, r_hip_pitch: 0.398, r_knee: 0.6572, r_ankle_pitch: 0.3683,
    r_ankle_roll: -0.0179}
- beat: 3.25
  pose: {head_pan: -0.0772, head_tilt: -0.093, l_shoulder_pitch: 0.4324, l_shoulder_roll: 0.1807, l_elbow: 0.8033, r_shoulder_pitch: 0.7422, r_shoulder_roll: -0.4713, r_elbow: 1.8356, l_hip_yaw: -0.0346,
    l_hip_roll: 0.024, l_hip_pitch: 0.559, l_knee: 0.6634, l_ankle_pitch: 0.2144, l_ankle_roll: 0.0018, r_hip_yaw: -0.0321, r_hip_roll: 0.0467, r_hip_pitch: 0.396, r_knee: 0.6522, r_ankle_pitch: 0.3662,
    r_ankle_roll: -0.021}
- beat: 3.375
  pose: {head_pan: -0.0791, head_tilt: -0.0954, l_shoulder_pitch: 0.4308, l_shoulder_roll: 0.1855, l_elbow: 0.8019, r_shoulder_pitch: 0.7442, r_shoulder_roll: -0.4669, r_elbow: 1.8337, l_hip_yaw: -0.0385,
    l_hip_roll: 0.0329, l_hip_pitch: 0.56, l_knee: 0.6705, l_ankle_pitch: 0.2181, l_ankle_roll: -0.0014, r_hip_yaw: -0.0361, r_hip_roll: 0.0554, r_hip_pitch: 0.3893, r_knee: 0.6473, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0241}
- beat: 3.5
  pose: {head_pan: -0.0803, head_tilt: -0.0974, l_shoulder_pitch: 0.425, l_shoulder_roll: 0.1884, l_elbow: 0.8003, r_shoulder_pitch: 0.7432, r_shoulder_roll: -0.4654, r_elbow: 1.8347, l_hip_yaw: -0.042,
    l_hip_roll: 0.0399, l_hip_pitch: 0.5572, l_knee: 0.6781, l_ankle_pitch: 0.2236, l_ankle_roll: -0.0039, r_hip_yaw: -0.0397, r_hip_roll: 0.0623, r_hip_pitch: 0.3794, r_knee: 0.6439, r_ankle_pitch: 0.3673,
    r_ankle_roll: -0.0264}
- beat: 3.625
  pose: {head_pan: -0.0809, head_tilt: -0.0984, l_shoulder_pitch: 0.4159, l_shoulder_roll: 0.1873, l_elbow: 0.7987, r_shoulder_pitch: 0.7384, r_shoulder_roll: -0.4671, r_elbow: 1.8373, l_hip_yaw: -0.0458,
    l_hip_roll: 0.0436, l_hip_pitch: 0.5518, l_knee: 0.6844, l_ankle_pitch: 0.2292, l_ankle_roll: -0.0052, r_hip_yaw: -0.0436, r_hip_roll: 0.0659, r_hip_pitch: 0.3688, r_knee: 0.6427, r_ankle_pitch: 0.3706,
    r_ankle_roll: -0.0276}
- beat: 3.75
  pose: {head_pan: -0.0819, head_tilt: -0.0983, l_shoulder_pitch: 0.4047, l_shoulder_roll: 0.1842, l_elbow: 0.7988, r_shoulder_pitch: 0.7315, r_shoulder_roll: -0.4689, r_elbow: 1.8385, l_hip_yaw: -0.0492,
    l_hip_roll: 0.0449, l_hip_pitch: 0.5465, l_knee: 0.6886, l_ankle_pitch: 0.2335, l_ankle_roll: -0.0056, r_hip_yaw: -0.0472, r_hip_roll: 0.0672, r_hip_pitch: 0.3602, r_knee: 0.6428, r_ankle_pitch: 0.3741,
    r_ankle_roll: -0.028}
- beat: 3.875
  pose: {head_pan: -0.084, head_tilt: -0.0962, l_shoulder_pitch: 0.3933, l_shoulder_roll: 0.1829, l_elbow: 0.8017, r_shoulder_pitch: 0.7262, r_shoulder_roll: -0.4684, r_elbow: 1.838, l_hip_yaw: -0.0504,
    l_hip_roll: 0.0457, l_hip_pitch: 0.5443, l_knee: 0.6906, l_ankle_pitch: 0.2356, l_ankle_roll: -0.0059, r_hip_yaw: -0.0484, r_hip_roll: 0.0679, r_hip_pitch: 0.3565, r_knee: 0.6425, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0282}
- beat: 4
  pose: {head_pan: -0.0873, head_tilt: -0.0917, l_shoulder_pitch: 0.3846, l_shoulder_roll: 0.1855, l_elbow: 0.8081, r_shoulder_pitch: 0.727, r_shoulder_roll: -0.4651, r_elbow: 1.8374, l_hip_yaw: -0.0476,
    l_hip_roll: 0.047, l_hip_pitch: 0.548, l_knee: 0.69, l_ankle_pitch: 0.2345, l_ankle_roll: -0.0063, r_hip_yaw: -0.0456, r_hip_roll: 0.0692, r_hip_pitch: 0.3606, r_knee: 0.6409, r_ankle_pitch: 0.373,
    r_ankle_roll: -0.0286}
- beat: 4.125
  pose: {head_pan: -0.0904, head_tilt: -0.0858, l_shoulder_pitch: 0.3794, l_shoulder_roll: 0.1927, l_elbow: 0.816, r_shoulder_pitch: 0.735, r_shoulder_roll: -0.4587, r_elbow: 1.8365, l_hip_yaw: -0.0399,
    l_hip_roll: 0.0487, l_hip_pitch: 0.5574, l_knee: 0.6869, l_ankle_pitch: 0.2302, l_ankle_roll: -0.007, r_hip_yaw: -0.0377, r_hip_roll: 0.0709, r_hip_pitch: 0.3725, r_knee: 0.6377, r_ankle_pitch: 0.3662,
    r_ankle_roll: -0.0293}
- beat: 4.25
  pose: {head_pan: -0.092, head_tilt: -0.0813, l_shoulder_pitch: 0.377, l_shoulder_roll: 0.2026, l_elbow: 0.8198, r_shoulder_pitch: 0.7444, r_shoulder_roll: -0.4498, r_elbow: 1.8352, l_hip_yaw: -0.0293,
    l_hip_roll: 0.0496, l_hip_pitch: 0.5684, l_knee: 0.6826, l_ankle_pitch: 0.2251, l_ankle_roll: -0.0074, r_hip_yaw: -0.0268, r_hip_roll: 0.0719, r_hip_pitch: 0.3875, r_knee: 0.6343, r_ankle_pitch: 0.3578,
    r_ankle_roll: -0.0299}
- beat: 4.375
  pose: {head_pan: -0.0918, head_tilt: -0.0804, l_shoulder_pitch: 0.3762, l_shoulder_roll: 0.2111, l_elbow: 0.8164, r_shoulder_pitch: 0.7468, r_shoulder_roll: -0.4427, r_elbow: 1.8351, l_hip_yaw: -0.0207,
    l_hip_roll: 0.0491, l_hip_pitch: 0.5755, l_knee: 0.679, l_ankle_pitch: 0.2214, l_ankle_roll: -0.0074, r_hip_yaw: -0.018, r_hip_roll: 0.0715, r_hip_pitch: 0.3985, r_knee: 0.6325, r_ankle_pitch: 0.352,
    r_ankle_roll: -0.0299}
- beat: 4.5
  pose: {head_pan: -0.0904, head_tilt: -0.0828, l_shoulder_pitch: 0.3762, l_shoulder_roll: 0.2148, l_elbow: 0.8078, r_shoulder_pitch: 0.7388, r_shoulder_roll: -0.4411, r_elbow: 1.8376, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0474, l_hip_pitch: 0.5765, l_knee: 0.6771, l_ankle_pitch: 0.2202, l_ankle_roll: -0.0068, r_hip_yaw: -0.0156, r_hip_roll: 0.0698, r_hip_pitch: 0.4016, r_knee: 0.6329, r_ankle_pitch: 0.351,
    r_ankle_roll: -0.0294}
- beat: 4.625
  pose: {head_pan: -0.089, head_tilt: -0.0862, l_shoulder_pitch: 0.3755, l_shoulder_roll: 0.2148, l_elbow: 0.7999, r_shoulder_pitch: 0.7251, r_shoulder_roll: -0.4435, r_elbow: 1.8408, l_hip_yaw: -0.022,
    l_hip_roll: 0.0463, l_hip_pitch: 0.5736, l_knee: 0.6771, l_ankle_pitch: 0.2209, l_ankle_roll: -0.0065, r_hip_yaw: -0.0193, r_hip_roll: 0.0687, r_hip_pitch: 0.3983, r_knee: 0.6345, r_ankle_pitch: 0.3537,
    r_ankle_roll: -0.0291}
- beat: 4.75
  pose: {head_pan: -0.0879, head_tilt: -0.0885, l_shoulder_pitch: 0.3733, l_shoulder_roll: 0.2142, l_elbow: 0.7942, r_shoulder_pitch: 0.7103, r_shoulder_roll: -0.4469, r_elbow: 1.8431, l_hip_yaw: -0.0313,
    l_hip_roll: 0.0479, l_hip_pitch: 0.5689, l_knee: 0.68, l_ankle_pitch: 0.2234, l_ankle_roll: -0.0072, r_hip_yaw: -0.0288, r_hip_roll: 0.0703, r_hip_pitch: 0.3893, r_knee: 0.6356, r_ankle_pitch: 0.3586,
    r_ankle_roll: -0.0296}
- beat: 4.875
  pose: {head_pan: -0.0869, head_tilt: -0.0895, l_shoulder_pitch: 0.3709, l_shoulder_roll: 0.2148, l_elbow: 0.787, r_shoulder_pitch: 0.6969, r_shoulder_roll: -0.4502, r_elbow: 1.8448, l_hip_yaw: -0.0442,
    l_hip_roll: 0.0526, l_hip_pitch: 0.5635, l_knee: 0.6859, l_ankle_pitch: 0.2276, l_ankle_roll: -0.0089, r_hip_yaw: -0.0419, r_hip_roll: 0.0746, r_hip_pitch: 0.3762, r_knee: 0.6354, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0311}
- beat: 5
  pose: {head_pan: -0.0861, head_tilt: -0.0902, l_shoulder_pitch: 0.3678, l_shoulder_roll: 0.2155, l_elbow: 0.7769, r_shoulder_pitch: 0.6851, r_shoulder_roll: -0.4556, r_elbow: 1.8453, l_hip_yaw: -0.0604,
    l_hip_roll: 0.059, l_hip_pitch: 0.557, l_knee: 0.6942, l_ankle_pitch: 0.2333, l_ankle_roll: -0.0114, r_hip_yaw: -0.0583, r_hip_roll: 0.0807, r_hip_pitch: 0.3593, r_knee: 0.6346, r_ankle_pitch: 0.3716,
    r_ankle_roll: -0.0332}
- beat: 5.125
  pose: {head_pan: -0.0852, head_tilt: -0.0918, l_shoulder_pitch: 0.3613, l_shoulder_roll: 0.2138, l_elbow: 0.7664, r_shoulder_pitch: 0.6752, r_shoulder_roll: -0.4632, r_elbow: 1.8433, l_hip_yaw: -0.0772,
    l_hip_roll: 0.0643, l_hip_pitch: 0.5496, l_knee: 0.7025, l_ankle_pitch: 0.2394, l_ankle_roll: -0.0134, r_hip_yaw: -0.0753, r_hip_roll: 0.0855, r_hip_pitch: 0.3415, r_knee: 0.6343, r_ankle_pitch: 0.3794,
    r_ankle_roll: -0.0347}
- beat: 5.25
  pose: {head_pan: -0.0843, head_tilt: -0.0938, l_shoulder_pitch: 0.3495, l_shoulder_roll: 0.2085, l_elbow: 0.7565, r_shoulder_pitch: 0.6681, r_shoulder_roll: -0.4721, r_elbow: 1.8406, l_hip_yaw: -0.0917,
    l_hip_roll: 0.0671, l_hip_pitch: 0.5422, l_knee: 0.7091, l_ankle_pitch: 0.2447, l_ankle_roll: -0.0144, r_hip_yaw: -0.09, r_hip_roll: 0.0878, r_hip_pitch: 0.326, r_knee: 0.6348, r_ankle_pitch: 0.3867,
    r_ankle_roll: -0.0353}
- beat: 5.375
  pose: {head_pan: -0.0834, head_tilt: -0.0946, l_shoulder_pitch: 0.3366, l_shoulder_roll: 0.2037, l_elbow: 0.7489, r_shoulder_pitch: 0.6649, r_shoulder_roll: -0.4789, r_elbow: 1.8402, l_hip_yaw: -0.1028,
    l_hip_roll: 0.0692, l_hip_pitch: 0.5372, l_knee: 0.714, l_ankle_pitch: 0.2485, l_ankle_roll: -0.0152, r_hip_yaw: -0.1014, r_hip_roll: 0.0896, r_hip_pitch: 0.3147, r_knee: 0.635, r_ankle_pitch: 0.3921,
    r_ankle_roll: -0.0356}
- beat: 5.5
  pose: {head_pan: -0.0825, head_tilt: -0.094, l_shoulder_pitch: 0.327, l_shoulder_roll: 0.2019, l_elbow: 0.7451, r_shoulder_pitch: 0.6671, r_shoulder_roll: -0.4798, r_elbow: 1.8402, l_hip_yaw: -0.1096,
    l_hip_roll: 0.0715, l_hip_pitch: 0.5361, l_knee: 0.7167, l_ankle_pitch: 0.2499, l_ankle_roll: -0.0161, r_hip_yaw: -0.1082, r_hip_roll: 0.0915, r_hip_pitch: 0.3095, r_knee: 0.6344, r_ankle_pitch: 0.3944,
    r_ankle_roll: -0.0362}
- beat: 5.625
  pose: {head_pan: -0.0815, head_tilt: -0.0932, l_shoulder_pitch: 0.3217, l_shoulder_roll: 0.2013, l_elbow: 0.7424, r_shoulder_pitch: 0.6719, r_shoulder_roll: -0.4764, r_elbow: 1.8393, l_hip_yaw: -0.1134,
    l_hip_roll: 0.0734, l_hip_pitch: 0.5369, l_knee: 0.7178, l_ankle_pitch: 0.25, l_ankle_roll: -0.0169, r_hip_yaw: -0.112, r_hip_roll: 0.0932, r_hip_pitch: 0.308, r_knee: 0.6336, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0368}
- beat: 5.75
  pose: {head_pan: -0.0805, head_tilt: -0.093, l_shoulder_pitch: 0.32, l_shoulder_roll: 0.2004, l_elbow: 0.7398, r_shoulder_pitch: 0.6763, r_shoulder_roll: -0.4723, r_elbow: 1.8392, l_hip_yaw: -0.1154,
    l_hip_roll: 0.0744, l_hip_pitch: 0.5376, l_knee: 0.7181, l_ankle_pitch: 0.2498, l_ankle_roll: -0.0173, r_hip_yaw: -0.114, r_hip_roll: 0.0941, r_hip_pitch: 0.3076, r_knee: 0.6333, r_ankle_pitch: 0.395,
    r_ankle_roll: -0.0371}
- beat: 5.875
  pose: {head_pan: -0.0794, head_tilt: -0.0925, l_shoulder_pitch: 0.3207, l_shoulder_roll: 0.1988, l_elbow: 0.7389, r_shoulder_pitch: 0.6795, r_shoulder_roll: -0.4694, r_elbow: 1.8401, l_hip_yaw: -0.1165,
    l_hip_roll: 0.0744, l_hip_pitch: 0.5376, l_knee: 0.7181, l_ankle_pitch: 0.2496, l_ankle_roll: -0.0174, r_hip_yaw: -0.1151, r_hip_roll: 0.0942, r_hip_pitch: 0.3073, r_knee: 0.6334, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0371}
- beat: 6
  pose: {head_pan: -0.078, head_tilt: -0.0912, l_shoulder_pitch: 0.3237, l_shoulder_roll: 0.197, l_elbow: 0.7399, r_shoulder_pitch: 0.6826, r_shoulder_roll: -0.4676, r_elbow: 1.8405, l_hip_yaw: -0.1165,
    l_hip_roll: 0.0737, l_hip_pitch: 0.5376, l_knee: 0.7174, l_ankle_pitch: 0.249, l_ankle_roll: -0.0171, r_hip_yaw: -0.1151, r_hip_roll: 0.0935, r_hip_pitch: 0.3079, r_knee: 0.6338, r_ankle_pitch: 0.3953,
    r_ankle_roll: -0.0369}
- beat: 6.125
  pose: {head_pan: -0.0756, head_tilt: -0.0892, l_shoulder_pitch: 0.3281, l_shoulder_roll: 0.1953, l_elbow: 0.7416, r_shoulder_pitch: 0.687, r_shoulder_roll: -0.4662, r_elbow: 1.8403, l_hip_yaw: -0.1148,
    l_hip_roll: 0.0724, l_hip_pitch: 0.5382, l_knee: 0.7157, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0166, r_hip_yaw: -0.1134, r_hip_roll: 0.0922, r_hip_pitch: 0.3102, r_knee: 0.6345, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0365}
- beat: 6.25
  pose: {head_pan: -0.0705, head_tilt: -0.0872, l_shoulder_pitch: 0.3326, l_shoulder_roll: 0.1942, l_elbow: 0.7432, r_shoulder_pitch: 0.692, r_shoulder_roll: -0.4654, r_elbow: 1.84, l_hip_yaw: -0.1113,
    l_hip_roll: 0.0707, l_hip_pitch: 0.5394, l_knee: 0.7134, l_ankle_pitch: 0.2462, l_ankle_roll: -0.016, r_hip_yaw: -0.1099, r_hip_roll: 0.0907, r_hip_pitch: 0.3141, r_knee: 0.6351, r_ankle_pitch: 0.3933,
    r_ankle_roll: -0.036}
- beat: 6.375
  pose: {head_pan: -0.0603, head_tilt: -0.0859, l_shoulder_pitch: 0.3363, l_shoulder_roll: 0.1937, l_elbow: 0.7451, r_shoulder_pitch: 0.6948, r_shoulder_roll: -0.4656, r_elbow: 1.8405, l_hip_yaw: -0.1065,
    l_hip_roll: 0.0693, l_hip_pitch: 0.5408, l_knee: 0.7112, l_ankle_pitch: 0.2448, l_ankle_roll: -0.0154, r_hip_yaw: -0.105, r_hip_roll: 0.0896, r_hip_pitch: 0.3185, r_knee: 0.6353, r_ankle_pitch: 0.3913,
    r_ankle_roll: -0.0357}
- beat: 6.5
  pose: {head_pan: -0.0434, head_tilt: -0.0865, l_shoulder_pitch: 0.3399, l_shoulder_roll: 0.1941, l_elbow: 0.7475, r_shoulder_pitch: 0.6946, r_shoulder_roll: -0.467, r_elbow: 1.8413, l_hip_yaw: -0.1011,
    l_hip_roll: 0.0691, l_hip_pitch: 0.5425, l_knee: 0.7102, l_ankle_pitch: 0.2442, l_ankle_roll: -0.0152, r_hip_yaw: -0.0996, r_hip_roll: 0.0895, r_hip_pitch: 0.3223, r_knee: 0.6347, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0357}
- beat: 6.625
  pose: {head_pan: -0.0212, head_tilt: -0.0926, l_shoulder_pitch: 0.343, l_shoulder_roll: 0.1958, l_elbow: 0.7513, r_shoulder_pitch: 0.6929, r_shoulder_roll: -0.4685, r_elbow: 1.8415, l_hip_yaw: -0.095,
    l_hip_roll: 0.0703, l_hip_pitch: 0.5446, l_knee: 0.7104, l_ankle_pitch: 0.2442, l_ankle_roll: -0.0156, r_hip_yaw: -0.0934, r_hip_roll: 0.0909, r_hip_pitch: 0.3257, r_knee: 0.6333, r_ankle_pitch: 0.3862,
    r_ankle_roll: -0.0362}
- beat: 6.75
  pose: {head_pan: 0.001, head_tilt: -0.106, l_shoulder_pitch: 0.3456, l_shoulder_roll: 0.1983, l_elbow: 0.7563, r_shoulder_pitch: 0.6918, r_shoulder_roll: -0.4694, r_elbow: 1.8413, l_hip_yaw: -0.0879,
    l_hip_roll: 0.0719, l_hip_pitch: 0.5476, l_knee: 0.7105, l_ankle_pitch: 0.2441, l_ankle_roll: -0.0161, r_hip_yaw: -0.0862, r_hip_roll: 0.0927, r_hip_pitch: 0.3301, r_knee: 0.6314, r_ankle_pitch: 0.3826,
    r_ankle_roll: -0.0369}
- beat: 6.875
  pose: {head_pan: 0.0171, head_tilt: -0.1252, l_shoulder_pitch: 0.3479, l_shoulder_roll: 0.2008, l_elbow: 0.7619, r_shoulder_pitch: 0.6914, r_shoulder_roll: -0.4696, r_elbow: 1.8415, l_hip_yaw: -0.0794,
    l_hip_roll: 0.0732, l_hip_pitch: 0.5515, l_knee: 0.7099, l_ankle_pitch: 0.2432, l_ankle_roll: -0.0164, r_hip_yaw: -0.0776, r_hip_roll: 0.0941, r_hip_pitch: 0.3362, r_knee: 0.6295, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0374}
- beat: 7
  pose: {head_pan: 0.0246, head_tilt: -0.1425, l_shoulder_pitch: 0.349, l_shoulder_roll: 0.2026, l_elbow: 0.7685, r_shoulder_pitch: 0.6915, r_shoulder_roll: -0.4688, r_elbow: 1.8416, l_hip_yaw: -0.0697,
    l_hip_roll: 0.0737, l_hip_pitch: 0.5559, l_knee: 0.7085, l_ankle_pitch: 0.2419, l_ankle_roll: -0.0164, r_hip_yaw: -0.0678, r_hip_roll: 0.0948, r_hip_pitch: 0.3438, r_knee: 0.6277, r_ankle_pitch: 0.3733,
    r_ankle_roll: -0.0377}
- beat: 7.125
  pose: {head_pan: 0.0236, head_tilt: -0.1507, l_shoulder_pitch: 0.3471, l_shoulder_roll: 0.2037, l_elbow: 0.7764, r_shoulder_pitch: 0.6935, r_shoulder_roll: -0.4659, r_elbow: 1.8405, l_hip_yaw: -0.0582,
    l_hip_roll: 0.0728, l_hip_pitch: 0.56, l_knee: 0.7063, l_ankle_pitch: 0.2404, l_ankle_roll: -0.0159, r_hip_yaw: -0.0562, r_hip_roll: 0.0942, r_hip_pitch: 0.3522, r_knee: 0.6263, r_ankle_pitch: 0.3682,
    r_ankle_roll: -0.0375}
- beat: 7.25
  pose: {head_pan: 0.0194, head_tilt: -0.1505, l_shoulder_pitch: 0.3436, l_shoulder_roll: 0.2039, l_elbow: 0.7824, r_shoulder_pitch: 0.6972, r_shoulder_roll: -0.4613, r_elbow: 1.8389, l_hip_yaw: -0.0456,
    l_hip_roll: 0.0706, l_hip_pitch: 0.5628, l_knee: 0.7039, l_ankle_pitch: 0.2394, l_ankle_roll: -0.015, r_hip_yaw: -0.0435, r_hip_roll: 0.0923, r_hip_pitch: 0.3604, r_knee: 0.6254, r_ankle_pitch: 0.3636,
    r_ankle_roll: -0.0368}
- beat: 7.375
  pose: {head_pan: 0.0154, head_tilt: -0.1457, l_shoulder_pitch: 0.3414, l_shoulder_roll: 0.2031, l_elbow: 0.7829, r_shoulder_pitch: 0.7014, r_shoulder_roll: -0.4561, r_elbow: 1.8377, l_hip_yaw: -0.0331,
    l_hip_roll: 0.067, l_hip_pitch: 0.5634, l_knee: 0.7016, l_ankle_pitch: 0.2392, l_ankle_roll: -0.0136, r_hip_yaw: -0.0308, r_hip_roll: 0.089, r_hip_pitch: 0.3667, r_knee: 0.6256, r_ankle_pitch: 0.3601,
    r_ankle_roll: -0.0356}
- beat: 7.5
  pose: {head_pan: 0.013, head_tilt: -0.1417, l_shoulder_pitch: 0.3418, l_shoulder_roll: 0.2016, l_elbow: 0.7803, r_shoulder_pitch: 0.7048, r_shoulder_roll: -0.4512, r_elbow: 1.8377, l_hip_yaw: -0.0215,
    l_hip_roll: 0.0632, l_hip_pitch: 0.5626, l_knee: 0.6998, l_ankle_pitch: 0.2397, l_ankle_roll: -0.0121, r_hip_yaw: -0.0192, r_hip_roll: 0.0854, r_hip_pitch: 0.3713, r_knee: 0.6261, r_ankle_pitch: 0.3576,
    r_ankle_roll: -0.0344}
- beat: 7.625
  pose: {head_pan: 0.0121, head_tilt: -0.1403, l_shoulder_pitch: 0.3445, l_shoulder_roll: 0.1996, l_elbow: 0.7785, r_shoulder_pitch: 0.707, r_shoulder_roll: -0.4481, r_elbow: 1.8392, l_hip_yaw: -0.0118,
    l_hip_roll: 0.0602, l_hip_pitch: 0.5611, l_knee: 0.6989, l_ankle_pitch: 0.2408, l_ankle_roll: -0.011, r_hip_yaw: -0.0095, r_hip_roll: 0.0825, r_hip_pitch: 0.3741, r_knee: 0.6266, r_ankle_pitch: 0.3557,
    r_ankle_roll: -0.0333}
- beat: 7.75
  pose: {head_pan: 0.0118, head_tilt: -0.1398, l_shoulder_pitch: 0.3478, l_shoulder_roll: 0.1979, l_elbow: 0.7794, r_shoulder_pitch: 0.7078, r_shoulder_roll: -0.4474, r_elbow: 1.8411, l_hip_yaw: -0.0039,
    l_hip_roll: 0.0585, l_hip_pitch: 0.5598, l_knee: 0.6989, l_ankle_pitch: 0.2421, l_ankle_roll: -0.0102, r_hip_yaw: -0.0016, r_hip_roll: 0.0808, r_hip_pitch: 0.3756, r_knee: 0.6267, r_ankle_pitch: 0.3543,
    r_ankle_roll: -0.0326}
- beat: 7.875
  pose: {head_pan: 0.0113, head_tilt: -0.1386, l_shoulder_pitch: 0.3511, l_shoulder_roll: 0.1967, l_elbow: 0.7809, r_shoulder_pitch: 0.7072, r_shoulder_roll: -0.4491, r_elbow: 1.8418, l_hip_yaw: 0.0018,
    l_hip_roll: 0.0579, l_hip_pitch: 0.5587, l_knee: 0.6996, l_ankle_pitch: 0.2436, l_ankle_roll: -0.0099, r_hip_yaw: 0.0041, r_hip_roll: 0.0802, r_hip_pitch: 0.3761, r_knee: 0.6264, r_ankle_pitch: 0.3532,
    r_ankle_roll: -0.0323}
- beat: 8
  pose: {head_pan: 0.0108, head_tilt: -0.1364, l_shoulder_pitch: 0.3543, l_shoulder_roll: 0.1958, l_elbow: 0.7813, r_shoulder_pitch: 0.7061, r_shoulder_roll: -0.4519, r_elbow: 1.8412, l_hip_yaw: 0.0058,
    l_hip_roll: 0.0578, l_hip_pitch: 0.5578, l_knee: 0.7005, l_ankle_pitch: 0.245, l_ankle_roll: -0.0098, r_hip_yaw: 0.0081, r_hip_roll: 0.0801, r_hip_pitch: 0.3759, r_knee: 0.626, r_ankle_pitch: 0.3525,
    r_ankle_roll: -0.0322}
- beat: 8.125
  pose: {head_pan: 0.01, head_tilt: -0.1325, l_shoulder_pitch: 0.357, l_shoulder_roll: 0.1952, l_elbow: 0.781, r_shoulder_pitch: 0.7052, r_shoulder_roll: -0.4543, r_elbow: 1.8401, l_hip_yaw: 0.0083, l_hip_roll: 0.0579,
    l_hip_pitch: 0.557, l_knee: 0.7014, l_ankle_pitch: 0.2461, l_ankle_roll: -0.0097, r_hip_yaw: 0.0105, r_hip_roll: 0.0802, r_hip_pitch: 0.3754, r_knee: 0.6257, r_ankle_pitch: 0.3521, r_ankle_roll: -0.0322}
- beat: 8.25
  pose: {head_pan: 0.0084, head_tilt: -0.1266, l_shoulder_pitch: 0.3588, l_shoulder_roll: 0.1944, l_elbow: 0.7807, r_shoulder_pitch: 0.7045, r_shoulder_roll: -0.4556, r_elbow: 1.8396, l_hip_yaw: 0.0096,
    l_hip_roll: 0.0579, l_hip_pitch: 0.556, l_knee: 0.7022, l_ankle_pitch: 0.2471, l_ankle_roll: -0.0097, r_hip_yaw: 0.0118, r_hip_roll: 0.0803, r_hip_pitch: 0.3745, r_knee: 0.6256, r_ankle_pitch: 0.3522,
    r_ankle_roll: -0.0321}
- beat: 8.375
  pose: {head_pan: 0.0053, head_tilt: -0.1179, l_shoulder_pitch: 0.3596, l_shoulder_roll: 0.193, l_elbow: 0.7803, r_shoulder_pitch: 0.7037, r_shoulder_roll: -0.4557, r_elbow: 1.8401, l_hip_yaw: 0.0098,
    l_hip_roll: 0.0576, l_hip_pitch: 0.5545, l_knee: 0.7027, l_ankle_pitch: 0.248, l_ankle_roll: -0.0095, r_hip_yaw: 0.0121, r_hip_roll: 0.08, r_hip_pitch: 0.373, r_knee: 0.626, r_ankle_pitch: 0.3529, r_ankle_roll: -0.032}
- beat: 8.5
  pose: {head_pan: -0.0, head_tilt: -0.1064, l_shoulder_pitch: 0.3594, l_shoulder_roll: 0.191, l_elbow: 0.7798, r_shoulder_pitch: 0.7025, r_shoulder_roll: -0.4552, r_elbow: 1.841, l_hip_yaw: 0.0092, l_hip_roll: 0.0568,
    l_hip_pitch: 0.5526, l_knee: 0.7028, l_ankle_pitch: 0.2487, l_ankle_roll: -0.0092, r_hip_yaw: 0.0114, r_hip_roll: 0.0792, r_hip_pitch: 0.3713, r_knee: 0.6268, r_ankle_pitch: 0.3542, r_ankle_roll: -0.0317}
- beat: 8.625
  pose: {head_pan: -0.0077, head_tilt: -0.0935, l_shoulder_pitch: 0.3584, l_shoulder_roll: 0.1891, l_elbow: 0.7793, r_shoulder_pitch: 0.7016, r_shoulder_roll: -0.4548, r_elbow: 1.8415, l_hip_yaw: 0.008,
    l_hip_roll: 0.0556, l_hip_pitch: 0.5506, l_knee: 0.7026, l_ankle_pitch: 0.2492, l_ankle_roll: -0.0088, r_hip_yaw: 0.0102, r_hip_roll: 0.078, r_hip_pitch: 0.3695, r_knee: 0.6279, r_ankle_pitch: 0.3557,
    r_ankle_roll: -0.0313}
- beat: 8.75
  pose: {head_pan: -0.0175, head_tilt: -0.0814, l_shoulder_pitch: 0.3569, l_shoulder_roll: 0.1878, l_elbow: 0.7785, r_shoulder_pitch: 0.7019, r_shoulder_roll: -0.4547, r_elbow: 1.841, l_hip_yaw: 0.0066,
    l_hip_roll: 0.054, l_hip_pitch: 0.5484, l_knee: 0.7021, l_ankle_pitch: 0.2495, l_ankle_roll: -0.0082, r_hip_yaw: 0.0088, r_hip_roll: 0.0764, r_hip_pitch: 0.3679, r_knee: 0.6293, r_ankle_pitch: 0.3573,
    r_ankle_roll: -0.0307}
- beat: 8.875
  pose: {head_pan: -0.0285, head_tilt: -0.0722, l_shoulder_pitch: 0.3549, l_shoulder_roll: 0.1872, l_elbow: 0.7773, r_shoulder_pitch: 0.7035, r_shoulder_roll: -0.455, r_elbow: 1.84, l_hip_yaw: 0.0054, l_hip_roll: 0.0519,
    l_hip_pitch: 0.5459, l_knee: 0.7012, l_ankle_pitch: 0.2497, l_ankle_roll: -0.0074, r_hip_yaw: 0.0076, r_hip_roll: 0.0743, r_hip_pitch: 0.3665, r_knee: 0.631, r_ankle_pitch: 0.3591, r_ankle_roll: -0.03}
- beat: 9
  pose: {head_pan: -0.0397, head_tilt: -0.0676, l_shoulder_pitch: 0.353, l_shoulder_roll: 0.1874, l_elbow: 0.7762, r_shoulder_pitch: 0.7057, r_shoulder_roll: -0.4556, r_elbow: 1.8396, l_hip_yaw: 0.0043,
    l_hip_roll: 0.049, l_hip_pitch: 0.5432, l_knee: 0.6998, l_ankle_pitch: 0.2497, l_ankle_roll: -0.0065, r_hip_yaw: 0.0064, r_hip_roll: 0.0716, r_hip_pitch: 0.3652, r_knee: 0.6331, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.0291}
- beat: 9.125
  pose: {head_pan: -0.0508, head_tilt: -0.067, l_shoulder_pitch: 0.3516, l_shoulder_roll: 0.1879, l_elbow: 0.7755, r_shoulder_pitch: 0.7075, r_shoulder_roll: -0.4566, r_elbow: 1.84, l_hip_yaw: 0.0029, l_hip_roll: 0.0457,
    l_hip_pitch: 0.5403, l_knee: 0.698, l_ankle_pitch: 0.2493, l_ankle_roll: -0.0053, r_hip_yaw: 0.005, r_hip_roll: 0.0683, r_hip_pitch: 0.3641, r_knee: 0.6356, r_ankle_pitch: 0.3632, r_ankle_roll: -0.028}
- beat: 9.25
  pose: {head_pan: -0.0613, head_tilt: -0.0708, l_shoulder_pitch: 0.3509, l_shoulder_roll: 0.1879, l_elbow: 0.7753, r_shoulder_pitch: 0.7084, r_shoulder_roll: -0.4573, r_elbow: 1.8405, l_hip_yaw: 0.0009,
    l_hip_roll: 0.0419, l_hip_pitch: 0.5377, l_knee: 0.6955, l_ankle_pitch: 0.2484, l_ankle_roll: -0.004, r_hip_yaw: 0.003, r_hip_roll: 0.0646, r_hip_pitch: 0.3636, r_knee: 0.6384, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0268}
- beat: 9.375
  pose: {head_pan: -0.0705, head_tilt: -0.0777, l_shoulder_pitch: 0.3509, l_shoulder_roll: 0.187, l_elbow: 0.7753, r_shoulder_pitch: 0.7084, r_shoulder_roll: -0.458, r_elbow: 1.8407, l_hip_yaw: -0.0019,
    l_hip_roll: 0.0377, l_hip_pitch: 0.5354, l_knee: 0.6925, l_ankle_pitch: 0.2468, l_ankle_roll: -0.0026, r_hip_yaw: 0.0002, r_hip_roll: 0.0604, r_hip_pitch: 0.3636, r_knee: 0.6415, r_ankle_pitch: 0.3678,
    r_ankle_roll: -0.0254}
- beat: 9.5
  pose: {head_pan: -0.0765, head_tilt: -0.087, l_shoulder_pitch: 0.3519, l_shoulder_roll: 0.1847, l_elbow: 0.776, r_shoulder_pitch: 0.7067, r_shoulder_roll: -0.4591, r_elbow: 1.8408, l_hip_yaw: -0.0062,
    l_hip_roll: 0.0333, l_hip_pitch: 0.5341, l_knee: 0.6888, l_ankle_pitch: 0.2443, l_ankle_roll: -0.0011, r_hip_yaw: -0.0041, r_hip_roll: 0.0561, r_hip_pitch: 0.3643, r_knee: 0.6447, r_ankle_pitch: 0.3701,
    r_ankle_roll: -0.024}
- beat: 9.625
  pose: {head_pan: -0.0795, head_tilt: -0.0964, l_shoulder_pitch: 0.3537, l_shoulder_roll: 0.1819, l_elbow: 0.7769, r_shoulder_pitch: 0.7038, r_shoulder_roll: -0.4604, r_elbow: 1.8408, l_hip_yaw: -0.0118,
    l_hip_roll: 0.0296, l_hip_pitch: 0.5338, l_knee: 0.685, l_ankle_pitch: 0.2413, l_ankle_roll: 0.0002, r_hip_yaw: -0.0098, r_hip_roll: 0.0524, r_hip_pitch: 0.3655, r_knee: 0.6477, r_ankle_pitch: 0.3723,
    r_ankle_roll: -0.0227}
- beat: 9.75
  pose: {head_pan: -0.0795, head_tilt: -0.1049, l_shoulder_pitch: 0.3563, l_shoulder_roll: 0.1794, l_elbow: 0.7769, r_shoulder_pitch: 0.7003, r_shoulder_roll: -0.4615, r_elbow: 1.8401, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0273, l_hip_pitch: 0.5346, l_knee: 0.6819, l_ankle_pitch: 0.2381, l_ankle_roll: 0.001, r_hip_yaw: -0.0167, r_hip_roll: 0.0501, r_hip_pitch: 0.3666, r_knee: 0.6499, r_ankle_pitch: 0.3741,
    r_ankle_roll: -0.022}
- beat: 9.875
  pose: {head_pan: -0.0783, head_tilt: -0.112, l_shoulder_pitch: 0.3589, l_shoulder_roll: 0.1774, l_elbow: 0.7766, r_shoulder_pitch: 0.6973, r_shoulder_roll: -0.4624, r_elbow: 1.8393, l_hip_yaw: -0.0266,
    l_hip_roll: 0.0264, l_hip_pitch: 0.5361, l_knee: 0.6795, l_ankle_pitch: 0.235, l_ankle_roll: 0.0012, r_hip_yaw: -0.0245, r_hip_roll: 0.0491, r_hip_pitch: 0.3673, r_knee: 0.6513, r_ankle_pitch: 0.3757,
    r_ankle_roll: -0.0217}
- beat: 10
  pose: {head_pan: -0.0772, head_tilt: -0.1172, l_shoulder_pitch: 0.3613, l_shoulder_roll: 0.1761, l_elbow: 0.7769, r_shoulder_pitch: 0.6953, r_shoulder_roll: -0.4635, r_elbow: 1.8391, l_hip_yaw: -0.035,
    l_hip_roll: 0.0268, l_hip_pitch: 0.5382, l_knee: 0.678, l_ankle_pitch: 0.2322, l_ankle_roll: 0.001, r_hip_yaw: -0.0329, r_hip_roll: 0.0495, r_hip_pitch: 0.3675, r_knee: 0.6519, r_ankle_pitch: 0.377,
    r_ankle_roll: -0.0218}
- beat: 10.125
  pose: {head_pan: -0.0763, head_tilt: -0.1208, l_shoulder_pitch: 0.3633, l_shoulder_roll: 0.1749, l_elbow: 0.7775, r_shoulder_pitch: 0.6946, r_shoulder_roll: -0.4645, r_elbow: 1.839, l_hip_yaw: -0.0437,
    l_hip_roll: 0.028, l_hip_pitch: 0.5405, l_knee: 0.6769, l_ankle_pitch: 0.2297, l_ankle_roll: 0.0004, r_hip_yaw: -0.0416, r_hip_roll: 0.0505, r_hip_pitch: 0.3673, r_knee: 0.6522, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0222}
- beat: 10.25
  pose: {head_pan: -0.075, head_tilt: -0.1223, l_shoulder_pitch: 0.3648, l_shoulder_roll: 0.1737, l_elbow: 0.7778, r_shoulder_pitch: 0.6953, r_shoulder_roll: -0.4644, r_elbow: 1.8385, l_hip_yaw: -0.052,
    l_hip_roll: 0.0295, l_hip_pitch: 0.5425, l_knee: 0.6764, l_ankle_pitch: 0.2276, l_ankle_roll: -0.0002, r_hip_yaw: -0.0499, r_hip_roll: 0.0519, r_hip_pitch: 0.3666, r_knee: 0.6522, r_ankle_pitch: 0.3794,
    r_ankle_roll: -0.0227}
- beat: 10.375
  pose: {head_pan: -0.0734, head_tilt: -0.1219, l_shoulder_pitch: 0.3655, l_shoulder_roll: 0.1728, l_elbow: 0.7783, r_shoulder_pitch: 0.6967, r_shoulder_roll: -0.4631, r_elbow: 1.8377, l_hip_yaw: -0.0596,
    l_hip_roll: 0.031, l_hip_pitch: 0.5439, l_knee: 0.6762, l_ankle_pitch: 0.2261, l_ankle_roll: -0.0009, r_hip_yaw: -0.0575, r_hip_roll: 0.0533, r_hip_pitch: 0.3654, r_knee: 0.6522, r_ankle_pitch: 0.3806,
    r_ankle_roll: -0.0232}
- beat: 10.5
  pose: {head_pan: -0.0719, head_tilt: -0.1206, l_shoulder_pitch: 0.3653, l_shoulder_roll: 0.1726, l_elbow: 0.7787, r_shoulder_pitch: 0.6977, r_shoulder_roll: -0.4608, r_elbow: 1.8374, l_hip_yaw: -0.0658,
    l_hip_roll: 0.0328, l_hip_pitch: 0.5447, l_knee: 0.6767, l_ankle_pitch: 0.2253, l_ankle_roll: -0.0017, r_hip_yaw: -0.0638, r_hip_roll: 0.0549, r_hip_pitch: 0.3636, r_knee: 0.6519, r_ankle_pitch: 0.3818,
    r_ankle_roll: -0.0238}
- beat: 10.625
  pose: {head_pan: -0.0706, head_tilt: -0.1182, l_shoulder_pitch: 0.3646, l_shoulder_roll: 0.1729, l_elbow: 0.779, r_shoulder_pitch: 0.6985, r_shoulder_roll: -0.4588, r_elbow: 1.838, l_hip_yaw: -0.0707,
    l_hip_roll: 0.0347, l_hip_pitch: 0.5453, l_knee: 0.6776, l_ankle_pitch: 0.2251, l_ankle_roll: -0.0024, r_hip_yaw: -0.0687, r_hip_roll: 0.0567, r_hip_pitch: 0.3617, r_knee: 0.6514, r_ankle_pitch: 0.3827,
    r_ankle_roll: -0.0245}
- beat: 10.75
  pose: {head_pan: -0.0681, head_tilt: -0.1131, l_shoulder_pitch: 0.3634, l_shoulder_roll: 0.1736, l_elbow: 0.7795, r_shoulder_pitch: 0.6994, r_shoulder_roll: -0.4581, r_elbow: 1.8388, l_hip_yaw: -0.0743,
    l_hip_roll: 0.0366, l_hip_pitch: 0.5457, l_knee: 0.6788, l_ankle_pitch: 0.2253, l_ankle_roll: -0.0032, r_hip_yaw: -0.0723, r_hip_roll: 0.0585, r_hip_pitch: 0.3597, r_knee: 0.6507, r_ankle_pitch: 0.3833,
    r_ankle_roll: -0.0251}
- beat: 10.875
  pose: {head_pan: -0.0616, head_tilt: -0.1035, l_shoulder_pitch: 0.3619, l_shoulder_roll: 0.1742, l_elbow: 0.7798, r_shoulder_pitch: 0.7003, r_shoulder_roll: -0.4582, r_elbow: 1.8386, l_hip_yaw: -0.0766,
    l_hip_roll: 0.0387, l_hip_pitch: 0.5457, l_knee: 0.6805, l_ankle_pitch: 0.2262, l_ankle_roll: -0.004, r_hip_yaw: -0.0746, r_hip_roll: 0.0604, r_hip_pitch: 0.3575, r_knee: 0.6497, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0258}
- beat: 11
  pose: {head_pan: -0.0488, head_tilt: -0.0911, l_shoulder_pitch: 0.3599, l_shoulder_roll: 0.1746, l_elbow: 0.7798, r_shoulder_pitch: 0.7009, r_shoulder_roll: -0.4586, r_elbow: 1.8376, l_hip_yaw: -0.0775,
    l_hip_roll: 0.0409, l_hip_pitch: 0.5454, l_knee: 0.6828, l_ankle_pitch: 0.2278, l_ankle_roll: -0.0048, r_hip_yaw: -0.0755, r_hip_roll: 0.0626, r_hip_pitch: 0.355, r_knee: 0.6484, r_ankle_pitch: 0.3839,
    r_ankle_roll: -0.0266}
- beat: 11.125
  pose: {head_pan: -0.0287, head_tilt: -0.0814, l_shoulder_pitch: 0.3579, l_shoulder_roll: 0.1746, l_elbow: 0.7796, r_shoulder_pitch: 0.7011, r_shoulder_roll: -0.4591, r_elbow: 1.8374, l_hip_yaw: -0.0768,
    l_hip_roll: 0.0433, l_hip_pitch: 0.545, l_knee: 0.6854, l_ankle_pitch: 0.2297, l_ankle_roll: -0.0056, r_hip_yaw: -0.0749, r_hip_roll: 0.065, r_hip_pitch: 0.3527, r_knee: 0.6469, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0274}
- beat: 11.25
  pose: {head_pan: -0.0049, head_tilt: -0.08, l_shoulder_pitch: 0.3564, l_shoulder_roll: 0.1741, l_elbow: 0.7793, r_shoulder_pitch: 0.7011, r_shoulder_roll: -0.4601, r_elbow: 1.8385, l_hip_yaw: -0.0748,
    l_hip_roll: 0.0457, l_hip_pitch: 0.545, l_knee: 0.6878, l_ankle_pitch: 0.2316, l_ankle_roll: -0.0064, r_hip_yaw: -0.0729, r_hip_roll: 0.0673, r_hip_pitch: 0.3513, r_knee: 0.6452, r_ankle_pitch: 0.3828,
    r_ankle_roll: -0.0282}
- beat: 11.375
  pose: {head_pan: 0.0175, head_tilt: -0.0898, l_shoulder_pitch: 0.3555, l_shoulder_roll: 0.1728, l_elbow: 0.7794, r_shoulder_pitch: 0.7014, r_shoulder_roll: -0.461, r_elbow: 1.84, l_hip_yaw: -0.0712, l_hip_roll: 0.0478,
    l_hip_pitch: 0.5458, l_knee: 0.6897, l_ankle_pitch: 0.2329, l_ankle_roll: -0.0071, r_hip_yaw: -0.0693, r_hip_roll: 0.0695, r_hip_pitch: 0.3514, r_knee: 0.6434, r_ankle_pitch: 0.3812, r_ankle_roll: -0.0289}
- beat: 11.5
  pose: {head_pan: 0.0338, head_tilt: -0.106, l_shoulder_pitch: 0.3541, l_shoulder_roll: 0.1714, l_elbow: 0.7803, r_shoulder_pitch: 0.7028, r_shoulder_roll: -0.4609, r_elbow: 1.8401, l_hip_yaw: -0.0659,
    l_hip_roll: 0.0493, l_hip_pitch: 0.5473, l_knee: 0.6908, l_ankle_pitch: 0.2337, l_ankle_roll: -0.0075, r_hip_yaw: -0.064, r_hip_roll: 0.0712, r_hip_pitch: 0.3533, r_knee: 0.6417, r_ankle_pitch: 0.3787,
    r_ankle_roll: -0.0294}
- beat: 11.625
  pose: {head_pan: 0.041, head_tilt: -0.1229, l_shoulder_pitch: 0.3517, l_shoulder_roll: 0.1704, l_elbow: 0.7816, r_shoulder_pitch: 0.7062, r_shoulder_roll: -0.4592, r_elbow: 1.839, l_hip_yaw: -0.0585,
    l_hip_roll: 0.0497, l_hip_pitch: 0.5491, l_knee: 0.6908, l_ankle_pitch: 0.2339, l_ankle_roll: -0.0075, r_hip_yaw: -0.0565, r_hip_roll: 0.0716, r_hip_pitch: 0.357, r_knee: 0.6404, r_ankle_pitch: 0.3757,
    r_ankle_roll: -0.0295}
- beat: 11.75
  pose: {head_pan: 0.0424, head_tilt: -0.1361, l_shoulder_pitch: 0.3489, l_shoulder_roll: 0.1703, l_elbow: 0.7826, r_shoulder_pitch: 0.7102, r_shoulder_roll: -0.4573, r_elbow: 1.8384, l_hip_yaw: -0.0498,
    l_hip_roll: 0.0489, l_hip_pitch: 0.5509, l_knee: 0.6899, l_ankle_pitch: 0.2338, l_ankle_roll: -0.0071, r_hip_yaw: -0.0477, r_hip_roll: 0.0711, r_hip_pitch: 0.3619, r_knee: 0.6394, r_ankle_pitch: 0.3724,
    r_ankle_roll: -0.0293}
- beat: 11.875
  pose: {head_pan: 0.0397, head_tilt: -0.1449, l_shoulder_pitch: 0.3463, l_shoulder_roll: 0.1712, l_elbow: 0.7833, r_shoulder_pitch: 0.7138, r_shoulder_roll: -0.456, r_elbow: 1.8387, l_hip_yaw: -0.0403,
    l_hip_roll: 0.0475, l_hip_pitch: 0.5526, l_knee: 0.6886, l_ankle_pitch: 0.2335, l_ankle_roll: -0.0065, r_hip_yaw: -0.0381, r_hip_roll: 0.0698, r_hip_pitch: 0.3673, r_knee: 0.6387, r_ankle_pitch: 0.369,
    r_ankle_roll: -0.0288}
- beat: 12
  pose: {head_pan: 0.0352, head_tilt: -0.1513, l_shoulder_pitch: 0.3435, l_shoulder_roll: 0.1728, l_elbow: 0.7842, r_shoulder_pitch: 0.7171, r_shoulder_roll: -0.4548, r_elbow: 1.8387, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0459, l_hip_pitch: 0.5541, l_knee: 0.6873, l_ankle_pitch: 0.2333, l_ankle_roll: -0.0058, r_hip_yaw: -0.0282, r_hip_roll: 0.0683, r_hip_pitch: 0.3727, r_knee: 0.6381, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0283}
- beat: 12.125
  pose: {head_pan: 0.0295, head_tilt: -0.1548, l_shoulder_pitch: 0.3394, l_shoulder_roll: 0.1751, l_elbow: 0.7862, r_shoulder_pitch: 0.7212, r_shoulder_roll: -0.4524, r_elbow: 1.8373, l_hip_yaw: -0.0198,
    l_hip_roll: 0.0439, l_hip_pitch: 0.5552, l_knee: 0.686, l_ankle_pitch: 0.2335, l_ankle_roll: -0.005, r_hip_yaw: -0.0175, r_hip_roll: 0.0664, r_hip_pitch: 0.3779, r_knee: 0.6375, r_ankle_pitch: 0.3624,
    r_ankle_roll: -0.0276}
- beat: 12.25
  pose: {head_pan: 0.0237, head_tilt: -0.1558, l_shoulder_pitch: 0.3342, l_shoulder_roll: 0.178, l_elbow: 0.7882, r_shoulder_pitch: 0.7267, r_shoulder_roll: -0.4488, r_elbow: 1.8354, l_hip_yaw: -0.0084,
    l_hip_roll: 0.0414, l_hip_pitch: 0.5555, l_knee: 0.6848, l_ankle_pitch: 0.234, l_ankle_roll: -0.004, r_hip_yaw: -0.006, r_hip_roll: 0.064, r_hip_pitch: 0.3828, r_knee: 0.6372, r_ankle_pitch: 0.3592,
    r_ankle_roll: -0.0268}
- beat: 12.375
  pose: {head_pan: 0.0191, head_tilt: -0.1552, l_shoulder_pitch: 0.3298, l_shoulder_roll: 0.1808, l_elbow: 0.7879, r_shoulder_pitch: 0.7333, r_shoulder_roll: -0.4444, r_elbow: 1.8346, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0384, l_hip_pitch: 0.5549, l_knee: 0.6837, l_ankle_pitch: 0.235, l_ankle_roll: -0.003, r_hip_yaw: 0.0057, r_hip_roll: 0.061, r_hip_pitch: 0.3871, r_knee: 0.6373, r_ankle_pitch: 0.3565,
    r_ankle_roll: -0.0257}
- beat: 12.5
  pose: {head_pan: 0.0161, head_tilt: -0.1543, l_shoulder_pitch: 0.3274, l_shoulder_roll: 0.1829, l_elbow: 0.7861, r_shoulder_pitch: 0.7389, r_shoulder_roll: -0.4405, r_elbow: 1.8351, l_hip_yaw: 0.0143,
    l_hip_roll: 0.0352, l_hip_pitch: 0.5536, l_knee: 0.6827, l_ankle_pitch: 0.2361, l_ankle_roll: -0.0018, r_hip_yaw: 0.0168, r_hip_roll: 0.0579, r_hip_pitch: 0.3905, r_knee: 0.6377, r_ankle_pitch: 0.3544,
    r_ankle_roll: -0.0246}
- beat: 12.625
  pose: {head_pan: 0.0145, head_tilt: -0.1536, l_shoulder_pitch: 0.3272, l_shoulder_roll: 0.1838, l_elbow: 0.7853, r_shoulder_pitch: 0.7419, r_shoulder_roll: -0.4383, r_elbow: 1.8361, l_hip_yaw: 0.0238,
    l_hip_roll: 0.0325, l_hip_pitch: 0.5519, l_knee: 0.6821, l_ankle_pitch: 0.2374, l_ankle_roll: -0.0008, r_hip_yaw: 0.0262, r_hip_roll: 0.0551, r_hip_pitch: 0.3928, r_knee: 0.6381, r_ankle_pitch: 0.3527,
    r_ankle_roll: -0.0236}
- beat: 12.75
  pose: {head_pan: 0.0137, head_tilt: -0.1531, l_shoulder_pitch: 0.3287, l_shoulder_roll: 0.1835, l_elbow: 0.7863, r_shoulder_pitch: 0.7417, r_shoulder_roll: -0.4382, r_elbow: 1.8367, l_hip_yaw: 0.0314,
    l_hip_roll: 0.0304, l_hip_pitch: 0.5503, l_knee: 0.6818, l_ankle_pitch: 0.2388, l_ankle_roll: -0.0001, r_hip_yaw: 0.0339, r_hip_roll: 0.053, r_hip_pitch: 0.3943, r_knee: 0.6384, r_ankle_pitch: 0.3515,
    r_ankle_roll: -0.0228}
- beat: 12.875
  pose: {head_pan: 0.0134, head_tilt: -0.1522, l_shoulder_pitch: 0.331, l_shoulder_roll: 0.1826, l_elbow: 0.7881, r_shoulder_pitch: 0.739, r_shoulder_roll: -0.4396, r_elbow: 1.8365, l_hip_yaw: 0.0376, l_hip_roll: 0.0291,
    l_hip_pitch: 0.5491, l_knee: 0.682, l_ankle_pitch: 0.24, l_ankle_roll: 0.0005, r_hip_yaw: 0.04, r_hip_roll: 0.0516, r_hip_pitch: 0.3951, r_knee: 0.6385, r_ankle_pitch: 0.3505, r_ankle_roll: -0.0222}
- beat: 13
  pose: {head_pan: 0.0133, head_tilt: -0.1512, l_shoulder_pitch: 0.3335, l_shoulder_roll: 0.1815, l_elbow: 0.7896, r_shoulder_pitch: 0.7348, r_shoulder_roll: -0.4417, r_elbow: 1.8357, l_hip_yaw: 0.0426,
    l_hip_roll: 0.0286, l_hip_pitch: 0.5481, l_knee: 0.6827, l_ankle_pitch: 0.2414, l_ankle_roll: 0.0007, r_hip_yaw: 0.045, r_hip_roll: 0.051, r_hip_pitch: 0.3955, r_knee: 0.6381, r_ankle_pitch: 0.3496,
    r_ankle_roll: -0.0219}
- beat: 13.125
  pose: {head_pan: 0.0134, head_tilt: -0.1498, l_shoulder_pitch: 0.3354, l_shoulder_roll: 0.1805, l_elbow: 0.7906, r_shoulder_pitch: 0.7301, r_shoulder_roll: -0.4436, r_elbow: 1.8351, l_hip_yaw: 0.0469,
    l_hip_roll: 0.0287, l_hip_pitch: 0.5476, l_knee: 0.6837, l_ankle_pitch: 0.2427, l_ankle_roll: 0.0008, r_hip_yaw: 0.0493, r_hip_roll: 0.0511, r_hip_pitch: 0.3956, r_knee: 0.6375, r_ankle_pitch: 0.3486,
    r_ankle_roll: -0.0218}
- beat: 13.25
  pose: {head_pan: 0.0135, head_tilt: -0.1475, l_shoulder_pitch: 0.3369, l_shoulder_roll: 0.1793, l_elbow: 0.7909, r_shoulder_pitch: 0.7257, r_shoulder_roll: -0.4448, r_elbow: 1.8354, l_hip_yaw: 0.0506,
    l_hip_roll: 0.0293, l_hip_pitch: 0.5472, l_knee: 0.6848, l_ankle_pitch: 0.2441, l_ankle_roll: 0.0006, r_hip_yaw: 0.053, r_hip_roll: 0.0516, r_hip_pitch: 0.3955, r_knee: 0.6366, r_ankle_pitch: 0.3476,
    r_ankle_roll: -0.0218}
- beat: 13.375
  pose: {head_pan: 0.0139, head_tilt: -0.1437, l_shoulder_pitch: 0.338, l_shoulder_roll: 0.1776, l_elbow: 0.7907, r_shoulder_pitch: 0.7227, r_shoulder_roll: -0.4452, r_elbow: 1.8361, l_hip_yaw: 0.0539,
    l_hip_roll: 0.0299, l_hip_pitch: 0.5471, l_knee: 0.6859, l_ankle_pitch: 0.2452, l_ankle_roll: 0.0005, r_hip_yaw: 0.0563, r_hip_roll: 0.0522, r_hip_pitch: 0.3956, r_knee: 0.6357, r_ankle_pitch: 0.3467,
    r_ankle_roll: -0.0219}
- beat: 13.5
  pose: {head_pan: 0.0141, head_tilt: -0.1373, l_shoulder_pitch: 0.3396, l_shoulder_roll: 0.1753, l_elbow: 0.7904, r_shoulder_pitch: 0.7217, r_shoulder_roll: -0.4449, r_elbow: 1.8369, l_hip_yaw: 0.0569,
    l_hip_roll: 0.0305, l_hip_pitch: 0.5472, l_knee: 0.6868, l_ankle_pitch: 0.2461, l_ankle_roll: 0.0004, r_hip_yaw: 0.0593, r_hip_roll: 0.0526, r_hip_pitch: 0.3958, r_knee: 0.6349, r_ankle_pitch: 0.3457,
    r_ankle_roll: -0.022}
- beat: 13.625
  pose: {head_pan: 0.0139, head_tilt: -0.1286, l_shoulder_pitch: 0.3421, l_shoulder_roll: 0.1729, l_elbow: 0.7902, r_shoulder_pitch: 0.7215, r_shoulder_roll: -0.4448, r_elbow: 1.8376, l_hip_yaw: 0.0593,
    l_hip_roll: 0.031, l_hip_pitch: 0.5476, l_knee: 0.6875, l_ankle_pitch: 0.2467, l_ankle_roll: 0.0002, r_hip_yaw: 0.0616, r_hip_roll: 0.0531, r_hip_pitch: 0.3963, r_knee: 0.6342, r_ankle_pitch: 0.3448,
    r_ankle_roll: -0.022}
- beat: 13.75
  pose: {head_pan: 0.0131, head_tilt: -0.1179, l_shoulder_pitch: 0.3453, l_shoulder_roll: 0.1708, l_elbow: 0.7906, r_shoulder_pitch: 0.7212, r_shoulder_roll: -0.4454, r_elbow: 1.8379, l_hip_yaw: 0.0607,
    l_hip_roll: 0.0317, l_hip_pitch: 0.5484, l_knee: 0.688, l_ankle_pitch: 0.247, l_ankle_roll: 0.0001, r_hip_yaw: 0.063, r_hip_roll: 0.0537, r_hip_pitch: 0.3969, r_knee: 0.6334, r_ankle_pitch: 0.3439,
    r_ankle_roll: -0.0221}
- beat: 13.875
  pose: {head_pan: 0.0115, head_tilt: -0.1062, l_shoulder_pitch: 0.3486, l_shoulder_roll: 0.1696, l_elbow: 0.7915, r_shoulder_pitch: 0.7202, r_shoulder_roll: -0.4466, r_elbow: 1.838, l_hip_yaw: 0.0614,
    l_hip_roll: 0.0326, l_hip_pitch: 0.5495, l_knee: 0.6886, l_ankle_pitch: 0.247, l_ankle_roll: -0.0002, r_hip_yaw: 0.0638, r_hip_roll: 0.0547, r_hip_pitch: 0.3975, r_knee: 0.6324, r_ankle_pitch: 0.3431,
    r_ankle_roll: -0.0224}
- beat: 14
  pose: {head_pan: 0.0082, head_tilt: -0.0934, l_shoulder_pitch: 0.3511, l_shoulder_roll: 0.1698, l_elbow: 0.7917, r_shoulder_pitch: 0.7189, r_shoulder_roll: -0.4478, r_elbow: 1.8375, l_hip_yaw: 0.0616,
    l_hip_roll: 0.0339, l_hip_pitch: 0.5507, l_knee: 0.6893, l_ankle_pitch: 0.2472, l_ankle_roll: -0.0006, r_hip_yaw: 0.064, r_hip_roll: 0.0559, r_hip_pitch: 0.3978, r_knee: 0.6314, r_ankle_pitch: 0.3423,
    r_ankle_roll: -0.0228}
- beat: 14.125
  pose: {head_pan: 0.0023, head_tilt: -0.0802, l_shoulder_pitch: 0.3525, l_shoulder_roll: 0.171, l_elbow: 0.7914, r_shoulder_pitch: 0.7183, r_shoulder_roll: -0.4485, r_elbow: 1.837, l_hip_yaw: 0.0619, l_hip_roll: 0.035,
    l_hip_pitch: 0.5515, l_knee: 0.6901, l_ankle_pitch: 0.2475, l_ankle_roll: -0.001, r_hip_yaw: 0.0643, r_hip_roll: 0.057, r_hip_pitch: 0.3978, r_knee: 0.6306, r_ankle_pitch: 0.3418, r_ankle_roll: -0.0231}
- beat: 14.25
  pose: {head_pan: -0.0078, head_tilt: -0.0692, l_shoulder_pitch: 0.3527, l_shoulder_roll: 0.1725, l_elbow: 0.7914, r_shoulder_pitch: 0.7179, r_shoulder_roll: -0.4492, r_elbow: 1.8373, l_hip_yaw: 0.0619,
    l_hip_roll: 0.0357, l_hip_pitch: 0.5517, l_knee: 0.6906, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0012, r_hip_yaw: 0.0643, r_hip_roll: 0.0577, r_hip_pitch: 0.3975, r_knee: 0.6302, r_ankle_pitch: 0.3416,
    r_ankle_roll: -0.0234}
- beat: 14.375
  pose: {head_pan: -0.0212, head_tilt: -0.0631, l_shoulder_pitch: 0.353, l_shoulder_roll: 0.1735, l_elbow: 0.7918, r_shoulder_pitch: 0.7166, r_shoulder_roll: -0.4505, r_elbow: 1.838, l_hip_yaw: 0.061, l_hip_roll: 0.0359,
    l_hip_pitch: 0.5517, l_knee: 0.6907, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0013, r_hip_yaw: 0.0634, r_hip_roll: 0.0579, r_hip_pitch: 0.3972, r_knee: 0.6302, r_ankle_pitch: 0.3419, r_ankle_roll: -0.0234}
- beat: 14.5
  pose: {head_pan: -0.035, head_tilt: -0.0642, l_shoulder_pitch: 0.3545, l_shoulder_roll: 0.1733, l_elbow: 0.7925, r_shoulder_pitch: 0.7145, r_shoulder_roll: -0.4524, r_elbow: 1.8381, l_hip_yaw: 0.0586,
    l_hip_roll: 0.0356, l_hip_pitch: 0.5521, l_knee: 0.69, l_ankle_pitch: 0.2469, l_ankle_roll: -0.0012, r_hip_yaw: 0.061, r_hip_roll: 0.0577, r_hip_pitch: 0.3973, r_knee: 0.6305, r_ankle_pitch: 0.3424,
    r_ankle_roll: -0.0234}
- beat: 14.625
  pose: {head_pan: -0.0464, head_tilt: -0.0703, l_shoulder_pitch: 0.357, l_shoulder_roll: 0.1723, l_elbow: 0.794, r_shoulder_pitch: 0.7131, r_shoulder_roll: -0.455, r_elbow: 1.8375, l_hip_yaw: 0.0551, l_hip_roll: 0.0349,
    l_hip_pitch: 0.5533, l_knee: 0.6885, l_ankle_pitch: 0.245, l_ankle_roll: -0.0008, r_hip_yaw: 0.0576, r_hip_roll: 0.057, r_hip_pitch: 0.3984, r_knee: 0.6312, r_ankle_pitch: 0.3428, r_ankle_roll: -0.0231}
- beat: 14.75
  pose: {head_pan: -0.0536, head_tilt: -0.0788, l_shoulder_pitch: 0.3605, l_shoulder_roll: 0.1704, l_elbow: 0.7961, r_shoulder_pitch: 0.7141, r_shoulder_roll: -0.4577, r_elbow: 1.8365, l_hip_yaw: 0.051,
    l_hip_roll: 0.0337, l_hip_pitch: 0.5557, l_knee: 0.686, l_ankle_pitch: 0.242, l_ankle_roll: -0.0004, r_hip_yaw: 0.0535, r_hip_roll: 0.0559, r_hip_pitch: 0.401, r_knee: 0.632, r_ankle_pitch: 0.3428,
    r_ankle_roll: -0.0227}
- beat: 14.875
  pose: {head_pan: -0.0571, head_tilt: -0.0875, l_shoulder_pitch: 0.3651, l_shoulder_roll: 0.1678, l_elbow: 0.7973, r_shoulder_pitch: 0.7179, r_shoulder_roll: -0.4601, r_elbow: 1.8355, l_hip_yaw: 0.0465,
    l_hip_roll: 0.0322, l_hip_pitch: 0.559, l_knee: 0.6827, l_ankle_pitch: 0.2381, l_ankle_roll: 0.0002, r_hip_yaw: 0.049, r_hip_roll: 0.0545, r_hip_pitch: 0.4048, r_knee: 0.6328, r_ankle_pitch: 0.3425,
    r_ankle_roll: -0.0223}
- beat: 15
  pose: {head_pan: -0.0577, head_tilt: -0.0948, l_shoulder_pitch: 0.3706, l_shoulder_roll: 0.1654, l_elbow: 0.7973, r_shoulder_pitch: 0.7232, r_shoulder_roll: -0.4613, r_elbow: 1.8352, l_hip_yaw: 0.041,
    l_hip_roll: 0.0312, l_hip_pitch: 0.563, l_knee: 0.6793, l_ankle_pitch: 0.2337, l_ankle_roll: 0.0006, r_hip_yaw: 0.0436, r_hip_roll: 0.0536, r_hip_pitch: 0.4089, r_knee: 0.6334, r_ankle_pitch: 0.342,
    r_ankle_roll: -0.022}
- beat: 15.125
  pose: {head_pan: -0.0569, head_tilt: -0.1, l_shoulder_pitch: 0.3765, l_shoulder_roll: 0.1646, l_elbow: 0.7973, r_shoulder_pitch: 0.7277, r_shoulder_roll: -0.4602, r_elbow: 1.8355, l_hip_yaw: 0.0331, l_hip_roll: 0.0318,
    l_hip_pitch: 0.5675, l_knee: 0.6766, l_ankle_pitch: 0.2293, l_ankle_roll: 0.0003, r_hip_yaw: 0.0358, r_hip_roll: 0.0542, r_hip_pitch: 0.412, r_knee: 0.6336, r_ankle_pitch: 0.3419, r_ankle_roll: -0.0223}
- beat: 15.25
  pose: {head_pan: -0.056, head_tilt: -0.1032, l_shoulder_pitch: 0.3823, l_shoulder_roll: 0.165, l_elbow: 0.7972, r_shoulder_pitch: 0.7296, r_shoulder_roll: -0.4575, r_elbow: 1.8352, l_hip_yaw: 0.021, l_hip_roll: 0.0341,
    l_hip_pitch: 0.572, l_knee: 0.6746, l_ankle_pitch: 0.2249, l_ankle_roll: -0.0007, r_hip_yaw: 0.0238, r_hip_roll: 0.0567, r_hip_pitch: 0.4132, r_knee: 0.6337, r_ankle_pitch: 0.3429, r_ankle_roll: -0.0234}
- beat: 15.375
  pose: {head_pan: -0.0559, head_tilt: -0.1056, l_shoulder_pitch: 0.3875, l_shoulder_roll: 0.1647, l_elbow: 0.7968, r_shoulder_pitch: 0.7292, r_shoulder_roll: -0.4566, r_elbow: 1.8351, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0377, l_hip_pitch: 0.5759, l_knee: 0.6731, l_ankle_pitch: 0.2203, l_ankle_roll: -0.0021, r_hip_yaw: 0.0058, r_hip_roll: 0.0603, r_hip_pitch: 0.4116, r_knee: 0.6342, r_ankle_pitch: 0.3458,
    r_ankle_roll: -0.0248}
- beat: 15.5
  pose: {head_pan: -0.0568, head_tilt: -0.1085, l_shoulder_pitch: 0.3907, l_shoulder_roll: 0.1624, l_elbow: 0.7986, r_shoulder_pitch: 0.7292, r_shoulder_roll: -0.4609, r_elbow: 1.8372, l_hip_yaw: -0.0213,
    l_hip_roll: 0.042, l_hip_pitch: 0.5792, l_knee: 0.6714, l_ankle_pitch: 0.215, l_ankle_roll: -0.0039, r_hip_yaw: -0.0185, r_hip_roll: 0.0643, r_hip_pitch: 0.4077, r_knee: 0.6356, r_ankle_pitch: 0.3508,
    r_ankle_roll: -0.0264}
- beat: 15.625
  pose: {head_pan: -0.0583, head_tilt: -0.1121, l_shoulder_pitch: 0.392, l_shoulder_roll: 0.1599, l_elbow: 0.8036, r_shoulder_pitch: 0.732, r_shoulder_roll: -0.4695, r_elbow: 1.8409, l_hip_yaw: -0.0526,
    l_hip_roll: 0.0475, l_hip_pitch: 0.5828, l_knee: 0.6695, l_ankle_pitch: 0.2087, l_ankle_roll: -0.0062, r_hip_yaw: -0.0499, r_hip_roll: 0.0693, r_hip_pitch: 0.402, r_knee: 0.6374, r_ankle_pitch: 0.3576,
    r_ankle_roll: -0.0282}
- beat: 15.75
  pose: {head_pan: -0.0596, head_tilt: -0.1158, l_shoulder_pitch: 0.3947, l_shoulder_roll: 0.1591, l_elbow: 0.8072, r_shoulder_pitch: 0.7362, r_shoulder_roll: -0.4783, r_elbow: 1.842, l_hip_yaw: -0.0895,
    l_hip_roll: 0.0555, l_hip_pitch: 0.5874, l_knee: 0.668, l_ankle_pitch: 0.2015, l_ankle_roll: -0.0097, r_hip_yaw: -0.0869, r_hip_roll: 0.0762, r_hip_pitch: 0.3948, r_knee: 0.639, r_ankle_pitch: 0.3653,
    r_ankle_roll: -0.0305}
- beat: 15.875
  pose: {head_pan: -0.0605, head_tilt: -0.1193, l_shoulder_pitch: 0.4, l_shoulder_roll: 0.1586, l_elbow: 0.8055, r_shoulder_pitch: 0.739, r_shoulder_roll: -0.4863, r_elbow: 1.8373, l_hip_yaw: -0.1311, l_hip_roll: 0.0654,
    l_hip_pitch: 0.5927, l_knee: 0.6668, l_ankle_pitch: 0.1938, l_ankle_roll: -0.0141, r_hip_yaw: -0.1288, r_hip_roll: 0.0843, r_hip_pitch: 0.3863, r_knee: 0.6403, r_ankle_pitch: 0.3738, r_ankle_roll: -0.0331}
- beat: 16
  pose: {head_pan: -0.0612, head_tilt: -0.1224, l_shoulder_pitch: 0.4054, l_shoulder_roll: 0.1554, l_elbow: 0.8001, r_shoulder_pitch: 0.7389, r_shoulder_roll: -0.4946, r_elbow: 1.8292, l_hip_yaw: -0.171,
    l_hip_roll: 0.0747, l_hip_pitch: 0.5974, l_knee: 0.6654, l_ankle_pitch: 0.1864, l_ankle_roll: -0.0184, r_hip_yaw: -0.169, r_hip_roll: 0.0913, r_hip_pitch: 0.3782, r_knee: 0.6418, r_ankle_pitch: 0.3822,
    r_ankle_roll: -0.0352}
