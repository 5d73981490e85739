# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_057_060
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 57-60, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0098, head_tilt: -0.2696, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.2436, l_elbow: 1.9214, r_shoulder_pitch: -0.1207, r_shoulder_roll: -0.2365, r_elbow: 1.9036, l_hip_yaw: -0.0307,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0622, l_knee: 0.6643, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0628, r_hip_yaw: -0.0238, r_hip_roll: -0.068, r_hip_pitch: 0.421, r_knee: 0.7699, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0652}
- beat: 0.125
  pose: {head_pan: 0.0098, head_tilt: -0.2694, l_shoulder_pitch: -0.0244, l_shoulder_roll: 0.2428, l_elbow: 1.9219, r_shoulder_pitch: -0.1193, r_shoulder_roll: -0.2357, r_elbow: 1.904, l_hip_yaw: -0.0309,
    l_hip_roll: 0.0595, l_hip_pitch: 0.0625, l_knee: 0.6642, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0627, r_hip_yaw: -0.024, r_hip_roll: -0.0684, r_hip_pitch: 0.4213, r_knee: 0.7699, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0653}
- beat: 0.25
  pose: {head_pan: 0.0098, head_tilt: -0.269, l_shoulder_pitch: -0.0235, l_shoulder_roll: 0.2413, l_elbow: 1.9228, r_shoulder_pitch: -0.1167, r_shoulder_roll: -0.2345, r_elbow: 1.9043, l_hip_yaw: -0.0311,
    l_hip_roll: 0.0589, l_hip_pitch: 0.063, l_knee: 0.664, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0625, r_hip_yaw: -0.0243, r_hip_roll: -0.0689, r_hip_pitch: 0.4217, r_knee: 0.77, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0655}
- beat: 0.375
  pose: {head_pan: 0.0099, head_tilt: -0.2686, l_shoulder_pitch: -0.0219, l_shoulder_roll: 0.2389, l_elbow: 1.9242, r_shoulder_pitch: -0.1124, r_shoulder_roll: -0.2331, r_elbow: 1.9044, l_hip_yaw: -0.0313,
    l_hip_roll: 0.058, l_hip_pitch: 0.0637, l_knee: 0.6637, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0622, r_hip_yaw: -0.0246, r_hip_roll: -0.0698, r_hip_pitch: 0.4225, r_knee: 0.77, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0658}
- beat: 0.5
  pose: {head_pan: 0.0102, head_tilt: -0.2681, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.2377, l_elbow: 1.9274, r_shoulder_pitch: -0.1089, r_shoulder_roll: -0.2326, r_elbow: 1.9042, l_hip_yaw: -0.0309,
    l_hip_roll: 0.057, l_hip_pitch: 0.0644, l_knee: 0.6633, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0618, r_hip_yaw: -0.0243, r_hip_roll: -0.0709, r_hip_pitch: 0.4235, r_knee: 0.7702, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0662}
- beat: 0.625
  pose: {head_pan: 0.0101, head_tilt: -0.268, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.2377, l_elbow: 1.9321, r_shoulder_pitch: -0.1068, r_shoulder_roll: -0.2331, r_elbow: 1.9032, l_hip_yaw: -0.03,
    l_hip_roll: 0.056, l_hip_pitch: 0.0644, l_knee: 0.6628, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0615, r_hip_yaw: -0.0234, r_hip_roll: -0.0718, r_hip_pitch: 0.4243, r_knee: 0.7706, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0666}
- beat: 0.75
  pose: {head_pan: 0.0099, head_tilt: -0.2683, l_shoulder_pitch: -0.0216, l_shoulder_roll: 0.2372, l_elbow: 1.9346, r_shoulder_pitch: -0.1058, r_shoulder_roll: -0.2334, r_elbow: 1.9029, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0552, l_hip_pitch: 0.0642, l_knee: 0.6625, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0612, r_hip_yaw: -0.0229, r_hip_roll: -0.0726, r_hip_pitch: 0.4247, r_knee: 0.771, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0668}
- beat: 0.875
  pose: {head_pan: 0.0097, head_tilt: -0.2687, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.2368, l_elbow: 1.9353, r_shoulder_pitch: -0.1057, r_shoulder_roll: -0.2335, r_elbow: 1.9035, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0547, l_hip_pitch: 0.064, l_knee: 0.6623, l_ankle_pitch: 0.5463, l_ankle_roll: -0.061, r_hip_yaw: -0.0228, r_hip_roll: -0.0732, r_hip_pitch: 0.4247, r_knee: 0.7714, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.067}
- beat: 1
  pose: {head_pan: 0.0096, head_tilt: -0.2689, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.2365, l_elbow: 1.9354, r_shoulder_pitch: -0.1058, r_shoulder_roll: -0.2335, r_elbow: 1.9041, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0543, l_hip_pitch: 0.0639, l_knee: 0.6621, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0609, r_hip_yaw: -0.0229, r_hip_roll: -0.0735, r_hip_pitch: 0.4248, r_knee: 0.7716, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0672}
- beat: 1.125
  pose: {head_pan: 0.0095, head_tilt: -0.2691, l_shoulder_pitch: -0.021, l_shoulder_roll: 0.2364, l_elbow: 1.9353, r_shoulder_pitch: -0.1062, r_shoulder_roll: -0.2337, r_elbow: 1.905, l_hip_yaw: -0.0296,
    l_hip_roll: 0.054, l_hip_pitch: 0.0637, l_knee: 0.662, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0607, r_hip_yaw: -0.023, r_hip_roll: -0.0739, r_hip_pitch: 0.4248, r_knee: 0.7719, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0673}
- beat: 1.25
  pose: {head_pan: 0.0094, head_tilt: -0.2694, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.2363, l_elbow: 1.9349, r_shoulder_pitch: -0.1072, r_shoulder_roll: -0.2341, r_elbow: 1.9069, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0533, l_hip_pitch: 0.0635, l_knee: 0.6617, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0605, r_hip_yaw: -0.0231, r_hip_roll: -0.0745, r_hip_pitch: 0.4249, r_knee: 0.7723, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0675}
- beat: 1.375
  pose: {head_pan: 0.0094, head_tilt: -0.2696, l_shoulder_pitch: -0.0196, l_shoulder_roll: 0.2364, l_elbow: 1.934, r_shoulder_pitch: -0.1094, r_shoulder_roll: -0.2353, r_elbow: 1.9109, l_hip_yaw: -0.03,
    l_hip_roll: 0.0522, l_hip_pitch: 0.0632, l_knee: 0.6613, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0601, r_hip_yaw: -0.0233, r_hip_roll: -0.0756, r_hip_pitch: 0.425, r_knee: 0.773, r_ankle_pitch: 0.2957,
    r_ankle_roll: 0.0679}
- beat: 1.5
  pose: {head_pan: 0.01, head_tilt: -0.2699, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.2364, l_elbow: 1.9329, r_shoulder_pitch: -0.1129, r_shoulder_roll: -0.2377, r_elbow: 1.9172, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0627, l_knee: 0.6606, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0596, r_hip_yaw: -0.0231, r_hip_roll: -0.0771, r_hip_pitch: 0.4253, r_knee: 0.7739, r_ankle_pitch: 0.2962,
    r_ankle_roll: 0.0684}
- beat: 1.625
  pose: {head_pan: 0.0107, head_tilt: -0.27, l_shoulder_pitch: -0.0197, l_shoulder_roll: 0.2356, l_elbow: 1.9322, r_shoulder_pitch: -0.1172, r_shoulder_roll: -0.2397, r_elbow: 1.9226, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0622, l_knee: 0.6599, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0591, r_hip_yaw: -0.0228, r_hip_roll: -0.0787, r_hip_pitch: 0.4258, r_knee: 0.7749, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.069}
- beat: 1.75
  pose: {head_pan: 0.0113, head_tilt: -0.2696, l_shoulder_pitch: -0.0208, l_shoulder_roll: 0.2347, l_elbow: 1.9318, r_shoulder_pitch: -0.1197, r_shoulder_roll: -0.2407, r_elbow: 1.9251, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0482, l_hip_pitch: 0.0621, l_knee: 0.6595, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0587, r_hip_yaw: -0.0228, r_hip_roll: -0.0797, r_hip_pitch: 0.4261, r_knee: 0.7755, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0694}
- beat: 1.875
  pose: {head_pan: 0.0116, head_tilt: -0.2692, l_shoulder_pitch: -0.0215, l_shoulder_roll: 0.234, l_elbow: 1.9315, r_shoulder_pitch: -0.1202, r_shoulder_roll: -0.241, r_elbow: 1.9255, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0477, l_hip_pitch: 0.0621, l_knee: 0.6592, l_ankle_pitch: 0.545, l_ankle_roll: -0.0585, r_hip_yaw: -0.0227, r_hip_roll: -0.0802, r_hip_pitch: 0.4264, r_knee: 0.7757, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0696}
- beat: 2
  pose: {head_pan: 0.0118, head_tilt: -0.2689, l_shoulder_pitch: -0.0219, l_shoulder_roll: 0.2337, l_elbow: 1.9313, r_shoulder_pitch: -0.12, r_shoulder_roll: -0.241, r_elbow: 1.9252, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0474, l_hip_pitch: 0.0621, l_knee: 0.6591, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0584, r_hip_yaw: -0.0227, r_hip_roll: -0.0805, r_hip_pitch: 0.4265, r_knee: 0.7758, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0697}
- beat: 2.125
  pose: {head_pan: 0.012, head_tilt: -0.2686, l_shoulder_pitch: -0.0224, l_shoulder_roll: 0.2334, l_elbow: 1.9312, r_shoulder_pitch: -0.1194, r_shoulder_roll: -0.2408, r_elbow: 1.9245, l_hip_yaw: -0.0293,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0622, l_knee: 0.659, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0583, r_hip_yaw: -0.0227, r_hip_roll: -0.0807, r_hip_pitch: 0.4266, r_knee: 0.7759, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0697}
