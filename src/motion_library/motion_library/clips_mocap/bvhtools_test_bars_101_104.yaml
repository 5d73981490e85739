# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_101_104
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 101-104, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0916, head_tilt: -0.1843, l_shoulder_pitch: 0.6074, l_shoulder_roll: 0.2119, l_elbow: 1.8397, r_shoulder_pitch: 1.4584, r_shoulder_roll: 0.2, r_elbow: 0.9297, l_hip_yaw: -0.1963, l_hip_roll: 0.0649,
    l_hip_pitch: 0.6701, l_knee: 0.7438, l_ankle_pitch: 0.0932, l_ankle_roll: -0.0041, r_hip_yaw: -0.1945, r_hip_roll: 0.1562, r_hip_pitch: 0.0608, r_knee: 0.6187, r_ankle_pitch: 0.5776, r_ankle_roll: -0.0954}
- beat: 0.125
  pose: {head_pan: -0.0916, head_tilt: -0.1838, l_shoulder_pitch: 0.6031, l_shoulder_roll: 0.2105, l_elbow: 1.8384, r_shoulder_pitch: 1.4541, r_shoulder_roll: 0.2, r_elbow: 0.9304, l_hip_yaw: -0.1942, l_hip_roll: 0.0647,
    l_hip_pitch: 0.6686, l_knee: 0.7462, l_ankle_pitch: 0.0955, l_ankle_roll: -0.0039, r_hip_yaw: -0.1926, r_hip_roll: 0.1561, r_hip_pitch: 0.0585, r_knee: 0.6182, r_ankle_pitch: 0.5777, r_ankle_roll: -0.0954}
- beat: 0.25
  pose: {head_pan: -0.0914, head_tilt: -0.1823, l_shoulder_pitch: 0.5972, l_shoulder_roll: 0.2072, l_elbow: 1.8354, r_shoulder_pitch: 1.4488, r_shoulder_roll: 0.2, r_elbow: 0.9303, l_hip_yaw: -0.1899, l_hip_roll: 0.0639,
    l_hip_pitch: 0.6666, l_knee: 0.7484, l_ankle_pitch: 0.0981, l_ankle_roll: -0.0034, r_hip_yaw: -0.1883, r_hip_roll: 0.1557, r_hip_pitch: 0.0568, r_knee: 0.6179, r_ankle_pitch: 0.5775, r_ankle_roll: -0.0951}
- beat: 0.375
  pose: {head_pan: -0.0911, head_tilt: -0.1783, l_shoulder_pitch: 0.597, l_shoulder_roll: 0.2026, l_elbow: 1.8293, r_shoulder_pitch: 1.4465, r_shoulder_roll: 0.2, r_elbow: 0.9282, l_hip_yaw: -0.1794, l_hip_roll: 0.0617,
    l_hip_pitch: 0.6662, l_knee: 0.744, l_ankle_pitch: 0.0966, l_ankle_roll: -0.0021, r_hip_yaw: -0.1776, r_hip_roll: 0.1541, r_hip_pitch: 0.0635, r_knee: 0.6198, r_ankle_pitch: 0.5752, r_ankle_roll: -0.0945}
- beat: 0.5
  pose: {head_pan: -0.0915, head_tilt: -0.1779, l_shoulder_pitch: 0.6065, l_shoulder_roll: 0.2029, l_elbow: 1.8265, r_shoulder_pitch: 1.4481, r_shoulder_roll: 0.2, r_elbow: 0.928, l_hip_yaw: -0.157, l_hip_roll: 0.0587,
    l_hip_pitch: 0.6698, l_knee: 0.7297, l_ankle_pitch: 0.0884, l_ankle_roll: -0.0002, r_hip_yaw: -0.1543, r_hip_roll: 0.1523, r_hip_pitch: 0.0852, r_knee: 0.6246, r_ankle_pitch: 0.5683, r_ankle_roll: -0.0938}
- beat: 0.625
  pose: {head_pan: -0.0932, head_tilt: -0.1849, l_shoulder_pitch: 0.6159, l_shoulder_roll: 0.2037, l_elbow: 1.8267, r_shoulder_pitch: 1.4551, r_shoulder_roll: 0.2, r_elbow: 0.9279, l_hip_yaw: -0.1287, l_hip_roll: 0.0572,
    l_hip_pitch: 0.6744, l_knee: 0.7164, l_ankle_pitch: 0.0813, l_ankle_roll: 0.0014, r_hip_yaw: -0.1249, r_hip_roll: 0.1521, r_hip_pitch: 0.109, r_knee: 0.6284, r_ankle_pitch: 0.5591, r_ankle_roll: -0.0936}
- beat: 0.75
  pose: {head_pan: -0.0941, head_tilt: -0.1879, l_shoulder_pitch: 0.6259, l_shoulder_roll: 0.2014, l_elbow: 1.8243, r_shoulder_pitch: 1.4649, r_shoulder_roll: 0.2, r_elbow: 0.927, l_hip_yaw: -0.1097, l_hip_roll: 0.0554,
    l_hip_pitch: 0.6781, l_knee: 0.7062, l_ankle_pitch: 0.0754, l_ankle_roll: 0.0027, r_hip_yaw: -0.1052, r_hip_roll: 0.151, r_hip_pitch: 0.1267, r_knee: 0.6317, r_ankle_pitch: 0.5529, r_ankle_roll: -0.093}
- beat: 0.875
  pose: {head_pan: -0.0939, head_tilt: -0.1878, l_shoulder_pitch: 0.6332, l_shoulder_roll: 0.2009, l_elbow: 1.8231, r_shoulder_pitch: 1.4709, r_shoulder_roll: 0.2, r_elbow: 0.928, l_hip_yaw: -0.1, l_hip_roll: 0.0527,
    l_hip_pitch: 0.6806, l_knee: 0.6979, l_ankle_pitch: 0.0703, l_ankle_roll: 0.004, r_hip_yaw: -0.0948, r_hip_roll: 0.1487, r_hip_pitch: 0.1387, r_knee: 0.6349, r_ankle_pitch: 0.5497, r_ankle_roll: -0.0921}
- beat: 1
  pose: {head_pan: -0.0935, head_tilt: -0.1875, l_shoulder_pitch: 0.6372, l_shoulder_roll: 0.202, l_elbow: 1.823, r_shoulder_pitch: 1.4741, r_shoulder_roll: 0.2, r_elbow: 0.9292, l_hip_yaw: -0.0945, l_hip_roll: 0.0505,
    l_hip_pitch: 0.682, l_knee: 0.6923, l_ankle_pitch: 0.0668, l_ankle_roll: 0.0049, r_hip_yaw: -0.0891, r_hip_roll: 0.1467, r_hip_pitch: 0.1462, r_knee: 0.6373, r_ankle_pitch: 0.5481, r_ankle_roll: -0.0914}
- beat: 1.125
  pose: {head_pan: -0.0931, head_tilt: -0.1875, l_shoulder_pitch: 0.6406, l_shoulder_roll: 0.204, l_elbow: 1.8234, r_shoulder_pitch: 1.4772, r_shoulder_roll: 0.2, r_elbow: 0.9304, l_hip_yaw: -0.0891, l_hip_roll: 0.0481,
    l_hip_pitch: 0.6834, l_knee: 0.6865, l_ankle_pitch: 0.0632, l_ankle_roll: 0.006, r_hip_yaw: -0.0832, r_hip_roll: 0.1444, r_hip_pitch: 0.154, r_knee: 0.6398, r_ankle_pitch: 0.5465, r_ankle_roll: -0.0906}
- beat: 1.25
  pose: {head_pan: -0.0923, head_tilt: -0.1879, l_shoulder_pitch: 0.6451, l_shoulder_roll: 0.2093, l_elbow: 1.8245, r_shoulder_pitch: 1.4824, r_shoulder_roll: 0.2, r_elbow: 0.932, l_hip_yaw: -0.0797, l_hip_roll: 0.0436,
    l_hip_pitch: 0.6855, l_knee: 0.6769, l_ankle_pitch: 0.0574, l_ankle_roll: 0.0078, r_hip_yaw: -0.0732, r_hip_roll: 0.1403, r_hip_pitch: 0.1668, r_knee: 0.6443, r_ankle_pitch: 0.544, r_ankle_roll: -0.0891}
- beat: 1.375
  pose: {head_pan: -0.091, head_tilt: -0.1885, l_shoulder_pitch: 0.649, l_shoulder_roll: 0.2177, l_elbow: 1.8256, r_shoulder_pitch: 1.4885, r_shoulder_roll: 0.2, r_elbow: 0.932, l_hip_yaw: -0.0648, l_hip_roll: 0.0367,
    l_hip_pitch: 0.6872, l_knee: 0.6646, l_ankle_pitch: 0.0506, l_ankle_roll: 0.0106, r_hip_yaw: -0.0576, r_hip_roll: 0.1337, r_hip_pitch: 0.1836, r_knee: 0.6505, r_ankle_pitch: 0.5406, r_ankle_roll: -0.0867}
- beat: 1.5
  pose: {head_pan: -0.0898, head_tilt: -0.1864, l_shoulder_pitch: 0.6467, l_shoulder_roll: 0.2212, l_elbow: 1.826, r_shoulder_pitch: 1.4879, r_shoulder_roll: 0.2, r_elbow: 0.9318, l_hip_yaw: -0.0474, l_hip_roll: 0.0283,
    l_hip_pitch: 0.6856, l_knee: 0.6559, l_ankle_pitch: 0.0476, l_ankle_roll: 0.014, r_hip_yaw: -0.0398, r_hip_roll: 0.1257, r_hip_pitch: 0.1959, r_knee: 0.6563, r_ankle_pitch: 0.5382, r_ankle_roll: -0.0837}
- beat: 1.625
  pose: {head_pan: -0.0901, head_tilt: -0.1818, l_shoulder_pitch: 0.6411, l_shoulder_roll: 0.2197, l_elbow: 1.8272, r_shoulder_pitch: 1.4874, r_shoulder_roll: 0.2, r_elbow: 0.9311, l_hip_yaw: -0.03, l_hip_roll: 0.0176,
    l_hip_pitch: 0.6808, l_knee: 0.6489, l_ankle_pitch: 0.0468, l_ankle_roll: 0.0183, r_hip_yaw: -0.0222, r_hip_roll: 0.1154, r_hip_pitch: 0.2045, r_knee: 0.6627, r_ankle_pitch: 0.5374, r_ankle_roll: -0.0798}
- beat: 1.75
  pose: {head_pan: -0.0915, head_tilt: -0.1781, l_shoulder_pitch: 0.6452, l_shoulder_roll: 0.2181, l_elbow: 1.826, r_shoulder_pitch: 1.4909, r_shoulder_roll: 0.2, r_elbow: 0.9302, l_hip_yaw: -0.0162, l_hip_roll: 0.008,
    l_hip_pitch: 0.6771, l_knee: 0.6419, l_ankle_pitch: 0.0452, l_ankle_roll: 0.0221, r_hip_yaw: -0.0083, r_hip_roll: 0.106, r_hip_pitch: 0.2128, r_knee: 0.669, r_ankle_pitch: 0.5371, r_ankle_roll: -0.0763}
- beat: 1.875
  pose: {head_pan: -0.0925, head_tilt: -0.1766, l_shoulder_pitch: 0.6504, l_shoulder_roll: 0.2181, l_elbow: 1.8244, r_shoulder_pitch: 1.4936, r_shoulder_roll: 0.2, r_elbow: 0.9302, l_hip_yaw: -0.0079, l_hip_roll: 0.0022,
    l_hip_pitch: 0.6746, l_knee: 0.6381, l_ankle_pitch: 0.0446, l_ankle_roll: 0.0243, r_hip_yaw: 0.0001, r_hip_roll: 0.1004, r_hip_pitch: 0.2173, r_knee: 0.6728, r_ankle_pitch: 0.537, r_ankle_roll: -0.0741}
