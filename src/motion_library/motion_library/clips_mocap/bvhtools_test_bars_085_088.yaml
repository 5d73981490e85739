# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_085_088
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 85-88, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0713, head_tilt: -0.1297, l_shoulder_pitch: 0.6508, l_shoulder_roll: 0.5485, l_elbow: 1.5039, r_shoulder_pitch: 1.4355, r_shoulder_roll: -0.2886, r_elbow: 2.0199, l_hip_yaw: 0.0436,
    l_hip_roll: -0.0445, l_hip_pitch: 0.0745, l_knee: 0.7032, l_ankle_pitch: 0.7126, l_ankle_roll: 0.0453, r_hip_yaw: 0.0522, r_hip_roll: 0.058, r_hip_pitch: 0.7787, r_knee: 0.5711, r_ankle_pitch: -0.1237,
    r_ankle_roll: -0.0576}
- beat: 0.125
  pose: {head_pan: -0.0702, head_tilt: -0.1313, l_shoulder_pitch: 0.6846, l_shoulder_roll: 0.5642, l_elbow: 1.4999, r_shoulder_pitch: 1.447, r_shoulder_roll: -0.2904, r_elbow: 2.0241, l_hip_yaw: 0.0265,
    l_hip_roll: -0.0434, l_hip_pitch: 0.0809, l_knee: 0.7043, l_ankle_pitch: 0.7088, l_ankle_roll: 0.0444, r_hip_yaw: 0.0353, r_hip_roll: 0.0593, r_hip_pitch: 0.7777, r_knee: 0.5702, r_ankle_pitch: -0.1219,
    r_ankle_roll: -0.0586}
- beat: 0.25
  pose: {head_pan: -0.0694, head_tilt: -0.1349, l_shoulder_pitch: 0.7121, l_shoulder_roll: 0.5755, l_elbow: 1.4961, r_shoulder_pitch: 1.4538, r_shoulder_roll: -0.2872, r_elbow: 2.0272, l_hip_yaw: 0.0047,
    l_hip_roll: -0.0413, l_hip_pitch: 0.0836, l_knee: 0.7031, l_ankle_pitch: 0.7043, l_ankle_roll: 0.0431, r_hip_yaw: 0.0135, r_hip_roll: 0.0613, r_hip_pitch: 0.7741, r_knee: 0.573, r_ankle_pitch: -0.1163,
    r_ankle_roll: -0.0599}
- beat: 0.375
  pose: {head_pan: -0.0689, head_tilt: -0.1403, l_shoulder_pitch: 0.7263, l_shoulder_roll: 0.5808, l_elbow: 1.4951, r_shoulder_pitch: 1.4541, r_shoulder_roll: -0.2798, r_elbow: 2.0292, l_hip_yaw: -0.02,
    l_hip_roll: -0.0385, l_hip_pitch: 0.0811, l_knee: 0.6994, l_ankle_pitch: 0.6994, l_ankle_roll: 0.0414, r_hip_yaw: -0.0117, r_hip_roll: 0.0639, r_hip_pitch: 0.7675, r_knee: 0.5798, r_ankle_pitch: -0.1065,
    r_ankle_roll: -0.0613}
- beat: 0.5
  pose: {head_pan: -0.0679, head_tilt: -0.1466, l_shoulder_pitch: 0.7264, l_shoulder_roll: 0.5794, l_elbow: 1.4955, r_shoulder_pitch: 1.4504, r_shoulder_roll: -0.2725, r_elbow: 2.0307, l_hip_yaw: -0.0479,
    l_hip_roll: -0.0353, l_hip_pitch: 0.0749, l_knee: 0.694, l_ankle_pitch: 0.6943, l_ankle_roll: 0.0396, r_hip_yaw: -0.0403, r_hip_roll: 0.0666, r_hip_pitch: 0.7586, r_knee: 0.5898, r_ankle_pitch: -0.0935,
    r_ankle_roll: -0.0626}
- beat: 0.625
  pose: {head_pan: -0.0662, head_tilt: -0.1526, l_shoulder_pitch: 0.7192, l_shoulder_roll: 0.5723, l_elbow: 1.494, r_shoulder_pitch: 1.45, r_shoulder_roll: -0.2711, r_elbow: 2.0327, l_hip_yaw: -0.0792,
    l_hip_roll: -0.0319, l_hip_pitch: 0.0695, l_knee: 0.6887, l_ankle_pitch: 0.6887, l_ankle_roll: 0.0376, r_hip_yaw: -0.0721, r_hip_roll: 0.0691, r_hip_pitch: 0.7492, r_knee: 0.5998, r_ankle_pitch: -0.0798,
    r_ankle_roll: -0.0636}
- beat: 0.75
  pose: {head_pan: -0.0648, head_tilt: -0.1565, l_shoulder_pitch: 0.7122, l_shoulder_roll: 0.5632, l_elbow: 1.4908, r_shoulder_pitch: 1.4575, r_shoulder_roll: -0.278, r_elbow: 2.0356, l_hip_yaw: -0.1125,
    l_hip_roll: -0.0277, l_hip_pitch: 0.0697, l_knee: 0.686, l_ankle_pitch: 0.6827, l_ankle_roll: 0.0353, r_hip_yaw: -0.1058, r_hip_roll: 0.0719, r_hip_pitch: 0.7414, r_knee: 0.6061, r_ankle_pitch: -0.0687,
    r_ankle_roll: -0.0644}
- beat: 0.875
  pose: {head_pan: -0.0642, head_tilt: -0.1577, l_shoulder_pitch: 0.7062, l_shoulder_roll: 0.5566, l_elbow: 1.4889, r_shoulder_pitch: 1.469, r_shoulder_roll: -0.288, r_elbow: 2.0382, l_hip_yaw: -0.1457,
    l_hip_roll: -0.0217, l_hip_pitch: 0.0768, l_knee: 0.6869, l_ankle_pitch: 0.6771, l_ankle_roll: 0.0323, r_hip_yaw: -0.1391, r_hip_roll: 0.0761, r_hip_pitch: 0.7359, r_knee: 0.6068, r_ankle_pitch: -0.062,
    r_ankle_roll: -0.0656}
- beat: 1
  pose: {head_pan: -0.0637, head_tilt: -0.1574, l_shoulder_pitch: 0.6982, l_shoulder_roll: 0.555, l_elbow: 1.4892, r_shoulder_pitch: 1.4765, r_shoulder_roll: -0.2926, r_elbow: 2.0381, l_hip_yaw: -0.1767,
    l_hip_roll: -0.0144, l_hip_pitch: 0.0874, l_knee: 0.6899, l_ankle_pitch: 0.672, l_ankle_roll: 0.0287, r_hip_yaw: -0.17, r_hip_roll: 0.0813, r_hip_pitch: 0.7322, r_knee: 0.6042, r_ankle_pitch: -0.0583,
    r_ankle_roll: -0.0672}
- beat: 1.125
  pose: {head_pan: -0.0624, head_tilt: -0.1568, l_shoulder_pitch: 0.6876, l_shoulder_roll: 0.5594, l_elbow: 1.4904, r_shoulder_pitch: 1.4779, r_shoulder_roll: -0.2899, r_elbow: 2.0362, l_hip_yaw: -0.2043,
    l_hip_roll: -0.0068, l_hip_pitch: 0.0987, l_knee: 0.6934, l_ankle_pitch: 0.6674, l_ankle_roll: 0.0249, r_hip_yaw: -0.1974, r_hip_roll: 0.0867, r_hip_pitch: 0.7297, r_knee: 0.6007, r_ankle_pitch: -0.056,
    r_ankle_roll: -0.0689}
- beat: 1.25
  pose: {head_pan: -0.0611, head_tilt: -0.1553, l_shoulder_pitch: 0.6805, l_shoulder_roll: 0.5685, l_elbow: 1.49, r_shoulder_pitch: 1.4785, r_shoulder_roll: -0.2863, r_elbow: 2.0362, l_hip_yaw: -0.2294,
    l_hip_roll: 0.0009, l_hip_pitch: 0.1098, l_knee: 0.6969, l_ankle_pitch: 0.6632, l_ankle_roll: 0.0209, r_hip_yaw: -0.2224, r_hip_roll: 0.0922, r_hip_pitch: 0.7278, r_knee: 0.5968, r_ankle_pitch: -0.0545,
    r_ankle_roll: -0.0706}
- beat: 1.375
  pose: {head_pan: -0.0601, head_tilt: -0.1524, l_shoulder_pitch: 0.6828, l_shoulder_roll: 0.5792, l_elbow: 1.4876, r_shoulder_pitch: 1.4803, r_shoulder_roll: -0.286, r_elbow: 2.039, l_hip_yaw: -0.252,
    l_hip_roll: 0.0086, l_hip_pitch: 0.1217, l_knee: 0.7007, l_ankle_pitch: 0.6593, l_ankle_roll: 0.017, r_hip_yaw: -0.2449, r_hip_roll: 0.0977, r_hip_pitch: 0.727, r_knee: 0.5921, r_ankle_pitch: -0.0541,
    r_ankle_roll: -0.0724}
- beat: 1.5
  pose: {head_pan: -0.0593, head_tilt: -0.1489, l_shoulder_pitch: 0.6901, l_shoulder_roll: 0.5868, l_elbow: 1.4867, r_shoulder_pitch: 1.4797, r_shoulder_roll: -0.2876, r_elbow: 2.0419, l_hip_yaw: -0.2721,
    l_hip_roll: 0.0153, l_hip_pitch: 0.1342, l_knee: 0.7044, l_ankle_pitch: 0.6553, l_ankle_roll: 0.0136, r_hip_yaw: -0.2647, r_hip_roll: 0.1022, r_hip_pitch: 0.7277, r_knee: 0.5871, r_ankle_pitch: -0.055,
    r_ankle_roll: -0.0737}
- beat: 1.625
  pose: {head_pan: -0.0585, head_tilt: -0.1463, l_shoulder_pitch: 0.6965, l_shoulder_roll: 0.5892, l_elbow: 1.4902, r_shoulder_pitch: 1.4718, r_shoulder_roll: -0.2886, r_elbow: 2.0424, l_hip_yaw: -0.2871,
    l_hip_roll: 0.0198, l_hip_pitch: 0.1452, l_knee: 0.7072, l_ankle_pitch: 0.6517, l_ankle_roll: 0.0112, r_hip_yaw: -0.2794, r_hip_roll: 0.1051, r_hip_pitch: 0.7295, r_knee: 0.5827, r_ankle_pitch: -0.0566,
    r_ankle_roll: -0.0744}
- beat: 1.75
  pose: {head_pan: -0.0578, head_tilt: -0.1452, l_shoulder_pitch: 0.7036, l_shoulder_roll: 0.5916, l_elbow: 1.4946, r_shoulder_pitch: 1.4598, r_shoulder_roll: -0.2881, r_elbow: 2.0401, l_hip_yaw: -0.2962,
    l_hip_roll: 0.0236, l_hip_pitch: 0.1532, l_knee: 0.7099, l_ankle_pitch: 0.6498, l_ankle_roll: 0.0094, r_hip_yaw: -0.2883, r_hip_roll: 0.1078, r_hip_pitch: 0.7309, r_knee: 0.5789, r_ankle_pitch: -0.0584,
    r_ankle_roll: -0.0752}
- beat: 1.875
  pose: {head_pan: -0.0573, head_tilt: -0.1453, l_shoulder_pitch: 0.717, l_shoulder_roll: 0.5975, l_elbow: 1.4957, r_shoulder_pitch: 1.4477, r_shoulder_roll: -0.2882, r_elbow: 2.0368, l_hip_yaw: -0.2966,
    l_hip_roll: 0.0291, l_hip_pitch: 0.1581, l_knee: 0.715, l_ankle_pitch: 0.6515, l_ankle_roll: 0.0072, r_hip_yaw: -0.2886, r_hip_roll: 0.1132, r_hip_pitch: 0.7306, r_knee: 0.5741, r_ankle_pitch: -0.0613,
    r_ankle_roll: -0.0772}
