# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_117_120
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 117-120, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0033, head_tilt: -0.0387, l_shoulder_pitch: 0.4038, l_shoulder_roll: 0.0289, l_elbow: 1.4914, r_shoulder_pitch: 1.0827, r_shoulder_roll: 0.2, r_elbow: 0.7456, l_hip_yaw: -0.1217, l_hip_roll: 0.0882,
    l_hip_pitch: 0.9791, l_knee: 0.4531, l_ankle_pitch: -0.3647, l_ankle_roll: -0.0073, r_hip_yaw: -0.1047, r_hip_roll: 0.1914, r_hip_pitch: 0.0702, r_knee: 0.7384, r_ankle_pitch: 0.8319, r_ankle_roll: -0.1118}
- beat: 0.125
  pose: {head_pan: 0.0023, head_tilt: -0.0303, l_shoulder_pitch: 0.407, l_shoulder_roll: 0.0301, l_elbow: 1.5114, r_shoulder_pitch: 1.1006, r_shoulder_roll: 0.2, r_elbow: 0.7519, l_hip_yaw: -0.1136, l_hip_roll: 0.077,
    l_hip_pitch: 0.9724, l_knee: 0.456, l_ankle_pitch: -0.3594, l_ankle_roll: -0.0027, r_hip_yaw: -0.0969, r_hip_roll: 0.1809, r_hip_pitch: 0.066, r_knee: 0.7389, r_ankle_pitch: 0.8321, r_ankle_roll: -0.108}
- beat: 0.25
  pose: {head_pan: -0.004, head_tilt: -0.0237, l_shoulder_pitch: 0.4138, l_shoulder_roll: 0.0311, l_elbow: 1.5293, r_shoulder_pitch: 1.1185, r_shoulder_roll: 0.2, r_elbow: 0.7593, l_hip_yaw: -0.1087, l_hip_roll: 0.0664,
    l_hip_pitch: 0.9656, l_knee: 0.4597, l_ankle_pitch: -0.354, l_ankle_roll: 0.0015, r_hip_yaw: -0.0925, r_hip_roll: 0.171, r_hip_pitch: 0.0593, r_knee: 0.7386, r_ankle_pitch: 0.833, r_ankle_roll: -0.1044}
- beat: 0.375
  pose: {head_pan: -0.0149, head_tilt: -0.0208, l_shoulder_pitch: 0.4246, l_shoulder_roll: 0.0325, l_elbow: 1.5431, r_shoulder_pitch: 1.1346, r_shoulder_roll: 0.2, r_elbow: 0.7676, l_hip_yaw: -0.1082, l_hip_roll: 0.0615,
    l_hip_pitch: 0.9603, l_knee: 0.4655, l_ankle_pitch: -0.3485, l_ankle_roll: 0.0033, r_hip_yaw: -0.0926, r_hip_roll: 0.1664, r_hip_pitch: 0.0494, r_knee: 0.734, r_ankle_pitch: 0.8326, r_ankle_roll: -0.1028}
- beat: 0.5
  pose: {head_pan: -0.0288, head_tilt: -0.0232, l_shoulder_pitch: 0.4382, l_shoulder_roll: 0.036, l_elbow: 1.5507, r_shoulder_pitch: 1.1444, r_shoulder_roll: 0.2, r_elbow: 0.7747, l_hip_yaw: -0.112, l_hip_roll: 0.068,
    l_hip_pitch: 0.9591, l_knee: 0.4743, l_ankle_pitch: -0.3433, l_ankle_roll: 0.0006, r_hip_yaw: -0.0969, r_hip_roll: 0.1725, r_hip_pitch: 0.0366, r_knee: 0.7221, r_ankle_pitch: 0.8287, r_ankle_roll: -0.105}
- beat: 0.625
  pose: {head_pan: -0.0422, head_tilt: -0.0285, l_shoulder_pitch: 0.4479, l_shoulder_roll: 0.0421, l_elbow: 1.5558, r_shoulder_pitch: 1.1472, r_shoulder_roll: 0.2, r_elbow: 0.7771, l_hip_yaw: -0.1167, l_hip_roll: 0.0824,
    l_hip_pitch: 0.9614, l_knee: 0.4847, l_ankle_pitch: -0.3385, l_ankle_roll: -0.0052, r_hip_yaw: -0.1021, r_hip_roll: 0.186, r_hip_pitch: 0.0239, r_knee: 0.7059, r_ankle_pitch: 0.8221, r_ankle_roll: -0.1098}
- beat: 0.75
  pose: {head_pan: -0.052, head_tilt: -0.0353, l_shoulder_pitch: 0.447, l_shoulder_roll: 0.0496, l_elbow: 1.5603, r_shoulder_pitch: 1.1433, r_shoulder_roll: 0.2, r_elbow: 0.772, l_hip_yaw: -0.1196, l_hip_roll: 0.0973,
    l_hip_pitch: 0.9647, l_knee: 0.4947, l_ankle_pitch: -0.3339, l_ankle_roll: -0.0111, r_hip_yaw: -0.1053, r_hip_roll: 0.2001, r_hip_pitch: 0.0132, r_knee: 0.69, r_ankle_pitch: 0.815, r_ankle_roll: -0.1148}
- beat: 0.875
  pose: {head_pan: -0.0588, head_tilt: -0.0423, l_shoulder_pitch: 0.4377, l_shoulder_roll: 0.0543, l_elbow: 1.5635, r_shoulder_pitch: 1.1343, r_shoulder_roll: 0.2, r_elbow: 0.7671, l_hip_yaw: -0.1203, l_hip_roll: 0.1059,
    l_hip_pitch: 0.9661, l_knee: 0.5034, l_ankle_pitch: -0.3289, l_ankle_roll: -0.0144, r_hip_yaw: -0.1063, r_hip_roll: 0.2082, r_hip_pitch: 0.004, r_knee: 0.678, r_ankle_pitch: 0.8099, r_ankle_roll: -0.1176}
- beat: 1
  pose: {head_pan: -0.0643, head_tilt: -0.0507, l_shoulder_pitch: 0.4202, l_shoulder_roll: 0.0537, l_elbow: 1.5633, r_shoulder_pitch: 1.1189, r_shoulder_roll: 0.2, r_elbow: 0.7696, l_hip_yaw: -0.119, l_hip_roll: 0.1056,
    l_hip_pitch: 0.9639, l_knee: 0.512, l_ankle_pitch: -0.3223, l_ankle_roll: -0.0141, r_hip_yaw: -0.1054, r_hip_roll: 0.2079, r_hip_pitch: -0.006, r_knee: 0.6696, r_ankle_pitch: 0.8072, r_ankle_roll: -0.1173}
- beat: 1.125
  pose: {head_pan: -0.0697, head_tilt: -0.0616, l_shoulder_pitch: 0.398, l_shoulder_roll: 0.0506, l_elbow: 1.5603, r_shoulder_pitch: 1.102, r_shoulder_roll: 0.2, r_elbow: 0.7764, l_hip_yaw: -0.117, l_hip_roll: 0.1002,
    l_hip_pitch: 0.959, l_knee: 0.5222, l_ankle_pitch: -0.3134, l_ankle_roll: -0.0118, r_hip_yaw: -0.104, r_hip_roll: 0.203, r_hip_pitch: -0.0188, r_knee: 0.6617, r_ankle_pitch: 0.8058, r_ankle_roll: -0.1153}
- beat: 1.25
  pose: {head_pan: -0.0746, head_tilt: -0.0733, l_shoulder_pitch: 0.379, l_shoulder_roll: 0.0485, l_elbow: 1.5561, r_shoulder_pitch: 1.0921, r_shoulder_roll: 0.2, r_elbow: 0.782, l_hip_yaw: -0.1151, l_hip_roll: 0.092,
    l_hip_pitch: 0.9523, l_knee: 0.5337, l_ankle_pitch: -0.3032, l_ankle_roll: -0.0084, r_hip_yaw: -0.1029, r_hip_roll: 0.1953, r_hip_pitch: -0.0339, r_knee: 0.6542, r_ankle_pitch: 0.8054, r_ankle_roll: -0.1124}
- beat: 1.375
  pose: {head_pan: -0.0788, head_tilt: -0.0831, l_shoulder_pitch: 0.3728, l_shoulder_roll: 0.0486, l_elbow: 1.5516, r_shoulder_pitch: 1.0919, r_shoulder_roll: 0.2, r_elbow: 0.7849, l_hip_yaw: -0.1156, l_hip_roll: 0.0835,
    l_hip_pitch: 0.9454, l_knee: 0.5442, l_ankle_pitch: -0.2939, l_ankle_roll: -0.0052, r_hip_yaw: -0.1043, r_hip_roll: 0.1872, r_hip_pitch: -0.0492, r_knee: 0.6482, r_ankle_pitch: 0.8062, r_ankle_roll: -0.1095}
- beat: 1.5
  pose: {head_pan: -0.0815, head_tilt: -0.0894, l_shoulder_pitch: 0.3837, l_shoulder_roll: 0.051, l_elbow: 1.5471, r_shoulder_pitch: 1.0998, r_shoulder_roll: 0.2, r_elbow: 0.787, l_hip_yaw: -0.121, l_hip_roll: 0.0766,
    l_hip_pitch: 0.9394, l_knee: 0.5536, l_ankle_pitch: -0.2867, l_ankle_roll: -0.0028, r_hip_yaw: -0.1106, r_hip_roll: 0.1805, r_hip_pitch: -0.0645, r_knee: 0.6433, r_ankle_pitch: 0.8082, r_ankle_roll: -0.1073}
- beat: 1.625
  pose: {head_pan: -0.0824, head_tilt: -0.0926, l_shoulder_pitch: 0.4051, l_shoulder_roll: 0.057, l_elbow: 1.5442, r_shoulder_pitch: 1.1106, r_shoulder_roll: 0.2, r_elbow: 0.7897, l_hip_yaw: -0.1314, l_hip_roll: 0.0722,
    l_hip_pitch: 0.9345, l_knee: 0.5646, l_ankle_pitch: -0.2796, l_ankle_roll: -0.0017, r_hip_yaw: -0.1219, r_hip_roll: 0.176, r_hip_pitch: -0.0823, r_knee: 0.637, r_ankle_pitch: 0.8107, r_ankle_roll: -0.106}
- beat: 1.75
  pose: {head_pan: -0.0813, head_tilt: -0.0937, l_shoulder_pitch: 0.429, l_shoulder_roll: 0.0662, l_elbow: 1.5419, r_shoulder_pitch: 1.1205, r_shoulder_roll: 0.2, r_elbow: 0.7916, l_hip_yaw: -0.1456, l_hip_roll: 0.0696,
    l_hip_pitch: 0.9304, l_knee: 0.5797, l_ankle_pitch: -0.2707, l_ankle_roll: -0.0016, r_hip_yaw: -0.1372, r_hip_roll: 0.173, r_hip_pitch: -0.1046, r_knee: 0.6276, r_ankle_pitch: 0.8132, r_ankle_roll: -0.1053}
- beat: 1.875
  pose: {head_pan: -0.0773, head_tilt: -0.0941, l_shoulder_pitch: 0.4485, l_shoulder_roll: 0.0735, l_elbow: 1.538, r_shoulder_pitch: 1.1272, r_shoulder_roll: 0.2, r_elbow: 0.7906, l_hip_yaw: -0.1616, l_hip_roll: 0.0663,
    l_hip_pitch: 0.9261, l_knee: 0.598, l_ankle_pitch: -0.2599, l_ankle_roll: -0.0011, r_hip_yaw: -0.1545, r_hip_roll: 0.1691, r_hip_pitch: -0.1304, r_knee: 0.6166, r_ankle_pitch: 0.816, r_ankle_roll: -0.1043}
