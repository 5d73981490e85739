# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_085_088
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 85-88, amplitude 60%, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0439, head_tilt: -0.0755, l_shoulder_pitch: 0.3723, l_shoulder_roll: 0.4544, l_elbow: 1.1558, r_shoulder_pitch: 0.7843, r_shoulder_roll: -0.3064, r_elbow: 1.4886, l_hip_yaw: 0.0434,
    l_hip_roll: -0.0469, l_hip_pitch: 0.073, l_knee: 0.7012, l_ankle_pitch: 0.712, l_ankle_roll: 0.0477, r_hip_yaw: 0.052, r_hip_roll: 0.0556, r_hip_pitch: 0.7791, r_knee: 0.5727, r_ankle_pitch: -0.1224,
    r_ankle_roll: -0.0552}
- beat: 0.125
  pose: {head_pan: -0.0436, head_tilt: -0.0757, l_shoulder_pitch: 0.3807, l_shoulder_roll: 0.4599, l_elbow: 1.1573, r_shoulder_pitch: 0.7872, r_shoulder_roll: -0.3084, r_elbow: 1.4925, l_hip_yaw: 0.0364,
    l_hip_roll: -0.0466, l_hip_pitch: 0.0765, l_knee: 0.702, l_ankle_pitch: 0.7104, l_ankle_roll: 0.0474, r_hip_yaw: 0.0451, r_hip_roll: 0.056, r_hip_pitch: 0.779, r_knee: 0.5718, r_ankle_pitch: -0.1222,
    r_ankle_roll: -0.0555}
- beat: 0.25
  pose: {head_pan: -0.0431, head_tilt: -0.0768, l_shoulder_pitch: 0.3941, l_shoulder_roll: 0.4682, l_elbow: 1.1593, r_shoulder_pitch: 0.7914, r_shoulder_roll: -0.3097, r_elbow: 1.4991, l_hip_yaw: 0.0215,
    l_hip_roll: -0.0455, l_hip_pitch: 0.0809, l_knee: 0.7026, l_ankle_pitch: 0.7073, l_ankle_roll: 0.0467, r_hip_yaw: 0.0303, r_hip_roll: 0.0572, r_hip_pitch: 0.7775, r_knee: 0.5718, r_ankle_pitch: -0.12,
    r_ankle_roll: -0.0563}
- beat: 0.375
  pose: {head_pan: -0.0426, head_tilt: -0.0801, l_shoulder_pitch: 0.4097, l_shoulder_roll: 0.477, l_elbow: 1.162, r_shoulder_pitch: 0.7951, r_shoulder_roll: -0.3064, r_elbow: 1.5069, l_hip_yaw: -0.0064,
    l_hip_roll: -0.0427, l_hip_pitch: 0.0826, l_knee: 0.7006, l_ankle_pitch: 0.7016, l_ankle_roll: 0.045, r_hip_yaw: 0.0022, r_hip_roll: 0.0598, r_hip_pitch: 0.7719, r_knee: 0.5764, r_ankle_pitch: -0.1118,
    r_ankle_roll: -0.0579}
- beat: 0.5
  pose: {head_pan: -0.0419, head_tilt: -0.0861, l_shoulder_pitch: 0.4126, l_shoulder_roll: 0.4772, l_elbow: 1.1636, r_shoulder_pitch: 0.7929, r_shoulder_roll: -0.2966, r_elbow: 1.5075, l_hip_yaw: -0.0481,
    l_hip_roll: -0.0379, l_hip_pitch: 0.0745, l_knee: 0.6932, l_ankle_pitch: 0.6938, l_ankle_roll: 0.0422, r_hip_yaw: -0.0404, r_hip_roll: 0.064, r_hip_pitch: 0.7589, r_knee: 0.5905, r_ankle_pitch: -0.0931,
    r_ankle_roll: -0.06}
- beat: 0.625
  pose: {head_pan: -0.0404, head_tilt: -0.0915, l_shoulder_pitch: 0.4076, l_shoulder_roll: 0.469, l_elbow: 1.1585, r_shoulder_pitch: 0.7934, r_shoulder_roll: -0.2979, r_elbow: 1.5055, l_hip_yaw: -0.0972,
    l_hip_roll: -0.0323, l_hip_pitch: 0.0689, l_knee: 0.6865, l_ankle_pitch: 0.6851, l_ankle_roll: 0.039, r_hip_yaw: -0.0904, r_hip_roll: 0.068, r_hip_pitch: 0.7451, r_knee: 0.6041, r_ankle_pitch: -0.0734,
    r_ankle_roll: -0.0615}
- beat: 0.75
  pose: {head_pan: -0.0398, head_tilt: -0.0931, l_shoulder_pitch: 0.4044, l_shoulder_roll: 0.4628, l_elbow: 1.1536, r_shoulder_pitch: 0.7992, r_shoulder_roll: -0.3087, r_elbow: 1.509, l_hip_yaw: -0.1382,
    l_hip_roll: -0.0258, l_hip_pitch: 0.075, l_knee: 0.6865, l_ankle_pitch: 0.678, l_ankle_roll: 0.0356, r_hip_yaw: -0.1316, r_hip_roll: 0.0724, r_hip_pitch: 0.7374, r_knee: 0.607, r_ankle_pitch: -0.0636,
    r_ankle_roll: -0.0628}
- beat: 0.875
  pose: {head_pan: -0.0396, head_tilt: -0.0931, l_shoulder_pitch: 0.4016, l_shoulder_roll: 0.461, l_elbow: 1.152, r_shoulder_pitch: 0.8029, r_shoulder_roll: -0.314, r_elbow: 1.5115, l_hip_yaw: -0.1629,
    l_hip_roll: -0.0203, l_hip_pitch: 0.0829, l_knee: 0.6887, l_ankle_pitch: 0.6739, l_ankle_roll: 0.033, r_hip_yaw: -0.1563, r_hip_roll: 0.0763, r_hip_pitch: 0.7341, r_knee: 0.6054, r_ankle_pitch: -0.0603,
    r_ankle_roll: -0.0639}
- beat: 1
  pose: {head_pan: -0.0394, head_tilt: -0.093, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.4608, l_elbow: 1.1515, r_shoulder_pitch: 0.8045, r_shoulder_roll: -0.3155, r_elbow: 1.5123, l_hip_yaw: -0.1768,
    l_hip_roll: -0.0169, l_hip_pitch: 0.088, l_knee: 0.6902, l_ankle_pitch: 0.6717, l_ankle_roll: 0.0313, r_hip_yaw: -0.1702, r_hip_roll: 0.0788, r_hip_pitch: 0.7325, r_knee: 0.604, r_ankle_pitch: -0.0589,
    r_ankle_roll: -0.0646}
- beat: 1.125
  pose: {head_pan: -0.0391, head_tilt: -0.0928, l_shoulder_pitch: 0.3962, l_shoulder_roll: 0.4614, l_elbow: 1.1514, r_shoulder_pitch: 0.8053, r_shoulder_roll: -0.3151, r_elbow: 1.5122, l_hip_yaw: -0.1899,
    l_hip_roll: -0.0135, l_hip_pitch: 0.0933, l_knee: 0.6919, l_ankle_pitch: 0.6695, l_ankle_roll: 0.0295, r_hip_yaw: -0.1832, r_hip_roll: 0.0812, r_hip_pitch: 0.7313, r_knee: 0.6023, r_ankle_pitch: -0.0577,
    r_ankle_roll: -0.0654}
- beat: 1.25
  pose: {head_pan: -0.0384, head_tilt: -0.0924, l_shoulder_pitch: 0.391, l_shoulder_roll: 0.464, l_elbow: 1.1512, r_shoulder_pitch: 0.8058, r_shoulder_roll: -0.3129, r_elbow: 1.5115, l_hip_yaw: -0.2107,
    l_hip_roll: -0.0077, l_hip_pitch: 0.102, l_knee: 0.6945, l_ankle_pitch: 0.666, l_ankle_roll: 0.0266, r_hip_yaw: -0.2038, r_hip_roll: 0.0853, r_hip_pitch: 0.7295, r_knee: 0.5995, r_ankle_pitch: -0.0562,
    r_ankle_roll: -0.0667}
- beat: 1.375
  pose: {head_pan: -0.0374, head_tilt: -0.0908, l_shoulder_pitch: 0.3871, l_shoulder_roll: 0.4717, l_elbow: 1.1506, r_shoulder_pitch: 0.8067, r_shoulder_roll: -0.3108, r_elbow: 1.5132, l_hip_yaw: -0.2403,
    l_hip_roll: 0.0018, l_hip_pitch: 0.1159, l_knee: 0.6991, l_ankle_pitch: 0.6611, l_ankle_roll: 0.0218, r_hip_yaw: -0.2332, r_hip_roll: 0.0921, r_hip_pitch: 0.7276, r_knee: 0.5944, r_ankle_pitch: -0.0549,
    r_ankle_roll: -0.0687}
- beat: 1.5
  pose: {head_pan: -0.0365, head_tilt: -0.0876, l_shoulder_pitch: 0.391, l_shoulder_roll: 0.4805, l_elbow: 1.1513, r_shoulder_pitch: 0.8065, r_shoulder_roll: -0.3124, r_elbow: 1.5199, l_hip_yaw: -0.2724,
    l_hip_roll: 0.0124, l_hip_pitch: 0.135, l_knee: 0.7048, l_ankle_pitch: 0.6549, l_ankle_roll: 0.0164, r_hip_yaw: -0.2649, r_hip_roll: 0.0994, r_hip_pitch: 0.7281, r_knee: 0.5868, r_ankle_pitch: -0.0557,
    r_ankle_roll: -0.0709}
- beat: 1.625
  pose: {head_pan: -0.0358, head_tilt: -0.0855, l_shoulder_pitch: 0.3963, l_shoulder_roll: 0.4835, l_elbow: 1.1569, r_shoulder_pitch: 0.7994, r_shoulder_roll: -0.3113, r_elbow: 1.5229, l_hip_yaw: -0.293,
    l_hip_roll: 0.019, l_hip_pitch: 0.1503, l_knee: 0.7086, l_ankle_pitch: 0.6501, l_ankle_roll: 0.0131, r_hip_yaw: -0.2852, r_hip_roll: 0.1036, r_hip_pitch: 0.7307, r_knee: 0.5806, r_ankle_pitch: -0.0579,
    r_ankle_roll: -0.072}
- beat: 1.75
  pose: {head_pan: -0.0354, head_tilt: -0.0852, l_shoulder_pitch: 0.4032, l_shoulder_roll: 0.4881, l_elbow: 1.1612, r_shoulder_pitch: 0.7922, r_shoulder_roll: -0.3088, r_elbow: 1.5211, l_hip_yaw: -0.2977,
    l_hip_roll: 0.0247, l_hip_pitch: 0.1573, l_knee: 0.7132, l_ankle_pitch: 0.6503, l_ankle_roll: 0.0107, r_hip_yaw: -0.2897, r_hip_roll: 0.1087, r_hip_pitch: 0.7312, r_knee: 0.5757, r_ankle_pitch: -0.0605,
    r_ankle_roll: -0.0737}
- beat: 1.875
  pose: {head_pan: -0.0351, head_tilt: -0.0853, l_shoulder_pitch: 0.4097, l_shoulder_roll: 0.4921, l_elbow: 1.1629, r_shoulder_pitch: 0.7876, r_shoulder_roll: -0.309, r_elbow: 1.5203, l_hip_yaw: -0.2942,
    l_hip_roll: 0.0299, l_hip_pitch: 0.1598, l_knee: 0.7182, l_ankle_pitch: 0.6533, l_ankle_roll: 0.0089, r_hip_yaw: -0.2862, r_hip_roll: 0.1142, r_hip_pitch: 0.7302, r_knee: 0.5715, r_ankle_pitch: -0.0633,
    r_ankle_roll: -0.0757}
