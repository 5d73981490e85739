# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_009_012
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 9-12, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0617, head_tilt: -0.2234, l_shoulder_pitch: 1.0784, l_shoulder_roll: 0.6481, l_elbow: 0.9797, r_shoulder_pitch: 1.7459, r_shoulder_roll: -0.2557, r_elbow: 2.0646, l_hip_yaw: 0.3311,
    l_hip_roll: -0.028, l_hip_pitch: 0.685, l_knee: 0.6325, l_ankle_pitch: 0.0552, l_ankle_roll: 0.0325, r_hip_yaw: 0.3394, r_hip_roll: 0.0494, r_hip_pitch: 0.2716, r_knee: 0.6645, r_ankle_pitch: 0.5006,
    r_ankle_roll: -0.0454}
- beat: 0.125
  pose: {head_pan: -0.0618, head_tilt: -0.2237, l_shoulder_pitch: 1.0744, l_shoulder_roll: 0.6534, l_elbow: 0.979, r_shoulder_pitch: 1.7481, r_shoulder_roll: -0.2568, r_elbow: 2.0661, l_hip_yaw: 0.3358,
    l_hip_roll: -0.0352, l_hip_pitch: 0.6826, l_knee: 0.6278, l_ankle_pitch: 0.0536, l_ankle_roll: 0.0348, r_hip_yaw: 0.3441, r_hip_roll: 0.0418, r_hip_pitch: 0.2757, r_knee: 0.669, r_ankle_pitch: 0.5017,
    r_ankle_roll: -0.0425}
- beat: 0.25
  pose: {head_pan: -0.0618, head_tilt: -0.2239, l_shoulder_pitch: 1.0659, l_shoulder_roll: 0.6609, l_elbow: 0.9765, r_shoulder_pitch: 1.7486, r_shoulder_roll: -0.2585, r_elbow: 2.0673, l_hip_yaw: 0.3389,
    l_hip_roll: -0.0454, l_hip_pitch: 0.6784, l_knee: 0.6213, l_ankle_pitch: 0.0514, l_ankle_roll: 0.0383, r_hip_yaw: 0.3473, r_hip_roll: 0.0311, r_hip_pitch: 0.2798, r_knee: 0.676, r_ankle_pitch: 0.5047,
    r_ankle_roll: -0.0387}
- beat: 0.375
  pose: {head_pan: -0.0614, head_tilt: -0.2237, l_shoulder_pitch: 1.0532, l_shoulder_roll: 0.6722, l_elbow: 0.9735, r_shoulder_pitch: 1.745, r_shoulder_roll: -0.2606, r_elbow: 2.0665, l_hip_yaw: 0.3387,
    l_hip_roll: -0.0574, l_hip_pitch: 0.673, l_knee: 0.614, l_ankle_pitch: 0.0489, l_ankle_roll: 0.0424, r_hip_yaw: 0.347, r_hip_roll: 0.0191, r_hip_pitch: 0.2827, r_knee: 0.6847, r_ankle_pitch: 0.5098,
    r_ankle_roll: -0.0347}
- beat: 0.5
  pose: {head_pan: -0.0605, head_tilt: -0.2241, l_shoulder_pitch: 1.0498, l_shoulder_roll: 0.6853, l_elbow: 0.9687, r_shoulder_pitch: 1.7424, r_shoulder_roll: -0.2626, r_elbow: 2.0635, l_hip_yaw: 0.3363,
    l_hip_roll: -0.0646, l_hip_pitch: 0.6684, l_knee: 0.6103, l_ankle_pitch: 0.048, l_ankle_roll: 0.0447, r_hip_yaw: 0.3444, r_hip_roll: 0.0122, r_hip_pitch: 0.2822, r_knee: 0.6905, r_ankle_pitch: 0.5141,
    r_ankle_roll: -0.0326}
- beat: 0.625
  pose: {head_pan: -0.0588, head_tilt: -0.225, l_shoulder_pitch: 1.0601, l_shoulder_roll: 0.6932, l_elbow: 0.964, r_shoulder_pitch: 1.7471, r_shoulder_roll: -0.2608, r_elbow: 2.0594, l_hip_yaw: 0.334, l_hip_roll: -0.0664,
    l_hip_pitch: 0.6637, l_knee: 0.6113, l_ankle_pitch: 0.05, l_ankle_roll: 0.0452, r_hip_yaw: 0.3419, r_hip_roll: 0.0108, r_hip_pitch: 0.277, r_knee: 0.6923, r_ankle_pitch: 0.5175, r_ankle_roll: -0.0323}
- beat: 0.75
  pose: {head_pan: -0.0575, head_tilt: -0.2254, l_shoulder_pitch: 1.0732, l_shoulder_roll: 0.6941, l_elbow: 0.9624, r_shoulder_pitch: 1.7491, r_shoulder_roll: -0.2579, r_elbow: 2.057, l_hip_yaw: 0.3325,
    l_hip_roll: -0.0658, l_hip_pitch: 0.6596, l_knee: 0.6141, l_ankle_pitch: 0.053, l_ankle_roll: 0.045, r_hip_yaw: 0.3402, r_hip_roll: 0.0116, r_hip_pitch: 0.2708, r_knee: 0.6923, r_ankle_pitch: 0.5197,
    r_ankle_roll: -0.0328}
- beat: 0.875
  pose: {head_pan: -0.0567, head_tilt: -0.2253, l_shoulder_pitch: 1.0809, l_shoulder_roll: 0.6935, l_elbow: 0.9627, r_shoulder_pitch: 1.7487, r_shoulder_roll: -0.2564, r_elbow: 2.0558, l_hip_yaw: 0.3318,
    l_hip_roll: -0.065, l_hip_pitch: 0.657, l_knee: 0.6162, l_ankle_pitch: 0.0552, l_ankle_roll: 0.0447, r_hip_yaw: 0.3392, r_hip_roll: 0.0126, r_hip_pitch: 0.2666, r_knee: 0.6919, r_ankle_pitch: 0.521,
    r_ankle_roll: -0.0332}
- beat: 1
  pose: {head_pan: -0.0561, head_tilt: -0.2251, l_shoulder_pitch: 1.0844, l_shoulder_roll: 0.6937, l_elbow: 0.9635, r_shoulder_pitch: 1.7484, r_shoulder_roll: -0.2557, r_elbow: 2.0552, l_hip_yaw: 0.3315,
    l_hip_roll: -0.0645, l_hip_pitch: 0.6555, l_knee: 0.6175, l_ankle_pitch: 0.0564, l_ankle_roll: 0.0446, r_hip_yaw: 0.3389, r_hip_roll: 0.0132, r_hip_pitch: 0.2642, r_knee: 0.6916, r_ankle_pitch: 0.5216,
    r_ankle_roll: -0.0334}
- beat: 1.125
  pose: {head_pan: -0.0555, head_tilt: -0.2248, l_shoulder_pitch: 1.0872, l_shoulder_roll: 0.6944, l_elbow: 0.9646, r_shoulder_pitch: 1.7481, r_shoulder_roll: -0.255, r_elbow: 2.0547, l_hip_yaw: 0.3314,
    l_hip_roll: -0.064, l_hip_pitch: 0.654, l_knee: 0.6188, l_ankle_pitch: 0.0577, l_ankle_roll: 0.0444, r_hip_yaw: 0.3387, r_hip_roll: 0.0137, r_hip_pitch: 0.2619, r_knee: 0.6913, r_ankle_pitch: 0.5223,
    r_ankle_roll: -0.0336}
- beat: 1.25
  pose: {head_pan: -0.0542, head_tilt: -0.2238, l_shoulder_pitch: 1.089, l_shoulder_roll: 0.6995, l_elbow: 0.9668, r_shoulder_pitch: 1.7495, r_shoulder_roll: -0.2534, r_elbow: 2.0541, l_hip_yaw: 0.3323,
    l_hip_roll: -0.0636, l_hip_pitch: 0.6518, l_knee: 0.6205, l_ankle_pitch: 0.0597, l_ankle_roll: 0.0441, r_hip_yaw: 0.3394, r_hip_roll: 0.014, r_hip_pitch: 0.2588, r_knee: 0.691, r_ankle_pitch: 0.5231,
    r_ankle_roll: -0.0338}
- beat: 1.375
  pose: {head_pan: -0.0516, head_tilt: -0.2215, l_shoulder_pitch: 1.0898, l_shoulder_roll: 0.7167, l_elbow: 0.9674, r_shoulder_pitch: 1.7567, r_shoulder_roll: -0.2492, r_elbow: 2.0544, l_hip_yaw: 0.3363,
    l_hip_roll: -0.0634, l_hip_pitch: 0.6488, l_knee: 0.6223, l_ankle_pitch: 0.0625, l_ankle_roll: 0.0436, r_hip_yaw: 0.3432, r_hip_roll: 0.0137, r_hip_pitch: 0.256, r_knee: 0.6907, r_ankle_pitch: 0.5235,
    r_ankle_roll: -0.0338}
- beat: 1.5
  pose: {head_pan: -0.0495, head_tilt: -0.219, l_shoulder_pitch: 1.1025, l_shoulder_roll: 0.7408, l_elbow: 0.9558, r_shoulder_pitch: 1.7689, r_shoulder_roll: -0.2438, r_elbow: 2.0564, l_hip_yaw: 0.3446,
    l_hip_roll: -0.0623, l_hip_pitch: 0.6465, l_knee: 0.6246, l_ankle_pitch: 0.0658, l_ankle_roll: 0.0425, r_hip_yaw: 0.3513, r_hip_roll: 0.0138, r_hip_pitch: 0.2547, r_knee: 0.6896, r_ankle_pitch: 0.5223,
    r_ankle_roll: -0.0339}
- beat: 1.625
  pose: {head_pan: -0.0495, head_tilt: -0.2182, l_shoulder_pitch: 1.121, l_shoulder_roll: 0.7467, l_elbow: 0.9459, r_shoulder_pitch: 1.77, r_shoulder_roll: -0.2421, r_elbow: 2.0564, l_hip_yaw: 0.3529, l_hip_roll: -0.0589,
    l_hip_pitch: 0.6455, l_knee: 0.6282, l_ankle_pitch: 0.0693, l_ankle_roll: 0.0409, r_hip_yaw: 0.3594, r_hip_roll: 0.0162, r_hip_pitch: 0.2532, r_knee: 0.6868, r_ankle_pitch: 0.52, r_ankle_roll: -0.0345}
- beat: 1.75
  pose: {head_pan: -0.05, head_tilt: -0.2179, l_shoulder_pitch: 1.1275, l_shoulder_roll: 0.7413, l_elbow: 0.9466, r_shoulder_pitch: 1.7658, r_shoulder_roll: -0.242, r_elbow: 2.054, l_hip_yaw: 0.358, l_hip_roll: -0.0554,
    l_hip_pitch: 0.6456, l_knee: 0.6313, l_ankle_pitch: 0.0716, l_ankle_roll: 0.0397, r_hip_yaw: 0.3644, r_hip_roll: 0.0191, r_hip_pitch: 0.252, r_knee: 0.684, r_ankle_pitch: 0.5178, r_ankle_roll: -0.0351}
- beat: 1.875
  pose: {head_pan: -0.0503, head_tilt: -0.218, l_shoulder_pitch: 1.1283, l_shoulder_roll: 0.7354, l_elbow: 0.9481, r_shoulder_pitch: 1.7645, r_shoulder_roll: -0.2422, r_elbow: 2.0523, l_hip_yaw: 0.3593,
    l_hip_roll: -0.0529, l_hip_pitch: 0.6464, l_knee: 0.633, l_ankle_pitch: 0.0726, l_ankle_roll: 0.0389, r_hip_yaw: 0.3657, r_hip_roll: 0.0214, r_hip_pitch: 0.2514, r_knee: 0.6822, r_ankle_pitch: 0.5166,
    r_ankle_roll: -0.0357}
