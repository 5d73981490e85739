# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_013_016
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 13-16, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0471, head_tilt: -0.1984, l_shoulder_pitch: 1.0087, l_shoulder_roll: 0.708, l_elbow: 1.0796, r_shoulder_pitch: 1.7152, r_shoulder_roll: -0.3177, r_elbow: 2.0338, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0063, l_hip_pitch: 0.547, l_knee: 0.7179, l_ankle_pitch: 0.2017, l_ankle_roll: 0.0212, r_hip_yaw: 0.0087, r_hip_roll: 0.1035, r_hip_pitch: 0.2045, r_knee: 0.6515, r_ankle_pitch: 0.478,
    r_ankle_roll: -0.076}
- beat: 0.125
  pose: {head_pan: -0.0475, head_tilt: -0.198, l_shoulder_pitch: 1.009, l_shoulder_roll: 0.7061, l_elbow: 1.0824, r_shoulder_pitch: 1.713, r_shoulder_roll: -0.3168, r_elbow: 2.0298, l_hip_yaw: 0.0029, l_hip_roll: 0.0122,
    l_hip_pitch: 0.5496, l_knee: 0.7227, l_ankle_pitch: 0.2035, l_ankle_roll: 0.0191, r_hip_yaw: 0.0058, r_hip_roll: 0.1093, r_hip_pitch: 0.2018, r_knee: 0.6479, r_ankle_pitch: 0.4767, r_ankle_roll: -0.078}
- beat: 0.25
  pose: {head_pan: -0.0477, head_tilt: -0.1976, l_shoulder_pitch: 1.0102, l_shoulder_roll: 0.7017, l_elbow: 1.0835, r_shoulder_pitch: 1.71, r_shoulder_roll: -0.3166, r_elbow: 2.0268, l_hip_yaw: -0.0003,
    l_hip_roll: 0.0161, l_hip_pitch: 0.5536, l_knee: 0.7242, l_ankle_pitch: 0.2027, l_ankle_roll: 0.0177, r_hip_yaw: 0.0028, r_hip_roll: 0.1132, r_hip_pitch: 0.2026, r_knee: 0.6455, r_ankle_pitch: 0.4751,
    r_ankle_roll: -0.0794}
- beat: 0.375
  pose: {head_pan: -0.0479, head_tilt: -0.1966, l_shoulder_pitch: 1.0117, l_shoulder_roll: 0.6952, l_elbow: 1.0825, r_shoulder_pitch: 1.7047, r_shoulder_roll: -0.3159, r_elbow: 2.0228, l_hip_yaw: -0.0037,
    l_hip_roll: 0.018, l_hip_pitch: 0.559, l_knee: 0.7222, l_ankle_pitch: 0.1989, l_ankle_roll: 0.0171, r_hip_yaw: -0.0002, r_hip_roll: 0.115, r_hip_pitch: 0.2074, r_knee: 0.6445, r_ankle_pitch: 0.4731,
    r_ankle_roll: -0.0799}
- beat: 0.5
  pose: {head_pan: -0.048, head_tilt: -0.1949, l_shoulder_pitch: 1.01, l_shoulder_roll: 0.6867, l_elbow: 1.0806, r_shoulder_pitch: 1.6954, r_shoulder_roll: -0.3123, r_elbow: 2.0155, l_hip_yaw: -0.0064,
    l_hip_roll: 0.0182, l_hip_pitch: 0.565, l_knee: 0.7177, l_ankle_pitch: 0.1934, l_ankle_roll: 0.0171, r_hip_yaw: -0.0025, r_hip_roll: 0.1151, r_hip_pitch: 0.2149, r_knee: 0.6448, r_ankle_pitch: 0.4708,
    r_ankle_roll: -0.0799}
- beat: 0.625
  pose: {head_pan: -0.0479, head_tilt: -0.1933, l_shoulder_pitch: 0.9996, l_shoulder_roll: 0.6745, l_elbow: 1.0772, r_shoulder_pitch: 1.6796, r_shoulder_roll: -0.304, r_elbow: 2.0031, l_hip_yaw: -0.008,
    l_hip_roll: 0.0169, l_hip_pitch: 0.5705, l_knee: 0.7116, l_ankle_pitch: 0.187, l_ankle_roll: 0.0176, r_hip_yaw: -0.0035, r_hip_roll: 0.1138, r_hip_pitch: 0.2236, r_knee: 0.6461, r_ankle_pitch: 0.4686,
    r_ankle_roll: -0.0794}
- beat: 0.75
  pose: {head_pan: -0.0479, head_tilt: -0.1919, l_shoulder_pitch: 0.9789, l_shoulder_roll: 0.6575, l_elbow: 1.0705, r_shoulder_pitch: 1.6575, r_shoulder_roll: -0.2921, r_elbow: 1.9879, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0149, l_hip_pitch: 0.5749, l_knee: 0.7056, l_ankle_pitch: 0.1811, l_ankle_roll: 0.0185, r_hip_yaw: -0.0034, r_hip_roll: 0.1118, r_hip_pitch: 0.2319, r_knee: 0.6479, r_ankle_pitch: 0.4667,
    r_ankle_roll: -0.0785}
- beat: 0.875
  pose: {head_pan: -0.0483, head_tilt: -0.1902, l_shoulder_pitch: 0.9487, l_shoulder_roll: 0.634, l_elbow: 1.0589, r_shoulder_pitch: 1.6307, r_shoulder_roll: -0.2806, r_elbow: 1.9738, l_hip_yaw: -0.0077,
    l_hip_roll: 0.0132, l_hip_pitch: 0.5788, l_knee: 0.7004, l_ankle_pitch: 0.1761, l_ankle_roll: 0.0193, r_hip_yaw: -0.0024, r_hip_roll: 0.1101, r_hip_pitch: 0.2395, r_knee: 0.6494, r_ankle_pitch: 0.4647,
    r_ankle_roll: -0.0777}
- beat: 1
  pose: {head_pan: -0.0494, head_tilt: -0.1875, l_shoulder_pitch: 0.912, l_shoulder_roll: 0.6041, l_elbow: 1.0436, r_shoulder_pitch: 1.5999, r_shoulder_roll: -0.2735, r_elbow: 1.9634, l_hip_yaw: -0.0066,
    l_hip_roll: 0.0125, l_hip_pitch: 0.5834, l_knee: 0.6959, l_ankle_pitch: 0.1713, l_ankle_roll: 0.02, r_hip_yaw: -0.0009, r_hip_roll: 0.1093, r_hip_pitch: 0.2473, r_knee: 0.6502, r_ankle_pitch: 0.462,
    r_ankle_roll: -0.077}
- beat: 1.125
  pose: {head_pan: -0.0512, head_tilt: -0.1836, l_shoulder_pitch: 0.8705, l_shoulder_roll: 0.5693, l_elbow: 1.0263, r_shoulder_pitch: 1.5626, r_shoulder_roll: -0.273, r_elbow: 1.9564, l_hip_yaw: -0.0051,
    l_hip_roll: 0.0129, l_hip_pitch: 0.5894, l_knee: 0.692, l_ankle_pitch: 0.1665, l_ankle_roll: 0.0204, r_hip_yaw: 0.0011, r_hip_roll: 0.1097, r_hip_pitch: 0.2558, r_knee: 0.6499, r_ankle_pitch: 0.4585,
    r_ankle_roll: -0.0766}
- beat: 1.25
  pose: {head_pan: -0.0535, head_tilt: -0.1792, l_shoulder_pitch: 0.8242, l_shoulder_roll: 0.5307, l_elbow: 1.009, r_shoulder_pitch: 1.5201, r_shoulder_roll: -0.2805, r_elbow: 1.9524, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0142, l_hip_pitch: 0.5961, l_knee: 0.6888, l_ankle_pitch: 0.1623, l_ankle_roll: 0.0207, r_hip_yaw: 0.0035, r_hip_roll: 0.1109, r_hip_pitch: 0.2641, r_knee: 0.6487, r_ankle_pitch: 0.4545,
    r_ankle_roll: -0.0762}
- beat: 1.375
  pose: {head_pan: -0.0559, head_tilt: -0.1751, l_shoulder_pitch: 0.773, l_shoulder_roll: 0.4881, l_elbow: 0.9941, r_shoulder_pitch: 1.4777, r_shoulder_roll: -0.2964, r_elbow: 1.9519, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0157, l_hip_pitch: 0.6019, l_knee: 0.687, l_ankle_pitch: 0.1593, l_ankle_roll: 0.0211, r_hip_yaw: 0.006, r_hip_roll: 0.1123, r_hip_pitch: 0.2708, r_knee: 0.647, r_ankle_pitch: 0.4509,
    r_ankle_roll: -0.0757}
- beat: 1.5
  pose: {head_pan: -0.0581, head_tilt: -0.1726, l_shoulder_pitch: 0.7182, l_shoulder_roll: 0.4423, l_elbow: 0.9807, r_shoulder_pitch: 1.4361, r_shoulder_roll: -0.3189, r_elbow: 1.9541, l_hip_yaw: 0.0011,
    l_hip_roll: 0.0179, l_hip_pitch: 0.606, l_knee: 0.6878, l_ankle_pitch: 0.1589, l_ankle_roll: 0.0215, r_hip_yaw: 0.0085, r_hip_roll: 0.1143, r_hip_pitch: 0.2739, r_knee: 0.6444, r_ankle_pitch: 0.4481,
    r_ankle_roll: -0.0752}
- beat: 1.625
  pose: {head_pan: -0.0602, head_tilt: -0.1715, l_shoulder_pitch: 0.6637, l_shoulder_roll: 0.3973, l_elbow: 0.9647, r_shoulder_pitch: 1.3893, r_shoulder_roll: -0.3415, r_elbow: 1.9541, l_hip_yaw: 0.0039,
    l_hip_roll: 0.0217, l_hip_pitch: 0.6087, l_knee: 0.6918, l_ankle_pitch: 0.1612, l_ankle_roll: 0.0213, r_hip_yaw: 0.0115, r_hip_roll: 0.118, r_hip_pitch: 0.2736, r_knee: 0.6405, r_ankle_pitch: 0.4456,
    r_ankle_roll: -0.0753}
- beat: 1.75
  pose: {head_pan: -0.0618, head_tilt: -0.1706, l_shoulder_pitch: 0.6123, l_shoulder_roll: 0.3571, l_elbow: 0.9433, r_shoulder_pitch: 1.3259, r_shoulder_roll: -0.3553, r_elbow: 1.9412, l_hip_yaw: 0.0077,
    l_hip_roll: 0.0283, l_hip_pitch: 0.6116, l_knee: 0.6988, l_ankle_pitch: 0.1655, l_ankle_roll: 0.0201, r_hip_yaw: 0.0153, r_hip_roll: 0.1244, r_hip_pitch: 0.2712, r_knee: 0.6348, r_ankle_pitch: 0.4424,
    r_ankle_roll: -0.0764}
- beat: 1.875
  pose: {head_pan: -0.0631, head_tilt: -0.1687, l_shoulder_pitch: 0.5658, l_shoulder_roll: 0.3221, l_elbow: 0.917, r_shoulder_pitch: 1.2419, r_shoulder_roll: -0.3561, r_elbow: 1.906, l_hip_yaw: 0.0124,
    l_hip_roll: 0.037, l_hip_pitch: 0.6162, l_knee: 0.7068, l_ankle_pitch: 0.1698, l_ankle_roll: 0.0179, r_hip_yaw: 0.0201, r_hip_roll: 0.1329, r_hip_pitch: 0.2697, r_knee: 0.6279, r_ankle_pitch: 0.438,
    r_ankle_roll: -0.0783}
