# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_041_044
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 41-44, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0556, head_tilt: -0.1284, l_shoulder_pitch: 0.9712, l_shoulder_roll: 0.5545, l_elbow: 1.5309, r_shoulder_pitch: 1.823, r_shoulder_roll: -0.3168, r_elbow: 2.0118, l_hip_yaw: -0.0649,
    l_hip_roll: 0.0928, l_hip_pitch: 0.5779, l_knee: 0.9267, l_ankle_pitch: 0.6124, l_ankle_roll: -0.0075, r_hip_yaw: -0.0391, r_hip_roll: 0.1868, r_hip_pitch: 0.8456, r_knee: 0.4024, r_ankle_pitch: -0.176,
    r_ankle_roll: -0.1049}
- beat: 0.125
  pose: {head_pan: -0.0553, head_tilt: -0.1276, l_shoulder_pitch: 0.9763, l_shoulder_roll: 0.5526, l_elbow: 1.5282, r_shoulder_pitch: 1.8209, r_shoulder_roll: -0.3218, r_elbow: 2.0124, l_hip_yaw: -0.0554,
    l_hip_roll: 0.088, l_hip_pitch: 0.579, l_knee: 0.9289, l_ankle_pitch: 0.6147, l_ankle_roll: -0.0054, r_hip_yaw: -0.0294, r_hip_roll: 0.1824, r_hip_pitch: 0.8487, r_knee: 0.4011, r_ankle_pitch: -0.1794,
    r_ankle_roll: -0.1033}
- beat: 0.25
  pose: {head_pan: -0.0563, head_tilt: -0.1274, l_shoulder_pitch: 0.9861, l_shoulder_roll: 0.5488, l_elbow: 1.5236, r_shoulder_pitch: 1.8192, r_shoulder_roll: -0.3327, r_elbow: 2.0139, l_hip_yaw: -0.0362,
    l_hip_roll: 0.0788, l_hip_pitch: 0.5799, l_knee: 0.9332, l_ankle_pitch: 0.6197, l_ankle_roll: -0.0014, r_hip_yaw: -0.0099, r_hip_roll: 0.1738, r_hip_pitch: 0.8539, r_knee: 0.3988, r_ankle_pitch: -0.1855,
    r_ankle_roll: -0.0999}
- beat: 0.375
  pose: {head_pan: -0.0613, head_tilt: -0.1291, l_shoulder_pitch: 1.0064, l_shoulder_roll: 0.5412, l_elbow: 1.5196, r_shoulder_pitch: 1.8214, r_shoulder_roll: -0.3553, r_elbow: 2.0177, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0595, l_hip_pitch: 0.5789, l_knee: 0.9401, l_ankle_pitch: 0.6298, l_ankle_roll: 0.0069, r_hip_yaw: 0.0292, r_hip_roll: 0.1554, r_hip_pitch: 0.8632, r_knee: 0.3952, r_ankle_pitch: -0.1966,
    r_ankle_roll: -0.0926}
- beat: 0.5
  pose: {head_pan: -0.0673, head_tilt: -0.1314, l_shoulder_pitch: 1.0381, l_shoulder_roll: 0.5235, l_elbow: 1.5214, r_shoulder_pitch: 1.8277, r_shoulder_roll: -0.3829, r_elbow: 2.0231, l_hip_yaw: 0.0591,
    l_hip_roll: 0.0239, l_hip_pitch: 0.5749, l_knee: 0.9441, l_ankle_pitch: 0.6415, l_ankle_roll: 0.0216, r_hip_yaw: 0.0861, r_hip_roll: 0.1202, r_hip_pitch: 0.8783, r_knee: 0.3911, r_ankle_pitch: -0.2129,
    r_ankle_roll: -0.0784}
- beat: 0.625
  pose: {head_pan: -0.0699, head_tilt: -0.1344, l_shoulder_pitch: 1.0737, l_shoulder_roll: 0.4948, l_elbow: 1.5232, r_shoulder_pitch: 1.8317, r_shoulder_roll: -0.3961, r_elbow: 2.0243, l_hip_yaw: 0.1165,
    l_hip_roll: -0.0228, l_hip_pitch: 0.5647, l_knee: 0.9381, l_ankle_pitch: 0.649, l_ankle_roll: 0.04, r_hip_yaw: 0.1435, r_hip_roll: 0.0723, r_hip_pitch: 0.8942, r_knee: 0.3895, r_ankle_pitch: -0.2284,
    r_ankle_roll: -0.0588}
- beat: 0.75
  pose: {head_pan: -0.0712, head_tilt: -0.1378, l_shoulder_pitch: 1.1015, l_shoulder_roll: 0.4704, l_elbow: 1.5231, r_shoulder_pitch: 1.8382, r_shoulder_roll: -0.393, r_elbow: 2.0217, l_hip_yaw: 0.1598,
    l_hip_roll: -0.064, l_hip_pitch: 0.5475, l_knee: 0.9239, l_ankle_pitch: 0.6516, l_ankle_roll: 0.0556, r_hip_yaw: 0.1861, r_hip_roll: 0.029, r_hip_pitch: 0.9033, r_knee: 0.3918, r_ankle_pitch: -0.2368,
    r_ankle_roll: -0.0409}
- beat: 0.875
  pose: {head_pan: -0.0719, head_tilt: -0.1405, l_shoulder_pitch: 1.1179, l_shoulder_roll: 0.457, l_elbow: 1.523, r_shoulder_pitch: 1.8447, r_shoulder_roll: -0.3877, r_elbow: 2.0201, l_hip_yaw: 0.1857,
    l_hip_roll: -0.0893, l_hip_pitch: 0.5325, l_knee: 0.9117, l_ankle_pitch: 0.6523, l_ankle_roll: 0.065, r_hip_yaw: 0.2112, r_hip_roll: 0.0019, r_hip_pitch: 0.9067, r_knee: 0.3949, r_ankle_pitch: -0.2398,
    r_ankle_roll: -0.0297}
- beat: 1
  pose: {head_pan: -0.0722, head_tilt: -0.1425, l_shoulder_pitch: 1.1267, l_shoulder_roll: 0.4504, l_elbow: 1.5228, r_shoulder_pitch: 1.8484, r_shoulder_roll: -0.3844, r_elbow: 2.0195, l_hip_yaw: 0.2, l_hip_roll: -0.1027,
    l_hip_pitch: 0.5223, l_knee: 0.9039, l_ankle_pitch: 0.6526, l_ankle_roll: 0.0698, r_hip_yaw: 0.225, r_hip_roll: -0.0127, r_hip_pitch: 0.9075, r_knee: 0.3973, r_ankle_pitch: -0.2406, r_ankle_roll: -0.0235}
- beat: 1.125
  pose: {head_pan: -0.0723, head_tilt: -0.1446, l_shoulder_pitch: 1.1348, l_shoulder_roll: 0.4447, l_elbow: 1.5223, r_shoulder_pitch: 1.8513, r_shoulder_roll: -0.3815, r_elbow: 2.0189, l_hip_yaw: 0.2137,
    l_hip_roll: -0.115, l_hip_pitch: 0.5116, l_knee: 0.896, l_ankle_pitch: 0.6528, l_ankle_roll: 0.0742, r_hip_yaw: 0.2381, r_hip_roll: -0.0262, r_hip_pitch: 0.9076, r_knee: 0.4, r_ankle_pitch: -0.2408,
    r_ankle_roll: -0.0178}
- beat: 1.25
  pose: {head_pan: -0.0719, head_tilt: -0.149, l_shoulder_pitch: 1.1454, l_shoulder_roll: 0.4373, l_elbow: 1.5205, r_shoulder_pitch: 1.853, r_shoulder_roll: -0.3779, r_elbow: 2.0176, l_hip_yaw: 0.2346,
    l_hip_roll: -0.1319, l_hip_pitch: 0.4921, l_knee: 0.8826, l_ankle_pitch: 0.6534, l_ankle_roll: 0.0802, r_hip_yaw: 0.258, r_hip_roll: -0.0451, r_hip_pitch: 0.9057, r_knee: 0.4055, r_ankle_pitch: -0.2394,
    r_ankle_roll: -0.0097}
- beat: 1.375
  pose: {head_pan: -0.0703, head_tilt: -0.1566, l_shoulder_pitch: 1.1514, l_shoulder_roll: 0.4314, l_elbow: 1.5162, r_shoulder_pitch: 1.846, r_shoulder_roll: -0.3768, r_elbow: 2.0135, l_hip_yaw: 0.2611,
    l_hip_roll: -0.1477, l_hip_pitch: 0.4602, l_knee: 0.8634, l_ankle_pitch: 0.6547, l_ankle_roll: 0.0855, r_hip_yaw: 0.2828, r_hip_roll: -0.0635, r_hip_pitch: 0.8982, r_knee: 0.4153, r_ankle_pitch: -0.2336,
    r_ankle_roll: -0.0014}
- beat: 1.5
  pose: {head_pan: -0.0689, head_tilt: -0.1625, l_shoulder_pitch: 1.141, l_shoulder_roll: 0.4324, l_elbow: 1.5115, r_shoulder_pitch: 1.8295, r_shoulder_roll: -0.381, r_elbow: 2.0088, l_hip_yaw: 0.28, l_hip_roll: -0.1478,
    l_hip_pitch: 0.4275, l_knee: 0.8488, l_ankle_pitch: 0.658, l_ankle_roll: 0.0851, r_hip_yaw: 0.2999, r_hip_roll: -0.0652, r_hip_pitch: 0.8844, r_knee: 0.4262, r_ankle_pitch: -0.2237, r_ankle_roll: 0.0002}
- beat: 1.625
  pose: {head_pan: -0.0677, head_tilt: -0.1633, l_shoulder_pitch: 1.1233, l_shoulder_roll: 0.4393, l_elbow: 1.5102, r_shoulder_pitch: 1.8226, r_shoulder_roll: -0.3819, r_elbow: 2.0103, l_hip_yaw: 0.2832,
    l_hip_roll: -0.1373, l_hip_pitch: 0.4095, l_knee: 0.8437, l_ankle_pitch: 0.6606, l_ankle_roll: 0.081, r_hip_yaw: 0.3022, r_hip_roll: -0.0545, r_hip_pitch: 0.8726, r_knee: 0.4328, r_ankle_pitch: -0.2152,
    r_ankle_roll: -0.0039}
- beat: 1.75
  pose: {head_pan: -0.0657, head_tilt: -0.1623, l_shoulder_pitch: 1.1118, l_shoulder_roll: 0.4478, l_elbow: 1.5139, r_shoulder_pitch: 1.8276, r_shoulder_roll: -0.376, r_elbow: 2.0156, l_hip_yaw: 0.2787,
    l_hip_roll: -0.1343, l_hip_pitch: 0.4039, l_knee: 0.8394, l_ankle_pitch: 0.659, l_ankle_roll: 0.0797, r_hip_yaw: 0.2976, r_hip_roll: -0.0509, r_hip_pitch: 0.8688, r_knee: 0.4359, r_ankle_pitch: -0.2112,
    r_ankle_roll: -0.0057}
- beat: 1.875
  pose: {head_pan: -0.0647, head_tilt: -0.1612, l_shoulder_pitch: 1.1078, l_shoulder_roll: 0.4542, l_elbow: 1.5185, r_shoulder_pitch: 1.8311, r_shoulder_roll: -0.3705, r_elbow: 2.0194, l_hip_yaw: 0.2751,
    l_hip_roll: -0.1365, l_hip_pitch: 0.4043, l_knee: 0.8367, l_ankle_pitch: 0.6566, l_ankle_roll: 0.0804, r_hip_yaw: 0.2941, r_hip_roll: -0.0529, r_hip_pitch: 0.8696, r_knee: 0.4365, r_ankle_pitch: -0.2107,
    r_ankle_roll: -0.0053}