- beat: 2.25
  pose: {head_pan: 0.0122, head_tilt: -0.2682, l_shoulder_pitch: -0.0233, l_shoulder_roll: 0.2329, l_elbow: 1.9311, r_shoulder_pitch: -0.1178, r_shoulder_roll: -0.2403, r_elbow: 1.9229, l_hip_yaw: -0.0292,
    l_hip_roll: 0.047, l_hip_pitch: 0.0622, l_knee: 0.6589, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0583, r_hip_yaw: -0.0226, r_hip_roll: -0.0809, r_hip_pitch: 0.4268, r_knee: 0.776, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0698}
- beat: 2.375
  pose: {head_pan: 0.0124, head_tilt: -0.2675, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.2323, l_elbow: 1.9315, r_shoulder_pitch: -0.1144, r_shoulder_roll: -0.2392, r_elbow: 1.9202, l_hip_yaw: -0.0289,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0621, l_knee: 0.6589, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0582, r_hip_yaw: -0.0222, r_hip_roll: -0.0811, r_hip_pitch: 0.4269, r_knee: 0.7761, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0699}
- beat: 2.5
  pose: {head_pan: 0.0127, head_tilt: -0.2667, l_shoulder_pitch: -0.0271, l_shoulder_roll: 0.2316, l_elbow: 1.9325, r_shoulder_pitch: -0.1097, r_shoulder_roll: -0.2379, r_elbow: 1.9177, l_hip_yaw: -0.028,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0619, l_knee: 0.6588, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0582, r_hip_yaw: -0.0213, r_hip_roll: -0.0811, r_hip_pitch: 0.4271, r_knee: 0.7763, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.0699}
- beat: 2.625
  pose: {head_pan: 0.0129, head_tilt: -0.2662, l_shoulder_pitch: -0.0293, l_shoulder_roll: 0.2315, l_elbow: 1.9331, r_shoulder_pitch: -0.1059, r_shoulder_roll: -0.2364, r_elbow: 1.9147, l_hip_yaw: -0.0265,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0614, l_knee: 0.6586, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0582, r_hip_yaw: -0.0198, r_hip_roll: -0.0811, r_hip_pitch: 0.4274, r_knee: 0.7765, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0699}
- beat: 2.75
  pose: {head_pan: 0.013, head_tilt: -0.266, l_shoulder_pitch: -0.031, l_shoulder_roll: 0.2318, l_elbow: 1.933, r_shoulder_pitch: -0.1041, r_shoulder_roll: -0.2351, r_elbow: 1.9121, l_hip_yaw: -0.025, l_hip_roll: 0.0466,
    l_hip_pitch: 0.0608, l_knee: 0.6584, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: -0.0183, r_hip_roll: -0.0812, r_hip_pitch: 0.4277, r_knee: 0.7769, r_ankle_pitch: 0.2968, r_ankle_roll: 0.0699}
- beat: 2.875
  pose: {head_pan: 0.013, head_tilt: -0.266, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.2322, l_elbow: 1.9327, r_shoulder_pitch: -0.1035, r_shoulder_roll: -0.2346, r_elbow: 1.9109, l_hip_yaw: -0.024,
    l_hip_roll: 0.0465, l_hip_pitch: 0.0604, l_knee: 0.6583, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0582, r_hip_yaw: -0.0173, r_hip_roll: -0.0813, r_hip_pitch: 0.4278, r_knee: 0.7772, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0699}
- beat: 3
  pose: {head_pan: 0.0131, head_tilt: -0.2661, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.2325, l_elbow: 1.9325, r_shoulder_pitch: -0.1033, r_shoulder_roll: -0.2344, r_elbow: 1.9104, l_hip_yaw: -0.0234,
    l_hip_roll: 0.0465, l_hip_pitch: 0.0601, l_knee: 0.6582, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0581, r_hip_yaw: -0.0167, r_hip_roll: -0.0814, r_hip_pitch: 0.4278, r_knee: 0.7774, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0699}
- beat: 3.125
  pose: {head_pan: 0.0131, head_tilt: -0.2661, l_shoulder_pitch: -0.0326, l_shoulder_roll: 0.2329, l_elbow: 1.9323, r_shoulder_pitch: -0.1032, r_shoulder_roll: -0.2344, r_elbow: 1.9102, l_hip_yaw: -0.0228,
    l_hip_roll: 0.0464, l_hip_pitch: 0.0598, l_knee: 0.6581, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0581, r_hip_yaw: -0.0161, r_hip_roll: -0.0815, r_hip_pitch: 0.4279, r_knee: 0.7776, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.0699}
- beat: 3.25
  pose: {head_pan: 0.0131, head_tilt: -0.2659, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.2334, l_elbow: 1.9318, r_shoulder_pitch: -0.1031, r_shoulder_roll: -0.2345, r_elbow: 1.9103, l_hip_yaw: -0.022,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0593, l_knee: 0.6579, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0581, r_hip_yaw: -0.0152, r_hip_roll: -0.0816, r_hip_pitch: 0.428, r_knee: 0.7779, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.07}
- beat: 3.375
  pose: {head_pan: 0.013, head_tilt: -0.2654, l_shoulder_pitch: -0.0329, l_shoulder_roll: 0.2343, l_elbow: 1.931, r_shoulder_pitch: -0.1033, r_shoulder_roll: -0.2351, r_elbow: 1.9116, l_hip_yaw: -0.0208,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0587, l_knee: 0.6577, l_ankle_pitch: 0.5461, l_ankle_roll: -0.058, r_hip_yaw: -0.014, r_hip_roll: -0.0818, r_hip_pitch: 0.4281, r_knee: 0.7783, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.07}
- beat: 3.5
  pose: {head_pan: 0.0129, head_tilt: -0.2648, l_shoulder_pitch: -0.0316, l_shoulder_roll: 0.2349, l_elbow: 1.9289, r_shoulder_pitch: -0.1047, r_shoulder_roll: -0.2366, r_elbow: 1.9155, l_hip_yaw: -0.0193,
    l_hip_roll: 0.0459, l_hip_pitch: 0.0578, l_knee: 0.6575, l_ankle_pitch: 0.5464, l_ankle_roll: -0.058, r_hip_yaw: -0.0124, r_hip_roll: -0.082, r_hip_pitch: 0.4281, r_knee: 0.7788, r_ankle_pitch: 0.2973,
    r_ankle_roll: 0.0701}
- beat: 3.625
  pose: {head_pan: 0.013, head_tilt: -0.2652, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.2343, l_elbow: 1.9256, r_shoulder_pitch: -0.1054, r_shoulder_roll: -0.2384, r_elbow: 1.9189, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0566, l_knee: 0.6573, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0579, r_hip_yaw: -0.0108, r_hip_roll: -0.0822, r_hip_pitch: 0.4279, r_knee: 0.7795, r_ankle_pitch: 0.2976,
    r_ankle_roll: 0.0702}
- beat: 3.75
  pose: {head_pan: 0.013, head_tilt: -0.2654, l_shoulder_pitch: -0.0293, l_shoulder_roll: 0.2332, l_elbow: 1.9234, r_shoulder_pitch: -0.1032, r_shoulder_roll: -0.2391, r_elbow: 1.9199, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0561, l_knee: 0.6573, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0578, r_hip_yaw: -0.0099, r_hip_roll: -0.0822, r_hip_pitch: 0.4279, r_knee: 0.7797, r_ankle_pitch: 0.2976,
    r_ankle_roll: 0.0702}
- beat: 3.875
  pose: {head_pan: 0.013, head_tilt: -0.2654, l_shoulder_pitch: -0.029, l_shoulder_roll: 0.2325, l_elbow: 1.9223, r_shoulder_pitch: -0.1009, r_shoulder_roll: -0.2393, r_elbow: 1.9201, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0561, l_knee: 0.6574, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0579, r_hip_yaw: -0.0097, r_hip_roll: -0.0821, r_hip_pitch: 0.4279, r_knee: 0.7797, r_ankle_pitch: 0.2975,
    r_ankle_roll: 0.0702}
- beat: 4
  pose: {head_pan: 0.0129, head_tilt: -0.2654, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.232, l_elbow: 1.9218, r_shoulder_pitch: -0.0995, r_shoulder_roll: -0.2393, r_elbow: 1.9202, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0562, l_knee: 0.6574, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0579, r_hip_yaw: -0.0096, r_hip_roll: -0.0821, r_hip_pitch: 0.4279, r_knee: 0.7796, r_ankle_pitch: 0.2974,
    r_ankle_roll: 0.0702}
- beat: 4.125
  pose: {head_pan: 0.0129, head_tilt: -0.2653, l_shoulder_pitch: -0.0286, l_shoulder_roll: 0.2317, l_elbow: 1.9214, r_shoulder_pitch: -0.0983, r_shoulder_roll: -0.2393, r_elbow: 1.9204, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0459, l_hip_pitch: 0.0563, l_knee: 0.6574, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0579, r_hip_yaw: -0.0096, r_hip_roll: -0.082, r_hip_pitch: 0.428, r_knee: 0.7795, r_ankle_pitch: 0.2973,
    r_ankle_roll: 0.0702}
- beat: 4.25
  pose: {head_pan: 0.0129, head_tilt: -0.2651, l_shoulder_pitch: -0.0281, l_shoulder_roll: 0.2312, l_elbow: 1.9208, r_shoulder_pitch: -0.0964, r_shoulder_roll: -0.2392, r_elbow: 1.9205, l_hip_yaw: -0.0165,
    l_hip_roll: 0.046, l_hip_pitch: 0.0566, l_knee: 0.6575, l_ankle_pitch: 0.547, l_ankle_roll: -0.0579, r_hip_yaw: -0.0096, r_hip_roll: -0.0819, r_hip_pitch: 0.4281, r_knee: 0.7792, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.0701}
