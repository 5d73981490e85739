# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_057_060
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 57-60, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0485, head_tilt: -0.0341, l_shoulder_pitch: 2.3907, l_shoulder_roll: 0.9826, l_elbow: 0.8002, r_shoulder_pitch: 0.2763, r_shoulder_roll: -0.336, r_elbow: 0.9401, l_hip_yaw: 0.1727,
    l_hip_roll: -0.2509, l_hip_pitch: -0.014, l_knee: 0.547, l_ankle_pitch: 0.5568, l_ankle_roll: 0.1072, r_hip_yaw: 0.1723, r_hip_roll: -0.163, r_hip_pitch: 0.6887, r_knee: 0.9179, r_ankle_pitch: 0.2251,
    r_ankle_roll: 0.0192}
- beat: 0.125
  pose: {head_pan: 0.0856, head_tilt: -0.0616, l_shoulder_pitch: 2.5161, l_shoulder_roll: 0.9499, l_elbow: 0.9496, r_shoulder_pitch: 0.1284, r_shoulder_roll: -0.3584, r_elbow: 0.9275, l_hip_yaw: 0.1284,
    l_hip_roll: -0.2273, l_hip_pitch: -0.0029, l_knee: 0.5524, l_ankle_pitch: 0.5566, l_ankle_roll: 0.1005, r_hip_yaw: 0.1286, r_hip_roll: -0.1358, r_hip_pitch: 0.6725, r_knee: 0.9025, r_ankle_pitch: 0.2313,
    r_ankle_roll: 0.009}
- beat: 0.25
  pose: {head_pan: 0.1011, head_tilt: -0.0953, l_shoulder_pitch: 2.6253, l_shoulder_roll: 0.9187, l_elbow: 1.0865, r_shoulder_pitch: -0.0129, r_shoulder_roll: -0.3781, r_elbow: 1.018, l_hip_yaw: 0.075,
    l_hip_roll: -0.1976, l_hip_pitch: 0.0195, l_knee: 0.5617, l_ankle_pitch: 0.5537, l_ankle_roll: 0.0917, r_hip_yaw: 0.0761, r_hip_roll: -0.1029, r_hip_pitch: 0.6557, r_knee: 0.8741, r_ankle_pitch: 0.2298,
    r_ankle_roll: -0.0029}
- beat: 0.375
  pose: {head_pan: 0.096, head_tilt: -0.1229, l_shoulder_pitch: 2.6565, l_shoulder_roll: 0.8996, l_elbow: 1.1619, r_shoulder_pitch: -0.142, r_shoulder_roll: -0.4388, r_elbow: 1.157, l_hip_yaw: 0.0275, l_hip_roll: -0.1679,
    l_hip_pitch: 0.0451, l_knee: 0.5735, l_ankle_pitch: 0.5504, l_ankle_roll: 0.0832, r_hip_yaw: 0.0297, r_hip_roll: -0.0712, r_hip_pitch: 0.6406, r_knee: 0.841, r_ankle_pitch: 0.222, r_ankle_roll: -0.0135}
- beat: 0.5
  pose: {head_pan: 0.081, head_tilt: -0.1455, l_shoulder_pitch: 2.6022, l_shoulder_roll: 0.8948, l_elbow: 1.1308, r_shoulder_pitch: -0.2396, r_shoulder_roll: -0.551, r_elbow: 1.3066, l_hip_yaw: -0.0005,
    l_hip_roll: -0.1472, l_hip_pitch: 0.0695, l_knee: 0.5842, l_ankle_pitch: 0.5465, l_ankle_roll: 0.0776, r_hip_yaw: 0.0026, r_hip_roll: -0.0496, r_hip_pitch: 0.634, r_knee: 0.8111, r_ankle_pitch: 0.2086,
    r_ankle_roll: -0.02}
- beat: 0.625
  pose: {head_pan: 0.0614, head_tilt: -0.1668, l_shoulder_pitch: 2.5131, l_shoulder_roll: 0.9367, l_elbow: 1.0141, r_shoulder_pitch: -0.2685, r_shoulder_roll: -0.6889, r_elbow: 1.4577, l_hip_yaw: -0.0033,
    l_hip_roll: -0.1371, l_hip_pitch: 0.0913, l_knee: 0.5917, l_ankle_pitch: 0.5426, l_ankle_roll: 0.0746, r_hip_yaw: 0.0009, r_hip_roll: -0.0394, r_hip_pitch: 0.6387, r_knee: 0.7868, r_ankle_pitch: 0.19,
    r_ankle_roll: -0.0232}
- beat: 0.75
  pose: {head_pan: 0.0362, head_tilt: -0.185, l_shoulder_pitch: 2.4348, l_shoulder_roll: 1.0424, l_elbow: 0.867, r_shoulder_pitch: -0.2015, r_shoulder_roll: -0.8151, r_elbow: 1.6087, l_hip_yaw: 0.0135,
    l_hip_roll: -0.1306, l_hip_pitch: 0.1083, l_knee: 0.598, l_ankle_pitch: 0.5414, l_ankle_roll: 0.0714, r_hip_yaw: 0.0185, r_hip_roll: -0.0329, r_hip_pitch: 0.6482, r_knee: 0.7661, r_ankle_pitch: 0.1692,
    r_ankle_roll: -0.0264}
- beat: 0.875
  pose: {head_pan: 0.0099, head_tilt: -0.199, l_shoulder_pitch: 2.342, l_shoulder_roll: 1.1581, l_elbow: 0.7166, r_shoulder_pitch: -0.0733, r_shoulder_roll: -0.899, r_elbow: 1.7598, l_hip_yaw: 0.0288, l_hip_roll: -0.1188,
    l_hip_pitch: 0.1229, l_knee: 0.6074, l_ankle_pitch: 0.543, l_ankle_roll: 0.0658, r_hip_yaw: 0.0345, r_hip_roll: -0.021, r_hip_pitch: 0.6526, r_knee: 0.7446, r_ankle_pitch: 0.1501, r_ankle_roll: -0.0321}
- beat: 1
  pose: {head_pan: -0.0058, head_tilt: -0.2098, l_shoulder_pitch: 2.2141, l_shoulder_roll: 1.208, l_elbow: 0.5711, r_shoulder_pitch: 0.0743, r_shoulder_roll: -0.9496, r_elbow: 1.91, l_hip_yaw: 0.0293, l_hip_roll: -0.0986,
    l_hip_pitch: 0.1395, l_knee: 0.6229, l_ankle_pitch: 0.5459, l_ankle_roll: 0.0576, r_hip_yaw: 0.0354, r_hip_roll: -0.0006, r_hip_pitch: 0.6484, r_knee: 0.7193, r_ankle_pitch: 0.1331, r_ankle_roll: -0.0406}
- beat: 1.125
  pose: {head_pan: -0.005, head_tilt: -0.2174, l_shoulder_pitch: 2.0671, l_shoulder_roll: 1.1532, l_elbow: 0.4495, r_shoulder_pitch: 0.224, r_shoulder_roll: -1.0141, r_elbow: 2.0528, l_hip_yaw: 0.0177,
    l_hip_roll: -0.0695, l_hip_pitch: 0.1609, l_knee: 0.6469, l_ankle_pitch: 0.5507, l_ankle_roll: 0.0473, r_hip_yaw: 0.024, r_hip_roll: 0.0287, r_hip_pitch: 0.6371, r_knee: 0.6879, r_ankle_pitch: 0.1154,
    r_ankle_roll: -0.0511}
- beat: 1.25
  pose: {head_pan: 0.0074, head_tilt: -0.221, l_shoulder_pitch: 1.9163, l_shoulder_roll: 1.0243, l_elbow: 0.3883, r_shoulder_pitch: 0.3613, r_shoulder_roll: -1.1281, r_elbow: 2.1536, l_hip_yaw: 0.0029,
    l_hip_roll: -0.0315, l_hip_pitch: 0.1907, l_knee: 0.6811, l_ankle_pitch: 0.559, l_ankle_roll: 0.0351, r_hip_yaw: 0.0097, r_hip_roll: 0.0666, r_hip_pitch: 0.6241, r_knee: 0.6491, r_ankle_pitch: 0.0937,
    r_ankle_roll: -0.0632}
- beat: 1.375
  pose: {head_pan: 0.0178, head_tilt: -0.2259, l_shoulder_pitch: 1.7652, l_shoulder_roll: 0.8761, l_elbow: 0.3855, r_shoulder_pitch: 0.4415, r_shoulder_roll: -1.2637, r_elbow: 2.1555, l_hip_yaw: -0.014,
    l_hip_roll: 0.0123, l_hip_pitch: 0.2285, l_knee: 0.7236, l_ankle_pitch: 0.5701, l_ankle_roll: 0.0217, r_hip_yaw: -0.0067, r_hip_roll: 0.1097, r_hip_pitch: 0.6131, r_knee: 0.6077, r_ankle_pitch: 0.0702,
    r_ankle_roll: -0.0759}
- beat: 1.5
  pose: {head_pan: 0.0163, head_tilt: -0.2371, l_shoulder_pitch: 1.6142, l_shoulder_roll: 0.7254, l_elbow: 0.4128, r_shoulder_pitch: 0.4379, r_shoulder_roll: -1.378, r_elbow: 2.061, l_hip_yaw: -0.0332,
    l_hip_roll: 0.0573, l_hip_pitch: 0.2706, l_knee: 0.7698, l_ankle_pitch: 0.5824, l_ankle_roll: 0.0085, r_hip_yaw: -0.0251, r_hip_roll: 0.1533, r_hip_pitch: 0.6053, r_knee: 0.5697, r_ankle_pitch: 0.0484,
    r_ankle_roll: -0.0879}
- beat: 1.625
  pose: {head_pan: -0.0008, head_tilt: -0.2496, l_shoulder_pitch: 1.4631, l_shoulder_roll: 0.5762, l_elbow: 0.4593, r_shoulder_pitch: 0.4186, r_shoulder_roll: -1.4307, r_elbow: 1.9202, l_hip_yaw: -0.0454,
    l_hip_roll: 0.0947, l_hip_pitch: 0.3132, l_knee: 0.8132, l_ankle_pitch: 0.5935, l_ankle_roll: -0.0016, r_hip_yaw: -0.0364, r_hip_roll: 0.1893, r_hip_pitch: 0.6053, r_knee: 0.5381, r_ankle_pitch: 0.0276,
    r_ankle_roll: -0.0966}
- beat: 1.75
  pose: {head_pan: -0.0316, head_tilt: -0.2565, l_shoulder_pitch: 1.312, l_shoulder_roll: 0.4418, l_elbow: 0.5089, r_shoulder_pitch: 0.4844, r_shoulder_roll: -1.3907, r_elbow: 1.7726, l_hip_yaw: -0.0404,
    l_hip_roll: 0.1085, l_hip_pitch: 0.3479, l_knee: 0.8398, l_ankle_pitch: 0.5985, l_ankle_roll: -0.0029, r_hip_yaw: -0.0301, r_hip_roll: 0.2025, r_hip_pitch: 0.6176, r_knee: 0.5173, r_ankle_pitch: 0.008,
    r_ankle_roll: -0.0975}
- beat: 1.875
  pose: {head_pan: -0.0673, head_tilt: -0.2588, l_shoulder_pitch: 1.161, l_shoulder_roll: 0.3552, l_elbow: 0.5259, r_shoulder_pitch: 0.6148, r_shoulder_roll: -1.2924, r_elbow: 1.6474, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0942, l_hip_pitch: 0.3663, l_knee: 0.8414, l_ankle_pitch: 0.5946, l_ankle_roll: 0.0053, r_hip_yaw: -0.0113, r_hip_roll: 0.1889, r_hip_pitch: 0.6375, r_knee: 0.5097, r_ankle_pitch: -0.0068,
    r_ankle_roll: -0.0902}
