# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_033_036
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 33-36, amplitude 60%, feet planted, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0239, head_tilt: -0.0491, l_shoulder_pitch: -0.0203, l_shoulder_roll: 0.1868, l_elbow: 1.2757, r_shoulder_pitch: -0.2081, r_shoulder_roll: -0.1663, r_elbow: 1.1806, l_hip_yaw: -0.0849,
    l_hip_roll: 0.0846, l_hip_pitch: 0.3695, l_knee: 0.7868, l_ankle_pitch: 0.4522, l_ankle_roll: 0.004, r_hip_yaw: -0.0816, r_hip_roll: 0.1773, r_hip_pitch: 0.345, r_knee: 0.6077, r_ankle_pitch: 0.2979,
    r_ankle_roll: -0.0888}
- beat: 0.125
  pose: {head_pan: -0.0242, head_tilt: -0.0426, l_shoulder_pitch: -0.0274, l_shoulder_roll: 0.2098, l_elbow: 1.2822, r_shoulder_pitch: -0.2063, r_shoulder_roll: -0.1851, r_elbow: 1.1984, l_hip_yaw: -0.0833,
    l_hip_roll: 0.0772, l_hip_pitch: 0.3874, l_knee: 0.7751, l_ankle_pitch: 0.4387, l_ankle_roll: 0.0064, r_hip_yaw: -0.0785, r_hip_roll: 0.17, r_hip_pitch: 0.3678, r_knee: 0.6054, r_ankle_pitch: 0.289,
    r_ankle_roll: -0.0866}
- beat: 0.25
  pose: {head_pan: -0.0264, head_tilt: -0.0285, l_shoulder_pitch: -0.0477, l_shoulder_roll: 0.2583, l_elbow: 1.2772, r_shoulder_pitch: -0.1987, r_shoulder_roll: -0.231, r_elbow: 1.2281, l_hip_yaw: -0.0794,
    l_hip_roll: 0.0546, l_hip_pitch: 0.4236, l_knee: 0.7436, l_ankle_pitch: 0.4067, l_ankle_roll: 0.0138, r_hip_yaw: -0.0712, r_hip_roll: 0.1476, r_hip_pitch: 0.4202, r_knee: 0.6038, r_ankle_pitch: 0.2709,
    r_ankle_roll: -0.0796}
- beat: 0.375
  pose: {head_pan: -0.0379, head_tilt: -0.0009, l_shoulder_pitch: -0.0786, l_shoulder_roll: 0.3296, l_elbow: 1.2035, r_shoulder_pitch: -0.1481, r_shoulder_roll: -0.3283, r_elbow: 1.2474, l_hip_yaw: -0.0706,
    l_hip_roll: -0.0111, l_hip_pitch: 0.4912, l_knee: 0.663, l_ankle_pitch: 0.3336, l_ankle_roll: 0.0359, r_hip_yaw: -0.0554, r_hip_roll: 0.0818, r_hip_pitch: 0.5385, r_knee: 0.614, r_ankle_pitch: 0.2375,
    r_ankle_roll: -0.0585}
- beat: 0.5
  pose: {head_pan: -0.0513, head_tilt: 0.019, l_shoulder_pitch: -0.0669, l_shoulder_roll: 0.327, l_elbow: 1.0638, r_shoulder_pitch: -0.0027, r_shoulder_roll: -0.3823, r_elbow: 1.1785, l_hip_yaw: -0.0633,
    l_hip_roll: -0.0989, l_hip_pitch: 0.5592, l_knee: 0.5722, l_ankle_pitch: 0.2539, l_ankle_roll: 0.0653, r_hip_yaw: -0.0408, r_hip_roll: -0.0073, r_hip_pitch: 0.6771, r_knee: 0.6467, r_ankle_pitch: 0.2091,
    r_ankle_roll: -0.029}
- beat: 0.625
  pose: {head_pan: -0.0268, head_tilt: 0.0263, l_shoulder_pitch: -0.0109, l_shoulder_roll: 0.2604, l_elbow: 1.0144, r_shoulder_pitch: 0.0809, r_shoulder_roll: -0.302, r_elbow: 1.0688, l_hip_yaw: -0.0685,
    l_hip_roll: -0.1214, l_hip_pitch: 0.5894, l_knee: 0.5478, l_ankle_pitch: 0.2271, l_ankle_roll: 0.0724, r_hip_yaw: -0.0435, r_hip_roll: -0.0307, r_hip_pitch: 0.7256, r_knee: 0.6576, r_ankle_pitch: 0.1987,
    r_ankle_roll: -0.0217}
- beat: 0.75
  pose: {head_pan: 0.0022, head_tilt: 0.0316, l_shoulder_pitch: 0.0957, l_shoulder_roll: 0.2293, l_elbow: 1.0492, r_shoulder_pitch: 0.0671, r_shoulder_roll: -0.2558, r_elbow: 1.0102, l_hip_yaw: -0.0724,
    l_hip_roll: -0.0993, l_hip_pitch: 0.6247, l_knee: 0.5563, l_ankle_pitch: 0.219, l_ankle_roll: 0.0652, r_hip_yaw: -0.0457, r_hip_roll: -0.0087, r_hip_pitch: 0.7404, r_knee: 0.6307, r_ankle_pitch: 0.1762,
    r_ankle_roll: -0.0293}
- beat: 0.875
  pose: {head_pan: 0.0119, head_tilt: 0.0311, l_shoulder_pitch: 0.1808, l_shoulder_roll: 0.2163, l_elbow: 1.083, r_shoulder_pitch: 0.0561, r_shoulder_roll: -0.2631, r_elbow: 0.9822, l_hip_yaw: -0.0656,
    l_hip_roll: -0.0817, l_hip_pitch: 0.6547, l_knee: 0.5673, l_ankle_pitch: 0.2156, l_ankle_roll: 0.0601, r_hip_yaw: -0.0374, r_hip_roll: 0.0087, r_hip_pitch: 0.7521, r_knee: 0.6031, r_ankle_pitch: 0.1531,
    r_ankle_roll: -0.0346}
- beat: 1
  pose: {head_pan: 0.0123, head_tilt: 0.0286, l_shoulder_pitch: 0.2242, l_shoulder_roll: 0.2059, l_elbow: 1.0993, r_shoulder_pitch: 0.0564, r_shoulder_roll: -0.2767, r_elbow: 0.9706, l_hip_yaw: -0.0554,
    l_hip_roll: -0.0761, l_hip_pitch: 0.6702, l_knee: 0.5739, l_ankle_pitch: 0.2154, l_ankle_roll: 0.0589, r_hip_yaw: -0.0263, r_hip_roll: 0.0142, r_hip_pitch: 0.7595, r_knee: 0.5878, r_ankle_pitch: 0.139,
    r_ankle_roll: -0.036}
- beat: 1.125
  pose: {head_pan: 0.01, head_tilt: 0.0255, l_shoulder_pitch: 0.2564, l_shoulder_roll: 0.1945, l_elbow: 1.1091, r_shoulder_pitch: 0.0615, r_shoulder_roll: -0.2902, r_elbow: 0.9657, l_hip_yaw: -0.0409, l_hip_roll: -0.0761,
    l_hip_pitch: 0.6816, l_knee: 0.5792, l_ankle_pitch: 0.2163, l_ankle_roll: 0.0595, r_hip_yaw: -0.0111, r_hip_roll: 0.0141, r_hip_pitch: 0.7669, r_knee: 0.5755, r_ankle_pitch: 0.1263, r_ankle_roll: -0.0354}
- beat: 1.25
  pose: {head_pan: 0.0016, head_tilt: 0.0203, l_shoulder_pitch: 0.2823, l_shoulder_roll: 0.1789, l_elbow: 1.1053, r_shoulder_pitch: 0.0799, r_shoulder_roll: -0.3076, r_elbow: 0.9762, l_hip_yaw: -0.0068,
    l_hip_roll: -0.0899, l_hip_pitch: 0.6907, l_knee: 0.5837, l_ankle_pitch: 0.2203, l_ankle_roll: 0.0649, r_hip_yaw: 0.0235, r_hip_roll: -0.0004, r_hip_pitch: 0.7801, r_knee: 0.563, r_ankle_pitch: 0.1088,
    r_ankle_roll: -0.0296}
- beat: 1.375
  pose: {head_pan: -0.0169, head_tilt: 0.0161, l_shoulder_pitch: 0.2517, l_shoulder_roll: 0.1933, l_elbow: 1.0199, r_shoulder_pitch: 0.1302, r_shoulder_roll: -0.3133, r_elbow: 1.0419, l_hip_yaw: 0.0714,
    l_hip_roll: -0.1492, l_hip_pitch: 0.677, l_knee: 0.5759, l_ankle_pitch: 0.2315, l_ankle_roll: 0.0835, r_hip_yaw: 0.1012, r_hip_roll: -0.0632, r_hip_pitch: 0.8039, r_knee: 0.5673, r_ankle_pitch: 0.0929,
    r_ankle_roll: -0.0075}
- beat: 1.5
  pose: {head_pan: -0.0303, head_tilt: 0.0127, l_shoulder_pitch: 0.1706, l_shoulder_roll: 0.2546, l_elbow: 0.8263, r_shoulder_pitch: 0.1814, r_shoulder_roll: -0.2982, r_elbow: 1.125, l_hip_yaw: 0.1755,
    l_hip_roll: -0.2354, l_hip_pitch: 0.627, l_knee: 0.5569, l_ankle_pitch: 0.252, l_ankle_roll: 0.1073, r_hip_yaw: 0.202, r_hip_roll: -0.1572, r_hip_pitch: 0.8198, r_knee: 0.5958, r_ankle_pitch: 0.0931,
    r_ankle_roll: 0.025}
- beat: 1.625
  pose: {head_pan: -0.0155, head_tilt: 0.005, l_shoulder_pitch: 0.1091, l_shoulder_roll: 0.251, l_elbow: 0.7387, r_shoulder_pitch: 0.1334, r_shoulder_roll: -0.2647, r_elbow: 1.1522, l_hip_yaw: 0.1919, l_hip_roll: -0.2531,
    l_hip_pitch: 0.5947, l_knee: 0.5446, l_ankle_pitch: 0.2588, l_ankle_roll: 0.1111, r_hip_yaw: 0.2168, r_hip_roll: -0.1764, r_hip_pitch: 0.8107, r_knee: 0.6165, r_ankle_pitch: 0.1095, r_ankle_roll: 0.0307}
- beat: 1.75
  pose: {head_pan: 0.004, head_tilt: -0.0087, l_shoulder_pitch: 0.1278, l_shoulder_roll: 0.2156, l_elbow: 0.8399, r_shoulder_pitch: 0.0775, r_shoulder_roll: -0.2581, r_elbow: 1.0811, l_hip_yaw: 0.1254,
    l_hip_roll: -0.2124, l_hip_pitch: 0.6207, l_knee: 0.5441, l_ankle_pitch: 0.2415, l_ankle_roll: 0.1002, r_hip_yaw: 0.1527, r_hip_roll: -0.1305, r_hip_pitch: 0.8076, r_knee: 0.6081, r_ankle_pitch: 0.114,
    r_ankle_roll: 0.0139}
- beat: 1.875
  pose: {head_pan: 0.0083, head_tilt: -0.0251, l_shoulder_pitch: 0.1753, l_shoulder_roll: 0.1976, l_elbow: 0.9454, r_shoulder_pitch: 0.0704, r_shoulder_roll: -0.2668, r_elbow: 0.9977, l_hip_yaw: 0.0765,
    l_hip_roll: -0.168, l_hip_pitch: 0.6553, l_knee: 0.5575, l_ankle_pitch: 0.2307, l_ankle_roll: 0.0878, r_hip_yaw: 0.1059, r_hip_roll: -0.0825, r_hip_pitch: 0.805, r_knee: 0.5872, r_ankle_pitch: 0.1073,
    r_ankle_roll: -0.0026}
