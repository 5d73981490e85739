# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_109_112
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 109-112, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0614, head_tilt: -0.1546, l_shoulder_pitch: 0.616, l_shoulder_roll: 0.1048, l_elbow: 1.7986, r_shoulder_pitch: 1.4273, r_shoulder_roll: 0.2, r_elbow: 1.0205, l_hip_yaw: 0.0772, l_hip_roll: 0.2616,
    l_hip_pitch: 0.5797, l_knee: 0.6462, l_ankle_pitch: 0.1462, l_ankle_roll: -0.2185, r_hip_yaw: 0.0477, r_hip_roll: -0.1149, r_hip_pitch: 0.3039, r_knee: 0.6678, r_ankle_pitch: 0.4414, r_ankle_roll: 0.1591}
- beat: 0.125
  pose: {head_pan: -0.063, head_tilt: -0.157, l_shoulder_pitch: 0.6194, l_shoulder_roll: 0.1079, l_elbow: 1.8, r_shoulder_pitch: 1.4292, r_shoulder_roll: 0.2, r_elbow: 1.0188, l_hip_yaw: 0.0817, l_hip_roll: 0.2603,
    l_hip_pitch: 0.5799, l_knee: 0.6459, l_ankle_pitch: 0.1464, l_ankle_roll: -0.218, r_hip_yaw: 0.0519, r_hip_roll: -0.1162, r_hip_pitch: 0.3058, r_knee: 0.6677, r_ankle_pitch: 0.4401, r_ankle_roll: 0.1596}
- beat: 0.25
  pose: {head_pan: -0.0662, head_tilt: -0.1617, l_shoulder_pitch: 0.6253, l_shoulder_roll: 0.1137, l_elbow: 1.8028, r_shoulder_pitch: 1.433, r_shoulder_roll: 0.2, r_elbow: 1.0161, l_hip_yaw: 0.0927, l_hip_roll: 0.2574,
    l_hip_pitch: 0.5795, l_knee: 0.6459, l_ankle_pitch: 0.1477, l_ankle_roll: -0.2169, r_hip_yaw: 0.0625, r_hip_roll: -0.1192, r_hip_pitch: 0.3091, r_knee: 0.6672, r_ankle_pitch: 0.4373, r_ankle_roll: 0.1609}
- beat: 0.375
  pose: {head_pan: -0.0728, head_tilt: -0.1694, l_shoulder_pitch: 0.6324, l_shoulder_roll: 0.1248, l_elbow: 1.8105, r_shoulder_pitch: 1.4391, r_shoulder_roll: 0.2, r_elbow: 1.0135, l_hip_yaw: 0.1203, l_hip_roll: 0.2508,
    l_hip_pitch: 0.5776, l_knee: 0.6471, l_ankle_pitch: 0.1522, l_ankle_roll: -0.2144, r_hip_yaw: 0.0895, r_hip_roll: -0.1264, r_hip_pitch: 0.3159, r_knee: 0.6655, r_ankle_pitch: 0.4304, r_ankle_roll: 0.164}
- beat: 0.5
  pose: {head_pan: -0.083, head_tilt: -0.178, l_shoulder_pitch: 0.6345, l_shoulder_roll: 0.1406, l_elbow: 1.8288, r_shoulder_pitch: 1.4489, r_shoulder_roll: 0.2, r_elbow: 1.0134, l_hip_yaw: 0.1678, l_hip_roll: 0.24,
    l_hip_pitch: 0.5775, l_knee: 0.6484, l_ankle_pitch: 0.1584, l_ankle_roll: -0.2104, r_hip_yaw: 0.135, r_hip_roll: -0.1386, r_hip_pitch: 0.3301, r_knee: 0.6615, r_ankle_pitch: 0.4173, r_ankle_roll: 0.1696}
- beat: 0.625
  pose: {head_pan: -0.092, head_tilt: -0.1831, l_shoulder_pitch: 0.6324, l_shoulder_roll: 0.1504, l_elbow: 1.8533, r_shoulder_pitch: 1.4674, r_shoulder_roll: 0.2, r_elbow: 1.0178, l_hip_yaw: 0.2135, l_hip_roll: 0.2271,
    l_hip_pitch: 0.583, l_knee: 0.6469, l_ankle_pitch: 0.1608, l_ankle_roll: -0.2058, r_hip_yaw: 0.1769, r_hip_roll: -0.1532, r_hip_pitch: 0.3498, r_knee: 0.6565, r_ankle_pitch: 0.4022, r_ankle_roll: 0.1762}
- beat: 0.75
  pose: {head_pan: -0.096, head_tilt: -0.1853, l_shoulder_pitch: 0.6219, l_shoulder_roll: 0.1485, l_elbow: 1.8732, r_shoulder_pitch: 1.4771, r_shoulder_roll: 0.2, r_elbow: 1.0236, l_hip_yaw: 0.24, l_hip_roll: 0.2173,
    l_hip_pitch: 0.5848, l_knee: 0.6468, l_ankle_pitch: 0.1633, l_ankle_roll: -0.2023, r_hip_yaw: 0.2016, r_hip_roll: -0.1643, r_hip_pitch: 0.3598, r_knee: 0.6537, r_ankle_pitch: 0.3942, r_ankle_roll: 0.1812}
- beat: 0.875
  pose: {head_pan: -0.0974, head_tilt: -0.1867, l_shoulder_pitch: 0.6095, l_shoulder_roll: 0.1424, l_elbow: 1.8861, r_shoulder_pitch: 1.4781, r_shoulder_roll: 0.2, r_elbow: 1.0287, l_hip_yaw: 0.2515, l_hip_roll: 0.2125,
    l_hip_pitch: 0.5825, l_knee: 0.6481, l_ankle_pitch: 0.1665, l_ankle_roll: -0.2006, r_hip_yaw: 0.2132, r_hip_roll: -0.1699, r_hip_pitch: 0.3608, r_knee: 0.6529, r_ankle_pitch: 0.3921, r_ankle_roll: 0.1837}
- beat: 1
  pose: {head_pan: -0.098, head_tilt: -0.1875, l_shoulder_pitch: 0.6006, l_shoulder_roll: 0.1373, l_elbow: 1.894, r_shoulder_pitch: 1.4767, r_shoulder_roll: 0.2, r_elbow: 1.0323, l_hip_yaw: 0.2557, l_hip_roll: 0.2105,
    l_hip_pitch: 0.5797, l_knee: 0.6495, l_ankle_pitch: 0.169, l_ankle_roll: -0.1998, r_hip_yaw: 0.218, r_hip_roll: -0.1723, r_hip_pitch: 0.3591, r_knee: 0.6529, r_ankle_pitch: 0.3923, r_ankle_roll: 0.1849}
- beat: 1.125
  pose: {head_pan: -0.0986, head_tilt: -0.1884, l_shoulder_pitch: 0.5916, l_shoulder_roll: 0.1319, l_elbow: 1.9017, r_shoulder_pitch: 1.4746, r_shoulder_roll: 0.2, r_elbow: 1.036, l_hip_yaw: 0.2587, l_hip_roll: 0.2089,
    l_hip_pitch: 0.5765, l_knee: 0.6509, l_ankle_pitch: 0.1716, l_ankle_roll: -0.1992, r_hip_yaw: 0.2218, r_hip_roll: -0.1743, r_hip_pitch: 0.3566, r_knee: 0.6531, r_ankle_pitch: 0.393, r_ankle_roll: 0.1858}
- beat: 1.25
  pose: {head_pan: -0.0997, head_tilt: -0.1901, l_shoulder_pitch: 0.5768, l_shoulder_roll: 0.1228, l_elbow: 1.9145, r_shoulder_pitch: 1.4696, r_shoulder_roll: 0.2, r_elbow: 1.0421, l_hip_yaw: 0.2602, l_hip_roll: 0.2077,
    l_hip_pitch: 0.57, l_knee: 0.6537, l_ankle_pitch: 0.1761, l_ankle_roll: -0.1986, r_hip_yaw: 0.225, r_hip_roll: -0.176, r_hip_pitch: 0.3502, r_knee: 0.6541, r_ankle_pitch: 0.3957, r_ankle_roll: 0.1866}
- beat: 1.375
  pose: {head_pan: -0.1017, head_tilt: -0.1939, l_shoulder_pitch: 0.5574, l_shoulder_roll: 0.1114, l_elbow: 1.9345, r_shoulder_pitch: 1.4617, r_shoulder_roll: 0.2, r_elbow: 1.0504, l_hip_yaw: 0.2559, l_hip_roll: 0.2085,
    l_hip_pitch: 0.5607, l_knee: 0.6576, l_ankle_pitch: 0.1817, l_ankle_roll: -0.1988, r_hip_yaw: 0.2236, r_hip_roll: -0.1753, r_hip_pitch: 0.3389, r_knee: 0.656, r_ankle_pitch: 0.4014, r_ankle_roll: 0.1864}
- beat: 1.5
  pose: {head_pan: -0.1046, head_tilt: -0.1991, l_shoulder_pitch: 0.5439, l_shoulder_roll: 0.1097, l_elbow: 1.9632, r_shoulder_pitch: 1.4618, r_shoulder_roll: 0.2, r_elbow: 1.0602, l_hip_yaw: 0.2428, l_hip_roll: 0.212,
    l_hip_pitch: 0.5573, l_knee: 0.6587, l_ankle_pitch: 0.1825, l_ankle_roll: -0.1999, r_hip_yaw: 0.212, r_hip_roll: -0.171, r_hip_pitch: 0.3313, r_knee: 0.6577, r_ankle_pitch: 0.4068, r_ankle_roll: 0.1843}
- beat: 1.625
  pose: {head_pan: -0.1076, head_tilt: -0.2032, l_shoulder_pitch: 0.5438, l_shoulder_roll: 0.1203, l_elbow: 1.9907, r_shoulder_pitch: 1.4743, r_shoulder_roll: 0.2, r_elbow: 1.0675, l_hip_yaw: 0.2236, l_hip_roll: 0.2153,
    l_hip_pitch: 0.5627, l_knee: 0.6551, l_ankle_pitch: 0.1763, l_ankle_roll: -0.2012, r_hip_yaw: 0.1919, r_hip_roll: -0.1662, r_hip_pitch: 0.332, r_knee: 0.6589, r_ankle_pitch: 0.4099, r_ankle_roll: 0.1817}
- beat: 1.75
  pose: {head_pan: -0.1098, head_tilt: -0.2056, l_shoulder_pitch: 0.5482, l_shoulder_roll: 0.1308, l_elbow: 2.0051, r_shoulder_pitch: 1.4847, r_shoulder_roll: 0.2, r_elbow: 1.068, l_hip_yaw: 0.2046, l_hip_roll: 0.2184,
    l_hip_pitch: 0.5673, l_knee: 0.6517, l_ankle_pitch: 0.1703, l_ankle_roll: -0.2023, r_hip_yaw: 0.1722, r_hip_roll: -0.1618, r_hip_pitch: 0.3321, r_knee: 0.6605, r_ankle_pitch: 0.4133, r_ankle_roll: 0.1793}
- beat: 1.875
  pose: {head_pan: -0.1111, head_tilt: -0.2068, l_shoulder_pitch: 0.5507, l_shoulder_roll: 0.1364, l_elbow: 2.0105, r_shoulder_pitch: 1.4894, r_shoulder_roll: 0.2, r_elbow: 1.0671, l_hip_yaw: 0.1916, l_hip_roll: 0.2211,
    l_hip_pitch: 0.5687, l_knee: 0.6504, l_ankle_pitch: 0.1675, l_ankle_roll: -0.2034, r_hip_yaw: 0.1593, r_hip_roll: -0.1584, r_hip_pitch: 0.3301, r_knee: 0.6617, r_ankle_pitch: 0.4163, r_ankle_roll: 0.1775}
