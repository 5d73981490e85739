# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_061_064
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 61-64
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0079, head_tilt: -0.139, l_shoulder_pitch: 0.0613, l_shoulder_roll: 0.103, l_elbow: 0.3335, r_shoulder_pitch: -0.2746, r_shoulder_roll: -0.3887, r_elbow: 1.1198, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0561, l_knee: 0.6532, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0521, r_hip_yaw: -0.0018, r_hip_roll: -0.0853, r_hip_pitch: 0.432, r_knee: 0.7779, r_ankle_pitch: 0.3004,
    r_ankle_roll: 0.076}
- beat: 0.125
  pose: {head_pan: 0.0064, head_tilt: -0.1423, l_shoulder_pitch: 0.0408, l_shoulder_roll: 0.1251, l_elbow: 0.2764, r_shoulder_pitch: -0.2734, r_shoulder_roll: -0.3747, r_elbow: 1.1019, l_hip_yaw: -0.0092,
    l_hip_roll: 0.0434, l_hip_pitch: 0.0528, l_knee: 0.6521, l_ankle_pitch: 0.5527, l_ankle_roll: -0.053, r_hip_yaw: -0.0032, r_hip_roll: -0.0846, r_hip_pitch: 0.43, r_knee: 0.7804, r_ankle_pitch: 0.3038,
    r_ankle_roll: 0.075}
- beat: 0.25
  pose: {head_pan: 0.005, head_tilt: -0.1464, l_shoulder_pitch: 0.0098, l_shoulder_roll: 0.1454, l_elbow: 0.2549, r_shoulder_pitch: -0.2764, r_shoulder_roll: -0.3651, r_elbow: 1.0912, l_hip_yaw: -0.0112,
    l_hip_roll: 0.0439, l_hip_pitch: 0.0496, l_knee: 0.6511, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0538, r_hip_yaw: -0.0051, r_hip_roll: -0.084, r_hip_pitch: 0.4278, r_knee: 0.7829, r_ankle_pitch: 0.3073,
    r_ankle_roll: 0.0743}
- beat: 0.375
  pose: {head_pan: 0.0036, head_tilt: -0.1518, l_shoulder_pitch: -0.0332, l_shoulder_roll: 0.161, l_elbow: 0.2694, r_shoulder_pitch: -0.2822, r_shoulder_roll: -0.3588, r_elbow: 1.0848, l_hip_yaw: -0.0142,
    l_hip_roll: 0.0441, l_hip_pitch: 0.0465, l_knee: 0.6501, l_ankle_pitch: 0.5547, l_ankle_roll: -0.0543, r_hip_yaw: -0.0079, r_hip_roll: -0.0839, r_hip_pitch: 0.4253, r_knee: 0.7853, r_ankle_pitch: 0.311,
    r_ankle_roll: 0.0738}
- beat: 0.5
  pose: {head_pan: 0.0022, head_tilt: -0.1581, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.1717, l_elbow: 0.3064, r_shoulder_pitch: -0.2894, r_shoulder_roll: -0.355, r_elbow: 1.0801, l_hip_yaw: -0.0176,
    l_hip_roll: 0.0438, l_hip_pitch: 0.0435, l_knee: 0.6491, l_ankle_pitch: 0.5556, l_ankle_roll: -0.0545, r_hip_yaw: -0.0112, r_hip_roll: -0.0843, r_hip_pitch: 0.4227, r_knee: 0.7877, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0738}
- beat: 0.625
  pose: {head_pan: 0.001, head_tilt: -0.1643, l_shoulder_pitch: -0.1389, l_shoulder_roll: 0.1784, l_elbow: 0.3447, r_shoulder_pitch: -0.2969, r_shoulder_roll: -0.3542, r_elbow: 1.0744, l_hip_yaw: -0.0205,
    l_hip_roll: 0.0429, l_hip_pitch: 0.0409, l_knee: 0.648, l_ankle_pitch: 0.5564, l_ankle_roll: -0.0543, r_hip_yaw: -0.014, r_hip_roll: -0.0851, r_hip_pitch: 0.4207, r_knee: 0.7899, r_ankle_pitch: 0.3184,
    r_ankle_roll: 0.074}
- beat: 0.75
  pose: {head_pan: 0.0001, head_tilt: -0.1695, l_shoulder_pitch: -0.183, l_shoulder_roll: 0.1825, l_elbow: 0.3744, r_shoulder_pitch: -0.3047, r_shoulder_roll: -0.3563, r_elbow: 1.0672, l_hip_yaw: -0.0224,
    l_hip_roll: 0.0417, l_hip_pitch: 0.0387, l_knee: 0.6469, l_ankle_pitch: 0.557, l_ankle_roll: -0.0539, r_hip_yaw: -0.0159, r_hip_roll: -0.0864, r_hip_pitch: 0.4194, r_knee: 0.792, r_ankle_pitch: 0.3213,
    r_ankle_roll: 0.0744}
- beat: 0.875
  pose: {head_pan: -0.0006, head_tilt: -0.1743, l_shoulder_pitch: -0.2148, l_shoulder_roll: 0.1842, l_elbow: 0.399, r_shoulder_pitch: -0.3147, r_shoulder_roll: -0.3608, r_elbow: 1.0615, l_hip_yaw: -0.0244,
    l_hip_roll: 0.0403, l_hip_pitch: 0.0371, l_knee: 0.6459, l_ankle_pitch: 0.5574, l_ankle_roll: -0.0533, r_hip_yaw: -0.0178, r_hip_roll: -0.0879, r_hip_pitch: 0.4184, r_knee: 0.7937, r_ankle_pitch: 0.3237,
    r_ankle_roll: 0.0751}
- beat: 1
  pose: {head_pan: -0.0011, head_tilt: -0.1795, l_shoulder_pitch: -0.2347, l_shoulder_roll: 0.1841, l_elbow: 0.4186, r_shoulder_pitch: -0.3291, r_shoulder_roll: -0.3671, r_elbow: 1.0615, l_hip_yaw: -0.0273,
    l_hip_roll: 0.0386, l_hip_pitch: 0.0358, l_knee: 0.6453, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0525, r_hip_yaw: -0.0207, r_hip_roll: -0.0896, r_hip_pitch: 0.417, r_knee: 0.7951, r_ankle_pitch: 0.326,
    r_ankle_roll: 0.0758}
- beat: 1.125
  pose: {head_pan: -0.0015, head_tilt: -0.1851, l_shoulder_pitch: -0.2428, l_shoulder_roll: 0.183, l_elbow: 0.4276, r_shoulder_pitch: -0.3479, r_shoulder_roll: -0.3749, r_elbow: 1.0702, l_hip_yaw: -0.0312,
    l_hip_roll: 0.0368, l_hip_pitch: 0.0348, l_knee: 0.6449, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0517, r_hip_yaw: -0.0245, r_hip_roll: -0.0915, r_hip_pitch: 0.4153, r_knee: 0.7964, r_ankle_pitch: 0.3282,
    r_ankle_roll: 0.0767}
- beat: 1.25
  pose: {head_pan: -0.0018, head_tilt: -0.1902, l_shoulder_pitch: -0.2418, l_shoulder_roll: 0.1813, l_elbow: 0.4272, r_shoulder_pitch: -0.3683, r_shoulder_roll: -0.3838, r_elbow: 1.086, l_hip_yaw: -0.0349,
    l_hip_roll: 0.035, l_hip_pitch: 0.0345, l_knee: 0.6446, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0509, r_hip_yaw: -0.028, r_hip_roll: -0.0933, r_hip_pitch: 0.4142, r_knee: 0.7972, r_ankle_pitch: 0.3298,
    r_ankle_roll: 0.0776}
- beat: 1.375
  pose: {head_pan: -0.002, head_tilt: -0.1937, l_shoulder_pitch: -0.2363, l_shoulder_roll: 0.1788, l_elbow: 0.4257, r_shoulder_pitch: -0.3874, r_shoulder_roll: -0.3932, r_elbow: 1.106, l_hip_yaw: -0.0376,
    l_hip_roll: 0.0335, l_hip_pitch: 0.0352, l_knee: 0.6444, l_ankle_pitch: 0.5565, l_ankle_roll: -0.0502, r_hip_yaw: -0.0308, r_hip_roll: -0.0949, r_hip_pitch: 0.4141, r_knee: 0.7973, r_ankle_pitch: 0.3304,
    r_ankle_roll: 0.0783}
- beat: 1.5
  pose: {head_pan: -0.0022, head_tilt: -0.1957, l_shoulder_pitch: -0.2304, l_shoulder_roll: 0.1753, l_elbow: 0.431, r_shoulder_pitch: -0.4051, r_shoulder_roll: -0.4027, r_elbow: 1.1279, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0322, l_hip_pitch: 0.0371, l_knee: 0.6443, l_ankle_pitch: 0.5556, l_ankle_roll: -0.0496, r_hip_yaw: -0.033, r_hip_roll: -0.0961, r_hip_pitch: 0.4149, r_knee: 0.7967, r_ankle_pitch: 0.33,
    r_ankle_roll: 0.079}
- beat: 1.625
  pose: {head_pan: -0.0023, head_tilt: -0.1965, l_shoulder_pitch: -0.2278, l_shoulder_roll: 0.1699, l_elbow: 0.4504, r_shoulder_pitch: -0.4228, r_shoulder_roll: -0.4124, r_elbow: 1.1523, l_hip_yaw: -0.0415,
    l_hip_roll: 0.031, l_hip_pitch: 0.0399, l_knee: 0.6442, l_ankle_pitch: 0.5543, l_ankle_roll: -0.0489, r_hip_yaw: -0.035, r_hip_roll: -0.0974, r_hip_pitch: 0.4165, r_knee: 0.7956, r_ankle_pitch: 0.329,
    r_ankle_roll: 0.0796}
- beat: 1.75
  pose: {head_pan: -0.0022, head_tilt: -0.1967, l_shoulder_pitch: -0.2316, l_shoulder_roll: 0.1618, l_elbow: 0.4855, r_shoulder_pitch: -0.4419, r_shoulder_roll: -0.4224, r_elbow: 1.1812, l_hip_yaw: -0.0431,
    l_hip_roll: 0.0294, l_hip_pitch: 0.0428, l_knee: 0.6439, l_ankle_pitch: 0.553, l_ankle_roll: -0.0481, r_hip_yaw: -0.0369, r_hip_roll: -0.099, r_hip_pitch: 0.4184, r_knee: 0.7946, r_ankle_pitch: 0.3279,
    r_ankle_roll: 0.0805}
- beat: 1.875
  pose: {head_pan: -0.0017, head_tilt: -0.1969, l_shoulder_pitch: -0.2413, l_shoulder_roll: 0.1514, l_elbow: 0.5275, r_shoulder_pitch: -0.4605, r_shoulder_roll: -0.4319, r_elbow: 1.2129, l_hip_yaw: -0.0439,
    l_hip_roll: 0.0273, l_hip_pitch: 0.045, l_knee: 0.6432, l_ankle_pitch: 0.5518, l_ankle_roll: -0.047, r_hip_yaw: -0.0379, r_hip_roll: -0.1011, r_hip_pitch: 0.4203, r_knee: 0.7942, r_ankle_pitch: 0.3273,
    r_ankle_roll: 0.0815}