- beat: 2
  pose: {head_pan: 0.0066, head_tilt: -0.0366, l_shoulder_pitch: 0.2088, l_shoulder_roll: 0.1872, l_elbow: 1.0108, r_shoulder_pitch: 0.0755, r_shoulder_roll: -0.2722, r_elbow: 0.9503, l_hip_yaw: 0.0528,
    l_hip_roll: -0.1365, l_hip_pitch: 0.6792, l_knee: 0.5718, l_ankle_pitch: 0.2275, l_ankle_roll: 0.0785, r_hip_yaw: 0.0832, r_hip_roll: -0.0495, r_hip_pitch: 0.8018, r_knee: 0.5692, r_ankle_pitch: 0.0997,
    r_ankle_roll: -0.0136}
- beat: 2.125
  pose: {head_pan: 0.0036, head_tilt: -0.0471, l_shoulder_pitch: 0.2393, l_shoulder_roll: 0.1762, l_elbow: 1.074, r_shoulder_pitch: 0.0802, r_shoulder_roll: -0.277, r_elbow: 0.9157, l_hip_yaw: 0.033, l_hip_roll: -0.1047,
    l_hip_pitch: 0.7039, l_knee: 0.5881, l_ankle_pitch: 0.2257, l_ankle_roll: 0.069, r_hip_yaw: 0.0644, r_hip_roll: -0.0166, r_hip_pitch: 0.7988, r_knee: 0.5498, r_ankle_pitch: 0.0907, r_ankle_roll: -0.0245}
- beat: 2.25
  pose: {head_pan: -0.0013, head_tilt: -0.0596, l_shoulder_pitch: 0.2761, l_shoulder_roll: 0.1602, l_elbow: 1.1694, r_shoulder_pitch: 0.0801, r_shoulder_roll: -0.2865, r_elbow: 0.8993, l_hip_yaw: 0.0085,
    l_hip_roll: -0.0542, l_hip_pitch: 0.7457, l_knee: 0.6167, l_ankle_pitch: 0.2248, l_ankle_roll: 0.0535, r_hip_yaw: 0.0414, r_hip_roll: 0.0348, r_hip_pitch: 0.7965, r_knee: 0.5171, r_ankle_pitch: 0.0742,
    r_ankle_roll: -0.0414}
- beat: 2.375
  pose: {head_pan: -0.0017, head_tilt: -0.0619, l_shoulder_pitch: 0.2775, l_shoulder_roll: 0.1753, l_elbow: 1.2452, r_shoulder_pitch: 0.0469, r_shoulder_roll: -0.324, r_elbow: 0.998, l_hip_yaw: -0.0104,
    l_hip_roll: 0.0045, l_hip_pitch: 0.8033, l_knee: 0.6535, l_ankle_pitch: 0.2255, l_ankle_roll: 0.0345, r_hip_yaw: 0.0246, r_hip_roll: 0.093, r_hip_pitch: 0.8027, r_knee: 0.4769, r_ankle_pitch: 0.0513,
    r_ankle_roll: -0.0607}
- beat: 2.5
  pose: {head_pan: 0.0008, head_tilt: -0.0446, l_shoulder_pitch: 0.2115, l_shoulder_roll: 0.2677, l_elbow: 1.1464, r_shoulder_pitch: -0.0068, r_shoulder_roll: -0.395, r_elbow: 1.1871, l_hip_yaw: -0.0264,
    l_hip_roll: 0.0322, l_hip_pitch: 0.8366, l_knee: 0.6616, l_ankle_pitch: 0.2189, l_ankle_roll: 0.0242, r_hip_yaw: 0.0102, r_hip_roll: 0.1197, r_hip_pitch: 0.8156, r_knee: 0.461, r_ankle_pitch: 0.0421,
    r_ankle_roll: -0.0706}
- beat: 2.625
  pose: {head_pan: -0.0069, head_tilt: -0.0203, l_shoulder_pitch: 0.0763, l_shoulder_roll: 0.3215, l_elbow: 0.9878, r_shoulder_pitch: -0.0227, r_shoulder_roll: -0.3871, r_elbow: 1.2671, l_hip_yaw: -0.0328,
    l_hip_roll: 0.0094, l_hip_pitch: 0.7996, l_knee: 0.6368, l_ankle_pitch: 0.2181, l_ankle_roll: 0.0303, r_hip_yaw: 0.0027, r_hip_roll: 0.0976, r_hip_pitch: 0.8043, r_knee: 0.4856, r_ankle_pitch: 0.0641,
    r_ankle_roll: -0.0648}
- beat: 2.75
  pose: {head_pan: -0.0113, head_tilt: -0.0021, l_shoulder_pitch: -0.0561, l_shoulder_roll: 0.2828, l_elbow: 0.9762, r_shoulder_pitch: -0.0074, r_shoulder_roll: -0.3104, r_elbow: 1.2215, l_hip_yaw: -0.0385,
    l_hip_roll: -0.0159, l_hip_pitch: 0.7386, l_knee: 0.619, l_ankle_pitch: 0.2288, l_ankle_roll: 0.0381, r_hip_yaw: -0.006, r_hip_roll: 0.0734, r_hip_pitch: 0.7712, r_knee: 0.5209, r_ankle_pitch: 0.0991,
    r_ankle_roll: -0.057}
- beat: 2.875
  pose: {head_pan: -0.0084, head_tilt: 0.009, l_shoulder_pitch: -0.0962, l_shoulder_roll: 0.2445, l_elbow: 1.0165, r_shoulder_pitch: 0.0051, r_shoulder_roll: -0.2654, r_elbow: 1.1626, l_hip_yaw: -0.0585,
    l_hip_roll: -0.0221, l_hip_pitch: 0.7025, l_knee: 0.61, l_ankle_pitch: 0.2328, l_ankle_roll: 0.0401, r_hip_yaw: -0.0281, r_hip_roll: 0.0676, r_hip_pitch: 0.746, r_knee: 0.5451, r_ankle_pitch: 0.1251,
    r_ankle_roll: -0.0547}
- beat: 3
  pose: {head_pan: -0.0052, head_tilt: 0.0137, l_shoulder_pitch: -0.085, l_shoulder_roll: 0.2285, l_elbow: 1.0462, r_shoulder_pitch: 0.011, r_shoulder_roll: -0.2532, r_elbow: 1.1266, l_hip_yaw: -0.076,
    l_hip_roll: -0.0218, l_hip_pitch: 0.6829, l_knee: 0.6064, l_ankle_pitch: 0.2342, l_ankle_roll: 0.04, r_hip_yaw: -0.0471, r_hip_roll: 0.0679, r_hip_pitch: 0.7295, r_knee: 0.559, r_ankle_pitch: 0.141,
    r_ankle_roll: -0.0544}
- beat: 3.125
  pose: {head_pan: -0.002, head_tilt: 0.0154, l_shoulder_pitch: -0.0545, l_shoulder_roll: 0.218, l_elbow: 1.0779, r_shoulder_pitch: 0.0147, r_shoulder_roll: -0.2502, r_elbow: 1.0983, l_hip_yaw: -0.0924,
    l_hip_roll: -0.0207, l_hip_pitch: 0.6624, l_knee: 0.6054, l_ankle_pitch: 0.2372, l_ankle_roll: 0.0396, r_hip_yaw: -0.0651, r_hip_roll: 0.0692, r_hip_pitch: 0.7105, r_knee: 0.5723, r_ankle_pitch: 0.1567,
    r_ankle_roll: -0.0544}
- beat: 3.25
  pose: {head_pan: 0.0015, head_tilt: 0.0099, l_shoulder_pitch: 0.0233, l_shoulder_roll: 0.2098, l_elbow: 1.1404, r_shoulder_pitch: 0.0131, r_shoulder_roll: -0.2566, r_elbow: 1.082, l_hip_yaw: -0.1092,
    l_hip_roll: -0.0183, l_hip_pitch: 0.6217, l_knee: 0.6126, l_ankle_pitch: 0.2508, l_ankle_roll: 0.0388, r_hip_yaw: -0.0851, r_hip_roll: 0.0721, r_hip_pitch: 0.6702, r_knee: 0.5923, r_ankle_pitch: 0.1826,
    r_ankle_roll: -0.0548}
- beat: 3.375
  pose: {head_pan: -0.0049, head_tilt: -0.0234, l_shoulder_pitch: 0.1213, l_shoulder_roll: 0.2067, l_elbow: 1.2801, r_shoulder_pitch: -0.0156, r_shoulder_roll: -0.2472, r_elbow: 1.1687, l_hip_yaw: -0.09,
    l_hip_roll: -0.0128, l_hip_pitch: 0.529, l_knee: 0.6525, l_ankle_pitch: 0.3059, l_ankle_roll: 0.037, r_hip_yaw: -0.073, r_hip_roll: 0.0797, r_hip_pitch: 0.5762, r_knee: 0.6185, r_ankle_pitch: 0.2252,
    r_ankle_roll: -0.0574}
- beat: 3.5
  pose: {head_pan: -0.0255, head_tilt: -0.0844, l_shoulder_pitch: 0.0955, l_shoulder_roll: 0.2017, l_elbow: 1.4595, r_shoulder_pitch: -0.0678, r_shoulder_roll: -0.2162, r_elbow: 1.3467, l_hip_yaw: -0.0286,
    l_hip_roll: -0.0148, l_hip_pitch: 0.3536, l_knee: 0.7063, l_ankle_pitch: 0.4052, l_ankle_roll: 0.0377, r_hip_yaw: -0.0236, r_hip_roll: 0.0809, r_hip_pitch: 0.4214, r_knee: 0.6718, r_ankle_pitch: 0.3031,
    r_ankle_roll: -0.0585}
- beat: 3.625
  pose: {head_pan: -0.0413, head_tilt: -0.1125, l_shoulder_pitch: 0.0422, l_shoulder_roll: 0.1987, l_elbow: 1.516, r_shoulder_pitch: -0.0881, r_shoulder_roll: -0.2079, r_elbow: 1.4195, l_hip_yaw: 0.0216,
    l_hip_roll: -0.0286, l_hip_pitch: 0.1883, l_knee: 0.7209, l_ankle_pitch: 0.4756, l_ankle_roll: 0.0426, r_hip_yaw: 0.016, r_hip_roll: 0.0684, r_hip_pitch: 0.2956, r_knee: 0.7308, r_ankle_pitch: 0.3782,
    r_ankle_roll: -0.0548}
- beat: 3.75
  pose: {head_pan: -0.0485, head_tilt: -0.1062, l_shoulder_pitch: 0.0523, l_shoulder_roll: 0.2003, l_elbow: 1.5036, r_shoulder_pitch: -0.0737, r_shoulder_roll: -0.2043, r_elbow: 1.4058, l_hip_yaw: 0.0482,
    l_hip_roll: -0.0337, l_hip_pitch: 0.14, l_knee: 0.716, l_ankle_pitch: 0.4909, l_ankle_roll: 0.0442, r_hip_yaw: 0.0399, r_hip_roll: 0.0633, r_hip_pitch: 0.2667, r_knee: 0.7465, r_ankle_pitch: 0.3946,
    r_ankle_roll: -0.0532}
- beat: 3.875
  pose: {head_pan: -0.0495, head_tilt: -0.1004, l_shoulder_pitch: 0.0655, l_shoulder_roll: 0.204, l_elbow: 1.4976, r_shoulder_pitch: -0.0666, r_shoulder_roll: -0.2045, r_elbow: 1.3934, l_hip_yaw: 0.0592,
    l_hip_roll: -0.0349, l_hip_pitch: 0.1431, l_knee: 0.7116, l_ankle_pitch: 0.4881, l_ankle_roll: 0.0445, r_hip_yaw: 0.0514, r_hip_roll: 0.0619, r_hip_pitch: 0.2751, r_knee: 0.7449, r_ankle_pitch: 0.3892,
    r_ankle_roll: -0.0526}
