# retargeted by dance import-bvh from test.bvh
name: bvhtools_test_bars_093_096
beats: 16
tempo_bpm: 152.86
description: retargeted from test.bvh, bars 93-96, amplitude 60%, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0168, head_tilt: -0.0791, l_shoulder_pitch: 0.4413, l_shoulder_roll: 0.1007, l_elbow: 1.2775, r_shoulder_pitch: 0.3941, r_shoulder_roll: -0.2114, r_elbow: 1.5371, l_hip_yaw: -0.0219,
    l_hip_roll: 0.0688, l_hip_pitch: 0.4992, l_knee: 0.696, l_ankle_pitch: 0.223, l_ankle_roll: -0.0606, r_hip_yaw: -0.025, r_hip_roll: -0.0482, r_hip_pitch: 0.232, r_knee: 0.6769, r_ankle_pitch: 0.4711,
    r_ankle_roll: 0.0564}
- beat: 0.125
  pose: {head_pan: -0.018, head_tilt: -0.0818, l_shoulder_pitch: 0.4367, l_shoulder_roll: 0.1149, l_elbow: 1.303, r_shoulder_pitch: 0.4451, r_shoulder_roll: -0.2022, r_elbow: 1.4966, l_hip_yaw: -0.0183,
    l_hip_roll: 0.0651, l_hip_pitch: 0.4943, l_knee: 0.6955, l_ankle_pitch: 0.2241, l_ankle_roll: -0.0597, r_hip_yaw: -0.021, r_hip_roll: -0.0519, r_hip_pitch: 0.2301, r_knee: 0.6798, r_ankle_pitch: 0.4725,
    r_ankle_roll: 0.0573}
- beat: 0.25
  pose: {head_pan: -0.0199, head_tilt: -0.0856, l_shoulder_pitch: 0.4275, l_shoulder_roll: 0.1339, l_elbow: 1.3409, r_shoulder_pitch: 0.5184, r_shoulder_roll: -0.1818, r_elbow: 1.4308, l_hip_yaw: -0.0206,
    l_hip_roll: 0.0597, l_hip_pitch: 0.4888, l_knee: 0.6938, l_ankle_pitch: 0.2237, l_ankle_roll: -0.0584, r_hip_yaw: -0.0228, r_hip_roll: -0.0573, r_hip_pitch: 0.2269, r_knee: 0.6841, r_ankle_pitch: 0.476,
    r_ankle_roll: 0.0586}
- beat: 0.375
  pose: {head_pan: -0.0229, head_tilt: -0.0895, l_shoulder_pitch: 0.4117, l_shoulder_roll: 0.1574, l_elbow: 1.3941, r_shoulder_pitch: 0.6164, r_shoulder_roll: -0.1395, r_elbow: 1.3292, l_hip_yaw: -0.0347,
    l_hip_roll: 0.0532, l_hip_pitch: 0.4841, l_knee: 0.6906, l_ankle_pitch: 0.2206, l_ankle_roll: -0.0575, r_hip_yaw: -0.0363, r_hip_roll: -0.0641, r_hip_pitch: 0.2218, r_knee: 0.6901, r_ankle_pitch: 0.4824,
    r_ankle_roll: 0.0598}
- beat: 0.5
  pose: {head_pan: -0.0279, head_tilt: -0.0919, l_shoulder_pitch: 0.3923, l_shoulder_roll: 0.1832, l_elbow: 1.4503, r_shoulder_pitch: 0.7199, r_shoulder_roll: -0.0677, r_elbow: 1.1963, l_hip_yaw: -0.0631,
    l_hip_roll: 0.0493, l_hip_pitch: 0.4833, l_knee: 0.6868, l_ankle_pitch: 0.2141, l_ankle_roll: -0.0584, r_hip_yaw: -0.0644, r_hip_roll: -0.0687, r_hip_pitch: 0.2153, r_knee: 0.6955, r_ankle_pitch: 0.4907,
    r_ankle_roll: 0.0596}
- beat: 0.625
  pose: {head_pan: -0.0341, head_tilt: -0.0921, l_shoulder_pitch: 0.375, l_shoulder_roll: 0.2064, l_elbow: 1.4884, r_shoulder_pitch: 0.7968, r_shoulder_roll: 0.022, r_elbow: 1.0595, l_hip_yaw: -0.0966,
    l_hip_roll: 0.0512, l_hip_pitch: 0.4871, l_knee: 0.6839, l_ankle_pitch: 0.2065, l_ankle_roll: -0.0619, r_hip_yaw: -0.0977, r_hip_roll: -0.0679, r_hip_pitch: 0.2099, r_knee: 0.6982, r_ankle_pitch: 0.498,
    r_ankle_roll: 0.0571}
- beat: 0.75
  pose: {head_pan: -0.04, head_tilt: -0.0923, l_shoulder_pitch: 0.3615, l_shoulder_roll: 0.2215, l_elbow: 1.5046, r_shoulder_pitch: 0.8351, r_shoulder_roll: 0.0999, r_elbow: 0.9522, l_hip_yaw: -0.1261,
    l_hip_roll: 0.0574, l_hip_pitch: 0.4928, l_knee: 0.6829, l_ankle_pitch: 0.2006, l_ankle_roll: -0.0667, r_hip_yaw: -0.1274, r_hip_roll: -0.0629, r_hip_pitch: 0.2054, r_knee: 0.6978, r_ankle_pitch: 0.5029,
    r_ankle_roll: 0.0536}
- beat: 0.875
  pose: {head_pan: -0.0446, head_tilt: -0.0931, l_shoulder_pitch: 0.3519, l_shoulder_roll: 0.2295, l_elbow: 1.5089, r_shoulder_pitch: 0.8503, r_shoulder_roll: 0.1505, r_elbow: 0.882, l_hip_yaw: -0.1496,
    l_hip_roll: 0.064, l_hip_pitch: 0.4981, l_knee: 0.6833, l_ankle_pitch: 0.1966, l_ankle_roll: -0.071, r_hip_yaw: -0.151, r_hip_roll: -0.0575, r_hip_pitch: 0.2012, r_knee: 0.6962, r_ankle_pitch: 0.5063,
    r_ankle_roll: 0.0506}
- beat: 1
  pose: {head_pan: -0.0478, head_tilt: -0.0946, l_shoulder_pitch: 0.3445, l_shoulder_roll: 0.2335, l_elbow: 1.5082, r_shoulder_pitch: 0.8546, r_shoulder_roll: 0.178, r_elbow: 0.8376, l_hip_yaw: -0.1684,
    l_hip_roll: 0.0697, l_hip_pitch: 0.5024, l_knee: 0.6841, l_ankle_pitch: 0.1938, l_ankle_roll: -0.0742, r_hip_yaw: -0.1699, r_hip_roll: -0.053, r_hip_pitch: 0.1975, r_knee: 0.6943, r_ankle_pitch: 0.5089,
    r_ankle_roll: 0.0485}
- beat: 1.125
  pose: {head_pan: -0.0502, head_tilt: -0.0966, l_shoulder_pitch: 0.3373, l_shoulder_roll: 0.2355, l_elbow: 1.5054, r_shoulder_pitch: 0.8546, r_shoulder_roll: 0.1926, r_elbow: 0.8041, l_hip_yaw: -0.1858,
    l_hip_roll: 0.0746, l_hip_pitch: 0.5064, l_knee: 0.6852, l_ankle_pitch: 0.1914, l_ankle_roll: -0.0769, r_hip_yaw: -0.1874, r_hip_roll: -0.0491, r_hip_pitch: 0.1937, r_knee: 0.6924, r_ankle_pitch: 0.5113,
    r_ankle_roll: 0.0469}
- beat: 1.25
  pose: {head_pan: -0.0519, head_tilt: -0.0995, l_shoulder_pitch: 0.3288, l_shoulder_roll: 0.2348, l_elbow: 1.5011, r_shoulder_pitch: 0.8517, r_shoulder_roll: 0.1985, r_elbow: 0.776, l_hip_yaw: -0.2037,
    l_hip_roll: 0.0795, l_hip_pitch: 0.5103, l_knee: 0.6866, l_ankle_pitch: 0.1893, l_ankle_roll: -0.0794, r_hip_yaw: -0.2053, r_hip_roll: -0.0456, r_hip_pitch: 0.1895, r_knee: 0.6903, r_ankle_pitch: 0.5137,
    r_ankle_roll: 0.0457}
- beat: 1.375
  pose: {head_pan: -0.053, head_tilt: -0.1028, l_shoulder_pitch: 0.3195, l_shoulder_roll: 0.2295, l_elbow: 1.4955, r_shoulder_pitch: 0.8471, r_shoulder_roll: 0.1999, r_elbow: 0.7546, l_hip_yaw: -0.2205,
    l_hip_roll: 0.0847, l_hip_pitch: 0.5139, l_knee: 0.6888, l_ankle_pitch: 0.1879, l_ankle_roll: -0.0818, r_hip_yaw: -0.2221, r_hip_roll: -0.0417, r_hip_pitch: 0.1847, r_knee: 0.6877, r_ankle_pitch: 0.5158,
    r_ankle_roll: 0.0446}
- beat: 1.5
  pose: {head_pan: -0.0537, head_tilt: -0.1049, l_shoulder_pitch: 0.3127, l_shoulder_roll: 0.2189, l_elbow: 1.4901, r_shoulder_pitch: 0.8435, r_shoulder_roll: 0.2, r_elbow: 0.7442, l_hip_yaw: -0.2303, l_hip_roll: 0.0901,
    l_hip_pitch: 0.5163, l_knee: 0.6917, l_ankle_pitch: 0.188, l_ankle_roll: -0.0839, r_hip_yaw: -0.2319, r_hip_roll: -0.0372, r_hip_pitch: 0.1808, r_knee: 0.6848, r_ankle_pitch: 0.5165, r_ankle_roll: 0.0433}
- beat: 1.625
  pose: {head_pan: -0.0539, head_tilt: -0.1053, l_shoulder_pitch: 0.3096, l_shoulder_roll: 0.2102, l_elbow: 1.4852, r_shoulder_pitch: 0.8426, r_shoulder_roll: 0.2, r_elbow: 0.7381, l_hip_yaw: -0.2333, l_hip_roll: 0.0939,
    l_hip_pitch: 0.5178, l_knee: 0.6938, l_ankle_pitch: 0.1885, l_ankle_roll: -0.0853, r_hip_yaw: -0.2349, r_hip_roll: -0.0337, r_hip_pitch: 0.1792, r_knee: 0.6828, r_ankle_pitch: 0.516, r_ankle_roll: 0.0423}
- beat: 1.75
  pose: {head_pan: -0.0537, head_tilt: -0.1054, l_shoulder_pitch: 0.3094, l_shoulder_roll: 0.2072, l_elbow: 1.4823, r_shoulder_pitch: 0.8433, r_shoulder_roll: 0.2, r_elbow: 0.7347, l_hip_yaw: -0.2319, l_hip_roll: 0.0958,
    l_hip_pitch: 0.5183, l_knee: 0.6947, l_ankle_pitch: 0.189, l_ankle_roll: -0.0858, r_hip_yaw: -0.2335, r_hip_roll: -0.0316, r_hip_pitch: 0.1793, r_knee: 0.6818, r_ankle_pitch: 0.5152, r_ankle_roll: 0.0416}
- beat: 1.875
  pose: {head_pan: -0.0535, head_tilt: -0.1059, l_shoulder_pitch: 0.3105, l_shoulder_roll: 0.2069, l_elbow: 1.4822, r_shoulder_pitch: 0.8444, r_shoulder_roll: 0.2, r_elbow: 0.734, l_hip_yaw: -0.2285, l_hip_roll: 0.0969,
    l_hip_pitch: 0.5182, l_knee: 0.6954, l_ankle_pitch: 0.1898, l_ankle_roll: -0.0861, r_hip_yaw: -0.2301, r_hip_roll: -0.0303, r_hip_pitch: 0.1797, r_knee: 0.6813, r_ankle_pitch: 0.5142, r_ankle_roll: 0.0411}
