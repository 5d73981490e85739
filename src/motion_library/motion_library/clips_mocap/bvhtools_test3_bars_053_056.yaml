# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_053_056
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 53-56
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0127, head_tilt: -0.3052, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.3112, l_elbow: 2.0007, r_shoulder_pitch: -0.0845, r_shoulder_roll: -0.2476, r_elbow: 1.9534, l_hip_yaw: -0.015,
    l_hip_roll: 0.0594, l_hip_pitch: 0.0566, l_knee: 0.6615, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0633, r_hip_yaw: -0.0081, r_hip_roll: -0.0685, r_hip_pitch: 0.4244, r_knee: 0.7739, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0647}
- beat: 0.125
  pose: {head_pan: 0.0127, head_tilt: -0.3038, l_shoulder_pitch: -0.0807, l_shoulder_roll: 0.3076, l_elbow: 1.967, r_shoulder_pitch: -0.0874, r_shoulder_roll: -0.2459, r_elbow: 1.909, l_hip_yaw: -0.0135,
    l_hip_roll: 0.0596, l_hip_pitch: 0.056, l_knee: 0.6614, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0633, r_hip_yaw: -0.0065, r_hip_roll: -0.0682, r_hip_pitch: 0.4245, r_knee: 0.774, r_ankle_pitch: 0.2949,
    r_ankle_roll: 0.0647}
- beat: 0.25
  pose: {head_pan: 0.012, head_tilt: -0.3011, l_shoulder_pitch: -0.0902, l_shoulder_roll: 0.3029, l_elbow: 1.9208, r_shoulder_pitch: -0.0903, r_shoulder_roll: -0.245, r_elbow: 1.8561, l_hip_yaw: -0.0133,
    l_hip_roll: 0.0601, l_hip_pitch: 0.0564, l_knee: 0.6617, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0635, r_hip_yaw: -0.0063, r_hip_roll: -0.0677, r_hip_pitch: 0.4246, r_knee: 0.7735, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0645}
- beat: 0.375
  pose: {head_pan: 0.0111, head_tilt: -0.2976, l_shoulder_pitch: -0.0992, l_shoulder_roll: 0.2963, l_elbow: 1.8688, r_shoulder_pitch: -0.0967, r_shoulder_roll: -0.2464, r_elbow: 1.8077, l_hip_yaw: -0.0135,
    l_hip_roll: 0.0606, l_hip_pitch: 0.0569, l_knee: 0.662, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0636, r_hip_yaw: -0.0066, r_hip_roll: -0.0672, r_hip_pitch: 0.4246, r_knee: 0.7729, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0644}
- beat: 0.5
  pose: {head_pan: 0.0104, head_tilt: -0.2937, l_shoulder_pitch: -0.1076, l_shoulder_roll: 0.2889, l_elbow: 1.8162, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.2488, r_elbow: 1.7676, l_hip_yaw: -0.0133,
    l_hip_roll: 0.061, l_hip_pitch: 0.0571, l_knee: 0.662, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0636, r_hip_yaw: -0.0065, r_hip_roll: -0.0668, r_hip_pitch: 0.4247, r_knee: 0.7726, r_ankle_pitch: 0.2941,
    r_ankle_roll: 0.0644}
- beat: 0.625
  pose: {head_pan: 0.0102, head_tilt: -0.2899, l_shoulder_pitch: -0.117, l_shoulder_roll: 0.2817, l_elbow: 1.766, r_shoulder_pitch: -0.1348, r_shoulder_roll: -0.25, r_elbow: 1.73, l_hip_yaw: -0.012, l_hip_roll: 0.0613,
    l_hip_pitch: 0.0566, l_knee: 0.6616, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0636, r_hip_yaw: -0.0052, r_hip_roll: -0.0665, r_hip_pitch: 0.4249, r_knee: 0.7728, r_ankle_pitch: 0.2944, r_ankle_roll: 0.0644}
- beat: 0.75
  pose: {head_pan: 0.0105, head_tilt: -0.286, l_shoulder_pitch: -0.1278, l_shoulder_roll: 0.2742, l_elbow: 1.7208, r_shoulder_pitch: -0.1621, r_shoulder_roll: -0.2516, r_elbow: 1.6898, l_hip_yaw: -0.0095,
    l_hip_roll: 0.0613, l_hip_pitch: 0.0558, l_knee: 0.6609, l_ankle_pitch: 0.5523, l_ankle_roll: -0.0635, r_hip_yaw: -0.0028, r_hip_roll: -0.0665, r_hip_pitch: 0.4256, r_knee: 0.7732, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0645}
- beat: 0.875
  pose: {head_pan: 0.0111, head_tilt: -0.2817, l_shoulder_pitch: -0.1381, l_shoulder_roll: 0.266, l_elbow: 1.682, r_shoulder_pitch: -0.1863, r_shoulder_roll: -0.2564, r_elbow: 1.651, l_hip_yaw: -0.0061,
    l_hip_roll: 0.0611, l_hip_pitch: 0.0552, l_knee: 0.6601, l_ankle_pitch: 0.5528, l_ankle_roll: -0.0633, r_hip_yaw: 0.0006, r_hip_roll: -0.0667, r_hip_pitch: 0.4268, r_knee: 0.7736, r_ankle_pitch: 0.2947,
    r_ankle_roll: 0.0647}
- beat: 1
  pose: {head_pan: 0.012, head_tilt: -0.2772, l_shoulder_pitch: -0.1448, l_shoulder_roll: 0.2574, l_elbow: 1.647, r_shoulder_pitch: -0.2071, r_shoulder_roll: -0.265, r_elbow: 1.6208, l_hip_yaw: -0.0025,
    l_hip_roll: 0.0608, l_hip_pitch: 0.055, l_knee: 0.6593, l_ankle_pitch: 0.5533, l_ankle_roll: -0.0629, r_hip_yaw: 0.004, r_hip_roll: -0.0671, r_hip_pitch: 0.4283, r_knee: 0.7738, r_ankle_pitch: 0.2944,
    r_ankle_roll: 0.0651}
- beat: 1.125
  pose: {head_pan: 0.0129, head_tilt: -0.2732, l_shoulder_pitch: -0.143, l_shoulder_roll: 0.2477, l_elbow: 1.6071, r_shoulder_pitch: -0.2288, r_shoulder_roll: -0.2737, r_elbow: 1.5981, l_hip_yaw: 0.0003,
    l_hip_roll: 0.0603, l_hip_pitch: 0.0546, l_knee: 0.6587, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0625, r_hip_yaw: 0.0068, r_hip_roll: -0.0676, r_hip_pitch: 0.4294, r_knee: 0.774, r_ankle_pitch: 0.2942,
    r_ankle_roll: 0.0655}
- beat: 1.25
  pose: {head_pan: 0.014, head_tilt: -0.27, l_shoulder_pitch: -0.1295, l_shoulder_roll: 0.2339, l_elbow: 1.5532, r_shoulder_pitch: -0.2542, r_shoulder_roll: -0.2791, r_elbow: 1.5684, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0591, l_hip_pitch: 0.0539, l_knee: 0.6579, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0619, r_hip_yaw: 0.0088, r_hip_roll: -0.0687, r_hip_pitch: 0.4301, r_knee: 0.7748, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0662}
- beat: 1.375
  pose: {head_pan: 0.0153, head_tilt: -0.267, l_shoulder_pitch: -0.1049, l_shoulder_roll: 0.2142, l_elbow: 1.4842, r_shoulder_pitch: -0.2803, r_shoulder_roll: -0.2835, r_elbow: 1.5214, l_hip_yaw: 0.0044,
    l_hip_roll: 0.0573, l_hip_pitch: 0.0529, l_knee: 0.6571, l_ankle_pitch: 0.5541, l_ankle_roll: -0.0609, r_hip_yaw: 0.0108, r_hip_roll: -0.0706, r_hip_pitch: 0.4307, r_knee: 0.7758, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0672}
- beat: 1.5
  pose: {head_pan: 0.0166, head_tilt: -0.2636, l_shoulder_pitch: -0.074, l_shoulder_roll: 0.1909, l_elbow: 1.4067, r_shoulder_pitch: -0.3011, r_shoulder_roll: -0.2922, r_elbow: 1.4574, l_hip_yaw: 0.0066,
    l_hip_roll: 0.055, l_hip_pitch: 0.052, l_knee: 0.6564, l_ankle_pitch: 0.5542, l_ankle_roll: -0.0596, r_hip_yaw: 0.013, r_hip_roll: -0.0729, r_hip_pitch: 0.4314, r_knee: 0.7768, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0685}
- beat: 1.625
  pose: {head_pan: 0.0181, head_tilt: -0.2592, l_shoulder_pitch: -0.0428, l_shoulder_roll: 0.1702, l_elbow: 1.3295, r_shoulder_pitch: -0.3091, r_shoulder_roll: -0.3079, r_elbow: 1.3819, l_hip_yaw: 0.0095,
    l_hip_roll: 0.0529, l_hip_pitch: 0.0516, l_knee: 0.656, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0583, r_hip_yaw: 0.0159, r_hip_roll: -0.075, r_hip_pitch: 0.4324, r_knee: 0.7772, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.0698}
- beat: 1.75
  pose: {head_pan: 0.0198, head_tilt: -0.2535, l_shoulder_pitch: -0.0106, l_shoulder_roll: 0.1545, l_elbow: 1.2544, r_shoulder_pitch: -0.3064, r_shoulder_roll: -0.3276, r_elbow: 1.3009, l_hip_yaw: 0.0134,
    l_hip_roll: 0.0515, l_hip_pitch: 0.052, l_knee: 0.6559, l_ankle_pitch: 0.5544, l_ankle_roll: -0.0571, r_hip_yaw: 0.0197, r_hip_roll: -0.0764, r_hip_pitch: 0.434, r_knee: 0.7768, r_ankle_pitch: 0.2933,
    r_ankle_roll: 0.071}
- beat: 1.875
  pose: {head_pan: 0.0217, head_tilt: -0.247, l_shoulder_pitch: 0.0263, l_shoulder_roll: 0.14, l_elbow: 1.18, r_shoulder_pitch: -0.3011, r_shoulder_roll: -0.3485, r_elbow: 1.222, l_hip_yaw: 0.0178, l_hip_roll: 0.0506,
    l_hip_pitch: 0.0536, l_knee: 0.6562, l_ankle_pitch: 0.5543, l_ankle_roll: -0.0561, r_hip_yaw: 0.024, r_hip_roll: -0.0774, r_hip_pitch: 0.4363, r_knee: 0.7754, r_ankle_pitch: 0.2908, r_ankle_roll: 0.072}
- beat: 2
  pose: {head_pan: 0.0233, head_tilt: -0.2393, l_shoulder_pitch: 0.0663, l_shoulder_roll: 0.1221, l_elbow: 1.11, r_shoulder_pitch: -0.2987, r_shoulder_roll: -0.371, r_elbow: 1.1566, l_hip_yaw: 0.0221, l_hip_roll: 0.05,
    l_hip_pitch: 0.0565, l_knee: 0.6567, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0551, r_hip_yaw: 0.028, r_hip_roll: -0.078, r_hip_pitch: 0.4392, r_knee: 0.773, r_ankle_pitch: 0.2874, r_ankle_roll: 0.073}
