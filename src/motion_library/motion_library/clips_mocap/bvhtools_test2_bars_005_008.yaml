# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_005_008
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 5-8, feet planted
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0541, head_tilt: 0.0229, l_shoulder_pitch: 0.0891, l_shoulder_roll: 0.2719, l_elbow: 0.6568, r_shoulder_pitch: 0.0077, r_shoulder_roll: -0.3622, r_elbow: 0.8222, l_hip_yaw: 0.0194,
    l_hip_roll: -0.0736, l_hip_pitch: 0.5381, l_knee: 0.6258, l_ankle_pitch: 0.1854, l_ankle_roll: 0.0412, r_hip_yaw: 0.024, r_hip_roll: -0.027, r_hip_pitch: 0.3306, r_knee: 0.7005, r_ankle_pitch: 0.4673,
    r_ankle_roll: -0.0056}
- beat: 0.125
  pose: {head_pan: -0.0441, head_tilt: 0.0346, l_shoulder_pitch: 0.1912, l_shoulder_roll: 0.2653, l_elbow: 0.767, r_shoulder_pitch: -0.0314, r_shoulder_roll: -0.3439, r_elbow: 0.761, l_hip_yaw: -0.0138,
    l_hip_roll: -0.0624, l_hip_pitch: 0.5477, l_knee: 0.6283, l_ankle_pitch: 0.1783, l_ankle_roll: 0.0378, r_hip_yaw: -0.0092, r_hip_roll: -0.0155, r_hip_pitch: 0.3249, r_knee: 0.6966, r_ankle_pitch: 0.4692,
    r_ankle_roll: -0.0094}
- beat: 0.25
  pose: {head_pan: -0.0356, head_tilt: 0.0465, l_shoulder_pitch: 0.2683, l_shoulder_roll: 0.2527, l_elbow: 0.9003, r_shoulder_pitch: -0.0775, r_shoulder_roll: -0.3244, r_elbow: 0.7234, l_hip_yaw: -0.0406,
    l_hip_roll: -0.0511, l_hip_pitch: 0.5567, l_knee: 0.6315, l_ankle_pitch: 0.1733, l_ankle_roll: 0.0342, r_hip_yaw: -0.036, r_hip_roll: -0.0042, r_hip_pitch: 0.3199, r_knee: 0.6915, r_ankle_pitch: 0.47,
    r_ankle_roll: -0.0129}
- beat: 0.375
  pose: {head_pan: -0.0304, head_tilt: 0.0583, l_shoulder_pitch: 0.3161, l_shoulder_roll: 0.2386, l_elbow: 1.0344, r_shoulder_pitch: -0.122, r_shoulder_roll: -0.3144, r_elbow: 0.7173, l_hip_yaw: -0.0559,
    l_hip_roll: -0.043, l_hip_pitch: 0.564, l_knee: 0.6335, l_ankle_pitch: 0.17, l_ankle_roll: 0.0318, r_hip_yaw: -0.0512, r_hip_roll: 0.0038, r_hip_pitch: 0.3184, r_knee: 0.6871, r_ankle_pitch: 0.4691,
    r_ankle_roll: -0.0152}
- beat: 0.5
  pose: {head_pan: -0.032, head_tilt: 0.0674, l_shoulder_pitch: 0.3415, l_shoulder_roll: 0.2354, l_elbow: 1.1306, r_shoulder_pitch: -0.1474, r_shoulder_roll: -0.3178, r_elbow: 0.7343, l_hip_yaw: -0.0546,
    l_hip_roll: -0.0383, l_hip_pitch: 0.5702, l_knee: 0.6337, l_ankle_pitch: 0.1681, l_ankle_roll: 0.0306, r_hip_yaw: -0.0496, r_hip_roll: 0.0085, r_hip_pitch: 0.3232, r_knee: 0.6836, r_ankle_pitch: 0.4648,
    r_ankle_roll: -0.0165}
- beat: 0.625
  pose: {head_pan: -0.0406, head_tilt: 0.0698, l_shoulder_pitch: 0.3619, l_shoulder_roll: 0.2527, l_elbow: 1.1523, r_shoulder_pitch: -0.1448, r_shoulder_roll: -0.3236, r_elbow: 0.7529, l_hip_yaw: -0.0391,
    l_hip_roll: -0.0335, l_hip_pitch: 0.5757, l_knee: 0.6348, l_ankle_pitch: 0.1683, l_ankle_roll: 0.0289, r_hip_yaw: -0.0339, r_hip_roll: 0.0135, r_hip_pitch: 0.3313, r_knee: 0.679, r_ankle_pitch: 0.4568,
    r_ankle_roll: -0.0184}
- beat: 0.75
  pose: {head_pan: -0.0528, head_tilt: 0.0644, l_shoulder_pitch: 0.3858, l_shoulder_roll: 0.2886, l_elbow: 1.0923, r_shoulder_pitch: -0.1223, r_shoulder_roll: -0.3245, r_elbow: 0.7666, l_hip_yaw: -0.0167,
    l_hip_roll: -0.0284, l_hip_pitch: 0.578, l_knee: 0.6382, l_ankle_pitch: 0.1717, l_ankle_roll: 0.0265, r_hip_yaw: -0.0114, r_hip_roll: 0.0188, r_hip_pitch: 0.3373, r_knee: 0.6739, r_ankle_pitch: 0.448,
    r_ankle_roll: -0.0209}
- beat: 0.875
  pose: {head_pan: -0.0639, head_tilt: 0.0544, l_shoulder_pitch: 0.412, l_shoulder_roll: 0.3317, l_elbow: 0.9732, r_shoulder_pitch: -0.0934, r_shoulder_roll: -0.3248, r_elbow: 0.7804, l_hip_yaw: 0.0057,
    l_hip_roll: -0.0261, l_hip_pitch: 0.5748, l_knee: 0.6424, l_ankle_pitch: 0.1772, l_ankle_roll: 0.0248, r_hip_yaw: 0.0109, r_hip_roll: 0.0211, r_hip_pitch: 0.3385, r_knee: 0.6712, r_ankle_pitch: 0.4423,
    r_ankle_roll: -0.0227}
- beat: 1
  pose: {head_pan: -0.0703, head_tilt: 0.0444, l_shoulder_pitch: 0.4253, l_shoulder_roll: 0.3669, l_elbow: 0.8285, r_shoulder_pitch: -0.0603, r_shoulder_roll: -0.3341, r_elbow: 0.796, l_hip_yaw: 0.0261,
    l_hip_roll: -0.0297, l_hip_pitch: 0.5666, l_knee: 0.6442, l_ankle_pitch: 0.1829, l_ankle_roll: 0.0253, r_hip_yaw: 0.0311, r_hip_roll: 0.0174, r_hip_pitch: 0.3375, r_knee: 0.6729, r_ankle_pitch: 0.4407,
    r_ankle_roll: -0.0221}
- beat: 1.125
  pose: {head_pan: -0.0732, head_tilt: 0.0367, l_shoulder_pitch: 0.4067, l_shoulder_roll: 0.3881, l_elbow: 0.6839, r_shoulder_pitch: -0.0168, r_shoulder_roll: -0.3502, r_elbow: 0.8062, l_hip_yaw: 0.0477,
    l_hip_roll: -0.0381, l_hip_pitch: 0.5562, l_knee: 0.6434, l_ankle_pitch: 0.1883, l_ankle_roll: 0.0276, r_hip_yaw: 0.0525, r_hip_roll: 0.0086, r_hip_pitch: 0.3377, r_knee: 0.6775, r_ankle_pitch: 0.4409,
    r_ankle_roll: -0.0194}
- beat: 1.25
  pose: {head_pan: -0.074, head_tilt: 0.0322, l_shoulder_pitch: 0.3437, l_shoulder_roll: 0.3915, l_elbow: 0.5615, r_shoulder_pitch: 0.035, r_shoulder_roll: -0.364, r_elbow: 0.809, l_hip_yaw: 0.0719, l_hip_roll: -0.05,
    l_hip_pitch: 0.5446, l_knee: 0.6405, l_ankle_pitch: 0.1938, l_ankle_roll: 0.0313, r_hip_yaw: 0.0764, r_hip_roll: -0.004, r_hip_pitch: 0.3394, r_knee: 0.6838, r_ankle_pitch: 0.4421, r_ankle_roll: -0.015}
- beat: 1.375
  pose: {head_pan: -0.0741, head_tilt: 0.0312, l_shoulder_pitch: 0.2362, l_shoulder_roll: 0.3713, l_elbow: 0.4899, r_shoulder_pitch: 0.0844, r_shoulder_roll: -0.3701, r_elbow: 0.8118, l_hip_yaw: 0.0966,
    l_hip_roll: -0.0654, l_hip_pitch: 0.5323, l_knee: 0.6355, l_ankle_pitch: 0.1991, l_ankle_roll: 0.0363, r_hip_yaw: 0.101, r_hip_roll: -0.0203, r_hip_pitch: 0.3428, r_knee: 0.6917, r_ankle_pitch: 0.4447,
    r_ankle_roll: -0.0091}
- beat: 1.5
  pose: {head_pan: -0.0751, head_tilt: 0.0317, l_shoulder_pitch: 0.1031, l_shoulder_roll: 0.3226, l_elbow: 0.4793, r_shoulder_pitch: 0.1192, r_shoulder_roll: -0.3704, r_elbow: 0.8293, l_hip_yaw: 0.1179,
    l_hip_roll: -0.0839, l_hip_pitch: 0.5218, l_knee: 0.6275, l_ankle_pitch: 0.2022, l_ankle_roll: 0.0427, r_hip_yaw: 0.1221, r_hip_roll: -0.0399, r_hip_pitch: 0.3491, r_knee: 0.7013, r_ankle_pitch: 0.4484,
    r_ankle_roll: -0.0016}
- beat: 1.625
  pose: {head_pan: -0.0783, head_tilt: 0.0293, l_shoulder_pitch: -0.0169, l_shoulder_roll: 0.2603, l_elbow: 0.4886, r_shoulder_pitch: 0.1395, r_shoulder_roll: -0.3695, r_elbow: 0.8631, l_hip_yaw: 0.1332,
    l_hip_roll: -0.1009, l_hip_pitch: 0.5167, l_knee: 0.6185, l_ankle_pitch: 0.2023, l_ankle_roll: 0.0488, r_hip_yaw: 0.1375, r_hip_roll: -0.0579, r_hip_pitch: 0.3586, r_knee: 0.7095, r_ankle_pitch: 0.4509,
    r_ankle_roll: 0.0056}
- beat: 1.75
  pose: {head_pan: -0.0831, head_tilt: 0.0221, l_shoulder_pitch: -0.0903, l_shoulder_roll: 0.2104, l_elbow: 0.4873, r_shoulder_pitch: 0.1467, r_shoulder_roll: -0.3657, r_elbow: 0.9015, l_hip_yaw: 0.1406,
    l_hip_roll: -0.1103, l_hip_pitch: 0.5185, l_knee: 0.612, l_ankle_pitch: 0.2, l_ankle_roll: 0.0524, r_hip_yaw: 0.1452, r_hip_roll: -0.068, r_hip_pitch: 0.3686, r_knee: 0.713, r_ankle_pitch: 0.4505, r_ankle_roll: 0.0098}
- beat: 1.875
  pose: {head_pan: -0.0881, head_tilt: 0.0142, l_shoulder_pitch: -0.1026, l_shoulder_roll: 0.1934, l_elbow: 0.4757, r_shoulder_pitch: 0.138, r_shoulder_roll: -0.3592, r_elbow: 0.9304, l_hip_yaw: 0.1373,
    l_hip_roll: -0.1101, l_hip_pitch: 0.5247, l_knee: 0.6096, l_ankle_pitch: 0.1965, l_ankle_roll: 0.0525, r_hip_yaw: 0.1421, r_hip_roll: -0.0677, r_hip_pitch: 0.3745, r_knee: 0.7118, r_ankle_pitch: 0.4485,
    r_ankle_roll: 0.0098}