- beat: 2
  pose: {head_pan: -0.0707, head_tilt: -0.095, l_shoulder_pitch: 0.4601, l_shoulder_roll: 0.0735, l_elbow: 1.5332, r_shoulder_pitch: 1.1313, r_shoulder_roll: 0.1999, r_elbow: 0.7892, l_hip_yaw: -0.1766,
    l_hip_roll: 0.0602, l_hip_pitch: 0.9212, l_knee: 0.6164, l_ankle_pitch: -0.2486, l_ankle_roll: 0.0005, r_hip_yaw: -0.1708, r_hip_roll: 0.1626, r_hip_pitch: -0.1561, r_knee: 0.6066, r_ankle_pitch: 0.8195,
    r_ankle_roll: -0.1021}
- beat: 2.125
  pose: {head_pan: -0.0649, head_tilt: -0.0979, l_shoulder_pitch: 0.4686, l_shoulder_roll: 0.0667, l_elbow: 1.5267, r_shoulder_pitch: 1.1362, r_shoulder_roll: 0.1995, r_elbow: 0.7891, l_hip_yaw: -0.1876,
    l_hip_roll: 0.0529, l_hip_pitch: 0.9162, l_knee: 0.6326, l_ankle_pitch: -0.2382, l_ankle_roll: 0.0028, r_hip_yaw: -0.1829, r_hip_roll: 0.1551, r_hip_pitch: -0.178, r_knee: 0.5989, r_ankle_pitch: 0.8228,
    r_ankle_roll: -0.0994}
- beat: 2.25
  pose: {head_pan: -0.0634, head_tilt: -0.1034, l_shoulder_pitch: 0.4841, l_shoulder_roll: 0.0586, l_elbow: 1.5155, r_shoulder_pitch: 1.1462, r_shoulder_roll: 0.1978, r_elbow: 0.7851, l_hip_yaw: -0.1927,
    l_hip_roll: 0.0475, l_hip_pitch: 0.9117, l_knee: 0.6468, l_ankle_pitch: -0.2287, l_ankle_roll: 0.0048, r_hip_yaw: -0.189, r_hip_roll: 0.1496, r_hip_pitch: -0.1954, r_knee: 0.5927, r_ankle_pitch: 0.8247,
    r_ankle_roll: -0.0974}
- beat: 2.375
  pose: {head_pan: -0.0661, head_tilt: -0.112, l_shoulder_pitch: 0.5123, l_shoulder_roll: 0.0546, l_elbow: 1.5013, r_shoulder_pitch: 1.1649, r_shoulder_roll: 0.1957, r_elbow: 0.7731, l_hip_yaw: -0.1905,
    l_hip_roll: 0.0437, l_hip_pitch: 0.9073, l_knee: 0.6591, l_ankle_pitch: -0.2197, l_ankle_roll: 0.0063, r_hip_yaw: -0.1876, r_hip_roll: 0.1462, r_hip_pitch: -0.2081, r_knee: 0.5881, r_ankle_pitch: 0.8249,
    r_ankle_roll: -0.0962}
- beat: 2.5
  pose: {head_pan: -0.0698, head_tilt: -0.1221, l_shoulder_pitch: 0.5502, l_shoulder_roll: 0.0584, l_elbow: 1.4937, r_shoulder_pitch: 1.1969, r_shoulder_roll: 0.196, r_elbow: 0.7592, l_hip_yaw: -0.1799,
    l_hip_roll: 0.0384, l_hip_pitch: 0.901, l_knee: 0.6679, l_ankle_pitch: -0.2114, l_ankle_roll: 0.0085, r_hip_yaw: -0.1777, r_hip_roll: 0.1417, r_hip_pitch: -0.216, r_knee: 0.5864, r_ankle_pitch: 0.8243,
    r_ankle_roll: -0.0948}
- beat: 2.625
  pose: {head_pan: -0.0732, head_tilt: -0.1329, l_shoulder_pitch: 0.6007, l_shoulder_roll: 0.072, l_elbow: 1.4991, r_shoulder_pitch: 1.2479, r_shoulder_roll: 0.1983, r_elbow: 0.7518, l_hip_yaw: -0.1598,
    l_hip_roll: 0.0303, l_hip_pitch: 0.8921, l_knee: 0.6721, l_ankle_pitch: -0.2037, l_ankle_roll: 0.012, r_hip_yaw: -0.1581, r_hip_roll: 0.135, r_hip_pitch: -0.2185, r_knee: 0.588, r_ankle_pitch: 0.8229,
    r_ankle_roll: -0.0927}
- beat: 2.75
  pose: {head_pan: -0.0765, head_tilt: -0.1443, l_shoulder_pitch: 0.6642, l_shoulder_roll: 0.0909, l_elbow: 1.511, r_shoulder_pitch: 1.3106, r_shoulder_roll: 0.1997, r_elbow: 0.7501, l_hip_yaw: -0.1351,
    l_hip_roll: 0.0215, l_hip_pitch: 0.8822, l_knee: 0.674, l_ankle_pitch: -0.1966, l_ankle_roll: 0.0158, r_hip_yaw: -0.1338, r_hip_roll: 0.1276, r_hip_pitch: -0.218, r_knee: 0.5913, r_ankle_pitch: 0.821,
    r_ankle_roll: -0.0902}
- beat: 2.875
  pose: {head_pan: -0.0804, head_tilt: -0.1569, l_shoulder_pitch: 0.7363, l_shoulder_roll: 0.1101, l_elbow: 1.5232, r_shoulder_pitch: 1.3783, r_shoulder_roll: 0.2, r_elbow: 0.7475, l_hip_yaw: -0.1081, l_hip_roll: 0.013,
    l_hip_pitch: 0.8724, l_knee: 0.673, l_ankle_pitch: -0.1909, l_ankle_roll: 0.0196, r_hip_yaw: -0.1072, r_hip_roll: 0.1203, r_hip_pitch: -0.2142, r_knee: 0.5961, r_ankle_pitch: 0.8189, r_ankle_roll: -0.0876}
- beat: 3
  pose: {head_pan: -0.0848, head_tilt: -0.1701, l_shoulder_pitch: 0.803, l_shoulder_roll: 0.1248, l_elbow: 1.5344, r_shoulder_pitch: 1.4441, r_shoulder_roll: 0.2, r_elbow: 0.7396, l_hip_yaw: -0.0804, l_hip_roll: 0.0036,
    l_hip_pitch: 0.8628, l_knee: 0.6678, l_ankle_pitch: -0.1877, l_ankle_roll: 0.0238, r_hip_yaw: -0.0796, r_hip_roll: 0.1118, r_hip_pitch: -0.2066, r_knee: 0.603, r_ankle_pitch: 0.817, r_ankle_roll: -0.0843}
- beat: 3.125
  pose: {head_pan: -0.089, head_tilt: -0.1815, l_shoulder_pitch: 0.8504, l_shoulder_roll: 0.1331, l_elbow: 1.5504, r_shoulder_pitch: 1.5023, r_shoulder_roll: 0.2, r_elbow: 0.731, l_hip_yaw: -0.0524, l_hip_roll: -0.0075,
    l_hip_pitch: 0.8541, l_knee: 0.6553, l_ankle_pitch: -0.189, l_ankle_roll: 0.0288, r_hip_yaw: -0.0513, r_hip_roll: 0.1013, r_hip_pitch: -0.1919, r_knee: 0.614, r_ankle_pitch: 0.8158, r_ankle_roll: -0.08}
- beat: 3.25
  pose: {head_pan: -0.0919, head_tilt: -0.1891, l_shoulder_pitch: 0.8774, l_shoulder_roll: 0.1392, l_elbow: 1.5735, r_shoulder_pitch: 1.5475, r_shoulder_roll: 0.2, r_elbow: 0.7317, l_hip_yaw: -0.0258, l_hip_roll: -0.0188,
    l_hip_pitch: 0.8479, l_knee: 0.6359, l_ankle_pitch: -0.1955, l_ankle_roll: 0.0337, r_hip_yaw: -0.024, r_hip_roll: 0.0902, r_hip_pitch: -0.1697, r_knee: 0.6289, r_ankle_pitch: 0.8151, r_ankle_roll: -0.0753}
- beat: 3.375
  pose: {head_pan: -0.0921, head_tilt: -0.1923, l_shoulder_pitch: 0.8806, l_shoulder_roll: 0.1473, l_elbow: 1.6014, r_shoulder_pitch: 1.5711, r_shoulder_roll: 0.2, r_elbow: 0.7442, l_hip_yaw: -0.002, l_hip_roll: -0.0286,
    l_hip_pitch: 0.8457, l_knee: 0.6102, l_ankle_pitch: -0.2076, l_ankle_roll: 0.0379, r_hip_yaw: 0.0011, r_hip_roll: 0.0802, r_hip_pitch: -0.1391, r_knee: 0.6479, r_ankle_pitch: 0.815, r_ankle_roll: -0.071}
- beat: 3.5
  pose: {head_pan: -0.0898, head_tilt: -0.1932, l_shoulder_pitch: 0.8683, l_shoulder_roll: 0.159, l_elbow: 1.6281, r_shoulder_pitch: 1.5782, r_shoulder_roll: 0.2, r_elbow: 0.7579, l_hip_yaw: 0.02, l_hip_roll: -0.035,
    l_hip_pitch: 0.8478, l_knee: 0.5827, l_ankle_pitch: -0.2226, l_ankle_roll: 0.0406, r_hip_yaw: 0.0246, r_hip_roll: 0.0735, r_hip_pitch: -0.1033, r_knee: 0.6688, r_ankle_pitch: 0.8146, r_ankle_roll: -0.0679}
- beat: 3.625
  pose: {head_pan: -0.0872, head_tilt: -0.1923, l_shoulder_pitch: 0.8504, l_shoulder_roll: 0.1704, l_elbow: 1.6479, r_shoulder_pitch: 1.5748, r_shoulder_roll: 0.2, r_elbow: 0.7665, l_hip_yaw: 0.0391, l_hip_roll: -0.0342,
    l_hip_pitch: 0.8547, l_knee: 0.5588, l_ankle_pitch: -0.2377, l_ankle_roll: 0.0406, r_hip_yaw: 0.0454, r_hip_roll: 0.0736, r_hip_pitch: -0.0672, r_knee: 0.6868, r_ankle_pitch: 0.8123, r_ankle_roll: -0.0674}
- beat: 3.75
  pose: {head_pan: -0.0867, head_tilt: -0.1904, l_shoulder_pitch: 0.8325, l_shoulder_roll: 0.1747, l_elbow: 1.6595, r_shoulder_pitch: 1.5656, r_shoulder_roll: 0.2, r_elbow: 0.7712, l_hip_yaw: 0.0547, l_hip_roll: -0.0268,
    l_hip_pitch: 0.8641, l_knee: 0.5427, l_ankle_pitch: -0.2493, l_ankle_roll: 0.0381, r_hip_yaw: 0.0624, r_hip_roll: 0.0804, r_hip_pitch: -0.0377, r_knee: 0.6978, r_ankle_pitch: 0.8078, r_ankle_roll: -0.0694}
- beat: 3.875
  pose: {head_pan: -0.0889, head_tilt: -0.1879, l_shoulder_pitch: 0.8143, l_shoulder_roll: 0.17, l_elbow: 1.665, r_shoulder_pitch: 1.5539, r_shoulder_roll: 0.2, r_elbow: 0.773, l_hip_yaw: 0.0675, l_hip_roll: -0.0166,
    l_hip_pitch: 0.8724, l_knee: 0.5356, l_ankle_pitch: -0.2553, l_ankle_roll: 0.0346, r_hip_yaw: 0.0762, r_hip_roll: 0.0899, r_hip_pitch: -0.0191, r_knee: 0.7009, r_ankle_pitch: 0.8017, r_ankle_roll: -0.0723}