- beat: 2
  pose: {head_pan: -0.0644, head_tilt: -0.1607, l_shoulder_pitch: 1.107, l_shoulder_roll: 0.4579, l_elbow: 1.5218, r_shoulder_pitch: 1.8314, r_shoulder_roll: -0.367, r_elbow: 2.0215, l_hip_yaw: 0.2731,
    l_hip_roll: -0.1388, l_hip_pitch: 0.4063, l_knee: 0.8358, l_ankle_pitch: 0.6552, l_ankle_roll: 0.0811, r_hip_yaw: 0.2923, r_hip_roll: -0.0552, r_hip_pitch: 0.8713, r_knee: 0.4361, r_ankle_pitch: -0.2114,
    r_ankle_roll: -0.0047}
- beat: 2.125
  pose: {head_pan: -0.0643, head_tilt: -0.1603, l_shoulder_pitch: 1.107, l_shoulder_roll: 0.4616, l_elbow: 1.5252, r_shoulder_pitch: 1.8306, r_shoulder_roll: -0.3636, r_elbow: 2.0233, l_hip_yaw: 0.2714,
    l_hip_roll: -0.1414, l_hip_pitch: 0.4092, l_knee: 0.8355, l_ankle_pitch: 0.6538, l_ankle_roll: 0.082, r_hip_yaw: 0.2908, r_hip_roll: -0.0577, r_hip_pitch: 0.8734, r_knee: 0.4352, r_ankle_pitch: -0.2126,
    r_ankle_roll: -0.0039}
- beat: 2.25
  pose: {head_pan: -0.0646, head_tilt: -0.1605, l_shoulder_pitch: 1.1085, l_shoulder_roll: 0.4667, l_elbow: 1.5307, r_shoulder_pitch: 1.8247, r_shoulder_roll: -0.3582, r_elbow: 2.0251, l_hip_yaw: 0.2689,
    l_hip_roll: -0.1453, l_hip_pitch: 0.4165, l_knee: 0.8372, l_ankle_pitch: 0.6523, l_ankle_roll: 0.0834, r_hip_yaw: 0.2887, r_hip_roll: -0.0615, r_hip_pitch: 0.8779, r_knee: 0.4326, r_ankle_pitch: -0.2158,
    r_ankle_roll: -0.0027}
- beat: 2.375
  pose: {head_pan: -0.0649, head_tilt: -0.1621, l_shoulder_pitch: 1.1098, l_shoulder_roll: 0.4727, l_elbow: 1.5389, r_shoulder_pitch: 1.8123, r_shoulder_roll: -0.351, r_elbow: 2.0252, l_hip_yaw: 0.2654,
    l_hip_roll: -0.1476, l_hip_pitch: 0.4302, l_knee: 0.8438, l_ankle_pitch: 0.6518, l_ankle_roll: 0.0842, r_hip_yaw: 0.2858, r_hip_roll: -0.0637, r_hip_pitch: 0.8847, r_knee: 0.4271, r_ankle_pitch: -0.2216,
    r_ankle_roll: -0.0021}
- beat: 2.5
  pose: {head_pan: -0.0654, head_tilt: -0.1643, l_shoulder_pitch: 1.1027, l_shoulder_roll: 0.4789, l_elbow: 1.5509, r_shoulder_pitch: 1.8069, r_shoulder_roll: -0.3411, r_elbow: 2.0202, l_hip_yaw: 0.2578,
    l_hip_roll: -0.1406, l_hip_pitch: 0.451, l_knee: 0.8592, l_ankle_pitch: 0.6541, l_ankle_roll: 0.0818, r_hip_yaw: 0.2791, r_hip_roll: -0.0558, r_hip_pitch: 0.891, r_knee: 0.4187, r_ankle_pitch: -0.2284,
    r_ankle_roll: -0.0056}
- beat: 2.625
  pose: {head_pan: -0.0672, head_tilt: -0.1659, l_shoulder_pitch: 1.0801, l_shoulder_roll: 0.4852, l_elbow: 1.5614, r_shoulder_pitch: 1.8127, r_shoulder_roll: -0.3264, r_elbow: 2.0102, l_hip_yaw: 0.2423,
    l_hip_roll: -0.1232, l_hip_pitch: 0.471, l_knee: 0.8764, l_ankle_pitch: 0.6568, l_ankle_roll: 0.0756, r_hip_yaw: 0.2645, r_hip_roll: -0.0366, r_hip_pitch: 0.8928, r_knee: 0.4117, r_ankle_pitch: -0.2315,
    r_ankle_roll: -0.0138}
- beat: 2.75
  pose: {head_pan: -0.07, head_tilt: -0.166, l_shoulder_pitch: 1.0572, l_shoulder_roll: 0.4946, l_elbow: 1.5635, r_shoulder_pitch: 1.8195, r_shoulder_roll: -0.3123, r_elbow: 2.0021, l_hip_yaw: 0.2229, l_hip_roll: -0.1022,
    l_hip_pitch: 0.4843, l_knee: 0.8893, l_ankle_pitch: 0.658, l_ankle_roll: 0.068, r_hip_yaw: 0.2458, r_hip_roll: -0.0135, r_hip_pitch: 0.8901, r_knee: 0.4081, r_ankle_pitch: -0.2301, r_ankle_roll: -0.0236}
- beat: 2.875
  pose: {head_pan: -0.0716, head_tilt: -0.1656, l_shoulder_pitch: 1.0469, l_shoulder_roll: 0.5028, l_elbow: 1.5597, r_shoulder_pitch: 1.8245, r_shoulder_roll: -0.3021, r_elbow: 1.9967, l_hip_yaw: 0.2074,
    l_hip_roll: -0.0861, l_hip_pitch: 0.4929, l_knee: 0.8976, l_ankle_pitch: 0.6585, l_ankle_roll: 0.062, r_hip_yaw: 0.2308, r_hip_roll: 0.004, r_hip_pitch: 0.8872, r_knee: 0.4061, r_ankle_pitch: -0.2282,
    r_ankle_roll: -0.0311}
- beat: 3
  pose: {head_pan: -0.0724, head_tilt: -0.1655, l_shoulder_pitch: 1.0433, l_shoulder_roll: 0.5077, l_elbow: 1.5557, r_shoulder_pitch: 1.8276, r_shoulder_roll: -0.2957, r_elbow: 1.993, l_hip_yaw: 0.1972,
    l_hip_roll: -0.0759, l_hip_pitch: 0.4982, l_knee: 0.9026, l_ankle_pitch: 0.6585, l_ankle_roll: 0.0582, r_hip_yaw: 0.2208, r_hip_roll: 0.0151, r_hip_pitch: 0.8852, r_knee: 0.405, r_ankle_pitch: -0.2268,
    r_ankle_roll: -0.0358}
- beat: 3.125
  pose: {head_pan: -0.0729, head_tilt: -0.1656, l_shoulder_pitch: 1.0423, l_shoulder_roll: 0.5122, l_elbow: 1.5503, r_shoulder_pitch: 1.8306, r_shoulder_roll: -0.2889, r_elbow: 1.9889, l_hip_yaw: 0.186,
    l_hip_roll: -0.0652, l_hip_pitch: 0.5036, l_knee: 0.9076, l_ankle_pitch: 0.6583, l_ankle_roll: 0.0541, r_hip_yaw: 0.2099, r_hip_roll: 0.0267, r_hip_pitch: 0.8831, r_knee: 0.404, r_ankle_pitch: -0.2252,
    r_ankle_roll: -0.0408}
- beat: 3.25
  pose: {head_pan: -0.0733, head_tilt: -0.1663, l_shoulder_pitch: 1.0443, l_shoulder_roll: 0.5174, l_elbow: 1.5402, r_shoulder_pitch: 1.8344, r_shoulder_roll: -0.2777, r_elbow: 1.9815, l_hip_yaw: 0.1649,
    l_hip_roll: -0.0463, l_hip_pitch: 0.513, l_knee: 0.9157, l_ankle_pitch: 0.6574, l_ankle_roll: 0.047, r_hip_yaw: 0.1892, r_hip_roll: 0.047, r_hip_pitch: 0.8791, r_knee: 0.4024, r_ankle_pitch: -0.2219,
    r_ankle_roll: -0.0493}
- beat: 3.375
  pose: {head_pan: -0.0743, head_tilt: -0.1673, l_shoulder_pitch: 1.0521, l_shoulder_roll: 0.5171, l_elbow: 1.529, r_shoulder_pitch: 1.8362, r_shoulder_roll: -0.2645, r_elbow: 1.9725, l_hip_yaw: 0.126,
    l_hip_roll: -0.0168, l_hip_pitch: 0.5305, l_knee: 0.9266, l_ankle_pitch: 0.6531, l_ankle_roll: 0.036, r_hip_yaw: 0.1511, r_hip_roll: 0.0783, r_hip_pitch: 0.874, r_knee: 0.3999, r_ankle_pitch: -0.2164,
    r_ankle_roll: -0.0624}
- beat: 3.5
  pose: {head_pan: -0.0766, head_tilt: -0.1668, l_shoulder_pitch: 1.0596, l_shoulder_roll: 0.5099, l_elbow: 1.5248, r_shoulder_pitch: 1.8309, r_shoulder_roll: -0.2594, r_elbow: 1.9705, l_hip_yaw: 0.0755,
    l_hip_roll: 0.0175, l_hip_pitch: 0.5587, l_knee: 0.9402, l_ankle_pitch: 0.6454, l_ankle_roll: 0.023, r_hip_yaw: 0.1016, r_hip_roll: 0.1138, r_hip_pitch: 0.8725, r_knee: 0.3949, r_ankle_pitch: -0.2119,
    r_ankle_roll: -0.0768}
- beat: 3.625
  pose: {head_pan: -0.079, head_tilt: -0.167, l_shoulder_pitch: 1.0531, l_shoulder_roll: 0.4917, l_elbow: 1.5103, r_shoulder_pitch: 1.8034, r_shoulder_roll: -0.2671, r_elbow: 1.973, l_hip_yaw: 0.0329, l_hip_roll: 0.0481,
    l_hip_pitch: 0.5845, l_knee: 0.9525, l_ankle_pitch: 0.6388, l_ankle_roll: 0.0114, r_hip_yaw: 0.0599, r_hip_roll: 0.1445, r_hip_pitch: 0.8721, r_knee: 0.3902, r_ankle_pitch: -0.2086, r_ankle_roll: -0.0886}
- beat: 3.75
  pose: {head_pan: -0.0826, head_tilt: -0.1643, l_shoulder_pitch: 1.0155, l_shoulder_roll: 0.4544, l_elbow: 1.4889, r_shoulder_pitch: 1.7558, r_shoulder_roll: -0.2866, r_elbow: 1.9784, l_hip_yaw: 0.0066,
    l_hip_roll: 0.067, l_hip_pitch: 0.5994, l_knee: 0.9593, l_ankle_pitch: 0.6344, l_ankle_roll: 0.0047, r_hip_yaw: 0.0339, r_hip_roll: 0.163, r_hip_pitch: 0.8714, r_knee: 0.3877, r_ankle_pitch: -0.2061,
    r_ankle_roll: -0.095}
- beat: 3.875
  pose: {head_pan: -0.0869, head_tilt: -0.1593, l_shoulder_pitch: 0.9713, l_shoulder_roll: 0.4193, l_elbow: 1.4711, r_shoulder_pitch: 1.7133, r_shoulder_roll: -0.3106, r_elbow: 1.9847, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0778, l_hip_pitch: 0.6081, l_knee: 0.9636, l_ankle_pitch: 0.6324, l_ankle_roll: 0.0013, r_hip_yaw: 0.0203, r_hip_roll: 0.1733, r_hip_pitch: 0.8715, r_knee: 0.3861, r_ankle_pitch: -0.2049,
    r_ankle_roll: -0.098}
