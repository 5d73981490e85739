# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_057_060
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 57-60
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0098, head_tilt: -0.2696, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.2436, l_elbow: 1.9214, r_shoulder_pitch: -0.1207, r_shoulder_roll: -0.2365, r_elbow: 1.9036, l_hip_yaw: -0.0307,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0622, l_knee: 0.6643, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0628, r_hip_yaw: -0.0238, r_hip_roll: -0.068, r_hip_pitch: 0.421, r_knee: 0.7699, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0652}
- beat: 0.125
  pose: {head_pan: 0.0098, head_tilt: -0.2691, l_shoulder_pitch: -0.0238, l_shoulder_roll: 0.2418, l_elbow: 1.9226, r_shoulder_pitch: -0.1176, r_shoulder_roll: -0.2348, r_elbow: 1.9042, l_hip_yaw: -0.0311,
    l_hip_roll: 0.0591, l_hip_pitch: 0.0628, l_knee: 0.6641, l_ankle_pitch: 0.548, l_ankle_roll: -0.0626, r_hip_yaw: -0.0242, r_hip_roll: -0.0688, r_hip_pitch: 0.4216, r_knee: 0.77, r_ankle_pitch: 0.2951,
    r_ankle_roll: 0.0655}
- beat: 0.25
  pose: {head_pan: 0.0099, head_tilt: -0.2687, l_shoulder_pitch: -0.0225, l_shoulder_roll: 0.2398, l_elbow: 1.9236, r_shoulder_pitch: -0.114, r_shoulder_roll: -0.2335, r_elbow: 1.9044, l_hip_yaw: -0.0313,
    l_hip_roll: 0.0584, l_hip_pitch: 0.0634, l_knee: 0.6639, l_ankle_pitch: 0.5475, l_ankle_roll: -0.0623, r_hip_yaw: -0.0245, r_hip_roll: -0.0695, r_hip_pitch: 0.4222, r_knee: 0.77, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0657}
- beat: 0.375
  pose: {head_pan: 0.01, head_tilt: -0.2684, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.2383, l_elbow: 1.9251, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.2328, r_elbow: 1.9043, l_hip_yaw: -0.0313,
    l_hip_roll: 0.0576, l_hip_pitch: 0.064, l_knee: 0.6636, l_ankle_pitch: 0.5471, l_ankle_roll: -0.062, r_hip_yaw: -0.0246, r_hip_roll: -0.0702, r_hip_pitch: 0.4228, r_knee: 0.77, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.066}
- beat: 0.5
  pose: {head_pan: 0.0102, head_tilt: -0.2681, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.2377, l_elbow: 1.9274, r_shoulder_pitch: -0.1089, r_shoulder_roll: -0.2326, r_elbow: 1.9042, l_hip_yaw: -0.0309,
    l_hip_roll: 0.057, l_hip_pitch: 0.0644, l_knee: 0.6633, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0618, r_hip_yaw: -0.0243, r_hip_roll: -0.0709, r_hip_pitch: 0.4235, r_knee: 0.7702, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0662}
- beat: 0.625
  pose: {head_pan: 0.0102, head_tilt: -0.268, l_shoulder_pitch: -0.0208, l_shoulder_roll: 0.2377, l_elbow: 1.9304, r_shoulder_pitch: -0.1074, r_shoulder_roll: -0.2329, r_elbow: 1.9036, l_hip_yaw: -0.0303,
    l_hip_roll: 0.0563, l_hip_pitch: 0.0645, l_knee: 0.663, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0616, r_hip_yaw: -0.0237, r_hip_roll: -0.0715, r_hip_pitch: 0.4241, r_knee: 0.7704, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0664}
- beat: 0.75
  pose: {head_pan: 0.01, head_tilt: -0.2681, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.2376, l_elbow: 1.9332, r_shoulder_pitch: -0.1063, r_shoulder_roll: -0.2332, r_elbow: 1.903, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0557, l_hip_pitch: 0.0644, l_knee: 0.6627, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0614, r_hip_yaw: -0.0231, r_hip_roll: -0.0721, r_hip_pitch: 0.4245, r_knee: 0.7707, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0667}
- beat: 0.875
  pose: {head_pan: 0.0098, head_tilt: -0.2684, l_shoulder_pitch: -0.0216, l_shoulder_roll: 0.2371, l_elbow: 1.9349, r_shoulder_pitch: -0.1057, r_shoulder_roll: -0.2334, r_elbow: 1.903, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0551, l_hip_pitch: 0.0641, l_knee: 0.6624, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0611, r_hip_yaw: -0.0229, r_hip_roll: -0.0728, r_hip_pitch: 0.4247, r_knee: 0.7711, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0669}
- beat: 1
  pose: {head_pan: 0.0096, head_tilt: -0.2689, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.2365, l_elbow: 1.9354, r_shoulder_pitch: -0.1058, r_shoulder_roll: -0.2335, r_elbow: 1.9041, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0543, l_hip_pitch: 0.0639, l_knee: 0.6621, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0609, r_hip_yaw: -0.0229, r_hip_roll: -0.0735, r_hip_pitch: 0.4248, r_knee: 0.7716, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0672}
- beat: 1.125
  pose: {head_pan: 0.0094, head_tilt: -0.2693, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.2363, l_elbow: 1.9351, r_shoulder_pitch: -0.1068, r_shoulder_roll: -0.2339, r_elbow: 1.9062, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0535, l_hip_pitch: 0.0636, l_knee: 0.6618, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0606, r_hip_yaw: -0.0231, r_hip_roll: -0.0743, r_hip_pitch: 0.4248, r_knee: 0.7721, r_ankle_pitch: 0.2951,
    r_ankle_roll: 0.0675}
- beat: 1.25
  pose: {head_pan: 0.0094, head_tilt: -0.2696, l_shoulder_pitch: -0.0199, l_shoulder_roll: 0.2363, l_elbow: 1.9344, r_shoulder_pitch: -0.1085, r_shoulder_roll: -0.2348, r_elbow: 1.9093, l_hip_yaw: -0.03,
    l_hip_roll: 0.0526, l_hip_pitch: 0.0633, l_knee: 0.6615, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0603, r_hip_yaw: -0.0233, r_hip_roll: -0.0752, r_hip_pitch: 0.4249, r_knee: 0.7727, r_ankle_pitch: 0.2955,
    r_ankle_roll: 0.0678}
- beat: 1.375
  pose: {head_pan: 0.0096, head_tilt: -0.2697, l_shoulder_pitch: -0.0193, l_shoulder_roll: 0.2365, l_elbow: 1.9336, r_shoulder_pitch: -0.1106, r_shoulder_roll: -0.2361, r_elbow: 1.9131, l_hip_yaw: -0.03,
    l_hip_roll: 0.0517, l_hip_pitch: 0.0631, l_knee: 0.6611, l_ankle_pitch: 0.5458, l_ankle_roll: -0.06, r_hip_yaw: -0.0233, r_hip_roll: -0.0761, r_hip_pitch: 0.4251, r_knee: 0.7733, r_ankle_pitch: 0.2959,
    r_ankle_roll: 0.0681}
- beat: 1.5
  pose: {head_pan: 0.01, head_tilt: -0.2699, l_shoulder_pitch: -0.0191, l_shoulder_roll: 0.2364, l_elbow: 1.9329, r_shoulder_pitch: -0.1129, r_shoulder_roll: -0.2377, r_elbow: 1.9172, l_hip_yaw: -0.0298,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0627, l_knee: 0.6606, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0596, r_hip_yaw: -0.0231, r_hip_roll: -0.0771, r_hip_pitch: 0.4253, r_knee: 0.7739, r_ankle_pitch: 0.2962,
    r_ankle_roll: 0.0684}
- beat: 1.625
  pose: {head_pan: 0.0105, head_tilt: -0.27, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.236, l_elbow: 1.9324, r_shoulder_pitch: -0.1157, r_shoulder_roll: -0.2391, r_elbow: 1.9209, l_hip_yaw: -0.0296,
    l_hip_roll: 0.0497, l_hip_pitch: 0.0624, l_knee: 0.6602, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0592, r_hip_yaw: -0.0229, r_hip_roll: -0.0781, r_hip_pitch: 0.4256, r_knee: 0.7746, r_ankle_pitch: 0.2966,
    r_ankle_roll: 0.0688}
- beat: 1.75
  pose: {head_pan: 0.011, head_tilt: -0.2699, l_shoulder_pitch: -0.0201, l_shoulder_roll: 0.2353, l_elbow: 1.932, r_shoulder_pitch: -0.1184, r_shoulder_roll: -0.2402, r_elbow: 1.9238, l_hip_yaw: -0.0295,
    l_hip_roll: 0.0488, l_hip_pitch: 0.0621, l_knee: 0.6597, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0589, r_hip_yaw: -0.0228, r_hip_roll: -0.0791, r_hip_pitch: 0.4259, r_knee: 0.7752, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0691}
- beat: 1.875
  pose: {head_pan: 0.0114, head_tilt: -0.2695, l_shoulder_pitch: -0.021, l_shoulder_roll: 0.2345, l_elbow: 1.9317, r_shoulder_pitch: -0.12, r_shoulder_roll: -0.2408, r_elbow: 1.9254, l_hip_yaw: -0.0294,
    l_hip_roll: 0.048, l_hip_pitch: 0.0621, l_knee: 0.6594, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0586, r_hip_yaw: -0.0227, r_hip_roll: -0.0799, r_hip_pitch: 0.4262, r_knee: 0.7756, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0694}
- beat: 2
  pose: {head_pan: 0.0118, head_tilt: -0.2689, l_shoulder_pitch: -0.0219, l_shoulder_roll: 0.2337, l_elbow: 1.9313, r_shoulder_pitch: -0.12, r_shoulder_roll: -0.241, r_elbow: 1.9252, l_hip_yaw: -0.0294,
    l_hip_roll: 0.0474, l_hip_pitch: 0.0621, l_knee: 0.6591, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0584, r_hip_yaw: -0.0227, r_hip_roll: -0.0805, r_hip_pitch: 0.4265, r_knee: 0.7758, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0697}
