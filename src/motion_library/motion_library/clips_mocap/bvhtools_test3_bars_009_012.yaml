# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_009_012
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 9-12
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0156, head_tilt: -0.132, l_shoulder_pitch: -0.0773, l_shoulder_roll: 0.1357, l_elbow: 0.3675, r_shoulder_pitch: -0.0378, r_shoulder_roll: -0.1626, r_elbow: 0.2874, l_hip_yaw: -0.083,
    l_hip_roll: -0.0851, l_hip_pitch: 0.1856, l_knee: 0.6765, l_ankle_pitch: 0.4445, l_ankle_roll: 0.0534, r_hip_yaw: -0.0863, r_hip_roll: -0.0125, r_hip_pitch: 0.2938, r_knee: 0.7614, r_ankle_pitch: 0.4213,
    r_ankle_roll: -0.0192}
- beat: 0.125
  pose: {head_pan: 0.0158, head_tilt: -0.1323, l_shoulder_pitch: -0.083, l_shoulder_roll: 0.134, l_elbow: 0.3684, r_shoulder_pitch: -0.0366, r_shoulder_roll: -0.1635, r_elbow: 0.2851, l_hip_yaw: -0.0856,
    l_hip_roll: -0.0858, l_hip_pitch: 0.1866, l_knee: 0.6761, l_ankle_pitch: 0.4437, l_ankle_roll: 0.0537, r_hip_yaw: -0.0889, r_hip_roll: -0.0133, r_hip_pitch: 0.294, r_knee: 0.7613, r_ankle_pitch: 0.4216,
    r_ankle_roll: -0.0189}
- beat: 0.25
  pose: {head_pan: 0.016, head_tilt: -0.1325, l_shoulder_pitch: -0.0864, l_shoulder_roll: 0.1326, l_elbow: 0.3674, r_shoulder_pitch: -0.0351, r_shoulder_roll: -0.1642, r_elbow: 0.2823, l_hip_yaw: -0.0874,
    l_hip_roll: -0.0863, l_hip_pitch: 0.1874, l_knee: 0.6759, l_ankle_pitch: 0.4431, l_ankle_roll: 0.0539, r_hip_yaw: -0.0907, r_hip_roll: -0.0138, r_hip_pitch: 0.2943, r_knee: 0.7613, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0186}
- beat: 0.375
  pose: {head_pan: 0.0163, head_tilt: -0.1325, l_shoulder_pitch: -0.0875, l_shoulder_roll: 0.1321, l_elbow: 0.3654, r_shoulder_pitch: -0.0342, r_shoulder_roll: -0.1651, r_elbow: 0.2811, l_hip_yaw: -0.0886,
    l_hip_roll: -0.0867, l_hip_pitch: 0.188, l_knee: 0.6756, l_ankle_pitch: 0.4427, l_ankle_roll: 0.0541, r_hip_yaw: -0.0919, r_hip_roll: -0.0143, r_hip_pitch: 0.2946, r_knee: 0.7613, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0184}
- beat: 0.5
  pose: {head_pan: 0.0167, head_tilt: -0.1324, l_shoulder_pitch: -0.0871, l_shoulder_roll: 0.1326, l_elbow: 0.3639, r_shoulder_pitch: -0.0344, r_shoulder_roll: -0.1662, r_elbow: 0.2823, l_hip_yaw: -0.0894,
    l_hip_roll: -0.0869, l_hip_pitch: 0.1884, l_knee: 0.6754, l_ankle_pitch: 0.4423, l_ankle_roll: 0.0542, r_hip_yaw: -0.0926, r_hip_roll: -0.0146, r_hip_pitch: 0.2949, r_knee: 0.7614, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0182}
- beat: 0.625
  pose: {head_pan: 0.0168, head_tilt: -0.1324, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.134, l_elbow: 0.3639, r_shoulder_pitch: -0.0354, r_shoulder_roll: -0.1671, r_elbow: 0.2853, l_hip_yaw: -0.0901,
    l_hip_roll: -0.0871, l_hip_pitch: 0.189, l_knee: 0.6753, l_ankle_pitch: 0.4419, l_ankle_roll: 0.0542, r_hip_yaw: -0.0933, r_hip_roll: -0.0148, r_hip_pitch: 0.2952, r_knee: 0.7614, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0182}
- beat: 0.75
  pose: {head_pan: 0.0168, head_tilt: -0.1325, l_shoulder_pitch: -0.0839, l_shoulder_roll: 0.1354, l_elbow: 0.3641, r_shoulder_pitch: -0.0368, r_shoulder_roll: -0.1677, r_elbow: 0.2882, l_hip_yaw: -0.0909,
    l_hip_roll: -0.0873, l_hip_pitch: 0.1894, l_knee: 0.6751, l_ankle_pitch: 0.4415, l_ankle_roll: 0.0543, r_hip_yaw: -0.0941, r_hip_roll: -0.0151, r_hip_pitch: 0.2955, r_knee: 0.7614, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.0181}
- beat: 0.875
  pose: {head_pan: 0.0166, head_tilt: -0.1327, l_shoulder_pitch: -0.0819, l_shoulder_roll: 0.1363, l_elbow: 0.3636, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1679, r_elbow: 0.2903, l_hip_yaw: -0.0918,
    l_hip_roll: -0.0875, l_hip_pitch: 0.1899, l_knee: 0.675, l_ankle_pitch: 0.4412, l_ankle_roll: 0.0543, r_hip_yaw: -0.095, r_hip_roll: -0.0153, r_hip_pitch: 0.2956, r_knee: 0.7613, r_ankle_pitch: 0.4219,
    r_ankle_roll: -0.018}
- beat: 1
  pose: {head_pan: 0.0164, head_tilt: -0.133, l_shoulder_pitch: -0.0798, l_shoulder_roll: 0.1365, l_elbow: 0.3634, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1674, r_elbow: 0.2922, l_hip_yaw: -0.0927,
    l_hip_roll: -0.0877, l_hip_pitch: 0.1905, l_knee: 0.6748, l_ankle_pitch: 0.4407, l_ankle_roll: 0.0543, r_hip_yaw: -0.0959, r_hip_roll: -0.0155, r_hip_pitch: 0.296, r_knee: 0.7613, r_ankle_pitch: 0.4218,
    r_ankle_roll: -0.0179}
- beat: 1.125
  pose: {head_pan: 0.0162, head_tilt: -0.1331, l_shoulder_pitch: -0.0774, l_shoulder_roll: 0.1363, l_elbow: 0.3648, r_shoulder_pitch: -0.0409, r_shoulder_roll: -0.1662, r_elbow: 0.2944, l_hip_yaw: -0.0936,
    l_hip_roll: -0.0881, l_hip_pitch: 0.1918, l_knee: 0.6744, l_ankle_pitch: 0.4399, l_ankle_roll: 0.0544, r_hip_yaw: -0.0967, r_hip_roll: -0.0159, r_hip_pitch: 0.2972, r_knee: 0.7612, r_ankle_pitch: 0.4214,
    r_ankle_roll: -0.0178}
- beat: 1.25
  pose: {head_pan: 0.016, head_tilt: -0.133, l_shoulder_pitch: -0.0746, l_shoulder_roll: 0.1361, l_elbow: 0.3677, r_shoulder_pitch: -0.0426, r_shoulder_roll: -0.1646, r_elbow: 0.2969, l_hip_yaw: -0.0943,
    l_hip_roll: -0.0883, l_hip_pitch: 0.1935, l_knee: 0.6739, l_ankle_pitch: 0.4388, l_ankle_roll: 0.0544, r_hip_yaw: -0.0973, r_hip_roll: -0.0161, r_hip_pitch: 0.2988, r_knee: 0.7609, r_ankle_pitch: 0.4208,
    r_ankle_roll: -0.0178}
- beat: 1.375
  pose: {head_pan: 0.0159, head_tilt: -0.1328, l_shoulder_pitch: -0.072, l_shoulder_roll: 0.1363, l_elbow: 0.3705, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.1627, r_elbow: 0.2984, l_hip_yaw: -0.0945,
    l_hip_roll: -0.088, l_hip_pitch: 0.1952, l_knee: 0.6736, l_ankle_pitch: 0.438, l_ankle_roll: 0.0543, r_hip_yaw: -0.0974, r_hip_roll: -0.0158, r_hip_pitch: 0.3003, r_knee: 0.7604, r_ankle_pitch: 0.4199,
    r_ankle_roll: -0.0179}
- beat: 1.5
  pose: {head_pan: 0.0156, head_tilt: -0.1326, l_shoulder_pitch: -0.07, l_shoulder_roll: 0.1371, l_elbow: 0.3732, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.1609, r_elbow: 0.2989, l_hip_yaw: -0.0938,
    l_hip_roll: -0.0871, l_hip_pitch: 0.1965, l_knee: 0.6738, l_ankle_pitch: 0.4378, l_ankle_roll: 0.0539, r_hip_yaw: -0.0966, r_hip_roll: -0.0149, r_hip_pitch: 0.3014, r_knee: 0.7596, r_ankle_pitch: 0.4188,
    r_ankle_roll: -0.0183}
- beat: 1.625
  pose: {head_pan: 0.015, head_tilt: -0.1323, l_shoulder_pitch: -0.0692, l_shoulder_roll: 0.1383, l_elbow: 0.3764, r_shoulder_pitch: -0.0397, r_shoulder_roll: -0.1598, r_elbow: 0.3002, l_hip_yaw: -0.0915,
    l_hip_roll: -0.0855, l_hip_pitch: 0.1971, l_knee: 0.6743, l_ankle_pitch: 0.4381, l_ankle_roll: 0.0534, r_hip_yaw: -0.0943, r_hip_roll: -0.0133, r_hip_pitch: 0.3022, r_knee: 0.7585, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0189}
- beat: 1.75
  pose: {head_pan: 0.0142, head_tilt: -0.1322, l_shoulder_pitch: -0.0691, l_shoulder_roll: 0.1394, l_elbow: 0.38, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1599, r_elbow: 0.304, l_hip_yaw: -0.0881,
    l_hip_roll: -0.0838, l_hip_pitch: 0.1973, l_knee: 0.675, l_ankle_pitch: 0.4389, l_ankle_roll: 0.0528, r_hip_yaw: -0.0909, r_hip_roll: -0.0114, r_hip_pitch: 0.3027, r_knee: 0.7575, r_ankle_pitch: 0.4161,
    r_ankle_roll: -0.0196}
- beat: 1.875
  pose: {head_pan: 0.0131, head_tilt: -0.1323, l_shoulder_pitch: -0.0686, l_shoulder_roll: 0.1399, l_elbow: 0.3821, r_shoulder_pitch: -0.0376, r_shoulder_roll: -0.1613, r_elbow: 0.3096, l_hip_yaw: -0.0846,
    l_hip_roll: -0.0822, l_hip_pitch: 0.1969, l_knee: 0.6758, l_ankle_pitch: 0.4399, l_ankle_roll: 0.0523, r_hip_yaw: -0.0874, r_hip_roll: -0.0096, r_hip_pitch: 0.3028, r_knee: 0.7567, r_ankle_pitch: 0.415,
    r_ankle_roll: -0.0203}
