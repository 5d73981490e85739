# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_081_084
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 81-84, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0622, head_tilt: -0.0651, l_shoulder_pitch: 1.42, l_shoulder_roll: 0.6581, l_elbow: 1.4436, r_shoulder_pitch: 1.5805, r_shoulder_roll: -0.1631, r_elbow: 2.0468, l_hip_yaw: -0.0125,
    l_hip_roll: 0.0818, l_hip_pitch: 1.1927, l_knee: 1.1904, l_ankle_pitch: 0.5774, l_ankle_roll: -0.0068, r_hip_yaw: 0.0462, r_hip_roll: 0.1699, r_hip_pitch: 1.2493, r_knee: 0.2413, r_ankle_pitch: -0.4209,
    r_ankle_roll: -0.1124}
- beat: 0.125
  pose: {head_pan: -0.0621, head_tilt: -0.0665, l_shoulder_pitch: 1.42, l_shoulder_roll: 0.6555, l_elbow: 1.4458, r_shoulder_pitch: 1.5771, r_shoulder_roll: -0.1641, r_elbow: 2.0463, l_hip_yaw: -0.0061,
    l_hip_roll: 0.0669, l_hip_pitch: 1.1907, l_knee: 1.1912, l_ankle_pitch: 0.5801, l_ankle_roll: -0.0003, r_hip_yaw: 0.0527, r_hip_roll: 0.1556, r_hip_pitch: 1.2513, r_knee: 0.241, r_ankle_pitch: -0.4242,
    r_ankle_roll: -0.1066}
- beat: 0.25
  pose: {head_pan: -0.0614, head_tilt: -0.0673, l_shoulder_pitch: 1.4189, l_shoulder_roll: 0.6518, l_elbow: 1.4466, r_shoulder_pitch: 1.5741, r_shoulder_roll: -0.1647, r_elbow: 2.0449, l_hip_yaw: -0.0007,
    l_hip_roll: 0.0513, l_hip_pitch: 1.1876, l_knee: 1.1906, l_ankle_pitch: 0.5822, l_ankle_roll: 0.0064, r_hip_yaw: 0.0583, r_hip_roll: 0.1405, r_hip_pitch: 1.2529, r_knee: 0.241, r_ankle_pitch: -0.427,
    r_ankle_roll: -0.1004}
- beat: 0.375
  pose: {head_pan: -0.0593, head_tilt: -0.0665, l_shoulder_pitch: 1.4172, l_shoulder_roll: 0.6482, l_elbow: 1.4449, r_shoulder_pitch: 1.5736, r_shoulder_roll: -0.1635, r_elbow: 2.0424, l_hip_yaw: 0.0033,
    l_hip_roll: 0.0343, l_hip_pitch: 1.1847, l_knee: 1.1883, l_ankle_pitch: 0.583, l_ankle_roll: 0.0136, r_hip_yaw: 0.0624, r_hip_roll: 0.124, r_hip_pitch: 1.2552, r_knee: 0.2409, r_ankle_pitch: -0.4301,
    r_ankle_roll: -0.0937}
- beat: 0.5
  pose: {head_pan: -0.0568, head_tilt: -0.0645, l_shoulder_pitch: 1.4151, l_shoulder_roll: 0.6459, l_elbow: 1.4422, r_shoulder_pitch: 1.5747, r_shoulder_roll: -0.1601, r_elbow: 2.0397, l_hip_yaw: 0.006,
    l_hip_roll: 0.0173, l_hip_pitch: 1.1825, l_knee: 1.1851, l_ankle_pitch: 0.5829, l_ankle_roll: 0.0207, r_hip_yaw: 0.0653, r_hip_roll: 0.1073, r_hip_pitch: 1.2581, r_knee: 0.2408, r_ankle_pitch: -0.4332,
    r_ankle_roll: -0.087}
- beat: 0.625
  pose: {head_pan: -0.0547, head_tilt: -0.0623, l_shoulder_pitch: 1.4113, l_shoulder_roll: 0.6438, l_elbow: 1.4424, r_shoulder_pitch: 1.5777, r_shoulder_roll: -0.1549, r_elbow: 2.0377, l_hip_yaw: 0.0075,
    l_hip_roll: 0.0012, l_hip_pitch: 1.1806, l_knee: 1.1811, l_ankle_pitch: 0.5822, l_ankle_roll: 0.0273, r_hip_yaw: 0.067, r_hip_roll: 0.0913, r_hip_pitch: 1.2613, r_knee: 0.2406, r_ankle_pitch: -0.4362,
    r_ankle_roll: -0.0806}
- beat: 0.75
  pose: {head_pan: -0.0534, head_tilt: -0.0609, l_shoulder_pitch: 1.4061, l_shoulder_roll: 0.6399, l_elbow: 1.446, r_shoulder_pitch: 1.5825, r_shoulder_roll: -0.1502, r_elbow: 2.0365, l_hip_yaw: 0.008,
    l_hip_roll: -0.0136, l_hip_pitch: 1.1793, l_knee: 1.1768, l_ankle_pitch: 0.5809, l_ankle_roll: 0.0335, r_hip_yaw: 0.0677, r_hip_roll: 0.0767, r_hip_pitch: 1.2645, r_knee: 0.2404, r_ankle_pitch: -0.4389,
    r_ankle_roll: -0.0747}
- beat: 0.875
  pose: {head_pan: -0.053, head_tilt: -0.0608, l_shoulder_pitch: 1.4021, l_shoulder_roll: 0.6323, l_elbow: 1.4497, r_shoulder_pitch: 1.5857, r_shoulder_roll: -0.1479, r_elbow: 2.0356, l_hip_yaw: 0.0074,
    l_hip_roll: -0.0254, l_hip_pitch: 1.1777, l_knee: 1.1723, l_ankle_pitch: 0.5792, l_ankle_roll: 0.0385, r_hip_yaw: 0.0672, r_hip_roll: 0.0649, r_hip_pitch: 1.2668, r_knee: 0.2403, r_ankle_pitch: -0.4407,
    r_ankle_roll: -0.0698}
- beat: 1
  pose: {head_pan: -0.0528, head_tilt: -0.061, l_shoulder_pitch: 1.3998, l_shoulder_roll: 0.6209, l_elbow: 1.451, r_shoulder_pitch: 1.5852, r_shoulder_roll: -0.1491, r_elbow: 2.0351, l_hip_yaw: 0.0053,
    l_hip_roll: -0.0336, l_hip_pitch: 1.1741, l_knee: 1.1668, l_ankle_pitch: 0.5771, l_ankle_roll: 0.0419, r_hip_yaw: 0.0651, r_hip_roll: 0.0568, r_hip_pitch: 1.2669, r_knee: 0.2407, r_ankle_pitch: -0.441,
    r_ankle_roll: -0.0664}
- beat: 1.125
  pose: {head_pan: -0.0525, head_tilt: -0.0607, l_shoulder_pitch: 1.3974, l_shoulder_roll: 0.6077, l_elbow: 1.4506, r_shoulder_pitch: 1.5825, r_shoulder_roll: -0.1533, r_elbow: 2.0358, l_hip_yaw: 0.0021,
    l_hip_roll: -0.0383, l_hip_pitch: 1.1672, l_knee: 1.1597, l_ankle_pitch: 0.5747, l_ankle_roll: 0.044, r_hip_yaw: 0.0616, r_hip_roll: 0.0521, r_hip_pitch: 1.2638, r_knee: 0.2419, r_ankle_pitch: -0.4393,
    r_ankle_roll: -0.0642}
- beat: 1.25
  pose: {head_pan: -0.0525, head_tilt: -0.0609, l_shoulder_pitch: 1.3943, l_shoulder_roll: 0.5951, l_elbow: 1.4503, r_shoulder_pitch: 1.5792, r_shoulder_roll: -0.1588, r_elbow: 2.0375, l_hip_yaw: -0.0011,
    l_hip_roll: -0.0393, l_hip_pitch: 1.1562, l_knee: 1.1518, l_ankle_pitch: 0.5728, l_ankle_roll: 0.0445, r_hip_yaw: 0.0578, r_hip_roll: 0.0513, r_hip_pitch: 1.2571, r_knee: 0.2442, r_ankle_pitch: -0.4353,
    r_ankle_roll: -0.0635}
- beat: 1.375
  pose: {head_pan: -0.053, head_tilt: -0.0614, l_shoulder_pitch: 1.3907, l_shoulder_roll: 0.5839, l_elbow: 1.4508, r_shoulder_pitch: 1.5757, r_shoulder_roll: -0.1639, r_elbow: 2.0399, l_hip_yaw: -0.0037,
    l_hip_roll: -0.0375, l_hip_pitch: 1.1426, l_knee: 1.1439, l_ankle_pitch: 0.5717, l_ankle_roll: 0.0438, r_hip_yaw: 0.0545, r_hip_roll: 0.0532, r_hip_pitch: 1.2478, r_knee: 0.2472, r_ankle_pitch: -0.4298,
    r_ankle_roll: -0.0639}
- beat: 1.5
  pose: {head_pan: -0.0533, head_tilt: -0.06, l_shoulder_pitch: 1.3871, l_shoulder_roll: 0.5742, l_elbow: 1.4521, r_shoulder_pitch: 1.5725, r_shoulder_roll: -0.1678, r_elbow: 2.0429, l_hip_yaw: -0.0059,
    l_hip_roll: -0.0348, l_hip_pitch: 1.1282, l_knee: 1.1364, l_ankle_pitch: 0.571, l_ankle_roll: 0.0428, r_hip_yaw: 0.0515, r_hip_roll: 0.0561, r_hip_pitch: 1.2377, r_knee: 0.2504, r_ankle_pitch: -0.4238,
    r_ankle_roll: -0.0647}
- beat: 1.625
  pose: {head_pan: -0.0539, head_tilt: -0.0565, l_shoulder_pitch: 1.3835, l_shoulder_roll: 0.5663, l_elbow: 1.4538, r_shoulder_pitch: 1.57, r_shoulder_roll: -0.1711, r_elbow: 2.0465, l_hip_yaw: -0.0076,
    l_hip_roll: -0.0335, l_hip_pitch: 1.1149, l_knee: 1.1293, l_ankle_pitch: 0.5705, l_ankle_roll: 0.0423, r_hip_yaw: 0.0491, r_hip_roll: 0.0576, r_hip_pitch: 1.2287, r_knee: 0.2534, r_ankle_pitch: -0.4185,
    r_ankle_roll: -0.0651}
- beat: 1.75
  pose: {head_pan: -0.0557, head_tilt: -0.053, l_shoulder_pitch: 1.3797, l_shoulder_roll: 0.5607, l_elbow: 1.4558, r_shoulder_pitch: 1.5678, r_shoulder_roll: -0.1742, r_elbow: 2.0507, l_hip_yaw: -0.0083,
    l_hip_roll: -0.0352, l_hip_pitch: 1.1038, l_knee: 1.1229, l_ankle_pitch: 0.57, l_ankle_roll: 0.0429, r_hip_yaw: 0.0478, r_hip_roll: 0.0561, r_hip_pitch: 1.2221, r_knee: 0.2559, r_ankle_pitch: -0.4146,
    r_ankle_roll: -0.0642}
- beat: 1.875
  pose: {head_pan: -0.0583, head_tilt: -0.0517, l_shoulder_pitch: 1.3765, l_shoulder_roll: 0.5564, l_elbow: 1.4579, r_shoulder_pitch: 1.5651, r_shoulder_roll: -0.1777, r_elbow: 2.0546, l_hip_yaw: -0.008,
    l_hip_roll: -0.0396, l_hip_pitch: 1.0942, l_knee: 1.1171, l_ankle_pitch: 0.5698, l_ankle_roll: 0.0448, r_hip_yaw: 0.0476, r_hip_roll: 0.0518, r_hip_pitch: 1.2171, r_knee: 0.2579, r_ankle_pitch: -0.412,
    r_ankle_roll: -0.0622}
