# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_101_104
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 101-104, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0916, head_tilt: -0.1843, l_shoulder_pitch: 0.6074, l_shoulder_roll: 0.2119, l_elbow: 1.8397, r_shoulder_pitch: 1.4584, r_shoulder_roll: 0.2, r_elbow: 0.9297, l_hip_yaw: -0.1963, l_hip_roll: 0.0649,
    l_hip_pitch: 0.6701, l_knee: 0.7438, l_ankle_pitch: 0.0932, l_ankle_roll: -0.0041, r_hip_yaw: -0.1945, r_hip_roll: 0.1562, r_hip_pitch: 0.0608, r_knee: 0.6187, r_ankle_pitch: 0.5776, r_ankle_roll: -0.0954}
- beat: 0.125
  pose: {head_pan: -0.0914, head_tilt: -0.1829, l_shoulder_pitch: 0.5988, l_shoulder_roll: 0.2083, l_elbow: 1.8364, r_shoulder_pitch: 1.4502, r_shoulder_roll: 0.2, r_elbow: 0.9305, l_hip_yaw: -0.1913, l_hip_roll: 0.0642,
    l_hip_pitch: 0.6671, l_knee: 0.748, l_ankle_pitch: 0.0975, l_ankle_roll: -0.0036, r_hip_yaw: -0.1897, r_hip_roll: 0.1558, r_hip_pitch: 0.057, r_knee: 0.6179, r_ankle_pitch: 0.5776, r_ankle_roll: -0.0952}
- beat: 0.25
  pose: {head_pan: -0.0912, head_tilt: -0.1798, l_shoulder_pitch: 0.5954, l_shoulder_roll: 0.2037, l_elbow: 1.8314, r_shoulder_pitch: 1.4466, r_shoulder_roll: 0.2, r_elbow: 0.9289, l_hip_yaw: -0.1841, l_hip_roll: 0.0626,
    l_hip_pitch: 0.6658, l_knee: 0.747, l_ankle_pitch: 0.0981, l_ankle_roll: -0.0026, r_hip_yaw: -0.1825, r_hip_roll: 0.1547, r_hip_pitch: 0.0593, r_knee: 0.6187, r_ankle_pitch: 0.5765, r_ankle_roll: -0.0948}
- beat: 0.375
  pose: {head_pan: -0.0911, head_tilt: -0.1771, l_shoulder_pitch: 0.5999, l_shoulder_roll: 0.202, l_elbow: 1.8274, r_shoulder_pitch: 1.4468, r_shoulder_roll: 0.2, r_elbow: 0.9278, l_hip_yaw: -0.1727, l_hip_roll: 0.0605,
    l_hip_pitch: 0.6671, l_knee: 0.7396, l_ankle_pitch: 0.0941, l_ankle_roll: -0.0014, r_hip_yaw: -0.1707, r_hip_roll: 0.1533, r_hip_pitch: 0.07, r_knee: 0.6214, r_ankle_pitch: 0.5733, r_ankle_roll: -0.0942}
- beat: 0.5
  pose: {head_pan: -0.0915, head_tilt: -0.1779, l_shoulder_pitch: 0.6065, l_shoulder_roll: 0.2029, l_elbow: 1.8265, r_shoulder_pitch: 1.4481, r_shoulder_roll: 0.2, r_elbow: 0.928, l_hip_yaw: -0.157, l_hip_roll: 0.0587,
    l_hip_pitch: 0.6698, l_knee: 0.7297, l_ankle_pitch: 0.0884, l_ankle_roll: -0.0002, r_hip_yaw: -0.1543, r_hip_roll: 0.1523, r_hip_pitch: 0.0852, r_knee: 0.6246, r_ankle_pitch: 0.5683, r_ankle_roll: -0.0938}
- beat: 0.625
  pose: {head_pan: -0.0925, head_tilt: -0.1823, l_shoulder_pitch: 0.6125, l_shoulder_roll: 0.2039, l_elbow: 1.8269, r_shoulder_pitch: 1.4519, r_shoulder_roll: 0.2, r_elbow: 0.9282, l_hip_yaw: -0.1385, l_hip_roll: 0.0576,
    l_hip_pitch: 0.6728, l_knee: 0.7207, l_ankle_pitch: 0.0836, l_ankle_roll: 0.0009, r_hip_yaw: -0.1351, r_hip_roll: 0.1521, r_hip_pitch: 0.101, r_knee: 0.6272, r_ankle_pitch: 0.5623, r_ankle_roll: -0.0937}
- beat: 0.75
  pose: {head_pan: -0.0937, head_tilt: -0.1866, l_shoulder_pitch: 0.6193, l_shoulder_roll: 0.203, l_elbow: 1.826, r_shoulder_pitch: 1.4586, r_shoulder_roll: 0.2, r_elbow: 0.9274, l_hip_yaw: -0.121, l_hip_roll: 0.0568,
    l_hip_pitch: 0.6758, l_knee: 0.7128, l_ankle_pitch: 0.0793, l_ankle_roll: 0.0018, r_hip_yaw: -0.1169, r_hip_roll: 0.152, r_hip_pitch: 0.1156, r_knee: 0.6295, r_ankle_pitch: 0.5566, r_ankle_roll: -0.0935}
- beat: 0.875
  pose: {head_pan: -0.094, head_tilt: -0.1879, l_shoulder_pitch: 0.6281, l_shoulder_roll: 0.2012, l_elbow: 1.8239, r_shoulder_pitch: 1.4667, r_shoulder_roll: 0.2, r_elbow: 0.9273, l_hip_yaw: -0.1067, l_hip_roll: 0.0547,
    l_hip_pitch: 0.6789, l_knee: 0.7037, l_ankle_pitch: 0.0739, l_ankle_roll: 0.0031, r_hip_yaw: -0.102, r_hip_roll: 0.1504, r_hip_pitch: 0.1303, r_knee: 0.6327, r_ankle_pitch: 0.5519, r_ankle_roll: -0.0928}
- beat: 1
  pose: {head_pan: -0.0935, head_tilt: -0.1875, l_shoulder_pitch: 0.6372, l_shoulder_roll: 0.202, l_elbow: 1.823, r_shoulder_pitch: 1.4741, r_shoulder_roll: 0.2, r_elbow: 0.9292, l_hip_yaw: -0.0945, l_hip_roll: 0.0505,
    l_hip_pitch: 0.682, l_knee: 0.6923, l_ankle_pitch: 0.0668, l_ankle_roll: 0.0049, r_hip_yaw: -0.0891, r_hip_roll: 0.1467, r_hip_pitch: 0.1462, r_knee: 0.6373, r_ankle_pitch: 0.5481, r_ankle_roll: -0.0914}
- beat: 1.125
  pose: {head_pan: -0.0925, head_tilt: -0.1877, l_shoulder_pitch: 0.644, l_shoulder_roll: 0.2075, l_elbow: 1.8241, r_shoulder_pitch: 1.4808, r_shoulder_roll: 0.2, r_elbow: 0.9317, l_hip_yaw: -0.0826, l_hip_roll: 0.045,
    l_hip_pitch: 0.6849, l_knee: 0.6797, l_ankle_pitch: 0.059, l_ankle_roll: 0.0072, r_hip_yaw: -0.0763, r_hip_roll: 0.1416, r_hip_pitch: 0.163, r_knee: 0.6429, r_ankle_pitch: 0.5447, r_ankle_roll: -0.0895}
- beat: 1.25
  pose: {head_pan: -0.0915, head_tilt: -0.1884, l_shoulder_pitch: 0.648, l_shoulder_roll: 0.215, l_elbow: 1.8254, r_shoulder_pitch: 1.4869, r_shoulder_roll: 0.2, r_elbow: 0.9322, l_hip_yaw: -0.0703, l_hip_roll: 0.0392,
    l_hip_pitch: 0.6869, l_knee: 0.6686, l_ankle_pitch: 0.0526, l_ankle_roll: 0.0095, r_hip_yaw: -0.0634, r_hip_roll: 0.1361, r_hip_pitch: 0.178, r_knee: 0.6483, r_ankle_pitch: 0.5418, r_ankle_roll: -0.0876}
- beat: 1.375
  pose: {head_pan: -0.0905, head_tilt: -0.1882, l_shoulder_pitch: 0.6494, l_shoulder_roll: 0.22, l_elbow: 1.8256, r_shoulder_pitch: 1.4894, r_shoulder_roll: 0.2, r_elbow: 0.9317, l_hip_yaw: -0.0585, l_hip_roll: 0.0338,
    l_hip_pitch: 0.6872, l_knee: 0.6608, l_ankle_pitch: 0.0488, l_ankle_roll: 0.0117, r_hip_yaw: -0.0512, r_hip_roll: 0.131, r_hip_pitch: 0.189, r_knee: 0.6527, r_ankle_pitch: 0.5395, r_ankle_roll: -0.0857}
- beat: 1.5
  pose: {head_pan: -0.0898, head_tilt: -0.1864, l_shoulder_pitch: 0.6467, l_shoulder_roll: 0.2212, l_elbow: 1.826, r_shoulder_pitch: 1.4879, r_shoulder_roll: 0.2, r_elbow: 0.9318, l_hip_yaw: -0.0474, l_hip_roll: 0.0283,
    l_hip_pitch: 0.6856, l_knee: 0.6559, l_ankle_pitch: 0.0476, l_ankle_roll: 0.014, r_hip_yaw: -0.0398, r_hip_roll: 0.1257, r_hip_pitch: 0.1959, r_knee: 0.6563, r_ankle_pitch: 0.5382, r_ankle_roll: -0.0837}
- beat: 1.625
  pose: {head_pan: -0.0897, head_tilt: -0.1836, l_shoulder_pitch: 0.6423, l_shoulder_roll: 0.2205, l_elbow: 1.8269, r_shoulder_pitch: 1.4868, r_shoulder_roll: 0.2, r_elbow: 0.9315, l_hip_yaw: -0.0362, l_hip_roll: 0.0217,
    l_hip_pitch: 0.6826, l_knee: 0.6516, l_ankle_pitch: 0.0472, l_ankle_roll: 0.0167, r_hip_yaw: -0.0285, r_hip_roll: 0.1194, r_hip_pitch: 0.2013, r_knee: 0.6602, r_ankle_pitch: 0.5376, r_ankle_roll: -0.0813}
- beat: 1.75
  pose: {head_pan: -0.0906, head_tilt: -0.1803, l_shoulder_pitch: 0.6418, l_shoulder_roll: 0.219, l_elbow: 1.827, r_shoulder_pitch: 1.4885, r_shoulder_roll: 0.2, r_elbow: 0.9307, l_hip_yaw: -0.0248, l_hip_roll: 0.014,
    l_hip_pitch: 0.6794, l_knee: 0.6463, l_ankle_pitch: 0.0463, l_ankle_roll: 0.0197, r_hip_yaw: -0.0169, r_hip_roll: 0.1119, r_hip_pitch: 0.2076, r_knee: 0.665, r_ankle_pitch: 0.5373, r_ankle_roll: -0.0785}
- beat: 1.875
  pose: {head_pan: -0.0918, head_tilt: -0.1775, l_shoulder_pitch: 0.6466, l_shoulder_roll: 0.218, l_elbow: 1.8256, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 0.9301, l_hip_yaw: -0.0136, l_hip_roll: 0.0061,
    l_hip_pitch: 0.6764, l_knee: 0.6406, l_ankle_pitch: 0.045, l_ankle_roll: 0.0228, r_hip_yaw: -0.0057, r_hip_roll: 0.1042, r_hip_pitch: 0.2143, r_knee: 0.6702, r_ankle_pitch: 0.5371, r_ankle_roll: -0.0756}