- beat: 2
  pose: {head_pan: -0.0349, head_tilt: -0.0854, l_shoulder_pitch: 0.4133, l_shoulder_roll: 0.494, l_elbow: 1.1639, r_shoulder_pitch: 0.7847, r_shoulder_roll: -0.3102, r_elbow: 1.5201, l_hip_yaw: -0.2902,
    l_hip_roll: 0.0332, l_hip_pitch: 0.1606, l_knee: 0.7217, l_ankle_pitch: 0.6558, l_ankle_roll: 0.0079, r_hip_yaw: -0.2821, r_hip_roll: 0.1179, r_hip_pitch: 0.7294, r_knee: 0.5688, r_ankle_pitch: -0.0652,
    r_ankle_roll: -0.0771}
- beat: 2.125
  pose: {head_pan: -0.0347, head_tilt: -0.0856, l_shoulder_pitch: 0.4156, l_shoulder_roll: 0.4951, l_elbow: 1.1653, r_shoulder_pitch: 0.7817, r_shoulder_roll: -0.3123, r_elbow: 1.5201, l_hip_yaw: -0.2839,
    l_hip_roll: 0.0361, l_hip_pitch: 0.1608, l_knee: 0.7252, l_ankle_pitch: 0.659, l_ankle_roll: 0.0072, r_hip_yaw: -0.2758, r_hip_roll: 0.1214, r_hip_pitch: 0.7287, r_knee: 0.5661, r_ankle_pitch: -0.0674,
    r_ankle_roll: -0.0784}
- beat: 2.25
  pose: {head_pan: -0.0341, head_tilt: -0.0859, l_shoulder_pitch: 0.4169, l_shoulder_roll: 0.4957, l_elbow: 1.1683, r_shoulder_pitch: 0.7774, r_shoulder_roll: -0.3171, r_elbow: 1.5202, l_hip_yaw: -0.2697,
    l_hip_roll: 0.0399, l_hip_pitch: 0.1606, l_knee: 0.7312, l_ankle_pitch: 0.6648, l_ankle_roll: 0.0067, r_hip_yaw: -0.2615, r_hip_roll: 0.1265, r_hip_pitch: 0.7283, r_knee: 0.5615, r_ankle_pitch: -0.0719,
    r_ankle_roll: -0.0804}
- beat: 2.375
  pose: {head_pan: -0.033, head_tilt: -0.0858, l_shoulder_pitch: 0.4131, l_shoulder_roll: 0.4957, l_elbow: 1.1719, r_shoulder_pitch: 0.775, r_shoulder_roll: -0.3252, r_elbow: 1.5196, l_hip_yaw: -0.2356,
    l_hip_roll: 0.0407, l_hip_pitch: 0.1603, l_knee: 0.7398, l_ankle_pitch: 0.6749, l_ankle_roll: 0.0081, r_hip_yaw: -0.2269, r_hip_roll: 0.1304, r_hip_pitch: 0.7321, r_knee: 0.5534, r_ankle_pitch: -0.0826,
    r_ankle_roll: -0.0821}
- beat: 2.5
  pose: {head_pan: -0.0326, head_tilt: -0.0849, l_shoulder_pitch: 0.4089, l_shoulder_roll: 0.4971, l_elbow: 1.1681, r_shoulder_pitch: 0.7779, r_shoulder_roll: -0.3331, r_elbow: 1.5214, l_hip_yaw: -0.1756,
    l_hip_roll: 0.0327, l_hip_pitch: 0.1599, l_knee: 0.7485, l_ankle_pitch: 0.6882, l_ankle_roll: 0.0134, r_hip_yaw: -0.166, r_hip_roll: 0.1274, r_hip_pitch: 0.7441, r_knee: 0.5424, r_ankle_pitch: -0.1013,
    r_ankle_roll: -0.0817}
- beat: 2.625
  pose: {head_pan: -0.0339, head_tilt: -0.0845, l_shoulder_pitch: 0.4126, l_shoulder_roll: 0.4967, l_elbow: 1.1589, r_shoulder_pitch: 0.7798, r_shoulder_roll: -0.3427, r_elbow: 1.5289, l_hip_yaw: -0.1056,
    l_hip_roll: 0.0162, l_hip_pitch: 0.1541, l_knee: 0.7513, l_ankle_pitch: 0.7007, l_ankle_roll: 0.0218, r_hip_yaw: -0.0953, r_hip_roll: 0.115, r_hip_pitch: 0.7595, r_knee: 0.5351, r_ankle_pitch: -0.1203,
    r_ankle_roll: -0.0776}
- beat: 2.75
  pose: {head_pan: -0.0358, head_tilt: -0.0839, l_shoulder_pitch: 0.4204, l_shoulder_roll: 0.496, l_elbow: 1.1557, r_shoulder_pitch: 0.7806, r_shoulder_roll: -0.3517, r_elbow: 1.5354, l_hip_yaw: -0.0485,
    l_hip_roll: 0.0005, l_hip_pitch: 0.1455, l_knee: 0.7504, l_ankle_pitch: 0.71, l_ankle_roll: 0.0291, r_hip_yaw: -0.0378, r_hip_roll: 0.1016, r_hip_pitch: 0.7715, r_knee: 0.5318, r_ankle_pitch: -0.1339,
    r_ankle_roll: -0.0726}
- beat: 2.875
  pose: {head_pan: -0.037, head_tilt: -0.083, l_shoulder_pitch: 0.4279, l_shoulder_roll: 0.4951, l_elbow: 1.1558, r_shoulder_pitch: 0.7809, r_shoulder_roll: -0.3565, r_elbow: 1.5392, l_hip_yaw: -0.0134,
    l_hip_roll: -0.0087, l_hip_pitch: 0.1405, l_knee: 0.7501, l_ankle_pitch: 0.7158, l_ankle_roll: 0.0332, r_hip_yaw: -0.0025, r_hip_roll: 0.0931, r_hip_pitch: 0.7788, r_knee: 0.5295, r_ankle_pitch: -0.1426,
    r_ankle_roll: -0.0692}
- beat: 3
  pose: {head_pan: -0.0376, head_tilt: -0.0822, l_shoulder_pitch: 0.4336, l_shoulder_roll: 0.4938, l_elbow: 1.1566, r_shoulder_pitch: 0.7806, r_shoulder_roll: -0.359, r_elbow: 1.5417, l_hip_yaw: 0.0062,
    l_hip_roll: -0.0134, l_hip_pitch: 0.1384, l_knee: 0.7507, l_ankle_pitch: 0.7194, l_ankle_roll: 0.0353, r_hip_yaw: 0.0172, r_hip_roll: 0.0887, r_hip_pitch: 0.783, r_knee: 0.5276, r_ankle_pitch: -0.1479,
    r_ankle_roll: -0.0673}
- beat: 3.125
  pose: {head_pan: -0.0381, head_tilt: -0.0813, l_shoulder_pitch: 0.4397, l_shoulder_roll: 0.4921, l_elbow: 1.1577, r_shoulder_pitch: 0.7801, r_shoulder_roll: -0.3612, r_elbow: 1.5444, l_hip_yaw: 0.0252,
    l_hip_roll: -0.0175, l_hip_pitch: 0.1367, l_knee: 0.7515, l_ankle_pitch: 0.7229, l_ankle_roll: 0.0371, r_hip_yaw: 0.0363, r_hip_roll: 0.0846, r_hip_pitch: 0.7871, r_knee: 0.5255, r_ankle_pitch: -0.1531,
    r_ankle_roll: -0.0656}
- beat: 3.25
  pose: {head_pan: -0.0388, head_tilt: -0.0796, l_shoulder_pitch: 0.4507, l_shoulder_roll: 0.4884, l_elbow: 1.1599, r_shoulder_pitch: 0.7788, r_shoulder_roll: -0.3642, r_elbow: 1.5495, l_hip_yaw: 0.0551,
    l_hip_roll: -0.0232, l_hip_pitch: 0.1342, l_knee: 0.7537, l_ankle_pitch: 0.729, l_ankle_roll: 0.0397, r_hip_yaw: 0.0664, r_hip_roll: 0.0787, r_hip_pitch: 0.7932, r_knee: 0.5218, r_ankle_pitch: -0.1616,
    r_ankle_roll: -0.0628}
- beat: 3.375
  pose: {head_pan: -0.0394, head_tilt: -0.0777, l_shoulder_pitch: 0.4675, l_shoulder_roll: 0.4805, l_elbow: 1.1628, r_shoulder_pitch: 0.7759, r_shoulder_roll: -0.3661, r_elbow: 1.5563, l_hip_yaw: 0.097,
    l_hip_roll: -0.0295, l_hip_pitch: 0.1279, l_knee: 0.7559, l_ankle_pitch: 0.7379, l_ankle_roll: 0.0426, r_hip_yaw: 0.1081, r_hip_roll: 0.0716, r_hip_pitch: 0.7999, r_knee: 0.5181, r_ankle_pitch: -0.1717,
    r_ankle_roll: -0.0591}
- beat: 3.5
  pose: {head_pan: -0.0396, head_tilt: -0.0779, l_shoulder_pitch: 0.4812, l_shoulder_roll: 0.4646, l_elbow: 1.1632, r_shoulder_pitch: 0.7683, r_shoulder_roll: -0.363, r_elbow: 1.5587, l_hip_yaw: 0.1399,
    l_hip_roll: -0.0365, l_hip_pitch: 0.1054, l_knee: 0.7476, l_ankle_pitch: 0.7451, l_ankle_roll: 0.0455, r_hip_yaw: 0.1502, r_hip_roll: 0.0631, r_hip_pitch: 0.8014, r_knee: 0.5252, r_ankle_pitch: -0.1732,
    r_ankle_roll: -0.0546}
- beat: 3.625
  pose: {head_pan: -0.0388, head_tilt: -0.0797, l_shoulder_pitch: 0.4817, l_shoulder_roll: 0.4388, l_elbow: 1.1621, r_shoulder_pitch: 0.7561, r_shoulder_roll: -0.3625, r_elbow: 1.5574, l_hip_yaw: 0.1681,
    l_hip_roll: -0.046, l_hip_pitch: 0.066, l_knee: 0.7232, l_ankle_pitch: 0.745, l_ankle_roll: 0.0493, r_hip_yaw: 0.1768, r_hip_roll: 0.0523, r_hip_pitch: 0.7964, r_knee: 0.5486, r_ankle_pitch: -0.16,
    r_ankle_roll: -0.0494}
- beat: 3.75
  pose: {head_pan: -0.037, head_tilt: -0.0809, l_shoulder_pitch: 0.4797, l_shoulder_roll: 0.4101, l_elbow: 1.1589, r_shoulder_pitch: 0.752, r_shoulder_roll: -0.3669, r_elbow: 1.5562, l_hip_yaw: 0.1755,
    l_hip_roll: -0.0581, l_hip_pitch: 0.0385, l_knee: 0.7007, l_ankle_pitch: 0.7395, l_ankle_roll: 0.0541, r_hip_yaw: 0.1831, r_hip_roll: 0.0398, r_hip_pitch: 0.7939, r_knee: 0.5705, r_ankle_pitch: -0.1461,
    r_ankle_roll: -0.0441}
- beat: 3.875
  pose: {head_pan: -0.0354, head_tilt: -0.0814, l_shoulder_pitch: 0.4807, l_shoulder_roll: 0.3888, l_elbow: 1.1544, r_shoulder_pitch: 0.7534, r_shoulder_roll: -0.3686, r_elbow: 1.5545, l_hip_yaw: 0.1734,
    l_hip_roll: -0.0666, l_hip_pitch: 0.0286, l_knee: 0.6896, l_ankle_pitch: 0.7348, l_ankle_roll: 0.0575, r_hip_yaw: 0.1807, r_hip_roll: 0.0314, r_hip_pitch: 0.794, r_knee: 0.581, r_ankle_pitch: -0.1393,
    r_ankle_roll: -0.0408}