- beat: 2
  pose: {head_pan: -0.0602, head_tilt: -0.0524, l_shoulder_pitch: 1.3754, l_shoulder_roll: 0.5544, l_elbow: 1.4604, r_shoulder_pitch: 1.5636, r_shoulder_roll: -0.1811, r_elbow: 2.0571, l_hip_yaw: -0.0065,
    l_hip_roll: -0.047, l_hip_pitch: 1.0871, l_knee: 1.1125, l_ankle_pitch: 0.5698, l_ankle_roll: 0.0478, r_hip_yaw: 0.0489, r_hip_roll: 0.0444, r_hip_pitch: 1.2146, r_knee: 0.2592, r_ankle_pitch: -0.411,
    r_ankle_roll: -0.0591}
- beat: 2.125
  pose: {head_pan: -0.0612, head_tilt: -0.0527, l_shoulder_pitch: 1.3782, l_shoulder_roll: 0.5557, l_elbow: 1.4652, r_shoulder_pitch: 1.5663, r_shoulder_roll: -0.1828, r_elbow: 2.0591, l_hip_yaw: -0.0037,
    l_hip_roll: -0.0558, l_hip_pitch: 1.0861, l_knee: 1.1113, l_ankle_pitch: 0.5704, l_ankle_roll: 0.0514, r_hip_yaw: 0.0517, r_hip_roll: 0.0357, r_hip_pitch: 1.2165, r_knee: 0.2593, r_ankle_pitch: -0.4126,
    r_ankle_roll: -0.0555}
- beat: 2.25
  pose: {head_pan: -0.0621, head_tilt: -0.0528, l_shoulder_pitch: 1.3877, l_shoulder_roll: 0.56, l_elbow: 1.4732, r_shoulder_pitch: 1.572, r_shoulder_roll: -0.18, r_elbow: 2.0602, l_hip_yaw: 0.0012, l_hip_roll: -0.0635,
    l_hip_pitch: 1.0967, l_knee: 1.1179, l_ankle_pitch: 0.5724, l_ankle_roll: 0.0547, r_hip_yaw: 0.0572, r_hip_roll: 0.0277, r_hip_pitch: 1.2255, r_knee: 0.2569, r_ankle_pitch: -0.4184, r_ankle_roll: -0.0524}
- beat: 2.375
  pose: {head_pan: -0.0632, head_tilt: -0.055, l_shoulder_pitch: 1.3997, l_shoulder_roll: 0.5628, l_elbow: 1.4822, r_shoulder_pitch: 1.5744, r_shoulder_roll: -0.1733, r_elbow: 2.0587, l_hip_yaw: 0.0076,
    l_hip_roll: -0.0685, l_hip_pitch: 1.1153, l_knee: 1.1308, l_ankle_pitch: 0.5759, l_ankle_roll: 0.057, r_hip_yaw: 0.0646, r_hip_roll: 0.0224, r_hip_pitch: 1.2386, r_knee: 0.2529, r_ankle_pitch: -0.4267,
    r_ankle_roll: -0.0504}
- beat: 2.5
  pose: {head_pan: -0.0645, head_tilt: -0.0587, l_shoulder_pitch: 1.4128, l_shoulder_roll: 0.5627, l_elbow: 1.4894, r_shoulder_pitch: 1.5725, r_shoulder_roll: -0.1655, r_elbow: 2.0556, l_hip_yaw: 0.0152,
    l_hip_roll: -0.0689, l_hip_pitch: 1.1392, l_knee: 1.1489, l_ankle_pitch: 0.5807, l_ankle_roll: 0.0575, r_hip_yaw: 0.0733, r_hip_roll: 0.0218, r_hip_pitch: 1.2536, r_knee: 0.2479, r_ankle_pitch: -0.436,
    r_ankle_roll: -0.0502}
- beat: 2.625
  pose: {head_pan: -0.0658, head_tilt: -0.0615, l_shoulder_pitch: 1.4303, l_shoulder_roll: 0.5604, l_elbow: 1.4925, r_shoulder_pitch: 1.5717, r_shoulder_roll: -0.1588, r_elbow: 2.0536, l_hip_yaw: 0.0227,
    l_hip_roll: -0.065, l_hip_pitch: 1.1661, l_knee: 1.1698, l_ankle_pitch: 0.586, l_ankle_roll: 0.0563, r_hip_yaw: 0.0821, r_hip_roll: 0.0254, r_hip_pitch: 1.2692, r_knee: 0.2425, r_ankle_pitch: -0.4455,
    r_ankle_roll: -0.0518}
- beat: 2.75
  pose: {head_pan: -0.0664, head_tilt: -0.064, l_shoulder_pitch: 1.4497, l_shoulder_roll: 0.5523, l_elbow: 1.491, r_shoulder_pitch: 1.5731, r_shoulder_roll: -0.1542, r_elbow: 2.0524, l_hip_yaw: 0.0286,
    l_hip_roll: -0.058, l_hip_pitch: 1.1915, l_knee: 1.1894, l_ankle_pitch: 0.5904, l_ankle_roll: 0.054, r_hip_yaw: 0.0891, r_hip_roll: 0.0321, r_hip_pitch: 1.283, r_knee: 0.2375, r_ankle_pitch: -0.4538,
    r_ankle_roll: -0.0546}
- beat: 2.875
  pose: {head_pan: -0.0662, head_tilt: -0.0668, l_shoulder_pitch: 1.4602, l_shoulder_roll: 0.5377, l_elbow: 1.4894, r_shoulder_pitch: 1.573, r_shoulder_roll: -0.1524, r_elbow: 2.0505, l_hip_yaw: 0.0314,
    l_hip_roll: -0.0508, l_hip_pitch: 1.2081, l_knee: 1.2021, l_ankle_pitch: 0.5928, l_ankle_roll: 0.0514, r_hip_yaw: 0.0927, r_hip_roll: 0.0392, r_hip_pitch: 1.291, r_knee: 0.2339, r_ankle_pitch: -0.4587,
    r_ankle_roll: -0.0574}
- beat: 3
  pose: {head_pan: -0.0661, head_tilt: -0.0696, l_shoulder_pitch: 1.4552, l_shoulder_roll: 0.5241, l_elbow: 1.492, r_shoulder_pitch: 1.5692, r_shoulder_roll: -0.1527, r_elbow: 2.0477, l_hip_yaw: 0.0316,
    l_hip_roll: -0.0451, l_hip_pitch: 1.2113, l_knee: 1.2055, l_ankle_pitch: 0.5934, l_ankle_roll: 0.0494, r_hip_yaw: 0.093, r_hip_roll: 0.0448, r_hip_pitch: 1.291, r_knee: 0.2328, r_ankle_pitch: -0.4591,
    r_ankle_roll: -0.0596}
- beat: 3.125
  pose: {head_pan: -0.0668, head_tilt: -0.0719, l_shoulder_pitch: 1.4421, l_shoulder_roll: 0.5191, l_elbow: 1.4965, r_shoulder_pitch: 1.5627, r_shoulder_roll: -0.1537, r_elbow: 2.0459, l_hip_yaw: 0.031,
    l_hip_roll: -0.0402, l_hip_pitch: 1.205, l_knee: 1.2034, l_ankle_pitch: 0.5936, l_ankle_roll: 0.0474, r_hip_yaw: 0.092, r_hip_roll: 0.0499, r_hip_pitch: 1.2854, r_knee: 0.2338, r_ankle_pitch: -0.456,
    r_ankle_roll: -0.0615}
- beat: 3.25
  pose: {head_pan: -0.0681, head_tilt: -0.0732, l_shoulder_pitch: 1.4315, l_shoulder_roll: 0.522, l_elbow: 1.499, r_shoulder_pitch: 1.556, r_shoulder_roll: -0.156, r_elbow: 2.0464, l_hip_yaw: 0.0307, l_hip_roll: -0.034,
    l_hip_pitch: 1.1962, l_knee: 1.2005, l_ankle_pitch: 0.5942, l_ankle_roll: 0.0447, r_hip_yaw: 0.0911, r_hip_roll: 0.0563, r_hip_pitch: 1.2779, r_knee: 0.2357, r_ankle_pitch: -0.4516, r_ankle_roll: -0.064}
- beat: 3.375
  pose: {head_pan: -0.0694, head_tilt: -0.0728, l_shoulder_pitch: 1.4266, l_shoulder_roll: 0.5261, l_elbow: 1.4992, r_shoulder_pitch: 1.5515, r_shoulder_roll: -0.16, r_elbow: 2.0482, l_hip_yaw: 0.0302,
    l_hip_roll: -0.0262, l_hip_pitch: 1.1889, l_knee: 1.1987, l_ankle_pitch: 0.5949, l_ankle_roll: 0.0414, r_hip_yaw: 0.0902, r_hip_roll: 0.0642, r_hip_pitch: 1.2711, r_knee: 0.2375, r_ankle_pitch: -0.4473,
    r_ankle_roll: -0.0671}
- beat: 3.5
  pose: {head_pan: -0.07, head_tilt: -0.0712, l_shoulder_pitch: 1.4246, l_shoulder_roll: 0.5266, l_elbow: 1.4991, r_shoulder_pitch: 1.5492, r_shoulder_roll: -0.1646, r_elbow: 2.0498, l_hip_yaw: 0.0292,
    l_hip_roll: -0.0186, l_hip_pitch: 1.1839, l_knee: 1.1976, l_ankle_pitch: 0.5952, l_ankle_roll: 0.0382, r_hip_yaw: 0.0888, r_hip_roll: 0.0719, r_hip_pitch: 1.2658, r_knee: 0.2389, r_ankle_pitch: -0.4438,
    r_ankle_roll: -0.0701}
- beat: 3.625
  pose: {head_pan: -0.07, head_tilt: -0.0692, l_shoulder_pitch: 1.4216, l_shoulder_roll: 0.5234, l_elbow: 1.5004, r_shoulder_pitch: 1.5488, r_shoulder_roll: -0.1678, r_elbow: 2.0506, l_hip_yaw: 0.0277,
    l_hip_roll: -0.0132, l_hip_pitch: 1.1807, l_knee: 1.1965, l_ankle_pitch: 0.595, l_ankle_roll: 0.036, r_hip_yaw: 0.0871, r_hip_roll: 0.0773, r_hip_pitch: 1.2623, r_knee: 0.2398, r_ankle_pitch: -0.4414,
    r_ankle_roll: -0.0722}
- beat: 3.75
  pose: {head_pan: -0.0697, head_tilt: -0.067, l_shoulder_pitch: 1.4155, l_shoulder_roll: 0.52, l_elbow: 1.503, r_shoulder_pitch: 1.5503, r_shoulder_roll: -0.1683, r_elbow: 2.051, l_hip_yaw: 0.0265, l_hip_roll: -0.0121,
    l_hip_pitch: 1.1784, l_knee: 1.1948, l_ankle_pitch: 0.5944, l_ankle_roll: 0.0356, r_hip_yaw: 0.0857, r_hip_roll: 0.0785, r_hip_pitch: 1.2606, r_knee: 0.2404, r_ankle_pitch: -0.4402, r_ankle_roll: -0.0726}
- beat: 3.875
  pose: {head_pan: -0.0698, head_tilt: -0.065, l_shoulder_pitch: 1.4065, l_shoulder_roll: 0.5198, l_elbow: 1.5059, r_shoulder_pitch: 1.5533, r_shoulder_roll: -0.1663, r_elbow: 2.0511, l_hip_yaw: 0.0267,
    l_hip_roll: -0.016, l_hip_pitch: 1.1764, l_knee: 1.1928, l_ankle_pitch: 0.5942, l_ankle_roll: 0.0372, r_hip_yaw: 0.0859, r_hip_roll: 0.0746, r_hip_pitch: 1.2605, r_knee: 0.2406, r_ankle_pitch: -0.4403,
    r_ankle_roll: -0.071}
