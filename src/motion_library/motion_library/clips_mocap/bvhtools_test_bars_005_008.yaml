# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_005_008
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 5-8, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0433, head_tilt: -0.1518, l_shoulder_pitch: 0.7095, l_shoulder_roll: 0.7197, l_elbow: 0.7817, r_shoulder_pitch: 1.1979, r_shoulder_roll: -0.2396, r_elbow: 1.9613, l_hip_yaw: -0.0671,
    l_hip_roll: 0.0184, l_hip_pitch: 0.4658, l_knee: 0.6438, l_ankle_pitch: 0.2439, l_ankle_roll: -0.0383, r_hip_yaw: -0.0713, r_hip_roll: -0.0449, r_hip_pitch: 0.3813, r_knee: 0.7082, r_ankle_pitch: 0.3929,
    r_ankle_roll: 0.0252}
- beat: 0.125
  pose: {head_pan: -0.0422, head_tilt: -0.155, l_shoulder_pitch: 0.7424, l_shoulder_roll: 0.7442, l_elbow: 0.7947, r_shoulder_pitch: 1.247, r_shoulder_roll: -0.2437, r_elbow: 1.9852, l_hip_yaw: -0.0626,
    l_hip_roll: 0.0133, l_hip_pitch: 0.4572, l_knee: 0.6444, l_ankle_pitch: 0.2478, l_ankle_roll: -0.0367, r_hip_yaw: -0.0664, r_hip_roll: -0.05, r_hip_pitch: 0.3759, r_knee: 0.7119, r_ankle_pitch: 0.3967,
    r_ankle_roll: 0.0268}
- beat: 0.25
  pose: {head_pan: -0.0413, head_tilt: -0.1591, l_shoulder_pitch: 0.7687, l_shoulder_roll: 0.7687, l_elbow: 0.8076, r_shoulder_pitch: 1.2829, r_shoulder_roll: -0.245, r_elbow: 2.0002, l_hip_yaw: -0.0567,
    l_hip_roll: 0.0085, l_hip_pitch: 0.449, l_knee: 0.6451, l_ankle_pitch: 0.2518, l_ankle_roll: -0.0352, r_hip_yaw: -0.0603, r_hip_roll: -0.0548, r_hip_pitch: 0.3712, r_knee: 0.7153, r_ankle_pitch: 0.3999,
    r_ankle_roll: 0.0282}
- beat: 0.375
  pose: {head_pan: -0.0406, head_tilt: -0.1638, l_shoulder_pitch: 0.7865, l_shoulder_roll: 0.7911, l_elbow: 0.8215, r_shoulder_pitch: 1.2993, r_shoulder_roll: -0.2449, r_elbow: 2.0066, l_hip_yaw: -0.0498,
    l_hip_roll: 0.0038, l_hip_pitch: 0.441, l_knee: 0.6456, l_ankle_pitch: 0.2558, l_ankle_roll: -0.0336, r_hip_yaw: -0.053, r_hip_roll: -0.0594, r_hip_pitch: 0.3671, r_knee: 0.7185, r_ankle_pitch: 0.4027,
    r_ankle_roll: 0.0296}
- beat: 0.5
  pose: {head_pan: -0.0403, head_tilt: -0.1681, l_shoulder_pitch: 0.7971, l_shoulder_roll: 0.8103, l_elbow: 0.8362, r_shoulder_pitch: 1.3037, r_shoulder_roll: -0.2454, r_elbow: 2.0107, l_hip_yaw: -0.0422,
    l_hip_roll: -0.0011, l_hip_pitch: 0.4331, l_knee: 0.6459, l_ankle_pitch: 0.2596, l_ankle_roll: -0.032, r_hip_yaw: -0.0452, r_hip_roll: -0.0642, r_hip_pitch: 0.3634, r_knee: 0.7218, r_ankle_pitch: 0.4053,
    r_ankle_roll: 0.0312}
- beat: 0.625
  pose: {head_pan: -0.0401, head_tilt: -0.1716, l_shoulder_pitch: 0.8014, l_shoulder_roll: 0.8257, l_elbow: 0.8495, r_shoulder_pitch: 1.3014, r_shoulder_roll: -0.2476, r_elbow: 2.0131, l_hip_yaw: -0.034,
    l_hip_roll: -0.0061, l_hip_pitch: 0.4259, l_knee: 0.6459, l_ankle_pitch: 0.263, l_ankle_roll: -0.0302, r_hip_yaw: -0.0367, r_hip_roll: -0.0693, r_hip_pitch: 0.3608, r_knee: 0.7251, r_ankle_pitch: 0.4074,
    r_ankle_roll: 0.033}
- beat: 0.75
  pose: {head_pan: -0.0399, head_tilt: -0.1748, l_shoulder_pitch: 0.8038, l_shoulder_roll: 0.8389, l_elbow: 0.8583, r_shoulder_pitch: 1.301, r_shoulder_roll: -0.251, r_elbow: 2.0132, l_hip_yaw: -0.0253,
    l_hip_roll: -0.0111, l_hip_pitch: 0.4195, l_knee: 0.6454, l_ankle_pitch: 0.2659, l_ankle_roll: -0.0284, r_hip_yaw: -0.0278, r_hip_roll: -0.0742, r_hip_pitch: 0.3595, r_knee: 0.7283, r_ankle_pitch: 0.409,
    r_ankle_roll: 0.0347}
- beat: 0.875
  pose: {head_pan: -0.0395, head_tilt: -0.1793, l_shoulder_pitch: 0.808, l_shoulder_roll: 0.851, l_elbow: 0.8593, r_shoulder_pitch: 1.3101, r_shoulder_roll: -0.2554, r_elbow: 2.009, l_hip_yaw: -0.0159,
    l_hip_roll: -0.0155, l_hip_pitch: 0.4146, l_knee: 0.6446, l_ankle_pitch: 0.2682, l_ankle_roll: -0.0268, r_hip_yaw: -0.0183, r_hip_roll: -0.0786, r_hip_pitch: 0.3596, r_knee: 0.7309, r_ankle_pitch: 0.4096,
    r_ankle_roll: 0.0363}
- beat: 1
  pose: {head_pan: -0.0389, head_tilt: -0.185, l_shoulder_pitch: 0.8143, l_shoulder_roll: 0.8621, l_elbow: 0.8566, r_shoulder_pitch: 1.3278, r_shoulder_roll: -0.2597, r_elbow: 2.0024, l_hip_yaw: -0.0066,
    l_hip_roll: -0.0191, l_hip_pitch: 0.4111, l_knee: 0.6437, l_ankle_pitch: 0.2698, l_ankle_roll: -0.0255, r_hip_yaw: -0.0089, r_hip_roll: -0.0823, r_hip_pitch: 0.361, r_knee: 0.733, r_ankle_pitch: 0.4093,
    r_ankle_roll: 0.0377}
- beat: 1.125
  pose: {head_pan: -0.0382, head_tilt: -0.1911, l_shoulder_pitch: 0.8209, l_shoulder_roll: 0.8697, l_elbow: 0.8562, r_shoulder_pitch: 1.3503, r_shoulder_roll: -0.2644, r_elbow: 1.9957, l_hip_yaw: 0.0019,
    l_hip_roll: -0.0218, l_hip_pitch: 0.4097, l_knee: 0.6426, l_ankle_pitch: 0.2705, l_ankle_roll: -0.0245, r_hip_yaw: -0.0005, r_hip_roll: -0.085, r_hip_pitch: 0.3637, r_knee: 0.7341, r_ankle_pitch: 0.4081,
    r_ankle_roll: 0.0387}
- beat: 1.25
  pose: {head_pan: -0.0375, head_tilt: -0.196, l_shoulder_pitch: 0.826, l_shoulder_roll: 0.8727, l_elbow: 0.8612, r_shoulder_pitch: 1.372, r_shoulder_roll: -0.2694, r_elbow: 1.991, l_hip_yaw: 0.0092, l_hip_roll: -0.0237,
    l_hip_pitch: 0.4101, l_knee: 0.6413, l_ankle_pitch: 0.2703, l_ankle_roll: -0.0236, r_hip_yaw: 0.0068, r_hip_roll: -0.0869, r_hip_pitch: 0.3677, r_knee: 0.7345, r_ankle_pitch: 0.4061, r_ankle_roll: 0.0396}
- beat: 1.375
  pose: {head_pan: -0.0368, head_tilt: -0.1993, l_shoulder_pitch: 0.8308, l_shoulder_roll: 0.8709, l_elbow: 0.8685, r_shoulder_pitch: 1.3911, r_shoulder_roll: -0.2746, r_elbow: 1.9888, l_hip_yaw: 0.0157,
    l_hip_roll: -0.0249, l_hip_pitch: 0.4126, l_knee: 0.6399, l_ankle_pitch: 0.2692, l_ankle_roll: -0.023, r_hip_yaw: 0.013, r_hip_roll: -0.0881, r_hip_pitch: 0.3731, r_knee: 0.7341, r_ankle_pitch: 0.4031,
    r_ankle_roll: 0.0403}
- beat: 1.5
  pose: {head_pan: -0.0363, head_tilt: -0.2018, l_shoulder_pitch: 0.8373, l_shoulder_roll: 0.8667, l_elbow: 0.8724, r_shoulder_pitch: 1.4087, r_shoulder_roll: -0.2784, r_elbow: 1.9882, l_hip_yaw: 0.0219,
    l_hip_roll: -0.0257, l_hip_pitch: 0.4163, l_knee: 0.6382, l_ankle_pitch: 0.2674, l_ankle_roll: -0.0225, r_hip_yaw: 0.019, r_hip_roll: -0.0889, r_hip_pitch: 0.3795, r_knee: 0.7332, r_ankle_pitch: 0.3994,
    r_ankle_roll: 0.0408}
- beat: 1.625
  pose: {head_pan: -0.036, head_tilt: -0.2043, l_shoulder_pitch: 0.846, l_shoulder_roll: 0.8625, l_elbow: 0.8703, r_shoulder_pitch: 1.4255, r_shoulder_roll: -0.2796, r_elbow: 1.9882, l_hip_yaw: 0.0284,
    l_hip_roll: -0.0261, l_hip_pitch: 0.4207, l_knee: 0.6365, l_ankle_pitch: 0.2654, l_ankle_roll: -0.0222, r_hip_yaw: 0.0253, r_hip_roll: -0.0894, r_hip_pitch: 0.3866, r_knee: 0.7319, r_ankle_pitch: 0.3952,
    r_ankle_roll: 0.0411}
- beat: 1.75
  pose: {head_pan: -0.0362, head_tilt: -0.2066, l_shoulder_pitch: 0.8547, l_shoulder_roll: 0.8595, l_elbow: 0.8644, r_shoulder_pitch: 1.4408, r_shoulder_roll: -0.2778, r_elbow: 1.9888, l_hip_yaw: 0.0356,
    l_hip_roll: -0.0262, l_hip_pitch: 0.4248, l_knee: 0.635, l_ankle_pitch: 0.2638, l_ankle_roll: -0.0221, r_hip_yaw: 0.0322, r_hip_roll: -0.0896, r_hip_pitch: 0.3933, r_knee: 0.7304, r_ankle_pitch: 0.3909,
    r_ankle_roll: 0.0413}
- beat: 1.875
  pose: {head_pan: -0.0368, head_tilt: -0.2081, l_shoulder_pitch: 0.8603, l_shoulder_roll: 0.8586, l_elbow: 0.8585, r_shoulder_pitch: 1.4535, r_shoulder_roll: -0.274, r_elbow: 1.9903, l_hip_yaw: 0.0432,
    l_hip_roll: -0.0258, l_hip_pitch: 0.4281, l_knee: 0.6343, l_ankle_pitch: 0.263, l_ankle_roll: -0.0222, r_hip_yaw: 0.0396, r_hip_roll: -0.0892, r_hip_pitch: 0.3989, r_knee: 0.7286, r_ankle_pitch: 0.3868,
    r_ankle_roll: 0.0413}