- beat: 4
  pose: {head_pan: -0.0345, head_tilt: -0.0814, l_shoulder_pitch: 0.4827, l_shoulder_roll: 0.376, l_elbow: 1.1505, r_shoulder_pitch: 0.7553, r_shoulder_roll: -0.3683, r_elbow: 1.5527, l_hip_yaw: 0.1698,
    l_hip_roll: -0.071, l_hip_pitch: 0.0263, l_knee: 0.6853, l_ankle_pitch: 0.732, l_ankle_roll: 0.0592, r_hip_yaw: 0.1769, r_hip_roll: 0.0272, r_hip_pitch: 0.7945, r_knee: 0.585, r_ankle_pitch: -0.1366,
    r_ankle_roll: -0.0392}
- beat: 4.125
  pose: {head_pan: -0.0336, head_tilt: -0.0811, l_shoulder_pitch: 0.4855, l_shoulder_roll: 0.3634, l_elbow: 1.146, r_shoulder_pitch: 0.7575, r_shoulder_roll: -0.3671, r_elbow: 1.5504, l_hip_yaw: 0.165,
    l_hip_roll: -0.0747, l_hip_pitch: 0.0258, l_knee: 0.6822, l_ankle_pitch: 0.7293, l_ankle_roll: 0.0608, r_hip_yaw: 0.1722, r_hip_roll: 0.0237, r_hip_pitch: 0.7951, r_knee: 0.5876, r_ankle_pitch: -0.1347,
    r_ankle_roll: -0.0379}
- beat: 4.25
  pose: {head_pan: -0.0322, head_tilt: -0.0804, l_shoulder_pitch: 0.4912, l_shoulder_roll: 0.3446, l_elbow: 1.138, r_shoulder_pitch: 0.7617, r_shoulder_roll: -0.3625, r_elbow: 1.545, l_hip_yaw: 0.1547,
    l_hip_roll: -0.0787, l_hip_pitch: 0.0294, l_knee: 0.6807, l_ankle_pitch: 0.7256, l_ankle_roll: 0.0624, r_hip_yaw: 0.1621, r_hip_roll: 0.0203, r_hip_pitch: 0.796, r_knee: 0.5883, r_ankle_pitch: -0.1335,
    r_ankle_roll: -0.0368}
- beat: 4.375
  pose: {head_pan: -0.0302, head_tilt: -0.0787, l_shoulder_pitch: 0.4974, l_shoulder_roll: 0.3237, l_elbow: 1.1281, r_shoulder_pitch: 0.7678, r_shoulder_roll: -0.352, r_elbow: 1.5342, l_hip_yaw: 0.1381,
    l_hip_roll: -0.0807, l_hip_pitch: 0.0396, l_knee: 0.6831, l_ankle_pitch: 0.7215, l_ankle_roll: 0.0634, r_hip_yaw: 0.1459, r_hip_roll: 0.0191, r_hip_pitch: 0.7969, r_knee: 0.5848, r_ankle_pitch: -0.1344,
    r_ankle_roll: -0.0367}
- beat: 4.5
  pose: {head_pan: -0.0283, head_tilt: -0.0755, l_shoulder_pitch: 0.4965, l_shoulder_roll: 0.3169, l_elbow: 1.1192, r_shoulder_pitch: 0.7674, r_shoulder_roll: -0.3432, r_elbow: 1.5194, l_hip_yaw: 0.1229,
    l_hip_roll: -0.0782, l_hip_pitch: 0.0541, l_knee: 0.6903, l_ankle_pitch: 0.7196, l_ankle_roll: 0.0625, r_hip_yaw: 0.1313, r_hip_roll: 0.0222, r_hip_pitch: 0.7978, r_knee: 0.5763, r_ankle_pitch: -0.1383,
    r_ankle_roll: -0.0383}
- beat: 4.625
  pose: {head_pan: -0.0278, head_tilt: -0.0701, l_shoulder_pitch: 0.4893, l_shoulder_roll: 0.3239, l_elbow: 1.1067, r_shoulder_pitch: 0.7487, r_shoulder_roll: -0.3425, r_elbow: 1.4938, l_hip_yaw: 0.1147,
    l_hip_roll: -0.074, l_hip_pitch: 0.0694, l_knee: 0.6995, l_ankle_pitch: 0.72, l_ankle_roll: 0.0608, r_hip_yaw: 0.1237, r_hip_roll: 0.0267, r_hip_pitch: 0.7999, r_knee: 0.5654, r_ankle_pitch: -0.1448,
    r_ankle_roll: -0.0403}
- beat: 4.75
  pose: {head_pan: -0.0273, head_tilt: -0.0643, l_shoulder_pitch: 0.4775, l_shoulder_roll: 0.3287, l_elbow: 1.0931, r_shoulder_pitch: 0.7213, r_shoulder_roll: -0.3467, r_elbow: 1.4542, l_hip_yaw: 0.1114,
    l_hip_roll: -0.0727, l_hip_pitch: 0.0799, l_knee: 0.705, l_ankle_pitch: 0.7203, l_ankle_roll: 0.0604, r_hip_yaw: 0.1211, r_hip_roll: 0.0281, r_hip_pitch: 0.8029, r_knee: 0.5583, r_ankle_pitch: -0.1496,
    r_ankle_roll: -0.0408}
- beat: 4.875
  pose: {head_pan: -0.027, head_tilt: -0.0603, l_shoulder_pitch: 0.4682, l_shoulder_roll: 0.3289, l_elbow: 1.0825, r_shoulder_pitch: 0.6987, r_shoulder_roll: -0.352, r_elbow: 1.4193, l_hip_yaw: 0.1096,
    l_hip_roll: -0.0721, l_hip_pitch: 0.0845, l_knee: 0.7071, l_ankle_pitch: 0.7203, l_ankle_roll: 0.0603, r_hip_yaw: 0.1195, r_hip_roll: 0.0287, r_hip_pitch: 0.8043, r_knee: 0.5554, r_ankle_pitch: -0.1514,
    r_ankle_roll: -0.041}
- beat: 5
  pose: {head_pan: -0.0268, head_tilt: -0.0579, l_shoulder_pitch: 0.4626, l_shoulder_roll: 0.3277, l_elbow: 1.0753, r_shoulder_pitch: 0.6831, r_shoulder_roll: -0.3562, r_elbow: 1.3963, l_hip_yaw: 0.1082,
    l_hip_roll: -0.0713, l_hip_pitch: 0.0866, l_knee: 0.7081, l_ankle_pitch: 0.7203, l_ankle_roll: 0.0601, r_hip_yaw: 0.1182, r_hip_roll: 0.0295, r_hip_pitch: 0.8047, r_knee: 0.5541, r_ankle_pitch: -0.1519,
    r_ankle_roll: -0.0412}
- beat: 5.125
  pose: {head_pan: -0.0266, head_tilt: -0.0556, l_shoulder_pitch: 0.4571, l_shoulder_roll: 0.3253, l_elbow: 1.0671, r_shoulder_pitch: 0.6652, r_shoulder_roll: -0.3613, r_elbow: 1.3719, l_hip_yaw: 0.1063,
    l_hip_roll: -0.0699, l_hip_pitch: 0.0882, l_knee: 0.7091, l_ankle_pitch: 0.7205, l_ankle_roll: 0.0598, r_hip_yaw: 0.1163, r_hip_roll: 0.031, r_hip_pitch: 0.8045, r_knee: 0.5531, r_ankle_pitch: -0.1521,
    r_ankle_roll: -0.0416}
- beat: 5.25
  pose: {head_pan: -0.0263, head_tilt: -0.0517, l_shoulder_pitch: 0.4471, l_shoulder_roll: 0.318, l_elbow: 1.05, r_shoulder_pitch: 0.6266, r_shoulder_roll: -0.3718, r_elbow: 1.3301, l_hip_yaw: 0.1012, l_hip_roll: -0.066,
    l_hip_pitch: 0.0896, l_knee: 0.7105, l_ankle_pitch: 0.7209, l_ankle_roll: 0.0587, r_hip_yaw: 0.1113, r_hip_roll: 0.0351, r_hip_pitch: 0.8029, r_knee: 0.5523, r_ankle_pitch: -0.1507, r_ankle_roll: -0.0429}
- beat: 5.375
  pose: {head_pan: -0.0255, head_tilt: -0.0458, l_shoulder_pitch: 0.4225, l_shoulder_roll: 0.2995, l_elbow: 1.0153, r_shoulder_pitch: 0.5422, r_shoulder_roll: -0.3896, r_elbow: 1.266, l_hip_yaw: 0.0905,
    l_hip_roll: -0.0573, l_hip_pitch: 0.0857, l_knee: 0.7093, l_ankle_pitch: 0.7214, l_ankle_roll: 0.0562, r_hip_yaw: 0.1004, r_hip_roll: 0.0442, r_hip_pitch: 0.797, r_knee: 0.5557, r_ankle_pitch: -0.1436,
    r_ankle_roll: -0.0457}
- beat: 5.5
  pose: {head_pan: -0.0248, head_tilt: -0.0391, l_shoulder_pitch: 0.3649, l_shoulder_roll: 0.276, l_elbow: 0.9653, r_shoulder_pitch: 0.4141, r_shoulder_roll: -0.4003, r_elbow: 1.1845, l_hip_yaw: 0.0817,
    l_hip_roll: -0.0429, l_hip_pitch: 0.0745, l_knee: 0.7053, l_ankle_pitch: 0.724, l_ankle_roll: 0.0517, r_hip_yaw: 0.0912, r_hip_roll: 0.0588, r_hip_pitch: 0.7877, r_knee: 0.5626, r_ankle_pitch: -0.1318,
    r_ankle_roll: -0.0505}
- beat: 5.625
  pose: {head_pan: -0.0239, head_tilt: -0.0323, l_shoulder_pitch: 0.286, l_shoulder_roll: 0.2568, l_elbow: 0.911, r_shoulder_pitch: 0.3035, r_shoulder_roll: -0.3886, r_elbow: 1.0863, l_hip_yaw: 0.0834,
    l_hip_roll: -0.0314, l_hip_pitch: 0.0708, l_knee: 0.704, l_ankle_pitch: 0.7279, l_ankle_roll: 0.0478, r_hip_yaw: 0.0931, r_hip_roll: 0.0702, r_hip_pitch: 0.7852, r_knee: 0.563, r_ankle_pitch: -0.1272,
    r_ankle_roll: -0.0542}
- beat: 5.75
  pose: {head_pan: -0.0232, head_tilt: -0.0283, l_shoulder_pitch: 0.2227, l_shoulder_roll: 0.2402, l_elbow: 0.8616, r_shoulder_pitch: 0.245, r_shoulder_roll: -0.3702, r_elbow: 0.99, l_hip_yaw: 0.0895, l_hip_roll: -0.0288,
    l_hip_pitch: 0.0708, l_knee: 0.7013, l_ankle_pitch: 0.7294, l_ankle_roll: 0.0469, r_hip_yaw: 0.0996, r_hip_roll: 0.0725, r_hip_pitch: 0.7884, r_knee: 0.5626, r_ankle_pitch: -0.1266, r_ankle_roll: -0.055}
- beat: 5.875
  pose: {head_pan: -0.0232, head_tilt: -0.0273, l_shoulder_pitch: 0.1902, l_shoulder_roll: 0.2296, l_elbow: 0.8242, r_shoulder_pitch: 0.2183, r_shoulder_roll: -0.3578, r_elbow: 0.9227, l_hip_yaw: 0.0918,
    l_hip_roll: -0.0284, l_hip_pitch: 0.0706, l_knee: 0.6988, l_ankle_pitch: 0.7295, l_ankle_roll: 0.0467, r_hip_yaw: 0.1021, r_hip_roll: 0.0728, r_hip_pitch: 0.7905, r_knee: 0.563, r_ankle_pitch: -0.1258,
    r_ankle_roll: -0.055}
