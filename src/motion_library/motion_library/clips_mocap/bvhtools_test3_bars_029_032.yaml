# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_029_032
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 29-32, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.009, head_tilt: -0.1718, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.1364, l_elbow: 0.2941, r_shoulder_pitch: -0.021, r_shoulder_roll: -0.1594, r_elbow: 0.2721, l_hip_yaw: -0.0244,
    l_hip_roll: -0.0649, l_hip_pitch: 0.1731, l_knee: 0.6843, l_ankle_pitch: 0.4605, l_ankle_roll: 0.0467, r_hip_yaw: -0.0282, r_hip_roll: 0.0092, r_hip_pitch: 0.2955, r_knee: 0.7547, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0274}
- beat: 0.125
  pose: {head_pan: 0.0089, head_tilt: -0.1712, l_shoulder_pitch: -0.0533, l_shoulder_roll: 0.1353, l_elbow: 0.2948, r_shoulder_pitch: -0.0225, r_shoulder_roll: -0.1582, r_elbow: 0.2731, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0638, l_hip_pitch: 0.1729, l_knee: 0.6846, l_ankle_pitch: 0.4612, l_ankle_roll: 0.0464, r_hip_yaw: -0.0253, r_hip_roll: 0.0103, r_hip_pitch: 0.296, r_knee: 0.7542, r_ankle_pitch: 0.4078,
    r_ankle_roll: -0.0278}
- beat: 0.25
  pose: {head_pan: 0.0087, head_tilt: -0.1701, l_shoulder_pitch: -0.055, l_shoulder_roll: 0.1339, l_elbow: 0.2971, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1564, r_elbow: 0.275, l_hip_yaw: -0.0168,
    l_hip_roll: -0.0621, l_hip_pitch: 0.1725, l_knee: 0.6851, l_ankle_pitch: 0.4623, l_ankle_roll: 0.0458, r_hip_yaw: -0.0206, r_hip_roll: 0.012, r_hip_pitch: 0.2967, r_knee: 0.7534, r_ankle_pitch: 0.4066,
    r_ankle_roll: -0.0284}
- beat: 0.375
  pose: {head_pan: 0.0084, head_tilt: -0.1689, l_shoulder_pitch: -0.0596, l_shoulder_roll: 0.1327, l_elbow: 0.304, r_shoulder_pitch: -0.029, r_shoulder_roll: -0.1542, r_elbow: 0.2794, l_hip_yaw: -0.0096,
    l_hip_roll: -0.0595, l_hip_pitch: 0.1716, l_knee: 0.6858, l_ankle_pitch: 0.4641, l_ankle_roll: 0.0449, r_hip_yaw: -0.0133, r_hip_roll: 0.0147, r_hip_pitch: 0.2976, r_knee: 0.7524, r_ankle_pitch: 0.4048,
    r_ankle_roll: -0.0294}
- beat: 0.5
  pose: {head_pan: 0.0087, head_tilt: -0.1684, l_shoulder_pitch: -0.0657, l_shoulder_roll: 0.1318, l_elbow: 0.316, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1525, r_elbow: 0.2915, l_hip_yaw: -0.003,
    l_hip_roll: -0.0568, l_hip_pitch: 0.1704, l_knee: 0.6867, l_ankle_pitch: 0.4661, l_ankle_roll: 0.044, r_hip_yaw: -0.0068, r_hip_roll: 0.0174, r_hip_pitch: 0.2978, r_knee: 0.7514, r_ankle_pitch: 0.4034,
    r_ankle_roll: -0.0303}
- beat: 0.625
  pose: {head_pan: 0.0095, head_tilt: -0.1693, l_shoulder_pitch: -0.0676, l_shoulder_roll: 0.1322, l_elbow: 0.3278, r_shoulder_pitch: -0.0479, r_shoulder_roll: -0.1525, r_elbow: 0.3113, l_hip_yaw: 0.0001,
    l_hip_roll: -0.0541, l_hip_pitch: 0.1703, l_knee: 0.688, l_ankle_pitch: 0.4675, l_ankle_roll: 0.0431, r_hip_yaw: -0.0036, r_hip_roll: 0.0201, r_hip_pitch: 0.2975, r_knee: 0.7498, r_ankle_pitch: 0.4022,
    r_ankle_roll: -0.0313}
- beat: 0.75
  pose: {head_pan: 0.0105, head_tilt: -0.1688, l_shoulder_pitch: -0.0679, l_shoulder_roll: 0.135, l_elbow: 0.3383, r_shoulder_pitch: -0.0529, r_shoulder_roll: -0.1533, r_elbow: 0.326, l_hip_yaw: 0.0016,
    l_hip_roll: -0.052, l_hip_pitch: 0.1715, l_knee: 0.6891, l_ankle_pitch: 0.468, l_ankle_roll: 0.0423, r_hip_yaw: -0.0021, r_hip_roll: 0.0223, r_hip_pitch: 0.2979, r_knee: 0.7481, r_ankle_pitch: 0.4007,
    r_ankle_roll: -0.032}
- beat: 0.875
  pose: {head_pan: 0.011, head_tilt: -0.167, l_shoulder_pitch: -0.0676, l_shoulder_roll: 0.1375, l_elbow: 0.3442, r_shoulder_pitch: -0.0533, r_shoulder_roll: -0.1537, r_elbow: 0.3316, l_hip_yaw: 0.0025,
    l_hip_roll: -0.0505, l_hip_pitch: 0.1728, l_knee: 0.6897, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0418, r_hip_yaw: -0.0011, r_hip_roll: 0.0238, r_hip_pitch: 0.2986, r_knee: 0.7468, r_ankle_pitch: 0.3993,
    r_ankle_roll: -0.0326}
- beat: 1
  pose: {head_pan: 0.0113, head_tilt: -0.1654, l_shoulder_pitch: -0.0672, l_shoulder_roll: 0.139, l_elbow: 0.3472, r_shoulder_pitch: -0.0527, r_shoulder_roll: -0.1538, r_elbow: 0.3335, l_hip_yaw: 0.0031,
    l_hip_roll: -0.0495, l_hip_pitch: 0.1738, l_knee: 0.6901, l_ankle_pitch: 0.4681, l_ankle_roll: 0.0414, r_hip_yaw: -0.0005, r_hip_roll: 0.0247, r_hip_pitch: 0.2992, r_knee: 0.7459, r_ankle_pitch: 0.3984,
    r_ankle_roll: -0.0329}
- beat: 1.125
  pose: {head_pan: 0.0115, head_tilt: -0.1636, l_shoulder_pitch: -0.0663, l_shoulder_roll: 0.1402, l_elbow: 0.3493, r_shoulder_pitch: -0.0513, r_shoulder_roll: -0.1538, r_elbow: 0.3335, l_hip_yaw: 0.0033,
    l_hip_roll: -0.0486, l_hip_pitch: 0.1749, l_knee: 0.6905, l_ankle_pitch: 0.468, l_ankle_roll: 0.0411, r_hip_yaw: -0.0002, r_hip_roll: 0.0256, r_hip_pitch: 0.2998, r_knee: 0.745, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0332}
- beat: 1.25
  pose: {head_pan: 0.0116, head_tilt: -0.1608, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1419, l_elbow: 0.3525, r_shoulder_pitch: -0.0488, r_shoulder_roll: -0.1537, r_elbow: 0.3322, l_hip_yaw: 0.003,
    l_hip_roll: -0.0473, l_hip_pitch: 0.1767, l_knee: 0.6913, l_ankle_pitch: 0.4678, l_ankle_roll: 0.0407, r_hip_yaw: -0.0005, r_hip_roll: 0.027, r_hip_pitch: 0.3004, r_knee: 0.7435, r_ankle_pitch: 0.3963,
    r_ankle_roll: -0.0337}
- beat: 1.375
  pose: {head_pan: 0.0117, head_tilt: -0.1578, l_shoulder_pitch: -0.0617, l_shoulder_roll: 0.1431, l_elbow: 0.3561, r_shoulder_pitch: -0.0457, r_shoulder_roll: -0.1537, r_elbow: 0.3275, l_hip_yaw: 0.0001,
    l_hip_roll: -0.0458, l_hip_pitch: 0.179, l_knee: 0.6924, l_ankle_pitch: 0.4673, l_ankle_roll: 0.0402, r_hip_yaw: -0.0034, r_hip_roll: 0.0284, r_hip_pitch: 0.3003, r_knee: 0.7417, r_ankle_pitch: 0.3954,
    r_ankle_roll: -0.0341}
- beat: 1.5
  pose: {head_pan: 0.0123, head_tilt: -0.1562, l_shoulder_pitch: -0.0611, l_shoulder_roll: 0.1419, l_elbow: 0.3573, r_shoulder_pitch: -0.044, r_shoulder_roll: -0.153, r_elbow: 0.3165, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0444, l_hip_pitch: 0.1814, l_knee: 0.6943, l_ankle_pitch: 0.4669, l_ankle_roll: 0.0398, r_hip_yaw: -0.0113, r_hip_roll: 0.0299, r_hip_pitch: 0.2979, r_knee: 0.7396, r_ankle_pitch: 0.3958,
    r_ankle_roll: -0.0345}
- beat: 1.625
  pose: {head_pan: 0.013, head_tilt: -0.1572, l_shoulder_pitch: -0.0616, l_shoulder_roll: 0.1426, l_elbow: 0.357, r_shoulder_pitch: -0.042, r_shoulder_roll: -0.1516, r_elbow: 0.3011, l_hip_yaw: -0.0206,
    l_hip_roll: -0.0426, l_hip_pitch: 0.1842, l_knee: 0.697, l_ankle_pitch: 0.4664, l_ankle_roll: 0.0393, r_hip_yaw: -0.0241, r_hip_roll: 0.0316, r_hip_pitch: 0.2935, r_knee: 0.737, r_ankle_pitch: 0.397,
    r_ankle_roll: -0.0349}
- beat: 1.75
  pose: {head_pan: 0.0139, head_tilt: -0.1623, l_shoulder_pitch: -0.0635, l_shoulder_roll: 0.1464, l_elbow: 0.359, r_shoulder_pitch: -0.04, r_shoulder_roll: -0.1513, r_elbow: 0.2873, l_hip_yaw: -0.0331,
    l_hip_roll: -0.0423, l_hip_pitch: 0.185, l_knee: 0.699, l_ankle_pitch: 0.4659, l_ankle_roll: 0.0392, r_hip_yaw: -0.0367, r_hip_roll: 0.0317, r_hip_pitch: 0.2884, r_knee: 0.736, r_ankle_pitch: 0.3996,
    r_ankle_roll: -0.0349}
- beat: 1.875
  pose: {head_pan: 0.0141, head_tilt: -0.1668, l_shoulder_pitch: -0.0652, l_shoulder_roll: 0.1498, l_elbow: 0.3616, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1515, r_elbow: 0.2766, l_hip_yaw: -0.0423,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1858, l_knee: 0.7002, l_ankle_pitch: 0.4654, l_ankle_roll: 0.0392, r_hip_yaw: -0.0459, r_hip_roll: 0.0314, r_hip_pitch: 0.285, r_knee: 0.7354, r_ankle_pitch: 0.4014,
    r_ankle_roll: -0.0347}