- beat: 2
  pose: {head_pan: -0.0977, head_tilt: -0.2603, l_shoulder_pitch: 1.0099, l_shoulder_roll: 0.3323, l_elbow: 0.5011, r_shoulder_pitch: 0.7631, r_shoulder_roll: -1.2021, r_elbow: 1.5936, l_hip_yaw: -0.0009,
    l_hip_roll: 0.0646, l_hip_pitch: 0.371, l_knee: 0.8254, l_ankle_pitch: 0.5853, l_ankle_roll: 0.0171, r_hip_yaw: 0.0118, r_hip_roll: 0.1604, r_hip_pitch: 0.659, r_knee: 0.5111, r_ankle_pitch: -0.0156,
    r_ankle_roll: -0.0795}
- beat: 2.125
  pose: {head_pan: -0.1102, head_tilt: -0.2615, l_shoulder_pitch: 0.8588, l_shoulder_roll: 0.3518, l_elbow: 0.4735, r_shoulder_pitch: 0.9093, r_shoulder_roll: -1.154, r_elbow: 1.6399, l_hip_yaw: 0.0188,
    l_hip_roll: 0.0291, l_hip_pitch: 0.364, l_knee: 0.7977, l_ankle_pitch: 0.5731, l_ankle_roll: 0.0293, r_hip_yaw: 0.0325, r_hip_roll: 0.1256, r_hip_pitch: 0.6781, r_knee: 0.5205, r_ankle_pitch: -0.0173,
    r_ankle_roll: -0.0682}
- beat: 2.25
  pose: {head_pan: -0.0936, head_tilt: -0.2544, l_shoulder_pitch: 0.7083, l_shoulder_roll: 0.386, l_elbow: 0.5137, r_shoulder_pitch: 1.022, r_shoulder_roll: -1.1571, r_elbow: 1.7232, l_hip_yaw: 0.026, l_hip_roll: -0.0116,
    l_hip_pitch: 0.3449, l_knee: 0.7577, l_ankle_pitch: 0.556, l_ankle_roll: 0.0425, r_hip_yaw: 0.0401, r_hip_roll: 0.0854, r_hip_pitch: 0.693, r_knee: 0.5413, r_ankle_pitch: -0.008, r_ankle_roll: -0.0555}
- beat: 2.375
  pose: {head_pan: -0.0539, head_tilt: -0.2353, l_shoulder_pitch: 0.5659, l_shoulder_roll: 0.4114, l_elbow: 0.6249, r_shoulder_pitch: 1.042, r_shoulder_roll: -1.1764, r_elbow: 1.7307, l_hip_yaw: 0.0181,
    l_hip_roll: -0.0505, l_hip_pitch: 0.3253, l_knee: 0.7162, l_ankle_pitch: 0.536, l_ankle_roll: 0.0554, r_hip_yaw: 0.0323, r_hip_roll: 0.0466, r_hip_pitch: 0.7051, r_knee: 0.5666, r_ankle_pitch: 0.0066,
    r_ankle_roll: -0.0428}
- beat: 2.5
  pose: {head_pan: -0.0065, head_tilt: -0.2127, l_shoulder_pitch: 0.4642, l_shoulder_roll: 0.4118, l_elbow: 0.7681, r_shoulder_pitch: 0.9585, r_shoulder_roll: -1.136, r_elbow: 1.6413, l_hip_yaw: -0.0009,
    l_hip_roll: -0.0737, l_hip_pitch: 0.3225, l_knee: 0.6912, l_ankle_pitch: 0.5186, l_ankle_roll: 0.0634, r_hip_yaw: 0.0137, r_hip_roll: 0.0232, r_hip_pitch: 0.7155, r_knee: 0.5803, r_ankle_pitch: 0.0143,
    r_ankle_roll: -0.0347}
- beat: 2.625
  pose: {head_pan: 0.0296, head_tilt: -0.1962, l_shoulder_pitch: 0.4552, l_shoulder_roll: 0.3891, l_elbow: 0.9184, r_shoulder_pitch: 0.8202, r_shoulder_roll: -1.02, r_elbow: 1.5017, l_hip_yaw: -0.0307,
    l_hip_roll: -0.0695, l_hip_pitch: 0.3504, l_knee: 0.6946, l_ankle_pitch: 0.5065, l_ankle_roll: 0.0619, r_hip_yaw: -0.015, r_hip_roll: 0.0269, r_hip_pitch: 0.7253, r_knee: 0.5694, r_ankle_pitch: 0.0062,
    r_ankle_roll: -0.0358}
- beat: 2.75
  pose: {head_pan: 0.0396, head_tilt: -0.1878, l_shoulder_pitch: 0.552, l_shoulder_roll: 0.3598, l_elbow: 1.0695, r_shoulder_pitch: 0.67, r_shoulder_roll: -0.873, r_elbow: 1.3525, l_hip_yaw: -0.0701, l_hip_roll: -0.0379,
    l_hip_pitch: 0.4078, l_knee: 0.7231, l_ankle_pitch: 0.4992, l_ankle_roll: 0.0504, r_hip_yaw: -0.0524, r_hip_roll: 0.0574, r_hip_pitch: 0.7366, r_knee: 0.5373, r_ankle_pitch: -0.0152, r_ankle_roll: -0.0465}
- beat: 2.875
  pose: {head_pan: 0.0273, head_tilt: -0.1829, l_shoulder_pitch: 0.6923, l_shoulder_roll: 0.3416, l_elbow: 1.2205, r_shoulder_pitch: 0.5189, r_shoulder_roll: -0.7226, r_elbow: 1.2139, l_hip_yaw: -0.1069,
    l_hip_roll: 0.0031, l_hip_pitch: 0.471, l_knee: 0.7577, l_ankle_pitch: 0.495, l_ankle_roll: 0.0349, r_hip_yaw: -0.0871, r_hip_roll: 0.0966, r_hip_pitch: 0.75, r_knee: 0.5031, r_ankle_pitch: -0.0376,
    r_ankle_roll: -0.0607}
- beat: 3
  pose: {head_pan: 0.0035, head_tilt: -0.1805, l_shoulder_pitch: 0.8424, l_shoulder_roll: 0.3453, l_elbow: 1.3716, r_shoulder_pitch: 0.3679, r_shoulder_roll: -0.577, r_elbow: 1.1157, l_hip_yaw: -0.1348,
    l_hip_roll: 0.0346, l_hip_pitch: 0.5205, l_knee: 0.7799, l_ankle_pitch: 0.49, l_ankle_roll: 0.022, r_hip_yaw: -0.1132, r_hip_roll: 0.1263, r_hip_pitch: 0.765, r_knee: 0.4797, r_ankle_pitch: -0.0529,
    r_ankle_roll: -0.0722}
- beat: 3.125
  pose: {head_pan: -0.0204, head_tilt: -0.1852, l_shoulder_pitch: 0.9934, l_shoulder_roll: 0.3829, l_elbow: 1.5226, r_shoulder_pitch: 0.2168, r_shoulder_roll: -0.4572, r_elbow: 1.0824, l_hip_yaw: -0.1547,
    l_hip_roll: 0.0432, l_hip_pitch: 0.5466, l_knee: 0.7777, l_ankle_pitch: 0.4792, l_ankle_roll: 0.0167, r_hip_yaw: -0.1317, r_hip_roll: 0.1334, r_hip_pitch: 0.7808, r_knee: 0.4722, r_ankle_pitch: -0.0584,
    r_ankle_roll: -0.0763}
- beat: 3.25
  pose: {head_pan: -0.0337, head_tilt: -0.2023, l_shoulder_pitch: 1.1444, l_shoulder_roll: 0.4661, l_elbow: 1.6717, r_shoulder_pitch: 0.0668, r_shoulder_roll: -0.4068, r_elbow: 1.0855, l_hip_yaw: -0.167,
    l_hip_roll: 0.025, l_hip_pitch: 0.5533, l_knee: 0.7508, l_ankle_pitch: 0.4612, l_ankle_roll: 0.0217, r_hip_yaw: -0.1427, r_hip_roll: 0.1144, r_hip_pitch: 0.8006, r_knee: 0.4775, r_ankle_pitch: -0.0577,
    r_ankle_roll: -0.071}
- beat: 3.375
  pose: {head_pan: -0.0338, head_tilt: -0.2243, l_shoulder_pitch: 1.2948, l_shoulder_roll: 0.5713, l_elbow: 1.8046, r_shoulder_pitch: -0.0757, r_shoulder_roll: -0.4122, r_elbow: 1.0917, l_hip_yaw: -0.1698,
    l_hip_roll: -0.0076, l_hip_pitch: 0.558, l_knee: 0.716, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0327, r_hip_yaw: -0.1438, r_hip_roll: 0.0816, r_hip_pitch: 0.8277, r_knee: 0.4846, r_ankle_pitch: -0.0596,
    r_ankle_roll: -0.0602}
- beat: 3.5
  pose: {head_pan: -0.0249, head_tilt: -0.2416, l_shoulder_pitch: 1.4427, l_shoulder_roll: 0.6587, l_elbow: 1.8826, r_shoulder_pitch: -0.1957, r_shoulder_roll: -0.4336, r_elbow: 1.1231, l_hip_yaw: -0.1616,
    l_hip_roll: -0.0422, l_hip_pitch: 0.5668, l_knee: 0.6873, l_ankle_pitch: 0.4238, l_ankle_roll: 0.0449, r_hip_yaw: -0.1336, r_hip_roll: 0.047, r_hip_pitch: 0.8578, r_knee: 0.4872, r_ankle_pitch: -0.0673,
    r_ankle_roll: -0.0485}
- beat: 3.625
  pose: {head_pan: -0.0125, head_tilt: -0.2494, l_shoulder_pitch: 1.5875, l_shoulder_roll: 0.7038, l_elbow: 1.8661, r_shoulder_pitch: -0.2847, r_shoulder_roll: -0.4571, r_elbow: 1.1968, l_hip_yaw: -0.1419,
    l_hip_roll: -0.0713, l_hip_pitch: 0.5736, l_knee: 0.672, l_ankle_pitch: 0.4165, l_ankle_roll: 0.0554, r_hip_yaw: -0.1124, r_hip_roll: 0.0184, r_hip_pitch: 0.8809, r_knee: 0.4859, r_ankle_pitch: -0.0776,
    r_ankle_roll: -0.039}
- beat: 3.75
  pose: {head_pan: 0.0007, head_tilt: -0.2466, l_shoulder_pitch: 1.7307, l_shoulder_roll: 0.7079, l_elbow: 1.7596, r_shoulder_pitch: -0.3529, r_shoulder_roll: -0.4833, r_elbow: 1.3027, l_hip_yaw: -0.111,
    l_hip_roll: -0.0991, l_hip_pitch: 0.5666, l_knee: 0.6637, l_ankle_pitch: 0.4186, l_ankle_roll: 0.0652, r_hip_yaw: -0.081, r_hip_roll: -0.0088, r_hip_pitch: 0.892, r_knee: 0.4881, r_ankle_pitch: -0.0839,
    r_ankle_roll: -0.03}
- beat: 3.875
  pose: {head_pan: 0.014, head_tilt: -0.2314, l_shoulder_pitch: 1.8593, l_shoulder_roll: 0.6924, l_elbow: 1.6181, r_shoulder_pitch: -0.4014, r_shoulder_roll: -0.5127, r_elbow: 1.4108, l_hip_yaw: -0.0701,
    l_hip_roll: -0.1366, l_hip_pitch: 0.5444, l_knee: 0.6503, l_ankle_pitch: 0.4233, l_ankle_roll: 0.0781, r_hip_yaw: -0.0404, r_hip_roll: -0.0462, r_hip_pitch: 0.8989, r_knee: 0.4988, r_ankle_pitch: -0.0854,
    r_ankle_roll: -0.017}