- beat: 4.375
  pose: {head_pan: 0.0129, head_tilt: -0.2646, l_shoulder_pitch: -0.0273, l_shoulder_roll: 0.2306, l_elbow: 1.9198, r_shoulder_pitch: -0.0939, r_shoulder_roll: -0.239, r_elbow: 1.9207, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0572, l_knee: 0.6576, l_ankle_pitch: 0.5468, l_ankle_roll: -0.058, r_hip_yaw: -0.0098, r_hip_roll: -0.0817, r_hip_pitch: 0.4284, r_knee: 0.7788, r_ankle_pitch: 0.2967,
    r_ankle_roll: 0.0701}
- beat: 4.5
  pose: {head_pan: 0.0129, head_tilt: -0.2638, l_shoulder_pitch: -0.0257, l_shoulder_roll: 0.23, l_elbow: 1.9186, r_shoulder_pitch: -0.0904, r_shoulder_roll: -0.2384, r_elbow: 1.9201, l_hip_yaw: -0.0168,
    l_hip_roll: 0.0463, l_hip_pitch: 0.0581, l_knee: 0.6578, l_ankle_pitch: 0.5465, l_ankle_roll: -0.058, r_hip_yaw: -0.01, r_hip_roll: -0.0816, r_hip_pitch: 0.4289, r_knee: 0.7783, r_ankle_pitch: 0.2961,
    r_ankle_roll: 0.07}
- beat: 4.625
  pose: {head_pan: 0.0127, head_tilt: -0.2631, l_shoulder_pitch: -0.0239, l_shoulder_roll: 0.2299, l_elbow: 1.9175, r_shoulder_pitch: -0.0856, r_shoulder_roll: -0.2373, r_elbow: 1.9176, l_hip_yaw: -0.017,
    l_hip_roll: 0.0465, l_hip_pitch: 0.0589, l_knee: 0.6579, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0581, r_hip_yaw: -0.0102, r_hip_roll: -0.0813, r_hip_pitch: 0.4293, r_knee: 0.7777, r_ankle_pitch: 0.2955,
    r_ankle_roll: 0.0699}
- beat: 4.75
  pose: {head_pan: 0.0125, head_tilt: -0.2628, l_shoulder_pitch: -0.0225, l_shoulder_roll: 0.2303, l_elbow: 1.9168, r_shoulder_pitch: -0.0815, r_shoulder_roll: -0.2355, r_elbow: 1.9135, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0467, l_hip_pitch: 0.0594, l_knee: 0.6581, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0582, r_hip_yaw: -0.0106, r_hip_roll: -0.0812, r_hip_pitch: 0.4294, r_knee: 0.7774, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0698}
- beat: 4.875
  pose: {head_pan: 0.0122, head_tilt: -0.2628, l_shoulder_pitch: -0.0211, l_shoulder_roll: 0.2305, l_elbow: 1.9161, r_shoulder_pitch: -0.0791, r_shoulder_roll: -0.2342, r_elbow: 1.9106, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0597, l_knee: 0.6582, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0582, r_hip_yaw: -0.011, r_hip_roll: -0.0811, r_hip_pitch: 0.4294, r_knee: 0.7772, r_ankle_pitch: 0.2951,
    r_ankle_roll: 0.0698}
- beat: 5
  pose: {head_pan: 0.012, head_tilt: -0.2628, l_shoulder_pitch: -0.0201, l_shoulder_roll: 0.2306, l_elbow: 1.9156, r_shoulder_pitch: -0.078, r_shoulder_roll: -0.2334, r_elbow: 1.9089, l_hip_yaw: -0.018,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0599, l_knee: 0.6583, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0583, r_hip_yaw: -0.0112, r_hip_roll: -0.081, r_hip_pitch: 0.4294, r_knee: 0.7771, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0698}
- beat: 5.125
  pose: {head_pan: 0.0118, head_tilt: -0.2628, l_shoulder_pitch: -0.0187, l_shoulder_roll: 0.2307, l_elbow: 1.9148, r_shoulder_pitch: -0.0772, r_shoulder_roll: -0.2327, r_elbow: 1.9076, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0468, l_hip_pitch: 0.06, l_knee: 0.6584, l_ankle_pitch: 0.5458, l_ankle_roll: -0.0583, r_hip_yaw: -0.0116, r_hip_roll: -0.081, r_hip_pitch: 0.4294, r_knee: 0.777, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0697}
- beat: 5.25
  pose: {head_pan: 0.0113, head_tilt: -0.2628, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.2308, l_elbow: 1.9132, r_shoulder_pitch: -0.0763, r_shoulder_roll: -0.2318, r_elbow: 1.9061, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0603, l_knee: 0.6585, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0583, r_hip_yaw: -0.0121, r_hip_roll: -0.081, r_hip_pitch: 0.4293, r_knee: 0.7768, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0697}
- beat: 5.375
  pose: {head_pan: 0.0105, head_tilt: -0.2629, l_shoulder_pitch: -0.012, l_shoulder_roll: 0.2308, l_elbow: 1.9099, r_shoulder_pitch: -0.0764, r_shoulder_roll: -0.2314, r_elbow: 1.9059, l_hip_yaw: -0.0196,
    l_hip_roll: 0.047, l_hip_pitch: 0.0608, l_knee: 0.6586, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0584, r_hip_yaw: -0.0129, r_hip_roll: -0.0808, r_hip_pitch: 0.4293, r_knee: 0.7765, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0697}
- beat: 5.5
  pose: {head_pan: 0.0097, head_tilt: -0.2632, l_shoulder_pitch: -0.0084, l_shoulder_roll: 0.2306, l_elbow: 1.9056, r_shoulder_pitch: -0.079, r_shoulder_roll: -0.2324, r_elbow: 1.9091, l_hip_yaw: -0.02,
    l_hip_roll: 0.0471, l_hip_pitch: 0.061, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0584, r_hip_yaw: -0.0133, r_hip_roll: -0.0808, r_hip_pitch: 0.4293, r_knee: 0.7763, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0697}
- beat: 5.625
  pose: {head_pan: 0.0093, head_tilt: -0.2634, l_shoulder_pitch: -0.0059, l_shoulder_roll: 0.2296, l_elbow: 1.9016, r_shoulder_pitch: -0.0822, r_shoulder_roll: -0.2343, r_elbow: 1.9137, l_hip_yaw: -0.02,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0611, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0583, r_hip_yaw: -0.0133, r_hip_roll: -0.0809, r_hip_pitch: 0.4293, r_knee: 0.7764, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0697}
- beat: 5.75
  pose: {head_pan: 0.0091, head_tilt: -0.2635, l_shoulder_pitch: -0.0044, l_shoulder_roll: 0.2287, l_elbow: 1.8989, r_shoulder_pitch: -0.0836, r_shoulder_roll: -0.2354, r_elbow: 1.916, l_hip_yaw: -0.0196,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0611, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0583, r_hip_yaw: -0.013, r_hip_roll: -0.081, r_hip_pitch: 0.4295, r_knee: 0.7764, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.0698}
- beat: 5.875
  pose: {head_pan: 0.0089, head_tilt: -0.2635, l_shoulder_pitch: -0.004, l_shoulder_roll: 0.2284, l_elbow: 1.8977, r_shoulder_pitch: -0.084, r_shoulder_roll: -0.2359, r_elbow: 1.9167, l_hip_yaw: -0.0194,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0611, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0127, r_hip_roll: -0.081, r_hip_pitch: 0.4296, r_knee: 0.7763, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0698}
- beat: 6
  pose: {head_pan: 0.0088, head_tilt: -0.2635, l_shoulder_pitch: -0.0039, l_shoulder_roll: 0.2284, l_elbow: 1.8971, r_shoulder_pitch: -0.0843, r_shoulder_roll: -0.2362, r_elbow: 1.917, l_hip_yaw: -0.0192,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0612, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0125, r_hip_roll: -0.081, r_hip_pitch: 0.4297, r_knee: 0.7763, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0698}
- beat: 6.125
  pose: {head_pan: 0.0087, head_tilt: -0.2636, l_shoulder_pitch: -0.0039, l_shoulder_roll: 0.2286, l_elbow: 1.8969, r_shoulder_pitch: -0.0847, r_shoulder_roll: -0.2366, r_elbow: 1.9174, l_hip_yaw: -0.019,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0612, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0124, r_hip_roll: -0.081, r_hip_pitch: 0.4298, r_knee: 0.7763, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0698}
- beat: 6.25
  pose: {head_pan: 0.0086, head_tilt: -0.2636, l_shoulder_pitch: -0.0041, l_shoulder_roll: 0.2291, l_elbow: 1.8966, r_shoulder_pitch: -0.0854, r_shoulder_roll: -0.2373, r_elbow: 1.9181, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0613, l_knee: 0.6585, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0121, r_hip_roll: -0.081, r_hip_pitch: 0.43, r_knee: 0.7763, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0698}
- beat: 6.375
  pose: {head_pan: 0.0084, head_tilt: -0.2636, l_shoulder_pitch: -0.0045, l_shoulder_roll: 0.2297, l_elbow: 1.8963, r_shoulder_pitch: -0.0871, r_shoulder_roll: -0.2388, r_elbow: 1.9198, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0613, l_knee: 0.6585, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: -0.0117, r_hip_roll: -0.081, r_hip_pitch: 0.4302, r_knee: 0.7762, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0698}
