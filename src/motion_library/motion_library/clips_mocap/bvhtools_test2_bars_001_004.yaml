# retargeted by dance import-bvh from test2.bvh
name: bvhtools_test2_bars_001_004
beats: 16
tempo_bpm: 128.9
description: retargeted from test2.bvh, bars 1-4, amplitude 60%, feet planted, slowed to 70% on the counts
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: -0.0076, head_tilt: 0.0013, l_shoulder_pitch: 0.135, l_shoulder_roll: 0.474, l_elbow: 0.6775, r_shoulder_pitch: 0.0641, r_shoulder_roll: -0.4739, r_elbow: 0.6737, l_hip_yaw: -0.027, l_hip_roll: 0.0373,
    l_hip_pitch: 0.4112, l_knee: 0.6713, l_ankle_pitch: 0.3424, l_ankle_roll: -0.0326, r_hip_yaw: -0.032, r_hip_roll: -0.0232, r_hip_pitch: 0.4257, r_knee: 0.6672, r_ankle_pitch: 0.3238, r_ankle_roll: 0.0281}
- beat: 0.125
  pose: {head_pan: -0.0074, head_tilt: -0.0002, l_shoulder_pitch: 0.1454, l_shoulder_roll: 0.5696, l_elbow: 0.713, r_shoulder_pitch: 0.0628, r_shoulder_roll: -0.5696, r_elbow: 0.7059, l_hip_yaw: -0.0257,
    l_hip_roll: 0.0376, l_hip_pitch: 0.4133, l_knee: 0.6722, l_ankle_pitch: 0.342, l_ankle_roll: -0.0327, r_hip_yaw: -0.0307, r_hip_roll: -0.0229, r_hip_pitch: 0.4279, r_knee: 0.6676, r_ankle_pitch: 0.3226,
    r_ankle_roll: 0.028}
- beat: 0.25
  pose: {head_pan: -0.0075, head_tilt: -0.001, l_shoulder_pitch: 0.1448, l_shoulder_roll: 0.6992, l_elbow: 0.7357, r_shoulder_pitch: 0.0614, r_shoulder_roll: -0.6985, r_elbow: 0.7243, l_hip_yaw: -0.0237,
    l_hip_roll: 0.0379, l_hip_pitch: 0.4147, l_knee: 0.6727, l_ankle_pitch: 0.3419, l_ankle_roll: -0.0328, r_hip_yaw: -0.0288, r_hip_roll: -0.0226, r_hip_pitch: 0.4297, r_knee: 0.6673, r_ankle_pitch: 0.3215,
    r_ankle_roll: 0.0278}
- beat: 0.375
  pose: {head_pan: -0.0081, head_tilt: -0.002, l_shoulder_pitch: 0.134, l_shoulder_roll: 0.8606, l_elbow: 0.7434, r_shoulder_pitch: 0.0595, r_shoulder_roll: -0.8538, r_elbow: 0.7274, l_hip_yaw: -0.0209,
    l_hip_roll: 0.0381, l_hip_pitch: 0.4152, l_knee: 0.6729, l_ankle_pitch: 0.3423, l_ankle_roll: -0.0329, r_hip_yaw: -0.026, r_hip_roll: -0.0224, r_hip_pitch: 0.4308, r_knee: 0.6669, r_ankle_pitch: 0.3207,
    r_ankle_roll: 0.0277}
- beat: 0.5
  pose: {head_pan: -0.0085, head_tilt: -0.0042, l_shoulder_pitch: 0.1207, l_shoulder_roll: 1.0035, l_elbow: 0.7469, r_shoulder_pitch: 0.0606, r_shoulder_roll: -0.9731, r_elbow: 0.7248, l_hip_yaw: -0.0173,
    l_hip_roll: 0.0379, l_hip_pitch: 0.4144, l_knee: 0.6727, l_ankle_pitch: 0.3431, l_ankle_roll: -0.0331, r_hip_yaw: -0.0224, r_hip_roll: -0.0225, r_hip_pitch: 0.4314, r_knee: 0.6669, r_ankle_pitch: 0.3203,
    r_ankle_roll: 0.0275}
- beat: 0.625
  pose: {head_pan: -0.0078, head_tilt: -0.0071, l_shoulder_pitch: 0.1103, l_shoulder_roll: 1.0628, l_elbow: 0.7516, r_shoulder_pitch: 0.0678, r_shoulder_roll: -1.0098, r_elbow: 0.721, l_hip_yaw: -0.0133,
    l_hip_roll: 0.0369, l_hip_pitch: 0.4125, l_knee: 0.6724, l_ankle_pitch: 0.3441, l_ankle_roll: -0.033, r_hip_yaw: -0.0184, r_hip_roll: -0.0235, r_hip_pitch: 0.4315, r_knee: 0.6676, r_ankle_pitch: 0.3203,
    r_ankle_roll: 0.0276}
- beat: 0.75
  pose: {head_pan: -0.0065, head_tilt: -0.0098, l_shoulder_pitch: 0.1017, l_shoulder_roll: 1.0705, l_elbow: 0.7586, r_shoulder_pitch: 0.0738, r_shoulder_roll: -1.0119, r_elbow: 0.7193, l_hip_yaw: -0.0098,
    l_hip_roll: 0.0352, l_hip_pitch: 0.4103, l_knee: 0.672, l_ankle_pitch: 0.345, l_ankle_roll: -0.0324, r_hip_yaw: -0.0149, r_hip_roll: -0.0252, r_hip_pitch: 0.4313, r_knee: 0.6687, r_ankle_pitch: 0.3206,
    r_ankle_roll: 0.0282}
- beat: 0.875
  pose: {head_pan: -0.0051, head_tilt: -0.012, l_shoulder_pitch: 0.0945, l_shoulder_roll: 1.0698, l_elbow: 0.7656, r_shoulder_pitch: 0.0761, r_shoulder_roll: -1.0107, r_elbow: 0.7188, l_hip_yaw: -0.0073,
    l_hip_roll: 0.0338, l_hip_pitch: 0.4084, l_knee: 0.6717, l_ankle_pitch: 0.3457, l_ankle_roll: -0.0319, r_hip_yaw: -0.0123, r_hip_roll: -0.0266, r_hip_pitch: 0.4311, r_knee: 0.6697, r_ankle_pitch: 0.321,
    r_ankle_roll: 0.0287}
- beat: 1
  pose: {head_pan: -0.0038, head_tilt: -0.0142, l_shoulder_pitch: 0.0897, l_shoulder_roll: 1.0694, l_elbow: 0.771, r_shoulder_pitch: 0.0764, r_shoulder_roll: -1.0102, r_elbow: 0.7181, l_hip_yaw: -0.0055,
    l_hip_roll: 0.0326, l_hip_pitch: 0.4067, l_knee: 0.6715, l_ankle_pitch: 0.3464, l_ankle_roll: -0.0315, r_hip_yaw: -0.0105, r_hip_roll: -0.0278, r_hip_pitch: 0.4306, r_knee: 0.6706, r_ankle_pitch: 0.3216,
    r_ankle_roll: 0.0291}
- beat: 1.125
  pose: {head_pan: -0.0024, head_tilt: -0.0166, l_shoulder_pitch: 0.0863, l_shoulder_roll: 1.0699, l_elbow: 0.7751, r_shoulder_pitch: 0.0759, r_shoulder_roll: -1.0104, r_elbow: 0.7168, l_hip_yaw: -0.0041,
    l_hip_roll: 0.0315, l_hip_pitch: 0.4046, l_knee: 0.6713, l_ankle_pitch: 0.3472, l_ankle_roll: -0.0311, r_hip_yaw: -0.009, r_hip_roll: -0.0289, r_hip_pitch: 0.4296, r_knee: 0.6716, r_ankle_pitch: 0.3224,
    r_ankle_roll: 0.0295}
- beat: 1.25
  pose: {head_pan: -0.0006, head_tilt: -0.0198, l_shoulder_pitch: 0.0834, l_shoulder_roll: 1.0713, l_elbow: 0.7783, r_shoulder_pitch: 0.0745, r_shoulder_roll: -1.0115, r_elbow: 0.7152, l_hip_yaw: -0.0028,
    l_hip_roll: 0.0301, l_hip_pitch: 0.4014, l_knee: 0.6713, l_ankle_pitch: 0.3484, l_ankle_roll: -0.0306, r_hip_yaw: -0.0076, r_hip_roll: -0.0303, r_hip_pitch: 0.4277, r_knee: 0.673, r_ankle_pitch: 0.3239,
    r_ankle_roll: 0.0299}
- beat: 1.375
  pose: {head_pan: 0.0009, head_tilt: -0.0238, l_shoulder_pitch: 0.0789, l_shoulder_roll: 1.0735, l_elbow: 0.7816, r_shoulder_pitch: 0.0722, r_shoulder_roll: -1.0137, r_elbow: 0.7145, l_hip_yaw: -0.0015,
    l_hip_roll: 0.0288, l_hip_pitch: 0.3969, l_knee: 0.6716, l_ankle_pitch: 0.3503, l_ankle_roll: -0.0302, r_hip_yaw: -0.0061, r_hip_roll: -0.0316, r_hip_pitch: 0.4245, r_knee: 0.6749, r_ankle_pitch: 0.326,
    r_ankle_roll: 0.0304}
- beat: 1.5
  pose: {head_pan: 0.0012, head_tilt: -0.0276, l_shoulder_pitch: 0.0704, l_shoulder_roll: 1.0747, l_elbow: 0.7883, r_shoulder_pitch: 0.0682, r_shoulder_roll: -1.0156, r_elbow: 0.7174, l_hip_yaw: -0.0003,
    l_hip_roll: 0.0283, l_hip_pitch: 0.3919, l_knee: 0.6725, l_ankle_pitch: 0.3528, l_ankle_roll: -0.03, r_hip_yaw: -0.0047, r_hip_roll: -0.0322, r_hip_pitch: 0.4203, r_knee: 0.6765, r_ankle_pitch: 0.3284,
    r_ankle_roll: 0.0306}
- beat: 1.625
  pose: {head_pan: 0.0002, head_tilt: -0.0301, l_shoulder_pitch: 0.0608, l_shoulder_roll: 1.0743, l_elbow: 0.798, r_shoulder_pitch: 0.0632, r_shoulder_roll: -1.0158, r_elbow: 0.7228, l_hip_yaw: 0.0003,
    l_hip_roll: 0.0287, l_hip_pitch: 0.3881, l_knee: 0.6738, l_ankle_pitch: 0.3551, l_ankle_roll: -0.0301, r_hip_yaw: -0.0039, r_hip_roll: -0.0317, r_hip_pitch: 0.4165, r_knee: 0.6773, r_ankle_pitch: 0.3302,
    r_ankle_roll: 0.0305}
- beat: 1.75
  pose: {head_pan: -0.0012, head_tilt: -0.0313, l_shoulder_pitch: 0.0536, l_shoulder_roll: 1.0727, l_elbow: 0.8063, r_shoulder_pitch: 0.0597, r_shoulder_roll: -1.0147, r_elbow: 0.7271, l_hip_yaw: 0.0006,
    l_hip_roll: 0.0297, l_hip_pitch: 0.3855, l_knee: 0.6751, l_ankle_pitch: 0.3569, l_ankle_roll: -0.0304, r_hip_yaw: -0.0035, r_hip_roll: -0.0308, r_hip_pitch: 0.4135, r_knee: 0.6776, r_ankle_pitch: 0.3313,
    r_ankle_roll: 0.0302}
- beat: 1.875
  pose: {head_pan: -0.0024, head_tilt: -0.0318, l_shoulder_pitch: 0.0488, l_shoulder_roll: 1.0708, l_elbow: 0.8113, r_shoulder_pitch: 0.0588, r_shoulder_roll: -1.013, r_elbow: 0.7294, l_hip_yaw: 0.0009,
    l_hip_roll: 0.0306, l_hip_pitch: 0.3838, l_knee: 0.6762, l_ankle_pitch: 0.3582, l_ankle_roll: -0.0307, r_hip_yaw: -0.0031, r_hip_roll: -0.0299, r_hip_pitch: 0.4114, r_knee: 0.6776, r_ankle_pitch: 0.332,
    r_ankle_roll: 0.0299}