- beat: 2.125
  pose: {head_pan: 0.0245, head_tilt: -0.2299, l_shoulder_pitch: 0.1022, l_shoulder_roll: 0.0997, l_elbow: 1.051, r_shoulder_pitch: -0.3012, r_shoulder_roll: -0.3981, r_elbow: 1.1173, l_hip_yaw: 0.0263,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0607, l_knee: 0.6573, l_ankle_pitch: 0.5532, l_ankle_roll: -0.054, r_hip_yaw: 0.0318, r_hip_roll: -0.0787, r_hip_pitch: 0.4429, r_knee: 0.7697, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0742}
- beat: 2.25
  pose: {head_pan: 0.0256, head_tilt: -0.2191, l_shoulder_pitch: 0.1316, l_shoulder_roll: 0.0785, l_elbow: 1.0051, r_shoulder_pitch: -0.31, r_shoulder_roll: -0.4305, r_elbow: 1.1043, l_hip_yaw: 0.0318,
    l_hip_roll: 0.0486, l_hip_pitch: 0.0651, l_knee: 0.6577, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0527, r_hip_yaw: 0.0369, r_hip_roll: -0.0795, r_hip_pitch: 0.4473, r_knee: 0.7663, r_ankle_pitch: 0.2789,
    r_ankle_roll: 0.0754}
- beat: 2.375
  pose: {head_pan: 0.027, head_tilt: -0.2084, l_shoulder_pitch: 0.1567, l_shoulder_roll: 0.0638, l_elbow: 0.9735, r_shoulder_pitch: -0.3274, r_shoulder_roll: -0.4664, r_elbow: 1.1114, l_hip_yaw: 0.0386,
    l_hip_roll: 0.0478, l_hip_pitch: 0.0688, l_knee: 0.6578, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0517, r_hip_yaw: 0.0433, r_hip_roll: -0.0804, r_hip_pitch: 0.4518, r_knee: 0.7634, r_ankle_pitch: 0.2747,
    r_ankle_roll: 0.0766}
- beat: 2.5
  pose: {head_pan: 0.0282, head_tilt: -0.1993, l_shoulder_pitch: 0.1761, l_shoulder_roll: 0.0536, l_elbow: 0.9559, r_shoulder_pitch: -0.3535, r_shoulder_roll: -0.5033, r_elbow: 1.1354, l_hip_yaw: 0.045,
    l_hip_roll: 0.0471, l_hip_pitch: 0.071, l_knee: 0.6576, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0507, r_hip_yaw: 0.0494, r_hip_roll: -0.0812, r_hip_pitch: 0.4554, r_knee: 0.7615, r_ankle_pitch: 0.2716,
    r_ankle_roll: 0.0776}
- beat: 2.625
  pose: {head_pan: 0.0287, head_tilt: -0.193, l_shoulder_pitch: 0.1853, l_shoulder_roll: 0.0412, l_elbow: 0.9462, r_shoulder_pitch: -0.384, r_shoulder_roll: -0.5383, r_elbow: 1.1756, l_hip_yaw: 0.0486,
    l_hip_roll: 0.0462, l_hip_pitch: 0.0716, l_knee: 0.6574, l_ankle_pitch: 0.5525, l_ankle_roll: -0.0498, r_hip_yaw: 0.0528, r_hip_roll: -0.0821, r_hip_pitch: 0.457, r_knee: 0.7607, r_ankle_pitch: 0.2704,
    r_ankle_roll: 0.0786}
- beat: 2.75
  pose: {head_pan: 0.0288, head_tilt: -0.1888, l_shoulder_pitch: 0.186, l_shoulder_roll: 0.0257, l_elbow: 0.9372, r_shoulder_pitch: -0.4109, r_shoulder_roll: -0.5694, r_elbow: 1.2253, l_hip_yaw: 0.0494,
    l_hip_roll: 0.0452, l_hip_pitch: 0.0718, l_knee: 0.6574, l_ankle_pitch: 0.5527, l_ankle_roll: -0.0488, r_hip_yaw: 0.0536, r_hip_roll: -0.0832, r_hip_pitch: 0.4573, r_knee: 0.7604, r_ankle_pitch: 0.2702,
    r_ankle_roll: 0.0796}
- beat: 2.875
  pose: {head_pan: 0.0286, head_tilt: -0.1858, l_shoulder_pitch: 0.1836, l_shoulder_roll: 0.011, l_elbow: 0.9279, r_shoulder_pitch: -0.4298, r_shoulder_roll: -0.596, r_elbow: 1.2766, l_hip_yaw: 0.0486,
    l_hip_roll: 0.0442, l_hip_pitch: 0.072, l_knee: 0.6574, l_ankle_pitch: 0.5527, l_ankle_roll: -0.048, r_hip_yaw: 0.0528, r_hip_roll: -0.0841, r_hip_pitch: 0.457, r_knee: 0.7602, r_ankle_pitch: 0.2704,
    r_ankle_roll: 0.0804}
- beat: 3
  pose: {head_pan: 0.0283, head_tilt: -0.1834, l_shoulder_pitch: 0.1827, l_shoulder_roll: -0.002, l_elbow: 0.9171, r_shoulder_pitch: -0.4411, r_shoulder_roll: -0.6177, r_elbow: 1.327, l_hip_yaw: 0.0468,
    l_hip_roll: 0.0434, l_hip_pitch: 0.0724, l_knee: 0.6577, l_ankle_pitch: 0.5525, l_ankle_roll: -0.0473, r_hip_yaw: 0.0511, r_hip_roll: -0.0849, r_hip_pitch: 0.4566, r_knee: 0.76, r_ankle_pitch: 0.2705,
    r_ankle_roll: 0.0811}
- beat: 3.125
  pose: {head_pan: 0.0278, head_tilt: -0.1808, l_shoulder_pitch: 0.1869, l_shoulder_roll: -0.0166, l_elbow: 0.9031, r_shoulder_pitch: -0.4485, r_shoulder_roll: -0.6326, r_elbow: 1.376, l_hip_yaw: 0.0441,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0732, l_knee: 0.6581, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0467, r_hip_yaw: 0.0483, r_hip_roll: -0.0857, r_hip_pitch: 0.4559, r_knee: 0.7596, r_ankle_pitch: 0.2707,
    r_ankle_roll: 0.0817}
- beat: 3.25
  pose: {head_pan: 0.0271, head_tilt: -0.1776, l_shoulder_pitch: 0.1967, l_shoulder_roll: -0.0333, l_elbow: 0.8879, r_shoulder_pitch: -0.4557, r_shoulder_roll: -0.6407, r_elbow: 1.4188, l_hip_yaw: 0.0408,
    l_hip_roll: 0.0417, l_hip_pitch: 0.0742, l_knee: 0.6586, l_ankle_pitch: 0.5514, l_ankle_roll: -0.046, r_hip_yaw: 0.0451, r_hip_roll: -0.0864, r_hip_pitch: 0.4552, r_knee: 0.7591, r_ankle_pitch: 0.2708,
    r_ankle_roll: 0.0822}
- beat: 3.375
  pose: {head_pan: 0.0263, head_tilt: -0.1741, l_shoulder_pitch: 0.2088, l_shoulder_roll: -0.0496, l_elbow: 0.8745, r_shoulder_pitch: -0.4615, r_shoulder_roll: -0.644, r_elbow: 1.4488, l_hip_yaw: 0.0377,
    l_hip_roll: 0.0408, l_hip_pitch: 0.0754, l_knee: 0.659, l_ankle_pitch: 0.5507, l_ankle_roll: -0.0455, r_hip_yaw: 0.0419, r_hip_roll: -0.0873, r_hip_pitch: 0.4548, r_knee: 0.7586, r_ankle_pitch: 0.2707,
    r_ankle_roll: 0.0827}
- beat: 3.5
  pose: {head_pan: 0.0255, head_tilt: -0.1707, l_shoulder_pitch: 0.2191, l_shoulder_roll: -0.0639, l_elbow: 0.8634, r_shoulder_pitch: -0.4636, r_shoulder_roll: -0.6447, r_elbow: 1.463, l_hip_yaw: 0.035,
    l_hip_roll: 0.0398, l_hip_pitch: 0.0766, l_knee: 0.6593, l_ankle_pitch: 0.55, l_ankle_roll: -0.0448, r_hip_yaw: 0.0392, r_hip_roll: -0.0883, r_hip_pitch: 0.4547, r_knee: 0.7581, r_ankle_pitch: 0.2706,
    r_ankle_roll: 0.0833}
- beat: 3.625
  pose: {head_pan: 0.0249, head_tilt: -0.1674, l_shoulder_pitch: 0.2251, l_shoulder_roll: -0.076, l_elbow: 0.8534, r_shoulder_pitch: -0.461, r_shoulder_roll: -0.6435, r_elbow: 1.4645, l_hip_yaw: 0.0327,
    l_hip_roll: 0.0385, l_hip_pitch: 0.0776, l_knee: 0.6593, l_ankle_pitch: 0.5493, l_ankle_roll: -0.0441, r_hip_yaw: 0.0369, r_hip_roll: -0.0895, r_hip_pitch: 0.4547, r_knee: 0.7579, r_ankle_pitch: 0.2707,
    r_ankle_roll: 0.084}
- beat: 3.75
  pose: {head_pan: 0.0246, head_tilt: -0.1643, l_shoulder_pitch: 0.2296, l_shoulder_roll: -0.0858, l_elbow: 0.8434, r_shoulder_pitch: -0.4563, r_shoulder_roll: -0.6413, r_elbow: 1.4654, l_hip_yaw: 0.031,
    l_hip_roll: 0.0369, l_hip_pitch: 0.0783, l_knee: 0.6591, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0434, r_hip_yaw: 0.0351, r_hip_roll: -0.0911, r_hip_pitch: 0.4549, r_knee: 0.7581, r_ankle_pitch: 0.2708,
    r_ankle_roll: 0.0846}
- beat: 3.875
  pose: {head_pan: 0.0244, head_tilt: -0.1614, l_shoulder_pitch: 0.236, l_shoulder_roll: -0.0932, l_elbow: 0.8327, r_shoulder_pitch: -0.4511, r_shoulder_roll: -0.6387, r_elbow: 1.4749, l_hip_yaw: 0.03,
    l_hip_roll: 0.0355, l_hip_pitch: 0.0788, l_knee: 0.6589, l_ankle_pitch: 0.548, l_ankle_roll: -0.0428, r_hip_yaw: 0.0341, r_hip_roll: -0.0925, r_hip_pitch: 0.4553, r_knee: 0.7584, r_ankle_pitch: 0.2708,
    r_ankle_roll: 0.0852}
- beat: 4
  pose: {head_pan: 0.0243, head_tilt: -0.1584, l_shoulder_pitch: 0.2447, l_shoulder_roll: -0.099, l_elbow: 0.8215, r_shoulder_pitch: -0.4442, r_shoulder_roll: -0.6352, r_elbow: 1.4923, l_hip_yaw: 0.0296,
    l_hip_roll: 0.0342, l_hip_pitch: 0.0795, l_knee: 0.6586, l_ankle_pitch: 0.5473, l_ankle_roll: -0.0424, r_hip_yaw: 0.0337, r_hip_roll: -0.0938, r_hip_pitch: 0.456, r_knee: 0.7585, r_ankle_pitch: 0.2705,
    r_ankle_roll: 0.0857}
