# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_037_040
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 37-40, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0738, head_tilt: -0.1234, l_shoulder_pitch: -0.9813, l_shoulder_roll: 1.4114, l_elbow: 1.4296, r_shoulder_pitch: -0.4083, r_shoulder_roll: -0.7513, r_elbow: 1.7413, l_hip_yaw: -0.177,
    l_hip_roll: -0.0811, l_hip_pitch: 0.4709, l_knee: 0.7173, l_ankle_pitch: 0.6009, l_ankle_roll: 0.0147, r_hip_yaw: -0.1863, r_hip_roll: -0.1062, r_hip_pitch: 1.0414, r_knee: 0.414, r_ankle_pitch: -0.272,
    r_ankle_roll: 0.0414}
- beat: 0.125
  pose: {head_pan: 0.101, head_tilt: -0.1168, l_shoulder_pitch: -0.8443, l_shoulder_roll: 1.3207, l_elbow: 1.3657, r_shoulder_pitch: -0.5075, r_shoulder_roll: -0.622, r_elbow: 1.761, l_hip_yaw: -0.1546,
    l_hip_roll: -0.0977, l_hip_pitch: 0.4528, l_knee: 0.7022, l_ankle_pitch: 0.6025, l_ankle_roll: 0.0191, r_hip_yaw: -0.1636, r_hip_roll: -0.122, r_hip_pitch: 1.0446, r_knee: 0.4225, r_ankle_pitch: -0.2681,
    r_ankle_roll: 0.045}
- beat: 0.25
  pose: {head_pan: 0.1083, head_tilt: -0.0984, l_shoulder_pitch: -0.7035, l_shoulder_roll: 1.2564, l_elbow: 1.2575, r_shoulder_pitch: -0.6288, r_shoulder_roll: -0.4959, r_elbow: 1.802, l_hip_yaw: -0.1247,
    l_hip_roll: -0.1047, l_hip_pitch: 0.401, l_knee: 0.6783, l_ankle_pitch: 0.6088, l_ankle_roll: 0.0196, r_hip_yaw: -0.1329, r_hip_roll: -0.128, r_hip_pitch: 1.0269, r_knee: 0.4466, r_ankle_pitch: -0.2478,
    r_ankle_roll: 0.0442}
- beat: 0.375
  pose: {head_pan: 0.0832, head_tilt: -0.0666, l_shoulder_pitch: -0.5912, l_shoulder_roll: 1.2675, l_elbow: 1.2054, r_shoulder_pitch: -0.6954, r_shoulder_roll: -0.3728, r_elbow: 1.8463, l_hip_yaw: -0.0959,
    l_hip_roll: -0.0967, l_hip_pitch: 0.3445, l_knee: 0.6641, l_ankle_pitch: 0.6205, l_ankle_roll: 0.0149, r_hip_yaw: -0.1028, r_hip_roll: -0.1186, r_hip_pitch: 0.9982, r_knee: 0.4721, r_ankle_pitch: -0.2244,
    r_ankle_roll: 0.0379}
- beat: 0.5
  pose: {head_pan: 0.0444, head_tilt: -0.0313, l_shoulder_pitch: -0.5048, l_shoulder_roll: 1.2809, l_elbow: 1.2473, r_shoulder_pitch: -0.66, r_shoulder_roll: -0.2744, r_elbow: 1.8366, l_hip_yaw: -0.0812,
    l_hip_roll: -0.0881, l_hip_pitch: 0.3033, l_knee: 0.6557, l_ankle_pitch: 0.6281, l_ankle_roll: 0.0108, r_hip_yaw: -0.0873, r_hip_roll: -0.1094, r_hip_pitch: 0.9745, r_knee: 0.4921, r_ankle_pitch: -0.2061,
    r_ankle_roll: 0.0329}
- beat: 0.625
  pose: {head_pan: 0.0136, head_tilt: 0.0024, l_shoulder_pitch: -0.4005, l_shoulder_roll: 1.2136, l_elbow: 1.3239, r_shoulder_pitch: -0.5412, r_shoulder_roll: -0.261, r_elbow: 1.7485, l_hip_yaw: -0.0851,
    l_hip_roll: -0.092, l_hip_pitch: 0.2894, l_knee: 0.6494, l_ankle_pitch: 0.626, l_ankle_roll: 0.0129, r_hip_yaw: -0.0911, r_hip_roll: -0.1135, r_hip_pitch: 0.9672, r_knee: 0.5016, r_ankle_pitch: -0.1988,
    r_ankle_roll: 0.0352}
- beat: 0.75
  pose: {head_pan: -0.01, head_tilt: 0.0261, l_shoulder_pitch: -0.2717, l_shoulder_roll: 1.0939, l_elbow: 1.3236, r_shoulder_pitch: -0.394, r_shoulder_roll: -0.3533, r_elbow: 1.6372, l_hip_yaw: -0.0937,
    l_hip_roll: -0.0962, l_hip_pitch: 0.3046, l_knee: 0.6585, l_ankle_pitch: 0.6245, l_ankle_roll: 0.0165, r_hip_yaw: -0.0998, r_hip_roll: -0.1181, r_hip_pitch: 0.9708, r_knee: 0.4924, r_ankle_pitch: -0.2072,
    r_ankle_roll: 0.0392}
- beat: 0.875
  pose: {head_pan: -0.0265, head_tilt: 0.0391, l_shoulder_pitch: -0.1797, l_shoulder_roll: 0.9721, l_elbow: 1.2578, r_shoulder_pitch: -0.2432, r_shoulder_roll: -0.4893, r_elbow: 1.5894, l_hip_yaw: -0.0923,
    l_hip_roll: -0.0906, l_hip_pitch: 0.3318, l_knee: 0.685, l_ankle_pitch: 0.6315, l_ankle_roll: 0.0172, r_hip_yaw: -0.0986, r_hip_roll: -0.1123, r_hip_pitch: 0.9743, r_knee: 0.4702, r_ankle_pitch: -0.2251,
    r_ankle_roll: 0.0397}
- beat: 1
  pose: {head_pan: -0.0292, head_tilt: 0.0491, l_shoulder_pitch: -0.1806, l_shoulder_roll: 0.8442, l_elbow: 1.2267, r_shoulder_pitch: -0.0921, r_shoulder_roll: -0.6171, r_elbow: 1.6402, l_hip_yaw: -0.0973,
    l_hip_roll: -0.0789, l_hip_pitch: 0.3433, l_knee: 0.7033, l_ankle_pitch: 0.6377, l_ankle_roll: 0.0158, r_hip_yaw: -0.1034, r_hip_roll: -0.1004, r_hip_pitch: 0.9689, r_knee: 0.46, r_ankle_pitch: -0.2306,
    r_ankle_roll: 0.0382}
- beat: 1.125
  pose: {head_pan: -0.0217, head_tilt: 0.0635, l_shoulder_pitch: -0.2668, l_shoulder_roll: 0.7015, l_elbow: 1.2885, r_shoulder_pitch: 0.0589, r_shoulder_roll: -0.679, r_elbow: 1.737, l_hip_yaw: -0.1263,
    l_hip_roll: -0.0631, l_hip_pitch: 0.3206, l_knee: 0.6946, l_ankle_pitch: 0.6341, l_ankle_roll: 0.0125, r_hip_yaw: -0.1323, r_hip_roll: -0.0856, r_hip_pitch: 0.9475, r_knee: 0.4787, r_ankle_pitch: -0.2083,
    r_ankle_roll: 0.0359}
- beat: 1.25
  pose: {head_pan: -0.0133, head_tilt: 0.0786, l_shoulder_pitch: -0.3669, l_shoulder_roll: 0.5529, l_elbow: 1.3809, r_shoulder_pitch: 0.2095, r_shoulder_roll: -0.6476, r_elbow: 1.7763, l_hip_yaw: -0.1656,
    l_hip_roll: -0.0528, l_hip_pitch: 0.2724, l_knee: 0.6677, l_ankle_pitch: 0.6255, l_ankle_roll: 0.0103, r_hip_yaw: -0.1713, r_hip_roll: -0.0773, r_hip_pitch: 0.917, r_knee: 0.5188, r_ankle_pitch: -0.1675,
    r_ankle_roll: 0.0355}
- beat: 1.375
  pose: {head_pan: -0.0084, head_tilt: 0.087, l_shoulder_pitch: -0.4499, l_shoulder_roll: 0.4139, l_elbow: 1.445, r_shoulder_pitch: 0.3536, r_shoulder_roll: -0.6093, r_elbow: 1.7569, l_hip_yaw: -0.1924,
    l_hip_roll: -0.0618, l_hip_pitch: 0.2185, l_knee: 0.6362, l_ankle_pitch: 0.6177, l_ankle_roll: 0.0148, r_hip_yaw: -0.1977, r_hip_roll: -0.0882, r_hip_pitch: 0.8932, r_knee: 0.5663, r_ankle_pitch: -0.1265,
    r_ankle_roll: 0.0418}
- beat: 1.5
  pose: {head_pan: -0.01, head_tilt: 0.0898, l_shoulder_pitch: -0.5153, l_shoulder_roll: 0.3108, l_elbow: 1.5001, r_shoulder_pitch: 0.4632, r_shoulder_roll: -0.6065, r_elbow: 1.7579, l_hip_yaw: -0.1998,
    l_hip_roll: -0.0862, l_hip_pitch: 0.1695, l_knee: 0.6076, l_ankle_pitch: 0.6131, l_ankle_roll: 0.0248, r_hip_yaw: -0.2047, r_hip_roll: -0.114, r_hip_pitch: 0.8807, r_knee: 0.6123, r_ankle_pitch: -0.0929,
    r_ankle_roll: 0.0529}
- beat: 1.625
  pose: {head_pan: -0.0143, head_tilt: 0.0955, l_shoulder_pitch: -0.5328, l_shoulder_roll: 0.2612, l_elbow: 1.557, r_shoulder_pitch: 0.4834, r_shoulder_roll: -0.5737, r_elbow: 1.7902, l_hip_yaw: -0.1947,
    l_hip_roll: -0.1083, l_hip_pitch: 0.1353, l_knee: 0.5884, l_ankle_pitch: 0.612, l_ankle_roll: 0.0327, r_hip_yaw: -0.1993, r_hip_roll: -0.1364, r_hip_pitch: 0.8764, r_knee: 0.6456, r_ankle_pitch: -0.0713,
    r_ankle_roll: 0.0612}
- beat: 1.75
  pose: {head_pan: -0.0115, head_tilt: 0.1084, l_shoulder_pitch: -0.4627, l_shoulder_roll: 0.2274, l_elbow: 1.5913, r_shoulder_pitch: 0.4004, r_shoulder_roll: -0.4761, r_elbow: 1.763, l_hip_yaw: -0.1893,
    l_hip_roll: -0.1182, l_hip_pitch: 0.1263, l_knee: 0.5821, l_ankle_pitch: 0.611, l_ankle_roll: 0.0353, r_hip_yaw: -0.1938, r_hip_roll: -0.1463, r_hip_pitch: 0.8782, r_knee: 0.6554, r_ankle_pitch: -0.067,
    r_ankle_roll: 0.0638}
- beat: 1.875
  pose: {head_pan: -0.0057, head_tilt: 0.1154, l_shoulder_pitch: -0.3349, l_shoulder_roll: 0.2042, l_elbow: 1.6409, r_shoulder_pitch: 0.2764, r_shoulder_roll: -0.3977, r_elbow: 1.6878, l_hip_yaw: -0.1814,
    l_hip_roll: -0.1169, l_hip_pitch: 0.1287, l_knee: 0.5854, l_ankle_pitch: 0.6127, l_ankle_roll: 0.0343, r_hip_yaw: -0.1858, r_hip_roll: -0.1445, r_hip_pitch: 0.8788, r_knee: 0.6497, r_ankle_pitch: -0.0726,
    r_ankle_roll: 0.0622}