- beat: 4
  pose: {head_pan: 0.0221, head_tilt: -0.2012, l_shoulder_pitch: 1.9358, l_shoulder_roll: 0.6803, l_elbow: 1.4681, r_shoulder_pitch: -0.4075, r_shoulder_roll: -0.5491, r_elbow: 1.4966, l_hip_yaw: -0.0159,
    l_hip_roll: -0.1818, l_hip_pitch: 0.5152, l_knee: 0.636, l_ankle_pitch: 0.4309, l_ankle_roll: 0.0935, r_hip_yaw: 0.0128, r_hip_roll: -0.0924, r_hip_pitch: 0.9055, r_knee: 0.5116, r_ankle_pitch: -0.0877,
    r_ankle_roll: -0.0004}
- beat: 4.125
  pose: {head_pan: 0.0154, head_tilt: -0.1608, l_shoulder_pitch: 1.9199, l_shoulder_roll: 0.6865, l_elbow: 1.317, r_shoulder_pitch: -0.3593, r_shoulder_roll: -0.5744, r_elbow: 1.5497, l_hip_yaw: 0.0478,
    l_hip_roll: -0.2185, l_hip_pitch: 0.4892, l_knee: 0.6337, l_ankle_pitch: 0.4451, l_ankle_roll: 0.1054, r_hip_yaw: 0.0751, r_hip_roll: -0.1309, r_hip_pitch: 0.9078, r_knee: 0.5165, r_ankle_pitch: -0.0954,
    r_ankle_roll: 0.0137}
- beat: 4.25
  pose: {head_pan: -0.0113, head_tilt: -0.1322, l_shoulder_pitch: 1.8137, l_shoulder_roll: 0.6828, l_elbow: 1.166, r_shoulder_pitch: -0.2852, r_shoulder_roll: -0.536, r_elbow: 1.5689, l_hip_yaw: 0.1008,
    l_hip_roll: -0.2283, l_hip_pitch: 0.4672, l_knee: 0.6459, l_ankle_pitch: 0.4643, l_ankle_roll: 0.1075, r_hip_yaw: 0.1264, r_hip_roll: -0.1418, r_hip_pitch: 0.8973, r_knee: 0.5149, r_ankle_pitch: -0.1016,
    r_ankle_roll: 0.0174}
- beat: 4.375
  pose: {head_pan: -0.0435, head_tilt: -0.1257, l_shoulder_pitch: 1.6719, l_shoulder_roll: 0.6253, l_elbow: 1.0149, r_shoulder_pitch: -0.2155, r_shoulder_roll: -0.4359, r_elbow: 1.5694, l_hip_yaw: 0.1286,
    l_hip_roll: -0.2234, l_hip_pitch: 0.4455, l_knee: 0.6564, l_ankle_pitch: 0.4783, l_ankle_roll: 0.1048, r_hip_yaw: 0.1525, r_hip_roll: -0.137, r_hip_pitch: 0.8806, r_knee: 0.5181, r_ankle_pitch: -0.0994,
    r_ankle_roll: 0.0152}
- beat: 4.5
  pose: {head_pan: -0.066, head_tilt: -0.134, l_shoulder_pitch: 1.5217, l_shoulder_roll: 0.5134, l_elbow: 0.8638, r_shoulder_pitch: -0.1431, r_shoulder_roll: -0.3277, r_elbow: 1.5671, l_hip_yaw: 0.1348,
    l_hip_roll: -0.2162, l_hip_pitch: 0.4331, l_knee: 0.663, l_ankle_pitch: 0.4842, l_ankle_roll: 0.1024, r_hip_yaw: 0.1576, r_hip_roll: -0.1291, r_hip_pitch: 0.8679, r_knee: 0.5217, r_ankle_pitch: -0.0959,
    r_ankle_roll: 0.0125}
- beat: 4.625
  pose: {head_pan: -0.0719, head_tilt: -0.1525, l_shoulder_pitch: 1.3707, l_shoulder_roll: 0.3819, l_elbow: 0.7129, r_shoulder_pitch: -0.0624, r_shoulder_roll: -0.2704, r_elbow: 1.5739, l_hip_yaw: 0.1285,
    l_hip_roll: -0.1985, l_hip_pitch: 0.4391, l_knee: 0.6796, l_ankle_pitch: 0.4898, l_ankle_roll: 0.098, r_hip_yaw: 0.1511, r_hip_roll: -0.1101, r_hip_pitch: 0.8582, r_knee: 0.5139, r_ankle_pitch: -0.0985,
    r_ankle_roll: 0.0068}
- beat: 4.75
  pose: {head_pan: -0.0578, head_tilt: -0.1754, l_shoulder_pitch: 1.2196, l_shoulder_roll: 0.2909, l_elbow: 0.5643, r_shoulder_pitch: 0.0203, r_shoulder_roll: -0.2917, r_elbow: 1.6163, l_hip_yaw: 0.1057,
    l_hip_roll: -0.1608, l_hip_pitch: 0.4613, l_knee: 0.7093, l_ankle_pitch: 0.4975, l_ankle_roll: 0.0872, r_hip_yaw: 0.1289, r_hip_roll: -0.0702, r_hip_pitch: 0.8464, r_knee: 0.4967, r_ankle_pitch: -0.1029,
    r_ankle_roll: -0.0063}
- beat: 4.875
  pose: {head_pan: -0.0299, head_tilt: -0.1918, l_shoulder_pitch: 1.0686, l_shoulder_roll: 0.2884, l_elbow: 0.4361, r_shoulder_pitch: 0.0835, r_shoulder_roll: -0.3619, r_elbow: 1.7056, l_hip_yaw: 0.0576,
    l_hip_roll: -0.1076, l_hip_pitch: 0.4934, l_knee: 0.7399, l_ankle_pitch: 0.5006, l_ankle_roll: 0.0695, r_hip_yaw: 0.0817, r_hip_roll: -0.0148, r_hip_pitch: 0.8341, r_knee: 0.4793, r_ankle_pitch: -0.1022,
    r_ankle_roll: -0.0263}
- beat: 5
  pose: {head_pan: 0.0001, head_tilt: -0.1997, l_shoulder_pitch: 0.9175, l_shoulder_roll: 0.3745, l_elbow: 0.3748, r_shoulder_pitch: 0.0833, r_shoulder_roll: -0.4467, r_elbow: 1.818, l_hip_yaw: -0.0174,
    l_hip_roll: -0.0392, l_hip_pitch: 0.528, l_knee: 0.765, l_ankle_pitch: 0.4974, l_ankle_roll: 0.0441, r_hip_yaw: 0.0074, r_hip_roll: 0.0538, r_hip_pitch: 0.8191, r_knee: 0.4667, r_ankle_pitch: -0.0918,
    r_ankle_roll: -0.0522}
- beat: 5.125
  pose: {head_pan: 0.0239, head_tilt: -0.1996, l_shoulder_pitch: 0.7664, l_shoulder_roll: 0.5058, l_elbow: 0.4216, r_shoulder_pitch: 0.0128, r_shoulder_roll: -0.5303, r_elbow: 1.902, l_hip_yaw: -0.1049,
    l_hip_roll: 0.042, l_hip_pitch: 0.5596, l_knee: 0.7876, l_ankle_pitch: 0.4933, l_ankle_roll: 0.0126, r_hip_yaw: -0.0802, r_hip_roll: 0.132, r_hip_pitch: 0.7989, r_knee: 0.4578, r_ankle_pitch: -0.0737,
    r_ankle_roll: -0.0806}
- beat: 5.25
  pose: {head_pan: 0.0415, head_tilt: -0.1953, l_shoulder_pitch: 0.6154, l_shoulder_roll: 0.6211, l_elbow: 0.5469, r_shoulder_pitch: -0.0566, r_shoulder_roll: -0.6308, r_elbow: 1.8928, l_hip_yaw: -0.1827,
    l_hip_roll: 0.1148, l_hip_pitch: 0.5784, l_knee: 0.8045, l_ankle_pitch: 0.491, l_ankle_roll: -0.0152, r_hip_yaw: -0.1594, r_hip_roll: 0.199, r_hip_pitch: 0.7754, r_knee: 0.4538, r_ankle_pitch: -0.0531,
    r_ankle_roll: -0.1025}
- beat: 5.375
  pose: {head_pan: 0.0497, head_tilt: -0.1922, l_shoulder_pitch: 0.4643, l_shoulder_roll: 0.6667, l_elbow: 0.6941, r_shoulder_pitch: -0.0522, r_shoulder_roll: -0.7587, r_elbow: 1.7983, l_hip_yaw: -0.2417,
    l_hip_roll: 0.1544, l_hip_pitch: 0.5761, l_knee: 0.8057, l_ankle_pitch: 0.4864, l_ankle_roll: -0.0295, r_hip_yaw: -0.2203, r_hip_roll: 0.2333, r_hip_pitch: 0.7527, r_knee: 0.4595, r_ankle_pitch: -0.0323,
    r_ankle_roll: -0.1111}
- beat: 5.5
  pose: {head_pan: 0.0426, head_tilt: -0.1885, l_shoulder_pitch: 0.3134, l_shoulder_roll: 0.6193, l_elbow: 0.8449, r_shoulder_pitch: 0.0302, r_shoulder_roll: -0.8985, r_elbow: 1.6792, l_hip_yaw: -0.2787,
    l_hip_roll: 0.1582, l_hip_pitch: 0.5589, l_knee: 0.7931, l_ankle_pitch: 0.479, l_ankle_roll: -0.0289, r_hip_yaw: -0.2591, r_hip_roll: 0.2342, r_hip_pitch: 0.7356, r_knee: 0.4722, r_ankle_pitch: -0.0148,
    r_ankle_roll: -0.1072}
- beat: 5.625
  pose: {head_pan: 0.0199, head_tilt: -0.1773, l_shoulder_pitch: 0.1652, l_shoulder_roll: 0.5034, l_elbow: 0.995, r_shoulder_pitch: 0.1206, r_shoulder_roll: -1.021, r_elbow: 1.6177, l_hip_yaw: -0.2964,
    l_hip_roll: 0.1504, l_hip_pitch: 0.5457, l_knee: 0.7822, l_ankle_pitch: 0.4737, l_ankle_roll: -0.0228, r_hip_yaw: -0.2778, r_hip_roll: 0.2253, r_hip_pitch: 0.7272, r_knee: 0.4812, r_ankle_pitch: -0.0053,
    r_ankle_roll: -0.0999}
- beat: 5.75
  pose: {head_pan: -0.0101, head_tilt: -0.1577, l_shoulder_pitch: 0.0411, l_shoulder_roll: 0.3769, l_elbow: 1.1354, r_shoulder_pitch: 0.1489, r_shoulder_roll: -1.0934, r_elbow: 1.6657, l_hip_yaw: -0.3,
    l_hip_roll: 0.1491, l_hip_pitch: 0.5497, l_knee: 0.7813, l_ankle_pitch: 0.4718, l_ankle_roll: -0.0193, r_hip_yaw: -0.2812, r_hip_roll: 0.2237, r_hip_pitch: 0.7297, r_knee: 0.4799, r_ankle_pitch: -0.0062,
    r_ankle_roll: -0.0961}
- beat: 5.875
  pose: {head_pan: -0.0359, head_tilt: -0.1373, l_shoulder_pitch: -0.0094, l_shoulder_roll: 0.2791, l_elbow: 1.2386, r_shoulder_pitch: 0.171, r_shoulder_roll: -1.0955, r_elbow: 1.7523, l_hip_yaw: -0.2869,
    l_hip_roll: 0.1421, l_hip_pitch: 0.5636, l_knee: 0.7831, l_ankle_pitch: 0.4701, l_ankle_roll: -0.0147, r_hip_yaw: -0.267, r_hip_roll: 0.218, r_hip_pitch: 0.7439, r_knee: 0.473, r_ankle_pitch: -0.0166,
    r_ankle_roll: -0.0931}
