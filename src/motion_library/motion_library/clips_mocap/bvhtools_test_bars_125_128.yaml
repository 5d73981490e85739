# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_125_128
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 125-128, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0641, head_tilt: -0.0848, l_shoulder_pitch: 0.3188, l_shoulder_roll: 0.1354, l_elbow: 1.4103, r_shoulder_pitch: 0.8054, r_shoulder_roll: 0.1575, r_elbow: 0.7399, l_hip_yaw: -0.1098,
    l_hip_roll: 0.1188, l_hip_pitch: 0.9312, l_knee: 0.5473, l_ankle_pitch: -0.2395, l_ankle_roll: -0.0177, r_hip_yaw: -0.0952, r_hip_roll: 0.217, r_hip_pitch: 0.0694, r_knee: 0.6477, r_ankle_pitch: 0.7251,
    r_ankle_roll: -0.117}
- beat: 0.125
  pose: {head_pan: -0.0588, head_tilt: -0.0876, l_shoulder_pitch: 0.3474, l_shoulder_roll: 0.134, l_elbow: 1.3934, r_shoulder_pitch: 0.8101, r_shoulder_roll: 0.1428, r_elbow: 0.7406, l_hip_yaw: -0.1194,
    l_hip_roll: 0.1079, l_hip_pitch: 0.9235, l_knee: 0.5477, l_ankle_pitch: -0.2382, l_ankle_roll: -0.0138, r_hip_yaw: -0.1055, r_hip_roll: 0.2065, r_hip_pitch: 0.0603, r_knee: 0.6521, r_ankle_pitch: 0.7316,
    r_ankle_roll: -0.1133}
- beat: 0.25
  pose: {head_pan: -0.0511, head_tilt: -0.0858, l_shoulder_pitch: 0.3747, l_shoulder_roll: 0.1367, l_elbow: 1.3755, r_shoulder_pitch: 0.8155, r_shoulder_roll: 0.1256, r_elbow: 0.7421, l_hip_yaw: -0.1298,
    l_hip_roll: 0.0873, l_hip_pitch: 0.9153, l_knee: 0.5348, l_ankle_pitch: -0.2449, l_ankle_roll: -0.0063, r_hip_yaw: -0.116, r_hip_roll: 0.1866, r_hip_pitch: 0.0644, r_knee: 0.6708, r_ankle_pitch: 0.744,
    r_ankle_roll: -0.1065}
- beat: 0.375
  pose: {head_pan: -0.0428, head_tilt: -0.0797, l_shoulder_pitch: 0.3964, l_shoulder_roll: 0.1409, l_elbow: 1.362, r_shoulder_pitch: 0.8236, r_shoulder_roll: 0.1089, r_elbow: 0.746, l_hip_yaw: -0.1384,
    l_hip_roll: 0.06, l_hip_pitch: 0.9087, l_knee: 0.5116, l_ankle_pitch: -0.2581, l_ankle_roll: 0.0035, r_hip_yaw: -0.1242, r_hip_roll: 0.1601, r_hip_pitch: 0.082, r_knee: 0.7022, r_ankle_pitch: 0.7606,
    r_ankle_roll: -0.0976}
- beat: 0.5
  pose: {head_pan: -0.0371, head_tilt: -0.0708, l_shoulder_pitch: 0.4061, l_shoulder_roll: 0.1438, l_elbow: 1.3573, r_shoulder_pitch: 0.8324, r_shoulder_roll: 0.1, r_elbow: 0.7528, l_hip_yaw: -0.1427, l_hip_roll: 0.032,
    l_hip_pitch: 0.9065, l_knee: 0.4844, l_ankle_pitch: -0.2748, l_ankle_roll: 0.0137, r_hip_yaw: -0.1276, r_hip_roll: 0.133, r_hip_pitch: 0.1111, r_knee: 0.7412, r_ankle_pitch: 0.7785, r_ankle_roll: -0.0884}
- beat: 0.625
  pose: {head_pan: -0.0354, head_tilt: -0.0616, l_shoulder_pitch: 0.4066, l_shoulder_roll: 0.1458, l_elbow: 1.3579, r_shoulder_pitch: 0.8382, r_shoulder_roll: 0.1011, r_elbow: 0.7584, l_hip_yaw: -0.1442,
    l_hip_roll: 0.0117, l_hip_pitch: 0.91, l_knee: 0.46, l_ankle_pitch: -0.2913, l_ankle_roll: 0.021, r_hip_yaw: -0.1279, r_hip_roll: 0.1133, r_hip_pitch: 0.1442, r_knee: 0.7781, r_ankle_pitch: 0.7936,
    r_ankle_roll: -0.082}
- beat: 0.75
  pose: {head_pan: -0.0372, head_tilt: -0.054, l_shoulder_pitch: 0.4055, l_shoulder_roll: 0.1486, l_elbow: 1.3572, r_shoulder_pitch: 0.8367, r_shoulder_roll: 0.1062, r_elbow: 0.7616, l_hip_yaw: -0.148,
    l_hip_roll: 0.0074, l_hip_pitch: 0.9191, l_knee: 0.4434, l_ankle_pitch: -0.3053, l_ankle_roll: 0.0223, r_hip_yaw: -0.1304, r_hip_roll: 0.109, r_hip_pitch: 0.1715, r_knee: 0.8022, r_ankle_pitch: 0.8022,
    r_ankle_roll: -0.0808}
- beat: 0.875
  pose: {head_pan: -0.04, head_tilt: -0.0488, l_shoulder_pitch: 0.4045, l_shoulder_roll: 0.1531, l_elbow: 1.354, r_shoulder_pitch: 0.8275, r_shoulder_roll: 0.108, r_elbow: 0.7634, l_hip_yaw: -0.1571, l_hip_roll: 0.0176,
    l_hip_pitch: 0.9294, l_knee: 0.4359, l_ankle_pitch: -0.3147, l_ankle_roll: 0.0181, r_hip_yaw: -0.1387, r_hip_roll: 0.1185, r_hip_pitch: 0.1849, r_knee: 0.8092, r_ankle_pitch: 0.8044, r_ankle_roll: -0.0844}
- beat: 1
  pose: {head_pan: -0.0415, head_tilt: -0.0459, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.1554, l_elbow: 1.3517, r_shoulder_pitch: 0.8141, r_shoulder_roll: 0.1061, r_elbow: 0.7636, l_hip_yaw: -0.1704,
    l_hip_roll: 0.0333, l_hip_pitch: 0.9367, l_knee: 0.436, l_ankle_pitch: -0.3187, l_ankle_roll: 0.0119, r_hip_yaw: -0.1519, r_hip_roll: 0.1331, r_hip_pitch: 0.1837, r_knee: 0.8031, r_ankle_pitch: 0.803,
    r_ankle_roll: -0.0895}
- beat: 1.125
  pose: {head_pan: -0.0415, head_tilt: -0.0449, l_shoulder_pitch: 0.3871, l_shoulder_roll: 0.1523, l_elbow: 1.3519, r_shoulder_pitch: 0.8006, r_shoulder_roll: 0.1031, r_elbow: 0.763, l_hip_yaw: -0.1838,
    l_hip_roll: 0.0464, l_hip_pitch: 0.939, l_knee: 0.4414, l_ankle_pitch: -0.3175, l_ankle_roll: 0.0067, r_hip_yaw: -0.1657, r_hip_roll: 0.145, r_hip_pitch: 0.1718, r_knee: 0.7903, r_ankle_pitch: 0.8003,
    r_ankle_roll: -0.0935}
- beat: 1.25
  pose: {head_pan: -0.0416, head_tilt: -0.0471, l_shoulder_pitch: 0.3738, l_shoulder_roll: 0.1458, l_elbow: 1.3516, r_shoulder_pitch: 0.7904, r_shoulder_roll: 0.1003, r_elbow: 0.7621, l_hip_yaw: -0.1937,
    l_hip_roll: 0.0541, l_hip_pitch: 0.9366, l_knee: 0.4507, l_ankle_pitch: -0.3117, l_ankle_roll: 0.0037, r_hip_yaw: -0.1763, r_hip_roll: 0.1518, r_hip_pitch: 0.1534, r_knee: 0.7743, r_ankle_pitch: 0.7969,
    r_ankle_roll: -0.0955}
- beat: 1.375
  pose: {head_pan: -0.0428, head_tilt: -0.0522, l_shoulder_pitch: 0.367, l_shoulder_roll: 0.1406, l_elbow: 1.3487, r_shoulder_pitch: 0.7832, r_shoulder_roll: 0.0971, r_elbow: 0.7619, l_hip_yaw: -0.1977,
    l_hip_roll: 0.0567, l_hip_pitch: 0.9312, l_knee: 0.4619, l_ankle_pitch: -0.3031, l_ankle_roll: 0.0028, r_hip_yaw: -0.1812, r_hip_roll: 0.154, r_hip_pitch: 0.1333, r_knee: 0.7583, r_ankle_pitch: 0.7929,
    r_ankle_roll: -0.0959}
- beat: 1.5
  pose: {head_pan: -0.0443, head_tilt: -0.0571, l_shoulder_pitch: 0.3682, l_shoulder_roll: 0.1391, l_elbow: 1.3453, r_shoulder_pitch: 0.7787, r_shoulder_roll: 0.0936, r_elbow: 0.7648, l_hip_yaw: -0.1949,
    l_hip_roll: 0.0566, l_hip_pitch: 0.9258, l_knee: 0.4711, l_ankle_pitch: -0.2951, l_ankle_roll: 0.0031, r_hip_yaw: -0.179, r_hip_roll: 0.1541, r_hip_pitch: 0.1188, r_knee: 0.7461, r_ankle_pitch: 0.7886,
    r_ankle_roll: -0.0956}
- beat: 1.625
  pose: {head_pan: -0.0459, head_tilt: -0.0594, l_shoulder_pitch: 0.376, l_shoulder_roll: 0.1404, l_elbow: 1.3438, r_shoulder_pitch: 0.7804, r_shoulder_roll: 0.0918, r_elbow: 0.7707, l_hip_yaw: -0.1837,
    l_hip_roll: 0.0555, l_hip_pitch: 0.9235, l_knee: 0.4741, l_ankle_pitch: -0.2912, l_ankle_roll: 0.004, r_hip_yaw: -0.1679, r_hip_roll: 0.1536, r_hip_pitch: 0.1175, r_knee: 0.7421, r_ankle_pitch: 0.7844,
    r_ankle_roll: -0.0954}
- beat: 1.75
  pose: {head_pan: -0.0475, head_tilt: -0.059, l_shoulder_pitch: 0.3882, l_shoulder_roll: 0.1411, l_elbow: 1.3432, r_shoulder_pitch: 0.7891, r_shoulder_roll: 0.0928, r_elbow: 0.7753, l_hip_yaw: -0.1661,
    l_hip_roll: 0.0538, l_hip_pitch: 0.9254, l_knee: 0.4696, l_ankle_pitch: -0.293, l_ankle_roll: 0.0052, r_hip_yaw: -0.1497, r_hip_roll: 0.1529, r_hip_pitch: 0.131, r_knee: 0.7476, r_ankle_pitch: 0.781,
    r_ankle_roll: -0.0953}
- beat: 1.875
  pose: {head_pan: -0.0487, head_tilt: -0.0555, l_shoulder_pitch: 0.403, l_shoulder_roll: 0.1413, l_elbow: 1.3435, r_shoulder_pitch: 0.8023, r_shoulder_roll: 0.0988, r_elbow: 0.7745, l_hip_yaw: -0.1425,
    l_hip_roll: 0.0522, l_hip_pitch: 0.9333, l_knee: 0.4564, l_ankle_pitch: -0.3017, l_ankle_roll: 0.0065, r_hip_yaw: -0.1245, r_hip_roll: 0.1524, r_hip_pitch: 0.1624, r_knee: 0.764, r_ankle_pitch: 0.7787,
    r_ankle_roll: -0.0953}