- beat: 2
  pose: {head_pan: -0.0061, head_tilt: 0.1114, l_shoulder_pitch: -0.1871, l_shoulder_roll: 0.2461, l_elbow: 1.7443, r_shoulder_pitch: 0.1612, r_shoulder_roll: -0.4148, r_elbow: 1.6584, l_hip_yaw: -0.1595,
    l_hip_roll: -0.104, l_hip_pitch: 0.1187, l_knee: 0.5944, l_ankle_pitch: 0.6236, l_ankle_roll: 0.0301, r_hip_yaw: -0.1634, r_hip_roll: -0.1299, r_hip_pitch: 0.8684, r_knee: 0.6437, r_ankle_pitch: -0.0763,
    r_ankle_roll: 0.0564}
- beat: 2.125
  pose: {head_pan: -0.0217, head_tilt: 0.0994, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.3638, l_elbow: 1.8802, r_shoulder_pitch: 0.111, r_shoulder_roll: -0.5265, r_elbow: 1.7284, l_hip_yaw: -0.1166,
    l_hip_roll: -0.0828, l_hip_pitch: 0.0804, l_knee: 0.6036, l_ankle_pitch: 0.6462, l_ankle_roll: 0.0237, r_hip_yaw: -0.1196, r_hip_roll: -0.1062, r_hip_pitch: 0.8439, r_knee: 0.6512, r_ankle_pitch: -0.0693,
    r_ankle_roll: 0.0473}
- beat: 2.25
  pose: {head_pan: -0.0464, head_tilt: 0.0898, l_shoulder_pitch: 0.1148, l_shoulder_roll: 0.507, l_elbow: 1.9882, r_shoulder_pitch: 0.1705, r_shoulder_roll: -0.6717, r_elbow: 1.829, l_hip_yaw: -0.0669,
    l_hip_roll: -0.0603, l_hip_pitch: 0.0149, l_knee: 0.6066, l_ankle_pitch: 0.6741, l_ankle_roll: 0.0167, r_hip_yaw: -0.0687, r_hip_roll: -0.0815, r_hip_pitch: 0.8097, r_knee: 0.6801, r_ankle_pitch: -0.0471,
    r_ankle_roll: 0.038}
- beat: 2.375
  pose: {head_pan: -0.0592, head_tilt: 0.0923, l_shoulder_pitch: 0.2659, l_shoulder_roll: 0.6312, l_elbow: 2.0073, r_shoulder_pitch: 0.2981, r_shoulder_roll: -0.8166, r_elbow: 1.8582, l_hip_yaw: -0.0354,
    l_hip_roll: -0.0361, l_hip_pitch: -0.0614, l_knee: 0.6037, l_ankle_pitch: 0.6996, l_ankle_roll: 0.0088, r_hip_yaw: -0.0361, r_hip_roll: -0.0561, r_hip_pitch: 0.7693, r_knee: 0.7227, r_ankle_pitch: -0.012,
    r_ankle_roll: 0.0288}
- beat: 2.5
  pose: {head_pan: -0.0568, head_tilt: 0.095, l_shoulder_pitch: 0.417, l_shoulder_roll: 0.6864, l_elbow: 1.9252, r_shoulder_pitch: 0.4465, r_shoulder_roll: -0.938, r_elbow: 1.7852, l_hip_yaw: -0.0286, l_hip_roll: -0.0056,
    l_hip_pitch: -0.1307, l_knee: 0.6019, l_ankle_pitch: 0.721, l_ankle_roll: -0.0014, r_hip_yaw: -0.0284, r_hip_roll: -0.0252, r_hip_pitch: 0.7248, r_knee: 0.7614, r_ankle_pitch: 0.025, r_ankle_roll: 0.0183}
- beat: 2.625
  pose: {head_pan: -0.0453, head_tilt: 0.0847, l_shoulder_pitch: 0.568, l_shoulder_roll: 0.6618, l_elbow: 1.7987, r_shoulder_pitch: 0.5974, r_shoulder_roll: -1.0134, r_elbow: 1.6706, l_hip_yaw: -0.0311,
    l_hip_roll: 0.0278, l_hip_pitch: -0.1761, l_knee: 0.6061, l_ankle_pitch: 0.7377, l_ankle_roll: -0.0125, r_hip_yaw: -0.0302, r_hip_roll: 0.0081, r_hip_pitch: 0.6872, r_knee: 0.7793, r_ankle_pitch: 0.0477,
    r_ankle_roll: 0.0073}
- beat: 2.75
  pose: {head_pan: -0.0289, head_tilt: 0.085, l_shoulder_pitch: 0.7191, l_shoulder_roll: 0.6579, l_elbow: 1.7105, r_shoulder_pitch: 0.7485, r_shoulder_roll: -1.0643, r_elbow: 1.6136, l_hip_yaw: -0.019,
    l_hip_roll: 0.0591, l_hip_pitch: -0.2012, l_knee: 0.6107, l_ankle_pitch: 0.751, l_ankle_roll: -0.0238, r_hip_yaw: -0.0177, r_hip_roll: 0.0389, r_hip_pitch: 0.667, r_knee: 0.7816, r_ankle_pitch: 0.0537,
    r_ankle_roll: -0.0035}
- beat: 2.875
  pose: {head_pan: -0.0213, head_tilt: 0.1115, l_shoulder_pitch: 0.8702, l_shoulder_roll: 0.6985, l_elbow: 1.6832, r_shoulder_pitch: 0.8995, r_shoulder_roll: -1.0933, r_elbow: 1.6372, l_hip_yaw: 0.0093,
    l_hip_roll: 0.0958, l_hip_pitch: -0.2267, l_knee: 0.6126, l_ankle_pitch: 0.7662, l_ankle_roll: -0.0382, r_hip_yaw: 0.0109, r_hip_roll: 0.0746, r_hip_pitch: 0.6542, r_knee: 0.783, r_ankle_pitch: 0.0559,
    r_ankle_roll: -0.0169}
- beat: 3
  pose: {head_pan: -0.0238, head_tilt: 0.1543, l_shoulder_pitch: 1.0212, l_shoulder_roll: 0.7119, l_elbow: 1.6547, r_shoulder_pitch: 1.0493, r_shoulder_roll: -1.0794, r_elbow: 1.6616, l_hip_yaw: 0.0392,
    l_hip_roll: 0.143, l_hip_pitch: -0.2572, l_knee: 0.6154, l_ankle_pitch: 0.7843, l_ankle_roll: -0.057, r_hip_yaw: 0.0413, r_hip_roll: 0.1198, r_hip_pitch: 0.6375, r_knee: 0.7843, r_ankle_pitch: 0.0589,
    r_ankle_roll: -0.0336}
- beat: 3.125
  pose: {head_pan: -0.0194, head_tilt: 0.2046, l_shoulder_pitch: 1.1723, l_shoulder_roll: 0.6989, l_elbow: 1.586, r_shoulder_pitch: 1.1862, r_shoulder_roll: -1.0774, r_elbow: 1.6026, l_hip_yaw: 0.0652,
    l_hip_roll: 0.1938, l_hip_pitch: -0.2895, l_knee: 0.6173, l_ankle_pitch: 0.8023, l_ankle_roll: -0.0771, r_hip_yaw: 0.0681, r_hip_roll: 0.1674, r_hip_pitch: 0.6192, r_knee: 0.7865, r_ankle_pitch: 0.0634,
    r_ankle_roll: -0.0506}
- beat: 3.25
  pose: {head_pan: 0.0001, head_tilt: 0.2546, l_shoulder_pitch: 1.3221, l_shoulder_roll: 0.7462, l_elbow: 1.5628, r_shoulder_pitch: 1.2614, r_shoulder_roll: -1.1467, r_elbow: 1.5193, l_hip_yaw: 0.092, l_hip_roll: 0.233,
    l_hip_pitch: -0.312, l_knee: 0.6148, l_ankle_pitch: 0.8151, l_ankle_roll: -0.0931, r_hip_yaw: 0.0954, r_hip_roll: 0.2034, r_hip_pitch: 0.6121, r_knee: 0.7891, r_ankle_pitch: 0.0661, r_ankle_roll: -0.0634}
- beat: 3.375
  pose: {head_pan: 0.0223, head_tilt: 0.2831, l_shoulder_pitch: 1.4599, l_shoulder_roll: 0.8447, l_elbow: 1.6339, r_shoulder_pitch: 1.2302, r_shoulder_roll: -1.2422, r_elbow: 1.5103, l_hip_yaw: 0.1189,
    l_hip_roll: 0.2602, l_hip_pitch: -0.3034, l_knee: 0.6188, l_ankle_pitch: 0.8219, l_ankle_roll: -0.105, r_hip_yaw: 0.1221, r_hip_roll: 0.2276, r_hip_pitch: 0.6195, r_knee: 0.772, r_ankle_pitch: 0.0529,
    r_ankle_roll: -0.0722}
- beat: 3.5
  pose: {head_pan: 0.0274, head_tilt: 0.2719, l_shoulder_pitch: 1.5489, l_shoulder_roll: 0.9147, l_elbow: 1.7612, r_shoulder_pitch: 1.1135, r_shoulder_roll: -1.2851, r_elbow: 1.5895, l_hip_yaw: 0.139, l_hip_roll: 0.2908,
    l_hip_pitch: -0.2474, l_knee: 0.6488, l_ankle_pitch: 0.8276, l_ankle_roll: -0.1179, r_hip_yaw: 0.1414, r_hip_roll: 0.2548, r_hip_pitch: 0.6332, r_knee: 0.7115, r_ankle_pitch: 0.0103, r_ankle_roll: -0.0818}
- beat: 3.625
  pose: {head_pan: 0.0073, head_tilt: 0.2298, l_shoulder_pitch: 1.5325, l_shoulder_roll: 0.8815, l_elbow: 1.8722, r_shoulder_pitch: 0.9663, r_shoulder_roll: -1.2204, r_elbow: 1.674, l_hip_yaw: 0.1439, l_hip_roll: 0.3386,
    l_hip_pitch: -0.1405, l_knee: 0.7189, l_ankle_pitch: 0.8391, l_ankle_roll: -0.1362, r_hip_yaw: 0.1444, r_hip_roll: 0.2978, r_hip_pitch: 0.6433, r_knee: 0.5996, r_ankle_pitch: -0.064, r_ankle_roll: -0.0954}
- beat: 3.75
  pose: {head_pan: -0.0186, head_tilt: 0.1906, l_shoulder_pitch: 1.4238, l_shoulder_roll: 0.7651, l_elbow: 1.8912, r_shoulder_pitch: 0.8155, r_shoulder_roll: -1.0891, r_elbow: 1.6694, l_hip_yaw: 0.132,
    l_hip_roll: 0.3931, l_hip_pitch: -0.0032, l_knee: 0.8123, l_ankle_pitch: 0.853, l_ankle_roll: -0.1554, r_hip_yaw: 0.1298, r_hip_roll: 0.347, r_hip_pitch: 0.6508, r_knee: 0.4618, r_ankle_pitch: -0.1524,
    r_ankle_roll: -0.1091}
- beat: 3.875
  pose: {head_pan: -0.0221, head_tilt: 0.1612, l_shoulder_pitch: 1.2799, l_shoulder_roll: 0.6219, l_elbow: 1.8083, r_shoulder_pitch: 0.6644, r_shoulder_roll: -0.9406, r_elbow: 1.5953, l_hip_yaw: 0.1054,
    l_hip_roll: 0.4291, l_hip_pitch: 0.1414, l_knee: 0.9038, l_ankle_pitch: 0.8609, l_ankle_roll: -0.1667, r_hip_yaw: 0.1001, r_hip_roll: 0.3797, r_hip_pitch: 0.6676, r_knee: 0.3383, r_ankle_pitch: -0.233,
    r_ankle_roll: -0.117}
