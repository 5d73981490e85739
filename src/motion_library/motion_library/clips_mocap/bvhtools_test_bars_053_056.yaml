# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_053_056
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 53-56, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0627, head_tilt: -0.148, l_shoulder_pitch: 0.7049, l_shoulder_roll: 0.4711, l_elbow: 1.6464, r_shoulder_pitch: 1.7184, r_shoulder_roll: -0.2416, r_elbow: 1.981, l_hip_yaw: -0.0478,
    l_hip_roll: -0.0362, l_hip_pitch: 0.8975, l_knee: 0.4172, l_ankle_pitch: -0.2355, l_ankle_roll: 0.0417, r_hip_yaw: -0.023, r_hip_roll: 0.0634, r_hip_pitch: 0.4386, r_knee: 0.8617, r_ankle_pitch: 0.6682,
    r_ankle_roll: -0.061}
- beat: 0.125
  pose: {head_pan: -0.063, head_tilt: -0.15, l_shoulder_pitch: 0.716, l_shoulder_roll: 0.4754, l_elbow: 1.6429, r_shoulder_pitch: 1.7148, r_shoulder_roll: -0.2418, r_elbow: 1.9781, l_hip_yaw: -0.0488, l_hip_roll: -0.0269,
    l_hip_pitch: 0.8894, l_knee: 0.4276, l_ankle_pitch: -0.2264, l_ankle_roll: 0.0381, r_hip_yaw: -0.0249, r_hip_roll: 0.0726, r_hip_pitch: 0.4153, r_knee: 0.8428, r_ankle_pitch: 0.6634, r_ankle_roll: -0.0643}
- beat: 0.25
  pose: {head_pan: -0.0631, head_tilt: -0.1523, l_shoulder_pitch: 0.7285, l_shoulder_roll: 0.4757, l_elbow: 1.6396, r_shoulder_pitch: 1.7117, r_shoulder_roll: -0.2432, r_elbow: 1.9774, l_hip_yaw: -0.0512,
    l_hip_roll: -0.0161, l_hip_pitch: 0.8836, l_knee: 0.4372, l_ankle_pitch: -0.2189, l_ankle_roll: 0.034, r_hip_yaw: -0.0281, r_hip_roll: 0.0833, r_hip_pitch: 0.3946, r_knee: 0.825, r_ankle_pitch: 0.6586,
    r_ankle_roll: -0.0681}
- beat: 0.375
  pose: {head_pan: -0.0633, head_tilt: -0.1535, l_shoulder_pitch: 0.7401, l_shoulder_roll: 0.4697, l_elbow: 1.639, r_shoulder_pitch: 1.7122, r_shoulder_roll: -0.2486, r_elbow: 1.9816, l_hip_yaw: -0.0555,
    l_hip_roll: -0.0055, l_hip_pitch: 0.8819, l_knee: 0.4434, l_ankle_pitch: -0.2151, l_ankle_roll: 0.0301, r_hip_yaw: -0.0329, r_hip_roll: 0.0938, r_hip_pitch: 0.3814, r_knee: 0.812, r_ankle_pitch: 0.6549,
    r_ankle_roll: -0.0717}
- beat: 0.5
  pose: {head_pan: -0.0637, head_tilt: -0.1529, l_shoulder_pitch: 0.7502, l_shoulder_roll: 0.4633, l_elbow: 1.6422, r_shoulder_pitch: 1.7164, r_shoulder_roll: -0.2555, r_elbow: 1.9883, l_hip_yaw: -0.0597,
    l_hip_roll: 0.0041, l_hip_pitch: 0.8841, l_knee: 0.4457, l_ankle_pitch: -0.2152, l_ankle_roll: 0.0266, r_hip_yaw: -0.0371, r_hip_roll: 0.1031, r_hip_pitch: 0.3768, r_knee: 0.8045, r_ankle_pitch: 0.6521,
    r_ankle_roll: -0.0749}
- beat: 0.625
  pose: {head_pan: -0.0635, head_tilt: -0.1512, l_shoulder_pitch: 0.758, l_shoulder_roll: 0.462, l_elbow: 1.6469, r_shoulder_pitch: 1.7174, r_shoulder_roll: -0.2583, r_elbow: 1.9916, l_hip_yaw: -0.0616,
    l_hip_roll: 0.0124, l_hip_pitch: 0.8896, l_knee: 0.4443, l_ankle_pitch: -0.2185, l_ankle_roll: 0.0236, r_hip_yaw: -0.0387, r_hip_roll: 0.1112, r_hip_pitch: 0.3807, r_knee: 0.8019, r_ankle_pitch: 0.6494,
    r_ankle_roll: -0.0778}
- beat: 0.75
  pose: {head_pan: -0.0626, head_tilt: -0.1498, l_shoulder_pitch: 0.7626, l_shoulder_roll: 0.4646, l_elbow: 1.6498, r_shoulder_pitch: 1.7128, r_shoulder_roll: -0.2565, r_elbow: 1.9903, l_hip_yaw: -0.0615,
    l_hip_roll: 0.019, l_hip_pitch: 0.8955, l_knee: 0.4418, l_ankle_pitch: -0.2223, l_ankle_roll: 0.0211, r_hip_yaw: -0.0382, r_hip_roll: 0.1175, r_hip_pitch: 0.3874, r_knee: 0.8014, r_ankle_pitch: 0.6469,
    r_ankle_roll: -0.0801}
- beat: 0.875
  pose: {head_pan: -0.0617, head_tilt: -0.149, l_shoulder_pitch: 0.7636, l_shoulder_roll: 0.4688, l_elbow: 1.6511, r_shoulder_pitch: 1.7075, r_shoulder_roll: -0.254, r_elbow: 1.9877, l_hip_yaw: -0.06, l_hip_roll: 0.0231,
    l_hip_pitch: 0.9002, l_knee: 0.4396, l_ankle_pitch: -0.2254, l_ankle_roll: 0.0195, r_hip_yaw: -0.0363, r_hip_roll: 0.1215, r_hip_pitch: 0.3938, r_knee: 0.8018, r_ankle_pitch: 0.6449, r_ankle_roll: -0.0817}
- beat: 1
  pose: {head_pan: -0.0613, head_tilt: -0.1481, l_shoulder_pitch: 0.7643, l_shoulder_roll: 0.4742, l_elbow: 1.6523, r_shoulder_pitch: 1.7056, r_shoulder_roll: -0.2525, r_elbow: 1.9862, l_hip_yaw: -0.0578,
    l_hip_roll: 0.0259, l_hip_pitch: 0.9039, l_knee: 0.4376, l_ankle_pitch: -0.2278, l_ankle_roll: 0.0184, r_hip_yaw: -0.0338, r_hip_roll: 0.1242, r_hip_pitch: 0.3994, r_knee: 0.8024, r_ankle_pitch: 0.6432,
    r_ankle_roll: -0.0827}
- beat: 1.125
  pose: {head_pan: -0.061, head_tilt: -0.1469, l_shoulder_pitch: 0.7665, l_shoulder_roll: 0.4801, l_elbow: 1.6528, r_shoulder_pitch: 1.7057, r_shoulder_roll: -0.2511, r_elbow: 1.9852, l_hip_yaw: -0.0556,
    l_hip_roll: 0.0274, l_hip_pitch: 0.9067, l_knee: 0.4359, l_ankle_pitch: -0.2297, l_ankle_roll: 0.0178, r_hip_yaw: -0.0313, r_hip_roll: 0.1256, r_hip_pitch: 0.4044, r_knee: 0.8034, r_ankle_pitch: 0.642,
    r_ankle_roll: -0.0833}
- beat: 1.25
  pose: {head_pan: -0.0604, head_tilt: -0.1461, l_shoulder_pitch: 0.7695, l_shoulder_roll: 0.4848, l_elbow: 1.6518, r_shoulder_pitch: 1.7047, r_shoulder_roll: -0.2485, r_elbow: 1.9845, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0274, l_hip_pitch: 0.9081, l_knee: 0.4347, l_ankle_pitch: -0.2308, l_ankle_roll: 0.0178, r_hip_yaw: -0.0296, r_hip_roll: 0.1256, r_hip_pitch: 0.4075, r_knee: 0.8047, r_ankle_pitch: 0.6416,
    r_ankle_roll: -0.0834}
- beat: 1.375
  pose: {head_pan: -0.0596, head_tilt: -0.146, l_shoulder_pitch: 0.7717, l_shoulder_roll: 0.4879, l_elbow: 1.6496, r_shoulder_pitch: 1.7029, r_shoulder_roll: -0.245, r_elbow: 1.9842, l_hip_yaw: -0.0536,
    l_hip_roll: 0.0262, l_hip_pitch: 0.9074, l_knee: 0.4348, l_ankle_pitch: -0.2305, l_ankle_roll: 0.0181, r_hip_yaw: -0.0292, r_hip_roll: 0.1245, r_hip_pitch: 0.4073, r_knee: 0.8053, r_ankle_pitch: 0.642,
    r_ankle_roll: -0.0831}
- beat: 1.5
  pose: {head_pan: -0.0588, head_tilt: -0.1469, l_shoulder_pitch: 0.7739, l_shoulder_roll: 0.4912, l_elbow: 1.6456, r_shoulder_pitch: 1.7011, r_shoulder_roll: -0.2412, r_elbow: 1.984, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0254, l_hip_pitch: 0.9049, l_knee: 0.4369, l_ankle_pitch: -0.2282, l_ankle_roll: 0.0183, r_hip_yaw: -0.0296, r_hip_roll: 0.1237, r_hip_pitch: 0.4028, r_knee: 0.8034, r_ankle_pitch: 0.6422,
    r_ankle_roll: -0.0829}
- beat: 1.625
  pose: {head_pan: -0.0576, head_tilt: -0.149, l_shoulder_pitch: 0.7793, l_shoulder_roll: 0.4978, l_elbow: 1.6384, r_shoulder_pitch: 1.6968, r_shoulder_roll: -0.2377, r_elbow: 1.9831, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0281, l_hip_pitch: 0.9013, l_knee: 0.4421, l_ankle_pitch: -0.2238, l_ankle_roll: 0.0171, r_hip_yaw: -0.0304, r_hip_roll: 0.1263, r_hip_pitch: 0.393, r_knee: 0.7964, r_ankle_pitch: 0.6407,
    r_ankle_roll: -0.084}
- beat: 1.75
  pose: {head_pan: -0.0559, head_tilt: -0.1511, l_shoulder_pitch: 0.7911, l_shoulder_roll: 0.509, l_elbow: 1.6289, r_shoulder_pitch: 1.6887, r_shoulder_roll: -0.2355, r_elbow: 1.9828, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0376, l_hip_pitch: 0.8987, l_knee: 0.4507, l_ankle_pitch: -0.2177, l_ankle_roll: 0.0133, r_hip_yaw: -0.031, r_hip_roll: 0.1356, r_hip_pitch: 0.3786, r_knee: 0.7821, r_ankle_pitch: 0.6358,
    r_ankle_roll: -0.0874}
- beat: 1.875
  pose: {head_pan: -0.0545, head_tilt: -0.1523, l_shoulder_pitch: 0.8084, l_shoulder_roll: 0.5222, l_elbow: 1.6207, r_shoulder_pitch: 1.6823, r_shoulder_roll: -0.236, r_elbow: 1.9848, l_hip_yaw: -0.054,
    l_hip_roll: 0.0536, l_hip_pitch: 0.899, l_knee: 0.4606, l_ankle_pitch: -0.2118, l_ankle_roll: 0.0071, r_hip_yaw: -0.0313, r_hip_roll: 0.151, r_hip_pitch: 0.3638, r_knee: 0.763, r_ankle_pitch: 0.6281,
    r_ankle_roll: -0.093}