- beat: 2
  pose: {head_pan: -0.0931, head_tilt: -0.1764, l_shoulder_pitch: 0.6532, l_shoulder_roll: 0.2185, l_elbow: 1.8235, r_shoulder_pitch: 1.4949, r_shoulder_roll: 0.2, r_elbow: 0.9305, l_hip_yaw: -0.0031, l_hip_roll: -0.0006,
    l_hip_pitch: 0.6728, l_knee: 0.6368, l_ankle_pitch: 0.0449, l_ankle_roll: 0.0254, r_hip_yaw: 0.0049, r_hip_roll: 0.0975, r_hip_pitch: 0.2188, r_knee: 0.6745, r_ankle_pitch: 0.537, r_ankle_roll: -0.0731}
- beat: 2.125
  pose: {head_pan: -0.0937, head_tilt: -0.1766, l_shoulder_pitch: 0.6556, l_shoulder_roll: 0.2191, l_elbow: 1.8227, r_shoulder_pitch: 1.4961, r_shoulder_roll: 0.2, r_elbow: 0.9309, l_hip_yaw: 0.0017, l_hip_roll: -0.0031,
    l_hip_pitch: 0.6709, l_knee: 0.6362, l_ankle_pitch: 0.0458, l_ankle_roll: 0.0264, r_hip_yaw: 0.0096, r_hip_roll: 0.0951, r_hip_pitch: 0.2196, r_knee: 0.6757, r_ankle_pitch: 0.537, r_ankle_roll: -0.0721}
- beat: 2.25
  pose: {head_pan: -0.0946, head_tilt: -0.1779, l_shoulder_pitch: 0.6575, l_shoulder_roll: 0.2202, l_elbow: 1.8218, r_shoulder_pitch: 1.4972, r_shoulder_roll: 0.2, r_elbow: 0.9313, l_hip_yaw: 0.0094, l_hip_roll: -0.0053,
    l_hip_pitch: 0.6671, l_knee: 0.638, l_ankle_pitch: 0.0491, l_ankle_roll: 0.0273, r_hip_yaw: 0.0171, r_hip_roll: 0.0929, r_hip_pitch: 0.2178, r_knee: 0.676, r_ankle_pitch: 0.5368, r_ankle_roll: -0.0712}
- beat: 2.375
  pose: {head_pan: -0.0962, head_tilt: -0.1811, l_shoulder_pitch: 0.6565, l_shoulder_roll: 0.2211, l_elbow: 1.8204, r_shoulder_pitch: 1.4968, r_shoulder_roll: 0.2, r_elbow: 0.931, l_hip_yaw: 0.019, l_hip_roll: -0.0033,
    l_hip_pitch: 0.6605, l_knee: 0.6478, l_ankle_pitch: 0.0588, l_ankle_roll: 0.0268, r_hip_yaw: 0.0261, r_hip_roll: 0.0948, r_hip_pitch: 0.2073, r_knee: 0.6717, r_ankle_pitch: 0.5362, r_ankle_roll: -0.0716}
- beat: 2.5
  pose: {head_pan: -0.0977, head_tilt: -0.1837, l_shoulder_pitch: 0.652, l_shoulder_roll: 0.2158, l_elbow: 1.8174, r_shoulder_pitch: 1.4914, r_shoulder_roll: 0.2, r_elbow: 0.9305, l_hip_yaw: 0.0188, l_hip_roll: 0.0068,
    l_hip_pitch: 0.6541, l_knee: 0.6674, l_ankle_pitch: 0.0734, l_ankle_roll: 0.0233, r_hip_yaw: 0.0247, r_hip_roll: 0.1049, r_hip_pitch: 0.1851, r_knee: 0.6611, r_ankle_pitch: 0.5365, r_ankle_roll: -0.075}
- beat: 2.625
  pose: {head_pan: -0.0973, head_tilt: -0.1852, l_shoulder_pitch: 0.6471, l_shoulder_roll: 0.2042, l_elbow: 1.8159, r_shoulder_pitch: 1.4867, r_shoulder_roll: 0.2, r_elbow: 0.9322, l_hip_yaw: 0.0043, l_hip_roll: 0.017,
    l_hip_pitch: 0.6533, l_knee: 0.6815, l_ankle_pitch: 0.0811, l_ankle_roll: 0.0195, r_hip_yaw: 0.0096, r_hip_roll: 0.1152, r_hip_pitch: 0.1673, r_knee: 0.6528, r_ankle_pitch: 0.5387, r_ankle_roll: -0.0788}
- beat: 2.75
  pose: {head_pan: -0.0962, head_tilt: -0.1855, l_shoulder_pitch: 0.6461, l_shoulder_roll: 0.1949, l_elbow: 1.814, r_shoulder_pitch: 1.4888, r_shoulder_roll: 0.2, r_elbow: 0.9331, l_hip_yaw: -0.0132, l_hip_roll: 0.022,
    l_hip_pitch: 0.6568, l_knee: 0.6844, l_ankle_pitch: 0.0798, l_ankle_roll: 0.0175, r_hip_yaw: -0.0081, r_hip_roll: 0.1201, r_hip_pitch: 0.1615, r_knee: 0.6501, r_ankle_pitch: 0.5411, r_ankle_roll: -0.0807}
- beat: 2.875
  pose: {head_pan: -0.0954, head_tilt: -0.1846, l_shoulder_pitch: 0.6475, l_shoulder_roll: 0.1897, l_elbow: 1.8119, r_shoulder_pitch: 1.491, r_shoulder_roll: 0.2, r_elbow: 0.9336, l_hip_yaw: -0.0251, l_hip_roll: 0.0233,
    l_hip_pitch: 0.6598, l_knee: 0.6829, l_ankle_pitch: 0.0764, l_ankle_roll: 0.0168, r_hip_yaw: -0.0198, r_hip_roll: 0.1214, r_hip_pitch: 0.161, r_knee: 0.6502, r_ankle_pitch: 0.5428, r_ankle_roll: -0.0814}
- beat: 3
  pose: {head_pan: -0.0948, head_tilt: -0.1839, l_shoulder_pitch: 0.6484, l_shoulder_roll: 0.1874, l_elbow: 1.8106, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 0.934, l_hip_yaw: -0.0317, l_hip_roll: 0.0235,
    l_hip_pitch: 0.6615, l_knee: 0.6812, l_ankle_pitch: 0.0739, l_ankle_roll: 0.0166, r_hip_yaw: -0.0264, r_hip_roll: 0.1215, r_hip_pitch: 0.1614, r_knee: 0.6507, r_ankle_pitch: 0.5439, r_ankle_roll: -0.0815}
- beat: 3.125
  pose: {head_pan: -0.0941, head_tilt: -0.1831, l_shoulder_pitch: 0.6492, l_shoulder_roll: 0.1857, l_elbow: 1.8093, r_shoulder_pitch: 1.4918, r_shoulder_roll: 0.2, r_elbow: 0.9344, l_hip_yaw: -0.038, l_hip_roll: 0.0233,
    l_hip_pitch: 0.663, l_knee: 0.6793, l_ankle_pitch: 0.0715, l_ankle_roll: 0.0165, r_hip_yaw: -0.0326, r_hip_roll: 0.1212, r_hip_pitch: 0.162, r_knee: 0.6515, r_ankle_pitch: 0.545, r_ankle_roll: -0.0815}
- beat: 3.25
  pose: {head_pan: -0.0928, head_tilt: -0.1818, l_shoulder_pitch: 0.6487, l_shoulder_roll: 0.1853, l_elbow: 1.808, r_shoulder_pitch: 1.4903, r_shoulder_roll: 0.2, r_elbow: 0.9346, l_hip_yaw: -0.0466, l_hip_roll: 0.0221,
    l_hip_pitch: 0.6646, l_knee: 0.676, l_ankle_pitch: 0.0678, l_ankle_roll: 0.0167, r_hip_yaw: -0.0411, r_hip_roll: 0.12, r_hip_pitch: 0.1631, r_knee: 0.6532, r_ankle_pitch: 0.547, r_ankle_roll: -0.0813}
- beat: 3.375
  pose: {head_pan: -0.091, head_tilt: -0.1794, l_shoulder_pitch: 0.6459, l_shoulder_roll: 0.1873, l_elbow: 1.8077, r_shoulder_pitch: 1.4878, r_shoulder_roll: 0.2, r_elbow: 0.9344, l_hip_yaw: -0.057, l_hip_roll: 0.0194,
    l_hip_pitch: 0.6654, l_knee: 0.6716, l_ankle_pitch: 0.0636, l_ankle_roll: 0.0174, r_hip_yaw: -0.0513, r_hip_roll: 0.1171, r_hip_pitch: 0.1638, r_knee: 0.656, r_ankle_pitch: 0.55, r_ankle_roll: -0.0805}
- beat: 3.5
  pose: {head_pan: -0.0901, head_tilt: -0.1757, l_shoulder_pitch: 0.645, l_shoulder_roll: 0.1867, l_elbow: 1.8086, r_shoulder_pitch: 1.4857, r_shoulder_roll: 0.2, r_elbow: 0.9348, l_hip_yaw: -0.0672, l_hip_roll: 0.0151,
    l_hip_pitch: 0.6652, l_knee: 0.6665, l_ankle_pitch: 0.0593, l_ankle_roll: 0.0186, r_hip_yaw: -0.0615, r_hip_roll: 0.1128, r_hip_pitch: 0.1645, r_knee: 0.6599, r_ankle_pitch: 0.5537, r_ankle_roll: -0.0792}
- beat: 3.625
  pose: {head_pan: -0.0899, head_tilt: -0.1722, l_shoulder_pitch: 0.6431, l_shoulder_roll: 0.185, l_elbow: 1.8102, r_shoulder_pitch: 1.4818, r_shoulder_roll: 0.2, r_elbow: 0.9352, l_hip_yaw: -0.0771, l_hip_roll: 0.0095,
    l_hip_pitch: 0.6654, l_knee: 0.6591, l_ankle_pitch: 0.0535, l_ankle_roll: 0.0204, r_hip_yaw: -0.0713, r_hip_roll: 0.107, r_hip_pitch: 0.1677, r_knee: 0.6652, r_ankle_pitch: 0.5576, r_ankle_roll: -0.0774}
- beat: 3.75
  pose: {head_pan: -0.0897, head_tilt: -0.1694, l_shoulder_pitch: 0.6397, l_shoulder_roll: 0.1852, l_elbow: 1.8116, r_shoulder_pitch: 1.4774, r_shoulder_roll: 0.2, r_elbow: 0.9346, l_hip_yaw: -0.0855, l_hip_roll: 0.0051,
    l_hip_pitch: 0.6655, l_knee: 0.6536, l_ankle_pitch: 0.0491, l_ankle_roll: 0.0217, r_hip_yaw: -0.0795, r_hip_roll: 0.1025, r_hip_pitch: 0.1697, r_knee: 0.6693, r_ankle_pitch: 0.5609, r_ankle_roll: -0.0759}
- beat: 3.875
  pose: {head_pan: -0.0899, head_tilt: -0.1677, l_shoulder_pitch: 0.6384, l_shoulder_roll: 0.1844, l_elbow: 1.8127, r_shoulder_pitch: 1.4752, r_shoulder_roll: 0.2, r_elbow: 0.9348, l_hip_yaw: -0.0909, l_hip_roll: 0.0039,
    l_hip_pitch: 0.6655, l_knee: 0.6522, l_ankle_pitch: 0.0476, l_ankle_roll: 0.022, r_hip_yaw: -0.0849, r_hip_roll: 0.1012, r_hip_pitch: 0.1691, r_knee: 0.6706, r_ankle_pitch: 0.5627, r_ankle_roll: -0.0755}