- beat: 2
  pose: {head_pan: -0.0007, head_tilt: -0.197, l_shoulder_pitch: -0.2469, l_shoulder_roll: 0.1415, l_elbow: 0.5557, r_shoulder_pitch: -0.4748, r_shoulder_roll: -0.4401, r_elbow: 1.2432, l_hip_yaw: -0.0433,
    l_hip_roll: 0.0254, l_hip_pitch: 0.0466, l_knee: 0.6426, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0461, r_hip_yaw: -0.0375, r_hip_roll: -0.103, r_hip_pitch: 0.4223, r_knee: 0.7941, r_ankle_pitch: 0.3265,
    r_ankle_roll: 0.0825}
- beat: 2.125
  pose: {head_pan: 0.0004, head_tilt: -0.1968, l_shoulder_pitch: -0.2269, l_shoulder_roll: 0.1382, l_elbow: 0.5433, r_shoulder_pitch: -0.4802, r_shoulder_roll: -0.4472, r_elbow: 1.2675, l_hip_yaw: -0.0407,
    l_hip_roll: 0.0245, l_hip_pitch: 0.0484, l_knee: 0.6423, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0457, r_hip_yaw: -0.0351, r_hip_roll: -0.1039, r_hip_pitch: 0.4248, r_knee: 0.7935, r_ankle_pitch: 0.3246,
    r_ankle_roll: 0.0828}
- beat: 2.25
  pose: {head_pan: 0.0014, head_tilt: -0.1964, l_shoulder_pitch: -0.1764, l_shoulder_roll: 0.1434, l_elbow: 0.4958, r_shoulder_pitch: -0.4763, r_shoulder_roll: -0.4547, r_elbow: 1.2852, l_hip_yaw: -0.0365,
    l_hip_roll: 0.0245, l_hip_pitch: 0.0508, l_knee: 0.6425, l_ankle_pitch: 0.549, l_ankle_roll: -0.0459, r_hip_yaw: -0.031, r_hip_roll: -0.1038, r_hip_pitch: 0.428, r_knee: 0.7922, r_ankle_pitch: 0.3212,
    r_ankle_roll: 0.0826}
- beat: 2.375
  pose: {head_pan: 0.0021, head_tilt: -0.1959, l_shoulder_pitch: -0.1152, l_shoulder_roll: 0.1514, l_elbow: 0.4436, r_shoulder_pitch: -0.4648, r_shoulder_roll: -0.4639, r_elbow: 1.2978, l_hip_yaw: -0.0314,
    l_hip_roll: 0.0245, l_hip_pitch: 0.0534, l_knee: 0.6429, l_ankle_pitch: 0.5478, l_ankle_roll: -0.046, r_hip_yaw: -0.026, r_hip_roll: -0.1038, r_hip_pitch: 0.4315, r_knee: 0.7907, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.0823}
- beat: 2.5
  pose: {head_pan: 0.0028, head_tilt: -0.1955, l_shoulder_pitch: -0.0648, l_shoulder_roll: 0.1549, l_elbow: 0.4069, r_shoulder_pitch: -0.4468, r_shoulder_roll: -0.4753, r_elbow: 1.3084, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0239, l_hip_pitch: 0.0553, l_knee: 0.6432, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0459, r_hip_yaw: -0.0203, r_hip_roll: -0.1043, r_hip_pitch: 0.4348, r_knee: 0.7895, r_ankle_pitch: 0.3134,
    r_ankle_roll: 0.0825}
- beat: 2.625
  pose: {head_pan: 0.0037, head_tilt: -0.1953, l_shoulder_pitch: -0.0322, l_shoulder_roll: 0.1499, l_elbow: 0.3831, r_shoulder_pitch: -0.4209, r_shoulder_roll: -0.4882, r_elbow: 1.3203, l_hip_yaw: -0.0191,
    l_hip_roll: 0.0226, l_hip_pitch: 0.0561, l_knee: 0.6433, l_ankle_pitch: 0.5463, l_ankle_roll: -0.0452, r_hip_yaw: -0.0138, r_hip_roll: -0.1056, r_hip_pitch: 0.4377, r_knee: 0.7891, r_ankle_pitch: 0.3103,
    r_ankle_roll: 0.083}
- beat: 2.75
  pose: {head_pan: 0.0051, head_tilt: -0.1952, l_shoulder_pitch: -0.0104, l_shoulder_roll: 0.1413, l_elbow: 0.3647, r_shoulder_pitch: -0.3881, r_shoulder_roll: -0.5001, r_elbow: 1.3313, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0206, l_hip_pitch: 0.0561, l_knee: 0.643, l_ankle_pitch: 0.5459, l_ankle_roll: -0.0443, r_hip_yaw: -0.0076, r_hip_roll: -0.1076, r_hip_pitch: 0.4402, r_knee: 0.7894, r_ankle_pitch: 0.308,
    r_ankle_roll: 0.084}
- beat: 2.875
  pose: {head_pan: 0.0069, head_tilt: -0.1948, l_shoulder_pitch: 0.003, l_shoulder_roll: 0.1339, l_elbow: 0.3577, r_shoulder_pitch: -0.3518, r_shoulder_roll: -0.5086, r_elbow: 1.3369, l_hip_yaw: -0.0085,
    l_hip_roll: 0.0176, l_hip_pitch: 0.0561, l_knee: 0.6425, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0431, r_hip_yaw: -0.0032, r_hip_roll: -0.1106, r_hip_pitch: 0.4424, r_knee: 0.7902, r_ankle_pitch: 0.3064,
    r_ankle_roll: 0.0852}
- beat: 3
  pose: {head_pan: 0.0087, head_tilt: -0.1939, l_shoulder_pitch: 0.0085, l_shoulder_roll: 0.1291, l_elbow: 0.3661, r_shoulder_pitch: -0.3157, r_shoulder_roll: -0.5125, r_elbow: 1.3352, l_hip_yaw: -0.0068,
    l_hip_roll: 0.0142, l_hip_pitch: 0.0564, l_knee: 0.6419, l_ankle_pitch: 0.544, l_ankle_roll: -0.0418, r_hip_yaw: -0.0014, r_hip_roll: -0.1141, r_hip_pitch: 0.4441, r_knee: 0.7913, r_ankle_pitch: 0.3055,
    r_ankle_roll: 0.0866}
- beat: 3.125
  pose: {head_pan: 0.0099, head_tilt: -0.1932, l_shoulder_pitch: 0.0093, l_shoulder_roll: 0.126, l_elbow: 0.3832, r_shoulder_pitch: -0.283, r_shoulder_roll: -0.5107, r_elbow: 1.326, l_hip_yaw: -0.0078,
    l_hip_roll: 0.0108, l_hip_pitch: 0.0571, l_knee: 0.6413, l_ankle_pitch: 0.5426, l_ankle_roll: -0.0406, r_hip_yaw: -0.0024, r_hip_roll: -0.1175, r_hip_pitch: 0.4452, r_knee: 0.7923, r_ankle_pitch: 0.3053,
    r_ankle_roll: 0.0878}
- beat: 3.25
  pose: {head_pan: 0.0106, head_tilt: -0.1935, l_shoulder_pitch: 0.0083, l_shoulder_roll: 0.1234, l_elbow: 0.4004, r_shoulder_pitch: -0.2548, r_shoulder_roll: -0.5036, r_elbow: 1.3102, l_hip_yaw: -0.0102,
    l_hip_roll: 0.0078, l_hip_pitch: 0.0576, l_knee: 0.6409, l_ankle_pitch: 0.5413, l_ankle_roll: -0.0396, r_hip_yaw: -0.0048, r_hip_roll: -0.1205, r_hip_pitch: 0.4455, r_knee: 0.7934, r_ankle_pitch: 0.3057,
    r_ankle_roll: 0.0888}
- beat: 3.375
  pose: {head_pan: 0.0113, head_tilt: -0.1949, l_shoulder_pitch: 0.0026, l_shoulder_roll: 0.1215, l_elbow: 0.4205, r_shoulder_pitch: -0.2322, r_shoulder_roll: -0.4938, r_elbow: 1.2913, l_hip_yaw: -0.0128,
    l_hip_roll: 0.005, l_hip_pitch: 0.0571, l_knee: 0.6403, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0388, r_hip_yaw: -0.0073, r_hip_roll: -0.1234, r_hip_pitch: 0.4451, r_knee: 0.795, r_ankle_pitch: 0.3068,
    r_ankle_roll: 0.0898}
- beat: 3.5
  pose: {head_pan: 0.012, head_tilt: -0.1971, l_shoulder_pitch: -0.0095, l_shoulder_roll: 0.1205, l_elbow: 0.4475, r_shoulder_pitch: -0.2182, r_shoulder_roll: -0.4851, r_elbow: 1.2759, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0023, l_hip_pitch: 0.0556, l_knee: 0.6396, l_ankle_pitch: 0.54, l_ankle_roll: -0.0379, r_hip_yaw: -0.0097, r_hip_roll: -0.1261, r_hip_pitch: 0.444, r_knee: 0.7972, r_ankle_pitch: 0.3088,
    r_ankle_roll: 0.0907}
- beat: 3.625
  pose: {head_pan: 0.0124, head_tilt: -0.1994, l_shoulder_pitch: -0.025, l_shoulder_roll: 0.1197, l_elbow: 0.4794, r_shoulder_pitch: -0.2182, r_shoulder_roll: -0.481, r_elbow: 1.2719, l_hip_yaw: -0.0184,
    l_hip_roll: 0.0004, l_hip_pitch: 0.054, l_knee: 0.6391, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0373, r_hip_yaw: -0.0125, r_hip_roll: -0.1282, r_hip_pitch: 0.4426, r_knee: 0.7991, r_ankle_pitch: 0.311,
    r_ankle_roll: 0.0914}
- beat: 3.75
  pose: {head_pan: 0.0124, head_tilt: -0.2014, l_shoulder_pitch: -0.0387, l_shoulder_roll: 0.1188, l_elbow: 0.5107, r_shoulder_pitch: -0.2332, r_shoulder_roll: -0.4827, r_elbow: 1.2845, l_hip_yaw: -0.0217,
    l_hip_roll: -0.0007, l_hip_pitch: 0.053, l_knee: 0.6388, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0369, r_hip_yaw: -0.0157, r_hip_roll: -0.1293, r_hip_pitch: 0.441, r_knee: 0.8002, r_ankle_pitch: 0.3129,
    r_ankle_roll: 0.0918}
- beat: 3.875
  pose: {head_pan: 0.0124, head_tilt: -0.2036, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.1187, l_elbow: 0.5437, r_shoulder_pitch: -0.2615, r_shoulder_roll: -0.4917, r_elbow: 1.3184, l_hip_yaw: -0.0247,
    l_hip_roll: -0.0009, l_hip_pitch: 0.0522, l_knee: 0.6388, l_ankle_pitch: 0.5402, l_ankle_roll: -0.0368, r_hip_yaw: -0.0187, r_hip_roll: -0.1295, r_hip_pitch: 0.4394, r_knee: 0.8008, r_ankle_pitch: 0.3146,
    r_ankle_roll: 0.092}