- beat: 4.125
  pose: {head_pan: 0.0239, head_tilt: -0.1551, l_shoulder_pitch: 0.2538, l_shoulder_roll: -0.1034, l_elbow: 0.8119, r_shoulder_pitch: -0.4338, r_shoulder_roll: -0.6297, r_elbow: 1.5081, l_hip_yaw: 0.0294,
    l_hip_roll: 0.0332, l_hip_pitch: 0.0809, l_knee: 0.6585, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0421, r_hip_yaw: 0.0334, r_hip_roll: -0.0948, r_hip_pitch: 0.4572, r_knee: 0.7581, r_ankle_pitch: 0.2696,
    r_ankle_roll: 0.086}
- beat: 4.25
  pose: {head_pan: 0.0235, head_tilt: -0.1515, l_shoulder_pitch: 0.2605, l_shoulder_roll: -0.1061, l_elbow: 0.8067, r_shoulder_pitch: -0.4204, r_shoulder_roll: -0.6218, r_elbow: 1.5155, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0324, l_hip_pitch: 0.0828, l_knee: 0.6585, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0419, r_hip_yaw: 0.0331, r_hip_roll: -0.0956, r_hip_pitch: 0.4587, r_knee: 0.7574, r_ankle_pitch: 0.2684,
    r_ankle_roll: 0.0861}
- beat: 4.375
  pose: {head_pan: 0.0231, head_tilt: -0.1479, l_shoulder_pitch: 0.2639, l_shoulder_roll: -0.1062, l_elbow: 0.8073, r_shoulder_pitch: -0.4065, r_shoulder_roll: -0.6124, r_elbow: 1.5177, l_hip_yaw: 0.0289,
    l_hip_roll: 0.0318, l_hip_pitch: 0.085, l_knee: 0.6584, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0418, r_hip_yaw: 0.0327, r_hip_roll: -0.0962, r_hip_pitch: 0.4603, r_knee: 0.7566, r_ankle_pitch: 0.2671,
    r_ankle_roll: 0.0862}
- beat: 4.5
  pose: {head_pan: 0.0226, head_tilt: -0.1445, l_shoulder_pitch: 0.2643, l_shoulder_roll: -0.1039, l_elbow: 0.8144, r_shoulder_pitch: -0.3939, r_shoulder_roll: -0.6021, r_elbow: 1.5184, l_hip_yaw: 0.0286,
    l_hip_roll: 0.0315, l_hip_pitch: 0.0874, l_knee: 0.6583, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0419, r_hip_yaw: 0.0321, r_hip_roll: -0.0965, r_hip_pitch: 0.4621, r_knee: 0.7556, r_ankle_pitch: 0.2657,
    r_ankle_roll: 0.0861}
- beat: 4.625
  pose: {head_pan: 0.0221, head_tilt: -0.1412, l_shoulder_pitch: 0.2619, l_shoulder_roll: -0.1001, l_elbow: 0.8287, r_shoulder_pitch: -0.3819, r_shoulder_roll: -0.5899, r_elbow: 1.5157, l_hip_yaw: 0.028,
    l_hip_roll: 0.0317, l_hip_pitch: 0.0903, l_knee: 0.6584, l_ankle_pitch: 0.5422, l_ankle_roll: -0.0422, r_hip_yaw: 0.0313, r_hip_roll: -0.0962, r_hip_pitch: 0.464, r_knee: 0.7542, r_ankle_pitch: 0.2642,
    r_ankle_roll: 0.0858}
- beat: 4.75
  pose: {head_pan: 0.0214, head_tilt: -0.1382, l_shoulder_pitch: 0.2559, l_shoulder_roll: -0.0965, l_elbow: 0.8473, r_shoulder_pitch: -0.3681, r_shoulder_roll: -0.5732, r_elbow: 1.5055, l_hip_yaw: 0.0273,
    l_hip_roll: 0.0326, l_hip_pitch: 0.0932, l_knee: 0.6587, l_ankle_pitch: 0.5413, l_ankle_roll: -0.0427, r_hip_yaw: 0.0304, r_hip_roll: -0.0953, r_hip_pitch: 0.4656, r_knee: 0.7524, r_ankle_pitch: 0.2625,
    r_ankle_roll: 0.0852}
- beat: 4.875
  pose: {head_pan: 0.0206, head_tilt: -0.1358, l_shoulder_pitch: 0.2455, l_shoulder_roll: -0.0941, l_elbow: 0.865, r_shoulder_pitch: -0.3521, r_shoulder_roll: -0.5501, r_elbow: 1.4879, l_hip_yaw: 0.0268,
    l_hip_roll: 0.0342, l_hip_pitch: 0.0958, l_knee: 0.6592, l_ankle_pitch: 0.5407, l_ankle_roll: -0.0436, r_hip_yaw: 0.0297, r_hip_roll: -0.0937, r_hip_pitch: 0.4669, r_knee: 0.7507, r_ankle_pitch: 0.261,
    r_ankle_roll: 0.0843}
- beat: 5
  pose: {head_pan: 0.0199, head_tilt: -0.1342, l_shoulder_pitch: 0.2307, l_shoulder_roll: -0.0941, l_elbow: 0.8768, r_shoulder_pitch: -0.3369, r_shoulder_roll: -0.5195, r_elbow: 1.4658, l_hip_yaw: 0.0265,
    l_hip_roll: 0.0362, l_hip_pitch: 0.0978, l_knee: 0.6596, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0446, r_hip_yaw: 0.0292, r_hip_roll: -0.0916, r_hip_pitch: 0.4678, r_knee: 0.7491, r_ankle_pitch: 0.2599,
    r_ankle_roll: 0.0832}
- beat: 5.125
  pose: {head_pan: 0.0192, head_tilt: -0.1332, l_shoulder_pitch: 0.2104, l_shoulder_roll: -0.0992, l_elbow: 0.8796, r_shoulder_pitch: -0.3271, r_shoulder_roll: -0.4838, r_elbow: 1.4423, l_hip_yaw: 0.0251,
    l_hip_roll: 0.0381, l_hip_pitch: 0.0997, l_knee: 0.6598, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0456, r_hip_yaw: 0.0277, r_hip_roll: -0.0897, r_hip_pitch: 0.4685, r_knee: 0.7478, r_ankle_pitch: 0.2593,
    r_ankle_roll: 0.0822}
- beat: 5.25
  pose: {head_pan: 0.0183, head_tilt: -0.133, l_shoulder_pitch: 0.1865, l_shoulder_roll: -0.1092, l_elbow: 0.8769, r_shoulder_pitch: -0.3247, r_shoulder_roll: -0.4511, r_elbow: 1.422, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0394, l_hip_pitch: 0.1015, l_knee: 0.6598, l_ankle_pitch: 0.5397, l_ankle_roll: -0.0463, r_hip_yaw: 0.0246, r_hip_roll: -0.0883, r_hip_pitch: 0.4686, r_knee: 0.7468, r_ankle_pitch: 0.2595,
    r_ankle_roll: 0.0815}
- beat: 5.375
  pose: {head_pan: 0.0176, head_tilt: -0.1337, l_shoulder_pitch: 0.1648, l_shoulder_roll: -0.1199, l_elbow: 0.8725, r_shoulder_pitch: -0.329, r_shoulder_roll: -0.4279, r_elbow: 1.4122, l_hip_yaw: 0.0186,
    l_hip_roll: 0.04, l_hip_pitch: 0.1025, l_knee: 0.6596, l_ankle_pitch: 0.5394, l_ankle_roll: -0.0466, r_hip_yaw: 0.0208, r_hip_roll: -0.0876, r_hip_pitch: 0.4682, r_knee: 0.7465, r_ankle_pitch: 0.2604,
    r_ankle_roll: 0.0811}
- beat: 5.5
  pose: {head_pan: 0.0173, head_tilt: -0.1353, l_shoulder_pitch: 0.1503, l_shoulder_roll: -0.1271, l_elbow: 0.8678, r_shoulder_pitch: -0.3397, r_shoulder_roll: -0.4172, r_elbow: 1.4181, l_hip_yaw: 0.0153,
    l_hip_roll: 0.0399, l_hip_pitch: 0.1024, l_knee: 0.6593, l_ankle_pitch: 0.5392, l_ankle_roll: -0.0465, r_hip_yaw: 0.0175, r_hip_roll: -0.0877, r_hip_pitch: 0.4673, r_knee: 0.747, r_ankle_pitch: 0.2619,
    r_ankle_roll: 0.0811}
- beat: 5.625
  pose: {head_pan: 0.0177, head_tilt: -0.137, l_shoulder_pitch: 0.1427, l_shoulder_roll: -0.1289, l_elbow: 0.8643, r_shoulder_pitch: -0.3559, r_shoulder_roll: -0.4188, r_elbow: 1.437, l_hip_yaw: 0.013,
    l_hip_roll: 0.0391, l_hip_pitch: 0.1008, l_knee: 0.6587, l_ankle_pitch: 0.5394, l_ankle_roll: -0.0462, r_hip_yaw: 0.0153, r_hip_roll: -0.0886, r_hip_pitch: 0.466, r_knee: 0.7485, r_ankle_pitch: 0.2639,
    r_ankle_roll: 0.0814}
- beat: 5.75
  pose: {head_pan: 0.0187, head_tilt: -0.1383, l_shoulder_pitch: 0.1382, l_shoulder_roll: -0.1262, l_elbow: 0.8637, r_shoulder_pitch: -0.373, r_shoulder_roll: -0.4285, r_elbow: 1.4543, l_hip_yaw: 0.0112,
    l_hip_roll: 0.0376, l_hip_pitch: 0.0986, l_knee: 0.6579, l_ankle_pitch: 0.5396, l_ankle_roll: -0.0457, r_hip_yaw: 0.0138, r_hip_roll: -0.0901, r_hip_pitch: 0.4645, r_knee: 0.7505, r_ankle_pitch: 0.2662,
    r_ankle_roll: 0.082}
- beat: 5.875
  pose: {head_pan: 0.0197, head_tilt: -0.139, l_shoulder_pitch: 0.1353, l_shoulder_roll: -0.121, l_elbow: 0.8653, r_shoulder_pitch: -0.3843, r_shoulder_roll: -0.4411, r_elbow: 1.4534, l_hip_yaw: 0.0097,
    l_hip_roll: 0.0359, l_hip_pitch: 0.0964, l_knee: 0.6571, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0451, r_hip_yaw: 0.0124, r_hip_roll: -0.0918, r_hip_pitch: 0.4632, r_knee: 0.7526, r_ankle_pitch: 0.2683,
    r_ankle_roll: 0.0827}
- beat: 6
  pose: {head_pan: 0.0205, head_tilt: -0.1392, l_shoulder_pitch: 0.1335, l_shoulder_roll: -0.1146, l_elbow: 0.8668, r_shoulder_pitch: -0.3855, r_shoulder_roll: -0.4502, r_elbow: 1.4198, l_hip_yaw: 0.0078,
    l_hip_roll: 0.0344, l_hip_pitch: 0.0947, l_knee: 0.6566, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0445, r_hip_yaw: 0.0107, r_hip_roll: -0.0933, r_hip_pitch: 0.4619, r_knee: 0.7542, r_ankle_pitch: 0.2701,
    r_ankle_roll: 0.0833}