- beat: 2
  pose: {head_pan: -0.0488, head_tilt: -0.0493, l_shoulder_pitch: 0.4149, l_shoulder_roll: 0.1459, l_elbow: 1.3468, r_shoulder_pitch: 0.8156, r_shoulder_roll: 0.1115, r_elbow: 0.7663, l_hip_yaw: -0.1154,
    l_hip_roll: 0.0518, l_hip_pitch: 0.9458, l_knee: 0.4393, l_ankle_pitch: -0.314, l_ankle_roll: 0.0072, r_hip_yaw: -0.0954, r_hip_roll: 0.1529, r_hip_pitch: 0.2038, r_knee: 0.7855, r_ankle_pitch: 0.7762,
    r_ankle_roll: -0.0959}
- beat: 2.125
  pose: {head_pan: -0.0478, head_tilt: -0.0422, l_shoulder_pitch: 0.4184, l_shoulder_roll: 0.1591, l_elbow: 1.3541, r_shoulder_pitch: 0.8247, r_shoulder_roll: 0.1304, r_elbow: 0.7493, l_hip_yaw: -0.0882,
    l_hip_roll: 0.0524, l_hip_pitch: 0.9595, l_knee: 0.4243, l_ankle_pitch: -0.3253, l_ankle_roll: 0.0072, r_hip_yaw: -0.0663, r_hip_roll: 0.154, r_hip_pitch: 0.2442, r_knee: 0.8046, r_ankle_pitch: 0.7726,
    r_ankle_roll: -0.0968}
- beat: 2.25
  pose: {head_pan: -0.0475, head_tilt: -0.0368, l_shoulder_pitch: 0.4127, l_shoulder_roll: 0.1734, l_elbow: 1.3624, r_shoulder_pitch: 0.8265, r_shoulder_roll: 0.147, r_elbow: 0.733, l_hip_yaw: -0.0646,
    l_hip_roll: 0.0525, l_hip_pitch: 0.9687, l_knee: 0.4159, l_ankle_pitch: -0.3309, l_ankle_roll: 0.0072, r_hip_yaw: -0.0414, r_hip_roll: 0.1545, r_hip_pitch: 0.2713, r_knee: 0.8146, r_ankle_pitch: 0.7677,
    r_ankle_roll: -0.0973}
- beat: 2.375
  pose: {head_pan: -0.0492, head_tilt: -0.0346, l_shoulder_pitch: 0.3937, l_shoulder_roll: 0.1796, l_elbow: 1.3709, r_shoulder_pitch: 0.8177, r_shoulder_roll: 0.1544, r_elbow: 0.7299, l_hip_yaw: -0.0456,
    l_hip_roll: 0.0523, l_hip_pitch: 0.9694, l_knee: 0.418, l_ankle_pitch: -0.3271, l_ankle_roll: 0.0076, r_hip_yaw: -0.022, r_hip_roll: 0.1543, r_hip_pitch: 0.2759, r_knee: 0.8093, r_ankle_pitch: 0.7602,
    r_ankle_roll: -0.0971}
- beat: 2.5
  pose: {head_pan: -0.0521, head_tilt: -0.0348, l_shoulder_pitch: 0.3692, l_shoulder_roll: 0.1781, l_elbow: 1.3783, r_shoulder_pitch: 0.8048, r_shoulder_roll: 0.1553, r_elbow: 0.7369, l_hip_yaw: -0.0289,
    l_hip_roll: 0.0527, l_hip_pitch: 0.9648, l_knee: 0.4267, l_ankle_pitch: -0.3173, l_ankle_roll: 0.0079, r_hip_yaw: -0.0058, r_hip_roll: 0.1547, r_hip_pitch: 0.2664, r_knee: 0.7941, r_ankle_pitch: 0.7508,
    r_ankle_roll: -0.0966}
- beat: 2.625
  pose: {head_pan: -0.0548, head_tilt: -0.0368, l_shoulder_pitch: 0.3531, l_shoulder_roll: 0.1723, l_elbow: 1.3803, r_shoulder_pitch: 0.7956, r_shoulder_roll: 0.1528, r_elbow: 0.743, l_hip_yaw: -0.0145,
    l_hip_roll: 0.054, l_hip_pitch: 0.958, l_knee: 0.438, l_ankle_pitch: -0.3057, l_ankle_roll: 0.008, r_hip_yaw: 0.0079, r_hip_roll: 0.1558, r_hip_pitch: 0.2512, r_knee: 0.7759, r_ankle_pitch: 0.7414,
    r_ankle_roll: -0.0963}
- beat: 2.75
  pose: {head_pan: -0.0567, head_tilt: -0.0396, l_shoulder_pitch: 0.3497, l_shoulder_roll: 0.1658, l_elbow: 1.3769, r_shoulder_pitch: 0.7925, r_shoulder_roll: 0.1482, r_elbow: 0.745, l_hip_yaw: -0.002,
    l_hip_roll: 0.0547, l_hip_pitch: 0.9512, l_knee: 0.4488, l_ankle_pitch: -0.295, l_ankle_roll: 0.0082, r_hip_yaw: 0.0196, r_hip_roll: 0.1564, r_hip_pitch: 0.2365, r_knee: 0.7604, r_ankle_pitch: 0.7335,
    r_ankle_roll: -0.0957}
- beat: 2.875
  pose: {head_pan: -0.0579, head_tilt: -0.043, l_shoulder_pitch: 0.3556, l_shoulder_roll: 0.1589, l_elbow: 1.3711, r_shoulder_pitch: 0.7948, r_shoulder_roll: 0.142, r_elbow: 0.7472, l_hip_yaw: 0.0091, l_hip_roll: 0.0536,
    l_hip_pitch: 0.9437, l_knee: 0.459, l_ankle_pitch: -0.2848, l_ankle_roll: 0.0091, r_hip_yaw: 0.0299, r_hip_roll: 0.1552, r_hip_pitch: 0.2225, r_knee: 0.748, r_ankle_pitch: 0.7276, r_ankle_roll: -0.0946}
- beat: 3
  pose: {head_pan: -0.0579, head_tilt: -0.0476, l_shoulder_pitch: 0.3648, l_shoulder_roll: 0.1532, l_elbow: 1.366, r_shoulder_pitch: 0.8001, r_shoulder_roll: 0.1378, r_elbow: 0.7485, l_hip_yaw: 0.0194,
    l_hip_roll: 0.0506, l_hip_pitch: 0.9353, l_knee: 0.4691, l_ankle_pitch: -0.2744, l_ankle_roll: 0.0105, r_hip_yaw: 0.0394, r_hip_roll: 0.1522, r_hip_pitch: 0.2083, r_knee: 0.7377, r_ankle_pitch: 0.7232,
    r_ankle_roll: -0.093}
- beat: 3.125
  pose: {head_pan: -0.0559, head_tilt: -0.0525, l_shoulder_pitch: 0.3741, l_shoulder_roll: 0.1513, l_elbow: 1.3636, r_shoulder_pitch: 0.8068, r_shoulder_roll: 0.1385, r_elbow: 0.7455, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0454, l_hip_pitch: 0.9267, l_knee: 0.4775, l_ankle_pitch: -0.2652, l_ankle_roll: 0.0125, r_hip_yaw: 0.0477, r_hip_roll: 0.1471, r_hip_pitch: 0.1959, r_knee: 0.7309, r_ankle_pitch: 0.7208,
    r_ankle_roll: -0.0909}
- beat: 3.25
  pose: {head_pan: -0.0522, head_tilt: -0.0548, l_shoulder_pitch: 0.3811, l_shoulder_roll: 0.151, l_elbow: 1.3655, r_shoulder_pitch: 0.8153, r_shoulder_roll: 0.1407, r_elbow: 0.741, l_hip_yaw: 0.0355, l_hip_roll: 0.0359,
    l_hip_pitch: 0.9196, l_knee: 0.4795, l_ankle_pitch: -0.2606, l_ankle_roll: 0.016, r_hip_yaw: 0.0542, r_hip_roll: 0.1378, r_hip_pitch: 0.1917, r_knee: 0.7327, r_ankle_pitch: 0.722, r_ankle_roll: -0.0875}
- beat: 3.375
  pose: {head_pan: -0.0481, head_tilt: -0.0521, l_shoulder_pitch: 0.3859, l_shoulder_roll: 0.1477, l_elbow: 1.3708, r_shoulder_pitch: 0.8277, r_shoulder_roll: 0.1409, r_elbow: 0.7392, l_hip_yaw: 0.041,
    l_hip_roll: 0.0205, l_hip_pitch: 0.9166, l_knee: 0.4711, l_ankle_pitch: -0.2641, l_ankle_roll: 0.0217, r_hip_yaw: 0.0599, r_hip_roll: 0.1227, r_hip_pitch: 0.2031, r_knee: 0.7485, r_ankle_pitch: 0.728,
    r_ankle_roll: -0.0822}
- beat: 3.5
  pose: {head_pan: -0.0458, head_tilt: -0.0463, l_shoulder_pitch: 0.3916, l_shoulder_roll: 0.1399, l_elbow: 1.3744, r_shoulder_pitch: 0.8427, r_shoulder_roll: 0.1385, r_elbow: 0.739, l_hip_yaw: 0.0455,
    l_hip_roll: 0.0019, l_hip_pitch: 0.9198, l_knee: 0.4538, l_ankle_pitch: -0.2755, l_ankle_roll: 0.0287, r_hip_yaw: 0.0654, r_hip_roll: 0.1043, r_hip_pitch: 0.2307, r_knee: 0.7768, r_ankle_pitch: 0.7375,
    r_ankle_roll: -0.0756}
- beat: 3.625
  pose: {head_pan: -0.0468, head_tilt: -0.0419, l_shoulder_pitch: 0.4, l_shoulder_roll: 0.1299, l_elbow: 1.3706, r_shoulder_pitch: 0.8547, r_shoulder_roll: 0.1321, r_elbow: 0.7395, l_hip_yaw: 0.0473, l_hip_roll: -0.0124,
    l_hip_pitch: 0.9288, l_knee: 0.4348, l_ankle_pitch: -0.2905, l_ankle_roll: 0.0343, r_hip_yaw: 0.0685, r_hip_roll: 0.0903, r_hip_pitch: 0.2648, r_knee: 0.8074, r_ankle_pitch: 0.7469, r_ankle_roll: -0.0706}
- beat: 3.75
  pose: {head_pan: -0.0513, head_tilt: -0.0411, l_shoulder_pitch: 0.4089, l_shoulder_roll: 0.1224, l_elbow: 1.36, r_shoulder_pitch: 0.8585, r_shoulder_roll: 0.1228, r_elbow: 0.7416, l_hip_yaw: 0.0437, l_hip_roll: -0.0142,
    l_hip_pitch: 0.9419, l_knee: 0.4201, l_ankle_pitch: -0.305, l_ankle_roll: 0.0353, r_hip_yaw: 0.0664, r_hip_roll: 0.0885, r_hip_pitch: 0.294, r_knee: 0.8289, r_ankle_pitch: 0.7526, r_ankle_roll: -0.0699}
- beat: 3.875
  pose: {head_pan: -0.0561, head_tilt: -0.042, l_shoulder_pitch: 0.4139, l_shoulder_roll: 0.1188, l_elbow: 1.3502, r_shoulder_pitch: 0.8556, r_shoulder_roll: 0.1145, r_elbow: 0.7444, l_hip_yaw: 0.0344,
    l_hip_roll: -0.0049, l_hip_pitch: 0.955, l_knee: 0.4114, l_ankle_pitch: -0.3165, l_ankle_roll: 0.0321, r_hip_yaw: 0.0582, r_hip_roll: 0.0978, r_hip_pitch: 0.3116, r_knee: 0.8379, r_ankle_pitch: 0.7546,
    r_ankle_roll: -0.0733}