- beat: 2
  pose: {head_pan: -0.0376, head_tilt: -0.2087, l_shoulder_pitch: 0.861, l_shoulder_roll: 0.8599, l_elbow: 0.8556, r_shoulder_pitch: 1.4627, r_shoulder_roll: -0.2695, r_elbow: 1.9932, l_hip_yaw: 0.051,
    l_hip_roll: -0.0247, l_hip_pitch: 0.4305, l_knee: 0.6343, l_ankle_pitch: 0.263, l_ankle_roll: -0.0226, r_hip_yaw: 0.0472, r_hip_roll: -0.0882, r_hip_pitch: 0.4031, r_knee: 0.7266, r_ankle_pitch: 0.383,
    r_ankle_roll: 0.041}
- beat: 2.125
  pose: {head_pan: -0.0385, head_tilt: -0.2086, l_shoulder_pitch: 0.8588, l_shoulder_roll: 0.8619, l_elbow: 0.8563, r_shoulder_pitch: 1.4692, r_shoulder_roll: -0.2655, r_elbow: 1.9976, l_hip_yaw: 0.0578,
    l_hip_roll: -0.0229, l_hip_pitch: 0.4327, l_knee: 0.6348, l_ankle_pitch: 0.2634, l_ankle_roll: -0.0233, r_hip_yaw: 0.0539, r_hip_roll: -0.0864, r_hip_pitch: 0.4063, r_knee: 0.7242, r_ankle_pitch: 0.3795,
    r_ankle_roll: 0.0404}
- beat: 2.25
  pose: {head_pan: -0.0398, head_tilt: -0.2081, l_shoulder_pitch: 0.8582, l_shoulder_roll: 0.862, l_elbow: 0.8589, r_shoulder_pitch: 1.4735, r_shoulder_roll: -0.2634, r_elbow: 2.003, l_hip_yaw: 0.0622,
    l_hip_roll: -0.0202, l_hip_pitch: 0.4354, l_knee: 0.6357, l_ankle_pitch: 0.2636, l_ankle_roll: -0.0242, r_hip_yaw: 0.0582, r_hip_roll: -0.0837, r_hip_pitch: 0.4086, r_knee: 0.7215, r_ankle_pitch: 0.3763,
    r_ankle_roll: 0.0395}
- beat: 2.375
  pose: {head_pan: -0.0411, head_tilt: -0.2077, l_shoulder_pitch: 0.862, l_shoulder_roll: 0.8589, l_elbow: 0.8611, r_shoulder_pitch: 1.4764, r_shoulder_roll: -0.2631, r_elbow: 2.0078, l_hip_yaw: 0.0629,
    l_hip_roll: -0.0168, l_hip_pitch: 0.4385, l_knee: 0.6368, l_ankle_pitch: 0.2633, l_ankle_roll: -0.0253, r_hip_yaw: 0.0588, r_hip_roll: -0.0803, r_hip_pitch: 0.41, r_knee: 0.7187, r_ankle_pitch: 0.3739,
    r_ankle_roll: 0.0383}
- beat: 2.5
  pose: {head_pan: -0.0419, head_tilt: -0.2074, l_shoulder_pitch: 0.8699, l_shoulder_roll: 0.8527, l_elbow: 0.8626, r_shoulder_pitch: 1.4788, r_shoulder_roll: -0.2635, r_elbow: 2.0099, l_hip_yaw: 0.0584,
    l_hip_roll: -0.0129, l_hip_pitch: 0.4421, l_knee: 0.6379, l_ankle_pitch: 0.2622, l_ankle_roll: -0.0266, r_hip_yaw: 0.0542, r_hip_roll: -0.0763, r_hip_pitch: 0.41, r_knee: 0.7161, r_ankle_pitch: 0.3727,
    r_ankle_roll: 0.0369}
- beat: 2.625
  pose: {head_pan: -0.0419, head_tilt: -0.207, l_shoulder_pitch: 0.8784, l_shoulder_roll: 0.8455, l_elbow: 0.8643, r_shoulder_pitch: 1.482, r_shoulder_roll: -0.2632, r_elbow: 2.0098, l_hip_yaw: 0.0491,
    l_hip_roll: -0.009, l_hip_pitch: 0.4458, l_knee: 0.6387, l_ankle_pitch: 0.2604, l_ankle_roll: -0.0279, r_hip_yaw: 0.0448, r_hip_roll: -0.0721, r_hip_pitch: 0.409, r_knee: 0.7141, r_ankle_pitch: 0.3728,
    r_ankle_roll: 0.0353}
- beat: 2.75
  pose: {head_pan: -0.0413, head_tilt: -0.2062, l_shoulder_pitch: 0.884, l_shoulder_roll: 0.8402, l_elbow: 0.8667, r_shoulder_pitch: 1.4869, r_shoulder_roll: -0.2614, r_elbow: 2.0093, l_hip_yaw: 0.0345,
    l_hip_roll: -0.0053, l_hip_pitch: 0.4497, l_knee: 0.6389, l_ankle_pitch: 0.2575, l_ankle_roll: -0.0293, r_hip_yaw: 0.0302, r_hip_roll: -0.0682, r_hip_pitch: 0.407, r_knee: 0.7131, r_ankle_pitch: 0.3746,
    r_ankle_roll: 0.0337}
- beat: 2.875
  pose: {head_pan: -0.0403, head_tilt: -0.2052, l_shoulder_pitch: 0.8853, l_shoulder_roll: 0.8387, l_elbow: 0.8696, r_shoulder_pitch: 1.493, r_shoulder_roll: -0.2581, r_elbow: 2.0103, l_hip_yaw: 0.0167,
    l_hip_roll: -0.0021, l_hip_pitch: 0.4537, l_knee: 0.6384, l_ankle_pitch: 0.254, l_ankle_roll: -0.0307, r_hip_yaw: 0.0124, r_hip_roll: -0.0648, r_hip_pitch: 0.4046, r_knee: 0.7127, r_ankle_pitch: 0.3775,
    r_ankle_roll: 0.0322}
- beat: 3
  pose: {head_pan: -0.0393, head_tilt: -0.2046, l_shoulder_pitch: 0.8807, l_shoulder_roll: 0.8424, l_elbow: 0.8721, r_shoulder_pitch: 1.4999, r_shoulder_roll: -0.2533, r_elbow: 2.0133, l_hip_yaw: -0.0038,
    l_hip_roll: 0.0008, l_hip_pitch: 0.4577, l_knee: 0.6374, l_ankle_pitch: 0.2499, l_ankle_roll: -0.0321, r_hip_yaw: -0.0082, r_hip_roll: -0.0619, r_hip_pitch: 0.4019, r_knee: 0.713, r_ankle_pitch: 0.3814,
    r_ankle_roll: 0.0308}
- beat: 3.125
  pose: {head_pan: -0.0384, head_tilt: -0.2041, l_shoulder_pitch: 0.8726, l_shoulder_roll: 0.8494, l_elbow: 0.8733, r_shoulder_pitch: 1.507, r_shoulder_roll: -0.2479, r_elbow: 2.0166, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0035, l_hip_pitch: 0.4616, l_knee: 0.6361, l_ankle_pitch: 0.2455, l_ankle_roll: -0.0335, r_hip_yaw: -0.0301, r_hip_roll: -0.0593, r_hip_pitch: 0.399, r_knee: 0.7137, r_ankle_pitch: 0.3859,
    r_ankle_roll: 0.0294}
- beat: 3.25
  pose: {head_pan: -0.0378, head_tilt: -0.2039, l_shoulder_pitch: 0.8632, l_shoulder_roll: 0.8589, l_elbow: 0.8719, r_shoulder_pitch: 1.5141, r_shoulder_roll: -0.2415, r_elbow: 2.0183, l_hip_yaw: -0.0483,
    l_hip_roll: 0.006, l_hip_pitch: 0.4654, l_knee: 0.6346, l_ankle_pitch: 0.241, l_ankle_roll: -0.035, r_hip_yaw: -0.0528, r_hip_roll: -0.0571, r_hip_pitch: 0.3959, r_knee: 0.7147, r_ankle_pitch: 0.3908,
    r_ankle_roll: 0.0282}
- beat: 3.375
  pose: {head_pan: -0.0374, head_tilt: -0.2038, l_shoulder_pitch: 0.8551, l_shoulder_roll: 0.8681, l_elbow: 0.8685, r_shoulder_pitch: 1.5209, r_shoulder_roll: -0.2349, r_elbow: 2.0183, l_hip_yaw: -0.0712,
    l_hip_roll: 0.0088, l_hip_pitch: 0.469, l_knee: 0.6332, l_ankle_pitch: 0.2367, l_ankle_roll: -0.0366, r_hip_yaw: -0.0759, r_hip_roll: -0.0548, r_hip_pitch: 0.3924, r_knee: 0.7157, r_ankle_pitch: 0.3958,
    r_ankle_roll: 0.0271}
- beat: 3.5
  pose: {head_pan: -0.0374, head_tilt: -0.2038, l_shoulder_pitch: 0.8496, l_shoulder_roll: 0.8751, l_elbow: 0.8657, r_shoulder_pitch: 1.5273, r_shoulder_roll: -0.2292, r_elbow: 2.0165, l_hip_yaw: -0.0945,
    l_hip_roll: 0.0119, l_hip_pitch: 0.4723, l_knee: 0.6323, l_ankle_pitch: 0.2326, l_ankle_roll: -0.0384, r_hip_yaw: -0.0992, r_hip_roll: -0.0524, r_hip_pitch: 0.3882, r_knee: 0.7165, r_ankle_pitch: 0.401,
    r_ankle_roll: 0.026}
- beat: 3.625
  pose: {head_pan: -0.0375, head_tilt: -0.2036, l_shoulder_pitch: 0.8455, l_shoulder_roll: 0.8798, l_elbow: 0.8661, r_shoulder_pitch: 1.5334, r_shoulder_roll: -0.2253, r_elbow: 2.0141, l_hip_yaw: -0.1184,
    l_hip_roll: 0.0152, l_hip_pitch: 0.4755, l_knee: 0.6315, l_ankle_pitch: 0.2286, l_ankle_roll: -0.0403, r_hip_yaw: -0.1231, r_hip_roll: -0.05, r_hip_pitch: 0.3836, r_knee: 0.7172, r_ankle_pitch: 0.4063,
    r_ankle_roll: 0.0251}
- beat: 3.75
  pose: {head_pan: -0.0373, head_tilt: -0.2031, l_shoulder_pitch: 0.8419, l_shoulder_roll: 0.8818, l_elbow: 0.8719, r_shoulder_pitch: 1.5387, r_shoulder_roll: -0.2231, r_elbow: 2.012, l_hip_yaw: -0.143,
    l_hip_roll: 0.0188, l_hip_pitch: 0.4789, l_knee: 0.6308, l_ankle_pitch: 0.2245, l_ankle_roll: -0.0422, r_hip_yaw: -0.1478, r_hip_roll: -0.0476, r_hip_pitch: 0.3789, r_knee: 0.7177, r_ankle_pitch: 0.4116,
    r_ankle_roll: 0.0243}
- beat: 3.875
  pose: {head_pan: -0.0369, head_tilt: -0.2024, l_shoulder_pitch: 0.8377, l_shoulder_roll: 0.882, l_elbow: 0.8824, r_shoulder_pitch: 1.5427, r_shoulder_roll: -0.2218, r_elbow: 2.0106, l_hip_yaw: -0.1679,
    l_hip_roll: 0.0228, l_hip_pitch: 0.4826, l_knee: 0.6302, l_ankle_pitch: 0.2204, l_ankle_roll: -0.0444, r_hip_yaw: -0.1729, r_hip_roll: -0.0449, r_hip_pitch: 0.3741, r_knee: 0.718, r_ankle_pitch: 0.4167,
    r_ankle_roll: 0.0236}