- beat: 2
  pose: {head_pan: -0.0539, head_tilt: -0.1526, l_shoulder_pitch: 0.826, l_shoulder_roll: 0.5322, l_elbow: 1.617, r_shoulder_pitch: 1.6825, r_shoulder_roll: -0.2385, r_elbow: 1.9882, l_hip_yaw: -0.0537,
    l_hip_roll: 0.0707, l_hip_pitch: 0.9022, l_knee: 0.4684, l_ankle_pitch: -0.2083, l_ankle_roll: 0.0005, r_hip_yaw: -0.0313, r_hip_roll: 0.1675, r_hip_pitch: 0.354, r_knee: 0.7458, r_ankle_pitch: 0.6199,
    r_ankle_roll: -0.0988}
- beat: 2.125
  pose: {head_pan: -0.0543, head_tilt: -0.1531, l_shoulder_pitch: 0.8356, l_shoulder_roll: 0.5363, l_elbow: 1.6176, r_shoulder_pitch: 1.6844, r_shoulder_roll: -0.2388, r_elbow: 1.9901, l_hip_yaw: -0.0518,
    l_hip_roll: 0.0826, l_hip_pitch: 0.9059, l_knee: 0.4725, l_ankle_pitch: -0.207, l_ankle_roll: -0.004, r_hip_yaw: -0.0293, r_hip_roll: 0.1789, r_hip_pitch: 0.3504, r_knee: 0.7349, r_ankle_pitch: 0.6137,
    r_ankle_roll: -0.1028}
- beat: 2.25
  pose: {head_pan: -0.0554, head_tilt: -0.1545, l_shoulder_pitch: 0.8333, l_shoulder_roll: 0.5346, l_elbow: 1.6206, r_shoulder_pitch: 1.6839, r_shoulder_roll: -0.2356, r_elbow: 1.9898, l_hip_yaw: -0.0465,
    l_hip_roll: 0.086, l_hip_pitch: 0.9079, l_knee: 0.4733, l_ankle_pitch: -0.2067, l_ankle_roll: -0.0052, r_hip_yaw: -0.0238, r_hip_roll: 0.1821, r_hip_pitch: 0.3519, r_knee: 0.731, r_ankle_pitch: 0.61,
    r_ankle_roll: -0.1039}
- beat: 2.375
  pose: {head_pan: -0.0567, head_tilt: -0.1563, l_shoulder_pitch: 0.8257, l_shoulder_roll: 0.5295, l_elbow: 1.6227, r_shoulder_pitch: 1.6824, r_shoulder_roll: -0.233, r_elbow: 1.9897, l_hip_yaw: -0.0389,
    l_hip_roll: 0.0831, l_hip_pitch: 0.9081, l_knee: 0.4722, l_ankle_pitch: -0.2065, l_ankle_roll: -0.0039, r_hip_yaw: -0.0161, r_hip_roll: 0.1793, r_hip_pitch: 0.3561, r_knee: 0.732, r_ankle_pitch: 0.6082,
    r_ankle_roll: -0.1027}
- beat: 2.5
  pose: {head_pan: -0.0577, head_tilt: -0.1582, l_shoulder_pitch: 0.8178, l_shoulder_roll: 0.522, l_elbow: 1.6228, r_shoulder_pitch: 1.6803, r_shoulder_roll: -0.234, r_elbow: 1.9905, l_hip_yaw: -0.031,
    l_hip_roll: 0.0757, l_hip_pitch: 0.9071, l_knee: 0.4693, l_ankle_pitch: -0.207, l_ankle_roll: -0.0008, r_hip_yaw: -0.008, r_hip_roll: 0.1722, r_hip_pitch: 0.3624, r_knee: 0.737, r_ankle_pitch: 0.6083,
    r_ankle_roll: -0.1}
- beat: 2.625
  pose: {head_pan: -0.058, head_tilt: -0.1597, l_shoulder_pitch: 0.8122, l_shoulder_roll: 0.5144, l_elbow: 1.6217, r_shoulder_pitch: 1.6778, r_shoulder_roll: -0.2375, r_elbow: 1.991, l_hip_yaw: -0.0246,
    l_hip_roll: 0.067, l_hip_pitch: 0.9061, l_knee: 0.4655, l_ankle_pitch: -0.2082, l_ankle_roll: 0.0027, r_hip_yaw: -0.0014, r_hip_roll: 0.1639, r_hip_pitch: 0.3694, r_knee: 0.744, r_ankle_pitch: 0.6096,
    r_ankle_roll: -0.0968}
- beat: 2.75
  pose: {head_pan: -0.0575, head_tilt: -0.1604, l_shoulder_pitch: 0.809, l_shoulder_roll: 0.5085, l_elbow: 1.6209, r_shoulder_pitch: 1.6774, r_shoulder_roll: -0.2413, r_elbow: 1.9902, l_hip_yaw: -0.0213,
    l_hip_roll: 0.0583, l_hip_pitch: 0.9052, l_knee: 0.461, l_ankle_pitch: -0.2102, l_ankle_roll: 0.0062, r_hip_yaw: 0.0022, r_hip_roll: 0.1555, r_hip_pitch: 0.3766, r_knee: 0.7524, r_ankle_pitch: 0.6122,
    r_ankle_roll: -0.0937}
- beat: 2.875
  pose: {head_pan: -0.0564, head_tilt: -0.1604, l_shoulder_pitch: 0.8066, l_shoulder_roll: 0.5047, l_elbow: 1.6213, r_shoulder_pitch: 1.6802, r_shoulder_roll: -0.2438, r_elbow: 1.9892, l_hip_yaw: -0.0204,
    l_hip_roll: 0.0496, l_hip_pitch: 0.9045, l_knee: 0.4561, l_ankle_pitch: -0.2129, l_ankle_roll: 0.0096, r_hip_yaw: 0.0032, r_hip_roll: 0.1471, r_hip_pitch: 0.3838, r_knee: 0.762, r_ankle_pitch: 0.616,
    r_ankle_roll: -0.0907}
- beat: 3
  pose: {head_pan: -0.0547, head_tilt: -0.1601, l_shoulder_pitch: 0.8064, l_shoulder_roll: 0.5038, l_elbow: 1.6224, r_shoulder_pitch: 1.6853, r_shoulder_roll: -0.2443, r_elbow: 1.989, l_hip_yaw: -0.0223,
    l_hip_roll: 0.0419, l_hip_pitch: 0.9042, l_knee: 0.4511, l_ankle_pitch: -0.216, l_ankle_roll: 0.0125, r_hip_yaw: 0.0015, r_hip_roll: 0.1397, r_hip_pitch: 0.3905, r_knee: 0.7718, r_ankle_pitch: 0.6205,
    r_ankle_roll: -0.0882}
- beat: 3.125
  pose: {head_pan: -0.0528, head_tilt: -0.1593, l_shoulder_pitch: 0.8093, l_shoulder_roll: 0.506, l_elbow: 1.6225, r_shoulder_pitch: 1.6901, r_shoulder_roll: -0.2436, r_elbow: 1.9895, l_hip_yaw: -0.0259,
    l_hip_roll: 0.0358, l_hip_pitch: 0.9039, l_knee: 0.4471, l_ankle_pitch: -0.2187, l_ankle_roll: 0.0146, r_hip_yaw: -0.002, r_hip_roll: 0.1338, r_hip_pitch: 0.3953, r_knee: 0.7803, r_ankle_pitch: 0.6251,
    r_ankle_roll: -0.0862}
- beat: 3.25
  pose: {head_pan: -0.0509, head_tilt: -0.1577, l_shoulder_pitch: 0.8138, l_shoulder_roll: 0.5103, l_elbow: 1.6213, r_shoulder_pitch: 1.6937, r_shoulder_roll: -0.2419, r_elbow: 1.9896, l_hip_yaw: -0.0305,
    l_hip_roll: 0.0319, l_hip_pitch: 0.9022, l_knee: 0.4459, l_ankle_pitch: -0.2193, l_ankle_roll: 0.0159, r_hip_yaw: -0.0066, r_hip_roll: 0.1301, r_hip_pitch: 0.3949, r_knee: 0.7849, r_ankle_pitch: 0.6288,
    r_ankle_roll: -0.0851}
- beat: 3.375
  pose: {head_pan: -0.0496, head_tilt: -0.1563, l_shoulder_pitch: 0.8177, l_shoulder_roll: 0.515, l_elbow: 1.6191, r_shoulder_pitch: 1.6966, r_shoulder_roll: -0.2392, r_elbow: 1.988, l_hip_yaw: -0.0351,
    l_hip_roll: 0.0299, l_hip_pitch: 0.8984, l_knee: 0.4481, l_ankle_pitch: -0.217, l_ankle_roll: 0.0165, r_hip_yaw: -0.0116, r_hip_roll: 0.1282, r_hip_pitch: 0.3883, r_knee: 0.7847, r_ankle_pitch: 0.6315,
    r_ankle_roll: -0.0846}
- beat: 3.5
  pose: {head_pan: -0.049, head_tilt: -0.1565, l_shoulder_pitch: 0.8195, l_shoulder_roll: 0.5194, l_elbow: 1.6162, r_shoulder_pitch: 1.6975, r_shoulder_roll: -0.2348, r_elbow: 1.9839, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0291, l_hip_pitch: 0.8922, l_knee: 0.4535, l_ankle_pitch: -0.2119, l_ankle_roll: 0.0165, r_hip_yaw: -0.0167, r_hip_roll: 0.1275, r_hip_pitch: 0.3755, r_knee: 0.7801, r_ankle_pitch: 0.6332,
    r_ankle_roll: -0.0845}
- beat: 3.625
  pose: {head_pan: -0.0482, head_tilt: -0.1581, l_shoulder_pitch: 0.8181, l_shoulder_roll: 0.5234, l_elbow: 1.6141, r_shoulder_pitch: 1.6965, r_shoulder_roll: -0.2291, r_elbow: 1.9791, l_hip_yaw: -0.0442,
    l_hip_roll: 0.0279, l_hip_pitch: 0.8848, l_knee: 0.4599, l_ankle_pitch: -0.2057, l_ankle_roll: 0.0168, r_hip_yaw: -0.0221, r_hip_roll: 0.1264, r_hip_pitch: 0.3605, r_knee: 0.7746, r_ankle_pitch: 0.635,
    r_ankle_roll: -0.0842}
- beat: 3.75
  pose: {head_pan: -0.0472, head_tilt: -0.1611, l_shoulder_pitch: 0.8136, l_shoulder_roll: 0.5254, l_elbow: 1.6138, r_shoulder_pitch: 1.6946, r_shoulder_roll: -0.2258, r_elbow: 1.9772, l_hip_yaw: -0.0494,
    l_hip_roll: 0.0254, l_hip_pitch: 0.8775, l_knee: 0.4656, l_ankle_pitch: -0.1999, l_ankle_roll: 0.0175, r_hip_yaw: -0.028, r_hip_roll: 0.124, r_hip_pitch: 0.3465, r_knee: 0.7705, r_ankle_pitch: 0.6375,
    r_ankle_roll: -0.0834}
- beat: 3.875
  pose: {head_pan: -0.0471, head_tilt: -0.1648, l_shoulder_pitch: 0.8096, l_shoulder_roll: 0.5239, l_elbow: 1.6161, r_shoulder_pitch: 1.6937, r_shoulder_roll: -0.2295, r_elbow: 1.9808, l_hip_yaw: -0.055,
    l_hip_roll: 0.0231, l_hip_pitch: 0.8717, l_knee: 0.47, l_ankle_pitch: -0.1956, l_ankle_roll: 0.0183, r_hip_yaw: -0.0342, r_hip_roll: 0.1219, r_hip_pitch: 0.3351, r_knee: 0.7676, r_ankle_pitch: 0.6401,
    r_ankle_roll: -0.0826}