- beat: 4
  pose: {head_pan: -0.0584, head_tilt: -0.0428, l_shoulder_pitch: 0.4127, l_shoulder_roll: 0.116, l_elbow: 1.3458, r_shoulder_pitch: 0.8491, r_shoulder_roll: 0.1079, r_elbow: 0.7497, l_hip_yaw: 0.0193,
    l_hip_roll: 0.0088, l_hip_pitch: 0.9638, l_knee: 0.4086, l_ankle_pitch: -0.3234, l_ankle_roll: 0.0271, r_hip_yaw: 0.0437, r_hip_roll: 0.1115, r_hip_pitch: 0.3149, r_knee: 0.8371, r_ankle_pitch: 0.7555,
    r_ankle_roll: -0.0784}
- beat: 4.125
  pose: {head_pan: -0.0583, head_tilt: -0.043, l_shoulder_pitch: 0.4083, l_shoulder_roll: 0.1118, l_elbow: 1.3448, r_shoulder_pitch: 0.8435, r_shoulder_roll: 0.1031, r_elbow: 0.7568, l_hip_yaw: 0.0022,
    l_hip_roll: 0.0199, l_hip_pitch: 0.9675, l_knee: 0.4089, l_ankle_pitch: -0.3267, l_ankle_roll: 0.0229, r_hip_yaw: 0.0266, r_hip_roll: 0.1227, r_hip_pitch: 0.3095, r_knee: 0.8332, r_ankle_pitch: 0.7573,
    r_ankle_roll: -0.0826}
- beat: 4.25
  pose: {head_pan: -0.0576, head_tilt: -0.0439, l_shoulder_pitch: 0.4045, l_shoulder_roll: 0.1091, l_elbow: 1.345, r_shoulder_pitch: 0.8414, r_shoulder_roll: 0.1026, r_elbow: 0.7617, l_hip_yaw: -0.0122,
    l_hip_roll: 0.0257, l_hip_pitch: 0.966, l_knee: 0.4118, l_ankle_pitch: -0.3261, l_ankle_roll: 0.0206, r_hip_yaw: 0.0118, r_hip_roll: 0.1285, r_hip_pitch: 0.2982, r_knee: 0.8278, r_ankle_pitch: 0.7595,
    r_ankle_roll: -0.085}
- beat: 4.375
  pose: {head_pan: -0.058, head_tilt: -0.0463, l_shoulder_pitch: 0.4029, l_shoulder_roll: 0.1109, l_elbow: 1.3451, r_shoulder_pitch: 0.8411, r_shoulder_roll: 0.1053, r_elbow: 0.7635, l_hip_yaw: -0.0215,
    l_hip_roll: 0.0281, l_hip_pitch: 0.9615, l_knee: 0.4166, l_ankle_pitch: -0.3226, l_ankle_roll: 0.0194, r_hip_yaw: 0.0019, r_hip_roll: 0.1311, r_hip_pitch: 0.2844, r_knee: 0.8207, r_ankle_pitch: 0.7605,
    r_ankle_roll: -0.0861}
- beat: 4.5
  pose: {head_pan: -0.0599, head_tilt: -0.0512, l_shoulder_pitch: 0.4029, l_shoulder_roll: 0.1163, l_elbow: 1.344, r_shoulder_pitch: 0.8397, r_shoulder_roll: 0.1086, r_elbow: 0.7632, l_hip_yaw: -0.0235,
    l_hip_roll: 0.0278, l_hip_pitch: 0.9546, l_knee: 0.4235, l_ankle_pitch: -0.316, l_ankle_roll: 0.0193, r_hip_yaw: -0.0008, r_hip_roll: 0.1308, r_hip_pitch: 0.269, r_knee: 0.8114, r_ankle_pitch: 0.7592,
    r_ankle_roll: -0.0861}
- beat: 4.625
  pose: {head_pan: -0.0623, head_tilt: -0.0578, l_shoulder_pitch: 0.4025, l_shoulder_roll: 0.1198, l_elbow: 1.3396, r_shoulder_pitch: 0.8345, r_shoulder_roll: 0.1088, r_elbow: 0.7629, l_hip_yaw: -0.0203,
    l_hip_roll: 0.0253, l_hip_pitch: 0.9464, l_knee: 0.4314, l_ankle_pitch: -0.3076, l_ankle_roll: 0.0202, r_hip_yaw: 0.0015, r_hip_roll: 0.1284, r_hip_pitch: 0.2535, r_knee: 0.8011, r_ankle_pitch: 0.7566,
    r_ankle_roll: -0.0852}
- beat: 4.75
  pose: {head_pan: -0.0655, head_tilt: -0.0641, l_shoulder_pitch: 0.4001, l_shoulder_roll: 0.1175, l_elbow: 1.3296, r_shoulder_pitch: 0.8227, r_shoulder_roll: 0.1018, r_elbow: 0.7658, l_hip_yaw: -0.0143,
    l_hip_roll: 0.0205, l_hip_pitch: 0.9383, l_knee: 0.4388, l_ankle_pitch: -0.2991, l_ankle_roll: 0.0223, r_hip_yaw: 0.0068, r_hip_roll: 0.1237, r_hip_pitch: 0.2402, r_knee: 0.7923, r_ankle_pitch: 0.7539,
    r_ankle_roll: -0.0831}
- beat: 4.875
  pose: {head_pan: -0.0701, head_tilt: -0.0685, l_shoulder_pitch: 0.3962, l_shoulder_roll: 0.1123, l_elbow: 1.3154, r_shoulder_pitch: 0.8056, r_shoulder_roll: 0.0877, r_elbow: 0.7739, l_hip_yaw: -0.0099,
    l_hip_roll: 0.0144, l_hip_pitch: 0.9316, l_knee: 0.4439, l_ankle_pitch: -0.2926, l_ankle_roll: 0.025, r_hip_yaw: 0.0106, r_hip_roll: 0.1177, r_hip_pitch: 0.2304, r_knee: 0.7871, r_ankle_pitch: 0.753,
    r_ankle_roll: -0.0804}
- beat: 5
  pose: {head_pan: -0.076, head_tilt: -0.0706, l_shoulder_pitch: 0.3919, l_shoulder_roll: 0.1099, l_elbow: 1.2986, r_shoulder_pitch: 0.7849, r_shoulder_roll: 0.0725, r_elbow: 0.7828, l_hip_yaw: -0.0122,
    l_hip_roll: 0.008, l_hip_pitch: 0.9267, l_knee: 0.4462, l_ankle_pitch: -0.2893, l_ankle_roll: 0.0276, r_hip_yaw: 0.0079, r_hip_roll: 0.1116, r_hip_pitch: 0.2235, r_knee: 0.7863, r_ankle_pitch: 0.7553,
    r_ankle_roll: -0.0778}
- beat: 5.125
  pose: {head_pan: -0.0811, head_tilt: -0.0707, l_shoulder_pitch: 0.3877, l_shoulder_roll: 0.1151, l_elbow: 1.2847, r_shoulder_pitch: 0.7671, r_shoulder_roll: 0.0681, r_elbow: 0.783, l_hip_yaw: -0.0222,
    l_hip_roll: 0.0037, l_hip_pitch: 0.9239, l_knee: 0.4466, l_ankle_pitch: -0.2888, l_ankle_roll: 0.029, r_hip_yaw: -0.0024, r_hip_roll: 0.1074, r_hip_pitch: 0.2175, r_knee: 0.788, r_ankle_pitch: 0.7601,
    r_ankle_roll: -0.0766}
- beat: 5.25
  pose: {head_pan: -0.0829, head_tilt: -0.0692, l_shoulder_pitch: 0.3796, l_shoulder_roll: 0.1302, l_elbow: 1.2829, r_shoulder_pitch: 0.7599, r_shoulder_roll: 0.0825, r_elbow: 0.7728, l_hip_yaw: -0.0388,
    l_hip_roll: 0.0043, l_hip_pitch: 0.924, l_knee: 0.4456, l_ankle_pitch: -0.2911, l_ankle_roll: 0.0278, r_hip_yaw: -0.0191, r_hip_roll: 0.108, r_hip_pitch: 0.2127, r_knee: 0.7901, r_ankle_pitch: 0.7658,
    r_ankle_roll: -0.0778}
- beat: 5.375
  pose: {head_pan: -0.0824, head_tilt: -0.0675, l_shoulder_pitch: 0.3653, l_shoulder_roll: 0.1506, l_elbow: 1.2976, r_shoulder_pitch: 0.7677, r_shoulder_roll: 0.1098, r_elbow: 0.762, l_hip_yaw: -0.0587,
    l_hip_roll: 0.0112, l_hip_pitch: 0.9273, l_knee: 0.4442, l_ankle_pitch: -0.2954, l_ankle_roll: 0.0238, r_hip_yaw: -0.039, r_hip_roll: 0.1147, r_hip_pitch: 0.2089, r_knee: 0.7905, r_ankle_pitch: 0.7705,
    r_ankle_roll: -0.0815}
- beat: 5.5
  pose: {head_pan: -0.0832, head_tilt: -0.0681, l_shoulder_pitch: 0.3507, l_shoulder_roll: 0.1709, l_elbow: 1.3268, r_shoulder_pitch: 0.7926, r_shoulder_roll: 0.1399, r_elbow: 0.7585, l_hip_yaw: -0.0794,
    l_hip_roll: 0.0257, l_hip_pitch: 0.9327, l_knee: 0.4447, l_ankle_pitch: -0.2997, l_ankle_roll: 0.017, r_hip_yaw: -0.0596, r_hip_roll: 0.1285, r_hip_pitch: 0.2032, r_knee: 0.7857, r_ankle_pitch: 0.7722,
    r_ankle_roll: -0.0877}
- beat: 5.625
  pose: {head_pan: -0.0874, head_tilt: -0.073, l_shoulder_pitch: 0.3459, l_shoulder_roll: 0.1901, l_elbow: 1.3664, r_shoulder_pitch: 0.8321, r_shoulder_roll: 0.1659, r_elbow: 0.7633, l_hip_yaw: -0.0988,
    l_hip_roll: 0.047, l_hip_pitch: 0.9382, l_knee: 0.4494, l_ankle_pitch: -0.3018, l_ankle_roll: 0.0077, r_hip_yaw: -0.0793, r_hip_roll: 0.1487, r_hip_pitch: 0.1921, r_knee: 0.7731, r_ankle_pitch: 0.7699,
    r_ankle_roll: -0.0958}
- beat: 5.75
  pose: {head_pan: -0.0942, head_tilt: -0.0818, l_shoulder_pitch: 0.3571, l_shoulder_roll: 0.2096, l_elbow: 1.4112, r_shoulder_pitch: 0.8834, r_shoulder_roll: 0.1849, r_elbow: 0.7742, l_hip_yaw: -0.115,
    l_hip_roll: 0.0704, l_hip_pitch: 0.9418, l_knee: 0.4584, l_ankle_pitch: -0.3004, l_ankle_roll: -0.0023, r_hip_yaw: -0.0962, r_hip_roll: 0.1708, r_hip_pitch: 0.1754, r_knee: 0.7547, r_ankle_pitch: 0.7645,
    r_ankle_roll: -0.1044}
- beat: 5.875
  pose: {head_pan: -0.1022, head_tilt: -0.0918, l_shoulder_pitch: 0.3899, l_shoulder_roll: 0.2271, l_elbow: 1.4546, r_shoulder_pitch: 0.9492, r_shoulder_roll: 0.1952, r_elbow: 0.7881, l_hip_yaw: -0.1267,
    l_hip_roll: 0.0911, l_hip_pitch: 0.9427, l_knee: 0.4696, l_ankle_pitch: -0.2965, l_ankle_roll: -0.0111, r_hip_yaw: -0.1087, r_hip_roll: 0.1903, r_hip_pitch: 0.1564, r_knee: 0.7355, r_ankle_pitch: 0.7582,
    r_ankle_roll: -0.1118}