- beat: 2
  pose: {head_pan: -0.0639, head_tilt: -0.1656, l_shoulder_pitch: 0.5264, l_shoulder_roll: 0.2899, l_elbow: 0.887, r_shoulder_pitch: 1.1444, r_shoulder_roll: -0.346, r_elbow: 1.851, l_hip_yaw: 0.017, l_hip_roll: 0.0459,
    l_hip_pitch: 0.6232, l_knee: 0.7132, l_ankle_pitch: 0.1721, l_ankle_roll: 0.0156, r_hip_yaw: 0.025, r_hip_roll: 0.1415, r_hip_pitch: 0.2715, r_knee: 0.6211, r_ankle_pitch: 0.4325, r_ankle_roll: -0.0803}
- beat: 2.125
  pose: {head_pan: -0.0646, head_tilt: -0.1618, l_shoulder_pitch: 0.4929, l_shoulder_roll: 0.2587, l_elbow: 0.858, r_shoulder_pitch: 1.0592, r_shoulder_roll: -0.3368, r_elbow: 1.805, l_hip_yaw: 0.0211,
    l_hip_roll: 0.0534, l_hip_pitch: 0.6323, l_knee: 0.7165, l_ankle_pitch: 0.1718, l_ankle_roll: 0.0137, r_hip_yaw: 0.0295, r_hip_roll: 0.1486, r_hip_pitch: 0.2771, r_knee: 0.6151, r_ankle_pitch: 0.4264,
    r_ankle_roll: -0.0819}
- beat: 2.25
  pose: {head_pan: -0.0657, head_tilt: -0.1573, l_shoulder_pitch: 0.4651, l_shoulder_roll: 0.2312, l_elbow: 0.8372, r_shoulder_pitch: 1.0019, r_shoulder_roll: -0.3341, r_elbow: 1.7824, l_hip_yaw: 0.0251,
    l_hip_roll: 0.0595, l_hip_pitch: 0.6443, l_knee: 0.7163, l_ankle_pitch: 0.1685, l_ankle_roll: 0.0122, r_hip_yaw: 0.0344, r_hip_roll: 0.1544, r_hip_pitch: 0.2876, r_knee: 0.6096, r_ankle_pitch: 0.4194,
    r_ankle_roll: -0.0831}
- beat: 2.375
  pose: {head_pan: -0.067, head_tilt: -0.1527, l_shoulder_pitch: 0.4408, l_shoulder_roll: 0.209, l_elbow: 0.8243, r_shoulder_pitch: 0.9584, r_shoulder_roll: -0.3339, r_elbow: 1.7693, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0656, l_hip_pitch: 0.6579, l_knee: 0.7148, l_ankle_pitch: 0.1638, l_ankle_roll: 0.0107, r_hip_yaw: 0.0394, r_hip_roll: 0.16, r_hip_pitch: 0.3003, r_knee: 0.604, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0843}
- beat: 2.5
  pose: {head_pan: -0.0679, head_tilt: -0.1492, l_shoulder_pitch: 0.4217, l_shoulder_roll: 0.1924, l_elbow: 0.8153, r_shoulder_pitch: 0.9218, r_shoulder_roll: -0.335, r_elbow: 1.7597, l_hip_yaw: 0.0314,
    l_hip_roll: 0.0717, l_hip_pitch: 0.6709, l_knee: 0.7137, l_ankle_pitch: 0.1593, l_ankle_roll: 0.009, r_hip_yaw: 0.0426, r_hip_roll: 0.1658, r_hip_pitch: 0.3117, r_knee: 0.5985, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0857}
- beat: 2.625
  pose: {head_pan: -0.0683, head_tilt: -0.1472, l_shoulder_pitch: 0.4065, l_shoulder_roll: 0.1772, l_elbow: 0.8067, r_shoulder_pitch: 0.8883, r_shoulder_roll: -0.3392, r_elbow: 1.7535, l_hip_yaw: 0.0306,
    l_hip_roll: 0.0769, l_hip_pitch: 0.681, l_knee: 0.7131, l_ankle_pitch: 0.1557, l_ankle_roll: 0.0076, r_hip_yaw: 0.0424, r_hip_roll: 0.1706, r_hip_pitch: 0.3195, r_knee: 0.5943, r_ankle_pitch: 0.4, r_ankle_roll: -0.0868}
- beat: 2.75
  pose: {head_pan: -0.068, head_tilt: -0.1462, l_shoulder_pitch: 0.3922, l_shoulder_roll: 0.1613, l_elbow: 0.8021, r_shoulder_pitch: 0.8597, r_shoulder_roll: -0.3487, r_elbow: 1.7538, l_hip_yaw: 0.0264,
    l_hip_roll: 0.0798, l_hip_pitch: 0.6869, l_knee: 0.7126, l_ankle_pitch: 0.1533, l_ankle_roll: 0.007, r_hip_yaw: 0.0386, r_hip_roll: 0.1735, r_hip_pitch: 0.3228, r_knee: 0.5921, r_ankle_pitch: 0.3985,
    r_ankle_roll: -0.0874}
- beat: 2.875
  pose: {head_pan: -0.0674, head_tilt: -0.1454, l_shoulder_pitch: 0.3781, l_shoulder_roll: 0.1475, l_elbow: 0.8027, r_shoulder_pitch: 0.8371, r_shoulder_roll: -0.3614, r_elbow: 1.7594, l_hip_yaw: 0.0204,
    l_hip_roll: 0.0815, l_hip_pitch: 0.6895, l_knee: 0.7126, l_ankle_pitch: 0.1521, l_ankle_roll: 0.0069, r_hip_yaw: 0.0327, r_hip_roll: 0.1751, r_hip_pitch: 0.3226, r_knee: 0.5912, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0875}
- beat: 3
  pose: {head_pan: -0.0664, head_tilt: -0.145, l_shoulder_pitch: 0.3684, l_shoulder_roll: 0.14, l_elbow: 0.8048, r_shoulder_pitch: 0.8218, r_shoulder_roll: -0.3746, r_elbow: 1.7674, l_hip_yaw: 0.0126, l_hip_roll: 0.083,
    l_hip_pitch: 0.6898, l_knee: 0.7136, l_ankle_pitch: 0.152, l_ankle_roll: 0.0066, r_hip_yaw: 0.0248, r_hip_roll: 0.1766, r_hip_pitch: 0.3196, r_knee: 0.5909, r_ankle_pitch: 0.4012, r_ankle_roll: -0.0878}
- beat: 3.125
  pose: {head_pan: -0.0649, head_tilt: -0.1453, l_shoulder_pitch: 0.3661, l_shoulder_roll: 0.139, l_elbow: 0.805, r_shoulder_pitch: 0.8151, r_shoulder_roll: -0.3864, r_elbow: 1.7742, l_hip_yaw: 0.0028,
    l_hip_roll: 0.0847, l_hip_pitch: 0.6884, l_knee: 0.7154, l_ankle_pitch: 0.1526, l_ankle_roll: 0.006, r_hip_yaw: 0.0148, r_hip_roll: 0.1783, r_hip_pitch: 0.3139, r_knee: 0.5912, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.0884}
- beat: 3.25
  pose: {head_pan: -0.0629, head_tilt: -0.1472, l_shoulder_pitch: 0.3711, l_shoulder_roll: 0.1427, l_elbow: 0.8036, r_shoulder_pitch: 0.8175, r_shoulder_roll: -0.3949, r_elbow: 1.7775, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0869, l_hip_pitch: 0.6852, l_knee: 0.7188, l_ankle_pitch: 0.1543, l_ankle_roll: 0.005, r_hip_yaw: 0.0022, r_hip_roll: 0.1806, r_hip_pitch: 0.3049, r_knee: 0.5917, r_ankle_pitch: 0.4091,
    r_ankle_roll: -0.0893}
- beat: 3.375
  pose: {head_pan: -0.0611, head_tilt: -0.1505, l_shoulder_pitch: 0.3827, l_shoulder_roll: 0.1477, l_elbow: 0.8011, r_shoulder_pitch: 0.8252, r_shoulder_roll: -0.4003, r_elbow: 1.7762, l_hip_yaw: -0.0238,
    l_hip_roll: 0.0896, l_hip_pitch: 0.6807, l_knee: 0.7235, l_ankle_pitch: 0.1568, l_ankle_roll: 0.0038, r_hip_yaw: -0.0129, r_hip_roll: 0.1833, r_hip_pitch: 0.2931, r_knee: 0.5925, r_ankle_pitch: 0.4148,
    r_ankle_roll: -0.0905}
- beat: 3.5
  pose: {head_pan: -0.0602, head_tilt: -0.1538, l_shoulder_pitch: 0.3984, l_shoulder_roll: 0.1498, l_elbow: 0.7996, r_shoulder_pitch: 0.8339, r_shoulder_roll: -0.4057, r_elbow: 1.7725, l_hip_yaw: -0.0398,
    l_hip_roll: 0.0925, l_hip_pitch: 0.6768, l_knee: 0.7278, l_ankle_pitch: 0.1586, l_ankle_roll: 0.0025, r_hip_yaw: -0.0295, r_hip_roll: 0.186, r_hip_pitch: 0.2817, r_knee: 0.5933, r_ankle_pitch: 0.4206,
    r_ankle_roll: -0.0916}
- beat: 3.625
  pose: {head_pan: -0.0604, head_tilt: -0.1559, l_shoulder_pitch: 0.4146, l_shoulder_roll: 0.1481, l_elbow: 0.8013, r_shoulder_pitch: 0.8436, r_shoulder_roll: -0.414, r_elbow: 1.7714, l_hip_yaw: -0.0557,
    l_hip_roll: 0.0956, l_hip_pitch: 0.6754, l_knee: 0.7303, l_ankle_pitch: 0.1583, l_ankle_roll: 0.0011, r_hip_yaw: -0.0459, r_hip_roll: 0.1888, r_hip_pitch: 0.2736, r_knee: 0.5938, r_ankle_pitch: 0.4251,
    r_ankle_roll: -0.0926}
- beat: 3.75
  pose: {head_pan: -0.0612, head_tilt: -0.1563, l_shoulder_pitch: 0.4307, l_shoulder_roll: 0.1442, l_elbow: 0.8034, r_shoulder_pitch: 0.8539, r_shoulder_roll: -0.4247, r_elbow: 1.7731, l_hip_yaw: -0.0711,
    l_hip_roll: 0.0997, l_hip_pitch: 0.6775, l_knee: 0.7312, l_ankle_pitch: 0.156, l_ankle_roll: -0.0005, r_hip_yaw: -0.0614, r_hip_roll: 0.1925, r_hip_pitch: 0.2694, r_knee: 0.5936, r_ankle_pitch: 0.4278,
    r_ankle_roll: -0.0938}
- beat: 3.875
  pose: {head_pan: -0.0621, head_tilt: -0.1556, l_shoulder_pitch: 0.4461, l_shoulder_roll: 0.1383, l_elbow: 0.8031, r_shoulder_pitch: 0.8606, r_shoulder_roll: -0.436, r_elbow: 1.7749, l_hip_yaw: -0.0858,
    l_hip_roll: 0.1045, l_hip_pitch: 0.6822, l_knee: 0.7302, l_ankle_pitch: 0.1516, l_ankle_roll: -0.0023, r_hip_yaw: -0.076, r_hip_roll: 0.1967, r_hip_pitch: 0.2689, r_knee: 0.593, r_ankle_pitch: 0.4291,
    r_ankle_roll: -0.095}
- beat: 4
  pose: {head_pan: -0.0622, head_tilt: -0.1545, l_shoulder_pitch: 0.4568, l_shoulder_roll: 0.132, l_elbow: 0.8002, r_shoulder_pitch: 0.8626, r_shoulder_roll: -0.4457, r_elbow: 1.7756, l_hip_yaw: -0.0987,
    l_hip_roll: 0.1084, l_hip_pitch: 0.6872, l_knee: 0.728, l_ankle_pitch: 0.1468, l_ankle_roll: -0.0038, r_hip_yaw: -0.0887, r_hip_roll: 0.2, r_hip_pitch: 0.2701, r_knee: 0.5926, r_ankle_pitch: 0.43, r_ankle_roll: -0.096}
