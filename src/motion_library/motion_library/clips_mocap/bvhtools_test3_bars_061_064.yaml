# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_061_064
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 61-64, slowed to 40% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0079, head_tilt: -0.139, l_shoulder_pitch: 0.0613, l_shoulder_roll: 0.103, l_elbow: 0.3335, r_shoulder_pitch: -0.2746, r_shoulder_roll: -0.3887, r_elbow: 1.1198, l_hip_yaw: -0.0076,
    l_hip_roll: 0.0426, l_hip_pitch: 0.0561, l_knee: 0.6532, l_ankle_pitch: 0.5517, l_ankle_roll: -0.0521, r_hip_yaw: -0.0018, r_hip_roll: -0.0853, r_hip_pitch: 0.432, r_knee: 0.7779, r_ankle_pitch: 0.3004,
    r_ankle_roll: 0.076}
- beat: 0.125
  pose: {head_pan: 0.0072, head_tilt: -0.1405, l_shoulder_pitch: 0.0525, l_shoulder_roll: 0.1131, l_elbow: 0.305, r_shoulder_pitch: -0.2737, r_shoulder_roll: -0.382, r_elbow: 1.111, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0429, l_hip_pitch: 0.0546, l_knee: 0.6527, l_ankle_pitch: 0.5522, l_ankle_roll: -0.0525, r_hip_yaw: -0.0024, r_hip_roll: -0.085, r_hip_pitch: 0.4311, r_knee: 0.7791, r_ankle_pitch: 0.3019,
    r_ankle_roll: 0.0755}
- beat: 0.25
  pose: {head_pan: 0.0061, head_tilt: -0.1432, l_shoulder_pitch: 0.0342, l_shoulder_roll: 0.1301, l_elbow: 0.2688, r_shoulder_pitch: -0.2739, r_shoulder_roll: -0.3722, r_elbow: 1.099, l_hip_yaw: -0.0096,
    l_hip_roll: 0.0435, l_hip_pitch: 0.0521, l_knee: 0.6519, l_ankle_pitch: 0.553, l_ankle_roll: -0.0533, r_hip_yaw: -0.0036, r_hip_roll: -0.0844, r_hip_pitch: 0.4295, r_knee: 0.781, r_ankle_pitch: 0.3046,
    r_ankle_roll: 0.0748}
- beat: 0.375
  pose: {head_pan: 0.0043, head_tilt: -0.1486, l_shoulder_pitch: -0.0075, l_shoulder_roll: 0.1537, l_elbow: 0.2549, r_shoulder_pitch: -0.2787, r_shoulder_roll: -0.3617, r_elbow: 1.0876, l_hip_yaw: -0.0124,
    l_hip_roll: 0.0441, l_hip_pitch: 0.0482, l_knee: 0.6506, l_ankle_pitch: 0.5542, l_ankle_roll: -0.0541, r_hip_yaw: -0.0062, r_hip_roll: -0.0839, r_hip_pitch: 0.4267, r_knee: 0.784, r_ankle_pitch: 0.3089,
    r_ankle_roll: 0.074}
- beat: 0.5
  pose: {head_pan: 0.0022, head_tilt: -0.1581, l_shoulder_pitch: -0.0857, l_shoulder_roll: 0.1717, l_elbow: 0.3064, r_shoulder_pitch: -0.2894, r_shoulder_roll: -0.355, r_elbow: 1.0801, l_hip_yaw: -0.0176,
    l_hip_roll: 0.0438, l_hip_pitch: 0.0435, l_knee: 0.6491, l_ankle_pitch: 0.5556, l_ankle_roll: -0.0545, r_hip_yaw: -0.0112, r_hip_roll: -0.0843, r_hip_pitch: 0.4227, r_knee: 0.7877, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0738}
- beat: 0.625
  pose: {head_pan: 0.0005, head_tilt: -0.1672, l_shoulder_pitch: -0.1645, l_shoulder_roll: 0.181, l_elbow: 0.3617, r_shoulder_pitch: -0.3009, r_shoulder_roll: -0.3549, r_elbow: 1.0705, l_hip_yaw: -0.0216,
    l_hip_roll: 0.0423, l_hip_pitch: 0.0396, l_knee: 0.6474, l_ankle_pitch: 0.5568, l_ankle_roll: -0.0541, r_hip_yaw: -0.0151, r_hip_roll: -0.0858, r_hip_pitch: 0.4199, r_knee: 0.7911, r_ankle_pitch: 0.3201,
    r_ankle_roll: 0.0742}
- beat: 0.75
  pose: {head_pan: -0.0004, head_tilt: -0.1732, l_shoulder_pitch: -0.2085, l_shoulder_roll: 0.184, l_elbow: 0.3935, r_shoulder_pitch: -0.312, r_shoulder_roll: -0.3595, r_elbow: 1.0625, l_hip_yaw: -0.0239,
    l_hip_roll: 0.0406, l_hip_pitch: 0.0375, l_knee: 0.6461, l_ankle_pitch: 0.5573, l_ankle_roll: -0.0534, r_hip_yaw: -0.0173, r_hip_roll: -0.0875, r_hip_pitch: 0.4186, r_knee: 0.7933, r_ankle_pitch: 0.3232,
    r_ankle_roll: 0.0749}
- beat: 0.875
  pose: {head_pan: -0.0009, head_tilt: -0.177, l_shoulder_pitch: -0.2268, l_shoulder_roll: 0.1843, l_elbow: 0.4102, r_shoulder_pitch: -0.322, r_shoulder_roll: -0.364, r_elbow: 1.0608, l_hip_yaw: -0.0259,
    l_hip_roll: 0.0394, l_hip_pitch: 0.0364, l_knee: 0.6455, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0529, r_hip_yaw: -0.0192, r_hip_roll: -0.0888, r_hip_pitch: 0.4177, r_knee: 0.7945, r_ankle_pitch: 0.325,
    r_ankle_roll: 0.0755}
- beat: 1
  pose: {head_pan: -0.0011, head_tilt: -0.1795, l_shoulder_pitch: -0.2347, l_shoulder_roll: 0.1841, l_elbow: 0.4186, r_shoulder_pitch: -0.3291, r_shoulder_roll: -0.3671, r_elbow: 1.0615, l_hip_yaw: -0.0273,
    l_hip_roll: 0.0386, l_hip_pitch: 0.0358, l_knee: 0.6453, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0525, r_hip_yaw: -0.0207, r_hip_roll: -0.0896, r_hip_pitch: 0.417, r_knee: 0.7951, r_ankle_pitch: 0.326,
    r_ankle_roll: 0.0758}
- beat: 1.125
  pose: {head_pan: -0.0013, head_tilt: -0.1821, l_shoulder_pitch: -0.2392, l_shoulder_roll: 0.1837, l_elbow: 0.4236, r_shoulder_pitch: -0.3375, r_shoulder_roll: -0.3706, r_elbow: 1.0649, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0378, l_hip_pitch: 0.0353, l_knee: 0.6451, l_ankle_pitch: 0.5575, l_ankle_roll: -0.0522, r_hip_yaw: -0.0224, r_hip_roll: -0.0905, r_hip_pitch: 0.4162, r_knee: 0.7957, r_ankle_pitch: 0.3271,
    r_ankle_roll: 0.0762}
- beat: 1.25
  pose: {head_pan: -0.0016, head_tilt: -0.1864, l_shoulder_pitch: -0.243, l_shoulder_roll: 0.1827, l_elbow: 0.4278, r_shoulder_pitch: -0.3528, r_shoulder_roll: -0.377, r_elbow: 1.0736, l_hip_yaw: -0.0321,
    l_hip_roll: 0.0363, l_hip_pitch: 0.0346, l_knee: 0.6448, l_ankle_pitch: 0.5574, l_ankle_roll: -0.0515, r_hip_yaw: -0.0254, r_hip_roll: -0.092, r_hip_pitch: 0.415, r_knee: 0.7966, r_ankle_pitch: 0.3287,
    r_ankle_roll: 0.0769}
- beat: 1.375
  pose: {head_pan: -0.0018, head_tilt: -0.1922, l_shoulder_pitch: -0.2398, l_shoulder_roll: 0.1803, l_elbow: 0.4259, r_shoulder_pitch: -0.3775, r_shoulder_roll: -0.3881, r_elbow: 1.0947, l_hip_yaw: -0.0363,
    l_hip_roll: 0.0342, l_hip_pitch: 0.0346, l_knee: 0.6445, l_ankle_pitch: 0.5569, l_ankle_roll: -0.0506, r_hip_yaw: -0.0295, r_hip_roll: -0.0941, r_hip_pitch: 0.4139, r_knee: 0.7974, r_ankle_pitch: 0.3303,
    r_ankle_roll: 0.0779}
- beat: 1.5
  pose: {head_pan: -0.0022, head_tilt: -0.1957, l_shoulder_pitch: -0.2304, l_shoulder_roll: 0.1753, l_elbow: 0.431, r_shoulder_pitch: -0.4051, r_shoulder_roll: -0.4027, r_elbow: 1.1279, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0322, l_hip_pitch: 0.0371, l_knee: 0.6443, l_ankle_pitch: 0.5556, l_ankle_roll: -0.0496, r_hip_yaw: -0.033, r_hip_roll: -0.0961, r_hip_pitch: 0.4149, r_knee: 0.7967, r_ankle_pitch: 0.33,
    r_ankle_roll: 0.079}
- beat: 1.625
  pose: {head_pan: -0.0023, head_tilt: -0.1966, l_shoulder_pitch: -0.2287, l_shoulder_roll: 0.166, l_elbow: 0.4675, r_shoulder_pitch: -0.433, r_shoulder_roll: -0.4178, r_elbow: 1.1673, l_hip_yaw: -0.0424,
    l_hip_roll: 0.0302, l_hip_pitch: 0.0416, l_knee: 0.644, l_ankle_pitch: 0.5536, l_ankle_roll: -0.0485, r_hip_yaw: -0.0361, r_hip_roll: -0.0982, r_hip_pitch: 0.4175, r_knee: 0.795, r_ankle_pitch: 0.3284,
    r_ankle_roll: 0.0801}
- beat: 1.75
  pose: {head_pan: -0.0019, head_tilt: -0.1969, l_shoulder_pitch: -0.2386, l_shoulder_roll: 0.154, l_elbow: 0.5176, r_shoulder_pitch: -0.4563, r_shoulder_roll: -0.4297, r_elbow: 1.2054, l_hip_yaw: -0.0438,
    l_hip_roll: 0.0278, l_hip_pitch: 0.0446, l_knee: 0.6434, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0473, r_hip_yaw: -0.0378, r_hip_roll: -0.1006, r_hip_pitch: 0.4199, r_knee: 0.7942, r_ankle_pitch: 0.3274,
    r_ankle_roll: 0.0813}
- beat: 1.875
  pose: {head_pan: -0.0012, head_tilt: -0.197, l_shoulder_pitch: -0.2453, l_shoulder_roll: 0.1458, l_elbow: 0.545, r_shoulder_pitch: -0.4688, r_shoulder_roll: -0.4365, r_elbow: 1.2296, l_hip_yaw: -0.0437,
    l_hip_roll: 0.0262, l_hip_pitch: 0.0459, l_knee: 0.6429, l_ankle_pitch: 0.5513, l_ankle_roll: -0.0465, r_hip_yaw: -0.0379, r_hip_roll: -0.1022, r_hip_pitch: 0.4214, r_knee: 0.7941, r_ankle_pitch: 0.3269,
    r_ankle_roll: 0.0821}
