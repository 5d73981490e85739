# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_045_048
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 45-48, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0317, head_tilt: -0.39, l_shoulder_pitch: -0.234, l_shoulder_roll: 0.2291, l_elbow: 0.4569, r_shoulder_pitch: -0.244, r_shoulder_roll: -0.1706, r_elbow: 0.3015, l_hip_yaw: 0.0713,
    l_hip_roll: -0.0462, l_hip_pitch: 0.2136, l_knee: 0.6507, l_ankle_pitch: 0.4455, l_ankle_roll: 0.0139, r_hip_yaw: 0.0713, r_hip_roll: -0.0424, r_hip_pitch: 0.3914, r_knee: 0.7518, r_ankle_pitch: 0.3688,
    r_ankle_roll: 0.0101}
- beat: 0.125
  pose: {head_pan: -0.0293, head_tilt: -0.3923, l_shoulder_pitch: -0.2496, l_shoulder_roll: 0.2347, l_elbow: 0.4604, r_shoulder_pitch: -0.2438, r_shoulder_roll: -0.1677, r_elbow: 0.2976, l_hip_yaw: 0.0743,
    l_hip_roll: -0.0339, l_hip_pitch: 0.2193, l_knee: 0.6569, l_ankle_pitch: 0.4486, l_ankle_roll: 0.0097, r_hip_yaw: 0.0744, r_hip_roll: -0.0301, r_hip_pitch: 0.3901, r_knee: 0.7419, r_ankle_pitch: 0.3627,
    r_ankle_roll: 0.0058}
- beat: 0.25
  pose: {head_pan: -0.0263, head_tilt: -0.3951, l_shoulder_pitch: -0.2568, l_shoulder_roll: 0.2439, l_elbow: 0.4582, r_shoulder_pitch: -0.2463, r_shoulder_roll: -0.1641, r_elbow: 0.2978, l_hip_yaw: 0.0772,
    l_hip_roll: -0.0183, l_hip_pitch: 0.2276, l_knee: 0.6651, l_ankle_pitch: 0.452, l_ankle_roll: 0.0043, r_hip_yaw: 0.0772, r_hip_roll: -0.0144, r_hip_pitch: 0.3891, r_knee: 0.7291, r_ankle_pitch: 0.3545,
    r_ankle_roll: 0.0005}
- beat: 0.375
  pose: {head_pan: -0.0229, head_tilt: -0.3987, l_shoulder_pitch: -0.2614, l_shoulder_roll: 0.2526, l_elbow: 0.454, r_shoulder_pitch: -0.2542, r_shoulder_roll: -0.1626, r_elbow: 0.3064, l_hip_yaw: 0.0809,
    l_hip_roll: -0.0011, l_hip_pitch: 0.2363, l_knee: 0.6746, l_ankle_pitch: 0.4563, l_ankle_roll: -0.0016, r_hip_yaw: 0.081, r_hip_roll: 0.0027, r_hip_pitch: 0.3875, r_knee: 0.7154, r_ankle_pitch: 0.3457,
    r_ankle_roll: -0.0054}
- beat: 0.5
  pose: {head_pan: -0.0188, head_tilt: -0.4024, l_shoulder_pitch: -0.2627, l_shoulder_roll: 0.2567, l_elbow: 0.4477, r_shoulder_pitch: -0.2648, r_shoulder_roll: -0.1655, r_elbow: 0.3232, l_hip_yaw: 0.0864,
    l_hip_roll: 0.0151, l_hip_pitch: 0.2442, l_knee: 0.6839, l_ankle_pitch: 0.4608, l_ankle_roll: -0.007, r_hip_yaw: 0.0865, r_hip_roll: 0.0187, r_hip_pitch: 0.3864, r_knee: 0.7025, r_ankle_pitch: 0.3372,
    r_ankle_roll: -0.0106}
- beat: 0.625
  pose: {head_pan: -0.0142, head_tilt: -0.4047, l_shoulder_pitch: -0.253, l_shoulder_roll: 0.2548, l_elbow: 0.4292, r_shoulder_pitch: -0.2753, r_shoulder_roll: -0.1742, r_elbow: 0.3487, l_hip_yaw: 0.0934,
    l_hip_roll: 0.0274, l_hip_pitch: 0.2517, l_knee: 0.6912, l_ankle_pitch: 0.4641, l_ankle_roll: -0.011, r_hip_yaw: 0.0935, r_hip_roll: 0.0307, r_hip_pitch: 0.3875, r_knee: 0.6921, r_ankle_pitch: 0.3291,
    r_ankle_roll: -0.0143}
- beat: 0.75
  pose: {head_pan: -0.0091, head_tilt: -0.4056, l_shoulder_pitch: -0.231, l_shoulder_roll: 0.2509, l_elbow: 0.3963, r_shoulder_pitch: -0.2849, r_shoulder_roll: -0.1873, r_elbow: 0.3786, l_hip_yaw: 0.1011,
    l_hip_roll: 0.0354, l_hip_pitch: 0.259, l_knee: 0.6962, l_ankle_pitch: 0.4658, l_ankle_roll: -0.0134, r_hip_yaw: 0.1012, r_hip_roll: 0.0384, r_hip_pitch: 0.391, r_knee: 0.684, r_ankle_pitch: 0.3216,
    r_ankle_roll: -0.0164}
- beat: 0.875
  pose: {head_pan: -0.0038, head_tilt: -0.4057, l_shoulder_pitch: -0.2065, l_shoulder_roll: 0.2473, l_elbow: 0.3674, r_shoulder_pitch: -0.289, r_shoulder_roll: -0.201, r_elbow: 0.4, l_hip_yaw: 0.1094, l_hip_roll: 0.0399,
    l_hip_pitch: 0.2661, l_knee: 0.6991, l_ankle_pitch: 0.4661, l_ankle_roll: -0.0148, r_hip_yaw: 0.1095, r_hip_roll: 0.0426, r_hip_pitch: 0.3965, r_knee: 0.6779, r_ankle_pitch: 0.3145, r_ankle_roll: -0.0174}
- beat: 1
  pose: {head_pan: 0.001, head_tilt: -0.4055, l_shoulder_pitch: -0.188, l_shoulder_roll: 0.2436, l_elbow: 0.3619, r_shoulder_pitch: -0.2813, r_shoulder_roll: -0.2118, r_elbow: 0.3993, l_hip_yaw: 0.1168,
    l_hip_roll: 0.0408, l_hip_pitch: 0.273, l_knee: 0.6997, l_ankle_pitch: 0.4646, l_ankle_roll: -0.0149, r_hip_yaw: 0.1169, r_hip_roll: 0.0431, r_hip_pitch: 0.4035, r_knee: 0.6738, r_ankle_pitch: 0.3082,
    r_ankle_roll: -0.0172}
- beat: 1.125
  pose: {head_pan: 0.0045, head_tilt: -0.4047, l_shoulder_pitch: -0.1751, l_shoulder_roll: 0.2384, l_elbow: 0.3801, r_shoulder_pitch: -0.2609, r_shoulder_roll: -0.2184, r_elbow: 0.3747, l_hip_yaw: 0.1204,
    l_hip_roll: 0.0371, l_hip_pitch: 0.2803, l_knee: 0.6975, l_ankle_pitch: 0.4606, l_ankle_roll: -0.0135, r_hip_yaw: 0.1205, r_hip_roll: 0.0393, r_hip_pitch: 0.4123, r_knee: 0.672, r_ankle_pitch: 0.3032,
    r_ankle_roll: -0.0157}
- beat: 1.25
  pose: {head_pan: 0.0065, head_tilt: -0.4033, l_shoulder_pitch: -0.1629, l_shoulder_roll: 0.231, l_elbow: 0.403, r_shoulder_pitch: -0.2377, r_shoulder_roll: -0.2236, r_elbow: 0.3467, l_hip_yaw: 0.1197,
    l_hip_roll: 0.0299, l_hip_pitch: 0.2885, l_knee: 0.6931, l_ankle_pitch: 0.4543, l_ankle_roll: -0.0107, r_hip_yaw: 0.1199, r_hip_roll: 0.0322, r_hip_pitch: 0.4222, r_knee: 0.6719, r_ankle_pitch: 0.2993,
    r_ankle_roll: -0.013}
- beat: 1.375
  pose: {head_pan: 0.0073, head_tilt: -0.4028, l_shoulder_pitch: -0.1518, l_shoulder_roll: 0.2229, l_elbow: 0.4279, r_shoulder_pitch: -0.2207, r_shoulder_roll: -0.2277, r_elbow: 0.3317, l_hip_yaw: 0.1169,
    l_hip_roll: 0.0212, l_hip_pitch: 0.297, l_knee: 0.6877, l_ankle_pitch: 0.447, l_ankle_roll: -0.0074, r_hip_yaw: 0.117, r_hip_roll: 0.0237, r_hip_pitch: 0.4327, r_knee: 0.6725, r_ankle_pitch: 0.2961,
    r_ankle_roll: -0.0099}
- beat: 1.5
  pose: {head_pan: 0.007, head_tilt: -0.4048, l_shoulder_pitch: -0.1444, l_shoulder_roll: 0.2172, l_elbow: 0.4653, r_shoulder_pitch: -0.2136, r_shoulder_roll: -0.2278, r_elbow: 0.3326, l_hip_yaw: 0.1126,
    l_hip_roll: 0.0122, l_hip_pitch: 0.3053, l_knee: 0.6818, l_ankle_pitch: 0.4393, l_ankle_roll: -0.0042, r_hip_yaw: 0.1128, r_hip_roll: 0.0149, r_hip_pitch: 0.443, r_knee: 0.6737, r_ankle_pitch: 0.2935,
    r_ankle_roll: -0.0069}
- beat: 1.625
  pose: {head_pan: 0.0052, head_tilt: -0.4088, l_shoulder_pitch: -0.1415, l_shoulder_roll: 0.2148, l_elbow: 0.5173, r_shoulder_pitch: -0.2157, r_shoulder_roll: -0.2224, r_elbow: 0.3454, l_hip_yaw: 0.106,
    l_hip_roll: 0.0028, l_hip_pitch: 0.3132, l_knee: 0.6752, l_ankle_pitch: 0.4312, l_ankle_roll: -0.001, r_hip_yaw: 0.1062, r_hip_roll: 0.0058, r_hip_pitch: 0.453, r_knee: 0.6758, r_ankle_pitch: 0.292,
    r_ankle_roll: -0.004}
- beat: 1.75
  pose: {head_pan: 0.0026, head_tilt: -0.4119, l_shoulder_pitch: -0.1424, l_shoulder_roll: 0.2128, l_elbow: 0.5675, r_shoulder_pitch: -0.2204, r_shoulder_roll: -0.2167, r_elbow: 0.3646, l_hip_yaw: 0.0976,
    l_hip_roll: -0.0076, l_hip_pitch: 0.3209, l_knee: 0.6676, l_ankle_pitch: 0.4225, l_ankle_roll: 0.0025, r_hip_yaw: 0.0979, r_hip_roll: -0.0043, r_hip_pitch: 0.4632, r_knee: 0.6788, r_ankle_pitch: 0.2913,
    r_ankle_roll: -0.0007}
- beat: 1.875
  pose: {head_pan: 0.0006, head_tilt: -0.4134, l_shoulder_pitch: -0.148, l_shoulder_roll: 0.2089, l_elbow: 0.6039, r_shoulder_pitch: -0.2207, r_shoulder_roll: -0.215, r_elbow: 0.3851, l_hip_yaw: 0.0898,
    l_hip_roll: -0.0188, l_hip_pitch: 0.3275, l_knee: 0.6596, l_ankle_pitch: 0.4139, l_ankle_roll: 0.0064, r_hip_yaw: 0.0901, r_hip_roll: -0.0153, r_hip_pitch: 0.4734, r_knee: 0.6829, r_ankle_pitch: 0.2913,
    r_ankle_roll: 0.0029}