- beat: 4
  pose: {head_pan: -0.048, head_tilt: -0.1672, l_shoulder_pitch: 0.811, l_shoulder_roll: 0.5199, l_elbow: 1.6217, r_shoulder_pitch: 1.6972, r_shoulder_roll: -0.2391, r_elbow: 1.9883, l_hip_yaw: -0.0602,
    l_hip_roll: 0.0226, l_hip_pitch: 0.8697, l_knee: 0.4712, l_ankle_pitch: -0.1946, l_ankle_roll: 0.0186, r_hip_yaw: -0.0397, r_hip_roll: 0.1213, r_hip_pitch: 0.3303, r_knee: 0.767, r_ankle_pitch: 0.6421,
    r_ankle_roll: -0.0823}
- beat: 4.125
  pose: {head_pan: -0.0487, head_tilt: -0.1672, l_shoulder_pitch: 0.8179, l_shoulder_roll: 0.5151, l_elbow: 1.6294, r_shoulder_pitch: 1.703, r_shoulder_roll: -0.2481, r_elbow: 1.9939, l_hip_yaw: -0.0637,
    l_hip_roll: 0.0236, l_hip_pitch: 0.8728, l_knee: 0.4677, l_ankle_pitch: -0.1983, l_ankle_roll: 0.0183, r_hip_yaw: -0.0429, r_hip_roll: 0.1222, r_hip_pitch: 0.3355, r_knee: 0.7704, r_ankle_pitch: 0.6432,
    r_ankle_roll: -0.0825}
- beat: 4.25
  pose: {head_pan: -0.0487, head_tilt: -0.1661, l_shoulder_pitch: 0.8255, l_shoulder_roll: 0.5119, l_elbow: 1.6363, r_shoulder_pitch: 1.7054, r_shoulder_roll: -0.2524, r_elbow: 1.9949, l_hip_yaw: -0.0652,
    l_hip_roll: 0.0252, l_hip_pitch: 0.8793, l_knee: 0.4611, l_ankle_pitch: -0.2051, l_ankle_roll: 0.0178, r_hip_yaw: -0.0437, r_hip_roll: 0.1237, r_hip_pitch: 0.348, r_knee: 0.777, r_ankle_pitch: 0.6438,
    r_ankle_roll: -0.083}
- beat: 4.375
  pose: {head_pan: -0.0484, head_tilt: -0.1642, l_shoulder_pitch: 0.833, l_shoulder_roll: 0.5133, l_elbow: 1.6409, r_shoulder_pitch: 1.7047, r_shoulder_roll: -0.2534, r_elbow: 1.9948, l_hip_yaw: -0.0647,
    l_hip_roll: 0.027, l_hip_pitch: 0.8882, l_knee: 0.4524, l_ankle_pitch: -0.2139, l_ankle_roll: 0.0172, r_hip_yaw: -0.0424, r_hip_roll: 0.1254, r_hip_pitch: 0.3656, r_knee: 0.7859, r_ankle_pitch: 0.6439,
    r_ankle_roll: -0.0837}
- beat: 4.5
  pose: {head_pan: -0.0486, head_tilt: -0.1608, l_shoulder_pitch: 0.8434, l_shoulder_roll: 0.52, l_elbow: 1.6426, r_shoulder_pitch: 1.7057, r_shoulder_roll: -0.2538, r_elbow: 1.9956, l_hip_yaw: -0.063,
    l_hip_roll: 0.0291, l_hip_pitch: 0.8985, l_knee: 0.443, l_ankle_pitch: -0.2235, l_ankle_roll: 0.0164, r_hip_yaw: -0.0397, r_hip_roll: 0.1273, r_hip_pitch: 0.3861, r_knee: 0.796, r_ankle_pitch: 0.6437,
    r_ankle_roll: -0.0846}
- beat: 4.625
  pose: {head_pan: -0.049, head_tilt: -0.1549, l_shoulder_pitch: 0.8593, l_shoulder_roll: 0.529, l_elbow: 1.6411, r_shoulder_pitch: 1.7095, r_shoulder_roll: -0.2533, r_elbow: 1.996, l_hip_yaw: -0.061, l_hip_roll: 0.0308,
    l_hip_pitch: 0.9094, l_knee: 0.4332, l_ankle_pitch: -0.2335, l_ankle_roll: 0.0156, r_hip_yaw: -0.0365, r_hip_roll: 0.1289, r_hip_pitch: 0.4079, r_knee: 0.807, r_ankle_pitch: 0.6437, r_ankle_roll: -0.0854}
- beat: 4.75
  pose: {head_pan: -0.0494, head_tilt: -0.147, l_shoulder_pitch: 0.8763, l_shoulder_roll: 0.535, l_elbow: 1.6392, r_shoulder_pitch: 1.7129, r_shoulder_roll: -0.252, r_elbow: 1.995, l_hip_yaw: -0.0601, l_hip_roll: 0.0309,
    l_hip_pitch: 0.9192, l_knee: 0.4239, l_ankle_pitch: -0.243, l_ankle_roll: 0.0155, r_hip_yaw: -0.0347, r_hip_roll: 0.1289, r_hip_pitch: 0.4286, r_knee: 0.8192, r_ankle_pitch: 0.6449, r_ankle_roll: -0.0857}
- beat: 4.875
  pose: {head_pan: -0.0491, head_tilt: -0.1383, l_shoulder_pitch: 0.8885, l_shoulder_roll: 0.5341, l_elbow: 1.6382, r_shoulder_pitch: 1.7121, r_shoulder_roll: -0.2509, r_elbow: 1.9926, l_hip_yaw: -0.0624,
    l_hip_roll: 0.0283, l_hip_pitch: 0.9257, l_knee: 0.4165, l_ankle_pitch: -0.2504, l_ankle_roll: 0.0165, r_hip_yaw: -0.0362, r_hip_roll: 0.1263, r_hip_pitch: 0.4441, r_knee: 0.8317, r_ankle_pitch: 0.6483,
    r_ankle_roll: -0.0849}
- beat: 5
  pose: {head_pan: -0.0481, head_tilt: -0.1312, l_shoulder_pitch: 0.8952, l_shoulder_roll: 0.5288, l_elbow: 1.6371, r_shoulder_pitch: 1.7074, r_shoulder_roll: -0.2514, r_elbow: 1.9892, l_hip_yaw: -0.0677,
    l_hip_roll: 0.0252, l_hip_pitch: 0.9283, l_knee: 0.4122, l_ankle_pitch: -0.2547, l_ankle_roll: 0.0176, r_hip_yaw: -0.0413, r_hip_roll: 0.1233, r_hip_pitch: 0.4514, r_knee: 0.8409, r_ankle_pitch: 0.6527,
    r_ankle_roll: -0.0839}
- beat: 5.125
  pose: {head_pan: -0.0462, head_tilt: -0.1274, l_shoulder_pitch: 0.8997, l_shoulder_roll: 0.5228, l_elbow: 1.6341, r_shoulder_pitch: 1.702, r_shoulder_roll: -0.2544, r_elbow: 1.9863, l_hip_yaw: -0.076,
    l_hip_roll: 0.026, l_hip_pitch: 0.9269, l_knee: 0.4129, l_ankle_pitch: -0.2548, l_ankle_roll: 0.0172, r_hip_yaw: -0.0499, r_hip_roll: 0.124, r_hip_pitch: 0.4469, r_knee: 0.8418, r_ankle_pitch: 0.656,
    r_ankle_roll: -0.0842}
- beat: 5.25
  pose: {head_pan: -0.0441, head_tilt: -0.1259, l_shoulder_pitch: 0.9088, l_shoulder_roll: 0.5185, l_elbow: 1.629, r_shoulder_pitch: 1.7006, r_shoulder_roll: -0.2593, r_elbow: 1.9856, l_hip_yaw: -0.086,
    l_hip_roll: 0.0327, l_hip_pitch: 0.9247, l_knee: 0.4166, l_ankle_pitch: -0.253, l_ankle_roll: 0.0145, r_hip_yaw: -0.0604, r_hip_roll: 0.1303, r_hip_pitch: 0.4358, r_knee: 0.8356, r_ankle_pitch: 0.6569,
    r_ankle_roll: -0.0864}
- beat: 5.375
  pose: {head_pan: -0.0424, head_tilt: -0.126, l_shoulder_pitch: 0.9259, l_shoulder_roll: 0.5158, l_elbow: 1.6222, r_shoulder_pitch: 1.705, r_shoulder_roll: -0.2634, r_elbow: 1.9852, l_hip_yaw: -0.0971,
    l_hip_roll: 0.0454, l_hip_pitch: 0.9247, l_knee: 0.4208, l_ankle_pitch: -0.252, l_ankle_roll: 0.0094, r_hip_yaw: -0.0719, r_hip_roll: 0.1424, r_hip_pitch: 0.424, r_knee: 0.8256, r_ankle_pitch: 0.6558,
    r_ankle_roll: -0.0907}
- beat: 5.5
  pose: {head_pan: -0.0412, head_tilt: -0.1274, l_shoulder_pitch: 0.9433, l_shoulder_roll: 0.513, l_elbow: 1.6156, r_shoulder_pitch: 1.7098, r_shoulder_roll: -0.2617, r_elbow: 1.9805, l_hip_yaw: -0.1071,
    l_hip_roll: 0.059, l_hip_pitch: 0.9263, l_knee: 0.4239, l_ankle_pitch: -0.2521, l_ankle_roll: 0.004, r_hip_yaw: -0.0822, r_hip_roll: 0.1553, r_hip_pitch: 0.4152, r_knee: 0.8164, r_ankle_pitch: 0.6541,
    r_ankle_roll: -0.0954}
- beat: 5.625
  pose: {head_pan: -0.0408, head_tilt: -0.1302, l_shoulder_pitch: 0.9505, l_shoulder_roll: 0.5107, l_elbow: 1.6114, r_shoulder_pitch: 1.7098, r_shoulder_roll: -0.2519, r_elbow: 1.9708, l_hip_yaw: -0.1122,
    l_hip_roll: 0.0683, l_hip_pitch: 0.9272, l_knee: 0.4264, l_ankle_pitch: -0.2517, l_ankle_roll: 0.0002, r_hip_yaw: -0.0875, r_hip_roll: 0.1641, r_hip_pitch: 0.409, r_knee: 0.8093, r_ankle_pitch: 0.6521,
    r_ankle_roll: -0.0987}
- beat: 5.75
  pose: {head_pan: -0.0414, head_tilt: -0.1342, l_shoulder_pitch: 0.947, l_shoulder_roll: 0.509, l_elbow: 1.6096, r_shoulder_pitch: 1.7071, r_shoulder_roll: -0.2417, r_elbow: 1.9624, l_hip_yaw: -0.1126,
    l_hip_roll: 0.0728, l_hip_pitch: 0.927, l_knee: 0.4286, l_ankle_pitch: -0.2505, l_ankle_roll: -0.0016, r_hip_yaw: -0.0881, r_hip_roll: 0.1684, r_hip_pitch: 0.4049, r_knee: 0.8042, r_ankle_pitch: 0.6501,
    r_ankle_roll: -0.1003}
- beat: 5.875
  pose: {head_pan: -0.0428, head_tilt: -0.1383, l_shoulder_pitch: 0.9378, l_shoulder_roll: 0.5068, l_elbow: 1.6085, r_shoulder_pitch: 1.7038, r_shoulder_roll: -0.2386, r_elbow: 1.9586, l_hip_yaw: -0.1113,
    l_hip_roll: 0.0732, l_hip_pitch: 0.9266, l_knee: 0.4292, l_ankle_pitch: -0.2498, l_ankle_roll: -0.0017, r_hip_yaw: -0.0868, r_hip_roll: 0.1688, r_hip_pitch: 0.4039, r_knee: 0.8027, r_ankle_pitch: 0.6492,
    r_ankle_roll: -0.1004}
- beat: 6
  pose: {head_pan: -0.0439, head_tilt: -0.1413, l_shoulder_pitch: 0.9271, l_shoulder_roll: 0.5052, l_elbow: 1.6068, r_shoulder_pitch: 1.6991, r_shoulder_roll: -0.2412, r_elbow: 1.9569, l_hip_yaw: -0.1105,
    l_hip_roll: 0.0706, l_hip_pitch: 0.9266, l_knee: 0.4279, l_ankle_pitch: -0.2505, l_ankle_roll: -0.0007, r_hip_yaw: -0.0859, r_hip_roll: 0.1663, r_hip_pitch: 0.4063, r_knee: 0.8054, r_ankle_pitch: 0.6501,
    r_ankle_roll: -0.0995}