- beat: 2
  pose: {head_pan: 0.0141, head_tilt: -0.1696, l_shoulder_pitch: -0.0661, l_shoulder_roll: 0.1521, l_elbow: 0.3635, r_shoulder_pitch: -0.035, r_shoulder_roll: -0.1517, r_elbow: 0.2695, l_hip_yaw: -0.0482,
    l_hip_roll: -0.0424, l_hip_pitch: 0.1868, l_knee: 0.7009, l_ankle_pitch: 0.4648, l_ankle_roll: 0.0392, r_hip_yaw: -0.0518, r_hip_roll: 0.0314, r_hip_pitch: 0.2832, r_knee: 0.7348, r_ankle_pitch: 0.4023,
    r_ankle_roll: -0.0347}
- beat: 2.125
  pose: {head_pan: 0.0137, head_tilt: -0.172, l_shoulder_pitch: -0.066, l_shoulder_roll: 0.1545, l_elbow: 0.3654, r_shoulder_pitch: -0.0316, r_shoulder_roll: -0.1518, r_elbow: 0.2628, l_hip_yaw: -0.0547,
    l_hip_roll: -0.042, l_hip_pitch: 0.1889, l_knee: 0.7018, l_ankle_pitch: 0.4639, l_ankle_roll: 0.0391, r_hip_yaw: -0.0583, r_hip_roll: 0.0316, r_hip_pitch: 0.282, r_knee: 0.7337, r_ankle_pitch: 0.4027,
    r_ankle_roll: -0.0347}
- beat: 2.25
  pose: {head_pan: 0.0127, head_tilt: -0.1754, l_shoulder_pitch: -0.0645, l_shoulder_roll: 0.1583, l_elbow: 0.3681, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1519, r_elbow: 0.2537, l_hip_yaw: -0.0656,
    l_hip_roll: -0.0412, l_hip_pitch: 0.1933, l_knee: 0.7032, l_ankle_pitch: 0.462, l_ankle_roll: 0.0387, r_hip_yaw: -0.0691, r_hip_roll: 0.0322, r_hip_pitch: 0.2807, r_knee: 0.7315, r_ankle_pitch: 0.4028,
    r_ankle_roll: -0.0347}
- beat: 2.375
  pose: {head_pan: 0.0113, head_tilt: -0.1786, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.1627, l_elbow: 0.3695, r_shoulder_pitch: -0.0143, r_shoulder_roll: -0.151, r_elbow: 0.2498, l_hip_yaw: -0.08,
    l_hip_roll: -0.0398, l_hip_pitch: 0.2013, l_knee: 0.7048, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0381, r_hip_yaw: -0.0833, r_hip_roll: 0.0332, r_hip_pitch: 0.281, r_knee: 0.7279, r_ankle_pitch: 0.4017,
    r_ankle_roll: -0.0349}
- beat: 2.5
  pose: {head_pan: 0.0114, head_tilt: -0.1798, l_shoulder_pitch: -0.0577, l_shoulder_roll: 0.1659, l_elbow: 0.3697, r_shoulder_pitch: -0.004, r_shoulder_roll: -0.1472, r_elbow: 0.2628, l_hip_yaw: -0.0898,
    l_hip_roll: -0.0393, l_hip_pitch: 0.2083, l_knee: 0.7051, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0378, r_hip_yaw: -0.0929, r_hip_roll: 0.0334, r_hip_pitch: 0.2833, r_knee: 0.7255, r_ankle_pitch: 0.4002,
    r_ankle_roll: -0.035}
- beat: 2.625
  pose: {head_pan: 0.0116, head_tilt: -0.1816, l_shoulder_pitch: -0.0636, l_shoulder_roll: 0.1678, l_elbow: 0.3742, r_shoulder_pitch: 0.0007, r_shoulder_roll: -0.1441, r_elbow: 0.2804, l_hip_yaw: -0.0979,
    l_hip_roll: -0.0395, l_hip_pitch: 0.2132, l_knee: 0.7048, l_ankle_pitch: 0.452, l_ankle_roll: 0.0377, r_hip_yaw: -0.1008, r_hip_roll: 0.0328, r_hip_pitch: 0.2848, r_knee: 0.7242, r_ankle_pitch: 0.3997,
    r_ankle_roll: -0.0348}
- beat: 2.75
  pose: {head_pan: 0.0111, head_tilt: -0.1844, l_shoulder_pitch: -0.0672, l_shoulder_roll: 0.1676, l_elbow: 0.3782, r_shoulder_pitch: -0.0007, r_shoulder_roll: -0.1443, r_elbow: 0.2975, l_hip_yaw: -0.1038,
    l_hip_roll: -0.04, l_hip_pitch: 0.2155, l_knee: 0.7048, l_ankle_pitch: 0.4505, l_ankle_roll: 0.0378, r_hip_yaw: -0.1066, r_hip_roll: 0.0321, r_hip_pitch: 0.2847, r_knee: 0.7237, r_ankle_pitch: 0.4001,
    r_ankle_roll: -0.0344}
- beat: 2.875
  pose: {head_pan: 0.0107, head_tilt: -0.186, l_shoulder_pitch: -0.0679, l_shoulder_roll: 0.1669, l_elbow: 0.3779, r_shoulder_pitch: -0.0026, r_shoulder_roll: -0.1453, r_elbow: 0.3094, l_hip_yaw: -0.106,
    l_hip_roll: -0.0404, l_hip_pitch: 0.2162, l_knee: 0.7047, l_ankle_pitch: 0.4499, l_ankle_roll: 0.038, r_hip_yaw: -0.1088, r_hip_roll: 0.0317, r_hip_pitch: 0.2847, r_knee: 0.7237, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0342}
- beat: 3
  pose: {head_pan: 0.0106, head_tilt: -0.1866, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.1662, l_elbow: 0.3763, r_shoulder_pitch: -0.0037, r_shoulder_roll: -0.146, r_elbow: 0.3165, l_hip_yaw: -0.1066,
    l_hip_roll: -0.0407, l_hip_pitch: 0.2163, l_knee: 0.7046, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0381, r_hip_yaw: -0.1094, r_hip_roll: 0.0314, r_hip_pitch: 0.2848, r_knee: 0.7237, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0341}
- beat: 3.125
  pose: {head_pan: 0.0105, head_tilt: -0.1869, l_shoulder_pitch: -0.0673, l_shoulder_roll: 0.1655, l_elbow: 0.3734, r_shoulder_pitch: -0.0047, r_shoulder_roll: -0.1468, r_elbow: 0.3236, l_hip_yaw: -0.1063,
    l_hip_roll: -0.0409, l_hip_pitch: 0.2163, l_knee: 0.7044, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0382, r_hip_yaw: -0.1091, r_hip_roll: 0.0312, r_hip_pitch: 0.285, r_knee: 0.7239, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.034}
- beat: 3.25
  pose: {head_pan: 0.0103, head_tilt: -0.187, l_shoulder_pitch: -0.0661, l_shoulder_roll: 0.1641, l_elbow: 0.3677, r_shoulder_pitch: -0.0067, r_shoulder_roll: -0.1484, r_elbow: 0.3356, l_hip_yaw: -0.1051,
    l_hip_roll: -0.0413, l_hip_pitch: 0.216, l_knee: 0.7041, l_ankle_pitch: 0.4496, l_ankle_roll: 0.0383, r_hip_yaw: -0.1079, r_hip_roll: 0.0309, r_hip_pitch: 0.2854, r_knee: 0.7242, r_ankle_pitch: 0.4003,
    r_ankle_roll: -0.0338}
- beat: 3.375
  pose: {head_pan: 0.0099, head_tilt: -0.1873, l_shoulder_pitch: -0.0628, l_shoulder_roll: 0.1616, l_elbow: 0.3594, r_shoulder_pitch: -0.0117, r_shoulder_roll: -0.1514, r_elbow: 0.3537, l_hip_yaw: -0.1027,
    l_hip_roll: -0.042, l_hip_pitch: 0.2149, l_knee: 0.7035, l_ankle_pitch: 0.4498, l_ankle_roll: 0.0387, r_hip_yaw: -0.1055, r_hip_roll: 0.0302, r_hip_pitch: 0.2858, r_knee: 0.725, r_ankle_pitch: 0.4004,
    r_ankle_roll: -0.0336}
- beat: 3.5
  pose: {head_pan: 0.0092, head_tilt: -0.1884, l_shoulder_pitch: -0.0573, l_shoulder_roll: 0.1571, l_elbow: 0.3539, r_shoulder_pitch: -0.0202, r_shoulder_roll: -0.1552, r_elbow: 0.3689, l_hip_yaw: -0.1006,
    l_hip_roll: -0.0437, l_hip_pitch: 0.213, l_knee: 0.7026, l_ankle_pitch: 0.45, l_ankle_roll: 0.0394, r_hip_yaw: -0.1034, r_hip_roll: 0.0286, r_hip_pitch: 0.2859, r_knee: 0.7265, r_ankle_pitch: 0.4011,
    r_ankle_roll: -0.0329}
- beat: 3.625
  pose: {head_pan: 0.0089, head_tilt: -0.1889, l_shoulder_pitch: -0.056, l_shoulder_roll: 0.1529, l_elbow: 0.3583, r_shoulder_pitch: -0.0268, r_shoulder_roll: -0.1574, r_elbow: 0.374, l_hip_yaw: -0.0989,
    l_hip_roll: -0.0459, l_hip_pitch: 0.2115, l_knee: 0.7011, l_ankle_pitch: 0.4497, l_ankle_roll: 0.0403, r_hip_yaw: -0.1018, r_hip_roll: 0.0264, r_hip_pitch: 0.2865, r_knee: 0.7283, r_ankle_pitch: 0.4019,
    r_ankle_roll: -0.0321}
- beat: 3.75
  pose: {head_pan: 0.0087, head_tilt: -0.1892, l_shoulder_pitch: -0.0579, l_shoulder_roll: 0.1512, l_elbow: 0.3676, r_shoulder_pitch: -0.0304, r_shoulder_roll: -0.1577, r_elbow: 0.3735, l_hip_yaw: -0.0968,
    l_hip_roll: -0.048, l_hip_pitch: 0.2102, l_knee: 0.6996, l_ankle_pitch: 0.4494, l_ankle_roll: 0.041, r_hip_yaw: -0.0997, r_hip_roll: 0.0244, r_hip_pitch: 0.2875, r_knee: 0.73, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0314}
- beat: 3.875
  pose: {head_pan: 0.0088, head_tilt: -0.1893, l_shoulder_pitch: -0.0584, l_shoulder_roll: 0.1507, l_elbow: 0.3717, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1576, r_elbow: 0.3717, l_hip_yaw: -0.0947,
    l_hip_roll: -0.0494, l_hip_pitch: 0.2092, l_knee: 0.6984, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0415, r_hip_yaw: -0.0976, r_hip_roll: 0.023, r_hip_pitch: 0.2884, r_knee: 0.7313, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.031}
- beat: 4
  pose: {head_pan: 0.0089, head_tilt: -0.1893, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.1505, l_elbow: 0.3729, r_shoulder_pitch: -0.0321, r_shoulder_roll: -0.1574, r_elbow: 0.3702, l_hip_yaw: -0.0931,
    l_hip_roll: -0.0503, l_hip_pitch: 0.2085, l_knee: 0.6977, l_ankle_pitch: 0.4491, l_ankle_roll: 0.0418, r_hip_yaw: -0.096, r_hip_roll: 0.0222, r_hip_pitch: 0.289, r_knee: 0.7321, r_ankle_pitch: 0.403,
    r_ankle_roll: -0.0308}