- beat: 4
  pose: {head_pan: 0.0124, head_tilt: -0.2059, l_shoulder_pitch: -0.065, l_shoulder_roll: 0.1201, l_elbow: 0.5853, r_shoulder_pitch: -0.3015, r_shoulder_roll: -0.5088, r_elbow: 1.3764, l_hip_yaw: -0.0274,
    l_hip_roll: -0.0004, l_hip_pitch: 0.0516, l_knee: 0.6389, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0368, r_hip_yaw: -0.0213, r_hip_roll: -0.1291, r_hip_pitch: 0.4379, r_knee: 0.8009, r_ankle_pitch: 0.316,
    r_ankle_roll: 0.0919}
- beat: 4.125
  pose: {head_pan: 0.0123, head_tilt: -0.208, l_shoulder_pitch: -0.0835, l_shoulder_roll: 0.1228, l_elbow: 0.6408, r_shoulder_pitch: -0.3502, r_shoulder_roll: -0.5333, r_elbow: 1.4558, l_hip_yaw: -0.0302,
    l_hip_roll: 0.0004, l_hip_pitch: 0.0519, l_knee: 0.6391, l_ankle_pitch: 0.5409, l_ankle_roll: -0.037, r_hip_yaw: -0.0243, r_hip_roll: -0.1282, r_hip_pitch: 0.4367, r_knee: 0.8004, r_ankle_pitch: 0.317,
    r_ankle_roll: 0.0917}
- beat: 4.25
  pose: {head_pan: 0.0123, head_tilt: -0.2101, l_shoulder_pitch: -0.1037, l_shoulder_roll: 0.1258, l_elbow: 0.7042, r_shoulder_pitch: -0.4016, r_shoulder_roll: -0.5604, r_elbow: 1.5451, l_hip_yaw: -0.0336,
    l_hip_roll: 0.0012, l_hip_pitch: 0.0531, l_knee: 0.6392, l_ankle_pitch: 0.5407, l_ankle_roll: -0.0372, r_hip_yaw: -0.0277, r_hip_roll: -0.1274, r_hip_pitch: 0.4362, r_knee: 0.7995, r_ankle_pitch: 0.3176,
    r_ankle_roll: 0.0916}
- beat: 4.375
  pose: {head_pan: 0.0124, head_tilt: -0.2119, l_shoulder_pitch: -0.1222, l_shoulder_roll: 0.1283, l_elbow: 0.7677, r_shoulder_pitch: -0.4481, r_shoulder_roll: -0.5855, r_elbow: 1.6325, l_hip_yaw: -0.0368,
    l_hip_roll: 0.0015, l_hip_pitch: 0.0548, l_knee: 0.6392, l_ankle_pitch: 0.5402, l_ankle_roll: -0.0372, r_hip_yaw: -0.0311, r_hip_roll: -0.1271, r_hip_pitch: 0.4363, r_knee: 0.7986, r_ankle_pitch: 0.3178,
    r_ankle_roll: 0.0915}
- beat: 4.5
  pose: {head_pan: 0.0127, head_tilt: -0.213, l_shoulder_pitch: -0.1361, l_shoulder_roll: 0.1304, l_elbow: 0.8289, r_shoulder_pitch: -0.4829, r_shoulder_roll: -0.6038, r_elbow: 1.7059, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0013, l_hip_pitch: 0.0567, l_knee: 0.639, l_ankle_pitch: 0.5394, l_ankle_roll: -0.0371, r_hip_yaw: -0.0341, r_hip_roll: -0.1274, r_hip_pitch: 0.4369, r_knee: 0.7979, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0916}
- beat: 4.625
  pose: {head_pan: 0.0131, head_tilt: -0.2133, l_shoulder_pitch: -0.1429, l_shoulder_roll: 0.1327, l_elbow: 0.8884, r_shoulder_pitch: -0.5032, r_shoulder_roll: -0.6127, r_elbow: 1.7555, l_hip_yaw: -0.042,
    l_hip_roll: 0.0012, l_hip_pitch: 0.0585, l_knee: 0.639, l_ankle_pitch: 0.5386, l_ankle_roll: -0.0372, r_hip_yaw: -0.0365, r_hip_roll: -0.1275, r_hip_pitch: 0.4375, r_knee: 0.7971, r_ankle_pitch: 0.3174,
    r_ankle_roll: 0.0916}
- beat: 4.75
  pose: {head_pan: 0.0136, head_tilt: -0.2138, l_shoulder_pitch: -0.1434, l_shoulder_roll: 0.1359, l_elbow: 0.9471, r_shoulder_pitch: -0.513, r_shoulder_roll: -0.6162, r_elbow: 1.7867, l_hip_yaw: -0.0433,
    l_hip_roll: 0.0022, l_hip_pitch: 0.059, l_knee: 0.6397, l_ankle_pitch: 0.5385, l_ankle_roll: -0.0376, r_hip_yaw: -0.0378, r_hip_roll: -0.1265, r_hip_pitch: 0.4369, r_knee: 0.7964, r_ankle_pitch: 0.317,
    r_ankle_roll: 0.0912}
- beat: 4.875
  pose: {head_pan: 0.0143, head_tilt: -0.2143, l_shoulder_pitch: -0.1423, l_shoulder_roll: 0.1406, l_elbow: 1.0073, r_shoulder_pitch: -0.5097, r_shoulder_roll: -0.6171, r_elbow: 1.8037, l_hip_yaw: -0.0427,
    l_hip_roll: 0.0046, l_hip_pitch: 0.0578, l_knee: 0.6409, l_ankle_pitch: 0.5395, l_ankle_roll: -0.0385, r_hip_yaw: -0.037, r_hip_roll: -0.124, r_hip_pitch: 0.435, r_knee: 0.7957, r_ankle_pitch: 0.3168,
    r_ankle_roll: 0.0903}
- beat: 5
  pose: {head_pan: 0.0152, head_tilt: -0.2138, l_shoulder_pitch: -0.1423, l_shoulder_roll: 0.147, l_elbow: 1.0702, r_shoulder_pitch: -0.4846, r_shoulder_roll: -0.6109, r_elbow: 1.7993, l_hip_yaw: -0.0401,
    l_hip_roll: 0.0083, l_hip_pitch: 0.0558, l_knee: 0.6427, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0399, r_hip_yaw: -0.0342, r_hip_roll: -0.1203, r_hip_pitch: 0.4327, r_knee: 0.7948, r_ankle_pitch: 0.3161,
    r_ankle_roll: 0.0888}
- beat: 5.125
  pose: {head_pan: 0.0158, head_tilt: -0.2106, l_shoulder_pitch: -0.1403, l_shoulder_roll: 0.1541, l_elbow: 1.1312, r_shoulder_pitch: -0.4344, r_shoulder_roll: -0.5898, r_elbow: 1.7644, l_hip_yaw: -0.0368,
    l_hip_roll: 0.0129, l_hip_pitch: 0.055, l_knee: 0.6449, l_ankle_pitch: 0.5425, l_ankle_roll: -0.0416, r_hip_yaw: -0.0307, r_hip_roll: -0.1156, r_hip_pitch: 0.4312, r_knee: 0.7928, r_ankle_pitch: 0.314,
    r_ankle_roll: 0.0869}
- beat: 5.25
  pose: {head_pan: 0.0157, head_tilt: -0.2057, l_shoulder_pitch: -0.1296, l_shoulder_roll: 0.1596, l_elbow: 1.1833, r_shoulder_pitch: -0.3742, r_shoulder_roll: -0.5564, r_elbow: 1.713, l_hip_yaw: -0.0345,
    l_hip_roll: 0.0178, l_hip_pitch: 0.0564, l_knee: 0.6473, l_ankle_pitch: 0.543, l_ankle_roll: -0.0436, r_hip_yaw: -0.0284, r_hip_roll: -0.1105, r_hip_pitch: 0.4307, r_knee: 0.7896, r_ankle_pitch: 0.3107,
    r_ankle_roll: 0.0849}
- beat: 5.375
  pose: {head_pan: 0.0154, head_tilt: -0.2015, l_shoulder_pitch: -0.1096, l_shoulder_roll: 0.1626, l_elbow: 1.2257, r_shoulder_pitch: -0.3154, r_shoulder_roll: -0.5184, r_elbow: 1.6635, l_hip_yaw: -0.0337,
    l_hip_roll: 0.0224, l_hip_pitch: 0.0586, l_knee: 0.6499, l_ankle_pitch: 0.543, l_ankle_roll: -0.0455, r_hip_yaw: -0.0275, r_hip_roll: -0.1058, r_hip_pitch: 0.4303, r_knee: 0.7861, r_ankle_pitch: 0.3073,
    r_ankle_roll: 0.0828}
- beat: 5.5
  pose: {head_pan: 0.0152, head_tilt: -0.2006, l_shoulder_pitch: -0.0856, l_shoulder_roll: 0.1636, l_elbow: 1.2629, r_shoulder_pitch: -0.2586, r_shoulder_roll: -0.4784, r_elbow: 1.621, l_hip_yaw: -0.0339,
    l_hip_roll: 0.0266, l_hip_pitch: 0.06, l_knee: 0.6525, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0473, r_hip_yaw: -0.0275, r_hip_roll: -0.1015, r_hip_pitch: 0.4292, r_knee: 0.7834, r_ankle_pitch: 0.3046,
    r_ankle_roll: 0.081}
- beat: 5.625
  pose: {head_pan: 0.015, head_tilt: -0.2043, l_shoulder_pitch: -0.0643, l_shoulder_roll: 0.164, l_elbow: 1.299, r_shoulder_pitch: -0.2071, r_shoulder_roll: -0.4346, r_elbow: 1.5846, l_hip_yaw: -0.0334,
    l_hip_roll: 0.0308, l_hip_pitch: 0.0588, l_knee: 0.6549, l_ankle_pitch: 0.5441, l_ankle_roll: -0.0492, r_hip_yaw: -0.0267, r_hip_roll: -0.0973, r_hip_pitch: 0.4264, r_knee: 0.782, r_ankle_pitch: 0.3034,
    r_ankle_roll: 0.079}
- beat: 5.75
  pose: {head_pan: 0.0145, head_tilt: -0.2118, l_shoulder_pitch: -0.0479, l_shoulder_roll: 0.1639, l_elbow: 1.3347, r_shoulder_pitch: -0.1707, r_shoulder_roll: -0.3869, r_elbow: 1.5614, l_hip_yaw: -0.0306,
    l_hip_roll: 0.0358, l_hip_pitch: 0.0546, l_knee: 0.657, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0515, r_hip_yaw: -0.0234, r_hip_roll: -0.0923, r_hip_pitch: 0.4225, r_knee: 0.782, r_ankle_pitch: 0.3034,
    r_ankle_roll: 0.0767}
