# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_029_032
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 29-32, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0381, head_tilt: 0.1177, l_shoulder_pitch: 1.2756, l_shoulder_roll: 0.3567, l_elbow: 1.1343, r_shoulder_pitch: 1.0604, r_shoulder_roll: -0.9159, r_elbow: 1.0509, l_hip_yaw: -0.0841,
    l_hip_roll: 0.1391, l_hip_pitch: 0.0152, l_knee: 0.7107, l_ankle_pitch: 0.6906, l_ankle_roll: -0.0732, r_hip_yaw: -0.0837, r_hip_roll: 0.0465, r_hip_pitch: 0.6202, r_knee: 0.6431, r_ankle_pitch: 0.018,
    r_ankle_roll: 0.0194}
- beat: 0.125
  pose: {head_pan: -0.0343, head_tilt: 0.1016, l_shoulder_pitch: 1.4267, l_shoulder_roll: 0.3916, l_elbow: 1.0322, r_shoulder_pitch: 1.2112, r_shoulder_roll: -0.9438, r_elbow: 0.9742, l_hip_yaw: -0.0577,
    l_hip_roll: 0.1426, l_hip_pitch: 0.0333, l_knee: 0.7187, l_ankle_pitch: 0.6935, l_ankle_roll: -0.0744, r_hip_yaw: -0.0584, r_hip_roll: 0.0504, r_hip_pitch: 0.6346, r_knee: 0.6264, r_ankle_pitch: -0.0002,
    r_ankle_roll: 0.0178}
- beat: 0.25
  pose: {head_pan: -0.0306, head_tilt: 0.066, l_shoulder_pitch: 1.577, l_shoulder_roll: 0.5018, l_elbow: 1.0318, r_shoulder_pitch: 1.3585, r_shoulder_roll: -1.0246, r_elbow: 1.0056, l_hip_yaw: -0.0205,
    l_hip_roll: 0.1401, l_hip_pitch: 0.0642, l_knee: 0.7249, l_ankle_pitch: 0.6943, l_ankle_roll: -0.0743, r_hip_yaw: -0.0235, r_hip_roll: 0.0484, r_hip_pitch: 0.6628, r_knee: 0.604, r_ankle_pitch: -0.0254,
    r_ankle_roll: 0.0175}
- beat: 0.375
  pose: {head_pan: -0.033, head_tilt: 0.021, l_shoulder_pitch: 1.7166, l_shoulder_roll: 0.6445, l_elbow: 1.1326, r_shoulder_pitch: 1.4762, r_shoulder_roll: -1.1476, r_elbow: 1.1218, l_hip_yaw: 0.0223, l_hip_roll: 0.1313,
    l_hip_pitch: 0.0967, l_knee: 0.7272, l_ankle_pitch: 0.6944, l_ankle_roll: -0.0723, r_hip_yaw: 0.0164, r_hip_roll: 0.0399, r_hip_pitch: 0.6966, r_knee: 0.5823, r_ankle_pitch: -0.0508, r_ankle_roll: 0.0194}
- beat: 0.5
  pose: {head_pan: -0.0411, head_tilt: -0.0006, l_shoulder_pitch: 1.8059, l_shoulder_roll: 0.7877, l_elbow: 1.2727, r_shoulder_pitch: 1.51, r_shoulder_roll: -1.2799, r_elbow: 1.267, l_hip_yaw: 0.0627, l_hip_roll: 0.1122,
    l_hip_pitch: 0.116, l_knee: 0.7203, l_ankle_pitch: 0.6927, l_ankle_roll: -0.0666, r_hip_yaw: 0.0546, r_hip_roll: 0.0207, r_hip_pitch: 0.7273, r_knee: 0.5714, r_ankle_pitch: -0.0681, r_ankle_roll: 0.0252}
- beat: 0.625
  pose: {head_pan: -0.0565, head_tilt: 0.0131, l_shoulder_pitch: 1.7937, l_shoulder_roll: 0.897, l_elbow: 1.4049, r_shoulder_pitch: 1.4366, r_shoulder_roll: -1.3701, r_elbow: 1.4127, l_hip_yaw: 0.0963,
    l_hip_roll: 0.083, l_hip_pitch: 0.1181, l_knee: 0.7055, l_ankle_pitch: 0.6886, l_ankle_roll: -0.057, r_hip_yaw: 0.087, r_hip_roll: -0.0088, r_hip_pitch: 0.75, r_knee: 0.573, r_ankle_pitch: -0.076, r_ankle_roll: 0.0353}
- beat: 0.75
  pose: {head_pan: -0.0797, head_tilt: 0.0465, l_shoulder_pitch: 1.6833, l_shoulder_roll: 0.9116, l_elbow: 1.4696, r_shoulder_pitch: 1.3, r_shoulder_roll: -1.3559, r_elbow: 1.5272, l_hip_yaw: 0.1183, l_hip_roll: 0.0553,
    l_hip_pitch: 0.117, l_knee: 0.6968, l_ankle_pitch: 0.6848, l_ankle_roll: -0.0472, r_hip_yaw: 0.1085, r_hip_roll: -0.037, r_hip_pitch: 0.7632, r_knee: 0.5753, r_ankle_pitch: -0.083, r_ankle_roll: 0.0456}
- beat: 0.875
  pose: {head_pan: -0.0943, head_tilt: 0.0759, l_shoulder_pitch: 1.5383, l_shoulder_roll: 0.8226, l_elbow: 1.4216, r_shoulder_pitch: 1.1503, r_shoulder_roll: -1.2485, r_elbow: 1.5505, l_hip_yaw: 0.1233,
    l_hip_roll: 0.0464, l_hip_pitch: 0.1332, l_knee: 0.7094, l_ankle_pitch: 0.6848, l_ankle_roll: -0.0434, r_hip_yaw: 0.1132, r_hip_roll: -0.0461, r_hip_pitch: 0.769, r_knee: 0.5625, r_ankle_pitch: -0.0977,
    r_ankle_roll: 0.0497}
- beat: 1
  pose: {head_pan: -0.0779, head_tilt: 0.0955, l_shoulder_pitch: 1.3876, l_shoulder_roll: 0.6849, l_elbow: 1.3001, r_shoulder_pitch: 0.9993, r_shoulder_roll: -1.1049, r_elbow: 1.4747, l_hip_yaw: 0.1045,
    l_hip_roll: 0.0547, l_hip_pitch: 0.1718, l_knee: 0.7386, l_ankle_pitch: 0.685, l_ankle_roll: -0.0452, r_hip_yaw: 0.0936, r_hip_roll: -0.0372, r_hip_pitch: 0.773, r_knee: 0.5375, r_ankle_pitch: -0.1175,
    r_ankle_roll: 0.0473}
- beat: 1.125
  pose: {head_pan: -0.034, head_tilt: 0.1077, l_shoulder_pitch: 1.2366, l_shoulder_roll: 0.5395, l_elbow: 1.17, r_shoulder_pitch: 0.8483, r_shoulder_roll: -0.9543, r_elbow: 1.3664, l_hip_yaw: 0.0591, l_hip_roll: 0.0715,
    l_hip_pitch: 0.2272, l_knee: 0.7719, l_ankle_pitch: 0.6796, l_ankle_roll: -0.0504, r_hip_yaw: 0.0468, r_hip_roll: -0.0194, r_hip_pitch: 0.78, r_knee: 0.5101, r_ankle_pitch: -0.1353, r_ankle_roll: 0.0413}
- beat: 1.25
  pose: {head_pan: 0.0044, head_tilt: 0.1091, l_shoulder_pitch: 1.0855, l_shoulder_roll: 0.4137, l_elbow: 1.1047, r_shoulder_pitch: 0.6972, r_shoulder_roll: -0.8034, r_elbow: 1.3247, l_hip_yaw: -0.0017,
    l_hip_roll: 0.1072, l_hip_pitch: 0.2922, l_knee: 0.8072, l_ankle_pitch: 0.6723, l_ankle_roll: -0.0637, r_hip_yaw: -0.0162, r_hip_roll: 0.0163, r_hip_pitch: 0.7886, r_knee: 0.4842, r_ankle_pitch: -0.1482,
    r_ankle_roll: 0.0283}
- beat: 1.375
  pose: {head_pan: 0.017, head_tilt: 0.1055, l_shoulder_pitch: 0.9345, l_shoulder_roll: 0.3332, l_elbow: 1.1515, r_shoulder_pitch: 0.5461, r_shoulder_roll: -0.6558, r_elbow: 1.3888, l_hip_yaw: -0.0593,
    l_hip_roll: 0.1698, l_hip_pitch: 0.3595, l_knee: 0.8467, l_ankle_pitch: 0.6697, l_ankle_roll: -0.0885, r_hip_yaw: -0.0767, r_hip_roll: 0.0766, r_hip_pitch: 0.7962, r_knee: 0.4587, r_ankle_pitch: -0.1574,
    r_ankle_roll: 0.0062}
- beat: 1.5
  pose: {head_pan: 0.0127, head_tilt: 0.1041, l_shoulder_pitch: 0.7834, l_shoulder_roll: 0.3026, l_elbow: 1.2746, r_shoulder_pitch: 0.3954, r_shoulder_roll: -0.5288, r_elbow: 1.5048, l_hip_yaw: -0.1049,
    l_hip_roll: 0.2441, l_hip_pitch: 0.4164, l_knee: 0.882, l_ankle_pitch: 0.6712, l_ankle_roll: -0.1183, r_hip_yaw: -0.1256, r_hip_roll: 0.1465, r_hip_pitch: 0.8008, r_knee: 0.4383, r_ankle_pitch: -0.1612,
    r_ankle_roll: -0.0187}
- beat: 1.625
  pose: {head_pan: 0.004, head_tilt: 0.1037, l_shoulder_pitch: 0.6323, l_shoulder_roll: 0.3124, l_elbow: 1.4224, r_shoulder_pitch: 0.2493, r_shoulder_roll: -0.4609, r_elbow: 1.5904, l_hip_yaw: -0.1358,
    l_hip_roll: 0.3099, l_hip_pitch: 0.4437, l_knee: 0.9029, l_ankle_pitch: 0.6761, l_ankle_roll: -0.1442, r_hip_yaw: -0.1589, r_hip_roll: 0.2073, r_hip_pitch: 0.7953, r_knee: 0.4291, r_ankle_pitch: -0.1553,
    r_ankle_roll: -0.0392}
- beat: 1.75
  pose: {head_pan: -0.005, head_tilt: 0.0994, l_shoulder_pitch: 0.4813, l_shoulder_roll: 0.3322, l_elbow: 1.5733, r_shoulder_pitch: 0.1369, r_shoulder_roll: -0.4838, r_elbow: 1.5714, l_hip_yaw: -0.1524,
    l_hip_roll: 0.3422, l_hip_pitch: 0.4275, l_knee: 0.9009, l_ankle_pitch: 0.6819, l_ankle_roll: -0.1553, r_hip_yaw: -0.1754, r_hip_roll: 0.2364, r_hip_pitch: 0.7759, r_knee: 0.4358, r_ankle_pitch: -0.1383,
    r_ankle_roll: -0.0472}
- beat: 1.875
  pose: {head_pan: -0.0143, head_tilt: 0.092, l_shoulder_pitch: 0.3314, l_shoulder_roll: 0.3074, l_elbow: 1.7231, r_shoulder_pitch: 0.1152, r_shoulder_roll: -0.544, r_elbow: 1.4683, l_hip_yaw: -0.1512,
    l_hip_roll: 0.3207, l_hip_pitch: 0.3802, l_knee: 0.8756, l_ankle_pitch: 0.683, l_ankle_roll: -0.1445, r_hip_yaw: -0.1717, r_hip_roll: 0.2161, r_hip_pitch: 0.7564, r_knee: 0.4563, r_ankle_pitch: -0.1181,
    r_ankle_roll: -0.038}
