# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_009_012
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 9-12, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0617, head_tilt: -0.2234, l_shoulder_pitch: 1.0784, l_shoulder_roll: 0.6481, l_elbow: 0.9797, r_shoulder_pitch: 1.7459, r_shoulder_roll: -0.2557, r_elbow: 2.0646, l_hip_yaw: 0.3311,
    l_hip_roll: -0.028, l_hip_pitch: 0.685, l_knee: 0.6325, l_ankle_pitch: 0.0552, l_ankle_roll: 0.0325, r_hip_yaw: 0.3394, r_hip_roll: 0.0494, r_hip_pitch: 0.2716, r_knee: 0.6645, r_ankle_pitch: 0.5006,
    r_ankle_roll: -0.0454}
- beat: 0.125
  pose: {head_pan: -0.0618, head_tilt: -0.2239, l_shoulder_pitch: 1.0687, l_shoulder_roll: 0.6588, l_elbow: 0.9772, r_shoulder_pitch: 1.749, r_shoulder_roll: -0.258, r_elbow: 2.0672, l_hip_yaw: 0.3386,
    l_hip_roll: -0.0427, l_hip_pitch: 0.6797, l_knee: 0.623, l_ankle_pitch: 0.052, l_ankle_roll: 0.0373, r_hip_yaw: 0.347, r_hip_roll: 0.0339, r_hip_pitch: 0.279, r_knee: 0.674, r_ankle_pitch: 0.5037, r_ankle_roll: -0.0397}
- beat: 0.25
  pose: {head_pan: -0.0616, head_tilt: -0.2238, l_shoulder_pitch: 1.0574, l_shoulder_roll: 0.6679, l_elbow: 0.9745, r_shoulder_pitch: 1.7466, r_shoulder_roll: -0.2598, r_elbow: 2.0671, l_hip_yaw: 0.3392,
    l_hip_roll: -0.0535, l_hip_pitch: 0.6748, l_knee: 0.6163, l_ankle_pitch: 0.0497, l_ankle_roll: 0.041, r_hip_yaw: 0.3475, r_hip_roll: 0.023, r_hip_pitch: 0.2819, r_knee: 0.6818, r_ankle_pitch: 0.508,
    r_ankle_roll: -0.0359}
- beat: 0.375
  pose: {head_pan: -0.0612, head_tilt: -0.2237, l_shoulder_pitch: 1.0498, l_shoulder_roll: 0.6771, l_elbow: 0.9722, r_shoulder_pitch: 1.743, r_shoulder_roll: -0.2615, r_elbow: 2.0657, l_hip_yaw: 0.3379,
    l_hip_roll: -0.061, l_hip_pitch: 0.6712, l_knee: 0.6119, l_ankle_pitch: 0.0481, l_ankle_roll: 0.0436, r_hip_yaw: 0.3462, r_hip_roll: 0.0156, r_hip_pitch: 0.2831, r_knee: 0.6875, r_ankle_pitch: 0.5116,
    r_ankle_roll: -0.0335}
- beat: 0.5
  pose: {head_pan: -0.0605, head_tilt: -0.2241, l_shoulder_pitch: 1.0498, l_shoulder_roll: 0.6853, l_elbow: 0.9687, r_shoulder_pitch: 1.7424, r_shoulder_roll: -0.2626, r_elbow: 2.0635, l_hip_yaw: 0.3363,
    l_hip_roll: -0.0646, l_hip_pitch: 0.6684, l_knee: 0.6103, l_ankle_pitch: 0.048, l_ankle_roll: 0.0447, r_hip_yaw: 0.3444, r_hip_roll: 0.0122, r_hip_pitch: 0.2822, r_knee: 0.6905, r_ankle_pitch: 0.5141,
    r_ankle_roll: -0.0326}
- beat: 0.625
  pose: {head_pan: -0.0594, head_tilt: -0.2247, l_shoulder_pitch: 1.0552, l_shoulder_roll: 0.6914, l_elbow: 0.9652, r_shoulder_pitch: 1.7451, r_shoulder_roll: -0.2619, r_elbow: 2.0608, l_hip_yaw: 0.3347,
    l_hip_roll: -0.0662, l_hip_pitch: 0.6655, l_knee: 0.6105, l_ankle_pitch: 0.049, l_ankle_roll: 0.0452, r_hip_yaw: 0.3427, r_hip_roll: 0.0108, r_hip_pitch: 0.2793, r_knee: 0.692, r_ankle_pitch: 0.5164,
    r_ankle_roll: -0.0323}
- beat: 0.75
  pose: {head_pan: -0.0583, head_tilt: -0.2252, l_shoulder_pitch: 1.0648, l_shoulder_roll: 0.6941, l_elbow: 0.9631, r_shoulder_pitch: 1.7483, r_shoulder_roll: -0.2597, r_elbow: 2.0584, l_hip_yaw: 0.3334,
    l_hip_roll: -0.0664, l_hip_pitch: 0.6622, l_knee: 0.6122, l_ankle_pitch: 0.0511, l_ankle_roll: 0.0452, r_hip_yaw: 0.3412, r_hip_roll: 0.0109, r_hip_pitch: 0.2748, r_knee: 0.6924, r_ankle_pitch: 0.5184,
    r_ankle_roll: -0.0325}
- beat: 0.875
  pose: {head_pan: -0.0572, head_tilt: -0.2254, l_shoulder_pitch: 1.0758, l_shoulder_roll: 0.6939, l_elbow: 0.9623, r_shoulder_pitch: 1.7491, r_shoulder_roll: -0.2573, r_elbow: 2.0566, l_hip_yaw: 0.3323,
    l_hip_roll: -0.0656, l_hip_pitch: 0.6588, l_knee: 0.6147, l_ankle_pitch: 0.0536, l_ankle_roll: 0.0449, r_hip_yaw: 0.3398, r_hip_roll: 0.0119, r_hip_pitch: 0.2696, r_knee: 0.6922, r_ankle_pitch: 0.5201,
    r_ankle_roll: -0.0329}
- beat: 1
  pose: {head_pan: -0.0561, head_tilt: -0.2251, l_shoulder_pitch: 1.0844, l_shoulder_roll: 0.6937, l_elbow: 0.9635, r_shoulder_pitch: 1.7484, r_shoulder_roll: -0.2557, r_elbow: 2.0552, l_hip_yaw: 0.3315,
    l_hip_roll: -0.0645, l_hip_pitch: 0.6555, l_knee: 0.6175, l_ankle_pitch: 0.0564, l_ankle_roll: 0.0446, r_hip_yaw: 0.3389, r_hip_roll: 0.0132, r_hip_pitch: 0.2642, r_knee: 0.6916, r_ankle_pitch: 0.5216,
    r_ankle_roll: -0.0334}
- beat: 1.125
  pose: {head_pan: -0.0546, head_tilt: -0.2242, l_shoulder_pitch: 1.0886, l_shoulder_roll: 0.6975, l_elbow: 0.9662, r_shoulder_pitch: 1.7489, r_shoulder_roll: -0.2539, r_elbow: 2.0542, l_hip_yaw: 0.3319,
    l_hip_roll: -0.0637, l_hip_pitch: 0.6524, l_knee: 0.62, l_ankle_pitch: 0.0591, l_ankle_roll: 0.0442, r_hip_yaw: 0.339, r_hip_roll: 0.014, r_hip_pitch: 0.2596, r_knee: 0.6911, r_ankle_pitch: 0.5229,
    r_ankle_roll: -0.0338}
- beat: 1.25
  pose: {head_pan: -0.0526, head_tilt: -0.2225, l_shoulder_pitch: 1.0894, l_shoulder_roll: 0.7092, l_elbow: 0.9678, r_shoulder_pitch: 1.7534, r_shoulder_roll: -0.251, r_elbow: 2.0541, l_hip_yaw: 0.3345,
    l_hip_roll: -0.0634, l_hip_pitch: 0.6498, l_knee: 0.6217, l_ankle_pitch: 0.0615, l_ankle_roll: 0.0438, r_hip_yaw: 0.3414, r_hip_roll: 0.0139, r_hip_pitch: 0.2568, r_knee: 0.6908, r_ankle_pitch: 0.5235,
    r_ankle_roll: -0.0338}
- beat: 1.375
  pose: {head_pan: -0.0506, head_tilt: -0.2205, l_shoulder_pitch: 1.0924, l_shoulder_roll: 0.7263, l_elbow: 0.9645, r_shoulder_pitch: 1.7615, r_shoulder_roll: -0.247, r_elbow: 2.0551, l_hip_yaw: 0.3391,
    l_hip_roll: -0.0633, l_hip_pitch: 0.6478, l_knee: 0.623, l_ankle_pitch: 0.0637, l_ankle_roll: 0.0433, r_hip_yaw: 0.3459, r_hip_roll: 0.0135, r_hip_pitch: 0.2555, r_knee: 0.6905, r_ankle_pitch: 0.5233,
    r_ankle_roll: -0.0338}
- beat: 1.5
  pose: {head_pan: -0.0495, head_tilt: -0.219, l_shoulder_pitch: 1.1025, l_shoulder_roll: 0.7408, l_elbow: 0.9558, r_shoulder_pitch: 1.7689, r_shoulder_roll: -0.2438, r_elbow: 2.0564, l_hip_yaw: 0.3446,
    l_hip_roll: -0.0623, l_hip_pitch: 0.6465, l_knee: 0.6246, l_ankle_pitch: 0.0658, l_ankle_roll: 0.0425, r_hip_yaw: 0.3513, r_hip_roll: 0.0138, r_hip_pitch: 0.2547, r_knee: 0.6896, r_ankle_pitch: 0.5223,
    r_ankle_roll: -0.0339}
- beat: 1.625
  pose: {head_pan: -0.0494, head_tilt: -0.2183, l_shoulder_pitch: 1.1155, l_shoulder_roll: 0.7467, l_elbow: 0.9479, r_shoulder_pitch: 1.7711, r_shoulder_roll: -0.2424, r_elbow: 2.0569, l_hip_yaw: 0.3501,
    l_hip_roll: -0.0603, l_hip_pitch: 0.6457, l_knee: 0.6269, l_ankle_pitch: 0.0681, l_ankle_roll: 0.0415, r_hip_yaw: 0.3566, r_hip_roll: 0.0152, r_hip_pitch: 0.2537, r_knee: 0.6879, r_ankle_pitch: 0.5209,
    r_ankle_roll: -0.0342}
- beat: 1.75
  pose: {head_pan: -0.0497, head_tilt: -0.2181, l_shoulder_pitch: 1.1246, l_shoulder_roll: 0.7455, l_elbow: 0.9455, r_shoulder_pitch: 1.7685, r_shoulder_roll: -0.242, r_elbow: 2.0557, l_hip_yaw: 0.3551,
    l_hip_roll: -0.0576, l_hip_pitch: 0.6454, l_knee: 0.6294, l_ankle_pitch: 0.0703, l_ankle_roll: 0.0404, r_hip_yaw: 0.3616, r_hip_roll: 0.0172, r_hip_pitch: 0.2527, r_knee: 0.6858, r_ankle_pitch: 0.5192,
    r_ankle_roll: -0.0347}
- beat: 1.875
  pose: {head_pan: -0.0501, head_tilt: -0.2179, l_shoulder_pitch: 1.1278, l_shoulder_roll: 0.7397, l_elbow: 0.9472, r_shoulder_pitch: 1.7652, r_shoulder_roll: -0.242, r_elbow: 2.0535, l_hip_yaw: 0.3587,
    l_hip_roll: -0.0547, l_hip_pitch: 0.6458, l_knee: 0.6318, l_ankle_pitch: 0.072, l_ankle_roll: 0.0394, r_hip_yaw: 0.3651, r_hip_roll: 0.0197, r_hip_pitch: 0.2519, r_knee: 0.6835, r_ankle_pitch: 0.5174,
    r_ankle_roll: -0.0352}