- beat: 2
  pose: {head_pan: 0.0115, head_tilt: -0.1329, l_shoulder_pitch: -0.0668, l_shoulder_roll: 0.1395, l_elbow: 0.3808, r_shoulder_pitch: -0.0388, r_shoulder_roll: -0.1632, r_elbow: 0.3151, l_hip_yaw: -0.0817,
    l_hip_roll: -0.0807, l_hip_pitch: 0.1958, l_knee: 0.6768, l_ankle_pitch: 0.4412, l_ankle_roll: 0.0519, r_hip_yaw: -0.0846, r_hip_roll: -0.008, r_hip_pitch: 0.3019, r_knee: 0.756, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0208}
- beat: 2.125
  pose: {head_pan: 0.0095, head_tilt: -0.1344, l_shoulder_pitch: -0.0644, l_shoulder_roll: 0.1386, l_elbow: 0.3755, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.1641, r_elbow: 0.3192, l_hip_yaw: -0.0791,
    l_hip_roll: -0.0791, l_hip_pitch: 0.1939, l_knee: 0.6781, l_ankle_pitch: 0.443, l_ankle_roll: 0.0515, r_hip_yaw: -0.0821, r_hip_roll: -0.0064, r_hip_pitch: 0.3001, r_knee: 0.7555, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0214}
- beat: 2.25
  pose: {head_pan: 0.0075, head_tilt: -0.1367, l_shoulder_pitch: -0.0631, l_shoulder_roll: 0.1375, l_elbow: 0.3685, r_shoulder_pitch: -0.0442, r_shoulder_roll: -0.1633, r_elbow: 0.3228, l_hip_yaw: -0.0757,
    l_hip_roll: -0.0772, l_hip_pitch: 0.1913, l_knee: 0.6796, l_ankle_pitch: 0.4453, l_ankle_roll: 0.0509, r_hip_yaw: -0.0788, r_hip_roll: -0.0043, r_hip_pitch: 0.2977, r_knee: 0.755, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0221}
- beat: 2.375
  pose: {head_pan: 0.0057, head_tilt: -0.1392, l_shoulder_pitch: -0.0632, l_shoulder_roll: 0.1365, l_elbow: 0.3621, r_shoulder_pitch: -0.0467, r_shoulder_roll: -0.1617, r_elbow: 0.3275, l_hip_yaw: -0.0713,
    l_hip_roll: -0.0751, l_hip_pitch: 0.1886, l_knee: 0.6811, l_ankle_pitch: 0.4478, l_ankle_roll: 0.0502, r_hip_yaw: -0.0746, r_hip_roll: -0.0021, r_hip_pitch: 0.2956, r_knee: 0.7545, r_ankle_pitch: 0.4143,
    r_ankle_roll: -0.0229}
- beat: 2.5
  pose: {head_pan: 0.0043, head_tilt: -0.1418, l_shoulder_pitch: -0.0635, l_shoulder_roll: 0.1363, l_elbow: 0.3574, r_shoulder_pitch: -0.0492, r_shoulder_roll: -0.161, r_elbow: 0.3342, l_hip_yaw: -0.0666,
    l_hip_roll: -0.0729, l_hip_pitch: 0.1862, l_knee: 0.6824, l_ankle_pitch: 0.4501, l_ankle_roll: 0.0495, r_hip_yaw: -0.07, r_hip_roll: 0.0002, r_hip_pitch: 0.2939, r_knee: 0.7539, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0237}
- beat: 2.625
  pose: {head_pan: 0.0032, head_tilt: -0.1444, l_shoulder_pitch: -0.0628, l_shoulder_roll: 0.1383, l_elbow: 0.354, r_shoulder_pitch: -0.0512, r_shoulder_roll: -0.1613, r_elbow: 0.3416, l_hip_yaw: -0.0617,
    l_hip_roll: -0.0705, l_hip_pitch: 0.1841, l_knee: 0.6839, l_ankle_pitch: 0.4523, l_ankle_roll: 0.0487, r_hip_yaw: -0.0652, r_hip_roll: 0.0029, r_hip_pitch: 0.2925, r_knee: 0.7531, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.0247}
- beat: 2.75
  pose: {head_pan: 0.0022, head_tilt: -0.1468, l_shoulder_pitch: -0.062, l_shoulder_roll: 0.1419, l_elbow: 0.3505, r_shoulder_pitch: -0.0514, r_shoulder_roll: -0.1605, r_elbow: 0.3464, l_hip_yaw: -0.0552,
    l_hip_roll: -0.0672, l_hip_pitch: 0.1823, l_knee: 0.6855, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0475, r_hip_yaw: -0.0587, r_hip_roll: 0.0063, r_hip_pitch: 0.2916, r_knee: 0.7518, r_ankle_pitch: 0.4119,
    r_ankle_roll: -0.026}
- beat: 2.875
  pose: {head_pan: 0.0012, head_tilt: -0.1479, l_shoulder_pitch: -0.0622, l_shoulder_roll: 0.1453, l_elbow: 0.3465, r_shoulder_pitch: -0.0486, r_shoulder_roll: -0.1577, r_elbow: 0.3459, l_hip_yaw: -0.0465,
    l_hip_roll: -0.0631, l_hip_pitch: 0.1811, l_knee: 0.6873, l_ankle_pitch: 0.4574, l_ankle_roll: 0.0461, r_hip_yaw: -0.0501, r_hip_roll: 0.0106, r_hip_pitch: 0.2919, r_knee: 0.75, r_ankle_pitch: 0.4095,
    r_ankle_roll: -0.0277}
- beat: 3
  pose: {head_pan: 0.0002, head_tilt: -0.1468, l_shoulder_pitch: -0.0629, l_shoulder_roll: 0.147, l_elbow: 0.3422, r_shoulder_pitch: -0.0435, r_shoulder_roll: -0.1536, r_elbow: 0.3409, l_hip_yaw: -0.0368,
    l_hip_roll: -0.0585, l_hip_pitch: 0.1811, l_knee: 0.6888, l_ankle_pitch: 0.4597, l_ankle_roll: 0.0444, r_hip_yaw: -0.0403, r_hip_roll: 0.0154, r_hip_pitch: 0.2935, r_knee: 0.7476, r_ankle_pitch: 0.4061,
    r_ankle_roll: -0.0295}
- beat: 3.125
  pose: {head_pan: -0.0006, head_tilt: -0.1441, l_shoulder_pitch: -0.0635, l_shoulder_roll: 0.1471, l_elbow: 0.3378, r_shoulder_pitch: -0.0384, r_shoulder_roll: -0.1499, r_elbow: 0.3354, l_hip_yaw: -0.0274,
    l_hip_roll: -0.0542, l_hip_pitch: 0.1821, l_knee: 0.6901, l_ankle_pitch: 0.4614, l_ankle_roll: 0.0429, r_hip_yaw: -0.0308, r_hip_roll: 0.0198, r_hip_pitch: 0.2961, r_knee: 0.745, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0312}
- beat: 3.25
  pose: {head_pan: -0.0014, head_tilt: -0.1422, l_shoulder_pitch: -0.0636, l_shoulder_roll: 0.146, l_elbow: 0.3333, r_shoulder_pitch: -0.0348, r_shoulder_roll: -0.1474, r_elbow: 0.3324, l_hip_yaw: -0.0192,
    l_hip_roll: -0.0505, l_hip_pitch: 0.1829, l_knee: 0.6912, l_ankle_pitch: 0.4629, l_ankle_roll: 0.0417, r_hip_yaw: -0.0226, r_hip_roll: 0.0236, r_hip_pitch: 0.2982, r_knee: 0.7427, r_ankle_pitch: 0.3991,
    r_ankle_roll: -0.0325}
- beat: 3.375
  pose: {head_pan: -0.0022, head_tilt: -0.1422, l_shoulder_pitch: -0.0628, l_shoulder_roll: 0.144, l_elbow: 0.3285, r_shoulder_pitch: -0.0332, r_shoulder_roll: -0.1461, r_elbow: 0.3314, l_hip_yaw: -0.0132,
    l_hip_roll: -0.0474, l_hip_pitch: 0.183, l_knee: 0.6925, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0406, r_hip_yaw: -0.0166, r_hip_roll: 0.0268, r_hip_pitch: 0.299, r_knee: 0.7409, r_ankle_pitch: 0.3969,
    r_ankle_roll: -0.0336}
- beat: 3.5
  pose: {head_pan: -0.0035, head_tilt: -0.1436, l_shoulder_pitch: -0.0603, l_shoulder_roll: 0.1415, l_elbow: 0.3234, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.1458, r_elbow: 0.3307, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0448, l_hip_pitch: 0.1827, l_knee: 0.694, l_ankle_pitch: 0.466, l_ankle_roll: 0.0398, r_hip_yaw: -0.0135, r_hip_roll: 0.0295, r_hip_pitch: 0.2984, r_knee: 0.7394, r_ankle_pitch: 0.3957,
    r_ankle_roll: -0.0345}
- beat: 3.625
  pose: {head_pan: -0.005, head_tilt: -0.1455, l_shoulder_pitch: -0.0563, l_shoulder_roll: 0.1388, l_elbow: 0.3188, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.1466, r_elbow: 0.3302, l_hip_yaw: -0.0096,
    l_hip_roll: -0.0427, l_hip_pitch: 0.1824, l_knee: 0.6955, l_ankle_pitch: 0.4671, l_ankle_roll: 0.0393, r_hip_yaw: -0.013, r_hip_roll: 0.0315, r_hip_pitch: 0.297, r_knee: 0.7382, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.035}
- beat: 3.75
  pose: {head_pan: -0.0062, head_tilt: -0.1471, l_shoulder_pitch: -0.0524, l_shoulder_roll: 0.1368, l_elbow: 0.3152, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1484, r_elbow: 0.3315, l_hip_yaw: -0.0093,
    l_hip_roll: -0.041, l_hip_pitch: 0.1823, l_knee: 0.6969, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0388, r_hip_yaw: -0.0127, r_hip_roll: 0.0333, r_hip_pitch: 0.2958, r_knee: 0.737, r_ankle_pitch: 0.3947,
    r_ankle_roll: -0.0355}
- beat: 3.875
  pose: {head_pan: -0.0068, head_tilt: -0.1484, l_shoulder_pitch: -0.0495, l_shoulder_roll: 0.1354, l_elbow: 0.3108, r_shoulder_pitch: -0.0385, r_shoulder_roll: -0.1503, r_elbow: 0.3358, l_hip_yaw: -0.0083,
    l_hip_roll: -0.0391, l_hip_pitch: 0.1822, l_knee: 0.6981, l_ankle_pitch: 0.469, l_ankle_roll: 0.0383, r_hip_yaw: -0.0117, r_hip_roll: 0.0351, r_hip_pitch: 0.295, r_knee: 0.7359, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.036}
- beat: 4
  pose: {head_pan: -0.0071, head_tilt: -0.1497, l_shoulder_pitch: -0.0472, l_shoulder_roll: 0.1343, l_elbow: 0.3041, r_shoulder_pitch: -0.0412, r_shoulder_roll: -0.1517, r_elbow: 0.3426, l_hip_yaw: -0.007,
    l_hip_roll: -0.0372, l_hip_pitch: 0.182, l_knee: 0.6994, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0377, r_hip_yaw: -0.0105, r_hip_roll: 0.037, r_hip_pitch: 0.2941, r_knee: 0.7347, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0366}