- beat: 2
  pose: {head_pan: -0.0217, head_tilt: 0.0893, l_shoulder_pitch: 0.1928, l_shoulder_roll: 0.2427, l_elbow: 1.8621, r_shoulder_pitch: 0.1767, r_shoulder_roll: -0.5646, r_elbow: 1.3621, l_hip_yaw: -0.1241,
    l_hip_roll: 0.2534, l_hip_pitch: 0.3275, l_knee: 0.8361, l_ankle_pitch: 0.6781, l_ankle_roll: -0.1166, r_hip_yaw: -0.1415, r_hip_roll: 0.154, r_hip_pitch: 0.7529, r_knee: 0.4813, r_ankle_pitch: -0.1057,
    r_ankle_roll: -0.0158}
- beat: 2.125
  pose: {head_pan: -0.0223, head_tilt: 0.097, l_shoulder_pitch: 0.1008, l_shoulder_roll: 0.2147, l_elbow: 1.9566, r_shoulder_pitch: 0.2249, r_shoulder_roll: -0.5117, r_elbow: 1.3315, l_hip_yaw: -0.0781,
    l_hip_roll: 0.1751, l_hip_pitch: 0.2909, l_knee: 0.7961, l_ankle_pitch: 0.6697, l_ankle_roll: -0.087, r_hip_yaw: -0.0937, r_hip_roll: 0.0816, r_hip_pitch: 0.7672, r_knee: 0.4985, r_ankle_pitch: -0.1063,
    r_ankle_roll: 0.0078}
- beat: 2.25
  pose: {head_pan: -0.0126, head_tilt: 0.1141, l_shoulder_pitch: 0.1157, l_shoulder_roll: 0.2887, l_elbow: 1.9583, r_shoulder_pitch: 0.1703, r_shoulder_roll: -0.4055, r_elbow: 1.4115, l_hip_yaw: -0.0381,
    l_hip_roll: 0.1205, l_hip_pitch: 0.2755, l_knee: 0.7667, l_ankle_pitch: 0.6608, l_ankle_roll: -0.0695, r_hip_yaw: -0.0535, r_hip_roll: 0.0304, r_hip_pitch: 0.787, r_knee: 0.5048, r_ankle_pitch: -0.1138,
    r_ankle_roll: 0.022}
- beat: 2.375
  pose: {head_pan: -0.0018, head_tilt: 0.1268, l_shoulder_pitch: 0.2217, l_shoulder_roll: 0.4201, l_elbow: 1.921, r_shoulder_pitch: 0.0586, r_shoulder_roll: -0.3146, r_elbow: 1.5468, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0843, l_hip_pitch: 0.2606, l_knee: 0.7422, l_ankle_pitch: 0.653, l_ankle_roll: -0.0598, r_hip_yaw: -0.0268, r_hip_roll: -0.0045, r_hip_pitch: 0.8004, r_knee: 0.5138, r_ankle_pitch: -0.1158,
    r_ankle_roll: 0.0304}
- beat: 2.5
  pose: {head_pan: 0.0003, head_tilt: 0.1274, l_shoulder_pitch: 0.3609, l_shoulder_roll: 0.5537, l_elbow: 1.9444, r_shoulder_pitch: -0.0304, r_shoulder_roll: -0.2998, r_elbow: 1.696, l_hip_yaw: 0.0149,
    l_hip_roll: 0.0567, l_hip_pitch: 0.2289, l_knee: 0.7177, l_ankle_pitch: 0.6503, l_ankle_roll: -0.0521, r_hip_yaw: 0.0004, r_hip_roll: -0.0319, r_hip_pitch: 0.8022, r_knee: 0.5328, r_ankle_pitch: -0.108,
    r_ankle_roll: 0.0378}
- beat: 2.625
  pose: {head_pan: -0.0086, head_tilt: 0.1192, l_shoulder_pitch: 0.4884, l_shoulder_roll: 0.6402, l_elbow: 2.0476, r_shoulder_pitch: -0.0448, r_shoulder_roll: -0.3682, r_elbow: 1.8451, l_hip_yaw: 0.0441,
    l_hip_roll: 0.0413, l_hip_pitch: 0.1802, l_knee: 0.6958, l_ankle_pitch: 0.6549, l_ankle_roll: -0.0466, r_hip_yaw: 0.0316, r_hip_roll: -0.048, r_hip_pitch: 0.7905, r_knee: 0.5597, r_ankle_pitch: -0.0914,
    r_ankle_roll: 0.0435}
- beat: 2.75
  pose: {head_pan: -0.0267, head_tilt: 0.1061, l_shoulder_pitch: 0.5667, l_shoulder_roll: 0.6332, l_elbow: 2.1575, r_shoulder_pitch: 0.0209, r_shoulder_roll: -0.4775, r_elbow: 1.9763, l_hip_yaw: 0.0669,
    l_hip_roll: 0.0435, l_hip_pitch: 0.1273, l_knee: 0.6815, l_ankle_pitch: 0.6651, l_ankle_roll: -0.046, r_hip_yaw: 0.0569, r_hip_roll: -0.0466, r_hip_pitch: 0.7684, r_knee: 0.5873, r_ankle_pitch: -0.0701,
    r_ankle_roll: 0.0447}
- beat: 2.875
  pose: {head_pan: -0.0493, head_tilt: 0.0864, l_shoulder_pitch: 0.6111, l_shoulder_roll: 0.5665, l_elbow: 2.1854, r_shoulder_pitch: 0.1268, r_shoulder_roll: -0.5826, r_elbow: 2.0412, l_hip_yaw: 0.077,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0809, l_knee: 0.6761, l_ankle_pitch: 0.6772, l_ankle_roll: -0.0503, r_hip_yaw: 0.0695, r_hip_roll: -0.0303, r_hip_pitch: 0.7407, r_knee: 0.6098, r_ankle_pitch: -0.049,
    r_ankle_roll: 0.041}
- beat: 3
  pose: {head_pan: -0.0681, head_tilt: 0.0569, l_shoulder_pitch: 0.6615, l_shoulder_roll: 0.4967, l_elbow: 2.1098, r_shoulder_pitch: 0.25, r_shoulder_roll: -0.6634, r_elbow: 2.002, l_hip_yaw: 0.0727, l_hip_roll: 0.086,
    l_hip_pitch: 0.0432, l_knee: 0.6778, l_ankle_pitch: 0.6887, l_ankle_roll: -0.0577, r_hip_yaw: 0.0678, r_hip_roll: -0.0053, r_hip_pitch: 0.7103, r_knee: 0.6266, r_ankle_pitch: -0.0297, r_ankle_roll: 0.0338}
- beat: 3.125
  pose: {head_pan: -0.0744, head_tilt: 0.0279, l_shoulder_pitch: 0.7228, l_shoulder_roll: 0.4612, l_elbow: 1.9753, r_shoulder_pitch: 0.3683, r_shoulder_roll: -0.7148, r_elbow: 1.8854, l_hip_yaw: 0.0593,
    l_hip_roll: 0.1116, l_hip_pitch: 0.0175, l_knee: 0.6838, l_ankle_pitch: 0.6977, l_ankle_roll: -0.0659, r_hip_yaw: 0.0564, r_hip_roll: 0.0199, r_hip_pitch: 0.6829, r_knee: 0.6365, r_ankle_pitch: -0.015,
    r_ankle_roll: 0.0259}
- beat: 3.25
  pose: {head_pan: -0.0703, head_tilt: 0.0165, l_shoulder_pitch: 0.7655, l_shoulder_roll: 0.4707, l_elbow: 1.8371, r_shoulder_pitch: 0.4401, r_shoulder_roll: -0.7327, r_elbow: 1.7664, l_hip_yaw: 0.0474,
    l_hip_roll: 0.1347, l_hip_pitch: 0.0122, l_knee: 0.6948, l_ankle_pitch: 0.7041, l_ankle_roll: -0.0741, r_hip_yaw: 0.0454, r_hip_roll: 0.0426, r_hip_pitch: 0.6667, r_knee: 0.6333, r_ankle_pitch: -0.012,
    r_ankle_roll: 0.018}
- beat: 3.375
  pose: {head_pan: -0.0681, head_tilt: 0.0179, l_shoulder_pitch: 0.7742, l_shoulder_roll: 0.4879, l_elbow: 1.7477, r_shoulder_pitch: 0.4569, r_shoulder_roll: -0.718, r_elbow: 1.7104, l_hip_yaw: 0.0412,
    l_hip_roll: 0.1549, l_hip_pitch: 0.017, l_knee: 0.7064, l_ankle_pitch: 0.7092, l_ankle_roll: -0.0819, r_hip_yaw: 0.0394, r_hip_roll: 0.0623, r_hip_pitch: 0.6588, r_knee: 0.6241, r_ankle_pitch: -0.0152,
    r_ankle_roll: 0.0106}
- beat: 3.5
  pose: {head_pan: -0.0678, head_tilt: 0.0227, l_shoulder_pitch: 0.7439, l_shoulder_roll: 0.4915, l_elbow: 1.7523, r_shoulder_pitch: 0.4444, r_shoulder_roll: -0.6972, r_elbow: 1.7355, l_hip_yaw: 0.0391,
    l_hip_roll: 0.1625, l_hip_pitch: 0.0174, l_knee: 0.7091, l_ankle_pitch: 0.7109, l_ankle_roll: -0.0851, r_hip_yaw: 0.0373, r_hip_roll: 0.0698, r_hip_pitch: 0.6562, r_knee: 0.6221, r_ankle_pitch: -0.015,
    r_ankle_roll: 0.0077}
- beat: 3.625
  pose: {head_pan: -0.0641, head_tilt: 0.0264, l_shoulder_pitch: 0.6854, l_shoulder_roll: 0.5165, l_elbow: 1.8347, r_shoulder_pitch: 0.4089, r_shoulder_roll: -0.7168, r_elbow: 1.8068, l_hip_yaw: 0.04, l_hip_roll: 0.1543,
    l_hip_pitch: 0.0108, l_knee: 0.7003, l_ankle_pitch: 0.7085, l_ankle_roll: -0.0822, r_hip_yaw: 0.0382, r_hip_roll: 0.0618, r_hip_pitch: 0.6585, r_knee: 0.6306, r_ankle_pitch: -0.0092, r_ankle_roll: 0.0103}
- beat: 3.75
  pose: {head_pan: -0.0552, head_tilt: 0.0229, l_shoulder_pitch: 0.6444, l_shoulder_roll: 0.6107, l_elbow: 1.9126, r_shoulder_pitch: 0.3267, r_shoulder_roll: -0.8021, r_elbow: 1.8663, l_hip_yaw: 0.0401,
    l_hip_roll: 0.1397, l_hip_pitch: 0.0007, l_knee: 0.6861, l_ankle_pitch: 0.7039, l_ankle_roll: -0.0772, r_hip_yaw: 0.0384, r_hip_roll: 0.0477, r_hip_pitch: 0.6627, r_knee: 0.6445, r_ankle_pitch: 0.0003,
    r_ankle_roll: 0.0148}
- beat: 3.875
  pose: {head_pan: -0.0433, head_tilt: 0.0095, l_shoulder_pitch: 0.6331, l_shoulder_roll: 0.7359, l_elbow: 1.9264, r_shoulder_pitch: 0.2333, r_shoulder_roll: -0.8914, r_elbow: 1.8725, l_hip_yaw: 0.0362,
    l_hip_roll: 0.1255, l_hip_pitch: -0.0095, l_knee: 0.6726, l_ankle_pitch: 0.6989, l_ankle_roll: -0.0726, r_hip_yaw: 0.0346, r_hip_roll: 0.034, r_hip_pitch: 0.6654, r_knee: 0.6595, r_ankle_pitch: 0.0109,
    r_ankle_roll: 0.019}