- beat: 6.125
  pose: {head_pan: -0.0442, head_tilt: -0.1429, l_shoulder_pitch: 0.9176, l_shoulder_roll: 0.5056, l_elbow: 1.6043, r_shoulder_pitch: 1.6949, r_shoulder_roll: -0.2456, r_elbow: 1.9559, l_hip_yaw: -0.1106,
    l_hip_roll: 0.066, l_hip_pitch: 0.927, l_knee: 0.4252, l_ankle_pitch: -0.2523, l_ankle_roll: 0.0011, r_hip_yaw: -0.0858, r_hip_roll: 0.1619, r_hip_pitch: 0.4112, r_knee: 0.8114, r_ankle_pitch: 0.6524,
    r_ankle_roll: -0.0979}
- beat: 6.25
  pose: {head_pan: -0.0439, head_tilt: -0.1438, l_shoulder_pitch: 0.9113, l_shoulder_roll: 0.5082, l_elbow: 1.6022, r_shoulder_pitch: 1.6947, r_shoulder_roll: -0.2493, r_elbow: 1.9565, l_hip_yaw: -0.1116,
    l_hip_roll: 0.0606, l_hip_pitch: 0.9273, l_knee: 0.4222, l_ankle_pitch: -0.2543, l_ankle_roll: 0.0032, r_hip_yaw: -0.0867, r_hip_roll: 0.1568, r_hip_pitch: 0.4164, r_knee: 0.8185, r_ankle_pitch: 0.6556,
    r_ankle_roll: -0.0961}
- beat: 6.375
  pose: {head_pan: -0.0434, head_tilt: -0.1447, l_shoulder_pitch: 0.9093, l_shoulder_roll: 0.5128, l_elbow: 1.6006, r_shoulder_pitch: 1.7003, r_shoulder_roll: -0.2509, r_elbow: 1.9587, l_hip_yaw: -0.1134,
    l_hip_roll: 0.056, l_hip_pitch: 0.927, l_knee: 0.4201, l_ankle_pitch: -0.2556, l_ankle_roll: 0.0048, r_hip_yaw: -0.0884, r_hip_roll: 0.1523, r_hip_pitch: 0.4194, r_knee: 0.8243, r_ankle_pitch: 0.6587,
    r_ankle_roll: -0.0946}
- beat: 6.5
  pose: {head_pan: -0.043, head_tilt: -0.1466, l_shoulder_pitch: 0.9117, l_shoulder_roll: 0.5195, l_elbow: 1.5978, r_shoulder_pitch: 1.7104, r_shoulder_roll: -0.2499, r_elbow: 1.9612, l_hip_yaw: -0.1166,
    l_hip_roll: 0.0531, l_hip_pitch: 0.9252, l_knee: 0.4202, l_ankle_pitch: -0.2551, l_ankle_roll: 0.0057, r_hip_yaw: -0.0918, r_hip_roll: 0.1494, r_hip_pitch: 0.4176, r_knee: 0.8265, r_ankle_pitch: 0.6613,
    r_ankle_roll: -0.0937}
- beat: 6.625
  pose: {head_pan: -0.0431, head_tilt: -0.1503, l_shoulder_pitch: 0.9183, l_shoulder_roll: 0.5277, l_elbow: 1.5899, r_shoulder_pitch: 1.7199, r_shoulder_roll: -0.247, r_elbow: 1.9625, l_hip_yaw: -0.1216,
    l_hip_roll: 0.0527, l_hip_pitch: 0.9209, l_knee: 0.4239, l_ankle_pitch: -0.2517, l_ankle_roll: 0.0055, r_hip_yaw: -0.0973, r_hip_roll: 0.1489, r_hip_pitch: 0.4079, r_knee: 0.823, r_ankle_pitch: 0.6628,
    r_ankle_roll: -0.0937}
- beat: 6.75
  pose: {head_pan: -0.0444, head_tilt: -0.1561, l_shoulder_pitch: 0.929, l_shoulder_roll: 0.5388, l_elbow: 1.5741, r_shoulder_pitch: 1.7251, r_shoulder_roll: -0.2434, r_elbow: 1.9621, l_hip_yaw: -0.1291,
    l_hip_roll: 0.0562, l_hip_pitch: 0.9127, l_knee: 0.4337, l_ankle_pitch: -0.2434, l_ankle_roll: 0.0037, r_hip_yaw: -0.1058, r_hip_roll: 0.1522, r_hip_pitch: 0.3856, r_knee: 0.81, r_ankle_pitch: 0.6624,
    r_ankle_roll: -0.095}
- beat: 6.875
  pose: {head_pan: -0.046, head_tilt: -0.1627, l_shoulder_pitch: 0.9416, l_shoulder_roll: 0.5517, l_elbow: 1.5544, r_shoulder_pitch: 1.7282, r_shoulder_roll: -0.2401, r_elbow: 1.9615, l_hip_yaw: -0.1387,
    l_hip_roll: 0.0627, l_hip_pitch: 0.9019, l_knee: 0.4484, l_ankle_pitch: -0.2312, l_ankle_roll: 0.0006, r_hip_yaw: -0.1169, r_hip_roll: 0.1581, r_hip_pitch: 0.3539, r_knee: 0.7899, r_ankle_pitch: 0.6607,
    r_ankle_roll: -0.0972}
- beat: 7
  pose: {head_pan: -0.047, head_tilt: -0.1699, l_shoulder_pitch: 0.953, l_shoulder_roll: 0.5616, l_elbow: 1.5373, r_shoulder_pitch: 1.733, r_shoulder_roll: -0.2384, r_elbow: 1.9631, l_hip_yaw: -0.1503,
    l_hip_roll: 0.07, l_hip_pitch: 0.8911, l_knee: 0.4645, l_ankle_pitch: -0.2183, l_ankle_roll: -0.0027, r_hip_yaw: -0.13, r_hip_roll: 0.1647, r_hip_pitch: 0.32, r_knee: 0.7684, r_ankle_pitch: 0.659, r_ankle_roll: -0.0996}
- beat: 7.125
  pose: {head_pan: -0.0478, head_tilt: -0.177, l_shoulder_pitch: 0.9614, l_shoulder_roll: 0.5649, l_elbow: 1.5272, r_shoulder_pitch: 1.7403, r_shoulder_roll: -0.2404, r_elbow: 1.9681, l_hip_yaw: -0.1621,
    l_hip_roll: 0.0761, l_hip_pitch: 0.8824, l_knee: 0.4785, l_ankle_pitch: -0.2076, l_ankle_roll: -0.0055, r_hip_yaw: -0.1431, r_hip_roll: 0.1701, r_hip_pitch: 0.2912, r_knee: 0.7508, r_ankle_pitch: 0.6582,
    r_ankle_roll: -0.1013}
- beat: 7.25
  pose: {head_pan: -0.0489, head_tilt: -0.1824, l_shoulder_pitch: 0.9655, l_shoulder_roll: 0.5613, l_elbow: 1.5266, r_shoulder_pitch: 1.7492, r_shoulder_roll: -0.248, r_elbow: 1.9766, l_hip_yaw: -0.1721,
    l_hip_roll: 0.0814, l_hip_pitch: 0.8777, l_knee: 0.4883, l_ankle_pitch: -0.2007, l_ankle_roll: -0.0077, r_hip_yaw: -0.1541, r_hip_roll: 0.1747, r_hip_pitch: 0.2717, r_knee: 0.7386, r_ankle_pitch: 0.6578,
    r_ankle_roll: -0.1027}
- beat: 7.375
  pose: {head_pan: -0.0494, head_tilt: -0.1849, l_shoulder_pitch: 0.9658, l_shoulder_roll: 0.5561, l_elbow: 1.532, r_shoulder_pitch: 1.7589, r_shoulder_roll: -0.2559, r_elbow: 1.9851, l_hip_yaw: -0.1787,
    l_hip_roll: 0.0862, l_hip_pitch: 0.8766, l_knee: 0.4929, l_ankle_pitch: -0.198, l_ankle_roll: -0.0095, r_hip_yaw: -0.1611, r_hip_roll: 0.179, r_hip_pitch: 0.2623, r_knee: 0.7317, r_ankle_pitch: 0.6573,
    r_ankle_roll: -0.1039}
- beat: 7.5
  pose: {head_pan: -0.0488, head_tilt: -0.1851, l_shoulder_pitch: 0.9605, l_shoulder_roll: 0.5531, l_elbow: 1.5393, r_shoulder_pitch: 1.7671, r_shoulder_roll: -0.2582, r_elbow: 1.9904, l_hip_yaw: -0.1791,
    l_hip_roll: 0.0887, l_hip_pitch: 0.8787, l_knee: 0.4916, l_ankle_pitch: -0.1996, l_ankle_roll: -0.0104, r_hip_yaw: -0.1613, r_hip_roll: 0.1813, r_hip_pitch: 0.2648, r_knee: 0.7314, r_ankle_pitch: 0.6566,
    r_ankle_roll: -0.1047}
- beat: 7.625
  pose: {head_pan: -0.0481, head_tilt: -0.185, l_shoulder_pitch: 0.953, l_shoulder_roll: 0.5529, l_elbow: 1.5426, r_shoulder_pitch: 1.7719, r_shoulder_roll: -0.2564, r_elbow: 1.9933, l_hip_yaw: -0.1737,
    l_hip_roll: 0.0883, l_hip_pitch: 0.8816, l_knee: 0.4874, l_ankle_pitch: -0.2026, l_ankle_roll: -0.0101, r_hip_yaw: -0.1554, r_hip_roll: 0.1812, r_hip_pitch: 0.2735, r_knee: 0.735, r_ankle_pitch: 0.6554,
    r_ankle_roll: -0.1047}
- beat: 7.75
  pose: {head_pan: -0.0482, head_tilt: -0.1857, l_shoulder_pitch: 0.9481, l_shoulder_roll: 0.5555, l_elbow: 1.5394, r_shoulder_pitch: 1.7766, r_shoulder_roll: -0.2548, r_elbow: 1.9961, l_hip_yaw: -0.1633,
    l_hip_roll: 0.0845, l_hip_pitch: 0.8841, l_knee: 0.4819, l_ankle_pitch: -0.2058, l_ankle_roll: -0.0083, r_hip_yaw: -0.1444, r_hip_roll: 0.1781, r_hip_pitch: 0.2857, r_knee: 0.7409, r_ankle_pitch: 0.654,
    r_ankle_roll: -0.1037}
- beat: 7.875
  pose: {head_pan: -0.0488, head_tilt: -0.1868, l_shoulder_pitch: 0.9484, l_shoulder_roll: 0.5616, l_elbow: 1.5331, r_shoulder_pitch: 1.7844, r_shoulder_roll: -0.2549, r_elbow: 1.9993, l_hip_yaw: -0.1498,
    l_hip_roll: 0.0783, l_hip_pitch: 0.8862, l_knee: 0.476, l_ankle_pitch: -0.2088, l_ankle_roll: -0.0056, r_hip_yaw: -0.1302, r_hip_roll: 0.1727, r_hip_pitch: 0.2996, r_knee: 0.7482, r_ankle_pitch: 0.6525,
    r_ankle_roll: -0.102}
- beat: 8
  pose: {head_pan: -0.0493, head_tilt: -0.1877, l_shoulder_pitch: 0.9531, l_shoulder_roll: 0.5707, l_elbow: 1.5278, r_shoulder_pitch: 1.7953, r_shoulder_roll: -0.2547, r_elbow: 2.0018, l_hip_yaw: -0.1342,
    l_hip_roll: 0.07, l_hip_pitch: 0.888, l_knee: 0.4697, l_ankle_pitch: -0.2115, l_ankle_roll: -0.0022, r_hip_yaw: -0.1139, r_hip_roll: 0.1653, r_hip_pitch: 0.3149, r_knee: 0.7568, r_ankle_pitch: 0.6511,
    r_ankle_roll: -0.0995}