- beat: 4
  pose: {head_pan: -0.0708, head_tilt: -0.0636, l_shoulder_pitch: 1.3989, l_shoulder_roll: 0.5228, l_elbow: 1.5078, r_shoulder_pitch: 1.5569, r_shoulder_roll: -0.1638, r_elbow: 2.0524, l_hip_yaw: 0.0288,
    l_hip_roll: -0.0224, l_hip_pitch: 1.1752, l_knee: 1.192, l_ankle_pitch: 0.5949, l_ankle_roll: 0.0398, r_hip_yaw: 0.088, r_hip_roll: 0.0682, r_hip_pitch: 1.2613, r_knee: 0.2406, r_ankle_pitch: -0.4413,
    r_ankle_roll: -0.0684}
- beat: 4.125
  pose: {head_pan: -0.072, head_tilt: -0.0626, l_shoulder_pitch: 1.3972, l_shoulder_roll: 0.5265, l_elbow: 1.5082, r_shoulder_pitch: 1.5612, r_shoulder_roll: -0.1624, r_elbow: 2.0553, l_hip_yaw: 0.0326,
    l_hip_roll: -0.0294, l_hip_pitch: 1.1767, l_knee: 1.1938, l_ankle_pitch: 0.5965, l_ankle_roll: 0.0427, r_hip_yaw: 0.0919, r_hip_roll: 0.0612, r_hip_pitch: 1.2641, r_knee: 0.2401, r_ankle_pitch: -0.4436,
    r_ankle_roll: -0.0656}
- beat: 4.25
  pose: {head_pan: -0.0726, head_tilt: -0.0621, l_shoulder_pitch: 1.3997, l_shoulder_roll: 0.5283, l_elbow: 1.5083, r_shoulder_pitch: 1.5653, r_shoulder_roll: -0.1618, r_elbow: 2.0577, l_hip_yaw: 0.0365,
    l_hip_roll: -0.0363, l_hip_pitch: 1.1806, l_knee: 1.1969, l_ankle_pitch: 0.5983, l_ankle_roll: 0.0456, r_hip_yaw: 0.096, r_hip_roll: 0.0543, r_hip_pitch: 1.2683, r_knee: 0.2391, r_ankle_pitch: -0.4467,
    r_ankle_roll: -0.0628}
- beat: 4.375
  pose: {head_pan: -0.0722, head_tilt: -0.0624, l_shoulder_pitch: 1.405, l_shoulder_roll: 0.5276, l_elbow: 1.5087, r_shoulder_pitch: 1.568, r_shoulder_roll: -0.1615, r_elbow: 2.0578, l_hip_yaw: 0.0397,
    l_hip_roll: -0.0422, l_hip_pitch: 1.1861, l_knee: 1.2006, l_ankle_pitch: 0.5997, l_ankle_roll: 0.0482, r_hip_yaw: 0.0996, r_hip_roll: 0.0482, r_hip_pitch: 1.2733, r_knee: 0.2378, r_ankle_pitch: -0.4502,
    r_ankle_roll: -0.0603}
- beat: 4.5
  pose: {head_pan: -0.0712, head_tilt: -0.0628, l_shoulder_pitch: 1.4103, l_shoulder_roll: 0.5262, l_elbow: 1.51, r_shoulder_pitch: 1.5696, r_shoulder_roll: -0.1608, r_elbow: 2.0563, l_hip_yaw: 0.0421,
    l_hip_roll: -0.0475, l_hip_pitch: 1.192, l_knee: 1.2041, l_ankle_pitch: 0.6006, l_ankle_roll: 0.0505, r_hip_yaw: 0.1024, r_hip_roll: 0.0428, r_hip_pitch: 1.2784, r_knee: 0.2363, r_ankle_pitch: -0.4536,
    r_ankle_roll: -0.058}
- beat: 4.625
  pose: {head_pan: -0.0701, head_tilt: -0.0632, l_shoulder_pitch: 1.4131, l_shoulder_roll: 0.5242, l_elbow: 1.5135, r_shoulder_pitch: 1.5709, r_shoulder_roll: -0.1601, r_elbow: 2.0551, l_hip_yaw: 0.0435,
    l_hip_roll: -0.0526, l_hip_pitch: 1.1972, l_knee: 1.2063, l_ankle_pitch: 0.601, l_ankle_roll: 0.0527, r_hip_yaw: 0.1041, r_hip_roll: 0.0376, r_hip_pitch: 1.283, r_knee: 0.235, r_ankle_pitch: -0.4566,
    r_ankle_roll: -0.0559}
- beat: 4.75
  pose: {head_pan: -0.0692, head_tilt: -0.0641, l_shoulder_pitch: 1.4129, l_shoulder_roll: 0.5205, l_elbow: 1.5186, r_shoulder_pitch: 1.5724, r_shoulder_roll: -0.1602, r_elbow: 2.0552, l_hip_yaw: 0.0438,
    l_hip_roll: -0.0575, l_hip_pitch: 1.2011, l_knee: 1.2072, l_ankle_pitch: 0.6007, l_ankle_roll: 0.0549, r_hip_yaw: 0.1046, r_hip_roll: 0.0325, r_hip_pitch: 1.2868, r_knee: 0.234, r_ankle_pitch: -0.459,
    r_ankle_roll: -0.0538}
- beat: 4.875
  pose: {head_pan: -0.0684, head_tilt: -0.0655, l_shoulder_pitch: 1.4083, l_shoulder_roll: 0.5144, l_elbow: 1.5248, r_shoulder_pitch: 1.5754, r_shoulder_roll: -0.1615, r_elbow: 2.0561, l_hip_yaw: 0.0429,
    l_hip_roll: -0.0627, l_hip_pitch: 1.2026, l_knee: 1.2057, l_ankle_pitch: 0.5996, l_ankle_roll: 0.0572, r_hip_yaw: 0.1038, r_hip_roll: 0.0272, r_hip_pitch: 1.2893, r_knee: 0.2333, r_ankle_pitch: -0.4605,
    r_ankle_roll: -0.0515}
- beat: 5
  pose: {head_pan: -0.0673, head_tilt: -0.0667, l_shoulder_pitch: 1.3997, l_shoulder_roll: 0.5074, l_elbow: 1.5309, r_shoulder_pitch: 1.5802, r_shoulder_roll: -0.1633, r_elbow: 2.0577, l_hip_yaw: 0.0412,
    l_hip_roll: -0.0683, l_hip_pitch: 1.2011, l_knee: 1.2021, l_ankle_pitch: 0.5981, l_ankle_roll: 0.0596, r_hip_yaw: 0.1021, r_hip_roll: 0.0216, r_hip_pitch: 1.29, r_knee: 0.2333, r_ankle_pitch: -0.461,
    r_ankle_roll: -0.049}
- beat: 5.125
  pose: {head_pan: -0.067, head_tilt: -0.0673, l_shoulder_pitch: 1.3888, l_shoulder_roll: 0.5006, l_elbow: 1.5375, r_shoulder_pitch: 1.5853, r_shoulder_roll: -0.1654, r_elbow: 2.0609, l_hip_yaw: 0.0393,
    l_hip_roll: -0.0727, l_hip_pitch: 1.1981, l_knee: 1.1979, l_ankle_pitch: 0.5965, l_ankle_roll: 0.0615, r_hip_yaw: 0.1003, r_hip_roll: 0.0171, r_hip_pitch: 1.2894, r_knee: 0.2337, r_ankle_pitch: -0.4606,
    r_ankle_roll: -0.0471}
- beat: 5.25
  pose: {head_pan: -0.0683, head_tilt: -0.0674, l_shoulder_pitch: 1.3786, l_shoulder_roll: 0.4948, l_elbow: 1.5449, r_shoulder_pitch: 1.5887, r_shoulder_roll: -0.1677, r_elbow: 2.0655, l_hip_yaw: 0.0379,
    l_hip_roll: -0.074, l_hip_pitch: 1.1965, l_knee: 1.1955, l_ankle_pitch: 0.5956, l_ankle_roll: 0.0621, r_hip_yaw: 0.0988, r_hip_roll: 0.0159, r_hip_pitch: 1.2889, r_knee: 0.2341, r_ankle_pitch: -0.46,
    r_ankle_roll: -0.0464}
- beat: 5.375
  pose: {head_pan: -0.0708, head_tilt: -0.0674, l_shoulder_pitch: 1.3728, l_shoulder_roll: 0.491, l_elbow: 1.5509, r_shoulder_pitch: 1.5902, r_shoulder_roll: -0.1696, r_elbow: 2.0693, l_hip_yaw: 0.0369,
    l_hip_roll: -0.0705, l_hip_pitch: 1.1977, l_knee: 1.1962, l_ankle_pitch: 0.5953, l_ankle_roll: 0.0607, r_hip_yaw: 0.0978, r_hip_roll: 0.0194, r_hip_pitch: 1.2889, r_knee: 0.2342, r_ankle_pitch: -0.4595,
    r_ankle_roll: -0.0478}
- beat: 5.5
  pose: {head_pan: -0.0729, head_tilt: -0.0669, l_shoulder_pitch: 1.3724, l_shoulder_roll: 0.4897, l_elbow: 1.5527, r_shoulder_pitch: 1.5927, r_shoulder_roll: -0.1706, r_elbow: 2.0707, l_hip_yaw: 0.035,
    l_hip_roll: -0.0635, l_hip_pitch: 1.2006, l_knee: 1.198, l_ankle_pitch: 0.5947, l_ankle_roll: 0.0579, r_hip_yaw: 0.0961, r_hip_roll: 0.0264, r_hip_pitch: 1.289, r_knee: 0.234, r_ankle_pitch: -0.4588,
    r_ankle_roll: -0.0507}
- beat: 5.625
  pose: {head_pan: -0.0736, head_tilt: -0.0663, l_shoulder_pitch: 1.3741, l_shoulder_roll: 0.4913, l_elbow: 1.55, r_shoulder_pitch: 1.5974, r_shoulder_roll: -0.1701, r_elbow: 2.0697, l_hip_yaw: 0.0317,
    l_hip_roll: -0.0559, l_hip_pitch: 1.2024, l_knee: 1.1981, l_ankle_pitch: 0.5931, l_ankle_roll: 0.0547, r_hip_yaw: 0.0928, r_hip_roll: 0.0341, r_hip_pitch: 1.2883, r_knee: 0.2339, r_ankle_pitch: -0.4576,
    r_ankle_roll: -0.054}
- beat: 5.75
  pose: {head_pan: -0.0731, head_tilt: -0.0662, l_shoulder_pitch: 1.3733, l_shoulder_roll: 0.4971, l_elbow: 1.5456, r_shoulder_pitch: 1.601, r_shoulder_roll: -0.1677, r_elbow: 2.0673, l_hip_yaw: 0.0272,
    l_hip_roll: -0.0492, l_hip_pitch: 1.2013, l_knee: 1.1956, l_ankle_pitch: 0.5907, l_ankle_roll: 0.0517, r_hip_yaw: 0.0882, r_hip_roll: 0.0409, r_hip_pitch: 1.2862, r_knee: 0.2343, r_ankle_pitch: -0.4556,
    r_ankle_roll: -0.0571}
- beat: 5.875
  pose: {head_pan: -0.0724, head_tilt: -0.0668, l_shoulder_pitch: 1.3694, l_shoulder_roll: 0.5069, l_elbow: 1.5435, r_shoulder_pitch: 1.6005, r_shoulder_roll: -0.1648, r_elbow: 2.0656, l_hip_yaw: 0.0224,
    l_hip_roll: -0.042, l_hip_pitch: 1.1984, l_knee: 1.1919, l_ankle_pitch: 0.5882, l_ankle_roll: 0.0484, r_hip_yaw: 0.0833, r_hip_roll: 0.048, r_hip_pitch: 1.2828, r_knee: 0.2352, r_ankle_pitch: -0.4527,
    r_ankle_roll: -0.0603}