- beat: 2
  pose: {head_pan: -0.0931, head_tilt: -0.1764, l_shoulder_pitch: 0.6532, l_shoulder_roll: 0.2185, l_elbow: 1.8235, r_shoulder_pitch: 1.4949, r_shoulder_roll: 0.2, r_elbow: 0.9305, l_hip_yaw: -0.0031, l_hip_roll: -0.0006,
    l_hip_pitch: 0.6728, l_knee: 0.6368, l_ankle_pitch: 0.0449, l_ankle_roll: 0.0254, r_hip_yaw: 0.0049, r_hip_roll: 0.0975, r_hip_pitch: 0.2188, r_knee: 0.6745, r_ankle_pitch: 0.537, r_ankle_roll: -0.0731}
- beat: 2.125
  pose: {head_pan: -0.0943, head_tilt: -0.1773, l_shoulder_pitch: 0.6574, l_shoulder_roll: 0.2199, l_elbow: 1.822, r_shoulder_pitch: 1.4971, r_shoulder_roll: 0.2, r_elbow: 0.9313, l_hip_yaw: 0.0072, l_hip_roll: -0.0051,
    l_hip_pitch: 0.6683, l_knee: 0.6367, l_ankle_pitch: 0.0476, l_ankle_roll: 0.0272, r_hip_yaw: 0.015, r_hip_roll: 0.0931, r_hip_pitch: 0.2191, r_knee: 0.6764, r_ankle_pitch: 0.5369, r_ankle_roll: -0.0713}
- beat: 2.25
  pose: {head_pan: -0.0955, head_tilt: -0.1799, l_shoulder_pitch: 0.6573, l_shoulder_roll: 0.221, l_elbow: 1.821, r_shoulder_pitch: 1.4973, r_shoulder_roll: 0.2, r_elbow: 0.9312, l_hip_yaw: 0.016, l_hip_roll: -0.0048,
    l_hip_pitch: 0.663, l_knee: 0.6432, l_ankle_pitch: 0.0547, l_ankle_roll: 0.0273, r_hip_yaw: 0.0233, r_hip_roll: 0.0933, r_hip_pitch: 0.2122, r_knee: 0.6739, r_ankle_pitch: 0.5364, r_ankle_roll: -0.0712}
- beat: 2.375
  pose: {head_pan: -0.0969, head_tilt: -0.1824, l_shoulder_pitch: 0.655, l_shoulder_roll: 0.2205, l_elbow: 1.8195, r_shoulder_pitch: 1.4956, r_shoulder_roll: 0.2, r_elbow: 0.9305, l_hip_yaw: 0.0211, l_hip_roll: -0.0004,
    l_hip_pitch: 0.6577, l_knee: 0.6545, l_ankle_pitch: 0.0642, l_ankle_roll: 0.0258, r_hip_yaw: 0.0277, r_hip_roll: 0.0977, r_hip_pitch: 0.2, r_knee: 0.6682, r_ankle_pitch: 0.536, r_ankle_roll: -0.0725}
- beat: 2.5
  pose: {head_pan: -0.0977, head_tilt: -0.1837, l_shoulder_pitch: 0.652, l_shoulder_roll: 0.2158, l_elbow: 1.8174, r_shoulder_pitch: 1.4914, r_shoulder_roll: 0.2, r_elbow: 0.9305, l_hip_yaw: 0.0188, l_hip_roll: 0.0068,
    l_hip_pitch: 0.6541, l_knee: 0.6674, l_ankle_pitch: 0.0734, l_ankle_roll: 0.0233, r_hip_yaw: 0.0247, r_hip_roll: 0.1049, r_hip_pitch: 0.1851, r_knee: 0.6611, r_ankle_pitch: 0.5365, r_ankle_roll: -0.075}
- beat: 2.625
  pose: {head_pan: -0.0976, head_tilt: -0.1847, l_shoulder_pitch: 0.6487, l_shoulder_roll: 0.2085, l_elbow: 1.8162, r_shoulder_pitch: 1.4873, r_shoulder_roll: 0.2, r_elbow: 0.9316, l_hip_yaw: 0.0108, l_hip_roll: 0.0139,
    l_hip_pitch: 0.6528, l_knee: 0.6779, l_ankle_pitch: 0.0798, l_ankle_roll: 0.0207, r_hip_yaw: 0.0162, r_hip_roll: 0.112, r_hip_pitch: 0.1722, r_knee: 0.6551, r_ankle_pitch: 0.5378, r_ankle_roll: -0.0776}
- beat: 2.75
  pose: {head_pan: -0.0969, head_tilt: -0.1855, l_shoulder_pitch: 0.6462, l_shoulder_roll: 0.2007, l_elbow: 1.8154, r_shoulder_pitch: 1.4869, r_shoulder_roll: 0.2, r_elbow: 0.9327, l_hip_yaw: -0.0018, l_hip_roll: 0.0193,
    l_hip_pitch: 0.6543, l_knee: 0.6835, l_ankle_pitch: 0.0813, l_ankle_roll: 0.0186, r_hip_yaw: 0.0033, r_hip_roll: 0.1174, r_hip_pitch: 0.1643, r_knee: 0.6513, r_ankle_pitch: 0.5396, r_ankle_roll: -0.0796}
- beat: 2.875
  pose: {head_pan: -0.096, head_tilt: -0.1853, l_shoulder_pitch: 0.6463, l_shoulder_roll: 0.1931, l_elbow: 1.8134, r_shoulder_pitch: 1.4896, r_shoulder_roll: 0.2, r_elbow: 0.9333, l_hip_yaw: -0.0169, l_hip_roll: 0.0227,
    l_hip_pitch: 0.6577, l_knee: 0.6843, l_ankle_pitch: 0.0789, l_ankle_roll: 0.0172, r_hip_yaw: -0.0117, r_hip_roll: 0.1207, r_hip_pitch: 0.161, r_knee: 0.6499, r_ankle_pitch: 0.5416, r_ankle_roll: -0.081}
- beat: 3
  pose: {head_pan: -0.0948, head_tilt: -0.1839, l_shoulder_pitch: 0.6484, l_shoulder_roll: 0.1874, l_elbow: 1.8106, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 0.934, l_hip_yaw: -0.0317, l_hip_roll: 0.0235,
    l_hip_pitch: 0.6615, l_knee: 0.6812, l_ankle_pitch: 0.0739, l_ankle_roll: 0.0166, r_hip_yaw: -0.0264, r_hip_roll: 0.1215, r_hip_pitch: 0.1614, r_knee: 0.6507, r_ankle_pitch: 0.5439, r_ankle_roll: -0.0815}
- beat: 3.125
  pose: {head_pan: -0.0932, head_tilt: -0.1822, l_shoulder_pitch: 0.649, l_shoulder_roll: 0.1852, l_elbow: 1.8084, r_shoulder_pitch: 1.4908, r_shoulder_roll: 0.2, r_elbow: 0.9346, l_hip_yaw: -0.0442, l_hip_roll: 0.0225,
    l_hip_pitch: 0.6642, l_knee: 0.6769, l_ankle_pitch: 0.0689, l_ankle_roll: 0.0167, r_hip_yaw: -0.0386, r_hip_roll: 0.1204, r_hip_pitch: 0.1628, r_knee: 0.6527, r_ankle_pitch: 0.5464, r_ankle_roll: -0.0814}
- beat: 3.25
  pose: {head_pan: -0.0916, head_tilt: -0.1804, l_shoulder_pitch: 0.647, l_shoulder_roll: 0.1864, l_elbow: 1.8077, r_shoulder_pitch: 1.4886, r_shoulder_roll: 0.2, r_elbow: 0.9346, l_hip_yaw: -0.0534, l_hip_roll: 0.0205,
    l_hip_pitch: 0.6653, l_knee: 0.6731, l_ankle_pitch: 0.065, l_ankle_roll: 0.0171, r_hip_yaw: -0.0478, r_hip_roll: 0.1183, r_hip_pitch: 0.1636, r_knee: 0.655, r_ankle_pitch: 0.5489, r_ankle_roll: -0.0808}
- beat: 3.375
  pose: {head_pan: -0.0905, head_tilt: -0.1781, l_shoulder_pitch: 0.6452, l_shoulder_roll: 0.1876, l_elbow: 1.808, r_shoulder_pitch: 1.4871, r_shoulder_roll: 0.2, r_elbow: 0.9344, l_hip_yaw: -0.0607, l_hip_roll: 0.018,
    l_hip_pitch: 0.6653, l_knee: 0.6699, l_ankle_pitch: 0.0622, l_ankle_roll: 0.0178, r_hip_yaw: -0.055, r_hip_roll: 0.1157, r_hip_pitch: 0.1639, r_knee: 0.6573, r_ankle_pitch: 0.5513, r_ankle_roll: -0.0801}
- beat: 3.5
  pose: {head_pan: -0.0901, head_tilt: -0.1757, l_shoulder_pitch: 0.645, l_shoulder_roll: 0.1867, l_elbow: 1.8086, r_shoulder_pitch: 1.4857, r_shoulder_roll: 0.2, r_elbow: 0.9348, l_hip_yaw: -0.0672, l_hip_roll: 0.0151,
    l_hip_pitch: 0.6652, l_knee: 0.6665, l_ankle_pitch: 0.0593, l_ankle_roll: 0.0186, r_hip_yaw: -0.0615, r_hip_roll: 0.1128, r_hip_pitch: 0.1645, r_knee: 0.6599, r_ankle_pitch: 0.5537, r_ankle_roll: -0.0792}
- beat: 3.625
  pose: {head_pan: -0.09, head_tilt: -0.1734, l_shoulder_pitch: 0.6443, l_shoulder_roll: 0.1852, l_elbow: 1.8096, r_shoulder_pitch: 1.4835, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: -0.0736, l_hip_roll: 0.0116,
    l_hip_pitch: 0.6653, l_knee: 0.6619, l_ankle_pitch: 0.0557, l_ankle_roll: 0.0197, r_hip_yaw: -0.0678, r_hip_roll: 0.1092, r_hip_pitch: 0.1664, r_knee: 0.6632, r_ankle_pitch: 0.5562, r_ankle_roll: -0.078}
- beat: 3.75
  pose: {head_pan: -0.0899, head_tilt: -0.1711, l_shoulder_pitch: 0.6419, l_shoulder_roll: 0.185, l_elbow: 1.8107, r_shoulder_pitch: 1.4802, r_shoulder_roll: 0.2, r_elbow: 0.935, l_hip_yaw: -0.0802, l_hip_roll: 0.0077,
    l_hip_pitch: 0.6655, l_knee: 0.6568, l_ankle_pitch: 0.0516, l_ankle_roll: 0.0209, r_hip_yaw: -0.0743, r_hip_roll: 0.1052, r_hip_pitch: 0.1688, r_knee: 0.6669, r_ankle_pitch: 0.5588, r_ankle_roll: -0.0768}
- beat: 3.875
  pose: {head_pan: -0.0897, head_tilt: -0.1688, l_shoulder_pitch: 0.6391, l_shoulder_roll: 0.1851, l_elbow: 1.8119, r_shoulder_pitch: 1.4766, r_shoulder_roll: 0.2, r_elbow: 0.9346, l_hip_yaw: -0.0871, l_hip_roll: 0.0045,
    l_hip_pitch: 0.6655, l_knee: 0.6529, l_ankle_pitch: 0.0485, l_ankle_roll: 0.0218, r_hip_yaw: -0.0811, r_hip_roll: 0.1019, r_hip_pitch: 0.1698, r_knee: 0.6699, r_ankle_pitch: 0.5615, r_ankle_roll: -0.0757}
- beat: 4
  pose: {head_pan: -0.0901, head_tilt: -0.1669, l_shoulder_pitch: 0.6382, l_shoulder_roll: 0.1835, l_elbow: 1.8134, r_shoulder_pitch: 1.4744, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: -0.094, l_hip_roll: 0.004,
    l_hip_pitch: 0.6656, l_knee: 0.6523, l_ankle_pitch: 0.0473, l_ankle_roll: 0.0218, r_hip_yaw: -0.0881, r_hip_roll: 0.1012, r_hip_pitch: 0.168, r_knee: 0.6706, r_ankle_pitch: 0.5635, r_ankle_roll: -0.0756}