- beat: 6.125
  pose: {head_pan: 0.0207, head_tilt: -0.1396, l_shoulder_pitch: 0.1316, l_shoulder_roll: -0.1077, l_elbow: 0.8668, r_shoulder_pitch: -0.3754, r_shoulder_roll: -0.4481, r_elbow: 1.3472, l_hip_yaw: 0.005,
    l_hip_roll: 0.0336, l_hip_pitch: 0.0934, l_knee: 0.6564, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0441, r_hip_yaw: 0.0079, r_hip_roll: -0.0941, r_hip_pitch: 0.4603, r_knee: 0.7554, r_ankle_pitch: 0.2719,
    r_ankle_roll: 0.0836}
- beat: 6.25
  pose: {head_pan: 0.0208, head_tilt: -0.1403, l_shoulder_pitch: 0.131, l_shoulder_roll: -0.0995, l_elbow: 0.8654, r_shoulder_pitch: -0.3567, r_shoulder_roll: -0.4342, r_elbow: 1.2548, l_hip_yaw: 0.0015,
    l_hip_roll: 0.0332, l_hip_pitch: 0.0923, l_knee: 0.6564, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0442, r_hip_yaw: 0.0046, r_hip_roll: -0.0945, r_hip_pitch: 0.4585, r_knee: 0.7564, r_ankle_pitch: 0.2736,
    r_ankle_roll: 0.0836}
- beat: 6.375
  pose: {head_pan: 0.0209, head_tilt: -0.1409, l_shoulder_pitch: 0.1334, l_shoulder_roll: -0.0895, l_elbow: 0.8621, r_shoulder_pitch: -0.3325, r_shoulder_roll: -0.4135, r_elbow: 1.1664, l_hip_yaw: -0.0016,
    l_hip_roll: 0.0331, l_hip_pitch: 0.0912, l_knee: 0.6564, l_ankle_pitch: 0.5397, l_ankle_roll: -0.0444, r_hip_yaw: 0.0016, r_hip_roll: -0.0946, r_hip_pitch: 0.4568, r_knee: 0.7575, r_ankle_pitch: 0.2752,
    r_ankle_roll: 0.0833}
- beat: 6.5
  pose: {head_pan: 0.021, head_tilt: -0.1412, l_shoulder_pitch: 0.1388, l_shoulder_roll: -0.077, l_elbow: 0.8534, r_shoulder_pitch: -0.3069, r_shoulder_roll: -0.3922, r_elbow: 1.0958, l_hip_yaw: -0.0042,
    l_hip_roll: 0.0332, l_hip_pitch: 0.0898, l_knee: 0.6564, l_ankle_pitch: 0.5397, l_ankle_roll: -0.0449, r_hip_yaw: -0.0007, r_hip_roll: -0.0945, r_hip_pitch: 0.4551, r_knee: 0.7588, r_ankle_pitch: 0.2766,
    r_ankle_roll: 0.0828}
- beat: 6.625
  pose: {head_pan: 0.0207, head_tilt: -0.1412, l_shoulder_pitch: 0.146, l_shoulder_roll: -0.0612, l_elbow: 0.8281, r_shoulder_pitch: -0.2825, r_shoulder_roll: -0.3746, r_elbow: 1.0439, l_hip_yaw: -0.0064,
    l_hip_roll: 0.0336, l_hip_pitch: 0.0879, l_knee: 0.6565, l_ankle_pitch: 0.5398, l_ankle_roll: -0.0456, r_hip_yaw: -0.0027, r_hip_roll: -0.0941, r_hip_pitch: 0.4532, r_knee: 0.7601, r_ankle_pitch: 0.2781,
    r_ankle_roll: 0.0822}
- beat: 6.75
  pose: {head_pan: 0.0201, head_tilt: -0.1409, l_shoulder_pitch: 0.1541, l_shoulder_roll: -0.0413, l_elbow: 0.7761, r_shoulder_pitch: -0.2576, r_shoulder_roll: -0.3607, r_elbow: 0.9978, l_hip_yaw: -0.0086,
    l_hip_roll: 0.0342, l_hip_pitch: 0.0861, l_knee: 0.6566, l_ankle_pitch: 0.54, l_ankle_roll: -0.0463, r_hip_yaw: -0.0047, r_hip_roll: -0.0935, r_hip_pitch: 0.4512, r_knee: 0.7615, r_ankle_pitch: 0.2796,
    r_ankle_roll: 0.0815}
- beat: 6.875
  pose: {head_pan: 0.0193, head_tilt: -0.1403, l_shoulder_pitch: 0.1607, l_shoulder_roll: -0.0166, l_elbow: 0.7016, r_shoulder_pitch: -0.2308, r_shoulder_roll: -0.3492, r_elbow: 0.9481, l_hip_yaw: -0.0107,
    l_hip_roll: 0.0351, l_hip_pitch: 0.0846, l_knee: 0.6566, l_ankle_pitch: 0.5402, l_ankle_roll: -0.0473, r_hip_yaw: -0.0066, r_hip_roll: -0.0926, r_hip_pitch: 0.4496, r_knee: 0.7626, r_ankle_pitch: 0.2811,
    r_ankle_roll: 0.0805}
- beat: 7
  pose: {head_pan: 0.0183, head_tilt: -0.1393, l_shoulder_pitch: 0.1619, l_shoulder_roll: 0.0122, l_elbow: 0.617, r_shoulder_pitch: -0.2056, r_shoulder_roll: -0.34, r_elbow: 0.8932, l_hip_yaw: -0.0126,
    l_hip_roll: 0.0361, l_hip_pitch: 0.0831, l_knee: 0.6563, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0483, r_hip_yaw: -0.0084, r_hip_roll: -0.0916, r_hip_pitch: 0.4481, r_knee: 0.7638, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0795}
- beat: 7.125
  pose: {head_pan: 0.0174, head_tilt: -0.1382, l_shoulder_pitch: 0.1549, l_shoulder_roll: 0.0423, l_elbow: 0.5255, r_shoulder_pitch: -0.1867, r_shoulder_roll: -0.3327, r_elbow: 0.8316, l_hip_yaw: -0.0145,
    l_hip_roll: 0.0364, l_hip_pitch: 0.0809, l_knee: 0.6553, l_ankle_pitch: 0.5407, l_ankle_roll: -0.0491, r_hip_yaw: -0.0102, r_hip_roll: -0.0914, r_hip_pitch: 0.4469, r_knee: 0.7659, r_ankle_pitch: 0.2853,
    r_ankle_roll: 0.0788}
- beat: 7.25
  pose: {head_pan: 0.0169, head_tilt: -0.1373, l_shoulder_pitch: 0.1404, l_shoulder_roll: 0.0701, l_elbow: 0.423, r_shoulder_pitch: -0.1713, r_shoulder_roll: -0.3227, r_elbow: 0.7568, l_hip_yaw: -0.0175,
    l_hip_roll: 0.0354, l_hip_pitch: 0.0781, l_knee: 0.6534, l_ankle_pitch: 0.541, l_ankle_roll: -0.0495, r_hip_yaw: -0.0131, r_hip_roll: -0.0924, r_hip_pitch: 0.4455, r_knee: 0.7691, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0784}
- beat: 7.375
  pose: {head_pan: 0.0163, head_tilt: -0.1371, l_shoulder_pitch: 0.1175, l_shoulder_roll: 0.0964, l_elbow: 0.3225, r_shoulder_pitch: -0.1528, r_shoulder_roll: -0.306, r_elbow: 0.6653, l_hip_yaw: -0.0227,
    l_hip_roll: 0.0339, l_hip_pitch: 0.075, l_knee: 0.6512, l_ankle_pitch: 0.5411, l_ankle_roll: -0.0497, r_hip_yaw: -0.0182, r_hip_roll: -0.094, r_hip_pitch: 0.4435, r_knee: 0.7731, r_ankle_pitch: 0.2943,
    r_ankle_roll: 0.0782}
- beat: 7.5
  pose: {head_pan: 0.0155, head_tilt: -0.138, l_shoulder_pitch: 0.0847, l_shoulder_roll: 0.1233, l_elbow: 0.2492, r_shoulder_pitch: -0.1304, r_shoulder_roll: -0.2842, r_elbow: 0.566, l_hip_yaw: -0.0305,
    l_hip_roll: 0.0328, l_hip_pitch: 0.0717, l_knee: 0.6493, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0503, r_hip_yaw: -0.0258, r_hip_roll: -0.0953, r_hip_pitch: 0.4403, r_knee: 0.7771, r_ankle_pitch: 0.3002,
    r_ankle_roll: 0.0778}
- beat: 7.625
  pose: {head_pan: 0.0143, head_tilt: -0.14, l_shoulder_pitch: 0.0427, l_shoulder_roll: 0.1502, l_elbow: 0.2135, r_shoulder_pitch: -0.1127, r_shoulder_roll: -0.2639, r_elbow: 0.4825, l_hip_yaw: -0.0398,
    l_hip_roll: 0.0323, l_hip_pitch: 0.0683, l_knee: 0.6479, l_ankle_pitch: 0.5415, l_ankle_roll: -0.051, r_hip_yaw: -0.0349, r_hip_roll: -0.0959, r_hip_pitch: 0.436, r_knee: 0.7807, r_ankle_pitch: 0.3064,
    r_ankle_roll: 0.0772}
- beat: 7.75
  pose: {head_pan: 0.0129, head_tilt: -0.1429, l_shoulder_pitch: -0.0027, l_shoulder_roll: 0.1735, l_elbow: 0.194, r_shoulder_pitch: -0.1069, r_shoulder_roll: -0.25, r_elbow: 0.4316, l_hip_yaw: -0.0486,
    l_hip_roll: 0.0317, l_hip_pitch: 0.0647, l_knee: 0.6466, l_ankle_pitch: 0.5421, l_ankle_roll: -0.0515, r_hip_yaw: -0.0434, r_hip_roll: -0.0966, r_hip_pitch: 0.4316, r_knee: 0.7841, r_ankle_pitch: 0.3125,
    r_ankle_roll: 0.0769}
- beat: 7.875
  pose: {head_pan: 0.0113, head_tilt: -0.1466, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.1922, l_elbow: 0.1775, r_shoulder_pitch: -0.1123, r_shoulder_roll: -0.2415, r_elbow: 0.4137, l_hip_yaw: -0.0556,
    l_hip_roll: 0.031, l_hip_pitch: 0.0611, l_knee: 0.6455, l_ankle_pitch: 0.5429, l_ankle_roll: -0.0518, r_hip_yaw: -0.0503, r_hip_roll: -0.0975, r_hip_pitch: 0.4277, r_knee: 0.7874, r_ankle_pitch: 0.3181,
    r_ankle_roll: 0.0768}
