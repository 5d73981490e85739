# retargeted by dance import-bvh from test3.bvh
name: bvhtools_test3_bars_033_036
beats: 16
tempo_bpm: 144.0
description: retargeted from test3.bvh, bars 33-36
tags: [mocap, imported]
mirrorable: true
keyframes:
- beat: 0
  pose: {head_pan: 0.0012, head_tilt: -0.159, l_shoulder_pitch: 0.0251, l_shoulder_roll: 0.1392, l_elbow: 0.2829, r_shoulder_pitch: -0.0455, r_shoulder_roll: -0.1687, r_elbow: 0.3714, l_hip_yaw: -0.0101,
    l_hip_roll: -0.0503, l_hip_pitch: 0.1881, l_knee: 0.6905, l_ankle_pitch: 0.4602, l_ankle_roll: 0.0421, r_hip_yaw: -0.0132, r_hip_roll: 0.0238, r_hip_pitch: 0.3063, r_knee: 0.7412, r_ankle_pitch: 0.3926,
    r_ankle_roll: -0.0321}
- beat: 0.125
  pose: {head_pan: 0.0014, head_tilt: -0.16, l_shoulder_pitch: 0.0095, l_shoulder_roll: 0.132, l_elbow: 0.2914, r_shoulder_pitch: -0.0493, r_shoulder_roll: -0.1695, r_elbow: 0.3715, l_hip_yaw: -0.0174,
    l_hip_roll: -0.0548, l_hip_pitch: 0.1838, l_knee: 0.6892, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0438, r_hip_yaw: -0.0208, r_hip_roll: 0.0194, r_hip_pitch: 0.3018, r_knee: 0.7449, r_ankle_pitch: 0.3978,
    r_ankle_roll: -0.0304}
- beat: 0.25
  pose: {head_pan: 0.0022, head_tilt: -0.1604, l_shoulder_pitch: -0.0054, l_shoulder_roll: 0.127, l_elbow: 0.2959, r_shoulder_pitch: -0.0505, r_shoulder_roll: -0.169, r_elbow: 0.365, l_hip_yaw: -0.023,
    l_hip_roll: -0.0588, l_hip_pitch: 0.1797, l_knee: 0.6879, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0452, r_hip_yaw: -0.0266, r_hip_roll: 0.0152, r_hip_pitch: 0.2979, r_knee: 0.7485, r_ankle_pitch: 0.4026,
    r_ankle_roll: -0.0289}
- beat: 0.375
  pose: {head_pan: 0.0035, head_tilt: -0.1613, l_shoulder_pitch: -0.0166, l_shoulder_roll: 0.1254, l_elbow: 0.2976, r_shoulder_pitch: -0.0475, r_shoulder_roll: -0.1678, r_elbow: 0.3514, l_hip_yaw: -0.0271,
    l_hip_roll: -0.0624, l_hip_pitch: 0.1761, l_knee: 0.6866, l_ankle_pitch: 0.4601, l_ankle_roll: 0.0464, r_hip_yaw: -0.0308, r_hip_roll: 0.0116, r_hip_pitch: 0.295, r_knee: 0.7518, r_ankle_pitch: 0.4064,
    r_ankle_roll: -0.0277}
- beat: 0.5
  pose: {head_pan: 0.0052, head_tilt: -0.1627, l_shoulder_pitch: -0.0249, l_shoulder_roll: 0.1275, l_elbow: 0.2999, r_shoulder_pitch: -0.0419, r_shoulder_roll: -0.1668, r_elbow: 0.3344, l_hip_yaw: -0.0301,
    l_hip_roll: -0.0656, l_hip_pitch: 0.1731, l_knee: 0.6854, l_ankle_pitch: 0.4599, l_ankle_roll: 0.0474, r_hip_yaw: -0.0339, r_hip_roll: 0.0083, r_hip_pitch: 0.2929, r_knee: 0.7547, r_ankle_pitch: 0.4095,
    r_ankle_roll: -0.0267}
- beat: 0.625
  pose: {head_pan: 0.007, head_tilt: -0.1639, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.1321, l_elbow: 0.3045, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1657, r_elbow: 0.3195, l_hip_yaw: -0.0324,
    l_hip_roll: -0.068, l_hip_pitch: 0.1709, l_knee: 0.6844, l_ankle_pitch: 0.4598, l_ankle_roll: 0.048, r_hip_yaw: -0.0364, r_hip_roll: 0.006, r_hip_pitch: 0.2913, r_knee: 0.7568, r_ankle_pitch: 0.4119,
    r_ankle_roll: -0.026}
- beat: 0.75
  pose: {head_pan: 0.0085, head_tilt: -0.1636, l_shoulder_pitch: -0.0384, l_shoulder_roll: 0.136, l_elbow: 0.3082, r_shoulder_pitch: -0.0333, r_shoulder_roll: -0.1638, r_elbow: 0.3089, l_hip_yaw: -0.034,
    l_hip_roll: -0.0696, l_hip_pitch: 0.1697, l_knee: 0.6837, l_ankle_pitch: 0.4596, l_ankle_roll: 0.0484, r_hip_yaw: -0.038, r_hip_roll: 0.0043, r_hip_pitch: 0.2905, r_knee: 0.7582, r_ankle_pitch: 0.4134,
    r_ankle_roll: -0.0256}
- beat: 0.875
  pose: {head_pan: 0.0097, head_tilt: -0.1621, l_shoulder_pitch: -0.0422, l_shoulder_roll: 0.1377, l_elbow: 0.3094, r_shoulder_pitch: -0.0297, r_shoulder_roll: -0.162, r_elbow: 0.3021, l_hip_yaw: -0.035,
    l_hip_roll: -0.0709, l_hip_pitch: 0.1697, l_knee: 0.6829, l_ankle_pitch: 0.4589, l_ankle_roll: 0.0488, r_hip_yaw: -0.039, r_hip_roll: 0.0029, r_hip_pitch: 0.2909, r_knee: 0.7592, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.0252}
- beat: 1
  pose: {head_pan: 0.0105, head_tilt: -0.1601, l_shoulder_pitch: -0.0432, l_shoulder_roll: 0.1382, l_elbow: 0.3104, r_shoulder_pitch: -0.0258, r_shoulder_roll: -0.1614, r_elbow: 0.2988, l_hip_yaw: -0.0358,
    l_hip_roll: -0.0723, l_hip_pitch: 0.1707, l_knee: 0.6818, l_ankle_pitch: 0.4578, l_ankle_roll: 0.0492, r_hip_yaw: -0.0398, r_hip_roll: 0.0016, r_hip_pitch: 0.2925, r_knee: 0.7597, r_ankle_pitch: 0.4141,
    r_ankle_roll: -0.0248}
- beat: 1.125
  pose: {head_pan: 0.011, head_tilt: -0.1584, l_shoulder_pitch: -0.0416, l_shoulder_roll: 0.1392, l_elbow: 0.3155, r_shoulder_pitch: -0.0222, r_shoulder_roll: -0.1617, r_elbow: 0.2981, l_hip_yaw: -0.0365,
    l_hip_roll: -0.0729, l_hip_pitch: 0.1726, l_knee: 0.6811, l_ankle_pitch: 0.4565, l_ankle_roll: 0.0493, r_hip_yaw: -0.0404, r_hip_roll: 0.0009, r_hip_pitch: 0.2944, r_knee: 0.7596, r_ankle_pitch: 0.4133,
    r_ankle_roll: -0.0246}
- beat: 1.25
  pose: {head_pan: 0.0113, head_tilt: -0.1568, l_shoulder_pitch: -0.039, l_shoulder_roll: 0.1409, l_elbow: 0.325, r_shoulder_pitch: -0.0199, r_shoulder_roll: -0.1621, r_elbow: 0.2985, l_hip_yaw: -0.0368,
    l_hip_roll: -0.0727, l_hip_pitch: 0.1744, l_knee: 0.681, l_ankle_pitch: 0.4556, l_ankle_roll: 0.0492, r_hip_yaw: -0.0406, r_hip_roll: 0.0011, r_hip_pitch: 0.2959, r_knee: 0.759, r_ankle_pitch: 0.4123,
    r_ankle_roll: -0.0247}
- beat: 1.375
  pose: {head_pan: 0.0116, head_tilt: -0.1556, l_shoulder_pitch: -0.0366, l_shoulder_roll: 0.1425, l_elbow: 0.3354, r_shoulder_pitch: -0.02, r_shoulder_roll: -0.1628, r_elbow: 0.3002, l_hip_yaw: -0.0368,
    l_hip_roll: -0.0724, l_hip_pitch: 0.1754, l_knee: 0.6811, l_ankle_pitch: 0.4552, l_ankle_roll: 0.0491, r_hip_yaw: -0.0405, r_hip_roll: 0.0014, r_hip_pitch: 0.2967, r_knee: 0.7585, r_ankle_pitch: 0.4116,
    r_ankle_roll: -0.0248}
- beat: 1.5
  pose: {head_pan: 0.0119, head_tilt: -0.1548, l_shoulder_pitch: -0.0348, l_shoulder_roll: 0.1427, l_elbow: 0.3443, r_shoulder_pitch: -0.0229, r_shoulder_roll: -0.1647, r_elbow: 0.3048, l_hip_yaw: -0.0366,
    l_hip_roll: -0.0725, l_hip_pitch: 0.1756, l_knee: 0.681, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0492, r_hip_yaw: -0.0403, r_hip_roll: 0.0013, r_hip_pitch: 0.297, r_knee: 0.7585, r_ankle_pitch: 0.4114,
    r_ankle_roll: -0.0247}
- beat: 1.625
  pose: {head_pan: 0.0122, head_tilt: -0.1545, l_shoulder_pitch: -0.0336, l_shoulder_roll: 0.1413, l_elbow: 0.3526, r_shoulder_pitch: -0.028, r_shoulder_roll: -0.1679, r_elbow: 0.3123, l_hip_yaw: -0.0362,
    l_hip_roll: -0.0732, l_hip_pitch: 0.1751, l_knee: 0.6806, l_ankle_pitch: 0.455, l_ankle_roll: 0.0495, r_hip_yaw: -0.0399, r_hip_roll: 0.0006, r_hip_pitch: 0.2971, r_knee: 0.7591, r_ankle_pitch: 0.4117,
    r_ankle_roll: -0.0244}
- beat: 1.75
  pose: {head_pan: 0.0125, head_tilt: -0.1546, l_shoulder_pitch: -0.033, l_shoulder_roll: 0.1396, l_elbow: 0.3635, r_shoulder_pitch: -0.0336, r_shoulder_roll: -0.1711, r_elbow: 0.3195, l_hip_yaw: -0.0353,
    l_hip_roll: -0.0741, l_hip_pitch: 0.1744, l_knee: 0.6801, l_ankle_pitch: 0.455, l_ankle_roll: 0.0499, r_hip_yaw: -0.039, r_hip_roll: -0.0003, r_hip_pitch: 0.2973, r_knee: 0.7599, r_ankle_pitch: 0.412,
    r_ankle_roll: -0.024}
- beat: 1.875
  pose: {head_pan: 0.0127, head_tilt: -0.1548, l_shoulder_pitch: -0.0329, l_shoulder_roll: 0.1387, l_elbow: 0.3783, r_shoulder_pitch: -0.038, r_shoulder_roll: -0.1735, r_elbow: 0.3239, l_hip_yaw: -0.0341,
    l_hip_roll: -0.0747, l_hip_pitch: 0.1737, l_knee: 0.6797, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0502, r_hip_yaw: -0.0378, r_hip_roll: -0.0009, r_hip_pitch: 0.2976, r_knee: 0.7606, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0237}