- beat: 4
  pose: {head_pan: -0.0493, head_tilt: -0.0984, l_shoulder_pitch: 0.0705, l_shoulder_roll: 0.2067, l_elbow: 1.4971, r_shoulder_pitch: -0.0661, r_shoulder_roll: -0.2053, r_elbow: 1.3886, l_hip_yaw: 0.0636,
    l_hip_roll: -0.035, l_hip_pitch: 0.1514, l_knee: 0.7096, l_ankle_pitch: 0.4845, l_ankle_roll: 0.0444, r_hip_yaw: 0.0564, r_hip_roll: 0.0617, r_hip_pitch: 0.2844, r_knee: 0.7417, r_ankle_pitch: 0.3834,
    r_ankle_roll: -0.0525}
- beat: 4.125
  pose: {head_pan: -0.049, head_tilt: -0.0974, l_shoulder_pitch: 0.0737, l_shoulder_roll: 0.2093, l_elbow: 1.4979, r_shoulder_pitch: -0.0671, r_shoulder_roll: -0.206, r_elbow: 1.3848, l_hip_yaw: 0.0668,
    l_hip_roll: -0.0346, l_hip_pitch: 0.1617, l_knee: 0.7081, l_ankle_pitch: 0.4804, l_ankle_roll: 0.0442, r_hip_yaw: 0.0604, r_hip_roll: 0.062, r_hip_pitch: 0.2947, r_knee: 0.7375, r_ankle_pitch: 0.3768,
    r_ankle_roll: -0.0526}
- beat: 4.25
  pose: {head_pan: -0.0483, head_tilt: -0.0969, l_shoulder_pitch: 0.0767, l_shoulder_roll: 0.215, l_elbow: 1.5012, r_shoulder_pitch: -0.0696, r_shoulder_roll: -0.2067, r_elbow: 1.3808, l_hip_yaw: 0.0699,
    l_hip_roll: -0.0328, l_hip_pitch: 0.1829, l_knee: 0.7066, l_ankle_pitch: 0.473, l_ankle_roll: 0.0435, r_hip_yaw: 0.065, r_hip_roll: 0.0636, r_hip_pitch: 0.3132, r_knee: 0.7283, r_ankle_pitch: 0.3641,
    r_ankle_roll: -0.0531}
- beat: 4.375
  pose: {head_pan: -0.0439, head_tilt: -0.0945, l_shoulder_pitch: 0.0774, l_shoulder_roll: 0.2364, l_elbow: 1.5104, r_shoulder_pitch: -0.0658, r_shoulder_roll: -0.2126, r_elbow: 1.4012, l_hip_yaw: 0.0697,
    l_hip_roll: -0.0261, l_hip_pitch: 0.2243, l_knee: 0.7075, l_ankle_pitch: 0.4599, l_ankle_roll: 0.0409, r_hip_yaw: 0.0674, r_hip_roll: 0.0701, r_hip_pitch: 0.3444, r_knee: 0.7081, r_ankle_pitch: 0.3404,
    r_ankle_roll: -0.0553}
- beat: 4.5
  pose: {head_pan: -0.0219, head_tilt: -0.0841, l_shoulder_pitch: 0.0521, l_shoulder_roll: 0.292, l_elbow: 1.4928, r_shoulder_pitch: -0.0011, r_shoulder_roll: -0.2705, r_elbow: 1.5279, l_hip_yaw: 0.0632,
    l_hip_roll: -0.0096, l_hip_pitch: 0.2679, l_knee: 0.7169, l_ankle_pitch: 0.4507, l_ankle_roll: 0.0351, r_hip_yaw: 0.0633, r_hip_roll: 0.0864, r_hip_pitch: 0.368, r_knee: 0.6816, r_ankle_pitch: 0.3153,
    r_ankle_roll: -0.0609}
- beat: 4.625
  pose: {head_pan: 0.0101, head_tilt: -0.0708, l_shoulder_pitch: 0.0075, l_shoulder_roll: 0.3335, l_elbow: 1.4958, r_shoulder_pitch: 0.1716, r_shoulder_roll: -0.4357, r_elbow: 1.6443, l_hip_yaw: 0.0472,
    l_hip_roll: 0.0001, l_hip_pitch: 0.3026, l_knee: 0.7239, l_ankle_pitch: 0.4406, l_ankle_roll: 0.0333, r_hip_yaw: 0.049, r_hip_roll: 0.0961, r_hip_pitch: 0.3843, r_knee: 0.6632, r_ankle_pitch: 0.2983,
    r_ankle_roll: -0.0627}
- beat: 4.75
  pose: {head_pan: 0.0143, head_tilt: -0.0698, l_shoulder_pitch: 0.0348, l_shoulder_roll: 0.3318, l_elbow: 1.6042, r_shoulder_pitch: 0.3446, r_shoulder_roll: -0.6118, r_elbow: 1.5863, l_hip_yaw: 0.0216,
    l_hip_roll: 0.0027, l_hip_pitch: 0.3414, l_knee: 0.7254, l_ankle_pitch: 0.4235, l_ankle_roll: 0.0351, r_hip_yaw: 0.0255, r_hip_roll: 0.0987, r_hip_pitch: 0.4056, r_knee: 0.6484, r_ankle_pitch: 0.2825,
    r_ankle_roll: -0.0609}
- beat: 4.875
  pose: {head_pan: 0.0017, head_tilt: -0.0787, l_shoulder_pitch: 0.104, l_shoulder_roll: 0.3342, l_elbow: 1.6997, r_shoulder_pitch: 0.439, r_shoulder_roll: -0.7219, r_elbow: 1.5078, l_hip_yaw: 0.0011, l_hip_roll: 0.0079,
    l_hip_pitch: 0.3656, l_knee: 0.7291, l_ankle_pitch: 0.4138, l_ankle_roll: 0.0351, r_hip_yaw: 0.0059, r_hip_roll: 0.1037, r_hip_pitch: 0.4154, r_knee: 0.6384, r_ankle_pitch: 0.2735, r_ankle_roll: -0.0608}
- beat: 5
  pose: {head_pan: -0.0099, head_tilt: -0.0873, l_shoulder_pitch: 0.1613, l_shoulder_roll: 0.3458, l_elbow: 1.7583, r_shoulder_pitch: 0.4738, r_shoulder_roll: -0.7777, r_elbow: 1.4717, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0134, l_hip_pitch: 0.3773, l_knee: 0.7334, l_ankle_pitch: 0.4105, l_ankle_roll: 0.0339, r_hip_yaw: -0.0045, r_hip_roll: 0.1091, r_hip_pitch: 0.418, r_knee: 0.6324, r_ankle_pitch: 0.2691,
    r_ankle_roll: -0.0619}
- beat: 5.125
  pose: {head_pan: -0.0224, head_tilt: -0.0972, l_shoulder_pitch: 0.2246, l_shoulder_roll: 0.3664, l_elbow: 1.8174, r_shoulder_pitch: 0.4884, r_shoulder_roll: -0.8212, r_elbow: 1.4531, l_hip_yaw: -0.0182,
    l_hip_roll: 0.02, l_hip_pitch: 0.3873, l_knee: 0.7383, l_ankle_pitch: 0.4087, l_ankle_roll: 0.032, r_hip_yaw: -0.0127, r_hip_roll: 0.1155, r_hip_pitch: 0.4193, r_knee: 0.6265, r_ankle_pitch: 0.2652,
    r_ankle_roll: -0.0636}
- beat: 5.25
  pose: {head_pan: -0.0426, head_tilt: -0.1151, l_shoulder_pitch: 0.3388, l_shoulder_roll: 0.4242, l_elbow: 1.916, r_shoulder_pitch: 0.4618, r_shoulder_roll: -0.855, r_elbow: 1.4719, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0301, l_hip_pitch: 0.401, l_knee: 0.7454, l_ankle_pitch: 0.4073, l_ankle_roll: 0.0283, r_hip_yaw: -0.0195, r_hip_roll: 0.1254, r_hip_pitch: 0.4223, r_knee: 0.6178, r_ankle_pitch: 0.2588,
    r_ankle_roll: -0.0672}
- beat: 5.375
  pose: {head_pan: -0.062, head_tilt: -0.1397, l_shoulder_pitch: 0.5228, l_shoulder_roll: 0.5686, l_elbow: 2.0263, r_shoulder_pitch: 0.3306, r_shoulder_roll: -0.8017, r_elbow: 1.6002, l_hip_yaw: -0.0254,
    l_hip_roll: 0.0308, l_hip_pitch: 0.4192, l_knee: 0.7406, l_ankle_pitch: 0.3982, l_ankle_roll: 0.0255, r_hip_yaw: -0.0181, r_hip_roll: 0.1259, r_hip_pitch: 0.4402, r_knee: 0.6125, r_ankle_pitch: 0.2497,
    r_ankle_roll: -0.0698}
- beat: 5.5
  pose: {head_pan: -0.0501, head_tilt: -0.1595, l_shoulder_pitch: 0.7344, l_shoulder_roll: 0.7784, l_elbow: 1.96, r_shoulder_pitch: 0.2098, r_shoulder_roll: -0.7057, r_elbow: 1.7346, l_hip_yaw: -0.0308,
    l_hip_roll: 0.0044, l_hip_pitch: 0.4322, l_knee: 0.7096, l_ankle_pitch: 0.373, l_ankle_roll: 0.0304, r_hip_yaw: -0.0216, r_hip_roll: 0.0997, r_hip_pitch: 0.473, r_knee: 0.6241, r_ankle_pitch: 0.2472,
    r_ankle_roll: -0.0653}
- beat: 5.625
  pose: {head_pan: -0.0176, head_tilt: -0.1699, l_shoulder_pitch: 0.7977, l_shoulder_roll: 0.8931, l_elbow: 1.8092, r_shoulder_pitch: 0.2501, r_shoulder_roll: -0.7302, r_elbow: 1.7442, l_hip_yaw: -0.0312,
    l_hip_roll: -0.0174, l_hip_pitch: 0.4483, l_knee: 0.6857, l_ankle_pitch: 0.3511, l_ankle_roll: 0.0362, r_hip_yaw: -0.0203, r_hip_roll: 0.0779, r_hip_pitch: 0.5047, r_knee: 0.6305, r_ankle_pitch: 0.24,
    r_ankle_roll: -0.0598}
- beat: 5.75
  pose: {head_pan: -0.0038, head_tilt: -0.1695, l_shoulder_pitch: 0.6813, l_shoulder_roll: 0.8572, l_elbow: 1.8175, r_shoulder_pitch: 0.3591, r_shoulder_roll: -0.8489, r_elbow: 1.7164, l_hip_yaw: -0.025,
    l_hip_roll: -0.0159, l_hip_pitch: 0.4805, l_knee: 0.6836, l_ankle_pitch: 0.3393, l_ankle_roll: 0.0374, r_hip_yaw: -0.012, r_hip_roll: 0.0791, r_hip_pitch: 0.5326, r_knee: 0.616, r_ankle_pitch: 0.22,
    r_ankle_roll: -0.0585}
- beat: 5.875
  pose: {head_pan: -0.0047, head_tilt: -0.1678, l_shoulder_pitch: 0.5729, l_shoulder_roll: 0.7975, l_elbow: 1.8688, r_shoulder_pitch: 0.4535, r_shoulder_roll: -0.9507, r_elbow: 1.6656, l_hip_yaw: -0.0236,
    l_hip_roll: -0.0076, l_hip_pitch: 0.5056, l_knee: 0.6886, l_ankle_pitch: 0.3342, l_ankle_roll: 0.0365, r_hip_yaw: -0.0091, r_hip_roll: 0.087, r_hip_pitch: 0.5479, r_knee: 0.6015, r_ankle_pitch: 0.2053,
    r_ankle_roll: -0.0592}