- beat: 4
  pose: {head_pan: -0.0299, head_tilt: -0.0081, l_shoulder_pitch: 0.5975, l_shoulder_roll: 0.8243, l_elbow: 1.8713, r_shoulder_pitch: 0.1822, r_shoulder_roll: -0.9053, r_elbow: 1.8091, l_hip_yaw: 0.0305,
    l_hip_roll: 0.1105, l_hip_pitch: -0.0174, l_knee: 0.6615, l_ankle_pitch: 0.6936, l_ankle_roll: -0.0678, r_hip_yaw: 0.0292, r_hip_roll: 0.0193, r_hip_pitch: 0.6681, r_knee: 0.6732, r_ankle_pitch: 0.0198,
    r_ankle_roll: 0.0233}
- beat: 4.125
  pose: {head_pan: -0.017, head_tilt: -0.0229, l_shoulder_pitch: 0.4976, l_shoulder_roll: 0.813, l_elbow: 1.7917, r_shoulder_pitch: 0.1731, r_shoulder_roll: -0.8188, r_elbow: 1.7132, l_hip_yaw: 0.0255,
    l_hip_roll: 0.0923, l_hip_pitch: -0.0221, l_knee: 0.652, l_ankle_pitch: 0.6877, l_ankle_roll: -0.0618, r_hip_yaw: 0.0243, r_hip_roll: 0.0016, r_hip_pitch: 0.6725, r_knee: 0.6854, r_ankle_pitch: 0.0264,
    r_ankle_roll: 0.029}
- beat: 4.25
  pose: {head_pan: -0.0094, head_tilt: -0.0315, l_shoulder_pitch: 0.3643, l_shoulder_roll: 0.7029, l_elbow: 1.7378, r_shoulder_pitch: 0.1488, r_shoulder_roll: -0.6791, r_elbow: 1.6566, l_hip_yaw: 0.0198,
    l_hip_roll: 0.0759, l_hip_pitch: -0.0239, l_knee: 0.6439, l_ankle_pitch: 0.6821, l_ankle_roll: -0.0561, r_hip_yaw: 0.0185, r_hip_roll: -0.0145, r_hip_pitch: 0.6777, r_knee: 0.6952, r_ankle_pitch: 0.0318,
    r_ankle_roll: 0.0344}
- beat: 4.375
  pose: {head_pan: -0.0078, head_tilt: -0.0316, l_shoulder_pitch: 0.2496, l_shoulder_roll: 0.5595, l_elbow: 1.7149, r_shoulder_pitch: 0.094, r_shoulder_roll: -0.5304, r_elbow: 1.6523, l_hip_yaw: 0.013,
    l_hip_roll: 0.0662, l_hip_pitch: -0.0187, l_knee: 0.6392, l_ankle_pitch: 0.6772, l_ankle_roll: -0.0528, r_hip_yaw: 0.0113, r_hip_roll: -0.0241, r_hip_pitch: 0.6838, r_knee: 0.6978, r_ankle_pitch: 0.0333,
    r_ankle_roll: 0.0375}
- beat: 4.5
  pose: {head_pan: -0.0093, head_tilt: -0.0226, l_shoulder_pitch: 0.181, l_shoulder_roll: 0.4165, l_elbow: 1.7205, r_shoulder_pitch: 0.0369, r_shoulder_roll: -0.3902, r_elbow: 1.6774, l_hip_yaw: 0.0073,
    l_hip_roll: 0.0614, l_hip_pitch: -0.004, l_knee: 0.639, l_ankle_pitch: 0.6725, l_ankle_roll: -0.0511, r_hip_yaw: 0.0046, r_hip_roll: -0.0286, r_hip_pitch: 0.6924, r_knee: 0.6909, r_ankle_pitch: 0.028,
    r_ankle_roll: 0.039}
- beat: 4.625
  pose: {head_pan: -0.0107, head_tilt: -0.01, l_shoulder_pitch: 0.1639, l_shoulder_roll: 0.3038, l_elbow: 1.7445, r_shoulder_pitch: 0.0023, r_shoulder_roll: -0.2887, r_elbow: 1.7072, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0579, l_hip_pitch: 0.0171, l_knee: 0.6422, l_ankle_pitch: 0.6679, l_ankle_roll: -0.0498, r_hip_yaw: 0.0003, r_hip_roll: -0.032, r_hip_pitch: 0.703, r_knee: 0.6773, r_ankle_pitch: 0.0171,
    r_ankle_roll: 0.0402}
- beat: 4.75
  pose: {head_pan: -0.0114, head_tilt: -0.0019, l_shoulder_pitch: 0.1831, l_shoulder_roll: 0.2681, l_elbow: 1.7461, r_shoulder_pitch: -0.0086, r_shoulder_roll: -0.2621, r_elbow: 1.7429, l_hip_yaw: 0.0053,
    l_hip_roll: 0.0538, l_hip_pitch: 0.0359, l_knee: 0.6461, l_ankle_pitch: 0.6643, l_ankle_roll: -0.0483, r_hip_yaw: 0.0004, r_hip_roll: -0.0359, r_hip_pitch: 0.7131, r_knee: 0.6643, r_ankle_pitch: 0.0053,
    r_ankle_roll: 0.0416}
- beat: 4.875
  pose: {head_pan: -0.0131, head_tilt: 0.0006, l_shoulder_pitch: 0.2073, l_shoulder_roll: 0.3119, l_elbow: 1.7145, r_shoulder_pitch: -0.0059, r_shoulder_roll: -0.2775, r_elbow: 1.7841, l_hip_yaw: 0.011,
    l_hip_roll: 0.0515, l_hip_pitch: 0.0459, l_knee: 0.6485, l_ankle_pitch: 0.663, l_ankle_roll: -0.048, r_hip_yaw: 0.0056, r_hip_roll: -0.0381, r_hip_pitch: 0.7197, r_knee: 0.6565, r_ankle_pitch: -0.0029,
    r_ankle_roll: 0.0418}
- beat: 5
  pose: {head_pan: -0.0168, head_tilt: 0.001, l_shoulder_pitch: 0.213, l_shoulder_roll: 0.3929, l_elbow: 1.6689, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.2938, r_elbow: 1.7803, l_hip_yaw: 0.0203, l_hip_roll: 0.0516,
    l_hip_pitch: 0.0462, l_knee: 0.6488, l_ankle_pitch: 0.6639, l_ankle_roll: -0.0491, r_hip_yaw: 0.0148, r_hip_roll: -0.0382, r_hip_pitch: 0.7224, r_knee: 0.6549, r_ankle_pitch: -0.0063, r_ankle_roll: 0.0409}
- beat: 5.125
  pose: {head_pan: -0.0221, head_tilt: 0.0039, l_shoulder_pitch: 0.1958, l_shoulder_roll: 0.4428, l_elbow: 1.5988, r_shoulder_pitch: 0.0302, r_shoulder_roll: -0.3009, r_elbow: 1.6928, l_hip_yaw: 0.0307,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0397, l_knee: 0.6469, l_ankle_pitch: 0.6659, l_ankle_roll: -0.0494, r_hip_yaw: 0.0255, r_hip_roll: -0.0392, r_hip_pitch: 0.7226, r_knee: 0.6583, r_ankle_pitch: -0.0057,
    r_ankle_roll: 0.0407}
- beat: 5.25
  pose: {head_pan: -0.0293, head_tilt: 0.0164, l_shoulder_pitch: 0.1723, l_shoulder_roll: 0.4106, l_elbow: 1.4823, r_shoulder_pitch: 0.0557, r_shoulder_roll: -0.3062, r_elbow: 1.5547, l_hip_yaw: 0.0422,
    l_hip_roll: 0.0484, l_hip_pitch: 0.0356, l_knee: 0.6463, l_ankle_pitch: 0.6683, l_ankle_roll: -0.048, r_hip_yaw: 0.037, r_hip_roll: -0.0418, r_hip_pitch: 0.7238, r_knee: 0.6593, r_ankle_pitch: -0.0069,
    r_ankle_roll: 0.0423}
- beat: 5.375
  pose: {head_pan: -0.0338, head_tilt: 0.0443, l_shoulder_pitch: 0.1667, l_shoulder_roll: 0.3393, l_elbow: 1.3399, r_shoulder_pitch: 0.0824, r_shoulder_roll: -0.311, r_elbow: 1.4075, l_hip_yaw: 0.0529,
    l_hip_roll: 0.0475, l_hip_pitch: 0.049, l_knee: 0.6529, l_ankle_pitch: 0.6697, l_ankle_roll: -0.0465, r_hip_yaw: 0.0469, r_hip_roll: -0.0429, r_hip_pitch: 0.7308, r_knee: 0.646, r_ankle_pitch: -0.0189,
    r_ankle_roll: 0.044}
- beat: 5.5
  pose: {head_pan: -0.0259, head_tilt: 0.0793, l_shoulder_pitch: 0.1842, l_shoulder_roll: 0.2967, l_elbow: 1.196, r_shoulder_pitch: 0.0973, r_shoulder_roll: -0.2977, r_elbow: 1.277, l_hip_yaw: 0.056, l_hip_roll: 0.0485,
    l_hip_pitch: 0.0811, l_knee: 0.6653, l_ankle_pitch: 0.6681, l_ankle_roll: -0.0465, r_hip_yaw: 0.0484, r_hip_roll: -0.0416, r_hip_pitch: 0.7439, r_knee: 0.6204, r_ankle_pitch: -0.0395, r_ankle_roll: 0.044}
- beat: 5.625
  pose: {head_pan: -0.0046, head_tilt: 0.0982, l_shoulder_pitch: 0.1839, l_shoulder_roll: 0.314, l_elbow: 1.0859, r_shoulder_pitch: 0.0767, r_shoulder_roll: -0.2616, r_elbow: 1.2148, l_hip_yaw: 0.0509,
    l_hip_roll: 0.0509, l_hip_pitch: 0.1071, l_knee: 0.6725, l_ankle_pitch: 0.6645, l_ankle_roll: -0.0484, r_hip_yaw: 0.0419, r_hip_roll: -0.0389, r_hip_pitch: 0.7547, r_knee: 0.6031, r_ankle_pitch: -0.0524,
    r_ankle_roll: 0.0418}
- beat: 5.75
  pose: {head_pan: 0.0144, head_tilt: 0.0894, l_shoulder_pitch: 0.1116, l_shoulder_roll: 0.3793, l_elbow: 1.0747, r_shoulder_pitch: 0.0566, r_shoulder_roll: -0.2546, r_elbow: 1.2684, l_hip_yaw: 0.0541,
    l_hip_roll: 0.055, l_hip_pitch: 0.1024, l_knee: 0.6686, l_ankle_pitch: 0.6652, l_ankle_roll: -0.0514, r_hip_yaw: 0.0451, r_hip_roll: -0.035, r_hip_pitch: 0.7549, r_knee: 0.607, r_ankle_pitch: -0.049,
    r_ankle_roll: 0.039}
- beat: 5.875
  pose: {head_pan: 0.0213, head_tilt: 0.0605, l_shoulder_pitch: -0.014, l_shoulder_roll: 0.467, l_elbow: 1.1588, r_shoulder_pitch: 0.1015, r_shoulder_roll: -0.3163, r_elbow: 1.3919, l_hip_yaw: 0.0731, l_hip_roll: 0.0586,
    l_hip_pitch: 0.0738, l_knee: 0.6596, l_ankle_pitch: 0.6716, l_ankle_roll: -0.0535, r_hip_yaw: 0.0653, r_hip_roll: -0.0321, r_hip_pitch: 0.7471, r_knee: 0.624, r_ankle_pitch: -0.0373, r_ankle_roll: 0.0376}