- beat: 4.125
  pose: {head_pan: -0.0619, head_tilt: -0.1534, l_shoulder_pitch: 0.4585, l_shoulder_roll: 0.1268, l_elbow: 0.794, r_shoulder_pitch: 0.8607, r_shoulder_roll: -0.4513, r_elbow: 1.7756, l_hip_yaw: -0.1074,
    l_hip_roll: 0.11, l_hip_pitch: 0.6906, l_knee: 0.7253, l_ankle_pitch: 0.1428, l_ankle_roll: -0.0045, r_hip_yaw: -0.0973, r_hip_roll: 0.2013, r_hip_pitch: 0.2718, r_knee: 0.5928, r_ankle_pitch: 0.4307,
    r_ankle_roll: -0.0963}
- beat: 4.25
  pose: {head_pan: -0.0617, head_tilt: -0.1524, l_shoulder_pitch: 0.4533, l_shoulder_roll: 0.1229, l_elbow: 0.7846, r_shoulder_pitch: 0.8568, r_shoulder_roll: -0.4536, r_elbow: 1.7761, l_hip_yaw: -0.1116,
    l_hip_roll: 0.1093, l_hip_pitch: 0.6919, l_knee: 0.7224, l_ankle_pitch: 0.1401, l_ankle_roll: -0.0042, r_hip_yaw: -0.1014, r_hip_roll: 0.2005, r_hip_pitch: 0.2736, r_knee: 0.5937, r_ankle_pitch: 0.4313,
    r_ankle_roll: -0.0959}
- beat: 4.375
  pose: {head_pan: -0.0617, head_tilt: -0.1514, l_shoulder_pitch: 0.4436, l_shoulder_roll: 0.1185, l_elbow: 0.7734, r_shoulder_pitch: 0.8522, r_shoulder_roll: -0.4552, r_elbow: 1.7793, l_hip_yaw: -0.1112,
    l_hip_roll: 0.1051, l_hip_pitch: 0.6908, l_knee: 0.7185, l_ankle_pitch: 0.1383, l_ankle_roll: -0.0026, r_hip_yaw: -0.1008, r_hip_roll: 0.1965, r_hip_pitch: 0.2759, r_knee: 0.5958, r_ankle_pitch: 0.4321,
    r_ankle_roll: -0.0945}
- beat: 4.5
  pose: {head_pan: -0.0618, head_tilt: -0.1499, l_shoulder_pitch: 0.4342, l_shoulder_roll: 0.1134, l_elbow: 0.7633, r_shoulder_pitch: 0.8482, r_shoulder_roll: -0.4578, r_elbow: 1.7842, l_hip_yaw: -0.1077,
    l_hip_roll: 0.099, l_hip_pitch: 0.6886, l_knee: 0.7138, l_ankle_pitch: 0.1368, l_ankle_roll: -0.0001, r_hip_yaw: -0.0973, r_hip_roll: 0.1907, r_hip_pitch: 0.279, r_knee: 0.5987, r_ankle_pitch: 0.4328,
    r_ankle_roll: -0.0924}
- beat: 4.625
  pose: {head_pan: -0.0615, head_tilt: -0.1469, l_shoulder_pitch: 0.43, l_shoulder_roll: 0.1105, l_elbow: 0.7573, r_shoulder_pitch: 0.8446, r_shoulder_roll: -0.4584, r_elbow: 1.786, l_hip_yaw: -0.1012,
    l_hip_roll: 0.094, l_hip_pitch: 0.6874, l_knee: 0.7098, l_ankle_pitch: 0.1356, l_ankle_roll: 0.0019, r_hip_yaw: -0.0905, r_hip_roll: 0.1861, r_hip_pitch: 0.2833, r_knee: 0.6006, r_ankle_pitch: 0.432,
    r_ankle_roll: -0.0908}
- beat: 4.75
  pose: {head_pan: -0.0599, head_tilt: -0.1416, l_shoulder_pitch: 0.4306, l_shoulder_roll: 0.1111, l_elbow: 0.7562, r_shoulder_pitch: 0.8414, r_shoulder_roll: -0.4563, r_elbow: 1.7832, l_hip_yaw: -0.0926,
    l_hip_roll: 0.0915, l_hip_pitch: 0.6877, l_knee: 0.7077, l_ankle_pitch: 0.1352, l_ankle_roll: 0.0029, r_hip_yaw: -0.0818, r_hip_roll: 0.1839, r_hip_pitch: 0.288, r_knee: 0.6009, r_ankle_pitch: 0.4297,
    r_ankle_roll: -0.0901}
- beat: 4.875
  pose: {head_pan: -0.0559, head_tilt: -0.1343, l_shoulder_pitch: 0.4339, l_shoulder_roll: 0.1124, l_elbow: 0.7602, r_shoulder_pitch: 0.8414, r_shoulder_roll: -0.4551, r_elbow: 1.7799, l_hip_yaw: -0.0826,
    l_hip_roll: 0.089, l_hip_pitch: 0.688, l_knee: 0.7058, l_ankle_pitch: 0.1351, l_ankle_roll: 0.004, r_hip_yaw: -0.0715, r_hip_roll: 0.1817, r_hip_pitch: 0.293, r_knee: 0.6012, r_ankle_pitch: 0.427, r_ankle_roll: -0.0894}
- beat: 5
  pose: {head_pan: -0.0512, head_tilt: -0.1274, l_shoulder_pitch: 0.4373, l_shoulder_roll: 0.1117, l_elbow: 0.7652, r_shoulder_pitch: 0.8452, r_shoulder_roll: -0.4571, r_elbow: 1.7798, l_hip_yaw: -0.0712,
    l_hip_roll: 0.0845, l_hip_pitch: 0.687, l_knee: 0.703, l_ankle_pitch: 0.135, l_ankle_roll: 0.0059, r_hip_yaw: -0.0599, r_hip_roll: 0.1777, r_hip_pitch: 0.2983, r_knee: 0.6024, r_ankle_pitch: 0.4246,
    r_ankle_roll: -0.0879}
- beat: 5.125
  pose: {head_pan: -0.0484, head_tilt: -0.1231, l_shoulder_pitch: 0.4389, l_shoulder_roll: 0.1101, l_elbow: 0.7688, r_shoulder_pitch: 0.8507, r_shoulder_roll: -0.4587, r_elbow: 1.7818, l_hip_yaw: -0.0574,
    l_hip_roll: 0.0794, l_hip_pitch: 0.6854, l_knee: 0.7005, l_ankle_pitch: 0.1357, l_ankle_roll: 0.008, r_hip_yaw: -0.0459, r_hip_roll: 0.173, r_hip_pitch: 0.3036, r_knee: 0.6035, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0863}
- beat: 5.25
  pose: {head_pan: -0.0485, head_tilt: -0.1208, l_shoulder_pitch: 0.4383, l_shoulder_roll: 0.1097, l_elbow: 0.7705, r_shoulder_pitch: 0.856, r_shoulder_roll: -0.4569, r_elbow: 1.7836, l_hip_yaw: -0.0414,
    l_hip_roll: 0.0751, l_hip_pitch: 0.6838, l_knee: 0.6994, l_ankle_pitch: 0.1376, l_ankle_roll: 0.0098, r_hip_yaw: -0.0297, r_hip_roll: 0.1691, r_hip_pitch: 0.3085, r_knee: 0.6038, r_ankle_pitch: 0.4186,
    r_ankle_roll: -0.0848}
- beat: 5.375
  pose: {head_pan: -0.0509, head_tilt: -0.1198, l_shoulder_pitch: 0.4372, l_shoulder_roll: 0.1098, l_elbow: 0.7697, r_shoulder_pitch: 0.8619, r_shoulder_roll: -0.4523, r_elbow: 1.7851, l_hip_yaw: -0.0246,
    l_hip_roll: 0.0716, l_hip_pitch: 0.682, l_knee: 0.6995, l_ankle_pitch: 0.1403, l_ankle_roll: 0.0113, r_hip_yaw: -0.0128, r_hip_roll: 0.1657, r_hip_pitch: 0.3127, r_knee: 0.6035, r_ankle_pitch: 0.415,
    r_ankle_roll: -0.0835}
- beat: 5.5
  pose: {head_pan: -0.0547, head_tilt: -0.1195, l_shoulder_pitch: 0.4371, l_shoulder_roll: 0.109, l_elbow: 0.7677, r_shoulder_pitch: 0.8701, r_shoulder_roll: -0.4475, r_elbow: 1.7869, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0683, l_hip_pitch: 0.6803, l_knee: 0.6998, l_ankle_pitch: 0.1431, l_ankle_roll: 0.0127, r_hip_yaw: 0.0035, r_hip_roll: 0.1626, r_hip_pitch: 0.3166, r_knee: 0.6032, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0823}
- beat: 5.625
  pose: {head_pan: -0.0594, head_tilt: -0.1193, l_shoulder_pitch: 0.4399, l_shoulder_roll: 0.1074, l_elbow: 0.7662, r_shoulder_pitch: 0.8802, r_shoulder_roll: -0.4448, r_elbow: 1.7897, l_hip_yaw: 0.0055,
    l_hip_roll: 0.0663, l_hip_pitch: 0.6801, l_knee: 0.7, l_ankle_pitch: 0.1449, l_ankle_roll: 0.0136, r_hip_yaw: 0.0175, r_hip_roll: 0.1606, r_hip_pitch: 0.3209, r_knee: 0.6025, r_ankle_pitch: 0.408, r_ankle_roll: -0.0815}
- beat: 5.75
  pose: {head_pan: -0.0643, head_tilt: -0.1189, l_shoulder_pitch: 0.447, l_shoulder_roll: 0.1059, l_elbow: 0.7661, r_shoulder_pitch: 0.8903, r_shoulder_roll: -0.4446, r_elbow: 1.7935, l_hip_yaw: 0.0149,
    l_hip_roll: 0.0666, l_hip_pitch: 0.6825, l_knee: 0.7001, l_ankle_pitch: 0.1451, l_ankle_roll: 0.0136, r_hip_yaw: 0.0271, r_hip_roll: 0.1608, r_hip_pitch: 0.3257, r_knee: 0.6009, r_ankle_pitch: 0.4041,
    r_ankle_roll: -0.0813}
- beat: 5.875
  pose: {head_pan: -0.068, head_tilt: -0.1186, l_shoulder_pitch: 0.4561, l_shoulder_roll: 0.106, l_elbow: 0.7672, r_shoulder_pitch: 0.9, r_shoulder_roll: -0.4439, r_elbow: 1.7962, l_hip_yaw: 0.0203, l_hip_roll: 0.0685,
    l_hip_pitch: 0.6863, l_knee: 0.7001, l_ankle_pitch: 0.1443, l_ankle_roll: 0.013, r_hip_yaw: 0.0328, r_hip_roll: 0.1626, r_hip_pitch: 0.3303, r_knee: 0.599, r_ankle_pitch: 0.4006, r_ankle_roll: -0.0818}
- beat: 6
  pose: {head_pan: -0.0707, head_tilt: -0.1197, l_shoulder_pitch: 0.4639, l_shoulder_roll: 0.1084, l_elbow: 0.7689, r_shoulder_pitch: 0.9079, r_shoulder_roll: -0.438, r_elbow: 1.795, l_hip_yaw: 0.0237,
    l_hip_roll: 0.0714, l_hip_pitch: 0.6905, l_knee: 0.7005, l_ankle_pitch: 0.1433, l_ankle_roll: 0.012, r_hip_yaw: 0.0364, r_hip_roll: 0.1652, r_hip_pitch: 0.3342, r_knee: 0.5968, r_ankle_pitch: 0.3973,
    r_ankle_roll: -0.0827}