- beat: 8.125
  pose: {head_pan: -0.0494, head_tilt: -0.1881, l_shoulder_pitch: 0.9591, l_shoulder_roll: 0.5794, l_elbow: 1.525, r_shoulder_pitch: 1.8067, r_shoulder_roll: -0.2536, r_elbow: 2.0039, l_hip_yaw: -0.1178,
    l_hip_roll: 0.0594, l_hip_pitch: 0.8893, l_knee: 0.463, l_ankle_pitch: -0.2142, l_ankle_roll: 0.0022, r_hip_yaw: -0.0968, r_hip_roll: 0.1556, r_hip_pitch: 0.3309, r_knee: 0.7669, r_ankle_pitch: 0.6503,
    r_ankle_roll: -0.0962}
- beat: 8.25
  pose: {head_pan: -0.0492, head_tilt: -0.1878, l_shoulder_pitch: 0.9645, l_shoulder_roll: 0.584, l_elbow: 1.5228, r_shoulder_pitch: 1.8137, r_shoulder_roll: -0.2533, r_elbow: 2.0055, l_hip_yaw: -0.1023,
    l_hip_roll: 0.0473, l_hip_pitch: 0.8894, l_knee: 0.457, l_ankle_pitch: -0.2161, l_ankle_roll: 0.0071, r_hip_yaw: -0.0808, r_hip_roll: 0.1443, r_hip_pitch: 0.3454, r_knee: 0.7774, r_ankle_pitch: 0.6503,
    r_ankle_roll: -0.0923}
- beat: 8.375
  pose: {head_pan: -0.0491, head_tilt: -0.1873, l_shoulder_pitch: 0.97, l_shoulder_roll: 0.5847, l_elbow: 1.5178, r_shoulder_pitch: 1.8114, r_shoulder_roll: -0.2551, r_elbow: 2.0049, l_hip_yaw: -0.0887,
    l_hip_roll: 0.0361, l_hip_pitch: 0.8872, l_knee: 0.4544, l_ankle_pitch: -0.2154, l_ankle_roll: 0.0117, r_hip_yaw: -0.0669, r_hip_roll: 0.1339, r_hip_pitch: 0.3535, r_knee: 0.7842, r_ankle_pitch: 0.6501,
    r_ankle_roll: -0.0885}
- beat: 8.5
  pose: {head_pan: -0.0489, head_tilt: -0.1868, l_shoulder_pitch: 0.9757, l_shoulder_roll: 0.5845, l_elbow: 1.51, r_shoulder_pitch: 1.801, r_shoulder_roll: -0.2589, r_elbow: 2.0014, l_hip_yaw: -0.0765,
    l_hip_roll: 0.0289, l_hip_pitch: 0.8822, l_knee: 0.4575, l_ankle_pitch: -0.2102, l_ankle_roll: 0.0147, r_hip_yaw: -0.0549, r_hip_roll: 0.1272, r_hip_pitch: 0.3512, r_knee: 0.7831, r_ankle_pitch: 0.6481,
    r_ankle_roll: -0.0859}
- beat: 8.625
  pose: {head_pan: -0.0486, head_tilt: -0.1857, l_shoulder_pitch: 0.9806, l_shoulder_roll: 0.5858, l_elbow: 1.5029, r_shoulder_pitch: 1.7889, r_shoulder_roll: -0.2642, r_elbow: 1.9977, l_hip_yaw: -0.0648,
    l_hip_roll: 0.0268, l_hip_pitch: 0.8754, l_knee: 0.4659, l_ankle_pitch: -0.2011, l_ankle_roll: 0.0157, r_hip_yaw: -0.0438, r_hip_roll: 0.1254, r_hip_pitch: 0.3399, r_knee: 0.7735, r_ankle_pitch: 0.6436,
    r_ankle_roll: -0.085}
- beat: 8.75
  pose: {head_pan: -0.0483, head_tilt: -0.184, l_shoulder_pitch: 0.9838, l_shoulder_roll: 0.5884, l_elbow: 1.5005, r_shoulder_pitch: 1.7802, r_shoulder_roll: -0.2695, r_elbow: 1.9964, l_hip_yaw: -0.0525,
    l_hip_roll: 0.0281, l_hip_pitch: 0.87, l_knee: 0.4751, l_ankle_pitch: -0.1919, l_ankle_roll: 0.0155, r_hip_yaw: -0.032, r_hip_roll: 0.1268, r_hip_pitch: 0.3283, r_knee: 0.7612, r_ankle_pitch: 0.6374,
    r_ankle_roll: -0.0852}
- beat: 8.875
  pose: {head_pan: -0.0482, head_tilt: -0.1823, l_shoulder_pitch: 0.9817, l_shoulder_roll: 0.592, l_elbow: 1.5052, r_shoulder_pitch: 1.7747, r_shoulder_roll: -0.2715, r_elbow: 1.9962, l_hip_yaw: -0.0377,
    l_hip_roll: 0.0284, l_hip_pitch: 0.8674, l_knee: 0.4803, l_ankle_pitch: -0.186, l_ankle_roll: 0.0157, r_hip_yaw: -0.0174, r_hip_roll: 0.1271, r_hip_pitch: 0.3247, r_knee: 0.753, r_ankle_pitch: 0.631,
    r_ankle_roll: -0.085}
- beat: 9
  pose: {head_pan: -0.0483, head_tilt: -0.1809, l_shoulder_pitch: 0.974, l_shoulder_roll: 0.5953, l_elbow: 1.5141, r_shoulder_pitch: 1.7702, r_shoulder_roll: -0.2695, r_elbow: 1.9952, l_hip_yaw: -0.0189,
    l_hip_roll: 0.0239, l_hip_pitch: 0.8667, l_knee: 0.4803, l_ankle_pitch: -0.1834, l_ankle_roll: 0.0177, r_hip_yaw: 0.0015, r_hip_roll: 0.1226, r_hip_pitch: 0.3306, r_knee: 0.7519, r_ankle_pitch: 0.6258,
    r_ankle_roll: -0.0831}
- beat: 9.125
  pose: {head_pan: -0.049, head_tilt: -0.1803, l_shoulder_pitch: 0.9667, l_shoulder_roll: 0.5953, l_elbow: 1.5203, r_shoulder_pitch: 1.7674, r_shoulder_roll: -0.2671, r_elbow: 1.9947, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0134, l_hip_pitch: 0.8668, l_knee: 0.4757, l_ankle_pitch: -0.1837, l_ankle_roll: 0.0219, r_hip_yaw: 0.0239, r_hip_roll: 0.1121, r_hip_pitch: 0.3447, r_knee: 0.758, r_ankle_pitch: 0.622,
    r_ankle_roll: -0.079}
- beat: 9.25
  pose: {head_pan: -0.0501, head_tilt: -0.1802, l_shoulder_pitch: 0.9634, l_shoulder_roll: 0.5912, l_elbow: 1.5197, r_shoulder_pitch: 1.7651, r_shoulder_roll: -0.2664, r_elbow: 1.9947, l_hip_yaw: 0.0253,
    l_hip_roll: -0.0005, l_hip_pitch: 0.8668, l_knee: 0.4694, l_ankle_pitch: -0.185, l_ankle_roll: 0.0274, r_hip_yaw: 0.0466, r_hip_roll: 0.0981, r_hip_pitch: 0.3615, r_knee: 0.7679, r_ankle_pitch: 0.6198,
    r_ankle_roll: -0.0735}
- beat: 9.375
  pose: {head_pan: -0.0516, head_tilt: -0.18, l_shoulder_pitch: 0.9632, l_shoulder_roll: 0.584, l_elbow: 1.5132, r_shoulder_pitch: 1.7634, r_shoulder_roll: -0.267, r_elbow: 1.9954, l_hip_yaw: 0.0457, l_hip_roll: -0.0168,
    l_hip_pitch: 0.8658, l_knee: 0.4627, l_ankle_pitch: -0.1864, l_ankle_roll: 0.0337, r_hip_yaw: 0.0674, r_hip_roll: 0.0815, r_hip_pitch: 0.3781, r_knee: 0.7799, r_ankle_pitch: 0.6193, r_ankle_roll: -0.0669}
- beat: 9.5
  pose: {head_pan: -0.0529, head_tilt: -0.1797, l_shoulder_pitch: 0.9645, l_shoulder_roll: 0.5768, l_elbow: 1.5054, r_shoulder_pitch: 1.7642, r_shoulder_roll: -0.2685, r_elbow: 1.9966, l_hip_yaw: 0.0638,
    l_hip_roll: -0.0336, l_hip_pitch: 0.8646, l_knee: 0.4563, l_ankle_pitch: -0.1876, l_ankle_roll: 0.0402, r_hip_yaw: 0.0858, r_hip_roll: 0.0643, r_hip_pitch: 0.3936, r_knee: 0.7923, r_ankle_pitch: 0.6197,
    r_ankle_roll: -0.0602}
- beat: 9.625
  pose: {head_pan: -0.0538, head_tilt: -0.1796, l_shoulder_pitch: 0.9672, l_shoulder_roll: 0.5714, l_elbow: 1.4994, r_shoulder_pitch: 1.7678, r_shoulder_roll: -0.2702, r_elbow: 1.9975, l_hip_yaw: 0.079,
    l_hip_roll: -0.0491, l_hip_pitch: 0.8631, l_knee: 0.4511, l_ankle_pitch: -0.1883, l_ankle_roll: 0.046, r_hip_yaw: 0.1012, r_hip_roll: 0.0483, r_hip_pitch: 0.4066, r_knee: 0.8035, r_ankle_pitch: 0.6206,
    r_ankle_roll: -0.0539}
- beat: 9.75
  pose: {head_pan: -0.0542, head_tilt: -0.1795, l_shoulder_pitch: 0.9703, l_shoulder_roll: 0.5672, l_elbow: 1.4971, r_shoulder_pitch: 1.7724, r_shoulder_roll: -0.2711, r_elbow: 1.9984, l_hip_yaw: 0.0924,
    l_hip_roll: -0.0628, l_hip_pitch: 0.8614, l_knee: 0.4472, l_ankle_pitch: -0.1883, l_ankle_roll: 0.0512, r_hip_yaw: 0.1146, r_hip_roll: 0.0341, r_hip_pitch: 0.4168, r_knee: 0.8127, r_ankle_pitch: 0.6213,
    r_ankle_roll: -0.0482}
- beat: 9.875
  pose: {head_pan: -0.0546, head_tilt: -0.1794, l_shoulder_pitch: 0.9732, l_shoulder_roll: 0.5631, l_elbow: 1.4988, r_shoulder_pitch: 1.7778, r_shoulder_roll: -0.271, r_elbow: 2.0007, l_hip_yaw: 0.1043,
    l_hip_roll: -0.0741, l_hip_pitch: 0.8587, l_knee: 0.4452, l_ankle_pitch: -0.1869, l_ankle_roll: 0.0554, r_hip_yaw: 0.1264, r_hip_roll: 0.0223, r_hip_pitch: 0.423, r_knee: 0.8187, r_ankle_pitch: 0.6217,
    r_ankle_roll: -0.0435}
- beat: 10
  pose: {head_pan: -0.0553, head_tilt: -0.1801, l_shoulder_pitch: 0.9755, l_shoulder_roll: 0.5584, l_elbow: 1.5022, r_shoulder_pitch: 1.7824, r_shoulder_roll: -0.271, r_elbow: 2.0038, l_hip_yaw: 0.1151,
    l_hip_roll: -0.0824, l_hip_pitch: 0.8543, l_knee: 0.446, l_ankle_pitch: -0.1834, l_ankle_roll: 0.0585, r_hip_yaw: 0.137, r_hip_roll: 0.0134, r_hip_pitch: 0.4235, r_knee: 0.8207, r_ankle_pitch: 0.6213,
    r_ankle_roll: -0.0398}