- beat: 2
  pose: {head_pan: -0.0505, head_tilt: -0.2181, l_shoulder_pitch: 1.1285, l_shoulder_roll: 0.7312, l_elbow: 0.9486, r_shoulder_pitch: 1.7644, r_shoulder_roll: -0.2423, r_elbow: 2.0514, l_hip_yaw: 0.3588,
    l_hip_roll: -0.0513, l_hip_pitch: 0.6471, l_knee: 0.634, l_ankle_pitch: 0.0729, l_ankle_roll: 0.0384, r_hip_yaw: 0.3652, r_hip_roll: 0.0231, r_hip_pitch: 0.2508, r_knee: 0.6811, r_ankle_pitch: 0.516,
    r_ankle_roll: -0.0363}
- beat: 2.125
  pose: {head_pan: -0.0506, head_tilt: -0.2185, l_shoulder_pitch: 1.129, l_shoulder_roll: 0.7261, l_elbow: 0.9484, r_shoulder_pitch: 1.7649, r_shoulder_roll: -0.2426, r_elbow: 2.0508, l_hip_yaw: 0.3567,
    l_hip_roll: -0.0493, l_hip_pitch: 0.6483, l_knee: 0.6351, l_ankle_pitch: 0.0728, l_ankle_roll: 0.0378, r_hip_yaw: 0.3631, r_hip_roll: 0.0254, r_hip_pitch: 0.2501, r_knee: 0.6798, r_ankle_pitch: 0.5157,
    r_ankle_roll: -0.0371}
- beat: 2.25
  pose: {head_pan: -0.0508, head_tilt: -0.2195, l_shoulder_pitch: 1.1312, l_shoulder_roll: 0.7149, l_elbow: 0.9475, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.243, r_elbow: 2.0502, l_hip_yaw: 0.3486,
    l_hip_roll: -0.0451, l_hip_pitch: 0.6513, l_knee: 0.6368, l_ankle_pitch: 0.072, l_ankle_roll: 0.0367, r_hip_yaw: 0.3552, r_hip_roll: 0.0305, r_hip_pitch: 0.2481, r_knee: 0.6773, r_ankle_pitch: 0.5155,
    r_ankle_roll: -0.0392}
- beat: 2.375
  pose: {head_pan: -0.0506, head_tilt: -0.2222, l_shoulder_pitch: 1.1365, l_shoulder_roll: 0.6863, l_elbow: 0.9494, r_shoulder_pitch: 1.7648, r_shoulder_roll: -0.2413, r_elbow: 2.0492, l_hip_yaw: 0.317,
    l_hip_roll: -0.0357, l_hip_pitch: 0.6593, l_knee: 0.6397, l_ankle_pitch: 0.0673, l_ankle_roll: 0.0345, r_hip_yaw: 0.3239, r_hip_roll: 0.0435, r_hip_pitch: 0.2413, r_knee: 0.6728, r_ankle_pitch: 0.5183,
    r_ankle_roll: -0.0451}
- beat: 2.5
  pose: {head_pan: -0.0483, head_tilt: -0.2259, l_shoulder_pitch: 1.1388, l_shoulder_roll: 0.6394, l_elbow: 0.9652, r_shoulder_pitch: 1.7588, r_shoulder_roll: -0.23, r_elbow: 2.0439, l_hip_yaw: 0.2359,
    l_hip_roll: -0.0207, l_hip_pitch: 0.6751, l_knee: 0.6408, l_ankle_pitch: 0.0531, l_ankle_roll: 0.031, r_hip_yaw: 0.2435, r_hip_roll: 0.0662, r_hip_pitch: 0.2255, r_knee: 0.6678, r_ankle_pitch: 0.5298,
    r_ankle_roll: -0.0563}
- beat: 2.625
  pose: {head_pan: -0.0439, head_tilt: -0.2285, l_shoulder_pitch: 1.1287, l_shoulder_roll: 0.6079, l_elbow: 0.9835, r_shoulder_pitch: 1.7468, r_shoulder_roll: -0.2125, r_elbow: 2.0386, l_hip_yaw: 0.1064,
    l_hip_roll: -0.0059, l_hip_pitch: 0.6968, l_knee: 0.6338, l_ankle_pitch: 0.0262, l_ankle_roll: 0.0262, r_hip_yaw: 0.1149, r_hip_roll: 0.0887, r_hip_pitch: 0.2044, r_knee: 0.6682, r_ankle_pitch: 0.5533,
    r_ankle_roll: -0.0688}
- beat: 2.75
  pose: {head_pan: -0.0407, head_tilt: -0.2297, l_shoulder_pitch: 1.1112, l_shoulder_roll: 0.6023, l_elbow: 0.9886, r_shoulder_pitch: 1.7347, r_shoulder_roll: -0.2072, r_elbow: 2.0385, l_hip_yaw: -0.0148,
    l_hip_roll: 0.0041, l_hip_pitch: 0.7151, l_knee: 0.6223, l_ankle_pitch: -0.0012, l_ankle_roll: 0.0213, r_hip_yaw: -0.0059, r_hip_roll: 0.1012, r_hip_pitch: 0.1871, r_knee: 0.6736, r_ankle_pitch: 0.5785,
    r_ankle_roll: -0.0763}
- beat: 2.875
  pose: {head_pan: -0.0394, head_tilt: -0.2297, l_shoulder_pitch: 1.0957, l_shoulder_roll: 0.6089, l_elbow: 0.9913, r_shoulder_pitch: 1.7277, r_shoulder_roll: -0.2121, r_elbow: 2.0405, l_hip_yaw: -0.0911,
    l_hip_roll: 0.0094, l_hip_pitch: 0.7254, l_knee: 0.6136, l_ankle_pitch: -0.0187, l_ankle_roll: 0.0177, r_hip_yaw: -0.0821, r_hip_roll: 0.1056, r_hip_pitch: 0.1764, r_knee: 0.6786, r_ankle_pitch: 0.5958,
    r_ankle_roll: -0.0789}
- beat: 3
  pose: {head_pan: -0.0389, head_tilt: -0.2293, l_shoulder_pitch: 1.0854, l_shoulder_roll: 0.6157, l_elbow: 0.9939, r_shoulder_pitch: 1.7242, r_shoulder_roll: -0.2172, r_elbow: 2.042, l_hip_yaw: -0.1337,
    l_hip_roll: 0.0123, l_hip_pitch: 0.7307, l_knee: 0.6085, l_ankle_pitch: -0.0283, l_ankle_roll: 0.0155, r_hip_yaw: -0.1248, r_hip_roll: 0.1072, r_hip_pitch: 0.1703, r_knee: 0.6815, r_ankle_pitch: 0.6057,
    r_ankle_roll: -0.0798}
- beat: 3.125
  pose: {head_pan: -0.0386, head_tilt: -0.2288, l_shoulder_pitch: 1.0743, l_shoulder_roll: 0.624, l_elbow: 0.9974, r_shoulder_pitch: 1.7215, r_shoulder_roll: -0.2235, r_elbow: 2.0436, l_hip_yaw: -0.1719,
    l_hip_roll: 0.0145, l_hip_pitch: 0.735, l_knee: 0.6039, l_ankle_pitch: -0.0367, l_ankle_roll: 0.0135, r_hip_yaw: -0.163, r_hip_roll: 0.1076, r_hip_pitch: 0.1643, r_knee: 0.6843, r_ankle_pitch: 0.6149,
    r_ankle_roll: -0.0801}
- beat: 3.25
  pose: {head_pan: -0.0385, head_tilt: -0.2278, l_shoulder_pitch: 1.0557, l_shoulder_roll: 0.6381, l_elbow: 1.0037, r_shoulder_pitch: 1.7186, r_shoulder_roll: -0.2341, r_elbow: 2.0459, l_hip_yaw: -0.2277,
    l_hip_roll: 0.017, l_hip_pitch: 0.7403, l_knee: 0.5975, l_ankle_pitch: -0.0483, l_ankle_roll: 0.0106, r_hip_yaw: -0.2192, r_hip_roll: 0.1068, r_hip_pitch: 0.1547, r_knee: 0.6884, r_ankle_pitch: 0.6287,
    r_ankle_roll: -0.0797}
- beat: 3.375
  pose: {head_pan: -0.0385, head_tilt: -0.2272, l_shoulder_pitch: 1.033, l_shoulder_roll: 0.6524, l_elbow: 1.0124, r_shoulder_pitch: 1.718, r_shoulder_roll: -0.2451, r_elbow: 2.0467, l_hip_yaw: -0.2878,
    l_hip_roll: 0.0174, l_hip_pitch: 0.7431, l_knee: 0.5928, l_ankle_pitch: -0.0582, l_ankle_roll: 0.0079, r_hip_yaw: -0.2799, r_hip_roll: 0.1025, r_hip_pitch: 0.1399, r_knee: 0.692, r_ankle_pitch: 0.6446,
    r_ankle_roll: -0.0775}
- beat: 3.5
  pose: {head_pan: -0.0387, head_tilt: -0.2278, l_shoulder_pitch: 1.0254, l_shoulder_roll: 0.6522, l_elbow: 1.0254, r_shoulder_pitch: 1.7189, r_shoulder_roll: -0.2457, r_elbow: 2.043, l_hip_yaw: -0.3209,
    l_hip_roll: 0.0155, l_hip_pitch: 0.7403, l_knee: 0.597, l_ankle_pitch: -0.0578, l_ankle_roll: 0.0072, r_hip_yaw: -0.3138, r_hip_roll: 0.0975, r_hip_pitch: 0.1222, r_knee: 0.6903, r_ankle_pitch: 0.6539,
    r_ankle_roll: -0.0751}
- beat: 3.625
  pose: {head_pan: -0.0386, head_tilt: -0.2283, l_shoulder_pitch: 1.0272, l_shoulder_roll: 0.6419, l_elbow: 1.0462, r_shoulder_pitch: 1.7195, r_shoulder_roll: -0.2422, r_elbow: 2.0429, l_hip_yaw: -0.3171,
    l_hip_roll: 0.0108, l_hip_pitch: 0.7344, l_knee: 0.6036, l_ankle_pitch: -0.0512, l_ankle_roll: 0.0093, r_hip_yaw: -0.3105, r_hip_roll: 0.0933, r_hip_pitch: 0.1127, r_knee: 0.6873, r_ankle_pitch: 0.6545,
    r_ankle_roll: -0.0735}
- beat: 3.75
  pose: {head_pan: -0.0391, head_tilt: -0.23, l_shoulder_pitch: 1.0259, l_shoulder_roll: 0.6391, l_elbow: 1.0557, r_shoulder_pitch: 1.7182, r_shoulder_roll: -0.2461, r_elbow: 2.0484, l_hip_yaw: -0.2952,
    l_hip_roll: 0.0048, l_hip_pitch: 0.7284, l_knee: 0.6079, l_ankle_pitch: -0.0441, l_ankle_roll: 0.0126, r_hip_yaw: -0.2887, r_hip_roll: 0.0896, r_hip_pitch: 0.1116, r_knee: 0.6861, r_ankle_pitch: 0.6511,
    r_ankle_roll: -0.0724}
- beat: 3.875
  pose: {head_pan: -0.0398, head_tilt: -0.2311, l_shoulder_pitch: 1.0254, l_shoulder_roll: 0.6409, l_elbow: 1.0553, r_shoulder_pitch: 1.7175, r_shoulder_roll: -0.2515, r_elbow: 2.0521, l_hip_yaw: -0.2766,
    l_hip_roll: 0.001, l_hip_pitch: 0.7242, l_knee: 0.611, l_ankle_pitch: -0.0386, l_ankle_roll: 0.0149, r_hip_yaw: -0.2701, r_hip_roll: 0.0877, r_hip_pitch: 0.112, r_knee: 0.685, r_ankle_pitch: 0.6478,
    r_ankle_roll: -0.072}