- beat: 2
  pose: {head_pan: 0.0128, head_tilt: -0.1549, l_shoulder_pitch: -0.0323, l_shoulder_roll: 0.1385, l_elbow: 0.3966, r_shoulder_pitch: -0.0398, r_shoulder_roll: -0.1744, r_elbow: 0.3251, l_hip_yaw: -0.0326,
    l_hip_roll: -0.0751, l_hip_pitch: 0.1731, l_knee: 0.6794, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0503, r_hip_yaw: -0.0363, r_hip_roll: -0.0013, r_hip_pitch: 0.2979, r_knee: 0.7611, r_ankle_pitch: 0.4122,
    r_ankle_roll: -0.0236}
- beat: 2.125
  pose: {head_pan: 0.0128, head_tilt: -0.1546, l_shoulder_pitch: -0.0301, l_shoulder_roll: 0.1386, l_elbow: 0.4179, r_shoulder_pitch: -0.0393, r_shoulder_roll: -0.1738, r_elbow: 0.3262, l_hip_yaw: -0.0309,
    l_hip_roll: -0.0753, l_hip_pitch: 0.1727, l_knee: 0.6792, l_ankle_pitch: 0.4551, l_ankle_roll: 0.0504, r_hip_yaw: -0.0347, r_hip_roll: -0.0015, r_hip_pitch: 0.2984, r_knee: 0.7615, r_ankle_pitch: 0.4119,
    r_ankle_roll: -0.0236}
- beat: 2.25
  pose: {head_pan: 0.0127, head_tilt: -0.1538, l_shoulder_pitch: -0.0263, l_shoulder_roll: 0.1388, l_elbow: 0.4419, r_shoulder_pitch: -0.0381, r_shoulder_roll: -0.1722, r_elbow: 0.332, l_hip_yaw: -0.0293,
    l_hip_roll: -0.0754, l_hip_pitch: 0.1726, l_knee: 0.679, l_ankle_pitch: 0.4549, l_ankle_roll: 0.0504, r_hip_yaw: -0.0331, r_hip_roll: -0.0016, r_hip_pitch: 0.2991, r_knee: 0.7618, r_ankle_pitch: 0.4113,
    r_ankle_roll: -0.0236}
- beat: 2.375
  pose: {head_pan: 0.0126, head_tilt: -0.1529, l_shoulder_pitch: -0.0214, l_shoulder_roll: 0.1394, l_elbow: 0.4687, r_shoulder_pitch: -0.0374, r_shoulder_roll: -0.1704, r_elbow: 0.3469, l_hip_yaw: -0.0279,
    l_hip_roll: -0.0754, l_hip_pitch: 0.1727, l_knee: 0.679, l_ankle_pitch: 0.4547, l_ankle_roll: 0.0503, r_hip_yaw: -0.0317, r_hip_roll: -0.0015, r_hip_pitch: 0.2998, r_knee: 0.7619, r_ankle_pitch: 0.4106,
    r_ankle_roll: -0.0237}
- beat: 2.5
  pose: {head_pan: 0.0124, head_tilt: -0.1521, l_shoulder_pitch: -0.0161, l_shoulder_roll: 0.1405, l_elbow: 0.4996, r_shoulder_pitch: -0.037, r_shoulder_roll: -0.1686, r_elbow: 0.3735, l_hip_yaw: -0.0263,
    l_hip_roll: -0.0752, l_hip_pitch: 0.1726, l_knee: 0.6792, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0501, r_hip_yaw: -0.0302, r_hip_roll: -0.0013, r_hip_pitch: 0.3002, r_knee: 0.762, r_ankle_pitch: 0.4099,
    r_ankle_roll: -0.0239}
- beat: 2.625
  pose: {head_pan: 0.0124, head_tilt: -0.1515, l_shoulder_pitch: -0.0105, l_shoulder_roll: 0.1411, l_elbow: 0.5368, r_shoulder_pitch: -0.0359, r_shoulder_roll: -0.1662, r_elbow: 0.4114, l_hip_yaw: -0.024,
    l_hip_roll: -0.075, l_hip_pitch: 0.172, l_knee: 0.6795, l_ankle_pitch: 0.4546, l_ankle_roll: 0.05, r_hip_yaw: -0.0279, r_hip_roll: -0.0011, r_hip_pitch: 0.3004, r_knee: 0.7623, r_ankle_pitch: 0.4092,
    r_ankle_roll: -0.024}
- beat: 2.75
  pose: {head_pan: 0.0125, head_tilt: -0.1504, l_shoulder_pitch: -0.0031, l_shoulder_roll: 0.1395, l_elbow: 0.5785, r_shoulder_pitch: -0.0324, r_shoulder_roll: -0.1615, r_elbow: 0.4533, l_hip_yaw: -0.0211,
    l_hip_roll: -0.0746, l_hip_pitch: 0.1713, l_knee: 0.6798, l_ankle_pitch: 0.4546, l_ankle_roll: 0.0498, r_hip_yaw: -0.025, r_hip_roll: -0.0006, r_hip_pitch: 0.3008, r_knee: 0.7626, r_ankle_pitch: 0.4081,
    r_ankle_roll: -0.0243}
- beat: 2.875
  pose: {head_pan: 0.0128, head_tilt: -0.1481, l_shoulder_pitch: 0.0075, l_shoulder_roll: 0.1347, l_elbow: 0.6196, r_shoulder_pitch: -0.0246, r_shoulder_roll: -0.153, r_elbow: 0.4892, l_hip_yaw: -0.0183,
    l_hip_roll: -0.0737, l_hip_pitch: 0.1716, l_knee: 0.6804, l_ankle_pitch: 0.4545, l_ankle_roll: 0.0494, r_hip_yaw: -0.0223, r_hip_roll: 0.0003, r_hip_pitch: 0.3017, r_knee: 0.7622, r_ankle_pitch: 0.4064,
    r_ankle_roll: -0.0247}
- beat: 3
  pose: {head_pan: 0.0127, head_tilt: -0.1445, l_shoulder_pitch: 0.0204, l_shoulder_roll: 0.1268, l_elbow: 0.6547, r_shoulder_pitch: -0.0113, r_shoulder_roll: -0.1396, r_elbow: 0.5103, l_hip_yaw: -0.0163,
    l_hip_roll: -0.0721, l_hip_pitch: 0.1732, l_knee: 0.6814, l_ankle_pitch: 0.454, l_ankle_roll: 0.0487, r_hip_yaw: -0.0203, r_hip_roll: 0.0019, r_hip_pitch: 0.3029, r_knee: 0.7609, r_ankle_pitch: 0.404,
    r_ankle_roll: -0.0254}
- beat: 3.125
  pose: {head_pan: 0.0121, head_tilt: -0.1405, l_shoulder_pitch: 0.032, l_shoulder_roll: 0.1169, l_elbow: 0.6786, r_shoulder_pitch: 0.0058, r_shoulder_roll: -0.1229, r_elbow: 0.5127, l_hip_yaw: -0.0151,
    l_hip_roll: -0.0697, l_hip_pitch: 0.1758, l_knee: 0.6826, l_ankle_pitch: 0.4535, l_ankle_roll: 0.0478, r_hip_yaw: -0.019, r_hip_roll: 0.0043, r_hip_pitch: 0.3043, r_knee: 0.7588, r_ankle_pitch: 0.4013,
    r_ankle_roll: -0.0263}
- beat: 3.25
  pose: {head_pan: 0.011, head_tilt: -0.1374, l_shoulder_pitch: 0.0392, l_shoulder_roll: 0.107, l_elbow: 0.689, r_shoulder_pitch: 0.0215, r_shoulder_roll: -0.1082, r_elbow: 0.507, l_hip_yaw: -0.0139, l_hip_roll: -0.067,
    l_hip_pitch: 0.1783, l_knee: 0.6841, l_ankle_pitch: 0.4533, l_ankle_roll: 0.0469, r_hip_yaw: -0.0177, r_hip_roll: 0.007, r_hip_pitch: 0.3055, r_knee: 0.7564, r_ankle_pitch: 0.3986, r_ankle_roll: -0.0273}
- beat: 3.375
  pose: {head_pan: 0.0095, head_tilt: -0.1362, l_shoulder_pitch: 0.0427, l_shoulder_roll: 0.098, l_elbow: 0.6868, r_shoulder_pitch: 0.0329, r_shoulder_roll: -0.0991, r_elbow: 0.5028, l_hip_yaw: -0.0127,
    l_hip_roll: -0.0641, l_hip_pitch: 0.1802, l_knee: 0.6857, l_ankle_pitch: 0.4537, l_ankle_roll: 0.0459, r_hip_yaw: -0.0166, r_hip_roll: 0.0099, r_hip_pitch: 0.3058, r_knee: 0.754, r_ankle_pitch: 0.3965,
    r_ankle_roll: -0.0283}
- beat: 3.5
  pose: {head_pan: 0.0077, head_tilt: -0.1371, l_shoulder_pitch: 0.0445, l_shoulder_roll: 0.0897, l_elbow: 0.6758, r_shoulder_pitch: 0.04, r_shoulder_roll: -0.0952, r_elbow: 0.5012, l_hip_yaw: -0.0127,
    l_hip_roll: -0.061, l_hip_pitch: 0.1814, l_knee: 0.6878, l_ankle_pitch: 0.4546, l_ankle_roll: 0.045, r_hip_yaw: -0.0165, r_hip_roll: 0.0131, r_hip_pitch: 0.3049, r_knee: 0.7515, r_ankle_pitch: 0.3949,
    r_ankle_roll: -0.0292}
- beat: 3.625
  pose: {head_pan: 0.0054, head_tilt: -0.1399, l_shoulder_pitch: 0.0457, l_shoulder_roll: 0.0825, l_elbow: 0.6627, r_shoulder_pitch: 0.0432, r_shoulder_roll: -0.0945, r_elbow: 0.4985, l_hip_yaw: -0.0141,
    l_hip_roll: -0.0576, l_hip_pitch: 0.1822, l_knee: 0.6904, l_ankle_pitch: 0.4559, l_ankle_roll: 0.0441, r_hip_yaw: -0.018, r_hip_roll: 0.0165, r_hip_pitch: 0.3026, r_knee: 0.7488, r_ankle_pitch: 0.3941,
    r_ankle_roll: -0.0301}
- beat: 3.75
  pose: {head_pan: 0.0033, head_tilt: -0.1444, l_shoulder_pitch: 0.0456, l_shoulder_roll: 0.0782, l_elbow: 0.6515, r_shoulder_pitch: 0.0434, r_shoulder_roll: -0.0963, r_elbow: 0.4941, l_hip_yaw: -0.0156,
    l_hip_roll: -0.0542, l_hip_pitch: 0.1821, l_knee: 0.6931, l_ankle_pitch: 0.4577, l_ankle_roll: 0.0431, r_hip_yaw: -0.0196, r_hip_roll: 0.02, r_hip_pitch: 0.2995, r_knee: 0.7464, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0311}
- beat: 3.875
  pose: {head_pan: 0.0018, head_tilt: -0.1508, l_shoulder_pitch: 0.0433, l_shoulder_roll: 0.0784, l_elbow: 0.6388, r_shoulder_pitch: 0.0413, r_shoulder_roll: -0.1005, r_elbow: 0.49, l_hip_yaw: -0.0154,
    l_hip_roll: -0.0506, l_hip_pitch: 0.1813, l_knee: 0.6958, l_ankle_pitch: 0.4599, l_ankle_roll: 0.0421, r_hip_yaw: -0.0194, r_hip_roll: 0.0236, r_hip_pitch: 0.2965, r_knee: 0.7442, r_ankle_pitch: 0.3933,
    r_ankle_roll: -0.0322}
- beat: 4
  pose: {head_pan: 0.001, head_tilt: -0.1594, l_shoulder_pitch: 0.0389, l_shoulder_roll: 0.0837, l_elbow: 0.621, r_shoulder_pitch: 0.038, r_shoulder_roll: -0.1062, r_elbow: 0.4857, l_hip_yaw: -0.0131, l_hip_roll: -0.0467,
    l_hip_pitch: 0.1801, l_knee: 0.6983, l_ankle_pitch: 0.4625, l_ankle_roll: 0.0408, r_hip_yaw: -0.0172, r_hip_roll: 0.0274, r_hip_pitch: 0.2939, r_knee: 0.7422, r_ankle_pitch: 0.3927, r_ankle_roll: -0.0334}