- beat: 4.125
  pose: {head_pan: -0.091, head_tilt: -0.1665, l_shoulder_pitch: 0.6396, l_shoulder_roll: 0.1813, l_elbow: 1.8146, r_shoulder_pitch: 1.4744, r_shoulder_roll: 0.2, r_elbow: 0.9366, l_hip_yaw: -0.1005, l_hip_roll: 0.0085,
    l_hip_pitch: 0.6667, l_knee: 0.6572, l_ankle_pitch: 0.0493, l_ankle_roll: 0.02, r_hip_yaw: -0.0948, r_hip_roll: 0.1055, r_hip_pitch: 0.1623, r_knee: 0.667, r_ankle_pitch: 0.5638, r_ankle_roll: -0.0771}
- beat: 4.25
  pose: {head_pan: -0.0923, head_tilt: -0.1672, l_shoulder_pitch: 0.6416, l_shoulder_roll: 0.181, l_elbow: 1.8146, r_shoulder_pitch: 1.475, r_shoulder_roll: 0.2, r_elbow: 0.9373, l_hip_yaw: -0.1073, l_hip_roll: 0.0181,
    l_hip_pitch: 0.6691, l_knee: 0.6668, l_ankle_pitch: 0.0538, l_ankle_roll: 0.0164, r_hip_yaw: -0.1018, r_hip_roll: 0.1146, r_hip_pitch: 0.1535, r_knee: 0.6597, r_ankle_pitch: 0.5626, r_ankle_roll: -0.0803}
- beat: 4.375
  pose: {head_pan: -0.0933, head_tilt: -0.1682, l_shoulder_pitch: 0.6437, l_shoulder_roll: 0.1835, l_elbow: 1.8138, r_shoulder_pitch: 1.475, r_shoulder_roll: 0.2, r_elbow: 0.9373, l_hip_yaw: -0.1155, l_hip_roll: 0.0317,
    l_hip_pitch: 0.6733, l_knee: 0.6796, l_ankle_pitch: 0.0595, l_ankle_roll: 0.0112, r_hip_yaw: -0.1104, r_hip_roll: 0.1277, r_hip_pitch: 0.1429, r_knee: 0.6497, r_ankle_pitch: 0.5605, r_ankle_roll: -0.0849}
- beat: 4.5
  pose: {head_pan: -0.094, head_tilt: -0.1683, l_shoulder_pitch: 0.6454, l_shoulder_roll: 0.1861, l_elbow: 1.8137, r_shoulder_pitch: 1.4753, r_shoulder_roll: 0.2, r_elbow: 0.9372, l_hip_yaw: -0.1249, l_hip_roll: 0.0454,
    l_hip_pitch: 0.6788, l_knee: 0.6909, l_ankle_pitch: 0.0637, l_ankle_roll: 0.0059, r_hip_yaw: -0.1199, r_hip_roll: 0.1407, r_hip_pitch: 0.1344, r_knee: 0.6407, r_ankle_pitch: 0.5583, r_ankle_roll: -0.0895}
- beat: 4.625
  pose: {head_pan: -0.0945, head_tilt: -0.1675, l_shoulder_pitch: 0.6462, l_shoulder_roll: 0.1868, l_elbow: 1.8153, r_shoulder_pitch: 1.4775, r_shoulder_roll: 0.2, r_elbow: 0.9357, l_hip_yaw: -0.1339, l_hip_roll: 0.0543,
    l_hip_pitch: 0.684, l_knee: 0.6956, l_ankle_pitch: 0.0638, l_ankle_roll: 0.0024, r_hip_yaw: -0.1289, r_hip_roll: 0.1489, r_hip_pitch: 0.1314, r_knee: 0.6358, r_ankle_pitch: 0.5572, r_ankle_roll: -0.0924}
- beat: 4.75
  pose: {head_pan: -0.095, head_tilt: -0.1672, l_shoulder_pitch: 0.6475, l_shoulder_roll: 0.1873, l_elbow: 1.8172, r_shoulder_pitch: 1.4806, r_shoulder_roll: 0.2, r_elbow: 0.9339, l_hip_yaw: -0.1414, l_hip_roll: 0.0581,
    l_hip_pitch: 0.6878, l_knee: 0.6955, l_ankle_pitch: 0.0616, l_ankle_roll: 0.0007, r_hip_yaw: -0.1363, r_hip_roll: 0.1524, r_hip_pitch: 0.1317, r_knee: 0.6345, r_ankle_pitch: 0.5571, r_ankle_roll: -0.0936}
- beat: 4.875
  pose: {head_pan: -0.0958, head_tilt: -0.1686, l_shoulder_pitch: 0.6499, l_shoulder_roll: 0.189, l_elbow: 1.8177, r_shoulder_pitch: 1.4827, r_shoulder_roll: 0.2, r_elbow: 0.9342, l_hip_yaw: -0.1472, l_hip_roll: 0.0581,
    l_hip_pitch: 0.6897, l_knee: 0.6921, l_ankle_pitch: 0.0581, l_ankle_roll: 0.0005, r_hip_yaw: -0.1419, r_hip_roll: 0.152, r_hip_pitch: 0.134, r_knee: 0.6357, r_ankle_pitch: 0.558, r_ankle_roll: -0.0936}
- beat: 5
  pose: {head_pan: -0.0967, head_tilt: -0.1708, l_shoulder_pitch: 0.6516, l_shoulder_roll: 0.1911, l_elbow: 1.8165, r_shoulder_pitch: 1.4843, r_shoulder_roll: 0.2, r_elbow: 0.9358, l_hip_yaw: -0.1519, l_hip_roll: 0.0558,
    l_hip_pitch: 0.6906, l_knee: 0.6873, l_ankle_pitch: 0.0542, l_ankle_roll: 0.0011, r_hip_yaw: -0.1465, r_hip_roll: 0.1496, r_hip_pitch: 0.137, r_knee: 0.6383, r_ankle_pitch: 0.5594, r_ankle_roll: -0.0928}
- beat: 5.125
  pose: {head_pan: -0.0974, head_tilt: -0.1721, l_shoulder_pitch: 0.6533, l_shoulder_roll: 0.1923, l_elbow: 1.8144, r_shoulder_pitch: 1.4879, r_shoulder_roll: 0.2, r_elbow: 0.9366, l_hip_yaw: -0.1554, l_hip_roll: 0.0528,
    l_hip_pitch: 0.6908, l_knee: 0.6823, l_ankle_pitch: 0.0505, l_ankle_roll: 0.0021, r_hip_yaw: -0.1498, r_hip_roll: 0.1464, r_hip_pitch: 0.1401, r_knee: 0.6413, r_ankle_pitch: 0.5608, r_ankle_roll: -0.0918}
- beat: 5.25
  pose: {head_pan: -0.0978, head_tilt: -0.1716, l_shoulder_pitch: 0.6577, l_shoulder_roll: 0.1926, l_elbow: 1.8128, r_shoulder_pitch: 1.4941, r_shoulder_roll: 0.2, r_elbow: 0.937, l_hip_yaw: -0.1578, l_hip_roll: 0.0507,
    l_hip_pitch: 0.6914, l_knee: 0.6781, l_ankle_pitch: 0.0474, l_ankle_roll: 0.0027, r_hip_yaw: -0.152, r_hip_roll: 0.1443, r_hip_pitch: 0.1432, r_knee: 0.6436, r_ankle_pitch: 0.5617, r_ankle_roll: -0.0911}
- beat: 5.375
  pose: {head_pan: -0.0971, head_tilt: -0.1691, l_shoulder_pitch: 0.6658, l_shoulder_roll: 0.1928, l_elbow: 1.8117, r_shoulder_pitch: 1.5019, r_shoulder_roll: 0.2, r_elbow: 0.9383, l_hip_yaw: -0.1593, l_hip_roll: 0.0508,
    l_hip_pitch: 0.6926, l_knee: 0.676, l_ankle_pitch: 0.0454, l_ankle_roll: 0.0026, r_hip_yaw: -0.1534, r_hip_roll: 0.1443, r_hip_pitch: 0.1454, r_knee: 0.6444, r_ankle_pitch: 0.5616, r_ankle_roll: -0.0911}
- beat: 5.5
  pose: {head_pan: -0.0942, head_tilt: -0.1644, l_shoulder_pitch: 0.6758, l_shoulder_roll: 0.1933, l_elbow: 1.811, r_shoulder_pitch: 1.5099, r_shoulder_roll: 0.2, r_elbow: 0.9404, l_hip_yaw: -0.1598, l_hip_roll: 0.0529,
    l_hip_pitch: 0.6939, l_knee: 0.6768, l_ankle_pitch: 0.0454, l_ankle_roll: 0.0018, r_hip_yaw: -0.1539, r_hip_roll: 0.1463, r_hip_pitch: 0.1455, r_knee: 0.6433, r_ankle_pitch: 0.5609, r_ankle_roll: -0.0918}
- beat: 5.625
  pose: {head_pan: -0.0892, head_tilt: -0.1574, l_shoulder_pitch: 0.6851, l_shoulder_roll: 0.1925, l_elbow: 1.811, r_shoulder_pitch: 1.518, r_shoulder_roll: 0.2, r_elbow: 0.9414, l_hip_yaw: -0.1571, l_hip_roll: 0.0559,
    l_hip_pitch: 0.6941, l_knee: 0.6808, l_ankle_pitch: 0.0482, l_ankle_roll: 0.0008, r_hip_yaw: -0.1513, r_hip_roll: 0.1493, r_hip_pitch: 0.1432, r_knee: 0.6407, r_ankle_pitch: 0.5595, r_ankle_roll: -0.0928}
- beat: 5.75
  pose: {head_pan: -0.0845, head_tilt: -0.1506, l_shoulder_pitch: 0.6915, l_shoulder_roll: 0.1882, l_elbow: 1.8116, r_shoulder_pitch: 1.5257, r_shoulder_roll: 0.2, r_elbow: 0.9404, l_hip_yaw: -0.1483, l_hip_roll: 0.0577,
    l_hip_pitch: 0.6919, l_knee: 0.6872, l_ankle_pitch: 0.054, l_ankle_roll: 0.0005, r_hip_yaw: -0.1427, r_hip_roll: 0.1516, r_hip_pitch: 0.1393, r_knee: 0.6376, r_ankle_pitch: 0.5575, r_ankle_roll: -0.0935}
- beat: 5.875
  pose: {head_pan: -0.0821, head_tilt: -0.1469, l_shoulder_pitch: 0.6934, l_shoulder_roll: 0.1804, l_elbow: 1.8113, r_shoulder_pitch: 1.5296, r_shoulder_roll: 0.2, r_elbow: 0.939, l_hip_yaw: -0.1319, l_hip_roll: 0.0565,
    l_hip_pitch: 0.6858, l_knee: 0.6949, l_ankle_pitch: 0.0628, l_ankle_roll: 0.0016, r_hip_yaw: -0.1267, r_hip_roll: 0.1511, r_hip_pitch: 0.134, r_knee: 0.6353, r_ankle_pitch: 0.5556, r_ankle_roll: -0.0931}
- beat: 6
  pose: {head_pan: -0.0824, head_tilt: -0.1464, l_shoulder_pitch: 0.6903, l_shoulder_roll: 0.1695, l_elbow: 1.8082, r_shoulder_pitch: 1.5257, r_shoulder_roll: 0.2, r_elbow: 0.9387, l_hip_yaw: -0.1076, l_hip_roll: 0.051,
    l_hip_pitch: 0.6751, l_knee: 0.7029, l_ankle_pitch: 0.0744, l_ankle_roll: 0.0046, r_hip_yaw: -0.1031, r_hip_roll: 0.1467, r_hip_pitch: 0.1277, r_knee: 0.6346, r_ankle_pitch: 0.5541, r_ankle_roll: -0.0912}