- beat: 4.125
  pose: {head_pan: -0.0071, head_tilt: -0.1513, l_shoulder_pitch: -0.045, l_shoulder_roll: 0.1332, l_elbow: 0.2957, r_shoulder_pitch: -0.0451, r_shoulder_roll: -0.1522, r_elbow: 0.3488, l_hip_yaw: -0.0064,
    l_hip_roll: -0.0354, l_hip_pitch: 0.1818, l_knee: 0.7007, l_ankle_pitch: 0.4712, l_ankle_roll: 0.0371, r_hip_yaw: -0.01, r_hip_roll: 0.0389, r_hip_pitch: 0.2929, r_knee: 0.7336, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0372}
- beat: 4.25
  pose: {head_pan: -0.007, head_tilt: -0.1528, l_shoulder_pitch: -0.0431, l_shoulder_roll: 0.1321, l_elbow: 0.2874, r_shoulder_pitch: -0.0485, r_shoulder_roll: -0.1525, r_elbow: 0.3523, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0339, l_hip_pitch: 0.1819, l_knee: 0.7018, l_ankle_pitch: 0.472, l_ankle_roll: 0.0367, r_hip_yaw: -0.0102, r_hip_roll: 0.0404, r_hip_pitch: 0.2919, r_knee: 0.7326, r_ankle_pitch: 0.3928,
    r_ankle_roll: -0.0376}
- beat: 4.375
  pose: {head_pan: -0.0069, head_tilt: -0.1539, l_shoulder_pitch: -0.0416, l_shoulder_roll: 0.1309, l_elbow: 0.2803, r_shoulder_pitch: -0.0505, r_shoulder_roll: -0.1535, r_elbow: 0.3537, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0328, l_hip_pitch: 0.1825, l_knee: 0.7026, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0364, r_hip_yaw: -0.0113, r_hip_roll: 0.0415, r_hip_pitch: 0.2912, r_knee: 0.7316, r_ankle_pitch: 0.3925,
    r_ankle_roll: -0.0379}
- beat: 4.5
  pose: {head_pan: -0.0067, head_tilt: -0.1545, l_shoulder_pitch: -0.0408, l_shoulder_roll: 0.1299, l_elbow: 0.2752, r_shoulder_pitch: -0.0514, r_shoulder_roll: -0.1553, r_elbow: 0.3544, l_hip_yaw: -0.0094,
    l_hip_roll: -0.0321, l_hip_pitch: 0.1835, l_knee: 0.7032, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0362, r_hip_yaw: -0.0129, r_hip_roll: 0.0422, r_hip_pitch: 0.291, r_knee: 0.7307, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0381}
- beat: 4.625
  pose: {head_pan: -0.0064, head_tilt: -0.1544, l_shoulder_pitch: -0.0405, l_shoulder_roll: 0.1296, l_elbow: 0.2719, r_shoulder_pitch: -0.0513, r_shoulder_roll: -0.1566, r_elbow: 0.3547, l_hip_yaw: -0.0105,
    l_hip_roll: -0.0316, l_hip_pitch: 0.1849, l_knee: 0.7035, l_ankle_pitch: 0.4718, l_ankle_roll: 0.0361, r_hip_yaw: -0.014, r_hip_roll: 0.0426, r_hip_pitch: 0.2914, r_knee: 0.7299, r_ankle_pitch: 0.3917,
    r_ankle_roll: -0.0382}
- beat: 4.75
  pose: {head_pan: -0.0061, head_tilt: -0.1535, l_shoulder_pitch: -0.0402, l_shoulder_roll: 0.1295, l_elbow: 0.2691, r_shoulder_pitch: -0.0501, r_shoulder_roll: -0.1567, r_elbow: 0.354, l_hip_yaw: -0.0107,
    l_hip_roll: -0.031, l_hip_pitch: 0.1865, l_knee: 0.7037, l_ankle_pitch: 0.4714, l_ankle_roll: 0.036, r_hip_yaw: -0.0141, r_hip_roll: 0.0432, r_hip_pitch: 0.2924, r_knee: 0.729, r_ankle_pitch: 0.3908,
    r_ankle_roll: -0.0383}
- beat: 4.875
  pose: {head_pan: -0.006, head_tilt: -0.1523, l_shoulder_pitch: -0.0394, l_shoulder_roll: 0.1293, l_elbow: 0.2662, r_shoulder_pitch: -0.0485, r_shoulder_roll: -0.1559, r_elbow: 0.3524, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0303, l_hip_pitch: 0.1882, l_knee: 0.7039, l_ankle_pitch: 0.471, l_ankle_roll: 0.0357, r_hip_yaw: -0.0139, r_hip_roll: 0.0439, r_hip_pitch: 0.2936, r_knee: 0.728, r_ankle_pitch: 0.3897,
    r_ankle_roll: -0.0386}
- beat: 5
  pose: {head_pan: -0.0059, head_tilt: -0.1514, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.1295, l_elbow: 0.2638, r_shoulder_pitch: -0.0472, r_shoulder_roll: -0.1545, r_elbow: 0.3497, l_hip_yaw: -0.0105,
    l_hip_roll: -0.0296, l_hip_pitch: 0.1897, l_knee: 0.7042, l_ankle_pitch: 0.4707, l_ankle_roll: 0.0354, r_hip_yaw: -0.0138, r_hip_roll: 0.0446, r_hip_pitch: 0.2946, r_knee: 0.7271, r_ankle_pitch: 0.3888,
    r_ankle_roll: -0.0389}
- beat: 5.125
  pose: {head_pan: -0.0056, head_tilt: -0.151, l_shoulder_pitch: -0.0383, l_shoulder_roll: 0.1305, l_elbow: 0.2628, r_shoulder_pitch: -0.0459, r_shoulder_roll: -0.1524, r_elbow: 0.3457, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0291, l_hip_pitch: 0.1907, l_knee: 0.7042, l_ankle_pitch: 0.4705, l_ankle_roll: 0.0352, r_hip_yaw: -0.0133, r_hip_roll: 0.0451, r_hip_pitch: 0.2954, r_knee: 0.7266, r_ankle_pitch: 0.3881,
    r_ankle_roll: -0.0391}
- beat: 5.25
  pose: {head_pan: -0.0049, head_tilt: -0.1505, l_shoulder_pitch: -0.0389, l_shoulder_roll: 0.132, l_elbow: 0.2626, r_shoulder_pitch: -0.0443, r_shoulder_roll: -0.1503, r_elbow: 0.3418, l_hip_yaw: -0.0092,
    l_hip_roll: -0.0288, l_hip_pitch: 0.1914, l_knee: 0.7041, l_ankle_pitch: 0.4703, l_ankle_roll: 0.035, r_hip_yaw: -0.0123, r_hip_roll: 0.0454, r_hip_pitch: 0.2963, r_knee: 0.7262, r_ankle_pitch: 0.3875,
    r_ankle_roll: -0.0393}
- beat: 5.375
  pose: {head_pan: -0.0041, head_tilt: -0.1499, l_shoulder_pitch: -0.0396, l_shoulder_roll: 0.1335, l_elbow: 0.2622, r_shoulder_pitch: -0.0428, r_shoulder_roll: -0.1489, r_elbow: 0.34, l_hip_yaw: -0.008,
    l_hip_roll: -0.0285, l_hip_pitch: 0.192, l_knee: 0.7039, l_ankle_pitch: 0.4701, l_ankle_roll: 0.0349, r_hip_yaw: -0.0111, r_hip_roll: 0.0457, r_hip_pitch: 0.2973, r_knee: 0.726, r_ankle_pitch: 0.3869,
    r_ankle_roll: -0.0394}
- beat: 5.5
  pose: {head_pan: -0.0035, head_tilt: -0.1497, l_shoulder_pitch: -0.0393, l_shoulder_roll: 0.1349, l_elbow: 0.2604, r_shoulder_pitch: -0.0417, r_shoulder_roll: -0.1482, r_elbow: 0.34, l_hip_yaw: -0.007,
    l_hip_roll: -0.0282, l_hip_pitch: 0.1926, l_knee: 0.7038, l_ankle_pitch: 0.47, l_ankle_roll: 0.0347, r_hip_yaw: -0.0101, r_hip_roll: 0.046, r_hip_pitch: 0.2981, r_knee: 0.7257, r_ankle_pitch: 0.3862,
    r_ankle_roll: -0.0396}
- beat: 5.625
  pose: {head_pan: -0.0032, head_tilt: -0.1499, l_shoulder_pitch: -0.0375, l_shoulder_roll: 0.136, l_elbow: 0.2566, r_shoulder_pitch: -0.0406, r_shoulder_roll: -0.1472, r_elbow: 0.3403, l_hip_yaw: -0.0062,
    l_hip_roll: -0.0277, l_hip_pitch: 0.1932, l_knee: 0.704, l_ankle_pitch: 0.47, l_ankle_roll: 0.0345, r_hip_yaw: -0.0092, r_hip_roll: 0.0465, r_hip_pitch: 0.2988, r_knee: 0.7252, r_ankle_pitch: 0.3856,
    r_ankle_roll: -0.0398}
- beat: 5.75
  pose: {head_pan: -0.0031, head_tilt: -0.1503, l_shoulder_pitch: -0.0353, l_shoulder_roll: 0.1364, l_elbow: 0.2518, r_shoulder_pitch: -0.039, r_shoulder_roll: -0.146, r_elbow: 0.3401, l_hip_yaw: -0.0051,
    l_hip_roll: -0.027, l_hip_pitch: 0.194, l_knee: 0.7042, l_ankle_pitch: 0.47, l_ankle_roll: 0.0342, r_hip_yaw: -0.0081, r_hip_roll: 0.0472, r_hip_pitch: 0.2996, r_knee: 0.7245, r_ankle_pitch: 0.3847,
    r_ankle_roll: -0.0401}
- beat: 5.875
  pose: {head_pan: -0.0031, head_tilt: -0.1504, l_shoulder_pitch: -0.0341, l_shoulder_roll: 0.1362, l_elbow: 0.2474, r_shoulder_pitch: -0.0371, r_shoulder_roll: -0.1453, r_elbow: 0.3401, l_hip_yaw: -0.0036,
    l_hip_roll: -0.0261, l_hip_pitch: 0.195, l_knee: 0.7045, l_ankle_pitch: 0.47, l_ankle_roll: 0.0339, r_hip_yaw: -0.0065, r_hip_roll: 0.0481, r_hip_pitch: 0.3006, r_knee: 0.7237, r_ankle_pitch: 0.3836,
    r_ankle_roll: -0.0404}
- beat: 6
  pose: {head_pan: -0.0029, head_tilt: -0.1504, l_shoulder_pitch: -0.0346, l_shoulder_roll: 0.1352, l_elbow: 0.2435, r_shoulder_pitch: -0.0355, r_shoulder_roll: -0.1454, r_elbow: 0.3403, l_hip_yaw: -0.0015,
    l_hip_roll: -0.0254, l_hip_pitch: 0.1958, l_knee: 0.7045, l_ankle_pitch: 0.47, l_ankle_roll: 0.0337, r_hip_yaw: -0.0044, r_hip_roll: 0.0488, r_hip_pitch: 0.3018, r_knee: 0.7231, r_ankle_pitch: 0.3825,
    r_ankle_roll: -0.0406}