- beat: 4.125
  pose: {head_pan: 0.0013, head_tilt: -0.1707, l_shoulder_pitch: 0.0331, l_shoulder_roll: 0.0939, l_elbow: 0.5992, r_shoulder_pitch: 0.0336, r_shoulder_roll: -0.1118, r_elbow: 0.4777, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0432, l_hip_pitch: 0.1786, l_knee: 0.7002, l_ankle_pitch: 0.4651, l_ankle_roll: 0.0396, r_hip_yaw: -0.0141, r_hip_roll: 0.031, r_hip_pitch: 0.2919, r_knee: 0.7406, r_ankle_pitch: 0.3922,
    r_ankle_roll: -0.0347}
- beat: 4.25
  pose: {head_pan: 0.0026, head_tilt: -0.1847, l_shoulder_pitch: 0.0269, l_shoulder_roll: 0.1061, l_elbow: 0.5782, r_shoulder_pitch: 0.0267, r_shoulder_roll: -0.1171, r_elbow: 0.4659, l_hip_yaw: -0.0079,
    l_hip_roll: -0.0406, l_hip_pitch: 0.177, l_knee: 0.7018, l_ankle_pitch: 0.4673, l_ankle_roll: 0.0386, r_hip_yaw: -0.0122, r_hip_roll: 0.0337, r_hip_pitch: 0.2898, r_knee: 0.7395, r_ankle_pitch: 0.3923,
    r_ankle_roll: -0.0357}
- beat: 4.375
  pose: {head_pan: 0.0042, head_tilt: -0.2, l_shoulder_pitch: 0.0211, l_shoulder_roll: 0.1175, l_elbow: 0.558, r_shoulder_pitch: 0.015, r_shoulder_roll: -0.123, r_elbow: 0.4552, l_hip_yaw: -0.0077, l_hip_roll: -0.0383,
    l_hip_pitch: 0.1759, l_knee: 0.7031, l_ankle_pitch: 0.4691, l_ankle_roll: 0.0378, r_hip_yaw: -0.012, r_hip_roll: 0.0359, r_hip_pitch: 0.2876, r_knee: 0.7385, r_ankle_pitch: 0.3928, r_ankle_roll: -0.0366}
- beat: 4.5
  pose: {head_pan: 0.0055, head_tilt: -0.2151, l_shoulder_pitch: 0.0167, l_shoulder_roll: 0.1261, l_elbow: 0.5355, r_shoulder_pitch: -0.0021, r_shoulder_roll: -0.1298, r_elbow: 0.449, l_hip_yaw: -0.0084,
    l_hip_roll: -0.0362, l_hip_pitch: 0.1756, l_knee: 0.7044, l_ankle_pitch: 0.4705, l_ankle_roll: 0.0371, r_hip_yaw: -0.0127, r_hip_roll: 0.038, r_hip_pitch: 0.2858, r_knee: 0.7372, r_ankle_pitch: 0.3931,
    r_ankle_roll: -0.0373}
- beat: 4.625
  pose: {head_pan: 0.0065, head_tilt: -0.2288, l_shoulder_pitch: 0.0129, l_shoulder_roll: 0.1318, l_elbow: 0.5094, r_shoulder_pitch: -0.0212, r_shoulder_roll: -0.1365, r_elbow: 0.4439, l_hip_yaw: -0.009,
    l_hip_roll: -0.0343, l_hip_pitch: 0.1758, l_knee: 0.7054, l_ankle_pitch: 0.4717, l_ankle_roll: 0.0365, r_hip_yaw: -0.0133, r_hip_roll: 0.0399, r_hip_pitch: 0.2847, r_knee: 0.7358, r_ankle_pitch: 0.3932,
    r_ankle_roll: -0.0379}
- beat: 4.75
  pose: {head_pan: 0.008, head_tilt: -0.2414, l_shoulder_pitch: 0.0077, l_shoulder_roll: 0.1364, l_elbow: 0.4824, r_shoulder_pitch: -0.0371, r_shoulder_roll: -0.1418, r_elbow: 0.4333, l_hip_yaw: -0.0094,
    l_hip_roll: -0.0329, l_hip_pitch: 0.1757, l_knee: 0.7061, l_ankle_pitch: 0.4728, l_ankle_roll: 0.036, r_hip_yaw: -0.0136, r_hip_roll: 0.0413, r_hip_pitch: 0.2836, r_knee: 0.7348, r_ankle_pitch: 0.3936,
    r_ankle_roll: -0.0383}
- beat: 4.875
  pose: {head_pan: 0.0097, head_tilt: -0.2528, l_shoulder_pitch: -0.0001, l_shoulder_roll: 0.1406, l_elbow: 0.4557, r_shoulder_pitch: -0.0482, r_shoulder_roll: -0.1466, r_elbow: 0.4155, l_hip_yaw: -0.0097,
    l_hip_roll: -0.0319, l_hip_pitch: 0.1752, l_knee: 0.7066, l_ankle_pitch: 0.4739, l_ankle_roll: 0.0357, r_hip_yaw: -0.014, r_hip_roll: 0.0423, r_hip_pitch: 0.2825, r_knee: 0.7342, r_ankle_pitch: 0.3942,
    r_ankle_roll: -0.0386}
- beat: 5
  pose: {head_pan: 0.0111, head_tilt: -0.2624, l_shoulder_pitch: -0.0112, l_shoulder_roll: 0.1446, l_elbow: 0.4287, r_shoulder_pitch: -0.0564, r_shoulder_roll: -0.1519, r_elbow: 0.393, l_hip_yaw: -0.0099,
    l_hip_roll: -0.0307, l_hip_pitch: 0.1752, l_knee: 0.7071, l_ankle_pitch: 0.475, l_ankle_roll: 0.0354, r_hip_yaw: -0.0141, r_hip_roll: 0.0436, r_hip_pitch: 0.2818, r_knee: 0.7332, r_ankle_pitch: 0.3945,
    r_ankle_roll: -0.039}
- beat: 5.125
  pose: {head_pan: 0.0118, head_tilt: -0.2695, l_shoulder_pitch: -0.0288, l_shoulder_roll: 0.1499, l_elbow: 0.4052, r_shoulder_pitch: -0.0649, r_shoulder_roll: -0.1577, r_elbow: 0.3714, l_hip_yaw: -0.0086,
    l_hip_roll: -0.0278, l_hip_pitch: 0.1772, l_knee: 0.7081, l_ankle_pitch: 0.476, l_ankle_roll: 0.0344, r_hip_yaw: -0.0127, r_hip_roll: 0.0465, r_hip_pitch: 0.2825, r_knee: 0.7307, r_ankle_pitch: 0.3933,
    r_ankle_roll: -0.0399}
- beat: 5.25
  pose: {head_pan: 0.0123, head_tilt: -0.2751, l_shoulder_pitch: -0.0547, l_shoulder_roll: 0.1583, l_elbow: 0.3913, r_shoulder_pitch: -0.0746, r_shoulder_roll: -0.1622, r_elbow: 0.3563, l_hip_yaw: -0.0051,
    l_hip_roll: -0.0227, l_hip_pitch: 0.1808, l_knee: 0.7099, l_ankle_pitch: 0.4776, l_ankle_roll: 0.0327, r_hip_yaw: -0.009, r_hip_roll: 0.0515, r_hip_pitch: 0.2845, r_knee: 0.7264, r_ankle_pitch: 0.3903,
    r_ankle_roll: -0.0416}
- beat: 5.375
  pose: {head_pan: 0.0133, head_tilt: -0.2811, l_shoulder_pitch: -0.0863, l_shoulder_roll: 0.1692, l_elbow: 0.3855, r_shoulder_pitch: -0.085, r_shoulder_roll: -0.1641, r_elbow: 0.3477, l_hip_yaw: 0.0, l_hip_roll: -0.0161,
    l_hip_pitch: 0.1849, l_knee: 0.7124, l_ankle_pitch: 0.4797, l_ankle_roll: 0.0303, r_hip_yaw: -0.0035, r_hip_roll: 0.0581, r_hip_pitch: 0.2868, r_knee: 0.7212, r_ankle_pitch: 0.3864, r_ankle_roll: -0.044}
- beat: 5.5
  pose: {head_pan: 0.0152, head_tilt: -0.288, l_shoulder_pitch: -0.1177, l_shoulder_roll: 0.1793, l_elbow: 0.38, r_shoulder_pitch: -0.0941, r_shoulder_roll: -0.1639, r_elbow: 0.341, l_hip_yaw: 0.006, l_hip_roll: -0.0088,
    l_hip_pitch: 0.1891, l_knee: 0.7154, l_ankle_pitch: 0.4821, l_ankle_roll: 0.0276, r_hip_yaw: 0.0027, r_hip_roll: 0.0654, r_hip_pitch: 0.2891, r_knee: 0.7155, r_ankle_pitch: 0.3822, r_ankle_roll: -0.0465}
- beat: 5.625
  pose: {head_pan: 0.0179, head_tilt: -0.2951, l_shoulder_pitch: -0.1428, l_shoulder_roll: 0.1851, l_elbow: 0.366, r_shoulder_pitch: -0.0995, r_shoulder_roll: -0.1638, r_elbow: 0.331, l_hip_yaw: 0.0117,
    l_hip_roll: -0.0015, l_hip_pitch: 0.1949, l_knee: 0.7184, l_ankle_pitch: 0.4838, l_ankle_roll: 0.0251, r_hip_yaw: 0.0087, r_hip_roll: 0.0725, r_hip_pitch: 0.2925, r_knee: 0.7094, r_ankle_pitch: 0.3771,
    r_ankle_roll: -0.049}
- beat: 5.75
  pose: {head_pan: 0.0207, head_tilt: -0.3014, l_shoulder_pitch: -0.161, l_shoulder_roll: 0.1875, l_elbow: 0.3407, r_shoulder_pitch: -0.1041, r_shoulder_roll: -0.1661, r_elbow: 0.3224, l_hip_yaw: 0.0158,
    l_hip_roll: 0.0054, l_hip_pitch: 0.2029, l_knee: 0.7214, l_ankle_pitch: 0.4845, l_ankle_roll: 0.0227, r_hip_yaw: 0.0132, r_hip_roll: 0.0793, r_hip_pitch: 0.2973, r_knee: 0.7025, r_ankle_pitch: 0.3712,
    r_ankle_roll: -0.0512}
- beat: 5.875
  pose: {head_pan: 0.0226, head_tilt: -0.3071, l_shoulder_pitch: -0.1749, l_shoulder_roll: 0.1892, l_elbow: 0.309, r_shoulder_pitch: -0.1155, r_shoulder_roll: -0.1706, r_elbow: 0.3264, l_hip_yaw: 0.0172,
    l_hip_roll: 0.0124, l_hip_pitch: 0.2127, l_knee: 0.7247, l_ankle_pitch: 0.4846, l_ankle_roll: 0.0205, r_hip_yaw: 0.0152, r_hip_roll: 0.0862, r_hip_pitch: 0.3022, r_knee: 0.6949, r_ankle_pitch: 0.3652,
    r_ankle_roll: -0.0533}
- beat: 6
  pose: {head_pan: 0.0233, head_tilt: -0.3122, l_shoulder_pitch: -0.1862, l_shoulder_roll: 0.192, l_elbow: 0.2806, r_shoulder_pitch: -0.137, r_shoulder_roll: -0.176, r_elbow: 0.347, l_hip_yaw: 0.0167, l_hip_roll: 0.0198,
    l_hip_pitch: 0.2232, l_knee: 0.7287, l_ankle_pitch: 0.4847, l_ankle_roll: 0.0181, r_hip_yaw: 0.0152, r_hip_roll: 0.0935, r_hip_pitch: 0.3067, r_knee: 0.6869, r_ankle_pitch: 0.3593, r_ankle_roll: -0.0556}