- beat: 2
  pose: {head_pan: -0.0034, head_tilt: -0.0317, l_shoulder_pitch: 0.0458, l_shoulder_roll: 1.069, l_elbow: 0.8135, r_shoulder_pitch: 0.0598, r_shoulder_roll: -1.0112, r_elbow: 0.7304, l_hip_yaw: 0.0014,
    l_hip_roll: 0.0314, l_hip_pitch: 0.3826, l_knee: 0.6771, l_ankle_pitch: 0.3593, l_ankle_roll: -0.031, r_hip_yaw: -0.0025, r_hip_roll: -0.0291, r_hip_pitch: 0.4098, r_knee: 0.6775, r_ankle_pitch: 0.3324,
    r_ankle_roll: 0.0297}
- beat: 2.125
  pose: {head_pan: -0.0043, head_tilt: -0.0312, l_shoulder_pitch: 0.0437, l_shoulder_roll: 1.0669, l_elbow: 0.8144, r_shoulder_pitch: 0.0618, r_shoulder_roll: -1.009, r_elbow: 0.7312, l_hip_yaw: 0.0021,
    l_hip_roll: 0.0323, l_hip_pitch: 0.3815, l_knee: 0.678, l_ankle_pitch: 0.3603, l_ankle_roll: -0.0313, r_hip_yaw: -0.0017, r_hip_roll: -0.0282, r_hip_pitch: 0.4084, r_knee: 0.6773, r_ankle_pitch: 0.3327,
    r_ankle_roll: 0.0293}
- beat: 2.25
  pose: {head_pan: -0.0055, head_tilt: -0.0304, l_shoulder_pitch: 0.0424, l_shoulder_roll: 1.0638, l_elbow: 0.8143, r_shoulder_pitch: 0.0649, r_shoulder_roll: -1.0059, r_elbow: 0.7321, l_hip_yaw: 0.0032,
    l_hip_roll: 0.0335, l_hip_pitch: 0.3804, l_knee: 0.6791, l_ankle_pitch: 0.3615, l_ankle_roll: -0.0317, r_hip_yaw: -0.0006, r_hip_roll: -0.027, r_hip_pitch: 0.407, r_knee: 0.6769, r_ankle_pitch: 0.3327,
    r_ankle_roll: 0.0289}
- beat: 2.375
  pose: {head_pan: -0.0069, head_tilt: -0.0291, l_shoulder_pitch: 0.0419, l_shoulder_roll: 1.0595, l_elbow: 0.8136, r_shoulder_pitch: 0.0692, r_shoulder_roll: -1.0014, r_elbow: 0.7334, l_hip_yaw: 0.005,
    l_hip_roll: 0.0353, l_hip_pitch: 0.3796, l_knee: 0.6805, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0323, r_hip_yaw: 0.0012, r_hip_roll: -0.0252, r_hip_pitch: 0.4056, r_knee: 0.6761, r_ankle_pitch: 0.3324,
    r_ankle_roll: 0.0283}
- beat: 2.5
  pose: {head_pan: -0.0082, head_tilt: -0.0272, l_shoulder_pitch: 0.0417, l_shoulder_roll: 1.0549, l_elbow: 0.8131, r_shoulder_pitch: 0.0747, r_shoulder_roll: -0.9954, r_elbow: 0.7344, l_hip_yaw: 0.0076,
    l_hip_roll: 0.0382, l_hip_pitch: 0.3797, l_knee: 0.6825, l_ankle_pitch: 0.3645, l_ankle_roll: -0.0333, r_hip_yaw: 0.0038, r_hip_roll: -0.0223, r_hip_pitch: 0.4048, r_knee: 0.6744, r_ankle_pitch: 0.3312,
    r_ankle_roll: 0.0273}
- beat: 2.625
  pose: {head_pan: -0.0094, head_tilt: -0.0245, l_shoulder_pitch: 0.0414, l_shoulder_roll: 1.0512, l_elbow: 0.8135, r_shoulder_pitch: 0.0798, r_shoulder_roll: -0.9887, r_elbow: 0.7338, l_hip_yaw: 0.0105,
    l_hip_roll: 0.0423, l_hip_pitch: 0.3813, l_knee: 0.6849, l_ankle_pitch: 0.3658, l_ankle_roll: -0.0348, r_hip_yaw: 0.0068, r_hip_roll: -0.0183, r_hip_pitch: 0.4047, r_knee: 0.6716, r_ankle_pitch: 0.329,
    r_ankle_roll: 0.0259}
- beat: 2.75
  pose: {head_pan: -0.0103, head_tilt: -0.0218, l_shoulder_pitch: 0.0407, l_shoulder_roll: 1.0484, l_elbow: 0.8153, r_shoulder_pitch: 0.083, r_shoulder_roll: -0.9834, r_elbow: 0.7329, l_hip_yaw: 0.013,
    l_hip_roll: 0.0463, l_hip_pitch: 0.3842, l_knee: 0.687, l_ankle_pitch: 0.3665, l_ankle_roll: -0.0362, r_hip_yaw: 0.0091, r_hip_roll: -0.0143, r_hip_pitch: 0.4058, r_knee: 0.6685, r_ankle_pitch: 0.3264,
    r_ankle_roll: 0.0245}
- beat: 2.875
  pose: {head_pan: -0.0108, head_tilt: -0.0193, l_shoulder_pitch: 0.0402, l_shoulder_roll: 1.0462, l_elbow: 0.8175, r_shoulder_pitch: 0.0845, r_shoulder_roll: -0.9799, r_elbow: 0.7325, l_hip_yaw: 0.0147,
    l_hip_roll: 0.0493, l_hip_pitch: 0.3875, l_knee: 0.6884, l_ankle_pitch: 0.3665, l_ankle_roll: -0.0372, r_hip_yaw: 0.0107, r_hip_roll: -0.0112, r_hip_pitch: 0.4075, r_knee: 0.6658, r_ankle_pitch: 0.3238,
    r_ankle_roll: 0.0235}
- beat: 3
  pose: {head_pan: -0.0111, head_tilt: -0.0171, l_shoulder_pitch: 0.0405, l_shoulder_roll: 1.0446, l_elbow: 0.8192, r_shoulder_pitch: 0.0854, r_shoulder_roll: -0.9775, r_elbow: 0.7326, l_hip_yaw: 0.016,
    l_hip_roll: 0.0516, l_hip_pitch: 0.3909, l_knee: 0.6893, l_ankle_pitch: 0.3661, l_ankle_roll: -0.038, r_hip_yaw: 0.0119, r_hip_roll: -0.009, r_hip_pitch: 0.4096, r_knee: 0.6635, r_ankle_pitch: 0.3215,
    r_ankle_roll: 0.0227}
- beat: 3.125
  pose: {head_pan: -0.0113, head_tilt: -0.0149, l_shoulder_pitch: 0.0415, l_shoulder_roll: 1.0433, l_elbow: 0.8204, r_shoulder_pitch: 0.0865, r_shoulder_roll: -0.9754, r_elbow: 0.7328, l_hip_yaw: 0.0171,
    l_hip_roll: 0.0537, l_hip_pitch: 0.3945, l_knee: 0.6899, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0387, r_hip_yaw: 0.0128, r_hip_roll: -0.0069, r_hip_pitch: 0.4121, r_knee: 0.6612, r_ankle_pitch: 0.319,
    r_ankle_roll: 0.022}
- beat: 3.25
  pose: {head_pan: -0.0115, head_tilt: -0.0123, l_shoulder_pitch: 0.0436, l_shoulder_roll: 1.0421, l_elbow: 0.821, r_shoulder_pitch: 0.0884, r_shoulder_roll: -0.9734, r_elbow: 0.733, l_hip_yaw: 0.0183,
    l_hip_roll: 0.056, l_hip_pitch: 0.3992, l_knee: 0.6905, l_ankle_pitch: 0.3642, l_ankle_roll: -0.0395, r_hip_yaw: 0.0138, r_hip_roll: -0.0046, r_hip_pitch: 0.4155, r_knee: 0.6585, r_ankle_pitch: 0.3159,
    r_ankle_roll: 0.0212}
- beat: 3.375
  pose: {head_pan: -0.0118, head_tilt: -0.0096, l_shoulder_pitch: 0.0468, l_shoulder_roll: 1.0414, l_elbow: 0.8207, r_shoulder_pitch: 0.0912, r_shoulder_roll: -0.9716, r_elbow: 0.7335, l_hip_yaw: 0.0195,
    l_hip_roll: 0.0584, l_hip_pitch: 0.4052, l_knee: 0.6909, l_ankle_pitch: 0.3626, l_ankle_roll: -0.0403, r_hip_yaw: 0.0149, r_hip_roll: -0.0022, r_hip_pitch: 0.4199, r_knee: 0.6554, r_ankle_pitch: 0.3122,
    r_ankle_roll: 0.0204}
- beat: 3.5
  pose: {head_pan: -0.012, head_tilt: -0.0077, l_shoulder_pitch: 0.0499, l_shoulder_roll: 1.0408, l_elbow: 0.8202, r_shoulder_pitch: 0.0936, r_shoulder_roll: -0.9702, r_elbow: 0.7345, l_hip_yaw: 0.0206,
    l_hip_roll: 0.0605, l_hip_pitch: 0.4111, l_knee: 0.6912, l_ankle_pitch: 0.3608, l_ankle_roll: -0.0411, r_hip_yaw: 0.0157, r_hip_roll: -0.0001, r_hip_pitch: 0.4243, r_knee: 0.6523, r_ankle_pitch: 0.3086,
    r_ankle_roll: 0.0197}
- beat: 3.625
  pose: {head_pan: -0.0118, head_tilt: -0.0072, l_shoulder_pitch: 0.0519, l_shoulder_roll: 1.0399, l_elbow: 0.8201, r_shoulder_pitch: 0.0952, r_shoulder_roll: -0.9693, r_elbow: 0.7353, l_hip_yaw: 0.0214,
    l_hip_roll: 0.0618, l_hip_pitch: 0.4151, l_knee: 0.6913, l_ankle_pitch: 0.3596, l_ankle_roll: -0.0415, r_hip_yaw: 0.0163, r_hip_roll: 0.0012, r_hip_pitch: 0.4275, r_knee: 0.6503, r_ankle_pitch: 0.3061,
    r_ankle_roll: 0.0192}
- beat: 3.75
  pose: {head_pan: -0.0116, head_tilt: -0.0076, l_shoulder_pitch: 0.0525, l_shoulder_roll: 1.0391, l_elbow: 0.8203, r_shoulder_pitch: 0.0962, r_shoulder_roll: -0.969, r_elbow: 0.7365, l_hip_yaw: 0.0222,
    l_hip_roll: 0.0623, l_hip_pitch: 0.4171, l_knee: 0.6912, l_ankle_pitch: 0.3589, l_ankle_roll: -0.0417, r_hip_yaw: 0.017, r_hip_roll: 0.0017, r_hip_pitch: 0.4293, r_knee: 0.6494, r_ankle_pitch: 0.3048,
    r_ankle_roll: 0.0191}
- beat: 3.875
  pose: {head_pan: -0.0113, head_tilt: -0.0082, l_shoulder_pitch: 0.0526, l_shoulder_roll: 1.0385, l_elbow: 0.8206, r_shoulder_pitch: 0.0966, r_shoulder_roll: -0.9689, r_elbow: 0.7381, l_hip_yaw: 0.0228,
    l_hip_roll: 0.0622, l_hip_pitch: 0.418, l_knee: 0.691, l_ankle_pitch: 0.3586, l_ankle_roll: -0.0417, r_hip_yaw: 0.0176, r_hip_roll: 0.0016, r_hip_pitch: 0.4303, r_knee: 0.6491, r_ankle_pitch: 0.3042,
    r_ankle_roll: 0.0191}