- beat: 6.5
  pose: {head_pan: 0.0083, head_tilt: -0.2637, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.2297, l_elbow: 1.8956, r_shoulder_pitch: -0.0912, r_shoulder_roll: -0.2408, r_elbow: 1.9231, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0467, l_hip_pitch: 0.0613, l_knee: 0.6583, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0581, r_hip_yaw: -0.0114, r_hip_roll: -0.0812, r_hip_pitch: 0.4304, r_knee: 0.7763, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0699}
- beat: 6.625
  pose: {head_pan: 0.0082, head_tilt: -0.2638, l_shoulder_pitch: -0.0057, l_shoulder_roll: 0.2298, l_elbow: 1.8943, r_shoulder_pitch: -0.0976, r_shoulder_roll: -0.2425, r_elbow: 1.9263, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0464, l_hip_pitch: 0.0613, l_knee: 0.6581, l_ankle_pitch: 0.5453, l_ankle_roll: -0.058, r_hip_yaw: -0.0115, r_hip_roll: -0.0814, r_hip_pitch: 0.4305, r_knee: 0.7765, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.07}
- beat: 6.75
  pose: {head_pan: 0.0082, head_tilt: -0.2638, l_shoulder_pitch: -0.0076, l_shoulder_roll: 0.2301, l_elbow: 1.8938, r_shoulder_pitch: -0.101, r_shoulder_roll: -0.2432, r_elbow: 1.9252, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0614, l_knee: 0.658, l_ankle_pitch: 0.5453, l_ankle_roll: -0.058, r_hip_yaw: -0.0117, r_hip_roll: -0.0816, r_hip_pitch: 0.4306, r_knee: 0.7765, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.07}
- beat: 6.875
  pose: {head_pan: 0.0083, head_tilt: -0.2638, l_shoulder_pitch: -0.0097, l_shoulder_roll: 0.2302, l_elbow: 1.8941, r_shoulder_pitch: -0.1017, r_shoulder_roll: -0.2434, r_elbow: 1.9223, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0614, l_knee: 0.658, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0579, r_hip_yaw: -0.0117, r_hip_roll: -0.0817, r_hip_pitch: 0.4307, r_knee: 0.7766, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0701}
- beat: 7
  pose: {head_pan: 0.0083, head_tilt: -0.2638, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.2302, l_elbow: 1.8946, r_shoulder_pitch: -0.1018, r_shoulder_roll: -0.2434, r_elbow: 1.9198, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0615, l_knee: 0.6579, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0579, r_hip_yaw: -0.0117, r_hip_roll: -0.0817, r_hip_pitch: 0.4308, r_knee: 0.7766, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0701}
- beat: 7.125
  pose: {head_pan: 0.0084, head_tilt: -0.2639, l_shoulder_pitch: -0.0129, l_shoulder_roll: 0.2302, l_elbow: 1.8953, r_shoulder_pitch: -0.1018, r_shoulder_roll: -0.2435, r_elbow: 1.9169, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0615, l_knee: 0.6579, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0579, r_hip_yaw: -0.0117, r_hip_roll: -0.0818, r_hip_pitch: 0.4308, r_knee: 0.7766, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0701}
- beat: 7.25
  pose: {head_pan: 0.0085, head_tilt: -0.264, l_shoulder_pitch: -0.0158, l_shoulder_roll: 0.2301, l_elbow: 1.8966, r_shoulder_pitch: -0.1015, r_shoulder_roll: -0.2438, r_elbow: 1.9119, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0459, l_hip_pitch: 0.0615, l_knee: 0.6578, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0578, r_hip_yaw: -0.0116, r_hip_roll: -0.0819, r_hip_pitch: 0.4309, r_knee: 0.7766, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0702}
- beat: 7.375
  pose: {head_pan: 0.0087, head_tilt: -0.2643, l_shoulder_pitch: -0.0196, l_shoulder_roll: 0.2298, l_elbow: 1.8986, r_shoulder_pitch: -0.1003, r_shoulder_roll: -0.2445, r_elbow: 1.9057, l_hip_yaw: -0.0179,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0615, l_knee: 0.6577, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0577, r_hip_yaw: -0.0114, r_hip_roll: -0.0821, r_hip_pitch: 0.4311, r_knee: 0.7767, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0703}
- beat: 7.5
  pose: {head_pan: 0.0091, head_tilt: -0.2645, l_shoulder_pitch: -0.0207, l_shoulder_roll: 0.2287, l_elbow: 1.8992, r_shoulder_pitch: -0.0969, r_shoulder_roll: -0.2455, r_elbow: 1.9044, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0455, l_hip_pitch: 0.0618, l_knee: 0.6576, l_ankle_pitch: 0.545, l_ankle_roll: -0.0576, r_hip_yaw: -0.0108, r_hip_roll: -0.0824, r_hip_pitch: 0.4317, r_knee: 0.7766, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0704}
- beat: 7.625
  pose: {head_pan: 0.0096, head_tilt: -0.2646, l_shoulder_pitch: -0.0188, l_shoulder_roll: 0.2266, l_elbow: 1.8984, r_shoulder_pitch: -0.0941, r_shoulder_roll: -0.2453, r_elbow: 1.9075, l_hip_yaw: -0.0161,
    l_hip_roll: 0.0452, l_hip_pitch: 0.0623, l_knee: 0.6574, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0575, r_hip_yaw: -0.0096, r_hip_roll: -0.0826, r_hip_pitch: 0.4325, r_knee: 0.7764, r_ankle_pitch: 0.2935,
    r_ankle_roll: 0.0705}
- beat: 7.75
  pose: {head_pan: 0.01, head_tilt: -0.2649, l_shoulder_pitch: -0.0176, l_shoulder_roll: 0.2253, l_elbow: 1.8975, r_shoulder_pitch: -0.0926, r_shoulder_roll: -0.2447, r_elbow: 1.9074, l_hip_yaw: -0.0155,
    l_hip_roll: 0.0451, l_hip_pitch: 0.0625, l_knee: 0.6574, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0575, r_hip_yaw: -0.0091, r_hip_roll: -0.0828, r_hip_pitch: 0.4329, r_knee: 0.7764, r_ankle_pitch: 0.2932,
    r_ankle_roll: 0.0705}
- beat: 7.875
  pose: {head_pan: 0.0101, head_tilt: -0.2652, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.2247, l_elbow: 1.8952, r_shoulder_pitch: -0.0919, r_shoulder_roll: -0.2442, r_elbow: 1.9037, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0452, l_hip_pitch: 0.0626, l_knee: 0.6574, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0575, r_hip_yaw: -0.009, r_hip_roll: -0.0827, r_hip_pitch: 0.433, r_knee: 0.7762, r_ankle_pitch: 0.2931,
    r_ankle_roll: 0.0705}
- beat: 8
  pose: {head_pan: 0.0101, head_tilt: -0.2654, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.2243, l_elbow: 1.8925, r_shoulder_pitch: -0.0917, r_shoulder_roll: -0.2439, r_elbow: 1.8998, l_hip_yaw: -0.0153,
    l_hip_roll: 0.0453, l_hip_pitch: 0.0627, l_knee: 0.6575, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0575, r_hip_yaw: -0.0089, r_hip_roll: -0.0825, r_hip_pitch: 0.433, r_knee: 0.7761, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0705}
- beat: 8.125
  pose: {head_pan: 0.01, head_tilt: -0.2655, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.2237, l_elbow: 1.8866, r_shoulder_pitch: -0.0922, r_shoulder_roll: -0.2435, r_elbow: 1.8929, l_hip_yaw: -0.0153,
    l_hip_roll: 0.0456, l_hip_pitch: 0.0627, l_knee: 0.6577, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0576, r_hip_yaw: -0.0089, r_hip_roll: -0.0822, r_hip_pitch: 0.4329, r_knee: 0.776, r_ankle_pitch: 0.2929,
    r_ankle_roll: 0.0704}
- beat: 8.25
  pose: {head_pan: 0.0097, head_tilt: -0.2658, l_shoulder_pitch: -0.0175, l_shoulder_roll: 0.2222, l_elbow: 1.8717, r_shoulder_pitch: -0.0946, r_shoulder_roll: -0.2427, r_elbow: 1.877, l_hip_yaw: -0.0153,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0627, l_knee: 0.6579, l_ankle_pitch: 0.545, l_ankle_roll: -0.0578, r_hip_yaw: -0.0089, r_hip_roll: -0.0816, r_hip_pitch: 0.4326, r_knee: 0.7757, r_ankle_pitch: 0.2927,
    r_ankle_roll: 0.0702}
- beat: 8.375
  pose: {head_pan: 0.0092, head_tilt: -0.2661, l_shoulder_pitch: -0.0179, l_shoulder_roll: 0.2188, l_elbow: 1.8353, r_shoulder_pitch: -0.1038, r_shoulder_roll: -0.2413, r_elbow: 1.8404, l_hip_yaw: -0.0155,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0627, l_knee: 0.6584, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0581, r_hip_yaw: -0.0091, r_hip_roll: -0.0806, r_hip_pitch: 0.432, r_knee: 0.7751, r_ankle_pitch: 0.2926,
    r_ankle_roll: 0.0698}
- beat: 8.5
  pose: {head_pan: 0.0086, head_tilt: -0.266, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.2149, l_elbow: 1.7855, r_shoulder_pitch: -0.1296, r_shoulder_roll: -0.2434, r_elbow: 1.7942, l_hip_yaw: -0.0163,
    l_hip_roll: 0.048, l_hip_pitch: 0.0625, l_knee: 0.6587, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0583, r_hip_yaw: -0.0099, r_hip_roll: -0.0798, r_hip_pitch: 0.4313, r_knee: 0.7748, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0697}