- beat: 2
  pose: {head_pan: -0.0881, head_tilt: 0.0136, l_shoulder_pitch: -0.058, l_shoulder_roll: 0.2086, l_elbow: 0.4759, r_shoulder_pitch: 0.1095, r_shoulder_roll: -0.3574, r_elbow: 0.9368, l_hip_yaw: 0.1179,
    l_hip_roll: -0.1031, l_hip_pitch: 0.5323, l_knee: 0.6103, l_ankle_pitch: 0.1916, l_ankle_roll: 0.0503, r_hip_yaw: 0.1229, r_hip_roll: -0.0597, r_hip_pitch: 0.3733, r_knee: 0.7088, r_ankle_pitch: 0.4487,
    r_ankle_roll: 0.0066}
- beat: 2.125
  pose: {head_pan: -0.0801, head_tilt: 0.0191, l_shoulder_pitch: 0.0217, l_shoulder_roll: 0.2348, l_elbow: 0.5078, r_shoulder_pitch: 0.0655, r_shoulder_roll: -0.3611, r_elbow: 0.9119, l_hip_yaw: 0.0827,
    l_hip_roll: -0.092, l_hip_pitch: 0.5402, l_knee: 0.6129, l_ankle_pitch: 0.1853, l_ankle_roll: 0.0469, r_hip_yaw: 0.0877, r_hip_roll: -0.0472, r_hip_pitch: 0.3654, r_knee: 0.7056, r_ankle_pitch: 0.4524,
    r_ankle_roll: 0.0018}
- beat: 2.25
  pose: {head_pan: -0.0661, head_tilt: 0.026, l_shoulder_pitch: 0.1126, l_shoulder_roll: 0.2585, l_elbow: 0.587, r_shoulder_pitch: 0.0115, r_shoulder_roll: -0.3601, r_elbow: 0.8556, l_hip_yaw: 0.036, l_hip_roll: -0.0756,
    l_hip_pitch: 0.549, l_knee: 0.619, l_ankle_pitch: 0.1795, l_ankle_roll: 0.0418, r_hip_yaw: 0.0411, r_hip_roll: -0.0295, r_hip_pitch: 0.351, r_knee: 0.6997, r_ankle_pitch: 0.4579, r_ankle_roll: -0.0045}
- beat: 2.375
  pose: {head_pan: -0.0495, head_tilt: 0.0314, l_shoulder_pitch: 0.1907, l_shoulder_roll: 0.2746, l_elbow: 0.7112, r_shoulder_pitch: -0.0499, r_shoulder_roll: -0.344, r_elbow: 0.7914, l_hip_yaw: -0.0146,
    l_hip_roll: -0.0518, l_hip_pitch: 0.5588, l_knee: 0.6316, l_ankle_pitch: 0.1772, l_ankle_roll: 0.034, r_hip_yaw: -0.0097, r_hip_roll: -0.0051, r_hip_pitch: 0.3298, r_knee: 0.6883, r_ankle_pitch: 0.4627,
    r_ankle_roll: -0.0129}
- beat: 2.5
  pose: {head_pan: -0.0341, head_tilt: 0.0347, l_shoulder_pitch: 0.2455, l_shoulder_roll: 0.2848, l_elbow: 0.8574, r_shoulder_pitch: -0.1147, r_shoulder_roll: -0.3165, r_elbow: 0.7624, l_hip_yaw: -0.0602,
    l_hip_roll: -0.0211, l_hip_pitch: 0.5694, l_knee: 0.6515, l_ankle_pitch: 0.1805, l_ankle_roll: 0.0234, r_hip_yaw: -0.0556, r_hip_roll: 0.0253, r_hip_pitch: 0.3044, r_knee: 0.6709, r_ankle_pitch: 0.4649,
    r_ankle_roll: -0.0232}
- beat: 2.625
  pose: {head_pan: -0.0224, head_tilt: 0.037, l_shoulder_pitch: 0.2912, l_shoulder_roll: 0.2929, l_elbow: 1.0078, r_shoulder_pitch: -0.1655, r_shoulder_roll: -0.2952, r_elbow: 0.7771, l_hip_yaw: -0.0946,
    l_hip_roll: 0.0121, l_hip_pitch: 0.5824, l_knee: 0.6735, l_ankle_pitch: 0.1856, l_ankle_roll: 0.0119, r_hip_yaw: -0.0903, r_hip_roll: 0.0576, r_hip_pitch: 0.2833, r_knee: 0.6515, r_ankle_pitch: 0.4628,
    r_ankle_roll: -0.0338}
- beat: 2.75
  pose: {head_pan: -0.0154, head_tilt: 0.0397, l_shoulder_pitch: 0.3416, l_shoulder_roll: 0.3031, l_elbow: 1.1576, r_shoulder_pitch: -0.1787, r_shoulder_roll: -0.2911, r_elbow: 0.8113, l_hip_yaw: -0.1147,
    l_hip_roll: 0.0445, l_hip_pitch: 0.5999, l_knee: 0.6919, l_ankle_pitch: 0.1878, l_ankle_roll: 0.0007, r_hip_yaw: -0.1104, r_hip_roll: 0.0888, r_hip_pitch: 0.2743, r_knee: 0.6334, r_ankle_pitch: 0.4553,
    r_ankle_roll: -0.0439}
- beat: 2.875
  pose: {head_pan: -0.0136, head_tilt: 0.0424, l_shoulder_pitch: 0.3943, l_shoulder_roll: 0.3203, l_elbow: 1.2984, r_shoulder_pitch: -0.142, r_shoulder_roll: -0.3042, r_elbow: 0.8385, l_hip_yaw: -0.1206,
    l_hip_roll: 0.0726, l_hip_pitch: 0.6192, l_knee: 0.7047, l_ankle_pitch: 0.1869, l_ankle_roll: -0.0089, r_hip_yaw: -0.1162, r_hip_roll: 0.1161, r_hip_pitch: 0.2766, r_knee: 0.6186, r_ankle_pitch: 0.4439,
    r_ankle_roll: -0.0526}
- beat: 3
  pose: {head_pan: -0.0159, head_tilt: 0.0431, l_shoulder_pitch: 0.4285, l_shoulder_roll: 0.3434, l_elbow: 1.4044, r_shoulder_pitch: -0.0705, r_shoulder_roll: -0.3323, r_elbow: 0.8687, l_hip_yaw: -0.1162,
    l_hip_roll: 0.0903, l_hip_pitch: 0.6325, l_knee: 0.712, l_ankle_pitch: 0.1855, l_ankle_roll: -0.0148, r_hip_yaw: -0.1116, r_hip_roll: 0.1334, r_hip_pitch: 0.2825, r_knee: 0.6097, r_ankle_pitch: 0.4337,
    r_ankle_roll: -0.0582}
- beat: 3.125
  pose: {head_pan: -0.019, head_tilt: 0.0434, l_shoulder_pitch: 0.4225, l_shoulder_roll: 0.3571, l_elbow: 1.4765, r_shoulder_pitch: 0.0026, r_shoulder_roll: -0.3735, r_elbow: 0.9397, l_hip_yaw: -0.1062,
    l_hip_roll: 0.0947, l_hip_pitch: 0.6374, l_knee: 0.7129, l_ankle_pitch: 0.1839, l_ankle_roll: -0.0158, r_hip_yaw: -0.1014, r_hip_roll: 0.138, r_hip_pitch: 0.2892, r_knee: 0.6074, r_ankle_pitch: 0.4272,
    r_ankle_roll: -0.0594}
- beat: 3.25
  pose: {head_pan: -0.0211, head_tilt: 0.0431, l_shoulder_pitch: 0.3757, l_shoulder_roll: 0.344, l_elbow: 1.5585, r_shoulder_pitch: 0.0639, r_shoulder_roll: -0.4098, r_elbow: 1.06, l_hip_yaw: -0.0918, l_hip_roll: 0.0889,
    l_hip_pitch: 0.6367, l_knee: 0.7086, l_ankle_pitch: 0.1822, l_ankle_roll: -0.013, r_hip_yaw: -0.0869, r_hip_roll: 0.1329, r_hip_pitch: 0.297, r_knee: 0.6096, r_ankle_pitch: 0.4234, r_ankle_roll: -0.0573}
- beat: 3.375
  pose: {head_pan: -0.0226, head_tilt: 0.0382, l_shoulder_pitch: 0.3303, l_shoulder_roll: 0.2981, l_elbow: 1.6717, r_shoulder_pitch: 0.1261, r_shoulder_roll: -0.4054, r_elbow: 1.2057, l_hip_yaw: -0.074,
    l_hip_roll: 0.0814, l_hip_pitch: 0.6326, l_knee: 0.7055, l_ankle_pitch: 0.183, l_ankle_roll: -0.0098, r_hip_yaw: -0.0691, r_hip_roll: 0.1261, r_hip_pitch: 0.3024, r_knee: 0.6123, r_ankle_pitch: 0.4204,
    r_ankle_roll: -0.0547}
- beat: 3.5
  pose: {head_pan: -0.0238, head_tilt: 0.0273, l_shoulder_pitch: 0.3461, l_shoulder_roll: 0.2359, l_elbow: 1.7715, r_shoulder_pitch: 0.2108, r_shoulder_roll: -0.352, r_elbow: 1.3563, l_hip_yaw: -0.0542,
    l_hip_roll: 0.0782, l_hip_pitch: 0.6253, l_knee: 0.7083, l_ankle_pitch: 0.188, l_ankle_roll: -0.0087, r_hip_yaw: -0.0494, r_hip_roll: 0.1234, r_hip_pitch: 0.3016, r_knee: 0.6136, r_ankle_pitch: 0.4175,
    r_ankle_roll: -0.0542}
- beat: 3.625
  pose: {head_pan: -0.0238, head_tilt: 0.0141, l_shoulder_pitch: 0.4286, l_shoulder_roll: 0.1773, l_elbow: 1.8196, r_shoulder_pitch: 0.3175, r_shoulder_roll: -0.2949, r_elbow: 1.5062, l_hip_yaw: -0.0321,
    l_hip_roll: 0.0753, l_hip_pitch: 0.6131, l_knee: 0.7141, l_ankle_pitch: 0.1962, l_ankle_roll: -0.008, r_hip_yaw: -0.0278, r_hip_roll: 0.121, r_hip_pitch: 0.2956, r_knee: 0.6158, r_ankle_pitch: 0.4159,
    r_ankle_roll: -0.0538}
- beat: 3.75
  pose: {head_pan: -0.0223, head_tilt: 0.0032, l_shoulder_pitch: 0.5549, l_shoulder_roll: 0.1291, l_elbow: 1.8184, r_shoulder_pitch: 0.4385, r_shoulder_roll: -0.2701, r_elbow: 1.6472, l_hip_yaw: -0.0062,
    l_hip_roll: 0.0673, l_hip_pitch: 0.5966, l_knee: 0.7173, l_ankle_pitch: 0.2045, l_ankle_roll: -0.0051, r_hip_yaw: -0.0023, r_hip_roll: 0.1133, r_hip_pitch: 0.2897, r_knee: 0.6212, r_ankle_pitch: 0.4156,
    r_ankle_roll: -0.0513}
- beat: 3.875
  pose: {head_pan: -0.0202, head_tilt: -0.0008, l_shoulder_pitch: 0.6951, l_shoulder_roll: 0.0979, l_elbow: 1.7902, r_shoulder_pitch: 0.558, r_shoulder_roll: -0.2741, r_elbow: 1.7528, l_hip_yaw: 0.0238,
    l_hip_roll: 0.0558, l_hip_pitch: 0.5827, l_knee: 0.7153, l_ankle_pitch: 0.2093, l_ankle_roll: -0.0007, r_hip_yaw: 0.0274, r_hip_roll: 0.102, r_hip_pitch: 0.2912, r_knee: 0.6277, r_ankle_pitch: 0.4135,
    r_ankle_roll: -0.047}