- beat: 6
  pose: {head_pan: 0.017, head_tilt: 0.0237, l_shoulder_pitch: -0.1465, l_shoulder_roll: 0.5549, l_elbow: 1.2609, r_shoulder_pitch: 0.2148, r_shoulder_roll: -0.4355, r_elbow: 1.52, l_hip_yaw: 0.0969, l_hip_roll: 0.0582,
    l_hip_pitch: 0.0413, l_knee: 0.65, l_ankle_pitch: 0.6788, l_ankle_roll: -0.0532, r_hip_yaw: 0.0904, r_hip_roll: -0.0336, r_hip_pitch: 0.7389, r_knee: 0.6433, r_ankle_pitch: -0.0255, r_ankle_roll: 0.0388}
- beat: 6.125
  pose: {head_pan: 0.0056, head_tilt: -0.0099, l_shoulder_pitch: -0.2291, l_shoulder_roll: 0.626, l_elbow: 1.2883, r_shoulder_pitch: 0.3597, r_shoulder_roll: -0.5806, r_elbow: 1.5829, l_hip_yaw: 0.1086,
    l_hip_roll: 0.054, l_hip_pitch: 0.0231, l_knee: 0.6442, l_ankle_pitch: 0.6819, l_ankle_roll: -0.051, r_hip_yaw: 0.103, r_hip_roll: -0.0383, r_hip_pitch: 0.7347, r_knee: 0.6552, r_ankle_pitch: -0.0186,
    r_ankle_roll: 0.0416}
- beat: 6.25
  pose: {head_pan: -0.0129, head_tilt: -0.0409, l_shoulder_pitch: -0.2273, l_shoulder_roll: 0.6622, l_elbow: 1.2253, r_shoulder_pitch: 0.5103, r_shoulder_roll: -0.7285, r_elbow: 1.5336, l_hip_yaw: 0.1071,
    l_hip_roll: 0.0573, l_hip_pitch: 0.021, l_knee: 0.6476, l_ankle_pitch: 0.6841, l_ankle_roll: -0.0507, r_hip_yaw: 0.1018, r_hip_roll: -0.0351, r_hip_pitch: 0.7299, r_knee: 0.6541, r_ankle_pitch: -0.0183,
    r_ankle_roll: 0.0419}
- beat: 6.375
  pose: {head_pan: -0.0373, head_tilt: -0.072, l_shoulder_pitch: -0.1964, l_shoulder_roll: 0.6565, l_elbow: 1.1521, r_shoulder_pitch: 0.6613, r_shoulder_roll: -0.8628, r_elbow: 1.4345, l_hip_yaw: 0.1047,
    l_hip_roll: 0.0699, l_hip_pitch: 0.0322, l_knee: 0.6602, l_ankle_pitch: 0.6883, l_ankle_roll: -0.0532, r_hip_yaw: 0.0991, r_hip_roll: -0.0224, r_hip_pitch: 0.7259, r_knee: 0.6392, r_ankle_pitch: -0.0265,
    r_ankle_roll: 0.0393}
- beat: 6.5
  pose: {head_pan: -0.0571, head_tilt: -0.0985, l_shoulder_pitch: -0.1861, l_shoulder_roll: 0.6252, l_elbow: 1.1173, r_shoulder_pitch: 0.8124, r_shoulder_roll: -0.9628, r_elbow: 1.3835, l_hip_yaw: 0.1039,
    l_hip_roll: 0.0812, l_hip_pitch: 0.0561, l_knee: 0.6764, l_ankle_pitch: 0.6915, l_ankle_roll: -0.0555, r_hip_yaw: 0.0973, r_hip_roll: -0.011, r_hip_pitch: 0.7287, r_knee: 0.616, r_ankle_pitch: -0.0417,
    r_ankle_roll: 0.0369}
- beat: 6.625
  pose: {head_pan: -0.0635, head_tilt: -0.112, l_shoulder_pitch: -0.1996, l_shoulder_roll: 0.6031, l_elbow: 1.1189, r_shoulder_pitch: 0.9633, r_shoulder_roll: -1.0202, r_elbow: 1.4336, l_hip_yaw: 0.1034,
    l_hip_roll: 0.0868, l_hip_pitch: 0.0838, l_knee: 0.6901, l_ankle_pitch: 0.6922, l_ankle_roll: -0.057, r_hip_yaw: 0.0954, r_hip_roll: -0.0052, r_hip_pitch: 0.7371, r_knee: 0.594, r_ankle_pitch: -0.0575,
    r_ankle_roll: 0.0354}
- beat: 6.75
  pose: {head_pan: -0.059, head_tilt: -0.0997, l_shoulder_pitch: -0.2203, l_shoulder_roll: 0.6068, l_elbow: 1.137, r_shoulder_pitch: 1.1107, r_shoulder_roll: -1.0588, r_elbow: 1.5437, l_hip_yaw: 0.1007,
    l_hip_roll: 0.0916, l_hip_pitch: 0.1031, l_knee: 0.6982, l_ankle_pitch: 0.6919, l_ankle_roll: -0.0592, r_hip_yaw: 0.0918, r_hip_roll: -0.0002, r_hip_pitch: 0.7437, r_knee: 0.5806, r_ankle_pitch: -0.0667,
    r_ankle_roll: 0.033}
- beat: 6.875
  pose: {head_pan: -0.0458, head_tilt: -0.0563, l_shoulder_pitch: -0.2337, l_shoulder_roll: 0.6173, l_elbow: 1.1515, r_shoulder_pitch: 1.233, r_shoulder_roll: -1.0868, r_elbow: 1.6751, l_hip_yaw: 0.0904,
    l_hip_roll: 0.0969, l_hip_pitch: 0.1126, l_knee: 0.7004, l_ankle_pitch: 0.69, l_ankle_roll: -0.0619, r_hip_yaw: 0.081, r_hip_roll: 0.0054, r_hip_pitch: 0.7455, r_knee: 0.5762, r_ankle_pitch: -0.0675,
    r_ankle_roll: 0.03}
- beat: 7
  pose: {head_pan: -0.0253, head_tilt: 0.0103, l_shoulder_pitch: -0.2424, l_shoulder_roll: 0.6185, l_elbow: 1.1638, r_shoulder_pitch: 1.2796, r_shoulder_roll: -1.0789, r_elbow: 1.8187, l_hip_yaw: 0.0709,
    l_hip_roll: 0.1048, l_hip_pitch: 0.1171, l_knee: 0.7005, l_ankle_pitch: 0.6869, l_ankle_roll: -0.0656, r_hip_yaw: 0.0615, r_hip_roll: 0.0138, r_hip_pitch: 0.7424, r_knee: 0.5765, r_ankle_pitch: -0.0629,
    r_ankle_roll: 0.0259}
- beat: 7.125
  pose: {head_pan: -0.0018, head_tilt: 0.0793, l_shoulder_pitch: -0.2453, l_shoulder_roll: 0.6112, l_elbow: 1.1821, r_shoulder_pitch: 1.2131, r_shoulder_roll: -1.0066, r_elbow: 1.9646, l_hip_yaw: 0.0433,
    l_hip_roll: 0.1203, l_hip_pitch: 0.1245, l_knee: 0.7056, l_ankle_pitch: 0.6845, l_ankle_roll: -0.0721, r_hip_yaw: 0.0339, r_hip_roll: 0.0296, r_hip_pitch: 0.7352, r_knee: 0.5741, r_ankle_pitch: -0.0584,
    r_ankle_roll: 0.0191}
- beat: 7.25
  pose: {head_pan: 0.0169, head_tilt: 0.122, l_shoulder_pitch: -0.2288, l_shoulder_roll: 0.6035, l_elbow: 1.2027, r_shoulder_pitch: 1.0818, r_shoulder_roll: -0.8957, r_elbow: 2.0821, l_hip_yaw: 0.0087,
    l_hip_roll: 0.1454, l_hip_pitch: 0.1347, l_knee: 0.717, l_ankle_pitch: 0.6839, l_ankle_roll: -0.0823, r_hip_yaw: -0.0006, r_hip_roll: 0.0543, r_hip_pitch: 0.7232, r_knee: 0.5683, r_ankle_pitch: -0.0543,
    r_ankle_roll: 0.0094}
- beat: 7.375
  pose: {head_pan: 0.0195, head_tilt: 0.1183, l_shoulder_pitch: -0.1916, l_shoulder_roll: 0.5974, l_elbow: 1.2321, r_shoulder_pitch: 0.9443, r_shoulder_roll: -0.8172, r_elbow: 2.1155, l_hip_yaw: -0.0299,
    l_hip_roll: 0.1757, l_hip_pitch: 0.1381, l_knee: 0.7296, l_ankle_pitch: 0.6857, l_ankle_roll: -0.0938, r_hip_yaw: -0.0386, r_hip_roll: 0.0833, r_hip_pitch: 0.7045, r_knee: 0.5653, r_ankle_pitch: -0.0461,
    r_ankle_roll: -0.001}
- beat: 7.5
  pose: {head_pan: -0.0006, head_tilt: 0.0674, l_shoulder_pitch: -0.1418, l_shoulder_roll: 0.5889, l_elbow: 1.2736, r_shoulder_pitch: 0.8337, r_shoulder_roll: -0.8303, r_elbow: 2.0419, l_hip_yaw: -0.0674,
    l_hip_roll: 0.2045, l_hip_pitch: 0.1291, l_knee: 0.7394, l_ankle_pitch: 0.6897, l_ankle_roll: -0.1038, r_hip_yaw: -0.0749, r_hip_roll: 0.1103, r_hip_pitch: 0.6793, r_knee: 0.5686, r_ankle_pitch: -0.0324,
    r_ankle_roll: -0.0092}
- beat: 7.625
  pose: {head_pan: -0.0325, head_tilt: -0.0011, l_shoulder_pitch: -0.0911, l_shoulder_roll: 0.5709, l_elbow: 1.307, r_shoulder_pitch: 0.75, r_shoulder_roll: -0.9282, r_elbow: 1.9053, l_hip_yaw: -0.0988,
    l_hip_roll: 0.227, l_hip_pitch: 0.1174, l_knee: 0.747, l_ankle_pitch: 0.6943, l_ankle_roll: -0.1105, r_hip_yaw: -0.1051, r_hip_roll: 0.1306, r_hip_pitch: 0.6558, r_knee: 0.5731, r_ankle_pitch: -0.0191,
    r_ankle_roll: -0.014}
- beat: 7.75
  pose: {head_pan: -0.0555, head_tilt: -0.0489, l_shoulder_pitch: -0.0633, l_shoulder_roll: 0.545, l_elbow: 1.323, r_shoulder_pitch: 0.645, r_shoulder_roll: -1.0256, r_elbow: 1.7558, l_hip_yaw: -0.1212,
    l_hip_roll: 0.244, l_hip_pitch: 0.1162, l_knee: 0.7559, l_ankle_pitch: 0.6978, l_ankle_roll: -0.115, r_hip_yaw: -0.127, r_hip_roll: 0.1458, r_hip_pitch: 0.6419, r_knee: 0.5718, r_ankle_pitch: -0.0131,
    r_ankle_roll: -0.0167}
- beat: 7.875
  pose: {head_pan: -0.0669, head_tilt: -0.0691, l_shoulder_pitch: -0.0705, l_shoulder_roll: 0.5218, l_elbow: 1.3411, r_shoulder_pitch: 0.5109, r_shoulder_roll: -1.0666, r_elbow: 1.608, l_hip_yaw: -0.1345,
    l_hip_roll: 0.2587, l_hip_pitch: 0.1211, l_knee: 0.7652, l_ankle_pitch: 0.7012, l_ankle_roll: -0.1188, r_hip_yaw: -0.1402, r_hip_roll: 0.159, r_hip_pitch: 0.6349, r_knee: 0.567, r_ankle_pitch: -0.012,
    r_ankle_roll: -0.019}