- beat: 2.125
  pose: {head_pan: 0.0121, head_tilt: -0.2683, l_shoulder_pitch: -0.023, l_shoulder_roll: 0.2331, l_elbow: 1.9311, r_shoulder_pitch: -0.1184, r_shoulder_roll: -0.2405, r_elbow: 1.9234, l_hip_yaw: -0.0293,
    l_hip_roll: 0.047, l_hip_pitch: 0.0622, l_knee: 0.659, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0583, r_hip_yaw: -0.0226, r_hip_roll: -0.0809, r_hip_pitch: 0.4267, r_knee: 0.776, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0698}
- beat: 2.25
  pose: {head_pan: 0.0124, head_tilt: -0.2677, l_shoulder_pitch: -0.0243, l_shoulder_roll: 0.2325, l_elbow: 1.9313, r_shoulder_pitch: -0.1158, r_shoulder_roll: -0.2397, r_elbow: 1.9212, l_hip_yaw: -0.029,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0621, l_knee: 0.6589, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0582, r_hip_yaw: -0.0224, r_hip_roll: -0.081, r_hip_pitch: 0.4269, r_knee: 0.7761, r_ankle_pitch: 0.2972,
    r_ankle_roll: 0.0698}
- beat: 2.375
  pose: {head_pan: 0.0125, head_tilt: -0.2672, l_shoulder_pitch: -0.0256, l_shoulder_roll: 0.232, l_elbow: 1.9318, r_shoulder_pitch: -0.1127, r_shoulder_roll: -0.2388, r_elbow: 1.9192, l_hip_yaw: -0.0286,
    l_hip_roll: 0.0468, l_hip_pitch: 0.062, l_knee: 0.6588, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0582, r_hip_yaw: -0.0219, r_hip_roll: -0.0811, r_hip_pitch: 0.427, r_knee: 0.7762, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0699}
- beat: 2.5
  pose: {head_pan: 0.0127, head_tilt: -0.2667, l_shoulder_pitch: -0.0271, l_shoulder_roll: 0.2316, l_elbow: 1.9325, r_shoulder_pitch: -0.1097, r_shoulder_roll: -0.2379, r_elbow: 1.9177, l_hip_yaw: -0.028,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0619, l_knee: 0.6588, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0582, r_hip_yaw: -0.0213, r_hip_roll: -0.0811, r_hip_pitch: 0.4271, r_knee: 0.7763, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.0699}
- beat: 2.625
  pose: {head_pan: 0.0128, head_tilt: -0.2663, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.2315, l_elbow: 1.933, r_shoulder_pitch: -0.1071, r_shoulder_roll: -0.237, r_elbow: 1.9159, l_hip_yaw: -0.0271,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0616, l_knee: 0.6587, l_ankle_pitch: 0.545, l_ankle_roll: -0.0582, r_hip_yaw: -0.0204, r_hip_roll: -0.0811, r_hip_pitch: 0.4273, r_knee: 0.7764, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0699}
- beat: 2.75
  pose: {head_pan: 0.0129, head_tilt: -0.2661, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.2316, l_elbow: 1.9331, r_shoulder_pitch: -0.1051, r_shoulder_roll: -0.2359, r_elbow: 1.9137, l_hip_yaw: -0.0259,
    l_hip_roll: 0.0467, l_hip_pitch: 0.0612, l_knee: 0.6586, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0582, r_hip_yaw: -0.0192, r_hip_roll: -0.0812, r_hip_pitch: 0.4275, r_knee: 0.7766, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.0699}
- beat: 2.875
  pose: {head_pan: 0.013, head_tilt: -0.266, l_shoulder_pitch: -0.0313, l_shoulder_roll: 0.2319, l_elbow: 1.9329, r_shoulder_pitch: -0.1039, r_shoulder_roll: -0.2349, r_elbow: 1.9117, l_hip_yaw: -0.0247,
    l_hip_roll: 0.0466, l_hip_pitch: 0.0607, l_knee: 0.6584, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.018, r_hip_roll: -0.0813, r_hip_pitch: 0.4277, r_knee: 0.7769, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.0699}
- beat: 3
  pose: {head_pan: 0.0131, head_tilt: -0.2661, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.2325, l_elbow: 1.9325, r_shoulder_pitch: -0.1033, r_shoulder_roll: -0.2344, r_elbow: 1.9104, l_hip_yaw: -0.0234,
    l_hip_roll: 0.0465, l_hip_pitch: 0.0601, l_knee: 0.6582, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0581, r_hip_yaw: -0.0167, r_hip_roll: -0.0814, r_hip_pitch: 0.4278, r_knee: 0.7774, r_ankle_pitch: 0.2969,
    r_ankle_roll: 0.0699}
- beat: 3.125
  pose: {head_pan: 0.0131, head_tilt: -0.266, l_shoulder_pitch: -0.0329, l_shoulder_roll: 0.2333, l_elbow: 1.932, r_shoulder_pitch: -0.1031, r_shoulder_roll: -0.2344, r_elbow: 1.9102, l_hip_yaw: -0.0222,
    l_hip_roll: 0.0463, l_hip_pitch: 0.0594, l_knee: 0.658, l_ankle_pitch: 0.5458, l_ankle_roll: -0.0581, r_hip_yaw: -0.0155, r_hip_roll: -0.0816, r_hip_pitch: 0.4279, r_knee: 0.7778, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.07}
- beat: 3.25
  pose: {head_pan: 0.0131, head_tilt: -0.2656, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.234, l_elbow: 1.9313, r_shoulder_pitch: -0.1032, r_shoulder_roll: -0.2348, r_elbow: 1.911, l_hip_yaw: -0.0212,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0589, l_knee: 0.6578, l_ankle_pitch: 0.546, l_ankle_roll: -0.058, r_hip_yaw: -0.0144, r_hip_roll: -0.0817, r_hip_pitch: 0.428, r_knee: 0.7781, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.07}
- beat: 3.375
  pose: {head_pan: 0.013, head_tilt: -0.2651, l_shoulder_pitch: -0.0325, l_shoulder_roll: 0.2346, l_elbow: 1.9304, r_shoulder_pitch: -0.1037, r_shoulder_roll: -0.2355, r_elbow: 1.9129, l_hip_yaw: -0.0203,
    l_hip_roll: 0.046, l_hip_pitch: 0.0584, l_knee: 0.6577, l_ankle_pitch: 0.5462, l_ankle_roll: -0.058, r_hip_yaw: -0.0135, r_hip_roll: -0.0819, r_hip_pitch: 0.4281, r_knee: 0.7784, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0701}
- beat: 3.5
  pose: {head_pan: 0.0129, head_tilt: -0.2648, l_shoulder_pitch: -0.0316, l_shoulder_roll: 0.2349, l_elbow: 1.9289, r_shoulder_pitch: -0.1047, r_shoulder_roll: -0.2366, r_elbow: 1.9155, l_hip_yaw: -0.0193,
    l_hip_roll: 0.0459, l_hip_pitch: 0.0578, l_knee: 0.6575, l_ankle_pitch: 0.5464, l_ankle_roll: -0.058, r_hip_yaw: -0.0124, r_hip_roll: -0.082, r_hip_pitch: 0.4281, r_knee: 0.7788, r_ankle_pitch: 0.2973,
    r_ankle_roll: 0.0701}
- beat: 3.625
  pose: {head_pan: 0.013, head_tilt: -0.265, l_shoulder_pitch: -0.0305, l_shoulder_roll: 0.2346, l_elbow: 1.9268, r_shoulder_pitch: -0.1055, r_shoulder_roll: -0.2378, r_elbow: 1.918, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0457, l_hip_pitch: 0.057, l_knee: 0.6574, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0579, r_hip_yaw: -0.0113, r_hip_roll: -0.0821, r_hip_pitch: 0.428, r_knee: 0.7793, r_ankle_pitch: 0.2975,
    r_ankle_roll: 0.0702}
- beat: 3.75
  pose: {head_pan: 0.013, head_tilt: -0.2653, l_shoulder_pitch: -0.0297, l_shoulder_roll: 0.2339, l_elbow: 1.9247, r_shoulder_pitch: -0.1048, r_shoulder_roll: -0.2387, r_elbow: 1.9194, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0457, l_hip_pitch: 0.0563, l_knee: 0.6573, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0578, r_hip_yaw: -0.0104, r_hip_roll: -0.0822, r_hip_pitch: 0.4279, r_knee: 0.7796, r_ankle_pitch: 0.2976,
    r_ankle_roll: 0.0702}
- beat: 3.875
  pose: {head_pan: 0.013, head_tilt: -0.2655, l_shoulder_pitch: -0.0292, l_shoulder_roll: 0.233, l_elbow: 1.923, r_shoulder_pitch: -0.1025, r_shoulder_roll: -0.2392, r_elbow: 1.92, l_hip_yaw: -0.0168, l_hip_roll: 0.0457,
    l_hip_pitch: 0.0561, l_knee: 0.6573, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0578, r_hip_yaw: -0.0099, r_hip_roll: -0.0822, r_hip_pitch: 0.4278, r_knee: 0.7797, r_ankle_pitch: 0.2976, r_ankle_roll: 0.0702}
- beat: 4
  pose: {head_pan: 0.0129, head_tilt: -0.2654, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.232, l_elbow: 1.9218, r_shoulder_pitch: -0.0995, r_shoulder_roll: -0.2393, r_elbow: 1.9202, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0562, l_knee: 0.6574, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0579, r_hip_yaw: -0.0096, r_hip_roll: -0.0821, r_hip_pitch: 0.4279, r_knee: 0.7796, r_ankle_pitch: 0.2974,
    r_ankle_roll: 0.0702}
- beat: 4.125
  pose: {head_pan: 0.0129, head_tilt: -0.2651, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.2313, l_elbow: 1.9209, r_shoulder_pitch: -0.0969, r_shoulder_roll: -0.2393, r_elbow: 1.9205, l_hip_yaw: -0.0165,
    l_hip_roll: 0.046, l_hip_pitch: 0.0565, l_knee: 0.6575, l_ankle_pitch: 0.547, l_ankle_roll: -0.0579, r_hip_yaw: -0.0096, r_hip_roll: -0.0819, r_hip_pitch: 0.4281, r_knee: 0.7793, r_ankle_pitch: 0.2971,
    r_ankle_roll: 0.0701}