- beat: 4
  pose: {head_pan: -0.0403, head_tilt: -0.2314, l_shoulder_pitch: 1.0251, l_shoulder_roll: 0.643, l_elbow: 1.0538, r_shoulder_pitch: 1.7177, r_shoulder_roll: -0.2551, r_elbow: 2.0534, l_hip_yaw: -0.2645,
    l_hip_roll: -0.0009, l_hip_pitch: 0.7217, l_knee: 0.613, l_ankle_pitch: -0.0352, l_ankle_roll: 0.0162, r_hip_yaw: -0.258, r_hip_roll: 0.087, r_hip_pitch: 0.1125, r_knee: 0.6843, r_ankle_pitch: 0.6455,
    r_ankle_roll: -0.0719}
- beat: 4.125
  pose: {head_pan: -0.0409, head_tilt: -0.2314, l_shoulder_pitch: 1.0246, l_shoulder_roll: 0.6452, l_elbow: 1.0526, r_shoulder_pitch: 1.7183, r_shoulder_roll: -0.2585, r_elbow: 2.054, l_hip_yaw: -0.2522,
    l_hip_roll: -0.0027, l_hip_pitch: 0.7194, l_knee: 0.6148, l_ankle_pitch: -0.0319, l_ankle_roll: 0.0173, r_hip_yaw: -0.2457, r_hip_roll: 0.0863, r_hip_pitch: 0.1133, r_knee: 0.6835, r_ankle_pitch: 0.6432,
    r_ankle_roll: -0.0719}
- beat: 4.25
  pose: {head_pan: -0.0417, head_tilt: -0.2308, l_shoulder_pitch: 1.0231, l_shoulder_roll: 0.6494, l_elbow: 1.0518, r_shoulder_pitch: 1.7204, r_shoulder_roll: -0.2632, r_elbow: 2.0531, l_hip_yaw: -0.2315,
    l_hip_roll: -0.0052, l_hip_pitch: 0.7159, l_knee: 0.6175, l_ankle_pitch: -0.0267, l_ankle_roll: 0.0191, r_hip_yaw: -0.225, r_hip_roll: 0.0855, r_hip_pitch: 0.1153, r_knee: 0.6825, r_ankle_pitch: 0.639,
    r_ankle_roll: -0.0718}
- beat: 4.375
  pose: {head_pan: -0.0427, head_tilt: -0.2289, l_shoulder_pitch: 1.0197, l_shoulder_roll: 0.6559, l_elbow: 1.0541, r_shoulder_pitch: 1.7244, r_shoulder_roll: -0.268, r_elbow: 2.0492, l_hip_yaw: -0.2008,
    l_hip_roll: -0.0084, l_hip_pitch: 0.7116, l_knee: 0.6198, l_ankle_pitch: -0.0204, l_ankle_roll: 0.0215, r_hip_yaw: -0.1941, r_hip_roll: 0.0847, r_hip_pitch: 0.1207, r_knee: 0.6817, r_ankle_pitch: 0.6327,
    r_ankle_roll: -0.0718}
- beat: 4.5
  pose: {head_pan: -0.0432, head_tilt: -0.2274, l_shoulder_pitch: 1.0155, l_shoulder_roll: 0.6609, l_elbow: 1.0587, r_shoulder_pitch: 1.7266, r_shoulder_roll: -0.2718, r_elbow: 2.0462, l_hip_yaw: -0.1684,
    l_hip_roll: -0.0119, l_hip_pitch: 0.7083, l_knee: 0.6193, l_ankle_pitch: -0.016, l_ankle_roll: 0.0239, r_hip_yaw: -0.1614, r_hip_roll: 0.0832, r_hip_pitch: 0.1301, r_knee: 0.6828, r_ankle_pitch: 0.626,
    r_ankle_roll: -0.0714}
- beat: 4.625
  pose: {head_pan: -0.0434, head_tilt: -0.2266, l_shoulder_pitch: 1.0136, l_shoulder_roll: 0.6595, l_elbow: 1.0629, r_shoulder_pitch: 1.7279, r_shoulder_roll: -0.2745, r_elbow: 2.0491, l_hip_yaw: -0.1445,
    l_hip_roll: -0.0154, l_hip_pitch: 0.7069, l_knee: 0.6161, l_ankle_pitch: -0.0149, l_ankle_roll: 0.026, r_hip_yaw: -0.1372, r_hip_roll: 0.081, r_hip_pitch: 0.1405, r_knee: 0.6855, r_ankle_pitch: 0.6211,
    r_ankle_roll: -0.0706}
- beat: 4.75
  pose: {head_pan: -0.0436, head_tilt: -0.2251, l_shoulder_pitch: 1.0158, l_shoulder_roll: 0.657, l_elbow: 1.0658, r_shoulder_pitch: 1.7311, r_shoulder_roll: -0.2756, r_elbow: 2.0534, l_hip_yaw: -0.1294,
    l_hip_roll: -0.0177, l_hip_pitch: 0.7072, l_knee: 0.6119, l_ankle_pitch: -0.0161, l_ankle_roll: 0.0274, r_hip_yaw: -0.1217, r_hip_roll: 0.0793, r_hip_pitch: 0.1501, r_knee: 0.6884, r_ankle_pitch: 0.6178,
    r_ankle_roll: -0.07}
- beat: 4.875
  pose: {head_pan: -0.0436, head_tilt: -0.2236, l_shoulder_pitch: 1.0193, l_shoulder_roll: 0.6576, l_elbow: 1.0669, r_shoulder_pitch: 1.734, r_shoulder_roll: -0.276, r_elbow: 2.0559, l_hip_yaw: -0.1194,
    l_hip_roll: -0.0189, l_hip_pitch: 0.7078, l_knee: 0.6091, l_ankle_pitch: -0.017, l_ankle_roll: 0.0281, r_hip_yaw: -0.1114, r_hip_roll: 0.0785, r_hip_pitch: 0.1567, r_knee: 0.6902, r_ankle_pitch: 0.6154,
    r_ankle_roll: -0.0697}
- beat: 5
  pose: {head_pan: -0.0438, head_tilt: -0.2224, l_shoulder_pitch: 1.0223, l_shoulder_roll: 0.6595, l_elbow: 1.0674, r_shoulder_pitch: 1.7359, r_shoulder_roll: -0.2762, r_elbow: 2.0572, l_hip_yaw: -0.1127,
    l_hip_roll: -0.0194, l_hip_pitch: 0.7082, l_knee: 0.6076, l_ankle_pitch: -0.0173, l_ankle_roll: 0.0284, r_hip_yaw: -0.1046, r_hip_roll: 0.0783, r_hip_pitch: 0.1608, r_knee: 0.691, r_ankle_pitch: 0.6137,
    r_ankle_roll: -0.0696}
- beat: 5.125
  pose: {head_pan: -0.044, head_tilt: -0.2212, l_shoulder_pitch: 1.0257, l_shoulder_roll: 0.6622, l_elbow: 1.068, r_shoulder_pitch: 1.7378, r_shoulder_roll: -0.2765, r_elbow: 2.0585, l_hip_yaw: -0.1056,
    l_hip_roll: -0.0197, l_hip_pitch: 0.7087, l_knee: 0.6063, l_ankle_pitch: -0.0175, l_ankle_roll: 0.0287, r_hip_yaw: -0.0972, r_hip_roll: 0.0781, r_hip_pitch: 0.165, r_knee: 0.6916, r_ankle_pitch: 0.6118,
    r_ankle_roll: -0.0695}
- beat: 5.25
  pose: {head_pan: -0.0448, head_tilt: -0.2192, l_shoulder_pitch: 1.0324, l_shoulder_roll: 0.6681, l_elbow: 1.0692, r_shoulder_pitch: 1.7403, r_shoulder_roll: -0.2777, r_elbow: 2.061, l_hip_yaw: -0.092,
    l_hip_roll: -0.0195, l_hip_pitch: 0.7096, l_knee: 0.6049, l_ankle_pitch: -0.0171, l_ankle_roll: 0.0289, r_hip_yaw: -0.0834, r_hip_roll: 0.0787, r_hip_pitch: 0.1718, r_knee: 0.6918, r_ankle_pitch: 0.6078,
    r_ankle_roll: -0.0697}
- beat: 5.375
  pose: {head_pan: -0.0467, head_tilt: -0.2168, l_shoulder_pitch: 1.0424, l_shoulder_roll: 0.6764, l_elbow: 1.0715, r_shoulder_pitch: 1.7417, r_shoulder_roll: -0.2812, r_elbow: 2.0643, l_hip_yaw: -0.0693,
    l_hip_roll: -0.0179, l_hip_pitch: 0.7109, l_knee: 0.6048, l_ankle_pitch: -0.0152, l_ankle_roll: 0.0288, r_hip_yaw: -0.0603, r_hip_roll: 0.0807, r_hip_pitch: 0.1808, r_knee: 0.6904, r_ankle_pitch: 0.6008,
    r_ankle_roll: -0.0703}
- beat: 5.5
  pose: {head_pan: -0.0481, head_tilt: -0.2147, l_shoulder_pitch: 1.0453, l_shoulder_roll: 0.6797, l_elbow: 1.0751, r_shoulder_pitch: 1.7403, r_shoulder_roll: -0.2843, r_elbow: 2.0635, l_hip_yaw: -0.0448,
    l_hip_roll: -0.018, l_hip_pitch: 0.7094, l_knee: 0.6067, l_ankle_pitch: -0.0107, l_ankle_roll: 0.0294, r_hip_yaw: -0.0356, r_hip_roll: 0.081, r_hip_pitch: 0.1865, r_knee: 0.6885, r_ankle_pitch: 0.5943,
    r_ankle_roll: -0.0701}
- beat: 5.625
  pose: {head_pan: -0.0485, head_tilt: -0.2114, l_shoulder_pitch: 1.0384, l_shoulder_roll: 0.6766, l_elbow: 1.0789, r_shoulder_pitch: 1.7365, r_shoulder_roll: -0.2837, r_elbow: 2.0595, l_hip_yaw: -0.029,
    l_hip_roll: -0.0228, l_hip_pitch: 0.705, l_knee: 0.6071, l_ankle_pitch: -0.0072, l_ankle_roll: 0.0314, r_hip_yaw: -0.0199, r_hip_roll: 0.0764, r_hip_pitch: 0.1885, r_knee: 0.69, r_ankle_pitch: 0.5925,
    r_ankle_roll: -0.0682}
- beat: 5.75
  pose: {head_pan: -0.0485, head_tilt: -0.2086, l_shoulder_pitch: 1.0315, l_shoulder_roll: 0.6718, l_elbow: 1.08, r_shoulder_pitch: 1.7292, r_shoulder_roll: -0.2823, r_elbow: 2.0565, l_hip_yaw: -0.0233,
    l_hip_roll: -0.0279, l_hip_pitch: 0.702, l_knee: 0.6051, l_ankle_pitch: -0.0067, l_ankle_roll: 0.0334, r_hip_yaw: -0.0144, r_hip_roll: 0.0715, r_hip_pitch: 0.1901, r_knee: 0.6931, r_ankle_pitch: 0.5933,
    r_ankle_roll: -0.0663}
- beat: 5.875
  pose: {head_pan: -0.0481, head_tilt: -0.2074, l_shoulder_pitch: 1.0257, l_shoulder_roll: 0.6696, l_elbow: 1.0796, r_shoulder_pitch: 1.725, r_shoulder_roll: -0.2812, r_elbow: 2.0549, l_hip_yaw: -0.0226,
    l_hip_roll: -0.0313, l_hip_pitch: 0.7005, l_knee: 0.6031, l_ankle_pitch: -0.0074, l_ankle_roll: 0.0347, r_hip_yaw: -0.0136, r_hip_roll: 0.068, r_hip_pitch: 0.1913, r_knee: 0.6958, r_ankle_pitch: 0.5946,
    r_ankle_roll: -0.065}
