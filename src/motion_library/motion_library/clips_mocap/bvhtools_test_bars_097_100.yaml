# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_097_100
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 97-100, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0263, head_tilt: -0.1735, l_shoulder_pitch: 0.731, l_shoulder_roll: 0.2018, l_elbow: 1.6642, r_shoulder_pitch: 1.4132, r_shoulder_roll: 0.2, r_elbow: 0.943, l_hip_yaw: -0.2612, l_hip_roll: 0.0407,
    l_hip_pitch: 0.4908, l_knee: 0.6966, l_ankle_pitch: 0.2152, l_ankle_roll: -0.0334, r_hip_yaw: -0.2614, r_hip_roll: 0.02, r_hip_pitch: 0.2176, r_knee: 0.6881, r_ankle_pitch: 0.4797, r_ankle_roll: -0.0127}
- beat: 0.125
  pose: {head_pan: -0.0279, head_tilt: -0.1754, l_shoulder_pitch: 0.724, l_shoulder_roll: 0.2075, l_elbow: 1.6718, r_shoulder_pitch: 1.4131, r_shoulder_roll: 0.2, r_elbow: 0.9413, l_hip_yaw: -0.2707, l_hip_roll: 0.0418,
    l_hip_pitch: 0.4906, l_knee: 0.6984, l_ankle_pitch: 0.2156, l_ankle_roll: -0.0343, r_hip_yaw: -0.2708, r_hip_roll: 0.0202, r_hip_pitch: 0.2129, r_knee: 0.6873, r_ankle_pitch: 0.4821, r_ankle_roll: -0.0127}
- beat: 0.25
  pose: {head_pan: -0.0306, head_tilt: -0.1776, l_shoulder_pitch: 0.718, l_shoulder_roll: 0.2108, l_elbow: 1.6786, r_shoulder_pitch: 1.4143, r_shoulder_roll: 0.2, r_elbow: 0.9381, l_hip_yaw: -0.278, l_hip_roll: 0.0441,
    l_hip_pitch: 0.4903, l_knee: 0.7014, l_ankle_pitch: 0.217, l_ankle_roll: -0.0355, r_hip_yaw: -0.2781, r_hip_roll: 0.0217, r_hip_pitch: 0.2078, r_knee: 0.6857, r_ankle_pitch: 0.4838, r_ankle_roll: -0.0132}
- beat: 0.375
  pose: {head_pan: -0.0343, head_tilt: -0.1801, l_shoulder_pitch: 0.7104, l_shoulder_roll: 0.2132, l_elbow: 1.6861, r_shoulder_pitch: 1.4162, r_shoulder_roll: 0.2, r_elbow: 0.9338, l_hip_yaw: -0.2829, l_hip_roll: 0.0473,
    l_hip_pitch: 0.4895, l_knee: 0.7056, l_ankle_pitch: 0.2196, l_ankle_roll: -0.0369, r_hip_yaw: -0.283, r_hip_roll: 0.0244, r_hip_pitch: 0.202, r_knee: 0.6834, r_ankle_pitch: 0.4849, r_ankle_roll: -0.0141}
- beat: 0.5
  pose: {head_pan: -0.0392, head_tilt: -0.1827, l_shoulder_pitch: 0.698, l_shoulder_roll: 0.2167, l_elbow: 1.6975, r_shoulder_pitch: 1.4186, r_shoulder_roll: 0.2, r_elbow: 0.9295, l_hip_yaw: -0.2841, l_hip_roll: 0.0513,
    l_hip_pitch: 0.4884, l_knee: 0.7108, l_ankle_pitch: 0.2234, l_ankle_roll: -0.0384, r_hip_yaw: -0.2841, r_hip_roll: 0.0283, r_hip_pitch: 0.1963, r_knee: 0.6804, r_ankle_pitch: 0.485, r_ankle_roll: -0.0154}
- beat: 0.625
  pose: {head_pan: -0.0451, head_tilt: -0.1854, l_shoulder_pitch: 0.6821, l_shoulder_roll: 0.2208, l_elbow: 1.7122, r_shoulder_pitch: 1.4212, r_shoulder_roll: 0.2, r_elbow: 0.9265, l_hip_yaw: -0.2827, l_hip_roll: 0.0554,
    l_hip_pitch: 0.4875, l_knee: 0.7156, l_ankle_pitch: 0.2272, l_ankle_roll: -0.0398, r_hip_yaw: -0.2827, r_hip_roll: 0.0325, r_hip_pitch: 0.192, r_knee: 0.6774, r_ankle_pitch: 0.4844, r_ankle_roll: -0.0168}
- beat: 0.75
  pose: {head_pan: -0.0519, head_tilt: -0.1883, l_shoulder_pitch: 0.6662, l_shoulder_roll: 0.2244, l_elbow: 1.7278, r_shoulder_pitch: 1.4228, r_shoulder_roll: 0.2, r_elbow: 0.9253, l_hip_yaw: -0.2799, l_hip_roll: 0.0586,
    l_hip_pitch: 0.4871, l_knee: 0.719, l_ankle_pitch: 0.2299, l_ankle_roll: -0.0407, r_hip_yaw: -0.2798, r_hip_roll: 0.036, r_hip_pitch: 0.1899, r_knee: 0.6752, r_ankle_pitch: 0.4834, r_ankle_roll: -0.018}
- beat: 0.875
  pose: {head_pan: -0.0589, head_tilt: -0.1913, l_shoulder_pitch: 0.6528, l_shoulder_roll: 0.2281, l_elbow: 1.7411, r_shoulder_pitch: 1.4232, r_shoulder_roll: 0.2, r_elbow: 0.9248, l_hip_yaw: -0.277, l_hip_roll: 0.0608,
    l_hip_pitch: 0.4873, l_knee: 0.7207, l_ankle_pitch: 0.2315, l_ankle_roll: -0.0413, r_hip_yaw: -0.277, r_hip_roll: 0.0384, r_hip_pitch: 0.1894, r_knee: 0.6738, r_ankle_pitch: 0.4824, r_ankle_roll: -0.0189}
- beat: 1
  pose: {head_pan: -0.065, head_tilt: -0.1938, l_shoulder_pitch: 0.6432, l_shoulder_roll: 0.2322, l_elbow: 1.7502, r_shoulder_pitch: 1.4228, r_shoulder_roll: 0.2, r_elbow: 0.9237, l_hip_yaw: -0.2744, l_hip_roll: 0.0616,
    l_hip_pitch: 0.4879, l_knee: 0.7207, l_ankle_pitch: 0.2316, l_ankle_roll: -0.0414, r_hip_yaw: -0.2743, r_hip_roll: 0.0394, r_hip_pitch: 0.1908, r_knee: 0.6733, r_ankle_pitch: 0.4814, r_ankle_roll: -0.0193}
- beat: 1.125
  pose: {head_pan: -0.0697, head_tilt: -0.1952, l_shoulder_pitch: 0.6369, l_shoulder_roll: 0.2354, l_elbow: 1.7554, r_shoulder_pitch: 1.4224, r_shoulder_roll: 0.2, r_elbow: 0.9222, l_hip_yaw: -0.2714, l_hip_roll: 0.0615,
    l_hip_pitch: 0.4889, l_knee: 0.7192, l_ankle_pitch: 0.2307, l_ankle_roll: -0.0412, r_hip_yaw: -0.2714, r_hip_roll: 0.0396, r_hip_pitch: 0.1937, r_knee: 0.6736, r_ankle_pitch: 0.4803, r_ankle_roll: -0.0194}
- beat: 1.25
  pose: {head_pan: -0.073, head_tilt: -0.1956, l_shoulder_pitch: 0.6339, l_shoulder_roll: 0.237, l_elbow: 1.7579, r_shoulder_pitch: 1.4228, r_shoulder_roll: 0.2, r_elbow: 0.921, l_hip_yaw: -0.2666, l_hip_roll: 0.0607,
    l_hip_pitch: 0.4902, l_knee: 0.7168, l_ankle_pitch: 0.2291, l_ankle_roll: -0.0407, r_hip_yaw: -0.2667, r_hip_roll: 0.0393, r_hip_pitch: 0.1982, r_knee: 0.6743, r_ankle_pitch: 0.4787, r_ankle_roll: -0.0193}
- beat: 1.375
  pose: {head_pan: -0.0751, head_tilt: -0.1955, l_shoulder_pitch: 0.6333, l_shoulder_roll: 0.2385, l_elbow: 1.7594, r_shoulder_pitch: 1.4247, r_shoulder_roll: 0.2, r_elbow: 0.92, l_hip_yaw: -0.2587, l_hip_roll: 0.0598,
    l_hip_pitch: 0.4917, l_knee: 0.7138, l_ankle_pitch: 0.2275, l_ankle_roll: -0.04, r_hip_yaw: -0.2589, r_hip_roll: 0.0392, r_hip_pitch: 0.2043, r_knee: 0.6752, r_ankle_pitch: 0.4762, r_ankle_roll: -0.0194}
- beat: 1.5
  pose: {head_pan: -0.0764, head_tilt: -0.1955, l_shoulder_pitch: 0.6346, l_shoulder_roll: 0.2407, l_elbow: 1.7605, r_shoulder_pitch: 1.4279, r_shoulder_roll: 0.2, r_elbow: 0.9189, l_hip_yaw: -0.2465, l_hip_roll: 0.0589,
    l_hip_pitch: 0.4934, l_knee: 0.7105, l_ankle_pitch: 0.2259, l_ankle_roll: -0.0391, r_hip_yaw: -0.2466, r_hip_roll: 0.0393, r_hip_pitch: 0.2123, r_knee: 0.676, r_ankle_pitch: 0.4724, r_ankle_roll: -0.0195}
- beat: 1.625
  pose: {head_pan: -0.077, head_tilt: -0.1964, l_shoulder_pitch: 0.6377, l_shoulder_roll: 0.2427, l_elbow: 1.7604, r_shoulder_pitch: 1.4315, r_shoulder_roll: 0.2, r_elbow: 0.9177, l_hip_yaw: -0.2295, l_hip_roll: 0.0578,
    l_hip_pitch: 0.495, l_knee: 0.707, l_ankle_pitch: 0.2248, l_ankle_roll: -0.038, r_hip_yaw: -0.2298, r_hip_roll: 0.0396, r_hip_pitch: 0.2219, r_knee: 0.6767, r_ankle_pitch: 0.4675, r_ankle_roll: -0.0198}
- beat: 1.75
  pose: {head_pan: -0.0776, head_tilt: -0.1988, l_shoulder_pitch: 0.6419, l_shoulder_roll: 0.244, l_elbow: 1.7583, r_shoulder_pitch: 1.4355, r_shoulder_roll: 0.2, r_elbow: 0.9159, l_hip_yaw: -0.2081, l_hip_roll: 0.057,
    l_hip_pitch: 0.4964, l_knee: 0.7038, l_ankle_pitch: 0.2244, l_ankle_roll: -0.0368, r_hip_yaw: -0.2084, r_hip_roll: 0.0404, r_hip_pitch: 0.2326, r_knee: 0.677, r_ankle_pitch: 0.4613, r_ankle_roll: -0.0202}
- beat: 1.875
  pose: {head_pan: -0.0787, head_tilt: -0.2026, l_shoulder_pitch: 0.6472, l_shoulder_roll: 0.2447, l_elbow: 1.7537, r_shoulder_pitch: 1.4399, r_shoulder_roll: 0.2, r_elbow: 0.9118, l_hip_yaw: -0.1823, l_hip_roll: 0.0565,
    l_hip_pitch: 0.4977, l_knee: 0.7012, l_ankle_pitch: 0.2248, l_ankle_roll: -0.0355, r_hip_yaw: -0.1827, r_hip_roll: 0.0417, r_hip_pitch: 0.2442, r_knee: 0.6767, r_ankle_pitch: 0.4538, r_ankle_roll: -0.0208}