- beat: 6.125
  pose: {head_pan: -0.0025, head_tilt: -0.1505, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1336, l_elbow: 0.2395, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.1461, r_elbow: 0.3399, l_hip_yaw: 0.0007,
    l_hip_roll: -0.025, l_hip_pitch: 0.196, l_knee: 0.7045, l_ankle_pitch: 0.4703, l_ankle_roll: 0.0336, r_hip_yaw: -0.0021, r_hip_roll: 0.0492, r_hip_pitch: 0.3027, r_knee: 0.7228, r_ankle_pitch: 0.3818,
    r_ankle_roll: -0.0407}
- beat: 6.25
  pose: {head_pan: -0.0023, head_tilt: -0.151, l_shoulder_pitch: -0.0392, l_shoulder_roll: 0.132, l_elbow: 0.2368, r_shoulder_pitch: -0.0341, r_shoulder_roll: -0.1466, r_elbow: 0.3388, l_hip_yaw: 0.0029,
    l_hip_roll: -0.0245, l_hip_pitch: 0.1959, l_knee: 0.7045, l_ankle_pitch: 0.4707, l_ankle_roll: 0.0334, r_hip_yaw: 0.0001, r_hip_roll: 0.0497, r_hip_pitch: 0.3032, r_knee: 0.7226, r_ankle_pitch: 0.3813,
    r_ankle_roll: -0.0408}
- beat: 6.375
  pose: {head_pan: -0.0022, head_tilt: -0.1517, l_shoulder_pitch: -0.0424, l_shoulder_roll: 0.1306, l_elbow: 0.2383, r_shoulder_pitch: -0.0345, r_shoulder_roll: -0.1469, r_elbow: 0.3381, l_hip_yaw: 0.0048,
    l_hip_roll: -0.0239, l_hip_pitch: 0.1958, l_knee: 0.7047, l_ankle_pitch: 0.4711, l_ankle_roll: 0.0332, r_hip_yaw: 0.002, r_hip_roll: 0.0503, r_hip_pitch: 0.3036, r_knee: 0.7222, r_ankle_pitch: 0.3808,
    r_ankle_roll: -0.041}
- beat: 6.5
  pose: {head_pan: -0.0021, head_tilt: -0.1527, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.1296, l_elbow: 0.2449, r_shoulder_pitch: -0.0351, r_shoulder_roll: -0.1475, r_elbow: 0.3382, l_hip_yaw: 0.0069,
    l_hip_roll: -0.0231, l_hip_pitch: 0.1956, l_knee: 0.705, l_ankle_pitch: 0.4717, l_ankle_roll: 0.033, r_hip_yaw: 0.0041, r_hip_roll: 0.0511, r_hip_pitch: 0.3038, r_knee: 0.7218, r_ankle_pitch: 0.3803,
    r_ankle_roll: -0.0412}
- beat: 6.625
  pose: {head_pan: -0.0017, head_tilt: -0.1536, l_shoulder_pitch: -0.0472, l_shoulder_roll: 0.1292, l_elbow: 0.2528, r_shoulder_pitch: -0.0349, r_shoulder_roll: -0.1486, r_elbow: 0.338, l_hip_yaw: 0.0094,
    l_hip_roll: -0.0225, l_hip_pitch: 0.1951, l_knee: 0.7052, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0328, r_hip_yaw: 0.0065, r_hip_roll: 0.0517, r_hip_pitch: 0.304, r_knee: 0.7216, r_ankle_pitch: 0.3797,
    r_ankle_roll: -0.0414}
- beat: 6.75
  pose: {head_pan: -0.0013, head_tilt: -0.1544, l_shoulder_pitch: -0.0453, l_shoulder_roll: 0.1295, l_elbow: 0.255, r_shoulder_pitch: -0.0331, r_shoulder_roll: -0.1499, r_elbow: 0.3354, l_hip_yaw: 0.012,
    l_hip_roll: -0.022, l_hip_pitch: 0.1945, l_knee: 0.7053, l_ankle_pitch: 0.4728, l_ankle_roll: 0.0327, r_hip_yaw: 0.0092, r_hip_roll: 0.0521, r_hip_pitch: 0.3043, r_knee: 0.7217, r_ankle_pitch: 0.3793,
    r_ankle_roll: -0.0416}
- beat: 6.875
  pose: {head_pan: -0.0012, head_tilt: -0.1546, l_shoulder_pitch: -0.0404, l_shoulder_roll: 0.1299, l_elbow: 0.2502, r_shoulder_pitch: -0.0301, r_shoulder_roll: -0.1506, r_elbow: 0.3298, l_hip_yaw: 0.0141,
    l_hip_roll: -0.0217, l_hip_pitch: 0.1943, l_knee: 0.7053, l_ankle_pitch: 0.473, l_ankle_roll: 0.0326, r_hip_yaw: 0.0113, r_hip_roll: 0.0524, r_hip_pitch: 0.3048, r_knee: 0.7216, r_ankle_pitch: 0.3787,
    r_ankle_roll: -0.0417}
- beat: 7
  pose: {head_pan: -0.0015, head_tilt: -0.1542, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.13, l_elbow: 0.241, r_shoulder_pitch: -0.0269, r_shoulder_roll: -0.1502, r_elbow: 0.3227, l_hip_yaw: 0.0155,
    l_hip_roll: -0.0215, l_hip_pitch: 0.1948, l_knee: 0.7053, l_ankle_pitch: 0.4729, l_ankle_roll: 0.0324, r_hip_yaw: 0.0127, r_hip_roll: 0.0527, r_hip_pitch: 0.3057, r_knee: 0.7214, r_ankle_pitch: 0.3779,
    r_ankle_roll: -0.0418}
- beat: 7.125
  pose: {head_pan: -0.0019, head_tilt: -0.1531, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.1299, l_elbow: 0.2309, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.1487, r_elbow: 0.3165, l_hip_yaw: 0.0168,
    l_hip_roll: -0.0212, l_hip_pitch: 0.1957, l_knee: 0.7053, l_ankle_pitch: 0.4726, l_ankle_roll: 0.0323, r_hip_yaw: 0.0141, r_hip_roll: 0.053, r_hip_pitch: 0.307, r_knee: 0.7209, r_ankle_pitch: 0.3769,
    r_ankle_roll: -0.0419}
- beat: 7.25
  pose: {head_pan: -0.0022, head_tilt: -0.1522, l_shoulder_pitch: -0.0158, l_shoulder_roll: 0.1301, l_elbow: 0.2224, r_shoulder_pitch: -0.0218, r_shoulder_roll: -0.1466, r_elbow: 0.3127, l_hip_yaw: 0.0186,
    l_hip_roll: -0.0208, l_hip_pitch: 0.1965, l_knee: 0.7052, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0321, r_hip_yaw: 0.0159, r_hip_roll: 0.0533, r_hip_pitch: 0.3082, r_knee: 0.7205, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0421}
- beat: 7.375
  pose: {head_pan: -0.0023, head_tilt: -0.1521, l_shoulder_pitch: -0.0088, l_shoulder_roll: 0.1313, l_elbow: 0.2173, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1439, r_elbow: 0.3104, l_hip_yaw: 0.0206,
    l_hip_roll: -0.0205, l_hip_pitch: 0.1968, l_knee: 0.7052, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0319, r_hip_yaw: 0.0179, r_hip_roll: 0.0536, r_hip_pitch: 0.3092, r_knee: 0.7204, r_ankle_pitch: 0.3751,
    r_ankle_roll: -0.0423}
- beat: 7.5
  pose: {head_pan: -0.0023, head_tilt: -0.1528, l_shoulder_pitch: -0.0042, l_shoulder_roll: 0.1335, l_elbow: 0.2168, r_shoulder_pitch: -0.0184, r_shoulder_roll: -0.141, r_elbow: 0.3083, l_hip_yaw: 0.0223,
    l_hip_roll: -0.0202, l_hip_pitch: 0.1966, l_knee: 0.7051, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0317, r_hip_yaw: 0.0196, r_hip_roll: 0.0539, r_hip_pitch: 0.3096, r_knee: 0.7204, r_ankle_pitch: 0.3747,
    r_ankle_roll: -0.0425}
- beat: 7.625
  pose: {head_pan: -0.0023, head_tilt: -0.1535, l_shoulder_pitch: -0.0014, l_shoulder_roll: 0.1365, l_elbow: 0.2205, r_shoulder_pitch: -0.0174, r_shoulder_roll: -0.1384, r_elbow: 0.306, l_hip_yaw: 0.0236,
    l_hip_roll: -0.0201, l_hip_pitch: 0.1963, l_knee: 0.705, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0315, r_hip_yaw: 0.0209, r_hip_roll: 0.0539, r_hip_pitch: 0.3099, r_knee: 0.7206, r_ankle_pitch: 0.3744,
    r_ankle_roll: -0.0426}
- beat: 7.75
  pose: {head_pan: -0.0024, head_tilt: -0.1533, l_shoulder_pitch: 0.0007, l_shoulder_roll: 0.1404, l_elbow: 0.2264, r_shoulder_pitch: -0.0161, r_shoulder_roll: -0.1375, r_elbow: 0.3047, l_hip_yaw: 0.0246,
    l_hip_roll: -0.0201, l_hip_pitch: 0.1963, l_knee: 0.7049, l_ankle_pitch: 0.4724, l_ankle_roll: 0.0314, r_hip_yaw: 0.0219, r_hip_roll: 0.054, r_hip_pitch: 0.3104, r_knee: 0.7207, r_ankle_pitch: 0.3741,
    r_ankle_roll: -0.0427}
- beat: 7.875
  pose: {head_pan: -0.0026, head_tilt: -0.1523, l_shoulder_pitch: 0.0027, l_shoulder_roll: 0.1451, l_elbow: 0.2333, r_shoulder_pitch: -0.0135, r_shoulder_roll: -0.1386, r_elbow: 0.3044, l_hip_yaw: 0.0255,
    l_hip_roll: -0.0199, l_hip_pitch: 0.1968, l_knee: 0.7048, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0312, r_hip_yaw: 0.0229, r_hip_roll: 0.0541, r_hip_pitch: 0.3112, r_knee: 0.7205, r_ankle_pitch: 0.3735,
    r_ankle_roll: -0.0429}
- beat: 8
  pose: {head_pan: -0.003, head_tilt: -0.151, l_shoulder_pitch: 0.0044, l_shoulder_roll: 0.1501, l_elbow: 0.24, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.1406, r_elbow: 0.3041, l_hip_yaw: 0.0264, l_hip_roll: -0.0197,
    l_hip_pitch: 0.1978, l_knee: 0.7048, l_ankle_pitch: 0.4718, l_ankle_roll: 0.0311, r_hip_yaw: 0.0238, r_hip_roll: 0.0543, r_hip_pitch: 0.3124, r_knee: 0.7201, r_ankle_pitch: 0.3725, r_ankle_roll: -0.043}