- beat: 2
  pose: {head_pan: -0.0567, head_tilt: -0.1458, l_shoulder_pitch: 0.7323, l_shoulder_roll: 0.6032, l_elbow: 1.4956, r_shoulder_pitch: 1.4367, r_shoulder_roll: -0.2921, r_elbow: 2.0369, l_hip_yaw: -0.2899,
    l_hip_roll: 0.0362, l_hip_pitch: 0.1607, l_knee: 0.7222, l_ankle_pitch: 0.6562, l_ankle_roll: 0.0049, r_hip_yaw: -0.2818, r_hip_roll: 0.1209, r_hip_pitch: 0.729, r_knee: 0.5684, r_ankle_pitch: -0.0653,
    r_ankle_roll: -0.0801}
- beat: 2.125
  pose: {head_pan: -0.0556, head_tilt: -0.1465, l_shoulder_pitch: 0.7391, l_shoulder_roll: 0.605, l_elbow: 1.499, r_shoulder_pitch: 1.4282, r_shoulder_roll: -0.301, r_elbow: 2.0423, l_hip_yaw: -0.2743,
    l_hip_roll: 0.042, l_hip_pitch: 0.1608, l_knee: 0.7299, l_ankle_pitch: 0.6634, l_ankle_roll: 0.0036, r_hip_yaw: -0.2661, r_hip_roll: 0.1282, r_hip_pitch: 0.7279, r_knee: 0.5624, r_ankle_pitch: -0.0705,
    r_ankle_roll: -0.0829}
- beat: 2.25
  pose: {head_pan: -0.0541, head_tilt: -0.1469, l_shoulder_pitch: 0.736, l_shoulder_roll: 0.6053, l_elbow: 1.5043, r_shoulder_pitch: 1.4254, r_shoulder_roll: -0.3111, r_elbow: 2.0487, l_hip_yaw: -0.25,
    l_hip_roll: 0.0444, l_hip_pitch: 0.1603, l_knee: 0.7372, l_ankle_pitch: 0.6715, l_ankle_roll: 0.0039, r_hip_yaw: -0.2415, r_hip_roll: 0.1329, r_hip_pitch: 0.7295, r_knee: 0.5562, r_ankle_pitch: -0.078,
    r_ankle_roll: -0.0849}
- beat: 2.375
  pose: {head_pan: -0.0529, head_tilt: -0.1463, l_shoulder_pitch: 0.7291, l_shoulder_roll: 0.607, l_elbow: 1.5056, r_shoulder_pitch: 1.4293, r_shoulder_roll: -0.3184, r_elbow: 2.0527, l_hip_yaw: -0.2161,
    l_hip_roll: 0.0423, l_hip_pitch: 0.1604, l_knee: 0.7437, l_ankle_pitch: 0.68, l_ankle_roll: 0.0062, r_hip_yaw: -0.2071, r_hip_roll: 0.1337, r_hip_pitch: 0.7352, r_knee: 0.549, r_ankle_pitch: -0.0887,
    r_ankle_roll: -0.0856}
- beat: 2.5
  pose: {head_pan: -0.0528, head_tilt: -0.1454, l_shoulder_pitch: 0.7261, l_shoulder_roll: 0.6093, l_elbow: 1.5002, r_shoulder_pitch: 1.435, r_shoulder_roll: -0.3239, r_elbow: 2.0551, l_hip_yaw: -0.1752,
    l_hip_roll: 0.0361, l_hip_pitch: 0.1601, l_knee: 0.7491, l_ankle_pitch: 0.6887, l_ankle_roll: 0.01, r_hip_yaw: -0.1657, r_hip_roll: 0.1307, r_hip_pitch: 0.7437, r_knee: 0.5419, r_ankle_pitch: -0.1014,
    r_ankle_roll: -0.085}
- beat: 2.625
  pose: {head_pan: -0.0539, head_tilt: -0.145, l_shoulder_pitch: 0.7292, l_shoulder_roll: 0.6093, l_elbow: 1.4908, r_shoulder_pitch: 1.4393, r_shoulder_roll: -0.3308, r_elbow: 2.0586, l_hip_yaw: -0.1303,
    l_hip_roll: 0.026, l_hip_pitch: 0.1573, l_knee: 0.752, l_ankle_pitch: 0.697, l_ankle_roll: 0.0153, r_hip_yaw: -0.1202, r_hip_roll: 0.1235, r_hip_pitch: 0.7537, r_knee: 0.5364, r_ankle_pitch: -0.1142,
    r_ankle_roll: -0.0827}
- beat: 2.75
  pose: {head_pan: -0.056, head_tilt: -0.1449, l_shoulder_pitch: 0.7369, l_shoulder_roll: 0.608, l_elbow: 1.4823, r_shoulder_pitch: 1.4426, r_shoulder_roll: -0.3395, r_elbow: 2.063, l_hip_yaw: -0.0837,
    l_hip_roll: 0.0135, l_hip_pitch: 0.1516, l_knee: 0.7523, l_ankle_pitch: 0.7048, l_ankle_roll: 0.0212, r_hip_yaw: -0.0732, r_hip_roll: 0.1133, r_hip_pitch: 0.7637, r_knee: 0.5329, r_ankle_pitch: -0.126,
    r_ankle_roll: -0.0791}
- beat: 2.875
  pose: {head_pan: -0.0585, head_tilt: -0.1439, l_shoulder_pitch: 0.7497, l_shoulder_roll: 0.6062, l_elbow: 1.477, r_shoulder_pitch: 1.4453, r_shoulder_roll: -0.3479, r_elbow: 2.0656, l_hip_yaw: -0.0374,
    l_hip_roll: 0.0008, l_hip_pitch: 0.1448, l_knee: 0.7518, l_ankle_pitch: 0.7124, l_ankle_roll: 0.0271, r_hip_yaw: -0.0266, r_hip_roll: 0.1022, r_hip_pitch: 0.7734, r_knee: 0.5301, r_ankle_pitch: -0.1373,
    r_ankle_roll: -0.0748}
- beat: 3
  pose: {head_pan: -0.0608, head_tilt: -0.1416, l_shoulder_pitch: 0.7681, l_shoulder_roll: 0.6015, l_elbow: 1.475, r_shoulder_pitch: 1.4456, r_shoulder_roll: -0.355, r_elbow: 2.0663, l_hip_yaw: 0.0066,
    l_hip_roll: -0.0103, l_hip_pitch: 0.1395, l_knee: 0.7525, l_ankle_pitch: 0.7201, l_ankle_roll: 0.0322, r_hip_yaw: 0.0176, r_hip_roll: 0.0917, r_hip_pitch: 0.7827, r_knee: 0.5264, r_ankle_pitch: -0.1488,
    r_ankle_roll: -0.0704}
- beat: 3.125
  pose: {head_pan: -0.0626, head_tilt: -0.1384, l_shoulder_pitch: 0.7901, l_shoulder_roll: 0.593, l_elbow: 1.4752, r_shoulder_pitch: 1.4428, r_shoulder_roll: -0.3609, r_elbow: 2.0666, l_hip_yaw: 0.0468,
    l_hip_roll: -0.0188, l_hip_pitch: 0.1363, l_knee: 0.7551, l_ankle_pitch: 0.7279, l_ankle_roll: 0.036, r_hip_yaw: 0.058, r_hip_roll: 0.0833, r_hip_pitch: 0.7912, r_knee: 0.5215, r_ankle_pitch: -0.1602,
    r_ankle_roll: -0.0666}
- beat: 3.25
  pose: {head_pan: -0.0635, head_tilt: -0.1354, l_shoulder_pitch: 0.8123, l_shoulder_roll: 0.5816, l_elbow: 1.4761, r_shoulder_pitch: 1.4376, r_shoulder_roll: -0.3644, r_elbow: 2.0655, l_hip_yaw: 0.0823,
    l_hip_roll: -0.0246, l_hip_pitch: 0.1327, l_knee: 0.7581, l_ankle_pitch: 0.7355, l_ankle_roll: 0.0388, r_hip_yaw: 0.0936, r_hip_roll: 0.0769, r_hip_pitch: 0.7977, r_knee: 0.5173, r_ankle_pitch: -0.1699,
    r_ankle_roll: -0.0633}
- beat: 3.375
  pose: {head_pan: -0.0639, head_tilt: -0.1341, l_shoulder_pitch: 0.8308, l_shoulder_roll: 0.5675, l_elbow: 1.476, r_shoulder_pitch: 1.4297, r_shoulder_roll: -0.3648, r_elbow: 2.062, l_hip_yaw: 0.1137,
    l_hip_roll: -0.0293, l_hip_pitch: 0.1246, l_knee: 0.7579, l_ankle_pitch: 0.742, l_ankle_roll: 0.0409, r_hip_yaw: 0.1247, r_hip_roll: 0.0713, r_hip_pitch: 0.8013, r_knee: 0.5167, r_ankle_pitch: -0.1757,
    r_ankle_roll: -0.0602}
- beat: 3.5
  pose: {head_pan: -0.064, head_tilt: -0.1347, l_shoulder_pitch: 0.8394, l_shoulder_roll: 0.5491, l_elbow: 1.4763, r_shoulder_pitch: 1.4165, r_shoulder_roll: -0.3635, r_elbow: 2.0583, l_hip_yaw: 0.1401,
    l_hip_roll: -0.0341, l_hip_pitch: 0.1076, l_knee: 0.7507, l_ankle_pitch: 0.7459, l_ankle_roll: 0.043, r_hip_yaw: 0.1504, r_hip_roll: 0.0655, r_hip_pitch: 0.8012, r_knee: 0.5232, r_ankle_pitch: -0.175,
    r_ankle_roll: -0.0571}
- beat: 3.625
  pose: {head_pan: -0.0635, head_tilt: -0.1361, l_shoulder_pitch: 0.8373, l_shoulder_roll: 0.526, l_elbow: 1.4783, r_shoulder_pitch: 1.401, r_shoulder_roll: -0.3647, r_elbow: 2.0585, l_hip_yaw: 0.1608,
    l_hip_roll: -0.0399, l_hip_pitch: 0.0832, l_knee: 0.7366, l_ankle_pitch: 0.7469, l_ankle_roll: 0.0455, r_hip_yaw: 0.1701, r_hip_roll: 0.0588, r_hip_pitch: 0.7983, r_knee: 0.5365, r_ankle_pitch: -0.1681,
    r_ankle_roll: -0.0536}
- beat: 3.75
  pose: {head_pan: -0.0619, head_tilt: -0.1374, l_shoulder_pitch: 0.828, l_shoulder_roll: 0.4961, l_elbow: 1.4811, r_shoulder_pitch: 1.3914, r_shoulder_roll: -0.3703, r_elbow: 2.0632, l_hip_yaw: 0.1725,
    l_hip_roll: -0.0483, l_hip_pitch: 0.0569, l_knee: 0.7176, l_ankle_pitch: 0.7441, l_ankle_roll: 0.0491, r_hip_yaw: 0.1807, r_hip_roll: 0.0498, r_hip_pitch: 0.7948, r_knee: 0.5548, r_ankle_pitch: -0.1567,
    r_ankle_roll: -0.0494}
- beat: 3.875
  pose: {head_pan: -0.0593, head_tilt: -0.1384, l_shoulder_pitch: 0.8195, l_shoulder_roll: 0.4592, l_elbow: 1.4815, r_shoulder_pitch: 1.391, r_shoulder_roll: -0.3759, r_elbow: 2.0676, l_hip_yaw: 0.1759,
    l_hip_roll: -0.0592, l_hip_pitch: 0.0365, l_knee: 0.6996, l_ankle_pitch: 0.7388, l_ankle_roll: 0.0536, r_hip_yaw: 0.1833, r_hip_roll: 0.0387, r_hip_pitch: 0.7933, r_knee: 0.572, r_ankle_pitch: -0.1457,
    r_ankle_roll: -0.0446}