- beat: 6
  pose: {head_pan: -0.1088, head_tilt: -0.0994, l_shoulder_pitch: 0.4437, l_shoulder_roll: 0.238, l_elbow: 1.4898, r_shoulder_pitch: 1.0281, r_shoulder_roll: 0.1992, r_elbow: 0.8005, l_hip_yaw: -0.1341,
    l_hip_roll: 0.1051, l_hip_pitch: 0.9412, l_knee: 0.4792, l_ankle_pitch: -0.2925, l_ankle_roll: -0.0171, r_hip_yaw: -0.1169, r_hip_roll: 0.2034, r_hip_pitch: 0.14, r_knee: 0.7215, r_ankle_pitch: 0.7535,
    r_ankle_roll: -0.1168}
- beat: 6.125
  pose: {head_pan: -0.112, head_tilt: -0.1036, l_shoulder_pitch: 0.5129, l_shoulder_roll: 0.2428, l_elbow: 1.5158, r_shoulder_pitch: 1.1142, r_shoulder_roll: 0.1999, r_elbow: 0.808, l_hip_yaw: -0.1361,
    l_hip_roll: 0.108, l_hip_pitch: 0.9361, l_knee: 0.4859, l_ankle_pitch: -0.2883, l_ankle_roll: -0.0187, r_hip_yaw: -0.1198, r_hip_roll: 0.2061, r_hip_pitch: 0.1279, r_knee: 0.7154, r_ankle_pitch: 0.752,
    r_ankle_roll: -0.1181}
- beat: 6.25
  pose: {head_pan: -0.1127, head_tilt: -0.1063, l_shoulder_pitch: 0.5816, l_shoulder_roll: 0.2514, l_elbow: 1.5428, r_shoulder_pitch: 1.1982, r_shoulder_roll: 0.2, r_elbow: 0.8128, l_hip_yaw: -0.1318, l_hip_roll: 0.1008,
    l_hip_pitch: 0.9274, l_knee: 0.4915, l_ankle_pitch: -0.2824, l_ankle_roll: -0.0163, r_hip_yaw: -0.1163, r_hip_roll: 0.1996, r_hip_pitch: 0.1176, r_knee: 0.7143, r_ankle_pitch: 0.7524, r_ankle_roll: -0.1162}
- beat: 6.375
  pose: {head_pan: -0.1118, head_tilt: -0.1092, l_shoulder_pitch: 0.6364, l_shoulder_roll: 0.2694, l_elbow: 1.5813, r_shoulder_pitch: 1.2742, r_shoulder_roll: 0.2, r_elbow: 0.8198, l_hip_yaw: -0.1193, l_hip_roll: 0.0821,
    l_hip_pitch: 0.914, l_knee: 0.4967, l_ankle_pitch: -0.2734, l_ankle_roll: -0.0092, r_hip_yaw: -0.1046, r_hip_roll: 0.1822, r_hip_pitch: 0.1082, r_knee: 0.717, r_ankle_pitch: 0.7545, r_ankle_roll: -0.1103}
- beat: 6.5
  pose: {head_pan: -0.1097, head_tilt: -0.1132, l_shoulder_pitch: 0.6745, l_shoulder_roll: 0.2889, l_elbow: 1.6303, r_shoulder_pitch: 1.3413, r_shoulder_roll: 0.2, r_elbow: 0.8331, l_hip_yaw: -0.1019, l_hip_roll: 0.0543,
    l_hip_pitch: 0.897, l_knee: 0.5004, l_ankle_pitch: -0.2631, l_ankle_roll: 0.0016, r_hip_yaw: -0.0881, r_hip_roll: 0.156, r_hip_pitch: 0.1001, r_knee: 0.7241, r_ankle_pitch: 0.7589, r_ankle_roll: -0.1011}
- beat: 6.625
  pose: {head_pan: -0.1058, head_tilt: -0.1189, l_shoulder_pitch: 0.6957, l_shoulder_roll: 0.2975, l_elbow: 1.6799, r_shoulder_pitch: 1.3953, r_shoulder_roll: 0.2, r_elbow: 0.8522, l_hip_yaw: -0.0835, l_hip_roll: 0.0203,
    l_hip_pitch: 0.8785, l_knee: 0.501, l_ankle_pitch: -0.2535, l_ankle_roll: 0.0149, r_hip_yaw: -0.0705, r_hip_roll: 0.1237, r_hip_pitch: 0.0948, r_knee: 0.7361, r_ankle_pitch: 0.7662, r_ankle_roll: -0.0893}
- beat: 6.75
  pose: {head_pan: -0.1013, head_tilt: -0.125, l_shoulder_pitch: 0.7103, l_shoulder_roll: 0.2923, l_elbow: 1.715, r_shoulder_pitch: 1.4367, r_shoulder_roll: 0.2, r_elbow: 0.8667, l_hip_yaw: -0.069, l_hip_roll: -0.0106,
    l_hip_pitch: 0.8616, l_knee: 0.5015, l_ankle_pitch: -0.245, l_ankle_roll: 0.027, r_hip_yaw: -0.0569, r_hip_roll: 0.0939, r_hip_pitch: 0.0891, r_knee: 0.7473, r_ankle_pitch: 0.7738, r_ankle_roll: -0.0782}
- beat: 6.875
  pose: {head_pan: -0.0978, head_tilt: -0.1305, l_shoulder_pitch: 0.7193, l_shoulder_roll: 0.2732, l_elbow: 1.7258, r_shoulder_pitch: 1.4582, r_shoulder_roll: 0.2, r_elbow: 0.8691, l_hip_yaw: -0.0625, l_hip_roll: -0.0303,
    l_hip_pitch: 0.8483, l_knee: 0.5062, l_ankle_pitch: -0.2364, l_ankle_roll: 0.0348, r_hip_yaw: -0.0514, r_hip_roll: 0.0747, r_hip_pitch: 0.0776, r_knee: 0.7504, r_ankle_pitch: 0.7789, r_ankle_roll: -0.0708}
- beat: 7
  pose: {head_pan: -0.0958, head_tilt: -0.1357, l_shoulder_pitch: 0.7188, l_shoulder_roll: 0.2524, l_elbow: 1.7246, r_shoulder_pitch: 1.4629, r_shoulder_roll: 0.2, r_elbow: 0.8641, l_hip_yaw: -0.0602, l_hip_roll: -0.0388,
    l_hip_pitch: 0.8385, l_knee: 0.5161, l_ankle_pitch: -0.2263, l_ankle_roll: 0.0383, r_hip_yaw: -0.0501, r_hip_roll: 0.0664, r_hip_pitch: 0.0605, r_knee: 0.7442, r_ankle_pitch: 0.7799, r_ankle_roll: -0.0674}
- beat: 7.125
  pose: {head_pan: -0.0946, head_tilt: -0.1408, l_shoulder_pitch: 0.707, l_shoulder_roll: 0.2412, l_elbow: 1.7235, r_shoulder_pitch: 1.4586, r_shoulder_roll: 0.2, r_elbow: 0.856, l_hip_yaw: -0.0568, l_hip_roll: -0.037,
    l_hip_pitch: 0.8317, l_knee: 0.5315, l_ankle_pitch: -0.2137, l_ankle_roll: 0.0378, r_hip_yaw: -0.0477, r_hip_roll: 0.0682, r_hip_pitch: 0.0397, r_knee: 0.7292, r_ankle_pitch: 0.776, r_ankle_roll: -0.0678}
- beat: 7.25
  pose: {head_pan: -0.0937, head_tilt: -0.1449, l_shoulder_pitch: 0.6941, l_shoulder_roll: 0.2386, l_elbow: 1.7272, r_shoulder_pitch: 1.4555, r_shoulder_roll: 0.2, r_elbow: 0.8496, l_hip_yaw: -0.0509, l_hip_roll: -0.0297,
    l_hip_pitch: 0.827, l_knee: 0.5499, l_ankle_pitch: -0.1998, l_ankle_roll: 0.0353, r_hip_yaw: -0.0427, r_hip_roll: 0.0755, r_hip_pitch: 0.0188, r_knee: 0.7106, r_ankle_pitch: 0.7693, r_ankle_roll: -0.0702}
- beat: 7.375
  pose: {head_pan: -0.0931, head_tilt: -0.1473, l_shoulder_pitch: 0.6904, l_shoulder_roll: 0.2391, l_elbow: 1.7336, r_shoulder_pitch: 1.4564, r_shoulder_roll: 0.2, r_elbow: 0.848, l_hip_yaw: -0.0432, l_hip_roll: -0.0201,
    l_hip_pitch: 0.8242, l_knee: 0.5682, l_ankle_pitch: -0.1864, l_ankle_roll: 0.032, r_hip_yaw: -0.0359, r_hip_roll: 0.0851, r_hip_pitch: 0.0007, r_knee: 0.6926, r_ankle_pitch: 0.7618, r_ankle_roll: -0.0735}
- beat: 7.5
  pose: {head_pan: -0.093, head_tilt: -0.1483, l_shoulder_pitch: 0.6968, l_shoulder_roll: 0.2408, l_elbow: 1.7397, r_shoulder_pitch: 1.46, r_shoulder_roll: 0.2, r_elbow: 0.8488, l_hip_yaw: -0.0352, l_hip_roll: -0.0109,
    l_hip_pitch: 0.8228, l_knee: 0.5837, l_ankle_pitch: -0.1752, l_ankle_roll: 0.0288, r_hip_yaw: -0.0284, r_hip_roll: 0.0942, r_hip_pitch: -0.0129, r_knee: 0.6781, r_ankle_pitch: 0.7551, r_ankle_roll: -0.0765}
- beat: 7.625
  pose: {head_pan: -0.0934, head_tilt: -0.1478, l_shoulder_pitch: 0.7097, l_shoulder_roll: 0.2444, l_elbow: 1.7451, r_shoulder_pitch: 1.465, r_shoulder_roll: 0.2, r_elbow: 0.8499, l_hip_yaw: -0.0276, l_hip_roll: -0.0047,
    l_hip_pitch: 0.8216, l_knee: 0.5947, l_ankle_pitch: -0.1671, l_ankle_roll: 0.0267, r_hip_yaw: -0.0213, r_hip_roll: 0.1004, r_hip_pitch: -0.0215, r_knee: 0.6687, r_ankle_pitch: 0.7503, r_ankle_roll: -0.0786}
- beat: 7.75
  pose: {head_pan: -0.094, head_tilt: -0.146, l_shoulder_pitch: 0.7242, l_shoulder_roll: 0.2477, l_elbow: 1.7511, r_shoulder_pitch: 1.4709, r_shoulder_roll: 0.2, r_elbow: 0.8525, l_hip_yaw: -0.021, l_hip_roll: -0.0036,
    l_hip_pitch: 0.8198, l_knee: 0.5994, l_ankle_pitch: -0.1628, l_ankle_roll: 0.0264, r_hip_yaw: -0.0149, r_hip_roll: 0.1015, r_hip_pitch: -0.025, r_knee: 0.6653, r_ankle_pitch: 0.7482, r_ankle_roll: -0.0789}
- beat: 7.875
  pose: {head_pan: -0.0943, head_tilt: -0.1442, l_shoulder_pitch: 0.7337, l_shoulder_roll: 0.2476, l_elbow: 1.7579, r_shoulder_pitch: 1.4759, r_shoulder_roll: 0.2, r_elbow: 0.8579, l_hip_yaw: -0.0145, l_hip_roll: -0.0092,
    l_hip_pitch: 0.8163, l_knee: 0.5975, l_ankle_pitch: -0.1619, l_ankle_roll: 0.0286, r_hip_yaw: -0.0085, r_hip_roll: 0.096, r_hip_pitch: -0.0234, r_knee: 0.6684, r_ankle_pitch: 0.7489, r_ankle_roll: -0.0767}