- beat: 8.625
  pose: {head_pan: 0.0083, head_tilt: -0.2666, l_shoulder_pitch: -0.0279, l_shoulder_roll: 0.2111, l_elbow: 1.7597, r_shoulder_pitch: -0.1704, r_shoulder_roll: -0.258, r_elbow: 1.7904, l_hip_yaw: -0.0169,
    l_hip_roll: 0.048, l_hip_pitch: 0.0618, l_knee: 0.6583, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0581, r_hip_yaw: -0.0105, r_hip_roll: -0.0799, r_hip_pitch: 0.4308, r_knee: 0.7752, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0699}
- beat: 8.75
  pose: {head_pan: 0.008, head_tilt: -0.2685, l_shoulder_pitch: -0.0349, l_shoulder_roll: 0.2074, l_elbow: 1.7606, r_shoulder_pitch: -0.1982, r_shoulder_roll: -0.273, r_elbow: 1.8122, l_hip_yaw: -0.017,
    l_hip_roll: 0.0476, l_hip_pitch: 0.0613, l_knee: 0.6578, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0577, r_hip_yaw: -0.0107, r_hip_roll: -0.0803, r_hip_pitch: 0.4306, r_knee: 0.7756, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0703}
- beat: 8.875
  pose: {head_pan: 0.0076, head_tilt: -0.2705, l_shoulder_pitch: -0.039, l_shoulder_roll: 0.2052, l_elbow: 1.768, r_shoulder_pitch: -0.2079, r_shoulder_roll: -0.2794, r_elbow: 1.8277, l_hip_yaw: -0.017,
    l_hip_roll: 0.0473, l_hip_pitch: 0.0612, l_knee: 0.6576, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0575, r_hip_yaw: -0.0106, r_hip_roll: -0.0805, r_hip_pitch: 0.4306, r_knee: 0.7757, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0705}
- beat: 9
  pose: {head_pan: 0.0074, head_tilt: -0.2719, l_shoulder_pitch: -0.0413, l_shoulder_roll: 0.204, l_elbow: 1.7742, r_shoulder_pitch: -0.2109, r_shoulder_roll: -0.2818, r_elbow: 1.8368, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0612, l_knee: 0.6575, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0575, r_hip_yaw: -0.0106, r_hip_roll: -0.0806, r_hip_pitch: 0.4307, r_knee: 0.7757, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0706}
- beat: 9.125
  pose: {head_pan: 0.0071, head_tilt: -0.2736, l_shoulder_pitch: -0.0433, l_shoulder_roll: 0.2032, l_elbow: 1.7827, r_shoulder_pitch: -0.2116, r_shoulder_roll: -0.2828, r_elbow: 1.8474, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0614, l_knee: 0.6575, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0574, r_hip_yaw: -0.0104, r_hip_roll: -0.0807, r_hip_pitch: 0.431, r_knee: 0.7756, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0706}
- beat: 9.25
  pose: {head_pan: 0.0067, head_tilt: -0.2764, l_shoulder_pitch: -0.0457, l_shoulder_roll: 0.2025, l_elbow: 1.8009, r_shoulder_pitch: -0.2112, r_shoulder_roll: -0.2838, r_elbow: 1.8689, l_hip_yaw: -0.0161,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0618, l_knee: 0.6573, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0574, r_hip_yaw: -0.0098, r_hip_roll: -0.0807, r_hip_pitch: 0.4316, r_knee: 0.7755, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0706}
- beat: 9.375
  pose: {head_pan: 0.0061, head_tilt: -0.2809, l_shoulder_pitch: -0.0444, l_shoulder_roll: 0.2027, l_elbow: 1.8418, r_shoulder_pitch: -0.2071, r_shoulder_roll: -0.2853, r_elbow: 1.9162, l_hip_yaw: -0.0141,
    l_hip_roll: 0.0473, l_hip_pitch: 0.0629, l_knee: 0.6571, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0575, r_hip_yaw: -0.008, r_hip_roll: -0.0805, r_hip_pitch: 0.4332, r_knee: 0.7748, r_ankle_pitch: 0.2937,
    r_ankle_roll: 0.0705}
- beat: 9.5
  pose: {head_pan: 0.0055, head_tilt: -0.2874, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.2047, l_elbow: 1.9081, r_shoulder_pitch: -0.1916, r_shoulder_roll: -0.288, r_elbow: 1.9848, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0482, l_hip_pitch: 0.0658, l_knee: 0.6572, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0577, r_hip_yaw: -0.0045, r_hip_roll: -0.0796, r_hip_pitch: 0.4364, r_knee: 0.7728, r_ankle_pitch: 0.2907,
    r_ankle_roll: 0.0702}
- beat: 9.625
  pose: {head_pan: 0.005, head_tilt: -0.2955, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.2071, l_elbow: 1.9679, r_shoulder_pitch: -0.1706, r_shoulder_roll: -0.2886, r_elbow: 2.0325, l_hip_yaw: -0.0075,
    l_hip_roll: 0.0492, l_hip_pitch: 0.0687, l_knee: 0.6575, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0581, r_hip_yaw: -0.0019, r_hip_roll: -0.0786, r_hip_pitch: 0.439, r_knee: 0.7708, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0698}
- beat: 9.75
  pose: {head_pan: 0.0048, head_tilt: -0.3014, l_shoulder_pitch: -0.0189, l_shoulder_roll: 0.2075, l_elbow: 2.0044, r_shoulder_pitch: -0.1602, r_shoulder_roll: -0.288, r_elbow: 2.0542, l_hip_yaw: -0.006,
    l_hip_roll: 0.0496, l_hip_pitch: 0.0696, l_knee: 0.6576, l_ankle_pitch: 0.545, l_ankle_roll: -0.0583, r_hip_yaw: -0.0005, r_hip_roll: -0.0782, r_hip_pitch: 0.4401, r_knee: 0.77, r_ankle_pitch: 0.2869,
    r_ankle_roll: 0.0696}
- beat: 9.875
  pose: {head_pan: 0.0049, head_tilt: -0.3046, l_shoulder_pitch: -0.0202, l_shoulder_roll: 0.2068, l_elbow: 2.0238, r_shoulder_pitch: -0.1569, r_shoulder_roll: -0.2876, r_elbow: 2.0639, l_hip_yaw: -0.005,
    l_hip_roll: 0.0497, l_hip_pitch: 0.0698, l_knee: 0.6575, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0583, r_hip_yaw: 0.0005, r_hip_roll: -0.0781, r_hip_pitch: 0.4406, r_knee: 0.7699, r_ankle_pitch: 0.2866,
    r_ankle_roll: 0.0696}
- beat: 10
  pose: {head_pan: 0.005, head_tilt: -0.3063, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.2062, l_elbow: 2.0343, r_shoulder_pitch: -0.1556, r_shoulder_roll: -0.2873, r_elbow: 2.0687, l_hip_yaw: -0.0043,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0698, l_knee: 0.6574, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0583, r_hip_yaw: 0.0011, r_hip_roll: -0.078, r_hip_pitch: 0.4409, r_knee: 0.7698, r_ankle_pitch: 0.2864,
    r_ankle_roll: 0.0696}
- beat: 10.125
  pose: {head_pan: 0.0051, head_tilt: -0.3077, l_shoulder_pitch: -0.0224, l_shoulder_roll: 0.2054, l_elbow: 2.0431, r_shoulder_pitch: -0.1547, r_shoulder_roll: -0.2872, r_elbow: 2.072, l_hip_yaw: -0.0036,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0698, l_knee: 0.6573, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0583, r_hip_yaw: 0.0018, r_hip_roll: -0.078, r_hip_pitch: 0.4412, r_knee: 0.7698, r_ankle_pitch: 0.2863,
    r_ankle_roll: 0.0696}
- beat: 10.25
  pose: {head_pan: 0.0053, head_tilt: -0.3098, l_shoulder_pitch: -0.0242, l_shoulder_roll: 0.2041, l_elbow: 2.0555, r_shoulder_pitch: -0.1533, r_shoulder_roll: -0.2871, r_elbow: 2.0759, l_hip_yaw: -0.0026,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0698, l_knee: 0.6572, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0583, r_hip_yaw: 0.0028, r_hip_roll: -0.078, r_hip_pitch: 0.4416, r_knee: 0.7698, r_ankle_pitch: 0.286,
    r_ankle_roll: 0.0696}
- beat: 10.375
  pose: {head_pan: 0.0055, head_tilt: -0.312, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.2026, l_elbow: 2.0655, r_shoulder_pitch: -0.1503, r_shoulder_roll: -0.2873, r_elbow: 2.077, l_hip_yaw: -0.0016,
    l_hip_roll: 0.0498, l_hip_pitch: 0.07, l_knee: 0.6571, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: 0.0037, r_hip_roll: -0.0779, r_hip_pitch: 0.442, r_knee: 0.7696, r_ankle_pitch: 0.2857,
    r_ankle_roll: 0.0697}
- beat: 10.5
  pose: {head_pan: 0.0057, head_tilt: -0.3124, l_shoulder_pitch: -0.0255, l_shoulder_roll: 0.2022, l_elbow: 2.0434, r_shoulder_pitch: -0.1488, r_shoulder_roll: -0.2904, r_elbow: 2.0586, l_hip_yaw: -0.0016,
    l_hip_roll: 0.0501, l_hip_pitch: 0.0707, l_knee: 0.6574, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0583, r_hip_yaw: 0.0037, r_hip_roll: -0.0777, r_hip_pitch: 0.4423, r_knee: 0.769, r_ankle_pitch: 0.285,
    r_ankle_roll: 0.0696}