- beat: 4
  pose: {head_pan: -0.056, head_tilt: -0.1383, l_shoulder_pitch: 0.818, l_shoulder_roll: 0.4168, l_elbow: 1.4751, r_shoulder_pitch: 1.398, r_shoulder_roll: -0.3755, r_elbow: 2.0668, l_hip_yaw: 0.1698, l_hip_roll: -0.0698,
    l_hip_pitch: 0.0286, l_knee: 0.6882, l_ankle_pitch: 0.7326, l_ankle_roll: 0.058, r_hip_yaw: 0.177, r_hip_roll: 0.0284, r_hip_pitch: 0.7941, r_knee: 0.5825, r_ankle_pitch: -0.1388, r_ankle_roll: -0.0404}
- beat: 4.125
  pose: {head_pan: -0.053, head_tilt: -0.1369, l_shoulder_pitch: 0.8235, l_shoulder_roll: 0.3763, l_elbow: 1.4635, r_shoulder_pitch: 1.4055, r_shoulder_roll: -0.3687, r_elbow: 2.0606, l_hip_yaw: 0.1581,
    l_hip_roll: -0.077, l_hip_pitch: 0.0303, l_knee: 0.6837, l_ankle_pitch: 0.7271, l_ankle_roll: 0.0612, r_hip_yaw: 0.1654, r_hip_roll: 0.0218, r_hip_pitch: 0.7954, r_knee: 0.5859, r_ankle_pitch: -0.136,
    r_ankle_roll: -0.0379}
- beat: 4.25
  pose: {head_pan: -0.0504, head_tilt: -0.1349, l_shoulder_pitch: 0.8298, l_shoulder_roll: 0.3462, l_elbow: 1.4523, r_shoulder_pitch: 1.4107, r_shoulder_roll: -0.3566, r_elbow: 2.0486, l_hip_yaw: 0.1442,
    l_hip_roll: -0.0797, l_hip_pitch: 0.0382, l_knee: 0.6851, l_ankle_pitch: 0.7233, l_ankle_roll: 0.0625, r_hip_yaw: 0.1518, r_hip_roll: 0.0198, r_hip_pitch: 0.7963, r_knee: 0.5836, r_ankle_pitch: -0.1364,
    r_ankle_roll: -0.0372}
- beat: 4.375
  pose: {head_pan: -0.0478, head_tilt: -0.1323, l_shoulder_pitch: 0.8312, l_shoulder_roll: 0.329, l_elbow: 1.4447, r_shoulder_pitch: 1.4117, r_shoulder_roll: -0.345, r_elbow: 2.0333, l_hip_yaw: 0.132, l_hip_roll: -0.0797,
    l_hip_pitch: 0.0476, l_knee: 0.6889, l_ankle_pitch: 0.721, l_ankle_roll: 0.0627, r_hip_yaw: 0.14, r_hip_roll: 0.0203, r_hip_pitch: 0.7969, r_knee: 0.579, r_ankle_pitch: -0.1383, r_ankle_roll: -0.0376}
- beat: 4.5
  pose: {head_pan: -0.0462, head_tilt: -0.1286, l_shoulder_pitch: 0.8288, l_shoulder_roll: 0.3264, l_elbow: 1.4373, r_shoulder_pitch: 1.4019, r_shoulder_roll: -0.3398, r_elbow: 2.015, l_hip_yaw: 0.123,
    l_hip_roll: -0.0777, l_hip_pitch: 0.0577, l_knee: 0.6946, l_ankle_pitch: 0.7203, l_ankle_roll: 0.062, r_hip_yaw: 0.1313, r_hip_roll: 0.0227, r_hip_pitch: 0.7975, r_knee: 0.5726, r_ankle_pitch: -0.1417,
    r_ankle_roll: -0.0388}
- beat: 4.625
  pose: {head_pan: -0.0455, head_tilt: -0.1235, l_shoulder_pitch: 0.8237, l_shoulder_roll: 0.3333, l_elbow: 1.4276, r_shoulder_pitch: 1.3773, r_shoulder_roll: -0.3416, r_elbow: 1.9924, l_hip_yaw: 0.1169,
    l_hip_roll: -0.0748, l_hip_pitch: 0.0686, l_knee: 0.7018, l_ankle_pitch: 0.7206, l_ankle_roll: 0.0609, r_hip_yaw: 0.1257, r_hip_roll: 0.0258, r_hip_pitch: 0.7986, r_knee: 0.5649, r_ankle_pitch: -0.1465,
    r_ankle_roll: -0.0402}
- beat: 4.75
  pose: {head_pan: -0.0451, head_tilt: -0.1166, l_shoulder_pitch: 0.8129, l_shoulder_roll: 0.3428, l_elbow: 1.4154, r_shoulder_pitch: 1.3361, r_shoulder_roll: -0.3494, r_elbow: 1.9618, l_hip_yaw: 0.1133,
    l_hip_roll: -0.0729, l_hip_pitch: 0.0796, l_knee: 0.7089, l_ankle_pitch: 0.7213, l_ankle_roll: 0.0602, r_hip_yaw: 0.1226, r_hip_roll: 0.0279, r_hip_pitch: 0.8007, r_knee: 0.5569, r_ankle_pitch: -0.152,
    r_ankle_roll: -0.041}
- beat: 4.875
  pose: {head_pan: -0.0445, head_tilt: -0.1083, l_shoulder_pitch: 0.7959, l_shoulder_roll: 0.3489, l_elbow: 1.401, r_shoulder_pitch: 1.2804, r_shoulder_roll: -0.3625, r_elbow: 1.9191, l_hip_yaw: 0.111,
    l_hip_roll: -0.0724, l_hip_pitch: 0.0889, l_knee: 0.7146, l_ankle_pitch: 0.7217, l_ankle_roll: 0.0601, r_hip_yaw: 0.1207, r_hip_roll: 0.0284, r_hip_pitch: 0.8032, r_knee: 0.5505, r_ankle_pitch: -0.1569,
    r_ankle_roll: -0.0411}
- beat: 5
  pose: {head_pan: -0.0439, head_tilt: -0.0998, l_shoulder_pitch: 0.7759, l_shoulder_roll: 0.3486, l_elbow: 1.3831, r_shoulder_pitch: 1.2118, r_shoulder_roll: -0.3813, r_elbow: 1.8645, l_hip_yaw: 0.1082,
    l_hip_roll: -0.0714, l_hip_pitch: 0.0959, l_knee: 0.7192, l_ankle_pitch: 0.7221, l_ankle_roll: 0.0601, r_hip_yaw: 0.1182, r_hip_roll: 0.0296, r_hip_pitch: 0.8045, r_knee: 0.5458, r_ankle_pitch: -0.1601,
    r_ankle_roll: -0.0413}
- beat: 5.125
  pose: {head_pan: -0.0433, head_tilt: -0.0914, l_shoulder_pitch: 0.7547, l_shoulder_roll: 0.3395, l_elbow: 1.3587, r_shoulder_pitch: 1.1295, r_shoulder_roll: -0.4078, r_elbow: 1.8077, l_hip_yaw: 0.1028,
    l_hip_roll: -0.0676, l_hip_pitch: 0.1007, l_knee: 0.7237, l_ankle_pitch: 0.7229, l_ankle_roll: 0.0594, r_hip_yaw: 0.1129, r_hip_roll: 0.0335, r_hip_pitch: 0.8034, r_knee: 0.5425, r_ankle_pitch: -0.1612,
    r_ankle_roll: -0.0423}
- beat: 5.25
  pose: {head_pan: -0.0424, head_tilt: -0.083, l_shoulder_pitch: 0.7253, l_shoulder_roll: 0.3213, l_elbow: 1.3262, r_shoulder_pitch: 1.0278, r_shoulder_roll: -0.4412, r_elbow: 1.7544, l_hip_yaw: 0.0945,
    l_hip_roll: -0.0615, l_hip_pitch: 0.1016, l_knee: 0.7263, l_ankle_pitch: 0.7237, l_ankle_roll: 0.0579, r_hip_yaw: 0.1045, r_hip_roll: 0.0399, r_hip_pitch: 0.7996, r_knee: 0.5419, r_ankle_pitch: -0.1587,
    r_ankle_roll: -0.044}
- beat: 5.375
  pose: {head_pan: -0.0415, head_tilt: -0.0751, l_shoulder_pitch: 0.6768, l_shoulder_roll: 0.2992, l_elbow: 1.2878, r_shoulder_pitch: 0.9085, r_shoulder_roll: -0.4735, r_elbow: 1.7, l_hip_yaw: 0.0863, l_hip_roll: -0.0537,
    l_hip_pitch: 0.0975, l_knee: 0.7263, l_ankle_pitch: 0.7248, l_ankle_roll: 0.0559, r_hip_yaw: 0.0961, r_hip_roll: 0.048, r_hip_pitch: 0.7936, r_knee: 0.5446, r_ankle_pitch: -0.1531, r_ankle_roll: -0.0462}
- beat: 5.5
  pose: {head_pan: -0.0409, head_tilt: -0.0677, l_shoulder_pitch: 0.6082, l_shoulder_roll: 0.2799, l_elbow: 1.2461, r_shoulder_pitch: 0.7828, r_shoulder_roll: -0.4932, r_elbow: 1.6357, l_hip_yaw: 0.0816,
    l_hip_roll: -0.0445, l_hip_pitch: 0.0924, l_knee: 0.7263, l_ankle_pitch: 0.727, l_ankle_roll: 0.0533, r_hip_yaw: 0.0911, r_hip_roll: 0.0573, r_hip_pitch: 0.7877, r_knee: 0.5469, r_ankle_pitch: -0.1476,
    r_ankle_roll: -0.049}
- beat: 5.625
  pose: {head_pan: -0.04, head_tilt: -0.0601, l_shoulder_pitch: 0.5239, l_shoulder_roll: 0.2636, l_elbow: 1.1987, r_shoulder_pitch: 0.6563, r_shoulder_roll: -0.492, r_elbow: 1.5512, l_hip_yaw: 0.0815, l_hip_roll: -0.0364,
    l_hip_pitch: 0.0906, l_knee: 0.7271, l_ankle_pitch: 0.73, l_ankle_roll: 0.0508, r_hip_yaw: 0.0911, r_hip_roll: 0.0655, r_hip_pitch: 0.7852, r_knee: 0.5466, r_ankle_pitch: -0.1449, r_ankle_roll: -0.0515}
- beat: 5.75
  pose: {head_pan: -0.0388, head_tilt: -0.0531, l_shoulder_pitch: 0.4344, l_shoulder_roll: 0.2458, l_elbow: 1.144, r_shoulder_pitch: 0.5346, r_shoulder_roll: -0.475, r_elbow: 1.4471, l_hip_yaw: 0.0853,
    l_hip_roll: -0.032, l_hip_pitch: 0.0902, l_knee: 0.7262, l_ankle_pitch: 0.7321, l_ankle_roll: 0.0495, r_hip_yaw: 0.0951, r_hip_roll: 0.0696, r_hip_pitch: 0.7862, r_knee: 0.546, r_ankle_pitch: -0.1439,
    r_ankle_roll: -0.0526}
- beat: 5.875
  pose: {head_pan: -0.0382, head_tilt: -0.0489, l_shoulder_pitch: 0.352, l_shoulder_roll: 0.2243, l_elbow: 1.0764, r_shoulder_pitch: 0.4312, r_shoulder_roll: -0.4491, r_elbow: 1.3268, l_hip_yaw: 0.0902,
    l_hip_roll: -0.0313, l_hip_pitch: 0.089, l_knee: 0.722, l_ankle_pitch: 0.7326, l_ankle_roll: 0.0494, r_hip_yaw: 0.1004, r_hip_roll: 0.0701, r_hip_pitch: 0.7892, r_knee: 0.5469, r_ankle_pitch: -0.1425,
    r_ankle_roll: -0.0525}