- beat: 2
  pose: {head_pan: -0.0534, head_tilt: -0.1065, l_shoulder_pitch: 0.3123, l_shoulder_roll: 0.207, l_elbow: 1.4834, r_shoulder_pitch: 0.8456, r_shoulder_roll: 0.2, r_elbow: 0.7345, l_hip_yaw: -0.2247, l_hip_roll: 0.0978,
    l_hip_pitch: 0.5179, l_knee: 0.6961, l_ankle_pitch: 0.1908, l_ankle_roll: -0.0862, r_hip_yaw: -0.2263, r_hip_roll: -0.0291, r_hip_pitch: 0.18, r_knee: 0.6808, r_ankle_pitch: 0.5132, r_ankle_roll: 0.0406}
- beat: 2.125
  pose: {head_pan: -0.0533, head_tilt: -0.107, l_shoulder_pitch: 0.3144, l_shoulder_roll: 0.2071, l_elbow: 1.4855, r_shoulder_pitch: 0.8469, r_shoulder_roll: 0.2, r_elbow: 0.7356, l_hip_yaw: -0.2206, l_hip_roll: 0.0987,
    l_hip_pitch: 0.5174, l_knee: 0.697, l_ankle_pitch: 0.192, l_ankle_roll: -0.0864, r_hip_yaw: -0.2222, r_hip_roll: -0.0278, r_hip_pitch: 0.1802, r_knee: 0.6802, r_ankle_pitch: 0.5122, r_ankle_roll: 0.0401}
- beat: 2.25
  pose: {head_pan: -0.0533, head_tilt: -0.1075, l_shoulder_pitch: 0.3172, l_shoulder_roll: 0.2074, l_elbow: 1.4881, r_shoulder_pitch: 0.8487, r_shoulder_roll: 0.2, r_elbow: 0.7369, l_hip_yaw: -0.2158, l_hip_roll: 0.1,
    l_hip_pitch: 0.5169, l_knee: 0.6982, l_ankle_pitch: 0.1933, l_ankle_roll: -0.0866, r_hip_yaw: -0.2173, r_hip_roll: -0.0261, r_hip_pitch: 0.1805, r_knee: 0.6795, r_ankle_pitch: 0.5109, r_ankle_roll: 0.0395}
- beat: 2.375
  pose: {head_pan: -0.0531, head_tilt: -0.1076, l_shoulder_pitch: 0.3197, l_shoulder_roll: 0.2089, l_elbow: 1.4904, r_shoulder_pitch: 0.8505, r_shoulder_roll: 0.2, r_elbow: 0.7377, l_hip_yaw: -0.2109, l_hip_roll: 0.1015,
    l_hip_pitch: 0.5167, l_knee: 0.699, l_ankle_pitch: 0.1944, l_ankle_roll: -0.087, r_hip_yaw: -0.2124, r_hip_roll: -0.0242, r_hip_pitch: 0.1813, r_knee: 0.6788, r_ankle_pitch: 0.5095, r_ankle_roll: 0.0388}
- beat: 2.5
  pose: {head_pan: -0.0527, head_tilt: -0.1073, l_shoulder_pitch: 0.3215, l_shoulder_roll: 0.2113, l_elbow: 1.4906, r_shoulder_pitch: 0.8516, r_shoulder_roll: 0.2, r_elbow: 0.7367, l_hip_yaw: -0.2065, l_hip_roll: 0.1027,
    l_hip_pitch: 0.5172, l_knee: 0.699, l_ankle_pitch: 0.1946, l_ankle_roll: -0.0872, r_hip_yaw: -0.2081, r_hip_roll: -0.0227, r_hip_pitch: 0.1832, r_knee: 0.6784, r_ankle_pitch: 0.508, r_ankle_roll: 0.0382}
- beat: 2.625
  pose: {head_pan: -0.0524, head_tilt: -0.1072, l_shoulder_pitch: 0.3229, l_shoulder_roll: 0.2132, l_elbow: 1.489, r_shoulder_pitch: 0.852, r_shoulder_roll: 0.2, r_elbow: 0.7346, l_hip_yaw: -0.2023, l_hip_roll: 0.1032,
    l_hip_pitch: 0.5183, l_knee: 0.6979, l_ankle_pitch: 0.194, l_ankle_roll: -0.0873, r_hip_yaw: -0.2041, r_hip_roll: -0.0219, r_hip_pitch: 0.1863, r_knee: 0.6784, r_ankle_pitch: 0.5065, r_ankle_roll: 0.0378}
- beat: 2.75
  pose: {head_pan: -0.0523, head_tilt: -0.1073, l_shoulder_pitch: 0.3243, l_shoulder_roll: 0.2138, l_elbow: 1.4864, r_shoulder_pitch: 0.8524, r_shoulder_roll: 0.2, r_elbow: 0.7321, l_hip_yaw: -0.1981, l_hip_roll: 0.1033,
    l_hip_pitch: 0.5193, l_knee: 0.6965, l_ankle_pitch: 0.1932, l_ankle_roll: -0.0872, r_hip_yaw: -0.2001, r_hip_roll: -0.0214, r_hip_pitch: 0.1895, r_knee: 0.6787, r_ankle_pitch: 0.505, r_ankle_roll: 0.0376}
- beat: 2.875
  pose: {head_pan: -0.0523, head_tilt: -0.1075, l_shoulder_pitch: 0.3252, l_shoulder_roll: 0.214, l_elbow: 1.4836, r_shoulder_pitch: 0.8525, r_shoulder_roll: 0.2, r_elbow: 0.7297, l_hip_yaw: -0.194, l_hip_roll: 0.1036,
    l_hip_pitch: 0.5201, l_knee: 0.6956, l_ankle_pitch: 0.1927, l_ankle_roll: -0.0871, r_hip_yaw: -0.1962, r_hip_roll: -0.0209, r_hip_pitch: 0.1923, r_knee: 0.6788, r_ankle_pitch: 0.5036, r_ankle_roll: 0.0374}
- beat: 3
  pose: {head_pan: -0.0524, head_tilt: -0.1075, l_shoulder_pitch: 0.3256, l_shoulder_roll: 0.2141, l_elbow: 1.4812, r_shoulder_pitch: 0.8524, r_shoulder_roll: 0.2, r_elbow: 0.7275, l_hip_yaw: -0.1904, l_hip_roll: 0.104,
    l_hip_pitch: 0.5208, l_knee: 0.695, l_ankle_pitch: 0.1925, l_ankle_roll: -0.0871, r_hip_yaw: -0.1927, r_hip_roll: -0.0202, r_hip_pitch: 0.1944, r_knee: 0.6787, r_ankle_pitch: 0.5024, r_ankle_roll: 0.0371}
- beat: 3.125
  pose: {head_pan: -0.0523, head_tilt: -0.1074, l_shoulder_pitch: 0.3256, l_shoulder_roll: 0.2141, l_elbow: 1.479, r_shoulder_pitch: 0.852, r_shoulder_roll: 0.2, r_elbow: 0.7254, l_hip_yaw: -0.1866, l_hip_roll: 0.1047,
    l_hip_pitch: 0.5215, l_knee: 0.6946, l_ankle_pitch: 0.1924, l_ankle_roll: -0.0872, r_hip_yaw: -0.189, r_hip_roll: -0.0192, r_hip_pitch: 0.1966, r_knee: 0.6785, r_ankle_pitch: 0.501, r_ankle_roll: 0.0367}
- beat: 3.25
  pose: {head_pan: -0.0522, head_tilt: -0.1074, l_shoulder_pitch: 0.3251, l_shoulder_roll: 0.2138, l_elbow: 1.4769, r_shoulder_pitch: 0.8513, r_shoulder_roll: 0.2, r_elbow: 0.7232, l_hip_yaw: -0.182, l_hip_roll: 0.1057,
    l_hip_pitch: 0.5223, l_knee: 0.6942, l_ankle_pitch: 0.1923, l_ankle_roll: -0.0874, r_hip_yaw: -0.1845, r_hip_roll: -0.0179, r_hip_pitch: 0.199, r_knee: 0.6781, r_ankle_pitch: 0.4994, r_ankle_roll: 0.0363}
- beat: 3.375
  pose: {head_pan: -0.0521, head_tilt: -0.1076, l_shoulder_pitch: 0.3241, l_shoulder_roll: 0.2131, l_elbow: 1.476, r_shoulder_pitch: 0.8504, r_shoulder_roll: 0.2, r_elbow: 0.7217, l_hip_yaw: -0.1769, l_hip_roll: 0.1068,
    l_hip_pitch: 0.5233, l_knee: 0.6939, l_ankle_pitch: 0.1923, l_ankle_roll: -0.0876, r_hip_yaw: -0.1796, r_hip_roll: -0.0164, r_hip_pitch: 0.2016, r_knee: 0.6776, r_ankle_pitch: 0.4975, r_ankle_roll: 0.0357}
- beat: 3.5
  pose: {head_pan: -0.0519, head_tilt: -0.1084, l_shoulder_pitch: 0.3234, l_shoulder_roll: 0.2129, l_elbow: 1.4767, r_shoulder_pitch: 0.8499, r_shoulder_roll: 0.2, r_elbow: 0.7219, l_hip_yaw: -0.1725, l_hip_roll: 0.1078,
    l_hip_pitch: 0.524, l_knee: 0.6938, l_ankle_pitch: 0.1925, l_ankle_roll: -0.0877, r_hip_yaw: -0.1753, r_hip_roll: -0.0152, r_hip_pitch: 0.2037, r_knee: 0.6771, r_ankle_pitch: 0.496, r_ankle_roll: 0.0353}
- beat: 3.625
  pose: {head_pan: -0.052, head_tilt: -0.1095, l_shoulder_pitch: 0.3241, l_shoulder_roll: 0.2138, l_elbow: 1.478, r_shoulder_pitch: 0.8507, r_shoulder_roll: 0.2, r_elbow: 0.7231, l_hip_yaw: -0.1703, l_hip_roll: 0.1084,
    l_hip_pitch: 0.5242, l_knee: 0.6939, l_ankle_pitch: 0.1927, l_ankle_roll: -0.0879, r_hip_yaw: -0.1731, r_hip_roll: -0.0144, r_hip_pitch: 0.2045, r_knee: 0.6768, r_ankle_pitch: 0.4952, r_ankle_roll: 0.035}
- beat: 3.75
  pose: {head_pan: -0.0521, head_tilt: -0.1106, l_shoulder_pitch: 0.3258, l_shoulder_roll: 0.215, l_elbow: 1.4789, r_shoulder_pitch: 0.8527, r_shoulder_roll: 0.2, r_elbow: 0.7237, l_hip_yaw: -0.1704, l_hip_roll: 0.1088,
    l_hip_pitch: 0.5243, l_knee: 0.694, l_ankle_pitch: 0.1927, l_ankle_roll: -0.088, r_hip_yaw: -0.1732, r_hip_roll: -0.0141, r_hip_pitch: 0.2044, r_knee: 0.6767, r_ankle_pitch: 0.4952, r_ankle_roll: 0.0349}
- beat: 3.875
  pose: {head_pan: -0.052, head_tilt: -0.1117, l_shoulder_pitch: 0.3272, l_shoulder_roll: 0.2161, l_elbow: 1.4799, r_shoulder_pitch: 0.8547, r_shoulder_roll: 0.2, r_elbow: 0.7239, l_hip_yaw: -0.1714, l_hip_roll: 0.1089,
    l_hip_pitch: 0.5243, l_knee: 0.6941, l_ankle_pitch: 0.1926, l_ankle_roll: -0.0881, r_hip_yaw: -0.1742, r_hip_roll: -0.0141, r_hip_pitch: 0.2041, r_knee: 0.6768, r_ankle_pitch: 0.4954, r_ankle_roll: 0.0348}