- beat: 2
  pose: {head_pan: 0.0001, head_tilt: -0.415, l_shoulder_pitch: -0.1599, l_shoulder_roll: 0.2034, l_elbow: 0.6252, r_shoulder_pitch: -0.2157, r_shoulder_roll: -0.2171, r_elbow: 0.401, l_hip_yaw: 0.0844,
    l_hip_roll: -0.0307, l_hip_pitch: 0.3311, l_knee: 0.6512, l_ankle_pitch: 0.4066, l_ankle_roll: 0.0105, r_hip_yaw: 0.0848, r_hip_roll: -0.0272, r_hip_pitch: 0.4823, r_knee: 0.6886, r_ankle_pitch: 0.2927,
    r_ankle_roll: 0.0069}
- beat: 2.125
  pose: {head_pan: 0.0005, head_tilt: -0.4186, l_shoulder_pitch: -0.1769, l_shoulder_roll: 0.1978, l_elbow: 0.6337, r_shoulder_pitch: -0.211, r_shoulder_roll: -0.219, r_elbow: 0.4107, l_hip_yaw: 0.0808,
    l_hip_roll: -0.0431, l_hip_pitch: 0.3299, l_knee: 0.643, l_ankle_pitch: 0.4013, l_ankle_roll: 0.0147, r_hip_yaw: 0.0811, r_hip_roll: -0.0396, r_hip_pitch: 0.4884, r_knee: 0.6967, r_ankle_pitch: 0.2965,
    r_ankle_roll: 0.0111}
- beat: 2.25
  pose: {head_pan: -0.0002, head_tilt: -0.423, l_shoulder_pitch: -0.1933, l_shoulder_roll: 0.1939, l_elbow: 0.6326, r_shoulder_pitch: -0.2125, r_shoulder_roll: -0.2174, r_elbow: 0.4181, l_hip_yaw: 0.0761,
    l_hip_roll: -0.0545, l_hip_pitch: 0.326, l_knee: 0.6355, l_ankle_pitch: 0.3974, l_ankle_roll: 0.0184, r_hip_yaw: 0.0764, r_hip_roll: -0.051, r_hip_pitch: 0.4915, r_knee: 0.7059, r_ankle_pitch: 0.3023,
    r_ankle_roll: 0.0149}
- beat: 2.375
  pose: {head_pan: -0.0028, head_tilt: -0.4263, l_shoulder_pitch: -0.2057, l_shoulder_roll: 0.192, l_elbow: 0.6241, r_shoulder_pitch: -0.2197, r_shoulder_roll: -0.2124, r_elbow: 0.425, l_hip_yaw: 0.0693,
    l_hip_roll: -0.0635, l_hip_pitch: 0.3215, l_knee: 0.6297, l_ankle_pitch: 0.3946, l_ankle_roll: 0.0213, r_hip_yaw: 0.0696, r_hip_roll: -0.06, r_hip_pitch: 0.492, r_knee: 0.7144, r_ankle_pitch: 0.3089,
    r_ankle_roll: 0.0177}
- beat: 2.5
  pose: {head_pan: -0.0064, head_tilt: -0.4286, l_shoulder_pitch: -0.2152, l_shoulder_roll: 0.1911, l_elbow: 0.6112, r_shoulder_pitch: -0.2295, r_shoulder_roll: -0.2069, r_elbow: 0.4313, l_hip_yaw: 0.0627,
    l_hip_roll: -0.0703, l_hip_pitch: 0.3164, l_knee: 0.6255, l_ankle_pitch: 0.3931, l_ankle_roll: 0.0234, r_hip_yaw: 0.063, r_hip_roll: -0.0667, r_hip_pitch: 0.4905, r_knee: 0.7219, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.0198}
- beat: 2.625
  pose: {head_pan: -0.0088, head_tilt: -0.431, l_shoulder_pitch: -0.2249, l_shoulder_roll: 0.1896, l_elbow: 0.5986, r_shoulder_pitch: -0.239, r_shoulder_roll: -0.2042, r_elbow: 0.4389, l_hip_yaw: 0.0596,
    l_hip_roll: -0.0765, l_hip_pitch: 0.3094, l_knee: 0.6222, l_ankle_pitch: 0.3932, l_ankle_roll: 0.0253, r_hip_yaw: 0.0598, r_hip_roll: -0.073, r_hip_pitch: 0.4879, r_knee: 0.7295, r_ankle_pitch: 0.322,
    r_ankle_roll: 0.0219}
- beat: 2.75
  pose: {head_pan: -0.0097, head_tilt: -0.4339, l_shoulder_pitch: -0.2348, l_shoulder_roll: 0.1876, l_elbow: 0.5902, r_shoulder_pitch: -0.2461, r_shoulder_roll: -0.2044, r_elbow: 0.4479, l_hip_yaw: 0.0597,
    l_hip_roll: -0.0839, l_hip_pitch: 0.301, l_knee: 0.6187, l_ankle_pitch: 0.3939, l_ankle_roll: 0.0277, r_hip_yaw: 0.0599, r_hip_roll: -0.0806, r_hip_pitch: 0.4856, r_knee: 0.738, r_ankle_pitch: 0.3286,
    r_ankle_roll: 0.0244}
- beat: 2.875
  pose: {head_pan: -0.01, head_tilt: -0.4359, l_shoulder_pitch: -0.2418, l_shoulder_roll: 0.1868, l_elbow: 0.5871, r_shoulder_pitch: -0.2491, r_shoulder_roll: -0.2058, r_elbow: 0.4537, l_hip_yaw: 0.0601,
    l_hip_roll: -0.092, l_hip_pitch: 0.2936, l_knee: 0.6148, l_ankle_pitch: 0.3939, l_ankle_roll: 0.0302, r_hip_yaw: 0.0603, r_hip_roll: -0.089, r_hip_pitch: 0.4847, r_knee: 0.7465, r_ankle_pitch: 0.3345,
    r_ankle_roll: 0.0272}
- beat: 3
  pose: {head_pan: -0.0105, head_tilt: -0.4355, l_shoulder_pitch: -0.2433, l_shoulder_roll: 0.1883, l_elbow: 0.5882, r_shoulder_pitch: -0.248, r_shoulder_roll: -0.2081, r_elbow: 0.454, l_hip_yaw: 0.059,
    l_hip_roll: -0.0998, l_hip_pitch: 0.2893, l_knee: 0.6108, l_ankle_pitch: 0.3926, l_ankle_roll: 0.0327, r_hip_yaw: 0.0592, r_hip_roll: -0.097, r_hip_pitch: 0.4857, r_knee: 0.7537, r_ankle_pitch: 0.339,
    r_ankle_roll: 0.0299}
- beat: 3.125
  pose: {head_pan: -0.0112, head_tilt: -0.4328, l_shoulder_pitch: -0.2397, l_shoulder_roll: 0.1914, l_elbow: 0.5939, r_shoulder_pitch: -0.2453, r_shoulder_roll: -0.2114, r_elbow: 0.4528, l_hip_yaw: 0.0569,
    l_hip_roll: -0.1065, l_hip_pitch: 0.2885, l_knee: 0.6072, l_ankle_pitch: 0.39, l_ankle_roll: 0.0349, r_hip_yaw: 0.0571, r_hip_roll: -0.1039, r_hip_pitch: 0.4888, r_knee: 0.7589, r_ankle_pitch: 0.3414,
    r_ankle_roll: 0.0322}
- beat: 3.25
  pose: {head_pan: -0.0116, head_tilt: -0.4292, l_shoulder_pitch: -0.2352, l_shoulder_roll: 0.1947, l_elbow: 0.6079, r_shoulder_pitch: -0.2446, r_shoulder_roll: -0.215, r_elbow: 0.4566, l_hip_yaw: 0.0547,
    l_hip_roll: -0.1125, l_hip_pitch: 0.2894, l_knee: 0.6038, l_ankle_pitch: 0.387, l_ankle_roll: 0.0368, r_hip_yaw: 0.0549, r_hip_roll: -0.11, r_hip_pitch: 0.4928, r_knee: 0.7629, r_ankle_pitch: 0.3427,
    r_ankle_roll: 0.0343}
- beat: 3.375
  pose: {head_pan: -0.0119, head_tilt: -0.426, l_shoulder_pitch: -0.2325, l_shoulder_roll: 0.1979, l_elbow: 0.632, r_shoulder_pitch: -0.2471, r_shoulder_roll: -0.2183, r_elbow: 0.4657, l_hip_yaw: 0.0525,
    l_hip_roll: -0.1181, l_hip_pitch: 0.2901, l_knee: 0.6007, l_ankle_pitch: 0.3843, l_ankle_roll: 0.0386, r_hip_yaw: 0.0527, r_hip_roll: -0.1157, r_hip_pitch: 0.4963, r_knee: 0.7667, r_ankle_pitch: 0.3441,
    r_ankle_roll: 0.0363}
- beat: 3.5
  pose: {head_pan: -0.0119, head_tilt: -0.4237, l_shoulder_pitch: -0.2308, l_shoulder_roll: 0.2002, l_elbow: 0.6609, r_shoulder_pitch: -0.252, r_shoulder_roll: -0.2208, r_elbow: 0.4766, l_hip_yaw: 0.0502,
    l_hip_roll: -0.1233, l_hip_pitch: 0.2898, l_knee: 0.5979, l_ankle_pitch: 0.3821, l_ankle_roll: 0.0403, r_hip_yaw: 0.0504, r_hip_roll: -0.1212, r_hip_pitch: 0.4988, r_knee: 0.7707, r_ankle_pitch: 0.346,
    r_ankle_roll: 0.0381}
- beat: 3.625
  pose: {head_pan: -0.0115, head_tilt: -0.4222, l_shoulder_pitch: -0.228, l_shoulder_roll: 0.2, l_elbow: 0.6842, r_shoulder_pitch: -0.2573, r_shoulder_roll: -0.2218, r_elbow: 0.4839, l_hip_yaw: 0.0483,
    l_hip_roll: -0.1272, l_hip_pitch: 0.2894, l_knee: 0.596, l_ankle_pitch: 0.3807, l_ankle_roll: 0.0416, r_hip_yaw: 0.0485, r_hip_roll: -0.1252, r_hip_pitch: 0.5004, r_knee: 0.7738, r_ankle_pitch: 0.3476,
    r_ankle_roll: 0.0395}
- beat: 3.75
  pose: {head_pan: -0.011, head_tilt: -0.4209, l_shoulder_pitch: -0.2239, l_shoulder_roll: 0.1989, l_elbow: 0.6987, r_shoulder_pitch: -0.262, r_shoulder_roll: -0.2206, r_elbow: 0.4863, l_hip_yaw: 0.0468,
    l_hip_roll: -0.1288, l_hip_pitch: 0.2901, l_knee: 0.5951, l_ankle_pitch: 0.3796, l_ankle_roll: 0.0421, r_hip_yaw: 0.0469, r_hip_roll: -0.1268, r_hip_pitch: 0.5015, r_knee: 0.7749, r_ankle_pitch: 0.348,
    r_ankle_roll: 0.0401}
- beat: 3.875
  pose: {head_pan: -0.0107, head_tilt: -0.4192, l_shoulder_pitch: -0.2201, l_shoulder_roll: 0.1997, l_elbow: 0.7086, r_shoulder_pitch: -0.2658, r_shoulder_roll: -0.2184, r_elbow: 0.4867, l_hip_yaw: 0.045,
    l_hip_roll: -0.1285, l_hip_pitch: 0.292, l_knee: 0.5949, l_ankle_pitch: 0.3786, l_ankle_roll: 0.042, r_hip_yaw: 0.0452, r_hip_roll: -0.1264, r_hip_pitch: 0.5026, r_knee: 0.7741, r_ankle_pitch: 0.3473,
    r_ankle_roll: 0.0399}