- beat: 2
  pose: {head_pan: -0.1119, head_tilt: -0.2073, l_shoulder_pitch: 0.552, l_shoulder_roll: 0.1389, l_elbow: 2.0126, r_shoulder_pitch: 1.4915, r_shoulder_roll: 0.2, r_elbow: 1.0666, l_hip_yaw: 0.1839, l_hip_roll: 0.223,
    l_hip_pitch: 0.569, l_knee: 0.6501, l_ankle_pitch: 0.1663, l_ankle_roll: -0.2041, r_hip_yaw: 0.1519, r_hip_roll: -0.1562, r_hip_pitch: 0.3281, r_knee: 0.6624, r_ankle_pitch: 0.4184, r_ankle_roll: 0.1764}
- beat: 2.125
  pose: {head_pan: -0.1126, head_tilt: -0.2075, l_shoulder_pitch: 0.553, l_shoulder_roll: 0.141, l_elbow: 2.0141, r_shoulder_pitch: 1.4932, r_shoulder_roll: 0.2, r_elbow: 1.0662, l_hip_yaw: 0.1762, l_hip_roll: 0.225,
    l_hip_pitch: 0.5689, l_knee: 0.6499, l_ankle_pitch: 0.1653, l_ankle_roll: -0.2048, r_hip_yaw: 0.1445, r_hip_roll: -0.1538, r_hip_pitch: 0.3257, r_knee: 0.663, r_ankle_pitch: 0.4205, r_ankle_roll: 0.1753}
- beat: 2.25
  pose: {head_pan: -0.1136, head_tilt: -0.2074, l_shoulder_pitch: 0.5546, l_shoulder_roll: 0.1428, l_elbow: 2.0153, r_shoulder_pitch: 1.4959, r_shoulder_roll: 0.2, r_elbow: 1.066, l_hip_yaw: 0.1637, l_hip_roll: 0.2289,
    l_hip_pitch: 0.5684, l_knee: 0.6502, l_ankle_pitch: 0.1643, l_ankle_roll: -0.2062, r_hip_yaw: 0.1328, r_hip_roll: -0.1495, r_hip_pitch: 0.321, r_knee: 0.664, r_ankle_pitch: 0.4242, r_ankle_roll: 0.1734}
- beat: 2.375
  pose: {head_pan: -0.1143, head_tilt: -0.2065, l_shoulder_pitch: 0.5576, l_shoulder_roll: 0.143, l_elbow: 2.0154, r_shoulder_pitch: 1.5, r_shoulder_roll: 0.2, r_elbow: 1.066, l_hip_yaw: 0.1453, l_hip_roll: 0.2352,
    l_hip_pitch: 0.5672, l_knee: 0.6511, l_ankle_pitch: 0.1633, l_ankle_roll: -0.2086, r_hip_yaw: 0.1157, r_hip_roll: -0.1427, r_hip_pitch: 0.3133, r_knee: 0.665, r_ankle_pitch: 0.4297, r_ankle_roll: 0.1704}
- beat: 2.5
  pose: {head_pan: -0.114, head_tilt: -0.206, l_shoulder_pitch: 0.5645, l_shoulder_roll: 0.1428, l_elbow: 2.0117, r_shoulder_pitch: 1.5042, r_shoulder_roll: 0.2, r_elbow: 1.0628, l_hip_yaw: 0.1235, l_hip_roll: 0.2431,
    l_hip_pitch: 0.5657, l_knee: 0.6528, l_ankle_pitch: 0.1624, l_ankle_roll: -0.2116, r_hip_yaw: 0.0955, r_hip_roll: -0.1343, r_hip_pitch: 0.3036, r_knee: 0.666, r_ankle_pitch: 0.4361, r_ankle_roll: 0.1668}
- beat: 2.625
  pose: {head_pan: -0.1137, head_tilt: -0.2064, l_shoulder_pitch: 0.5713, l_shoulder_roll: 0.1475, l_elbow: 2.0065, r_shoulder_pitch: 1.5063, r_shoulder_roll: 0.2, r_elbow: 1.0575, l_hip_yaw: 0.1025, l_hip_roll: 0.2517,
    l_hip_pitch: 0.5652, l_knee: 0.6542, l_ankle_pitch: 0.161, l_ankle_roll: -0.215, r_hip_yaw: 0.0757, r_hip_roll: -0.1254, r_hip_pitch: 0.2952, r_knee: 0.6666, r_ankle_pitch: 0.4417, r_ankle_roll: 0.1631}
- beat: 2.75
  pose: {head_pan: -0.1142, head_tilt: -0.2065, l_shoulder_pitch: 0.5716, l_shoulder_roll: 0.1518, l_elbow: 2.0048, r_shoulder_pitch: 1.5047, r_shoulder_roll: 0.2, r_elbow: 1.0555, l_hip_yaw: 0.0882, l_hip_roll: 0.2595,
    l_hip_pitch: 0.567, l_knee: 0.6546, l_ankle_pitch: 0.159, l_ankle_roll: -0.218, r_hip_yaw: 0.0617, r_hip_roll: -0.1174, r_hip_pitch: 0.2911, r_knee: 0.6663, r_ankle_pitch: 0.4446, r_ankle_roll: 0.1598}
- beat: 2.875
  pose: {head_pan: -0.115, head_tilt: -0.2067, l_shoulder_pitch: 0.5691, l_shoulder_roll: 0.1514, l_elbow: 2.0043, r_shoulder_pitch: 1.5017, r_shoulder_roll: 0.2, r_elbow: 1.0557, l_hip_yaw: 0.0805, l_hip_roll: 0.2648,
    l_hip_pitch: 0.5697, l_knee: 0.6542, l_ankle_pitch: 0.1569, l_ankle_roll: -0.2201, r_hip_yaw: 0.0537, r_hip_roll: -0.1121, r_hip_pitch: 0.2905, r_knee: 0.6657, r_ankle_pitch: 0.4454, r_ankle_roll: 0.1578}
- beat: 3
  pose: {head_pan: -0.1156, head_tilt: -0.2068, l_shoulder_pitch: 0.5667, l_shoulder_roll: 0.1498, l_elbow: 2.0038, r_shoulder_pitch: 1.4997, r_shoulder_roll: 0.2, r_elbow: 1.056, l_hip_yaw: 0.0764, l_hip_roll: 0.2679,
    l_hip_pitch: 0.5716, l_knee: 0.6538, l_ankle_pitch: 0.1555, l_ankle_roll: -0.2212, r_hip_yaw: 0.0492, r_hip_roll: -0.1089, r_hip_pitch: 0.2908, r_knee: 0.6653, r_ankle_pitch: 0.4456, r_ankle_roll: 0.1566}
- beat: 3.125
  pose: {head_pan: -0.1161, head_tilt: -0.2072, l_shoulder_pitch: 0.5636, l_shoulder_roll: 0.147, l_elbow: 2.0028, r_shoulder_pitch: 1.4977, r_shoulder_roll: 0.2, r_elbow: 1.0561, l_hip_yaw: 0.0727, l_hip_roll: 0.2707,
    l_hip_pitch: 0.5738, l_knee: 0.6532, l_ankle_pitch: 0.1539, l_ankle_roll: -0.2222, r_hip_yaw: 0.045, r_hip_roll: -0.1061, r_hip_pitch: 0.2914, r_knee: 0.6648, r_ankle_pitch: 0.4456, r_ankle_roll: 0.1555}
- beat: 3.25
  pose: {head_pan: -0.1169, head_tilt: -0.2081, l_shoulder_pitch: 0.5579, l_shoulder_roll: 0.141, l_elbow: 1.9996, r_shoulder_pitch: 1.4948, r_shoulder_roll: 0.2, r_elbow: 1.0549, l_hip_yaw: 0.0667, l_hip_roll: 0.2747,
    l_hip_pitch: 0.5774, l_knee: 0.6521, l_ankle_pitch: 0.1513, l_ankle_roll: -0.2237, r_hip_yaw: 0.0383, r_hip_roll: -0.102, r_hip_pitch: 0.2927, r_knee: 0.6643, r_ankle_pitch: 0.4457, r_ankle_roll: 0.154}
- beat: 3.375
  pose: {head_pan: -0.117, head_tilt: -0.21, l_shoulder_pitch: 0.5517, l_shoulder_roll: 0.1323, l_elbow: 1.99, r_shoulder_pitch: 1.4909, r_shoulder_roll: 0.2, r_elbow: 1.0504, l_hip_yaw: 0.0574, l_hip_roll: 0.2784,
    l_hip_pitch: 0.58, l_knee: 0.6511, l_ankle_pitch: 0.1486, l_ankle_roll: -0.2251, r_hip_yaw: 0.0287, r_hip_roll: -0.0983, r_hip_pitch: 0.2921, r_knee: 0.6642, r_ankle_pitch: 0.447, r_ankle_roll: 0.1526}
- beat: 3.5
  pose: {head_pan: -0.1147, head_tilt: -0.2114, l_shoulder_pitch: 0.5515, l_shoulder_roll: 0.1255, l_elbow: 1.9766, r_shoulder_pitch: 1.4896, r_shoulder_roll: 0.2, r_elbow: 1.0445, l_hip_yaw: 0.046, l_hip_roll: 0.2759,
    l_hip_pitch: 0.5736, l_knee: 0.6539, l_ankle_pitch: 0.1514, l_ankle_roll: -0.2243, r_hip_yaw: 0.0197, r_hip_roll: -0.101, r_hip_pitch: 0.282, r_knee: 0.666, r_ankle_pitch: 0.4527, r_ankle_roll: 0.1535}
- beat: 3.625
  pose: {head_pan: -0.1115, head_tilt: -0.2106, l_shoulder_pitch: 0.5552, l_shoulder_roll: 0.1201, l_elbow: 1.9684, r_shoulder_pitch: 1.4931, r_shoulder_roll: 0.2, r_elbow: 1.0424, l_hip_yaw: 0.0372, l_hip_roll: 0.2629,
    l_hip_pitch: 0.5551, l_knee: 0.6617, l_ankle_pitch: 0.1621, l_ankle_roll: -0.2196, r_hip_yaw: 0.0167, r_hip_roll: -0.1143, r_hip_pitch: 0.2605, r_knee: 0.6698, r_ankle_pitch: 0.463, r_ankle_roll: 0.1581}
- beat: 3.75
  pose: {head_pan: -0.1101, head_tilt: -0.2101, l_shoulder_pitch: 0.5543, l_shoulder_roll: 0.1188, l_elbow: 1.9669, r_shoulder_pitch: 1.4941, r_shoulder_roll: 0.2, r_elbow: 1.0437, l_hip_yaw: 0.0347, l_hip_roll: 0.2497,
    l_hip_pitch: 0.5372, l_knee: 0.6691, l_ankle_pitch: 0.173, l_ankle_roll: -0.2148, r_hip_yaw: 0.0194, r_hip_roll: -0.1279, r_hip_pitch: 0.2416, r_knee: 0.673, r_ankle_pitch: 0.4716, r_ankle_roll: 0.163}
- beat: 3.875
  pose: {head_pan: -0.1096, head_tilt: -0.2104, l_shoulder_pitch: 0.5509, l_shoulder_roll: 0.1197, l_elbow: 1.9673, r_shoulder_pitch: 1.4934, r_shoulder_roll: 0.2, r_elbow: 1.0441, l_hip_yaw: 0.0357, l_hip_roll: 0.2417,
    l_hip_pitch: 0.5263, l_knee: 0.6737, l_ankle_pitch: 0.1801, l_ankle_roll: -0.2119, r_hip_yaw: 0.0236, r_hip_roll: -0.136, r_hip_pitch: 0.2306, r_knee: 0.6749, r_ankle_pitch: 0.4762, r_ankle_roll: 0.166}