- beat: 2
  pose: {head_pan: -0.0805, head_tilt: -0.2066, l_shoulder_pitch: 0.6532, l_shoulder_roll: 0.2449, l_elbow: 1.7468, r_shoulder_pitch: 1.4444, r_shoulder_roll: 0.2, r_elbow: 0.9046, l_hip_yaw: -0.1535, l_hip_roll: 0.0563,
    l_hip_pitch: 0.4991, l_knee: 0.6993, l_ankle_pitch: 0.226, l_ankle_roll: -0.0343, r_hip_yaw: -0.1538, r_hip_roll: 0.0433, r_hip_pitch: 0.2562, r_knee: 0.6758, r_ankle_pitch: 0.4453, r_ankle_roll: -0.0213}
- beat: 2.125
  pose: {head_pan: -0.0825, head_tilt: -0.2099, l_shoulder_pitch: 0.6598, l_shoulder_roll: 0.2443, l_elbow: 1.7382, r_shoulder_pitch: 1.4479, r_shoulder_roll: 0.2, r_elbow: 0.8963, l_hip_yaw: -0.1228, l_hip_roll: 0.0566,
    l_hip_pitch: 0.5006, l_knee: 0.6979, l_ankle_pitch: 0.2277, l_ankle_roll: -0.0333, r_hip_yaw: -0.1232, r_hip_roll: 0.045, r_hip_pitch: 0.2685, r_knee: 0.6743, r_ankle_pitch: 0.4361, r_ankle_roll: -0.0217}
- beat: 2.25
  pose: {head_pan: -0.0841, head_tilt: -0.212, l_shoulder_pitch: 0.6665, l_shoulder_roll: 0.2435, l_elbow: 1.73, r_shoulder_pitch: 1.4507, r_shoulder_roll: 0.2, r_elbow: 0.8907, l_hip_yaw: -0.0916, l_hip_roll: 0.0575,
    l_hip_pitch: 0.5025, l_knee: 0.6973, l_ankle_pitch: 0.2298, l_ankle_roll: -0.0326, r_hip_yaw: -0.092, r_hip_roll: 0.0471, r_hip_pitch: 0.2806, r_knee: 0.672, r_ankle_pitch: 0.4263, r_ankle_roll: -0.0222}
- beat: 2.375
  pose: {head_pan: -0.085, head_tilt: -0.2129, l_shoulder_pitch: 0.673, l_shoulder_roll: 0.2429, l_elbow: 1.7234, r_shoulder_pitch: 1.4531, r_shoulder_roll: 0.2, r_elbow: 0.8898, l_hip_yaw: -0.0607, l_hip_roll: 0.0594,
    l_hip_pitch: 0.5048, l_knee: 0.6978, l_ankle_pitch: 0.2326, l_ankle_roll: -0.0323, r_hip_yaw: -0.0611, r_hip_roll: 0.0498, r_hip_pitch: 0.292, r_knee: 0.6687, r_ankle_pitch: 0.4162, r_ankle_roll: -0.0227}
- beat: 2.5
  pose: {head_pan: -0.0855, head_tilt: -0.2133, l_shoulder_pitch: 0.6795, l_shoulder_roll: 0.2419, l_elbow: 1.7182, r_shoulder_pitch: 1.4555, r_shoulder_roll: 0.2, r_elbow: 0.8911, l_hip_yaw: -0.031, l_hip_roll: 0.0619,
    l_hip_pitch: 0.5074, l_knee: 0.699, l_ankle_pitch: 0.2356, l_ankle_roll: -0.0324, r_hip_yaw: -0.0314, r_hip_roll: 0.0528, r_hip_pitch: 0.3025, r_knee: 0.6648, r_ankle_pitch: 0.4063, r_ankle_roll: -0.0233}
- beat: 2.625
  pose: {head_pan: -0.0858, head_tilt: -0.2135, l_shoulder_pitch: 0.6857, l_shoulder_roll: 0.2401, l_elbow: 1.7145, r_shoulder_pitch: 1.458, r_shoulder_roll: 0.2, r_elbow: 0.8933, l_hip_yaw: -0.0046, l_hip_roll: 0.0647,
    l_hip_pitch: 0.5098, l_knee: 0.7009, l_ankle_pitch: 0.2389, l_ankle_roll: -0.0327, r_hip_yaw: -0.0051, r_hip_roll: 0.0557, r_hip_pitch: 0.3112, r_knee: 0.6608, r_ankle_pitch: 0.3972, r_ankle_roll: -0.0237}
- beat: 2.75
  pose: {head_pan: -0.0861, head_tilt: -0.2134, l_shoulder_pitch: 0.691, l_shoulder_roll: 0.2383, l_elbow: 1.7125, r_shoulder_pitch: 1.4608, r_shoulder_roll: 0.2, r_elbow: 0.8964, l_hip_yaw: 0.018, l_hip_roll: 0.0673,
    l_hip_pitch: 0.5117, l_knee: 0.703, l_ankle_pitch: 0.242, l_ankle_roll: -0.0331, r_hip_yaw: 0.0176, r_hip_roll: 0.0583, r_hip_pitch: 0.3183, r_knee: 0.6571, r_ankle_pitch: 0.3895, r_ankle_roll: -0.0241}
- beat: 2.875
  pose: {head_pan: -0.0864, head_tilt: -0.2119, l_shoulder_pitch: 0.6938, l_shoulder_roll: 0.2382, l_elbow: 1.7136, r_shoulder_pitch: 1.4641, r_shoulder_roll: 0.2, r_elbow: 0.9008, l_hip_yaw: 0.0358, l_hip_roll: 0.069,
    l_hip_pitch: 0.5133, l_knee: 0.7045, l_ankle_pitch: 0.2444, l_ankle_roll: -0.0333, r_hip_yaw: 0.0354, r_hip_roll: 0.0598, r_hip_pitch: 0.324, r_knee: 0.6543, r_ankle_pitch: 0.3835, r_ankle_roll: -0.0241}
- beat: 3
  pose: {head_pan: -0.0866, head_tilt: -0.2086, l_shoulder_pitch: 0.6948, l_shoulder_roll: 0.239, l_elbow: 1.7164, r_shoulder_pitch: 1.4673, r_shoulder_roll: 0.2, r_elbow: 0.9061, l_hip_yaw: 0.0494, l_hip_roll: 0.0696,
    l_hip_pitch: 0.5149, l_knee: 0.705, l_ankle_pitch: 0.2457, l_ankle_roll: -0.0333, r_hip_yaw: 0.0489, r_hip_roll: 0.0603, r_hip_pitch: 0.3291, r_knee: 0.6523, r_ankle_pitch: 0.3788, r_ankle_roll: -0.0239}
- beat: 3.125
  pose: {head_pan: -0.0869, head_tilt: -0.2037, l_shoulder_pitch: 0.6939, l_shoulder_roll: 0.2396, l_elbow: 1.7198, r_shoulder_pitch: 1.47, r_shoulder_roll: 0.2, r_elbow: 0.9117, l_hip_yaw: 0.0577, l_hip_roll: 0.0692,
    l_hip_pitch: 0.5161, l_knee: 0.7045, l_ankle_pitch: 0.246, l_ankle_roll: -0.033, r_hip_yaw: 0.0572, r_hip_roll: 0.0597, r_hip_pitch: 0.333, r_knee: 0.6514, r_ankle_pitch: 0.376, r_ankle_roll: -0.0235}
- beat: 3.25
  pose: {head_pan: -0.0873, head_tilt: -0.1983, l_shoulder_pitch: 0.6915, l_shoulder_roll: 0.2394, l_elbow: 1.7224, r_shoulder_pitch: 1.4717, r_shoulder_roll: 0.2, r_elbow: 0.9157, l_hip_yaw: 0.0614, l_hip_roll: 0.0685,
    l_hip_pitch: 0.5161, l_knee: 0.7042, l_ankle_pitch: 0.2463, l_ankle_roll: -0.0327, r_hip_yaw: 0.0608, r_hip_roll: 0.059, r_hip_pitch: 0.3344, r_knee: 0.6514, r_ankle_pitch: 0.3751, r_ankle_roll: -0.0231}
- beat: 3.375
  pose: {head_pan: -0.088, head_tilt: -0.1927, l_shoulder_pitch: 0.6876, l_shoulder_roll: 0.2367, l_elbow: 1.7225, r_shoulder_pitch: 1.4701, r_shoulder_roll: 0.2, r_elbow: 0.9173, l_hip_yaw: 0.0591, l_hip_roll: 0.0677,
    l_hip_pitch: 0.5131, l_knee: 0.7049, l_ankle_pitch: 0.2476, l_ankle_roll: -0.0324, r_hip_yaw: 0.0585, r_hip_roll: 0.0583, r_hip_pitch: 0.3309, r_knee: 0.6525, r_ankle_pitch: 0.3773, r_ankle_roll: -0.0229}
- beat: 3.5
  pose: {head_pan: -0.0888, head_tilt: -0.1863, l_shoulder_pitch: 0.6809, l_shoulder_roll: 0.2293, l_elbow: 1.7216, r_shoulder_pitch: 1.4637, r_shoulder_roll: 0.2, r_elbow: 0.9187, l_hip_yaw: 0.0516, l_hip_roll: 0.0658,
    l_hip_pitch: 0.507, l_knee: 0.7058, l_ankle_pitch: 0.2495, l_ankle_roll: -0.0317, r_hip_yaw: 0.0511, r_hip_roll: 0.0564, r_hip_pitch: 0.3232, r_knee: 0.6552, r_ankle_pitch: 0.3827, r_ankle_roll: -0.0224}
- beat: 3.625
  pose: {head_pan: -0.0897, head_tilt: -0.1788, l_shoulder_pitch: 0.6691, l_shoulder_roll: 0.2166, l_elbow: 1.7224, r_shoulder_pitch: 1.4533, r_shoulder_roll: 0.2, r_elbow: 0.922, l_hip_yaw: 0.041, l_hip_roll: 0.0609,
    l_hip_pitch: 0.4989, l_knee: 0.7054, l_ankle_pitch: 0.2511, l_ankle_roll: -0.03, r_hip_yaw: 0.0406, r_hip_roll: 0.0518, r_hip_pitch: 0.3141, r_knee: 0.6599, r_ankle_pitch: 0.3903, r_ankle_roll: -0.0209}
- beat: 3.75
  pose: {head_pan: -0.0907, head_tilt: -0.1713, l_shoulder_pitch: 0.6546, l_shoulder_roll: 0.2015, l_elbow: 1.7242, r_shoulder_pitch: 1.4422, r_shoulder_roll: 0.2, r_elbow: 0.9257, l_hip_yaw: 0.0301, l_hip_roll: 0.0537,
    l_hip_pitch: 0.4912, l_knee: 0.7032, l_ankle_pitch: 0.2512, l_ankle_roll: -0.0274, r_hip_yaw: 0.0297, r_hip_roll: 0.0449, r_hip_pitch: 0.3066, r_knee: 0.6656, r_ankle_pitch: 0.3982, r_ankle_roll: -0.0186}
- beat: 3.875
  pose: {head_pan: -0.0909, head_tilt: -0.1655, l_shoulder_pitch: 0.6438, l_shoulder_roll: 0.1883, l_elbow: 1.7223, r_shoulder_pitch: 1.4352, r_shoulder_roll: 0.2, r_elbow: 0.9257, l_hip_yaw: 0.0201, l_hip_roll: 0.0467,
    l_hip_pitch: 0.4858, l_knee: 0.7, l_ankle_pitch: 0.25, l_ankle_roll: -0.025, r_hip_yaw: 0.0197, r_hip_roll: 0.038, r_hip_pitch: 0.3021, r_knee: 0.6709, r_ankle_pitch: 0.4045, r_ankle_roll: -0.0163}