- beat: 6
  pose: {head_pan: -0.0477, head_tilt: -0.2068, l_shoulder_pitch: 1.022, l_shoulder_roll: 0.6692, l_elbow: 1.0791, r_shoulder_pitch: 1.7234, r_shoulder_roll: -0.2803, r_elbow: 2.0538, l_hip_yaw: -0.0227,
    l_hip_roll: -0.0333, l_hip_pitch: 0.6998, l_knee: 0.6017, l_ankle_pitch: -0.0081, l_ankle_roll: 0.0354, r_hip_yaw: -0.0137, r_hip_roll: 0.066, r_hip_pitch: 0.1921, r_knee: 0.6975, r_ankle_pitch: 0.5955,
    r_ankle_roll: -0.0643}
- beat: 6.125
  pose: {head_pan: -0.0473, head_tilt: -0.2062, l_shoulder_pitch: 1.0184, l_shoulder_roll: 0.6697, l_elbow: 1.0785, r_shoulder_pitch: 1.7228, r_shoulder_roll: -0.2793, r_elbow: 2.0528, l_hip_yaw: -0.023,
    l_hip_roll: -0.0352, l_hip_pitch: 0.6993, l_knee: 0.6001, l_ankle_pitch: -0.0089, l_ankle_roll: 0.036, r_hip_yaw: -0.0141, r_hip_roll: 0.0642, r_hip_pitch: 0.1932, r_knee: 0.6991, r_ankle_pitch: 0.5963,
    r_ankle_roll: -0.0637}
- beat: 6.25
  pose: {head_pan: -0.0467, head_tilt: -0.2051, l_shoulder_pitch: 1.0144, l_shoulder_roll: 0.6728, l_elbow: 1.0771, r_shoulder_pitch: 1.7233, r_shoulder_roll: -0.2774, r_elbow: 2.0507, l_hip_yaw: -0.0235,
    l_hip_roll: -0.037, l_hip_pitch: 0.6997, l_knee: 0.5976, l_ankle_pitch: -0.0106, l_ankle_roll: 0.0366, r_hip_yaw: -0.0144, r_hip_roll: 0.0623, r_hip_pitch: 0.1958, r_knee: 0.7013, r_ankle_pitch: 0.597,
    r_ankle_roll: -0.0631}
- beat: 6.375
  pose: {head_pan: -0.0466, head_tilt: -0.2035, l_shoulder_pitch: 1.0162, l_shoulder_roll: 0.6817, l_elbow: 1.0721, r_shoulder_pitch: 1.7256, r_shoulder_roll: -0.2741, r_elbow: 2.0466, l_hip_yaw: -0.0227,
    l_hip_roll: -0.0361, l_hip_pitch: 0.7023, l_knee: 0.5952, l_ankle_pitch: -0.013, l_ankle_roll: 0.0361, r_hip_yaw: -0.0133, r_hip_roll: 0.0632, r_hip_pitch: 0.2004, r_knee: 0.7021, r_ankle_pitch: 0.5959,
    r_ankle_roll: -0.0636}
- beat: 6.5
  pose: {head_pan: -0.0475, head_tilt: -0.2034, l_shoulder_pitch: 1.027, l_shoulder_roll: 0.6925, l_elbow: 1.0633, r_shoulder_pitch: 1.728, r_shoulder_roll: -0.2707, r_elbow: 2.0414, l_hip_yaw: -0.0189,
    l_hip_roll: -0.0303, l_hip_pitch: 0.7063, l_knee: 0.5964, l_ankle_pitch: -0.0133, l_ankle_roll: 0.0339, r_hip_yaw: -0.0093, r_hip_roll: 0.0689, r_hip_pitch: 0.2036, r_knee: 0.6987, r_ankle_pitch: 0.592,
    r_ankle_roll: -0.0658}
- beat: 6.625
  pose: {head_pan: -0.0485, head_tilt: -0.2042, l_shoulder_pitch: 1.0324, l_shoulder_roll: 0.6977, l_elbow: 1.0623, r_shoulder_pitch: 1.7287, r_shoulder_roll: -0.2697, r_elbow: 2.042, l_hip_yaw: -0.0135,
    l_hip_roll: -0.0238, l_hip_pitch: 0.7092, l_knee: 0.6, l_ankle_pitch: -0.0114, l_ankle_roll: 0.0316, r_hip_yaw: -0.0037, r_hip_roll: 0.0753, r_hip_pitch: 0.204, r_knee: 0.6936, r_ankle_pitch: 0.5876,
    r_ankle_roll: -0.0681}
- beat: 6.75
  pose: {head_pan: -0.0493, head_tilt: -0.204, l_shoulder_pitch: 1.0313, l_shoulder_roll: 0.6989, l_elbow: 1.0657, r_shoulder_pitch: 1.729, r_shoulder_roll: -0.2707, r_elbow: 2.0466, l_hip_yaw: -0.0084,
    l_hip_roll: -0.02, l_hip_pitch: 0.7108, l_knee: 0.6025, l_ankle_pitch: -0.0098, l_ankle_roll: 0.0303, r_hip_yaw: 0.0014, r_hip_roll: 0.0791, r_hip_pitch: 0.2044, r_knee: 0.6901, r_ankle_pitch: 0.5845,
    r_ankle_roll: -0.0693}
- beat: 6.875
  pose: {head_pan: -0.0498, head_tilt: -0.2032, l_shoulder_pitch: 1.0299, l_shoulder_roll: 0.6983, l_elbow: 1.0673, r_shoulder_pitch: 1.7298, r_shoulder_roll: -0.2724, r_elbow: 2.0504, l_hip_yaw: -0.0052,
    l_hip_roll: -0.0185, l_hip_pitch: 0.7114, l_knee: 0.6036, l_ankle_pitch: -0.0089, l_ankle_roll: 0.0298, r_hip_yaw: 0.0047, r_hip_roll: 0.0806, r_hip_pitch: 0.2048, r_knee: 0.6886, r_ankle_pitch: 0.5829,
    r_ankle_roll: -0.0698}
- beat: 7
  pose: {head_pan: -0.0501, head_tilt: -0.2025, l_shoulder_pitch: 1.0291, l_shoulder_roll: 0.6976, l_elbow: 1.0678, r_shoulder_pitch: 1.7306, r_shoulder_roll: -0.2737, r_elbow: 2.0526, l_hip_yaw: -0.0033,
    l_hip_roll: -0.0179, l_hip_pitch: 0.7116, l_knee: 0.6042, l_ankle_pitch: -0.0084, l_ankle_roll: 0.0296, r_hip_yaw: 0.0065, r_hip_roll: 0.0812, r_hip_pitch: 0.2051, r_knee: 0.6879, r_ankle_pitch: 0.5821,
    r_ankle_roll: -0.0699}
- beat: 7.125
  pose: {head_pan: -0.0503, head_tilt: -0.2017, l_shoulder_pitch: 1.0287, l_shoulder_roll: 0.6964, l_elbow: 1.0678, r_shoulder_pitch: 1.7319, r_shoulder_roll: -0.2754, r_elbow: 2.0544, l_hip_yaw: -0.0017,
    l_hip_roll: -0.0177, l_hip_pitch: 0.7116, l_knee: 0.6045, l_ankle_pitch: -0.008, l_ankle_roll: 0.0296, r_hip_yaw: 0.0081, r_hip_roll: 0.0814, r_hip_pitch: 0.2053, r_knee: 0.6876, r_ankle_pitch: 0.5816,
    r_ankle_roll: -0.0699}
- beat: 7.25
  pose: {head_pan: -0.0507, head_tilt: -0.2001, l_shoulder_pitch: 1.0281, l_shoulder_roll: 0.6939, l_elbow: 1.0677, r_shoulder_pitch: 1.7342, r_shoulder_roll: -0.2783, r_elbow: 2.0567, l_hip_yaw: 0.0005,
    l_hip_roll: -0.0181, l_hip_pitch: 0.7111, l_knee: 0.6048, l_ankle_pitch: -0.0074, l_ankle_roll: 0.0299, r_hip_yaw: 0.0104, r_hip_roll: 0.0809, r_hip_pitch: 0.2055, r_knee: 0.6875, r_ankle_pitch: 0.5812,
    r_ankle_roll: -0.0697}
- beat: 7.375
  pose: {head_pan: -0.0511, head_tilt: -0.1978, l_shoulder_pitch: 1.0263, l_shoulder_roll: 0.6901, l_elbow: 1.0675, r_shoulder_pitch: 1.7362, r_shoulder_roll: -0.282, r_elbow: 2.0567, l_hip_yaw: 0.0028,
    l_hip_roll: -0.0205, l_hip_pitch: 0.7088, l_knee: 0.6052, l_ankle_pitch: -0.006, l_ankle_roll: 0.0309, r_hip_yaw: 0.0125, r_hip_roll: 0.0786, r_hip_pitch: 0.2041, r_knee: 0.6883, r_ankle_pitch: 0.5819,
    r_ankle_roll: -0.0687}
- beat: 7.5
  pose: {head_pan: -0.0512, head_tilt: -0.1972, l_shoulder_pitch: 1.022, l_shoulder_roll: 0.689, l_elbow: 1.0658, r_shoulder_pitch: 1.7344, r_shoulder_roll: -0.2853, r_elbow: 2.0525, l_hip_yaw: 0.0038,
    l_hip_roll: -0.0245, l_hip_pitch: 0.7019, l_knee: 0.6094, l_ankle_pitch: -0.0008, l_ankle_roll: 0.0324, r_hip_yaw: 0.0129, r_hip_roll: 0.0747, r_hip_pitch: 0.1954, r_knee: 0.6883, r_ankle_pitch: 0.5848,
    r_ankle_roll: -0.0672}
- beat: 7.625
  pose: {head_pan: -0.0515, head_tilt: -0.1993, l_shoulder_pitch: 1.0165, l_shoulder_roll: 0.6912, l_elbow: 1.061, r_shoulder_pitch: 1.7306, r_shoulder_roll: -0.2891, r_elbow: 2.0477, l_hip_yaw: 0.0032,
    l_hip_roll: -0.0271, l_hip_pitch: 0.6897, l_knee: 0.6223, l_ankle_pitch: 0.0118, l_ankle_roll: 0.0333, r_hip_yaw: 0.0111, r_hip_roll: 0.0723, r_hip_pitch: 0.1739, r_knee: 0.6839, r_ankle_pitch: 0.5894,
    r_ankle_roll: -0.0664}
- beat: 7.75
  pose: {head_pan: -0.0514, head_tilt: -0.202, l_shoulder_pitch: 1.01, l_shoulder_roll: 0.6929, l_elbow: 1.0586, r_shoulder_pitch: 1.7257, r_shoulder_roll: -0.2916, r_elbow: 2.0446, l_hip_yaw: 0.0019, l_hip_roll: -0.0276,
    l_hip_pitch: 0.6782, l_knee: 0.637, l_ankle_pitch: 0.0251, l_ankle_roll: 0.0335, r_hip_yaw: 0.0086, r_hip_roll: 0.0719, r_hip_pitch: 0.151, r_knee: 0.6781, r_ankle_pitch: 0.5935, r_ankle_roll: -0.0663}
- beat: 7.875
  pose: {head_pan: -0.0511, head_tilt: -0.2037, l_shoulder_pitch: 1.0048, l_shoulder_roll: 0.6937, l_elbow: 1.0587, r_shoulder_pitch: 1.7215, r_shoulder_roll: -0.2927, r_elbow: 2.0432, l_hip_yaw: 0.0012,
    l_hip_roll: -0.0274, l_hip_pitch: 0.6715, l_knee: 0.6462, l_ankle_pitch: 0.0333, l_ankle_roll: 0.0334, r_hip_yaw: 0.0071, r_hip_roll: 0.0722, r_hip_pitch: 0.1372, r_knee: 0.6743, r_ankle_pitch: 0.5959,
    r_ankle_roll: -0.0664}