- beat: 4
  pose: {head_pan: -0.1092, head_tilt: -0.2107, l_shoulder_pitch: 0.5486, l_shoulder_roll: 0.12, l_elbow: 1.9675, r_shoulder_pitch: 1.493, r_shoulder_roll: 0.2, r_elbow: 1.0439, l_hip_yaw: 0.0369, l_hip_roll: 0.2374,
    l_hip_pitch: 0.52, l_knee: 0.6763, l_ankle_pitch: 0.1842, l_ankle_roll: -0.2103, r_hip_yaw: 0.0265, r_hip_roll: -0.1405, r_hip_pitch: 0.2245, r_knee: 0.6758, r_ankle_pitch: 0.4787, r_ankle_roll: 0.1677}
- beat: 4.125
  pose: {head_pan: -0.1089, head_tilt: -0.211, l_shoulder_pitch: 0.5465, l_shoulder_roll: 0.1193, l_elbow: 1.9673, r_shoulder_pitch: 1.4927, r_shoulder_roll: 0.2, r_elbow: 1.0435, l_hip_yaw: 0.0383, l_hip_roll: 0.2335,
    l_hip_pitch: 0.5141, l_knee: 0.6789, l_ankle_pitch: 0.1882, l_ankle_roll: -0.2089, r_hip_yaw: 0.0296, r_hip_roll: -0.1444, r_hip_pitch: 0.2187, r_knee: 0.6767, r_ankle_pitch: 0.481, r_ankle_roll: 0.1691}
- beat: 4.25
  pose: {head_pan: -0.1085, head_tilt: -0.2115, l_shoulder_pitch: 0.5437, l_shoulder_roll: 0.1161, l_elbow: 1.9664, r_shoulder_pitch: 1.4921, r_shoulder_roll: 0.2, r_elbow: 1.0431, l_hip_yaw: 0.0405, l_hip_roll: 0.228,
    l_hip_pitch: 0.5047, l_knee: 0.6832, l_ankle_pitch: 0.1946, l_ankle_roll: -0.2068, r_hip_yaw: 0.0344, r_hip_roll: -0.1501, r_hip_pitch: 0.2092, r_knee: 0.6779, r_ankle_pitch: 0.4845, r_ankle_roll: 0.1713}
- beat: 4.375
  pose: {head_pan: -0.1082, head_tilt: -0.2119, l_shoulder_pitch: 0.5406, l_shoulder_roll: 0.1076, l_elbow: 1.9628, r_shoulder_pitch: 1.49, r_shoulder_roll: 0.2, r_elbow: 1.0439, l_hip_yaw: 0.0429, l_hip_roll: 0.223,
    l_hip_pitch: 0.4928, l_knee: 0.6893, l_ankle_pitch: 0.2031, l_ankle_roll: -0.2049, r_hip_yaw: 0.0404, r_hip_roll: -0.1554, r_hip_pitch: 0.1964, r_knee: 0.6789, r_ankle_pitch: 0.489, r_ankle_roll: 0.1735}
- beat: 4.5
  pose: {head_pan: -0.1083, head_tilt: -0.212, l_shoulder_pitch: 0.5431, l_shoulder_roll: 0.1051, l_elbow: 1.953, r_shoulder_pitch: 1.4866, r_shoulder_roll: 0.2, r_elbow: 1.0435, l_hip_yaw: 0.043, l_hip_roll: 0.2261,
    l_hip_pitch: 0.488, l_knee: 0.6935, l_ankle_pitch: 0.2076, l_ankle_roll: -0.206, r_hip_yaw: 0.0422, r_hip_roll: -0.1525, r_hip_pitch: 0.1895, r_knee: 0.6781, r_ankle_pitch: 0.4906, r_ankle_roll: 0.1725}
- beat: 4.625
  pose: {head_pan: -0.1077, head_tilt: -0.2122, l_shoulder_pitch: 0.5653, l_shoulder_roll: 0.1217, l_elbow: 1.9383, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 1.0382, l_hip_yaw: 0.0389, l_hip_roll: 0.2429,
    l_hip_pitch: 0.5007, l_knee: 0.6907, l_ankle_pitch: 0.2004, l_ankle_roll: -0.2124, r_hip_yaw: 0.035, r_hip_roll: -0.1355, r_hip_pitch: 0.1995, r_knee: 0.6746, r_ankle_pitch: 0.4853, r_ankle_roll: 0.1661}
- beat: 4.75
  pose: {head_pan: -0.1049, head_tilt: -0.2133, l_shoulder_pitch: 0.5968, l_shoulder_roll: 0.1422, l_elbow: 1.9303, r_shoulder_pitch: 1.5026, r_shoulder_roll: 0.2, r_elbow: 1.0331, l_hip_yaw: 0.037, l_hip_roll: 0.2619,
    l_hip_pitch: 0.5211, l_knee: 0.6831, l_ankle_pitch: 0.1877, l_ankle_roll: -0.2196, r_hip_yaw: 0.0274, r_hip_roll: -0.1164, r_hip_pitch: 0.2193, r_knee: 0.6707, r_ankle_pitch: 0.4763, r_ankle_roll: 0.1588}
- beat: 4.875
  pose: {head_pan: -0.1021, head_tilt: -0.2148, l_shoulder_pitch: 0.6182, l_shoulder_roll: 0.1548, l_elbow: 1.9277, r_shoulder_pitch: 1.5099, r_shoulder_roll: 0.2, r_elbow: 1.0309, l_hip_yaw: 0.038, l_hip_roll: 0.274,
    l_hip_pitch: 0.5364, l_knee: 0.6765, l_ankle_pitch: 0.1778, l_ankle_roll: -0.2242, r_hip_yaw: 0.024, r_hip_roll: -0.1041, r_hip_pitch: 0.2354, r_knee: 0.6682, r_ankle_pitch: 0.4692, r_ankle_roll: 0.1542}
- beat: 5
  pose: {head_pan: -0.1003, head_tilt: -0.2158, l_shoulder_pitch: 0.6289, l_shoulder_roll: 0.1608, l_elbow: 1.9264, r_shoulder_pitch: 1.5133, r_shoulder_roll: 0.2, r_elbow: 1.0293, l_hip_yaw: 0.0394, l_hip_roll: 0.2801,
    l_hip_pitch: 0.5454, l_knee: 0.6723, l_ankle_pitch: 0.172, l_ankle_roll: -0.2265, r_hip_yaw: 0.0227, r_hip_roll: -0.0979, r_hip_pitch: 0.2453, r_knee: 0.6669, r_ankle_pitch: 0.4649, r_ankle_roll: 0.1519}
- beat: 5.125
  pose: {head_pan: -0.0985, head_tilt: -0.2169, l_shoulder_pitch: 0.6376, l_shoulder_roll: 0.1658, l_elbow: 1.9249, r_shoulder_pitch: 1.5158, r_shoulder_roll: 0.2, r_elbow: 1.0273, l_hip_yaw: 0.0409, l_hip_roll: 0.2853,
    l_hip_pitch: 0.5536, l_knee: 0.6683, l_ankle_pitch: 0.1665, l_ankle_roll: -0.2285, r_hip_yaw: 0.0217, r_hip_roll: -0.0926, r_hip_pitch: 0.2545, r_knee: 0.6658, r_ankle_pitch: 0.461, r_ankle_roll: 0.1499}
- beat: 5.25
  pose: {head_pan: -0.0959, head_tilt: -0.2183, l_shoulder_pitch: 0.6459, l_shoulder_roll: 0.1714, l_elbow: 1.922, r_shoulder_pitch: 1.5169, r_shoulder_roll: 0.2, r_elbow: 1.023, l_hip_yaw: 0.0438, l_hip_roll: 0.2915,
    l_hip_pitch: 0.5651, l_knee: 0.6624, l_ankle_pitch: 0.1587, l_ankle_roll: -0.2308, r_hip_yaw: 0.0211, r_hip_roll: -0.0861, r_hip_pitch: 0.268, r_knee: 0.6644, r_ankle_pitch: 0.4553, r_ankle_roll: 0.1475}
- beat: 5.375
  pose: {head_pan: -0.0936, head_tilt: -0.2198, l_shoulder_pitch: 0.6434, l_shoulder_roll: 0.1747, l_elbow: 1.917, r_shoulder_pitch: 1.5112, r_shoulder_roll: 0.2, r_elbow: 1.016, l_hip_yaw: 0.0494, l_hip_roll: 0.2964,
    l_hip_pitch: 0.5757, l_knee: 0.657, l_ankle_pitch: 0.1519, l_ankle_roll: -0.2326, r_hip_yaw: 0.0233, r_hip_roll: -0.081, r_hip_pitch: 0.2812, r_knee: 0.6629, r_ankle_pitch: 0.4494, r_ankle_roll: 0.1457}
- beat: 5.5
  pose: {head_pan: -0.0939, head_tilt: -0.2198, l_shoulder_pitch: 0.6306, l_shoulder_roll: 0.1729, l_elbow: 1.9098, r_shoulder_pitch: 1.5017, r_shoulder_roll: 0.2, r_elbow: 1.0057, l_hip_yaw: 0.0569, l_hip_roll: 0.2991,
    l_hip_pitch: 0.5763, l_knee: 0.6581, l_ankle_pitch: 0.1532, l_ankle_roll: -0.2334, r_hip_yaw: 0.0305, r_hip_roll: -0.0784, r_hip_pitch: 0.283, r_knee: 0.6613, r_ankle_pitch: 0.4468, r_ankle_roll: 0.145}
- beat: 5.625
  pose: {head_pan: -0.0954, head_tilt: -0.2154, l_shoulder_pitch: 0.628, l_shoulder_roll: 0.1689, l_elbow: 1.9024, r_shoulder_pitch: 1.5006, r_shoulder_roll: 0.2, r_elbow: 0.9939, l_hip_yaw: 0.0629, l_hip_roll: 0.3001,
    l_hip_pitch: 0.5697, l_knee: 0.6635, l_ankle_pitch: 0.1597, l_ankle_roll: -0.2336, r_hip_yaw: 0.0385, r_hip_roll: -0.0777, r_hip_pitch: 0.276, r_knee: 0.6603, r_ankle_pitch: 0.4475, r_ankle_roll: 0.1449}
- beat: 5.75
  pose: {head_pan: -0.0959, head_tilt: -0.2116, l_shoulder_pitch: 0.6308, l_shoulder_roll: 0.1687, l_elbow: 1.9023, r_shoulder_pitch: 1.5008, r_shoulder_roll: 0.2, r_elbow: 0.9917, l_hip_yaw: 0.0678, l_hip_roll: 0.2996,
    l_hip_pitch: 0.5641, l_knee: 0.6673, l_ankle_pitch: 0.1647, l_ankle_roll: -0.2333, r_hip_yaw: 0.045, r_hip_roll: -0.0785, r_hip_pitch: 0.2706, r_knee: 0.66, r_ankle_pitch: 0.4484, r_ankle_roll: 0.1454}
- beat: 5.875
  pose: {head_pan: -0.0956, head_tilt: -0.2109, l_shoulder_pitch: 0.6321, l_shoulder_roll: 0.17, l_elbow: 1.9054, r_shoulder_pitch: 1.5013, r_shoulder_roll: 0.2, r_elbow: 0.9943, l_hip_yaw: 0.0717, l_hip_roll: 0.2985,
    l_hip_pitch: 0.5608, l_knee: 0.6692, l_ankle_pitch: 0.1676, l_ankle_roll: -0.2329, r_hip_yaw: 0.0497, r_hip_roll: -0.0797, r_hip_pitch: 0.2681, r_knee: 0.66, r_ankle_pitch: 0.4487, r_ankle_roll: 0.1459}