- beat: 6
  pose: {head_pan: -0.0094, head_tilt: -0.1676, l_shoulder_pitch: 0.5083, l_shoulder_roll: 0.7602, l_elbow: 1.8925, r_shoulder_pitch: 0.515, r_shoulder_roll: -1.0117, r_elbow: 1.6184, l_hip_yaw: -0.0243,
    l_hip_roll: 0.0005, l_hip_pitch: 0.5225, l_knee: 0.6941, l_ankle_pitch: 0.3321, l_ankle_roll: 0.035, r_hip_yaw: -0.0089, r_hip_roll: 0.0948, r_hip_pitch: 0.5561, r_knee: 0.5911, r_ankle_pitch: 0.1962,
    r_ankle_roll: -0.0606}
- beat: 6.125
  pose: {head_pan: -0.0164, head_tilt: -0.1682, l_shoulder_pitch: 0.4483, l_shoulder_roll: 0.7275, l_elbow: 1.9052, r_shoulder_pitch: 0.5753, r_shoulder_roll: -1.068, r_elbow: 1.5637, l_hip_yaw: -0.0255,
    l_hip_roll: 0.0113, l_hip_pitch: 0.5417, l_knee: 0.7016, l_ankle_pitch: 0.3304, l_ankle_roll: 0.0324, r_hip_yaw: -0.0093, r_hip_roll: 0.1052, r_hip_pitch: 0.5644, r_knee: 0.5791, r_ankle_pitch: 0.1862,
    r_ankle_roll: -0.063}
- beat: 6.25
  pose: {head_pan: -0.0318, head_tilt: -0.1715, l_shoulder_pitch: 0.3689, l_shoulder_roll: 0.6934, l_elbow: 1.9002, r_shoulder_pitch: 0.6587, r_shoulder_roll: -1.1408, r_elbow: 1.4671, l_hip_yaw: -0.0274,
    l_hip_roll: 0.0362, l_hip_pitch: 0.5805, l_knee: 0.7197, l_ankle_pitch: 0.3288, l_ankle_roll: 0.0251, r_hip_yaw: -0.0094, r_hip_roll: 0.1291, r_hip_pitch: 0.5795, r_knee: 0.5549, r_ankle_pitch: 0.1667,
    r_ankle_roll: -0.0696}
- beat: 6.375
  pose: {head_pan: -0.0539, head_tilt: -0.1784, l_shoulder_pitch: 0.3412, l_shoulder_roll: 0.7167, l_elbow: 1.8699, r_shoulder_pitch: 0.6746, r_shoulder_roll: -1.1611, r_elbow: 1.3828, l_hip_yaw: -0.0273,
    l_hip_roll: 0.086, l_hip_pitch: 0.6531, l_knee: 0.7565, l_ankle_pitch: 0.3275, l_ankle_roll: 0.0078, r_hip_yaw: -0.0063, r_hip_roll: 0.1767, r_hip_pitch: 0.6079, r_knee: 0.5124, r_ankle_pitch: 0.1315,
    r_ankle_roll: -0.0853}
- beat: 6.5
  pose: {head_pan: -0.0521, head_tilt: -0.1731, l_shoulder_pitch: 0.4758, l_shoulder_roll: 0.8386, l_elbow: 1.8292, r_shoulder_pitch: 0.4979, r_shoulder_roll: -1.0174, r_elbow: 1.4985, l_hip_yaw: -0.039,
    l_hip_roll: 0.1407, l_hip_pitch: 0.7336, l_knee: 0.7862, l_ankle_pitch: 0.3167, l_ankle_roll: -0.0153, r_hip_yaw: -0.0148, r_hip_roll: 0.2281, r_hip_pitch: 0.6448, r_knee: 0.4748, r_ankle_pitch: 0.0987,
    r_ankle_roll: -0.1059}
- beat: 6.625
  pose: {head_pan: -0.0055, head_tilt: -0.1589, l_shoulder_pitch: 0.6697, l_shoulder_roll: 0.9278, l_elbow: 1.6833, r_shoulder_pitch: 0.2686, r_shoulder_roll: -0.8326, r_elbow: 1.7124, l_hip_yaw: -0.0773,
    l_hip_roll: 0.1501, l_hip_pitch: 0.7731, l_knee: 0.7577, l_ankle_pitch: 0.2808, l_ankle_roll: -0.0237, r_hip_yaw: -0.0505, r_hip_roll: 0.2356, r_hip_pitch: 0.6816, r_knee: 0.4701, r_ankle_pitch: 0.0897,
    r_ankle_roll: -0.1131}
- beat: 6.75
  pose: {head_pan: 0.0338, head_tilt: -0.1522, l_shoulder_pitch: 0.723, l_shoulder_roll: 0.9353, l_elbow: 1.5435, r_shoulder_pitch: 0.1004, r_shoulder_roll: -0.7955, r_elbow: 1.8414, l_hip_yaw: -0.1009,
    l_hip_roll: 0.1273, l_hip_pitch: 0.7872, l_knee: 0.7113, l_ankle_pitch: 0.2451, l_ankle_roll: -0.0175, r_hip_yaw: -0.0719, r_hip_roll: 0.2126, r_hip_pitch: 0.7166, r_knee: 0.4774, r_ankle_pitch: 0.0866,
    r_ankle_roll: -0.1075}
- beat: 6.875
  pose: {head_pan: 0.0426, head_tilt: -0.1476, l_shoulder_pitch: 0.6727, l_shoulder_roll: 0.8995, l_elbow: 1.4976, r_shoulder_pitch: 0.03, r_shoulder_roll: -0.8441, r_elbow: 1.8748, l_hip_yaw: -0.1006,
    l_hip_roll: 0.1078, l_hip_pitch: 0.7974, l_knee: 0.6887, l_ankle_pitch: 0.2284, l_ankle_roll: -0.0099, r_hip_yaw: -0.0699, r_hip_roll: 0.1935, r_hip_pitch: 0.7407, r_knee: 0.4788, r_ankle_pitch: 0.0797,
    r_ankle_roll: -0.1008}
- beat: 7
  pose: {head_pan: 0.0398, head_tilt: -0.1443, l_shoulder_pitch: 0.6192, l_shoulder_roll: 0.859, l_elbow: 1.4903, r_shoulder_pitch: 0.0173, r_shoulder_roll: -0.8929, r_elbow: 1.8719, l_hip_yaw: -0.0942,
    l_hip_roll: 0.0953, l_hip_pitch: 0.8055, l_knee: 0.6795, l_ankle_pitch: 0.2211, l_ankle_roll: -0.0043, r_hip_yaw: -0.0625, r_hip_roll: 0.1813, r_hip_pitch: 0.7559, r_knee: 0.4774, r_ankle_pitch: 0.0729,
    r_ankle_roll: -0.0959}
- beat: 7.125
  pose: {head_pan: 0.032, head_tilt: -0.141, l_shoulder_pitch: 0.5571, l_shoulder_roll: 0.8076, l_elbow: 1.4896, r_shoulder_pitch: 0.0266, r_shoulder_roll: -0.9484, r_elbow: 1.854, l_hip_yaw: -0.0843, l_hip_roll: 0.0829,
    l_hip_pitch: 0.8156, l_knee: 0.6734, l_ankle_pitch: 0.2154, l_ankle_roll: 0.0015, r_hip_yaw: -0.0516, r_hip_roll: 0.1693, r_hip_pitch: 0.7716, r_knee: 0.4741, r_ankle_pitch: 0.0642, r_ankle_roll: -0.0908}
- beat: 7.25
  pose: {head_pan: 0.0095, head_tilt: -0.1356, l_shoulder_pitch: 0.4431, l_shoulder_roll: 0.7026, l_elbow: 1.4852, r_shoulder_pitch: 0.09, r_shoulder_roll: -1.0429, r_elbow: 1.7929, l_hip_yaw: -0.061, l_hip_roll: 0.0652,
    l_hip_pitch: 0.8391, l_knee: 0.672, l_ankle_pitch: 0.2101, l_ankle_roll: 0.0107, r_hip_yaw: -0.0262, r_hip_roll: 0.152, r_hip_pitch: 0.799, r_knee: 0.4631, r_ankle_pitch: 0.045, r_ankle_roll: -0.0828}
- beat: 7.375
  pose: {head_pan: -0.0315, head_tilt: -0.1271, l_shoulder_pitch: 0.2609, l_shoulder_roll: 0.5227, l_elbow: 1.4406, r_shoulder_pitch: 0.237, r_shoulder_roll: -1.1424, r_elbow: 1.6798, l_hip_yaw: -0.0185,
    l_hip_roll: 0.0542, l_hip_pitch: 0.8903, l_knee: 0.6921, l_ankle_pitch: 0.2125, l_ankle_roll: 0.0191, r_hip_yaw: 0.0196, r_hip_roll: 0.1407, r_hip_pitch: 0.8392, r_knee: 0.4344, r_ankle_pitch: 0.0096,
    r_ankle_roll: -0.0754}
- beat: 7.5
  pose: {head_pan: -0.0454, head_tilt: -0.1019, l_shoulder_pitch: 0.0848, l_shoulder_roll: 0.3263, l_elbow: 1.4363, r_shoulder_pitch: 0.2951, r_shoulder_roll: -1.1579, r_elbow: 1.6972, l_hip_yaw: 0.0087,
    l_hip_roll: 0.0534, l_hip_pitch: 0.9476, l_knee: 0.7105, l_ankle_pitch: 0.2117, l_ankle_roll: 0.0228, r_hip_yaw: 0.0501, r_hip_roll: 0.1387, r_hip_pitch: 0.8803, r_knee: 0.4061, r_ankle_pitch: -0.0214,
    r_ankle_roll: -0.072}
- beat: 7.625
  pose: {head_pan: -0.0269, head_tilt: -0.0745, l_shoulder_pitch: 0.1156, l_shoulder_roll: 0.2311, l_elbow: 1.515, r_shoulder_pitch: 0.1641, r_shoulder_roll: -1.0568, r_elbow: 1.7656, l_hip_yaw: -0.002,
    l_hip_roll: 0.0457, l_hip_pitch: 0.9772, l_knee: 0.6893, l_ankle_pitch: 0.1891, l_ankle_roll: 0.0262, r_hip_yaw: 0.0419, r_hip_roll: 0.1301, r_hip_pitch: 0.9146, r_knee: 0.3996, r_ankle_pitch: -0.0343,
    r_ankle_roll: -0.0689}
- beat: 7.75
  pose: {head_pan: -0.0218, head_tilt: -0.0693, l_shoulder_pitch: 0.2728, l_shoulder_roll: 0.2379, l_elbow: 1.4798, r_shoulder_pitch: 0.1228, r_shoulder_roll: -0.8972, r_elbow: 1.6715, l_hip_yaw: -0.0276,
    l_hip_roll: 0.05, l_hip_pitch: 0.9766, l_knee: 0.6661, l_ankle_pitch: 0.1696, l_ankle_roll: 0.0234, r_hip_yaw: 0.0166, r_hip_roll: 0.1341, r_hip_pitch: 0.9214, r_knee: 0.4069, r_ankle_pitch: -0.0303,
    r_ankle_roll: -0.0715}
- beat: 7.875
  pose: {head_pan: -0.017, head_tilt: -0.0695, l_shoulder_pitch: 0.3869, l_shoulder_roll: 0.2868, l_elbow: 1.3956, r_shoulder_pitch: 0.1608, r_shoulder_roll: -0.7831, r_elbow: 1.5664, l_hip_yaw: -0.0445,
    l_hip_roll: 0.0506, l_hip_pitch: 0.9622, l_knee: 0.6499, l_ankle_pitch: 0.1601, l_ankle_roll: 0.0212, r_hip_yaw: -0.0011, r_hip_roll: 0.1348, r_hip_pitch: 0.9161, r_knee: 0.4185, r_ankle_pitch: -0.0212,
    r_ankle_roll: -0.0735}
- beat: 8
  pose: {head_pan: -0.0107, head_tilt: -0.0684, l_shoulder_pitch: 0.4526, l_shoulder_roll: 0.3315, l_elbow: 1.3331, r_shoulder_pitch: 0.1894, r_shoulder_roll: -0.716, r_elbow: 1.4987, l_hip_yaw: -0.0536,
    l_hip_roll: 0.0464, l_hip_pitch: 0.9494, l_knee: 0.6376, l_ankle_pitch: 0.1545, l_ankle_roll: 0.0211, r_hip_yaw: -0.0108, r_hip_roll: 0.1309, r_hip_pitch: 0.9127, r_knee: 0.4284, r_ankle_pitch: -0.0141,
    r_ankle_roll: -0.0736}