- beat: 6
  pose: {head_pan: -0.0387, head_tilt: -0.0475, l_shoulder_pitch: 0.2888, l_shoulder_roll: 0.2043, l_elbow: 0.9948, r_shoulder_pitch: 0.3509, r_shoulder_roll: -0.4211, r_elbow: 1.2011, l_hip_yaw: 0.0915,
    l_hip_roll: -0.0308, l_hip_pitch: 0.0876, l_knee: 0.717, l_ankle_pitch: 0.7321, l_ankle_roll: 0.0493, r_hip_yaw: 0.102, r_hip_roll: 0.0705, r_hip_pitch: 0.7914, r_knee: 0.5486, r_ankle_pitch: -0.1399,
    r_ankle_roll: -0.0526}
- beat: 6.125
  pose: {head_pan: -0.0402, head_tilt: -0.048, l_shoulder_pitch: 0.257, l_shoulder_roll: 0.1995, l_elbow: 0.8977, r_shoulder_pitch: 0.291, r_shoulder_roll: -0.3872, r_elbow: 1.0738, l_hip_yaw: 0.0854, l_hip_roll: -0.0277,
    l_hip_pitch: 0.0892, l_knee: 0.7145, l_ankle_pitch: 0.7309, l_ankle_roll: 0.0478, r_hip_yaw: 0.0961, r_hip_roll: 0.0737, r_hip_pitch: 0.792, r_knee: 0.5491, r_ankle_pitch: -0.137, r_ankle_roll: -0.0542}
- beat: 6.25
  pose: {head_pan: -0.0417, head_tilt: -0.0485, l_shoulder_pitch: 0.2492, l_shoulder_roll: 0.2151, l_elbow: 0.7944, r_shoulder_pitch: 0.2382, r_shoulder_roll: -0.3446, r_elbow: 0.9464, l_hip_yaw: 0.074,
    l_hip_roll: -0.0215, l_hip_pitch: 0.0957, l_knee: 0.7156, l_ankle_pitch: 0.7296, l_ankle_roll: 0.0446, r_hip_yaw: 0.0852, r_hip_roll: 0.08, r_hip_pitch: 0.7922, r_knee: 0.5467, r_ankle_pitch: -0.1354,
    r_ankle_roll: -0.0575}
- beat: 6.375
  pose: {head_pan: -0.0424, head_tilt: -0.0477, l_shoulder_pitch: 0.2602, l_shoulder_roll: 0.2546, l_elbow: 0.7011, r_shoulder_pitch: 0.1871, r_shoulder_roll: -0.2972, r_elbow: 0.8195, l_hip_yaw: 0.0588,
    l_hip_roll: -0.0127, l_hip_pitch: 0.1085, l_knee: 0.7208, l_ankle_pitch: 0.7286, l_ankle_roll: 0.0398, r_hip_yaw: 0.0707, r_hip_roll: 0.0889, r_hip_pitch: 0.7932, r_knee: 0.5403, r_ankle_pitch: -0.1362,
    r_ankle_roll: -0.0625}
- beat: 6.5
  pose: {head_pan: -0.042, head_tilt: -0.0448, l_shoulder_pitch: 0.2706, l_shoulder_roll: 0.309, l_elbow: 0.638, r_shoulder_pitch: 0.1339, r_shoulder_roll: -0.2569, r_elbow: 0.6967, l_hip_yaw: 0.0438, l_hip_roll: -0.0037,
    l_hip_pitch: 0.1247, l_knee: 0.7273, l_ankle_pitch: 0.7275, l_ankle_roll: 0.0348, r_hip_yaw: 0.0566, r_hip_roll: 0.0979, r_hip_pitch: 0.796, r_knee: 0.5321, r_ankle_pitch: -0.1385, r_ankle_roll: -0.0676}
- beat: 6.625
  pose: {head_pan: -0.0408, head_tilt: -0.0403, l_shoulder_pitch: 0.2594, l_shoulder_roll: 0.3736, l_elbow: 0.6208, r_shoulder_pitch: 0.0791, r_shoulder_roll: -0.2329, r_elbow: 0.6006, l_hip_yaw: 0.0354,
    l_hip_roll: 0.0025, l_hip_pitch: 0.1397, l_knee: 0.732, l_ankle_pitch: 0.7267, l_ankle_roll: 0.0308, r_hip_yaw: 0.0492, r_hip_roll: 0.1039, r_hip_pitch: 0.8014, r_knee: 0.5244, r_ankle_pitch: -0.1418,
    r_ankle_roll: -0.0715}
- beat: 6.75
  pose: {head_pan: -0.0399, head_tilt: -0.0378, l_shoulder_pitch: 0.2189, l_shoulder_roll: 0.438, l_elbow: 0.6295, r_shoulder_pitch: 0.0277, r_shoulder_roll: -0.2218, r_elbow: 0.5544, l_hip_yaw: 0.037,
    l_hip_roll: 0.0048, l_hip_pitch: 0.1479, l_knee: 0.7327, l_ankle_pitch: 0.7268, l_ankle_roll: 0.0284, r_hip_yaw: 0.0516, r_hip_roll: 0.106, r_hip_pitch: 0.8074, r_knee: 0.5201, r_ankle_pitch: -0.1445,
    r_ankle_roll: -0.0739}
- beat: 6.875
  pose: {head_pan: -0.0388, head_tilt: -0.0407, l_shoulder_pitch: 0.1509, l_shoulder_roll: 0.4874, l_elbow: 0.6427, r_shoulder_pitch: -0.0135, r_shoulder_roll: -0.2172, r_elbow: 0.5532, l_hip_yaw: 0.0479,
    l_hip_roll: 0.0025, l_hip_pitch: 0.1426, l_knee: 0.7257, l_ankle_pitch: 0.7271, l_ankle_roll: 0.0279, r_hip_yaw: 0.0626, r_hip_roll: 0.1036, r_hip_pitch: 0.8113, r_knee: 0.5236, r_ankle_pitch: -0.1429,
    r_ankle_roll: -0.0742}
- beat: 7
  pose: {head_pan: -0.0361, head_tilt: -0.0471, l_shoulder_pitch: 0.077, l_shoulder_roll: 0.5105, l_elbow: 0.6521, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.214, r_elbow: 0.5597, l_hip_yaw: 0.0588,
    l_hip_roll: -0.0047, l_hip_pitch: 0.125, l_knee: 0.7097, l_ankle_pitch: 0.7251, l_ankle_roll: 0.0296, r_hip_yaw: 0.0731, r_hip_roll: 0.0964, r_hip_pitch: 0.8122, r_knee: 0.5365, r_ankle_pitch: -0.1346,
    r_ankle_roll: -0.0724}
- beat: 7.125
  pose: {head_pan: -0.0315, head_tilt: -0.0529, l_shoulder_pitch: 0.023, l_shoulder_roll: 0.4995, l_elbow: 0.6642, r_shoulder_pitch: -0.0688, r_shoulder_roll: -0.2139, r_elbow: 0.5552, l_hip_yaw: 0.059,
    l_hip_roll: -0.0176, l_hip_pitch: 0.1049, l_knee: 0.688, l_ankle_pitch: 0.7181, l_ankle_roll: 0.0341, r_hip_yaw: 0.0728, r_hip_roll: 0.0836, r_hip_pitch: 0.8127, r_knee: 0.5556, r_ankle_pitch: -0.1216,
    r_ankle_roll: -0.068}
- beat: 7.25
  pose: {head_pan: -0.026, head_tilt: -0.0559, l_shoulder_pitch: -0.005, l_shoulder_roll: 0.459, l_elbow: 0.6905, r_shoulder_pitch: -0.078, r_shoulder_roll: -0.2194, r_elbow: 0.541, l_hip_yaw: 0.0456, l_hip_roll: -0.0328,
    l_hip_pitch: 0.0922, l_knee: 0.6683, l_ankle_pitch: 0.7076, l_ankle_roll: 0.0403, r_hip_yaw: 0.0591, r_hip_roll: 0.0687, r_hip_pitch: 0.8141, r_knee: 0.5737, r_ankle_pitch: -0.1087, r_ankle_roll: -0.0621}
- beat: 7.375
  pose: {head_pan: -0.0217, head_tilt: -0.0562, l_shoulder_pitch: -0.016, l_shoulder_roll: 0.4036, l_elbow: 0.7327, r_shoulder_pitch: -0.0679, r_shoulder_roll: -0.2325, r_elbow: 0.5277, l_hip_yaw: 0.0224,
    l_hip_roll: -0.0438, l_hip_pitch: 0.09, l_knee: 0.6567, l_ankle_pitch: 0.6974, l_ankle_roll: 0.0456, r_hip_yaw: 0.0358, r_hip_roll: 0.0579, r_hip_pitch: 0.8148, r_knee: 0.5848, r_ankle_pitch: -0.0993,
    r_ankle_roll: -0.0569}
- beat: 7.5
  pose: {head_pan: -0.019, head_tilt: -0.0551, l_shoulder_pitch: -0.019, l_shoulder_roll: 0.3458, l_elbow: 0.7776, r_shoulder_pitch: -0.0375, r_shoulder_roll: -0.2568, r_elbow: 0.5258, l_hip_yaw: -0.0048,
    l_hip_roll: -0.048, l_hip_pitch: 0.0959, l_knee: 0.6542, l_ankle_pitch: 0.6895, l_ankle_roll: 0.049, r_hip_yaw: 0.0086, r_hip_roll: 0.0536, r_hip_pitch: 0.8135, r_knee: 0.5879, r_ankle_pitch: -0.0944,
    r_ankle_roll: -0.0535}
- beat: 7.625
  pose: {head_pan: -0.0161, head_tilt: -0.0535, l_shoulder_pitch: -0.0201, l_shoulder_roll: 0.2884, l_elbow: 0.8081, r_shoulder_pitch: 0.0084, r_shoulder_roll: -0.2941, r_elbow: 0.5407, l_hip_yaw: -0.03,
    l_hip_roll: -0.0482, l_hip_pitch: 0.106, l_knee: 0.6574, l_ankle_pitch: 0.684, l_ankle_roll: 0.0511, r_hip_yaw: -0.0165, r_hip_roll: 0.0531, r_hip_pitch: 0.8112, r_knee: 0.5853, r_ankle_pitch: -0.0934,
    r_ankle_roll: -0.0512}
- beat: 7.75
  pose: {head_pan: -0.0126, head_tilt: -0.0514, l_shoulder_pitch: -0.02, l_shoulder_roll: 0.2315, l_elbow: 0.8143, r_shoulder_pitch: 0.0677, r_shoulder_roll: -0.3437, r_elbow: 0.5712, l_hip_yaw: -0.0492,
    l_hip_roll: -0.0462, l_hip_pitch: 0.1193, l_knee: 0.6651, l_ankle_pitch: 0.681, l_ankle_roll: 0.0526, r_hip_yaw: -0.0355, r_hip_roll: 0.0548, r_hip_pitch: 0.8097, r_knee: 0.5777, r_ankle_pitch: -0.0967,
    r_ankle_roll: -0.0494}
- beat: 7.875
  pose: {head_pan: -0.0096, head_tilt: -0.0487, l_shoulder_pitch: -0.0137, l_shoulder_roll: 0.1804, l_elbow: 0.7921, r_shoulder_pitch: 0.1382, r_shoulder_roll: -0.399, r_elbow: 0.6036, l_hip_yaw: -0.0619,
    l_hip_roll: -0.0425, l_hip_pitch: 0.1359, l_knee: 0.6769, l_ankle_pitch: 0.6804, l_ankle_roll: 0.0534, r_hip_yaw: -0.0477, r_hip_roll: 0.0582, r_hip_pitch: 0.8096, r_knee: 0.5657, r_ankle_pitch: -0.1044,
    r_ankle_roll: -0.0483}