- beat: 2
  pose: {head_pan: -0.0505, head_tilt: -0.2181, l_shoulder_pitch: 1.1285, l_shoulder_roll: 0.7312, l_elbow: 0.9486, r_shoulder_pitch: 1.7644, r_shoulder_roll: -0.2423, r_elbow: 2.0514, l_hip_yaw: 0.3588,
    l_hip_roll: -0.0513, l_hip_pitch: 0.6471, l_knee: 0.634, l_ankle_pitch: 0.0729, l_ankle_roll: 0.0384, r_hip_yaw: 0.3652, r_hip_roll: 0.0231, r_hip_pitch: 0.2508, r_knee: 0.6811, r_ankle_pitch: 0.516,
    r_ankle_roll: -0.0363}
- beat: 2.125
  pose: {head_pan: -0.0508, head_tilt: -0.2192, l_shoulder_pitch: 1.1304, l_shoulder_roll: 0.7184, l_elbow: 0.9478, r_shoulder_pitch: 1.7654, r_shoulder_roll: -0.2429, r_elbow: 2.0504, l_hip_yaw: 0.3514,
    l_hip_roll: -0.0464, l_hip_pitch: 0.6503, l_knee: 0.6363, l_ankle_pitch: 0.0723, l_ankle_roll: 0.0371, r_hip_yaw: 0.3579, r_hip_roll: 0.0289, r_hip_pitch: 0.2488, r_knee: 0.6781, r_ankle_pitch: 0.5155,
    r_ankle_roll: -0.0385}
- beat: 2.25
  pose: {head_pan: -0.0508, head_tilt: -0.2211, l_shoulder_pitch: 1.1345, l_shoulder_roll: 0.6988, l_elbow: 0.9477, r_shoulder_pitch: 1.7656, r_shoulder_roll: -0.2426, r_elbow: 2.0498, l_hip_yaw: 0.3324,
    l_hip_roll: -0.0397, l_hip_pitch: 0.6558, l_knee: 0.6387, l_ankle_pitch: 0.0697, l_ankle_roll: 0.0354, r_hip_yaw: 0.3391, r_hip_roll: 0.0379, r_hip_pitch: 0.2446, r_knee: 0.6745, r_ankle_pitch: 0.5167,
    r_ankle_roll: -0.0424}
- beat: 2.375
  pose: {head_pan: -0.05, head_tilt: -0.2236, l_shoulder_pitch: 1.1381, l_shoulder_roll: 0.6702, l_elbow: 0.9534, r_shoulder_pitch: 1.7633, r_shoulder_roll: -0.2386, r_elbow: 2.0478, l_hip_yaw: 0.2937,
    l_hip_roll: -0.0307, l_hip_pitch: 0.6641, l_knee: 0.6405, l_ankle_pitch: 0.0635, l_ankle_roll: 0.0334, r_hip_yaw: 0.3009, r_hip_roll: 0.0509, r_hip_pitch: 0.2366, r_knee: 0.6708, r_ankle_pitch: 0.5213,
    r_ankle_roll: -0.0486}
- beat: 2.5
  pose: {head_pan: -0.0483, head_tilt: -0.2259, l_shoulder_pitch: 1.1388, l_shoulder_roll: 0.6394, l_elbow: 0.9652, r_shoulder_pitch: 1.7588, r_shoulder_roll: -0.23, r_elbow: 2.0439, l_hip_yaw: 0.2359,
    l_hip_roll: -0.0207, l_hip_pitch: 0.6751, l_knee: 0.6408, l_ankle_pitch: 0.0531, l_ankle_roll: 0.031, r_hip_yaw: 0.2435, r_hip_roll: 0.0662, r_hip_pitch: 0.2255, r_knee: 0.6678, r_ankle_pitch: 0.5298,
    r_ankle_roll: -0.0563}
- beat: 2.625
  pose: {head_pan: -0.0455, head_tilt: -0.2277, l_shoulder_pitch: 1.1337, l_shoulder_roll: 0.6162, l_elbow: 0.9783, r_shoulder_pitch: 1.7516, r_shoulder_roll: -0.2182, r_elbow: 2.04, l_hip_yaw: 0.1556,
    l_hip_roll: -0.0109, l_hip_pitch: 0.6889, l_knee: 0.6372, l_ankle_pitch: 0.0368, l_ankle_roll: 0.028, r_hip_yaw: 0.1638, r_hip_roll: 0.0814, r_hip_pitch: 0.212, r_knee: 0.6673, r_ankle_pitch: 0.5439,
    r_ankle_roll: -0.0646}
- beat: 2.75
  pose: {head_pan: -0.0426, head_tilt: -0.2291, l_shoulder_pitch: 1.1233, l_shoulder_roll: 0.6033, l_elbow: 0.9864, r_shoulder_pitch: 1.7423, r_shoulder_roll: -0.2087, r_elbow: 2.038, l_hip_yaw: 0.0619,
    l_hip_roll: -0.0019, l_hip_pitch: 0.7038, l_knee: 0.6301, l_ankle_pitch: 0.0163, l_ankle_roll: 0.0245, r_hip_yaw: 0.0706, r_hip_roll: 0.0942, r_hip_pitch: 0.1979, r_knee: 0.6697, r_ankle_pitch: 0.5622,
    r_ankle_roll: -0.0721}
- beat: 2.875
  pose: {head_pan: -0.0403, head_tilt: -0.2297, l_shoulder_pitch: 1.1067, l_shoulder_roll: 0.604, l_elbow: 0.9893, r_shoulder_pitch: 1.7325, r_shoulder_roll: -0.2084, r_elbow: 2.039, l_hip_yaw: -0.0383,
    l_hip_roll: 0.0057, l_hip_pitch: 0.7183, l_knee: 0.6196, l_ankle_pitch: -0.0066, l_ankle_roll: 0.0202, r_hip_yaw: -0.0294, r_hip_roll: 0.1027, r_hip_pitch: 0.1839, r_knee: 0.6751, r_ankle_pitch: 0.5838,
    r_ankle_roll: -0.0771}
- beat: 3
  pose: {head_pan: -0.0389, head_tilt: -0.2293, l_shoulder_pitch: 1.0854, l_shoulder_roll: 0.6157, l_elbow: 0.9939, r_shoulder_pitch: 1.7242, r_shoulder_roll: -0.2172, r_elbow: 2.042, l_hip_yaw: -0.1337,
    l_hip_roll: 0.0123, l_hip_pitch: 0.7307, l_knee: 0.6085, l_ankle_pitch: -0.0283, l_ankle_roll: 0.0155, r_hip_yaw: -0.1248, r_hip_roll: 0.1072, r_hip_pitch: 0.1703, r_knee: 0.6815, r_ankle_pitch: 0.6057,
    r_ankle_roll: -0.0798}
- beat: 3.125
  pose: {head_pan: -0.0385, head_tilt: -0.2281, l_shoulder_pitch: 1.0613, l_shoulder_roll: 0.6339, l_elbow: 1.0017, r_shoulder_pitch: 1.7193, r_shoulder_roll: -0.2309, r_elbow: 2.0453, l_hip_yaw: -0.212,
    l_hip_roll: 0.0164, l_hip_pitch: 0.7389, l_knee: 0.5992, l_ankle_pitch: -0.0452, l_ankle_roll: 0.0114, r_hip_yaw: -0.2034, r_hip_roll: 0.1073, r_hip_pitch: 0.1575, r_knee: 0.6872, r_ankle_pitch: 0.6248,
    r_ankle_roll: -0.0799}
- beat: 3.25
  pose: {head_pan: -0.0385, head_tilt: -0.2272, l_shoulder_pitch: 1.0397, l_shoulder_roll: 0.6488, l_elbow: 1.0094, r_shoulder_pitch: 1.7179, r_shoulder_roll: -0.2422, r_elbow: 2.047, l_hip_yaw: -0.2696,
    l_hip_roll: 0.0176, l_hip_pitch: 0.7428, l_knee: 0.5935, l_ankle_pitch: -0.0559, l_ankle_roll: 0.0086, r_hip_yaw: -0.2614, r_hip_roll: 0.1043, r_hip_pitch: 0.1455, r_knee: 0.6913, r_ankle_pitch: 0.6396,
    r_ankle_roll: -0.0784}
- beat: 3.375
  pose: {head_pan: -0.0386, head_tilt: -0.2274, l_shoulder_pitch: 1.0276, l_shoulder_roll: 0.6545, l_elbow: 1.0162, r_shoulder_pitch: 1.7184, r_shoulder_roll: -0.2468, r_elbow: 2.0458, l_hip_yaw: -0.3044,
    l_hip_roll: 0.017, l_hip_pitch: 0.7427, l_knee: 0.5932, l_ankle_pitch: -0.0595, l_ankle_roll: 0.0074, r_hip_yaw: -0.2968, r_hip_roll: 0.1005, r_hip_pitch: 0.1334, r_knee: 0.6921, r_ankle_pitch: 0.6491,
    r_ankle_roll: -0.0765}
- beat: 3.5
  pose: {head_pan: -0.0387, head_tilt: -0.2278, l_shoulder_pitch: 1.0254, l_shoulder_roll: 0.6522, l_elbow: 1.0254, r_shoulder_pitch: 1.7189, r_shoulder_roll: -0.2457, r_elbow: 2.043, l_hip_yaw: -0.3209,
    l_hip_roll: 0.0155, l_hip_pitch: 0.7403, l_knee: 0.597, l_ankle_pitch: -0.0578, l_ankle_roll: 0.0072, r_hip_yaw: -0.3138, r_hip_roll: 0.0975, r_hip_pitch: 0.1222, r_knee: 0.6903, r_ankle_pitch: 0.6539,
    r_ankle_roll: -0.0751}
- beat: 3.625
  pose: {head_pan: -0.0387, head_tilt: -0.228, l_shoulder_pitch: 1.0269, l_shoulder_roll: 0.6456, l_elbow: 1.0387, r_shoulder_pitch: 1.7195, r_shoulder_roll: -0.2429, r_elbow: 2.0421, l_hip_yaw: -0.3217,
    l_hip_roll: 0.0128, l_hip_pitch: 0.7367, l_knee: 0.6015, l_ankle_pitch: -0.0538, l_ankle_roll: 0.0082, r_hip_yaw: -0.315, r_hip_roll: 0.0948, r_hip_pitch: 0.1148, r_knee: 0.6881, r_ankle_pitch: 0.655,
    r_ankle_roll: -0.074}
- beat: 3.75
  pose: {head_pan: -0.0387, head_tilt: -0.2288, l_shoulder_pitch: 1.0267, l_shoulder_roll: 0.64, l_elbow: 1.0511, r_shoulder_pitch: 1.7191, r_shoulder_roll: -0.2429, r_elbow: 2.0447, l_hip_yaw: -0.3101,
    l_hip_roll: 0.0086, l_hip_pitch: 0.7323, l_knee: 0.6052, l_ankle_pitch: -0.0487, l_ankle_roll: 0.0105, r_hip_yaw: -0.3036, r_hip_roll: 0.0918, r_hip_pitch: 0.112, r_knee: 0.6868, r_ankle_pitch: 0.6535,
    r_ankle_roll: -0.073}
- beat: 3.875
  pose: {head_pan: -0.0392, head_tilt: -0.2303, l_shoulder_pitch: 1.0257, l_shoulder_roll: 0.6394, l_elbow: 1.056, r_shoulder_pitch: 1.718, r_shoulder_roll: -0.2476, r_elbow: 2.0496, l_hip_yaw: -0.2898,
    l_hip_roll: 0.0036, l_hip_pitch: 0.7271, l_knee: 0.6088, l_ankle_pitch: -0.0425, l_ankle_roll: 0.0133, r_hip_yaw: -0.2833, r_hip_roll: 0.089, r_hip_pitch: 0.1117, r_knee: 0.6858, r_ankle_pitch: 0.6502,
    r_ankle_roll: -0.0723}