- beat: 10.625
  pose: {head_pan: 0.0064, head_tilt: -0.3078, l_shoulder_pitch: -0.0253, l_shoulder_roll: 0.2042, l_elbow: 1.9491, r_shoulder_pitch: -0.1709, r_shoulder_roll: -0.2984, r_elbow: 1.9915, l_hip_yaw: -0.003,
    l_hip_roll: 0.0506, l_hip_pitch: 0.0716, l_knee: 0.658, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0584, r_hip_yaw: 0.0023, r_hip_roll: -0.0772, r_hip_pitch: 0.4421, r_knee: 0.7682, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0695}
- beat: 10.75
  pose: {head_pan: 0.0073, head_tilt: -0.299, l_shoulder_pitch: -0.038, l_shoulder_roll: 0.204, l_elbow: 1.824, r_shoulder_pitch: -0.2118, r_shoulder_roll: -0.3061, r_elbow: 1.8984, l_hip_yaw: -0.0054,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0716, l_knee: 0.658, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0584, r_hip_yaw: -0.0002, r_hip_roll: -0.0769, r_hip_pitch: 0.4411, r_knee: 0.7681, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0695}
- beat: 10.875
  pose: {head_pan: 0.0082, head_tilt: -0.2913, l_shoulder_pitch: -0.0513, l_shoulder_roll: 0.2014, l_elbow: 1.7335, r_shoulder_pitch: -0.2437, r_shoulder_roll: -0.3121, r_elbow: 1.8239, l_hip_yaw: -0.0071,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0712, l_knee: 0.6577, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: -0.0019, r_hip_roll: -0.077, r_hip_pitch: 0.4404, r_knee: 0.7684, r_ankle_pitch: 0.2868,
    r_ankle_roll: 0.0697}
- beat: 11
  pose: {head_pan: 0.0088, head_tilt: -0.2861, l_shoulder_pitch: -0.0597, l_shoulder_roll: 0.1989, l_elbow: 1.6785, r_shoulder_pitch: -0.2631, r_shoulder_roll: -0.3165, r_elbow: 1.7752, l_hip_yaw: -0.0081,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0709, l_knee: 0.6574, l_ankle_pitch: 0.5455, l_ankle_roll: -0.058, r_hip_yaw: -0.0028, r_hip_roll: -0.0773, r_hip_pitch: 0.44, r_knee: 0.7687, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0699}
- beat: 11.125
  pose: {head_pan: 0.0096, head_tilt: -0.2803, l_shoulder_pitch: -0.0662, l_shoulder_roll: 0.195, l_elbow: 1.6233, r_shoulder_pitch: -0.2812, r_shoulder_roll: -0.323, r_elbow: 1.7212, l_hip_yaw: -0.0087,
    l_hip_roll: 0.0501, l_hip_pitch: 0.0708, l_knee: 0.6571, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0577, r_hip_yaw: -0.0035, r_hip_roll: -0.0777, r_hip_pitch: 0.4399, r_knee: 0.7689, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0702}
- beat: 11.25
  pose: {head_pan: 0.0111, head_tilt: -0.27, l_shoulder_pitch: -0.0724, l_shoulder_roll: 0.187, l_elbow: 1.5305, r_shoulder_pitch: -0.3082, r_shoulder_roll: -0.3369, r_elbow: 1.6253, l_hip_yaw: -0.0094,
    l_hip_roll: 0.0493, l_hip_pitch: 0.0711, l_knee: 0.6566, l_ankle_pitch: 0.5457, l_ankle_roll: -0.057, r_hip_yaw: -0.0043, r_hip_roll: -0.0784, r_hip_pitch: 0.4401, r_knee: 0.7689, r_ankle_pitch: 0.2889,
    r_ankle_roll: 0.0709}
- beat: 11.375
  pose: {head_pan: 0.014, head_tilt: -0.253, l_shoulder_pitch: -0.0637, l_shoulder_roll: 0.1702, l_elbow: 1.3849, r_shoulder_pitch: -0.3365, r_shoulder_roll: -0.3683, r_elbow: 1.4687, l_hip_yaw: -0.009,
    l_hip_roll: 0.0482, l_hip_pitch: 0.0731, l_knee: 0.6563, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0556, r_hip_yaw: -0.0042, r_hip_roll: -0.0796, r_hip_pitch: 0.4418, r_knee: 0.7676, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0722}
- beat: 11.5
  pose: {head_pan: 0.0185, head_tilt: -0.2319, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.1417, l_elbow: 1.2118, r_shoulder_pitch: -0.3467, r_shoulder_roll: -0.4233, r_elbow: 1.3094, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0785, l_knee: 0.6569, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0536, r_hip_yaw: -0.0014, r_hip_roll: -0.0809, r_hip_pitch: 0.4458, r_knee: 0.7635, r_ankle_pitch: 0.2841,
    r_ankle_roll: 0.0742}
- beat: 11.625
  pose: {head_pan: 0.0228, head_tilt: -0.2124, l_shoulder_pitch: 0.038, l_shoulder_roll: 0.1003, l_elbow: 1.0667, r_shoulder_pitch: -0.3526, r_shoulder_roll: -0.4832, r_elbow: 1.2323, l_hip_yaw: -0.0004,
    l_hip_roll: 0.0443, l_hip_pitch: 0.0847, l_knee: 0.6575, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0509, r_hip_yaw: 0.0033, r_hip_roll: -0.0834, r_hip_pitch: 0.4513, r_knee: 0.759, r_ankle_pitch: 0.2784,
    r_ankle_roll: 0.0768}
- beat: 11.75
  pose: {head_pan: 0.025, head_tilt: -0.199, l_shoulder_pitch: 0.082, l_shoulder_roll: 0.0639, l_elbow: 0.9848, r_shoulder_pitch: -0.3632, r_shoulder_roll: -0.5252, r_elbow: 1.2169, l_hip_yaw: 0.0033, l_hip_roll: 0.0423,
    l_hip_pitch: 0.0894, l_knee: 0.6582, l_ankle_pitch: 0.5425, l_ankle_roll: -0.0489, r_hip_yaw: 0.0066, r_hip_roll: -0.0853, r_hip_pitch: 0.4552, r_knee: 0.7556, r_ankle_pitch: 0.2742, r_ankle_roll: 0.0788}
- beat: 11.875
  pose: {head_pan: 0.0256, head_tilt: -0.1915, l_shoulder_pitch: 0.1057, l_shoulder_roll: 0.0456, l_elbow: 0.9535, r_shoulder_pitch: -0.3741, r_shoulder_roll: -0.5482, r_elbow: 1.2229, l_hip_yaw: 0.0047,
    l_hip_roll: 0.0417, l_hip_pitch: 0.0918, l_knee: 0.6588, l_ankle_pitch: 0.5421, l_ankle_roll: -0.048, r_hip_yaw: 0.0078, r_hip_roll: -0.086, r_hip_pitch: 0.4568, r_knee: 0.7537, r_ankle_pitch: 0.272,
    r_ankle_roll: 0.0797}
- beat: 12
  pose: {head_pan: 0.0257, head_tilt: -0.1875, l_shoulder_pitch: 0.118, l_shoulder_roll: 0.0371, l_elbow: 0.9413, r_shoulder_pitch: -0.3821, r_shoulder_roll: -0.5608, r_elbow: 1.2313, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0415, l_hip_pitch: 0.093, l_knee: 0.6591, l_ankle_pitch: 0.5419, l_ankle_roll: -0.0476, r_hip_yaw: 0.0082, r_hip_roll: -0.0861, r_hip_pitch: 0.4574, r_knee: 0.7527, r_ankle_pitch: 0.271,
    r_ankle_roll: 0.0801}
- beat: 12.125
  pose: {head_pan: 0.0257, head_tilt: -0.1838, l_shoulder_pitch: 0.1287, l_shoulder_roll: 0.03, l_elbow: 0.9333, r_shoulder_pitch: -0.3923, r_shoulder_roll: -0.5722, r_elbow: 1.2455, l_hip_yaw: 0.0054,
    l_hip_roll: 0.0414, l_hip_pitch: 0.0938, l_knee: 0.6594, l_ankle_pitch: 0.5418, l_ankle_roll: -0.0473, r_hip_yaw: 0.0084, r_hip_roll: -0.0863, r_hip_pitch: 0.4578, r_knee: 0.752, r_ankle_pitch: 0.2703,
    r_ankle_roll: 0.0804}
- beat: 12.25
  pose: {head_pan: 0.0256, head_tilt: -0.1779, l_shoulder_pitch: 0.146, l_shoulder_roll: 0.0175, l_elbow: 0.9203, r_shoulder_pitch: -0.4108, r_shoulder_roll: -0.59, r_elbow: 1.2753, l_hip_yaw: 0.0058, l_hip_roll: 0.041,
    l_hip_pitch: 0.0948, l_knee: 0.6598, l_ankle_pitch: 0.5416, l_ankle_roll: -0.0467, r_hip_yaw: 0.0088, r_hip_roll: -0.0867, r_hip_pitch: 0.4583, r_knee: 0.7511, r_ankle_pitch: 0.2694, r_ankle_roll: 0.0809}
- beat: 12.375
  pose: {head_pan: 0.0257, head_tilt: -0.1689, l_shoulder_pitch: 0.1732, l_shoulder_roll: -0.0071, l_elbow: 0.8933, r_shoulder_pitch: -0.439, r_shoulder_roll: -0.6137, r_elbow: 1.3333, l_hip_yaw: 0.007,
    l_hip_roll: 0.0397, l_hip_pitch: 0.0958, l_knee: 0.6601, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0457, r_hip_yaw: 0.0099, r_hip_roll: -0.088, r_hip_pitch: 0.4592, r_knee: 0.7503, r_ankle_pitch: 0.2682,
    r_ankle_roll: 0.082}