- beat: 8.125
  pose: {head_pan: -0.0035, head_tilt: -0.1496, l_shoulder_pitch: 0.0055, l_shoulder_roll: 0.1538, l_elbow: 0.2447, r_shoulder_pitch: -0.0075, r_shoulder_roll: -0.1419, r_elbow: 0.3028, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0199, l_hip_pitch: 0.1992, l_knee: 0.7044, l_ankle_pitch: 0.4711, l_ankle_roll: 0.0311, r_hip_yaw: 0.0244, r_hip_roll: 0.0542, r_hip_pitch: 0.3139, r_knee: 0.7197, r_ankle_pitch: 0.3716,
    r_ankle_roll: -0.043}
- beat: 8.25
  pose: {head_pan: -0.004, head_tilt: -0.1485, l_shoulder_pitch: 0.0058, l_shoulder_roll: 0.1555, l_elbow: 0.247, r_shoulder_pitch: -0.0066, r_shoulder_roll: -0.1426, r_elbow: 0.3011, l_hip_yaw: 0.0267,
    l_hip_roll: -0.0207, l_hip_pitch: 0.2004, l_knee: 0.7037, l_ankle_pitch: 0.4702, l_ankle_roll: 0.0313, r_hip_yaw: 0.0242, r_hip_roll: 0.0533, r_hip_pitch: 0.3154, r_knee: 0.7198, r_ankle_pitch: 0.3713,
    r_ankle_roll: -0.0427}
- beat: 8.375
  pose: {head_pan: -0.0043, head_tilt: -0.1481, l_shoulder_pitch: 0.005, l_shoulder_roll: 0.1564, l_elbow: 0.2483, r_shoulder_pitch: -0.006, r_shoulder_roll: -0.1439, r_elbow: 0.2988, l_hip_yaw: 0.0257,
    l_hip_roll: -0.022, l_hip_pitch: 0.2008, l_knee: 0.7028, l_ankle_pitch: 0.4693, l_ankle_roll: 0.0318, r_hip_yaw: 0.0233, r_hip_roll: 0.052, r_hip_pitch: 0.3163, r_knee: 0.7204, r_ankle_pitch: 0.3715,
    r_ankle_roll: -0.0423}
- beat: 8.5
  pose: {head_pan: -0.0042, head_tilt: -0.1481, l_shoulder_pitch: 0.0036, l_shoulder_roll: 0.1573, l_elbow: 0.2502, r_shoulder_pitch: -0.0041, r_shoulder_roll: -0.1466, r_elbow: 0.2956, l_hip_yaw: 0.0244,
    l_hip_roll: -0.0238, l_hip_pitch: 0.2008, l_knee: 0.7017, l_ankle_pitch: 0.4684, l_ankle_roll: 0.0324, r_hip_yaw: 0.0219, r_hip_roll: 0.0503, r_hip_pitch: 0.3167, r_knee: 0.7215, r_ankle_pitch: 0.3722,
    r_ankle_roll: -0.0417}
- beat: 8.625
  pose: {head_pan: -0.0038, head_tilt: -0.1477, l_shoulder_pitch: 0.0026, l_shoulder_roll: 0.1585, l_elbow: 0.2545, r_shoulder_pitch: -0.001, r_shoulder_roll: -0.1511, r_elbow: 0.2927, l_hip_yaw: 0.0226,
    l_hip_roll: -0.0263, l_hip_pitch: 0.2006, l_knee: 0.7003, l_ankle_pitch: 0.4672, l_ankle_roll: 0.0333, r_hip_yaw: 0.0202, r_hip_roll: 0.0478, r_hip_pitch: 0.3173, r_knee: 0.723, r_ankle_pitch: 0.3732,
    r_ankle_roll: -0.0408}
- beat: 8.75
  pose: {head_pan: -0.0032, head_tilt: -0.1468, l_shoulder_pitch: 0.0014, l_shoulder_roll: 0.1603, l_elbow: 0.2627, r_shoulder_pitch: 0.0018, r_shoulder_roll: -0.1564, r_elbow: 0.2922, l_hip_yaw: 0.0209,
    l_hip_roll: -0.0294, l_hip_pitch: 0.2002, l_knee: 0.6984, l_ankle_pitch: 0.4658, l_ankle_roll: 0.0344, r_hip_yaw: 0.0185, r_hip_roll: 0.0448, r_hip_pitch: 0.3182, r_knee: 0.725, r_ankle_pitch: 0.3744,
    r_ankle_roll: -0.0398}
- beat: 8.875
  pose: {head_pan: -0.0025, head_tilt: -0.1463, l_shoulder_pitch: -0.0017, l_shoulder_roll: 0.1634, l_elbow: 0.2735, r_shoulder_pitch: 0.0031, r_shoulder_roll: -0.1607, r_elbow: 0.294, l_hip_yaw: 0.0203,
    l_hip_roll: -0.0322, l_hip_pitch: 0.1996, l_knee: 0.6966, l_ankle_pitch: 0.4646, l_ankle_roll: 0.0353, r_hip_yaw: 0.0179, r_hip_roll: 0.0419, r_hip_pitch: 0.3192, r_knee: 0.727, r_ankle_pitch: 0.3754,
    r_ankle_roll: -0.0388}
- beat: 9
  pose: {head_pan: -0.0018, head_tilt: -0.1468, l_shoulder_pitch: -0.007, l_shoulder_roll: 0.1671, l_elbow: 0.2827, r_shoulder_pitch: 0.0031, r_shoulder_roll: -0.1629, r_elbow: 0.2967, l_hip_yaw: 0.0213,
    l_hip_roll: -0.0342, l_hip_pitch: 0.1983, l_knee: 0.6951, l_ankle_pitch: 0.4642, l_ankle_roll: 0.0359, r_hip_yaw: 0.0189, r_hip_roll: 0.0399, r_hip_pitch: 0.3198, r_knee: 0.7288, r_ankle_pitch: 0.3763,
    r_ankle_roll: -0.0382}
- beat: 9.125
  pose: {head_pan: -0.0008, head_tilt: -0.1489, l_shoulder_pitch: -0.0132, l_shoulder_roll: 0.1689, l_elbow: 0.2856, r_shoulder_pitch: 0.0019, r_shoulder_roll: -0.1631, r_elbow: 0.2977, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0359, l_hip_pitch: 0.1959, l_knee: 0.6939, l_ankle_pitch: 0.4645, l_ankle_roll: 0.0364, r_hip_yaw: 0.0208, r_hip_roll: 0.0382, r_hip_pitch: 0.3196, r_knee: 0.7307, r_ankle_pitch: 0.3776,
    r_ankle_roll: -0.0378}
- beat: 9.25
  pose: {head_pan: 0.0007, head_tilt: -0.1521, l_shoulder_pitch: -0.0182, l_shoulder_roll: 0.1673, l_elbow: 0.2821, r_shoulder_pitch: -0.0006, r_shoulder_roll: -0.1621, r_elbow: 0.2967, l_hip_yaw: 0.0245,
    l_hip_roll: -0.0378, l_hip_pitch: 0.1926, l_knee: 0.6928, l_ankle_pitch: 0.4651, l_ankle_roll: 0.037, r_hip_yaw: 0.0219, r_hip_roll: 0.0364, r_hip_pitch: 0.3184, r_knee: 0.7331, r_ankle_pitch: 0.3796,
    r_ankle_roll: -0.0372}
- beat: 9.375
  pose: {head_pan: 0.0023, head_tilt: -0.1555, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.1635, l_elbow: 0.276, r_shoulder_pitch: -0.0042, r_shoulder_roll: -0.1608, r_elbow: 0.296, l_hip_yaw: 0.0245,
    l_hip_roll: -0.0397, l_hip_pitch: 0.1893, l_knee: 0.6918, l_ankle_pitch: 0.4657, l_ankle_roll: 0.0377, r_hip_yaw: 0.0218, r_hip_roll: 0.0344, r_hip_pitch: 0.3168, r_knee: 0.7355, r_ankle_pitch: 0.3819,
    r_ankle_roll: -0.0365}
- beat: 9.5
  pose: {head_pan: 0.0034, head_tilt: -0.1581, l_shoulder_pitch: -0.0234, l_shoulder_roll: 0.1588, l_elbow: 0.2705, r_shoulder_pitch: -0.0071, r_shoulder_roll: -0.1598, r_elbow: 0.2971, l_hip_yaw: 0.0237,
    l_hip_roll: -0.0415, l_hip_pitch: 0.1871, l_knee: 0.6909, l_ankle_pitch: 0.4658, l_ankle_roll: 0.0383, r_hip_yaw: 0.0209, r_hip_roll: 0.0326, r_hip_pitch: 0.3156, r_knee: 0.7373, r_ankle_pitch: 0.3837,
    r_ankle_roll: -0.0359}
- beat: 9.625
  pose: {head_pan: 0.0037, head_tilt: -0.159, l_shoulder_pitch: -0.0246, l_shoulder_roll: 0.1531, l_elbow: 0.2668, r_shoulder_pitch: -0.0075, r_shoulder_roll: -0.1594, r_elbow: 0.2985, l_hip_yaw: 0.0225,
    l_hip_roll: -0.0435, l_hip_pitch: 0.1866, l_knee: 0.6898, l_ankle_pitch: 0.4651, l_ankle_roll: 0.0391, r_hip_yaw: 0.0197, r_hip_roll: 0.0306, r_hip_pitch: 0.3158, r_knee: 0.7387, r_ankle_pitch: 0.3847,
    r_ankle_roll: -0.0351}
- beat: 9.75
  pose: {head_pan: 0.0035, head_tilt: -0.1589, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.1464, l_elbow: 0.264, r_shoulder_pitch: -0.0055, r_shoulder_roll: -0.1591, r_elbow: 0.2959, l_hip_yaw: 0.0209,
    l_hip_roll: -0.046, l_hip_pitch: 0.1871, l_knee: 0.6884, l_ankle_pitch: 0.4638, l_ankle_roll: 0.04, r_hip_yaw: 0.0181, r_hip_roll: 0.0282, r_hip_pitch: 0.317, r_knee: 0.7399, r_ankle_pitch: 0.3854,
    r_ankle_roll: -0.0342}
- beat: 9.875
  pose: {head_pan: 0.003, head_tilt: -0.1587, l_shoulder_pitch: -0.0254, l_shoulder_roll: 0.1406, l_elbow: 0.2617, r_shoulder_pitch: -0.0026, r_shoulder_roll: -0.1587, r_elbow: 0.2886, l_hip_yaw: 0.0189,
    l_hip_roll: -0.0484, l_hip_pitch: 0.1876, l_knee: 0.6869, l_ankle_pitch: 0.4624, l_ankle_roll: 0.041, r_hip_yaw: 0.0161, r_hip_roll: 0.0257, r_hip_pitch: 0.3181, r_knee: 0.7412, r_ankle_pitch: 0.3861,
    r_ankle_roll: -0.0332}