- beat: 4
  pose: {head_pan: -0.0403, head_tilt: -0.2314, l_shoulder_pitch: 1.0251, l_shoulder_roll: 0.643, l_elbow: 1.0538, r_shoulder_pitch: 1.7177, r_shoulder_roll: -0.2551, r_elbow: 2.0534, l_hip_yaw: -0.2645,
    l_hip_roll: -0.0009, l_hip_pitch: 0.7217, l_knee: 0.613, l_ankle_pitch: -0.0352, l_ankle_roll: 0.0162, r_hip_yaw: -0.258, r_hip_roll: 0.087, r_hip_pitch: 0.1125, r_knee: 0.6843, r_ankle_pitch: 0.6455,
    r_ankle_roll: -0.0719}
- beat: 4.125
  pose: {head_pan: -0.0415, head_tilt: -0.2311, l_shoulder_pitch: 1.0237, l_shoulder_roll: 0.6481, l_elbow: 1.0517, r_shoulder_pitch: 1.7196, r_shoulder_roll: -0.262, r_elbow: 2.0537, l_hip_yaw: -0.2377,
    l_hip_roll: -0.0045, l_hip_pitch: 0.7168, l_knee: 0.6168, l_ankle_pitch: -0.0281, l_ankle_roll: 0.0186, r_hip_yaw: -0.2312, r_hip_roll: 0.0857, r_hip_pitch: 0.1145, r_knee: 0.6827, r_ankle_pitch: 0.6403,
    r_ankle_roll: -0.0718}
- beat: 4.25
  pose: {head_pan: -0.0424, head_tilt: -0.2297, l_shoulder_pitch: 1.021, l_shoulder_roll: 0.6536, l_elbow: 1.0528, r_shoulder_pitch: 1.723, r_shoulder_roll: -0.2665, r_elbow: 2.0508, l_hip_yaw: -0.2119,
    l_hip_roll: -0.0073, l_hip_pitch: 0.713, l_knee: 0.6192, l_ankle_pitch: -0.0224, l_ankle_roll: 0.0207, r_hip_yaw: -0.2053, r_hip_roll: 0.085, r_hip_pitch: 0.1184, r_knee: 0.6818, r_ankle_pitch: 0.635,
    r_ankle_roll: -0.0718}
- beat: 4.375
  pose: {head_pan: -0.043, head_tilt: -0.2281, l_shoulder_pitch: 1.0181, l_shoulder_roll: 0.6584, l_elbow: 1.0557, r_shoulder_pitch: 1.7256, r_shoulder_roll: -0.2695, r_elbow: 2.0475, l_hip_yaw: -0.1884,
    l_hip_roll: -0.0096, l_hip_pitch: 0.7102, l_knee: 0.62, l_ankle_pitch: -0.0184, l_ankle_roll: 0.0224, r_hip_yaw: -0.1816, r_hip_roll: 0.0843, r_hip_pitch: 0.1238, r_knee: 0.6818, r_ankle_pitch: 0.6301,
    r_ankle_roll: -0.0717}
- beat: 4.5
  pose: {head_pan: -0.0432, head_tilt: -0.2274, l_shoulder_pitch: 1.0155, l_shoulder_roll: 0.6609, l_elbow: 1.0587, r_shoulder_pitch: 1.7266, r_shoulder_roll: -0.2718, r_elbow: 2.0462, l_hip_yaw: -0.1684,
    l_hip_roll: -0.0119, l_hip_pitch: 0.7083, l_knee: 0.6193, l_ankle_pitch: -0.016, l_ankle_roll: 0.0239, r_hip_yaw: -0.1614, r_hip_roll: 0.0832, r_hip_pitch: 0.1301, r_knee: 0.6828, r_ankle_pitch: 0.626,
    r_ankle_roll: -0.0714}
- beat: 4.625
  pose: {head_pan: -0.0433, head_tilt: -0.2269, l_shoulder_pitch: 1.0137, l_shoulder_roll: 0.6607, l_elbow: 1.0614, r_shoulder_pitch: 1.7271, r_shoulder_roll: -0.2737, r_elbow: 2.0474, l_hip_yaw: -0.1519,
    l_hip_roll: -0.0142, l_hip_pitch: 0.7071, l_knee: 0.6175, l_ankle_pitch: -0.0149, l_ankle_roll: 0.0253, r_hip_yaw: -0.1447, r_hip_roll: 0.0818, r_hip_pitch: 0.1367, r_knee: 0.6844, r_ankle_pitch: 0.6226,
    r_ankle_roll: -0.0709}
- beat: 4.75
  pose: {head_pan: -0.0435, head_tilt: -0.2261, l_shoulder_pitch: 1.014, l_shoulder_roll: 0.6583, l_elbow: 1.0641, r_shoulder_pitch: 1.7288, r_shoulder_roll: -0.275, r_elbow: 2.0507, l_hip_yaw: -0.1387,
    l_hip_roll: -0.0163, l_hip_pitch: 0.7069, l_knee: 0.6146, l_ankle_pitch: -0.0152, l_ankle_roll: 0.0266, r_hip_yaw: -0.1313, r_hip_roll: 0.0803, r_hip_pitch: 0.1439, r_knee: 0.6865, r_ankle_pitch: 0.6198,
    r_ankle_roll: -0.0704}
- beat: 4.875
  pose: {head_pan: -0.0436, head_tilt: -0.2247, l_shoulder_pitch: 1.0165, l_shoulder_roll: 0.6567, l_elbow: 1.0662, r_shoulder_pitch: 1.7319, r_shoulder_roll: -0.2758, r_elbow: 2.0543, l_hip_yaw: -0.1265,
    l_hip_roll: -0.0181, l_hip_pitch: 0.7073, l_knee: 0.611, l_ankle_pitch: -0.0163, l_ankle_roll: 0.0276, r_hip_yaw: -0.1187, r_hip_roll: 0.079, r_hip_pitch: 0.152, r_knee: 0.689, r_ankle_pitch: 0.6171,
    r_ankle_roll: -0.0699}
- beat: 5
  pose: {head_pan: -0.0438, head_tilt: -0.2224, l_shoulder_pitch: 1.0223, l_shoulder_roll: 0.6595, l_elbow: 1.0674, r_shoulder_pitch: 1.7359, r_shoulder_roll: -0.2762, r_elbow: 2.0572, l_hip_yaw: -0.1127,
    l_hip_roll: -0.0194, l_hip_pitch: 0.7082, l_knee: 0.6076, l_ankle_pitch: -0.0173, l_ankle_roll: 0.0284, r_hip_yaw: -0.1046, r_hip_roll: 0.0783, r_hip_pitch: 0.1608, r_knee: 0.691, r_ankle_pitch: 0.6137,
    r_ankle_roll: -0.0696}
- beat: 5.125
  pose: {head_pan: -0.0445, head_tilt: -0.2198, l_shoulder_pitch: 1.0303, l_shoulder_roll: 0.6662, l_elbow: 1.0688, r_shoulder_pitch: 1.7397, r_shoulder_roll: -0.2772, r_elbow: 2.0602, l_hip_yaw: -0.0963,
    l_hip_roll: -0.0197, l_hip_pitch: 0.7093, l_knee: 0.6052, l_ankle_pitch: -0.0173, l_ankle_roll: 0.0289, r_hip_yaw: -0.0877, r_hip_roll: 0.0784, r_hip_pitch: 0.1698, r_knee: 0.6919, r_ankle_pitch: 0.6091,
    r_ankle_roll: -0.0696}
- beat: 5.25
  pose: {head_pan: -0.046, head_tilt: -0.2175, l_shoulder_pitch: 1.0389, l_shoulder_roll: 0.6736, l_elbow: 1.0706, r_shoulder_pitch: 1.7415, r_shoulder_roll: -0.2798, r_elbow: 2.0632, l_hip_yaw: -0.0778,
    l_hip_roll: -0.0186, l_hip_pitch: 0.7105, l_knee: 0.6046, l_ankle_pitch: -0.0161, l_ankle_roll: 0.0289, r_hip_yaw: -0.0689, r_hip_roll: 0.0799, r_hip_pitch: 0.1777, r_knee: 0.6911, r_ankle_pitch: 0.6034,
    r_ankle_roll: -0.0701}
- beat: 5.375
  pose: {head_pan: -0.0474, head_tilt: -0.2161, l_shoulder_pitch: 1.045, l_shoulder_roll: 0.6785, l_elbow: 1.0726, r_shoulder_pitch: 1.7413, r_shoulder_roll: -0.2827, r_elbow: 2.0647, l_hip_yaw: -0.0599,
    l_hip_roll: -0.0174, l_hip_pitch: 0.7109, l_knee: 0.6054, l_ankle_pitch: -0.0137, l_ankle_roll: 0.0288, r_hip_yaw: -0.0508, r_hip_roll: 0.0814, r_hip_pitch: 0.1836, r_knee: 0.6895, r_ankle_pitch: 0.598,
    r_ankle_roll: -0.0704}
- beat: 5.5
  pose: {head_pan: -0.0481, head_tilt: -0.2147, l_shoulder_pitch: 1.0453, l_shoulder_roll: 0.6797, l_elbow: 1.0751, r_shoulder_pitch: 1.7403, r_shoulder_roll: -0.2843, r_elbow: 2.0635, l_hip_yaw: -0.0448,
    l_hip_roll: -0.018, l_hip_pitch: 0.7094, l_knee: 0.6067, l_ankle_pitch: -0.0107, l_ankle_roll: 0.0294, r_hip_yaw: -0.0356, r_hip_roll: 0.081, r_hip_pitch: 0.1865, r_knee: 0.6885, r_ankle_pitch: 0.5943,
    r_ankle_roll: -0.0701}
- beat: 5.625
  pose: {head_pan: -0.0484, head_tilt: -0.2127, l_shoulder_pitch: 1.0412, l_shoulder_roll: 0.6783, l_elbow: 1.0778, r_shoulder_pitch: 1.7385, r_shoulder_roll: -0.2842, r_elbow: 2.0609, l_hip_yaw: -0.0333,
    l_hip_roll: -0.0208, l_hip_pitch: 0.7066, l_knee: 0.6073, l_ankle_pitch: -0.008, l_ankle_roll: 0.0306, r_hip_yaw: -0.0242, r_hip_roll: 0.0784, r_hip_pitch: 0.1879, r_knee: 0.6891, r_ankle_pitch: 0.5927,
    r_ankle_roll: -0.069}
- beat: 5.75
  pose: {head_pan: -0.0485, head_tilt: -0.2102, l_shoulder_pitch: 1.036, l_shoulder_roll: 0.6748, l_elbow: 1.0796, r_shoulder_pitch: 1.7341, r_shoulder_roll: -0.2832, r_elbow: 2.0583, l_hip_yaw: -0.0261,
    l_hip_roll: -0.0247, l_hip_pitch: 0.7038, l_knee: 0.6066, l_ankle_pitch: -0.0067, l_ankle_roll: 0.0322, r_hip_yaw: -0.0171, r_hip_roll: 0.0746, r_hip_pitch: 0.189, r_knee: 0.691, r_ankle_pitch: 0.5926,
    r_ankle_roll: -0.0675}
- beat: 5.875
  pose: {head_pan: -0.0484, head_tilt: -0.2082, l_shoulder_pitch: 1.0299, l_shoulder_roll: 0.6709, l_elbow: 1.08, r_shoulder_pitch: 1.7277, r_shoulder_roll: -0.282, r_elbow: 2.056, l_hip_yaw: -0.0229, l_hip_roll: -0.0289,
    l_hip_pitch: 0.7015, l_knee: 0.6046, l_ankle_pitch: -0.0069, l_ankle_roll: 0.0338, r_hip_yaw: -0.0139, r_hip_roll: 0.0704, r_hip_pitch: 0.1904, r_knee: 0.6939, r_ankle_pitch: 0.5936, r_ankle_roll: -0.0659}