- beat: 4
  pose: {head_pan: 0.0081, head_tilt: 0.1209, l_shoulder_pitch: 1.1293, l_shoulder_roll: 0.4893, l_elbow: 1.6785, r_shoulder_pitch: 0.5134, r_shoulder_roll: -0.7943, r_elbow: 1.5509, l_hip_yaw: 0.0752,
    l_hip_roll: 0.4291, l_hip_pitch: 0.2749, l_knee: 0.983, l_ankle_pitch: 0.8625, l_ankle_roll: -0.1661, r_hip_yaw: 0.0673, r_hip_roll: 0.3809, r_hip_pitch: 0.7133, r_knee: 0.2787, r_ankle_pitch: -0.2832,
    r_ankle_roll: -0.1173}
- beat: 4.125
  pose: {head_pan: 0.0579, head_tilt: 0.0672, l_shoulder_pitch: 0.9783, l_shoulder_roll: 0.4168, l_elbow: 1.5739, r_shoulder_pitch: 0.3623, r_shoulder_roll: -0.6786, r_elbow: 1.6132, l_hip_yaw: 0.0561,
    l_hip_roll: 0.3969, l_hip_pitch: 0.3791, l_knee: 1.0424, l_ankle_pitch: 0.8626, l_ankle_roll: -0.1556, r_hip_yaw: 0.047, r_hip_roll: 0.3533, r_hip_pitch: 0.7914, r_knee: 0.3022, r_ankle_pitch: -0.2932,
    r_ankle_roll: -0.1112}
- beat: 4.25
  pose: {head_pan: 0.0979, head_tilt: 0.029, l_shoulder_pitch: 0.8272, l_shoulder_roll: 0.441, l_elbow: 1.5483, r_shoulder_pitch: 0.2112, r_shoulder_roll: -0.6511, r_elbow: 1.7328, l_hip_yaw: 0.0393, l_hip_roll: 0.3689,
    l_hip_pitch: 0.4607, l_knee: 1.0789, l_ankle_pitch: 0.8577, l_ankle_roll: -0.1469, r_hip_yaw: 0.0291, r_hip_roll: 0.3292, r_hip_pitch: 0.8648, r_knee: 0.3374, r_ankle_pitch: -0.2914, r_ankle_roll: -0.106}
- beat: 4.375
  pose: {head_pan: 0.1151, head_tilt: 0.0096, l_shoulder_pitch: 0.6761, l_shoulder_roll: 0.5172, l_elbow: 1.5898, r_shoulder_pitch: 0.0602, r_shoulder_roll: -0.7162, r_elbow: 1.8215, l_hip_yaw: 0.0072,
    l_hip_roll: 0.3709, l_hip_pitch: 0.5354, l_knee: 1.1002, l_ankle_pitch: 0.8445, l_ankle_roll: -0.1489, r_hip_yaw: -0.0049, r_hip_roll: 0.3314, r_hip_pitch: 0.9143, r_knee: 0.3446, r_ankle_pitch: -0.2942,
    r_ankle_roll: -0.1078}
- beat: 4.5
  pose: {head_pan: 0.1152, head_tilt: 0.0009, l_shoulder_pitch: 0.5252, l_shoulder_roll: 0.5626, l_elbow: 1.6548, r_shoulder_pitch: -0.0907, r_shoulder_roll: -0.7956, r_elbow: 1.8113, l_hip_yaw: -0.0457,
    l_hip_roll: 0.3966, l_hip_pitch: 0.6023, l_knee: 1.1062, l_ankle_pitch: 0.8214, l_ankle_roll: -0.1587, r_hip_yaw: -0.0608, r_hip_roll: 0.3539, r_hip_pitch: 0.9439, r_knee: 0.3358, r_ankle_pitch: -0.2963,
    r_ankle_roll: -0.1138}
- beat: 4.625
  pose: {head_pan: 0.1109, head_tilt: 0.0075, l_shoulder_pitch: 0.3765, l_shoulder_roll: 0.5303, l_elbow: 1.718, r_shoulder_pitch: -0.2381, r_shoulder_roll: -0.7899, r_elbow: 1.7015, l_hip_yaw: -0.1232,
    l_hip_roll: 0.4277, l_hip_pitch: 0.6518, l_knee: 1.0842, l_ankle_pitch: 0.7825, l_ankle_roll: -0.1687, r_hip_yaw: -0.1425, r_hip_roll: 0.379, r_hip_pitch: 0.9594, r_knee: 0.3263, r_ankle_pitch: -0.2906,
    r_ankle_roll: -0.1169}
- beat: 4.75
  pose: {head_pan: 0.1084, head_tilt: 0.0282, l_shoulder_pitch: 0.2472, l_shoulder_roll: 0.4436, l_elbow: 1.7581, r_shoulder_pitch: -0.3573, r_shoulder_roll: -0.6924, r_elbow: 1.557, l_hip_yaw: -0.2205,
    l_hip_roll: 0.4509, l_hip_pitch: 0.6742, l_knee: 1.0301, l_ankle_pitch: 0.7291, l_ankle_roll: -0.1747, r_hip_yaw: -0.2446, r_hip_roll: 0.3941, r_hip_pitch: 0.9607, r_knee: 0.3211, r_ankle_pitch: -0.2764,
    r_ankle_roll: -0.1138}
- beat: 4.875
  pose: {head_pan: 0.0996, head_tilt: 0.0528, l_shoulder_pitch: 0.1793, l_shoulder_roll: 0.3363, l_elbow: 1.748, r_shoulder_pitch: -0.3945, r_shoulder_roll: -0.5538, r_elbow: 1.4084, l_hip_yaw: -0.3107,
    l_hip_roll: 0.4646, l_hip_pitch: 0.6651, l_knee: 0.9667, l_ankle_pitch: 0.6801, l_ankle_roll: -0.177, r_hip_yaw: -0.3387, r_hip_roll: 0.3992, r_hip_pitch: 0.9449, r_knee: 0.3199, r_ankle_pitch: -0.2583,
    r_ankle_roll: -0.1068}
- beat: 5
  pose: {head_pan: 0.0794, head_tilt: 0.0864, l_shoulder_pitch: 0.1992, l_shoulder_roll: 0.2459, l_elbow: 1.6777, r_shoulder_pitch: -0.3237, r_shoulder_roll: -0.4151, r_elbow: 1.2745, l_hip_yaw: -0.3679,
    l_hip_roll: 0.4725, l_hip_pitch: 0.6391, l_knee: 0.9227, l_ankle_pitch: 0.6523, l_ankle_roll: -0.1767, r_hip_yaw: -0.3978, r_hip_roll: 0.4, r_hip_pitch: 0.916, r_knee: 0.3132, r_ankle_pitch: -0.2468,
    r_ankle_roll: -0.0991}
- beat: 5.125
  pose: {head_pan: 0.0593, head_tilt: 0.1372, l_shoulder_pitch: 0.2571, l_shoulder_roll: 0.2191, l_elbow: 1.5798, r_shoulder_pitch: -0.1876, r_shoulder_roll: -0.3276, r_elbow: 1.2089, l_hip_yaw: -0.3925,
    l_hip_roll: 0.4772, l_hip_pitch: 0.6185, l_knee: 0.9044, l_ankle_pitch: 0.6426, l_ankle_roll: -0.1749, r_hip_yaw: -0.4231, r_hip_roll: 0.4, r_hip_pitch: 0.8881, r_knee: 0.2976, r_ankle_pitch: -0.2468,
    r_ankle_roll: -0.0928}
- beat: 5.25
  pose: {head_pan: 0.0478, head_tilt: 0.1877, l_shoulder_pitch: 0.2693, l_shoulder_roll: 0.2699, l_elbow: 1.5257, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.3426, r_elbow: 1.2542, l_hip_yaw: -0.4036,
    l_hip_roll: 0.4798, l_hip_pitch: 0.6088, l_knee: 0.8985, l_ankle_pitch: 0.6387, l_ankle_roll: -0.1745, r_hip_yaw: -0.4344, r_hip_roll: 0.4, r_hip_pitch: 0.8719, r_knee: 0.2858, r_ankle_pitch: -0.2501,
    r_ankle_roll: -0.0899}
- beat: 5.375
  pose: {head_pan: 0.0422, head_tilt: 0.2222, l_shoulder_pitch: 0.2301, l_shoulder_roll: 0.3608, l_elbow: 1.5261, r_shoulder_pitch: 0.1129, r_shoulder_roll: -0.4452, r_elbow: 1.3764, l_hip_yaw: -0.406,
    l_hip_roll: 0.4802, l_hip_pitch: 0.6101, l_knee: 0.9005, l_ankle_pitch: 0.6373, l_ankle_roll: -0.1758, r_hip_yaw: -0.4367, r_hip_roll: 0.4, r_hip_pitch: 0.8697, r_knee: 0.2821, r_ankle_pitch: -0.2537,
    r_ankle_roll: -0.0907}
- beat: 5.5
  pose: {head_pan: 0.0416, head_tilt: 0.234, l_shoulder_pitch: 0.1749, l_shoulder_roll: 0.4276, l_elbow: 1.5317, r_shoulder_pitch: 0.263, r_shoulder_roll: -0.5723, r_elbow: 1.5224, l_hip_yaw: -0.3936, l_hip_roll: 0.4774,
    l_hip_pitch: 0.6242, l_knee: 0.9144, l_ankle_pitch: 0.6415, l_ankle_roll: -0.1782, r_hip_yaw: -0.4238, r_hip_roll: 0.3996, r_hip_pitch: 0.8833, r_knee: 0.286, r_ankle_pitch: -0.2588, r_ankle_roll: -0.0956}
- beat: 5.625
  pose: {head_pan: 0.0472, head_tilt: 0.2191, l_shoulder_pitch: 0.1393, l_shoulder_roll: 0.4272, l_elbow: 1.5089, r_shoulder_pitch: 0.4007, r_shoulder_roll: -0.6388, r_elbow: 1.6546, l_hip_yaw: -0.357,
    l_hip_roll: 0.467, l_hip_pitch: 0.6449, l_knee: 0.9459, l_ankle_pitch: 0.6583, l_ankle_roll: -0.1796, r_hip_yaw: -0.3854, r_hip_roll: 0.3956, r_hip_pitch: 0.9099, r_knee: 0.3001, r_ankle_pitch: -0.2645,
    r_ankle_roll: -0.1036}
- beat: 5.75
  pose: {head_pan: 0.0587, head_tilt: 0.1873, l_shoulder_pitch: 0.1421, l_shoulder_roll: 0.3813, l_elbow: 1.4669, r_shoulder_pitch: 0.4808, r_shoulder_roll: -0.5967, r_elbow: 1.722, l_hip_yaw: -0.3, l_hip_roll: 0.4401,
    l_hip_pitch: 0.6494, l_knee: 0.9825, l_ankle_pitch: 0.6868, l_ankle_roll: -0.1743, r_hip_yaw: -0.3245, r_hip_roll: 0.3785, r_hip_pitch: 0.9337, r_knee: 0.3222, r_ankle_pitch: -0.2677, r_ankle_roll: -0.1087}
- beat: 5.875
  pose: {head_pan: 0.0741, head_tilt: 0.1537, l_shoulder_pitch: 0.1852, l_shoulder_roll: 0.322, l_elbow: 1.4051, r_shoulder_pitch: 0.456, r_shoulder_roll: -0.4873, r_elbow: 1.6865, l_hip_yaw: -0.2277, l_hip_roll: 0.3917,
    l_hip_pitch: 0.6143, l_knee: 1.0059, l_ankle_pitch: 0.7225, l_ankle_roll: -0.1574, r_hip_yaw: -0.2466, r_hip_roll: 0.3414, r_hip_pitch: 0.936, r_knee: 0.3456, r_ankle_pitch: -0.2666, r_ankle_roll: -0.1042}
- beat: 6
  pose: {head_pan: 0.0874, head_tilt: 0.126, l_shoulder_pitch: 0.2678, l_shoulder_roll: 0.2934, l_elbow: 1.3481, r_shoulder_pitch: 0.342, r_shoulder_roll: -0.3981, r_elbow: 1.583, l_hip_yaw: -0.1424, l_hip_roll: 0.3306,
    l_hip_pitch: 0.5349, l_knee: 1.0086, l_ankle_pitch: 0.7616, l_ankle_roll: -0.1325, r_hip_yaw: -0.1553, r_hip_roll: 0.291, r_hip_pitch: 0.9154, r_knee: 0.3737, r_ankle_pitch: -0.2579, r_ankle_roll: -0.091}