- beat: 6
  pose: {head_pan: -0.0487, head_tilt: -0.1169, l_shoulder_pitch: 0.0435, l_shoulder_roll: 0.2125, l_elbow: 1.2675, r_shoulder_pitch: 0.2534, r_shoulder_roll: -1.0183, r_elbow: 1.7778, l_hip_yaw: -0.2546,
    l_hip_roll: 0.1158, l_hip_pitch: 0.5754, l_knee: 0.7805, l_ankle_pitch: 0.4673, l_ankle_roll: -0.0041, r_hip_yaw: -0.2328, r_hip_roll: 0.1953, r_hip_pitch: 0.7664, r_knee: 0.4671, r_ankle_pitch: -0.0337,
    r_ankle_roll: -0.0866}
- beat: 6.125
  pose: {head_pan: -0.0444, head_tilt: -0.0946, l_shoulder_pitch: 0.1688, l_shoulder_roll: 0.1454, l_elbow: 1.2145, r_shoulder_pitch: 0.3687, r_shoulder_roll: -0.8857, r_elbow: 1.7069, l_hip_yaw: -0.2082,
    l_hip_roll: 0.0575, l_hip_pitch: 0.5688, l_knee: 0.7592, l_ankle_pitch: 0.4594, l_ankle_roll: 0.0174, r_hip_yaw: -0.1846, r_hip_roll: 0.142, r_hip_pitch: 0.7928, r_knee: 0.4723, r_ankle_pitch: -0.0492,
    r_ankle_roll: -0.0703}
- beat: 6.25
  pose: {head_pan: -0.0335, head_tilt: -0.068, l_shoulder_pitch: 0.3072, l_shoulder_roll: 0.0683, l_elbow: 1.1494, r_shoulder_pitch: 0.4466, r_shoulder_roll: -0.7369, r_elbow: 1.6238, l_hip_yaw: -0.1469,
    l_hip_roll: -0.0331, l_hip_pitch: 0.5373, l_knee: 0.7137, l_ankle_pitch: 0.4465, l_ankle_roll: 0.05, r_hip_yaw: -0.1223, r_hip_roll: 0.0554, r_hip_pitch: 0.8221, r_knee: 0.4934, r_ankle_pitch: -0.0584,
    r_ankle_roll: -0.0419}
- beat: 6.375
  pose: {head_pan: -0.0325, head_tilt: -0.0417, l_shoulder_pitch: 0.41, l_shoulder_roll: 0.0304, l_elbow: 1.1392, r_shoulder_pitch: 0.4873, r_shoulder_roll: -0.586, r_elbow: 1.6179, l_hip_yaw: -0.0664,
    l_hip_roll: -0.1314, l_hip_pitch: 0.4901, l_knee: 0.6638, l_ankle_pitch: 0.4397, l_ankle_roll: 0.0836, r_hip_yaw: -0.0417, r_hip_roll: -0.0414, r_hip_pitch: 0.85, r_knee: 0.5237, r_ankle_pitch: -0.0624,
    r_ankle_roll: -0.0097}
- beat: 6.5
  pose: {head_pan: -0.0482, head_tilt: -0.0308, l_shoulder_pitch: 0.4482, l_shoulder_roll: 0.0539, l_elbow: 1.1791, r_shoulder_pitch: 0.5197, r_shoulder_roll: -0.436, r_elbow: 1.6834, l_hip_yaw: 0.0186,
    l_hip_roll: -0.2051, l_hip_pitch: 0.4414, l_knee: 0.6311, l_ankle_pitch: 0.4456, l_ankle_roll: 0.1069, r_hip_yaw: 0.0421, r_hip_roll: -0.1159, r_hip_pitch: 0.8666, r_knee: 0.5518, r_ankle_pitch: -0.0625,
    r_ankle_roll: 0.0148}
- beat: 6.625
  pose: {head_pan: -0.067, head_tilt: -0.0445, l_shoulder_pitch: 0.4492, l_shoulder_roll: 0.1031, l_elbow: 1.2063, r_shoulder_pitch: 0.5406, r_shoulder_roll: -0.296, r_elbow: 1.7318, l_hip_yaw: 0.0759,
    l_hip_roll: -0.2307, l_hip_pitch: 0.4089, l_knee: 0.6244, l_ankle_pitch: 0.4588, l_ankle_roll: 0.113, r_hip_yaw: 0.098, r_hip_roll: -0.1424, r_hip_pitch: 0.8646, r_knee: 0.5634, r_ankle_pitch: -0.062,
    r_ankle_roll: 0.0222}
- beat: 6.75
  pose: {head_pan: -0.0655, head_tilt: -0.0598, l_shoulder_pitch: 0.4493, l_shoulder_roll: 0.1229, l_elbow: 1.1592, r_shoulder_pitch: 0.5283, r_shoulder_roll: -0.2086, r_elbow: 1.6949, l_hip_yaw: 0.0887,
    l_hip_roll: -0.2187, l_hip_pitch: 0.4031, l_knee: 0.6349, l_ankle_pitch: 0.4684, l_ankle_roll: 0.1077, r_hip_yaw: 0.1103, r_hip_roll: -0.1297, r_hip_pitch: 0.8541, r_knee: 0.5579, r_ankle_pitch: -0.0632,
    r_ankle_roll: 0.0162}
- beat: 6.875
  pose: {head_pan: -0.0437, head_tilt: -0.0633, l_shoulder_pitch: 0.4354, l_shoulder_roll: 0.1202, l_elbow: 1.0692, r_shoulder_pitch: 0.469, r_shoulder_roll: -0.221, r_elbow: 1.5884, l_hip_yaw: 0.0714,
    l_hip_roll: -0.1879, l_hip_pitch: 0.4212, l_knee: 0.6554, l_ankle_pitch: 0.4741, l_ankle_roll: 0.0978, r_hip_yaw: 0.0937, r_hip_roll: -0.0971, r_hip_pitch: 0.845, r_knee: 0.5406, r_ankle_pitch: -0.0676,
    r_ankle_roll: 0.0044}
- beat: 7
  pose: {head_pan: -0.0143, head_tilt: -0.0673, l_shoulder_pitch: 0.4165, l_shoulder_roll: 0.1312, l_elbow: 1.0238, r_shoulder_pitch: 0.3589, r_shoulder_roll: -0.3197, r_elbow: 1.4518, l_hip_yaw: 0.0368,
    l_hip_roll: -0.1404, l_hip_pitch: 0.4571, l_knee: 0.687, l_ankle_pitch: 0.48, l_ankle_roll: 0.0833, r_hip_yaw: 0.0606, r_hip_roll: -0.0477, r_hip_pitch: 0.8366, r_knee: 0.5141, r_ankle_pitch: -0.0744,
    r_ankle_roll: -0.0123}
- beat: 7.125
  pose: {head_pan: 0.0061, head_tilt: -0.0745, l_shoulder_pitch: 0.423, l_shoulder_roll: 0.165, l_elbow: 1.0866, r_shoulder_pitch: 0.2169, r_shoulder_roll: -0.4266, r_elbow: 1.3335, l_hip_yaw: -0.0063,
    l_hip_roll: -0.0774, l_hip_pitch: 0.5061, l_knee: 0.7307, l_ankle_pitch: 0.4882, l_ankle_roll: 0.0634, r_hip_yaw: 0.019, r_hip_roll: 0.0163, r_hip_pitch: 0.829, r_knee: 0.4833, r_ankle_pitch: -0.0827,
    r_ankle_roll: -0.0337}
- beat: 7.25
  pose: {head_pan: 0.0044, head_tilt: -0.0715, l_shoulder_pitch: 0.4423, l_shoulder_roll: 0.2331, l_elbow: 1.2178, r_shoulder_pitch: 0.0669, r_shoulder_roll: -0.4653, r_elbow: 1.294, l_hip_yaw: -0.0322,
    l_hip_roll: 0.0026, l_hip_pitch: 0.5575, l_knee: 0.7945, l_ankle_pitch: 0.511, l_ankle_roll: 0.0356, r_hip_yaw: -0.0058, r_hip_roll: 0.0957, r_hip_pitch: 0.8181, r_knee: 0.4509, r_ankle_pitch: -0.0919,
    r_ankle_roll: -0.0611}
- beat: 7.375
  pose: {head_pan: -0.0093, head_tilt: -0.0583, l_shoulder_pitch: 0.4303, l_shoulder_roll: 0.3472, l_elbow: 1.3665, r_shoulder_pitch: -0.0841, r_shoulder_roll: -0.4673, r_elbow: 1.3376, l_hip_yaw: -0.0361,
    l_hip_roll: 0.0925, l_hip_pitch: 0.5934, l_knee: 0.8684, l_ankle_pitch: 0.5488, l_ankle_roll: 0.0027, r_hip_yaw: -0.01, r_hip_roll: 0.1835, r_hip_pitch: 0.7976, r_knee: 0.4251, r_ankle_pitch: -0.0951,
    r_ankle_roll: -0.0918}
- beat: 7.5
  pose: {head_pan: -0.0168, head_tilt: -0.048, l_shoulder_pitch: 0.3619, l_shoulder_roll: 0.4899, l_elbow: 1.5173, r_shoulder_pitch: -0.2351, r_shoulder_roll: -0.5154, r_elbow: 1.4194, l_hip_yaw: -0.0398,
    l_hip_roll: 0.1644, l_hip_pitch: 0.5975, l_knee: 0.9181, l_ankle_pitch: 0.5823, l_ankle_roll: -0.0241, r_hip_yaw: -0.0153, r_hip_roll: 0.2526, r_hip_pitch: 0.768, r_knee: 0.4169, r_ankle_pitch: -0.0843,
    r_ankle_roll: -0.1155}
- beat: 7.625
  pose: {head_pan: -0.0111, head_tilt: -0.0562, l_shoulder_pitch: 0.2407, l_shoulder_roll: 0.6398, l_elbow: 1.6656, r_shoulder_pitch: -0.3861, r_shoulder_roll: -0.6324, r_elbow: 1.5233, l_hip_yaw: -0.0545,
    l_hip_roll: 0.1839, l_hip_pitch: 0.565, l_knee: 0.9144, l_ankle_pitch: 0.5917, l_ankle_roll: -0.0314, r_hip_yaw: -0.0321, r_hip_roll: 0.2712, r_hip_pitch: 0.7386, r_knee: 0.4299, r_ankle_pitch: -0.0614,
    r_ankle_roll: -0.1214}
- beat: 7.75
  pose: {head_pan: -0.0077, head_tilt: -0.0765, l_shoulder_pitch: 0.1027, l_shoulder_roll: 0.7833, l_elbow: 1.7903, r_shoulder_pitch: -0.5342, r_shoulder_roll: -0.7771, r_elbow: 1.6548, l_hip_yaw: -0.0628,
    l_hip_roll: 0.1498, l_hip_pitch: 0.5163, l_knee: 0.87, l_ankle_pitch: 0.5795, l_ankle_roll: -0.0193, r_hip_yaw: -0.0418, r_hip_roll: 0.239, r_hip_pitch: 0.7238, r_knee: 0.4541, r_ankle_pitch: -0.0397,
    r_ankle_roll: -0.1109}
- beat: 7.875
  pose: {head_pan: -0.0246, head_tilt: -0.0936, l_shoulder_pitch: -0.0082, l_shoulder_roll: 0.89, l_elbow: 1.8418, r_shoulder_pitch: -0.6597, r_shoulder_roll: -0.9225, r_elbow: 1.7935, l_hip_yaw: -0.05,
    l_hip_roll: 0.0925, l_hip_pitch: 0.4727, l_knee: 0.8173, l_ankle_pitch: 0.5618, l_ankle_roll: 0.0009, r_hip_yaw: -0.0294, r_hip_roll: 0.1845, r_hip_pitch: 0.7259, r_knee: 0.4777, r_ankle_pitch: -0.0281,
    r_ankle_roll: -0.0934}