- beat: 6
  pose: {head_pan: -0.0952, head_tilt: -0.2113, l_shoulder_pitch: 0.6328, l_shoulder_roll: 0.171, l_elbow: 1.9079, r_shoulder_pitch: 1.5022, r_shoulder_roll: 0.2, r_elbow: 0.9966, l_hip_yaw: 0.0742, l_hip_roll: 0.2976,
    l_hip_pitch: 0.5589, l_knee: 0.6703, l_ankle_pitch: 0.1693, l_ankle_roll: -0.2325, r_hip_yaw: 0.0527, r_hip_roll: -0.0807, r_hip_pitch: 0.2668, r_knee: 0.66, r_ankle_pitch: 0.4488, r_ankle_roll: 0.1463}
- beat: 6.125
  pose: {head_pan: -0.0947, head_tilt: -0.2119, l_shoulder_pitch: 0.6336, l_shoulder_roll: 0.1719, l_elbow: 1.9105, r_shoulder_pitch: 1.5036, r_shoulder_roll: 0.2, r_elbow: 0.9988, l_hip_yaw: 0.0766, l_hip_roll: 0.2965,
    l_hip_pitch: 0.5569, l_knee: 0.6712, l_ankle_pitch: 0.1709, l_ankle_roll: -0.2321, r_hip_yaw: 0.0556, r_hip_roll: -0.0818, r_hip_pitch: 0.2655, r_knee: 0.6601, r_ankle_pitch: 0.449, r_ankle_roll: 0.1467}
- beat: 6.25
  pose: {head_pan: -0.094, head_tilt: -0.2131, l_shoulder_pitch: 0.6359, l_shoulder_roll: 0.1732, l_elbow: 1.9141, r_shoulder_pitch: 1.5069, r_shoulder_roll: 0.2, r_elbow: 1.0015, l_hip_yaw: 0.0805, l_hip_roll: 0.2943,
    l_hip_pitch: 0.5534, l_knee: 0.6729, l_ankle_pitch: 0.1737, l_ankle_roll: -0.2313, r_hip_yaw: 0.0604, r_hip_roll: -0.084, r_hip_pitch: 0.263, r_knee: 0.6604, r_ankle_pitch: 0.4495, r_ankle_roll: 0.1476}
- beat: 6.375
  pose: {head_pan: -0.0934, head_tilt: -0.2131, l_shoulder_pitch: 0.6415, l_shoulder_roll: 0.1759, l_elbow: 1.9184, r_shoulder_pitch: 1.5121, r_shoulder_roll: 0.2, r_elbow: 1.003, l_hip_yaw: 0.0862, l_hip_roll: 0.2906,
    l_hip_pitch: 0.5475, l_knee: 0.6753, l_ankle_pitch: 0.1781, l_ankle_roll: -0.2299, r_hip_yaw: 0.0675, r_hip_roll: -0.088, r_hip_pitch: 0.259, r_knee: 0.6612, r_ankle_pitch: 0.4505, r_ankle_roll: 0.1491}
- beat: 6.5
  pose: {head_pan: -0.0936, head_tilt: -0.2096, l_shoulder_pitch: 0.6481, l_shoulder_roll: 0.1798, l_elbow: 1.9253, r_shoulder_pitch: 1.5147, r_shoulder_roll: 0.2, r_elbow: 1.0069, l_hip_yaw: 0.0949, l_hip_roll: 0.287,
    l_hip_pitch: 0.5425, l_knee: 0.6773, l_ankle_pitch: 0.1822, l_ankle_roll: -0.2285, r_hip_yaw: 0.0773, r_hip_roll: -0.0917, r_hip_pitch: 0.2569, r_knee: 0.6616, r_ankle_pitch: 0.4504, r_ankle_roll: 0.1507}
- beat: 6.625
  pose: {head_pan: -0.0952, head_tilt: -0.2049, l_shoulder_pitch: 0.6454, l_shoulder_roll: 0.1798, l_elbow: 1.9355, r_shoulder_pitch: 1.5103, r_shoulder_roll: 0.2, r_elbow: 1.0172, l_hip_yaw: 0.1069, l_hip_roll: 0.2853,
    l_hip_pitch: 0.5434, l_knee: 0.6768, l_ankle_pitch: 0.183, l_ankle_roll: -0.2277, r_hip_yaw: 0.0884, r_hip_roll: -0.0936, r_hip_pitch: 0.2617, r_knee: 0.6608, r_ankle_pitch: 0.447, r_ankle_roll: 0.1516}
- beat: 6.75
  pose: {head_pan: -0.0976, head_tilt: -0.2021, l_shoulder_pitch: 0.6359, l_shoulder_roll: 0.1771, l_elbow: 1.9405, r_shoulder_pitch: 1.5033, r_shoulder_roll: 0.2, r_elbow: 1.0249, l_hip_yaw: 0.1187, l_hip_roll: 0.2839,
    l_hip_pitch: 0.5481, l_knee: 0.6744, l_ankle_pitch: 0.1811, l_ankle_roll: -0.227, r_hip_yaw: 0.0983, r_hip_roll: -0.0951, r_hip_pitch: 0.2705, r_knee: 0.6596, r_ankle_pitch: 0.442, r_ankle_roll: 0.1525}
- beat: 6.875
  pose: {head_pan: -0.0991, head_tilt: -0.2008, l_shoulder_pitch: 0.6301, l_shoulder_roll: 0.1746, l_elbow: 1.9395, r_shoulder_pitch: 1.4995, r_shoulder_roll: 0.2, r_elbow: 1.0265, l_hip_yaw: 0.1264, l_hip_roll: 0.2818,
    l_hip_pitch: 0.5518, l_knee: 0.6722, l_ankle_pitch: 0.1793, l_ankle_roll: -0.2262, r_hip_yaw: 0.1045, r_hip_roll: -0.0972, r_hip_pitch: 0.2773, r_knee: 0.6589, r_ankle_pitch: 0.4384, r_ankle_roll: 0.1535}
- beat: 7
  pose: {head_pan: -0.1, head_tilt: -0.2001, l_shoulder_pitch: 0.6275, l_shoulder_roll: 0.1728, l_elbow: 1.9374, r_shoulder_pitch: 1.4977, r_shoulder_roll: 0.2, r_elbow: 1.0261, l_hip_yaw: 0.1307, l_hip_roll: 0.2801,
    l_hip_pitch: 0.5537, l_knee: 0.6708, l_ankle_pitch: 0.1781, l_ankle_roll: -0.2255, r_hip_yaw: 0.108, r_hip_roll: -0.099, r_hip_pitch: 0.2812, r_knee: 0.6587, r_ankle_pitch: 0.4365, r_ankle_roll: 0.1542}
- beat: 7.125
  pose: {head_pan: -0.1008, head_tilt: -0.1995, l_shoulder_pitch: 0.6255, l_shoulder_roll: 0.171, l_elbow: 1.9344, r_shoulder_pitch: 1.4963, r_shoulder_roll: 0.2, r_elbow: 1.025, l_hip_yaw: 0.1348, l_hip_roll: 0.2779,
    l_hip_pitch: 0.5553, l_knee: 0.6695, l_ankle_pitch: 0.1772, l_ankle_roll: -0.2246, r_hip_yaw: 0.1113, r_hip_roll: -0.1011, r_hip_pitch: 0.2847, r_knee: 0.6587, r_ankle_pitch: 0.4348, r_ankle_roll: 0.1551}
- beat: 7.25
  pose: {head_pan: -0.1017, head_tilt: -0.198, l_shoulder_pitch: 0.6236, l_shoulder_roll: 0.1681, l_elbow: 1.9282, r_shoulder_pitch: 1.4952, r_shoulder_roll: 0.2, r_elbow: 1.0219, l_hip_yaw: 0.1407, l_hip_roll: 0.2734,
    l_hip_pitch: 0.5559, l_knee: 0.668, l_ankle_pitch: 0.1766, l_ankle_roll: -0.2229, r_hip_yaw: 0.1167, r_hip_roll: -0.1057, r_hip_pitch: 0.2884, r_knee: 0.6591, r_ankle_pitch: 0.4332, r_ankle_roll: 0.1569}
- beat: 7.375
  pose: {head_pan: -0.1022, head_tilt: -0.1948, l_shoulder_pitch: 0.6225, l_shoulder_roll: 0.1623, l_elbow: 1.9203, r_shoulder_pitch: 1.4968, r_shoulder_roll: 0.2, r_elbow: 1.0183, l_hip_yaw: 0.1482, l_hip_roll: 0.2637,
    l_hip_pitch: 0.5507, l_knee: 0.6681, l_ankle_pitch: 0.1793, l_ankle_roll: -0.2192, r_hip_yaw: 0.1251, r_hip_roll: -0.1156, r_hip_pitch: 0.2875, r_knee: 0.6611, r_ankle_pitch: 0.4338, r_ankle_roll: 0.1608}
- beat: 7.5
  pose: {head_pan: -0.1023, head_tilt: -0.1916, l_shoulder_pitch: 0.6183, l_shoulder_roll: 0.1526, l_elbow: 1.9175, r_shoulder_pitch: 1.4991, r_shoulder_roll: 0.2, r_elbow: 1.0191, l_hip_yaw: 0.1573, l_hip_roll: 0.2471,
    l_hip_pitch: 0.5353, l_knee: 0.6711, l_ankle_pitch: 0.1879, l_ankle_roll: -0.213, r_hip_yaw: 0.1378, r_hip_roll: -0.1328, r_hip_pitch: 0.2778, r_knee: 0.6656, r_ankle_pitch: 0.4387, r_ankle_roll: 0.1674}
- beat: 7.625
  pose: {head_pan: -0.1032, head_tilt: -0.1915, l_shoulder_pitch: 0.612, l_shoulder_roll: 0.1511, l_elbow: 1.9168, r_shoulder_pitch: 1.4979, r_shoulder_roll: 0.2, r_elbow: 1.0197, l_hip_yaw: 0.169, l_hip_roll: 0.2323,
    l_hip_pitch: 0.5174, l_knee: 0.6755, l_ankle_pitch: 0.1986, l_ankle_roll: -0.2075, r_hip_yaw: 0.1538, r_hip_roll: -0.1485, r_hip_pitch: 0.2657, r_knee: 0.6702, r_ankle_pitch: 0.4443, r_ankle_roll: 0.1736}
- beat: 7.75
  pose: {head_pan: -0.1041, head_tilt: -0.1926, l_shoulder_pitch: 0.6093, l_shoulder_roll: 0.1519, l_elbow: 1.9126, r_shoulder_pitch: 1.4948, r_shoulder_roll: 0.2, r_elbow: 1.0181, l_hip_yaw: 0.1781, l_hip_roll: 0.2251,
    l_hip_pitch: 0.5054, l_knee: 0.6789, l_ankle_pitch: 0.2061, l_ankle_roll: -0.2049, r_hip_yaw: 0.1658, r_hip_roll: -0.1564, r_hip_pitch: 0.2574, r_knee: 0.6728, r_ankle_pitch: 0.4475, r_ankle_roll: 0.1768}
- beat: 7.875
  pose: {head_pan: -0.1042, head_tilt: -0.1934, l_shoulder_pitch: 0.608, l_shoulder_roll: 0.1508, l_elbow: 1.9089, r_shoulder_pitch: 1.4918, r_shoulder_roll: 0.2, r_elbow: 1.0171, l_hip_yaw: 0.1832, l_hip_roll: 0.2224,
    l_hip_pitch: 0.4996, l_knee: 0.6808, l_ankle_pitch: 0.2099, l_ankle_roll: -0.2039, r_hip_yaw: 0.1723, r_hip_roll: -0.1596, r_hip_pitch: 0.2533, r_knee: 0.6739, r_ankle_pitch: 0.4489, r_ankle_roll: 0.1782}
