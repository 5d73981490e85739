# humanoid20 on XM430-W350 servos, IDs in the OP3 order
# joint (this project's name) -> servo ID, model, direction (+1: servo and joint turn the same way),
# offset (rad: the joint angle at the servo's centre tick 2048).
port: /dev/ttyUSB0
baudrate: 1000000
protocol: 2.0
return_delay_time: 0          # x 2 us; the driver writes it at start-up
on_servo_error: stop_all      # or continue_without: drop a faulted servo and keep dancing
joints:
  r_shoulder_pitch: {id: 1, model: XM430-W350, direction: 1, offset: 0.0}
  l_shoulder_pitch: {id: 2, model: XM430-W350, direction: 1, offset: 0.0}
  r_shoulder_roll: {id: 3, model: XM430-W350, direction: 1, offset: 0.0}
  l_shoulder_roll: {id: 4, model: XM430-W350, direction: 1, offset: 0.0}
  r_elbow: {id: 5, model: XM430-W350, direction: 1, offset: 0.0}
  l_elbow: {id: 6, model: XM430-W350, direction: 1, offset: 0.0}
  r_hip_yaw: {id: 7, model: XM430-W350, direction: 1, offset: 0.0}
  l_hip_yaw: {id: 8, model: XM430-W350, direction: 1, offset: 0.0}
  r_hip_roll: {id: 9, model: XM430-W350, direction: 1, offset: 0.0}
  l_hip_roll: {id: 10, model: XM430-W350, direction: 1, offset: 0.0}
  r_hip_pitch: {id: 11, model: XM430-W350, direction: 1, offset: 0.0}
  l_hip_pitch: {id: 12, model: XM430-W350, direction: 1, offset: 0.0}
  r_knee: {id: 13, model: XM430-W350, direction: 1, offset: 0.0}
  l_knee: {id: 14, model: XM430-W350, direction: 1, offset: 0.0}
  r_ankle_pitch: {id: 15, model: XM430-W350, direction: 1, offset: 0.0}
  l_ankle_pitch: {id: 16, model: XM430-W350, direction: 1, offset: 0.0}
  r_ankle_roll: {id: 17, model: XM430-W350, direction: 1, offset: 0.0}
  l_ankle_roll: {id: 18, model: XM430-W350, direction: 1, offset: 0.0}
  head_pan: {id: 19, model: XM430-W350, direction: 1, offset: 0.0}
  head_tilt: {id: 20, model: XM430-W350, direction: 1, offset: 0.0}