- beat: 4
  pose: {head_pan: -0.0111, head_tilt: -0.0087, l_shoulder_pitch: 0.0526, l_shoulder_roll: 1.0381, l_elbow: 0.821, r_shoulder_pitch: 0.0967, r_shoulder_roll: -0.9688, r_elbow: 0.7396, l_hip_yaw: 0.0233,
    l_hip_roll: 0.0618, l_hip_pitch: 0.4183, l_knee: 0.6907, l_ankle_pitch: 0.3583, l_ankle_roll: -0.0416, r_hip_yaw: 0.0181, r_hip_roll: 0.0013, r_hip_pitch: 0.4309, r_knee: 0.6491, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0192}
- beat: 4.125
  pose: {head_pan: -0.0109, head_tilt: -0.0093, l_shoulder_pitch: 0.0529, l_shoulder_roll: 1.0377, l_elbow: 0.8214, r_shoulder_pitch: 0.0969, r_shoulder_roll: -0.9689, r_elbow: 0.7408, l_hip_yaw: 0.0238,
    l_hip_roll: 0.0613, l_hip_pitch: 0.4183, l_knee: 0.6904, l_ankle_pitch: 0.3581, l_ankle_roll: -0.0414, r_hip_yaw: 0.0186, r_hip_roll: 0.0007, r_hip_pitch: 0.4314, r_knee: 0.6493, r_ankle_pitch: 0.3038,
    r_ankle_roll: 0.0194}
- beat: 4.25
  pose: {head_pan: -0.0107, head_tilt: -0.0101, l_shoulder_pitch: 0.0537, l_shoulder_roll: 1.0373, l_elbow: 0.8214, r_shoulder_pitch: 0.0975, r_shoulder_roll: -0.9692, r_elbow: 0.7416, l_hip_yaw: 0.0243,
    l_hip_roll: 0.0604, l_hip_pitch: 0.418, l_knee: 0.6899, l_ankle_pitch: 0.3579, l_ankle_roll: -0.0411, r_hip_yaw: 0.0191, r_hip_roll: -0.0002, r_hip_pitch: 0.4317, r_knee: 0.6497, r_ankle_pitch: 0.3039,
    r_ankle_roll: 0.0197}
- beat: 4.375
  pose: {head_pan: -0.0105, head_tilt: -0.011, l_shoulder_pitch: 0.0553, l_shoulder_roll: 1.0372, l_elbow: 0.8199, r_shoulder_pitch: 0.0987, r_shoulder_roll: -0.9702, r_elbow: 0.7418, l_hip_yaw: 0.0249,
    l_hip_roll: 0.0587, l_hip_pitch: 0.4168, l_knee: 0.689, l_ankle_pitch: 0.3578, l_ankle_roll: -0.0405, r_hip_yaw: 0.0197, r_hip_roll: -0.0018, r_hip_pitch: 0.4319, r_knee: 0.6508, r_ankle_pitch: 0.3044,
    r_ankle_roll: 0.0203}
- beat: 4.5
  pose: {head_pan: -0.0106, head_tilt: -0.0118, l_shoulder_pitch: 0.0575, l_shoulder_roll: 1.0377, l_elbow: 0.8166, r_shoulder_pitch: 0.0997, r_shoulder_roll: -0.9721, r_elbow: 0.7415, l_hip_yaw: 0.0256,
    l_hip_roll: 0.0564, l_hip_pitch: 0.4148, l_knee: 0.6878, l_ankle_pitch: 0.3578, l_ankle_roll: -0.0397, r_hip_yaw: 0.0204, r_hip_roll: -0.0041, r_hip_pitch: 0.4316, r_knee: 0.6525, r_ankle_pitch: 0.3055,
    r_ankle_roll: 0.0211}
- beat: 4.625
  pose: {head_pan: -0.0107, head_tilt: -0.0121, l_shoulder_pitch: 0.0589, l_shoulder_roll: 1.0388, l_elbow: 0.8137, r_shoulder_pitch: 0.0997, r_shoulder_roll: -0.9742, r_elbow: 0.741, l_hip_yaw: 0.0261,
    l_hip_roll: 0.054, l_hip_pitch: 0.4124, l_knee: 0.6867, l_ankle_pitch: 0.3579, l_ankle_roll: -0.0389, r_hip_yaw: 0.0211, r_hip_roll: -0.0065, r_hip_pitch: 0.431, r_knee: 0.6543, r_ankle_pitch: 0.3068,
    r_ankle_roll: 0.0219}
- beat: 4.75
  pose: {head_pan: -0.0108, head_tilt: -0.0121, l_shoulder_pitch: 0.0586, l_shoulder_roll: 1.0397, l_elbow: 0.8131, r_shoulder_pitch: 0.0985, r_shoulder_roll: -0.976, r_elbow: 0.7407, l_hip_yaw: 0.0265,
    l_hip_roll: 0.0521, l_hip_pitch: 0.4101, l_knee: 0.6859, l_ankle_pitch: 0.3582, l_ankle_roll: -0.0382, r_hip_yaw: 0.0215, r_hip_roll: -0.0084, r_hip_pitch: 0.4301, r_knee: 0.6559, r_ankle_pitch: 0.3081,
    r_ankle_roll: 0.0225}
- beat: 4.875
  pose: {head_pan: -0.011, head_tilt: -0.0121, l_shoulder_pitch: 0.0569, l_shoulder_roll: 1.0405, l_elbow: 0.8141, r_shoulder_pitch: 0.0966, r_shoulder_roll: -0.9774, r_elbow: 0.7406, l_hip_yaw: 0.0267,
    l_hip_roll: 0.0508, l_hip_pitch: 0.4083, l_knee: 0.6854, l_ankle_pitch: 0.3586, l_ankle_roll: -0.0377, r_hip_yaw: 0.0218, r_hip_roll: -0.0098, r_hip_pitch: 0.4293, r_knee: 0.6571, r_ankle_pitch: 0.3092,
    r_ankle_roll: 0.023}
- beat: 5
  pose: {head_pan: -0.0112, head_tilt: -0.0121, l_shoulder_pitch: 0.055, l_shoulder_roll: 1.041, l_elbow: 0.8153, r_shoulder_pitch: 0.0947, r_shoulder_roll: -0.9783, r_elbow: 0.7407, l_hip_yaw: 0.027, l_hip_roll: 0.0497,
    l_hip_pitch: 0.4066, l_knee: 0.685, l_ankle_pitch: 0.359, l_ankle_roll: -0.0374, r_hip_yaw: 0.0221, r_hip_roll: -0.0108, r_hip_pitch: 0.4285, r_knee: 0.6581, r_ankle_pitch: 0.3101, r_ankle_roll: 0.0233}
- beat: 5.125
  pose: {head_pan: -0.0113, head_tilt: -0.0121, l_shoulder_pitch: 0.0532, l_shoulder_roll: 1.0414, l_elbow: 0.8162, r_shoulder_pitch: 0.0932, r_shoulder_roll: -0.9791, r_elbow: 0.7409, l_hip_yaw: 0.0273,
    l_hip_roll: 0.0487, l_hip_pitch: 0.4049, l_knee: 0.6847, l_ankle_pitch: 0.3594, l_ankle_roll: -0.037, r_hip_yaw: 0.0225, r_hip_roll: -0.0118, r_hip_pitch: 0.4276, r_knee: 0.6591, r_ankle_pitch: 0.3111,
    r_ankle_roll: 0.0237}
- beat: 5.25
  pose: {head_pan: -0.0114, head_tilt: -0.0123, l_shoulder_pitch: 0.0519, l_shoulder_roll: 1.0417, l_elbow: 0.8166, r_shoulder_pitch: 0.0922, r_shoulder_roll: -0.9798, r_elbow: 0.741, l_hip_yaw: 0.0278,
    l_hip_roll: 0.0475, l_hip_pitch: 0.4025, l_knee: 0.6844, l_ankle_pitch: 0.3601, l_ankle_roll: -0.0366, r_hip_yaw: 0.023, r_hip_roll: -0.0131, r_hip_pitch: 0.4262, r_knee: 0.6604, r_ankle_pitch: 0.3123,
    r_ankle_roll: 0.0241}
- beat: 5.375
  pose: {head_pan: -0.0112, head_tilt: -0.0126, l_shoulder_pitch: 0.0522, l_shoulder_roll: 1.0415, l_elbow: 0.8161, r_shoulder_pitch: 0.092, r_shoulder_roll: -0.9803, r_elbow: 0.7413, l_hip_yaw: 0.0283,
    l_hip_roll: 0.0459, l_hip_pitch: 0.3994, l_knee: 0.684, l_ankle_pitch: 0.3609, l_ankle_roll: -0.0361, r_hip_yaw: 0.0237, r_hip_roll: -0.0146, r_hip_pitch: 0.4245, r_knee: 0.6621, r_ankle_pitch: 0.3139,
    r_ankle_roll: 0.0247}
- beat: 5.5
  pose: {head_pan: -0.0107, head_tilt: -0.0127, l_shoulder_pitch: 0.054, l_shoulder_roll: 1.0413, l_elbow: 0.8156, r_shoulder_pitch: 0.0923, r_shoulder_roll: -0.9803, r_elbow: 0.7412, l_hip_yaw: 0.0289,
    l_hip_roll: 0.0443, l_hip_pitch: 0.3961, l_knee: 0.6836, l_ankle_pitch: 0.3619, l_ankle_roll: -0.0355, r_hip_yaw: 0.0244, r_hip_roll: -0.0163, r_hip_pitch: 0.4226, r_knee: 0.6639, r_ankle_pitch: 0.3157,
    r_ankle_roll: 0.0252}
- beat: 5.625
  pose: {head_pan: -0.0103, head_tilt: -0.0127, l_shoulder_pitch: 0.0556, l_shoulder_roll: 1.0417, l_elbow: 0.8162, r_shoulder_pitch: 0.0925, r_shoulder_roll: -0.9803, r_elbow: 0.7406, l_hip_yaw: 0.0293,
    l_hip_roll: 0.0431, l_hip_pitch: 0.3936, l_knee: 0.6833, l_ankle_pitch: 0.3626, l_ankle_roll: -0.0351, r_hip_yaw: 0.0249, r_hip_roll: -0.0175, r_hip_pitch: 0.4211, r_knee: 0.6653, r_ankle_pitch: 0.317,
    r_ankle_roll: 0.0256}
- beat: 5.75
  pose: {head_pan: -0.0098, head_tilt: -0.0124, l_shoulder_pitch: 0.0563, l_shoulder_roll: 1.0422, l_elbow: 0.8176, r_shoulder_pitch: 0.0926, r_shoulder_roll: -0.9802, r_elbow: 0.7399, l_hip_yaw: 0.0297,
    l_hip_roll: 0.0423, l_hip_pitch: 0.3922, l_knee: 0.6831, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0348, r_hip_yaw: 0.0254, r_hip_roll: -0.0183, r_hip_pitch: 0.4204, r_knee: 0.6661, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0259}
- beat: 5.875
  pose: {head_pan: -0.0096, head_tilt: -0.0122, l_shoulder_pitch: 0.0563, l_shoulder_roll: 1.0423, l_elbow: 0.8188, r_shoulder_pitch: 0.0928, r_shoulder_roll: -0.9799, r_elbow: 0.7394, l_hip_yaw: 0.0301,
    l_hip_roll: 0.0418, l_hip_pitch: 0.3917, l_knee: 0.6829, l_ankle_pitch: 0.363, l_ankle_roll: -0.0347, r_hip_yaw: 0.0258, r_hip_roll: -0.0188, r_hip_pitch: 0.4204, r_knee: 0.6664, r_ankle_pitch: 0.3178,
    r_ankle_roll: 0.0261}