- beat: 4
  pose: {head_pan: -0.0517, head_tilt: -0.1129, l_shoulder_pitch: 0.328, l_shoulder_roll: 0.2172, l_elbow: 1.4811, r_shoulder_pitch: 0.8562, r_shoulder_roll: 0.2, r_elbow: 0.7243, l_hip_yaw: -0.1726, l_hip_roll: 0.1087,
    l_hip_pitch: 0.5243, l_knee: 0.694, l_ankle_pitch: 0.1924, l_ankle_roll: -0.0881, r_hip_yaw: -0.1754, r_hip_roll: -0.0143, r_hip_pitch: 0.2037, r_knee: 0.6769, r_ankle_pitch: 0.4957, r_ankle_roll: 0.0349}
- beat: 4.125
  pose: {head_pan: -0.0514, head_tilt: -0.1142, l_shoulder_pitch: 0.3282, l_shoulder_roll: 0.2184, l_elbow: 1.4824, r_shoulder_pitch: 0.8574, r_shoulder_roll: 0.2, r_elbow: 0.7247, l_hip_yaw: -0.174, l_hip_roll: 0.1083,
    l_hip_pitch: 0.5241, l_knee: 0.6939, l_ankle_pitch: 0.1922, l_ankle_roll: -0.088, r_hip_yaw: -0.1767, r_hip_roll: -0.0148, r_hip_pitch: 0.2033, r_knee: 0.6772, r_ankle_pitch: 0.4962, r_ankle_roll: 0.0351}
- beat: 4.25
  pose: {head_pan: -0.0511, head_tilt: -0.1158, l_shoulder_pitch: 0.3276, l_shoulder_roll: 0.2198, l_elbow: 1.4837, r_shoulder_pitch: 0.858, r_shoulder_roll: 0.2, r_elbow: 0.725, l_hip_yaw: -0.1757, l_hip_roll: 0.1074,
    l_hip_pitch: 0.5236, l_knee: 0.6936, l_ankle_pitch: 0.192, l_ankle_roll: -0.0878, r_hip_yaw: -0.1784, r_hip_roll: -0.0158, r_hip_pitch: 0.2026, r_knee: 0.6776, r_ankle_pitch: 0.497, r_ankle_roll: 0.0354}
- beat: 4.375
  pose: {head_pan: -0.051, head_tilt: -0.1173, l_shoulder_pitch: 0.3256, l_shoulder_roll: 0.2203, l_elbow: 1.4838, r_shoulder_pitch: 0.8574, r_shoulder_roll: 0.2, r_elbow: 0.7244, l_hip_yaw: -0.1779, l_hip_roll: 0.1053,
    l_hip_pitch: 0.5224, l_knee: 0.6933, l_ankle_pitch: 0.192, l_ankle_roll: -0.0872, r_hip_yaw: -0.1805, r_hip_roll: -0.0181, r_hip_pitch: 0.2012, r_knee: 0.6786, r_ankle_pitch: 0.4983, r_ankle_roll: 0.0362}
- beat: 4.5
  pose: {head_pan: -0.0512, head_tilt: -0.118, l_shoulder_pitch: 0.3219, l_shoulder_roll: 0.2179, l_elbow: 1.4819, r_shoulder_pitch: 0.8552, r_shoulder_roll: 0.2, r_elbow: 0.7223, l_hip_yaw: -0.18, l_hip_roll: 0.1006,
    l_hip_pitch: 0.5203, l_knee: 0.6919, l_ankle_pitch: 0.1917, l_ankle_roll: -0.0856, r_hip_yaw: -0.1824, r_hip_roll: -0.0228, r_hip_pitch: 0.2002, r_knee: 0.6806, r_ankle_pitch: 0.5004, r_ankle_roll: 0.0378}
- beat: 4.625
  pose: {head_pan: -0.0512, head_tilt: -0.1177, l_shoulder_pitch: 0.3172, l_shoulder_roll: 0.2135, l_elbow: 1.4794, r_shoulder_pitch: 0.8524, r_shoulder_roll: 0.2, r_elbow: 0.7204, l_hip_yaw: -0.1807, l_hip_roll: 0.0924,
    l_hip_pitch: 0.518, l_knee: 0.6878, l_ankle_pitch: 0.1898, l_ankle_roll: -0.0827, r_hip_yaw: -0.1831, r_hip_roll: -0.031, r_hip_pitch: 0.2017, r_knee: 0.6846, r_ankle_pitch: 0.5028, r_ankle_roll: 0.0407}
- beat: 4.75
  pose: {head_pan: -0.051, head_tilt: -0.1168, l_shoulder_pitch: 0.3143, l_shoulder_roll: 0.2103, l_elbow: 1.4782, r_shoulder_pitch: 0.8514, r_shoulder_roll: 0.2, r_elbow: 0.7194, l_hip_yaw: -0.1795, l_hip_roll: 0.0824,
    l_hip_pitch: 0.5165, l_knee: 0.6813, l_ankle_pitch: 0.1863, l_ankle_roll: -0.0791, r_hip_yaw: -0.1822, r_hip_roll: -0.0409, r_hip_pitch: 0.2066, r_knee: 0.6899, r_ankle_pitch: 0.5047, r_ankle_roll: 0.0441}
- beat: 4.875
  pose: {head_pan: -0.0508, head_tilt: -0.1159, l_shoulder_pitch: 0.3144, l_shoulder_roll: 0.2084, l_elbow: 1.4781, r_shoulder_pitch: 0.8522, r_shoulder_roll: 0.2, r_elbow: 0.7192, l_hip_yaw: -0.1775, l_hip_roll: 0.0735,
    l_hip_pitch: 0.5159, l_knee: 0.6749, l_ankle_pitch: 0.1825, l_ankle_roll: -0.076, r_hip_yaw: -0.1804, r_hip_roll: -0.0496, r_hip_pitch: 0.2126, r_knee: 0.695, r_ankle_pitch: 0.5059, r_ankle_roll: 0.0471}
- beat: 5
  pose: {head_pan: -0.0505, head_tilt: -0.1153, l_shoulder_pitch: 0.3166, l_shoulder_roll: 0.207, l_elbow: 1.4787, r_shoulder_pitch: 0.8544, r_shoulder_roll: 0.2, r_elbow: 0.7196, l_hip_yaw: -0.1751, l_hip_roll: 0.066,
    l_hip_pitch: 0.5161, l_knee: 0.6687, l_ankle_pitch: 0.1786, l_ankle_roll: -0.0733, r_hip_yaw: -0.1783, r_hip_roll: -0.0569, r_hip_pitch: 0.2191, r_knee: 0.6996, r_ankle_pitch: 0.5065, r_ankle_roll: 0.0497}
- beat: 5.125
  pose: {head_pan: -0.0501, head_tilt: -0.1152, l_shoulder_pitch: 0.3196, l_shoulder_roll: 0.2051, l_elbow: 1.4789, r_shoulder_pitch: 0.8572, r_shoulder_roll: 0.2, r_elbow: 0.72, l_hip_yaw: -0.1728, l_hip_roll: 0.0582,
    l_hip_pitch: 0.517, l_knee: 0.6616, l_ankle_pitch: 0.1739, l_ankle_roll: -0.0705, r_hip_yaw: -0.1764, r_hip_roll: -0.0646, r_hip_pitch: 0.2271, r_knee: 0.7047, r_ankle_pitch: 0.5069, r_ankle_roll: 0.0523}
- beat: 5.25
  pose: {head_pan: -0.049, head_tilt: -0.1159, l_shoulder_pitch: 0.3224, l_shoulder_roll: 0.202, l_elbow: 1.4777, r_shoulder_pitch: 0.8609, r_shoulder_roll: 0.2, r_elbow: 0.7193, l_hip_yaw: -0.1705, l_hip_roll: 0.0477,
    l_hip_pitch: 0.5191, l_knee: 0.6518, l_ankle_pitch: 0.167, l_ankle_roll: -0.0668, r_hip_yaw: -0.1747, r_hip_roll: -0.0749, r_hip_pitch: 0.2386, r_knee: 0.7118, r_ankle_pitch: 0.5076, r_ankle_roll: 0.0559}
- beat: 5.375
  pose: {head_pan: -0.0467, head_tilt: -0.1177, l_shoulder_pitch: 0.3233, l_shoulder_roll: 0.1979, l_elbow: 1.4748, r_shoulder_pitch: 0.8652, r_shoulder_roll: 0.2, r_elbow: 0.7173, l_hip_yaw: -0.1678, l_hip_roll: 0.0334,
    l_hip_pitch: 0.5227, l_knee: 0.6379, l_ankle_pitch: 0.1571, l_ankle_roll: -0.0618, r_hip_yaw: -0.1729, r_hip_roll: -0.0891, r_hip_pitch: 0.2555, r_knee: 0.722, r_ankle_pitch: 0.5084, r_ankle_roll: 0.0609}
- beat: 5.5
  pose: {head_pan: -0.0441, head_tilt: -0.1193, l_shoulder_pitch: 0.3231, l_shoulder_roll: 0.1939, l_elbow: 1.4723, r_shoulder_pitch: 0.8676, r_shoulder_roll: 0.2, r_elbow: 0.717, l_hip_yaw: -0.1601, l_hip_roll: 0.0187,
    l_hip_pitch: 0.5282, l_knee: 0.6226, l_ankle_pitch: 0.1461, l_ankle_roll: -0.0565, r_hip_yaw: -0.1665, r_hip_roll: -0.1034, r_hip_pitch: 0.2774, r_knee: 0.7329, r_ankle_pitch: 0.5075, r_ankle_roll: 0.0659}
- beat: 5.625
  pose: {head_pan: -0.0437, head_tilt: -0.1191, l_shoulder_pitch: 0.3213, l_shoulder_roll: 0.1897, l_elbow: 1.4687, r_shoulder_pitch: 0.8633, r_shoulder_roll: 0.1998, r_elbow: 0.7181, l_hip_yaw: -0.1422,
    l_hip_roll: 0.0121, l_hip_pitch: 0.5343, l_knee: 0.6131, l_ankle_pitch: 0.1399, l_ankle_roll: -0.0535, r_hip_yaw: -0.1496, r_hip_roll: -0.1091, r_hip_pitch: 0.2975, r_knee: 0.738, r_ankle_pitch: 0.5019,
    r_ankle_roll: 0.0679}
- beat: 5.75
  pose: {head_pan: -0.0449, head_tilt: -0.1174, l_shoulder_pitch: 0.3154, l_shoulder_roll: 0.1856, l_elbow: 1.4607, r_shoulder_pitch: 0.8552, r_shoulder_roll: 0.1983, r_elbow: 0.7152, l_hip_yaw: -0.1195,
    l_hip_roll: 0.0149, l_hip_pitch: 0.5381, l_knee: 0.6122, l_ankle_pitch: 0.1407, l_ankle_roll: -0.0537, r_hip_yaw: -0.1275, r_hip_roll: -0.105, r_hip_pitch: 0.3085, r_knee: 0.7353, r_ankle_pitch: 0.4937,
    r_ankle_roll: 0.0665}
- beat: 5.875
  pose: {head_pan: -0.0463, head_tilt: -0.1145, l_shoulder_pitch: 0.308, l_shoulder_roll: 0.1817, l_elbow: 1.4516, r_shoulder_pitch: 0.8475, r_shoulder_roll: 0.1945, r_elbow: 0.7105, l_hip_yaw: -0.0997,
    l_hip_roll: 0.0219, l_hip_pitch: 0.5397, l_knee: 0.6162, l_ankle_pitch: 0.145, l_ankle_roll: -0.0553, r_hip_yaw: -0.1079, r_hip_roll: -0.097, r_hip_pitch: 0.312, r_knee: 0.7291, r_ankle_pitch: 0.486,
    r_ankle_roll: 0.0639}