- beat: 8
  pose: {head_pan: -0.104, head_tilt: -0.1937, l_shoulder_pitch: 0.6073, l_shoulder_roll: 0.1499, l_elbow: 1.9067, r_shoulder_pitch: 1.4898, r_shoulder_roll: 0.2, r_elbow: 1.0167, l_hip_yaw: 0.186, l_hip_roll: 0.221,
    l_hip_pitch: 0.4967, l_knee: 0.6817, l_ankle_pitch: 0.2119, l_ankle_roll: -0.2034, r_hip_yaw: 0.1759, r_hip_roll: -0.1612, r_hip_pitch: 0.2514, r_knee: 0.6744, r_ankle_pitch: 0.4495, r_ankle_roll: 0.1789}
- beat: 8.125
  pose: {head_pan: -0.1038, head_tilt: -0.1938, l_shoulder_pitch: 0.6071, l_shoulder_roll: 0.1492, l_elbow: 1.9047, r_shoulder_pitch: 1.4881, r_shoulder_roll: 0.2, r_elbow: 1.0169, l_hip_yaw: 0.1886, l_hip_roll: 0.2201,
    l_hip_pitch: 0.4948, l_knee: 0.6822, l_ankle_pitch: 0.2132, l_ankle_roll: -0.2031, r_hip_yaw: 0.1789, r_hip_roll: -0.1624, r_hip_pitch: 0.2505, r_knee: 0.6747, r_ankle_pitch: 0.4497, r_ankle_roll: 0.1795}
- beat: 8.25
  pose: {head_pan: -0.1035, head_tilt: -0.1933, l_shoulder_pitch: 0.6083, l_shoulder_roll: 0.1487, l_elbow: 1.9015, r_shoulder_pitch: 1.4864, r_shoulder_roll: 0.2, r_elbow: 1.0178, l_hip_yaw: 0.1923, l_hip_roll: 0.2189,
    l_hip_pitch: 0.4935, l_knee: 0.6825, l_ankle_pitch: 0.2142, l_ankle_roll: -0.2026, r_hip_yaw: 0.1828, r_hip_roll: -0.1637, r_hip_pitch: 0.2505, r_knee: 0.6749, r_ankle_pitch: 0.4493, r_ankle_roll: 0.1801}
- beat: 8.375
  pose: {head_pan: -0.1042, head_tilt: -0.191, l_shoulder_pitch: 0.6181, l_shoulder_roll: 0.1502, l_elbow: 1.8976, r_shoulder_pitch: 1.489, r_shoulder_roll: 0.2, r_elbow: 1.0223, l_hip_yaw: 0.1943, l_hip_roll: 0.2192,
    l_hip_pitch: 0.4995, l_knee: 0.6799, l_ankle_pitch: 0.2105, l_ankle_roll: -0.2028, r_hip_yaw: 0.1829, r_hip_roll: -0.1633, r_hip_pitch: 0.2576, r_knee: 0.6738, r_ankle_pitch: 0.446, r_ankle_roll: 0.18}
- beat: 8.5
  pose: {head_pan: -0.1058, head_tilt: -0.1874, l_shoulder_pitch: 0.6398, l_shoulder_roll: 0.1534, l_elbow: 1.8964, r_shoulder_pitch: 1.5, r_shoulder_roll: 0.2, r_elbow: 1.0327, l_hip_yaw: 0.1841, l_hip_roll: 0.2246,
    l_hip_pitch: 0.523, l_knee: 0.6704, l_ankle_pitch: 0.1947, l_ankle_roll: -0.2047, r_hip_yaw: 0.1663, r_hip_roll: -0.1566, r_hip_pitch: 0.2789, r_knee: 0.6704, r_ankle_pitch: 0.438, r_ankle_roll: 0.1769}
- beat: 8.625
  pose: {head_pan: -0.1053, head_tilt: -0.1874, l_shoulder_pitch: 0.6451, l_shoulder_roll: 0.1529, l_elbow: 1.9025, r_shoulder_pitch: 1.5034, r_shoulder_roll: 0.2, r_elbow: 1.0401, l_hip_yaw: 0.1477, l_hip_roll: 0.2324,
    l_hip_pitch: 0.5555, l_knee: 0.6543, l_ankle_pitch: 0.1685, l_ankle_roll: -0.2078, r_hip_yaw: 0.1216, r_hip_roll: -0.1462, r_hip_pitch: 0.3038, r_knee: 0.669, r_ankle_pitch: 0.4337, r_ankle_roll: 0.1718}
- beat: 8.75
  pose: {head_pan: -0.1029, head_tilt: -0.1898, l_shoulder_pitch: 0.6159, l_shoulder_roll: 0.1536, l_elbow: 1.9219, r_shoulder_pitch: 1.4914, r_shoulder_roll: 0.2, r_elbow: 1.0429, l_hip_yaw: 0.1021, l_hip_roll: 0.2354,
    l_hip_pitch: 0.5758, l_knee: 0.6402, l_ankle_pitch: 0.1472, l_ankle_roll: -0.2093, r_hip_yaw: 0.0713, r_hip_roll: -0.1412, r_hip_pitch: 0.3155, r_knee: 0.6726, r_ankle_pitch: 0.4384, r_ankle_roll: 0.1686}
- beat: 8.875
  pose: {head_pan: -0.1006, head_tilt: -0.1919, l_shoulder_pitch: 0.5794, l_shoulder_roll: 0.1545, l_elbow: 1.9465, r_shoulder_pitch: 1.4768, r_shoulder_roll: 0.2, r_elbow: 1.0486, l_hip_yaw: 0.0685, l_hip_roll: 0.2355,
    l_hip_pitch: 0.5839, l_knee: 0.6323, l_ankle_pitch: 0.1359, l_ankle_roll: -0.2097, r_hip_yaw: 0.036, r_hip_roll: -0.1404, r_hip_pitch: 0.3172, r_knee: 0.6767, r_ankle_pitch: 0.4452, r_ankle_roll: 0.1676}
- beat: 9
  pose: {head_pan: -0.0989, head_tilt: -0.1934, l_shoulder_pitch: 0.5522, l_shoulder_roll: 0.1545, l_elbow: 1.966, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 1.0551, l_hip_yaw: 0.0476, l_hip_roll: 0.2353,
    l_hip_pitch: 0.587, l_knee: 0.6285, l_ankle_pitch: 0.1303, l_ankle_roll: -0.21, r_hip_yaw: 0.0147, r_hip_roll: -0.1405, r_hip_pitch: 0.316, r_knee: 0.6793, r_ankle_pitch: 0.4504, r_ankle_roll: 0.1672}
- beat: 9.125
  pose: {head_pan: -0.0968, head_tilt: -0.1951, l_shoulder_pitch: 0.5219, l_shoulder_roll: 0.1541, l_elbow: 1.9888, r_shoulder_pitch: 1.4559, r_shoulder_roll: 0.2, r_elbow: 1.0646, l_hip_yaw: 0.0263, l_hip_roll: 0.2353,
    l_hip_pitch: 0.589, l_knee: 0.6256, l_ankle_pitch: 0.1257, l_ankle_roll: -0.2103, r_hip_yaw: -0.0068, r_hip_roll: -0.1405, r_hip_pitch: 0.3131, r_knee: 0.6817, r_ankle_pitch: 0.4561, r_ankle_roll: 0.1669}
- beat: 9.25
  pose: {head_pan: -0.093, head_tilt: -0.1981, l_shoulder_pitch: 0.4673, l_shoulder_roll: 0.1525, l_elbow: 2.0319, r_shoulder_pitch: 1.4385, r_shoulder_roll: 0.2, r_elbow: 1.0855, l_hip_yaw: -0.0101, l_hip_roll: 0.2362,
    l_hip_pitch: 0.5904, l_knee: 0.6226, l_ankle_pitch: 0.12, l_ankle_roll: -0.2113, r_hip_yaw: -0.0428, r_hip_roll: -0.1401, r_hip_pitch: 0.3048, r_knee: 0.6852, r_ankle_pitch: 0.4666, r_ankle_roll: 0.1665}
- beat: 9.375
  pose: {head_pan: -0.0878, head_tilt: -0.202, l_shoulder_pitch: 0.392, l_shoulder_roll: 0.1465, l_elbow: 2.1006, r_shoulder_pitch: 1.4181, r_shoulder_roll: 0.2, r_elbow: 1.1223, l_hip_yaw: -0.0685, l_hip_roll: 0.2424,
    l_hip_pitch: 0.589, l_knee: 0.6235, l_ankle_pitch: 0.1158, l_ankle_roll: -0.2147, r_hip_yaw: -0.0989, r_hip_roll: -0.136, r_hip_pitch: 0.2836, r_knee: 0.6878, r_ankle_pitch: 0.4839, r_ankle_roll: 0.1649}
- beat: 9.5
  pose: {head_pan: -0.0857, head_tilt: -0.205, l_shoulder_pitch: 0.3501, l_shoulder_roll: 0.1313, l_elbow: 2.1657, r_shoulder_pitch: 1.4089, r_shoulder_roll: 0.2, r_elbow: 1.1595, l_hip_yaw: -0.1406, l_hip_roll: 0.2603,
    l_hip_pitch: 0.5852, l_knee: 0.6319, l_ankle_pitch: 0.1157, l_ankle_roll: -0.2231, r_hip_yaw: -0.1666, r_hip_roll: -0.1227, r_hip_pitch: 0.2491, r_knee: 0.6857, r_ankle_pitch: 0.5038, r_ankle_roll: 0.1607}
- beat: 9.625
  pose: {head_pan: -0.0862, head_tilt: -0.2069, l_shoulder_pitch: 0.355, l_shoulder_roll: 0.1151, l_elbow: 2.1985, r_shoulder_pitch: 1.4131, r_shoulder_roll: 0.2, r_elbow: 1.1821, l_hip_yaw: -0.2016, l_hip_roll: 0.2825,
    l_hip_pitch: 0.581, l_knee: 0.6444, l_ankle_pitch: 0.119, l_ankle_roll: -0.2332, r_hip_yaw: -0.2228, r_hip_roll: -0.1058, r_hip_pitch: 0.2145, r_knee: 0.68, r_ankle_pitch: 0.5192, r_ankle_roll: 0.1556}
- beat: 9.75
  pose: {head_pan: -0.086, head_tilt: -0.2096, l_shoulder_pitch: 0.3686, l_shoulder_roll: 0.1096, l_elbow: 2.2012, r_shoulder_pitch: 1.4182, r_shoulder_roll: 0.2, r_elbow: 1.181, l_hip_yaw: -0.2343, l_hip_roll: 0.2953,
    l_hip_pitch: 0.5766, l_knee: 0.6542, l_ankle_pitch: 0.1235, l_ankle_roll: -0.2393, r_hip_yaw: -0.2518, r_hip_roll: -0.0964, r_hip_pitch: 0.1921, r_knee: 0.6755, r_ankle_pitch: 0.5275, r_ankle_roll: 0.1528}
- beat: 9.875
  pose: {head_pan: -0.0854, head_tilt: -0.211, l_shoulder_pitch: 0.3768, l_shoulder_roll: 0.1093, l_elbow: 2.1973, r_shoulder_pitch: 1.4209, r_shoulder_roll: 0.2, r_elbow: 1.1756, l_hip_yaw: -0.2469, l_hip_roll: 0.2999,
    l_hip_pitch: 0.5743, l_knee: 0.6587, l_ankle_pitch: 0.1257, l_ankle_roll: -0.2416, r_hip_yaw: -0.2628, r_hip_roll: -0.0933, r_hip_pitch: 0.1825, r_knee: 0.6737, r_ankle_pitch: 0.5308, r_ankle_roll: 0.1519}
- beat: 10
  pose: {head_pan: -0.085, head_tilt: -0.2112, l_shoulder_pitch: 0.3812, l_shoulder_roll: 0.1093, l_elbow: 2.1946, r_shoulder_pitch: 1.4225, r_shoulder_roll: 0.2, r_elbow: 1.1732, l_hip_yaw: -0.2506, l_hip_roll: 0.301,
    l_hip_pitch: 0.5737, l_knee: 0.6598, l_ankle_pitch: 0.1262, l_ankle_roll: -0.2422, r_hip_yaw: -0.266, r_hip_roll: -0.0926, r_hip_pitch: 0.18, r_knee: 0.6732, r_ankle_pitch: 0.5318, r_ankle_roll: 0.1516}