- beat: 4.125
  pose: {head_pan: 0.0091, head_tilt: -0.1893, l_shoulder_pitch: -0.0575, l_shoulder_roll: 0.1505, l_elbow: 0.3725, r_shoulder_pitch: -0.0317, r_shoulder_roll: -0.1571, r_elbow: 0.3678, l_hip_yaw: -0.0913,
    l_hip_roll: -0.0512, l_hip_pitch: 0.2078, l_knee: 0.6969, l_ankle_pitch: 0.449, l_ankle_roll: 0.0421, r_hip_yaw: -0.0942, r_hip_roll: 0.0214, r_hip_pitch: 0.2898, r_knee: 0.7329, r_ankle_pitch: 0.4031,
    r_ankle_roll: -0.0306}
- beat: 4.25
  pose: {head_pan: 0.0095, head_tilt: -0.1897, l_shoulder_pitch: -0.0555, l_shoulder_roll: 0.1507, l_elbow: 0.3706, r_shoulder_pitch: -0.03, r_shoulder_roll: -0.1563, r_elbow: 0.3627, l_hip_yaw: -0.0882,
    l_hip_roll: -0.0528, l_hip_pitch: 0.2066, l_knee: 0.6956, l_ankle_pitch: 0.4489, l_ankle_roll: 0.0426, r_hip_yaw: -0.0912, r_hip_roll: 0.0199, r_hip_pitch: 0.291, r_knee: 0.7344, r_ankle_pitch: 0.4033,
    r_ankle_roll: -0.0302}
- beat: 4.375
  pose: {head_pan: 0.0105, head_tilt: -0.1914, l_shoulder_pitch: -0.0513, l_shoulder_roll: 0.1518, l_elbow: 0.3655, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.1549, r_elbow: 0.3519, l_hip_yaw: -0.0841,
    l_hip_roll: -0.0554, l_hip_pitch: 0.2046, l_knee: 0.6935, l_ankle_pitch: 0.4485, l_ankle_roll: 0.0433, r_hip_yaw: -0.087, r_hip_roll: 0.0174, r_hip_pitch: 0.2927, r_knee: 0.7369, r_ankle_pitch: 0.4039,
    r_ankle_roll: -0.0295}
- beat: 4.5
  pose: {head_pan: 0.012, head_tilt: -0.1945, l_shoulder_pitch: -0.0482, l_shoulder_roll: 0.1536, l_elbow: 0.3614, r_shoulder_pitch: -0.0188, r_shoulder_roll: -0.1551, r_elbow: 0.3406, l_hip_yaw: -0.0806,
    l_hip_roll: -0.0593, l_hip_pitch: 0.2023, l_knee: 0.6907, l_ankle_pitch: 0.4476, l_ankle_roll: 0.0445, r_hip_yaw: -0.0836, r_hip_roll: 0.0136, r_hip_pitch: 0.2946, r_knee: 0.7403, r_ankle_pitch: 0.405,
    r_ankle_roll: -0.0284}
- beat: 4.625
  pose: {head_pan: 0.0134, head_tilt: -0.1947, l_shoulder_pitch: -0.0594, l_shoulder_roll: 0.1546, l_elbow: 0.3812, r_shoulder_pitch: -0.0176, r_shoulder_roll: -0.1582, r_elbow: 0.3394, l_hip_yaw: -0.0774,
    l_hip_roll: -0.0639, l_hip_pitch: 0.2006, l_knee: 0.6872, l_ankle_pitch: 0.4463, l_ankle_roll: 0.0461, r_hip_yaw: -0.0804, r_hip_roll: 0.009, r_hip_pitch: 0.2976, r_knee: 0.744, r_ankle_pitch: 0.4062,
    r_ankle_roll: -0.027}
- beat: 4.75
  pose: {head_pan: 0.0151, head_tilt: -0.1931, l_shoulder_pitch: -0.0757, l_shoulder_roll: 0.1533, l_elbow: 0.4102, r_shoulder_pitch: -0.0215, r_shoulder_roll: -0.1622, r_elbow: 0.3483, l_hip_yaw: -0.0741,
    l_hip_roll: -0.0682, l_hip_pitch: 0.1992, l_knee: 0.6839, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0476, r_hip_yaw: -0.077, r_hip_roll: 0.0048, r_hip_pitch: 0.3005, r_knee: 0.7473, r_ankle_pitch: 0.4073,
    r_ankle_roll: -0.0255}
- beat: 4.875
  pose: {head_pan: 0.0165, head_tilt: -0.192, l_shoulder_pitch: -0.0836, l_shoulder_roll: 0.1509, l_elbow: 0.4239, r_shoulder_pitch: -0.0257, r_shoulder_roll: -0.1653, r_elbow: 0.3569, l_hip_yaw: -0.0716,
    l_hip_roll: -0.0713, l_hip_pitch: 0.198, l_knee: 0.6817, l_ankle_pitch: 0.4444, l_ankle_roll: 0.0486, r_hip_yaw: -0.0745, r_hip_roll: 0.0018, r_hip_pitch: 0.3024, r_knee: 0.7497, r_ankle_pitch: 0.4081,
    r_ankle_roll: -0.0245}
- beat: 5
  pose: {head_pan: 0.0174, head_tilt: -0.1914, l_shoulder_pitch: -0.0866, l_shoulder_roll: 0.1489, l_elbow: 0.4289, r_shoulder_pitch: -0.0284, r_shoulder_roll: -0.1672, r_elbow: 0.362, l_hip_yaw: -0.0701,
    l_hip_roll: -0.0731, l_hip_pitch: 0.1972, l_knee: 0.6803, l_ankle_pitch: 0.444, l_ankle_roll: 0.0493, r_hip_yaw: -0.0729, r_hip_roll: -0.0001, r_hip_pitch: 0.3035, r_knee: 0.7512, r_ankle_pitch: 0.4086,
    r_ankle_roll: -0.0238}
- beat: 5.125
  pose: {head_pan: 0.0183, head_tilt: -0.191, l_shoulder_pitch: -0.0881, l_shoulder_roll: 0.1469, l_elbow: 0.431, r_shoulder_pitch: -0.0303, r_shoulder_roll: -0.1691, r_elbow: 0.3655, l_hip_yaw: -0.0686,
    l_hip_roll: -0.075, l_hip_pitch: 0.1963, l_knee: 0.679, l_ankle_pitch: 0.4436, l_ankle_roll: 0.05, r_hip_yaw: -0.0714, r_hip_roll: -0.0019, r_hip_pitch: 0.3045, r_knee: 0.7528, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.0231}
- beat: 5.25
  pose: {head_pan: 0.0196, head_tilt: -0.1908, l_shoulder_pitch: -0.0895, l_shoulder_roll: 0.144, l_elbow: 0.4327, r_shoulder_pitch: -0.0323, r_shoulder_roll: -0.172, r_elbow: 0.3684, l_hip_yaw: -0.0662,
    l_hip_roll: -0.0782, l_hip_pitch: 0.1946, l_knee: 0.6769, l_ankle_pitch: 0.443, l_ankle_roll: 0.0511, r_hip_yaw: -0.0691, r_hip_roll: -0.005, r_hip_pitch: 0.306, r_knee: 0.7554, r_ankle_pitch: 0.4102,
    r_ankle_roll: -0.022}
- beat: 5.375
  pose: {head_pan: 0.0209, head_tilt: -0.1921, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.1425, l_elbow: 0.4334, r_shoulder_pitch: -0.0319, r_shoulder_roll: -0.1753, r_elbow: 0.3642, l_hip_yaw: -0.0632,
    l_hip_roll: -0.0825, l_hip_pitch: 0.1916, l_knee: 0.6742, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0526, r_hip_yaw: -0.0661, r_hip_roll: -0.0094, r_hip_pitch: 0.3072, r_knee: 0.7593, r_ankle_pitch: 0.4121,
    r_ankle_roll: -0.0206}
- beat: 5.5
  pose: {head_pan: 0.0221, head_tilt: -0.1983, l_shoulder_pitch: -0.0887, l_shoulder_roll: 0.1466, l_elbow: 0.431, r_shoulder_pitch: -0.03, r_shoulder_roll: -0.1789, r_elbow: 0.3547, l_hip_yaw: -0.0604,
    l_hip_roll: -0.0866, l_hip_pitch: 0.1876, l_knee: 0.672, l_ankle_pitch: 0.4425, l_ankle_roll: 0.0539, r_hip_yaw: -0.0635, r_hip_roll: -0.0134, r_hip_pitch: 0.3072, r_knee: 0.7634, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0193}
- beat: 5.625
  pose: {head_pan: 0.0235, head_tilt: -0.2074, l_shoulder_pitch: -0.0859, l_shoulder_roll: 0.1509, l_elbow: 0.4239, r_shoulder_pitch: -0.0287, r_shoulder_roll: -0.1832, r_elbow: 0.3533, l_hip_yaw: -0.0557,
    l_hip_roll: -0.0892, l_hip_pitch: 0.1832, l_knee: 0.6706, l_ankle_pitch: 0.4434, l_ankle_roll: 0.0547, r_hip_yaw: -0.0589, r_hip_roll: -0.016, r_hip_pitch: 0.3067, r_knee: 0.7667, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.0186}
- beat: 5.75
  pose: {head_pan: 0.024, head_tilt: -0.2134, l_shoulder_pitch: -0.0836, l_shoulder_roll: 0.1522, l_elbow: 0.4169, r_shoulder_pitch: -0.0261, r_shoulder_roll: -0.1861, r_elbow: 0.3505, l_hip_yaw: -0.0511,
    l_hip_roll: -0.09, l_hip_pitch: 0.1806, l_knee: 0.6701, l_ankle_pitch: 0.4444, l_ankle_roll: 0.055, r_hip_yaw: -0.0544, r_hip_roll: -0.0167, r_hip_pitch: 0.3067, r_knee: 0.7683, r_ankle_pitch: 0.4166,
    r_ankle_roll: -0.0184}
- beat: 5.875
  pose: {head_pan: 0.024, head_tilt: -0.216, l_shoulder_pitch: -0.0817, l_shoulder_roll: 0.153, l_elbow: 0.4132, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.1877, r_elbow: 0.3465, l_hip_yaw: -0.0483,
    l_hip_roll: -0.0901, l_hip_pitch: 0.1795, l_knee: 0.6699, l_ankle_pitch: 0.4449, l_ankle_roll: 0.055, r_hip_yaw: -0.0517, r_hip_roll: -0.0167, r_hip_pitch: 0.307, r_knee: 0.7688, r_ankle_pitch: 0.4165,
    r_ankle_roll: -0.0184}
- beat: 6
  pose: {head_pan: 0.0239, head_tilt: -0.2171, l_shoulder_pitch: -0.0803, l_shoulder_roll: 0.1536, l_elbow: 0.4116, r_shoulder_pitch: -0.0226, r_shoulder_roll: -0.1885, r_elbow: 0.3436, l_hip_yaw: -0.0467,
    l_hip_roll: -0.0901, l_hip_pitch: 0.1792, l_knee: 0.6698, l_ankle_pitch: 0.4451, l_ankle_roll: 0.055, r_hip_yaw: -0.0501, r_hip_roll: -0.0168, r_hip_pitch: 0.3074, r_knee: 0.769, r_ankle_pitch: 0.4163,
    r_ankle_roll: -0.0184}
- beat: 6.125
  pose: {head_pan: 0.024, head_tilt: -0.2177, l_shoulder_pitch: -0.0787, l_shoulder_roll: 0.1544, l_elbow: 0.4106, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.1891, r_elbow: 0.3406, l_hip_yaw: -0.0451,
    l_hip_roll: -0.0904, l_hip_pitch: 0.1789, l_knee: 0.6694, l_ankle_pitch: 0.4451, l_ankle_roll: 0.0551, r_hip_yaw: -0.0484, r_hip_roll: -0.017, r_hip_pitch: 0.3081, r_knee: 0.7694, r_ankle_pitch: 0.4161,
    r_ankle_roll: -0.0184}