- beat: 2
  pose: {head_pan: -0.0007, head_tilt: -0.197, l_shoulder_pitch: -0.2469, l_shoulder_roll: 0.1415, l_elbow: 0.5557, r_shoulder_pitch: -0.4748, r_shoulder_roll: -0.4401, r_elbow: 1.2432, l_hip_yaw: -0.0433,
    l_hip_roll: 0.0254, l_hip_pitch: 0.0466, l_knee: 0.6426, l_ankle_pitch: 0.5509, l_ankle_roll: -0.0461, r_hip_yaw: -0.0375, r_hip_roll: -0.103, r_hip_pitch: 0.4223, r_knee: 0.7941, r_ankle_pitch: 0.3265,
    r_ankle_roll: 0.0825}
- beat: 2.125
  pose: {head_pan: -0.0002, head_tilt: -0.1969, l_shoulder_pitch: -0.2401, l_shoulder_roll: 0.1394, l_elbow: 0.5532, r_shoulder_pitch: -0.478, r_shoulder_roll: -0.4434, r_elbow: 1.2548, l_hip_yaw: -0.0423,
    l_hip_roll: 0.0249, l_hip_pitch: 0.0473, l_knee: 0.6424, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0459, r_hip_yaw: -0.0365, r_hip_roll: -0.1035, r_hip_pitch: 0.4234, r_knee: 0.7939, r_ankle_pitch: 0.3258,
    r_ankle_roll: 0.0827}
- beat: 2.25
  pose: {head_pan: 0.0006, head_tilt: -0.1967, l_shoulder_pitch: -0.2163, l_shoulder_roll: 0.1391, l_elbow: 0.5331, r_shoulder_pitch: -0.4798, r_shoulder_roll: -0.4489, r_elbow: 1.272, l_hip_yaw: -0.0398,
    l_hip_roll: 0.0245, l_hip_pitch: 0.0489, l_knee: 0.6423, l_ankle_pitch: 0.5498, l_ankle_roll: -0.0458, r_hip_yaw: -0.0342, r_hip_roll: -0.1039, r_hip_pitch: 0.4255, r_knee: 0.7932, r_ankle_pitch: 0.3239,
    r_ankle_roll: 0.0828}
- beat: 2.375
  pose: {head_pan: 0.0018, head_tilt: -0.1962, l_shoulder_pitch: -0.1479, l_shoulder_roll: 0.1473, l_elbow: 0.4698, r_shoulder_pitch: -0.4724, r_shoulder_roll: -0.4585, r_elbow: 1.2918, l_hip_yaw: -0.0343,
    l_hip_roll: 0.0246, l_hip_pitch: 0.0521, l_knee: 0.6427, l_ankle_pitch: 0.5484, l_ankle_roll: -0.046, r_hip_yaw: -0.0289, r_hip_roll: -0.1037, r_hip_pitch: 0.4296, r_knee: 0.7914, r_ankle_pitch: 0.3194,
    r_ankle_roll: 0.0824}
- beat: 2.5
  pose: {head_pan: 0.0028, head_tilt: -0.1955, l_shoulder_pitch: -0.0648, l_shoulder_roll: 0.1549, l_elbow: 0.4069, r_shoulder_pitch: -0.4468, r_shoulder_roll: -0.4753, r_elbow: 1.3084, l_hip_yaw: -0.0256,
    l_hip_roll: 0.0239, l_hip_pitch: 0.0553, l_knee: 0.6432, l_ankle_pitch: 0.5468, l_ankle_roll: -0.0459, r_hip_yaw: -0.0203, r_hip_roll: -0.1043, r_hip_pitch: 0.4348, r_knee: 0.7895, r_ankle_pitch: 0.3134,
    r_ankle_roll: 0.0825}
- beat: 2.625
  pose: {head_pan: 0.0044, head_tilt: -0.1953, l_shoulder_pitch: -0.0192, l_shoulder_roll: 0.1453, l_elbow: 0.372, r_shoulder_pitch: -0.4039, r_shoulder_roll: -0.495, r_elbow: 1.3268, l_hip_yaw: -0.0156,
    l_hip_roll: 0.0216, l_hip_pitch: 0.0561, l_knee: 0.6432, l_ankle_pitch: 0.5461, l_ankle_roll: -0.0448, r_hip_yaw: -0.0103, r_hip_roll: -0.1065, r_hip_pitch: 0.4391, r_knee: 0.7892, r_ankle_pitch: 0.3089,
    r_ankle_roll: 0.0835}
- beat: 2.75
  pose: {head_pan: 0.0065, head_tilt: -0.1949, l_shoulder_pitch: 0.0007, l_shoulder_roll: 0.1354, l_elbow: 0.3579, r_shoulder_pitch: -0.3605, r_shoulder_roll: -0.507, r_elbow: 1.3362, l_hip_yaw: -0.0093,
    l_hip_roll: 0.0184, l_hip_pitch: 0.0561, l_knee: 0.6427, l_ankle_pitch: 0.5454, l_ankle_roll: -0.0434, r_hip_yaw: -0.004, r_hip_roll: -0.1098, r_hip_pitch: 0.4419, r_knee: 0.79, r_ankle_pitch: 0.3067,
    r_ankle_roll: 0.0849}
- beat: 2.875
  pose: {head_pan: 0.0079, head_tilt: -0.1943, l_shoulder_pitch: 0.0067, l_shoulder_roll: 0.131, l_elbow: 0.3607, r_shoulder_pitch: -0.3321, r_shoulder_roll: -0.5112, r_elbow: 1.3367, l_hip_yaw: -0.0072,
    l_hip_roll: 0.0158, l_hip_pitch: 0.0562, l_knee: 0.6422, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0424, r_hip_yaw: -0.0019, r_hip_roll: -0.1124, r_hip_pitch: 0.4434, r_knee: 0.7908, r_ankle_pitch: 0.3058,
    r_ankle_roll: 0.0859}
- beat: 3
  pose: {head_pan: 0.0087, head_tilt: -0.1939, l_shoulder_pitch: 0.0085, l_shoulder_roll: 0.1291, l_elbow: 0.3661, r_shoulder_pitch: -0.3157, r_shoulder_roll: -0.5125, r_elbow: 1.3352, l_hip_yaw: -0.0068,
    l_hip_roll: 0.0142, l_hip_pitch: 0.0564, l_knee: 0.6419, l_ankle_pitch: 0.544, l_ankle_roll: -0.0418, r_hip_yaw: -0.0014, r_hip_roll: -0.1141, r_hip_pitch: 0.4441, r_knee: 0.7913, r_ankle_pitch: 0.3055,
    r_ankle_roll: 0.0866}
- beat: 3.125
  pose: {head_pan: 0.0093, head_tilt: -0.1935, l_shoulder_pitch: 0.009, l_shoulder_roll: 0.1276, l_elbow: 0.3738, r_shoulder_pitch: -0.3004, r_shoulder_roll: -0.5121, r_elbow: 1.3315, l_hip_yaw: -0.0071,
    l_hip_roll: 0.0126, l_hip_pitch: 0.0567, l_knee: 0.6416, l_ankle_pitch: 0.5434, l_ankle_roll: -0.0413, r_hip_yaw: -0.0017, r_hip_roll: -0.1157, r_hip_pitch: 0.4447, r_knee: 0.7918, r_ankle_pitch: 0.3054,
    r_ankle_roll: 0.0871}
- beat: 3.25
  pose: {head_pan: 0.0101, head_tilt: -0.1932, l_shoulder_pitch: 0.0093, l_shoulder_roll: 0.1254, l_elbow: 0.3872, r_shoulder_pitch: -0.2761, r_shoulder_roll: -0.5093, r_elbow: 1.3226, l_hip_yaw: -0.0083,
    l_hip_roll: 0.0101, l_hip_pitch: 0.0573, l_knee: 0.6412, l_ankle_pitch: 0.5423, l_ankle_roll: -0.0404, r_hip_yaw: -0.003, r_hip_roll: -0.1182, r_hip_pitch: 0.4453, r_knee: 0.7925, r_ankle_pitch: 0.3053,
    r_ankle_roll: 0.088}
- beat: 3.375
  pose: {head_pan: 0.0109, head_tilt: -0.1939, l_shoulder_pitch: 0.007, l_shoulder_roll: 0.1223, l_elbow: 0.4085, r_shoulder_pitch: -0.2431, r_shoulder_roll: -0.4993, r_elbow: 1.3016, l_hip_yaw: -0.0114,
    l_hip_roll: 0.0065, l_hip_pitch: 0.0576, l_knee: 0.6407, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0392, r_hip_yaw: -0.006, r_hip_roll: -0.1219, r_hip_pitch: 0.4454, r_knee: 0.794, r_ankle_pitch: 0.306,
    r_ankle_roll: 0.0893}
- beat: 3.5
  pose: {head_pan: 0.012, head_tilt: -0.1971, l_shoulder_pitch: -0.0095, l_shoulder_roll: 0.1205, l_elbow: 0.4475, r_shoulder_pitch: -0.2182, r_shoulder_roll: -0.4851, r_elbow: 1.2759, l_hip_yaw: -0.0154,
    l_hip_roll: 0.0023, l_hip_pitch: 0.0556, l_knee: 0.6396, l_ankle_pitch: 0.54, l_ankle_roll: -0.0379, r_hip_yaw: -0.0097, r_hip_roll: -0.1261, r_hip_pitch: 0.444, r_knee: 0.7972, r_ankle_pitch: 0.3088,
    r_ankle_roll: 0.0907}
- beat: 3.625
  pose: {head_pan: 0.0124, head_tilt: -0.2005, l_shoulder_pitch: -0.0328, l_shoulder_roll: 0.1192, l_elbow: 0.4964, r_shoulder_pitch: -0.2242, r_shoulder_roll: -0.481, r_elbow: 1.2759, l_hip_yaw: -0.0202,
    l_hip_roll: -0.0003, l_hip_pitch: 0.0535, l_knee: 0.6389, l_ankle_pitch: 0.5399, l_ankle_roll: -0.0371, r_hip_yaw: -0.0143, r_hip_roll: -0.1289, r_hip_pitch: 0.4417, r_knee: 0.7998, r_ankle_pitch: 0.3121,
    r_ankle_roll: 0.0916}
- beat: 3.75
  pose: {head_pan: 0.0124, head_tilt: -0.2031, l_shoulder_pitch: -0.048, l_shoulder_roll: 0.1186, l_elbow: 0.5355, r_shoulder_pitch: -0.2537, r_shoulder_roll: -0.4888, r_elbow: 1.3082, l_hip_yaw: -0.024,
    l_hip_roll: -0.0009, l_hip_pitch: 0.0524, l_knee: 0.6388, l_ankle_pitch: 0.5401, l_ankle_roll: -0.0368, r_hip_yaw: -0.018, r_hip_roll: -0.1295, r_hip_pitch: 0.4398, r_knee: 0.8007, r_ankle_pitch: 0.3142,
    r_ankle_roll: 0.0919}
- beat: 3.875
  pose: {head_pan: 0.0124, head_tilt: -0.2048, l_shoulder_pitch: -0.0582, l_shoulder_roll: 0.1193, l_elbow: 0.565, r_shoulder_pitch: -0.282, r_shoulder_roll: -0.5001, r_elbow: 1.3473, l_hip_yaw: -0.0262,
    l_hip_roll: -0.0007, l_hip_pitch: 0.0519, l_knee: 0.6388, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0368, r_hip_yaw: -0.0201, r_hip_roll: -0.1293, r_hip_pitch: 0.4386, r_knee: 0.8009, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.092}