- beat: 6
  pose: {head_pan: -0.0715, head_tilt: -0.0683, l_shoulder_pitch: 1.3633, l_shoulder_roll: 0.519, l_elbow: 1.5448, r_shoulder_pitch: 1.5963, r_shoulder_roll: -0.1637, r_elbow: 2.0653, l_hip_yaw: 0.0177,
    l_hip_roll: -0.0332, l_hip_pitch: 1.1947, l_knee: 1.1883, l_ankle_pitch: 0.5859, l_ankle_roll: 0.0444, r_hip_yaw: 0.0784, r_hip_roll: 0.0569, r_hip_pitch: 1.2784, r_knee: 0.2364, r_ankle_pitch: -0.449,
    r_ankle_roll: -0.0642}
- beat: 6.125
  pose: {head_pan: -0.0698, head_tilt: -0.0706, l_shoulder_pitch: 1.3521, l_shoulder_roll: 0.5295, l_elbow: 1.5492, r_shoulder_pitch: 1.5912, r_shoulder_roll: -0.1649, r_elbow: 2.0649, l_hip_yaw: 0.0128,
    l_hip_roll: -0.024, l_hip_pitch: 1.189, l_knee: 1.1838, l_ankle_pitch: 0.5837, l_ankle_roll: 0.0403, r_hip_yaw: 0.0731, r_hip_roll: 0.0662, r_hip_pitch: 1.2727, r_knee: 0.2379, r_ankle_pitch: -0.4446,
    r_ankle_roll: -0.0681}
- beat: 6.25
  pose: {head_pan: -0.0672, head_tilt: -0.0744, l_shoulder_pitch: 1.3324, l_shoulder_roll: 0.5359, l_elbow: 1.5554, r_shoulder_pitch: 1.5864, r_shoulder_roll: -0.168, r_elbow: 2.0637, l_hip_yaw: 0.008,
    l_hip_roll: -0.0157, l_hip_pitch: 1.1793, l_knee: 1.1774, l_ankle_pitch: 0.5818, l_ankle_roll: 0.0367, r_hip_yaw: 0.0678, r_hip_roll: 0.0746, r_hip_pitch: 1.2644, r_knee: 0.2401, r_ankle_pitch: -0.4389,
    r_ankle_roll: -0.0715}
- beat: 6.375
  pose: {head_pan: -0.0645, head_tilt: -0.0791, l_shoulder_pitch: 1.3099, l_shoulder_roll: 0.5391, l_elbow: 1.5604, r_shoulder_pitch: 1.5813, r_shoulder_roll: -0.1716, r_elbow: 2.0636, l_hip_yaw: 0.0037,
    l_hip_roll: -0.0072, l_hip_pitch: 1.1673, l_knee: 1.1706, l_ankle_pitch: 0.5804, l_ankle_roll: 0.033, r_hip_yaw: 0.0627, r_hip_roll: 0.0832, r_hip_pitch: 1.2546, r_knee: 0.2429, r_ankle_pitch: -0.4324,
    r_ankle_roll: -0.0749}
- beat: 6.5
  pose: {head_pan: -0.0622, head_tilt: -0.0834, l_shoulder_pitch: 1.2923, l_shoulder_roll: 0.5389, l_elbow: 1.5634, r_shoulder_pitch: 1.5764, r_shoulder_roll: -0.1741, r_elbow: 2.0666, l_hip_yaw: -0.0007,
    l_hip_roll: 0.0027, l_hip_pitch: 1.1569, l_knee: 1.1651, l_ankle_pitch: 0.5792, l_ankle_roll: 0.0289, r_hip_yaw: 0.0576, r_hip_roll: 0.0931, r_hip_pitch: 1.2454, r_knee: 0.2456, r_ankle_pitch: -0.426,
    r_ankle_roll: -0.0787}
- beat: 6.625
  pose: {head_pan: -0.0601, head_tilt: -0.0855, l_shoulder_pitch: 1.2792, l_shoulder_roll: 0.5355, l_elbow: 1.5663, r_shoulder_pitch: 1.5731, r_shoulder_roll: -0.1738, r_elbow: 2.0706, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0131, l_hip_pitch: 1.1506, l_knee: 1.1611, l_ankle_pitch: 0.5775, l_ankle_roll: 0.0245, r_hip_yaw: 0.052, r_hip_roll: 0.1035, r_hip_pitch: 1.2388, r_knee: 0.2475, r_ankle_pitch: -0.4209,
    r_ankle_roll: -0.0828}
- beat: 6.75
  pose: {head_pan: -0.0578, head_tilt: -0.0852, l_shoulder_pitch: 1.2661, l_shoulder_roll: 0.5299, l_elbow: 1.571, r_shoulder_pitch: 1.5717, r_shoulder_roll: -0.1685, r_elbow: 2.0725, l_hip_yaw: -0.0116,
    l_hip_roll: 0.0236, l_hip_pitch: 1.149, l_knee: 1.1586, l_ankle_pitch: 0.5751, l_ankle_roll: 0.0201, r_hip_yaw: 0.046, r_hip_roll: 0.1137, r_hip_pitch: 1.2354, r_knee: 0.2485, r_ankle_pitch: -0.4174,
    r_ankle_roll: -0.0868}
- beat: 6.875
  pose: {head_pan: -0.0554, head_tilt: -0.0842, l_shoulder_pitch: 1.2502, l_shoulder_roll: 0.5253, l_elbow: 1.5768, r_shoulder_pitch: 1.5716, r_shoulder_roll: -0.1597, r_elbow: 2.0719, l_hip_yaw: -0.0172,
    l_hip_roll: 0.0346, l_hip_pitch: 1.1505, l_knee: 1.1577, l_ankle_pitch: 0.5728, l_ankle_roll: 0.0154, r_hip_yaw: 0.0403, r_hip_roll: 0.1245, r_hip_pitch: 1.2339, r_knee: 0.2488, r_ankle_pitch: -0.4148,
    r_ankle_roll: -0.0912}
- beat: 7
  pose: {head_pan: -0.0529, head_tilt: -0.0829, l_shoulder_pitch: 1.2323, l_shoulder_roll: 0.5252, l_elbow: 1.5821, r_shoulder_pitch: 1.5729, r_shoulder_roll: -0.1494, r_elbow: 2.0705, l_hip_yaw: -0.0218,
    l_hip_roll: 0.0473, l_hip_pitch: 1.155, l_knee: 1.1591, l_ankle_pitch: 0.5711, l_ankle_roll: 0.0099, r_hip_yaw: 0.0357, r_hip_roll: 0.1367, r_hip_pitch: 1.234, r_knee: 0.2485, r_ankle_pitch: -0.4131,
    r_ankle_roll: -0.0962}
- beat: 7.125
  pose: {head_pan: -0.0509, head_tilt: -0.0818, l_shoulder_pitch: 1.2142, l_shoulder_roll: 0.5295, l_elbow: 1.5858, r_shoulder_pitch: 1.5746, r_shoulder_roll: -0.14, r_elbow: 2.0697, l_hip_yaw: -0.0254,
    l_hip_roll: 0.0616, l_hip_pitch: 1.1604, l_knee: 1.1619, l_ankle_pitch: 0.5701, l_ankle_roll: 0.0037, r_hip_yaw: 0.0321, r_hip_roll: 0.1505, r_hip_pitch: 1.2341, r_knee: 0.2479, r_ankle_pitch: -0.4115,
    r_ankle_roll: -0.1019}
- beat: 7.25
  pose: {head_pan: -0.0497, head_tilt: -0.0812, l_shoulder_pitch: 1.1971, l_shoulder_roll: 0.5372, l_elbow: 1.5887, r_shoulder_pitch: 1.5752, r_shoulder_roll: -0.1327, r_elbow: 2.0702, l_hip_yaw: -0.0282,
    l_hip_roll: 0.0783, l_hip_pitch: 1.1646, l_knee: 1.1655, l_ankle_pitch: 0.5701, l_ankle_roll: -0.0034, r_hip_yaw: 0.0291, r_hip_roll: 0.1665, r_hip_pitch: 1.2327, r_knee: 0.2475, r_ankle_pitch: -0.409,
    r_ankle_roll: -0.1084}
- beat: 7.375
  pose: {head_pan: -0.0491, head_tilt: -0.0806, l_shoulder_pitch: 1.1818, l_shoulder_roll: 0.5468, l_elbow: 1.5925, r_shoulder_pitch: 1.5744, r_shoulder_roll: -0.1272, r_elbow: 2.0717, l_hip_yaw: -0.0306,
    l_hip_roll: 0.097, l_hip_pitch: 1.1681, l_knee: 1.1695, l_ankle_pitch: 0.5706, l_ankle_roll: -0.0114, r_hip_yaw: 0.0265, r_hip_roll: 0.1845, r_hip_pitch: 1.2303, r_knee: 0.2473, r_ankle_pitch: -0.4058,
    r_ankle_roll: -0.1156}
- beat: 7.5
  pose: {head_pan: -0.0483, head_tilt: -0.08, l_shoulder_pitch: 1.169, l_shoulder_roll: 0.5549, l_elbow: 1.597, r_shoulder_pitch: 1.5726, r_shoulder_roll: -0.1231, r_elbow: 2.0721, l_hip_yaw: -0.0336, l_hip_roll: 0.1159,
    l_hip_pitch: 1.172, l_knee: 1.1731, l_ankle_pitch: 0.5706, l_ankle_roll: -0.0195, r_hip_yaw: 0.0231, r_hip_roll: 0.2025, r_hip_pitch: 1.2281, r_knee: 0.247, r_ankle_pitch: -0.4026, r_ankle_roll: -0.1227}
- beat: 7.625
  pose: {head_pan: -0.0475, head_tilt: -0.0803, l_shoulder_pitch: 1.1561, l_shoulder_roll: 0.5575, l_elbow: 1.6002, r_shoulder_pitch: 1.57, r_shoulder_roll: -0.1202, r_elbow: 2.0684, l_hip_yaw: -0.0381,
    l_hip_roll: 0.1323, l_hip_pitch: 1.1748, l_knee: 1.1744, l_ankle_pitch: 0.5695, l_ankle_roll: -0.0266, r_hip_yaw: 0.0183, r_hip_roll: 0.2181, r_hip_pitch: 1.226, r_knee: 0.2467, r_ankle_pitch: -0.3995,
    r_ankle_roll: -0.1287}
- beat: 7.75
  pose: {head_pan: -0.0484, head_tilt: -0.0821, l_shoulder_pitch: 1.1383, l_shoulder_roll: 0.5532, l_elbow: 1.6025, r_shoulder_pitch: 1.5667, r_shoulder_roll: -0.1192, r_elbow: 2.061, l_hip_yaw: -0.0435,
    l_hip_roll: 0.1447, l_hip_pitch: 1.1738, l_knee: 1.1726, l_ankle_pitch: 0.5677, l_ankle_roll: -0.0318, r_hip_yaw: 0.0124, r_hip_roll: 0.2298, r_hip_pitch: 1.2224, r_knee: 0.2472, r_ankle_pitch: -0.3959,
    r_ankle_roll: -0.1331}
- beat: 7.875
  pose: {head_pan: -0.0513, head_tilt: -0.0853, l_shoulder_pitch: 1.1108, l_shoulder_roll: 0.5432, l_elbow: 1.6063, r_shoulder_pitch: 1.5642, r_shoulder_roll: -0.1214, r_elbow: 2.0539, l_hip_yaw: -0.0494,
    l_hip_roll: 0.1522, l_hip_pitch: 1.1673, l_knee: 1.1675, l_ankle_pitch: 0.5657, l_ankle_roll: -0.0348, r_hip_yaw: 0.006, r_hip_roll: 0.2368, r_hip_pitch: 1.2163, r_knee: 0.2486, r_ankle_pitch: -0.3914,
    r_ankle_roll: -0.1353}