- beat: 8
  pose: {head_pan: -0.051, head_tilt: -0.2046, l_shoulder_pitch: 1.0019, l_shoulder_roll: 0.6939, l_elbow: 1.0592, r_shoulder_pitch: 1.7189, r_shoulder_roll: -0.2936, r_elbow: 2.0428, l_hip_yaw: 0.0009,
    l_hip_roll: -0.027, l_hip_pitch: 0.6682, l_knee: 0.6512, l_ankle_pitch: 0.0377, l_ankle_roll: 0.0332, r_hip_yaw: 0.0063, r_hip_roll: 0.0727, r_hip_pitch: 0.13, r_knee: 0.6722, r_ankle_pitch: 0.597,
    r_ankle_roll: -0.0666}
- beat: 8.125
  pose: {head_pan: -0.0508, head_tilt: -0.2054, l_shoulder_pitch: 0.9992, l_shoulder_roll: 0.6939, l_elbow: 1.06, r_shoulder_pitch: 1.7169, r_shoulder_roll: -0.2947, r_elbow: 2.043, l_hip_yaw: 0.0005, l_hip_roll: -0.0265,
    l_hip_pitch: 0.6654, l_knee: 0.6557, l_ankle_pitch: 0.0415, l_ankle_roll: 0.0331, r_hip_yaw: 0.0056, r_hip_roll: 0.0732, r_hip_pitch: 0.1237, r_knee: 0.6703, r_ankle_pitch: 0.5979, r_ankle_roll: -0.0668}
- beat: 8.25
  pose: {head_pan: -0.0507, head_tilt: -0.2063, l_shoulder_pitch: 0.9959, l_shoulder_roll: 0.6935, l_elbow: 1.0618, r_shoulder_pitch: 1.7149, r_shoulder_roll: -0.2975, r_elbow: 2.0445, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0254, l_hip_pitch: 0.662, l_knee: 0.6619, l_ankle_pitch: 0.0466, l_ankle_roll: 0.0327, r_hip_yaw: 0.0046, r_hip_roll: 0.0744, r_hip_pitch: 0.1154, r_knee: 0.6674, r_ankle_pitch: 0.5989,
    r_ankle_roll: -0.0671}
- beat: 8.375
  pose: {head_pan: -0.0504, head_tilt: -0.2065, l_shoulder_pitch: 0.9945, l_shoulder_roll: 0.693, l_elbow: 1.0652, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.3032, r_elbow: 2.0489, l_hip_yaw: -0.0013,
    l_hip_roll: -0.0236, l_hip_pitch: 0.6602, l_knee: 0.6672, l_ankle_pitch: 0.0506, l_ankle_roll: 0.0321, r_hip_yaw: 0.003, r_hip_roll: 0.0762, r_hip_pitch: 0.1088, r_knee: 0.6646, r_ankle_pitch: 0.5995,
    r_ankle_roll: -0.0677}
- beat: 8.5
  pose: {head_pan: -0.0496, head_tilt: -0.2043, l_shoulder_pitch: 0.9979, l_shoulder_roll: 0.6922, l_elbow: 1.0705, r_shoulder_pitch: 1.7238, r_shoulder_roll: -0.3105, r_elbow: 2.0525, l_hip_yaw: -0.0042,
    l_hip_roll: -0.0226, l_hip_pitch: 0.6628, l_knee: 0.6656, l_ankle_pitch: 0.0484, l_ankle_roll: 0.0318, r_hip_yaw: 0.0003, r_hip_roll: 0.0772, r_hip_pitch: 0.1112, r_knee: 0.6645, r_ankle_pitch: 0.599,
    r_ankle_roll: -0.068}
- beat: 8.625
  pose: {head_pan: -0.0486, head_tilt: -0.2015, l_shoulder_pitch: 0.9993, l_shoulder_roll: 0.6915, l_elbow: 1.0763, r_shoulder_pitch: 1.7267, r_shoulder_roll: -0.3145, r_elbow: 2.0504, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0243, l_hip_pitch: 0.6675, l_knee: 0.6572, l_ankle_pitch: 0.041, l_ankle_roll: 0.0325, r_hip_yaw: -0.0028, r_hip_roll: 0.0754, r_hip_pitch: 0.1209, r_knee: 0.6682, r_ankle_pitch: 0.5987,
    r_ankle_roll: -0.0674}
- beat: 8.75
  pose: {head_pan: -0.048, head_tilt: -0.2002, l_shoulder_pitch: 0.9977, l_shoulder_roll: 0.693, l_elbow: 1.078, r_shoulder_pitch: 1.7244, r_shoulder_roll: -0.3147, r_elbow: 2.0476, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0265, l_hip_pitch: 0.6713, l_knee: 0.6494, l_ankle_pitch: 0.0344, l_ankle_roll: 0.0332, r_hip_yaw: -0.0043, r_hip_roll: 0.0732, r_hip_pitch: 0.1301, r_knee: 0.6722, r_ankle_pitch: 0.5985,
    r_ankle_roll: -0.0666}
- beat: 8.875
  pose: {head_pan: -0.0479, head_tilt: -0.1994, l_shoulder_pitch: 0.9978, l_shoulder_roll: 0.6943, l_elbow: 1.0771, r_shoulder_pitch: 1.7235, r_shoulder_roll: -0.3142, r_elbow: 2.0465, l_hip_yaw: -0.0105,
    l_hip_roll: -0.0276, l_hip_pitch: 0.6737, l_knee: 0.6445, l_ankle_pitch: 0.0304, l_ankle_roll: 0.0336, r_hip_yaw: -0.0046, r_hip_roll: 0.0721, r_hip_pitch: 0.1361, r_knee: 0.6746, r_ankle_pitch: 0.5981,
    r_ankle_roll: -0.0663}
- beat: 9
  pose: {head_pan: -0.0479, head_tilt: -0.1988, l_shoulder_pitch: 0.9987, l_shoulder_roll: 0.6949, l_elbow: 1.0762, r_shoulder_pitch: 1.7235, r_shoulder_roll: -0.3137, r_elbow: 2.0462, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0281, l_hip_pitch: 0.6753, l_knee: 0.6416, l_ankle_pitch: 0.028, l_ankle_roll: 0.0337, r_hip_yaw: -0.0044, r_hip_roll: 0.0716, r_hip_pitch: 0.14, r_knee: 0.676, r_ankle_pitch: 0.5978,
    r_ankle_roll: -0.0661}
- beat: 9.125
  pose: {head_pan: -0.0479, head_tilt: -0.1981, l_shoulder_pitch: 1.0001, l_shoulder_roll: 0.6953, l_elbow: 1.0754, r_shoulder_pitch: 1.7239, r_shoulder_roll: -0.3133, r_elbow: 2.0461, l_hip_yaw: -0.0105,
    l_hip_roll: -0.0285, l_hip_pitch: 0.677, l_knee: 0.6388, l_ankle_pitch: 0.0255, l_ankle_roll: 0.0339, r_hip_yaw: -0.0041, r_hip_roll: 0.0711, r_hip_pitch: 0.1439, r_knee: 0.6773, r_ankle_pitch: 0.5973,
    r_ankle_roll: -0.0659}
- beat: 9.25
  pose: {head_pan: -0.0479, head_tilt: -0.1969, l_shoulder_pitch: 1.0035, l_shoulder_roll: 0.6955, l_elbow: 1.0752, r_shoulder_pitch: 1.7252, r_shoulder_roll: -0.3123, r_elbow: 2.0462, l_hip_yaw: -0.0098,
    l_hip_roll: -0.0289, l_hip_pitch: 0.6801, l_knee: 0.6338, l_ankle_pitch: 0.0213, l_ankle_roll: 0.034, r_hip_yaw: -0.003, r_hip_roll: 0.0706, r_hip_pitch: 0.1511, r_knee: 0.6796, r_ankle_pitch: 0.5962,
    r_ankle_roll: -0.0658}
- beat: 9.375
  pose: {head_pan: -0.0479, head_tilt: -0.1948, l_shoulder_pitch: 1.0105, l_shoulder_roll: 0.6951, l_elbow: 1.0776, r_shoulder_pitch: 1.7273, r_shoulder_roll: -0.3106, r_elbow: 2.0466, l_hip_yaw: -0.0073,
    l_hip_roll: -0.0293, l_hip_pitch: 0.6853, l_knee: 0.6263, l_ankle_pitch: 0.0149, l_ankle_roll: 0.0342, r_hip_yaw: 0.0, r_hip_roll: 0.0702, r_hip_pitch: 0.1629, r_knee: 0.6829, r_ankle_pitch: 0.5941,
    r_ankle_roll: -0.0656}
- beat: 9.5
  pose: {head_pan: -0.048, head_tilt: -0.1931, l_shoulder_pitch: 1.0187, l_shoulder_roll: 0.6926, l_elbow: 1.082, r_shoulder_pitch: 1.7258, r_shoulder_roll: -0.3085, r_elbow: 2.0458, l_hip_yaw: -0.0018,
    l_hip_roll: -0.0293, l_hip_pitch: 0.6901, l_knee: 0.6196, l_ankle_pitch: 0.0095, l_ankle_roll: 0.0343, r_hip_yaw: 0.0062, r_hip_roll: 0.0701, r_hip_pitch: 0.1748, r_knee: 0.6858, r_ankle_pitch: 0.5911,
    r_ankle_roll: -0.0654}
- beat: 9.625
  pose: {head_pan: -0.0482, head_tilt: -0.1926, l_shoulder_pitch: 1.0217, l_shoulder_roll: 0.6895, l_elbow: 1.0856, r_shoulder_pitch: 1.7219, r_shoulder_roll: -0.3078, r_elbow: 2.0442, l_hip_yaw: 0.0063,
    l_hip_roll: -0.0289, l_hip_pitch: 0.6917, l_knee: 0.6178, l_ankle_pitch: 0.0086, l_ankle_roll: 0.0343, r_hip_yaw: 0.0145, r_hip_roll: 0.0704, r_hip_pitch: 0.1805, r_knee: 0.6863, r_ankle_pitch: 0.5883,
    r_ankle_roll: -0.0653}
- beat: 9.75
  pose: {head_pan: -0.0485, head_tilt: -0.1925, l_shoulder_pitch: 1.0203, l_shoulder_roll: 0.6883, l_elbow: 1.0892, r_shoulder_pitch: 1.7194, r_shoulder_roll: -0.3081, r_elbow: 2.0432, l_hip_yaw: 0.0136,
    l_hip_roll: -0.0279, l_hip_pitch: 0.6914, l_knee: 0.6193, l_ankle_pitch: 0.0104, l_ankle_roll: 0.0341, r_hip_yaw: 0.0218, r_hip_roll: 0.0713, r_hip_pitch: 0.1816, r_knee: 0.685, r_ankle_pitch: 0.5861,
    r_ankle_roll: -0.0655}
- beat: 9.875
  pose: {head_pan: -0.0486, head_tilt: -0.1926, l_shoulder_pitch: 1.0189, l_shoulder_roll: 0.6884, l_elbow: 1.092, r_shoulder_pitch: 1.7171, r_shoulder_roll: -0.3078, r_elbow: 2.0427, l_hip_yaw: 0.0183,
    l_hip_roll: -0.0264, l_hip_pitch: 0.6914, l_knee: 0.6209, l_ankle_pitch: 0.0119, l_ankle_roll: 0.0336, r_hip_yaw: 0.0265, r_hip_roll: 0.0727, r_hip_pitch: 0.1817, r_knee: 0.6834, r_ankle_pitch: 0.5844,
    r_ankle_roll: -0.0659}
- beat: 10
  pose: {head_pan: -0.0487, head_tilt: -0.1927, l_shoulder_pitch: 1.018, l_shoulder_roll: 0.6885, l_elbow: 1.0936, r_shoulder_pitch: 1.7153, r_shoulder_roll: -0.3073, r_elbow: 2.0424, l_hip_yaw: 0.021,
    l_hip_roll: -0.0252, l_hip_pitch: 0.6916, l_knee: 0.622, l_ankle_pitch: 0.0129, l_ankle_roll: 0.0332, r_hip_yaw: 0.0292, r_hip_roll: 0.0739, r_hip_pitch: 0.1817, r_knee: 0.6823, r_ankle_pitch: 0.5833,
    r_ankle_roll: -0.0662}