- beat: 6
  pose: {head_pan: -0.0475, head_tilt: -0.1113, l_shoulder_pitch: 0.301, l_shoulder_roll: 0.1775, l_elbow: 1.4438, r_shoulder_pitch: 0.8406, r_shoulder_roll: 0.1893, r_elbow: 0.7063, l_hip_yaw: -0.084,
    l_hip_roll: 0.0295, l_hip_pitch: 0.5405, l_knee: 0.6214, l_ankle_pitch: 0.15, l_ankle_roll: -0.0572, r_hip_yaw: -0.0922, r_hip_roll: -0.0887, r_hip_pitch: 0.3122, r_knee: 0.7225, r_ankle_pitch: 0.4796,
    r_ankle_roll: 0.0613}
- beat: 6.125
  pose: {head_pan: -0.0488, head_tilt: -0.1075, l_shoulder_pitch: 0.2937, l_shoulder_roll: 0.1725, l_elbow: 1.4368, r_shoulder_pitch: 0.8333, r_shoulder_roll: 0.1832, r_elbow: 0.703, l_hip_yaw: -0.0695,
    l_hip_roll: 0.0377, l_hip_pitch: 0.5413, l_knee: 0.6272, l_ankle_pitch: 0.1552, l_ankle_roll: -0.0594, r_hip_yaw: -0.0777, r_hip_roll: -0.08, r_hip_pitch: 0.3115, r_knee: 0.7155, r_ankle_pitch: 0.4734,
    r_ankle_roll: 0.0585}
- beat: 6.25
  pose: {head_pan: -0.0503, head_tilt: -0.103, l_shoulder_pitch: 0.2855, l_shoulder_roll: 0.1671, l_elbow: 1.4309, r_shoulder_pitch: 0.8249, r_shoulder_roll: 0.1767, r_elbow: 0.7009, l_hip_yaw: -0.0541,
    l_hip_roll: 0.0475, l_hip_pitch: 0.543, l_knee: 0.6338, l_ankle_pitch: 0.1608, l_ankle_roll: -0.0621, r_hip_yaw: -0.0623, r_hip_roll: -0.0696, r_hip_pitch: 0.311, r_knee: 0.7074, r_ankle_pitch: 0.4664,
    r_ankle_roll: 0.0553}
- beat: 6.375
  pose: {head_pan: -0.0522, head_tilt: -0.0982, l_shoulder_pitch: 0.2782, l_shoulder_roll: 0.1635, l_elbow: 1.4272, r_shoulder_pitch: 0.8172, r_shoulder_roll: 0.1718, r_elbow: 0.7001, l_hip_yaw: -0.0387,
    l_hip_roll: 0.0591, l_hip_pitch: 0.5465, l_knee: 0.6404, l_ankle_pitch: 0.1657, l_ankle_roll: -0.0655, r_hip_yaw: -0.0471, r_hip_roll: -0.0576, r_hip_pitch: 0.3119, r_knee: 0.6986, r_ankle_pitch: 0.4584,
    r_ankle_roll: 0.0515}
- beat: 6.5
  pose: {head_pan: -0.0537, head_tilt: -0.0957, l_shoulder_pitch: 0.2753, l_shoulder_roll: 0.1633, l_elbow: 1.4264, r_shoulder_pitch: 0.8137, r_shoulder_roll: 0.1706, r_elbow: 0.6995, l_hip_yaw: -0.0277,
    l_hip_roll: 0.0682, l_hip_pitch: 0.5499, l_knee: 0.645, l_ankle_pitch: 0.1689, l_ankle_roll: -0.0684, r_hip_yaw: -0.0363, r_hip_roll: -0.0482, r_hip_pitch: 0.3133, r_knee: 0.692, r_ankle_pitch: 0.4523,
    r_ankle_roll: 0.0484}
- beat: 6.625
  pose: {head_pan: -0.0538, head_tilt: -0.0955, l_shoulder_pitch: 0.2765, l_shoulder_roll: 0.1652, l_elbow: 1.4273, r_shoulder_pitch: 0.8147, r_shoulder_roll: 0.172, r_elbow: 0.6999, l_hip_yaw: -0.0248,
    l_hip_roll: 0.0689, l_hip_pitch: 0.5493, l_knee: 0.6459, l_ankle_pitch: 0.1699, l_ankle_roll: -0.0686, r_hip_yaw: -0.0334, r_hip_roll: -0.0476, r_hip_pitch: 0.313, r_knee: 0.6914, r_ankle_pitch: 0.4516,
    r_ankle_roll: 0.0482}
- beat: 6.75
  pose: {head_pan: -0.0532, head_tilt: -0.0958, l_shoulder_pitch: 0.2803, l_shoulder_roll: 0.1692, l_elbow: 1.4276, r_shoulder_pitch: 0.8174, r_shoulder_roll: 0.1739, r_elbow: 0.701, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0622, l_hip_pitch: 0.5459, l_knee: 0.643, l_ankle_pitch: 0.1687, l_ankle_roll: -0.0665, r_hip_yaw: -0.0375, r_hip_roll: -0.0543, r_hip_pitch: 0.312, r_knee: 0.6958, r_ankle_pitch: 0.4553,
    r_ankle_roll: 0.0503}
- beat: 6.875
  pose: {head_pan: -0.0523, head_tilt: -0.0962, l_shoulder_pitch: 0.2846, l_shoulder_roll: 0.1751, l_elbow: 1.4262, r_shoulder_pitch: 0.8202, r_shoulder_roll: 0.1755, r_elbow: 0.7013, l_hip_yaw: -0.0362,
    l_hip_roll: 0.0543, l_hip_pitch: 0.5421, l_knee: 0.6395, l_ankle_pitch: 0.1668, l_ankle_roll: -0.0641, r_hip_yaw: -0.0443, r_hip_roll: -0.0624, r_hip_pitch: 0.3105, r_knee: 0.7013, r_ankle_pitch: 0.4603,
    r_ankle_roll: 0.0529}
- beat: 7
  pose: {head_pan: -0.0514, head_tilt: -0.0966, l_shoulder_pitch: 0.2885, l_shoulder_roll: 0.1816, l_elbow: 1.4243, r_shoulder_pitch: 0.8233, r_shoulder_roll: 0.1769, r_elbow: 0.7009, l_hip_yaw: -0.0431,
    l_hip_roll: 0.0474, l_hip_pitch: 0.5389, l_knee: 0.6364, l_ankle_pitch: 0.165, l_ankle_roll: -0.062, r_hip_yaw: -0.051, r_hip_roll: -0.0695, r_hip_pitch: 0.3091, r_knee: 0.7063, r_ankle_pitch: 0.4649,
    r_ankle_roll: 0.0551}
- beat: 7.125
  pose: {head_pan: -0.0505, head_tilt: -0.097, l_shoulder_pitch: 0.293, l_shoulder_roll: 0.1891, l_elbow: 1.4223, r_shoulder_pitch: 0.8272, r_shoulder_roll: 0.1785, r_elbow: 0.7003, l_hip_yaw: -0.0501,
    l_hip_roll: 0.0407, l_hip_pitch: 0.5363, l_knee: 0.633, l_ankle_pitch: 0.1629, l_ankle_roll: -0.0601, r_hip_yaw: -0.0579, r_hip_roll: -0.0764, r_hip_pitch: 0.3083, r_knee: 0.7112, r_ankle_pitch: 0.4692,
    r_ankle_roll: 0.0572}
- beat: 7.25
  pose: {head_pan: -0.0494, head_tilt: -0.0976, l_shoulder_pitch: 0.2991, l_shoulder_roll: 0.199, l_elbow: 1.4203, r_shoulder_pitch: 0.8324, r_shoulder_roll: 0.1813, r_elbow: 0.7, l_hip_yaw: -0.0575, l_hip_roll: 0.0335,
    l_hip_pitch: 0.535, l_knee: 0.6284, l_ankle_pitch: 0.1594, l_ankle_roll: -0.0581, r_hip_yaw: -0.0653, r_hip_roll: -0.0838, r_hip_pitch: 0.3097, r_knee: 0.7167, r_ankle_pitch: 0.4733, r_ankle_roll: 0.0595}
- beat: 7.375
  pose: {head_pan: -0.0484, head_tilt: -0.0987, l_shoulder_pitch: 0.3052, l_shoulder_roll: 0.213, l_elbow: 1.4205, r_shoulder_pitch: 0.837, r_shoulder_roll: 0.1877, r_elbow: 0.7009, l_hip_yaw: -0.0608,
    l_hip_roll: 0.0284, l_hip_pitch: 0.5384, l_knee: 0.6217, l_ankle_pitch: 0.1535, l_ankle_roll: -0.0568, r_hip_yaw: -0.0691, r_hip_roll: -0.089, r_hip_pitch: 0.3178, r_knee: 0.7214, r_ankle_pitch: 0.474,
    r_ankle_roll: 0.0609}
- beat: 7.5
  pose: {head_pan: -0.0482, head_tilt: -0.1004, l_shoulder_pitch: 0.3078, l_shoulder_roll: 0.2297, l_elbow: 1.4229, r_shoulder_pitch: 0.8405, r_shoulder_roll: 0.1957, r_elbow: 0.7026, l_hip_yaw: -0.0557,
    l_hip_roll: 0.0306, l_hip_pitch: 0.5471, l_knee: 0.6165, l_ankle_pitch: 0.1477, l_ankle_roll: -0.0578, r_hip_yaw: -0.0649, r_hip_roll: -0.0866, r_hip_pitch: 0.3308, r_knee: 0.7212, r_ankle_pitch: 0.469,
    r_ankle_roll: 0.0597}
- beat: 7.625
  pose: {head_pan: -0.0494, head_tilt: -0.1019, l_shoulder_pitch: 0.3089, l_shoulder_roll: 0.2412, l_elbow: 1.4237, r_shoulder_pitch: 0.845, r_shoulder_roll: 0.1993, r_elbow: 0.7045, l_hip_yaw: -0.0455,
    l_hip_roll: 0.0412, l_hip_pitch: 0.5565, l_knee: 0.6171, l_ankle_pitch: 0.146, l_ankle_roll: -0.0615, r_hip_yaw: -0.0555, r_hip_roll: -0.0755, r_hip_pitch: 0.34, r_knee: 0.7148, r_ankle_pitch: 0.4603,
    r_ankle_roll: 0.0557}
- beat: 7.75
  pose: {head_pan: -0.0511, head_tilt: -0.102, l_shoulder_pitch: 0.3134, l_shoulder_roll: 0.2449, l_elbow: 1.4223, r_shoulder_pitch: 0.851, r_shoulder_roll: 0.1994, r_elbow: 0.7074, l_hip_yaw: -0.037, l_hip_roll: 0.0548,
    l_hip_pitch: 0.5635, l_knee: 0.6218, l_ankle_pitch: 0.1474, l_ankle_roll: -0.066, r_hip_yaw: -0.0474, r_hip_roll: -0.0617, r_hip_pitch: 0.3428, r_knee: 0.706, r_ankle_pitch: 0.4524, r_ankle_roll: 0.0509}
- beat: 7.875
  pose: {head_pan: -0.0523, head_tilt: -0.1012, l_shoulder_pitch: 0.3204, l_shoulder_roll: 0.245, l_elbow: 1.4209, r_shoulder_pitch: 0.8568, r_shoulder_roll: 0.1982, r_elbow: 0.711, l_hip_yaw: -0.0325,
    l_hip_roll: 0.0662, l_hip_pitch: 0.5682, l_knee: 0.6267, l_ankle_pitch: 0.1493, l_ankle_roll: -0.0697, r_hip_yaw: -0.0431, r_hip_roll: -0.0501, r_hip_pitch: 0.3425, r_knee: 0.6989, r_ankle_pitch: 0.447,
    r_ankle_roll: 0.0471}