- beat: 8.125
  pose: {head_pan: -0.0025, head_tilt: -0.0657, l_shoulder_pitch: 0.5134, l_shoulder_roll: 0.3819, l_elbow: 1.2666, r_shoulder_pitch: 0.212, r_shoulder_roll: -0.6519, r_elbow: 1.43, l_hip_yaw: -0.0621,
    l_hip_roll: 0.0384, l_hip_pitch: 0.935, l_knee: 0.6227, l_ankle_pitch: 0.1483, l_ankle_roll: 0.0221, r_hip_yaw: -0.0198, r_hip_roll: 0.1231, r_hip_pitch: 0.9106, r_knee: 0.4403, r_ankle_pitch: -0.0063,
    r_ankle_roll: -0.0725}
- beat: 8.25
  pose: {head_pan: 0.0124, head_tilt: -0.0561, l_shoulder_pitch: 0.5911, l_shoulder_roll: 0.4609, l_elbow: 1.1507, r_shoulder_pitch: 0.2216, r_shoulder_roll: -0.5592, r_elbow: 1.3145, l_hip_yaw: -0.0751,
    l_hip_roll: 0.0154, l_hip_pitch: 0.9091, l_knee: 0.5912, l_ankle_pitch: 0.1357, l_ankle_roll: 0.0274, r_hip_yaw: -0.0334, r_hip_roll: 0.1005, r_hip_pitch: 0.9128, r_knee: 0.4652, r_ankle_pitch: 0.0084,
    r_ankle_roll: -0.0673}
- beat: 8.375
  pose: {head_pan: 0.0224, head_tilt: -0.0293, l_shoulder_pitch: 0.5991, l_shoulder_roll: 0.4915, l_elbow: 0.9743, r_shoulder_pitch: 0.1762, r_shoulder_roll: -0.4705, r_elbow: 1.1529, l_hip_yaw: -0.0899,
    l_hip_roll: -0.0371, l_hip_pitch: 0.8685, l_knee: 0.5363, l_ankle_pitch: 0.1168, l_ankle_roll: 0.0434, r_hip_yaw: -0.0488, r_hip_roll: 0.0481, r_hip_pitch: 0.9271, r_knee: 0.5127, r_ankle_pitch: 0.0348,
    r_ankle_roll: -0.0512}
- beat: 8.5
  pose: {head_pan: 0.0016, head_tilt: 0.0032, l_shoulder_pitch: 0.4277, l_shoulder_roll: 0.362, l_elbow: 0.8517, r_shoulder_pitch: 0.0913, r_shoulder_roll: -0.3633, r_elbow: 1.0721, l_hip_yaw: -0.0673,
    l_hip_roll: -0.0931, l_hip_pitch: 0.8217, l_knee: 0.5139, l_ankle_pitch: 0.1281, l_ankle_roll: 0.0631, r_hip_yaw: -0.0275, r_hip_roll: -0.0074, r_hip_pitch: 0.9225, r_knee: 0.5459, r_ankle_pitch: 0.0573,
    r_ankle_roll: -0.0314}
- beat: 8.625
  pose: {head_pan: -0.0061, head_tilt: 0.0143, l_shoulder_pitch: 0.2421, l_shoulder_roll: 0.2476, l_elbow: 0.9061, r_shoulder_pitch: 0.0622, r_shoulder_roll: -0.2636, r_elbow: 1.1166, l_hip_yaw: -0.012,
    l_hip_roll: -0.1067, l_hip_pitch: 0.7899, l_knee: 0.5473, l_ankle_pitch: 0.1695, l_ankle_roll: 0.0684, r_hip_yaw: 0.0259, r_hip_roll: -0.0199, r_hip_pitch: 0.8844, r_knee: 0.5318, r_ankle_pitch: 0.0572,
    r_ankle_roll: -0.0263}
- beat: 8.75
  pose: {head_pan: 0.0042, head_tilt: 0.0044, l_shoulder_pitch: 0.215, l_shoulder_roll: 0.2365, l_elbow: 0.903, r_shoulder_pitch: 0.097, r_shoulder_roll: -0.3064, r_elbow: 1.1964, l_hip_yaw: 0.0143, l_hip_roll: -0.1134,
    l_hip_pitch: 0.7539, l_knee: 0.5636, l_ankle_pitch: 0.1933, l_ankle_roll: 0.0713, r_hip_yaw: 0.0496, r_hip_roll: -0.0258, r_hip_pitch: 0.8508, r_knee: 0.5369, r_ankle_pitch: 0.0673, r_ankle_roll: -0.0231}
- beat: 8.875
  pose: {head_pan: 0.0034, head_tilt: -0.0041, l_shoulder_pitch: 0.2474, l_shoulder_roll: 0.2435, l_elbow: 0.8413, r_shoulder_pitch: 0.147, r_shoulder_roll: -0.3805, r_elbow: 1.2763, l_hip_yaw: 0.0358,
    l_hip_roll: -0.1267, l_hip_pitch: 0.7267, l_knee: 0.5695, l_ankle_pitch: 0.2068, l_ankle_roll: 0.0765, r_hip_yaw: 0.0692, r_hip_roll: -0.0392, r_hip_pitch: 0.8331, r_knee: 0.5459, r_ankle_pitch: 0.0742,
    r_ankle_roll: -0.0172}
- beat: 9
  pose: {head_pan: -0.0021, head_tilt: -0.0053, l_shoulder_pitch: 0.2654, l_shoulder_roll: 0.2479, l_elbow: 0.7949, r_shoulder_pitch: 0.1894, r_shoulder_roll: -0.4357, r_elbow: 1.3296, l_hip_yaw: 0.0534,
    l_hip_roll: -0.1383, l_hip_pitch: 0.7136, l_knee: 0.5723, l_ankle_pitch: 0.2143, l_ankle_roll: 0.0808, r_hip_yaw: 0.0857, r_hip_roll: -0.0512, r_hip_pitch: 0.8269, r_knee: 0.5496, r_ankle_pitch: 0.0752,
    r_ankle_roll: -0.0121}
- beat: 9.125
  pose: {head_pan: -0.0116, head_tilt: -0.0032, l_shoulder_pitch: 0.2763, l_shoulder_roll: 0.2527, l_elbow: 0.749, r_shoulder_pitch: 0.2402, r_shoulder_roll: -0.4961, r_elbow: 1.3814, l_hip_yaw: 0.0733,
    l_hip_roll: -0.1515, l_hip_pitch: 0.7041, l_knee: 0.5749, l_ankle_pitch: 0.2211, l_ankle_roll: 0.0858, r_hip_yaw: 0.1049, r_hip_roll: -0.0652, r_hip_pitch: 0.8244, r_knee: 0.551, r_ankle_pitch: 0.0734,
    r_ankle_roll: -0.0061}
- beat: 9.25
  pose: {head_pan: -0.038, head_tilt: 0.0071, l_shoulder_pitch: 0.2719, l_shoulder_roll: 0.2637, l_elbow: 0.6866, r_shoulder_pitch: 0.3422, r_shoulder_roll: -0.6046, r_elbow: 1.451, l_hip_yaw: 0.1089, l_hip_roll: -0.1736,
    l_hip_pitch: 0.699, l_knee: 0.5799, l_ankle_pitch: 0.2303, l_ankle_roll: 0.094, r_hip_yaw: 0.1397, r_hip_roll: -0.0891, r_hip_pitch: 0.8281, r_knee: 0.5466, r_ankle_pitch: 0.0638, r_ankle_roll: 0.0042}
- beat: 9.375
  pose: {head_pan: -0.0913, head_tilt: 0.0223, l_shoulder_pitch: 0.2278, l_shoulder_roll: 0.2884, l_elbow: 0.636, r_shoulder_pitch: 0.5145, r_shoulder_roll: -0.7619, r_elbow: 1.5161, l_hip_yaw: 0.1561,
    l_hip_roll: -0.1928, l_hip_pitch: 0.7081, l_knee: 0.5946, l_ankle_pitch: 0.2434, l_ankle_roll: 0.1014, r_hip_yaw: 0.1866, r_hip_roll: -0.1113, r_hip_pitch: 0.8372, r_knee: 0.5276, r_ankle_pitch: 0.0426,
    r_ankle_roll: 0.0146}
- beat: 9.5
  pose: {head_pan: -0.1091, head_tilt: 0.0261, l_shoulder_pitch: 0.1375, l_shoulder_roll: 0.3139, l_elbow: 0.6628, r_shoulder_pitch: 0.6421, r_shoulder_roll: -0.909, r_elbow: 1.6562, l_hip_yaw: 0.1797,
    l_hip_roll: -0.1882, l_hip_pitch: 0.6933, l_knee: 0.6093, l_ankle_pitch: 0.2608, l_ankle_roll: 0.0998, r_hip_yaw: 0.2088, r_hip_roll: -0.1074, r_hip_pitch: 0.8202, r_knee: 0.5245, r_ankle_pitch: 0.0448,
    r_ankle_roll: 0.014}
- beat: 9.625
  pose: {head_pan: -0.0814, head_tilt: 0.0184, l_shoulder_pitch: -0.0057, l_shoulder_roll: 0.3197, l_elbow: 0.8114, r_shoulder_pitch: 0.5465, r_shoulder_roll: -1.024, r_elbow: 1.8708, l_hip_yaw: 0.1765,
    l_hip_roll: -0.1767, l_hip_pitch: 0.6494, l_knee: 0.6078, l_ankle_pitch: 0.2752, l_ankle_roll: 0.095, r_hip_yaw: 0.2035, r_hip_roll: -0.0944, r_hip_pitch: 0.7862, r_knee: 0.5474, r_ankle_pitch: 0.0743,
    r_ankle_roll: 0.0084}
- beat: 9.75
  pose: {head_pan: -0.0787, head_tilt: 0.0074, l_shoulder_pitch: -0.1292, l_shoulder_roll: 0.3101, l_elbow: 0.9643, r_shoulder_pitch: 0.4026, r_shoulder_roll: -1.1073, r_elbow: 1.9944, l_hip_yaw: 0.1911,
    l_hip_roll: -0.1724, l_hip_pitch: 0.6353, l_knee: 0.6141, l_ankle_pitch: 0.2879, l_ankle_roll: 0.0927, r_hip_yaw: 0.2172, r_hip_roll: -0.0908, r_hip_pitch: 0.7737, r_knee: 0.5484, r_ankle_pitch: 0.0804,
    r_ankle_roll: 0.0071}
- beat: 9.875
  pose: {head_pan: -0.079, head_tilt: -0.0045, l_shoulder_pitch: -0.1879, l_shoulder_roll: 0.306, l_elbow: 1.0363, r_shoulder_pitch: 0.3158, r_shoulder_roll: -1.1748, r_elbow: 2.0066, l_hip_yaw: 0.2169,
    l_hip_roll: -0.1766, l_hip_pitch: 0.629, l_knee: 0.6212, l_ankle_pitch: 0.299, l_ankle_roll: 0.0935, r_hip_yaw: 0.2422, r_hip_roll: -0.0972, r_hip_pitch: 0.7704, r_knee: 0.5443, r_ankle_pitch: 0.0773,
    r_ankle_roll: 0.0102}
- beat: 10
  pose: {head_pan: -0.0764, head_tilt: -0.0123, l_shoulder_pitch: -0.2153, l_shoulder_roll: 0.3069, l_elbow: 1.0639, r_shoulder_pitch: 0.2638, r_shoulder_roll: -1.2135, r_elbow: 1.9951, l_hip_yaw: 0.2382,
    l_hip_roll: -0.183, l_hip_pitch: 0.6227, l_knee: 0.6246, l_ankle_pitch: 0.3066, l_ankle_roll: 0.095, r_hip_yaw: 0.2626, r_hip_roll: -0.1057, r_hip_pitch: 0.769, r_knee: 0.543, r_ankle_pitch: 0.0752,
    r_ankle_roll: 0.0139}