- beat: 6
  pose: {head_pan: -0.0094, head_tilt: -0.012, l_shoulder_pitch: 0.0563, l_shoulder_roll: 1.0423, l_elbow: 0.8194, r_shoulder_pitch: 0.0929, r_shoulder_roll: -0.9795, r_elbow: 0.7391, l_hip_yaw: 0.0305,
    l_hip_roll: 0.0416, l_hip_pitch: 0.3917, l_knee: 0.6828, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0346, r_hip_yaw: 0.0261, r_hip_roll: -0.019, r_hip_pitch: 0.4206, r_knee: 0.6665, r_ankle_pitch: 0.3178,
    r_ankle_roll: 0.0262}
- beat: 6.125
  pose: {head_pan: -0.0093, head_tilt: -0.0121, l_shoulder_pitch: 0.0565, l_shoulder_roll: 1.042, l_elbow: 0.8193, r_shoulder_pitch: 0.093, r_shoulder_roll: -0.9791, r_elbow: 0.7388, l_hip_yaw: 0.0308,
    l_hip_roll: 0.0415, l_hip_pitch: 0.3918, l_knee: 0.6826, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0346, r_hip_yaw: 0.0264, r_hip_roll: -0.0191, r_hip_pitch: 0.4208, r_knee: 0.6665, r_ankle_pitch: 0.3177,
    r_ankle_roll: 0.0262}
- beat: 6.25
  pose: {head_pan: -0.0092, head_tilt: -0.0123, l_shoulder_pitch: 0.0571, l_shoulder_roll: 1.0416, l_elbow: 0.8188, r_shoulder_pitch: 0.0931, r_shoulder_roll: -0.9786, r_elbow: 0.7383, l_hip_yaw: 0.0311,
    l_hip_roll: 0.0414, l_hip_pitch: 0.3919, l_knee: 0.6826, l_ankle_pitch: 0.3628, l_ankle_roll: -0.0346, r_hip_yaw: 0.0267, r_hip_roll: -0.0192, r_hip_pitch: 0.4211, r_knee: 0.6665, r_ankle_pitch: 0.3175,
    r_ankle_roll: 0.0262}
- beat: 6.375
  pose: {head_pan: -0.0092, head_tilt: -0.0129, l_shoulder_pitch: 0.0575, l_shoulder_roll: 1.0409, l_elbow: 0.8179, r_shoulder_pitch: 0.0931, r_shoulder_roll: -0.9778, r_elbow: 0.7379, l_hip_yaw: 0.0314,
    l_hip_roll: 0.0416, l_hip_pitch: 0.392, l_knee: 0.6827, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0346, r_hip_yaw: 0.027, r_hip_roll: -0.019, r_hip_pitch: 0.4211, r_knee: 0.6663, r_ankle_pitch: 0.3173,
    r_ankle_roll: 0.0261}
- beat: 6.5
  pose: {head_pan: -0.0093, head_tilt: -0.0139, l_shoulder_pitch: 0.0569, l_shoulder_roll: 1.0399, l_elbow: 0.8175, r_shoulder_pitch: 0.0923, r_shoulder_roll: -0.9767, r_elbow: 0.7374, l_hip_yaw: 0.0317,
    l_hip_roll: 0.0423, l_hip_pitch: 0.3921, l_knee: 0.6832, l_ankle_pitch: 0.3632, l_ankle_roll: -0.0349, r_hip_yaw: 0.0273, r_hip_roll: -0.0183, r_hip_pitch: 0.4209, r_knee: 0.6659, r_ankle_pitch: 0.3172,
    r_ankle_roll: 0.0259}
- beat: 6.625
  pose: {head_pan: -0.0095, head_tilt: -0.0146, l_shoulder_pitch: 0.0551, l_shoulder_roll: 1.0391, l_elbow: 0.8173, r_shoulder_pitch: 0.0906, r_shoulder_roll: -0.9754, r_elbow: 0.7363, l_hip_yaw: 0.0319,
    l_hip_roll: 0.0435, l_hip_pitch: 0.3922, l_knee: 0.6839, l_ankle_pitch: 0.3638, l_ankle_roll: -0.0353, r_hip_yaw: 0.0275, r_hip_roll: -0.0172, r_hip_pitch: 0.4203, r_knee: 0.6653, r_ankle_pitch: 0.3169,
    r_ankle_roll: 0.0255}
- beat: 6.75
  pose: {head_pan: -0.0095, head_tilt: -0.0151, l_shoulder_pitch: 0.0522, l_shoulder_roll: 1.0385, l_elbow: 0.817, r_shoulder_pitch: 0.0888, r_shoulder_roll: -0.9743, r_elbow: 0.7352, l_hip_yaw: 0.0322,
    l_hip_roll: 0.0447, l_hip_pitch: 0.3925, l_knee: 0.6847, l_ankle_pitch: 0.3642, l_ankle_roll: -0.0357, r_hip_yaw: 0.0278, r_hip_roll: -0.0159, r_hip_pitch: 0.42, r_knee: 0.6646, r_ankle_pitch: 0.3166,
    r_ankle_roll: 0.0251}
- beat: 6.875
  pose: {head_pan: -0.0095, head_tilt: -0.0155, l_shoulder_pitch: 0.0495, l_shoulder_roll: 1.0381, l_elbow: 0.8165, r_shoulder_pitch: 0.0871, r_shoulder_roll: -0.9733, r_elbow: 0.7344, l_hip_yaw: 0.0324,
    l_hip_roll: 0.0457, l_hip_pitch: 0.3929, l_knee: 0.6853, l_ankle_pitch: 0.3646, l_ankle_roll: -0.036, r_hip_yaw: 0.028, r_hip_roll: -0.0149, r_hip_pitch: 0.4198, r_knee: 0.6639, r_ankle_pitch: 0.3163,
    r_ankle_roll: 0.0248}
- beat: 7
  pose: {head_pan: -0.0094, head_tilt: -0.0157, l_shoulder_pitch: 0.0475, l_shoulder_roll: 1.0377, l_elbow: 0.816, r_shoulder_pitch: 0.0856, r_shoulder_roll: -0.9726, r_elbow: 0.7339, l_hip_yaw: 0.0326,
    l_hip_roll: 0.0465, l_hip_pitch: 0.3932, l_knee: 0.6857, l_ankle_pitch: 0.3648, l_ankle_roll: -0.0363, r_hip_yaw: 0.0282, r_hip_roll: -0.0142, r_hip_pitch: 0.4196, r_knee: 0.6634, r_ankle_pitch: 0.316,
    r_ankle_roll: 0.0245}
- beat: 7.125
  pose: {head_pan: -0.0093, head_tilt: -0.0159, l_shoulder_pitch: 0.046, l_shoulder_roll: 1.0371, l_elbow: 0.8154, r_shoulder_pitch: 0.0843, r_shoulder_roll: -0.9718, r_elbow: 0.7334, l_hip_yaw: 0.0327,
    l_hip_roll: 0.0472, l_hip_pitch: 0.3935, l_knee: 0.6861, l_ankle_pitch: 0.3651, l_ankle_roll: -0.0366, r_hip_yaw: 0.0283, r_hip_roll: -0.0135, r_hip_pitch: 0.4195, r_knee: 0.663, r_ankle_pitch: 0.3158,
    r_ankle_roll: 0.0242}
- beat: 7.25
  pose: {head_pan: -0.0091, head_tilt: -0.0159, l_shoulder_pitch: 0.0453, l_shoulder_roll: 1.0363, l_elbow: 0.8147, r_shoulder_pitch: 0.083, r_shoulder_roll: -0.9708, r_elbow: 0.7328, l_hip_yaw: 0.0329,
    l_hip_roll: 0.048, l_hip_pitch: 0.3937, l_knee: 0.6866, l_ankle_pitch: 0.3653, l_ankle_roll: -0.0368, r_hip_yaw: 0.0285, r_hip_roll: -0.0127, r_hip_pitch: 0.4193, r_knee: 0.6625, r_ankle_pitch: 0.3155,
    r_ankle_roll: 0.024}
- beat: 7.375
  pose: {head_pan: -0.009, head_tilt: -0.0156, l_shoulder_pitch: 0.0455, l_shoulder_roll: 1.0352, l_elbow: 0.8142, r_shoulder_pitch: 0.0817, r_shoulder_roll: -0.9696, r_elbow: 0.7319, l_hip_yaw: 0.033,
    l_hip_roll: 0.0489, l_hip_pitch: 0.3941, l_knee: 0.6871, l_ankle_pitch: 0.3656, l_ankle_roll: -0.0372, r_hip_yaw: 0.0286, r_hip_roll: -0.0118, r_hip_pitch: 0.4191, r_knee: 0.6619, r_ankle_pitch: 0.3152,
    r_ankle_roll: 0.0237}
- beat: 7.5
  pose: {head_pan: -0.0092, head_tilt: -0.015, l_shoulder_pitch: 0.0458, l_shoulder_roll: 1.0346, l_elbow: 0.8145, r_shoulder_pitch: 0.0806, r_shoulder_roll: -0.9685, r_elbow: 0.7313, l_hip_yaw: 0.0332,
    l_hip_roll: 0.0498, l_hip_pitch: 0.3947, l_knee: 0.6877, l_ankle_pitch: 0.3658, l_ankle_roll: -0.0375, r_hip_yaw: 0.0288, r_hip_roll: -0.0109, r_hip_pitch: 0.4192, r_knee: 0.6612, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0234}
- beat: 7.625
  pose: {head_pan: -0.0094, head_tilt: -0.0144, l_shoulder_pitch: 0.0446, l_shoulder_roll: 1.0348, l_elbow: 0.8156, r_shoulder_pitch: 0.0797, r_shoulder_roll: -0.9681, r_elbow: 0.7311, l_hip_yaw: 0.0336,
    l_hip_roll: 0.0505, l_hip_pitch: 0.3956, l_knee: 0.6879, l_ankle_pitch: 0.3657, l_ankle_roll: -0.0377, r_hip_yaw: 0.0292, r_hip_roll: -0.0102, r_hip_pitch: 0.4197, r_knee: 0.6606, r_ankle_pitch: 0.3142,
    r_ankle_roll: 0.0231}
- beat: 7.75
  pose: {head_pan: -0.0095, head_tilt: -0.0141, l_shoulder_pitch: 0.0427, l_shoulder_roll: 1.0351, l_elbow: 0.8164, r_shoulder_pitch: 0.0795, r_shoulder_roll: -0.9682, r_elbow: 0.7312, l_hip_yaw: 0.0341,
    l_hip_roll: 0.0507, l_hip_pitch: 0.3963, l_knee: 0.6879, l_ankle_pitch: 0.3656, l_ankle_roll: -0.0378, r_hip_yaw: 0.0297, r_hip_roll: -0.01, r_hip_pitch: 0.4204, r_knee: 0.6602, r_ankle_pitch: 0.3136,
    r_ankle_roll: 0.0231}
- beat: 7.875
  pose: {head_pan: -0.0094, head_tilt: -0.0141, l_shoulder_pitch: 0.0417, l_shoulder_roll: 1.0352, l_elbow: 0.8166, r_shoulder_pitch: 0.0798, r_shoulder_roll: -0.9686, r_elbow: 0.7314, l_hip_yaw: 0.0347,
    l_hip_roll: 0.0506, l_hip_pitch: 0.3969, l_knee: 0.6878, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0377, r_hip_yaw: 0.0302, r_hip_roll: -0.0101, r_hip_pitch: 0.4211, r_knee: 0.6599, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.0231}
- beat: 8
  pose: {head_pan: -0.0093, head_tilt: -0.0143, l_shoulder_pitch: 0.0417, l_shoulder_roll: 1.0352, l_elbow: 0.8165, r_shoulder_pitch: 0.0803, r_shoulder_roll: -0.9691, r_elbow: 0.7315, l_hip_yaw: 0.0352,
    l_hip_roll: 0.0504, l_hip_pitch: 0.3972, l_knee: 0.6876, l_ankle_pitch: 0.3652, l_ankle_roll: -0.0377, r_hip_yaw: 0.0306, r_hip_roll: -0.0103, r_hip_pitch: 0.4217, r_knee: 0.6598, r_ankle_pitch: 0.3129,
    r_ankle_roll: 0.0232}