- beat: 6.125
  pose: {head_pan: -0.0738, head_tilt: -0.123, l_shoulder_pitch: 0.4678, l_shoulder_roll: 0.1127, l_elbow: 0.7703, r_shoulder_pitch: 0.9122, r_shoulder_roll: -0.4266, r_elbow: 1.791, l_hip_yaw: 0.0274,
    l_hip_roll: 0.0749, l_hip_pitch: 0.6944, l_knee: 0.702, l_ankle_pitch: 0.1431, l_ankle_roll: 0.0106, r_hip_yaw: 0.0404, r_hip_roll: 0.1685, r_hip_pitch: 0.3372, r_knee: 0.5942, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.0839}
- beat: 6.25
  pose: {head_pan: -0.0776, head_tilt: -0.1288, l_shoulder_pitch: 0.4674, l_shoulder_roll: 0.1182, l_elbow: 0.7709, r_shoulder_pitch: 0.9128, r_shoulder_roll: -0.4135, r_elbow: 1.7891, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0784, l_hip_pitch: 0.6978, l_knee: 0.7042, l_ankle_pitch: 0.1438, l_ankle_roll: 0.0091, r_hip_yaw: 0.045, r_hip_roll: 0.1718, r_hip_pitch: 0.3395, r_knee: 0.5915, r_ankle_pitch: 0.391,
    r_ankle_roll: -0.0852}
- beat: 6.375
  pose: {head_pan: -0.0813, head_tilt: -0.1359, l_shoulder_pitch: 0.4653, l_shoulder_roll: 0.1231, l_elbow: 0.7712, r_shoulder_pitch: 0.912, r_shoulder_roll: -0.4037, r_elbow: 1.7919, l_hip_yaw: 0.0363,
    l_hip_roll: 0.0809, l_hip_pitch: 0.7005, l_knee: 0.7058, l_ankle_pitch: 0.1444, l_ankle_roll: 0.0081, r_hip_yaw: 0.0496, r_hip_roll: 0.1742, r_hip_pitch: 0.3417, r_knee: 0.5893, r_ankle_pitch: 0.3884,
    r_ankle_roll: -0.0861}
- beat: 6.5
  pose: {head_pan: -0.0835, head_tilt: -0.1429, l_shoulder_pitch: 0.4636, l_shoulder_roll: 0.1264, l_elbow: 0.7715, r_shoulder_pitch: 0.9092, r_shoulder_roll: -0.4007, r_elbow: 1.7997, l_hip_yaw: 0.0399,
    l_hip_roll: 0.0823, l_hip_pitch: 0.7025, l_knee: 0.7066, l_ankle_pitch: 0.1447, l_ankle_roll: 0.0075, r_hip_yaw: 0.0532, r_hip_roll: 0.1754, r_hip_pitch: 0.3437, r_knee: 0.5878, r_ankle_pitch: 0.3864,
    r_ankle_roll: -0.0865}
- beat: 6.625
  pose: {head_pan: -0.0836, head_tilt: -0.1487, l_shoulder_pitch: 0.4628, l_shoulder_roll: 0.1283, l_elbow: 0.7719, r_shoulder_pitch: 0.9035, r_shoulder_roll: -0.4037, r_elbow: 1.8085, l_hip_yaw: 0.0424,
    l_hip_roll: 0.0834, l_hip_pitch: 0.7039, l_knee: 0.7075, l_ankle_pitch: 0.1452, l_ankle_roll: 0.0072, r_hip_yaw: 0.0559, r_hip_roll: 0.1764, r_hip_pitch: 0.3449, r_knee: 0.5866, r_ankle_pitch: 0.3851,
    r_ankle_roll: -0.0868}
- beat: 6.75
  pose: {head_pan: -0.0818, head_tilt: -0.1521, l_shoulder_pitch: 0.4609, l_shoulder_roll: 0.1281, l_elbow: 0.772, r_shoulder_pitch: 0.8954, r_shoulder_roll: -0.4115, r_elbow: 1.8148, l_hip_yaw: 0.0445,
    l_hip_roll: 0.0842, l_hip_pitch: 0.7038, l_knee: 0.7094, l_ankle_pitch: 0.1468, l_ankle_roll: 0.007, r_hip_yaw: 0.0579, r_hip_roll: 0.1771, r_hip_pitch: 0.344, r_knee: 0.5857, r_ankle_pitch: 0.3846,
    r_ankle_roll: -0.0869}
- beat: 6.875
  pose: {head_pan: -0.0796, head_tilt: -0.153, l_shoulder_pitch: 0.4578, l_shoulder_roll: 0.1264, l_elbow: 0.7716, r_shoulder_pitch: 0.8879, r_shoulder_roll: -0.4199, r_elbow: 1.8179, l_hip_yaw: 0.047,
    l_hip_roll: 0.085, l_hip_pitch: 0.7028, l_knee: 0.7119, l_ankle_pitch: 0.1492, l_ankle_roll: 0.0069, r_hip_yaw: 0.0603, r_hip_roll: 0.1778, r_hip_pitch: 0.3421, r_knee: 0.5848, r_ankle_pitch: 0.3844,
    r_ankle_roll: -0.0869}
- beat: 7
  pose: {head_pan: -0.0781, head_tilt: -0.1511, l_shoulder_pitch: 0.456, l_shoulder_roll: 0.1234, l_elbow: 0.7706, r_shoulder_pitch: 0.8822, r_shoulder_roll: -0.4263, r_elbow: 1.8174, l_hip_yaw: 0.0499,
    l_hip_roll: 0.0866, l_hip_pitch: 0.7037, l_knee: 0.7141, l_ankle_pitch: 0.1507, l_ankle_roll: 0.0065, r_hip_yaw: 0.0632, r_hip_roll: 0.1793, r_hip_pitch: 0.3421, r_knee: 0.5832, r_ankle_pitch: 0.3832,
    r_ankle_roll: -0.0872}
- beat: 7.125
  pose: {head_pan: -0.0766, head_tilt: -0.1475, l_shoulder_pitch: 0.4562, l_shoulder_roll: 0.1191, l_elbow: 0.7697, r_shoulder_pitch: 0.8794, r_shoulder_roll: -0.4306, r_elbow: 1.8136, l_hip_yaw: 0.0528,
    l_hip_roll: 0.0877, l_hip_pitch: 0.7068, l_knee: 0.7141, l_ankle_pitch: 0.15, l_ankle_roll: 0.0063, r_hip_yaw: 0.0663, r_hip_roll: 0.1802, r_hip_pitch: 0.3454, r_knee: 0.5818, r_ankle_pitch: 0.3809,
    r_ankle_roll: -0.0872}
- beat: 7.25
  pose: {head_pan: -0.0743, head_tilt: -0.1434, l_shoulder_pitch: 0.4566, l_shoulder_roll: 0.1133, l_elbow: 0.7703, r_shoulder_pitch: 0.8843, r_shoulder_roll: -0.4317, r_elbow: 1.8072, l_hip_yaw: 0.0563,
    l_hip_roll: 0.0856, l_hip_pitch: 0.7104, l_knee: 0.7099, l_ankle_pitch: 0.1465, l_ankle_roll: 0.0072, r_hip_yaw: 0.0702, r_hip_roll: 0.1781, r_hip_pitch: 0.3525, r_knee: 0.582, r_ankle_pitch: 0.3783,
    r_ankle_roll: -0.0863}
- beat: 7.375
  pose: {head_pan: -0.0715, head_tilt: -0.1403, l_shoulder_pitch: 0.4565, l_shoulder_roll: 0.1096, l_elbow: 0.771, r_shoulder_pitch: 0.8969, r_shoulder_roll: -0.4279, r_elbow: 1.8008, l_hip_yaw: 0.061,
    l_hip_roll: 0.0816, l_hip_pitch: 0.7136, l_knee: 0.7038, l_ankle_pitch: 0.142, l_ankle_roll: 0.0087, r_hip_yaw: 0.0753, r_hip_roll: 0.174, r_hip_pitch: 0.3611, r_knee: 0.5831, r_ankle_pitch: 0.3756,
    r_ankle_roll: -0.0849}
- beat: 7.5
  pose: {head_pan: -0.0697, head_tilt: -0.1389, l_shoulder_pitch: 0.4579, l_shoulder_roll: 0.1106, l_elbow: 0.7693, r_shoulder_pitch: 0.9111, r_shoulder_roll: -0.4181, r_elbow: 1.7948, l_hip_yaw: 0.0661,
    l_hip_roll: 0.0785, l_hip_pitch: 0.7166, l_knee: 0.6988, l_ankle_pitch: 0.1384, l_ankle_roll: 0.0096, r_hip_yaw: 0.0808, r_hip_roll: 0.1709, r_hip_pitch: 0.3688, r_knee: 0.5837, r_ankle_pitch: 0.3728,
    r_ankle_roll: -0.0839}
- beat: 7.625
  pose: {head_pan: -0.0695, head_tilt: -0.1391, l_shoulder_pitch: 0.4608, l_shoulder_roll: 0.1136, l_elbow: 0.7652, r_shoulder_pitch: 0.92, r_shoulder_roll: -0.4063, r_elbow: 1.788, l_hip_yaw: 0.0702, l_hip_roll: 0.0772,
    l_hip_pitch: 0.719, l_knee: 0.696, l_ankle_pitch: 0.1361, l_ankle_roll: 0.0099, r_hip_yaw: 0.0852, r_hip_roll: 0.1694, r_hip_pitch: 0.3742, r_knee: 0.5837, r_ankle_pitch: 0.3704, r_ankle_roll: -0.0835}
- beat: 7.75
  pose: {head_pan: -0.0703, head_tilt: -0.1403, l_shoulder_pitch: 0.4623, l_shoulder_roll: 0.1144, l_elbow: 0.7622, r_shoulder_pitch: 0.9227, r_shoulder_roll: -0.3975, r_elbow: 1.7818, l_hip_yaw: 0.0727,
    l_hip_roll: 0.0767, l_hip_pitch: 0.7204, l_knee: 0.6948, l_ankle_pitch: 0.135, l_ankle_roll: 0.01, r_hip_yaw: 0.0878, r_hip_roll: 0.1688, r_hip_pitch: 0.377, r_knee: 0.5836, r_ankle_pitch: 0.369, r_ankle_roll: -0.0833}
- beat: 7.875
  pose: {head_pan: -0.0717, head_tilt: -0.1409, l_shoulder_pitch: 0.4618, l_shoulder_roll: 0.113, l_elbow: 0.7622, r_shoulder_pitch: 0.9232, r_shoulder_roll: -0.394, r_elbow: 1.7796, l_hip_yaw: 0.0741,
    l_hip_roll: 0.0763, l_hip_pitch: 0.7215, l_knee: 0.694, l_ankle_pitch: 0.1342, l_ankle_roll: 0.0102, r_hip_yaw: 0.0893, r_hip_roll: 0.1684, r_hip_pitch: 0.3789, r_knee: 0.5834, r_ankle_pitch: 0.3681,
    r_ankle_roll: -0.0832}
- beat: 8
  pose: {head_pan: -0.0736, head_tilt: -0.1401, l_shoulder_pitch: 0.4622, l_shoulder_roll: 0.1105, l_elbow: 0.7634, r_shoulder_pitch: 0.9233, r_shoulder_roll: -0.3952, r_elbow: 1.7815, l_hip_yaw: 0.0749,
    l_hip_roll: 0.0762, l_hip_pitch: 0.7238, l_knee: 0.6925, l_ankle_pitch: 0.1326, l_ankle_roll: 0.0103, r_hip_yaw: 0.0903, r_hip_roll: 0.1683, r_hip_pitch: 0.382, r_knee: 0.583, r_ankle_pitch: 0.3668,
    r_ankle_roll: -0.083}