- beat: 4
  pose: {head_pan: 0.0124, head_tilt: -0.2059, l_shoulder_pitch: -0.065, l_shoulder_roll: 0.1201, l_elbow: 0.5853, r_shoulder_pitch: -0.3015, r_shoulder_roll: -0.5088, r_elbow: 1.3764, l_hip_yaw: -0.0274,
    l_hip_roll: -0.0004, l_hip_pitch: 0.0516, l_knee: 0.6389, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0368, r_hip_yaw: -0.0213, r_hip_roll: -0.1291, r_hip_pitch: 0.4379, r_knee: 0.8009, r_ankle_pitch: 0.316,
    r_ankle_roll: 0.0919}
- beat: 4.125
  pose: {head_pan: 0.0124, head_tilt: -0.2069, l_shoulder_pitch: -0.0732, l_shoulder_roll: 0.1213, l_elbow: 0.6099, r_shoulder_pitch: -0.3235, r_shoulder_roll: -0.5197, r_elbow: 1.4117, l_hip_yaw: -0.0287,
    l_hip_roll: -0.0, l_hip_pitch: 0.0517, l_knee: 0.639, l_ankle_pitch: 0.5408, l_ankle_roll: -0.0369, r_hip_yaw: -0.0226, r_hip_roll: -0.1287, r_hip_pitch: 0.4373, r_knee: 0.8008, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0918}
- beat: 4.25
  pose: {head_pan: 0.0123, head_tilt: -0.2085, l_shoulder_pitch: -0.0883, l_shoulder_roll: 0.1236, l_elbow: 0.6556, r_shoulder_pitch: -0.3624, r_shoulder_roll: -0.5397, r_elbow: 1.4767, l_hip_yaw: -0.031,
    l_hip_roll: 0.0007, l_hip_pitch: 0.0521, l_knee: 0.6391, l_ankle_pitch: 0.5409, l_ankle_roll: -0.0371, r_hip_yaw: -0.0251, r_hip_roll: -0.128, r_hip_pitch: 0.4366, r_knee: 0.8002, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.0917}
- beat: 4.375
  pose: {head_pan: 0.0123, head_tilt: -0.211, l_shoulder_pitch: -0.1129, l_shoulder_roll: 0.1271, l_elbow: 0.7338, r_shoulder_pitch: -0.4247, r_shoulder_roll: -0.5729, r_elbow: 1.5869, l_hip_yaw: -0.0351,
    l_hip_roll: 0.0015, l_hip_pitch: 0.0538, l_knee: 0.6392, l_ankle_pitch: 0.5406, l_ankle_roll: -0.0372, r_hip_yaw: -0.0293, r_hip_roll: -0.1271, r_hip_pitch: 0.4362, r_knee: 0.7991, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0915}
- beat: 4.5
  pose: {head_pan: 0.0127, head_tilt: -0.213, l_shoulder_pitch: -0.1361, l_shoulder_roll: 0.1304, l_elbow: 0.8289, r_shoulder_pitch: -0.4829, r_shoulder_roll: -0.6038, r_elbow: 1.7059, l_hip_yaw: -0.0396,
    l_hip_roll: 0.0013, l_hip_pitch: 0.0567, l_knee: 0.639, l_ankle_pitch: 0.5394, l_ankle_roll: -0.0371, r_hip_yaw: -0.0341, r_hip_roll: -0.1274, r_hip_pitch: 0.4369, r_knee: 0.7979, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0916}
- beat: 4.625
  pose: {head_pan: 0.0133, head_tilt: -0.2135, l_shoulder_pitch: -0.1437, l_shoulder_roll: 0.1343, l_elbow: 0.9201, r_shoulder_pitch: -0.51, r_shoulder_roll: -0.6149, r_elbow: 1.7743, l_hip_yaw: -0.0429,
    l_hip_roll: 0.0015, l_hip_pitch: 0.0591, l_knee: 0.6393, l_ankle_pitch: 0.5384, l_ankle_roll: -0.0373, r_hip_yaw: -0.0375, r_hip_roll: -0.1271, r_hip_pitch: 0.4374, r_knee: 0.7967, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.0915}
- beat: 4.75
  pose: {head_pan: 0.0141, head_tilt: -0.2142, l_shoulder_pitch: -0.1425, l_shoulder_roll: 0.1394, l_elbow: 0.9928, r_shoulder_pitch: -0.5121, r_shoulder_roll: -0.6172, r_elbow: 1.8011, l_hip_yaw: -0.043,
    l_hip_roll: 0.0039, l_hip_pitch: 0.0582, l_knee: 0.6406, l_ankle_pitch: 0.5392, l_ankle_roll: -0.0382, r_hip_yaw: -0.0374, r_hip_roll: -0.1247, r_hip_pitch: 0.4355, r_knee: 0.7959, r_ankle_pitch: 0.3169,
    r_ankle_roll: 0.0905}
- beat: 4.875
  pose: {head_pan: 0.0148, head_tilt: -0.2142, l_shoulder_pitch: -0.1421, l_shoulder_roll: 0.1439, l_elbow: 1.041, r_shoulder_pitch: -0.4987, r_shoulder_roll: -0.6147, r_elbow: 1.8039, l_hip_yaw: -0.0415,
    l_hip_roll: 0.0065, l_hip_pitch: 0.0567, l_knee: 0.6418, l_ankle_pitch: 0.5404, l_ankle_roll: -0.0392, r_hip_yaw: -0.0357, r_hip_roll: -0.1221, r_hip_pitch: 0.4337, r_knee: 0.7953, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0895}
- beat: 5
  pose: {head_pan: 0.0152, head_tilt: -0.2138, l_shoulder_pitch: -0.1423, l_shoulder_roll: 0.147, l_elbow: 1.0702, r_shoulder_pitch: -0.4846, r_shoulder_roll: -0.6109, r_elbow: 1.7993, l_hip_yaw: -0.0401,
    l_hip_roll: 0.0083, l_hip_pitch: 0.0558, l_knee: 0.6427, l_ankle_pitch: 0.5412, l_ankle_roll: -0.0399, r_hip_yaw: -0.0342, r_hip_roll: -0.1203, r_hip_pitch: 0.4327, r_knee: 0.7948, r_ankle_pitch: 0.3161,
    r_ankle_roll: 0.0888}
- beat: 5.125
  pose: {head_pan: 0.0155, head_tilt: -0.2126, l_shoulder_pitch: -0.1418, l_shoulder_roll: 0.1503, l_elbow: 1.0987, r_shoulder_pitch: -0.4628, r_shoulder_roll: -0.6023, r_elbow: 1.7851, l_hip_yaw: -0.0385,
    l_hip_roll: 0.0103, l_hip_pitch: 0.0553, l_knee: 0.6437, l_ankle_pitch: 0.5418, l_ankle_roll: -0.0406, r_hip_yaw: -0.0325, r_hip_roll: -0.1182, r_hip_pitch: 0.4319, r_knee: 0.794, r_ankle_pitch: 0.3152,
    r_ankle_roll: 0.088}
- beat: 5.25
  pose: {head_pan: 0.0158, head_tilt: -0.2095, l_shoulder_pitch: -0.1384, l_shoulder_roll: 0.1556, l_elbow: 1.1442, r_shoulder_pitch: -0.4202, r_shoulder_roll: -0.5824, r_elbow: 1.7524, l_hip_yaw: -0.0362,
    l_hip_roll: 0.014, l_hip_pitch: 0.0553, l_knee: 0.6454, l_ankle_pitch: 0.5427, l_ankle_roll: -0.0421, r_hip_yaw: -0.0301, r_hip_roll: -0.1144, r_hip_pitch: 0.431, r_knee: 0.7921, r_ankle_pitch: 0.3133,
    r_ankle_roll: 0.0864}
- beat: 5.375
  pose: {head_pan: 0.0156, head_tilt: -0.2033, l_shoulder_pitch: -0.122, l_shoulder_roll: 0.1615, l_elbow: 1.2044, r_shoulder_pitch: -0.3465, r_shoulder_roll: -0.5393, r_elbow: 1.6887, l_hip_yaw: -0.0339,
    l_hip_roll: 0.02, l_hip_pitch: 0.0574, l_knee: 0.6485, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0445, r_hip_yaw: -0.0277, r_hip_roll: -0.1082, r_hip_pitch: 0.4306, r_knee: 0.788, r_ankle_pitch: 0.3091,
    r_ankle_roll: 0.0839}
- beat: 5.5
  pose: {head_pan: 0.0152, head_tilt: -0.2006, l_shoulder_pitch: -0.0856, l_shoulder_roll: 0.1636, l_elbow: 1.2629, r_shoulder_pitch: -0.2586, r_shoulder_roll: -0.4784, r_elbow: 1.621, l_hip_yaw: -0.0339,
    l_hip_roll: 0.0266, l_hip_pitch: 0.06, l_knee: 0.6525, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0473, r_hip_yaw: -0.0275, r_hip_roll: -0.1015, r_hip_pitch: 0.4292, r_knee: 0.7834, r_ankle_pitch: 0.3046,
    r_ankle_roll: 0.081}
- beat: 5.625
  pose: {head_pan: 0.0147, head_tilt: -0.208, l_shoulder_pitch: -0.055, l_shoulder_roll: 0.1641, l_elbow: 1.3185, r_shoulder_pitch: -0.1847, r_shoulder_roll: -0.4092, r_elbow: 1.5692, l_hip_yaw: -0.0323,
    l_hip_roll: 0.0334, l_hip_pitch: 0.0569, l_knee: 0.6561, l_ankle_pitch: 0.5452, l_ankle_roll: -0.0504, r_hip_yaw: -0.0253, r_hip_roll: -0.0947, r_hip_pitch: 0.4244, r_knee: 0.7819, r_ankle_pitch: 0.3033,
    r_ankle_roll: 0.0778}
- beat: 5.75
  pose: {head_pan: 0.0139, head_tilt: -0.2186, l_shoulder_pitch: -0.0364, l_shoulder_roll: 0.1634, l_elbow: 1.3607, r_shoulder_pitch: -0.1536, r_shoulder_roll: -0.3495, r_elbow: 1.5566, l_hip_yaw: -0.0272,
    l_hip_roll: 0.04, l_hip_pitch: 0.0503, l_knee: 0.6585, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0535, r_hip_yaw: -0.0195, r_hip_roll: -0.088, r_hip_pitch: 0.4192, r_knee: 0.7825, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0747}
- beat: 5.875
  pose: {head_pan: 0.0131, head_tilt: -0.2253, l_shoulder_pitch: -0.0232, l_shoulder_roll: 0.1629, l_elbow: 1.3846, r_shoulder_pitch: -0.1411, r_shoulder_roll: -0.3125, r_elbow: 1.5611, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0445, l_hip_pitch: 0.0464, l_knee: 0.66, l_ankle_pitch: 0.5512, l_ankle_roll: -0.0555, r_hip_yaw: -0.0157, r_hip_roll: -0.0834, r_hip_pitch: 0.4161, r_knee: 0.7827, r_ankle_pitch: 0.3041,
    r_ankle_roll: 0.0727}
- beat: 6
  pose: {head_pan: 0.0126, head_tilt: -0.229, l_shoulder_pitch: -0.0144, l_shoulder_roll: 0.1627, l_elbow: 1.3975, r_shoulder_pitch: -0.1339, r_shoulder_roll: -0.2917, r_elbow: 1.5657, l_hip_yaw: -0.0221,
    l_hip_roll: 0.0473, l_hip_pitch: 0.0447, l_knee: 0.6609, l_ankle_pitch: 0.5524, l_ankle_roll: -0.0568, r_hip_yaw: -0.0139, r_hip_roll: -0.0807, r_hip_pitch: 0.4145, r_knee: 0.7825, r_ankle_pitch: 0.304,
    r_ankle_roll: 0.0714}