- beat: 8.125
  pose: {head_pan: -0.0092, head_tilt: -0.0145, l_shoulder_pitch: 0.0422, l_shoulder_roll: 1.0349, l_elbow: 0.8164, r_shoulder_pitch: 0.081, r_shoulder_roll: -0.9697, r_elbow: 0.7316, l_hip_yaw: 0.0357,
    l_hip_roll: 0.0502, l_hip_pitch: 0.3975, l_knee: 0.6875, l_ankle_pitch: 0.365, l_ankle_roll: -0.0376, r_hip_yaw: 0.0311, r_hip_roll: -0.0105, r_hip_pitch: 0.4222, r_knee: 0.6598, r_ankle_pitch: 0.3126,
    r_ankle_roll: 0.0233}
- beat: 8.25
  pose: {head_pan: -0.009, head_tilt: -0.0149, l_shoulder_pitch: 0.043, l_shoulder_roll: 1.0343, l_elbow: 0.8162, r_shoulder_pitch: 0.0819, r_shoulder_roll: -0.9707, r_elbow: 0.732, l_hip_yaw: 0.0362, l_hip_roll: 0.0499,
    l_hip_pitch: 0.3977, l_knee: 0.6873, l_ankle_pitch: 0.3649, l_ankle_roll: -0.0375, r_hip_yaw: 0.0317, r_hip_roll: -0.0108, r_hip_pitch: 0.4227, r_knee: 0.6598, r_ankle_pitch: 0.3123, r_ankle_roll: 0.0234}
- beat: 8.375
  pose: {head_pan: -0.0087, head_tilt: -0.0151, l_shoulder_pitch: 0.044, l_shoulder_roll: 1.034, l_elbow: 0.8156, r_shoulder_pitch: 0.0829, r_shoulder_roll: -0.9721, r_elbow: 0.7328, l_hip_yaw: 0.037, l_hip_roll: 0.0495,
    l_hip_pitch: 0.3978, l_knee: 0.687, l_ankle_pitch: 0.3648, l_ankle_roll: -0.0373, r_hip_yaw: 0.0324, r_hip_roll: -0.0112, r_hip_pitch: 0.4232, r_knee: 0.6599, r_ankle_pitch: 0.3121, r_ankle_roll: 0.0235}
- beat: 8.5
  pose: {head_pan: -0.0085, head_tilt: -0.0152, l_shoulder_pitch: 0.0446, l_shoulder_roll: 1.0341, l_elbow: 0.8151, r_shoulder_pitch: 0.0834, r_shoulder_roll: -0.9735, r_elbow: 0.7335, l_hip_yaw: 0.0378,
    l_hip_roll: 0.049, l_hip_pitch: 0.3976, l_knee: 0.6868, l_ankle_pitch: 0.3648, l_ankle_roll: -0.0372, r_hip_yaw: 0.0333, r_hip_roll: -0.0117, r_hip_pitch: 0.4235, r_knee: 0.6601, r_ankle_pitch: 0.312,
    r_ankle_roll: 0.0237}
- beat: 8.625
  pose: {head_pan: -0.0081, head_tilt: -0.0155, l_shoulder_pitch: 0.0443, l_shoulder_roll: 1.0345, l_elbow: 0.8155, r_shoulder_pitch: 0.0831, r_shoulder_roll: -0.9744, r_elbow: 0.7339, l_hip_yaw: 0.0387,
    l_hip_roll: 0.0485, l_hip_pitch: 0.397, l_knee: 0.6866, l_ankle_pitch: 0.3649, l_ankle_roll: -0.037, r_hip_yaw: 0.0341, r_hip_roll: -0.0122, r_hip_pitch: 0.4235, r_knee: 0.6604, r_ankle_pitch: 0.3121,
    r_ankle_roll: 0.0239}
- beat: 8.75
  pose: {head_pan: -0.0078, head_tilt: -0.0159, l_shoulder_pitch: 0.0436, l_shoulder_roll: 1.0349, l_elbow: 0.8161, r_shoulder_pitch: 0.0823, r_shoulder_roll: -0.9746, r_elbow: 0.734, l_hip_yaw: 0.0392,
    l_hip_roll: 0.0481, l_hip_pitch: 0.3963, l_knee: 0.6865, l_ankle_pitch: 0.3652, l_ankle_roll: -0.0369, r_hip_yaw: 0.0346, r_hip_roll: -0.0126, r_hip_pitch: 0.4232, r_knee: 0.6608, r_ankle_pitch: 0.3124,
    r_ankle_roll: 0.024}
- beat: 8.875
  pose: {head_pan: -0.0075, head_tilt: -0.0161, l_shoulder_pitch: 0.043, l_shoulder_roll: 1.0351, l_elbow: 0.8163, r_shoulder_pitch: 0.0818, r_shoulder_roll: -0.9748, r_elbow: 0.7337, l_hip_yaw: 0.0395,
    l_hip_roll: 0.0479, l_hip_pitch: 0.3957, l_knee: 0.6865, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0368, r_hip_yaw: 0.0349, r_hip_roll: -0.0129, r_hip_pitch: 0.4229, r_knee: 0.6611, r_ankle_pitch: 0.3127,
    r_ankle_roll: 0.0241}
- beat: 9
  pose: {head_pan: -0.0073, head_tilt: -0.0162, l_shoulder_pitch: 0.0428, l_shoulder_roll: 1.0352, l_elbow: 0.8161, r_shoulder_pitch: 0.0813, r_shoulder_roll: -0.975, r_elbow: 0.7332, l_hip_yaw: 0.0396,
    l_hip_roll: 0.0476, l_hip_pitch: 0.3952, l_knee: 0.6864, l_ankle_pitch: 0.3655, l_ankle_roll: -0.0367, r_hip_yaw: 0.0351, r_hip_roll: -0.0131, r_hip_pitch: 0.4227, r_knee: 0.6613, r_ankle_pitch: 0.3129,
    r_ankle_roll: 0.0242}
- beat: 9.125
  pose: {head_pan: -0.0071, head_tilt: -0.0162, l_shoulder_pitch: 0.0429, l_shoulder_roll: 1.0351, l_elbow: 0.8157, r_shoulder_pitch: 0.081, r_shoulder_roll: -0.9753, r_elbow: 0.7327, l_hip_yaw: 0.0395,
    l_hip_roll: 0.0473, l_hip_pitch: 0.3949, l_knee: 0.6862, l_ankle_pitch: 0.3655, l_ankle_roll: -0.0366, r_hip_yaw: 0.035, r_hip_roll: -0.0135, r_hip_pitch: 0.4225, r_knee: 0.6616, r_ankle_pitch: 0.3132,
    r_ankle_roll: 0.0243}
- beat: 9.25
  pose: {head_pan: -0.0068, head_tilt: -0.016, l_shoulder_pitch: 0.0434, l_shoulder_roll: 1.0348, l_elbow: 0.8152, r_shoulder_pitch: 0.0807, r_shoulder_roll: -0.9759, r_elbow: 0.7324, l_hip_yaw: 0.0394,
    l_hip_roll: 0.0468, l_hip_pitch: 0.3945, l_knee: 0.6859, l_ankle_pitch: 0.3654, l_ankle_roll: -0.0364, r_hip_yaw: 0.0349, r_hip_roll: -0.0139, r_hip_pitch: 0.4225, r_knee: 0.662, r_ankle_pitch: 0.3134,
    r_ankle_roll: 0.0245}
- beat: 9.375
  pose: {head_pan: -0.0067, head_tilt: -0.0157, l_shoulder_pitch: 0.044, l_shoulder_roll: 1.0343, l_elbow: 0.8151, r_shoulder_pitch: 0.0803, r_shoulder_roll: -0.9765, r_elbow: 0.7325, l_hip_yaw: 0.0389,
    l_hip_roll: 0.0461, l_hip_pitch: 0.3943, l_knee: 0.6855, l_ankle_pitch: 0.3652, l_ankle_roll: -0.0361, r_hip_yaw: 0.0344, r_hip_roll: -0.0146, r_hip_pitch: 0.4226, r_knee: 0.6624, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0247}
- beat: 9.5
  pose: {head_pan: -0.0067, head_tilt: -0.0152, l_shoulder_pitch: 0.0437, l_shoulder_roll: 1.0339, l_elbow: 0.8155, r_shoulder_pitch: 0.0799, r_shoulder_roll: -0.9768, r_elbow: 0.7331, l_hip_yaw: 0.0382,
    l_hip_roll: 0.0454, l_hip_pitch: 0.3944, l_knee: 0.685, l_ankle_pitch: 0.3648, l_ankle_roll: -0.0359, r_hip_yaw: 0.0337, r_hip_roll: -0.0153, r_hip_pitch: 0.4228, r_knee: 0.6628, r_ankle_pitch: 0.314,
    r_ankle_roll: 0.025}
- beat: 9.625
  pose: {head_pan: -0.0069, head_tilt: -0.0145, l_shoulder_pitch: 0.0422, l_shoulder_roll: 1.0341, l_elbow: 0.8156, r_shoulder_pitch: 0.0794, r_shoulder_roll: -0.9766, r_elbow: 0.7331, l_hip_yaw: 0.0372,
    l_hip_roll: 0.045, l_hip_pitch: 0.3948, l_knee: 0.6846, l_ankle_pitch: 0.3642, l_ankle_roll: -0.0357, r_hip_yaw: 0.0326, r_hip_roll: -0.0157, r_hip_pitch: 0.4232, r_knee: 0.663, r_ankle_pitch: 0.3141,
    r_ankle_roll: 0.0251}
- beat: 9.75
  pose: {head_pan: -0.0072, head_tilt: -0.0138, l_shoulder_pitch: 0.0408, l_shoulder_roll: 1.0343, l_elbow: 0.8153, r_shoulder_pitch: 0.0785, r_shoulder_roll: -0.9761, r_elbow: 0.7326, l_hip_yaw: 0.0359,
    l_hip_roll: 0.0447, l_hip_pitch: 0.3953, l_knee: 0.6842, l_ankle_pitch: 0.3637, l_ankle_roll: -0.0357, r_hip_yaw: 0.0313, r_hip_roll: -0.0159, r_hip_pitch: 0.4235, r_knee: 0.663, r_ankle_pitch: 0.3143,
    r_ankle_roll: 0.0252}
- beat: 9.875
  pose: {head_pan: -0.0076, head_tilt: -0.0134, l_shoulder_pitch: 0.0399, l_shoulder_roll: 1.0341, l_elbow: 0.8151, r_shoulder_pitch: 0.0774, r_shoulder_roll: -0.9754, r_elbow: 0.7322, l_hip_yaw: 0.0346,
    l_hip_roll: 0.0445, l_hip_pitch: 0.3958, l_knee: 0.6839, l_ankle_pitch: 0.3632, l_ankle_roll: -0.0356, r_hip_yaw: 0.03, r_hip_roll: -0.0161, r_hip_pitch: 0.4237, r_knee: 0.6631, r_ankle_pitch: 0.3145,
    r_ankle_roll: 0.0252}
- beat: 10
  pose: {head_pan: -0.0081, head_tilt: -0.0133, l_shoulder_pitch: 0.0393, l_shoulder_roll: 1.0337, l_elbow: 0.8152, r_shoulder_pitch: 0.0763, r_shoulder_roll: -0.9748, r_elbow: 0.732, l_hip_yaw: 0.0334,
    l_hip_roll: 0.0443, l_hip_pitch: 0.396, l_knee: 0.6837, l_ankle_pitch: 0.3629, l_ankle_roll: -0.0355, r_hip_yaw: 0.0289, r_hip_roll: -0.0163, r_hip_pitch: 0.4237, r_knee: 0.6633, r_ankle_pitch: 0.3147,
    r_ankle_roll: 0.0253}