- beat: 4
  pose: {head_pan: -0.0106, head_tilt: -0.4171, l_shoulder_pitch: -0.2171, l_shoulder_roll: 0.2029, l_elbow: 0.7156, r_shoulder_pitch: -0.2683, r_shoulder_roll: -0.216, r_elbow: 0.4879, l_hip_yaw: 0.0431,
    l_hip_roll: -0.127, l_hip_pitch: 0.2948, l_knee: 0.5953, l_ankle_pitch: 0.3777, l_ankle_roll: 0.0415, r_hip_yaw: 0.0432, r_hip_roll: -0.1248, r_hip_pitch: 0.5036, r_knee: 0.7723, r_ankle_pitch: 0.3459,
    r_ankle_roll: 0.0393}
- beat: 4.125
  pose: {head_pan: -0.0105, head_tilt: -0.415, l_shoulder_pitch: -0.2134, l_shoulder_roll: 0.2064, l_elbow: 0.7154, r_shoulder_pitch: -0.268, r_shoulder_roll: -0.2137, r_elbow: 0.4874, l_hip_yaw: 0.0409,
    l_hip_roll: -0.1251, l_hip_pitch: 0.2976, l_knee: 0.5957, l_ankle_pitch: 0.3768, l_ankle_roll: 0.0408, r_hip_yaw: 0.041, r_hip_roll: -0.1228, r_hip_pitch: 0.5043, r_knee: 0.7702, r_ankle_pitch: 0.3445,
    r_ankle_roll: 0.0385}
- beat: 4.25
  pose: {head_pan: -0.0103, head_tilt: -0.413, l_shoulder_pitch: -0.2078, l_shoulder_roll: 0.2087, l_elbow: 0.707, r_shoulder_pitch: -0.2627, r_shoulder_roll: -0.2113, r_elbow: 0.4791, l_hip_yaw: 0.0381,
    l_hip_roll: -0.1233, l_hip_pitch: 0.3002, l_knee: 0.5962, l_ankle_pitch: 0.3759, l_ankle_roll: 0.0402, r_hip_yaw: 0.0383, r_hip_roll: -0.121, r_hip_pitch: 0.5048, r_knee: 0.7683, r_ankle_pitch: 0.3433,
    r_ankle_roll: 0.0378}
- beat: 4.375
  pose: {head_pan: -0.0101, head_tilt: -0.4111, l_shoulder_pitch: -0.2015, l_shoulder_roll: 0.2099, l_elbow: 0.6952, r_shoulder_pitch: -0.2523, r_shoulder_roll: -0.2091, r_elbow: 0.4634, l_hip_yaw: 0.0349,
    l_hip_roll: -0.1217, l_hip_pitch: 0.303, l_knee: 0.5967, l_ankle_pitch: 0.3747, l_ankle_roll: 0.0397, r_hip_yaw: 0.0351, r_hip_roll: -0.1192, r_hip_pitch: 0.5053, r_knee: 0.7665, r_ankle_pitch: 0.3422,
    r_ankle_roll: 0.0372}
- beat: 4.5
  pose: {head_pan: -0.0101, head_tilt: -0.409, l_shoulder_pitch: -0.1959, l_shoulder_roll: 0.2108, l_elbow: 0.6829, r_shoulder_pitch: -0.239, r_shoulder_roll: -0.2073, r_elbow: 0.4465, l_hip_yaw: 0.0313,
    l_hip_roll: -0.1201, l_hip_pitch: 0.3064, l_knee: 0.597, l_ankle_pitch: 0.3733, l_ankle_roll: 0.0392, r_hip_yaw: 0.0315, r_hip_roll: -0.1175, r_hip_pitch: 0.5063, r_knee: 0.7645, r_ankle_pitch: 0.3408,
    r_ankle_roll: 0.0366}
- beat: 4.625
  pose: {head_pan: -0.0104, head_tilt: -0.4064, l_shoulder_pitch: -0.1901, l_shoulder_roll: 0.2123, l_elbow: 0.669, r_shoulder_pitch: -0.2264, r_shoulder_roll: -0.2057, r_elbow: 0.4333, l_hip_yaw: 0.027,
    l_hip_roll: -0.1183, l_hip_pitch: 0.3109, l_knee: 0.5972, l_ankle_pitch: 0.3713, l_ankle_roll: 0.0386, r_hip_yaw: 0.0272, r_hip_roll: -0.1156, r_hip_pitch: 0.5081, r_knee: 0.7621, r_ankle_pitch: 0.339,
    r_ankle_roll: 0.0359}
- beat: 4.75
  pose: {head_pan: -0.0109, head_tilt: -0.4035, l_shoulder_pitch: -0.1831, l_shoulder_roll: 0.215, l_elbow: 0.6521, r_shoulder_pitch: -0.2163, r_shoulder_roll: -0.2036, r_elbow: 0.4216, l_hip_yaw: 0.0219,
    l_hip_roll: -0.1164, l_hip_pitch: 0.3162, l_knee: 0.5972, l_ankle_pitch: 0.3688, l_ankle_roll: 0.038, r_hip_yaw: 0.0222, r_hip_roll: -0.1136, r_hip_pitch: 0.5103, r_knee: 0.7594, r_ankle_pitch: 0.3369,
    r_ankle_roll: 0.0352}
- beat: 4.875
  pose: {head_pan: -0.0115, head_tilt: -0.4007, l_shoulder_pitch: -0.1751, l_shoulder_roll: 0.2188, l_elbow: 0.6336, r_shoulder_pitch: -0.2094, r_shoulder_roll: -0.2001, r_elbow: 0.4094, l_hip_yaw: 0.0164,
    l_hip_roll: -0.1142, l_hip_pitch: 0.3219, l_knee: 0.5972, l_ankle_pitch: 0.3663, l_ankle_roll: 0.0372, r_hip_yaw: 0.0167, r_hip_roll: -0.1113, r_hip_pitch: 0.5127, r_knee: 0.7565, r_ankle_pitch: 0.3348,
    r_ankle_roll: 0.0343}
- beat: 5
  pose: {head_pan: -0.0122, head_tilt: -0.3985, l_shoulder_pitch: -0.1671, l_shoulder_roll: 0.2228, l_elbow: 0.6161, r_shoulder_pitch: -0.2074, r_shoulder_roll: -0.1948, r_elbow: 0.3997, l_hip_yaw: 0.0106,
    l_hip_roll: -0.1118, l_hip_pitch: 0.3275, l_knee: 0.5972, l_ankle_pitch: 0.3639, l_ankle_roll: 0.0364, r_hip_yaw: 0.0109, r_hip_roll: -0.1088, r_hip_pitch: 0.5149, r_knee: 0.7538, r_ankle_pitch: 0.333,
    r_ankle_roll: 0.0333}
- beat: 5.125
  pose: {head_pan: -0.013, head_tilt: -0.3972, l_shoulder_pitch: -0.1608, l_shoulder_roll: 0.2251, l_elbow: 0.6032, r_shoulder_pitch: -0.2107, r_shoulder_roll: -0.1889, r_elbow: 0.3964, l_hip_yaw: 0.0045,
    l_hip_roll: -0.1096, l_hip_pitch: 0.3324, l_knee: 0.5972, l_ankle_pitch: 0.3616, l_ankle_roll: 0.0355, r_hip_yaw: 0.0048, r_hip_roll: -0.1064, r_hip_pitch: 0.5164, r_knee: 0.7513, r_ankle_pitch: 0.3317,
    r_ankle_roll: 0.0324}
- beat: 5.25
  pose: {head_pan: -0.0137, head_tilt: -0.3968, l_shoulder_pitch: -0.1578, l_shoulder_roll: 0.2246, l_elbow: 0.5968, r_shoulder_pitch: -0.2154, r_shoulder_roll: -0.1849, r_elbow: 0.3977, l_hip_yaw: -0.0015,
    l_hip_roll: -0.1079, l_hip_pitch: 0.3364, l_knee: 0.597, l_ankle_pitch: 0.3596, l_ankle_roll: 0.035, r_hip_yaw: -0.0012, r_hip_roll: -0.1047, r_hip_pitch: 0.5176, r_knee: 0.7496, r_ankle_pitch: 0.331,
    r_ankle_roll: 0.0318}
- beat: 5.375
  pose: {head_pan: -0.0142, head_tilt: -0.397, l_shoulder_pitch: -0.1589, l_shoulder_roll: 0.2218, l_elbow: 0.597, r_shoulder_pitch: -0.2193, r_shoulder_roll: -0.1838, r_elbow: 0.4008, l_hip_yaw: -0.0071,
    l_hip_roll: -0.1072, l_hip_pitch: 0.3397, l_knee: 0.5965, l_ankle_pitch: 0.3578, l_ankle_roll: 0.0349, r_hip_yaw: -0.0068, r_hip_roll: -0.104, r_hip_pitch: 0.5186, r_knee: 0.7487, r_ankle_pitch: 0.3309,
    r_ankle_roll: 0.0317}
- beat: 5.5
  pose: {head_pan: -0.0143, head_tilt: -0.3973, l_shoulder_pitch: -0.1631, l_shoulder_roll: 0.2175, l_elbow: 0.6029, r_shoulder_pitch: -0.2227, r_shoulder_roll: -0.1846, r_elbow: 0.4044, l_hip_yaw: -0.0126,
    l_hip_roll: -0.1073, l_hip_pitch: 0.342, l_knee: 0.5958, l_ankle_pitch: 0.356, l_ankle_roll: 0.0351, r_hip_yaw: -0.0123, r_hip_roll: -0.1041, r_hip_pitch: 0.5195, r_knee: 0.7486, r_ankle_pitch: 0.3313,
    r_ankle_roll: 0.0319}
- beat: 5.625
  pose: {head_pan: -0.0144, head_tilt: -0.3976, l_shoulder_pitch: -0.167, l_shoulder_roll: 0.2131, l_elbow: 0.6113, r_shoulder_pitch: -0.2269, r_shoulder_roll: -0.1858, r_elbow: 0.4075, l_hip_yaw: -0.0186,
    l_hip_roll: -0.108, l_hip_pitch: 0.3436, l_knee: 0.5949, l_ankle_pitch: 0.3543, l_ankle_roll: 0.0355, r_hip_yaw: -0.0183, r_hip_roll: -0.1049, r_hip_pitch: 0.5198, r_knee: 0.7493, r_ankle_pitch: 0.3325,
    r_ankle_roll: 0.0324}
- beat: 5.75
  pose: {head_pan: -0.0147, head_tilt: -0.3981, l_shoulder_pitch: -0.1676, l_shoulder_roll: 0.21, l_elbow: 0.6184, r_shoulder_pitch: -0.2318, r_shoulder_roll: -0.1868, r_elbow: 0.4097, l_hip_yaw: -0.0255,
    l_hip_roll: -0.1088, l_hip_pitch: 0.3448, l_knee: 0.5939, l_ankle_pitch: 0.3525, l_ankle_roll: 0.0359, r_hip_yaw: -0.0252, r_hip_roll: -0.1058, r_hip_pitch: 0.5195, r_knee: 0.7504, r_ankle_pitch: 0.3342,
    r_ankle_roll: 0.0329}
- beat: 5.875
  pose: {head_pan: -0.0153, head_tilt: -0.399, l_shoulder_pitch: -0.1658, l_shoulder_roll: 0.2083, l_elbow: 0.6239, r_shoulder_pitch: -0.237, r_shoulder_roll: -0.1879, r_elbow: 0.4106, l_hip_yaw: -0.0328,
    l_hip_roll: -0.1095, l_hip_pitch: 0.3455, l_knee: 0.5932, l_ankle_pitch: 0.351, l_ankle_roll: 0.0363, r_hip_yaw: -0.0325, r_hip_roll: -0.1066, r_hip_pitch: 0.5188, r_knee: 0.7517, r_ankle_pitch: 0.3362,
    r_ankle_roll: 0.0333}