- beat: 4
  pose: {head_pan: -0.09, head_tilt: -0.1555, l_shoulder_pitch: 0.9401, l_shoulder_roll: 0.3964, l_elbow: 1.4588, r_shoulder_pitch: 1.6845, r_shoulder_roll: -0.3287, r_elbow: 1.989, l_hip_yaw: -0.0147,
    l_hip_roll: 0.0842, l_hip_pitch: 0.6134, l_knee: 0.9664, l_ankle_pitch: 0.6316, l_ankle_roll: -0.0007, r_hip_yaw: 0.0129, r_hip_roll: 0.1794, r_hip_pitch: 0.8716, r_knee: 0.385, r_ankle_pitch: -0.2043,
    r_ankle_roll: -0.0997}
- beat: 4.125
  pose: {head_pan: -0.0937, head_tilt: -0.1511, l_shoulder_pitch: 0.905, l_shoulder_roll: 0.3729, l_elbow: 1.4435, r_shoulder_pitch: 1.6511, r_shoulder_roll: -0.3511, r_elbow: 1.9933, l_hip_yaw: -0.0215,
    l_hip_roll: 0.0907, l_hip_pitch: 0.6186, l_knee: 0.9694, l_ankle_pitch: 0.631, l_ankle_roll: -0.0025, r_hip_yaw: 0.0062, r_hip_roll: 0.1855, r_hip_pitch: 0.8718, r_knee: 0.3839, r_ankle_pitch: -0.2038,
    r_ankle_roll: -0.1013}
- beat: 4.25
  pose: {head_pan: -0.0999, head_tilt: -0.1432, l_shoulder_pitch: 0.8422, l_shoulder_roll: 0.3333, l_elbow: 1.4137, r_shoulder_pitch: 1.5887, r_shoulder_roll: -0.3938, r_elbow: 2.0003, l_hip_yaw: -0.0319,
    l_hip_roll: 0.1009, l_hip_pitch: 0.6272, l_knee: 0.9743, l_ankle_pitch: 0.6303, l_ankle_roll: -0.0054, r_hip_yaw: -0.004, r_hip_roll: 0.1952, r_hip_pitch: 0.8724, r_knee: 0.382, r_ankle_pitch: -0.2031,
    r_ankle_roll: -0.1036}
- beat: 4.375
  pose: {head_pan: -0.1079, head_tilt: -0.1308, l_shoulder_pitch: 0.7363, l_shoulder_roll: 0.2735, l_elbow: 1.3587, r_shoulder_pitch: 1.4785, r_shoulder_roll: -0.4712, r_elbow: 2.012, l_hip_yaw: -0.0436,
    l_hip_roll: 0.1127, l_hip_pitch: 0.6388, l_knee: 0.9799, l_ankle_pitch: 0.6295, l_ankle_roll: -0.008, r_hip_yaw: -0.0152, r_hip_roll: 0.2061, r_hip_pitch: 0.8746, r_knee: 0.3792, r_ankle_pitch: -0.2025,
    r_ankle_roll: -0.1055}
- beat: 4.5
  pose: {head_pan: -0.1135, head_tilt: -0.117, l_shoulder_pitch: 0.6031, l_shoulder_roll: 0.2108, l_elbow: 1.3005, r_shoulder_pitch: 1.3502, r_shoulder_roll: -0.5592, r_elbow: 2.0309, l_hip_yaw: -0.0456,
    l_hip_roll: 0.1198, l_hip_pitch: 0.6492, l_knee: 0.9856, l_ankle_pitch: 0.6314, l_ankle_roll: -0.0083, r_hip_yaw: -0.0168, r_hip_roll: 0.2127, r_hip_pitch: 0.8791, r_knee: 0.3759, r_ankle_pitch: -0.2034,
    r_ankle_roll: -0.1054}
- beat: 4.625
  pose: {head_pan: -0.1173, head_tilt: -0.1023, l_shoulder_pitch: 0.4928, l_shoulder_roll: 0.1674, l_elbow: 1.279, r_shoulder_pitch: 1.2599, r_shoulder_roll: -0.5978, r_elbow: 2.0472, l_hip_yaw: -0.0309,
    l_hip_roll: 0.1255, l_hip_pitch: 0.6556, l_knee: 0.9972, l_ankle_pitch: 0.6409, l_ankle_roll: -0.0086, r_hip_yaw: -0.0016, r_hip_roll: 0.2182, r_hip_pitch: 0.8828, r_knee: 0.3719, r_ankle_pitch: -0.2066,
    r_ankle_roll: -0.1057}
- beat: 4.75
  pose: {head_pan: -0.1144, head_tilt: -0.0886, l_shoulder_pitch: 0.4394, l_shoulder_roll: 0.1404, l_elbow: 1.2751, r_shoulder_pitch: 1.208, r_shoulder_roll: -0.5951, r_elbow: 2.0512, l_hip_yaw: -0.0152,
    l_hip_roll: 0.13, l_hip_pitch: 0.6536, l_knee: 1.0062, l_ankle_pitch: 0.6507, l_ankle_roll: -0.0095, r_hip_yaw: 0.0139, r_hip_roll: 0.2227, r_hip_pitch: 0.8814, r_knee: 0.3705, r_ankle_pitch: -0.2076,
    r_ankle_roll: -0.1065}
- beat: 4.875
  pose: {head_pan: -0.1062, head_tilt: -0.0788, l_shoulder_pitch: 0.4222, l_shoulder_roll: 0.1284, l_elbow: 1.2729, r_shoulder_pitch: 1.1763, r_shoulder_roll: -0.5878, r_elbow: 2.0496, l_hip_yaw: -0.0062,
    l_hip_roll: 0.1338, l_hip_pitch: 0.6493, l_knee: 1.011, l_ankle_pitch: 0.657, l_ankle_roll: -0.0106, r_hip_yaw: 0.0227, r_hip_roll: 0.2264, r_hip_pitch: 0.8781, r_knee: 0.3706, r_ankle_pitch: -0.207,
    r_ankle_roll: -0.1074}
- beat: 5
  pose: {head_pan: -0.0984, head_tilt: -0.0729, l_shoulder_pitch: 0.418, l_shoulder_roll: 0.1249, l_elbow: 1.2719, r_shoulder_pitch: 1.1562, r_shoulder_roll: -0.5837, r_elbow: 2.0469, l_hip_yaw: -0.001,
    l_hip_roll: 0.1369, l_hip_pitch: 0.647, l_knee: 1.0145, l_ankle_pitch: 0.6609, l_ankle_roll: -0.0116, r_hip_yaw: 0.0276, r_hip_roll: 0.2294, r_hip_pitch: 0.876, r_knee: 0.3706, r_ankle_pitch: -0.2067,
    r_ankle_roll: -0.1083}
- beat: 5.125
  pose: {head_pan: -0.0895, head_tilt: -0.0678, l_shoulder_pitch: 0.4166, l_shoulder_roll: 0.1232, l_elbow: 1.2712, r_shoulder_pitch: 1.1346, r_shoulder_roll: -0.5805, r_elbow: 2.0421, l_hip_yaw: 0.0042,
    l_hip_roll: 0.1404, l_hip_pitch: 0.6458, l_knee: 1.0186, l_ankle_pitch: 0.6648, l_ankle_roll: -0.0128, r_hip_yaw: 0.0327, r_hip_roll: 0.2327, r_hip_pitch: 0.8744, r_knee: 0.3703, r_ankle_pitch: -0.2067,
    r_ankle_roll: -0.1093}
- beat: 5.25
  pose: {head_pan: -0.0728, head_tilt: -0.0618, l_shoulder_pitch: 0.4195, l_shoulder_roll: 0.124, l_elbow: 1.271, r_shoulder_pitch: 1.0943, r_shoulder_roll: -0.5776, r_elbow: 2.0279, l_hip_yaw: 0.0134,
    l_hip_roll: 0.146, l_hip_pitch: 0.6466, l_knee: 1.0269, l_ankle_pitch: 0.6714, l_ankle_roll: -0.0148, r_hip_yaw: 0.0418, r_hip_roll: 0.2381, r_hip_pitch: 0.8736, r_knee: 0.3689, r_ankle_pitch: -0.2081,
    r_ankle_roll: -0.111}
- beat: 5.375
  pose: {head_pan: -0.048, head_tilt: -0.0605, l_shoulder_pitch: 0.4271, l_shoulder_roll: 0.1283, l_elbow: 1.2776, r_shoulder_pitch: 1.0347, r_shoulder_roll: -0.5796, r_elbow: 1.997, l_hip_yaw: 0.0312,
    l_hip_roll: 0.1485, l_hip_pitch: 0.6547, l_knee: 1.0407, l_ankle_pitch: 0.6803, l_ankle_roll: -0.0155, r_hip_yaw: 0.0598, r_hip_roll: 0.2403, r_hip_pitch: 0.8792, r_knee: 0.3648, r_ankle_pitch: -0.2147,
    r_ankle_roll: -0.1115}
- beat: 5.5
  pose: {head_pan: -0.0272, head_tilt: -0.0628, l_shoulder_pitch: 0.4282, l_shoulder_roll: 0.1319, l_elbow: 1.2951, r_shoulder_pitch: 1.0073, r_shoulder_roll: -0.5871, r_elbow: 1.9826, l_hip_yaw: 0.0602,
    l_hip_roll: 0.1304, l_hip_pitch: 0.6684, l_knee: 1.0504, l_ankle_pitch: 0.6863, l_ankle_roll: -0.0084, r_hip_yaw: 0.0899, r_hip_roll: 0.2226, r_hip_pitch: 0.8966, r_knee: 0.3585, r_ankle_pitch: -0.2286,
    r_ankle_roll: -0.1051}
- beat: 5.625
  pose: {head_pan: -0.0173, head_tilt: -0.0628, l_shoulder_pitch: 0.4267, l_shoulder_roll: 0.1286, l_elbow: 1.3022, r_shoulder_pitch: 1.0043, r_shoulder_roll: -0.589, r_elbow: 1.9791, l_hip_yaw: 0.0898,
    l_hip_roll: 0.0913, l_hip_pitch: 0.6706, l_knee: 1.0434, l_ankle_pitch: 0.6855, l_ankle_roll: 0.0066, r_hip_yaw: 0.1204, r_hip_roll: 0.1844, r_hip_pitch: 0.9142, r_knee: 0.3558, r_ankle_pitch: -0.2414,
    r_ankle_roll: -0.0913}
- beat: 5.75
  pose: {head_pan: -0.0141, head_tilt: -0.063, l_shoulder_pitch: 0.424, l_shoulder_roll: 0.123, l_elbow: 1.3054, r_shoulder_pitch: 0.9976, r_shoulder_roll: -0.582, r_elbow: 1.974, l_hip_yaw: 0.1115, l_hip_roll: 0.0555,
    l_hip_pitch: 0.6604, l_knee: 1.0285, l_ankle_pitch: 0.6827, l_ankle_roll: 0.0201, r_hip_yaw: 0.1423, r_hip_roll: 0.1491, r_hip_pitch: 0.9224, r_knee: 0.3572, r_ankle_pitch: -0.2475, r_ankle_roll: -0.0784}
- beat: 5.875
  pose: {head_pan: -0.0128, head_tilt: -0.064, l_shoulder_pitch: 0.4224, l_shoulder_roll: 0.1204, l_elbow: 1.3089, r_shoulder_pitch: 0.9922, r_shoulder_roll: -0.5759, r_elbow: 1.9731, l_hip_yaw: 0.1245,
    l_hip_roll: 0.0343, l_hip_pitch: 0.6511, l_knee: 1.0178, l_ankle_pitch: 0.6808, l_ankle_roll: 0.028, r_hip_yaw: 0.1551, r_hip_roll: 0.1279, r_hip_pitch: 0.9254, r_knee: 0.3589, r_ankle_pitch: -0.2498,
    r_ankle_roll: -0.0706}