- beat: 10.125
  pose: {head_pan: -0.0487, head_tilt: -0.1929, l_shoulder_pitch: 1.0169, l_shoulder_roll: 0.6884, l_elbow: 1.0951, r_shoulder_pitch: 1.7132, r_shoulder_roll: -0.3067, r_elbow: 2.0421, l_hip_yaw: 0.0235,
    l_hip_roll: -0.0239, l_hip_pitch: 0.6919, l_knee: 0.6232, l_ankle_pitch: 0.0138, l_ankle_roll: 0.0328, r_hip_yaw: 0.0317, r_hip_roll: 0.0752, r_hip_pitch: 0.1817, r_knee: 0.6811, r_ankle_pitch: 0.5821,
    r_ankle_roll: -0.0666}
- beat: 10.25
  pose: {head_pan: -0.0486, head_tilt: -0.1935, l_shoulder_pitch: 1.0142, l_shoulder_roll: 0.6875, l_elbow: 1.0967, r_shoulder_pitch: 1.7103, r_shoulder_roll: -0.3054, r_elbow: 2.0419, l_hip_yaw: 0.0271,
    l_hip_roll: -0.0216, l_hip_pitch: 0.6922, l_knee: 0.6253, l_ankle_pitch: 0.0154, l_ankle_roll: 0.032, r_hip_yaw: 0.0353, r_hip_roll: 0.0773, r_hip_pitch: 0.1812, r_knee: 0.6791, r_ankle_pitch: 0.5804,
    r_ankle_roll: -0.0673}
- beat: 10.375
  pose: {head_pan: -0.0482, head_tilt: -0.1945, l_shoulder_pitch: 1.0079, l_shoulder_roll: 0.6854, l_elbow: 1.0974, r_shoulder_pitch: 1.7099, r_shoulder_roll: -0.3039, r_elbow: 2.0428, l_hip_yaw: 0.0315,
    l_hip_roll: -0.0192, l_hip_pitch: 0.6919, l_knee: 0.6286, l_ankle_pitch: 0.018, l_ankle_roll: 0.0312, r_hip_yaw: 0.0395, r_hip_roll: 0.0797, r_hip_pitch: 0.1794, r_knee: 0.6765, r_ankle_pitch: 0.5786,
    r_ankle_roll: -0.068}
- beat: 10.5
  pose: {head_pan: -0.0482, head_tilt: -0.1956, l_shoulder_pitch: 1.0031, l_shoulder_roll: 0.6848, l_elbow: 1.0959, r_shoulder_pitch: 1.7157, r_shoulder_roll: -0.3019, r_elbow: 2.0441, l_hip_yaw: 0.0357,
    l_hip_roll: -0.0177, l_hip_pitch: 0.691, l_knee: 0.6315, l_ankle_pitch: 0.0207, l_ankle_roll: 0.0307, r_hip_yaw: 0.0437, r_hip_roll: 0.0811, r_hip_pitch: 0.1776, r_knee: 0.6744, r_ankle_pitch: 0.5774,
    r_ankle_roll: -0.0684}
- beat: 10.625
  pose: {head_pan: -0.0484, head_tilt: -0.196, l_shoulder_pitch: 1.008, l_shoulder_roll: 0.6868, l_elbow: 1.0931, r_shoulder_pitch: 1.7208, r_shoulder_roll: -0.2973, r_elbow: 2.0406, l_hip_yaw: 0.0392,
    l_hip_roll: -0.0167, l_hip_pitch: 0.6913, l_knee: 0.6322, l_ankle_pitch: 0.0214, l_ankle_roll: 0.0303, r_hip_yaw: 0.0472, r_hip_roll: 0.0821, r_hip_pitch: 0.1783, r_knee: 0.6736, r_ankle_pitch: 0.5761,
    r_ankle_roll: -0.0688}
- beat: 10.75
  pose: {head_pan: -0.0485, head_tilt: -0.1955, l_shoulder_pitch: 1.0137, l_shoulder_roll: 0.6877, l_elbow: 1.0931, r_shoulder_pitch: 1.7221, r_shoulder_roll: -0.2931, r_elbow: 2.0367, l_hip_yaw: 0.0408,
    l_hip_roll: -0.0162, l_hip_pitch: 0.6922, l_knee: 0.6314, l_ankle_pitch: 0.0208, l_ankle_roll: 0.0301, r_hip_yaw: 0.0488, r_hip_roll: 0.0825, r_hip_pitch: 0.1802, r_knee: 0.6737, r_ankle_pitch: 0.5753,
    r_ankle_roll: -0.069}
- beat: 10.875
  pose: {head_pan: -0.0485, head_tilt: -0.195, l_shoulder_pitch: 1.0154, l_shoulder_roll: 0.6867, l_elbow: 1.0944, r_shoulder_pitch: 1.7225, r_shoulder_roll: -0.2918, r_elbow: 2.0359, l_hip_yaw: 0.0408,
    l_hip_roll: -0.0164, l_hip_pitch: 0.6928, l_knee: 0.6304, l_ankle_pitch: 0.0199, l_ankle_roll: 0.0301, r_hip_yaw: 0.049, r_hip_roll: 0.0823, r_hip_pitch: 0.1816, r_knee: 0.6742, r_ankle_pitch: 0.575,
    r_ankle_roll: -0.0689}
- beat: 11
  pose: {head_pan: -0.0486, head_tilt: -0.1947, l_shoulder_pitch: 1.0156, l_shoulder_roll: 0.6859, l_elbow: 1.0952, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.2916, r_elbow: 2.0361, l_hip_yaw: 0.0406,
    l_hip_roll: -0.0166, l_hip_pitch: 0.6931, l_knee: 0.6297, l_ankle_pitch: 0.0193, l_ankle_roll: 0.0302, r_hip_yaw: 0.0488, r_hip_roll: 0.0821, r_hip_pitch: 0.1824, r_knee: 0.6745, r_ankle_pitch: 0.5751,
    r_ankle_roll: -0.0688}
- beat: 11.125
  pose: {head_pan: -0.0486, head_tilt: -0.1944, l_shoulder_pitch: 1.0153, l_shoulder_roll: 0.6851, l_elbow: 1.0958, r_shoulder_pitch: 1.7242, r_shoulder_roll: -0.2918, r_elbow: 2.0367, l_hip_yaw: 0.0402,
    l_hip_roll: -0.017, l_hip_pitch: 0.6934, l_knee: 0.629, l_ankle_pitch: 0.0187, l_ankle_roll: 0.0304, r_hip_yaw: 0.0484, r_hip_roll: 0.0817, r_hip_pitch: 0.1832, r_knee: 0.675, r_ankle_pitch: 0.5752,
    r_ankle_roll: -0.0687}
- beat: 11.25
  pose: {head_pan: -0.0488, head_tilt: -0.1939, l_shoulder_pitch: 1.0144, l_shoulder_roll: 0.6846, l_elbow: 1.0959, r_shoulder_pitch: 1.727, r_shoulder_roll: -0.2924, r_elbow: 2.0377, l_hip_yaw: 0.0392,
    l_hip_roll: -0.0174, l_hip_pitch: 0.6939, l_knee: 0.628, l_ankle_pitch: 0.0178, l_ankle_roll: 0.0305, r_hip_yaw: 0.0475, r_hip_roll: 0.0813, r_hip_pitch: 0.1841, r_knee: 0.6756, r_ankle_pitch: 0.5754,
    r_ankle_roll: -0.0685}
- beat: 11.375
  pose: {head_pan: -0.0494, head_tilt: -0.1934, l_shoulder_pitch: 1.0137, l_shoulder_roll: 0.6847, l_elbow: 1.0938, r_shoulder_pitch: 1.7322, r_shoulder_roll: -0.2933, r_elbow: 2.0387, l_hip_yaw: 0.0371,
    l_hip_roll: -0.0169, l_hip_pitch: 0.6946, l_knee: 0.6279, l_ankle_pitch: 0.0173, l_ankle_roll: 0.0303, r_hip_yaw: 0.0454, r_hip_roll: 0.0818, r_hip_pitch: 0.1839, r_knee: 0.6754, r_ankle_pitch: 0.5756,
    r_ankle_roll: -0.0688}
- beat: 11.5
  pose: {head_pan: -0.05, head_tilt: -0.1938, l_shoulder_pitch: 1.014, l_shoulder_roll: 0.6844, l_elbow: 1.0884, r_shoulder_pitch: 1.7372, r_shoulder_roll: -0.2928, r_elbow: 2.0388, l_hip_yaw: 0.0322, l_hip_roll: -0.0142,
    l_hip_pitch: 0.6939, l_knee: 0.6323, l_ankle_pitch: 0.0198, l_ankle_roll: 0.0293, r_hip_yaw: 0.0403, r_hip_roll: 0.0847, r_hip_pitch: 0.1778, r_knee: 0.6726, r_ankle_pitch: 0.5765, r_ankle_roll: -0.0699}
- beat: 11.625
  pose: {head_pan: -0.0496, head_tilt: -0.196, l_shoulder_pitch: 1.0106, l_shoulder_roll: 0.6839, l_elbow: 1.0817, r_shoulder_pitch: 1.7359, r_shoulder_roll: -0.2891, r_elbow: 2.0363, l_hip_yaw: 0.0247,
    l_hip_roll: -0.0101, l_hip_pitch: 0.6879, l_knee: 0.6453, l_ankle_pitch: 0.0294, l_ankle_roll: 0.0276, r_hip_yaw: 0.0319, r_hip_roll: 0.089, r_hip_pitch: 0.1589, r_knee: 0.6662, r_ankle_pitch: 0.5796,
    r_ankle_roll: -0.0716}
- beat: 11.75
  pose: {head_pan: -0.0492, head_tilt: -0.1987, l_shoulder_pitch: 1.0025, l_shoulder_roll: 0.6833, l_elbow: 1.0796, r_shoulder_pitch: 1.7309, r_shoulder_roll: -0.2865, r_elbow: 2.0353, l_hip_yaw: 0.0187,
    l_hip_roll: -0.0068, l_hip_pitch: 0.6802, l_knee: 0.6599, l_ankle_pitch: 0.0408, l_ankle_roll: 0.0264, r_hip_yaw: 0.0248, r_hip_roll: 0.0924, r_hip_pitch: 0.1379, r_knee: 0.6598, r_ankle_pitch: 0.5832,
    r_ankle_roll: -0.073}
- beat: 11.875
  pose: {head_pan: -0.0494, head_tilt: -0.2004, l_shoulder_pitch: 0.9957, l_shoulder_roll: 0.6821, l_elbow: 1.0796, r_shoulder_pitch: 1.7275, r_shoulder_roll: -0.2869, r_elbow: 2.0366, l_hip_yaw: 0.0156,
    l_hip_roll: -0.0049, l_hip_pitch: 0.6754, l_knee: 0.6693, l_ankle_pitch: 0.0482, l_ankle_roll: 0.0257, r_hip_yaw: 0.021, r_hip_roll: 0.0945, r_hip_pitch: 0.1249, r_knee: 0.6559, r_ankle_pitch: 0.5854,
    r_ankle_roll: -0.0738}
- beat: 12
  pose: {head_pan: -0.0496, head_tilt: -0.2013, l_shoulder_pitch: 0.9917, l_shoulder_roll: 0.6811, l_elbow: 1.0795, r_shoulder_pitch: 1.7259, r_shoulder_roll: -0.288, r_elbow: 2.0379, l_hip_yaw: 0.0139,
    l_hip_roll: -0.0039, l_hip_pitch: 0.6728, l_knee: 0.6743, l_ankle_pitch: 0.0522, l_ankle_roll: 0.0253, r_hip_yaw: 0.019, r_hip_roll: 0.0955, r_hip_pitch: 0.1179, r_knee: 0.6538, r_ankle_pitch: 0.5866,
    r_ankle_roll: -0.0742}