- beat: 4
  pose: {head_pan: -0.0928, head_tilt: -0.1856, l_shoulder_pitch: 0.7993, l_shoulder_roll: 0.1621, l_elbow: 1.6651, r_shoulder_pitch: 1.5424, r_shoulder_roll: 0.2, r_elbow: 0.7719, l_hip_yaw: 0.0786, l_hip_roll: -0.007,
    l_hip_pitch: 0.8779, l_knee: 0.535, l_ankle_pitch: -0.2565, l_ankle_roll: 0.0313, r_hip_yaw: 0.0878, r_hip_roll: 0.0989, r_hip_pitch: -0.0099, r_knee: 0.6987, r_ankle_pitch: 0.7955, r_ankle_roll: -0.075}
- beat: 4.125
  pose: {head_pan: -0.0971, head_tilt: -0.1849, l_shoulder_pitch: 0.7916, l_shoulder_roll: 0.1568, l_elbow: 1.6609, r_shoulder_pitch: 1.5324, r_shoulder_roll: 0.2, r_elbow: 0.7679, l_hip_yaw: 0.0873, l_hip_roll: 0.0004,
    l_hip_pitch: 0.8801, l_knee: 0.539, l_ankle_pitch: -0.2538, l_ankle_roll: 0.0287, r_hip_yaw: 0.0966, r_hip_roll: 0.1057, r_hip_pitch: -0.009, r_knee: 0.6933, r_ankle_pitch: 0.7901, r_ankle_roll: -0.077}
- beat: 4.25
  pose: {head_pan: -0.1003, head_tilt: -0.1861, l_shoulder_pitch: 0.7903, l_shoulder_roll: 0.1561, l_elbow: 1.6581, r_shoulder_pitch: 1.5262, r_shoulder_roll: 0.2, r_elbow: 0.7635, l_hip_yaw: 0.093, l_hip_roll: 0.0038,
    l_hip_pitch: 0.8788, l_knee: 0.546, l_ankle_pitch: -0.2483, l_ankle_roll: 0.0275, r_hip_yaw: 0.1019, r_hip_roll: 0.1088, r_hip_pitch: -0.0149, r_knee: 0.6869, r_ankle_pitch: 0.7868, r_ankle_roll: -0.0779}
- beat: 4.375
  pose: {head_pan: -0.1018, head_tilt: -0.1873, l_shoulder_pitch: 0.7909, l_shoulder_roll: 0.1581, l_elbow: 1.6636, r_shoulder_pitch: 1.5253, r_shoulder_roll: 0.2, r_elbow: 0.7636, l_hip_yaw: 0.0962, l_hip_roll: 0.0018,
    l_hip_pitch: 0.8747, l_knee: 0.5522, l_ankle_pitch: -0.2425, l_ankle_roll: 0.0283, r_hip_yaw: 0.1047, r_hip_roll: 0.1067, r_hip_pitch: -0.023, r_knee: 0.6827, r_ankle_pitch: 0.7862, r_ankle_roll: -0.077}
- beat: 4.5
  pose: {head_pan: -0.1022, head_tilt: -0.1871, l_shoulder_pitch: 0.7883, l_shoulder_roll: 0.1607, l_elbow: 1.6806, r_shoulder_pitch: 1.5293, r_shoulder_roll: 0.2, r_elbow: 0.7705, l_hip_yaw: 0.0982, l_hip_roll: -0.0059,
    l_hip_pitch: 0.8691, l_knee: 0.5546, l_ankle_pitch: -0.2384, l_ankle_roll: 0.0312, r_hip_yaw: 0.1062, r_hip_roll: 0.0991, r_hip_pitch: -0.0289, r_knee: 0.683, r_ankle_pitch: 0.7884, r_ankle_roll: -0.0742}
- beat: 4.625
  pose: {head_pan: -0.1029, head_tilt: -0.1859, l_shoulder_pitch: 0.7805, l_shoulder_roll: 0.163, l_elbow: 1.7053, r_shoulder_pitch: 1.5349, r_shoulder_roll: 0.2, r_elbow: 0.7814, l_hip_yaw: 0.099, l_hip_roll: -0.0157,
    l_hip_pitch: 0.8637, l_knee: 0.5544, l_ankle_pitch: -0.236, l_ankle_roll: 0.0348, r_hip_yaw: 0.1067, r_hip_roll: 0.0895, r_hip_pitch: -0.0324, r_knee: 0.6859, r_ankle_pitch: 0.7918, r_ankle_roll: -0.0707}
- beat: 4.75
  pose: {head_pan: -0.105, head_tilt: -0.1844, l_shoulder_pitch: 0.7704, l_shoulder_roll: 0.1653, l_elbow: 1.7314, r_shoulder_pitch: 1.5388, r_shoulder_roll: 0.2, r_elbow: 0.793, l_hip_yaw: 0.0965, l_hip_roll: -0.022,
    l_hip_pitch: 0.8613, l_knee: 0.5529, l_ankle_pitch: -0.2361, l_ankle_roll: 0.0372, r_hip_yaw: 0.1041, r_hip_roll: 0.0834, r_hip_pitch: -0.0337, r_knee: 0.6886, r_ankle_pitch: 0.7948, r_ankle_roll: -0.0685}
- beat: 4.875
  pose: {head_pan: -0.108, head_tilt: -0.1824, l_shoulder_pitch: 0.7642, l_shoulder_roll: 0.1696, l_elbow: 1.7533, r_shoulder_pitch: 1.5418, r_shoulder_roll: 0.2, r_elbow: 0.8033, l_hip_yaw: 0.0884, l_hip_roll: -0.0217,
    l_hip_pitch: 0.8638, l_knee: 0.5495, l_ankle_pitch: -0.2399, l_ankle_roll: 0.0369, r_hip_yaw: 0.0963, r_hip_roll: 0.084, r_hip_pitch: -0.0315, r_knee: 0.6906, r_ankle_pitch: 0.7968, r_ankle_roll: -0.0692}
- beat: 5
  pose: {head_pan: -0.1106, head_tilt: -0.1789, l_shoulder_pitch: 0.7668, l_shoulder_roll: 0.1788, l_elbow: 1.7693, r_shoulder_pitch: 1.5486, r_shoulder_roll: 0.2, r_elbow: 0.8129, l_hip_yaw: 0.0717, l_hip_roll: -0.013,
    l_hip_pitch: 0.8734, l_knee: 0.5419, l_ankle_pitch: -0.2501, l_ankle_roll: 0.0333, r_hip_yaw: 0.0804, r_hip_roll: 0.0932, r_hip_pitch: -0.0233, r_knee: 0.6932, r_ankle_pitch: 0.7982, r_ankle_roll: -0.0733}
- beat: 5.125
  pose: {head_pan: -0.1122, head_tilt: -0.1739, l_shoulder_pitch: 0.7745, l_shoulder_roll: 0.1905, l_elbow: 1.7828, r_shoulder_pitch: 1.5588, r_shoulder_roll: 0.2, r_elbow: 0.8247, l_hip_yaw: 0.048, l_hip_roll: -0.0005,
    l_hip_pitch: 0.8867, l_knee: 0.5308, l_ankle_pitch: -0.2649, l_ankle_roll: 0.028, r_hip_yaw: 0.0578, r_hip_roll: 0.1062, r_hip_pitch: -0.0115, r_knee: 0.6976, r_ankle_pitch: 0.8006, r_ankle_roll: -0.0792}
- beat: 5.25
  pose: {head_pan: -0.1121, head_tilt: -0.1686, l_shoulder_pitch: 0.781, l_shoulder_roll: 0.1989, l_elbow: 1.7937, r_shoulder_pitch: 1.5671, r_shoulder_roll: 0.2, r_elbow: 0.8377, l_hip_yaw: 0.0173, l_hip_roll: 0.011,
    l_hip_pitch: 0.9006, l_knee: 0.5168, l_ankle_pitch: -0.2826, l_ankle_roll: 0.0229, r_hip_yaw: 0.0282, r_hip_roll: 0.1181, r_hip_pitch: 0.0011, r_knee: 0.7055, r_ankle_pitch: 0.8063, r_ankle_roll: -0.0848}
- beat: 5.375
  pose: {head_pan: -0.1107, head_tilt: -0.1644, l_shoulder_pitch: 0.7803, l_shoulder_roll: 0.2017, l_elbow: 1.7999, r_shoulder_pitch: 1.5679, r_shoulder_roll: 0.2, r_elbow: 0.8479, l_hip_yaw: -0.0177, l_hip_roll: 0.0188,
    l_hip_pitch: 0.9122, l_knee: 0.5033, l_ankle_pitch: -0.2995, l_ankle_roll: 0.0191, r_hip_yaw: -0.0058, r_hip_roll: 0.1262, r_hip_pitch: 0.01, r_knee: 0.7148, r_ankle_pitch: 0.815, r_ankle_roll: -0.0889}
- beat: 5.5
  pose: {head_pan: -0.108, head_tilt: -0.1625, l_shoulder_pitch: 0.7694, l_shoulder_roll: 0.1997, l_elbow: 1.798, r_shoulder_pitch: 1.5586, r_shoulder_roll: 0.2, r_elbow: 0.8498, l_hip_yaw: -0.0556, l_hip_roll: 0.0222,
    l_hip_pitch: 0.9186, l_knee: 0.4958, l_ankle_pitch: -0.3111, l_ankle_roll: 0.0168, r_hip_yaw: -0.0435, r_hip_roll: 0.1294, r_hip_pitch: 0.0077, r_knee: 0.7204, r_ankle_pitch: 0.8253, r_ankle_roll: -0.0911}
- beat: 5.625
  pose: {head_pan: -0.1045, head_tilt: -0.1605, l_shoulder_pitch: 0.7564, l_shoulder_roll: 0.1974, l_elbow: 1.7911, r_shoulder_pitch: 1.5467, r_shoulder_roll: 0.2, r_elbow: 0.8451, l_hip_yaw: -0.0937, l_hip_roll: 0.0224,
    l_hip_pitch: 0.9206, l_knee: 0.4949, l_ankle_pitch: -0.3168, l_ankle_roll: 0.0155, r_hip_yaw: -0.0819, r_hip_roll: 0.129, r_hip_pitch: -0.005, r_knee: 0.7204, r_ankle_pitch: 0.8352, r_ankle_roll: -0.0918}
- beat: 5.75
  pose: {head_pan: -0.1012, head_tilt: -0.1566, l_shoulder_pitch: 0.7513, l_shoulder_roll: 0.1978, l_elbow: 1.7857, r_shoulder_pitch: 1.5397, r_shoulder_roll: 0.2, r_elbow: 0.8401, l_hip_yaw: -0.1283, l_hip_roll: 0.0201,
    l_hip_pitch: 0.9196, l_knee: 0.4984, l_ankle_pitch: -0.3182, l_ankle_roll: 0.0151, r_hip_yaw: -0.1173, r_hip_roll: 0.1259, r_hip_pitch: -0.0236, r_knee: 0.7164, r_ankle_pitch: 0.8438, r_ankle_roll: -0.0912}
- beat: 5.875
  pose: {head_pan: -0.0986, head_tilt: -0.1522, l_shoulder_pitch: 0.7546, l_shoulder_roll: 0.1998, l_elbow: 1.7863, r_shoulder_pitch: 1.5403, r_shoulder_roll: 0.2, r_elbow: 0.8399, l_hip_yaw: -0.1577, l_hip_roll: 0.0166,
    l_hip_pitch: 0.9176, l_knee: 0.5025, l_ankle_pitch: -0.3181, l_ankle_roll: 0.0153, r_hip_yaw: -0.1474, r_hip_roll: 0.1212, r_hip_pitch: -0.0415, r_knee: 0.7118, r_ankle_pitch: 0.851, r_ankle_roll: -0.0899}