- beat: 4
  pose: {head_pan: -0.0901, head_tilt: -0.1669, l_shoulder_pitch: 0.6382, l_shoulder_roll: 0.1835, l_elbow: 1.8134, r_shoulder_pitch: 1.4744, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: -0.094, l_hip_roll: 0.004,
    l_hip_pitch: 0.6656, l_knee: 0.6523, l_ankle_pitch: 0.0473, l_ankle_roll: 0.0218, r_hip_yaw: -0.0881, r_hip_roll: 0.1012, r_hip_pitch: 0.168, r_knee: 0.6706, r_ankle_pitch: 0.5635, r_ankle_roll: -0.0756}
- beat: 4.125
  pose: {head_pan: -0.0905, head_tilt: -0.1665, l_shoulder_pitch: 0.6387, l_shoulder_roll: 0.1824, l_elbow: 1.8141, r_shoulder_pitch: 1.4742, r_shoulder_roll: 0.2, r_elbow: 0.9359, l_hip_yaw: -0.097, l_hip_roll: 0.0054,
    l_hip_pitch: 0.6659, l_knee: 0.6539, l_ankle_pitch: 0.0479, l_ankle_roll: 0.0212, r_hip_yaw: -0.0912, r_hip_roll: 0.1025, r_hip_pitch: 0.1658, r_knee: 0.6695, r_ankle_pitch: 0.5638, r_ankle_roll: -0.076}
- beat: 4.25
  pose: {head_pan: -0.0913, head_tilt: -0.1665, l_shoulder_pitch: 0.64, l_shoulder_roll: 0.1809, l_elbow: 1.8147, r_shoulder_pitch: 1.4746, r_shoulder_roll: 0.2, r_elbow: 0.9369, l_hip_yaw: -0.102, l_hip_roll: 0.0102,
    l_hip_pitch: 0.667, l_knee: 0.6588, l_ankle_pitch: 0.0501, l_ankle_roll: 0.0194, r_hip_yaw: -0.0963, r_hip_roll: 0.107, r_hip_pitch: 0.1606, r_knee: 0.6657, r_ankle_pitch: 0.5637, r_ankle_roll: -0.0776}
- beat: 4.375
  pose: {head_pan: -0.0928, head_tilt: -0.1677, l_shoulder_pitch: 0.6426, l_shoulder_roll: 0.182, l_elbow: 1.8142, r_shoulder_pitch: 1.4751, r_shoulder_roll: 0.2, r_elbow: 0.9373, l_hip_yaw: -0.1109, l_hip_roll: 0.0242,
    l_hip_pitch: 0.6708, l_knee: 0.6727, l_ankle_pitch: 0.0565, l_ankle_roll: 0.0141, r_hip_yaw: -0.1056, r_hip_roll: 0.1205, r_hip_pitch: 0.1485, r_knee: 0.6552, r_ankle_pitch: 0.5617, r_ankle_roll: -0.0824}
- beat: 4.5
  pose: {head_pan: -0.094, head_tilt: -0.1683, l_shoulder_pitch: 0.6454, l_shoulder_roll: 0.1861, l_elbow: 1.8137, r_shoulder_pitch: 1.4753, r_shoulder_roll: 0.2, r_elbow: 0.9372, l_hip_yaw: -0.1249, l_hip_roll: 0.0454,
    l_hip_pitch: 0.6788, l_knee: 0.6909, l_ankle_pitch: 0.0637, l_ankle_roll: 0.0059, r_hip_yaw: -0.1199, r_hip_roll: 0.1407, r_hip_pitch: 0.1344, r_knee: 0.6407, r_ankle_pitch: 0.5583, r_ankle_roll: -0.0895}
- beat: 4.625
  pose: {head_pan: -0.0947, head_tilt: -0.1672, l_shoulder_pitch: 0.6468, l_shoulder_roll: 0.187, l_elbow: 1.8163, r_shoulder_pitch: 1.4792, r_shoulder_roll: 0.2, r_elbow: 0.9347, l_hip_yaw: -0.1382, l_hip_roll: 0.0569,
    l_hip_pitch: 0.6863, l_knee: 0.696, l_ankle_pitch: 0.0628, l_ankle_roll: 0.0013, r_hip_yaw: -0.1331, r_hip_roll: 0.1513, r_hip_pitch: 0.1312, r_knee: 0.6347, r_ankle_pitch: 0.557, r_ankle_roll: -0.0932}
- beat: 4.75
  pose: {head_pan: -0.0956, head_tilt: -0.1681, l_shoulder_pitch: 0.6493, l_shoulder_roll: 0.1885, l_elbow: 1.8178, r_shoulder_pitch: 1.4824, r_shoulder_roll: 0.2, r_elbow: 0.9339, l_hip_yaw: -0.146, l_hip_roll: 0.0584,
    l_hip_pitch: 0.6894, l_knee: 0.6931, l_ankle_pitch: 0.059, l_ankle_roll: 0.0005, r_hip_yaw: -0.1407, r_hip_roll: 0.1524, r_hip_pitch: 0.1334, r_knee: 0.6352, r_ankle_pitch: 0.5577, r_ankle_roll: -0.0937}
- beat: 4.875
  pose: {head_pan: -0.0963, head_tilt: -0.1697, l_shoulder_pitch: 0.651, l_shoulder_roll: 0.1902, l_elbow: 1.8172, r_shoulder_pitch: 1.4835, r_shoulder_roll: 0.2, r_elbow: 0.9351, l_hip_yaw: -0.1499, l_hip_roll: 0.0571,
    l_hip_pitch: 0.6903, l_knee: 0.6896, l_ankle_pitch: 0.056, l_ankle_roll: 0.0008, r_hip_yaw: -0.1445, r_hip_roll: 0.1509, r_hip_pitch: 0.1356, r_knee: 0.637, r_ankle_pitch: 0.5587, r_ankle_roll: -0.0932}
- beat: 5
  pose: {head_pan: -0.0967, head_tilt: -0.1708, l_shoulder_pitch: 0.6516, l_shoulder_roll: 0.1911, l_elbow: 1.8165, r_shoulder_pitch: 1.4843, r_shoulder_roll: 0.2, r_elbow: 0.9358, l_hip_yaw: -0.1519, l_hip_roll: 0.0558,
    l_hip_pitch: 0.6906, l_knee: 0.6873, l_ankle_pitch: 0.0542, l_ankle_roll: 0.0011, r_hip_yaw: -0.1465, r_hip_roll: 0.1496, r_hip_pitch: 0.137, r_knee: 0.6383, r_ankle_pitch: 0.5594, r_ankle_roll: -0.0928}
- beat: 5.125
  pose: {head_pan: -0.097, head_tilt: -0.1715, l_shoulder_pitch: 0.6522, l_shoulder_roll: 0.1918, l_elbow: 1.8155, r_shoulder_pitch: 1.4857, r_shoulder_roll: 0.2, r_elbow: 0.9363, l_hip_yaw: -0.1537, l_hip_roll: 0.0544,
    l_hip_pitch: 0.6907, l_knee: 0.6849, l_ankle_pitch: 0.0525, l_ankle_roll: 0.0016, r_hip_yaw: -0.1482, r_hip_roll: 0.1481, r_hip_pitch: 0.1384, r_knee: 0.6397, r_ankle_pitch: 0.5601, r_ankle_roll: -0.0923}
- beat: 5.25
  pose: {head_pan: -0.0975, head_tilt: -0.1721, l_shoulder_pitch: 0.654, l_shoulder_roll: 0.1924, l_elbow: 1.814, r_shoulder_pitch: 1.4892, r_shoulder_roll: 0.2, r_elbow: 0.9366, l_hip_yaw: -0.1561, l_hip_roll: 0.0521,
    l_hip_pitch: 0.6909, l_knee: 0.6812, l_ankle_pitch: 0.0497, l_ankle_roll: 0.0023, r_hip_yaw: -0.1505, r_hip_roll: 0.1458, r_hip_pitch: 0.1409, r_knee: 0.6419, r_ankle_pitch: 0.5611, r_ankle_roll: -0.0915}
- beat: 5.375
  pose: {head_pan: -0.0977, head_tilt: -0.1706, l_shoulder_pitch: 0.6611, l_shoulder_roll: 0.1927, l_elbow: 1.8122, r_shoulder_pitch: 1.4976, r_shoulder_roll: 0.2, r_elbow: 0.9375, l_hip_yaw: -0.1586, l_hip_roll: 0.0505,
    l_hip_pitch: 0.6919, l_knee: 0.6769, l_ankle_pitch: 0.0464, l_ankle_roll: 0.0027, r_hip_yaw: -0.1528, r_hip_roll: 0.144, r_hip_pitch: 0.1443, r_knee: 0.6442, r_ankle_pitch: 0.5617, r_ankle_roll: -0.091}
- beat: 5.5
  pose: {head_pan: -0.0942, head_tilt: -0.1644, l_shoulder_pitch: 0.6758, l_shoulder_roll: 0.1933, l_elbow: 1.811, r_shoulder_pitch: 1.5099, r_shoulder_roll: 0.2, r_elbow: 0.9404, l_hip_yaw: -0.1598, l_hip_roll: 0.0529,
    l_hip_pitch: 0.6939, l_knee: 0.6768, l_ankle_pitch: 0.0454, l_ankle_roll: 0.0018, r_hip_yaw: -0.1539, r_hip_roll: 0.1463, r_hip_pitch: 0.1455, r_knee: 0.6433, r_ankle_pitch: 0.5609, r_ankle_roll: -0.0918}
- beat: 5.625
  pose: {head_pan: -0.0864, head_tilt: -0.1534, l_shoulder_pitch: 0.6892, l_shoulder_roll: 0.1908, l_elbow: 1.8113, r_shoulder_pitch: 1.5224, r_shoulder_roll: 0.2, r_elbow: 0.9412, l_hip_yaw: -0.1535, l_hip_roll: 0.0573,
    l_hip_pitch: 0.6934, l_knee: 0.684, l_ankle_pitch: 0.0508, l_ankle_roll: 0.0004, r_hip_yaw: -0.1478, r_hip_roll: 0.1509, r_hip_pitch: 0.1413, r_knee: 0.639, r_ankle_pitch: 0.5585, r_ankle_roll: -0.0933}
- beat: 5.75
  pose: {head_pan: -0.0824, head_tilt: -0.1474, l_shoulder_pitch: 0.6935, l_shoulder_roll: 0.1825, l_elbow: 1.8116, r_shoulder_pitch: 1.5293, r_shoulder_roll: 0.2, r_elbow: 0.9392, l_hip_yaw: -0.1365, l_hip_roll: 0.0571,
    l_hip_pitch: 0.6877, l_knee: 0.693, l_ankle_pitch: 0.0605, l_ankle_roll: 0.0012, r_hip_yaw: -0.1312, r_hip_roll: 0.1515, r_hip_pitch: 0.1354, r_knee: 0.6357, r_ankle_pitch: 0.556, r_ankle_roll: -0.0933}
- beat: 5.875
  pose: {head_pan: -0.0819, head_tilt: -0.1463, l_shoulder_pitch: 0.6925, l_shoulder_roll: 0.175, l_elbow: 1.8103, r_shoulder_pitch: 1.5287, r_shoulder_roll: 0.2, r_elbow: 0.9387, l_hip_yaw: -0.12, l_hip_roll: 0.0542,
    l_hip_pitch: 0.6807, l_knee: 0.6993, l_ankle_pitch: 0.0688, l_ankle_roll: 0.003, r_hip_yaw: -0.1151, r_hip_roll: 0.1493, r_hip_pitch: 0.1306, r_knee: 0.6346, r_ankle_pitch: 0.5547, r_ankle_roll: -0.0923}
- beat: 6
  pose: {head_pan: -0.0824, head_tilt: -0.1464, l_shoulder_pitch: 0.6903, l_shoulder_roll: 0.1695, l_elbow: 1.8082, r_shoulder_pitch: 1.5257, r_shoulder_roll: 0.2, r_elbow: 0.9387, l_hip_yaw: -0.1076, l_hip_roll: 0.051,
    l_hip_pitch: 0.6751, l_knee: 0.7029, l_ankle_pitch: 0.0744, l_ankle_roll: 0.0046, r_hip_yaw: -0.1031, r_hip_roll: 0.1467, r_hip_pitch: 0.1277, r_knee: 0.6346, r_ankle_pitch: 0.5541, r_ankle_roll: -0.0912}