- beat: 6.125
  pose: {head_pan: 0.012, head_tilt: -0.232, l_shoulder_pitch: -0.0051, l_shoulder_roll: 0.1634, l_elbow: 1.4085, r_shoulder_pitch: -0.1259, r_shoulder_roll: -0.2739, r_elbow: 1.5694, l_hip_yaw: -0.0212,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0438, l_knee: 0.6619, l_ankle_pitch: 0.5532, l_ankle_roll: -0.0579, r_hip_yaw: -0.0129, r_hip_roll: -0.0781, r_hip_pitch: 0.4133, r_knee: 0.7819, r_ankle_pitch: 0.3036,
    r_ankle_roll: 0.0703}
- beat: 6.25
  pose: {head_pan: 0.0112, head_tilt: -0.2365, l_shoulder_pitch: 0.0093, l_shoulder_roll: 0.1659, l_elbow: 1.426, r_shoulder_pitch: -0.1143, r_shoulder_roll: -0.2491, r_elbow: 1.5753, l_hip_yaw: -0.0205,
    l_hip_roll: 0.0538, l_hip_pitch: 0.0433, l_knee: 0.6635, l_ankle_pitch: 0.5542, l_ankle_roll: -0.0597, r_hip_yaw: -0.012, r_hip_roll: -0.0741, r_hip_pitch: 0.4117, r_knee: 0.7806, r_ankle_pitch: 0.3027,
    r_ankle_roll: 0.0685}
- beat: 6.375
  pose: {head_pan: 0.0102, head_tilt: -0.2419, l_shoulder_pitch: 0.0218, l_shoulder_roll: 0.175, l_elbow: 1.4558, r_shoulder_pitch: -0.1115, r_shoulder_roll: -0.2266, r_elbow: 1.5908, l_hip_yaw: -0.0207,
    l_hip_roll: 0.0589, l_hip_pitch: 0.0437, l_knee: 0.6654, l_ankle_pitch: 0.5551, l_ankle_roll: -0.0619, r_hip_yaw: -0.0122, r_hip_roll: -0.0689, r_hip_pitch: 0.4102, r_knee: 0.7783, r_ankle_pitch: 0.3014,
    r_ankle_roll: 0.0663}
- beat: 6.5
  pose: {head_pan: 0.0085, head_tilt: -0.2466, l_shoulder_pitch: 0.0129, l_shoulder_roll: 0.1925, l_elbow: 1.5083, r_shoulder_pitch: -0.1489, r_shoulder_roll: -0.2219, r_elbow: 1.6438, l_hip_yaw: -0.0233,
    l_hip_roll: 0.0646, l_hip_pitch: 0.0452, l_knee: 0.667, l_ankle_pitch: 0.5561, l_ankle_roll: -0.0642, r_hip_yaw: -0.0149, r_hip_roll: -0.0632, r_hip_pitch: 0.4087, r_knee: 0.7754, r_ankle_pitch: 0.301,
    r_ankle_roll: 0.064}
- beat: 6.625
  pose: {head_pan: 0.0069, head_tilt: -0.2518, l_shoulder_pitch: -0.0035, l_shoulder_roll: 0.2062, l_elbow: 1.5581, r_shoulder_pitch: -0.1889, r_shoulder_roll: -0.2259, r_elbow: 1.7043, l_hip_yaw: -0.0246,
    l_hip_roll: 0.0703, l_hip_pitch: 0.0469, l_knee: 0.6684, l_ankle_pitch: 0.5573, l_ankle_roll: -0.0663, r_hip_yaw: -0.0164, r_hip_roll: -0.0576, r_hip_pitch: 0.4078, r_knee: 0.7723, r_ankle_pitch: 0.3003,
    r_ankle_roll: 0.0619}
- beat: 6.75
  pose: {head_pan: 0.0064, head_tilt: -0.2559, l_shoulder_pitch: -0.0152, l_shoulder_roll: 0.2146, l_elbow: 1.5911, r_shoulder_pitch: -0.2053, r_shoulder_roll: -0.2332, r_elbow: 1.7423, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0746, l_hip_pitch: 0.0485, l_knee: 0.6696, l_ankle_pitch: 0.5581, l_ankle_roll: -0.0677, r_hip_yaw: -0.0157, r_hip_roll: -0.0532, r_hip_pitch: 0.4079, r_knee: 0.7696, r_ankle_pitch: 0.2989,
    r_ankle_roll: 0.0604}
- beat: 6.875
  pose: {head_pan: 0.0061, head_tilt: -0.2582, l_shoulder_pitch: -0.0222, l_shoulder_roll: 0.2198, l_elbow: 1.6118, r_shoulder_pitch: -0.2107, r_shoulder_roll: -0.2388, r_elbow: 1.7626, l_hip_yaw: -0.0232,
    l_hip_roll: 0.0774, l_hip_pitch: 0.05, l_knee: 0.6705, l_ankle_pitch: 0.5585, l_ankle_roll: -0.0687, r_hip_yaw: -0.0153, r_hip_roll: -0.0505, r_hip_pitch: 0.4082, r_knee: 0.7676, r_ankle_pitch: 0.2976,
    r_ankle_roll: 0.0594}
- beat: 7
  pose: {head_pan: 0.006, head_tilt: -0.2595, l_shoulder_pitch: -0.0263, l_shoulder_roll: 0.2228, l_elbow: 1.6243, r_shoulder_pitch: -0.213, r_shoulder_roll: -0.2421, r_elbow: 1.7734, l_hip_yaw: -0.0231,
    l_hip_roll: 0.079, l_hip_pitch: 0.0511, l_knee: 0.6711, l_ankle_pitch: 0.5587, l_ankle_roll: -0.0692, r_hip_yaw: -0.0152, r_hip_roll: -0.0488, r_hip_pitch: 0.4084, r_knee: 0.7664, r_ankle_pitch: 0.2968,
    r_ankle_roll: 0.0589}
- beat: 7.125
  pose: {head_pan: 0.0057, head_tilt: -0.2607, l_shoulder_pitch: -0.03, l_shoulder_roll: 0.2257, l_elbow: 1.6365, r_shoulder_pitch: -0.2149, r_shoulder_roll: -0.2448, r_elbow: 1.7821, l_hip_yaw: -0.0229,
    l_hip_roll: 0.0807, l_hip_pitch: 0.0521, l_knee: 0.6717, l_ankle_pitch: 0.5589, l_ankle_roll: -0.0698, r_hip_yaw: -0.0152, r_hip_roll: -0.0471, r_hip_pitch: 0.4086, r_knee: 0.7651, r_ankle_pitch: 0.2959,
    r_ankle_roll: 0.0583}
- beat: 7.25
  pose: {head_pan: 0.0053, head_tilt: -0.2628, l_shoulder_pitch: -0.0354, l_shoulder_roll: 0.2304, l_elbow: 1.6564, r_shoulder_pitch: -0.2175, r_shoulder_roll: -0.248, r_elbow: 1.794, l_hip_yaw: -0.0227,
    l_hip_roll: 0.0836, l_hip_pitch: 0.0539, l_knee: 0.6727, l_ankle_pitch: 0.5592, l_ankle_roll: -0.0708, r_hip_yaw: -0.0151, r_hip_roll: -0.0442, r_hip_pitch: 0.4089, r_knee: 0.7628, r_ankle_pitch: 0.2945,
    r_ankle_roll: 0.0573}
- beat: 7.375
  pose: {head_pan: 0.0041, head_tilt: -0.2655, l_shoulder_pitch: -0.041, l_shoulder_roll: 0.2381, l_elbow: 1.6842, r_shoulder_pitch: -0.2196, r_shoulder_roll: -0.2486, r_elbow: 1.804, l_hip_yaw: -0.0226,
    l_hip_roll: 0.0886, l_hip_pitch: 0.0567, l_knee: 0.6746, l_ankle_pitch: 0.5597, l_ankle_roll: -0.0726, r_hip_yaw: -0.0151, r_hip_roll: -0.0393, r_hip_pitch: 0.4091, r_knee: 0.7592, r_ankle_pitch: 0.2922,
    r_ankle_roll: 0.0555}
- beat: 7.5
  pose: {head_pan: 0.0024, head_tilt: -0.2686, l_shoulder_pitch: -0.0467, l_shoulder_roll: 0.2485, l_elbow: 1.7088, r_shoulder_pitch: -0.2139, r_shoulder_roll: -0.243, r_elbow: 1.8022, l_hip_yaw: -0.0217,
    l_hip_roll: 0.0953, l_hip_pitch: 0.0591, l_knee: 0.6772, l_ankle_pitch: 0.5609, l_ankle_roll: -0.075, r_hip_yaw: -0.0144, r_hip_roll: -0.0326, r_hip_pitch: 0.4086, r_knee: 0.7551, r_ankle_pitch: 0.2895,
    r_ankle_roll: 0.0531}
- beat: 7.625
  pose: {head_pan: 0.0021, head_tilt: -0.2712, l_shoulder_pitch: -0.0577, l_shoulder_roll: 0.2566, l_elbow: 1.725, r_shoulder_pitch: -0.2051, r_shoulder_roll: -0.2323, r_elbow: 1.7912, l_hip_yaw: -0.0146,
    l_hip_roll: 0.1012, l_hip_pitch: 0.0585, l_knee: 0.6786, l_ankle_pitch: 0.563, l_ankle_roll: -0.0773, r_hip_yaw: -0.0073, r_hip_roll: -0.0268, r_hip_pitch: 0.409, r_knee: 0.7529, r_ankle_pitch: 0.2871,
    r_ankle_roll: 0.0509}
- beat: 7.75
  pose: {head_pan: 0.0025, head_tilt: -0.2706, l_shoulder_pitch: -0.0658, l_shoulder_roll: 0.2596, l_elbow: 1.7358, r_shoulder_pitch: -0.1967, r_shoulder_roll: -0.2209, r_elbow: 1.7818, l_hip_yaw: -0.0061,
    l_hip_roll: 0.1047, l_hip_pitch: 0.0583, l_knee: 0.6789, l_ankle_pitch: 0.5644, l_ankle_roll: -0.0787, r_hip_yaw: 0.0011, r_hip_roll: -0.0233, r_hip_pitch: 0.411, r_knee: 0.7515, r_ankle_pitch: 0.2845,
    r_ankle_roll: 0.0495}
- beat: 7.875
  pose: {head_pan: 0.0028, head_tilt: -0.2692, l_shoulder_pitch: -0.0679, l_shoulder_roll: 0.2603, l_elbow: 1.7411, r_shoulder_pitch: -0.1883, r_shoulder_roll: -0.2149, r_elbow: 1.7764, l_hip_yaw: -0.0016,
    l_hip_roll: 0.1063, l_hip_pitch: 0.0587, l_knee: 0.6791, l_ankle_pitch: 0.5648, l_ankle_roll: -0.0793, r_hip_yaw: 0.0055, r_hip_roll: -0.0218, r_hip_pitch: 0.4126, r_knee: 0.7506, r_ankle_pitch: 0.2828,
    r_ankle_roll: 0.0489}