- beat: 10
  pose: {head_pan: 0.0023, head_tilt: -0.159, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.1378, l_elbow: 0.2612, r_shoulder_pitch: 0.0004, r_shoulder_roll: -0.159, r_elbow: 0.2818, l_hip_yaw: 0.0169,
    l_hip_roll: -0.0504, l_hip_pitch: 0.1877, l_knee: 0.6859, l_ankle_pitch: 0.4613, l_ankle_roll: 0.0417, r_hip_yaw: 0.0142, r_hip_roll: 0.0237, r_hip_pitch: 0.3186, r_knee: 0.7423, r_ankle_pitch: 0.3869,
    r_ankle_roll: -0.0325}
- beat: 10.125
  pose: {head_pan: 0.0018, head_tilt: -0.1593, l_shoulder_pitch: -0.0237, l_shoulder_roll: 0.1372, l_elbow: 0.2628, r_shoulder_pitch: 0.0032, r_shoulder_roll: -0.1616, r_elbow: 0.282, l_hip_yaw: 0.0159,
    l_hip_roll: -0.0522, l_hip_pitch: 0.188, l_knee: 0.6849, l_ankle_pitch: 0.4603, l_ankle_roll: 0.0423, r_hip_yaw: 0.0132, r_hip_roll: 0.022, r_hip_pitch: 0.3195, r_knee: 0.7433, r_ankle_pitch: 0.3873,
    r_ankle_roll: -0.0319}
- beat: 10.25
  pose: {head_pan: 0.0017, head_tilt: -0.1593, l_shoulder_pitch: -0.022, l_shoulder_roll: 0.136, l_elbow: 0.2645, r_shoulder_pitch: 0.0069, r_shoulder_roll: -0.166, r_elbow: 0.2874, l_hip_yaw: 0.0162, l_hip_roll: -0.0542,
    l_hip_pitch: 0.1886, l_knee: 0.6835, l_ankle_pitch: 0.4591, l_ankle_roll: 0.0431, r_hip_yaw: 0.0136, r_hip_roll: 0.0199, r_hip_pitch: 0.3214, r_knee: 0.7444, r_ankle_pitch: 0.3873, r_ankle_roll: -0.0311}
- beat: 10.375
  pose: {head_pan: 0.0019, head_tilt: -0.1588, l_shoulder_pitch: -0.0199, l_shoulder_roll: 0.1335, l_elbow: 0.2656, r_shoulder_pitch: 0.0113, r_shoulder_roll: -0.1704, r_elbow: 0.292, l_hip_yaw: 0.0174,
    l_hip_roll: -0.0565, l_hip_pitch: 0.1891, l_knee: 0.6818, l_ankle_pitch: 0.4578, l_ankle_roll: 0.044, r_hip_yaw: 0.0148, r_hip_roll: 0.0176, r_hip_pitch: 0.3237, r_knee: 0.7457, r_ankle_pitch: 0.387,
    r_ankle_roll: -0.0302}
- beat: 10.5
  pose: {head_pan: 0.0022, head_tilt: -0.1584, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1314, l_elbow: 0.2686, r_shoulder_pitch: 0.0152, r_shoulder_roll: -0.1732, r_elbow: 0.2936, l_hip_yaw: 0.0187,
    l_hip_roll: -0.0584, l_hip_pitch: 0.1896, l_knee: 0.6805, l_ankle_pitch: 0.4567, l_ankle_roll: 0.0447, r_hip_yaw: 0.0162, r_hip_roll: 0.0157, r_hip_pitch: 0.3259, r_knee: 0.7467, r_ankle_pitch: 0.3867,
    r_ankle_roll: -0.0295}
- beat: 10.625
  pose: {head_pan: 0.0024, head_tilt: -0.1579, l_shoulder_pitch: -0.0171, l_shoulder_roll: 0.1306, l_elbow: 0.276, r_shoulder_pitch: 0.0174, r_shoulder_roll: -0.1738, r_elbow: 0.2937, l_hip_yaw: 0.0197,
    l_hip_roll: -0.0593, l_hip_pitch: 0.1905, l_knee: 0.6797, l_ankle_pitch: 0.4559, l_ankle_roll: 0.045, r_hip_yaw: 0.0172, r_hip_roll: 0.0148, r_hip_pitch: 0.3277, r_knee: 0.747, r_ankle_pitch: 0.3861,
    r_ankle_roll: -0.0291}
- beat: 10.75
  pose: {head_pan: 0.0027, head_tilt: -0.1575, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.1301, l_elbow: 0.2855, r_shoulder_pitch: 0.0176, r_shoulder_roll: -0.1734, r_elbow: 0.2954, l_hip_yaw: 0.0202,
    l_hip_roll: -0.0597, l_hip_pitch: 0.1915, l_knee: 0.6792, l_ankle_pitch: 0.4552, l_ankle_roll: 0.0451, r_hip_yaw: 0.0178, r_hip_roll: 0.0144, r_hip_pitch: 0.3291, r_knee: 0.747, r_ankle_pitch: 0.3855,
    r_ankle_roll: -0.029}
- beat: 10.875
  pose: {head_pan: 0.0028, head_tilt: -0.1571, l_shoulder_pitch: -0.0182, l_shoulder_roll: 0.1289, l_elbow: 0.2934, r_shoulder_pitch: 0.0146, r_shoulder_roll: -0.1741, r_elbow: 0.3019, l_hip_yaw: 0.0203,
    l_hip_roll: -0.0602, l_hip_pitch: 0.1918, l_knee: 0.6788, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0453, r_hip_yaw: 0.0179, r_hip_roll: 0.0138, r_hip_pitch: 0.3298, r_knee: 0.7472, r_ankle_pitch: 0.3854,
    r_ankle_roll: -0.0288}
- beat: 11
  pose: {head_pan: 0.0026, head_tilt: -0.1563, l_shoulder_pitch: -0.0196, l_shoulder_roll: 0.1275, l_elbow: 0.2986, r_shoulder_pitch: 0.0075, r_shoulder_roll: -0.177, r_elbow: 0.3146, l_hip_yaw: 0.02, l_hip_roll: -0.061,
    l_hip_pitch: 0.1915, l_knee: 0.6784, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0457, r_hip_yaw: 0.0176, r_hip_roll: 0.0131, r_hip_pitch: 0.3298, r_knee: 0.7477, r_ankle_pitch: 0.3859, r_ankle_roll: -0.0284}
- beat: 11.125
  pose: {head_pan: 0.0021, head_tilt: -0.1552, l_shoulder_pitch: -0.0212, l_shoulder_roll: 0.1267, l_elbow: 0.3014, r_shoulder_pitch: -0.002, r_shoulder_roll: -0.1816, r_elbow: 0.3311, l_hip_yaw: 0.0195,
    l_hip_roll: -0.0617, l_hip_pitch: 0.1908, l_knee: 0.678, l_ankle_pitch: 0.4548, l_ankle_roll: 0.046, r_hip_yaw: 0.0171, r_hip_roll: 0.0123, r_hip_pitch: 0.3294, r_knee: 0.7484, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0281}
- beat: 11.25
  pose: {head_pan: 0.002, head_tilt: -0.1543, l_shoulder_pitch: -0.0218, l_shoulder_roll: 0.1264, l_elbow: 0.3026, r_shoulder_pitch: -0.0103, r_shoulder_roll: -0.1855, r_elbow: 0.345, l_hip_yaw: 0.0191,
    l_hip_roll: -0.0626, l_hip_pitch: 0.19, l_knee: 0.6776, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0464, r_hip_yaw: 0.0167, r_hip_roll: 0.0114, r_hip_pitch: 0.329, r_knee: 0.7492, r_ankle_pitch: 0.3874,
    r_ankle_roll: -0.0277}
- beat: 11.375
  pose: {head_pan: 0.0025, head_tilt: -0.1538, l_shoulder_pitch: -0.0207, l_shoulder_roll: 0.1262, l_elbow: 0.3024, r_shoulder_pitch: -0.0158, r_shoulder_roll: -0.1869, r_elbow: 0.3529, l_hip_yaw: 0.0187,
    l_hip_roll: -0.0639, l_hip_pitch: 0.189, l_knee: 0.6769, l_ankle_pitch: 0.4546, l_ankle_roll: 0.0469, r_hip_yaw: 0.0162, r_hip_roll: 0.0101, r_hip_pitch: 0.3288, r_knee: 0.7503, r_ankle_pitch: 0.3883,
    r_ankle_roll: -0.0273}
- beat: 11.5
  pose: {head_pan: 0.0035, head_tilt: -0.1533, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.1257, l_elbow: 0.3017, r_shoulder_pitch: -0.0189, r_shoulder_roll: -0.1857, r_elbow: 0.3546, l_hip_yaw: 0.0182,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1884, l_knee: 0.6759, l_ankle_pitch: 0.4541, l_ankle_roll: 0.0474, r_hip_yaw: 0.0157, r_hip_roll: 0.0085, r_hip_pitch: 0.329, r_knee: 0.7516, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0267}
- beat: 11.625
  pose: {head_pan: 0.0045, head_tilt: -0.1527, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.125, l_elbow: 0.3001, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1828, r_elbow: 0.3516, l_hip_yaw: 0.0169,
    l_hip_roll: -0.0672, l_hip_pitch: 0.1882, l_knee: 0.675, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0478, r_hip_yaw: 0.0145, r_hip_roll: 0.0068, r_hip_pitch: 0.3294, r_knee: 0.7529, r_ankle_pitch: 0.3901,
    r_ankle_roll: -0.0262}
- beat: 11.75
  pose: {head_pan: 0.0052, head_tilt: -0.1523, l_shoulder_pitch: -0.011, l_shoulder_roll: 0.1241, l_elbow: 0.2972, r_shoulder_pitch: -0.0243, r_shoulder_roll: -0.1805, r_elbow: 0.348, l_hip_yaw: 0.0144,
    l_hip_roll: -0.0689, l_hip_pitch: 0.188, l_knee: 0.6741, l_ankle_pitch: 0.4526, l_ankle_roll: 0.0484, r_hip_yaw: 0.012, r_hip_roll: 0.0052, r_hip_pitch: 0.3293, r_knee: 0.754, r_ankle_pitch: 0.3912,
    r_ankle_roll: -0.0257}
- beat: 11.875
  pose: {head_pan: 0.0056, head_tilt: -0.1525, l_shoulder_pitch: -0.0072, l_shoulder_roll: 0.1228, l_elbow: 0.2931, r_shoulder_pitch: -0.0288, r_shoulder_roll: -0.1797, r_elbow: 0.3463, l_hip_yaw: 0.0109,
    l_hip_roll: -0.0706, l_hip_pitch: 0.1876, l_knee: 0.6735, l_ankle_pitch: 0.4518, l_ankle_roll: 0.049, r_hip_yaw: 0.0084, r_hip_roll: 0.0034, r_hip_pitch: 0.3285, r_knee: 0.7551, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0251}
- beat: 12
  pose: {head_pan: 0.0059, head_tilt: -0.1533, l_shoulder_pitch: -0.0041, l_shoulder_roll: 0.1212, l_elbow: 0.2895, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.1797, r_elbow: 0.345, l_hip_yaw: 0.0072,
    l_hip_roll: -0.0724, l_hip_pitch: 0.1871, l_knee: 0.6728, l_ankle_pitch: 0.4511, l_ankle_roll: 0.0496, r_hip_yaw: 0.0046, r_hip_roll: 0.0016, r_hip_pitch: 0.3276, r_knee: 0.7564, r_ankle_pitch: 0.3943,
    r_ankle_roll: -0.0245}