- beat: 6
  pose: {head_pan: -0.0159, head_tilt: -0.4001, l_shoulder_pitch: -0.1648, l_shoulder_roll: 0.2075, l_elbow: 0.63, r_shoulder_pitch: -0.2422, r_shoulder_roll: -0.1896, r_elbow: 0.4105, l_hip_yaw: -0.0395,
    l_hip_roll: -0.11, l_hip_pitch: 0.3457, l_knee: 0.5927, l_ankle_pitch: 0.3498, l_ankle_roll: 0.0365, r_hip_yaw: -0.0392, r_hip_roll: -0.1071, r_hip_pitch: 0.5174, r_knee: 0.7529, r_ankle_pitch: 0.3383,
    r_ankle_roll: 0.0337}
- beat: 6.125
  pose: {head_pan: -0.0165, head_tilt: -0.4013, l_shoulder_pitch: -0.1667, l_shoulder_roll: 0.2078, l_elbow: 0.6378, r_shoulder_pitch: -0.2477, r_shoulder_roll: -0.1919, r_elbow: 0.4101, l_hip_yaw: -0.0451,
    l_hip_roll: -0.1099, l_hip_pitch: 0.3454, l_knee: 0.5927, l_ankle_pitch: 0.3493, l_ankle_roll: 0.0366, r_hip_yaw: -0.0449, r_hip_roll: -0.1071, r_hip_pitch: 0.5155, r_knee: 0.7537, r_ankle_pitch: 0.3402,
    r_ankle_roll: 0.0338}
- beat: 6.25
  pose: {head_pan: -0.0172, head_tilt: -0.4021, l_shoulder_pitch: -0.17, l_shoulder_roll: 0.2089, l_elbow: 0.6439, r_shoulder_pitch: -0.253, r_shoulder_roll: -0.1941, r_elbow: 0.4102, l_hip_yaw: -0.0503,
    l_hip_roll: -0.1092, l_hip_pitch: 0.3447, l_knee: 0.5931, l_ankle_pitch: 0.3493, l_ankle_roll: 0.0365, r_hip_yaw: -0.0501, r_hip_roll: -0.1065, r_hip_pitch: 0.5129, r_knee: 0.7542, r_ankle_pitch: 0.3421,
    r_ankle_roll: 0.0338}
- beat: 6.375
  pose: {head_pan: -0.018, head_tilt: -0.402, l_shoulder_pitch: -0.1726, l_shoulder_roll: 0.2103, l_elbow: 0.6443, r_shoulder_pitch: -0.257, r_shoulder_roll: -0.1955, r_elbow: 0.4104, l_hip_yaw: -0.0554,
    l_hip_roll: -0.1081, l_hip_pitch: 0.344, l_knee: 0.5939, l_ankle_pitch: 0.3495, l_ankle_roll: 0.0362, r_hip_yaw: -0.0551, r_hip_roll: -0.1054, r_hip_pitch: 0.51, r_knee: 0.7543, r_ankle_pitch: 0.3439,
    r_ankle_roll: 0.0335}
- beat: 6.5
  pose: {head_pan: -0.0188, head_tilt: -0.401, l_shoulder_pitch: -0.1751, l_shoulder_roll: 0.211, l_elbow: 0.6376, r_shoulder_pitch: -0.2589, r_shoulder_roll: -0.1952, r_elbow: 0.4102, l_hip_yaw: -0.0599,
    l_hip_roll: -0.1062, l_hip_pitch: 0.3435, l_knee: 0.595, l_ankle_pitch: 0.35, l_ankle_roll: 0.0356, r_hip_yaw: -0.0596, r_hip_roll: -0.1035, r_hip_pitch: 0.5068, r_knee: 0.7537, r_ankle_pitch: 0.3453,
    r_ankle_roll: 0.033}
- beat: 6.625
  pose: {head_pan: -0.0191, head_tilt: -0.4, l_shoulder_pitch: -0.1802, l_shoulder_roll: 0.2103, l_elbow: 0.6267, r_shoulder_pitch: -0.2584, r_shoulder_roll: -0.1934, r_elbow: 0.4098, l_hip_yaw: -0.0625,
    l_hip_roll: -0.1031, l_hip_pitch: 0.3423, l_knee: 0.5971, l_ankle_pitch: 0.3515, l_ankle_roll: 0.0347, r_hip_yaw: -0.0622, r_hip_roll: -0.1005, r_hip_pitch: 0.5028, r_knee: 0.7522, r_ankle_pitch: 0.3462,
    r_ankle_roll: 0.032}
- beat: 6.75
  pose: {head_pan: -0.0182, head_tilt: -0.4004, l_shoulder_pitch: -0.1899, l_shoulder_roll: 0.2088, l_elbow: 0.6161, r_shoulder_pitch: -0.2567, r_shoulder_roll: -0.1913, r_elbow: 0.41, l_hip_yaw: -0.0621,
    l_hip_roll: -0.0992, l_hip_pitch: 0.339, l_knee: 0.6003, l_ankle_pitch: 0.3549, l_ankle_roll: 0.0334, r_hip_yaw: -0.0618, r_hip_roll: -0.0964, r_hip_pitch: 0.4968, r_knee: 0.7503, r_ankle_pitch: 0.3471,
    r_ankle_roll: 0.0306}
- beat: 6.875
  pose: {head_pan: -0.016, head_tilt: -0.4018, l_shoulder_pitch: -0.2018, l_shoulder_roll: 0.2078, l_elbow: 0.6055, r_shoulder_pitch: -0.2552, r_shoulder_roll: -0.1898, r_elbow: 0.4111, l_hip_yaw: -0.0593,
    l_hip_roll: -0.0942, l_hip_pitch: 0.334, l_knee: 0.6046, l_ankle_pitch: 0.3598, l_ankle_roll: 0.0318, r_hip_yaw: -0.059, r_hip_roll: -0.0912, r_hip_pitch: 0.4891, r_knee: 0.7479, r_ankle_pitch: 0.348,
    r_ankle_roll: 0.0288}
- beat: 7
  pose: {head_pan: -0.0128, head_tilt: -0.4031, l_shoulder_pitch: -0.2118, l_shoulder_roll: 0.2078, l_elbow: 0.5926, r_shoulder_pitch: -0.2545, r_shoulder_roll: -0.188, r_elbow: 0.4115, l_hip_yaw: -0.0556,
    l_hip_roll: -0.0877, l_hip_pitch: 0.329, l_knee: 0.6098, l_ankle_pitch: 0.3654, l_ankle_roll: 0.0298, r_hip_yaw: -0.0554, r_hip_roll: -0.0844, r_hip_pitch: 0.4807, r_knee: 0.7445, r_ankle_pitch: 0.3484,
    r_ankle_roll: 0.0265}
- beat: 7.125
  pose: {head_pan: -0.0091, head_tilt: -0.403, l_shoulder_pitch: -0.2178, l_shoulder_roll: 0.2089, l_elbow: 0.5765, r_shoulder_pitch: -0.2549, r_shoulder_roll: -0.1844, r_elbow: 0.409, l_hip_yaw: -0.0527,
    l_hip_roll: -0.079, l_hip_pitch: 0.3252, l_knee: 0.6161, l_ankle_pitch: 0.3713, l_ankle_roll: 0.0269, r_hip_yaw: -0.0525, r_hip_roll: -0.0755, r_hip_pitch: 0.4718, r_knee: 0.7393, r_ankle_pitch: 0.3479,
    r_ankle_roll: 0.0234}
- beat: 7.25
  pose: {head_pan: -0.0052, head_tilt: -0.4023, l_shoulder_pitch: -0.2212, l_shoulder_roll: 0.2108, l_elbow: 0.559, r_shoulder_pitch: -0.2553, r_shoulder_roll: -0.1786, r_elbow: 0.4043, l_hip_yaw: -0.0505,
    l_hip_roll: -0.0686, l_hip_pitch: 0.3218, l_knee: 0.6235, l_ankle_pitch: 0.3776, l_ankle_roll: 0.0235, r_hip_yaw: -0.0502, r_hip_roll: -0.0648, r_hip_pitch: 0.462, r_knee: 0.7331, r_ankle_pitch: 0.3471,
    r_ankle_roll: 0.0196}
- beat: 7.375
  pose: {head_pan: -0.0012, head_tilt: -0.4014, l_shoulder_pitch: -0.2236, l_shoulder_roll: 0.2133, l_elbow: 0.5421, r_shoulder_pitch: -0.2536, r_shoulder_roll: -0.1721, r_elbow: 0.3997, l_hip_yaw: -0.048,
    l_hip_roll: -0.0571, l_hip_pitch: 0.3182, l_knee: 0.6317, l_ankle_pitch: 0.3846, l_ankle_roll: 0.0196, r_hip_yaw: -0.0477, r_hip_roll: -0.053, r_hip_pitch: 0.4514, r_knee: 0.7264, r_ankle_pitch: 0.346,
    r_ankle_roll: 0.0155}
- beat: 7.5
  pose: {head_pan: 0.0029, head_tilt: -0.3998, l_shoulder_pitch: -0.2258, l_shoulder_roll: 0.2156, l_elbow: 0.5266, r_shoulder_pitch: -0.2477, r_shoulder_roll: -0.1666, r_elbow: 0.3966, l_hip_yaw: -0.0445,
    l_hip_roll: -0.0442, l_hip_pitch: 0.315, l_knee: 0.641, l_ankle_pitch: 0.3921, l_ankle_roll: 0.0153, r_hip_yaw: -0.0443, r_hip_roll: -0.0399, r_hip_pitch: 0.4407, r_knee: 0.7187, r_ankle_pitch: 0.3442,
    r_ankle_roll: 0.011}
- beat: 7.625
  pose: {head_pan: 0.007, head_tilt: -0.3967, l_shoulder_pitch: -0.2293, l_shoulder_roll: 0.2173, l_elbow: 0.5111, r_shoulder_pitch: -0.2372, r_shoulder_roll: -0.163, r_elbow: 0.397, l_hip_yaw: -0.0391,
    l_hip_roll: -0.0291, l_hip_pitch: 0.3127, l_knee: 0.6518, l_ankle_pitch: 0.4005, l_ankle_roll: 0.0103, r_hip_yaw: -0.0388, r_hip_roll: -0.0245, r_hip_pitch: 0.4299, r_knee: 0.7094, r_ankle_pitch: 0.341,
    r_ankle_roll: 0.0057}
- beat: 7.75
  pose: {head_pan: 0.0113, head_tilt: -0.3925, l_shoulder_pitch: -0.2326, l_shoulder_roll: 0.2197, l_elbow: 0.4906, r_shoulder_pitch: -0.225, r_shoulder_roll: -0.1602, r_elbow: 0.403, l_hip_yaw: -0.0323,
    l_hip_roll: -0.0121, l_hip_pitch: 0.3111, l_knee: 0.6638, l_ankle_pitch: 0.4097, l_ankle_roll: 0.0047, r_hip_yaw: -0.032, r_hip_roll: -0.0074, r_hip_pitch: 0.4193, r_knee: 0.699, r_ankle_pitch: 0.3367,
    r_ankle_roll: -0.0001}
- beat: 7.875
  pose: {head_pan: 0.0156, head_tilt: -0.3875, l_shoulder_pitch: -0.2315, l_shoulder_roll: 0.2237, l_elbow: 0.4629, r_shoulder_pitch: -0.214, r_shoulder_roll: -0.1572, r_elbow: 0.4153, l_hip_yaw: -0.0258,
    l_hip_roll: 0.005, l_hip_pitch: 0.3105, l_knee: 0.676, l_ankle_pitch: 0.4185, l_ankle_roll: -0.0011, r_hip_yaw: -0.0256, r_hip_roll: 0.0098, r_hip_pitch: 0.4095, r_knee: 0.6886, r_ankle_pitch: 0.3322,
    r_ankle_roll: -0.0059}