- beat: 6
  pose: {head_pan: -0.0235, head_tilt: -0.0271, l_shoulder_pitch: 0.1743, l_shoulder_roll: 0.2242, l_elbow: 0.8, r_shoulder_pitch: 0.2039, r_shoulder_roll: -0.3503, r_elbow: 0.8818, l_hip_yaw: 0.0918, l_hip_roll: -0.028,
    l_hip_pitch: 0.0707, l_knee: 0.6973, l_ankle_pitch: 0.7293, l_ankle_roll: 0.0465, r_hip_yaw: 0.1022, r_hip_roll: 0.0731, r_hip_pitch: 0.7914, r_knee: 0.5634, r_ankle_pitch: -0.125, r_ankle_roll: -0.0552}
- beat: 6.125
  pose: {head_pan: -0.0239, head_tilt: -0.0272, l_shoulder_pitch: 0.1638, l_shoulder_roll: 0.2214, l_elbow: 0.7732, r_shoulder_pitch: 0.1904, r_shoulder_roll: -0.3421, r_elbow: 0.8392, l_hip_yaw: 0.0896,
    l_hip_roll: -0.027, l_hip_pitch: 0.0715, l_knee: 0.6964, l_ankle_pitch: 0.7289, l_ankle_roll: 0.0461, r_hip_yaw: 0.1002, r_hip_roll: 0.0742, r_hip_pitch: 0.7918, r_knee: 0.5636, r_ankle_pitch: -0.124,
    r_ankle_roll: -0.0557}
- beat: 6.25
  pose: {head_pan: -0.0246, head_tilt: -0.0274, l_shoulder_pitch: 0.1524, l_shoulder_roll: 0.2218, l_elbow: 0.7258, r_shoulder_pitch: 0.1684, r_shoulder_roll: -0.326, r_elbow: 0.765, l_hip_yaw: 0.0835,
    l_hip_roll: -0.0241, l_hip_pitch: 0.0745, l_knee: 0.696, l_ankle_pitch: 0.728, l_ankle_roll: 0.0448, r_hip_yaw: 0.0943, r_hip_roll: 0.0772, r_hip_pitch: 0.7921, r_knee: 0.5628, r_ankle_pitch: -0.1226,
    r_ankle_roll: -0.0571}
- beat: 6.375
  pose: {head_pan: -0.0256, head_tilt: -0.0274, l_shoulder_pitch: 0.1525, l_shoulder_roll: 0.2406, l_elbow: 0.65, r_shoulder_pitch: 0.1349, r_shoulder_roll: -0.2936, r_elbow: 0.6471, l_hip_yaw: 0.0673,
    l_hip_roll: -0.0161, l_hip_pitch: 0.0864, l_knee: 0.7005, l_ankle_pitch: 0.7266, l_ankle_roll: 0.041, r_hip_yaw: 0.0788, r_hip_roll: 0.0854, r_hip_pitch: 0.7924, r_knee: 0.5568, r_ankle_pitch: -0.1227,
    r_ankle_roll: -0.0611}
- beat: 6.5
  pose: {head_pan: -0.0255, head_tilt: -0.0249, l_shoulder_pitch: 0.1612, l_shoulder_roll: 0.2878, l_elbow: 0.5834, r_shoulder_pitch: 0.0872, r_shoulder_roll: -0.2546, r_elbow: 0.5374, l_hip_yaw: 0.0438,
    l_hip_roll: -0.0039, l_hip_pitch: 0.1123, l_knee: 0.7125, l_ankle_pitch: 0.7251, l_ankle_roll: 0.035, r_hip_yaw: 0.0566, r_hip_roll: 0.0976, r_hip_pitch: 0.7958, r_knee: 0.5424, r_ankle_pitch: -0.1279,
    r_ankle_roll: -0.0673}
- beat: 6.625
  pose: {head_pan: -0.0245, head_tilt: -0.0207, l_shoulder_pitch: 0.1421, l_shoulder_roll: 0.3478, l_elbow: 0.5765, r_shoulder_pitch: 0.0325, r_shoulder_roll: -0.2354, r_elbow: 0.5141, l_hip_yaw: 0.0345,
    l_hip_roll: 0.0025, l_hip_pitch: 0.1374, l_knee: 0.723, l_ankle_pitch: 0.7247, l_ankle_roll: 0.0311, r_hip_yaw: 0.0487, r_hip_roll: 0.1038, r_hip_pitch: 0.8046, r_knee: 0.5279, r_ankle_pitch: -0.1368,
    r_ankle_roll: -0.0712}
- beat: 6.75
  pose: {head_pan: -0.0239, head_tilt: -0.0212, l_shoulder_pitch: 0.0979, l_shoulder_roll: 0.3886, l_elbow: 0.5883, r_shoulder_pitch: -0.0029, r_shoulder_roll: -0.2309, r_elbow: 0.5274, l_hip_yaw: 0.0445,
    l_hip_roll: 0.001, l_hip_pitch: 0.141, l_knee: 0.7224, l_ankle_pitch: 0.7258, l_ankle_roll: 0.0305, r_hip_yaw: 0.0593, r_hip_roll: 0.1021, r_hip_pitch: 0.8108, r_knee: 0.5253, r_ankle_pitch: -0.1403,
    r_ankle_roll: -0.0717}
- beat: 6.875
  pose: {head_pan: -0.0229, head_tilt: -0.024, l_shoulder_pitch: 0.0633, l_shoulder_roll: 0.4034, l_elbow: 0.5939, r_shoulder_pitch: -0.0193, r_shoulder_roll: -0.2293, r_elbow: 0.5341, l_hip_yaw: 0.0542,
    l_hip_roll: -0.0036, l_hip_pitch: 0.1316, l_knee: 0.7143, l_ankle_pitch: 0.7255, l_ankle_roll: 0.0316, r_hip_yaw: 0.0688, r_hip_roll: 0.0975, r_hip_pitch: 0.8123, r_knee: 0.5317, r_ankle_pitch: -0.1371,
    r_ankle_roll: -0.0705}
- beat: 7
  pose: {head_pan: -0.022, head_tilt: -0.0261, l_shoulder_pitch: 0.0442, l_shoulder_roll: 0.4067, l_elbow: 0.5962, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.2285, r_elbow: 0.5356, l_hip_yaw: 0.0583,
    l_hip_roll: -0.0079, l_hip_pitch: 0.1231, l_knee: 0.7068, l_ankle_pitch: 0.7241, l_ankle_roll: 0.0329, r_hip_yaw: 0.0726, r_hip_roll: 0.0932, r_hip_pitch: 0.8124, r_knee: 0.5383, r_ankle_pitch: -0.1331,
    r_ankle_roll: -0.0692}
- beat: 7.125
  pose: {head_pan: -0.0208, head_tilt: -0.028, l_shoulder_pitch: 0.0282, l_shoulder_roll: 0.4056, l_elbow: 0.5986, r_shoulder_pitch: -0.0346, r_shoulder_roll: -0.2282, r_elbow: 0.5353, l_hip_yaw: 0.0599,
    l_hip_roll: -0.0133, l_hip_pitch: 0.1143, l_knee: 0.698, l_ankle_pitch: 0.7216, l_ankle_roll: 0.0347, r_hip_yaw: 0.0739, r_hip_roll: 0.0878, r_hip_pitch: 0.8126, r_knee: 0.5462, r_ankle_pitch: -0.128,
    r_ankle_roll: -0.0674}
- beat: 7.25
  pose: {head_pan: -0.0184, head_tilt: -0.0306, l_shoulder_pitch: 0.0082, l_shoulder_roll: 0.3952, l_elbow: 0.6046, r_shoulder_pitch: -0.0436, r_shoulder_roll: -0.229, r_elbow: 0.5312, l_hip_yaw: 0.0564,
    l_hip_roll: -0.0243, l_hip_pitch: 0.1009, l_knee: 0.6822, l_ankle_pitch: 0.7152, l_ankle_roll: 0.0387, r_hip_yaw: 0.0701, r_hip_roll: 0.077, r_hip_pitch: 0.8133, r_knee: 0.5606, r_ankle_pitch: -0.1183,
    r_ankle_roll: -0.0635}
- beat: 7.375
  pose: {head_pan: -0.0145, head_tilt: -0.0324, l_shoulder_pitch: -0.0067, l_shoulder_roll: 0.3608, l_elbow: 0.6252, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.2349, r_elbow: 0.5202, l_hip_yaw: 0.0355,
    l_hip_roll: -0.0408, l_hip_pitch: 0.0906, l_knee: 0.6622, l_ankle_pitch: 0.7025, l_ankle_roll: 0.0453, r_hip_yaw: 0.0489, r_hip_roll: 0.0608, r_hip_pitch: 0.8149, r_knee: 0.5795, r_ankle_pitch: -0.1044,
    r_ankle_roll: -0.0572}
- beat: 7.5
  pose: {head_pan: -0.0115, head_tilt: -0.0319, l_shoulder_pitch: -0.0111, l_shoulder_roll: 0.3079, l_elbow: 0.6632, r_shoulder_pitch: -0.0226, r_shoulder_roll: -0.2542, r_elbow: 0.5152, l_hip_yaw: -0.0049,
    l_hip_roll: -0.0488, l_hip_pitch: 0.0955, l_knee: 0.6537, l_ankle_pitch: 0.6893, l_ankle_roll: 0.0498, r_hip_yaw: 0.0085, r_hip_roll: 0.0528, r_hip_pitch: 0.8136, r_knee: 0.5884, r_ankle_pitch: -0.094,
    r_ankle_roll: -0.0527}
- beat: 7.625
  pose: {head_pan: -0.0086, head_tilt: -0.0303, l_shoulder_pitch: -0.012, l_shoulder_roll: 0.2552, l_elbow: 0.6833, r_shoulder_pitch: 0.0227, r_shoulder_roll: -0.2918, r_elbow: 0.5332, l_hip_yaw: -0.0413,
    l_hip_roll: -0.0464, l_hip_pitch: 0.1102, l_knee: 0.6584, l_ankle_pitch: 0.6819, l_ankle_roll: 0.051, r_hip_yaw: -0.0277, r_hip_roll: 0.0548, r_hip_pitch: 0.8102, r_knee: 0.5843, r_ankle_pitch: -0.0921,
    r_ankle_roll: -0.0511}
- beat: 7.75
  pose: {head_pan: -0.0062, head_tilt: -0.0283, l_shoulder_pitch: -0.0091, l_shoulder_roll: 0.2159, l_elbow: 0.6717, r_shoulder_pitch: 0.0708, r_shoulder_roll: -0.3323, r_elbow: 0.5573, l_hip_yaw: -0.059,
    l_hip_roll: -0.0411, l_hip_pitch: 0.1272, l_knee: 0.6691, l_ankle_pitch: 0.6802, l_ankle_roll: 0.0508, r_hip_yaw: -0.045, r_hip_roll: 0.0597, r_hip_pitch: 0.8094, r_knee: 0.5729, r_ankle_pitch: -0.098,
    r_ankle_roll: -0.0509}
- beat: 7.875
  pose: {head_pan: -0.0052, head_tilt: -0.0269, l_shoulder_pitch: -0.0026, l_shoulder_roll: 0.1961, l_elbow: 0.6492, r_shoulder_pitch: 0.1052, r_shoulder_roll: -0.3586, r_elbow: 0.5701, l_hip_yaw: -0.0652,
    l_hip_roll: -0.0366, l_hip_pitch: 0.1403, l_knee: 0.6787, l_ankle_pitch: 0.6809, l_ankle_roll: 0.0502, r_hip_yaw: -0.0508, r_hip_roll: 0.064, r_hip_pitch: 0.8101, r_knee: 0.5627, r_ankle_pitch: -0.1047,
    r_ankle_roll: -0.0514}