- beat: 12.125
  pose: {head_pan: 0.0062, head_tilt: -0.1543, l_shoulder_pitch: -0.0025, l_shoulder_roll: 0.1197, l_elbow: 0.2882, r_shoulder_pitch: -0.0319, r_shoulder_roll: -0.1796, r_elbow: 0.3403, l_hip_yaw: 0.004,
    l_hip_roll: -0.0743, l_hip_pitch: 0.1865, l_knee: 0.6722, l_ankle_pitch: 0.4504, l_ankle_roll: 0.0503, r_hip_yaw: 0.0014, r_hip_roll: -0.0003, r_hip_pitch: 0.3268, r_knee: 0.7577, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0238}
- beat: 12.25
  pose: {head_pan: 0.007, head_tilt: -0.1555, l_shoulder_pitch: -0.0023, l_shoulder_roll: 0.1189, l_elbow: 0.2893, r_shoulder_pitch: -0.028, r_shoulder_roll: -0.1792, r_elbow: 0.3322, l_hip_yaw: 0.0016,
    l_hip_roll: -0.0762, l_hip_pitch: 0.1858, l_knee: 0.6714, l_ankle_pitch: 0.4498, l_ankle_roll: 0.0509, r_hip_yaw: -0.001, r_hip_roll: -0.0022, r_hip_pitch: 0.3263, r_knee: 0.7592, r_ankle_pitch: 0.3972,
    r_ankle_roll: -0.0232}
- beat: 12.375
  pose: {head_pan: 0.0083, head_tilt: -0.1572, l_shoulder_pitch: -0.0032, l_shoulder_roll: 0.1191, l_elbow: 0.2922, r_shoulder_pitch: -0.0235, r_shoulder_roll: -0.1786, r_elbow: 0.3236, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0782, l_hip_pitch: 0.1846, l_knee: 0.6705, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0515, r_hip_yaw: -0.0028, r_hip_roll: -0.0042, r_hip_pitch: 0.3257, r_knee: 0.761, r_ankle_pitch: 0.3988,
    r_ankle_roll: -0.0225}
- beat: 12.5
  pose: {head_pan: 0.0101, head_tilt: -0.1596, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.1204, l_elbow: 0.2963, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1778, r_elbow: 0.3159, l_hip_yaw: -0.0014,
    l_hip_roll: -0.0803, l_hip_pitch: 0.183, l_knee: 0.6695, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0522, r_hip_yaw: -0.0042, r_hip_roll: -0.0064, r_hip_pitch: 0.3251, r_knee: 0.763, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0218}
- beat: 12.625
  pose: {head_pan: 0.0119, head_tilt: -0.1622, l_shoulder_pitch: -0.0071, l_shoulder_roll: 0.1232, l_elbow: 0.3005, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.1776, r_elbow: 0.3103, l_hip_yaw: -0.0028,
    l_hip_roll: -0.0822, l_hip_pitch: 0.1814, l_knee: 0.6687, l_ankle_pitch: 0.4487, l_ankle_roll: 0.0527, r_hip_yaw: -0.0056, r_hip_roll: -0.0083, r_hip_pitch: 0.3242, r_knee: 0.7648, r_ankle_pitch: 0.4021,
    r_ankle_roll: -0.0213}
- beat: 12.75
  pose: {head_pan: 0.0134, head_tilt: -0.1646, l_shoulder_pitch: -0.0092, l_shoulder_roll: 0.1267, l_elbow: 0.3036, r_shoulder_pitch: -0.0158, r_shoulder_roll: -0.1785, r_elbow: 0.3071, l_hip_yaw: -0.0048,
    l_hip_roll: -0.0835, l_hip_pitch: 0.1803, l_knee: 0.6684, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0531, r_hip_yaw: -0.0078, r_hip_roll: -0.0096, r_hip_pitch: 0.3231, r_knee: 0.766, r_ankle_pitch: 0.4035,
    r_ankle_roll: -0.0209}
- beat: 12.875
  pose: {head_pan: 0.0145, head_tilt: -0.1663, l_shoulder_pitch: -0.0111, l_shoulder_roll: 0.1306, l_elbow: 0.305, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.1798, r_elbow: 0.3042, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0843, l_hip_pitch: 0.1796, l_knee: 0.6683, l_ankle_pitch: 0.4483, l_ankle_roll: 0.0533, r_hip_yaw: -0.0106, r_hip_roll: -0.0104, r_hip_pitch: 0.3217, r_knee: 0.7667, r_ankle_pitch: 0.4048,
    r_ankle_roll: -0.0207}
- beat: 13
  pose: {head_pan: 0.0157, head_tilt: -0.1671, l_shoulder_pitch: -0.0138, l_shoulder_roll: 0.1346, l_elbow: 0.3062, r_shoulder_pitch: -0.0157, r_shoulder_roll: -0.181, r_elbow: 0.2984, l_hip_yaw: -0.0106,
    l_hip_roll: -0.085, l_hip_pitch: 0.1792, l_knee: 0.6682, l_ankle_pitch: 0.4481, l_ankle_roll: 0.0535, r_hip_yaw: -0.0137, r_hip_roll: -0.0111, r_hip_pitch: 0.3205, r_knee: 0.7672, r_ankle_pitch: 0.406,
    r_ankle_roll: -0.0205}
- beat: 13.125
  pose: {head_pan: 0.0172, head_tilt: -0.1672, l_shoulder_pitch: -0.0188, l_shoulder_roll: 0.1388, l_elbow: 0.3094, r_shoulder_pitch: -0.0148, r_shoulder_roll: -0.1817, r_elbow: 0.2895, l_hip_yaw: -0.0129,
    l_hip_roll: -0.0857, l_hip_pitch: 0.1789, l_knee: 0.668, l_ankle_pitch: 0.448, l_ankle_roll: 0.0536, r_hip_yaw: -0.016, r_hip_roll: -0.0118, r_hip_pitch: 0.3197, r_knee: 0.7677, r_ankle_pitch: 0.407,
    r_ankle_roll: -0.0203}
- beat: 13.25
  pose: {head_pan: 0.0193, head_tilt: -0.1667, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.1427, l_elbow: 0.3149, r_shoulder_pitch: -0.013, r_shoulder_roll: -0.1827, r_elbow: 0.2804, l_hip_yaw: -0.0148,
    l_hip_roll: -0.0866, l_hip_pitch: 0.1787, l_knee: 0.6676, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0538, r_hip_yaw: -0.0178, r_hip_roll: -0.0127, r_hip_pitch: 0.3193, r_knee: 0.7684, r_ankle_pitch: 0.4079,
    r_ankle_roll: -0.0201}
- beat: 13.375
  pose: {head_pan: 0.0216, head_tilt: -0.1661, l_shoulder_pitch: -0.0311, l_shoulder_roll: 0.1455, l_elbow: 0.3214, r_shoulder_pitch: -0.0108, r_shoulder_roll: -0.1842, r_elbow: 0.2714, l_hip_yaw: -0.0175,
    l_hip_roll: -0.0876, l_hip_pitch: 0.1787, l_knee: 0.6672, l_ankle_pitch: 0.4471, l_ankle_roll: 0.0542, r_hip_yaw: -0.0206, r_hip_roll: -0.0138, r_hip_pitch: 0.3188, r_knee: 0.7689, r_ankle_pitch: 0.4089,
    r_ankle_roll: -0.0197}
- beat: 13.5
  pose: {head_pan: 0.0238, head_tilt: -0.1654, l_shoulder_pitch: -0.0361, l_shoulder_roll: 0.1465, l_elbow: 0.3294, r_shoulder_pitch: -0.0101, r_shoulder_roll: -0.1862, r_elbow: 0.2632, l_hip_yaw: -0.0228,
    l_hip_roll: -0.0884, l_hip_pitch: 0.1792, l_knee: 0.6673, l_ankle_pitch: 0.4465, l_ankle_roll: 0.0545, r_hip_yaw: -0.0259, r_hip_roll: -0.0147, r_hip_pitch: 0.3173, r_knee: 0.7691, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0193}
- beat: 13.625
  pose: {head_pan: 0.0252, head_tilt: -0.165, l_shoulder_pitch: -0.0416, l_shoulder_roll: 0.1457, l_elbow: 0.3405, r_shoulder_pitch: -0.0148, r_shoulder_roll: -0.189, r_elbow: 0.2605, l_hip_yaw: -0.0318,
    l_hip_roll: -0.088, l_hip_pitch: 0.1799, l_knee: 0.6688, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0545, r_hip_yaw: -0.035, r_hip_roll: -0.0144, r_hip_pitch: 0.3136, r_knee: 0.768, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.0192}
- beat: 13.75
  pose: {head_pan: 0.0253, head_tilt: -0.1651, l_shoulder_pitch: -0.048, l_shoulder_roll: 0.144, l_elbow: 0.3543, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.1925, r_elbow: 0.2643, l_hip_yaw: -0.0435,
    l_hip_roll: -0.0863, l_hip_pitch: 0.1808, l_knee: 0.6715, l_ankle_pitch: 0.4467, l_ankle_roll: 0.0541, r_hip_yaw: -0.0467, r_hip_roll: -0.0128, r_hip_pitch: 0.3078, r_knee: 0.7657, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0194}
- beat: 13.875
  pose: {head_pan: 0.0245, head_tilt: -0.1653, l_shoulder_pitch: -0.0542, l_shoulder_roll: 0.1424, l_elbow: 0.3683, r_shoulder_pitch: -0.035, r_shoulder_roll: -0.1948, r_elbow: 0.2675, l_hip_yaw: -0.0563,
    l_hip_roll: -0.0838, l_hip_pitch: 0.1823, l_knee: 0.6748, l_ankle_pitch: 0.4471, l_ankle_roll: 0.0535, r_hip_yaw: -0.0597, r_hip_roll: -0.0105, r_hip_pitch: 0.3016, r_knee: 0.7627, r_ankle_pitch: 0.4158,
    r_ankle_roll: -0.0198}
- beat: 14
  pose: {head_pan: 0.0232, head_tilt: -0.1646, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.1415, l_elbow: 0.3806, r_shoulder_pitch: -0.041, r_shoulder_roll: -0.1946, r_elbow: 0.2649, l_hip_yaw: -0.0693,
    l_hip_roll: -0.0812, l_hip_pitch: 0.1851, l_knee: 0.6779, l_ankle_pitch: 0.4469, l_ankle_roll: 0.0527, r_hip_yaw: -0.0727, r_hip_roll: -0.0082, r_hip_pitch: 0.2966, r_knee: 0.7593, r_ankle_pitch: 0.4169,
    r_ankle_roll: -0.0203}