- beat: 6.125
  pose: {head_pan: 0.0233, head_tilt: -0.316, l_shoulder_pitch: -0.1937, l_shoulder_roll: 0.1965, l_elbow: 0.2639, r_shoulder_pitch: -0.1606, r_shoulder_roll: -0.1811, r_elbow: 0.3731, l_hip_yaw: 0.0172,
    l_hip_roll: 0.0276, l_hip_pitch: 0.2337, l_knee: 0.733, l_ankle_pitch: 0.4849, l_ankle_roll: 0.0155, r_hip_yaw: 0.0162, r_hip_roll: 0.101, r_hip_pitch: 0.3113, r_knee: 0.6788, r_ankle_pitch: 0.3531,
    r_ankle_roll: -0.0579}
- beat: 6.25
  pose: {head_pan: 0.0236, head_tilt: -0.3188, l_shoulder_pitch: -0.1962, l_shoulder_roll: 0.2031, l_elbow: 0.2553, r_shoulder_pitch: -0.1751, r_shoulder_roll: -0.1856, r_elbow: 0.3908, l_hip_yaw: 0.021,
    l_hip_roll: 0.0353, l_hip_pitch: 0.2437, l_knee: 0.7373, l_ankle_pitch: 0.4853, l_ankle_roll: 0.0129, r_hip_yaw: 0.0204, r_hip_roll: 0.1085, r_hip_pitch: 0.3166, r_knee: 0.671, r_ankle_pitch: 0.3461,
    r_ankle_roll: -0.0603}
- beat: 6.375
  pose: {head_pan: 0.0243, head_tilt: -0.3221, l_shoulder_pitch: -0.1942, l_shoulder_roll: 0.2115, l_elbow: 0.2503, r_shoulder_pitch: -0.1804, r_shoulder_roll: -0.1892, r_elbow: 0.4016, l_hip_yaw: 0.0275,
    l_hip_roll: 0.043, l_hip_pitch: 0.2526, l_knee: 0.7416, l_ankle_pitch: 0.4862, l_ankle_roll: 0.0101, r_hip_yaw: 0.0273, r_hip_roll: 0.1159, r_hip_pitch: 0.3221, r_knee: 0.6638, r_ankle_pitch: 0.3389,
    r_ankle_roll: -0.0628}
- beat: 6.5
  pose: {head_pan: 0.0247, head_tilt: -0.3264, l_shoulder_pitch: -0.1883, l_shoulder_roll: 0.2211, l_elbow: 0.2488, r_shoulder_pitch: -0.1816, r_shoulder_roll: -0.1918, r_elbow: 0.4123, l_hip_yaw: 0.0347,
    l_hip_roll: 0.0503, l_hip_pitch: 0.2604, l_knee: 0.7459, l_ankle_pitch: 0.4873, l_ankle_roll: 0.0074, r_hip_yaw: 0.0348, r_hip_roll: 0.1229, r_hip_pitch: 0.3271, r_knee: 0.6573, r_ankle_pitch: 0.3319,
    r_ankle_roll: -0.0652}
- beat: 6.625
  pose: {head_pan: 0.0244, head_tilt: -0.3305, l_shoulder_pitch: -0.1777, l_shoulder_roll: 0.2296, l_elbow: 0.2506, r_shoulder_pitch: -0.1802, r_shoulder_roll: -0.1932, r_elbow: 0.4238, l_hip_yaw: 0.041,
    l_hip_roll: 0.0564, l_hip_pitch: 0.268, l_knee: 0.7497, l_ankle_pitch: 0.4877, l_ankle_roll: 0.0051, r_hip_yaw: 0.0415, r_hip_roll: 0.1287, r_hip_pitch: 0.3322, r_knee: 0.6515, r_ankle_pitch: 0.3254,
    r_ankle_roll: -0.0672}
- beat: 6.75
  pose: {head_pan: 0.0237, head_tilt: -0.333, l_shoulder_pitch: -0.1633, l_shoulder_roll: 0.2357, l_elbow: 0.2563, r_shoulder_pitch: -0.175, r_shoulder_roll: -0.1936, r_elbow: 0.4313, l_hip_yaw: 0.0466,
    l_hip_roll: 0.0608, l_hip_pitch: 0.2756, l_knee: 0.7524, l_ankle_pitch: 0.4872, l_ankle_roll: 0.0035, r_hip_yaw: 0.0473, r_hip_roll: 0.1329, r_hip_pitch: 0.3378, r_knee: 0.6465, r_ankle_pitch: 0.3192,
    r_ankle_roll: -0.0686}
- beat: 6.875
  pose: {head_pan: 0.0232, head_tilt: -0.3345, l_shoulder_pitch: -0.1482, l_shoulder_roll: 0.239, l_elbow: 0.2715, r_shoulder_pitch: -0.169, r_shoulder_roll: -0.1931, r_elbow: 0.4359, l_hip_yaw: 0.0519,
    l_hip_roll: 0.0639, l_hip_pitch: 0.282, l_knee: 0.7545, l_ankle_pitch: 0.4865, l_ankle_roll: 0.0023, r_hip_yaw: 0.0529, r_hip_roll: 0.1359, r_hip_pitch: 0.3431, r_knee: 0.6426, r_ankle_pitch: 0.3137,
    r_ankle_roll: -0.0696}
- beat: 7
  pose: {head_pan: 0.023, head_tilt: -0.3361, l_shoulder_pitch: -0.134, l_shoulder_roll: 0.2399, l_elbow: 0.2989, r_shoulder_pitch: -0.1663, r_shoulder_roll: -0.1915, r_elbow: 0.4408, l_hip_yaw: 0.0566,
    l_hip_roll: 0.0666, l_hip_pitch: 0.2863, l_knee: 0.7564, l_ankle_pitch: 0.4864, l_ankle_roll: 0.0013, r_hip_yaw: 0.0578, r_hip_roll: 0.1384, r_hip_pitch: 0.3466, r_knee: 0.6397, r_ankle_pitch: 0.3095,
    r_ankle_roll: -0.0704}
- beat: 7.125
  pose: {head_pan: 0.0228, head_tilt: -0.3375, l_shoulder_pitch: -0.1173, l_shoulder_roll: 0.2393, l_elbow: 0.3252, r_shoulder_pitch: -0.1661, r_shoulder_roll: -0.1884, r_elbow: 0.444, l_hip_yaw: 0.0602,
    l_hip_roll: 0.0693, l_hip_pitch: 0.2887, l_knee: 0.7585, l_ankle_pitch: 0.4869, l_ankle_roll: 0.0004, r_hip_yaw: 0.0615, r_hip_roll: 0.1408, r_hip_pitch: 0.3482, r_knee: 0.6376, r_ankle_pitch: 0.3066,
    r_ankle_roll: -0.0712}
- beat: 7.25
  pose: {head_pan: 0.0223, head_tilt: -0.3382, l_shoulder_pitch: -0.093, l_shoulder_roll: 0.2384, l_elbow: 0.333, r_shoulder_pitch: -0.1631, r_shoulder_roll: -0.1837, r_elbow: 0.4399, l_hip_yaw: 0.0632,
    l_hip_roll: 0.0718, l_hip_pitch: 0.2904, l_knee: 0.7606, l_ankle_pitch: 0.4875, l_ankle_roll: -0.0006, r_hip_yaw: 0.0644, r_hip_roll: 0.1433, r_hip_pitch: 0.349, r_knee: 0.6358, r_ankle_pitch: 0.3042,
    r_ankle_roll: -0.072}
- beat: 7.375
  pose: {head_pan: 0.0219, head_tilt: -0.3379, l_shoulder_pitch: -0.063, l_shoulder_roll: 0.2381, l_elbow: 0.3273, r_shoulder_pitch: -0.1556, r_shoulder_roll: -0.1778, r_elbow: 0.4287, l_hip_yaw: 0.0665,
    l_hip_roll: 0.0741, l_hip_pitch: 0.2918, l_knee: 0.7625, l_ankle_pitch: 0.488, l_ankle_roll: -0.0014, r_hip_yaw: 0.0678, r_hip_roll: 0.1453, r_hip_pitch: 0.3499, r_knee: 0.6343, r_ankle_pitch: 0.3018,
    r_ankle_roll: -0.0727}
- beat: 7.5
  pose: {head_pan: 0.0218, head_tilt: -0.3367, l_shoulder_pitch: -0.0344, l_shoulder_roll: 0.2389, l_elbow: 0.3246, r_shoulder_pitch: -0.1456, r_shoulder_roll: -0.1718, r_elbow: 0.4159, l_hip_yaw: 0.0704,
    l_hip_roll: 0.0757, l_hip_pitch: 0.2931, l_knee: 0.764, l_ankle_pitch: 0.4882, l_ankle_roll: -0.0022, r_hip_yaw: 0.0716, r_hip_roll: 0.1469, r_hip_pitch: 0.3513, r_knee: 0.6331, r_ankle_pitch: 0.2994,
    r_ankle_roll: -0.0733}
- beat: 7.625
  pose: {head_pan: 0.0215, head_tilt: -0.3346, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.2407, l_elbow: 0.3336, r_shoulder_pitch: -0.1365, r_shoulder_roll: -0.1679, r_elbow: 0.4096, l_hip_yaw: 0.0741,
    l_hip_roll: 0.0765, l_hip_pitch: 0.2944, l_knee: 0.7647, l_ankle_pitch: 0.4881, l_ankle_roll: -0.0026, r_hip_yaw: 0.0754, r_hip_roll: 0.1475, r_hip_pitch: 0.353, r_knee: 0.6323, r_ankle_pitch: 0.2972,
    r_ankle_roll: -0.0736}
- beat: 7.75
  pose: {head_pan: 0.0209, head_tilt: -0.3318, l_shoulder_pitch: -0.0041, l_shoulder_roll: 0.2435, l_elbow: 0.3458, r_shoulder_pitch: -0.1302, r_shoulder_roll: -0.167, r_elbow: 0.4129, l_hip_yaw: 0.0782,
    l_hip_roll: 0.0765, l_hip_pitch: 0.2952, l_knee: 0.7646, l_ankle_pitch: 0.4878, l_ankle_roll: -0.0027, r_hip_yaw: 0.0795, r_hip_roll: 0.1474, r_hip_pitch: 0.3551, r_knee: 0.632, r_ankle_pitch: 0.2954,
    r_ankle_roll: -0.0736}
- beat: 7.875
  pose: {head_pan: 0.02, head_tilt: -0.3284, l_shoulder_pitch: -0.0027, l_shoulder_roll: 0.2471, l_elbow: 0.3558, r_shoulder_pitch: -0.1257, r_shoulder_roll: -0.1677, r_elbow: 0.4215, l_hip_yaw: 0.0837,
    l_hip_roll: 0.076, l_hip_pitch: 0.2954, l_knee: 0.7639, l_ankle_pitch: 0.4876, l_ankle_roll: -0.0026, r_hip_yaw: 0.085, r_hip_roll: 0.1467, r_hip_pitch: 0.3576, r_knee: 0.632, r_ankle_pitch: 0.2937,
    r_ankle_roll: -0.0734}
- beat: 8
  pose: {head_pan: 0.019, head_tilt: -0.3246, l_shoulder_pitch: -0.0074, l_shoulder_roll: 0.2514, l_elbow: 0.3634, r_shoulder_pitch: -0.1221, r_shoulder_roll: -0.1686, r_elbow: 0.4289, l_hip_yaw: 0.09,
    l_hip_roll: 0.0748, l_hip_pitch: 0.2949, l_knee: 0.7626, l_ankle_pitch: 0.4876, l_ankle_roll: -0.0025, r_hip_yaw: 0.0914, r_hip_roll: 0.1454, r_hip_pitch: 0.3602, r_knee: 0.6324, r_ankle_pitch: 0.2923,
    r_ankle_roll: -0.0731}