- beat: 8
  pose: {head_pan: -0.0712, head_tilt: -0.0701, l_shoulder_pitch: -0.0928, l_shoulder_roll: 0.5059, l_elbow: 1.3664, r_shoulder_pitch: 0.3764, r_shoulder_roll: -1.0609, r_elbow: 1.4763, l_hip_yaw: -0.1419,
    l_hip_roll: 0.2719, l_hip_pitch: 0.1275, l_knee: 0.7735, l_ankle_pitch: 0.7045, l_ankle_roll: -0.1225, r_hip_yaw: -0.1478, r_hip_roll: 0.171, r_hip_pitch: 0.6314, r_knee: 0.5614, r_ankle_pitch: -0.0128,
    r_ankle_roll: -0.0214}
- beat: 8.125
  pose: {head_pan: -0.0712, head_tilt: -0.0621, l_shoulder_pitch: -0.1044, l_shoulder_roll: 0.4941, l_elbow: 1.3871, r_shoulder_pitch: 0.2748, r_shoulder_roll: -1.0439, r_elbow: 1.3908, l_hip_yaw: -0.1465,
    l_hip_roll: 0.2823, l_hip_pitch: 0.1361, l_knee: 0.7808, l_ankle_pitch: 0.7066, l_ankle_roll: -0.1256, r_hip_yaw: -0.1529, r_hip_roll: 0.1804, r_hip_pitch: 0.6312, r_knee: 0.5554, r_ankle_pitch: -0.0153,
    r_ankle_roll: -0.0235}
- beat: 8.25
  pose: {head_pan: -0.0697, head_tilt: -0.0527, l_shoulder_pitch: -0.1043, l_shoulder_roll: 0.4866, l_elbow: 1.3964, r_shoulder_pitch: 0.2155, r_shoulder_roll: -1.0293, r_elbow: 1.3583, l_hip_yaw: -0.1485,
    l_hip_roll: 0.2895, l_hip_pitch: 0.1462, l_knee: 0.7869, l_ankle_pitch: 0.7075, l_ankle_roll: -0.1279, r_hip_yaw: -0.1554, r_hip_roll: 0.187, r_hip_pitch: 0.6337, r_knee: 0.5494, r_ankle_pitch: -0.0191,
    r_ankle_roll: -0.0252}
- beat: 8.375
  pose: {head_pan: -0.0686, head_tilt: -0.0445, l_shoulder_pitch: -0.1017, l_shoulder_roll: 0.4859, l_elbow: 1.3967, r_shoulder_pitch: 0.1892, r_shoulder_roll: -1.0236, r_elbow: 1.3513, l_hip_yaw: -0.1476,
    l_hip_roll: 0.2918, l_hip_pitch: 0.1555, l_knee: 0.7907, l_ankle_pitch: 0.7072, l_ankle_roll: -0.1287, r_hip_yaw: -0.1551, r_hip_roll: 0.1892, r_hip_pitch: 0.6382, r_knee: 0.5446, r_ankle_pitch: -0.0234,
    r_ankle_roll: -0.0258}
- beat: 8.5
  pose: {head_pan: -0.0679, head_tilt: -0.0386, l_shoulder_pitch: -0.1012, l_shoulder_roll: 0.4889, l_elbow: 1.3939, r_shoulder_pitch: 0.1958, r_shoulder_roll: -1.0353, r_elbow: 1.3494, l_hip_yaw: -0.1437,
    l_hip_roll: 0.2862, l_hip_pitch: 0.1625, l_knee: 0.7907, l_ankle_pitch: 0.7052, l_ankle_roll: -0.1265, r_hip_yaw: -0.1517, r_hip_roll: 0.1843, r_hip_pitch: 0.6448, r_knee: 0.5421, r_ankle_pitch: -0.0276,
    r_ankle_roll: -0.0243}
- beat: 8.625
  pose: {head_pan: -0.0662, head_tilt: -0.0367, l_shoulder_pitch: -0.0934, l_shoulder_roll: 0.4808, l_elbow: 1.3819, r_shoulder_pitch: 0.2438, r_shoulder_roll: -1.0577, r_elbow: 1.363, l_hip_yaw: -0.1355,
    l_hip_roll: 0.271, l_hip_pitch: 0.1671, l_knee: 0.7866, l_ankle_pitch: 0.7012, l_ankle_roll: -0.1207, r_hip_yaw: -0.1438, r_hip_roll: 0.1705, r_hip_pitch: 0.6539, r_knee: 0.5418, r_ankle_pitch: -0.0322,
    r_ankle_roll: -0.0198}
- beat: 8.75
  pose: {head_pan: -0.0617, head_tilt: -0.0389, l_shoulder_pitch: -0.0573, l_shoulder_roll: 0.4417, l_elbow: 1.3466, r_shoulder_pitch: 0.3212, r_shoulder_roll: -1.0534, r_elbow: 1.4205, l_hip_yaw: -0.1209,
    l_hip_roll: 0.2461, l_hip_pitch: 0.1706, l_knee: 0.7795, l_ankle_pitch: 0.6957, l_ankle_roll: -0.1113, r_hip_yaw: -0.1295, r_hip_roll: 0.1477, r_hip_pitch: 0.6667, r_knee: 0.5426, r_ankle_pitch: -0.0388,
    r_ankle_roll: -0.0126}
- beat: 8.875
  pose: {head_pan: -0.0541, head_tilt: -0.04, l_shoulder_pitch: 0.0139, l_shoulder_roll: 0.3746, l_elbow: 1.3113, r_shoulder_pitch: 0.3908, r_shoulder_roll: -1.0028, r_elbow: 1.5185, l_hip_yaw: -0.0987,
    l_hip_roll: 0.2104, l_hip_pitch: 0.1755, l_knee: 0.7695, l_ankle_pitch: 0.6882, l_ankle_roll: -0.0982, r_hip_yaw: -0.1077, r_hip_roll: 0.1147, r_hip_pitch: 0.6853, r_knee: 0.5435, r_ankle_pitch: -0.049,
    r_ankle_roll: -0.0021}
- beat: 9
  pose: {head_pan: -0.0448, head_tilt: -0.0351, l_shoulder_pitch: 0.1032, l_shoulder_roll: 0.3136, l_elbow: 1.3291, r_shoulder_pitch: 0.4185, r_shoulder_roll: -0.9314, r_elbow: 1.6135, l_hip_yaw: -0.0701,
    l_hip_roll: 0.1641, l_hip_pitch: 0.1818, l_knee: 0.756, l_ankle_pitch: 0.6785, l_ankle_roll: -0.0813, r_hip_yaw: -0.0798, r_hip_roll: 0.0713, r_hip_pitch: 0.7099, r_knee: 0.5447, r_ankle_pitch: -0.062,
    r_ankle_roll: 0.012}
- beat: 9.125
  pose: {head_pan: -0.0356, head_tilt: -0.0207, l_shoulder_pitch: 0.1751, l_shoulder_roll: 0.2965, l_elbow: 1.4243, r_shoulder_pitch: 0.4055, r_shoulder_roll: -0.8718, r_elbow: 1.6557, l_hip_yaw: -0.0378,
    l_hip_roll: 0.1118, l_hip_pitch: 0.1851, l_knee: 0.7378, l_ankle_pitch: 0.6677, l_ankle_roll: -0.0625, r_hip_yaw: -0.0483, r_hip_roll: 0.0212, r_hip_pitch: 0.7371, r_knee: 0.5482, r_ankle_pitch: -0.0744,
    r_ankle_roll: 0.0287}
- beat: 9.25
  pose: {head_pan: -0.0281, head_tilt: 0.0079, l_shoulder_pitch: 0.2057, l_shoulder_roll: 0.3154, l_elbow: 1.5489, r_shoulder_pitch: 0.3594, r_shoulder_roll: -0.7977, r_elbow: 1.6419, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0606, l_hip_pitch: 0.1875, l_knee: 0.718, l_ankle_pitch: 0.6576, l_ankle_roll: -0.0449, r_hip_yaw: -0.0161, r_hip_roll: -0.0289, r_hip_pitch: 0.765, r_knee: 0.5519, r_ankle_pitch: -0.086,
    r_ankle_roll: 0.0453}
- beat: 9.375
  pose: {head_pan: -0.0212, head_tilt: 0.0519, l_shoulder_pitch: 0.1927, l_shoulder_roll: 0.3461, l_elbow: 1.6445, r_shoulder_pitch: 0.2786, r_shoulder_roll: -0.6844, r_elbow: 1.5733, l_hip_yaw: 0.0297,
    l_hip_roll: 0.0126, l_hip_pitch: 0.1941, l_knee: 0.6997, l_ankle_pitch: 0.6487, l_ankle_roll: -0.0294, r_hip_yaw: 0.0167, r_hip_roll: -0.077, r_hip_pitch: 0.7954, r_knee: 0.5522, r_ankle_pitch: -0.0996,
    r_ankle_roll: 0.0611}
- beat: 9.5
  pose: {head_pan: -0.0144, head_tilt: 0.1033, l_shoulder_pitch: 0.1483, l_shoulder_roll: 0.3679, l_elbow: 1.6664, r_shoulder_pitch: 0.1829, r_shoulder_roll: -0.5438, r_elbow: 1.4547, l_hip_yaw: 0.0668,
    l_hip_roll: -0.0328, l_hip_pitch: 0.2028, l_knee: 0.6831, l_ankle_pitch: 0.6417, l_ankle_roll: -0.0157, r_hip_yaw: 0.0518, r_hip_roll: -0.1236, r_hip_pitch: 0.8272, r_knee: 0.5498, r_ankle_pitch: -0.1147,
    r_ankle_roll: 0.0762}
- beat: 9.625
  pose: {head_pan: -0.0128, head_tilt: 0.1426, l_shoulder_pitch: 0.1032, l_shoulder_roll: 0.3648, l_elbow: 1.6009, r_shoulder_pitch: 0.1026, r_shoulder_roll: -0.4061, r_elbow: 1.3161, l_hip_yaw: 0.105,
    l_hip_roll: -0.0722, l_hip_pitch: 0.2086, l_knee: 0.6694, l_ankle_pitch: 0.6381, l_ankle_roll: -0.0048, r_hip_yaw: 0.088, r_hip_roll: -0.165, r_hip_pitch: 0.8551, r_knee: 0.5469, r_ankle_pitch: -0.1288,
    r_ankle_roll: 0.0896}
- beat: 9.75
  pose: {head_pan: -0.0209, head_tilt: 0.1573, l_shoulder_pitch: 0.0934, l_shoulder_roll: 0.3386, l_elbow: 1.4835, r_shoulder_pitch: 0.0567, r_shoulder_roll: -0.3134, r_elbow: 1.2069, l_hip_yaw: 0.1378,
    l_hip_roll: -0.0995, l_hip_pitch: 0.2132, l_knee: 0.6633, l_ankle_pitch: 0.6384, l_ankle_roll: 0.0026, r_hip_yaw: 0.1193, r_hip_roll: -0.1946, r_hip_pitch: 0.8742, r_knee: 0.5416, r_ankle_pitch: -0.1415,
    r_ankle_roll: 0.0995}
- beat: 9.875
  pose: {head_pan: -0.0331, head_tilt: 0.1513, l_shoulder_pitch: 0.1286, l_shoulder_roll: 0.3005, l_elbow: 1.3552, r_shoulder_pitch: 0.0605, r_shoulder_roll: -0.301, r_elbow: 1.1692, l_hip_yaw: 0.1591,
    l_hip_roll: -0.1128, l_hip_pitch: 0.219, l_knee: 0.6668, l_ankle_pitch: 0.6418, l_ankle_roll: 0.007, r_hip_yaw: 0.1397, r_hip_roll: -0.2095, r_hip_pitch: 0.883, r_knee: 0.5332, r_ankle_pitch: -0.1527,
    r_ankle_roll: 0.1056}