- beat: 8
  pose: {head_pan: 0.0093, head_tilt: -0.1509, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.2076, l_elbow: 0.168, r_shoulder_pitch: -0.1275, r_shoulder_roll: -0.2369, r_elbow: 0.4284, l_hip_yaw: -0.0607,
    l_hip_roll: 0.0307, l_hip_pitch: 0.0574, l_knee: 0.6446, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0521, r_hip_yaw: -0.0552, r_hip_roll: -0.0979, r_hip_pitch: 0.424, r_knee: 0.7902, r_ankle_pitch: 0.3229,
    r_ankle_roll: 0.0766}
- beat: 8.125
  pose: {head_pan: 0.0075, head_tilt: -0.1562, l_shoulder_pitch: -0.1179, l_shoulder_roll: 0.2196, l_elbow: 0.1738, r_shoulder_pitch: -0.1568, r_shoulder_roll: -0.2381, r_elbow: 0.4872, l_hip_yaw: -0.0639,
    l_hip_roll: 0.0309, l_hip_pitch: 0.0534, l_knee: 0.6441, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0524, r_hip_yaw: -0.058, r_hip_roll: -0.0978, r_hip_pitch: 0.4202, r_knee: 0.7926, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.0764}
- beat: 8.25
  pose: {head_pan: 0.0062, head_tilt: -0.1625, l_shoulder_pitch: -0.1445, l_shoulder_roll: 0.2267, l_elbow: 0.1948, r_shoulder_pitch: -0.2018, r_shoulder_roll: -0.2488, r_elbow: 0.5883, l_hip_yaw: -0.0653,
    l_hip_roll: 0.031, l_hip_pitch: 0.0488, l_knee: 0.644, l_ankle_pitch: 0.5476, l_ankle_roll: -0.0524, r_hip_yaw: -0.0591, r_hip_roll: -0.0977, r_hip_pitch: 0.4164, r_knee: 0.7949, r_ankle_pitch: 0.3306,
    r_ankle_roll: 0.0765}
- beat: 8.375
  pose: {head_pan: 0.0054, head_tilt: -0.1692, l_shoulder_pitch: -0.1668, l_shoulder_roll: 0.2283, l_elbow: 0.2286, r_shoulder_pitch: -0.2561, r_shoulder_roll: -0.2702, r_elbow: 0.7136, l_hip_yaw: -0.0655,
    l_hip_roll: 0.0307, l_hip_pitch: 0.0445, l_knee: 0.644, l_ankle_pitch: 0.5495, l_ankle_roll: -0.052, r_hip_yaw: -0.0591, r_hip_roll: -0.0981, r_hip_pitch: 0.413, r_knee: 0.7968, r_ankle_pitch: 0.3336,
    r_ankle_roll: 0.077}
- beat: 8.5
  pose: {head_pan: 0.0049, head_tilt: -0.1753, l_shoulder_pitch: -0.1865, l_shoulder_roll: 0.225, l_elbow: 0.2724, r_shoulder_pitch: -0.311, r_shoulder_roll: -0.3006, r_elbow: 0.8472, l_hip_yaw: -0.0654,
    l_hip_roll: 0.03, l_hip_pitch: 0.0413, l_knee: 0.644, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0512, r_hip_yaw: -0.0587, r_hip_roll: -0.0988, r_hip_pitch: 0.4105, r_knee: 0.7981, r_ankle_pitch: 0.3356,
    r_ankle_roll: 0.0778}
- beat: 8.625
  pose: {head_pan: 0.0044, head_tilt: -0.1803, l_shoulder_pitch: -0.2047, l_shoulder_roll: 0.2175, l_elbow: 0.3185, r_shoulder_pitch: -0.3601, r_shoulder_roll: -0.337, r_elbow: 0.982, l_hip_yaw: -0.0657,
    l_hip_roll: 0.0289, l_hip_pitch: 0.0395, l_knee: 0.6443, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0502, r_hip_yaw: -0.0588, r_hip_roll: -0.0999, r_hip_pitch: 0.4088, r_knee: 0.7987, r_ankle_pitch: 0.3368,
    r_ankle_roll: 0.0788}
- beat: 8.75
  pose: {head_pan: 0.0038, head_tilt: -0.1843, l_shoulder_pitch: -0.2204, l_shoulder_roll: 0.2075, l_elbow: 0.364, r_shoulder_pitch: -0.4026, r_shoulder_roll: -0.3752, r_elbow: 1.1128, l_hip_yaw: -0.0665,
    l_hip_roll: 0.0277, l_hip_pitch: 0.0389, l_knee: 0.6446, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0491, r_hip_yaw: -0.0596, r_hip_roll: -0.1011, r_hip_pitch: 0.4076, r_knee: 0.7987, r_ankle_pitch: 0.3373,
    r_ankle_roll: 0.0799}
- beat: 8.875
  pose: {head_pan: 0.0033, head_tilt: -0.1877, l_shoulder_pitch: -0.232, l_shoulder_roll: 0.1963, l_elbow: 0.4183, r_shoulder_pitch: -0.4388, r_shoulder_roll: -0.4115, r_elbow: 1.2262, l_hip_yaw: -0.0678,
    l_hip_roll: 0.0264, l_hip_pitch: 0.0391, l_knee: 0.645, l_ankle_pitch: 0.5521, l_ankle_roll: -0.048, r_hip_yaw: -0.0608, r_hip_roll: -0.1025, r_hip_pitch: 0.407, r_knee: 0.7983, r_ankle_pitch: 0.3373,
    r_ankle_roll: 0.0811}
- beat: 9
  pose: {head_pan: 0.0029, head_tilt: -0.1905, l_shoulder_pitch: -0.2381, l_shoulder_roll: 0.1849, l_elbow: 0.4863, r_shoulder_pitch: -0.467, r_shoulder_roll: -0.4433, r_elbow: 1.3026, l_hip_yaw: -0.0691,
    l_hip_roll: 0.0252, l_hip_pitch: 0.0401, l_knee: 0.6455, l_ankle_pitch: 0.5517, l_ankle_roll: -0.047, r_hip_yaw: -0.0622, r_hip_roll: -0.1038, r_hip_pitch: 0.4068, r_knee: 0.7975, r_ankle_pitch: 0.3367,
    r_ankle_roll: 0.0821}
- beat: 9.125
  pose: {head_pan: 0.0027, head_tilt: -0.1925, l_shoulder_pitch: -0.2305, l_shoulder_roll: 0.1742, l_elbow: 0.546, r_shoulder_pitch: -0.4829, r_shoulder_roll: -0.469, r_elbow: 1.3334, l_hip_yaw: -0.0698,
    l_hip_roll: 0.0242, l_hip_pitch: 0.0418, l_knee: 0.6463, l_ankle_pitch: 0.551, l_ankle_roll: -0.046, r_hip_yaw: -0.0628, r_hip_roll: -0.1047, r_hip_pitch: 0.4073, r_knee: 0.7963, r_ankle_pitch: 0.3353,
    r_ankle_roll: 0.083}
- beat: 9.25
  pose: {head_pan: 0.0031, head_tilt: -0.1931, l_shoulder_pitch: -0.1989, l_shoulder_roll: 0.1647, l_elbow: 0.5668, r_shoulder_pitch: -0.4838, r_shoulder_roll: -0.4897, r_elbow: 1.3361, l_hip_yaw: -0.0683,
    l_hip_roll: 0.0238, l_hip_pitch: 0.0443, l_knee: 0.6472, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0454, r_hip_yaw: -0.0614, r_hip_roll: -0.1051, r_hip_pitch: 0.4089, r_knee: 0.7943, r_ankle_pitch: 0.3324,
    r_ankle_roll: 0.0836}
- beat: 9.375
  pose: {head_pan: 0.004, head_tilt: -0.1913, l_shoulder_pitch: -0.1461, l_shoulder_roll: 0.1564, l_elbow: 0.5504, r_shoulder_pitch: -0.4712, r_shoulder_roll: -0.5062, r_elbow: 1.3272, l_hip_yaw: -0.064,
    l_hip_roll: 0.0239, l_hip_pitch: 0.0479, l_knee: 0.6482, l_ankle_pitch: 0.5488, l_ankle_roll: -0.0451, r_hip_yaw: -0.0573, r_hip_roll: -0.1048, r_hip_pitch: 0.4123, r_knee: 0.7917, r_ankle_pitch: 0.3277,
    r_ankle_roll: 0.0838}
- beat: 9.5
  pose: {head_pan: 0.0054, head_tilt: -0.1869, l_shoulder_pitch: -0.0887, l_shoulder_roll: 0.1493, l_elbow: 0.5212, r_shoulder_pitch: -0.4488, r_shoulder_roll: -0.5193, r_elbow: 1.3175, l_hip_yaw: -0.0572,
    l_hip_roll: 0.0246, l_hip_pitch: 0.0522, l_knee: 0.649, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0451, r_hip_yaw: -0.0508, r_hip_roll: -0.104, r_hip_pitch: 0.4171, r_knee: 0.7886, r_ankle_pitch: 0.3219,
    r_ankle_roll: 0.0836}
- beat: 9.625
  pose: {head_pan: 0.0071, head_tilt: -0.1809, l_shoulder_pitch: -0.0464, l_shoulder_roll: 0.1432, l_elbow: 0.5024, r_shoulder_pitch: -0.4193, r_shoulder_roll: -0.5291, r_elbow: 1.3135, l_hip_yaw: -0.0489,
    l_hip_roll: 0.0254, l_hip_pitch: 0.0563, l_knee: 0.6497, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0452, r_hip_yaw: -0.0428, r_hip_roll: -0.103, r_hip_pitch: 0.4224, r_knee: 0.7857, r_ankle_pitch: 0.316,
    r_ankle_roll: 0.0834}
- beat: 9.75
  pose: {head_pan: 0.0087, head_tilt: -0.1752, l_shoulder_pitch: -0.0203, l_shoulder_roll: 0.1385, l_elbow: 0.4944, r_shoulder_pitch: -0.3854, r_shoulder_roll: -0.535, r_elbow: 1.3133, l_hip_yaw: -0.0408,
    l_hip_roll: 0.0264, l_hip_pitch: 0.0594, l_knee: 0.6502, l_ankle_pitch: 0.5456, l_ankle_roll: -0.0454, r_hip_yaw: -0.035, r_hip_roll: -0.1018, r_hip_pitch: 0.427, r_knee: 0.7832, r_ankle_pitch: 0.3108,
    r_ankle_roll: 0.083}
- beat: 9.875
  pose: {head_pan: 0.0102, head_tilt: -0.1711, l_shoulder_pitch: -0.0027, l_shoulder_roll: 0.1355, l_elbow: 0.4892, r_shoulder_pitch: -0.3507, r_shoulder_roll: -0.5367, r_elbow: 1.312, l_hip_yaw: -0.0342,
    l_hip_roll: 0.0276, l_hip_pitch: 0.0616, l_knee: 0.6507, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0457, r_hip_yaw: -0.0286, r_hip_roll: -0.1005, r_hip_pitch: 0.4303, r_knee: 0.7812, r_ankle_pitch: 0.3068,
    r_ankle_roll: 0.0825}