- beat: 4.25
  pose: {head_pan: 0.0129, head_tilt: -0.2648, l_shoulder_pitch: -0.0276, l_shoulder_roll: 0.2308, l_elbow: 1.9202, r_shoulder_pitch: -0.0948, r_shoulder_roll: -0.2391, r_elbow: 1.9207, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0569, l_knee: 0.6576, l_ankle_pitch: 0.5469, l_ankle_roll: -0.058, r_hip_yaw: -0.0097, r_hip_roll: -0.0818, r_hip_pitch: 0.4283, r_knee: 0.779, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.0701}
- beat: 4.375
  pose: {head_pan: 0.0129, head_tilt: -0.2644, l_shoulder_pitch: -0.0268, l_shoulder_roll: 0.2304, l_elbow: 1.9194, r_shoulder_pitch: -0.0928, r_shoulder_roll: -0.2388, r_elbow: 1.9206, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0575, l_knee: 0.6577, l_ankle_pitch: 0.5467, l_ankle_roll: -0.058, r_hip_yaw: -0.0098, r_hip_roll: -0.0817, r_hip_pitch: 0.4286, r_knee: 0.7786, r_ankle_pitch: 0.2965,
    r_ankle_roll: 0.0701}
- beat: 4.5
  pose: {head_pan: 0.0129, head_tilt: -0.2638, l_shoulder_pitch: -0.0257, l_shoulder_roll: 0.23, l_elbow: 1.9186, r_shoulder_pitch: -0.0904, r_shoulder_roll: -0.2384, r_elbow: 1.9201, l_hip_yaw: -0.0168,
    l_hip_roll: 0.0463, l_hip_pitch: 0.0581, l_knee: 0.6578, l_ankle_pitch: 0.5465, l_ankle_roll: -0.058, r_hip_yaw: -0.01, r_hip_roll: -0.0816, r_hip_pitch: 0.4289, r_knee: 0.7783, r_ankle_pitch: 0.2961,
    r_ankle_roll: 0.07}
- beat: 4.625
  pose: {head_pan: 0.0128, head_tilt: -0.2633, l_shoulder_pitch: -0.0245, l_shoulder_roll: 0.2299, l_elbow: 1.9179, r_shoulder_pitch: -0.0875, r_shoulder_roll: -0.2378, r_elbow: 1.9188, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0464, l_hip_pitch: 0.0586, l_knee: 0.6579, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0581, r_hip_yaw: -0.0101, r_hip_roll: -0.0814, r_hip_pitch: 0.4292, r_knee: 0.7779, r_ankle_pitch: 0.2957,
    r_ankle_roll: 0.07}
- beat: 4.75
  pose: {head_pan: 0.0127, head_tilt: -0.263, l_shoulder_pitch: -0.0234, l_shoulder_roll: 0.23, l_elbow: 1.9173, r_shoulder_pitch: -0.0841, r_shoulder_roll: -0.2367, r_elbow: 1.9162, l_hip_yaw: -0.0171,
    l_hip_roll: 0.0466, l_hip_pitch: 0.0591, l_knee: 0.658, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0581, r_hip_yaw: -0.0103, r_hip_roll: -0.0813, r_hip_pitch: 0.4294, r_knee: 0.7776, r_ankle_pitch: 0.2954,
    r_ankle_roll: 0.0699}
- beat: 4.875
  pose: {head_pan: 0.0124, head_tilt: -0.2628, l_shoulder_pitch: -0.0221, l_shoulder_roll: 0.2303, l_elbow: 1.9166, r_shoulder_pitch: -0.0807, r_shoulder_roll: -0.2351, r_elbow: 1.9126, l_hip_yaw: -0.0174,
    l_hip_roll: 0.0467, l_hip_pitch: 0.0595, l_knee: 0.6581, l_ankle_pitch: 0.546, l_ankle_roll: -0.0582, r_hip_yaw: -0.0107, r_hip_roll: -0.0811, r_hip_pitch: 0.4294, r_knee: 0.7773, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0698}
- beat: 5
  pose: {head_pan: 0.012, head_tilt: -0.2628, l_shoulder_pitch: -0.0201, l_shoulder_roll: 0.2306, l_elbow: 1.9156, r_shoulder_pitch: -0.078, r_shoulder_roll: -0.2334, r_elbow: 1.9089, l_hip_yaw: -0.018,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0599, l_knee: 0.6583, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0583, r_hip_yaw: -0.0112, r_hip_roll: -0.081, r_hip_pitch: 0.4294, r_knee: 0.7771, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0698}
- beat: 5.125
  pose: {head_pan: 0.0115, head_tilt: -0.2628, l_shoulder_pitch: -0.017, l_shoulder_roll: 0.2308, l_elbow: 1.9137, r_shoulder_pitch: -0.0764, r_shoulder_roll: -0.232, r_elbow: 1.9064, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0602, l_knee: 0.6584, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0583, r_hip_yaw: -0.012, r_hip_roll: -0.081, r_hip_pitch: 0.4293, r_knee: 0.7769, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0697}
- beat: 5.25
  pose: {head_pan: 0.0108, head_tilt: -0.2628, l_shoulder_pitch: -0.0135, l_shoulder_roll: 0.2308, l_elbow: 1.9112, r_shoulder_pitch: -0.0762, r_shoulder_roll: -0.2314, r_elbow: 1.9057, l_hip_yaw: -0.0193,
    l_hip_roll: 0.047, l_hip_pitch: 0.0606, l_knee: 0.6586, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0583, r_hip_yaw: -0.0126, r_hip_roll: -0.0809, r_hip_pitch: 0.4293, r_knee: 0.7766, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0697}
- beat: 5.375
  pose: {head_pan: 0.0102, head_tilt: -0.263, l_shoulder_pitch: -0.0106, l_shoulder_roll: 0.2308, l_elbow: 1.9083, r_shoulder_pitch: -0.0771, r_shoulder_roll: -0.2316, r_elbow: 1.9067, l_hip_yaw: -0.0198,
    l_hip_roll: 0.047, l_hip_pitch: 0.0609, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0584, r_hip_yaw: -0.0131, r_hip_roll: -0.0808, r_hip_pitch: 0.4293, r_knee: 0.7764, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0697}
- beat: 5.5
  pose: {head_pan: 0.0097, head_tilt: -0.2632, l_shoulder_pitch: -0.0084, l_shoulder_roll: 0.2306, l_elbow: 1.9056, r_shoulder_pitch: -0.079, r_shoulder_roll: -0.2324, r_elbow: 1.9091, l_hip_yaw: -0.02,
    l_hip_roll: 0.0471, l_hip_pitch: 0.061, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0584, r_hip_yaw: -0.0133, r_hip_roll: -0.0808, r_hip_pitch: 0.4293, r_knee: 0.7763, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0697}
- beat: 5.625
  pose: {head_pan: 0.0095, head_tilt: -0.2633, l_shoulder_pitch: -0.0067, l_shoulder_roll: 0.2301, l_elbow: 1.903, r_shoulder_pitch: -0.0812, r_shoulder_roll: -0.2337, r_elbow: 1.9122, l_hip_yaw: -0.02,
    l_hip_roll: 0.047, l_hip_pitch: 0.0611, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0583, r_hip_yaw: -0.0133, r_hip_roll: -0.0809, r_hip_pitch: 0.4293, r_knee: 0.7763, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0697}
- beat: 5.75
  pose: {head_pan: 0.0092, head_tilt: -0.2634, l_shoulder_pitch: -0.0053, l_shoulder_roll: 0.2292, l_elbow: 1.9005, r_shoulder_pitch: -0.0829, r_shoulder_roll: -0.2348, r_elbow: 1.9148, l_hip_yaw: -0.0199,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0611, l_knee: 0.6587, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0583, r_hip_yaw: -0.0132, r_hip_roll: -0.081, r_hip_pitch: 0.4294, r_knee: 0.7764, r_ankle_pitch: 0.2946,
    r_ankle_roll: 0.0697}
- beat: 5.875
  pose: {head_pan: 0.009, head_tilt: -0.2635, l_shoulder_pitch: -0.0043, l_shoulder_roll: 0.2285, l_elbow: 1.8985, r_shoulder_pitch: -0.0837, r_shoulder_roll: -0.2356, r_elbow: 1.9163, l_hip_yaw: -0.0196,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0611, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0129, r_hip_roll: -0.081, r_hip_pitch: 0.4295, r_knee: 0.7764, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0698}
- beat: 6
  pose: {head_pan: 0.0088, head_tilt: -0.2635, l_shoulder_pitch: -0.0039, l_shoulder_roll: 0.2284, l_elbow: 1.8971, r_shoulder_pitch: -0.0843, r_shoulder_roll: -0.2362, r_elbow: 1.917, l_hip_yaw: -0.0192,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0612, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0125, r_hip_roll: -0.081, r_hip_pitch: 0.4297, r_knee: 0.7763, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0698}
- beat: 6.125
  pose: {head_pan: 0.0086, head_tilt: -0.2636, l_shoulder_pitch: -0.004, l_shoulder_roll: 0.2289, l_elbow: 1.8966, r_shoulder_pitch: -0.0852, r_shoulder_roll: -0.2371, r_elbow: 1.9179, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0612, l_knee: 0.6586, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0582, r_hip_yaw: -0.0122, r_hip_roll: -0.081, r_hip_pitch: 0.4299, r_knee: 0.7763, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0698}
- beat: 6.25
  pose: {head_pan: 0.0084, head_tilt: -0.2636, l_shoulder_pitch: -0.0044, l_shoulder_roll: 0.2295, l_elbow: 1.8964, r_shoulder_pitch: -0.0864, r_shoulder_roll: -0.2382, r_elbow: 1.9191, l_hip_yaw: -0.0185,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0613, l_knee: 0.6585, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: -0.0118, r_hip_roll: -0.081, r_hip_pitch: 0.4301, r_knee: 0.7762, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0698}