- beat: 8
  pose: {head_pan: -0.0049, head_tilt: -0.026, l_shoulder_pitch: 0.0031, l_shoulder_roll: 0.1876, l_elbow: 0.6298, r_shoulder_pitch: 0.1257, r_shoulder_roll: -0.3727, r_elbow: 0.5759, l_hip_yaw: -0.0669,
    l_hip_roll: -0.0336, l_hip_pitch: 0.1484, l_knee: 0.6852, l_ankle_pitch: 0.682, l_ankle_roll: 0.0496, r_hip_yaw: -0.0522, r_hip_roll: 0.0668, r_hip_pitch: 0.811, r_knee: 0.5559, r_ankle_pitch: -0.1095,
    r_ankle_roll: -0.0519}
- beat: 8.125
  pose: {head_pan: -0.0048, head_tilt: -0.0252, l_shoulder_pitch: 0.0092, l_shoulder_roll: 0.1809, l_elbow: 0.6087, r_shoulder_pitch: 0.1454, r_shoulder_roll: -0.3855, r_elbow: 0.5813, l_hip_yaw: -0.0677,
    l_hip_roll: -0.0306, l_hip_pitch: 0.1565, l_knee: 0.6917, l_ankle_pitch: 0.6834, l_ankle_roll: 0.049, r_hip_yaw: -0.0527, r_hip_roll: 0.0697, r_hip_pitch: 0.812, r_knee: 0.5492, r_ankle_pitch: -0.1144,
    r_ankle_roll: -0.0525}
- beat: 8.25
  pose: {head_pan: -0.0048, head_tilt: -0.0239, l_shoulder_pitch: 0.0186, l_shoulder_roll: 0.1744, l_elbow: 0.5727, r_shoulder_pitch: 0.1748, r_shoulder_roll: -0.4027, r_elbow: 0.5897, l_hip_yaw: -0.0665,
    l_hip_roll: -0.0257, l_hip_pitch: 0.1688, l_knee: 0.7025, l_ankle_pitch: 0.6863, l_ankle_roll: 0.0478, r_hip_yaw: -0.0511, r_hip_roll: 0.0746, r_hip_pitch: 0.814, r_knee: 0.5386, r_ankle_pitch: -0.1224,
    r_ankle_roll: -0.0537}
- beat: 8.375
  pose: {head_pan: -0.0052, head_tilt: -0.0216, l_shoulder_pitch: 0.0255, l_shoulder_roll: 0.1736, l_elbow: 0.532, r_shoulder_pitch: 0.2091, r_shoulder_roll: -0.4191, r_elbow: 0.6051, l_hip_yaw: -0.0592,
    l_hip_roll: -0.018, l_hip_pitch: 0.1832, l_knee: 0.7179, l_ankle_pitch: 0.6925, l_ankle_roll: 0.0455, r_hip_yaw: -0.0432, r_hip_roll: 0.0824, r_hip_pitch: 0.8164, r_knee: 0.5247, r_ankle_pitch: -0.1334,
    r_ankle_roll: -0.0562}
- beat: 8.5
  pose: {head_pan: -0.0047, head_tilt: -0.0182, l_shoulder_pitch: 0.0268, l_shoulder_roll: 0.1898, l_elbow: 0.5163, r_shoulder_pitch: 0.2278, r_shoulder_roll: -0.4182, r_elbow: 0.6307, l_hip_yaw: -0.0434,
    l_hip_roll: -0.0027, l_hip_pitch: 0.1946, l_knee: 0.7388, l_ankle_pitch: 0.7048, l_ankle_roll: 0.04, r_hip_yaw: -0.0271, r_hip_roll: 0.0979, r_hip_pitch: 0.8158, r_knee: 0.5098, r_ankle_pitch: -0.1445,
    r_ankle_roll: -0.0619}
- beat: 8.625
  pose: {head_pan: -0.0006, head_tilt: -0.0143, l_shoulder_pitch: 0.0392, l_shoulder_roll: 0.2178, l_elbow: 0.5164, r_shoulder_pitch: 0.2156, r_shoulder_roll: -0.3894, r_elbow: 0.6586, l_hip_yaw: -0.0274,
    l_hip_roll: 0.0187, l_hip_pitch: 0.1977, l_knee: 0.7591, l_ankle_pitch: 0.7197, l_ankle_roll: 0.0315, r_hip_yaw: -0.0113, r_hip_roll: 0.1193, r_hip_pitch: 0.8094, r_knee: 0.4993, r_ankle_pitch: -0.1506,
    r_ankle_roll: -0.0704}
- beat: 8.75
  pose: {head_pan: 0.0051, head_tilt: -0.0115, l_shoulder_pitch: 0.065, l_shoulder_roll: 0.2362, l_elbow: 0.5166, r_shoulder_pitch: 0.2006, r_shoulder_roll: -0.3543, r_elbow: 0.6649, l_hip_yaw: -0.0141,
    l_hip_roll: 0.0301, l_hip_pitch: 0.1925, l_knee: 0.7677, l_ankle_pitch: 0.7288, l_ankle_roll: 0.0264, r_hip_yaw: 0.0016, r_hip_roll: 0.1307, r_hip_pitch: 0.8036, r_knee: 0.4969, r_ankle_pitch: -0.1519,
    r_ankle_roll: -0.0754}
- beat: 8.875
  pose: {head_pan: 0.0086, head_tilt: -0.0102, l_shoulder_pitch: 0.0881, l_shoulder_roll: 0.2436, l_elbow: 0.5195, r_shoulder_pitch: 0.1957, r_shoulder_roll: -0.3327, r_elbow: 0.6572, l_hip_yaw: -0.0052,
    l_hip_roll: 0.0323, l_hip_pitch: 0.1862, l_knee: 0.7687, l_ankle_pitch: 0.7324, l_ankle_roll: 0.0251, r_hip_yaw: 0.0101, r_hip_roll: 0.133, r_hip_pitch: 0.8009, r_knee: 0.4981, r_ankle_pitch: -0.1517,
    r_ankle_roll: -0.0767}
- beat: 9
  pose: {head_pan: 0.0101, head_tilt: -0.0096, l_shoulder_pitch: 0.1032, l_shoulder_roll: 0.2467, l_elbow: 0.5238, r_shoulder_pitch: 0.194, r_shoulder_roll: -0.3211, r_elbow: 0.6496, l_hip_yaw: -0.0002,
    l_hip_roll: 0.0319, l_hip_pitch: 0.1814, l_knee: 0.7676, l_ankle_pitch: 0.7336, l_ankle_roll: 0.0249, r_hip_yaw: 0.0149, r_hip_roll: 0.1326, r_hip_pitch: 0.7994, r_knee: 0.4998, r_ankle_pitch: -0.151,
    r_ankle_roll: -0.0769}
- beat: 9.125
  pose: {head_pan: 0.0113, head_tilt: -0.0093, l_shoulder_pitch: 0.119, l_shoulder_roll: 0.2492, l_elbow: 0.53, r_shoulder_pitch: 0.1925, r_shoulder_roll: -0.3103, r_elbow: 0.6408, l_hip_yaw: 0.0045, l_hip_roll: 0.0307,
    l_hip_pitch: 0.176, l_knee: 0.7657, l_ankle_pitch: 0.7344, l_ankle_roll: 0.0251, r_hip_yaw: 0.0193, r_hip_roll: 0.1316, r_hip_pitch: 0.798, r_knee: 0.502, r_ankle_pitch: -0.15, r_ankle_roll: -0.0769}
- beat: 9.25
  pose: {head_pan: 0.0115, head_tilt: -0.0094, l_shoulder_pitch: 0.1461, l_shoulder_roll: 0.2526, l_elbow: 0.5486, r_shoulder_pitch: 0.1866, r_shoulder_roll: -0.2944, r_elbow: 0.6273, l_hip_yaw: 0.0101,
    l_hip_roll: 0.0275, l_hip_pitch: 0.1662, l_knee: 0.7606, l_ankle_pitch: 0.7343, l_ankle_roll: 0.0258, r_hip_yaw: 0.0245, r_hip_roll: 0.1285, r_hip_pitch: 0.7954, r_knee: 0.507, r_ankle_pitch: -0.1474,
    r_ankle_roll: -0.0762}
- beat: 9.375
  pose: {head_pan: 0.0093, head_tilt: -0.009, l_shoulder_pitch: 0.1881, l_shoulder_roll: 0.258, l_elbow: 0.5954, r_shoulder_pitch: 0.1677, r_shoulder_roll: -0.2726, r_elbow: 0.6155, l_hip_yaw: 0.0134, l_hip_roll: 0.0226,
    l_hip_pitch: 0.1551, l_knee: 0.7533, l_ankle_pitch: 0.7326, l_ankle_roll: 0.027, r_hip_yaw: 0.0271, r_hip_roll: 0.1238, r_hip_pitch: 0.7925, r_knee: 0.5136, r_ankle_pitch: -0.1435, r_ankle_roll: -0.0752}
- beat: 9.5
  pose: {head_pan: 0.005, head_tilt: -0.0062, l_shoulder_pitch: 0.2406, l_shoulder_roll: 0.2673, l_elbow: 0.671, r_shoulder_pitch: 0.1349, r_shoulder_roll: -0.2481, r_elbow: 0.6115, l_hip_yaw: 0.0081, l_hip_roll: 0.0196,
    l_hip_pitch: 0.1585, l_knee: 0.7528, l_ankle_pitch: 0.7297, l_ankle_roll: 0.0274, r_hip_yaw: 0.022, r_hip_roll: 0.1208, r_hip_pitch: 0.794, r_knee: 0.513, r_ankle_pitch: -0.1445, r_ankle_roll: -0.0749}
- beat: 9.625
  pose: {head_pan: 0.001, head_tilt: -0.0047, l_shoulder_pitch: 0.2838, l_shoulder_roll: 0.2771, l_elbow: 0.7393, r_shoulder_pitch: 0.1042, r_shoulder_roll: -0.228, r_elbow: 0.6015, l_hip_yaw: -0.0022,
    l_hip_roll: 0.0192, l_hip_pitch: 0.1745, l_knee: 0.759, l_ankle_pitch: 0.7269, l_ankle_roll: 0.0269, r_hip_yaw: 0.0124, r_hip_roll: 0.1204, r_hip_pitch: 0.7995, r_knee: 0.5061, r_ankle_pitch: -0.1499,
    r_ankle_roll: -0.0753}
- beat: 9.75
  pose: {head_pan: -0.0015, head_tilt: -0.0054, l_shoulder_pitch: 0.2997, l_shoulder_roll: 0.2849, l_elbow: 0.7764, r_shoulder_pitch: 0.0867, r_shoulder_roll: -0.2192, r_elbow: 0.5838, l_hip_yaw: -0.008,
    l_hip_roll: 0.0175, l_hip_pitch: 0.1844, l_knee: 0.7613, l_ankle_pitch: 0.7245, l_ankle_roll: 0.0271, r_hip_yaw: 0.0071, r_hip_roll: 0.1186, r_hip_pitch: 0.8041, r_knee: 0.5024, r_ankle_pitch: -0.1531,
    r_ankle_roll: -0.0751}
- beat: 9.875
  pose: {head_pan: -0.0028, head_tilt: -0.0068, l_shoulder_pitch: 0.2996, l_shoulder_roll: 0.2898, l_elbow: 0.7852, r_shoulder_pitch: 0.0804, r_shoulder_roll: -0.2176, r_elbow: 0.5692, l_hip_yaw: -0.0084,
    l_hip_roll: 0.0144, l_hip_pitch: 0.1851, l_knee: 0.759, l_ankle_pitch: 0.7228, l_ankle_roll: 0.0281, r_hip_yaw: 0.0068, r_hip_roll: 0.1156, r_hip_pitch: 0.8062, r_knee: 0.5031, r_ankle_pitch: -0.1531,
    r_ankle_roll: -0.0742}
- beat: 10
  pose: {head_pan: -0.0035, head_tilt: -0.0079, l_shoulder_pitch: 0.2965, l_shoulder_roll: 0.2924, l_elbow: 0.7844, r_shoulder_pitch: 0.0777, r_shoulder_roll: -0.2174, r_elbow: 0.5606, l_hip_yaw: -0.0075,
    l_hip_roll: 0.0119, l_hip_pitch: 0.1832, l_knee: 0.7561, l_ankle_pitch: 0.7217, l_ankle_roll: 0.0289, r_hip_yaw: 0.0077, r_hip_roll: 0.1131, r_hip_pitch: 0.807, r_knee: 0.5049, r_ankle_pitch: -0.1523,
    r_ankle_roll: -0.0734}