- beat: 6
  pose: {head_pan: -0.0477, head_tilt: -0.2068, l_shoulder_pitch: 1.022, l_shoulder_roll: 0.6692, l_elbow: 1.0791, r_shoulder_pitch: 1.7234, r_shoulder_roll: -0.2803, r_elbow: 2.0538, l_hip_yaw: -0.0227,
    l_hip_roll: -0.0333, l_hip_pitch: 0.6998, l_knee: 0.6017, l_ankle_pitch: -0.0081, l_ankle_roll: 0.0354, r_hip_yaw: -0.0137, r_hip_roll: 0.066, r_hip_pitch: 0.1921, r_knee: 0.6975, r_ankle_pitch: 0.5955,
    r_ankle_roll: -0.0643}
- beat: 6.125
  pose: {head_pan: -0.0469, head_tilt: -0.2054, l_shoulder_pitch: 1.0155, l_shoulder_roll: 0.6717, l_elbow: 1.0776, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.278, r_elbow: 2.0514, l_hip_yaw: -0.0234,
    l_hip_roll: -0.0365, l_hip_pitch: 0.6995, l_knee: 0.5984, l_ankle_pitch: -0.0101, l_ankle_roll: 0.0365, r_hip_yaw: -0.0143, r_hip_roll: 0.0628, r_hip_pitch: 0.195, r_knee: 0.7007, r_ankle_pitch: 0.5968,
    r_ankle_roll: -0.0633}
- beat: 6.25
  pose: {head_pan: -0.0465, head_tilt: -0.204, l_shoulder_pitch: 1.0144, l_shoulder_roll: 0.678, l_elbow: 1.0745, r_shoulder_pitch: 1.7246, r_shoulder_roll: -0.2753, r_elbow: 2.0483, l_hip_yaw: -0.0232,
    l_hip_roll: -0.0369, l_hip_pitch: 0.7011, l_knee: 0.5958, l_ankle_pitch: -0.0123, l_ankle_roll: 0.0365, r_hip_yaw: -0.014, r_hip_roll: 0.0624, r_hip_pitch: 0.1988, r_knee: 0.7022, r_ankle_pitch: 0.5966,
    r_ankle_roll: -0.0633}
- beat: 6.375
  pose: {head_pan: -0.0468, head_tilt: -0.2033, l_shoulder_pitch: 1.0197, l_shoulder_roll: 0.6859, l_elbow: 1.0688, r_shoulder_pitch: 1.7266, r_shoulder_roll: -0.2728, r_elbow: 2.0445, l_hip_yaw: -0.0216,
    l_hip_roll: -0.0344, l_hip_pitch: 0.7037, l_knee: 0.5952, l_ankle_pitch: -0.0134, l_ankle_roll: 0.0355, r_hip_yaw: -0.0121, r_hip_roll: 0.0649, r_hip_pitch: 0.2019, r_knee: 0.7014, r_ankle_pitch: 0.5947,
    r_ankle_roll: -0.0643}
- beat: 6.5
  pose: {head_pan: -0.0475, head_tilt: -0.2034, l_shoulder_pitch: 1.027, l_shoulder_roll: 0.6925, l_elbow: 1.0633, r_shoulder_pitch: 1.728, r_shoulder_roll: -0.2707, r_elbow: 2.0414, l_hip_yaw: -0.0189,
    l_hip_roll: -0.0303, l_hip_pitch: 0.7063, l_knee: 0.5964, l_ankle_pitch: -0.0133, l_ankle_roll: 0.0339, r_hip_yaw: -0.0093, r_hip_roll: 0.0689, r_hip_pitch: 0.2036, r_knee: 0.6987, r_ankle_pitch: 0.592,
    r_ankle_roll: -0.0658}
- beat: 6.625
  pose: {head_pan: -0.0482, head_tilt: -0.204, l_shoulder_pitch: 1.0315, l_shoulder_roll: 0.6964, l_elbow: 1.0616, r_shoulder_pitch: 1.7286, r_shoulder_roll: -0.2698, r_elbow: 2.041, l_hip_yaw: -0.0155,
    l_hip_roll: -0.026, l_hip_pitch: 0.7083, l_knee: 0.5987, l_ankle_pitch: -0.0122, l_ankle_roll: 0.0323, r_hip_yaw: -0.0058, r_hip_roll: 0.0733, r_hip_pitch: 0.2039, r_knee: 0.6953, r_ankle_pitch: 0.5891,
    r_ankle_roll: -0.0674}
- beat: 6.75
  pose: {head_pan: -0.0488, head_tilt: -0.2043, l_shoulder_pitch: 1.0324, l_shoulder_roll: 0.6985, l_elbow: 1.0634, r_shoulder_pitch: 1.7288, r_shoulder_roll: -0.2698, r_elbow: 2.0434, l_hip_yaw: -0.0116,
    l_hip_roll: -0.0222, l_hip_pitch: 0.7099, l_knee: 0.601, l_ankle_pitch: -0.0108, l_ankle_roll: 0.031, r_hip_yaw: -0.0019, r_hip_roll: 0.077, r_hip_pitch: 0.2041, r_knee: 0.6921, r_ankle_pitch: 0.5864,
    r_ankle_roll: -0.0687}
- beat: 6.875
  pose: {head_pan: -0.0494, head_tilt: -0.2038, l_shoulder_pitch: 1.0308, l_shoulder_roll: 0.6988, l_elbow: 1.0663, r_shoulder_pitch: 1.7292, r_shoulder_roll: -0.2711, r_elbow: 2.0478, l_hip_yaw: -0.0074,
    l_hip_roll: -0.0195, l_hip_pitch: 0.711, l_knee: 0.6029, l_ankle_pitch: -0.0095, l_ankle_roll: 0.0301, r_hip_yaw: 0.0024, r_hip_roll: 0.0796, r_hip_pitch: 0.2045, r_knee: 0.6896, r_ankle_pitch: 0.584,
    r_ankle_roll: -0.0695}
- beat: 7
  pose: {head_pan: -0.0501, head_tilt: -0.2025, l_shoulder_pitch: 1.0291, l_shoulder_roll: 0.6976, l_elbow: 1.0678, r_shoulder_pitch: 1.7306, r_shoulder_roll: -0.2737, r_elbow: 2.0526, l_hip_yaw: -0.0033,
    l_hip_roll: -0.0179, l_hip_pitch: 0.7116, l_knee: 0.6042, l_ankle_pitch: -0.0084, l_ankle_roll: 0.0296, r_hip_yaw: 0.0065, r_hip_roll: 0.0812, r_hip_pitch: 0.2051, r_knee: 0.6879, r_ankle_pitch: 0.5821,
    r_ankle_roll: -0.0699}
- beat: 7.125
  pose: {head_pan: -0.0506, head_tilt: -0.2006, l_shoulder_pitch: 1.0283, l_shoulder_roll: 0.6947, l_elbow: 1.0677, r_shoulder_pitch: 1.7334, r_shoulder_roll: -0.2774, r_elbow: 2.0561, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0179, l_hip_pitch: 0.7113, l_knee: 0.6047, l_ankle_pitch: -0.0076, l_ankle_roll: 0.0298, r_hip_yaw: 0.0098, r_hip_roll: 0.0811, r_hip_pitch: 0.2054, r_knee: 0.6874, r_ankle_pitch: 0.5813,
    r_ankle_roll: -0.0698}
- beat: 7.25
  pose: {head_pan: -0.051, head_tilt: -0.1985, l_shoulder_pitch: 1.0272, l_shoulder_roll: 0.6913, l_elbow: 1.0676, r_shoulder_pitch: 1.7359, r_shoulder_roll: -0.2808, r_elbow: 2.0573, l_hip_yaw: 0.0022,
    l_hip_roll: -0.0194, l_hip_pitch: 0.71, l_knee: 0.6049, l_ankle_pitch: -0.0068, l_ankle_roll: 0.0304, r_hip_yaw: 0.0119, r_hip_roll: 0.0797, r_hip_pitch: 0.2051, r_knee: 0.6879, r_ankle_pitch: 0.5814,
    r_ankle_roll: -0.0691}
- beat: 7.375
  pose: {head_pan: -0.0511, head_tilt: -0.1973, l_shoulder_pitch: 1.025, l_shoulder_roll: 0.6892, l_elbow: 1.0673, r_shoulder_pitch: 1.7361, r_shoulder_roll: -0.2832, r_elbow: 2.0556, l_hip_yaw: 0.0033,
    l_hip_roll: -0.0219, l_hip_pitch: 0.7069, l_knee: 0.606, l_ankle_pitch: -0.0048, l_ankle_roll: 0.0314, r_hip_yaw: 0.0129, r_hip_roll: 0.0772, r_hip_pitch: 0.2022, r_knee: 0.6885, r_ankle_pitch: 0.5827,
    r_ankle_roll: -0.0682}
- beat: 7.5
  pose: {head_pan: -0.0512, head_tilt: -0.1972, l_shoulder_pitch: 1.022, l_shoulder_roll: 0.689, l_elbow: 1.0658, r_shoulder_pitch: 1.7344, r_shoulder_roll: -0.2853, r_elbow: 2.0525, l_hip_yaw: 0.0038,
    l_hip_roll: -0.0245, l_hip_pitch: 0.7019, l_knee: 0.6094, l_ankle_pitch: -0.0008, l_ankle_roll: 0.0324, r_hip_yaw: 0.0129, r_hip_roll: 0.0747, r_hip_pitch: 0.1954, r_knee: 0.6883, r_ankle_pitch: 0.5848,
    r_ankle_roll: -0.0672}
- beat: 7.625
  pose: {head_pan: -0.0514, head_tilt: -0.1984, l_shoulder_pitch: 1.0187, l_shoulder_roll: 0.6903, l_elbow: 1.0628, r_shoulder_pitch: 1.7321, r_shoulder_roll: -0.2878, r_elbow: 2.0493, l_hip_yaw: 0.0035,
    l_hip_roll: -0.0264, l_hip_pitch: 0.6945, l_knee: 0.6169, l_ankle_pitch: 0.0066, l_ankle_roll: 0.0331, r_hip_yaw: 0.0119, r_hip_roll: 0.0729, r_hip_pitch: 0.1827, r_knee: 0.6859, r_ankle_pitch: 0.5877,
    r_ankle_roll: -0.0666}
- beat: 7.75
  pose: {head_pan: -0.0515, head_tilt: -0.2003, l_shoulder_pitch: 1.0144, l_shoulder_roll: 0.6919, l_elbow: 1.0598, r_shoulder_pitch: 1.729, r_shoulder_roll: -0.2902, r_elbow: 2.0465, l_hip_yaw: 0.0027,
    l_hip_roll: -0.0274, l_hip_pitch: 0.6854, l_knee: 0.6277, l_ankle_pitch: 0.0167, l_ankle_roll: 0.0334, r_hip_yaw: 0.0101, r_hip_roll: 0.072, r_hip_pitch: 0.1654, r_knee: 0.6818, r_ankle_pitch: 0.591,
    r_ankle_roll: -0.0663}
- beat: 7.875
  pose: {head_pan: -0.0513, head_tilt: -0.2025, l_shoulder_pitch: 1.0084, l_shoulder_roll: 0.6932, l_elbow: 1.0586, r_shoulder_pitch: 1.7244, r_shoulder_roll: -0.292, r_elbow: 2.0442, l_hip_yaw: 0.0017,
    l_hip_roll: -0.0275, l_hip_pitch: 0.6761, l_knee: 0.6398, l_ankle_pitch: 0.0277, l_ankle_roll: 0.0334, r_hip_yaw: 0.0081, r_hip_roll: 0.072, r_hip_pitch: 0.1467, r_knee: 0.6769, r_ankle_pitch: 0.5943,
    r_ankle_roll: -0.0663}