- beat: 8
  pose: {head_pan: -0.0941, head_tilt: -0.1438, l_shoulder_pitch: 0.7359, l_shoulder_roll: 0.2469, l_elbow: 1.7641, r_shoulder_pitch: 1.4782, r_shoulder_roll: 0.2, r_elbow: 0.864, l_hip_yaw: -0.0065, l_hip_roll: -0.02,
    l_hip_pitch: 0.8115, l_knee: 0.5909, l_ankle_pitch: -0.1632, l_ankle_roll: 0.0328, r_hip_yaw: -0.0004, r_hip_roll: 0.0853, r_hip_pitch: -0.0178, r_knee: 0.6763, r_ankle_pitch: 0.7516, r_ankle_roll: -0.0726}
- beat: 8.125
  pose: {head_pan: -0.094, head_tilt: -0.1445, l_shoulder_pitch: 0.7382, l_shoulder_roll: 0.2516, l_elbow: 1.7681, r_shoulder_pitch: 1.4792, r_shoulder_roll: 0.2, r_elbow: 0.8674, l_hip_yaw: 0.003, l_hip_roll: -0.0293,
    l_hip_pitch: 0.8083, l_knee: 0.5825, l_ankle_pitch: -0.1662, l_ankle_roll: 0.0364, r_hip_yaw: 0.0093, r_hip_roll: 0.076, r_hip_pitch: -0.0084, r_knee: 0.6854, r_ankle_pitch: 0.7535, r_ankle_roll: -0.069}
- beat: 8.25
  pose: {head_pan: -0.0941, head_tilt: -0.1457, l_shoulder_pitch: 0.7442, l_shoulder_roll: 0.2632, l_elbow: 1.7708, r_shoulder_pitch: 1.4811, r_shoulder_roll: 0.2, r_elbow: 0.8669, l_hip_yaw: 0.013, l_hip_roll: -0.0322,
    l_hip_pitch: 0.8095, l_knee: 0.5735, l_ankle_pitch: -0.1711, l_ankle_roll: 0.0375, r_hip_yaw: 0.0198, r_hip_roll: 0.0729, r_hip_pitch: 0.0052, r_knee: 0.693, r_ankle_pitch: 0.7528, r_ankle_roll: -0.0678}
- beat: 8.375
  pose: {head_pan: -0.095, head_tilt: -0.1483, l_shoulder_pitch: 0.7482, l_shoulder_roll: 0.2755, l_elbow: 1.7737, r_shoulder_pitch: 1.4843, r_shoulder_roll: 0.2, r_elbow: 0.8642, l_hip_yaw: 0.0233, l_hip_roll: -0.0289,
    l_hip_pitch: 0.8139, l_knee: 0.5668, l_ankle_pitch: -0.1758, l_ankle_roll: 0.0363, r_hip_yaw: 0.0308, r_hip_roll: 0.0759, r_hip_pitch: 0.0192, r_knee: 0.6971, r_ankle_pitch: 0.7494, r_ankle_roll: -0.0688}
- beat: 8.5
  pose: {head_pan: -0.0972, head_tilt: -0.1534, l_shoulder_pitch: 0.7457, l_shoulder_roll: 0.2813, l_elbow: 1.7761, r_shoulder_pitch: 1.4883, r_shoulder_roll: 0.2, r_elbow: 0.8616, l_hip_yaw: 0.0331, l_hip_roll: -0.0207,
    l_hip_pitch: 0.8192, l_knee: 0.5658, l_ankle_pitch: -0.1773, l_ankle_roll: 0.0334, r_hip_yaw: 0.0411, r_hip_roll: 0.0838, r_hip_pitch: 0.0279, r_knee: 0.6954, r_ankle_pitch: 0.7438, r_ankle_roll: -0.0714}
- beat: 8.625
  pose: {head_pan: -0.0999, head_tilt: -0.158, l_shoulder_pitch: 0.7423, l_shoulder_roll: 0.2815, l_elbow: 1.7762, r_shoulder_pitch: 1.4944, r_shoulder_roll: 0.2, r_elbow: 0.8592, l_hip_yaw: 0.0406, l_hip_roll: -0.0112,
    l_hip_pitch: 0.8235, l_knee: 0.5691, l_ankle_pitch: -0.176, l_ankle_roll: 0.0301, r_hip_yaw: 0.0488, r_hip_roll: 0.093, r_hip_pitch: 0.0307, r_knee: 0.6899, r_ankle_pitch: 0.7379, r_ankle_roll: -0.0744}
- beat: 8.75
  pose: {head_pan: -0.102, head_tilt: -0.1588, l_shoulder_pitch: 0.7471, l_shoulder_roll: 0.2804, l_elbow: 1.773, r_shoulder_pitch: 1.5056, r_shoulder_roll: 0.2, r_elbow: 0.856, l_hip_yaw: 0.0442, l_hip_roll: -0.0032,
    l_hip_pitch: 0.8264, l_knee: 0.5733, l_ankle_pitch: -0.1741, l_ankle_roll: 0.0272, r_hip_yaw: 0.0524, r_hip_roll: 0.1007, r_hip_pitch: 0.03, r_knee: 0.6843, r_ankle_pitch: 0.7336, r_ankle_roll: -0.0771}
- beat: 8.875
  pose: {head_pan: -0.1032, head_tilt: -0.1571, l_shoulder_pitch: 0.7592, l_shoulder_roll: 0.2797, l_elbow: 1.7693, r_shoulder_pitch: 1.5196, r_shoulder_roll: 0.2, r_elbow: 0.8536, l_hip_yaw: 0.0456, l_hip_roll: 0.0016,
    l_hip_pitch: 0.8282, l_knee: 0.5755, l_ankle_pitch: -0.1733, l_ankle_roll: 0.0255, r_hip_yaw: 0.0539, r_hip_roll: 0.1054, r_hip_pitch: 0.0297, r_knee: 0.6811, r_ankle_pitch: 0.7312, r_ankle_roll: -0.0787}
- beat: 9
  pose: {head_pan: -0.1039, head_tilt: -0.1563, l_shoulder_pitch: 0.7707, l_shoulder_roll: 0.2797, l_elbow: 1.7707, r_shoulder_pitch: 1.5307, r_shoulder_roll: 0.2, r_elbow: 0.856, l_hip_yaw: 0.0485, l_hip_roll: 0.0014,
    l_hip_pitch: 0.8277, l_knee: 0.576, l_ankle_pitch: -0.1725, l_ankle_roll: 0.0256, r_hip_yaw: 0.0568, r_hip_roll: 0.1051, r_hip_pitch: 0.0299, r_knee: 0.6809, r_ankle_pitch: 0.7306, r_ankle_roll: -0.0785}
- beat: 9.125
  pose: {head_pan: -0.1044, head_tilt: -0.1576, l_shoulder_pitch: 0.7731, l_shoulder_roll: 0.2813, l_elbow: 1.7789, r_shoulder_pitch: 1.5348, r_shoulder_roll: 0.2, r_elbow: 0.8641, l_hip_yaw: 0.0562, l_hip_roll: -0.0031,
    l_hip_pitch: 0.8237, l_knee: 0.5773, l_ankle_pitch: -0.1692, l_ankle_roll: 0.0273, r_hip_yaw: 0.0642, r_hip_roll: 0.1005, r_hip_pitch: 0.0286, r_knee: 0.6816, r_ankle_pitch: 0.7306, r_ankle_roll: -0.0766}
- beat: 9.25
  pose: {head_pan: -0.1047, head_tilt: -0.1603, l_shoulder_pitch: 0.7654, l_shoulder_roll: 0.2827, l_elbow: 1.7886, r_shoulder_pitch: 1.5304, r_shoulder_roll: 0.2, r_elbow: 0.8742, l_hip_yaw: 0.0698, l_hip_roll: -0.0119,
    l_hip_pitch: 0.8156, l_knee: 0.5805, l_ankle_pitch: -0.1624, l_ankle_roll: 0.0308, r_hip_yaw: 0.0773, r_hip_roll: 0.0914, r_hip_pitch: 0.0245, r_knee: 0.6827, r_ankle_pitch: 0.7311, r_ankle_roll: -0.0728}
- beat: 9.375
  pose: {head_pan: -0.1045, head_tilt: -0.162, l_shoulder_pitch: 0.7565, l_shoulder_roll: 0.2783, l_elbow: 1.7902, r_shoulder_pitch: 1.5217, r_shoulder_roll: 0.2, r_elbow: 0.8794, l_hip_yaw: 0.0847, l_hip_roll: -0.0238,
    l_hip_pitch: 0.8046, l_knee: 0.5846, l_ankle_pitch: -0.154, l_ankle_roll: 0.0354, r_hip_yaw: 0.0915, r_hip_roll: 0.0791, r_hip_pitch: 0.0179, r_knee: 0.6846, r_ankle_pitch: 0.7328, r_ankle_roll: -0.0677}
- beat: 9.5
  pose: {head_pan: -0.1032, head_tilt: -0.1616, l_shoulder_pitch: 0.7514, l_shoulder_roll: 0.2638, l_elbow: 1.7807, r_shoulder_pitch: 1.5117, r_shoulder_roll: 0.2, r_elbow: 0.8793, l_hip_yaw: 0.0968, l_hip_roll: -0.0392,
    l_hip_pitch: 0.7922, l_knee: 0.5862, l_ankle_pitch: -0.1471, l_ankle_roll: 0.0414, r_hip_yaw: 0.1028, r_hip_roll: 0.0633, r_hip_pitch: 0.0115, r_knee: 0.6894, r_ankle_pitch: 0.7369, r_ankle_roll: -0.0614}
- beat: 9.625
  pose: {head_pan: -0.101, head_tilt: -0.1597, l_shoulder_pitch: 0.7489, l_shoulder_roll: 0.2435, l_elbow: 1.7661, r_shoulder_pitch: 1.5028, r_shoulder_roll: 0.2, r_elbow: 0.8803, l_hip_yaw: 0.1054, l_hip_roll: -0.057,
    l_hip_pitch: 0.7807, l_knee: 0.5832, l_ankle_pitch: -0.1438, l_ankle_roll: 0.0482, r_hip_yaw: 0.1109, r_hip_roll: 0.0452, r_hip_pitch: 0.009, r_knee: 0.6981, r_ankle_pitch: 0.7428, r_ankle_roll: -0.0542}
- beat: 9.75
  pose: {head_pan: -0.0985, head_tilt: -0.1575, l_shoulder_pitch: 0.7454, l_shoulder_roll: 0.2215, l_elbow: 1.7493, r_shoulder_pitch: 1.4932, r_shoulder_roll: 0.2, r_elbow: 0.8827, l_hip_yaw: 0.1109, l_hip_roll: -0.074,
    l_hip_pitch: 0.7717, l_knee: 0.5775, l_ankle_pitch: -0.1435, l_ankle_roll: 0.0547, r_hip_yaw: 0.1161, r_hip_roll: 0.0279, r_hip_pitch: 0.0099, r_knee: 0.7084, r_ankle_pitch: 0.7491, r_ankle_roll: -0.0474}
- beat: 9.875
  pose: {head_pan: -0.096, head_tilt: -0.1557, l_shoulder_pitch: 0.7359, l_shoulder_roll: 0.1986, l_elbow: 1.7302, r_shoulder_pitch: 1.4776, r_shoulder_roll: 0.2, r_elbow: 0.8821, l_hip_yaw: 0.1144, l_hip_roll: -0.087,
    l_hip_pitch: 0.7652, l_knee: 0.5727, l_ankle_pitch: -0.1438, l_ankle_roll: 0.0597, r_hip_yaw: 0.1194, r_hip_roll: 0.0147, r_hip_pitch: 0.0111, r_knee: 0.7166, r_ankle_pitch: 0.7541, r_ankle_roll: -0.0421}
- beat: 10
  pose: {head_pan: -0.094, head_tilt: -0.1545, l_shoulder_pitch: 0.7137, l_shoulder_roll: 0.1746, l_elbow: 1.709, r_shoulder_pitch: 1.4508, r_shoulder_roll: 0.2, r_elbow: 0.8751, l_hip_yaw: 0.1187, l_hip_roll: -0.0943,
    l_hip_pitch: 0.7612, l_knee: 0.5706, l_ankle_pitch: -0.1431, l_ankle_roll: 0.0627, r_hip_yaw: 0.1235, r_hip_roll: 0.0071, r_hip_pitch: 0.0118, r_knee: 0.721, r_ankle_pitch: 0.7565, r_ankle_roll: -0.0388}