- beat: 8
  pose: {head_pan: -0.0081, head_tilt: -0.0459, l_shoulder_pitch: 0.0039, l_shoulder_roll: 0.1447, l_elbow: 0.7328, r_shoulder_pitch: 0.2165, r_shoulder_roll: -0.4506, r_elbow: 0.6261, l_hip_yaw: -0.0674,
    l_hip_roll: -0.0372, l_hip_pitch: 0.1552, l_knee: 0.6924, l_ankle_pitch: 0.6824, l_ankle_roll: 0.0533, r_hip_yaw: -0.0527, r_hip_roll: 0.0633, r_hip_pitch: 0.8113, r_knee: 0.5502, r_ankle_pitch: -0.1157,
    r_ankle_roll: -0.0483}
- beat: 8.125
  pose: {head_pan: -0.0078, head_tilt: -0.0434, l_shoulder_pitch: 0.0255, l_shoulder_roll: 0.1248, l_elbow: 0.6558, r_shoulder_pitch: 0.2895, r_shoulder_roll: -0.4907, r_elbow: 0.6413, l_hip_yaw: -0.068,
    l_hip_roll: -0.0313, l_hip_pitch: 0.1738, l_knee: 0.7084, l_ankle_pitch: 0.6859, l_ankle_roll: 0.0524, r_hip_yaw: -0.0527, r_hip_roll: 0.0691, r_hip_pitch: 0.814, r_knee: 0.5348, r_ankle_pitch: -0.1275,
    r_ankle_roll: -0.0492}
- beat: 8.25
  pose: {head_pan: -0.0082, head_tilt: -0.0408, l_shoulder_pitch: 0.0383, l_shoulder_roll: 0.1205, l_elbow: 0.5923, r_shoulder_pitch: 0.3447, r_shoulder_roll: -0.5144, r_elbow: 0.657, l_hip_yaw: -0.0633,
    l_hip_roll: -0.0254, l_hip_pitch: 0.1877, l_knee: 0.7224, l_ankle_pitch: 0.6908, l_ankle_roll: 0.0509, r_hip_yaw: -0.0475, r_hip_roll: 0.075, r_hip_pitch: 0.8166, r_knee: 0.5226, r_ankle_pitch: -0.1374,
    r_ankle_roll: -0.0508}
- beat: 8.375
  pose: {head_pan: -0.0087, head_tilt: -0.0377, l_shoulder_pitch: 0.0412, l_shoulder_roll: 0.1277, l_elbow: 0.5549, r_shoulder_pitch: 0.3834, r_shoulder_roll: -0.5254, r_elbow: 0.6773, l_hip_yaw: -0.0548,
    l_hip_roll: -0.0183, l_hip_pitch: 0.1976, l_knee: 0.7355, l_ankle_pitch: 0.6972, l_ankle_roll: 0.0486, r_hip_yaw: -0.0386, r_hip_roll: 0.0823, r_hip_pitch: 0.818, r_knee: 0.5124, r_ankle_pitch: -0.1457,
    r_ankle_roll: -0.0533}
- beat: 8.5
  pose: {head_pan: -0.0076, head_tilt: -0.0342, l_shoulder_pitch: 0.0432, l_shoulder_roll: 0.1494, l_elbow: 0.5416, r_shoulder_pitch: 0.397, r_shoulder_roll: -0.5179, r_elbow: 0.7057, l_hip_yaw: -0.0441,
    l_hip_roll: -0.0067, l_hip_pitch: 0.2045, l_knee: 0.75, l_ankle_pitch: 0.7061, l_ankle_roll: 0.0441, r_hip_yaw: -0.0277, r_hip_roll: 0.094, r_hip_pitch: 0.817, r_knee: 0.5031, r_ankle_pitch: -0.1525,
    r_ankle_roll: -0.058}
- beat: 8.625
  pose: {head_pan: -0.004, head_tilt: -0.0302, l_shoulder_pitch: 0.0529, l_shoulder_roll: 0.1793, l_elbow: 0.5371, r_shoulder_pitch: 0.3862, r_shoulder_roll: -0.4931, r_elbow: 0.739, l_hip_yaw: -0.0335,
    l_hip_roll: 0.008, l_hip_pitch: 0.2081, l_knee: 0.7644, l_ankle_pitch: 0.7161, l_ankle_roll: 0.0379, r_hip_yaw: -0.0172, r_hip_roll: 0.1087, r_hip_pitch: 0.8134, r_knee: 0.4955, r_ankle_pitch: -0.1572,
    r_ankle_roll: -0.0641}
- beat: 8.75
  pose: {head_pan: 0.0027, head_tilt: -0.0262, l_shoulder_pitch: 0.078, l_shoulder_roll: 0.2089, l_elbow: 0.5341, r_shoulder_pitch: 0.3598, r_shoulder_roll: -0.4516, r_elbow: 0.7638, l_hip_yaw: -0.023,
    l_hip_roll: 0.0214, l_hip_pitch: 0.2067, l_knee: 0.7753, l_ankle_pitch: 0.7253, l_ankle_roll: 0.0318, r_hip_yaw: -0.007, r_hip_roll: 0.1221, r_hip_pitch: 0.8084, r_knee: 0.4912, r_ankle_pitch: -0.1593,
    r_ankle_roll: -0.0701}
- beat: 8.875
  pose: {head_pan: 0.0109, head_tilt: -0.0226, l_shoulder_pitch: 0.1187, l_shoulder_roll: 0.2308, l_elbow: 0.5325, r_shoulder_pitch: 0.338, r_shoulder_roll: -0.4045, r_elbow: 0.7673, l_hip_yaw: -0.0117,
    l_hip_roll: 0.0295, l_hip_pitch: 0.202, l_knee: 0.7817, l_ankle_pitch: 0.7322, l_ankle_roll: 0.0277, r_hip_yaw: 0.0039, r_hip_roll: 0.1303, r_hip_pitch: 0.8041, r_knee: 0.4899, r_ankle_pitch: -0.1605,
    r_ankle_roll: -0.0743}
- beat: 9
  pose: {head_pan: 0.0173, head_tilt: -0.0202, l_shoulder_pitch: 0.1718, l_shoulder_roll: 0.2429, l_elbow: 0.5426, r_shoulder_pitch: 0.3279, r_shoulder_roll: -0.3616, r_elbow: 0.7455, l_hip_yaw: -0.0004,
    l_hip_roll: 0.0305, l_hip_pitch: 0.1938, l_knee: 0.7825, l_ankle_pitch: 0.736, l_ankle_roll: 0.0263, r_hip_yaw: 0.0147, r_hip_roll: 0.1314, r_hip_pitch: 0.8008, r_knee: 0.4917, r_ankle_pitch: -0.1606,
    r_ankle_roll: -0.0757}
- beat: 9.125
  pose: {head_pan: 0.0197, head_tilt: -0.0195, l_shoulder_pitch: 0.2297, l_shoulder_roll: 0.2498, l_elbow: 0.5716, r_shoulder_pitch: 0.3175, r_shoulder_roll: -0.3258, r_elbow: 0.7157, l_hip_yaw: 0.0085,
    l_hip_roll: 0.0274, l_hip_pitch: 0.183, l_knee: 0.7789, l_ankle_pitch: 0.7371, l_ankle_roll: 0.0266, r_hip_yaw: 0.023, r_hip_roll: 0.1286, r_hip_pitch: 0.7976, r_knee: 0.4962, r_ankle_pitch: -0.159,
    r_ankle_roll: -0.0756}
- beat: 9.25
  pose: {head_pan: 0.0176, head_tilt: -0.0191, l_shoulder_pitch: 0.2874, l_shoulder_roll: 0.2553, l_elbow: 0.6261, r_shoulder_pitch: 0.2948, r_shoulder_roll: -0.2958, r_elbow: 0.6959, l_hip_yaw: 0.0128,
    l_hip_roll: 0.0236, l_hip_pitch: 0.1735, l_knee: 0.7738, l_ankle_pitch: 0.7364, l_ankle_roll: 0.0273, r_hip_yaw: 0.0267, r_hip_roll: 0.1249, r_hip_pitch: 0.7948, r_knee: 0.5011, r_ankle_pitch: -0.1566,
    r_ankle_roll: -0.075}
- beat: 9.375
  pose: {head_pan: 0.0133, head_tilt: -0.0169, l_shoulder_pitch: 0.3443, l_shoulder_roll: 0.2621, l_elbow: 0.701, r_shoulder_pitch: 0.2614, r_shoulder_roll: -0.2691, r_elbow: 0.6886, l_hip_yaw: 0.0124,
    l_hip_roll: 0.0207, l_hip_pitch: 0.1702, l_knee: 0.7712, l_ankle_pitch: 0.7348, l_ankle_roll: 0.0277, r_hip_yaw: 0.0261, r_hip_roll: 0.1221, r_hip_pitch: 0.7938, r_knee: 0.5033, r_ankle_pitch: -0.1557,
    r_ankle_roll: -0.0747}
- beat: 9.5
  pose: {head_pan: 0.0087, head_tilt: -0.0137, l_shoulder_pitch: 0.4012, l_shoulder_roll: 0.2706, l_elbow: 0.7821, r_shoulder_pitch: 0.2248, r_shoulder_roll: -0.2441, r_elbow: 0.685, l_hip_yaw: 0.0081,
    l_hip_roll: 0.0195, l_hip_pitch: 0.175, l_knee: 0.7727, l_ankle_pitch: 0.7331, l_ankle_roll: 0.0274, r_hip_yaw: 0.022, r_hip_roll: 0.1209, r_hip_pitch: 0.7954, r_knee: 0.5015, r_ankle_pitch: -0.1575,
    r_ankle_roll: -0.075}
- beat: 9.625
  pose: {head_pan: 0.0042, head_tilt: -0.0118, l_shoulder_pitch: 0.4521, l_shoulder_roll: 0.2795, l_elbow: 0.8577, r_shoulder_pitch: 0.19, r_shoulder_roll: -0.2216, r_elbow: 0.6769, l_hip_yaw: 0.0015, l_hip_roll: 0.0195,
    l_hip_pitch: 0.1852, l_knee: 0.7769, l_ankle_pitch: 0.7313, l_ankle_roll: 0.0268, r_hip_yaw: 0.0158, r_hip_roll: 0.1209, r_hip_pitch: 0.7989, r_knee: 0.4973, r_ankle_pitch: -0.1609, r_ankle_roll: -0.0756}
- beat: 9.75
  pose: {head_pan: 0.0003, head_tilt: -0.0117, l_shoulder_pitch: 0.4878, l_shoulder_roll: 0.2886, l_elbow: 0.9206, r_shoulder_pitch: 0.1603, r_shoulder_roll: -0.2046, r_elbow: 0.6598, l_hip_yaw: -0.005,
    l_hip_roll: 0.0195, l_hip_pitch: 0.1955, l_knee: 0.7804, l_ankle_pitch: 0.7295, l_ankle_roll: 0.0263, r_hip_yaw: 0.0099, r_hip_roll: 0.1208, r_hip_pitch: 0.8029, r_knee: 0.4932, r_ankle_pitch: -0.164,
    r_ankle_roll: -0.0761}
- beat: 9.875
  pose: {head_pan: -0.0029, head_tilt: -0.0134, l_shoulder_pitch: 0.502, l_shoulder_roll: 0.2987, l_elbow: 0.9599, r_shoulder_pitch: 0.1403, r_shoulder_roll: -0.1963, r_elbow: 0.6322, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0174, l_hip_pitch: 0.201, l_knee: 0.7802, l_ankle_pitch: 0.7274, l_ankle_roll: 0.0267, r_hip_yaw: 0.0069, r_hip_roll: 0.1187, r_hip_pitch: 0.8064, r_knee: 0.4917, r_ankle_pitch: -0.1655,
    r_ankle_roll: -0.0758}