- beat: 10.125
  pose: {head_pan: -0.004, head_tilt: -0.0094, l_shoulder_pitch: 0.2903, l_shoulder_roll: 0.2946, l_elbow: 0.7768, r_shoulder_pitch: 0.0753, r_shoulder_roll: -0.2176, r_elbow: 0.553, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0086, l_hip_pitch: 0.1786, l_knee: 0.7514, l_ankle_pitch: 0.7205, l_ankle_roll: 0.03, r_hip_yaw: 0.0096, r_hip_roll: 0.1099, r_hip_pitch: 0.8071, r_knee: 0.5083, r_ankle_pitch: -0.1502,
    r_ankle_roll: -0.0724}
- beat: 10.25
  pose: {head_pan: -0.0046, head_tilt: -0.0125, l_shoulder_pitch: 0.2761, l_shoulder_roll: 0.2965, l_elbow: 0.7516, r_shoulder_pitch: 0.0702, r_shoulder_roll: -0.2178, r_elbow: 0.544, l_hip_yaw: -0.0013,
    l_hip_roll: 0.002, l_hip_pitch: 0.1668, l_knee: 0.7407, l_ankle_pitch: 0.7181, l_ankle_roll: 0.0322, r_hip_yaw: 0.0135, r_hip_roll: 0.1034, r_hip_pitch: 0.8064, r_knee: 0.5166, r_ankle_pitch: -0.1449,
    r_ankle_roll: -0.0702}
- beat: 10.375
  pose: {head_pan: -0.005, head_tilt: -0.0184, l_shoulder_pitch: 0.2506, l_shoulder_roll: 0.2904, l_elbow: 0.6763, r_shoulder_pitch: 0.0567, r_shoulder_roll: -0.219, r_elbow: 0.5422, l_hip_yaw: 0.0035,
    l_hip_roll: -0.0109, l_hip_pitch: 0.1436, l_knee: 0.7189, l_ankle_pitch: 0.7124, l_ankle_roll: 0.0367, r_hip_yaw: 0.0176, r_hip_roll: 0.0908, r_hip_pitch: 0.8048, r_knee: 0.5342, r_ankle_pitch: -0.1329,
    r_ankle_roll: -0.0659}
- beat: 10.5
  pose: {head_pan: -0.0059, head_tilt: -0.0233, l_shoulder_pitch: 0.2215, l_shoulder_roll: 0.2674, l_elbow: 0.5626, r_shoulder_pitch: 0.0371, r_shoulder_roll: -0.2256, r_elbow: 0.5529, l_hip_yaw: -0.003,
    l_hip_roll: -0.0235, l_hip_pitch: 0.1251, l_knee: 0.6967, l_ankle_pitch: 0.7038, l_ankle_roll: 0.0415, r_hip_yaw: 0.0106, r_hip_roll: 0.0782, r_hip_pitch: 0.804, r_knee: 0.5523, r_ankle_pitch: -0.1192,
    r_ankle_roll: -0.0611}
- beat: 10.625
  pose: {head_pan: -0.0067, head_tilt: -0.0235, l_shoulder_pitch: 0.1738, l_shoulder_roll: 0.2477, l_elbow: 0.522, r_shoulder_pitch: 0.0317, r_shoulder_roll: -0.2406, r_elbow: 0.5643, l_hip_yaw: -0.0221,
    l_hip_roll: -0.0249, l_hip_pitch: 0.1248, l_knee: 0.6891, l_ankle_pitch: 0.6974, l_ankle_roll: 0.0426, r_hip_yaw: -0.0085, r_hip_roll: 0.0766, r_hip_pitch: 0.8031, r_knee: 0.558, r_ankle_pitch: -0.1116,
    r_ankle_roll: -0.0598}
- beat: 10.75
  pose: {head_pan: -0.0059, head_tilt: -0.0229, l_shoulder_pitch: 0.119, l_shoulder_roll: 0.2437, l_elbow: 0.5369, r_shoulder_pitch: 0.0389, r_shoulder_roll: -0.2574, r_elbow: 0.5727, l_hip_yaw: -0.0376,
    l_hip_roll: -0.022, l_hip_pitch: 0.1308, l_knee: 0.6889, l_ankle_pitch: 0.6942, l_ankle_roll: 0.0421, r_hip_yaw: -0.0237, r_hip_roll: 0.0792, r_hip_pitch: 0.8028, r_knee: 0.5572, r_ankle_pitch: -0.1092,
    r_ankle_roll: -0.0601}
- beat: 10.875
  pose: {head_pan: -0.0051, head_tilt: -0.0224, l_shoulder_pitch: 0.084, l_shoulder_roll: 0.2442, l_elbow: 0.5488, r_shoulder_pitch: 0.0465, r_shoulder_roll: -0.2702, r_elbow: 0.581, l_hip_yaw: -0.0453,
    l_hip_roll: -0.0193, l_hip_pitch: 0.1372, l_knee: 0.6911, l_ankle_pitch: 0.693, l_ankle_roll: 0.0414, r_hip_yaw: -0.0311, r_hip_roll: 0.0817, r_hip_pitch: 0.8036, r_knee: 0.5541, r_ankle_pitch: -0.1099,
    r_ankle_roll: -0.0605}
- beat: 11
  pose: {head_pan: -0.0047, head_tilt: -0.022, l_shoulder_pitch: 0.0652, l_shoulder_roll: 0.2443, l_elbow: 0.5538, r_shoulder_pitch: 0.0516, r_shoulder_roll: -0.2785, r_elbow: 0.5869, l_hip_yaw: -0.049,
    l_hip_roll: -0.0175, l_hip_pitch: 0.1419, l_knee: 0.6932, l_ankle_pitch: 0.6927, l_ankle_roll: 0.041, r_hip_yaw: -0.0346, r_hip_roll: 0.0833, r_hip_pitch: 0.8044, r_knee: 0.5514, r_ankle_pitch: -0.1112,
    r_ankle_roll: -0.0609}
- beat: 11.125
  pose: {head_pan: -0.0043, head_tilt: -0.0215, l_shoulder_pitch: 0.0497, l_shoulder_roll: 0.2436, l_elbow: 0.5555, r_shoulder_pitch: 0.057, r_shoulder_roll: -0.287, r_elbow: 0.5938, l_hip_yaw: -0.0519,
    l_hip_roll: -0.0157, l_hip_pitch: 0.1477, l_knee: 0.6961, l_ankle_pitch: 0.6926, l_ankle_roll: 0.0405, r_hip_yaw: -0.0373, r_hip_roll: 0.085, r_hip_pitch: 0.8057, r_knee: 0.5478, r_ankle_pitch: -0.1133,
    r_ankle_roll: -0.0612}
- beat: 11.25
  pose: {head_pan: -0.0038, head_tilt: -0.0207, l_shoulder_pitch: 0.0299, l_shoulder_roll: 0.241, l_elbow: 0.5526, r_shoulder_pitch: 0.0661, r_shoulder_roll: -0.3014, r_elbow: 0.6061, l_hip_yaw: -0.0557,
    l_hip_roll: -0.0127, l_hip_pitch: 0.1587, l_knee: 0.7021, l_ankle_pitch: 0.6928, l_ankle_roll: 0.0399, r_hip_yaw: -0.0406, r_hip_roll: 0.0878, r_hip_pitch: 0.8087, r_knee: 0.5406, r_ankle_pitch: -0.1181,
    r_ankle_roll: -0.0618}
- beat: 11.375
  pose: {head_pan: -0.0032, head_tilt: -0.0192, l_shoulder_pitch: 0.0159, l_shoulder_roll: 0.2341, l_elbow: 0.5339, r_shoulder_pitch: 0.0792, r_shoulder_roll: -0.321, r_elbow: 0.6246, l_hip_yaw: -0.0586,
    l_hip_roll: -0.0089, l_hip_pitch: 0.1777, l_knee: 0.7129, l_ankle_pitch: 0.6937, l_ankle_roll: 0.0392, r_hip_yaw: -0.0426, r_hip_roll: 0.0913, r_hip_pitch: 0.8148, r_knee: 0.528, r_ankle_pitch: -0.1276,
    r_ankle_roll: -0.0624}
- beat: 11.5
  pose: {head_pan: -0.0028, head_tilt: -0.0168, l_shoulder_pitch: 0.0138, l_shoulder_roll: 0.2297, l_elbow: 0.5123, r_shoulder_pitch: 0.0911, r_shoulder_roll: -0.3357, r_elbow: 0.6408, l_hip_yaw: -0.0565,
    l_hip_roll: -0.0032, l_hip_pitch: 0.1982, l_knee: 0.7277, l_ankle_pitch: 0.6973, l_ankle_roll: 0.0376, r_hip_yaw: -0.0395, r_hip_roll: 0.0969, r_hip_pitch: 0.8213, r_knee: 0.5132, r_ankle_pitch: -0.1394,
    r_ankle_roll: -0.064}
- beat: 11.625
  pose: {head_pan: -0.0027, head_tilt: -0.0142, l_shoulder_pitch: 0.0224, l_shoulder_roll: 0.2385, l_elbow: 0.5106, r_shoulder_pitch: 0.0906, r_shoulder_roll: -0.3333, r_elbow: 0.6501, l_hip_yaw: -0.0511,
    l_hip_roll: 0.0126, l_hip_pitch: 0.2131, l_knee: 0.7478, l_ankle_pitch: 0.7067, l_ankle_roll: 0.032, r_hip_yaw: -0.0337, r_hip_roll: 0.1125, r_hip_pitch: 0.821, r_knee: 0.4993, r_ankle_pitch: -0.1485,
    r_ankle_roll: -0.0695}
- beat: 11.75
  pose: {head_pan: -0.0025, head_tilt: -0.0133, l_shoulder_pitch: 0.0386, l_shoulder_roll: 0.2492, l_elbow: 0.5194, r_shoulder_pitch: 0.0781, r_shoulder_roll: -0.3176, r_elbow: 0.6504, l_hip_yaw: -0.0469,
    l_hip_roll: 0.0319, l_hip_pitch: 0.2197, l_knee: 0.7658, l_ankle_pitch: 0.7173, l_ankle_roll: 0.0248, r_hip_yaw: -0.0295, r_hip_roll: 0.1316, r_hip_pitch: 0.8155, r_knee: 0.4902, r_ankle_pitch: -0.1526,
    r_ankle_roll: -0.0764}
- beat: 11.875
  pose: {head_pan: -0.0024, head_tilt: -0.0136, l_shoulder_pitch: 0.0517, l_shoulder_roll: 0.2539, l_elbow: 0.5255, r_shoulder_pitch: 0.0705, r_shoulder_roll: -0.3043, r_elbow: 0.645, l_hip_yaw: -0.0416,
    l_hip_roll: 0.043, l_hip_pitch: 0.2206, l_knee: 0.7756, l_ankle_pitch: 0.7244, l_ankle_roll: 0.0206, r_hip_yaw: -0.0245, r_hip_roll: 0.1426, r_hip_pitch: 0.8114, r_knee: 0.4862, r_ankle_pitch: -0.1543,
    r_ankle_roll: -0.0804}
- beat: 12
  pose: {head_pan: -0.0022, head_tilt: -0.0141, l_shoulder_pitch: 0.0619, l_shoulder_roll: 0.2552, l_elbow: 0.5275, r_shoulder_pitch: 0.068, r_shoulder_roll: -0.2961, r_elbow: 0.6405, l_hip_yaw: -0.0368,
    l_hip_roll: 0.0479, l_hip_pitch: 0.2201, l_knee: 0.7804, l_ankle_pitch: 0.7283, l_ankle_roll: 0.0187, r_hip_yaw: -0.0197, r_hip_roll: 0.1475, r_hip_pitch: 0.8095, r_knee: 0.4844, r_ankle_pitch: -0.1554,
    r_ankle_roll: -0.0823}