- beat: 8
  pose: {head_pan: 0.0028, head_tilt: -0.2684, l_shoulder_pitch: -0.068, l_shoulder_roll: 0.2604, l_elbow: 1.7435, r_shoulder_pitch: -0.1824, r_shoulder_roll: -0.2123, r_elbow: 1.7733, l_hip_yaw: 0.0004,
    l_hip_roll: 0.107, l_hip_pitch: 0.0591, l_knee: 0.6793, l_ankle_pitch: 0.565, l_ankle_roll: -0.0796, r_hip_yaw: 0.0075, r_hip_roll: -0.0211, r_hip_pitch: 0.4134, r_knee: 0.7501, r_ankle_pitch: 0.2818,
    r_ankle_roll: 0.0487}
- beat: 8.125
  pose: {head_pan: 0.0028, head_tilt: -0.2675, l_shoulder_pitch: -0.0673, l_shoulder_roll: 0.2601, l_elbow: 1.7453, r_shoulder_pitch: -0.1764, r_shoulder_roll: -0.2105, r_elbow: 1.7708, l_hip_yaw: 0.0018,
    l_hip_roll: 0.1075, l_hip_pitch: 0.0595, l_knee: 0.6794, l_ankle_pitch: 0.565, l_ankle_roll: -0.0798, r_hip_yaw: 0.0088, r_hip_roll: -0.0206, r_hip_pitch: 0.4139, r_knee: 0.7497, r_ankle_pitch: 0.2811,
    r_ankle_roll: 0.0485}
- beat: 8.25
  pose: {head_pan: 0.0027, head_tilt: -0.2659, l_shoulder_pitch: -0.0656, l_shoulder_roll: 0.2594, l_elbow: 1.748, r_shoulder_pitch: -0.1676, r_shoulder_roll: -0.2079, r_elbow: 1.7674, l_hip_yaw: 0.0035,
    l_hip_roll: 0.1081, l_hip_pitch: 0.0601, l_knee: 0.6797, l_ankle_pitch: 0.565, l_ankle_roll: -0.08, r_hip_yaw: 0.0105, r_hip_roll: -0.0199, r_hip_pitch: 0.4147, r_knee: 0.749, r_ankle_pitch: 0.2801,
    r_ankle_roll: 0.0483}
- beat: 8.375
  pose: {head_pan: 0.0024, head_tilt: -0.2625, l_shoulder_pitch: -0.0632, l_shoulder_roll: 0.2577, l_elbow: 1.7529, r_shoulder_pitch: -0.1585, r_shoulder_roll: -0.2041, r_elbow: 1.7651, l_hip_yaw: 0.0057,
    l_hip_roll: 0.109, l_hip_pitch: 0.0613, l_knee: 0.6799, l_ankle_pitch: 0.565, l_ankle_roll: -0.0803, r_hip_yaw: 0.0126, r_hip_roll: -0.0191, r_hip_pitch: 0.416, r_knee: 0.7479, r_ankle_pitch: 0.2785,
    r_ankle_roll: 0.048}
- beat: 8.5
  pose: {head_pan: 0.0023, head_tilt: -0.2577, l_shoulder_pitch: -0.0607, l_shoulder_roll: 0.2568, l_elbow: 1.7607, r_shoulder_pitch: -0.1504, r_shoulder_roll: -0.2006, r_elbow: 1.766, l_hip_yaw: 0.0089,
    l_hip_roll: 0.1101, l_hip_pitch: 0.0632, l_knee: 0.6803, l_ankle_pitch: 0.5648, l_ankle_roll: -0.0807, r_hip_yaw: 0.0156, r_hip_roll: -0.018, r_hip_pitch: 0.418, r_knee: 0.7464, r_ankle_pitch: 0.2764,
    r_ankle_roll: 0.0475}
- beat: 8.625
  pose: {head_pan: 0.0028, head_tilt: -0.2557, l_shoulder_pitch: -0.0598, l_shoulder_roll: 0.2574, l_elbow: 1.7676, r_shoulder_pitch: -0.1411, r_shoulder_roll: -0.2005, r_elbow: 1.7668, l_hip_yaw: 0.0108,
    l_hip_roll: 0.111, l_hip_pitch: 0.0645, l_knee: 0.6806, l_ankle_pitch: 0.5647, l_ankle_roll: -0.081, r_hip_yaw: 0.0173, r_hip_roll: -0.0171, r_hip_pitch: 0.4193, r_knee: 0.7452, r_ankle_pitch: 0.2749,
    r_ankle_roll: 0.0472}
- beat: 8.75
  pose: {head_pan: 0.0033, head_tilt: -0.2556, l_shoulder_pitch: -0.0595, l_shoulder_roll: 0.2575, l_elbow: 1.7701, r_shoulder_pitch: -0.1334, r_shoulder_roll: -0.2022, r_elbow: 1.7664, l_hip_yaw: 0.0104,
    l_hip_roll: 0.1113, l_hip_pitch: 0.0653, l_knee: 0.681, l_ankle_pitch: 0.5645, l_ankle_roll: -0.0811, r_hip_yaw: 0.0169, r_hip_roll: -0.0168, r_hip_pitch: 0.4195, r_knee: 0.7446, r_ankle_pitch: 0.2743,
    r_ankle_roll: 0.0472}
- beat: 8.875
  pose: {head_pan: 0.0034, head_tilt: -0.2557, l_shoulder_pitch: -0.0587, l_shoulder_roll: 0.2574, l_elbow: 1.7703, r_shoulder_pitch: -0.1283, r_shoulder_roll: -0.204, r_elbow: 1.7661, l_hip_yaw: 0.0096,
    l_hip_roll: 0.1113, l_hip_pitch: 0.0659, l_knee: 0.6812, l_ankle_pitch: 0.5643, l_ankle_roll: -0.0811, r_hip_yaw: 0.0161, r_hip_roll: -0.0168, r_hip_pitch: 0.4194, r_knee: 0.7442, r_ankle_pitch: 0.2741,
    r_ankle_roll: 0.0472}
- beat: 9
  pose: {head_pan: 0.0034, head_tilt: -0.2557, l_shoulder_pitch: -0.058, l_shoulder_roll: 0.2574, l_elbow: 1.7703, r_shoulder_pitch: -0.1253, r_shoulder_roll: -0.2053, r_elbow: 1.766, l_hip_yaw: 0.009,
    l_hip_roll: 0.1113, l_hip_pitch: 0.0662, l_knee: 0.6814, l_ankle_pitch: 0.5642, l_ankle_roll: -0.081, r_hip_yaw: 0.0155, r_hip_roll: -0.0168, r_hip_pitch: 0.4194, r_knee: 0.744, r_ankle_pitch: 0.274,
    r_ankle_roll: 0.0472}
- beat: 9.125
  pose: {head_pan: 0.0034, head_tilt: -0.2558, l_shoulder_pitch: -0.0571, l_shoulder_roll: 0.2576, l_elbow: 1.7705, r_shoulder_pitch: -0.1227, r_shoulder_roll: -0.2069, r_elbow: 1.7664, l_hip_yaw: 0.0085,
    l_hip_roll: 0.1112, l_hip_pitch: 0.0666, l_knee: 0.6815, l_ankle_pitch: 0.564, l_ankle_roll: -0.081, r_hip_yaw: 0.015, r_hip_roll: -0.0169, r_hip_pitch: 0.4194, r_knee: 0.7439, r_ankle_pitch: 0.2739,
    r_ankle_roll: 0.0473}
- beat: 9.25
  pose: {head_pan: 0.0035, head_tilt: -0.2558, l_shoulder_pitch: -0.0558, l_shoulder_roll: 0.258, l_elbow: 1.771, r_shoulder_pitch: -0.119, r_shoulder_roll: -0.2098, r_elbow: 1.7676, l_hip_yaw: 0.0077,
    l_hip_roll: 0.111, l_hip_pitch: 0.0671, l_knee: 0.6816, l_ankle_pitch: 0.5638, l_ankle_roll: -0.0809, r_hip_yaw: 0.0141, r_hip_roll: -0.0171, r_hip_pitch: 0.4194, r_knee: 0.7437, r_ankle_pitch: 0.2738,
    r_ankle_roll: 0.0474}
- beat: 9.375
  pose: {head_pan: 0.0036, head_tilt: -0.2559, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.2589, l_elbow: 1.773, r_shoulder_pitch: -0.1152, r_shoulder_roll: -0.2151, r_elbow: 1.7711, l_hip_yaw: 0.0066,
    l_hip_roll: 0.1105, l_hip_pitch: 0.0678, l_knee: 0.6817, l_ankle_pitch: 0.5634, l_ankle_roll: -0.0807, r_hip_yaw: 0.0131, r_hip_roll: -0.0175, r_hip_pitch: 0.4196, r_knee: 0.7434, r_ankle_pitch: 0.2736,
    r_ankle_roll: 0.0476}
- beat: 9.5
  pose: {head_pan: 0.0039, head_tilt: -0.2559, l_shoulder_pitch: -0.0541, l_shoulder_roll: 0.2585, l_elbow: 1.778, r_shoulder_pitch: -0.1113, r_shoulder_roll: -0.2224, r_elbow: 1.7769, l_hip_yaw: 0.0055,
    l_hip_roll: 0.1098, l_hip_pitch: 0.069, l_knee: 0.6817, l_ankle_pitch: 0.5628, l_ankle_roll: -0.0803, r_hip_yaw: 0.0118, r_hip_roll: -0.0182, r_hip_pitch: 0.4201, r_knee: 0.743, r_ankle_pitch: 0.2733,
    r_ankle_roll: 0.0479}
- beat: 9.625
  pose: {head_pan: 0.0047, head_tilt: -0.2552, l_shoulder_pitch: -0.0568, l_shoulder_roll: 0.2566, l_elbow: 1.7874, r_shoulder_pitch: -0.1066, r_shoulder_roll: -0.2288, r_elbow: 1.7843, l_hip_yaw: 0.0048,
    l_hip_roll: 0.1082, l_hip_pitch: 0.0706, l_knee: 0.6812, l_ankle_pitch: 0.5618, l_ankle_roll: -0.0796, r_hip_yaw: 0.0111, r_hip_roll: -0.0199, r_hip_pitch: 0.4215, r_knee: 0.7428, r_ankle_pitch: 0.2728,
    r_ankle_roll: 0.0486}
- beat: 9.75
  pose: {head_pan: 0.0057, head_tilt: -0.2546, l_shoulder_pitch: -0.0562, l_shoulder_roll: 0.2536, l_elbow: 1.7945, r_shoulder_pitch: -0.1051, r_shoulder_roll: -0.2315, r_elbow: 1.79, l_hip_yaw: 0.0045,
    l_hip_roll: 0.1058, l_hip_pitch: 0.0717, l_knee: 0.6804, l_ankle_pitch: 0.5608, l_ankle_roll: -0.0787, r_hip_yaw: 0.0106, r_hip_roll: -0.0222, r_hip_pitch: 0.423, r_knee: 0.7432, r_ankle_pitch: 0.2727,
    r_ankle_roll: 0.0494}
- beat: 9.875
  pose: {head_pan: 0.0062, head_tilt: -0.2546, l_shoulder_pitch: -0.0542, l_shoulder_roll: 0.2514, l_elbow: 1.7978, r_shoulder_pitch: -0.1063, r_shoulder_roll: -0.2326, r_elbow: 1.7936, l_hip_yaw: 0.004,
    l_hip_roll: 0.104, l_hip_pitch: 0.0721, l_knee: 0.6797, l_ankle_pitch: 0.5601, l_ankle_roll: -0.0781, r_hip_yaw: 0.0101, r_hip_roll: -0.0239, r_hip_pitch: 0.4238, r_knee: 0.7438, r_ankle_pitch: 0.2728,
    r_ankle_roll: 0.05}