- beat: 10
  pose: {head_pan: -0.0055, head_tilt: -0.017, l_shoulder_pitch: 0.4959, l_shoulder_roll: 0.3089, l_elbow: 0.9661, r_shoulder_pitch: 0.1289, r_shoulder_roll: -0.1947, r_elbow: 0.6007, l_hip_yaw: -0.0074,
    l_hip_roll: 0.0126, l_hip_pitch: 0.1984, l_knee: 0.7747, l_ankle_pitch: 0.725, l_ankle_roll: 0.0281, r_hip_yaw: 0.0079, r_hip_roll: 0.114, r_hip_pitch: 0.8084, r_knee: 0.4945, r_ankle_pitch: -0.1641,
    r_ankle_roll: -0.0743}
- beat: 10.125
  pose: {head_pan: -0.0071, head_tilt: -0.0227, l_shoulder_pitch: 0.4699, l_shoulder_roll: 0.3157, l_elbow: 0.9277, r_shoulder_pitch: 0.1193, r_shoulder_roll: -0.1955, r_elbow: 0.5772, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0049, l_hip_pitch: 0.1852, l_knee: 0.7618, l_ankle_pitch: 0.7219, l_ankle_roll: 0.0307, r_hip_yaw: 0.0124, r_hip_roll: 0.1064, r_hip_pitch: 0.8078, r_knee: 0.5035, r_ankle_pitch: -0.1582,
    r_ankle_roll: -0.0719}
- beat: 10.25
  pose: {head_pan: -0.0078, head_tilt: -0.0301, l_shoulder_pitch: 0.4348, l_shoulder_roll: 0.3142, l_elbow: 0.8509, r_shoulder_pitch: 0.104, r_shoulder_roll: -0.1965, r_elbow: 0.5683, l_hip_yaw: 0.0026,
    l_hip_roll: -0.0051, l_hip_pitch: 0.1657, l_knee: 0.7437, l_ankle_pitch: 0.7176, l_ankle_roll: 0.0341, r_hip_yaw: 0.017, r_hip_roll: 0.0966, r_hip_pitch: 0.806, r_knee: 0.5169, r_ankle_pitch: -0.1488,
    r_ankle_roll: -0.0686}
- beat: 10.375
  pose: {head_pan: -0.0084, head_tilt: -0.0371, l_shoulder_pitch: 0.4005, l_shoulder_roll: 0.2975, l_elbow: 0.7421, r_shoulder_pitch: 0.0823, r_shoulder_roll: -0.2005, r_elbow: 0.5747, l_hip_yaw: 0.003,
    l_hip_roll: -0.0155, l_hip_pitch: 0.1477, l_knee: 0.7248, l_ankle_pitch: 0.7117, l_ankle_roll: 0.0379, r_hip_yaw: 0.0169, r_hip_roll: 0.0863, r_hip_pitch: 0.8047, r_knee: 0.5312, r_ankle_pitch: -0.1383,
    r_ankle_roll: -0.0648}
- beat: 10.5
  pose: {head_pan: -0.0096, head_tilt: -0.0412, l_shoulder_pitch: 0.3672, l_shoulder_roll: 0.2718, l_elbow: 0.6317, r_shoulder_pitch: 0.0617, r_shoulder_roll: -0.2091, r_elbow: 0.588, l_hip_yaw: -0.0029,
    l_hip_roll: -0.0231, l_hip_pitch: 0.1363, l_knee: 0.7099, l_ankle_pitch: 0.7057, l_ankle_roll: 0.041, r_hip_yaw: 0.0106, r_hip_roll: 0.0787, r_hip_pitch: 0.804, r_knee: 0.5425, r_ankle_pitch: -0.129,
    r_ankle_roll: -0.0617}
- beat: 10.625
  pose: {head_pan: -0.0107, head_tilt: -0.0418, l_shoulder_pitch: 0.3207, l_shoulder_roll: 0.2494, l_elbow: 0.5637, r_shoulder_pitch: 0.0527, r_shoulder_roll: -0.224, r_elbow: 0.6012, l_hip_yaw: -0.0149,
    l_hip_roll: -0.0252, l_hip_pitch: 0.1333, l_knee: 0.7019, l_ankle_pitch: 0.7009, l_ankle_roll: 0.0424, r_hip_yaw: -0.0013, r_hip_roll: 0.0765, r_hip_pitch: 0.8034, r_knee: 0.5484, r_ankle_pitch: -0.1223,
    r_ankle_roll: -0.0602}
- beat: 10.75
  pose: {head_pan: -0.0107, head_tilt: -0.0412, l_shoulder_pitch: 0.2563, l_shoulder_roll: 0.2381, l_elbow: 0.5492, r_shoulder_pitch: 0.0557, r_shoulder_roll: -0.2437, r_elbow: 0.6118, l_hip_yaw: -0.0283,
    l_hip_roll: -0.0243, l_hip_pitch: 0.1346, l_knee: 0.6979, l_ankle_pitch: 0.6972, l_ankle_roll: 0.0427, r_hip_yaw: -0.0146, r_hip_roll: 0.0772, r_hip_pitch: 0.8028, r_knee: 0.551, r_ankle_pitch: -0.1175,
    r_ankle_roll: -0.0597}
- beat: 10.875
  pose: {head_pan: -0.0093, head_tilt: -0.0404, l_shoulder_pitch: 0.1798, l_shoulder_roll: 0.2378, l_elbow: 0.571, r_shoulder_pitch: 0.0688, r_shoulder_roll: -0.2684, r_elbow: 0.6253, l_hip_yaw: -0.0401,
    l_hip_roll: -0.0216, l_hip_pitch: 0.1394, l_knee: 0.6972, l_ankle_pitch: 0.6947, l_ankle_roll: 0.0423, r_hip_yaw: -0.0261, r_hip_roll: 0.0795, r_hip_pitch: 0.8031, r_knee: 0.5504, r_ankle_pitch: -0.1153,
    r_ankle_roll: -0.0598}
- beat: 11
  pose: {head_pan: -0.0076, head_tilt: -0.0393, l_shoulder_pitch: 0.1085, l_shoulder_roll: 0.2396, l_elbow: 0.5918, r_shoulder_pitch: 0.0866, r_shoulder_roll: -0.2971, r_elbow: 0.6449, l_hip_yaw: -0.0491,
    l_hip_roll: -0.0182, l_hip_pitch: 0.1475, l_knee: 0.6996, l_ankle_pitch: 0.6934, l_ankle_roll: 0.0417, r_hip_yaw: -0.0347, r_hip_roll: 0.0827, r_hip_pitch: 0.8046, r_knee: 0.5466, r_ankle_pitch: -0.1161,
    r_ankle_roll: -0.0602}
- beat: 11.125
  pose: {head_pan: -0.0064, head_tilt: -0.0379, l_shoulder_pitch: 0.0582, l_shoulder_roll: 0.2363, l_elbow: 0.5932, r_shoulder_pitch: 0.1068, r_shoulder_roll: -0.328, r_elbow: 0.6699, l_hip_yaw: -0.0549,
    l_hip_roll: -0.0147, l_hip_pitch: 0.16, l_knee: 0.7056, l_ankle_pitch: 0.6933, l_ankle_roll: 0.0412, r_hip_yaw: -0.0399, r_hip_roll: 0.0859, r_hip_pitch: 0.8079, r_knee: 0.5389, r_ankle_pitch: -0.1207,
    r_ankle_roll: -0.0606}
- beat: 11.25
  pose: {head_pan: -0.0054, head_tilt: -0.0364, l_shoulder_pitch: 0.0314, l_shoulder_roll: 0.2277, l_elbow: 0.5739, r_shoulder_pitch: 0.1263, r_shoulder_roll: -0.3565, r_elbow: 0.6955, l_hip_yaw: -0.0583,
    l_hip_roll: -0.0117, l_hip_pitch: 0.1751, l_knee: 0.7138, l_ankle_pitch: 0.6938, l_ankle_roll: 0.0409, r_hip_yaw: -0.0425, r_hip_roll: 0.0887, r_hip_pitch: 0.8127, r_knee: 0.5292, r_ankle_pitch: -0.1278,
    r_ankle_roll: -0.0607}
- beat: 11.375
  pose: {head_pan: -0.0047, head_tilt: -0.0344, l_shoulder_pitch: 0.0231, l_shoulder_roll: 0.219, l_elbow: 0.5454, r_shoulder_pitch: 0.1428, r_shoulder_roll: -0.3784, r_elbow: 0.7165, l_hip_yaw: -0.059,
    l_hip_roll: -0.0092, l_hip_pitch: 0.19, l_knee: 0.7228, l_ankle_pitch: 0.695, l_ankle_roll: 0.0407, r_hip_yaw: -0.0425, r_hip_roll: 0.0911, r_hip_pitch: 0.8179, r_knee: 0.5193, r_ankle_pitch: -0.1357,
    r_ankle_roll: -0.0609}
- beat: 11.5
  pose: {head_pan: -0.0044, head_tilt: -0.0318, l_shoulder_pitch: 0.0227, l_shoulder_roll: 0.2161, l_elbow: 0.5257, r_shoulder_pitch: 0.155, r_shoulder_roll: -0.3915, r_elbow: 0.7315, l_hip_yaw: -0.0568,
    l_hip_roll: -0.0052, l_hip_pitch: 0.2028, l_knee: 0.7328, l_ankle_pitch: 0.6979, l_ankle_roll: 0.0396, r_hip_yaw: -0.0398, r_hip_roll: 0.095, r_hip_pitch: 0.8218, r_knee: 0.51, r_ankle_pitch: -0.1431,
    r_ankle_roll: -0.062}
- beat: 11.625
  pose: {head_pan: -0.0043, head_tilt: -0.0293, l_shoulder_pitch: 0.0296, l_shoulder_roll: 0.2235, l_elbow: 0.5205, r_shoulder_pitch: 0.1579, r_shoulder_roll: -0.3924, r_elbow: 0.7422, l_hip_yaw: -0.0532,
    l_hip_roll: 0.0037, l_hip_pitch: 0.213, l_knee: 0.7453, l_ankle_pitch: 0.7034, l_ankle_roll: 0.0364, r_hip_yaw: -0.0359, r_hip_roll: 0.1038, r_hip_pitch: 0.8226, r_knee: 0.501, r_ankle_pitch: -0.1495,
    r_ankle_roll: -0.0652}
- beat: 11.75
  pose: {head_pan: -0.0041, head_tilt: -0.0272, l_shoulder_pitch: 0.0464, l_shoulder_roll: 0.2379, l_elbow: 0.5266, r_shoulder_pitch: 0.1468, r_shoulder_roll: -0.3793, r_elbow: 0.749, l_hip_yaw: -0.0501,
    l_hip_roll: 0.0181, l_hip_pitch: 0.221, l_knee: 0.7602, l_ankle_pitch: 0.7113, l_ankle_roll: 0.031, r_hip_yaw: -0.0326, r_hip_roll: 0.1181, r_hip_pitch: 0.8199, r_knee: 0.4925, r_ankle_pitch: -0.1541,
    r_ankle_roll: -0.0705}
- beat: 11.875
  pose: {head_pan: -0.0037, head_tilt: -0.0268, l_shoulder_pitch: 0.0705, l_shoulder_roll: 0.2511, l_elbow: 0.5391, r_shoulder_pitch: 0.1282, r_shoulder_roll: -0.3552, r_elbow: 0.7464, l_hip_yaw: -0.0457,
    l_hip_roll: 0.0342, l_hip_pitch: 0.2252, l_knee: 0.7748, l_ankle_pitch: 0.7203, l_ankle_roll: 0.0247, r_hip_yaw: -0.0284, r_hip_roll: 0.1339, r_hip_pitch: 0.815, r_knee: 0.4858, r_ankle_pitch: -0.157,
    r_ankle_roll: -0.0765}
- beat: 12
  pose: {head_pan: -0.0032, head_tilt: -0.0283, l_shoulder_pitch: 0.1032, l_shoulder_roll: 0.2581, l_elbow: 0.5486, r_shoulder_pitch: 0.1147, r_shoulder_roll: -0.3259, r_elbow: 0.733, l_hip_yaw: -0.0369,
    l_hip_roll: 0.047, l_hip_pitch: 0.2256, l_knee: 0.787, l_ankle_pitch: 0.7293, l_ankle_roll: 0.0196, r_hip_yaw: -0.0198, r_hip_roll: 0.1467, r_hip_pitch: 0.8103, r_knee: 0.4811, r_ankle_pitch: -0.1596,
    r_ankle_roll: -0.0815}