- beat: 4
  pose: {head_pan: -0.0893, head_tilt: -0.1618, l_shoulder_pitch: 0.6426, l_shoulder_roll: 0.1785, l_elbow: 1.7148, r_shoulder_pitch: 1.4341, r_shoulder_roll: 0.2, r_elbow: 0.922, l_hip_yaw: 0.0114, l_hip_roll: 0.0419,
    l_hip_pitch: 0.4838, l_knee: 0.6971, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0234, r_hip_yaw: 0.0111, r_hip_roll: 0.0334, r_hip_pitch: 0.3003, r_knee: 0.6743, r_ankle_pitch: 0.4085, r_ankle_roll: -0.0148}
- beat: 4.125
  pose: {head_pan: -0.086, head_tilt: -0.1598, l_shoulder_pitch: 0.6491, l_shoulder_roll: 0.1711, l_elbow: 1.7063, r_shoulder_pitch: 1.4379, r_shoulder_roll: 0.2, r_elbow: 0.9195, l_hip_yaw: 0.0053, l_hip_roll: 0.0397,
    l_hip_pitch: 0.4845, l_knee: 0.6948, l_ankle_pitch: 0.2453, l_ankle_roll: -0.0226, r_hip_yaw: 0.005, r_hip_roll: 0.0312, r_hip_pitch: 0.3008, r_knee: 0.676, r_ankle_pitch: 0.4101, r_ankle_roll: -0.0141}
- beat: 4.25
  pose: {head_pan: -0.082, head_tilt: -0.1595, l_shoulder_pitch: 0.6583, l_shoulder_roll: 0.1663, l_elbow: 1.7011, r_shoulder_pitch: 1.4459, r_shoulder_roll: 0.2, r_elbow: 0.9199, l_hip_yaw: 0.0038, l_hip_roll: 0.0389,
    l_hip_pitch: 0.4867, l_knee: 0.6931, l_ankle_pitch: 0.2431, l_ankle_roll: -0.0223, r_hip_yaw: 0.0035, r_hip_roll: 0.0304, r_hip_pitch: 0.3035, r_knee: 0.6763, r_ankle_pitch: 0.4095, r_ankle_roll: -0.0138}
- beat: 4.375
  pose: {head_pan: -0.0788, head_tilt: -0.1608, l_shoulder_pitch: 0.6677, l_shoulder_roll: 0.1635, l_elbow: 1.6978, r_shoulder_pitch: 1.4547, r_shoulder_roll: 0.2, r_elbow: 0.9204, l_hip_yaw: 0.0065, l_hip_roll: 0.0384,
    l_hip_pitch: 0.489, l_knee: 0.6915, l_ankle_pitch: 0.2415, l_ankle_roll: -0.022, r_hip_yaw: 0.0061, r_hip_roll: 0.0299, r_hip_pitch: 0.3075, r_knee: 0.6761, r_ankle_pitch: 0.4076, r_ankle_roll: -0.0136}
- beat: 4.5
  pose: {head_pan: -0.077, head_tilt: -0.1641, l_shoulder_pitch: 0.675, l_shoulder_roll: 0.1619, l_elbow: 1.6949, r_shoulder_pitch: 1.4601, r_shoulder_roll: 0.2, r_elbow: 0.9204, l_hip_yaw: 0.013, l_hip_roll: 0.0372,
    l_hip_pitch: 0.4903, l_knee: 0.69, l_ankle_pitch: 0.2407, l_ankle_roll: -0.0215, r_hip_yaw: 0.0127, r_hip_roll: 0.0287, r_hip_pitch: 0.3119, r_knee: 0.6762, r_ankle_pitch: 0.4053, r_ankle_roll: -0.013}
- beat: 4.625
  pose: {head_pan: -0.0759, head_tilt: -0.1681, l_shoulder_pitch: 0.6776, l_shoulder_roll: 0.1615, l_elbow: 1.6937, r_shoulder_pitch: 1.4616, r_shoulder_roll: 0.2, r_elbow: 0.9209, l_hip_yaw: 0.0229, l_hip_roll: 0.035,
    l_hip_pitch: 0.4899, l_knee: 0.6886, l_ankle_pitch: 0.241, l_ankle_roll: -0.0205, r_hip_yaw: 0.0225, r_hip_roll: 0.0264, r_hip_pitch: 0.316, r_knee: 0.6767, r_ankle_pitch: 0.4029, r_ankle_roll: -0.0119}
- beat: 4.75
  pose: {head_pan: -0.0756, head_tilt: -0.1722, l_shoulder_pitch: 0.6751, l_shoulder_roll: 0.1628, l_elbow: 1.6953, r_shoulder_pitch: 1.4603, r_shoulder_roll: 0.2, r_elbow: 0.9219, l_hip_yaw: 0.0371, l_hip_roll: 0.0326,
    l_hip_pitch: 0.4876, l_knee: 0.688, l_ankle_pitch: 0.243, l_ankle_roll: -0.0194, r_hip_yaw: 0.0368, r_hip_roll: 0.0239, r_hip_pitch: 0.3194, r_knee: 0.6772, r_ankle_pitch: 0.4003, r_ankle_roll: -0.0107}
- beat: 4.875
  pose: {head_pan: -0.076, head_tilt: -0.1765, l_shoulder_pitch: 0.6718, l_shoulder_roll: 0.165, l_elbow: 1.698, r_shoulder_pitch: 1.458, r_shoulder_roll: 0.2, r_elbow: 0.9222, l_hip_yaw: 0.0548, l_hip_roll: 0.031,
    l_hip_pitch: 0.4842, l_knee: 0.6886, l_ankle_pitch: 0.2466, l_ankle_roll: -0.0186, r_hip_yaw: 0.0545, r_hip_roll: 0.022, r_hip_pitch: 0.322, r_knee: 0.6771, r_ankle_pitch: 0.3973, r_ankle_roll: -0.0096}
- beat: 5
  pose: {head_pan: -0.0772, head_tilt: -0.1813, l_shoulder_pitch: 0.6711, l_shoulder_roll: 0.1679, l_elbow: 1.7007, r_shoulder_pitch: 1.4572, r_shoulder_roll: 0.2, r_elbow: 0.9214, l_hip_yaw: 0.0756, l_hip_roll: 0.0308,
    l_hip_pitch: 0.4803, l_knee: 0.6906, l_ankle_pitch: 0.2515, l_ankle_roll: -0.0182, r_hip_yaw: 0.0753, r_hip_roll: 0.0213, r_hip_pitch: 0.3241, r_knee: 0.6761, r_ankle_pitch: 0.3933, r_ankle_roll: -0.0087}
- beat: 5.125
  pose: {head_pan: -0.0792, head_tilt: -0.1859, l_shoulder_pitch: 0.6746, l_shoulder_roll: 0.1712, l_elbow: 1.7035, r_shoulder_pitch: 1.4597, r_shoulder_roll: 0.2, r_elbow: 0.9209, l_hip_yaw: 0.0976, l_hip_roll: 0.0317,
    l_hip_pitch: 0.4775, l_knee: 0.6929, l_ankle_pitch: 0.2565, l_ankle_roll: -0.0183, r_hip_yaw: 0.0972, r_hip_roll: 0.0215, r_hip_pitch: 0.327, r_knee: 0.6743, r_ankle_pitch: 0.3884, r_ankle_roll: -0.0081}
- beat: 5.25
  pose: {head_pan: -0.0811, head_tilt: -0.1895, l_shoulder_pitch: 0.6805, l_shoulder_roll: 0.1738, l_elbow: 1.7082, r_shoulder_pitch: 1.4661, r_shoulder_roll: 0.2, r_elbow: 0.9212, l_hip_yaw: 0.1194, l_hip_roll: 0.0323,
    l_hip_pitch: 0.4765, l_knee: 0.6943, l_ankle_pitch: 0.2602, l_ankle_roll: -0.0183, r_hip_yaw: 0.1189, r_hip_roll: 0.0212, r_hip_pitch: 0.332, r_knee: 0.6723, r_ankle_pitch: 0.3827, r_ankle_roll: -0.0073}
- beat: 5.375
  pose: {head_pan: -0.0826, head_tilt: -0.1924, l_shoulder_pitch: 0.6837, l_shoulder_roll: 0.1755, l_elbow: 1.7161, r_shoulder_pitch: 1.4729, r_shoulder_roll: 0.2, r_elbow: 0.9217, l_hip_yaw: 0.1401, l_hip_roll: 0.0308,
    l_hip_pitch: 0.4765, l_knee: 0.6939, l_ankle_pitch: 0.2623, l_ankle_roll: -0.0176, r_hip_yaw: 0.1396, r_hip_roll: 0.0189, r_hip_pitch: 0.3389, r_knee: 0.6711, r_ankle_pitch: 0.3771, r_ankle_roll: -0.0057}
- beat: 5.5
  pose: {head_pan: -0.084, head_tilt: -0.1952, l_shoulder_pitch: 0.6807, l_shoulder_roll: 0.1793, l_elbow: 1.728, r_shoulder_pitch: 1.4767, r_shoulder_roll: 0.2, r_elbow: 0.9226, l_hip_yaw: 0.1589, l_hip_roll: 0.0274,
    l_hip_pitch: 0.4774, l_knee: 0.6917, l_ankle_pitch: 0.2627, l_ankle_roll: -0.0164, r_hip_yaw: 0.1583, r_hip_roll: 0.0145, r_hip_pitch: 0.3474, r_knee: 0.6708, r_ankle_pitch: 0.3718, r_ankle_roll: -0.0035}
- beat: 5.625
  pose: {head_pan: -0.0858, head_tilt: -0.1977, l_shoulder_pitch: 0.6746, l_shoulder_roll: 0.188, l_elbow: 1.7418, r_shoulder_pitch: 1.4792, r_shoulder_roll: 0.2, r_elbow: 0.9239, l_hip_yaw: 0.1747, l_hip_roll: 0.0241,
    l_hip_pitch: 0.4802, l_knee: 0.689, l_ankle_pitch: 0.2619, l_ankle_roll: -0.0153, r_hip_yaw: 0.1739, r_hip_roll: 0.0103, r_hip_pitch: 0.3568, r_knee: 0.67, r_ankle_pitch: 0.3663, r_ankle_roll: -0.0015}
- beat: 5.75
  pose: {head_pan: -0.0876, head_tilt: -0.1991, l_shoulder_pitch: 0.6707, l_shoulder_roll: 0.2004, l_elbow: 1.7543, r_shoulder_pitch: 1.4832, r_shoulder_roll: 0.2, r_elbow: 0.9241, l_hip_yaw: 0.1851, l_hip_roll: 0.0227,
    l_hip_pitch: 0.4854, l_knee: 0.687, l_ankle_pitch: 0.26, l_ankle_roll: -0.0149, r_hip_yaw: 0.1842, r_hip_roll: 0.0083, r_hip_pitch: 0.3656, r_knee: 0.6681, r_ankle_pitch: 0.3609, r_ankle_roll: -0.0005}
- beat: 5.875
  pose: {head_pan: -0.0887, head_tilt: -0.2001, l_shoulder_pitch: 0.6696, l_shoulder_roll: 0.2105, l_elbow: 1.7652, r_shoulder_pitch: 1.4874, r_shoulder_roll: 0.2, r_elbow: 0.9241, l_hip_yaw: 0.1897, l_hip_roll: 0.0233,
    l_hip_pitch: 0.4904, l_knee: 0.6861, l_ankle_pitch: 0.2583, l_ankle_roll: -0.0152, r_hip_yaw: 0.1888, r_hip_roll: 0.0086, r_hip_pitch: 0.3716, r_knee: 0.6658, r_ankle_pitch: 0.3569, r_ankle_roll: -0.0005}