- beat: 10
  pose: {head_pan: 0.0064, head_tilt: -0.2548, l_shoulder_pitch: -0.0527, l_shoulder_roll: 0.2503, l_elbow: 1.7996, r_shoulder_pitch: -0.1077, r_shoulder_roll: -0.2333, r_elbow: 1.7959, l_hip_yaw: 0.0037,
    l_hip_roll: 0.1029, l_hip_pitch: 0.0723, l_knee: 0.6793, l_ankle_pitch: 0.5597, l_ankle_roll: -0.0777, r_hip_yaw: 0.0097, r_hip_roll: -0.025, r_hip_pitch: 0.4242, r_knee: 0.7442, r_ankle_pitch: 0.273,
    r_ankle_roll: 0.0504}
- beat: 10.125
  pose: {head_pan: 0.0065, head_tilt: -0.2552, l_shoulder_pitch: -0.0514, l_shoulder_roll: 0.2497, l_elbow: 1.802, r_shoulder_pitch: -0.1097, r_shoulder_roll: -0.2342, r_elbow: 1.7989, l_hip_yaw: 0.0033,
    l_hip_roll: 0.1018, l_hip_pitch: 0.0724, l_knee: 0.6788, l_ankle_pitch: 0.5593, l_ankle_roll: -0.0773, r_hip_yaw: 0.0093, r_hip_roll: -0.0261, r_hip_pitch: 0.4245, r_knee: 0.7446, r_ankle_pitch: 0.2732,
    r_ankle_roll: 0.0508}
- beat: 10.25
  pose: {head_pan: 0.0066, head_tilt: -0.2558, l_shoulder_pitch: -0.0493, l_shoulder_roll: 0.2492, l_elbow: 1.8069, r_shoulder_pitch: -0.1131, r_shoulder_roll: -0.2361, r_elbow: 1.8052, l_hip_yaw: 0.0027,
    l_hip_roll: 0.1, l_hip_pitch: 0.0726, l_knee: 0.6781, l_ankle_pitch: 0.5587, l_ankle_roll: -0.0766, r_hip_yaw: 0.0086, r_hip_roll: -0.0279, r_hip_pitch: 0.4252, r_knee: 0.7454, r_ankle_pitch: 0.2736,
    r_ankle_roll: 0.0514}
- beat: 10.375
  pose: {head_pan: 0.0065, head_tilt: -0.2562, l_shoulder_pitch: -0.0454, l_shoulder_roll: 0.2495, l_elbow: 1.8163, r_shoulder_pitch: -0.1181, r_shoulder_roll: -0.2386, r_elbow: 1.8182, l_hip_yaw: 0.0019,
    l_hip_roll: 0.0971, l_hip_pitch: 0.0731, l_knee: 0.6769, l_ankle_pitch: 0.5577, l_ankle_roll: -0.0756, r_hip_yaw: 0.0078, r_hip_roll: -0.0307, r_hip_pitch: 0.4264, r_knee: 0.7464, r_ankle_pitch: 0.274,
    r_ankle_roll: 0.0524}
- beat: 10.5
  pose: {head_pan: 0.0066, head_tilt: -0.2564, l_shoulder_pitch: -0.0378, l_shoulder_roll: 0.2508, l_elbow: 1.8276, r_shoulder_pitch: -0.1258, r_shoulder_roll: -0.2393, r_elbow: 1.8395, l_hip_yaw: 0.002,
    l_hip_roll: 0.0937, l_hip_pitch: 0.0736, l_knee: 0.6753, l_ankle_pitch: 0.5564, l_ankle_roll: -0.0744, r_hip_yaw: 0.0078, r_hip_roll: -0.0341, r_hip_pitch: 0.4283, r_knee: 0.7478, r_ankle_pitch: 0.2744,
    r_ankle_roll: 0.0535}
- beat: 10.625
  pose: {head_pan: 0.0068, head_tilt: -0.2568, l_shoulder_pitch: -0.0302, l_shoulder_roll: 0.2525, l_elbow: 1.8384, r_shoulder_pitch: -0.1311, r_shoulder_roll: -0.2398, r_elbow: 1.8612, l_hip_yaw: 0.0026,
    l_hip_roll: 0.0899, l_hip_pitch: 0.0738, l_knee: 0.6735, l_ankle_pitch: 0.5552, l_ankle_roll: -0.0732, r_hip_yaw: 0.0083, r_hip_roll: -0.0379, r_hip_pitch: 0.4303, r_knee: 0.7495, r_ankle_pitch: 0.2748,
    r_ankle_roll: 0.0548}
- beat: 10.75
  pose: {head_pan: 0.0069, head_tilt: -0.2573, l_shoulder_pitch: -0.0237, l_shoulder_roll: 0.2515, l_elbow: 1.8425, r_shoulder_pitch: -0.1292, r_shoulder_roll: -0.2412, r_elbow: 1.8744, l_hip_yaw: 0.0017,
    l_hip_roll: 0.0868, l_hip_pitch: 0.0745, l_knee: 0.6724, l_ankle_pitch: 0.554, l_ankle_roll: -0.0721, r_hip_yaw: 0.0073, r_hip_roll: -0.041, r_hip_pitch: 0.4316, r_knee: 0.7506, r_ankle_pitch: 0.2751,
    r_ankle_roll: 0.0558}
- beat: 10.875
  pose: {head_pan: 0.0069, head_tilt: -0.2579, l_shoulder_pitch: -0.0195, l_shoulder_roll: 0.2501, l_elbow: 1.8426, r_shoulder_pitch: -0.1276, r_shoulder_roll: -0.2411, r_elbow: 1.8801, l_hip_yaw: 0.0001,
    l_hip_roll: 0.0849, l_hip_pitch: 0.0748, l_knee: 0.6718, l_ankle_pitch: 0.5532, l_ankle_roll: -0.0714, r_hip_yaw: 0.0057, r_hip_roll: -0.0429, r_hip_pitch: 0.4319, r_knee: 0.7513, r_ankle_pitch: 0.2756,
    r_ankle_roll: 0.0565}
- beat: 11
  pose: {head_pan: 0.0068, head_tilt: -0.2584, l_shoulder_pitch: -0.0173, l_shoulder_roll: 0.2493, l_elbow: 1.8421, r_shoulder_pitch: -0.1271, r_shoulder_roll: -0.2402, r_elbow: 1.8825, l_hip_yaw: -0.0012,
    l_hip_roll: 0.0838, l_hip_pitch: 0.0748, l_knee: 0.6715, l_ankle_pitch: 0.5528, l_ankle_roll: -0.071, r_hip_yaw: 0.0044, r_hip_roll: -0.044, r_hip_pitch: 0.4319, r_knee: 0.7518, r_ankle_pitch: 0.2761,
    r_ankle_roll: 0.0568}
- beat: 11.125
  pose: {head_pan: 0.0068, head_tilt: -0.2592, l_shoulder_pitch: -0.0157, l_shoulder_roll: 0.2488, l_elbow: 1.841, r_shoulder_pitch: -0.1279, r_shoulder_roll: -0.238, r_elbow: 1.8837, l_hip_yaw: -0.0028,
    l_hip_roll: 0.0827, l_hip_pitch: 0.0744, l_knee: 0.6712, l_ankle_pitch: 0.5524, l_ankle_roll: -0.0707, r_hip_yaw: 0.0029, r_hip_roll: -0.045, r_hip_pitch: 0.4315, r_knee: 0.7526, r_ankle_pitch: 0.2769,
    r_ankle_roll: 0.0572}
- beat: 11.25
  pose: {head_pan: 0.0068, head_tilt: -0.2607, l_shoulder_pitch: -0.0139, l_shoulder_roll: 0.2482, l_elbow: 1.8387, r_shoulder_pitch: -0.1308, r_shoulder_roll: -0.2332, r_elbow: 1.8845, l_hip_yaw: -0.0056,
    l_hip_roll: 0.081, l_hip_pitch: 0.0734, l_knee: 0.6706, l_ankle_pitch: 0.5521, l_ankle_roll: -0.0702, r_hip_yaw: 0.0002, r_hip_roll: -0.0468, r_hip_pitch: 0.4304, r_knee: 0.754, r_ankle_pitch: 0.2785,
    r_ankle_roll: 0.0577}
- beat: 11.375
  pose: {head_pan: 0.0065, head_tilt: -0.2633, l_shoulder_pitch: -0.0132, l_shoulder_roll: 0.2476, l_elbow: 1.8339, r_shoulder_pitch: -0.1392, r_shoulder_roll: -0.2242, r_elbow: 1.884, l_hip_yaw: -0.01,
    l_hip_roll: 0.0785, l_hip_pitch: 0.071, l_knee: 0.6698, l_ankle_pitch: 0.5518, l_ankle_roll: -0.0695, r_hip_yaw: -0.004, r_hip_roll: -0.0492, r_hip_pitch: 0.4281, r_knee: 0.7567, r_ankle_pitch: 0.2816,
    r_ankle_roll: 0.0584}
- beat: 11.5
  pose: {head_pan: 0.0063, head_tilt: -0.2656, l_shoulder_pitch: -0.0141, l_shoulder_roll: 0.2469, l_elbow: 1.8295, r_shoulder_pitch: -0.1472, r_shoulder_roll: -0.2164, r_elbow: 1.8833, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0756, l_hip_pitch: 0.0683, l_knee: 0.6686, l_ankle_pitch: 0.5516, l_ankle_roll: -0.0686, r_hip_yaw: -0.007, r_hip_roll: -0.0522, r_hip_pitch: 0.4264, r_knee: 0.7596, r_ankle_pitch: 0.2846,
    r_ankle_roll: 0.0593}
- beat: 11.625
  pose: {head_pan: 0.0075, head_tilt: -0.2664, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.2449, l_elbow: 1.8309, r_shoulder_pitch: -0.1431, r_shoulder_roll: -0.2112, r_elbow: 1.8814, l_hip_yaw: -0.0128,
    l_hip_roll: 0.0718, l_hip_pitch: 0.0667, l_knee: 0.6669, l_ankle_pitch: 0.551, l_ankle_roll: -0.0673, r_hip_yaw: -0.0065, r_hip_roll: -0.0559, r_hip_pitch: 0.427, r_knee: 0.7623, r_ankle_pitch: 0.2861,
    r_ankle_roll: 0.0606}
- beat: 11.75
  pose: {head_pan: 0.009, head_tilt: -0.2672, l_shoulder_pitch: -0.0199, l_shoulder_roll: 0.2426, l_elbow: 1.8347, r_shoulder_pitch: -0.1382, r_shoulder_roll: -0.2077, r_elbow: 1.88, l_hip_yaw: -0.0112,
    l_hip_roll: 0.0685, l_hip_pitch: 0.0651, l_knee: 0.6654, l_ankle_pitch: 0.5506, l_ankle_roll: -0.0662, r_hip_yaw: -0.0048, r_hip_roll: -0.0592, r_hip_pitch: 0.4279, r_knee: 0.7647, r_ankle_pitch: 0.2872,
    r_ankle_roll: 0.0617}
- beat: 11.875
  pose: {head_pan: 0.0098, head_tilt: -0.2682, l_shoulder_pitch: -0.0226, l_shoulder_roll: 0.2417, l_elbow: 1.8385, r_shoulder_pitch: -0.1366, r_shoulder_roll: -0.2066, r_elbow: 1.88, l_hip_yaw: -0.0099,
    l_hip_roll: 0.0664, l_hip_pitch: 0.0636, l_knee: 0.6643, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0655, r_hip_yaw: -0.0035, r_hip_roll: -0.0613, r_hip_pitch: 0.4282, r_knee: 0.7664, r_ankle_pitch: 0.288,
    r_ankle_roll: 0.0624}