- beat: 8
  pose: {head_pan: -0.0532, head_tilt: -0.1005, l_shoulder_pitch: 0.3263, l_shoulder_roll: 0.245, l_elbow: 1.4199, r_shoulder_pitch: 0.8615, r_shoulder_roll: 0.1968, r_elbow: 0.7142, l_hip_yaw: -0.0303,
    l_hip_roll: 0.0747, l_hip_pitch: 0.5712, l_knee: 0.6306, l_ankle_pitch: 0.1509, l_ankle_roll: -0.0726, r_hip_yaw: -0.0409, r_hip_roll: -0.0416, r_hip_pitch: 0.3414, r_knee: 0.6937, r_ankle_pitch: 0.4435,
    r_ankle_roll: 0.0442}
- beat: 8.125
  pose: {head_pan: -0.0537, head_tilt: -0.1, l_shoulder_pitch: 0.3309, l_shoulder_roll: 0.2459, l_elbow: 1.4192, r_shoulder_pitch: 0.8655, r_shoulder_roll: 0.1954, r_elbow: 0.717, l_hip_yaw: -0.0291, l_hip_roll: 0.0818,
    l_hip_pitch: 0.5731, l_knee: 0.6344, l_ankle_pitch: 0.1526, l_ankle_roll: -0.075, r_hip_yaw: -0.0398, r_hip_roll: -0.0345, r_hip_pitch: 0.3394, r_knee: 0.6894, r_ankle_pitch: 0.4411, r_ankle_roll: 0.0418}
- beat: 8.25
  pose: {head_pan: -0.0541, head_tilt: -0.0995, l_shoulder_pitch: 0.3339, l_shoulder_roll: 0.2487, l_elbow: 1.4187, r_shoulder_pitch: 0.869, r_shoulder_roll: 0.1945, r_elbow: 0.7194, l_hip_yaw: -0.0288,
    l_hip_roll: 0.0882, l_hip_pitch: 0.5735, l_knee: 0.6385, l_ankle_pitch: 0.1551, l_ankle_roll: -0.0772, r_hip_yaw: -0.0392, r_hip_roll: -0.0281, r_hip_pitch: 0.3357, r_knee: 0.6856, r_ankle_pitch: 0.4397,
    r_ankle_roll: 0.0396}
- beat: 8.375
  pose: {head_pan: -0.0542, head_tilt: -0.0986, l_shoulder_pitch: 0.3337, l_shoulder_roll: 0.253, l_elbow: 1.4184, r_shoulder_pitch: 0.8711, r_shoulder_roll: 0.1948, r_elbow: 0.7204, l_hip_yaw: -0.0291,
    l_hip_roll: 0.0921, l_hip_pitch: 0.5708, l_knee: 0.6432, l_ankle_pitch: 0.159, l_ankle_roll: -0.0786, r_hip_yaw: -0.0392, r_hip_roll: -0.0243, r_hip_pitch: 0.3292, r_knee: 0.6833, r_ankle_pitch: 0.4403,
    r_ankle_roll: 0.0382}
- beat: 8.5
  pose: {head_pan: -0.0544, head_tilt: -0.0974, l_shoulder_pitch: 0.331, l_shoulder_roll: 0.2557, l_elbow: 1.4177, r_shoulder_pitch: 0.8707, r_shoulder_roll: 0.1953, r_elbow: 0.719, l_hip_yaw: -0.0305,
    l_hip_roll: 0.09, l_hip_pitch: 0.5625, l_knee: 0.6474, l_ankle_pitch: 0.1644, l_ankle_roll: -0.078, r_hip_yaw: -0.0398, r_hip_roll: -0.0265, r_hip_pitch: 0.3191, r_knee: 0.6843, r_ankle_pitch: 0.4445,
    r_ankle_roll: 0.0389}
- beat: 8.625
  pose: {head_pan: -0.0547, head_tilt: -0.0969, l_shoulder_pitch: 0.3269, l_shoulder_roll: 0.2524, l_elbow: 1.4167, r_shoulder_pitch: 0.8674, r_shoulder_roll: 0.1945, r_elbow: 0.717, l_hip_yaw: -0.0328,
    l_hip_roll: 0.0788, l_hip_pitch: 0.5506, l_knee: 0.6478, l_ankle_pitch: 0.1686, l_ankle_roll: -0.0741, r_hip_yaw: -0.0411, r_hip_roll: -0.0379, r_hip_pitch: 0.3096, r_knee: 0.6904, r_ankle_pitch: 0.4519,
    r_ankle_roll: 0.0428}
- beat: 8.75
  pose: {head_pan: -0.0547, head_tilt: -0.0977, l_shoulder_pitch: 0.3222, l_shoulder_roll: 0.2451, l_elbow: 1.4158, r_shoulder_pitch: 0.8639, r_shoulder_roll: 0.1929, r_elbow: 0.7158, l_hip_yaw: -0.035,
    l_hip_roll: 0.0631, l_hip_pitch: 0.5408, l_knee: 0.6436, l_ankle_pitch: 0.1691, l_ankle_roll: -0.0686, r_hip_yaw: -0.0427, r_hip_roll: -0.0536, r_hip_pitch: 0.306, r_knee: 0.699, r_ankle_pitch: 0.4592,
    r_ankle_roll: 0.0483}
- beat: 8.875
  pose: {head_pan: -0.0547, head_tilt: -0.099, l_shoulder_pitch: 0.32, l_shoulder_roll: 0.2395, l_elbow: 1.4138, r_shoulder_pitch: 0.8634, r_shoulder_roll: 0.1908, r_elbow: 0.7142, l_hip_yaw: -0.0378, l_hip_roll: 0.0515,
    l_hip_pitch: 0.5347, l_knee: 0.6399, l_ankle_pitch: 0.1685, l_ankle_roll: -0.0646, r_hip_yaw: -0.0452, r_hip_roll: -0.0653, r_hip_pitch: 0.3045, r_knee: 0.7056, r_ankle_pitch: 0.4645, r_ankle_roll: 0.0525}
- beat: 9
  pose: {head_pan: -0.0547, head_tilt: -0.1002, l_shoulder_pitch: 0.3215, l_shoulder_roll: 0.2369, l_elbow: 1.4111, r_shoulder_pitch: 0.8658, r_shoulder_roll: 0.1887, r_elbow: 0.7122, l_hip_yaw: -0.0416,
    l_hip_roll: 0.0449, l_hip_pitch: 0.531, l_knee: 0.6379, l_ankle_pitch: 0.168, l_ankle_roll: -0.0623, r_hip_yaw: -0.0488, r_hip_roll: -0.072, r_hip_pitch: 0.3026, r_knee: 0.7097, r_ankle_pitch: 0.4682,
    r_ankle_roll: 0.0548}
- beat: 9.125
  pose: {head_pan: -0.0547, head_tilt: -0.1008, l_shoulder_pitch: 0.3263, l_shoulder_roll: 0.2363, l_elbow: 1.4089, r_shoulder_pitch: 0.8702, r_shoulder_roll: 0.1873, r_elbow: 0.7108, l_hip_yaw: -0.0464,
    l_hip_roll: 0.041, l_hip_pitch: 0.5283, l_knee: 0.637, l_ankle_pitch: 0.1677, l_ankle_roll: -0.0611, r_hip_yaw: -0.0533, r_hip_roll: -0.0761, r_hip_pitch: 0.3, r_knee: 0.7123, r_ankle_pitch: 0.4713,
    r_ankle_roll: 0.0562}
- beat: 9.25
  pose: {head_pan: -0.0545, head_tilt: -0.101, l_shoulder_pitch: 0.3345, l_shoulder_roll: 0.2381, l_elbow: 1.4086, r_shoulder_pitch: 0.8764, r_shoulder_roll: 0.188, r_elbow: 0.7107, l_hip_yaw: -0.0521,
    l_hip_roll: 0.039, l_hip_pitch: 0.526, l_knee: 0.637, l_ankle_pitch: 0.1676, l_ankle_roll: -0.0606, r_hip_yaw: -0.0588, r_hip_roll: -0.0782, r_hip_pitch: 0.2967, r_knee: 0.7141, r_ankle_pitch: 0.4741,
    r_ankle_roll: 0.0568}
- beat: 9.375
  pose: {head_pan: -0.0544, head_tilt: -0.1016, l_shoulder_pitch: 0.3447, l_shoulder_roll: 0.244, l_elbow: 1.411, r_shoulder_pitch: 0.8835, r_shoulder_roll: 0.1925, r_elbow: 0.711, l_hip_yaw: -0.0574, l_hip_roll: 0.0399,
    l_hip_pitch: 0.5235, l_knee: 0.639, l_ankle_pitch: 0.169, l_ankle_roll: -0.0612, r_hip_yaw: -0.0637, r_hip_roll: -0.0775, r_hip_pitch: 0.2913, r_knee: 0.7142, r_ankle_pitch: 0.4765, r_ankle_roll: 0.0563}
- beat: 9.5
  pose: {head_pan: -0.0547, head_tilt: -0.1029, l_shoulder_pitch: 0.3539, l_shoulder_roll: 0.2545, l_elbow: 1.4148, r_shoulder_pitch: 0.8908, r_shoulder_roll: 0.1979, r_elbow: 0.709, l_hip_yaw: -0.0604,
    l_hip_roll: 0.0445, l_hip_pitch: 0.5197, l_knee: 0.6445, l_ankle_pitch: 0.1734, l_ankle_roll: -0.0631, r_hip_yaw: -0.0661, r_hip_roll: -0.073, r_hip_pitch: 0.2822, r_knee: 0.7117, r_ankle_pitch: 0.4781,
    r_ankle_roll: 0.0545}
- beat: 9.625
  pose: {head_pan: -0.0553, head_tilt: -0.1031, l_shoulder_pitch: 0.3604, l_shoulder_roll: 0.2629, l_elbow: 1.4192, r_shoulder_pitch: 0.8976, r_shoulder_roll: 0.1998, r_elbow: 0.7087, l_hip_yaw: -0.0606,
    l_hip_roll: 0.0498, l_hip_pitch: 0.5157, l_knee: 0.6508, l_ankle_pitch: 0.1787, l_ankle_roll: -0.0651, r_hip_yaw: -0.0657, r_hip_roll: -0.0677, r_hip_pitch: 0.2733, r_knee: 0.7085, r_ankle_pitch: 0.4788,
    r_ankle_roll: 0.0525}
- beat: 9.75
  pose: {head_pan: -0.056, head_tilt: -0.1027, l_shoulder_pitch: 0.363, l_shoulder_roll: 0.2651, l_elbow: 1.4246, r_shoulder_pitch: 0.9004, r_shoulder_roll: 0.2, r_elbow: 0.7112, l_hip_yaw: -0.058, l_hip_roll: 0.0519,
    l_hip_pitch: 0.5126, l_knee: 0.6544, l_ankle_pitch: 0.1823, l_ankle_roll: -0.0658, r_hip_yaw: -0.0628, r_hip_roll: -0.0655, r_hip_pitch: 0.2684, r_knee: 0.7069, r_ankle_pitch: 0.4789, r_ankle_roll: 0.0517}
- beat: 9.875
  pose: {head_pan: -0.0566, head_tilt: -0.1032, l_shoulder_pitch: 0.3627, l_shoulder_roll: 0.2651, l_elbow: 1.4299, r_shoulder_pitch: 0.9002, r_shoulder_roll: 0.2, r_elbow: 0.7129, l_hip_yaw: -0.054, l_hip_roll: 0.0517,
    l_hip_pitch: 0.5099, l_knee: 0.6562, l_ankle_pitch: 0.1848, l_ankle_roll: -0.0656, r_hip_yaw: -0.0585, r_hip_roll: -0.0657, r_hip_pitch: 0.2661, r_knee: 0.7065, r_ankle_pitch: 0.4789, r_ankle_roll: 0.0519}