- beat: 6
  pose: {head_pan: -0.0968, head_tilt: -0.1491, l_shoulder_pitch: 0.7627, l_shoulder_roll: 0.2013, l_elbow: 1.7931, r_shoulder_pitch: 1.5479, r_shoulder_roll: 0.2, r_elbow: 0.8444, l_hip_yaw: -0.1819, l_hip_roll: 0.0128,
    l_hip_pitch: 0.9162, l_knee: 0.505, l_ankle_pitch: -0.3187, l_ankle_roll: 0.0157, r_hip_yaw: -0.1722, r_hip_roll: 0.1163, r_hip_pitch: -0.0551, r_knee: 0.7091, r_ankle_pitch: 0.8573, r_ankle_roll: -0.0882}
- beat: 6.125
  pose: {head_pan: -0.0953, head_tilt: -0.1466, l_shoulder_pitch: 0.7714, l_shoulder_roll: 0.2011, l_elbow: 1.8015, r_shoulder_pitch: 1.5571, r_shoulder_roll: 0.2, r_elbow: 0.8494, l_hip_yaw: -0.2035, l_hip_roll: 0.0102,
    l_hip_pitch: 0.9163, l_knee: 0.5049, l_ankle_pitch: -0.3211, l_ankle_roll: 0.0157, r_hip_yaw: -0.1942, r_hip_roll: 0.1124, r_hip_pitch: -0.0638, r_knee: 0.7087, r_ankle_pitch: 0.8633, r_ankle_roll: -0.0869}
- beat: 6.25
  pose: {head_pan: -0.0934, head_tilt: -0.1437, l_shoulder_pitch: 0.777, l_shoulder_roll: 0.2004, l_elbow: 1.8071, r_shoulder_pitch: 1.5624, r_shoulder_roll: 0.2, r_elbow: 0.8505, l_hip_yaw: -0.2231, l_hip_roll: 0.0109,
    l_hip_pitch: 0.9183, l_knee: 0.5026, l_ankle_pitch: -0.3255, l_ankle_roll: 0.0145, r_hip_yaw: -0.214, r_hip_roll: 0.1117, r_hip_pitch: -0.0678, r_knee: 0.7099, r_ankle_pitch: 0.8685, r_ankle_roll: -0.0866}
- beat: 6.375
  pose: {head_pan: -0.0912, head_tilt: -0.1411, l_shoulder_pitch: 0.7753, l_shoulder_roll: 0.2025, l_elbow: 1.8119, r_shoulder_pitch: 1.5613, r_shoulder_roll: 0.2, r_elbow: 0.8497, l_hip_yaw: -0.2367, l_hip_roll: 0.0176,
    l_hip_pitch: 0.9229, l_knee: 0.5, l_ankle_pitch: -0.3303, l_ankle_roll: 0.0113, r_hip_yaw: -0.2275, r_hip_roll: 0.1171, r_hip_pitch: -0.0673, r_knee: 0.7102, r_ankle_pitch: 0.8706, r_ankle_roll: -0.0887}
- beat: 6.5
  pose: {head_pan: -0.0892, head_tilt: -0.1414, l_shoulder_pitch: 0.7646, l_shoulder_roll: 0.2071, l_elbow: 1.8198, r_shoulder_pitch: 1.5542, r_shoulder_roll: 0.2, r_elbow: 0.8529, l_hip_yaw: -0.2373, l_hip_roll: 0.0317,
    l_hip_pitch: 0.9292, l_knee: 0.5005, l_ankle_pitch: -0.3325, l_ankle_roll: 0.0057, r_hip_yaw: -0.2277, r_hip_roll: 0.1307, r_hip_pitch: -0.0637, r_knee: 0.7057, r_ankle_pitch: 0.8663, r_ankle_roll: -0.0938}
- beat: 6.625
  pose: {head_pan: -0.0882, head_tilt: -0.1472, l_shoulder_pitch: 0.7489, l_shoulder_roll: 0.2094, l_elbow: 1.8274, r_shoulder_pitch: 1.5452, r_shoulder_roll: 0.2, r_elbow: 0.8573, l_hip_yaw: -0.219, l_hip_roll: 0.0515,
    l_hip_pitch: 0.9358, l_knee: 0.5059, l_ankle_pitch: -0.3296, l_ankle_roll: -0.0011, r_hip_yaw: -0.2089, r_hip_roll: 0.1511, r_hip_pitch: -0.0578, r_knee: 0.695, r_ankle_pitch: 0.8541, r_ankle_roll: -0.1012}
- beat: 6.75
  pose: {head_pan: -0.089, head_tilt: -0.1574, l_shoulder_pitch: 0.7382, l_shoulder_roll: 0.2077, l_elbow: 1.8259, r_shoulder_pitch: 1.5392, r_shoulder_roll: 0.2, r_elbow: 0.8542, l_hip_yaw: -0.1835, l_hip_roll: 0.0707,
    l_hip_pitch: 0.9406, l_knee: 0.5147, l_ankle_pitch: -0.3221, l_ankle_roll: -0.0069, r_hip_yaw: -0.1728, r_hip_roll: 0.1717, r_hip_pitch: -0.0498, r_knee: 0.6819, r_ankle_pitch: 0.8368, r_ankle_roll: -0.1084}
- beat: 6.875
  pose: {head_pan: -0.0914, head_tilt: -0.1681, l_shoulder_pitch: 0.7435, l_shoulder_roll: 0.2041, l_elbow: 1.8091, r_shoulder_pitch: 1.5392, r_shoulder_roll: 0.2, r_elbow: 0.8411, l_hip_yaw: -0.1344, l_hip_roll: 0.0834,
    l_hip_pitch: 0.9419, l_knee: 0.5239, l_ankle_pitch: -0.3116, l_ankle_roll: -0.0098, r_hip_yaw: -0.1233, r_hip_roll: 0.186, r_hip_pitch: -0.0391, r_knee: 0.6711, r_ankle_pitch: 0.818, r_ankle_roll: -0.113}
- beat: 7
  pose: {head_pan: -0.0938, head_tilt: -0.1767, l_shoulder_pitch: 0.7647, l_shoulder_roll: 0.1999, l_elbow: 1.7824, r_shoulder_pitch: 1.5443, r_shoulder_roll: 0.2, r_elbow: 0.8272, l_hip_yaw: -0.0805, l_hip_roll: 0.0874,
    l_hip_pitch: 0.9395, l_knee: 0.5302, l_ankle_pitch: -0.301, l_ankle_roll: -0.0094, r_hip_yaw: -0.0691, r_hip_roll: 0.1914, r_hip_pitch: -0.0258, r_knee: 0.6659, r_ankle_pitch: 0.8016, r_ankle_roll: -0.1139}
- beat: 7.125
  pose: {head_pan: -0.0943, head_tilt: -0.183, l_shoulder_pitch: 0.7948, l_shoulder_roll: 0.1944, l_elbow: 1.7549, r_shoulder_pitch: 1.5542, r_shoulder_roll: 0.2, r_elbow: 0.8208, l_hip_yaw: -0.0281, l_hip_roll: 0.0806,
    l_hip_pitch: 0.9326, l_knee: 0.5332, l_ankle_pitch: -0.2908, l_ankle_roll: -0.0051, r_hip_yaw: -0.0165, r_hip_roll: 0.1853, r_hip_pitch: -0.0128, r_knee: 0.6672, r_ankle_pitch: 0.7901, r_ankle_roll: -0.1104}
- beat: 7.25
  pose: {head_pan: -0.0932, head_tilt: -0.1874, l_shoulder_pitch: 0.8247, l_shoulder_roll: 0.1885, l_elbow: 1.7347, r_shoulder_pitch: 1.5687, r_shoulder_roll: 0.2, r_elbow: 0.8218, l_hip_yaw: 0.0195, l_hip_roll: 0.0665,
    l_hip_pitch: 0.9224, l_knee: 0.5349, l_ankle_pitch: -0.2804, l_ankle_roll: 0.0017, r_hip_yaw: 0.0309, r_hip_roll: 0.1714, r_hip_pitch: -0.0027, r_knee: 0.6717, r_ankle_pitch: 0.7827, r_ankle_roll: -0.1039}
- beat: 7.375
  pose: {head_pan: -0.0909, head_tilt: -0.1887, l_shoulder_pitch: 0.8491, l_shoulder_roll: 0.1848, l_elbow: 1.7268, r_shoulder_pitch: 1.5881, r_shoulder_roll: 0.2, r_elbow: 0.8259, l_hip_yaw: 0.0595, l_hip_roll: 0.0462,
    l_hip_pitch: 0.9095, l_knee: 0.5348, l_ankle_pitch: -0.2708, l_ankle_roll: 0.0103, r_hip_yaw: 0.0706, r_hip_roll: 0.1509, r_hip_pitch: 0.0045, r_knee: 0.6795, r_ankle_pitch: 0.78, r_ankle_roll: -0.095}
- beat: 7.5
  pose: {head_pan: -0.0885, head_tilt: -0.1879, l_shoulder_pitch: 0.8663, l_shoulder_roll: 0.1846, l_elbow: 1.7267, r_shoulder_pitch: 1.6069, r_shoulder_roll: 0.2, r_elbow: 0.8288, l_hip_yaw: 0.0926, l_hip_roll: 0.0235,
    l_hip_pitch: 0.896, l_knee: 0.5332, l_ankle_pitch: -0.2626, l_ankle_roll: 0.0195, r_hip_yaw: 0.1032, r_hip_roll: 0.1277, r_hip_pitch: 0.0098, r_knee: 0.6893, r_ankle_pitch: 0.7805, r_ankle_roll: -0.0852}
- beat: 7.625
  pose: {head_pan: -0.0868, head_tilt: -0.1859, l_shoulder_pitch: 0.8735, l_shoulder_roll: 0.1882, l_elbow: 1.7305, r_shoulder_pitch: 1.6178, r_shoulder_roll: 0.2, r_elbow: 0.8305, l_hip_yaw: 0.117, l_hip_roll: 0.0016,
    l_hip_pitch: 0.8827, l_knee: 0.532, l_ankle_pitch: -0.2552, l_ankle_roll: 0.028, r_hip_yaw: 0.1269, r_hip_roll: 0.1051, r_hip_pitch: 0.0113, r_knee: 0.6985, r_ankle_pitch: 0.7831, r_ankle_roll: -0.076}
- beat: 7.75
  pose: {head_pan: -0.0862, head_tilt: -0.1835, l_shoulder_pitch: 0.8731, l_shoulder_roll: 0.1937, l_elbow: 1.7338, r_shoulder_pitch: 1.619, r_shoulder_roll: 0.2, r_elbow: 0.8319, l_hip_yaw: 0.135, l_hip_roll: -0.017,
    l_hip_pitch: 0.8702, l_knee: 0.5336, l_ankle_pitch: -0.2472, l_ankle_roll: 0.0351, r_hip_yaw: 0.1443, r_hip_roll: 0.0859, r_hip_pitch: 0.0079, r_knee: 0.7042, r_ankle_pitch: 0.786, r_ankle_roll: -0.0682}
- beat: 7.875
  pose: {head_pan: -0.0868, head_tilt: -0.1819, l_shoulder_pitch: 0.8652, l_shoulder_roll: 0.1989, l_elbow: 1.7359, r_shoulder_pitch: 1.6102, r_shoulder_roll: 0.2, r_elbow: 0.8342, l_hip_yaw: 0.1483, l_hip_roll: -0.03,
    l_hip_pitch: 0.8593, l_knee: 0.5386, l_ankle_pitch: -0.2382, l_ankle_roll: 0.04, r_hip_yaw: 0.1567, r_hip_roll: 0.0723, r_hip_pitch: -0.0001, r_knee: 0.7051, r_ankle_pitch: 0.7877, r_ankle_roll: -0.0627}