- beat: 12
  pose: {head_pan: 0.0103, head_tilt: -0.2688, l_shoulder_pitch: -0.0243, l_shoulder_roll: 0.2415, l_elbow: 1.8413, r_shoulder_pitch: -0.1362, r_shoulder_roll: -0.2065, r_elbow: 1.8804, l_hip_yaw: -0.0092,
    l_hip_roll: 0.0652, l_hip_pitch: 0.0627, l_knee: 0.6637, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0651, r_hip_yaw: -0.0027, r_hip_roll: -0.0625, r_hip_pitch: 0.4284, r_knee: 0.7675, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0628}
- beat: 12.125
  pose: {head_pan: 0.0106, head_tilt: -0.2694, l_shoulder_pitch: -0.026, l_shoulder_roll: 0.2413, l_elbow: 1.8448, r_shoulder_pitch: -0.1359, r_shoulder_roll: -0.2067, r_elbow: 1.8814, l_hip_yaw: -0.0086,
    l_hip_roll: 0.0641, l_hip_pitch: 0.062, l_knee: 0.6632, l_ankle_pitch: 0.5505, l_ankle_roll: -0.0647, r_hip_yaw: -0.0021, r_hip_roll: -0.0637, r_hip_pitch: 0.4286, r_knee: 0.7684, r_ankle_pitch: 0.2891,
    r_ankle_roll: 0.0632}
- beat: 12.25
  pose: {head_pan: 0.011, head_tilt: -0.2702, l_shoulder_pitch: -0.0285, l_shoulder_roll: 0.2409, l_elbow: 1.8511, r_shoulder_pitch: -0.1355, r_shoulder_roll: -0.2071, r_elbow: 1.8842, l_hip_yaw: -0.0077,
    l_hip_roll: 0.0623, l_hip_pitch: 0.0609, l_knee: 0.6623, l_ankle_pitch: 0.5504, l_ankle_roll: -0.0641, r_hip_yaw: -0.0011, r_hip_roll: -0.0654, r_hip_pitch: 0.4289, r_knee: 0.7698, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0639}
- beat: 12.375
  pose: {head_pan: 0.011, head_tilt: -0.2708, l_shoulder_pitch: -0.0312, l_shoulder_roll: 0.2398, l_elbow: 1.8616, r_shoulder_pitch: -0.1352, r_shoulder_roll: -0.2064, r_elbow: 1.8914, l_hip_yaw: -0.0068,
    l_hip_roll: 0.06, l_hip_pitch: 0.06, l_knee: 0.6612, l_ankle_pitch: 0.5501, l_ankle_roll: -0.0633, r_hip_yaw: -0.0002, r_hip_roll: -0.0678, r_hip_pitch: 0.4296, r_knee: 0.7714, r_ankle_pitch: 0.2906,
    r_ankle_roll: 0.0647}
- beat: 12.5
  pose: {head_pan: 0.0108, head_tilt: -0.2706, l_shoulder_pitch: -0.0324, l_shoulder_roll: 0.2402, l_elbow: 1.8753, r_shoulder_pitch: -0.1346, r_shoulder_roll: -0.2033, r_elbow: 1.9006, l_hip_yaw: -0.0062,
    l_hip_roll: 0.0576, l_hip_pitch: 0.0595, l_knee: 0.6601, l_ankle_pitch: 0.5495, l_ankle_roll: -0.0625, r_hip_yaw: 0.0003, r_hip_roll: -0.0702, r_hip_pitch: 0.4306, r_knee: 0.7729, r_ankle_pitch: 0.2912,
    r_ankle_roll: 0.0655}
- beat: 12.625
  pose: {head_pan: 0.0108, head_tilt: -0.2705, l_shoulder_pitch: -0.0304, l_shoulder_roll: 0.2399, l_elbow: 1.8864, r_shoulder_pitch: -0.1296, r_shoulder_roll: -0.2012, r_elbow: 1.9049, l_hip_yaw: -0.0058,
    l_hip_roll: 0.0556, l_hip_pitch: 0.0594, l_knee: 0.6592, l_ankle_pitch: 0.5489, l_ankle_roll: -0.0618, r_hip_yaw: 0.0007, r_hip_roll: -0.0722, r_hip_pitch: 0.4315, r_knee: 0.7739, r_ankle_pitch: 0.2915,
    r_ankle_roll: 0.0662}
- beat: 12.75
  pose: {head_pan: 0.0109, head_tilt: -0.2701, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.2366, l_elbow: 1.8925, r_shoulder_pitch: -0.1214, r_shoulder_roll: -0.2008, r_elbow: 1.9066, l_hip_yaw: -0.005,
    l_hip_roll: 0.0545, l_hip_pitch: 0.0597, l_knee: 0.6589, l_ankle_pitch: 0.5486, l_ankle_roll: -0.0614, r_hip_yaw: 0.0015, r_hip_roll: -0.0733, r_hip_pitch: 0.4324, r_knee: 0.7742, r_ankle_pitch: 0.2911,
    r_ankle_roll: 0.0666}
- beat: 12.875
  pose: {head_pan: 0.011, head_tilt: -0.2699, l_shoulder_pitch: -0.0236, l_shoulder_roll: 0.2343, l_elbow: 1.8964, r_shoulder_pitch: -0.1149, r_shoulder_roll: -0.2009, r_elbow: 1.9084, l_hip_yaw: -0.0042,
    l_hip_roll: 0.054, l_hip_pitch: 0.06, l_knee: 0.6588, l_ankle_pitch: 0.5484, l_ankle_roll: -0.0612, r_hip_yaw: 0.0023, r_hip_roll: -0.0738, r_hip_pitch: 0.433, r_knee: 0.7742, r_ankle_pitch: 0.2907,
    r_ankle_roll: 0.0668}
- beat: 13
  pose: {head_pan: 0.0111, head_tilt: -0.2699, l_shoulder_pitch: -0.0219, l_shoulder_roll: 0.2332, l_elbow: 1.899, r_shoulder_pitch: -0.111, r_shoulder_roll: -0.2011, r_elbow: 1.9101, l_hip_yaw: -0.0037,
    l_hip_roll: 0.0537, l_hip_pitch: 0.0602, l_knee: 0.6587, l_ankle_pitch: 0.5482, l_ankle_roll: -0.0611, r_hip_yaw: 0.0028, r_hip_roll: -0.0741, r_hip_pitch: 0.4334, r_knee: 0.7742, r_ankle_pitch: 0.2905,
    r_ankle_roll: 0.0669}
- beat: 13.125
  pose: {head_pan: 0.0112, head_tilt: -0.2701, l_shoulder_pitch: -0.0204, l_shoulder_roll: 0.2328, l_elbow: 1.9022, r_shoulder_pitch: -0.1072, r_shoulder_roll: -0.2014, r_elbow: 1.9128, l_hip_yaw: -0.0033,
    l_hip_roll: 0.0535, l_hip_pitch: 0.0603, l_knee: 0.6586, l_ankle_pitch: 0.5481, l_ankle_roll: -0.061, r_hip_yaw: 0.0031, r_hip_roll: -0.0743, r_hip_pitch: 0.4336, r_knee: 0.7742, r_ankle_pitch: 0.2903,
    r_ankle_roll: 0.067}
- beat: 13.25
  pose: {head_pan: 0.0112, head_tilt: -0.2708, l_shoulder_pitch: -0.018, l_shoulder_roll: 0.233, l_elbow: 1.909, r_shoulder_pitch: -0.1008, r_shoulder_roll: -0.202, r_elbow: 1.9185, l_hip_yaw: -0.003, l_hip_roll: 0.053,
    l_hip_pitch: 0.0605, l_knee: 0.6585, l_ankle_pitch: 0.5479, l_ankle_roll: -0.0608, r_hip_yaw: 0.0034, r_hip_roll: -0.0748, r_hip_pitch: 0.434, r_knee: 0.7743, r_ankle_pitch: 0.2901, r_ankle_roll: 0.0671}
- beat: 13.375
  pose: {head_pan: 0.0108, head_tilt: -0.2723, l_shoulder_pitch: -0.0151, l_shoulder_roll: 0.235, l_elbow: 1.9252, r_shoulder_pitch: -0.0904, r_shoulder_roll: -0.2036, r_elbow: 1.9307, l_hip_yaw: -0.0036,
    l_hip_roll: 0.0524, l_hip_pitch: 0.0612, l_knee: 0.6584, l_ankle_pitch: 0.5474, l_ankle_roll: -0.0606, r_hip_yaw: 0.0027, r_hip_roll: -0.0755, r_hip_pitch: 0.4345, r_knee: 0.7742, r_ankle_pitch: 0.2898,
    r_ankle_roll: 0.0674}
- beat: 13.5
  pose: {head_pan: 0.0098, head_tilt: -0.2737, l_shoulder_pitch: -0.0134, l_shoulder_roll: 0.2368, l_elbow: 1.9565, r_shoulder_pitch: -0.0754, r_shoulder_roll: -0.2071, r_elbow: 1.953, l_hip_yaw: -0.0063,
    l_hip_roll: 0.0517, l_hip_pitch: 0.0631, l_knee: 0.6586, l_ankle_pitch: 0.5465, l_ankle_roll: -0.0603, r_hip_yaw: -0.0001, r_hip_roll: -0.0761, r_hip_pitch: 0.435, r_knee: 0.7734, r_ankle_pitch: 0.2894,
    r_ankle_roll: 0.0676}
- beat: 13.625
  pose: {head_pan: 0.0091, head_tilt: -0.2745, l_shoulder_pitch: -0.0108, l_shoulder_roll: 0.2367, l_elbow: 1.9879, r_shoulder_pitch: -0.062, r_shoulder_roll: -0.211, r_elbow: 1.9793, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0512, l_hip_pitch: 0.0652, l_knee: 0.6588, l_ankle_pitch: 0.5455, l_ankle_roll: -0.0601, r_hip_yaw: -0.0036, r_hip_roll: -0.0766, r_hip_pitch: 0.4352, r_knee: 0.7725, r_ankle_pitch: 0.2891,
    r_ankle_roll: 0.0679}
- beat: 13.75
  pose: {head_pan: 0.009, head_tilt: -0.2756, l_shoulder_pitch: -0.0067, l_shoulder_roll: 0.2355, l_elbow: 2.0095, r_shoulder_pitch: -0.0554, r_shoulder_roll: -0.2135, r_elbow: 2.001, l_hip_yaw: -0.012,
    l_hip_roll: 0.0508, l_hip_pitch: 0.0662, l_knee: 0.6589, l_ankle_pitch: 0.5449, l_ankle_roll: -0.0599, r_hip_yaw: -0.0059, r_hip_roll: -0.077, r_hip_pitch: 0.4351, r_knee: 0.7722, r_ankle_pitch: 0.2892,
    r_ankle_roll: 0.0681}
- beat: 13.875
  pose: {head_pan: 0.0089, head_tilt: -0.2766, l_shoulder_pitch: -0.0039, l_shoulder_roll: 0.2339, l_elbow: 2.0222, r_shoulder_pitch: -0.052, r_shoulder_roll: -0.2147, r_elbow: 2.0147, l_hip_yaw: -0.0129,
    l_hip_roll: 0.0506, l_hip_pitch: 0.0665, l_knee: 0.659, l_ankle_pitch: 0.5448, l_ankle_roll: -0.0598, r_hip_yaw: -0.0068, r_hip_roll: -0.0772, r_hip_pitch: 0.435, r_knee: 0.7721, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0682}