- beat: 6
  pose: {head_pan: -0.0121, head_tilt: -0.0652, l_shoulder_pitch: 0.422, l_shoulder_roll: 0.1197, l_elbow: 1.3112, r_shoulder_pitch: 0.9895, r_shoulder_roll: -0.5725, r_elbow: 1.9737, l_hip_yaw: 0.1316,
    l_hip_roll: 0.0228, l_hip_pitch: 0.6452, l_knee: 1.0115, l_ankle_pitch: 0.6799, l_ankle_roll: 0.0321, r_hip_yaw: 0.1621, r_hip_roll: 0.1164, r_hip_pitch: 0.9266, r_knee: 0.3601, r_ankle_pitch: -0.2507,
    r_ankle_roll: -0.0663}
- beat: 6.125
  pose: {head_pan: -0.0114, head_tilt: -0.0667, l_shoulder_pitch: 0.4221, l_shoulder_roll: 0.1196, l_elbow: 1.3136, r_shoulder_pitch: 0.9874, r_shoulder_roll: -0.5692, r_elbow: 1.9746, l_hip_yaw: 0.1384,
    l_hip_roll: 0.012, l_hip_pitch: 0.6393, l_knee: 1.0055, l_ankle_pitch: 0.6789, l_ankle_roll: 0.036, r_hip_yaw: 0.1688, r_hip_roll: 0.1055, r_hip_pitch: 0.9275, r_knee: 0.3614, r_ankle_pitch: -0.2516,
    r_ankle_roll: -0.0622}
- beat: 6.25
  pose: {head_pan: -0.0104, head_tilt: -0.0698, l_shoulder_pitch: 0.4232, l_shoulder_roll: 0.1219, l_elbow: 1.3179, r_shoulder_pitch: 0.987, r_shoulder_roll: -0.5628, r_elbow: 1.9757, l_hip_yaw: 0.1492,
    l_hip_roll: -0.0041, l_hip_pitch: 0.6304, l_knee: 0.9965, l_ankle_pitch: 0.6777, l_ankle_roll: 0.0418, r_hip_yaw: 0.1793, r_hip_roll: 0.0891, r_hip_pitch: 0.9289, r_knee: 0.3632, r_ankle_pitch: -0.2528,
    r_ankle_roll: -0.0561}
- beat: 6.375
  pose: {head_pan: -0.0092, head_tilt: -0.0739, l_shoulder_pitch: 0.4264, l_shoulder_roll: 0.1315, l_elbow: 1.3255, r_shoulder_pitch: 0.9947, r_shoulder_roll: -0.5481, r_elbow: 1.9736, l_hip_yaw: 0.1658,
    l_hip_roll: -0.0254, l_hip_pitch: 0.6204, l_knee: 0.9868, l_ankle_pitch: 0.6771, l_ankle_roll: 0.0492, r_hip_yaw: 0.1956, r_hip_roll: 0.0671, r_hip_pitch: 0.9321, r_knee: 0.3648, r_ankle_pitch: -0.2558,
    r_ankle_roll: -0.048}
- beat: 6.5
  pose: {head_pan: -0.0082, head_tilt: -0.0758, l_shoulder_pitch: 0.4344, l_shoulder_roll: 0.1487, l_elbow: 1.3328, r_shoulder_pitch: 1.0146, r_shoulder_roll: -0.5242, r_elbow: 1.9699, l_hip_yaw: 0.1846,
    l_hip_roll: -0.0454, l_hip_pitch: 0.6161, l_knee: 0.9821, l_ankle_pitch: 0.6782, l_ankle_roll: 0.0558, r_hip_yaw: 0.214, r_hip_roll: 0.046, r_hip_pitch: 0.9381, r_knee: 0.3644, r_ankle_pitch: -0.2614,
    r_ankle_roll: -0.0402}
- beat: 6.625
  pose: {head_pan: -0.0085, head_tilt: -0.0775, l_shoulder_pitch: 0.449, l_shoulder_roll: 0.1629, l_elbow: 1.3366, r_shoulder_pitch: 1.0287, r_shoulder_roll: -0.5039, r_elbow: 1.9693, l_hip_yaw: 0.196,
    l_hip_roll: -0.0577, l_hip_pitch: 0.6184, l_knee: 0.9825, l_ankle_pitch: 0.6792, l_ankle_roll: 0.0598, r_hip_yaw: 0.2255, r_hip_roll: 0.0328, r_hip_pitch: 0.9443, r_knee: 0.3627, r_ankle_pitch: -0.2669,
    r_ankle_roll: -0.0355}
- beat: 6.75
  pose: {head_pan: -0.0106, head_tilt: -0.0778, l_shoulder_pitch: 0.4644, l_shoulder_roll: 0.1684, l_elbow: 1.3404, r_shoulder_pitch: 1.0307, r_shoulder_roll: -0.491, r_elbow: 1.9651, l_hip_yaw: 0.1995,
    l_hip_roll: -0.0658, l_hip_pitch: 0.6287, l_knee: 0.9865, l_ankle_pitch: 0.6789, l_ankle_roll: 0.0626, r_hip_yaw: 0.2295, r_hip_roll: 0.0244, r_hip_pitch: 0.9528, r_knee: 0.3592, r_ankle_pitch: -0.273,
    r_ankle_roll: -0.0324}
- beat: 6.875
  pose: {head_pan: -0.0126, head_tilt: -0.0764, l_shoulder_pitch: 0.4723, l_shoulder_roll: 0.1683, l_elbow: 1.3451, r_shoulder_pitch: 1.0312, r_shoulder_roll: -0.4841, r_elbow: 1.9615, l_hip_yaw: 0.2014,
    l_hip_roll: -0.0725, l_hip_pitch: 0.6398, l_knee: 0.9908, l_ankle_pitch: 0.6785, l_ankle_roll: 0.0651, r_hip_yaw: 0.2319, r_hip_roll: 0.0173, r_hip_pitch: 0.9612, r_knee: 0.3557, r_ankle_pitch: -0.2788,
    r_ankle_roll: -0.0298}
- beat: 7
  pose: {head_pan: -0.0139, head_tilt: -0.0754, l_shoulder_pitch: 0.4756, l_shoulder_roll: 0.1671, l_elbow: 1.3483, r_shoulder_pitch: 1.032, r_shoulder_roll: -0.481, r_elbow: 1.96, l_hip_yaw: 0.2026, l_hip_roll: -0.0773,
    l_hip_pitch: 0.6468, l_knee: 0.9933, l_ankle_pitch: 0.6782, l_ankle_roll: 0.0669, r_hip_yaw: 0.2335, r_hip_roll: 0.0123, r_hip_pitch: 0.9667, r_knee: 0.3535, r_ankle_pitch: -0.2825, r_ankle_roll: -0.0279}
- beat: 7.125
  pose: {head_pan: -0.0153, head_tilt: -0.0744, l_shoulder_pitch: 0.4781, l_shoulder_roll: 0.1649, l_elbow: 1.3514, r_shoulder_pitch: 1.0333, r_shoulder_roll: -0.479, r_elbow: 1.9594, l_hip_yaw: 0.2039,
    l_hip_roll: -0.0827, l_hip_pitch: 0.6534, l_knee: 0.9952, l_ankle_pitch: 0.6777, l_ankle_roll: 0.0689, r_hip_yaw: 0.2351, r_hip_roll: 0.0067, r_hip_pitch: 0.9722, r_knee: 0.3513, r_ankle_pitch: -0.2861,
    r_ankle_roll: -0.0258}
- beat: 7.25
  pose: {head_pan: -0.0176, head_tilt: -0.0744, l_shoulder_pitch: 0.4815, l_shoulder_roll: 0.158, l_elbow: 1.3539, r_shoulder_pitch: 1.036, r_shoulder_roll: -0.4808, r_elbow: 1.9611, l_hip_yaw: 0.2051,
    l_hip_roll: -0.0931, l_hip_pitch: 0.6595, l_knee: 0.9939, l_ankle_pitch: 0.6754, l_ankle_roll: 0.0728, r_hip_yaw: 0.2367, r_hip_roll: -0.0041, r_hip_pitch: 0.9791, r_knee: 0.3494, r_ankle_pitch: -0.2903,
    r_ankle_roll: -0.0216}
- beat: 7.375
  pose: {head_pan: -0.0203, head_tilt: -0.0779, l_shoulder_pitch: 0.487, l_shoulder_roll: 0.1401, l_elbow: 1.3521, r_shoulder_pitch: 1.0394, r_shoulder_roll: -0.4933, r_elbow: 1.9674, l_hip_yaw: 0.2038,
    l_hip_roll: -0.1127, l_hip_pitch: 0.6534, l_knee: 0.9784, l_ankle_pitch: 0.6677, l_ankle_roll: 0.0802, r_hip_yaw: 0.2353, r_hip_roll: -0.0241, r_hip_pitch: 0.9825, r_knee: 0.3514, r_ankle_pitch: -0.2905,
    r_ankle_roll: -0.0138}
- beat: 7.5
  pose: {head_pan: -0.0223, head_tilt: -0.0827, l_shoulder_pitch: 0.4903, l_shoulder_roll: 0.1149, l_elbow: 1.3477, r_shoulder_pitch: 1.033, r_shoulder_roll: -0.5118, r_elbow: 1.9767, l_hip_yaw: 0.1985,
    l_hip_roll: -0.1385, l_hip_pitch: 0.6284, l_knee: 0.9445, l_ankle_pitch: 0.6537, l_ankle_roll: 0.0897, r_hip_yaw: 0.2295, r_hip_roll: -0.0504, r_hip_pitch: 0.9781, r_knee: 0.3602, r_ankle_pitch: -0.2833,
    r_ankle_roll: -0.0036}
- beat: 7.625
  pose: {head_pan: -0.0225, head_tilt: -0.0846, l_shoulder_pitch: 0.4938, l_shoulder_roll: 0.0937, l_elbow: 1.3297, r_shoulder_pitch: 1.0179, r_shoulder_roll: -0.5285, r_elbow: 1.9848, l_hip_yaw: 0.1861,
    l_hip_roll: -0.163, l_hip_pitch: 0.5952, l_knee: 0.9012, l_ankle_pitch: 0.6349, l_ankle_roll: 0.0984, r_hip_yaw: 0.2161, r_hip_roll: -0.075, r_hip_pitch: 0.9697, r_knee: 0.3737, r_ankle_pitch: -0.2707,
    r_ankle_roll: 0.0055}
- beat: 7.75
  pose: {head_pan: -0.0231, head_tilt: -0.0828, l_shoulder_pitch: 0.5002, l_shoulder_roll: 0.0824, l_elbow: 1.3011, r_shoulder_pitch: 1.0077, r_shoulder_roll: -0.5405, r_elbow: 1.9862, l_hip_yaw: 0.1675,
    l_hip_roll: -0.1789, l_hip_pitch: 0.5655, l_knee: 0.862, l_ankle_pitch: 0.6162, l_ankle_roll: 0.1038, r_hip_yaw: 0.1968, r_hip_roll: -0.0905, r_hip_pitch: 0.9604, r_knee: 0.3881, r_ankle_pitch: -0.2564,
    r_ankle_roll: 0.0107}
- beat: 7.875
  pose: {head_pan: -0.0247, head_tilt: -0.0796, l_shoulder_pitch: 0.5063, l_shoulder_roll: 0.0783, l_elbow: 1.2782, r_shoulder_pitch: 1.0011, r_shoulder_roll: -0.5471, r_elbow: 1.9841, l_hip_yaw: 0.1508,
    l_hip_roll: -0.1845, l_hip_pitch: 0.5456, l_knee: 0.8367, l_ankle_pitch: 0.6035, l_ankle_roll: 0.1056, r_hip_yaw: 0.1797, r_hip_roll: -0.0954, r_hip_pitch: 0.9525, r_knee: 0.3992, r_ankle_pitch: -0.2448,
    r_ankle_roll: 0.012}