- beat: 14.125
  pose: {head_pan: 0.022, head_tilt: -0.1616, l_shoulder_pitch: -0.0652, l_shoulder_roll: 0.1409, l_elbow: 0.3906, r_shoulder_pitch: -0.0409, r_shoulder_roll: -0.1919, r_elbow: 0.2581, l_hip_yaw: -0.0815,
    l_hip_roll: -0.0788, l_hip_pitch: 0.1895, l_knee: 0.6803, l_ankle_pitch: 0.4457, l_ankle_roll: 0.0519, r_hip_yaw: -0.0848, r_hip_roll: -0.0061, r_hip_pitch: 0.2938, r_knee: 0.7558, r_ankle_pitch: 0.417,
    r_ankle_roll: -0.0208}
- beat: 14.25
  pose: {head_pan: 0.0208, head_tilt: -0.1573, l_shoulder_pitch: -0.0698, l_shoulder_roll: 0.1396, l_elbow: 0.3983, r_shoulder_pitch: -0.0366, r_shoulder_roll: -0.1888, r_elbow: 0.2523, l_hip_yaw: -0.092,
    l_hip_roll: -0.077, l_hip_pitch: 0.1943, l_knee: 0.6819, l_ankle_pitch: 0.444, l_ankle_roll: 0.0513, r_hip_yaw: -0.0951, r_hip_roll: -0.0046, r_hip_pitch: 0.2926, r_knee: 0.7527, r_ankle_pitch: 0.4167,
    r_ankle_roll: -0.0211}
- beat: 14.375
  pose: {head_pan: 0.0197, head_tilt: -0.1528, l_shoulder_pitch: -0.0732, l_shoulder_roll: 0.1378, l_elbow: 0.4045, r_shoulder_pitch: -0.0299, r_shoulder_roll: -0.1866, r_elbow: 0.2485, l_hip_yaw: -0.1004,
    l_hip_roll: -0.0762, l_hip_pitch: 0.1987, l_knee: 0.6826, l_ankle_pitch: 0.442, l_ankle_roll: 0.0511, r_hip_yaw: -0.1034, r_hip_roll: -0.0041, r_hip_pitch: 0.2927, r_knee: 0.7506, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.0211}
- beat: 14.5
  pose: {head_pan: 0.0187, head_tilt: -0.1489, l_shoulder_pitch: -0.0754, l_shoulder_roll: 0.1365, l_elbow: 0.4093, r_shoulder_pitch: -0.022, r_shoulder_roll: -0.1858, r_elbow: 0.2473, l_hip_yaw: -0.1073,
    l_hip_roll: -0.0764, l_hip_pitch: 0.2032, l_knee: 0.6823, l_ankle_pitch: 0.4394, l_ankle_roll: 0.0511, r_hip_yaw: -0.1101, r_hip_roll: -0.0046, r_hip_pitch: 0.2943, r_knee: 0.7494, r_ankle_pitch: 0.4155,
    r_ankle_roll: -0.0208}
- beat: 14.625
  pose: {head_pan: 0.0175, head_tilt: -0.1453, l_shoulder_pitch: -0.076, l_shoulder_roll: 0.1359, l_elbow: 0.4122, r_shoulder_pitch: -0.0137, r_shoulder_roll: -0.185, r_elbow: 0.2508, l_hip_yaw: -0.1134,
    l_hip_roll: -0.0771, l_hip_pitch: 0.2083, l_knee: 0.6813, l_ankle_pitch: 0.4362, l_ankle_roll: 0.0513, r_hip_yaw: -0.1161, r_hip_roll: -0.0056, r_hip_pitch: 0.2974, r_knee: 0.7485, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0203}
- beat: 14.75
  pose: {head_pan: 0.016, head_tilt: -0.1416, l_shoulder_pitch: -0.0749, l_shoulder_roll: 0.136, l_elbow: 0.4137, r_shoulder_pitch: -0.0043, r_shoulder_roll: -0.1826, r_elbow: 0.2578, l_hip_yaw: -0.1195,
    l_hip_roll: -0.0776, l_hip_pitch: 0.2139, l_knee: 0.6802, l_ankle_pitch: 0.4327, l_ankle_roll: 0.0513, r_hip_yaw: -0.1218, r_hip_roll: -0.0063, r_hip_pitch: 0.3009, r_knee: 0.7474, r_ankle_pitch: 0.413,
    r_ankle_roll: -0.02}
- beat: 14.875
  pose: {head_pan: 0.0142, head_tilt: -0.138, l_shoulder_pitch: -0.0721, l_shoulder_roll: 0.1379, l_elbow: 0.4153, r_shoulder_pitch: 0.0058, r_shoulder_roll: -0.1788, r_elbow: 0.2656, l_hip_yaw: -0.1253,
    l_hip_roll: -0.0773, l_hip_pitch: 0.2194, l_knee: 0.6796, l_ankle_pitch: 0.4295, l_ankle_roll: 0.051, r_hip_yaw: -0.1275, r_hip_roll: -0.0063, r_hip_pitch: 0.3039, r_knee: 0.7459, r_ankle_pitch: 0.4115,
    r_ankle_roll: -0.0201}
- beat: 15
  pose: {head_pan: 0.0125, head_tilt: -0.1353, l_shoulder_pitch: -0.0683, l_shoulder_roll: 0.142, l_elbow: 0.4165, r_shoulder_pitch: 0.0139, r_shoulder_roll: -0.1745, r_elbow: 0.274, l_hip_yaw: -0.1304,
    l_hip_roll: -0.0766, l_hip_pitch: 0.2237, l_knee: 0.6795, l_ankle_pitch: 0.4272, l_ankle_roll: 0.0505, r_hip_yaw: -0.1324, r_hip_roll: -0.0059, r_hip_pitch: 0.3059, r_knee: 0.7445, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.0203}
- beat: 15.125
  pose: {head_pan: 0.0114, head_tilt: -0.1344, l_shoulder_pitch: -0.0657, l_shoulder_roll: 0.1466, l_elbow: 0.4135, r_shoulder_pitch: 0.0171, r_shoulder_roll: -0.1697, r_elbow: 0.2826, l_hip_yaw: -0.1332,
    l_hip_roll: -0.0759, l_hip_pitch: 0.2257, l_knee: 0.6797, l_ankle_pitch: 0.4263, l_ankle_roll: 0.05, r_hip_yaw: -0.1351, r_hip_roll: -0.0053, r_hip_pitch: 0.3064, r_knee: 0.7437, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.0207}
- beat: 15.25
  pose: {head_pan: 0.0108, head_tilt: -0.1352, l_shoulder_pitch: -0.0653, l_shoulder_roll: 0.1488, l_elbow: 0.4045, r_shoulder_pitch: 0.0168, r_shoulder_roll: -0.1634, r_elbow: 0.2886, l_hip_yaw: -0.133,
    l_hip_roll: -0.0753, l_hip_pitch: 0.2255, l_knee: 0.68, l_ankle_pitch: 0.4266, l_ankle_roll: 0.0496, r_hip_yaw: -0.135, r_hip_roll: -0.0047, r_hip_pitch: 0.306, r_knee: 0.7435, r_ankle_pitch: 0.4097,
    r_ankle_roll: -0.021}
- beat: 15.375
  pose: {head_pan: 0.0107, head_tilt: -0.1363, l_shoulder_pitch: -0.0656, l_shoulder_roll: 0.149, l_elbow: 0.3914, r_shoulder_pitch: 0.016, r_shoulder_roll: -0.1556, r_elbow: 0.2906, l_hip_yaw: -0.1307,
    l_hip_roll: -0.0747, l_hip_pitch: 0.2246, l_knee: 0.6802, l_ankle_pitch: 0.4274, l_ankle_roll: 0.0493, r_hip_yaw: -0.1327, r_hip_roll: -0.0039, r_hip_pitch: 0.3058, r_knee: 0.7434, r_ankle_pitch: 0.4096,
    r_ankle_roll: -0.0215}
- beat: 15.5
  pose: {head_pan: 0.0109, head_tilt: -0.1366, l_shoulder_pitch: -0.0647, l_shoulder_roll: 0.1488, l_elbow: 0.3763, r_shoulder_pitch: 0.0161, r_shoulder_roll: -0.1475, r_elbow: 0.2912, l_hip_yaw: -0.127,
    l_hip_roll: -0.0735, l_hip_pitch: 0.2242, l_knee: 0.6805, l_ankle_pitch: 0.4283, l_ankle_roll: 0.0487, r_hip_yaw: -0.129, r_hip_roll: -0.0026, r_hip_pitch: 0.3063, r_knee: 0.743, r_ankle_pitch: 0.4087,
    r_ankle_roll: -0.0222}
- beat: 15.625
  pose: {head_pan: 0.0109, head_tilt: -0.1359, l_shoulder_pitch: -0.0633, l_shoulder_roll: 0.1491, l_elbow: 0.3627, r_shoulder_pitch: 0.0164, r_shoulder_roll: -0.1416, r_elbow: 0.2946, l_hip_yaw: -0.1221,
    l_hip_roll: -0.0717, l_hip_pitch: 0.2245, l_knee: 0.6809, l_ankle_pitch: 0.4291, l_ankle_roll: 0.0481, r_hip_yaw: -0.1241, r_hip_roll: -0.0005, r_hip_pitch: 0.3077, r_knee: 0.742, r_ankle_pitch: 0.407,
    r_ankle_roll: -0.0232}
- beat: 15.75
  pose: {head_pan: 0.0108, head_tilt: -0.1344, l_shoulder_pitch: -0.0642, l_shoulder_roll: 0.149, l_elbow: 0.3556, r_shoulder_pitch: 0.0163, r_shoulder_roll: -0.1388, r_elbow: 0.2994, l_hip_yaw: -0.1164,
    l_hip_roll: -0.0697, l_hip_pitch: 0.2249, l_knee: 0.6813, l_ankle_pitch: 0.43, l_ankle_roll: 0.0474, r_hip_yaw: -0.1183, r_hip_roll: 0.0017, r_hip_pitch: 0.3094, r_knee: 0.7407, r_ankle_pitch: 0.405,
    r_ankle_roll: -0.0241}
- beat: 15.875
  pose: {head_pan: 0.0109, head_tilt: -0.1329, l_shoulder_pitch: -0.0675, l_shoulder_roll: 0.1487, l_elbow: 0.3557, r_shoulder_pitch: 0.0161, r_shoulder_roll: -0.1381, r_elbow: 0.3015, l_hip_yaw: -0.1108,
    l_hip_roll: -0.0682, l_hip_pitch: 0.2251, l_knee: 0.6816, l_ankle_pitch: 0.4309, l_ankle_roll: 0.0469, r_hip_yaw: -0.1127, r_hip_roll: 0.0035, r_hip_pitch: 0.311, r_knee: 0.7398, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.0248}
- beat: 16
  pose: {head_pan: 0.011, head_tilt: -0.1316, l_shoulder_pitch: -0.0702, l_shoulder_roll: 0.1491, l_elbow: 0.3589, r_shoulder_pitch: 0.0154, r_shoulder_roll: -0.1386, r_elbow: 0.2993, l_hip_yaw: -0.1063,
    l_hip_roll: -0.0672, l_hip_pitch: 0.2246, l_knee: 0.6818, l_ankle_pitch: 0.4319, l_ankle_roll: 0.0467, r_hip_yaw: -0.1082, r_hip_roll: 0.0047, r_hip_pitch: 0.3118, r_knee: 0.7394, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0253}