- beat: 8
  pose: {head_pan: -0.054, head_tilt: -0.0887, l_shoulder_pitch: 1.0747, l_shoulder_roll: 0.5315, l_elbow: 1.6126, r_shoulder_pitch: 1.5636, r_shoulder_roll: -0.1262, r_elbow: 2.0507, l_hip_yaw: -0.0552,
    l_hip_roll: 0.1547, l_hip_pitch: 1.1554, l_knee: 1.1593, l_ankle_pitch: 0.5639, l_ankle_roll: -0.0355, r_hip_yaw: -0.0006, r_hip_roll: 0.2392, r_hip_pitch: 1.2077, r_knee: 0.2512, r_ankle_pitch: -0.3858,
    r_ankle_roll: -0.1356}
- beat: 8.125
  pose: {head_pan: -0.0546, head_tilt: -0.0921, l_shoulder_pitch: 1.0354, l_shoulder_roll: 0.5223, l_elbow: 1.6208, r_shoulder_pitch: 1.5652, r_shoulder_roll: -0.1309, r_elbow: 2.051, l_hip_yaw: -0.0604,
    l_hip_roll: 0.1527, l_hip_pitch: 1.1391, l_knee: 1.149, l_ankle_pitch: 0.5624, l_ankle_roll: -0.0344, r_hip_yaw: -0.0066, r_hip_roll: 0.2374, r_hip_pitch: 1.1974, r_knee: 0.2546, r_ankle_pitch: -0.3797,
    r_ankle_roll: -0.1342}
- beat: 8.25
  pose: {head_pan: -0.0535, head_tilt: -0.0957, l_shoulder_pitch: 0.9977, l_shoulder_roll: 0.5166, l_elbow: 1.6301, r_shoulder_pitch: 1.5676, r_shoulder_roll: -0.1335, r_elbow: 2.0522, l_hip_yaw: -0.0643,
    l_hip_roll: 0.1475, l_hip_pitch: 1.1204, l_knee: 1.138, l_ankle_pitch: 0.5616, l_ankle_roll: -0.032, r_hip_yaw: -0.0113, r_hip_roll: 0.2327, r_hip_pitch: 1.1861, r_knee: 0.2587, r_ankle_pitch: -0.3734,
    r_ankle_roll: -0.1318}
- beat: 8.375
  pose: {head_pan: -0.0516, head_tilt: -0.0989, l_shoulder_pitch: 0.9628, l_shoulder_roll: 0.5151, l_elbow: 1.6407, r_shoulder_pitch: 1.5709, r_shoulder_roll: -0.1348, r_elbow: 2.0538, l_hip_yaw: -0.0663,
    l_hip_roll: 0.1388, l_hip_pitch: 1.1005, l_knee: 1.1268, l_ankle_pitch: 0.5614, l_ankle_roll: -0.0282, r_hip_yaw: -0.0141, r_hip_roll: 0.2246, r_hip_pitch: 1.175, r_knee: 0.2629, r_ankle_pitch: -0.3675,
    r_ankle_roll: -0.1282}
- beat: 8.5
  pose: {head_pan: -0.0504, head_tilt: -0.1008, l_shoulder_pitch: 0.9304, l_shoulder_roll: 0.5165, l_elbow: 1.6515, r_shoulder_pitch: 1.5756, r_shoulder_roll: -0.1358, r_elbow: 2.0555, l_hip_yaw: -0.0664,
    l_hip_roll: 0.1273, l_hip_pitch: 1.0818, l_knee: 1.1165, l_ankle_pitch: 0.5617, l_ankle_roll: -0.0233, r_hip_yaw: -0.0148, r_hip_roll: 0.2139, r_hip_pitch: 1.1656, r_knee: 0.2669, r_ankle_pitch: -0.3629,
    r_ankle_roll: -0.1238}
- beat: 8.625
  pose: {head_pan: -0.0511, head_tilt: -0.1, l_shoulder_pitch: 0.9032, l_shoulder_roll: 0.5199, l_elbow: 1.6598, r_shoulder_pitch: 1.5806, r_shoulder_roll: -0.1362, r_elbow: 2.0563, l_hip_yaw: -0.0642,
    l_hip_roll: 0.1137, l_hip_pitch: 1.0674, l_knee: 1.1084, l_ankle_pitch: 0.5623, l_ankle_roll: -0.0176, r_hip_yaw: -0.0129, r_hip_roll: 0.2011, r_hip_pitch: 1.1597, r_knee: 0.2699, r_ankle_pitch: -0.3605,
    r_ankle_roll: -0.1187}
- beat: 8.75
  pose: {head_pan: -0.0531, head_tilt: -0.0974, l_shoulder_pitch: 0.8816, l_shoulder_roll: 0.5228, l_elbow: 1.6632, r_shoulder_pitch: 1.5845, r_shoulder_roll: -0.1356, r_elbow: 2.056, l_hip_yaw: -0.0609,
    l_hip_roll: 0.0989, l_hip_pitch: 1.0571, l_knee: 1.102, l_ankle_pitch: 0.5627, l_ankle_roll: -0.0115, r_hip_yaw: -0.0097, r_hip_roll: 0.1872, r_hip_pitch: 1.157, r_knee: 0.2719, r_ankle_pitch: -0.36,
    r_ankle_roll: -0.1133}
- beat: 8.875
  pose: {head_pan: -0.0551, head_tilt: -0.095, l_shoulder_pitch: 0.8651, l_shoulder_roll: 0.5229, l_elbow: 1.6604, r_shoulder_pitch: 1.5855, r_shoulder_roll: -0.1332, r_elbow: 2.0547, l_hip_yaw: -0.057,
    l_hip_roll: 0.0828, l_hip_pitch: 1.0492, l_knee: 1.0961, l_ankle_pitch: 0.5627, l_ankle_roll: -0.0049, r_hip_yaw: -0.0057, r_hip_roll: 0.1718, r_hip_pitch: 1.1564, r_knee: 0.2732, r_ankle_pitch: -0.3609,
    r_ankle_roll: -0.1074}
- beat: 9
  pose: {head_pan: -0.0563, head_tilt: -0.0941, l_shoulder_pitch: 0.8503, l_shoulder_roll: 0.5201, l_elbow: 1.6559, r_shoulder_pitch: 1.5833, r_shoulder_roll: -0.1296, r_elbow: 2.0538, l_hip_yaw: -0.0525,
    l_hip_roll: 0.066, l_hip_pitch: 1.0409, l_knee: 1.0901, l_ankle_pitch: 0.5629, l_ankle_roll: 0.0019, r_hip_yaw: -0.0013, r_hip_roll: 0.1558, r_hip_pitch: 1.1557, r_knee: 0.2745, r_ankle_pitch: -0.3618,
    r_ankle_roll: -0.1013}
- beat: 9.125
  pose: {head_pan: -0.057, head_tilt: -0.0945, l_shoulder_pitch: 0.8358, l_shoulder_roll: 0.5153, l_elbow: 1.6543, r_shoulder_pitch: 1.5801, r_shoulder_roll: -0.1261, r_elbow: 2.0546, l_hip_yaw: -0.0467,
    l_hip_roll: 0.0498, l_hip_pitch: 1.0319, l_knee: 1.0849, l_ankle_pitch: 0.564, l_ankle_roll: 0.0086, r_hip_yaw: 0.0044, r_hip_roll: 0.1402, r_hip_pitch: 1.1543, r_knee: 0.2759, r_ankle_pitch: -0.3625,
    r_ankle_roll: -0.0952}
- beat: 9.25
  pose: {head_pan: -0.0578, head_tilt: -0.0955, l_shoulder_pitch: 0.8231, l_shoulder_roll: 0.5108, l_elbow: 1.6559, r_shoulder_pitch: 1.5784, r_shoulder_roll: -0.1241, r_elbow: 2.0568, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0356, l_hip_pitch: 1.0246, l_knee: 1.0821, l_ankle_pitch: 0.5663, l_ankle_roll: 0.0144, r_hip_yaw: 0.0115, r_hip_roll: 0.1265, r_hip_pitch: 1.1534, r_knee: 0.277, r_ankle_pitch: -0.3635,
    r_ankle_roll: -0.0898}
- beat: 9.375
  pose: {head_pan: -0.0587, head_tilt: -0.0968, l_shoulder_pitch: 0.8168, l_shoulder_roll: 0.5085, l_elbow: 1.6585, r_shoulder_pitch: 1.5775, r_shoulder_roll: -0.1249, r_elbow: 2.0596, l_hip_yaw: -0.0321,
    l_hip_roll: 0.0254, l_hip_pitch: 1.0219, l_knee: 1.0831, l_ankle_pitch: 0.5693, l_ankle_roll: 0.0187, r_hip_yaw: 0.0191, r_hip_roll: 0.1168, r_hip_pitch: 1.1543, r_knee: 0.2771, r_ankle_pitch: -0.3654,
    r_ankle_roll: -0.0859}
- beat: 9.5
  pose: {head_pan: -0.0591, head_tilt: -0.0979, l_shoulder_pitch: 0.8175, l_shoulder_roll: 0.5092, l_elbow: 1.6604, r_shoulder_pitch: 1.575, r_shoulder_roll: -0.127, r_elbow: 2.061, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0194, l_hip_pitch: 1.0243, l_knee: 1.0871, l_ankle_pitch: 0.5723, l_ankle_roll: 0.0213, r_hip_yaw: 0.026, r_hip_roll: 0.1109, r_hip_pitch: 1.1573, r_knee: 0.2762, r_ankle_pitch: -0.3683,
    r_ankle_roll: -0.0836}
- beat: 9.625
  pose: {head_pan: -0.0588, head_tilt: -0.0986, l_shoulder_pitch: 0.8223, l_shoulder_roll: 0.5123, l_elbow: 1.6622, r_shoulder_pitch: 1.5717, r_shoulder_roll: -0.1285, r_elbow: 2.0611, l_hip_yaw: -0.0203,
    l_hip_roll: 0.0164, l_hip_pitch: 1.0311, l_knee: 1.0931, l_ankle_pitch: 0.5747, l_ankle_roll: 0.0226, r_hip_yaw: 0.0315, r_hip_roll: 0.1079, r_hip_pitch: 1.1624, r_knee: 0.2744, r_ankle_pitch: -0.372,
    r_ankle_roll: -0.0825}
- beat: 9.75
  pose: {head_pan: -0.0585, head_tilt: -0.0989, l_shoulder_pitch: 0.8285, l_shoulder_roll: 0.5158, l_elbow: 1.6649, r_shoulder_pitch: 1.5703, r_shoulder_roll: -0.1295, r_elbow: 2.0614, l_hip_yaw: -0.0164,
    l_hip_roll: 0.015, l_hip_pitch: 1.0414, l_knee: 1.1002, l_ankle_pitch: 0.5764, l_ankle_roll: 0.0233, r_hip_yaw: 0.0359, r_hip_roll: 0.1065, r_hip_pitch: 1.1693, r_knee: 0.2719, r_ankle_pitch: -0.3766,
    r_ankle_roll: -0.0821}
- beat: 9.875
  pose: {head_pan: -0.0587, head_tilt: -0.0997, l_shoulder_pitch: 0.8357, l_shoulder_roll: 0.5181, l_elbow: 1.6676, r_shoulder_pitch: 1.5722, r_shoulder_roll: -0.1311, r_elbow: 2.0619, l_hip_yaw: -0.0137,
    l_hip_roll: 0.015, l_hip_pitch: 1.0538, l_knee: 1.1079, l_ankle_pitch: 0.5776, l_ankle_roll: 0.0234, r_hip_yaw: 0.0393, r_hip_roll: 0.1063, r_hip_pitch: 1.1774, r_knee: 0.2691, r_ankle_pitch: -0.3815,
    r_ankle_roll: -0.0822}
- beat: 10
  pose: {head_pan: -0.059, head_tilt: -0.1006, l_shoulder_pitch: 0.8432, l_shoulder_roll: 0.5193, l_elbow: 1.6692, r_shoulder_pitch: 1.5763, r_shoulder_roll: -0.1334, r_elbow: 2.0617, l_hip_yaw: -0.012,
    l_hip_roll: 0.0154, l_hip_pitch: 1.0665, l_knee: 1.115, l_ankle_pitch: 0.5782, l_ankle_roll: 0.0233, r_hip_yaw: 0.0416, r_hip_roll: 0.1066, r_hip_pitch: 1.1854, r_knee: 0.2662, r_ankle_pitch: -0.3863,
    r_ankle_roll: -0.0824}