- beat: 6
  pose: {head_pan: -0.089, head_tilt: -0.2011, l_shoulder_pitch: 0.6663, l_shoulder_roll: 0.2143, l_elbow: 1.7767, r_shoulder_pitch: 1.4891, r_shoulder_roll: 0.2, r_elbow: 0.9267, l_hip_yaw: 0.1894, l_hip_roll: 0.025,
    l_hip_pitch: 0.492, l_knee: 0.6869, l_ankle_pitch: 0.2583, l_ankle_roll: -0.0159, r_hip_yaw: 0.1884, r_hip_roll: 0.0103, r_hip_pitch: 0.3719, r_knee: 0.6645, r_ankle_pitch: 0.356, r_ankle_roll: -0.0012}
- beat: 6.125
  pose: {head_pan: -0.0893, head_tilt: -0.202, l_shoulder_pitch: 0.6575, l_shoulder_roll: 0.2139, l_elbow: 1.7894, r_shoulder_pitch: 1.4875, r_shoulder_roll: 0.2, r_elbow: 0.9317, l_hip_yaw: 0.1855, l_hip_roll: 0.0272,
    l_hip_pitch: 0.4885, l_knee: 0.6893, l_ankle_pitch: 0.2608, l_ankle_roll: -0.0167, r_hip_yaw: 0.1846, r_hip_roll: 0.0128, r_hip_pitch: 0.366, r_knee: 0.6648, r_ankle_pitch: 0.3588, r_ankle_roll: -0.0022}
- beat: 6.25
  pose: {head_pan: -0.0901, head_tilt: -0.202, l_shoulder_pitch: 0.6447, l_shoulder_roll: 0.214, l_elbow: 1.8014, r_shoulder_pitch: 1.4824, r_shoulder_roll: 0.2, r_elbow: 0.9367, l_hip_yaw: 0.1791, l_hip_roll: 0.03,
    l_hip_pitch: 0.4813, l_knee: 0.693, l_ankle_pitch: 0.2651, l_ankle_roll: -0.0177, r_hip_yaw: 0.1784, r_hip_roll: 0.0159, r_hip_pitch: 0.3554, r_knee: 0.6661, r_ankle_pitch: 0.3642, r_ankle_roll: -0.0036}
- beat: 6.375
  pose: {head_pan: -0.0916, head_tilt: -0.2008, l_shoulder_pitch: 0.6311, l_shoulder_roll: 0.2144, l_elbow: 1.8114, r_shoulder_pitch: 1.4746, r_shoulder_roll: 0.2, r_elbow: 0.9418, l_hip_yaw: 0.1701, l_hip_roll: 0.0331,
    l_hip_pitch: 0.4727, l_knee: 0.6973, l_ankle_pitch: 0.2702, l_ankle_roll: -0.0188, r_hip_yaw: 0.1694, r_hip_roll: 0.0195, r_hip_pitch: 0.3422, r_knee: 0.6679, r_ankle_pitch: 0.3711, r_ankle_roll: -0.0052}
- beat: 6.5
  pose: {head_pan: -0.0932, head_tilt: -0.1986, l_shoulder_pitch: 0.6188, l_shoulder_roll: 0.2122, l_elbow: 1.8194, r_shoulder_pitch: 1.4665, r_shoulder_roll: 0.2, r_elbow: 0.9467, l_hip_yaw: 0.1585, l_hip_roll: 0.0358,
    l_hip_pitch: 0.4647, l_knee: 0.7015, l_ankle_pitch: 0.2745, l_ankle_roll: -0.0198, r_hip_yaw: 0.1581, r_hip_roll: 0.0229, r_hip_pitch: 0.3291, r_knee: 0.6697, r_ankle_pitch: 0.3783, r_ankle_roll: -0.0068}
- beat: 6.625
  pose: {head_pan: -0.0945, head_tilt: -0.1962, l_shoulder_pitch: 0.6099, l_shoulder_roll: 0.2075, l_elbow: 1.823, r_shoulder_pitch: 1.4595, r_shoulder_roll: 0.2, r_elbow: 0.9477, l_hip_yaw: 0.145, l_hip_roll: 0.038,
    l_hip_pitch: 0.4583, l_knee: 0.705, l_ankle_pitch: 0.2776, l_ankle_roll: -0.0205, r_hip_yaw: 0.1446, r_hip_roll: 0.0258, r_hip_pitch: 0.317, r_knee: 0.6713, r_ankle_pitch: 0.3852, r_ankle_roll: -0.0083}
- beat: 6.75
  pose: {head_pan: -0.0954, head_tilt: -0.194, l_shoulder_pitch: 0.6055, l_shoulder_roll: 0.2036, l_elbow: 1.8215, r_shoulder_pitch: 1.454, r_shoulder_roll: 0.2, r_elbow: 0.9441, l_hip_yaw: 0.1304, l_hip_roll: 0.0403,
    l_hip_pitch: 0.454, l_knee: 0.7081, l_ankle_pitch: 0.2795, l_ankle_roll: -0.0214, r_hip_yaw: 0.1301, r_hip_roll: 0.0288, r_hip_pitch: 0.3065, r_knee: 0.6722, r_ankle_pitch: 0.3912, r_ankle_roll: -0.0098}
- beat: 6.875
  pose: {head_pan: -0.0959, head_tilt: -0.1916, l_shoulder_pitch: 0.6061, l_shoulder_roll: 0.2029, l_elbow: 1.8175, r_shoulder_pitch: 1.45, r_shoulder_roll: 0.2, r_elbow: 0.94, l_hip_yaw: 0.1154, l_hip_roll: 0.0433,
    l_hip_pitch: 0.4524, l_knee: 0.7111, l_ankle_pitch: 0.2803, l_ankle_roll: -0.0225, r_hip_yaw: 0.1152, r_hip_roll: 0.0324, r_hip_pitch: 0.298, r_knee: 0.6721, r_ankle_pitch: 0.3957, r_ankle_roll: -0.0116}
- beat: 7
  pose: {head_pan: -0.096, head_tilt: -0.1887, l_shoulder_pitch: 0.6084, l_shoulder_roll: 0.2042, l_elbow: 1.8147, r_shoulder_pitch: 1.4467, r_shoulder_roll: 0.2, r_elbow: 0.9385, l_hip_yaw: 0.1009, l_hip_roll: 0.0463,
    l_hip_pitch: 0.4528, l_knee: 0.7135, l_ankle_pitch: 0.2801, l_ankle_roll: -0.0238, r_hip_yaw: 0.1007, r_hip_roll: 0.0359, r_hip_pitch: 0.2917, r_knee: 0.6714, r_ankle_pitch: 0.3991, r_ankle_roll: -0.0133}
- beat: 7.125
  pose: {head_pan: -0.0958, head_tilt: -0.1857, l_shoulder_pitch: 0.6092, l_shoulder_roll: 0.2057, l_elbow: 1.8137, r_shoulder_pitch: 1.4429, r_shoulder_roll: 0.2, r_elbow: 0.9392, l_hip_yaw: 0.0879, l_hip_roll: 0.0483,
    l_hip_pitch: 0.4553, l_knee: 0.7143, l_ankle_pitch: 0.2783, l_ankle_roll: -0.0246, r_hip_yaw: 0.0877, r_hip_roll: 0.0383, r_hip_pitch: 0.2887, r_knee: 0.6706, r_ankle_pitch: 0.4012, r_ankle_roll: -0.0146}
- beat: 7.25
  pose: {head_pan: -0.0958, head_tilt: -0.1833, l_shoulder_pitch: 0.6074, l_shoulder_roll: 0.2056, l_elbow: 1.8118, r_shoulder_pitch: 1.4382, r_shoulder_roll: 0.2, r_elbow: 0.9395, l_hip_yaw: 0.0764, l_hip_roll: 0.0491,
    l_hip_pitch: 0.4589, l_knee: 0.7137, l_ankle_pitch: 0.2754, l_ankle_roll: -0.025, r_hip_yaw: 0.0762, r_hip_roll: 0.0395, r_hip_pitch: 0.2882, r_knee: 0.6701, r_ankle_pitch: 0.4024, r_ankle_roll: -0.0154}
- beat: 7.375
  pose: {head_pan: -0.0961, head_tilt: -0.182, l_shoulder_pitch: 0.6038, l_shoulder_roll: 0.2035, l_elbow: 1.8074, r_shoulder_pitch: 1.4332, r_shoulder_roll: 0.2, r_elbow: 0.9378, l_hip_yaw: 0.0671, l_hip_roll: 0.049,
    l_hip_pitch: 0.4638, l_knee: 0.7118, l_ankle_pitch: 0.2714, l_ankle_roll: -0.0251, r_hip_yaw: 0.0669, r_hip_roll: 0.0396, r_hip_pitch: 0.2905, r_knee: 0.6697, r_ankle_pitch: 0.4025, r_ankle_roll: -0.0157}
- beat: 7.5
  pose: {head_pan: -0.0967, head_tilt: -0.1821, l_shoulder_pitch: 0.6001, l_shoulder_roll: 0.2013, l_elbow: 1.8021, r_shoulder_pitch: 1.4293, r_shoulder_roll: 0.2, r_elbow: 0.9352, l_hip_yaw: 0.0604, l_hip_roll: 0.0484,
    l_hip_pitch: 0.4691, l_knee: 0.7092, l_ankle_pitch: 0.2671, l_ankle_roll: -0.025, r_hip_yaw: 0.0602, r_hip_roll: 0.0392, r_hip_pitch: 0.2945, r_knee: 0.6694, r_ankle_pitch: 0.4018, r_ankle_roll: -0.0157}
- beat: 7.625
  pose: {head_pan: -0.097, head_tilt: -0.1837, l_shoulder_pitch: 0.5973, l_shoulder_roll: 0.2005, l_elbow: 1.7977, r_shoulder_pitch: 1.4271, r_shoulder_roll: 0.2, r_elbow: 0.9336, l_hip_yaw: 0.0574, l_hip_roll: 0.0476,
    l_hip_pitch: 0.4732, l_knee: 0.7068, l_ankle_pitch: 0.2637, l_ankle_roll: -0.0247, r_hip_yaw: 0.0572, r_hip_roll: 0.0384, r_hip_pitch: 0.2987, r_knee: 0.6693, r_ankle_pitch: 0.4007, r_ankle_roll: -0.0155}
- beat: 7.75
  pose: {head_pan: -0.0968, head_tilt: -0.186, l_shoulder_pitch: 0.5963, l_shoulder_roll: 0.2008, l_elbow: 1.7947, r_shoulder_pitch: 1.4263, r_shoulder_roll: 0.2, r_elbow: 0.9332, l_hip_yaw: 0.0578, l_hip_roll: 0.0466,
    l_hip_pitch: 0.4751, l_knee: 0.7051, l_ankle_pitch: 0.2619, l_ankle_roll: -0.0243, r_hip_yaw: 0.0575, r_hip_roll: 0.0374, r_hip_pitch: 0.3017, r_knee: 0.6695, r_ankle_pitch: 0.3997, r_ankle_roll: -0.0152}
- beat: 7.875
  pose: {head_pan: -0.0959, head_tilt: -0.1877, l_shoulder_pitch: 0.5974, l_shoulder_roll: 0.2013, l_elbow: 1.7932, r_shoulder_pitch: 1.4265, r_shoulder_roll: 0.2, r_elbow: 0.9339, l_hip_yaw: 0.0618, l_hip_roll: 0.0454,
    l_hip_pitch: 0.4747, l_knee: 0.7043, l_ankle_pitch: 0.262, l_ankle_roll: -0.0239, r_hip_yaw: 0.0615, r_hip_roll: 0.0361, r_hip_pitch: 0.3033, r_knee: 0.6699, r_ankle_pitch: 0.3989, r_ankle_roll: -0.0146}