- beat: 8
  pose: {head_pan: -0.0877, head_tilt: -0.182, l_shoulder_pitch: 0.8514, l_shoulder_roll: 0.2008, l_elbow: 1.7376, r_shoulder_pitch: 1.596, r_shoulder_roll: 0.2, r_elbow: 0.8377, l_hip_yaw: 0.158, l_hip_roll: -0.0385,
    l_hip_pitch: 0.8505, l_knee: 0.5448, l_ankle_pitch: -0.2298, l_ankle_roll: 0.0432, r_hip_yaw: 0.1657, r_hip_roll: 0.0633, r_hip_pitch: -0.0091, r_knee: 0.7034, r_ankle_pitch: 0.7885, r_ankle_roll: -0.0589}
- beat: 8.125
  pose: {head_pan: -0.0881, head_tilt: -0.1847, l_shoulder_pitch: 0.8355, l_shoulder_roll: 0.1964, l_elbow: 1.7364, r_shoulder_pitch: 1.5807, r_shoulder_roll: 0.2, r_elbow: 0.8396, l_hip_yaw: 0.1617, l_hip_roll: -0.0431,
    l_hip_pitch: 0.845, l_knee: 0.5496, l_ankle_pitch: -0.2242, l_ankle_roll: 0.045, r_hip_yaw: 0.169, r_hip_roll: 0.0584, r_hip_pitch: -0.0167, r_knee: 0.7012, r_ankle_pitch: 0.7892, r_ankle_roll: -0.0568}
- beat: 8.25
  pose: {head_pan: -0.0881, head_tilt: -0.1872, l_shoulder_pitch: 0.8242, l_shoulder_roll: 0.1866, l_elbow: 1.7312, r_shoulder_pitch: 1.5701, r_shoulder_roll: 0.2, r_elbow: 0.8392, l_hip_yaw: 0.1583, l_hip_roll: -0.0456,
    l_hip_pitch: 0.8431, l_knee: 0.5509, l_ankle_pitch: -0.2231, l_ankle_roll: 0.046, r_hip_yaw: 0.1654, r_hip_roll: 0.0563, r_hip_pitch: -0.0208, r_knee: 0.7008, r_ankle_pitch: 0.7908, r_ankle_roll: -0.0561}
- beat: 8.375
  pose: {head_pan: -0.0874, head_tilt: -0.1861, l_shoulder_pitch: 0.8219, l_shoulder_roll: 0.1759, l_elbow: 1.7258, r_shoulder_pitch: 1.5684, r_shoulder_roll: 0.2, r_elbow: 0.8389, l_hip_yaw: 0.1493, l_hip_roll: -0.0473,
    l_hip_pitch: 0.8445, l_knee: 0.5474, l_ankle_pitch: -0.2269, l_ankle_roll: 0.0468, r_hip_yaw: 0.1565, r_hip_roll: 0.0552, r_hip_pitch: -0.0197, r_knee: 0.7037, r_ankle_pitch: 0.7937, r_ankle_roll: -0.0559}
- beat: 8.5
  pose: {head_pan: -0.0859, head_tilt: -0.1826, l_shoulder_pitch: 0.8258, l_shoulder_roll: 0.1699, l_elbow: 1.725, r_shoulder_pitch: 1.5736, r_shoulder_roll: 0.2, r_elbow: 0.8392, l_hip_yaw: 0.1389, l_hip_roll: -0.048,
    l_hip_pitch: 0.8474, l_knee: 0.5422, l_ankle_pitch: -0.2325, l_ankle_roll: 0.0471, r_hip_yaw: 0.1464, r_hip_roll: 0.0551, r_hip_pitch: -0.0161, r_knee: 0.7077, r_ankle_pitch: 0.7967, r_ankle_roll: -0.0563}
- beat: 8.625
  pose: {head_pan: -0.084, head_tilt: -0.1801, l_shoulder_pitch: 0.8297, l_shoulder_roll: 0.1712, l_elbow: 1.731, r_shoulder_pitch: 1.5812, r_shoulder_roll: 0.2, r_elbow: 0.8401, l_hip_yaw: 0.1304, l_hip_roll: -0.047,
    l_hip_pitch: 0.8503, l_knee: 0.5393, l_ankle_pitch: -0.2363, l_ankle_roll: 0.0466, r_hip_yaw: 0.1381, r_hip_roll: 0.0567, r_hip_pitch: -0.0143, r_knee: 0.7094, r_ankle_pitch: 0.7984, r_ankle_roll: -0.0574}
- beat: 8.75
  pose: {head_pan: -0.0826, head_tilt: -0.1788, l_shoulder_pitch: 0.8317, l_shoulder_roll: 0.1778, l_elbow: 1.7423, r_shoulder_pitch: 1.5899, r_shoulder_roll: 0.2, r_elbow: 0.8427, l_hip_yaw: 0.1239, l_hip_roll: -0.0442,
    l_hip_pitch: 0.8525, l_knee: 0.5394, l_ankle_pitch: -0.2378, l_ankle_roll: 0.0455, r_hip_yaw: 0.1318, r_hip_roll: 0.0599, r_hip_pitch: -0.0152, r_knee: 0.7081, r_ankle_pitch: 0.7987, r_ankle_roll: -0.0589}
- beat: 8.875
  pose: {head_pan: -0.0819, head_tilt: -0.1777, l_shoulder_pitch: 0.8336, l_shoulder_roll: 0.1847, l_elbow: 1.7536, r_shoulder_pitch: 1.5983, r_shoulder_roll: 0.2, r_elbow: 0.8459, l_hip_yaw: 0.1184, l_hip_roll: -0.0406,
    l_hip_pitch: 0.8546, l_knee: 0.5406, l_ankle_pitch: -0.2383, l_ankle_roll: 0.0439, r_hip_yaw: 0.1263, r_hip_roll: 0.0638, r_hip_pitch: -0.0172, r_knee: 0.7055, r_ankle_pitch: 0.7984, r_ankle_roll: -0.0607}
- beat: 9
  pose: {head_pan: -0.0817, head_tilt: -0.1771, l_shoulder_pitch: 0.8364, l_shoulder_roll: 0.1897, l_elbow: 1.7607, r_shoulder_pitch: 1.6033, r_shoulder_roll: 0.2, r_elbow: 0.8471, l_hip_yaw: 0.1133, l_hip_roll: -0.0362,
    l_hip_pitch: 0.8571, l_knee: 0.5418, l_ankle_pitch: -0.2391, l_ankle_roll: 0.0422, r_hip_yaw: 0.1213, r_hip_roll: 0.0685, r_hip_pitch: -0.0186, r_knee: 0.7027, r_ankle_pitch: 0.7977, r_ankle_roll: -0.0628}
- beat: 9.125
  pose: {head_pan: -0.0817, head_tilt: -0.1772, l_shoulder_pitch: 0.8391, l_shoulder_roll: 0.193, l_elbow: 1.7628, r_shoulder_pitch: 1.6038, r_shoulder_roll: 0.2, r_elbow: 0.8463, l_hip_yaw: 0.108, l_hip_roll: -0.031,
    l_hip_pitch: 0.86, l_knee: 0.5429, l_ankle_pitch: -0.2402, l_ankle_roll: 0.0401, r_hip_yaw: 0.116, r_hip_roll: 0.0739, r_hip_pitch: -0.0198, r_knee: 0.6999, r_ankle_pitch: 0.7967, r_ankle_roll: -0.065}
- beat: 9.25
  pose: {head_pan: -0.0819, head_tilt: -0.1783, l_shoulder_pitch: 0.84, l_shoulder_roll: 0.1944, l_elbow: 1.7613, r_shoulder_pitch: 1.5996, r_shoulder_roll: 0.2, r_elbow: 0.8457, l_hip_yaw: 0.1013, l_hip_roll: -0.0241,
    l_hip_pitch: 0.8636, l_knee: 0.5448, l_ankle_pitch: -0.2412, l_ankle_roll: 0.0375, r_hip_yaw: 0.1095, r_hip_roll: 0.081, r_hip_pitch: -0.0217, r_knee: 0.696, r_ankle_pitch: 0.7954, r_ankle_roll: -0.068}
- beat: 9.375
  pose: {head_pan: -0.0824, head_tilt: -0.1806, l_shoulder_pitch: 0.8392, l_shoulder_roll: 0.1938, l_elbow: 1.7592, r_shoulder_pitch: 1.5926, r_shoulder_roll: 0.2, r_elbow: 0.8474, l_hip_yaw: 0.0924, l_hip_roll: -0.014,
    l_hip_pitch: 0.8685, l_knee: 0.5486, l_ankle_pitch: -0.2419, l_ankle_roll: 0.0336, r_hip_yaw: 0.1006, r_hip_roll: 0.0914, r_hip_pitch: -0.0253, r_knee: 0.6895, r_ankle_pitch: 0.7932, r_ankle_roll: -0.0721}
- beat: 9.5
  pose: {head_pan: -0.083, head_tilt: -0.1845, l_shoulder_pitch: 0.836, l_shoulder_roll: 0.1918, l_elbow: 1.7594, r_shoulder_pitch: 1.5824, r_shoulder_roll: 0.2, r_elbow: 0.8517, l_hip_yaw: 0.0783, l_hip_roll: 0.0023,
    l_hip_pitch: 0.8764, l_knee: 0.5558, l_ankle_pitch: -0.2421, l_ankle_roll: 0.0273, r_hip_yaw: 0.0866, r_hip_roll: 0.108, r_hip_pitch: -0.0323, r_knee: 0.6784, r_ankle_pitch: 0.7896, r_ankle_roll: -0.0787}
- beat: 9.625
  pose: {head_pan: -0.0833, head_tilt: -0.1881, l_shoulder_pitch: 0.8302, l_shoulder_roll: 0.1902, l_elbow: 1.7636, r_shoulder_pitch: 1.5703, r_shoulder_roll: 0.2, r_elbow: 0.8568, l_hip_yaw: 0.0579, l_hip_roll: 0.0235,
    l_hip_pitch: 0.8868, l_knee: 0.5656, l_ankle_pitch: -0.2424, l_ankle_roll: 0.019, r_hip_yaw: 0.0663, r_hip_roll: 0.1294, r_hip_pitch: -0.0422, r_knee: 0.6639, r_ankle_pitch: 0.7855, r_ankle_roll: -0.0872}
- beat: 9.75
  pose: {head_pan: -0.0826, head_tilt: -0.1897, l_shoulder_pitch: 0.8208, l_shoulder_roll: 0.1882, l_elbow: 1.774, r_shoulder_pitch: 1.5586, r_shoulder_roll: 0.2, r_elbow: 0.863, l_hip_yaw: 0.0277, l_hip_roll: 0.0471,
    l_hip_pitch: 0.8995, l_knee: 0.5755, l_ankle_pitch: -0.2446, l_ankle_roll: 0.0094, r_hip_yaw: 0.0362, r_hip_roll: 0.1529, r_hip_pitch: -0.0543, r_knee: 0.6486, r_ankle_pitch: 0.7831, r_ankle_roll: -0.0968}
- beat: 9.875
  pose: {head_pan: -0.0809, head_tilt: -0.1892, l_shoulder_pitch: 0.8051, l_shoulder_roll: 0.1852, l_elbow: 1.7896, r_shoulder_pitch: 1.5464, r_shoulder_roll: 0.2, r_elbow: 0.8718, l_hip_yaw: -0.0108, l_hip_roll: 0.0689,
    l_hip_pitch: 0.9127, l_knee: 0.5829, l_ankle_pitch: -0.2495, l_ankle_roll: 0.0002, r_hip_yaw: -0.0022, r_hip_roll: 0.1744, r_hip_pitch: -0.0667, r_knee: 0.6356, r_ankle_pitch: 0.7837, r_ankle_roll: -0.1057}
- beat: 10
  pose: {head_pan: -0.0782, head_tilt: -0.1869, l_shoulder_pitch: 0.7749, l_shoulder_roll: 0.1818, l_elbow: 1.8044, r_shoulder_pitch: 1.5241, r_shoulder_roll: 0.2, r_elbow: 0.8786, l_hip_yaw: -0.0582, l_hip_roll: 0.0874,
    l_hip_pitch: 0.9256, l_knee: 0.5859, l_ankle_pitch: -0.2579, l_ankle_roll: -0.0083, r_hip_yaw: -0.0495, r_hip_roll: 0.1919, r_hip_pitch: -0.079, r_knee: 0.6264, r_ankle_pitch: 0.7884, r_ankle_roll: -0.1131}