- beat: 8
  pose: {head_pan: -0.0576, head_tilt: -0.1088, l_shoulder_pitch: -0.0511, l_shoulder_roll: 0.9135, l_elbow: 1.7878, r_shoulder_pitch: -0.7128, r_shoulder_roll: -1.0415, r_elbow: 1.8968, l_hip_yaw: -0.0172,
    l_hip_roll: 0.0277, l_hip_pitch: 0.437, l_knee: 0.7685, l_ankle_pitch: 0.5455, l_ankle_roll: 0.0235, r_hip_yaw: 0.0034, r_hip_roll: 0.1217, r_hip_pitch: 0.741, r_knee: 0.5009, r_ankle_pitch: -0.0245,
    r_ankle_roll: -0.0728}
- beat: 8.125
  pose: {head_pan: -0.0768, head_tilt: -0.1254, l_shoulder_pitch: -0.0172, l_shoulder_roll: 0.8601, l_elbow: 1.6594, r_shoulder_pitch: -0.6502, r_shoulder_roll: -1.0763, r_elbow: 1.8999, l_hip_yaw: 0.0257,
    l_hip_roll: -0.0551, l_hip_pitch: 0.3952, l_knee: 0.7093, l_ankle_pitch: 0.525, l_ankle_roll: 0.0516, r_hip_yaw: 0.046, r_hip_roll: 0.039, r_hip_pitch: 0.7673, r_knee: 0.5389, r_ankle_pitch: -0.0176,
    r_ankle_roll: -0.0447}
- beat: 8.25
  pose: {head_pan: -0.0705, head_tilt: -0.1247, l_shoulder_pitch: 0.0474, l_shoulder_roll: 0.8341, l_elbow: 1.5112, r_shoulder_pitch: -0.5195, r_shoulder_roll: -1.004, r_elbow: 1.8155, l_hip_yaw: 0.0679,
    l_hip_roll: -0.1533, l_hip_pitch: 0.3477, l_knee: 0.6392, l_ankle_pitch: 0.4994, l_ankle_roll: 0.0832, r_hip_yaw: 0.0873, r_hip_roll: -0.062, r_hip_pitch: 0.8042, r_knee: 0.596, r_ankle_pitch: -0.0022,
    r_ankle_roll: -0.0101}
- beat: 8.375
  pose: {head_pan: -0.0555, head_tilt: -0.1029, l_shoulder_pitch: 0.0873, l_shoulder_roll: 0.8838, l_elbow: 1.3603, r_shoulder_pitch: -0.3707, r_shoulder_roll: -0.8729, r_elbow: 1.7318, l_hip_yaw: 0.1094,
    l_hip_roll: -0.2503, l_hip_pitch: 0.2997, l_knee: 0.5726, l_ankle_pitch: 0.4765, l_ankle_roll: 0.1117, r_hip_yaw: 0.1273, r_hip_roll: -0.1651, r_hip_pitch: 0.8444, r_knee: 0.6633, r_ankle_pitch: 0.019,
    r_ankle_roll: 0.0246}
- beat: 8.5
  pose: {head_pan: -0.0421, head_tilt: -0.0753, l_shoulder_pitch: 0.0575, l_shoulder_roll: 0.9877, l_elbow: 1.2094, r_shoulder_pitch: -0.2198, r_shoulder_roll: -0.7321, r_elbow: 1.6894, l_hip_yaw: 0.1585,
    l_hip_roll: -0.3309, l_hip_pitch: 0.2453, l_knee: 0.5146, l_ankle_pitch: 0.4615, l_ankle_roll: 0.1317, r_hip_yaw: 0.1741, r_hip_roll: -0.2542, r_hip_pitch: 0.8736, r_knee: 0.7271, r_ankle_pitch: 0.0415,
    r_ankle_roll: 0.0536}
- beat: 8.625
  pose: {head_pan: -0.0279, head_tilt: -0.0563, l_shoulder_pitch: -0.0502, l_shoulder_roll: 1.116, l_elbow: 1.0614, r_shoulder_pitch: -0.0704, r_shoulder_roll: -0.6177, r_elbow: 1.6344, l_hip_yaw: 0.2118,
    l_hip_roll: -0.3777, l_hip_pitch: 0.1864, l_knee: 0.4678, l_ankle_pitch: 0.4545, l_ankle_roll: 0.1391, r_hip_yaw: 0.2245, r_hip_roll: -0.3093, r_hip_pitch: 0.8792, r_knee: 0.7686, r_ankle_pitch: 0.0583,
    r_ankle_roll: 0.0696}
- beat: 8.75
  pose: {head_pan: -0.0129, head_tilt: -0.0507, l_shoulder_pitch: -0.1896, l_shoulder_roll: 1.2511, l_elbow: 0.9377, r_shoulder_pitch: 0.0634, r_shoulder_roll: -0.5316, r_elbow: 1.5262, l_hip_yaw: 0.236,
    l_hip_roll: -0.3872, l_hip_pitch: 0.1586, l_knee: 0.4583, l_ankle_pitch: 0.4579, l_ankle_roll: 0.1387, r_hip_yaw: 0.2472, r_hip_roll: -0.3214, r_hip_pitch: 0.8736, r_knee: 0.7868, r_ankle_pitch: 0.0676,
    r_ankle_roll: 0.072}
- beat: 8.875
  pose: {head_pan: 0.0059, head_tilt: -0.0556, l_shoulder_pitch: -0.3152, l_shoulder_roll: 1.3824, l_elbow: 0.8887, r_shoulder_pitch: 0.1389, r_shoulder_roll: -0.4406, r_elbow: 1.4, l_hip_yaw: 0.2077, l_hip_roll: -0.3663,
    l_hip_pitch: 0.1818, l_knee: 0.4874, l_ankle_pitch: 0.4653, l_ankle_roll: 0.134, r_hip_yaw: 0.2196, r_hip_roll: -0.2958, r_hip_pitch: 0.8701, r_knee: 0.7831, r_ankle_pitch: 0.0689, r_ankle_roll: 0.0625}
- beat: 9
  pose: {head_pan: 0.0336, head_tilt: -0.072, l_shoulder_pitch: -0.3709, l_shoulder_roll: 1.4862, l_elbow: 0.946, r_shoulder_pitch: 0.1137, r_shoulder_roll: -0.3458, r_elbow: 1.3028, l_hip_yaw: 0.14, l_hip_roll: -0.3264,
    l_hip_pitch: 0.2343, l_knee: 0.5202, l_ankle_pitch: 0.4624, l_ankle_roll: 0.1239, r_hip_yaw: 0.1546, r_hip_roll: -0.2477, r_hip_pitch: 0.8675, r_knee: 0.7555, r_ankle_pitch: 0.0605, r_ankle_roll: 0.044}
- beat: 9.125
  pose: {head_pan: 0.0564, head_tilt: -0.1158, l_shoulder_pitch: -0.3095, l_shoulder_roll: 1.5287, l_elbow: 1.0751, r_shoulder_pitch: 0.0187, r_shoulder_roll: -0.2836, r_elbow: 1.2723, l_hip_yaw: 0.074,
    l_hip_roll: -0.2739, l_hip_pitch: 0.2882, l_knee: 0.5469, l_ankle_pitch: 0.4557, l_ankle_roll: 0.1083, r_hip_yaw: 0.0914, r_hip_roll: -0.1885, r_hip_pitch: 0.8582, r_knee: 0.7083, r_ankle_pitch: 0.0433,
    r_ankle_roll: 0.0212}
- beat: 9.25
  pose: {head_pan: 0.0617, head_tilt: -0.1804, l_shoulder_pitch: -0.1798, l_shoulder_roll: 1.5031, l_elbow: 1.2093, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.2756, r_elbow: 1.3078, l_hip_yaw: 0.0315,
    l_hip_roll: -0.2048, l_hip_pitch: 0.3389, l_knee: 0.5885, l_ankle_pitch: 0.4611, l_ankle_roll: 0.087, r_hip_yaw: 0.0511, r_hip_roll: -0.1144, r_hip_pitch: 0.8364, r_knee: 0.6449, r_ankle_pitch: 0.0171,
    r_ankle_roll: -0.0054}
- beat: 9.375
  pose: {head_pan: 0.0593, head_tilt: -0.2307, l_shoulder_pitch: -0.0312, l_shoulder_roll: 1.4126, l_elbow: 1.2928, r_shoulder_pitch: -0.0221, r_shoulder_roll: -0.3374, r_elbow: 1.3639, l_hip_yaw: 0.0048,
    l_hip_roll: -0.1274, l_hip_pitch: 0.3931, l_knee: 0.6465, l_ankle_pitch: 0.4767, l_ankle_roll: 0.0634, r_hip_yaw: 0.0261, r_hip_roll: -0.0339, r_hip_pitch: 0.812, r_knee: 0.5762, r_ankle_pitch: -0.0141,
    r_ankle_roll: -0.0324}
- beat: 9.5
  pose: {head_pan: 0.0578, head_tilt: -0.2493, l_shoulder_pitch: 0.1198, l_shoulder_roll: 1.2914, l_elbow: 1.2746, r_shoulder_pitch: -0.0065, r_shoulder_roll: -0.4582, r_elbow: 1.3873, l_hip_yaw: -0.0149,
    l_hip_roll: -0.0487, l_hip_pitch: 0.4512, l_knee: 0.7153, l_ankle_pitch: 0.4992, l_ankle_roll: 0.0394, r_hip_yaw: 0.0078, r_hip_roll: 0.0458, r_hip_pitch: 0.7934, r_knee: 0.5158, r_ankle_pitch: -0.0425,
    r_ankle_roll: -0.0578}
- beat: 9.625
  pose: {head_pan: 0.0538, head_tilt: -0.2493, l_shoulder_pitch: 0.2701, l_shoulder_roll: 1.2135, l_elbow: 1.1609, r_shoulder_pitch: -0.0799, r_shoulder_roll: -0.6046, r_elbow: 1.3993, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0296, l_hip_pitch: 0.4973, l_knee: 0.7868, l_ankle_pitch: 0.53, l_ankle_roll: 0.0142, r_hip_yaw: -0.0005, r_hip_roll: 0.1235, r_hip_pitch: 0.7754, r_knee: 0.4738, r_ankle_pitch: -0.0593,
    r_ankle_roll: -0.0825}
- beat: 9.75
  pose: {head_pan: 0.0431, head_tilt: -0.2457, l_shoulder_pitch: 0.4107, l_shoulder_roll: 1.2252, l_elbow: 1.0159, r_shoulder_pitch: -0.2119, r_shoulder_roll: -0.7552, r_elbow: 1.4505, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0934, l_hip_pitch: 0.5135, l_knee: 0.8426, l_ankle_pitch: 0.563, l_ankle_roll: -0.0075, r_hip_yaw: 0.0036, r_hip_roll: 0.186, r_hip_pitch: 0.7524, r_knee: 0.4533, r_ankle_pitch: -0.0622,
    r_ankle_roll: -0.1027}
- beat: 9.875
  pose: {head_pan: 0.0246, head_tilt: -0.2374, l_shoulder_pitch: 0.5044, l_shoulder_roll: 1.2745, l_elbow: 0.8667, r_shoulder_pitch: -0.3552, r_shoulder_roll: -0.9062, r_elbow: 1.5087, l_hip_yaw: -0.0051,
    l_hip_roll: 0.1265, l_hip_pitch: 0.5003, l_knee: 0.8684, l_ankle_pitch: 0.5873, l_ankle_roll: -0.0191, r_hip_yaw: 0.0158, r_hip_roll: 0.2184, r_hip_pitch: 0.7294, r_knee: 0.4512, r_ankle_pitch: -0.0555,
    r_ankle_roll: -0.1132}
- beat: 10
  pose: {head_pan: -0.0019, head_tilt: -0.2232, l_shoulder_pitch: 0.4981, l_shoulder_roll: 1.2607, l_elbow: 0.7269, r_shoulder_pitch: -0.4785, r_shoulder_roll: -1.0564, r_elbow: 1.5246, l_hip_yaw: 0.0107,
    l_hip_roll: 0.1294, l_hip_pitch: 0.4788, l_knee: 0.8696, l_ankle_pitch: 0.5982, l_ankle_roll: -0.0194, r_hip_yaw: 0.0305, r_hip_roll: 0.2214, r_hip_pitch: 0.7163, r_knee: 0.4567, r_ankle_pitch: -0.0488,
    r_ankle_roll: -0.1134}