- beat: 10.125
  pose: {head_pan: -0.0846, head_tilt: -0.211, l_shoulder_pitch: 0.3855, l_shoulder_roll: 0.109, l_elbow: 2.1921, r_shoulder_pitch: 1.4242, r_shoulder_roll: 0.2, r_elbow: 1.1717, l_hip_yaw: -0.2524, l_hip_roll: 0.3014,
    l_hip_pitch: 0.5735, l_knee: 0.66, l_ankle_pitch: 0.1262, l_ankle_roll: -0.2424, r_hip_yaw: -0.2677, r_hip_roll: -0.0923, r_hip_pitch: 0.1791, r_knee: 0.6732, r_ankle_pitch: 0.5322, r_ankle_roll: 0.1516}
- beat: 10.25
  pose: {head_pan: -0.0839, head_tilt: -0.2097, l_shoulder_pitch: 0.3924, l_shoulder_roll: 0.1064, l_elbow: 2.1894, r_shoulder_pitch: 1.427, r_shoulder_roll: 0.2, r_elbow: 1.1724, l_hip_yaw: -0.2505, l_hip_roll: 0.3001,
    l_hip_pitch: 0.575, l_knee: 0.6575, l_ankle_pitch: 0.1242, l_ankle_roll: -0.2418, r_hip_yaw: -0.2665, r_hip_roll: -0.0934, r_hip_pitch: 0.1828, r_knee: 0.6743, r_ankle_pitch: 0.5315, r_ankle_roll: 0.1519}
- beat: 10.375
  pose: {head_pan: -0.0831, head_tilt: -0.2064, l_shoulder_pitch: 0.4025, l_shoulder_roll: 0.0964, l_elbow: 2.1867, r_shoulder_pitch: 1.4307, r_shoulder_roll: 0.2, r_elbow: 1.1769, l_hip_yaw: -0.2388, l_hip_roll: 0.2943,
    l_hip_pitch: 0.581, l_knee: 0.6477, l_ankle_pitch: 0.1168, l_ankle_roll: -0.2391, r_hip_yaw: -0.258, r_hip_roll: -0.0977, r_hip_pitch: 0.1992, r_knee: 0.6785, r_ankle_pitch: 0.5275, r_ankle_roll: 0.1534}
- beat: 10.5
  pose: {head_pan: -0.0827, head_tilt: -0.2027, l_shoulder_pitch: 0.4087, l_shoulder_roll: 0.0813, l_elbow: 2.1818, r_shoulder_pitch: 1.4338, r_shoulder_roll: 0.2, r_elbow: 1.1802, l_hip_yaw: -0.2165, l_hip_roll: 0.2845,
    l_hip_pitch: 0.5927, l_knee: 0.6305, l_ankle_pitch: 0.1037, l_ankle_roll: -0.2344, r_hip_yaw: -0.2417, r_hip_roll: -0.1048, r_hip_pitch: 0.2297, r_knee: 0.686, r_ankle_pitch: 0.5198, r_ankle_roll: 0.1557}
- beat: 10.625
  pose: {head_pan: -0.082, head_tilt: -0.2011, l_shoulder_pitch: 0.4066, l_shoulder_roll: 0.0745, l_elbow: 2.1759, r_shoulder_pitch: 1.4348, r_shoulder_roll: 0.2, r_elbow: 1.1803, l_hip_yaw: -0.193, l_hip_roll: 0.2776,
    l_hip_pitch: 0.603, l_knee: 0.6169, l_ankle_pitch: 0.0936, l_ankle_roll: -0.2308, r_hip_yaw: -0.2233, r_hip_roll: -0.1091, r_hip_pitch: 0.2567, r_knee: 0.6914, r_ankle_pitch: 0.5117, r_ankle_roll: 0.157}
- beat: 10.75
  pose: {head_pan: -0.0805, head_tilt: -0.2027, l_shoulder_pitch: 0.4034, l_shoulder_roll: 0.0716, l_elbow: 2.1721, r_shoulder_pitch: 1.4347, r_shoulder_roll: 0.2, r_elbow: 1.1802, l_hip_yaw: -0.1774, l_hip_roll: 0.2747,
    l_hip_pitch: 0.6073, l_knee: 0.6121, l_ankle_pitch: 0.0906, l_ankle_roll: -0.2291, r_hip_yaw: -0.2099, r_hip_roll: -0.1105, r_hip_pitch: 0.2692, r_knee: 0.6929, r_ankle_pitch: 0.5067, r_ankle_roll: 0.1574}
- beat: 10.875
  pose: {head_pan: -0.0793, head_tilt: -0.204, l_shoulder_pitch: 0.4016, l_shoulder_roll: 0.0698, l_elbow: 2.1706, r_shoulder_pitch: 1.4354, r_shoulder_roll: 0.2, r_elbow: 1.1803, l_hip_yaw: -0.1698, l_hip_roll: 0.2731,
    l_hip_pitch: 0.6078, l_knee: 0.6115, l_ankle_pitch: 0.0908, l_ankle_roll: -0.2282, r_hip_yaw: -0.2027, r_hip_roll: -0.1114, r_hip_pitch: 0.2726, r_knee: 0.6928, r_ankle_pitch: 0.5046, r_ankle_roll: 0.1576}
- beat: 11
  pose: {head_pan: -0.0787, head_tilt: -0.2044, l_shoulder_pitch: 0.401, l_shoulder_roll: 0.0689, l_elbow: 2.17, r_shoulder_pitch: 1.4362, r_shoulder_roll: 0.2, r_elbow: 1.1804, l_hip_yaw: -0.1661, l_hip_roll: 0.2719,
    l_hip_pitch: 0.6073, l_knee: 0.6119, l_ankle_pitch: 0.0916, l_ankle_roll: -0.2276, r_hip_yaw: -0.199, r_hip_roll: -0.1122, r_hip_pitch: 0.2732, r_knee: 0.6926, r_ankle_pitch: 0.5038, r_ankle_roll: 0.1579}
- beat: 11.125
  pose: {head_pan: -0.0782, head_tilt: -0.2047, l_shoulder_pitch: 0.4008, l_shoulder_roll: 0.0681, l_elbow: 2.1696, r_shoulder_pitch: 1.4372, r_shoulder_roll: 0.2, r_elbow: 1.1805, l_hip_yaw: -0.1627, l_hip_roll: 0.2705,
    l_hip_pitch: 0.6064, l_knee: 0.6127, l_ankle_pitch: 0.0928, l_ankle_roll: -0.227, r_hip_yaw: -0.1954, r_hip_roll: -0.1133, r_hip_pitch: 0.2731, r_knee: 0.6923, r_ankle_pitch: 0.5032, r_ankle_roll: 0.1582}
- beat: 11.25
  pose: {head_pan: -0.078, head_tilt: -0.2048, l_shoulder_pitch: 0.4014, l_shoulder_roll: 0.0671, l_elbow: 2.1695, r_shoulder_pitch: 1.4387, r_shoulder_roll: 0.2, r_elbow: 1.1806, l_hip_yaw: -0.1576, l_hip_roll: 0.2675,
    l_hip_pitch: 0.6039, l_knee: 0.6147, l_ankle_pitch: 0.0956, l_ankle_roll: -0.2257, r_hip_yaw: -0.1896, r_hip_roll: -0.1159, r_hip_pitch: 0.2714, r_knee: 0.6917, r_ankle_pitch: 0.5026, r_ankle_roll: 0.1591}
- beat: 11.375
  pose: {head_pan: -0.0785, head_tilt: -0.2053, l_shoulder_pitch: 0.403, l_shoulder_roll: 0.0672, l_elbow: 2.1701, r_shoulder_pitch: 1.4404, r_shoulder_roll: 0.2, r_elbow: 1.1807, l_hip_yaw: -0.1492, l_hip_roll: 0.2618,
    l_hip_pitch: 0.599, l_knee: 0.6183, l_ankle_pitch: 0.1006, l_ankle_roll: -0.2232, r_hip_yaw: -0.1798, r_hip_roll: -0.1211, r_hip_pitch: 0.2678, r_knee: 0.6907, r_ankle_pitch: 0.5019, r_ankle_roll: 0.1608}
- beat: 11.5
  pose: {head_pan: -0.0803, head_tilt: -0.2072, l_shoulder_pitch: 0.4067, l_shoulder_roll: 0.0707, l_elbow: 2.1709, r_shoulder_pitch: 1.4428, r_shoulder_roll: 0.2, r_elbow: 1.18, l_hip_yaw: -0.137, l_hip_roll: 0.2542,
    l_hip_pitch: 0.5928, l_knee: 0.6224, l_ankle_pitch: 0.1067, l_ankle_roll: -0.22, r_hip_yaw: -0.166, r_hip_roll: -0.1278, r_hip_pitch: 0.2643, r_knee: 0.6898, r_ankle_pitch: 0.5008, r_ankle_roll: 0.163}
- beat: 11.625
  pose: {head_pan: -0.082, head_tilt: -0.2085, l_shoulder_pitch: 0.4155, l_shoulder_roll: 0.072, l_elbow: 2.1703, r_shoulder_pitch: 1.4449, r_shoulder_roll: 0.2, r_elbow: 1.1804, l_hip_yaw: -0.1261, l_hip_roll: 0.2472,
    l_hip_pitch: 0.5889, l_knee: 0.6243, l_ankle_pitch: 0.1104, l_ankle_roll: -0.2171, r_hip_yaw: -0.1543, r_hip_roll: -0.1341, r_hip_pitch: 0.2638, r_knee: 0.6898, r_ankle_pitch: 0.4994, r_ankle_roll: 0.1652}
- beat: 11.75
  pose: {head_pan: -0.0827, head_tilt: -0.2081, l_shoulder_pitch: 0.4227, l_shoulder_roll: 0.0692, l_elbow: 2.1703, r_shoulder_pitch: 1.4439, r_shoulder_roll: 0.2, r_elbow: 1.1834, l_hip_yaw: -0.1199, l_hip_roll: 0.2418,
    l_hip_pitch: 0.5888, l_knee: 0.6227, l_ankle_pitch: 0.11, l_ankle_roll: -0.2149, r_hip_yaw: -0.1485, r_hip_roll: -0.139, r_hip_pitch: 0.2676, r_knee: 0.691, r_ankle_pitch: 0.4981, r_ankle_roll: 0.1669}
- beat: 11.875
  pose: {head_pan: -0.083, head_tilt: -0.207, l_shoulder_pitch: 0.4248, l_shoulder_roll: 0.0666, l_elbow: 2.1708, r_shoulder_pitch: 1.4423, r_shoulder_roll: 0.2, r_elbow: 1.1862, l_hip_yaw: -0.1172, l_hip_roll: 0.2388,
    l_hip_pitch: 0.5911, l_knee: 0.6195, l_ankle_pitch: 0.1075, l_ankle_roll: -0.2137, r_hip_yaw: -0.1469, r_hip_roll: -0.1417, r_hip_pitch: 0.273, r_knee: 0.6925, r_ankle_pitch: 0.497, r_ankle_roll: 0.1679}
- beat: 12
  pose: {head_pan: -0.0834, head_tilt: -0.206, l_shoulder_pitch: 0.4253, l_shoulder_roll: 0.0654, l_elbow: 2.1711, r_shoulder_pitch: 1.4415, r_shoulder_roll: 0.2, r_elbow: 1.1876, l_hip_yaw: -0.116, l_hip_roll: 0.2372,
    l_hip_pitch: 0.5932, l_knee: 0.6169, l_ankle_pitch: 0.1051, l_ankle_roll: -0.2131, r_hip_yaw: -0.1467, r_hip_roll: -0.1431, r_hip_pitch: 0.2774, r_knee: 0.6936, r_ankle_pitch: 0.4962, r_ankle_roll: 0.1684}