- beat: 8.125
  pose: {head_pan: 0.0178, head_tilt: -0.3216, l_shoulder_pitch: -0.0143, l_shoulder_roll: 0.2555, l_elbow: 0.3672, r_shoulder_pitch: -0.1199, r_shoulder_roll: -0.1692, r_elbow: 0.4323, l_hip_yaw: 0.0948,
    l_hip_roll: 0.0728, l_hip_pitch: 0.2933, l_knee: 0.7605, l_ankle_pitch: 0.4874, l_ankle_roll: -0.002, r_hip_yaw: 0.0963, r_hip_roll: 0.1433, r_hip_pitch: 0.362, r_knee: 0.6337, r_ankle_pitch: 0.2921,
    r_ankle_roll: -0.0725}
- beat: 8.25
  pose: {head_pan: 0.0163, head_tilt: -0.3208, l_shoulder_pitch: -0.0205, l_shoulder_roll: 0.2587, l_elbow: 0.3657, r_shoulder_pitch: -0.1226, r_shoulder_roll: -0.171, r_elbow: 0.4359, l_hip_yaw: 0.0967,
    l_hip_roll: 0.0695, l_hip_pitch: 0.2903, l_knee: 0.7576, l_ankle_pitch: 0.4868, l_ankle_roll: -0.001, r_hip_yaw: 0.098, r_hip_roll: 0.14, r_hip_pitch: 0.3623, r_knee: 0.6363, r_ankle_pitch: 0.2936,
    r_ankle_roll: -0.0715}
- beat: 8.375
  pose: {head_pan: 0.0146, head_tilt: -0.3227, l_shoulder_pitch: -0.0259, l_shoulder_roll: 0.2601, l_elbow: 0.3605, r_shoulder_pitch: -0.1323, r_shoulder_roll: -0.174, r_elbow: 0.4422, l_hip_yaw: 0.0955,
    l_hip_roll: 0.0651, l_hip_pitch: 0.2862, l_knee: 0.7541, l_ankle_pitch: 0.4859, l_ankle_roll: 0.0005, r_hip_yaw: 0.0968, r_hip_roll: 0.1358, r_hip_pitch: 0.3615, r_knee: 0.64, r_ankle_pitch: 0.2967,
    r_ankle_roll: -0.0702}
- beat: 8.5
  pose: {head_pan: 0.0125, head_tilt: -0.3267, l_shoulder_pitch: -0.031, l_shoulder_roll: 0.2593, l_elbow: 0.3527, r_shoulder_pitch: -0.1471, r_shoulder_roll: -0.1766, r_elbow: 0.4488, l_hip_yaw: 0.092,
    l_hip_roll: 0.0596, l_hip_pitch: 0.2822, l_knee: 0.7498, l_ankle_pitch: 0.4844, l_ankle_roll: 0.0024, r_hip_yaw: 0.0932, r_hip_roll: 0.1306, r_hip_pitch: 0.3604, r_knee: 0.6441, r_ankle_pitch: 0.3006,
    r_ankle_roll: -0.0686}
- beat: 8.625
  pose: {head_pan: 0.0098, head_tilt: -0.3317, l_shoulder_pitch: -0.0381, l_shoulder_roll: 0.2554, l_elbow: 0.3397, r_shoulder_pitch: -0.1622, r_shoulder_roll: -0.1768, r_elbow: 0.4524, l_hip_yaw: 0.0867,
    l_hip_roll: 0.0531, l_hip_pitch: 0.2797, l_knee: 0.7447, l_ankle_pitch: 0.4817, l_ankle_roll: 0.0047, r_hip_yaw: 0.0879, r_hip_roll: 0.1244, r_hip_pitch: 0.3607, r_knee: 0.6483, r_ankle_pitch: 0.3044,
    r_ankle_roll: -0.0666}
- beat: 8.75
  pose: {head_pan: 0.0062, head_tilt: -0.3366, l_shoulder_pitch: -0.0509, l_shoulder_roll: 0.2477, l_elbow: 0.3203, r_shoulder_pitch: -0.1746, r_shoulder_roll: -0.1752, r_elbow: 0.4523, l_hip_yaw: 0.0805,
    l_hip_roll: 0.0456, l_hip_pitch: 0.2788, l_knee: 0.7389, l_ankle_pitch: 0.478, l_ankle_roll: 0.0074, r_hip_yaw: 0.0818, r_hip_roll: 0.1173, r_hip_pitch: 0.3624, r_knee: 0.6524, r_ankle_pitch: 0.308,
    r_ankle_roll: -0.0643}
- beat: 8.875
  pose: {head_pan: 0.0021, head_tilt: -0.3413, l_shoulder_pitch: -0.0699, l_shoulder_roll: 0.2365, l_elbow: 0.2988, r_shoulder_pitch: -0.1835, r_shoulder_roll: -0.1731, r_elbow: 0.4464, l_hip_yaw: 0.074,
    l_hip_roll: 0.0375, l_hip_pitch: 0.2786, l_knee: 0.7325, l_ankle_pitch: 0.4738, l_ankle_roll: 0.0103, r_hip_yaw: 0.0754, r_hip_roll: 0.1096, r_hip_pitch: 0.365, r_knee: 0.6565, r_ankle_pitch: 0.3115,
    r_ankle_roll: -0.0618}
- beat: 9
  pose: {head_pan: -0.0018, head_tilt: -0.3455, l_shoulder_pitch: -0.0918, l_shoulder_roll: 0.224, l_elbow: 0.2807, r_shoulder_pitch: -0.1873, r_shoulder_roll: -0.1708, r_elbow: 0.4305, l_hip_yaw: 0.0673,
    l_hip_roll: 0.0287, l_hip_pitch: 0.2785, l_knee: 0.7256, l_ankle_pitch: 0.4692, l_ankle_roll: 0.0135, r_hip_yaw: 0.0689, r_hip_roll: 0.1011, r_hip_pitch: 0.3682, r_knee: 0.6611, r_ankle_pitch: 0.3151,
    r_ankle_roll: -0.0589}
- beat: 9.125
  pose: {head_pan: -0.0045, head_tilt: -0.3487, l_shoulder_pitch: -0.114, l_shoulder_roll: 0.2138, l_elbow: 0.2705, r_shoulder_pitch: -0.1857, r_shoulder_roll: -0.1673, r_elbow: 0.4061, l_hip_yaw: 0.0613,
    l_hip_roll: 0.0188, l_hip_pitch: 0.2781, l_knee: 0.7178, l_ankle_pitch: 0.4641, l_ankle_roll: 0.017, r_hip_yaw: 0.0631, r_hip_roll: 0.0915, r_hip_pitch: 0.3722, r_knee: 0.6666, r_ankle_pitch: 0.3189,
    r_ankle_roll: -0.0558}
- beat: 9.25
  pose: {head_pan: -0.0057, head_tilt: -0.3506, l_shoulder_pitch: -0.1367, l_shoulder_roll: 0.2073, l_elbow: 0.2677, r_shoulder_pitch: -0.185, r_shoulder_roll: -0.1633, r_elbow: 0.3878, l_hip_yaw: 0.0571,
    l_hip_roll: 0.0087, l_hip_pitch: 0.277, l_knee: 0.7098, l_ankle_pitch: 0.4592, l_ankle_roll: 0.0203, r_hip_yaw: 0.0591, r_hip_roll: 0.0817, r_hip_pitch: 0.3765, r_knee: 0.6725, r_ankle_pitch: 0.3225,
    r_ankle_roll: -0.0526}
- beat: 9.375
  pose: {head_pan: -0.006, head_tilt: -0.3521, l_shoulder_pitch: -0.1599, l_shoulder_roll: 0.2024, l_elbow: 0.2703, r_shoulder_pitch: -0.1896, r_shoulder_roll: -0.1606, r_elbow: 0.3871, l_hip_yaw: 0.0553,
    l_hip_roll: -0.0004, l_hip_pitch: 0.275, l_knee: 0.7026, l_ankle_pitch: 0.4554, l_ankle_roll: 0.0233, r_hip_yaw: 0.0573, r_hip_roll: 0.0727, r_hip_pitch: 0.3803, r_knee: 0.6784, r_ankle_pitch: 0.326,
    r_ankle_roll: -0.0498}
- beat: 9.5
  pose: {head_pan: -0.006, head_tilt: -0.3543, l_shoulder_pitch: -0.1803, l_shoulder_roll: 0.1957, l_elbow: 0.2758, r_shoulder_pitch: -0.196, r_shoulder_roll: -0.1594, r_elbow: 0.403, l_hip_yaw: 0.0546,
    l_hip_roll: -0.0086, l_hip_pitch: 0.2722, l_knee: 0.6963, l_ankle_pitch: 0.4525, l_ankle_roll: 0.0261, r_hip_yaw: 0.0566, r_hip_roll: 0.0646, r_hip_pitch: 0.3832, r_knee: 0.6841, r_ankle_pitch: 0.3293,
    r_ankle_roll: -0.0471}
- beat: 9.625
  pose: {head_pan: -0.0064, head_tilt: -0.3579, l_shoulder_pitch: -0.1924, l_shoulder_roll: 0.1861, l_elbow: 0.2842, r_shoulder_pitch: -0.1948, r_shoulder_roll: -0.1586, r_elbow: 0.4242, l_hip_yaw: 0.052,
    l_hip_roll: -0.0173, l_hip_pitch: 0.2691, l_knee: 0.6903, l_ankle_pitch: 0.4492, l_ankle_roll: 0.0291, r_hip_yaw: 0.0541, r_hip_roll: 0.056, r_hip_pitch: 0.3854, r_knee: 0.6905, r_ankle_pitch: 0.3331,
    r_ankle_roll: -0.0442}
- beat: 9.75
  pose: {head_pan: -0.0073, head_tilt: -0.3628, l_shoulder_pitch: -0.1952, l_shoulder_roll: 0.1772, l_elbow: 0.2979, r_shoulder_pitch: -0.1841, r_shoulder_roll: -0.1602, r_elbow: 0.4409, l_hip_yaw: 0.0464,
    l_hip_roll: -0.0285, l_hip_pitch: 0.2658, l_knee: 0.6829, l_ankle_pitch: 0.4443, l_ankle_roll: 0.033, r_hip_yaw: 0.0484, r_hip_roll: 0.0449, r_hip_pitch: 0.3879, r_knee: 0.6988, r_ankle_pitch: 0.3381,
    r_ankle_roll: -0.0404}
- beat: 9.875
  pose: {head_pan: -0.0083, head_tilt: -0.3683, l_shoulder_pitch: -0.1908, l_shoulder_roll: 0.1702, l_elbow: 0.3192, r_shoulder_pitch: -0.1701, r_shoulder_roll: -0.1678, r_elbow: 0.4534, l_hip_yaw: 0.0405,
    l_hip_roll: -0.0424, l_hip_pitch: 0.2629, l_knee: 0.674, l_ankle_pitch: 0.4379, l_ankle_roll: 0.0379, r_hip_yaw: 0.0425, r_hip_roll: 0.0312, r_hip_pitch: 0.3923, r_knee: 0.7088, r_ankle_pitch: 0.3433,
    r_ankle_roll: -0.0356}
- beat: 10
  pose: {head_pan: -0.0091, head_tilt: -0.3731, l_shoulder_pitch: -0.1814, l_shoulder_roll: 0.1637, l_elbow: 0.3491, r_shoulder_pitch: -0.1572, r_shoulder_roll: -0.1806, r_elbow: 0.4645, l_hip_yaw: 0.0374,
    l_hip_roll: -0.0574, l_hip_pitch: 0.2617, l_knee: 0.6641, l_ankle_pitch: 0.4305, l_ankle_roll: 0.0432, r_hip_yaw: 0.0395, r_hip_roll: 0.0161, r_hip_pitch: 0.4001, r_knee: 0.719, r_ankle_pitch: 0.347,
    r_ankle_roll: -0.0303}