- beat: 10.125
  pose: {head_pan: -0.0087, head_tilt: -0.0136, l_shoulder_pitch: 0.0384, l_shoulder_roll: 1.033, l_elbow: 0.8152, r_shoulder_pitch: 0.0751, r_shoulder_roll: -0.9741, r_elbow: 0.7322, l_hip_yaw: 0.0323,
    l_hip_roll: 0.0439, l_hip_pitch: 0.3961, l_knee: 0.6833, l_ankle_pitch: 0.3625, l_ankle_roll: -0.0354, r_hip_yaw: 0.0277, r_hip_roll: -0.0167, r_hip_pitch: 0.4237, r_knee: 0.6636, r_ankle_pitch: 0.315,
    r_ankle_roll: 0.0254}
- beat: 10.25
  pose: {head_pan: -0.0094, head_tilt: -0.0141, l_shoulder_pitch: 0.0371, l_shoulder_roll: 1.0321, l_elbow: 0.8146, r_shoulder_pitch: 0.0736, r_shoulder_roll: -0.9734, r_elbow: 0.7324, l_hip_yaw: 0.0308,
    l_hip_roll: 0.0433, l_hip_pitch: 0.3961, l_knee: 0.6828, l_ankle_pitch: 0.362, l_ankle_roll: -0.0351, r_hip_yaw: 0.0263, r_hip_roll: -0.0173, r_hip_pitch: 0.4238, r_knee: 0.664, r_ankle_pitch: 0.3155,
    r_ankle_roll: 0.0256}
- beat: 10.375
  pose: {head_pan: -0.01, head_tilt: -0.0151, l_shoulder_pitch: 0.0356, l_shoulder_roll: 1.0313, l_elbow: 0.8131, r_shoulder_pitch: 0.0717, r_shoulder_roll: -0.9724, r_elbow: 0.7328, l_hip_yaw: 0.0289,
    l_hip_roll: 0.0423, l_hip_pitch: 0.396, l_knee: 0.6821, l_ankle_pitch: 0.3614, l_ankle_roll: -0.0348, r_hip_yaw: 0.0244, r_hip_roll: -0.0182, r_hip_pitch: 0.4237, r_knee: 0.6647, r_ankle_pitch: 0.3163,
    r_ankle_roll: 0.0259}
- beat: 10.5
  pose: {head_pan: -0.0105, head_tilt: -0.0167, l_shoulder_pitch: 0.0346, l_shoulder_roll: 1.0296, l_elbow: 0.8136, r_shoulder_pitch: 0.0687, r_shoulder_roll: -0.969, r_elbow: 0.7345, l_hip_yaw: 0.0266,
    l_hip_roll: 0.0416, l_hip_pitch: 0.3957, l_knee: 0.6815, l_ankle_pitch: 0.3609, l_ankle_roll: -0.0346, r_hip_yaw: 0.0221, r_hip_roll: -0.019, r_hip_pitch: 0.4232, r_knee: 0.6655, r_ankle_pitch: 0.3173,
    r_ankle_roll: 0.0261}
- beat: 10.625
  pose: {head_pan: -0.0107, head_tilt: -0.0183, l_shoulder_pitch: 0.0337, l_shoulder_roll: 1.0202, l_elbow: 0.8197, r_shoulder_pitch: 0.0624, r_shoulder_roll: -0.9564, r_elbow: 0.7415, l_hip_yaw: 0.024,
    l_hip_roll: 0.0411, l_hip_pitch: 0.3948, l_knee: 0.6812, l_ankle_pitch: 0.3607, l_ankle_roll: -0.0345, r_hip_yaw: 0.0195, r_hip_roll: -0.0194, r_hip_pitch: 0.422, r_knee: 0.6664, r_ankle_pitch: 0.3185,
    r_ankle_roll: 0.0262}
- beat: 10.75
  pose: {head_pan: -0.0106, head_tilt: -0.0196, l_shoulder_pitch: 0.0313, l_shoulder_roll: 0.9982, l_elbow: 0.8279, r_shoulder_pitch: 0.0544, r_shoulder_roll: -0.9314, r_elbow: 0.7517, l_hip_yaw: 0.0213,
    l_hip_roll: 0.0402, l_hip_pitch: 0.3937, l_knee: 0.6807, l_ankle_pitch: 0.3604, l_ankle_roll: -0.0342, r_hip_yaw: 0.0169, r_hip_roll: -0.0203, r_hip_pitch: 0.4209, r_knee: 0.6675, r_ankle_pitch: 0.32,
    r_ankle_roll: 0.0265}
- beat: 10.875
  pose: {head_pan: -0.0106, head_tilt: -0.02, l_shoulder_pitch: 0.0275, l_shoulder_roll: 0.9676, l_elbow: 0.8322, r_shoulder_pitch: 0.0496, r_shoulder_roll: -0.8999, r_elbow: 0.7585, l_hip_yaw: 0.0193,
    l_hip_roll: 0.0389, l_hip_pitch: 0.3929, l_knee: 0.6798, l_ankle_pitch: 0.3599, l_ankle_roll: -0.0338, r_hip_yaw: 0.0149, r_hip_roll: -0.0216, r_hip_pitch: 0.4204, r_knee: 0.6687, r_ankle_pitch: 0.3213,
    r_ankle_roll: 0.0268}
- beat: 11
  pose: {head_pan: -0.0108, head_tilt: -0.0199, l_shoulder_pitch: 0.0222, l_shoulder_roll: 0.9342, l_elbow: 0.8323, r_shoulder_pitch: 0.0481, r_shoulder_roll: -0.867, r_elbow: 0.7616, l_hip_yaw: 0.0183,
    l_hip_roll: 0.0377, l_hip_pitch: 0.3925, l_knee: 0.6789, l_ankle_pitch: 0.3595, l_ankle_roll: -0.0334, r_hip_yaw: 0.0138, r_hip_roll: -0.0228, r_hip_pitch: 0.4206, r_knee: 0.6695, r_ankle_pitch: 0.322,
    r_ankle_roll: 0.0272}
- beat: 11.125
  pose: {head_pan: -0.0116, head_tilt: -0.0193, l_shoulder_pitch: 0.0132, l_shoulder_roll: 0.8918, l_elbow: 0.8289, r_shoulder_pitch: 0.0491, r_shoulder_roll: -0.8267, r_elbow: 0.7632, l_hip_yaw: 0.0182,
    l_hip_roll: 0.0366, l_hip_pitch: 0.3925, l_knee: 0.678, l_ankle_pitch: 0.359, l_ankle_roll: -0.0331, r_hip_yaw: 0.0137, r_hip_roll: -0.0239, r_hip_pitch: 0.4213, r_knee: 0.6701, r_ankle_pitch: 0.3223,
    r_ankle_roll: 0.0276}
- beat: 11.25
  pose: {head_pan: -0.0133, head_tilt: -0.0183, l_shoulder_pitch: -0.0031, l_shoulder_roll: 0.8306, l_elbow: 0.8224, r_shoulder_pitch: 0.0508, r_shoulder_roll: -0.7702, r_elbow: 0.7659, l_hip_yaw: 0.0195,
    l_hip_roll: 0.0354, l_hip_pitch: 0.3929, l_knee: 0.677, l_ankle_pitch: 0.3587, l_ankle_roll: -0.0327, r_hip_yaw: 0.015, r_hip_roll: -0.0251, r_hip_pitch: 0.4228, r_knee: 0.6704, r_ankle_pitch: 0.3222,
    r_ankle_roll: 0.0279}
- beat: 11.375
  pose: {head_pan: -0.0168, head_tilt: -0.0166, l_shoulder_pitch: -0.0296, l_shoulder_roll: 0.7416, l_elbow: 0.8125, r_shoulder_pitch: 0.0485, r_shoulder_roll: -0.6917, r_elbow: 0.7715, l_hip_yaw: 0.0226,
    l_hip_roll: 0.0342, l_hip_pitch: 0.3939, l_knee: 0.6758, l_ankle_pitch: 0.3586, l_ankle_roll: -0.0323, r_hip_yaw: 0.018, r_hip_roll: -0.0263, r_hip_pitch: 0.4253, r_knee: 0.6701, r_ankle_pitch: 0.3214,
    r_ankle_roll: 0.0284}
- beat: 11.5
  pose: {head_pan: -0.0218, head_tilt: -0.0149, l_shoulder_pitch: -0.0594, l_shoulder_roll: 0.6337, l_elbow: 0.8005, r_shoulder_pitch: 0.039, r_shoulder_roll: -0.5986, r_elbow: 0.774, l_hip_yaw: 0.0265,
    l_hip_roll: 0.0332, l_hip_pitch: 0.3957, l_knee: 0.6746, l_ankle_pitch: 0.3586, l_ankle_roll: -0.0319, r_hip_yaw: 0.0217, r_hip_roll: -0.0273, r_hip_pitch: 0.4287, r_knee: 0.6691, r_ankle_pitch: 0.3201,
    r_ankle_roll: 0.0288}
- beat: 11.625
  pose: {head_pan: -0.0268, head_tilt: -0.0138, l_shoulder_pitch: -0.0768, l_shoulder_roll: 0.5298, l_elbow: 0.7859, r_shoulder_pitch: 0.0275, r_shoulder_roll: -0.5072, r_elbow: 0.7644, l_hip_yaw: 0.0292,
    l_hip_roll: 0.0332, l_hip_pitch: 0.3987, l_knee: 0.6739, l_ankle_pitch: 0.3583, l_ankle_roll: -0.0317, r_hip_yaw: 0.0242, r_hip_roll: -0.0273, r_hip_pitch: 0.4321, r_knee: 0.6674, r_ankle_pitch: 0.3184,
    r_ankle_roll: 0.029}
- beat: 11.75
  pose: {head_pan: -0.03, head_tilt: -0.0131, l_shoulder_pitch: -0.0765, l_shoulder_roll: 0.4458, l_elbow: 0.7681, r_shoulder_pitch: 0.0188, r_shoulder_roll: -0.4341, r_elbow: 0.7459, l_hip_yaw: 0.0295,
    l_hip_roll: 0.0341, l_hip_pitch: 0.4029, l_knee: 0.6736, l_ankle_pitch: 0.3573, l_ankle_roll: -0.0319, r_hip_yaw: 0.0243, r_hip_roll: -0.0264, r_hip_pitch: 0.4353, r_knee: 0.6651, r_ankle_pitch: 0.3164,
    r_ankle_roll: 0.0288}
- beat: 11.875
  pose: {head_pan: -0.0315, head_tilt: -0.0123, l_shoulder_pitch: -0.0656, l_shoulder_roll: 0.3862, l_elbow: 0.7488, r_shoulder_pitch: 0.0134, r_shoulder_roll: -0.3844, r_elbow: 0.7258, l_hip_yaw: 0.0275,
    l_hip_roll: 0.0349, l_hip_pitch: 0.4072, l_knee: 0.6733, l_ankle_pitch: 0.3557, l_ankle_roll: -0.0319, r_hip_yaw: 0.0221, r_hip_roll: -0.0255, r_hip_pitch: 0.4381, r_knee: 0.6633, r_ankle_pitch: 0.3148,
    r_ankle_roll: 0.0287}
- beat: 12
  pose: {head_pan: -0.032, head_tilt: -0.0114, l_shoulder_pitch: -0.0514, l_shoulder_roll: 0.3436, l_elbow: 0.7304, r_shoulder_pitch: 0.0103, r_shoulder_roll: -0.3498, r_elbow: 0.7068, l_hip_yaw: 0.0246,
    l_hip_roll: 0.0352, l_hip_pitch: 0.411, l_knee: 0.6727, l_ankle_pitch: 0.3538, l_ankle_roll: -0.0318, r_hip_yaw: 0.019, r_hip_roll: -0.0252, r_hip_pitch: 0.4405, r_knee: 0.6621, r_ankle_pitch: 0.3137,
    r_ankle_roll: 0.0288}