- beat: 5.875
  pose: {head_pan: 0.0137, head_tilt: -0.2207, l_shoulder_pitch: -0.0327, l_shoulder_roll: 0.1632, l_elbow: 1.3684, r_shoulder_pitch: -0.1497, r_shoulder_roll: -0.3379, r_elbow: 1.5575, l_hip_yaw: -0.026,
    l_hip_roll: 0.0414, l_hip_pitch: 0.049, l_knee: 0.6589, l_ankle_pitch: 0.5496, l_ankle_roll: -0.0541, r_hip_yaw: -0.0183, r_hip_roll: -0.0866, r_hip_pitch: 0.4182, r_knee: 0.7826, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.0741}
- beat: 6
  pose: {head_pan: 0.0126, head_tilt: -0.229, l_shoulder_pitch: -0.0144, l_shoulder_roll: 0.1627, l_elbow: 1.3975, r_shoulder_pitch: -0.1339, r_shoulder_roll: -0.2917, r_elbow: 1.5657, l_hip_yaw: -0.0221,
    l_hip_roll: 0.0473, l_hip_pitch: 0.0447, l_knee: 0.6609, l_ankle_pitch: 0.5524, l_ankle_roll: -0.0568, r_hip_yaw: -0.0139, r_hip_roll: -0.0807, r_hip_pitch: 0.4145, r_knee: 0.7825, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.0714}
- beat: 6.125
  pose: {head_pan: 0.0114, head_tilt: -0.2353, l_shoulder_pitch: 0.0054, l_shoulder_roll: 0.1647, l_elbow: 1.4209, r_shoulder_pitch: -0.1171, r_shoulder_roll: -0.2552, r_elbow: 1.5736, l_hip_yaw: -0.0205,
    l_hip_roll: 0.0527, l_hip_pitch: 0.0433, l_knee: 0.6631, l_ankle_pitch: 0.554, l_ankle_roll: -0.0592, r_hip_yaw: -0.0121, r_hip_roll: -0.0752, r_hip_pitch: 0.4121, r_knee: 0.7811, r_ankle_pitch: 0.303,
    r_ankle_roll: 0.069}
- beat: 6.25
  pose: {head_pan: 0.0105, head_tilt: -0.2401, l_shoulder_pitch: 0.0186, l_shoulder_roll: 0.1709, l_elbow: 1.444, r_shoulder_pitch: -0.1101, r_shoulder_roll: -0.2331, r_elbow: 1.5836, l_hip_yaw: -0.0205,
    l_hip_roll: 0.0571, l_hip_pitch: 0.0435, l_knee: 0.6648, l_ankle_pitch: 0.5548, l_ankle_roll: -0.0611, r_hip_yaw: -0.012, r_hip_roll: -0.0708, r_hip_pitch: 0.4107, r_knee: 0.7792, r_ankle_pitch: 0.3018,
    r_ankle_roll: 0.067}
- beat: 6.375
  pose: {head_pan: 0.0097, head_tilt: -0.2436, l_shoulder_pitch: 0.0204, l_shoulder_roll: 0.1811, l_elbow: 1.4732, r_shoulder_pitch: -0.122, r_shoulder_roll: -0.2237, r_elbow: 1.6067, l_hip_yaw: -0.0214,
    l_hip_roll: 0.0609, l_hip_pitch: 0.0442, l_knee: 0.666, l_ankle_pitch: 0.5554, l_ankle_roll: -0.0627, r_hip_yaw: -0.013, r_hip_roll: -0.0669, r_hip_pitch: 0.4097, r_knee: 0.7773, r_ankle_pitch: 0.3012,
    r_ankle_roll: 0.0654}
- beat: 6.5
  pose: {head_pan: 0.0085, head_tilt: -0.2466, l_shoulder_pitch: 0.0129, l_shoulder_roll: 0.1925, l_elbow: 1.5083, r_shoulder_pitch: -0.1489, r_shoulder_roll: -0.2219, r_elbow: 1.6438, l_hip_yaw: -0.0233,
    l_hip_roll: 0.0646, l_hip_pitch: 0.0452, l_knee: 0.667, l_ankle_pitch: 0.5561, l_ankle_roll: -0.0642, r_hip_yaw: -0.0149, r_hip_roll: -0.0632, r_hip_pitch: 0.4087, r_knee: 0.7754, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.064}
- beat: 6.625
  pose: {head_pan: 0.0073, head_tilt: -0.2499, l_shoulder_pitch: 0.0021, l_shoulder_roll: 0.202, l_elbow: 1.5421, r_shoulder_pitch: -0.177, r_shoulder_roll: -0.2238, r_elbow: 1.6844, l_hip_yaw: -0.0246,
    l_hip_roll: 0.0684, l_hip_pitch: 0.0464, l_knee: 0.6679, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0656, r_hip_yaw: -0.0163, r_hip_roll: -0.0595, r_hip_pitch: 0.408, r_knee: 0.7734, r_ankle_pitch: 0.3007,
    r_ankle_roll: 0.0626}
- beat: 6.75
  pose: {head_pan: 0.0067, head_tilt: -0.2534, l_shoulder_pitch: -0.008, l_shoulder_roll: 0.2094, l_elbow: 1.5708, r_shoulder_pitch: -0.1964, r_shoulder_roll: -0.2283, r_elbow: 1.7194, l_hip_yaw: -0.0244,
    l_hip_roll: 0.0719, l_hip_pitch: 0.0475, l_knee: 0.6688, l_ankle_pitch: 0.5576, l_ankle_roll: -0.0668, r_hip_yaw: -0.0162, r_hip_roll: -0.0559, r_hip_pitch: 0.4078, r_knee: 0.7714, r_ankle_pitch: 0.2999,
    r_ankle_roll: 0.0613}
- beat: 6.875
  pose: {head_pan: 0.0063, head_tilt: -0.2566, l_shoulder_pitch: -0.0174, l_shoulder_roll: 0.2162, l_elbow: 1.5973, r_shoulder_pitch: -0.2072, r_shoulder_roll: -0.2349, r_elbow: 1.7488, l_hip_yaw: -0.0235,
    l_hip_roll: 0.0755, l_hip_pitch: 0.0489, l_knee: 0.6699, l_ankle_pitch: 0.5583, l_ankle_roll: -0.068, r_hip_yaw: -0.0155, r_hip_roll: -0.0524, r_hip_pitch: 0.408, r_knee: 0.7691, r_ankle_pitch: 0.2985,
    r_ankle_roll: 0.0601}
- beat: 7
  pose: {head_pan: 0.006, head_tilt: -0.2595, l_shoulder_pitch: -0.0263, l_shoulder_roll: 0.2228, l_elbow: 1.6243, r_shoulder_pitch: -0.213, r_shoulder_roll: -0.2421, r_elbow: 1.7734, l_hip_yaw: -0.0231,
    l_hip_roll: 0.079, l_hip_pitch: 0.0511, l_knee: 0.6711, l_ankle_pitch: 0.5587, l_ankle_roll: -0.0692, r_hip_yaw: -0.0152, r_hip_roll: -0.0488, r_hip_pitch: 0.4084, r_knee: 0.7664, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.0589}
- beat: 7.125
  pose: {head_pan: 0.0055, head_tilt: -0.2622, l_shoulder_pitch: -0.034, l_shoulder_roll: 0.229, l_elbow: 1.6506, r_shoulder_pitch: -0.2168, r_shoulder_roll: -0.2474, r_elbow: 1.7911, l_hip_yaw: -0.0228,
    l_hip_roll: 0.0827, l_hip_pitch: 0.0534, l_knee: 0.6724, l_ankle_pitch: 0.5591, l_ankle_roll: -0.0705, r_hip_yaw: -0.0151, r_hip_roll: -0.0451, r_hip_pitch: 0.4088, r_knee: 0.7635, r_ankle_pitch: 0.295,
    r_ankle_roll: 0.0576}
- beat: 7.25
  pose: {head_pan: 0.0046, head_tilt: -0.2645, l_shoulder_pitch: -0.0392, l_shoulder_roll: 0.2352, l_elbow: 1.6742, r_shoulder_pitch: -0.2192, r_shoulder_roll: -0.2489, r_elbow: 1.8012, l_hip_yaw: -0.0226,
    l_hip_roll: 0.0867, l_hip_pitch: 0.0557, l_knee: 0.6739, l_ankle_pitch: 0.5595, l_ankle_roll: -0.0719, r_hip_yaw: -0.0151, r_hip_roll: -0.0412, r_hip_pitch: 0.409, r_knee: 0.7606, r_ankle_pitch: 0.2931,
    r_ankle_roll: 0.0562}
- beat: 7.375
  pose: {head_pan: 0.0035, head_tilt: -0.2665, l_shoulder_pitch: -0.0427, l_shoulder_roll: 0.2418, l_elbow: 1.6938, r_shoulder_pitch: -0.2184, r_shoulder_roll: -0.247, r_elbow: 1.8045, l_hip_yaw: -0.0226,
    l_hip_roll: 0.091, l_hip_pitch: 0.0578, l_knee: 0.6756, l_ankle_pitch: 0.5601, l_ankle_roll: -0.0734, r_hip_yaw: -0.0152, r_hip_roll: -0.0369, r_hip_pitch: 0.409, r_knee: 0.7576, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0547}
- beat: 7.5
  pose: {head_pan: 0.0024, head_tilt: -0.2686, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.2485, l_elbow: 1.7088, r_shoulder_pitch: -0.2139, r_shoulder_roll: -0.243, r_elbow: 1.8022, l_hip_yaw: -0.0217,
    l_hip_roll: 0.0953, l_hip_pitch: 0.0591, l_knee: 0.6772, l_ankle_pitch: 0.5609, l_ankle_roll: -0.075, r_hip_yaw: -0.0144, r_hip_roll: -0.0326, r_hip_pitch: 0.4086, r_knee: 0.7551, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0531}
- beat: 7.625
  pose: {head_pan: 0.002, head_tilt: -0.2706, l_shoulder_pitch: -0.0533, l_shoulder_roll: 0.2542, l_elbow: 1.7197, r_shoulder_pitch: -0.208, r_shoulder_roll: -0.2368, r_elbow: 1.7955, l_hip_yaw: -0.0179,
    l_hip_roll: 0.0993, l_hip_pitch: 0.0589, l_knee: 0.6783, l_ankle_pitch: 0.5622, l_ankle_roll: -0.0765, r_hip_yaw: -0.0106, r_hip_roll: -0.0287, r_hip_pitch: 0.4086, r_knee: 0.7535, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0516}
- beat: 7.75
  pose: {head_pan: 0.0022, head_tilt: -0.2712, l_shoulder_pitch: -0.0612, l_shoulder_roll: 0.258, l_elbow: 1.7293, r_shoulder_pitch: -0.2023, r_shoulder_roll: -0.228, r_elbow: 1.7875, l_hip_yaw: -0.0114,
    l_hip_roll: 0.1026, l_hip_pitch: 0.0583, l_knee: 0.6788, l_ankle_pitch: 0.5636, l_ankle_roll: -0.0778, r_hip_yaw: -0.0041, r_hip_roll: -0.0254, r_hip_pitch: 0.4096, r_knee: 0.7524, r_ankle_pitch: 0.2862,
    r_ankle_roll: 0.0503}