- beat: 12.125
  pose: {head_pan: -0.0498, head_tilt: -0.2022, l_shoulder_pitch: 0.988, l_shoulder_roll: 0.6801, l_elbow: 1.0792, r_shoulder_pitch: 1.7252, r_shoulder_roll: -0.2896, r_elbow: 2.0394, l_hip_yaw: 0.0124,
    l_hip_roll: -0.0029, l_hip_pitch: 0.6706, l_knee: 0.6788, l_ankle_pitch: 0.0556, l_ankle_roll: 0.025, r_hip_yaw: 0.0171, r_hip_roll: 0.0965, r_hip_pitch: 0.1119, r_knee: 0.6519, r_ankle_pitch: 0.5877,
    r_ankle_roll: -0.0745}
- beat: 12.25
  pose: {head_pan: -0.0501, head_tilt: -0.2036, l_shoulder_pitch: 0.983, l_shoulder_roll: 0.6786, l_elbow: 1.0783, r_shoulder_pitch: 1.7255, r_shoulder_roll: -0.2931, r_elbow: 2.0418, l_hip_yaw: 0.01, l_hip_roll: -0.0015,
    l_hip_pitch: 0.6677, l_knee: 0.6852, l_ankle_pitch: 0.0606, l_ankle_roll: 0.0245, r_hip_yaw: 0.0143, r_hip_roll: 0.098, r_hip_pitch: 0.1033, r_knee: 0.6493, r_ankle_pitch: 0.5891, r_ankle_roll: -0.0751}
- beat: 12.375
  pose: {head_pan: -0.0503, head_tilt: -0.205, l_shoulder_pitch: 0.98, l_shoulder_roll: 0.6775, l_elbow: 1.0768, r_shoulder_pitch: 1.731, r_shoulder_roll: -0.2996, r_elbow: 2.0453, l_hip_yaw: 0.0065, l_hip_roll: 0.0005,
    l_hip_pitch: 0.6656, l_knee: 0.6916, l_ankle_pitch: 0.0651, l_ankle_roll: 0.0238, r_hip_yaw: 0.0104, r_hip_roll: 0.1, r_hip_pitch: 0.0951, r_knee: 0.6463, r_ankle_pitch: 0.5905, r_ankle_roll: -0.0758}
- beat: 12.5
  pose: {head_pan: -0.0498, head_tilt: -0.2038, l_shoulder_pitch: 0.9823, l_shoulder_roll: 0.6763, l_elbow: 1.0771, r_shoulder_pitch: 1.7451, r_shoulder_roll: -0.3076, r_elbow: 2.0493, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0011, l_hip_pitch: 0.6664, l_knee: 0.6923, l_ankle_pitch: 0.0649, l_ankle_roll: 0.0237, r_hip_yaw: 0.0062, r_hip_roll: 0.1006, r_hip_pitch: 0.0937, r_knee: 0.6456, r_ankle_pitch: 0.5912,
    r_ankle_roll: -0.076}
- beat: 12.625
  pose: {head_pan: -0.049, head_tilt: -0.2015, l_shoulder_pitch: 0.9838, l_shoulder_roll: 0.6746, l_elbow: 1.0793, r_shoulder_pitch: 1.7563, r_shoulder_roll: -0.3127, r_elbow: 2.0525, l_hip_yaw: -0.0014,
    l_hip_roll: -0.0022, l_hip_pitch: 0.6683, l_knee: 0.6858, l_ankle_pitch: 0.0598, l_ankle_roll: 0.0249, r_hip_yaw: 0.0029, r_hip_roll: 0.0973, r_hip_pitch: 0.0993, r_knee: 0.6488, r_ankle_pitch: 0.592,
    r_ankle_roll: -0.0748}
- beat: 12.75
  pose: {head_pan: -0.0486, head_tilt: -0.2004, l_shoulder_pitch: 0.9828, l_shoulder_roll: 0.6732, l_elbow: 1.0807, r_shoulder_pitch: 1.7585, r_shoulder_roll: -0.3157, r_elbow: 2.0547, l_hip_yaw: -0.0044,
    l_hip_roll: -0.007, l_hip_pitch: 0.6695, l_knee: 0.6781, l_ankle_pitch: 0.0542, l_ankle_roll: 0.0266, r_hip_yaw: 0.0001, r_hip_roll: 0.0926, r_hip_pitch: 0.1056, r_knee: 0.6532, r_ankle_pitch: 0.5933,
    r_ankle_roll: -0.0731}
- beat: 12.875
  pose: {head_pan: -0.0484, head_tilt: -0.1995, l_shoulder_pitch: 0.9824, l_shoulder_roll: 0.673, l_elbow: 1.0817, r_shoulder_pitch: 1.7592, r_shoulder_roll: -0.3172, r_elbow: 2.0558, l_hip_yaw: -0.0065,
    l_hip_roll: -0.0104, l_hip_pitch: 0.6704, l_knee: 0.6725, l_ankle_pitch: 0.05, l_ankle_roll: 0.0278, r_hip_yaw: -0.0017, r_hip_roll: 0.0892, r_hip_pitch: 0.1103, r_knee: 0.6565, r_ankle_pitch: 0.5942,
    r_ankle_roll: -0.0719}
- beat: 13
  pose: {head_pan: -0.0482, head_tilt: -0.1988, l_shoulder_pitch: 0.9824, l_shoulder_roll: 0.6733, l_elbow: 1.0823, r_shoulder_pitch: 1.7596, r_shoulder_roll: -0.3177, r_elbow: 2.0561, l_hip_yaw: -0.0076,
    l_hip_roll: -0.0125, l_hip_pitch: 0.6711, l_knee: 0.6689, l_ankle_pitch: 0.0474, l_ankle_roll: 0.0285, r_hip_yaw: -0.0027, r_hip_roll: 0.0872, r_hip_pitch: 0.1136, r_knee: 0.6586, r_ankle_pitch: 0.5947,
    r_ankle_roll: -0.0712}
- beat: 13.125
  pose: {head_pan: -0.048, head_tilt: -0.1981, l_shoulder_pitch: 0.9825, l_shoulder_roll: 0.6739, l_elbow: 1.0829, r_shoulder_pitch: 1.7598, r_shoulder_roll: -0.3179, r_elbow: 2.0561, l_hip_yaw: -0.0087,
    l_hip_roll: -0.0145, l_hip_pitch: 0.6719, l_knee: 0.6652, l_ankle_pitch: 0.0446, l_ankle_roll: 0.0292, r_hip_yaw: -0.0035, r_hip_roll: 0.0852, r_hip_pitch: 0.117, r_knee: 0.6607, r_ankle_pitch: 0.5951,
    r_ankle_roll: -0.0705}
- beat: 13.25
  pose: {head_pan: -0.0477, head_tilt: -0.1972, l_shoulder_pitch: 0.983, l_shoulder_roll: 0.6757, l_elbow: 1.0837, r_shoulder_pitch: 1.7592, r_shoulder_roll: -0.3173, r_elbow: 2.0553, l_hip_yaw: -0.01,
    l_hip_roll: -0.0177, l_hip_pitch: 0.6732, l_knee: 0.659, l_ankle_pitch: 0.0401, l_ankle_roll: 0.0304, r_hip_yaw: -0.0046, r_hip_roll: 0.0819, r_hip_pitch: 0.123, r_knee: 0.6643, r_ankle_pitch: 0.5957,
    r_ankle_roll: -0.0694}
- beat: 13.375
  pose: {head_pan: -0.0474, head_tilt: -0.1967, l_shoulder_pitch: 0.984, l_shoulder_roll: 0.6787, l_elbow: 1.0835, r_shoulder_pitch: 1.7556, r_shoulder_roll: -0.3149, r_elbow: 2.0523, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0221, l_hip_pitch: 0.6745, l_knee: 0.6512, l_ankle_pitch: 0.0345, l_ankle_roll: 0.0319, r_hip_yaw: -0.0049, r_hip_roll: 0.0775, r_hip_pitch: 0.1307, r_knee: 0.6692, r_ankle_pitch: 0.5965,
    r_ankle_roll: -0.0679}
- beat: 13.5
  pose: {head_pan: -0.0474, head_tilt: -0.1979, l_shoulder_pitch: 0.9839, l_shoulder_roll: 0.6803, l_elbow: 1.0821, r_shoulder_pitch: 1.7481, r_shoulder_roll: -0.3129, r_elbow: 2.0483, l_hip_yaw: -0.0093,
    l_hip_roll: -0.0257, l_hip_pitch: 0.6731, l_knee: 0.6482, l_ankle_pitch: 0.0332, l_ankle_roll: 0.0331, r_hip_yaw: -0.0035, r_hip_roll: 0.0739, r_hip_pitch: 0.1328, r_knee: 0.6721, r_ankle_pitch: 0.5975,
    r_ankle_roll: -0.0667}
- beat: 13.625
  pose: {head_pan: -0.0473, head_tilt: -0.1995, l_shoulder_pitch: 0.9793, l_shoulder_roll: 0.6794, l_elbow: 1.0837, r_shoulder_pitch: 1.7384, r_shoulder_roll: -0.3139, r_elbow: 2.048, l_hip_yaw: -0.0074,
    l_hip_roll: -0.0264, l_hip_pitch: 0.6688, l_knee: 0.6529, l_ankle_pitch: 0.0379, l_ankle_roll: 0.0335, r_hip_yaw: -0.002, r_hip_roll: 0.0733, r_hip_pitch: 0.126, r_knee: 0.6706, r_ankle_pitch: 0.5986,
    r_ankle_roll: -0.0664}
- beat: 13.75
  pose: {head_pan: -0.0469, head_tilt: -0.2009, l_shoulder_pitch: 0.9767, l_shoulder_roll: 0.6802, l_elbow: 1.0842, r_shoulder_pitch: 1.7293, r_shoulder_roll: -0.3134, r_elbow: 2.049, l_hip_yaw: -0.0055,
    l_hip_roll: -0.0238, l_hip_pitch: 0.666, l_knee: 0.66, l_ankle_pitch: 0.0436, l_ankle_roll: 0.0325, r_hip_yaw: -0.0005, r_hip_roll: 0.0759, r_hip_pitch: 0.1181, r_knee: 0.6669, r_ankle_pitch: 0.5985,
    r_ankle_roll: -0.0673}
- beat: 13.875
  pose: {head_pan: -0.0464, head_tilt: -0.2013, l_shoulder_pitch: 0.978, l_shoulder_roll: 0.682, l_elbow: 1.0826, r_shoulder_pitch: 1.7258, r_shoulder_roll: -0.3119, r_elbow: 2.0494, l_hip_yaw: -0.0038,
    l_hip_roll: -0.0214, l_hip_pitch: 0.6652, l_knee: 0.664, l_ankle_pitch: 0.0466, l_ankle_roll: 0.0316, r_hip_yaw: 0.0009, r_hip_roll: 0.0784, r_hip_pitch: 0.1146, r_knee: 0.6644, r_ankle_pitch: 0.5977,
    r_ankle_roll: -0.0682}
- beat: 14
  pose: {head_pan: -0.0461, head_tilt: -0.2013, l_shoulder_pitch: 0.9798, l_shoulder_roll: 0.6833, l_elbow: 1.081, r_shoulder_pitch: 1.7254, r_shoulder_roll: -0.3107, r_elbow: 2.0496, l_hip_yaw: -0.0026,
    l_hip_roll: -0.0201, l_hip_pitch: 0.6652, l_knee: 0.6655, l_ankle_pitch: 0.0477, l_ankle_roll: 0.0311, r_hip_yaw: 0.0022, r_hip_roll: 0.0796, r_hip_pitch: 0.1137, r_knee: 0.6634, r_ankle_pitch: 0.5971,
    r_ankle_roll: -0.0687}