- beat: 4
  pose: {head_pan: -0.0363, head_tilt: -0.2015, l_shoulder_pitch: 0.8317, l_shoulder_roll: 0.882, l_elbow: 0.8968, r_shoulder_pitch: 1.5456, r_shoulder_roll: -0.2204, r_elbow: 2.0103, l_hip_yaw: -0.1927,
    l_hip_roll: 0.0276, l_hip_pitch: 0.4867, l_knee: 0.6298, l_ankle_pitch: 0.2162, l_ankle_roll: -0.0468, r_hip_yaw: -0.1978, r_hip_roll: -0.0418, r_hip_pitch: 0.3695, r_knee: 0.7179, r_ankle_pitch: 0.4215,
    r_ankle_roll: 0.0228}
- beat: 4.125
  pose: {head_pan: -0.0355, head_tilt: -0.2003, l_shoulder_pitch: 0.8226, l_shoulder_roll: 0.8838, l_elbow: 0.9146, r_shoulder_pitch: 1.5487, r_shoulder_roll: -0.218, r_elbow: 2.0108, l_hip_yaw: -0.2166,
    l_hip_roll: 0.0332, l_hip_pitch: 0.4913, l_knee: 0.6294, l_ankle_pitch: 0.2121, l_ankle_roll: -0.0496, r_hip_yaw: -0.2218, r_hip_roll: -0.0379, r_hip_pitch: 0.3655, r_knee: 0.7172, r_ankle_pitch: 0.4257,
    r_ankle_roll: 0.0218}
- beat: 4.25
  pose: {head_pan: -0.035, head_tilt: -0.199, l_shoulder_pitch: 0.8099, l_shoulder_roll: 0.8886, l_elbow: 0.9344, r_shoulder_pitch: 1.5524, r_shoulder_roll: -0.2144, r_elbow: 2.0114, l_hip_yaw: -0.2386,
    l_hip_roll: 0.0399, l_hip_pitch: 0.4965, l_knee: 0.6293, l_ankle_pitch: 0.2081, l_ankle_roll: -0.0527, r_hip_yaw: -0.2442, r_hip_roll: -0.0331, r_hip_pitch: 0.3622, r_knee: 0.7159, r_ankle_pitch: 0.429,
    r_ankle_roll: 0.0204}
- beat: 4.375
  pose: {head_pan: -0.0347, head_tilt: -0.198, l_shoulder_pitch: 0.7954, l_shoulder_roll: 0.8957, l_elbow: 0.9533, r_shoulder_pitch: 1.5556, r_shoulder_roll: -0.211, r_elbow: 2.0116, l_hip_yaw: -0.2588,
    l_hip_roll: 0.0474, l_hip_pitch: 0.5018, l_knee: 0.6295, l_ankle_pitch: 0.2046, l_ankle_roll: -0.0562, r_hip_yaw: -0.2646, r_hip_roll: -0.0273, r_hip_pitch: 0.3592, r_knee: 0.7139, r_ankle_pitch: 0.4315,
    r_ankle_roll: 0.0188}
- beat: 4.5
  pose: {head_pan: -0.0346, head_tilt: -0.1976, l_shoulder_pitch: 0.7825, l_shoulder_roll: 0.9029, l_elbow: 0.9681, r_shoulder_pitch: 1.5576, r_shoulder_roll: -0.2092, r_elbow: 2.0116, l_hip_yaw: -0.2776,
    l_hip_roll: 0.0554, l_hip_pitch: 0.5067, l_knee: 0.6302, l_ankle_pitch: 0.2016, l_ankle_roll: -0.0598, r_hip_yaw: -0.2836, r_hip_roll: -0.0211, r_hip_pitch: 0.3559, r_knee: 0.7116, r_ankle_pitch: 0.4338,
    r_ankle_roll: 0.017}
- beat: 4.625
  pose: {head_pan: -0.0345, head_tilt: -0.1976, l_shoulder_pitch: 0.7744, l_shoulder_roll: 0.9086, l_elbow: 0.9759, r_shoulder_pitch: 1.5585, r_shoulder_roll: -0.2093, r_elbow: 2.0117, l_hip_yaw: -0.2953,
    l_hip_roll: 0.0632, l_hip_pitch: 0.5111, l_knee: 0.6311, l_ankle_pitch: 0.1991, l_ankle_roll: -0.0633, r_hip_yaw: -0.3015, r_hip_roll: -0.0152, r_hip_pitch: 0.3525, r_knee: 0.7094, r_ankle_pitch: 0.4359,
    r_ankle_roll: 0.0153}
- beat: 4.75
  pose: {head_pan: -0.0341, head_tilt: -0.1978, l_shoulder_pitch: 0.7707, l_shoulder_roll: 0.9125, l_elbow: 0.9779, r_shoulder_pitch: 1.5594, r_shoulder_roll: -0.2102, r_elbow: 2.0121, l_hip_yaw: -0.312,
    l_hip_roll: 0.0704, l_hip_pitch: 0.5152, l_knee: 0.6317, l_ankle_pitch: 0.1966, l_ankle_roll: -0.0666, r_hip_yaw: -0.3184, r_hip_roll: -0.0098, r_hip_pitch: 0.3493, r_knee: 0.7075, r_ankle_pitch: 0.438,
    r_ankle_roll: 0.0139}
- beat: 4.875
  pose: {head_pan: -0.0336, head_tilt: -0.1982, l_shoulder_pitch: 0.7705, l_shoulder_roll: 0.9147, l_elbow: 0.977, r_shoulder_pitch: 1.5603, r_shoulder_roll: -0.211, r_elbow: 2.0121, l_hip_yaw: -0.327,
    l_hip_roll: 0.0769, l_hip_pitch: 0.5188, l_knee: 0.6321, l_ankle_pitch: 0.1941, l_ankle_roll: -0.0696, r_hip_yaw: -0.3337, r_hip_roll: -0.0051, r_hip_pitch: 0.3467, r_knee: 0.706, r_ankle_pitch: 0.4399,
    r_ankle_roll: 0.0126}
- beat: 5
  pose: {head_pan: -0.0331, head_tilt: -0.1985, l_shoulder_pitch: 0.772, l_shoulder_roll: 0.9157, l_elbow: 0.9762, r_shoulder_pitch: 1.5612, r_shoulder_roll: -0.2113, r_elbow: 2.0118, l_hip_yaw: -0.3406,
    l_hip_roll: 0.0829, l_hip_pitch: 0.5223, l_knee: 0.6323, l_ankle_pitch: 0.1917, l_ankle_roll: -0.0724, r_hip_yaw: -0.3474, r_hip_roll: -0.0007, r_hip_pitch: 0.3447, r_knee: 0.7047, r_ankle_pitch: 0.4415,
    r_ankle_roll: 0.0115}
- beat: 5.125
  pose: {head_pan: -0.0323, head_tilt: -0.1984, l_shoulder_pitch: 0.7754, l_shoulder_roll: 0.9157, l_elbow: 0.9764, r_shoulder_pitch: 1.5622, r_shoulder_roll: -0.2119, r_elbow: 2.0119, l_hip_yaw: -0.3526,
    l_hip_roll: 0.0885, l_hip_pitch: 0.5257, l_knee: 0.6323, l_ankle_pitch: 0.1894, l_ankle_roll: -0.075, r_hip_yaw: -0.3597, r_hip_roll: 0.0034, r_hip_pitch: 0.3432, r_knee: 0.7035, r_ankle_pitch: 0.4427,
    r_ankle_roll: 0.0105}
- beat: 5.25
  pose: {head_pan: -0.0305, head_tilt: -0.1976, l_shoulder_pitch: 0.7805, l_shoulder_roll: 0.9146, l_elbow: 0.9765, r_shoulder_pitch: 1.5632, r_shoulder_roll: -0.2132, r_elbow: 2.0118, l_hip_yaw: -0.3636,
    l_hip_roll: 0.0938, l_hip_pitch: 0.5289, l_knee: 0.6322, l_ankle_pitch: 0.1872, l_ankle_roll: -0.0774, r_hip_yaw: -0.3709, r_hip_roll: 0.0072, r_hip_pitch: 0.3421, r_knee: 0.7025, r_ankle_pitch: 0.4438,
    r_ankle_roll: 0.0095}
- beat: 5.375
  pose: {head_pan: -0.026, head_tilt: -0.1953, l_shoulder_pitch: 0.7868, l_shoulder_roll: 0.9122, l_elbow: 0.9761, r_shoulder_pitch: 1.5637, r_shoulder_roll: -0.2155, r_elbow: 2.0108, l_hip_yaw: -0.3732,
    l_hip_roll: 0.0985, l_hip_pitch: 0.5317, l_knee: 0.632, l_ankle_pitch: 0.1851, l_ankle_roll: -0.0795, r_hip_yaw: -0.3807, r_hip_roll: 0.0106, r_hip_pitch: 0.3413, r_knee: 0.7016, r_ankle_pitch: 0.4447,
    r_ankle_roll: 0.0087}
- beat: 5.5
  pose: {head_pan: -0.0192, head_tilt: -0.1924, l_shoulder_pitch: 0.792, l_shoulder_roll: 0.9101, l_elbow: 0.9756, r_shoulder_pitch: 1.564, r_shoulder_roll: -0.218, r_elbow: 2.0087, l_hip_yaw: -0.3804,
    l_hip_roll: 0.103, l_hip_pitch: 0.5341, l_knee: 0.6323, l_ankle_pitch: 0.1837, l_ankle_roll: -0.0815, r_hip_yaw: -0.388, r_hip_roll: 0.0141, r_hip_pitch: 0.3404, r_knee: 0.7005, r_ankle_pitch: 0.4452,
    r_ankle_roll: 0.0078}
- beat: 5.625
  pose: {head_pan: -0.0114, head_tilt: -0.1904, l_shoulder_pitch: 0.7931, l_shoulder_roll: 0.9102, l_elbow: 0.976, r_shoulder_pitch: 1.5645, r_shoulder_roll: -0.2194, r_elbow: 2.0051, l_hip_yaw: -0.382,
    l_hip_roll: 0.1077, l_hip_pitch: 0.5358, l_knee: 0.6339, l_ankle_pitch: 0.184, l_ankle_roll: -0.0833, r_hip_yaw: -0.3897, r_hip_roll: 0.0186, r_hip_pitch: 0.3395, r_knee: 0.6982, r_ankle_pitch: 0.4442,
    r_ankle_roll: 0.0062}
- beat: 5.75
  pose: {head_pan: -0.0051, head_tilt: -0.1905, l_shoulder_pitch: 0.7904, l_shoulder_roll: 0.9121, l_elbow: 0.9775, r_shoulder_pitch: 1.5651, r_shoulder_roll: -0.2196, r_elbow: 2.0001, l_hip_yaw: -0.3759,
    l_hip_roll: 0.1135, l_hip_pitch: 0.5365, l_knee: 0.6379, l_ankle_pitch: 0.1869, l_ankle_roll: -0.0851, r_hip_yaw: -0.3835, r_hip_roll: 0.025, r_hip_pitch: 0.3379, r_knee: 0.694, r_ankle_pitch: 0.4412,
    r_ankle_roll: 0.0037}
- beat: 5.875
  pose: {head_pan: -0.0024, head_tilt: -0.1927, l_shoulder_pitch: 0.7863, l_shoulder_roll: 0.9118, l_elbow: 0.979, r_shoulder_pitch: 1.5674, r_shoulder_roll: -0.2202, r_elbow: 1.9936, l_hip_yaw: -0.3587,
    l_hip_roll: 0.1206, l_hip_pitch: 0.536, l_knee: 0.6454, l_ankle_pitch: 0.1936, l_ankle_roll: -0.0868, r_hip_yaw: -0.366, r_hip_roll: 0.0342, r_hip_pitch: 0.3356, r_knee: 0.687, r_ankle_pitch: 0.4351,
    r_ankle_roll: -0.0}