- beat: 6.125
  pose: {head_pan: 0.0866, head_tilt: 0.0926, l_shoulder_pitch: 0.3824, l_shoulder_roll: 0.3528, l_elbow: 1.3728, r_shoulder_pitch: 0.1951, r_shoulder_roll: -0.4134, r_elbow: 1.5189, l_hip_yaw: -0.0475,
    l_hip_roll: 0.2736, l_hip_pitch: 0.4208, l_knee: 0.9985, l_ankle_pitch: 0.8047, l_ankle_roll: -0.1092, r_hip_yaw: -0.0557, r_hip_roll: 0.2412, r_hip_pitch: 0.8885, r_knee: 0.434, r_ankle_pitch: -0.2298,
    r_ankle_roll: -0.0758}
- beat: 6.25
  pose: {head_pan: 0.0717, head_tilt: 0.0453, l_shoulder_pitch: 0.5153, l_shoulder_roll: 0.4771, l_elbow: 1.4808, r_shoulder_pitch: 0.0443, r_shoulder_roll: -0.5189, r_elbow: 1.5612, l_hip_yaw: 0.0411,
    l_hip_roll: 0.2274, l_hip_pitch: 0.284, l_knee: 0.9843, l_ankle_pitch: 0.8501, l_ankle_roll: -0.0914, r_hip_yaw: 0.0364, r_hip_roll: 0.1983, r_hip_pitch: 0.865, r_knee: 0.5421, r_ankle_pitch: -0.1742,
    r_ankle_roll: -0.0618}
- beat: 6.375
  pose: {head_pan: 0.0552, head_tilt: 0.0147, l_shoulder_pitch: 0.6607, l_shoulder_roll: 0.6238, l_elbow: 1.6245, r_shoulder_pitch: -0.1068, r_shoulder_roll: -0.6614, r_elbow: 1.6822, l_hip_yaw: 0.1072,
    l_hip_roll: 0.1839, l_hip_pitch: 0.1361, l_knee: 0.9548, l_ankle_pitch: 0.8862, l_ankle_roll: -0.0757, r_hip_yaw: 0.1051, r_hip_roll: 0.1556, r_hip_pitch: 0.8449, r_knee: 0.6814, r_ankle_pitch: -0.0963,
    r_ankle_roll: -0.0472}
- beat: 6.5
  pose: {head_pan: 0.0409, head_tilt: 0.0448, l_shoulder_pitch: 0.8111, l_shoulder_roll: 0.7692, l_elbow: 1.7746, r_shoulder_pitch: -0.2578, r_shoulder_roll: -0.8051, r_elbow: 1.8294, l_hip_yaw: 0.1469,
    l_hip_roll: 0.1342, l_hip_pitch: -0.0126, l_knee: 0.8946, l_ankle_pitch: 0.9025, l_ankle_roll: -0.0581, r_hip_yaw: 0.147, r_hip_roll: 0.1063, r_hip_pitch: 0.827, r_knee: 0.8253, r_ankle_pitch: -0.0064,
    r_ankle_roll: -0.0301}
- beat: 6.625
  pose: {head_pan: 0.0149, head_tilt: 0.1351, l_shoulder_pitch: 0.9621, l_shoulder_roll: 0.8781, l_elbow: 1.918, r_shoulder_pitch: -0.4088, r_shoulder_roll: -0.9192, r_elbow: 1.9739, l_hip_yaw: 0.1688,
    l_hip_roll: 0.0838, l_hip_pitch: -0.1501, l_knee: 0.7985, l_ankle_pitch: 0.8925, l_ankle_roll: -0.0401, r_hip_yaw: 0.1704, r_hip_roll: 0.056, r_hip_pitch: 0.8073, r_knee: 0.9388, r_ankle_pitch: 0.0756,
    r_ankle_roll: -0.0123}
- beat: 6.75
  pose: {head_pan: -0.0204, head_tilt: 0.213, l_shoulder_pitch: 1.1132, l_shoulder_roll: 0.8964, l_elbow: 2.022, r_shoulder_pitch: -0.5573, r_shoulder_roll: -0.9822, r_elbow: 2.0828, l_hip_yaw: 0.1794,
    l_hip_roll: 0.0438, l_hip_pitch: -0.2612, l_knee: 0.6837, l_ankle_pitch: 0.8583, l_ankle_roll: -0.0253, r_hip_yaw: 0.1818, r_hip_roll: 0.0163, r_hip_pitch: 0.7798, r_knee: 0.9936, r_ankle_pitch: 0.1273,
    r_ankle_roll: 0.0023}
- beat: 6.875
  pose: {head_pan: -0.049, head_tilt: 0.2207, l_shoulder_pitch: 1.2642, l_shoulder_roll: 0.8178, l_elbow: 2.036, r_shoulder_pitch: -0.6878, r_shoulder_roll: -1.0013, r_elbow: 2.1051, l_hip_yaw: 0.1796,
    l_hip_roll: 0.0163, l_hip_pitch: -0.3395, l_knee: 0.5861, l_ankle_pitch: 0.8195, l_ankle_roll: -0.0141, r_hip_yaw: 0.1825, r_hip_roll: -0.0106, r_hip_pitch: 0.7495, r_knee: 1.0088, r_ankle_pitch: 0.1532,
    r_ankle_roll: 0.013}
- beat: 7
  pose: {head_pan: -0.0832, head_tilt: 0.1656, l_shoulder_pitch: 1.4153, l_shoulder_roll: 0.6946, l_elbow: 1.9485, r_shoulder_pitch: -0.7633, r_shoulder_roll: -1.0013, r_elbow: 2.0233, l_hip_yaw: 0.1737,
    l_hip_roll: 0.0021, l_hip_pitch: -0.3795, l_knee: 0.5382, l_ankle_pitch: 0.7987, l_ankle_roll: -0.0071, r_hip_yaw: 0.1768, r_hip_roll: -0.0242, r_hip_pitch: 0.7288, r_knee: 1.0134, r_ankle_pitch: 0.1656,
    r_ankle_roll: 0.0195}
- beat: 7.125
  pose: {head_pan: -0.124, head_tilt: 0.107, l_shoulder_pitch: 1.5664, l_shoulder_roll: 0.5832, l_elbow: 1.8083, r_shoulder_pitch: -0.7871, r_shoulder_roll: -1.007, r_elbow: 1.8846, l_hip_yaw: 0.1638, l_hip_roll: 0.0055,
    l_hip_pitch: -0.3626, l_knee: 0.5359, l_ankle_pitch: 0.7894, l_ankle_roll: -0.0063, r_hip_yaw: 0.1666, r_hip_roll: -0.02, r_hip_pitch: 0.7239, r_knee: 0.9816, r_ankle_pitch: 0.1486, r_ankle_roll: 0.0194}
- beat: 7.25
  pose: {head_pan: -0.1297, head_tilt: 0.0626, l_shoulder_pitch: 1.7174, l_shoulder_roll: 0.5287, l_elbow: 1.6584, r_shoulder_pitch: -0.85, r_shoulder_roll: -1.0257, r_elbow: 1.7349, l_hip_yaw: 0.1535,
    l_hip_roll: 0.019, l_hip_pitch: -0.3052, l_knee: 0.5498, l_ankle_pitch: 0.7783, l_ankle_roll: -0.01, r_hip_yaw: 0.1554, r_hip_roll: -0.0057, r_hip_pitch: 0.7306, r_knee: 0.9117, r_ankle_pitch: 0.1045,
    r_ankle_roll: 0.0147}
- beat: 7.375
  pose: {head_pan: -0.1093, head_tilt: 0.0146, l_shoulder_pitch: 1.8685, l_shoulder_roll: 0.5356, l_elbow: 1.5074, r_shoulder_pitch: -0.9728, r_shoulder_roll: -1.0502, r_elbow: 1.5839, l_hip_yaw: 0.1405,
    l_hip_roll: 0.0362, l_hip_pitch: -0.2578, l_knee: 0.5614, l_ankle_pitch: 0.7701, l_ankle_roll: -0.016, r_hip_yaw: 0.1417, r_hip_roll: 0.0123, r_hip_pitch: 0.7344, r_knee: 0.8539, r_ankle_pitch: 0.0704,
    r_ankle_roll: 0.0079}
- beat: 7.5
  pose: {head_pan: -0.1033, head_tilt: -0.0287, l_shoulder_pitch: 2.0196, l_shoulder_roll: 0.56, l_elbow: 1.3563, r_shoulder_pitch: -1.1203, r_shoulder_roll: -1.0685, r_elbow: 1.4328, l_hip_yaw: 0.1194,
    l_hip_roll: 0.0602, l_hip_pitch: -0.2572, l_knee: 0.5638, l_ankle_pitch: 0.7719, l_ankle_roll: -0.0249, r_hip_yaw: 0.1205, r_hip_roll: 0.037, r_hip_pitch: 0.7208, r_knee: 0.844, r_ankle_pitch: 0.0743,
    r_ankle_roll: -0.0017}
- beat: 7.625
  pose: {head_pan: -0.1156, head_tilt: -0.0399, l_shoulder_pitch: 2.1706, l_shoulder_roll: 0.5661, l_elbow: 1.2053, r_shoulder_pitch: -1.2712, r_shoulder_roll: -1.0732, r_elbow: 1.2817, l_hip_yaw: 0.0888,
    l_hip_roll: 0.0917, l_hip_pitch: -0.2905, l_knee: 0.5615, l_ankle_pitch: 0.7822, l_ankle_roll: -0.0365, r_hip_yaw: 0.0904, r_hip_roll: 0.0689, r_hip_pitch: 0.6914, r_knee: 0.8666, r_ankle_pitch: 0.1056,
    r_ankle_roll: -0.0136}
- beat: 7.75
  pose: {head_pan: -0.1227, head_tilt: -0.0245, l_shoulder_pitch: 2.3216, l_shoulder_roll: 0.5643, l_elbow: 1.0542, r_shoulder_pitch: -1.4223, r_shoulder_roll: -1.0642, r_elbow: 1.1307, l_hip_yaw: 0.0529,
    l_hip_roll: 0.1168, l_hip_pitch: -0.3289, l_knee: 0.5575, l_ankle_pitch: 0.7928, l_ankle_roll: -0.0457, r_hip_yaw: 0.055, r_hip_roll: 0.0942, r_hip_pitch: 0.6605, r_knee: 0.8976, r_ankle_pitch: 0.1438,
    r_ankle_roll: -0.023}
- beat: 7.875
  pose: {head_pan: -0.1194, head_tilt: -0.001, l_shoulder_pitch: 2.4714, l_shoulder_roll: 0.5689, l_elbow: 0.9031, r_shoulder_pitch: -1.5734, r_shoulder_roll: -1.0491, r_elbow: 0.9796, l_hip_yaw: 0.0181,
    l_hip_roll: 0.1273, l_hip_pitch: -0.3577, l_knee: 0.5529, l_ankle_pitch: 0.7995, l_ankle_roll: -0.0495, r_hip_yaw: 0.0206, r_hip_roll: 0.1049, r_hip_pitch: 0.6377, r_knee: 0.9259, r_ankle_pitch: 0.1775,
    r_ankle_roll: -0.027}
- beat: 8
  pose: {head_pan: -0.1128, head_tilt: 0.0116, l_shoulder_pitch: 2.6129, l_shoulder_roll: 0.5803, l_elbow: 0.7524, r_shoulder_pitch: -1.7244, r_shoulder_roll: -1.0406, r_elbow: 0.8286, l_hip_yaw: -0.0115,
    l_hip_roll: 0.1258, l_hip_pitch: -0.3767, l_knee: 0.5487, l_ankle_pitch: 0.8029, l_ankle_roll: -0.0487, r_hip_yaw: -0.0087, r_hip_roll: 0.1036, r_hip_pitch: 0.6229, r_knee: 0.9492, r_ankle_pitch: 0.2042,
    r_ankle_roll: -0.0264}