- beat: 7.875
  pose: {head_pan: 0.0026, head_tilt: -0.2702, l_shoulder_pitch: -0.0668, l_shoulder_roll: 0.2599, l_elbow: 1.7376, r_shoulder_pitch: -0.1944, r_shoulder_roll: -0.2188, r_elbow: 1.7801, l_hip_yaw: -0.0046,
    l_hip_roll: 0.1052, l_hip_pitch: 0.0584, l_knee: 0.679, l_ankle_pitch: 0.5645, l_ankle_roll: -0.0789, r_hip_yaw: 0.0026, r_hip_roll: -0.0228, r_hip_pitch: 0.4115, r_knee: 0.7513, r_ankle_pitch: 0.284,
    r_ankle_roll: 0.0493}
- beat: 8
  pose: {head_pan: 0.0028, head_tilt: -0.2684, l_shoulder_pitch: -0.068, l_shoulder_roll: 0.2604, l_elbow: 1.7435, r_shoulder_pitch: -0.1824, r_shoulder_roll: -0.2123, r_elbow: 1.7733, l_hip_yaw: 0.0004,
    l_hip_roll: 0.107, l_hip_pitch: 0.0591, l_knee: 0.6793, l_ankle_pitch: 0.565, l_ankle_roll: -0.0796, r_hip_yaw: 0.0075, r_hip_roll: -0.0211, r_hip_pitch: 0.4134, r_knee: 0.7501, r_ankle_pitch: 0.2818,
    r_ankle_roll: 0.0487}
- beat: 8.125
  pose: {head_pan: 0.0028, head_tilt: -0.2664, l_shoulder_pitch: -0.0662, l_shoulder_roll: 0.2597, l_elbow: 1.7472, r_shoulder_pitch: -0.1698, r_shoulder_roll: -0.2086, r_elbow: 1.7682, l_hip_yaw: 0.0031,
    l_hip_roll: 0.108, l_hip_pitch: 0.0599, l_knee: 0.6796, l_ankle_pitch: 0.565, l_ankle_roll: -0.0799, r_hip_yaw: 0.0101, r_hip_roll: -0.0201, r_hip_pitch: 0.4145, r_knee: 0.7492, r_ankle_pitch: 0.2803,
    r_ankle_roll: 0.0483}
- beat: 8.25
  pose: {head_pan: 0.0026, head_tilt: -0.2639, l_shoulder_pitch: -0.0641, l_shoulder_roll: 0.2584, l_elbow: 1.7509, r_shoulder_pitch: -0.1614, r_shoulder_roll: -0.2055, r_elbow: 1.7656, l_hip_yaw: 0.0049,
    l_hip_roll: 0.1087, l_hip_pitch: 0.0608, l_knee: 0.6798, l_ankle_pitch: 0.565, l_ankle_roll: -0.0802, r_hip_yaw: 0.0118, r_hip_roll: -0.0194, r_hip_pitch: 0.4155, r_knee: 0.7483, r_ankle_pitch: 0.2791,
    r_ankle_roll: 0.0481}
- beat: 8.375
  pose: {head_pan: 0.0023, head_tilt: -0.2607, l_shoulder_pitch: -0.0623, l_shoulder_roll: 0.2572, l_elbow: 1.7555, r_shoulder_pitch: -0.1558, r_shoulder_roll: -0.2026, r_elbow: 1.7652, l_hip_yaw: 0.0068,
    l_hip_roll: 0.1094, l_hip_pitch: 0.062, l_knee: 0.6801, l_ankle_pitch: 0.5649, l_ankle_roll: -0.0805, r_hip_yaw: 0.0136, r_hip_roll: -0.0187, r_hip_pitch: 0.4167, r_knee: 0.7474, r_ankle_pitch: 0.2778,
    r_ankle_roll: 0.0478}
- beat: 8.5
  pose: {head_pan: 0.0023, head_tilt: -0.2577, l_shoulder_pitch: -0.0607, l_shoulder_roll: 0.2568, l_elbow: 1.7607, r_shoulder_pitch: -0.1504, r_shoulder_roll: -0.2006, r_elbow: 1.766, l_hip_yaw: 0.0089,
    l_hip_roll: 0.1101, l_hip_pitch: 0.0632, l_knee: 0.6803, l_ankle_pitch: 0.5648, l_ankle_roll: -0.0807, r_hip_yaw: 0.0156, r_hip_roll: -0.018, r_hip_pitch: 0.418, r_knee: 0.7464, r_ankle_pitch: 0.2764,
    r_ankle_roll: 0.0475}
- beat: 8.625
  pose: {head_pan: 0.0026, head_tilt: -0.256, l_shoulder_pitch: -0.0599, l_shoulder_roll: 0.2572, l_elbow: 1.7655, r_shoulder_pitch: -0.1444, r_shoulder_roll: -0.2002, r_elbow: 1.7667, l_hip_yaw: 0.0104,
    l_hip_roll: 0.1108, l_hip_pitch: 0.0641, l_knee: 0.6805, l_ankle_pitch: 0.5648, l_ankle_roll: -0.081, r_hip_yaw: 0.017, r_hip_roll: -0.0174, r_hip_pitch: 0.419, r_knee: 0.7456, r_ankle_pitch: 0.2753,
    r_ankle_roll: 0.0473}
- beat: 8.75
  pose: {head_pan: 0.003, head_tilt: -0.2556, l_shoulder_pitch: -0.0598, l_shoulder_roll: 0.2575, l_elbow: 1.7689, r_shoulder_pitch: -0.1382, r_shoulder_roll: -0.201, r_elbow: 1.7667, l_hip_yaw: 0.0108,
    l_hip_roll: 0.1112, l_hip_pitch: 0.0648, l_knee: 0.6808, l_ankle_pitch: 0.5647, l_ankle_roll: -0.0811, r_hip_yaw: 0.0173, r_hip_roll: -0.017, r_hip_pitch: 0.4194, r_knee: 0.745, r_ankle_pitch: 0.2746,
    r_ankle_roll: 0.0472}
- beat: 8.875
  pose: {head_pan: 0.0033, head_tilt: -0.2556, l_shoulder_pitch: -0.0593, l_shoulder_roll: 0.2575, l_elbow: 1.7702, r_shoulder_pitch: -0.1318, r_shoulder_roll: -0.2027, r_elbow: 1.7663, l_hip_yaw: 0.0102,
    l_hip_roll: 0.1114, l_hip_pitch: 0.0655, l_knee: 0.6811, l_ankle_pitch: 0.5645, l_ankle_roll: -0.0811, r_hip_yaw: 0.0167, r_hip_roll: -0.0168, r_hip_pitch: 0.4195, r_knee: 0.7445, r_ankle_pitch: 0.2742,
    r_ankle_roll: 0.0472}
- beat: 9
  pose: {head_pan: 0.0034, head_tilt: -0.2557, l_shoulder_pitch: -0.058, l_shoulder_roll: 0.2574, l_elbow: 1.7703, r_shoulder_pitch: -0.1253, r_shoulder_roll: -0.2053, r_elbow: 1.766, l_hip_yaw: 0.009,
    l_hip_roll: 0.1113, l_hip_pitch: 0.0662, l_knee: 0.6814, l_ankle_pitch: 0.5642, l_ankle_roll: -0.081, r_hip_yaw: 0.0155, r_hip_roll: -0.0168, r_hip_pitch: 0.4194, r_knee: 0.744, r_ankle_pitch: 0.274,
    r_ankle_roll: 0.0472}
- beat: 9.125
  pose: {head_pan: 0.0035, head_tilt: -0.2558, l_shoulder_pitch: -0.0562, l_shoulder_roll: 0.2579, l_elbow: 1.7707, r_shoulder_pitch: -0.1199, r_shoulder_roll: -0.2089, r_elbow: 1.7671, l_hip_yaw: 0.0079,
    l_hip_roll: 0.111, l_hip_pitch: 0.0669, l_knee: 0.6816, l_ankle_pitch: 0.5638, l_ankle_roll: -0.0809, r_hip_yaw: 0.0144, r_hip_roll: -0.017, r_hip_pitch: 0.4194, r_knee: 0.7437, r_ankle_pitch: 0.2738,
    r_ankle_roll: 0.0473}
- beat: 9.25
  pose: {head_pan: 0.0036, head_tilt: -0.2559, l_shoulder_pitch: -0.0546, l_shoulder_roll: 0.2586, l_elbow: 1.7721, r_shoulder_pitch: -0.1165, r_shoulder_roll: -0.213, r_elbow: 1.7696, l_hip_yaw: 0.007,
    l_hip_roll: 0.1107, l_hip_pitch: 0.0675, l_knee: 0.6817, l_ankle_pitch: 0.5635, l_ankle_roll: -0.0807, r_hip_yaw: 0.0135, r_hip_roll: -0.0174, r_hip_pitch: 0.4195, r_knee: 0.7435, r_ankle_pitch: 0.2737,
    r_ankle_roll: 0.0475}
- beat: 9.375
  pose: {head_pan: 0.0037, head_tilt: -0.256, l_shoulder_pitch: -0.0538, l_shoulder_roll: 0.2589, l_elbow: 1.7744, r_shoulder_pitch: -0.1139, r_shoulder_roll: -0.2176, r_elbow: 1.773, l_hip_yaw: 0.0062,
    l_hip_roll: 0.1103, l_hip_pitch: 0.0682, l_knee: 0.6817, l_ankle_pitch: 0.5632, l_ankle_roll: -0.0805, r_hip_yaw: 0.0126, r_hip_roll: -0.0178, r_hip_pitch: 0.4197, r_knee: 0.7433, r_ankle_pitch: 0.2735,
    r_ankle_roll: 0.0477}
- beat: 9.5
  pose: {head_pan: 0.0039, head_tilt: -0.2559, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.2585, l_elbow: 1.778, r_shoulder_pitch: -0.1113, r_shoulder_roll: -0.2224, r_elbow: 1.7769, l_hip_yaw: 0.0055,
    l_hip_roll: 0.1098, l_hip_pitch: 0.069, l_knee: 0.6817, l_ankle_pitch: 0.5628, l_ankle_roll: -0.0803, r_hip_yaw: 0.0118, r_hip_roll: -0.0182, r_hip_pitch: 0.4201, r_knee: 0.743, r_ankle_pitch: 0.2733,
    r_ankle_roll: 0.0479}
- beat: 9.625
  pose: {head_pan: 0.0043, head_tilt: -0.2556, l_shoulder_pitch: -0.0559, l_shoulder_roll: 0.2574, l_elbow: 1.7837, r_shoulder_pitch: -0.1082, r_shoulder_roll: -0.2268, r_elbow: 1.7816, l_hip_yaw: 0.005,
    l_hip_roll: 0.1089, l_hip_pitch: 0.07, l_knee: 0.6815, l_ankle_pitch: 0.5622, l_ankle_roll: -0.0799, r_hip_yaw: 0.0113, r_hip_roll: -0.0191, r_hip_pitch: 0.4209, r_knee: 0.7428, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.0483}