- beat: 12.125
  pose: {head_pan: -0.0838, head_tilt: -0.2046, l_shoulder_pitch: 0.4255, l_shoulder_roll: 0.0647, l_elbow: 2.1709, r_shoulder_pitch: 1.4409, r_shoulder_roll: 0.2, r_elbow: 1.1883, l_hip_yaw: -0.1155, l_hip_roll: 0.2361,
    l_hip_pitch: 0.5963, l_knee: 0.6135, l_ankle_pitch: 0.1018, l_ankle_roll: -0.2127, r_hip_yaw: -0.1474, r_hip_roll: -0.1441, r_hip_pitch: 0.2829, r_knee: 0.695, r_ankle_pitch: 0.4953, r_ankle_roll: 0.1688}
- beat: 12.25
  pose: {head_pan: -0.0848, head_tilt: -0.2019, l_shoulder_pitch: 0.4265, l_shoulder_roll: 0.0645, l_elbow: 2.1689, r_shoulder_pitch: 1.4408, r_shoulder_roll: 0.2, r_elbow: 1.188, l_hip_yaw: -0.1164, l_hip_roll: 0.2353,
    l_hip_pitch: 0.6027, l_knee: 0.6067, l_ankle_pitch: 0.0951, l_ankle_roll: -0.2125, r_hip_yaw: -0.1506, r_hip_roll: -0.1447, r_hip_pitch: 0.2934, r_knee: 0.6979, r_ankle_pitch: 0.494, r_ankle_roll: 0.1691}
- beat: 12.375
  pose: {head_pan: -0.0864, head_tilt: -0.1982, l_shoulder_pitch: 0.4304, l_shoulder_roll: 0.0657, l_elbow: 2.1624, r_shoulder_pitch: 1.4425, r_shoulder_roll: 0.2, r_elbow: 1.1842, l_hip_yaw: -0.123, l_hip_roll: 0.2366,
    l_hip_pitch: 0.6141, l_knee: 0.5951, l_ankle_pitch: 0.0827, l_ankle_roll: -0.2133, r_hip_yaw: -0.1612, r_hip_roll: -0.1436, r_hip_pitch: 0.31, r_knee: 0.7031, r_ankle_pitch: 0.4929, r_ankle_roll: 0.1688}
- beat: 12.5
  pose: {head_pan: -0.0868, head_tilt: -0.1965, l_shoulder_pitch: 0.4304, l_shoulder_roll: 0.0671, l_elbow: 2.1569, r_shoulder_pitch: 1.445, r_shoulder_roll: 0.2, r_elbow: 1.1799, l_hip_yaw: -0.1358, l_hip_roll: 0.239,
    l_hip_pitch: 0.6231, l_knee: 0.5857, l_ankle_pitch: 0.0719, l_ankle_roll: -0.2147, r_hip_yaw: -0.177, r_hip_roll: -0.1417, r_hip_pitch: 0.321, r_knee: 0.7081, r_ankle_pitch: 0.4945, r_ankle_roll: 0.1683}
- beat: 12.625
  pose: {head_pan: -0.0864, head_tilt: -0.1983, l_shoulder_pitch: 0.4261, l_shoulder_roll: 0.071, l_elbow: 2.1559, r_shoulder_pitch: 1.4439, r_shoulder_roll: 0.2, r_elbow: 1.1807, l_hip_yaw: -0.1519, l_hip_roll: 0.244,
    l_hip_pitch: 0.6196, l_knee: 0.5897, l_ankle_pitch: 0.0742, l_ankle_roll: -0.2171, r_hip_yaw: -0.1911, r_hip_roll: -0.1381, r_hip_pitch: 0.3093, r_knee: 0.707, r_ankle_pitch: 0.4997, r_ankle_roll: 0.1671}
- beat: 12.75
  pose: {head_pan: -0.0862, head_tilt: -0.2001, l_shoulder_pitch: 0.4234, l_shoulder_roll: 0.0747, l_elbow: 2.1554, r_shoulder_pitch: 1.442, r_shoulder_roll: 0.2, r_elbow: 1.1818, l_hip_yaw: -0.1669, l_hip_roll: 0.2504,
    l_hip_pitch: 0.6103, l_knee: 0.6007, l_ankle_pitch: 0.083, l_ankle_roll: -0.22, r_hip_yaw: -0.2019, r_hip_roll: -0.1333, r_hip_pitch: 0.2873, r_knee: 0.7023, r_ankle_pitch: 0.5055, r_ankle_roll: 0.1654}
- beat: 12.875
  pose: {head_pan: -0.0862, head_tilt: -0.2009, l_shoulder_pitch: 0.4233, l_shoulder_roll: 0.0758, l_elbow: 2.1547, r_shoulder_pitch: 1.4412, r_shoulder_roll: 0.2, r_elbow: 1.182, l_hip_yaw: -0.1773, l_hip_roll: 0.2554,
    l_hip_pitch: 0.6031, l_knee: 0.6097, l_ankle_pitch: 0.0903, l_ankle_roll: -0.2222, r_hip_yaw: -0.209, r_hip_roll: -0.1295, r_hip_pitch: 0.2703, r_knee: 0.6982, r_ankle_pitch: 0.5096, r_ankle_roll: 0.164}
- beat: 13
  pose: {head_pan: -0.0864, head_tilt: -0.2013, l_shoulder_pitch: 0.4239, l_shoulder_roll: 0.076, l_elbow: 2.1541, r_shoulder_pitch: 1.4409, r_shoulder_roll: 0.2, r_elbow: 1.182, l_hip_yaw: -0.1838, l_hip_roll: 0.2587,
    l_hip_pitch: 0.5988, l_knee: 0.6153, l_ankle_pitch: 0.0947, l_ankle_roll: -0.2236, r_hip_yaw: -0.2135, r_hip_roll: -0.127, r_hip_pitch: 0.26, r_knee: 0.6957, r_ankle_pitch: 0.512, r_ankle_roll: 0.1632}
- beat: 13.125
  pose: {head_pan: -0.0865, head_tilt: -0.2015, l_shoulder_pitch: 0.4252, l_shoulder_roll: 0.0762, l_elbow: 2.1534, r_shoulder_pitch: 1.4408, r_shoulder_roll: 0.2, r_elbow: 1.182, l_hip_yaw: -0.1905, l_hip_roll: 0.2619,
    l_hip_pitch: 0.5949, l_knee: 0.6206, l_ankle_pitch: 0.0989, l_ankle_roll: -0.225, r_hip_yaw: -0.2183, r_hip_roll: -0.1244, r_hip_pitch: 0.2501, r_knee: 0.6933, r_ankle_pitch: 0.5144, r_ankle_roll: 0.1623}
- beat: 13.25
  pose: {head_pan: -0.0868, head_tilt: -0.2019, l_shoulder_pitch: 0.4278, l_shoulder_roll: 0.0769, l_elbow: 2.1523, r_shoulder_pitch: 1.4409, r_shoulder_roll: 0.2, r_elbow: 1.1818, l_hip_yaw: -0.202, l_hip_roll: 0.2672,
    l_hip_pitch: 0.5887, l_knee: 0.6291, l_ankle_pitch: 0.1054, l_ankle_roll: -0.2274, r_hip_yaw: -0.2268, r_hip_roll: -0.1204, r_hip_pitch: 0.2342, r_knee: 0.6895, r_ankle_pitch: 0.5184, r_ankle_roll: 0.161}
- beat: 13.375
  pose: {head_pan: -0.087, head_tilt: -0.2024, l_shoulder_pitch: 0.4311, l_shoulder_roll: 0.0799, l_elbow: 2.1512, r_shoulder_pitch: 1.4419, r_shoulder_roll: 0.2, r_elbow: 1.1816, l_hip_yaw: -0.2203, l_hip_roll: 0.2737,
    l_hip_pitch: 0.5809, l_knee: 0.6402, l_ankle_pitch: 0.1135, l_ankle_roll: -0.2306, r_hip_yaw: -0.241, r_hip_roll: -0.116, r_hip_pitch: 0.2127, r_knee: 0.6847, r_ankle_pitch: 0.5244, r_ankle_roll: 0.1596}
- beat: 13.5
  pose: {head_pan: -0.0872, head_tilt: -0.2022, l_shoulder_pitch: 0.4376, l_shoulder_roll: 0.0871, l_elbow: 2.1499, r_shoulder_pitch: 1.4468, r_shoulder_roll: 0.2, r_elbow: 1.1808, l_hip_yaw: -0.241, l_hip_roll: 0.2777,
    l_hip_pitch: 0.5745, l_knee: 0.6491, l_ankle_pitch: 0.1194, l_ankle_roll: -0.2331, r_hip_yaw: -0.2582, r_hip_roll: -0.1142, r_hip_pitch: 0.1937, r_knee: 0.6813, r_ankle_pitch: 0.5309, r_ankle_roll: 0.1592}
- beat: 13.625
  pose: {head_pan: -0.0856, head_tilt: -0.1999, l_shoulder_pitch: 0.457, l_shoulder_roll: 0.0971, l_elbow: 2.1406, r_shoulder_pitch: 1.4561, r_shoulder_roll: 0.2, r_elbow: 1.1762, l_hip_yaw: -0.2523, l_hip_roll: 0.2774,
    l_hip_pitch: 0.5737, l_knee: 0.6492, l_ankle_pitch: 0.1184, l_ankle_roll: -0.2337, r_hip_yaw: -0.2688, r_hip_roll: -0.1157, r_hip_pitch: 0.1895, r_knee: 0.682, r_ankle_pitch: 0.534, r_ankle_roll: 0.1598}
- beat: 13.75
  pose: {head_pan: -0.0807, head_tilt: -0.1979, l_shoulder_pitch: 0.483, l_shoulder_roll: 0.1035, l_elbow: 2.1191, r_shoulder_pitch: 1.4614, r_shoulder_roll: 0.2, r_elbow: 1.1686, l_hip_yaw: -0.245, l_hip_roll: 0.2736,
    l_hip_pitch: 0.5774, l_knee: 0.6422, l_ankle_pitch: 0.1129, l_ankle_roll: -0.2322, r_hip_yaw: -0.2635, r_hip_roll: -0.1187, r_hip_pitch: 0.2007, r_knee: 0.6857, r_ankle_pitch: 0.5317, r_ankle_roll: 0.1605}
- beat: 13.875
  pose: {head_pan: -0.0762, head_tilt: -0.1971, l_shoulder_pitch: 0.5004, l_shoulder_roll: 0.1055, l_elbow: 2.099, r_shoulder_pitch: 1.4628, r_shoulder_roll: 0.2, r_elbow: 1.1623, l_hip_yaw: -0.2296, l_hip_roll: 0.2702,
    l_hip_pitch: 0.5806, l_knee: 0.6363, l_ankle_pitch: 0.1093, l_ankle_roll: -0.2304, r_hip_yaw: -0.2502, r_hip_roll: -0.1204, r_hip_pitch: 0.2132, r_knee: 0.6884, r_ankle_pitch: 0.5272, r_ankle_roll: 0.1608}
- beat: 14
  pose: {head_pan: -0.0734, head_tilt: -0.197, l_shoulder_pitch: 0.5103, l_shoulder_roll: 0.1061, l_elbow: 2.0843, r_shoulder_pitch: 1.4633, r_shoulder_roll: 0.2, r_elbow: 1.1574, l_hip_yaw: -0.2148, l_hip_roll: 0.2684,
    l_hip_pitch: 0.5826, l_knee: 0.6332, l_ankle_pitch: 0.1079, l_ankle_roll: -0.2291, r_hip_yaw: -0.2367, r_hip_roll: -0.1209, r_hip_pitch: 0.2223, r_knee: 0.6895, r_ankle_pitch: 0.5229, r_ankle_roll: 0.1607}