- beat: 6.375
  pose: {head_pan: 0.0084, head_tilt: -0.2636, l_shoulder_pitch: -0.0046, l_shoulder_roll: 0.2297, l_elbow: 1.8961, r_shoulder_pitch: -0.0882, r_shoulder_roll: -0.2395, r_elbow: 1.9208, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0468, l_hip_pitch: 0.0613, l_knee: 0.6584, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: -0.0116, r_hip_roll: -0.0811, r_hip_pitch: 0.4303, r_knee: 0.7763, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0698}
- beat: 6.5
  pose: {head_pan: 0.0083, head_tilt: -0.2637, l_shoulder_pitch: -0.0049, l_shoulder_roll: 0.2297, l_elbow: 1.8956, r_shoulder_pitch: -0.0912, r_shoulder_roll: -0.2408, r_elbow: 1.9231, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0467, l_hip_pitch: 0.0613, l_knee: 0.6583, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0581, r_hip_yaw: -0.0114, r_hip_roll: -0.0812, r_hip_pitch: 0.4304, r_knee: 0.7763, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0699}
- beat: 6.625
  pose: {head_pan: 0.0082, head_tilt: -0.2638, l_shoulder_pitch: -0.0053, l_shoulder_roll: 0.2297, l_elbow: 1.8948, r_shoulder_pitch: -0.0954, r_shoulder_roll: -0.242, r_elbow: 1.9254, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0465, l_hip_pitch: 0.0613, l_knee: 0.6582, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0581, r_hip_yaw: -0.0115, r_hip_roll: -0.0813, r_hip_pitch: 0.4305, r_knee: 0.7764, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0699}
- beat: 6.75
  pose: {head_pan: 0.0082, head_tilt: -0.2638, l_shoulder_pitch: -0.0062, l_shoulder_roll: 0.2299, l_elbow: 1.894, r_shoulder_pitch: -0.0992, r_shoulder_roll: -0.2428, r_elbow: 1.9263, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0463, l_hip_pitch: 0.0613, l_knee: 0.6581, l_ankle_pitch: 0.5453, l_ankle_roll: -0.058, r_hip_yaw: -0.0116, r_hip_roll: -0.0815, r_hip_pitch: 0.4305, r_knee: 0.7765, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.07}
- beat: 6.875
  pose: {head_pan: 0.0082, head_tilt: -0.2638, l_shoulder_pitch: -0.0081, l_shoulder_roll: 0.2301, l_elbow: 1.8939, r_shoulder_pitch: -0.1013, r_shoulder_roll: -0.2432, r_elbow: 1.9245, l_hip_yaw: -0.0182,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0614, l_knee: 0.658, l_ankle_pitch: 0.5453, l_ankle_roll: -0.058, r_hip_yaw: -0.0117, r_hip_roll: -0.0816, r_hip_pitch: 0.4307, r_knee: 0.7765, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0701}
- beat: 7
  pose: {head_pan: 0.0083, head_tilt: -0.2638, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.2302, l_elbow: 1.8946, r_shoulder_pitch: -0.1018, r_shoulder_roll: -0.2434, r_elbow: 1.9198, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0461, l_hip_pitch: 0.0615, l_knee: 0.6579, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0579, r_hip_yaw: -0.0117, r_hip_roll: -0.0817, r_hip_pitch: 0.4308, r_knee: 0.7766, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0701}
- beat: 7.125
  pose: {head_pan: 0.0085, head_tilt: -0.2639, l_shoulder_pitch: -0.0149, l_shoulder_roll: 0.2301, l_elbow: 1.8962, r_shoulder_pitch: -0.1016, r_shoulder_roll: -0.2436, r_elbow: 1.9134, l_hip_yaw: -0.0181,
    l_hip_roll: 0.046, l_hip_pitch: 0.0615, l_knee: 0.6578, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0579, r_hip_yaw: -0.0116, r_hip_roll: -0.0819, r_hip_pitch: 0.4309, r_knee: 0.7766, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0702}
- beat: 7.25
  pose: {head_pan: 0.0086, head_tilt: -0.2642, l_shoulder_pitch: -0.0183, l_shoulder_roll: 0.23, l_elbow: 1.8979, r_shoulder_pitch: -0.1008, r_shoulder_roll: -0.2442, r_elbow: 1.9078, l_hip_yaw: -0.018,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0615, l_knee: 0.6578, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0578, r_hip_yaw: -0.0114, r_hip_roll: -0.082, r_hip_pitch: 0.431, r_knee: 0.7767, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0702}
- beat: 7.375
  pose: {head_pan: 0.0088, head_tilt: -0.2644, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.2296, l_elbow: 1.899, r_shoulder_pitch: -0.0992, r_shoulder_roll: -0.245, r_elbow: 1.9046, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0456, l_hip_pitch: 0.0616, l_knee: 0.6577, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0577, r_hip_yaw: -0.0112, r_hip_roll: -0.0822, r_hip_pitch: 0.4313, r_knee: 0.7767, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0703}
- beat: 7.5
  pose: {head_pan: 0.0091, head_tilt: -0.2645, l_shoulder_pitch: -0.0207, l_shoulder_roll: 0.2287, l_elbow: 1.8992, r_shoulder_pitch: -0.0969, r_shoulder_roll: -0.2455, r_elbow: 1.9044, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0455, l_hip_pitch: 0.0618, l_knee: 0.6576, l_ankle_pitch: 0.545, l_ankle_roll: -0.0576, r_hip_yaw: -0.0108, r_hip_roll: -0.0824, r_hip_pitch: 0.4317, r_knee: 0.7766, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0704}
- beat: 7.625
  pose: {head_pan: 0.0094, head_tilt: -0.2645, l_shoulder_pitch: -0.0196, l_shoulder_roll: 0.2274, l_elbow: 1.8987, r_shoulder_pitch: -0.0949, r_shoulder_roll: -0.2455, r_elbow: 1.9063, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0453, l_hip_pitch: 0.0621, l_knee: 0.6575, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0576, r_hip_yaw: -0.01, r_hip_roll: -0.0825, r_hip_pitch: 0.4322, r_knee: 0.7765, r_ankle_pitch: 0.2937,
    r_ankle_roll: 0.0705}
- beat: 7.75
  pose: {head_pan: 0.0098, head_tilt: -0.2647, l_shoulder_pitch: -0.0183, l_shoulder_roll: 0.226, l_elbow: 1.8982, r_shoulder_pitch: -0.0935, r_shoulder_roll: -0.2451, r_elbow: 1.908, l_hip_yaw: -0.0158,
    l_hip_roll: 0.0451, l_hip_pitch: 0.0624, l_knee: 0.6574, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0575, r_hip_yaw: -0.0094, r_hip_roll: -0.0827, r_hip_pitch: 0.4327, r_knee: 0.7764, r_ankle_pitch: 0.2934,
    r_ankle_roll: 0.0705}
- beat: 7.875
  pose: {head_pan: 0.0101, head_tilt: -0.265, l_shoulder_pitch: -0.0175, l_shoulder_roll: 0.2251, l_elbow: 1.8972, r_shoulder_pitch: -0.0923, r_shoulder_roll: -0.2446, r_elbow: 1.9067, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0451, l_hip_pitch: 0.0625, l_knee: 0.6574, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0575, r_hip_yaw: -0.009, r_hip_roll: -0.0828, r_hip_pitch: 0.433, r_knee: 0.7763, r_ankle_pitch: 0.2932,
    r_ankle_roll: 0.0705}
- beat: 8
  pose: {head_pan: 0.0101, head_tilt: -0.2654, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.2243, l_elbow: 1.8925, r_shoulder_pitch: -0.0917, r_shoulder_roll: -0.2439, r_elbow: 1.8998, l_hip_yaw: -0.0153,
    l_hip_roll: 0.0453, l_hip_pitch: 0.0627, l_knee: 0.6575, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0575, r_hip_yaw: -0.0089, r_hip_roll: -0.0825, r_hip_pitch: 0.433, r_knee: 0.7761, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0705}
- beat: 8.125
  pose: {head_pan: 0.0098, head_tilt: -0.2657, l_shoulder_pitch: -0.0175, l_shoulder_roll: 0.2227, l_elbow: 1.8775, r_shoulder_pitch: -0.0934, r_shoulder_roll: -0.2429, r_elbow: 1.883, l_hip_yaw: -0.0153,
    l_hip_roll: 0.046, l_hip_pitch: 0.0627, l_knee: 0.6579, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0578, r_hip_yaw: -0.0089, r_hip_roll: -0.0818, r_hip_pitch: 0.4327, r_knee: 0.7758, r_ankle_pitch: 0.2928,
    r_ankle_roll: 0.0702}
- beat: 8.25
  pose: {head_pan: 0.0094, head_tilt: -0.266, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.2201, l_elbow: 1.8502, r_shoulder_pitch: -0.0997, r_shoulder_roll: -0.2418, r_elbow: 1.8554, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0627, l_knee: 0.6583, l_ankle_pitch: 0.5452, l_ankle_roll: -0.058, r_hip_yaw: -0.009, r_hip_roll: -0.081, r_hip_pitch: 0.4322, r_knee: 0.7753, r_ankle_pitch: 0.2926,
    r_ankle_roll: 0.07}
- beat: 8.375
  pose: {head_pan: 0.0089, head_tilt: -0.2661, l_shoulder_pitch: -0.0185, l_shoulder_roll: 0.2173, l_elbow: 1.8167, r_shoulder_pitch: -0.1113, r_shoulder_roll: -0.2413, r_elbow: 1.8221, l_hip_yaw: -0.0158,
    l_hip_roll: 0.0476, l_hip_pitch: 0.0626, l_knee: 0.6586, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0582, r_hip_yaw: -0.0093, r_hip_roll: -0.0802, r_hip_pitch: 0.4317, r_knee: 0.775, r_ankle_pitch: 0.2927,
    r_ankle_roll: 0.0697}
- beat: 8.5
  pose: {head_pan: 0.0086, head_tilt: -0.266, l_shoulder_pitch: -0.0206, l_shoulder_roll: 0.2149, l_elbow: 1.7855, r_shoulder_pitch: -0.1296, r_shoulder_roll: -0.2434, r_elbow: 1.7942, l_hip_yaw: -0.0163,
    l_hip_roll: 0.048, l_hip_pitch: 0.0625, l_knee: 0.6587, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0583, r_hip_yaw: -0.0099, r_hip_roll: -0.0798, r_hip_pitch: 0.4313, r_knee: 0.7748, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0697}