- beat: 10.125
  pose: {head_pan: -0.0933, head_tilt: -0.1523, l_shoulder_pitch: 0.6752, l_shoulder_roll: 0.1503, l_elbow: 1.6842, r_shoulder_pitch: 1.4095, r_shoulder_roll: 0.2, r_elbow: 0.8581, l_hip_yaw: 0.1268, l_hip_roll: -0.0959,
    l_hip_pitch: 0.7592, l_knee: 0.5716, l_ankle_pitch: -0.1407, l_ankle_roll: 0.0636, r_hip_yaw: 0.1315, r_hip_roll: 0.0051, r_hip_pitch: 0.0123, r_knee: 0.721, r_ankle_pitch: 0.7553, r_ankle_roll: -0.0375}
- beat: 10.25
  pose: {head_pan: -0.0939, head_tilt: -0.1475, l_shoulder_pitch: 0.6246, l_shoulder_roll: 0.1281, l_elbow: 1.652, r_shoulder_pitch: 1.3541, r_shoulder_roll: 0.2, r_elbow: 0.8332, l_hip_yaw: 0.139, l_hip_roll: -0.0924,
    l_hip_pitch: 0.7592, l_knee: 0.575, l_ankle_pitch: -0.1369, l_ankle_roll: 0.0626, r_hip_yaw: 0.1437, r_hip_roll: 0.0078, r_hip_pitch: 0.0135, r_knee: 0.7173, r_ankle_pitch: 0.7509, r_ankle_roll: -0.0378}
- beat: 10.375
  pose: {head_pan: -0.0959, head_tilt: -0.1398, l_shoulder_pitch: 0.5696, l_shoulder_roll: 0.1106, l_elbow: 1.6068, r_shoulder_pitch: 1.2844, r_shoulder_roll: 0.1996, r_elbow: 0.8088, l_hip_yaw: 0.1525,
    l_hip_roll: -0.0842, l_hip_pitch: 0.7621, l_knee: 0.5796, l_ankle_pitch: -0.133, l_ankle_roll: 0.0598, r_hip_yaw: 0.1574, r_hip_roll: 0.0152, r_hip_pitch: 0.0161, r_knee: 0.7107, r_ankle_pitch: 0.7439,
    r_ankle_roll: -0.0397}
- beat: 10.5
  pose: {head_pan: -0.0979, head_tilt: -0.1304, l_shoulder_pitch: 0.5205, l_shoulder_roll: 0.0974, l_elbow: 1.5485, r_shoulder_pitch: 1.2046, r_shoulder_roll: 0.1969, r_elbow: 0.7918, l_hip_yaw: 0.1634,
    l_hip_roll: -0.0739, l_hip_pitch: 0.768, l_knee: 0.5831, l_ankle_pitch: -0.1311, l_ankle_roll: 0.0563, r_hip_yaw: 0.1687, r_hip_roll: 0.0247, r_hip_pitch: 0.0211, r_knee: 0.7037, r_ankle_pitch: 0.7363,
    r_ankle_roll: -0.0425}
- beat: 10.625
  pose: {head_pan: -0.0978, head_tilt: -0.1197, l_shoulder_pitch: 0.4851, l_shoulder_roll: 0.0856, l_elbow: 1.4825, r_shoulder_pitch: 1.123, r_shoulder_roll: 0.1861, r_elbow: 0.782, l_hip_yaw: 0.1703, l_hip_roll: -0.0653,
    l_hip_pitch: 0.7762, l_knee: 0.5822, l_ankle_pitch: -0.1331, l_ankle_roll: 0.0535, r_hip_yaw: 0.1763, r_hip_roll: 0.0329, r_hip_pitch: 0.0307, r_knee: 0.6997, r_ankle_pitch: 0.7298, r_ankle_roll: -0.0448}
- beat: 10.75
  pose: {head_pan: -0.0948, head_tilt: -0.1096, l_shoulder_pitch: 0.4598, l_shoulder_roll: 0.0712, l_elbow: 1.4209, r_shoulder_pitch: 1.0496, r_shoulder_roll: 0.1666, r_elbow: 0.7741, l_hip_yaw: 0.1767,
    l_hip_roll: -0.061, l_hip_pitch: 0.7851, l_knee: 0.5759, l_ankle_pitch: -0.1386, l_ankle_roll: 0.0525, r_hip_yaw: 0.1836, r_hip_roll: 0.0365, r_hip_pitch: 0.0461, r_knee: 0.7003, r_ankle_pitch: 0.7248,
    r_ankle_roll: -0.0453}
- beat: 10.875
  pose: {head_pan: -0.0905, head_tilt: -0.1031, l_shoulder_pitch: 0.4391, l_shoulder_roll: 0.0553, l_elbow: 1.3716, r_shoulder_pitch: 0.9896, r_shoulder_roll: 0.1452, r_elbow: 0.7669, l_hip_yaw: 0.1851,
    l_hip_roll: -0.0621, l_hip_pitch: 0.7935, l_knee: 0.5651, l_ankle_pitch: -0.1464, l_ankle_roll: 0.0535, r_hip_yaw: 0.1931, r_hip_roll: 0.0346, r_hip_pitch: 0.0663, r_knee: 0.7058, r_ankle_pitch: 0.7214,
    r_ankle_roll: -0.0436}
- beat: 11
  pose: {head_pan: -0.0867, head_tilt: -0.1001, l_shoulder_pitch: 0.4234, l_shoulder_roll: 0.0452, l_elbow: 1.328, r_shoulder_pitch: 0.9394, r_shoulder_roll: 0.1295, r_elbow: 0.757, l_hip_yaw: 0.1942, l_hip_roll: -0.0654,
    l_hip_pitch: 0.8015, l_knee: 0.5529, l_ankle_pitch: -0.1549, l_ankle_roll: 0.055, r_hip_yaw: 0.2032, r_hip_roll: 0.0304, r_hip_pitch: 0.0882, r_knee: 0.7136, r_ankle_pitch: 0.7189, r_ankle_roll: -0.0413}
- beat: 11.125
  pose: {head_pan: -0.0834, head_tilt: -0.0975, l_shoulder_pitch: 0.419, l_shoulder_roll: 0.05, l_elbow: 1.2863, r_shoulder_pitch: 0.8996, r_shoulder_roll: 0.1264, r_elbow: 0.7363, l_hip_yaw: 0.2012, l_hip_roll: -0.0676,
    l_hip_pitch: 0.8116, l_knee: 0.5388, l_ankle_pitch: -0.1658, l_ankle_roll: 0.0556, r_hip_yaw: 0.2114, r_hip_roll: 0.0274, r_hip_pitch: 0.1132, r_knee: 0.7232, r_ankle_pitch: 0.7167, r_ankle_roll: -0.04}
- beat: 11.25
  pose: {head_pan: -0.0805, head_tilt: -0.0928, l_shoulder_pitch: 0.4201, l_shoulder_roll: 0.0662, l_elbow: 1.2485, r_shoulder_pitch: 0.8672, r_shoulder_roll: 0.1346, r_elbow: 0.7052, l_hip_yaw: 0.205,
    l_hip_roll: -0.0671, l_hip_pitch: 0.8243, l_knee: 0.5239, l_ankle_pitch: -0.1787, l_ankle_roll: 0.0549, r_hip_yaw: 0.2165, r_hip_roll: 0.0275, r_hip_pitch: 0.1402, r_knee: 0.7331, r_ankle_pitch: 0.7144,
    r_ankle_roll: -0.0404}
- beat: 11.375
  pose: {head_pan: -0.0797, head_tilt: -0.0889, l_shoulder_pitch: 0.4205, l_shoulder_roll: 0.0851, l_elbow: 1.2168, r_shoulder_pitch: 0.8383, r_shoulder_roll: 0.1462, r_elbow: 0.6733, l_hip_yaw: 0.2032,
    l_hip_roll: -0.0626, l_hip_pitch: 0.8378, l_knee: 0.512, l_ankle_pitch: -0.1907, l_ankle_roll: 0.0526, r_hip_yaw: 0.216, r_hip_roll: 0.0319, r_hip_pitch: 0.1625, r_knee: 0.7398, r_ankle_pitch: 0.7121,
    r_ankle_roll: -0.0427}
- beat: 11.5
  pose: {head_pan: -0.0818, head_tilt: -0.0879, l_shoulder_pitch: 0.4155, l_shoulder_roll: 0.0971, l_elbow: 1.1914, r_shoulder_pitch: 0.8076, r_shoulder_roll: 0.1502, r_elbow: 0.6566, l_hip_yaw: 0.1966,
    l_hip_roll: -0.0548, l_hip_pitch: 0.8497, l_knee: 0.5053, l_ankle_pitch: -0.1994, l_ankle_roll: 0.0496, r_hip_yaw: 0.2105, r_hip_roll: 0.0401, r_hip_pitch: 0.1761, r_knee: 0.7411, r_ankle_pitch: 0.7098,
    r_ankle_roll: -0.0463}
- beat: 11.625
  pose: {head_pan: -0.086, head_tilt: -0.0879, l_shoulder_pitch: 0.4044, l_shoulder_roll: 0.1012, l_elbow: 1.1782, r_shoulder_pitch: 0.7793, r_shoulder_roll: 0.1453, r_elbow: 0.6598, l_hip_yaw: 0.1881,
    l_hip_roll: -0.0447, l_hip_pitch: 0.86, l_knee: 0.5027, l_ankle_pitch: -0.2053, l_ankle_roll: 0.0461, r_hip_yaw: 0.2027, r_hip_roll: 0.0507, r_hip_pitch: 0.1829, r_knee: 0.7378, r_ankle_pitch: 0.707,
    r_ankle_roll: -0.0505}
- beat: 11.75
  pose: {head_pan: -0.0905, head_tilt: -0.087, l_shoulder_pitch: 0.3964, l_shoulder_roll: 0.1015, l_elbow: 1.174, r_shoulder_pitch: 0.7619, r_shoulder_roll: 0.1386, r_elbow: 0.67, l_hip_yaw: 0.1795, l_hip_roll: -0.034,
    l_hip_pitch: 0.8706, l_knee: 0.4995, l_ankle_pitch: -0.2117, l_ankle_roll: 0.0425, r_hip_yaw: 0.1949, r_hip_roll: 0.062, r_hip_pitch: 0.1904, r_knee: 0.7349, r_ankle_pitch: 0.7042, r_ankle_roll: -0.0547}
- beat: 11.875
  pose: {head_pan: -0.0941, head_tilt: -0.0856, l_shoulder_pitch: 0.4005, l_shoulder_roll: 0.0963, l_elbow: 1.1719, r_shoulder_pitch: 0.7602, r_shoulder_roll: 0.1327, r_elbow: 0.6776, l_hip_yaw: 0.169,
    l_hip_roll: -0.0243, l_hip_pitch: 0.8823, l_knee: 0.4926, l_ankle_pitch: -0.2216, l_ankle_roll: 0.0394, r_hip_yaw: 0.1855, r_hip_roll: 0.0722, r_hip_pitch: 0.2023, r_knee: 0.7366, r_ankle_pitch: 0.7029,
    r_ankle_roll: -0.0585}
- beat: 12
  pose: {head_pan: -0.0969, head_tilt: -0.0842, l_shoulder_pitch: 0.4142, l_shoulder_roll: 0.0835, l_elbow: 1.1692, r_shoulder_pitch: 0.7705, r_shoulder_roll: 0.1262, r_elbow: 0.6822, l_hip_yaw: 0.1551,
    l_hip_roll: -0.0177, l_hip_pitch: 0.8935, l_knee: 0.4828, l_ankle_pitch: -0.2338, l_ankle_roll: 0.0376, r_hip_yaw: 0.1725, r_hip_roll: 0.0797, r_hip_pitch: 0.2164, r_knee: 0.7436, r_ankle_pitch: 0.7047,
    r_ankle_roll: -0.0613}