- beat: 10
  pose: {head_pan: 0.0113, head_tilt: -0.1688, l_shoulder_pitch: 0.009, l_shoulder_roll: 0.1342, l_elbow: 0.4843, r_shoulder_pitch: -0.3188, r_shoulder_roll: -0.5344, r_elbow: 1.3064, l_hip_yaw: -0.0296,
    l_hip_roll: 0.0288, l_hip_pitch: 0.0629, l_knee: 0.6514, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0462, r_hip_yaw: -0.024, r_hip_roll: -0.0992, r_hip_pitch: 0.4322, r_knee: 0.7797, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.082}
- beat: 10.125
  pose: {head_pan: 0.0122, head_tilt: -0.168, l_shoulder_pitch: 0.0143, l_shoulder_roll: 0.1343, l_elbow: 0.4809, r_shoulder_pitch: -0.2895, r_shoulder_roll: -0.5276, r_elbow: 1.2943, l_hip_yaw: -0.0267,
    l_hip_roll: 0.0301, l_hip_pitch: 0.0636, l_knee: 0.652, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0467, r_hip_yaw: -0.0212, r_hip_roll: -0.0979, r_hip_pitch: 0.4332, r_knee: 0.7786, r_ankle_pitch: 0.3021,
    r_ankle_roll: 0.0815}
- beat: 10.25
  pose: {head_pan: 0.013, head_tilt: -0.168, l_shoulder_pitch: 0.0151, l_shoulder_roll: 0.1349, l_elbow: 0.48, r_shoulder_pitch: -0.2591, r_shoulder_roll: -0.5148, r_elbow: 1.274, l_hip_yaw: -0.0251, l_hip_roll: 0.0314,
    l_hip_pitch: 0.0644, l_knee: 0.6526, l_ankle_pitch: 0.5451, l_ankle_roll: -0.0473, r_hip_yaw: -0.0196, r_hip_roll: -0.0966, r_hip_pitch: 0.4337, r_knee: 0.7776, r_ankle_pitch: 0.3006, r_ankle_roll: 0.0808}
- beat: 10.375
  pose: {head_pan: 0.0138, head_tilt: -0.169, l_shoulder_pitch: 0.0123, l_shoulder_roll: 0.135, l_elbow: 0.4839, r_shoulder_pitch: -0.2295, r_shoulder_roll: -0.4956, r_elbow: 1.2471, l_hip_yaw: -0.0249,
    l_hip_roll: 0.0328, l_hip_pitch: 0.0653, l_knee: 0.6533, l_ankle_pitch: 0.545, l_ankle_roll: -0.048, r_hip_yaw: -0.0194, r_hip_roll: -0.0952, r_hip_pitch: 0.4339, r_knee: 0.7766, r_ankle_pitch: 0.2995,
    r_ankle_roll: 0.0801}
- beat: 10.5
  pose: {head_pan: 0.0147, head_tilt: -0.1714, l_shoulder_pitch: 0.0038, l_shoulder_roll: 0.1336, l_elbow: 0.4969, r_shoulder_pitch: -0.2085, r_shoulder_roll: -0.4736, r_elbow: 1.2196, l_hip_yaw: -0.026,
    l_hip_roll: 0.0344, l_hip_pitch: 0.0661, l_knee: 0.654, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0487, r_hip_yaw: -0.0205, r_hip_roll: -0.0936, r_hip_pitch: 0.4335, r_knee: 0.7756, r_ankle_pitch: 0.299,
    r_ankle_roll: 0.0793}
- beat: 10.625
  pose: {head_pan: 0.0151, head_tilt: -0.1758, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.1306, l_elbow: 0.5222, r_shoulder_pitch: -0.2061, r_shoulder_roll: -0.4569, r_elbow: 1.2043, l_hip_yaw: -0.0285,
    l_hip_roll: 0.0365, l_hip_pitch: 0.0662, l_knee: 0.6547, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0496, r_hip_yaw: -0.0229, r_hip_roll: -0.0915, r_hip_pitch: 0.432, r_knee: 0.7748, r_ankle_pitch: 0.2995,
    r_ankle_roll: 0.0785}
- beat: 10.75
  pose: {head_pan: 0.0152, head_tilt: -0.1823, l_shoulder_pitch: -0.0392, l_shoulder_roll: 0.1273, l_elbow: 0.5565, r_shoulder_pitch: -0.2252, r_shoulder_roll: -0.4499, r_elbow: 1.2126, l_hip_yaw: -0.0321,
    l_hip_roll: 0.0389, l_hip_pitch: 0.0653, l_knee: 0.6555, l_ankle_pitch: 0.5464, l_ankle_roll: -0.0504, r_hip_yaw: -0.0265, r_hip_roll: -0.0891, r_hip_pitch: 0.4292, r_knee: 0.7744, r_ankle_pitch: 0.3011,
    r_ankle_roll: 0.0777}
- beat: 10.875
  pose: {head_pan: 0.0153, head_tilt: -0.1912, l_shoulder_pitch: -0.0657, l_shoulder_roll: 0.1257, l_elbow: 0.5963, r_shoulder_pitch: -0.2642, r_shoulder_roll: -0.4511, r_elbow: 1.2502, l_hip_yaw: -0.0372,
    l_hip_roll: 0.0411, l_hip_pitch: 0.0632, l_knee: 0.6562, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0511, r_hip_yaw: -0.0314, r_hip_roll: -0.0869, r_hip_pitch: 0.4251, r_knee: 0.7745, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.077}
- beat: 11
  pose: {head_pan: 0.0155, head_tilt: -0.2023, l_shoulder_pitch: -0.0914, l_shoulder_roll: 0.1276, l_elbow: 0.643, r_shoulder_pitch: -0.3192, r_shoulder_roll: -0.4583, r_elbow: 1.3172, l_hip_yaw: -0.0432,
    l_hip_roll: 0.0427, l_hip_pitch: 0.0599, l_knee: 0.6567, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0517, r_hip_yaw: -0.0371, r_hip_roll: -0.0854, r_hip_pitch: 0.4201, r_knee: 0.7757, r_ankle_pitch: 0.3081,
    r_ankle_roll: 0.0766}
- beat: 11.125
  pose: {head_pan: 0.0162, head_tilt: -0.2149, l_shoulder_pitch: -0.1166, l_shoulder_roll: 0.1343, l_elbow: 0.6997, r_shoulder_pitch: -0.3832, r_shoulder_roll: -0.4729, r_elbow: 1.4056, l_hip_yaw: -0.0483,
    l_hip_roll: 0.0432, l_hip_pitch: 0.0556, l_knee: 0.6567, l_ankle_pitch: 0.551, l_ankle_roll: -0.052, r_hip_yaw: -0.0418, r_hip_roll: -0.085, r_hip_pitch: 0.4152, r_knee: 0.7779, r_ankle_pitch: 0.3126,
    r_ankle_roll: 0.0764}
- beat: 11.25
  pose: {head_pan: 0.0174, head_tilt: -0.2274, l_shoulder_pitch: -0.1405, l_shoulder_roll: 0.1446, l_elbow: 0.7629, r_shoulder_pitch: -0.4447, r_shoulder_roll: -0.4949, r_elbow: 1.4948, l_hip_yaw: -0.0509,
    l_hip_roll: 0.0431, l_hip_pitch: 0.0514, l_knee: 0.6562, l_ankle_pitch: 0.5526, l_ankle_roll: -0.0521, r_hip_yaw: -0.0442, r_hip_roll: -0.0851, r_hip_pitch: 0.4115, r_knee: 0.7803, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0764}
- beat: 11.375
  pose: {head_pan: 0.0187, head_tilt: -0.2388, l_shoulder_pitch: -0.1613, l_shoulder_roll: 0.1566, l_elbow: 0.8311, r_shoulder_pitch: -0.494, r_shoulder_roll: -0.5212, r_elbow: 1.5678, l_hip_yaw: -0.0518,
    l_hip_roll: 0.0428, l_hip_pitch: 0.0485, l_knee: 0.6558, l_ankle_pitch: 0.5536, l_ankle_roll: -0.052, r_hip_yaw: -0.045, r_hip_roll: -0.0854, r_hip_pitch: 0.4093, r_knee: 0.7821, r_ankle_pitch: 0.3189,
    r_ankle_roll: 0.0765}
- beat: 11.5
  pose: {head_pan: 0.0196, head_tilt: -0.2476, l_shoulder_pitch: -0.1778, l_shoulder_roll: 0.1692, l_elbow: 0.9086, r_shoulder_pitch: -0.5254, r_shoulder_roll: -0.5472, r_elbow: 1.6196, l_hip_yaw: -0.0526,
    l_hip_roll: 0.0429, l_hip_pitch: 0.0479, l_knee: 0.6558, l_ankle_pitch: 0.5539, l_ankle_roll: -0.052, r_hip_yaw: -0.0456, r_hip_roll: -0.0854, r_hip_pitch: 0.4087, r_knee: 0.7824, r_ankle_pitch: 0.3196,
    r_ankle_roll: 0.0764}
- beat: 11.625
  pose: {head_pan: 0.0193, head_tilt: -0.2524, l_shoulder_pitch: -0.1889, l_shoulder_roll: 0.1808, l_elbow: 0.9997, r_shoulder_pitch: -0.5374, r_shoulder_roll: -0.569, r_elbow: 1.6566, l_hip_yaw: -0.0538,
    l_hip_roll: 0.0438, l_hip_pitch: 0.0502, l_knee: 0.6565, l_ankle_pitch: 0.5532, l_ankle_roll: -0.0523, r_hip_yaw: -0.047, r_hip_roll: -0.0845, r_hip_pitch: 0.4093, r_knee: 0.7807, r_ankle_pitch: 0.3183,
    r_ankle_roll: 0.0762}
- beat: 11.75
  pose: {head_pan: 0.018, head_tilt: -0.2541, l_shoulder_pitch: -0.1949, l_shoulder_roll: 0.1896, l_elbow: 1.0954, r_shoulder_pitch: -0.535, r_shoulder_roll: -0.5858, r_elbow: 1.6885, l_hip_yaw: -0.0545,
    l_hip_roll: 0.0453, l_hip_pitch: 0.0539, l_knee: 0.6575, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0528, r_hip_yaw: -0.0479, r_hip_roll: -0.083, r_hip_pitch: 0.411, r_knee: 0.778, r_ankle_pitch: 0.3156,
    r_ankle_roll: 0.0757}
- beat: 11.875
  pose: {head_pan: 0.0164, head_tilt: -0.2543, l_shoulder_pitch: -0.197, l_shoulder_roll: 0.1951, l_elbow: 1.1829, r_shoulder_pitch: -0.5202, r_shoulder_roll: -0.5967, r_elbow: 1.7147, l_hip_yaw: -0.0533,
    l_hip_roll: 0.0471, l_hip_pitch: 0.0579, l_knee: 0.6586, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0534, r_hip_yaw: -0.0469, r_hip_roll: -0.0812, r_hip_pitch: 0.4133, r_knee: 0.775, r_ankle_pitch: 0.3121,
    r_ankle_roll: 0.075}
- beat: 12
  pose: {head_pan: 0.0148, head_tilt: -0.2537, l_shoulder_pitch: -0.1941, l_shoulder_roll: 0.199, l_elbow: 1.2551, r_shoulder_pitch: -0.4924, r_shoulder_roll: -0.5976, r_elbow: 1.7304, l_hip_yaw: -0.05,
    l_hip_roll: 0.0495, l_hip_pitch: 0.0619, l_knee: 0.6598, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0542, r_hip_yaw: -0.0439, r_hip_roll: -0.0787, r_hip_pitch: 0.4163, r_knee: 0.7718, r_ankle_pitch: 0.3079,
    r_ankle_roll: 0.0741}