- beat: 6.125
  pose: {head_pan: -0.0833, head_tilt: -0.1465, l_shoulder_pitch: 0.6877, l_shoulder_roll: 0.1633, l_elbow: 1.8053, r_shoulder_pitch: 1.522, r_shoulder_roll: 0.2, r_elbow: 0.9384, l_hip_yaw: -0.0939, l_hip_roll: 0.0473,
    l_hip_pitch: 0.6691, l_knee: 0.706, l_ankle_pitch: 0.0801, l_ankle_roll: 0.0064, r_hip_yaw: -0.0897, r_hip_roll: 0.1435, r_hip_pitch: 0.1252, r_knee: 0.6351, r_ankle_pitch: 0.5534, r_ankle_roll: -0.0899}
- beat: 6.25
  pose: {head_pan: -0.0857, head_tilt: -0.1466, l_shoulder_pitch: 0.6827, l_shoulder_roll: 0.1509, l_elbow: 1.7979, r_shoulder_pitch: 1.5146, r_shoulder_roll: 0.2, r_elbow: 0.9365, l_hip_yaw: -0.0672, l_hip_roll: 0.0393,
    l_hip_pitch: 0.6578, l_knee: 0.7093, l_ankle_pitch: 0.0891, l_ankle_roll: 0.0103, r_hip_yaw: -0.0636, r_hip_roll: 0.1364, r_hip_pitch: 0.123, r_knee: 0.6373, r_ankle_pitch: 0.5521, r_ankle_roll: -0.0868}
- beat: 6.375
  pose: {head_pan: -0.09, head_tilt: -0.1465, l_shoulder_pitch: 0.6791, l_shoulder_roll: 0.1325, l_elbow: 1.7793, r_shoulder_pitch: 1.5071, r_shoulder_roll: 0.2, r_elbow: 0.9286, l_hip_yaw: -0.017, l_hip_roll: 0.0233,
    l_hip_pitch: 0.6397, l_knee: 0.7074, l_ankle_pitch: 0.0999, l_ankle_roll: 0.0176, r_hip_yaw: -0.0139, r_hip_roll: 0.1212, r_hip_pitch: 0.1279, r_knee: 0.6444, r_ankle_pitch: 0.5489, r_ankle_roll: -0.0803}
- beat: 6.5
  pose: {head_pan: -0.0938, head_tilt: -0.1489, l_shoulder_pitch: 0.695, l_shoulder_roll: 0.1256, l_elbow: 1.7446, r_shoulder_pitch: 1.5107, r_shoulder_roll: 0.2, r_elbow: 0.9145, l_hip_yaw: 0.0522, l_hip_roll: 0.001,
    l_hip_pitch: 0.6206, l_knee: 0.6948, l_ankle_pitch: 0.1061, l_ankle_roll: 0.027, r_hip_yaw: 0.0553, r_hip_roll: 0.0985, r_hip_pitch: 0.1474, r_knee: 0.6578, r_ankle_pitch: 0.5424, r_ankle_roll: -0.0706}
- beat: 6.625
  pose: {head_pan: -0.0952, head_tilt: -0.1535, l_shoulder_pitch: 0.7293, l_shoulder_roll: 0.138, l_elbow: 1.7142, r_shoulder_pitch: 1.5239, r_shoulder_roll: 0.2, r_elbow: 0.9105, l_hip_yaw: 0.1169, l_hip_roll: -0.0184,
    l_hip_pitch: 0.6096, l_knee: 0.6779, l_ankle_pitch: 0.1061, l_ankle_roll: 0.0344, r_hip_yaw: 0.1205, r_hip_roll: 0.0771, r_hip_pitch: 0.1754, r_knee: 0.6711, r_ankle_pitch: 0.5335, r_ankle_roll: -0.0612}
- beat: 6.75
  pose: {head_pan: -0.0944, head_tilt: -0.1587, l_shoulder_pitch: 0.7514, l_shoulder_roll: 0.1568, l_elbow: 1.7069, r_shoulder_pitch: 1.533, r_shoulder_roll: 0.2, r_elbow: 0.9143, l_hip_yaw: 0.163, l_hip_roll: -0.0305,
    l_hip_pitch: 0.606, l_knee: 0.6654, l_ankle_pitch: 0.1044, l_ankle_roll: 0.0387, r_hip_yaw: 0.1672, r_hip_roll: 0.0626, r_hip_pitch: 0.1993, r_knee: 0.6794, r_ankle_pitch: 0.5252, r_ankle_roll: -0.0544}
- beat: 6.875
  pose: {head_pan: -0.0934, head_tilt: -0.1622, l_shoulder_pitch: 0.7589, l_shoulder_roll: 0.1698, l_elbow: 1.7095, r_shoulder_pitch: 1.5373, r_shoulder_roll: 0.2, r_elbow: 0.9176, l_hip_yaw: 0.1892, l_hip_roll: -0.0369,
    l_hip_pitch: 0.6056, l_knee: 0.6583, l_ankle_pitch: 0.103, l_ankle_roll: 0.0409, r_hip_yaw: 0.1937, r_hip_roll: 0.0544, r_hip_pitch: 0.214, r_knee: 0.6834, r_ankle_pitch: 0.5197, r_ankle_roll: -0.0506}
- beat: 7
  pose: {head_pan: -0.0931, head_tilt: -0.1641, l_shoulder_pitch: 0.7612, l_shoulder_roll: 0.1768, l_elbow: 1.7127, r_shoulder_pitch: 1.5396, r_shoulder_roll: 0.2, r_elbow: 0.9197, l_hip_yaw: 0.2029, l_hip_roll: -0.0401,
    l_hip_pitch: 0.6062, l_knee: 0.6544, l_ankle_pitch: 0.1019, l_ankle_roll: 0.0419, r_hip_yaw: 0.2077, r_hip_roll: 0.0502, r_hip_pitch: 0.2226, r_knee: 0.6854, r_ankle_pitch: 0.5164, r_ankle_roll: -0.0485}
- beat: 7.125
  pose: {head_pan: -0.0929, head_tilt: -0.1659, l_shoulder_pitch: 0.7625, l_shoulder_roll: 0.1833, l_elbow: 1.7165, r_shoulder_pitch: 1.5417, r_shoulder_roll: 0.2, r_elbow: 0.9218, l_hip_yaw: 0.2155, l_hip_roll: -0.0431,
    l_hip_pitch: 0.6073, l_knee: 0.6506, l_ankle_pitch: 0.1005, l_ankle_roll: 0.0429, r_hip_yaw: 0.2206, r_hip_roll: 0.0462, r_hip_pitch: 0.2311, r_knee: 0.687, r_ankle_pitch: 0.5131, r_ankle_roll: -0.0466}
- beat: 7.25
  pose: {head_pan: -0.0934, head_tilt: -0.1683, l_shoulder_pitch: 0.7626, l_shoulder_roll: 0.1916, l_elbow: 1.7232, r_shoulder_pitch: 1.5443, r_shoulder_roll: 0.2, r_elbow: 0.9253, l_hip_yaw: 0.2325, l_hip_roll: -0.0471,
    l_hip_pitch: 0.6112, l_knee: 0.6443, l_ankle_pitch: 0.0971, l_ankle_roll: 0.0441, r_hip_yaw: 0.2381, r_hip_roll: 0.0407, r_hip_pitch: 0.2454, r_knee: 0.6891, r_ankle_pitch: 0.5076, r_ankle_roll: -0.0439}
- beat: 7.375
  pose: {head_pan: -0.0956, head_tilt: -0.1696, l_shoulder_pitch: 0.7607, l_shoulder_roll: 0.2005, l_elbow: 1.7324, r_shoulder_pitch: 1.5461, r_shoulder_roll: 0.2, r_elbow: 0.9308, l_hip_yaw: 0.2495, l_hip_roll: -0.0517,
    l_hip_pitch: 0.6204, l_knee: 0.6347, l_ankle_pitch: 0.0898, l_ankle_roll: 0.0455, r_hip_yaw: 0.256, r_hip_roll: 0.0345, r_hip_pitch: 0.2669, r_knee: 0.6911, r_ankle_pitch: 0.4995, r_ankle_roll: -0.0409}
- beat: 7.5
  pose: {head_pan: -0.099, head_tilt: -0.1651, l_shoulder_pitch: 0.7574, l_shoulder_roll: 0.2089, l_elbow: 1.7413, r_shoulder_pitch: 1.5459, r_shoulder_roll: 0.2, r_elbow: 0.9365, l_hip_yaw: 0.252, l_hip_roll: -0.0554,
    l_hip_pitch: 0.6329, l_knee: 0.6239, l_ankle_pitch: 0.0789, l_ankle_roll: 0.0467, r_hip_yaw: 0.2596, r_hip_roll: 0.0303, r_hip_pitch: 0.2874, r_knee: 0.6933, r_ankle_pitch: 0.4937, r_ankle_roll: -0.0394}
- beat: 7.625
  pose: {head_pan: -0.1013, head_tilt: -0.1584, l_shoulder_pitch: 0.7567, l_shoulder_roll: 0.2181, l_elbow: 1.7487, r_shoulder_pitch: 1.5464, r_shoulder_roll: 0.2, r_elbow: 0.938, l_hip_yaw: 0.2405, l_hip_roll: -0.0573,
    l_hip_pitch: 0.6404, l_knee: 0.6169, l_ankle_pitch: 0.0706, l_ankle_roll: 0.0473, r_hip_yaw: 0.2486, r_hip_roll: 0.0295, r_hip_pitch: 0.2959, r_knee: 0.6958, r_ankle_pitch: 0.4939, r_ankle_roll: -0.0399}
- beat: 7.75
  pose: {head_pan: -0.1023, head_tilt: -0.1576, l_shoulder_pitch: 0.7523, l_shoulder_roll: 0.2246, l_elbow: 1.7542, r_shoulder_pitch: 1.5438, r_shoulder_roll: 0.2, r_elbow: 0.9391, l_hip_yaw: 0.228, l_hip_roll: -0.0548,
    l_hip_pitch: 0.6416, l_knee: 0.6177, l_ankle_pitch: 0.0693, l_ankle_roll: 0.0464, r_hip_yaw: 0.2362, r_hip_roll: 0.0331, r_hip_pitch: 0.292, r_knee: 0.6953, r_ankle_pitch: 0.4964, r_ankle_roll: -0.0419}
- beat: 7.875
  pose: {head_pan: -0.1027, head_tilt: -0.1601, l_shoulder_pitch: 0.7461, l_shoulder_roll: 0.2281, l_elbow: 1.7576, r_shoulder_pitch: 1.5401, r_shoulder_roll: 0.2, r_elbow: 0.9408, l_hip_yaw: 0.2201, l_hip_roll: -0.05,
    l_hip_pitch: 0.6416, l_knee: 0.6216, l_ankle_pitch: 0.071, l_ankle_roll: 0.0447, r_hip_yaw: 0.2282, r_hip_roll: 0.0385, r_hip_pitch: 0.2856, r_knee: 0.6925, r_ankle_pitch: 0.4977, r_ankle_roll: -0.0442}
- beat: 8
  pose: {head_pan: -0.1029, head_tilt: -0.1622, l_shoulder_pitch: 0.7421, l_shoulder_roll: 0.2301, l_elbow: 1.7593, r_shoulder_pitch: 1.5379, r_shoulder_roll: 0.2, r_elbow: 0.9417, l_hip_yaw: 0.2155, l_hip_roll: -0.0463,
    l_hip_pitch: 0.6417, l_knee: 0.6247, l_ankle_pitch: 0.0724, l_ankle_roll: 0.0434, r_hip_yaw: 0.2234, r_hip_roll: 0.0427, r_hip_pitch: 0.2812, r_knee: 0.6901, r_ankle_pitch: 0.4982, r_ankle_roll: -0.046}