- beat: 10.125
  pose: {head_pan: -0.0345, head_tilt: -0.2087, l_shoulder_pitch: 0.3894, l_shoulder_roll: 1.1514, l_elbow: 0.6293, r_shoulder_pitch: -0.5664, r_shoulder_roll: -1.1949, r_elbow: 1.5005, l_hip_yaw: 0.0238,
    l_hip_roll: 0.1298, l_hip_pitch: 0.4842, l_knee: 0.8771, l_ankle_pitch: 0.6036, l_ankle_roll: -0.0176, r_hip_yaw: 0.0439, r_hip_roll: 0.2216, r_hip_pitch: 0.7205, r_knee: 0.4526, r_ankle_pitch: -0.0537,
    r_ankle_roll: -0.1116}
- beat: 10.25
  pose: {head_pan: -0.0628, head_tilt: -0.2019, l_shoulder_pitch: 0.2467, l_shoulder_roll: 1.0074, l_elbow: 0.6055, r_shoulder_pitch: -0.6639, r_shoulder_roll: -1.2857, r_elbow: 1.4359, l_hip_yaw: 0.0365,
    l_hip_roll: 0.1431, l_hip_pitch: 0.5242, l_knee: 0.905, l_ankle_pitch: 0.6116, l_ankle_roll: -0.0199, r_hip_yaw: 0.0584, r_hip_roll: 0.2338, r_hip_pitch: 0.7407, r_knee: 0.4348, r_ankle_pitch: -0.0711,
    r_ankle_roll: -0.1131}
- beat: 10.375
  pose: {head_pan: -0.0764, head_tilt: -0.2068, l_shoulder_pitch: 0.1087, l_shoulder_roll: 0.8571, l_elbow: 0.6546, r_shoulder_pitch: -0.792, r_shoulder_roll: -1.3145, r_elbow: 1.3203, l_hip_yaw: 0.0526,
    l_hip_roll: 0.1522, l_hip_pitch: 0.5727, l_knee: 0.9335, l_ankle_pitch: 0.6187, l_ankle_roll: -0.0201, r_hip_yaw: 0.0769, r_hip_roll: 0.2417, r_hip_pitch: 0.7692, r_knee: 0.4148, r_ankle_pitch: -0.0916,
    r_ankle_roll: -0.1127}
- beat: 10.5
  pose: {head_pan: -0.0764, head_tilt: -0.2161, l_shoulder_pitch: 0.0121, l_shoulder_roll: 0.7092, l_elbow: 0.7451, r_shoulder_pitch: -0.9182, r_shoulder_roll: -1.3361, r_elbow: 1.176, l_hip_yaw: 0.0626,
    l_hip_roll: 0.1455, l_hip_pitch: 0.6048, l_knee: 0.9438, l_ankle_pitch: 0.6181, l_ankle_roll: -0.0141, r_hip_yaw: 0.0889, r_hip_roll: 0.2347, r_hip_pitch: 0.7933, r_knee: 0.4034, r_ankle_pitch: -0.1058,
    r_ankle_roll: -0.1069}
- beat: 10.625
  pose: {head_pan: -0.0707, head_tilt: -0.2159, l_shoulder_pitch: -0.0089, l_shoulder_roll: 0.5878, l_elbow: 0.8462, r_shoulder_pitch: -0.9705, r_shoulder_roll: -1.3616, r_elbow: 1.0293, l_hip_yaw: 0.0538,
    l_hip_roll: 0.1252, l_hip_pitch: 0.6141, l_knee: 0.9311, l_ankle_pitch: 0.606, l_ankle_roll: -0.0033, r_hip_yaw: 0.0812, r_hip_roll: 0.2153, r_hip_pitch: 0.8061, r_knee: 0.403, r_ankle_pitch: -0.1096,
    r_ankle_roll: -0.0973}
- beat: 10.75
  pose: {head_pan: -0.0633, head_tilt: -0.2014, l_shoulder_pitch: -0.0078, l_shoulder_roll: 0.5458, l_elbow: 0.9562, r_shoulder_pitch: -0.9163, r_shoulder_roll: -1.3186, r_elbow: 0.9019, l_hip_yaw: 0.041,
    l_hip_roll: 0.0946, l_hip_pitch: 0.6032, l_knee: 0.9007, l_ankle_pitch: 0.5882, l_ankle_roll: 0.0094, r_hip_yaw: 0.0688, r_hip_roll: 0.186, r_hip_pitch: 0.8115, r_knee: 0.4113, r_ankle_pitch: -0.1056,
    r_ankle_roll: -0.0861}
- beat: 10.875
  pose: {head_pan: -0.0542, head_tilt: -0.1707, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.6079, l_elbow: 1.0712, r_shoulder_pitch: -0.7907, r_shoulder_roll: -1.2093, r_elbow: 0.8205, l_hip_yaw: 0.0338,
    l_hip_roll: 0.0534, l_hip_pitch: 0.5703, l_knee: 0.8535, l_ankle_pitch: 0.5681, l_ankle_roll: 0.0229, r_hip_yaw: 0.0613, r_hip_roll: 0.1461, r_hip_pitch: 0.8115, r_knee: 0.4301, r_ankle_pitch: -0.0938,
    r_ankle_roll: -0.0737}
- beat: 11
  pose: {head_pan: -0.0418, head_tilt: -0.1244, l_shoulder_pitch: -0.0622, l_shoulder_roll: 0.7345, l_elbow: 1.1832, r_shoulder_pitch: -0.6424, r_shoulder_roll: -1.0703, r_elbow: 0.8033, l_hip_yaw: 0.0253,
    l_hip_roll: 0.0007, l_hip_pitch: 0.5191, l_knee: 0.7889, l_ankle_pitch: 0.5422, l_ankle_roll: 0.0385, r_hip_yaw: 0.0516, r_hip_roll: 0.0945, r_hip_pitch: 0.8091, r_knee: 0.4626, r_ankle_pitch: -0.0727,
    r_ankle_roll: -0.059}
- beat: 11.125
  pose: {head_pan: -0.0315, head_tilt: -0.0687, l_shoulder_pitch: -0.0427, l_shoulder_roll: 0.8524, l_elbow: 1.304, r_shoulder_pitch: -0.4915, r_shoulder_roll: -0.9214, r_elbow: 0.849, l_hip_yaw: 0.0042,
    l_hip_roll: -0.0583, l_hip_pitch: 0.4674, l_knee: 0.7161, l_ankle_pitch: 0.5081, l_ankle_roll: 0.0555, r_hip_yaw: 0.0293, r_hip_roll: 0.0359, r_hip_pitch: 0.8122, r_knee: 0.5067, r_ankle_pitch: -0.0463,
    r_ankle_roll: -0.0419}
- beat: 11.25
  pose: {head_pan: -0.0314, head_tilt: -0.0143, l_shoulder_pitch: 0.0133, l_shoulder_roll: 0.898, l_elbow: 1.4422, r_shoulder_pitch: -0.3404, r_shoulder_roll: -0.7706, r_elbow: 0.9194, l_hip_yaw: -0.0293,
    l_hip_roll: -0.1179, l_hip_pitch: 0.4341, l_knee: 0.6482, l_ankle_pitch: 0.4692, l_ankle_roll: 0.0729, r_hip_yaw: -0.0051, r_hip_roll: -0.0249, r_hip_pitch: 0.8298, r_knee: 0.555, r_ankle_pitch: -0.0213,
    r_ankle_roll: -0.0231}
- beat: 11.375
  pose: {head_pan: -0.0354, head_tilt: 0.0284, l_shoulder_pitch: 0.0759, l_shoulder_roll: 0.879, l_elbow: 1.5904, r_shoulder_pitch: -0.1894, r_shoulder_roll: -0.6198, r_elbow: 1.0033, l_hip_yaw: -0.0702,
    l_hip_roll: -0.1754, l_hip_pitch: 0.4178, l_knee: 0.5896, l_ankle_pitch: 0.4301, l_ankle_roll: 0.0897, r_hip_yaw: -0.0463, r_hip_roll: -0.085, r_hip_pitch: 0.8591, r_knee: 0.6058, r_ankle_pitch: 0.0019,
    r_ankle_roll: -0.0038}
- beat: 11.5
  pose: {head_pan: -0.0335, head_tilt: 0.0448, l_shoulder_pitch: 0.1559, l_shoulder_roll: 0.8886, l_elbow: 1.7402, r_shoulder_pitch: -0.0383, r_shoulder_roll: -0.4717, r_elbow: 1.1152, l_hip_yaw: -0.1126,
    l_hip_roll: -0.2157, l_hip_pitch: 0.4091, l_knee: 0.5497, l_ankle_pitch: 0.3997, l_ankle_roll: 0.1001, r_hip_yaw: -0.0892, r_hip_roll: -0.1281, r_hip_pitch: 0.8822, r_knee: 0.6506, r_ankle_pitch: 0.0235,
    r_ankle_roll: 0.0096}
- beat: 11.625
  pose: {head_pan: -0.0252, head_tilt: 0.033, l_shoulder_pitch: 0.2789, l_shoulder_roll: 0.9796, l_elbow: 1.8782, r_shoulder_pitch: 0.1128, r_shoulder_roll: -0.3477, r_elbow: 1.2452, l_hip_yaw: -0.1508,
    l_hip_roll: -0.2276, l_hip_pitch: 0.4048, l_knee: 0.534, l_ankle_pitch: 0.383, l_ankle_roll: 0.1009, r_hip_yaw: -0.1284, r_hip_roll: -0.142, r_hip_pitch: 0.8871, r_knee: 0.6769, r_ankle_pitch: 0.0395,
    r_ankle_roll: 0.0126}
- beat: 11.75
  pose: {head_pan: -0.0136, head_tilt: 0.0151, l_shoulder_pitch: 0.4241, l_shoulder_roll: 1.0759, l_elbow: 1.9645, r_shoulder_pitch: 0.2638, r_shoulder_roll: -0.2942, r_elbow: 1.3725, l_hip_yaw: -0.1801,
    l_hip_roll: -0.2265, l_hip_pitch: 0.3965, l_knee: 0.5312, l_ankle_pitch: 0.3768, l_ankle_roll: 0.0986, r_hip_yaw: -0.1591, r_hip_roll: -0.1422, r_hip_pitch: 0.878, r_knee: 0.6932, r_ankle_pitch: 0.0534,
    r_ankle_roll: 0.0118}
- beat: 11.875
  pose: {head_pan: -0.0004, head_tilt: 0.001, l_shoulder_pitch: 0.5746, l_shoulder_roll: 1.1024, l_elbow: 1.9529, r_shoulder_pitch: 0.4149, r_shoulder_roll: -0.3277, r_elbow: 1.4852, l_hip_yaw: -0.1999,
    l_hip_roll: -0.2228, l_hip_pitch: 0.3738, l_knee: 0.5347, l_ankle_pitch: 0.3803, l_ankle_roll: 0.0969, r_hip_yaw: -0.181, r_hip_roll: -0.1391, r_hip_pitch: 0.8542, r_knee: 0.7108, r_ankle_pitch: 0.0727,
    r_ankle_roll: 0.0111}
- beat: 12
  pose: {head_pan: 0.0144, head_tilt: -0.0121, l_shoulder_pitch: 0.7256, l_shoulder_roll: 1.0371, l_elbow: 1.848, r_shoulder_pitch: 0.566, r_shoulder_roll: -0.3883, r_elbow: 1.5393, l_hip_yaw: -0.2072,
    l_hip_roll: -0.222, l_hip_pitch: 0.3336, l_knee: 0.5415, l_ankle_pitch: 0.3929, l_ankle_roll: 0.0969, r_hip_yaw: -0.1914, r_hip_roll: -0.1382, r_hip_pitch: 0.8179, r_knee: 0.7348, r_ankle_pitch: 0.099,
    r_ankle_roll: 0.0116}