- beat: 4
  pose: {head_pan: -0.0193, head_tilt: 0.0008, l_shoulder_pitch: 0.8144, l_shoulder_roll: 0.0994, l_elbow: 1.7498, r_shoulder_pitch: 0.6247, r_shoulder_roll: -0.2848, r_elbow: 1.794, l_hip_yaw: 0.0513,
    l_hip_roll: 0.052, l_hip_pitch: 0.5794, l_knee: 0.7142, l_ankle_pitch: 0.2116, l_ankle_roll: 0.0008, r_hip_yaw: 0.0549, r_hip_roll: 0.098, r_hip_pitch: 0.2989, r_knee: 0.6287, r_ankle_pitch: 0.4069,
    r_ankle_roll: -0.0453}
- beat: 4.125
  pose: {head_pan: -0.0182, head_tilt: 0.0012, l_shoulder_pitch: 0.8824, l_shoulder_roll: 0.1399, l_elbow: 1.6967, r_shoulder_pitch: 0.6017, r_shoulder_roll: -0.3119, r_elbow: 1.7896, l_hip_yaw: 0.0687,
    l_hip_roll: 0.058, l_hip_pitch: 0.5823, l_knee: 0.7189, l_ankle_pitch: 0.2153, l_ankle_roll: -0.0014, r_hip_yaw: 0.0723, r_hip_roll: 0.1035, r_hip_pitch: 0.303, r_knee: 0.624, r_ankle_pitch: 0.4, r_ankle_roll: -0.047}
- beat: 4.25
  pose: {head_pan: -0.0131, head_tilt: 0.0018, l_shoulder_pitch: 0.8808, l_shoulder_roll: 0.2166, l_elbow: 1.6402, r_shoulder_pitch: 0.5052, r_shoulder_roll: -0.3725, r_elbow: 1.7671, l_hip_yaw: 0.0744,
    l_hip_roll: 0.067, l_hip_pitch: 0.5857, l_knee: 0.7266, l_ankle_pitch: 0.2205, l_ankle_roll: -0.0048, r_hip_yaw: 0.078, r_hip_roll: 0.1121, r_hip_pitch: 0.3011, r_knee: 0.6178, r_ankle_pitch: 0.3966,
    r_ankle_roll: -0.0501}
- beat: 4.375
  pose: {head_pan: -0.0033, head_tilt: 0.0111, l_shoulder_pitch: 0.8055, l_shoulder_roll: 0.3253, l_elbow: 1.6065, r_shoulder_pitch: 0.3714, r_shoulder_roll: -0.4533, r_elbow: 1.735, l_hip_yaw: 0.0711,
    l_hip_roll: 0.0748, l_hip_pitch: 0.5901, l_knee: 0.7329, l_ankle_pitch: 0.2247, l_ankle_roll: -0.0081, r_hip_yaw: 0.0748, r_hip_roll: 0.1199, r_hip_pitch: 0.2979, r_knee: 0.612, r_ankle_pitch: 0.3963,
    r_ankle_roll: -0.0532}
- beat: 4.5
  pose: {head_pan: 0.0056, head_tilt: 0.0321, l_shoulder_pitch: 0.6788, l_shoulder_roll: 0.4412, l_elbow: 1.6027, r_shoulder_pitch: 0.2242, r_shoulder_roll: -0.506, r_elbow: 1.6788, l_hip_yaw: 0.0659, l_hip_roll: 0.0808,
    l_hip_pitch: 0.5969, l_knee: 0.736, l_ankle_pitch: 0.2268, l_ankle_roll: -0.011, r_hip_yaw: 0.0699, r_hip_roll: 0.1257, r_hip_pitch: 0.2983, r_knee: 0.6064, r_ankle_pitch: 0.3961, r_ankle_roll: -0.0561}
- beat: 4.625
  pose: {head_pan: 0.0099, head_tilt: 0.0592, l_shoulder_pitch: 0.5326, l_shoulder_roll: 0.508, l_elbow: 1.6068, r_shoulder_pitch: 0.0737, r_shoulder_roll: -0.496, r_elbow: 1.5915, l_hip_yaw: 0.065, l_hip_roll: 0.0859,
    l_hip_pitch: 0.6052, l_knee: 0.7384, l_ankle_pitch: 0.2289, l_ankle_roll: -0.0135, r_hip_yaw: 0.0693, r_hip_roll: 0.1306, r_hip_pitch: 0.3016, r_knee: 0.6001, r_ankle_pitch: 0.3946, r_ankle_roll: -0.0585}
- beat: 4.75
  pose: {head_pan: 0.0115, head_tilt: 0.0827, l_shoulder_pitch: 0.3819, l_shoulder_roll: 0.4814, l_elbow: 1.6139, r_shoulder_pitch: -0.0773, r_shoulder_roll: -0.4191, r_elbow: 1.4937, l_hip_yaw: 0.066,
    l_hip_roll: 0.0917, l_hip_pitch: 0.6119, l_knee: 0.7434, l_ankle_pitch: 0.234, l_ankle_roll: -0.016, r_hip_yaw: 0.0706, r_hip_roll: 0.1362, r_hip_pitch: 0.3024, r_knee: 0.5931, r_ankle_pitch: 0.3937,
    r_ankle_roll: -0.0607}
- beat: 4.875
  pose: {head_pan: 0.0147, head_tilt: 0.0901, l_shoulder_pitch: 0.2309, l_shoulder_roll: 0.3755, l_elbow: 1.6379, r_shoulder_pitch: -0.2262, r_shoulder_roll: -0.2991, r_elbow: 1.4234, l_hip_yaw: 0.0621,
    l_hip_roll: 0.0992, l_hip_pitch: 0.6136, l_knee: 0.7537, l_ankle_pitch: 0.244, l_ankle_roll: -0.0186, r_hip_yaw: 0.0668, r_hip_roll: 0.1435, r_hip_pitch: 0.2939, r_knee: 0.5862, r_ankle_pitch: 0.3968,
    r_ankle_roll: -0.0631}
- beat: 5
  pose: {head_pan: 0.0186, head_tilt: 0.0798, l_shoulder_pitch: 0.0804, l_shoulder_roll: 0.2617, l_elbow: 1.6704, r_shoulder_pitch: -0.3564, r_shoulder_roll: -0.1899, r_elbow: 1.3911, l_hip_yaw: 0.052,
    l_hip_roll: 0.1052, l_hip_pitch: 0.6101, l_knee: 0.7652, l_ankle_pitch: 0.2559, l_ankle_roll: -0.0206, r_hip_yaw: 0.0565, r_hip_roll: 0.1495, r_hip_pitch: 0.2785, r_knee: 0.5815, r_ankle_pitch: 0.4043,
    r_ankle_roll: -0.0651}
- beat: 5.125
  pose: {head_pan: 0.0172, head_tilt: 0.0627, l_shoulder_pitch: -0.0621, l_shoulder_roll: 0.1904, l_elbow: 1.6772, r_shoulder_pitch: -0.4226, r_shoulder_roll: -0.1516, r_elbow: 1.3783, l_hip_yaw: 0.0398,
    l_hip_roll: 0.101, l_hip_pitch: 0.6021, l_knee: 0.7681, l_ankle_pitch: 0.2625, l_ankle_roll: -0.0186, r_hip_yaw: 0.0442, r_hip_roll: 0.1457, r_hip_pitch: 0.2659, r_knee: 0.5828, r_ankle_pitch: 0.414,
    r_ankle_roll: -0.0635}
- beat: 5.25
  pose: {head_pan: 0.0055, head_tilt: 0.046, l_shoulder_pitch: -0.1647, l_shoulder_roll: 0.177, l_elbow: 1.6546, r_shoulder_pitch: -0.3866, r_shoulder_roll: -0.2078, r_elbow: 1.3921, l_hip_yaw: 0.031, l_hip_roll: 0.0868,
    l_hip_pitch: 0.5914, l_knee: 0.7609, l_ankle_pitch: 0.2613, l_ankle_roll: -0.0126, r_hip_yaw: 0.0353, r_hip_roll: 0.1321, r_hip_pitch: 0.2601, r_knee: 0.5904, r_ankle_pitch: 0.4226, r_ankle_roll: -0.0581}
- beat: 5.375
  pose: {head_pan: -0.0136, head_tilt: 0.029, l_shoulder_pitch: -0.1654, l_shoulder_roll: 0.2186, l_elbow: 1.6632, r_shoulder_pitch: -0.2674, r_shoulder_roll: -0.3199, r_elbow: 1.4663, l_hip_yaw: 0.0291,
    l_hip_roll: 0.0763, l_hip_pitch: 0.5833, l_knee: 0.7538, l_ankle_pitch: 0.2568, l_ankle_roll: -0.008, r_hip_yaw: 0.0331, r_hip_roll: 0.1221, r_hip_pitch: 0.259, r_knee: 0.5979, r_ankle_pitch: 0.4255,
    r_ankle_roll: -0.0539}
- beat: 5.5
  pose: {head_pan: -0.0323, head_tilt: 0.0079, l_shoulder_pitch: -0.0649, l_shoulder_roll: 0.2808, l_elbow: 1.7429, r_shoulder_pitch: -0.1212, r_shoulder_roll: -0.4173, r_elbow: 1.5938, l_hip_yaw: 0.0295,
    l_hip_roll: 0.0763, l_hip_pitch: 0.5787, l_knee: 0.7536, l_ankle_pitch: 0.254, l_ankle_roll: -0.0076, r_hip_yaw: 0.0331, r_hip_roll: 0.1222, r_hip_pitch: 0.2566, r_knee: 0.6017, r_ankle_pitch: 0.4245,
    r_ankle_roll: -0.0536}
- beat: 5.625
  pose: {head_pan: -0.0458, head_tilt: -0.0146, l_shoulder_pitch: 0.0772, l_shoulder_roll: 0.316, l_elbow: 1.8421, r_shoulder_pitch: 0.0295, r_shoulder_roll: -0.465, r_elbow: 1.7389, l_hip_yaw: 0.0269,
    l_hip_roll: 0.0804, l_hip_pitch: 0.573, l_knee: 0.7579, l_ankle_pitch: 0.2541, l_ankle_roll: -0.0092, r_hip_yaw: 0.0301, r_hip_roll: 0.1262, r_hip_pitch: 0.2491, r_knee: 0.6043, r_ankle_pitch: 0.4247,
    r_ankle_roll: -0.055}
- beat: 5.75
  pose: {head_pan: -0.0516, head_tilt: -0.0317, l_shoulder_pitch: 0.2277, l_shoulder_roll: 0.3057, l_elbow: 1.9031, r_shoulder_pitch: 0.1806, r_shoulder_roll: -0.4571, r_elbow: 1.8738, l_hip_yaw: 0.0227,
    l_hip_roll: 0.083, l_hip_pitch: 0.5647, l_knee: 0.7626, l_ankle_pitch: 0.2558, l_ankle_roll: -0.0104, r_hip_yaw: 0.0254, r_hip_roll: 0.1288, r_hip_pitch: 0.2387, r_knee: 0.6076, r_ankle_pitch: 0.4271,
    r_ankle_roll: -0.0563}
- beat: 5.875
  pose: {head_pan: -0.0511, head_tilt: -0.0456, l_shoulder_pitch: 0.3787, l_shoulder_roll: 0.2611, l_elbow: 1.9095, r_shoulder_pitch: 0.3316, r_shoulder_roll: -0.4073, r_elbow: 1.9567, l_hip_yaw: 0.0192,
    l_hip_roll: 0.0835, l_hip_pitch: 0.5543, l_knee: 0.7665, l_ankle_pitch: 0.2583, l_ankle_roll: -0.011, r_hip_yaw: 0.0213, r_hip_roll: 0.1294, r_hip_pitch: 0.2272, r_knee: 0.6117, r_ankle_pitch: 0.4308,
    r_ankle_roll: -0.057}