- beat: 8.125
  pose: {head_pan: -0.0757, head_tilt: -0.1384, l_shoulder_pitch: 0.4644, l_shoulder_roll: 0.1073, l_elbow: 0.7633, r_shoulder_pitch: 0.9226, r_shoulder_roll: -0.3995, r_elbow: 1.7839, l_hip_yaw: 0.0747,
    l_hip_roll: 0.0759, l_hip_pitch: 0.7267, l_knee: 0.6903, l_ankle_pitch: 0.1302, l_ankle_roll: 0.0105, r_hip_yaw: 0.0904, r_hip_roll: 0.1679, r_hip_pitch: 0.3858, r_knee: 0.5828, r_ankle_pitch: 0.3655,
    r_ankle_roll: -0.0828}
- beat: 8.25
  pose: {head_pan: -0.0774, head_tilt: -0.1373, l_shoulder_pitch: 0.466, l_shoulder_roll: 0.1038, l_elbow: 0.7611, r_shoulder_pitch: 0.9197, r_shoulder_roll: -0.4044, r_elbow: 1.7832, l_hip_yaw: 0.0733,
    l_hip_roll: 0.0747, l_hip_pitch: 0.7279, l_knee: 0.6878, l_ankle_pitch: 0.1281, l_ankle_roll: 0.0111, r_hip_yaw: 0.0892, r_hip_roll: 0.1667, r_hip_pitch: 0.3882, r_knee: 0.5835, r_ankle_pitch: 0.3654,
    r_ankle_roll: -0.0823}
- beat: 8.375
  pose: {head_pan: -0.0787, head_tilt: -0.138, l_shoulder_pitch: 0.4647, l_shoulder_roll: 0.1014, l_elbow: 0.7573, r_shoulder_pitch: 0.9129, r_shoulder_roll: -0.4078, r_elbow: 1.7788, l_hip_yaw: 0.0711,
    l_hip_roll: 0.0726, l_hip_pitch: 0.7263, l_knee: 0.686, l_ankle_pitch: 0.1273, l_ankle_roll: 0.0119, r_hip_yaw: 0.0869, r_hip_roll: 0.1648, r_hip_pitch: 0.3877, r_knee: 0.5852, r_ankle_pitch: 0.3669,
    r_ankle_roll: -0.0816}
- beat: 8.5
  pose: {head_pan: -0.0804, head_tilt: -0.1403, l_shoulder_pitch: 0.461, l_shoulder_roll: 0.1006, l_elbow: 0.7531, r_shoulder_pitch: 0.9034, r_shoulder_roll: -0.4099, r_elbow: 1.7748, l_hip_yaw: 0.0688,
    l_hip_roll: 0.0701, l_hip_pitch: 0.7228, l_knee: 0.6851, l_ankle_pitch: 0.1278, l_ankle_roll: 0.0128, r_hip_yaw: 0.0844, r_hip_roll: 0.1625, r_hip_pitch: 0.3851, r_knee: 0.5873, r_ankle_pitch: 0.3694,
    r_ankle_roll: -0.0809}
- beat: 8.625
  pose: {head_pan: -0.0832, head_tilt: -0.1442, l_shoulder_pitch: 0.4556, l_shoulder_roll: 0.0997, l_elbow: 0.749, r_shoulder_pitch: 0.8946, r_shoulder_roll: -0.413, r_elbow: 1.7749, l_hip_yaw: 0.0663,
    l_hip_roll: 0.066, l_hip_pitch: 0.7177, l_knee: 0.6834, l_ankle_pitch: 0.1284, l_ankle_roll: 0.0143, r_hip_yaw: 0.0817, r_hip_roll: 0.1586, r_hip_pitch: 0.3819, r_knee: 0.5905, r_ankle_pitch: 0.3729,
    r_ankle_roll: -0.0796}
- beat: 8.75
  pose: {head_pan: -0.0864, head_tilt: -0.149, l_shoulder_pitch: 0.4495, l_shoulder_roll: 0.0966, l_elbow: 0.7451, r_shoulder_pitch: 0.8878, r_shoulder_roll: -0.4177, r_elbow: 1.7776, l_hip_yaw: 0.0627,
    l_hip_roll: 0.0595, l_hip_pitch: 0.7115, l_knee: 0.6796, l_ankle_pitch: 0.1279, l_ankle_roll: 0.0166, r_hip_yaw: 0.0778, r_hip_roll: 0.1525, r_hip_pitch: 0.3793, r_knee: 0.5954, r_ankle_pitch: 0.3774,
    r_ankle_roll: -0.0776}
- beat: 8.875
  pose: {head_pan: -0.0876, head_tilt: -0.153, l_shoulder_pitch: 0.4435, l_shoulder_roll: 0.0899, l_elbow: 0.74, r_shoulder_pitch: 0.881, r_shoulder_roll: -0.4241, r_elbow: 1.7798, l_hip_yaw: 0.0555, l_hip_roll: 0.0511,
    l_hip_pitch: 0.7052, l_knee: 0.673, l_ankle_pitch: 0.1252, l_ankle_roll: 0.0197, r_hip_yaw: 0.0705, r_hip_roll: 0.1445, r_hip_pitch: 0.3777, r_knee: 0.6022, r_ankle_pitch: 0.3833, r_ankle_roll: -0.0749}
- beat: 9
  pose: {head_pan: -0.086, head_tilt: -0.1555, l_shoulder_pitch: 0.4389, l_shoulder_roll: 0.0819, l_elbow: 0.7332, r_shoulder_pitch: 0.8733, r_shoulder_roll: -0.4315, r_elbow: 1.7807, l_hip_yaw: 0.0446,
    l_hip_roll: 0.0434, l_hip_pitch: 0.6999, l_knee: 0.6657, l_ankle_pitch: 0.1212, l_ankle_roll: 0.0225, r_hip_yaw: 0.0594, r_hip_roll: 0.1374, r_hip_pitch: 0.3763, r_knee: 0.6092, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0726}
- beat: 9.125
  pose: {head_pan: -0.0827, head_tilt: -0.1566, l_shoulder_pitch: 0.4363, l_shoulder_roll: 0.0758, l_elbow: 0.7259, r_shoulder_pitch: 0.8667, r_shoulder_roll: -0.4414, r_elbow: 1.7835, l_hip_yaw: 0.029,
    l_hip_roll: 0.0406, l_hip_pitch: 0.6972, l_knee: 0.6612, l_ankle_pitch: 0.1176, l_ankle_roll: 0.0235, r_hip_yaw: 0.0437, r_hip_roll: 0.1349, r_hip_pitch: 0.3729, r_knee: 0.6139, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0719}
- beat: 9.25
  pose: {head_pan: -0.0801, head_tilt: -0.1568, l_shoulder_pitch: 0.4356, l_shoulder_roll: 0.073, l_elbow: 0.7211, r_shoulder_pitch: 0.8627, r_shoulder_roll: -0.4539, r_elbow: 1.7894, l_hip_yaw: 0.0098,
    l_hip_roll: 0.0436, l_hip_pitch: 0.697, l_knee: 0.6605, l_ankle_pitch: 0.1149, l_ankle_roll: 0.0225, r_hip_yaw: 0.0244, r_hip_roll: 0.138, r_hip_pitch: 0.367, r_knee: 0.6154, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0731}
- beat: 9.375
  pose: {head_pan: -0.0787, head_tilt: -0.1556, l_shoulder_pitch: 0.4375, l_shoulder_roll: 0.0739, l_elbow: 0.7216, r_shoulder_pitch: 0.8622, r_shoulder_roll: -0.4654, r_elbow: 1.794, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0518, l_hip_pitch: 0.6999, l_knee: 0.6632, l_ankle_pitch: 0.113, l_ankle_roll: 0.0194, r_hip_yaw: 0.0031, r_hip_roll: 0.1461, r_hip_pitch: 0.3598, r_knee: 0.6139, r_ankle_pitch: 0.4051,
    r_ankle_roll: -0.076}
- beat: 9.5
  pose: {head_pan: -0.0775, head_tilt: -0.1536, l_shoulder_pitch: 0.4405, l_shoulder_roll: 0.0774, l_elbow: 0.7247, r_shoulder_pitch: 0.8621, r_shoulder_roll: -0.4719, r_elbow: 1.7932, l_hip_yaw: -0.0315,
    l_hip_roll: 0.0627, l_hip_pitch: 0.7043, l_knee: 0.6677, l_ankle_pitch: 0.1117, l_ankle_roll: 0.0153, r_hip_yaw: -0.0173, r_hip_roll: 0.1566, r_hip_pitch: 0.3526, r_knee: 0.6105, r_ankle_pitch: 0.4077,
    r_ankle_roll: -0.0797}
- beat: 9.625
  pose: {head_pan: -0.0764, head_tilt: -0.1512, l_shoulder_pitch: 0.4431, l_shoulder_roll: 0.0821, l_elbow: 0.7277, r_shoulder_pitch: 0.8611, r_shoulder_roll: -0.474, r_elbow: 1.79, l_hip_yaw: -0.0488,
    l_hip_roll: 0.0743, l_hip_pitch: 0.7093, l_knee: 0.6732, l_ankle_pitch: 0.1111, l_ankle_roll: 0.0108, r_hip_yaw: -0.0348, r_hip_roll: 0.1677, r_hip_pitch: 0.346, r_knee: 0.6063, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0836}
- beat: 9.75
  pose: {head_pan: -0.0755, head_tilt: -0.1482, l_shoulder_pitch: 0.4456, l_shoulder_roll: 0.0863, l_elbow: 0.731, r_shoulder_pitch: 0.8608, r_shoulder_roll: -0.4753, r_elbow: 1.7891, l_hip_yaw: -0.0626,
    l_hip_roll: 0.0851, l_hip_pitch: 0.7147, l_knee: 0.6779, l_ankle_pitch: 0.1105, l_ankle_roll: 0.0066, r_hip_yaw: -0.0486, r_hip_roll: 0.1779, r_hip_pitch: 0.3415, r_knee: 0.602, r_ankle_pitch: 0.4096,
    r_ankle_roll: -0.0872}
- beat: 9.875
  pose: {head_pan: -0.075, head_tilt: -0.1447, l_shoulder_pitch: 0.4492, l_shoulder_roll: 0.0894, l_elbow: 0.7357, r_shoulder_pitch: 0.8622, r_shoulder_roll: -0.476, r_elbow: 1.7902, l_hip_yaw: -0.0716,
    l_hip_roll: 0.0944, l_hip_pitch: 0.7216, l_knee: 0.6805, l_ankle_pitch: 0.1085, l_ankle_roll: 0.0031, r_hip_yaw: -0.0574, r_hip_roll: 0.1867, r_hip_pitch: 0.3414, r_knee: 0.5981, r_ankle_pitch: 0.4082,
    r_ankle_roll: -0.0902}
- beat: 10
  pose: {head_pan: -0.0748, head_tilt: -0.1417, l_shoulder_pitch: 0.4539, l_shoulder_roll: 0.0916, l_elbow: 0.7407, r_shoulder_pitch: 0.8649, r_shoulder_roll: -0.4752, r_elbow: 1.7908, l_hip_yaw: -0.0753,
    l_hip_roll: 0.1021, l_hip_pitch: 0.7297, l_knee: 0.6808, l_ankle_pitch: 0.1052, l_ankle_roll: 0.0002, r_hip_yaw: -0.0608, r_hip_roll: 0.1939, r_hip_pitch: 0.3459, r_knee: 0.5945, r_ankle_pitch: 0.4049,
    r_ankle_roll: -0.0927}