- beat: 10.125
  pose: {head_pan: -0.0716, head_tilt: -0.0191, l_shoulder_pitch: -0.2386, l_shoulder_roll: 0.3104, l_elbow: 1.0813, r_shoulder_pitch: 0.2121, r_shoulder_roll: -1.2441, r_elbow: 1.9821, l_hip_yaw: 0.2625,
    l_hip_roll: -0.192, l_hip_pitch: 0.6141, l_knee: 0.6269, l_ankle_pitch: 0.3146, l_ankle_roll: 0.097, r_hip_yaw: 0.2859, r_hip_roll: -0.1171, r_hip_pitch: 0.7678, r_knee: 0.543, r_ankle_pitch: 0.0735,
    r_ankle_roll: 0.0186}
- beat: 10.25
  pose: {head_pan: -0.0607, head_tilt: -0.0246, l_shoulder_pitch: -0.2704, l_shoulder_roll: 0.3209, l_elbow: 1.0911, r_shoulder_pitch: 0.1395, r_shoulder_roll: -1.2578, r_elbow: 1.9908, l_hip_yaw: 0.3063,
    l_hip_roll: -0.2112, l_hip_pitch: 0.5952, l_knee: 0.6272, l_ankle_pitch: 0.3275, l_ankle_roll: 0.1009, r_hip_yaw: 0.3278, r_hip_roll: -0.1414, r_hip_pitch: 0.7663, r_knee: 0.547, r_ankle_pitch: 0.0725,
    r_ankle_roll: 0.028}
- beat: 10.375
  pose: {head_pan: -0.0532, head_tilt: -0.0194, l_shoulder_pitch: -0.2958, l_shoulder_roll: 0.3431, l_elbow: 1.0888, r_shoulder_pitch: 0.1298, r_shoulder_roll: -1.1952, r_elbow: 2.1052, l_hip_yaw: 0.3616,
    l_hip_roll: -0.2369, l_hip_pitch: 0.5646, l_knee: 0.6233, l_ankle_pitch: 0.3424, l_ankle_roll: 0.105, r_hip_yaw: 0.3802, r_hip_roll: -0.1742, r_hip_pitch: 0.7627, r_knee: 0.5579, r_ankle_pitch: 0.0751,
    r_ankle_roll: 0.0398}
- beat: 10.5
  pose: {head_pan: -0.0663, head_tilt: -0.0203, l_shoulder_pitch: -0.2851, l_shoulder_roll: 0.3813, l_elbow: 1.0951, r_shoulder_pitch: 0.2747, r_shoulder_roll: -1.1351, r_elbow: 2.2554, l_hip_yaw: 0.3806,
    l_hip_roll: -0.2231, l_hip_pitch: 0.5421, l_knee: 0.6333, l_ankle_pitch: 0.3563, l_ankle_roll: 0.0983, r_hip_yaw: 0.3975, r_hip_roll: -0.1615, r_hip_pitch: 0.7426, r_knee: 0.563, r_ankle_pitch: 0.0822,
    r_ankle_roll: 0.0345}
- beat: 10.625
  pose: {head_pan: -0.0578, head_tilt: -0.0254, l_shoulder_pitch: -0.3266, l_shoulder_roll: 0.4083, l_elbow: 1.1252, r_shoulder_pitch: 0.3029, r_shoulder_roll: -1.2083, r_elbow: 2.2055, l_hip_yaw: 0.3421,
    l_hip_roll: -0.1576, l_hip_pitch: 0.5527, l_knee: 0.6676, l_ankle_pitch: 0.3684, l_ankle_roll: 0.0791, r_hip_yaw: 0.3601, r_hip_roll: -0.0885, r_hip_pitch: 0.7102, r_knee: 0.546, r_ankle_pitch: 0.0871,
    r_ankle_roll: 0.0078}
- beat: 10.75
  pose: {head_pan: -0.036, head_tilt: -0.0098, l_shoulder_pitch: -0.3789, l_shoulder_roll: 0.4105, l_elbow: 1.1398, r_shoulder_pitch: 0.2224, r_shoulder_roll: -1.1986, r_elbow: 2.1509, l_hip_yaw: 0.2562,
    l_hip_roll: -0.105, l_hip_pitch: 0.5703, l_knee: 0.6798, l_ankle_pitch: 0.36, l_ankle_roll: 0.065, r_hip_yaw: 0.2762, r_hip_roll: -0.0264, r_hip_pitch: 0.6868, r_knee: 0.5399, r_ankle_pitch: 0.1024,
    r_ankle_roll: -0.0161}
- beat: 10.875
  pose: {head_pan: -0.0255, head_tilt: -0.0013, l_shoulder_pitch: -0.3848, l_shoulder_roll: 0.4094, l_elbow: 1.1336, r_shoulder_pitch: 0.2189, r_shoulder_roll: -1.1536, r_elbow: 2.1692, l_hip_yaw: 0.18,
    l_hip_roll: -0.0778, l_hip_pitch: 0.5731, l_knee: 0.6755, l_ankle_pitch: 0.3466, l_ankle_roll: 0.0579, r_hip_yaw: 0.2009, r_hip_roll: 0.0068, r_hip_pitch: 0.6688, r_knee: 0.5483, r_ankle_pitch: 0.123,
    r_ankle_roll: -0.0293}
- beat: 11
  pose: {head_pan: -0.0215, head_tilt: -0.0002, l_shoulder_pitch: -0.3808, l_shoulder_roll: 0.4087, l_elbow: 1.1276, r_shoulder_pitch: 0.2398, r_shoulder_roll: -1.1346, r_elbow: 2.1805, l_hip_yaw: 0.1329,
    l_hip_roll: -0.0631, l_hip_pitch: 0.5716, l_knee: 0.672, l_ankle_pitch: 0.3386, l_ankle_roll: 0.054, r_hip_yaw: 0.1541, r_hip_roll: 0.0245, r_hip_pitch: 0.6561, r_knee: 0.5557, r_ankle_pitch: 0.1375,
    r_ankle_roll: -0.0361}
- beat: 11.125
  pose: {head_pan: -0.0188, head_tilt: -0.0023, l_shoulder_pitch: -0.3765, l_shoulder_roll: 0.4071, l_elbow: 1.1222, r_shoulder_pitch: 0.2685, r_shoulder_roll: -1.1271, r_elbow: 2.181, l_hip_yaw: 0.088,
    l_hip_roll: -0.0488, l_hip_pitch: 0.5685, l_knee: 0.6696, l_ankle_pitch: 0.3321, l_ankle_roll: 0.0502, r_hip_yaw: 0.109, r_hip_roll: 0.0411, r_hip_pitch: 0.6419, r_knee: 0.5633, r_ankle_pitch: 0.1522,
    r_ankle_roll: -0.0421}
- beat: 11.25
  pose: {head_pan: -0.0161, head_tilt: -0.0108, l_shoulder_pitch: -0.3828, l_shoulder_roll: 0.3991, l_elbow: 1.1191, r_shoulder_pitch: 0.3009, r_shoulder_roll: -1.1389, r_elbow: 2.1419, l_hip_yaw: 0.0268,
    l_hip_roll: -0.0243, l_hip_pitch: 0.5618, l_knee: 0.6725, l_ankle_pitch: 0.328, l_ankle_roll: 0.0434, r_hip_yaw: 0.0472, r_hip_roll: 0.0679, r_hip_pitch: 0.6156, r_knee: 0.5713, r_ankle_pitch: 0.1734,
    r_ankle_roll: -0.051}
- beat: 11.375
  pose: {head_pan: -0.0137, head_tilt: -0.013, l_shoulder_pitch: -0.4238, l_shoulder_roll: 0.3759, l_elbow: 1.1208, r_shoulder_pitch: 0.2663, r_shoulder_roll: -1.1241, r_elbow: 2.0683, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0189, l_hip_pitch: 0.5582, l_knee: 0.6951, l_ankle_pitch: 0.3369, l_ankle_roll: 0.0301, r_hip_yaw: -0.0115, r_hip_roll: 0.1116, r_hip_pitch: 0.5765, r_knee: 0.5671, r_ankle_pitch: 0.1917,
    r_ankle_roll: -0.0645}
- beat: 11.5
  pose: {head_pan: -0.0209, head_tilt: 0.0152, l_shoulder_pitch: -0.4214, l_shoulder_roll: 0.375, l_elbow: 1.116, r_shoulder_pitch: 0.2107, r_shoulder_roll: -1.0097, r_elbow: 2.0937, l_hip_yaw: -0.0713,
    l_hip_roll: 0.0911, l_hip_pitch: 0.5774, l_knee: 0.7487, l_ankle_pitch: 0.3601, l_ankle_roll: 0.0045, r_hip_yaw: -0.0538, r_hip_roll: 0.1811, r_hip_pitch: 0.5373, r_knee: 0.5404, r_ankle_pitch: 0.1941,
    r_ankle_roll: -0.0872}
- beat: 11.625
  pose: {head_pan: -0.0239, head_tilt: 0.0287, l_shoulder_pitch: -0.3687, l_shoulder_roll: 0.4026, l_elbow: 1.145, r_shoulder_pitch: 0.1065, r_shoulder_roll: -0.9563, r_elbow: 2.0307, l_hip_yaw: -0.0555,
    l_hip_roll: 0.1461, l_hip_pitch: 0.6231, l_knee: 0.801, l_ankle_pitch: 0.3798, l_ankle_roll: -0.0153, r_hip_yaw: -0.0371, r_hip_roll: 0.2332, r_hip_pitch: 0.5389, r_knee: 0.5017, r_ankle_pitch: 0.1681,
    r_ankle_roll: -0.1043}
- beat: 11.75
  pose: {head_pan: -0.0154, head_tilt: 0.0358, l_shoulder_pitch: -0.3696, l_shoulder_roll: 0.3862, l_elbow: 1.18, r_shoulder_pitch: -0.02, r_shoulder_roll: -0.8893, r_elbow: 1.9534, l_hip_yaw: 0.0448, l_hip_roll: 0.1191,
    l_hip_pitch: 0.6679, l_knee: 0.8076, l_ankle_pitch: 0.3826, l_ankle_roll: -0.0064, r_hip_yaw: 0.0668, r_hip_roll: 0.2057, r_hip_pitch: 0.6, r_knee: 0.4727, r_ankle_pitch: 0.1189, r_ankle_roll: -0.0957}
- beat: 11.875
  pose: {head_pan: -0.013, head_tilt: 0.0448, l_shoulder_pitch: -0.3686, l_shoulder_roll: 0.3818, l_elbow: 1.1931, r_shoulder_pitch: -0.058, r_shoulder_roll: -0.8471, r_elbow: 1.9416, l_hip_yaw: 0.1125,
    l_hip_roll: 0.0791, l_hip_pitch: 0.6946, l_knee: 0.7983, l_ankle_pitch: 0.3769, l_ankle_roll: 0.0065, r_hip_yaw: 0.1369, r_hip_roll: 0.1651, r_hip_pitch: 0.6502, r_knee: 0.4615, r_ankle_pitch: 0.0873,
    r_ankle_roll: -0.0829}
- beat: 12
  pose: {head_pan: -0.013, head_tilt: 0.0509, l_shoulder_pitch: -0.3624, l_shoulder_roll: 0.3855, l_elbow: 1.1977, r_shoulder_pitch: -0.0674, r_shoulder_roll: -0.8365, r_elbow: 1.9325, l_hip_yaw: 0.1422,
    l_hip_roll: 0.0556, l_hip_pitch: 0.7111, l_knee: 0.7913, l_ankle_pitch: 0.3709, l_ankle_roll: 0.0141, r_hip_yaw: 0.1681, r_hip_roll: 0.1411, r_hip_pitch: 0.6788, r_knee: 0.4567, r_ankle_pitch: 0.071,
    r_ankle_roll: -0.0752}