- beat: 6.125
  pose: {head_pan: -0.0848, head_tilt: -0.1466, l_shoulder_pitch: 0.6841, l_shoulder_roll: 0.1549, l_elbow: 1.8007, r_shoulder_pitch: 1.5168, r_shoulder_roll: 0.2, r_elbow: 0.9374, l_hip_yaw: -0.0761, l_hip_roll: 0.0421,
    l_hip_pitch: 0.6613, l_knee: 0.7088, l_ankle_pitch: 0.0866, l_ankle_roll: 0.009, r_hip_yaw: -0.0722, r_hip_roll: 0.1389, r_hip_pitch: 0.1231, r_knee: 0.6363, r_ankle_pitch: 0.5526, r_ankle_roll: -0.0879}
- beat: 6.25
  pose: {head_pan: -0.0884, head_tilt: -0.1465, l_shoulder_pitch: 0.6793, l_shoulder_roll: 0.1386, l_elbow: 1.7873, r_shoulder_pitch: 1.5089, r_shoulder_roll: 0.2, r_elbow: 0.9323, l_hip_yaw: -0.0368, l_hip_roll: 0.0297,
    l_hip_pitch: 0.6464, l_knee: 0.7092, l_ankle_pitch: 0.0964, l_ankle_roll: 0.0147, r_hip_yaw: -0.0335, r_hip_roll: 0.1273, r_hip_pitch: 0.1248, r_knee: 0.6412, r_ankle_pitch: 0.5503, r_ankle_roll: -0.083}
- beat: 6.375
  pose: {head_pan: -0.0917, head_tilt: -0.1469, l_shoulder_pitch: 0.6812, l_shoulder_roll: 0.1272, l_elbow: 1.7683, r_shoulder_pitch: 1.5065, r_shoulder_roll: 0.2, r_elbow: 0.9234, l_hip_yaw: 0.0072, l_hip_roll: 0.0154,
    l_hip_pitch: 0.6322, l_knee: 0.7041, l_ankle_pitch: 0.103, l_ankle_roll: 0.021, r_hip_yaw: 0.0103, r_hip_roll: 0.1134, r_hip_pitch: 0.1332, r_knee: 0.6488, r_ankle_pitch: 0.5469, r_ankle_roll: -0.077}
- beat: 6.5
  pose: {head_pan: -0.0938, head_tilt: -0.1489, l_shoulder_pitch: 0.695, l_shoulder_roll: 0.1256, l_elbow: 1.7446, r_shoulder_pitch: 1.5107, r_shoulder_roll: 0.2, r_elbow: 0.9145, l_hip_yaw: 0.0522, l_hip_roll: 0.001,
    l_hip_pitch: 0.6206, l_knee: 0.6948, l_ankle_pitch: 0.1061, l_ankle_roll: 0.027, r_hip_yaw: 0.0553, r_hip_roll: 0.0985, r_hip_pitch: 0.1474, r_knee: 0.6578, r_ankle_pitch: 0.5424, r_ankle_roll: -0.0706}
- beat: 6.625
  pose: {head_pan: -0.095, head_tilt: -0.1516, l_shoulder_pitch: 0.7166, l_shoulder_roll: 0.1315, l_elbow: 1.7224, r_shoulder_pitch: 1.5188, r_shoulder_roll: 0.2, r_elbow: 0.9101, l_hip_yaw: 0.0951, l_hip_roll: -0.0122,
    l_hip_pitch: 0.6123, l_knee: 0.684, l_ankle_pitch: 0.1066, l_ankle_roll: 0.0321, r_hip_yaw: 0.0985, r_hip_roll: 0.0842, r_hip_pitch: 0.1648, r_knee: 0.6667, r_ankle_pitch: 0.5369, r_ankle_roll: -0.0644}
- beat: 6.75
  pose: {head_pan: -0.0951, head_tilt: -0.1553, l_shoulder_pitch: 0.7388, l_shoulder_roll: 0.1445, l_elbow: 1.7097, r_shoulder_pitch: 1.5277, r_shoulder_roll: 0.2, r_elbow: 0.9116, l_hip_yaw: 0.1347, l_hip_roll: -0.0233,
    l_hip_pitch: 0.6079, l_knee: 0.673, l_ankle_pitch: 0.1055, l_ankle_roll: 0.0362, r_hip_yaw: 0.1385, r_hip_roll: 0.0714, r_hip_pitch: 0.1844, r_knee: 0.6744, r_ankle_pitch: 0.5305, r_ankle_roll: -0.0586}
- beat: 6.875
  pose: {head_pan: -0.0941, head_tilt: -0.1597, l_shoulder_pitch: 0.7546, l_shoulder_roll: 0.1608, l_elbow: 1.7068, r_shoulder_pitch: 1.5345, r_shoulder_roll: 0.2, r_elbow: 0.9153, l_hip_yaw: 0.1715, l_hip_roll: -0.0326,
    l_hip_pitch: 0.6056, l_knee: 0.6631, l_ankle_pitch: 0.104, l_ankle_roll: 0.0394, r_hip_yaw: 0.1758, r_hip_roll: 0.0599, r_hip_pitch: 0.2038, r_knee: 0.6808, r_ankle_pitch: 0.5235, r_ankle_roll: -0.0532}
- beat: 7
  pose: {head_pan: -0.0931, head_tilt: -0.1641, l_shoulder_pitch: 0.7612, l_shoulder_roll: 0.1768, l_elbow: 1.7127, r_shoulder_pitch: 1.5396, r_shoulder_roll: 0.2, r_elbow: 0.9197, l_hip_yaw: 0.2029, l_hip_roll: -0.0401,
    l_hip_pitch: 0.6062, l_knee: 0.6544, l_ankle_pitch: 0.1019, l_ankle_roll: 0.0419, r_hip_yaw: 0.2077, r_hip_roll: 0.0502, r_hip_pitch: 0.2226, r_knee: 0.6854, r_ankle_pitch: 0.5164, r_ankle_roll: -0.0485}
- beat: 7.125
  pose: {head_pan: -0.0932, head_tilt: -0.1677, l_shoulder_pitch: 0.7628, l_shoulder_roll: 0.1894, l_elbow: 1.7212, r_shoulder_pitch: 1.5437, r_shoulder_roll: 0.2, r_elbow: 0.9243, l_hip_yaw: 0.228, l_hip_roll: -0.046,
    l_hip_pitch: 0.6097, l_knee: 0.6462, l_ankle_pitch: 0.0983, l_ankle_roll: 0.0438, r_hip_yaw: 0.2334, r_hip_roll: 0.0422, r_hip_pitch: 0.2411, r_knee: 0.6885, r_ankle_pitch: 0.5092, r_ankle_roll: -0.0446}
- beat: 7.25
  pose: {head_pan: -0.0947, head_tilt: -0.1695, l_shoulder_pitch: 0.7617, l_shoulder_roll: 0.1975, l_elbow: 1.7292, r_shoulder_pitch: 1.5457, r_shoulder_roll: 0.2, r_elbow: 0.9287, l_hip_yaw: 0.2444, l_hip_roll: -0.0502,
    l_hip_pitch: 0.6166, l_knee: 0.6383, l_ankle_pitch: 0.0927, l_ankle_roll: 0.045, r_hip_yaw: 0.2505, r_hip_roll: 0.0365, r_hip_pitch: 0.2591, r_knee: 0.6904, r_ankle_pitch: 0.5024, r_ankle_roll: -0.0419}
- beat: 7.375
  pose: {head_pan: -0.0968, head_tilt: -0.1688, l_shoulder_pitch: 0.7594, l_shoulder_roll: 0.2034, l_elbow: 1.7357, r_shoulder_pitch: 1.546, r_shoulder_roll: 0.2, r_elbow: 0.9331, l_hip_yaw: 0.2525, l_hip_roll: -0.0532,
    l_hip_pitch: 0.625, l_knee: 0.6307, l_ankle_pitch: 0.086, l_ankle_roll: 0.046, r_hip_yaw: 0.2594, r_hip_roll: 0.0327, r_hip_pitch: 0.2752, r_knee: 0.6917, r_ankle_pitch: 0.4968, r_ankle_roll: -0.0402}
- beat: 7.5
  pose: {head_pan: -0.099, head_tilt: -0.1651, l_shoulder_pitch: 0.7574, l_shoulder_roll: 0.2089, l_elbow: 1.7413, r_shoulder_pitch: 1.5459, r_shoulder_roll: 0.2, r_elbow: 0.9365, l_hip_yaw: 0.252, l_hip_roll: -0.0554,
    l_hip_pitch: 0.6329, l_knee: 0.6239, l_ankle_pitch: 0.0789, l_ankle_roll: 0.0467, r_hip_yaw: 0.2596, r_hip_roll: 0.0303, r_hip_pitch: 0.2874, r_knee: 0.6933, r_ankle_pitch: 0.4937, r_ankle_roll: -0.0394}
- beat: 7.625
  pose: {head_pan: -0.1007, head_tilt: -0.1603, l_shoulder_pitch: 0.757, l_shoulder_roll: 0.2149, l_elbow: 1.7462, r_shoulder_pitch: 1.5463, r_shoulder_roll: 0.2, r_elbow: 0.9379, l_hip_yaw: 0.2455, l_hip_roll: -0.057,
    l_hip_pitch: 0.6387, l_knee: 0.6186, l_ankle_pitch: 0.0728, l_ankle_roll: 0.0472, r_hip_yaw: 0.2536, r_hip_roll: 0.0293, r_hip_pitch: 0.2946, r_knee: 0.6951, r_ankle_pitch: 0.4932, r_ankle_roll: -0.0395}
- beat: 7.75
  pose: {head_pan: -0.1018, head_tilt: -0.1573, l_shoulder_pitch: 0.7559, l_shoulder_roll: 0.2207, l_elbow: 1.7508, r_shoulder_pitch: 1.546, r_shoulder_roll: 0.2, r_elbow: 0.9382, l_hip_yaw: 0.2358, l_hip_roll: -0.057,
    l_hip_pitch: 0.6413, l_knee: 0.6164, l_ankle_pitch: 0.0694, l_ankle_roll: 0.0472, r_hip_yaw: 0.2441, r_hip_roll: 0.0302, r_hip_pitch: 0.2956, r_knee: 0.6961, r_ankle_pitch: 0.4948, r_ankle_roll: -0.0404}
- beat: 7.875
  pose: {head_pan: -0.1025, head_tilt: -0.1581, l_shoulder_pitch: 0.7506, l_shoulder_roll: 0.2257, l_elbow: 1.7553, r_shoulder_pitch: 1.5427, r_shoulder_roll: 0.2, r_elbow: 0.9396, l_hip_yaw: 0.2256, l_hip_roll: -0.0537,
    l_hip_pitch: 0.6416, l_knee: 0.6186, l_ankle_pitch: 0.0696, l_ankle_roll: 0.046, r_hip_yaw: 0.2337, r_hip_roll: 0.0344, r_hip_pitch: 0.2903, r_knee: 0.6947, r_ankle_pitch: 0.4969, r_ankle_roll: -0.0425}
- beat: 8
  pose: {head_pan: -0.1029, head_tilt: -0.1622, l_shoulder_pitch: 0.7421, l_shoulder_roll: 0.2301, l_elbow: 1.7593, r_shoulder_pitch: 1.5379, r_shoulder_roll: 0.2, r_elbow: 0.9417, l_hip_yaw: 0.2155, l_hip_roll: -0.0463,
    l_hip_pitch: 0.6417, l_knee: 0.6247, l_ankle_pitch: 0.0724, l_ankle_roll: 0.0434, r_hip_yaw: 0.2234, r_hip_roll: 0.0427, r_hip_pitch: 0.2812, r_knee: 0.6901, r_ankle_pitch: 0.4982, r_ankle_roll: -0.046}