- beat: 8.625
  pose: {head_pan: 0.0083, head_tilt: -0.2662, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.2126, l_elbow: 1.7652, r_shoulder_pitch: -0.1552, r_shoulder_roll: -0.2514, r_elbow: 1.786, l_hip_yaw: -0.0167,
    l_hip_roll: 0.0481, l_hip_pitch: 0.0621, l_knee: 0.6585, l_ankle_pitch: 0.546, l_ankle_roll: -0.0582, r_hip_yaw: -0.0103, r_hip_roll: -0.0798, r_hip_pitch: 0.431, r_knee: 0.775, r_ankle_pitch: 0.2936,
    r_ankle_roll: 0.0698}
- beat: 8.75
  pose: {head_pan: 0.0082, head_tilt: -0.2672, l_shoulder_pitch: -0.0306, l_shoulder_roll: 0.2098, l_elbow: 1.7583, r_shoulder_pitch: -0.1821, r_shoulder_roll: -0.2639, r_elbow: 1.7976, l_hip_yaw: -0.017,
    l_hip_roll: 0.0478, l_hip_pitch: 0.0616, l_knee: 0.6581, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0579, r_hip_yaw: -0.0106, r_hip_roll: -0.08, r_hip_pitch: 0.4307, r_knee: 0.7753, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0701}
- beat: 8.875
  pose: {head_pan: 0.0079, head_tilt: -0.269, l_shoulder_pitch: -0.0362, l_shoulder_roll: 0.2067, l_elbow: 1.7624, r_shoulder_pitch: -0.2019, r_shoulder_roll: -0.2754, r_elbow: 1.8169, l_hip_yaw: -0.017,
    l_hip_roll: 0.0475, l_hip_pitch: 0.0613, l_knee: 0.6578, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0576, r_hip_yaw: -0.0107, r_hip_roll: -0.0804, r_hip_pitch: 0.4306, r_knee: 0.7756, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0704}
- beat: 9
  pose: {head_pan: 0.0074, head_tilt: -0.2719, l_shoulder_pitch: -0.0413, l_shoulder_roll: 0.204, l_elbow: 1.7742, r_shoulder_pitch: -0.2109, r_shoulder_roll: -0.2818, r_elbow: 1.8368, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0612, l_knee: 0.6575, l_ankle_pitch: 0.5467, l_ankle_roll: -0.0575, r_hip_yaw: -0.0106, r_hip_roll: -0.0806, r_hip_pitch: 0.4307, r_knee: 0.7757, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0706}
- beat: 9.125
  pose: {head_pan: 0.0068, head_tilt: -0.2755, l_shoulder_pitch: -0.0453, l_shoulder_roll: 0.2026, l_elbow: 1.7944, r_shoulder_pitch: -0.2117, r_shoulder_roll: -0.2836, r_elbow: 1.8613, l_hip_yaw: -0.0163,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0616, l_knee: 0.6574, l_ankle_pitch: 0.5466, l_ankle_roll: -0.0574, r_hip_yaw: -0.0101, r_hip_roll: -0.0807, r_hip_pitch: 0.4313, r_knee: 0.7755, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0706}
- beat: 9.25
  pose: {head_pan: 0.0063, head_tilt: -0.2792, l_shoulder_pitch: -0.0456, l_shoulder_roll: 0.2025, l_elbow: 1.825, r_shoulder_pitch: -0.209, r_shoulder_roll: -0.2846, r_elbow: 1.8969, l_hip_yaw: -0.015,
    l_hip_roll: 0.0472, l_hip_pitch: 0.0624, l_knee: 0.6572, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0574, r_hip_yaw: -0.0088, r_hip_roll: -0.0806, r_hip_pitch: 0.4325, r_knee: 0.7751, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0706}
- beat: 9.375
  pose: {head_pan: 0.0059, head_tilt: -0.283, l_shoulder_pitch: -0.0407, l_shoulder_roll: 0.2033, l_elbow: 1.8646, r_shoulder_pitch: -0.2028, r_shoulder_roll: -0.2864, r_elbow: 1.941, l_hip_yaw: -0.0128,
    l_hip_roll: 0.0476, l_hip_pitch: 0.0638, l_knee: 0.6571, l_ankle_pitch: 0.5462, l_ankle_roll: -0.0575, r_hip_yaw: -0.0068, r_hip_roll: -0.0802, r_hip_pitch: 0.4342, r_knee: 0.7742, r_ankle_pitch: 0.2927,
    r_ankle_roll: 0.0704}
- beat: 9.5
  pose: {head_pan: 0.0055, head_tilt: -0.2874, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.2047, l_elbow: 1.9081, r_shoulder_pitch: -0.1916, r_shoulder_roll: -0.288, r_elbow: 1.9848, l_hip_yaw: -0.0103,
    l_hip_roll: 0.0482, l_hip_pitch: 0.0658, l_knee: 0.6572, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0577, r_hip_yaw: -0.0045, r_hip_roll: -0.0796, r_hip_pitch: 0.4364, r_knee: 0.7728, r_ankle_pitch: 0.2907,
    r_ankle_roll: 0.0702}
- beat: 9.625
  pose: {head_pan: 0.0051, head_tilt: -0.2926, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.2063, l_elbow: 1.9486, r_shoulder_pitch: -0.1776, r_shoulder_roll: -0.2887, r_elbow: 2.0188, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0489, l_hip_pitch: 0.0678, l_knee: 0.6574, l_ankle_pitch: 0.5453, l_ankle_roll: -0.058, r_hip_yaw: -0.0026, r_hip_roll: -0.0789, r_hip_pitch: 0.4383, r_knee: 0.7714, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0699}
- beat: 9.75
  pose: {head_pan: 0.0049, head_tilt: -0.2978, l_shoulder_pitch: -0.0194, l_shoulder_roll: 0.2074, l_elbow: 1.9825, r_shoulder_pitch: -0.166, r_shoulder_roll: -0.2885, r_elbow: 2.0417, l_hip_yaw: -0.0069,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0692, l_knee: 0.6576, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0582, r_hip_yaw: -0.0014, r_hip_roll: -0.0784, r_hip_pitch: 0.4395, r_knee: 0.7704, r_ankle_pitch: 0.2875,
    r_ankle_roll: 0.0697}
- beat: 9.875
  pose: {head_pan: 0.0049, head_tilt: -0.3025, l_shoulder_pitch: -0.0192, l_shoulder_roll: 0.2074, l_elbow: 2.0106, r_shoulder_pitch: -0.159, r_shoulder_roll: -0.2879, r_elbow: 2.0575, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0497, l_hip_pitch: 0.0697, l_knee: 0.6575, l_ankle_pitch: 0.545, l_ankle_roll: -0.0583, r_hip_yaw: -0.0003, r_hip_roll: -0.0781, r_hip_pitch: 0.4403, r_knee: 0.7699, r_ankle_pitch: 0.2868,
    r_ankle_roll: 0.0696}
- beat: 10
  pose: {head_pan: 0.005, head_tilt: -0.3063, l_shoulder_pitch: -0.0213, l_shoulder_roll: 0.2062, l_elbow: 2.0343, r_shoulder_pitch: -0.1556, r_shoulder_roll: -0.2873, r_elbow: 2.0687, l_hip_yaw: -0.0043,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0698, l_knee: 0.6574, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0583, r_hip_yaw: 0.0011, r_hip_roll: -0.078, r_hip_pitch: 0.4409, r_knee: 0.7698, r_ankle_pitch: 0.2864,
    r_ankle_roll: 0.0696}
- beat: 10.125
  pose: {head_pan: 0.0052, head_tilt: -0.3092, l_shoulder_pitch: -0.0237, l_shoulder_roll: 0.2045, l_elbow: 2.0524, r_shoulder_pitch: -0.1537, r_shoulder_roll: -0.2871, r_elbow: 2.0752, l_hip_yaw: -0.0029,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0698, l_knee: 0.6572, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0583, r_hip_yaw: 0.0025, r_hip_roll: -0.078, r_hip_pitch: 0.4415, r_knee: 0.7698, r_ankle_pitch: 0.2861,
    r_ankle_roll: 0.0696}
- beat: 10.25
  pose: {head_pan: 0.0054, head_tilt: -0.3113, l_shoulder_pitch: -0.0257, l_shoulder_roll: 0.2031, l_elbow: 2.0629, r_shoulder_pitch: -0.1516, r_shoulder_roll: -0.2872, r_elbow: 2.0772, l_hip_yaw: -0.0019,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0699, l_knee: 0.6571, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0582, r_hip_yaw: 0.0034, r_hip_roll: -0.078, r_hip_pitch: 0.4419, r_knee: 0.7697, r_ankle_pitch: 0.2858,
    r_ankle_roll: 0.0697}
- beat: 10.375
  pose: {head_pan: 0.0055, head_tilt: -0.3124, l_shoulder_pitch: -0.0266, l_shoulder_roll: 0.2023, l_elbow: 2.0625, r_shoulder_pitch: -0.1489, r_shoulder_roll: -0.288, r_elbow: 2.0736, l_hip_yaw: -0.0015,
    l_hip_roll: 0.0499, l_hip_pitch: 0.0702, l_knee: 0.6572, l_ankle_pitch: 0.5453, l_ankle_roll: -0.0583, r_hip_yaw: 0.0038, r_hip_roll: -0.0779, r_hip_pitch: 0.4421, r_knee: 0.7694, r_ankle_pitch: 0.2855,
    r_ankle_roll: 0.0696}
- beat: 10.5
  pose: {head_pan: 0.0057, head_tilt: -0.3124, l_shoulder_pitch: -0.0255, l_shoulder_roll: 0.2022, l_elbow: 2.0434, r_shoulder_pitch: -0.1488, r_shoulder_roll: -0.2904, r_elbow: 2.0586, l_hip_yaw: -0.0016,
    l_hip_roll: 0.0501, l_hip_pitch: 0.0707, l_knee: 0.6574, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0583, r_hip_yaw: 0.0037, r_hip_roll: -0.0777, r_hip_pitch: 0.4423, r_knee: 0.769, r_ankle_pitch: 0.285,
    r_ankle_roll: 0.0696}