- beat: 8
  pose: {head_pan: -0.026, head_tilt: -0.0772, l_shoulder_pitch: 0.5102, l_shoulder_roll: 0.0764, l_elbow: 1.2638, r_shoulder_pitch: 0.9968, r_shoulder_roll: -0.5508, r_elbow: 1.9825, l_hip_yaw: 0.1395,
    l_hip_roll: -0.1861, l_hip_pitch: 0.5336, l_knee: 0.8221, l_ankle_pitch: 0.5959, l_ankle_roll: 0.106, r_hip_yaw: 0.168, r_hip_roll: -0.0965, r_hip_pitch: 0.947, r_knee: 0.4063, r_ankle_pitch: -0.2372,
    r_ankle_roll: 0.0121}
- beat: 8.125
  pose: {head_pan: -0.0276, head_tilt: -0.0745, l_shoulder_pitch: 0.5142, l_shoulder_roll: 0.0746, l_elbow: 1.2495, r_shoulder_pitch: 0.992, r_shoulder_roll: -0.5544, r_elbow: 1.9809, l_hip_yaw: 0.1267,
    l_hip_roll: -0.1856, l_hip_pitch: 0.5216, l_knee: 0.8082, l_ankle_pitch: 0.5886, l_ankle_roll: 0.1057, r_hip_yaw: 0.1548, r_hip_roll: -0.0954, r_hip_pitch: 0.9407, r_knee: 0.4139, r_ankle_pitch: -0.2287,
    r_ankle_roll: 0.0113}
- beat: 8.25
  pose: {head_pan: -0.0304, head_tilt: -0.0704, l_shoulder_pitch: 0.5202, l_shoulder_roll: 0.0716, l_elbow: 1.2268, r_shoulder_pitch: 0.9833, r_shoulder_roll: -0.5599, r_elbow: 1.9781, l_hip_yaw: 0.1037,
    l_hip_roll: -0.1818, l_hip_pitch: 0.5024, l_knee: 0.7872, l_ankle_pitch: 0.5772, l_ankle_roll: 0.1041, r_hip_yaw: 0.1312, r_hip_roll: -0.0904, r_hip_pitch: 0.9293, r_knee: 0.4266, r_ankle_pitch: -0.214,
    r_ankle_roll: 0.0087}
- beat: 8.375
  pose: {head_pan: -0.035, head_tilt: -0.0666, l_shoulder_pitch: 0.5258, l_shoulder_roll: 0.0698, l_elbow: 1.2018, r_shoulder_pitch: 0.9702, r_shoulder_roll: -0.5639, r_elbow: 1.9726, l_hip_yaw: 0.0676,
    l_hip_roll: -0.1664, l_hip_pitch: 0.4817, l_knee: 0.7675, l_ankle_pitch: 0.5648, l_ankle_roll: 0.0984, r_hip_yaw: 0.0943, r_hip_roll: -0.0731, r_hip_pitch: 0.9113, r_knee: 0.4418, r_ankle_pitch: -0.1936,
    r_ankle_roll: 0.0014}
- beat: 8.5
  pose: {head_pan: -0.0425, head_tilt: -0.0656, l_shoulder_pitch: 0.5303, l_shoulder_roll: 0.0775, l_elbow: 1.1942, r_shoulder_pitch: 0.9548, r_shoulder_roll: -0.5625, r_elbow: 1.9662, l_hip_yaw: 0.03,
    l_hip_roll: -0.1341, l_hip_pitch: 0.4846, l_knee: 0.773, l_ankle_pitch: 0.5611, l_ankle_roll: 0.0867, r_hip_yaw: 0.0566, r_hip_roll: -0.0389, r_hip_pitch: 0.8967, r_knee: 0.4438, r_ankle_pitch: -0.1824,
    r_ankle_roll: -0.0121}
- beat: 8.625
  pose: {head_pan: -0.0528, head_tilt: -0.0628, l_shoulder_pitch: 0.5344, l_shoulder_roll: 0.0922, l_elbow: 1.2066, r_shoulder_pitch: 0.9417, r_shoulder_roll: -0.5631, r_elbow: 1.9648, l_hip_yaw: 0.0035,
    l_hip_roll: -0.1007, l_hip_pitch: 0.517, l_knee: 0.8001, l_ankle_pitch: 0.5641, l_ankle_roll: 0.0748, r_hip_yaw: 0.0312, r_hip_roll: -0.0046, r_hip_pitch: 0.8974, r_knee: 0.4301, r_ankle_pitch: -0.1876,
    r_ankle_roll: -0.0253}
- beat: 8.75
  pose: {head_pan: -0.062, head_tilt: -0.0569, l_shoulder_pitch: 0.5277, l_shoulder_roll: 0.1019, l_elbow: 1.2295, r_shoulder_pitch: 0.9434, r_shoulder_roll: -0.5605, r_elbow: 1.9639, l_hip_yaw: -0.0086,
    l_hip_roll: -0.0866, l_hip_pitch: 0.5464, l_knee: 0.8183, l_ankle_pitch: 0.5649, l_ankle_roll: 0.0697, r_hip_yaw: 0.0204, r_hip_roll: 0.0096, r_hip_pitch: 0.9068, r_knee: 0.4182, r_ankle_pitch: -0.1967,
    r_ankle_roll: -0.0308}
- beat: 8.875
  pose: {head_pan: -0.0701, head_tilt: -0.0539, l_shoulder_pitch: 0.5188, l_shoulder_roll: 0.1064, l_elbow: 1.2471, r_shoulder_pitch: 0.9498, r_shoulder_roll: -0.5537, r_elbow: 1.9623, l_hip_yaw: -0.0108,
    l_hip_roll: -0.0837, l_hip_pitch: 0.5625, l_knee: 0.827, l_ankle_pitch: 0.5653, l_ankle_roll: 0.0686, r_hip_yaw: 0.019, r_hip_roll: 0.0125, r_hip_pitch: 0.9146, r_knee: 0.4117, r_ankle_pitch: -0.2031,
    r_ankle_roll: -0.032}
- beat: 9
  pose: {head_pan: -0.0759, head_tilt: -0.0534, l_shoulder_pitch: 0.5135, l_shoulder_roll: 0.1083, l_elbow: 1.2568, r_shoulder_pitch: 0.9531, r_shoulder_roll: -0.5484, r_elbow: 1.9613, l_hip_yaw: -0.0107,
    l_hip_roll: -0.0827, l_hip_pitch: 0.5711, l_knee: 0.8318, l_ankle_pitch: 0.5658, l_ankle_roll: 0.0683, r_hip_yaw: 0.0195, r_hip_roll: 0.0134, r_hip_pitch: 0.919, r_knee: 0.4081, r_ankle_pitch: -0.2068,
    r_ankle_roll: -0.0325}
- beat: 9.125
  pose: {head_pan: -0.082, head_tilt: -0.0542, l_shoulder_pitch: 0.5087, l_shoulder_roll: 0.1094, l_elbow: 1.2659, r_shoulder_pitch: 0.9547, r_shoulder_roll: -0.5427, r_elbow: 1.9607, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0816, l_hip_pitch: 0.5789, l_knee: 0.8367, l_ankle_pitch: 0.5667, l_ankle_roll: 0.0679, r_hip_yaw: 0.0207, r_hip_roll: 0.0144, r_hip_pitch: 0.923, r_knee: 0.4048, r_ankle_pitch: -0.2104,
    r_ankle_roll: -0.0329}
- beat: 9.25
  pose: {head_pan: -0.0923, head_tilt: -0.0578, l_shoulder_pitch: 0.5014, l_shoulder_roll: 0.11, l_elbow: 1.2811, r_shoulder_pitch: 0.955, r_shoulder_roll: -0.5332, r_elbow: 1.9604, l_hip_yaw: -0.0074,
    l_hip_roll: -0.0792, l_hip_pitch: 0.5909, l_knee: 0.8456, l_ankle_pitch: 0.569, l_ankle_roll: 0.0671, r_hip_yaw: 0.0238, r_hip_roll: 0.0168, r_hip_pitch: 0.9288, r_knee: 0.3995, r_ankle_pitch: -0.2159,
    r_ankle_roll: -0.0338}
- beat: 9.375
  pose: {head_pan: -0.105, head_tilt: -0.0665, l_shoulder_pitch: 0.4912, l_shoulder_roll: 0.1088, l_elbow: 1.3095, r_shoulder_pitch: 0.9557, r_shoulder_roll: -0.521, r_elbow: 1.9625, l_hip_yaw: -0.0002,
    l_hip_roll: -0.0731, l_hip_pitch: 0.6079, l_knee: 0.8622, l_ankle_pitch: 0.5755, l_ankle_roll: 0.0651, r_hip_yaw: 0.0317, r_hip_roll: 0.0229, r_hip_pitch: 0.936, r_knee: 0.3916, r_ankle_pitch: -0.224,
    r_ankle_roll: -0.036}
- beat: 9.5
  pose: {head_pan: -0.1102, head_tilt: -0.0772, l_shoulder_pitch: 0.4853, l_shoulder_roll: 0.1071, l_elbow: 1.3464, r_shoulder_pitch: 0.9691, r_shoulder_roll: -0.511, r_elbow: 1.964, l_hip_yaw: 0.0135,
    l_hip_roll: -0.0616, l_hip_pitch: 0.629, l_knee: 0.8887, l_ankle_pitch: 0.5878, l_ankle_roll: 0.0614, r_hip_yaw: 0.0462, r_hip_roll: 0.0345, r_hip_pitch: 0.9432, r_knee: 0.3815, r_ankle_pitch: -0.2342,
    r_ankle_roll: -0.04}
- beat: 9.625
  pose: {head_pan: -0.1054, head_tilt: -0.0834, l_shoulder_pitch: 0.4926, l_shoulder_roll: 0.106, l_elbow: 1.3654, r_shoulder_pitch: 0.9874, r_shoulder_roll: -0.5044, r_elbow: 1.9601, l_hip_yaw: 0.0296,
    l_hip_roll: -0.0478, l_hip_pitch: 0.6448, l_knee: 0.9159, l_ankle_pitch: 0.6021, l_ankle_roll: 0.0569, r_hip_yaw: 0.0626, r_hip_roll: 0.0483, r_hip_pitch: 0.9466, r_knee: 0.3734, r_ankle_pitch: -0.2421,
    r_ankle_roll: -0.0448}
- beat: 9.75
  pose: {head_pan: -0.1017, head_tilt: -0.0854, l_shoulder_pitch: 0.5036, l_shoulder_roll: 0.1103, l_elbow: 1.367, r_shoulder_pitch: 0.9932, r_shoulder_roll: -0.4999, r_elbow: 1.9582, l_hip_yaw: 0.0412,
    l_hip_roll: -0.035, l_hip_pitch: 0.6503, l_knee: 0.934, l_ankle_pitch: 0.6133, l_ankle_roll: 0.0524, r_hip_yaw: 0.0741, r_hip_roll: 0.0612, r_hip_pitch: 0.9448, r_knee: 0.3698, r_ankle_pitch: -0.2448,
    r_ankle_roll: -0.0493}
- beat: 9.875
  pose: {head_pan: -0.101, head_tilt: -0.0863, l_shoulder_pitch: 0.514, l_shoulder_roll: 0.1179, l_elbow: 1.3646, r_shoulder_pitch: 0.9922, r_shoulder_roll: -0.4973, r_elbow: 1.958, l_hip_yaw: 0.0464, l_hip_roll: -0.0263,
    l_hip_pitch: 0.6527, l_knee: 0.9439, l_ankle_pitch: 0.6194, l_ankle_roll: 0.0491, r_hip_yaw: 0.0792, r_hip_roll: 0.0699, r_hip_pitch: 0.9428, r_knee: 0.3683, r_ankle_pitch: -0.2456, r_ankle_roll: -0.0525}