- beat: 8
  pose: {head_pan: -0.0948, head_tilt: -0.1886, l_shoulder_pitch: 0.5997, l_shoulder_roll: 0.2008, l_elbow: 1.7921, r_shoulder_pitch: 1.4268, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: 0.069, l_hip_roll: 0.0442,
    l_hip_pitch: 0.4726, l_knee: 0.7042, l_ankle_pitch: 0.2634, l_ankle_roll: -0.0233, r_hip_yaw: 0.0687, r_hip_roll: 0.0348, r_hip_pitch: 0.3042, r_knee: 0.6705, r_ankle_pitch: 0.3981, r_ankle_roll: -0.0139}
- beat: 8.125
  pose: {head_pan: -0.094, head_tilt: -0.189, l_shoulder_pitch: 0.6025, l_shoulder_roll: 0.1986, l_elbow: 1.7896, r_shoulder_pitch: 1.4271, r_shoulder_roll: 0.2, r_elbow: 0.9365, l_hip_yaw: 0.0786, l_hip_roll: 0.0432,
    l_hip_pitch: 0.4696, l_knee: 0.7047, l_ankle_pitch: 0.2658, l_ankle_roll: -0.0228, r_hip_yaw: 0.0783, r_hip_roll: 0.0336, r_hip_pitch: 0.3046, r_knee: 0.6709, r_ankle_pitch: 0.397, r_ankle_roll: -0.0132}
- beat: 8.25
  pose: {head_pan: -0.0934, head_tilt: -0.1895, l_shoulder_pitch: 0.6056, l_shoulder_roll: 0.1954, l_elbow: 1.7847, r_shoulder_pitch: 1.4274, r_shoulder_roll: 0.2, r_elbow: 0.9361, l_hip_yaw: 0.0887, l_hip_roll: 0.0425,
    l_hip_pitch: 0.466, l_knee: 0.7056, l_ankle_pitch: 0.2688, l_ankle_roll: -0.0224, r_hip_yaw: 0.0885, r_hip_roll: 0.0326, r_hip_pitch: 0.3044, r_knee: 0.6713, r_ankle_pitch: 0.3961, r_ankle_roll: -0.0125}
- beat: 8.375
  pose: {head_pan: -0.0928, head_tilt: -0.19, l_shoulder_pitch: 0.6093, l_shoulder_roll: 0.1932, l_elbow: 1.7789, r_shoulder_pitch: 1.4279, r_shoulder_roll: 0.2, r_elbow: 0.9342, l_hip_yaw: 0.0984, l_hip_roll: 0.0421,
    l_hip_pitch: 0.4622, l_knee: 0.7067, l_ankle_pitch: 0.2718, l_ankle_roll: -0.0221, r_hip_yaw: 0.0981, r_hip_roll: 0.0318, r_hip_pitch: 0.3037, r_knee: 0.6718, r_ankle_pitch: 0.3954, r_ankle_roll: -0.0119}
- beat: 8.5
  pose: {head_pan: -0.0922, head_tilt: -0.1906, l_shoulder_pitch: 0.6139, l_shoulder_roll: 0.1926, l_elbow: 1.7746, r_shoulder_pitch: 1.429, r_shoulder_roll: 0.2, r_elbow: 0.9323, l_hip_yaw: 0.1066, l_hip_roll: 0.042,
    l_hip_pitch: 0.4584, l_knee: 0.708, l_ankle_pitch: 0.2749, l_ankle_roll: -0.022, r_hip_yaw: 0.1063, r_hip_roll: 0.0314, r_hip_pitch: 0.3023, r_knee: 0.6722, r_ankle_pitch: 0.395, r_ankle_roll: -0.0115}
- beat: 8.625
  pose: {head_pan: -0.0914, head_tilt: -0.1912, l_shoulder_pitch: 0.6191, l_shoulder_roll: 0.192, l_elbow: 1.773, r_shoulder_pitch: 1.4313, r_shoulder_roll: 0.2, r_elbow: 0.9315, l_hip_yaw: 0.1122, l_hip_roll: 0.0423,
    l_hip_pitch: 0.4548, l_knee: 0.7095, l_ankle_pitch: 0.2776, l_ankle_roll: -0.0221, r_hip_yaw: 0.112, r_hip_roll: 0.0316, r_hip_pitch: 0.3003, r_knee: 0.6725, r_ankle_pitch: 0.3952, r_ankle_roll: -0.0113}
- beat: 8.75
  pose: {head_pan: -0.0905, head_tilt: -0.1914, l_shoulder_pitch: 0.6248, l_shoulder_roll: 0.1899, l_elbow: 1.7747, r_shoulder_pitch: 1.4354, r_shoulder_roll: 0.2, r_elbow: 0.9326, l_hip_yaw: 0.1135, l_hip_roll: 0.043,
    l_hip_pitch: 0.4524, l_knee: 0.7109, l_ankle_pitch: 0.2795, l_ankle_roll: -0.0223, r_hip_yaw: 0.1133, r_hip_roll: 0.0322, r_hip_pitch: 0.2977, r_knee: 0.6726, r_ankle_pitch: 0.396, r_ankle_roll: -0.0114}
- beat: 8.875
  pose: {head_pan: -0.0897, head_tilt: -0.1912, l_shoulder_pitch: 0.6306, l_shoulder_roll: 0.1871, l_elbow: 1.7787, r_shoulder_pitch: 1.441, r_shoulder_roll: 0.2, r_elbow: 0.935, l_hip_yaw: 0.1099, l_hip_roll: 0.0439,
    l_hip_pitch: 0.4521, l_knee: 0.7118, l_ankle_pitch: 0.2798, l_ankle_roll: -0.0226, r_hip_yaw: 0.1097, r_hip_roll: 0.0332, r_hip_pitch: 0.2955, r_knee: 0.6724, r_ankle_pitch: 0.397, r_ankle_roll: -0.0119}
- beat: 9
  pose: {head_pan: -0.0889, head_tilt: -0.1908, l_shoulder_pitch: 0.6356, l_shoulder_roll: 0.1847, l_elbow: 1.7841, r_shoulder_pitch: 1.4476, r_shoulder_roll: 0.2, r_elbow: 0.9372, l_hip_yaw: 0.1003, l_hip_roll: 0.0452,
    l_hip_pitch: 0.4543, l_knee: 0.7122, l_ankle_pitch: 0.2783, l_ankle_roll: -0.0231, r_hip_yaw: 0.1001, r_hip_roll: 0.0348, r_hip_pitch: 0.2937, r_knee: 0.6718, r_ankle_pitch: 0.3984, r_ankle_roll: -0.0127}
- beat: 9.125
  pose: {head_pan: -0.0877, head_tilt: -0.191, l_shoulder_pitch: 0.6369, l_shoulder_roll: 0.1827, l_elbow: 1.7891, r_shoulder_pitch: 1.4522, r_shoulder_roll: 0.2, r_elbow: 0.938, l_hip_yaw: 0.0858, l_hip_roll: 0.0475,
    l_hip_pitch: 0.4571, l_knee: 0.7133, l_ankle_pitch: 0.2764, l_ankle_roll: -0.0241, r_hip_yaw: 0.0856, r_hip_roll: 0.0375, r_hip_pitch: 0.2904, r_knee: 0.6708, r_ankle_pitch: 0.4006, r_ankle_roll: -0.0141}
- beat: 9.25
  pose: {head_pan: -0.0863, head_tilt: -0.1927, l_shoulder_pitch: 0.6301, l_shoulder_roll: 0.1818, l_elbow: 1.7935, r_shoulder_pitch: 1.4494, r_shoulder_roll: 0.2, r_elbow: 0.9382, l_hip_yaw: 0.0657, l_hip_roll: 0.0523,
    l_hip_pitch: 0.459, l_knee: 0.717, l_ankle_pitch: 0.276, l_ankle_roll: -0.0261, r_hip_yaw: 0.0655, r_hip_roll: 0.0428, r_hip_pitch: 0.2822, r_knee: 0.6689, r_ankle_pitch: 0.4047, r_ankle_roll: -0.0165}
- beat: 9.375
  pose: {head_pan: -0.0851, head_tilt: -0.1949, l_shoulder_pitch: 0.6159, l_shoulder_roll: 0.1825, l_elbow: 1.7989, r_shoulder_pitch: 1.4398, r_shoulder_roll: 0.2, r_elbow: 0.9395, l_hip_yaw: 0.0412, l_hip_roll: 0.0599,
    l_hip_pitch: 0.4604, l_knee: 0.7232, l_ankle_pitch: 0.277, l_ankle_roll: -0.0291, r_hip_yaw: 0.0411, r_hip_roll: 0.0506, r_hip_pitch: 0.2703, r_knee: 0.6659, r_ankle_pitch: 0.4098, r_ankle_roll: -0.0199}
- beat: 9.5
  pose: {head_pan: -0.0845, head_tilt: -0.196, l_shoulder_pitch: 0.5976, l_shoulder_roll: 0.1852, l_elbow: 1.8077, r_shoulder_pitch: 1.428, r_shoulder_roll: 0.2, r_elbow: 0.9413, l_hip_yaw: 0.0121, l_hip_roll: 0.07,
    l_hip_pitch: 0.4642, l_knee: 0.7308, l_ankle_pitch: 0.2776, l_ankle_roll: -0.0333, r_hip_yaw: 0.012, r_hip_roll: 0.0608, r_hip_pitch: 0.2575, r_knee: 0.6613, r_ankle_pitch: 0.4148, r_ankle_roll: -0.0241}
- beat: 9.625
  pose: {head_pan: -0.0845, head_tilt: -0.1959, l_shoulder_pitch: 0.5815, l_shoulder_roll: 0.1883, l_elbow: 1.8185, r_shoulder_pitch: 1.42, r_shoulder_roll: 0.2, r_elbow: 0.9422, l_hip_yaw: -0.0204, l_hip_roll: 0.0808,
    l_hip_pitch: 0.4712, l_knee: 0.7376, l_ankle_pitch: 0.2762, l_ankle_roll: -0.0378, r_hip_yaw: -0.0205, r_hip_roll: 0.0713, r_hip_pitch: 0.2469, r_knee: 0.6562, r_ankle_pitch: 0.4191, r_ankle_roll: -0.0283}
- beat: 9.75
  pose: {head_pan: -0.0845, head_tilt: -0.1953, l_shoulder_pitch: 0.571, l_shoulder_roll: 0.1917, l_elbow: 1.8294, r_shoulder_pitch: 1.4179, r_shoulder_roll: 0.2, r_elbow: 0.9418, l_hip_yaw: -0.0559, l_hip_roll: 0.0903,
    l_hip_pitch: 0.4808, l_knee: 0.7417, l_ankle_pitch: 0.2717, l_ankle_roll: -0.0422, r_hip_yaw: -0.0561, r_hip_roll: 0.0801, r_hip_pitch: 0.2394, r_knee: 0.6517, r_ankle_pitch: 0.4232, r_ankle_roll: -0.0319}
- beat: 9.875
  pose: {head_pan: -0.0848, head_tilt: -0.1945, l_shoulder_pitch: 0.567, l_shoulder_roll: 0.1972, l_elbow: 1.8389, r_shoulder_pitch: 1.4211, r_shoulder_roll: 0.2, r_elbow: 0.9411, l_hip_yaw: -0.0928, l_hip_roll: 0.0985,
    l_hip_pitch: 0.4915, l_knee: 0.7435, l_ankle_pitch: 0.2653, l_ankle_roll: -0.0462, r_hip_yaw: -0.0929, r_hip_roll: 0.0871, r_hip_pitch: 0.2341, r_knee: 0.6482, r_ankle_pitch: 0.4273, r_ankle_roll: -0.0348}
- beat: 10
  pose: {head_pan: -0.0856, head_tilt: -0.193, l_shoulder_pitch: 0.5717, l_shoulder_roll: 0.2053, l_elbow: 1.8462, r_shoulder_pitch: 1.4296, r_shoulder_roll: 0.2, r_elbow: 0.9401, l_hip_yaw: -0.1295, l_hip_roll: 0.1063,
    l_hip_pitch: 0.5028, l_knee: 0.7436, l_ankle_pitch: 0.2574, l_ankle_roll: -0.0504, r_hip_yaw: -0.1297, r_hip_roll: 0.0933, r_hip_pitch: 0.2306, r_knee: 0.6453, r_ankle_pitch: 0.4313, r_ankle_roll: -0.0373}