- beat: 6
  pose: {head_pan: -0.003, head_tilt: -0.1955, l_shoulder_pitch: 0.785, l_shoulder_roll: 0.9045, l_elbow: 0.9784, r_shoulder_pitch: 1.572, r_shoulder_roll: -0.2228, r_elbow: 1.985, l_hip_yaw: -0.3307, l_hip_roll: 0.1282,
    l_hip_pitch: 0.5341, l_knee: 0.6559, l_ankle_pitch: 0.2036, l_ankle_roll: -0.0881, r_hip_yaw: -0.3376, r_hip_roll: 0.0449, r_hip_pitch: 0.3332, r_knee: 0.6781, r_ankle_pitch: 0.4262, r_ankle_roll: -0.0045}
- beat: 6.125
  pose: {head_pan: -0.006, head_tilt: -0.1977, l_shoulder_pitch: 0.7903, l_shoulder_roll: 0.8892, l_elbow: 0.9754, r_shoulder_pitch: 1.5783, r_shoulder_roll: -0.2278, r_elbow: 1.9749, l_hip_yaw: -0.291,
    l_hip_roll: 0.1349, l_hip_pitch: 0.5308, l_knee: 0.6684, l_ankle_pitch: 0.2166, l_ankle_roll: -0.0886, r_hip_yaw: -0.2972, r_hip_roll: 0.0556, r_hip_pitch: 0.3319, r_knee: 0.6681, r_ankle_pitch: 0.4146,
    r_ankle_roll: -0.0091}
- beat: 6.25
  pose: {head_pan: -0.0106, head_tilt: -0.1986, l_shoulder_pitch: 0.8027, l_shoulder_roll: 0.8691, l_elbow: 0.9723, r_shoulder_pitch: 1.5856, r_shoulder_roll: -0.2352, r_elbow: 1.9665, l_hip_yaw: -0.2399,
    l_hip_roll: 0.1397, l_hip_pitch: 0.526, l_knee: 0.6817, l_ankle_pitch: 0.2316, l_ankle_roll: -0.0881, r_hip_yaw: -0.2457, r_hip_roll: 0.0649, r_hip_pitch: 0.3329, r_knee: 0.6582, r_ankle_pitch: 0.4006,
    r_ankle_roll: -0.013}
- beat: 6.375
  pose: {head_pan: -0.0158, head_tilt: -0.1996, l_shoulder_pitch: 0.8214, l_shoulder_roll: 0.8466, l_elbow: 0.9723, r_shoulder_pitch: 1.5936, r_shoulder_roll: -0.2461, r_elbow: 1.9637, l_hip_yaw: -0.1784,
    l_hip_roll: 0.1416, l_hip_pitch: 0.5193, l_knee: 0.6944, l_ankle_pitch: 0.2481, l_ankle_roll: -0.0863, r_hip_yaw: -0.1836, r_hip_roll: 0.071, r_hip_pitch: 0.3368, r_knee: 0.6493, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0155}
- beat: 6.5
  pose: {head_pan: -0.0214, head_tilt: -0.2019, l_shoulder_pitch: 0.8441, l_shoulder_roll: 0.8235, l_elbow: 0.9769, r_shoulder_pitch: 1.6024, r_shoulder_roll: -0.2602, r_elbow: 1.9674, l_hip_yaw: -0.1076,
    l_hip_roll: 0.1403, l_hip_pitch: 0.5105, l_knee: 0.7057, l_ankle_pitch: 0.2656, l_ankle_roll: -0.0834, r_hip_yaw: -0.1123, r_hip_roll: 0.0731, r_hip_pitch: 0.3436, r_knee: 0.6418, r_ankle_pitch: 0.3682,
    r_ankle_roll: -0.0161}
- beat: 6.625
  pose: {head_pan: -0.0274, head_tilt: -0.2065, l_shoulder_pitch: 0.8688, l_shoulder_roll: 0.8008, l_elbow: 0.983, r_shoulder_pitch: 1.6111, r_shoulder_roll: -0.2732, r_elbow: 1.9754, l_hip_yaw: -0.0296,
    l_hip_roll: 0.1367, l_hip_pitch: 0.4996, l_knee: 0.715, l_ankle_pitch: 0.2835, l_ankle_roll: -0.08, r_hip_yaw: -0.0341, r_hip_roll: 0.0714, r_hip_pitch: 0.3528, r_knee: 0.636, r_ankle_pitch: 0.3508,
    r_ankle_roll: -0.0146}
- beat: 6.75
  pose: {head_pan: -0.0342, head_tilt: -0.2142, l_shoulder_pitch: 0.8989, l_shoulder_roll: 0.7776, l_elbow: 0.984, r_shoulder_pitch: 1.6183, r_shoulder_roll: -0.2802, r_elbow: 1.9854, l_hip_yaw: 0.052,
    l_hip_roll: 0.1301, l_hip_pitch: 0.4865, l_knee: 0.7215, l_ankle_pitch: 0.3008, l_ankle_roll: -0.0762, r_hip_yaw: 0.0477, r_hip_roll: 0.0647, r_hip_pitch: 0.364, r_knee: 0.6326, r_ankle_pitch: 0.334,
    r_ankle_roll: -0.0106}
- beat: 6.875
  pose: {head_pan: -0.0404, head_tilt: -0.2243, l_shoulder_pitch: 0.9355, l_shoulder_roll: 0.7534, l_elbow: 0.9787, r_shoulder_pitch: 1.6242, r_shoulder_roll: -0.2804, r_elbow: 1.9961, l_hip_yaw: 0.1315,
    l_hip_roll: 0.1197, l_hip_pitch: 0.4721, l_knee: 0.724, l_ankle_pitch: 0.3158, l_ankle_roll: -0.0716, r_hip_yaw: 0.1272, r_hip_roll: 0.0522, r_hip_pitch: 0.3767, r_knee: 0.6324, r_ankle_pitch: 0.3192,
    r_ankle_roll: -0.004}
- beat: 7
  pose: {head_pan: -0.0445, head_tilt: -0.2351, l_shoulder_pitch: 0.9711, l_shoulder_roll: 0.7359, l_elbow: 0.9744, r_shoulder_pitch: 1.6298, r_shoulder_roll: -0.2728, r_elbow: 2.0054, l_hip_yaw: 0.2038,
    l_hip_roll: 0.1037, l_hip_pitch: 0.4575, l_knee: 0.721, l_ankle_pitch: 0.3265, l_ankle_roll: -0.0658, r_hip_yaw: 0.1993, r_hip_roll: 0.0325, r_hip_pitch: 0.3912, r_knee: 0.636, r_ankle_pitch: 0.3074,
    r_ankle_roll: 0.0055}
- beat: 7.125
  pose: {head_pan: -0.0467, head_tilt: -0.2439, l_shoulder_pitch: 0.9966, l_shoulder_roll: 0.7345, l_elbow: 0.9779, r_shoulder_pitch: 1.6357, r_shoulder_roll: -0.2604, r_elbow: 2.0112, l_hip_yaw: 0.2663,
    l_hip_roll: 0.0839, l_hip_pitch: 0.4447, l_knee: 0.7141, l_ankle_pitch: 0.333, l_ankle_roll: -0.0593, r_hip_yaw: 0.2615, r_hip_roll: 0.0083, r_hip_pitch: 0.407, r_knee: 0.6416, r_ankle_pitch: 0.298,
    r_ankle_roll: 0.0164}
- beat: 7.25
  pose: {head_pan: -0.0487, head_tilt: -0.2485, l_shoulder_pitch: 1.0074, l_shoulder_roll: 0.75, l_elbow: 0.9909, r_shoulder_pitch: 1.6433, r_shoulder_roll: -0.2482, r_elbow: 2.0138, l_hip_yaw: 0.3134,
    l_hip_roll: 0.0622, l_hip_pitch: 0.438, l_knee: 0.7046, l_ankle_pitch: 0.3342, l_ankle_roll: -0.0526, r_hip_yaw: 0.3079, r_hip_roll: -0.0177, r_hip_pitch: 0.4243, r_knee: 0.6469, r_ankle_pitch: 0.29,
    r_ankle_roll: 0.0275}
- beat: 7.375
  pose: {head_pan: -0.052, head_tilt: -0.2494, l_shoulder_pitch: 1.0103, l_shoulder_roll: 0.7693, l_elbow: 1.0059, r_shoulder_pitch: 1.6553, r_shoulder_roll: -0.2402, r_elbow: 2.016, l_hip_yaw: 0.3445,
    l_hip_roll: 0.0404, l_hip_pitch: 0.4391, l_knee: 0.6944, l_ankle_pitch: 0.3305, l_ankle_roll: -0.0457, r_hip_yaw: 0.3382, r_hip_roll: -0.0425, r_hip_pitch: 0.4432, r_knee: 0.6501, r_ankle_pitch: 0.2822,
    r_ankle_roll: 0.0375}
- beat: 7.5
  pose: {head_pan: -0.0557, head_tilt: -0.2478, l_shoulder_pitch: 1.0094, l_shoulder_roll: 0.7861, l_elbow: 1.0148, r_shoulder_pitch: 1.6736, r_shoulder_roll: -0.236, r_elbow: 2.0175, l_hip_yaw: 0.3555,
    l_hip_roll: 0.021, l_hip_pitch: 0.4482, l_knee: 0.6844, l_ankle_pitch: 0.3221, l_ankle_roll: -0.0394, r_hip_yaw: 0.3483, r_hip_roll: -0.0631, r_hip_pitch: 0.4619, r_knee: 0.6512, r_ankle_pitch: 0.2753,
    r_ankle_roll: 0.045}
- beat: 7.625
  pose: {head_pan: -0.0585, head_tilt: -0.246, l_shoulder_pitch: 1.0055, l_shoulder_roll: 0.801, l_elbow: 1.0184, r_shoulder_pitch: 1.6937, r_shoulder_roll: -0.2319, r_elbow: 2.0171, l_hip_yaw: 0.353, l_hip_roll: 0.0057,
    l_hip_pitch: 0.4594, l_knee: 0.6754, l_ankle_pitch: 0.3122, l_ankle_roll: -0.0342, r_hip_yaw: 0.3449, r_hip_roll: -0.078, r_hip_pitch: 0.4776, r_knee: 0.6518, r_ankle_pitch: 0.2707, r_ankle_roll: 0.0499}
- beat: 7.75
  pose: {head_pan: -0.0597, head_tilt: -0.2458, l_shoulder_pitch: 0.9962, l_shoulder_roll: 0.8139, l_elbow: 1.0202, r_shoulder_pitch: 1.7094, r_shoulder_roll: -0.2283, r_elbow: 2.0147, l_hip_yaw: 0.3381,
    l_hip_roll: -0.0023, l_hip_pitch: 0.4688, l_knee: 0.6686, l_ankle_pitch: 0.3031, l_ankle_roll: -0.0314, r_hip_yaw: 0.3296, r_hip_roll: -0.0842, r_hip_pitch: 0.4862, r_knee: 0.6529, r_ankle_pitch: 0.2703,
    r_ankle_roll: 0.051}
- beat: 7.875
  pose: {head_pan: -0.0599, head_tilt: -0.2472, l_shoulder_pitch: 0.9826, l_shoulder_roll: 0.8252, l_elbow: 1.022, r_shoulder_pitch: 1.718, r_shoulder_roll: -0.2259, r_elbow: 2.0117, l_hip_yaw: 0.3155,
    l_hip_roll: -0.0036, l_hip_pitch: 0.4741, l_knee: 0.6644, l_ankle_pitch: 0.2962, l_ankle_roll: -0.0307, r_hip_yaw: 0.307, r_hip_roll: -0.0831, r_hip_pitch: 0.4871, r_knee: 0.655, r_ankle_pitch: 0.2742,
    r_ankle_roll: 0.0492}