- beat: 10
  pose: {head_pan: -0.1014, head_tilt: -0.0869, l_shoulder_pitch: 0.5233, l_shoulder_roll: 0.1251, l_elbow: 1.3621, r_shoulder_pitch: 0.9901, r_shoulder_roll: -0.4957, r_elbow: 1.9572, l_hip_yaw: 0.0484,
    l_hip_roll: -0.0213, l_hip_pitch: 0.6552, l_knee: 0.9496, l_ankle_pitch: 0.6223, l_ankle_roll: 0.0472, r_hip_yaw: 0.0811, r_hip_roll: 0.0748, r_hip_pitch: 0.9423, r_knee: 0.3672, r_ankle_pitch: -0.2463,
    r_ankle_roll: -0.0543}
- beat: 10.125
  pose: {head_pan: -0.1022, head_tilt: -0.0876, l_shoulder_pitch: 0.5345, l_shoulder_roll: 0.1334, l_elbow: 1.3594, r_shoulder_pitch: 0.9876, r_shoulder_roll: -0.4938, r_elbow: 1.9555, l_hip_yaw: 0.05,
    l_hip_roll: -0.0166, l_hip_pitch: 0.6588, l_knee: 0.9555, l_ankle_pitch: 0.625, l_ankle_roll: 0.0454, r_hip_yaw: 0.0828, r_hip_roll: 0.0796, r_hip_pitch: 0.9425, r_knee: 0.3658, r_ankle_pitch: -0.2474,
    r_ankle_roll: -0.0562}
- beat: 10.25
  pose: {head_pan: -0.1043, head_tilt: -0.0894, l_shoulder_pitch: 0.5576, l_shoulder_roll: 0.1496, l_elbow: 1.3537, r_shoulder_pitch: 0.9826, r_shoulder_roll: -0.4892, r_elbow: 1.9499, l_hip_yaw: 0.0526,
    l_hip_roll: -0.009, l_hip_pitch: 0.6693, l_knee: 0.9673, l_ankle_pitch: 0.6292, l_ankle_roll: 0.0424, r_hip_yaw: 0.0857, r_hip_roll: 0.087, r_hip_pitch: 0.9458, r_knee: 0.3622, r_ankle_pitch: -0.2512,
    r_ankle_roll: -0.0591}
- beat: 10.375
  pose: {head_pan: -0.1081, head_tilt: -0.0944, l_shoulder_pitch: 0.5956, l_shoulder_roll: 0.1718, l_elbow: 1.3375, r_shoulder_pitch: 0.9728, r_shoulder_roll: -0.48, r_elbow: 1.9373, l_hip_yaw: 0.0589,
    l_hip_roll: 0.0025, l_hip_pitch: 0.6938, l_knee: 0.991, l_ankle_pitch: 0.6368, l_ankle_roll: 0.038, r_hip_yaw: 0.0928, r_hip_roll: 0.0983, r_hip_pitch: 0.956, r_knee: 0.3541, r_ankle_pitch: -0.2607,
    r_ankle_roll: -0.0636}
- beat: 10.5
  pose: {head_pan: -0.1107, head_tilt: -0.1021, l_shoulder_pitch: 0.6299, l_shoulder_roll: 0.18, l_elbow: 1.2918, r_shoulder_pitch: 0.9549, r_shoulder_roll: -0.4824, r_elbow: 1.9294, l_hip_yaw: 0.065, l_hip_roll: 0.013,
    l_hip_pitch: 0.7151, l_knee: 1.0122, l_ankle_pitch: 0.6439, l_ankle_roll: 0.0342, r_hip_yaw: 0.0996, r_hip_roll: 0.1085, r_hip_pitch: 0.9649, r_knee: 0.347, r_ankle_pitch: -0.2689, r_ankle_roll: -0.0674}
- beat: 10.625
  pose: {head_pan: -0.1125, head_tilt: -0.1038, l_shoulder_pitch: 0.6428, l_shoulder_roll: 0.1687, l_elbow: 1.2376, r_shoulder_pitch: 0.9353, r_shoulder_roll: -0.5023, r_elbow: 1.9326, l_hip_yaw: 0.0612,
    l_hip_roll: 0.0129, l_hip_pitch: 0.7147, l_knee: 1.01, l_ankle_pitch: 0.6421, l_ankle_roll: 0.0346, r_hip_yaw: 0.0959, r_hip_roll: 0.1084, r_hip_pitch: 0.9644, r_knee: 0.3475, r_ankle_pitch: -0.268,
    r_ankle_roll: -0.067}
- beat: 10.75
  pose: {head_pan: -0.1135, head_tilt: -0.1009, l_shoulder_pitch: 0.6421, l_shoulder_roll: 0.1502, l_elbow: 1.2041, r_shoulder_pitch: 0.9255, r_shoulder_roll: -0.5183, r_elbow: 1.937, l_hip_yaw: 0.0489,
    l_hip_roll: 0.008, l_hip_pitch: 0.7081, l_knee: 0.9967, l_ankle_pitch: 0.6341, l_ankle_roll: 0.0367, r_hip_yaw: 0.0835, r_hip_roll: 0.1037, r_hip_pitch: 0.9617, r_knee: 0.3507, r_ankle_pitch: -0.2637,
    r_ankle_roll: -0.0651}
- beat: 10.875
  pose: {head_pan: -0.1139, head_tilt: -0.099, l_shoulder_pitch: 0.6402, l_shoulder_roll: 0.1365, l_elbow: 1.1879, r_shoulder_pitch: 0.9245, r_shoulder_roll: -0.5258, r_elbow: 1.9388, l_hip_yaw: 0.037,
    l_hip_roll: 0.0049, l_hip_pitch: 0.7028, l_knee: 0.9855, l_ankle_pitch: 0.6268, l_ankle_roll: 0.0379, r_hip_yaw: 0.0715, r_hip_roll: 0.1008, r_hip_pitch: 0.9592, r_knee: 0.3535, r_ankle_pitch: -0.2597,
    r_ankle_roll: -0.0639}
- beat: 11
  pose: {head_pan: -0.1143, head_tilt: -0.098, l_shoulder_pitch: 0.6389, l_shoulder_roll: 0.1284, l_elbow: 1.1805, r_shoulder_pitch: 0.9261, r_shoulder_roll: -0.529, r_elbow: 1.9394, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0039, l_hip_pitch: 0.6994, l_knee: 0.9785, l_ankle_pitch: 0.6222, l_ankle_roll: 0.0383, r_hip_yaw: 0.0631, r_hip_roll: 0.0998, r_hip_pitch: 0.9573, r_knee: 0.3554, r_ankle_pitch: -0.2569,
    r_ankle_roll: -0.0636}
- beat: 11.125
  pose: {head_pan: -0.1147, head_tilt: -0.097, l_shoulder_pitch: 0.6376, l_shoulder_roll: 0.1204, l_elbow: 1.1743, r_shoulder_pitch: 0.9287, r_shoulder_roll: -0.5314, r_elbow: 1.9398, l_hip_yaw: 0.0197,
    l_hip_roll: 0.0034, l_hip_pitch: 0.6961, l_knee: 0.9714, l_ankle_pitch: 0.6174, l_ankle_roll: 0.0385, r_hip_yaw: 0.054, r_hip_roll: 0.0994, r_hip_pitch: 0.9551, r_knee: 0.3574, r_ankle_pitch: -0.2539,
    r_ankle_roll: -0.0634}
- beat: 11.25
  pose: {head_pan: -0.1158, head_tilt: -0.0952, l_shoulder_pitch: 0.6362, l_shoulder_roll: 0.108, l_elbow: 1.1673, r_shoulder_pitch: 0.9348, r_shoulder_roll: -0.5336, r_elbow: 1.9404, l_hip_yaw: 0.0027,
    l_hip_roll: 0.0054, l_hip_pitch: 0.6906, l_knee: 0.9602, l_ankle_pitch: 0.6093, l_ankle_roll: 0.0377, r_hip_yaw: 0.0367, r_hip_roll: 0.1014, r_hip_pitch: 0.9505, r_knee: 0.3609, r_ankle_pitch: -0.248,
    r_ankle_roll: -0.0641}
- beat: 11.375
  pose: {head_pan: -0.1172, head_tilt: -0.0917, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.0912, l_elbow: 1.1595, r_shoulder_pitch: 0.9434, r_shoulder_roll: -0.5352, r_elbow: 1.9409, l_hip_yaw: -0.0276,
    l_hip_roll: 0.0141, l_hip_pitch: 0.6816, l_knee: 0.944, l_ankle_pitch: 0.5971, l_ankle_roll: 0.0341, r_hip_yaw: 0.0059, r_hip_roll: 0.1097, r_hip_pitch: 0.9409, r_knee: 0.3671, r_ankle_pitch: -0.2371,
    r_ankle_roll: -0.0671}
- beat: 11.5
  pose: {head_pan: -0.116, head_tilt: -0.0853, l_shoulder_pitch: 0.635, l_shoulder_roll: 0.0784, l_elbow: 1.1495, r_shoulder_pitch: 0.9501, r_shoulder_roll: -0.5333, r_elbow: 1.9381, l_hip_yaw: -0.0667,
    l_hip_roll: 0.0314, l_hip_pitch: 0.6681, l_knee: 0.9265, l_ankle_pitch: 0.584, l_ankle_roll: 0.0269, r_hip_yaw: -0.0346, r_hip_roll: 0.126, r_hip_pitch: 0.9247, r_knee: 0.3757, r_ankle_pitch: -0.2209,
    r_ankle_roll: -0.073}
- beat: 11.625
  pose: {head_pan: -0.1119, head_tilt: -0.0759, l_shoulder_pitch: 0.6351, l_shoulder_roll: 0.0837, l_elbow: 1.1421, r_shoulder_pitch: 0.9532, r_shoulder_roll: -0.524, r_elbow: 1.9338, l_hip_yaw: -0.0963,
    l_hip_roll: 0.0548, l_hip_pitch: 0.6571, l_knee: 0.9198, l_ankle_pitch: 0.5787, l_ankle_roll: 0.0171, r_hip_yaw: -0.0655, r_hip_roll: 0.1481, r_hip_pitch: 0.9078, r_knee: 0.3821, r_ankle_pitch: -0.2066,
    r_ankle_roll: -0.081}
- beat: 11.75
  pose: {head_pan: -0.105, head_tilt: -0.065, l_shoulder_pitch: 0.6444, l_shoulder_roll: 0.1, l_elbow: 1.1398, r_shoulder_pitch: 0.9547, r_shoulder_roll: -0.5132, r_elbow: 1.9329, l_hip_yaw: -0.1088, l_hip_roll: 0.08,
    l_hip_pitch: 0.66, l_knee: 0.9298, l_ankle_pitch: 0.5821, l_ankle_roll: 0.007, r_hip_yaw: -0.0786, r_hip_roll: 0.1721, r_hip_pitch: 0.8992, r_knee: 0.3816, r_ankle_pitch: -0.2015, r_ankle_roll: -0.0899}
- beat: 11.875
  pose: {head_pan: -0.0965, head_tilt: -0.0581, l_shoulder_pitch: 0.6555, l_shoulder_roll: 0.1105, l_elbow: 1.1378, r_shoulder_pitch: 0.9558, r_shoulder_roll: -0.5078, r_elbow: 1.9335, l_hip_yaw: -0.1123,
    l_hip_roll: 0.0971, l_hip_pitch: 0.6676, l_knee: 0.9416, l_ankle_pitch: 0.5865, l_ankle_roll: 0.0002, r_hip_yaw: -0.0823, r_hip_roll: 0.1884, r_hip_pitch: 0.8971, r_knee: 0.379, r_ankle_pitch: -0.2013,
    r_ankle_roll: -0.0959}
- beat: 12
  pose: {head_pan: -0.0899, head_tilt: -0.0547, l_shoulder_pitch: 0.6627, l_shoulder_roll: 0.1154, l_elbow: 1.1365, r_shoulder_pitch: 0.9568, r_shoulder_roll: -0.5058, r_elbow: 1.9344, l_hip_yaw: -0.1132,
    l_hip_roll: 0.1065, l_hip_pitch: 0.673, l_knee: 0.9491, l_ankle_pitch: 0.5893, l_ankle_roll: -0.0035, r_hip_yaw: -0.0832, r_hip_roll: 0.1974, r_hip_pitch: 0.8967, r_knee: 0.377, r_ankle_pitch: -0.2019,
    r_ankle_roll: -0.0992}