- beat: 8.125
  pose: {head_pan: -0.1028, head_tilt: -0.1645, l_shoulder_pitch: 0.7384, l_shoulder_roll: 0.232, l_elbow: 1.7607, r_shoulder_pitch: 1.5362, r_shoulder_roll: 0.2, r_elbow: 0.9422, l_hip_yaw: 0.2107, l_hip_roll: -0.0419,
    l_hip_pitch: 0.6422, l_knee: 0.6281, l_ankle_pitch: 0.0738, l_ankle_roll: 0.0418, r_hip_yaw: 0.2186, r_hip_roll: 0.0474, r_hip_pitch: 0.2767, r_knee: 0.6872, r_ankle_pitch: 0.4984, r_ankle_roll: -0.0479}
- beat: 8.25
  pose: {head_pan: -0.1024, head_tilt: -0.1678, l_shoulder_pitch: 0.7336, l_shoulder_roll: 0.2353, l_elbow: 1.7627, r_shoulder_pitch: 1.5349, r_shoulder_roll: 0.2, r_elbow: 0.9418, l_hip_yaw: 0.2024, l_hip_roll: -0.0348,
    l_hip_pitch: 0.6438, l_knee: 0.6334, l_ankle_pitch: 0.0756, l_ankle_roll: 0.0393, r_hip_yaw: 0.2102, r_hip_roll: 0.0553, r_hip_pitch: 0.2702, r_knee: 0.6826, r_ankle_pitch: 0.4985, r_ankle_roll: -0.0511}
- beat: 8.375
  pose: {head_pan: -0.1015, head_tilt: -0.1708, l_shoulder_pitch: 0.7295, l_shoulder_roll: 0.2409, l_elbow: 1.7675, r_shoulder_pitch: 1.5344, r_shoulder_roll: 0.2, r_elbow: 0.9419, l_hip_yaw: 0.1894, l_hip_roll: -0.0254,
    l_hip_pitch: 0.6473, l_knee: 0.6394, l_ankle_pitch: 0.0768, l_ankle_roll: 0.0359, r_hip_yaw: 0.1972, r_hip_roll: 0.0656, r_hip_pitch: 0.2628, r_knee: 0.6767, r_ankle_pitch: 0.4987, r_ankle_roll: -0.0554}
- beat: 8.5
  pose: {head_pan: -0.1019, head_tilt: -0.1729, l_shoulder_pitch: 0.7257, l_shoulder_roll: 0.2451, l_elbow: 1.7772, r_shoulder_pitch: 1.5336, r_shoulder_roll: 0.2, r_elbow: 0.9493, l_hip_yaw: 0.1734, l_hip_roll: -0.0159,
    l_hip_pitch: 0.6516, l_knee: 0.645, l_ankle_pitch: 0.0771, l_ankle_roll: 0.0325, r_hip_yaw: 0.1811, r_hip_roll: 0.0761, r_hip_pitch: 0.2554, r_knee: 0.6709, r_ankle_pitch: 0.4994, r_ankle_roll: -0.0598}
- beat: 8.625
  pose: {head_pan: -0.1031, head_tilt: -0.1729, l_shoulder_pitch: 0.7245, l_shoulder_roll: 0.2423, l_elbow: 1.7833, r_shoulder_pitch: 1.5374, r_shoulder_roll: 0.2, r_elbow: 0.9553, l_hip_yaw: 0.1551, l_hip_roll: -0.008,
    l_hip_pitch: 0.6559, l_knee: 0.6492, l_ankle_pitch: 0.0762, l_ankle_roll: 0.0297, r_hip_yaw: 0.1628, r_hip_roll: 0.0851, r_hip_pitch: 0.2488, r_knee: 0.6666, r_ankle_pitch: 0.5011, r_ankle_roll: -0.0637}
- beat: 8.75
  pose: {head_pan: -0.1035, head_tilt: -0.1717, l_shoulder_pitch: 0.7288, l_shoulder_roll: 0.2373, l_elbow: 1.7816, r_shoulder_pitch: 1.5405, r_shoulder_roll: 0.2, r_elbow: 0.9563, l_hip_yaw: 0.1367, l_hip_roll: -0.0023,
    l_hip_pitch: 0.6601, l_knee: 0.6512, l_ankle_pitch: 0.0739, l_ankle_roll: 0.0276, r_hip_yaw: 0.1445, r_hip_roll: 0.0917, r_hip_pitch: 0.2439, r_knee: 0.664, r_ankle_pitch: 0.5032, r_ankle_roll: -0.0667}
- beat: 8.875
  pose: {head_pan: -0.1034, head_tilt: -0.171, l_shoulder_pitch: 0.7314, l_shoulder_roll: 0.2346, l_elbow: 1.7793, r_shoulder_pitch: 1.5413, r_shoulder_roll: 0.2, r_elbow: 0.9567, l_hip_yaw: 0.1235, l_hip_roll: 0.0008,
    l_hip_pitch: 0.6626, l_knee: 0.6519, l_ankle_pitch: 0.072, l_ankle_roll: 0.0265, r_hip_yaw: 0.1313, r_hip_roll: 0.0955, r_hip_pitch: 0.2407, r_knee: 0.6629, r_ankle_pitch: 0.5052, r_ankle_roll: -0.0685}
- beat: 9
  pose: {head_pan: -0.1032, head_tilt: -0.1706, l_shoulder_pitch: 0.7323, l_shoulder_roll: 0.2334, l_elbow: 1.778, r_shoulder_pitch: 1.5412, r_shoulder_roll: 0.2, r_elbow: 0.957, l_hip_yaw: 0.1154, l_hip_roll: 0.0025,
    l_hip_pitch: 0.6639, l_knee: 0.6524, l_ankle_pitch: 0.0709, l_ankle_roll: 0.0258, r_hip_yaw: 0.1233, r_hip_roll: 0.0975, r_hip_pitch: 0.2385, r_knee: 0.6623, r_ankle_pitch: 0.5065, r_ankle_roll: -0.0695}
- beat: 9.125
  pose: {head_pan: -0.1029, head_tilt: -0.1705, l_shoulder_pitch: 0.732, l_shoulder_roll: 0.2327, l_elbow: 1.7771, r_shoulder_pitch: 1.5403, r_shoulder_roll: 0.2, r_elbow: 0.9575, l_hip_yaw: 0.1073, l_hip_roll: 0.004,
    l_hip_pitch: 0.6646, l_knee: 0.6532, l_ankle_pitch: 0.0702, l_ankle_roll: 0.0252, r_hip_yaw: 0.1151, r_hip_roll: 0.0994, r_hip_pitch: 0.2356, r_knee: 0.6618, r_ankle_pitch: 0.5082, r_ankle_roll: -0.0705}
- beat: 9.25
  pose: {head_pan: -0.1025, head_tilt: -0.1704, l_shoulder_pitch: 0.7304, l_shoulder_roll: 0.2318, l_elbow: 1.7761, r_shoulder_pitch: 1.538, r_shoulder_roll: 0.2, r_elbow: 0.9583, l_hip_yaw: 0.0936, l_hip_roll: 0.0065,
    l_hip_pitch: 0.6649, l_knee: 0.6553, l_ankle_pitch: 0.0699, l_ankle_roll: 0.0242, r_hip_yaw: 0.1013, r_hip_roll: 0.1025, r_hip_pitch: 0.2293, r_knee: 0.6608, r_ankle_pitch: 0.5113, r_ankle_roll: -0.072}
- beat: 9.375
  pose: {head_pan: -0.1024, head_tilt: -0.17, l_shoulder_pitch: 0.7276, l_shoulder_roll: 0.2306, l_elbow: 1.7748, r_shoulder_pitch: 1.5333, r_shoulder_roll: 0.2, r_elbow: 0.9592, l_hip_yaw: 0.0722, l_hip_roll: 0.0102,
    l_hip_pitch: 0.6621, l_knee: 0.662, l_ankle_pitch: 0.0727, l_ankle_roll: 0.0226, r_hip_yaw: 0.0793, r_hip_roll: 0.1069, r_hip_pitch: 0.2141, r_knee: 0.6586, r_ankle_pitch: 0.5177, r_ankle_roll: -0.0743}
- beat: 9.5
  pose: {head_pan: -0.102, head_tilt: -0.1679, l_shoulder_pitch: 0.7273, l_shoulder_roll: 0.2274, l_elbow: 1.7732, r_shoulder_pitch: 1.5294, r_shoulder_roll: 0.2, r_elbow: 0.9596, l_hip_yaw: 0.0459, l_hip_roll: 0.0112,
    l_hip_pitch: 0.6534, l_knee: 0.6722, l_ankle_pitch: 0.0794, l_ankle_roll: 0.022, r_hip_yaw: 0.0518, r_hip_roll: 0.1087, r_hip_pitch: 0.1897, r_knee: 0.6571, r_ankle_pitch: 0.5284, r_ankle_roll: -0.0758}
- beat: 9.625
  pose: {head_pan: -0.1001, head_tilt: -0.1648, l_shoulder_pitch: 0.7239, l_shoulder_roll: 0.2193, l_elbow: 1.7722, r_shoulder_pitch: 1.5241, r_shoulder_roll: 0.2, r_elbow: 0.9607, l_hip_yaw: 0.019, l_hip_roll: 0.0022,
    l_hip_pitch: 0.6406, l_knee: 0.6761, l_ankle_pitch: 0.0835, l_ankle_roll: 0.0248, r_hip_yaw: 0.0237, r_hip_roll: 0.1004, r_hip_pitch: 0.1672, r_knee: 0.6617, r_ankle_pitch: 0.5427, r_ankle_roll: -0.0736}
- beat: 9.75
  pose: {head_pan: -0.0977, head_tilt: -0.1629, l_shoulder_pitch: 0.7173, l_shoulder_roll: 0.2105, l_elbow: 1.7711, r_shoulder_pitch: 1.5183, r_shoulder_roll: 0.2, r_elbow: 0.9628, l_hip_yaw: -0.0031, l_hip_roll: -0.0109,
    l_hip_pitch: 0.6319, l_knee: 0.6714, l_ankle_pitch: 0.0811, l_ankle_roll: 0.0291, r_hip_yaw: 0.0011, r_hip_roll: 0.0878, r_hip_pitch: 0.157, r_knee: 0.67, r_ankle_pitch: 0.5547, r_ankle_roll: -0.0697}
- beat: 9.875
  pose: {head_pan: -0.0961, head_tilt: -0.1621, l_shoulder_pitch: 0.7141, l_shoulder_roll: 0.2048, l_elbow: 1.7692, r_shoulder_pitch: 1.5172, r_shoulder_roll: 0.2, r_elbow: 0.963, l_hip_yaw: -0.0171, l_hip_roll: -0.0187,
    l_hip_pitch: 0.6291, l_knee: 0.666, l_ankle_pitch: 0.077, l_ankle_roll: 0.0316, r_hip_yaw: -0.0132, r_hip_roll: 0.0801, r_hip_pitch: 0.1548, r_knee: 0.6757, r_ankle_pitch: 0.5612, r_ankle_roll: -0.0673}
- beat: 10
  pose: {head_pan: -0.0953, head_tilt: -0.1617, l_shoulder_pitch: 0.7136, l_shoulder_roll: 0.2012, l_elbow: 1.7672, r_shoulder_pitch: 1.5182, r_shoulder_roll: 0.2, r_elbow: 0.9625, l_hip_yaw: -0.0256, l_hip_roll: -0.0223,
    l_hip_pitch: 0.6288, l_knee: 0.6627, l_ankle_pitch: 0.0741, l_ankle_roll: 0.0327, r_hip_yaw: -0.0216, r_hip_roll: 0.0765, r_hip_pitch: 0.1545, r_knee: 0.6785, r_ankle_pitch: 0.5644, r_ankle_roll: -0.0662}