- beat: 8
  pose: {head_pan: -0.0597, head_tilt: -0.2484, l_shoulder_pitch: 0.9687, l_shoulder_roll: 0.8359, l_elbow: 1.0224, r_shoulder_pitch: 1.7194, r_shoulder_roll: -0.2259, r_elbow: 2.0097, l_hip_yaw: 0.2865,
    l_hip_roll: 0.0014, l_hip_pitch: 0.475, l_knee: 0.663, l_ankle_pitch: 0.292, l_ankle_roll: -0.0321, r_hip_yaw: 0.2785, r_hip_roll: -0.075, r_hip_pitch: 0.4802, r_knee: 0.658, r_ankle_pitch: 0.2821,
    r_ankle_roll: 0.0448}
- beat: 8.125
  pose: {head_pan: -0.0596, head_tilt: -0.2481, l_shoulder_pitch: 0.9592, l_shoulder_roll: 0.8464, l_elbow: 1.0218, r_shoulder_pitch: 1.7161, r_shoulder_roll: -0.2274, r_elbow: 2.0089, l_hip_yaw: 0.2537,
    l_hip_roll: 0.0109, l_hip_pitch: 0.4746, l_knee: 0.664, l_ankle_pitch: 0.2894, l_ankle_roll: -0.0351, r_hip_yaw: 0.2463, r_hip_roll: -0.0626, r_hip_pitch: 0.4689, r_knee: 0.6603, r_ankle_pitch: 0.2916,
    r_ankle_roll: 0.0387}
- beat: 8.25
  pose: {head_pan: -0.0592, head_tilt: -0.2467, l_shoulder_pitch: 0.9562, l_shoulder_roll: 0.8541, l_elbow: 1.0216, r_shoulder_pitch: 1.7091, r_shoulder_roll: -0.2295, r_elbow: 2.0083, l_hip_yaw: 0.2188,
    l_hip_roll: 0.0233, l_hip_pitch: 0.4746, l_knee: 0.6671, l_ankle_pitch: 0.2877, l_ankle_roll: -0.0392, r_hip_yaw: 0.212, r_hip_roll: -0.0473, r_hip_pitch: 0.4553, r_knee: 0.6611, r_ankle_pitch: 0.3011,
    r_ankle_roll: 0.0317}
- beat: 8.375
  pose: {head_pan: -0.0582, head_tilt: -0.2449, l_shoulder_pitch: 0.9583, l_shoulder_roll: 0.8568, l_elbow: 1.0228, r_shoulder_pitch: 1.7013, r_shoulder_roll: -0.2319, r_elbow: 2.0078, l_hip_yaw: 0.1825,
    l_hip_roll: 0.0368, l_hip_pitch: 0.4754, l_knee: 0.6712, l_ankle_pitch: 0.2863, l_ankle_roll: -0.0437, r_hip_yaw: 0.1763, r_hip_roll: -0.0313, r_hip_pitch: 0.4407, r_knee: 0.6608, r_ankle_pitch: 0.3105,
    r_ankle_roll: 0.0247}
- beat: 8.5
  pose: {head_pan: -0.0566, head_tilt: -0.2426, l_shoulder_pitch: 0.9619, l_shoulder_roll: 0.8538, l_elbow: 1.0258, r_shoulder_pitch: 1.6953, r_shoulder_roll: -0.2343, r_elbow: 2.0082, l_hip_yaw: 0.1452,
    l_hip_roll: 0.0491, l_hip_pitch: 0.4764, l_knee: 0.6752, l_ankle_pitch: 0.2845, l_ankle_roll: -0.0479, r_hip_yaw: 0.1395, r_hip_roll: -0.017, r_hip_pitch: 0.4261, r_knee: 0.6605, r_ankle_pitch: 0.3199,
    r_ankle_roll: 0.0184}
- beat: 8.625
  pose: {head_pan: -0.0549, head_tilt: -0.2397, l_shoulder_pitch: 0.9631, l_shoulder_roll: 0.8471, l_elbow: 1.0297, r_shoulder_pitch: 1.6903, r_shoulder_roll: -0.2357, r_elbow: 2.0094, l_hip_yaw: 0.1077,
    l_hip_roll: 0.0588, l_hip_pitch: 0.4778, l_knee: 0.6779, l_ankle_pitch: 0.2817, l_ankle_roll: -0.0512, r_hip_yaw: 0.1024, r_hip_roll: -0.0057, r_hip_pitch: 0.413, r_knee: 0.6609, r_ankle_pitch: 0.3294,
    r_ankle_roll: 0.0135}
- beat: 8.75
  pose: {head_pan: -0.0535, head_tilt: -0.2364, l_shoulder_pitch: 0.9601, l_shoulder_roll: 0.8393, l_elbow: 1.0321, r_shoulder_pitch: 1.6847, r_shoulder_roll: -0.2359, r_elbow: 2.0107, l_hip_yaw: 0.0713,
    l_hip_roll: 0.0652, l_hip_pitch: 0.4802, l_knee: 0.6784, l_ankle_pitch: 0.2772, l_ankle_roll: -0.0535, r_hip_yaw: 0.0663, r_hip_roll: 0.0017, r_hip_pitch: 0.4028, r_knee: 0.6622, r_ankle_pitch: 0.3383,
    r_ankle_roll: 0.0101}
- beat: 8.875
  pose: {head_pan: -0.0527, head_tilt: -0.2333, l_shoulder_pitch: 0.9539, l_shoulder_roll: 0.8328, l_elbow: 1.0303, r_shoulder_pitch: 1.6795, r_shoulder_roll: -0.2367, r_elbow: 2.0121, l_hip_yaw: 0.0375,
    l_hip_roll: 0.0687, l_hip_pitch: 0.4846, l_knee: 0.6765, l_ankle_pitch: 0.2708, l_ankle_roll: -0.055, r_hip_yaw: 0.0325, r_hip_roll: 0.0058, r_hip_pitch: 0.3969, r_knee: 0.664, r_ankle_pitch: 0.3458,
    r_ankle_roll: 0.0081}
- beat: 9
  pose: {head_pan: -0.0523, head_tilt: -0.2314, l_shoulder_pitch: 0.9487, l_shoulder_roll: 0.8294, l_elbow: 1.0232, r_shoulder_pitch: 1.6771, r_shoulder_roll: -0.2392, r_elbow: 2.0131, l_hip_yaw: 0.0065,
    l_hip_roll: 0.071, l_hip_pitch: 0.4908, l_knee: 0.6731, l_ankle_pitch: 0.2631, l_ankle_roll: -0.0561, r_hip_yaw: 0.0015, r_hip_roll: 0.0084, r_hip_pitch: 0.3946, r_knee: 0.6657, r_ankle_pitch: 0.3517,
    r_ankle_roll: 0.0067}
- beat: 9.125
  pose: {head_pan: -0.052, head_tilt: -0.2311, l_shoulder_pitch: 0.9478, l_shoulder_roll: 0.829, l_elbow: 1.0116, r_shoulder_pitch: 1.6791, r_shoulder_roll: -0.2436, r_elbow: 2.0132, l_hip_yaw: -0.0214,
    l_hip_roll: 0.0731, l_hip_pitch: 0.4977, l_knee: 0.6692, l_ankle_pitch: 0.2551, l_ankle_roll: -0.0573, r_hip_yaw: -0.0267, r_hip_roll: 0.0104, r_hip_pitch: 0.3941, r_knee: 0.6672, r_ankle_pitch: 0.3565,
    r_ankle_roll: 0.0057}
- beat: 9.25
  pose: {head_pan: -0.0516, head_tilt: -0.2313, l_shoulder_pitch: 0.9504, l_shoulder_roll: 0.8284, l_elbow: 1.0003, r_shoulder_pitch: 1.6842, r_shoulder_roll: -0.2481, r_elbow: 2.0129, l_hip_yaw: -0.0473,
    l_hip_roll: 0.075, l_hip_pitch: 0.5041, l_knee: 0.6651, l_ankle_pitch: 0.2475, l_ankle_roll: -0.0584, r_hip_yaw: -0.0528, r_hip_roll: 0.012, r_hip_pitch: 0.3941, r_knee: 0.6688, r_ankle_pitch: 0.3609,
    r_ankle_roll: 0.0049}
- beat: 9.375
  pose: {head_pan: -0.0509, head_tilt: -0.2309, l_shoulder_pitch: 0.9532, l_shoulder_roll: 0.8264, l_elbow: 0.9937, r_shoulder_pitch: 1.69, r_shoulder_roll: -0.2502, r_elbow: 2.013, l_hip_yaw: -0.071, l_hip_roll: 0.0762,
    l_hip_pitch: 0.5094, l_knee: 0.661, l_ankle_pitch: 0.2405, l_ankle_roll: -0.0593, r_hip_yaw: -0.0766, r_hip_roll: 0.0127, r_hip_pitch: 0.394, r_knee: 0.6708, r_ankle_pitch: 0.3654, r_ankle_roll: 0.0045}
- beat: 9.5
  pose: {head_pan: -0.0502, head_tilt: -0.2298, l_shoulder_pitch: 0.9552, l_shoulder_roll: 0.8243, l_elbow: 0.9906, r_shoulder_pitch: 1.6945, r_shoulder_roll: -0.2497, r_elbow: 2.0141, l_hip_yaw: -0.0919,
    l_hip_roll: 0.077, l_hip_pitch: 0.513, l_knee: 0.6577, l_ankle_pitch: 0.2348, l_ankle_roll: -0.06, r_hip_yaw: -0.0977, r_hip_roll: 0.0129, r_hip_pitch: 0.393, r_knee: 0.6731, r_ankle_pitch: 0.37, r_ankle_roll: 0.0044}
- beat: 9.625
  pose: {head_pan: -0.0495, head_tilt: -0.2282, l_shoulder_pitch: 0.9571, l_shoulder_roll: 0.8231, l_elbow: 0.9883, r_shoulder_pitch: 1.6974, r_shoulder_roll: -0.248, r_elbow: 2.0168, l_hip_yaw: -0.1082,
    l_hip_roll: 0.0772, l_hip_pitch: 0.5138, l_knee: 0.6558, l_ankle_pitch: 0.2317, l_ankle_roll: -0.0605, r_hip_yaw: -0.114, r_hip_roll: 0.0125, r_hip_pitch: 0.39, r_knee: 0.6753, r_ankle_pitch: 0.3746,
    r_ankle_roll: 0.0045}
- beat: 9.75
  pose: {head_pan: -0.0492, head_tilt: -0.2266, l_shoulder_pitch: 0.9593, l_shoulder_roll: 0.8227, l_elbow: 0.9853, r_shoulder_pitch: 1.7001, r_shoulder_roll: -0.2465, r_elbow: 2.02, l_hip_yaw: -0.1194,
    l_hip_roll: 0.0765, l_hip_pitch: 0.512, l_knee: 0.6552, l_ankle_pitch: 0.2308, l_ankle_roll: -0.0605, r_hip_yaw: -0.1251, r_hip_roll: 0.0114, r_hip_pitch: 0.3857, r_knee: 0.6774, r_ankle_pitch: 0.379,
    r_ankle_roll: 0.0049}
- beat: 9.875
  pose: {head_pan: -0.0496, head_tilt: -0.226, l_shoulder_pitch: 0.9628, l_shoulder_roll: 0.8229, l_elbow: 0.9815, r_shoulder_pitch: 1.7032, r_shoulder_roll: -0.2456, r_elbow: 2.0219, l_hip_yaw: -0.1235,
    l_hip_roll: 0.0743, l_hip_pitch: 0.5075, l_knee: 0.6559, l_ankle_pitch: 0.2324, l_ankle_roll: -0.0599, r_hip_yaw: -0.129, r_hip_roll: 0.009, r_hip_pitch: 0.3806, r_knee: 0.6794, r_ankle_pitch: 0.3826,
    r_ankle_roll: 0.0057}
- beat: 10
  pose: {head_pan: -0.051, head_tilt: -0.2263, l_shoulder_pitch: 0.9683, l_shoulder_roll: 0.8228, l_elbow: 0.9784, r_shoulder_pitch: 1.706, r_shoulder_roll: -0.2449, r_elbow: 2.0226, l_hip_yaw: -0.1211,
    l_hip_roll: 0.0712, l_hip_pitch: 0.5016, l_knee: 0.6574, l_ankle_pitch: 0.2357, l_ankle_roll: -0.0587, r_hip_yaw: -0.1263, r_hip_roll: 0.006, r_hip_pitch: 0.3759, r_knee: 0.6811, r_ankle_pitch: 0.385,
    r_ankle_roll: 0.0067}