- beat: 10.125
  pose: {head_pan: -0.0759, head_tilt: -0.183, l_shoulder_pitch: 0.7265, l_shoulder_roll: 0.1753, l_elbow: 1.8066, r_shoulder_pitch: 1.4836, r_shoulder_roll: 0.2, r_elbow: 0.8724, l_hip_yaw: -0.1136, l_hip_roll: 0.1048,
    l_hip_pitch: 0.9386, l_knee: 0.5845, l_ankle_pitch: -0.27, l_ankle_roll: -0.0168, r_hip_yaw: -0.1048, r_hip_roll: 0.2071, r_hip_pitch: -0.0903, r_knee: 0.6205, r_ankle_pitch: 0.7963, r_ankle_roll: -0.1194}
- beat: 10.25
  pose: {head_pan: -0.0764, head_tilt: -0.1734, l_shoulder_pitch: 0.6633, l_shoulder_roll: 0.1615, l_elbow: 1.78, r_shoulder_pitch: 1.4208, r_shoulder_roll: 0.2, r_elbow: 0.8426, l_hip_yaw: -0.1772, l_hip_roll: 0.1253,
    l_hip_pitch: 0.9533, l_knee: 0.5763, l_ankle_pitch: -0.2879, l_ankle_roll: -0.0272, r_hip_yaw: -0.1683, r_hip_roll: 0.2233, r_hip_pitch: -0.0979, r_knee: 0.6186, r_ankle_pitch: 0.8071, r_ankle_roll: -0.1256}
- beat: 10.375
  pose: {head_pan: -0.0809, head_tilt: -0.155, l_shoulder_pitch: 0.6048, l_shoulder_roll: 0.1411, l_elbow: 1.7204, r_shoulder_pitch: 1.3438, r_shoulder_roll: 0.2, r_elbow: 0.7957, l_hip_yaw: -0.2453, l_hip_roll: 0.153,
    l_hip_pitch: 0.9708, l_knee: 0.5605, l_ankle_pitch: -0.312, l_ankle_roll: -0.0412, r_hip_yaw: -0.2361, r_hip_roll: 0.2443, r_hip_pitch: -0.0986, r_knee: 0.6207, r_ankle_pitch: 0.8194, r_ankle_roll: -0.133}
- beat: 10.5
  pose: {head_pan: -0.0873, head_tilt: -0.1285, l_shoulder_pitch: 0.5638, l_shoulder_roll: 0.1144, l_elbow: 1.6302, r_shoulder_pitch: 1.2602, r_shoulder_roll: 0.2, r_elbow: 0.7411, l_hip_yaw: -0.3123, l_hip_roll: 0.1896,
    l_hip_pitch: 0.9906, l_knee: 0.5375, l_ankle_pitch: -0.3411, l_ankle_roll: -0.0591, r_hip_yaw: -0.3028, r_hip_roll: 0.2719, r_hip_pitch: -0.091, r_knee: 0.6271, r_ankle_pitch: 0.8322, r_ankle_roll: -0.1419}
- beat: 10.625
  pose: {head_pan: -0.0918, head_tilt: -0.0999, l_shoulder_pitch: 0.5335, l_shoulder_roll: 0.085, l_elbow: 1.5269, r_shoulder_pitch: 1.1761, r_shoulder_roll: 0.2, r_elbow: 0.685, l_hip_yaw: -0.3723, l_hip_roll: 0.2301,
    l_hip_pitch: 1.0102, l_knee: 0.5122, l_ankle_pitch: -0.3705, l_ankle_roll: -0.0785, r_hip_yaw: -0.3628, r_hip_roll: 0.3022, r_hip_pitch: -0.0788, r_knee: 0.6361, r_ankle_pitch: 0.8448, r_ankle_roll: -0.1512}
- beat: 10.75
  pose: {head_pan: -0.0937, head_tilt: -0.0758, l_shoulder_pitch: 0.5034, l_shoulder_roll: 0.0595, l_elbow: 1.4315, r_shoulder_pitch: 1.0952, r_shoulder_roll: 0.2, r_elbow: 0.6351, l_hip_yaw: -0.4218, l_hip_roll: 0.2679,
    l_hip_pitch: 1.0268, l_knee: 0.4922, l_ankle_pitch: -0.3937, l_ankle_roll: -0.0964, r_hip_yaw: -0.4126, r_hip_roll: 0.3299, r_hip_pitch: -0.0692, r_knee: 0.6428, r_ankle_pitch: 0.8554, r_ankle_roll: -0.1591}
- beat: 10.875
  pose: {head_pan: -0.0949, head_tilt: -0.0601, l_shoulder_pitch: 0.4702, l_shoulder_roll: 0.0425, l_elbow: 1.3592, r_shoulder_pitch: 1.0222, r_shoulder_roll: 0.2, r_elbow: 0.5995, l_hip_yaw: -0.4599, l_hip_roll: 0.2989,
    l_hip_pitch: 1.0391, l_knee: 0.4834, l_ankle_pitch: -0.4067, l_ankle_roll: -0.1109, r_hip_yaw: -0.4515, r_hip_roll: 0.3523, r_hip_pitch: -0.0685, r_knee: 0.6418, r_ankle_pitch: 0.862, r_ankle_roll: -0.1649}
- beat: 11
  pose: {head_pan: -0.0971, head_tilt: -0.0524, l_shoulder_pitch: 0.4354, l_shoulder_roll: 0.0347, l_elbow: 1.3158, r_shoulder_pitch: 0.9646, r_shoulder_roll: 0.2, r_elbow: 0.5773, l_hip_yaw: -0.4865, l_hip_roll: 0.3224,
    l_hip_pitch: 1.0474, l_knee: 0.4859, l_ankle_pitch: -0.4097, l_ankle_roll: -0.1216, r_hip_yaw: -0.4788, r_hip_roll: 0.3691, r_hip_pitch: -0.0768, r_knee: 0.6323, r_ankle_pitch: 0.8633, r_ankle_roll: -0.1688}
- beat: 11.125
  pose: {head_pan: -0.0996, head_tilt: -0.0497, l_shoulder_pitch: 0.4032, l_shoulder_roll: 0.0344, l_elbow: 1.302, r_shoulder_pitch: 0.9298, r_shoulder_roll: 0.2, r_elbow: 0.5622, l_hip_yaw: -0.4991, l_hip_roll: 0.3387,
    l_hip_pitch: 1.0526, l_knee: 0.4955, l_ankle_pitch: -0.406, l_ankle_roll: -0.1285, r_hip_yaw: -0.4921, r_hip_roll: 0.3814, r_hip_pitch: -0.0884, r_knee: 0.618, r_ankle_pitch: 0.8599, r_ankle_roll: -0.1718}
- beat: 11.25
  pose: {head_pan: -0.1006, head_tilt: -0.0483, l_shoulder_pitch: 0.3788, l_shoulder_roll: 0.0359, l_elbow: 1.3069, r_shoulder_pitch: 0.9172, r_shoulder_roll: 0.2, r_elbow: 0.5507, l_hip_yaw: -0.4992, l_hip_roll: 0.3492,
    l_hip_pitch: 1.0559, l_knee: 0.5032, l_ankle_pitch: -0.4018, l_ankle_roll: -0.1323, r_hip_yaw: -0.4924, r_hip_roll: 0.3908, r_hip_pitch: -0.0952, r_knee: 0.6056, r_ankle_pitch: 0.854, r_ankle_roll: -0.1743}
- beat: 11.375
  pose: {head_pan: -0.1012, head_tilt: -0.0482, l_shoulder_pitch: 0.3657, l_shoulder_roll: 0.0362, l_elbow: 1.3225, r_shoulder_pitch: 0.9226, r_shoulder_roll: 0.2, r_elbow: 0.55, l_hip_yaw: -0.4875, l_hip_roll: 0.3537,
    l_hip_pitch: 1.0564, l_knee: 0.5022, l_ankle_pitch: -0.4013, l_ankle_roll: -0.1327, r_hip_yaw: -0.4803, r_hip_roll: 0.3965, r_hip_pitch: -0.0932, r_knee: 0.5982, r_ankle_pitch: 0.8468, r_ankle_roll: -0.1761}
- beat: 11.5
  pose: {head_pan: -0.1024, head_tilt: -0.0496, l_shoulder_pitch: 0.3607, l_shoulder_roll: 0.0366, l_elbow: 1.3404, r_shoulder_pitch: 0.9336, r_shoulder_roll: 0.2, r_elbow: 0.5609, l_hip_yaw: -0.4676, l_hip_roll: 0.3533,
    l_hip_pitch: 1.0549, l_knee: 0.4943, l_ankle_pitch: -0.4037, l_ankle_roll: -0.1306, r_hip_yaw: -0.4597, r_hip_roll: 0.3992, r_hip_pitch: -0.0844, r_knee: 0.5946, r_ankle_pitch: 0.8388, r_ankle_roll: -0.1771}
- beat: 11.625
  pose: {head_pan: -0.102, head_tilt: -0.0512, l_shoulder_pitch: 0.3617, l_shoulder_roll: 0.0379, l_elbow: 1.3529, r_shoulder_pitch: 0.9414, r_shoulder_roll: 0.2, r_elbow: 0.5733, l_hip_yaw: -0.439, l_hip_roll: 0.3485,
    l_hip_pitch: 1.0543, l_knee: 0.487, l_ankle_pitch: -0.4053, l_ankle_roll: -0.1263, r_hip_yaw: -0.43, r_hip_roll: 0.3992, r_hip_pitch: -0.0693, r_knee: 0.597, r_ankle_pitch: 0.8316, r_ankle_roll: -0.1777}
- beat: 11.75
  pose: {head_pan: -0.0979, head_tilt: -0.0523, l_shoulder_pitch: 0.3613, l_shoulder_roll: 0.0404, l_elbow: 1.3593, r_shoulder_pitch: 0.9423, r_shoulder_roll: 0.2, r_elbow: 0.5791, l_hip_yaw: -0.4042, l_hip_roll: 0.3397,
    l_hip_pitch: 1.0558, l_knee: 0.4879, l_ankle_pitch: -0.4017, l_ankle_roll: -0.1206, r_hip_yaw: -0.3938, r_hip_roll: 0.3964, r_hip_pitch: -0.0525, r_knee: 0.6035, r_ankle_pitch: 0.8258, r_ankle_roll: -0.1781}
- beat: 11.875
  pose: {head_pan: -0.0903, head_tilt: -0.0502, l_shoulder_pitch: 0.3546, l_shoulder_roll: 0.0442, l_elbow: 1.3641, r_shoulder_pitch: 0.9379, r_shoulder_roll: 0.2, r_elbow: 0.5829, l_hip_yaw: -0.3638, l_hip_roll: 0.3222,
    l_hip_pitch: 1.0555, l_knee: 0.4939, l_ankle_pitch: -0.3936, l_ankle_roll: -0.1112, r_hip_yaw: -0.3521, r_hip_roll: 0.3862, r_hip_pitch: -0.0367, r_knee: 0.6119, r_ankle_pitch: 0.8206, r_ankle_roll: -0.1761}
- beat: 12
  pose: {head_pan: -0.0819, head_tilt: -0.0444, l_shoulder_pitch: 0.3471, l_shoulder_roll: 0.048, l_elbow: 1.3706, r_shoulder_pitch: 0.9361, r_shoulder_roll: 0.2, r_elbow: 0.5887, l_hip_yaw: -0.3204, l_hip_roll: 0.296,
    l_hip_pitch: 1.0508, l_knee: 0.494, l_ankle_pitch: -0.3869, l_ankle_roll: -0.0981, r_hip_yaw: -0.3072, r_hip_roll: 0.3678, r_hip_pitch: -0.0188, r_knee: 0.6232, r_ankle_pitch: 0.816, r_ankle_roll: -0.171}