- beat: 6.25
  pose: {head_pan: 0.0244, head_tilt: -0.218, l_shoulder_pitch: -0.0759, l_shoulder_roll: 0.1555, l_elbow: 0.4092, r_shoulder_pitch: -0.019, r_shoulder_roll: -0.1896, r_elbow: 0.3352, l_hip_yaw: -0.0421,
    l_hip_roll: -0.0911, l_hip_pitch: 0.1787, l_knee: 0.6685, l_ankle_pitch: 0.4448, l_ankle_roll: 0.0553, r_hip_yaw: -0.0454, r_hip_roll: -0.0176, r_hip_pitch: 0.3097, r_knee: 0.7701, r_ankle_pitch: 0.4156,
    r_ankle_roll: -0.0182}
- beat: 6.375
  pose: {head_pan: 0.0255, head_tilt: -0.2169, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.1561, l_elbow: 0.4068, r_shoulder_pitch: -0.0149, r_shoulder_roll: -0.1887, r_elbow: 0.3258, l_hip_yaw: -0.0368,
    l_hip_roll: -0.0929, l_hip_pitch: 0.1787, l_knee: 0.6666, l_ankle_pitch: 0.4441, l_ankle_roll: 0.0558, r_hip_yaw: -0.0401, r_hip_roll: -0.0194, r_hip_pitch: 0.3134, r_knee: 0.7717, r_ankle_pitch: 0.4147,
    r_ankle_roll: -0.0178}
- beat: 6.5
  pose: {head_pan: 0.0266, head_tilt: -0.2159, l_shoulder_pitch: -0.0718, l_shoulder_roll: 0.1566, l_elbow: 0.4096, r_shoulder_pitch: -0.0108, r_shoulder_roll: -0.1866, r_elbow: 0.3143, l_hip_yaw: -0.0309,
    l_hip_roll: -0.0949, l_hip_pitch: 0.1781, l_knee: 0.6644, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0563, r_hip_yaw: -0.034, r_hip_roll: -0.0213, r_hip_pitch: 0.3169, r_knee: 0.7737, r_ankle_pitch: 0.4142,
    r_ankle_roll: -0.0173}
- beat: 6.625
  pose: {head_pan: 0.0266, head_tilt: -0.2175, l_shoulder_pitch: -0.0776, l_shoulder_roll: 0.1594, l_elbow: 0.4237, r_shoulder_pitch: -0.0102, r_shoulder_roll: -0.188, r_elbow: 0.3097, l_hip_yaw: -0.0286,
    l_hip_roll: -0.0962, l_hip_pitch: 0.1771, l_knee: 0.6634, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0567, r_hip_yaw: -0.0317, r_hip_roll: -0.0226, r_hip_pitch: 0.3179, r_knee: 0.7751, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0169}
- beat: 6.75
  pose: {head_pan: 0.0272, head_tilt: -0.2181, l_shoulder_pitch: -0.0816, l_shoulder_roll: 0.161, l_elbow: 0.4295, r_shoulder_pitch: -0.01, r_shoulder_roll: -0.1913, r_elbow: 0.31, l_hip_yaw: -0.028, l_hip_roll: -0.0978,
    l_hip_pitch: 0.1771, l_knee: 0.6622, l_ankle_pitch: 0.4428, l_ankle_roll: 0.0573, r_hip_yaw: -0.0311, r_hip_roll: -0.0243, r_hip_pitch: 0.3193, r_knee: 0.7763, r_ankle_pitch: 0.4148, r_ankle_roll: -0.0163}
- beat: 6.875
  pose: {head_pan: 0.0281, head_tilt: -0.2179, l_shoulder_pitch: -0.0825, l_shoulder_roll: 0.1612, l_elbow: 0.4273, r_shoulder_pitch: -0.0087, r_shoulder_roll: -0.1935, r_elbow: 0.3091, l_hip_yaw: -0.0274,
    l_hip_roll: -0.0993, l_hip_pitch: 0.1774, l_knee: 0.6611, l_ankle_pitch: 0.442, l_ankle_roll: 0.0577, r_hip_yaw: -0.0304, r_hip_roll: -0.0258, r_hip_pitch: 0.3208, r_knee: 0.7773, r_ankle_pitch: 0.4149,
    r_ankle_roll: -0.0158}
- beat: 7
  pose: {head_pan: 0.0287, head_tilt: -0.2177, l_shoulder_pitch: -0.0824, l_shoulder_roll: 0.1612, l_elbow: 0.4244, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.1946, r_elbow: 0.3078, l_hip_yaw: -0.0269,
    l_hip_roll: -0.1002, l_hip_pitch: 0.1775, l_knee: 0.6604, l_ankle_pitch: 0.4416, l_ankle_roll: 0.0581, r_hip_yaw: -0.03, r_hip_roll: -0.0267, r_hip_pitch: 0.3218, r_knee: 0.7779, r_ankle_pitch: 0.415,
    r_ankle_roll: -0.0155}
- beat: 7.125
  pose: {head_pan: 0.0295, head_tilt: -0.2175, l_shoulder_pitch: -0.0816, l_shoulder_roll: 0.1611, l_elbow: 0.4209, r_shoulder_pitch: -0.0056, r_shoulder_roll: -0.1955, r_elbow: 0.3054, l_hip_yaw: -0.0267,
    l_hip_roll: -0.1011, l_hip_pitch: 0.1777, l_knee: 0.6598, l_ankle_pitch: 0.4411, l_ankle_roll: 0.0584, r_hip_yaw: -0.0297, r_hip_roll: -0.0277, r_hip_pitch: 0.3226, r_knee: 0.7785, r_ankle_pitch: 0.4151,
    r_ankle_roll: -0.0152}
- beat: 7.25
  pose: {head_pan: 0.0309, head_tilt: -0.2171, l_shoulder_pitch: -0.0801, l_shoulder_roll: 0.161, l_elbow: 0.4159, r_shoulder_pitch: -0.0028, r_shoulder_roll: -0.197, r_elbow: 0.3013, l_hip_yaw: -0.0268,
    l_hip_roll: -0.1025, l_hip_pitch: 0.1778, l_knee: 0.6589, l_ankle_pitch: 0.4404, l_ankle_roll: 0.0588, r_hip_yaw: -0.0298, r_hip_roll: -0.0291, r_hip_pitch: 0.3236, r_knee: 0.7794, r_ankle_pitch: 0.4153,
    r_ankle_roll: -0.0147}
- beat: 7.375
  pose: {head_pan: 0.0331, head_tilt: -0.2165, l_shoulder_pitch: -0.0792, l_shoulder_roll: 0.1619, l_elbow: 0.4144, r_shoulder_pitch: -0.0005, r_shoulder_roll: -0.1995, r_elbow: 0.2976, l_hip_yaw: -0.0289,
    l_hip_roll: -0.1043, l_hip_pitch: 0.1779, l_knee: 0.6581, l_ankle_pitch: 0.4395, l_ankle_roll: 0.0594, r_hip_yaw: -0.0319, r_hip_roll: -0.0309, r_hip_pitch: 0.3239, r_knee: 0.7805, r_ankle_pitch: 0.4162,
    r_ankle_roll: -0.014}
- beat: 7.5
  pose: {head_pan: 0.0365, head_tilt: -0.2146, l_shoulder_pitch: -0.085, l_shoulder_roll: 0.1644, l_elbow: 0.4272, r_shoulder_pitch: 0.0004, r_shoulder_roll: -0.2025, r_elbow: 0.2991, l_hip_yaw: -0.0347,
    l_hip_roll: -0.1065, l_hip_pitch: 0.1781, l_knee: 0.6574, l_ankle_pitch: 0.4383, l_ankle_roll: 0.0602, r_hip_yaw: -0.0377, r_hip_roll: -0.0332, r_hip_pitch: 0.3229, r_knee: 0.7818, r_ankle_pitch: 0.4181,
    r_ankle_roll: -0.0132}
- beat: 7.625
  pose: {head_pan: 0.0407, head_tilt: -0.209, l_shoulder_pitch: -0.0937, l_shoulder_roll: 0.1655, l_elbow: 0.4458, r_shoulder_pitch: 0.0096, r_shoulder_roll: -0.2019, r_elbow: 0.2911, l_hip_yaw: -0.041,
    l_hip_roll: -0.109, l_hip_pitch: 0.1799, l_knee: 0.6562, l_ankle_pitch: 0.4361, l_ankle_roll: 0.0609, r_hip_yaw: -0.044, r_hip_roll: -0.0359, r_hip_pitch: 0.3234, r_knee: 0.7828, r_ankle_pitch: 0.4193,
    r_ankle_roll: -0.0122}
- beat: 7.75
  pose: {head_pan: 0.0441, head_tilt: -0.2015, l_shoulder_pitch: -0.1028, l_shoulder_roll: 0.165, l_elbow: 0.4597, r_shoulder_pitch: 0.0215, r_shoulder_roll: -0.2006, r_elbow: 0.2791, l_hip_yaw: -0.0475,
    l_hip_roll: -0.1105, l_hip_pitch: 0.1828, l_knee: 0.6555, l_ankle_pitch: 0.4338, l_ankle_roll: 0.0614, r_hip_yaw: -0.0504, r_hip_roll: -0.0376, r_hip_pitch: 0.3244, r_knee: 0.7827, r_ankle_pitch: 0.4197,
    r_ankle_roll: -0.0116}
- beat: 7.875
  pose: {head_pan: 0.046, head_tilt: -0.1961, l_shoulder_pitch: -0.1085, l_shoulder_roll: 0.1639, l_elbow: 0.4662, r_shoulder_pitch: 0.0284, r_shoulder_roll: -0.2002, r_elbow: 0.2738, l_hip_yaw: -0.0531,
    l_hip_roll: -0.111, l_hip_pitch: 0.1852, l_knee: 0.6554, l_ankle_pitch: 0.4323, l_ankle_roll: 0.0616, r_hip_yaw: -0.0559, r_hip_roll: -0.0382, r_hip_pitch: 0.3246, r_knee: 0.7821, r_ankle_pitch: 0.4199,
    r_ankle_roll: -0.0113}
- beat: 8
  pose: {head_pan: 0.047, head_tilt: -0.193, l_shoulder_pitch: -0.1115, l_shoulder_roll: 0.1631, l_elbow: 0.4688, r_shoulder_pitch: 0.0316, r_shoulder_roll: -0.2, r_elbow: 0.2725, l_hip_yaw: -0.0569, l_hip_roll: -0.1111,
    l_hip_pitch: 0.1867, l_knee: 0.6555, l_ankle_pitch: 0.4315, l_ankle_roll: 0.0616, r_hip_yaw: -0.0596, r_hip_roll: -0.0384, r_hip_pitch: 0.3244, r_knee: 0.7816, r_ankle_pitch: 0.4201, r_ankle_roll: -0.0112}
- beat: 8.125
  pose: {head_pan: 0.0477, head_tilt: -0.1906, l_shoulder_pitch: -0.1135, l_shoulder_roll: 0.1623, l_elbow: 0.469, r_shoulder_pitch: 0.0329, r_shoulder_roll: -0.1996, r_elbow: 0.2743, l_hip_yaw: -0.0612,
    l_hip_roll: -0.111, l_hip_pitch: 0.1881, l_knee: 0.6558, l_ankle_pitch: 0.4307, l_ankle_roll: 0.0616, r_hip_yaw: -0.0639, r_hip_roll: -0.0384, r_hip_pitch: 0.3238, r_knee: 0.7809, r_ankle_pitch: 0.4203,
    r_ankle_roll: -0.0111}