- beat: 8
  pose: {head_pan: -0.051, head_tilt: -0.2046, l_shoulder_pitch: 1.0019, l_shoulder_roll: 0.6939, l_elbow: 1.0592, r_shoulder_pitch: 1.7189, r_shoulder_roll: -0.2936, r_elbow: 2.0428, l_hip_yaw: 0.0009,
    l_hip_roll: -0.027, l_hip_pitch: 0.6682, l_knee: 0.6512, l_ankle_pitch: 0.0377, l_ankle_roll: 0.0332, r_hip_yaw: 0.0063, r_hip_roll: 0.0727, r_hip_pitch: 0.13, r_knee: 0.6722, r_ankle_pitch: 0.597,
    r_ankle_roll: -0.0666}
- beat: 8.125
  pose: {head_pan: -0.0507, head_tilt: -0.2061, l_shoulder_pitch: 0.9967, l_shoulder_roll: 0.6937, l_elbow: 1.0612, r_shoulder_pitch: 1.7152, r_shoulder_roll: -0.2965, r_elbow: 2.0438, l_hip_yaw: 0.0001,
    l_hip_roll: -0.0258, l_hip_pitch: 0.6628, l_knee: 0.6602, l_ankle_pitch: 0.0453, l_ankle_roll: 0.0328, r_hip_yaw: 0.0049, r_hip_roll: 0.074, r_hip_pitch: 0.1175, r_knee: 0.6682, r_ankle_pitch: 0.5987,
    r_ankle_roll: -0.067}
- beat: 8.25
  pose: {head_pan: -0.0505, head_tilt: -0.2066, l_shoulder_pitch: 0.9944, l_shoulder_roll: 0.6931, l_elbow: 1.0639, r_shoulder_pitch: 1.7155, r_shoulder_roll: -0.3009, r_elbow: 2.0472, l_hip_yaw: -0.0008,
    l_hip_roll: -0.0242, l_hip_pitch: 0.6604, l_knee: 0.6659, l_ankle_pitch: 0.0497, l_ankle_roll: 0.0323, r_hip_yaw: 0.0037, r_hip_roll: 0.0755, r_hip_pitch: 0.1103, r_knee: 0.6653, r_ankle_pitch: 0.5994,
    r_ankle_roll: -0.0675}
- beat: 8.375
  pose: {head_pan: -0.0502, head_tilt: -0.206, l_shoulder_pitch: 0.9953, l_shoulder_roll: 0.6928, l_elbow: 1.0669, r_shoulder_pitch: 1.7193, r_shoulder_roll: -0.306, r_elbow: 2.0508, l_hip_yaw: -0.0021,
    l_hip_roll: -0.023, l_hip_pitch: 0.6605, l_knee: 0.6677, l_ankle_pitch: 0.0507, l_ankle_roll: 0.0319, r_hip_yaw: 0.0022, r_hip_roll: 0.0768, r_hip_pitch: 0.1083, r_knee: 0.664, r_ankle_pitch: 0.5994,
    r_ankle_roll: -0.0679}
- beat: 8.5
  pose: {head_pan: -0.0496, head_tilt: -0.2043, l_shoulder_pitch: 0.9979, l_shoulder_roll: 0.6922, l_elbow: 1.0705, r_shoulder_pitch: 1.7238, r_shoulder_roll: -0.3105, r_elbow: 2.0525, l_hip_yaw: -0.0042,
    l_hip_roll: -0.0226, l_hip_pitch: 0.6628, l_knee: 0.6656, l_ankle_pitch: 0.0484, l_ankle_roll: 0.0318, r_hip_yaw: 0.0003, r_hip_roll: 0.0772, r_hip_pitch: 0.1112, r_knee: 0.6645, r_ankle_pitch: 0.599,
    r_ankle_roll: -0.068}
- beat: 8.625
  pose: {head_pan: -0.0489, head_tilt: -0.2024, l_shoulder_pitch: 0.9994, l_shoulder_roll: 0.6915, l_elbow: 1.0744, r_shoulder_pitch: 1.7266, r_shoulder_roll: -0.3137, r_elbow: 2.0517, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0234, l_hip_pitch: 0.6658, l_knee: 0.6606, l_ankle_pitch: 0.0439, l_ankle_roll: 0.0322, r_hip_yaw: -0.0017, r_hip_roll: 0.0763, r_hip_pitch: 0.117, r_knee: 0.6666, r_ankle_pitch: 0.5988,
    r_ankle_roll: -0.0677}
- beat: 8.75
  pose: {head_pan: -0.0483, head_tilt: -0.201, l_shoulder_pitch: 0.9987, l_shoulder_roll: 0.6919, l_elbow: 1.0773, r_shoulder_pitch: 1.726, r_shoulder_roll: -0.3148, r_elbow: 2.0492, l_hip_yaw: -0.0088,
    l_hip_roll: -0.0251, l_hip_pitch: 0.6689, l_knee: 0.6543, l_ankle_pitch: 0.0385, l_ankle_roll: 0.0328, r_hip_yaw: -0.0035, r_hip_roll: 0.0746, r_hip_pitch: 0.1243, r_knee: 0.6697, r_ankle_pitch: 0.5986,
    r_ankle_roll: -0.0671}
- beat: 8.875
  pose: {head_pan: -0.048, head_tilt: -0.2, l_shoulder_pitch: 0.9975, l_shoulder_roll: 0.6934, l_elbow: 1.0779, r_shoulder_pitch: 1.724, r_shoulder_roll: -0.3146, r_elbow: 2.0471, l_hip_yaw: -0.0102, l_hip_roll: -0.0268,
    l_hip_pitch: 0.672, l_knee: 0.6479, l_ankle_pitch: 0.0332, l_ankle_roll: 0.0333, r_hip_yaw: -0.0045, r_hip_roll: 0.0728, r_hip_pitch: 0.1319, r_knee: 0.6729, r_ankle_pitch: 0.5984, r_ankle_roll: -0.0665}
- beat: 9
  pose: {head_pan: -0.0479, head_tilt: -0.1988, l_shoulder_pitch: 0.9987, l_shoulder_roll: 0.6949, l_elbow: 1.0762, r_shoulder_pitch: 1.7235, r_shoulder_roll: -0.3137, r_elbow: 2.0462, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0281, l_hip_pitch: 0.6753, l_knee: 0.6416, l_ankle_pitch: 0.028, l_ankle_roll: 0.0337, r_hip_yaw: -0.0044, r_hip_roll: 0.0716, r_hip_pitch: 0.14, r_knee: 0.676, r_ankle_pitch: 0.5978,
    r_ankle_roll: -0.0661}
- beat: 9.125
  pose: {head_pan: -0.0479, head_tilt: -0.1973, l_shoulder_pitch: 1.0023, l_shoulder_roll: 0.6955, l_elbow: 1.0749, r_shoulder_pitch: 1.7248, r_shoulder_roll: -0.3127, r_elbow: 2.0461, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0289, l_hip_pitch: 0.6791, l_knee: 0.6353, l_ankle_pitch: 0.0226, l_ankle_roll: 0.034, r_hip_yaw: -0.0035, r_hip_roll: 0.0707, r_hip_pitch: 0.1488, r_knee: 0.6789, r_ankle_pitch: 0.5966,
    r_ankle_roll: -0.0658}
- beat: 9.25
  pose: {head_pan: -0.0479, head_tilt: -0.1955, l_shoulder_pitch: 1.0077, l_shoulder_roll: 0.6954, l_elbow: 1.0764, r_shoulder_pitch: 1.7267, r_shoulder_roll: -0.3113, r_elbow: 2.0465, l_hip_yaw: -0.0084,
    l_hip_roll: -0.0292, l_hip_pitch: 0.6834, l_knee: 0.629, l_ankle_pitch: 0.0173, l_ankle_roll: 0.0341, r_hip_yaw: -0.0013, r_hip_roll: 0.0703, r_hip_pitch: 0.1585, r_knee: 0.6817, r_ankle_pitch: 0.595,
    r_ankle_roll: -0.0656}
- beat: 9.375
  pose: {head_pan: -0.0479, head_tilt: -0.194, l_shoulder_pitch: 1.0138, l_shoulder_roll: 0.6945, l_elbow: 1.0792, r_shoulder_pitch: 1.7275, r_shoulder_roll: -0.3098, r_elbow: 2.0465, l_hip_yaw: -0.0057,
    l_hip_roll: -0.0294, l_hip_pitch: 0.6873, l_knee: 0.6234, l_ankle_pitch: 0.0125, l_ankle_roll: 0.0343, r_hip_yaw: 0.0019, r_hip_roll: 0.07, r_hip_pitch: 0.1677, r_knee: 0.6842, r_ankle_pitch: 0.5931,
    r_ankle_roll: -0.0655}
- beat: 9.5
  pose: {head_pan: -0.048, head_tilt: -0.1931, l_shoulder_pitch: 1.0187, l_shoulder_roll: 0.6926, l_elbow: 1.082, r_shoulder_pitch: 1.7258, r_shoulder_roll: -0.3085, r_elbow: 2.0458, l_hip_yaw: -0.0018,
    l_hip_roll: -0.0293, l_hip_pitch: 0.6901, l_knee: 0.6196, l_ankle_pitch: 0.0095, l_ankle_roll: 0.0343, r_hip_yaw: 0.0062, r_hip_roll: 0.0701, r_hip_pitch: 0.1748, r_knee: 0.6858, r_ankle_pitch: 0.5911,
    r_ankle_roll: -0.0654}
- beat: 9.625
  pose: {head_pan: -0.0482, head_tilt: -0.1927, l_shoulder_pitch: 1.0215, l_shoulder_roll: 0.6905, l_elbow: 1.0843, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.3078, r_elbow: 2.0447, l_hip_yaw: 0.0032,
    l_hip_roll: -0.0291, l_hip_pitch: 0.6915, l_knee: 0.6178, l_ankle_pitch: 0.0083, l_ankle_roll: 0.0343, r_hip_yaw: 0.0114, r_hip_roll: 0.0703, r_hip_pitch: 0.1793, r_knee: 0.6864, r_ankle_pitch: 0.5893,
    r_ankle_roll: -0.0653}
- beat: 9.75
  pose: {head_pan: -0.0483, head_tilt: -0.1925, l_shoulder_pitch: 1.0214, l_shoulder_roll: 0.6888, l_elbow: 1.0868, r_shoulder_pitch: 1.7209, r_shoulder_roll: -0.3079, r_elbow: 2.0438, l_hip_yaw: 0.009,
    l_hip_roll: -0.0286, l_hip_pitch: 0.6916, l_knee: 0.6181, l_ankle_pitch: 0.0091, l_ankle_roll: 0.0343, r_hip_yaw: 0.0172, r_hip_roll: 0.0706, r_hip_pitch: 0.1811, r_knee: 0.6859, r_ankle_pitch: 0.5875,
    r_ankle_roll: -0.0653}
- beat: 9.875
  pose: {head_pan: -0.0485, head_tilt: -0.1925, l_shoulder_pitch: 1.0199, l_shoulder_roll: 0.6883, l_elbow: 1.09, r_shoulder_pitch: 1.7189, r_shoulder_roll: -0.3081, r_elbow: 2.0431, l_hip_yaw: 0.0151,
    l_hip_roll: -0.0276, l_hip_pitch: 0.6913, l_knee: 0.6197, l_ankle_pitch: 0.0108, l_ankle_roll: 0.034, r_hip_yaw: 0.0233, r_hip_roll: 0.0716, r_hip_pitch: 0.1816, r_knee: 0.6846, r_ankle_pitch: 0.5856,
    r_ankle_roll: -0.0655}
- beat: 10
  pose: {head_pan: -0.0487, head_tilt: -0.1927, l_shoulder_pitch: 1.018, l_shoulder_roll: 0.6885, l_elbow: 1.0936, r_shoulder_pitch: 1.7153, r_shoulder_roll: -0.3073, r_elbow: 2.0424, l_hip_yaw: 0.021,
    l_hip_roll: -0.0252, l_hip_pitch: 0.6916, l_knee: 0.622, l_ankle_pitch: 0.0129, l_ankle_roll: 0.0332, r_hip_yaw: 0.0292, r_hip_roll: 0.0739, r_hip_pitch: 0.1817, r_knee: 0.6823, r_ankle_pitch: 0.5833,
    r_ankle_roll: -0.0662}