- beat: 14
  pose: {head_pan: 0.0089, head_tilt: -0.2773, l_shoulder_pitch: -0.0022, l_shoulder_roll: 0.2327, l_elbow: 2.0294, r_shoulder_pitch: -0.0497, r_shoulder_roll: -0.2153, r_elbow: 2.0226, l_hip_yaw: -0.0132,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0665, l_knee: 0.659, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0597, r_hip_yaw: -0.0071, r_hip_roll: -0.0773, r_hip_pitch: 0.4349, r_knee: 0.7721, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0682}
- beat: 14.125
  pose: {head_pan: 0.0088, head_tilt: -0.2781, l_shoulder_pitch: -0.0008, l_shoulder_roll: 0.2312, l_elbow: 2.0362, r_shoulder_pitch: -0.0468, r_shoulder_roll: -0.2157, r_elbow: 2.0295, l_hip_yaw: -0.0134,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0666, l_knee: 0.6591, l_ankle_pitch: 0.5447, l_ankle_roll: -0.0597, r_hip_yaw: -0.0073, r_hip_roll: -0.0773, r_hip_pitch: 0.4349, r_knee: 0.772, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0682}
- beat: 14.25
  pose: {head_pan: 0.0087, head_tilt: -0.2793, l_shoulder_pitch: 0.0015, l_shoulder_roll: 0.2286, l_elbow: 2.0471, r_shoulder_pitch: -0.0414, r_shoulder_roll: -0.2162, r_elbow: 2.0398, l_hip_yaw: -0.0138,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0668, l_knee: 0.6592, l_ankle_pitch: 0.5446, l_ankle_roll: -0.0597, r_hip_yaw: -0.0077, r_hip_roll: -0.0773, r_hip_pitch: 0.4348, r_knee: 0.7719, r_ankle_pitch: 0.2893,
    r_ankle_roll: 0.0683}
- beat: 14.375
  pose: {head_pan: 0.0085, head_tilt: -0.281, l_shoulder_pitch: 0.0051, l_shoulder_roll: 0.2251, l_elbow: 2.0637, r_shoulder_pitch: -0.0331, r_shoulder_roll: -0.2165, r_elbow: 2.0526, l_hip_yaw: -0.0146,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0673, l_knee: 0.6595, l_ankle_pitch: 0.5445, l_ankle_roll: -0.0597, r_hip_yaw: -0.0085, r_hip_roll: -0.0771, r_hip_pitch: 0.4346, r_knee: 0.7714, r_ankle_pitch: 0.2891,
    r_ankle_roll: 0.0683}
- beat: 14.5
  pose: {head_pan: 0.0082, head_tilt: -0.2829, l_shoulder_pitch: 0.0102, l_shoulder_roll: 0.2233, l_elbow: 2.0853, r_shoulder_pitch: -0.0275, r_shoulder_roll: -0.2174, r_elbow: 2.0671, l_hip_yaw: -0.016,
    l_hip_roll: 0.051, l_hip_pitch: 0.0682, l_knee: 0.6598, l_ankle_pitch: 0.5442, l_ankle_roll: -0.0597, r_hip_yaw: -0.01, r_hip_roll: -0.0768, r_hip_pitch: 0.4346, r_knee: 0.7708, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0682}
- beat: 14.625
  pose: {head_pan: 0.0079, head_tilt: -0.2848, l_shoulder_pitch: 0.0146, l_shoulder_roll: 0.2237, l_elbow: 2.1044, r_shoulder_pitch: -0.025, r_shoulder_roll: -0.2195, r_elbow: 2.0818, l_hip_yaw: -0.0174,
    l_hip_roll: 0.0511, l_hip_pitch: 0.0692, l_knee: 0.66, l_ankle_pitch: 0.5439, l_ankle_roll: -0.0597, r_hip_yaw: -0.0114, r_hip_roll: -0.0767, r_hip_pitch: 0.4347, r_knee: 0.7702, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0682}
- beat: 14.75
  pose: {head_pan: 0.0077, head_tilt: -0.2861, l_shoulder_pitch: 0.0173, l_shoulder_roll: 0.2243, l_elbow: 2.116, r_shoulder_pitch: -0.0223, r_shoulder_roll: -0.2215, r_elbow: 2.0926, l_hip_yaw: -0.0183,
    l_hip_roll: 0.051, l_hip_pitch: 0.07, l_knee: 0.66, l_ankle_pitch: 0.5436, l_ankle_roll: -0.0597, r_hip_yaw: -0.0124, r_hip_roll: -0.0768, r_hip_pitch: 0.4349, r_knee: 0.7699, r_ankle_pitch: 0.2885,
    r_ankle_roll: 0.0682}
- beat: 14.875
  pose: {head_pan: 0.0077, head_tilt: -0.2868, l_shoulder_pitch: 0.019, l_shoulder_roll: 0.2245, l_elbow: 2.1222, r_shoulder_pitch: -0.0202, r_shoulder_roll: -0.2225, r_elbow: 2.0979, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0509, l_hip_pitch: 0.0704, l_knee: 0.66, l_ankle_pitch: 0.5434, l_ankle_roll: -0.0596, r_hip_yaw: -0.0128, r_hip_roll: -0.0769, r_hip_pitch: 0.4351, r_knee: 0.7697, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0683}
- beat: 15
  pose: {head_pan: 0.0077, head_tilt: -0.2872, l_shoulder_pitch: 0.0198, l_shoulder_roll: 0.2246, l_elbow: 2.1254, r_shoulder_pitch: -0.019, r_shoulder_roll: -0.2229, r_elbow: 2.1003, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0507, l_hip_pitch: 0.0705, l_knee: 0.66, l_ankle_pitch: 0.5433, l_ankle_roll: -0.0596, r_hip_yaw: -0.0129, r_hip_roll: -0.077, r_hip_pitch: 0.4352, r_knee: 0.7697, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0683}
- beat: 15.125
  pose: {head_pan: 0.0077, head_tilt: -0.2876, l_shoulder_pitch: 0.0206, l_shoulder_roll: 0.2247, l_elbow: 2.1281, r_shoulder_pitch: -0.0181, r_shoulder_roll: -0.2231, r_elbow: 2.1016, l_hip_yaw: -0.0188,
    l_hip_roll: 0.0506, l_hip_pitch: 0.0706, l_knee: 0.6599, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0595, r_hip_yaw: -0.0129, r_hip_roll: -0.0771, r_hip_pitch: 0.4353, r_knee: 0.7697, r_ankle_pitch: 0.2883,
    r_ankle_roll: 0.0684}
- beat: 15.25
  pose: {head_pan: 0.0078, head_tilt: -0.2883, l_shoulder_pitch: 0.0215, l_shoulder_roll: 0.2249, l_elbow: 2.1319, r_shoulder_pitch: -0.017, r_shoulder_roll: -0.2233, r_elbow: 2.1023, l_hip_yaw: -0.0187,
    l_hip_roll: 0.0505, l_hip_pitch: 0.0707, l_knee: 0.6599, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0595, r_hip_yaw: -0.0128, r_hip_roll: -0.0773, r_hip_pitch: 0.4354, r_knee: 0.7697, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0684}
- beat: 15.375
  pose: {head_pan: 0.0081, head_tilt: -0.2892, l_shoulder_pitch: 0.0226, l_shoulder_roll: 0.2256, l_elbow: 2.1364, r_shoulder_pitch: -0.0164, r_shoulder_roll: -0.2232, r_elbow: 2.1006, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0502, l_hip_pitch: 0.0707, l_knee: 0.6597, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0594, r_hip_yaw: -0.0124, r_hip_roll: -0.0776, r_hip_pitch: 0.4357, r_knee: 0.7699, r_ankle_pitch: 0.2881,
    r_ankle_roll: 0.0685}
- beat: 15.5
  pose: {head_pan: 0.0083, head_tilt: -0.29, l_shoulder_pitch: 0.0239, l_shoulder_roll: 0.2274, l_elbow: 2.1412, r_shoulder_pitch: -0.017, r_shoulder_roll: -0.2228, r_elbow: 2.0978, l_hip_yaw: -0.0177,
    l_hip_roll: 0.0498, l_hip_pitch: 0.0705, l_knee: 0.6595, l_ankle_pitch: 0.543, l_ankle_roll: -0.0592, r_hip_yaw: -0.0119, r_hip_roll: -0.078, r_hip_pitch: 0.436, r_knee: 0.7702, r_ankle_pitch: 0.2882,
    r_ankle_roll: 0.0687}
- beat: 15.625
  pose: {head_pan: 0.0085, head_tilt: -0.2902, l_shoulder_pitch: 0.0248, l_shoulder_roll: 0.2293, l_elbow: 2.146, r_shoulder_pitch: -0.02, r_shoulder_roll: -0.2219, r_elbow: 2.0967, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0495, l_hip_pitch: 0.0702, l_knee: 0.6592, l_ankle_pitch: 0.5431, l_ankle_roll: -0.0592, r_hip_yaw: -0.0115, r_hip_roll: -0.0783, r_hip_pitch: 0.4361, r_knee: 0.7705, r_ankle_pitch: 0.2884,
    r_ankle_roll: 0.0688}
- beat: 15.75
  pose: {head_pan: 0.0085, head_tilt: -0.2905, l_shoulder_pitch: 0.0247, l_shoulder_roll: 0.2305, l_elbow: 2.1494, r_shoulder_pitch: -0.0239, r_shoulder_roll: -0.2213, r_elbow: 2.097, l_hip_yaw: -0.0169,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0697, l_knee: 0.6591, l_ankle_pitch: 0.5432, l_ankle_roll: -0.0592, r_hip_yaw: -0.011, r_hip_roll: -0.0784, r_hip_pitch: 0.436, r_knee: 0.7708, r_ankle_pitch: 0.2886,
    r_ankle_roll: 0.0688}
- beat: 15.875
  pose: {head_pan: 0.0084, head_tilt: -0.2907, l_shoulder_pitch: 0.0243, l_shoulder_roll: 0.2313, l_elbow: 2.1514, r_shoulder_pitch: -0.0267, r_shoulder_roll: -0.2211, r_elbow: 2.0977, l_hip_yaw: -0.0166,
    l_hip_roll: 0.0494, l_hip_pitch: 0.0693, l_knee: 0.659, l_ankle_pitch: 0.5434, l_ankle_roll: -0.0592, r_hip_yaw: -0.0107, r_hip_roll: -0.0784, r_hip_pitch: 0.4359, r_knee: 0.7711, r_ankle_pitch: 0.2888,
    r_ankle_roll: 0.0687}
- beat: 16
  pose: {head_pan: 0.0084, head_tilt: -0.2909, l_shoulder_pitch: 0.024, l_shoulder_roll: 0.2318, l_elbow: 2.1526, r_shoulder_pitch: -0.0285, r_shoulder_roll: -0.2212, r_elbow: 2.0982, l_hip_yaw: -0.0165,
    l_hip_roll: 0.0494, l_hip_pitch: 0.069, l_knee: 0.659, l_ankle_pitch: 0.5435, l_ankle_roll: -0.0592, r_hip_yaw: -0.0105, r_hip_roll: -0.0784, r_hip_pitch: 0.4357, r_knee: 0.7712, r_ankle_pitch: 0.289,
    r_ankle_roll: 0.0687}