- beat: 12.125
  pose: {head_pan: -0.002, head_tilt: -0.0147, l_shoulder_pitch: 0.0737, l_shoulder_roll: 0.2559, l_elbow: 0.5286, r_shoulder_pitch: 0.0663, r_shoulder_roll: -0.2881, r_elbow: 0.6364, l_hip_yaw: -0.0313,
    l_hip_roll: 0.0517, l_hip_pitch: 0.2194, l_knee: 0.7846, l_ankle_pitch: 0.732, l_ankle_roll: 0.0173, r_hip_yaw: -0.0143, r_hip_roll: 0.1513, r_hip_pitch: 0.8081, r_knee: 0.4828, r_ankle_pitch: -0.1567,
    r_ankle_roll: -0.0837}
- beat: 12.25
  pose: {head_pan: -0.0016, head_tilt: -0.0156, l_shoulder_pitch: 0.0984, l_shoulder_roll: 0.2552, l_elbow: 0.5288, r_shoulder_pitch: 0.0655, r_shoulder_roll: -0.2762, r_elbow: 0.6321, l_hip_yaw: -0.0207,
    l_hip_roll: 0.0547, l_hip_pitch: 0.218, l_knee: 0.7899, l_ankle_pitch: 0.7371, l_ankle_roll: 0.016, r_hip_yaw: -0.0039, r_hip_roll: 0.1544, r_hip_pitch: 0.807, r_knee: 0.4808, r_ankle_pitch: -0.1594,
    r_ankle_roll: -0.0851}
- beat: 12.375
  pose: {head_pan: -0.0018, head_tilt: -0.0174, l_shoulder_pitch: 0.1459, l_shoulder_roll: 0.2498, l_elbow: 0.532, r_shoulder_pitch: 0.0646, r_shoulder_roll: -0.2627, r_elbow: 0.6366, l_hip_yaw: -0.0035,
    l_hip_roll: 0.0517, l_hip_pitch: 0.214, l_knee: 0.7929, l_ankle_pitch: 0.7416, l_ankle_roll: 0.0169, r_hip_yaw: 0.0131, r_hip_roll: 0.1517, r_hip_pitch: 0.8079, r_knee: 0.4798, r_ankle_pitch: -0.1636,
    r_ankle_roll: -0.0845}
- beat: 12.5
  pose: {head_pan: -0.004, head_tilt: -0.021, l_shoulder_pitch: 0.206, l_shoulder_roll: 0.2404, l_elbow: 0.5571, r_shoulder_pitch: 0.0583, r_shoulder_roll: -0.2521, r_elbow: 0.6563, l_hip_yaw: 0.0153, l_hip_roll: 0.0408,
    l_hip_pitch: 0.2038, l_knee: 0.7882, l_ankle_pitch: 0.7429, l_ankle_roll: 0.0206, r_hip_yaw: 0.0315, r_hip_roll: 0.1413, r_hip_pitch: 0.8092, r_knee: 0.4832, r_ankle_pitch: -0.166, r_ankle_roll: -0.0811}
- beat: 12.625
  pose: {head_pan: -0.0074, head_tilt: -0.024, l_shoulder_pitch: 0.2552, l_shoulder_roll: 0.2372, l_elbow: 0.6103, r_shoulder_pitch: 0.0521, r_shoulder_roll: -0.2404, r_elbow: 0.6728, l_hip_yaw: 0.0301,
    l_hip_roll: 0.0323, l_hip_pitch: 0.1968, l_knee: 0.7854, l_ankle_pitch: 0.7439, l_ankle_roll: 0.0234, r_hip_yaw: 0.046, r_hip_roll: 0.1331, r_hip_pitch: 0.8104, r_knee: 0.4851, r_ankle_pitch: -0.1686,
    r_ankle_roll: -0.0786}
- beat: 12.75
  pose: {head_pan: -0.01, head_tilt: -0.0243, l_shoulder_pitch: 0.2868, l_shoulder_roll: 0.2406, l_elbow: 0.6603, r_shoulder_pitch: 0.0503, r_shoulder_roll: -0.2294, r_elbow: 0.6756, l_hip_yaw: 0.0377,
    l_hip_roll: 0.03, l_hip_pitch: 0.2021, l_knee: 0.7906, l_ankle_pitch: 0.7459, l_ankle_roll: 0.024, r_hip_yaw: 0.0538, r_hip_roll: 0.1307, r_hip_pitch: 0.8141, r_knee: 0.4809, r_ankle_pitch: -0.1744,
    r_ankle_roll: -0.0781}
- beat: 12.875
  pose: {head_pan: -0.0115, head_tilt: -0.0239, l_shoulder_pitch: 0.3021, l_shoulder_roll: 0.2436, l_elbow: 0.69, r_shoulder_pitch: 0.0496, r_shoulder_roll: -0.2237, r_elbow: 0.673, l_hip_yaw: 0.0403, l_hip_roll: 0.0291,
    l_hip_pitch: 0.2085, l_knee: 0.7952, l_ankle_pitch: 0.747, l_ankle_roll: 0.0241, r_hip_yaw: 0.0567, r_hip_roll: 0.1299, r_hip_pitch: 0.8174, r_knee: 0.4771, r_ankle_pitch: -0.1787, r_ankle_roll: -0.0779}
- beat: 13
  pose: {head_pan: -0.0122, head_tilt: -0.0237, l_shoulder_pitch: 0.3084, l_shoulder_roll: 0.2454, l_elbow: 0.7055, r_shoulder_pitch: 0.0493, r_shoulder_roll: -0.2215, r_elbow: 0.6696, l_hip_yaw: 0.0414,
    l_hip_roll: 0.0283, l_hip_pitch: 0.2122, l_knee: 0.7974, l_ankle_pitch: 0.7473, l_ankle_roll: 0.0244, r_hip_yaw: 0.058, r_hip_roll: 0.129, r_hip_pitch: 0.8194, r_knee: 0.4752, r_ankle_pitch: -0.1809,
    r_ankle_roll: -0.0777}
- beat: 13.125
  pose: {head_pan: -0.0129, head_tilt: -0.0235, l_shoulder_pitch: 0.3131, l_shoulder_roll: 0.2471, l_elbow: 0.7193, r_shoulder_pitch: 0.0493, r_shoulder_roll: -0.22, r_elbow: 0.6652, l_hip_yaw: 0.0425,
    l_hip_roll: 0.0271, l_hip_pitch: 0.2154, l_knee: 0.7991, l_ankle_pitch: 0.7474, l_ankle_roll: 0.0247, r_hip_yaw: 0.0593, r_hip_roll: 0.1279, r_hip_pitch: 0.8215, r_knee: 0.4735, r_ankle_pitch: -0.183,
    r_ankle_roll: -0.0774}
- beat: 13.25
  pose: {head_pan: -0.014, head_tilt: -0.0237, l_shoulder_pitch: 0.3149, l_shoulder_roll: 0.2498, l_elbow: 0.7342, r_shoulder_pitch: 0.05, r_shoulder_roll: -0.2193, r_elbow: 0.6545, l_hip_yaw: 0.0448, l_hip_roll: 0.0237,
    l_hip_pitch: 0.218, l_knee: 0.7991, l_ankle_pitch: 0.7467, l_ankle_roll: 0.0259, r_hip_yaw: 0.0617, r_hip_roll: 0.1244, r_hip_pitch: 0.8246, r_knee: 0.4725, r_ankle_pitch: -0.185, r_ankle_roll: -0.0763}
- beat: 13.375
  pose: {head_pan: -0.0155, head_tilt: -0.0253, l_shoulder_pitch: 0.3054, l_shoulder_roll: 0.2529, l_elbow: 0.7312, r_shoulder_pitch: 0.0512, r_shoulder_roll: -0.2195, r_elbow: 0.6324, l_hip_yaw: 0.0502,
    l_hip_roll: 0.0147, l_hip_pitch: 0.212, l_knee: 0.7905, l_ankle_pitch: 0.7438, l_ankle_roll: 0.0289, r_hip_yaw: 0.0672, r_hip_roll: 0.1156, r_hip_pitch: 0.8271, r_knee: 0.4768, r_ankle_pitch: -0.1837,
    r_ankle_roll: -0.0734}
- beat: 13.5
  pose: {head_pan: -0.0173, head_tilt: -0.0294, l_shoulder_pitch: 0.278, l_shoulder_roll: 0.2493, l_elbow: 0.6666, r_shoulder_pitch: 0.0425, r_shoulder_roll: -0.219, r_elbow: 0.6065, l_hip_yaw: 0.0555,
    l_hip_roll: -0.0027, l_hip_pitch: 0.1849, l_knee: 0.7619, l_ankle_pitch: 0.7349, l_ankle_roll: 0.0348, r_hip_yaw: 0.0716, r_hip_roll: 0.0984, r_hip_pitch: 0.8252, r_knee: 0.4954, r_ankle_pitch: -0.1712,
    r_ankle_roll: -0.0675}
- beat: 13.625
  pose: {head_pan: -0.0197, head_tilt: -0.0336, l_shoulder_pitch: 0.2494, l_shoulder_roll: 0.2339, l_elbow: 0.5685, r_shoulder_pitch: 0.0198, r_shoulder_roll: -0.2216, r_elbow: 0.5929, l_hip_yaw: 0.045,
    l_hip_roll: -0.0235, l_hip_pitch: 0.1587, l_knee: 0.7268, l_ankle_pitch: 0.7195, l_ankle_roll: 0.0422, r_hip_yaw: 0.0605, r_hip_roll: 0.0778, r_hip_pitch: 0.8243, r_knee: 0.519, r_ankle_pitch: -0.1534,
    r_ankle_roll: -0.0603}
- beat: 13.75
  pose: {head_pan: -0.0221, head_tilt: -0.0354, l_shoulder_pitch: 0.2212, l_shoulder_roll: 0.2268, l_elbow: 0.5255, r_shoulder_pitch: 0.0002, r_shoulder_roll: -0.2272, r_elbow: 0.5942, l_hip_yaw: 0.0234,
    l_hip_roll: -0.0346, l_hip_pitch: 0.1532, l_knee: 0.708, l_ankle_pitch: 0.7068, l_ankle_roll: 0.0462, r_hip_yaw: 0.0389, r_hip_roll: 0.0669, r_hip_pitch: 0.8259, r_knee: 0.531, r_ankle_pitch: -0.1427,
    r_ankle_roll: -0.0565}
- beat: 13.875
  pose: {head_pan: -0.0235, head_tilt: -0.0361, l_shoulder_pitch: 0.1983, l_shoulder_roll: 0.231, l_elbow: 0.5238, r_shoulder_pitch: -0.0089, r_shoulder_roll: -0.2324, r_elbow: 0.6001, l_hip_yaw: 0.0072,
    l_hip_roll: -0.0375, l_hip_pitch: 0.1565, l_knee: 0.7021, l_ankle_pitch: 0.7002, l_ankle_roll: 0.0472, r_hip_yaw: 0.023, r_hip_roll: 0.0639, r_hip_pitch: 0.8275, r_knee: 0.5339, r_ankle_pitch: -0.1387,
    r_ankle_roll: -0.0555}
- beat: 14
  pose: {head_pan: -0.0241, head_tilt: -0.0363, l_shoulder_pitch: 0.1833, l_shoulder_roll: 0.2361, l_elbow: 0.5283, r_shoulder_pitch: -0.0128, r_shoulder_roll: -0.236, r_elbow: 0.605, l_hip_yaw: -0.0021,
    l_hip_roll: -0.0382, l_hip_pitch: 0.1599, l_knee: 0.7002, l_ankle_pitch: 0.6969, l_ankle_roll: 0.0473, r_hip_yaw: 0.0139, r_hip_roll: 0.0632, r_hip_pitch: 0.8285, r_knee: 0.5344, r_ankle_pitch: -0.1373,
    r_ankle_roll: -0.0553}