- beat: 10
  pose: {head_pan: -0.0378, head_tilt: 0.1383, l_shoulder_pitch: 0.1897, l_shoulder_roll: 0.2729, l_elbow: 1.2704, r_shoulder_pitch: 0.123, r_shoulder_roll: -0.3613, r_elbow: 1.2028, l_hip_yaw: 0.1652,
    l_hip_roll: -0.1142, l_hip_pitch: 0.2207, l_knee: 0.6745, l_ankle_pitch: 0.6454, l_ankle_roll: 0.0091, r_hip_yaw: 0.1459, r_hip_roll: -0.2114, r_hip_pitch: 0.8808, r_knee: 0.5282, r_ankle_pitch: -0.1578,
    r_ankle_roll: 0.1081}
- beat: 10.125
  pose: {head_pan: -0.0271, head_tilt: 0.1221, l_shoulder_pitch: 0.2501, l_shoulder_roll: 0.3001, l_elbow: 1.2945, r_shoulder_pitch: 0.22, r_shoulder_roll: -0.4624, r_elbow: 1.2825, l_hip_yaw: 0.1547, l_hip_roll: -0.104,
    l_hip_pitch: 0.199, l_knee: 0.6729, l_ankle_pitch: 0.6472, l_ankle_roll: 0.0075, r_hip_yaw: 0.1375, r_hip_roll: -0.2005, r_hip_pitch: 0.863, r_knee: 0.5435, r_ankle_pitch: -0.1434, r_ankle_roll: 0.1055}
- beat: 10.25
  pose: {head_pan: -0.0102, head_tilt: 0.0902, l_shoulder_pitch: 0.3249, l_shoulder_roll: 0.3934, l_elbow: 1.4045, r_shoulder_pitch: 0.2936, r_shoulder_roll: -0.5863, r_elbow: 1.401, l_hip_yaw: 0.1308,
    l_hip_roll: -0.0796, l_hip_pitch: 0.1465, l_knee: 0.6597, l_ankle_pitch: 0.6494, l_ankle_roll: 0.0003, r_hip_yaw: 0.1174, r_hip_roll: -0.1746, r_hip_pitch: 0.8272, r_knee: 0.5841, r_ankle_pitch: -0.105,
    r_ankle_roll: 0.0963}
- beat: 10.375
  pose: {head_pan: -0.0013, head_tilt: 0.0395, l_shoulder_pitch: 0.437, l_shoulder_roll: 0.5206, l_elbow: 1.5474, r_shoulder_pitch: 0.337, r_shoulder_roll: -0.7228, r_elbow: 1.5437, l_hip_yaw: 0.097, l_hip_roll: -0.0408,
    l_hip_pitch: 0.0787, l_knee: 0.6456, l_ankle_pitch: 0.6559, l_ankle_roll: -0.0127, r_hip_yaw: 0.0885, r_hip_roll: -0.1339, r_hip_pitch: 0.7782, r_knee: 0.6347, r_ankle_pitch: -0.0535, r_ankle_roll: 0.0809}
- beat: 10.5
  pose: {head_pan: -0.0069, head_tilt: -0.0161, l_shoulder_pitch: 0.5782, l_shoulder_roll: 0.6256, l_elbow: 1.6859, r_shoulder_pitch: 0.3919, r_shoulder_roll: -0.8565, r_elbow: 1.6894, l_hip_yaw: 0.0593,
    l_hip_roll: 0.0046, l_hip_pitch: 0.0188, l_knee: 0.6395, l_ankle_pitch: 0.6661, l_ankle_roll: -0.0284, r_hip_yaw: 0.0551, r_hip_roll: -0.0869, r_hip_pitch: 0.7274, r_knee: 0.6754, r_ankle_pitch: -0.0063,
    r_ankle_roll: 0.0633}
- beat: 10.625
  pose: {head_pan: -0.0172, head_tilt: -0.0487, l_shoulder_pitch: 0.7283, l_shoulder_roll: 0.6385, l_elbow: 1.7673, r_shoulder_pitch: 0.4958, r_shoulder_roll: -0.9497, r_elbow: 1.8014, l_hip_yaw: 0.0271,
    l_hip_roll: 0.0405, l_hip_pitch: -0.0194, l_knee: 0.641, l_ankle_pitch: 0.6756, l_ankle_roll: -0.0406, r_hip_yaw: 0.0257, r_hip_roll: -0.0502, r_hip_pitch: 0.6882, r_knee: 0.6977, r_ankle_pitch: 0.0248,
    r_ankle_roll: 0.0501}
- beat: 10.75
  pose: {head_pan: -0.0201, head_tilt: -0.0527, l_shoulder_pitch: 0.8793, l_shoulder_roll: 0.5802, l_elbow: 1.7453, r_shoulder_pitch: 0.6327, r_shoulder_roll: -0.9824, r_elbow: 1.823, l_hip_yaw: 0.0063,
    l_hip_roll: 0.0572, l_hip_pitch: -0.0405, l_knee: 0.6436, l_ankle_pitch: 0.6809, l_ankle_roll: -0.0459, r_hip_yaw: 0.0066, r_hip_roll: -0.0332, r_hip_pitch: 0.6648, r_knee: 0.7095, r_ankle_pitch: 0.0416,
    r_ankle_roll: 0.0445}
- beat: 10.875
  pose: {head_pan: -0.0169, head_tilt: -0.0402, l_shoulder_pitch: 1.0304, l_shoulder_roll: 0.5264, l_elbow: 1.6382, r_shoulder_pitch: 0.7816, r_shoulder_roll: -0.9831, r_elbow: 1.7414, l_hip_yaw: -0.0051,
    l_hip_roll: 0.0573, l_hip_pitch: -0.0463, l_knee: 0.645, l_ankle_pitch: 0.6809, l_ankle_roll: -0.0453, r_hip_yaw: -0.0042, r_hip_roll: -0.033, r_hip_pitch: 0.6565, r_knee: 0.7139, r_ankle_pitch: 0.0469,
    r_ankle_roll: 0.045}
- beat: 11
  pose: {head_pan: -0.0142, head_tilt: -0.0278, l_shoulder_pitch: 1.1813, l_shoulder_roll: 0.5191, l_elbow: 1.507, r_shoulder_pitch: 0.9325, r_shoulder_roll: -0.9862, r_elbow: 1.6083, l_hip_yaw: -0.0102,
    l_hip_roll: 0.0514, l_hip_pitch: -0.0443, l_knee: 0.6453, l_ankle_pitch: 0.6787, l_ankle_roll: -0.0428, r_hip_yaw: -0.0092, r_hip_roll: -0.0389, r_hip_pitch: 0.6567, r_knee: 0.7143, r_ankle_pitch: 0.0466,
    r_ankle_roll: 0.0475}
- beat: 11.125
  pose: {head_pan: -0.0156, head_tilt: -0.0254, l_shoulder_pitch: 1.3299, l_shoulder_roll: 0.5299, l_elbow: 1.4126, r_shoulder_pitch: 1.0831, r_shoulder_roll: -0.9872, r_elbow: 1.489, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0482, l_hip_pitch: -0.0483, l_knee: 0.6436, l_ankle_pitch: 0.6789, l_ankle_roll: -0.0414, r_hip_yaw: -0.006, r_hip_roll: -0.0421, r_hip_pitch: 0.6566, r_knee: 0.7178, r_ankle_pitch: 0.0483,
    r_ankle_roll: 0.0489}
- beat: 11.25
  pose: {head_pan: -0.0186, head_tilt: -0.0229, l_shoulder_pitch: 1.4598, l_shoulder_roll: 0.5348, l_elbow: 1.3806, r_shoulder_pitch: 1.2276, r_shoulder_roll: -0.981, r_elbow: 1.4233, l_hip_yaw: 0.0014,
    l_hip_roll: 0.045, l_hip_pitch: -0.0531, l_knee: 0.6404, l_ankle_pitch: 0.6799, l_ankle_roll: -0.04, r_hip_yaw: 0.0026, r_hip_roll: -0.0454, r_hip_pitch: 0.6587, r_knee: 0.7219, r_ankle_pitch: 0.0496,
    r_ankle_roll: 0.0503}
- beat: 11.375
  pose: {head_pan: -0.0212, head_tilt: -0.0131, l_shoulder_pitch: 1.5296, l_shoulder_roll: 0.5574, l_elbow: 1.4138, r_shoulder_pitch: 1.3385, r_shoulder_roll: -0.9817, r_elbow: 1.4228, l_hip_yaw: 0.0136,
    l_hip_roll: 0.0381, l_hip_pitch: -0.0516, l_knee: 0.6363, l_ankle_pitch: 0.6791, l_ankle_roll: -0.0375, r_hip_yaw: 0.0144, r_hip_roll: -0.0523, r_hip_pitch: 0.6671, r_knee: 0.7229, r_ankle_pitch: 0.047,
    r_ankle_roll: 0.0529}
- beat: 11.5
  pose: {head_pan: -0.0238, head_tilt: 0.0062, l_shoulder_pitch: 1.4993, l_shoulder_roll: 0.6256, l_elbow: 1.5091, r_shoulder_pitch: 1.3629, r_shoulder_roll: -1.0061, r_elbow: 1.4863, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0263, l_hip_pitch: -0.0448, l_knee: 0.6308, l_ankle_pitch: 0.6766, l_ankle_roll: -0.0337, r_hip_yaw: 0.0318, r_hip_roll: -0.0645, r_hip_pitch: 0.6824, r_knee: 0.7215, r_ankle_pitch: 0.0402,
    r_ankle_roll: 0.0571}
- beat: 11.625
  pose: {head_pan: -0.0292, head_tilt: 0.0349, l_shoulder_pitch: 1.3847, l_shoulder_roll: 0.7432, l_elbow: 1.6427, r_shoulder_pitch: 1.2782, r_shoulder_roll: -1.0653, r_elbow: 1.6042, l_hip_yaw: 0.0585,
    l_hip_roll: 0.0075, l_hip_pitch: -0.0376, l_knee: 0.6223, l_ankle_pitch: 0.6733, l_ankle_roll: -0.028, r_hip_yaw: 0.0572, r_hip_roll: -0.0841, r_hip_pitch: 0.7035, r_knee: 0.7216, r_ankle_pitch: 0.0317,
    r_ankle_roll: 0.0637}
- beat: 11.75
  pose: {head_pan: -0.0448, head_tilt: 0.0609, l_shoulder_pitch: 1.2406, l_shoulder_roll: 0.8729, l_elbow: 1.7629, r_shoulder_pitch: 1.1419, r_shoulder_roll: -1.1277, r_elbow: 1.7375, l_hip_yaw: 0.0884,
    l_hip_roll: -0.0157, l_hip_pitch: -0.0267, l_knee: 0.6139, l_ankle_pitch: 0.6693, l_ankle_roll: -0.0208, r_hip_yaw: 0.0857, r_hip_roll: -0.1086, r_hip_pitch: 0.7284, r_knee: 0.7191, r_ankle_pitch: 0.0196,
    r_ankle_roll: 0.0721}
- beat: 11.875
  pose: {head_pan: -0.0728, head_tilt: 0.0647, l_shoulder_pitch: 1.0902, l_shoulder_roll: 0.9589, l_elbow: 1.8079, r_shoulder_pitch: 0.9924, r_shoulder_roll: -1.1347, r_elbow: 1.8324, l_hip_yaw: 0.1135,
    l_hip_roll: -0.0348, l_hip_pitch: -0.0002, l_knee: 0.6153, l_ankle_pitch: 0.6649, l_ankle_roll: -0.0152, r_hip_yaw: 0.1088, r_hip_roll: -0.1287, r_hip_pitch: 0.7535, r_knee: 0.6998, r_ankle_pitch: -0.0039,
    r_ankle_roll: 0.0789}
- beat: 12
  pose: {head_pan: -0.0996, head_tilt: 0.0436, l_shoulder_pitch: 0.9391, l_shoulder_roll: 0.9429, l_elbow: 1.7418, r_shoulder_pitch: 0.8414, r_shoulder_roll: -1.0542, r_elbow: 1.827, l_hip_yaw: 0.1238,
    l_hip_roll: -0.0369, l_hip_pitch: 0.0496, l_knee: 0.6359, l_ankle_pitch: 0.662, l_ankle_roll: -0.0152, r_hip_yaw: 0.1166, r_hip_roll: -0.131, r_hip_pitch: 0.7734, r_knee: 0.6552, r_ankle_pitch: -0.0419,
    r_ankle_roll: 0.0792}