- beat: 12.125
  pose: {head_pan: -0.0744, head_tilt: -0.0365, l_shoulder_pitch: 0.3488, l_shoulder_roll: 0.0521, l_elbow: 1.3778, r_shoulder_pitch: 0.9434, r_shoulder_roll: 0.2, r_elbow: 0.5947, l_hip_yaw: -0.2741, l_hip_roll: 0.262,
    l_hip_pitch: 1.0426, l_knee: 0.4828, l_ankle_pitch: -0.3858, l_ankle_roll: -0.082, r_hip_yaw: -0.2593, r_hip_roll: 0.3417, r_hip_pitch: 0.0079, r_knee: 0.6443, r_ankle_pitch: 0.8147, r_ankle_roll: -0.1629}
- beat: 12.25
  pose: {head_pan: -0.0688, head_tilt: -0.0294, l_shoulder_pitch: 0.3623, l_shoulder_roll: 0.0574, l_elbow: 1.3838, r_shoulder_pitch: 0.9594, r_shoulder_roll: 0.2, r_elbow: 0.6002, l_hip_yaw: -0.2273, l_hip_roll: 0.2257,
    l_hip_pitch: 1.035, l_knee: 0.4635, l_ankle_pitch: -0.3901, l_ankle_roll: -0.0653, r_hip_yaw: -0.2105, r_hip_roll: 0.3127, r_hip_pitch: 0.0444, r_knee: 0.6758, r_ankle_pitch: 0.8172, r_ankle_roll: -0.1538}
- beat: 12.375
  pose: {head_pan: -0.0667, head_tilt: -0.0251, l_shoulder_pitch: 0.3855, l_shoulder_roll: 0.0647, l_elbow: 1.3878, r_shoulder_pitch: 0.9812, r_shoulder_roll: 0.2, r_elbow: 0.6051, l_hip_yaw: -0.1829, l_hip_roll: 0.1917,
    l_hip_pitch: 1.0306, l_knee: 0.4412, l_ankle_pitch: -0.3979, l_ankle_roll: -0.0503, r_hip_yaw: -0.1641, r_hip_roll: 0.2846, r_hip_pitch: 0.0875, r_knee: 0.7142, r_ankle_pitch: 0.8226, r_ankle_roll: -0.1449}
- beat: 12.5
  pose: {head_pan: -0.0671, head_tilt: -0.0239, l_shoulder_pitch: 0.411, l_shoulder_roll: 0.0727, l_elbow: 1.3894, r_shoulder_pitch: 1.0021, r_shoulder_roll: 0.2, r_elbow: 0.6085, l_hip_yaw: -0.1431, l_hip_roll: 0.1633,
    l_hip_pitch: 1.0292, l_knee: 0.422, l_ankle_pitch: -0.4053, l_ankle_roll: -0.0378, r_hip_yaw: -0.1225, r_hip_roll: 0.2605, r_hip_pitch: 0.1287, r_knee: 0.7503, r_ankle_pitch: 0.8278, r_ankle_roll: -0.1371}
- beat: 12.625
  pose: {head_pan: -0.0689, head_tilt: -0.0249, l_shoulder_pitch: 0.4314, l_shoulder_roll: 0.078, l_elbow: 1.3891, r_shoulder_pitch: 1.0156, r_shoulder_roll: 0.2, r_elbow: 0.6115, l_hip_yaw: -0.1103, l_hip_roll: 0.1439,
    l_hip_pitch: 1.0296, l_knee: 0.4098, l_ankle_pitch: -0.4097, l_ankle_roll: -0.0292, r_hip_yaw: -0.0884, r_hip_roll: 0.2437, r_hip_pitch: 0.1601, r_knee: 0.7756, r_ankle_pitch: 0.8298, r_ankle_roll: -0.1314}
- beat: 12.75
  pose: {head_pan: -0.071, head_tilt: -0.0255, l_shoulder_pitch: 0.4422, l_shoulder_roll: 0.0789, l_elbow: 1.3875, r_shoulder_pitch: 1.0195, r_shoulder_roll: 0.2, r_elbow: 0.6154, l_hip_yaw: -0.0843, l_hip_roll: 0.1343,
    l_hip_pitch: 1.0309, l_knee: 0.4044, l_ankle_pitch: -0.4107, l_ankle_roll: -0.0246, r_hip_yaw: -0.0615, r_hip_roll: 0.2355, r_hip_pitch: 0.1799, r_knee: 0.7872, r_ankle_pitch: 0.8273, r_ankle_roll: -0.1282}
- beat: 12.875
  pose: {head_pan: -0.0718, head_tilt: -0.0242, l_shoulder_pitch: 0.4427, l_shoulder_roll: 0.0759, l_elbow: 1.3836, r_shoulder_pitch: 1.0148, r_shoulder_roll: 0.2, r_elbow: 0.6178, l_hip_yaw: -0.0638, l_hip_roll: 0.1325,
    l_hip_pitch: 1.0328, l_knee: 0.4031, l_ankle_pitch: -0.4097, l_ankle_roll: -0.0231, r_hip_yaw: -0.0405, r_hip_roll: 0.234, r_hip_pitch: 0.1911, r_knee: 0.7885, r_ankle_pitch: 0.8217, r_ankle_roll: -0.1272}
- beat: 13
  pose: {head_pan: -0.0695, head_tilt: -0.0217, l_shoulder_pitch: 0.4387, l_shoulder_roll: 0.0724, l_elbow: 1.3774, r_shoulder_pitch: 1.0066, r_shoulder_roll: 0.2, r_elbow: 0.6165, l_hip_yaw: -0.0466, l_hip_roll: 0.1329,
    l_hip_pitch: 1.0349, l_knee: 0.4028, l_ankle_pitch: -0.4085, l_ankle_roll: -0.0227, r_hip_yaw: -0.0229, r_hip_roll: 0.2344, r_hip_pitch: 0.1994, r_knee: 0.787, r_ankle_pitch: 0.8156, r_ankle_roll: -0.1268}
- beat: 13.125
  pose: {head_pan: -0.0634, head_tilt: -0.0197, l_shoulder_pitch: 0.4355, l_shoulder_roll: 0.0718, l_elbow: 1.3711, r_shoulder_pitch: 1.0002, r_shoulder_roll: 0.2, r_elbow: 0.6131, l_hip_yaw: -0.0306, l_hip_roll: 0.1305,
    l_hip_pitch: 1.0362, l_knee: 0.4018, l_ankle_pitch: -0.4075, l_ankle_roll: -0.0212, r_hip_yaw: -0.0065, r_hip_roll: 0.2321, r_hip_pitch: 0.208, r_knee: 0.788, r_ankle_pitch: 0.8112, r_ankle_roll: -0.1255}
- beat: 13.25
  pose: {head_pan: -0.0536, head_tilt: -0.02, l_shoulder_pitch: 0.433, l_shoulder_roll: 0.0735, l_elbow: 1.3661, r_shoulder_pitch: 0.9948, r_shoulder_roll: 0.1998, r_elbow: 0.6125, l_hip_yaw: -0.0161, l_hip_roll: 0.1237,
    l_hip_pitch: 1.0352, l_knee: 0.4011, l_ankle_pitch: -0.4056, l_ankle_roll: -0.0182, r_hip_yaw: 0.0082, r_hip_roll: 0.2256, r_hip_pitch: 0.2146, r_knee: 0.7907, r_ankle_pitch: 0.8088, r_ankle_roll: -0.1229}
- beat: 13.375
  pose: {head_pan: -0.0414, head_tilt: -0.0244, l_shoulder_pitch: 0.4279, l_shoulder_roll: 0.0726, l_elbow: 1.3602, r_shoulder_pitch: 0.987, r_shoulder_roll: 0.1988, r_elbow: 0.6169, l_hip_yaw: -0.0059,
    l_hip_roll: 0.115, l_hip_pitch: 1.0311, l_knee: 0.4031, l_ankle_pitch: -0.4013, l_ankle_roll: -0.0146, r_hip_yaw: 0.0183, r_hip_roll: 0.2173, r_hip_pitch: 0.214, r_knee: 0.7907, r_ankle_pitch: 0.8072,
    r_ankle_roll: -0.1196}
- beat: 13.5
  pose: {head_pan: -0.0282, head_tilt: -0.0328, l_shoulder_pitch: 0.4215, l_shoulder_roll: 0.0665, l_elbow: 1.3501, r_shoulder_pitch: 0.9775, r_shoulder_roll: 0.1953, r_elbow: 0.6221, l_hip_yaw: -0.0023,
    l_hip_roll: 0.1069, l_hip_pitch: 1.024, l_knee: 0.4085, l_ankle_pitch: -0.3946, l_ankle_roll: -0.0112, r_hip_yaw: 0.0213, r_hip_roll: 0.2097, r_hip_pitch: 0.2041, r_knee: 0.7857, r_ankle_pitch: 0.8062,
    r_ankle_roll: -0.1165}
- beat: 13.625
  pose: {head_pan: -0.0173, head_tilt: -0.0419, l_shoulder_pitch: 0.4188, l_shoulder_roll: 0.0605, l_elbow: 1.3383, r_shoulder_pitch: 0.97, r_shoulder_roll: 0.1898, r_elbow: 0.6246, l_hip_yaw: -0.0031,
    l_hip_roll: 0.1005, l_hip_pitch: 1.0162, l_knee: 0.4152, l_ankle_pitch: -0.3874, l_ankle_roll: -0.0085, r_hip_yaw: 0.0197, r_hip_roll: 0.2037, r_hip_pitch: 0.1901, r_knee: 0.7785, r_ankle_pitch: 0.8055,
    r_ankle_roll: -0.1141}
- beat: 13.75
  pose: {head_pan: -0.0112, head_tilt: -0.0487, l_shoulder_pitch: 0.4229, l_shoulder_roll: 0.0605, l_elbow: 1.3287, r_shoulder_pitch: 0.9672, r_shoulder_roll: 0.1849, r_elbow: 0.6253, l_hip_yaw: -0.0063,
    l_hip_roll: 0.0965, l_hip_pitch: 1.0093, l_knee: 0.4216, l_ankle_pitch: -0.3812, l_ankle_roll: -0.0069, r_hip_yaw: 0.0158, r_hip_roll: 0.1999, r_hip_pitch: 0.1758, r_knee: 0.7713, r_ankle_pitch: 0.8053,
    r_ankle_roll: -0.1126}
- beat: 13.875
  pose: {head_pan: -0.0086, head_tilt: -0.0526, l_shoulder_pitch: 0.4311, l_shoulder_roll: 0.0659, l_elbow: 1.3218, r_shoulder_pitch: 0.9673, r_shoulder_roll: 0.1825, r_elbow: 0.6252, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0935, l_hip_pitch: 1.003, l_knee: 0.4277, l_ankle_pitch: -0.3756, l_ankle_roll: -0.0059, r_hip_yaw: 0.0103, r_hip_roll: 0.1972, r_hip_pitch: 0.1618, r_knee: 0.7647, r_ankle_pitch: 0.8055,
    r_ankle_roll: -0.1118}
- beat: 14
  pose: {head_pan: -0.009, head_tilt: -0.0548, l_shoulder_pitch: 0.4384, l_shoulder_roll: 0.0739, l_elbow: 1.3167, r_shoulder_pitch: 0.9666, r_shoulder_roll: 0.1833, r_elbow: 0.623, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0898, l_hip_pitch: 0.996, l_knee: 0.4346, l_ankle_pitch: -0.3697, l_ankle_roll: -0.0049, r_hip_yaw: 0.0025, r_hip_roll: 0.1938, r_hip_pitch: 0.1459, r_knee: 0.7577, r_ankle_pitch: 0.8065,
    r_ankle_roll: -0.1109}