- beat: 6
  pose: {head_pan: -0.0496, head_tilt: -0.0664, l_shoulder_pitch: 0.5298, l_shoulder_roll: 0.2011, l_elbow: 1.8844, r_shoulder_pitch: 0.4827, r_shoulder_roll: -0.3465, r_elbow: 1.954, l_hip_yaw: 0.0187,
    l_hip_roll: 0.0848, l_hip_pitch: 0.5418, l_knee: 0.7727, l_ankle_pitch: 0.2634, l_ankle_roll: -0.0116, r_hip_yaw: 0.0202, r_hip_roll: 0.1307, r_hip_pitch: 0.2135, r_knee: 0.6155, r_ankle_pitch: 0.4346,
    r_ankle_roll: -0.0575}
- beat: 6.125
  pose: {head_pan: -0.0499, head_tilt: -0.0941, l_shoulder_pitch: 0.6808, l_shoulder_roll: 0.1444, l_elbow: 1.8462, r_shoulder_pitch: 0.6337, r_shoulder_roll: -0.2978, r_elbow: 1.8959, l_hip_yaw: 0.0245,
    l_hip_roll: 0.0901, l_hip_pitch: 0.5287, l_knee: 0.7834, l_ankle_pitch: 0.2725, l_ankle_roll: -0.0134, r_hip_yaw: 0.0253, r_hip_roll: 0.1359, r_hip_pitch: 0.1981, r_knee: 0.6171, r_ankle_pitch: 0.4369,
    r_ankle_roll: -0.0591}
- beat: 6.25
  pose: {head_pan: -0.0522, head_tilt: -0.1191, l_shoulder_pitch: 0.8318, l_shoulder_roll: 0.1134, l_elbow: 1.8104, r_shoulder_pitch: 0.7843, r_shoulder_roll: -0.2781, r_elbow: 1.8403, l_hip_yaw: 0.0365,
    l_hip_roll: 0.1007, l_hip_pitch: 0.5179, l_knee: 0.7976, l_ankle_pitch: 0.2847, l_ankle_roll: -0.017, r_hip_yaw: 0.0367, r_hip_roll: 0.1459, r_hip_pitch: 0.1839, r_knee: 0.6156, r_ankle_pitch: 0.4367,
    r_ankle_roll: -0.0622}
- beat: 6.375
  pose: {head_pan: -0.0543, head_tilt: -0.129, l_shoulder_pitch: 0.9798, l_shoulder_roll: 0.1246, l_elbow: 1.7938, r_shoulder_pitch: 0.9286, r_shoulder_roll: -0.3078, r_elbow: 1.8226, l_hip_yaw: 0.0491,
    l_hip_roll: 0.1111, l_hip_pitch: 0.5113, l_knee: 0.8097, l_ankle_pitch: 0.2954, l_ankle_roll: -0.0206, r_hip_yaw: 0.049, r_hip_roll: 0.1558, r_hip_pitch: 0.1746, r_knee: 0.6129, r_ankle_pitch: 0.4353,
    r_ankle_roll: -0.0653}
- beat: 6.5
  pose: {head_pan: -0.0546, head_tilt: -0.1188, l_shoulder_pitch: 1.1037, l_shoulder_roll: 0.1723, l_elbow: 1.8003, r_shoulder_pitch: 1.0358, r_shoulder_roll: -0.3921, r_elbow: 1.8433, l_hip_yaw: 0.0543,
    l_hip_roll: 0.117, l_hip_pitch: 0.5124, l_knee: 0.8146, l_ankle_pitch: 0.2991, l_ankle_roll: -0.0227, r_hip_yaw: 0.0542, r_hip_roll: 0.1613, r_hip_pitch: 0.1736, r_knee: 0.6101, r_ankle_pitch: 0.4333,
    r_ankle_roll: -0.067}
- beat: 6.625
  pose: {head_pan: -0.0516, head_tilt: -0.0906, l_shoulder_pitch: 1.1533, l_shoulder_roll: 0.2543, l_elbow: 1.8262, r_shoulder_pitch: 1.0565, r_shoulder_roll: -0.5163, r_elbow: 1.9003, l_hip_yaw: 0.0502,
    l_hip_roll: 0.1178, l_hip_pitch: 0.5237, l_knee: 0.8108, l_ankle_pitch: 0.2934, l_ankle_roll: -0.023, r_hip_yaw: 0.0505, r_hip_roll: 0.1621, r_hip_pitch: 0.1836, r_knee: 0.6071, r_ankle_pitch: 0.4299,
    r_ankle_roll: -0.0674}
- beat: 6.75
  pose: {head_pan: -0.0453, head_tilt: -0.0528, l_shoulder_pitch: 1.0966, l_shoulder_roll: 0.3664, l_elbow: 1.8554, r_shoulder_pitch: 0.977, r_shoulder_roll: -0.6564, r_elbow: 1.9748, l_hip_yaw: 0.0412,
    l_hip_roll: 0.1106, l_hip_pitch: 0.5408, l_knee: 0.7962, l_ankle_pitch: 0.2787, l_ankle_roll: -0.0207, r_hip_yaw: 0.0423, r_hip_roll: 0.1553, r_hip_pitch: 0.204, r_knee: 0.6064, r_ankle_pitch: 0.4258,
    r_ankle_roll: -0.0654}
- beat: 6.875
  pose: {head_pan: -0.0412, head_tilt: -0.0148, l_shoulder_pitch: 0.9666, l_shoulder_roll: 0.4667, l_elbow: 1.8376, r_shoulder_pitch: 0.84, r_shoulder_roll: -0.7715, r_elbow: 2.0126, l_hip_yaw: 0.0372,
    l_hip_roll: 0.0952, l_hip_pitch: 0.5568, l_knee: 0.7729, l_ankle_pitch: 0.2591, l_ankle_roll: -0.0153, r_hip_yaw: 0.0392, r_hip_roll: 0.1404, r_hip_pitch: 0.2317, r_knee: 0.6096, r_ankle_pitch: 0.4212,
    r_ankle_roll: -0.0606}
- beat: 7
  pose: {head_pan: -0.0471, head_tilt: 0.0177, l_shoulder_pitch: 0.8183, l_shoulder_roll: 0.4848, l_elbow: 1.7464, r_shoulder_pitch: 0.6906, r_shoulder_roll: -0.7994, r_elbow: 1.9678, l_hip_yaw: 0.0443,
    l_hip_roll: 0.0796, l_hip_pitch: 0.5713, l_knee: 0.7497, l_ankle_pitch: 0.2406, l_ankle_roll: -0.0094, r_hip_yaw: 0.0472, r_hip_roll: 0.1251, r_hip_pitch: 0.2622, r_knee: 0.6133, r_ankle_pitch: 0.4136,
    r_ankle_roll: -0.055}
- beat: 7.125
  pose: {head_pan: -0.0613, head_tilt: 0.0408, l_shoulder_pitch: 0.6674, l_shoulder_roll: 0.4068, l_elbow: 1.611, r_shoulder_pitch: 0.5396, r_shoulder_roll: -0.7239, r_elbow: 1.8532, l_hip_yaw: 0.0558,
    l_hip_roll: 0.0677, l_hip_pitch: 0.5856, l_knee: 0.7308, l_ankle_pitch: 0.2251, l_ankle_roll: -0.0043, r_hip_yaw: 0.0595, r_hip_roll: 0.1132, r_hip_pitch: 0.2912, r_knee: 0.6154, r_ankle_pitch: 0.4045,
    r_ankle_roll: -0.05}
- beat: 7.25
  pose: {head_pan: -0.0687, head_tilt: 0.0558, l_shoulder_pitch: 0.5163, l_shoulder_roll: 0.2796, l_elbow: 1.4702, r_shoulder_pitch: 0.3885, r_shoulder_roll: -0.5895, r_elbow: 1.7091, l_hip_yaw: 0.0551,
    l_hip_roll: 0.0512, l_hip_pitch: 0.5966, l_knee: 0.7091, l_ankle_pitch: 0.2085, l_ankle_roll: 0.0023, r_hip_yaw: 0.0595, r_hip_roll: 0.0968, r_hip_pitch: 0.3167, r_knee: 0.6221, r_ankle_pitch: 0.4017,
    r_ankle_roll: -0.0436}
- beat: 7.375
  pose: {head_pan: -0.0538, head_tilt: 0.0664, l_shoulder_pitch: 0.3653, l_shoulder_roll: 0.1679, l_elbow: 1.3724, r_shoulder_pitch: 0.2381, r_shoulder_roll: -0.4464, r_elbow: 1.5696, l_hip_yaw: 0.0314,
    l_hip_roll: 0.0163, l_hip_pitch: 0.5983, l_knee: 0.6731, l_ankle_pitch: 0.1851, l_ankle_roll: 0.0143, r_hip_yaw: 0.0365, r_hip_roll: 0.0626, r_hip_pitch: 0.3404, r_knee: 0.644, r_ankle_pitch: 0.4139,
    r_ankle_roll: -0.0323}
- beat: 7.5
  pose: {head_pan: -0.0313, head_tilt: 0.0666, l_shoulder_pitch: 0.2155, l_shoulder_roll: 0.1164, l_elbow: 1.3711, r_shoulder_pitch: 0.0959, r_shoulder_roll: -0.3363, r_elbow: 1.4807, l_hip_yaw: -0.0003,
    l_hip_roll: -0.0261, l_hip_pitch: 0.5915, l_knee: 0.6345, l_ankle_pitch: 0.163, l_ankle_roll: 0.0279, r_hip_yaw: 0.0054, r_hip_roll: 0.0207, r_hip_pitch: 0.3586, r_knee: 0.6739, r_ankle_pitch: 0.4353,
    r_ankle_roll: -0.0192}
- beat: 7.625
  pose: {head_pan: -0.0203, head_tilt: 0.0508, l_shoulder_pitch: 0.077, l_shoulder_roll: 0.1377, l_elbow: 1.4645, r_shoulder_pitch: -0.0046, r_shoulder_roll: -0.2987, r_elbow: 1.4911, l_hip_yaw: -0.0258,
    l_hip_roll: -0.0569, l_hip_pitch: 0.581, l_knee: 0.6108, l_ankle_pitch: 0.152, l_ankle_roll: 0.0372, r_hip_yaw: -0.0201, r_hip_roll: -0.0102, r_hip_pitch: 0.3637, r_knee: 0.6972, r_ankle_pitch: 0.4554,
    r_ankle_roll: -0.01}
- beat: 7.75
  pose: {head_pan: -0.0214, head_tilt: 0.023, l_shoulder_pitch: -0.0146, l_shoulder_roll: 0.2099, l_elbow: 1.6041, r_shoulder_pitch: -0.0111, r_shoulder_roll: -0.3265, r_elbow: 1.5942, l_hip_yaw: -0.044,
    l_hip_roll: -0.0723, l_hip_pitch: 0.5691, l_knee: 0.6036, l_ankle_pitch: 0.1505, l_ankle_roll: 0.0414, r_hip_yaw: -0.0386, r_hip_roll: -0.0258, r_hip_pitch: 0.3559, r_knee: 0.7104, r_ankle_pitch: 0.4703,
    r_ankle_roll: -0.0055}
- beat: 7.875
  pose: {head_pan: -0.0262, head_tilt: -0.0054, l_shoulder_pitch: 0.0017, l_shoulder_roll: 0.2841, l_elbow: 1.7475, r_shoulder_pitch: 0.0879, r_shoulder_roll: -0.3463, r_elbow: 1.7286, l_hip_yaw: -0.0595,
    l_hip_roll: -0.0763, l_hip_pitch: 0.5593, l_knee: 0.6047, l_ankle_pitch: 0.1509, l_ankle_roll: 0.0417, r_hip_yaw: -0.0546, r_hip_roll: -0.0299, r_hip_pitch: 0.3432, r_knee: 0.7174, r_ankle_pitch: 0.4794,
    r_ankle_roll: -0.0049}