- beat: 8.25
  pose: {head_pan: 0.0484, head_tilt: -0.1875, l_shoulder_pitch: -0.1156, l_shoulder_roll: 0.1615, l_elbow: 0.4667, r_shoulder_pitch: 0.0325, r_shoulder_roll: -0.1983, r_elbow: 0.2807, l_hip_yaw: -0.0694,
    l_hip_roll: -0.1105, l_hip_pitch: 0.1905, l_knee: 0.6566, l_ankle_pitch: 0.4296, l_ankle_roll: 0.0614, r_hip_yaw: -0.0721, r_hip_roll: -0.0381, r_hip_pitch: 0.3222, r_knee: 0.7795, r_ankle_pitch: 0.421,
    r_ankle_roll: -0.0111}
- beat: 8.375
  pose: {head_pan: 0.048, head_tilt: -0.1856, l_shoulder_pitch: -0.1156, l_shoulder_roll: 0.1633, l_elbow: 0.4562, r_shoulder_pitch: 0.0268, r_shoulder_roll: -0.1946, r_elbow: 0.2945, l_hip_yaw: -0.086,
    l_hip_roll: -0.1092, l_hip_pitch: 0.1941, l_knee: 0.6588, l_ankle_pitch: 0.428, l_ankle_roll: 0.0609, r_hip_yaw: -0.0887, r_hip_roll: -0.0373, r_hip_pitch: 0.3175, r_knee: 0.7768, r_ankle_pitch: 0.4228,
    r_ankle_roll: -0.0111}
- beat: 8.5
  pose: {head_pan: 0.0459, head_tilt: -0.1849, l_shoulder_pitch: -0.1098, l_shoulder_roll: 0.1694, l_elbow: 0.4426, r_shoulder_pitch: 0.0246, r_shoulder_roll: -0.1896, r_elbow: 0.2982, l_hip_yaw: -0.111,
    l_hip_roll: -0.1077, l_hip_pitch: 0.1987, l_knee: 0.6621, l_ankle_pitch: 0.4257, l_ankle_roll: 0.06, r_hip_yaw: -0.1136, r_hip_roll: -0.0366, r_hip_pitch: 0.3097, r_knee: 0.7733, r_ankle_pitch: 0.426,
    r_ankle_roll: -0.0111}
- beat: 8.625
  pose: {head_pan: 0.0464, head_tilt: -0.1823, l_shoulder_pitch: -0.106, l_shoulder_roll: 0.1701, l_elbow: 0.4501, r_shoulder_pitch: 0.031, r_shoulder_roll: -0.187, r_elbow: 0.2998, l_hip_yaw: -0.1251,
    l_hip_roll: -0.1076, l_hip_pitch: 0.2018, l_knee: 0.6634, l_ankle_pitch: 0.4236, l_ankle_roll: 0.0598, r_hip_yaw: -0.1277, r_hip_roll: -0.0371, r_hip_pitch: 0.3064, r_knee: 0.7717, r_ankle_pitch: 0.4275,
    r_ankle_roll: -0.0107}
- beat: 8.75
  pose: {head_pan: 0.048, head_tilt: -0.1801, l_shoulder_pitch: -0.1058, l_shoulder_roll: 0.1664, l_elbow: 0.4621, r_shoulder_pitch: 0.0334, r_shoulder_roll: -0.1874, r_elbow: 0.311, l_hip_yaw: -0.1293,
    l_hip_roll: -0.1083, l_hip_pitch: 0.2026, l_knee: 0.6635, l_ankle_pitch: 0.4227, l_ankle_roll: 0.0601, r_hip_yaw: -0.132, r_hip_roll: -0.038, r_hip_pitch: 0.3057, r_knee: 0.7718, r_ankle_pitch: 0.4281,
    r_ankle_roll: -0.0102}
- beat: 8.875
  pose: {head_pan: 0.0486, head_tilt: -0.1794, l_shoulder_pitch: -0.1046, l_shoulder_roll: 0.1634, l_elbow: 0.4625, r_shoulder_pitch: 0.0328, r_shoulder_roll: -0.1877, r_elbow: 0.3192, l_hip_yaw: -0.1322,
    l_hip_roll: -0.1087, l_hip_pitch: 0.2026, l_knee: 0.6637, l_ankle_pitch: 0.4224, l_ankle_roll: 0.0603, r_hip_yaw: -0.1349, r_hip_roll: -0.0386, r_hip_pitch: 0.3046, r_knee: 0.7718, r_ankle_pitch: 0.4288,
    r_ankle_roll: -0.0099}
- beat: 9
  pose: {head_pan: 0.0487, head_tilt: -0.1793, l_shoulder_pitch: -0.1031, l_shoulder_roll: 0.1615, l_elbow: 0.4593, r_shoulder_pitch: 0.0319, r_shoulder_roll: -0.1877, r_elbow: 0.3235, l_hip_yaw: -0.1344,
    l_hip_roll: -0.1088, l_hip_pitch: 0.2026, l_knee: 0.6641, l_ankle_pitch: 0.4223, l_ankle_roll: 0.0603, r_hip_yaw: -0.1371, r_hip_roll: -0.0388, r_hip_pitch: 0.3036, r_knee: 0.7717, r_ankle_pitch: 0.4293,
    r_ankle_roll: -0.0098}
- beat: 9.125
  pose: {head_pan: 0.0486, head_tilt: -0.1796, l_shoulder_pitch: -0.1011, l_shoulder_roll: 0.1599, l_elbow: 0.4532, r_shoulder_pitch: 0.0309, r_shoulder_roll: -0.1873, r_elbow: 0.3265, l_hip_yaw: -0.137,
    l_hip_roll: -0.1089, l_hip_pitch: 0.2027, l_knee: 0.6645, l_ankle_pitch: 0.4223, l_ankle_roll: 0.0603, r_hip_yaw: -0.1398, r_hip_roll: -0.039, r_hip_pitch: 0.3023, r_knee: 0.7715, r_ankle_pitch: 0.4298,
    r_ankle_roll: -0.0096}
- beat: 9.25
  pose: {head_pan: 0.0482, head_tilt: -0.1802, l_shoulder_pitch: -0.0977, l_shoulder_roll: 0.1575, l_elbow: 0.4424, r_shoulder_pitch: 0.0293, r_shoulder_roll: -0.1862, r_elbow: 0.3301, l_hip_yaw: -0.1415,
    l_hip_roll: -0.1089, l_hip_pitch: 0.2027, l_knee: 0.6652, l_ankle_pitch: 0.4222, l_ankle_roll: 0.0603, r_hip_yaw: -0.1443, r_hip_roll: -0.0392, r_hip_pitch: 0.3003, r_knee: 0.7712, r_ankle_pitch: 0.4308,
    r_ankle_roll: -0.0094}
- beat: 9.375
  pose: {head_pan: 0.0476, head_tilt: -0.1813, l_shoulder_pitch: -0.0944, l_shoulder_roll: 0.1552, l_elbow: 0.4314, r_shoulder_pitch: 0.0276, r_shoulder_roll: -0.1848, r_elbow: 0.333, l_hip_yaw: -0.1476,
    l_hip_roll: -0.1088, l_hip_pitch: 0.203, l_knee: 0.6661, l_ankle_pitch: 0.422, l_ankle_roll: 0.0603, r_hip_yaw: -0.1504, r_hip_roll: -0.0395, r_hip_pitch: 0.2976, r_knee: 0.7706, r_ankle_pitch: 0.4321,
    r_ankle_roll: -0.0091}
- beat: 9.5
  pose: {head_pan: 0.0473, head_tilt: -0.1822, l_shoulder_pitch: -0.0952, l_shoulder_roll: 0.1544, l_elbow: 0.4296, r_shoulder_pitch: 0.0268, r_shoulder_roll: -0.1859, r_elbow: 0.3341, l_hip_yaw: -0.1529,
    l_hip_roll: -0.109, l_hip_pitch: 0.2035, l_knee: 0.6667, l_ankle_pitch: 0.4216, l_ankle_roll: 0.0603, r_hip_yaw: -0.1558, r_hip_roll: -0.0399, r_hip_pitch: 0.2957, r_knee: 0.7702, r_ankle_pitch: 0.4331,
    r_ankle_roll: -0.0088}
- beat: 9.625
  pose: {head_pan: 0.0463, head_tilt: -0.1835, l_shoulder_pitch: -0.0955, l_shoulder_roll: 0.1531, l_elbow: 0.4244, r_shoulder_pitch: 0.0267, r_shoulder_roll: -0.1877, r_elbow: 0.3323, l_hip_yaw: -0.1574,
    l_hip_roll: -0.1087, l_hip_pitch: 0.2041, l_knee: 0.6676, l_ankle_pitch: 0.4214, l_ankle_roll: 0.0602, r_hip_yaw: -0.1603, r_hip_roll: -0.0399, r_hip_pitch: 0.2939, r_knee: 0.7695, r_ankle_pitch: 0.4338,
    r_ankle_roll: -0.0086}
- beat: 9.75
  pose: {head_pan: 0.0449, head_tilt: -0.1851, l_shoulder_pitch: -0.0958, l_shoulder_roll: 0.1512, l_elbow: 0.4241, r_shoulder_pitch: 0.0252, r_shoulder_roll: -0.1867, r_elbow: 0.3281, l_hip_yaw: -0.1589,
    l_hip_roll: -0.1082, l_hip_pitch: 0.2043, l_knee: 0.6681, l_ankle_pitch: 0.4216, l_ankle_roll: 0.0601, r_hip_yaw: -0.1618, r_hip_roll: -0.0394, r_hip_pitch: 0.293, r_knee: 0.7689, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.0087}
- beat: 9.875
  pose: {head_pan: 0.0441, head_tilt: -0.1865, l_shoulder_pitch: -0.0973, l_shoulder_roll: 0.1503, l_elbow: 0.4259, r_shoulder_pitch: 0.0221, r_shoulder_roll: -0.1846, r_elbow: 0.324, l_hip_yaw: -0.1583,
    l_hip_roll: -0.1078, l_hip_pitch: 0.204, l_knee: 0.6683, l_ankle_pitch: 0.422, l_ankle_roll: 0.06, r_hip_yaw: -0.1612, r_hip_roll: -0.039, r_hip_pitch: 0.2928, r_knee: 0.7687, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.0089}
- beat: 10
  pose: {head_pan: 0.0436, head_tilt: -0.1874, l_shoulder_pitch: -0.0988, l_shoulder_roll: 0.15, l_elbow: 0.4271, r_shoulder_pitch: 0.0194, r_shoulder_roll: -0.1829, r_elbow: 0.3211, l_hip_yaw: -0.1575,
    l_hip_roll: -0.1075, l_hip_pitch: 0.2037, l_knee: 0.6684, l_ankle_pitch: 0.4224, l_ankle_roll: 0.0599, r_hip_yaw: -0.1605, r_hip_roll: -0.0387, r_hip_pitch: 0.2926, r_knee: 0.7687, r_ankle_pitch: 0.4339,
    r_ankle_roll: -0.009}