- beat: 10.125
  pose: {head_pan: -0.059, head_tilt: -0.1007, l_shoulder_pitch: 0.8493, l_shoulder_roll: 0.5201, l_elbow: 1.6707, r_shoulder_pitch: 1.5813, r_shoulder_roll: -0.1361, r_elbow: 2.0615, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0147, l_hip_pitch: 1.078, l_knee: 1.1204, l_ankle_pitch: 0.578, l_ankle_roll: 0.0237, r_hip_yaw: 0.043, r_hip_roll: 0.1057, r_hip_pitch: 1.1932, r_knee: 0.2635, r_ankle_pitch: -0.3908,
    r_ankle_roll: -0.0822}
- beat: 10.25
  pose: {head_pan: -0.0589, head_tilt: -0.0998, l_shoulder_pitch: 0.8537, l_shoulder_roll: 0.5207, l_elbow: 1.6731, r_shoulder_pitch: 1.5869, r_shoulder_roll: -0.1389, r_elbow: 2.062, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0113, l_hip_pitch: 1.0884, l_knee: 1.1238, l_ankle_pitch: 0.577, l_ankle_roll: 0.0251, r_hip_yaw: 0.0438, r_hip_roll: 0.1022, r_hip_pitch: 1.2011, r_knee: 0.261, r_ankle_pitch: -0.3953,
    r_ankle_roll: -0.081}
- beat: 10.375
  pose: {head_pan: -0.0592, head_tilt: -0.0989, l_shoulder_pitch: 0.8582, l_shoulder_roll: 0.5215, l_elbow: 1.6758, r_shoulder_pitch: 1.5912, r_shoulder_roll: -0.1405, r_elbow: 2.0625, l_hip_yaw: -0.0108,
    l_hip_roll: 0.005, l_hip_pitch: 1.0983, l_knee: 1.1263, l_ankle_pitch: 0.5758, l_ankle_roll: 0.0278, r_hip_yaw: 0.0448, r_hip_roll: 0.0957, r_hip_pitch: 1.2095, r_knee: 0.2586, r_ankle_pitch: -0.4003,
    r_ankle_roll: -0.0786}
- beat: 10.5
  pose: {head_pan: -0.0597, head_tilt: -0.0992, l_shoulder_pitch: 0.8646, l_shoulder_roll: 0.5217, l_elbow: 1.6776, r_shoulder_pitch: 1.5926, r_shoulder_roll: -0.1417, r_elbow: 2.0628, l_hip_yaw: -0.0098,
    l_hip_roll: -0.0041, l_hip_pitch: 1.1071, l_knee: 1.1279, l_ankle_pitch: 0.5746, l_ankle_roll: 0.0315, r_hip_yaw: 0.0465, r_hip_roll: 0.0866, r_hip_pitch: 1.218, r_knee: 0.2563, r_ankle_pitch: -0.4055,
    r_ankle_roll: -0.0751}
- beat: 10.625
  pose: {head_pan: -0.0602, head_tilt: -0.1001, l_shoulder_pitch: 0.8743, l_shoulder_roll: 0.5196, l_elbow: 1.6786, r_shoulder_pitch: 1.592, r_shoulder_roll: -0.144, r_elbow: 2.0636, l_hip_yaw: -0.0087,
    l_hip_roll: -0.0144, l_hip_pitch: 1.1146, l_knee: 1.1288, l_ankle_pitch: 0.5735, l_ankle_roll: 0.0358, r_hip_yaw: 0.0482, r_hip_roll: 0.0762, r_hip_pitch: 1.2259, r_knee: 0.2543, r_ankle_pitch: -0.4105,
    r_ankle_roll: -0.0711}
- beat: 10.75
  pose: {head_pan: -0.0607, head_tilt: -0.1005, l_shoulder_pitch: 0.8883, l_shoulder_roll: 0.5156, l_elbow: 1.6803, r_shoulder_pitch: 1.591, r_shoulder_roll: -0.1473, r_elbow: 2.0646, l_hip_yaw: -0.0077,
    l_hip_roll: -0.0238, l_hip_pitch: 1.1211, l_knee: 1.1297, l_ankle_pitch: 0.5725, l_ankle_roll: 0.0398, r_hip_yaw: 0.0496, r_hip_roll: 0.0667, r_hip_pitch: 1.2328, r_knee: 0.2525, r_ankle_pitch: -0.4151,
    r_ankle_roll: -0.0673}
- beat: 10.875
  pose: {head_pan: -0.0611, head_tilt: -0.1001, l_shoulder_pitch: 0.9037, l_shoulder_roll: 0.5106, l_elbow: 1.6834, r_shoulder_pitch: 1.5907, r_shoulder_roll: -0.1496, r_elbow: 2.065, l_hip_yaw: -0.0072,
    l_hip_roll: -0.032, l_hip_pitch: 1.1259, l_knee: 1.1298, l_ankle_pitch: 0.5716, l_ankle_roll: 0.0432, r_hip_yaw: 0.0505, r_hip_roll: 0.0585, r_hip_pitch: 1.2382, r_knee: 0.2511, r_ankle_pitch: -0.4186,
    r_ankle_roll: -0.064}
- beat: 11
  pose: {head_pan: -0.0606, head_tilt: -0.0995, l_shoulder_pitch: 0.9137, l_shoulder_roll: 0.5052, l_elbow: 1.6885, r_shoulder_pitch: 1.5915, r_shoulder_roll: -0.1493, r_elbow: 2.0635, l_hip_yaw: -0.0069,
    l_hip_roll: -0.0402, l_hip_pitch: 1.1239, l_knee: 1.1266, l_ankle_pitch: 0.5707, l_ankle_roll: 0.0466, r_hip_yaw: 0.0508, r_hip_roll: 0.0502, r_hip_pitch: 1.2392, r_knee: 0.251, r_ankle_pitch: -0.4198,
    r_ankle_roll: -0.0607}
- beat: 11.125
  pose: {head_pan: -0.0594, head_tilt: -0.0994, l_shoulder_pitch: 0.9152, l_shoulder_roll: 0.5014, l_elbow: 1.6944, r_shoulder_pitch: 1.5906, r_shoulder_roll: -0.1473, r_elbow: 2.0608, l_hip_yaw: -0.0058,
    l_hip_roll: -0.0488, l_hip_pitch: 1.1129, l_knee: 1.1193, l_ankle_pitch: 0.5702, l_ankle_roll: 0.05, r_hip_yaw: 0.0514, r_hip_roll: 0.0417, r_hip_pitch: 1.2343, r_knee: 0.2528, r_ankle_pitch: -0.418,
    r_ankle_roll: -0.0571}
- beat: 11.25
  pose: {head_pan: -0.0577, head_tilt: -0.0988, l_shoulder_pitch: 0.9056, l_shoulder_roll: 0.4997, l_elbow: 1.6998, r_shoulder_pitch: 1.5854, r_shoulder_roll: -0.1448, r_elbow: 2.0571, l_hip_yaw: -0.0024,
    l_hip_roll: -0.0571, l_hip_pitch: 1.089, l_knee: 1.1074, l_ankle_pitch: 0.5713, l_ankle_roll: 0.0531, r_hip_yaw: 0.0536, r_hip_roll: 0.0338, r_hip_pitch: 1.221, r_knee: 0.2573, r_ankle_pitch: -0.4114,
    r_ankle_roll: -0.0536}
- beat: 11.375
  pose: {head_pan: -0.0554, head_tilt: -0.097, l_shoulder_pitch: 0.8854, l_shoulder_roll: 0.4957, l_elbow: 1.7051, r_shoulder_pitch: 1.5778, r_shoulder_roll: -0.1438, r_elbow: 2.0529, l_hip_yaw: 0.0033,
    l_hip_roll: -0.0656, l_hip_pitch: 1.0536, l_knee: 1.0912, l_ankle_pitch: 0.5736, l_ankle_roll: 0.0562, r_hip_yaw: 0.0575, r_hip_roll: 0.0257, r_hip_pitch: 1.2004, r_knee: 0.2645, r_ankle_pitch: -0.4009,
    r_ankle_roll: -0.0499}
- beat: 11.5
  pose: {head_pan: -0.053, head_tilt: -0.0944, l_shoulder_pitch: 0.8498, l_shoulder_roll: 0.4867, l_elbow: 1.7131, r_shoulder_pitch: 1.5677, r_shoulder_roll: -0.1469, r_elbow: 2.0492, l_hip_yaw: 0.011,
    l_hip_roll: -0.0756, l_hip_pitch: 1.0065, l_knee: 1.0691, l_ankle_pitch: 0.5763, l_ankle_roll: 0.0599, r_hip_yaw: 0.0628, r_hip_roll: 0.0162, r_hip_pitch: 1.1732, r_knee: 0.2747, r_ankle_pitch: -0.3863,
    r_ankle_roll: -0.0455}
- beat: 11.625
  pose: {head_pan: -0.0515, head_tilt: -0.0927, l_shoulder_pitch: 0.8032, l_shoulder_roll: 0.4777, l_elbow: 1.7216, r_shoulder_pitch: 1.5523, r_shoulder_roll: -0.1551, r_elbow: 2.0461, l_hip_yaw: 0.0191,
    l_hip_roll: -0.0862, l_hip_pitch: 0.9529, l_knee: 1.0425, l_ankle_pitch: 0.5783, l_ankle_roll: 0.0638, r_hip_yaw: 0.0681, r_hip_roll: 0.0061, r_hip_pitch: 1.1428, r_knee: 0.287, r_ankle_pitch: -0.369,
    r_ankle_roll: -0.0408}
- beat: 11.75
  pose: {head_pan: -0.051, head_tilt: -0.0917, l_shoulder_pitch: 0.7565, l_shoulder_roll: 0.4727, l_elbow: 1.723, r_shoulder_pitch: 1.5292, r_shoulder_roll: -0.1691, r_elbow: 2.0437, l_hip_yaw: 0.025, l_hip_roll: -0.0958,
    l_hip_pitch: 0.8974, l_knee: 1.0125, l_ankle_pitch: 0.5783, l_ankle_roll: 0.0671, r_hip_yaw: 0.0712, r_hip_roll: -0.003, r_hip_pitch: 1.1118, r_knee: 0.3007, r_ankle_pitch: -0.3502, r_ankle_roll: -0.0365}
- beat: 11.875
  pose: {head_pan: -0.051, head_tilt: -0.0906, l_shoulder_pitch: 0.7206, l_shoulder_roll: 0.4696, l_elbow: 1.7151, r_shoulder_pitch: 1.5011, r_shoulder_roll: -0.1853, r_elbow: 2.043, l_hip_yaw: 0.028, l_hip_roll: -0.1026,
    l_hip_pitch: 0.8445, l_knee: 0.9825, l_ankle_pitch: 0.5767, l_ankle_roll: 0.0693, r_hip_yaw: 0.0716, r_hip_roll: -0.0094, r_hip_pitch: 1.0822, r_knee: 0.3148, r_ankle_pitch: -0.3311, r_ankle_roll: -0.0336}
- beat: 12
  pose: {head_pan: -0.0514, head_tilt: -0.0898, l_shoulder_pitch: 0.7042, l_shoulder_roll: 0.4634, l_elbow: 1.7005, r_shoulder_pitch: 1.4748, r_shoulder_roll: -0.1985, r_elbow: 2.044, l_hip_yaw: 0.0291,
    l_hip_roll: -0.1054, l_hip_pitch: 0.7978, l_knee: 0.9563, l_ankle_pitch: 0.5749, l_ankle_roll: 0.07, r_hip_yaw: 0.0704, r_hip_roll: -0.0119, r_hip_pitch: 1.0554, r_knee: 0.3282, r_ankle_pitch: -0.3132,
    r_ankle_roll: -0.0322}