- beat: 12.125
  pose: {head_pan: 0.0133, head_tilt: -0.2525, l_shoulder_pitch: -0.1799, l_shoulder_roll: 0.2033, l_elbow: 1.3069, r_shoulder_pitch: -0.4504, r_shoulder_roll: -0.5791, r_elbow: 1.7322, l_hip_yaw: -0.0459,
    l_hip_roll: 0.0528, l_hip_pitch: 0.0662, l_knee: 0.6612, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0556, r_hip_yaw: -0.0401, r_hip_roll: -0.0752, r_hip_pitch: 0.4196, r_knee: 0.7681, r_ankle_pitch: 0.303,
    r_ankle_roll: 0.0726}
- beat: 12.25
  pose: {head_pan: 0.0119, head_tilt: -0.2512, l_shoulder_pitch: -0.1527, l_shoulder_roll: 0.2067, l_elbow: 1.3412, r_shoulder_pitch: -0.3965, r_shoulder_roll: -0.5401, r_elbow: 1.7236, l_hip_yaw: -0.0423,
    l_hip_roll: 0.0566, l_hip_pitch: 0.0705, l_knee: 0.663, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0574, r_hip_yaw: -0.0367, r_hip_roll: -0.0714, r_hip_pitch: 0.4225, r_knee: 0.7644, r_ankle_pitch: 0.298,
    r_ankle_roll: 0.0707}
- beat: 12.375
  pose: {head_pan: 0.0108, head_tilt: -0.2503, l_shoulder_pitch: -0.1197, l_shoulder_roll: 0.2066, l_elbow: 1.3672, r_shoulder_pitch: -0.3338, r_shoulder_roll: -0.489, r_elbow: 1.7069, l_hip_yaw: -0.0395,
    l_hip_roll: 0.06, l_hip_pitch: 0.074, l_knee: 0.6649, l_ankle_pitch: 0.5478, l_ankle_roll: -0.0592, r_hip_yaw: -0.034, r_hip_roll: -0.0678, r_hip_pitch: 0.4246, r_knee: 0.7612, r_ankle_pitch: 0.2935,
    r_ankle_roll: 0.0688}
- beat: 12.5
  pose: {head_pan: 0.0101, head_tilt: -0.2497, l_shoulder_pitch: -0.089, l_shoulder_roll: 0.2027, l_elbow: 1.3951, r_shoulder_pitch: -0.2677, r_shoulder_roll: -0.4349, r_elbow: 1.6836, l_hip_yaw: -0.0369,
    l_hip_roll: 0.0629, l_hip_pitch: 0.0765, l_knee: 0.6667, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0607, r_hip_yaw: -0.0314, r_hip_roll: -0.065, r_hip_pitch: 0.426, r_knee: 0.7588, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0672}
- beat: 12.625
  pose: {head_pan: 0.0099, head_tilt: -0.2494, l_shoulder_pitch: -0.0644, l_shoulder_roll: 0.1986, l_elbow: 1.4296, r_shoulder_pitch: -0.2088, r_shoulder_roll: -0.3828, r_elbow: 1.6637, l_hip_yaw: -0.0338,
    l_hip_roll: 0.0651, l_hip_pitch: 0.0776, l_knee: 0.668, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0621, r_hip_yaw: -0.0282, r_hip_roll: -0.0627, r_hip_pitch: 0.4269, r_knee: 0.7574, r_ankle_pitch: 0.2869,
    r_ankle_roll: 0.0658}
- beat: 12.75
  pose: {head_pan: 0.01, head_tilt: -0.2497, l_shoulder_pitch: -0.0412, l_shoulder_roll: 0.1976, l_elbow: 1.4679, r_shoulder_pitch: -0.1669, r_shoulder_roll: -0.335, r_elbow: 1.6628, l_hip_yaw: -0.03, l_hip_roll: 0.0669,
    l_hip_pitch: 0.0772, l_knee: 0.6687, l_ankle_pitch: 0.5469, l_ankle_roll: -0.0633, r_hip_yaw: -0.0243, r_hip_roll: -0.0609, r_hip_pitch: 0.4275, r_knee: 0.757, r_ankle_pitch: 0.285, r_ankle_roll: 0.0646}
- beat: 12.875
  pose: {head_pan: 0.0104, head_tilt: -0.2504, l_shoulder_pitch: -0.0154, l_shoulder_roll: 0.1991, l_elbow: 1.5085, r_shoulder_pitch: -0.1421, r_shoulder_roll: -0.2966, r_elbow: 1.6847, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0683, l_hip_pitch: 0.0757, l_knee: 0.6691, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0644, r_hip_yaw: -0.0199, r_hip_roll: -0.0594, r_hip_pitch: 0.4276, r_knee: 0.7575, r_ankle_pitch: 0.2839,
    r_ankle_roll: 0.0635}
- beat: 13
  pose: {head_pan: 0.0108, head_tilt: -0.2505, l_shoulder_pitch: 0.0112, l_shoulder_roll: 0.2017, l_elbow: 1.5524, r_shoulder_pitch: -0.1289, r_shoulder_roll: -0.2724, r_elbow: 1.7221, l_hip_yaw: -0.0213,
    l_hip_roll: 0.0691, l_hip_pitch: 0.0735, l_knee: 0.6692, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0651, r_hip_yaw: -0.0152, r_hip_roll: -0.0586, r_hip_pitch: 0.4276, r_knee: 0.7584, r_ankle_pitch: 0.2834,
    r_ankle_roll: 0.0628}
- beat: 13.125
  pose: {head_pan: 0.0111, head_tilt: -0.2494, l_shoulder_pitch: 0.03, l_shoulder_roll: 0.2059, l_elbow: 1.6014, r_shoulder_pitch: -0.1223, r_shoulder_roll: -0.2614, r_elbow: 1.7626, l_hip_yaw: -0.017,
    l_hip_roll: 0.0694, l_hip_pitch: 0.0711, l_knee: 0.669, l_ankle_pitch: 0.549, l_ankle_roll: -0.0654, r_hip_yaw: -0.0108, r_hip_roll: -0.0583, r_hip_pitch: 0.4275, r_knee: 0.7595, r_ankle_pitch: 0.2833,
    r_ankle_roll: 0.0625}
- beat: 13.25
  pose: {head_pan: 0.0112, head_tilt: -0.2481, l_shoulder_pitch: 0.0369, l_shoulder_roll: 0.2123, l_elbow: 1.6531, r_shoulder_pitch: -0.1179, r_shoulder_roll: -0.2545, r_elbow: 1.7958, l_hip_yaw: -0.0136,
    l_hip_roll: 0.0695, l_hip_pitch: 0.0688, l_knee: 0.6685, l_ankle_pitch: 0.5499, l_ankle_roll: -0.0656, r_hip_yaw: -0.0072, r_hip_roll: -0.0582, r_hip_pitch: 0.4273, r_knee: 0.7608, r_ankle_pitch: 0.2837,
    r_ankle_roll: 0.0622}
- beat: 13.375
  pose: {head_pan: 0.0112, head_tilt: -0.2474, l_shoulder_pitch: 0.0361, l_shoulder_roll: 0.2197, l_elbow: 1.7015, r_shoulder_pitch: -0.1135, r_shoulder_roll: -0.2472, r_elbow: 1.8181, l_hip_yaw: -0.0111,
    l_hip_roll: 0.0693, l_hip_pitch: 0.0665, l_knee: 0.668, l_ankle_pitch: 0.5506, l_ankle_roll: -0.0657, r_hip_yaw: -0.0046, r_hip_roll: -0.0584, r_hip_pitch: 0.4269, r_knee: 0.7622, r_ankle_pitch: 0.2845,
    r_ankle_roll: 0.0621}
- beat: 13.5
  pose: {head_pan: 0.0115, head_tilt: -0.2477, l_shoulder_pitch: 0.0322, l_shoulder_roll: 0.2261, l_elbow: 1.7423, r_shoulder_pitch: -0.1088, r_shoulder_roll: -0.2414, r_elbow: 1.8316, l_hip_yaw: -0.0096,
    l_hip_roll: 0.0687, l_hip_pitch: 0.0642, l_knee: 0.6673, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0657, r_hip_yaw: -0.0029, r_hip_roll: -0.059, r_hip_pitch: 0.4264, r_knee: 0.7639, r_ankle_pitch: 0.2856,
    r_ankle_roll: 0.0622}
- beat: 13.625
  pose: {head_pan: 0.0121, head_tilt: -0.249, l_shoulder_pitch: 0.0249, l_shoulder_roll: 0.2307, l_elbow: 1.7754, r_shoulder_pitch: -0.1045, r_shoulder_roll: -0.2405, r_elbow: 1.8425, l_hip_yaw: -0.0088,
    l_hip_roll: 0.0677, l_hip_pitch: 0.0619, l_knee: 0.6666, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0654, r_hip_yaw: -0.002, r_hip_roll: -0.06, r_hip_pitch: 0.4255, r_knee: 0.7656, r_ankle_pitch: 0.287,
    r_ankle_roll: 0.0625}
- beat: 13.75
  pose: {head_pan: 0.0127, head_tilt: -0.2512, l_shoulder_pitch: 0.0135, l_shoulder_roll: 0.2346, l_elbow: 1.8059, r_shoulder_pitch: -0.1014, r_shoulder_roll: -0.2431, r_elbow: 1.8558, l_hip_yaw: -0.0085,
    l_hip_roll: 0.0667, l_hip_pitch: 0.0593, l_knee: 0.666, l_ankle_pitch: 0.5523, l_ankle_roll: -0.065, r_hip_yaw: -0.0016, r_hip_roll: -0.0611, r_hip_pitch: 0.4243, r_knee: 0.7675, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0629}
- beat: 13.875
  pose: {head_pan: 0.0132, head_tilt: -0.2542, l_shoulder_pitch: 0.0, l_shoulder_roll: 0.2387, l_elbow: 1.8367, r_shoulder_pitch: -0.1001, r_shoulder_roll: -0.2462, r_elbow: 1.8707, l_hip_yaw: -0.0088,
    l_hip_roll: 0.0656, l_hip_pitch: 0.0566, l_knee: 0.6653, l_ankle_pitch: 0.5529, l_ankle_roll: -0.0647, r_hip_yaw: -0.0017, r_hip_roll: -0.0622, r_hip_pitch: 0.4228, r_knee: 0.7695, r_ankle_pitch: 0.2909,
    r_ankle_roll: 0.0633}
- beat: 14
  pose: {head_pan: 0.0136, head_tilt: -0.2576, l_shoulder_pitch: -0.0125, l_shoulder_roll: 0.2432, l_elbow: 1.8668, r_shoulder_pitch: -0.101, r_shoulder_roll: -0.2483, r_elbow: 1.8841, l_hip_yaw: -0.0097,
    l_hip_roll: 0.0646, l_hip_pitch: 0.0541, l_knee: 0.6647, l_ankle_pitch: 0.5535, l_ankle_roll: -0.0643, r_hip_yaw: -0.0024, r_hip_roll: -0.0632, r_hip_pitch: 0.4213, r_knee: 0.7714, r_ankle_pitch: 0.293,
    r_ankle_roll: 0.0637}
