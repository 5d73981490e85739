# AX-18A: ROBOTIS e-Manual, Protocol 1.0 control table (the entries this driver uses)
model: AX-18A
model_number: 18
protocol: 1.0
position: {resolution: 1024, range_deg: 300.0, center: 512, max: 1023}
units:
  velocity_rpm: 0.111         # rpm per velocity unit
  stall_torque: 1.8        # N m at 12 V
  load: 0.001                # of the stall torque per load unit
control_table:        # name: [address, bytes]
  model_number: [0, 2]
  firmware_version: [2, 1]
  id: [3, 1]
  baud_rate: [4, 1]
  return_delay_time: [5, 1]      # x 2 us
  cw_angle_limit: [6, 2]
  ccw_angle_limit: [8, 2]
  temperature_limit: [11, 1]
  status_return_level: [16, 1]
  shutdown: [18, 1]
  torque_enable: [24, 1]
  goal_position: [30, 2]
  moving_speed: [32, 2]          # 0: as fast as the servo can (the executor shapes the motion)
  present_position: [36, 2]
  present_speed: [38, 2]         # bits 0-9 magnitude, bit 10 set: clockwise
  present_load: [40, 2]          # bits 0-9 in 0.1 % of the maximum torque, bit 10 set: clockwise
  present_voltage: [42, 1]       # 0.1 V
  present_temperature: [43, 1]   # deg C
table_size: 50
baud_rates: {9600: 207, 57600: 34, 115200: 16, 500000: 3, 1000000: 1, 2250000: 250, 2500000: 251, 3000000: 252}
hardware_errors:      # bit of every status packet's error byte: name (the servo's own faults)
  0: input_voltage
  2: overheating
  5: overload
set_up:               # written with torque off at configure, in order; null: the bus config's value
  - [torque_enable, 0]
  - [return_delay_time, null]
  - [moving_speed, 0]
state:                # read every cycle, one block per servo: field: [unit, sign]
  present_position: [position, unsigned]
  present_speed: [velocity, bit10]
  present_load: [load, bit10]
  present_voltage: [decivolt, unsigned]
  present_temperature: [celsius, unsigned]
health: {}            # in the state block
errors: status_byte
