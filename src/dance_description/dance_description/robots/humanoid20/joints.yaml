# humanoid20 joint table: the one place joint names, limits and the rest pose live.
# position limits (rad) are the planning limits, inside the MJCF ranges;
# velocity_limit = 70 % of the XM430-W350's 4.8 rad/s no-load speed at 12 V;
# acceleration_limit is what the executor's safety filter allows.
# mirror: the joint this one maps to when a move is mirrored left/right, and the sign.
robot: humanoid20
servo: XM430-W350
no_load_speed: 4.8          # rad/s
velocity_limit: 3.36        # rad/s, for every joint unless the joint says otherwise
acceleration_limit: 60.0    # rad/s^2
torso_body: torso
feet: [l_foot, r_foot]
joints:
  - {name: head_pan,         lower: -1.5, upper: 1.5, rest: 0.0,  mirror: head_pan,         sign: -1}
  - {name: head_tilt,        lower: -0.6, upper: 0.8, rest: 0.0,  mirror: head_tilt,        sign: 1}
  - {name: l_shoulder_pitch, lower: -2.9, upper: 2.9, rest: 0.0,  mirror: r_shoulder_pitch, sign: 1}
  - {name: l_shoulder_roll,  lower: -0.2, upper: 2.7, rest: 0.25, mirror: r_shoulder_roll,  sign: -1}
  - {name: l_elbow,          lower: 0.0,  upper: 2.4, rest: 0.5,  mirror: r_elbow,          sign: 1}
  - {name: r_shoulder_pitch, lower: -2.9, upper: 2.9, rest: 0.0,  mirror: l_shoulder_pitch, sign: 1}
  - {name: r_shoulder_roll,  lower: -2.7, upper: 0.2, rest: -0.25, mirror: l_shoulder_roll, sign: -1}
  - {name: r_elbow,          lower: 0.0,  upper: 2.4, rest: 0.5,  mirror: l_elbow,          sign: 1}
  - {name: l_hip_yaw,        lower: -0.8, upper: 0.8, rest: 0.0,  mirror: r_hip_yaw,        sign: -1}
  - {name: l_hip_roll,       lower: -0.4, upper: 0.7, rest: 0.0,  mirror: r_hip_roll,       sign: -1}
  - {name: l_hip_pitch,      lower: -0.9, upper: 1.7, rest: 0.35, mirror: r_hip_pitch,      sign: 1}
  - {name: l_knee,           lower: 0.0,  upper: 2.1, rest: 0.7,  mirror: r_knee,           sign: 1}
  - {name: l_ankle_pitch,    lower: -1.1, upper: 1.1, rest: 0.35, mirror: r_ankle_pitch,    sign: 1}
  - {name: l_ankle_roll,     lower: -0.5, upper: 0.5, rest: 0.0,  mirror: r_ankle_roll,     sign: -1}
  - {name: r_hip_yaw,        lower: -0.8, upper: 0.8, rest: 0.0,  mirror: l_hip_yaw,        sign: -1}
  - {name: r_hip_roll,       lower: -0.7, upper: 0.4, rest: 0.0,  mirror: l_hip_roll,       sign: -1}
  - {name: r_hip_pitch,      lower: -0.9, upper: 1.7, rest: 0.35, mirror: l_hip_pitch,      sign: 1}
  - {name: r_knee,           lower: 0.0,  upper: 2.1, rest: 0.7,  mirror: l_knee,           sign: 1}
  - {name: r_ankle_pitch,    lower: -1.1, upper: 1.1, rest: 0.35, mirror: l_ankle_pitch,    sign: 1}
  - {name: r_ankle_roll,     lower: -0.5, upper: 0.5, rest: 0.0,  mirror: l_ankle_roll,     sign: -1}