- beat: 10.125
  pose: {head_pan: -0.0486, head_tilt: -0.1933, l_shoulder_pitch: 1.0151, l_shoulder_roll: 0.6879, l_elbow: 1.0963, r_shoulder_pitch: 1.711, r_shoulder_roll: -0.3058, r_elbow: 2.0419, l_hip_yaw: 0.0261,
    l_hip_roll: -0.0223, l_hip_pitch: 0.6922, l_knee: 0.6247, l_ankle_pitch: 0.0149, l_ankle_roll: 0.0322, r_hip_yaw: 0.0343, r_hip_roll: 0.0767, r_hip_pitch: 0.1814, r_knee: 0.6797, r_ankle_pitch: 0.5809,
    r_ankle_roll: -0.0671}
- beat: 10.25
  pose: {head_pan: -0.0483, head_tilt: -0.1942, l_shoulder_pitch: 1.0104, l_shoulder_roll: 0.6862, l_elbow: 1.0973, r_shoulder_pitch: 1.7094, r_shoulder_roll: -0.3044, r_elbow: 2.0423, l_hip_yaw: 0.03,
    l_hip_roll: -0.02, l_hip_pitch: 0.6921, l_knee: 0.6274, l_ankle_pitch: 0.017, l_ankle_roll: 0.0315, r_hip_yaw: 0.0381, r_hip_roll: 0.079, r_hip_pitch: 0.1802, r_knee: 0.6774, r_ankle_pitch: 0.5792,
    r_ankle_roll: -0.0678}
- beat: 10.375
  pose: {head_pan: -0.0481, head_tilt: -0.1949, l_shoulder_pitch: 1.0053, l_shoulder_roll: 0.6849, l_elbow: 1.0971, r_shoulder_pitch: 1.7116, r_shoulder_roll: -0.3033, r_elbow: 2.0436, l_hip_yaw: 0.033,
    l_hip_roll: -0.0186, l_hip_pitch: 0.6915, l_knee: 0.6298, l_ankle_pitch: 0.0191, l_ankle_roll: 0.031, r_hip_yaw: 0.0411, r_hip_roll: 0.0803, r_hip_pitch: 0.1786, r_knee: 0.6756, r_ankle_pitch: 0.5782,
    r_ankle_roll: -0.0682}
- beat: 10.5
  pose: {head_pan: -0.0482, head_tilt: -0.1956, l_shoulder_pitch: 1.0031, l_shoulder_roll: 0.6848, l_elbow: 1.0959, r_shoulder_pitch: 1.7157, r_shoulder_roll: -0.3019, r_elbow: 2.0441, l_hip_yaw: 0.0357,
    l_hip_roll: -0.0177, l_hip_pitch: 0.691, l_knee: 0.6315, l_ankle_pitch: 0.0207, l_ankle_roll: 0.0307, r_hip_yaw: 0.0437, r_hip_roll: 0.0811, r_hip_pitch: 0.1776, r_knee: 0.6744, r_ankle_pitch: 0.5774,
    r_ankle_roll: -0.0684}
- beat: 10.625
  pose: {head_pan: -0.0484, head_tilt: -0.196, l_shoulder_pitch: 1.0055, l_shoulder_roll: 0.686, l_elbow: 1.0939, r_shoulder_pitch: 1.7194, r_shoulder_roll: -0.2992, r_elbow: 2.0424, l_hip_yaw: 0.0381,
    l_hip_roll: -0.017, l_hip_pitch: 0.6911, l_knee: 0.6322, l_ankle_pitch: 0.0214, l_ankle_roll: 0.0304, r_hip_yaw: 0.0461, r_hip_roll: 0.0818, r_hip_pitch: 0.1777, r_knee: 0.6737, r_ankle_pitch: 0.5765,
    r_ankle_roll: -0.0687}
- beat: 10.75
  pose: {head_pan: -0.0484, head_tilt: -0.1959, l_shoulder_pitch: 1.0104, l_shoulder_roll: 0.6875, l_elbow: 1.0927, r_shoulder_pitch: 1.7215, r_shoulder_roll: -0.2955, r_elbow: 2.0389, l_hip_yaw: 0.04,
    l_hip_roll: -0.0164, l_hip_pitch: 0.6916, l_knee: 0.6321, l_ankle_pitch: 0.0213, l_ankle_roll: 0.0302, r_hip_yaw: 0.048, r_hip_roll: 0.0823, r_hip_pitch: 0.1789, r_knee: 0.6735, r_ankle_pitch: 0.5757,
    r_ankle_roll: -0.0689}
- beat: 10.875
  pose: {head_pan: -0.0485, head_tilt: -0.1953, l_shoulder_pitch: 1.0144, l_shoulder_roll: 0.6875, l_elbow: 1.0935, r_shoulder_pitch: 1.7221, r_shoulder_roll: -0.2925, r_elbow: 2.0363, l_hip_yaw: 0.0409,
    l_hip_roll: -0.0162, l_hip_pitch: 0.6924, l_knee: 0.6312, l_ankle_pitch: 0.0205, l_ankle_roll: 0.0301, r_hip_yaw: 0.049, r_hip_roll: 0.0824, r_hip_pitch: 0.1806, r_knee: 0.6738, r_ankle_pitch: 0.5752,
    r_ankle_roll: -0.0689}
- beat: 11
  pose: {head_pan: -0.0486, head_tilt: -0.1947, l_shoulder_pitch: 1.0156, l_shoulder_roll: 0.6859, l_elbow: 1.0952, r_shoulder_pitch: 1.7231, r_shoulder_roll: -0.2916, r_elbow: 2.0361, l_hip_yaw: 0.0406,
    l_hip_roll: -0.0166, l_hip_pitch: 0.6931, l_knee: 0.6297, l_ankle_pitch: 0.0193, l_ankle_roll: 0.0302, r_hip_yaw: 0.0488, r_hip_roll: 0.0821, r_hip_pitch: 0.1824, r_knee: 0.6745, r_ankle_pitch: 0.5751,
    r_ankle_roll: -0.0688}
- beat: 11.125
  pose: {head_pan: -0.0488, head_tilt: -0.194, l_shoulder_pitch: 1.0147, l_shoulder_roll: 0.6847, l_elbow: 1.096, r_shoulder_pitch: 1.7261, r_shoulder_roll: -0.2922, r_elbow: 2.0374, l_hip_yaw: 0.0395,
    l_hip_roll: -0.0173, l_hip_pitch: 0.6938, l_knee: 0.6283, l_ankle_pitch: 0.0181, l_ankle_roll: 0.0305, r_hip_yaw: 0.0478, r_hip_roll: 0.0814, r_hip_pitch: 0.1839, r_knee: 0.6754, r_ankle_pitch: 0.5753,
    r_ankle_roll: -0.0686}
- beat: 11.25
  pose: {head_pan: -0.0492, head_tilt: -0.1936, l_shoulder_pitch: 1.0138, l_shoulder_roll: 0.6847, l_elbow: 1.0949, r_shoulder_pitch: 1.7303, r_shoulder_roll: -0.293, r_elbow: 2.0384, l_hip_yaw: 0.038,
    l_hip_roll: -0.0173, l_hip_pitch: 0.6943, l_knee: 0.6276, l_ankle_pitch: 0.0173, l_ankle_roll: 0.0305, r_hip_yaw: 0.0464, r_hip_roll: 0.0814, r_hip_pitch: 0.1844, r_knee: 0.6757, r_ankle_pitch: 0.5755,
    r_ankle_roll: -0.0686}
- beat: 11.375
  pose: {head_pan: -0.0497, head_tilt: -0.1934, l_shoulder_pitch: 1.0137, l_shoulder_roll: 0.6847, l_elbow: 1.0922, r_shoulder_pitch: 1.7344, r_shoulder_roll: -0.2934, r_elbow: 2.0389, l_hip_yaw: 0.0357,
    l_hip_roll: -0.0162, l_hip_pitch: 0.6946, l_knee: 0.6288, l_ankle_pitch: 0.0177, l_ankle_roll: 0.03, r_hip_yaw: 0.044, r_hip_roll: 0.0826, r_hip_pitch: 0.1827, r_knee: 0.6747, r_ankle_pitch: 0.5758,
    r_ankle_roll: -0.0691}
- beat: 11.5
  pose: {head_pan: -0.05, head_tilt: -0.1938, l_shoulder_pitch: 1.014, l_shoulder_roll: 0.6844, l_elbow: 1.0884, r_shoulder_pitch: 1.7372, r_shoulder_roll: -0.2928, r_elbow: 2.0388, l_hip_yaw: 0.0322, l_hip_roll: -0.0142,
    l_hip_pitch: 0.6939, l_knee: 0.6323, l_ankle_pitch: 0.0198, l_ankle_roll: 0.0293, r_hip_yaw: 0.0403, r_hip_roll: 0.0847, r_hip_pitch: 0.1778, r_knee: 0.6726, r_ankle_pitch: 0.5765, r_ankle_roll: -0.0699}
- beat: 11.625
  pose: {head_pan: -0.0498, head_tilt: -0.195, l_shoulder_pitch: 1.0125, l_shoulder_roll: 0.6841, l_elbow: 1.0838, r_shoulder_pitch: 1.737, r_shoulder_roll: -0.2906, r_elbow: 2.0374, l_hip_yaw: 0.0275,
    l_hip_roll: -0.0115, l_hip_pitch: 0.6906, l_knee: 0.6398, l_ankle_pitch: 0.0252, l_ankle_roll: 0.0282, r_hip_yaw: 0.035, r_hip_roll: 0.0874, r_hip_pitch: 0.1668, r_knee: 0.6688, r_ankle_pitch: 0.5783,
    r_ankle_roll: -0.071}
- beat: 11.75
  pose: {head_pan: -0.0494, head_tilt: -0.197, l_shoulder_pitch: 1.0081, l_shoulder_roll: 0.6837, l_elbow: 1.0804, r_shoulder_pitch: 1.7343, r_shoulder_roll: -0.2878, r_elbow: 2.0356, l_hip_yaw: 0.0223,
    l_hip_roll: -0.0088, l_hip_pitch: 0.6852, l_knee: 0.6505, l_ankle_pitch: 0.0334, l_ankle_roll: 0.0272, r_hip_yaw: 0.0291, r_hip_roll: 0.0903, r_hip_pitch: 0.1513, r_knee: 0.6639, r_ankle_pitch: 0.581,
    r_ankle_roll: -0.0722}
- beat: 11.875
  pose: {head_pan: -0.0493, head_tilt: -0.1992, l_shoulder_pitch: 1.0005, l_shoulder_roll: 0.683, l_elbow: 1.0796, r_shoulder_pitch: 1.7298, r_shoulder_roll: -0.2866, r_elbow: 2.0357, l_hip_yaw: 0.0178,
    l_hip_roll: -0.0062, l_hip_pitch: 0.6787, l_knee: 0.6628, l_ankle_pitch: 0.0431, l_ankle_roll: 0.0261, r_hip_yaw: 0.0236, r_hip_roll: 0.0931, r_hip_pitch: 0.1339, r_knee: 0.6586, r_ankle_pitch: 0.5839,
    r_ankle_roll: -0.0733}
- beat: 12
  pose: {head_pan: -0.0496, head_tilt: -0.2013, l_shoulder_pitch: 0.9917, l_shoulder_roll: 0.6811, l_elbow: 1.0795, r_shoulder_pitch: 1.7259, r_shoulder_roll: -0.288, r_elbow: 2.0379, l_hip_yaw: 0.0139,
    l_hip_roll: -0.0039, l_hip_pitch: 0.6728, l_knee: 0.6743, l_ankle_pitch: 0.0522, l_ankle_roll: 0.0253, r_hip_yaw: 0.019, r_hip_roll: 0.0955, r_hip_pitch: 0.1179, r_knee: 0.6538, r_ankle_pitch: 0.5866,
    r_ankle_roll: -0.0742}