- beat: 9.75
  pose: {head_pan: 0.0051, head_tilt: -0.2549, l_shoulder_pitch: -0.057, l_shoulder_roll: 0.2556, l_elbow: 1.7903, r_shoulder_pitch: -0.1057, r_shoulder_roll: -0.23, r_elbow: 1.7865, l_hip_yaw: 0.0047,
    l_hip_roll: 0.1074, l_hip_pitch: 0.071, l_knee: 0.6809, l_ankle_pitch: 0.5615, l_ankle_roll: -0.0793, r_hip_yaw: 0.0109, r_hip_roll: -0.0206, r_hip_pitch: 0.422, r_knee: 0.7429, r_ankle_pitch: 0.2727,
    r_ankle_roll: 0.0488}
- beat: 9.875
  pose: {head_pan: 0.0059, head_tilt: -0.2545, l_shoulder_pitch: -0.0557, l_shoulder_roll: 0.2529, l_elbow: 1.7955, r_shoulder_pitch: -0.1052, r_shoulder_roll: -0.2318, r_elbow: 1.791, l_hip_yaw: 0.0044,
    l_hip_roll: 0.1053, l_hip_pitch: 0.0719, l_knee: 0.6802, l_ankle_pitch: 0.5606, l_ankle_roll: -0.0785, r_hip_yaw: 0.0105, r_hip_roll: -0.0227, r_hip_pitch: 0.4232, r_knee: 0.7434, r_ankle_pitch: 0.2727,
    r_ankle_roll: 0.0496}
- beat: 10
  pose: {head_pan: 0.0064, head_tilt: -0.2548, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.2503, l_elbow: 1.7996, r_shoulder_pitch: -0.1077, r_shoulder_roll: -0.2333, r_elbow: 1.7959, l_hip_yaw: 0.0037,
    l_hip_roll: 0.1029, l_hip_pitch: 0.0723, l_knee: 0.6793, l_ankle_pitch: 0.5597, l_ankle_roll: -0.0777, r_hip_yaw: 0.0097, r_hip_roll: -0.025, r_hip_pitch: 0.4242, r_knee: 0.7442, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.0504}
- beat: 10.125
  pose: {head_pan: 0.0066, head_tilt: -0.2556, l_shoulder_pitch: -0.0499, l_shoulder_roll: 0.2492, l_elbow: 1.8052, r_shoulder_pitch: -0.1121, r_shoulder_roll: -0.2355, r_elbow: 1.803, l_hip_yaw: 0.0028,
    l_hip_roll: 0.1006, l_hip_pitch: 0.0725, l_knee: 0.6783, l_ankle_pitch: 0.5589, l_ankle_roll: -0.0768, r_hip_yaw: 0.0088, r_hip_roll: -0.0274, r_hip_pitch: 0.425, r_knee: 0.7451, r_ankle_pitch: 0.2735,
    r_ankle_roll: 0.0513}
- beat: 10.25
  pose: {head_pan: 0.0065, head_tilt: -0.2561, l_shoulder_pitch: -0.047, l_shoulder_roll: 0.2493, l_elbow: 1.8127, r_shoulder_pitch: -0.1163, r_shoulder_roll: -0.2377, r_elbow: 1.813, l_hip_yaw: 0.0022,
    l_hip_roll: 0.0982, l_hip_pitch: 0.0729, l_knee: 0.6774, l_ankle_pitch: 0.5581, l_ankle_roll: -0.076, r_hip_yaw: 0.0081, r_hip_roll: -0.0297, r_hip_pitch: 0.4259, r_knee: 0.746, r_ankle_pitch: 0.2739,
    r_ankle_roll: 0.0521}
- beat: 10.375
  pose: {head_pan: 0.0065, head_tilt: -0.2563, l_shoulder_pitch: -0.0429, l_shoulder_roll: 0.2498, l_elbow: 1.8203, r_shoulder_pitch: -0.1206, r_shoulder_roll: -0.2391, r_elbow: 1.8253, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0959, l_hip_pitch: 0.0734, l_knee: 0.6764, l_ankle_pitch: 0.5572, l_ankle_roll: -0.0752, r_hip_yaw: 0.0077, r_hip_roll: -0.0319, r_hip_pitch: 0.4271, r_knee: 0.7468, r_ankle_pitch: 0.2741,
    r_ankle_roll: 0.0528}
- beat: 10.5
  pose: {head_pan: 0.0066, head_tilt: -0.2564, l_shoulder_pitch: -0.0378, l_shoulder_roll: 0.2508, l_elbow: 1.8276, r_shoulder_pitch: -0.1258, r_shoulder_roll: -0.2393, r_elbow: 1.8395, l_hip_yaw: 0.002,
    l_hip_roll: 0.0937, l_hip_pitch: 0.0736, l_knee: 0.6753, l_ankle_pitch: 0.5564, l_ankle_roll: -0.0744, r_hip_yaw: 0.0078, r_hip_roll: -0.0341, r_hip_pitch: 0.4283, r_knee: 0.7478, r_ankle_pitch: 0.2744,
    r_ankle_roll: 0.0535}
- beat: 10.625
  pose: {head_pan: 0.0067, head_tilt: -0.2566, l_shoulder_pitch: -0.0328, l_shoulder_roll: 0.2521, l_elbow: 1.8349, r_shoulder_pitch: -0.1302, r_shoulder_roll: -0.2394, r_elbow: 1.854, l_hip_yaw: 0.0025,
    l_hip_roll: 0.0913, l_hip_pitch: 0.0737, l_knee: 0.6742, l_ankle_pitch: 0.5557, l_ankle_roll: -0.0736, r_hip_yaw: 0.0082, r_hip_roll: -0.0365, r_hip_pitch: 0.4296, r_knee: 0.7489, r_ankle_pitch: 0.2747,
    r_ankle_roll: 0.0543}
- beat: 10.75
  pose: {head_pan: 0.0069, head_tilt: -0.257, l_shoulder_pitch: -0.0278, l_shoulder_roll: 0.2524, l_elbow: 1.8405, r_shoulder_pitch: -0.1308, r_shoulder_roll: -0.2403, r_elbow: 1.8667, l_hip_yaw: 0.0024,
    l_hip_roll: 0.0887, l_hip_pitch: 0.0741, l_knee: 0.6731, l_ankle_pitch: 0.5547, l_ankle_roll: -0.0728, r_hip_yaw: 0.0081, r_hip_roll: -0.0391, r_hip_pitch: 0.4309, r_knee: 0.7499, r_ankle_pitch: 0.2749,
    r_ankle_roll: 0.0552}
- beat: 10.875
  pose: {head_pan: 0.0069, head_tilt: -0.2575, l_shoulder_pitch: -0.0223, l_shoulder_roll: 0.2511, l_elbow: 1.8427, r_shoulder_pitch: -0.1286, r_shoulder_roll: -0.2414, r_elbow: 1.8764, l_hip_yaw: 0.0013,
    l_hip_roll: 0.0862, l_hip_pitch: 0.0746, l_knee: 0.6722, l_ankle_pitch: 0.5537, l_ankle_roll: -0.0719, r_hip_yaw: 0.0069, r_hip_roll: -0.0416, r_hip_pitch: 0.4318, r_knee: 0.7508, r_ankle_pitch: 0.2752,
    r_ankle_roll: 0.056}
- beat: 11
  pose: {head_pan: 0.0068, head_tilt: -0.2584, l_shoulder_pitch: -0.0173, l_shoulder_roll: 0.2493, l_elbow: 1.8421, r_shoulder_pitch: -0.1271, r_shoulder_roll: -0.2402, r_elbow: 1.8825, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0838, l_hip_pitch: 0.0748, l_knee: 0.6715, l_ankle_pitch: 0.5528, l_ankle_roll: -0.071, r_hip_yaw: 0.0044, r_hip_roll: -0.044, r_hip_pitch: 0.4319, r_knee: 0.7518, r_ankle_pitch: 0.2761,
    r_ankle_roll: 0.0568}
- beat: 11.125
  pose: {head_pan: 0.0068, head_tilt: -0.2602, l_shoulder_pitch: -0.0142, l_shoulder_roll: 0.2483, l_elbow: 1.8396, r_shoulder_pitch: -0.1295, r_shoulder_roll: -0.2349, r_elbow: 1.8845, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0815, l_hip_pitch: 0.0738, l_knee: 0.6708, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0703, r_hip_yaw: 0.001, r_hip_roll: -0.0462, r_hip_pitch: 0.4308, r_knee: 0.7535, r_ankle_pitch: 0.278,
    r_ankle_roll: 0.0575}
- beat: 11.25
  pose: {head_pan: 0.0066, head_tilt: -0.2623, l_shoulder_pitch: -0.0132, l_shoulder_roll: 0.2478, l_elbow: 1.8358, r_shoulder_pitch: -0.1357, r_shoulder_roll: -0.2276, r_elbow: 1.8843, l_hip_yaw: -0.0084,
    l_hip_roll: 0.0794, l_hip_pitch: 0.0719, l_knee: 0.6701, l_ankle_pitch: 0.5519, l_ankle_roll: -0.0697, r_hip_yaw: -0.0025, r_hip_roll: -0.0483, r_hip_pitch: 0.429, r_knee: 0.7557, r_ankle_pitch: 0.2805,
    r_ankle_roll: 0.0582}
- beat: 11.375
  pose: {head_pan: 0.0063, head_tilt: -0.2643, l_shoulder_pitch: -0.0134, l_shoulder_roll: 0.2474, l_elbow: 1.8319, r_shoulder_pitch: -0.1429, r_shoulder_roll: -0.221, r_elbow: 1.8838, l_hip_yaw: -0.0115,
    l_hip_roll: 0.0775, l_hip_pitch: 0.0699, l_knee: 0.6694, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0692, r_hip_yaw: -0.0054, r_hip_roll: -0.0502, r_hip_pitch: 0.4273, r_knee: 0.7578, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0587}
- beat: 11.5
  pose: {head_pan: 0.0063, head_tilt: -0.2656, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.2469, l_elbow: 1.8295, r_shoulder_pitch: -0.1472, r_shoulder_roll: -0.2164, r_elbow: 1.8833, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0756, l_hip_pitch: 0.0683, l_knee: 0.6686, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0686, r_hip_yaw: -0.007, r_hip_roll: -0.0522, r_hip_pitch: 0.4264, r_knee: 0.7596, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0593}
- beat: 11.625
  pose: {head_pan: 0.0069, head_tilt: -0.2662, l_shoulder_pitch: -0.0156, l_shoulder_roll: 0.2458, l_elbow: 1.8299, r_shoulder_pitch: -0.1456, r_shoulder_roll: -0.213, r_elbow: 1.8822, l_hip_yaw: -0.0133,
    l_hip_roll: 0.0732, l_hip_pitch: 0.0672, l_knee: 0.6676, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0678, r_hip_yaw: -0.007, r_hip_roll: -0.0545, r_hip_pitch: 0.4266, r_knee: 0.7613, r_ankle_pitch: 0.2857,
    r_ankle_roll: 0.0601}