- beat: 10.125
  pose: {head_pan: -0.0747, head_tilt: -0.1403, l_shoulder_pitch: 0.4582, l_shoulder_roll: 0.0928, l_elbow: 0.7439, r_shoulder_pitch: 0.8681, r_shoulder_roll: -0.4734, r_elbow: 1.7899, l_hip_yaw: -0.0743,
    l_hip_roll: 0.1077, l_hip_pitch: 0.7373, l_knee: 0.6802, l_ankle_pitch: 0.1022, l_ankle_roll: -0.0018, r_hip_yaw: -0.0593, r_hip_roll: 0.1992, r_hip_pitch: 0.3522, r_knee: 0.5913, r_ankle_pitch: 0.4007,
    r_ankle_roll: -0.0944}
- beat: 10.25
  pose: {head_pan: -0.0745, head_tilt: -0.1411, l_shoulder_pitch: 0.4601, l_shoulder_roll: 0.0929, l_elbow: 0.7449, r_shoulder_pitch: 0.8715, r_shoulder_roll: -0.4717, r_elbow: 1.7876, l_hip_yaw: -0.0693,
    l_hip_roll: 0.1111, l_hip_pitch: 0.7425, l_knee: 0.6806, l_ankle_pitch: 0.1011, l_ankle_roll: -0.0029, r_hip_yaw: -0.0539, r_hip_roll: 0.2024, r_hip_pitch: 0.3573, r_knee: 0.5885, r_ankle_pitch: 0.3967,
    r_ankle_roll: -0.0955}
- beat: 10.375
  pose: {head_pan: -0.0745, head_tilt: -0.1432, l_shoulder_pitch: 0.4595, l_shoulder_roll: 0.0925, l_elbow: 0.7459, r_shoulder_pitch: 0.8733, r_shoulder_roll: -0.4706, r_elbow: 1.7847, l_hip_yaw: -0.0614,
    l_hip_roll: 0.1135, l_hip_pitch: 0.7451, l_knee: 0.6835, l_ankle_pitch: 0.103, l_ankle_roll: -0.0035, r_hip_yaw: -0.0459, r_hip_roll: 0.2048, r_hip_pitch: 0.3594, r_knee: 0.5855, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0961}
- beat: 10.5
  pose: {head_pan: -0.0745, head_tilt: -0.1453, l_shoulder_pitch: 0.4577, l_shoulder_roll: 0.0924, l_elbow: 0.748, r_shoulder_pitch: 0.87, r_shoulder_roll: -0.4705, r_elbow: 1.7825, l_hip_yaw: -0.0518,
    l_hip_roll: 0.1166, l_hip_pitch: 0.7466, l_knee: 0.6893, l_ankle_pitch: 0.1073, l_ankle_roll: -0.0044, r_hip_yaw: -0.0363, r_hip_roll: 0.2079, r_hip_pitch: 0.3592, r_knee: 0.5815, r_ankle_pitch: 0.3895,
    r_ankle_roll: -0.097}
- beat: 10.625
  pose: {head_pan: -0.074, head_tilt: -0.1467, l_shoulder_pitch: 0.4574, l_shoulder_roll: 0.0929, l_elbow: 0.749, r_shoulder_pitch: 0.862, r_shoulder_roll: -0.4707, r_elbow: 1.7808, l_hip_yaw: -0.0423,
    l_hip_roll: 0.1214, l_hip_pitch: 0.7491, l_knee: 0.6963, l_ankle_pitch: 0.1121, l_ankle_roll: -0.0059, r_hip_yaw: -0.0268, r_hip_roll: 0.2126, r_hip_pitch: 0.3586, r_knee: 0.5766, r_ankle_pitch: 0.3855,
    r_ankle_roll: -0.0983}
- beat: 10.75
  pose: {head_pan: -0.0721, head_tilt: -0.1467, l_shoulder_pitch: 0.4574, l_shoulder_roll: 0.094, l_elbow: 0.7495, r_shoulder_pitch: 0.8543, r_shoulder_roll: -0.4705, r_elbow: 1.7792, l_hip_yaw: -0.0339,
    l_hip_roll: 0.1258, l_hip_pitch: 0.752, l_knee: 0.7023, l_ankle_pitch: 0.1159, l_ankle_roll: -0.0073, r_hip_yaw: -0.0184, r_hip_roll: 0.2169, r_hip_pitch: 0.3589, r_knee: 0.5723, r_ankle_pitch: 0.3817,
    r_ankle_roll: -0.0996}
- beat: 10.875
  pose: {head_pan: -0.0698, head_tilt: -0.1456, l_shoulder_pitch: 0.4556, l_shoulder_roll: 0.0958, l_elbow: 0.751, r_shoulder_pitch: 0.8515, r_shoulder_roll: -0.4686, r_elbow: 1.7787, l_hip_yaw: -0.0264,
    l_hip_roll: 0.128, l_hip_pitch: 0.7535, l_knee: 0.7061, l_ankle_pitch: 0.1188, l_ankle_roll: -0.008, r_hip_yaw: -0.0108, r_hip_roll: 0.2189, r_hip_pitch: 0.3595, r_knee: 0.5696, r_ankle_pitch: 0.3789,
    r_ankle_roll: -0.1002}
- beat: 11
  pose: {head_pan: -0.0687, head_tilt: -0.1442, l_shoulder_pitch: 0.4539, l_shoulder_roll: 0.0981, l_elbow: 0.7498, r_shoulder_pitch: 0.8507, r_shoulder_roll: -0.4649, r_elbow: 1.7793, l_hip_yaw: -0.0208,
    l_hip_roll: 0.1278, l_hip_pitch: 0.7528, l_knee: 0.7084, l_ankle_pitch: 0.1212, l_ankle_roll: -0.0079, r_hip_yaw: -0.0052, r_hip_roll: 0.2188, r_hip_pitch: 0.3592, r_knee: 0.5687, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.1002}
- beat: 11.125
  pose: {head_pan: -0.0689, head_tilt: -0.1433, l_shoulder_pitch: 0.4529, l_shoulder_roll: 0.0996, l_elbow: 0.745, r_shoulder_pitch: 0.847, r_shoulder_roll: -0.4615, r_elbow: 1.7805, l_hip_yaw: -0.0173,
    l_hip_roll: 0.1263, l_hip_pitch: 0.7501, l_knee: 0.71, l_ankle_pitch: 0.1237, l_ankle_roll: -0.0074, r_hip_yaw: -0.0019, r_hip_roll: 0.2174, r_hip_pitch: 0.3571, r_knee: 0.569, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0997}
- beat: 11.25
  pose: {head_pan: -0.0697, head_tilt: -0.1425, l_shoulder_pitch: 0.4509, l_shoulder_roll: 0.1002, l_elbow: 0.7415, r_shoulder_pitch: 0.8414, r_shoulder_roll: -0.46, r_elbow: 1.7827, l_hip_yaw: -0.016,
    l_hip_roll: 0.1236, l_hip_pitch: 0.7458, l_knee: 0.711, l_ankle_pitch: 0.1261, l_ankle_roll: -0.0064, r_hip_yaw: -0.0008, r_hip_roll: 0.2149, r_hip_pitch: 0.3538, r_knee: 0.5703, r_ankle_pitch: 0.38,
    r_ankle_roll: -0.0989}
- beat: 11.375
  pose: {head_pan: -0.0705, head_tilt: -0.1408, l_shoulder_pitch: 0.4495, l_shoulder_roll: 0.1008, l_elbow: 0.7414, r_shoulder_pitch: 0.8377, r_shoulder_roll: -0.4597, r_elbow: 1.785, l_hip_yaw: -0.0155,
    l_hip_roll: 0.1204, l_hip_pitch: 0.7419, l_knee: 0.7107, l_ankle_pitch: 0.1274, l_ankle_roll: -0.0053, r_hip_yaw: -0.0005, r_hip_roll: 0.2119, r_hip_pitch: 0.3513, r_knee: 0.5721, r_ankle_pitch: 0.3819,
    r_ankle_roll: -0.098}
- beat: 11.5
  pose: {head_pan: -0.0708, head_tilt: -0.138, l_shoulder_pitch: 0.4517, l_shoulder_roll: 0.1015, l_elbow: 0.7437, r_shoulder_pitch: 0.8373, r_shoulder_roll: -0.4594, r_elbow: 1.7847, l_hip_yaw: -0.0156,
    l_hip_roll: 0.1173, l_hip_pitch: 0.7395, l_knee: 0.7087, l_ankle_pitch: 0.1269, l_ankle_roll: -0.0042, r_hip_yaw: -0.0007, r_hip_roll: 0.209, r_hip_pitch: 0.351, r_knee: 0.574, r_ankle_pitch: 0.3831,
    r_ankle_roll: -0.097}
- beat: 11.625
  pose: {head_pan: -0.0709, head_tilt: -0.1352, l_shoulder_pitch: 0.456, l_shoulder_roll: 0.1018, l_elbow: 0.7473, r_shoulder_pitch: 0.8392, r_shoulder_roll: -0.4589, r_elbow: 1.782, l_hip_yaw: -0.0161,
    l_hip_roll: 0.1143, l_hip_pitch: 0.7378, l_knee: 0.706, l_ankle_pitch: 0.1257, l_ankle_roll: -0.0032, r_hip_yaw: -0.0012, r_hip_roll: 0.2062, r_hip_pitch: 0.3517, r_knee: 0.5759, r_ankle_pitch: 0.3841,
    r_ankle_roll: -0.0962}
- beat: 11.75
  pose: {head_pan: -0.0713, head_tilt: -0.1337, l_shoulder_pitch: 0.4596, l_shoulder_roll: 0.1019, l_elbow: 0.7508, r_shoulder_pitch: 0.8432, r_shoulder_roll: -0.4582, r_elbow: 1.7791, l_hip_yaw: -0.0166,
    l_hip_roll: 0.1111, l_hip_pitch: 0.7351, l_knee: 0.704, l_ankle_pitch: 0.1252, l_ankle_roll: -0.0021, r_hip_yaw: -0.0018, r_hip_roll: 0.2031, r_hip_pitch: 0.3511, r_knee: 0.578, r_ankle_pitch: 0.3855,
    r_ankle_roll: -0.0952}
- beat: 11.875
  pose: {head_pan: -0.0725, head_tilt: -0.1341, l_shoulder_pitch: 0.4607, l_shoulder_roll: 0.102, l_elbow: 0.7522, r_shoulder_pitch: 0.8485, r_shoulder_roll: -0.4566, r_elbow: 1.7775, l_hip_yaw: -0.0165,
    l_hip_roll: 0.1076, l_hip_pitch: 0.7306, l_knee: 0.7035, l_ankle_pitch: 0.1264, l_ankle_roll: -0.0008, r_hip_yaw: -0.0019, r_hip_roll: 0.1998, r_hip_pitch: 0.3482, r_knee: 0.5802, r_ankle_pitch: 0.3877,
    r_ankle_roll: -0.0942}
- beat: 12
  pose: {head_pan: -0.0745, head_tilt: -0.1355, l_shoulder_pitch: 0.4588, l_shoulder_roll: 0.1022, l_elbow: 0.751, r_shoulder_pitch: 0.8537, r_shoulder_roll: -0.4537, r_elbow: 1.7776, l_hip_yaw: -0.0154,
    l_hip_roll: 0.1038, l_hip_pitch: 0.7243, l_knee: 0.7045, l_ankle_pitch: 0.1294, l_ankle_roll: 0.0005, r_hip_yaw: -0.0012, r_hip_roll: 0.1963, r_hip_pitch: 0.3432, r_knee: 0.5824, r_ankle_pitch: 0.3905,
    r_ankle_roll: -0.0931}