- beat: 8
  pose: {head_pan: 0.0194, head_tilt: -0.3816, l_shoulder_pitch: -0.2248, l_shoulder_roll: 0.2277, l_elbow: 0.4326, r_shoulder_pitch: -0.2046, r_shoulder_roll: -0.1552, r_elbow: 0.4313, l_hip_yaw: -0.0207,
    l_hip_roll: 0.0206, l_hip_pitch: 0.3112, l_knee: 0.6871, l_ankle_pitch: 0.4261, l_ankle_roll: -0.0063, r_hip_yaw: -0.0204, r_hip_roll: 0.0254, r_hip_pitch: 0.4016, r_knee: 0.6792, r_ankle_pitch: 0.3277,
    r_ankle_roll: -0.0112}
- beat: 8.125
  pose: {head_pan: 0.0232, head_tilt: -0.3749, l_shoulder_pitch: -0.2157, l_shoulder_roll: 0.2294, l_elbow: 0.4088, r_shoulder_pitch: -0.1946, r_shoulder_roll: -0.1567, r_elbow: 0.4457, l_hip_yaw: -0.0156,
    l_hip_roll: 0.0335, l_hip_pitch: 0.3125, l_knee: 0.6964, l_ankle_pitch: 0.4321, l_ankle_roll: -0.0106, r_hip_yaw: -0.0153, r_hip_roll: 0.0382, r_hip_pitch: 0.3961, r_knee: 0.6713, r_ankle_pitch: 0.3234,
    r_ankle_roll: -0.0153}
- beat: 8.25
  pose: {head_pan: 0.0274, head_tilt: -0.3681, l_shoulder_pitch: -0.2081, l_shoulder_roll: 0.229, l_elbow: 0.3942, r_shoulder_pitch: -0.1822, r_shoulder_roll: -0.1621, r_elbow: 0.4562, l_hip_yaw: -0.009,
    l_hip_roll: 0.0434, l_hip_pitch: 0.3137, l_knee: 0.7038, l_ankle_pitch: 0.437, l_ankle_roll: -0.0138, r_hip_yaw: -0.0088, r_hip_roll: 0.0481, r_hip_pitch: 0.3927, r_knee: 0.6651, r_ankle_pitch: 0.3193,
    r_ankle_roll: -0.0185}
- beat: 8.375
  pose: {head_pan: 0.0316, head_tilt: -0.3611, l_shoulder_pitch: -0.2007, l_shoulder_roll: 0.2285, l_elbow: 0.386, r_shoulder_pitch: -0.1687, r_shoulder_roll: -0.1688, r_elbow: 0.4653, l_hip_yaw: -0.0019,
    l_hip_roll: 0.0513, l_hip_pitch: 0.3147, l_knee: 0.7098, l_ankle_pitch: 0.4411, l_ankle_roll: -0.0163, r_hip_yaw: -0.0017, r_hip_roll: 0.0558, r_hip_pitch: 0.3908, r_knee: 0.6601, r_ankle_pitch: 0.3154,
    r_ankle_roll: -0.0209}
- beat: 8.5
  pose: {head_pan: 0.0345, head_tilt: -0.3546, l_shoulder_pitch: -0.1914, l_shoulder_roll: 0.2282, l_elbow: 0.3837, r_shoulder_pitch: -0.1566, r_shoulder_roll: -0.174, r_elbow: 0.4745, l_hip_yaw: 0.0035,
    l_hip_roll: 0.0581, l_hip_pitch: 0.3162, l_knee: 0.715, l_ankle_pitch: 0.4442, l_ankle_roll: -0.0185, r_hip_yaw: 0.0037, r_hip_roll: 0.0625, r_hip_pitch: 0.3894, r_knee: 0.6558, r_ankle_pitch: 0.3119,
    r_ankle_roll: -0.023}
- beat: 8.625
  pose: {head_pan: 0.0363, head_tilt: -0.3494, l_shoulder_pitch: -0.1818, l_shoulder_roll: 0.2273, l_elbow: 0.3892, r_shoulder_pitch: -0.1461, r_shoulder_roll: -0.1758, r_elbow: 0.4806, l_hip_yaw: 0.0063,
    l_hip_roll: 0.0644, l_hip_pitch: 0.3178, l_knee: 0.7199, l_ankle_pitch: 0.4468, l_ankle_roll: -0.0206, r_hip_yaw: 0.0065, r_hip_roll: 0.0687, r_hip_pitch: 0.3876, r_knee: 0.652, r_ankle_pitch: 0.3091,
    r_ankle_roll: -0.0249}
- beat: 8.75
  pose: {head_pan: 0.0383, head_tilt: -0.3464, l_shoulder_pitch: -0.1762, l_shoulder_roll: 0.2256, l_elbow: 0.4006, r_shoulder_pitch: -0.1361, r_shoulder_roll: -0.1752, r_elbow: 0.4822, l_hip_yaw: 0.0086,
    l_hip_roll: 0.0701, l_hip_pitch: 0.3184, l_knee: 0.7245, l_ankle_pitch: 0.4495, l_ankle_roll: -0.0225, r_hip_yaw: 0.0088, r_hip_roll: 0.0743, r_hip_pitch: 0.3852, r_knee: 0.6489, r_ankle_pitch: 0.3072,
    r_ankle_roll: -0.0267}
- beat: 8.875
  pose: {head_pan: 0.041, head_tilt: -0.3453, l_shoulder_pitch: -0.175, l_shoulder_roll: 0.2243, l_elbow: 0.4134, r_shoulder_pitch: -0.1273, r_shoulder_roll: -0.1737, r_elbow: 0.4819, l_hip_yaw: 0.0112,
    l_hip_roll: 0.0749, l_hip_pitch: 0.3174, l_knee: 0.7284, l_ankle_pitch: 0.4525, l_ankle_roll: -0.0241, r_hip_yaw: 0.0113, r_hip_roll: 0.079, r_hip_pitch: 0.3822, r_knee: 0.6469, r_ankle_pitch: 0.3062,
    r_ankle_roll: -0.0282}
- beat: 9
  pose: {head_pan: 0.0433, head_tilt: -0.3452, l_shoulder_pitch: -0.1748, l_shoulder_roll: 0.2247, l_elbow: 0.4242, r_shoulder_pitch: -0.1199, r_shoulder_roll: -0.1726, r_elbow: 0.4785, l_hip_yaw: 0.0119,
    l_hip_roll: 0.0784, l_hip_pitch: 0.3156, l_knee: 0.7314, l_ankle_pitch: 0.4549, l_ankle_roll: -0.0253, r_hip_yaw: 0.012, r_hip_roll: 0.0824, r_hip_pitch: 0.3787, r_knee: 0.6459, r_ankle_pitch: 0.3063,
    r_ankle_roll: -0.0293}
- beat: 9.125
  pose: {head_pan: 0.0437, head_tilt: -0.3458, l_shoulder_pitch: -0.1705, l_shoulder_roll: 0.2273, l_elbow: 0.4316, r_shoulder_pitch: -0.1124, r_shoulder_roll: -0.1727, r_elbow: 0.4624, l_hip_yaw: 0.007,
    l_hip_roll: 0.0796, l_hip_pitch: 0.3136, l_knee: 0.7329, l_ankle_pitch: 0.4558, l_ankle_roll: -0.0257, r_hip_yaw: 0.0071, r_hip_roll: 0.0836, r_hip_pitch: 0.3746, r_knee: 0.6465, r_ankle_pitch: 0.3084,
    r_ankle_roll: -0.0296}
- beat: 9.25
  pose: {head_pan: 0.0419, head_tilt: -0.3473, l_shoulder_pitch: -0.1633, l_shoulder_roll: 0.2297, l_elbow: 0.4391, r_shoulder_pitch: -0.1055, r_shoulder_roll: -0.1755, r_elbow: 0.4329, l_hip_yaw: -0.0039,
    l_hip_roll: 0.077, l_hip_pitch: 0.3116, l_knee: 0.7318, l_ankle_pitch: 0.4542, l_ankle_roll: -0.0246, r_hip_yaw: -0.0038, r_hip_roll: 0.081, r_hip_pitch: 0.3707, r_knee: 0.6492, r_ankle_pitch: 0.3125,
    r_ankle_roll: -0.0286}
- beat: 9.375
  pose: {head_pan: 0.039, head_tilt: -0.3501, l_shoulder_pitch: -0.1608, l_shoulder_roll: 0.2296, l_elbow: 0.4517, r_shoulder_pitch: -0.1036, r_shoulder_roll: -0.1826, r_elbow: 0.4039, l_hip_yaw: -0.0178,
    l_hip_roll: 0.0697, l_hip_pitch: 0.3089, l_knee: 0.7276, l_ankle_pitch: 0.4506, l_ankle_roll: -0.0219, r_hip_yaw: -0.0177, r_hip_roll: 0.0738, r_hip_pitch: 0.3678, r_knee: 0.6543, r_ankle_pitch: 0.3184,
    r_ankle_roll: -0.026}
- beat: 9.5
  pose: {head_pan: 0.0358, head_tilt: -0.3542, l_shoulder_pitch: -0.1681, l_shoulder_roll: 0.2277, l_elbow: 0.4701, r_shoulder_pitch: -0.1111, r_shoulder_roll: -0.194, r_elbow: 0.3892, l_hip_yaw: -0.0319,
    l_hip_roll: 0.0585, l_hip_pitch: 0.305, l_knee: 0.7206, l_ankle_pitch: 0.4457, l_ankle_roll: -0.0178, r_hip_yaw: -0.0317, r_hip_roll: 0.0627, r_hip_pitch: 0.3661, r_knee: 0.6617, r_ankle_pitch: 0.3257,
    r_ankle_roll: -0.022}
- beat: 9.625
  pose: {head_pan: 0.0323, head_tilt: -0.3591, l_shoulder_pitch: -0.1811, l_shoulder_roll: 0.227, l_elbow: 0.4866, r_shoulder_pitch: -0.1303, r_shoulder_roll: -0.2083, r_elbow: 0.3925, l_hip_yaw: -0.0459,
    l_hip_roll: 0.0448, l_hip_pitch: 0.3001, l_knee: 0.7119, l_ankle_pitch: 0.4403, l_ankle_roll: -0.0128, r_hip_yaw: -0.0458, r_hip_roll: 0.049, r_hip_pitch: 0.3652, r_knee: 0.6707, r_ankle_pitch: 0.3341,
    r_ankle_roll: -0.0171}
- beat: 9.75
  pose: {head_pan: 0.0281, head_tilt: -0.364, l_shoulder_pitch: -0.1925, l_shoulder_roll: 0.2277, l_elbow: 0.4973, r_shoulder_pitch: -0.1559, r_shoulder_roll: -0.2225, r_elbow: 0.4026, l_hip_yaw: -0.0611,
    l_hip_roll: 0.0295, l_hip_pitch: 0.2956, l_knee: 0.7022, l_ankle_pitch: 0.4341, l_ankle_roll: -0.0075, r_hip_yaw: -0.061, r_hip_roll: 0.0336, r_hip_pitch: 0.3651, r_knee: 0.6807, r_ankle_pitch: 0.3431,
    r_ankle_roll: -0.0116}
- beat: 9.875
  pose: {head_pan: 0.0232, head_tilt: -0.3678, l_shoulder_pitch: -0.2044, l_shoulder_roll: 0.2277, l_elbow: 0.5078, r_shoulder_pitch: -0.1811, r_shoulder_roll: -0.2346, r_elbow: 0.4075, l_hip_yaw: -0.0777,
    l_hip_roll: 0.0134, l_hip_pitch: 0.2923, l_knee: 0.6918, l_ankle_pitch: 0.4269, l_ankle_roll: -0.0018, r_hip_yaw: -0.0776, r_hip_roll: 0.0172, r_hip_pitch: 0.3662, r_knee: 0.6911, r_ankle_pitch: 0.3522,
    r_ankle_roll: -0.0056}