- beat: 10.125
  pose: {head_pan: -0.0865, head_tilt: -0.1916, l_shoulder_pitch: 0.5805, l_shoulder_roll: 0.2139, l_elbow: 1.8526, r_shoulder_pitch: 1.4398, r_shoulder_roll: 0.2, r_elbow: 0.9395, l_hip_yaw: -0.1646, l_hip_roll: 0.1138,
    l_hip_pitch: 0.5131, l_knee: 0.7432, l_ankle_pitch: 0.2498, l_ankle_roll: -0.0545, r_hip_yaw: -0.1649, r_hip_roll: 0.0987, r_hip_pitch: 0.2273, r_knee: 0.643, r_ankle_pitch: 0.4354, r_ankle_roll: -0.0394}
- beat: 10.25
  pose: {head_pan: -0.087, head_tilt: -0.1915, l_shoulder_pitch: 0.587, l_shoulder_roll: 0.2214, l_elbow: 1.8595, r_shoulder_pitch: 1.4485, r_shoulder_roll: 0.2, r_elbow: 0.94, l_hip_yaw: -0.196, l_hip_roll: 0.12,
    l_hip_pitch: 0.5203, l_knee: 0.7434, l_ankle_pitch: 0.2441, l_ankle_roll: -0.058, r_hip_yaw: -0.1963, r_hip_roll: 0.1028, r_hip_pitch: 0.2225, r_knee: 0.6414, r_ankle_pitch: 0.44, r_ankle_roll: -0.0408}
- beat: 10.375
  pose: {head_pan: -0.0872, head_tilt: -0.1922, l_shoulder_pitch: 0.5896, l_shoulder_roll: 0.2281, l_elbow: 1.8663, r_shoulder_pitch: 1.4552, r_shoulder_roll: 0.2, r_elbow: 0.9409, l_hip_yaw: -0.222, l_hip_roll: 0.1244,
    l_hip_pitch: 0.5241, l_knee: 0.7445, l_ankle_pitch: 0.2409, l_ankle_roll: -0.0608, r_hip_yaw: -0.2224, r_hip_roll: 0.1052, r_hip_pitch: 0.216, r_knee: 0.6405, r_ankle_pitch: 0.4449, r_ankle_roll: -0.0417}
- beat: 10.5
  pose: {head_pan: -0.0872, head_tilt: -0.1928, l_shoulder_pitch: 0.5919, l_shoulder_roll: 0.2339, l_elbow: 1.8704, r_shoulder_pitch: 1.4611, r_shoulder_roll: 0.2, r_elbow: 0.9404, l_hip_yaw: -0.2418, l_hip_roll: 0.1269,
    l_hip_pitch: 0.5248, l_knee: 0.7464, l_ankle_pitch: 0.2398, l_ankle_roll: -0.0627, r_hip_yaw: -0.2422, r_hip_roll: 0.106, r_hip_pitch: 0.2087, r_knee: 0.6401, r_ankle_pitch: 0.4496, r_ankle_roll: -0.0419}
- beat: 10.625
  pose: {head_pan: -0.0871, head_tilt: -0.1933, l_shoulder_pitch: 0.597, l_shoulder_roll: 0.2368, l_elbow: 1.8705, r_shoulder_pitch: 1.4663, r_shoulder_roll: 0.2, r_elbow: 0.9385, l_hip_yaw: -0.2555, l_hip_roll: 0.1273,
    l_hip_pitch: 0.523, l_knee: 0.7489, l_ankle_pitch: 0.2407, l_ankle_roll: -0.0636, r_hip_yaw: -0.2559, r_hip_roll: 0.1053, r_hip_pitch: 0.201, r_knee: 0.6402, r_ankle_pitch: 0.4539, r_ankle_roll: -0.0416}
- beat: 10.75
  pose: {head_pan: -0.0871, head_tilt: -0.1939, l_shoulder_pitch: 0.6039, l_shoulder_roll: 0.2362, l_elbow: 1.8676, r_shoulder_pitch: 1.47, r_shoulder_roll: 0.2, r_elbow: 0.9367, l_hip_yaw: -0.2641, l_hip_roll: 0.1259,
    l_hip_pitch: 0.5191, l_knee: 0.7518, l_ankle_pitch: 0.243, l_ankle_roll: -0.0635, r_hip_yaw: -0.2643, r_hip_roll: 0.1032, r_hip_pitch: 0.1931, r_knee: 0.6408, r_ankle_pitch: 0.458, r_ankle_roll: -0.0408}
- beat: 10.875
  pose: {head_pan: -0.0871, head_tilt: -0.1945, l_shoulder_pitch: 0.6095, l_shoulder_roll: 0.2341, l_elbow: 1.8633, r_shoulder_pitch: 1.4712, r_shoulder_roll: 0.2, r_elbow: 0.9357, l_hip_yaw: -0.2672, l_hip_roll: 0.1227,
    l_hip_pitch: 0.5141, l_knee: 0.7539, l_ankle_pitch: 0.2458, l_ankle_roll: -0.0625, r_hip_yaw: -0.2674, r_hip_roll: 0.0998, r_hip_pitch: 0.1868, r_knee: 0.642, r_ankle_pitch: 0.4612, r_ankle_roll: -0.0396}
- beat: 11
  pose: {head_pan: -0.0871, head_tilt: -0.1948, l_shoulder_pitch: 0.6104, l_shoulder_roll: 0.2317, l_elbow: 1.8593, r_shoulder_pitch: 1.4698, r_shoulder_roll: 0.2, r_elbow: 0.9356, l_hip_yaw: -0.265, l_hip_roll: 0.1183,
    l_hip_pitch: 0.5093, l_knee: 0.7544, l_ankle_pitch: 0.248, l_ankle_roll: -0.0608, r_hip_yaw: -0.2651, r_hip_roll: 0.0957, r_hip_pitch: 0.1834, r_knee: 0.6437, r_ankle_pitch: 0.4631, r_ankle_roll: -0.0382}
- beat: 11.125
  pose: {head_pan: -0.0877, head_tilt: -0.1951, l_shoulder_pitch: 0.606, l_shoulder_roll: 0.2277, l_elbow: 1.857, r_shoulder_pitch: 1.4668, r_shoulder_roll: 0.2, r_elbow: 0.9361, l_hip_yaw: -0.2561, l_hip_roll: 0.1134,
    l_hip_pitch: 0.5055, l_knee: 0.7531, l_ankle_pitch: 0.2494, l_ankle_roll: -0.0586, r_hip_yaw: -0.2561, r_hip_roll: 0.0918, r_hip_pitch: 0.1844, r_knee: 0.6455, r_ankle_pitch: 0.4629, r_ankle_roll: -0.0369}
- beat: 11.25
  pose: {head_pan: -0.0889, head_tilt: -0.1956, l_shoulder_pitch: 0.5985, l_shoulder_roll: 0.2226, l_elbow: 1.856, r_shoulder_pitch: 1.4636, r_shoulder_roll: 0.2, r_elbow: 0.9366, l_hip_yaw: -0.241, l_hip_roll: 0.1088,
    l_hip_pitch: 0.5027, l_knee: 0.7506, l_ankle_pitch: 0.2504, l_ankle_roll: -0.0561, r_hip_yaw: -0.2411, r_hip_roll: 0.0886, r_hip_pitch: 0.189, r_knee: 0.6473, r_ankle_pitch: 0.4607, r_ankle_roll: -0.0359}
- beat: 11.375
  pose: {head_pan: -0.0904, head_tilt: -0.1963, l_shoulder_pitch: 0.5906, l_shoulder_roll: 0.2199, l_elbow: 1.8551, r_shoulder_pitch: 1.4608, r_shoulder_roll: 0.2, r_elbow: 0.9365, l_hip_yaw: -0.2196, l_hip_roll: 0.1042,
    l_hip_pitch: 0.5003, l_knee: 0.7474, l_ankle_pitch: 0.2513, l_ankle_roll: -0.0534, r_hip_yaw: -0.2197, r_hip_roll: 0.0858, r_hip_pitch: 0.1965, r_knee: 0.649, r_ankle_pitch: 0.4567, r_ankle_roll: -0.035}
- beat: 11.5
  pose: {head_pan: -0.0917, head_tilt: -0.1967, l_shoulder_pitch: 0.5862, l_shoulder_roll: 0.2198, l_elbow: 1.8531, r_shoulder_pitch: 1.4584, r_shoulder_roll: 0.2, r_elbow: 0.9359, l_hip_yaw: -0.1945, l_hip_roll: 0.0997,
    l_hip_pitch: 0.4979, l_knee: 0.7439, l_ankle_pitch: 0.2525, l_ankle_roll: -0.0507, r_hip_yaw: -0.1946, r_hip_roll: 0.0832, r_hip_pitch: 0.2056, r_knee: 0.6507, r_ankle_pitch: 0.4516, r_ankle_roll: -0.0342}
- beat: 11.625
  pose: {head_pan: -0.0926, head_tilt: -0.1966, l_shoulder_pitch: 0.5867, l_shoulder_roll: 0.2193, l_elbow: 1.8502, r_shoulder_pitch: 1.4571, r_shoulder_roll: 0.2, r_elbow: 0.9362, l_hip_yaw: -0.1667, l_hip_roll: 0.0954,
    l_hip_pitch: 0.4966, l_knee: 0.7397, l_ankle_pitch: 0.2531, l_ankle_roll: -0.048, r_hip_yaw: -0.1669, r_hip_roll: 0.0808, r_hip_pitch: 0.2168, r_knee: 0.6522, r_ankle_pitch: 0.4453, r_ankle_roll: -0.0334}
- beat: 11.75
  pose: {head_pan: -0.0928, head_tilt: -0.1958, l_shoulder_pitch: 0.5883, l_shoulder_roll: 0.2173, l_elbow: 1.8484, r_shoulder_pitch: 1.458, r_shoulder_roll: 0.2, r_elbow: 0.9374, l_hip_yaw: -0.1373, l_hip_roll: 0.0903,
    l_hip_pitch: 0.4962, l_knee: 0.7342, l_ankle_pitch: 0.2527, l_ankle_roll: -0.0451, r_hip_yaw: -0.1375, r_hip_roll: 0.0774, r_hip_pitch: 0.2305, r_knee: 0.6539, r_ankle_pitch: 0.4381, r_ankle_roll: -0.0322}
- beat: 11.875
  pose: {head_pan: -0.0929, head_tilt: -0.1942, l_shoulder_pitch: 0.5917, l_shoulder_roll: 0.2154, l_elbow: 1.848, r_shoulder_pitch: 1.4624, r_shoulder_roll: 0.2, r_elbow: 0.9391, l_hip_yaw: -0.1055, l_hip_roll: 0.0835,
    l_hip_pitch: 0.4962, l_knee: 0.7271, l_ankle_pitch: 0.2514, l_ankle_roll: -0.0416, r_hip_yaw: -0.1057, r_hip_roll: 0.0721, r_hip_pitch: 0.2464, r_knee: 0.6562, r_ankle_pitch: 0.4303, r_ankle_roll: -0.0301}
- beat: 12
  pose: {head_pan: -0.0934, head_tilt: -0.1927, l_shoulder_pitch: 0.6002, l_shoulder_roll: 0.2155, l_elbow: 1.8465, r_shoulder_pitch: 1.4695, r_shoulder_roll: 0.2, r_elbow: 0.9406, l_hip_yaw: -0.0724, l_hip_roll: 0.0766,
    l_hip_pitch: 0.4957, l_knee: 0.7204, l_ankle_pitch: 0.2508, l_ankle_roll: -0.0381, r_hip_yaw: -0.0727, r_hip_roll: 0.0664, r_hip_pitch: 0.2622, r_knee: 0.6585, r_ankle_pitch: 0.4223, r_ankle_roll: -0.0278}