- beat: 12.5
  pose: {head_pan: 0.0258, head_tilt: -0.1575, l_shoulder_pitch: 0.205, l_shoulder_roll: -0.0379, l_elbow: 0.8583, r_shoulder_pitch: -0.4591, r_shoulder_roll: -0.6355, r_elbow: 1.4059, l_hip_yaw: 0.0087,
    l_hip_roll: 0.0381, l_hip_pitch: 0.0974, l_knee: 0.6604, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0445, r_hip_yaw: 0.0115, r_hip_roll: -0.0895, r_hip_pitch: 0.4606, r_knee: 0.7492, r_ankle_pitch: 0.2664,
    r_ankle_roll: 0.0832}
- beat: 12.625
  pose: {head_pan: 0.0255, head_tilt: -0.1471, l_shoulder_pitch: 0.2223, l_shoulder_roll: -0.0548, l_elbow: 0.8435, r_shoulder_pitch: -0.4643, r_shoulder_roll: -0.6482, r_elbow: 1.4642, l_hip_yaw: 0.0098,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0987, l_knee: 0.6609, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0441, r_hip_yaw: 0.0125, r_hip_roll: -0.0898, r_hip_pitch: 0.4615, r_knee: 0.7481, r_ankle_pitch: 0.2649,
    r_ankle_roll: 0.0836}
- beat: 12.75
  pose: {head_pan: 0.0255, head_tilt: -0.1407, l_shoulder_pitch: 0.2263, l_shoulder_roll: -0.0632, l_elbow: 0.8394, r_shoulder_pitch: -0.4598, r_shoulder_roll: -0.6496, r_elbow: 1.4931, l_hip_yaw: 0.0113,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0982, l_knee: 0.6611, l_ankle_pitch: 0.5408, l_ankle_roll: -0.044, r_hip_yaw: 0.0141, r_hip_roll: -0.0899, r_hip_pitch: 0.4616, r_knee: 0.7482, r_ankle_pitch: 0.2646,
    r_ankle_roll: 0.0837}
- beat: 12.875
  pose: {head_pan: 0.0255, head_tilt: -0.1373, l_shoulder_pitch: 0.2266, l_shoulder_roll: -0.0664, l_elbow: 0.8397, r_shoulder_pitch: -0.4541, r_shoulder_roll: -0.6469, r_elbow: 1.5036, l_hip_yaw: 0.0126,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0975, l_knee: 0.661, l_ankle_pitch: 0.5412, l_ankle_roll: -0.044, r_hip_yaw: 0.0155, r_hip_roll: -0.0899, r_hip_pitch: 0.4615, r_knee: 0.7485, r_ankle_pitch: 0.2646,
    r_ankle_roll: 0.0836}
- beat: 13
  pose: {head_pan: 0.0255, head_tilt: -0.1355, l_shoulder_pitch: 0.2263, l_shoulder_roll: -0.0675, l_elbow: 0.8412, r_shoulder_pitch: -0.4502, r_shoulder_roll: -0.6443, r_elbow: 1.5079, l_hip_yaw: 0.0135,
    l_hip_roll: 0.0379, l_hip_pitch: 0.0969, l_knee: 0.661, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0441, r_hip_yaw: 0.0164, r_hip_roll: -0.0898, r_hip_pitch: 0.4614, r_knee: 0.7487, r_ankle_pitch: 0.2646,
    r_ankle_roll: 0.0836}
- beat: 13.125
  pose: {head_pan: 0.0254, head_tilt: -0.1337, l_shoulder_pitch: 0.2254, l_shoulder_roll: -0.0676, l_elbow: 0.8446, r_shoulder_pitch: -0.4453, r_shoulder_roll: -0.6404, r_elbow: 1.5109, l_hip_yaw: 0.0144,
    l_hip_roll: 0.0381, l_hip_pitch: 0.0966, l_knee: 0.661, l_ankle_pitch: 0.5416, l_ankle_roll: -0.0442, r_hip_yaw: 0.0174, r_hip_roll: -0.0896, r_hip_pitch: 0.4614, r_knee: 0.7488, r_ankle_pitch: 0.2645,
    r_ankle_roll: 0.0835}
- beat: 13.25
  pose: {head_pan: 0.0251, head_tilt: -0.1307, l_shoulder_pitch: 0.2231, l_shoulder_roll: -0.0673, l_elbow: 0.852, r_shoulder_pitch: -0.4354, r_shoulder_roll: -0.6319, r_elbow: 1.5151, l_hip_yaw: 0.0158,
    l_hip_roll: 0.0386, l_hip_pitch: 0.0961, l_knee: 0.6611, l_ankle_pitch: 0.5419, l_ankle_roll: -0.0446, r_hip_yaw: 0.0188, r_hip_roll: -0.0891, r_hip_pitch: 0.4615, r_knee: 0.7489, r_ankle_pitch: 0.2643,
    r_ankle_roll: 0.0831}
- beat: 13.375
  pose: {head_pan: 0.0241, head_tilt: -0.126, l_shoulder_pitch: 0.2159, l_shoulder_roll: -0.0673, l_elbow: 0.8653, r_shoulder_pitch: -0.414, r_shoulder_roll: -0.6129, r_elbow: 1.5195, l_hip_yaw: 0.0174,
    l_hip_roll: 0.04, l_hip_pitch: 0.0959, l_knee: 0.6614, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0453, r_hip_yaw: 0.0204, r_hip_roll: -0.0877, r_hip_pitch: 0.4615, r_knee: 0.7486, r_ankle_pitch: 0.2637,
    r_ankle_roll: 0.0824}
- beat: 13.5
  pose: {head_pan: 0.0225, head_tilt: -0.1209, l_shoulder_pitch: 0.1988, l_shoulder_roll: -0.0711, l_elbow: 0.8799, r_shoulder_pitch: -0.3824, r_shoulder_roll: -0.5798, r_elbow: 1.5228, l_hip_yaw: 0.0181,
    l_hip_roll: 0.0422, l_hip_pitch: 0.0954, l_knee: 0.662, l_ankle_pitch: 0.5428, l_ankle_roll: -0.0464, r_hip_yaw: 0.0211, r_hip_roll: -0.0855, r_hip_pitch: 0.4608, r_knee: 0.7482, r_ankle_pitch: 0.2635,
    r_ankle_roll: 0.0813}
- beat: 13.625
  pose: {head_pan: 0.021, head_tilt: -0.1174, l_shoulder_pitch: 0.1811, l_shoulder_roll: -0.074, l_elbow: 0.8958, r_shoulder_pitch: -0.3504, r_shoulder_roll: -0.5374, r_elbow: 1.5124, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0445, l_hip_pitch: 0.0944, l_knee: 0.6625, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0477, r_hip_yaw: 0.0214, r_hip_roll: -0.0832, r_hip_pitch: 0.4597, r_knee: 0.7482, r_ankle_pitch: 0.2638,
    r_ankle_roll: 0.08}
- beat: 13.75
  pose: {head_pan: 0.0196, head_tilt: -0.1152, l_shoulder_pitch: 0.1697, l_shoulder_roll: -0.0742, l_elbow: 0.9078, r_shoulder_pitch: -0.3256, r_shoulder_roll: -0.5015, r_elbow: 1.4857, l_hip_yaw: 0.018,
    l_hip_roll: 0.0463, l_hip_pitch: 0.0937, l_knee: 0.6629, l_ankle_pitch: 0.5439, l_ankle_roll: -0.0487, r_hip_yaw: 0.0212, r_hip_roll: -0.0814, r_hip_pitch: 0.4588, r_knee: 0.7482, r_ankle_pitch: 0.2641,
    r_ankle_roll: 0.079}
- beat: 13.875
  pose: {head_pan: 0.0186, head_tilt: -0.114, l_shoulder_pitch: 0.162, l_shoulder_roll: -0.0742, l_elbow: 0.914, r_shoulder_pitch: -0.3137, r_shoulder_roll: -0.4823, r_elbow: 1.4661, l_hip_yaw: 0.0173,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0933, l_knee: 0.6631, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0492, r_hip_yaw: 0.0205, r_hip_roll: -0.0805, r_hip_pitch: 0.4581, r_knee: 0.7483, r_ankle_pitch: 0.2645,
    r_ankle_roll: 0.0785}
- beat: 14
  pose: {head_pan: 0.0181, head_tilt: -0.1133, l_shoulder_pitch: 0.157, l_shoulder_roll: -0.0744, l_elbow: 0.9173, r_shoulder_pitch: -0.3085, r_shoulder_roll: -0.4731, r_elbow: 1.4556, l_hip_yaw: 0.0167,
    l_hip_roll: 0.0476, l_hip_pitch: 0.093, l_knee: 0.6632, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0495, r_hip_yaw: 0.02, r_hip_roll: -0.0801, r_hip_pitch: 0.4576, r_knee: 0.7484, r_ankle_pitch: 0.2648,
    r_ankle_roll: 0.0783}
- beat: 14.125
  pose: {head_pan: 0.0175, head_tilt: -0.1127, l_shoulder_pitch: 0.1515, l_shoulder_roll: -0.0747, l_elbow: 0.9196, r_shoulder_pitch: -0.3063, r_shoulder_roll: -0.4676, r_elbow: 1.4495, l_hip_yaw: 0.0159,
    l_hip_roll: 0.0478, l_hip_pitch: 0.0926, l_knee: 0.6631, l_ankle_pitch: 0.5443, l_ankle_roll: -0.0496, r_hip_yaw: 0.0193, r_hip_roll: -0.0799, r_hip_pitch: 0.4571, r_knee: 0.7486, r_ankle_pitch: 0.2653,
    r_ankle_roll: 0.0781}