- beat: 8.125
  pose: {head_pan: -0.11, head_tilt: 0.0121, l_shoulder_pitch: 2.7232, l_shoulder_roll: 0.5923, l_elbow: 0.6066, r_shoulder_pitch: -1.8755, r_shoulder_roll: -1.0391, r_elbow: 0.679, l_hip_yaw: -0.0361,
    l_hip_roll: 0.1169, l_hip_pitch: -0.3921, l_knee: 0.5453, l_ankle_pitch: 0.8049, l_ankle_roll: -0.045, r_hip_yaw: -0.0331, r_hip_roll: 0.0949, r_hip_pitch: 0.6117, r_knee: 0.9706, r_ankle_pitch: 0.2268,
    r_ankle_roll: -0.0228}
- beat: 8.25
  pose: {head_pan: -0.11, head_tilt: 0.0114, l_shoulder_pitch: 2.788, l_shoulder_roll: 0.602, l_elbow: 0.4847, r_shoulder_pitch: -2.0266, r_shoulder_roll: -1.0359, r_elbow: 0.5411, l_hip_yaw: -0.0572, l_hip_roll: 0.1038,
    l_hip_pitch: -0.4019, l_knee: 0.5432, l_ankle_pitch: 0.805, l_ankle_roll: -0.0397, r_hip_yaw: -0.0541, r_hip_roll: 0.0818, r_hip_pitch: 0.6035, r_knee: 0.9871, r_ankle_pitch: 0.2437, r_ankle_roll: -0.0175}
- beat: 8.375
  pose: {head_pan: -0.1089, head_tilt: 0.0121, l_shoulder_pitch: 2.8179, l_shoulder_roll: 0.61, l_elbow: 0.4118, r_shoulder_pitch: -2.1775, r_shoulder_roll: -1.0291, r_elbow: 0.4419, l_hip_yaw: -0.076,
    l_hip_roll: 0.0887, l_hip_pitch: -0.4049, l_knee: 0.5425, l_ankle_pitch: 0.803, l_ankle_roll: -0.0336, r_hip_yaw: -0.0728, r_hip_roll: 0.0667, r_hip_pitch: 0.5984, r_knee: 0.9971, r_ankle_pitch: 0.2544,
    r_ankle_roll: -0.0114}
- beat: 8.5
  pose: {head_pan: -0.1054, head_tilt: 0.013, l_shoulder_pitch: 2.8361, l_shoulder_roll: 0.6226, l_elbow: 0.3931, r_shoulder_pitch: -2.3262, r_shoulder_roll: -1.0221, r_elbow: 0.4128, l_hip_yaw: -0.0928,
    l_hip_roll: 0.0726, l_hip_pitch: -0.4003, l_knee: 0.5425, l_ankle_pitch: 0.7986, l_ankle_roll: -0.0274, r_hip_yaw: -0.0896, r_hip_roll: 0.0504, r_hip_pitch: 0.5977, r_knee: 1.0009, r_ankle_pitch: 0.2592,
    r_ankle_roll: -0.005}
- beat: 8.625
  pose: {head_pan: -0.1004, head_tilt: 0.0113, l_shoulder_pitch: 2.8579, l_shoulder_roll: 0.6589, l_elbow: 0.4234, r_shoulder_pitch: -2.4542, r_shoulder_roll: -1.0233, r_elbow: 0.4624, l_hip_yaw: -0.1074,
    l_hip_roll: 0.0545, l_hip_pitch: -0.3846, l_knee: 0.5424, l_ankle_pitch: 0.7905, l_ankle_roll: -0.0207, r_hip_yaw: -0.1043, r_hip_roll: 0.0322, r_hip_pitch: 0.6045, r_knee: 0.9975, r_ankle_pitch: 0.2567,
    r_ankle_roll: 0.0018}
- beat: 8.75
  pose: {head_pan: -0.0942, head_tilt: 0.002, l_shoulder_pitch: 2.8673, l_shoulder_roll: 0.7388, l_elbow: 0.5073, r_shoulder_pitch: -2.5131, r_shoulder_roll: -1.0489, r_elbow: 0.5711, l_hip_yaw: -0.1205,
    l_hip_roll: 0.0334, l_hip_pitch: -0.3575, l_knee: 0.542, l_ankle_pitch: 0.7784, l_ankle_roll: -0.0134, r_hip_yaw: -0.1177, r_hip_roll: 0.0108, r_hip_pitch: 0.6196, r_knee: 0.9878, r_ankle_pitch: 0.2472,
    r_ankle_roll: 0.0095}
- beat: 8.875
  pose: {head_pan: -0.0897, head_tilt: -0.0157, l_shoulder_pitch: 2.8289, l_shoulder_roll: 0.8613, l_elbow: 0.6356, r_shoulder_pitch: -2.4678, r_shoulder_roll: -1.1187, r_elbow: 0.7109, l_hip_yaw: -0.1322,
    l_hip_roll: 0.0096, l_hip_pitch: -0.3212, l_knee: 0.5418, l_ankle_pitch: 0.7628, l_ankle_roll: -0.0052, r_hip_yaw: -0.1299, r_hip_roll: -0.0135, r_hip_pitch: 0.6411, r_knee: 0.9722, r_ankle_pitch: 0.231,
    r_ankle_roll: 0.018}
- beat: 9
  pose: {head_pan: -0.0899, head_tilt: -0.035, l_shoulder_pitch: 2.725, l_shoulder_roll: 1.0017, l_elbow: 0.7831, r_shoulder_pitch: -2.344, r_shoulder_roll: -1.2311, r_elbow: 0.8495, l_hip_yaw: -0.138,
    l_hip_roll: -0.0176, l_hip_pitch: -0.2795, l_knee: 0.5416, l_ankle_pitch: 0.7451, l_ankle_roll: 0.0041, r_hip_yaw: -0.1363, r_hip_roll: -0.0411, r_hip_pitch: 0.6684, r_knee: 0.9525, r_ankle_pitch: 0.2081,
    r_ankle_roll: 0.0277}
- beat: 9.125
  pose: {head_pan: -0.0901, head_tilt: -0.0512, l_shoulder_pitch: 2.5923, l_shoulder_roll: 1.1294, l_elbow: 0.9339, r_shoulder_pitch: -2.1963, r_shoulder_roll: -1.3431, r_elbow: 0.9383, l_hip_yaw: -0.126,
    l_hip_roll: -0.0533, l_hip_pitch: -0.24, l_knee: 0.538, l_ankle_pitch: 0.7275, l_ankle_roll: 0.0167, r_hip_yaw: -0.1248, r_hip_roll: -0.0771, r_hip_pitch: 0.7051, r_knee: 0.9374, r_ankle_pitch: 0.1818,
    r_ankle_roll: 0.0405}
- beat: 9.25
  pose: {head_pan: -0.0806, head_tilt: -0.0718, l_shoulder_pitch: 2.4793, l_shoulder_roll: 1.2319, l_elbow: 1.0847, r_shoulder_pitch: -2.0454, r_shoulder_roll: -1.4032, r_elbow: 0.9499, l_hip_yaw: -0.0842,
    l_hip_roll: -0.1034, l_hip_pitch: -0.2129, l_knee: 0.5273, l_ankle_pitch: 0.7139, l_ankle_roll: 0.0344, r_hip_yaw: -0.0836, r_hip_roll: -0.128, r_hip_pitch: 0.7541, r_knee: 0.938, r_ankle_pitch: 0.1577,
    r_ankle_roll: 0.0591}
- beat: 9.375
  pose: {head_pan: -0.0529, head_tilt: -0.0971, l_shoulder_pitch: 2.3929, l_shoulder_roll: 1.2998, l_elbow: 1.232, r_shoulder_pitch: -1.8944, r_shoulder_roll: -1.3715, r_elbow: 0.9462, l_hip_yaw: -0.0049,
    l_hip_roll: -0.172, l_hip_pitch: -0.2014, l_knee: 0.5084, l_ankle_pitch: 0.7063, l_ankle_roll: 0.0577, r_hip_yaw: -0.005, r_hip_roll: -0.2006, r_hip_pitch: 0.8174, r_knee: 0.9568, r_ankle_pitch: 0.136,
    r_ankle_roll: 0.0864}
- beat: 9.5
  pose: {head_pan: -0.0052, head_tilt: -0.1081, l_shoulder_pitch: 2.2888, l_shoulder_roll: 1.3003, l_elbow: 1.3546, r_shoulder_pitch: -1.7433, r_shoulder_roll: -1.2558, r_elbow: 1.0171, l_hip_yaw: 0.1107,
    l_hip_roll: -0.2563, l_hip_pitch: -0.1972, l_knee: 0.4855, l_ankle_pitch: 0.7039, l_ankle_roll: 0.0836, r_hip_yaw: 0.1094, r_hip_roll: -0.2959, r_hip_pitch: 0.8916, r_knee: 0.9754, r_ankle_pitch: 0.1055,
    r_ankle_roll: 0.1232}
- beat: 9.625
  pose: {head_pan: 0.0425, head_tilt: -0.0903, l_shoulder_pitch: 2.1508, l_shoulder_roll: 1.2204, l_elbow: 1.3958, r_shoulder_pitch: -1.5922, r_shoulder_roll: -1.1101, r_elbow: 1.148, l_hip_yaw: 0.2494,
    l_hip_roll: -0.3341, l_hip_pitch: -0.1895, l_knee: 0.4643, l_ankle_pitch: 0.7031, l_ankle_roll: 0.1025, r_hip_yaw: 0.246, r_hip_roll: -0.3928, r_hip_pitch: 0.9565, r_knee: 0.9565, r_ankle_pitch: 0.0507,
    r_ankle_roll: 0.1613}
- beat: 9.75
  pose: {head_pan: 0.0605, head_tilt: -0.064, l_shoulder_pitch: 2.0015, l_shoulder_roll: 1.1178, l_elbow: 1.3328, r_shoulder_pitch: -1.4412, r_shoulder_roll: -0.9653, r_elbow: 1.2918, l_hip_yaw: 0.3966,
    l_hip_roll: -0.3806, l_hip_pitch: -0.1782, l_knee: 0.4526, l_ankle_pitch: 0.7067, l_ankle_roll: 0.1069, r_hip_yaw: 0.3901, r_hip_roll: -0.4634, r_hip_pitch: 0.9925, r_knee: 0.8882, r_ankle_pitch: -0.0255,
    r_ankle_roll: 0.1899}
- beat: 9.875
  pose: {head_pan: 0.0405, head_tilt: -0.0546, l_shoulder_pitch: 1.8505, l_shoulder_roll: 1.038, l_elbow: 1.2048, r_shoulder_pitch: -1.2903, r_shoulder_roll: -0.8504, r_elbow: 1.4372, l_hip_yaw: 0.5395,
    l_hip_roll: -0.3917, l_hip_pitch: -0.1605, l_knee: 0.4699, l_ankle_pitch: 0.7258, l_ankle_roll: 0.1003, r_hip_yaw: 0.529, r_hip_roll: -0.4999, r_hip_pitch: 0.9992, r_knee: 0.7919, r_ankle_pitch: -0.1073,
    r_ankle_roll: 0.2089}
- beat: 10
  pose: {head_pan: 0.0062, head_tilt: -0.0723, l_shoulder_pitch: 1.6995, l_shoulder_roll: 0.972, l_elbow: 1.0702, r_shoulder_pitch: -1.1431, r_shoulder_roll: -0.8223, r_elbow: 1.5858, l_hip_yaw: 0.6498,
    l_hip_roll: -0.3689, l_hip_pitch: -0.1315, l_knee: 0.5256, l_ankle_pitch: 0.7626, l_ankle_roll: 0.0887, r_hip_yaw: 0.6354, r_hip_roll: -0.4964, r_hip_pitch: 0.9885, r_knee: 0.7021, r_ankle_pitch: -0.1747,
    r_ankle_roll: 0.2169}