- beat: 10.625
  pose: {head_pan: 0.0061, head_tilt: -0.3102, l_shoulder_pitch: -0.0242, l_shoulder_roll: 0.2033, l_elbow: 1.9915, r_shoulder_pitch: -0.1592, r_shoulder_roll: -0.2952, r_elbow: 2.0215, l_hip_yaw: -0.0023,
    l_hip_roll: 0.0504, l_hip_pitch: 0.0714, l_knee: 0.6578, l_ankle_pitch: 0.545, l_ankle_roll: -0.0583, r_hip_yaw: 0.003, r_hip_roll: -0.0774, r_hip_pitch: 0.4423, r_knee: 0.7684, r_ankle_pitch: 0.2847,
    r_ankle_roll: 0.0695}
- beat: 10.75
  pose: {head_pan: 0.0067, head_tilt: -0.305, l_shoulder_pitch: -0.0287, l_shoulder_roll: 0.2045, l_elbow: 1.9054, r_shoulder_pitch: -0.1845, r_shoulder_roll: -0.3012, r_elbow: 1.9598, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0508, l_hip_pitch: 0.0717, l_knee: 0.658, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0584, r_hip_yaw: 0.0014, r_hip_roll: -0.077, r_hip_pitch: 0.4418, r_knee: 0.7681, r_ankle_pitch: 0.2849,
    r_ankle_roll: 0.0695}
- beat: 10.875
  pose: {head_pan: 0.0076, head_tilt: -0.2968, l_shoulder_pitch: -0.0418, l_shoulder_roll: 0.2035, l_elbow: 1.7968, r_shoulder_pitch: -0.2213, r_shoulder_roll: -0.3077, r_elbow: 1.877, l_hip_yaw: -0.006,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0715, l_knee: 0.6579, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0583, r_hip_yaw: -0.0007, r_hip_roll: -0.0769, r_hip_pitch: 0.4409, r_knee: 0.7682, r_ankle_pitch: 0.286,
    r_ankle_roll: 0.0695}
- beat: 11
  pose: {head_pan: 0.0088, head_tilt: -0.2861, l_shoulder_pitch: -0.0597, l_shoulder_roll: 0.1989, l_elbow: 1.6785, r_shoulder_pitch: -0.2631, r_shoulder_roll: -0.3165, r_elbow: 1.7752, l_hip_yaw: -0.0081,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0709, l_knee: 0.6574, l_ankle_pitch: 0.5455, l_ankle_roll: -0.058, r_hip_yaw: -0.0028, r_hip_roll: -0.0773, r_hip_pitch: 0.44, r_knee: 0.7687, r_ankle_pitch: 0.2876,
    r_ankle_roll: 0.0699}
- beat: 11.125
  pose: {head_pan: 0.0105, head_tilt: -0.2733, l_shoulder_pitch: -0.0719, l_shoulder_roll: 0.1898, l_elbow: 1.5586, r_shoulder_pitch: -0.3011, r_shoulder_roll: -0.3318, r_elbow: 1.6556, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0496, l_hip_pitch: 0.0709, l_knee: 0.6567, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0572, r_hip_yaw: -0.0041, r_hip_roll: -0.0782, r_hip_pitch: 0.44, r_knee: 0.769, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0707}
- beat: 11.25
  pose: {head_pan: 0.0128, head_tilt: -0.2594, l_shoulder_pitch: -0.0692, l_shoulder_roll: 0.177, l_elbow: 1.4395, r_shoulder_pitch: -0.3277, r_shoulder_roll: -0.3554, r_elbow: 1.5275, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0486, l_hip_pitch: 0.0721, l_knee: 0.6563, l_ankle_pitch: 0.5457, l_ankle_roll: -0.0562, r_hip_yaw: -0.0043, r_hip_roll: -0.0792, r_hip_pitch: 0.441, r_knee: 0.7683, r_ankle_pitch: 0.2887,
    r_ankle_roll: 0.0717}
- beat: 11.375
  pose: {head_pan: 0.0155, head_tilt: -0.2455, l_shoulder_pitch: -0.0504, l_shoulder_roll: 0.161, l_elbow: 1.3224, r_shoulder_pitch: -0.3415, r_shoulder_roll: -0.3866, r_elbow: 1.4062, l_hip_yaw: -0.008,
    l_hip_roll: 0.0478, l_hip_pitch: 0.0748, l_knee: 0.6564, l_ankle_pitch: 0.5454, l_ankle_roll: -0.055, r_hip_yaw: -0.0034, r_hip_roll: -0.08, r_hip_pitch: 0.443, r_knee: 0.7663, r_ankle_pitch: 0.287,
    r_ankle_roll: 0.0729}
- beat: 11.5
  pose: {head_pan: 0.0185, head_tilt: -0.2319, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.1417, l_elbow: 1.2118, r_shoulder_pitch: -0.3467, r_shoulder_roll: -0.4233, r_elbow: 1.3094, l_hip_yaw: -0.0057,
    l_hip_roll: 0.0469, l_hip_pitch: 0.0785, l_knee: 0.6569, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0536, r_hip_yaw: -0.0014, r_hip_roll: -0.0809, r_hip_pitch: 0.4458, r_knee: 0.7635, r_ankle_pitch: 0.2841,
    r_ankle_roll: 0.0742}
- beat: 11.625
  pose: {head_pan: 0.0214, head_tilt: -0.219, l_shoulder_pitch: 0.0174, l_shoulder_roll: 0.1165, l_elbow: 1.1137, r_shoulder_pitch: -0.3499, r_shoulder_roll: -0.4625, r_elbow: 1.2507, l_hip_yaw: -0.0024,
    l_hip_roll: 0.0453, l_hip_pitch: 0.0825, l_knee: 0.6573, l_ankle_pitch: 0.544, l_ankle_roll: -0.0519, r_hip_yaw: 0.0016, r_hip_roll: -0.0824, r_hip_pitch: 0.4493, r_knee: 0.7606, r_ankle_pitch: 0.2805,
    r_ankle_roll: 0.0758}
- beat: 11.75
  pose: {head_pan: 0.0238, head_tilt: -0.2072, l_shoulder_pitch: 0.0551, l_shoulder_roll: 0.0861, l_elbow: 1.0321, r_shoulder_pitch: -0.3558, r_shoulder_roll: -0.4997, r_elbow: 1.2231, l_hip_yaw: 0.0011,
    l_hip_roll: 0.0435, l_hip_pitch: 0.0866, l_knee: 0.6578, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0501, r_hip_yaw: 0.0047, r_hip_roll: -0.0842, r_hip_pitch: 0.4529, r_knee: 0.7577, r_ankle_pitch: 0.2768,
    r_ankle_roll: 0.0776}
- beat: 11.875
  pose: {head_pan: 0.0253, head_tilt: -0.1966, l_shoulder_pitch: 0.0897, l_shoulder_roll: 0.0577, l_elbow: 0.9735, r_shoulder_pitch: -0.3661, r_shoulder_roll: -0.5325, r_elbow: 1.2174, l_hip_yaw: 0.0038,
    l_hip_roll: 0.0421, l_hip_pitch: 0.0902, l_knee: 0.6584, l_ankle_pitch: 0.5424, l_ankle_roll: -0.0486, r_hip_yaw: 0.0071, r_hip_roll: -0.0856, r_hip_pitch: 0.4557, r_knee: 0.755, r_ankle_pitch: 0.2735,
    r_ankle_roll: 0.0791}
- beat: 12
  pose: {head_pan: 0.0257, head_tilt: -0.1875, l_shoulder_pitch: 0.118, l_shoulder_roll: 0.0371, l_elbow: 0.9413, r_shoulder_pitch: -0.3821, r_shoulder_roll: -0.5608, r_elbow: 1.2313, l_hip_yaw: 0.0051,
    l_hip_roll: 0.0415, l_hip_pitch: 0.093, l_knee: 0.6591, l_ankle_pitch: 0.5419, l_ankle_roll: -0.0476, r_hip_yaw: 0.0082, r_hip_roll: -0.0861, r_hip_pitch: 0.4574, r_knee: 0.7527, r_ankle_pitch: 0.271,
    r_ankle_roll: 0.0801}
- beat: 12.125
  pose: {head_pan: 0.0256, head_tilt: -0.1796, l_shoulder_pitch: 0.1408, l_shoulder_roll: 0.0216, l_elbow: 0.9245, r_shoulder_pitch: -0.4049, r_shoulder_roll: -0.585, r_elbow: 1.2649, l_hip_yaw: 0.0057,
    l_hip_roll: 0.0412, l_hip_pitch: 0.0946, l_knee: 0.6597, l_ankle_pitch: 0.5417, l_ankle_roll: -0.0469, r_hip_yaw: 0.0087, r_hip_roll: -0.0865, r_hip_pitch: 0.4582, r_knee: 0.7513, r_ankle_pitch: 0.2696,
    r_ankle_roll: 0.0808}
- beat: 12.25
  pose: {head_pan: 0.0256, head_tilt: -0.1723, l_shoulder_pitch: 0.1628, l_shoulder_roll: 0.0028, l_elbow: 0.9045, r_shoulder_pitch: -0.4289, r_shoulder_roll: -0.6053, r_elbow: 1.3107, l_hip_yaw: 0.0065,
    l_hip_roll: 0.0402, l_hip_pitch: 0.0955, l_knee: 0.66, l_ankle_pitch: 0.5415, l_ankle_roll: -0.0461, r_hip_yaw: 0.0094, r_hip_roll: -0.0874, r_hip_pitch: 0.4588, r_knee: 0.7506, r_ankle_pitch: 0.2687,
    r_ankle_roll: 0.0816}
- beat: 12.375
  pose: {head_pan: 0.0258, head_tilt: -0.1649, l_shoulder_pitch: 0.1852, l_shoulder_roll: -0.0191, l_elbow: 0.8795, r_shoulder_pitch: -0.4477, r_shoulder_roll: -0.622, r_elbow: 1.3597, l_hip_yaw: 0.0076,
    l_hip_roll: 0.039, l_hip_pitch: 0.0963, l_knee: 0.6602, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0452, r_hip_yaw: 0.0105, r_hip_roll: -0.0886, r_hip_pitch: 0.4597, r_knee: 0.75, r_ankle_pitch: 0.2676,
    r_ankle_roll: 0.0825}
