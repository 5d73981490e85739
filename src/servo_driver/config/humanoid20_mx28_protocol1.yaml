# ROBOTIS DARwIn-OP style: humanoid20 on MX-28 servos with Protocol 1.0 firmware, 1 Mbps,
# IDs in the DARwIn-OP order (the same as the OP3's). The second profile of the driver: no sync
# read in Protocol 1.0, so each cycle reads the servos one by one (about 50 Hz with 20 servos;
# set the driver's control_rate to 50). AX-12A/AX-18A work the same way, for robots whose joints
# stay within the AX's 300 degrees (humanoid20's shoulders do not: the driver says so).
# joint (this project's name) -> servo ID, model, direction (+1: servo and joint turn the same way),
# offset (rad: the joint angle at the servo's centre tick, 2048 for MX, 512 for AX).
port: /dev/ttyUSB0
baudrate: 1000000
protocol: 1.0
return_delay_time: 0          # x 2 us; the driver writes it at start-up
on_servo_error: stop_all      # or continue_without: drop a faulted servo and keep dancing
joints:
  r_shoulder_pitch: {id: 1, model: MX-28, direction: 1, offset: 0.0}
  l_shoulder_pitch: {id: 2, model: MX-28, direction: 1, offset: 0.0}
  r_shoulder_roll: {id: 3, model: MX-28, direction: 1, offset: 0.0}
  l_shoulder_roll: {id: 4, model: MX-28, direction: 1, offset: 0.0}
  r_elbow: {id: 5, model: MX-28, direction: 1, offset: 0.0}
  l_elbow: {id: 6, model: MX-28, direction: 1, offset: 0.0}
  r_hip_yaw: {id: 7, model: MX-28, direction: 1, offset: 0.0}
  l_hip_yaw: {id: 8, model: MX-28, direction: 1, offset: 0.0}
  r_hip_roll: {id: 9, model: MX-28, direction: 1, offset: 0.0}
  l_hip_roll: {id: 10, model: MX-28, direction: 1, offset: 0.0}
  r_hip_pitch: {id: 11, model: MX-28, direction: 1, offset: 0.0}
  l_hip_pitch: {id: 12, model: MX-28, direction: 1, offset: 0.0}
  r_knee: {id: 13, model: MX-28, direction: 1, offset: 0.0}
  l_knee: {id: 14, model: MX-28, direction: 1, offset: 0.0}
  r_ankle_pitch: {id: 15, model: MX-28, direction: 1, offset: 0.0}
  l_ankle_pitch: {id: 16, model: MX-28, direction: 1, offset: 0.0}
  r_ankle_roll: {id: 17, model: MX-28, direction: 1, offset: 0.0}
  l_ankle_roll: {id: 18, model: MX-28, direction: 1, offset: 0.0}
  head_pan: {id: 19, model: MX-28, direction: 1, offset: 0.0}
  head_tilt: {id: 20, model: MX-28, direction: 1, offset: 0.0}