- beat: 10.125
  pose: {head_pan: -0.0946, head_tilt: -0.1613, l_shoulder_pitch: 0.7145, l_shoulder_roll: 0.1978, l_elbow: 1.765, r_shoulder_pitch: 1.5199, r_shoulder_roll: 0.2, r_elbow: 0.9619, l_hip_yaw: -0.034, l_hip_roll: -0.0249,
    l_hip_pitch: 0.6291, l_knee: 0.6596, l_ankle_pitch: 0.0711, l_ankle_roll: 0.0335, r_hip_yaw: -0.03, r_hip_roll: 0.0739, r_hip_pitch: 0.1546, r_knee: 0.681, r_ankle_pitch: 0.5671, r_ankle_roll: -0.0654}
- beat: 10.25
  pose: {head_pan: -0.0937, head_tilt: -0.1606, l_shoulder_pitch: 0.7187, l_shoulder_roll: 0.193, l_elbow: 1.7613, r_shoulder_pitch: 1.5239, r_shoulder_roll: 0.2, r_elbow: 0.9612, l_hip_yaw: -0.0475, l_hip_roll: -0.0275,
    l_hip_pitch: 0.6311, l_knee: 0.655, l_ankle_pitch: 0.0659, l_ankle_roll: 0.0341, r_hip_yaw: -0.0433, r_hip_roll: 0.0712, r_hip_pitch: 0.1555, r_knee: 0.684, r_ankle_pitch: 0.5705, r_ankle_roll: -0.0646}
- beat: 10.375
  pose: {head_pan: -0.0925, head_tilt: -0.1603, l_shoulder_pitch: 0.7276, l_shoulder_roll: 0.1893, l_elbow: 1.7584, r_shoulder_pitch: 1.5286, r_shoulder_roll: 0.2, r_elbow: 0.9619, l_hip_yaw: -0.0625, l_hip_roll: -0.0277,
    l_hip_pitch: 0.636, l_knee: 0.6495, l_ankle_pitch: 0.0589, l_ankle_roll: 0.0338, r_hip_yaw: -0.058, r_hip_roll: 0.0707, r_hip_pitch: 0.159, r_knee: 0.6864, r_ankle_pitch: 0.5728, r_ankle_roll: -0.0647}
- beat: 10.5
  pose: {head_pan: -0.0904, head_tilt: -0.1607, l_shoulder_pitch: 0.7344, l_shoulder_roll: 0.1896, l_elbow: 1.7579, r_shoulder_pitch: 1.5312, r_shoulder_roll: 0.2, r_elbow: 0.9615, l_hip_yaw: -0.0643, l_hip_roll: -0.0249,
    l_hip_pitch: 0.6416, l_knee: 0.6457, l_ankle_pitch: 0.0543, l_ankle_roll: 0.0328, r_hip_yaw: -0.0593, r_hip_roll: 0.0734, r_hip_pitch: 0.1662, r_knee: 0.6865, r_ankle_pitch: 0.5706, r_ankle_roll: -0.0657}
- beat: 10.625
  pose: {head_pan: -0.088, head_tilt: -0.1583, l_shoulder_pitch: 0.7441, l_shoulder_roll: 0.1869, l_elbow: 1.752, r_shoulder_pitch: 1.5339, r_shoulder_roll: 0.2, r_elbow: 0.9614, l_hip_yaw: -0.0443, l_hip_roll: -0.0222,
    l_hip_pitch: 0.6453, l_knee: 0.6435, l_ankle_pitch: 0.0537, l_ankle_roll: 0.0323, r_hip_yaw: -0.0388, r_hip_roll: 0.0763, r_hip_pitch: 0.1779, r_knee: 0.6855, r_ankle_pitch: 0.5632, r_ankle_roll: -0.0663}
- beat: 10.75
  pose: {head_pan: -0.086, head_tilt: -0.1552, l_shoulder_pitch: 0.7583, l_shoulder_roll: 0.1808, l_elbow: 1.7389, r_shoulder_pitch: 1.5334, r_shoulder_roll: 0.2, r_elbow: 0.964, l_hip_yaw: -0.0102, l_hip_roll: -0.0209,
    l_hip_pitch: 0.6469, l_knee: 0.6421, l_ankle_pitch: 0.0559, l_ankle_roll: 0.0328, r_hip_yaw: -0.0042, r_hip_roll: 0.0776, r_hip_pitch: 0.1922, r_knee: 0.6844, r_ankle_pitch: 0.553, r_ankle_roll: -0.0659}
- beat: 10.875
  pose: {head_pan: -0.0844, head_tilt: -0.1534, l_shoulder_pitch: 0.7704, l_shoulder_roll: 0.1763, l_elbow: 1.7268, r_shoulder_pitch: 1.5313, r_shoulder_roll: 0.2, r_elbow: 0.9677, l_hip_yaw: 0.019, l_hip_roll: -0.0205,
    l_hip_pitch: 0.647, l_knee: 0.6419, l_ankle_pitch: 0.0589, l_ankle_roll: 0.0332, r_hip_yaw: 0.0253, r_hip_roll: 0.0777, r_hip_pitch: 0.2026, r_knee: 0.6832, r_ankle_pitch: 0.5448, r_ankle_roll: -0.0651}
- beat: 11
  pose: {head_pan: -0.0831, head_tilt: -0.1523, l_shoulder_pitch: 0.7796, l_shoulder_roll: 0.1733, l_elbow: 1.7179, r_shoulder_pitch: 1.5289, r_shoulder_roll: 0.1999, r_elbow: 0.9724, l_hip_yaw: 0.0391,
    l_hip_roll: -0.0204, l_hip_pitch: 0.6464, l_knee: 0.6423, l_ankle_pitch: 0.0615, l_ankle_roll: 0.0336, r_hip_yaw: 0.0455, r_hip_roll: 0.0773, r_hip_pitch: 0.2086, r_knee: 0.6822, r_ankle_pitch: 0.5394,
    r_ankle_roll: -0.0643}
- beat: 11.125
  pose: {head_pan: -0.0817, head_tilt: -0.1512, l_shoulder_pitch: 0.7899, l_shoulder_roll: 0.1699, l_elbow: 1.7079, r_shoulder_pitch: 1.5259, r_shoulder_roll: 0.1996, r_elbow: 0.9786, l_hip_yaw: 0.0602,
    l_hip_roll: -0.0204, l_hip_pitch: 0.6455, l_knee: 0.643, l_ankle_pitch: 0.0646, l_ankle_roll: 0.034, r_hip_yaw: 0.0668, r_hip_roll: 0.0768, r_hip_pitch: 0.2145, r_knee: 0.6812, r_ankle_pitch: 0.5339,
    r_ankle_roll: -0.0634}
- beat: 11.25
  pose: {head_pan: -0.0783, head_tilt: -0.1491, l_shoulder_pitch: 0.8119, l_shoulder_roll: 0.1619, l_elbow: 1.6855, r_shoulder_pitch: 1.5182, r_shoulder_roll: 0.1976, r_elbow: 0.993, l_hip_yaw: 0.0983,
    l_hip_roll: -0.0212, l_hip_pitch: 0.6426, l_knee: 0.6448, l_ankle_pitch: 0.0709, l_ankle_roll: 0.0349, r_hip_yaw: 0.1049, r_hip_roll: 0.0746, r_hip_pitch: 0.2236, r_knee: 0.6796, r_ankle_pitch: 0.5247,
    r_ankle_roll: -0.0611}
- beat: 11.375
  pose: {head_pan: -0.0719, head_tilt: -0.1454, l_shoulder_pitch: 0.8556, l_shoulder_roll: 0.1412, l_elbow: 1.6316, r_shoulder_pitch: 1.5045, r_shoulder_roll: 0.1859, r_elbow: 1.0094, l_hip_yaw: 0.16, l_hip_roll: -0.0255,
    l_hip_pitch: 0.6352, l_knee: 0.6473, l_ankle_pitch: 0.0817, l_ankle_roll: 0.0375, r_hip_yaw: 0.1665, r_hip_roll: 0.0672, r_hip_pitch: 0.2368, r_knee: 0.6786, r_ankle_pitch: 0.5116, r_ankle_roll: -0.0554}
- beat: 11.5
  pose: {head_pan: -0.0659, head_tilt: -0.142, l_shoulder_pitch: 0.9073, l_shoulder_roll: 0.1091, l_elbow: 1.546, r_shoulder_pitch: 1.4989, r_shoulder_roll: 0.1574, r_elbow: 0.9932, l_hip_yaw: 0.2384, l_hip_roll: -0.0351,
    l_hip_pitch: 0.6248, l_knee: 0.6474, l_ankle_pitch: 0.0938, l_ankle_roll: 0.042, r_hip_yaw: 0.2446, r_hip_roll: 0.0516, r_hip_pitch: 0.2549, r_knee: 0.68, r_ankle_pitch: 0.4963, r_ankle_roll: -0.045}
- beat: 11.625
  pose: {head_pan: -0.065, head_tilt: -0.1428, l_shoulder_pitch: 0.9278, l_shoulder_roll: 0.0874, l_elbow: 1.4908, r_shoulder_pitch: 1.5013, r_shoulder_roll: 0.1385, r_elbow: 0.969, l_hip_yaw: 0.3132, l_hip_roll: -0.0463,
    l_hip_pitch: 0.6171, l_knee: 0.6452, l_ankle_pitch: 0.1033, l_ankle_roll: 0.0461, r_hip_yaw: 0.3192, r_hip_roll: 0.033, r_hip_pitch: 0.2753, r_knee: 0.6816, r_ankle_pitch: 0.4815, r_ankle_roll: -0.0334}
- beat: 11.75
  pose: {head_pan: -0.0664, head_tilt: -0.1458, l_shoulder_pitch: 0.9229, l_shoulder_roll: 0.0853, l_elbow: 1.4815, r_shoulder_pitch: 1.5001, r_shoulder_roll: 0.1364, r_elbow: 0.9653, l_hip_yaw: 0.364,
    l_hip_roll: -0.0558, l_hip_pitch: 0.6136, l_knee: 0.6418, l_ankle_pitch: 0.1083, l_ankle_roll: 0.0487, r_hip_yaw: 0.3698, r_hip_roll: 0.0173, r_hip_pitch: 0.2917, r_knee: 0.6831, r_ankle_pitch: 0.4713,
    r_ankle_roll: -0.0245}
- beat: 11.875
  pose: {head_pan: -0.0679, head_tilt: -0.1488, l_shoulder_pitch: 0.9142, l_shoulder_roll: 0.0918, l_elbow: 1.486, r_shoulder_pitch: 1.4961, r_shoulder_roll: 0.1403, r_elbow: 0.9678, l_hip_yaw: 0.3913,
    l_hip_roll: -0.0604, l_hip_pitch: 0.6125, l_knee: 0.6403, l_ankle_pitch: 0.1109, l_ankle_roll: 0.0496, r_hip_yaw: 0.397, r_hip_roll: 0.009, r_hip_pitch: 0.3007, r_knee: 0.6832, r_ankle_pitch: 0.4654,
    r_ankle_roll: -0.0199}
- beat: 12
  pose: {head_pan: -0.069, head_tilt: -0.1508, l_shoulder_pitch: 0.9078, l_shoulder_roll: 0.0972, l_elbow: 1.4903, r_shoulder_pitch: 1.4928, r_shoulder_roll: 0.1434, r_elbow: 0.9699, l_hip_yaw: 0.4054,
    l_hip_roll: -0.062, l_hip_pitch: 0.6123, l_knee: 0.64, l_ankle_pitch: 0.1124, l_ankle_roll: 0.0498, r_hip_yaw: 0.4111, r_hip_roll: 0.0054, r_hip_pitch: 0.3052, r_knee: 0.6827, r_ankle_pitch: 0.462,
    r_ankle_roll: -0.0178}