- beat: 10
  pose: {head_pan: -0.057, head_tilt: -0.1044, l_shoulder_pitch: 0.361, l_shoulder_roll: 0.2645, l_elbow: 1.4349, r_shoulder_pitch: 0.8986, r_shoulder_roll: 0.2, r_elbow: 0.7139, l_hip_yaw: -0.0494, l_hip_roll: 0.0506,
    l_hip_pitch: 0.5071, l_knee: 0.6574, l_ankle_pitch: 0.187, l_ankle_roll: -0.0651, r_hip_yaw: -0.0537, r_hip_roll: -0.0667, r_hip_pitch: 0.2645, r_knee: 0.7067, r_ankle_pitch: 0.479, r_ankle_roll: 0.0523}
- beat: 10.125
  pose: {head_pan: -0.0574, head_tilt: -0.1062, l_shoulder_pitch: 0.3579, l_shoulder_roll: 0.2633, l_elbow: 1.4399, r_shoulder_pitch: 0.8957, r_shoulder_roll: 0.2, r_elbow: 0.7149, l_hip_yaw: -0.0444, l_hip_roll: 0.0492,
    l_hip_pitch: 0.5038, l_knee: 0.6586, l_ankle_pitch: 0.1896, l_ankle_roll: -0.0645, r_hip_yaw: -0.0485, r_hip_roll: -0.0681, r_hip_pitch: 0.2625, r_knee: 0.707, r_ankle_pitch: 0.4792, r_ankle_roll: 0.0528}
- beat: 10.25
  pose: {head_pan: -0.0577, head_tilt: -0.1081, l_shoulder_pitch: 0.3517, l_shoulder_roll: 0.2608, l_elbow: 1.4444, r_shoulder_pitch: 0.8902, r_shoulder_roll: 0.2, r_elbow: 0.7153, l_hip_yaw: -0.039, l_hip_roll: 0.0471,
    l_hip_pitch: 0.4993, l_knee: 0.6603, l_ankle_pitch: 0.1929, l_ankle_roll: -0.0636, r_hip_yaw: -0.0427, r_hip_roll: -0.0701, r_hip_pitch: 0.2594, r_knee: 0.7075, r_ankle_pitch: 0.48, r_ankle_roll: 0.0537}
- beat: 10.375
  pose: {head_pan: -0.0577, head_tilt: -0.109, l_shoulder_pitch: 0.3421, l_shoulder_roll: 0.2573, l_elbow: 1.4471, r_shoulder_pitch: 0.8827, r_shoulder_roll: 0.2, r_elbow: 0.7132, l_hip_yaw: -0.0345, l_hip_roll: 0.0448,
    l_hip_pitch: 0.4946, l_knee: 0.6621, l_ankle_pitch: 0.1963, l_ankle_roll: -0.0626, r_hip_yaw: -0.0379, r_hip_roll: -0.0724, r_hip_pitch: 0.2557, r_knee: 0.7081, r_ankle_pitch: 0.4813, r_ankle_roll: 0.0546}
- beat: 10.5
  pose: {head_pan: -0.0575, head_tilt: -0.1063, l_shoulder_pitch: 0.3353, l_shoulder_roll: 0.2565, l_elbow: 1.4496, r_shoulder_pitch: 0.8794, r_shoulder_roll: 0.2, r_elbow: 0.7098, l_hip_yaw: -0.0337, l_hip_roll: 0.0437,
    l_hip_pitch: 0.4948, l_knee: 0.6612, l_ankle_pitch: 0.1959, l_ankle_roll: -0.0622, r_hip_yaw: -0.0372, r_hip_roll: -0.0734, r_hip_pitch: 0.2569, r_knee: 0.7085, r_ankle_pitch: 0.4812, r_ankle_roll: 0.0549}
- beat: 10.625
  pose: {head_pan: -0.0571, head_tilt: -0.1015, l_shoulder_pitch: 0.3379, l_shoulder_roll: 0.2624, l_elbow: 1.4556, r_shoulder_pitch: 0.8816, r_shoulder_roll: 0.2, r_elbow: 0.7113, l_hip_yaw: -0.0357, l_hip_roll: 0.0469,
    l_hip_pitch: 0.5025, l_knee: 0.6581, l_ankle_pitch: 0.1911, l_ankle_roll: -0.0634, r_hip_yaw: -0.0398, r_hip_roll: -0.0701, r_hip_pitch: 0.2648, r_knee: 0.7073, r_ankle_pitch: 0.478, r_ankle_roll: 0.0537}
- beat: 10.75
  pose: {head_pan: -0.0567, head_tilt: -0.099, l_shoulder_pitch: 0.3435, l_shoulder_roll: 0.2722, l_elbow: 1.4602, r_shoulder_pitch: 0.8829, r_shoulder_roll: 0.2, r_elbow: 0.7142, l_hip_yaw: -0.039, l_hip_roll: 0.0542,
    l_hip_pitch: 0.5107, l_knee: 0.6574, l_ankle_pitch: 0.1874, l_ankle_roll: -0.0661, r_hip_yaw: -0.0438, r_hip_roll: -0.0629, r_hip_pitch: 0.2703, r_knee: 0.704, r_ankle_pitch: 0.4743, r_ankle_roll: 0.051}
- beat: 10.875
  pose: {head_pan: -0.0563, head_tilt: -0.0987, l_shoulder_pitch: 0.3461, l_shoulder_roll: 0.2797, l_elbow: 1.4606, r_shoulder_pitch: 0.8822, r_shoulder_roll: 0.2, r_elbow: 0.7152, l_hip_yaw: -0.0436, l_hip_roll: 0.0624,
    l_hip_pitch: 0.5148, l_knee: 0.6602, l_ankle_pitch: 0.1873, l_ankle_roll: -0.0692, r_hip_yaw: -0.0485, r_hip_roll: -0.0547, r_hip_pitch: 0.2692, r_knee: 0.6999, r_ankle_pitch: 0.4725, r_ankle_roll: 0.048}
- beat: 11
  pose: {head_pan: -0.0559, head_tilt: -0.0988, l_shoulder_pitch: 0.3464, l_shoulder_roll: 0.2833, l_elbow: 1.4592, r_shoulder_pitch: 0.8809, r_shoulder_roll: 0.2, r_elbow: 0.7149, l_hip_yaw: -0.0488, l_hip_roll: 0.0699,
    l_hip_pitch: 0.5161, l_knee: 0.6648, l_ankle_pitch: 0.1893, l_ankle_roll: -0.0719, r_hip_yaw: -0.0536, r_hip_roll: -0.0473, r_hip_pitch: 0.2642, r_knee: 0.6959, r_ankle_pitch: 0.4722, r_ankle_roll: 0.0454}
- beat: 11.125
  pose: {head_pan: -0.0554, head_tilt: -0.0985, l_shoulder_pitch: 0.3458, l_shoulder_roll: 0.2842, l_elbow: 1.4572, r_shoulder_pitch: 0.879, r_shoulder_roll: 0.2, r_elbow: 0.7141, l_hip_yaw: -0.0551, l_hip_roll: 0.0772,
    l_hip_pitch: 0.5158, l_knee: 0.6704, l_ankle_pitch: 0.1924, l_ankle_roll: -0.0746, r_hip_yaw: -0.0595, r_hip_roll: -0.0402, r_hip_pitch: 0.2568, r_knee: 0.692, r_ankle_pitch: 0.4729, r_ankle_roll: 0.0429}
- beat: 11.25
  pose: {head_pan: -0.0549, head_tilt: -0.0976, l_shoulder_pitch: 0.3447, l_shoulder_roll: 0.2827, l_elbow: 1.4554, r_shoulder_pitch: 0.876, r_shoulder_roll: 0.2, r_elbow: 0.7131, l_hip_yaw: -0.0626, l_hip_roll: 0.085,
    l_hip_pitch: 0.5142, l_knee: 0.6776, l_ankle_pitch: 0.1968, l_ankle_roll: -0.0775, r_hip_yaw: -0.0665, r_hip_roll: -0.0327, r_hip_pitch: 0.2468, r_knee: 0.6878, r_ankle_pitch: 0.4744, r_ankle_roll: 0.0403}
- beat: 11.375
  pose: {head_pan: -0.0546, head_tilt: -0.097, l_shoulder_pitch: 0.3423, l_shoulder_roll: 0.2802, l_elbow: 1.4556, r_shoulder_pitch: 0.8712, r_shoulder_roll: 0.2, r_elbow: 0.7124, l_hip_yaw: -0.0684, l_hip_roll: 0.0919,
    l_hip_pitch: 0.5118, l_knee: 0.6849, l_ankle_pitch: 0.2018, l_ankle_roll: -0.08, r_hip_yaw: -0.0718, r_hip_roll: -0.026, r_hip_pitch: 0.2366, r_knee: 0.6839, r_ankle_pitch: 0.4759, r_ankle_roll: 0.038}
- beat: 11.5
  pose: {head_pan: -0.0549, head_tilt: -0.098, l_shoulder_pitch: 0.338, l_shoulder_roll: 0.28, l_elbow: 1.4581, r_shoulder_pitch: 0.8668, r_shoulder_roll: 0.2, r_elbow: 0.7121, l_hip_yaw: -0.069, l_hip_roll: 0.097,
    l_hip_pitch: 0.5098, l_knee: 0.6903, l_ankle_pitch: 0.2061, l_ankle_roll: -0.0818, r_hip_yaw: -0.072, r_hip_roll: -0.021, r_hip_pitch: 0.2301, r_knee: 0.6809, r_ankle_pitch: 0.4762, r_ankle_roll: 0.0363}
- beat: 11.625
  pose: {head_pan: -0.0558, head_tilt: -0.0992, l_shoulder_pitch: 0.3367, l_shoulder_roll: 0.2812, l_elbow: 1.46, r_shoulder_pitch: 0.8655, r_shoulder_roll: 0.2, r_elbow: 0.7122, l_hip_yaw: -0.0666, l_hip_roll: 0.1011,
    l_hip_pitch: 0.5101, l_knee: 0.6931, l_ankle_pitch: 0.2081, l_ankle_roll: -0.0831, r_hip_yaw: -0.0696, r_hip_roll: -0.0169, r_hip_pitch: 0.2287, r_knee: 0.6786, r_ankle_pitch: 0.4748, r_ankle_roll: 0.0349}
- beat: 11.75
  pose: {head_pan: -0.057, head_tilt: -0.0998, l_shoulder_pitch: 0.3391, l_shoulder_roll: 0.2813, l_elbow: 1.4604, r_shoulder_pitch: 0.866, r_shoulder_roll: 0.2, r_elbow: 0.7131, l_hip_yaw: -0.0646, l_hip_roll: 0.1047,
    l_hip_pitch: 0.5125, l_knee: 0.694, l_ankle_pitch: 0.208, l_ankle_roll: -0.0843, r_hip_yaw: -0.0677, r_hip_roll: -0.0132, r_hip_pitch: 0.2305, r_knee: 0.6768, r_ankle_pitch: 0.4727, r_ankle_roll: 0.0337}
- beat: 11.875
  pose: {head_pan: -0.058, head_tilt: -0.1005, l_shoulder_pitch: 0.3416, l_shoulder_roll: 0.2804, l_elbow: 1.4601, r_shoulder_pitch: 0.8666, r_shoulder_roll: 0.2, r_elbow: 0.7139, l_hip_yaw: -0.0638, l_hip_roll: 0.1076,
    l_hip_pitch: 0.5152, l_knee: 0.6941, l_ankle_pitch: 0.2072, l_ankle_roll: -0.0853, r_hip_yaw: -0.0672, r_hip_roll: -0.0104, r_hip_pitch: 0.2325, r_knee: 0.6754, r_ankle_pitch: 0.471, r_ankle_roll: 0.0327}
- beat: 12
  pose: {head_pan: -0.0586, head_tilt: -0.1011, l_shoulder_pitch: 0.3435, l_shoulder_roll: 0.2797, l_elbow: 1.4592, r_shoulder_pitch: 0.867, r_shoulder_roll: 0.2, r_elbow: 0.7143, l_hip_yaw: -0.0641, l_hip_roll: 0.1099,
    l_hip_pitch: 0.5174, l_knee: 0.6942, l_ankle_pitch: 0.2065, l_ankle_roll: -0.0861, r_hip_yaw: -0.0676, r_hip_roll: -0.0081, r_hip_pitch: 0.234, r_knee: 0.6743, r_ankle_pitch: 0.4698, r_ankle_roll: 0.032}