- beat: 10.125
  pose: {head_pan: -0.0169, head_tilt: -0.1136, l_shoulder_pitch: 1.5484, l_shoulder_roll: 0.8948, l_elbow: 0.9953, r_shoulder_pitch: -1.0257, r_shoulder_roll: -0.9011, r_elbow: 1.7334, l_hip_yaw: 0.6818,
    l_hip_roll: -0.3024, l_hip_pitch: -0.0856, l_knee: 0.6104, l_ankle_pitch: 0.8063, l_ankle_roll: 0.0712, r_hip_yaw: 0.6663, r_hip_roll: -0.4313, r_hip_pitch: 0.977, r_knee: 0.6521, r_ankle_pitch: -0.2089,
    r_ankle_roll: 0.2009}
- beat: 10.25
  pose: {head_pan: -0.0384, head_tilt: -0.1807, l_shoulder_pitch: 1.3973, l_shoulder_roll: 0.8096, l_elbow: 1.0268, r_shoulder_pitch: -0.9927, r_shoulder_roll: -1.0335, r_elbow: 1.8584, l_hip_yaw: 0.6247,
    l_hip_roll: -0.2004, l_hip_pitch: -0.0178, l_knee: 0.7252, l_ankle_pitch: 0.8559, l_ankle_roll: 0.0506, r_hip_yaw: 0.6109, r_hip_roll: -0.3123, r_hip_pitch: 0.9782, r_knee: 0.6592, r_ankle_pitch: -0.2023,
    r_ankle_roll: 0.1634}
- beat: 10.375
  pose: {head_pan: -0.0662, head_tilt: -0.2558, l_shoulder_pitch: 1.2463, l_shoulder_roll: 0.7199, l_elbow: 1.1434, r_shoulder_pitch: -1.0667, r_shoulder_roll: -1.1662, r_elbow: 1.91, l_hip_yaw: 0.5048,
    l_hip_roll: -0.081, l_hip_pitch: 0.0731, l_knee: 0.8545, l_ankle_pitch: 0.9025, l_ankle_roll: 0.0272, r_hip_yaw: 0.4933, r_hip_roll: -0.1676, r_hip_pitch: 0.9844, r_knee: 0.6841, r_ankle_pitch: -0.1776,
    r_ankle_roll: 0.1148}
- beat: 10.5
  pose: {head_pan: -0.0795, head_tilt: -0.298, l_shoulder_pitch: 1.0952, l_shoulder_roll: 0.6261, l_elbow: 1.2873, r_shoulder_pitch: -1.2033, r_shoulder_roll: -1.2469, r_elbow: 1.8468, l_hip_yaw: 0.3644,
    l_hip_roll: 0.0457, l_hip_pitch: 0.1758, l_knee: 0.9554, l_ankle_pitch: 0.9223, l_ankle_roll: -0.0066, r_hip_yaw: 0.3545, r_hip_roll: -0.018, r_hip_pitch: 0.9688, r_knee: 0.6513, r_ankle_pitch: -0.1748,
    r_ankle_roll: 0.0581}
- beat: 10.625
  pose: {head_pan: -0.0572, head_tilt: -0.2932, l_shoulder_pitch: 0.9441, l_shoulder_roll: 0.5455, l_elbow: 1.4177, r_shoulder_pitch: -1.353, r_shoulder_roll: -1.2632, r_elbow: 1.7154, l_hip_yaw: 0.2473,
    l_hip_roll: 0.1723, l_hip_pitch: 0.2599, l_knee: 1.0036, l_ankle_pitch: 0.9136, l_ankle_roll: -0.0527, r_hip_yaw: 0.2384, r_hip_roll: 0.1237, r_hip_pitch: 0.924, r_knee: 0.5559, r_ankle_pitch: -0.1995,
    r_ankle_roll: -0.0031}
- beat: 10.75
  pose: {head_pan: -0.0111, head_tilt: -0.2614, l_shoulder_pitch: 0.793, l_shoulder_roll: 0.4971, l_elbow: 1.5097, r_shoulder_pitch: -1.504, r_shoulder_roll: -1.2622, r_elbow: 1.567, l_hip_yaw: 0.1837,
    l_hip_roll: 0.2754, l_hip_pitch: 0.3187, l_knee: 1.0239, l_ankle_pitch: 0.9011, l_ankle_roll: -0.0978, r_hip_yaw: 0.1749, r_hip_roll: 0.233, r_hip_pitch: 0.8823, r_knee: 0.4548, r_ankle_pitch: -0.2338,
    r_ankle_roll: -0.0544}
- beat: 10.875
  pose: {head_pan: 0.0314, head_tilt: -0.2297, l_shoulder_pitch: 0.642, l_shoulder_roll: 0.4868, l_elbow: 1.5499, r_shoulder_pitch: -1.655, r_shoulder_roll: -1.2562, r_elbow: 1.4213, l_hip_yaw: 0.1702,
    l_hip_roll: 0.3244, l_hip_pitch: 0.3591, l_knee: 1.0363, l_ankle_pitch: 0.8964, l_ankle_roll: -0.1226, r_hip_yaw: 0.1606, r_hip_roll: 0.2831, r_hip_pitch: 0.8707, r_knee: 0.393, r_ankle_pitch: -0.2613,
    r_ankle_roll: -0.0803}
- beat: 11
  pose: {head_pan: 0.0548, head_tilt: -0.2097, l_shoulder_pitch: 0.4909, l_shoulder_roll: 0.4871, l_elbow: 1.5267, r_shoulder_pitch: -1.8039, r_shoulder_roll: -1.2331, r_elbow: 1.3095, l_hip_yaw: 0.1779,
    l_hip_roll: 0.3146, l_hip_pitch: 0.3703, l_knee: 1.0294, l_ankle_pitch: 0.8912, l_ankle_roll: -0.121, r_hip_yaw: 0.1681, r_hip_roll: 0.2748, r_hip_pitch: 0.8776, r_knee: 0.3766, r_ankle_pitch: -0.2717,
    r_ankle_roll: -0.0801}
- beat: 11.125
  pose: {head_pan: 0.0658, head_tilt: -0.1812, l_shoulder_pitch: 0.3398, l_shoulder_roll: 0.4589, l_elbow: 1.4548, r_shoulder_pitch: -1.934, r_shoulder_roll: -1.2096, r_elbow: 1.2924, l_hip_yaw: 0.179,
    l_hip_roll: 0.2837, l_hip_pitch: 0.3481, l_knee: 0.9968, l_ankle_pitch: 0.8783, l_ankle_roll: -0.1088, r_hip_yaw: 0.17, r_hip_roll: 0.2466, r_hip_pitch: 0.876, r_knee: 0.3833, r_ankle_pitch: -0.2654,
    r_ankle_roll: -0.0707}
- beat: 11.25
  pose: {head_pan: 0.0628, head_tilt: -0.1191, l_shoulder_pitch: 0.1888, l_shoulder_roll: 0.3978, l_elbow: 1.4068, r_shoulder_pitch: -1.9995, r_shoulder_roll: -1.2127, r_elbow: 1.3762, l_hip_yaw: 0.1536,
    l_hip_roll: 0.26, l_hip_pitch: 0.3235, l_knee: 0.9595, l_ankle_pitch: 0.8591, l_ankle_roll: -0.098, r_hip_yaw: 0.1457, r_hip_roll: 0.2261, r_hip_pitch: 0.8667, r_knee: 0.3953, r_ankle_pitch: -0.2502,
    r_ankle_roll: -0.0632}
- beat: 11.375
  pose: {head_pan: 0.038, head_tilt: -0.0157, l_shoulder_pitch: 0.0377, l_shoulder_roll: 0.338, l_elbow: 1.4492, r_shoulder_pitch: -1.9609, r_shoulder_roll: -1.2293, r_elbow: 1.4977, l_hip_yaw: 0.0958,
    l_hip_roll: 0.2545, l_hip_pitch: 0.3294, l_knee: 0.9394, l_ankle_pitch: 0.8366, l_ankle_roll: -0.0933, r_hip_yaw: 0.0884, r_hip_roll: 0.2232, r_hip_pitch: 0.8621, r_knee: 0.4012, r_ankle_pitch: -0.2361,
    r_ankle_roll: -0.0612}
- beat: 11.5
  pose: {head_pan: -0.0048, head_tilt: 0.1, l_shoulder_pitch: -0.1133, l_shoulder_roll: 0.3422, l_elbow: 1.572, r_shoulder_pitch: -1.8388, r_shoulder_roll: -1.1983, r_elbow: 1.5663, l_hip_yaw: 0.016, l_hip_roll: 0.2633,
    l_hip_pitch: 0.3617, l_knee: 0.9313, l_ankle_pitch: 0.8106, l_ankle_roll: -0.0949, r_hip_yaw: 0.0083, r_hip_roll: 0.2328, r_hip_pitch: 0.8651, r_knee: 0.4014, r_ankle_pitch: -0.2246, r_ankle_roll: -0.0634}
- beat: 11.625
  pose: {head_pan: -0.0256, head_tilt: 0.1812, l_shoulder_pitch: -0.2618, l_shoulder_roll: 0.4273, l_elbow: 1.719, r_shoulder_pitch: -1.6919, r_shoulder_roll: -1.1069, r_elbow: 1.5519, l_hip_yaw: -0.0706,
    l_hip_roll: 0.27, l_hip_pitch: 0.3855, l_knee: 0.9102, l_ankle_pitch: 0.7779, l_ankle_roll: -0.097, r_hip_yaw: -0.0791, r_hip_roll: 0.2382, r_hip_pitch: 0.8662, r_knee: 0.4068, r_ankle_pitch: -0.2084,
    r_ankle_roll: -0.0641}
- beat: 11.75
  pose: {head_pan: 0.0034, head_tilt: 0.2076, l_shoulder_pitch: -0.3909, l_shoulder_roll: 0.5536, l_elbow: 1.8698, r_shoulder_pitch: -1.5411, r_shoulder_roll: -0.9774, r_elbow: 1.5405, l_hip_yaw: -0.1522,
    l_hip_roll: 0.255, l_hip_pitch: 0.3858, l_knee: 0.8653, l_ankle_pitch: 0.7374, l_ankle_roll: -0.0923, r_hip_yaw: -0.1613, r_hip_roll: 0.2214, r_hip_pitch: 0.8657, r_knee: 0.423, r_ankle_pitch: -0.187,
    r_ankle_roll: -0.0575}
- beat: 11.875
  pose: {head_pan: 0.0673, head_tilt: 0.1768, l_shoulder_pitch: -0.4539, l_shoulder_roll: 0.6627, l_elbow: 2.0199, r_shoulder_pitch: -1.3901, r_shoulder_roll: -0.8311, r_elbow: 1.5945, l_hip_yaw: -0.2178,
    l_hip_roll: 0.1988, l_hip_pitch: 0.3729, l_knee: 0.7988, l_ankle_pitch: 0.6882, l_ankle_roll: -0.0734, r_hip_yaw: -0.2272, r_hip_roll: 0.1646, r_hip_pitch: 0.8777, r_knee: 0.448, r_ankle_pitch: -0.169,
    r_ankle_roll: -0.0381}
- beat: 12
  pose: {head_pan: 0.1125, head_tilt: 0.1321, l_shoulder_pitch: -0.4023, l_shoulder_roll: 0.691, l_elbow: 2.1591, r_shoulder_pitch: -1.239, r_shoulder_roll: -0.6874, r_elbow: 1.6443, l_hip_yaw: -0.2642,
    l_hip_roll: 0.1087, l_hip_pitch: 0.3686, l_knee: 0.7258, l_ankle_pitch: 0.634, l_ankle_roll: -0.0426, r_hip_yaw: -0.2739, r_hip_roll: 0.0747, r_hip_pitch: 0.9122, r_knee: 0.4724, r_ankle_pitch: -0.1639,
    r_ankle_roll: -0.0073}