- beat: 14.125
  pose: {head_pan: -0.0457, head_tilt: -0.2011, l_shoulder_pitch: 0.982, l_shoulder_roll: 0.6846, l_elbow: 1.0793, r_shoulder_pitch: 1.7259, r_shoulder_roll: -0.3095, r_elbow: 2.0497, l_hip_yaw: -0.0011,
    l_hip_roll: -0.0191, l_hip_pitch: 0.6654, l_knee: 0.6664, l_ankle_pitch: 0.0483, l_ankle_roll: 0.0307, r_hip_yaw: 0.0036, r_hip_roll: 0.0806, r_hip_pitch: 0.1136, r_knee: 0.6626, r_ankle_pitch: 0.5964,
    r_ankle_roll: -0.0691}
- beat: 14.25
  pose: {head_pan: -0.0454, head_tilt: -0.2008, l_shoulder_pitch: 0.986, l_shoulder_roll: 0.6872, l_elbow: 1.0772, r_shoulder_pitch: 1.7292, r_shoulder_roll: -0.3076, r_elbow: 2.0497, l_hip_yaw: 0.0022,
    l_hip_roll: -0.0181, l_hip_pitch: 0.6664, l_knee: 0.6659, l_ankle_pitch: 0.0481, l_ankle_roll: 0.0304, r_hip_yaw: 0.0071, r_hip_roll: 0.0816, r_hip_pitch: 0.1159, r_knee: 0.6623, r_ankle_pitch: 0.595,
    r_ankle_roll: -0.0694}
- beat: 14.375
  pose: {head_pan: -0.0454, head_tilt: -0.2004, l_shoulder_pitch: 0.9932, l_shoulder_roll: 0.694, l_elbow: 1.0773, r_shoulder_pitch: 1.7367, r_shoulder_roll: -0.3062, r_elbow: 2.0488, l_hip_yaw: 0.0092,
    l_hip_roll: -0.0175, l_hip_pitch: 0.669, l_knee: 0.6624, l_ankle_pitch: 0.0457, l_ankle_roll: 0.0301, r_hip_yaw: 0.0144, r_hip_roll: 0.0821, r_hip_pitch: 0.1235, r_knee: 0.6632, r_ankle_pitch: 0.5922,
    r_ankle_roll: -0.0695}
- beat: 14.5
  pose: {head_pan: -0.0461, head_tilt: -0.1998, l_shoulder_pitch: 1.0038, l_shoulder_roll: 0.7057, l_elbow: 1.0805, r_shoulder_pitch: 1.742, r_shoulder_roll: -0.3057, r_elbow: 2.045, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0171, l_hip_pitch: 0.6734, l_knee: 0.6561, l_ankle_pitch: 0.0413, l_ankle_roll: 0.03, r_hip_yaw: 0.0252, r_hip_roll: 0.0822, r_hip_pitch: 0.136, r_knee: 0.6651, r_ankle_pitch: 0.5879,
    r_ankle_roll: -0.0696}
- beat: 14.625
  pose: {head_pan: -0.0465, head_tilt: -0.1996, l_shoulder_pitch: 1.0094, l_shoulder_roll: 0.7094, l_elbow: 1.0815, r_shoulder_pitch: 1.7406, r_shoulder_roll: -0.305, r_elbow: 2.0416, l_hip_yaw: 0.0274,
    l_hip_roll: -0.0184, l_hip_pitch: 0.6763, l_knee: 0.65, l_ankle_pitch: 0.0373, l_ankle_roll: 0.0305, r_hip_yaw: 0.0338, r_hip_roll: 0.0808, r_hip_pitch: 0.1465, r_knee: 0.6679, r_ankle_pitch: 0.5851,
    r_ankle_roll: -0.0689}
- beat: 14.75
  pose: {head_pan: -0.0466, head_tilt: -0.1987, l_shoulder_pitch: 1.009, l_shoulder_roll: 0.7084, l_elbow: 1.0811, r_shoulder_pitch: 1.742, r_shoulder_roll: -0.3045, r_elbow: 2.042, l_hip_yaw: 0.0316, l_hip_roll: -0.0215,
    l_hip_pitch: 0.6765, l_knee: 0.6455, l_ankle_pitch: 0.0348, l_ankle_roll: 0.0316, r_hip_yaw: 0.0382, r_hip_roll: 0.0777, r_hip_pitch: 0.1522, r_knee: 0.6708, r_ankle_pitch: 0.5846, r_ankle_roll: -0.0677}
- beat: 14.875
  pose: {head_pan: -0.0468, head_tilt: -0.1978, l_shoulder_pitch: 1.0084, l_shoulder_roll: 0.7073, l_elbow: 1.0808, r_shoulder_pitch: 1.7445, r_shoulder_roll: -0.3045, r_elbow: 2.0433, l_hip_yaw: 0.0334,
    l_hip_roll: -0.0237, l_hip_pitch: 0.676, l_knee: 0.6433, l_ankle_pitch: 0.0338, l_ankle_roll: 0.0324, r_hip_yaw: 0.04, r_hip_roll: 0.0754, r_hip_pitch: 0.1544, r_knee: 0.6726, r_ankle_pitch: 0.5849,
    r_ankle_roll: -0.0669}
- beat: 15
  pose: {head_pan: -0.0469, head_tilt: -0.1972, l_shoulder_pitch: 1.0084, l_shoulder_roll: 0.7065, l_elbow: 1.0807, r_shoulder_pitch: 1.746, r_shoulder_roll: -0.3046, r_elbow: 2.0441, l_hip_yaw: 0.034,
    l_hip_roll: -0.0249, l_hip_pitch: 0.6756, l_knee: 0.6423, l_ankle_pitch: 0.0334, l_ankle_roll: 0.0329, r_hip_yaw: 0.0407, r_hip_roll: 0.0742, r_hip_pitch: 0.1552, r_knee: 0.6735, r_ankle_pitch: 0.5851,
    r_ankle_roll: -0.0664}
- beat: 15.125
  pose: {head_pan: -0.047, head_tilt: -0.1968, l_shoulder_pitch: 1.0086, l_shoulder_roll: 0.7056, l_elbow: 1.0805, r_shoulder_pitch: 1.7473, r_shoulder_roll: -0.3048, r_elbow: 2.0448, l_hip_yaw: 0.0344,
    l_hip_roll: -0.026, l_hip_pitch: 0.6752, l_knee: 0.6417, l_ankle_pitch: 0.0332, l_ankle_roll: 0.0333, r_hip_yaw: 0.041, r_hip_roll: 0.0731, r_hip_pitch: 0.1556, r_knee: 0.6743, r_ankle_pitch: 0.5855,
    r_ankle_roll: -0.066}
- beat: 15.25
  pose: {head_pan: -0.0471, head_tilt: -0.1964, l_shoulder_pitch: 1.0096, l_shoulder_roll: 0.7036, l_elbow: 1.0799, r_shoulder_pitch: 1.7481, r_shoulder_roll: -0.3055, r_elbow: 2.0455, l_hip_yaw: 0.0341,
    l_hip_roll: -0.0273, l_hip_pitch: 0.674, l_knee: 0.6416, l_ankle_pitch: 0.0335, l_ankle_roll: 0.0338, r_hip_yaw: 0.0407, r_hip_roll: 0.0719, r_hip_pitch: 0.1547, r_knee: 0.6749, r_ankle_pitch: 0.5863,
    r_ankle_roll: -0.0655}
- beat: 15.375
  pose: {head_pan: -0.0471, head_tilt: -0.1972, l_shoulder_pitch: 1.0118, l_shoulder_roll: 0.7004, l_elbow: 1.0783, r_shoulder_pitch: 1.7425, r_shoulder_roll: -0.3074, r_elbow: 2.0442, l_hip_yaw: 0.0318,
    l_hip_roll: -0.0268, l_hip_pitch: 0.6706, l_knee: 0.6465, l_ankle_pitch: 0.0375, l_ankle_roll: 0.0337, r_hip_yaw: 0.038, r_hip_roll: 0.0724, r_hip_pitch: 0.1469, r_knee: 0.6731, r_ankle_pitch: 0.588,
    r_ankle_roll: -0.0657}
- beat: 15.5
  pose: {head_pan: -0.0468, head_tilt: -0.199, l_shoulder_pitch: 1.0123, l_shoulder_roll: 0.6996, l_elbow: 1.0783, r_shoulder_pitch: 1.7273, r_shoulder_roll: -0.3113, r_elbow: 2.0419, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0213, l_hip_pitch: 0.6643, l_knee: 0.6621, l_ankle_pitch: 0.0491, l_ankle_roll: 0.0317, r_hip_yaw: 0.032, r_hip_roll: 0.0781, r_hip_pitch: 0.1265, r_knee: 0.6654, r_ankle_pitch: 0.5903,
    r_ankle_roll: -0.0678}
- beat: 15.625
  pose: {head_pan: -0.0463, head_tilt: -0.1996, l_shoulder_pitch: 1.0089, l_shoulder_roll: 0.7018, l_elbow: 1.079, r_shoulder_pitch: 1.717, r_shoulder_roll: -0.3158, r_elbow: 2.0412, l_hip_yaw: 0.0217,
    l_hip_roll: -0.0128, l_hip_pitch: 0.659, l_knee: 0.6806, l_ankle_pitch: 0.0622, l_ankle_roll: 0.0286, r_hip_yaw: 0.0257, r_hip_roll: 0.0867, r_hip_pitch: 0.1045, r_knee: 0.6556, r_ankle_pitch: 0.5918,
    r_ankle_roll: -0.0709}
- beat: 15.75
  pose: {head_pan: -0.0465, head_tilt: -0.1993, l_shoulder_pitch: 1.008, l_shoulder_roll: 0.7055, l_elbow: 1.078, r_shoulder_pitch: 1.716, r_shoulder_roll: -0.3181, r_elbow: 2.0391, l_hip_yaw: 0.0189, l_hip_roll: -0.0047,
    l_hip_pitch: 0.6576, l_knee: 0.6939, l_ankle_pitch: 0.071, l_ankle_roll: 0.0257, r_hip_yaw: 0.0224, r_hip_roll: 0.0948, r_hip_pitch: 0.0912, r_knee: 0.648, r_ankle_pitch: 0.5916, r_ankle_roll: -0.0739}
- beat: 15.875
  pose: {head_pan: -0.0468, head_tilt: -0.1988, l_shoulder_pitch: 1.009, l_shoulder_roll: 0.708, l_elbow: 1.0774, r_shoulder_pitch: 1.7164, r_shoulder_roll: -0.3184, r_elbow: 2.0368, l_hip_yaw: 0.018, l_hip_roll: 0.0004,
    l_hip_pitch: 0.6578, l_knee: 0.7006, l_ankle_pitch: 0.0751, l_ankle_roll: 0.0238, r_hip_yaw: 0.0212, r_hip_roll: 0.0999, r_hip_pitch: 0.0855, r_knee: 0.644, r_ankle_pitch: 0.5909, r_ankle_roll: -0.0757}
- beat: 16
  pose: {head_pan: -0.047, head_tilt: -0.1985, l_shoulder_pitch: 1.0097, l_shoulder_roll: 0.7091, l_elbow: 1.0772, r_shoulder_pitch: 1.7165, r_shoulder_roll: -0.3184, r_elbow: 2.0354, l_hip_yaw: 0.0176,
    l_hip_roll: 0.0029, l_hip_pitch: 0.658, l_knee: 0.7037, l_ankle_pitch: 0.0769, l_ankle_roll: 0.0229, r_hip_yaw: 0.0208, r_hip_roll: 0.1023, r_hip_pitch: 0.083, r_knee: 0.642, r_ankle_pitch: 0.5904,
    r_ankle_roll: -0.0766}