- beat: 12.125
  pose: {head_pan: -0.05, head_tilt: -0.2032, l_shoulder_pitch: 0.9843, l_shoulder_roll: 0.679, l_elbow: 1.0786, r_shoulder_pitch: 1.7252, r_shoulder_roll: -0.2919, r_elbow: 2.0411, l_hip_yaw: 0.0107, l_hip_roll: -0.0019,
    l_hip_pitch: 0.6684, l_knee: 0.6834, l_ankle_pitch: 0.0592, l_ankle_roll: 0.0246, r_hip_yaw: 0.0151, r_hip_roll: 0.0975, r_hip_pitch: 0.1056, r_knee: 0.65, r_ankle_pitch: 0.5887, r_ankle_roll: -0.0749}
- beat: 12.25
  pose: {head_pan: -0.0503, head_tilt: -0.2047, l_shoulder_pitch: 0.9804, l_shoulder_roll: 0.6778, l_elbow: 1.0773, r_shoulder_pitch: 1.7281, r_shoulder_roll: -0.297, r_elbow: 2.0441, l_hip_yaw: 0.0078,
    l_hip_roll: -0.0002, l_hip_pitch: 0.666, l_knee: 0.6898, l_ankle_pitch: 0.0639, l_ankle_roll: 0.024, r_hip_yaw: 0.0118, r_hip_roll: 0.0994, r_hip_pitch: 0.0973, r_knee: 0.6472, r_ankle_pitch: 0.5901,
    r_ankle_roll: -0.0755}
- beat: 12.375
  pose: {head_pan: -0.0502, head_tilt: -0.205, l_shoulder_pitch: 0.9803, l_shoulder_roll: 0.6772, l_elbow: 1.0766, r_shoulder_pitch: 1.7353, r_shoulder_roll: -0.3026, r_elbow: 2.0468, l_hip_yaw: 0.005,
    l_hip_roll: 0.0011, l_hip_pitch: 0.6655, l_knee: 0.6929, l_ankle_pitch: 0.0658, l_ankle_roll: 0.0236, r_hip_yaw: 0.0088, r_hip_roll: 0.1006, r_hip_pitch: 0.0934, r_knee: 0.6456, r_ankle_pitch: 0.5908,
    r_ankle_roll: -0.076}
- beat: 12.5
  pose: {head_pan: -0.0498, head_tilt: -0.2038, l_shoulder_pitch: 0.9823, l_shoulder_roll: 0.6763, l_elbow: 1.0771, r_shoulder_pitch: 1.7451, r_shoulder_roll: -0.3076, r_elbow: 2.0493, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0011, l_hip_pitch: 0.6664, l_knee: 0.6923, l_ankle_pitch: 0.0649, l_ankle_roll: 0.0237, r_hip_yaw: 0.0062, r_hip_roll: 0.1006, r_hip_pitch: 0.0937, r_knee: 0.6456, r_ankle_pitch: 0.5912,
    r_ankle_roll: -0.076}
- beat: 12.625
  pose: {head_pan: -0.0492, head_tilt: -0.2022, l_shoulder_pitch: 0.9837, l_shoulder_roll: 0.6752, l_elbow: 1.0785, r_shoulder_pitch: 1.7534, r_shoulder_roll: -0.3113, r_elbow: 2.0515, l_hip_yaw: -0.0001,
    l_hip_roll: -0.0007, l_hip_pitch: 0.6677, l_knee: 0.6886, l_ankle_pitch: 0.0619, l_ankle_roll: 0.0243, r_hip_yaw: 0.004, r_hip_roll: 0.0989, r_hip_pitch: 0.0969, r_knee: 0.6474, r_ankle_pitch: 0.5917,
    r_ankle_roll: -0.0753}
- beat: 12.75
  pose: {head_pan: -0.0488, head_tilt: -0.2011, l_shoulder_pitch: 0.9835, l_shoulder_roll: 0.674, l_elbow: 1.0799, r_shoulder_pitch: 1.7574, r_shoulder_roll: -0.3139, r_elbow: 2.0533, l_hip_yaw: -0.0025,
    l_hip_roll: -0.0039, l_hip_pitch: 0.6688, l_knee: 0.6831, l_ankle_pitch: 0.0578, l_ankle_roll: 0.0255, r_hip_yaw: 0.0019, r_hip_roll: 0.0957, r_hip_pitch: 0.1015, r_knee: 0.6503, r_ankle_pitch: 0.5925,
    r_ankle_roll: -0.0742}
- beat: 12.875
  pose: {head_pan: -0.0486, head_tilt: -0.2002, l_shoulder_pitch: 0.9827, l_shoulder_roll: 0.6731, l_elbow: 1.081, r_shoulder_pitch: 1.7587, r_shoulder_roll: -0.3162, r_elbow: 2.0551, l_hip_yaw: -0.005,
    l_hip_roll: -0.008, l_hip_pitch: 0.6697, l_knee: 0.6765, l_ankle_pitch: 0.053, l_ankle_roll: 0.027, r_hip_yaw: -0.0004, r_hip_roll: 0.0916, r_hip_pitch: 0.107, r_knee: 0.6541, r_ankle_pitch: 0.5936,
    r_ankle_roll: -0.0727}
- beat: 13
  pose: {head_pan: -0.0482, head_tilt: -0.1988, l_shoulder_pitch: 0.9824, l_shoulder_roll: 0.6733, l_elbow: 1.0823, r_shoulder_pitch: 1.7596, r_shoulder_roll: -0.3177, r_elbow: 2.0561, l_hip_yaw: -0.0076,
    l_hip_roll: -0.0125, l_hip_pitch: 0.6711, l_knee: 0.6689, l_ankle_pitch: 0.0474, l_ankle_roll: 0.0285, r_hip_yaw: -0.0027, r_hip_roll: 0.0872, r_hip_pitch: 0.1136, r_knee: 0.6586, r_ankle_pitch: 0.5947,
    r_ankle_roll: -0.0712}
- beat: 13.125
  pose: {head_pan: -0.0478, head_tilt: -0.1974, l_shoulder_pitch: 0.9828, l_shoulder_roll: 0.675, l_elbow: 1.0836, r_shoulder_pitch: 1.7596, r_shoulder_roll: -0.3176, r_elbow: 2.0557, l_hip_yaw: -0.0097,
    l_hip_roll: -0.0167, l_hip_pitch: 0.6728, l_knee: 0.6608, l_ankle_pitch: 0.0414, l_ankle_roll: 0.03, r_hip_yaw: -0.0044, r_hip_roll: 0.0829, r_hip_pitch: 0.1212, r_knee: 0.6632, r_ankle_pitch: 0.5956,
    r_ankle_roll: -0.0697}
- beat: 13.25
  pose: {head_pan: -0.0475, head_tilt: -0.1967, l_shoulder_pitch: 0.9836, l_shoulder_roll: 0.6776, l_elbow: 1.0838, r_shoulder_pitch: 1.7573, r_shoulder_roll: -0.3159, r_elbow: 2.0536, l_hip_yaw: -0.0106,
    l_hip_roll: -0.0206, l_hip_pitch: 0.6742, l_knee: 0.6537, l_ankle_pitch: 0.0363, l_ankle_roll: 0.0313, r_hip_yaw: -0.0049, r_hip_roll: 0.0791, r_hip_pitch: 0.1282, r_knee: 0.6675, r_ankle_pitch: 0.5962,
    r_ankle_roll: -0.0685}
- beat: 13.375
  pose: {head_pan: -0.0473, head_tilt: -0.197, l_shoulder_pitch: 0.9843, l_shoulder_roll: 0.6797, l_elbow: 1.0828, r_shoulder_pitch: 1.7532, r_shoulder_roll: -0.3138, r_elbow: 2.0506, l_hip_yaw: -0.0104,
    l_hip_roll: -0.0237, l_hip_pitch: 0.6745, l_knee: 0.649, l_ankle_pitch: 0.0331, l_ankle_roll: 0.0324, r_hip_yaw: -0.0045, r_hip_roll: 0.0759, r_hip_pitch: 0.1327, r_knee: 0.6708, r_ankle_pitch: 0.5968,
    r_ankle_roll: -0.0674}
- beat: 13.5
  pose: {head_pan: -0.0474, head_tilt: -0.1979, l_shoulder_pitch: 0.9839, l_shoulder_roll: 0.6803, l_elbow: 1.0821, r_shoulder_pitch: 1.7481, r_shoulder_roll: -0.3129, r_elbow: 2.0483, l_hip_yaw: -0.0093,
    l_hip_roll: -0.0257, l_hip_pitch: 0.6731, l_knee: 0.6482, l_ankle_pitch: 0.0332, l_ankle_roll: 0.0331, r_hip_yaw: -0.0035, r_hip_roll: 0.0739, r_hip_pitch: 0.1328, r_knee: 0.6721, r_ankle_pitch: 0.5975,
    r_ankle_roll: -0.0667}
- beat: 13.625
  pose: {head_pan: -0.0474, head_tilt: -0.1989, l_shoulder_pitch: 0.9814, l_shoulder_roll: 0.6797, l_elbow: 1.0828, r_shoulder_pitch: 1.7423, r_shoulder_roll: -0.3134, r_elbow: 2.0476, l_hip_yaw: -0.0081,
    l_hip_roll: -0.0267, l_hip_pitch: 0.6705, l_knee: 0.6504, l_ankle_pitch: 0.0356, l_ankle_roll: 0.0335, r_hip_yaw: -0.0025, r_hip_roll: 0.073, r_hip_pitch: 0.1292, r_knee: 0.6717, r_ankle_pitch: 0.5983,
    r_ankle_roll: -0.0663}
- beat: 13.75
  pose: {head_pan: -0.0472, head_tilt: -0.2001, l_shoulder_pitch: 0.9778, l_shoulder_roll: 0.6794, l_elbow: 1.0842, r_shoulder_pitch: 1.7348, r_shoulder_roll: -0.314, r_elbow: 2.0484, l_hip_yaw: -0.0067,
    l_hip_roll: -0.0258, l_hip_pitch: 0.6676, l_knee: 0.6555, l_ankle_pitch: 0.04, l_ankle_roll: 0.0332, r_hip_yaw: -0.0015, r_hip_roll: 0.074, r_hip_pitch: 0.123, r_knee: 0.6694, r_ankle_pitch: 0.5987,
    r_ankle_roll: -0.0666}
- beat: 13.875
  pose: {head_pan: -0.0467, head_tilt: -0.2011, l_shoulder_pitch: 0.9766, l_shoulder_roll: 0.6807, l_elbow: 1.084, r_shoulder_pitch: 1.7277, r_shoulder_roll: -0.3131, r_elbow: 2.0491, l_hip_yaw: -0.0051,
    l_hip_roll: -0.0231, l_hip_pitch: 0.6656, l_knee: 0.6614, l_ankle_pitch: 0.0447, l_ankle_roll: 0.0323, r_hip_yaw: -0.0002, r_hip_roll: 0.0766, r_hip_pitch: 0.1167, r_knee: 0.6661, r_ankle_pitch: 0.5983,
    r_ankle_roll: -0.0676}
- beat: 14
  pose: {head_pan: -0.0461, head_tilt: -0.2013, l_shoulder_pitch: 0.9798, l_shoulder_roll: 0.6833, l_elbow: 1.081, r_shoulder_pitch: 1.7254, r_shoulder_roll: -0.3107, r_elbow: 2.0496, l_hip_yaw: -0.0026,
    l_hip_roll: -0.0201, l_hip_pitch: 0.6652, l_knee: 0.6655, l_ankle_pitch: 0.0477, l_ankle_roll: 0.0311, r_hip_yaw: 0.0022, r_hip_roll: 0.0796, r_hip_pitch: 0.1137, r_knee: 0.6634, r_ankle_pitch: 0.5971,
    r_ankle_roll: -0.0687}