- beat: 12.125
  pose: {head_pan: -0.0703, head_tilt: -0.1528, l_shoulder_pitch: 0.901, l_shoulder_roll: 0.1029, l_elbow: 1.495, r_shoulder_pitch: 1.4893, r_shoulder_roll: 0.1466, r_elbow: 0.9721, l_hip_yaw: 0.4182, l_hip_roll: -0.0629,
    l_hip_pitch: 0.6124, l_knee: 0.6401, l_ankle_pitch: 0.1139, l_ankle_roll: 0.0497, r_hip_yaw: 0.4239, r_hip_roll: 0.0026, r_hip_pitch: 0.3091, r_knee: 0.6818, r_ankle_pitch: 0.4587, r_ankle_roll: -0.0161}
- beat: 12.25
  pose: {head_pan: -0.0729, head_tilt: -0.1552, l_shoulder_pitch: 0.8897, l_shoulder_roll: 0.1098, l_elbow: 1.5017, r_shoulder_pitch: 1.4853, r_shoulder_roll: 0.1506, r_elbow: 0.9746, l_hip_yaw: 0.435,
    l_hip_roll: -0.0627, l_hip_pitch: 0.6132, l_knee: 0.6412, l_ankle_pitch: 0.1163, l_ankle_roll: 0.049, r_hip_yaw: 0.4405, r_hip_roll: 0.0003, r_hip_pitch: 0.3137, r_knee: 0.6795, r_ankle_pitch: 0.4539,
    r_ankle_roll: -0.0142}
- beat: 12.375
  pose: {head_pan: -0.0767, head_tilt: -0.1559, l_shoulder_pitch: 0.8772, l_shoulder_roll: 0.1128, l_elbow: 1.5079, r_shoulder_pitch: 1.486, r_shoulder_roll: 0.1539, r_elbow: 0.9753, l_hip_yaw: 0.4512,
    l_hip_roll: -0.0617, l_hip_pitch: 0.6146, l_knee: 0.643, l_ankle_pitch: 0.1188, l_ankle_roll: 0.0481, r_hip_yaw: 0.4567, r_hip_roll: -0.0012, r_hip_pitch: 0.3179, r_knee: 0.6765, r_ankle_pitch: 0.4488,
    r_ankle_roll: -0.0127}
- beat: 12.5
  pose: {head_pan: -0.0798, head_tilt: -0.1531, l_shoulder_pitch: 0.8767, l_shoulder_roll: 0.1109, l_elbow: 1.5088, r_shoulder_pitch: 1.4914, r_shoulder_roll: 0.1539, r_elbow: 0.9766, l_hip_yaw: 0.4531,
    l_hip_roll: -0.0615, l_hip_pitch: 0.6159, l_knee: 0.6429, l_ankle_pitch: 0.1186, l_ankle_roll: 0.048, r_hip_yaw: 0.4586, r_hip_roll: -0.0013, r_hip_pitch: 0.3195, r_knee: 0.6757, r_ankle_pitch: 0.4476,
    r_ankle_roll: -0.0125}
- beat: 12.625
  pose: {head_pan: -0.0817, head_tilt: -0.1522, l_shoulder_pitch: 0.881, l_shoulder_roll: 0.1113, l_elbow: 1.505, r_shoulder_pitch: 1.489, r_shoulder_roll: 0.148, r_elbow: 0.9816, l_hip_yaw: 0.4379, l_hip_roll: -0.0591,
    l_hip_pitch: 0.6167, l_knee: 0.6432, l_ankle_pitch: 0.1168, l_ankle_roll: 0.0477, r_hip_yaw: 0.4436, r_hip_roll: 0.0035, r_hip_pitch: 0.3153, r_knee: 0.676, r_ankle_pitch: 0.4508, r_ankle_roll: -0.0152}
- beat: 12.75
  pose: {head_pan: -0.0842, head_tilt: -0.1524, l_shoulder_pitch: 0.8818, l_shoulder_roll: 0.1121, l_elbow: 1.5006, r_shoulder_pitch: 1.4849, r_shoulder_roll: 0.1404, r_elbow: 0.9848, l_hip_yaw: 0.4191,
    l_hip_roll: -0.0554, l_hip_pitch: 0.6169, l_knee: 0.6446, l_ankle_pitch: 0.1155, l_ankle_roll: 0.047, r_hip_yaw: 0.4249, r_hip_roll: 0.0101, r_hip_pitch: 0.3086, r_knee: 0.676, r_ankle_pitch: 0.4551,
    r_ankle_roll: -0.0187}
- beat: 12.875
  pose: {head_pan: -0.0866, head_tilt: -0.1526, l_shoulder_pitch: 0.8831, l_shoulder_roll: 0.1107, l_elbow: 1.4962, r_shoulder_pitch: 1.4834, r_shoulder_roll: 0.1339, r_elbow: 0.9854, l_hip_yaw: 0.4053,
    l_hip_roll: -0.0529, l_hip_pitch: 0.6164, l_knee: 0.6459, l_ankle_pitch: 0.1149, l_ankle_roll: 0.0466, r_hip_yaw: 0.4111, r_hip_roll: 0.0146, r_hip_pitch: 0.3029, r_knee: 0.6762, r_ankle_pitch: 0.4586,
    r_ankle_roll: -0.0212}
- beat: 13
  pose: {head_pan: -0.0882, head_tilt: -0.1527, l_shoulder_pitch: 0.8847, l_shoulder_roll: 0.1091, l_elbow: 1.4932, r_shoulder_pitch: 1.4835, r_shoulder_roll: 0.1295, r_elbow: 0.9853, l_hip_yaw: 0.3968,
    l_hip_roll: -0.0517, l_hip_pitch: 0.6158, l_knee: 0.6465, l_ankle_pitch: 0.1145, l_ankle_roll: 0.0465, r_hip_yaw: 0.4026, r_hip_roll: 0.017, r_hip_pitch: 0.2992, r_knee: 0.6765, r_ankle_pitch: 0.461,
    r_ankle_roll: -0.0225}
- beat: 13.125
  pose: {head_pan: -0.0897, head_tilt: -0.1524, l_shoulder_pitch: 0.8876, l_shoulder_roll: 0.1068, l_elbow: 1.4903, r_shoulder_pitch: 1.4854, r_shoulder_roll: 0.1248, r_elbow: 0.985, l_hip_yaw: 0.3881,
    l_hip_roll: -0.0517, l_hip_pitch: 0.6148, l_knee: 0.6464, l_ankle_pitch: 0.1138, l_ankle_roll: 0.0468, r_hip_yaw: 0.3939, r_hip_roll: 0.0183, r_hip_pitch: 0.296, r_knee: 0.6777, r_ankle_pitch: 0.4638,
    r_ankle_roll: -0.0234}
- beat: 13.25
  pose: {head_pan: -0.0919, head_tilt: -0.1506, l_shoulder_pitch: 0.8952, l_shoulder_roll: 0.1018, l_elbow: 1.4866, r_shoulder_pitch: 1.4929, r_shoulder_roll: 0.1174, r_elbow: 0.9851, l_hip_yaw: 0.3736,
    l_hip_roll: -0.0551, l_hip_pitch: 0.6131, l_knee: 0.6435, l_ankle_pitch: 0.1109, l_ankle_roll: 0.0485, r_hip_yaw: 0.3794, r_hip_roll: 0.0168, r_hip_pitch: 0.293, r_knee: 0.6817, r_ankle_pitch: 0.4691,
    r_ankle_roll: -0.0237}
- beat: 13.375
  pose: {head_pan: -0.0935, head_tilt: -0.1442, l_shoulder_pitch: 0.9113, l_shoulder_roll: 0.0901, l_elbow: 1.4858, r_shoulder_pitch: 1.5128, r_shoulder_roll: 0.1101, r_elbow: 0.9895, l_hip_yaw: 0.3514,
    l_hip_roll: -0.0737, l_hip_pitch: 0.6114, l_knee: 0.6281, l_ankle_pitch: 0.0993, l_ankle_roll: 0.0557, r_hip_yaw: 0.3576, r_hip_roll: 0.0009, r_hip_pitch: 0.2997, r_knee: 0.6966, r_ankle_pitch: 0.4793,
    r_ankle_roll: -0.0192}
- beat: 13.5
  pose: {head_pan: -0.0918, head_tilt: -0.138, l_shoulder_pitch: 0.9203, l_shoulder_roll: 0.0751, l_elbow: 1.4857, r_shoulder_pitch: 1.5254, r_shoulder_roll: 0.1028, r_elbow: 1.0024, l_hip_yaw: 0.3209,
    l_hip_roll: -0.1073, l_hip_pitch: 0.611, l_knee: 0.6002, l_ankle_pitch: 0.0785, l_ankle_roll: 0.0681, r_hip_yaw: 0.3279, r_hip_roll: -0.0295, r_hip_pitch: 0.3176, r_knee: 0.7239, r_ankle_pitch: 0.495,
    r_ankle_roll: -0.01}
- beat: 13.625
  pose: {head_pan: -0.0877, head_tilt: -0.1369, l_shoulder_pitch: 0.9155, l_shoulder_roll: 0.0713, l_elbow: 1.4749, r_shoulder_pitch: 1.5154, r_shoulder_roll: 0.0909, r_elbow: 1.0096, l_hip_yaw: 0.2835,
    l_hip_roll: -0.1236, l_hip_pitch: 0.6172, l_knee: 0.5821, l_ankle_pitch: 0.0606, l_ankle_roll: 0.0745, r_hip_yaw: 0.2913, r_hip_roll: -0.042, r_hip_pitch: 0.3296, r_knee: 0.7413, r_ankle_pitch: 0.5068,
    r_ankle_roll: -0.0075}
- beat: 13.75
  pose: {head_pan: -0.0832, head_tilt: -0.1357, l_shoulder_pitch: 0.9127, l_shoulder_roll: 0.0717, l_elbow: 1.4624, r_shoulder_pitch: 1.5066, r_shoulder_roll: 0.0846, r_elbow: 1.0043, l_hip_yaw: 0.2515,
    l_hip_roll: -0.1176, l_hip_pitch: 0.6274, l_knee: 0.5787, l_ankle_pitch: 0.051, l_ankle_roll: 0.0728, r_hip_yaw: 0.26, r_hip_roll: -0.0328, r_hip_pitch: 0.3306, r_knee: 0.7416, r_ankle_pitch: 0.5101,
    r_ankle_roll: -0.0124}
- beat: 13.875
  pose: {head_pan: -0.0801, head_tilt: -0.1348, l_shoulder_pitch: 0.9118, l_shoulder_roll: 0.0719, l_elbow: 1.4591, r_shoulder_pitch: 1.5036, r_shoulder_roll: 0.0851, r_elbow: 1.0003, l_hip_yaw: 0.2334,
    l_hip_roll: -0.107, l_hip_pitch: 0.635, l_knee: 0.5811, l_ankle_pitch: 0.0476, l_ankle_roll: 0.0692, r_hip_yaw: 0.2423, r_hip_roll: -0.0203, r_hip_pitch: 0.3276, r_knee: 0.7359, r_ankle_pitch: 0.5093,
    r_ankle_roll: -0.0179}
- beat: 14
  pose: {head_pan: -0.0785, head_tilt: -0.1345, l_shoulder_pitch: 0.9112, l_shoulder_roll: 0.0726, l_elbow: 1.4598, r_shoulder_pitch: 1.5028, r_shoulder_roll: 0.0871, r_elbow: 0.9989, l_hip_yaw: 0.2243,
    l_hip_roll: -0.0993, l_hip_pitch: 0.6396, l_knee: 0.5835, l_ankle_pitch: 0.0465, l_ankle_roll: 0.0665, r_hip_yaw: 0.2333, r_hip_roll: -0.0118, r_hip_pitch: 0.3253, r_knee: 0.7313, r_ankle_pitch: 0.5079,
    r_ankle_roll: -0.0215}