- beat: 10
  pose: {head_pan: 0.0178, head_tilt: -0.3705, l_shoulder_pitch: -0.2216, l_shoulder_roll: 0.2267, l_elbow: 0.5209, r_shoulder_pitch: -0.2016, r_shoulder_roll: -0.2431, r_elbow: 0.4008, l_hip_yaw: -0.0945,
    l_hip_roll: -0.0025, l_hip_pitch: 0.2906, l_knee: 0.6814, l_ankle_pitch: 0.4192, l_ankle_roll: 0.0037, r_hip_yaw: -0.0944, r_hip_roll: 0.0009, r_hip_pitch: 0.3688, r_knee: 0.7012, r_ankle_pitch: 0.3608,
    r_ankle_roll: 0.0003}
- beat: 10.125
  pose: {head_pan: 0.0129, head_tilt: -0.3724, l_shoulder_pitch: -0.2422, l_shoulder_roll: 0.2261, l_elbow: 0.5297, r_shoulder_pitch: -0.2151, r_shoulder_roll: -0.2467, r_elbow: 0.3821, l_hip_yaw: -0.109,
    l_hip_roll: -0.0165, l_hip_pitch: 0.2905, l_knee: 0.6719, l_ankle_pitch: 0.4119, l_ankle_roll: 0.0084, r_hip_yaw: -0.1089, r_hip_roll: -0.0136, r_hip_pitch: 0.3727, r_knee: 0.71, r_ankle_pitch: 0.3678,
    r_ankle_roll: 0.0056}
- beat: 10.25
  pose: {head_pan: 0.0101, head_tilt: -0.3746, l_shoulder_pitch: -0.2576, l_shoulder_roll: 0.2256, l_elbow: 0.5294, r_shoulder_pitch: -0.2219, r_shoulder_roll: -0.2453, r_elbow: 0.3583, l_hip_yaw: -0.118,
    l_hip_roll: -0.028, l_hip_pitch: 0.2904, l_knee: 0.6639, l_ankle_pitch: 0.4062, l_ankle_roll: 0.0121, r_hip_yaw: -0.118, r_hip_roll: -0.0256, r_hip_pitch: 0.3771, r_knee: 0.7174, r_ankle_pitch: 0.3729,
    r_ankle_roll: 0.0097}
- beat: 10.375
  pose: {head_pan: 0.0097, head_tilt: -0.3767, l_shoulder_pitch: -0.2632, l_shoulder_roll: 0.2239, l_elbow: 0.5229, r_shoulder_pitch: -0.2242, r_shoulder_roll: -0.2394, r_elbow: 0.3356, l_hip_yaw: -0.1224,
    l_hip_roll: -0.0363, l_hip_pitch: 0.2897, l_knee: 0.6582, l_ankle_pitch: 0.4025, l_ankle_roll: 0.0147, r_hip_yaw: -0.1223, r_hip_roll: -0.0341, r_hip_pitch: 0.3806, r_knee: 0.723, r_ankle_pitch: 0.3764,
    r_ankle_roll: 0.0126}
- beat: 10.5
  pose: {head_pan: 0.0096, head_tilt: -0.3767, l_shoulder_pitch: -0.2603, l_shoulder_roll: 0.2221, l_elbow: 0.5119, r_shoulder_pitch: -0.2263, r_shoulder_roll: -0.2306, r_elbow: 0.317, l_hip_yaw: -0.1262,
    l_hip_roll: -0.04, l_hip_pitch: 0.2897, l_knee: 0.6556, l_ankle_pitch: 0.4005, l_ankle_roll: 0.0158, r_hip_yaw: -0.1261, r_hip_roll: -0.0381, r_hip_pitch: 0.3819, r_knee: 0.7257, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.0139}
- beat: 10.625
  pose: {head_pan: 0.0081, head_tilt: -0.3732, l_shoulder_pitch: -0.253, l_shoulder_roll: 0.2237, l_elbow: 0.4969, r_shoulder_pitch: -0.2305, r_shoulder_roll: -0.2211, r_elbow: 0.3045, l_hip_yaw: -0.1325,
    l_hip_roll: -0.0388, l_hip_pitch: 0.2919, l_knee: 0.6559, l_ankle_pitch: 0.3994, l_ankle_roll: 0.0152, r_hip_yaw: -0.1324, r_hip_roll: -0.0371, r_hip_pitch: 0.3813, r_knee: 0.7248, r_ankle_pitch: 0.379,
    r_ankle_roll: 0.0135}
- beat: 10.75
  pose: {head_pan: 0.0061, head_tilt: -0.3681, l_shoulder_pitch: -0.2464, l_shoulder_roll: 0.227, l_elbow: 0.4818, r_shoulder_pitch: -0.2322, r_shoulder_roll: -0.2138, r_elbow: 0.2993, l_hip_yaw: -0.1383,
    l_hip_roll: -0.035, l_hip_pitch: 0.2948, l_knee: 0.6577, l_ankle_pitch: 0.3991, l_ankle_roll: 0.0138, r_hip_yaw: -0.1382, r_hip_roll: -0.0336, r_hip_pitch: 0.3799, r_knee: 0.7221, r_ankle_pitch: 0.3784,
    r_ankle_roll: 0.0123}
- beat: 10.875
  pose: {head_pan: 0.0048, head_tilt: -0.3641, l_shoulder_pitch: -0.2422, l_shoulder_roll: 0.2266, l_elbow: 0.4685, r_shoulder_pitch: -0.2271, r_shoulder_roll: -0.2098, r_elbow: 0.3035, l_hip_yaw: -0.1397,
    l_hip_roll: -0.0304, l_hip_pitch: 0.2963, l_knee: 0.6606, l_ankle_pitch: 0.4002, l_ankle_roll: 0.0122, r_hip_yaw: -0.1397, r_hip_roll: -0.029, r_hip_pitch: 0.3778, r_knee: 0.7189, r_ankle_pitch: 0.3771,
    r_ankle_roll: 0.0108}
- beat: 11
  pose: {head_pan: 0.0042, head_tilt: -0.3614, l_shoulder_pitch: -0.2384, l_shoulder_roll: 0.2209, l_elbow: 0.4546, r_shoulder_pitch: -0.216, r_shoulder_roll: -0.2085, r_elbow: 0.3155, l_hip_yaw: -0.1362,
    l_hip_roll: -0.0246, l_hip_pitch: 0.2962, l_knee: 0.6649, l_ankle_pitch: 0.4032, l_ankle_roll: 0.0104, r_hip_yaw: -0.1361, r_hip_roll: -0.0229, r_hip_pitch: 0.3748, r_knee: 0.7151, r_ankle_pitch: 0.3748,
    r_ankle_roll: 0.0088}
- beat: 11.125
  pose: {head_pan: 0.0043, head_tilt: -0.3585, l_shoulder_pitch: -0.2302, l_shoulder_roll: 0.2141, l_elbow: 0.4385, r_shoulder_pitch: -0.2018, r_shoulder_roll: -0.2073, r_elbow: 0.3261, l_hip_yaw: -0.1289,
    l_hip_roll: -0.0162, l_hip_pitch: 0.2957, l_knee: 0.671, l_ankle_pitch: 0.4079, l_ankle_roll: 0.0078, r_hip_yaw: -0.1288, r_hip_roll: -0.0142, r_hip_pitch: 0.3711, r_knee: 0.7097, r_ankle_pitch: 0.3711,
    r_ankle_roll: 0.0058}
- beat: 11.25
  pose: {head_pan: 0.0053, head_tilt: -0.3535, l_shoulder_pitch: -0.2162, l_shoulder_roll: 0.2109, l_elbow: 0.4244, r_shoulder_pitch: -0.1857, r_shoulder_roll: -0.2044, r_elbow: 0.3268, l_hip_yaw: -0.1197,
    l_hip_roll: -0.0052, l_hip_pitch: 0.2958, l_knee: 0.6787, l_ankle_pitch: 0.4135, l_ankle_roll: 0.0042, r_hip_yaw: -0.1196, r_hip_roll: -0.0028, r_hip_pitch: 0.3672, r_knee: 0.7027, r_ankle_pitch: 0.3661,
    r_ankle_roll: 0.0017}
- beat: 11.375
  pose: {head_pan: 0.007, head_tilt: -0.3475, l_shoulder_pitch: -0.2007, l_shoulder_roll: 0.2115, l_elbow: 0.4193, r_shoulder_pitch: -0.1695, r_shoulder_roll: -0.2004, r_elbow: 0.3213, l_hip_yaw: -0.1091,
    l_hip_roll: 0.0068, l_hip_pitch: 0.2951, l_knee: 0.6873, l_ankle_pitch: 0.4202, l_ankle_roll: 0.0001, r_hip_yaw: -0.1091, r_hip_roll: 0.0096, r_hip_pitch: 0.3623, r_knee: 0.6955, r_ankle_pitch: 0.3611,
    r_ankle_roll: -0.0027}
- beat: 11.5
  pose: {head_pan: 0.0091, head_tilt: -0.3416, l_shoulder_pitch: -0.1861, l_shoulder_roll: 0.2148, l_elbow: 0.4285, r_shoulder_pitch: -0.1557, r_shoulder_roll: -0.1967, r_elbow: 0.3178, l_hip_yaw: -0.0974,
    l_hip_roll: 0.0184, l_hip_pitch: 0.2916, l_knee: 0.6962, l_ankle_pitch: 0.428, l_ankle_roll: -0.0038, r_hip_yaw: -0.0973, r_hip_roll: 0.0216, r_hip_pitch: 0.3556, r_knee: 0.6895, r_ankle_pitch: 0.3573,
    r_ankle_roll: -0.0071}
- beat: 11.625
  pose: {head_pan: 0.0115, head_tilt: -0.3348, l_shoulder_pitch: -0.1692, l_shoulder_roll: 0.2214, l_elbow: 0.4494, r_shoulder_pitch: -0.1454, r_shoulder_roll: -0.194, r_elbow: 0.3224, l_hip_yaw: -0.0848,
    l_hip_roll: 0.0291, l_hip_pitch: 0.2867, l_knee: 0.7049, l_ankle_pitch: 0.4362, l_ankle_roll: -0.0076, r_hip_yaw: -0.0848, r_hip_roll: 0.0327, r_hip_pitch: 0.3485, r_knee: 0.6846, r_ankle_pitch: 0.3541,
    r_ankle_roll: -0.0112}
- beat: 11.75
  pose: {head_pan: 0.0139, head_tilt: -0.3243, l_shoulder_pitch: -0.1457, l_shoulder_roll: 0.2311, l_elbow: 0.4655, r_shoulder_pitch: -0.1375, r_shoulder_roll: -0.1935, r_elbow: 0.3356, l_hip_yaw: -0.0723,
    l_hip_roll: 0.0395, l_hip_pitch: 0.284, l_knee: 0.7126, l_ankle_pitch: 0.4429, l_ankle_roll: -0.0113, r_hip_yaw: -0.0722, r_hip_roll: 0.0433, r_hip_pitch: 0.3441, r_knee: 0.6796, r_ankle_pitch: 0.3499,
    r_ankle_roll: -0.0151}
- beat: 11.875
  pose: {head_pan: 0.0161, head_tilt: -0.3109, l_shoulder_pitch: -0.1191, l_shoulder_roll: 0.2412, l_elbow: 0.4685, r_shoulder_pitch: -0.1316, r_shoulder_roll: -0.196, r_elbow: 0.3541, l_hip_yaw: -0.0597,
    l_hip_roll: 0.0488, l_hip_pitch: 0.2839, l_knee: 0.719, l_ankle_pitch: 0.4479, l_ankle_roll: -0.0146, r_hip_yaw: -0.0597, r_hip_roll: 0.0527, r_hip_pitch: 0.3428, r_knee: 0.6746, r_ankle_pitch: 0.3446,
    r_ankle_roll: -0.0186}
- beat: 12
  pose: {head_pan: 0.0177, head_tilt: -0.2976, l_shoulder_pitch: -0.096, l_shoulder_roll: 0.249, l_elbow: 0.4661, r_shoulder_pitch: -0.127, r_shoulder_roll: -0.2005, r_elbow: 0.3704, l_hip_yaw: -0.0473,
    l_hip_roll: 0.0561, l_hip_pitch: 0.2836, l_knee: 0.7239, l_ankle_pitch: 0.4522, l_ankle_roll: -0.0172, r_hip_yaw: -0.0472, r_hip_roll: 0.0602, r_hip_pitch: 0.3426, r_knee: 0.6707, r_ankle_pitch: 0.3399,
    r_ankle_roll: -0.0213}