- beat: 8
  pose: {head_pan: -0.0302, head_tilt: -0.0252, l_shoulder_pitch: 0.108, l_shoulder_roll: 0.322, l_elbow: 1.8665, r_shoulder_pitch: 0.2288, r_shoulder_roll: -0.3104, r_elbow: 1.834, l_hip_yaw: -0.0742,
    l_hip_roll: -0.0722, l_hip_pitch: 0.5539, l_knee: 0.6092, l_ankle_pitch: 0.1506, l_ankle_roll: 0.0392, r_hip_yaw: -0.0698, r_hip_roll: -0.0261, r_hip_pitch: 0.3308, r_knee: 0.7194, r_ankle_pitch: 0.4837,
    r_ankle_roll: -0.0072}
- beat: 8.125
  pose: {head_pan: -0.0315, head_tilt: -0.0367, l_shoulder_pitch: 0.2514, l_shoulder_roll: 0.3115, l_elbow: 1.9362, r_shoulder_pitch: 0.379, r_shoulder_roll: -0.2326, r_elbow: 1.8743, l_hip_yaw: -0.0887,
    l_hip_roll: -0.0656, l_hip_pitch: 0.5504, l_knee: 0.6147, l_ankle_pitch: 0.1501, l_ankle_roll: 0.0357, r_hip_yaw: -0.0848, r_hip_roll: -0.0197, r_hip_pitch: 0.3187, r_knee: 0.7194, r_ankle_pitch: 0.4862,
    r_ankle_roll: -0.0103}
- beat: 8.25
  pose: {head_pan: -0.0298, head_tilt: -0.0449, l_shoulder_pitch: 0.402, l_shoulder_roll: 0.2641, l_elbow: 1.9485, r_shoulder_pitch: 0.53, r_shoulder_roll: -0.1503, r_elbow: 1.8442, l_hip_yaw: -0.1026,
    l_hip_roll: -0.0627, l_hip_pitch: 0.5454, l_knee: 0.6187, l_ankle_pitch: 0.1492, l_ankle_roll: 0.0338, r_hip_yaw: -0.0991, r_hip_roll: -0.0171, r_hip_pitch: 0.3075, r_knee: 0.7216, r_ankle_pitch: 0.4899,
    r_ankle_roll: -0.0119}
- beat: 8.375
  pose: {head_pan: -0.027, head_tilt: -0.0528, l_shoulder_pitch: 0.553, l_shoulder_roll: 0.2167, l_elbow: 1.9216, r_shoulder_pitch: 0.681, r_shoulder_roll: -0.0995, r_elbow: 1.7844, l_hip_yaw: -0.1135,
    l_hip_roll: -0.0664, l_hip_pitch: 0.5392, l_knee: 0.6186, l_ankle_pitch: 0.1467, l_ankle_roll: 0.0346, r_hip_yaw: -0.1104, r_hip_roll: -0.0213, r_hip_pitch: 0.3004, r_knee: 0.7281, r_ankle_pitch: 0.4949,
    r_ankle_roll: -0.0107}
- beat: 8.5
  pose: {head_pan: -0.0258, head_tilt: -0.0615, l_shoulder_pitch: 0.7035, l_shoulder_roll: 0.2041, l_elbow: 1.8856, r_shoulder_pitch: 0.8304, r_shoulder_roll: -0.0982, r_elbow: 1.749, l_hip_yaw: -0.1214,
    l_hip_roll: -0.072, l_hip_pitch: 0.5336, l_knee: 0.6173, l_ankle_pitch: 0.1443, l_ankle_roll: 0.0362, r_hip_yaw: -0.1187, r_hip_roll: -0.0272, r_hip_pitch: 0.2958, r_knee: 0.7348, r_ankle_pitch: 0.4995,
    r_ankle_roll: -0.0087}
- beat: 8.625
  pose: {head_pan: -0.0269, head_tilt: -0.0677, l_shoulder_pitch: 0.8469, l_shoulder_roll: 0.2351, l_elbow: 1.8548, r_shoulder_pitch: 0.9661, r_shoulder_roll: -0.1552, r_elbow: 1.746, l_hip_yaw: -0.1273,
    l_hip_roll: -0.0765, l_hip_pitch: 0.5289, l_knee: 0.6171, l_ankle_pitch: 0.1436, l_ankle_roll: 0.0379, r_hip_yaw: -0.1248, r_hip_roll: -0.032, r_hip_pitch: 0.2911, r_knee: 0.7392, r_ankle_pitch: 0.5033,
    r_ankle_roll: -0.0067}
- beat: 8.75
  pose: {head_pan: -0.0288, head_tilt: -0.0631, l_shoulder_pitch: 0.9538, l_shoulder_roll: 0.3035, l_elbow: 1.8429, r_shoulder_pitch: 1.0496, r_shoulder_roll: -0.2621, r_elbow: 1.7695, l_hip_yaw: -0.1296,
    l_hip_roll: -0.0816, l_hip_pitch: 0.5254, l_knee: 0.6162, l_ankle_pitch: 0.1437, l_ankle_roll: 0.0402, r_hip_yaw: -0.1272, r_hip_roll: -0.0373, r_hip_pitch: 0.2887, r_knee: 0.7424, r_ankle_pitch: 0.5064,
    r_ankle_roll: -0.0041}
- beat: 8.875
  pose: {head_pan: -0.0295, head_tilt: -0.0438, l_shoulder_pitch: 0.9576, l_shoulder_roll: 0.3999, l_elbow: 1.8568, r_shoulder_pitch: 1.0256, r_shoulder_roll: -0.3948, r_elbow: 1.8169, l_hip_yaw: -0.1233,
    l_hip_roll: -0.09, l_hip_pitch: 0.5221, l_knee: 0.6129, l_ankle_pitch: 0.1447, l_ankle_roll: 0.0439, r_hip_yaw: -0.1209, r_hip_roll: -0.0456, r_hip_pitch: 0.2914, r_knee: 0.7464, r_ankle_pitch: 0.5087,
    r_ankle_roll: -0.0006}
- beat: 9
  pose: {head_pan: -0.031, head_tilt: -0.0164, l_shoulder_pitch: 0.8625, l_shoulder_roll: 0.4871, l_elbow: 1.865, r_shoulder_pitch: 0.9186, r_shoulder_roll: -0.5204, r_elbow: 1.8583, l_hip_yaw: -0.1071,
    l_hip_roll: -0.1024, l_hip_pitch: 0.5178, l_knee: 0.6071, l_ankle_pitch: 0.1463, l_ankle_roll: 0.049, r_hip_yaw: -0.1045, r_hip_roll: -0.0577, r_hip_pitch: 0.2993, r_knee: 0.7525, r_ankle_pitch: 0.51,
    r_ankle_roll: 0.0043}
- beat: 9.125
  pose: {head_pan: -0.0365, head_tilt: 0.0118, l_shoulder_pitch: 0.7217, l_shoulder_roll: 0.5105, l_elbow: 1.8242, r_shoulder_pitch: 0.776, r_shoulder_roll: -0.5993, r_elbow: 1.8519, l_hip_yaw: -0.0827,
    l_hip_roll: -0.1183, l_hip_pitch: 0.5132, l_knee: 0.5988, l_ankle_pitch: 0.1471, l_ankle_roll: 0.0555, r_hip_yaw: -0.0799, r_hip_roll: -0.0733, r_hip_pitch: 0.3125, r_knee: 0.7614, r_ankle_pitch: 0.5102,
    r_ankle_roll: 0.0104}
- beat: 9.25
  pose: {head_pan: -0.0453, head_tilt: 0.0324, l_shoulder_pitch: 0.5713, l_shoulder_roll: 0.4413, l_elbow: 1.7226, r_shoulder_pitch: 0.6257, r_shoulder_roll: -0.5901, r_elbow: 1.7735, l_hip_yaw: -0.0564,
    l_hip_roll: -0.1356, l_hip_pitch: 0.5081, l_knee: 0.5897, l_ankle_pitch: 0.1473, l_ankle_roll: 0.0623, r_hip_yaw: -0.0534, r_hip_roll: -0.0906, r_hip_pitch: 0.3272, r_knee: 0.7722, r_ankle_pitch: 0.5104,
    r_ankle_roll: 0.0171}
- beat: 9.375
  pose: {head_pan: -0.048, head_tilt: 0.0376, l_shoulder_pitch: 0.4202, l_shoulder_roll: 0.3119, l_elbow: 1.6055, r_shoulder_pitch: 0.4746, r_shoulder_roll: -0.4901, r_elbow: 1.6509, l_hip_yaw: -0.0387,
    l_hip_roll: -0.1549, l_hip_pitch: 0.4995, l_knee: 0.5819, l_ankle_pitch: 0.1487, l_ankle_roll: 0.0691, r_hip_yaw: -0.0357, r_hip_roll: -0.1103, r_hip_pitch: 0.3354, r_knee: 0.7849, r_ankle_pitch: 0.5155,
    r_ankle_roll: 0.0244}
- beat: 9.5
  pose: {head_pan: -0.0418, head_tilt: 0.0295, l_shoulder_pitch: 0.2692, l_shoulder_roll: 0.1826, l_elbow: 1.5412, r_shoulder_pitch: 0.3236, r_shoulder_roll: -0.3552, r_elbow: 1.5527, l_hip_yaw: -0.0304,
    l_hip_roll: -0.1768, l_hip_pitch: 0.4865, l_knee: 0.5754, l_ankle_pitch: 0.1524, l_ankle_roll: 0.0759, r_hip_yaw: -0.0276, r_hip_roll: -0.133, r_hip_pitch: 0.3356, r_knee: 0.7993, r_ankle_pitch: 0.5267,
    r_ankle_roll: 0.0321}
- beat: 9.625
  pose: {head_pan: -0.038, head_tilt: 0.0136, l_shoulder_pitch: 0.1197, l_shoulder_roll: 0.1065, l_elbow: 1.5577, r_shoulder_pitch: 0.1737, r_shoulder_roll: -0.2369, r_elbow: 1.5252, l_hip_yaw: -0.0242,
    l_hip_roll: -0.1941, l_hip_pitch: 0.4711, l_knee: 0.5732, l_ankle_pitch: 0.1604, l_ankle_roll: 0.0807, r_hip_yaw: -0.0217, r_hip_roll: -0.1512, r_hip_pitch: 0.328, r_knee: 0.8092, r_ankle_pitch: 0.5391,
    r_ankle_roll: 0.0377}
- beat: 9.75
  pose: {head_pan: -0.0479, head_tilt: -0.0044, l_shoulder_pitch: -0.0164, l_shoulder_roll: 0.1197, l_elbow: 1.6346, r_shoulder_pitch: 0.0343, r_shoulder_roll: -0.1931, r_elbow: 1.5675, l_hip_yaw: -0.0159,
    l_hip_roll: -0.1996, l_hip_pitch: 0.4561, l_knee: 0.5783, l_ankle_pitch: 0.1734, l_ankle_roll: 0.0815, r_hip_yaw: -0.0137, r_hip_roll: -0.1568, r_hip_pitch: 0.3123, r_knee: 0.8085, r_ankle_pitch: 0.5471,
    r_ankle_roll: 0.0388}
- beat: 9.875
  pose: {head_pan: -0.0651, head_tilt: -0.0195, l_shoulder_pitch: -0.0873, l_shoulder_roll: 0.1825, l_elbow: 1.7437, r_shoulder_pitch: -0.05, r_shoulder_roll: -0.2525, r_elbow: 1.655, l_hip_yaw: -0.0098,
    l_hip_roll: -0.1978, l_hip_pitch: 0.4456, l_knee: 0.5856, l_ankle_pitch: 0.1845, l_ankle_roll: 0.081, r_hip_yaw: -0.0079, r_hip_roll: -0.1549, r_hip_pitch: 0.2968, r_knee: 0.8028, r_ankle_pitch: 0.5502,
    r_ankle_roll: 0.0381}
- beat: 10
  pose: {head_pan: -0.076, head_tilt: -0.0297, l_shoulder_pitch: -0.0502, l_shoulder_roll: 0.2254, l_elbow: 1.8696, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.3408, r_elbow: 1.7693, l_hip_yaw: -0.009,
    l_hip_roll: -0.199, l_hip_pitch: 0.4426, l_knee: 0.5867, l_ankle_pitch: 0.1857, l_ankle_roll: 0.0823, r_hip_yaw: -0.0072, r_hip_roll: -0.1562, r_hip_pitch: 0.2933, r_knee: 0.8029, r_ankle_pitch: 0.5508,
    r_ankle_roll: 0.0394}