- beat: 12.125
  pose: {head_pan: -0.0134, head_tilt: 0.0572, l_shoulder_pitch: -0.3534, l_shoulder_roll: 0.3921, l_elbow: 1.2007, r_shoulder_pitch: -0.0755, r_shoulder_roll: -0.8367, r_elbow: 1.9136, l_hip_yaw: 0.1627,
    l_hip_roll: 0.0357, l_hip_pitch: 0.7292, l_knee: 0.785, l_ankle_pitch: 0.3636, l_ankle_roll: 0.0207, r_hip_yaw: 0.1899, r_hip_roll: 0.1207, r_hip_pitch: 0.7053, r_knee: 0.4521, r_ankle_pitch: 0.0566,
    r_ankle_roll: -0.0686}
- beat: 12.25
  pose: {head_pan: -0.0144, head_tilt: 0.0672, l_shoulder_pitch: -0.3392, l_shoulder_roll: 0.4027, l_elbow: 1.2023, r_shoulder_pitch: -0.1124, r_shoulder_roll: -0.8464, r_elbow: 1.8502, l_hip_yaw: 0.1751,
    l_hip_roll: 0.0205, l_hip_pitch: 0.7667, l_knee: 0.7825, l_ankle_pitch: 0.3516, l_ankle_roll: 0.0259, r_hip_yaw: 0.2046, r_hip_roll: 0.1046, r_hip_pitch: 0.7424, r_knee: 0.4411, r_ankle_pitch: 0.0363,
    r_ankle_roll: -0.0633}
- beat: 12.375
  pose: {head_pan: -0.0148, head_tilt: 0.0789, l_shoulder_pitch: -0.3212, l_shoulder_roll: 0.4162, l_elbow: 1.1927, r_shoulder_pitch: -0.2116, r_shoulder_roll: -0.8144, r_elbow: 1.7532, l_hip_yaw: 0.1562,
    l_hip_roll: 0.0451, l_hip_pitch: 0.8362, l_knee: 0.7982, l_ankle_pitch: 0.3369, l_ankle_roll: 0.0177, r_hip_yaw: 0.1893, r_hip_roll: 0.1283, r_hip_pitch: 0.7815, r_knee: 0.418, r_ankle_pitch: 0.0144,
    r_ankle_roll: -0.0718}
- beat: 12.5
  pose: {head_pan: -0.0057, head_tilt: 0.089, l_shoulder_pitch: -0.2239, l_shoulder_roll: 0.432, l_elbow: 1.1525, r_shoulder_pitch: -0.1985, r_shoulder_roll: -0.779, r_elbow: 1.7558, l_hip_yaw: 0.0594,
    l_hip_roll: 0.1031, l_hip_pitch: 0.908, l_knee: 0.7796, l_ankle_pitch: 0.2866, l_ankle_roll: -0.0017, r_hip_yaw: 0.0966, r_hip_roll: 0.1859, r_hip_pitch: 0.8182, r_knee: 0.4071, r_ankle_pitch: 0.0094,
    r_ankle_roll: -0.0923}
- beat: 12.625
  pose: {head_pan: 0.0021, head_tilt: 0.1001, l_shoulder_pitch: -0.0523, l_shoulder_roll: 0.3886, l_elbow: 1.0987, r_shoulder_pitch: -0.005, r_shoulder_roll: -0.8716, r_elbow: 1.6741, l_hip_yaw: -0.0612,
    l_hip_roll: 0.1294, l_hip_pitch: 0.9486, l_knee: 0.6983, l_ankle_pitch: 0.2012, l_ankle_roll: -0.0084, r_hip_yaw: -0.0209, r_hip_roll: 0.2107, r_hip_pitch: 0.862, r_knee: 0.4155, r_ankle_pitch: 0.0118,
    r_ankle_roll: -0.0989}
- beat: 12.75
  pose: {head_pan: -0.0064, head_tilt: 0.0948, l_shoulder_pitch: 0.0246, l_shoulder_roll: 0.3232, l_elbow: 1.0634, r_shoulder_pitch: 0.1359, r_shoulder_roll: -0.8945, r_elbow: 1.5059, l_hip_yaw: -0.1077,
    l_hip_roll: 0.1388, l_hip_pitch: 0.9534, l_knee: 0.664, l_ankle_pitch: 0.1693, l_ankle_roll: -0.0101, r_hip_yaw: -0.0673, r_hip_roll: 0.2186, r_hip_pitch: 0.8722, r_knee: 0.423, r_ankle_pitch: 0.0167,
    r_ankle_roll: -0.0993}
- beat: 12.875
  pose: {head_pan: -0.0061, head_tilt: 0.0898, l_shoulder_pitch: 0.0435, l_shoulder_roll: 0.2834, l_elbow: 1.0398, r_shoulder_pitch: 0.1624, r_shoulder_roll: -0.847, r_elbow: 1.3934, l_hip_yaw: -0.1287,
    l_hip_roll: 0.1264, l_hip_pitch: 0.9346, l_knee: 0.6387, l_ankle_pitch: 0.157, l_ankle_roll: -0.0053, r_hip_yaw: -0.0889, r_hip_roll: 0.2062, r_hip_pitch: 0.871, r_knee: 0.4411, r_ankle_pitch: 0.0297,
    r_ankle_roll: -0.0942}
- beat: 13
  pose: {head_pan: -0.0037, head_tilt: 0.0875, l_shoulder_pitch: 0.0507, l_shoulder_roll: 0.2622, l_elbow: 1.0275, r_shoulder_pitch: 0.15, r_shoulder_roll: -0.8001, r_elbow: 1.3298, l_hip_yaw: -0.1418,
    l_hip_roll: 0.1107, l_hip_pitch: 0.916, l_knee: 0.6175, l_ankle_pitch: 0.1489, l_ankle_roll: 0.0002, r_hip_yaw: -0.1026, r_hip_roll: 0.1908, r_hip_pitch: 0.8701, r_knee: 0.4584, r_ankle_pitch: 0.0417,
    r_ankle_roll: -0.0887}
- beat: 13.125
  pose: {head_pan: -0.0017, head_tilt: 0.0854, l_shoulder_pitch: 0.0558, l_shoulder_roll: 0.2437, l_elbow: 1.0201, r_shoulder_pitch: 0.1199, r_shoulder_roll: -0.743, r_elbow: 1.27, l_hip_yaw: -0.1547, l_hip_roll: 0.0899,
    l_hip_pitch: 0.8936, l_knee: 0.593, l_ankle_pitch: 0.1405, l_ankle_roll: 0.0073, r_hip_yaw: -0.1161, r_hip_roll: 0.1704, r_hip_pitch: 0.8699, r_knee: 0.4796, r_ankle_pitch: 0.0559, r_ankle_roll: -0.0818}
- beat: 13.25
  pose: {head_pan: -0.0071, head_tilt: 0.081, l_shoulder_pitch: 0.0571, l_shoulder_roll: 0.227, l_elbow: 1.0384, r_shoulder_pitch: 0.0437, r_shoulder_roll: -0.6348, r_elbow: 1.1899, l_hip_yaw: -0.1698,
    l_hip_roll: 0.0496, l_hip_pitch: 0.8568, l_knee: 0.5532, l_ankle_pitch: 0.1284, l_ankle_roll: 0.0205, r_hip_yaw: -0.1319, r_hip_roll: 0.131, r_hip_pitch: 0.873, r_knee: 0.5164, r_ankle_pitch: 0.079,
    r_ankle_roll: -0.0691}
- beat: 13.375
  pose: {head_pan: -0.0352, head_tilt: 0.0727, l_shoulder_pitch: 0.0436, l_shoulder_roll: 0.2652, l_elbow: 1.1519, r_shoulder_pitch: -0.0868, r_shoulder_roll: -0.489, r_elbow: 1.1568, l_hip_yaw: -0.1643,
    l_hip_roll: -0.0045, l_hip_pitch: 0.8241, l_knee: 0.5156, l_ankle_pitch: 0.1206, l_ankle_roll: 0.037, r_hip_yaw: -0.1263, r_hip_roll: 0.0783, r_hip_pitch: 0.886, r_knee: 0.5516, r_ankle_pitch: 0.096,
    r_ankle_roll: -0.054}
- beat: 13.5
  pose: {head_pan: -0.0491, head_tilt: 0.0616, l_shoulder_pitch: -0.0127, l_shoulder_roll: 0.4406, l_elbow: 1.3315, r_shoulder_pitch: -0.2488, r_shoulder_roll: -0.4867, r_elbow: 1.2504, l_hip_yaw: -0.1036,
    l_hip_roll: -0.0706, l_hip_pitch: 0.8021, l_knee: 0.5057, l_ankle_pitch: 0.1337, l_ankle_roll: 0.0572, r_hip_yaw: -0.0648, r_hip_roll: 0.0139, r_hip_pitch: 0.9012, r_knee: 0.5624, r_ankle_pitch: 0.0902,
    r_ankle_roll: -0.0358}
- beat: 13.625
  pose: {head_pan: -0.0256, head_tilt: 0.0388, l_shoulder_pitch: -0.0783, l_shoulder_roll: 0.6659, l_elbow: 1.3345, r_shoulder_pitch: -0.3661, r_shoulder_roll: -0.6261, r_elbow: 1.2944, l_hip_yaw: -0.0081,
    l_hip_roll: -0.16, l_hip_pitch: 0.7342, l_knee: 0.5077, l_ankle_pitch: 0.1721, l_ankle_roll: 0.0848, r_hip_yaw: 0.0277, r_hip_roll: -0.0753, r_hip_pitch: 0.8873, r_knee: 0.5936, r_ankle_pitch: 0.1009,
    r_ankle_roll: -0.0071}
- beat: 13.75
  pose: {head_pan: -0.0287, head_tilt: 0.0112, l_shoulder_pitch: -0.0777, l_shoulder_roll: 0.8081, l_elbow: 1.2063, r_shoulder_pitch: -0.3652, r_shoulder_roll: -0.6264, r_elbow: 1.2871, l_hip_yaw: 0.084,
    l_hip_roll: -0.2123, l_hip_pitch: 0.6564, l_knee: 0.525, l_ankle_pitch: 0.2189, l_ankle_roll: 0.0978, r_hip_yaw: 0.1146, r_hip_roll: -0.1296, r_hip_pitch: 0.8479, r_knee: 0.6211, r_ankle_pitch: 0.1185,
    r_ankle_roll: 0.0097}
- beat: 13.875
  pose: {head_pan: -0.0435, head_tilt: -0.0015, l_shoulder_pitch: -0.0964, l_shoulder_roll: 0.8344, l_elbow: 1.1532, r_shoulder_pitch: -0.3396, r_shoulder_roll: -0.5553, r_elbow: 1.276, l_hip_yaw: 0.1283,
    l_hip_roll: -0.2243, l_hip_pitch: 0.6084, l_knee: 0.5371, l_ankle_pitch: 0.2465, l_ankle_roll: 0.0989, r_hip_yaw: 0.1555, r_hip_roll: -0.1425, r_hip_pitch: 0.8145, r_knee: 0.6339, r_ankle_pitch: 0.1324,
    r_ankle_roll: 0.0128}
- beat: 14
  pose: {head_pan: -0.0506, head_tilt: -0.0057, l_shoulder_pitch: -0.1169, l_shoulder_roll: 0.8228, l_elbow: 1.1494, r_shoulder_pitch: -0.3239, r_shoulder_roll: -0.4991, r_elbow: 1.2654, l_hip_yaw: 0.1422,
    l_hip_roll: -0.2249, l_hip_pitch: 0.5823, l_knee: 0.5421, l_ankle_pitch: 0.2593, l_ankle_roll: 0.0979, r_hip_yaw: 0.1678, r_hip_roll: -0.1431, r_hip_pitch: 0.7939, r_knee: 0.6422, r_ankle_pitch: 0.1433,
    r_ankle_roll: 0.0122}