- beat: 12.125
  pose: {head_pan: -0.0321, head_tilt: -0.0101, l_shoulder_pitch: -0.0334, l_shoulder_roll: 0.3094, l_elbow: 0.7112, r_shoulder_pitch: 0.009, r_shoulder_roll: -0.3225, r_elbow: 0.6863, l_hip_yaw: 0.0208,
    l_hip_roll: 0.0349, l_hip_pitch: 0.4147, l_knee: 0.6716, l_ankle_pitch: 0.3514, l_ankle_roll: -0.0316, r_hip_yaw: 0.0151, r_hip_roll: -0.0254, r_hip_pitch: 0.443, r_knee: 0.6614, r_ankle_pitch: 0.3128,
    r_ankle_roll: 0.029}
- beat: 12.25
  pose: {head_pan: -0.0326, head_tilt: -0.0081, l_shoulder_pitch: -0.009, l_shoulder_roll: 0.2793, l_elbow: 0.6913, r_shoulder_pitch: 0.0099, r_shoulder_roll: -0.2992, r_elbow: 0.661, l_hip_yaw: 0.0161,
    l_hip_roll: 0.0338, l_hip_pitch: 0.4192, l_knee: 0.6697, l_ankle_pitch: 0.3479, l_ankle_roll: -0.031, r_hip_yaw: 0.0102, r_hip_roll: -0.0265, r_hip_pitch: 0.4466, r_knee: 0.661, r_ankle_pitch: 0.3118,
    r_ankle_roll: 0.0295}
- beat: 12.375
  pose: {head_pan: -0.0341, head_tilt: -0.0048, l_shoulder_pitch: 0.0226, l_shoulder_roll: 0.2605, l_elbow: 0.6785, r_shoulder_pitch: 0.0139, r_shoulder_roll: -0.2855, r_elbow: 0.6334, l_hip_yaw: 0.0112,
    l_hip_roll: 0.0309, l_hip_pitch: 0.425, l_knee: 0.6663, l_ankle_pitch: 0.3427, l_ankle_roll: -0.0299, r_hip_yaw: 0.0051, r_hip_roll: -0.0293, r_hip_pitch: 0.4526, r_knee: 0.6613, r_ankle_pitch: 0.3102,
    r_ankle_roll: 0.0306}
- beat: 12.5
  pose: {head_pan: -0.0361, head_tilt: 0.0005, l_shoulder_pitch: 0.0564, l_shoulder_roll: 0.258, l_elbow: 0.6824, r_shoulder_pitch: 0.0189, r_shoulder_roll: -0.2836, r_elbow: 0.6131, l_hip_yaw: 0.0073,
    l_hip_roll: 0.0252, l_hip_pitch: 0.4319, l_knee: 0.6606, l_ankle_pitch: 0.3357, l_ankle_roll: -0.028, r_hip_yaw: 0.0009, r_hip_roll: -0.0349, r_hip_pitch: 0.4619, r_knee: 0.6628, r_ankle_pitch: 0.3079,
    r_ankle_roll: 0.0325}
- beat: 12.625
  pose: {head_pan: -0.0379, head_tilt: 0.0071, l_shoulder_pitch: 0.079, l_shoulder_roll: 0.2613, l_elbow: 0.697, r_shoulder_pitch: 0.0209, r_shoulder_roll: -0.2891, r_elbow: 0.6117, l_hip_yaw: 0.0067, l_hip_roll: 0.0155,
    l_hip_pitch: 0.4366, l_knee: 0.6528, l_ankle_pitch: 0.3285, l_ankle_roll: -0.0248, r_hip_yaw: -0.0001, r_hip_roll: -0.0446, r_hip_pitch: 0.4726, r_knee: 0.6666, r_ankle_pitch: 0.3064, r_ankle_roll: 0.0357}
- beat: 12.75
  pose: {head_pan: -0.0391, head_tilt: 0.0121, l_shoulder_pitch: 0.0821, l_shoulder_roll: 0.264, l_elbow: 0.7081, r_shoulder_pitch: 0.0207, r_shoulder_roll: -0.2965, r_elbow: 0.6246, l_hip_yaw: 0.0109,
    l_hip_roll: 0.0036, l_hip_pitch: 0.436, l_knee: 0.6453, l_ankle_pitch: 0.3243, l_ankle_roll: -0.0208, r_hip_yaw: 0.0039, r_hip_roll: -0.0566, r_hip_pitch: 0.4807, r_knee: 0.6725, r_ankle_pitch: 0.3069,
    r_ankle_roll: 0.0398}
- beat: 12.875
  pose: {head_pan: -0.0399, head_tilt: 0.0143, l_shoulder_pitch: 0.071, l_shoulder_roll: 0.269, l_elbow: 0.7104, r_shoulder_pitch: 0.0218, r_shoulder_roll: -0.3016, r_elbow: 0.638, l_hip_yaw: 0.0185, l_hip_roll: -0.0071,
    l_hip_pitch: 0.4305, l_knee: 0.6399, l_ankle_pitch: 0.3236, l_ankle_roll: -0.0174, r_hip_yaw: 0.0115, r_hip_roll: -0.0675, r_hip_pitch: 0.4844, r_knee: 0.6789, r_ankle_pitch: 0.309, r_ankle_roll: 0.0434}
- beat: 13
  pose: {head_pan: -0.0406, head_tilt: 0.0148, l_shoulder_pitch: 0.0544, l_shoulder_roll: 0.2747, l_elbow: 0.7063, r_shoulder_pitch: 0.025, r_shoulder_roll: -0.3052, r_elbow: 0.6481, l_hip_yaw: 0.0276,
    l_hip_roll: -0.0168, l_hip_pitch: 0.4228, l_knee: 0.6359, l_ankle_pitch: 0.3249, l_ankle_roll: -0.0144, r_hip_yaw: 0.0208, r_hip_roll: -0.0774, r_hip_pitch: 0.4856, r_knee: 0.6854, r_ankle_pitch: 0.312,
    r_ankle_roll: 0.0466}
- beat: 13.125
  pose: {head_pan: -0.0414, head_tilt: 0.0146, l_shoulder_pitch: 0.0322, l_shoulder_roll: 0.2798, l_elbow: 0.6947, r_shoulder_pitch: 0.0314, r_shoulder_roll: -0.3098, r_elbow: 0.657, l_hip_yaw: 0.04, l_hip_roll: -0.0277,
    l_hip_pitch: 0.4118, l_knee: 0.6319, l_ankle_pitch: 0.3278, l_ankle_roll: -0.011, r_hip_yaw: 0.0334, r_hip_roll: -0.0887, r_hip_pitch: 0.4854, r_knee: 0.6934, r_ankle_pitch: 0.316, r_ankle_roll: 0.0503}
- beat: 13.25
  pose: {head_pan: -0.0424, head_tilt: 0.0143, l_shoulder_pitch: 0.0029, l_shoulder_roll: 0.2836, l_elbow: 0.6699, r_shoulder_pitch: 0.0431, r_shoulder_roll: -0.3179, r_elbow: 0.6679, l_hip_yaw: 0.0587,
    l_hip_roll: -0.0423, l_hip_pitch: 0.3961, l_knee: 0.6272, l_ankle_pitch: 0.3324, l_ankle_roll: -0.0065, r_hip_yaw: 0.0524, r_hip_roll: -0.1041, r_hip_pitch: 0.4846, r_knee: 0.7043, r_ankle_pitch: 0.3215,
    r_ankle_roll: 0.0555}
- beat: 13.375
  pose: {head_pan: -0.0439, head_tilt: 0.0135, l_shoulder_pitch: -0.0265, l_shoulder_roll: 0.2885, l_elbow: 0.6293, r_shoulder_pitch: 0.059, r_shoulder_roll: -0.3282, r_elbow: 0.6833, l_hip_yaw: 0.0827,
    l_hip_roll: -0.0576, l_hip_pitch: 0.3789, l_knee: 0.6225, l_ankle_pitch: 0.3383, l_ankle_roll: -0.0019, r_hip_yaw: 0.0767, r_hip_roll: -0.1203, r_hip_pitch: 0.4845, r_knee: 0.7156, r_ankle_pitch: 0.3264,
    r_ankle_roll: 0.0611}
- beat: 13.5
  pose: {head_pan: -0.0461, head_tilt: 0.0114, l_shoulder_pitch: -0.0422, l_shoulder_roll: 0.3002, l_elbow: 0.5995, r_shoulder_pitch: 0.0659, r_shoulder_roll: -0.3327, r_elbow: 0.7036, l_hip_yaw: 0.1003,
    l_hip_roll: -0.0647, l_hip_pitch: 0.3708, l_knee: 0.6204, l_ankle_pitch: 0.3419, l_ankle_roll: -0.0001, r_hip_yaw: 0.0944, r_hip_roll: -0.1281, r_hip_pitch: 0.4862, r_knee: 0.7204, r_ankle_pitch: 0.327,
    r_ankle_roll: 0.0636}
- beat: 13.625
  pose: {head_pan: -0.0475, head_tilt: 0.0091, l_shoulder_pitch: -0.0335, l_shoulder_roll: 0.3107, l_elbow: 0.6108, r_shoulder_pitch: 0.0506, r_shoulder_roll: -0.3319, r_elbow: 0.7208, l_hip_yaw: 0.0973,
    l_hip_roll: -0.0613, l_hip_pitch: 0.3767, l_knee: 0.621, l_ankle_pitch: 0.3399, l_ankle_roll: -0.0014, r_hip_yaw: 0.0912, r_hip_roll: -0.1246, r_hip_pitch: 0.489, r_knee: 0.7168, r_ankle_pitch: 0.3241,
    r_ankle_roll: 0.0622}
- beat: 13.75
  pose: {head_pan: -0.0482, head_tilt: 0.0065, l_shoulder_pitch: -0.0059, l_shoulder_roll: 0.3095, l_elbow: 0.645, r_shoulder_pitch: 0.0232, r_shoulder_roll: -0.3299, r_elbow: 0.7209, l_hip_yaw: 0.08, l_hip_roll: -0.0523,
    l_hip_pitch: 0.3888, l_knee: 0.6234, l_ankle_pitch: 0.3353, l_ankle_roll: -0.004, r_hip_yaw: 0.0737, r_hip_roll: -0.1147, r_hip_pitch: 0.4899, r_knee: 0.7096, r_ankle_pitch: 0.321, r_ankle_roll: 0.0588}
- beat: 13.875
  pose: {head_pan: -0.0485, head_tilt: 0.0031, l_shoulder_pitch: 0.0223, l_shoulder_roll: 0.2993, l_elbow: 0.6815, r_shoulder_pitch: -0.0013, r_shoulder_roll: -0.3256, r_elbow: 0.7058, l_hip_yaw: 0.0627,
    l_hip_roll: -0.0424, l_hip_pitch: 0.398, l_knee: 0.627, l_ankle_pitch: 0.3323, l_ankle_roll: -0.0067, r_hip_yaw: 0.0562, r_hip_roll: -0.1041, r_hip_pitch: 0.4875, r_knee: 0.703, r_ankle_pitch: 0.3193,
    r_ankle_roll: 0.0553}
- beat: 14
  pose: {head_pan: -0.0483, head_tilt: -0.0006, l_shoulder_pitch: 0.0448, l_shoulder_roll: 0.2869, l_elbow: 0.7137, r_shoulder_pitch: -0.0207, r_shoulder_roll: -0.3196, r_elbow: 0.686, l_hip_yaw: 0.0491,
    l_hip_roll: -0.0338, l_hip_pitch: 0.4033, l_knee: 0.6307, l_ankle_pitch: 0.3313, l_ankle_roll: -0.0091, r_hip_yaw: 0.0427, r_hip_roll: -0.095, r_hip_pitch: 0.4833, r_knee: 0.6981, r_ankle_pitch: 0.3191,
    r_ankle_roll: 0.0525}