- beat: 12.125
  pose: {head_pan: -0.052, head_tilt: -0.09, l_shoulder_pitch: 0.7096, l_shoulder_roll: 0.4516, l_elbow: 1.6834, r_shoulder_pitch: 1.4585, r_shoulder_roll: -0.205, r_elbow: 2.0443, l_hip_yaw: 0.03, l_hip_roll: -0.1047,
    l_hip_pitch: 0.7582, l_knee: 0.936, l_ankle_pitch: 0.5742, l_ankle_roll: 0.0696, r_hip_yaw: 0.0692, r_hip_roll: -0.0107, r_hip_pitch: 1.0315, r_knee: 0.3402, r_ankle_pitch: -0.2973, r_ankle_roll: -0.0323}
- beat: 12.25
  pose: {head_pan: -0.0529, head_tilt: -0.0909, l_shoulder_pitch: 0.7323, l_shoulder_roll: 0.4379, l_elbow: 1.6696, r_shoulder_pitch: 1.4551, r_shoulder_roll: -0.205, r_elbow: 2.0427, l_hip_yaw: 0.0317,
    l_hip_roll: -0.101, l_hip_pitch: 0.7241, l_knee: 0.9215, l_ankle_pitch: 0.5752, l_ankle_roll: 0.0681, r_hip_yaw: 0.0691, r_hip_roll: -0.0066, r_hip_pitch: 1.0099, r_knee: 0.3508, r_ankle_pitch: -0.2832,
    r_ankle_roll: -0.0335}
- beat: 12.375
  pose: {head_pan: -0.0539, head_tilt: -0.092, l_shoulder_pitch: 0.7644, l_shoulder_roll: 0.4283, l_elbow: 1.6632, r_shoulder_pitch: 1.4614, r_shoulder_roll: -0.202, r_elbow: 2.0412, l_hip_yaw: 0.0337,
    l_hip_roll: -0.0953, l_hip_pitch: 0.6926, l_knee: 0.9099, l_ankle_pitch: 0.5773, l_ankle_roll: 0.0658, r_hip_yaw: 0.0694, r_hip_roll: -0.0004, r_hip_pitch: 0.989, r_knee: 0.361, r_ankle_pitch: -0.2697,
    r_ankle_roll: -0.0356}
- beat: 12.5
  pose: {head_pan: -0.0544, head_tilt: -0.0926, l_shoulder_pitch: 0.7981, l_shoulder_roll: 0.4271, l_elbow: 1.6619, r_shoulder_pitch: 1.4694, r_shoulder_roll: -0.1995, r_elbow: 2.0418, l_hip_yaw: 0.0345,
    l_hip_roll: -0.0892, l_hip_pitch: 0.6598, l_knee: 0.8972, l_ankle_pitch: 0.5789, l_ankle_roll: 0.0634, r_hip_yaw: 0.0683, r_hip_roll: 0.0062, r_hip_pitch: 0.9675, r_knee: 0.3722, r_ankle_pitch: -0.2551,
    r_ankle_roll: -0.0379}
- beat: 12.625
  pose: {head_pan: -0.0538, head_tilt: -0.0928, l_shoulder_pitch: 0.827, l_shoulder_roll: 0.4356, l_elbow: 1.6607, r_shoulder_pitch: 1.4711, r_shoulder_roll: -0.1973, r_elbow: 2.0439, l_hip_yaw: 0.0336,
    l_hip_roll: -0.084, l_hip_pitch: 0.6227, l_knee: 0.8806, l_ankle_pitch: 0.5794, l_ankle_roll: 0.061, r_hip_yaw: 0.0655, r_hip_roll: 0.0118, r_hip_pitch: 0.9443, r_knee: 0.3857, r_ankle_pitch: -0.2381,
    r_ankle_roll: -0.04}
- beat: 12.75
  pose: {head_pan: -0.0525, head_tilt: -0.0934, l_shoulder_pitch: 0.8448, l_shoulder_roll: 0.4492, l_elbow: 1.6551, r_shoulder_pitch: 1.4639, r_shoulder_roll: -0.1951, r_elbow: 2.0454, l_hip_yaw: 0.0326,
    l_hip_roll: -0.0805, l_hip_pitch: 0.5796, l_knee: 0.8597, l_ankle_pitch: 0.5791, l_ankle_roll: 0.0592, r_hip_yaw: 0.0623, r_hip_roll: 0.0158, r_hip_pitch: 0.9187, r_knee: 0.4024, r_ankle_pitch: -0.2182,
    r_ankle_roll: -0.0416}
- beat: 12.875
  pose: {head_pan: -0.051, head_tilt: -0.0964, l_shoulder_pitch: 0.8466, l_shoulder_roll: 0.4622, l_elbow: 1.6399, r_shoulder_pitch: 1.4489, r_shoulder_roll: -0.1975, r_elbow: 2.0463, l_hip_yaw: 0.0327,
    l_hip_roll: -0.079, l_hip_pitch: 0.5286, l_knee: 0.8344, l_ankle_pitch: 0.5788, l_ankle_roll: 0.0581, r_hip_yaw: 0.0598, r_hip_roll: 0.0177, r_hip_pitch: 0.8903, r_knee: 0.4235, r_ankle_pitch: -0.1946,
    r_ankle_roll: -0.0423}
- beat: 13
  pose: {head_pan: -0.0499, head_tilt: -0.102, l_shoulder_pitch: 0.8381, l_shoulder_roll: 0.4699, l_elbow: 1.6135, r_shoulder_pitch: 1.4299, r_shoulder_roll: -0.2093, r_elbow: 2.0485, l_hip_yaw: 0.0326,
    l_hip_roll: -0.0787, l_hip_pitch: 0.4735, l_knee: 0.8068, l_ankle_pitch: 0.5784, l_ankle_roll: 0.0576, r_hip_yaw: 0.0569, r_hip_roll: 0.0184, r_hip_pitch: 0.8606, r_knee: 0.4479, r_ankle_pitch: -0.1683,
    r_ankle_roll: -0.0425}
- beat: 13.125
  pose: {head_pan: -0.0483, head_tilt: -0.1091, l_shoulder_pitch: 0.8206, l_shoulder_roll: 0.4659, l_elbow: 1.5779, r_shoulder_pitch: 1.4052, r_shoulder_roll: -0.2336, r_elbow: 2.0535, l_hip_yaw: 0.0297,
    l_hip_roll: -0.0804, l_hip_pitch: 0.4189, l_knee: 0.7781, l_ankle_pitch: 0.5768, l_ankle_roll: 0.0581, r_hip_yaw: 0.0512, r_hip_roll: 0.0171, r_hip_pitch: 0.8325, r_knee: 0.4752, r_ankle_pitch: -0.1403,
    r_ankle_roll: -0.0417}
- beat: 13.25
  pose: {head_pan: -0.0451, head_tilt: -0.1143, l_shoulder_pitch: 0.7941, l_shoulder_roll: 0.4496, l_elbow: 1.5464, r_shoulder_pitch: 1.3762, r_shoulder_roll: -0.2619, r_elbow: 2.0593, l_hip_yaw: 0.0235,
    l_hip_roll: -0.0852, l_hip_pitch: 0.3695, l_knee: 0.7494, l_ankle_pitch: 0.5732, l_ankle_roll: 0.0599, r_hip_yaw: 0.0426, r_hip_roll: 0.0126, r_hip_pitch: 0.809, r_knee: 0.5032, r_ankle_pitch: -0.1132,
    r_ankle_roll: -0.0397}
- beat: 13.375
  pose: {head_pan: -0.0407, head_tilt: -0.1152, l_shoulder_pitch: 0.7616, l_shoulder_roll: 0.4198, l_elbow: 1.5283, r_shoulder_pitch: 1.3471, r_shoulder_roll: -0.2843, r_elbow: 2.0617, l_hip_yaw: 0.0137,
    l_hip_roll: -0.0924, l_hip_pitch: 0.3295, l_knee: 0.7238, l_ankle_pitch: 0.5682, l_ankle_roll: 0.0627, r_hip_yaw: 0.0309, r_hip_roll: 0.0055, r_hip_pitch: 0.7916, r_knee: 0.5298, r_ankle_pitch: -0.0887,
    r_ankle_roll: -0.0367}
- beat: 13.5
  pose: {head_pan: -0.0376, head_tilt: -0.1137, l_shoulder_pitch: 0.7346, l_shoulder_roll: 0.3854, l_elbow: 1.5187, r_shoulder_pitch: 1.3235, r_shoulder_roll: -0.2957, r_elbow: 2.0581, l_hip_yaw: 0.0013,
    l_hip_roll: -0.0979, l_hip_pitch: 0.2967, l_knee: 0.7031, l_ankle_pitch: 0.5636, l_ankle_roll: 0.0649, r_hip_yaw: 0.0168, r_hip_roll: 0.0001, r_hip_pitch: 0.7767, r_knee: 0.5538, r_ankle_pitch: -0.0665,
    r_ankle_roll: -0.0343}
- beat: 13.625
  pose: {head_pan: -0.0377, head_tilt: -0.1123, l_shoulder_pitch: 0.722, l_shoulder_roll: 0.359, l_elbow: 1.515, r_shoulder_pitch: 1.3119, r_shoulder_roll: -0.293, r_elbow: 2.0502, l_hip_yaw: -0.0125, l_hip_roll: -0.0977,
    l_hip_pitch: 0.2718, l_knee: 0.6907, l_ankle_pitch: 0.5617, l_ankle_roll: 0.0649, r_hip_yaw: 0.0016, r_hip_roll: 0.0004, r_hip_pitch: 0.7622, r_knee: 0.5724, r_ankle_pitch: -0.0477, r_ankle_roll: -0.0343}
- beat: 13.75
  pose: {head_pan: -0.0395, head_tilt: -0.1128, l_shoulder_pitch: 0.7216, l_shoulder_roll: 0.348, l_elbow: 1.5136, r_shoulder_pitch: 1.3105, r_shoulder_roll: -0.283, r_elbow: 2.044, l_hip_yaw: -0.026, l_hip_roll: -0.0913,
    l_hip_pitch: 0.2523, l_knee: 0.6856, l_ankle_pitch: 0.5628, l_ankle_roll: 0.0623, r_hip_yaw: -0.0132, r_hip_roll: 0.007, r_hip_pitch: 0.7467, r_knee: 0.5856, r_ankle_pitch: -0.0321, r_ankle_roll: -0.0368}
- beat: 13.875
  pose: {head_pan: -0.0408, head_tilt: -0.1151, l_shoulder_pitch: 0.7308, l_shoulder_roll: 0.3552, l_elbow: 1.5097, r_shoulder_pitch: 1.3151, r_shoulder_roll: -0.2738, r_elbow: 2.0437, l_hip_yaw: -0.039,
    l_hip_roll: -0.0794, l_hip_pitch: 0.2358, l_knee: 0.6861, l_ankle_pitch: 0.567, l_ankle_roll: 0.0576, r_hip_yaw: -0.0275, r_hip_roll: 0.019, r_hip_pitch: 0.7293, r_knee: 0.5946, r_ankle_pitch: -0.0185,
    r_ankle_roll: -0.0415}
- beat: 14
  pose: {head_pan: -0.0409, head_tilt: -0.1167, l_shoulder_pitch: 0.7463, l_shoulder_roll: 0.3756, l_elbow: 1.5019, r_shoulder_pitch: 1.3217, r_shoulder_roll: -0.2693, r_elbow: 2.0478, l_hip_yaw: -0.0512,
    l_hip_roll: -0.0649, l_hip_pitch: 0.2207, l_knee: 0.6894, l_ankle_pitch: 0.5726, l_ankle_roll: 0.0519, r_hip_yaw: -0.0409, r_hip_roll: 0.0335, r_hip_pitch: 0.7111, r_knee: 0.6012, r_ankle_pitch: -0.0062,
    r_ankle_roll: -0.0471}