- beat: 12.125
  pose: {head_pan: -0.0946, head_tilt: -0.1932, l_shoulder_pitch: 0.6146, l_shoulder_roll: 0.2172, l_elbow: 1.842, r_shoulder_pitch: 1.4784, r_shoulder_roll: 0.2, r_elbow: 0.9406, l_hip_yaw: -0.0394, l_hip_roll: 0.071,
    l_hip_pitch: 0.4934, l_knee: 0.7163, l_ankle_pitch: 0.2524, l_ankle_roll: -0.0352, r_hip_yaw: -0.0397, r_hip_roll: 0.0615, r_hip_pitch: 0.2746, r_knee: 0.6601, r_ankle_pitch: 0.4149, r_ankle_roll: -0.0257}
- beat: 12.25
  pose: {head_pan: -0.0958, head_tilt: -0.1954, l_shoulder_pitch: 0.629, l_shoulder_roll: 0.2179, l_elbow: 1.8355, r_shoulder_pitch: 1.4867, r_shoulder_roll: 0.2, r_elbow: 0.9381, l_hip_yaw: -0.0079, l_hip_roll: 0.0667,
    l_hip_pitch: 0.4884, l_knee: 0.7151, l_ankle_pitch: 0.2566, l_ankle_roll: -0.0329, r_hip_yaw: -0.0081, r_hip_roll: 0.0576, r_hip_pitch: 0.2821, r_knee: 0.6612, r_ankle_pitch: 0.4091, r_ankle_roll: -0.0239}
- beat: 12.375
  pose: {head_pan: -0.0963, head_tilt: -0.1982, l_shoulder_pitch: 0.6377, l_shoulder_roll: 0.2156, l_elbow: 1.8293, r_shoulder_pitch: 1.4911, r_shoulder_roll: 0.2, r_elbow: 0.9334, l_hip_yaw: 0.0203, l_hip_roll: 0.063,
    l_hip_pitch: 0.4803, l_knee: 0.7159, l_ankle_pitch: 0.263, l_ankle_roll: -0.031, r_hip_yaw: 0.0201, r_hip_roll: 0.054, r_hip_pitch: 0.2845, r_knee: 0.6626, r_ankle_pitch: 0.4055, r_ankle_roll: -0.022}
- beat: 12.5
  pose: {head_pan: -0.0964, head_tilt: -0.2001, l_shoulder_pitch: 0.6408, l_shoulder_roll: 0.2121, l_elbow: 1.8247, r_shoulder_pitch: 1.4908, r_shoulder_roll: 0.2, r_elbow: 0.9283, l_hip_yaw: 0.0441, l_hip_roll: 0.06,
    l_hip_pitch: 0.4712, l_knee: 0.7174, l_ankle_pitch: 0.2698, l_ankle_roll: -0.0295, r_hip_yaw: 0.0438, r_hip_roll: 0.0508, r_hip_pitch: 0.2841, r_knee: 0.6643, r_ankle_pitch: 0.4038, r_ankle_roll: -0.0203}
- beat: 12.625
  pose: {head_pan: -0.0965, head_tilt: -0.2008, l_shoulder_pitch: 0.6415, l_shoulder_roll: 0.2099, l_elbow: 1.8219, r_shoulder_pitch: 1.4884, r_shoulder_roll: 0.2, r_elbow: 0.924, l_hip_yaw: 0.0611, l_hip_roll: 0.0585,
    l_hip_pitch: 0.4641, l_knee: 0.7192, l_ankle_pitch: 0.2753, l_ankle_roll: -0.0287, r_hip_yaw: 0.061, r_hip_roll: 0.0491, r_hip_pitch: 0.2827, r_knee: 0.6653, r_ankle_pitch: 0.4028, r_ankle_roll: -0.0192}
- beat: 12.75
  pose: {head_pan: -0.0967, head_tilt: -0.2003, l_shoulder_pitch: 0.6434, l_shoulder_roll: 0.2082, l_elbow: 1.8203, r_shoulder_pitch: 1.4883, r_shoulder_roll: 0.2, r_elbow: 0.9209, l_hip_yaw: 0.0694, l_hip_roll: 0.0589,
    l_hip_pitch: 0.4609, l_knee: 0.7207, l_ankle_pitch: 0.2783, l_ankle_roll: -0.0286, r_hip_yaw: 0.0692, r_hip_roll: 0.0493, r_hip_pitch: 0.2818, r_knee: 0.6653, r_ankle_pitch: 0.402, r_ankle_roll: -0.019}
- beat: 12.875
  pose: {head_pan: -0.0969, head_tilt: -0.199, l_shoulder_pitch: 0.6468, l_shoulder_roll: 0.2043, l_elbow: 1.8203, r_shoulder_pitch: 1.4904, r_shoulder_roll: 0.2, r_elbow: 0.92, l_hip_yaw: 0.0669, l_hip_roll: 0.0602,
    l_hip_pitch: 0.462, l_knee: 0.7214, l_ankle_pitch: 0.2781, l_ankle_roll: -0.0291, r_hip_yaw: 0.0668, r_hip_roll: 0.0506, r_hip_pitch: 0.2812, r_knee: 0.6646, r_ankle_pitch: 0.402, r_ankle_roll: -0.0195}
- beat: 13
  pose: {head_pan: -0.0969, head_tilt: -0.1965, l_shoulder_pitch: 0.6484, l_shoulder_roll: 0.1976, l_elbow: 1.8228, r_shoulder_pitch: 1.4917, r_shoulder_roll: 0.2, r_elbow: 0.9213, l_hip_yaw: 0.053, l_hip_roll: 0.0616,
    l_hip_pitch: 0.4669, l_knee: 0.7208, l_ankle_pitch: 0.2744, l_ankle_roll: -0.0297, r_hip_yaw: 0.0528, r_hip_roll: 0.0522, r_hip_pitch: 0.2809, r_knee: 0.6637, r_ankle_pitch: 0.4032, r_ankle_roll: -0.0203}
- beat: 13.125
  pose: {head_pan: -0.0967, head_tilt: -0.1931, l_shoulder_pitch: 0.6451, l_shoulder_roll: 0.1918, l_elbow: 1.8269, r_shoulder_pitch: 1.4892, r_shoulder_roll: 0.2, r_elbow: 0.9229, l_hip_yaw: 0.029, l_hip_roll: 0.0629,
    l_hip_pitch: 0.4746, l_knee: 0.7188, l_ankle_pitch: 0.2678, l_ankle_roll: -0.0305, r_hip_yaw: 0.0288, r_hip_roll: 0.0538, r_hip_pitch: 0.2806, r_knee: 0.663, r_ankle_pitch: 0.4059, r_ankle_roll: -0.0214}
- beat: 13.25
  pose: {head_pan: -0.0964, head_tilt: -0.1893, l_shoulder_pitch: 0.6353, l_shoulder_roll: 0.1899, l_elbow: 1.8312, r_shoulder_pitch: 1.4812, r_shoulder_roll: 0.2, r_elbow: 0.9229, l_hip_yaw: -0.0042, l_hip_roll: 0.0648,
    l_hip_pitch: 0.4844, l_knee: 0.7157, l_ankle_pitch: 0.2587, l_ankle_roll: -0.0318, r_hip_yaw: -0.0044, r_hip_roll: 0.0556, r_hip_pitch: 0.2798, r_knee: 0.6626, r_ankle_pitch: 0.4101, r_ankle_roll: -0.0227}
- beat: 13.375
  pose: {head_pan: -0.096, head_tilt: -0.1859, l_shoulder_pitch: 0.6211, l_shoulder_roll: 0.1896, l_elbow: 1.8354, r_shoulder_pitch: 1.4702, r_shoulder_roll: 0.2, r_elbow: 0.9217, l_hip_yaw: -0.0425, l_hip_roll: 0.0672,
    l_hip_pitch: 0.4953, l_knee: 0.7118, l_ankle_pitch: 0.2482, l_ankle_roll: -0.0336, r_hip_yaw: -0.0428, r_hip_roll: 0.0577, r_hip_pitch: 0.2788, r_knee: 0.6625, r_ankle_pitch: 0.4153, r_ankle_roll: -0.0241}
- beat: 13.5
  pose: {head_pan: -0.0953, head_tilt: -0.1837, l_shoulder_pitch: 0.6061, l_shoulder_roll: 0.1865, l_elbow: 1.8407, r_shoulder_pitch: 1.4601, r_shoulder_roll: 0.2, r_elbow: 0.9214, l_hip_yaw: -0.0828, l_hip_roll: 0.0699,
    l_hip_pitch: 0.5064, l_knee: 0.707, l_ankle_pitch: 0.2369, l_ankle_roll: -0.0357, r_hip_yaw: -0.0832, r_hip_roll: 0.0595, r_hip_pitch: 0.278, r_knee: 0.6628, r_ankle_pitch: 0.421, r_ankle_roll: -0.0252}
- beat: 13.625
  pose: {head_pan: -0.0944, head_tilt: -0.1826, l_shoulder_pitch: 0.5942, l_shoulder_roll: 0.18, l_elbow: 1.8484, r_shoulder_pitch: 1.4529, r_shoulder_roll: 0.2, r_elbow: 0.9235, l_hip_yaw: -0.1212, l_hip_roll: 0.0726,
    l_hip_pitch: 0.5164, l_knee: 0.7021, l_ankle_pitch: 0.2261, l_ankle_roll: -0.0377, r_hip_yaw: -0.1217, r_hip_roll: 0.0607, r_hip_pitch: 0.2771, r_knee: 0.6636, r_ankle_pitch: 0.4268, r_ankle_roll: -0.0259}
- beat: 13.75
  pose: {head_pan: -0.0933, head_tilt: -0.1829, l_shoulder_pitch: 0.5867, l_shoulder_roll: 0.1742, l_elbow: 1.8593, r_shoulder_pitch: 1.4501, r_shoulder_roll: 0.2, r_elbow: 0.9273, l_hip_yaw: -0.1535, l_hip_roll: 0.0747,
    l_hip_pitch: 0.5232, l_knee: 0.6985, l_ankle_pitch: 0.218, l_ankle_roll: -0.0395, r_hip_yaw: -0.154, r_hip_roll: 0.0613, r_hip_pitch: 0.2747, r_knee: 0.6646, r_ankle_pitch: 0.4325, r_ankle_roll: -0.0261}
- beat: 13.875
  pose: {head_pan: -0.0922, head_tilt: -0.1838, l_shoulder_pitch: 0.5818, l_shoulder_roll: 0.1731, l_elbow: 1.8715, r_shoulder_pitch: 1.4505, r_shoulder_roll: 0.2, r_elbow: 0.9311, l_hip_yaw: -0.1787, l_hip_roll: 0.0765,
    l_hip_pitch: 0.5265, l_knee: 0.6971, l_ankle_pitch: 0.2133, l_ankle_roll: -0.0411, r_hip_yaw: -0.1794, r_hip_roll: 0.0617, r_hip_pitch: 0.2701, r_knee: 0.6653, r_ankle_pitch: 0.4379, r_ankle_roll: -0.0263}
- beat: 14
  pose: {head_pan: -0.0914, head_tilt: -0.1849, l_shoulder_pitch: 0.5795, l_shoulder_roll: 0.1754, l_elbow: 1.8836, r_shoulder_pitch: 1.4529, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: -0.1952, l_hip_roll: 0.0782,
    l_hip_pitch: 0.5256, l_knee: 0.6993, l_ankle_pitch: 0.2135, l_ankle_roll: -0.0424, r_hip_yaw: -0.1959, r_hip_roll: 0.0624, r_hip_pitch: 0.2622, r_knee: 0.6651, r_ankle_pitch: 0.4426, r_ankle_roll: -0.0265}