- beat: 14.125
  pose: {head_pan: -0.0479, head_tilt: -0.0045, l_shoulder_pitch: 0.0647, l_shoulder_roll: 0.2726, l_elbow: 0.745, r_shoulder_pitch: -0.0383, r_shoulder_roll: -0.3118, r_elbow: 0.6632, l_hip_yaw: 0.0377,
    l_hip_roll: -0.0257, l_hip_pitch: 0.4053, l_knee: 0.635, l_ankle_pitch: 0.3319, l_ankle_roll: -0.0114, r_hip_yaw: 0.0315, r_hip_roll: -0.0866, r_hip_pitch: 0.4769, r_knee: 0.6943, r_ankle_pitch: 0.32,
    r_ankle_roll: 0.0498}
- beat: 14.25
  pose: {head_pan: -0.0473, head_tilt: -0.0079, l_shoulder_pitch: 0.0858, l_shoulder_roll: 0.2565, l_elbow: 0.775, r_shoulder_pitch: -0.0561, r_shoulder_roll: -0.3017, r_elbow: 0.6387, l_hip_yaw: 0.0282,
    l_hip_roll: -0.017, l_hip_pitch: 0.4041, l_knee: 0.6406, l_ankle_pitch: 0.3347, l_ankle_roll: -0.0139, r_hip_yaw: 0.0222, r_hip_roll: -0.0778, r_hip_pitch: 0.4675, r_knee: 0.6912, r_ankle_pitch: 0.3221,
    r_ankle_roll: 0.0471}
- beat: 14.375
  pose: {head_pan: -0.047, head_tilt: -0.0077, l_shoulder_pitch: 0.1106, l_shoulder_roll: 0.2455, l_elbow: 0.7864, r_shoulder_pitch: -0.0706, r_shoulder_roll: -0.2908, r_elbow: 0.621, l_hip_yaw: 0.0232,
    l_hip_roll: -0.0077, l_hip_pitch: 0.4001, l_knee: 0.6476, l_ankle_pitch: 0.3397, l_ankle_roll: -0.0169, r_hip_yaw: 0.0176, r_hip_roll: -0.0682, r_hip_pitch: 0.4563, r_knee: 0.688, r_ankle_pitch: 0.3241,
    r_ankle_roll: 0.044}
- beat: 14.5
  pose: {head_pan: -0.0476, head_tilt: -0.0031, l_shoulder_pitch: 0.1389, l_shoulder_roll: 0.2509, l_elbow: 0.7592, r_shoulder_pitch: -0.0739, r_shoulder_roll: -0.2834, r_elbow: 0.6198, l_hip_yaw: 0.0245,
    l_hip_roll: 0.0003, l_hip_pitch: 0.3963, l_knee: 0.6536, l_ankle_pitch: 0.3446, l_ankle_roll: -0.0197, r_hip_yaw: 0.0192, r_hip_roll: -0.0602, r_hip_pitch: 0.4481, r_knee: 0.6851, r_ankle_pitch: 0.3244,
    r_ankle_roll: 0.041}
- beat: 14.625
  pose: {head_pan: -0.049, head_tilt: 0.0008, l_shoulder_pitch: 0.1581, l_shoulder_roll: 0.2717, l_elbow: 0.7064, r_shoulder_pitch: -0.0606, r_shoulder_roll: -0.285, r_elbow: 0.6296, l_hip_yaw: 0.0296,
    l_hip_roll: 0.0034, l_hip_pitch: 0.396, l_knee: 0.6556, l_ankle_pitch: 0.3462, l_ankle_roll: -0.0212, r_hip_yaw: 0.0243, r_hip_roll: -0.0572, r_hip_pitch: 0.4477, r_knee: 0.6834, r_ankle_pitch: 0.3224,
    r_ankle_roll: 0.0396}
- beat: 14.75
  pose: {head_pan: -0.0504, head_tilt: 0.0016, l_shoulder_pitch: 0.1543, l_shoulder_roll: 0.2934, l_elbow: 0.6512, r_shoulder_pitch: -0.0362, r_shoulder_roll: -0.2914, r_elbow: 0.6364, l_hip_yaw: 0.0371,
    l_hip_roll: 0.0034, l_hip_pitch: 0.3977, l_knee: 0.6552, l_ankle_pitch: 0.346, l_ankle_roll: -0.0216, r_hip_yaw: 0.0317, r_hip_roll: -0.0573, r_hip_pitch: 0.4517, r_knee: 0.6822, r_ankle_pitch: 0.3193,
    r_ankle_roll: 0.0392}
- beat: 14.875
  pose: {head_pan: -0.051, head_tilt: 0.0008, l_shoulder_pitch: 0.13, l_shoulder_roll: 0.3065, l_elbow: 0.6052, r_shoulder_pitch: -0.0141, r_shoulder_roll: -0.2978, r_elbow: 0.643, l_hip_yaw: 0.0463, l_hip_roll: 0.0018,
    l_hip_pitch: 0.3973, l_knee: 0.6544, l_ankle_pitch: 0.347, l_ankle_roll: -0.0214, r_hip_yaw: 0.0408, r_hip_roll: -0.059, r_hip_pitch: 0.4549, r_knee: 0.6821, r_ankle_pitch: 0.3173, r_ankle_roll: 0.0396}
- beat: 15
  pose: {head_pan: -0.0508, head_tilt: -0.0001, l_shoulder_pitch: 0.0974, l_shoulder_roll: 0.3123, l_elbow: 0.5706, r_shoulder_pitch: 0.0032, r_shoulder_roll: -0.304, r_elbow: 0.6523, l_hip_yaw: 0.056,
    l_hip_roll: -0.0014, l_hip_pitch: 0.3949, l_knee: 0.6529, l_ankle_pitch: 0.3484, l_ankle_roll: -0.0205, r_hip_yaw: 0.0505, r_hip_roll: -0.0624, r_hip_pitch: 0.4574, r_knee: 0.6834, r_ankle_pitch: 0.3165,
    r_ankle_roll: 0.0407}
- beat: 15.125
  pose: {head_pan: -0.0499, head_tilt: -0.0009, l_shoulder_pitch: 0.0543, l_shoulder_roll: 0.3118, l_elbow: 0.5433, r_shoulder_pitch: 0.0192, r_shoulder_roll: -0.3117, r_elbow: 0.6667, l_hip_yaw: 0.0678,
    l_hip_roll: -0.0076, l_hip_pitch: 0.3907, l_knee: 0.6501, l_ankle_pitch: 0.35, l_ankle_roll: -0.0186, r_hip_yaw: 0.0622, r_hip_roll: -0.0689, r_hip_pitch: 0.4605, r_knee: 0.6863, r_ankle_pitch: 0.3166,
    r_ankle_roll: 0.043}
- beat: 15.25
  pose: {head_pan: -0.0482, head_tilt: -0.0014, l_shoulder_pitch: -0.0054, l_shoulder_roll: 0.303, l_elbow: 0.5228, r_shoulder_pitch: 0.0368, r_shoulder_roll: -0.3218, r_elbow: 0.6905, l_hip_yaw: 0.0836,
    l_hip_roll: -0.0181, l_hip_pitch: 0.3856, l_knee: 0.645, l_ankle_pitch: 0.3512, l_ankle_roll: -0.0152, r_hip_yaw: 0.0779, r_hip_roll: -0.0801, r_hip_pitch: 0.4664, r_knee: 0.6911, r_ankle_pitch: 0.3168,
    r_ankle_roll: 0.047}
- beat: 15.375
  pose: {head_pan: -0.0464, head_tilt: -0.002, l_shoulder_pitch: -0.0726, l_shoulder_roll: 0.2857, l_elbow: 0.5119, r_shoulder_pitch: 0.0543, r_shoulder_roll: -0.3299, r_elbow: 0.723, l_hip_yaw: 0.1007,
    l_hip_roll: -0.0301, l_hip_pitch: 0.3833, l_knee: 0.6388, l_ankle_pitch: 0.351, l_ankle_roll: -0.0112, r_hip_yaw: 0.0946, r_hip_roll: -0.0927, r_hip_pitch: 0.4757, r_knee: 0.6953, r_ankle_pitch: 0.3154,
    r_ankle_roll: 0.0517}
- beat: 15.5
  pose: {head_pan: -0.0459, head_tilt: -0.0028, l_shoulder_pitch: -0.1157, l_shoulder_roll: 0.2695, l_elbow: 0.511, r_shoulder_pitch: 0.0625, r_shoulder_roll: -0.3289, r_elbow: 0.7512, l_hip_yaw: 0.1085,
    l_hip_roll: -0.0355, l_hip_pitch: 0.3859, l_knee: 0.6354, l_ankle_pitch: 0.3496, l_ankle_roll: -0.0094, r_hip_yaw: 0.1021, r_hip_roll: -0.0984, r_hip_pitch: 0.4832, r_knee: 0.6955, r_ankle_pitch: 0.3129,
    r_ankle_roll: 0.0538}
- beat: 15.625
  pose: {head_pan: -0.0449, head_tilt: -0.0007, l_shoulder_pitch: -0.1059, l_shoulder_roll: 0.264, l_elbow: 0.5165, r_shoulder_pitch: 0.0534, r_shoulder_roll: -0.3248, r_elbow: 0.7612, l_hip_yaw: 0.0963,
    l_hip_roll: -0.034, l_hip_pitch: 0.3893, l_knee: 0.6351, l_ankle_pitch: 0.3468, l_ankle_roll: -0.0096, r_hip_yaw: 0.09, r_hip_roll: -0.0965, r_hip_pitch: 0.4823, r_knee: 0.6952, r_ankle_pitch: 0.3143,
    r_ankle_roll: 0.0532}
- beat: 15.75
  pose: {head_pan: -0.0414, head_tilt: 0.0045, l_shoulder_pitch: -0.0546, l_shoulder_roll: 0.2642, l_elbow: 0.527, r_shoulder_pitch: 0.0356, r_shoulder_roll: -0.3238, r_elbow: 0.7488, l_hip_yaw: 0.0694,
    l_hip_roll: -0.0297, l_hip_pitch: 0.3933, l_knee: 0.6359, l_ankle_pitch: 0.342, l_ankle_roll: -0.0106, r_hip_yaw: 0.0632, r_hip_roll: -0.0914, r_hip_pitch: 0.4764, r_knee: 0.6956, r_ankle_pitch: 0.319,
    r_ankle_roll: 0.0514}
- beat: 15.875
  pose: {head_pan: -0.0375, head_tilt: 0.0092, l_shoulder_pitch: -0.0028, l_shoulder_roll: 0.2644, l_elbow: 0.5442, r_shoulder_pitch: 0.0215, r_shoulder_roll: -0.3228, r_elbow: 0.7261, l_hip_yaw: 0.0442,
    l_hip_roll: -0.0252, l_hip_pitch: 0.3978, l_knee: 0.6368, l_ankle_pitch: 0.3373, l_ankle_roll: -0.0117, r_hip_yaw: 0.0381, r_hip_roll: -0.0864, r_hip_pitch: 0.4713, r_knee: 0.6954, r_ankle_pitch: 0.3228,
    r_ankle_roll: 0.0498}
- beat: 16
  pose: {head_pan: -0.0344, head_tilt: 0.0123, l_shoulder_pitch: 0.0329, l_shoulder_roll: 0.2643, l_elbow: 0.5603, r_shoulder_pitch: 0.0129, r_shoulder_roll: -0.3215, r_elbow: 0.7072, l_hip_yaw: 0.0271,
    l_hip_roll: -0.0218, l_hip_pitch: 0.4014, l_knee: 0.6375, l_ankle_pitch: 0.334, l_ankle_roll: -0.0125, r_hip_yaw: 0.0211, r_hip_roll: -0.0827, r_hip_pitch: 0.468, r_knee: 0.695, r_ankle_pitch: 0.3251,
    r_ankle_roll: 0.0486}