- beat: 14.125
  pose: {head_pan: -0.0773, head_tilt: -0.1346, l_shoulder_pitch: 0.9109, l_shoulder_roll: 0.0742, l_elbow: 1.4623, r_shoulder_pitch: 1.5028, r_shoulder_roll: 0.0905, r_elbow: 0.9986, l_hip_yaw: 0.2171,
    l_hip_roll: -0.0911, l_hip_pitch: 0.6442, l_knee: 0.5866, l_ankle_pitch: 0.0459, l_ankle_roll: 0.0636, r_hip_yaw: 0.2262, r_hip_roll: -0.0028, r_hip_pitch: 0.3229, r_knee: 0.7258, r_ankle_pitch: 0.5059,
    r_ankle_roll: -0.0252}
- beat: 14.25
  pose: {head_pan: -0.0763, head_tilt: -0.1357, l_shoulder_pitch: 0.9113, l_shoulder_roll: 0.0785, l_elbow: 1.4684, r_shoulder_pitch: 1.5036, r_shoulder_roll: 0.0975, r_elbow: 0.9991, l_hip_yaw: 0.2082,
    l_hip_roll: -0.0764, l_hip_pitch: 0.6519, l_knee: 0.5929, l_ankle_pitch: 0.0461, l_ankle_roll: 0.0583, r_hip_yaw: 0.2176, r_hip_roll: 0.0127, r_hip_pitch: 0.3189, r_knee: 0.7155, r_ankle_pitch: 0.5014,
    r_ankle_roll: -0.0313}
- beat: 14.375
  pose: {head_pan: -0.0773, head_tilt: -0.1395, l_shoulder_pitch: 0.9153, l_shoulder_roll: 0.0879, l_elbow: 1.4767, r_shoulder_pitch: 1.5048, r_shoulder_roll: 0.108, r_elbow: 1.0005, l_hip_yaw: 0.2027,
    l_hip_roll: -0.0533, l_hip_pitch: 0.6626, l_knee: 0.6051, l_ankle_pitch: 0.0493, l_ankle_roll: 0.0499, r_hip_yaw: 0.2123, r_hip_roll: 0.0364, r_hip_pitch: 0.3122, r_knee: 0.6982, r_ankle_pitch: 0.4926,
    r_ankle_roll: -0.0403}
- beat: 14.5
  pose: {head_pan: -0.0806, head_tilt: -0.1436, l_shoulder_pitch: 0.9205, l_shoulder_roll: 0.1002, l_elbow: 1.4818, r_shoulder_pitch: 1.5027, r_shoulder_roll: 0.1145, r_elbow: 1.0035, l_hip_yaw: 0.205,
    l_hip_roll: -0.0299, l_hip_pitch: 0.671, l_knee: 0.6206, l_ankle_pitch: 0.0562, l_ankle_roll: 0.0414, r_hip_yaw: 0.2146, r_hip_roll: 0.0596, r_hip_pitch: 0.3037, r_knee: 0.6798, r_ankle_pitch: 0.4828,
    r_ankle_roll: -0.0486}
- beat: 14.625
  pose: {head_pan: -0.0825, head_tilt: -0.1427, l_shoulder_pitch: 0.9229, l_shoulder_roll: 0.1091, l_elbow: 1.4812, r_shoulder_pitch: 1.4994, r_shoulder_roll: 0.1164, r_elbow: 1.0043, l_hip_yaw: 0.2115,
    l_hip_roll: -0.0201, l_hip_pitch: 0.6707, l_knee: 0.6303, l_ankle_pitch: 0.0632, l_ankle_roll: 0.0378, r_hip_yaw: 0.2208, r_hip_roll: 0.0689, r_hip_pitch: 0.2962, r_knee: 0.6715, r_ankle_pitch: 0.479,
    r_ankle_roll: -0.0517}
- beat: 14.75
  pose: {head_pan: -0.0823, head_tilt: -0.1421, l_shoulder_pitch: 0.9247, l_shoulder_roll: 0.1134, l_elbow: 1.4794, r_shoulder_pitch: 1.4956, r_shoulder_roll: 0.1183, r_elbow: 1.0033, l_hip_yaw: 0.2198,
    l_hip_roll: -0.023, l_hip_pitch: 0.6637, l_knee: 0.6327, l_ankle_pitch: 0.0681, l_ankle_roll: 0.0387, r_hip_yaw: 0.2286, r_hip_roll: 0.0654, r_hip_pitch: 0.2915, r_knee: 0.6727, r_ankle_pitch: 0.4805,
    r_ankle_roll: -0.0501}
- beat: 14.875
  pose: {head_pan: -0.082, head_tilt: -0.1423, l_shoulder_pitch: 0.925, l_shoulder_roll: 0.1143, l_elbow: 1.4806, r_shoulder_pitch: 1.4939, r_shoulder_roll: 0.1185, r_elbow: 1.0048, l_hip_yaw: 0.227, l_hip_roll: -0.0288,
    l_hip_pitch: 0.6572, l_knee: 0.632, l_ankle_pitch: 0.0709, l_ankle_roll: 0.0407, r_hip_yaw: 0.2355, r_hip_roll: 0.059, r_hip_pitch: 0.2897, r_knee: 0.6762, r_ankle_pitch: 0.4826, r_ankle_roll: -0.0476}
- beat: 15
  pose: {head_pan: -0.0819, head_tilt: -0.1423, l_shoulder_pitch: 0.9253, l_shoulder_roll: 0.1136, l_elbow: 1.4822, r_shoulder_pitch: 1.4941, r_shoulder_roll: 0.1175, r_elbow: 1.0069, l_hip_yaw: 0.2321,
    l_hip_roll: -0.0337, l_hip_pitch: 0.6531, l_knee: 0.6306, l_ankle_pitch: 0.0721, l_ankle_roll: 0.0424, r_hip_yaw: 0.2404, r_hip_roll: 0.0538, r_hip_pitch: 0.2897, r_knee: 0.6791, r_ankle_pitch: 0.484,
    r_ankle_roll: -0.0454}
- beat: 15.125
  pose: {head_pan: -0.0819, head_tilt: -0.1422, l_shoulder_pitch: 0.9259, l_shoulder_roll: 0.1125, l_elbow: 1.4836, r_shoulder_pitch: 1.4948, r_shoulder_roll: 0.116, r_elbow: 1.009, l_hip_yaw: 0.2373, l_hip_roll: -0.0388,
    l_hip_pitch: 0.6491, l_knee: 0.6288, l_ankle_pitch: 0.073, l_ankle_roll: 0.0442, r_hip_yaw: 0.2455, r_hip_roll: 0.0482, r_hip_pitch: 0.2902, r_knee: 0.6823, r_ankle_pitch: 0.4854, r_ankle_roll: -0.0431}
- beat: 15.25
  pose: {head_pan: -0.082, head_tilt: -0.1414, l_shoulder_pitch: 0.928, l_shoulder_roll: 0.1097, l_elbow: 1.4854, r_shoulder_pitch: 1.4969, r_shoulder_roll: 0.1127, r_elbow: 1.0123, l_hip_yaw: 0.2461, l_hip_roll: -0.0478,
    l_hip_pitch: 0.6435, l_knee: 0.625, l_ankle_pitch: 0.0736, l_ankle_roll: 0.0474, r_hip_yaw: 0.254, r_hip_roll: 0.0385, r_hip_pitch: 0.2926, r_knee: 0.6879, r_ankle_pitch: 0.4874, r_ankle_roll: -0.0392}
- beat: 15.375
  pose: {head_pan: -0.082, head_tilt: -0.1397, l_shoulder_pitch: 0.9306, l_shoulder_roll: 0.1075, l_elbow: 1.487, r_shoulder_pitch: 1.4979, r_shoulder_roll: 0.1106, r_elbow: 1.014, l_hip_yaw: 0.2588, l_hip_roll: -0.0587,
    l_hip_pitch: 0.6386, l_knee: 0.6193, l_ankle_pitch: 0.0733, l_ankle_roll: 0.0513, r_hip_yaw: 0.2667, r_hip_roll: 0.0263, r_hip_pitch: 0.2985, r_knee: 0.6945, r_ankle_pitch: 0.4884, r_ankle_roll: -0.0341}
- beat: 15.5
  pose: {head_pan: -0.0826, head_tilt: -0.1398, l_shoulder_pitch: 0.9213, l_shoulder_roll: 0.11, l_elbow: 1.4899, r_shoulder_pitch: 1.49, r_shoulder_roll: 0.1146, r_elbow: 1.0118, l_hip_yaw: 0.2714, l_hip_roll: -0.0603,
    l_hip_pitch: 0.6395, l_knee: 0.6184, l_ankle_pitch: 0.0739, l_ankle_roll: 0.0516, r_hip_yaw: 0.2794, r_hip_roll: 0.0235, r_hip_pitch: 0.3042, r_knee: 0.6942, r_ankle_pitch: 0.4847, r_ankle_roll: -0.0325}
- beat: 15.625
  pose: {head_pan: -0.0836, head_tilt: -0.144, l_shoulder_pitch: 0.9043, l_shoulder_roll: 0.1078, l_elbow: 1.4895, r_shoulder_pitch: 1.4818, r_shoulder_roll: 0.1155, r_elbow: 1.0076, l_hip_yaw: 0.2763,
    l_hip_roll: -0.0507, l_hip_pitch: 0.6437, l_knee: 0.6249, l_ankle_pitch: 0.0771, l_ankle_roll: 0.0483, r_hip_yaw: 0.2843, r_hip_roll: 0.0326, r_hip_pitch: 0.3026, r_knee: 0.6862, r_ankle_pitch: 0.4794,
    r_ankle_roll: -0.0354}
- beat: 15.75
  pose: {head_pan: -0.0842, head_tilt: -0.147, l_shoulder_pitch: 0.8985, l_shoulder_roll: 0.1063, l_elbow: 1.49, r_shoulder_pitch: 1.4831, r_shoulder_roll: 0.1149, r_elbow: 1.0064, l_hip_yaw: 0.2755, l_hip_roll: -0.0411,
    l_hip_pitch: 0.6469, l_knee: 0.6317, l_ankle_pitch: 0.0802, l_ankle_roll: 0.0449, r_hip_yaw: 0.2835, r_hip_roll: 0.0423, r_hip_pitch: 0.2983, r_knee: 0.6792, r_ankle_pitch: 0.4763, r_ankle_roll: -0.0388}
- beat: 15.875
  pose: {head_pan: -0.0848, head_tilt: -0.1481, l_shoulder_pitch: 0.8999, l_shoulder_roll: 0.1063, l_elbow: 1.491, r_shoulder_pitch: 1.4863, r_shoulder_roll: 0.1147, r_elbow: 1.0072, l_hip_yaw: 0.2737,
    l_hip_roll: -0.0355, l_hip_pitch: 0.6489, l_knee: 0.6354, l_ankle_pitch: 0.0816, l_ankle_roll: 0.043, r_hip_yaw: 0.2817, r_hip_roll: 0.0481, r_hip_pitch: 0.2957, r_knee: 0.6752, r_ankle_pitch: 0.4747,
    r_ankle_roll: -0.041}
- beat: 16
  pose: {head_pan: -0.0852, head_tilt: -0.1485, l_shoulder_pitch: 0.9017, l_shoulder_roll: 0.1065, l_elbow: 1.4916, r_shoulder_pitch: 1.4883, r_shoulder_roll: 0.1146, r_elbow: 1.0079, l_hip_yaw: 0.2725,
    l_hip_roll: -0.0328, l_hip_pitch: 0.65, l_knee: 0.6371, l_ankle_pitch: 0.0822, l_ankle_roll: 0.042, r_hip_yaw: 0.2805, r_hip_roll: 0.0509, r_hip_pitch: 0.2945, r_knee: 0.6734, r_ankle_pitch: 0.4741,
    r_ankle_roll: -0.042}