- beat: 10.125
  pose: {head_pan: -0.0563, head_tilt: -0.1825, l_shoulder_pitch: 0.9758, l_shoulder_roll: 0.5534, l_elbow: 1.5053, r_shoulder_pitch: 1.7833, r_shoulder_roll: -0.2712, r_elbow: 2.0052, l_hip_yaw: 0.1247,
    l_hip_roll: -0.0859, l_hip_pitch: 0.8468, l_knee: 0.4517, l_ankle_pitch: -0.1759, l_ankle_roll: 0.0598, r_hip_yaw: 0.1459, r_hip_roll: 0.0094, r_hip_pitch: 0.4142, r_knee: 0.8156, r_ankle_pitch: 0.6198,
    r_ankle_roll: -0.0379}
- beat: 10.25
  pose: {head_pan: -0.0572, head_tilt: -0.1858, l_shoulder_pitch: 0.9732, l_shoulder_roll: 0.5497, l_elbow: 1.5083, r_shoulder_pitch: 1.7804, r_shoulder_roll: -0.2718, r_elbow: 2.0046, l_hip_yaw: 0.1328,
    l_hip_roll: -0.0845, l_hip_pitch: 0.8361, l_knee: 0.4623, l_ankle_pitch: -0.1645, l_ankle_roll: 0.0592, r_hip_yaw: 0.1529, r_hip_roll: 0.0105, r_hip_pitch: 0.395, r_knee: 0.8037, r_ankle_pitch: 0.6173,
    r_ankle_roll: -0.0379}
- beat: 10.375
  pose: {head_pan: -0.0576, head_tilt: -0.1885, l_shoulder_pitch: 0.968, l_shoulder_roll: 0.5477, l_elbow: 1.5133, r_shoulder_pitch: 1.7764, r_shoulder_roll: -0.2737, r_elbow: 2.0048, l_hip_yaw: 0.138,
    l_hip_roll: -0.0795, l_hip_pitch: 0.8249, l_knee: 0.4751, l_ankle_pitch: -0.1519, l_ankle_roll: 0.0574, r_hip_yaw: 0.157, r_hip_roll: 0.0154, r_hip_pitch: 0.3714, r_knee: 0.7886, r_ankle_pitch: 0.6146,
    r_ankle_roll: -0.0394}
- beat: 10.5
  pose: {head_pan: -0.0575, head_tilt: -0.191, l_shoulder_pitch: 0.9628, l_shoulder_roll: 0.5444, l_elbow: 1.5196, r_shoulder_pitch: 1.7735, r_shoulder_roll: -0.2781, r_elbow: 2.0067, l_hip_yaw: 0.1391,
    l_hip_roll: -0.0734, l_hip_pitch: 0.8168, l_knee: 0.4857, l_ankle_pitch: -0.1421, l_ankle_roll: 0.0552, r_hip_yaw: 0.1572, r_hip_roll: 0.0215, r_hip_pitch: 0.3514, r_knee: 0.7757, r_ankle_pitch: 0.6127,
    r_ankle_roll: -0.0415}
- beat: 10.625
  pose: {head_pan: -0.0568, head_tilt: -0.1934, l_shoulder_pitch: 0.9604, l_shoulder_roll: 0.5387, l_elbow: 1.5241, r_shoulder_pitch: 1.7731, r_shoulder_roll: -0.2846, r_elbow: 2.0093, l_hip_yaw: 0.135,
    l_hip_roll: -0.0675, l_hip_pitch: 0.8135, l_knee: 0.4918, l_ankle_pitch: -0.1377, l_ankle_roll: 0.0532, r_hip_yaw: 0.1527, r_hip_roll: 0.0278, r_hip_pitch: 0.3393, r_knee: 0.7676, r_ankle_pitch: 0.612,
    r_ankle_roll: -0.0437}
- beat: 10.75
  pose: {head_pan: -0.0561, head_tilt: -0.1942, l_shoulder_pitch: 0.9625, l_shoulder_roll: 0.5347, l_elbow: 1.5275, r_shoulder_pitch: 1.7758, r_shoulder_roll: -0.2908, r_elbow: 2.0117, l_hip_yaw: 0.1262,
    l_hip_roll: -0.0609, l_hip_pitch: 0.8162, l_knee: 0.4926, l_ankle_pitch: -0.1392, l_ankle_roll: 0.051, r_hip_yaw: 0.1441, r_hip_roll: 0.0349, r_hip_pitch: 0.3365, r_knee: 0.7642, r_ankle_pitch: 0.6118,
    r_ankle_roll: -0.0464}
- beat: 10.875
  pose: {head_pan: -0.0555, head_tilt: -0.1928, l_shoulder_pitch: 0.9683, l_shoulder_roll: 0.5362, l_elbow: 1.5331, r_shoulder_pitch: 1.779, r_shoulder_roll: -0.2932, r_elbow: 2.013, l_hip_yaw: 0.115, l_hip_roll: -0.0522,
    l_hip_pitch: 0.8241, l_knee: 0.4897, l_ankle_pitch: -0.1454, l_ankle_roll: 0.0479, r_hip_yaw: 0.1334, r_hip_roll: 0.0441, r_hip_pitch: 0.3411, r_knee: 0.7632, r_ankle_pitch: 0.6112, r_ankle_roll: -0.0502}
- beat: 11
  pose: {head_pan: -0.0548, head_tilt: -0.1896, l_shoulder_pitch: 0.9771, l_shoulder_roll: 0.5422, l_elbow: 1.5413, r_shoulder_pitch: 1.7804, r_shoulder_roll: -0.2915, r_elbow: 2.013, l_hip_yaw: 0.102,
    l_hip_roll: -0.0412, l_hip_pitch: 0.8359, l_knee: 0.4842, l_ankle_pitch: -0.1547, l_ankle_roll: 0.0438, r_hip_yaw: 0.1213, r_hip_roll: 0.0555, r_hip_pitch: 0.3508, r_knee: 0.7637, r_ankle_pitch: 0.61,
    r_ankle_roll: -0.0548}
- beat: 11.125
  pose: {head_pan: -0.0544, head_tilt: -0.1852, l_shoulder_pitch: 0.9865, l_shoulder_roll: 0.5478, l_elbow: 1.55, r_shoulder_pitch: 1.7805, r_shoulder_roll: -0.2882, r_elbow: 2.0123, l_hip_yaw: 0.0874,
    l_hip_roll: -0.0295, l_hip_pitch: 0.8492, l_knee: 0.4771, l_ankle_pitch: -0.166, l_ankle_roll: 0.0394, r_hip_yaw: 0.1077, r_hip_roll: 0.0677, r_hip_pitch: 0.363, r_knee: 0.7657, r_ankle_pitch: 0.6092,
    r_ankle_roll: -0.0598}
- beat: 11.25
  pose: {head_pan: -0.0544, head_tilt: -0.1798, l_shoulder_pitch: 0.9932, l_shoulder_roll: 0.5493, l_elbow: 1.5581, r_shoulder_pitch: 1.7781, r_shoulder_roll: -0.2841, r_elbow: 2.0113, l_hip_yaw: 0.0704,
    l_hip_roll: -0.0188, l_hip_pitch: 0.863, l_knee: 0.4682, l_ankle_pitch: -0.1788, l_ankle_roll: 0.0354, r_hip_yaw: 0.0918, r_hip_roll: 0.0787, r_hip_pitch: 0.3773, r_knee: 0.7711, r_ankle_pitch: 0.6103,
    r_ankle_roll: -0.0644}
- beat: 11.375
  pose: {head_pan: -0.0548, head_tilt: -0.1743, l_shoulder_pitch: 0.9958, l_shoulder_roll: 0.547, l_elbow: 1.5647, r_shoulder_pitch: 1.7722, r_shoulder_roll: -0.2803, r_elbow: 2.0103, l_hip_yaw: 0.0511,
    l_hip_roll: -0.0099, l_hip_pitch: 0.8764, l_knee: 0.458, l_ankle_pitch: -0.1926, l_ankle_roll: 0.0321, r_hip_yaw: 0.0737, r_hip_roll: 0.0881, r_hip_pitch: 0.3927, r_knee: 0.7797, r_ankle_pitch: 0.6137,
    r_ankle_roll: -0.0684}
- beat: 11.5
  pose: {head_pan: -0.0551, head_tilt: -0.1699, l_shoulder_pitch: 0.993, l_shoulder_roll: 0.5426, l_elbow: 1.5681, r_shoulder_pitch: 1.7633, r_shoulder_roll: -0.2768, r_elbow: 2.0089, l_hip_yaw: 0.029,
    l_hip_roll: -0.0022, l_hip_pitch: 0.8881, l_knee: 0.448, l_ankle_pitch: -0.206, l_ankle_roll: 0.0291, r_hip_yaw: 0.0525, r_hip_roll: 0.0961, r_hip_pitch: 0.4061, r_knee: 0.7904, r_ankle_pitch: 0.6194,
    r_ankle_roll: -0.0719}
- beat: 11.625
  pose: {head_pan: -0.0548, head_tilt: -0.1669, l_shoulder_pitch: 0.9872, l_shoulder_roll: 0.5397, l_elbow: 1.5675, r_shoulder_pitch: 1.7544, r_shoulder_roll: -0.2726, r_elbow: 2.0064, l_hip_yaw: 0.0048,
    l_hip_roll: 0.0061, l_hip_pitch: 0.8971, l_knee: 0.4406, l_ankle_pitch: -0.217, l_ankle_roll: 0.0257, r_hip_yaw: 0.0289, r_hip_roll: 0.1046, r_hip_pitch: 0.4138, r_knee: 0.7993, r_ankle_pitch: 0.6263,
    r_ankle_roll: -0.0756}
- beat: 11.75
  pose: {head_pan: -0.0536, head_tilt: -0.1653, l_shoulder_pitch: 0.9823, l_shoulder_roll: 0.5407, l_elbow: 1.5618, r_shoulder_pitch: 1.7475, r_shoulder_roll: -0.2664, r_elbow: 2.002, l_hip_yaw: -0.0212,
    l_hip_roll: 0.0178, l_hip_pitch: 0.9021, l_knee: 0.4385, l_ankle_pitch: -0.2234, l_ankle_roll: 0.0208, r_hip_yaw: 0.003, r_hip_roll: 0.1162, r_hip_pitch: 0.4105, r_knee: 0.8012, r_ankle_pitch: 0.6324,
    r_ankle_roll: -0.0805}
- beat: 11.875
  pose: {head_pan: -0.0524, head_tilt: -0.1642, l_shoulder_pitch: 0.9819, l_shoulder_roll: 0.544, l_elbow: 1.5535, r_shoulder_pitch: 1.7419, r_shoulder_roll: -0.2597, r_elbow: 1.9979, l_hip_yaw: -0.0484,
    l_hip_roll: 0.0346, l_hip_pitch: 0.9047, l_knee: 0.4414, l_ankle_pitch: -0.226, l_ankle_roll: 0.0138, r_hip_yaw: -0.0245, r_hip_roll: 0.1326, r_hip_pitch: 0.3977, r_knee: 0.7948, r_ankle_pitch: 0.6364,
    r_ankle_roll: -0.0869}
- beat: 12
  pose: {head_pan: -0.0513, head_tilt: -0.1632, l_shoulder_pitch: 0.9868, l_shoulder_roll: 0.5463, l_elbow: 1.5456, r_shoulder_pitch: 1.7363, r_shoulder_roll: -0.2549, r_elbow: 1.9954, l_hip_yaw: -0.0769,
    l_hip_roll: 0.0566, l_hip_pitch: 0.9065, l_knee: 0.448, l_ankle_pitch: -0.2262, l_ankle_roll: 0.0048, r_hip_yaw: -0.0538, r_hip_roll: 0.1535, r_hip_pitch: 0.378, r_knee: 0.7815, r_ankle_pitch: 0.6383,
    r_ankle_roll: -0.0948}