- beat: 11.75
  pose: {head_pan: 0.008, head_tilt: -0.2666, l_shoulder_pitch: -0.0177, l_shoulder_roll: 0.244, l_elbow: 1.832, r_shoulder_pitch: -0.141, r_shoulder_roll: -0.2098, r_elbow: 1.8808, l_hip_yaw: -0.0123,
    l_hip_roll: 0.0706, l_hip_pitch: 0.0662, l_knee: 0.6664, l_ankle_pitch: 0.5508, l_ankle_roll: -0.0669, r_hip_yaw: -0.006, r_hip_roll: -0.0572, r_hip_pitch: 0.4274, r_knee: 0.7632, r_ankle_pitch: 0.2865,
    r_ankle_roll: 0.061}
- beat: 11.875
  pose: {head_pan: 0.0092, head_tilt: -0.2675, l_shoulder_pitch: -0.0207, l_shoulder_roll: 0.2423, l_elbow: 1.8357, r_shoulder_pitch: -0.1376, r_shoulder_roll: -0.2073, r_elbow: 1.8799, l_hip_yaw: -0.0108,
    l_hip_roll: 0.0679, l_hip_pitch: 0.0646, l_knee: 0.6651, l_ankle_pitch: 0.5506, l_ankle_roll: -0.066, r_hip_yaw: -0.0044, r_hip_roll: -0.0599, r_hip_pitch: 0.428, r_knee: 0.7652, r_ankle_pitch: 0.2874,
    r_ankle_roll: 0.0619}
- beat: 12
  pose: {head_pan: 0.0103, head_tilt: -0.2688, l_shoulder_pitch: -0.0243, l_shoulder_roll: 0.2415, l_elbow: 1.8413, r_shoulder_pitch: -0.1362, r_shoulder_roll: -0.2065, r_elbow: 1.8804, l_hip_yaw: -0.0092,
    l_hip_roll: 0.0652, l_hip_pitch: 0.0627, l_knee: 0.6637, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0651, r_hip_yaw: -0.0027, r_hip_roll: -0.0625, r_hip_pitch: 0.4284, r_knee: 0.7675, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0628}
- beat: 12.125
  pose: {head_pan: 0.0109, head_tilt: -0.27, l_shoulder_pitch: -0.0279, l_shoulder_roll: 0.241, l_elbow: 1.8491, r_shoulder_pitch: -0.1356, r_shoulder_roll: -0.207, r_elbow: 1.8831, l_hip_yaw: -0.0079,
    l_hip_roll: 0.0628, l_hip_pitch: 0.0611, l_knee: 0.6626, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0643, r_hip_yaw: -0.0014, r_hip_roll: -0.0649, r_hip_pitch: 0.4288, r_knee: 0.7695, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0637}
- beat: 12.25
  pose: {head_pan: 0.0111, head_tilt: -0.2707, l_shoulder_pitch: -0.0303, l_shoulder_roll: 0.2402, l_elbow: 1.8576, r_shoulder_pitch: -0.1352, r_shoulder_roll: -0.2068, r_elbow: 1.8885, l_hip_yaw: -0.0071,
    l_hip_roll: 0.0608, l_hip_pitch: 0.0602, l_knee: 0.6616, l_ankle_pitch: 0.5502, l_ankle_roll: -0.0636, r_hip_yaw: -0.0005, r_hip_roll: -0.0669, r_hip_pitch: 0.4293, r_knee: 0.7709, r_ankle_pitch: 0.2904,
    r_ankle_roll: 0.0644}
- beat: 12.375
  pose: {head_pan: 0.0109, head_tilt: -0.2707, l_shoulder_pitch: -0.0318, l_shoulder_roll: 0.2398, l_elbow: 1.8665, r_shoulder_pitch: -0.1351, r_shoulder_roll: -0.2053, r_elbow: 1.895, l_hip_yaw: -0.0066,
    l_hip_roll: 0.0592, l_hip_pitch: 0.0598, l_knee: 0.6608, l_ankle_pitch: 0.5499, l_ankle_roll: -0.063, r_hip_yaw: -0.0, r_hip_roll: -0.0686, r_hip_pitch: 0.43, r_knee: 0.772, r_ankle_pitch: 0.2908, r_ankle_roll: 0.065}
- beat: 12.5
  pose: {head_pan: 0.0108, head_tilt: -0.2706, l_shoulder_pitch: -0.0324, l_shoulder_roll: 0.2402, l_elbow: 1.8753, r_shoulder_pitch: -0.1346, r_shoulder_roll: -0.2033, r_elbow: 1.9006, l_hip_yaw: -0.0062,
    l_hip_roll: 0.0576, l_hip_pitch: 0.0595, l_knee: 0.6601, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0625, r_hip_yaw: 0.0003, r_hip_roll: -0.0702, r_hip_pitch: 0.4306, r_knee: 0.7729, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0655}
- beat: 12.625
  pose: {head_pan: 0.0108, head_tilt: -0.2705, l_shoulder_pitch: -0.0315, l_shoulder_roll: 0.2405, l_elbow: 1.883, r_shoulder_pitch: -0.1321, r_shoulder_roll: -0.2017, r_elbow: 1.9039, l_hip_yaw: -0.006,
    l_hip_roll: 0.0562, l_hip_pitch: 0.0594, l_knee: 0.6595, l_ankle_pitch: 0.5491, l_ankle_roll: -0.062, r_hip_yaw: 0.0005, r_hip_roll: -0.0716, r_hip_pitch: 0.4312, r_knee: 0.7737, r_ankle_pitch: 0.2915,
    r_ankle_roll: 0.0659}
- beat: 12.75
  pose: {head_pan: 0.0108, head_tilt: -0.2703, l_shoulder_pitch: -0.0291, l_shoulder_roll: 0.2388, l_elbow: 1.8888, r_shoulder_pitch: -0.1269, r_shoulder_roll: -0.201, r_elbow: 1.9056, l_hip_yaw: -0.0056,
    l_hip_roll: 0.0551, l_hip_pitch: 0.0595, l_knee: 0.6591, l_ankle_pitch: 0.5488, l_ankle_roll: -0.0616, r_hip_yaw: 0.0009, r_hip_roll: -0.0727, r_hip_pitch: 0.4318, r_knee: 0.7741, r_ankle_pitch: 0.2914,
    r_ankle_roll: 0.0663}
- beat: 12.875
  pose: {head_pan: 0.0109, head_tilt: -0.27, l_shoulder_pitch: -0.0256, l_shoulder_roll: 0.2358, l_elbow: 1.8936, r_shoulder_pitch: -0.1194, r_shoulder_roll: -0.2008, r_elbow: 1.907, l_hip_yaw: -0.0047,
    l_hip_roll: 0.0543, l_hip_pitch: 0.0598, l_knee: 0.6589, l_ankle_pitch: 0.5485, l_ankle_roll: -0.0613, r_hip_yaw: 0.0017, r_hip_roll: -0.0735, r_hip_pitch: 0.4326, r_knee: 0.7742, r_ankle_pitch: 0.291,
    r_ankle_roll: 0.0666}
- beat: 13
  pose: {head_pan: 0.0111, head_tilt: -0.2699, l_shoulder_pitch: -0.0219, l_shoulder_roll: 0.2332, l_elbow: 1.899, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.2011, r_elbow: 1.9101, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0537, l_hip_pitch: 0.0602, l_knee: 0.6587, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0611, r_hip_yaw: 0.0028, r_hip_roll: -0.0741, r_hip_pitch: 0.4334, r_knee: 0.7742, r_ankle_pitch: 0.2905,
    r_ankle_roll: 0.0669}
- beat: 13.125
  pose: {head_pan: 0.0112, head_tilt: -0.2705, l_shoulder_pitch: -0.0186, l_shoulder_roll: 0.2328, l_elbow: 1.9066, r_shoulder_pitch: -0.1028, r_shoulder_roll: -0.2018, r_elbow: 1.9165, l_hip_yaw: -0.003,
    l_hip_roll: 0.0532, l_hip_pitch: 0.0604, l_knee: 0.6586, l_ankle_pitch: 0.548, l_ankle_roll: -0.0609, r_hip_yaw: 0.0034, r_hip_roll: -0.0746, r_hip_pitch: 0.4339, r_knee: 0.7743, r_ankle_pitch: 0.2901,
    r_ankle_roll: 0.0671}
- beat: 13.25
  pose: {head_pan: 0.011, head_tilt: -0.2717, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.2341, l_elbow: 1.9184, r_shoulder_pitch: -0.0944, r_shoulder_roll: -0.2029, r_elbow: 1.9258, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0526, l_hip_pitch: 0.0609, l_knee: 0.6585, l_ankle_pitch: 0.5477, l_ankle_roll: -0.0607, r_hip_yaw: 0.0031, r_hip_roll: -0.0752, r_hip_pitch: 0.4343, r_knee: 0.7743, r_ankle_pitch: 0.2899,
    r_ankle_roll: 0.0673}
- beat: 13.375
  pose: {head_pan: 0.0104, head_tilt: -0.2729, l_shoulder_pitch: -0.0144, l_shoulder_roll: 0.2358, l_elbow: 1.9356, r_shoulder_pitch: -0.0853, r_shoulder_roll: -0.2047, r_elbow: 1.9379, l_hip_yaw: -0.0044,
    l_hip_roll: 0.0521, l_hip_pitch: 0.0618, l_knee: 0.6585, l_ankle_pitch: 0.5471, l_ankle_roll: -0.0605, r_hip_yaw: 0.0019, r_hip_roll: -0.0757, r_hip_pitch: 0.4347, r_knee: 0.774, r_ankle_pitch: 0.2897,
    r_ankle_roll: 0.0675}
- beat: 13.5
  pose: {head_pan: 0.0098, head_tilt: -0.2737, l_shoulder_pitch: -0.0134, l_shoulder_roll: 0.2368, l_elbow: 1.9565, r_shoulder_pitch: -0.0754, r_shoulder_roll: -0.2071, r_elbow: 1.953, l_hip_yaw: -0.0063,
    l_hip_roll: 0.0517, l_hip_pitch: 0.0631, l_knee: 0.6586, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0603, r_hip_yaw: -0.0001, r_hip_roll: -0.0761, r_hip_pitch: 0.435, r_knee: 0.7734, r_ankle_pitch: 0.2894,
    r_ankle_roll: 0.0676}
- beat: 13.625
  pose: {head_pan: 0.0093, head_tilt: -0.2742, l_shoulder_pitch: -0.0121, l_shoulder_roll: 0.2369, l_elbow: 1.9775, r_shoulder_pitch: -0.0661, r_shoulder_roll: -0.2097, r_elbow: 1.9699, l_hip_yaw: -0.0086,
    l_hip_roll: 0.0514, l_hip_pitch: 0.0646, l_knee: 0.6588, l_ankle_pitch: 0.5458, l_ankle_roll: -0.0602, r_hip_yaw: -0.0024, r_hip_roll: -0.0764, r_hip_pitch: 0.4351, r_knee: 0.7728, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0678}