- beat: 14.125
  pose: {head_pan: -0.0244, head_tilt: -0.0364, l_shoulder_pitch: 0.1676, l_shoulder_roll: 0.2429, l_elbow: 0.5351, r_shoulder_pitch: -0.0155, r_shoulder_roll: -0.2398, r_elbow: 0.6108, l_hip_yaw: -0.0107,
    l_hip_roll: -0.0382, l_hip_pitch: 0.1642, l_knee: 0.6993, l_ankle_pitch: 0.6941, l_ankle_roll: 0.0473, r_hip_yaw: 0.0055, r_hip_roll: 0.0631, r_hip_pitch: 0.8297, r_knee: 0.534, r_ankle_pitch: -0.1366,
    r_ankle_roll: -0.0553}
- beat: 14.25
  pose: {head_pan: -0.0246, head_tilt: -0.0361, l_shoulder_pitch: 0.1412, l_shoulder_roll: 0.2549, l_elbow: 0.5461, r_shoulder_pitch: -0.0182, r_shoulder_roll: -0.2468, r_elbow: 0.6218, l_hip_yaw: -0.0232,
    l_hip_roll: -0.0371, l_hip_pitch: 0.1727, l_knee: 0.6998, l_ankle_pitch: 0.6906, l_ankle_roll: 0.0468, r_hip_yaw: -0.0065, r_hip_roll: 0.064, r_hip_pitch: 0.8321, r_knee: 0.5315, r_ankle_pitch: -0.1368,
    r_ankle_roll: -0.0557}
- beat: 14.375
  pose: {head_pan: -0.0242, head_tilt: -0.0344, l_shoulder_pitch: 0.1059, l_shoulder_roll: 0.2671, l_elbow: 0.5554, r_shoulder_pitch: -0.0187, r_shoulder_roll: -0.258, r_elbow: 0.6393, l_hip_yaw: -0.0384,
    l_hip_roll: -0.0341, l_hip_pitch: 0.1903, l_knee: 0.7049, l_ankle_pitch: 0.687, l_ankle_roll: 0.0457, r_hip_yaw: -0.0209, r_hip_roll: 0.0666, r_hip_pitch: 0.8373, r_knee: 0.5236, r_ankle_pitch: -0.141,
    r_ankle_roll: -0.0565}
- beat: 14.5
  pose: {head_pan: -0.0242, head_tilt: -0.0308, l_shoulder_pitch: 0.0819, l_shoulder_roll: 0.2669, l_elbow: 0.5533, r_shoulder_pitch: -0.0163, r_shoulder_roll: -0.2693, r_elbow: 0.6546, l_hip_yaw: -0.0542,
    l_hip_roll: -0.0306, l_hip_pitch: 0.2189, l_knee: 0.7157, l_ankle_pitch: 0.6836, l_ankle_roll: 0.0447, r_hip_yaw: -0.0353, r_hip_roll: 0.0696, r_hip_pitch: 0.8473, r_knee: 0.5091, r_ankle_pitch: -0.151,
    r_ankle_roll: -0.0572}
- beat: 14.625
  pose: {head_pan: -0.0245, head_tilt: -0.0279, l_shoulder_pitch: 0.0742, l_shoulder_roll: 0.259, l_elbow: 0.5463, r_shoulder_pitch: -0.0158, r_shoulder_roll: -0.2735, r_elbow: 0.6568, l_hip_yaw: -0.0675,
    l_hip_roll: -0.0271, l_hip_pitch: 0.245, l_knee: 0.7263, l_ankle_pitch: 0.6809, l_ankle_roll: 0.0438, r_hip_yaw: -0.0474, r_hip_roll: 0.0724, r_hip_pitch: 0.8566, r_knee: 0.4962, r_ankle_pitch: -0.1604,
    r_ankle_roll: -0.0577}
- beat: 14.75
  pose: {head_pan: -0.0248, head_tilt: -0.0271, l_shoulder_pitch: 0.0729, l_shoulder_roll: 0.2571, l_elbow: 0.5425, r_shoulder_pitch: -0.0179, r_shoulder_roll: -0.2693, r_elbow: 0.6515, l_hip_yaw: -0.0755,
    l_hip_roll: -0.0174, l_hip_pitch: 0.2583, l_knee: 0.7367, l_ankle_pitch: 0.6827, l_ankle_roll: 0.0404, r_hip_yaw: -0.0549, r_hip_roll: 0.0817, r_hip_pitch: 0.8576, r_knee: 0.4882, r_ankle_pitch: -0.1643,
    r_ankle_roll: -0.0608}
- beat: 14.875
  pose: {head_pan: -0.0252, head_tilt: -0.0272, l_shoulder_pitch: 0.0748, l_shoulder_roll: 0.2596, l_elbow: 0.5403, r_shoulder_pitch: -0.0195, r_shoulder_roll: -0.2615, r_elbow: 0.6449, l_hip_yaw: -0.0797,
    l_hip_roll: -0.0051, l_hip_pitch: 0.2628, l_knee: 0.746, l_ankle_pitch: 0.687, l_ankle_roll: 0.036, r_hip_yaw: -0.0592, r_hip_roll: 0.0938, r_hip_pitch: 0.8534, r_knee: 0.4839, r_ankle_pitch: -0.1647,
    r_ankle_roll: -0.065}
- beat: 15
  pose: {head_pan: -0.0254, head_tilt: -0.0273, l_shoulder_pitch: 0.0763, l_shoulder_roll: 0.2618, l_elbow: 0.5394, r_shoulder_pitch: -0.0205, r_shoulder_roll: -0.2556, r_elbow: 0.6399, l_hip_yaw: -0.0818,
    l_hip_roll: 0.0036, l_hip_pitch: 0.264, l_knee: 0.752, l_ankle_pitch: 0.6904, l_ankle_roll: 0.0329, r_hip_yaw: -0.0615, r_hip_roll: 0.1024, r_hip_pitch: 0.8495, r_knee: 0.4817, r_ankle_pitch: -0.1643,
    r_ankle_roll: -0.0679}
- beat: 15.125
  pose: {head_pan: -0.0257, head_tilt: -0.0276, l_shoulder_pitch: 0.0772, l_shoulder_roll: 0.2638, l_elbow: 0.5397, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.2488, r_elbow: 0.634, l_hip_yaw: -0.0832,
    l_hip_roll: 0.0132, l_hip_pitch: 0.2629, l_knee: 0.7577, l_ankle_pitch: 0.6944, l_ankle_roll: 0.0294, r_hip_yaw: -0.0631, r_hip_roll: 0.1118, r_hip_pitch: 0.8443, r_knee: 0.4805, r_ankle_pitch: -0.1628,
    r_ankle_roll: -0.0712}
- beat: 15.25
  pose: {head_pan: -0.0261, head_tilt: -0.0281, l_shoulder_pitch: 0.0776, l_shoulder_roll: 0.2662, l_elbow: 0.5414, r_shoulder_pitch: -0.0222, r_shoulder_roll: -0.2376, r_elbow: 0.6246, l_hip_yaw: -0.0837,
    l_hip_roll: 0.0291, l_hip_pitch: 0.2585, l_knee: 0.7665, l_ankle_pitch: 0.7017, l_ankle_roll: 0.0237, r_hip_yaw: -0.0643, r_hip_roll: 0.1274, r_hip_pitch: 0.8345, r_knee: 0.4796, r_ankle_pitch: -0.1596,
    r_ankle_roll: -0.0766}
- beat: 15.375
  pose: {head_pan: -0.0268, head_tilt: -0.0282, l_shoulder_pitch: 0.0784, l_shoulder_roll: 0.2669, l_elbow: 0.544, r_shoulder_pitch: -0.0201, r_shoulder_roll: -0.2243, r_elbow: 0.6171, l_hip_yaw: -0.0785,
    l_hip_roll: 0.0503, l_hip_pitch: 0.2474, l_knee: 0.7779, l_ankle_pitch: 0.7137, l_ankle_roll: 0.0161, r_hip_yaw: -0.0601, r_hip_roll: 0.1485, r_hip_pitch: 0.8195, r_knee: 0.4797, r_ankle_pitch: -0.1547,
    r_ankle_roll: -0.0837}
- beat: 15.5
  pose: {head_pan: -0.0274, head_tilt: -0.028, l_shoulder_pitch: 0.0948, l_shoulder_roll: 0.2645, l_elbow: 0.5413, r_shoulder_pitch: -0.0077, r_shoulder_roll: -0.2192, r_elbow: 0.6229, l_hip_yaw: -0.0664,
    l_hip_roll: 0.0654, l_hip_pitch: 0.2342, l_knee: 0.7874, l_ankle_pitch: 0.7255, l_ankle_roll: 0.0108, r_hip_yaw: -0.0491, r_hip_roll: 0.1636, r_hip_pitch: 0.8064, r_knee: 0.4805, r_ankle_pitch: -0.1516,
    r_ankle_roll: -0.0889}
- beat: 15.625
  pose: {head_pan: -0.0284, head_tilt: -0.0298, l_shoulder_pitch: 0.1343, l_shoulder_roll: 0.259, l_elbow: 0.5384, r_shoulder_pitch: 0.0057, r_shoulder_roll: -0.2204, r_elbow: 0.638, l_hip_yaw: -0.0603,
    l_hip_roll: 0.0678, l_hip_pitch: 0.22, l_knee: 0.7871, l_ankle_pitch: 0.7296, l_ankle_roll: 0.0101, r_hip_yaw: -0.0439, r_hip_roll: 0.1663, r_hip_pitch: 0.7975, r_knee: 0.4855, r_ankle_pitch: -0.1476,
    r_ankle_roll: -0.0898}
- beat: 15.75
  pose: {head_pan: -0.0302, head_tilt: -0.0312, l_shoulder_pitch: 0.1686, l_shoulder_roll: 0.2522, l_elbow: 0.5495, r_shoulder_pitch: 0.0086, r_shoulder_roll: -0.2193, r_elbow: 0.6525, l_hip_yaw: -0.0624,
    l_hip_roll: 0.0669, l_hip_pitch: 0.2081, l_knee: 0.7826, l_ankle_pitch: 0.7291, l_ankle_roll: 0.0104, r_hip_yaw: -0.0469, r_hip_roll: 0.1655, r_hip_pitch: 0.7903, r_knee: 0.4917, r_ankle_pitch: -0.1422,
    r_ankle_roll: -0.0894}
- beat: 15.875
  pose: {head_pan: -0.0314, head_tilt: -0.0312, l_shoulder_pitch: 0.186, l_shoulder_roll: 0.2485, l_elbow: 0.5619, r_shoulder_pitch: 0.008, r_shoulder_roll: -0.2179, r_elbow: 0.6615, l_hip_yaw: -0.065,
    l_hip_roll: 0.0668, l_hip_pitch: 0.2025, l_knee: 0.7802, l_ankle_pitch: 0.7285, l_ankle_roll: 0.0104, r_hip_yaw: -0.0499, r_hip_roll: 0.1654, r_hip_pitch: 0.7865, r_knee: 0.4948, r_ankle_pitch: -0.1392,
    r_ankle_roll: -0.0893}
- beat: 16
  pose: {head_pan: -0.032, head_tilt: -0.031, l_shoulder_pitch: 0.1935, l_shoulder_roll: 0.247, l_elbow: 0.5687, r_shoulder_pitch: 0.0075, r_shoulder_roll: -0.2171, r_elbow: 0.6659, l_hip_yaw: -0.0663,
    l_hip_roll: 0.0669, l_hip_pitch: 0.2003, l_knee: 0.7794, l_ankle_pitch: 0.7282, l_ankle_roll: 0.0104, r_hip_yaw: -0.0513, r_hip_roll: 0.1654, r_hip_pitch: 0.785, r_knee: 0.496, r_ankle_pitch: -0.138,
    r_ankle_roll: -0.0893}