- beat: 12.125
  pose: {head_pan: -0.05, head_tilt: -0.1623, l_shoulder_pitch: 0.9892, l_shoulder_roll: 0.5472, l_elbow: 1.5418, r_shoulder_pitch: 1.7293, r_shoulder_roll: -0.2504, r_elbow: 1.9917, l_hip_yaw: -0.1047,
    l_hip_roll: 0.0784, l_hip_pitch: 0.9081, l_knee: 0.4551, l_ankle_pitch: -0.2258, l_ankle_roll: -0.0043, r_hip_yaw: -0.0823, r_hip_roll: 0.1739, r_hip_pitch: 0.3577, r_knee: 0.7673, r_ankle_pitch: 0.6396,
    r_ankle_roll: -0.1024}
- beat: 12.25
  pose: {head_pan: -0.0489, head_tilt: -0.1612, l_shoulder_pitch: 0.9826, l_shoulder_roll: 0.5498, l_elbow: 1.5441, r_shoulder_pitch: 1.7215, r_shoulder_roll: -0.2447, r_elbow: 1.9864, l_hip_yaw: -0.1269,
    l_hip_roll: 0.0948, l_hip_pitch: 0.9091, l_knee: 0.4606, l_ankle_pitch: -0.2253, l_ankle_roll: -0.0112, r_hip_yaw: -0.1052, r_hip_roll: 0.189, r_hip_pitch: 0.3417, r_knee: 0.7565, r_ankle_pitch: 0.641,
    r_ankle_roll: -0.1079}
- beat: 12.375
  pose: {head_pan: -0.049, head_tilt: -0.1602, l_shoulder_pitch: 0.9724, l_shoulder_roll: 0.5536, l_elbow: 1.5475, r_shoulder_pitch: 1.7154, r_shoulder_roll: -0.2411, r_elbow: 1.9838, l_hip_yaw: -0.143,
    l_hip_roll: 0.1056, l_hip_pitch: 0.9098, l_knee: 0.4643, l_ankle_pitch: -0.2251, l_ankle_roll: -0.0159, r_hip_yaw: -0.1217, r_hip_roll: 0.1988, r_hip_pitch: 0.3306, r_knee: 0.7494, r_ankle_pitch: 0.6423,
    r_ankle_roll: -0.1114}
- beat: 12.5
  pose: {head_pan: -0.0498, head_tilt: -0.1599, l_shoulder_pitch: 0.9656, l_shoulder_roll: 0.5552, l_elbow: 1.5484, r_shoulder_pitch: 1.7121, r_shoulder_roll: -0.2428, r_elbow: 1.9858, l_hip_yaw: -0.1547,
    l_hip_roll: 0.112, l_hip_pitch: 0.9102, l_knee: 0.466, l_ankle_pitch: -0.2254, l_ankle_roll: -0.0187, r_hip_yaw: -0.1338, r_hip_roll: 0.2044, r_hip_pitch: 0.3239, r_knee: 0.746, r_ankle_pitch: 0.6441,
    r_ankle_roll: -0.1134}
- beat: 12.625
  pose: {head_pan: -0.0503, head_tilt: -0.1602, l_shoulder_pitch: 0.9629, l_shoulder_roll: 0.5539, l_elbow: 1.5481, r_shoulder_pitch: 1.7098, r_shoulder_roll: -0.2472, r_elbow: 1.9891, l_hip_yaw: -0.1647,
    l_hip_roll: 0.115, l_hip_pitch: 0.9106, l_knee: 0.4657, l_ankle_pitch: -0.2269, l_ankle_roll: -0.0202, r_hip_yaw: -0.144, r_hip_roll: 0.2068, r_hip_pitch: 0.3208, r_knee: 0.7463, r_ankle_pitch: 0.6468,
    r_ankle_roll: -0.1142}
- beat: 12.75
  pose: {head_pan: -0.0501, head_tilt: -0.1603, l_shoulder_pitch: 0.963, l_shoulder_roll: 0.551, l_elbow: 1.5479, r_shoulder_pitch: 1.7081, r_shoulder_roll: -0.2506, r_elbow: 1.9909, l_hip_yaw: -0.1743,
    l_hip_roll: 0.1153, l_hip_pitch: 0.9108, l_knee: 0.4636, l_ankle_pitch: -0.2294, l_ankle_roll: -0.0205, r_hip_yaw: -0.1537, r_hip_roll: 0.2066, r_hip_pitch: 0.3203, r_knee: 0.7499, r_ankle_pitch: 0.6508,
    r_ankle_roll: -0.1141}
- beat: 12.875
  pose: {head_pan: -0.0493, head_tilt: -0.1599, l_shoulder_pitch: 0.9643, l_shoulder_roll: 0.5475, l_elbow: 1.5479, r_shoulder_pitch: 1.7083, r_shoulder_roll: -0.2515, r_elbow: 1.9911, l_hip_yaw: -0.1839,
    l_hip_roll: 0.1133, l_hip_pitch: 0.9106, l_knee: 0.4604, l_ankle_pitch: -0.2324, l_ankle_roll: -0.0201, r_hip_yaw: -0.1634, r_hip_roll: 0.2043, r_hip_pitch: 0.3212, r_knee: 0.756, r_ankle_pitch: 0.6558,
    r_ankle_roll: -0.1132}
- beat: 13
  pose: {head_pan: -0.0485, head_tilt: -0.1588, l_shoulder_pitch: 0.9659, l_shoulder_roll: 0.5436, l_elbow: 1.5481, r_shoulder_pitch: 1.7113, r_shoulder_roll: -0.2506, r_elbow: 1.9912, l_hip_yaw: -0.1932,
    l_hip_roll: 0.1103, l_hip_pitch: 0.9099, l_knee: 0.4575, l_ankle_pitch: -0.235, l_ankle_roll: -0.0192, r_hip_yaw: -0.1728, r_hip_roll: 0.2009, r_hip_pitch: 0.3217, r_knee: 0.7624, r_ankle_pitch: 0.6612,
    r_ankle_roll: -0.112}
- beat: 13.125
  pose: {head_pan: -0.0478, head_tilt: -0.1565, l_shoulder_pitch: 0.9676, l_shoulder_roll: 0.5393, l_elbow: 1.5489, r_shoulder_pitch: 1.7173, r_shoulder_roll: -0.2502, r_elbow: 1.9927, l_hip_yaw: -0.2021,
    l_hip_roll: 0.1078, l_hip_pitch: 0.9083, l_knee: 0.4567, l_ankle_pitch: -0.2359, l_ankle_roll: -0.0186, r_hip_yaw: -0.182, r_hip_roll: 0.198, r_hip_pitch: 0.3192, r_knee: 0.7661, r_ankle_pitch: 0.6657,
    r_ankle_roll: -0.111}
- beat: 13.25
  pose: {head_pan: -0.0472, head_tilt: -0.1529, l_shoulder_pitch: 0.9694, l_shoulder_roll: 0.5347, l_elbow: 1.549, r_shoulder_pitch: 1.7233, r_shoulder_roll: -0.2527, r_elbow: 1.9941, l_hip_yaw: -0.2107,
    l_hip_roll: 0.1076, l_hip_pitch: 0.9049, l_knee: 0.4609, l_ankle_pitch: -0.2329, l_ankle_roll: -0.0187, r_hip_yaw: -0.1911, r_hip_roll: 0.1973, r_hip_pitch: 0.3089, r_knee: 0.763, r_ankle_pitch: 0.6681,
    r_ankle_roll: -0.1105}
- beat: 13.375
  pose: {head_pan: -0.0473, head_tilt: -0.148, l_shoulder_pitch: 0.971, l_shoulder_roll: 0.5291, l_elbow: 1.5466, r_shoulder_pitch: 1.7259, r_shoulder_roll: -0.2595, r_elbow: 1.9922, l_hip_yaw: -0.2193,
    l_hip_roll: 0.1118, l_hip_pitch: 0.8977, l_knee: 0.4757, l_ankle_pitch: -0.2217, l_ankle_roll: -0.0205, r_hip_yaw: -0.2009, r_hip_roll: 0.2008, r_hip_pitch: 0.2831, r_knee: 0.7466, r_ankle_pitch: 0.6666,
    r_ankle_roll: -0.1113}
- beat: 13.5
  pose: {head_pan: -0.0481, head_tilt: -0.1433, l_shoulder_pitch: 0.9691, l_shoulder_roll: 0.5232, l_elbow: 1.5431, r_shoulder_pitch: 1.7263, r_shoulder_roll: -0.2671, r_elbow: 1.9857, l_hip_yaw: -0.2283,
    l_hip_roll: 0.1195, l_hip_pitch: 0.8873, l_knee: 0.5019, l_ankle_pitch: -0.2022, l_ankle_roll: -0.0236, r_hip_yaw: -0.2116, r_hip_roll: 0.2075, r_hip_pitch: 0.2423, r_knee: 0.7186, r_ankle_pitch: 0.6621,
    r_ankle_roll: -0.1131}
- beat: 13.625
  pose: {head_pan: -0.0491, head_tilt: -0.141, l_shoulder_pitch: 0.9577, l_shoulder_roll: 0.5189, l_elbow: 1.5415, r_shoulder_pitch: 1.7271, r_shoulder_roll: -0.2696, r_elbow: 1.976, l_hip_yaw: -0.2367,
    l_hip_roll: 0.1284, l_hip_pitch: 0.8755, l_knee: 0.5372, l_ankle_pitch: -0.1763, l_ankle_roll: -0.0272, r_hip_yaw: -0.2221, r_hip_roll: 0.2154, r_hip_pitch: 0.1928, r_knee: 0.6847, r_ankle_pitch: 0.6564,
    r_ankle_roll: -0.1154}
- beat: 13.75
  pose: {head_pan: -0.0497, head_tilt: -0.1412, l_shoulder_pitch: 0.9395, l_shoulder_roll: 0.5169, l_elbow: 1.542, r_shoulder_pitch: 1.73, r_shoulder_roll: -0.2677, r_elbow: 1.9693, l_hip_yaw: -0.2433,
    l_hip_roll: 0.1363, l_hip_pitch: 0.8655, l_knee: 0.5728, l_ankle_pitch: -0.1506, l_ankle_roll: -0.0303, r_hip_yaw: -0.2306, r_hip_roll: 0.2224, r_hip_pitch: 0.1472, r_knee: 0.6545, r_ankle_pitch: 0.6516,
    r_ankle_roll: -0.1174}
- beat: 13.875
  pose: {head_pan: -0.0502, head_tilt: -0.1442, l_shoulder_pitch: 0.9207, l_shoulder_roll: 0.5165, l_elbow: 1.542, r_shoulder_pitch: 1.7367, r_shoulder_roll: -0.2662, r_elbow: 1.9718, l_hip_yaw: -0.2466,
    l_hip_roll: 0.1419, l_hip_pitch: 0.8597, l_knee: 0.6001, l_ankle_pitch: -0.1313, l_ankle_roll: -0.0325, r_hip_yaw: -0.2353, r_hip_roll: 0.2276, r_hip_pitch: 0.1159, r_knee: 0.6343, r_ankle_pitch: 0.6486,
    r_ankle_roll: -0.119}
- beat: 14
  pose: {head_pan: -0.0508, head_tilt: -0.1489, l_shoulder_pitch: 0.9053, l_shoulder_roll: 0.5155, l_elbow: 1.5408, r_shoulder_pitch: 1.7465, r_shoulder_roll: -0.2674, r_elbow: 1.9803, l_hip_yaw: -0.2466,
    l_hip_roll: 0.1454, l_hip_pitch: 0.8569, l_knee: 0.6166, l_ankle_pitch: -0.1197, l_ankle_roll: -0.0338, r_hip_yaw: -0.236, r_hip_roll: 0.231, r_hip_pitch: 0.0989, r_knee: 0.6229, r_ankle_pitch: 0.6465,
    r_ankle_roll: -0.12}