- beat: 10.125
  pose: {head_pan: -0.0532, head_tilt: -0.2269, l_shoulder_pitch: 0.9767, l_shoulder_roll: 0.8213, l_elbow: 0.9767, r_shoulder_pitch: 1.7081, r_shoulder_roll: -0.2436, r_elbow: 2.0225, l_hip_yaw: -0.1112,
    l_hip_roll: 0.0673, l_hip_pitch: 0.4949, l_knee: 0.6591, l_ankle_pitch: 0.2402, l_ankle_roll: -0.0571, r_hip_yaw: -0.1161, r_hip_roll: 0.0025, r_hip_pitch: 0.3726, r_knee: 0.6825, r_ankle_pitch: 0.3857,
    r_ankle_roll: 0.0079}
- beat: 10.25
  pose: {head_pan: -0.0554, head_tilt: -0.2274, l_shoulder_pitch: 0.9868, l_shoulder_roll: 0.8174, l_elbow: 0.9755, r_shoulder_pitch: 1.7095, r_shoulder_roll: -0.2423, r_elbow: 2.0221, l_hip_yaw: -0.0955,
    l_hip_roll: 0.0624, l_hip_pitch: 0.4877, l_knee: 0.6608, l_ankle_pitch: 0.2454, l_ankle_roll: -0.0549, r_hip_yaw: -0.1001, r_hip_roll: -0.0018, r_hip_pitch: 0.371, r_knee: 0.6838, r_ankle_pitch: 0.385,
    r_ankle_roll: 0.0095}
- beat: 10.375
  pose: {head_pan: -0.0569, head_tilt: -0.2277, l_shoulder_pitch: 0.9971, l_shoulder_roll: 0.811, l_elbow: 0.9748, r_shoulder_pitch: 1.7102, r_shoulder_roll: -0.2425, r_elbow: 2.0224, l_hip_yaw: -0.0747,
    l_hip_roll: 0.0565, l_hip_pitch: 0.4803, l_knee: 0.6619, l_ankle_pitch: 0.2509, l_ankle_roll: -0.0523, r_hip_yaw: -0.0791, r_hip_roll: -0.0071, r_hip_pitch: 0.3713, r_knee: 0.6853, r_ankle_pitch: 0.383,
    r_ankle_roll: 0.0115}
- beat: 10.5
  pose: {head_pan: -0.0575, head_tilt: -0.2279, l_shoulder_pitch: 1.0054, l_shoulder_roll: 0.8026, l_elbow: 0.975, r_shoulder_pitch: 1.7104, r_shoulder_roll: -0.244, r_elbow: 2.0232, l_hip_yaw: -0.051,
    l_hip_roll: 0.0495, l_hip_pitch: 0.4729, l_knee: 0.6622, l_ankle_pitch: 0.256, l_ankle_roll: -0.0491, r_hip_yaw: -0.0552, r_hip_roll: -0.0136, r_hip_pitch: 0.3734, r_knee: 0.6872, r_ankle_pitch: 0.3804,
    r_ankle_roll: 0.014}
- beat: 10.625
  pose: {head_pan: -0.0578, head_tilt: -0.2281, l_shoulder_pitch: 1.0102, l_shoulder_roll: 0.7923, l_elbow: 0.976, r_shoulder_pitch: 1.7095, r_shoulder_roll: -0.246, r_elbow: 2.0239, l_hip_yaw: -0.0258,
    l_hip_roll: 0.0418, l_hip_pitch: 0.4661, l_knee: 0.6616, l_ankle_pitch: 0.2605, l_ankle_roll: -0.0458, r_hip_yaw: -0.0298, r_hip_roll: -0.0209, r_hip_pitch: 0.3772, r_knee: 0.6894, r_ankle_pitch: 0.3771,
    r_ankle_roll: 0.017}
- beat: 10.75
  pose: {head_pan: -0.0582, head_tilt: -0.2283, l_shoulder_pitch: 1.0121, l_shoulder_roll: 0.781, l_elbow: 0.9775, r_shoulder_pitch: 1.7067, r_shoulder_roll: -0.2472, r_elbow: 2.0241, l_hip_yaw: -0.0006,
    l_hip_roll: 0.0346, l_hip_pitch: 0.4609, l_knee: 0.6605, l_ankle_pitch: 0.2641, l_ankle_roll: -0.0427, r_hip_yaw: -0.0046, r_hip_roll: -0.0279, r_hip_pitch: 0.3827, r_knee: 0.6912, r_ankle_pitch: 0.373,
    r_ankle_roll: 0.02}
- beat: 10.875
  pose: {head_pan: -0.059, head_tilt: -0.2288, l_shoulder_pitch: 1.0125, l_shoulder_roll: 0.7715, l_elbow: 0.9795, r_shoulder_pitch: 1.7028, r_shoulder_roll: -0.2466, r_elbow: 2.0236, l_hip_yaw: 0.023,
    l_hip_roll: 0.0292, l_hip_pitch: 0.4584, l_knee: 0.6593, l_ankle_pitch: 0.2666, l_ankle_roll: -0.0403, r_hip_yaw: 0.0189, r_hip_roll: -0.0333, r_hip_pitch: 0.3895, r_knee: 0.6917, r_ankle_pitch: 0.3678,
    r_ankle_roll: 0.0224}
- beat: 11
  pose: {head_pan: -0.0596, head_tilt: -0.23, l_shoulder_pitch: 1.0125, l_shoulder_roll: 0.7652, l_elbow: 0.9815, r_shoulder_pitch: 1.7005, r_shoulder_roll: -0.2448, r_elbow: 2.0229, l_hip_yaw: 0.043, l_hip_roll: 0.026,
    l_hip_pitch: 0.4588, l_knee: 0.6583, l_ankle_pitch: 0.2678, l_ankle_roll: -0.0389, r_hip_yaw: 0.0387, r_hip_roll: -0.0367, r_hip_pitch: 0.3972, r_knee: 0.6908, r_ankle_pitch: 0.3619, r_ankle_roll: 0.024}
- beat: 11.125
  pose: {head_pan: -0.0597, head_tilt: -0.2313, l_shoulder_pitch: 1.0106, l_shoulder_roll: 0.7622, l_elbow: 0.9832, r_shoulder_pitch: 1.7016, r_shoulder_roll: -0.2429, r_elbow: 2.0229, l_hip_yaw: 0.0585,
    l_hip_roll: 0.024, l_hip_pitch: 0.4607, l_knee: 0.6573, l_ankle_pitch: 0.2681, l_ankle_roll: -0.038, r_hip_yaw: 0.054, r_hip_roll: -0.039, r_hip_pitch: 0.4044, r_knee: 0.6894, r_ankle_pitch: 0.3565,
    r_ankle_roll: 0.0251}
- beat: 11.25
  pose: {head_pan: -0.0595, head_tilt: -0.2314, l_shoulder_pitch: 1.0055, l_shoulder_roll: 0.7626, l_elbow: 0.9841, r_shoulder_pitch: 1.7061, r_shoulder_roll: -0.2422, r_elbow: 2.0246, l_hip_yaw: 0.0694,
    l_hip_roll: 0.0227, l_hip_pitch: 0.4633, l_knee: 0.6563, l_ankle_pitch: 0.2678, l_ankle_roll: -0.0374, r_hip_yaw: 0.0646, r_hip_roll: -0.0405, r_hip_pitch: 0.4107, r_knee: 0.688, r_ankle_pitch: 0.352,
    r_ankle_roll: 0.0259}
- beat: 11.375
  pose: {head_pan: -0.0594, head_tilt: -0.23, l_shoulder_pitch: 0.9999, l_shoulder_roll: 0.7648, l_elbow: 0.9836, r_shoulder_pitch: 1.7107, r_shoulder_roll: -0.2432, r_elbow: 2.0277, l_hip_yaw: 0.0768,
    l_hip_roll: 0.0225, l_hip_pitch: 0.4667, l_knee: 0.6556, l_ankle_pitch: 0.267, l_ankle_roll: -0.0373, r_hip_yaw: 0.0718, r_hip_roll: -0.0408, r_hip_pitch: 0.4162, r_knee: 0.6861, r_ankle_pitch: 0.3481,
    r_ankle_roll: 0.0261}
- beat: 11.5
  pose: {head_pan: -0.0592, head_tilt: -0.228, l_shoulder_pitch: 0.9967, l_shoulder_roll: 0.7668, l_elbow: 0.9813, r_shoulder_pitch: 1.7123, r_shoulder_roll: -0.2454, r_elbow: 2.0309, l_hip_yaw: 0.0811,
    l_hip_roll: 0.0239, l_hip_pitch: 0.4712, l_knee: 0.6555, l_ankle_pitch: 0.2659, l_ankle_roll: -0.0378, r_hip_yaw: 0.0759, r_hip_roll: -0.0394, r_hip_pitch: 0.4209, r_knee: 0.6835, r_ankle_pitch: 0.3443,
    r_ankle_roll: 0.0257}
- beat: 11.625
  pose: {head_pan: -0.0587, head_tilt: -0.2264, l_shoulder_pitch: 0.9951, l_shoulder_roll: 0.7677, l_elbow: 0.9785, r_shoulder_pitch: 1.712, r_shoulder_roll: -0.2472, r_elbow: 2.0331, l_hip_yaw: 0.0834,
    l_hip_roll: 0.0265, l_hip_pitch: 0.4759, l_knee: 0.6559, l_ankle_pitch: 0.2648, l_ankle_roll: -0.0388, r_hip_yaw: 0.078, r_hip_roll: -0.0368, r_hip_pitch: 0.4246, r_knee: 0.6805, r_ankle_pitch: 0.3408,
    r_ankle_roll: 0.0248}
- beat: 11.75
  pose: {head_pan: -0.0581, head_tilt: -0.2258, l_shoulder_pitch: 0.9932, l_shoulder_roll: 0.7682, l_elbow: 0.9762, r_shoulder_pitch: 1.7113, r_shoulder_roll: -0.2477, r_elbow: 2.0342, l_hip_yaw: 0.0841,
    l_hip_roll: 0.0304, l_hip_pitch: 0.4799, l_knee: 0.6573, l_ankle_pitch: 0.2644, l_ankle_roll: -0.0401, r_hip_yaw: 0.0786, r_hip_roll: -0.033, r_hip_pitch: 0.4264, r_knee: 0.6773, r_ankle_pitch: 0.338,
    r_ankle_roll: 0.0235}
- beat: 11.875
  pose: {head_pan: -0.0577, head_tilt: -0.2259, l_shoulder_pitch: 0.9908, l_shoulder_roll: 0.7692, l_elbow: 0.9742, r_shoulder_pitch: 1.7115, r_shoulder_roll: -0.2471, r_elbow: 2.0344, l_hip_yaw: 0.0843,
    l_hip_roll: 0.0352, l_hip_pitch: 0.4825, l_knee: 0.6596, l_ankle_pitch: 0.265, l_ankle_roll: -0.0419, r_hip_yaw: 0.0788, r_hip_roll: -0.0282, r_hip_pitch: 0.4261, r_knee: 0.6741, r_ankle_pitch: 0.336,
    r_ankle_roll: 0.0217}
- beat: 12
  pose: {head_pan: -0.0576, head_tilt: -0.2262, l_shoulder_pitch: 0.9887, l_shoulder_roll: 0.7718, l_elbow: 0.9722, r_shoulder_pitch: 1.7124, r_shoulder_roll: -0.246, r_elbow: 2.0337, l_hip_yaw: 0.0838,
    l_hip_roll: 0.041, l_hip_pitch: 0.4833, l_knee: 0.6632, l_ankle_pitch: 0.2671, l_ankle_roll: -0.044, r_hip_yaw: 0.0782, r_hip_roll: -0.0223, r_hip_pitch: 0.4231, r_knee: 0.6711, r_ankle_pitch: 0.3351,
    r_ankle_roll: 0.0196}