- beat: 14.125
  pose: {head_pan: -0.0537, head_tilt: -0.0069, l_shoulder_pitch: -0.1411, l_shoulder_roll: 0.7949, l_elbow: 1.1684, r_shoulder_pitch: -0.3088, r_shoulder_roll: -0.438, r_elbow: 1.2512, l_hip_yaw: 0.1457,
    l_hip_roll: -0.2218, l_hip_pitch: 0.5592, l_knee: 0.5452, l_ankle_pitch: 0.2688, l_ankle_roll: 0.0961, r_hip_yaw: 0.1698, r_hip_roll: -0.1394, r_hip_pitch: 0.7741, r_knee: 0.6517, r_ankle_pitch: 0.1561,
    r_ankle_roll: 0.0103}
- beat: 14.25
  pose: {head_pan: -0.0443, head_tilt: -0.0028, l_shoulder_pitch: -0.1728, l_shoulder_roll: 0.7406, l_elbow: 1.2452, r_shoulder_pitch: -0.2829, r_shoulder_roll: -0.3429, r_elbow: 1.2268, l_hip_yaw: 0.1268,
    l_hip_roll: -0.2106, l_hip_pitch: 0.5339, l_knee: 0.5465, l_ankle_pitch: 0.2749, l_ankle_roll: 0.0922, r_hip_yaw: 0.1496, r_hip_roll: -0.1261, r_hip_pitch: 0.7481, r_knee: 0.6676, r_ankle_pitch: 0.178,
    r_ankle_roll: 0.0048}
- beat: 14.375
  pose: {head_pan: -0.0069, head_tilt: 0.0007, l_shoulder_pitch: -0.1521, l_shoulder_roll: 0.7438, l_elbow: 1.3688, r_shoulder_pitch: -0.2377, r_shoulder_roll: -0.28, r_elbow: 1.2492, l_hip_yaw: 0.0665,
    l_hip_roll: -0.1848, l_hip_pitch: 0.5297, l_knee: 0.5461, l_ankle_pitch: 0.2666, l_ankle_roll: 0.0844, r_hip_yaw: 0.089, r_hip_roll: -0.0969, r_hip_pitch: 0.7275, r_knee: 0.6796, r_ankle_pitch: 0.1991,
    r_ankle_roll: -0.0063}
- beat: 14.5
  pose: {head_pan: 0.0433, head_tilt: -0.0223, l_shoulder_pitch: 0.0123, l_shoulder_roll: 0.9096, l_elbow: 1.3672, r_shoulder_pitch: -0.1377, r_shoulder_roll: -0.4101, r_elbow: 1.3865, l_hip_yaw: -0.027,
    l_hip_roll: -0.1531, l_hip_pitch: 0.5699, l_knee: 0.5363, l_ankle_pitch: 0.2308, l_ankle_roll: 0.0754, r_hip_yaw: -0.0027, r_hip_roll: -0.0633, r_hip_pitch: 0.7397, r_knee: 0.6796, r_ankle_pitch: 0.2016,
    r_ankle_roll: -0.0177}
- beat: 14.625
  pose: {head_pan: 0.0607, head_tilt: -0.0512, l_shoulder_pitch: 0.1345, l_shoulder_roll: 1.0368, l_elbow: 1.3549, r_shoulder_pitch: -0.089, r_shoulder_roll: -0.6152, r_elbow: 1.3935, l_hip_yaw: -0.118,
    l_hip_roll: -0.1133, l_hip_pitch: 0.6302, l_knee: 0.5221, l_ankle_pitch: 0.1878, l_ankle_roll: 0.0639, r_hip_yaw: -0.0911, r_hip_roll: -0.0251, r_hip_pitch: 0.7699, r_knee: 0.669, r_ankle_pitch: 0.1933,
    r_ankle_roll: -0.0282}
- beat: 14.75
  pose: {head_pan: 0.0651, head_tilt: -0.0675, l_shoulder_pitch: 0.0618, l_shoulder_roll: 1.0674, l_elbow: 1.4471, r_shoulder_pitch: -0.1922, r_shoulder_roll: -0.6843, r_elbow: 1.3081, l_hip_yaw: -0.1855,
    l_hip_roll: -0.0527, l_hip_pitch: 0.6673, l_knee: 0.5286, l_ankle_pitch: 0.1725, l_ankle_roll: 0.0447, r_hip_yaw: -0.1581, r_hip_roll: 0.0324, r_hip_pitch: 0.7642, r_knee: 0.6445, r_ankle_pitch: 0.1912,
    r_ankle_roll: -0.0447}
- beat: 14.875
  pose: {head_pan: 0.0709, head_tilt: -0.0823, l_shoulder_pitch: -0.0169, l_shoulder_roll: 1.1096, l_elbow: 1.4707, r_shoulder_pitch: -0.2739, r_shoulder_roll: -0.6601, r_elbow: 1.2877, l_hip_yaw: -0.2283,
    l_hip_roll: -0.0145, l_hip_pitch: 0.6765, l_knee: 0.5352, l_ankle_pitch: 0.1699, l_ankle_roll: 0.0308, r_hip_yaw: -0.2018, r_hip_roll: 0.0677, r_hip_pitch: 0.748, r_knee: 0.6352, r_ankle_pitch: 0.199,
    r_ankle_roll: -0.0556}
- beat: 15
  pose: {head_pan: 0.0737, head_tilt: -0.0922, l_shoulder_pitch: -0.0549, l_shoulder_roll: 1.1414, l_elbow: 1.4671, r_shoulder_pitch: -0.3107, r_shoulder_roll: -0.6386, r_elbow: 1.2887, l_hip_yaw: -0.2532,
    l_hip_roll: 0.0037, l_hip_pitch: 0.6769, l_knee: 0.5382, l_ankle_pitch: 0.1693, l_ankle_roll: 0.0236, r_hip_yaw: -0.2275, r_hip_roll: 0.0841, r_hip_pitch: 0.7366, r_knee: 0.6342, r_ankle_pitch: 0.2066,
    r_ankle_roll: -0.0607}
- beat: 15.125
  pose: {head_pan: 0.0753, head_tilt: -0.1018, l_shoulder_pitch: -0.081, l_shoulder_roll: 1.1712, l_elbow: 1.4569, r_shoulder_pitch: -0.3336, r_shoulder_roll: -0.621, r_elbow: 1.2958, l_hip_yaw: -0.2765,
    l_hip_roll: 0.0175, l_hip_pitch: 0.6738, l_knee: 0.5404, l_ankle_pitch: 0.1693, l_ankle_roll: 0.0179, r_hip_yaw: -0.2518, r_hip_roll: 0.0959, r_hip_pitch: 0.7245, r_knee: 0.6362, r_ankle_pitch: 0.2157,
    r_ankle_roll: -0.0643}
- beat: 15.25
  pose: {head_pan: 0.0733, head_tilt: -0.1132, l_shoulder_pitch: -0.0889, l_shoulder_roll: 1.1866, l_elbow: 1.4643, r_shoulder_pitch: -0.3301, r_shoulder_roll: -0.6206, r_elbow: 1.3085, l_hip_yaw: -0.306,
    l_hip_roll: 0.0277, l_hip_pitch: 0.6601, l_knee: 0.5446, l_ankle_pitch: 0.1726, l_ankle_roll: 0.0134, r_hip_yaw: -0.2833, r_hip_roll: 0.1037, r_hip_pitch: 0.7017, r_knee: 0.6439, r_ankle_pitch: 0.2318,
    r_ankle_roll: -0.066}
- beat: 15.375
  pose: {head_pan: 0.0653, head_tilt: -0.1178, l_shoulder_pitch: -0.0656, l_shoulder_roll: 1.1545, l_elbow: 1.5638, r_shoulder_pitch: -0.273, r_shoulder_roll: -0.65, r_elbow: 1.3204, l_hip_yaw: -0.329,
    l_hip_roll: 0.0273, l_hip_pitch: 0.6323, l_knee: 0.555, l_ankle_pitch: 0.1841, l_ankle_roll: 0.0136, r_hip_yaw: -0.309, r_hip_roll: 0.1017, r_hip_pitch: 0.6656, r_knee: 0.6545, r_ankle_pitch: 0.2515,
    r_ankle_roll: -0.0635}
- beat: 15.5
  pose: {head_pan: 0.0639, head_tilt: -0.1131, l_shoulder_pitch: -0.0793, l_shoulder_roll: 1.1876, l_elbow: 1.6566, r_shoulder_pitch: -0.2242, r_shoulder_roll: -0.6514, r_elbow: 1.3428, l_hip_yaw: -0.3371,
    l_hip_roll: 0.0052, l_hip_pitch: 0.626, l_knee: 0.5406, l_ankle_pitch: 0.1755, l_ankle_roll: 0.0209, r_hip_yaw: -0.3173, r_hip_roll: 0.079, r_hip_pitch: 0.6775, r_knee: 0.677, r_ankle_pitch: 0.2612,
    r_ankle_roll: -0.0555}
- beat: 15.625
  pose: {head_pan: 0.058, head_tilt: -0.1018, l_shoulder_pitch: -0.1185, l_shoulder_roll: 1.2322, l_elbow: 1.565, r_shoulder_pitch: -0.2137, r_shoulder_roll: -0.6537, r_elbow: 1.3469, l_hip_yaw: -0.323,
    l_hip_roll: -0.0455, l_hip_pitch: 0.6593, l_knee: 0.4892, l_ankle_pitch: 0.1352, l_ankle_roll: 0.038, r_hip_yaw: -0.2993, r_hip_roll: 0.0294, r_hip_pitch: 0.7679, r_knee: 0.716, r_ankle_pitch: 0.2532,
    r_ankle_roll: -0.0406}
- beat: 15.75
  pose: {head_pan: 0.0405, head_tilt: -0.0846, l_shoulder_pitch: -0.0468, l_shoulder_roll: 1.186, l_elbow: 1.5581, r_shoulder_pitch: -0.1965, r_shoulder_roll: -0.6308, r_elbow: 1.3274, l_hip_yaw: -0.2931,
    l_hip_roll: -0.0565, l_hip_pitch: 0.6971, l_knee: 0.4723, l_ankle_pitch: 0.116, l_ankle_roll: 0.0428, r_hip_yaw: -0.2656, r_hip_roll: 0.0207, r_hip_pitch: 0.8238, r_knee: 0.7099, r_ankle_pitch: 0.2264,
    r_ankle_roll: -0.0392}
- beat: 15.875
  pose: {head_pan: 0.0383, head_tilt: -0.0764, l_shoulder_pitch: 0.0104, l_shoulder_roll: 1.1807, l_elbow: 1.6018, r_shoulder_pitch: -0.1984, r_shoulder_roll: -0.5914, r_elbow: 1.3168, l_hip_yaw: -0.2778,
    l_hip_roll: -0.0532, l_hip_pitch: 0.7173, l_knee: 0.4689, l_ankle_pitch: 0.1091, l_ankle_roll: 0.042, r_hip_yaw: -0.2485, r_hip_roll: 0.025, r_hip_pitch: 0.8451, r_knee: 0.6977, r_ankle_pitch: 0.2097,
    r_ankle_roll: -0.0416}
- beat: 16
  pose: {head_pan: 0.041, head_tilt: -0.0733, l_shoulder_pitch: 0.0319, l_shoulder_roll: 1.1895, l_elbow: 1.6253, r_shoulder_pitch: -0.205, r_shoulder_roll: -0.5654, r_elbow: 1.3128, l_hip_yaw: -0.272,
    l_hip_roll: -0.0516, l_hip_pitch: 0.7266, l_knee: 0.4667, l_ankle_pitch: 0.1056, l_ankle_roll: 0.0414, r_hip_yaw: -0.2419, r_hip_roll: 0.027, r_hip_pitch: 0.855, r_knee: 0.6926, r_ankle_pitch: 0.2026,
    r_ankle_roll: -0.0428}