- beat: 12.125
  pose: {head_pan: -0.082, head_tilt: -0.0524, l_shoulder_pitch: 0.6694, l_shoulder_roll: 0.1185, l_elbow: 1.136, r_shoulder_pitch: 0.9584, r_shoulder_roll: -0.5052, r_elbow: 1.9362, l_hip_yaw: -0.1132,
    l_hip_roll: 0.1144, l_hip_pitch: 0.6786, l_knee: 0.9562, l_ankle_pitch: 0.5919, l_ankle_roll: -0.0066, r_hip_yaw: -0.0831, r_hip_roll: 0.2049, r_hip_pitch: 0.8972, r_knee: 0.375, r_ankle_pitch: -0.2031,
    r_ankle_roll: -0.1019}
- beat: 12.25
  pose: {head_pan: -0.0678, head_tilt: -0.0503, l_shoulder_pitch: 0.6776, l_shoulder_roll: 0.1198, l_elbow: 1.139, r_shoulder_pitch: 0.9623, r_shoulder_roll: -0.506, r_elbow: 1.9413, l_hip_yaw: -0.1108,
    l_hip_roll: 0.1234, l_hip_pitch: 0.6887, l_knee: 0.9669, l_ankle_pitch: 0.5958, l_ankle_roll: -0.01, r_hip_yaw: -0.0805, r_hip_roll: 0.2136, r_hip_pitch: 0.9002, r_knee: 0.3713, r_ankle_pitch: -0.2062,
    r_ankle_roll: -0.105}
- beat: 12.375
  pose: {head_pan: -0.0488, head_tilt: -0.0499, l_shoulder_pitch: 0.6781, l_shoulder_roll: 0.112, l_elbow: 1.1572, r_shoulder_pitch: 0.9677, r_shoulder_roll: -0.5088, r_elbow: 1.9528, l_hip_yaw: -0.0989,
    l_hip_roll: 0.1248, l_hip_pitch: 0.7069, l_knee: 0.9811, l_ankle_pitch: 0.6007, l_ankle_roll: -0.0101, r_hip_yaw: -0.0676, r_hip_roll: 0.2153, r_hip_pitch: 0.912, r_knee: 0.3645, r_ankle_pitch: -0.2156,
    r_ankle_roll: -0.1057}
- beat: 12.5
  pose: {head_pan: -0.0346, head_tilt: -0.049, l_shoulder_pitch: 0.6628, l_shoulder_roll: 0.0932, l_elbow: 1.1879, r_shoulder_pitch: 0.9661, r_shoulder_roll: -0.509, r_elbow: 1.9632, l_hip_yaw: -0.0712,
    l_hip_roll: 0.1104, l_hip_pitch: 0.7287, l_knee: 0.9966, l_ankle_pitch: 0.6078, l_ankle_roll: -0.0035, r_hip_yaw: -0.0381, r_hip_roll: 0.2022, r_hip_pitch: 0.9325, r_knee: 0.3555, r_ankle_pitch: -0.2318,
    r_ankle_roll: -0.1009}
- beat: 12.625
  pose: {head_pan: -0.0286, head_tilt: -0.0453, l_shoulder_pitch: 0.6439, l_shoulder_roll: 0.0785, l_elbow: 1.2133, r_shoulder_pitch: 0.963, r_shoulder_roll: -0.5066, r_elbow: 1.9656, l_hip_yaw: -0.0316,
    l_hip_roll: 0.0879, l_hip_pitch: 0.7446, l_knee: 1.013, l_ankle_pitch: 0.6196, l_ankle_roll: 0.0063, r_hip_yaw: 0.0032, r_hip_roll: 0.1812, r_hip_pitch: 0.9523, r_knee: 0.3474, r_ankle_pitch: -0.249,
    r_ankle_roll: -0.0932}
- beat: 12.75
  pose: {head_pan: -0.0273, head_tilt: -0.0417, l_shoulder_pitch: 0.6321, l_shoulder_roll: 0.0764, l_elbow: 1.2276, r_shoulder_pitch: 0.9637, r_shoulder_roll: -0.5018, r_elbow: 1.9631, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0714, l_hip_pitch: 0.7538, l_knee: 1.029, l_ankle_pitch: 0.6327, l_ankle_roll: 0.0133, r_hip_yaw: 0.0404, r_hip_roll: 0.1656, r_hip_pitch: 0.9653, r_knee: 0.3416, r_ankle_pitch: -0.262,
    r_ankle_roll: -0.0873}
- beat: 12.875
  pose: {head_pan: -0.0274, head_tilt: -0.0394, l_shoulder_pitch: 0.6249, l_shoulder_roll: 0.0796, l_elbow: 1.2324, r_shoulder_pitch: 0.9643, r_shoulder_roll: -0.4968, r_elbow: 1.9605, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0623, l_hip_pitch: 0.7565, l_knee: 1.0393, l_ankle_pitch: 0.6423, l_ankle_roll: 0.017, r_hip_yaw: 0.0651, r_hip_roll: 0.1566, r_hip_pitch: 0.9712, r_knee: 0.3386, r_ankle_pitch: -0.2691,
    r_ankle_roll: -0.0838}
- beat: 13
  pose: {head_pan: -0.0277, head_tilt: -0.038, l_shoulder_pitch: 0.6201, l_shoulder_roll: 0.0828, l_elbow: 1.234, r_shoulder_pitch: 0.9645, r_shoulder_roll: -0.4934, r_elbow: 1.9592, l_hip_yaw: 0.0439,
    l_hip_roll: 0.0572, l_hip_pitch: 0.7568, l_knee: 1.045, l_ankle_pitch: 0.6483, l_ankle_roll: 0.0191, r_hip_yaw: 0.0798, r_hip_roll: 0.1516, r_hip_pitch: 0.9739, r_knee: 0.3372, r_ankle_pitch: -0.2727,
    r_ankle_roll: -0.0819}
- beat: 13.125
  pose: {head_pan: -0.0283, head_tilt: -0.0365, l_shoulder_pitch: 0.6146, l_shoulder_roll: 0.0872, l_elbow: 1.2346, r_shoulder_pitch: 0.9641, r_shoulder_roll: -0.4899, r_elbow: 1.9589, l_hip_yaw: 0.0587,
    l_hip_roll: 0.0528, l_hip_pitch: 0.7557, l_knee: 1.0504, l_ankle_pitch: 0.6546, l_ankle_roll: 0.0208, r_hip_yaw: 0.0946, r_hip_roll: 0.1471, r_hip_pitch: 0.9755, r_knee: 0.3362, r_ankle_pitch: -0.2758,
    r_ankle_roll: -0.08}
- beat: 13.25
  pose: {head_pan: -0.0302, head_tilt: -0.0339, l_shoulder_pitch: 0.6053, l_shoulder_roll: 0.0962, l_elbow: 1.2339, r_shoulder_pitch: 0.9624, r_shoulder_roll: -0.4846, r_elbow: 1.9597, l_hip_yaw: 0.0833,
    l_hip_roll: 0.0467, l_hip_pitch: 0.7524, l_knee: 1.0592, l_ankle_pitch: 0.6653, l_ankle_roll: 0.0231, r_hip_yaw: 0.1189, r_hip_roll: 0.1408, r_hip_pitch: 0.9769, r_knee: 0.3349, r_ankle_pitch: -0.2801,
    r_ankle_roll: -0.0774}
- beat: 13.375
  pose: {head_pan: -0.0359, head_tilt: -0.0296, l_shoulder_pitch: 0.5967, l_shoulder_roll: 0.1134, l_elbow: 1.2264, r_shoulder_pitch: 0.9552, r_shoulder_roll: -0.4788, r_elbow: 1.963, l_hip_yaw: 0.1174,
    l_hip_roll: 0.043, l_hip_pitch: 0.7458, l_knee: 1.0724, l_ankle_pitch: 0.6815, l_ankle_roll: 0.0243, r_hip_yaw: 0.1523, r_hip_roll: 0.1363, r_hip_pitch: 0.9764, r_knee: 0.3337, r_ankle_pitch: -0.2847,
    r_ankle_roll: -0.0752}
- beat: 13.5
  pose: {head_pan: -0.0455, head_tilt: -0.0236, l_shoulder_pitch: 0.6038, l_shoulder_roll: 0.1339, l_elbow: 1.2085, r_shoulder_pitch: 0.9394, r_shoulder_roll: -0.4738, r_elbow: 1.9636, l_hip_yaw: 0.1454,
    l_hip_roll: 0.0481, l_hip_pitch: 0.7411, l_knee: 1.0876, l_ankle_pitch: 0.6971, l_ankle_roll: 0.022, r_hip_yaw: 0.1794, r_hip_roll: 0.1403, r_hip_pitch: 0.9739, r_knee: 0.3325, r_ankle_pitch: -0.2876,
    r_ankle_roll: -0.0762}
- beat: 13.625
  pose: {head_pan: -0.0551, head_tilt: -0.0158, l_shoulder_pitch: 0.6224, l_shoulder_roll: 0.1439, l_elbow: 1.196, r_shoulder_pitch: 0.9267, r_shoulder_roll: -0.4661, r_elbow: 1.9629, l_hip_yaw: 0.1552,
    l_hip_roll: 0.0614, l_hip_pitch: 0.7453, l_knee: 1.1019, l_ankle_pitch: 0.7061, l_ankle_roll: 0.0168, r_hip_yaw: 0.1889, r_hip_roll: 0.1529, r_hip_pitch: 0.9728, r_knee: 0.3306, r_ankle_pitch: -0.2891,
    r_ankle_roll: -0.0806}
- beat: 13.75
  pose: {head_pan: -0.0624, head_tilt: -0.0119, l_shoulder_pitch: 0.6301, l_shoulder_roll: 0.1382, l_elbow: 1.1954, r_shoulder_pitch: 0.9237, r_shoulder_roll: -0.4578, r_elbow: 1.9625, l_hip_yaw: 0.1528,
    l_hip_roll: 0.0736, l_hip_pitch: 0.7476, l_knee: 1.1083, l_ankle_pitch: 0.7089, l_ankle_roll: 0.0122, r_hip_yaw: 0.1864, r_hip_roll: 0.1649, r_hip_pitch: 0.97, r_knee: 0.3302, r_ankle_pitch: -0.2876,
    r_ankle_roll: -0.085}
- beat: 13.875
  pose: {head_pan: -0.0662, head_tilt: -0.0122, l_shoulder_pitch: 0.6281, l_shoulder_roll: 0.129, l_elbow: 1.1993, r_shoulder_pitch: 0.9255, r_shoulder_roll: -0.4539, r_elbow: 1.9616, l_hip_yaw: 0.1483,
    l_hip_roll: 0.079, l_hip_pitch: 0.7442, l_knee: 1.107, l_ankle_pitch: 0.7085, l_ankle_roll: 0.0103, r_hip_yaw: 0.1817, r_hip_roll: 0.1703, r_hip_pitch: 0.9658, r_knee: 0.3313, r_ankle_pitch: -0.2847,
    r_ankle_roll: -0.0869}
- beat: 14
  pose: {head_pan: -0.0681, head_tilt: -0.0138, l_shoulder_pitch: 0.6247, l_shoulder_roll: 0.1216, l_elbow: 1.2027, r_shoulder_pitch: 0.9292, r_shoulder_roll: -0.4531, r_elbow: 1.9607, l_hip_yaw: 0.1451,
    l_hip_roll: 0.0802, l_hip_pitch: 0.7399, l_knee: 1.1038, l_ankle_pitch: 0.7073, l_ankle_roll: 0.0099, r_hip_yaw: 0.1783, r_hip_roll: 0.1716, r_hip_pitch: 0.9625, r_knee: 0.3326, r_ankle_pitch: -0.2823,
    r_ankle_roll: -0.0872}