- beat: 14.125
  pose: {head_pan: -0.071, head_tilt: -0.1971, l_shoulder_pitch: 0.5198, l_shoulder_roll: 0.1067, l_elbow: 2.0684, r_shoulder_pitch: 1.4639, r_shoulder_roll: 0.2, r_elbow: 1.1516, l_hip_yaw: -0.1973, l_hip_roll: 0.2669,
    l_hip_pitch: 0.5844, l_knee: 0.6306, l_ankle_pitch: 0.1072, l_ankle_roll: -0.2279, r_hip_yaw: -0.2205, r_hip_roll: -0.1207, r_hip_pitch: 0.2315, r_knee: 0.6902, r_ankle_pitch: 0.5179, r_ankle_roll: 0.1604}
- beat: 14.25
  pose: {head_pan: -0.0681, head_tilt: -0.1982, l_shoulder_pitch: 0.5344, l_shoulder_roll: 0.1085, l_elbow: 2.0386, r_shoulder_pitch: 1.4648, r_shoulder_roll: 0.2, r_elbow: 1.1388, l_hip_yaw: -0.1601, l_hip_roll: 0.2658,
    l_hip_pitch: 0.5868, l_knee: 0.6284, l_ankle_pitch: 0.1085, l_ankle_roll: -0.2262, r_hip_yaw: -0.1854, r_hip_roll: -0.1189, r_hip_pitch: 0.2473, r_knee: 0.6896, r_ankle_pitch: 0.5073, r_ankle_roll: 0.1593}
- beat: 14.375
  pose: {head_pan: -0.0689, head_tilt: -0.2044, l_shoulder_pitch: 0.549, l_shoulder_roll: 0.1152, l_elbow: 1.9905, r_shoulder_pitch: 1.4655, r_shoulder_roll: 0.2, r_elbow: 1.1108, l_hip_yaw: -0.0836, l_hip_roll: 0.2673,
    l_hip_pitch: 0.5863, l_knee: 0.6329, l_ankle_pitch: 0.1193, l_ankle_roll: -0.2244, r_hip_yaw: -0.1108, r_hip_roll: -0.1131, r_hip_pitch: 0.2683, r_knee: 0.684, r_ankle_pitch: 0.4863, r_ankle_roll: 0.157}
- beat: 14.5
  pose: {head_pan: -0.0762, head_tilt: -0.2198, l_shoulder_pitch: 0.5553, l_shoulder_roll: 0.1251, l_elbow: 1.9399, r_shoulder_pitch: 1.4704, r_shoulder_roll: 0.2, r_elbow: 1.0694, l_hip_yaw: 0.0352, l_hip_roll: 0.2661,
    l_hip_pitch: 0.5736, l_knee: 0.6509, l_ankle_pitch: 0.1481, l_ankle_roll: -0.2214, r_hip_yaw: 0.0089, r_hip_roll: -0.1121, r_hip_pitch: 0.2836, r_knee: 0.6731, r_ankle_pitch: 0.4581, r_ankle_roll: 0.1576}
- beat: 14.625
  pose: {head_pan: -0.0799, head_tilt: -0.23, l_shoulder_pitch: 0.5799, l_shoulder_roll: 0.1217, l_elbow: 1.8973, r_shoulder_pitch: 1.4793, r_shoulder_roll: 0.2, r_elbow: 1.0414, l_hip_yaw: 0.1568, l_hip_roll: 0.2477,
    l_hip_pitch: 0.5499, l_knee: 0.6669, l_ankle_pitch: 0.1799, l_ankle_roll: -0.2132, r_hip_yaw: 0.1331, r_hip_roll: -0.1329, r_hip_pitch: 0.293, r_knee: 0.6656, r_ankle_pitch: 0.4342, r_ankle_roll: 0.1681}
- beat: 14.75
  pose: {head_pan: -0.0796, head_tilt: -0.2284, l_shoulder_pitch: 0.615, l_shoulder_roll: 0.1161, l_elbow: 1.86, r_shoulder_pitch: 1.4833, r_shoulder_roll: 0.2, r_elbow: 1.0284, l_hip_yaw: 0.2474, l_hip_roll: 0.223,
    l_hip_pitch: 0.5293, l_knee: 0.6738, l_ankle_pitch: 0.2015, l_ankle_roll: -0.2042, r_hip_yaw: 0.2256, r_hip_roll: -0.1631, r_hip_pitch: 0.3012, r_knee: 0.6633, r_ankle_pitch: 0.4184, r_ankle_roll: 0.1825}
- beat: 14.875
  pose: {head_pan: -0.0788, head_tilt: -0.2242, l_shoulder_pitch: 0.6404, l_shoulder_roll: 0.1134, l_elbow: 1.8306, r_shoulder_pitch: 1.4878, r_shoulder_roll: 0.2, r_elbow: 1.0173, l_hip_yaw: 0.3013, l_hip_roll: 0.2062,
    l_hip_pitch: 0.5172, l_knee: 0.6765, l_ankle_pitch: 0.2133, l_ankle_roll: -0.1985, r_hip_yaw: 0.2804, r_hip_roll: -0.1845, r_hip_pitch: 0.3068, r_knee: 0.6624, r_ankle_pitch: 0.4094, r_ankle_roll: 0.1928}
- beat: 15
  pose: {head_pan: -0.0782, head_tilt: -0.2209, l_shoulder_pitch: 0.6563, l_shoulder_roll: 0.1114, l_elbow: 1.8104, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.1999, r_elbow: 1.0087, l_hip_yaw: 0.3311,
    l_hip_roll: 0.197, l_hip_pitch: 0.5106, l_knee: 0.678, l_ankle_pitch: 0.2197, l_ankle_roll: -0.1955, r_hip_yaw: 0.3106, r_hip_roll: -0.1968, r_hip_pitch: 0.3099, r_knee: 0.6619, r_ankle_pitch: 0.4044,
    r_ankle_roll: 0.1988}
- beat: 15.125
  pose: {head_pan: -0.0778, head_tilt: -0.2174, l_shoulder_pitch: 0.6725, l_shoulder_roll: 0.1091, l_elbow: 1.7889, r_shoulder_pitch: 1.4958, r_shoulder_roll: 0.1998, r_elbow: 0.9996, l_hip_yaw: 0.3595,
    l_hip_roll: 0.1885, l_hip_pitch: 0.5043, l_knee: 0.6794, l_ankle_pitch: 0.2259, l_ankle_roll: -0.1928, r_hip_yaw: 0.3395, r_hip_roll: -0.2084, r_hip_pitch: 0.3126, r_knee: 0.6613, r_ankle_pitch: 0.3996,
    r_ankle_roll: 0.2046}
- beat: 15.25
  pose: {head_pan: -0.0773, head_tilt: -0.2111, l_shoulder_pitch: 0.7, l_shoulder_roll: 0.1037, l_elbow: 1.7499, r_shoulder_pitch: 1.5017, r_shoulder_roll: 0.1985, r_elbow: 0.9852, l_hip_yaw: 0.4023, l_hip_roll: 0.178,
    l_hip_pitch: 0.4949, l_knee: 0.6823, l_ankle_pitch: 0.2355, l_ankle_roll: -0.1897, r_hip_yaw: 0.3829, r_hip_roll: -0.2243, r_hip_pitch: 0.3159, r_knee: 0.6599, r_ankle_pitch: 0.3925, r_ankle_roll: 0.2131}
- beat: 15.375
  pose: {head_pan: -0.0779, head_tilt: -0.2005, l_shoulder_pitch: 0.7408, l_shoulder_roll: 0.096, l_elbow: 1.6894, r_shoulder_pitch: 1.5017, r_shoulder_roll: 0.1881, r_elbow: 0.9763, l_hip_yaw: 0.4568,
    l_hip_roll: 0.1728, l_hip_pitch: 0.4848, l_knee: 0.6883, l_ankle_pitch: 0.2486, l_ankle_roll: -0.1887, r_hip_yaw: 0.4382, r_hip_roll: -0.2373, r_hip_pitch: 0.3192, r_knee: 0.6561, r_ankle_pitch: 0.3827,
    r_ankle_roll: 0.2218}
- beat: 15.5
  pose: {head_pan: -0.0825, head_tilt: -0.187, l_shoulder_pitch: 0.7832, l_shoulder_roll: 0.0916, l_elbow: 1.6307, r_shoulder_pitch: 1.4847, r_shoulder_roll: 0.1471, r_elbow: 1.0004, l_hip_yaw: 0.4971,
    l_hip_roll: 0.1901, l_hip_pitch: 0.489, l_knee: 0.6973, l_ankle_pitch: 0.2574, l_ankle_roll: -0.1952, r_hip_yaw: 0.4767, r_hip_roll: -0.2259, r_hip_pitch: 0.3255, r_knee: 0.6455, r_ankle_pitch: 0.3694,
    r_ankle_roll: 0.2213}
- beat: 15.625
  pose: {head_pan: -0.0891, head_tilt: -0.1807, l_shoulder_pitch: 0.8034, l_shoulder_roll: 0.0884, l_elbow: 1.6027, r_shoulder_pitch: 1.4642, r_shoulder_roll: 0.1142, r_elbow: 1.025, l_hip_yaw: 0.5122,
    l_hip_roll: 0.225, l_hip_pitch: 0.5127, l_knee: 0.7053, l_ankle_pitch: 0.2559, l_ankle_roll: -0.2076, r_hip_yaw: 0.486, r_hip_roll: -0.1926, r_hip_pitch: 0.3394, r_knee: 0.6296, r_ankle_pitch: 0.353,
    r_ankle_roll: 0.2108}
- beat: 15.75
  pose: {head_pan: -0.0924, head_tilt: -0.181, l_shoulder_pitch: 0.7986, l_shoulder_roll: 0.091, l_elbow: 1.6066, r_shoulder_pitch: 1.4565, r_shoulder_roll: 0.1187, r_elbow: 1.0256, l_hip_yaw: 0.5166, l_hip_roll: 0.2512,
    l_hip_pitch: 0.5359, l_knee: 0.7088, l_ankle_pitch: 0.2504, l_ankle_roll: -0.2173, r_hip_yaw: 0.4847, r_hip_roll: -0.1663, r_hip_pitch: 0.3534, r_knee: 0.6177, r_ankle_pitch: 0.3403, r_ankle_roll: 0.2014}
- beat: 15.875
  pose: {head_pan: -0.0941, head_tilt: -0.1814, l_shoulder_pitch: 0.7918, l_shoulder_roll: 0.096, l_elbow: 1.6171, r_shoulder_pitch: 1.4561, r_shoulder_roll: 0.1291, r_elbow: 1.0232, l_hip_yaw: 0.5185,
    l_hip_roll: 0.2626, l_hip_pitch: 0.549, l_knee: 0.7096, l_ankle_pitch: 0.2464, l_ankle_roll: -0.2218, r_hip_yaw: 0.4833, r_hip_roll: -0.1547, r_hip_pitch: 0.3621, r_knee: 0.6117, r_ankle_pitch: 0.3334,
    r_ankle_roll: 0.1969}
- beat: 16
  pose: {head_pan: -0.095, head_tilt: -0.1816, l_shoulder_pitch: 0.7884, l_shoulder_roll: 0.0993, l_elbow: 1.6237, r_shoulder_pitch: 1.4565, r_shoulder_roll: 0.1351, r_elbow: 1.0224, l_hip_yaw: 0.5194,
    l_hip_roll: 0.2672, l_hip_pitch: 0.5555, l_knee: 0.7098, l_ankle_pitch: 0.2442, l_ankle_roll: -0.2237, r_hip_yaw: 0.4825, r_hip_roll: -0.1499, r_hip_pitch: 0.3666, r_knee: 0.6089, r_ankle_pitch: 0.33,
    r_ankle_roll: 0.195}