- beat: 12.125
  pose: {head_pan: 0.0181, head_tilt: -0.2864, l_shoulder_pitch: -0.0779, l_shoulder_roll: 0.2542, l_elbow: 0.4679, r_shoulder_pitch: -0.1228, r_shoulder_roll: -0.2029, r_elbow: 0.3741, l_hip_yaw: -0.0365,
    l_hip_roll: 0.062, l_hip_pitch: 0.2818, l_knee: 0.728, l_ankle_pitch: 0.4564, l_ankle_roll: -0.0193, r_hip_yaw: -0.0364, r_hip_roll: 0.0661, r_hip_pitch: 0.3414, r_knee: 0.6681, r_ankle_pitch: 0.3368,
    r_ankle_roll: -0.0234}
- beat: 12.25
  pose: {head_pan: 0.017, head_tilt: -0.2771, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.259, l_elbow: 0.4703, r_shoulder_pitch: -0.1186, r_shoulder_roll: -0.2001, r_elbow: 0.3649, l_hip_yaw: -0.0283,
    l_hip_roll: 0.0677, l_hip_pitch: 0.2794, l_knee: 0.7322, l_ankle_pitch: 0.4605, l_ankle_roll: -0.0214, r_hip_yaw: -0.0283, r_hip_roll: 0.0718, r_hip_pitch: 0.3389, r_knee: 0.666, r_ankle_pitch: 0.3348,
    r_ankle_roll: -0.0255}
- beat: 12.375
  pose: {head_pan: 0.0147, head_tilt: -0.2689, l_shoulder_pitch: -0.0426, l_shoulder_roll: 0.2648, l_elbow: 0.4668, r_shoulder_pitch: -0.1156, r_shoulder_roll: -0.1941, r_elbow: 0.3533, l_hip_yaw: -0.0211,
    l_hip_roll: 0.0738, l_hip_pitch: 0.2765, l_knee: 0.7365, l_ankle_pitch: 0.465, l_ankle_roll: -0.0237, r_hip_yaw: -0.021, r_hip_roll: 0.0779, r_hip_pitch: 0.3356, r_knee: 0.6639, r_ankle_pitch: 0.3333,
    r_ankle_roll: -0.0278}
- beat: 12.5
  pose: {head_pan: 0.0121, head_tilt: -0.2618, l_shoulder_pitch: -0.0325, l_shoulder_roll: 0.2711, l_elbow: 0.4576, r_shoulder_pitch: -0.1145, r_shoulder_roll: -0.1892, r_elbow: 0.3498, l_hip_yaw: -0.0128,
    l_hip_roll: 0.0796, l_hip_pitch: 0.2724, l_knee: 0.7405, l_ankle_pitch: 0.4699, l_ankle_roll: -0.0259, r_hip_yaw: -0.0128, r_hip_roll: 0.0835, r_hip_pitch: 0.3319, r_knee: 0.6625, r_ankle_pitch: 0.3324,
    r_ankle_roll: -0.0299}
- beat: 12.625
  pose: {head_pan: 0.0102, head_tilt: -0.2553, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.276, l_elbow: 0.4426, r_shoulder_pitch: -0.1142, r_shoulder_roll: -0.189, r_elbow: 0.3544, l_hip_yaw: -0.0043,
    l_hip_roll: 0.0839, l_hip_pitch: 0.2672, l_knee: 0.7435, l_ankle_pitch: 0.4747, l_ankle_roll: -0.0276, r_hip_yaw: -0.0043, r_hip_roll: 0.0877, r_hip_pitch: 0.3283, r_knee: 0.6621, r_ankle_pitch: 0.3322,
    r_ankle_roll: -0.0314}
- beat: 12.75
  pose: {head_pan: 0.0086, head_tilt: -0.2489, l_shoulder_pitch: -0.0307, l_shoulder_roll: 0.2774, l_elbow: 0.4208, r_shoulder_pitch: -0.1138, r_shoulder_roll: -0.1907, r_elbow: 0.3582, l_hip_yaw: 0.0021,
    l_hip_roll: 0.0868, l_hip_pitch: 0.2624, l_knee: 0.7456, l_ankle_pitch: 0.4786, l_ankle_roll: -0.0286, r_hip_yaw: 0.002, r_hip_roll: 0.0906, r_hip_pitch: 0.325, r_knee: 0.6622, r_ankle_pitch: 0.3326,
    r_ankle_roll: -0.0324}
- beat: 12.875
  pose: {head_pan: 0.0071, head_tilt: -0.2425, l_shoulder_pitch: -0.0326, l_shoulder_roll: 0.2755, l_elbow: 0.3964, r_shoulder_pitch: -0.1145, r_shoulder_roll: -0.1911, r_elbow: 0.3595, l_hip_yaw: 0.0065,
    l_hip_roll: 0.0888, l_hip_pitch: 0.2588, l_knee: 0.7469, l_ankle_pitch: 0.4814, l_ankle_roll: -0.0293, r_hip_yaw: 0.0064, r_hip_roll: 0.0925, r_hip_pitch: 0.3224, r_knee: 0.6624, r_ankle_pitch: 0.3332,
    r_ankle_roll: -0.033}
- beat: 13
  pose: {head_pan: 0.0059, head_tilt: -0.2357, l_shoulder_pitch: -0.0383, l_shoulder_roll: 0.272, l_elbow: 0.3761, r_shoulder_pitch: -0.117, r_shoulder_roll: -0.1907, r_elbow: 0.363, l_hip_yaw: 0.0108,
    l_hip_roll: 0.0896, l_hip_pitch: 0.2557, l_knee: 0.7473, l_ankle_pitch: 0.4835, l_ankle_roll: -0.0296, r_hip_yaw: 0.0108, r_hip_roll: 0.0934, r_hip_pitch: 0.3211, r_knee: 0.6629, r_ankle_pitch: 0.3337,
    r_ankle_roll: -0.0333}
- beat: 13.125
  pose: {head_pan: 0.0052, head_tilt: -0.228, l_shoulder_pitch: -0.0478, l_shoulder_roll: 0.2676, l_elbow: 0.36, r_shoulder_pitch: -0.1201, r_shoulder_roll: -0.1914, r_elbow: 0.3703, l_hip_yaw: 0.0162,
    l_hip_roll: 0.0896, l_hip_pitch: 0.2525, l_knee: 0.7468, l_ankle_pitch: 0.4853, l_ankle_roll: -0.0295, r_hip_yaw: 0.0162, r_hip_roll: 0.0933, r_hip_pitch: 0.3206, r_knee: 0.6638, r_ankle_pitch: 0.3342,
    r_ankle_roll: -0.0332}
- beat: 13.25
  pose: {head_pan: 0.0047, head_tilt: -0.2201, l_shoulder_pitch: -0.0583, l_shoulder_roll: 0.2622, l_elbow: 0.3386, r_shoulder_pitch: -0.1215, r_shoulder_roll: -0.193, r_elbow: 0.3761, l_hip_yaw: 0.0219,
    l_hip_roll: 0.0895, l_hip_pitch: 0.2488, l_knee: 0.7464, l_ankle_pitch: 0.4873, l_ankle_roll: -0.0294, r_hip_yaw: 0.0219, r_hip_roll: 0.0932, r_hip_pitch: 0.3197, r_knee: 0.6649, r_ankle_pitch: 0.3349,
    r_ankle_roll: -0.0331}
- beat: 13.375
  pose: {head_pan: 0.0044, head_tilt: -0.2129, l_shoulder_pitch: -0.0678, l_shoulder_roll: 0.2561, l_elbow: 0.3082, r_shoulder_pitch: -0.1207, r_shoulder_roll: -0.1942, r_elbow: 0.3766, l_hip_yaw: 0.0269,
    l_hip_roll: 0.0897, l_hip_pitch: 0.2447, l_knee: 0.7462, l_ankle_pitch: 0.4896, l_ankle_roll: -0.0294, r_hip_yaw: 0.0269, r_hip_roll: 0.0933, r_hip_pitch: 0.3182, r_knee: 0.6661, r_ankle_pitch: 0.336,
    r_ankle_roll: -0.033}
- beat: 13.5
  pose: {head_pan: 0.0043, head_tilt: -0.2069, l_shoulder_pitch: -0.0759, l_shoulder_roll: 0.2502, l_elbow: 0.2749, r_shoulder_pitch: -0.119, r_shoulder_roll: -0.1947, r_elbow: 0.3729, l_hip_yaw: 0.031,
    l_hip_roll: 0.0894, l_hip_pitch: 0.2406, l_knee: 0.7457, l_ankle_pitch: 0.4915, l_ankle_roll: -0.0293, r_hip_yaw: 0.0309, r_hip_roll: 0.093, r_hip_pitch: 0.3165, r_knee: 0.6675, r_ankle_pitch: 0.3373,
    r_ankle_roll: -0.0328}
- beat: 13.625
  pose: {head_pan: 0.004, head_tilt: -0.2013, l_shoulder_pitch: -0.0824, l_shoulder_roll: 0.2455, l_elbow: 0.2502, r_shoulder_pitch: -0.119, r_shoulder_roll: -0.1948, r_elbow: 0.3703, l_hip_yaw: 0.0339,
    l_hip_roll: 0.0883, l_hip_pitch: 0.2371, l_knee: 0.7448, l_ankle_pitch: 0.4927, l_ankle_roll: -0.0289, r_hip_yaw: 0.0338, r_hip_roll: 0.0919, r_hip_pitch: 0.3154, r_knee: 0.6691, r_ankle_pitch: 0.3387,
    r_ankle_roll: -0.0324}
- beat: 13.75
  pose: {head_pan: 0.0033, head_tilt: -0.1957, l_shoulder_pitch: -0.0881, l_shoulder_roll: 0.2423, l_elbow: 0.239, r_shoulder_pitch: -0.1241, r_shoulder_roll: -0.1964, r_elbow: 0.3794, l_hip_yaw: 0.036,
    l_hip_roll: 0.0869, l_hip_pitch: 0.2341, l_knee: 0.7436, l_ankle_pitch: 0.4934, l_ankle_roll: -0.0283, r_hip_yaw: 0.0359, r_hip_roll: 0.0904, r_hip_pitch: 0.3146, r_knee: 0.6708, r_ankle_pitch: 0.3401,
    r_ankle_roll: -0.0319}
- beat: 13.875
  pose: {head_pan: 0.0021, head_tilt: -0.1904, l_shoulder_pitch: -0.0933, l_shoulder_roll: 0.2409, l_elbow: 0.2394, r_shoulder_pitch: -0.1382, r_shoulder_roll: -0.202, r_elbow: 0.4142, l_hip_yaw: 0.0371,
    l_hip_roll: 0.0853, l_hip_pitch: 0.231, l_knee: 0.7426, l_ankle_pitch: 0.4941, l_ankle_roll: -0.0277, r_hip_yaw: 0.037, r_hip_roll: 0.0889, r_hip_pitch: 0.3133, r_knee: 0.6725, r_ankle_pitch: 0.3417,
    r_ankle_roll: -0.0313}
- beat: 14
  pose: {head_pan: 0.0008, head_tilt: -0.1863, l_shoulder_pitch: -0.0982, l_shoulder_roll: 0.2411, l_elbow: 0.2503, r_shoulder_pitch: -0.1648, r_shoulder_roll: -0.2161, r_elbow: 0.4864, l_hip_yaw: 0.037,
    l_hip_roll: 0.0831, l_hip_pitch: 0.2272, l_knee: 0.7415, l_ankle_pitch: 0.4948, l_ankle_roll: -0.0268, r_hip_yaw: 0.0369, r_hip_roll: 0.0868, r_hip_pitch: 0.3112, r_knee: 0.6748, r_ankle_pitch: 0.3441,
    r_ankle_roll: -0.0304}