- beat: 12.125
  pose: {head_pan: 0.1095, head_tilt: 0.1323, l_shoulder_pitch: -0.2778, l_shoulder_roll: 0.6725, l_elbow: 2.2448, r_shoulder_pitch: -1.0879, r_shoulder_roll: -0.5742, r_elbow: 1.6353, l_hip_yaw: -0.2885,
    l_hip_roll: 0.0238, l_hip_pitch: 0.3814, l_knee: 0.6716, l_ankle_pitch: 0.5902, l_ankle_roll: -0.0137, r_hip_yaw: -0.2991, r_hip_roll: -0.0105, r_hip_pitch: 0.9564, r_knee: 0.4826, r_ankle_pitch: -0.1738,
    r_ankle_roll: 0.0221}
- beat: 12.25
  pose: {head_pan: 0.0897, head_tilt: 0.1574, l_shoulder_pitch: -0.1361, l_shoulder_roll: 0.7022, l_elbow: 2.2293, r_shoulder_pitch: -0.9369, r_shoulder_roll: -0.5077, r_elbow: 1.6431, l_hip_yaw: -0.2767,
    l_hip_roll: -0.0449, l_hip_pitch: 0.4153, l_knee: 0.6536, l_ankle_pitch: 0.5686, l_ankle_roll: 0.0088, r_hip_yaw: -0.2881, r_hip_roll: -0.0781, r_hip_pitch: 1.0043, r_knee: 0.4677, r_ankle_pitch: -0.2054,
    r_ankle_roll: 0.0438}
- beat: 12.375
  pose: {head_pan: 0.0871, head_tilt: 0.1688, l_shoulder_pitch: -0.0135, l_shoulder_roll: 0.8088, l_elbow: 2.122, r_shoulder_pitch: -0.7858, r_shoulder_roll: -0.4546, r_elbow: 1.7222, l_hip_yaw: -0.2275,
    l_hip_roll: -0.1027, l_hip_pitch: 0.4561, l_knee: 0.667, l_ankle_pitch: 0.5705, l_ankle_roll: 0.0264, r_hip_yaw: -0.2389, r_hip_roll: -0.133, r_hip_pitch: 1.0483, r_knee: 0.4363, r_ankle_pitch: -0.251,
    r_ankle_roll: 0.0588}
- beat: 12.5
  pose: {head_pan: 0.1039, head_tilt: 0.1526, l_shoulder_pitch: 0.0721, l_shoulder_roll: 0.9525, l_elbow: 1.9769, r_shoulder_pitch: -0.6347, r_shoulder_roll: -0.3973, r_elbow: 1.8144, l_hip_yaw: -0.1548,
    l_hip_roll: -0.1524, l_hip_pitch: 0.462, l_knee: 0.6854, l_ankle_pitch: 0.5893, l_ankle_roll: 0.0408, r_hip_yaw: -0.1656, r_hip_roll: -0.1804, r_hip_pitch: 1.0702, r_knee: 0.4211, r_ankle_pitch: -0.2813,
    r_ankle_roll: 0.0708}
- beat: 12.625
  pose: {head_pan: 0.1107, head_tilt: 0.1088, l_shoulder_pitch: 0.1486, l_shoulder_roll: 1.0924, l_elbow: 1.8263, r_shoulder_pitch: -0.4837, r_shoulder_roll: -0.3917, r_elbow: 1.8558, l_hip_yaw: -0.0654,
    l_hip_roll: -0.1928, l_hip_pitch: 0.4058, l_knee: 0.6901, l_ankle_pitch: 0.6191, l_ankle_roll: 0.0528, r_hip_yaw: -0.0752, r_hip_roll: -0.2204, r_hip_pitch: 1.0622, r_knee: 0.4496, r_ankle_pitch: -0.2759,
    r_ankle_roll: 0.0821}
- beat: 12.75
  pose: {head_pan: 0.0888, head_tilt: 0.0443, l_shoulder_pitch: 0.1937, l_shoulder_roll: 1.186, l_elbow: 1.6753, r_shoulder_pitch: -0.3326, r_shoulder_roll: -0.4219, r_elbow: 1.8921, l_hip_yaw: 0.0291,
    l_hip_roll: -0.2185, l_hip_pitch: 0.2991, l_knee: 0.6772, l_ankle_pitch: 0.6521, l_ankle_roll: 0.0601, r_hip_yaw: 0.0208, r_hip_roll: -0.2476, r_hip_pitch: 1.0325, r_knee: 0.5196, r_ankle_pitch: -0.237,
    r_ankle_roll: 0.0905}
- beat: 12.875
  pose: {head_pan: 0.0478, head_tilt: -0.0121, l_shoulder_pitch: 0.1509, l_shoulder_roll: 1.1796, l_elbow: 1.5242, r_shoulder_pitch: -0.1815, r_shoulder_roll: -0.4115, r_elbow: 1.985, l_hip_yaw: 0.1025,
    l_hip_roll: -0.2298, l_hip_pitch: 0.1869, l_knee: 0.6438, l_ankle_pitch: 0.6707, l_ankle_roll: 0.0622, r_hip_yaw: 0.0955, r_hip_roll: -0.2614, r_hip_pitch: 0.9966, r_knee: 0.5889, r_ankle_pitch: -0.1922,
    r_ankle_roll: 0.0945}
- beat: 13
  pose: {head_pan: 0.007, head_tilt: -0.0266, l_shoulder_pitch: 0.0275, l_shoulder_roll: 1.0708, l_elbow: 1.3739, r_shoulder_pitch: -0.0306, r_shoulder_roll: -0.3363, r_elbow: 2.114, l_hip_yaw: 0.1288,
    l_hip_roll: -0.2201, l_hip_pitch: 0.1278, l_knee: 0.6124, l_ankle_pitch: 0.6701, l_ankle_roll: 0.0571, r_hip_yaw: 0.1227, r_hip_roll: -0.2519, r_hip_pitch: 0.9668, r_knee: 0.6053, r_ankle_pitch: -0.1745,
    r_ankle_roll: 0.0895}
- beat: 13.125
  pose: {head_pan: -0.0154, head_tilt: -0.0099, l_shoulder_pitch: -0.1194, l_shoulder_roll: 0.9294, l_elbow: 1.2331, r_shoulder_pitch: 0.1179, r_shoulder_roll: -0.285, r_elbow: 2.204, l_hip_yaw: 0.1114,
    l_hip_roll: -0.1758, l_hip_pitch: 0.1329, l_knee: 0.6192, l_ankle_pitch: 0.6711, l_ankle_roll: 0.0419, r_hip_yaw: 0.106, r_hip_roll: -0.2044, r_hip_pitch: 0.943, r_knee: 0.5784, r_ankle_pitch: -0.1788,
    r_ankle_roll: 0.0709}
- beat: 13.25
  pose: {head_pan: -0.0096, head_tilt: 0.0318, l_shoulder_pitch: -0.2698, l_shoulder_roll: 0.8018, l_elbow: 1.1385, r_shoulder_pitch: 0.246, r_shoulder_roll: -0.326, r_elbow: 2.2036, l_hip_yaw: 0.0623,
    l_hip_roll: -0.093, l_hip_pitch: 0.1826, l_knee: 0.6675, l_ankle_pitch: 0.6826, l_ankle_roll: 0.016, r_hip_yaw: 0.0575, r_hip_roll: -0.1171, r_hip_pitch: 0.9187, r_knee: 0.5283, r_ankle_pitch: -0.192,
    r_ankle_roll: 0.0405}
- beat: 13.375
  pose: {head_pan: 0.0289, head_tilt: 0.0911, l_shoulder_pitch: -0.4156, l_shoulder_roll: 0.7423, l_elbow: 1.1437, r_shoulder_pitch: 0.3054, r_shoulder_roll: -0.445, r_elbow: 2.1191, l_hip_yaw: -0.0164,
    l_hip_roll: 0.0242, l_hip_pitch: 0.2567, l_knee: 0.7401, l_ankle_pitch: 0.6992, l_ankle_roll: -0.0201, r_hip_yaw: -0.0214, r_hip_roll: 0.0018, r_hip_pitch: 0.8893, r_knee: 0.4698, r_ankle_pitch: -0.2039,
    r_ankle_roll: 0.0028}
- beat: 13.5
  pose: {head_pan: 0.0977, head_tilt: 0.13, l_shoulder_pitch: -0.525, l_shoulder_roll: 0.7984, l_elbow: 1.2521, r_shoulder_pitch: 0.2458, r_shoulder_roll: -0.5768, r_elbow: 1.9897, l_hip_yaw: -0.1171, l_hip_roll: 0.1526,
    l_hip_pitch: 0.3279, l_knee: 0.8056, l_ankle_pitch: 0.7084, l_ankle_roll: -0.0628, r_hip_yaw: -0.1237, r_hip_roll: 0.1254, r_hip_pitch: 0.8598, r_knee: 0.4275, r_ankle_pitch: -0.2027, r_ankle_roll: -0.0349}
- beat: 13.625
  pose: {head_pan: 0.1515, head_tilt: 0.1227, l_shoulder_pitch: -0.5426, l_shoulder_roll: 0.8966, l_elbow: 1.396, r_shoulder_pitch: 0.1176, r_shoulder_roll: -0.6522, r_elbow: 1.8441, l_hip_yaw: -0.1982,
    l_hip_roll: 0.2478, l_hip_pitch: 0.3684, l_knee: 0.8438, l_ankle_pitch: 0.7108, l_ankle_roll: -0.0991, r_hip_yaw: -0.2069, r_hip_roll: 0.2127, r_hip_pitch: 0.8396, r_knee: 0.4171, r_ankle_pitch: -0.1891,
    r_ankle_roll: -0.063}
- beat: 13.75
  pose: {head_pan: 0.1405, head_tilt: 0.0924, l_shoulder_pitch: -0.458, l_shoulder_roll: 0.9361, l_elbow: 1.5465, r_shoulder_pitch: -0.0308, r_shoulder_roll: -0.6268, r_elbow: 1.6937, l_hip_yaw: -0.2296,
    l_hip_roll: 0.2943, l_hip_pitch: 0.3658, l_knee: 0.8578, l_ankle_pitch: 0.7174, l_ankle_roll: -0.1188, r_hip_yaw: -0.2392, r_hip_roll: 0.2541, r_hip_pitch: 0.8225, r_knee: 0.4281, r_ankle_pitch: -0.1715,
    r_ankle_roll: -0.0775}
- beat: 13.875
  pose: {head_pan: 0.0663, head_tilt: 0.0723, l_shoulder_pitch: -0.3193, l_shoulder_roll: 0.8685, l_elbow: 1.6975, r_shoulder_pitch: -0.1811, r_shoulder_roll: -0.53, r_elbow: 1.5428, l_hip_yaw: -0.2059,
    l_hip_roll: 0.3187, l_hip_pitch: 0.3405, l_knee: 0.8713, l_ankle_pitch: 0.7396, l_ankle_roll: -0.1277, r_hip_yaw: -0.2149, r_hip_roll: 0.2774, r_hip_pitch: 0.8035, r_knee: 0.4344, r_ankle_pitch: -0.1629,
    r_ankle_roll: -0.0855}
- beat: 14
  pose: {head_pan: -0.0092, head_tilt: 0.0902, l_shoulder_pitch: -0.1691, l_shoulder_roll: 0.734, l_elbow: 1.8468, r_shoulder_pitch: -0.323, r_shoulder_roll: -0.4581, r_elbow: 1.3954, l_hip_yaw: -0.137,
    l_hip_roll: 0.3344, l_hip_pitch: 0.3575, l_knee: 0.9113, l_ankle_pitch: 0.7724, l_ankle_roll: -0.1316, r_hip_yaw: -0.146, r_hip_roll: 0.2948, r_hip_pitch: 0.8124, r_knee: 0.4088, r_ankle_pitch: -0.1878,
    r_ankle_roll: -0.0911}