- beat: 12.5
  pose: {head_pan: 0.0258, head_tilt: -0.1575, l_shoulder_pitch: 0.205, l_shoulder_roll: -0.0379, l_elbow: 0.8583, r_shoulder_pitch: -0.4591, r_shoulder_roll: -0.6355, r_elbow: 1.4059, l_hip_yaw: 0.0087,
    l_hip_roll: 0.0381, l_hip_pitch: 0.0974, l_knee: 0.6604, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0445, r_hip_yaw: 0.0115, r_hip_roll: -0.0895, r_hip_pitch: 0.4606, r_knee: 0.7492, r_ankle_pitch: 0.2664,
    r_ankle_roll: 0.0832}
- beat: 12.625
  pose: {head_pan: 0.0256, head_tilt: -0.1505, l_shoulder_pitch: 0.2181, l_shoulder_roll: -0.05, l_elbow: 0.8469, r_shoulder_pitch: -0.4639, r_shoulder_roll: -0.645, r_elbow: 1.4459, l_hip_yaw: 0.0094,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0985, l_knee: 0.6608, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0442, r_hip_yaw: 0.0122, r_hip_roll: -0.0898, r_hip_pitch: 0.4613, r_knee: 0.7484, r_ankle_pitch: 0.2653,
    r_ankle_roll: 0.0835}
- beat: 12.75
  pose: {head_pan: 0.0255, head_tilt: -0.1445, l_shoulder_pitch: 0.2244, l_shoulder_roll: -0.0583, l_elbow: 0.8414, r_shoulder_pitch: -0.4633, r_shoulder_roll: -0.6495, r_elbow: 1.4769, l_hip_yaw: 0.0103,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0987, l_knee: 0.661, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0441, r_hip_yaw: 0.013, r_hip_roll: -0.0899, r_hip_pitch: 0.4616, r_knee: 0.7481, r_ankle_pitch: 0.2647,
    r_ankle_roll: 0.0836}
- beat: 12.875
  pose: {head_pan: 0.0255, head_tilt: -0.1396, l_shoulder_pitch: 0.2265, l_shoulder_roll: -0.0644, l_elbow: 0.8391, r_shoulder_pitch: -0.4582, r_shoulder_roll: -0.649, r_elbow: 1.4968, l_hip_yaw: 0.0117,
    l_hip_roll: 0.0378, l_hip_pitch: 0.098, l_knee: 0.661, l_ankle_pitch: 0.5409, l_ankle_roll: -0.044, r_hip_yaw: 0.0145, r_hip_roll: -0.0899, r_hip_pitch: 0.4615, r_knee: 0.7483, r_ankle_pitch: 0.2646,
    r_ankle_roll: 0.0837}
- beat: 13
  pose: {head_pan: 0.0255, head_tilt: -0.1355, l_shoulder_pitch: 0.2263, l_shoulder_roll: -0.0675, l_elbow: 0.8412, r_shoulder_pitch: -0.4502, r_shoulder_roll: -0.6443, r_elbow: 1.5079, l_hip_yaw: 0.0135,
    l_hip_roll: 0.0379, l_hip_pitch: 0.0969, l_knee: 0.661, l_ankle_pitch: 0.5414, l_ankle_roll: -0.0441, r_hip_yaw: 0.0164, r_hip_roll: -0.0898, r_hip_pitch: 0.4614, r_knee: 0.7487, r_ankle_pitch: 0.2646,
    r_ankle_roll: 0.0836}
- beat: 13.125
  pose: {head_pan: 0.0252, head_tilt: -0.1317, l_shoulder_pitch: 0.224, l_shoulder_roll: -0.0675, l_elbow: 0.8494, r_shoulder_pitch: -0.4389, r_shoulder_roll: -0.635, r_elbow: 1.514, l_hip_yaw: 0.0154,
    l_hip_roll: 0.0384, l_hip_pitch: 0.0962, l_knee: 0.661, l_ankle_pitch: 0.5418, l_ankle_roll: -0.0445, r_hip_yaw: 0.0184, r_hip_roll: -0.0893, r_hip_pitch: 0.4615, r_knee: 0.7489, r_ankle_pitch: 0.2644,
    r_ankle_roll: 0.0833}
- beat: 13.25
  pose: {head_pan: 0.0245, head_tilt: -0.1278, l_shoulder_pitch: 0.2191, l_shoulder_roll: -0.0671, l_elbow: 0.8603, r_shoulder_pitch: -0.4227, r_shoulder_roll: -0.6207, r_elbow: 1.5181, l_hip_yaw: 0.0169,
    l_hip_roll: 0.0394, l_hip_pitch: 0.0959, l_knee: 0.6612, l_ankle_pitch: 0.5421, l_ankle_roll: -0.045, r_hip_yaw: 0.0199, r_hip_roll: -0.0883, r_hip_pitch: 0.4615, r_knee: 0.7487, r_ankle_pitch: 0.2639,
    r_ankle_roll: 0.0827}
- beat: 13.375
  pose: {head_pan: 0.0235, head_tilt: -0.124, l_shoulder_pitch: 0.2105, l_shoulder_roll: -0.0684, l_elbow: 0.8705, r_shoulder_pitch: -0.4028, r_shoulder_roll: -0.602, r_elbow: 1.521, l_hip_yaw: 0.0177,
    l_hip_roll: 0.0407, l_hip_pitch: 0.0958, l_knee: 0.6616, l_ankle_pitch: 0.5424, l_ankle_roll: -0.0457, r_hip_yaw: 0.0207, r_hip_roll: -0.087, r_hip_pitch: 0.4613, r_knee: 0.7484, r_ankle_pitch: 0.2636,
    r_ankle_roll: 0.082}
- beat: 13.5
  pose: {head_pan: 0.0225, head_tilt: -0.1209, l_shoulder_pitch: 0.1988, l_shoulder_roll: -0.0711, l_elbow: 0.8799, r_shoulder_pitch: -0.3824, r_shoulder_roll: -0.5798, r_elbow: 1.5228, l_hip_yaw: 0.0181,
    l_hip_roll: 0.0422, l_hip_pitch: 0.0954, l_knee: 0.662, l_ankle_pitch: 0.5428, l_ankle_roll: -0.0464, r_hip_yaw: 0.0211, r_hip_roll: -0.0855, r_hip_pitch: 0.4608, r_knee: 0.7482, r_ankle_pitch: 0.2635,
    r_ankle_roll: 0.0813}
- beat: 13.625
  pose: {head_pan: 0.0215, head_tilt: -0.1185, l_shoulder_pitch: 0.1867, l_shoulder_roll: -0.0734, l_elbow: 0.89, r_shoulder_pitch: -0.3619, r_shoulder_roll: -0.5533, r_elbow: 1.5189, l_hip_yaw: 0.0182,
    l_hip_roll: 0.0437, l_hip_pitch: 0.0948, l_knee: 0.6623, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0472, r_hip_yaw: 0.0213, r_hip_roll: -0.084, r_hip_pitch: 0.4601, r_knee: 0.7482, r_ankle_pitch: 0.2637,
    r_ankle_roll: 0.0805}
- beat: 13.75
  pose: {head_pan: 0.0205, head_tilt: -0.1166, l_shoulder_pitch: 0.1767, l_shoulder_roll: -0.0741, l_elbow: 0.9005, r_shoulder_pitch: -0.3407, r_shoulder_roll: -0.5236, r_elbow: 1.5037, l_hip_yaw: 0.0182,
    l_hip_roll: 0.0452, l_hip_pitch: 0.0941, l_knee: 0.6626, l_ankle_pitch: 0.5436, l_ankle_roll: -0.0481, r_hip_yaw: 0.0214, r_hip_roll: -0.0825, r_hip_pitch: 0.4594, r_knee: 0.7482, r_ankle_pitch: 0.2639,
    r_ankle_roll: 0.0796}
- beat: 13.875
  pose: {head_pan: 0.0193, head_tilt: -0.1149, l_shoulder_pitch: 0.1675, l_shoulder_roll: -0.0741, l_elbow: 0.9098, r_shoulder_pitch: -0.3215, r_shoulder_roll: -0.4951, r_elbow: 1.4795, l_hip_yaw: 0.0178,
    l_hip_roll: 0.0466, l_hip_pitch: 0.0936, l_knee: 0.663, l_ankle_pitch: 0.544, l_ankle_roll: -0.0489, r_hip_yaw: 0.0211, r_hip_roll: -0.0811, r_hip_pitch: 0.4586, r_knee: 0.7482, r_ankle_pitch: 0.2642,
    r_ankle_roll: 0.0788}
- beat: 14
  pose: {head_pan: 0.0181, head_tilt: -0.1133, l_shoulder_pitch: 0.157, l_shoulder_roll: -0.0744, l_elbow: 0.9173, r_shoulder_pitch: -0.3085, r_shoulder_roll: -0.4731, r_elbow: 1.4556, l_hip_yaw: 0.0167,
    l_hip_roll: 0.0476, l_hip_pitch: 0.093, l_knee: 0.6632, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0495, r_hip_yaw: 0.02, r_hip_roll: -0.0801, r_hip_pitch: 0.4576, r_knee: 0.7484, r_ankle_pitch: 0.2648,
    r_ankle_roll: 0.0783}
- beat: 14.125
  pose: {head_pan: 0.0168, head_tilt: -0.112, l_shoulder_pitch: 0.1449, l_shoulder_roll: -0.075, l_elbow: 0.9218, r_shoulder_pitch: -0.3053, r_shoulder_roll: -0.4632, r_elbow: 1.4453, l_hip_yaw: 0.015,
    l_hip_roll: 0.0479, l_hip_pitch: 0.0922, l_knee: 0.6631, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0497, r_hip_yaw: 0.0184, r_hip_roll: -0.0798, r_hip_pitch: 0.4566, r_knee: 0.749, r_ankle_pitch: 0.2659,
    r_ankle_roll: 0.0781}