- beat: 12.125
  pose: {head_pan: 0.0282, head_tilt: -0.0256, l_shoulder_pitch: 0.8767, l_shoulder_roll: 0.9302, l_elbow: 1.7048, r_shoulder_pitch: 0.717, r_shoulder_roll: -0.3856, r_elbow: 1.4871, l_hip_yaw: -0.1927,
    l_hip_roll: -0.2305, l_hip_pitch: 0.2856, l_knee: 0.5474, l_ankle_pitch: 0.4098, l_ankle_roll: 0.1, r_hip_yaw: -0.18, r_hip_roll: -0.1457, r_hip_pitch: 0.7841, r_knee: 0.7622, r_ankle_pitch: 0.1237,
    r_ankle_roll: 0.0142}
- beat: 12.25
  pose: {head_pan: 0.0302, head_tilt: -0.0354, l_shoulder_pitch: 1.0277, l_shoulder_roll: 0.8688, l_elbow: 1.5638, r_shoulder_pitch: 0.8666, r_shoulder_roll: -0.3381, r_elbow: 1.3904, l_hip_yaw: -0.1559,
    l_hip_roll: -0.244, l_hip_pitch: 0.2442, l_knee: 0.5507, l_ankle_pitch: 0.4265, l_ankle_roll: 0.1049, r_hip_yaw: -0.1454, r_hip_roll: -0.1574, r_hip_pitch: 0.764, r_knee: 0.7838, r_ankle_pitch: 0.1377,
    r_ankle_roll: 0.0176}
- beat: 12.375
  pose: {head_pan: 0.0126, head_tilt: -0.0406, l_shoulder_pitch: 1.1775, l_shoulder_roll: 0.9072, l_elbow: 1.4653, r_shoulder_pitch: 1.004, r_shoulder_roll: -0.3293, r_elbow: 1.3477, l_hip_yaw: -0.1063,
    l_hip_roll: -0.2534, l_hip_pitch: 0.2126, l_knee: 0.553, l_ankle_pitch: 0.443, l_ankle_roll: 0.109, r_hip_yaw: -0.0971, r_hip_roll: -0.1648, r_hip_pitch: 0.7542, r_knee: 0.7955, r_ankle_pitch: 0.142,
    r_ankle_roll: 0.0199}
- beat: 12.5
  pose: {head_pan: -0.0121, head_tilt: -0.0415, l_shoulder_pitch: 1.3178, l_shoulder_roll: 1.0275, l_elbow: 1.4675, r_shoulder_pitch: 1.0896, r_shoulder_roll: -0.3978, r_elbow: 1.4135, l_hip_yaw: -0.0579,
    l_hip_roll: -0.2599, l_hip_pitch: 0.1888, l_knee: 0.5526, l_ankle_pitch: 0.4579, l_ankle_roll: 0.113, r_hip_yaw: -0.0493, r_hip_roll: -0.17, r_hip_pitch: 0.7516, r_knee: 0.8032, r_ankle_pitch: 0.144,
    r_ankle_roll: 0.0227}
- beat: 12.625
  pose: {head_pan: -0.0284, head_tilt: -0.0476, l_shoulder_pitch: 1.4238, l_shoulder_roll: 1.1725, l_elbow: 1.5714, r_shoulder_pitch: 1.0672, r_shoulder_roll: -0.5007, r_elbow: 1.5464, l_hip_yaw: -0.0222,
    l_hip_roll: -0.2727, l_hip_pitch: 0.1715, l_knee: 0.5461, l_ankle_pitch: 0.4671, l_ankle_roll: 0.1192, r_hip_yaw: -0.0138, r_hip_roll: -0.1829, r_hip_pitch: 0.7579, r_knee: 0.8171, r_ankle_pitch: 0.1499,
    r_ankle_roll: 0.029}
- beat: 12.75
  pose: {head_pan: -0.0374, head_tilt: -0.0716, l_shoulder_pitch: 1.5061, l_shoulder_roll: 1.3068, l_elbow: 1.7051, r_shoulder_pitch: 0.9585, r_shoulder_roll: -0.5873, r_elbow: 1.6859, l_hip_yaw: 0.0047,
    l_hip_roll: -0.2904, l_hip_pitch: 0.1523, l_knee: 0.5368, l_ankle_pitch: 0.4741, l_ankle_roll: 0.1263, r_hip_yaw: 0.0128, r_hip_roll: -0.2016, r_hip_pitch: 0.7656, r_knee: 0.8403, r_ankle_pitch: 0.1625,
    r_ankle_roll: 0.0372}
- beat: 12.875
  pose: {head_pan: -0.0364, head_tilt: -0.1107, l_shoulder_pitch: 1.6106, l_shoulder_roll: 1.3961, l_elbow: 1.8041, r_shoulder_pitch: 0.8144, r_shoulder_roll: -0.6245, r_elbow: 1.7848, l_hip_yaw: 0.0347,
    l_hip_roll: -0.3113, l_hip_pitch: 0.1182, l_knee: 0.5276, l_ankle_pitch: 0.4854, l_ankle_roll: 0.1337, r_hip_yaw: 0.0416, r_hip_roll: -0.2243, r_hip_pitch: 0.7661, r_knee: 0.8777, r_ankle_pitch: 0.1859,
    r_ankle_roll: 0.0464}
- beat: 13
  pose: {head_pan: -0.0228, head_tilt: -0.1491, l_shoulder_pitch: 1.7492, l_shoulder_roll: 1.3989, l_elbow: 1.8026, r_shoulder_pitch: 0.6638, r_shoulder_roll: -0.6017, r_elbow: 1.7889, l_hip_yaw: 0.0749,
    l_hip_roll: -0.3388, l_hip_pitch: 0.0641, l_knee: 0.5191, l_ankle_pitch: 0.5026, l_ankle_roll: 0.1423, r_hip_yaw: 0.0792, r_hip_roll: -0.2546, r_hip_pitch: 0.7588, r_knee: 0.9336, r_ankle_pitch: 0.2214,
    r_ankle_roll: 0.058}
- beat: 13.125
  pose: {head_pan: -0.0005, head_tilt: -0.17, l_shoulder_pitch: 1.8988, l_shoulder_roll: 1.3159, l_elbow: 1.6996, r_shoulder_pitch: 0.5128, r_shoulder_roll: -0.5462, r_elbow: 1.7256, l_hip_yaw: 0.1189,
    l_hip_roll: -0.3644, l_hip_pitch: 0.0094, l_knee: 0.5128, l_ankle_pitch: 0.5205, l_ankle_roll: 0.1496, r_hip_yaw: 0.1204, r_hip_roll: -0.2838, r_hip_pitch: 0.7502, r_knee: 0.9884, r_ankle_pitch: 0.2549,
    r_ankle_roll: 0.0689}
- beat: 13.25
  pose: {head_pan: 0.0247, head_tilt: -0.1666, l_shoulder_pitch: 2.0475, l_shoulder_roll: 1.2207, l_elbow: 1.5655, r_shoulder_pitch: 0.3633, r_shoulder_roll: -0.4837, r_elbow: 1.6878, l_hip_yaw: 0.1493,
    l_hip_roll: -0.3709, l_hip_pitch: -0.0183, l_knee: 0.5112, l_ankle_pitch: 0.532, l_ankle_roll: 0.1501, r_hip_yaw: 0.1495, r_hip_roll: -0.2919, r_hip_pitch: 0.7454, r_knee: 1.0115, r_ankle_pitch: 0.2684,
    r_ankle_roll: 0.0712}
- beat: 13.375
  pose: {head_pan: 0.0457, head_tilt: -0.1475, l_shoulder_pitch: 2.1788, l_shoulder_roll: 1.1928, l_elbow: 1.4642, r_shoulder_pitch: 0.2255, r_shoulder_roll: -0.4303, r_elbow: 1.6901, l_hip_yaw: 0.1513,
    l_hip_roll: -0.3532, l_hip_pitch: -0.0154, l_knee: 0.5145, l_ankle_pitch: 0.5355, l_ankle_roll: 0.1425, r_hip_yaw: 0.1518, r_hip_roll: -0.2725, r_hip_pitch: 0.7409, r_knee: 0.9991, r_ankle_pitch: 0.2637,
    r_ankle_roll: 0.0619}
- beat: 13.5
  pose: {head_pan: 0.0576, head_tilt: -0.1337, l_shoulder_pitch: 2.242, l_shoulder_roll: 1.2453, l_elbow: 1.4607, r_shoulder_pitch: 0.1325, r_shoulder_roll: -0.4288, r_elbow: 1.6797, l_hip_yaw: 0.128, l_hip_roll: -0.3289,
    l_hip_pitch: 0.0004, l_knee: 0.5192, l_ankle_pitch: 0.5335, l_ankle_roll: 0.1339, r_hip_yaw: 0.1293, r_hip_roll: -0.2449, r_hip_pitch: 0.7338, r_knee: 0.9762, r_ankle_pitch: 0.2569, r_ankle_roll: 0.0498}
- beat: 13.625
  pose: {head_pan: 0.0577, head_tilt: -0.1365, l_shoulder_pitch: 2.1903, l_shoulder_roll: 1.2927, l_elbow: 1.5453, r_shoulder_pitch: 0.1079, r_shoulder_roll: -0.5035, r_elbow: 1.6383, l_hip_yaw: 0.0968,
    l_hip_roll: -0.31, l_hip_pitch: 0.0254, l_knee: 0.5252, l_ankle_pitch: 0.5271, l_ankle_roll: 0.1291, r_hip_yaw: 0.0993, r_hip_roll: -0.2233, r_hip_pitch: 0.7302, r_knee: 0.9485, r_ankle_pitch: 0.245,
    r_ankle_roll: 0.0423}
- beat: 13.75
  pose: {head_pan: 0.0423, head_tilt: -0.1518, l_shoulder_pitch: 2.0653, l_shoulder_roll: 1.3049, l_elbow: 1.6141, r_shoulder_pitch: 0.1124, r_shoulder_roll: -0.6169, r_elbow: 1.6225, l_hip_yaw: 0.071,
    l_hip_roll: -0.2779, l_hip_pitch: 0.0659, l_knee: 0.539, l_ankle_pitch: 0.5201, l_ankle_roll: 0.1206, r_hip_yaw: 0.0753, r_hip_roll: -0.1883, r_hip_pitch: 0.7275, r_knee: 0.8964, r_ankle_pitch: 0.2151,
    r_ankle_roll: 0.0309}
- beat: 13.875
  pose: {head_pan: 0.0214, head_tilt: -0.1742, l_shoulder_pitch: 1.9172, l_shoulder_roll: 1.2987, l_elbow: 1.5885, r_shoulder_pitch: 0.1013, r_shoulder_roll: -0.7459, r_elbow: 1.6788, l_hip_yaw: 0.0597,
    l_hip_roll: -0.2309, l_hip_pitch: 0.1085, l_knee: 0.5599, l_ankle_pitch: 0.5183, l_ankle_roll: 0.1062, r_hip_yaw: 0.066, r_hip_roll: -0.1384, r_hip_pitch: 0.7199, r_knee: 0.8284, r_ankle_pitch: 0.1743,
    r_ankle_roll: 0.0134}
- beat: 14
  pose: {head_pan: 0.0159, head_tilt: -0.1973, l_shoulder_pitch: 1.7663, l_shoulder_roll: 1.265, l_elbow: 1.473, r_shoulder_pitch: 0.0443, r_shoulder_roll: -0.8827, r_elbow: 1.7994, l_hip_yaw: 0.0631, l_hip_roll: -0.1908,
    l_hip_pitch: 0.1355, l_knee: 0.5792, l_ankle_pitch: 0.5217, l_ankle_roll: 0.0931, r_hip_yaw: 0.0706, r_hip_roll: -0.0963, r_hip_pitch: 0.7098, r_knee: 0.7745, r_ankle_pitch: 0.1417, r_ankle_roll: -0.0017}
