# ROBOTIS OP3: its public joint names (op3_name), servo IDs 1-20 and 2 Mbps bus.
# Directions and offsets must come from your robot's own offset calibration.
# joint (this project's name) -> servo ID, model, direction (+1: servo and joint turn the same way),
# offset (rad: the joint angle at the servo's centre tick 2048).
port: /dev/ttyUSB0
baudrate: 2000000
protocol: 2.0
return_delay_time: 0          # x 2 us; the driver writes it at start-up
on_servo_error: stop_all      # or continue_without: drop a faulted servo and keep dancing
joints:
  r_shoulder_pitch: {id: 1, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_sho_pitch}
  l_shoulder_pitch: {id: 2, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_sho_pitch}
  r_shoulder_roll: {id: 3, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_sho_roll}
  l_shoulder_roll: {id: 4, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_sho_roll}
  r_elbow: {id: 5, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_el}
  l_elbow: {id: 6, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_el}
  r_hip_yaw: {id: 7, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_hip_yaw}
  l_hip_yaw: {id: 8, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_hip_yaw}
  r_hip_roll: {id: 9, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_hip_roll}
  l_hip_roll: {id: 10, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_hip_roll}
  r_hip_pitch: {id: 11, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_hip_pitch}
  l_hip_pitch: {id: 12, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_hip_pitch}
  r_knee: {id: 13, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_knee}
  l_knee: {id: 14, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_knee}
  r_ankle_pitch: {id: 15, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_ank_pitch}
  l_ankle_pitch: {id: 16, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_ank_pitch}
  r_ankle_roll: {id: 17, model: XM430-W350, direction: 1, offset: 0.0, op3_name: r_ank_roll}
  l_ankle_roll: {id: 18, model: XM430-W350, direction: 1, offset: 0.0, op3_name: l_ank_roll}
  head_pan: {id: 19, model: XM430-W350, direction: 1, offset: 0.0, op3_name: head_pan}
  head_tilt: {id: 20, model: XM430-W350, direction: 1, offset: 0.0, op3_name: head_tilt}