- beat: 14.25
  pose: {head_pan: 0.0159, head_tilt: -0.111, l_shoulder_pitch: 0.1327, l_shoulder_roll: -0.0747, l_elbow: 0.9228, r_shoulder_pitch: -0.3113, r_shoulder_roll: -0.4653, r_elbow: 1.4544, l_hip_yaw: 0.0135,
    l_hip_roll: 0.0475, l_hip_pitch: 0.0912, l_knee: 0.6627, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0495, r_hip_yaw: 0.017, r_hip_roll: -0.0802, r_hip_pitch: 0.4556, r_knee: 0.7499, r_ankle_pitch: 0.2673,
    r_ankle_roll: 0.0782}
- beat: 14.375
  pose: {head_pan: 0.0152, head_tilt: -0.1108, l_shoulder_pitch: 0.1217, l_shoulder_roll: -0.0726, l_elbow: 0.9216, r_shoulder_pitch: -0.3234, r_shoulder_roll: -0.4749, r_elbow: 1.4763, l_hip_yaw: 0.0121,
    l_hip_roll: 0.0467, l_hip_pitch: 0.09, l_knee: 0.6621, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0492, r_hip_yaw: 0.0156, r_hip_roll: -0.081, r_hip_pitch: 0.4548, r_knee: 0.751, r_ankle_pitch: 0.2688,
    r_ankle_roll: 0.0785}
- beat: 14.5
  pose: {head_pan: 0.0149, head_tilt: -0.1112, l_shoulder_pitch: 0.114, l_shoulder_roll: -0.0684, l_elbow: 0.921, r_shoulder_pitch: -0.3372, r_shoulder_roll: -0.4871, r_elbow: 1.4973, l_hip_yaw: 0.0104,
    l_hip_roll: 0.0458, l_hip_pitch: 0.0888, l_knee: 0.6616, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0489, r_hip_yaw: 0.014, r_hip_roll: -0.0819, r_hip_pitch: 0.4538, r_knee: 0.7522, r_ankle_pitch: 0.2704,
    r_ankle_roll: 0.0788}
- beat: 14.625
  pose: {head_pan: 0.0146, head_tilt: -0.1122, l_shoulder_pitch: 0.1117, l_shoulder_roll: -0.0623, l_elbow: 0.9219, r_shoulder_pitch: -0.3484, r_shoulder_roll: -0.4976, r_elbow: 1.5017, l_hip_yaw: 0.0087,
    l_hip_roll: 0.0449, l_hip_pitch: 0.0875, l_knee: 0.6612, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0486, r_hip_yaw: 0.0123, r_hip_roll: -0.0828, r_hip_pitch: 0.4527, r_knee: 0.7534, r_ankle_pitch: 0.2719,
    r_ankle_roll: 0.0791}
- beat: 14.75
  pose: {head_pan: 0.0143, head_tilt: -0.1131, l_shoulder_pitch: 0.1133, l_shoulder_roll: -0.054, l_elbow: 0.9209, r_shoulder_pitch: -0.3548, r_shoulder_roll: -0.5037, r_elbow: 1.4831, l_hip_yaw: 0.007,
    l_hip_roll: 0.0443, l_hip_pitch: 0.0864, l_knee: 0.6609, l_ankle_pitch: 0.545, l_ankle_roll: -0.0484, r_hip_yaw: 0.0108, r_hip_roll: -0.0834, r_hip_pitch: 0.4517, r_knee: 0.7544, r_ankle_pitch: 0.2732,
    r_ankle_roll: 0.0793}
- beat: 14.875
  pose: {head_pan: 0.0138, head_tilt: -0.114, l_shoulder_pitch: 0.1158, l_shoulder_roll: -0.0433, l_elbow: 0.9132, r_shoulder_pitch: -0.3543, r_shoulder_roll: -0.5028, r_elbow: 1.442, l_hip_yaw: 0.0053,
    l_hip_roll: 0.044, l_hip_pitch: 0.0854, l_knee: 0.6608, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0484, r_hip_yaw: 0.0092, r_hip_roll: -0.0836, r_hip_pitch: 0.4505, r_knee: 0.7552, r_ankle_pitch: 0.2743,
    r_ankle_roll: 0.0793}
- beat: 15
  pose: {head_pan: 0.013, head_tilt: -0.1149, l_shoulder_pitch: 0.1179, l_shoulder_roll: -0.031, l_elbow: 0.893, r_shoulder_pitch: -0.3457, r_shoulder_roll: -0.4929, r_elbow: 1.3839, l_hip_yaw: 0.0031,
    l_hip_roll: 0.0442, l_hip_pitch: 0.0847, l_knee: 0.6608, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0487, r_hip_yaw: 0.0071, r_hip_roll: -0.0835, r_hip_pitch: 0.4494, r_knee: 0.7559, r_ankle_pitch: 0.2754,
    r_ankle_roll: 0.0791}
- beat: 15.125
  pose: {head_pan: 0.0123, head_tilt: -0.1159, l_shoulder_pitch: 0.1196, l_shoulder_roll: -0.0187, l_elbow: 0.852, r_shoulder_pitch: -0.3306, r_shoulder_roll: -0.4758, r_elbow: 1.3223, l_hip_yaw: 0.0007,
    l_hip_roll: 0.0444, l_hip_pitch: 0.084, l_knee: 0.6606, l_ankle_pitch: 0.545, l_ankle_roll: -0.049, r_hip_yaw: 0.0048, r_hip_roll: -0.0833, r_hip_pitch: 0.4483, r_knee: 0.7566, r_ankle_pitch: 0.2767,
    r_ankle_roll: 0.0787}
- beat: 15.25
  pose: {head_pan: 0.0117, head_tilt: -0.1173, l_shoulder_pitch: 0.1204, l_shoulder_roll: -0.0062, l_elbow: 0.7898, r_shoulder_pitch: -0.3148, r_shoulder_roll: -0.4579, r_elbow: 1.2713, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0441, l_hip_pitch: 0.0826, l_knee: 0.6601, l_ankle_pitch: 0.545, l_ankle_roll: -0.0493, r_hip_yaw: 0.003, r_hip_roll: -0.0836, r_hip_pitch: 0.4472, r_knee: 0.758, r_ankle_pitch: 0.2783,
    r_ankle_roll: 0.0784}
- beat: 15.375
  pose: {head_pan: 0.0114, head_tilt: -0.1197, l_shoulder_pitch: 0.1181, l_shoulder_roll: 0.0087, l_elbow: 0.7134, r_shoulder_pitch: -0.3023, r_shoulder_roll: -0.4436, r_elbow: 1.2352, l_hip_yaw: -0.0024,
    l_hip_roll: 0.0435, l_hip_pitch: 0.0799, l_knee: 0.6591, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0496, r_hip_yaw: 0.002, r_hip_roll: -0.0842, r_hip_pitch: 0.4457, r_knee: 0.7604, r_ankle_pitch: 0.2808,
    r_ankle_roll: 0.0782}
- beat: 15.5
  pose: {head_pan: 0.0111, head_tilt: -0.1232, l_shoulder_pitch: 0.1107, l_shoulder_roll: 0.0264, l_elbow: 0.6331, r_shoulder_pitch: -0.2949, r_shoulder_roll: -0.4343, r_elbow: 1.2113, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0428, l_hip_pitch: 0.0754, l_knee: 0.6579, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0498, r_hip_yaw: 0.0014, r_hip_roll: -0.085, r_hip_pitch: 0.4433, r_knee: 0.7639, r_ankle_pitch: 0.2844,
    r_ankle_roll: 0.078}
- beat: 15.625
  pose: {head_pan: 0.0107, head_tilt: -0.1277, l_shoulder_pitch: 0.0991, l_shoulder_roll: 0.0451, l_elbow: 0.5579, r_shoulder_pitch: -0.2913, r_shoulder_roll: -0.4275, r_elbow: 1.1926, l_hip_yaw: -0.0042,
    l_hip_roll: 0.0422, l_hip_pitch: 0.0696, l_knee: 0.6566, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0501, r_hip_yaw: 0.0008, r_hip_roll: -0.0856, r_hip_pitch: 0.4399, r_knee: 0.7681, r_ankle_pitch: 0.2889,
    r_ankle_roll: 0.0778}
- beat: 15.75
  pose: {head_pan: 0.0101, head_tilt: -0.1321, l_shoulder_pitch: 0.0868, l_shoulder_roll: 0.0634, l_elbow: 0.4854, r_shoulder_pitch: -0.287, r_shoulder_roll: -0.4185, r_elbow: 1.1708, l_hip_yaw: -0.0052,
    l_hip_roll: 0.0418, l_hip_pitch: 0.0641, l_knee: 0.6554, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0505, r_hip_yaw: 0.0002, r_hip_roll: -0.086, r_hip_pitch: 0.4367, r_knee: 0.772, r_ankle_pitch: 0.2933,
    r_ankle_roll: 0.0774}
- beat: 15.875
  pose: {head_pan: 0.0091, head_tilt: -0.1359, l_shoulder_pitch: 0.0751, l_shoulder_roll: 0.0822, l_elbow: 0.4094, r_shoulder_pitch: -0.2804, r_shoulder_roll: -0.4048, r_elbow: 1.1448, l_hip_yaw: -0.0063,
    l_hip_roll: 0.042, l_hip_pitch: 0.0597, l_knee: 0.6543, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0512, r_hip_yaw: -0.0006, r_hip_roll: -0.0859, r_hip_pitch: 0.4341, r_knee: 0.7752, r_ankle_pitch: 0.297,
    r_ankle_roll: 0.0768}
- beat: 16
  pose: {head_pan: 0.0079, head_tilt: -0.139, l_shoulder_pitch: 0.0613, l_shoulder_roll: 0.103, l_elbow: 0.3335, r_shoulder_pitch: -0.2746, r_shoulder_roll: -0.3887, r_elbow: 1.1198, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0561, l_knee: 0.6532, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0521, r_hip_yaw: -0.0018, r_hip_roll: -0.0853, r_hip_pitch: 0.432, r_knee: 0.7779, r_ankle_pitch: 0.3004,
    r_ankle_roll: 0.076}