- beat: 14.125
  pose: {head_pan: 0.0249, head_tilt: -0.2129, l_shoulder_pitch: 1.6152, l_shoulder_roll: 1.2178, l_elbow: 1.3269, r_shoulder_pitch: -0.0628, r_shoulder_roll: -1.0026, r_elbow: 1.9333, l_hip_yaw: 0.0687,
    l_hip_roll: -0.165, l_hip_pitch: 0.1552, l_knee: 0.5946, l_ankle_pitch: 0.5251, l_ankle_roll: 0.0841, r_hip_yaw: 0.0769, r_hip_roll: -0.0697, r_hip_pitch: 0.7044, r_knee: 0.7383, r_ankle_pitch: 0.1187,
    r_ankle_roll: -0.0116}
- beat: 14.25
  pose: {head_pan: 0.03, head_tilt: -0.218, l_shoulder_pitch: 1.4642, l_shoulder_roll: 1.1494, l_elbow: 1.1762, r_shoulder_pitch: -0.1756, r_shoulder_roll: -1.0936, r_elbow: 2.0236, l_hip_yaw: 0.0691, l_hip_roll: -0.1438,
    l_hip_pitch: 0.1834, l_knee: 0.6121, l_ankle_pitch: 0.5264, l_ankle_roll: 0.0766, r_hip_yaw: 0.0785, r_hip_roll: -0.048, r_hip_pitch: 0.705, r_knee: 0.7021, r_ankle_pitch: 0.0939, r_ankle_roll: -0.0196}
- beat: 14.375
  pose: {head_pan: 0.0213, head_tilt: -0.2175, l_shoulder_pitch: 1.3131, l_shoulder_roll: 1.0372, l_elbow: 1.0252, r_shoulder_pitch: -0.223, r_shoulder_roll: -1.1838, r_elbow: 2.0189, l_hip_yaw: 0.0662,
    l_hip_roll: -0.1206, l_hip_pitch: 0.2205, l_knee: 0.6363, l_ankle_pitch: 0.5278, l_ankle_roll: 0.0696, r_hip_yaw: 0.077, r_hip_roll: -0.0245, r_hip_pitch: 0.707, r_knee: 0.6602, r_ankle_pitch: 0.0645,
    r_ankle_roll: -0.0272}
- beat: 14.5
  pose: {head_pan: 0.0026, head_tilt: -0.221, l_shoulder_pitch: 1.162, l_shoulder_roll: 0.8943, l_elbow: 0.8741, r_shoulder_pitch: -0.1584, r_shoulder_roll: -1.2904, r_elbow: 1.9167, l_hip_yaw: 0.0584,
    l_hip_roll: -0.0935, l_hip_pitch: 0.2582, l_knee: 0.6665, l_ankle_pitch: 0.5319, l_ankle_roll: 0.0625, r_hip_yaw: 0.0704, r_hip_roll: 0.0031, r_hip_pitch: 0.7052, r_knee: 0.6193, r_ankle_pitch: 0.0372,
    r_ankle_roll: -0.0348}
- beat: 14.625
  pose: {head_pan: -0.0125, head_tilt: -0.2295, l_shoulder_pitch: 1.0109, l_shoulder_roll: 0.7445, l_elbow: 0.724, r_shoulder_pitch: -0.0377, r_shoulder_roll: -1.3591, r_elbow: 1.7749, l_hip_yaw: 0.0366,
    l_hip_roll: -0.0658, l_hip_pitch: 0.2972, l_knee: 0.696, l_ankle_pitch: 0.534, l_ankle_roll: 0.0557, r_hip_yaw: 0.0498, r_hip_roll: 0.0312, r_hip_pitch: 0.7034, r_knee: 0.5852, r_ankle_pitch: 0.0169,
    r_ankle_roll: -0.0421}
- beat: 14.75
  pose: {head_pan: -0.0145, head_tilt: -0.241, l_shoulder_pitch: 0.8599, l_shoulder_roll: 0.598, l_elbow: 0.5821, r_shoulder_pitch: 0.0497, r_shoulder_roll: -1.3437, r_elbow: 1.633, l_hip_yaw: -0.0018,
    l_hip_roll: -0.0423, l_hip_pitch: 0.3412, l_knee: 0.7177, l_ankle_pitch: 0.5288, l_ankle_roll: 0.0502, r_hip_yaw: 0.0131, r_hip_roll: 0.0545, r_hip_pitch: 0.7083, r_knee: 0.5583, r_ankle_pitch: 0.0024,
    r_ankle_roll: -0.0477}
- beat: 14.875
  pose: {head_pan: -0.0023, head_tilt: -0.2525, l_shoulder_pitch: 0.7088, l_shoulder_roll: 0.4728, l_elbow: 0.4708, r_shoulder_pitch: 0.0378, r_shoulder_roll: -1.25, r_elbow: 1.5297, l_hip_yaw: -0.0524,
    l_hip_roll: -0.0274, l_hip_pitch: 0.3906, l_knee: 0.7254, l_ankle_pitch: 0.5128, l_ankle_roll: 0.0468, r_hip_yaw: -0.0352, r_hip_roll: 0.0682, r_hip_pitch: 0.725, r_knee: 0.5383, r_ankle_pitch: -0.0083,
    r_ankle_roll: -0.0505}
- beat: 15
  pose: {head_pan: 0.017, head_tilt: -0.2586, l_shoulder_pitch: 0.5577, l_shoulder_roll: 0.4061, l_elbow: 0.422, r_shoulder_pitch: -0.071, r_shoulder_roll: -1.1245, r_elbow: 1.5283, l_hip_yaw: -0.1062,
    l_hip_roll: -0.0195, l_hip_pitch: 0.4425, l_knee: 0.7184, l_ankle_pitch: 0.4878, l_ankle_roll: 0.0438, r_hip_yaw: -0.0861, r_hip_roll: 0.0739, r_hip_pitch: 0.7535, r_knee: 0.5237, r_ankle_pitch: -0.0173,
    r_ankle_roll: -0.0518}
- beat: 15.125
  pose: {head_pan: 0.0313, head_tilt: -0.2582, l_shoulder_pitch: 0.4067, l_shoulder_roll: 0.4141, l_elbow: 0.4318, r_shoulder_pitch: -0.1993, r_shoulder_roll: -1.0442, r_elbow: 1.6253, l_hip_yaw: -0.1576,
    l_hip_roll: -0.0072, l_hip_pitch: 0.4903, l_knee: 0.7068, l_ankle_pitch: 0.462, l_ankle_roll: 0.0377, r_hip_yaw: -0.135, r_hip_roll: 0.083, r_hip_pitch: 0.7824, r_knee: 0.5119, r_ankle_pitch: -0.024,
    r_ankle_roll: -0.0554}
- beat: 15.25
  pose: {head_pan: 0.0356, head_tilt: -0.2526, l_shoulder_pitch: 0.2556, l_shoulder_roll: 0.4723, l_elbow: 0.4789, r_shoulder_pitch: -0.2753, r_shoulder_roll: -1.0605, r_elbow: 1.744, l_hip_yaw: -0.2086,
    l_hip_roll: 0.0078, l_hip_pitch: 0.5284, l_knee: 0.6922, l_ankle_pitch: 0.4369, l_ankle_roll: 0.0301, r_hip_yaw: -0.1845, r_hip_roll: 0.094, r_hip_pitch: 0.8061, r_knee: 0.5056, r_ankle_pitch: -0.0261,
    r_ankle_roll: -0.0594}
- beat: 15.375
  pose: {head_pan: 0.0304, head_tilt: -0.2471, l_shoulder_pitch: 0.1052, l_shoulder_roll: 0.5393, l_elbow: 0.555, r_shoulder_pitch: -0.2489, r_shoulder_roll: -1.1382, r_elbow: 1.8031, l_hip_yaw: -0.2558,
    l_hip_roll: 0.013, l_hip_pitch: 0.5491, l_knee: 0.6701, l_ankle_pitch: 0.4117, l_ankle_roll: 0.0263, r_hip_yaw: -0.2312, r_hip_roll: 0.0951, r_hip_pitch: 0.8243, r_knee: 0.5105, r_ankle_pitch: -0.0218,
    r_ankle_roll: -0.0594}
- beat: 15.5
  pose: {head_pan: 0.0158, head_tilt: -0.2465, l_shoulder_pitch: -0.0381, l_shoulder_roll: 0.5802, l_elbow: 0.6618, r_shoulder_pitch: -0.1321, r_shoulder_roll: -1.1665, r_elbow: 1.7486, l_hip_yaw: -0.2913,
    l_hip_roll: 0.0057, l_hip_pitch: 0.5472, l_knee: 0.6447, l_ankle_pitch: 0.3922, l_ankle_roll: 0.0279, r_hip_yaw: -0.2673, r_hip_roll: 0.0846, r_hip_pitch: 0.8322, r_knee: 0.5265, r_ankle_pitch: -0.0099,
    r_ankle_roll: -0.0546}
- beat: 15.625
  pose: {head_pan: -0.0054, head_tilt: -0.247, l_shoulder_pitch: -0.1501, l_shoulder_roll: 0.5946, l_elbow: 0.7947, r_shoulder_pitch: 0.0138, r_shoulder_roll: -1.1109, r_elbow: 1.6262, l_hip_yaw: -0.3164,
    l_hip_roll: 0.0052, l_hip_pitch: 0.5355, l_knee: 0.6326, l_ankle_pitch: 0.385, l_ankle_roll: 0.0276, r_hip_yaw: -0.2937, r_hip_roll: 0.0818, r_hip_pitch: 0.8251, r_knee: 0.5402, r_ankle_pitch: 0.0039,
    r_ankle_roll: -0.0522}
- beat: 15.75
  pose: {head_pan: -0.0233, head_tilt: -0.2455, l_shoulder_pitch: -0.2112, l_shoulder_roll: 0.5859, l_elbow: 0.9398, r_shoulder_pitch: 0.1635, r_shoulder_roll: -1.0579, r_elbow: 1.509, l_hip_yaw: -0.3356,
    l_hip_roll: 0.0199, l_hip_pitch: 0.5293, l_knee: 0.6381, l_ankle_pitch: 0.3869, l_ankle_roll: 0.0226, r_hip_yaw: -0.3143, r_hip_roll: 0.0943, r_hip_pitch: 0.8098, r_knee: 0.5425, r_ankle_pitch: 0.0121,
    r_ankle_roll: -0.0548}
- beat: 15.875
  pose: {head_pan: -0.0293, head_tilt: -0.242, l_shoulder_pitch: -0.2333, l_shoulder_roll: 0.5591, l_elbow: 1.0791, r_shoulder_pitch: 0.306, r_shoulder_roll: -1.0847, r_elbow: 1.4582, l_hip_yaw: -0.352,
    l_hip_roll: 0.0434, l_hip_pitch: 0.5348, l_knee: 0.6527, l_ankle_pitch: 0.3906, l_ankle_roll: 0.0147, r_hip_yaw: -0.3317, r_hip_roll: 0.1155, r_hip_pitch: 0.7969, r_knee: 0.5348, r_ankle_pitch: 0.0124,
    r_ankle_roll: -0.0602}
- beat: 16
  pose: {head_pan: -0.0259, head_tilt: -0.2376, l_shoulder_pitch: -0.2378, l_shoulder_roll: 0.5359, l_elbow: 1.1817, r_shoulder_pitch: 0.4146, r_shoulder_roll: -1.1623, r_elbow: 1.4869, l_hip_yaw: -0.3663,
    l_hip_roll: 0.0658, l_hip_pitch: 0.5473, l_knee: 0.6655, l_ankle_pitch: 0.3916, l_ankle_roll: 0.0071, r_hip_yaw: -0.3466, r_hip_roll: 0.1357, r_hip_pitch: 0.7914, r_knee: 0.5249, r_ankle_pitch: 0.0088,
    r_ankle_roll: -0.0655}