- beat: 10.125
  pose: {head_pan: -0.01, head_tilt: -0.3755, l_shoulder_pitch: -0.1675, l_shoulder_roll: 0.1578, l_elbow: 0.387, r_shoulder_pitch: -0.1452, r_shoulder_roll: -0.1921, r_elbow: 0.4738, l_hip_yaw: 0.0379,
    l_hip_roll: -0.0713, l_hip_pitch: 0.2643, l_knee: 0.6545, l_ankle_pitch: 0.4225, l_ankle_roll: 0.048, r_hip_yaw: 0.0402, r_hip_roll: 0.0021, r_hip_pitch: 0.4117, r_knee: 0.727, r_ankle_pitch: 0.3475,
    r_ankle_roll: -0.0254}
- beat: 10.25
  pose: {head_pan: -0.0112, head_tilt: -0.376, l_shoulder_pitch: -0.152, l_shoulder_roll: 0.1548, l_elbow: 0.4305, r_shoulder_pitch: -0.1352, r_shoulder_roll: -0.1975, r_elbow: 0.479, l_hip_yaw: 0.0391,
    l_hip_roll: -0.083, l_hip_pitch: 0.2695, l_knee: 0.6461, l_ankle_pitch: 0.4145, l_ankle_roll: 0.0519, r_hip_yaw: 0.0419, r_hip_roll: -0.0099, r_hip_pitch: 0.4247, r_knee: 0.7329, r_ankle_pitch: 0.346,
    r_ankle_roll: -0.0213}
- beat: 10.375
  pose: {head_pan: -0.0119, head_tilt: -0.3766, l_shoulder_pitch: -0.1395, l_shoulder_roll: 0.1551, l_elbow: 0.4792, r_shoulder_pitch: -0.1282, r_shoulder_roll: -0.1984, r_elbow: 0.4793, l_hip_yaw: 0.0406,
    l_hip_roll: -0.0934, l_hip_pitch: 0.275, l_knee: 0.6384, l_ankle_pitch: 0.4072, l_ankle_roll: 0.0552, r_hip_yaw: 0.0438, r_hip_roll: -0.0205, r_hip_pitch: 0.4373, r_knee: 0.7379, r_ankle_pitch: 0.3442,
    r_ankle_roll: -0.0178}
- beat: 10.5
  pose: {head_pan: -0.0115, head_tilt: -0.3783, l_shoulder_pitch: -0.1328, l_shoulder_roll: 0.1577, l_elbow: 0.5342, r_shoulder_pitch: -0.1224, r_shoulder_roll: -0.1979, r_elbow: 0.4759, l_hip_yaw: 0.0438,
    l_hip_roll: -0.103, l_hip_pitch: 0.2801, l_knee: 0.6313, l_ankle_pitch: 0.4007, l_ankle_roll: 0.0581, r_hip_yaw: 0.0474, r_hip_roll: -0.0304, r_hip_pitch: 0.4497, r_knee: 0.7425, r_ankle_pitch: 0.3422,
    r_ankle_roll: -0.0146}
- beat: 10.625
  pose: {head_pan: -0.0103, head_tilt: -0.3805, l_shoulder_pitch: -0.1302, l_shoulder_roll: 0.1611, l_elbow: 0.5911, r_shoulder_pitch: -0.1161, r_shoulder_roll: -0.1983, r_elbow: 0.4719, l_hip_yaw: 0.0488,
    l_hip_roll: -0.1107, l_hip_pitch: 0.286, l_knee: 0.6254, l_ankle_pitch: 0.3952, l_ankle_roll: 0.0604, r_hip_yaw: 0.0529, r_hip_roll: -0.0384, r_hip_pitch: 0.462, r_knee: 0.7452, r_ankle_pitch: 0.3387,
    r_ankle_roll: -0.012}
- beat: 10.75
  pose: {head_pan: -0.0097, head_tilt: -0.3819, l_shoulder_pitch: -0.1278, l_shoulder_roll: 0.1642, l_elbow: 0.6401, r_shoulder_pitch: -0.112, r_shoulder_roll: -0.1997, r_elbow: 0.4705, l_hip_yaw: 0.0541,
    l_hip_roll: -0.1154, l_hip_pitch: 0.2931, l_knee: 0.6214, l_ankle_pitch: 0.3906, l_ankle_roll: 0.0618, r_hip_yaw: 0.0586, r_hip_roll: -0.0433, r_hip_pitch: 0.4732, r_knee: 0.7451, r_ankle_pitch: 0.3339,
    r_ankle_roll: -0.0104}
- beat: 10.875
  pose: {head_pan: -0.0105, head_tilt: -0.3824, l_shoulder_pitch: -0.1257, l_shoulder_roll: 0.1667, l_elbow: 0.677, r_shoulder_pitch: -0.1131, r_shoulder_roll: -0.201, r_elbow: 0.4679, l_hip_yaw: 0.0589,
    l_hip_roll: -0.1175, l_hip_pitch: 0.3008, l_knee: 0.619, l_ankle_pitch: 0.387, l_ankle_roll: 0.0624, r_hip_yaw: 0.0638, r_hip_roll: -0.0457, r_hip_pitch: 0.483, r_knee: 0.7429, r_ankle_pitch: 0.3283,
    r_ankle_roll: -0.0096}
- beat: 11
  pose: {head_pan: -0.0122, head_tilt: -0.3827, l_shoulder_pitch: -0.1253, l_shoulder_roll: 0.1686, l_elbow: 0.7044, r_shoulder_pitch: -0.1198, r_shoulder_roll: -0.2009, r_elbow: 0.4583, l_hip_yaw: 0.0629,
    l_hip_roll: -0.1183, l_hip_pitch: 0.3089, l_knee: 0.6172, l_ankle_pitch: 0.3839, l_ankle_roll: 0.0625, r_hip_yaw: 0.0683, r_hip_roll: -0.0467, r_hip_pitch: 0.4919, r_knee: 0.7395, r_ankle_pitch: 0.3227,
    r_ankle_roll: -0.0093}
- beat: 11.125
  pose: {head_pan: -0.0144, head_tilt: -0.3832, l_shoulder_pitch: -0.1271, l_shoulder_roll: 0.1702, l_elbow: 0.724, r_shoulder_pitch: -0.1307, r_shoulder_roll: -0.1988, r_elbow: 0.4419, l_hip_yaw: 0.0658,
    l_hip_roll: -0.1191, l_hip_pitch: 0.317, l_knee: 0.6153, l_ankle_pitch: 0.3809, l_ankle_roll: 0.0626, r_hip_yaw: 0.0717, r_hip_roll: -0.0476, r_hip_pitch: 0.5006, r_knee: 0.7361, r_ankle_pitch: 0.3176,
    r_ankle_roll: -0.0091}
- beat: 11.25
  pose: {head_pan: -0.0168, head_tilt: -0.3842, l_shoulder_pitch: -0.13, l_shoulder_roll: 0.1719, l_elbow: 0.7346, r_shoulder_pitch: -0.1424, r_shoulder_roll: -0.1959, r_elbow: 0.4277, l_hip_yaw: 0.0676,
    l_hip_roll: -0.1207, l_hip_pitch: 0.324, l_knee: 0.6129, l_ankle_pitch: 0.3778, l_ankle_roll: 0.063, r_hip_yaw: 0.074, r_hip_roll: -0.0494, r_hip_pitch: 0.5086, r_knee: 0.7339, r_ankle_pitch: 0.3136,
    r_ankle_roll: -0.0086}
- beat: 11.375
  pose: {head_pan: -0.0187, head_tilt: -0.3856, l_shoulder_pitch: -0.1323, l_shoulder_roll: 0.1742, l_elbow: 0.7353, r_shoulder_pitch: -0.1522, r_shoulder_roll: -0.1929, r_elbow: 0.4208, l_hip_yaw: 0.0691,
    l_hip_roll: -0.1234, l_hip_pitch: 0.329, l_knee: 0.6102, l_ankle_pitch: 0.3749, l_ankle_roll: 0.0637, r_hip_yaw: 0.0758, r_hip_roll: -0.0523, r_hip_pitch: 0.5156, r_knee: 0.7335, r_ankle_pitch: 0.3111,
    r_ankle_roll: -0.0077}
- beat: 11.5
  pose: {head_pan: -0.0198, head_tilt: -0.3874, l_shoulder_pitch: -0.1323, l_shoulder_roll: 0.1765, l_elbow: 0.7248, r_shoulder_pitch: -0.1589, r_shoulder_roll: -0.19, r_elbow: 0.4202, l_hip_yaw: 0.07,
    l_hip_roll: -0.127, l_hip_pitch: 0.3316, l_knee: 0.6072, l_ankle_pitch: 0.3726, l_ankle_roll: 0.0646, r_hip_yaw: 0.0769, r_hip_roll: -0.0561, r_hip_pitch: 0.5209, r_knee: 0.7348, r_ankle_pitch: 0.3103,
    r_ankle_roll: -0.0066}
- beat: 11.625
  pose: {head_pan: -0.0203, head_tilt: -0.3893, l_shoulder_pitch: -0.1305, l_shoulder_roll: 0.1764, l_elbow: 0.6978, r_shoulder_pitch: -0.1628, r_shoulder_roll: -0.1875, r_elbow: 0.4224, l_hip_yaw: 0.0701,
    l_hip_roll: -0.1314, l_hip_pitch: 0.3317, l_knee: 0.6041, l_ankle_pitch: 0.3708, l_ankle_roll: 0.0659, r_hip_yaw: 0.0771, r_hip_roll: -0.0606, r_hip_pitch: 0.5243, r_knee: 0.7381, r_ankle_pitch: 0.3114,
    r_ankle_roll: -0.0053}
- beat: 11.75
  pose: {head_pan: -0.0204, head_tilt: -0.3908, l_shoulder_pitch: -0.1302, l_shoulder_roll: 0.1727, l_elbow: 0.6538, r_shoulder_pitch: -0.1658, r_shoulder_roll: -0.1862, r_elbow: 0.4244, l_hip_yaw: 0.0696,
    l_hip_roll: -0.1363, l_hip_pitch: 0.33, l_knee: 0.601, l_ankle_pitch: 0.3695, l_ankle_roll: 0.0674, r_hip_yaw: 0.0766, r_hip_roll: -0.0656, r_hip_pitch: 0.5264, r_knee: 0.7425, r_ankle_pitch: 0.314,
    r_ankle_roll: -0.0036}
- beat: 11.875
  pose: {head_pan: -0.0202, head_tilt: -0.3917, l_shoulder_pitch: -0.1329, l_shoulder_roll: 0.1665, l_elbow: 0.6015, r_shoulder_pitch: -0.1693, r_shoulder_roll: -0.1863, r_elbow: 0.4261, l_hip_yaw: 0.0688,
    l_hip_roll: -0.1415, l_hip_pitch: 0.3277, l_knee: 0.5977, l_ankle_pitch: 0.3685, l_ankle_roll: 0.0691, r_hip_yaw: 0.0757, r_hip_roll: -0.0709, r_hip_pitch: 0.528, r_knee: 0.7475, r_ankle_pitch: 0.3173,
    r_ankle_roll: -0.0018}
- beat: 12
  pose: {head_pan: -0.0199, head_tilt: -0.3915, l_shoulder_pitch: -0.1373, l_shoulder_roll: 0.1597, l_elbow: 0.5519, r_shoulder_pitch: -0.1732, r_shoulder_roll: -0.1875, r_elbow: 0.4276, l_hip_yaw: 0.0678,
    l_hip_roll: -0.1464, l_hip_pitch: 0.3253, l_knee: 0.5947, l_ankle_pitch: 0.3677, l_ankle_roll: 0.0707, r_hip_yaw: 0.0747, r_hip_roll: -0.076, r_hip_pitch: 0.5294, r_knee: 0.7524, r_ankle_pitch: 0.3206,
    r_ankle_roll: -0.0001}