- beat: 10.125
  pose: {head_pan: -0.0766, head_tilt: -0.0338, l_shoulder_pitch: 0.0689, l_shoulder_roll: 0.2337, l_elbow: 1.9924, r_shoulder_pitch: 0.0743, r_shoulder_roll: -0.3683, r_elbow: 1.878, l_hip_yaw: -0.0111,
    l_hip_roll: -0.2054, l_hip_pitch: 0.4456, l_knee: 0.5806, l_ankle_pitch: 0.178, l_ankle_roll: 0.0849, r_hip_yaw: -0.0093, r_hip_roll: -0.1629, r_hip_pitch: 0.3029, r_knee: 0.8109, r_ankle_pitch: 0.5507,
    r_ankle_roll: 0.0424}
- beat: 10.25
  pose: {head_pan: -0.0705, head_tilt: -0.0332, l_shoulder_pitch: 0.2163, l_shoulder_roll: 0.2194, l_elbow: 2.0783, r_shoulder_pitch: 0.2186, r_shoulder_roll: -0.2969, r_elbow: 1.9373, l_hip_yaw: -0.0158,
    l_hip_roll: -0.2133, l_hip_pitch: 0.4524, l_knee: 0.5712, l_ankle_pitch: 0.1662, l_ankle_roll: 0.087, r_hip_yaw: -0.0137, r_hip_roll: -0.1714, r_hip_pitch: 0.3192, r_knee: 0.8228, r_ankle_pitch: 0.5506,
    r_ankle_roll: 0.045}
- beat: 10.375
  pose: {head_pan: -0.0614, head_tilt: -0.036, l_shoulder_pitch: 0.3669, l_shoulder_roll: 0.1906, l_elbow: 2.1019, r_shoulder_pitch: 0.3692, r_shoulder_roll: -0.1689, r_elbow: 1.9262, l_hip_yaw: -0.0245,
    l_hip_roll: -0.2205, l_hip_pitch: 0.4596, l_knee: 0.5621, l_ankle_pitch: 0.1538, l_ankle_roll: 0.0882, r_hip_yaw: -0.0223, r_hip_roll: -0.1791, r_hip_pitch: 0.3345, r_knee: 0.8352, r_ankle_pitch: 0.5516,
    r_ankle_roll: 0.0467}
- beat: 10.5
  pose: {head_pan: -0.051, head_tilt: -0.0493, l_shoulder_pitch: 0.5144, l_shoulder_roll: 0.161, l_elbow: 2.0731, r_shoulder_pitch: 0.519, r_shoulder_roll: -0.0466, r_elbow: 1.8602, l_hip_yaw: -0.0338,
    l_hip_roll: -0.2273, l_hip_pitch: 0.4613, l_knee: 0.5567, l_ankle_pitch: 0.1452, l_ankle_roll: 0.0892, r_hip_yaw: -0.0317, r_hip_roll: -0.1864, r_hip_pitch: 0.3412, r_knee: 0.8466, r_ankle_pitch: 0.5548,
    r_ankle_roll: 0.0483}
- beat: 10.625
  pose: {head_pan: -0.0426, head_tilt: -0.0693, l_shoulder_pitch: 0.6447, l_shoulder_roll: 0.1496, l_elbow: 2.0109, r_shoulder_pitch: 0.6589, r_shoulder_roll: 0.0296, r_elbow: 1.7716, l_hip_yaw: -0.0396,
    l_hip_roll: -0.2309, l_hip_pitch: 0.4566, l_knee: 0.557, l_ankle_pitch: 0.143, l_ankle_roll: 0.0896, r_hip_yaw: -0.0379, r_hip_roll: -0.1903, r_hip_pitch: 0.3369, r_knee: 0.8533, r_ankle_pitch: 0.5586,
    r_ankle_roll: 0.049}
- beat: 10.75
  pose: {head_pan: -0.0389, head_tilt: -0.0803, l_shoulder_pitch: 0.7317, l_shoulder_roll: 0.1675, l_elbow: 1.9356, r_shoulder_pitch: 0.7574, r_shoulder_roll: 0.0391, r_elbow: 1.7141, l_hip_yaw: -0.0436,
    l_hip_roll: -0.225, l_hip_pitch: 0.4531, l_knee: 0.5625, l_ankle_pitch: 0.145, l_ankle_roll: 0.0874, r_hip_yaw: -0.0421, r_hip_roll: -0.184, r_hip_pitch: 0.3271, r_knee: 0.8502, r_ankle_pitch: 0.5584,
    r_ankle_roll: 0.0464}
- beat: 10.875
  pose: {head_pan: -0.0382, head_tilt: -0.0694, l_shoulder_pitch: 0.7608, l_shoulder_roll: 0.2102, l_elbow: 1.8632, r_shoulder_pitch: 0.769, r_shoulder_roll: -0.0191, r_elbow: 1.7171, l_hip_yaw: -0.0549,
    l_hip_roll: -0.2056, l_hip_pitch: 0.4601, l_knee: 0.5705, l_ankle_pitch: 0.146, l_ankle_roll: 0.081, r_hip_yaw: -0.0534, r_hip_roll: -0.1638, r_hip_pitch: 0.3185, r_knee: 0.8352, r_ankle_pitch: 0.5519,
    r_ankle_roll: 0.0392}
- beat: 11
  pose: {head_pan: -0.0363, head_tilt: -0.0429, l_shoulder_pitch: 0.737, l_shoulder_roll: 0.2619, l_elbow: 1.809, r_shoulder_pitch: 0.6972, r_shoulder_roll: -0.1293, r_elbow: 1.7492, l_hip_yaw: -0.077,
    l_hip_roll: -0.1781, l_hip_pitch: 0.4753, l_knee: 0.5801, l_ankle_pitch: 0.1454, l_ankle_roll: 0.0722, r_hip_yaw: -0.0753, r_hip_roll: -0.1354, r_hip_pitch: 0.3103, r_knee: 0.8129, r_ankle_pitch: 0.543,
    r_ankle_roll: 0.0295}
- beat: 11.125
  pose: {head_pan: -0.0301, head_tilt: -0.0118, l_shoulder_pitch: 0.6591, l_shoulder_roll: 0.3158, l_elbow: 1.7849, r_shoulder_pitch: 0.5724, r_shoulder_roll: -0.2622, r_elbow: 1.7686, l_hip_yaw: -0.103,
    l_hip_roll: -0.1478, l_hip_pitch: 0.4934, l_knee: 0.5909, l_ankle_pitch: 0.1454, l_ankle_roll: 0.0627, r_hip_yaw: -0.101, r_hip_roll: -0.1045, r_hip_pitch: 0.3014, r_knee: 0.7876, r_ankle_pitch: 0.5338,
    r_ankle_roll: 0.0194}
- beat: 11.25
  pose: {head_pan: -0.0201, head_tilt: 0.0143, l_shoulder_pitch: 0.5344, l_shoulder_roll: 0.3643, l_elbow: 1.7812, r_shoulder_pitch: 0.4262, r_shoulder_roll: -0.3703, r_elbow: 1.7438, l_hip_yaw: -0.1189,
    l_hip_roll: -0.1179, l_hip_pitch: 0.5104, l_knee: 0.603, l_ankle_pitch: 0.1483, l_ankle_roll: 0.0534, r_hip_yaw: -0.1165, r_hip_roll: -0.0742, r_hip_pitch: 0.2942, r_knee: 0.7619, r_ankle_pitch: 0.5232,
    r_ankle_roll: 0.0096}
- beat: 11.375
  pose: {head_pan: -0.0107, head_tilt: 0.0325, l_shoulder_pitch: 0.3883, l_shoulder_roll: 0.3677, l_elbow: 1.7642, r_shoulder_pitch: 0.2756, r_shoulder_roll: -0.3986, r_elbow: 1.688, l_hip_yaw: -0.1174,
    l_hip_roll: -0.0913, l_hip_pitch: 0.5228, l_knee: 0.6166, l_ankle_pitch: 0.1562, l_ankle_roll: 0.0452, r_hip_yaw: -0.1146, r_hip_roll: -0.0468, r_hip_pitch: 0.2882, r_knee: 0.7375, r_ankle_pitch: 0.5115,
    r_ankle_roll: 0.0006}
- beat: 11.5
  pose: {head_pan: -0.0004, head_tilt: 0.0434, l_shoulder_pitch: 0.2378, l_shoulder_roll: 0.3004, l_elbow: 1.732, r_shoulder_pitch: 0.1246, r_shoulder_roll: -0.3463, r_elbow: 1.6407, l_hip_yaw: -0.1073,
    l_hip_roll: -0.0699, l_hip_pitch: 0.5296, l_knee: 0.6313, l_ankle_pitch: 0.168, l_ankle_roll: 0.0387, r_hip_yaw: -0.1043, r_hip_roll: -0.0246, r_hip_pitch: 0.2805, r_knee: 0.7161, r_ankle_pitch: 0.5018,
    r_ankle_roll: -0.0066}
- beat: 11.625
  pose: {head_pan: 0.0136, head_tilt: 0.0464, l_shoulder_pitch: 0.0868, l_shoulder_roll: 0.1897, l_elbow: 1.7112, r_shoulder_pitch: -0.0264, r_shoulder_roll: -0.2577, r_elbow: 1.6173, l_hip_yaw: -0.0979,
    l_hip_roll: -0.0557, l_hip_pitch: 0.5312, l_knee: 0.6453, l_ankle_pitch: 0.1816, l_ankle_roll: 0.0348, r_hip_yaw: -0.0948, r_hip_roll: -0.0099, r_hip_pitch: 0.2697, r_knee: 0.6992, r_ankle_pitch: 0.4968,
    r_ankle_roll: -0.0112}
- beat: 11.75
  pose: {head_pan: 0.0277, head_tilt: 0.0424, l_shoulder_pitch: -0.0636, l_shoulder_roll: 0.0982, l_elbow: 1.7209, r_shoulder_pitch: -0.1754, r_shoulder_roll: -0.1955, r_elbow: 1.6081, l_hip_yaw: -0.0881,
    l_hip_roll: -0.0484, l_hip_pitch: 0.5279, l_knee: 0.6577, l_ankle_pitch: 0.1963, l_ankle_roll: 0.0332, r_hip_yaw: -0.085, r_hip_roll: -0.0022, r_hip_pitch: 0.2575, r_knee: 0.6871, r_ankle_pitch: 0.496,
    r_ankle_roll: -0.0131}
- beat: 11.875
  pose: {head_pan: 0.0298, head_tilt: 0.0349, l_shoulder_pitch: -0.2044, l_shoulder_roll: 0.0776, l_elbow: 1.7567, r_shoulder_pitch: -0.3057, r_shoulder_roll: -0.1891, r_elbow: 1.5995, l_hip_yaw: -0.0683,
    l_hip_roll: -0.0394, l_hip_pitch: 0.5234, l_knee: 0.6724, l_ankle_pitch: 0.2139, l_ankle_roll: 0.0308, r_hip_yaw: -0.0653, r_hip_roll: 0.0073, r_hip_pitch: 0.2463, r_knee: 0.6746, r_ankle_pitch: 0.4931,
    r_ankle_roll: -0.016}
- beat: 12
  pose: {head_pan: 0.0168, head_tilt: 0.0225, l_shoulder_pitch: -0.2986, l_shoulder_roll: 0.1359, l_elbow: 1.805, r_shoulder_pitch: -0.371, r_shoulder_roll: -0.2111, r_elbow: 1.6016, l_hip_yaw: -0.0398,
    l_hip_roll: -0.0201, l_hip_pitch: 0.522, l_knee: 0.6931, l_ankle_pitch: 0.2335, l_ankle_roll: 0.0241, r_hip_yaw: -0.0368, r_hip_roll: 0.0271, r_hip_pitch: 0.2363, r_knee: 0.6583, r_ankle_pitch: 0.4844,
    r_ankle_roll: -0.0231}