- beat: 12.125
  pose: {head_pan: -0.0959, head_tilt: 0.0342, l_shoulder_pitch: 0.788, l_shoulder_roll: 0.8316, l_elbow: 1.608, r_shoulder_pitch: 0.6903, r_shoulder_roll: -0.9189, r_elbow: 1.7205, l_hip_yaw: 0.1094, l_hip_roll: -0.0167,
    l_hip_pitch: 0.1198, l_knee: 0.6743, l_ankle_pitch: 0.661, l_ankle_roll: -0.0225, r_hip_yaw: 0.0995, r_hip_roll: -0.1095, r_hip_pitch: 0.7867, r_knee: 0.595, r_ankle_pitch: -0.0847, r_ankle_roll: 0.0709}
- beat: 12.25
  pose: {head_pan: -0.0528, head_tilt: 0.053, l_shoulder_pitch: 0.637, l_shoulder_roll: 0.6873, l_elbow: 1.462, r_shoulder_pitch: 0.5393, r_shoulder_roll: -0.7703, r_elbow: 1.5774, l_hip_yaw: 0.0685, l_hip_roll: 0.0145,
    l_hip_pitch: 0.1996, l_knee: 0.7161, l_ankle_pitch: 0.657, l_ankle_roll: -0.0336, r_hip_yaw: 0.0557, r_hip_roll: -0.0762, r_hip_pitch: 0.8001, r_knee: 0.5397, r_ankle_pitch: -0.1196, r_ankle_roll: 0.0581}
- beat: 12.375
  pose: {head_pan: 0.0062, head_tilt: 0.0767, l_shoulder_pitch: 0.4859, l_shoulder_roll: 0.538, l_elbow: 1.3322, r_shoulder_pitch: 0.3882, r_shoulder_roll: -0.6242, r_elbow: 1.4305, l_hip_yaw: 0.0116, l_hip_roll: 0.0494,
    l_hip_pitch: 0.2774, l_knee: 0.7512, l_ankle_pitch: 0.6492, l_ankle_roll: -0.0461, r_hip_yaw: -0.0042, r_hip_roll: -0.0398, r_hip_pitch: 0.8159, r_knee: 0.4993, r_ankle_pitch: -0.1414, r_ankle_roll: 0.0446}
- beat: 12.5
  pose: {head_pan: 0.0416, head_tilt: 0.0882, l_shoulder_pitch: 0.3353, l_shoulder_roll: 0.3961, l_elbow: 1.2542, r_shoulder_pitch: 0.2381, r_shoulder_roll: -0.5038, r_elbow: 1.3025, l_hip_yaw: -0.0405,
    l_hip_roll: 0.0825, l_hip_pitch: 0.3376, l_knee: 0.774, l_ankle_pitch: 0.6412, l_ankle_roll: -0.0575, r_hip_yaw: -0.059, r_hip_roll: -0.0063, r_hip_pitch: 0.8304, r_knee: 0.4759, r_ankle_pitch: -0.1505,
    r_ankle_roll: 0.0333}
- beat: 12.625
  pose: {head_pan: 0.0342, head_tilt: 0.0986, l_shoulder_pitch: 0.1907, l_shoulder_roll: 0.2857, l_elbow: 1.2289, r_shoulder_pitch: 0.0974, r_shoulder_roll: -0.4491, r_elbow: 1.2262, l_hip_yaw: -0.0772,
    l_hip_roll: 0.1053, l_hip_pitch: 0.3696, l_knee: 0.7801, l_ankle_pitch: 0.6342, l_ankle_roll: -0.0643, r_hip_yaw: -0.0975, r_hip_roll: 0.016, r_hip_pitch: 0.8387, r_knee: 0.4671, r_ankle_pitch: -0.1492,
    r_ankle_roll: 0.0273}
- beat: 12.75
  pose: {head_pan: -0.0005, head_tilt: 0.1133, l_shoulder_pitch: 0.0757, l_shoulder_roll: 0.2303, l_elbow: 1.1956, r_shoulder_pitch: -0.0072, r_shoulder_roll: -0.4407, r_elbow: 1.1867, l_hip_yaw: -0.1013,
    l_hip_roll: 0.115, l_hip_pitch: 0.3793, l_knee: 0.7736, l_ankle_pitch: 0.6272, l_ankle_roll: -0.0666, r_hip_yaw: -0.1226, r_hip_roll: 0.0252, r_hip_pitch: 0.8416, r_knee: 0.4676, r_ankle_pitch: -0.1426,
    r_ankle_roll: 0.0257}
- beat: 12.875
  pose: {head_pan: -0.0351, head_tilt: 0.1262, l_shoulder_pitch: 0.0236, l_shoulder_roll: 0.2367, l_elbow: 1.1323, r_shoulder_pitch: -0.0492, r_shoulder_roll: -0.4266, r_elbow: 1.1412, l_hip_yaw: -0.1133,
    l_hip_roll: 0.112, l_hip_pitch: 0.3764, l_knee: 0.7609, l_ankle_pitch: 0.6203, l_ankle_roll: -0.0657, r_hip_yaw: -0.1349, r_hip_roll: 0.022, r_hip_pitch: 0.8431, r_knee: 0.4727, r_ankle_pitch: -0.1361,
    r_ankle_roll: 0.0268}
- beat: 13
  pose: {head_pan: -0.0402, head_tilt: 0.1322, l_shoulder_pitch: 0.0406, l_shoulder_roll: 0.2883, l_elbow: 1.0676, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.3868, r_elbow: 1.0857, l_hip_yaw: -0.1146,
    l_hip_roll: 0.0978, l_hip_pitch: 0.3663, l_knee: 0.7459, l_ankle_pitch: 0.6136, l_ankle_roll: -0.0624, r_hip_yaw: -0.136, r_hip_roll: 0.008, r_hip_pitch: 0.8453, r_knee: 0.4808, r_ankle_pitch: -0.1317,
    r_ankle_roll: 0.0299}
- beat: 13.125
  pose: {head_pan: -0.0232, head_tilt: 0.1261, l_shoulder_pitch: 0.09, l_shoulder_roll: 0.3313, l_elbow: 1.0199, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.3495, r_elbow: 1.0539, l_hip_yaw: -0.1108,
    l_hip_roll: 0.077, l_hip_pitch: 0.349, l_knee: 0.7288, l_ankle_pitch: 0.6077, l_ankle_roll: -0.0567, r_hip_yaw: -0.1315, r_hip_roll: -0.0124, r_hip_pitch: 0.8459, r_knee: 0.4926, r_ankle_pitch: -0.1261,
    r_ankle_roll: 0.0351}
- beat: 13.25
  pose: {head_pan: -0.021, head_tilt: 0.1091, l_shoulder_pitch: 0.1384, l_shoulder_roll: 0.3261, l_elbow: 0.9756, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.3327, r_elbow: 1.0438, l_hip_yaw: -0.0994,
    l_hip_roll: 0.057, l_hip_pitch: 0.3314, l_knee: 0.717, l_ankle_pitch: 0.6061, l_ankle_roll: -0.05, r_hip_yaw: -0.1194, r_hip_roll: -0.032, r_hip_pitch: 0.8451, r_knee: 0.5019, r_ankle_pitch: -0.1229,
    r_ankle_roll: 0.0412}
- beat: 13.375
  pose: {head_pan: -0.0359, head_tilt: 0.0894, l_shoulder_pitch: 0.1824, l_shoulder_roll: 0.2935, l_elbow: 0.9426, r_shoulder_pitch: 0.0121, r_shoulder_roll: -0.3132, r_elbow: 1.0282, l_hip_yaw: -0.0776,
    l_hip_roll: 0.0451, l_hip_pitch: 0.3216, l_knee: 0.7175, l_ankle_pitch: 0.6113, l_ankle_roll: -0.0455, r_hip_yaw: -0.097, r_hip_roll: -0.0433, r_hip_pitch: 0.8446, r_knee: 0.5026, r_ankle_pitch: -0.1265,
    r_ankle_roll: 0.045}
- beat: 13.5
  pose: {head_pan: -0.0376, head_tilt: 0.0736, l_shoulder_pitch: 0.2341, l_shoulder_roll: 0.278, l_elbow: 0.9525, r_shoulder_pitch: 0.0546, r_shoulder_roll: -0.2785, r_elbow: 1.0164, l_hip_yaw: -0.0501,
    l_hip_roll: 0.0391, l_hip_pitch: 0.3184, l_knee: 0.7262, l_ankle_pitch: 0.6201, l_ankle_roll: -0.0437, r_hip_yaw: -0.0691, r_hip_roll: -0.0489, r_hip_pitch: 0.8454, r_knee: 0.4978, r_ankle_pitch: -0.1352,
    r_ankle_roll: 0.0463}
- beat: 13.625
  pose: {head_pan: -0.0247, head_tilt: 0.0678, l_shoulder_pitch: 0.2918, l_shoulder_roll: 0.2921, l_elbow: 1.0066, r_shoulder_pitch: 0.1022, r_shoulder_roll: -0.2694, r_elbow: 1.0571, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0291, l_hip_pitch: 0.3181, l_knee: 0.737, l_ankle_pitch: 0.6297, l_ankle_roll: -0.0406, r_hip_yaw: -0.0356, r_hip_roll: -0.0588, r_hip_pitch: 0.8495, r_knee: 0.4906, r_ankle_pitch: -0.1478,
    r_ankle_roll: 0.0493}
- beat: 13.75
  pose: {head_pan: -0.023, head_tilt: 0.0768, l_shoulder_pitch: 0.3264, l_shoulder_roll: 0.3222, l_elbow: 1.0726, r_shoulder_pitch: 0.1554, r_shoulder_roll: -0.2999, r_elbow: 1.1403, l_hip_yaw: 0.0294,
    l_hip_roll: 0.0094, l_hip_pitch: 0.3157, l_knee: 0.7463, l_ankle_pitch: 0.6412, l_ankle_roll: -0.0338, r_hip_yaw: 0.0104, r_hip_roll: -0.0794, r_hip_pitch: 0.8577, r_knee: 0.4831, r_ankle_pitch: -0.1633,
    r_ankle_roll: 0.057}
- beat: 13.875
  pose: {head_pan: -0.0354, head_tilt: 0.0992, l_shoulder_pitch: 0.3101, l_shoulder_roll: 0.3465, l_elbow: 1.1253, r_shoulder_pitch: 0.2045, r_shoulder_roll: -0.3426, r_elbow: 1.2204, l_hip_yaw: 0.087,
    l_hip_roll: -0.0231, l_hip_pitch: 0.3046, l_knee: 0.7466, l_ankle_pitch: 0.6522, l_ankle_roll: -0.0225, r_hip_yaw: 0.0675, r_hip_roll: -0.114, r_hip_pitch: 0.8691, r_knee: 0.4801, r_ankle_pitch: -0.1775,
    r_ankle_roll: 0.0705}
- beat: 14
  pose: {head_pan: -0.0483, head_tilt: 0.1257, l_shoulder_pitch: 0.2471, l_shoulder_roll: 0.3427, l_elbow: 1.1478, r_shoulder_pitch: 0.2189, r_shoulder_roll: -0.3649, r_elbow: 1.2652, l_hip_yaw: 0.1415,
    l_hip_roll: -0.0623, l_hip_pitch: 0.2793, l_knee: 0.7306, l_ankle_pitch: 0.6581, l_ankle_roll: -0.0092, r_hip_yaw: 0.1216, r_hip_roll: -0.1565, r_hip_pitch: 0.8791, r_knee: 0.4882, r_ankle_pitch: -0.182,
    r_ankle_roll: 0.0871}