- beat: 14.125
  pose: {head_pan: -0.0511, head_tilt: -0.1545, l_shoulder_pitch: 0.8955, l_shoulder_roll: 0.5138, l_elbow: 1.5397, r_shoulder_pitch: 1.7561, r_shoulder_roll: -0.2689, r_elbow: 1.9881, l_hip_yaw: -0.2418,
    l_hip_roll: 0.1457, l_hip_pitch: 0.8562, l_knee: 0.6211, l_ankle_pitch: -0.1159, l_ankle_roll: -0.0336, r_hip_yaw: -0.2313, r_hip_roll: 0.2317, r_hip_pitch: 0.0961, r_knee: 0.6197, r_ankle_pitch: 0.6448,
    r_ankle_roll: -0.1202}
- beat: 14.25
  pose: {head_pan: -0.0505, head_tilt: -0.1598, l_shoulder_pitch: 0.8916, l_shoulder_roll: 0.5119, l_elbow: 1.5383, r_shoulder_pitch: 1.7624, r_shoulder_roll: -0.2692, r_elbow: 1.9914, l_hip_yaw: -0.2335,
    l_hip_roll: 0.1424, l_hip_pitch: 0.8554, l_knee: 0.6186, l_ankle_pitch: -0.1162, l_ankle_roll: -0.032, r_hip_yaw: -0.2227, r_hip_roll: 0.2292, r_hip_pitch: 0.1006, r_knee: 0.6215, r_ankle_pitch: 0.6434,
    r_ankle_roll: -0.1194}
- beat: 14.375
  pose: {head_pan: -0.0486, head_tilt: -0.1634, l_shoulder_pitch: 0.8951, l_shoulder_roll: 0.5103, l_elbow: 1.5377, r_shoulder_pitch: 1.7667, r_shoulder_roll: -0.269, r_elbow: 1.9913, l_hip_yaw: -0.223,
    l_hip_roll: 0.1341, l_hip_pitch: 0.8533, l_knee: 0.6101, l_ankle_pitch: -0.1197, l_ankle_roll: -0.0284, r_hip_yaw: -0.2118, r_hip_roll: 0.222, r_hip_pitch: 0.1105, r_knee: 0.6283, r_ankle_pitch: 0.6433,
    r_ankle_roll: -0.117}
- beat: 14.5
  pose: {head_pan: -0.0463, head_tilt: -0.1656, l_shoulder_pitch: 0.9054, l_shoulder_roll: 0.5112, l_elbow: 1.5396, r_shoulder_pitch: 1.7705, r_shoulder_roll: -0.269, r_elbow: 1.9898, l_hip_yaw: -0.2106,
    l_hip_roll: 0.1221, l_hip_pitch: 0.8504, l_knee: 0.5977, l_ankle_pitch: -0.1251, l_ankle_roll: -0.0233, r_hip_yaw: -0.1989, r_hip_roll: 0.2115, r_hip_pitch: 0.1239, r_knee: 0.6385, r_ankle_pitch: 0.6441,
    r_ankle_roll: -0.1135}
- beat: 14.625
  pose: {head_pan: -0.0443, head_tilt: -0.1672, l_shoulder_pitch: 0.9214, l_shoulder_roll: 0.5144, l_elbow: 1.5443, r_shoulder_pitch: 1.7724, r_shoulder_roll: -0.2688, r_elbow: 1.9874, l_hip_yaw: -0.1961,
    l_hip_roll: 0.1075, l_hip_pitch: 0.8466, l_knee: 0.5844, l_ankle_pitch: -0.1305, l_ankle_roll: -0.0173, r_hip_yaw: -0.1838, r_hip_roll: 0.1986, r_hip_pitch: 0.1388, r_knee: 0.6507, r_ankle_pitch: 0.6454,
    r_ankle_roll: -0.1092}
- beat: 14.75
  pose: {head_pan: -0.0424, head_tilt: -0.1682, l_shoulder_pitch: 0.9375, l_shoulder_roll: 0.5166, l_elbow: 1.5521, r_shoulder_pitch: 1.7708, r_shoulder_roll: -0.2689, r_elbow: 1.9851, l_hip_yaw: -0.1802,
    l_hip_roll: 0.0914, l_hip_pitch: 0.8416, l_knee: 0.5726, l_ankle_pitch: -0.1343, l_ankle_roll: -0.0107, r_hip_yaw: -0.1675, r_hip_roll: 0.1841, r_hip_pitch: 0.1523, r_knee: 0.663, r_ankle_pitch: 0.647,
    r_ankle_roll: -0.1042}
- beat: 14.875
  pose: {head_pan: -0.0407, head_tilt: -0.1684, l_shoulder_pitch: 0.9485, l_shoulder_roll: 0.5171, l_elbow: 1.5629, r_shoulder_pitch: 1.7645, r_shoulder_roll: -0.2694, r_elbow: 1.9833, l_hip_yaw: -0.1634,
    l_hip_roll: 0.0748, l_hip_pitch: 0.8349, l_knee: 0.5652, l_ankle_pitch: -0.1347, l_ankle_roll: -0.0038, r_hip_yaw: -0.1504, r_hip_roll: 0.1691, r_hip_pitch: 0.1612, r_knee: 0.6731, r_ankle_pitch: 0.6485,
    r_ankle_roll: -0.099}
- beat: 15
  pose: {head_pan: -0.0397, head_tilt: -0.1694, l_shoulder_pitch: 0.9543, l_shoulder_roll: 0.5186, l_elbow: 1.5746, r_shoulder_pitch: 1.7526, r_shoulder_roll: -0.2708, r_elbow: 1.9807, l_hip_yaw: -0.1446,
    l_hip_roll: 0.0605, l_hip_pitch: 0.8266, l_knee: 0.5651, l_ankle_pitch: -0.1296, l_ankle_roll: 0.0022, r_hip_yaw: -0.1318, r_hip_roll: 0.1563, r_hip_pitch: 0.1626, r_knee: 0.6777, r_ankle_pitch: 0.6485,
    r_ankle_roll: -0.0944}
- beat: 15.125
  pose: {head_pan: -0.0399, head_tilt: -0.1738, l_shoulder_pitch: 0.9581, l_shoulder_roll: 0.5235, l_elbow: 1.5841, r_shoulder_pitch: 1.7347, r_shoulder_roll: -0.2739, r_elbow: 1.9771, l_hip_yaw: -0.1228,
    l_hip_roll: 0.0523, l_hip_pitch: 0.8183, l_knee: 0.5736, l_ankle_pitch: -0.1187, l_ankle_roll: 0.0059, r_hip_yaw: -0.1104, r_hip_roll: 0.1493, r_hip_pitch: 0.1565, r_knee: 0.6744, r_ankle_pitch: 0.6452,
    r_ankle_roll: -0.0919}
- beat: 15.25
  pose: {head_pan: -0.0412, head_tilt: -0.1821, l_shoulder_pitch: 0.9591, l_shoulder_roll: 0.5298, l_elbow: 1.5908, r_shoulder_pitch: 1.7131, r_shoulder_roll: -0.2791, r_elbow: 1.9751, l_hip_yaw: -0.0977,
    l_hip_roll: 0.052, l_hip_pitch: 0.8123, l_knee: 0.5882, l_ankle_pitch: -0.1044, l_ankle_roll: 0.0067, r_hip_yaw: -0.0858, r_hip_roll: 0.1499, r_hip_pitch: 0.1473, r_knee: 0.6646, r_ankle_pitch: 0.6381,
    r_ankle_roll: -0.0918}
- beat: 15.375
  pose: {head_pan: -0.042, head_tilt: -0.1909, l_shoulder_pitch: 0.9528, l_shoulder_roll: 0.5343, l_elbow: 1.5943, r_shoulder_pitch: 1.6939, r_shoulder_roll: -0.2848, r_elbow: 1.975, l_hip_yaw: -0.0701,
    l_hip_roll: 0.0553, l_hip_pitch: 0.809, l_knee: 0.6016, l_ankle_pitch: -0.0917, l_ankle_roll: 0.0062, r_hip_yaw: -0.0585, r_hip_roll: 0.1537, r_hip_pitch: 0.1422, r_knee: 0.6542, r_ankle_pitch: 0.629,
    r_ankle_roll: -0.0928}
- beat: 15.5
  pose: {head_pan: -0.0415, head_tilt: -0.1962, l_shoulder_pitch: 0.936, l_shoulder_roll: 0.5352, l_elbow: 1.591, r_shoulder_pitch: 1.6812, r_shoulder_roll: -0.2889, r_elbow: 1.9743, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0555, l_hip_pitch: 0.8069, l_knee: 0.608, l_ankle_pitch: -0.0834, l_ankle_roll: 0.0068, r_hip_yaw: -0.0281, r_hip_roll: 0.1542, r_hip_pitch: 0.1455, r_knee: 0.6492, r_ankle_pitch: 0.6204,
    r_ankle_roll: -0.0925}
- beat: 15.625
  pose: {head_pan: -0.041, head_tilt: -0.1978, l_shoulder_pitch: 0.9156, l_shoulder_roll: 0.5321, l_elbow: 1.579, r_shoulder_pitch: 1.6695, r_shoulder_roll: -0.2942, r_elbow: 1.9725, l_hip_yaw: -0.0069,
    l_hip_roll: 0.05, l_hip_pitch: 0.8037, l_knee: 0.6078, l_ankle_pitch: -0.0786, l_ankle_roll: 0.0096, r_hip_yaw: 0.0048, r_hip_roll: 0.1488, r_hip_pitch: 0.1551, r_knee: 0.6499, r_ankle_pitch: 0.6133,
    r_ankle_roll: -0.09}
- beat: 15.75
  pose: {head_pan: -0.0419, head_tilt: -0.1973, l_shoulder_pitch: 0.8986, l_shoulder_roll: 0.5217, l_elbow: 1.5604, r_shoulder_pitch: 1.6503, r_shoulder_roll: -0.3067, r_elbow: 1.972, l_hip_yaw: 0.0263,
    l_hip_roll: 0.0393, l_hip_pitch: 0.799, l_knee: 0.6029, l_ankle_pitch: -0.0762, l_ankle_roll: 0.0143, r_hip_yaw: 0.0383, r_hip_roll: 0.138, r_hip_pitch: 0.168, r_knee: 0.655, r_ankle_pitch: 0.608, r_ankle_roll: -0.0852}
- beat: 15.875
  pose: {head_pan: -0.0435, head_tilt: -0.1959, l_shoulder_pitch: 0.8848, l_shoulder_roll: 0.5065, l_elbow: 1.5445, r_shoulder_pitch: 1.6254, r_shoulder_roll: -0.3256, r_elbow: 1.9727, l_hip_yaw: 0.0576,
    l_hip_roll: 0.0256, l_hip_pitch: 0.7931, l_knee: 0.5964, l_ankle_pitch: -0.0746, l_ankle_roll: 0.0201, r_hip_yaw: 0.0698, r_hip_roll: 0.1239, r_hip_pitch: 0.1811, r_knee: 0.6624, r_ankle_pitch: 0.6043,
    r_ankle_roll: -0.079}
- beat: 16
  pose: {head_pan: -0.0447, head_tilt: -0.194, l_shoulder_pitch: 0.8738, l_shoulder_roll: 0.4928, l_elbow: 1.5376, r_shoulder_pitch: 1.6043, r_shoulder_roll: -0.3435, r_elbow: 1.9722, l_hip_yaw: 0.082,
    l_hip_roll: 0.0123, l_hip_pitch: 0.7872, l_knee: 0.5903, l_ankle_pitch: -0.0734, l_ankle_roll: 0.0256, r_hip_yaw: 0.0942, r_hip_roll: 0.1101, r_hip_pitch: 0.1914, r_knee: 0.6698, r_ankle_pitch: 0.6026,
    r_ankle_roll: -0.0731}