- beat: 12.125
  pose: {head_pan: -0.0767, head_tilt: -0.1371, l_shoulder_pitch: 0.4557, l_shoulder_roll: 0.1015, l_elbow: 0.7482, r_shoulder_pitch: 0.858, r_shoulder_roll: -0.4508, r_elbow: 1.7787, l_hip_yaw: -0.014,
    l_hip_roll: 0.0993, l_hip_pitch: 0.717, l_knee: 0.7058, l_ankle_pitch: 0.133, l_ankle_roll: 0.002, r_hip_yaw: -0.0003, r_hip_roll: 0.1921, r_hip_pitch: 0.3372, r_knee: 0.5849, r_ankle_pitch: 0.3938,
    r_ankle_roll: -0.0917}
- beat: 12.25
  pose: {head_pan: -0.0781, head_tilt: -0.1384, l_shoulder_pitch: 0.4533, l_shoulder_roll: 0.0994, l_elbow: 0.745, r_shoulder_pitch: 0.8613, r_shoulder_roll: -0.4487, r_elbow: 1.7797, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0936, l_hip_pitch: 0.7094, l_knee: 0.7055, l_ankle_pitch: 0.1356, l_ankle_roll: 0.0041, r_hip_yaw: 0.0001, r_hip_roll: 0.1867, r_hip_pitch: 0.3321, r_knee: 0.5883, r_ankle_pitch: 0.3975,
    r_ankle_roll: -0.0899}
- beat: 12.375
  pose: {head_pan: -0.0783, head_tilt: -0.1393, l_shoulder_pitch: 0.4525, l_shoulder_roll: 0.0963, l_elbow: 0.7425, r_shoulder_pitch: 0.8639, r_shoulder_roll: -0.4464, r_elbow: 1.7783, l_hip_yaw: -0.0135,
    l_hip_roll: 0.087, l_hip_pitch: 0.7025, l_knee: 0.7032, l_ankle_pitch: 0.1365, l_ankle_roll: 0.0064, r_hip_yaw: -0.0006, r_hip_roll: 0.1804, r_hip_pitch: 0.3288, r_knee: 0.5925, r_ankle_pitch: 0.4012,
    r_ankle_roll: -0.0879}
- beat: 12.5
  pose: {head_pan: -0.0778, head_tilt: -0.1405, l_shoulder_pitch: 0.4535, l_shoulder_roll: 0.0932, l_elbow: 0.7403, r_shoulder_pitch: 0.8682, r_shoulder_roll: -0.4418, r_elbow: 1.7727, l_hip_yaw: -0.0149,
    l_hip_roll: 0.0803, l_hip_pitch: 0.6965, l_knee: 0.6997, l_ankle_pitch: 0.1361, l_ankle_roll: 0.0088, r_hip_yaw: -0.0021, r_hip_roll: 0.1741, r_hip_pitch: 0.3266, r_knee: 0.5969, r_ankle_pitch: 0.4047,
    r_ankle_roll: -0.0858}
- beat: 12.625
  pose: {head_pan: -0.0778, head_tilt: -0.143, l_shoulder_pitch: 0.458, l_shoulder_roll: 0.093, l_elbow: 0.7358, r_shoulder_pitch: 0.8785, r_shoulder_roll: -0.432, r_elbow: 1.7646, l_hip_yaw: -0.0169, l_hip_roll: 0.075,
    l_hip_pitch: 0.6903, l_knee: 0.6977, l_ankle_pitch: 0.1366, l_ankle_roll: 0.0105, r_hip_yaw: -0.0045, r_hip_roll: 0.169, r_hip_pitch: 0.323, r_knee: 0.6008, r_ankle_pitch: 0.4084, r_ankle_roll: -0.0843}
- beat: 12.75
  pose: {head_pan: -0.0791, head_tilt: -0.1471, l_shoulder_pitch: 0.4705, l_shoulder_roll: 0.0995, l_elbow: 0.7279, r_shoulder_pitch: 0.8993, r_shoulder_roll: -0.4145, r_elbow: 1.7574, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0719, l_hip_pitch: 0.6833, l_knee: 0.6985, l_ankle_pitch: 0.1388, l_ankle_roll: 0.0111, r_hip_yaw: -0.007, r_hip_roll: 0.1661, r_hip_pitch: 0.3166, r_knee: 0.6037, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0838}
- beat: 12.875
  pose: {head_pan: -0.0809, head_tilt: -0.1531, l_shoulder_pitch: 0.4964, l_shoulder_roll: 0.1156, l_elbow: 0.7205, r_shoulder_pitch: 0.9365, r_shoulder_roll: -0.3859, r_elbow: 1.7527, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0698, l_hip_pitch: 0.6755, l_knee: 0.7009, l_ankle_pitch: 0.1424, l_ankle_roll: 0.0111, r_hip_yaw: -0.0076, r_hip_roll: 0.1642, r_hip_pitch: 0.3089, r_knee: 0.6063, r_ankle_pitch: 0.4156,
    r_ankle_roll: -0.084}
- beat: 13
  pose: {head_pan: -0.0814, head_tilt: -0.16, l_shoulder_pitch: 0.5331, l_shoulder_roll: 0.14, l_elbow: 0.7201, r_shoulder_pitch: 0.9891, r_shoulder_roll: -0.3491, r_elbow: 1.7512, l_hip_yaw: -0.0156, l_hip_roll: 0.0664,
    l_hip_pitch: 0.6666, l_knee: 0.7026, l_ankle_pitch: 0.1459, l_ankle_roll: 0.0112, r_hip_yaw: -0.005, r_hip_roll: 0.161, r_hip_pitch: 0.3022, r_knee: 0.6097, r_ankle_pitch: 0.4187, r_ankle_roll: -0.084}
- beat: 13.125
  pose: {head_pan: -0.0798, head_tilt: -0.1675, l_shoulder_pitch: 0.5796, l_shoulder_roll: 0.1742, l_elbow: 0.7335, r_shoulder_pitch: 1.0564, r_shoulder_roll: -0.3092, r_elbow: 1.7553, l_hip_yaw: -0.0085,
    l_hip_roll: 0.0597, l_hip_pitch: 0.6562, l_knee: 0.7014, l_ankle_pitch: 0.1486, l_ankle_roll: 0.0123, r_hip_yaw: 0.0015, r_hip_roll: 0.1547, r_hip_pitch: 0.2979, r_knee: 0.615, r_ankle_pitch: 0.4216,
    r_ankle_roll: -0.0831}
- beat: 13.25
  pose: {head_pan: -0.0772, head_tilt: -0.1747, l_shoulder_pitch: 0.6315, l_shoulder_roll: 0.2168, l_elbow: 0.7589, r_shoulder_pitch: 1.1306, r_shoulder_roll: -0.2717, r_elbow: 1.7645, l_hip_yaw: 0.0013,
    l_hip_roll: 0.0499, l_hip_pitch: 0.6449, l_knee: 0.6973, l_ankle_pitch: 0.1501, l_ankle_roll: 0.0144, r_hip_yaw: 0.0108, r_hip_roll: 0.1452, r_hip_pitch: 0.296, r_knee: 0.6222, r_ankle_pitch: 0.4247,
    r_ankle_roll: -0.0813}
- beat: 13.375
  pose: {head_pan: -0.0743, head_tilt: -0.1813, l_shoulder_pitch: 0.6861, l_shoulder_roll: 0.2688, l_elbow: 0.7941, r_shoulder_pitch: 1.2063, r_shoulder_roll: -0.2401, r_elbow: 1.7798, l_hip_yaw: 0.0139,
    l_hip_roll: 0.0363, l_hip_pitch: 0.632, l_knee: 0.6904, l_ankle_pitch: 0.1509, l_ankle_roll: 0.0178, r_hip_yaw: 0.0228, r_hip_roll: 0.132, r_hip_pitch: 0.2963, r_knee: 0.6316, r_ankle_pitch: 0.4285,
    r_ankle_roll: -0.0783}
- beat: 13.5
  pose: {head_pan: -0.0713, head_tilt: -0.189, l_shoulder_pitch: 0.7401, l_shoulder_roll: 0.3254, l_elbow: 0.8296, r_shoulder_pitch: 1.2816, r_shoulder_roll: -0.216, r_elbow: 1.8023, l_hip_yaw: 0.0276,
    l_hip_roll: 0.0203, l_hip_pitch: 0.617, l_knee: 0.6826, l_ankle_pitch: 0.1523, l_ankle_roll: 0.0221, r_hip_yaw: 0.036, r_hip_roll: 0.1163, r_hip_pitch: 0.2961, r_knee: 0.6425, r_ankle_pitch: 0.4337,
    r_ankle_roll: -0.0742}
- beat: 13.625
  pose: {head_pan: -0.0679, head_tilt: -0.1992, l_shoulder_pitch: 0.793, l_shoulder_roll: 0.3825, l_elbow: 0.8581, r_shoulder_pitch: 1.3596, r_shoulder_roll: -0.2036, r_elbow: 1.8364, l_hip_yaw: 0.0407,
    l_hip_roll: 0.0019, l_hip_pitch: 0.599, l_knee: 0.6748, l_ankle_pitch: 0.155, l_ankle_roll: 0.0274, r_hip_yaw: 0.0484, r_hip_roll: 0.098, r_hip_pitch: 0.2935, r_knee: 0.6553, r_ankle_pitch: 0.4413,
    r_ankle_roll: -0.0691}
- beat: 13.75
  pose: {head_pan: -0.0641, head_tilt: -0.2109, l_shoulder_pitch: 0.8428, l_shoulder_roll: 0.4376, l_elbow: 0.8804, r_shoulder_pitch: 1.4329, r_shoulder_roll: -0.2002, r_elbow: 1.8724, l_hip_yaw: 0.052,
    l_hip_roll: -0.0184, l_hip_pitch: 0.5793, l_knee: 0.6668, l_ankle_pitch: 0.1581, l_ankle_roll: 0.0335, r_hip_yaw: 0.0588, r_hip_roll: 0.0779, r_hip_pitch: 0.2894, r_knee: 0.6697, r_ankle_pitch: 0.4511,
    r_ankle_roll: -0.063}
- beat: 13.875
  pose: {head_pan: -0.06, head_tilt: -0.2223, l_shoulder_pitch: 0.8841, l_shoulder_roll: 0.4892, l_elbow: 0.9002, r_shoulder_pitch: 1.4882, r_shoulder_roll: -0.2031, r_elbow: 1.8997, l_hip_yaw: 0.0608,
    l_hip_roll: -0.0398, l_hip_pitch: 0.5592, l_knee: 0.6581, l_ankle_pitch: 0.1608, l_ankle_roll: 0.0401, r_hip_yaw: 0.0667, r_hip_roll: 0.0565, r_hip_pitch: 0.2849, r_knee: 0.6854, r_ankle_pitch: 0.4624,
    r_ankle_roll: -0.0564}
- beat: 14
  pose: {head_pan: -0.0562, head_tilt: -0.2315, l_shoulder_pitch: 0.9174, l_shoulder_roll: 0.5349, l_elbow: 0.9192, r_shoulder_pitch: 1.5282, r_shoulder_roll: -0.21, r_elbow: 1.9218, l_hip_yaw: 0.0665,
    l_hip_roll: -0.0605, l_hip_pitch: 0.5417, l_knee: 0.6491, l_ankle_pitch: 0.1621, l_ankle_roll: 0.0467, r_hip_yaw: 0.0718, r_hip_roll: 0.0358, r_hip_pitch: 0.2818, r_knee: 0.7008, r_ankle_pitch: 0.4736,
    r_ankle_roll: -0.0498}