- beat: 12.125
  pose: {head_pan: -0.0998, head_tilt: -0.0827, l_shoulder_pitch: 0.4303, l_shoulder_roll: 0.0657, l_elbow: 1.1665, r_shoulder_pitch: 0.7871, r_shoulder_roll: 0.1191, r_elbow: 0.6848, l_hip_yaw: 0.1374,
    l_hip_roll: -0.0156, l_hip_pitch: 0.9011, l_knee: 0.4732, l_ankle_pitch: -0.2451, l_ankle_roll: 0.0375, r_hip_yaw: 0.1557, r_hip_roll: 0.0828, r_hip_pitch: 0.227, r_knee: 0.7537, r_ankle_pitch: 0.7102,
    r_ankle_roll: -0.0626}
- beat: 12.25
  pose: {head_pan: -0.1021, head_tilt: -0.0812, l_shoulder_pitch: 0.4452, l_shoulder_roll: 0.0493, l_elbow: 1.163, r_shoulder_pitch: 0.8048, r_shoulder_roll: 0.1132, r_elbow: 0.6845, l_hip_yaw: 0.1171,
    l_hip_roll: -0.0189, l_hip_pitch: 0.9027, l_knee: 0.4665, l_ankle_pitch: -0.2528, l_ankle_roll: 0.0391, r_hip_yaw: 0.1356, r_hip_roll: 0.0808, r_hip_pitch: 0.2296, r_knee: 0.7648, r_ankle_pitch: 0.7192,
    r_ankle_roll: -0.0623}
- beat: 12.375
  pose: {head_pan: -0.1026, head_tilt: -0.0809, l_shoulder_pitch: 0.457, l_shoulder_roll: 0.0401, l_elbow: 1.1599, r_shoulder_pitch: 0.8197, r_shoulder_roll: 0.1104, r_elbow: 0.6827, l_hip_yaw: 0.0951,
    l_hip_roll: -0.027, l_hip_pitch: 0.899, l_knee: 0.4626, l_ankle_pitch: -0.2568, l_ankle_roll: 0.0421, r_hip_yaw: 0.1135, r_hip_roll: 0.0741, r_hip_pitch: 0.2248, r_knee: 0.7756, r_ankle_pitch: 0.7308,
    r_ankle_roll: -0.0606}
- beat: 12.5
  pose: {head_pan: -0.1006, head_tilt: -0.083, l_shoulder_pitch: 0.4632, l_shoulder_roll: 0.0384, l_elbow: 1.1597, r_shoulder_pitch: 0.8301, r_shoulder_roll: 0.1106, r_elbow: 0.6831, l_hip_yaw: 0.0717,
    l_hip_roll: -0.0374, l_hip_pitch: 0.8928, l_knee: 0.4603, l_ankle_pitch: -0.259, l_ankle_roll: 0.0456, r_hip_yaw: 0.0896, r_hip_roll: 0.0649, r_hip_pitch: 0.2158, r_knee: 0.786, r_ankle_pitch: 0.7437,
    r_ankle_roll: -0.0583}
- beat: 12.625
  pose: {head_pan: -0.0983, head_tilt: -0.0872, l_shoulder_pitch: 0.4635, l_shoulder_roll: 0.0386, l_elbow: 1.162, r_shoulder_pitch: 0.8364, r_shoulder_roll: 0.1106, r_elbow: 0.6879, l_hip_yaw: 0.0452,
    l_hip_roll: -0.0454, l_hip_pitch: 0.8875, l_knee: 0.4591, l_ankle_pitch: -0.2612, l_ankle_roll: 0.048, r_hip_yaw: 0.0626, r_hip_roll: 0.058, r_hip_pitch: 0.2048, r_knee: 0.7939, r_ankle_pitch: 0.7563,
    r_ankle_roll: -0.0568}
- beat: 12.75
  pose: {head_pan: -0.0975, head_tilt: -0.0907, l_shoulder_pitch: 0.4584, l_shoulder_roll: 0.0353, l_elbow: 1.1646, r_shoulder_pitch: 0.8375, r_shoulder_roll: 0.1082, r_elbow: 0.6956, l_hip_yaw: 0.0131,
    l_hip_roll: -0.0456, l_hip_pitch: 0.8856, l_knee: 0.4595, l_ankle_pitch: -0.2642, l_ankle_roll: 0.0477, r_hip_yaw: 0.0301, r_hip_roll: 0.0586, r_hip_pitch: 0.1911, r_knee: 0.7959, r_ankle_pitch: 0.7667,
    r_ankle_roll: -0.0578}
- beat: 12.875
  pose: {head_pan: -0.0976, head_tilt: -0.092, l_shoulder_pitch: 0.4473, l_shoulder_roll: 0.0304, l_elbow: 1.1703, r_shoulder_pitch: 0.8338, r_shoulder_roll: 0.1073, r_elbow: 0.701, l_hip_yaw: -0.0226,
    l_hip_roll: -0.0375, l_hip_pitch: 0.8868, l_knee: 0.4624, l_ankle_pitch: -0.2671, l_ankle_roll: 0.0442, r_hip_yaw: -0.006, r_hip_roll: 0.067, r_hip_pitch: 0.1743, r_knee: 0.7909, r_ankle_pitch: 0.774,
    r_ankle_roll: -0.0616}
- beat: 13
  pose: {head_pan: -0.0971, head_tilt: -0.0909, l_shoulder_pitch: 0.4277, l_shoulder_roll: 0.0311, l_elbow: 1.1852, r_shoulder_pitch: 0.8278, r_shoulder_roll: 0.1127, r_elbow: 0.7029, l_hip_yaw: -0.0576,
    l_hip_roll: -0.0224, l_hip_pitch: 0.8902, l_knee: 0.4681, l_ankle_pitch: -0.2688, l_ankle_roll: 0.0378, r_hip_yaw: -0.0414, r_hip_roll: 0.0819, r_hip_pitch: 0.1552, r_knee: 0.7787, r_ankle_pitch: 0.7773,
    r_ankle_roll: -0.0677}
- beat: 13.125
  pose: {head_pan: -0.0957, head_tilt: -0.0884, l_shoulder_pitch: 0.4073, l_shoulder_roll: 0.0378, l_elbow: 1.2059, r_shoulder_pitch: 0.8249, r_shoulder_roll: 0.122, r_elbow: 0.7047, l_hip_yaw: -0.0889,
    l_hip_roll: -0.0047, l_hip_pitch: 0.8948, l_knee: 0.4743, l_ankle_pitch: -0.2702, l_ankle_roll: 0.0303, r_hip_yaw: -0.0732, r_hip_roll: 0.0989, r_hip_pitch: 0.1374, r_knee: 0.7647, r_ankle_pitch: 0.7782,
    r_ankle_roll: -0.0744}
- beat: 13.25
  pose: {head_pan: -0.0936, head_tilt: -0.0855, l_shoulder_pitch: 0.3973, l_shoulder_roll: 0.0459, l_elbow: 1.224, r_shoulder_pitch: 0.8286, r_shoulder_roll: 0.1322, r_elbow: 0.7047, l_hip_yaw: -0.1147,
    l_hip_roll: 0.013, l_hip_pitch: 0.9007, l_knee: 0.4782, l_ankle_pitch: -0.273, l_ankle_roll: 0.0227, r_hip_yaw: -0.0992, r_hip_roll: 0.1155, r_hip_pitch: 0.1257, r_knee: 0.7535, r_ankle_pitch: 0.7782,
    r_ankle_roll: -0.0809}
- beat: 13.375
  pose: {head_pan: -0.0917, head_tilt: -0.0834, l_shoulder_pitch: 0.3965, l_shoulder_roll: 0.0507, l_elbow: 1.2357, r_shoulder_pitch: 0.8352, r_shoulder_roll: 0.141, r_elbow: 0.7002, l_hip_yaw: -0.1354,
    l_hip_roll: 0.0289, l_hip_pitch: 0.9072, l_knee: 0.4797, l_ankle_pitch: -0.2771, l_ankle_roll: 0.0159, r_hip_yaw: -0.12, r_hip_roll: 0.1303, r_hip_pitch: 0.1195, r_knee: 0.746, r_ankle_pitch: 0.7781,
    r_ankle_roll: -0.0866}
- beat: 13.5
  pose: {head_pan: -0.0904, head_tilt: -0.083, l_shoulder_pitch: 0.3992, l_shoulder_roll: 0.0505, l_elbow: 1.2402, r_shoulder_pitch: 0.8412, r_shoulder_roll: 0.1454, r_elbow: 0.6911, l_hip_yaw: -0.15, l_hip_roll: 0.0421,
    l_hip_pitch: 0.9128, l_knee: 0.4807, l_ankle_pitch: -0.2804, l_ankle_roll: 0.0105, r_hip_yaw: -0.1346, r_hip_roll: 0.1425, r_hip_pitch: 0.1159, r_knee: 0.7404, r_ankle_pitch: 0.7775, r_ankle_roll: -0.0911}
- beat: 13.625
  pose: {head_pan: -0.0896, head_tilt: -0.0833, l_shoulder_pitch: 0.4025, l_shoulder_roll: 0.0484, l_elbow: 1.2398, r_shoulder_pitch: 0.8454, r_shoulder_roll: 0.1455, r_elbow: 0.6813, l_hip_yaw: -0.1596,
    l_hip_roll: 0.0548, l_hip_pitch: 0.9172, l_knee: 0.4841, l_ankle_pitch: -0.2812, l_ankle_roll: 0.0055, r_hip_yaw: -0.1443, r_hip_roll: 0.1543, r_hip_pitch: 0.1107, r_knee: 0.7324, r_ankle_pitch: 0.775,
    r_ankle_roll: -0.0951}
- beat: 13.75
  pose: {head_pan: -0.0892, head_tilt: -0.0837, l_shoulder_pitch: 0.407, l_shoulder_roll: 0.0466, l_elbow: 1.2352, r_shoulder_pitch: 0.8462, r_shoulder_roll: 0.1422, r_elbow: 0.6766, l_hip_yaw: -0.1639,
    l_hip_roll: 0.0701, l_hip_pitch: 0.9215, l_knee: 0.4913, l_ankle_pitch: -0.2791, l_ankle_roll: -0.0002, r_hip_yaw: -0.1487, r_hip_roll: 0.1687, r_hip_pitch: 0.1033, r_knee: 0.7194, r_ankle_pitch: 0.7691,
    r_ankle_roll: -0.1}
- beat: 13.875
  pose: {head_pan: -0.089, head_tilt: -0.0842, l_shoulder_pitch: 0.4096, l_shoulder_roll: 0.0459, l_elbow: 1.2299, r_shoulder_pitch: 0.8423, r_shoulder_roll: 0.1387, r_elbow: 0.6759, l_hip_yaw: -0.1629,
    l_hip_roll: 0.0868, l_hip_pitch: 0.9262, l_knee: 0.5005, l_ankle_pitch: -0.2751, l_ankle_roll: -0.0062, r_hip_yaw: -0.1478, r_hip_roll: 0.1847, r_hip_pitch: 0.0958, r_knee: 0.7038, r_ankle_pitch: 0.7607,
    r_ankle_roll: -0.1052}
- beat: 14
  pose: {head_pan: -0.0879, head_tilt: -0.0852, l_shoulder_pitch: 0.4081, l_shoulder_roll: 0.0475, l_elbow: 1.2255, r_shoulder_pitch: 0.8354, r_shoulder_roll: 0.1388, r_elbow: 0.6726, l_hip_yaw: -0.1542,
    l_hip_roll: 0.0997, l_hip_pitch: 0.9299, l_knee: 0.5092, l_ankle_pitch: -0.27, l_ankle_roll: -0.0106, r_hip_yaw: -0.1392, r_hip_roll: 0.1973, r_hip_pitch: 0.0913, r_knee: 0.6899, r_ankle_pitch: 0.7515,
    r_ankle_roll: -0.1093}