- beat: 12.125
  pose: {head_pan: -0.0575, head_tilt: -0.2261, l_shoulder_pitch: 0.9872, l_shoulder_roll: 0.7753, l_elbow: 0.9712, r_shoulder_pitch: 1.7129, r_shoulder_roll: -0.2454, r_elbow: 2.0327, l_hip_yaw: 0.0821,
    l_hip_roll: 0.0474, l_hip_pitch: 0.4827, l_knee: 0.6674, l_ankle_pitch: 0.2699, l_ankle_roll: -0.0464, r_hip_yaw: 0.0767, r_hip_roll: -0.0159, r_hip_pitch: 0.4182, r_knee: 0.6683, r_ankle_pitch: 0.3352,
    r_ankle_roll: 0.0172}
- beat: 12.25
  pose: {head_pan: -0.0574, head_tilt: -0.2252, l_shoulder_pitch: 0.9866, l_shoulder_roll: 0.7786, l_elbow: 0.972, r_shoulder_pitch: 1.7128, r_shoulder_roll: -0.2454, r_elbow: 2.0324, l_hip_yaw: 0.0783,
    l_hip_roll: 0.0542, l_hip_pitch: 0.481, l_knee: 0.6721, l_ankle_pitch: 0.2732, l_ankle_roll: -0.0488, r_hip_yaw: 0.0731, r_hip_roll: -0.0091, r_hip_pitch: 0.4114, r_knee: 0.666, r_ankle_pitch: 0.3365,
    r_ankle_roll: 0.0147}
- beat: 12.375
  pose: {head_pan: -0.057, head_tilt: -0.2241, l_shoulder_pitch: 0.9866, l_shoulder_roll: 0.7806, l_elbow: 0.9734, r_shoulder_pitch: 1.7123, r_shoulder_roll: -0.2456, r_elbow: 2.0329, l_hip_yaw: 0.0721,
    l_hip_roll: 0.0607, l_hip_pitch: 0.4787, l_knee: 0.6767, l_ankle_pitch: 0.2764, l_ankle_roll: -0.0512, r_hip_yaw: 0.0672, r_hip_roll: -0.0026, r_hip_pitch: 0.4036, r_knee: 0.6643, r_ankle_pitch: 0.3389,
    r_ankle_roll: 0.0122}
- beat: 12.5
  pose: {head_pan: -0.0563, head_tilt: -0.2231, l_shoulder_pitch: 0.9869, l_shoulder_roll: 0.7808, l_elbow: 0.9747, r_shoulder_pitch: 1.7116, r_shoulder_roll: -0.2454, r_elbow: 2.0337, l_hip_yaw: 0.0631,
    l_hip_roll: 0.0664, l_hip_pitch: 0.4761, l_knee: 0.6808, l_ankle_pitch: 0.2791, l_ankle_roll: -0.0533, r_hip_yaw: 0.0584, r_hip_roll: 0.0033, r_hip_pitch: 0.3952, r_knee: 0.6633, r_ankle_pitch: 0.3423,
    r_ankle_roll: 0.01}
- beat: 12.625
  pose: {head_pan: -0.0557, head_tilt: -0.2221, l_shoulder_pitch: 0.9871, l_shoulder_roll: 0.7803, l_elbow: 0.9757, r_shoulder_pitch: 1.7107, r_shoulder_roll: -0.2444, r_elbow: 2.0343, l_hip_yaw: 0.0519,
    l_hip_roll: 0.0714, l_hip_pitch: 0.4738, l_knee: 0.6843, l_ankle_pitch: 0.281, l_ankle_roll: -0.0552, r_hip_yaw: 0.0474, r_hip_roll: 0.0085, r_hip_pitch: 0.3868, r_knee: 0.6629, r_ankle_pitch: 0.3464,
    r_ankle_roll: 0.0079}
- beat: 12.75
  pose: {head_pan: -0.0553, head_tilt: -0.2211, l_shoulder_pitch: 0.9869, l_shoulder_roll: 0.7793, l_elbow: 0.9769, r_shoulder_pitch: 1.7089, r_shoulder_roll: -0.243, r_elbow: 2.0344, l_hip_yaw: 0.0385,
    l_hip_roll: 0.076, l_hip_pitch: 0.472, l_knee: 0.6873, l_ankle_pitch: 0.2822, l_ankle_roll: -0.057, r_hip_yaw: 0.0343, r_hip_roll: 0.0132, r_hip_pitch: 0.3787, r_knee: 0.6626, r_ankle_pitch: 0.3507,
    r_ankle_roll: 0.006}
- beat: 12.875
  pose: {head_pan: -0.055, head_tilt: -0.22, l_shoulder_pitch: 0.9858, l_shoulder_roll: 0.7784, l_elbow: 0.978, r_shoulder_pitch: 1.7064, r_shoulder_roll: -0.2418, r_elbow: 2.0342, l_hip_yaw: 0.0234, l_hip_roll: 0.0802,
    l_hip_pitch: 0.4711, l_knee: 0.6897, l_ankle_pitch: 0.2825, l_ankle_roll: -0.0587, r_hip_yaw: 0.0194, r_hip_roll: 0.0174, r_hip_pitch: 0.3711, r_knee: 0.6626, r_ankle_pitch: 0.3551, r_ankle_roll: 0.0043}
- beat: 13
  pose: {head_pan: -0.0549, head_tilt: -0.2189, l_shoulder_pitch: 0.9837, l_shoulder_roll: 0.7779, l_elbow: 0.9788, r_shoulder_pitch: 1.7042, r_shoulder_roll: -0.241, r_elbow: 2.0336, l_hip_yaw: 0.0068,
    l_hip_roll: 0.0839, l_hip_pitch: 0.471, l_knee: 0.6915, l_ankle_pitch: 0.2819, l_ankle_roll: -0.0602, r_hip_yaw: 0.0029, r_hip_roll: 0.0211, r_hip_pitch: 0.3642, r_knee: 0.6626, r_ankle_pitch: 0.3596,
    r_ankle_roll: 0.0027}
- beat: 13.125
  pose: {head_pan: -0.055, head_tilt: -0.2179, l_shoulder_pitch: 0.9812, l_shoulder_roll: 0.7777, l_elbow: 0.979, r_shoulder_pitch: 1.7028, r_shoulder_roll: -0.2402, r_elbow: 2.033, l_hip_yaw: -0.0112,
    l_hip_roll: 0.0874, l_hip_pitch: 0.4718, l_knee: 0.6927, l_ankle_pitch: 0.2806, l_ankle_roll: -0.0618, r_hip_yaw: -0.0149, r_hip_roll: 0.0245, r_hip_pitch: 0.3579, r_knee: 0.6626, r_ankle_pitch: 0.3641,
    r_ankle_roll: 0.0013}
- beat: 13.25
  pose: {head_pan: -0.0552, head_tilt: -0.2171, l_shoulder_pitch: 0.9789, l_shoulder_roll: 0.7774, l_elbow: 0.979, r_shoulder_pitch: 1.7015, r_shoulder_roll: -0.2391, r_elbow: 2.0325, l_hip_yaw: -0.0304,
    l_hip_roll: 0.0908, l_hip_pitch: 0.4733, l_knee: 0.6936, l_ankle_pitch: 0.2786, l_ankle_roll: -0.0633, r_hip_yaw: -0.0341, r_hip_roll: 0.0276, r_hip_pitch: 0.3521, r_knee: 0.6626, r_ankle_pitch: 0.3686,
    r_ankle_roll: -0.0}
- beat: 13.375
  pose: {head_pan: -0.0553, head_tilt: -0.2166, l_shoulder_pitch: 0.9773, l_shoulder_roll: 0.7766, l_elbow: 0.9793, r_shoulder_pitch: 1.6998, r_shoulder_roll: -0.2379, r_elbow: 2.0326, l_hip_yaw: -0.0511,
    l_hip_roll: 0.0941, l_hip_pitch: 0.4757, l_knee: 0.6939, l_ankle_pitch: 0.2757, l_ankle_roll: -0.0649, r_hip_yaw: -0.0548, r_hip_roll: 0.0305, r_hip_pitch: 0.347, r_knee: 0.6627, r_ankle_pitch: 0.373,
    r_ankle_roll: -0.0012}
- beat: 13.5
  pose: {head_pan: -0.0554, head_tilt: -0.2163, l_shoulder_pitch: 0.9761, l_shoulder_roll: 0.775, l_elbow: 0.9801, r_shoulder_pitch: 1.6976, r_shoulder_roll: -0.2369, r_elbow: 2.0331, l_hip_yaw: -0.0731,
    l_hip_roll: 0.0973, l_hip_pitch: 0.4794, l_knee: 0.6934, l_ankle_pitch: 0.2718, l_ankle_roll: -0.0665, r_hip_yaw: -0.0768, r_hip_roll: 0.0332, r_hip_pitch: 0.343, r_knee: 0.6628, r_ankle_pitch: 0.3772,
    r_ankle_roll: -0.0023}
- beat: 13.625
  pose: {head_pan: -0.0553, head_tilt: -0.2159, l_shoulder_pitch: 0.9747, l_shoulder_roll: 0.7729, l_elbow: 0.9814, r_shoulder_pitch: 1.6951, r_shoulder_roll: -0.2367, r_elbow: 2.0338, l_hip_yaw: -0.0959,
    l_hip_roll: 0.1006, l_hip_pitch: 0.4846, l_knee: 0.692, l_ankle_pitch: 0.2666, l_ankle_roll: -0.0682, r_hip_yaw: -0.0998, r_hip_roll: 0.0357, r_hip_pitch: 0.3407, r_knee: 0.6628, r_ankle_pitch: 0.381,
    r_ankle_roll: -0.0032}
- beat: 13.75
  pose: {head_pan: -0.0554, head_tilt: -0.2151, l_shoulder_pitch: 0.9741, l_shoulder_roll: 0.7711, l_elbow: 0.9821, r_shoulder_pitch: 1.6928, r_shoulder_roll: -0.238, r_elbow: 2.0348, l_hip_yaw: -0.1191,
    l_hip_roll: 0.1045, l_hip_pitch: 0.491, l_knee: 0.69, l_ankle_pitch: 0.2606, l_ankle_roll: -0.0701, r_hip_yaw: -0.1231, r_hip_roll: 0.0386, r_hip_pitch: 0.3396, r_knee: 0.6627, r_ankle_pitch: 0.3843,
    r_ankle_roll: -0.0042}
- beat: 13.875
  pose: {head_pan: -0.0556, head_tilt: -0.2136, l_shoulder_pitch: 0.9758, l_shoulder_roll: 0.7697, l_elbow: 0.9823, r_shoulder_pitch: 1.6925, r_shoulder_roll: -0.2415, r_elbow: 2.0364, l_hip_yaw: -0.1427,
    l_hip_roll: 0.1093, l_hip_pitch: 0.4986, l_knee: 0.6876, l_ankle_pitch: 0.2538, l_ankle_roll: -0.0725, r_hip_yaw: -0.1471, r_hip_roll: 0.0423, r_hip_pitch: 0.3397, r_knee: 0.6622, r_ankle_pitch: 0.387,
    r_ankle_roll: -0.0053}
- beat: 14
  pose: {head_pan: -0.0556, head_tilt: -0.2115, l_shoulder_pitch: 0.9794, l_shoulder_roll: 0.7683, l_elbow: 0.9828, r_shoulder_pitch: 1.6942, r_shoulder_roll: -0.246, r_elbow: 2.0382, l_hip_yaw: -0.167,
    l_hip_roll: 0.1152, l_hip_pitch: 0.5074, l_knee: 0.6848, l_ankle_pitch: 0.2464, l_ankle_roll: -0.0753, r_hip_yaw: -0.1717, r_hip_roll: 0.0467, r_hip_pitch: 0.3407, r_knee: 0.6615, r_ankle_pitch: 0.3894,
    r_ankle_roll: -0.0066}