- beat: 10.125
  pose: {head_pan: 0.0432, head_tilt: -0.1887, l_shoulder_pitch: -0.1008, l_shoulder_roll: 0.1506, l_elbow: 0.4276, r_shoulder_pitch: 0.0162, r_shoulder_roll: -0.1811, r_elbow: 0.3177, l_hip_yaw: -0.1562,
    l_hip_roll: -0.1072, l_hip_pitch: 0.2029, l_knee: 0.6685, l_ankle_pitch: 0.423, l_ankle_roll: 0.0598, r_hip_yaw: -0.1592, r_hip_roll: -0.0383, r_hip_pitch: 0.2922, r_knee: 0.7687, r_ankle_pitch: 0.434,
    r_ankle_roll: -0.0092}
- beat: 10.25
  pose: {head_pan: 0.0424, head_tilt: -0.1912, l_shoulder_pitch: -0.1042, l_shoulder_roll: 0.1525, l_elbow: 0.4274, r_shoulder_pitch: 0.0109, r_shoulder_roll: -0.1786, r_elbow: 0.3119, l_hip_yaw: -0.1533,
    l_hip_roll: -0.1064, l_hip_pitch: 0.2012, l_knee: 0.669, l_ankle_pitch: 0.4244, l_ankle_roll: 0.0595, r_hip_yaw: -0.1563, r_hip_roll: -0.0373, r_hip_pitch: 0.2913, r_knee: 0.7686, r_ankle_pitch: 0.4341,
    r_ankle_roll: -0.0097}
- beat: 10.375
  pose: {head_pan: 0.0403, head_tilt: -0.1964, l_shoulder_pitch: -0.1065, l_shoulder_roll: 0.1567, l_elbow: 0.4246, r_shoulder_pitch: 0.0044, r_shoulder_roll: -0.1769, r_elbow: 0.3032, l_hip_yaw: -0.1463,
    l_hip_roll: -0.1039, l_hip_pitch: 0.1979, l_knee: 0.6705, l_ankle_pitch: 0.4276, l_ankle_roll: 0.0587, r_hip_yaw: -0.1495, r_hip_roll: -0.0344, r_hip_pitch: 0.2894, r_knee: 0.768, r_ankle_pitch: 0.4338,
    r_ankle_roll: -0.0109}
- beat: 10.5
  pose: {head_pan: 0.0357, head_tilt: -0.2033, l_shoulder_pitch: -0.0932, l_shoulder_roll: 0.1557, l_elbow: 0.415, r_shoulder_pitch: 0.0059, r_shoulder_roll: -0.1774, r_elbow: 0.2861, l_hip_yaw: -0.1335,
    l_hip_roll: -0.0972, l_hip_pitch: 0.1958, l_knee: 0.674, l_ankle_pitch: 0.432, l_ankle_roll: 0.0567, r_hip_yaw: -0.1367, r_hip_roll: -0.0269, r_hip_pitch: 0.2886, r_knee: 0.7645, r_ankle_pitch: 0.43,
    r_ankle_roll: -0.0136}
- beat: 10.625
  pose: {head_pan: 0.0299, head_tilt: -0.2082, l_shoulder_pitch: -0.0763, l_shoulder_roll: 0.1486, l_elbow: 0.405, r_shoulder_pitch: 0.0182, r_shoulder_roll: -0.1766, r_elbow: 0.2629, l_hip_yaw: -0.1202,
    l_hip_roll: -0.0881, l_hip_pitch: 0.1966, l_knee: 0.6784, l_ankle_pitch: 0.436, l_ankle_roll: 0.0541, r_hip_yaw: -0.1234, r_hip_roll: -0.017, r_hip_pitch: 0.2893, r_knee: 0.7588, r_ankle_pitch: 0.4238,
    r_ankle_roll: -0.0171}
- beat: 10.75
  pose: {head_pan: 0.0246, head_tilt: -0.2106, l_shoulder_pitch: -0.0746, l_shoulder_roll: 0.1467, l_elbow: 0.4074, r_shoulder_pitch: 0.0229, r_shoulder_roll: -0.1764, r_elbow: 0.26, l_hip_yaw: -0.113,
    l_hip_roll: -0.0801, l_hip_pitch: 0.1988, l_knee: 0.6825, l_ankle_pitch: 0.4388, l_ankle_roll: 0.0516, r_hip_yaw: -0.1162, r_hip_roll: -0.0086, r_hip_pitch: 0.2895, r_knee: 0.7532, r_ankle_pitch: 0.419,
    r_ankle_roll: -0.02}
- beat: 10.875
  pose: {head_pan: 0.0209, head_tilt: -0.2119, l_shoulder_pitch: -0.0756, l_shoulder_roll: 0.1471, l_elbow: 0.4116, r_shoulder_pitch: 0.0211, r_shoulder_roll: -0.177, r_elbow: 0.266, l_hip_yaw: -0.111,
    l_hip_roll: -0.0749, l_hip_pitch: 0.2012, l_knee: 0.6853, l_ankle_pitch: 0.4402, l_ankle_roll: 0.05, r_hip_yaw: -0.1141, r_hip_roll: -0.0032, r_hip_pitch: 0.2894, r_knee: 0.7492, r_ankle_pitch: 0.416,
    r_ankle_roll: -0.0217}
- beat: 11
  pose: {head_pan: 0.0186, head_tilt: -0.2128, l_shoulder_pitch: -0.0755, l_shoulder_roll: 0.1474, l_elbow: 0.4137, r_shoulder_pitch: 0.0185, r_shoulder_roll: -0.1774, r_elbow: 0.2714, l_hip_yaw: -0.1106,
    l_hip_roll: -0.0718, l_hip_pitch: 0.2029, l_knee: 0.687, l_ankle_pitch: 0.4409, l_ankle_roll: 0.049, r_hip_yaw: -0.1137, r_hip_roll: -0.0, r_hip_pitch: 0.2892, r_knee: 0.7467, r_ankle_pitch: 0.4144,
    r_ankle_roll: -0.0228}
- beat: 11.125
  pose: {head_pan: 0.0164, head_tilt: -0.214, l_shoulder_pitch: -0.0736, l_shoulder_roll: 0.1471, l_elbow: 0.4131, r_shoulder_pitch: 0.0144, r_shoulder_roll: -0.1776, r_elbow: 0.2785, l_hip_yaw: -0.1106,
    l_hip_roll: -0.0688, l_hip_pitch: 0.2047, l_knee: 0.6887, l_ankle_pitch: 0.4414, l_ankle_roll: 0.0481, r_hip_yaw: -0.1137, r_hip_roll: 0.003, r_hip_pitch: 0.289, r_knee: 0.7442, r_ankle_pitch: 0.4128,
    r_ankle_roll: -0.0237}
- beat: 11.25
  pose: {head_pan: 0.0129, head_tilt: -0.2163, l_shoulder_pitch: -0.068, l_shoulder_roll: 0.1457, l_elbow: 0.4077, r_shoulder_pitch: 0.0064, r_shoulder_roll: -0.1775, r_elbow: 0.2925, l_hip_yaw: -0.1106,
    l_hip_roll: -0.0639, l_hip_pitch: 0.2078, l_knee: 0.6913, l_ankle_pitch: 0.4423, l_ankle_roll: 0.0466, r_hip_yaw: -0.1136, r_hip_roll: 0.0079, r_hip_pitch: 0.289, r_knee: 0.7402, r_ankle_pitch: 0.4101,
    r_ankle_roll: -0.0253}
- beat: 11.375
  pose: {head_pan: 0.0088, head_tilt: -0.22, l_shoulder_pitch: -0.0536, l_shoulder_roll: 0.1417, l_elbow: 0.3858, r_shoulder_pitch: -0.0061, r_shoulder_roll: -0.1759, r_elbow: 0.3171, l_hip_yaw: -0.1081,
    l_hip_roll: -0.0568, l_hip_pitch: 0.2125, l_knee: 0.695, l_ankle_pitch: 0.4435, l_ankle_roll: 0.0444, r_hip_yaw: -0.1109, r_hip_roll: 0.0151, r_hip_pitch: 0.2901, r_knee: 0.7345, r_ankle_pitch: 0.4055,
    r_ankle_roll: -0.0276}
- beat: 11.5
  pose: {head_pan: 0.0061, head_tilt: -0.2218, l_shoulder_pitch: -0.0377, l_shoulder_roll: 0.1403, l_elbow: 0.3469, r_shoulder_pitch: -0.0058, r_shoulder_roll: -0.1703, r_elbow: 0.3252, l_hip_yaw: -0.0963,
    l_hip_roll: -0.0473, l_hip_pitch: 0.2182, l_knee: 0.6988, l_ankle_pitch: 0.4457, l_ankle_roll: 0.0412, r_hip_yaw: -0.0989, r_hip_roll: 0.0251, r_hip_pitch: 0.2948, r_knee: 0.7273, r_ankle_pitch: 0.3976,
    r_ankle_roll: -0.0312}
- beat: 11.625
  pose: {head_pan: 0.005, head_tilt: -0.2203, l_shoulder_pitch: -0.0365, l_shoulder_roll: 0.1479, l_elbow: 0.3274, r_shoulder_pitch: 0.0086, r_shoulder_roll: -0.1584, r_elbow: 0.3017, l_hip_yaw: -0.0807,
    l_hip_roll: -0.0353, l_hip_pitch: 0.224, l_knee: 0.7038, l_ankle_pitch: 0.4491, l_ankle_roll: 0.037, r_hip_yaw: -0.0829, r_hip_roll: 0.0376, r_hip_pitch: 0.2999, r_knee: 0.7189, r_ankle_pitch: 0.3884,
    r_ankle_roll: -0.0359}
- beat: 11.75
  pose: {head_pan: 0.0047, head_tilt: -0.2182, l_shoulder_pitch: -0.0386, l_shoulder_roll: 0.1559, l_elbow: 0.321, r_shoulder_pitch: 0.016, r_shoulder_roll: -0.1492, r_elbow: 0.2754, l_hip_yaw: -0.0704,
    l_hip_roll: -0.0259, l_hip_pitch: 0.2278, l_knee: 0.7082, l_ankle_pitch: 0.4524, l_ankle_roll: 0.0337, r_hip_yaw: -0.0724, r_hip_roll: 0.0472, r_hip_pitch: 0.3021, r_knee: 0.7124, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0395}
- beat: 11.875
  pose: {head_pan: 0.0045, head_tilt: -0.2173, l_shoulder_pitch: -0.0391, l_shoulder_roll: 0.1603, l_elbow: 0.3151, r_shoulder_pitch: 0.0154, r_shoulder_roll: -0.1456, r_elbow: 0.2597, l_hip_yaw: -0.0647,
    l_hip_roll: -0.0209, l_hip_pitch: 0.2287, l_knee: 0.7108, l_ankle_pitch: 0.4548, l_ankle_roll: 0.0319, r_hip_yaw: -0.0667, r_hip_roll: 0.0524, r_hip_pitch: 0.3022, r_knee: 0.7093, r_ankle_pitch: 0.3796,
    r_ankle_roll: -0.0414}
- beat: 12
  pose: {head_pan: 0.0044, head_tilt: -0.217, l_shoulder_pitch: -0.0395, l_shoulder_roll: 0.1628, l_elbow: 0.3111, r_shoulder_pitch: 0.0127, r_shoulder_roll: -0.1444, r_elbow: 0.2519, l_hip_yaw: -0.0614,
    l_hip_roll: -0.0183, l_hip_pitch: 0.2285, l_knee: 0.7123, l_ankle_pitch: 0.4564, l_ankle_roll: 0.031, r_hip_yaw: -0.0635, r_hip_roll: 0.055, r_hip_pitch: 0.3018, r_knee: 0.7078, r_ankle_pitch: 0.3785,
    r_ankle_roll: -0.0424}