- beat: 12.125
  pose: {head_pan: -0.0198, head_tilt: -0.3905, l_shoulder_pitch: -0.1425, l_shoulder_roll: 0.1542, l_elbow: 0.5135, r_shoulder_pitch: -0.1766, r_shoulder_roll: -0.19, r_elbow: 0.4267, l_hip_yaw: 0.0666,
    l_hip_roll: -0.1506, l_hip_pitch: 0.3231, l_knee: 0.5922, l_ankle_pitch: 0.3671, l_ankle_roll: 0.0721, r_hip_yaw: 0.0736, r_hip_roll: -0.0803, r_hip_pitch: 0.5302, r_knee: 0.7567, r_ankle_pitch: 0.3237,
    r_ankle_roll: 0.0015}
- beat: 12.25
  pose: {head_pan: -0.0198, head_tilt: -0.3894, l_shoulder_pitch: -0.1485, l_shoulder_roll: 0.1512, l_elbow: 0.4867, r_shoulder_pitch: -0.1796, r_shoulder_roll: -0.1933, r_elbow: 0.4225, l_hip_yaw: 0.0651,
    l_hip_roll: -0.1539, l_hip_pitch: 0.3209, l_knee: 0.5903, l_ankle_pitch: 0.3668, l_ankle_roll: 0.0732, r_hip_yaw: 0.072, r_hip_roll: -0.0837, r_hip_pitch: 0.5303, r_knee: 0.7604, r_ankle_pitch: 0.3266,
    r_ankle_roll: 0.0027}
- beat: 12.375
  pose: {head_pan: -0.0199, head_tilt: -0.3887, l_shoulder_pitch: -0.154, l_shoulder_roll: 0.1518, l_elbow: 0.4708, r_shoulder_pitch: -0.183, r_shoulder_roll: -0.1973, r_elbow: 0.4176, l_hip_yaw: 0.0626,
    l_hip_roll: -0.1565, l_hip_pitch: 0.3188, l_knee: 0.5888, l_ankle_pitch: 0.3666, l_ankle_roll: 0.0741, r_hip_yaw: 0.0695, r_hip_roll: -0.0863, r_hip_pitch: 0.5298, r_knee: 0.7637, r_ankle_pitch: 0.3296,
    r_ankle_roll: 0.0036}
- beat: 12.5
  pose: {head_pan: -0.0192, head_tilt: -0.3889, l_shoulder_pitch: -0.1565, l_shoulder_roll: 0.1564, l_elbow: 0.4661, r_shoulder_pitch: -0.1863, r_shoulder_roll: -0.2022, r_elbow: 0.4142, l_hip_yaw: 0.0592,
    l_hip_roll: -0.1588, l_hip_pitch: 0.3164, l_knee: 0.5876, l_ankle_pitch: 0.3663, l_ankle_roll: 0.0749, r_hip_yaw: 0.0659, r_hip_roll: -0.0886, r_hip_pitch: 0.5284, r_knee: 0.7671, r_ankle_pitch: 0.3328,
    r_ankle_roll: 0.0044}
- beat: 12.625
  pose: {head_pan: -0.0169, head_tilt: -0.3903, l_shoulder_pitch: -0.1549, l_shoulder_roll: 0.1635, l_elbow: 0.4721, r_shoulder_pitch: -0.1866, r_shoulder_roll: -0.2075, r_elbow: 0.4126, l_hip_yaw: 0.0552,
    l_hip_roll: -0.1608, l_hip_pitch: 0.3133, l_knee: 0.587, l_ankle_pitch: 0.3662, l_ankle_roll: 0.0755, r_hip_yaw: 0.0618, r_hip_roll: -0.0905, r_hip_pitch: 0.526, r_knee: 0.7706, r_ankle_pitch: 0.3363,
    r_ankle_roll: 0.005}
- beat: 12.75
  pose: {head_pan: -0.0126, head_tilt: -0.3915, l_shoulder_pitch: -0.152, l_shoulder_roll: 0.1699, l_elbow: 0.4854, r_shoulder_pitch: -0.1825, r_shoulder_roll: -0.2124, r_elbow: 0.4145, l_hip_yaw: 0.0515,
    l_hip_roll: -0.1615, l_hip_pitch: 0.3104, l_knee: 0.5871, l_ankle_pitch: 0.3664, l_ankle_roll: 0.0758, r_hip_yaw: 0.0579, r_hip_roll: -0.0912, r_hip_pitch: 0.5229, r_knee: 0.7731, r_ankle_pitch: 0.3391,
    r_ankle_roll: 0.0052}
- beat: 12.875
  pose: {head_pan: -0.0074, head_tilt: -0.3907, l_shoulder_pitch: -0.1501, l_shoulder_roll: 0.1742, l_elbow: 0.5044, r_shoulder_pitch: -0.177, r_shoulder_roll: -0.2168, r_elbow: 0.4245, l_hip_yaw: 0.0477,
    l_hip_roll: -0.1606, l_hip_pitch: 0.3089, l_knee: 0.5881, l_ankle_pitch: 0.3667, l_ankle_roll: 0.0756, r_hip_yaw: 0.0539, r_hip_roll: -0.0901, r_hip_pitch: 0.5196, r_knee: 0.7736, r_ankle_pitch: 0.3407,
    r_ankle_roll: 0.0049}
- beat: 13
  pose: {head_pan: -0.003, head_tilt: -0.3874, l_shoulder_pitch: -0.149, l_shoulder_roll: 0.1771, l_elbow: 0.5303, r_shoulder_pitch: -0.1746, r_shoulder_roll: -0.2207, r_elbow: 0.4446, l_hip_yaw: 0.0426,
    l_hip_roll: -0.1579, l_hip_pitch: 0.3094, l_knee: 0.5899, l_ankle_pitch: 0.3667, l_ankle_roll: 0.0749, r_hip_yaw: 0.0487, r_hip_roll: -0.0872, r_hip_pitch: 0.5165, r_knee: 0.772, r_ankle_pitch: 0.3409,
    r_ankle_roll: 0.004}
- beat: 13.125
  pose: {head_pan: -0.0, head_tilt: -0.3821, l_shoulder_pitch: -0.1486, l_shoulder_roll: 0.179, l_elbow: 0.5675, r_shoulder_pitch: -0.1787, r_shoulder_roll: -0.2244, r_elbow: 0.4684, l_hip_yaw: 0.0342,
    l_hip_roll: -0.1539, l_hip_pitch: 0.3115, l_knee: 0.592, l_ankle_pitch: 0.366, l_ankle_roll: 0.0739, r_hip_yaw: 0.0403, r_hip_roll: -0.083, r_hip_pitch: 0.513, r_knee: 0.7692, r_ankle_pitch: 0.3409,
    r_ankle_roll: 0.0027}
- beat: 13.25
  pose: {head_pan: 0.0021, head_tilt: -0.3765, l_shoulder_pitch: -0.1507, l_shoulder_roll: 0.1796, l_elbow: 0.6167, r_shoulder_pitch: -0.1874, r_shoulder_roll: -0.2276, r_elbow: 0.4848, l_hip_yaw: 0.0219,
    l_hip_roll: -0.15, l_hip_pitch: 0.314, l_knee: 0.594, l_ankle_pitch: 0.3648, l_ankle_roll: 0.073, r_hip_yaw: 0.028, r_hip_roll: -0.0788, r_hip_pitch: 0.5088, r_knee: 0.7668, r_ankle_pitch: 0.3421, r_ankle_roll: 0.0015}
- beat: 13.375
  pose: {head_pan: 0.0047, head_tilt: -0.3719, l_shoulder_pitch: -0.1565, l_shoulder_roll: 0.1781, l_elbow: 0.6724, r_shoulder_pitch: -0.1962, r_shoulder_roll: -0.2294, r_elbow: 0.4892, l_hip_yaw: 0.0072,
    l_hip_roll: -0.1466, l_hip_pitch: 0.3159, l_knee: 0.5957, l_ankle_pitch: 0.3634, l_ankle_roll: 0.0722, r_hip_yaw: 0.0132, r_hip_roll: -0.0752, r_hip_pitch: 0.5036, r_knee: 0.7652, r_ankle_pitch: 0.3445,
    r_ankle_roll: 0.0006}
- beat: 13.5
  pose: {head_pan: 0.0081, head_tilt: -0.3685, l_shoulder_pitch: -0.1639, l_shoulder_roll: 0.1747, l_elbow: 0.7246, r_shoulder_pitch: -0.2, r_shoulder_roll: -0.2285, r_elbow: 0.479, l_hip_yaw: -0.0079,
    l_hip_roll: -0.1434, l_hip_pitch: 0.3168, l_knee: 0.5974, l_ankle_pitch: 0.3624, l_ankle_roll: 0.0715, r_hip_yaw: -0.002, r_hip_roll: -0.0719, r_hip_pitch: 0.4977, r_knee: 0.7642, r_ankle_pitch: 0.3477,
    r_ankle_roll: -0.0003}
- beat: 13.625
  pose: {head_pan: 0.012, head_tilt: -0.365, l_shoulder_pitch: -0.169, l_shoulder_roll: 0.1712, l_elbow: 0.7606, r_shoulder_pitch: -0.1933, r_shoulder_roll: -0.2241, r_elbow: 0.4501, l_hip_yaw: -0.0221,
    l_hip_roll: -0.1397, l_hip_pitch: 0.3172, l_knee: 0.5997, l_ankle_pitch: 0.3619, l_ankle_roll: 0.0705, r_hip_yaw: -0.0164, r_hip_roll: -0.0681, r_hip_pitch: 0.491, r_knee: 0.7629, r_ankle_pitch: 0.3507,
    r_ankle_roll: -0.0013}
- beat: 13.75
  pose: {head_pan: 0.0159, head_tilt: -0.3612, l_shoulder_pitch: -0.1711, l_shoulder_roll: 0.1706, l_elbow: 0.7755, r_shoulder_pitch: -0.1794, r_shoulder_roll: -0.2186, r_elbow: 0.4109, l_hip_yaw: -0.0354,
    l_hip_roll: -0.1351, l_hip_pitch: 0.3173, l_knee: 0.6027, l_ankle_pitch: 0.3621, l_ankle_roll: 0.0691, r_hip_yaw: -0.0299, r_hip_roll: -0.0634, r_hip_pitch: 0.4836, r_knee: 0.7609, r_ankle_pitch: 0.3534,
    r_ankle_roll: -0.0028}
- beat: 13.875
  pose: {head_pan: 0.0198, head_tilt: -0.3585, l_shoulder_pitch: -0.1722, l_shoulder_roll: 0.174, l_elbow: 0.7696, r_shoulder_pitch: -0.1684, r_shoulder_roll: -0.2142, r_elbow: 0.3795, l_hip_yaw: -0.0479,
    l_hip_roll: -0.1302, l_hip_pitch: 0.3161, l_knee: 0.6062, l_ankle_pitch: 0.3632, l_ankle_roll: 0.0675, r_hip_yaw: -0.0426, r_hip_roll: -0.0585, r_hip_pitch: 0.475, r_knee: 0.7589, r_ankle_pitch: 0.3565,
    r_ankle_roll: -0.0044}
- beat: 14
  pose: {head_pan: 0.0225, head_tilt: -0.3584, l_shoulder_pitch: -0.1716, l_shoulder_roll: 0.1801, l_elbow: 0.7453, r_shoulder_pitch: -0.1679, r_shoulder_roll: -0.2119, r_elbow: 0.367, l_hip_yaw: -0.0602,
    l_hip_roll: -0.1254, l_hip_pitch: 0.3136, l_knee: 0.61, l_ankle_pitch: 0.3651, l_ankle_roll: 0.0659, r_hip_yaw: -0.0553, r_hip_roll: -0.0538, r_hip_pitch: 0.4651, r_knee: 0.7573, r_ankle_pitch: 0.3605,
    r_ankle_roll: -0.0059}