- beat: 14.125
  pose: {head_pan: -0.0912, head_tilt: -0.1858, l_shoulder_pitch: 0.5785, l_shoulder_roll: 0.1773, l_elbow: 1.8943, r_shoulder_pitch: 1.4567, r_shoulder_roll: 0.2, r_elbow: 0.9395, l_hip_yaw: -0.2057, l_hip_roll: 0.0804,
    l_hip_pitch: 0.5217, l_knee: 0.7049, l_ankle_pitch: 0.2175, l_ankle_roll: -0.0436, r_hip_yaw: -0.2062, r_hip_roll: 0.0638, r_hip_pitch: 0.2513, r_knee: 0.6639, r_ankle_pitch: 0.4468, r_ankle_roll: -0.0269}
- beat: 14.25
  pose: {head_pan: -0.0912, head_tilt: -0.1858, l_shoulder_pitch: 0.5795, l_shoulder_roll: 0.1794, l_elbow: 1.9022, r_shoulder_pitch: 1.4634, r_shoulder_roll: 0.2, r_elbow: 0.9424, l_hip_yaw: -0.2103, l_hip_roll: 0.0834,
    l_hip_pitch: 0.5157, l_knee: 0.7134, l_ankle_pitch: 0.2247, l_ankle_roll: -0.0449, r_hip_yaw: -0.2107, r_hip_roll: 0.0664, r_hip_pitch: 0.2382, r_knee: 0.6615, r_ankle_pitch: 0.4503, r_ankle_roll: -0.0278}
- beat: 14.375
  pose: {head_pan: -0.0914, head_tilt: -0.185, l_shoulder_pitch: 0.5829, l_shoulder_roll: 0.1831, l_elbow: 1.9057, r_shoulder_pitch: 1.4699, r_shoulder_roll: 0.2, r_elbow: 0.9435, l_hip_yaw: -0.2111, l_hip_roll: 0.0872,
    l_hip_pitch: 0.5087, l_knee: 0.7235, l_ankle_pitch: 0.2338, l_ankle_roll: -0.0463, r_hip_yaw: -0.2114, r_hip_roll: 0.07, r_hip_pitch: 0.2245, r_knee: 0.6585, r_ankle_pitch: 0.453, r_ankle_roll: -0.0291}
- beat: 14.5
  pose: {head_pan: -0.0916, head_tilt: -0.1849, l_shoulder_pitch: 0.589, l_shoulder_roll: 0.187, l_elbow: 1.9029, r_shoulder_pitch: 1.4719, r_shoulder_roll: 0.2, r_elbow: 0.9424, l_hip_yaw: -0.2096, l_hip_roll: 0.0923,
    l_hip_pitch: 0.502, l_knee: 0.7345, l_ankle_pitch: 0.2434, l_ankle_roll: -0.0481, r_hip_yaw: -0.2098, r_hip_roll: 0.0751, r_hip_pitch: 0.2112, r_knee: 0.6549, r_ankle_pitch: 0.4547, r_ankle_roll: -0.0309}
- beat: 14.625
  pose: {head_pan: -0.0915, head_tilt: -0.1859, l_shoulder_pitch: 0.5953, l_shoulder_roll: 0.1892, l_elbow: 1.8961, r_shoulder_pitch: 1.4715, r_shoulder_roll: 0.2, r_elbow: 0.9406, l_hip_yaw: -0.2077, l_hip_roll: 0.0985,
    l_hip_pitch: 0.4979, l_knee: 0.7442, l_ankle_pitch: 0.2514, l_ankle_roll: -0.0503, r_hip_yaw: -0.2078, r_hip_roll: 0.0813, r_hip_pitch: 0.201, r_knee: 0.6511, r_ankle_pitch: 0.4552, r_ankle_roll: -0.0331}
- beat: 14.75
  pose: {head_pan: -0.0905, head_tilt: -0.1871, l_shoulder_pitch: 0.6001, l_shoulder_roll: 0.1898, l_elbow: 1.8878, r_shoulder_pitch: 1.4735, r_shoulder_roll: 0.2, r_elbow: 0.9382, l_hip_yaw: -0.2065, l_hip_roll: 0.1037,
    l_hip_pitch: 0.4979, l_knee: 0.7491, l_ankle_pitch: 0.2547, l_ankle_roll: -0.0522, r_hip_yaw: -0.2065, r_hip_roll: 0.0864, r_hip_pitch: 0.1976, r_knee: 0.6484, r_ankle_pitch: 0.4543, r_ankle_roll: -0.0349}
- beat: 14.875
  pose: {head_pan: -0.0888, head_tilt: -0.1873, l_shoulder_pitch: 0.6052, l_shoulder_roll: 0.1898, l_elbow: 1.8789, r_shoulder_pitch: 1.4769, r_shoulder_roll: 0.2, r_elbow: 0.9353, l_hip_yaw: -0.2063, l_hip_roll: 0.1063,
    l_hip_pitch: 0.5013, l_knee: 0.7484, l_ankle_pitch: 0.253, l_ankle_roll: -0.0532, r_hip_yaw: -0.2064, r_hip_roll: 0.089, r_hip_pitch: 0.2009, r_knee: 0.6474, r_ankle_pitch: 0.4524, r_ankle_roll: -0.0358}
- beat: 15
  pose: {head_pan: -0.0877, head_tilt: -0.1868, l_shoulder_pitch: 0.6116, l_shoulder_roll: 0.191, l_elbow: 1.8708, r_shoulder_pitch: 1.4782, r_shoulder_roll: 0.2, r_elbow: 0.934, l_hip_yaw: -0.2065, l_hip_roll: 0.1072,
    l_hip_pitch: 0.5071, l_knee: 0.7439, l_ankle_pitch: 0.2479, l_ankle_roll: -0.0535, r_hip_yaw: -0.2067, r_hip_roll: 0.0898, r_hip_pitch: 0.2087, r_knee: 0.6475, r_ankle_pitch: 0.4498, r_ankle_roll: -0.0361}
- beat: 15.125
  pose: {head_pan: -0.0877, head_tilt: -0.1868, l_shoulder_pitch: 0.6157, l_shoulder_roll: 0.1947, l_elbow: 1.8655, r_shoulder_pitch: 1.4772, r_shoulder_roll: 0.2, r_elbow: 0.9341, l_hip_yaw: -0.2053, l_hip_roll: 0.1079,
    l_hip_pitch: 0.5136, l_knee: 0.7385, l_ankle_pitch: 0.2421, l_ankle_roll: -0.0538, r_hip_yaw: -0.2056, r_hip_roll: 0.0906, r_hip_pitch: 0.2183, r_knee: 0.6477, r_ankle_pitch: 0.4465, r_ankle_roll: -0.0365}
- beat: 15.25
  pose: {head_pan: -0.0886, head_tilt: -0.1876, l_shoulder_pitch: 0.615, l_shoulder_roll: 0.1989, l_elbow: 1.8628, r_shoulder_pitch: 1.4761, r_shoulder_roll: 0.2, r_elbow: 0.9328, l_hip_yaw: -0.2019, l_hip_roll: 0.1092,
    l_hip_pitch: 0.5193, l_knee: 0.7343, l_ankle_pitch: 0.2376, l_ankle_roll: -0.0541, r_hip_yaw: -0.2023, r_hip_roll: 0.0921, r_hip_pitch: 0.2269, r_knee: 0.6473, r_ankle_pitch: 0.443, r_ankle_roll: -0.037}
- beat: 15.375
  pose: {head_pan: -0.0899, head_tilt: -0.1876, l_shoulder_pitch: 0.612, l_shoulder_roll: 0.2002, l_elbow: 1.8614, r_shoulder_pitch: 1.4759, r_shoulder_roll: 0.2, r_elbow: 0.9301, l_hip_yaw: -0.1973, l_hip_roll: 0.111,
    l_hip_pitch: 0.5237, l_knee: 0.7319, l_ankle_pitch: 0.235, l_ankle_roll: -0.0546, r_hip_yaw: -0.1977, r_hip_roll: 0.0942, r_hip_pitch: 0.2336, r_knee: 0.6465, r_ankle_pitch: 0.4396, r_ankle_roll: -0.0378}
- beat: 15.5
  pose: {head_pan: -0.0911, head_tilt: -0.1863, l_shoulder_pitch: 0.6108, l_shoulder_roll: 0.1999, l_elbow: 1.8597, r_shoulder_pitch: 1.4765, r_shoulder_roll: 0.2, r_elbow: 0.9284, l_hip_yaw: -0.1927, l_hip_roll: 0.1129,
    l_hip_pitch: 0.5269, l_knee: 0.7308, l_ankle_pitch: 0.2336, l_ankle_roll: -0.0551, r_hip_yaw: -0.1932, r_hip_roll: 0.0963, r_hip_pitch: 0.2384, r_knee: 0.6454, r_ankle_pitch: 0.4367, r_ankle_roll: -0.0385}
- beat: 15.625
  pose: {head_pan: -0.0916, head_tilt: -0.1845, l_shoulder_pitch: 0.6129, l_shoulder_roll: 0.2015, l_elbow: 1.8553, r_shoulder_pitch: 1.4767, r_shoulder_roll: 0.2, r_elbow: 0.9274, l_hip_yaw: -0.189, l_hip_roll: 0.1143,
    l_hip_pitch: 0.528, l_knee: 0.7312, l_ankle_pitch: 0.2338, l_ankle_roll: -0.0555, r_hip_yaw: -0.1896, r_hip_roll: 0.098, r_hip_pitch: 0.24, r_knee: 0.6445, r_ankle_pitch: 0.4351, r_ankle_roll: -0.0391}
- beat: 15.75
  pose: {head_pan: -0.0917, head_tilt: -0.1837, l_shoulder_pitch: 0.6156, l_shoulder_roll: 0.206, l_elbow: 1.8487, r_shoulder_pitch: 1.4747, r_shoulder_roll: 0.2, r_elbow: 0.9262, l_hip_yaw: -0.1864, l_hip_roll: 0.1152,
    l_hip_pitch: 0.5264, l_knee: 0.7333, l_ankle_pitch: 0.2361, l_ankle_roll: -0.0558, r_hip_yaw: -0.1868, r_hip_roll: 0.099, r_hip_pitch: 0.238, r_knee: 0.6439, r_ankle_pitch: 0.4349, r_ankle_roll: -0.0396}
- beat: 15.875
  pose: {head_pan: -0.0915, head_tilt: -0.1836, l_shoulder_pitch: 0.6153, l_shoulder_roll: 0.2112, l_elbow: 1.8432, r_shoulder_pitch: 1.4691, r_shoulder_roll: 0.2, r_elbow: 0.9269, l_hip_yaw: -0.184, l_hip_roll: 0.1159,
    l_hip_pitch: 0.5228, l_knee: 0.7372, l_ankle_pitch: 0.2401, l_ankle_roll: -0.056, r_hip_yaw: -0.1844, r_hip_roll: 0.0999, r_hip_pitch: 0.233, r_knee: 0.6432, r_ankle_pitch: 0.4358, r_ankle_roll: -0.0399}
- beat: 16
  pose: {head_pan: -0.0914, head_tilt: -0.1836, l_shoulder_pitch: 0.6125, l_shoulder_roll: 0.2146, l_elbow: 1.8408, r_shoulder_pitch: 1.4627, r_shoulder_roll: 0.2, r_elbow: 0.9295, l_hip_yaw: -0.1817, l_hip_roll: 0.1164,
    l_hip_pitch: 0.5194, l_knee: 0.7406, l_ankle_pitch: 0.2438, l_ankle_roll: -0.0561, r_hip_yaw: -0.1821, r_hip_roll: 0.1005, r_hip_pitch: 0.2285, r_knee: 0.6427, r_ankle_pitch: 0.4367, r_ankle_roll: -0.0402}