- beat: 13.75
  pose: {head_pan: 0.0091, head_tilt: -0.2748, l_shoulder_pitch: -0.0094, l_shoulder_roll: 0.2364, l_elbow: 1.9963, r_shoulder_pitch: -0.0592, r_shoulder_roll: -0.212, r_elbow: 1.9874, l_hip_yaw: -0.0107,
    l_hip_roll: 0.051, l_hip_pitch: 0.0657, l_knee: 0.6589, l_ankle_pitch: 0.5452, l_ankle_roll: -0.06, r_hip_yaw: -0.0046, r_hip_roll: -0.0768, r_hip_pitch: 0.4352, r_knee: 0.7724, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0679}
- beat: 13.875
  pose: {head_pan: 0.009, head_tilt: -0.2759, l_shoulder_pitch: -0.0058, l_shoulder_roll: 0.2351, l_elbow: 2.0134, r_shoulder_pitch: -0.0545, r_shoulder_roll: -0.2139, r_elbow: 2.0052, l_hip_yaw: -0.0123,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0663, l_knee: 0.6589, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0598, r_hip_yaw: -0.0062, r_hip_roll: -0.0771, r_hip_pitch: 0.4351, r_knee: 0.7722, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0681}
- beat: 14
  pose: {head_pan: 0.0089, head_tilt: -0.2773, l_shoulder_pitch: -0.0022, l_shoulder_roll: 0.2327, l_elbow: 2.0294, r_shoulder_pitch: -0.0497, r_shoulder_roll: -0.2153, r_elbow: 2.0226, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0665, l_knee: 0.659, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0597, r_hip_yaw: -0.0071, r_hip_roll: -0.0773, r_hip_pitch: 0.4349, r_knee: 0.7721, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0682}
- beat: 14.125
  pose: {head_pan: 0.0087, head_tilt: -0.279, l_shoulder_pitch: 0.0008, l_shoulder_roll: 0.2294, l_elbow: 2.0439, r_shoulder_pitch: -0.0431, r_shoulder_roll: -0.2161, r_elbow: 2.037, l_hip_yaw: -0.0137,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0667, l_knee: 0.6592, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0597, r_hip_yaw: -0.0075, r_hip_roll: -0.0773, r_hip_pitch: 0.4348, r_knee: 0.7719, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0683}
- beat: 14.25
  pose: {head_pan: 0.0086, head_tilt: -0.2804, l_shoulder_pitch: 0.0037, l_shoulder_roll: 0.2263, l_elbow: 2.0575, r_shoulder_pitch: -0.0361, r_shoulder_roll: -0.2164, r_elbow: 2.0481, l_hip_yaw: -0.0143,
    l_hip_roll: 0.0506, l_hip_pitch: 0.0671, l_knee: 0.6594, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0597, r_hip_yaw: -0.0082, r_hip_roll: -0.0772, r_hip_pitch: 0.4347, r_knee: 0.7716, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0683}
- beat: 14.375
  pose: {head_pan: 0.0084, head_tilt: -0.2817, l_shoulder_pitch: 0.0069, l_shoulder_roll: 0.2242, l_elbow: 2.0712, r_shoulder_pitch: -0.0307, r_shoulder_roll: -0.2167, r_elbow: 2.0576, l_hip_yaw: -0.0151,
    l_hip_roll: 0.0508, l_hip_pitch: 0.0676, l_knee: 0.6596, l_ankle_pitch: 0.5444, l_ankle_roll: -0.0597, r_hip_yaw: -0.009, r_hip_roll: -0.077, r_hip_pitch: 0.4346, r_knee: 0.7712, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0682}
- beat: 14.5
  pose: {head_pan: 0.0082, head_tilt: -0.2829, l_shoulder_pitch: 0.0102, l_shoulder_roll: 0.2233, l_elbow: 2.0853, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.2174, r_elbow: 2.0671, l_hip_yaw: -0.016,
    l_hip_roll: 0.051, l_hip_pitch: 0.0682, l_knee: 0.6598, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0597, r_hip_yaw: -0.01, r_hip_roll: -0.0768, r_hip_pitch: 0.4346, r_knee: 0.7708, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0682}
- beat: 14.625
  pose: {head_pan: 0.008, head_tilt: -0.2842, l_shoulder_pitch: 0.0132, l_shoulder_roll: 0.2235, l_elbow: 2.0983, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.2186, r_elbow: 2.0767, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0511, l_hip_pitch: 0.0689, l_knee: 0.6599, l_ankle_pitch: 0.544, l_ankle_roll: -0.0597, r_hip_yaw: -0.0109, r_hip_roll: -0.0767, r_hip_pitch: 0.4346, r_knee: 0.7704, r_ankle_pitch: 0.2887,
    r_ankle_roll: 0.0682}
- beat: 14.75
  pose: {head_pan: 0.0078, head_tilt: -0.2853, l_shoulder_pitch: 0.0156, l_shoulder_roll: 0.224, l_elbow: 2.1091, r_shoulder_pitch: -0.0241, r_shoulder_roll: -0.2202, r_elbow: 2.0861, l_hip_yaw: -0.0178,
    l_hip_roll: 0.0511, l_hip_pitch: 0.0695, l_knee: 0.66, l_ankle_pitch: 0.5438, l_ankle_roll: -0.0597, r_hip_yaw: -0.0118, r_hip_roll: -0.0767, r_hip_pitch: 0.4347, r_knee: 0.7701, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0682}
- beat: 14.875
  pose: {head_pan: 0.0077, head_tilt: -0.2864, l_shoulder_pitch: 0.0178, l_shoulder_roll: 0.2244, l_elbow: 2.118, r_shoulder_pitch: -0.0216, r_shoulder_roll: -0.2218, r_elbow: 2.0944, l_hip_yaw: -0.0185,
    l_hip_roll: 0.051, l_hip_pitch: 0.0701, l_knee: 0.66, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0597, r_hip_yaw: -0.0125, r_hip_roll: -0.0768, r_hip_pitch: 0.4349, r_knee: 0.7698, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0683}
- beat: 15
  pose: {head_pan: 0.0077, head_tilt: -0.2872, l_shoulder_pitch: 0.0198, l_shoulder_roll: 0.2246, l_elbow: 2.1254, r_shoulder_pitch: -0.019, r_shoulder_roll: -0.2229, r_elbow: 2.1003, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0705, l_knee: 0.66, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0596, r_hip_yaw: -0.0129, r_hip_roll: -0.077, r_hip_pitch: 0.4352, r_knee: 0.7697, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0683}
- beat: 15.125
  pose: {head_pan: 0.0078, head_tilt: -0.2881, l_shoulder_pitch: 0.0213, l_shoulder_roll: 0.2248, l_elbow: 2.1309, r_shoulder_pitch: -0.0172, r_shoulder_roll: -0.2233, r_elbow: 2.1024, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0707, l_knee: 0.6599, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0595, r_hip_yaw: -0.0129, r_hip_roll: -0.0773, r_hip_pitch: 0.4354, r_knee: 0.7697, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0684}
- beat: 15.25
  pose: {head_pan: 0.008, head_tilt: -0.2888, l_shoulder_pitch: 0.0222, l_shoulder_roll: 0.2253, l_elbow: 2.1348, r_shoulder_pitch: -0.0165, r_shoulder_roll: -0.2233, r_elbow: 2.1015, l_hip_yaw: -0.0185,
    l_hip_roll: 0.0503, l_hip_pitch: 0.0707, l_knee: 0.6598, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0594, r_hip_yaw: -0.0126, r_hip_roll: -0.0775, r_hip_pitch: 0.4356, r_knee: 0.7698, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0685}
- beat: 15.375
  pose: {head_pan: 0.0082, head_tilt: -0.2895, l_shoulder_pitch: 0.023, l_shoulder_roll: 0.2262, l_elbow: 2.138, r_shoulder_pitch: -0.0164, r_shoulder_roll: -0.2231, r_elbow: 2.0995, l_hip_yaw: -0.0181,
    l_hip_roll: 0.0501, l_hip_pitch: 0.0706, l_knee: 0.6596, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0593, r_hip_yaw: -0.0122, r_hip_roll: -0.0777, r_hip_pitch: 0.4358, r_knee: 0.77, r_ankle_pitch: 0.2881,
    r_ankle_roll: 0.0686}
- beat: 15.5
  pose: {head_pan: 0.0083, head_tilt: -0.29, l_shoulder_pitch: 0.0239, l_shoulder_roll: 0.2274, l_elbow: 2.1412, r_shoulder_pitch: -0.017, r_shoulder_roll: -0.2228, r_elbow: 2.0978, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0705, l_knee: 0.6595, l_ankle_pitch: 0.543, l_ankle_roll: -0.0592, r_hip_yaw: -0.0119, r_hip_roll: -0.078, r_hip_pitch: 0.436, r_knee: 0.7702, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0687}
- beat: 15.625
  pose: {head_pan: 0.0085, head_tilt: -0.2902, l_shoulder_pitch: 0.0246, l_shoulder_roll: 0.2286, l_elbow: 2.1443, r_shoulder_pitch: -0.0186, r_shoulder_roll: -0.2223, r_elbow: 2.0969, l_hip_yaw: -0.0175,
    l_hip_roll: 0.0495, l_hip_pitch: 0.0703, l_knee: 0.6593, l_ankle_pitch: 0.543, l_ankle_roll: -0.0592, r_hip_yaw: -0.0116, r_hip_roll: -0.0782, r_hip_pitch: 0.4361, r_knee: 0.7704, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0687}
- beat: 15.75
  pose: {head_pan: 0.0085, head_tilt: -0.2903, l_shoulder_pitch: 0.0249, l_shoulder_roll: 0.2297, l_elbow: 2.1473, r_shoulder_pitch: -0.0213, r_shoulder_roll: -0.2216, r_elbow: 2.0968, l_hip_yaw: -0.0172,
    l_hip_roll: 0.0494, l_hip_pitch: 0.07, l_knee: 0.6592, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0592, r_hip_yaw: -0.0113, r_hip_roll: -0.0784, r_hip_pitch: 0.4361, r_knee: 0.7706, r_ankle_pitch: 0.2885,
    r_ankle_roll: 0.0688}
- beat: 15.875
  pose: {head_pan: 0.0085, head_tilt: -0.2905, l_shoulder_pitch: 0.0246, l_shoulder_roll: 0.2307, l_elbow: 2.15, r_shoulder_pitch: -0.0247, r_shoulder_roll: -0.2212, r_elbow: 2.0972, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0696, l_knee: 0.6591, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0592, r_hip_yaw: -0.011, r_hip_roll: -0.0784, r_hip_pitch: 0.436, r_knee: 0.7709, r_ankle_pitch: 0.2887,
    r_ankle_roll: 0.0688}
- beat: 16
  pose: {head_pan: 0.0084, head_tilt: -0.2909, l_shoulder_pitch: 0.024, l_shoulder_roll: 0.2318, l_elbow: 2.1526, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.2212, r_elbow: 2.0982, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0494, l_hip_pitch: 0.069, l_knee: 0.659, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0592, r_hip_yaw: -0.0105, r_hip_roll: -0.0784, r_hip_pitch: 0.4357, r_knee: 0.7712, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0687}