- beat: 8.125
  pose: {head_pan: -0.1026, head_tilt: -0.1669, l_shoulder_pitch: 0.735, l_shoulder_roll: 0.2342, l_elbow: 1.7621, r_shoulder_pitch: 1.5352, r_shoulder_roll: 0.2, r_elbow: 0.9419, l_hip_yaw: 0.205, l_hip_roll: -0.0369,
    l_hip_pitch: 0.6433, l_knee: 0.6318, l_ankle_pitch: 0.0751, l_ankle_roll: 0.04, r_hip_yaw: 0.2128, r_hip_roll: 0.0529, r_hip_pitch: 0.2721, r_knee: 0.684, r_ankle_pitch: 0.4985, r_ankle_roll: -0.0501}
- beat: 8.25
  pose: {head_pan: -0.1018, head_tilt: -0.1699, l_shoulder_pitch: 0.7307, l_shoulder_roll: 0.2388, l_elbow: 1.7653, r_shoulder_pitch: 1.5347, r_shoulder_roll: 0.2, r_elbow: 0.9413, l_hip_yaw: 0.1942, l_hip_roll: -0.0286,
    l_hip_pitch: 0.6459, l_knee: 0.6373, l_ankle_pitch: 0.0765, l_ankle_roll: 0.0371, r_hip_yaw: 0.202, r_hip_roll: 0.062, r_hip_pitch: 0.2653, r_knee: 0.6787, r_ankle_pitch: 0.4986, r_ankle_roll: -0.0539}
- beat: 8.375
  pose: {head_pan: -0.1015, head_tilt: -0.1717, l_shoulder_pitch: 0.7282, l_shoulder_roll: 0.243, l_elbow: 1.7706, r_shoulder_pitch: 1.5339, r_shoulder_roll: 0.2, r_elbow: 0.9438, l_hip_yaw: 0.1838, l_hip_roll: -0.0218,
    l_hip_pitch: 0.6488, l_knee: 0.6415, l_ankle_pitch: 0.077, l_ankle_roll: 0.0346, r_hip_yaw: 0.1916, r_hip_roll: 0.0695, r_hip_pitch: 0.2601, r_knee: 0.6745, r_ankle_pitch: 0.4989, r_ankle_roll: -0.057}
- beat: 8.5
  pose: {head_pan: -0.1019, head_tilt: -0.1729, l_shoulder_pitch: 0.7257, l_shoulder_roll: 0.2451, l_elbow: 1.7772, r_shoulder_pitch: 1.5336, r_shoulder_roll: 0.2, r_elbow: 0.9493, l_hip_yaw: 0.1734, l_hip_roll: -0.0159,
    l_hip_pitch: 0.6516, l_knee: 0.645, l_ankle_pitch: 0.0771, l_ankle_roll: 0.0325, r_hip_yaw: 0.1811, r_hip_roll: 0.0761, r_hip_pitch: 0.2554, r_knee: 0.6709, r_ankle_pitch: 0.4994, r_ankle_roll: -0.0598}
- beat: 8.625
  pose: {head_pan: -0.1027, head_tilt: -0.1732, l_shoulder_pitch: 0.7241, l_shoulder_roll: 0.244, l_elbow: 1.7822, r_shoulder_pitch: 1.5358, r_shoulder_roll: 0.2, r_elbow: 0.9539, l_hip_yaw: 0.162, l_hip_roll: -0.0107,
    l_hip_pitch: 0.6543, l_knee: 0.6479, l_ankle_pitch: 0.0768, l_ankle_roll: 0.0307, r_hip_yaw: 0.1697, r_hip_roll: 0.082, r_hip_pitch: 0.251, r_knee: 0.668, r_ankle_pitch: 0.5004, r_ankle_roll: -0.0624}
- beat: 8.75
  pose: {head_pan: -0.1033, head_tilt: -0.1725, l_shoulder_pitch: 0.7256, l_shoulder_roll: 0.2405, l_elbow: 1.7834, r_shoulder_pitch: 1.5388, r_shoulder_roll: 0.2, r_elbow: 0.9559, l_hip_yaw: 0.1487, l_hip_roll: -0.0058,
    l_hip_pitch: 0.6574, l_knee: 0.6501, l_ankle_pitch: 0.0756, l_ankle_roll: 0.0289, r_hip_yaw: 0.1565, r_hip_roll: 0.0876, r_hip_pitch: 0.2469, r_knee: 0.6655, r_ankle_pitch: 0.5017, r_ankle_roll: -0.0648}
- beat: 8.875
  pose: {head_pan: -0.1035, head_tilt: -0.1715, l_shoulder_pitch: 0.7297, l_shoulder_roll: 0.2364, l_elbow: 1.7809, r_shoulder_pitch: 1.5409, r_shoulder_roll: 0.2, r_elbow: 0.9564, l_hip_yaw: 0.1327, l_hip_roll: -0.0013,
    l_hip_pitch: 0.6609, l_knee: 0.6514, l_ankle_pitch: 0.0733, l_ankle_roll: 0.0273, r_hip_yaw: 0.1406, r_hip_roll: 0.0929, r_hip_pitch: 0.243, r_knee: 0.6636, r_ankle_pitch: 0.5038, r_ankle_roll: -0.0673}
- beat: 9
  pose: {head_pan: -0.1032, head_tilt: -0.1706, l_shoulder_pitch: 0.7323, l_shoulder_roll: 0.2334, l_elbow: 1.778, r_shoulder_pitch: 1.5412, r_shoulder_roll: 0.2, r_elbow: 0.957, l_hip_yaw: 0.1154, l_hip_roll: 0.0025,
    l_hip_pitch: 0.6639, l_knee: 0.6524, l_ankle_pitch: 0.0709, l_ankle_roll: 0.0258, r_hip_yaw: 0.1233, r_hip_roll: 0.0975, r_hip_pitch: 0.2385, r_knee: 0.6623, r_ankle_pitch: 0.5065, r_ankle_roll: -0.0695}
- beat: 9.125
  pose: {head_pan: -0.1026, head_tilt: -0.1704, l_shoulder_pitch: 0.731, l_shoulder_roll: 0.2321, l_elbow: 1.7764, r_shoulder_pitch: 1.5388, r_shoulder_roll: 0.2, r_elbow: 0.9581, l_hip_yaw: 0.0978, l_hip_roll: 0.0058,
    l_hip_pitch: 0.665, l_knee: 0.6546, l_ankle_pitch: 0.0699, l_ankle_roll: 0.0245, r_hip_yaw: 0.1055, r_hip_roll: 0.1016, r_hip_pitch: 0.2314, r_knee: 0.6611, r_ankle_pitch: 0.5103, r_ankle_roll: -0.0716}
- beat: 9.25
  pose: {head_pan: -0.1024, head_tilt: -0.1702, l_shoulder_pitch: 0.7283, l_shoulder_roll: 0.2311, l_elbow: 1.7753, r_shoulder_pitch: 1.535, r_shoulder_roll: 0.2, r_elbow: 0.9589, l_hip_yaw: 0.0802, l_hip_roll: 0.009,
    l_hip_pitch: 0.6637, l_knee: 0.659, l_ankle_pitch: 0.0712, l_ankle_roll: 0.0232, r_hip_yaw: 0.0876, r_hip_roll: 0.1054, r_hip_pitch: 0.2206, r_knee: 0.6595, r_ankle_pitch: 0.5151, r_ankle_roll: -0.0735}
- beat: 9.375
  pose: {head_pan: -0.1023, head_tilt: -0.1694, l_shoulder_pitch: 0.7272, l_shoulder_roll: 0.2298, l_elbow: 1.7742, r_shoulder_pitch: 1.5316, r_shoulder_roll: 0.2, r_elbow: 0.9594, l_hip_yaw: 0.0629, l_hip_roll: 0.0113,
    l_hip_pitch: 0.6597, l_knee: 0.6657, l_ankle_pitch: 0.0749, l_ankle_roll: 0.0221, r_hip_yaw: 0.0696, r_hip_roll: 0.1083, r_hip_pitch: 0.2059, r_knee: 0.6577, r_ankle_pitch: 0.5211, r_ankle_roll: -0.0751}
- beat: 9.5
  pose: {head_pan: -0.102, head_tilt: -0.1679, l_shoulder_pitch: 0.7273, l_shoulder_roll: 0.2274, l_elbow: 1.7732, r_shoulder_pitch: 1.5294, r_shoulder_roll: 0.2, r_elbow: 0.9596, l_hip_yaw: 0.0459, l_hip_roll: 0.0112,
    l_hip_pitch: 0.6534, l_knee: 0.6722, l_ankle_pitch: 0.0794, l_ankle_roll: 0.022, r_hip_yaw: 0.0518, r_hip_roll: 0.1087, r_hip_pitch: 0.1897, r_knee: 0.6571, r_ankle_pitch: 0.5284, r_ankle_roll: -0.0758}
- beat: 9.625
  pose: {head_pan: -0.1009, head_tilt: -0.1659, l_shoulder_pitch: 0.7258, l_shoulder_roll: 0.2227, l_elbow: 1.7726, r_shoulder_pitch: 1.5264, r_shoulder_roll: 0.2, r_elbow: 0.9601, l_hip_yaw: 0.0286, l_hip_roll: 0.0065,
    l_hip_pitch: 0.6452, l_knee: 0.6758, l_ankle_pitch: 0.0827, l_ankle_roll: 0.0234, r_hip_yaw: 0.0337, r_hip_roll: 0.1045, r_hip_pitch: 0.1743, r_knee: 0.6594, r_ankle_pitch: 0.5374, r_ankle_roll: -0.0748}
- beat: 9.75
  pose: {head_pan: -0.0992, head_tilt: -0.164, l_shoulder_pitch: 0.7216, l_shoulder_roll: 0.216, l_elbow: 1.7719, r_shoulder_pitch: 1.5217, r_shoulder_roll: 0.2, r_elbow: 0.9616, l_hip_yaw: 0.0107, l_hip_roll: -0.0025,
    l_hip_pitch: 0.6369, l_knee: 0.6751, l_ankle_pitch: 0.0832, l_ankle_roll: 0.0263, r_hip_yaw: 0.0151, r_hip_roll: 0.096, r_hip_pitch: 0.1624, r_knee: 0.6645, r_ankle_pitch: 0.5473, r_ankle_roll: -0.0722}
- beat: 9.875
  pose: {head_pan: -0.0972, head_tilt: -0.1626, l_shoulder_pitch: 0.7162, l_shoulder_roll: 0.2088, l_elbow: 1.7705, r_shoulder_pitch: 1.5178, r_shoulder_roll: 0.2, r_elbow: 0.963, l_hip_yaw: -0.0073, l_hip_roll: -0.0133,
    l_hip_pitch: 0.6309, l_knee: 0.6698, l_ankle_pitch: 0.0799, l_ankle_roll: 0.0299, r_hip_yaw: -0.0033, r_hip_roll: 0.0854, r_hip_pitch: 0.1562, r_knee: 0.6717, r_ankle_pitch: 0.5568, r_ankle_roll: -0.0689}
- beat: 10
  pose: {head_pan: -0.0953, head_tilt: -0.1617, l_shoulder_pitch: 0.7136, l_shoulder_roll: 0.2012, l_elbow: 1.7672, r_shoulder_pitch: 1.5182, r_shoulder_roll: 0.2, r_elbow: 0.9625, l_hip_yaw: -0.0256, l_hip_roll: -0.0223,
    l_hip_pitch: 0.6288, l_knee: 0.6627, l_ankle_pitch: 0.0741, l_ankle_roll: 0.0327, r_hip_yaw: -0.0216, r_hip_roll: 0.0765, r_hip_pitch: 0.1545, r_knee: 0.6785, r_ankle_pitch: 0.5644, r_ankle_roll: -0.0662}