- beat: 14.125
  pose: {head_pan: -0.0004, head_tilt: -0.1845, l_shoulder_pitch: -0.1046, l_shoulder_roll: 0.243, l_elbow: 0.2763, r_shoulder_pitch: -0.207, r_shoulder_roll: -0.2456, r_elbow: 0.5968, l_hip_yaw: 0.0355,
    l_hip_roll: 0.0794, l_hip_pitch: 0.222, l_knee: 0.7399, l_ankle_pitch: 0.4954, l_ankle_roll: -0.025, r_hip_yaw: 0.0355, r_hip_roll: 0.0831, r_hip_pitch: 0.308, r_knee: 0.6781, r_ankle_pitch: 0.3476,
    r_ankle_roll: -0.0288}
- beat: 14.25
  pose: {head_pan: -0.0014, head_tilt: -0.1849, l_shoulder_pitch: -0.1139, l_shoulder_roll: 0.2468, l_elbow: 0.32, r_shoulder_pitch: -0.2632, r_shoulder_roll: -0.2909, r_elbow: 0.7261, l_hip_yaw: 0.0328,
    l_hip_roll: 0.0739, l_hip_pitch: 0.2158, l_knee: 0.7376, l_ankle_pitch: 0.4957, l_ankle_roll: -0.0225, r_hip_yaw: 0.0327, r_hip_roll: 0.0778, r_hip_pitch: 0.3042, r_knee: 0.6826, r_ankle_pitch: 0.3523,
    r_ankle_roll: -0.0265}
- beat: 14.375
  pose: {head_pan: -0.0022, head_tilt: -0.187, l_shoulder_pitch: -0.124, l_shoulder_roll: 0.253, l_elbow: 0.3739, r_shoulder_pitch: -0.3281, r_shoulder_roll: -0.343, r_elbow: 0.8604, l_hip_yaw: 0.0293,
    l_hip_roll: 0.0677, l_hip_pitch: 0.2092, l_knee: 0.7349, l_ankle_pitch: 0.4959, l_ankle_roll: -0.0197, r_hip_yaw: 0.0291, r_hip_roll: 0.0718, r_hip_pitch: 0.3001, r_knee: 0.6874, r_ankle_pitch: 0.3575,
    r_ankle_roll: -0.0238}
- beat: 14.5
  pose: {head_pan: -0.0028, head_tilt: -0.19, l_shoulder_pitch: -0.1305, l_shoulder_roll: 0.2601, l_elbow: 0.4234, r_shoulder_pitch: -0.3941, r_shoulder_roll: -0.3914, r_elbow: 0.9954, l_hip_yaw: 0.0249,
    l_hip_roll: 0.0615, l_hip_pitch: 0.2029, l_knee: 0.7323, l_ankle_pitch: 0.4958, l_ankle_roll: -0.0171, r_hip_yaw: 0.0247, r_hip_roll: 0.0658, r_hip_pitch: 0.296, r_knee: 0.6923, r_ankle_pitch: 0.3628,
    r_ankle_roll: -0.0214}
- beat: 14.625
  pose: {head_pan: -0.0031, head_tilt: -0.1927, l_shoulder_pitch: -0.1292, l_shoulder_roll: 0.2638, l_elbow: 0.4558, r_shoulder_pitch: -0.4522, r_shoulder_roll: -0.4282, r_elbow: 1.1279, l_hip_yaw: 0.0192,
    l_hip_roll: 0.0556, l_hip_pitch: 0.1979, l_knee: 0.7298, l_ankle_pitch: 0.4951, l_ankle_roll: -0.0148, r_hip_yaw: 0.019, r_hip_roll: 0.06, r_hip_pitch: 0.2923, r_knee: 0.6968, r_ankle_pitch: 0.3677,
    r_ankle_roll: -0.0193}
- beat: 14.75
  pose: {head_pan: -0.0029, head_tilt: -0.1936, l_shoulder_pitch: -0.1223, l_shoulder_roll: 0.2615, l_elbow: 0.4726, r_shoulder_pitch: -0.4951, r_shoulder_roll: -0.4548, r_elbow: 1.2454, l_hip_yaw: 0.0126,
    l_hip_roll: 0.0497, l_hip_pitch: 0.1948, l_knee: 0.7274, l_ankle_pitch: 0.4935, l_ankle_roll: -0.0126, r_hip_yaw: 0.0124, r_hip_roll: 0.0542, r_hip_pitch: 0.2899, r_knee: 0.7007, r_ankle_pitch: 0.3717,
    r_ankle_roll: -0.0172}
- beat: 14.875
  pose: {head_pan: -0.0022, head_tilt: -0.1922, l_shoulder_pitch: -0.1146, l_shoulder_roll: 0.2548, l_elbow: 0.4797, r_shoulder_pitch: -0.5185, r_shoulder_roll: -0.4762, r_elbow: 1.3258, l_hip_yaw: 0.0069,
    l_hip_roll: 0.0436, l_hip_pitch: 0.1937, l_knee: 0.7247, l_ankle_pitch: 0.4911, l_ankle_roll: -0.0102, r_hip_yaw: 0.0067, r_hip_roll: 0.0483, r_hip_pitch: 0.2895, r_knee: 0.7039, r_ankle_pitch: 0.3744,
    r_ankle_roll: -0.0149}
- beat: 15
  pose: {head_pan: -0.001, head_tilt: -0.1884, l_shoulder_pitch: -0.107, l_shoulder_roll: 0.2457, l_elbow: 0.4783, r_shoulder_pitch: -0.5231, r_shoulder_roll: -0.4952, r_elbow: 1.3577, l_hip_yaw: 0.0036,
    l_hip_roll: 0.0374, l_hip_pitch: 0.1937, l_knee: 0.7216, l_ankle_pitch: 0.4883, l_ankle_roll: -0.0078, r_hip_yaw: 0.0034, r_hip_roll: 0.0422, r_hip_pitch: 0.2912, r_knee: 0.7067, r_ankle_pitch: 0.3759,
    r_ankle_roll: -0.0126}
- beat: 15.125
  pose: {head_pan: 0.0003, head_tilt: -0.183, l_shoulder_pitch: -0.0975, l_shoulder_roll: 0.2349, l_elbow: 0.467, r_shoulder_pitch: -0.5126, r_shoulder_roll: -0.5098, r_elbow: 1.3506, l_hip_yaw: 0.0023,
    l_hip_roll: 0.0315, l_hip_pitch: 0.1941, l_knee: 0.7184, l_ankle_pitch: 0.4854, l_ankle_roll: -0.0053, r_hip_yaw: 0.0021, r_hip_roll: 0.0363, r_hip_pitch: 0.2939, r_knee: 0.7094, r_ankle_pitch: 0.3768,
    r_ankle_roll: -0.0102}
- beat: 15.25
  pose: {head_pan: 0.0011, head_tilt: -0.1779, l_shoulder_pitch: -0.0878, l_shoulder_roll: 0.2232, l_elbow: 0.4511, r_shoulder_pitch: -0.4927, r_shoulder_roll: -0.5177, r_elbow: 1.3267, l_hip_yaw: 0.0006,
    l_hip_roll: 0.026, l_hip_pitch: 0.1941, l_knee: 0.7156, l_ankle_pitch: 0.483, l_ankle_roll: -0.003, r_hip_yaw: 0.0004, r_hip_roll: 0.0309, r_hip_pitch: 0.2957, r_knee: 0.712, r_ankle_pitch: 0.3778,
    r_ankle_roll: -0.0079}
- beat: 15.375
  pose: {head_pan: 0.0014, head_tilt: -0.1747, l_shoulder_pitch: -0.0829, l_shoulder_roll: 0.2119, l_elbow: 0.4383, r_shoulder_pitch: -0.4671, r_shoulder_roll: -0.5206, r_elbow: 1.2987, l_hip_yaw: -0.0023,
    l_hip_roll: 0.0209, l_hip_pitch: 0.1931, l_knee: 0.7133, l_ankle_pitch: 0.481, l_ankle_roll: -0.0009, r_hip_yaw: -0.0025, r_hip_roll: 0.0258, r_hip_pitch: 0.2961, r_knee: 0.7148, r_ankle_pitch: 0.3795,
    r_ankle_roll: -0.0059}
- beat: 15.5
  pose: {head_pan: 0.002, head_tilt: -0.1739, l_shoulder_pitch: -0.0844, l_shoulder_roll: 0.2021, l_elbow: 0.4306, r_shoulder_pitch: -0.4405, r_shoulder_roll: -0.5223, r_elbow: 1.2741, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0151, l_hip_pitch: 0.1908, l_knee: 0.7109, l_ankle_pitch: 0.4794, l_ankle_roll: 0.0014, r_hip_yaw: -0.006, r_hip_roll: 0.0201, r_hip_pitch: 0.2954, r_knee: 0.7185, r_ankle_pitch: 0.3823,
    r_ankle_roll: -0.0036}
- beat: 15.625
  pose: {head_pan: 0.0033, head_tilt: -0.1748, l_shoulder_pitch: -0.0898, l_shoulder_roll: 0.194, l_elbow: 0.4261, r_shoulder_pitch: -0.4193, r_shoulder_roll: -0.5272, r_elbow: 1.2611, l_hip_yaw: -0.0089,
    l_hip_roll: 0.0078, l_hip_pitch: 0.187, l_knee: 0.7075, l_ankle_pitch: 0.4777, l_ankle_roll: 0.0041, r_hip_yaw: -0.0091, r_hip_roll: 0.0129, r_hip_pitch: 0.2945, r_knee: 0.7234, r_ankle_pitch: 0.3861,
    r_ankle_roll: -0.001}
- beat: 15.75
  pose: {head_pan: 0.0049, head_tilt: -0.1759, l_shoulder_pitch: -0.0993, l_shoulder_roll: 0.1871, l_elbow: 0.4281, r_shoulder_pitch: -0.4066, r_shoulder_roll: -0.5366, r_elbow: 1.2632, l_hip_yaw: -0.0124,
    l_hip_roll: -0.0002, l_hip_pitch: 0.1831, l_knee: 0.7037, l_ankle_pitch: 0.4759, l_ankle_roll: 0.007, r_hip_yaw: -0.0126, r_hip_roll: 0.0049, r_hip_pitch: 0.2937, r_knee: 0.7288, r_ankle_pitch: 0.3903,
    r_ankle_roll: 0.002}
- beat: 15.875
  pose: {head_pan: 0.0062, head_tilt: -0.1766, l_shoulder_pitch: -0.1147, l_shoulder_roll: 0.1814, l_elbow: 0.4407, r_shoulder_pitch: -0.4013, r_shoulder_roll: -0.5476, r_elbow: 1.276, l_hip_yaw: -0.0171,
    l_hip_roll: -0.0075, l_hip_pitch: 0.18, l_knee: 0.7004, l_ankle_pitch: 0.474, l_ankle_roll: 0.0097, r_hip_yaw: -0.0173, r_hip_roll: -0.0025, r_hip_pitch: 0.2928, r_knee: 0.7336, r_ankle_pitch: 0.3945,
    r_ankle_roll: 0.0047}
- beat: 16
  pose: {head_pan: 0.0069, head_tilt: -0.177, l_shoulder_pitch: -0.1313, l_shoulder_roll: 0.1776, l_elbow: 0.4581, r_shoulder_pitch: -0.4005, r_shoulder_roll: -0.5558, r_elbow: 1.2901, l_hip_yaw: -0.0221,
    l_hip_roll: -0.0129, l_hip_pitch: 0.1782, l_knee: 0.6981, l_ankle_pitch: 0.4725, l_ankle_roll: 0.0117, r_hip_yaw: -0.0223, r_hip_roll: -0.008, r_hip_pitch: 0.2917, r_knee: 0.7369, r_ankle_pitch: 0.3978,
    r_ankle_roll: 0.0067}