- beat: 14.25
  pose: {head_pan: 0.0166, head_tilt: -0.1117, l_shoulder_pitch: 0.142, l_shoulder_roll: -0.075, l_elbow: 0.9223, r_shoulder_pitch: -0.3062, r_shoulder_roll: -0.4631, r_elbow: 1.4463, l_hip_yaw: 0.0147,
    l_hip_roll: 0.0478, l_hip_pitch: 0.092, l_knee: 0.663, l_ankle_pitch: 0.5445, l_ankle_roll: -0.0496, r_hip_yaw: 0.0181, r_hip_roll: -0.0799, r_hip_pitch: 0.4563, r_knee: 0.7492, r_ankle_pitch: 0.2662,
    r_ankle_roll: 0.0781}
- beat: 14.375
  pose: {head_pan: 0.0155, head_tilt: -0.1107, l_shoulder_pitch: 0.1272, l_shoulder_roll: -0.0741, l_elbow: 0.9224, r_shoulder_pitch: -0.316, r_shoulder_roll: -0.4687, r_elbow: 1.463, l_hip_yaw: 0.0129,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0907, l_knee: 0.6624, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0494, r_hip_yaw: 0.0163, r_hip_roll: -0.0805, r_hip_pitch: 0.4552, r_knee: 0.7504, r_ankle_pitch: 0.268,
    r_ankle_roll: 0.0783}
- beat: 14.5
  pose: {head_pan: 0.0149, head_tilt: -0.1112, l_shoulder_pitch: 0.114, l_shoulder_roll: -0.0684, l_elbow: 0.921, r_shoulder_pitch: -0.3372, r_shoulder_roll: -0.4871, r_elbow: 1.4973, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0888, l_knee: 0.6616, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0489, r_hip_yaw: 0.014, r_hip_roll: -0.0819, r_hip_pitch: 0.4538, r_knee: 0.7522, r_ankle_pitch: 0.2704,
    r_ankle_roll: 0.0788}
- beat: 14.625
  pose: {head_pan: 0.0145, head_tilt: -0.1127, l_shoulder_pitch: 0.1123, l_shoulder_roll: -0.0582, l_elbow: 0.9221, r_shoulder_pitch: -0.3527, r_shoulder_roll: -0.5018, r_elbow: 1.4952, l_hip_yaw: 0.0078,
    l_hip_roll: 0.0445, l_hip_pitch: 0.0869, l_knee: 0.661, l_ankle_pitch: 0.545, l_ankle_roll: -0.0485, r_hip_yaw: 0.0115, r_hip_roll: -0.0832, r_hip_pitch: 0.4522, r_knee: 0.754, r_ankle_pitch: 0.2726,
    r_ankle_roll: 0.0793}
- beat: 14.75
  pose: {head_pan: 0.0139, head_tilt: -0.1138, l_shoulder_pitch: 0.1152, l_shoulder_roll: -0.0461, l_elbow: 0.9159, r_shoulder_pitch: -0.3552, r_shoulder_roll: -0.5038, r_elbow: 1.4537, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0441, l_hip_pitch: 0.0856, l_knee: 0.6608, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0484, r_hip_yaw: 0.0096, r_hip_roll: -0.0836, r_hip_pitch: 0.4508, r_knee: 0.7551, r_ankle_pitch: 0.2741,
    r_ankle_roll: 0.0794}
- beat: 14.875
  pose: {head_pan: 0.0134, head_tilt: -0.1145, l_shoulder_pitch: 0.117, l_shoulder_roll: -0.0368, l_elbow: 0.9038, r_shoulder_pitch: -0.3505, r_shoulder_roll: -0.4984, r_elbow: 1.412, l_hip_yaw: 0.0042,
    l_hip_roll: 0.0441, l_hip_pitch: 0.085, l_knee: 0.6608, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0485, r_hip_yaw: 0.0081, r_hip_roll: -0.0836, r_hip_pitch: 0.4499, r_knee: 0.7556, r_ankle_pitch: 0.2749,
    r_ankle_roll: 0.0792}
- beat: 15
  pose: {head_pan: 0.013, head_tilt: -0.1149, l_shoulder_pitch: 0.1179, l_shoulder_roll: -0.031, l_elbow: 0.893, r_shoulder_pitch: -0.3457, r_shoulder_roll: -0.4929, r_elbow: 1.3839, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0442, l_hip_pitch: 0.0847, l_knee: 0.6608, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0487, r_hip_yaw: 0.0071, r_hip_roll: -0.0835, r_hip_pitch: 0.4494, r_knee: 0.7559, r_ankle_pitch: 0.2754,
    r_ankle_roll: 0.0791}
- beat: 15.125
  pose: {head_pan: 0.0127, head_tilt: -0.1154, l_shoulder_pitch: 0.1187, l_shoulder_roll: -0.0253, l_elbow: 0.8758, r_shoulder_pitch: -0.339, r_shoulder_roll: -0.4853, r_elbow: 1.3551, l_hip_yaw: 0.002,
    l_hip_roll: 0.0443, l_hip_pitch: 0.0844, l_knee: 0.6607, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0488, r_hip_yaw: 0.006, r_hip_roll: -0.0834, r_hip_pitch: 0.4489, r_knee: 0.7562, r_ankle_pitch: 0.276,
    r_ankle_roll: 0.0789}
- beat: 15.25
  pose: {head_pan: 0.0121, head_tilt: -0.1162, l_shoulder_pitch: 0.1199, l_shoulder_roll: -0.0159, l_elbow: 0.8385, r_shoulder_pitch: -0.3268, r_shoulder_roll: -0.4714, r_elbow: 1.3093, l_hip_yaw: 0.0002,
    l_hip_roll: 0.0444, l_hip_pitch: 0.0837, l_knee: 0.6605, l_ankle_pitch: 0.545, l_ankle_roll: -0.0491, r_hip_yaw: 0.0043, r_hip_roll: -0.0833, r_hip_pitch: 0.448, r_knee: 0.7569, r_ankle_pitch: 0.277,
    r_ankle_roll: 0.0786}
- beat: 15.375
  pose: {head_pan: 0.0115, head_tilt: -0.1182, l_shoulder_pitch: 0.1202, l_shoulder_roll: -0.0, l_elbow: 0.7566, r_shoulder_pitch: -0.3081, r_shoulder_roll: -0.4503, r_elbow: 1.2517, l_hip_yaw: -0.0018,
    l_hip_roll: 0.0439, l_hip_pitch: 0.0817, l_knee: 0.6597, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0494, r_hip_yaw: 0.0024, r_hip_roll: -0.0838, r_hip_pitch: 0.4467, r_knee: 0.7589, r_ankle_pitch: 0.2792,
    r_ankle_roll: 0.0783}
- beat: 15.5
  pose: {head_pan: 0.0111, head_tilt: -0.1232, l_shoulder_pitch: 0.1107, l_shoulder_roll: 0.0264, l_elbow: 0.6331, r_shoulder_pitch: -0.2949, r_shoulder_roll: -0.4343, r_elbow: 1.2113, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0428, l_hip_pitch: 0.0754, l_knee: 0.6579, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0498, r_hip_yaw: 0.0014, r_hip_roll: -0.085, r_hip_pitch: 0.4433, r_knee: 0.7639, r_ankle_pitch: 0.2844,
    r_ankle_roll: 0.078}
- beat: 15.625
  pose: {head_pan: 0.0104, head_tilt: -0.1302, l_shoulder_pitch: 0.0923, l_shoulder_roll: 0.055, l_elbow: 0.5191, r_shoulder_pitch: -0.2894, r_shoulder_roll: -0.4234, r_elbow: 1.1817, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0419, l_hip_pitch: 0.0664, l_knee: 0.656, l_ankle_pitch: 0.5488, l_ankle_roll: -0.0503, r_hip_yaw: 0.0005, r_hip_roll: -0.0859, r_hip_pitch: 0.4381, r_knee: 0.7703, r_ankle_pitch: 0.2914,
    r_ankle_roll: 0.0776}
- beat: 15.75
  pose: {head_pan: 0.0094, head_tilt: -0.135, l_shoulder_pitch: 0.0779, l_shoulder_roll: 0.0777, l_elbow: 0.4278, r_shoulder_pitch: -0.2821, r_shoulder_roll: -0.4085, r_elbow: 1.1511, l_hip_yaw: -0.006,
    l_hip_roll: 0.0419, l_hip_pitch: 0.0606, l_knee: 0.6546, l_ankle_pitch: 0.5504, l_ankle_roll: -0.051, r_hip_yaw: -0.0004, r_hip_roll: -0.086, r_hip_pitch: 0.4347, r_knee: 0.7745, r_ankle_pitch: 0.2962,
    r_ankle_roll: 0.077}
- beat: 15.875
  pose: {head_pan: 0.0085, head_tilt: -0.1376, l_shoulder_pitch: 0.0679, l_shoulder_roll: 0.0932, l_elbow: 0.3681, r_shoulder_pitch: -0.2771, r_shoulder_roll: -0.3962, r_elbow: 1.1309, l_hip_yaw: -0.007,
    l_hip_roll: 0.0422, l_hip_pitch: 0.0577, l_knee: 0.6537, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0516, r_hip_yaw: -0.0012, r_hip_roll: -0.0857, r_hip_pitch: 0.4329, r_knee: 0.7767, r_ankle_pitch: 0.2989,
    r_ankle_roll: 0.0764}
- beat: 16
  pose: {head_pan: 0.0079, head_tilt: -0.139, l_shoulder_pitch: 0.0613, l_shoulder_roll: 0.103, l_elbow: 0.3335, r_shoulder_pitch: -0.2746, r_shoulder_roll: -0.3887, r_elbow: 1.1198, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0561, l_knee: 0.6532, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0521, r_hip_yaw: -0.0018, r_hip_roll: -0.0853, r_hip_pitch: 0.432, r_knee: 0.7779, r_ankle_pitch: 0.3004,
    r_ankle_roll: 0.076}