- beat: 12.125
  pose: {head_pan: 0.0042, head_tilt: -0.2171, l_shoulder_pitch: -0.0416, l_shoulder_roll: 0.1654, l_elbow: 0.3093, r_shoulder_pitch: 0.0067, r_shoulder_roll: -0.1438, r_elbow: 0.2484, l_hip_yaw: -0.0579,
    l_hip_roll: -0.016, l_hip_pitch: 0.2272, l_knee: 0.7137, l_ankle_pitch: 0.4584, l_ankle_roll: 0.0302, r_hip_yaw: -0.06, r_hip_roll: 0.0574, r_hip_pitch: 0.3007, r_knee: 0.7068, r_ankle_pitch: 0.378,
    r_ankle_roll: -0.0433}
- beat: 12.25
  pose: {head_pan: 0.0039, head_tilt: -0.2173, l_shoulder_pitch: -0.0477, l_shoulder_roll: 0.1698, l_elbow: 0.3105, r_shoulder_pitch: -0.0069, r_shoulder_roll: -0.1437, r_elbow: 0.2496, l_hip_yaw: -0.0514,
    l_hip_roll: -0.0123, l_hip_pitch: 0.2245, l_knee: 0.7159, l_ankle_pitch: 0.462, l_ankle_roll: 0.0289, r_hip_yaw: -0.0535, r_hip_roll: 0.0612, r_hip_pitch: 0.2986, r_knee: 0.7055, r_ankle_pitch: 0.3774,
    r_ankle_roll: -0.0447}
- beat: 12.375
  pose: {head_pan: 0.0039, head_tilt: -0.2163, l_shoulder_pitch: -0.062, l_shoulder_roll: 0.1749, l_elbow: 0.3246, r_shoulder_pitch: -0.0337, r_shoulder_roll: -0.1449, r_elbow: 0.2713, l_hip_yaw: -0.0391,
    l_hip_roll: -0.0069, l_hip_pitch: 0.2203, l_knee: 0.7189, l_ankle_pitch: 0.4675, l_ankle_roll: 0.027, r_hip_yaw: -0.0413, r_hip_roll: 0.0668, r_hip_pitch: 0.2965, r_knee: 0.7036, r_ankle_pitch: 0.376,
    r_ankle_roll: -0.0467}
- beat: 12.5
  pose: {head_pan: 0.0055, head_tilt: -0.213, l_shoulder_pitch: -0.0681, l_shoulder_roll: 0.1762, l_elbow: 0.3421, r_shoulder_pitch: -0.0562, r_shoulder_roll: -0.1466, r_elbow: 0.3076, l_hip_yaw: -0.0195,
    l_hip_roll: -0.0006, l_hip_pitch: 0.2186, l_knee: 0.721, l_ankle_pitch: 0.4723, l_ankle_roll: 0.0249, r_hip_yaw: -0.0217, r_hip_roll: 0.0732, r_hip_pitch: 0.2994, r_knee: 0.7007, r_ankle_pitch: 0.371,
    r_ankle_roll: -0.049}
- beat: 12.625
  pose: {head_pan: 0.008, head_tilt: -0.2128, l_shoulder_pitch: -0.0538, l_shoulder_roll: 0.1787, l_elbow: 0.3424, r_shoulder_pitch: -0.0647, r_shoulder_roll: -0.1488, r_elbow: 0.3275, l_hip_yaw: 0.0018,
    l_hip_roll: 0.0043, l_hip_pitch: 0.2149, l_knee: 0.7225, l_ankle_pitch: 0.4768, l_ankle_roll: 0.0231, r_hip_yaw: -0.0004, r_hip_roll: 0.0782, r_hip_pitch: 0.3021, r_knee: 0.6995, r_ankle_pitch: 0.3665,
    r_ankle_roll: -0.0508}
- beat: 12.75
  pose: {head_pan: 0.0099, head_tilt: -0.2148, l_shoulder_pitch: -0.0412, l_shoulder_roll: 0.1801, l_elbow: 0.3413, r_shoulder_pitch: -0.0678, r_shoulder_roll: -0.1506, r_elbow: 0.3378, l_hip_yaw: 0.0186,
    l_hip_roll: 0.0077, l_hip_pitch: 0.2099, l_knee: 0.7237, l_ankle_pitch: 0.481, l_ankle_roll: 0.0218, r_hip_yaw: 0.0162, r_hip_roll: 0.0815, r_hip_pitch: 0.3027, r_knee: 0.6995, r_ankle_pitch: 0.364,
    r_ankle_roll: -0.052}
- beat: 12.875
  pose: {head_pan: 0.0108, head_tilt: -0.2164, l_shoulder_pitch: -0.0357, l_shoulder_roll: 0.1799, l_elbow: 0.3412, r_shoulder_pitch: -0.0679, r_shoulder_roll: -0.1505, r_elbow: 0.3424, l_hip_yaw: 0.0284,
    l_hip_roll: 0.0098, l_hip_pitch: 0.2069, l_knee: 0.7243, l_ankle_pitch: 0.4834, l_ankle_roll: 0.021, r_hip_yaw: 0.0259, r_hip_roll: 0.0835, r_hip_pitch: 0.3029, r_knee: 0.6996, r_ankle_pitch: 0.3626,
    r_ankle_roll: -0.0527}
- beat: 13
  pose: {head_pan: 0.0112, head_tilt: -0.2173, l_shoulder_pitch: -0.0331, l_shoulder_roll: 0.1794, l_elbow: 0.3404, r_shoulder_pitch: -0.0674, r_shoulder_roll: -0.15, r_elbow: 0.3441, l_hip_yaw: 0.0336,
    l_hip_roll: 0.011, l_hip_pitch: 0.2054, l_knee: 0.7247, l_ankle_pitch: 0.4847, l_ankle_roll: 0.0206, r_hip_yaw: 0.031, r_hip_roll: 0.0846, r_hip_pitch: 0.3031, r_knee: 0.6996, r_ankle_pitch: 0.3618,
    r_ankle_roll: -0.0531}
- beat: 13.125
  pose: {head_pan: 0.0113, head_tilt: -0.2179, l_shoulder_pitch: -0.0301, l_shoulder_roll: 0.1784, l_elbow: 0.3359, r_shoulder_pitch: -0.0663, r_shoulder_roll: -0.1492, r_elbow: 0.3441, l_hip_yaw: 0.0375,
    l_hip_roll: 0.0118, l_hip_pitch: 0.2044, l_knee: 0.725, l_ankle_pitch: 0.4856, l_ankle_roll: 0.0203, r_hip_yaw: 0.0349, r_hip_roll: 0.0854, r_hip_pitch: 0.3034, r_knee: 0.6995, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.0534}
- beat: 13.25
  pose: {head_pan: 0.0113, head_tilt: -0.2183, l_shoulder_pitch: -0.0239, l_shoulder_roll: 0.1759, l_elbow: 0.3229, r_shoulder_pitch: -0.0641, r_shoulder_roll: -0.1479, r_elbow: 0.3424, l_hip_yaw: 0.0426,
    l_hip_roll: 0.0129, l_hip_pitch: 0.2036, l_knee: 0.7252, l_ankle_pitch: 0.4866, l_ankle_roll: 0.0199, r_hip_yaw: 0.04, r_hip_roll: 0.0864, r_hip_pitch: 0.3042, r_knee: 0.6993, r_ankle_pitch: 0.36, r_ankle_roll: -0.0537}
- beat: 13.375
  pose: {head_pan: 0.0107, head_tilt: -0.2178, l_shoulder_pitch: -0.0119, l_shoulder_roll: 0.17, l_elbow: 0.2909, r_shoulder_pitch: -0.0602, r_shoulder_roll: -0.1464, r_elbow: 0.3368, l_hip_yaw: 0.0472,
    l_hip_roll: 0.0133, l_hip_pitch: 0.2037, l_knee: 0.725, l_ankle_pitch: 0.4869, l_ankle_roll: 0.0198, r_hip_yaw: 0.0447, r_hip_roll: 0.0868, r_hip_pitch: 0.3059, r_knee: 0.699, r_ankle_pitch: 0.3586,
    r_ankle_roll: -0.0537}
- beat: 13.5
  pose: {head_pan: 0.0096, head_tilt: -0.2196, l_shoulder_pitch: -0.0053, l_shoulder_roll: 0.1636, l_elbow: 0.2589, r_shoulder_pitch: -0.0534, r_shoulder_roll: -0.1448, r_elbow: 0.328, l_hip_yaw: 0.0525,
    l_hip_roll: 0.0135, l_hip_pitch: 0.2024, l_knee: 0.7246, l_ankle_pitch: 0.4876, l_ankle_roll: 0.0198, r_hip_yaw: 0.05, r_hip_roll: 0.0868, r_hip_pitch: 0.3069, r_knee: 0.6995, r_ankle_pitch: 0.3579,
    r_ankle_roll: -0.0536}
- beat: 13.625
  pose: {head_pan: 0.0092, head_tilt: -0.2216, l_shoulder_pitch: -0.0104, l_shoulder_roll: 0.1605, l_elbow: 0.244, r_shoulder_pitch: -0.046, r_shoulder_roll: -0.1419, r_elbow: 0.3176, l_hip_yaw: 0.0594,
    l_hip_roll: 0.0138, l_hip_pitch: 0.1994, l_knee: 0.724, l_ankle_pitch: 0.4892, l_ankle_roll: 0.0196, r_hip_yaw: 0.0568, r_hip_roll: 0.087, r_hip_pitch: 0.3072, r_knee: 0.7005, r_ankle_pitch: 0.3577,
    r_ankle_roll: -0.0537}
- beat: 13.75
  pose: {head_pan: 0.0094, head_tilt: -0.2173, l_shoulder_pitch: -0.0165, l_shoulder_roll: 0.1586, l_elbow: 0.2373, r_shoulder_pitch: -0.0458, r_shoulder_roll: -0.1403, r_elbow: 0.3179, l_hip_yaw: 0.0655,
    l_hip_roll: 0.0142, l_hip_pitch: 0.1991, l_knee: 0.7234, l_ankle_pitch: 0.4898, l_ankle_roll: 0.0193, r_hip_yaw: 0.063, r_hip_roll: 0.0873, r_hip_pitch: 0.3094, r_knee: 0.7004, r_ankle_pitch: 0.3564,
    r_ankle_roll: -0.0538}
- beat: 13.875
  pose: {head_pan: 0.0098, head_tilt: -0.2126, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.158, l_elbow: 0.2363, r_shoulder_pitch: -0.049, r_shoulder_roll: -0.1411, r_elbow: 0.3245, l_hip_yaw: 0.0696,
    l_hip_roll: 0.0144, l_hip_pitch: 0.1996, l_knee: 0.7228, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0192, r_hip_yaw: 0.0671, r_hip_roll: 0.0873, r_hip_pitch: 0.3115, r_knee: 0.7001, r_ankle_pitch: 0.3552,
    r_ankle_roll: -0.0538}
- beat: 14
  pose: {head_pan: 0.0101, head_tilt: -0.2095, l_shoulder_pitch: -0.0241, l_shoulder_roll: 0.158, l_elbow: 0.2368, r_shoulder_pitch: -0.0517, r_shoulder_roll: -0.1425, r_elbow: 0.3305, l_hip_yaw: 0.072,
    l_hip_roll: 0.0144, l_hip_pitch: 0.2, l_knee: 0.7224, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0192, r_hip_yaw: 0.0696, r_hip_roll: 0.0873, r_hip_pitch: 0.3128, r_ankle_pitch: 0.3545, r_ankle_roll: -0.0538}