- beat: 12.125
  pose: {head_pan: -0.0588, head_tilt: -0.1018, l_shoulder_pitch: 0.345, l_shoulder_roll: 0.2791, l_elbow: 1.4579, r_shoulder_pitch: 0.8671, r_shoulder_roll: 0.2, r_elbow: 0.7143, l_hip_yaw: -0.0652, l_hip_roll: 0.112,
    l_hip_pitch: 0.5194, l_knee: 0.6943, l_ankle_pitch: 0.2057, l_ankle_roll: -0.0868, r_hip_yaw: -0.0688, r_hip_roll: -0.0061, r_hip_pitch: 0.2351, r_knee: 0.6734, r_ankle_pitch: 0.4689, r_ankle_roll: 0.0313}
- beat: 12.25
  pose: {head_pan: -0.0588, head_tilt: -0.1024, l_shoulder_pitch: 0.3459, l_shoulder_roll: 0.2788, l_elbow: 1.4561, r_shoulder_pitch: 0.8667, r_shoulder_roll: 0.2, r_elbow: 0.714, l_hip_yaw: -0.0671, l_hip_roll: 0.1139,
    l_hip_pitch: 0.5216, l_knee: 0.6942, l_ankle_pitch: 0.2046, l_ankle_roll: -0.0876, r_hip_yaw: -0.0709, r_hip_roll: -0.0042, r_hip_pitch: 0.2361, r_knee: 0.6725, r_ankle_pitch: 0.4682, r_ankle_roll: 0.0306}
- beat: 12.375
  pose: {head_pan: -0.0582, head_tilt: -0.1026, l_shoulder_pitch: 0.3452, l_shoulder_roll: 0.2788, l_elbow: 1.4553, r_shoulder_pitch: 0.8655, r_shoulder_roll: 0.2, r_elbow: 0.7141, l_hip_yaw: -0.0685, l_hip_roll: 0.1149,
    l_hip_pitch: 0.5236, l_knee: 0.6935, l_ankle_pitch: 0.2034, l_ankle_roll: -0.0879, r_hip_yaw: -0.0724, r_hip_roll: -0.0032, r_hip_pitch: 0.2377, r_knee: 0.6721, r_ankle_pitch: 0.4677, r_ankle_roll: 0.0303}
- beat: 12.5
  pose: {head_pan: -0.0569, head_tilt: -0.1018, l_shoulder_pitch: 0.3435, l_shoulder_roll: 0.2795, l_elbow: 1.4563, r_shoulder_pitch: 0.8636, r_shoulder_roll: 0.2, r_elbow: 0.7151, l_hip_yaw: -0.067, l_hip_roll: 0.1152,
    l_hip_pitch: 0.5249, l_knee: 0.6927, l_ankle_pitch: 0.2026, l_ankle_roll: -0.088, r_hip_yaw: -0.0711, r_hip_roll: -0.0029, r_hip_pitch: 0.2398, r_knee: 0.672, r_ankle_pitch: 0.4667, r_ankle_roll: 0.0302}
- beat: 12.625
  pose: {head_pan: -0.0544, head_tilt: -0.0992, l_shoulder_pitch: 0.3426, l_shoulder_roll: 0.2802, l_elbow: 1.4567, r_shoulder_pitch: 0.8628, r_shoulder_roll: 0.2, r_elbow: 0.7152, l_hip_yaw: -0.0626, l_hip_roll: 0.1155,
    l_hip_pitch: 0.5251, l_knee: 0.6927, l_ankle_pitch: 0.2031, l_ankle_roll: -0.088, r_hip_yaw: -0.0667, r_hip_roll: -0.0025, r_hip_pitch: 0.2413, r_knee: 0.6716, r_ankle_pitch: 0.4654, r_ankle_roll: 0.03}
- beat: 12.75
  pose: {head_pan: -0.051, head_tilt: -0.0961, l_shoulder_pitch: 0.3425, l_shoulder_roll: 0.2794, l_elbow: 1.4561, r_shoulder_pitch: 0.8635, r_shoulder_roll: 0.2, r_elbow: 0.7146, l_hip_yaw: -0.0577, l_hip_roll: 0.1156,
    l_hip_pitch: 0.5245, l_knee: 0.6932, l_ankle_pitch: 0.2041, l_ankle_roll: -0.0879, r_hip_yaw: -0.0619, r_hip_roll: -0.0022, r_hip_pitch: 0.2421, r_knee: 0.6713, r_ankle_pitch: 0.4643, r_ankle_roll: 0.03}
- beat: 12.875
  pose: {head_pan: -0.0481, head_tilt: -0.0939, l_shoulder_pitch: 0.3426, l_shoulder_roll: 0.2779, l_elbow: 1.4553, r_shoulder_pitch: 0.8641, r_shoulder_roll: 0.2, r_elbow: 0.7146, l_hip_yaw: -0.0539, l_hip_roll: 0.115,
    l_hip_pitch: 0.5236, l_knee: 0.6934, l_ankle_pitch: 0.2049, l_ankle_roll: -0.0876, r_hip_yaw: -0.0581, r_hip_roll: -0.0027, r_hip_pitch: 0.2426, r_knee: 0.6714, r_ankle_pitch: 0.4638, r_ankle_roll: 0.0302}
- beat: 13
  pose: {head_pan: -0.0461, head_tilt: -0.0924, l_shoulder_pitch: 0.3426, l_shoulder_roll: 0.2767, l_elbow: 1.4547, r_shoulder_pitch: 0.8645, r_shoulder_roll: 0.2, r_elbow: 0.7148, l_hip_yaw: -0.0511, l_hip_roll: 0.114,
    l_hip_pitch: 0.5228, l_knee: 0.6932, l_ankle_pitch: 0.2054, l_ankle_roll: -0.0872, r_hip_yaw: -0.0552, r_hip_roll: -0.0037, r_hip_pitch: 0.243, r_knee: 0.6717, r_ankle_pitch: 0.4635, r_ankle_roll: 0.0306}
- beat: 13.125
  pose: {head_pan: -0.0445, head_tilt: -0.0911, l_shoulder_pitch: 0.3423, l_shoulder_roll: 0.2762, l_elbow: 1.4542, r_shoulder_pitch: 0.8644, r_shoulder_roll: 0.2, r_elbow: 0.7148, l_hip_yaw: -0.0484, l_hip_roll: 0.1125,
    l_hip_pitch: 0.5218, l_knee: 0.6927, l_ankle_pitch: 0.2057, l_ankle_roll: -0.0866, r_hip_yaw: -0.0525, r_hip_roll: -0.0051, r_hip_pitch: 0.2437, r_knee: 0.6724, r_ankle_pitch: 0.4633, r_ankle_roll: 0.0311}
- beat: 13.25
  pose: {head_pan: -0.0433, head_tilt: -0.0896, l_shoulder_pitch: 0.3415, l_shoulder_roll: 0.2765, l_elbow: 1.4535, r_shoulder_pitch: 0.864, r_shoulder_roll: 0.2, r_elbow: 0.7143, l_hip_yaw: -0.045, l_hip_roll: 0.1102,
    l_hip_pitch: 0.5206, l_knee: 0.6917, l_ankle_pitch: 0.2059, l_ankle_roll: -0.0857, r_hip_yaw: -0.0491, r_hip_roll: -0.0073, r_hip_pitch: 0.2447, r_knee: 0.6734, r_ankle_pitch: 0.4633, r_ankle_roll: 0.0319}
- beat: 13.375
  pose: {head_pan: -0.0429, head_tilt: -0.0882, l_shoulder_pitch: 0.3402, l_shoulder_roll: 0.2768, l_elbow: 1.4527, r_shoulder_pitch: 0.8636, r_shoulder_roll: 0.2, r_elbow: 0.713, l_hip_yaw: -0.0408, l_hip_roll: 0.1068,
    l_hip_pitch: 0.5188, l_knee: 0.6903, l_ankle_pitch: 0.2061, l_ankle_roll: -0.0844, r_hip_yaw: -0.0449, r_hip_roll: -0.0106, r_hip_pitch: 0.2459, r_knee: 0.6749, r_ankle_pitch: 0.4634, r_ankle_roll: 0.033}
- beat: 13.5
  pose: {head_pan: -0.0437, head_tilt: -0.0878, l_shoulder_pitch: 0.3394, l_shoulder_roll: 0.2763, l_elbow: 1.4519, r_shoulder_pitch: 0.8634, r_shoulder_roll: 0.2, r_elbow: 0.7117, l_hip_yaw: -0.0364, l_hip_roll: 0.1032,
    l_hip_pitch: 0.5165, l_knee: 0.6892, l_ankle_pitch: 0.2066, l_ankle_roll: -0.0831, r_hip_yaw: -0.0404, r_hip_roll: -0.0141, r_hip_pitch: 0.2467, r_knee: 0.6766, r_ankle_pitch: 0.4637, r_ankle_roll: 0.0343}
- beat: 13.625
  pose: {head_pan: -0.0454, head_tilt: -0.0891, l_shoulder_pitch: 0.3395, l_shoulder_roll: 0.2758, l_elbow: 1.4513, r_shoulder_pitch: 0.8639, r_shoulder_roll: 0.2, r_elbow: 0.7108, l_hip_yaw: -0.0326, l_hip_roll: 0.1004,
    l_hip_pitch: 0.5138, l_knee: 0.6889, l_ankle_pitch: 0.2078, l_ankle_roll: -0.082, r_hip_yaw: -0.0364, r_hip_roll: -0.0168, r_hip_pitch: 0.2462, r_knee: 0.6779, r_ankle_pitch: 0.4642, r_ankle_roll: 0.0353}
- beat: 13.75
  pose: {head_pan: -0.0472, head_tilt: -0.0909, l_shoulder_pitch: 0.34, l_shoulder_roll: 0.2754, l_elbow: 1.4513, r_shoulder_pitch: 0.8645, r_shoulder_roll: 0.2, r_elbow: 0.7108, l_hip_yaw: -0.0303, l_hip_roll: 0.0983,
    l_hip_pitch: 0.5113, l_knee: 0.689, l_ankle_pitch: 0.2089, l_ankle_roll: -0.0812, r_hip_yaw: -0.034, r_hip_roll: -0.0188, r_hip_pitch: 0.2451, r_knee: 0.6789, r_ankle_pitch: 0.4649, r_ankle_roll: 0.036}
- beat: 13.875
  pose: {head_pan: -0.0486, head_tilt: -0.0923, l_shoulder_pitch: 0.3407, l_shoulder_roll: 0.2748, l_elbow: 1.4514, r_shoulder_pitch: 0.865, r_shoulder_roll: 0.2, r_elbow: 0.7111, l_hip_yaw: -0.0296, l_hip_roll: 0.0967,
    l_hip_pitch: 0.5096, l_knee: 0.689, l_ankle_pitch: 0.2096, l_ankle_roll: -0.0806, r_hip_yaw: -0.0331, r_hip_roll: -0.0205, r_hip_pitch: 0.244, r_knee: 0.6797, r_ankle_pitch: 0.4657, r_ankle_roll: 0.0366}
- beat: 14
  pose: {head_pan: -0.05, head_tilt: -0.0935, l_shoulder_pitch: 0.3414, l_shoulder_roll: 0.2743, l_elbow: 1.4513, r_shoulder_pitch: 0.8654, r_shoulder_roll: 0.2, r_elbow: 0.7116, l_hip_yaw: -0.0302, l_hip_roll: 0.0953,
    l_hip_pitch: 0.5084, l_knee: 0.6888, l_ankle_pitch: 0.2097, l_ankle_roll: -0.0801, r_hip_yaw: -0.0337, r_hip_roll: -0.0219, r_hip_pitch: 0.2432, r_knee: 0.6805, r_ankle_pitch: 0.4665, r_ankle_roll: 0.0371}