- beat: 10.125
  pose: {head_pan: -0.094, head_tilt: -0.1608, l_shoulder_pitch: 0.717, l_shoulder_roll: 0.1942, l_elbow: 1.7624, r_shoulder_pitch: 1.5226, r_shoulder_roll: 0.2, r_elbow: 0.9613, l_hip_yaw: -0.0436, l_hip_roll: -0.027,
    l_hip_pitch: 0.6303, l_knee: 0.6563, l_ankle_pitch: 0.0674, l_ankle_roll: 0.034, r_hip_yaw: -0.0395, r_hip_roll: 0.0717, r_hip_pitch: 0.1551, r_knee: 0.6832, r_ankle_pitch: 0.5697, r_ankle_roll: -0.0648}
- beat: 10.25
  pose: {head_pan: -0.093, head_tilt: -0.1603, l_shoulder_pitch: 0.7245, l_shoulder_roll: 0.19, l_elbow: 1.759, r_shoulder_pitch: 1.5272, r_shoulder_roll: 0.2, r_elbow: 0.9616, l_hip_yaw: -0.0581, l_hip_roll: -0.0281,
    l_hip_pitch: 0.634, l_knee: 0.6513, l_ankle_pitch: 0.0613, l_ankle_roll: 0.0341, r_hip_yaw: -0.0538, r_hip_roll: 0.0705, r_hip_pitch: 0.1574, r_knee: 0.6858, r_ankle_pitch: 0.5724, r_ankle_roll: -0.0646}
- beat: 10.375
  pose: {head_pan: -0.0919, head_tilt: -0.1605, l_shoulder_pitch: 0.7305, l_shoulder_roll: 0.1891, l_elbow: 1.7582, r_shoulder_pitch: 1.5296, r_shoulder_roll: 0.2, r_elbow: 0.9622, l_hip_yaw: -0.0657, l_hip_roll: -0.0269,
    l_hip_pitch: 0.6382, l_knee: 0.6478, l_ankle_pitch: 0.0567, l_ankle_roll: 0.0335, r_hip_yaw: -0.0611, r_hip_roll: 0.0714, r_hip_pitch: 0.1612, r_knee: 0.6867, r_ankle_pitch: 0.5727, r_ankle_roll: -0.065}
- beat: 10.5
  pose: {head_pan: -0.0904, head_tilt: -0.1607, l_shoulder_pitch: 0.7344, l_shoulder_roll: 0.1896, l_elbow: 1.7579, r_shoulder_pitch: 1.5312, r_shoulder_roll: 0.2, r_elbow: 0.9615, l_hip_yaw: -0.0643, l_hip_roll: -0.0249,
    l_hip_pitch: 0.6416, l_knee: 0.6457, l_ankle_pitch: 0.0543, l_ankle_roll: 0.0328, r_hip_yaw: -0.0593, r_hip_roll: 0.0734, r_hip_pitch: 0.1662, r_knee: 0.6865, r_ankle_pitch: 0.5706, r_ankle_roll: -0.0657}
- beat: 10.625
  pose: {head_pan: -0.0889, head_tilt: -0.1596, l_shoulder_pitch: 0.7397, l_shoulder_roll: 0.1886, l_elbow: 1.7552, r_shoulder_pitch: 1.5332, r_shoulder_roll: 0.2, r_elbow: 0.961, l_hip_yaw: -0.054, l_hip_roll: -0.023,
    l_hip_pitch: 0.6442, l_knee: 0.6443, l_ankle_pitch: 0.0535, l_ankle_roll: 0.0324, r_hip_yaw: -0.0488, r_hip_roll: 0.0754, r_hip_pitch: 0.173, r_knee: 0.6859, r_ankle_pitch: 0.5665, r_ankle_roll: -0.0662}
- beat: 10.75
  pose: {head_pan: -0.0873, head_tilt: -0.1571, l_shoulder_pitch: 0.7488, l_shoulder_roll: 0.1848, l_elbow: 1.7479, r_shoulder_pitch: 1.534, r_shoulder_roll: 0.2, r_elbow: 0.9622, l_hip_yaw: -0.0331, l_hip_roll: -0.0216,
    l_hip_pitch: 0.646, l_knee: 0.6429, l_ankle_pitch: 0.0543, l_ankle_roll: 0.0324, r_hip_yaw: -0.0274, r_hip_roll: 0.0769, r_hip_pitch: 0.1829, r_knee: 0.6851, r_ankle_pitch: 0.5597, r_ankle_roll: -0.0662}
- beat: 10.875
  pose: {head_pan: -0.0856, head_tilt: -0.1546, l_shoulder_pitch: 0.7615, l_shoulder_roll: 0.1795, l_elbow: 1.7357, r_shoulder_pitch: 1.533, r_shoulder_roll: 0.2, r_elbow: 0.9647, l_hip_yaw: -0.0022, l_hip_roll: -0.0207,
    l_hip_pitch: 0.647, l_knee: 0.6419, l_ankle_pitch: 0.0566, l_ankle_roll: 0.0329, r_hip_yaw: 0.0039, r_hip_roll: 0.0777, r_hip_pitch: 0.1953, r_knee: 0.6841, r_ankle_pitch: 0.5507, r_ankle_roll: -0.0657}
- beat: 11
  pose: {head_pan: -0.0831, head_tilt: -0.1523, l_shoulder_pitch: 0.7796, l_shoulder_roll: 0.1733, l_elbow: 1.7179, r_shoulder_pitch: 1.5289, r_shoulder_roll: 0.1999, r_elbow: 0.9724, l_hip_yaw: 0.0391,
    l_hip_roll: -0.0204, l_hip_pitch: 0.6464, l_knee: 0.6423, l_ankle_pitch: 0.0615, l_ankle_roll: 0.0336, r_hip_yaw: 0.0455, r_hip_roll: 0.0773, r_hip_pitch: 0.2086, r_knee: 0.6822, r_ankle_pitch: 0.5394,
    r_ankle_roll: -0.0643}
- beat: 11.125
  pose: {head_pan: -0.0795, head_tilt: -0.1497, l_shoulder_pitch: 0.8042, l_shoulder_roll: 0.165, l_elbow: 1.6939, r_shoulder_pitch: 1.521, r_shoulder_roll: 0.1988, r_elbow: 0.9884, l_hip_yaw: 0.0864, l_hip_roll: -0.0207,
    l_hip_pitch: 0.6438, l_knee: 0.6442, l_ankle_pitch: 0.0688, l_ankle_roll: 0.0346, r_hip_yaw: 0.093, r_hip_roll: 0.0756, r_hip_pitch: 0.2211, r_knee: 0.68, r_ankle_pitch: 0.5274, r_ankle_roll: -0.062}
- beat: 11.25
  pose: {head_pan: -0.0744, head_tilt: -0.1468, l_shoulder_pitch: 0.8383, l_shoulder_roll: 0.15, l_elbow: 1.6543, r_shoulder_pitch: 1.5094, r_shoulder_roll: 0.1918, r_elbow: 1.0054, l_hip_yaw: 0.1367, l_hip_roll: -0.0235,
    l_hip_pitch: 0.6382, l_knee: 0.6465, l_ankle_pitch: 0.0777, l_ankle_roll: 0.0364, r_hip_yaw: 0.1433, r_hip_roll: 0.0705, r_hip_pitch: 0.2319, r_knee: 0.6787, r_ankle_pitch: 0.5163, r_ankle_roll: -0.0579}
- beat: 11.375
  pose: {head_pan: -0.0692, head_tilt: -0.1438, l_shoulder_pitch: 0.8762, l_shoulder_roll: 0.1295, l_elbow: 1.6013, r_shoulder_pitch: 1.5005, r_shoulder_roll: 0.1764, r_elbow: 1.0085, l_hip_yaw: 0.1875,
    l_hip_roll: -0.0286, l_hip_pitch: 0.6314, l_knee: 0.6477, l_ankle_pitch: 0.0862, l_ankle_roll: 0.039, r_hip_yaw: 0.1938, r_hip_roll: 0.0623, r_hip_pitch: 0.2427, r_knee: 0.6789, r_ankle_pitch: 0.5062,
    r_ankle_roll: -0.0521}
- beat: 11.5
  pose: {head_pan: -0.0659, head_tilt: -0.142, l_shoulder_pitch: 0.9073, l_shoulder_roll: 0.1091, l_elbow: 1.546, r_shoulder_pitch: 1.4989, r_shoulder_roll: 0.1574, r_elbow: 0.9932, l_hip_yaw: 0.2384, l_hip_roll: -0.0351,
    l_hip_pitch: 0.6248, l_knee: 0.6474, l_ankle_pitch: 0.0938, l_ankle_roll: 0.042, r_hip_yaw: 0.2446, r_hip_roll: 0.0516, r_hip_pitch: 0.2549, r_knee: 0.68, r_ankle_pitch: 0.4963, r_ankle_roll: -0.045}
- beat: 11.625
  pose: {head_pan: -0.0648, head_tilt: -0.1421, l_shoulder_pitch: 0.9251, l_shoulder_roll: 0.0929, l_elbow: 1.5037, r_shoulder_pitch: 1.5005, r_shoulder_roll: 0.143, r_elbow: 0.9751, l_hip_yaw: 0.2882,
    l_hip_roll: -0.0421, l_hip_pitch: 0.6194, l_knee: 0.6463, l_ankle_pitch: 0.1004, l_ankle_roll: 0.0447, r_hip_yaw: 0.2942, r_hip_roll: 0.0399, r_hip_pitch: 0.268, r_knee: 0.681, r_ankle_pitch: 0.4865,
    r_ankle_roll: -0.0375}
- beat: 11.75
  pose: {head_pan: -0.0654, head_tilt: -0.1437, l_shoulder_pitch: 0.9276, l_shoulder_roll: 0.0847, l_elbow: 1.4841, r_shoulder_pitch: 1.5015, r_shoulder_roll: 0.1364, r_elbow: 0.9661, l_hip_yaw: 0.3333,
    l_hip_roll: -0.0499, l_hip_pitch: 0.6155, l_knee: 0.644, l_ankle_pitch: 0.1054, l_ankle_roll: 0.0472, r_hip_yaw: 0.3392, r_hip_roll: 0.027, r_hip_pitch: 0.2816, r_knee: 0.6822, r_ankle_pitch: 0.4775,
    r_ankle_roll: -0.03}
- beat: 11.875
  pose: {head_pan: -0.0668, head_tilt: -0.1466, l_shoulder_pitch: 0.9207, l_shoulder_roll: 0.0865, l_elbow: 1.4821, r_shoulder_pitch: 1.4993, r_shoulder_roll: 0.1371, r_elbow: 0.9658, l_hip_yaw: 0.3729,
    l_hip_roll: -0.0575, l_hip_pitch: 0.6131, l_knee: 0.6412, l_ankle_pitch: 0.1091, l_ankle_roll: 0.0491, r_hip_yaw: 0.3787, r_hip_roll: 0.0144, r_hip_pitch: 0.2947, r_knee: 0.6833, r_ankle_pitch: 0.4694,
    r_ankle_roll: -0.023}
- beat: 12
  pose: {head_pan: -0.069, head_tilt: -0.1508, l_shoulder_pitch: 0.9078, l_shoulder_roll: 0.0972, l_elbow: 1.4903, r_shoulder_pitch: 1.4928, r_shoulder_roll: 0.1434, r_elbow: 0.9699, l_hip_yaw: 0.4054,
    l_hip_roll: -0.062, l_hip_pitch: 0.6123, l_knee: 0.64, l_ankle_pitch: 0.1124, l_ankle_roll: 0.0498, r_hip_yaw: 0.4111, r_hip_roll: 0.0054, r_hip_pitch: 0.3052, r_knee: 0.6827, r_ankle_pitch: 0.462,
    r_ankle_roll: -0.0178}