- beat: 14.125
  pose: {head_pan: -0.0455, head_tilt: -0.2009, l_shoulder_pitch: 0.9847, l_shoulder_roll: 0.6862, l_elbow: 1.0776, r_shoulder_pitch: 1.728, r_shoulder_roll: -0.3081, r_elbow: 2.0497, l_hip_yaw: 0.0011,
    l_hip_roll: -0.0183, l_hip_pitch: 0.666, l_knee: 0.6663, l_ankle_pitch: 0.0483, l_ankle_roll: 0.0305, r_hip_yaw: 0.0059, r_hip_roll: 0.0814, r_hip_pitch: 0.1149, r_knee: 0.6623, r_ankle_pitch: 0.5955,
    r_ankle_roll: -0.0693}
- beat: 14.25
  pose: {head_pan: -0.0454, head_tilt: -0.2006, l_shoulder_pitch: 0.9903, l_shoulder_roll: 0.691, l_elbow: 1.0768, r_shoulder_pitch: 1.7338, r_shoulder_roll: -0.3066, r_elbow: 2.0493, l_hip_yaw: 0.0064,
    l_hip_roll: -0.0176, l_hip_pitch: 0.6679, l_knee: 0.664, l_ankle_pitch: 0.0468, l_ankle_roll: 0.0302, r_hip_yaw: 0.0114, r_hip_roll: 0.0819, r_hip_pitch: 0.1203, r_knee: 0.6628, r_ankle_pitch: 0.5933,
    r_ankle_roll: -0.0695}
- beat: 14.375
  pose: {head_pan: -0.0457, head_tilt: -0.2001, l_shoulder_pitch: 0.997, l_shoulder_roll: 0.6984, l_elbow: 1.0785, r_shoulder_pitch: 1.7396, r_shoulder_roll: -0.306, r_elbow: 2.0478, l_hip_yaw: 0.0128,
    l_hip_roll: -0.0173, l_hip_pitch: 0.6706, l_knee: 0.6602, l_ankle_pitch: 0.0442, l_ankle_roll: 0.0301, r_hip_yaw: 0.0182, r_hip_roll: 0.0821, r_hip_pitch: 0.1279, r_knee: 0.6639, r_ankle_pitch: 0.5907,
    r_ankle_roll: -0.0696}
- beat: 14.5
  pose: {head_pan: -0.0461, head_tilt: -0.1998, l_shoulder_pitch: 1.0038, l_shoulder_roll: 0.7057, l_elbow: 1.0805, r_shoulder_pitch: 1.742, r_shoulder_roll: -0.3057, r_elbow: 2.045, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0171, l_hip_pitch: 0.6734, l_knee: 0.6561, l_ankle_pitch: 0.0413, l_ankle_roll: 0.03, r_hip_yaw: 0.0252, r_hip_roll: 0.0822, r_hip_pitch: 0.136, r_knee: 0.6651, r_ankle_pitch: 0.5879,
    r_ankle_roll: -0.0696}
- beat: 14.625
  pose: {head_pan: -0.0464, head_tilt: -0.1997, l_shoulder_pitch: 1.0084, l_shoulder_roll: 0.7092, l_elbow: 1.0815, r_shoulder_pitch: 1.7411, r_shoulder_roll: -0.3052, r_elbow: 2.0423, l_hip_yaw: 0.025,
    l_hip_roll: -0.0176, l_hip_pitch: 0.6756, l_knee: 0.6521, l_ankle_pitch: 0.0386, l_ankle_roll: 0.0301, r_hip_yaw: 0.0312, r_hip_roll: 0.0817, r_hip_pitch: 0.1433, r_knee: 0.6667, r_ankle_pitch: 0.5858,
    r_ankle_roll: -0.0693}
- beat: 14.75
  pose: {head_pan: -0.0465, head_tilt: -0.1993, l_shoulder_pitch: 1.0096, l_shoulder_roll: 0.7092, l_elbow: 1.0814, r_shoulder_pitch: 1.7406, r_shoulder_roll: -0.3048, r_elbow: 2.0415, l_hip_yaw: 0.0292,
    l_hip_roll: -0.0194, l_hip_pitch: 0.6766, l_knee: 0.6482, l_ankle_pitch: 0.0362, l_ankle_roll: 0.0308, r_hip_yaw: 0.0357, r_hip_roll: 0.0798, r_hip_pitch: 0.1489, r_knee: 0.6689, r_ankle_pitch: 0.5847,
    r_ankle_roll: -0.0685}
- beat: 14.875
  pose: {head_pan: -0.0466, head_tilt: -0.1984, l_shoulder_pitch: 1.0088, l_shoulder_roll: 0.7081, l_elbow: 1.081, r_shoulder_pitch: 1.7427, r_shoulder_roll: -0.3045, r_elbow: 2.0424, l_hip_yaw: 0.0323,
    l_hip_roll: -0.0222, l_hip_pitch: 0.6764, l_knee: 0.6448, l_ankle_pitch: 0.0344, l_ankle_roll: 0.0319, r_hip_yaw: 0.0388, r_hip_roll: 0.077, r_hip_pitch: 0.153, r_knee: 0.6714, r_ankle_pitch: 0.5847,
    r_ankle_roll: -0.0675}
- beat: 15
  pose: {head_pan: -0.0469, head_tilt: -0.1972, l_shoulder_pitch: 1.0084, l_shoulder_roll: 0.7065, l_elbow: 1.0807, r_shoulder_pitch: 1.746, r_shoulder_roll: -0.3046, r_elbow: 2.0441, l_hip_yaw: 0.034,
    l_hip_roll: -0.0249, l_hip_pitch: 0.6756, l_knee: 0.6423, l_ankle_pitch: 0.0334, l_ankle_roll: 0.0329, r_hip_yaw: 0.0407, r_hip_roll: 0.0742, r_hip_pitch: 0.1552, r_knee: 0.6735, r_ankle_pitch: 0.5851,
    r_ankle_roll: -0.0664}
- beat: 15.125
  pose: {head_pan: -0.0471, head_tilt: -0.1965, l_shoulder_pitch: 1.0093, l_shoulder_roll: 0.7042, l_elbow: 1.0801, r_shoulder_pitch: 1.748, r_shoulder_roll: -0.3053, r_elbow: 2.0453, l_hip_yaw: 0.0342,
    l_hip_roll: -0.0269, l_hip_pitch: 0.6744, l_knee: 0.6415, l_ankle_pitch: 0.0334, l_ankle_roll: 0.0337, r_hip_yaw: 0.0408, r_hip_roll: 0.0722, r_hip_pitch: 0.155, r_knee: 0.6748, r_ankle_pitch: 0.586,
    r_ankle_roll: -0.0657}
- beat: 15.25
  pose: {head_pan: -0.0471, head_tilt: -0.1967, l_shoulder_pitch: 1.011, l_shoulder_roll: 0.7015, l_elbow: 1.0789, r_shoulder_pitch: 1.7457, r_shoulder_roll: -0.3066, r_elbow: 2.0449, l_hip_yaw: 0.0329,
    l_hip_roll: -0.0274, l_hip_pitch: 0.6721, l_knee: 0.6438, l_ankle_pitch: 0.0354, l_ankle_roll: 0.0339, r_hip_yaw: 0.0393, r_hip_roll: 0.0718, r_hip_pitch: 0.1508, r_knee: 0.6743, r_ankle_pitch: 0.5873,
    r_ankle_roll: -0.0655}
- beat: 15.375
  pose: {head_pan: -0.047, head_tilt: -0.1979, l_shoulder_pitch: 1.0124, l_shoulder_roll: 0.6996, l_elbow: 1.078, r_shoulder_pitch: 1.7376, r_shoulder_roll: -0.3086, r_elbow: 2.0432, l_hip_yaw: 0.0303,
    l_hip_roll: -0.0254, l_hip_pitch: 0.6685, l_knee: 0.6511, l_ankle_pitch: 0.041, l_ankle_roll: 0.0332, r_hip_yaw: 0.0361, r_hip_roll: 0.0739, r_hip_pitch: 0.1407, r_knee: 0.6709, r_ankle_pitch: 0.5888,
    r_ankle_roll: -0.0663}
- beat: 15.5
  pose: {head_pan: -0.0468, head_tilt: -0.199, l_shoulder_pitch: 1.0123, l_shoulder_roll: 0.6996, l_elbow: 1.0783, r_shoulder_pitch: 1.7273, r_shoulder_roll: -0.3113, r_elbow: 2.0419, l_hip_yaw: 0.0269,
    l_hip_roll: -0.0213, l_hip_pitch: 0.6643, l_knee: 0.6621, l_ankle_pitch: 0.0491, l_ankle_roll: 0.0317, r_hip_yaw: 0.032, r_hip_roll: 0.0781, r_hip_pitch: 0.1265, r_knee: 0.6654, r_ankle_pitch: 0.5903,
    r_ankle_roll: -0.0678}
- beat: 15.625
  pose: {head_pan: -0.0465, head_tilt: -0.1995, l_shoulder_pitch: 1.0101, l_shoulder_roll: 0.7008, l_elbow: 1.079, r_shoulder_pitch: 1.7194, r_shoulder_roll: -0.3143, r_elbow: 2.0415, l_hip_yaw: 0.0234,
    l_hip_roll: -0.016, l_hip_pitch: 0.6605, l_knee: 0.6743, l_ankle_pitch: 0.0578, l_ankle_roll: 0.0298, r_hip_yaw: 0.0278, r_hip_roll: 0.0835, r_hip_pitch: 0.1117, r_knee: 0.659, r_ankle_pitch: 0.5914,
    r_ankle_roll: -0.0698}
- beat: 15.75
  pose: {head_pan: -0.0463, head_tilt: -0.1996, l_shoulder_pitch: 1.008, l_shoulder_roll: 0.7029, l_elbow: 1.0788, r_shoulder_pitch: 1.716, r_shoulder_roll: -0.317, r_elbow: 2.0408, l_hip_yaw: 0.0204, l_hip_roll: -0.01,
    l_hip_pitch: 0.6581, l_knee: 0.6858, l_ankle_pitch: 0.0658, l_ankle_roll: 0.0276, r_hip_yaw: 0.0242, r_hip_roll: 0.0895, r_hip_pitch: 0.0989, r_knee: 0.6527, r_ankle_pitch: 0.592, r_ankle_roll: -0.072}
- beat: 15.875
  pose: {head_pan: -0.0466, head_tilt: -0.1992, l_shoulder_pitch: 1.0083, l_shoulder_roll: 0.7064, l_elbow: 1.0778, r_shoulder_pitch: 1.7161, r_shoulder_roll: -0.3183, r_elbow: 2.0384, l_hip_yaw: 0.0186,
    l_hip_roll: -0.0031, l_hip_pitch: 0.6576, l_knee: 0.6961, l_ankle_pitch: 0.0723, l_ankle_roll: 0.0251, r_hip_yaw: 0.022, r_hip_roll: 0.0964, r_hip_pitch: 0.0893, r_knee: 0.6467, r_ankle_pitch: 0.5914,
    r_ankle_roll: -0.0745}
- beat: 16
  pose: {head_pan: -0.047, head_tilt: -0.1985, l_shoulder_pitch: 1.0097, l_shoulder_roll: 0.7091, l_elbow: 1.0772, r_shoulder_pitch: 1.7165, r_shoulder_roll: -0.3184, r_elbow: 2.0354, l_hip_yaw: 0.0176,
    l_hip_roll: 0.0029, l_hip_pitch: 0.658, l_knee: 0.7037, l_ankle_pitch: 0.0769, l_ankle_roll: 0.0229, r_hip_yaw: 0.0208, r_hip_roll: 0.1023, r_hip_pitch: 0.083, r_knee: 0.642, r_ankle_pitch: 0.5904,
    r_ankle_roll: -0.0766}