- beat: 14.125
  pose: {head_pan: -0.051, head_tilt: 0.1349, l_shoulder_pitch: -0.0181, l_shoulder_roll: 0.5946, l_elbow: 1.9805, r_shoulder_pitch: -0.4284, r_shoulder_roll: -0.4593, r_elbow: 1.2746, l_hip_yaw: -0.0528,
    l_hip_roll: 0.3105, l_hip_pitch: 0.4387, l_knee: 0.9682, l_ankle_pitch: 0.7964, l_ankle_roll: -0.1207, r_hip_yaw: -0.0623, r_hip_roll: 0.2756, r_hip_pitch: 0.8681, r_knee: 0.3551, r_ankle_pitch: -0.2488,
    r_ankle_roll: -0.0845}
- beat: 14.25
  pose: {head_pan: -0.0743, head_tilt: 0.1702, l_shoulder_pitch: 0.133, l_shoulder_roll: 0.4981, l_elbow: 2.0568, r_shoulder_pitch: -0.4818, r_shoulder_roll: -0.5149, r_elbow: 1.2327, l_hip_yaw: 0.0156,
    l_hip_roll: 0.2377, l_hip_pitch: 0.5423, l_knee: 1.0195, l_ankle_pitch: 0.8055, l_ankle_roll: -0.0922, r_hip_yaw: 0.0059, r_hip_roll: 0.209, r_hip_pitch: 0.9522, r_knee: 0.3097, r_ankle_pitch: -0.3163,
    r_ankle_roll: -0.0619}
- beat: 14.375
  pose: {head_pan: -0.0874, head_tilt: 0.1754, l_shoulder_pitch: 0.2841, l_shoulder_roll: 0.5012, l_elbow: 2.0296, r_shoulder_pitch: -0.5317, r_shoulder_roll: -0.6096, r_elbow: 1.3007, l_hip_yaw: 0.048,
    l_hip_roll: 0.128, l_hip_pitch: 0.6035, l_knee: 1.0315, l_ankle_pitch: 0.7966, l_ankle_roll: -0.0512, r_hip_yaw: 0.039, r_hip_roll: 0.1044, r_hip_pitch: 1.0288, r_knee: 0.3056, r_ankle_pitch: -0.3557,
    r_ankle_roll: -0.026}
- beat: 14.5
  pose: {head_pan: -0.0671, head_tilt: 0.1514, l_shoulder_pitch: 0.4348, l_shoulder_roll: 0.5977, l_elbow: 1.9131, r_shoulder_pitch: -0.6267, r_shoulder_roll: -0.7343, r_elbow: 1.4353, l_hip_yaw: 0.0528,
    l_hip_roll: 0.0006, l_hip_pitch: 0.5811, l_knee: 0.9744, l_ankle_pitch: 0.7656, l_ankle_roll: -0.0048, r_hip_yaw: 0.0444, r_hip_roll: -0.0208, r_hip_pitch: 1.0629, r_knee: 0.3295, r_ankle_pitch: -0.3611,
    r_ankle_roll: 0.0182}
- beat: 14.625
  pose: {head_pan: -0.016, head_tilt: 0.1123, l_shoulder_pitch: 0.58, l_shoulder_roll: 0.6847, l_elbow: 1.7678, r_shoulder_pitch: -0.7007, r_shoulder_roll: -0.8347, r_elbow: 1.5797, l_hip_yaw: 0.0532, l_hip_roll: -0.107,
    l_hip_pitch: 0.5111, l_knee: 0.8857, l_ankle_pitch: 0.7283, l_ankle_roll: 0.0334, r_hip_yaw: 0.0448, r_hip_roll: -0.1295, r_hip_pitch: 1.0618, r_knee: 0.3579, r_ankle_pitch: -0.3492, r_ankle_roll: 0.0574}
- beat: 14.75
  pose: {head_pan: 0.0276, head_tilt: 0.0746, l_shoulder_pitch: 0.6946, l_shoulder_roll: 0.6833, l_elbow: 1.6171, r_shoulder_pitch: -0.6799, r_shoulder_roll: -0.8486, r_elbow: 1.6995, l_hip_yaw: 0.048,
    l_hip_roll: -0.1683, l_hip_pitch: 0.4353, l_knee: 0.8058, l_ankle_pitch: 0.6968, l_ankle_roll: 0.0543, r_hip_yaw: 0.0396, r_hip_roll: -0.1927, r_hip_pitch: 1.0433, r_knee: 0.389, r_ankle_pitch: -0.3265,
    r_ankle_roll: 0.08}
- beat: 14.875
  pose: {head_pan: 0.0325, head_tilt: 0.051, l_shoulder_pitch: 0.7257, l_shoulder_roll: 0.59, l_elbow: 1.466, r_shoulder_pitch: -0.5673, r_shoulder_roll: -0.7618, r_elbow: 1.7437, l_hip_yaw: 0.0126, l_hip_roll: -0.1823,
    l_hip_pitch: 0.3827, l_knee: 0.7459, l_ankle_pitch: 0.6663, l_ankle_roll: 0.058, r_hip_yaw: 0.0045, r_hip_roll: -0.2076, r_hip_pitch: 1.0217, r_knee: 0.4203, r_ankle_pitch: -0.2967, r_ankle_roll: 0.0846}
- beat: 15
  pose: {head_pan: 0.0146, head_tilt: 0.0503, l_shoulder_pitch: 0.6466, l_shoulder_roll: 0.4819, l_elbow: 1.315, r_shoulder_pitch: -0.421, r_shoulder_roll: -0.6339, r_elbow: 1.6889, l_hip_yaw: -0.0616,
    l_hip_roll: -0.1513, l_hip_pitch: 0.3868, l_knee: 0.7231, l_ankle_pitch: 0.638, l_ankle_roll: 0.0459, r_hip_yaw: -0.0696, r_hip_roll: -0.1764, r_hip_pitch: 1.0104, r_knee: 0.4304, r_ankle_pitch: -0.277,
    r_ankle_roll: 0.0722}
- beat: 15.125
  pose: {head_pan: 0.0166, head_tilt: 0.0663, l_shoulder_pitch: 0.5133, l_shoulder_roll: 0.4202, l_elbow: 1.1646, r_shoulder_pitch: -0.2703, r_shoulder_roll: -0.5246, r_elbow: 1.6258, l_hip_yaw: -0.1397,
    l_hip_roll: -0.0837, l_hip_pitch: 0.4448, l_knee: 0.7466, l_ankle_pitch: 0.6236, l_ankle_roll: 0.0204, r_hip_yaw: -0.1482, r_hip_roll: -0.1089, r_hip_pitch: 1.0127, r_knee: 0.4131, r_ankle_pitch: -0.277,
    r_ankle_roll: 0.047}
- beat: 15.25
  pose: {head_pan: 0.0504, head_tilt: 0.0749, l_shoulder_pitch: 0.3695, l_shoulder_roll: 0.4203, l_elbow: 1.0214, r_shoulder_pitch: -0.1193, r_shoulder_roll: -0.4549, r_elbow: 1.643, l_hip_yaw: -0.1927,
    l_hip_roll: -0.0016, l_hip_pitch: 0.5274, l_knee: 0.7998, l_ankle_pitch: 0.6249, l_ankle_roll: -0.011, r_hip_yaw: -0.2024, r_hip_roll: -0.0278, r_hip_pitch: 1.0268, r_knee: 0.3836, r_ankle_pitch: -0.2906,
    r_ankle_roll: 0.017}
- beat: 15.375
  pose: {head_pan: 0.0868, head_tilt: 0.0556, l_shoulder_pitch: 0.2294, l_shoulder_roll: 0.4825, l_elbow: 0.9136, r_shoulder_pitch: 0.0317, r_shoulder_roll: -0.4428, r_elbow: 1.7282, l_hip_yaw: -0.2025,
    l_hip_roll: 0.0772, l_hip_pitch: 0.6008, l_knee: 0.8672, l_ankle_pitch: 0.6444, l_ankle_roll: -0.0415, r_hip_yaw: -0.2133, r_hip_roll: 0.0502, r_hip_pitch: 1.0413, r_knee: 0.3569, r_ankle_pitch: -0.3071,
    r_ankle_roll: -0.0125}
- beat: 15.5
  pose: {head_pan: 0.0991, head_tilt: 0.0252, l_shoulder_pitch: 0.0868, l_shoulder_roll: 0.5739, l_elbow: 0.8996, r_shoulder_pitch: 0.1807, r_shoulder_roll: -0.5131, r_elbow: 1.7814, l_hip_yaw: -0.1878,
    l_hip_roll: 0.1465, l_hip_pitch: 0.6365, l_knee: 0.9259, l_ankle_pitch: 0.6732, l_ankle_roll: -0.0676, r_hip_yaw: -0.1991, r_hip_roll: 0.1186, r_hip_pitch: 1.0383, r_knee: 0.343, r_ankle_pitch: -0.3131,
    r_ankle_roll: -0.0376}
- beat: 15.625
  pose: {head_pan: 0.0954, head_tilt: 0.005, l_shoulder_pitch: -0.061, l_shoulder_roll: 0.6283, l_elbow: 0.9829, r_shoulder_pitch: 0.3134, r_shoulder_roll: -0.6387, r_elbow: 1.7725, l_hip_yaw: -0.1885,
    l_hip_roll: 0.2109, l_hip_pitch: 0.6259, l_knee: 0.9534, l_ankle_pitch: 0.6943, l_ankle_roll: -0.0907, r_hip_yaw: -0.2005, r_hip_roll: 0.1797, r_hip_pitch: 1.0086, r_knee: 0.3463, r_ankle_pitch: -0.2979,
    r_ankle_roll: -0.0574}
- beat: 15.75
  pose: {head_pan: 0.0847, head_tilt: -0.0102, l_shoulder_pitch: -0.2071, l_shoulder_roll: 0.602, l_elbow: 1.1183, r_shoulder_pitch: 0.3972, r_shoulder_roll: -0.7772, r_elbow: 1.7151, l_hip_yaw: -0.2149,
    l_hip_roll: 0.2605, l_hip_pitch: 0.5692, l_knee: 0.9439, l_ankle_pitch: 0.703, l_ankle_roll: -0.1066, r_hip_yaw: -0.2274, r_hip_roll: 0.2241, r_hip_pitch: 0.9548, r_knee: 0.369, r_ankle_pitch: -0.2605,
    r_ankle_roll: -0.0682}
- beat: 15.875
  pose: {head_pan: 0.0682, head_tilt: -0.0311, l_shoulder_pitch: -0.3295, l_shoulder_roll: 0.5022, l_elbow: 1.2607, r_shoulder_pitch: 0.4233, r_shoulder_roll: -0.8831, r_elbow: 1.6136, l_hip_yaw: -0.2508,
    l_hip_roll: 0.2717, l_hip_pitch: 0.4798, l_knee: 0.9069, l_ankle_pitch: 0.7033, l_ankle_roll: -0.1069, r_hip_yaw: -0.2625, r_hip_roll: 0.2314, r_hip_pitch: 0.8943, r_knee: 0.4109, r_ankle_pitch: -0.2101,
    r_ankle_roll: -0.0649}
- beat: 16
  pose: {head_pan: 0.05, head_tilt: -0.0578, l_shoulder_pitch: -0.3915, l_shoulder_roll: 0.3982, l_elbow: 1.3725, r_shoulder_pitch: 0.4452, r_shoulder_roll: -0.9183, r_elbow: 1.5108, l_hip_yaw: -0.2747,
    l_hip_roll: 0.2492, l_hip_pitch: 0.3937, l_knee: 0.8692, l_ankle_pitch: 0.7032, l_ankle_roll: -0.0953, r_hip_yaw: -0.2845, r_hip_roll: 0.208, r_hip_pitch: 0.8501, r_knee: 0.4609, r_ankle_pitch: -0.1637,
    r_ankle_roll: -0.053}