- beat: 14.125
  pose: {head_pan: -0.0529, head_tilt: -0.2377, l_shoulder_pitch: 0.945, l_shoulder_roll: 0.5704, l_elbow: 0.9358, r_shoulder_pitch: 1.5558, r_shoulder_roll: -0.2211, r_elbow: 1.9417, l_hip_yaw: 0.0672,
    l_hip_roll: -0.0776, l_hip_pitch: 0.5295, l_knee: 0.6408, l_ankle_pitch: 0.1613, l_ankle_roll: 0.0521, r_hip_yaw: 0.072, r_hip_roll: 0.0186, r_hip_pitch: 0.2807, r_knee: 0.7141, r_ankle_pitch: 0.4833,
    r_ankle_roll: -0.0442}
- beat: 14.25
  pose: {head_pan: -0.0497, head_tilt: -0.241, l_shoulder_pitch: 0.9681, l_shoulder_roll: 0.5961, l_elbow: 0.9497, r_shoulder_pitch: 1.5758, r_shoulder_roll: -0.2337, r_elbow: 1.9576, l_hip_yaw: 0.0632,
    l_hip_roll: -0.0909, l_hip_pitch: 0.5227, l_knee: 0.6331, l_ankle_pitch: 0.1586, l_ankle_roll: 0.0565, r_hip_yaw: 0.0678, r_hip_roll: 0.0053, r_hip_pitch: 0.2817, r_knee: 0.7248, r_ankle_pitch: 0.4911,
    r_ankle_roll: -0.0399}
- beat: 14.375
  pose: {head_pan: -0.0467, head_tilt: -0.2411, l_shoulder_pitch: 0.9864, l_shoulder_roll: 0.6142, l_elbow: 0.9616, r_shoulder_pitch: 1.5922, r_shoulder_roll: -0.2434, r_elbow: 1.9675, l_hip_yaw: 0.0565,
    l_hip_roll: -0.1005, l_hip_pitch: 0.5212, l_knee: 0.6257, l_ankle_pitch: 0.1539, l_ankle_roll: 0.0595, r_hip_yaw: 0.0612, r_hip_roll: -0.0042, r_hip_pitch: 0.2857, r_knee: 0.7328, r_ankle_pitch: 0.4962,
    r_ankle_roll: -0.0368}
- beat: 14.5
  pose: {head_pan: -0.0449, head_tilt: -0.2395, l_shoulder_pitch: 1.0011, l_shoulder_roll: 0.6254, l_elbow: 0.9705, r_shoulder_pitch: 1.6045, r_shoulder_roll: -0.2496, r_elbow: 1.973, l_hip_yaw: 0.0489,
    l_hip_roll: -0.1056, l_hip_pitch: 0.5242, l_knee: 0.6196, l_ankle_pitch: 0.1482, l_ankle_roll: 0.0611, r_hip_yaw: 0.054, r_hip_roll: -0.0093, r_hip_pitch: 0.2916, r_knee: 0.7377, r_ankle_pitch: 0.4985,
    r_ankle_roll: -0.0353}
- beat: 14.625
  pose: {head_pan: -0.0446, head_tilt: -0.2378, l_shoulder_pitch: 1.0125, l_shoulder_roll: 0.6303, l_elbow: 0.9742, r_shoulder_pitch: 1.6111, r_shoulder_roll: -0.2543, r_elbow: 1.9771, l_hip_yaw: 0.0411,
    l_hip_roll: -0.1063, l_hip_pitch: 0.5296, l_knee: 0.6156, l_ankle_pitch: 0.143, l_ankle_roll: 0.0613, r_hip_yaw: 0.0466, r_hip_roll: -0.0099, r_hip_pitch: 0.2973, r_knee: 0.7391, r_ankle_pitch: 0.4986,
    r_ankle_roll: -0.0352}
- beat: 14.75
  pose: {head_pan: -0.0454, head_tilt: -0.2366, l_shoulder_pitch: 1.0195, l_shoulder_roll: 0.6312, l_elbow: 0.9747, r_shoulder_pitch: 1.6136, r_shoulder_roll: -0.258, r_elbow: 1.9811, l_hip_yaw: 0.0335,
    l_hip_roll: -0.1036, l_hip_pitch: 0.536, l_knee: 0.6139, l_ankle_pitch: 0.1389, l_ankle_roll: 0.0603, r_hip_yaw: 0.0394, r_hip_roll: -0.0071, r_hip_pitch: 0.3013, r_knee: 0.7378, r_ankle_pitch: 0.4972,
    r_ankle_roll: -0.0364}
- beat: 14.875
  pose: {head_pan: -0.0463, head_tilt: -0.2352, l_shoulder_pitch: 1.0227, l_shoulder_roll: 0.6311, l_elbow: 0.976, r_shoulder_pitch: 1.6147, r_shoulder_roll: -0.2599, r_elbow: 1.9851, l_hip_yaw: 0.0263,
    l_hip_roll: -0.0985, l_hip_pitch: 0.5428, l_knee: 0.6138, l_ankle_pitch: 0.1358, l_ankle_roll: 0.0585, r_hip_yaw: 0.0325, r_hip_roll: -0.0019, r_hip_pitch: 0.304, r_knee: 0.7345, r_ankle_pitch: 0.4949,
    r_ankle_roll: -0.0384}
- beat: 15
  pose: {head_pan: -0.047, head_tilt: -0.2339, l_shoulder_pitch: 1.0241, l_shoulder_roll: 0.6304, l_elbow: 0.9786, r_shoulder_pitch: 1.615, r_shoulder_roll: -0.2596, r_elbow: 1.9887, l_hip_yaw: 0.0191,
    l_hip_roll: -0.0917, l_hip_pitch: 0.5493, l_knee: 0.6153, l_ankle_pitch: 0.1337, l_ankle_roll: 0.056, r_hip_yaw: 0.0257, r_hip_roll: 0.0051, r_hip_pitch: 0.3049, r_knee: 0.7298, r_ankle_pitch: 0.4923,
    r_ankle_roll: -0.041}
- beat: 15.125
  pose: {head_pan: -0.0472, head_tilt: -0.2328, l_shoulder_pitch: 1.0254, l_shoulder_roll: 0.6287, l_elbow: 0.9803, r_shoulder_pitch: 1.6138, r_shoulder_roll: -0.2579, r_elbow: 1.9914, l_hip_yaw: 0.0113,
    l_hip_roll: -0.0846, l_hip_pitch: 0.5549, l_knee: 0.6177, l_ankle_pitch: 0.1324, l_ankle_roll: 0.0535, r_hip_yaw: 0.0181, r_hip_roll: 0.0124, r_hip_pitch: 0.304, r_knee: 0.7248, r_ankle_pitch: 0.4902,
    r_ankle_roll: -0.0437}
- beat: 15.25
  pose: {head_pan: -0.0469, head_tilt: -0.2324, l_shoulder_pitch: 1.0248, l_shoulder_roll: 0.624, l_elbow: 0.982, r_shoulder_pitch: 1.6108, r_shoulder_roll: -0.2557, r_elbow: 1.9936, l_hip_yaw: 0.0022,
    l_hip_roll: -0.0793, l_hip_pitch: 0.5592, l_knee: 0.6192, l_ankle_pitch: 0.1308, l_ankle_roll: 0.0515, r_hip_yaw: 0.0091, r_hip_roll: 0.0178, r_hip_pitch: 0.3026, r_knee: 0.7214, r_ankle_pitch: 0.4895,
    r_ankle_roll: -0.0458}
- beat: 15.375
  pose: {head_pan: -0.0465, head_tilt: -0.2326, l_shoulder_pitch: 1.0201, l_shoulder_roll: 0.6169, l_elbow: 0.9863, r_shoulder_pitch: 1.6071, r_shoulder_roll: -0.255, r_elbow: 1.996, l_hip_yaw: -0.0075,
    l_hip_roll: -0.0767, l_hip_pitch: 0.5627, l_knee: 0.6189, l_ankle_pitch: 0.1283, l_ankle_roll: 0.0506, r_hip_yaw: -0.0005, r_hip_roll: 0.0204, r_hip_pitch: 0.3022, r_knee: 0.7204, r_ankle_pitch: 0.4901,
    r_ankle_roll: -0.0468}
- beat: 15.5
  pose: {head_pan: -0.0466, head_tilt: -0.2331, l_shoulder_pitch: 1.0148, l_shoulder_roll: 0.6108, l_elbow: 0.9897, r_shoulder_pitch: 1.6041, r_shoulder_roll: -0.257, r_elbow: 1.9977, l_hip_yaw: -0.0169,
    l_hip_roll: -0.0756, l_hip_pitch: 0.5654, l_knee: 0.6178, l_ankle_pitch: 0.1256, l_ankle_roll: 0.0501, r_hip_yaw: -0.0098, r_hip_roll: 0.0215, r_hip_pitch: 0.3022, r_knee: 0.7205, r_ankle_pitch: 0.4913,
    r_ankle_roll: -0.0472}
- beat: 15.625
  pose: {head_pan: -0.047, head_tilt: -0.2333, l_shoulder_pitch: 1.014, l_shoulder_roll: 0.6073, l_elbow: 0.9894, r_shoulder_pitch: 1.6014, r_shoulder_roll: -0.2597, r_elbow: 1.9969, l_hip_yaw: -0.0256,
    l_hip_roll: -0.0739, l_hip_pitch: 0.568, l_knee: 0.6172, l_ankle_pitch: 0.1233, l_ankle_roll: 0.0495, r_hip_yaw: -0.0184, r_hip_roll: 0.0232, r_hip_pitch: 0.3019, r_knee: 0.7202, r_ankle_pitch: 0.4923,
    r_ankle_roll: -0.0478}
- beat: 15.75
  pose: {head_pan: -0.0473, head_tilt: -0.2336, l_shoulder_pitch: 1.0167, l_shoulder_roll: 0.6042, l_elbow: 0.9881, r_shoulder_pitch: 1.5987, r_shoulder_roll: -0.2616, r_elbow: 1.9937, l_hip_yaw: -0.0342,
    l_hip_roll: -0.072, l_hip_pitch: 0.5705, l_knee: 0.6168, l_ankle_pitch: 0.1212, l_ankle_roll: 0.0487, r_hip_yaw: -0.0269, r_hip_roll: 0.025, r_hip_pitch: 0.3013, r_knee: 0.7198, r_ankle_pitch: 0.4932,
    r_ankle_roll: -0.0485}
- beat: 15.875
  pose: {head_pan: -0.0473, head_tilt: -0.2343, l_shoulder_pitch: 1.0188, l_shoulder_roll: 0.5999, l_elbow: 0.9879, r_shoulder_pitch: 1.5967, r_shoulder_roll: -0.2624, r_elbow: 1.991, l_hip_yaw: -0.0431,
    l_hip_roll: -0.0708, l_hip_pitch: 0.5726, l_knee: 0.6161, l_ankle_pitch: 0.119, l_ankle_roll: 0.0482, r_hip_yaw: -0.0358, r_hip_roll: 0.0261, r_hip_pitch: 0.3005, r_knee: 0.7199, r_ankle_pitch: 0.4946,
    r_ankle_roll: -0.049}
- beat: 16
  pose: {head_pan: -0.0472, head_tilt: -0.2353, l_shoulder_pitch: 1.0199, l_shoulder_roll: 0.5955, l_elbow: 0.9877, r_shoulder_pitch: 1.5961, r_shoulder_roll: -0.262, r_elbow: 1.9901, l_hip_yaw: -0.051,
    l_hip_roll: -0.0702, l_hip_pitch: 0.5738, l_knee: 0.6156, l_ankle_pitch: 0.1173, l_ankle_roll: 0.0479, r_hip_yaw: -0.0436, r_hip_roll: 0.0266, r_hip_pitch: 0.2994, r_knee: 0.7202, r_ankle_pitch: 0.4962,
    r_ankle_roll: -0.0492}