- beat: 14.125
  pose: {head_pan: -0.0514, head_tilt: -0.0945, l_shoulder_pitch: 0.342, l_shoulder_roll: 0.274, l_elbow: 1.4512, r_shoulder_pitch: 0.8657, r_shoulder_roll: 0.2, r_elbow: 0.712, l_hip_yaw: -0.0321, l_hip_roll: 0.0938,
    l_hip_pitch: 0.5076, l_knee: 0.6883, l_ankle_pitch: 0.2094, l_ankle_roll: -0.0797, r_hip_yaw: -0.0355, r_hip_roll: -0.0234, r_hip_pitch: 0.2425, r_knee: 0.6813, r_ankle_pitch: 0.4675, r_ankle_roll: 0.0376}
- beat: 14.25
  pose: {head_pan: -0.0534, head_tilt: -0.0959, l_shoulder_pitch: 0.3422, l_shoulder_roll: 0.2738, l_elbow: 1.4508, r_shoulder_pitch: 0.8656, r_shoulder_roll: 0.2, r_elbow: 0.7124, l_hip_yaw: -0.0359, l_hip_roll: 0.0917,
    l_hip_pitch: 0.507, l_knee: 0.6873, l_ankle_pitch: 0.2086, l_ankle_roll: -0.079, r_hip_yaw: -0.0392, r_hip_roll: -0.0255, r_hip_pitch: 0.2416, r_knee: 0.6826, r_ankle_pitch: 0.4692, r_ankle_roll: 0.0382}
- beat: 14.375
  pose: {head_pan: -0.0558, head_tilt: -0.0982, l_shoulder_pitch: 0.3414, l_shoulder_roll: 0.274, l_elbow: 1.4496, r_shoulder_pitch: 0.8644, r_shoulder_roll: 0.2, r_elbow: 0.7125, l_hip_yaw: -0.0424, l_hip_roll: 0.0884,
    l_hip_pitch: 0.5063, l_knee: 0.6855, l_ankle_pitch: 0.207, l_ankle_roll: -0.078, r_hip_yaw: -0.0457, r_hip_roll: -0.0289, r_hip_pitch: 0.2405, r_knee: 0.6845, r_ankle_pitch: 0.4717, r_ankle_roll: 0.0393}
- beat: 14.5
  pose: {head_pan: -0.057, head_tilt: -0.1019, l_shoulder_pitch: 0.3405, l_shoulder_roll: 0.2738, l_elbow: 1.446, r_shoulder_pitch: 0.8621, r_shoulder_roll: 0.1999, r_elbow: 0.7127, l_hip_yaw: -0.0524,
    l_hip_roll: 0.0837, l_hip_pitch: 0.5057, l_knee: 0.6828, l_ankle_pitch: 0.2044, l_ankle_roll: -0.0767, r_hip_yaw: -0.0556, r_hip_roll: -0.0338, r_hip_pitch: 0.2391, r_knee: 0.6873, r_ankle_pitch: 0.4754,
    r_ankle_roll: 0.0409}
- beat: 14.625
  pose: {head_pan: -0.0547, head_tilt: -0.1046, l_shoulder_pitch: 0.3426, l_shoulder_roll: 0.2721, l_elbow: 1.4385, r_shoulder_pitch: 0.8603, r_shoulder_roll: 0.1988, r_elbow: 0.7135, l_hip_yaw: -0.0651,
    l_hip_roll: 0.0796, l_hip_pitch: 0.5057, l_knee: 0.6802, l_ankle_pitch: 0.2012, l_ankle_roll: -0.0755, r_hip_yaw: -0.0682, r_hip_roll: -0.0382, r_hip_pitch: 0.2373, r_knee: 0.69, r_ankle_pitch: 0.4794,
    r_ankle_roll: 0.0423}
- beat: 14.75
  pose: {head_pan: -0.0499, head_tilt: -0.1051, l_shoulder_pitch: 0.3492, l_shoulder_roll: 0.2687, l_elbow: 1.426, r_shoulder_pitch: 0.8603, r_shoulder_roll: 0.1924, r_elbow: 0.7143, l_hip_yaw: -0.0786,
    l_hip_roll: 0.0774, l_hip_pitch: 0.5066, l_knee: 0.6787, l_ankle_pitch: 0.1983, l_ankle_roll: -0.075, r_hip_yaw: -0.0817, r_hip_roll: -0.0407, r_hip_pitch: 0.2349, r_knee: 0.6915, r_ankle_pitch: 0.4828,
    r_ankle_roll: 0.0432}
- beat: 14.875
  pose: {head_pan: -0.0449, head_tilt: -0.1045, l_shoulder_pitch: 0.3591, l_shoulder_roll: 0.2649, l_elbow: 1.4099, r_shoulder_pitch: 0.8617, r_shoulder_roll: 0.18, r_elbow: 0.7155, l_hip_yaw: -0.092, l_hip_roll: 0.077,
    l_hip_pitch: 0.5078, l_knee: 0.6784, l_ankle_pitch: 0.1961, l_ankle_roll: -0.075, r_hip_yaw: -0.095, r_hip_roll: -0.0416, r_hip_pitch: 0.2318, r_knee: 0.6921, r_ankle_pitch: 0.4858, r_ankle_roll: 0.0437}
- beat: 15
  pose: {head_pan: -0.0404, head_tilt: -0.1042, l_shoulder_pitch: 0.3711, l_shoulder_roll: 0.2613, l_elbow: 1.3916, r_shoulder_pitch: 0.8639, r_shoulder_roll: 0.164, r_elbow: 0.7172, l_hip_yaw: -0.1051,
    l_hip_roll: 0.0776, l_hip_pitch: 0.509, l_knee: 0.679, l_ankle_pitch: 0.1944, l_ankle_roll: -0.0753, r_hip_yaw: -0.108, r_hip_roll: -0.0416, r_hip_pitch: 0.2279, r_knee: 0.692, r_ankle_pitch: 0.4884,
    r_ankle_roll: 0.0439}
- beat: 15.125
  pose: {head_pan: -0.036, head_tilt: -0.1044, l_shoulder_pitch: 0.3859, l_shoulder_roll: 0.2573, l_elbow: 1.3698, r_shoulder_pitch: 0.8665, r_shoulder_roll: 0.1441, r_elbow: 0.7195, l_hip_yaw: -0.1197,
    l_hip_roll: 0.079, l_hip_pitch: 0.5102, l_knee: 0.6802, l_ankle_pitch: 0.1928, l_ankle_roll: -0.0758, r_hip_yaw: -0.1224, r_hip_roll: -0.0409, r_hip_pitch: 0.223, r_knee: 0.6915, r_ankle_pitch: 0.4912,
    r_ankle_roll: 0.0441}
- beat: 15.25
  pose: {head_pan: -0.0308, head_tilt: -0.105, l_shoulder_pitch: 0.4059, l_shoulder_roll: 0.2517, l_elbow: 1.3417, r_shoulder_pitch: 0.8695, r_shoulder_roll: 0.1186, r_elbow: 0.722, l_hip_yaw: -0.138, l_hip_roll: 0.081,
    l_hip_pitch: 0.5117, l_knee: 0.6821, l_ankle_pitch: 0.1911, l_ankle_roll: -0.0767, r_hip_yaw: -0.1405, r_hip_roll: -0.0399, r_hip_pitch: 0.2167, r_knee: 0.6906, r_ankle_pitch: 0.4946, r_ankle_roll: 0.0442}
- beat: 15.375
  pose: {head_pan: -0.0251, head_tilt: -0.1058, l_shoulder_pitch: 0.4287, l_shoulder_roll: 0.2432, l_elbow: 1.3096, r_shoulder_pitch: 0.872, r_shoulder_roll: 0.0911, r_elbow: 0.7232, l_hip_yaw: -0.159,
    l_hip_roll: 0.0832, l_hip_pitch: 0.5135, l_knee: 0.6842, l_ankle_pitch: 0.1891, l_ankle_roll: -0.0776, r_hip_yaw: -0.1612, r_hip_roll: -0.0388, r_hip_pitch: 0.2094, r_knee: 0.6896, r_ankle_pitch: 0.4986,
    r_ankle_roll: 0.0444}
- beat: 15.5
  pose: {head_pan: -0.02, head_tilt: -0.1058, l_shoulder_pitch: 0.4462, l_shoulder_roll: 0.2331, l_elbow: 1.2825, r_shoulder_pitch: 0.8736, r_shoulder_roll: 0.0704, r_elbow: 0.7209, l_hip_yaw: -0.178, l_hip_roll: 0.085,
    l_hip_pitch: 0.5147, l_knee: 0.6865, l_ankle_pitch: 0.1877, l_ankle_roll: -0.0785, r_hip_yaw: -0.1799, r_hip_roll: -0.0382, r_hip_pitch: 0.2022, r_knee: 0.6886, r_ankle_pitch: 0.5023, r_ankle_roll: 0.0447}
- beat: 15.625
  pose: {head_pan: -0.0169, head_tilt: -0.1047, l_shoulder_pitch: 0.453, l_shoulder_roll: 0.2265, l_elbow: 1.2688, r_shoulder_pitch: 0.8741, r_shoulder_roll: 0.0613, r_elbow: 0.7176, l_hip_yaw: -0.1911,
    l_hip_roll: 0.0863, l_hip_pitch: 0.515, l_knee: 0.6885, l_ankle_pitch: 0.1874, l_ankle_roll: -0.0793, r_hip_yaw: -0.1928, r_hip_roll: -0.0378, r_hip_pitch: 0.1964, r_knee: 0.6878, r_ankle_pitch: 0.5052,
    r_ankle_roll: 0.0449}
- beat: 15.75
  pose: {head_pan: -0.0159, head_tilt: -0.1038, l_shoulder_pitch: 0.4512, l_shoulder_roll: 0.2253, l_elbow: 1.267, r_shoulder_pitch: 0.8731, r_shoulder_roll: 0.0613, r_elbow: 0.7152, l_hip_yaw: -0.1979,
    l_hip_roll: 0.0866, l_hip_pitch: 0.5144, l_knee: 0.6899, l_ankle_pitch: 0.1878, l_ankle_roll: -0.0796, r_hip_yaw: -0.1994, r_hip_roll: -0.038, r_hip_pitch: 0.1925, r_knee: 0.6874, r_ankle_pitch: 0.5071,
    r_ankle_roll: 0.045}
- beat: 15.875
  pose: {head_pan: -0.0158, head_tilt: -0.1038, l_shoulder_pitch: 0.4471, l_shoulder_roll: 0.2272, l_elbow: 1.2695, r_shoulder_pitch: 0.8717, r_shoulder_roll: 0.0644, r_elbow: 0.7136, l_hip_yaw: -0.2006,
    l_hip_roll: 0.0864, l_hip_pitch: 0.5134, l_knee: 0.6908, l_ankle_pitch: 0.1885, l_ankle_roll: -0.0797, r_hip_yaw: -0.202, r_hip_roll: -0.0385, r_hip_pitch: 0.1901, r_knee: 0.6873, r_ankle_pitch: 0.5082,
    r_ankle_roll: 0.0451}
- beat: 16
  pose: {head_pan: -0.016, head_tilt: -0.1041, l_shoulder_pitch: 0.4439, l_shoulder_roll: 0.2292, l_elbow: 1.272, r_shoulder_pitch: 0.8705, r_shoulder_roll: 0.0671, r_elbow: 0.7125, l_hip_yaw: -0.2016,
    l_hip_roll: 0.0861, l_hip_pitch: 0.5126, l_knee: 0.6914, l_ankle_pitch: 0.1891, l_ankle_roll: -0.0798, r_hip_yaw: -0.2029, r_hip_roll: -0.0388, r_hip_pitch: 0.1886, r_knee: 0.6872, r_ankle_pitch: 0.5089,
    r_ankle_roll: 0.0451}