- beat: 14.125
  pose: {head_pan: -0.07, head_tilt: -0.0161, l_shoulder_pitch: 0.6212, l_shoulder_roll: 0.1137, l_elbow: 1.2059, r_shoulder_pitch: 0.9341, r_shoulder_roll: -0.4532, r_elbow: 1.9597, l_hip_yaw: 0.1418,
    l_hip_roll: 0.0804, l_hip_pitch: 0.7348, l_knee: 1.0998, l_ankle_pitch: 0.7059, l_ankle_roll: 0.01, r_hip_yaw: 0.1748, r_hip_roll: 0.1721, r_hip_pitch: 0.9591, r_knee: 0.3342, r_ankle_pitch: -0.2798,
    r_ankle_roll: -0.0873}
- beat: 14.25
  pose: {head_pan: -0.0732, head_tilt: -0.0213, l_shoulder_pitch: 0.6168, l_shoulder_roll: 0.0999, l_elbow: 1.2098, r_shoulder_pitch: 0.9442, r_shoulder_roll: -0.4557, r_elbow: 1.9581, l_hip_yaw: 0.1361,
    l_hip_roll: 0.079, l_hip_pitch: 0.725, l_knee: 1.0914, l_ankle_pitch: 0.7028, l_ankle_roll: 0.0108, r_hip_yaw: 0.1687, r_hip_roll: 0.171, r_hip_pitch: 0.9531, r_knee: 0.3372, r_ankle_pitch: -0.2753,
    r_ankle_roll: -0.0867}
- beat: 14.375
  pose: {head_pan: -0.0793, head_tilt: -0.0309, l_shoulder_pitch: 0.6209, l_shoulder_roll: 0.0829, l_elbow: 1.2118, r_shoulder_pitch: 0.9606, r_shoulder_roll: -0.463, r_elbow: 1.9569, l_hip_yaw: 0.1276,
    l_hip_roll: 0.074, l_hip_pitch: 0.712, l_knee: 1.0784, l_ankle_pitch: 0.6972, l_ankle_roll: 0.0131, r_hip_yaw: 0.1598, r_hip_roll: 0.1666, r_hip_pitch: 0.9459, r_knee: 0.3415, r_ankle_pitch: -0.2698,
    r_ankle_roll: -0.0849}
- beat: 14.5
  pose: {head_pan: -0.0866, head_tilt: -0.0405, l_shoulder_pitch: 0.6381, l_shoulder_roll: 0.0806, l_elbow: 1.2214, r_shoulder_pitch: 0.9841, r_shoulder_roll: -0.4638, r_elbow: 1.9552, l_hip_yaw: 0.1243,
    l_hip_roll: 0.0628, l_hip_pitch: 0.7075, l_knee: 1.0693, l_ankle_pitch: 0.6919, l_ankle_roll: 0.0174, r_hip_yaw: 0.1566, r_hip_roll: 0.1559, r_hip_pitch: 0.9464, r_knee: 0.3431, r_ankle_pitch: -0.2695,
    r_ankle_roll: -0.0811}
- beat: 14.625
  pose: {head_pan: -0.092, head_tilt: -0.0471, l_shoulder_pitch: 0.6493, l_shoulder_roll: 0.0992, l_elbow: 1.2402, r_shoulder_pitch: 1.0066, r_shoulder_roll: -0.448, r_elbow: 1.9536, l_hip_yaw: 0.1341,
    l_hip_roll: 0.0475, l_hip_pitch: 0.7153, l_knee: 1.0706, l_ankle_pitch: 0.6914, l_ankle_roll: 0.0227, r_hip_yaw: 0.1669, r_hip_roll: 0.1405, r_hip_pitch: 0.9567, r_knee: 0.3404, r_ankle_pitch: -0.2771,
    r_ankle_roll: -0.0759}
- beat: 14.75
  pose: {head_pan: -0.0967, head_tilt: -0.0524, l_shoulder_pitch: 0.6514, l_shoulder_roll: 0.1178, l_elbow: 1.253, r_shoulder_pitch: 1.0182, r_shoulder_roll: -0.4309, r_elbow: 1.9531, l_hip_yaw: 0.1472,
    l_hip_roll: 0.0355, l_hip_pitch: 0.728, l_knee: 1.0778, l_ankle_pitch: 0.6939, l_ankle_roll: 0.0268, r_hip_yaw: 0.1807, r_hip_roll: 0.1281, r_hip_pitch: 0.9693, r_knee: 0.3359, r_ankle_pitch: -0.2864,
    r_ankle_roll: -0.0717}
- beat: 14.875
  pose: {head_pan: -0.1001, head_tilt: -0.0567, l_shoulder_pitch: 0.6511, l_shoulder_roll: 0.1277, l_elbow: 1.26, r_shoulder_pitch: 1.0253, r_shoulder_roll: -0.4198, r_elbow: 1.9518, l_hip_yaw: 0.1561,
    l_hip_roll: 0.0284, l_hip_pitch: 0.7377, l_knee: 1.084, l_ankle_pitch: 0.6961, l_ankle_roll: 0.0292, r_hip_yaw: 0.19, r_hip_roll: 0.1206, r_hip_pitch: 0.978, r_knee: 0.3327, r_ankle_pitch: -0.2929,
    r_ankle_roll: -0.069}
- beat: 15
  pose: {head_pan: -0.1021, head_tilt: -0.0594, l_shoulder_pitch: 0.6502, l_shoulder_roll: 0.1326, l_elbow: 1.2646, r_shoulder_pitch: 1.0301, r_shoulder_roll: -0.4134, r_elbow: 1.9507, l_hip_yaw: 0.1612,
    l_hip_roll: 0.0245, l_hip_pitch: 0.7438, l_knee: 1.088, l_ankle_pitch: 0.6975, l_ankle_roll: 0.0305, r_hip_yaw: 0.1954, r_hip_roll: 0.1165, r_hip_pitch: 0.9832, r_knee: 0.3307, r_ankle_pitch: -0.2967,
    r_ankle_roll: -0.0676}
- beat: 15.125
  pose: {head_pan: -0.1043, head_tilt: -0.0622, l_shoulder_pitch: 0.649, l_shoulder_roll: 0.1369, l_elbow: 1.2697, r_shoulder_pitch: 1.0353, r_shoulder_roll: -0.407, r_elbow: 1.9497, l_hip_yaw: 0.1662,
    l_hip_roll: 0.0208, l_hip_pitch: 0.7499, l_knee: 1.0921, l_ankle_pitch: 0.699, l_ankle_roll: 0.0318, r_hip_yaw: 0.2006, r_hip_roll: 0.1126, r_hip_pitch: 0.9884, r_knee: 0.3287, r_ankle_pitch: -0.3006,
    r_ankle_roll: -0.0662}
- beat: 15.25
  pose: {head_pan: -0.1077, head_tilt: -0.0664, l_shoulder_pitch: 0.6463, l_shoulder_roll: 0.1419, l_elbow: 1.2802, r_shoulder_pitch: 1.0452, r_shoulder_roll: -0.3971, r_elbow: 1.9486, l_hip_yaw: 0.1738,
    l_hip_roll: 0.0151, l_hip_pitch: 0.7602, l_knee: 1.0989, l_ankle_pitch: 0.7012, l_ankle_roll: 0.0338, r_hip_yaw: 0.2086, r_hip_roll: 0.1064, r_hip_pitch: 0.9968, r_knee: 0.3254, r_ankle_pitch: -0.3067,
    r_ankle_roll: -0.0639}
- beat: 15.375
  pose: {head_pan: -0.1121, head_tilt: -0.0719, l_shoulder_pitch: 0.6425, l_shoulder_roll: 0.1448, l_elbow: 1.2966, r_shoulder_pitch: 1.0618, r_shoulder_roll: -0.3842, r_elbow: 1.9474, l_hip_yaw: 0.1822,
    l_hip_roll: 0.0061, l_hip_pitch: 0.7742, l_knee: 1.1068, l_ankle_pitch: 0.7032, l_ankle_roll: 0.037, r_hip_yaw: 0.2176, r_hip_roll: 0.097, r_hip_pitch: 1.0084, r_knee: 0.3211, r_ankle_pitch: -0.3149,
    r_ankle_roll: -0.0604}
- beat: 15.5
  pose: {head_pan: -0.1131, head_tilt: -0.0801, l_shoulder_pitch: 0.636, l_shoulder_roll: 0.1424, l_elbow: 1.2994, r_shoulder_pitch: 1.0802, r_shoulder_roll: -0.3748, r_elbow: 1.9397, l_hip_yaw: 0.1857,
    l_hip_roll: -0.0055, l_hip_pitch: 0.7735, l_knee: 1.1026, l_ankle_pitch: 0.7014, l_ankle_roll: 0.0414, r_hip_yaw: 0.2212, r_hip_roll: 0.0852, r_hip_pitch: 1.0118, r_knee: 0.3206, r_ankle_pitch: -0.3174,
    r_ankle_roll: -0.056}
- beat: 15.625
  pose: {head_pan: -0.1128, head_tilt: -0.0916, l_shoulder_pitch: 0.6201, l_shoulder_roll: 0.1403, l_elbow: 1.2837, r_shoulder_pitch: 1.0844, r_shoulder_roll: -0.3739, r_elbow: 1.9316, l_hip_yaw: 0.1853,
    l_hip_roll: -0.0128, l_hip_pitch: 0.754, l_knee: 1.0875, l_ankle_pitch: 0.6981, l_ankle_roll: 0.044, r_hip_yaw: 0.2201, r_hip_roll: 0.0781, r_hip_pitch: 1.0027, r_knee: 0.3255, r_ankle_pitch: -0.3114,
    r_ankle_roll: -0.0533}
- beat: 15.75
  pose: {head_pan: -0.1122, head_tilt: -0.0976, l_shoulder_pitch: 0.6076, l_shoulder_roll: 0.1426, l_elbow: 1.2676, r_shoulder_pitch: 1.0787, r_shoulder_roll: -0.3742, r_elbow: 1.928, l_hip_yaw: 0.1831,
    l_hip_roll: -0.0144, l_hip_pitch: 0.7437, l_knee: 1.0793, l_ankle_pitch: 0.696, l_ankle_roll: 0.0445, r_hip_yaw: 0.2175, r_hip_roll: 0.0767, r_hip_pitch: 0.9972, r_knee: 0.3284, r_ankle_pitch: -0.3074,
    r_ankle_roll: -0.0528}
- beat: 15.875
  pose: {head_pan: -0.1103, head_tilt: -0.0979, l_shoulder_pitch: 0.6017, l_shoulder_roll: 0.1454, l_elbow: 1.2587, r_shoulder_pitch: 1.0767, r_shoulder_roll: -0.3721, r_elbow: 1.926, l_hip_yaw: 0.1808,
    l_hip_roll: -0.0162, l_hip_pitch: 0.7414, l_knee: 1.0757, l_ankle_pitch: 0.6941, l_ankle_roll: 0.0451, r_hip_yaw: 0.2152, r_hip_roll: 0.075, r_hip_pitch: 0.9964, r_knee: 0.3292, r_ankle_pitch: -0.3063,
    r_ankle_roll: -0.0524}
- beat: 16
  pose: {head_pan: -0.109, head_tilt: -0.0973, l_shoulder_pitch: 0.5991, l_shoulder_roll: 0.147, l_elbow: 1.2545, r_shoulder_pitch: 1.0766, r_shoulder_roll: -0.3704, r_elbow: 1.925, l_hip_yaw: 0.1794, l_hip_roll: -0.0177,
    l_hip_pitch: 0.7411, l_knee: 1.0739, l_ankle_pitch: 0.6929, l_ankle_roll: 0.0456, r_hip_yaw: 0.2138, r_hip_roll: 0.0736, r_hip_pitch: 0.9967, r_knee: 0.3294, r_ankle_pitch: -0.3062, r_ankle_roll: -0.052}