- beat: 14.125
  pose: {head_pan: 0.0137, head_tilt: -0.2608, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.247, l_elbow: 1.891, r_shoulder_pitch: -0.1043, r_shoulder_roll: -0.2496, r_elbow: 1.8939, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0637, l_hip_pitch: 0.0522, l_knee: 0.6643, l_ankle_pitch: 0.5538, l_ankle_roll: -0.064, r_hip_yaw: -0.0039, r_hip_roll: -0.0642, r_hip_pitch: 0.4198, r_knee: 0.7729, r_ankle_pitch: 0.2948,
    r_ankle_roll: 0.064}
- beat: 14.25
  pose: {head_pan: 0.0135, head_tilt: -0.2635, l_shoulder_pitch: -0.0262, l_shoulder_roll: 0.2493, l_elbow: 1.9058, r_shoulder_pitch: -0.1081, r_shoulder_roll: -0.2506, r_elbow: 1.9005, l_hip_yaw: -0.0136,
    l_hip_roll: 0.0629, l_hip_pitch: 0.0512, l_knee: 0.6641, l_ankle_pitch: 0.5539, l_ankle_roll: -0.0638, r_hip_yaw: -0.0061, r_hip_roll: -0.0649, r_hip_pitch: 0.4185, r_knee: 0.7738, r_ankle_pitch: 0.2963,
    r_ankle_roll: 0.0642}
- beat: 14.375
  pose: {head_pan: 0.0131, head_tilt: -0.2657, l_shoulder_pitch: -0.0283, l_shoulder_roll: 0.2496, l_elbow: 1.9129, r_shoulder_pitch: -0.1111, r_shoulder_roll: -0.2516, r_elbow: 1.9047, l_hip_yaw: -0.016,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0507, l_knee: 0.664, l_ankle_pitch: 0.5538, l_ankle_roll: -0.0636, r_hip_yaw: -0.0084, r_hip_roll: -0.0655, r_hip_pitch: 0.4175, r_knee: 0.7744, r_ankle_pitch: 0.2974,
    r_ankle_roll: 0.0645}
- beat: 14.5
  pose: {head_pan: 0.0129, head_tilt: -0.2674, l_shoulder_pitch: -0.0298, l_shoulder_roll: 0.2483, l_elbow: 1.916, r_shoulder_pitch: -0.113, r_shoulder_roll: -0.2521, r_elbow: 1.9064, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0617, l_hip_pitch: 0.0507, l_knee: 0.664, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0633, r_hip_yaw: -0.0104, r_hip_roll: -0.0661, r_hip_pitch: 0.4168, r_knee: 0.7747, r_ankle_pitch: 0.2981,
    r_ankle_roll: 0.0647}
- beat: 14.625
  pose: {head_pan: 0.0128, head_tilt: -0.2688, l_shoulder_pitch: -0.0322, l_shoulder_roll: 0.2462, l_elbow: 1.9175, r_shoulder_pitch: -0.1147, r_shoulder_roll: -0.252, r_elbow: 1.9054, l_hip_yaw: -0.0196,
    l_hip_roll: 0.0611, l_hip_pitch: 0.0508, l_knee: 0.6639, l_ankle_pitch: 0.5534, l_ankle_roll: -0.0631, r_hip_yaw: -0.0119, r_hip_roll: -0.0667, r_hip_pitch: 0.4165, r_knee: 0.7749, r_ankle_pitch: 0.2986,
    r_ankle_roll: 0.0649}
- beat: 14.75
  pose: {head_pan: 0.0127, head_tilt: -0.27, l_shoulder_pitch: -0.0347, l_shoulder_roll: 0.2447, l_elbow: 1.918, r_shoulder_pitch: -0.1167, r_shoulder_roll: -0.2513, r_elbow: 1.9026, l_hip_yaw: -0.0208,
    l_hip_roll: 0.0607, l_hip_pitch: 0.051, l_knee: 0.6639, l_ankle_pitch: 0.5531, l_ankle_roll: -0.063, r_hip_yaw: -0.0132, r_hip_roll: -0.0671, r_hip_pitch: 0.4163, r_knee: 0.7749, r_ankle_pitch: 0.2989,
    r_ankle_roll: 0.0651}
- beat: 14.875
  pose: {head_pan: 0.0125, head_tilt: -0.2709, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.2442, l_elbow: 1.9177, r_shoulder_pitch: -0.1186, r_shoulder_roll: -0.2499, r_elbow: 1.8989, l_hip_yaw: -0.0221,
    l_hip_roll: 0.0605, l_hip_pitch: 0.0516, l_knee: 0.6639, l_ankle_pitch: 0.5528, l_ankle_roll: -0.0629, r_hip_yaw: -0.0145, r_hip_roll: -0.0674, r_hip_pitch: 0.4163, r_knee: 0.7748, r_ankle_pitch: 0.299,
    r_ankle_roll: 0.0652}
- beat: 15
  pose: {head_pan: 0.0121, head_tilt: -0.2715, l_shoulder_pitch: -0.0367, l_shoulder_roll: 0.2445, l_elbow: 1.9172, r_shoulder_pitch: -0.1198, r_shoulder_roll: -0.2479, r_elbow: 1.8954, l_hip_yaw: -0.0236,
    l_hip_roll: 0.0605, l_hip_pitch: 0.0527, l_knee: 0.664, l_ankle_pitch: 0.5524, l_ankle_roll: -0.0629, r_hip_yaw: -0.0161, r_hip_roll: -0.0673, r_hip_pitch: 0.4166, r_knee: 0.7742, r_ankle_pitch: 0.2987,
    r_ankle_roll: 0.0651}
- beat: 15.125
  pose: {head_pan: 0.0116, head_tilt: -0.2715, l_shoulder_pitch: -0.0357, l_shoulder_roll: 0.2455, l_elbow: 1.9167, r_shoulder_pitch: -0.1208, r_shoulder_roll: -0.2459, r_elbow: 1.8941, l_hip_yaw: -0.0253,
    l_hip_roll: 0.0609, l_hip_pitch: 0.0546, l_knee: 0.6643, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0631, r_hip_yaw: -0.0179, r_hip_roll: -0.0669, r_hip_pitch: 0.4171, r_knee: 0.7731, r_ankle_pitch: 0.298,
    r_ankle_roll: 0.065}
- beat: 15.25
  pose: {head_pan: 0.0111, head_tilt: -0.2712, l_shoulder_pitch: -0.0338, l_shoulder_roll: 0.2465, l_elbow: 1.9164, r_shoulder_pitch: -0.1228, r_shoulder_roll: -0.2449, r_elbow: 1.8957, l_hip_yaw: -0.0269,
    l_hip_roll: 0.0613, l_hip_pitch: 0.0565, l_knee: 0.6646, l_ankle_pitch: 0.5511, l_ankle_roll: -0.0633, r_hip_yaw: -0.0196, r_hip_roll: -0.0665, r_hip_pitch: 0.4177, r_knee: 0.772, r_ankle_pitch: 0.2973,
    r_ankle_roll: 0.0648}
- beat: 15.375
  pose: {head_pan: 0.0108, head_tilt: -0.271, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.2472, l_elbow: 1.9162, r_shoulder_pitch: -0.1249, r_shoulder_roll: -0.2443, r_elbow: 1.8984, l_hip_yaw: -0.028,
    l_hip_roll: 0.0616, l_hip_pitch: 0.058, l_knee: 0.6648, l_ankle_pitch: 0.5506, l_ankle_roll: -0.0634, r_hip_yaw: -0.0208, r_hip_roll: -0.0663, r_hip_pitch: 0.4183, r_knee: 0.7712, r_ankle_pitch: 0.2967,
    r_ankle_roll: 0.0647}
- beat: 15.5
  pose: {head_pan: 0.0105, head_tilt: -0.2709, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.2472, l_elbow: 1.9165, r_shoulder_pitch: -0.1258, r_shoulder_roll: -0.2435, r_elbow: 1.9004, l_hip_yaw: -0.0286,
    l_hip_roll: 0.0616, l_hip_pitch: 0.059, l_knee: 0.6648, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0634, r_hip_yaw: -0.0215, r_hip_roll: -0.0662, r_hip_pitch: 0.4188, r_knee: 0.7707, r_ankle_pitch: 0.2963,
    r_ankle_roll: 0.0647}
- beat: 15.625
  pose: {head_pan: 0.0104, head_tilt: -0.2709, l_shoulder_pitch: -0.0284, l_shoulder_roll: 0.2467, l_elbow: 1.9173, r_shoulder_pitch: -0.1249, r_shoulder_roll: -0.2421, r_elbow: 1.9012, l_hip_yaw: -0.029,
    l_hip_roll: 0.0614, l_hip_pitch: 0.0598, l_knee: 0.6648, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0633, r_hip_yaw: -0.022, r_hip_roll: -0.0664, r_hip_pitch: 0.4193, r_knee: 0.7703, r_ankle_pitch: 0.2959,
    r_ankle_roll: 0.0647}
- beat: 15.75
  pose: {head_pan: 0.0102, head_tilt: -0.2706, l_shoulder_pitch: -0.027, l_shoulder_roll: 0.2459, l_elbow: 1.9185, r_shoulder_pitch: -0.1236, r_shoulder_roll: -0.2403, r_elbow: 1.9017, l_hip_yaw: -0.0295,
    l_hip_roll: 0.061, l_hip_pitch: 0.0607, l_knee: 0.6647, l_ankle_pitch: 0.5494, l_ankle_roll: -0.0632, r_hip_yaw: -0.0225, r_hip_roll: -0.0668, r_hip_pitch: 0.4199, r_knee: 0.7701, r_ankle_pitch: 0.2956,
    r_ankle_roll: 0.0648}
- beat: 15.875
  pose: {head_pan: 0.01, head_tilt: -0.2701, l_shoulder_pitch: -0.0259, l_shoulder_roll: 0.2449, l_elbow: 1.9199, r_shoulder_pitch: -0.1224, r_shoulder_roll: -0.2383, r_elbow: 1.9026, l_hip_yaw: -0.0301,
    l_hip_roll: 0.0605, l_hip_pitch: 0.0615, l_knee: 0.6645, l_ankle_pitch: 0.5489, l_ankle_roll: -0.063, r_hip_yaw: -0.0232, r_hip_roll: -0.0674, r_hip_pitch: 0.4204, r_knee: 0.77, r_ankle_pitch: 0.2954,
    r_ankle_roll: 0.065}
- beat: 16
  pose: {head_pan: 0.0098, head_tilt: -0.2696, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.2436, l_elbow: 1.9214, r_shoulder_pitch: -0.1207, r_shoulder_roll: -0.2365, r_elbow: 1.9036, l_hip_yaw: -0.0307,
    l_hip_roll: 0.0598, l_hip_pitch: 0.0622, l_knee: 0.6643, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0628, r_hip_yaw: -0.0238, r_hip_roll: -0.068, r_hip_pitch: 0.421, r_knee: 0.7699, r_ankle_pitch: 0.2952,
    r_ankle_roll: 0.0652}