- beat: 12.125
  pose: {head_pan: -0.0006, head_tilt: 0.002, l_shoulder_pitch: -0.2953, l_shoulder_roll: 0.2424, l_elbow: 1.8592, r_shoulder_pitch: -0.3324, r_shoulder_roll: -0.2456, r_elbow: 1.6443, l_hip_yaw: -0.0113,
    l_hip_roll: 0.0064, l_hip_pitch: 0.5235, l_knee: 0.7163, l_ankle_pitch: 0.2504, l_ankle_roll: 0.0143, r_hip_yaw: -0.0085, r_hip_roll: 0.0537, r_hip_pitch: 0.2278, r_knee: 0.6422, r_ankle_pitch: 0.4721,
    r_ankle_roll: -0.0331}
- beat: 12.25
  pose: {head_pan: -0.0115, head_tilt: -0.0256, l_shoulder_pitch: -0.1919, l_shoulder_roll: 0.329, l_elbow: 1.915, r_shoulder_pitch: -0.2109, r_shoulder_roll: -0.3007, r_elbow: 1.7395, l_hip_yaw: 0.012,
    l_hip_roll: 0.0301, l_hip_pitch: 0.524, l_knee: 0.7363, l_ankle_pitch: 0.2621, l_ankle_roll: 0.0058, r_hip_yaw: 0.0143, r_hip_roll: 0.0772, r_hip_pitch: 0.2208, r_knee: 0.6316, r_ankle_pitch: 0.4608,
    r_ankle_roll: -0.0414}
- beat: 12.375
  pose: {head_pan: -0.0157, head_tilt: -0.0599, l_shoulder_pitch: -0.0489, l_shoulder_roll: 0.3431, l_elbow: 1.9408, r_shoulder_pitch: -0.0639, r_shoulder_roll: -0.3531, r_elbow: 1.8323, l_hip_yaw: 0.0335,
    l_hip_roll: 0.0455, l_hip_pitch: 0.5155, l_knee: 0.7531, l_ankle_pitch: 0.2741, l_ankle_roll: 0.0008, r_hip_yaw: 0.0352, r_hip_roll: 0.0923, r_hip_pitch: 0.2093, r_knee: 0.6276, r_ankle_pitch: 0.4549,
    r_ankle_roll: -0.0459}
- beat: 12.5
  pose: {head_pan: -0.017, head_tilt: -0.1058, l_shoulder_pitch: 0.1015, l_shoulder_roll: 0.3008, l_elbow: 1.9103, r_shoulder_pitch: 0.0869, r_shoulder_roll: -0.3658, r_elbow: 1.8671, l_hip_yaw: 0.0568,
    l_hip_roll: 0.0524, l_hip_pitch: 0.4912, l_knee: 0.7685, l_ankle_pitch: 0.2909, l_ankle_roll: -0.0009, r_hip_yaw: 0.0575, r_hip_roll: 0.0987, r_hip_pitch: 0.1873, r_knee: 0.6307, r_ankle_pitch: 0.4572,
    r_ankle_roll: -0.0472}
- beat: 12.625
  pose: {head_pan: -0.0187, head_tilt: -0.1624, l_shoulder_pitch: 0.2525, l_shoulder_roll: 0.2428, l_elbow: 1.8347, r_shoulder_pitch: 0.238, r_shoulder_roll: -0.3385, r_elbow: 1.8385, l_hip_yaw: 0.0825,
    l_hip_roll: 0.0567, l_hip_pitch: 0.4559, l_knee: 0.7843, l_ankle_pitch: 0.3122, l_ankle_roll: -0.0019, r_hip_yaw: 0.0818, r_hip_roll: 0.1023, r_hip_pitch: 0.1571, r_knee: 0.6378, r_ankle_pitch: 0.4645,
    r_ankle_roll: -0.0475}
- beat: 12.75
  pose: {head_pan: -0.0244, head_tilt: -0.2155, l_shoulder_pitch: 0.4036, l_shoulder_roll: 0.1972, l_elbow: 1.7473, r_shoulder_pitch: 0.3891, r_shoulder_roll: -0.3112, r_elbow: 1.7855, l_hip_yaw: 0.1056,
    l_hip_roll: 0.0697, l_hip_pitch: 0.4266, l_knee: 0.8037, l_ankle_pitch: 0.3339, l_ankle_roll: -0.006, r_hip_yaw: 0.1037, r_hip_roll: 0.1142, r_hip_pitch: 0.1283, r_knee: 0.6408, r_ankle_pitch: 0.469,
    r_ankle_roll: -0.0505}
- beat: 12.875
  pose: {head_pan: -0.0313, head_tilt: -0.2501, l_shoulder_pitch: 0.5547, l_shoulder_roll: 0.172, l_elbow: 1.6842, r_shoulder_pitch: 0.5401, r_shoulder_roll: -0.3251, r_elbow: 1.7534, l_hip_yaw: 0.1145,
    l_hip_roll: 0.0898, l_hip_pitch: 0.4153, l_knee: 0.8243, l_ankle_pitch: 0.3495, l_ankle_roll: -0.0124, r_hip_yaw: 0.1119, r_hip_roll: 0.1334, r_hip_pitch: 0.1085, r_knee: 0.6368, r_ankle_pitch: 0.4685,
    r_ankle_roll: -0.0561}
- beat: 13
  pose: {head_pan: -0.0336, head_tilt: -0.2656, l_shoulder_pitch: 0.7057, l_shoulder_roll: 0.1788, l_elbow: 1.6659, r_shoulder_pitch: 0.6912, r_shoulder_roll: -0.3841, r_elbow: 1.7547, l_hip_yaw: 0.1039,
    l_hip_roll: 0.1042, l_hip_pitch: 0.4197, l_knee: 0.8375, l_ankle_pitch: 0.3536, l_ankle_roll: -0.017, r_hip_yaw: 0.101, r_hip_roll: 0.1477, r_hip_pitch: 0.0999, r_knee: 0.6311, r_ankle_pitch: 0.4666,
    r_ankle_roll: -0.0606}
- beat: 13.125
  pose: {head_pan: -0.0304, head_tilt: -0.2702, l_shoulder_pitch: 0.8568, l_shoulder_roll: 0.2328, l_elbow: 1.6869, r_shoulder_pitch: 0.8423, r_shoulder_roll: -0.4786, r_elbow: 1.7856, l_hip_yaw: 0.0799,
    l_hip_roll: 0.1066, l_hip_pitch: 0.4349, l_knee: 0.8378, l_ankle_pitch: 0.3451, l_ankle_roll: -0.0179, r_hip_yaw: 0.0773, r_hip_roll: 0.1508, r_hip_pitch: 0.1042, r_knee: 0.6272, r_ankle_pitch: 0.4649,
    r_ankle_roll: -0.0622}
- beat: 13.25
  pose: {head_pan: -0.0251, head_tilt: -0.2703, l_shoulder_pitch: 1.0079, l_shoulder_roll: 0.3388, l_elbow: 1.7196, r_shoulder_pitch: 0.9933, r_shoulder_roll: -0.6013, r_elbow: 1.8256, l_hip_yaw: 0.0527,
    l_hip_roll: 0.1005, l_hip_pitch: 0.4593, l_knee: 0.8254, l_ankle_pitch: 0.3259, l_ankle_roll: -0.0165, r_hip_yaw: 0.0509, r_hip_roll: 0.1455, r_hip_pitch: 0.1232, r_knee: 0.6248, r_ankle_pitch: 0.4611,
    r_ankle_roll: -0.0616}
- beat: 13.375
  pose: {head_pan: -0.0206, head_tilt: -0.2694, l_shoulder_pitch: 1.159, l_shoulder_roll: 0.4707, l_elbow: 1.7205, r_shoulder_pitch: 1.1444, r_shoulder_roll: -0.7348, r_elbow: 1.8217, l_hip_yaw: 0.0273,
    l_hip_roll: 0.0918, l_hip_pitch: 0.4893, l_knee: 0.805, l_ankle_pitch: 0.3003, l_ankle_roll: -0.0144, r_hip_yaw: 0.0266, r_hip_roll: 0.1375, r_hip_pitch: 0.1527, r_knee: 0.623, r_ankle_pitch: 0.4548,
    r_ankle_roll: -0.0601}
- beat: 13.5
  pose: {head_pan: -0.0183, head_tilt: -0.272, l_shoulder_pitch: 1.31, l_shoulder_roll: 0.5881, l_elbow: 1.6593, r_shoulder_pitch: 1.2955, r_shoulder_roll: -0.8437, r_elbow: 1.743, l_hip_yaw: 0.0047, l_hip_roll: 0.0837,
    l_hip_pitch: 0.5189, l_knee: 0.7823, l_ankle_pitch: 0.2736, l_ankle_roll: -0.0123, r_hip_yaw: 0.0052, r_hip_roll: 0.1297, r_hip_pitch: 0.1847, r_knee: 0.6223, r_ankle_pitch: 0.4479, r_ankle_roll: -0.0583}
- beat: 13.625
  pose: {head_pan: -0.0181, head_tilt: -0.2797, l_shoulder_pitch: 1.4611, l_shoulder_roll: 0.6477, l_elbow: 1.5414, r_shoulder_pitch: 1.4465, r_shoulder_roll: -0.888, r_elbow: 1.6108, l_hip_yaw: -0.014,
    l_hip_roll: 0.0767, l_hip_pitch: 0.5444, l_knee: 0.7599, l_ankle_pitch: 0.2481, l_ankle_roll: -0.0103, r_hip_yaw: -0.0125, r_hip_roll: 0.1229, r_hip_pitch: 0.215, r_knee: 0.6234, r_ankle_pitch: 0.4413,
    r_ankle_roll: -0.0565}
- beat: 13.75
  pose: {head_pan: -0.0189, head_tilt: -0.2895, l_shoulder_pitch: 1.6122, l_shoulder_roll: 0.6245, l_elbow: 1.3964, r_shoulder_pitch: 1.5976, r_shoulder_roll: -0.8567, r_elbow: 1.4617, l_hip_yaw: -0.0286,
    l_hip_roll: 0.0704, l_hip_pitch: 0.5671, l_knee: 0.7368, l_ankle_pitch: 0.2225, l_ankle_roll: -0.0082, r_hip_yaw: -0.0262, r_hip_roll: 0.1166, r_hip_pitch: 0.2455, r_knee: 0.6267, r_ankle_pitch: 0.4343,
    r_ankle_roll: -0.0545}
- beat: 13.875
  pose: {head_pan: -0.0202, head_tilt: -0.2981, l_shoulder_pitch: 1.7631, l_shoulder_roll: 0.5503, l_elbow: 1.246, r_shoulder_pitch: 1.7485, r_shoulder_roll: -0.7983, r_elbow: 1.3108, l_hip_yaw: -0.0406,
    l_hip_roll: 0.0662, l_hip_pitch: 0.5896, l_knee: 0.7146, l_ankle_pitch: 0.1975, l_ankle_roll: -0.0065, r_hip_yaw: -0.0373, r_hip_roll: 0.1123, r_hip_pitch: 0.2763, r_knee: 0.6299, r_ankle_pitch: 0.4264,
    r_ankle_roll: -0.0527}
- beat: 14
  pose: {head_pan: -0.0212, head_tilt: -0.3044, l_shoulder_pitch: 1.9125, l_shoulder_roll: 0.4764, l_elbow: 1.096, r_shoulder_pitch: 1.8964, r_shoulder_roll: -0.7589, r_elbow: 1.1601, l_hip_yaw: -0.0516,
    l_hip_roll: 0.0662, l_hip_pitch: 0.6107, l_knee: 0.6973, l_ankle_pitch: 0.1769, l_ankle_roll: -0.006, r_hip_yaw: -0.0474, r_hip_roll: 0.112, r_hip_pitch: 0.3026, r_knee: 0.6308, r_ankle_pitch: 0.4189,
    r_ankle_roll: -0.052}