- beat: 14.125
  pose: {head_pan: -0.0106, head_tilt: -0.0574, l_shoulder_pitch: 0.441, l_shoulder_roll: 0.0794, l_elbow: 1.313, r_shoulder_pitch: 0.9623, r_shoulder_roll: 0.1844, r_elbow: 0.6199, l_hip_yaw: -0.0271,
    l_hip_roll: 0.0829, l_hip_pitch: 0.988, l_knee: 0.4412, l_ankle_pitch: -0.3635, l_ankle_roll: -0.0026, r_hip_yaw: -0.0075, r_hip_roll: 0.1875, r_hip_pitch: 0.1288, r_knee: 0.7522, r_ankle_pitch: 0.8093,
    r_ankle_roll: -0.1089}
- beat: 14.25
  pose: {head_pan: -0.0119, head_tilt: -0.0622, l_shoulder_pitch: 0.4377, l_shoulder_roll: 0.0758, l_elbow: 1.308, r_shoulder_pitch: 0.954, r_shoulder_roll: 0.1812, r_elbow: 0.6189, l_hip_yaw: -0.0387,
    l_hip_roll: 0.0701, l_hip_pitch: 0.9798, l_knee: 0.4437, l_ankle_pitch: -0.36, l_ankle_roll: 0.0021, r_hip_yaw: -0.0197, r_hip_roll: 0.1753, r_hip_pitch: 0.1163, r_knee: 0.7541, r_ankle_pitch: 0.8162,
    r_ankle_roll: -0.1048}
- beat: 14.375
  pose: {head_pan: -0.0125, head_tilt: -0.07, l_shoulder_pitch: 0.4332, l_shoulder_roll: 0.0647, l_elbow: 1.297, r_shoulder_pitch: 0.9439, r_shoulder_roll: 0.1723, r_elbow: 0.6201, l_hip_yaw: -0.0517, l_hip_roll: 0.0551,
    l_hip_pitch: 0.9733, l_knee: 0.4424, l_ankle_pitch: -0.3597, l_ankle_roll: 0.0078, r_hip_yaw: -0.0332, r_hip_roll: 0.161, r_hip_pitch: 0.1096, r_knee: 0.762, r_ankle_pitch: 0.8257, r_ankle_roll: -0.0997}
- beat: 14.5
  pose: {head_pan: -0.0136, head_tilt: -0.0794, l_shoulder_pitch: 0.4323, l_shoulder_roll: 0.0515, l_elbow: 1.2765, r_shoulder_pitch: 0.931, r_shoulder_roll: 0.1581, r_elbow: 0.6221, l_hip_yaw: -0.0657,
    l_hip_roll: 0.0443, l_hip_pitch: 0.969, l_knee: 0.4412, l_ankle_pitch: -0.3603, l_ankle_roll: 0.012, r_hip_yaw: -0.0475, r_hip_roll: 0.1505, r_hip_pitch: 0.1034, r_knee: 0.7683, r_ankle_pitch: 0.8341,
    r_ankle_roll: -0.0957}
- beat: 14.625
  pose: {head_pan: -0.0153, head_tilt: -0.087, l_shoulder_pitch: 0.435, l_shoulder_roll: 0.0396, l_elbow: 1.2533, r_shoulder_pitch: 0.915, r_shoulder_roll: 0.1415, r_elbow: 0.6252, l_hip_yaw: -0.0795, l_hip_roll: 0.0394,
    l_hip_pitch: 0.966, l_knee: 0.4425, l_ankle_pitch: -0.36, l_ankle_roll: 0.0141, r_hip_yaw: -0.0618, r_hip_roll: 0.1457, r_hip_pitch: 0.0948, r_knee: 0.7689, r_ankle_pitch: 0.8393, r_ankle_roll: -0.0937}
- beat: 14.75
  pose: {head_pan: -0.0162, head_tilt: -0.0899, l_shoulder_pitch: 0.4332, l_shoulder_roll: 0.0323, l_elbow: 1.2394, r_shoulder_pitch: 0.8987, r_shoulder_roll: 0.1302, r_elbow: 0.6276, l_hip_yaw: -0.089,
    l_hip_roll: 0.0397, l_hip_pitch: 0.9643, l_knee: 0.4461, l_ankle_pitch: -0.358, l_ankle_roll: 0.0141, r_hip_yaw: -0.0717, r_hip_roll: 0.1458, r_hip_pitch: 0.0852, r_knee: 0.7638, r_ankle_pitch: 0.8404,
    r_ankle_roll: -0.0934}
- beat: 14.875
  pose: {head_pan: -0.0155, head_tilt: -0.0881, l_shoulder_pitch: 0.4221, l_shoulder_roll: 0.0331, l_elbow: 1.2397, r_shoulder_pitch: 0.886, r_shoulder_roll: 0.1289, r_elbow: 0.6277, l_hip_yaw: -0.0909,
    l_hip_roll: 0.0433, l_hip_pitch: 0.9634, l_knee: 0.4516, l_ankle_pitch: -0.3542, l_ankle_roll: 0.0128, r_hip_yaw: -0.0739, r_hip_roll: 0.1492, r_hip_pitch: 0.0766, r_knee: 0.7546, r_ankle_pitch: 0.8373,
    r_ankle_roll: -0.0945}
- beat: 15
  pose: {head_pan: -0.0135, head_tilt: -0.0824, l_shoulder_pitch: 0.4093, l_shoulder_roll: 0.0403, l_elbow: 1.2487, r_shoulder_pitch: 0.8799, r_shoulder_roll: 0.1344, r_elbow: 0.6271, l_hip_yaw: -0.0855,
    l_hip_roll: 0.0487, l_hip_pitch: 0.9634, l_knee: 0.4571, l_ankle_pitch: -0.3498, l_ankle_roll: 0.0107, r_hip_yaw: -0.0686, r_hip_roll: 0.1545, r_hip_pitch: 0.0713, r_knee: 0.7446, r_ankle_pitch: 0.8316,
    r_ankle_roll: -0.0964}
- beat: 15.125
  pose: {head_pan: -0.0117, head_tilt: -0.0748, l_shoulder_pitch: 0.4054, l_shoulder_roll: 0.0471, l_elbow: 1.2572, r_shoulder_pitch: 0.8813, r_shoulder_roll: 0.1397, r_elbow: 0.6266, l_hip_yaw: -0.0755,
    l_hip_roll: 0.0542, l_hip_pitch: 0.9646, l_knee: 0.4601, l_ankle_pitch: -0.3471, l_ankle_roll: 0.0087, r_hip_yaw: -0.0585, r_hip_roll: 0.1599, r_hip_pitch: 0.0719, r_knee: 0.7382, r_ankle_pitch: 0.8255,
    r_ankle_roll: -0.0983}
- beat: 15.25
  pose: {head_pan: -0.0115, head_tilt: -0.0672, l_shoulder_pitch: 0.4127, l_shoulder_roll: 0.0489, l_elbow: 1.2611, r_shoulder_pitch: 0.8893, r_shoulder_roll: 0.1418, r_elbow: 0.6263, l_hip_yaw: -0.0621,
    l_hip_roll: 0.0582, l_hip_pitch: 0.9668, l_knee: 0.4593, l_ankle_pitch: -0.347, l_ankle_roll: 0.0075, r_hip_yaw: -0.0448, r_hip_roll: 0.1639, r_hip_pitch: 0.0793, r_knee: 0.7374, r_ankle_pitch: 0.8205,
    r_ankle_roll: -0.0995}
- beat: 15.375
  pose: {head_pan: -0.0132, head_tilt: -0.0609, l_shoulder_pitch: 0.4266, l_shoulder_roll: 0.0461, l_elbow: 1.261, r_shoulder_pitch: 0.9004, r_shoulder_roll: 0.1406, r_elbow: 0.6271, l_hip_yaw: -0.0449,
    l_hip_roll: 0.0595, l_hip_pitch: 0.969, l_knee: 0.4561, l_ankle_pitch: -0.3481, l_ankle_roll: 0.0075, r_hip_yaw: -0.0271, r_hip_roll: 0.1651, r_hip_pitch: 0.0915, r_knee: 0.7408, r_ankle_pitch: 0.8161,
    r_ankle_roll: -0.0996}
- beat: 15.5
  pose: {head_pan: -0.0153, head_tilt: -0.0578, l_shoulder_pitch: 0.4416, l_shoulder_roll: 0.0417, l_elbow: 1.2577, r_shoulder_pitch: 0.9095, r_shoulder_roll: 0.1371, r_elbow: 0.6291, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0567, l_hip_pitch: 0.97, l_knee: 0.4524, l_ankle_pitch: -0.3484, l_ankle_roll: 0.0093, r_hip_yaw: -0.0046, r_hip_roll: 0.1623, r_hip_pitch: 0.1056, r_knee: 0.7463, r_ankle_pitch: 0.8119,
    r_ankle_roll: -0.0979}
- beat: 15.625
  pose: {head_pan: -0.0164, head_tilt: -0.0586, l_shoulder_pitch: 0.4541, l_shoulder_roll: 0.0364, l_elbow: 1.2515, r_shoulder_pitch: 0.9135, r_shoulder_roll: 0.132, r_elbow: 0.6312, l_hip_yaw: 0.006, l_hip_roll: 0.0474,
    l_hip_pitch: 0.9691, l_knee: 0.4478, l_ankle_pitch: -0.3475, l_ankle_roll: 0.0135, r_hip_yaw: 0.0247, r_hip_roll: 0.1529, r_hip_pitch: 0.1227, r_knee: 0.7552, r_ankle_pitch: 0.808, r_ankle_roll: -0.0936}
- beat: 15.75
  pose: {head_pan: -0.0167, head_tilt: -0.0602, l_shoulder_pitch: 0.4601, l_shoulder_roll: 0.0321, l_elbow: 1.2455, r_shoulder_pitch: 0.9132, r_shoulder_roll: 0.1291, r_elbow: 0.6311, l_hip_yaw: 0.043,
    l_hip_roll: 0.0316, l_hip_pitch: 0.9677, l_knee: 0.441, l_ankle_pitch: -0.3466, l_ankle_roll: 0.0202, r_hip_yaw: 0.0623, r_hip_roll: 0.1365, r_hip_pitch: 0.1463, r_knee: 0.769, r_ankle_pitch: 0.8044,
    r_ankle_roll: -0.0864}
- beat: 15.875
  pose: {head_pan: -0.0181, head_tilt: -0.0602, l_shoulder_pitch: 0.4563, l_shoulder_roll: 0.0353, l_elbow: 1.2452, r_shoulder_pitch: 0.9104, r_shoulder_roll: 0.1354, r_elbow: 0.6267, l_hip_yaw: 0.0893,
    l_hip_roll: 0.013, l_hip_pitch: 0.9682, l_knee: 0.432, l_ankle_pitch: -0.3463, l_ankle_roll: 0.0275, r_hip_yaw: 0.1092, r_hip_roll: 0.1164, r_hip_pitch: 0.178, r_knee: 0.7862, r_ankle_pitch: 0.7994,
    r_ankle_roll: -0.0778}
- beat: 16
  pose: {head_pan: -0.0213, head_tilt: -0.0589, l_shoulder_pitch: 0.4474, l_shoulder_roll: 0.0478, l_elbow: 1.2496, r_shoulder_pitch: 0.907, r_shoulder_roll: 0.1498, r_elbow: 0.6197, l_hip_yaw: 0.1355,
    l_hip_roll: -0.001, l_hip_pitch: 0.9713, l_knee: 0.4239, l_ankle_pitch: -0.3463, l_ankle_roll: 0.0325, r_hip_yaw: 0.1562, r_hip_roll: 0.1, r_hip_pitch: 0.2099, r_knee: 0.8, r_ankle_pitch: 0.7922, r_ankle_roll: -0.0707}