- beat: 14.125
  pose: {head_pan: -0.0854, head_tilt: -0.0854, l_shoulder_pitch: 0.4059, l_shoulder_roll: 0.052, l_elbow: 1.2214, r_shoulder_pitch: 0.8294, r_shoulder_roll: 0.142, r_elbow: 0.6674, l_hip_yaw: -0.1375,
    l_hip_roll: 0.105, l_hip_pitch: 0.9315, l_knee: 0.514, l_ankle_pitch: -0.2655, l_ankle_roll: -0.0121, r_hip_yaw: -0.1222, r_hip_roll: 0.203, r_hip_pitch: 0.0931, r_knee: 0.6822, r_ankle_pitch: 0.7434,
    r_ankle_roll: -0.1112}
- beat: 14.25
  pose: {head_pan: -0.0815, head_tilt: -0.0831, l_shoulder_pitch: 0.4048, l_shoulder_roll: 0.0566, l_elbow: 1.2169, r_shoulder_pitch: 0.8245, r_shoulder_roll: 0.1431, r_elbow: 0.6673, l_hip_yaw: -0.1139,
    l_hip_roll: 0.1007, l_hip_pitch: 0.9304, l_knee: 0.5134, l_ankle_pitch: -0.2625, l_ankle_roll: -0.0097, r_hip_yaw: -0.0982, r_hip_roll: 0.1996, r_hip_pitch: 0.1019, r_knee: 0.6828, r_ankle_pitch: 0.7377,
    r_ankle_roll: -0.1099}
- beat: 14.375
  pose: {head_pan: -0.0761, head_tilt: -0.0786, l_shoulder_pitch: 0.4024, l_shoulder_roll: 0.0568, l_elbow: 1.2107, r_shoulder_pitch: 0.8175, r_shoulder_roll: 0.1376, r_elbow: 0.6752, l_hip_yaw: -0.0875,
    l_hip_roll: 0.0886, l_hip_pitch: 0.9261, l_knee: 0.5106, l_ankle_pitch: -0.2593, l_ankle_roll: -0.0043, r_hip_yaw: -0.0715, r_hip_roll: 0.1887, r_hip_pitch: 0.1122, r_knee: 0.6883, r_ankle_pitch: 0.7344,
    r_ankle_roll: -0.1057}
- beat: 14.5
  pose: {head_pan: -0.0697, head_tilt: -0.0736, l_shoulder_pitch: 0.397, l_shoulder_roll: 0.0524, l_elbow: 1.2035, r_shoulder_pitch: 0.8104, r_shoulder_roll: 0.1274, r_elbow: 0.6859, l_hip_yaw: -0.0615,
    l_hip_roll: 0.073, l_hip_pitch: 0.9193, l_knee: 0.5095, l_ankle_pitch: -0.2541, l_ankle_roll: 0.0025, r_hip_yaw: -0.0454, r_hip_roll: 0.1743, r_hip_pitch: 0.1192, r_knee: 0.6938, r_ankle_pitch: 0.7323,
    r_ankle_roll: -0.1}
- beat: 14.625
  pose: {head_pan: -0.0642, head_tilt: -0.0687, l_shoulder_pitch: 0.3929, l_shoulder_roll: 0.0485, l_elbow: 1.1985, r_shoulder_pitch: 0.8092, r_shoulder_roll: 0.1201, r_elbow: 0.6928, l_hip_yaw: -0.0364,
    l_hip_roll: 0.0585, l_hip_pitch: 0.9121, l_knee: 0.5098, l_ankle_pitch: -0.2481, l_ankle_roll: 0.0087, r_hip_yaw: -0.0203, r_hip_roll: 0.1606, r_hip_pitch: 0.1239, r_knee: 0.6979, r_ankle_pitch: 0.73,
    r_ankle_roll: -0.0946}
- beat: 14.75
  pose: {head_pan: -0.061, head_tilt: -0.0633, l_shoulder_pitch: 0.3961, l_shoulder_roll: 0.0498, l_elbow: 1.1987, r_shoulder_pitch: 0.8158, r_shoulder_roll: 0.1192, r_elbow: 0.6958, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0476, l_hip_pitch: 0.9069, l_knee: 0.5089, l_ankle_pitch: -0.2439, l_ankle_roll: 0.0132, r_hip_yaw: 0.0032, r_hip_roll: 0.1501, r_hip_pitch: 0.1305, r_knee: 0.7021, r_ankle_pitch: 0.7272,
    r_ankle_roll: -0.0905}
- beat: 14.875
  pose: {head_pan: -0.061, head_tilt: -0.0562, l_shoulder_pitch: 0.4073, l_shoulder_roll: 0.056, l_elbow: 1.2045, r_shoulder_pitch: 0.8282, r_shoulder_roll: 0.1229, r_elbow: 0.6975, l_hip_yaw: 0.0073, l_hip_roll: 0.0413,
    l_hip_pitch: 0.905, l_knee: 0.5058, l_ankle_pitch: -0.243, l_ankle_roll: 0.0157, r_hip_yaw: 0.0236, r_hip_roll: 0.1438, r_hip_pitch: 0.1405, r_knee: 0.7071, r_ankle_pitch: 0.7242, r_ankle_roll: -0.0881}
- beat: 15
  pose: {head_pan: -0.0626, head_tilt: -0.0488, l_shoulder_pitch: 0.419, l_shoulder_roll: 0.0618, l_elbow: 1.2121, r_shoulder_pitch: 0.8409, r_shoulder_roll: 0.128, r_elbow: 0.6973, l_hip_yaw: 0.0241, l_hip_roll: 0.0371,
    l_hip_pitch: 0.9042, l_knee: 0.5027, l_ankle_pitch: -0.2429, l_ankle_roll: 0.0173, r_hip_yaw: 0.0406, r_hip_roll: 0.1394, r_hip_pitch: 0.15, r_knee: 0.7114, r_ankle_pitch: 0.7214, r_ankle_roll: -0.0864}
- beat: 15.125
  pose: {head_pan: -0.0639, head_tilt: -0.0429, l_shoulder_pitch: 0.4229, l_shoulder_roll: 0.0631, l_elbow: 1.2182, r_shoulder_pitch: 0.848, r_shoulder_roll: 0.1331, r_elbow: 0.6933, l_hip_yaw: 0.0382,
    l_hip_roll: 0.0306, l_hip_pitch: 0.9007, l_knee: 0.5025, l_ankle_pitch: -0.2402, l_ankle_roll: 0.0197, r_hip_yaw: 0.0547, r_hip_roll: 0.1328, r_hip_pitch: 0.1535, r_knee: 0.714, r_ankle_pitch: 0.72,
    r_ankle_roll: -0.0838}
- beat: 15.25
  pose: {head_pan: -0.0635, head_tilt: -0.0393, l_shoulder_pitch: 0.4174, l_shoulder_roll: 0.0609, l_elbow: 1.2222, r_shoulder_pitch: 0.8468, r_shoulder_roll: 0.1367, r_elbow: 0.6894, l_hip_yaw: 0.0511,
    l_hip_roll: 0.0201, l_hip_pitch: 0.8934, l_knee: 0.5049, l_ankle_pitch: -0.2342, l_ankle_roll: 0.0236, r_hip_yaw: 0.0671, r_hip_roll: 0.1222, r_hip_pitch: 0.1508, r_knee: 0.7156, r_ankle_pitch: 0.7202,
    r_ankle_roll: -0.0798}
- beat: 15.375
  pose: {head_pan: -0.0609, head_tilt: -0.039, l_shoulder_pitch: 0.406, l_shoulder_roll: 0.0563, l_elbow: 1.2209, r_shoulder_pitch: 0.8352, r_shoulder_roll: 0.135, r_elbow: 0.6905, l_hip_yaw: 0.0605, l_hip_roll: 0.006,
    l_hip_pitch: 0.8831, l_knee: 0.5087, l_ankle_pitch: -0.2265, l_ankle_roll: 0.0288, r_hip_yaw: 0.0758, r_hip_roll: 0.1083, r_hip_pitch: 0.1435, r_knee: 0.7174, r_ankle_pitch: 0.7227, r_ankle_roll: -0.0746}
- beat: 15.5
  pose: {head_pan: -0.0574, head_tilt: -0.0417, l_shoulder_pitch: 0.3966, l_shoulder_roll: 0.0483, l_elbow: 1.212, r_shoulder_pitch: 0.818, r_shoulder_roll: 0.1263, r_elbow: 0.6962, l_hip_yaw: 0.0635, l_hip_roll: -0.0082,
    l_hip_pitch: 0.873, l_knee: 0.5118, l_ankle_pitch: -0.22, l_ankle_roll: 0.0343, r_hip_yaw: 0.0781, r_hip_roll: 0.0943, r_hip_pitch: 0.1345, r_knee: 0.7199, r_ankle_pitch: 0.7272, r_ankle_roll: -0.0693}
- beat: 15.625
  pose: {head_pan: -0.0535, head_tilt: -0.0457, l_shoulder_pitch: 0.3934, l_shoulder_roll: 0.0367, l_elbow: 1.1957, r_shoulder_pitch: 0.7987, r_shoulder_roll: 0.1113, r_elbow: 0.7035, l_hip_yaw: 0.0569,
    l_hip_roll: -0.0185, l_hip_pitch: 0.8652, l_knee: 0.5149, l_ankle_pitch: -0.2157, l_ankle_roll: 0.0384, r_hip_yaw: 0.0709, r_hip_roll: 0.0845, r_hip_pitch: 0.1234, r_knee: 0.7213, r_ankle_pitch: 0.7329,
    r_ankle_roll: -0.0656}
- beat: 15.75
  pose: {head_pan: -0.0491, head_tilt: -0.0485, l_shoulder_pitch: 0.3917, l_shoulder_roll: 0.0267, l_elbow: 1.1807, r_shoulder_pitch: 0.7806, r_shoulder_roll: 0.0975, r_elbow: 0.7085, l_hip_yaw: 0.0448,
    l_hip_roll: -0.0236, l_hip_pitch: 0.8598, l_knee: 0.5193, l_ankle_pitch: -0.2122, l_ankle_roll: 0.0405, r_hip_yaw: 0.0582, r_hip_roll: 0.0799, r_hip_pitch: 0.1103, r_knee: 0.7195, r_ankle_pitch: 0.7379,
    r_ankle_roll: -0.0639}
- beat: 15.875
  pose: {head_pan: -0.0442, head_tilt: -0.049, l_shoulder_pitch: 0.3852, l_shoulder_roll: 0.0245, l_elbow: 1.1767, r_shoulder_pitch: 0.7664, r_shoulder_roll: 0.0925, r_elbow: 0.7099, l_hip_yaw: 0.0331,
    l_hip_roll: -0.0242, l_hip_pitch: 0.8565, l_knee: 0.5251, l_ankle_pitch: -0.2085, l_ankle_roll: 0.0407, r_hip_yaw: 0.0459, r_hip_roll: 0.0797, r_hip_pitch: 0.0972, r_knee: 0.7148, r_ankle_pitch: 0.7408,
    r_ankle_roll: -0.064}
- beat: 16
  pose: {head_pan: -0.0399, head_tilt: -0.0481, l_shoulder_pitch: 0.376, l_shoulder_roll: 0.0284, l_elbow: 1.1812, r_shoulder_pitch: 0.7576, r_shoulder_roll: 0.0944, r_elbow: 0.7101, l_hip_yaw: 0.0261,
    l_hip_roll: -0.0235, l_hip_pitch: 0.8545, l_knee: 0.5298, l_ankle_pitch: -0.2055, l_ankle_roll: 0.0402, r_hip_yaw: 0.0385, r_hip_roll: 0.0806, r_hip_pitch: 0.0878, r_knee: 0.7103, r_ankle_pitch: 0.742,
    r_ankle_roll: -0.0646}