- beat: 14.125
  pose: {head_pan: 0.0229, head_tilt: -0.3596, l_shoulder_pitch: -0.1671, l_shoulder_roll: 0.1854, l_elbow: 0.7094, r_shoulder_pitch: -0.1756, r_shoulder_roll: -0.2112, r_elbow: 0.3676, l_hip_yaw: -0.0739,
    l_hip_roll: -0.1206, l_hip_pitch: 0.3113, l_knee: 0.6139, l_ankle_pitch: 0.3669, l_ankle_roll: 0.0643, r_hip_yaw: -0.0693, r_hip_roll: -0.0492, r_hip_pitch: 0.4548, r_knee: 0.7555, r_ankle_pitch: 0.3646,
    r_ankle_roll: -0.0073}
- beat: 14.25
  pose: {head_pan: 0.0218, head_tilt: -0.3596, l_shoulder_pitch: -0.1606, l_shoulder_roll: 0.187, l_elbow: 0.6708, r_shoulder_pitch: -0.1807, r_shoulder_roll: -0.2112, r_elbow: 0.3686, l_hip_yaw: -0.088,
    l_hip_roll: -0.116, l_hip_pitch: 0.3114, l_knee: 0.6172, l_ankle_pitch: 0.3675, l_ankle_roll: 0.0628, r_hip_yaw: -0.0836, r_hip_roll: -0.0447, r_hip_pitch: 0.4468, r_knee: 0.7531, r_ankle_pitch: 0.3676,
    r_ankle_roll: -0.0085}
- beat: 14.375
  pose: {head_pan: 0.0204, head_tilt: -0.3581, l_shoulder_pitch: -0.1554, l_shoulder_roll: 0.1853, l_elbow: 0.6321, r_shoulder_pitch: -0.1801, r_shoulder_roll: -0.2109, r_elbow: 0.3695, l_hip_yaw: -0.0999,
    l_hip_roll: -0.1117, l_hip_pitch: 0.3132, l_knee: 0.6199, l_ankle_pitch: 0.3673, l_ankle_roll: 0.0615, r_hip_yaw: -0.0956, r_hip_roll: -0.0407, r_hip_pitch: 0.4415, r_knee: 0.7502, r_ankle_pitch: 0.369,
    r_ankle_roll: -0.0095}
- beat: 14.5
  pose: {head_pan: 0.0196, head_tilt: -0.3561, l_shoulder_pitch: -0.1529, l_shoulder_roll: 0.1838, l_elbow: 0.5965, r_shoulder_pitch: -0.1751, r_shoulder_roll: -0.2086, r_elbow: 0.3692, l_hip_yaw: -0.1086,
    l_hip_roll: -0.1076, l_hip_pitch: 0.3151, l_knee: 0.6223, l_ankle_pitch: 0.3673, l_ankle_roll: 0.0602, r_hip_yaw: -0.1043, r_hip_roll: -0.0369, r_hip_pitch: 0.4376, r_knee: 0.7473, r_ankle_pitch: 0.3695,
    r_ankle_roll: -0.0106}
- beat: 14.625
  pose: {head_pan: 0.0193, head_tilt: -0.3545, l_shoulder_pitch: -0.1512, l_shoulder_roll: 0.1864, l_elbow: 0.5675, r_shoulder_pitch: -0.1644, r_shoulder_roll: -0.2029, r_elbow: 0.3591, l_hip_yaw: -0.115,
    l_hip_roll: -0.1033, l_hip_pitch: 0.316, l_knee: 0.6252, l_ankle_pitch: 0.3681, l_ankle_roll: 0.0587, r_hip_yaw: -0.1108, r_hip_roll: -0.0327, r_hip_pitch: 0.4332, r_knee: 0.7444, r_ankle_pitch: 0.3698,
    r_ankle_roll: -0.012}
- beat: 14.75
  pose: {head_pan: 0.0196, head_tilt: -0.353, l_shoulder_pitch: -0.1477, l_shoulder_roll: 0.1925, l_elbow: 0.5388, r_shoulder_pitch: -0.15, r_shoulder_roll: -0.1947, r_elbow: 0.3419, l_hip_yaw: -0.12, l_hip_roll: -0.0983,
    l_hip_pitch: 0.316, l_knee: 0.6287, l_ankle_pitch: 0.3697, l_ankle_roll: 0.0568, r_hip_yaw: -0.116, r_hip_roll: -0.0278, r_hip_pitch: 0.4279, r_knee: 0.7412, r_ankle_pitch: 0.37, r_ankle_roll: -0.0138}
- beat: 14.875
  pose: {head_pan: 0.0205, head_tilt: -0.3514, l_shoulder_pitch: -0.1423, l_shoulder_roll: 0.1987, l_elbow: 0.5048, r_shoulder_pitch: -0.1382, r_shoulder_roll: -0.1861, r_elbow: 0.3319, l_hip_yaw: -0.1235,
    l_hip_roll: -0.0927, l_hip_pitch: 0.3159, l_knee: 0.6328, l_ankle_pitch: 0.372, l_ankle_roll: 0.0546, r_hip_yaw: -0.1196, r_hip_roll: -0.0222, r_hip_pitch: 0.4225, r_knee: 0.7374, r_ankle_pitch: 0.3697,
    r_ankle_roll: -0.0159}
- beat: 15
  pose: {head_pan: 0.0217, head_tilt: -0.3501, l_shoulder_pitch: -0.1361, l_shoulder_roll: 0.2027, l_elbow: 0.4697, r_shoulder_pitch: -0.1297, r_shoulder_roll: -0.1786, r_elbow: 0.3318, l_hip_yaw: -0.1246,
    l_hip_roll: -0.0867, l_hip_pitch: 0.3157, l_knee: 0.6372, l_ankle_pitch: 0.3747, l_ankle_roll: 0.0525, r_hip_yaw: -0.1209, r_hip_roll: -0.0162, r_hip_pitch: 0.4175, r_knee: 0.7332, r_ankle_pitch: 0.3687,
    r_ankle_roll: -0.0181}
- beat: 15.125
  pose: {head_pan: 0.0232, head_tilt: -0.3491, l_shoulder_pitch: -0.1297, l_shoulder_roll: 0.2042, l_elbow: 0.4415, r_shoulder_pitch: -0.118, r_shoulder_roll: -0.1723, r_elbow: 0.329, l_hip_yaw: -0.1234,
    l_hip_roll: -0.0808, l_hip_pitch: 0.3151, l_knee: 0.6417, l_ankle_pitch: 0.3778, l_ankle_roll: 0.0504, r_hip_yaw: -0.1198, r_hip_roll: -0.0102, r_hip_pitch: 0.4129, r_knee: 0.7291, r_ankle_pitch: 0.3672,
    r_ankle_roll: -0.0203}
- beat: 15.25
  pose: {head_pan: 0.0245, head_tilt: -0.3484, l_shoulder_pitch: -0.1236, l_shoulder_roll: 0.2042, l_elbow: 0.4217, r_shoulder_pitch: -0.1026, r_shoulder_roll: -0.1669, r_elbow: 0.3175, l_hip_yaw: -0.1211,
    l_hip_roll: -0.0755, l_hip_pitch: 0.314, l_knee: 0.6461, l_ankle_pitch: 0.381, l_ankle_roll: 0.0486, r_hip_yaw: -0.1176, r_hip_roll: -0.0047, r_hip_pitch: 0.4084, r_knee: 0.7253, r_ankle_pitch: 0.3657,
    r_ankle_roll: -0.0223}
- beat: 15.375
  pose: {head_pan: 0.0255, head_tilt: -0.3477, l_shoulder_pitch: -0.1191, l_shoulder_roll: 0.2038, l_elbow: 0.4098, r_shoulder_pitch: -0.0905, r_shoulder_roll: -0.163, r_elbow: 0.3059, l_hip_yaw: -0.1187,
    l_hip_roll: -0.0706, l_hip_pitch: 0.3124, l_knee: 0.6503, l_ankle_pitch: 0.3844, l_ankle_roll: 0.047, r_hip_yaw: -0.1154, r_hip_roll: 0.0004, r_hip_pitch: 0.4039, r_knee: 0.722, r_ankle_pitch: 0.3645,
    r_ankle_roll: -0.0241}
- beat: 15.5
  pose: {head_pan: 0.0261, head_tilt: -0.3473, l_shoulder_pitch: -0.1166, l_shoulder_roll: 0.2035, l_elbow: 0.4048, r_shoulder_pitch: -0.0853, r_shoulder_roll: -0.1613, r_elbow: 0.3013, l_hip_yaw: -0.1165,
    l_hip_roll: -0.0663, l_hip_pitch: 0.3105, l_knee: 0.6542, l_ankle_pitch: 0.3877, l_ankle_roll: 0.0456, r_hip_yaw: -0.1134, r_hip_roll: 0.0049, r_hip_pitch: 0.3993, r_knee: 0.7192, r_ankle_pitch: 0.3638,
    r_ankle_roll: -0.0256}
- beat: 15.625
  pose: {head_pan: 0.0263, head_tilt: -0.3472, l_shoulder_pitch: -0.1146, l_shoulder_roll: 0.2031, l_elbow: 0.4026, r_shoulder_pitch: -0.0853, r_shoulder_roll: -0.1617, r_elbow: 0.3021, l_hip_yaw: -0.1144,
    l_hip_roll: -0.0623, l_hip_pitch: 0.3088, l_knee: 0.6579, l_ankle_pitch: 0.3908, l_ankle_roll: 0.0444, r_hip_yaw: -0.1115, r_hip_roll: 0.009, r_hip_pitch: 0.3951, r_knee: 0.7167, r_ankle_pitch: 0.3632,
    r_ankle_roll: -0.027}
- beat: 15.75
  pose: {head_pan: 0.026, head_tilt: -0.3472, l_shoulder_pitch: -0.1111, l_shoulder_roll: 0.2026, l_elbow: 0.3981, r_shoulder_pitch: -0.0863, r_shoulder_roll: -0.1624, r_elbow: 0.3012, l_hip_yaw: -0.1122,
    l_hip_roll: -0.0579, l_hip_pitch: 0.3073, l_knee: 0.6617, l_ankle_pitch: 0.3941, l_ankle_roll: 0.043, r_hip_yaw: -0.1094, r_hip_roll: 0.0135, r_hip_pitch: 0.391, r_knee: 0.7138, r_ankle_pitch: 0.3624,
    r_ankle_roll: -0.0284}
- beat: 15.875
  pose: {head_pan: 0.0255, head_tilt: -0.3471, l_shoulder_pitch: -0.1066, l_shoulder_roll: 0.2019, l_elbow: 0.392, r_shoulder_pitch: -0.0869, r_shoulder_roll: -0.163, r_elbow: 0.2963, l_hip_yaw: -0.1098,
    l_hip_roll: -0.0531, l_hip_pitch: 0.3058, l_knee: 0.666, l_ankle_pitch: 0.3976, l_ankle_roll: 0.0415, r_hip_yaw: -0.1071, r_hip_roll: 0.0185, r_hip_pitch: 0.3866, r_knee: 0.7106, r_ankle_pitch: 0.3614,
    r_ankle_roll: -0.0301}
- beat: 16
  pose: {head_pan: 0.0252, head_tilt: -0.347, l_shoulder_pitch: -0.1031, l_shoulder_roll: 0.2011, l_elbow: 0.3893, r_shoulder_pitch: -0.0876, r_shoulder_roll: -0.164, r_elbow: 0.2899, l_hip_yaw: -0.1074,
    l_hip_roll: -0.0482, l_hip_pitch: 0.3041, l_knee: 0.6703, l_ankle_pitch: 0.4013, l_ankle_roll: 0.0401, r_hip_yaw: -0.1049, r_hip_roll: 0.0234, r_hip_pitch: 0.382, r_knee: 0.7075, r_ankle_pitch: 0.3606,
    r_ankle_roll: -0.0317}