- beat: 14.125
  pose: {head_pan: -0.0555, head_tilt: -0.2091, l_shoulder_pitch: 0.9857, l_shoulder_roll: 0.7672, l_elbow: 0.9825, r_shoulder_pitch: 1.6968, r_shoulder_roll: -0.2495, r_elbow: 2.0392, l_hip_yaw: -0.1914,
    l_hip_roll: 0.1226, l_hip_pitch: 0.5174, l_knee: 0.6814, l_ankle_pitch: 0.2381, l_ankle_roll: -0.0788, r_hip_yaw: -0.1966, r_hip_roll: 0.0524, r_hip_pitch: 0.3429, r_knee: 0.6604, r_ankle_pitch: 0.3911,
    r_ankle_roll: -0.0083}
- beat: 14.25
  pose: {head_pan: -0.0551, head_tilt: -0.2066, l_shoulder_pitch: 0.9937, l_shoulder_roll: 0.7666, l_elbow: 0.9807, r_shoulder_pitch: 1.6993, r_shoulder_roll: -0.2513, r_elbow: 2.0396, l_hip_yaw: -0.2147,
    l_hip_roll: 0.1312, l_hip_pitch: 0.5282, l_knee: 0.6777, l_ankle_pitch: 0.2294, l_ankle_roll: -0.0827, r_hip_yaw: -0.2205, r_hip_roll: 0.0592, r_hip_pitch: 0.3463, r_knee: 0.6591, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0104}
- beat: 14.375
  pose: {head_pan: -0.0542, head_tilt: -0.2048, l_shoulder_pitch: 1.0026, l_shoulder_roll: 0.7657, l_elbow: 0.9769, r_shoulder_pitch: 1.7034, r_shoulder_roll: -0.2522, r_elbow: 2.0399, l_hip_yaw: -0.2351,
    l_hip_roll: 0.14, l_hip_pitch: 0.5386, l_knee: 0.674, l_ankle_pitch: 0.2213, l_ankle_roll: -0.0867, r_hip_yaw: -0.2415, r_hip_roll: 0.0661, r_hip_pitch: 0.3503, r_knee: 0.6578, r_ankle_pitch: 0.3927,
    r_ankle_roll: -0.0125}
- beat: 14.5
  pose: {head_pan: -0.0527, head_tilt: -0.2034, l_shoulder_pitch: 1.0115, l_shoulder_roll: 0.7643, l_elbow: 0.9722, r_shoulder_pitch: 1.7108, r_shoulder_roll: -0.2531, r_elbow: 2.0402, l_hip_yaw: -0.2508,
    l_hip_roll: 0.1473, l_hip_pitch: 0.5468, l_knee: 0.671, l_ankle_pitch: 0.2148, l_ankle_roll: -0.0899, r_hip_yaw: -0.2577, r_hip_roll: 0.072, r_hip_pitch: 0.3536, r_knee: 0.6568, r_ankle_pitch: 0.393,
    r_ankle_roll: -0.0143}
- beat: 14.625
  pose: {head_pan: -0.0506, head_tilt: -0.2019, l_shoulder_pitch: 1.0174, l_shoulder_roll: 0.7616, l_elbow: 0.9695, r_shoulder_pitch: 1.7182, r_shoulder_roll: -0.2529, r_elbow: 2.0392, l_hip_yaw: -0.256,
    l_hip_roll: 0.1519, l_hip_pitch: 0.5511, l_knee: 0.6703, l_ankle_pitch: 0.2123, l_ankle_roll: -0.0918, r_hip_yaw: -0.2631, r_hip_roll: 0.0759, r_hip_pitch: 0.3556, r_knee: 0.6555, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0155}
- beat: 14.75
  pose: {head_pan: -0.0486, head_tilt: -0.2012, l_shoulder_pitch: 1.0182, l_shoulder_roll: 0.7554, l_elbow: 0.9707, r_shoulder_pitch: 1.72, r_shoulder_roll: -0.2525, r_elbow: 2.0377, l_hip_yaw: -0.2467,
    l_hip_roll: 0.1541, l_hip_pitch: 0.5511, l_knee: 0.6734, l_ankle_pitch: 0.2152, l_ankle_roll: -0.0922, r_hip_yaw: -0.2537, r_hip_roll: 0.0788, r_hip_pitch: 0.3557, r_knee: 0.6528, r_ankle_pitch: 0.3891,
    r_ankle_roll: -0.0166}
- beat: 14.875
  pose: {head_pan: -0.0477, head_tilt: -0.2017, l_shoulder_pitch: 1.0161, l_shoulder_roll: 0.7432, l_elbow: 0.9729, r_shoulder_pitch: 1.7183, r_shoulder_roll: -0.2563, r_elbow: 2.038, l_hip_yaw: -0.2178,
    l_hip_roll: 0.1541, l_hip_pitch: 0.5458, l_knee: 0.6818, l_ankle_pitch: 0.2253, l_ankle_roll: -0.091, r_hip_yaw: -0.2244, r_hip_roll: 0.081, r_hip_pitch: 0.354, r_knee: 0.6481, r_ankle_pitch: 0.3826,
    r_ankle_roll: -0.0175}
- beat: 15
  pose: {head_pan: -0.0483, head_tilt: -0.2033, l_shoulder_pitch: 1.0131, l_shoulder_roll: 0.724, l_elbow: 0.9721, r_shoulder_pitch: 1.7205, r_shoulder_roll: -0.2662, r_elbow: 2.0415, l_hip_yaw: -0.1699,
    l_hip_roll: 0.1512, l_hip_pitch: 0.5365, l_knee: 0.6929, l_ankle_pitch: 0.2407, l_ankle_roll: -0.088, r_hip_yaw: -0.1759, r_hip_roll: 0.0811, r_hip_pitch: 0.3532, r_knee: 0.6424, r_ankle_pitch: 0.3727,
    r_ankle_roll: -0.0176}
- beat: 15.125
  pose: {head_pan: -0.0507, head_tilt: -0.2059, l_shoulder_pitch: 1.0101, l_shoulder_roll: 0.7007, l_elbow: 0.9678, r_shoulder_pitch: 1.727, r_shoulder_roll: -0.2782, r_elbow: 2.0478, l_hip_yaw: -0.1019,
    l_hip_roll: 0.1453, l_hip_pitch: 0.5243, l_knee: 0.704, l_ankle_pitch: 0.2592, l_ankle_roll: -0.0835, r_hip_yaw: -0.1073, r_hip_roll: 0.0781, r_hip_pitch: 0.3569, r_knee: 0.6365, r_ankle_pitch: 0.3585,
    r_ankle_roll: -0.0162}
- beat: 15.25
  pose: {head_pan: -0.0548, head_tilt: -0.2087, l_shoulder_pitch: 1.014, l_shoulder_roll: 0.6771, l_elbow: 0.9589, r_shoulder_pitch: 1.7323, r_shoulder_roll: -0.2865, r_elbow: 2.0564, l_hip_yaw: -0.0171,
    l_hip_roll: 0.1385, l_hip_pitch: 0.5123, l_knee: 0.7139, l_ankle_pitch: 0.2789, l_ankle_roll: -0.079, r_hip_yaw: -0.0222, r_hip_roll: 0.0729, r_hip_pitch: 0.3668, r_knee: 0.6298, r_ankle_pitch: 0.3397,
    r_ankle_roll: -0.0133}
- beat: 15.375
  pose: {head_pan: -0.0594, head_tilt: -0.211, l_shoulder_pitch: 1.031, l_shoulder_roll: 0.6534, l_elbow: 0.9467, r_shoulder_pitch: 1.7349, r_shoulder_roll: -0.2878, r_elbow: 2.0657, l_hip_yaw: 0.0755,
    l_hip_roll: 0.1312, l_hip_pitch: 0.5038, l_knee: 0.7213, l_ankle_pitch: 0.2966, l_ankle_roll: -0.0749, r_hip_yaw: 0.0702, r_hip_roll: 0.065, r_hip_pitch: 0.3838, r_knee: 0.6225, r_ankle_pitch: 0.3173,
    r_ankle_roll: -0.0085}
- beat: 15.5
  pose: {head_pan: -0.0625, head_tilt: -0.2132, l_shoulder_pitch: 1.0557, l_shoulder_roll: 0.6309, l_elbow: 0.9395, r_shoulder_pitch: 1.7359, r_shoulder_roll: -0.2814, r_elbow: 2.0704, l_hip_yaw: 0.1642,
    l_hip_roll: 0.1204, l_hip_pitch: 0.4999, l_knee: 0.7245, l_ankle_pitch: 0.3094, l_ankle_roll: -0.0704, r_hip_yaw: 0.1583, r_hip_roll: 0.0512, r_hip_pitch: 0.4064, r_knee: 0.6165, r_ankle_pitch: 0.2944,
    r_ankle_roll: -0.001}
- beat: 15.625
  pose: {head_pan: -0.0631, head_tilt: -0.2166, l_shoulder_pitch: 1.0754, l_shoulder_roll: 0.6175, l_elbow: 0.9453, r_shoulder_pitch: 1.7342, r_shoulder_roll: -0.27, r_elbow: 2.0678, l_hip_yaw: 0.2396,
    l_hip_roll: 0.1051, l_hip_pitch: 0.4985, l_knee: 0.7235, l_ankle_pitch: 0.3172, l_ankle_roll: -0.0651, r_hip_yaw: 0.2328, r_hip_roll: 0.0315, r_hip_pitch: 0.4303, r_knee: 0.6133, r_ankle_pitch: 0.2747,
    r_ankle_roll: 0.0088}
- beat: 15.75
  pose: {head_pan: -0.0621, head_tilt: -0.2205, l_shoulder_pitch: 1.0836, l_shoulder_roll: 0.6205, l_elbow: 0.9618, r_shoulder_pitch: 1.7332, r_shoulder_roll: -0.2594, r_elbow: 2.0624, l_hip_yaw: 0.2953,
    l_hip_roll: 0.0864, l_hip_pitch: 0.4976, l_knee: 0.7188, l_ankle_pitch: 0.3205, l_ankle_roll: -0.0591, r_hip_yaw: 0.2876, r_hip_roll: 0.0085, r_hip_pitch: 0.4512, r_knee: 0.613, r_ankle_pitch: 0.2607,
    r_ankle_roll: 0.0192}
- beat: 15.875
  pose: {head_pan: -0.0615, head_tilt: -0.2226, l_shoulder_pitch: 1.0844, l_shoulder_roll: 0.6337, l_elbow: 0.9764, r_shoulder_pitch: 1.7384, r_shoulder_roll: -0.2545, r_elbow: 2.0611, l_hip_yaw: 0.3319,
    l_hip_roll: 0.0676, l_hip_pitch: 0.4964, l_knee: 0.7121, l_ankle_pitch: 0.3205, l_ankle_roll: -0.0532, r_hip_yaw: 0.3233, r_hip_roll: -0.0136, r_hip_pitch: 0.4672, r_knee: 0.6147, r_ankle_pitch: 0.2521,
    r_ankle_roll: 0.0285}
- beat: 16
  pose: {head_pan: -0.0616, head_tilt: -0.2232, l_shoulder_pitch: 1.0822, l_shoulder_roll: 0.6464, l_elbow: 0.9815, r_shoulder_pitch: 1.7465, r_shoulder_roll: -0.2551, r_elbow: 2.0646, l_hip_yaw: 0.349,
    l_hip_roll: 0.0531, l_hip_pitch: 0.4953, l_knee: 0.7057, l_ankle_pitch: 0.3187, l_ankle_roll: -0.0485, r_hip_yaw: 0.34, r_hip_roll: -0.0298, r_hip_pitch: 0.4769, r_knee: 0.6173, r_ankle_pitch: 0.2486,
    r_ankle_roll: 0.0349}