- beat: 12.125
  pose: {head_pan: -0.0023, head_tilt: -0.0304, l_shoulder_pitch: 0.1501, l_shoulder_roll: 0.2583, l_elbow: 0.55, r_shoulder_pitch: 0.1101, r_shoulder_roll: -0.2982, r_elbow: 0.7206, l_hip_yaw: -0.0242,
    l_hip_roll: 0.0538, l_hip_pitch: 0.225, l_knee: 0.7966, l_ankle_pitch: 0.7371, l_ankle_roll: 0.0167, r_hip_yaw: -0.0073, r_hip_roll: 0.1536, r_hip_pitch: 0.808, r_knee: 0.4773, r_ankle_pitch: -0.1634,
    r_ankle_roll: -0.0844}
- beat: 12.25
  pose: {head_pan: -0.0021, head_tilt: -0.0326, l_shoulder_pitch: 0.2122, l_shoulder_roll: 0.2515, l_elbow: 0.5506, r_shoulder_pitch: 0.1093, r_shoulder_roll: -0.2775, r_elbow: 0.7219, l_hip_yaw: -0.0099,
    l_hip_roll: 0.0532, l_hip_pitch: 0.2241, l_knee: 0.8025, l_ankle_pitch: 0.7421, l_ankle_roll: 0.0167, r_hip_yaw: 0.0068, r_hip_roll: 0.1532, r_hip_pitch: 0.8086, r_knee: 0.4749, r_ankle_pitch: -0.1683,
    r_ankle_roll: -0.0847}
- beat: 12.375
  pose: {head_pan: -0.0032, head_tilt: -0.0355, l_shoulder_pitch: 0.2795, l_shoulder_roll: 0.2401, l_elbow: 0.5619, r_shoulder_pitch: 0.1056, r_shoulder_roll: -0.2634, r_elbow: 0.737, l_hip_yaw: 0.0035,
    l_hip_roll: 0.0476, l_hip_pitch: 0.2211, l_knee: 0.8043, l_ankle_pitch: 0.7446, l_ankle_roll: 0.0186, r_hip_yaw: 0.02, r_hip_roll: 0.148, r_hip_pitch: 0.81, r_knee: 0.4745, r_ankle_pitch: -0.1723, r_ankle_roll: -0.083}
- beat: 12.5
  pose: {head_pan: -0.006, head_tilt: -0.0396, l_shoulder_pitch: 0.3421, l_shoulder_roll: 0.2283, l_elbow: 0.5953, r_shoulder_pitch: 0.0974, r_shoulder_roll: -0.2528, r_elbow: 0.76, l_hip_yaw: 0.0152, l_hip_roll: 0.0401,
    l_hip_pitch: 0.2155, l_knee: 0.8026, l_ankle_pitch: 0.7454, l_ankle_roll: 0.0213, r_hip_yaw: 0.0314, r_hip_roll: 0.1407, r_hip_pitch: 0.8107, r_knee: 0.4761, r_ankle_pitch: -0.1747, r_ankle_roll: -0.0806}
- beat: 12.625
  pose: {head_pan: -0.0096, head_tilt: -0.0433, l_shoulder_pitch: 0.3969, l_shoulder_roll: 0.2211, l_elbow: 0.6486, r_shoulder_pitch: 0.0894, r_shoulder_roll: -0.2411, r_elbow: 0.7804, l_hip_yaw: 0.0254,
    l_hip_roll: 0.0337, l_hip_pitch: 0.2108, l_knee: 0.8013, l_ankle_pitch: 0.7462, l_ankle_roll: 0.0235, r_hip_yaw: 0.0413, r_hip_roll: 0.1346, r_hip_pitch: 0.8114, r_knee: 0.4773, r_ankle_pitch: -0.177,
    r_ankle_roll: -0.0786}
- beat: 12.75
  pose: {head_pan: -0.0134, head_tilt: -0.0451, l_shoulder_pitch: 0.4439, l_shoulder_roll: 0.2214, l_elbow: 0.716, r_shoulder_pitch: 0.0854, r_shoulder_roll: -0.2263, r_elbow: 0.7907, l_hip_yaw: 0.0333,
    l_hip_roll: 0.0304, l_hip_pitch: 0.2123, l_knee: 0.8045, l_ankle_pitch: 0.7478, l_ankle_roll: 0.0244, r_hip_yaw: 0.0493, r_hip_roll: 0.1314, r_hip_pitch: 0.8134, r_knee: 0.4752, r_ankle_pitch: -0.1812,
    r_ankle_roll: -0.0778}
- beat: 12.875
  pose: {head_pan: -0.0169, head_tilt: -0.0451, l_shoulder_pitch: 0.4842, l_shoulder_roll: 0.2256, l_elbow: 0.7841, r_shoulder_pitch: 0.0833, r_shoulder_roll: -0.2115, r_elbow: 0.7916, l_hip_yaw: 0.0386,
    l_hip_roll: 0.0292, l_hip_pitch: 0.2191, l_knee: 0.8108, l_ankle_pitch: 0.7498, l_ankle_roll: 0.0245, r_hip_yaw: 0.0549, r_hip_roll: 0.1301, r_hip_pitch: 0.8171, r_knee: 0.4707, r_ankle_pitch: -0.1869,
    r_ankle_roll: -0.0777}
- beat: 13
  pose: {head_pan: -0.0197, head_tilt: -0.0444, l_shoulder_pitch: 0.5111, l_shoulder_roll: 0.2312, l_elbow: 0.843, r_shoulder_pitch: 0.0821, r_shoulder_roll: -0.2019, r_elbow: 0.7818, l_hip_yaw: 0.0414,
    l_hip_roll: 0.0278, l_hip_pitch: 0.2279, l_knee: 0.8168, l_ankle_pitch: 0.7509, l_ankle_roll: 0.0248, r_hip_yaw: 0.058, r_hip_roll: 0.1288, r_hip_pitch: 0.8217, r_knee: 0.4661, r_ankle_pitch: -0.1923,
    r_ankle_roll: -0.0775}
- beat: 13.125
  pose: {head_pan: -0.0222, head_tilt: -0.0444, l_shoulder_pitch: 0.5226, l_shoulder_roll: 0.2369, l_elbow: 0.8852, r_shoulder_pitch: 0.0826, r_shoulder_roll: -0.1982, r_elbow: 0.7629, l_hip_yaw: 0.0439,
    l_hip_roll: 0.0246, l_hip_pitch: 0.2337, l_knee: 0.8192, l_ankle_pitch: 0.7508, l_ankle_roll: 0.0258, r_hip_yaw: 0.0608, r_hip_roll: 0.1255, r_hip_pitch: 0.8261, r_knee: 0.4635, r_ankle_pitch: -0.1961,
    r_ankle_roll: -0.0766}
- beat: 13.25
  pose: {head_pan: -0.0243, head_tilt: -0.0459, l_shoulder_pitch: 0.5149, l_shoulder_roll: 0.242, l_elbow: 0.8925, r_shoulder_pitch: 0.0848, r_shoulder_roll: -0.1984, r_elbow: 0.7345, l_hip_yaw: 0.0479,
    l_hip_roll: 0.0181, l_hip_pitch: 0.2313, l_knee: 0.8142, l_ankle_pitch: 0.7489, l_ankle_roll: 0.028, r_hip_yaw: 0.0649, r_hip_roll: 0.1191, r_hip_pitch: 0.8287, r_knee: 0.4653, r_ankle_pitch: -0.1962,
    r_ankle_roll: -0.0744}
- beat: 13.375
  pose: {head_pan: -0.0263, head_tilt: -0.049, l_shoulder_pitch: 0.4923, l_shoulder_roll: 0.2445, l_elbow: 0.8593, r_shoulder_pitch: 0.0831, r_shoulder_roll: -0.1983, r_elbow: 0.7034, l_hip_yaw: 0.0529,
    l_hip_roll: 0.009, l_hip_pitch: 0.2192, l_knee: 0.801, l_ankle_pitch: 0.745, l_ankle_roll: 0.0311, r_hip_yaw: 0.0697, r_hip_roll: 0.1101, r_hip_pitch: 0.8287, r_knee: 0.4727, r_ankle_pitch: -0.1917,
    r_ankle_roll: -0.0714}
- beat: 13.5
  pose: {head_pan: -0.0283, head_tilt: -0.0534, l_shoulder_pitch: 0.4611, l_shoulder_roll: 0.2393, l_elbow: 0.7806, r_shoulder_pitch: 0.0707, r_shoulder_roll: -0.1978, r_elbow: 0.677, l_hip_yaw: 0.0554,
    l_hip_roll: -0.0031, l_hip_pitch: 0.1989, l_knee: 0.7792, l_ankle_pitch: 0.7381, l_ankle_roll: 0.0352, r_hip_yaw: 0.0716, r_hip_roll: 0.0981, r_hip_pitch: 0.8267, r_knee: 0.4861, r_ankle_pitch: -0.1819,
    r_ankle_roll: -0.0672}
- beat: 13.625
  pose: {head_pan: -0.0308, head_tilt: -0.0579, l_shoulder_pitch: 0.4298, l_shoulder_roll: 0.2248, l_elbow: 0.6763, r_shoulder_pitch: 0.048, r_shoulder_roll: -0.1997, r_elbow: 0.6591, l_hip_yaw: 0.0512,
    l_hip_roll: -0.017, l_hip_pitch: 0.1784, l_knee: 0.7538, l_ankle_pitch: 0.7281, l_ankle_roll: 0.0402, r_hip_yaw: 0.0669, r_hip_roll: 0.0843, r_hip_pitch: 0.825, r_knee: 0.5022, r_ankle_pitch: -0.1695,
    r_ankle_roll: -0.0624}
- beat: 13.75
  pose: {head_pan: -0.0338, head_tilt: -0.0612, l_shoulder_pitch: 0.3969, l_shoulder_roll: 0.209, l_elbow: 0.5846, r_shoulder_pitch: 0.0201, r_shoulder_roll: -0.2052, r_elbow: 0.6532, l_hip_yaw: 0.0379,
    l_hip_roll: -0.0292, l_hip_pitch: 0.1657, l_knee: 0.7315, l_ankle_pitch: 0.7167, l_ankle_roll: 0.0446, r_hip_yaw: 0.0534, r_hip_roll: 0.0723, r_hip_pitch: 0.8252, r_knee: 0.5162, r_ankle_pitch: -0.1577,
    r_ankle_roll: -0.0581}
- beat: 13.875
  pose: {head_pan: -0.0372, head_tilt: -0.0631, l_shoulder_pitch: 0.3557, l_shoulder_roll: 0.2063, l_elbow: 0.5417, r_shoulder_pitch: -0.0048, r_shoulder_roll: -0.2143, r_elbow: 0.6592, l_hip_yaw: 0.0183,
    l_hip_roll: -0.0363, l_hip_pitch: 0.163, l_knee: 0.7167, l_ankle_pitch: 0.7063, l_ankle_roll: 0.0471, r_hip_yaw: 0.034, r_hip_roll: 0.0652, r_hip_pitch: 0.8266, r_knee: 0.5247, r_ankle_pitch: -0.149,
    r_ankle_roll: -0.0556}
- beat: 14
  pose: {head_pan: -0.0397, head_tilt: -0.0642, l_shoulder_pitch: 0.3044, l_shoulder_roll: 0.2226, l_elbow: 0.5477, r_shoulder_pitch: -0.0211, r_shoulder_roll: -0.2266, r_elbow: 0.6751, l_hip_yaw: -0.0022,
    l_hip_roll: -0.0385, l_hip_pitch: 0.1676, l_knee: 0.7093, l_ankle_pitch: 0.6983, l_ankle_roll: 0.0476, r_hip_yaw: 0.0139, r_hip_roll: 0.0629, r_hip_pitch: 0.8287, r_knee: 0.5279, r_ankle_pitch: -0.1439,
    r_ankle_roll: -0.055}