- beat: 14.125
  pose: {head_pan: 0.0104, head_tilt: -0.2067, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.1587, l_elbow: 0.2375, r_shoulder_pitch: -0.0549, r_shoulder_roll: -0.145, r_elbow: 0.3384, l_hip_yaw: 0.0743,
    l_hip_roll: 0.0142, l_hip_pitch: 0.2001, l_knee: 0.7219, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0192, r_hip_yaw: 0.072, r_hip_roll: 0.087, r_hip_pitch: 0.314, r_knee: 0.7001, r_ankle_pitch: 0.354, r_ankle_roll: -0.0537}
- beat: 14.25
  pose: {head_pan: 0.0108, head_tilt: -0.2026, l_shoulder_pitch: -0.0311, l_shoulder_roll: 0.1606, l_elbow: 0.2375, r_shoulder_pitch: -0.0599, r_shoulder_roll: -0.1501, r_elbow: 0.3525, l_hip_yaw: 0.0779,
    l_hip_roll: 0.0137, l_hip_pitch: 0.1999, l_knee: 0.721, l_ankle_pitch: 0.4899, l_ankle_roll: 0.0194, r_hip_yaw: 0.0756, r_hip_roll: 0.0865, r_hip_pitch: 0.3157, r_knee: 0.7004, r_ankle_pitch: 0.3534,
    r_ankle_roll: -0.0534}
- beat: 14.375
  pose: {head_pan: 0.0108, head_tilt: -0.1981, l_shoulder_pitch: -0.034, l_shoulder_roll: 0.1647, l_elbow: 0.2319, r_shoulder_pitch: -0.0648, r_shoulder_roll: -0.1584, r_elbow: 0.372, l_hip_yaw: 0.0825,
    l_hip_roll: 0.0126, l_hip_pitch: 0.1987, l_knee: 0.7196, l_ankle_pitch: 0.4901, l_ankle_roll: 0.0197, r_hip_yaw: 0.0802, r_hip_roll: 0.0853, r_hip_pitch: 0.3173, r_knee: 0.7014, r_ankle_pitch: 0.3531,
    r_ankle_roll: -0.053}
- beat: 14.5
  pose: {head_pan: 0.01, head_tilt: -0.1928, l_shoulder_pitch: -0.0299, l_shoulder_roll: 0.1714, l_elbow: 0.2238, r_shoulder_pitch: -0.0617, r_shoulder_roll: -0.1644, r_elbow: 0.3788, l_hip_yaw: 0.0855,
    l_hip_roll: 0.0092, l_hip_pitch: 0.1967, l_knee: 0.7169, l_ankle_pitch: 0.4891, l_ankle_roll: 0.0207, r_hip_yaw: 0.0832, r_hip_roll: 0.0819, r_hip_pitch: 0.319, r_knee: 0.7042, r_ankle_pitch: 0.3539,
    r_ankle_roll: -0.0519}
- beat: 14.625
  pose: {head_pan: 0.0094, head_tilt: -0.1855, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.1772, l_elbow: 0.2301, r_shoulder_pitch: -0.0526, r_shoulder_roll: -0.1679, r_elbow: 0.3727, l_hip_yaw: 0.085,
    l_hip_roll: 0.0026, l_hip_pitch: 0.1944, l_knee: 0.7126, l_ankle_pitch: 0.4865, l_ankle_roll: 0.0229, r_hip_yaw: 0.0827, r_hip_roll: 0.0754, r_hip_pitch: 0.3209, r_knee: 0.709, r_ankle_pitch: 0.3562,
    r_ankle_roll: -0.0499}
- beat: 14.75
  pose: {head_pan: 0.0083, head_tilt: -0.1789, l_shoulder_pitch: -0.0128, l_shoulder_roll: 0.1774, l_elbow: 0.2379, r_shoulder_pitch: -0.0464, r_shoulder_roll: -0.1693, r_elbow: 0.368, l_hip_yaw: 0.0821,
    l_hip_roll: -0.003, l_hip_pitch: 0.1924, l_knee: 0.7094, l_ankle_pitch: 0.4842, l_ankle_roll: 0.0248, r_hip_yaw: 0.0797, r_hip_roll: 0.0699, r_hip_pitch: 0.3214, r_knee: 0.713, r_ankle_pitch: 0.3587,
    r_ankle_roll: -0.0481}
- beat: 14.875
  pose: {head_pan: 0.0073, head_tilt: -0.1746, l_shoulder_pitch: -0.0067, l_shoulder_roll: 0.1763, l_elbow: 0.2429, r_shoulder_pitch: -0.0457, r_shoulder_roll: -0.1698, r_elbow: 0.3682, l_hip_yaw: 0.0785,
    l_hip_roll: -0.0066, l_hip_pitch: 0.1916, l_knee: 0.7074, l_ankle_pitch: 0.4825, l_ankle_roll: 0.0261, r_hip_yaw: 0.0761, r_hip_roll: 0.0664, r_hip_pitch: 0.3214, r_knee: 0.7155, r_ankle_pitch: 0.3607,
    r_ankle_roll: -0.047}
- beat: 15
  pose: {head_pan: 0.0067, head_tilt: -0.1721, l_shoulder_pitch: -0.0028, l_shoulder_roll: 0.1756, l_elbow: 0.2462, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.1702, r_elbow: 0.3698, l_hip_yaw: 0.0755,
    l_hip_roll: -0.0089, l_hip_pitch: 0.1913, l_knee: 0.7063, l_ankle_pitch: 0.4814, l_ankle_roll: 0.0269, r_hip_yaw: 0.0731, r_hip_roll: 0.0642, r_hip_pitch: 0.3212, r_knee: 0.7169, r_ankle_pitch: 0.3619,
    r_ankle_roll: -0.0463}
- beat: 15.125
  pose: {head_pan: 0.0061, head_tilt: -0.1697, l_shoulder_pitch: 0.002, l_shoulder_roll: 0.1754, l_elbow: 0.2503, r_shoulder_pitch: -0.0496, r_shoulder_roll: -0.1707, r_elbow: 0.373, l_hip_yaw: 0.0712,
    l_hip_roll: -0.0114, l_hip_pitch: 0.1913, l_knee: 0.7051, l_ankle_pitch: 0.48, l_ankle_roll: 0.0278, r_hip_yaw: 0.0687, r_hip_roll: 0.0618, r_hip_pitch: 0.3209, r_knee: 0.7183, r_ankle_pitch: 0.3634,
    r_ankle_roll: -0.0455}
- beat: 15.25
  pose: {head_pan: 0.0054, head_tilt: -0.1661, l_shoulder_pitch: 0.0109, l_shoulder_roll: 0.1758, l_elbow: 0.2574, r_shoulder_pitch: -0.0549, r_shoulder_roll: -0.1716, r_elbow: 0.3787, l_hip_yaw: 0.0625,
    l_hip_roll: -0.0162, l_hip_pitch: 0.1916, l_knee: 0.703, l_ankle_pitch: 0.4772, l_ankle_roll: 0.0295, r_hip_yaw: 0.06, r_hip_roll: 0.0573, r_hip_pitch: 0.3203, r_knee: 0.7209, r_ankle_pitch: 0.3663,
    r_ankle_roll: -0.044}
- beat: 15.375
  pose: {head_pan: 0.005, head_tilt: -0.1613, l_shoulder_pitch: 0.0267, l_shoulder_roll: 0.1764, l_elbow: 0.2664, r_shoulder_pitch: -0.0608, r_shoulder_roll: -0.1722, r_elbow: 0.3833, l_hip_yaw: 0.0466,
    l_hip_roll: -0.0244, l_hip_pitch: 0.1924, l_knee: 0.6994, l_ankle_pitch: 0.4722, l_ankle_roll: 0.0324, r_hip_yaw: 0.0441, r_hip_roll: 0.0494, r_hip_pitch: 0.3194, r_knee: 0.7253, r_ankle_pitch: 0.3712,
    r_ankle_roll: -0.0414}
- beat: 15.5
  pose: {head_pan: 0.0054, head_tilt: -0.1569, l_shoulder_pitch: 0.0409, l_shoulder_roll: 0.1699, l_elbow: 0.2684, r_shoulder_pitch: -0.0553, r_shoulder_roll: -0.1701, r_elbow: 0.375, l_hip_yaw: 0.0281,
    l_hip_roll: -0.0344, l_hip_pitch: 0.1938, l_knee: 0.6949, l_ankle_pitch: 0.4661, l_ankle_roll: 0.036, r_hip_yaw: 0.0255, r_hip_roll: 0.0397, r_hip_pitch: 0.3187, r_knee: 0.7306, r_ankle_pitch: 0.3768,
    r_ankle_roll: -0.0381}
- beat: 15.625
  pose: {head_pan: 0.0039, head_tilt: -0.1551, l_shoulder_pitch: 0.0438, l_shoulder_roll: 0.158, l_elbow: 0.2683, r_shoulder_pitch: -0.0463, r_shoulder_roll: -0.1676, r_elbow: 0.3681, l_hip_yaw: 0.0119,
    l_hip_roll: -0.0412, l_hip_pitch: 0.1943, l_knee: 0.6925, l_ankle_pitch: 0.4621, l_ankle_roll: 0.0385, r_hip_yaw: 0.0092, r_hip_roll: 0.0329, r_hip_pitch: 0.3163, r_knee: 0.7343, r_ankle_pitch: 0.3819,
    r_ankle_roll: -0.0357}
- beat: 15.75
  pose: {head_pan: 0.0021, head_tilt: -0.1566, l_shoulder_pitch: 0.0384, l_shoulder_roll: 0.1487, l_elbow: 0.273, r_shoulder_pitch: -0.0434, r_shoulder_roll: -0.1675, r_elbow: 0.3685, l_hip_yaw: 0.0004,
    l_hip_roll: -0.0454, l_hip_pitch: 0.1922, l_knee: 0.6917, l_ankle_pitch: 0.4607, l_ankle_roll: 0.0402, r_hip_yaw: -0.0024, r_hip_roll: 0.0288, r_hip_pitch: 0.3118, r_knee: 0.7372, r_ankle_pitch: 0.3866,
    r_ankle_roll: -0.0341}
- beat: 15.875
  pose: {head_pan: 0.0014, head_tilt: -0.1582, l_shoulder_pitch: 0.0309, l_shoulder_roll: 0.1428, l_elbow: 0.2787, r_shoulder_pitch: -0.0442, r_shoulder_roll: -0.1682, r_elbow: 0.3703, l_hip_yaw: -0.0063,
    l_hip_roll: -0.0484, l_hip_pitch: 0.1898, l_knee: 0.691, l_ankle_pitch: 0.4603, l_ankle_roll: 0.0414, r_hip_yaw: -0.0093, r_hip_roll: 0.0258, r_hip_pitch: 0.3084, r_knee: 0.7396, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0329}
- beat: 16
  pose: {head_pan: 0.0012, head_tilt: -0.159, l_shoulder_pitch: 0.0251, l_shoulder_roll: 0.1392, l_elbow: 0.2829, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.1687, r_elbow: 0.3714, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1881, l_knee: 0.6905, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0421, r_hip_yaw: -0.0132, r_hip_roll: 0.0238, r_hip_pitch: 0.3063, r_knee: 0.7412, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0321}