- beat: 12.125
  pose: {head_pan: -0.0721, head_tilt: -0.1546, l_shoulder_pitch: 0.893, l_shoulder_roll: 0.108, l_elbow: 1.4998, r_shoulder_pitch: 1.4863, r_shoulder_roll: 0.1495, r_elbow: 0.974, l_hip_yaw: 0.4302, l_hip_roll: -0.0628,
    l_hip_pitch: 0.613, l_knee: 0.6409, l_ankle_pitch: 0.1156, l_ankle_roll: 0.0492, r_hip_yaw: 0.4358, r_hip_roll: 0.0009, r_hip_pitch: 0.3124, r_knee: 0.6802, r_ankle_pitch: 0.4553, r_ankle_roll: -0.0148}
- beat: 12.25
  pose: {head_pan: -0.0753, head_tilt: -0.1561, l_shoulder_pitch: 0.8809, l_shoulder_roll: 0.1125, l_elbow: 1.5061, r_shoulder_pitch: 1.4849, r_shoulder_roll: 0.153, r_elbow: 0.9753, l_hip_yaw: 0.4464,
    l_hip_roll: -0.062, l_hip_pitch: 0.6141, l_knee: 0.6424, l_ankle_pitch: 0.1181, l_ankle_roll: 0.0483, r_hip_yaw: 0.4519, r_hip_roll: -0.0008, r_hip_pitch: 0.3166, r_knee: 0.6774, r_ankle_pitch: 0.4504,
    r_ankle_roll: -0.0131}
- beat: 12.375
  pose: {head_pan: -0.078, head_tilt: -0.155, l_shoulder_pitch: 0.8755, l_shoulder_roll: 0.1123, l_elbow: 1.5089, r_shoulder_pitch: 1.4883, r_shoulder_roll: 0.1545, r_elbow: 0.9753, l_hip_yaw: 0.454, l_hip_roll: -0.0616,
    l_hip_pitch: 0.6151, l_knee: 0.6431, l_ankle_pitch: 0.1191, l_ankle_roll: 0.048, r_hip_yaw: 0.4595, r_hip_roll: -0.0015, r_hip_pitch: 0.3189, r_knee: 0.6759, r_ankle_pitch: 0.4478, r_ankle_roll: -0.0123}
- beat: 12.5
  pose: {head_pan: -0.0798, head_tilt: -0.1531, l_shoulder_pitch: 0.8767, l_shoulder_roll: 0.1109, l_elbow: 1.5088, r_shoulder_pitch: 1.4914, r_shoulder_roll: 0.1539, r_elbow: 0.9766, l_hip_yaw: 0.4531,
    l_hip_roll: -0.0615, l_hip_pitch: 0.6159, l_knee: 0.6429, l_ankle_pitch: 0.1186, l_ankle_roll: 0.048, r_hip_yaw: 0.4586, r_hip_roll: -0.0013, r_hip_pitch: 0.3195, r_knee: 0.6757, r_ankle_pitch: 0.4476,
    r_ankle_roll: -0.0125}
- beat: 12.625
  pose: {head_pan: -0.0811, head_tilt: -0.1522, l_shoulder_pitch: 0.8799, l_shoulder_roll: 0.1107, l_elbow: 1.5066, r_shoulder_pitch: 1.4907, r_shoulder_roll: 0.1506, r_elbow: 0.9797, l_hip_yaw: 0.4446,
    l_hip_roll: -0.0603, l_hip_pitch: 0.6165, l_knee: 0.643, l_ankle_pitch: 0.1175, l_ankle_roll: 0.0479, r_hip_yaw: 0.4502, r_hip_roll: 0.0012, r_hip_pitch: 0.3174, r_knee: 0.6759, r_ankle_pitch: 0.4493,
    r_ankle_roll: -0.0139}
- beat: 12.75
  pose: {head_pan: -0.0825, head_tilt: -0.1522, l_shoulder_pitch: 0.8815, l_shoulder_roll: 0.1119, l_elbow: 1.5036, r_shoulder_pitch: 1.4874, r_shoulder_roll: 0.1455, r_elbow: 0.9831, l_hip_yaw: 0.4315,
    l_hip_roll: -0.0579, l_hip_pitch: 0.6169, l_knee: 0.6436, l_ankle_pitch: 0.1163, l_ankle_roll: 0.0474, r_hip_yaw: 0.4372, r_hip_roll: 0.0057, r_hip_pitch: 0.3132, r_knee: 0.676, r_ankle_pitch: 0.4522,
    r_ankle_roll: -0.0164}
- beat: 12.875
  pose: {head_pan: -0.0849, head_tilt: -0.1525, l_shoulder_pitch: 0.8821, l_shoulder_roll: 0.1118, l_elbow: 1.4994, r_shoulder_pitch: 1.4843, r_shoulder_roll: 0.1386, r_elbow: 0.985, l_hip_yaw: 0.415, l_hip_roll: -0.0546,
    l_hip_pitch: 0.6168, l_knee: 0.645, l_ankle_pitch: 0.1153, l_ankle_roll: 0.0468, r_hip_yaw: 0.4208, r_hip_roll: 0.0115, r_hip_pitch: 0.307, r_knee: 0.676, r_ankle_pitch: 0.4561, r_ankle_roll: -0.0195}
- beat: 13
  pose: {head_pan: -0.0882, head_tilt: -0.1527, l_shoulder_pitch: 0.8847, l_shoulder_roll: 0.1091, l_elbow: 1.4932, r_shoulder_pitch: 1.4835, r_shoulder_roll: 0.1295, r_elbow: 0.9853, l_hip_yaw: 0.3968,
    l_hip_roll: -0.0517, l_hip_pitch: 0.6158, l_knee: 0.6465, l_ankle_pitch: 0.1145, l_ankle_roll: 0.0465, r_hip_yaw: 0.4026, r_hip_roll: 0.017, r_hip_pitch: 0.2992, r_knee: 0.6765, r_ankle_pitch: 0.461,
    r_ankle_roll: -0.0225}
- beat: 13.125
  pose: {head_pan: -0.0912, head_tilt: -0.1513, l_shoulder_pitch: 0.8927, l_shoulder_roll: 0.1034, l_elbow: 1.4876, r_shoulder_pitch: 1.4903, r_shoulder_roll: 0.1196, r_elbow: 0.985, l_hip_yaw: 0.378, l_hip_roll: -0.0538,
    l_hip_pitch: 0.6136, l_knee: 0.6446, l_ankle_pitch: 0.112, l_ankle_roll: 0.0479, r_hip_yaw: 0.3838, r_hip_roll: 0.0176, r_hip_pitch: 0.2937, r_knee: 0.6803, r_ankle_pitch: 0.4674, r_ankle_roll: -0.0237}
- beat: 13.25
  pose: {head_pan: -0.0933, head_tilt: -0.1469, l_shoulder_pitch: 0.9055, l_shoulder_roll: 0.0951, l_elbow: 1.4854, r_shoulder_pitch: 1.5052, r_shoulder_roll: 0.1122, r_elbow: 0.9869, l_hip_yaw: 0.3598,
    l_hip_roll: -0.0647, l_hip_pitch: 0.6119, l_knee: 0.6355, l_ankle_pitch: 0.1048, l_ankle_roll: 0.0523, r_hip_yaw: 0.3658, r_hip_roll: 0.009, r_hip_pitch: 0.2954, r_knee: 0.6896, r_ankle_pitch: 0.4751,
    r_ankle_roll: -0.0217}
- beat: 13.375
  pose: {head_pan: -0.0934, head_tilt: -0.1414, l_shoulder_pitch: 0.9166, l_shoulder_roll: 0.0843, l_elbow: 1.4863, r_shoulder_pitch: 1.5199, r_shoulder_roll: 0.1079, r_elbow: 0.9935, l_hip_yaw: 0.3413,
    l_hip_roll: -0.0854, l_hip_pitch: 0.611, l_knee: 0.6184, l_ankle_pitch: 0.0922, l_ankle_roll: 0.06, r_hip_yaw: 0.3477, r_hip_roll: -0.0097, r_hip_pitch: 0.3057, r_knee: 0.7058, r_ankle_pitch: 0.4846,
    r_ankle_roll: -0.016}
- beat: 13.5
  pose: {head_pan: -0.0918, head_tilt: -0.138, l_shoulder_pitch: 0.9203, l_shoulder_roll: 0.0751, l_elbow: 1.4857, r_shoulder_pitch: 1.5254, r_shoulder_roll: 0.1028, r_elbow: 1.0024, l_hip_yaw: 0.3209,
    l_hip_roll: -0.1073, l_hip_pitch: 0.611, l_knee: 0.6002, l_ankle_pitch: 0.0785, l_ankle_roll: 0.0681, r_hip_yaw: 0.3279, r_hip_roll: -0.0295, r_hip_pitch: 0.3176, r_knee: 0.7239, r_ankle_pitch: 0.495,
    r_ankle_roll: -0.01}
- beat: 13.625
  pose: {head_pan: -0.0893, head_tilt: -0.1372, l_shoulder_pitch: 0.9174, l_shoulder_roll: 0.0717, l_elbow: 1.4798, r_shoulder_pitch: 1.5199, r_shoulder_roll: 0.0951, r_elbow: 1.0087, l_hip_yaw: 0.2972,
    l_hip_roll: -0.1207, l_hip_pitch: 0.6141, l_knee: 0.5868, l_ankle_pitch: 0.0663, l_ankle_roll: 0.0732, r_hip_yaw: 0.3047, r_hip_roll: -0.0406, r_hip_pitch: 0.3265, r_knee: 0.7372, r_ankle_pitch: 0.5035,
    r_ankle_roll: -0.0073}
- beat: 13.75
  pose: {head_pan: -0.0862, head_tilt: -0.1366, l_shoulder_pitch: 0.9141, l_shoulder_roll: 0.0715, l_elbow: 1.4699, r_shoulder_pitch: 1.5116, r_shoulder_roll: 0.0878, r_elbow: 1.0085, l_hip_yaw: 0.2714,
    l_hip_roll: -0.1233, l_hip_pitch: 0.6207, l_knee: 0.5796, l_ankle_pitch: 0.0563, l_ankle_roll: 0.0745, r_hip_yaw: 0.2795, r_hip_roll: -0.0405, r_hip_pitch: 0.331, r_knee: 0.7429, r_ankle_pitch: 0.5087,
    r_ankle_roll: -0.0086}
- beat: 13.875
  pose: {head_pan: -0.0823, head_tilt: -0.1354, l_shoulder_pitch: 0.9124, l_shoulder_roll: 0.0717, l_elbow: 1.4611, r_shoulder_pitch: 1.5056, r_shoulder_roll: 0.0845, r_elbow: 1.003, l_hip_yaw: 0.2459,
    l_hip_roll: -0.1145, l_hip_pitch: 0.6297, l_knee: 0.5793, l_ankle_pitch: 0.0499, l_ankle_roll: 0.0718, r_hip_yaw: 0.2545, r_hip_roll: -0.0291, r_hip_pitch: 0.3297, r_knee: 0.74, r_ankle_pitch: 0.5099,
    r_ankle_roll: -0.0141}
- beat: 14
  pose: {head_pan: -0.0785, head_tilt: -0.1345, l_shoulder_pitch: 0.9112, l_shoulder_roll: 0.0726, l_elbow: 1.4598, r_shoulder_pitch: 1.5028, r_shoulder_roll: 0.0871, r_elbow: 0.9989, l_hip_yaw: 0.2243,
    l_hip_roll: -0.0993, l_hip_pitch: 0.6396, l_knee: 0.5835, l_ankle_pitch: 0.0465, l_ankle_roll: 0.0665, r_hip_yaw: 0.2333, r_hip_roll: -0.0118, r_hip_pitch: 0.3253, r_knee: 0.7313, r_ankle_pitch: 0.5079,
    r_ankle_roll: -0.0215}