- beat: 14.125
  pose: {head_pan: -0.0207, head_tilt: -0.3056, l_shoulder_pitch: 2.0496, l_shoulder_roll: 0.449, l_elbow: 0.9545, r_shoulder_pitch: 2.0279, r_shoulder_roll: -0.757, r_elbow: 1.0137, l_hip_yaw: -0.063,
    l_hip_roll: 0.069, l_hip_pitch: 0.6272, l_knee: 0.6864, l_ankle_pitch: 0.1631, l_ankle_roll: -0.0068, r_hip_yaw: -0.0583, r_hip_roll: 0.1144, r_hip_pitch: 0.3198, r_knee: 0.6298, r_ankle_pitch: 0.4143,
    r_ankle_roll: -0.0524}
- beat: 14.25
  pose: {head_pan: -0.0172, head_tilt: -0.2975, l_shoulder_pitch: 2.1303, l_shoulder_roll: 0.4861, l_elbow: 0.8607, r_shoulder_pitch: 2.102, r_shoulder_roll: -0.787, r_elbow: 0.9009, l_hip_yaw: -0.0748,
    l_hip_roll: 0.0689, l_hip_pitch: 0.6357, l_knee: 0.6781, l_ankle_pitch: 0.1543, l_ankle_roll: -0.007, r_hip_yaw: -0.0697, r_hip_roll: 0.114, r_hip_pitch: 0.3289, r_knee: 0.631, r_ankle_pitch: 0.4145,
    r_ankle_roll: -0.0524}
- beat: 14.375
  pose: {head_pan: -0.0115, head_tilt: -0.2814, l_shoulder_pitch: 2.1109, l_shoulder_roll: 0.556, l_elbow: 0.8666, r_shoulder_pitch: 2.0869, r_shoulder_roll: -0.8248, r_elbow: 0.8804, l_hip_yaw: -0.0831,
    l_hip_roll: 0.0634, l_hip_pitch: 0.6377, l_knee: 0.6691, l_ankle_pitch: 0.1476, l_ankle_roll: -0.0055, r_hip_yaw: -0.0778, r_hip_roll: 0.1084, r_hip_pitch: 0.3352, r_knee: 0.6357, r_ankle_pitch: 0.4172,
    r_ankle_roll: -0.0509}
- beat: 14.5
  pose: {head_pan: -0.0064, head_tilt: -0.2632, l_shoulder_pitch: 2.0112, l_shoulder_roll: 0.6046, l_elbow: 0.9657, r_shoulder_pitch: 1.9937, r_shoulder_roll: -0.833, r_elbow: 0.9635, l_hip_yaw: -0.0848,
    l_hip_roll: 0.0563, l_hip_pitch: 0.6375, l_knee: 0.6604, l_ankle_pitch: 0.1415, l_ankle_roll: -0.0036, r_hip_yaw: -0.0794, r_hip_roll: 0.1015, r_hip_pitch: 0.342, r_knee: 0.6416, r_ankle_pitch: 0.4187,
    r_ankle_roll: -0.0491}
- beat: 14.625
  pose: {head_pan: -0.0041, head_tilt: -0.2504, l_shoulder_pitch: 1.8916, l_shoulder_roll: 0.5847, l_elbow: 1.1078, r_shoulder_pitch: 1.8677, r_shoulder_roll: -0.7777, r_elbow: 1.1018, l_hip_yaw: -0.0804,
    l_hip_roll: 0.0501, l_hip_pitch: 0.6393, l_knee: 0.6512, l_ankle_pitch: 0.1339, l_ankle_roll: -0.0018, r_hip_yaw: -0.0748, r_hip_roll: 0.0955, r_hip_pitch: 0.3533, r_knee: 0.6475, r_ankle_pitch: 0.4166,
    r_ankle_roll: -0.0476}
- beat: 14.75
  pose: {head_pan: -0.005, head_tilt: -0.2479, l_shoulder_pitch: 1.813, l_shoulder_roll: 0.4993, l_elbow: 1.2583, r_shoulder_pitch: 1.7741, r_shoulder_roll: -0.6649, r_elbow: 1.2516, l_hip_yaw: -0.0709,
    l_hip_roll: 0.043, l_hip_pitch: 0.6457, l_knee: 0.6382, l_ankle_pitch: 0.1224, l_ankle_roll: 0.0006, r_hip_yaw: -0.0649, r_hip_roll: 0.0887, r_hip_pitch: 0.3732, r_knee: 0.6539, r_ankle_pitch: 0.411,
    r_ankle_roll: -0.0455}
- beat: 14.875
  pose: {head_pan: -0.0081, head_tilt: -0.2533, l_shoulder_pitch: 1.7888, l_shoulder_roll: 0.406, l_elbow: 1.4078, r_shoulder_pitch: 1.7546, r_shoulder_roll: -0.5486, r_elbow: 1.3958, l_hip_yaw: -0.0583,
    l_hip_roll: 0.0359, l_hip_pitch: 0.6573, l_knee: 0.6228, l_ankle_pitch: 0.1091, l_ankle_roll: 0.0031, r_hip_yaw: -0.0516, r_hip_roll: 0.0819, r_hip_pitch: 0.4, r_knee: 0.6588, r_ankle_pitch: 0.4029,
    r_ankle_roll: -0.0433}
- beat: 15
  pose: {head_pan: -0.0125, head_tilt: -0.2626, l_shoulder_pitch: 1.8025, l_shoulder_roll: 0.339, l_elbow: 1.545, r_shoulder_pitch: 1.8026, r_shoulder_roll: -0.463, r_elbow: 1.5082, l_hip_yaw: -0.0454,
    l_hip_roll: 0.0308, l_hip_pitch: 0.6724, l_knee: 0.6083, l_ankle_pitch: 0.0966, l_ankle_roll: 0.0051, r_hip_yaw: -0.0379, r_hip_roll: 0.0769, r_hip_pitch: 0.4284, r_knee: 0.6608, r_ankle_pitch: 0.3935,
    r_ankle_roll: -0.0417}
- beat: 15.125
  pose: {head_pan: -0.0172, head_tilt: -0.2714, l_shoulder_pitch: 1.8304, l_shoulder_roll: 0.3074, l_elbow: 1.6366, r_shoulder_pitch: 1.8778, r_shoulder_roll: -0.4177, r_elbow: 1.5507, l_hip_yaw: -0.0346,
    l_hip_roll: 0.0276, l_hip_pitch: 0.6871, l_knee: 0.5965, l_ankle_pitch: 0.086, l_ankle_roll: 0.0064, r_hip_yaw: -0.0263, r_hip_roll: 0.0738, r_hip_pitch: 0.4533, r_knee: 0.661, r_ankle_pitch: 0.3847,
    r_ankle_roll: -0.0406}
- beat: 15.25
  pose: {head_pan: -0.0199, head_tilt: -0.276, l_shoulder_pitch: 1.8449, l_shoulder_roll: 0.3123, l_elbow: 1.6397, r_shoulder_pitch: 1.9207, r_shoulder_roll: -0.4193, r_elbow: 1.5366, l_hip_yaw: -0.0251,
    l_hip_roll: 0.0235, l_hip_pitch: 0.6953, l_knee: 0.589, l_ankle_pitch: 0.0797, l_ankle_roll: 0.008, r_hip_yaw: -0.0164, r_hip_roll: 0.0697, r_hip_pitch: 0.4694, r_knee: 0.6619, r_ankle_pitch: 0.379,
    r_ankle_roll: -0.039}
- beat: 15.375
  pose: {head_pan: -0.0202, head_tilt: -0.2747, l_shoulder_pitch: 1.8224, l_shoulder_roll: 0.3562, l_elbow: 1.6008, r_shoulder_pitch: 1.904, r_shoulder_roll: -0.4722, r_elbow: 1.5428, l_hip_yaw: -0.016,
    l_hip_roll: 0.0172, l_hip_pitch: 0.6912, l_knee: 0.5886, l_ankle_pitch: 0.0822, l_ankle_roll: 0.0105, r_hip_yaw: -0.0073, r_hip_roll: 0.0636, r_hip_pitch: 0.4699, r_knee: 0.6637, r_ankle_pitch: 0.3789,
    r_ankle_roll: -0.0367}
- beat: 15.5
  pose: {head_pan: -0.0186, head_tilt: -0.2644, l_shoulder_pitch: 1.7471, l_shoulder_roll: 0.4469, l_elbow: 1.6035, r_shoulder_pitch: 1.8309, r_shoulder_roll: -0.5697, r_elbow: 1.6034, l_hip_yaw: -0.0059,
    l_hip_roll: 0.0078, l_hip_pitch: 0.675, l_knee: 0.5946, l_ankle_pitch: 0.0939, l_ankle_roll: 0.0139, r_hip_yaw: 0.0023, r_hip_roll: 0.0544, r_hip_pitch: 0.4559, r_knee: 0.6665, r_ankle_pitch: 0.385,
    r_ankle_roll: -0.0334}
- beat: 15.625
  pose: {head_pan: -0.0158, head_tilt: -0.2453, l_shoulder_pitch: 1.6238, l_shoulder_roll: 0.5729, l_elbow: 1.6862, r_shoulder_pitch: 1.7131, r_shoulder_roll: -0.6905, r_elbow: 1.7166, l_hip_yaw: 0.0076,
    l_hip_roll: -0.0061, l_hip_pitch: 0.6506, l_knee: 0.6026, l_ankle_pitch: 0.111, l_ankle_roll: 0.0188, r_hip_yaw: 0.0151, r_hip_roll: 0.0407, r_hip_pitch: 0.4352, r_knee: 0.6712, r_ankle_pitch: 0.3952,
    r_ankle_roll: -0.0286}
- beat: 15.75
  pose: {head_pan: -0.0134, head_tilt: -0.2239, l_shoulder_pitch: 1.4777, l_shoulder_roll: 0.6825, l_elbow: 1.807, r_shoulder_pitch: 1.57, r_shoulder_roll: -0.7943, r_elbow: 1.8531, l_hip_yaw: 0.0272, l_hip_roll: -0.0238,
    l_hip_pitch: 0.6237, l_knee: 0.6087, l_ankle_pitch: 0.1289, l_ankle_roll: 0.0249, r_hip_yaw: 0.034, r_hip_roll: 0.0229, r_hip_pitch: 0.4162, r_knee: 0.6781, r_ankle_pitch: 0.4058, r_ankle_roll: -0.0223}
- beat: 15.875
  pose: {head_pan: -0.0132, head_tilt: -0.2085, l_shoulder_pitch: 1.3322, l_shoulder_roll: 0.7113, l_elbow: 1.8879, r_shoulder_pitch: 1.425, r_shoulder_roll: -0.8413, r_elbow: 1.9652, l_hip_yaw: 0.0518,
    l_hip_roll: -0.0431, l_hip_pitch: 0.6011, l_knee: 0.6103, l_ankle_pitch: 0.1416, l_ankle_roll: 0.0318, r_hip_yaw: 0.058, r_hip_roll: 0.0032, r_hip_pitch: 0.4065, r_knee: 0.6871, r_ankle_pitch: 0.4128,
    r_ankle_roll: -0.0149}
- beat: 16
  pose: {head_pan: -0.0152, head_tilt: -0.2019, l_shoulder_pitch: 1.2085, l_shoulder_roll: 0.6603, l_elbow: 1.8947, r_shoulder_pitch: 1.3014, r_shoulder_roll: -0.8269, r_elbow: 2.018, l_hip_yaw: 0.0747,
    l_hip_roll: -0.0598, l_hip_pitch: 0.5864, l_knee: 0.6078, l_ankle_pitch: 0.1473, l_ankle_roll: 0.038, r_hip_yaw: 0.0805, r_hip_roll: -0.014, r_hip_pitch: 0.4062, r_knee: 0.6961, r_ankle_pitch: 0.4155,
    r_ankle_roll: -0.0081}