- beat: 14.125
  pose: {head_pan: -0.0405, head_tilt: -0.0642, l_shoulder_pitch: 0.2484, l_shoulder_roll: 0.249, l_elbow: 0.5713, r_shoulder_pitch: -0.0291, r_shoulder_roll: -0.2412, r_elbow: 0.6979, l_hip_yaw: -0.0195,
    l_hip_roll: -0.0375, l_hip_pitch: 0.1764, l_knee: 0.7071, l_ankle_pitch: 0.6927, l_ankle_roll: 0.047, r_hip_yaw: -0.003, r_hip_roll: 0.0637, r_hip_pitch: 0.8314, r_knee: 0.527, r_ankle_pitch: -0.1421,
    r_ankle_roll: -0.0556}
- beat: 14.25
  pose: {head_pan: -0.0402, head_tilt: -0.0627, l_shoulder_pitch: 0.1968, l_shoulder_roll: 0.2709, l_elbow: 0.5885, r_shoulder_pitch: -0.0316, r_shoulder_roll: -0.2567, r_elbow: 0.7226, l_hip_yaw: -0.0331,
    l_hip_roll: -0.0352, l_hip_pitch: 0.1883, l_knee: 0.7087, l_ankle_pitch: 0.6891, l_ankle_roll: 0.046, r_hip_yaw: -0.0159, r_hip_roll: 0.0657, r_hip_pitch: 0.8352, r_knee: 0.5228, r_ankle_pitch: -0.1434,
    r_ankle_roll: -0.0564}
- beat: 14.375
  pose: {head_pan: -0.0399, head_tilt: -0.0597, l_shoulder_pitch: 0.1589, l_shoulder_roll: 0.2796, l_elbow: 0.5932, r_shoulder_pitch: -0.0302, r_shoulder_roll: -0.2712, r_elbow: 0.7446, l_hip_yaw: -0.0442,
    l_hip_roll: -0.0326, l_hip_pitch: 0.2041, l_knee: 0.7136, l_ankle_pitch: 0.6866, l_ankle_roll: 0.0452, r_hip_yaw: -0.0262, r_hip_roll: 0.068, r_hip_pitch: 0.8406, r_knee: 0.5153, r_ankle_pitch: -0.1478,
    r_ankle_roll: -0.057}
- beat: 14.5
  pose: {head_pan: -0.04, head_tilt: -0.056, l_shoulder_pitch: 0.137, l_shoulder_roll: 0.2772, l_elbow: 0.5889, r_shoulder_pitch: -0.0273, r_shoulder_roll: -0.2827, r_elbow: 0.7597, l_hip_yaw: -0.0542,
    l_hip_roll: -0.0306, l_hip_pitch: 0.2227, l_knee: 0.7202, l_ankle_pitch: 0.6843, l_ankle_roll: 0.0447, r_hip_yaw: -0.0353, r_hip_roll: 0.0696, r_hip_pitch: 0.8474, r_knee: 0.5062, r_ankle_pitch: -0.1542,
    r_ankle_roll: -0.0572}
- beat: 14.625
  pose: {head_pan: -0.0404, head_tilt: -0.0527, l_shoulder_pitch: 0.1272, l_shoulder_roll: 0.2685, l_elbow: 0.5814, r_shoulder_pitch: -0.026, r_shoulder_roll: -0.2889, r_elbow: 0.7646, l_hip_yaw: -0.0633,
    l_hip_roll: -0.029, l_hip_pitch: 0.2403, l_knee: 0.7267, l_ankle_pitch: 0.6821, l_ankle_roll: 0.0445, r_hip_yaw: -0.0435, r_hip_roll: 0.0708, r_hip_pitch: 0.8542, r_knee: 0.4977, r_ankle_pitch: -0.1604,
    r_ankle_roll: -0.0572}
- beat: 14.75
  pose: {head_pan: -0.0407, head_tilt: -0.0509, l_shoulder_pitch: 0.122, l_shoulder_roll: 0.2612, l_elbow: 0.5757, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.2892, r_elbow: 0.762, l_hip_yaw: -0.0709,
    l_hip_roll: -0.0252, l_hip_pitch: 0.254, l_knee: 0.7332, l_ankle_pitch: 0.6813, l_ankle_roll: 0.0433, r_hip_yaw: -0.0505, r_hip_roll: 0.0742, r_hip_pitch: 0.8584, r_knee: 0.4909, r_ankle_pitch: -0.1648,
    r_ankle_roll: -0.0581}
- beat: 14.875
  pose: {head_pan: -0.0412, head_tilt: -0.0506, l_shoulder_pitch: 0.1226, l_shoulder_roll: 0.262, l_elbow: 0.571, r_shoulder_pitch: -0.0309, r_shoulder_roll: -0.2791, r_elbow: 0.7523, l_hip_yaw: -0.0769,
    l_hip_roll: -0.0141, l_hip_pitch: 0.2627, l_knee: 0.7427, l_ankle_pitch: 0.6844, l_ankle_roll: 0.0393, r_hip_yaw: -0.0563, r_hip_roll: 0.085, r_hip_pitch: 0.8568, r_knee: 0.485, r_ankle_pitch: -0.1668,
    r_ankle_roll: -0.0619}
- beat: 15
  pose: {head_pan: -0.042, head_tilt: -0.0512, l_shoulder_pitch: 0.1275, l_shoulder_roll: 0.2687, l_elbow: 0.5671, r_shoulder_pitch: -0.0343, r_shoulder_roll: -0.2598, r_elbow: 0.7359, l_hip_yaw: -0.0818,
    l_hip_roll: 0.0038, l_hip_pitch: 0.2666, l_knee: 0.7551, l_ankle_pitch: 0.6909, l_ankle_roll: 0.0327, r_hip_yaw: -0.0615, r_hip_roll: 0.1025, r_hip_pitch: 0.8498, r_knee: 0.4801, r_ankle_pitch: -0.1662,
    r_ankle_roll: -0.0681}
- beat: 15.125
  pose: {head_pan: -0.0429, head_tilt: -0.0523, l_shoulder_pitch: 0.1299, l_shoulder_roll: 0.2751, l_elbow: 0.5693, r_shoulder_pitch: -0.0367, r_shoulder_roll: -0.2353, r_elbow: 0.7147, l_hip_yaw: -0.0837,
    l_hip_roll: 0.0248, l_hip_pitch: 0.2624, l_knee: 0.7667, l_ankle_pitch: 0.7, l_ankle_roll: 0.0249, r_hip_yaw: -0.064, r_hip_roll: 0.1232, r_hip_pitch: 0.8378, r_knee: 0.4783, r_ankle_pitch: -0.1624,
    r_ankle_roll: -0.0754}
- beat: 15.25
  pose: {head_pan: -0.0437, head_tilt: -0.0529, l_shoulder_pitch: 0.1294, l_shoulder_roll: 0.2775, l_elbow: 0.574, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.2138, r_elbow: 0.699, l_hip_yaw: -0.0812,
    l_hip_roll: 0.044, l_hip_pitch: 0.2539, l_knee: 0.7766, l_ankle_pitch: 0.7099, l_ankle_roll: 0.0179, r_hip_yaw: -0.0625, r_hip_roll: 0.1421, r_hip_pitch: 0.8249, r_knee: 0.4782, r_ankle_pitch: -0.1578,
    r_ankle_roll: -0.0821}
- beat: 15.375
  pose: {head_pan: -0.0444, head_tilt: -0.0525, l_shoulder_pitch: 0.1363, l_shoulder_roll: 0.2762, l_elbow: 0.5746, r_shoulder_pitch: -0.0282, r_shoulder_roll: -0.2019, r_elbow: 0.6981, l_hip_yaw: -0.0743,
    l_hip_roll: 0.058, l_hip_pitch: 0.2452, l_knee: 0.7852, l_ankle_pitch: 0.7192, l_ankle_roll: 0.0128, r_hip_yaw: -0.0563, r_hip_roll: 0.1562, r_hip_pitch: 0.8144, r_knee: 0.4781, r_ankle_pitch: -0.1552,
    r_ankle_roll: -0.0869}
- beat: 15.5
  pose: {head_pan: -0.045, head_tilt: -0.0523, l_shoulder_pitch: 0.1584, l_shoulder_roll: 0.2728, l_elbow: 0.5699, r_shoulder_pitch: -0.013, r_shoulder_roll: -0.1989, r_elbow: 0.708, l_hip_yaw: -0.0663,
    l_hip_roll: 0.0661, l_hip_pitch: 0.2378, l_knee: 0.7918, l_ankle_pitch: 0.7264, l_ankle_roll: 0.01, r_hip_yaw: -0.049, r_hip_roll: 0.1644, r_hip_pitch: 0.8068, r_knee: 0.4782, r_ankle_pitch: -0.1543,
    r_ankle_roll: -0.0897}
- beat: 15.625
  pose: {head_pan: -0.0458, head_tilt: -0.0539, l_shoulder_pitch: 0.1986, l_shoulder_roll: 0.2669, l_elbow: 0.5643, r_shoulder_pitch: 0.0029, r_shoulder_roll: -0.2004, r_elbow: 0.7244, l_hip_yaw: -0.0612,
    l_hip_roll: 0.0684, l_hip_pitch: 0.2305, l_knee: 0.7946, l_ankle_pitch: 0.73, l_ankle_roll: 0.0093, r_hip_yaw: -0.0445, r_hip_roll: 0.1669, r_hip_pitch: 0.8012, r_knee: 0.4799, r_ankle_pitch: -0.1533,
    r_ankle_roll: -0.0906}
- beat: 15.75
  pose: {head_pan: -0.0475, head_tilt: -0.0562, l_shoulder_pitch: 0.2463, l_shoulder_roll: 0.2578, l_elbow: 0.5682, r_shoulder_pitch: 0.012, r_shoulder_roll: -0.2008, r_elbow: 0.7437, l_hip_yaw: -0.0605,
    l_hip_roll: 0.0681, l_hip_pitch: 0.2224, l_knee: 0.794, l_ankle_pitch: 0.731, l_ankle_roll: 0.0095, r_hip_yaw: -0.0444, r_hip_roll: 0.1667, r_hip_pitch: 0.7956, r_knee: 0.4834, r_ankle_pitch: -0.1509,
    r_ankle_roll: -0.0904}
- beat: 15.875
  pose: {head_pan: -0.0502, head_tilt: -0.0574, l_shoulder_pitch: 0.29, l_shoulder_roll: 0.2476, l_elbow: 0.5888, r_shoulder_pitch: 0.0135, r_shoulder_roll: -0.1987, r_elbow: 0.7643, l_hip_yaw: -0.0631,
    l_hip_roll: 0.0675, l_hip_pitch: 0.2147, l_knee: 0.792, l_ankle_pitch: 0.7306, l_ankle_roll: 0.0098, r_hip_yaw: -0.0477, r_hip_roll: 0.1662, r_hip_pitch: 0.7902, r_knee: 0.4873, r_ankle_pitch: -0.1476,
    r_ankle_roll: -0.0901}
- beat: 16
  pose: {head_pan: -0.0525, head_tilt: -0.057, l_shoulder_pitch: 0.3218, l_shoulder_roll: 0.24, l_elbow: 0.6149, r_shoulder_pitch: 0.0117, r_shoulder_roll: -0.1958, r_elbow: 0.7825, l_hip_yaw: -0.0663,
    l_hip_roll: 0.0675, l_hip_pitch: 0.2098, l_knee: 0.7908, l_ankle_pitch: 0.7301, l_ankle_roll: 0.0098, r_hip_yaw: -0.0512, r_hip_roll: 0.1661, r_hip_pitch: 0.7861, r_knee: 0.49, r_ankle_pitch: -0.1452,
    r_ankle_roll: -0.09}