- beat: 14.125
  pose: {head_pan: -0.0765, head_tilt: -0.1352, l_shoulder_pitch: 0.911, l_shoulder_roll: 0.0769, l_elbow: 1.4664, r_shoulder_pitch: 1.5032, r_shoulder_roll: 0.0952, r_elbow: 0.9988, l_hip_yaw: 0.2104,
    l_hip_roll: -0.081, l_hip_pitch: 0.6496, l_knee: 0.5909, l_ankle_pitch: 0.0459, l_ankle_roll: 0.06, r_hip_yaw: 0.2197, r_hip_roll: 0.008, r_hip_pitch: 0.3201, r_knee: 0.7188, r_ankle_pitch: 0.5029,
    r_ankle_roll: -0.0295}
- beat: 14.25
  pose: {head_pan: -0.0766, head_tilt: -0.1378, l_shoulder_pitch: 0.9134, l_shoulder_roll: 0.0841, l_elbow: 1.4741, r_shoulder_pitch: 1.5047, r_shoulder_roll: 0.1045, r_elbow: 0.9999, l_hip_yaw: 0.2036,
    l_hip_roll: -0.0618, l_hip_pitch: 0.6589, l_knee: 0.6003, l_ankle_pitch: 0.0477, l_ankle_roll: 0.053, r_hip_yaw: 0.2132, r_hip_roll: 0.0279, r_hip_pitch: 0.3148, r_knee: 0.7047, r_ankle_pitch: 0.496,
    r_ankle_roll: -0.0371}
- beat: 14.375
  pose: {head_pan: -0.0783, head_tilt: -0.1414, l_shoulder_pitch: 0.9175, l_shoulder_roll: 0.0924, l_elbow: 1.4791, r_shoulder_pitch: 1.5045, r_shoulder_roll: 0.1113, r_elbow: 1.0014, l_hip_yaw: 0.2026,
    l_hip_roll: -0.0439, l_hip_pitch: 0.6664, l_knee: 0.6108, l_ankle_pitch: 0.0515, l_ankle_roll: 0.0465, r_hip_yaw: 0.2122, r_hip_roll: 0.0458, r_hip_pitch: 0.3092, r_knee: 0.6909, r_ankle_pitch: 0.4887,
    r_ankle_roll: -0.0437}
- beat: 14.5
  pose: {head_pan: -0.0806, head_tilt: -0.1436, l_shoulder_pitch: 0.9205, l_shoulder_roll: 0.1002, l_elbow: 1.4818, r_shoulder_pitch: 1.5027, r_shoulder_roll: 0.1145, r_elbow: 1.0035, l_hip_yaw: 0.205,
    l_hip_roll: -0.0299, l_hip_pitch: 0.671, l_knee: 0.6206, l_ankle_pitch: 0.0562, l_ankle_roll: 0.0414, r_hip_yaw: 0.2146, r_hip_roll: 0.0596, r_hip_pitch: 0.3037, r_knee: 0.6798, r_ankle_pitch: 0.4828,
    r_ankle_roll: -0.0486}
- beat: 14.625
  pose: {head_pan: -0.0821, head_tilt: -0.1434, l_shoulder_pitch: 0.9221, l_shoulder_roll: 0.1064, l_elbow: 1.482, r_shoulder_pitch: 1.5007, r_shoulder_roll: 0.1158, r_elbow: 1.0046, l_hip_yaw: 0.2089,
    l_hip_roll: -0.0219, l_hip_pitch: 0.6718, l_knee: 0.6277, l_ankle_pitch: 0.0608, l_ankle_roll: 0.0385, r_hip_yaw: 0.2184, r_hip_roll: 0.0673, r_hip_pitch: 0.2987, r_knee: 0.6732, r_ankle_pitch: 0.4796,
    r_ankle_roll: -0.0512}
- beat: 14.75
  pose: {head_pan: -0.0825, head_tilt: -0.1423, l_shoulder_pitch: 0.9236, l_shoulder_roll: 0.1109, l_elbow: 1.4802, r_shoulder_pitch: 1.4981, r_shoulder_roll: 0.1171, r_elbow: 1.0036, l_hip_yaw: 0.2143,
    l_hip_roll: -0.0204, l_hip_pitch: 0.6685, l_knee: 0.6316, l_ankle_pitch: 0.0651, l_ankle_roll: 0.0378, r_hip_yaw: 0.2233, r_hip_roll: 0.0684, r_hip_pitch: 0.2943, r_knee: 0.6714, r_ankle_pitch: 0.4793,
    r_ankle_roll: -0.0514}
- beat: 14.875
  pose: {head_pan: -0.0822, head_tilt: -0.1421, l_shoulder_pitch: 0.9248, l_shoulder_roll: 0.1138, l_elbow: 1.4796, r_shoulder_pitch: 1.495, r_shoulder_roll: 0.1185, r_elbow: 1.0035, l_hip_yaw: 0.2218,
    l_hip_roll: -0.0244, l_hip_pitch: 0.6618, l_knee: 0.6327, l_ankle_pitch: 0.069, l_ankle_roll: 0.0392, r_hip_yaw: 0.2305, r_hip_roll: 0.0638, r_hip_pitch: 0.2908, r_knee: 0.6735, r_ankle_pitch: 0.481,
    r_ankle_roll: -0.0495}
- beat: 15
  pose: {head_pan: -0.0819, head_tilt: -0.1423, l_shoulder_pitch: 0.9253, l_shoulder_roll: 0.1136, l_elbow: 1.4822, r_shoulder_pitch: 1.4941, r_shoulder_roll: 0.1175, r_elbow: 1.0069, l_hip_yaw: 0.2321,
    l_hip_roll: -0.0337, l_hip_pitch: 0.6531, l_knee: 0.6306, l_ankle_pitch: 0.0721, l_ankle_roll: 0.0424, r_hip_yaw: 0.2404, r_hip_roll: 0.0538, r_hip_pitch: 0.2897, r_knee: 0.6791, r_ankle_pitch: 0.484,
    r_ankle_roll: -0.0454}
- beat: 15.125
  pose: {head_pan: -0.082, head_tilt: -0.1417, l_shoulder_pitch: 0.9272, l_shoulder_roll: 0.1106, l_elbow: 1.4851, r_shoulder_pitch: 1.4962, r_shoulder_roll: 0.1137, r_elbow: 1.0116, l_hip_yaw: 0.2435,
    l_hip_roll: -0.0452, l_hip_pitch: 0.6449, l_knee: 0.6262, l_ankle_pitch: 0.0736, l_ankle_roll: 0.0465, r_hip_yaw: 0.2515, r_hip_roll: 0.0413, r_hip_pitch: 0.2916, r_knee: 0.6863, r_ankle_pitch: 0.4869,
    r_ankle_roll: -0.0403}
- beat: 15.25
  pose: {head_pan: -0.082, head_tilt: -0.1403, l_shoulder_pitch: 0.9303, l_shoulder_roll: 0.1077, l_elbow: 1.4864, r_shoulder_pitch: 1.4982, r_shoulder_roll: 0.1107, r_elbow: 1.0139, l_hip_yaw: 0.2542,
    l_hip_roll: -0.0553, l_hip_pitch: 0.6399, l_knee: 0.6212, l_ankle_pitch: 0.0735, l_ankle_roll: 0.0501, r_hip_yaw: 0.2621, r_hip_roll: 0.0302, r_hip_pitch: 0.2962, r_knee: 0.6925, r_ankle_pitch: 0.4884,
    r_ankle_roll: -0.0357}
- beat: 15.375
  pose: {head_pan: -0.082, head_tilt: -0.1391, l_shoulder_pitch: 0.9295, l_shoulder_roll: 0.1083, l_elbow: 1.4881, r_shoulder_pitch: 1.4965, r_shoulder_roll: 0.1117, r_elbow: 1.0136, l_hip_yaw: 0.264, l_hip_roll: -0.0613,
    l_hip_pitch: 0.638, l_knee: 0.6178, l_ankle_pitch: 0.0731, l_ankle_roll: 0.0521, r_hip_yaw: 0.2719, r_hip_roll: 0.0232, r_hip_pitch: 0.3013, r_knee: 0.6958, r_ankle_pitch: 0.4877, r_ankle_roll: -0.0328}
- beat: 15.5
  pose: {head_pan: -0.0826, head_tilt: -0.1398, l_shoulder_pitch: 0.9213, l_shoulder_roll: 0.11, l_elbow: 1.4899, r_shoulder_pitch: 1.49, r_shoulder_roll: 0.1146, r_elbow: 1.0118, l_hip_yaw: 0.2714, l_hip_roll: -0.0603,
    l_hip_pitch: 0.6395, l_knee: 0.6184, l_ankle_pitch: 0.0739, l_ankle_roll: 0.0516, r_hip_yaw: 0.2794, r_hip_roll: 0.0235, r_hip_pitch: 0.3042, r_knee: 0.6942, r_ankle_pitch: 0.4847, r_ankle_roll: -0.0325}
- beat: 15.625
  pose: {head_pan: -0.0833, head_tilt: -0.1423, l_shoulder_pitch: 0.9098, l_shoulder_roll: 0.109, l_elbow: 1.4899, r_shoulder_pitch: 1.4834, r_shoulder_roll: 0.1157, r_elbow: 1.0091, l_hip_yaw: 0.2756,
    l_hip_roll: -0.0548, l_hip_pitch: 0.6423, l_knee: 0.622, l_ankle_pitch: 0.0757, l_ankle_roll: 0.0497, r_hip_yaw: 0.2836, r_hip_roll: 0.0285, r_hip_pitch: 0.3041, r_knee: 0.6894, r_ankle_pitch: 0.4811,
    r_ankle_roll: -0.0341}
- beat: 15.75
  pose: {head_pan: -0.0838, head_tilt: -0.1453, l_shoulder_pitch: 0.901, l_shoulder_roll: 0.107, l_elbow: 1.4895, r_shoulder_pitch: 1.4815, r_shoulder_roll: 0.1153, r_elbow: 1.0068, l_hip_yaw: 0.2763, l_hip_roll: -0.0471,
    l_hip_pitch: 0.6449, l_knee: 0.6275, l_ankle_pitch: 0.0783, l_ankle_roll: 0.047, r_hip_yaw: 0.2843, r_hip_roll: 0.0362, r_hip_pitch: 0.3011, r_knee: 0.6835, r_ankle_pitch: 0.4782, r_ankle_roll: -0.0367}
- beat: 15.875
  pose: {head_pan: -0.0844, head_tilt: -0.1474, l_shoulder_pitch: 0.8983, l_shoulder_roll: 0.1062, l_elbow: 1.4902, r_shoulder_pitch: 1.4839, r_shoulder_roll: 0.1148, r_elbow: 1.0065, l_hip_yaw: 0.2751,
    l_hip_roll: -0.0393, l_hip_pitch: 0.6475, l_knee: 0.6329, l_ankle_pitch: 0.0807, l_ankle_roll: 0.0443, r_hip_yaw: 0.2831, r_hip_roll: 0.0442, r_hip_pitch: 0.2974, r_knee: 0.6779, r_ankle_pitch: 0.4758,
    r_ankle_roll: -0.0395}
- beat: 16
  pose: {head_pan: -0.0852, head_tilt: -0.1485, l_shoulder_pitch: 0.9017, l_shoulder_roll: 0.1065, l_elbow: 1.4916, r_shoulder_pitch: 1.4883, r_shoulder_roll: 0.1146, r_elbow: 1.0079, l_hip_yaw: 0.2725,
    l_hip_roll: -0.0328, l_hip_pitch: 0.65, l_knee: 0.6371, l_ankle_pitch: 0.0822, l_ankle_roll: 0.042, r_hip_yaw: 0.2805, r_hip_roll: 0.0509, r_hip_pitch: 0.2945, r_knee: 0.6734, r_ankle_pitch: 0.4741,
    r_ankle_roll: -0.042}