- beat: 14.125
  pose: {head_pan: -0.0404, head_tilt: -0.1152, l_shoulder_pitch: 0.7659, l_shoulder_roll: 0.4017, l_elbow: 1.4929, r_shoulder_pitch: 1.3272, r_shoulder_roll: -0.2688, r_elbow: 2.0535, l_hip_yaw: -0.0616,
    l_hip_roll: -0.0499, l_hip_pitch: 0.209, l_knee: 0.6946, l_ankle_pitch: 0.5788, l_ankle_roll: 0.0459, r_hip_yaw: -0.0525, r_hip_roll: 0.0485, r_hip_pitch: 0.6945, r_knee: 0.6048, r_ankle_pitch: 0.0035,
    r_ankle_roll: -0.0529}
- beat: 14.25
  pose: {head_pan: -0.04, head_tilt: -0.1107, l_shoulder_pitch: 0.7844, l_shoulder_roll: 0.4242, l_elbow: 1.4865, r_shoulder_pitch: 1.33, r_shoulder_roll: -0.2693, r_elbow: 2.0573, l_hip_yaw: -0.0703, l_hip_roll: -0.0356,
    l_hip_pitch: 0.2014, l_knee: 0.701, l_ankle_pitch: 0.5847, l_ankle_roll: 0.0403, r_hip_yaw: -0.0619, r_hip_roll: 0.0627, r_hip_pitch: 0.6807, r_knee: 0.6054, r_ankle_pitch: 0.01, r_ankle_roll: -0.0583}
- beat: 14.375
  pose: {head_pan: -0.0405, head_tilt: -0.1047, l_shoulder_pitch: 0.798, l_shoulder_roll: 0.4344, l_elbow: 1.4848, r_shoulder_pitch: 1.3314, r_shoulder_roll: -0.2694, r_elbow: 2.0572, l_hip_yaw: -0.0777,
    l_hip_roll: -0.0228, l_hip_pitch: 0.1975, l_knee: 0.7077, l_ankle_pitch: 0.5897, l_ankle_roll: 0.0354, r_hip_yaw: -0.0698, r_hip_roll: 0.0752, r_hip_pitch: 0.6699, r_knee: 0.604, r_ankle_pitch: 0.0139,
    r_ankle_roll: -0.0629}
- beat: 14.5
  pose: {head_pan: -0.0425, head_tilt: -0.0995, l_shoulder_pitch: 0.8071, l_shoulder_roll: 0.4285, l_elbow: 1.4867, r_shoulder_pitch: 1.3317, r_shoulder_roll: -0.2697, r_elbow: 2.0525, l_hip_yaw: -0.0851,
    l_hip_roll: -0.0116, l_hip_pitch: 0.1961, l_knee: 0.7143, l_ankle_pitch: 0.5939, l_ankle_roll: 0.0314, r_hip_yaw: -0.0777, r_hip_roll: 0.0862, r_hip_pitch: 0.6611, r_knee: 0.6016, r_ankle_pitch: 0.0164,
    r_ankle_roll: -0.0667}
- beat: 14.625
  pose: {head_pan: -0.0458, head_tilt: -0.0974, l_shoulder_pitch: 0.8078, l_shoulder_roll: 0.4109, l_elbow: 1.4925, r_shoulder_pitch: 1.3273, r_shoulder_roll: -0.2717, r_elbow: 2.0451, l_hip_yaw: -0.0928,
    l_hip_roll: -0.0021, l_hip_pitch: 0.194, l_knee: 0.7199, l_ankle_pitch: 0.5974, l_ankle_roll: 0.0281, r_hip_yaw: -0.0858, r_hip_roll: 0.0953, r_hip_pitch: 0.6528, r_knee: 0.6003, r_ankle_pitch: 0.0194,
    r_ankle_roll: -0.0696}
- beat: 14.75
  pose: {head_pan: -0.0489, head_tilt: -0.0987, l_shoulder_pitch: 0.7914, l_shoulder_roll: 0.3917, l_elbow: 1.504, r_shoulder_pitch: 1.3166, r_shoulder_roll: -0.2761, r_elbow: 2.0386, l_hip_yaw: -0.0996,
    l_hip_roll: 0.0034, l_hip_pitch: 0.1882, l_knee: 0.7218, l_ankle_pitch: 0.5999, l_ankle_roll: 0.0263, r_hip_yaw: -0.0931, r_hip_roll: 0.1006, r_hip_pitch: 0.6447, r_knee: 0.6026, r_ankle_pitch: 0.0246,
    r_ankle_roll: -0.071}
- beat: 14.875
  pose: {head_pan: -0.0508, head_tilt: -0.1018, l_shoulder_pitch: 0.7585, l_shoulder_roll: 0.3822, l_elbow: 1.5192, r_shoulder_pitch: 1.3045, r_shoulder_roll: -0.2818, r_elbow: 2.035, l_hip_yaw: -0.1034,
    l_hip_roll: 0.0043, l_hip_pitch: 0.18, l_knee: 0.7199, l_ankle_pitch: 0.6012, l_ankle_roll: 0.0262, r_hip_yaw: -0.0975, r_hip_roll: 0.1013, r_hip_pitch: 0.6388, r_knee: 0.6077, r_ankle_pitch: 0.0306,
    r_ankle_roll: -0.071}
- beat: 15
  pose: {head_pan: -0.0519, head_tilt: -0.106, l_shoulder_pitch: 0.7152, l_shoulder_roll: 0.3889, l_elbow: 1.5325, r_shoulder_pitch: 1.2991, r_shoulder_roll: -0.2847, r_elbow: 2.032, l_hip_yaw: -0.1015,
    l_hip_roll: 0.0017, l_hip_pitch: 0.1747, l_knee: 0.7165, l_ankle_pitch: 0.6012, l_ankle_roll: 0.0272, r_hip_yaw: -0.0957, r_hip_roll: 0.0988, r_hip_pitch: 0.6379, r_knee: 0.6116, r_ankle_pitch: 0.0335,
    r_ankle_roll: -0.0701}
- beat: 15.125
  pose: {head_pan: -0.0528, head_tilt: -0.1107, l_shoulder_pitch: 0.6697, l_shoulder_roll: 0.4087, l_elbow: 1.5398, r_shoulder_pitch: 1.3046, r_shoulder_roll: -0.281, r_elbow: 2.0244, l_hip_yaw: -0.0932,
    l_hip_roll: -0.0024, l_hip_pitch: 0.1744, l_knee: 0.7138, l_ankle_pitch: 0.6008, l_ankle_roll: 0.0286, r_hip_yaw: -0.0872, r_hip_roll: 0.0951, r_hip_pitch: 0.6422, r_knee: 0.6122, r_ankle_pitch: 0.0317,
    r_ankle_roll: -0.069}
- beat: 15.25
  pose: {head_pan: -0.0544, head_tilt: -0.1159, l_shoulder_pitch: 0.628, l_shoulder_roll: 0.4379, l_elbow: 1.5387, r_shoulder_pitch: 1.3204, r_shoulder_roll: -0.2706, r_elbow: 2.0116, l_hip_yaw: -0.0787,
    l_hip_roll: -0.007, l_hip_pitch: 0.1776, l_knee: 0.7123, l_ankle_pitch: 0.6008, l_ankle_roll: 0.0301, r_hip_yaw: -0.0722, r_hip_roll: 0.091, r_hip_pitch: 0.6502, r_knee: 0.6097, r_ankle_pitch: 0.0259,
    r_ankle_roll: -0.0681}
- beat: 15.375
  pose: {head_pan: -0.0573, head_tilt: -0.1216, l_shoulder_pitch: 0.595, l_shoulder_roll: 0.4665, l_elbow: 1.532, r_shoulder_pitch: 1.3382, r_shoulder_roll: -0.2612, r_elbow: 2.0009, l_hip_yaw: -0.0629,
    l_hip_roll: -0.0113, l_hip_pitch: 0.1806, l_knee: 0.7113, l_ankle_pitch: 0.6012, l_ankle_roll: 0.0316, r_hip_yaw: -0.0559, r_hip_roll: 0.0871, r_hip_pitch: 0.658, r_knee: 0.6069, r_ankle_pitch: 0.0197,
    r_ankle_roll: -0.0671}
- beat: 15.5
  pose: {head_pan: -0.0617, head_tilt: -0.1266, l_shoulder_pitch: 0.5782, l_shoulder_roll: 0.487, l_elbow: 1.5226, r_shoulder_pitch: 1.3564, r_shoulder_roll: -0.2603, r_elbow: 1.9993, l_hip_yaw: -0.0507,
    l_hip_roll: -0.015, l_hip_pitch: 0.1817, l_knee: 0.7101, l_ankle_pitch: 0.6017, l_ankle_roll: 0.0329, r_hip_yaw: -0.0435, r_hip_roll: 0.0837, r_hip_pitch: 0.6635, r_knee: 0.6055, r_ankle_pitch: 0.0156,
    r_ankle_roll: -0.0662}
- beat: 15.625
  pose: {head_pan: -0.0663, head_tilt: -0.1298, l_shoulder_pitch: 0.5765, l_shoulder_roll: 0.5023, l_elbow: 1.5146, r_shoulder_pitch: 1.3774, r_shoulder_roll: -0.2661, r_elbow: 2.0038, l_hip_yaw: -0.0443,
    l_hip_roll: -0.0178, l_hip_pitch: 0.1827, l_knee: 0.709, l_ankle_pitch: 0.6014, l_ankle_roll: 0.0338, r_hip_yaw: -0.0369, r_hip_roll: 0.0811, r_hip_pitch: 0.6671, r_knee: 0.6049, r_ankle_pitch: 0.0133,
    r_ankle_roll: -0.0654}
- beat: 15.75
  pose: {head_pan: -0.0697, head_tilt: -0.1305, l_shoulder_pitch: 0.5919, l_shoulder_roll: 0.5165, l_elbow: 1.5095, r_shoulder_pitch: 1.4004, r_shoulder_roll: -0.2751, r_elbow: 2.0101, l_hip_yaw: -0.0464,
    l_hip_roll: -0.0191, l_hip_pitch: 0.1859, l_knee: 0.7084, l_ankle_pitch: 0.5998, l_ankle_roll: 0.0341, r_hip_yaw: -0.0387, r_hip_roll: 0.0797, r_hip_pitch: 0.6693, r_knee: 0.604, r_ankle_pitch: 0.0122,
    r_ankle_roll: -0.065}
- beat: 15.875
  pose: {head_pan: -0.0715, head_tilt: -0.1303, l_shoulder_pitch: 0.617, l_shoulder_roll: 0.5315, l_elbow: 1.5068, r_shoulder_pitch: 1.4202, r_shoulder_roll: -0.2832, r_elbow: 2.0152, l_hip_yaw: -0.0554,
    l_hip_roll: -0.0189, l_hip_pitch: 0.1915, l_knee: 0.7086, l_ankle_pitch: 0.5969, l_ankle_roll: 0.0337, r_hip_yaw: -0.0475, r_hip_roll: 0.0797, r_hip_pitch: 0.6707, r_knee: 0.6025, r_ankle_pitch: 0.0119,
    r_ankle_roll: -0.0652}
- beat: 16
  pose: {head_pan: -0.0716, head_tilt: -0.13, l_shoulder_pitch: 0.6426, l_shoulder_roll: 0.5448, l_elbow: 1.5058, r_shoulder_pitch: 1.433, r_shoulder_roll: -0.2886, r_elbow: 2.0189, l_hip_yaw: -0.0681,
    l_hip_roll: -0.0174, l_hip_pitch: 0.1977, l_knee: 0.7093, l_ankle_pitch: 0.5936, l_ankle_roll: 0.0328, r_hip_yaw: -0.06, r_hip_roll: 0.0808, r_hip_pitch: 0.6711, r_knee: 0.6009, r_ankle_pitch: 0.0122,
    r_ankle_roll: -0.0658}