- beat: 14.125
  pose: {head_pan: -0.0531, head_tilt: 0.1396, l_shoulder_pitch: 0.1857, l_shoulder_roll: 0.3141, l_elbow: 1.1439, r_shoulder_pitch: 0.1814, r_shoulder_roll: -0.3552, r_elbow: 1.2757, l_hip_yaw: 0.1746,
    l_hip_roll: -0.091, l_hip_pitch: 0.2441, l_knee: 0.7037, l_ankle_pitch: 0.6576, l_ankle_roll: 0.0001, r_hip_yaw: 0.1548, r_hip_roll: -0.188, r_hip_pitch: 0.8811, r_knee: 0.5074, r_ankle_pitch: -0.1729,
    r_ankle_roll: 0.099}
- beat: 14.25
  pose: {head_pan: -0.048, head_tilt: 0.135, l_shoulder_pitch: 0.168, l_shoulder_roll: 0.2763, l_elbow: 1.1301, r_shoulder_pitch: 0.1208, r_shoulder_roll: -0.3198, r_elbow: 1.2616, l_hip_yaw: 0.1761, l_hip_roll: -0.0989,
    l_hip_pitch: 0.2179, l_knee: 0.6822, l_ankle_pitch: 0.6529, l_ankle_roll: 0.0025, r_hip_yaw: 0.1572, r_hip_roll: -0.1964, r_hip_pitch: 0.8758, r_knee: 0.5263, r_ankle_pitch: -0.1582, r_ankle_roll: 0.1018}
- beat: 14.375
  pose: {head_pan: -0.0334, head_tilt: 0.1177, l_shoulder_pitch: 0.1981, l_shoulder_roll: 0.2318, l_elbow: 1.1196, r_shoulder_pitch: 0.0815, r_shoulder_roll: -0.2837, r_elbow: 1.221, l_hip_yaw: 0.1461,
    l_hip_roll: -0.0884, l_hip_pitch: 0.2134, l_knee: 0.6751, l_ankle_pitch: 0.6455, l_ankle_roll: -0.0004, r_hip_yaw: 0.1281, r_hip_roll: -0.1838, r_hip_pitch: 0.8673, r_knee: 0.5351, r_ankle_pitch: -0.1459,
    r_ankle_roll: 0.0967}
- beat: 14.5
  pose: {head_pan: -0.0142, head_tilt: 0.0963, l_shoulder_pitch: 0.2388, l_shoulder_roll: 0.1911, l_elbow: 1.1469, r_shoulder_pitch: 0.0794, r_shoulder_roll: -0.277, r_elbow: 1.1694, l_hip_yaw: 0.0983,
    l_hip_roll: -0.0658, l_hip_pitch: 0.2229, l_knee: 0.6794, l_ankle_pitch: 0.6382, l_ankle_roll: -0.0066, r_hip_yaw: 0.0811, r_hip_roll: -0.1583, r_hip_pitch: 0.8558, r_knee: 0.536, r_ankle_pitch: -0.1361,
    r_ankle_roll: 0.0874}
- beat: 14.625
  pose: {head_pan: 0.0002, head_tilt: 0.0696, l_shoulder_pitch: 0.2456, l_shoulder_roll: 0.17, l_elbow: 1.2412, r_shoulder_pitch: 0.0554, r_shoulder_roll: -0.2798, r_elbow: 1.1799, l_hip_yaw: 0.0522, l_hip_roll: -0.0317,
    l_hip_pitch: 0.2276, l_knee: 0.6873, l_ankle_pitch: 0.6355, l_ankle_roll: -0.0172, r_hip_yaw: 0.0361, r_hip_roll: -0.1218, r_hip_pitch: 0.8379, r_knee: 0.5374, r_ankle_pitch: -0.1233, r_ankle_roll: 0.0744}
- beat: 14.75
  pose: {head_pan: 0.0031, head_tilt: 0.0375, l_shoulder_pitch: 0.2061, l_shoulder_roll: 0.1527, l_elbow: 1.3777, r_shoulder_pitch: -0.0292, r_shoulder_roll: -0.2589, r_elbow: 1.2756, l_hip_yaw: 0.0163,
    l_hip_roll: 0.0122, l_hip_pitch: 0.2205, l_knee: 0.6948, l_ankle_pitch: 0.6393, l_ankle_roll: -0.032, r_hip_yaw: 0.0014, r_hip_roll: -0.0768, r_hip_pitch: 0.8136, r_knee: 0.5425, r_ankle_pitch: -0.1055,
    r_ankle_roll: 0.0581}
- beat: 14.875
  pose: {head_pan: -0.0044, head_tilt: 0.0039, l_shoulder_pitch: 0.1217, l_shoulder_roll: 0.1232, l_elbow: 1.5265, r_shoulder_pitch: -0.1544, r_shoulder_roll: -0.214, r_elbow: 1.4152, l_hip_yaw: -0.0081,
    l_hip_roll: 0.057, l_hip_pitch: 0.1987, l_knee: 0.6978, l_ankle_pitch: 0.6478, l_ankle_roll: -0.0477, r_hip_yaw: -0.0214, r_hip_roll: -0.0318, r_hip_pitch: 0.7847, r_knee: 0.5539, r_ankle_pitch: -0.0822,
    r_ankle_roll: 0.0421}
- beat: 15
  pose: {head_pan: -0.0171, head_tilt: -0.0289, l_shoulder_pitch: 0.009, l_shoulder_roll: 0.0798, l_elbow: 1.6698, r_shoulder_pitch: -0.2796, r_shoulder_roll: -0.1582, r_elbow: 1.5542, l_hip_yaw: -0.0225,
    l_hip_roll: 0.0919, l_hip_pitch: 0.1588, l_knee: 0.6914, l_ankle_pitch: 0.6579, l_ankle_roll: -0.0599, r_hip_yaw: -0.0337, r_hip_roll: 0.0026, r_hip_pitch: 0.7532, r_knee: 0.5762, r_ankle_pitch: -0.0521,
    r_ankle_roll: 0.0301}
- beat: 15.125
  pose: {head_pan: -0.0299, head_tilt: -0.0605, l_shoulder_pitch: -0.0836, l_shoulder_roll: 0.0341, l_elbow: 1.7787, r_shoulder_pitch: -0.3755, r_shoulder_roll: -0.0992, r_elbow: 1.6526, l_hip_yaw: -0.0291,
    l_hip_roll: 0.1134, l_hip_pitch: 0.1054, l_knee: 0.6774, l_ankle_pitch: 0.668, l_ankle_roll: -0.0676, r_hip_yaw: -0.0377, r_hip_roll: 0.0234, r_hip_pitch: 0.7216, r_knee: 0.6083, r_ankle_pitch: -0.0178,
    r_ankle_roll: 0.0229}
- beat: 15.25
  pose: {head_pan: -0.0395, head_tilt: -0.0876, l_shoulder_pitch: -0.1187, l_shoulder_roll: 0.0118, l_elbow: 1.8251, r_shoulder_pitch: -0.4207, r_shoulder_roll: -0.0433, r_elbow: 1.6869, l_hip_yaw: -0.0285,
    l_hip_roll: 0.1284, l_hip_pitch: 0.0526, l_knee: 0.6648, l_ankle_pitch: 0.6783, l_ankle_roll: -0.0734, r_hip_yaw: -0.0345, r_hip_roll: 0.0377, r_hip_pitch: 0.693, r_knee: 0.6396, r_ankle_pitch: 0.0123,
    r_ankle_roll: 0.0175}
- beat: 15.375
  pose: {head_pan: -0.0441, head_tilt: -0.1053, l_shoulder_pitch: -0.099, l_shoulder_roll: 0.0215, l_elbow: 1.8213, r_shoulder_pitch: -0.4117, r_shoulder_roll: -0.0065, r_elbow: 1.6753, l_hip_yaw: -0.0232,
    l_hip_roll: 0.1438, l_hip_pitch: 0.0153, l_knee: 0.6607, l_ankle_pitch: 0.6883, l_ankle_roll: -0.0796, r_hip_yaw: -0.0271, r_hip_roll: 0.0524, r_hip_pitch: 0.6708, r_knee: 0.6581, r_ankle_pitch: 0.03,
    r_ankle_roll: 0.0119}
- beat: 15.5
  pose: {head_pan: -0.0447, head_tilt: -0.1097, l_shoulder_pitch: -0.0565, l_shoulder_roll: 0.0391, l_elbow: 1.803, r_shoulder_pitch: -0.3793, r_shoulder_roll: -0.0035, r_elbow: 1.6494, l_hip_yaw: -0.0199,
    l_hip_roll: 0.1576, l_hip_pitch: 0.0003, l_knee: 0.6642, l_ankle_pitch: 0.6953, l_ankle_roll: -0.0849, r_hip_yaw: -0.0228, r_hip_roll: 0.0657, r_hip_pitch: 0.6579, r_knee: 0.6615, r_ankle_pitch: 0.0347,
    r_ankle_roll: 0.0071}
- beat: 15.625
  pose: {head_pan: -0.0432, head_tilt: -0.1066, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.0434, l_elbow: 1.7899, r_shoulder_pitch: -0.3542, r_shoulder_roll: -0.0205, r_elbow: 1.6222, l_hip_yaw: -0.0168,
    l_hip_roll: 0.1669, l_hip_pitch: -0.005, l_knee: 0.6683, l_ankle_pitch: 0.6998, l_ankle_roll: -0.0881, r_hip_yaw: -0.0193, r_hip_roll: 0.0746, r_hip_pitch: 0.6513, r_knee: 0.66, r_ankle_pitch: 0.0348,
    r_ankle_roll: 0.0043}
- beat: 15.75
  pose: {head_pan: -0.0413, head_tilt: -0.1031, l_shoulder_pitch: -0.0258, l_shoulder_roll: 0.0422, l_elbow: 1.7902, r_shoulder_pitch: -0.3441, r_shoulder_roll: -0.037, r_elbow: 1.6067, l_hip_yaw: -0.009,
    l_hip_roll: 0.1751, l_hip_pitch: -0.0103, l_knee: 0.6711, l_ankle_pitch: 0.7044, l_ankle_roll: -0.0908, r_hip_yaw: -0.0111, r_hip_roll: 0.0824, r_hip_pitch: 0.6473, r_knee: 0.6588, r_ankle_pitch: 0.0342,
    r_ankle_roll: 0.0019}
- beat: 15.875
  pose: {head_pan: -0.0397, head_tilt: -0.0982, l_shoulder_pitch: -0.0225, l_shoulder_roll: 0.05, l_elbow: 1.8052, r_shoulder_pitch: -0.3444, r_shoulder_roll: -0.0448, r_elbow: 1.6141, l_hip_yaw: 0.0019,
    l_hip_roll: 0.1823, l_hip_pitch: -0.0082, l_knee: 0.6752, l_ankle_pitch: 0.7079, l_ankle_roll: -0.0935, r_hip_yaw: -0.0004, r_hip_roll: 0.0894, r_hip_pitch: 0.6482, r_knee: 0.6528, r_ankle_pitch: 0.0289,
    r_ankle_roll: -0.0005}
- beat: 16
  pose: {head_pan: -0.038, head_tilt: -0.0908, l_shoulder_pitch: -0.0119, l_shoulder_roll: 0.0673, l_elbow: 1.8285, r_shoulder_pitch: -0.3445, r_shoulder_roll: -0.0501, r_elbow: 1.6388, l_hip_yaw: 0.0106,
    l_hip_roll: 0.185, l_hip_pitch: 0.0068, l_knee: 0.6815, l_ankle_pitch: 0.7082, l_ankle_roll: -0.0947, r_hip_yaw: 0.0075, r_hip_roll: 0.092, r_hip_pitch: 0.6558, r_knee: 0.6401, r_ankle_pitch: 0.0173,
    r_ankle_roll: -0.0016}
